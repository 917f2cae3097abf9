NAME teams-28-minmax-length
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
 L one_v4
 L one_v5
 L teammax_t0
 L teammin_t0
 E slots_t0
 E tot_t0
 L window_x0
 L window_x1
 L window_x2
 L window_x3
 L window_x4
 L window_x5
 L window_x6
 L window_x7
 L window_x8
 L window_x9
 L window_x10
 L window_x11
 L window_x12
 L window_x13
 L window_x14
 L window_x15
 L window_x16
 L window_x17
 L window_x18
 L window_x19
 L window_x20
 L window_x21
 L window_x22
 L window_x23
 L window_x24
 L window_x25
 L window_x26
 L window_x27
 L window_x28
 L window_x29
 L window_x30
 L window_x31
 L window_x32
 L window_x33
 L window_x34
 L window_x35
 L window_x36
 L window_x37
 L window_x38
 L window_x39
 L window_x40
 L window_x41
 L window_x42
 L window_x43
 L window_x44
 L window_x45
 L window_x46
 L window_x47
 L window_x48
 L window_x49
 L window_x50
 L window_x51
 L window_x52
 L window_x53
 L window_x54
 L window_x55
 L window_x56
 L window_x57
 L window_x58
 L window_x59
 L window_x60
 L window_x61
 L window_x62
 L window_x63
 L window_x245
 L window_x246
 L window_x247
 L window_x248
 L window_x249
 L window_x250
 L window_x251
 L window_x252
 L window_x253
 L window_x254
 L window_x255
 L window_x256
 L window_x257
 L window_x258
 L window_x259
 L window_x260
 L window_x261
 L window_x262
 L window_x263
 L window_x264
 L window_x265
 L window_x266
 L window_x267
 L window_x268
 L window_x269
 L window_x270
 L window_x271
 L window_x272
 L window_x273
 L window_x274
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
 L window_x64
 L window_x65
 L window_x66
 L window_x67
 L window_x68
 L window_x69
 L window_x70
 L window_x71
 L window_x72
 L window_x73
 L window_x74
 L window_x75
 L window_x76
 L window_x77
 L window_x78
 L window_x79
 L window_x80
 L window_x81
 L window_x82
 L window_x83
 L window_x84
 L window_x85
 L window_x86
 L window_x87
 L window_x88
 L window_x89
 L window_x90
 L window_x91
 L window_x92
 L window_x93
 L window_x94
 L window_x95
 L window_x96
 L window_x97
 L window_x98
 L window_x99
 L window_x100
 L window_x101
 L window_x102
 L window_x103
 L window_x104
 L window_x105
 L window_x106
 L window_x107
 L window_x108
 L window_x109
 L window_x110
 L window_x111
 L window_x112
 L window_x113
 L window_x114
 L window_x115
 L window_x116
 L window_x117
 L window_x118
 L window_x119
 L window_x120
 L window_x121
 L window_x122
 L window_x275
 L window_x276
 L window_x277
 L window_x278
 L window_x279
 L window_x280
 L window_x281
 L window_x282
 L window_x283
 L window_x284
 L window_x285
 L window_x286
 L window_x287
 L window_x288
 L window_x289
 L window_x290
 L window_x291
 L window_x292
 L window_x293
 L window_x294
 L window_x295
 L window_x296
 L window_x297
 L window_x298
 L window_x299
 L window_x300
 L window_x301
 L window_x302
 L window_x303
 L window_x304
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
 L window_x123
 L window_x124
 L window_x125
 L window_x126
 L window_x127
 L window_x128
 L window_x129
 L window_x130
 L window_x131
 L window_x132
 L window_x133
 L window_x134
 L window_x135
 L window_x136
 L window_x137
 L window_x138
 L window_x139
 L window_x140
 L window_x141
 L window_x142
 L window_x143
 L window_x144
 L window_x145
 L window_x146
 L window_x147
 L window_x148
 L window_x149
 L window_x150
 L window_x151
 L window_x152
 L window_x153
 L window_x154
 L window_x155
 L window_x156
 L window_x157
 L window_x158
 L window_x159
 L window_x160
 L window_x161
 L window_x162
 L window_x163
 L window_x164
 L window_x165
 L window_x166
 L window_x167
 L window_x168
 L window_x169
 L window_x170
 L window_x171
 L window_x172
 L window_x173
 L window_x174
 L window_x175
 L window_x176
 L window_x177
 L window_x178
 L window_x179
 L window_x180
 L window_x181
 L window_x182
 L window_x305
 L window_x306
 L window_x307
 L window_x308
 L window_x309
 L window_x310
 L window_x311
 L window_x312
 L window_x313
 L window_x314
 L window_x315
 L window_x316
 L window_x317
 L window_x318
 L window_x319
 L window_x320
 L window_x321
 L window_x322
 L window_x323
 L window_x324
 L window_x325
 L window_x326
 L window_x327
 L window_x328
 L window_x329
 L window_x330
 L window_x331
 L window_x332
 L window_x333
 L window_x334
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
 L window_x183
 L window_x184
 L window_x185
 L window_x186
 L window_x187
 L window_x188
 L window_x189
 L window_x190
 L window_x191
 L window_x192
 L window_x193
 L window_x194
 L window_x195
 L window_x196
 L window_x197
 L window_x198
 L window_x199
 L window_x200
 L window_x201
 L window_x202
 L window_x203
 L window_x204
 L window_x205
 L window_x206
 L window_x207
 L window_x208
 L window_x209
 L window_x210
 L window_x211
 L window_x212
 L window_x213
 L window_x214
 L window_x215
 L window_x216
 L window_x217
 L window_x218
 L window_x219
 L window_x220
 L window_x221
 L window_x222
 L window_x223
 L window_x224
 L window_x225
 L window_x226
 L window_x227
 L window_x228
 L window_x229
 L window_x230
 L window_x231
 L window_x232
 L window_x233
 L window_x234
 L window_x235
 L window_x236
 L window_x237
 L window_x238
 L window_x239
 L window_x240
 L window_x241
 L window_x242
 L window_x243
 L window_x244
 L window_x335
 L window_x336
 L window_x337
 L window_x338
 L window_x339
 L window_x340
 L window_x341
 L window_x342
 L window_x343
 L window_x344
 L window_x345
 L window_x346
 L window_x347
 L window_x348
 L window_x349
 L window_x350
 L window_x351
 L window_x352
 L window_x353
 L window_x354
 L window_x355
 L window_x356
 L window_x357
 L window_x358
 L window_x359
 L window_x360
 L window_x361
 L window_x362
 L window_x363
 L window_x364
 L bottleneck_x0
 L bottleneck_x1
 L bottleneck_x2
 L bottleneck_x3
 L bottleneck_x4
 L bottleneck_x5
 L bottleneck_x6
 L bottleneck_x7
 L bottleneck_x8
 L bottleneck_x9
 L bottleneck_x10
 L bottleneck_x11
 L bottleneck_x12
 L bottleneck_x13
 L bottleneck_x14
 L bottleneck_x15
 L bottleneck_x16
 L bottleneck_x17
 L bottleneck_x18
 L bottleneck_x19
 L bottleneck_x20
 L bottleneck_x21
 L bottleneck_x22
 L bottleneck_x23
 L bottleneck_x24
 L bottleneck_x25
 L bottleneck_x26
 L bottleneck_x27
 L bottleneck_x28
 L bottleneck_x29
 L bottleneck_x30
 L bottleneck_x31
 L bottleneck_x32
 L bottleneck_x33
 L bottleneck_x34
 L bottleneck_x35
 L bottleneck_x36
 L bottleneck_x37
 L bottleneck_x38
 L bottleneck_x39
 L bottleneck_x40
 L bottleneck_x41
 L bottleneck_x42
 L bottleneck_x43
 L bottleneck_x44
 L bottleneck_x45
 L bottleneck_x46
 L bottleneck_x47
 L bottleneck_x48
 L bottleneck_x49
 L bottleneck_x50
 L bottleneck_x51
 L bottleneck_x52
 L bottleneck_x53
 L bottleneck_x54
 L bottleneck_x55
 L bottleneck_x56
 L bottleneck_x57
 L bottleneck_x58
 L bottleneck_x59
 L bottleneck_x60
 L bottleneck_x61
 L bottleneck_x62
 L bottleneck_x63
 L bottleneck_x64
 L bottleneck_x65
 L bottleneck_x66
 L bottleneck_x67
 L bottleneck_x68
 L bottleneck_x69
 L bottleneck_x70
 L bottleneck_x71
 L bottleneck_x72
 L bottleneck_x73
 L bottleneck_x74
 L bottleneck_x75
 L bottleneck_x76
 L bottleneck_x77
 L bottleneck_x78
 L bottleneck_x79
 L bottleneck_x80
 L bottleneck_x81
 L bottleneck_x82
 L bottleneck_x83
 L bottleneck_x84
 L bottleneck_x85
 L bottleneck_x86
 L bottleneck_x87
 L bottleneck_x88
 L bottleneck_x89
 L bottleneck_x90
 L bottleneck_x91
 L bottleneck_x92
 L bottleneck_x93
 L bottleneck_x94
 L bottleneck_x95
 L bottleneck_x96
 L bottleneck_x97
 L bottleneck_x98
 L bottleneck_x99
 L bottleneck_x100
 L bottleneck_x101
 L bottleneck_x102
 L bottleneck_x103
 L bottleneck_x104
 L bottleneck_x105
 L bottleneck_x106
 L bottleneck_x107
 L bottleneck_x108
 L bottleneck_x109
 L bottleneck_x110
 L bottleneck_x111
 L bottleneck_x112
 L bottleneck_x113
 L bottleneck_x114
 L bottleneck_x115
 L bottleneck_x116
 L bottleneck_x117
 L bottleneck_x118
 L bottleneck_x119
 L bottleneck_x120
 L bottleneck_x121
 L bottleneck_x122
 L bottleneck_x123
 L bottleneck_x124
 L bottleneck_x125
 L bottleneck_x126
 L bottleneck_x127
 L bottleneck_x128
 L bottleneck_x129
 L bottleneck_x130
 L bottleneck_x131
 L bottleneck_x132
 L bottleneck_x133
 L bottleneck_x134
 L bottleneck_x135
 L bottleneck_x136
 L bottleneck_x137
 L bottleneck_x138
 L bottleneck_x139
 L bottleneck_x140
 L bottleneck_x141
 L bottleneck_x142
 L bottleneck_x143
 L bottleneck_x144
 L bottleneck_x145
 L bottleneck_x146
 L bottleneck_x147
 L bottleneck_x148
 L bottleneck_x149
 L bottleneck_x150
 L bottleneck_x151
 L bottleneck_x152
 L bottleneck_x153
 L bottleneck_x154
 L bottleneck_x155
 L bottleneck_x156
 L bottleneck_x157
 L bottleneck_x158
 L bottleneck_x159
 L bottleneck_x160
 L bottleneck_x161
 L bottleneck_x162
 L bottleneck_x163
 L bottleneck_x164
 L bottleneck_x165
 L bottleneck_x166
 L bottleneck_x167
 L bottleneck_x168
 L bottleneck_x169
 L bottleneck_x170
 L bottleneck_x171
 L bottleneck_x172
 L bottleneck_x173
 L bottleneck_x174
 L bottleneck_x175
 L bottleneck_x176
 L bottleneck_x177
 L bottleneck_x178
 L bottleneck_x179
 L bottleneck_x180
 L bottleneck_x181
 L bottleneck_x182
 L bottleneck_x183
 L bottleneck_x184
 L bottleneck_x185
 L bottleneck_x186
 L bottleneck_x187
 L bottleneck_x188
 L bottleneck_x189
 L bottleneck_x190
 L bottleneck_x191
 L bottleneck_x192
 L bottleneck_x193
 L bottleneck_x194
 L bottleneck_x195
 L bottleneck_x196
 L bottleneck_x197
 L bottleneck_x198
 L bottleneck_x199
 L bottleneck_x200
 L bottleneck_x201
 L bottleneck_x202
 L bottleneck_x203
 L bottleneck_x204
 L bottleneck_x205
 L bottleneck_x206
 L bottleneck_x207
 L bottleneck_x208
 L bottleneck_x209
 L bottleneck_x210
 L bottleneck_x211
 L bottleneck_x212
 L bottleneck_x213
 L bottleneck_x214
 L bottleneck_x215
 L bottleneck_x216
 L bottleneck_x217
 L bottleneck_x218
 L bottleneck_x219
 L bottleneck_x220
 L bottleneck_x221
 L bottleneck_x222
 L bottleneck_x223
 L bottleneck_x224
 L bottleneck_x225
 L bottleneck_x226
 L bottleneck_x227
 L bottleneck_x228
 L bottleneck_x229
 L bottleneck_x230
 L bottleneck_x231
 L bottleneck_x232
 L bottleneck_x233
 L bottleneck_x234
 L bottleneck_x235
 L bottleneck_x236
 L bottleneck_x237
 L bottleneck_x238
 L bottleneck_x239
 L bottleneck_x240
 L bottleneck_x241
 L bottleneck_x242
 L bottleneck_x243
 L bottleneck_x244
 L bottleneck_x245
 L bottleneck_x246
 L bottleneck_x247
 L bottleneck_x248
 L bottleneck_x249
 L bottleneck_x250
 L bottleneck_x251
 L bottleneck_x252
 L bottleneck_x253
 L bottleneck_x254
 L bottleneck_x255
 L bottleneck_x256
 L bottleneck_x257
 L bottleneck_x258
 L bottleneck_x259
 L bottleneck_x260
 L bottleneck_x261
 L bottleneck_x262
 L bottleneck_x263
 L bottleneck_x264
 L bottleneck_x265
 L bottleneck_x266
 L bottleneck_x267
 L bottleneck_x268
 L bottleneck_x269
 L bottleneck_x270
 L bottleneck_x271
 L bottleneck_x272
 L bottleneck_x273
 L bottleneck_x274
 L bottleneck_x275
 L bottleneck_x276
 L bottleneck_x277
 L bottleneck_x278
 L bottleneck_x279
 L bottleneck_x280
 L bottleneck_x281
 L bottleneck_x282
 L bottleneck_x283
 L bottleneck_x284
 L bottleneck_x285
 L bottleneck_x286
 L bottleneck_x287
 L bottleneck_x288
 L bottleneck_x289
 L bottleneck_x290
 L bottleneck_x291
 L bottleneck_x292
 L bottleneck_x293
 L bottleneck_x294
 L bottleneck_x295
 L bottleneck_x296
 L bottleneck_x297
 L bottleneck_x298
 L bottleneck_x299
 L bottleneck_x300
 L bottleneck_x301
 L bottleneck_x302
 L bottleneck_x303
 L bottleneck_x304
 L bottleneck_x305
 L bottleneck_x306
 L bottleneck_x307
 L bottleneck_x308
 L bottleneck_x309
 L bottleneck_x310
 L bottleneck_x311
 L bottleneck_x312
 L bottleneck_x313
 L bottleneck_x314
 L bottleneck_x315
 L bottleneck_x316
 L bottleneck_x317
 L bottleneck_x318
 L bottleneck_x319
 L bottleneck_x320
 L bottleneck_x321
 L bottleneck_x322
 L bottleneck_x323
 L bottleneck_x324
 L bottleneck_x325
 L bottleneck_x326
 L bottleneck_x327
 L bottleneck_x328
 L bottleneck_x329
 L bottleneck_x330
 L bottleneck_x331
 L bottleneck_x332
 L bottleneck_x333
 L bottleneck_x334
 L bottleneck_x335
 L bottleneck_x336
 L bottleneck_x337
 L bottleneck_x338
 L bottleneck_x339
 L bottleneck_x340
 L bottleneck_x341
 L bottleneck_x342
 L bottleneck_x343
 L bottleneck_x344
 L bottleneck_x345
 L bottleneck_x346
 L bottleneck_x347
 L bottleneck_x348
 L bottleneck_x349
 L bottleneck_x350
 L bottleneck_x351
 L bottleneck_x352
 L bottleneck_x353
 L bottleneck_x354
 L bottleneck_x355
 L bottleneck_x356
 L bottleneck_x357
 L bottleneck_x358
 L bottleneck_x359
 L bottleneck_x360
 L bottleneck_x361
 L bottleneck_x362
 L bottleneck_x363
 L bottleneck_x364
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.3241629031676191
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.5988233054883267
 x1_v0_t0 obj 0.08609613734707193
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.6002566339951082
 x2_v0_t0 obj 0.6472339160066077
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5965065606588681
 x3_v0_t0 obj 0.3357767009552214
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5986025210906601
 x4_v0_t0 obj 0.6534294161758913
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.5963524306155276
 x5_v0_t0 obj 0.31942662879291156
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.5993208694906472
 x6_v0_t0 obj 0.31250446915707364
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.5993767958675333
 x7_v0_t0 obj 0.3122976105340363
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.5995373264855047
 x8_v0_t0 obj 0.39770412780412917
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.598449698482512
 x9_v1_t0 obj 0.05509882949259789
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.7329294958542565
 x10_v1_t0 obj 0.05509882949259789
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.7329294958542565
 x11_v1_t0 obj 0.05509882949259789
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.7329294958542565
 x12_v1_t0 obj 0.05509882949259789
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.7329294958542565
 x13_v1_t0 obj 0.05509882949259789
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.7329294958542565
 x14_v1_t0 obj 0.05509882949259789
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.7329294958542565
 x15_v1_t0 obj 0.05509882949259789
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.7329294958542565
 x16_v1_t0 obj 0.05509882949259789
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.7329294958542565
 x17_v1_t0 obj 0.05509882949259789
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.7329294958542565
 x18_v1_t0 obj 0.05509882949259789
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x18_v1_t0 bottleneck_x18 0.7329294958542565
 x19_v1_t0 obj 0.05509882949259789
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x19_v1_t0 bottleneck_x19 0.7329294958542565
 x20_v1_t0 obj 0.05509882949259789
 x20_v1_t0 one_v1 1.0
 x20_v1_t0 teammax_t0 1.0
 x20_v1_t0 teammin_t0 -1.0
 x20_v1_t0 slots_t0 -1.0
 x20_v1_t0 window_x20 1.0
 x20_v1_t0 bottleneck_x20 0.7329294958542565
 x21_v2_t0 obj 0.01867918580495176
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.591123570946168
 x22_v2_t0 obj 0.01867918580495176
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.591123570946168
 x23_v2_t0 obj 0.01867918580495176
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.591123570946168
 x24_v2_t0 obj 0.01867918580495176
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.591123570946168
 x25_v2_t0 obj 0.01867918580495176
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.591123570946168
 x26_v2_t0 obj 0.01867918580495176
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x26_v2_t0 bottleneck_x26 0.591123570946168
 x27_v2_t0 obj 0.01867918580495176
 x27_v2_t0 one_v2 1.0
 x27_v2_t0 teammax_t0 1.0
 x27_v2_t0 teammin_t0 -1.0
 x27_v2_t0 slots_t0 -1.0
 x27_v2_t0 window_x27 1.0
 x27_v2_t0 bottleneck_x27 0.591123570946168
 x28_v2_t0 obj 0.01867918580495176
 x28_v2_t0 one_v2 1.0
 x28_v2_t0 teammax_t0 1.0
 x28_v2_t0 teammin_t0 -1.0
 x28_v2_t0 slots_t0 -1.0
 x28_v2_t0 window_x28 1.0
 x28_v2_t0 bottleneck_x28 0.591123570946168
 x29_v2_t0 obj 0.01867918580495176
 x29_v2_t0 one_v2 1.0
 x29_v2_t0 teammax_t0 1.0
 x29_v2_t0 teammin_t0 -1.0
 x29_v2_t0 slots_t0 -1.0
 x29_v2_t0 window_x29 1.0
 x29_v2_t0 bottleneck_x29 0.591123570946168
 x30_v2_t0 obj 0.02415073500005052
 x30_v2_t0 one_v2 1.0
 x30_v2_t0 teammax_t0 1.0
 x30_v2_t0 teammin_t0 -1.0
 x30_v2_t0 slots_t0 -1.0
 x30_v2_t0 window_x30 1.0
 x30_v2_t0 bottleneck_x30 1.0
 x31_v3_t0 obj 0.029530731835607726
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.5925037715074605
 x32_v3_t0 obj 0.029530731835607726
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.5925037715074605
 x33_v3_t0 obj 0.029530731835607726
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.5925037715074605
 x34_v3_t0 obj 0.029530731835607726
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.5925037715074605
 x35_v3_t0 obj 0.02666355577814614
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x35_v3_t0 bottleneck_x35 0.6098946906943119
 x36_v3_t0 obj 0.029530731835607726
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x36_v3_t0 bottleneck_x36 0.5925037715074605
 x37_v3_t0 obj 0.029530731835607726
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x37_v3_t0 bottleneck_x37 0.5925037715074605
 x38_v3_t0 obj 0.029530731835607726
 x38_v3_t0 one_v3 1.0
 x38_v3_t0 teammax_t0 1.0
 x38_v3_t0 teammin_t0 -1.0
 x38_v3_t0 slots_t0 -1.0
 x38_v3_t0 window_x38 1.0
 x38_v3_t0 bottleneck_x38 0.5925037715074605
 x39_v3_t0 obj 0.029530731835607726
 x39_v3_t0 one_v3 1.0
 x39_v3_t0 teammax_t0 1.0
 x39_v3_t0 teammin_t0 -1.0
 x39_v3_t0 slots_t0 -1.0
 x39_v3_t0 window_x39 1.0
 x39_v3_t0 bottleneck_x39 0.5925037715074605
 x40_v3_t0 obj 0.029530731835607726
 x40_v3_t0 one_v3 1.0
 x40_v3_t0 teammax_t0 1.0
 x40_v3_t0 teammin_t0 -1.0
 x40_v3_t0 slots_t0 -1.0
 x40_v3_t0 window_x40 1.0
 x40_v3_t0 bottleneck_x40 0.5925037715074605
 x41_v3_t0 obj 0.029530731835607726
 x41_v3_t0 one_v3 1.0
 x41_v3_t0 teammax_t0 1.0
 x41_v3_t0 teammin_t0 -1.0
 x41_v3_t0 slots_t0 -1.0
 x41_v3_t0 window_x41 1.0
 x41_v3_t0 bottleneck_x41 0.5925037715074605
 x42_v4_t0 obj 0.027120553447607706
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x42_v4_t0 bottleneck_x42 0.916937369285188
 x43_v4_t0 obj 0.027120553447607706
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x43_v4_t0 bottleneck_x43 0.916937369285188
 x44_v4_t0 obj 0.027120553447607706
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x44_v4_t0 bottleneck_x44 0.916937369285188
 x45_v4_t0 obj 0.027120553447607706
 x45_v4_t0 one_v4 1.0
 x45_v4_t0 teammax_t0 1.0
 x45_v4_t0 teammin_t0 -1.0
 x45_v4_t0 slots_t0 -1.0
 x45_v4_t0 window_x45 1.0
 x45_v4_t0 bottleneck_x45 0.916937369285188
 x46_v4_t0 obj 0.027120553447607706
 x46_v4_t0 one_v4 1.0
 x46_v4_t0 teammax_t0 1.0
 x46_v4_t0 teammin_t0 -1.0
 x46_v4_t0 slots_t0 -1.0
 x46_v4_t0 window_x46 1.0
 x46_v4_t0 bottleneck_x46 0.916937369285188
 x47_v4_t0 obj 0.027120553447607706
 x47_v4_t0 one_v4 1.0
 x47_v4_t0 teammax_t0 1.0
 x47_v4_t0 teammin_t0 -1.0
 x47_v4_t0 slots_t0 -1.0
 x47_v4_t0 window_x47 1.0
 x47_v4_t0 bottleneck_x47 0.916937369285188
 x48_v4_t0 obj 0.027120553447607706
 x48_v4_t0 one_v4 1.0
 x48_v4_t0 teammax_t0 1.0
 x48_v4_t0 teammin_t0 -1.0
 x48_v4_t0 slots_t0 -1.0
 x48_v4_t0 window_x48 1.0
 x48_v4_t0 bottleneck_x48 0.916937369285188
 x49_v4_t0 obj 0.01091321142105623
 x49_v4_t0 one_v4 1.0
 x49_v4_t0 teammax_t0 1.0
 x49_v4_t0 teammin_t0 -1.0
 x49_v4_t0 slots_t0 -1.0
 x49_v4_t0 window_x49 1.0
 x49_v4_t0 bottleneck_x49 0.9739409351468767
 x50_v4_t0 obj 0.027120553447607706
 x50_v4_t0 one_v4 1.0
 x50_v4_t0 teammax_t0 1.0
 x50_v4_t0 teammin_t0 -1.0
 x50_v4_t0 slots_t0 -1.0
 x50_v4_t0 window_x50 1.0
 x50_v4_t0 bottleneck_x50 0.916937369285188
 x51_v4_t0 obj 0.027120553447607706
 x51_v4_t0 one_v4 1.0
 x51_v4_t0 teammax_t0 1.0
 x51_v4_t0 teammin_t0 -1.0
 x51_v4_t0 slots_t0 -1.0
 x51_v4_t0 window_x51 1.0
 x51_v4_t0 bottleneck_x51 0.916937369285188
 x52_v4_t0 obj 0.027120553447607706
 x52_v4_t0 one_v4 1.0
 x52_v4_t0 teammax_t0 1.0
 x52_v4_t0 teammin_t0 -1.0
 x52_v4_t0 slots_t0 -1.0
 x52_v4_t0 window_x52 1.0
 x52_v4_t0 bottleneck_x52 0.916937369285188
 x53_v5_t0 obj 0.03261663328883313
 x53_v5_t0 one_v5 1.0
 x53_v5_t0 teammax_t0 1.0
 x53_v5_t0 teammin_t0 -1.0
 x53_v5_t0 slots_t0 -1.0
 x53_v5_t0 window_x53 1.0
 x53_v5_t0 bottleneck_x53 0.6048747959913222
 x54_v5_t0 obj 0.03261663328883313
 x54_v5_t0 one_v5 1.0
 x54_v5_t0 teammax_t0 1.0
 x54_v5_t0 teammin_t0 -1.0
 x54_v5_t0 slots_t0 -1.0
 x54_v5_t0 window_x54 1.0
 x54_v5_t0 bottleneck_x54 0.6048747959913222
 x55_v5_t0 obj 0.03261663328883313
 x55_v5_t0 one_v5 1.0
 x55_v5_t0 teammax_t0 1.0
 x55_v5_t0 teammin_t0 -1.0
 x55_v5_t0 slots_t0 -1.0
 x55_v5_t0 window_x55 1.0
 x55_v5_t0 bottleneck_x55 0.6048747959913222
 x56_v5_t0 obj 0.03261663328883313
 x56_v5_t0 one_v5 1.0
 x56_v5_t0 teammax_t0 1.0
 x56_v5_t0 teammin_t0 -1.0
 x56_v5_t0 slots_t0 -1.0
 x56_v5_t0 window_x56 1.0
 x56_v5_t0 bottleneck_x56 0.6048747959913222
 x57_v5_t0 obj 0.03261663328883313
 x57_v5_t0 one_v5 1.0
 x57_v5_t0 teammax_t0 1.0
 x57_v5_t0 teammin_t0 -1.0
 x57_v5_t0 slots_t0 -1.0
 x57_v5_t0 window_x57 1.0
 x57_v5_t0 bottleneck_x57 0.6048747959913222
 x58_v5_t0 obj 0.03261663328883313
 x58_v5_t0 one_v5 1.0
 x58_v5_t0 teammax_t0 1.0
 x58_v5_t0 teammin_t0 -1.0
 x58_v5_t0 slots_t0 -1.0
 x58_v5_t0 window_x58 1.0
 x58_v5_t0 bottleneck_x58 0.6048747959913222
 x59_v5_t0 obj 0.03261663328883313
 x59_v5_t0 one_v5 1.0
 x59_v5_t0 teammax_t0 1.0
 x59_v5_t0 teammin_t0 -1.0
 x59_v5_t0 slots_t0 -1.0
 x59_v5_t0 window_x59 1.0
 x59_v5_t0 bottleneck_x59 0.6048747959913222
 x60_v5_t0 obj 0.03261663328883313
 x60_v5_t0 one_v5 1.0
 x60_v5_t0 teammax_t0 1.0
 x60_v5_t0 teammin_t0 -1.0
 x60_v5_t0 slots_t0 -1.0
 x60_v5_t0 window_x60 1.0
 x60_v5_t0 bottleneck_x60 0.6048747959913222
 x61_v5_t0 obj 0.03261663328883313
 x61_v5_t0 one_v5 1.0
 x61_v5_t0 teammax_t0 1.0
 x61_v5_t0 teammin_t0 -1.0
 x61_v5_t0 slots_t0 -1.0
 x61_v5_t0 window_x61 1.0
 x61_v5_t0 bottleneck_x61 0.6048747959913222
 x62_v5_t0 obj 0.03261663328883313
 x62_v5_t0 one_v5 1.0
 x62_v5_t0 teammax_t0 1.0
 x62_v5_t0 teammin_t0 -1.0
 x62_v5_t0 slots_t0 -1.0
 x62_v5_t0 window_x62 1.0
 x62_v5_t0 bottleneck_x62 0.6048747959913222
 x63_v5_t0 obj 0.03261663328883313
 x63_v5_t0 one_v5 1.0
 x63_v5_t0 teammax_t0 1.0
 x63_v5_t0 teammin_t0 -1.0
 x63_v5_t0 slots_t0 -1.0
 x63_v5_t0 window_x63 1.0
 x63_v5_t0 bottleneck_x63 0.6048747959913222
 x64_v0_t1 obj 0.013616042144287617
 x64_v0_t1 one_v0 1.0
 x64_v0_t1 teammax_t1 1.0
 x64_v0_t1 teammin_t1 -1.0
 x64_v0_t1 slots_t1 -1.0
 x64_v0_t1 window_x64 1.0
 x64_v0_t1 bottleneck_x64 0.7524858551107679
 x65_v0_t1 obj 0.014825620201771129
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x65_v0_t1 bottleneck_x65 0.7464071367503232
 x66_v0_t1 obj 0.014825620201771129
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x66_v0_t1 bottleneck_x66 0.7464071367503232
 x67_v0_t1 obj 0.014825620201771129
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x67_v0_t1 bottleneck_x67 0.7464071367503232
 x68_v0_t1 obj 0.014825620201771129
 x68_v0_t1 one_v0 1.0
 x68_v0_t1 teammax_t1 1.0
 x68_v0_t1 teammin_t1 -1.0
 x68_v0_t1 slots_t1 -1.0
 x68_v0_t1 window_x68 1.0
 x68_v0_t1 bottleneck_x68 0.7464071367503232
 x69_v0_t1 obj 0.014825620201771129
 x69_v0_t1 one_v0 1.0
 x69_v0_t1 teammax_t1 1.0
 x69_v0_t1 teammin_t1 -1.0
 x69_v0_t1 slots_t1 -1.0
 x69_v0_t1 window_x69 1.0
 x69_v0_t1 bottleneck_x69 0.7464071367503232
 x70_v0_t1 obj 0.014825620201771129
 x70_v0_t1 one_v0 1.0
 x70_v0_t1 teammax_t1 1.0
 x70_v0_t1 teammin_t1 -1.0
 x70_v0_t1 slots_t1 -1.0
 x70_v0_t1 window_x70 1.0
 x70_v0_t1 bottleneck_x70 0.7464071367503232
 x71_v0_t1 obj 0.014825620201771129
 x71_v0_t1 one_v0 1.0
 x71_v0_t1 teammax_t1 1.0
 x71_v0_t1 teammin_t1 -1.0
 x71_v0_t1 slots_t1 -1.0
 x71_v0_t1 window_x71 1.0
 x71_v0_t1 bottleneck_x71 0.7464071367503232
 x72_v1_t1 obj 0.08700093914158956
 x72_v1_t1 one_v1 1.0
 x72_v1_t1 teammax_t1 1.0
 x72_v1_t1 teammin_t1 -1.0
 x72_v1_t1 slots_t1 -1.0
 x72_v1_t1 window_x72 1.0
 x72_v1_t1 bottleneck_x72 0.5361475796875027
 x73_v1_t1 obj 0.08700093914158956
 x73_v1_t1 one_v1 1.0
 x73_v1_t1 teammax_t1 1.0
 x73_v1_t1 teammin_t1 -1.0
 x73_v1_t1 slots_t1 -1.0
 x73_v1_t1 window_x73 1.0
 x73_v1_t1 bottleneck_x73 0.5361475796875027
 x74_v1_t1 obj 0.08700093914158956
 x74_v1_t1 one_v1 1.0
 x74_v1_t1 teammax_t1 1.0
 x74_v1_t1 teammin_t1 -1.0
 x74_v1_t1 slots_t1 -1.0
 x74_v1_t1 window_x74 1.0
 x74_v1_t1 bottleneck_x74 0.5361475796875027
 x75_v1_t1 obj 0.08700093914158956
 x75_v1_t1 one_v1 1.0
 x75_v1_t1 teammax_t1 1.0
 x75_v1_t1 teammin_t1 -1.0
 x75_v1_t1 slots_t1 -1.0
 x75_v1_t1 window_x75 1.0
 x75_v1_t1 bottleneck_x75 0.5361475796875027
 x76_v1_t1 obj 0.08700093914158956
 x76_v1_t1 one_v1 1.0
 x76_v1_t1 teammax_t1 1.0
 x76_v1_t1 teammin_t1 -1.0
 x76_v1_t1 slots_t1 -1.0
 x76_v1_t1 window_x76 1.0
 x76_v1_t1 bottleneck_x76 0.5361475796875027
 x77_v1_t1 obj 0.08700093914158956
 x77_v1_t1 one_v1 1.0
 x77_v1_t1 teammax_t1 1.0
 x77_v1_t1 teammin_t1 -1.0
 x77_v1_t1 slots_t1 -1.0
 x77_v1_t1 window_x77 1.0
 x77_v1_t1 bottleneck_x77 0.5361475796875027
 x78_v1_t1 obj 0.08700093914158956
 x78_v1_t1 one_v1 1.0
 x78_v1_t1 teammax_t1 1.0
 x78_v1_t1 teammin_t1 -1.0
 x78_v1_t1 slots_t1 -1.0
 x78_v1_t1 window_x78 1.0
 x78_v1_t1 bottleneck_x78 0.5361475796875027
 x79_v1_t1 obj 0.08700093914158956
 x79_v1_t1 one_v1 1.0
 x79_v1_t1 teammax_t1 1.0
 x79_v1_t1 teammin_t1 -1.0
 x79_v1_t1 slots_t1 -1.0
 x79_v1_t1 window_x79 1.0
 x79_v1_t1 bottleneck_x79 0.5361475796875027
 x80_v1_t1 obj 0.08700093914158956
 x80_v1_t1 one_v1 1.0
 x80_v1_t1 teammax_t1 1.0
 x80_v1_t1 teammin_t1 -1.0
 x80_v1_t1 slots_t1 -1.0
 x80_v1_t1 window_x80 1.0
 x80_v1_t1 bottleneck_x80 0.5361475796875027
 x81_v1_t1 obj 0.08700093914158956
 x81_v1_t1 one_v1 1.0
 x81_v1_t1 teammax_t1 1.0
 x81_v1_t1 teammin_t1 -1.0
 x81_v1_t1 slots_t1 -1.0
 x81_v1_t1 window_x81 1.0
 x81_v1_t1 bottleneck_x81 0.5361475796875027
 x82_v1_t1 obj 0.08700093914158956
 x82_v1_t1 one_v1 1.0
 x82_v1_t1 teammax_t1 1.0
 x82_v1_t1 teammin_t1 -1.0
 x82_v1_t1 slots_t1 -1.0
 x82_v1_t1 window_x82 1.0
 x82_v1_t1 bottleneck_x82 0.5361475796875027
 x83_v2_t1 obj 0.019504462036567725
 x83_v2_t1 one_v2 1.0
 x83_v2_t1 teammax_t1 1.0
 x83_v2_t1 teammin_t1 -1.0
 x83_v2_t1 slots_t1 -1.0
 x83_v2_t1 window_x83 1.0
 x83_v2_t1 bottleneck_x83 0.5609219352832338
 x84_v2_t1 obj 0.019504462036567725
 x84_v2_t1 one_v2 1.0
 x84_v2_t1 teammax_t1 1.0
 x84_v2_t1 teammin_t1 -1.0
 x84_v2_t1 slots_t1 -1.0
 x84_v2_t1 window_x84 1.0
 x84_v2_t1 bottleneck_x84 0.5609219352832338
 x85_v2_t1 obj 0.019504462036567725
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x85_v2_t1 bottleneck_x85 0.5609219352832338
 x86_v2_t1 obj 0.019504462036567725
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x86_v2_t1 bottleneck_x86 0.5609219352832338
 x87_v2_t1 obj 0.019504462036567725
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x87_v2_t1 bottleneck_x87 0.5609219352832338
 x88_v2_t1 obj 0.019504462036567725
 x88_v2_t1 one_v2 1.0
 x88_v2_t1 teammax_t1 1.0
 x88_v2_t1 teammin_t1 -1.0
 x88_v2_t1 slots_t1 -1.0
 x88_v2_t1 window_x88 1.0
 x88_v2_t1 bottleneck_x88 0.5609219352832338
 x89_v2_t1 obj 0.019504462036567725
 x89_v2_t1 one_v2 1.0
 x89_v2_t1 teammax_t1 1.0
 x89_v2_t1 teammin_t1 -1.0
 x89_v2_t1 slots_t1 -1.0
 x89_v2_t1 window_x89 1.0
 x89_v2_t1 bottleneck_x89 0.5609219352832338
 x90_v2_t1 obj 0.019504462036567725
 x90_v2_t1 one_v2 1.0
 x90_v2_t1 teammax_t1 1.0
 x90_v2_t1 teammin_t1 -1.0
 x90_v2_t1 slots_t1 -1.0
 x90_v2_t1 window_x90 1.0
 x90_v2_t1 bottleneck_x90 0.5609219352832338
 x91_v2_t1 obj 0.019504462036567725
 x91_v2_t1 one_v2 1.0
 x91_v2_t1 teammax_t1 1.0
 x91_v2_t1 teammin_t1 -1.0
 x91_v2_t1 slots_t1 -1.0
 x91_v2_t1 window_x91 1.0
 x91_v2_t1 bottleneck_x91 0.5609219352832338
 x92_v2_t1 obj 0.019504462036567725
 x92_v2_t1 one_v2 1.0
 x92_v2_t1 teammax_t1 1.0
 x92_v2_t1 teammin_t1 -1.0
 x92_v2_t1 slots_t1 -1.0
 x92_v2_t1 window_x92 1.0
 x92_v2_t1 bottleneck_x92 0.5609219352832338
 x93_v3_t1 obj 0.039612207327784275
 x93_v3_t1 one_v3 1.0
 x93_v3_t1 teammax_t1 1.0
 x93_v3_t1 teammin_t1 -1.0
 x93_v3_t1 slots_t1 -1.0
 x93_v3_t1 window_x93 1.0
 x93_v3_t1 bottleneck_x93 0.653445193734699
 x94_v3_t1 obj 0.039612207327784275
 x94_v3_t1 one_v3 1.0
 x94_v3_t1 teammax_t1 1.0
 x94_v3_t1 teammin_t1 -1.0
 x94_v3_t1 slots_t1 -1.0
 x94_v3_t1 window_x94 1.0
 x94_v3_t1 bottleneck_x94 0.653445193734699
 x95_v3_t1 obj 0.039612207327784275
 x95_v3_t1 one_v3 1.0
 x95_v3_t1 teammax_t1 1.0
 x95_v3_t1 teammin_t1 -1.0
 x95_v3_t1 slots_t1 -1.0
 x95_v3_t1 window_x95 1.0
 x95_v3_t1 bottleneck_x95 0.653445193734699
 x96_v3_t1 obj 0.039612207327784275
 x96_v3_t1 one_v3 1.0
 x96_v3_t1 teammax_t1 1.0
 x96_v3_t1 teammin_t1 -1.0
 x96_v3_t1 slots_t1 -1.0
 x96_v3_t1 window_x96 1.0
 x96_v3_t1 bottleneck_x96 0.653445193734699
 x97_v3_t1 obj 0.039612207327784275
 x97_v3_t1 one_v3 1.0
 x97_v3_t1 teammax_t1 1.0
 x97_v3_t1 teammin_t1 -1.0
 x97_v3_t1 slots_t1 -1.0
 x97_v3_t1 window_x97 1.0
 x97_v3_t1 bottleneck_x97 0.653445193734699
 x98_v3_t1 obj 0.039612207327784275
 x98_v3_t1 one_v3 1.0
 x98_v3_t1 teammax_t1 1.0
 x98_v3_t1 teammin_t1 -1.0
 x98_v3_t1 slots_t1 -1.0
 x98_v3_t1 window_x98 1.0
 x98_v3_t1 bottleneck_x98 0.653445193734699
 x99_v3_t1 obj 0.039612207327784275
 x99_v3_t1 one_v3 1.0
 x99_v3_t1 teammax_t1 1.0
 x99_v3_t1 teammin_t1 -1.0
 x99_v3_t1 slots_t1 -1.0
 x99_v3_t1 window_x99 1.0
 x99_v3_t1 bottleneck_x99 0.653445193734699
 x100_v3_t1 obj 0.039612207327784275
 x100_v3_t1 one_v3 1.0
 x100_v3_t1 teammax_t1 1.0
 x100_v3_t1 teammin_t1 -1.0
 x100_v3_t1 slots_t1 -1.0
 x100_v3_t1 window_x100 1.0
 x100_v3_t1 bottleneck_x100 0.653445193734699
 x101_v3_t1 obj 0.039612207327784275
 x101_v3_t1 one_v3 1.0
 x101_v3_t1 teammax_t1 1.0
 x101_v3_t1 teammin_t1 -1.0
 x101_v3_t1 slots_t1 -1.0
 x101_v3_t1 window_x101 1.0
 x101_v3_t1 bottleneck_x101 0.653445193734699
 x102_v3_t1 obj 0.039612207327784275
 x102_v3_t1 one_v3 1.0
 x102_v3_t1 teammax_t1 1.0
 x102_v3_t1 teammin_t1 -1.0
 x102_v3_t1 slots_t1 -1.0
 x102_v3_t1 window_x102 1.0
 x102_v3_t1 bottleneck_x102 0.653445193734699
 x103_v4_t1 obj 0.15078693598729676
 x103_v4_t1 one_v4 1.0
 x103_v4_t1 teammax_t1 1.0
 x103_v4_t1 teammin_t1 -1.0
 x103_v4_t1 slots_t1 -1.0
 x103_v4_t1 window_x103 1.0
 x103_v4_t1 bottleneck_x103 0.7442861406286991
 x104_v4_t1 obj 0.15078693598729676
 x104_v4_t1 one_v4 1.0
 x104_v4_t1 teammax_t1 1.0
 x104_v4_t1 teammin_t1 -1.0
 x104_v4_t1 slots_t1 -1.0
 x104_v4_t1 window_x104 1.0
 x104_v4_t1 bottleneck_x104 0.7442861406286991
 x105_v4_t1 obj 0.15078693598729676
 x105_v4_t1 one_v4 1.0
 x105_v4_t1 teammax_t1 1.0
 x105_v4_t1 teammin_t1 -1.0
 x105_v4_t1 slots_t1 -1.0
 x105_v4_t1 window_x105 1.0
 x105_v4_t1 bottleneck_x105 0.7442861406286991
 x106_v4_t1 obj 0.15078693598729676
 x106_v4_t1 one_v4 1.0
 x106_v4_t1 teammax_t1 1.0
 x106_v4_t1 teammin_t1 -1.0
 x106_v4_t1 slots_t1 -1.0
 x106_v4_t1 window_x106 1.0
 x106_v4_t1 bottleneck_x106 0.7442861406286991
 x107_v4_t1 obj 0.15078693598729676
 x107_v4_t1 one_v4 1.0
 x107_v4_t1 teammax_t1 1.0
 x107_v4_t1 teammin_t1 -1.0
 x107_v4_t1 slots_t1 -1.0
 x107_v4_t1 window_x107 1.0
 x107_v4_t1 bottleneck_x107 0.7442861406286991
 x108_v4_t1 obj 0.15078693598729676
 x108_v4_t1 one_v4 1.0
 x108_v4_t1 teammax_t1 1.0
 x108_v4_t1 teammin_t1 -1.0
 x108_v4_t1 slots_t1 -1.0
 x108_v4_t1 window_x108 1.0
 x108_v4_t1 bottleneck_x108 0.7442861406286991
 x109_v4_t1 obj 0.012669394390649402
 x109_v4_t1 one_v4 1.0
 x109_v4_t1 teammax_t1 1.0
 x109_v4_t1 teammin_t1 -1.0
 x109_v4_t1 slots_t1 -1.0
 x109_v4_t1 window_x109 1.0
 x109_v4_t1 bottleneck_x109 0.804023957854977
 x110_v4_t1 obj 0.15078693598729676
 x110_v4_t1 one_v4 1.0
 x110_v4_t1 teammax_t1 1.0
 x110_v4_t1 teammin_t1 -1.0
 x110_v4_t1 slots_t1 -1.0
 x110_v4_t1 window_x110 1.0
 x110_v4_t1 bottleneck_x110 0.7442861406286991
 x111_v4_t1 obj 0.15078693598729676
 x111_v4_t1 one_v4 1.0
 x111_v4_t1 teammax_t1 1.0
 x111_v4_t1 teammin_t1 -1.0
 x111_v4_t1 slots_t1 -1.0
 x111_v4_t1 window_x111 1.0
 x111_v4_t1 bottleneck_x111 0.7442861406286991
 x112_v4_t1 obj 0.15078693598729676
 x112_v4_t1 one_v4 1.0
 x112_v4_t1 teammax_t1 1.0
 x112_v4_t1 teammin_t1 -1.0
 x112_v4_t1 slots_t1 -1.0
 x112_v4_t1 window_x112 1.0
 x112_v4_t1 bottleneck_x112 0.7442861406286991
 x113_v5_t1 obj 0.02657720106286065
 x113_v5_t1 one_v5 1.0
 x113_v5_t1 teammax_t1 1.0
 x113_v5_t1 teammin_t1 -1.0
 x113_v5_t1 slots_t1 -1.0
 x113_v5_t1 window_x113 1.0
 x113_v5_t1 bottleneck_x113 0.6878743183649347
 x114_v5_t1 obj 0.02657720106286065
 x114_v5_t1 one_v5 1.0
 x114_v5_t1 teammax_t1 1.0
 x114_v5_t1 teammin_t1 -1.0
 x114_v5_t1 slots_t1 -1.0
 x114_v5_t1 window_x114 1.0
 x114_v5_t1 bottleneck_x114 0.6878743183649347
 x115_v5_t1 obj 0.02657720106286065
 x115_v5_t1 one_v5 1.0
 x115_v5_t1 teammax_t1 1.0
 x115_v5_t1 teammin_t1 -1.0
 x115_v5_t1 slots_t1 -1.0
 x115_v5_t1 window_x115 1.0
 x115_v5_t1 bottleneck_x115 0.6878743183649347
 x116_v5_t1 obj 0.02657720106286065
 x116_v5_t1 one_v5 1.0
 x116_v5_t1 teammax_t1 1.0
 x116_v5_t1 teammin_t1 -1.0
 x116_v5_t1 slots_t1 -1.0
 x116_v5_t1 window_x116 1.0
 x116_v5_t1 bottleneck_x116 0.6878743183649347
 x117_v5_t1 obj 0.02657720106286065
 x117_v5_t1 one_v5 1.0
 x117_v5_t1 teammax_t1 1.0
 x117_v5_t1 teammin_t1 -1.0
 x117_v5_t1 slots_t1 -1.0
 x117_v5_t1 window_x117 1.0
 x117_v5_t1 bottleneck_x117 0.6878743183649347
 x118_v5_t1 obj 0.02657720106286065
 x118_v5_t1 one_v5 1.0
 x118_v5_t1 teammax_t1 1.0
 x118_v5_t1 teammin_t1 -1.0
 x118_v5_t1 slots_t1 -1.0
 x118_v5_t1 window_x118 1.0
 x118_v5_t1 bottleneck_x118 0.6878743183649347
 x119_v5_t1 obj 0.02657720106286065
 x119_v5_t1 one_v5 1.0
 x119_v5_t1 teammax_t1 1.0
 x119_v5_t1 teammin_t1 -1.0
 x119_v5_t1 slots_t1 -1.0
 x119_v5_t1 window_x119 1.0
 x119_v5_t1 bottleneck_x119 0.6878743183649347
 x120_v5_t1 obj 0.02657720106286065
 x120_v5_t1 one_v5 1.0
 x120_v5_t1 teammax_t1 1.0
 x120_v5_t1 teammin_t1 -1.0
 x120_v5_t1 slots_t1 -1.0
 x120_v5_t1 window_x120 1.0
 x120_v5_t1 bottleneck_x120 0.6878743183649347
 x121_v5_t1 obj 0.02657720106286065
 x121_v5_t1 one_v5 1.0
 x121_v5_t1 teammax_t1 1.0
 x121_v5_t1 teammin_t1 -1.0
 x121_v5_t1 slots_t1 -1.0
 x121_v5_t1 window_x121 1.0
 x121_v5_t1 bottleneck_x121 0.6878743183649347
 x122_v5_t1 obj 0.02657720106286065
 x122_v5_t1 one_v5 1.0
 x122_v5_t1 teammax_t1 1.0
 x122_v5_t1 teammin_t1 -1.0
 x122_v5_t1 slots_t1 -1.0
 x122_v5_t1 window_x122 1.0
 x122_v5_t1 bottleneck_x122 0.6878743183649347
 x123_v0_t2 obj 0.014516475982775221
 x123_v0_t2 one_v0 1.0
 x123_v0_t2 teammax_t2 1.0
 x123_v0_t2 teammin_t2 -1.0
 x123_v0_t2 slots_t2 -1.0
 x123_v0_t2 window_x123 1.0
 x123_v0_t2 bottleneck_x123 0.8292405480862499
 x124_v0_t2 obj 0.016045189114601028
 x124_v0_t2 one_v0 1.0
 x124_v0_t2 teammax_t2 1.0
 x124_v0_t2 teammin_t2 -1.0
 x124_v0_t2 slots_t2 -1.0
 x124_v0_t2 window_x124 1.0
 x124_v0_t2 bottleneck_x124 0.8212868451184162
 x125_v0_t2 obj 0.016045189114601028
 x125_v0_t2 one_v0 1.0
 x125_v0_t2 teammax_t2 1.0
 x125_v0_t2 teammin_t2 -1.0
 x125_v0_t2 slots_t2 -1.0
 x125_v0_t2 window_x125 1.0
 x125_v0_t2 bottleneck_x125 0.8212868451184162
 x126_v0_t2 obj 0.016045189114601028
 x126_v0_t2 one_v0 1.0
 x126_v0_t2 teammax_t2 1.0
 x126_v0_t2 teammin_t2 -1.0
 x126_v0_t2 slots_t2 -1.0
 x126_v0_t2 window_x126 1.0
 x126_v0_t2 bottleneck_x126 0.8212868451184162
 x127_v0_t2 obj 0.016045189114601028
 x127_v0_t2 one_v0 1.0
 x127_v0_t2 teammax_t2 1.0
 x127_v0_t2 teammin_t2 -1.0
 x127_v0_t2 slots_t2 -1.0
 x127_v0_t2 window_x127 1.0
 x127_v0_t2 bottleneck_x127 0.8212868451184162
 x128_v0_t2 obj 0.016045189114601028
 x128_v0_t2 one_v0 1.0
 x128_v0_t2 teammax_t2 1.0
 x128_v0_t2 teammin_t2 -1.0
 x128_v0_t2 slots_t2 -1.0
 x128_v0_t2 window_x128 1.0
 x128_v0_t2 bottleneck_x128 0.8212868451184162
 x129_v0_t2 obj 0.016045189114601028
 x129_v0_t2 one_v0 1.0
 x129_v0_t2 teammax_t2 1.0
 x129_v0_t2 teammin_t2 -1.0
 x129_v0_t2 slots_t2 -1.0
 x129_v0_t2 window_x129 1.0
 x129_v0_t2 bottleneck_x129 0.8212868451184162
 x130_v0_t2 obj 0.016045189114601028
 x130_v0_t2 one_v0 1.0
 x130_v0_t2 teammax_t2 1.0
 x130_v0_t2 teammin_t2 -1.0
 x130_v0_t2 slots_t2 -1.0
 x130_v0_t2 window_x130 1.0
 x130_v0_t2 bottleneck_x130 0.8212868451184162
 x131_v1_t2 obj 0.44145385356995204
 x131_v1_t2 one_v1 1.0
 x131_v1_t2 teammax_t2 1.0
 x131_v1_t2 teammin_t2 -1.0
 x131_v1_t2 slots_t2 -1.0
 x131_v1_t2 window_x131 1.0
 x131_v1_t2 bottleneck_x131 0.6034219924741274
 x132_v1_t2 obj 0.44145385356995204
 x132_v1_t2 one_v1 1.0
 x132_v1_t2 teammax_t2 1.0
 x132_v1_t2 teammin_t2 -1.0
 x132_v1_t2 slots_t2 -1.0
 x132_v1_t2 window_x132 1.0
 x132_v1_t2 bottleneck_x132 0.6034219924741274
 x133_v1_t2 obj 0.44145385356995204
 x133_v1_t2 one_v1 1.0
 x133_v1_t2 teammax_t2 1.0
 x133_v1_t2 teammin_t2 -1.0
 x133_v1_t2 slots_t2 -1.0
 x133_v1_t2 window_x133 1.0
 x133_v1_t2 bottleneck_x133 0.6034219924741274
 x134_v1_t2 obj 0.44145385356995204
 x134_v1_t2 one_v1 1.0
 x134_v1_t2 teammax_t2 1.0
 x134_v1_t2 teammin_t2 -1.0
 x134_v1_t2 slots_t2 -1.0
 x134_v1_t2 window_x134 1.0
 x134_v1_t2 bottleneck_x134 0.6034219924741274
 x135_v1_t2 obj 0.44145385356995204
 x135_v1_t2 one_v1 1.0
 x135_v1_t2 teammax_t2 1.0
 x135_v1_t2 teammin_t2 -1.0
 x135_v1_t2 slots_t2 -1.0
 x135_v1_t2 window_x135 1.0
 x135_v1_t2 bottleneck_x135 0.6034219924741274
 x136_v1_t2 obj 0.44145385356995204
 x136_v1_t2 one_v1 1.0
 x136_v1_t2 teammax_t2 1.0
 x136_v1_t2 teammin_t2 -1.0
 x136_v1_t2 slots_t2 -1.0
 x136_v1_t2 window_x136 1.0
 x136_v1_t2 bottleneck_x136 0.6034219924741274
 x137_v1_t2 obj 0.44145385356995204
 x137_v1_t2 one_v1 1.0
 x137_v1_t2 teammax_t2 1.0
 x137_v1_t2 teammin_t2 -1.0
 x137_v1_t2 slots_t2 -1.0
 x137_v1_t2 window_x137 1.0
 x137_v1_t2 bottleneck_x137 0.6034219924741274
 x138_v1_t2 obj 0.44145385356995204
 x138_v1_t2 one_v1 1.0
 x138_v1_t2 teammax_t2 1.0
 x138_v1_t2 teammin_t2 -1.0
 x138_v1_t2 slots_t2 -1.0
 x138_v1_t2 window_x138 1.0
 x138_v1_t2 bottleneck_x138 0.6034219924741274
 x139_v1_t2 obj 0.44145385356995204
 x139_v1_t2 one_v1 1.0
 x139_v1_t2 teammax_t2 1.0
 x139_v1_t2 teammin_t2 -1.0
 x139_v1_t2 slots_t2 -1.0
 x139_v1_t2 window_x139 1.0
 x139_v1_t2 bottleneck_x139 0.6034219924741274
 x140_v1_t2 obj 0.44145385356995204
 x140_v1_t2 one_v1 1.0
 x140_v1_t2 teammax_t2 1.0
 x140_v1_t2 teammin_t2 -1.0
 x140_v1_t2 slots_t2 -1.0
 x140_v1_t2 window_x140 1.0
 x140_v1_t2 bottleneck_x140 0.6034219924741274
 x141_v1_t2 obj 0.44145385356995204
 x141_v1_t2 one_v1 1.0
 x141_v1_t2 teammax_t2 1.0
 x141_v1_t2 teammin_t2 -1.0
 x141_v1_t2 slots_t2 -1.0
 x141_v1_t2 window_x141 1.0
 x141_v1_t2 bottleneck_x141 0.6034219924741274
 x142_v2_t2 obj 0.022863086789624478
 x142_v2_t2 one_v2 1.0
 x142_v2_t2 teammax_t2 1.0
 x142_v2_t2 teammin_t2 -1.0
 x142_v2_t2 slots_t2 -1.0
 x142_v2_t2 window_x142 1.0
 x142_v2_t2 bottleneck_x142 0.6371008805550781
 x143_v2_t2 obj 0.022863086789624478
 x143_v2_t2 one_v2 1.0
 x143_v2_t2 teammax_t2 1.0
 x143_v2_t2 teammin_t2 -1.0
 x143_v2_t2 slots_t2 -1.0
 x143_v2_t2 window_x143 1.0
 x143_v2_t2 bottleneck_x143 0.6371008805550781
 x144_v2_t2 obj 0.022863086789624478
 x144_v2_t2 one_v2 1.0
 x144_v2_t2 teammax_t2 1.0
 x144_v2_t2 teammin_t2 -1.0
 x144_v2_t2 slots_t2 -1.0
 x144_v2_t2 window_x144 1.0
 x144_v2_t2 bottleneck_x144 0.6371008805550781
 x145_v2_t2 obj 0.022863086789624478
 x145_v2_t2 one_v2 1.0
 x145_v2_t2 teammax_t2 1.0
 x145_v2_t2 teammin_t2 -1.0
 x145_v2_t2 slots_t2 -1.0
 x145_v2_t2 window_x145 1.0
 x145_v2_t2 bottleneck_x145 0.6371008805550781
 x146_v2_t2 obj 0.022863086789624478
 x146_v2_t2 one_v2 1.0
 x146_v2_t2 teammax_t2 1.0
 x146_v2_t2 teammin_t2 -1.0
 x146_v2_t2 slots_t2 -1.0
 x146_v2_t2 window_x146 1.0
 x146_v2_t2 bottleneck_x146 0.6371008805550781
 x147_v2_t2 obj 0.022863086789624478
 x147_v2_t2 one_v2 1.0
 x147_v2_t2 teammax_t2 1.0
 x147_v2_t2 teammin_t2 -1.0
 x147_v2_t2 slots_t2 -1.0
 x147_v2_t2 window_x147 1.0
 x147_v2_t2 bottleneck_x147 0.6371008805550781
 x148_v2_t2 obj 0.022863086789624478
 x148_v2_t2 one_v2 1.0
 x148_v2_t2 teammax_t2 1.0
 x148_v2_t2 teammin_t2 -1.0
 x148_v2_t2 slots_t2 -1.0
 x148_v2_t2 window_x148 1.0
 x148_v2_t2 bottleneck_x148 0.6371008805550781
 x149_v2_t2 obj 0.022863086789624478
 x149_v2_t2 one_v2 1.0
 x149_v2_t2 teammax_t2 1.0
 x149_v2_t2 teammin_t2 -1.0
 x149_v2_t2 slots_t2 -1.0
 x149_v2_t2 window_x149 1.0
 x149_v2_t2 bottleneck_x149 0.6371008805550781
 x150_v2_t2 obj 0.022863086789624478
 x150_v2_t2 one_v2 1.0
 x150_v2_t2 teammax_t2 1.0
 x150_v2_t2 teammin_t2 -1.0
 x150_v2_t2 slots_t2 -1.0
 x150_v2_t2 window_x150 1.0
 x150_v2_t2 bottleneck_x150 0.6371008805550781
 x151_v2_t2 obj 0.022863086789624478
 x151_v2_t2 one_v2 1.0
 x151_v2_t2 teammax_t2 1.0
 x151_v2_t2 teammin_t2 -1.0
 x151_v2_t2 slots_t2 -1.0
 x151_v2_t2 window_x151 1.0
 x151_v2_t2 bottleneck_x151 0.6371008805550781
 x152_v3_t2 obj 0.04141518235899366
 x152_v3_t2 one_v3 1.0
 x152_v3_t2 teammax_t2 1.0
 x152_v3_t2 teammin_t2 -1.0
 x152_v3_t2 slots_t2 -1.0
 x152_v3_t2 window_x152 1.0
 x152_v3_t2 bottleneck_x152 0.7298289807917171
 x153_v3_t2 obj 0.04141518235899366
 x153_v3_t2 one_v3 1.0
 x153_v3_t2 teammax_t2 1.0
 x153_v3_t2 teammin_t2 -1.0
 x153_v3_t2 slots_t2 -1.0
 x153_v3_t2 window_x153 1.0
 x153_v3_t2 bottleneck_x153 0.7298289807917171
 x154_v3_t2 obj 0.04141518235899366
 x154_v3_t2 one_v3 1.0
 x154_v3_t2 teammax_t2 1.0
 x154_v3_t2 teammin_t2 -1.0
 x154_v3_t2 slots_t2 -1.0
 x154_v3_t2 window_x154 1.0
 x154_v3_t2 bottleneck_x154 0.7298289807917171
 x155_v3_t2 obj 0.04141518235899366
 x155_v3_t2 one_v3 1.0
 x155_v3_t2 teammax_t2 1.0
 x155_v3_t2 teammin_t2 -1.0
 x155_v3_t2 slots_t2 -1.0
 x155_v3_t2 window_x155 1.0
 x155_v3_t2 bottleneck_x155 0.7298289807917171
 x156_v3_t2 obj 0.04141518235899366
 x156_v3_t2 one_v3 1.0
 x156_v3_t2 teammax_t2 1.0
 x156_v3_t2 teammin_t2 -1.0
 x156_v3_t2 slots_t2 -1.0
 x156_v3_t2 window_x156 1.0
 x156_v3_t2 bottleneck_x156 0.7298289807917171
 x157_v3_t2 obj 0.04141518235899366
 x157_v3_t2 one_v3 1.0
 x157_v3_t2 teammax_t2 1.0
 x157_v3_t2 teammin_t2 -1.0
 x157_v3_t2 slots_t2 -1.0
 x157_v3_t2 window_x157 1.0
 x157_v3_t2 bottleneck_x157 0.7298289807917171
 x158_v3_t2 obj 0.04141518235899366
 x158_v3_t2 one_v3 1.0
 x158_v3_t2 teammax_t2 1.0
 x158_v3_t2 teammin_t2 -1.0
 x158_v3_t2 slots_t2 -1.0
 x158_v3_t2 window_x158 1.0
 x158_v3_t2 bottleneck_x158 0.7298289807917171
 x159_v3_t2 obj 0.04141518235899366
 x159_v3_t2 one_v3 1.0
 x159_v3_t2 teammax_t2 1.0
 x159_v3_t2 teammin_t2 -1.0
 x159_v3_t2 slots_t2 -1.0
 x159_v3_t2 window_x159 1.0
 x159_v3_t2 bottleneck_x159 0.7298289807917171
 x160_v3_t2 obj 0.04141518235899366
 x160_v3_t2 one_v3 1.0
 x160_v3_t2 teammax_t2 1.0
 x160_v3_t2 teammin_t2 -1.0
 x160_v3_t2 slots_t2 -1.0
 x160_v3_t2 window_x160 1.0
 x160_v3_t2 bottleneck_x160 0.7298289807917171
 x161_v3_t2 obj 0.04141518235899366
 x161_v3_t2 one_v3 1.0
 x161_v3_t2 teammax_t2 1.0
 x161_v3_t2 teammin_t2 -1.0
 x161_v3_t2 slots_t2 -1.0
 x161_v3_t2 window_x161 1.0
 x161_v3_t2 bottleneck_x161 0.7298289807917171
 x162_v3_t2 obj 0.04141518235899366
 x162_v3_t2 one_v3 1.0
 x162_v3_t2 teammax_t2 1.0
 x162_v3_t2 teammin_t2 -1.0
 x162_v3_t2 slots_t2 -1.0
 x162_v3_t2 window_x162 1.0
 x162_v3_t2 bottleneck_x162 0.7298289807917171
 x163_v4_t2 obj 0.9932763815763196
 x163_v4_t2 one_v4 1.0
 x163_v4_t2 teammax_t2 1.0
 x163_v4_t2 teammin_t2 -1.0
 x163_v4_t2 slots_t2 -1.0
 x163_v4_t2 window_x163 1.0
 x163_v4_t2 bottleneck_x163 0.8141504403758771
 x164_v4_t2 obj 0.14598885218270027
 x164_v4_t2 one_v4 1.0
 x164_v4_t2 teammax_t2 1.0
 x164_v4_t2 teammin_t2 -1.0
 x164_v4_t2 slots_t2 -1.0
 x164_v4_t2 window_x164 1.0
 x164_v4_t2 bottleneck_x164 0.8172807980182647
 x165_v4_t2 obj 0.9684533272133168
 x165_v4_t2 one_v4 1.0
 x165_v4_t2 teammax_t2 1.0
 x165_v4_t2 teammin_t2 -1.0
 x165_v4_t2 slots_t2 -1.0
 x165_v4_t2 window_x165 1.0
 x165_v4_t2 bottleneck_x165 0.8147866746615364
 x166_v4_t2 obj 0.9407542935450988
 x166_v4_t2 one_v4 1.0
 x166_v4_t2 teammax_t2 1.0
 x166_v4_t2 teammin_t2 -1.0
 x166_v4_t2 slots_t2 -1.0
 x166_v4_t2 window_x166 1.0
 x166_v4_t2 bottleneck_x166 0.8147160870844892
 x167_v4_t2 obj 0.9880595923499013
 x167_v4_t2 one_v4 1.0
 x167_v4_t2 teammax_t2 1.0
 x167_v4_t2 teammin_t2 -1.0
 x167_v4_t2 slots_t2 -1.0
 x167_v4_t2 window_x167 1.0
 x167_v4_t2 bottleneck_x167 0.8141483439425405
 x168_v4_t2 obj 0.965938121417528
 x168_v4_t2 one_v4 1.0
 x168_v4_t2 teammax_t2 1.0
 x168_v4_t2 teammin_t2 -1.0
 x168_v4_t2 slots_t2 -1.0
 x168_v4_t2 window_x168 1.0
 x168_v4_t2 bottleneck_x168 0.8147548442664406
 x169_v4_t2 obj 0.013874543442633742
 x169_v4_t2 one_v4 1.0
 x169_v4_t2 teammax_t2 1.0
 x169_v4_t2 teammin_t2 -1.0
 x169_v4_t2 slots_t2 -1.0
 x169_v4_t2 window_x169 1.0
 x169_v4_t2 bottleneck_x169 0.8834201710768597
 x170_v4_t2 obj 1.0
 x170_v4_t2 one_v4 1.0
 x170_v4_t2 teammax_t2 1.0
 x170_v4_t2 teammin_t2 -1.0
 x170_v4_t2 slots_t2 -1.0
 x170_v4_t2 window_x170 1.0
 x170_v4_t2 bottleneck_x170 0.8141389090483948
 x171_v4_t2 obj 0.9726278022453025
 x171_v4_t2 one_v4 1.0
 x171_v4_t2 teammax_t2 1.0
 x171_v4_t2 teammin_t2 -1.0
 x171_v4_t2 slots_t2 -1.0
 x171_v4_t2 window_x171 1.0
 x171_v4_t2 bottleneck_x171 0.8147616514091611
 x172_v4_t2 obj 0.9817146773996311
 x172_v4_t2 one_v4 1.0
 x172_v4_t2 teammax_t2 1.0
 x172_v4_t2 teammin_t2 -1.0
 x172_v4_t2 slots_t2 -1.0
 x172_v4_t2 window_x172 1.0
 x172_v4_t2 bottleneck_x172 0.8148305157528208
 x173_v5_t2 obj 0.028002992694900527
 x173_v5_t2 one_v5 1.0
 x173_v5_t2 teammax_t2 1.0
 x173_v5_t2 teammin_t2 -1.0
 x173_v5_t2 slots_t2 -1.0
 x173_v5_t2 window_x173 1.0
 x173_v5_t2 bottleneck_x173 0.7640497899471601
 x174_v5_t2 obj 0.028002992694900527
 x174_v5_t2 one_v5 1.0
 x174_v5_t2 teammax_t2 1.0
 x174_v5_t2 teammin_t2 -1.0
 x174_v5_t2 slots_t2 -1.0
 x174_v5_t2 window_x174 1.0
 x174_v5_t2 bottleneck_x174 0.7640497899471601
 x175_v5_t2 obj 0.028002992694900527
 x175_v5_t2 one_v5 1.0
 x175_v5_t2 teammax_t2 1.0
 x175_v5_t2 teammin_t2 -1.0
 x175_v5_t2 slots_t2 -1.0
 x175_v5_t2 window_x175 1.0
 x175_v5_t2 bottleneck_x175 0.7640497899471601
 x176_v5_t2 obj 0.028002992694900527
 x176_v5_t2 one_v5 1.0
 x176_v5_t2 teammax_t2 1.0
 x176_v5_t2 teammin_t2 -1.0
 x176_v5_t2 slots_t2 -1.0
 x176_v5_t2 window_x176 1.0
 x176_v5_t2 bottleneck_x176 0.7640497899471601
 x177_v5_t2 obj 0.028002992694900527
 x177_v5_t2 one_v5 1.0
 x177_v5_t2 teammax_t2 1.0
 x177_v5_t2 teammin_t2 -1.0
 x177_v5_t2 slots_t2 -1.0
 x177_v5_t2 window_x177 1.0
 x177_v5_t2 bottleneck_x177 0.7640497899471601
 x178_v5_t2 obj 0.028002992694900527
 x178_v5_t2 one_v5 1.0
 x178_v5_t2 teammax_t2 1.0
 x178_v5_t2 teammin_t2 -1.0
 x178_v5_t2 slots_t2 -1.0
 x178_v5_t2 window_x178 1.0
 x178_v5_t2 bottleneck_x178 0.7640497899471601
 x179_v5_t2 obj 0.028002992694900527
 x179_v5_t2 one_v5 1.0
 x179_v5_t2 teammax_t2 1.0
 x179_v5_t2 teammin_t2 -1.0
 x179_v5_t2 slots_t2 -1.0
 x179_v5_t2 window_x179 1.0
 x179_v5_t2 bottleneck_x179 0.7640497899471601
 x180_v5_t2 obj 0.028002992694900527
 x180_v5_t2 one_v5 1.0
 x180_v5_t2 teammax_t2 1.0
 x180_v5_t2 teammin_t2 -1.0
 x180_v5_t2 slots_t2 -1.0
 x180_v5_t2 window_x180 1.0
 x180_v5_t2 bottleneck_x180 0.7640497899471601
 x181_v5_t2 obj 0.028002992694900527
 x181_v5_t2 one_v5 1.0
 x181_v5_t2 teammax_t2 1.0
 x181_v5_t2 teammin_t2 -1.0
 x181_v5_t2 slots_t2 -1.0
 x181_v5_t2 window_x181 1.0
 x181_v5_t2 bottleneck_x181 0.7640497899471601
 x182_v5_t2 obj 0.028002992694900527
 x182_v5_t2 one_v5 1.0
 x182_v5_t2 teammax_t2 1.0
 x182_v5_t2 teammin_t2 -1.0
 x182_v5_t2 slots_t2 -1.0
 x182_v5_t2 window_x182 1.0
 x182_v5_t2 bottleneck_x182 0.7640497899471601
 x183_v0_t3 obj 0.022120600159770278
 x183_v0_t3 one_v0 1.0
 x183_v0_t3 teammax_t3 1.0
 x183_v0_t3 teammin_t3 -1.0
 x183_v0_t3 slots_t3 -1.0
 x183_v0_t3 window_x183 1.0
 x183_v0_t3 bottleneck_x183 0.7983870843324687
 x184_v0_t3 obj 0.03368403757308937
 x184_v0_t3 one_v0 1.0
 x184_v0_t3 teammax_t3 1.0
 x184_v0_t3 teammin_t3 -1.0
 x184_v0_t3 slots_t3 -1.0
 x184_v0_t3 window_x184 1.0
 x184_v0_t3 bottleneck_x184 0.7858160312337565
 x185_v0_t3 obj 0.03368403757308937
 x185_v0_t3 one_v0 1.0
 x185_v0_t3 teammax_t3 1.0
 x185_v0_t3 teammin_t3 -1.0
 x185_v0_t3 slots_t3 -1.0
 x185_v0_t3 window_x185 1.0
 x185_v0_t3 bottleneck_x185 0.7858160312337565
 x186_v0_t3 obj 0.03368403757308937
 x186_v0_t3 one_v0 1.0
 x186_v0_t3 teammax_t3 1.0
 x186_v0_t3 teammin_t3 -1.0
 x186_v0_t3 slots_t3 -1.0
 x186_v0_t3 window_x186 1.0
 x186_v0_t3 bottleneck_x186 0.7858160312337565
 x187_v0_t3 obj 0.03368403757308937
 x187_v0_t3 one_v0 1.0
 x187_v0_t3 teammax_t3 1.0
 x187_v0_t3 teammin_t3 -1.0
 x187_v0_t3 slots_t3 -1.0
 x187_v0_t3 window_x187 1.0
 x187_v0_t3 bottleneck_x187 0.7858160312337565
 x188_v0_t3 obj 0.03368403757308937
 x188_v0_t3 one_v0 1.0
 x188_v0_t3 teammax_t3 1.0
 x188_v0_t3 teammin_t3 -1.0
 x188_v0_t3 slots_t3 -1.0
 x188_v0_t3 window_x188 1.0
 x188_v0_t3 bottleneck_x188 0.7858160312337565
 x189_v0_t3 obj 0.03368403757308937
 x189_v0_t3 one_v0 1.0
 x189_v0_t3 teammax_t3 1.0
 x189_v0_t3 teammin_t3 -1.0
 x189_v0_t3 slots_t3 -1.0
 x189_v0_t3 window_x189 1.0
 x189_v0_t3 bottleneck_x189 0.7858160312337565
 x190_v0_t3 obj 0.03368403757308937
 x190_v0_t3 one_v0 1.0
 x190_v0_t3 teammax_t3 1.0
 x190_v0_t3 teammin_t3 -1.0
 x190_v0_t3 slots_t3 -1.0
 x190_v0_t3 window_x190 1.0
 x190_v0_t3 bottleneck_x190 0.7858160312337565
 x191_v1_t3 obj 0.956667723245349
 x191_v1_t3 one_v1 1.0
 x191_v1_t3 teammax_t3 1.0
 x191_v1_t3 teammin_t3 -1.0
 x191_v1_t3 slots_t3 -1.0
 x191_v1_t3 window_x191 1.0
 x191_v1_t3 bottleneck_x191 0.5439988349024445
 x192_v1_t3 obj 0.5277371615664669
 x192_v1_t3 one_v1 1.0
 x192_v1_t3 teammax_t3 1.0
 x192_v1_t3 teammin_t3 -1.0
 x192_v1_t3 slots_t3 -1.0
 x192_v1_t3 window_x192 1.0
 x192_v1_t3 bottleneck_x192 0.5388176207002723
 x193_v1_t3 obj 0.7416519745929432
 x193_v1_t3 one_v1 1.0
 x193_v1_t3 teammax_t3 1.0
 x193_v1_t3 teammin_t3 -1.0
 x193_v1_t3 slots_t3 -1.0
 x193_v1_t3 window_x193 1.0
 x193_v1_t3 bottleneck_x193 0.5465452154979431
 x194_v1_t3 obj 0.42232893076312134
 x194_v1_t3 one_v1 1.0
 x194_v1_t3 teammax_t3 1.0
 x194_v1_t3 teammin_t3 -1.0
 x194_v1_t3 slots_t3 -1.0
 x194_v1_t3 window_x194 1.0
 x194_v1_t3 bottleneck_x194 0.5508091268487849
 x195_v1_t3 obj 0.8065762130510256
 x195_v1_t3 one_v1 1.0
 x195_v1_t3 teammax_t3 1.0
 x195_v1_t3 teammin_t3 -1.0
 x195_v1_t3 slots_t3 -1.0
 x195_v1_t3 window_x195 1.0
 x195_v1_t3 bottleneck_x195 0.5449434478320869
 x196_v1_t3 obj 0.3639626838128849
 x196_v1_t3 one_v1 1.0
 x196_v1_t3 teammax_t3 1.0
 x196_v1_t3 teammin_t3 -1.0
 x196_v1_t3 slots_t3 -1.0
 x196_v1_t3 window_x196 1.0
 x196_v1_t3 bottleneck_x196 0.5515105025378753
 x197_v1_t3 obj 0.3769550389544491
 x197_v1_t3 one_v1 1.0
 x197_v1_t3 teammax_t3 1.0
 x197_v1_t3 teammin_t3 -1.0
 x197_v1_t3 slots_t3 -1.0
 x197_v1_t3 window_x197 1.0
 x197_v1_t3 bottleneck_x197 0.5510451310892526
 x198_v1_t3 obj 0.42098889575396486
 x198_v1_t3 one_v1 1.0
 x198_v1_t3 teammax_t3 1.0
 x198_v1_t3 teammin_t3 -1.0
 x198_v1_t3 slots_t3 -1.0
 x198_v1_t3 window_x198 1.0
 x198_v1_t3 bottleneck_x198 0.5501551322109642
 x199_v1_t3 obj 0.6156354734649921
 x199_v1_t3 one_v1 1.0
 x199_v1_t3 teammax_t3 1.0
 x199_v1_t3 teammin_t3 -1.0
 x199_v1_t3 slots_t3 -1.0
 x199_v1_t3 window_x199 1.0
 x199_v1_t3 bottleneck_x199 0.5465414728677367
 x200_v1_t3 obj 0.5038726336961121
 x200_v1_t3 one_v1 1.0
 x200_v1_t3 teammax_t3 1.0
 x200_v1_t3 teammin_t3 -1.0
 x200_v1_t3 slots_t3 -1.0
 x200_v1_t3 window_x200 1.0
 x200_v1_t3 bottleneck_x200 0.5478477711126426
 x201_v1_t3 obj 0.6328052525725519
 x201_v1_t3 one_v1 1.0
 x201_v1_t3 teammax_t3 1.0
 x201_v1_t3 teammin_t3 -1.0
 x201_v1_t3 slots_t3 -1.0
 x201_v1_t3 window_x201 1.0
 x201_v1_t3 bottleneck_x201 0.5478484208858481
 x202_v1_t3 obj 0.6203733206265707
 x202_v1_t3 one_v1 1.0
 x202_v1_t3 teammax_t3 1.0
 x202_v1_t3 teammin_t3 -1.0
 x202_v1_t3 slots_t3 -1.0
 x202_v1_t3 window_x202 1.0
 x202_v1_t3 bottleneck_x202 0.5477069830363724
 x203_v2_t3 obj 0.08368632824489543
 x203_v2_t3 one_v2 1.0
 x203_v2_t3 teammax_t3 1.0
 x203_v2_t3 teammin_t3 -1.0
 x203_v2_t3 slots_t3 -1.0
 x203_v2_t3 window_x203 1.0
 x203_v2_t3 bottleneck_x203 0.5809545220926892
 x204_v2_t3 obj 0.08368632824489543
 x204_v2_t3 one_v2 1.0
 x204_v2_t3 teammax_t3 1.0
 x204_v2_t3 teammin_t3 -1.0
 x204_v2_t3 slots_t3 -1.0
 x204_v2_t3 window_x204 1.0
 x204_v2_t3 bottleneck_x204 0.5809545220926892
 x205_v2_t3 obj 0.08368632824489543
 x205_v2_t3 one_v2 1.0
 x205_v2_t3 teammax_t3 1.0
 x205_v2_t3 teammin_t3 -1.0
 x205_v2_t3 slots_t3 -1.0
 x205_v2_t3 window_x205 1.0
 x205_v2_t3 bottleneck_x205 0.5809545220926892
 x206_v2_t3 obj 0.08368632824489543
 x206_v2_t3 one_v2 1.0
 x206_v2_t3 teammax_t3 1.0
 x206_v2_t3 teammin_t3 -1.0
 x206_v2_t3 slots_t3 -1.0
 x206_v2_t3 window_x206 1.0
 x206_v2_t3 bottleneck_x206 0.5809545220926892
 x207_v2_t3 obj 0.08368632824489543
 x207_v2_t3 one_v2 1.0
 x207_v2_t3 teammax_t3 1.0
 x207_v2_t3 teammin_t3 -1.0
 x207_v2_t3 slots_t3 -1.0
 x207_v2_t3 window_x207 1.0
 x207_v2_t3 bottleneck_x207 0.5809545220926892
 x208_v2_t3 obj 0.08368632824489543
 x208_v2_t3 one_v2 1.0
 x208_v2_t3 teammax_t3 1.0
 x208_v2_t3 teammin_t3 -1.0
 x208_v2_t3 slots_t3 -1.0
 x208_v2_t3 window_x208 1.0
 x208_v2_t3 bottleneck_x208 0.5809545220926892
 x209_v2_t3 obj 0.08368632824489543
 x209_v2_t3 one_v2 1.0
 x209_v2_t3 teammax_t3 1.0
 x209_v2_t3 teammin_t3 -1.0
 x209_v2_t3 slots_t3 -1.0
 x209_v2_t3 window_x209 1.0
 x209_v2_t3 bottleneck_x209 0.5809545220926892
 x210_v2_t3 obj 0.08368632824489543
 x210_v2_t3 one_v2 1.0
 x210_v2_t3 teammax_t3 1.0
 x210_v2_t3 teammin_t3 -1.0
 x210_v2_t3 slots_t3 -1.0
 x210_v2_t3 window_x210 1.0
 x210_v2_t3 bottleneck_x210 0.5809545220926892
 x211_v2_t3 obj 0.08368632824489543
 x211_v2_t3 one_v2 1.0
 x211_v2_t3 teammax_t3 1.0
 x211_v2_t3 teammin_t3 -1.0
 x211_v2_t3 slots_t3 -1.0
 x211_v2_t3 window_x211 1.0
 x211_v2_t3 bottleneck_x211 0.5809545220926892
 x212_v2_t3 obj 0.08368632824489543
 x212_v2_t3 one_v2 1.0
 x212_v2_t3 teammax_t3 1.0
 x212_v2_t3 teammin_t3 -1.0
 x212_v2_t3 slots_t3 -1.0
 x212_v2_t3 window_x212 1.0
 x212_v2_t3 bottleneck_x212 0.5809545220926892
 x213_v3_t3 obj 0.09655750918488565
 x213_v3_t3 one_v3 1.0
 x213_v3_t3 teammax_t3 1.0
 x213_v3_t3 teammin_t3 -1.0
 x213_v3_t3 slots_t3 -1.0
 x213_v3_t3 window_x213 1.0
 x213_v3_t3 bottleneck_x213 0.6827119580931129
 x214_v3_t3 obj 0.09655750918488565
 x214_v3_t3 one_v3 1.0
 x214_v3_t3 teammax_t3 1.0
 x214_v3_t3 teammin_t3 -1.0
 x214_v3_t3 slots_t3 -1.0
 x214_v3_t3 window_x214 1.0
 x214_v3_t3 bottleneck_x214 0.6827119580931129
 x215_v3_t3 obj 0.09655750918488565
 x215_v3_t3 one_v3 1.0
 x215_v3_t3 teammax_t3 1.0
 x215_v3_t3 teammin_t3 -1.0
 x215_v3_t3 slots_t3 -1.0
 x215_v3_t3 window_x215 1.0
 x215_v3_t3 bottleneck_x215 0.6827119580931129
 x216_v3_t3 obj 0.09655750918488565
 x216_v3_t3 one_v3 1.0
 x216_v3_t3 teammax_t3 1.0
 x216_v3_t3 teammin_t3 -1.0
 x216_v3_t3 slots_t3 -1.0
 x216_v3_t3 window_x216 1.0
 x216_v3_t3 bottleneck_x216 0.6827119580931129
 x217_v3_t3 obj 0.09655750918488565
 x217_v3_t3 one_v3 1.0
 x217_v3_t3 teammax_t3 1.0
 x217_v3_t3 teammin_t3 -1.0
 x217_v3_t3 slots_t3 -1.0
 x217_v3_t3 window_x217 1.0
 x217_v3_t3 bottleneck_x217 0.6827119580931129
 x218_v3_t3 obj 0.09655750918488565
 x218_v3_t3 one_v3 1.0
 x218_v3_t3 teammax_t3 1.0
 x218_v3_t3 teammin_t3 -1.0
 x218_v3_t3 slots_t3 -1.0
 x218_v3_t3 window_x218 1.0
 x218_v3_t3 bottleneck_x218 0.6827119580931129
 x219_v3_t3 obj 0.09655750918488565
 x219_v3_t3 one_v3 1.0
 x219_v3_t3 teammax_t3 1.0
 x219_v3_t3 teammin_t3 -1.0
 x219_v3_t3 slots_t3 -1.0
 x219_v3_t3 window_x219 1.0
 x219_v3_t3 bottleneck_x219 0.6827119580931129
 x220_v3_t3 obj 0.09655750918488565
 x220_v3_t3 one_v3 1.0
 x220_v3_t3 teammax_t3 1.0
 x220_v3_t3 teammin_t3 -1.0
 x220_v3_t3 slots_t3 -1.0
 x220_v3_t3 window_x220 1.0
 x220_v3_t3 bottleneck_x220 0.6827119580931129
 x221_v3_t3 obj 0.09655750918488565
 x221_v3_t3 one_v3 1.0
 x221_v3_t3 teammax_t3 1.0
 x221_v3_t3 teammin_t3 -1.0
 x221_v3_t3 slots_t3 -1.0
 x221_v3_t3 window_x221 1.0
 x221_v3_t3 bottleneck_x221 0.6827119580931129
 x222_v3_t3 obj 0.09655750918488565
 x222_v3_t3 one_v3 1.0
 x222_v3_t3 teammax_t3 1.0
 x222_v3_t3 teammin_t3 -1.0
 x222_v3_t3 slots_t3 -1.0
 x222_v3_t3 window_x222 1.0
 x222_v3_t3 bottleneck_x222 0.6827119580931129
 x223_v3_t3 obj 0.09655750918488565
 x223_v3_t3 one_v3 1.0
 x223_v3_t3 teammax_t3 1.0
 x223_v3_t3 teammin_t3 -1.0
 x223_v3_t3 slots_t3 -1.0
 x223_v3_t3 window_x223 1.0
 x223_v3_t3 bottleneck_x223 0.6827119580931129
 x224_v3_t3 obj 0.09655750918488565
 x224_v3_t3 one_v3 1.0
 x224_v3_t3 teammax_t3 1.0
 x224_v3_t3 teammin_t3 -1.0
 x224_v3_t3 slots_t3 -1.0
 x224_v3_t3 window_x224 1.0
 x224_v3_t3 bottleneck_x224 0.6827119580931129
 x225_v4_t3 obj 0.5576380108014178
 x225_v4_t3 one_v4 1.0
 x225_v4_t3 teammax_t3 1.0
 x225_v4_t3 teammin_t3 -1.0
 x225_v4_t3 slots_t3 -1.0
 x225_v4_t3 window_x225 1.0
 x225_v4_t3 bottleneck_x225 0.7625651551199524
 x226_v4_t3 obj 0.3463637852384371
 x226_v4_t3 one_v4 1.0
 x226_v4_t3 teammax_t3 1.0
 x226_v4_t3 teammin_t3 -1.0
 x226_v4_t3 slots_t3 -1.0
 x226_v4_t3 window_x226 1.0
 x226_v4_t3 bottleneck_x226 0.7510563477700483
 x227_v4_t3 obj 0.41009408217860405
 x227_v4_t3 one_v4 1.0
 x227_v4_t3 teammax_t3 1.0
 x227_v4_t3 teammin_t3 -1.0
 x227_v4_t3 slots_t3 -1.0
 x227_v4_t3 window_x227 1.0
 x227_v4_t3 bottleneck_x227 0.7657296951912472
 x228_v4_t3 obj 0.4026591349491898
 x228_v4_t3 one_v4 1.0
 x228_v4_t3 teammax_t3 1.0
 x228_v4_t3 teammin_t3 -1.0
 x228_v4_t3 slots_t3 -1.0
 x228_v4_t3 window_x228 1.0
 x228_v4_t3 bottleneck_x228 0.7657945592617706
 x229_v4_t3 obj 0.6874456825272698
 x229_v4_t3 one_v4 1.0
 x229_v4_t3 teammax_t3 1.0
 x229_v4_t3 teammin_t3 -1.0
 x229_v4_t3 slots_t3 -1.0
 x229_v4_t3 window_x229 1.0
 x229_v4_t3 bottleneck_x229 0.7615531916113065
 x230_v4_t3 obj 0.6982102957661591
 x230_v4_t3 one_v4 1.0
 x230_v4_t3 teammax_t3 1.0
 x230_v4_t3 teammin_t3 -1.0
 x230_v4_t3 slots_t3 -1.0
 x230_v4_t3 window_x230 1.0
 x230_v4_t3 bottleneck_x230 0.7614123801892293
 x231_v4_t3 obj 0.024778477517534495
 x231_v4_t3 one_v4 1.0
 x231_v4_t3 teammax_t3 1.0
 x231_v4_t3 teammin_t3 -1.0
 x231_v4_t3 slots_t3 -1.0
 x231_v4_t3 window_x231 1.0
 x231_v4_t3 bottleneck_x231 0.838565900155895
 x232_v4_t3 obj 0.6033131002781393
 x232_v4_t3 one_v4 1.0
 x232_v4_t3 teammax_t3 1.0
 x232_v4_t3 teammin_t3 -1.0
 x232_v4_t3 slots_t3 -1.0
 x232_v4_t3 window_x232 1.0
 x232_v4_t3 bottleneck_x232 0.7620499654233499
 x233_v4_t3 obj 0.5959693935675527
 x233_v4_t3 one_v4 1.0
 x233_v4_t3 teammax_t3 1.0
 x233_v4_t3 teammin_t3 -1.0
 x233_v4_t3 slots_t3 -1.0
 x233_v4_t3 window_x233 1.0
 x233_v4_t3 bottleneck_x233 0.7620812871330207
 x234_v4_t3 obj 0.40814093816296504
 x234_v4_t3 one_v4 1.0
 x234_v4_t3 teammax_t3 1.0
 x234_v4_t3 teammin_t3 -1.0
 x234_v4_t3 slots_t3 -1.0
 x234_v4_t3 window_x234 1.0
 x234_v4_t3 bottleneck_x234 0.7657948529302384
 x235_v5_t3 obj 0.07334607718547495
 x235_v5_t3 one_v5 1.0
 x235_v5_t3 teammax_t3 1.0
 x235_v5_t3 teammin_t3 -1.0
 x235_v5_t3 slots_t3 -1.0
 x235_v5_t3 window_x235 1.0
 x235_v5_t3 bottleneck_x235 0.7198210376520152
 x236_v5_t3 obj 0.07334607718547495
 x236_v5_t3 one_v5 1.0
 x236_v5_t3 teammax_t3 1.0
 x236_v5_t3 teammin_t3 -1.0
 x236_v5_t3 slots_t3 -1.0
 x236_v5_t3 window_x236 1.0
 x236_v5_t3 bottleneck_x236 0.7198210376520152
 x237_v5_t3 obj 0.07334607718547495
 x237_v5_t3 one_v5 1.0
 x237_v5_t3 teammax_t3 1.0
 x237_v5_t3 teammin_t3 -1.0
 x237_v5_t3 slots_t3 -1.0
 x237_v5_t3 window_x237 1.0
 x237_v5_t3 bottleneck_x237 0.7198210376520152
 x238_v5_t3 obj 0.07334607718547495
 x238_v5_t3 one_v5 1.0
 x238_v5_t3 teammax_t3 1.0
 x238_v5_t3 teammin_t3 -1.0
 x238_v5_t3 slots_t3 -1.0
 x238_v5_t3 window_x238 1.0
 x238_v5_t3 bottleneck_x238 0.7198210376520152
 x239_v5_t3 obj 0.07334607718547495
 x239_v5_t3 one_v5 1.0
 x239_v5_t3 teammax_t3 1.0
 x239_v5_t3 teammin_t3 -1.0
 x239_v5_t3 slots_t3 -1.0
 x239_v5_t3 window_x239 1.0
 x239_v5_t3 bottleneck_x239 0.7198210376520152
 x240_v5_t3 obj 0.07334607718547495
 x240_v5_t3 one_v5 1.0
 x240_v5_t3 teammax_t3 1.0
 x240_v5_t3 teammin_t3 -1.0
 x240_v5_t3 slots_t3 -1.0
 x240_v5_t3 window_x240 1.0
 x240_v5_t3 bottleneck_x240 0.7198210376520152
 x241_v5_t3 obj 0.07334607718547495
 x241_v5_t3 one_v5 1.0
 x241_v5_t3 teammax_t3 1.0
 x241_v5_t3 teammin_t3 -1.0
 x241_v5_t3 slots_t3 -1.0
 x241_v5_t3 window_x241 1.0
 x241_v5_t3 bottleneck_x241 0.7198210376520152
 x242_v5_t3 obj 0.07334607718547495
 x242_v5_t3 one_v5 1.0
 x242_v5_t3 teammax_t3 1.0
 x242_v5_t3 teammin_t3 -1.0
 x242_v5_t3 slots_t3 -1.0
 x242_v5_t3 window_x242 1.0
 x242_v5_t3 bottleneck_x242 0.7198210376520152
 x243_v5_t3 obj 0.07334607718547495
 x243_v5_t3 one_v5 1.0
 x243_v5_t3 teammax_t3 1.0
 x243_v5_t3 teammin_t3 -1.0
 x243_v5_t3 slots_t3 -1.0
 x243_v5_t3 window_x243 1.0
 x243_v5_t3 bottleneck_x243 0.7198210376520152
 x244_v5_t3 obj 0.07334607718547495
 x244_v5_t3 one_v5 1.0
 x244_v5_t3 teammax_t3 1.0
 x244_v5_t3 teammin_t3 -1.0
 x244_v5_t3 slots_t3 -1.0
 x244_v5_t3 window_x244 1.0
 x244_v5_t3 bottleneck_x244 0.7198210376520152
 x245_v0_t0 obj 0.011189885246220527
 x245_v0_t0 one_v0 1.0
 x245_v0_t0 teammax_t0 1.0
 x245_v0_t0 teammin_t0 -1.0
 x245_v0_t0 slots_t0 -1.0
 x245_v0_t0 window_x245 1.0
 x245_v0_t0 bottleneck_x245 0.9176917391111055
 x246_v0_t0 obj 0.5436709787992532
 x246_v0_t0 one_v0 1.0
 x246_v0_t0 teammax_t0 1.0
 x246_v0_t0 teammin_t0 -1.0
 x246_v0_t0 slots_t0 -1.0
 x246_v0_t0 window_x246 1.0
 x246_v0_t0 bottleneck_x246 0.6580680721690852
 x247_v0_t0 obj 0.1623793137005443
 x247_v0_t0 one_v0 1.0
 x247_v0_t0 teammax_t0 1.0
 x247_v0_t0 teammin_t0 -1.0
 x247_v0_t0 slots_t0 -1.0
 x247_v0_t0 window_x247 1.0
 x247_v0_t0 bottleneck_x247 0.6608947801307683
 x248_v0_t0 obj 0.5436709787992532
 x248_v0_t0 one_v0 1.0
 x248_v0_t0 teammax_t0 1.0
 x248_v0_t0 teammin_t0 -1.0
 x248_v0_t0 slots_t0 -1.0
 x248_v0_t0 window_x248 1.0
 x248_v0_t0 bottleneck_x248 0.6580680721690852
 x249_v0_t0 obj 0.1623793137005443
 x249_v0_t0 one_v0 1.0
 x249_v0_t0 teammax_t0 1.0
 x249_v0_t0 teammin_t0 -1.0
 x249_v0_t0 slots_t0 -1.0
 x249_v0_t0 window_x249 1.0
 x249_v0_t0 bottleneck_x249 0.6608947801307683
 x250_v1_t0 obj 0.05509882949259789
 x250_v1_t0 one_v1 1.0
 x250_v1_t0 teammax_t0 1.0
 x250_v1_t0 teammin_t0 -1.0
 x250_v1_t0 slots_t0 -1.0
 x250_v1_t0 window_x250 1.0
 x250_v1_t0 bottleneck_x250 0.7329294958542565
 x251_v1_t0 obj 0.05509882949259789
 x251_v1_t0 one_v1 1.0
 x251_v1_t0 teammax_t0 1.0
 x251_v1_t0 teammin_t0 -1.0
 x251_v1_t0 slots_t0 -1.0
 x251_v1_t0 window_x251 1.0
 x251_v1_t0 bottleneck_x251 0.7329294958542565
 x252_v1_t0 obj 0.05509882949259789
 x252_v1_t0 one_v1 1.0
 x252_v1_t0 teammax_t0 1.0
 x252_v1_t0 teammin_t0 -1.0
 x252_v1_t0 slots_t0 -1.0
 x252_v1_t0 window_x252 1.0
 x252_v1_t0 bottleneck_x252 0.7329294958542565
 x253_v1_t0 obj 0.05509882949259789
 x253_v1_t0 one_v1 1.0
 x253_v1_t0 teammax_t0 1.0
 x253_v1_t0 teammin_t0 -1.0
 x253_v1_t0 slots_t0 -1.0
 x253_v1_t0 window_x253 1.0
 x253_v1_t0 bottleneck_x253 0.7329294958542565
 x254_v1_t0 obj 0.05509882949259789
 x254_v1_t0 one_v1 1.0
 x254_v1_t0 teammax_t0 1.0
 x254_v1_t0 teammin_t0 -1.0
 x254_v1_t0 slots_t0 -1.0
 x254_v1_t0 window_x254 1.0
 x254_v1_t0 bottleneck_x254 0.7329294958542565
 x255_v2_t0 obj 0.01867918580495176
 x255_v2_t0 one_v2 1.0
 x255_v2_t0 teammax_t0 1.0
 x255_v2_t0 teammin_t0 -1.0
 x255_v2_t0 slots_t0 -1.0
 x255_v2_t0 window_x255 1.0
 x255_v2_t0 bottleneck_x255 0.591123570946168
 x256_v2_t0 obj 0.01867918580495176
 x256_v2_t0 one_v2 1.0
 x256_v2_t0 teammax_t0 1.0
 x256_v2_t0 teammin_t0 -1.0
 x256_v2_t0 slots_t0 -1.0
 x256_v2_t0 window_x256 1.0
 x256_v2_t0 bottleneck_x256 0.591123570946168
 x257_v2_t0 obj 0.01867918580495176
 x257_v2_t0 one_v2 1.0
 x257_v2_t0 teammax_t0 1.0
 x257_v2_t0 teammin_t0 -1.0
 x257_v2_t0 slots_t0 -1.0
 x257_v2_t0 window_x257 1.0
 x257_v2_t0 bottleneck_x257 0.591123570946168
 x258_v2_t0 obj 0.01867918580495176
 x258_v2_t0 one_v2 1.0
 x258_v2_t0 teammax_t0 1.0
 x258_v2_t0 teammin_t0 -1.0
 x258_v2_t0 slots_t0 -1.0
 x258_v2_t0 window_x258 1.0
 x258_v2_t0 bottleneck_x258 0.591123570946168
 x259_v2_t0 obj 0.01867918580495176
 x259_v2_t0 one_v2 1.0
 x259_v2_t0 teammax_t0 1.0
 x259_v2_t0 teammin_t0 -1.0
 x259_v2_t0 slots_t0 -1.0
 x259_v2_t0 window_x259 1.0
 x259_v2_t0 bottleneck_x259 0.591123570946168
 x260_v3_t0 obj 0.029530731835607726
 x260_v3_t0 one_v3 1.0
 x260_v3_t0 teammax_t0 1.0
 x260_v3_t0 teammin_t0 -1.0
 x260_v3_t0 slots_t0 -1.0
 x260_v3_t0 window_x260 1.0
 x260_v3_t0 bottleneck_x260 0.5925037715074605
 x261_v3_t0 obj 0.029530731835607726
 x261_v3_t0 one_v3 1.0
 x261_v3_t0 teammax_t0 1.0
 x261_v3_t0 teammin_t0 -1.0
 x261_v3_t0 slots_t0 -1.0
 x261_v3_t0 window_x261 1.0
 x261_v3_t0 bottleneck_x261 0.5925037715074605
 x262_v3_t0 obj 0.029530731835607726
 x262_v3_t0 one_v3 1.0
 x262_v3_t0 teammax_t0 1.0
 x262_v3_t0 teammin_t0 -1.0
 x262_v3_t0 slots_t0 -1.0
 x262_v3_t0 window_x262 1.0
 x262_v3_t0 bottleneck_x262 0.5925037715074605
 x263_v3_t0 obj 0.029530731835607726
 x263_v3_t0 one_v3 1.0
 x263_v3_t0 teammax_t0 1.0
 x263_v3_t0 teammin_t0 -1.0
 x263_v3_t0 slots_t0 -1.0
 x263_v3_t0 window_x263 1.0
 x263_v3_t0 bottleneck_x263 0.5925037715074605
 x264_v3_t0 obj 0.029530731835607726
 x264_v3_t0 one_v3 1.0
 x264_v3_t0 teammax_t0 1.0
 x264_v3_t0 teammin_t0 -1.0
 x264_v3_t0 slots_t0 -1.0
 x264_v3_t0 window_x264 1.0
 x264_v3_t0 bottleneck_x264 0.5925037715074605
 x265_v4_t0 obj 0.027120553447607706
 x265_v4_t0 one_v4 1.0
 x265_v4_t0 teammax_t0 1.0
 x265_v4_t0 teammin_t0 -1.0
 x265_v4_t0 slots_t0 -1.0
 x265_v4_t0 window_x265 1.0
 x265_v4_t0 bottleneck_x265 0.916937369285188
 x266_v4_t0 obj 0.027120553447607706
 x266_v4_t0 one_v4 1.0
 x266_v4_t0 teammax_t0 1.0
 x266_v4_t0 teammin_t0 -1.0
 x266_v4_t0 slots_t0 -1.0
 x266_v4_t0 window_x266 1.0
 x266_v4_t0 bottleneck_x266 0.916937369285188
 x267_v4_t0 obj 0.027120553447607706
 x267_v4_t0 one_v4 1.0
 x267_v4_t0 teammax_t0 1.0
 x267_v4_t0 teammin_t0 -1.0
 x267_v4_t0 slots_t0 -1.0
 x267_v4_t0 window_x267 1.0
 x267_v4_t0 bottleneck_x267 0.916937369285188
 x268_v4_t0 obj 0.027120553447607706
 x268_v4_t0 one_v4 1.0
 x268_v4_t0 teammax_t0 1.0
 x268_v4_t0 teammin_t0 -1.0
 x268_v4_t0 slots_t0 -1.0
 x268_v4_t0 window_x268 1.0
 x268_v4_t0 bottleneck_x268 0.916937369285188
 x269_v4_t0 obj 0.027120553447607706
 x269_v4_t0 one_v4 1.0
 x269_v4_t0 teammax_t0 1.0
 x269_v4_t0 teammin_t0 -1.0
 x269_v4_t0 slots_t0 -1.0
 x269_v4_t0 window_x269 1.0
 x269_v4_t0 bottleneck_x269 0.916937369285188
 x270_v5_t0 obj 0.03261663328883313
 x270_v5_t0 one_v5 1.0
 x270_v5_t0 teammax_t0 1.0
 x270_v5_t0 teammin_t0 -1.0
 x270_v5_t0 slots_t0 -1.0
 x270_v5_t0 window_x270 1.0
 x270_v5_t0 bottleneck_x270 0.6048747959913222
 x271_v5_t0 obj 0.03261663328883313
 x271_v5_t0 one_v5 1.0
 x271_v5_t0 teammax_t0 1.0
 x271_v5_t0 teammin_t0 -1.0
 x271_v5_t0 slots_t0 -1.0
 x271_v5_t0 window_x271 1.0
 x271_v5_t0 bottleneck_x271 0.6048747959913222
 x272_v5_t0 obj 0.03261663328883313
 x272_v5_t0 one_v5 1.0
 x272_v5_t0 teammax_t0 1.0
 x272_v5_t0 teammin_t0 -1.0
 x272_v5_t0 slots_t0 -1.0
 x272_v5_t0 window_x272 1.0
 x272_v5_t0 bottleneck_x272 0.6048747959913222
 x273_v5_t0 obj 0.03261663328883313
 x273_v5_t0 one_v5 1.0
 x273_v5_t0 teammax_t0 1.0
 x273_v5_t0 teammin_t0 -1.0
 x273_v5_t0 slots_t0 -1.0
 x273_v5_t0 window_x273 1.0
 x273_v5_t0 bottleneck_x273 0.6048747959913222
 x274_v5_t0 obj 0.03261663328883313
 x274_v5_t0 one_v5 1.0
 x274_v5_t0 teammax_t0 1.0
 x274_v5_t0 teammin_t0 -1.0
 x274_v5_t0 slots_t0 -1.0
 x274_v5_t0 window_x274 1.0
 x274_v5_t0 bottleneck_x274 0.6048747959913222
 x275_v0_t1 obj 0.014825620201771129
 x275_v0_t1 one_v0 1.0
 x275_v0_t1 teammax_t1 1.0
 x275_v0_t1 teammin_t1 -1.0
 x275_v0_t1 slots_t1 -1.0
 x275_v0_t1 window_x275 1.0
 x275_v0_t1 bottleneck_x275 0.7464071367503232
 x276_v0_t1 obj 0.014138186230278916
 x276_v0_t1 one_v0 1.0
 x276_v0_t1 teammax_t1 1.0
 x276_v0_t1 teammin_t1 -1.0
 x276_v0_t1 slots_t1 -1.0
 x276_v0_t1 window_x276 1.0
 x276_v0_t1 bottleneck_x276 0.7489927160583432
 x277_v0_t1 obj 0.014825620201771129
 x277_v0_t1 one_v0 1.0
 x277_v0_t1 teammax_t1 1.0
 x277_v0_t1 teammin_t1 -1.0
 x277_v0_t1 slots_t1 -1.0
 x277_v0_t1 window_x277 1.0
 x277_v0_t1 bottleneck_x277 0.7464071367503232
 x278_v0_t1 obj 0.016211532074098072
 x278_v0_t1 one_v0 1.0
 x278_v0_t1 teammax_t1 1.0
 x278_v0_t1 teammin_t1 -1.0
 x278_v0_t1 slots_t1 -1.0
 x278_v0_t1 window_x278 1.0
 x278_v0_t1 bottleneck_x278 0.7844065643659852
 x279_v0_t1 obj 0.014825620201771129
 x279_v0_t1 one_v0 1.0
 x279_v0_t1 teammax_t1 1.0
 x279_v0_t1 teammin_t1 -1.0
 x279_v0_t1 slots_t1 -1.0
 x279_v0_t1 window_x279 1.0
 x279_v0_t1 bottleneck_x279 0.7464071367503232
 x280_v1_t1 obj 0.08700093914158956
 x280_v1_t1 one_v1 1.0
 x280_v1_t1 teammax_t1 1.0
 x280_v1_t1 teammin_t1 -1.0
 x280_v1_t1 slots_t1 -1.0
 x280_v1_t1 window_x280 1.0
 x280_v1_t1 bottleneck_x280 0.5361475796875027
 x281_v1_t1 obj 0.08700093914158956
 x281_v1_t1 one_v1 1.0
 x281_v1_t1 teammax_t1 1.0
 x281_v1_t1 teammin_t1 -1.0
 x281_v1_t1 slots_t1 -1.0
 x281_v1_t1 window_x281 1.0
 x281_v1_t1 bottleneck_x281 0.5361475796875027
 x282_v1_t1 obj 0.08700093914158956
 x282_v1_t1 one_v1 1.0
 x282_v1_t1 teammax_t1 1.0
 x282_v1_t1 teammin_t1 -1.0
 x282_v1_t1 slots_t1 -1.0
 x282_v1_t1 window_x282 1.0
 x282_v1_t1 bottleneck_x282 0.5361475796875027
 x283_v1_t1 obj 0.08700093914158956
 x283_v1_t1 one_v1 1.0
 x283_v1_t1 teammax_t1 1.0
 x283_v1_t1 teammin_t1 -1.0
 x283_v1_t1 slots_t1 -1.0
 x283_v1_t1 window_x283 1.0
 x283_v1_t1 bottleneck_x283 0.5361475796875027
 x284_v1_t1 obj 0.08700093914158956
 x284_v1_t1 one_v1 1.0
 x284_v1_t1 teammax_t1 1.0
 x284_v1_t1 teammin_t1 -1.0
 x284_v1_t1 slots_t1 -1.0
 x284_v1_t1 window_x284 1.0
 x284_v1_t1 bottleneck_x284 0.5361475796875027
 x285_v2_t1 obj 0.019504462036567725
 x285_v2_t1 one_v2 1.0
 x285_v2_t1 teammax_t1 1.0
 x285_v2_t1 teammin_t1 -1.0
 x285_v2_t1 slots_t1 -1.0
 x285_v2_t1 window_x285 1.0
 x285_v2_t1 bottleneck_x285 0.5609219352832338
 x286_v2_t1 obj 0.019504462036567725
 x286_v2_t1 one_v2 1.0
 x286_v2_t1 teammax_t1 1.0
 x286_v2_t1 teammin_t1 -1.0
 x286_v2_t1 slots_t1 -1.0
 x286_v2_t1 window_x286 1.0
 x286_v2_t1 bottleneck_x286 0.5609219352832338
 x287_v2_t1 obj 0.019504462036567725
 x287_v2_t1 one_v2 1.0
 x287_v2_t1 teammax_t1 1.0
 x287_v2_t1 teammin_t1 -1.0
 x287_v2_t1 slots_t1 -1.0
 x287_v2_t1 window_x287 1.0
 x287_v2_t1 bottleneck_x287 0.5609219352832338
 x288_v2_t1 obj 0.019504462036567725
 x288_v2_t1 one_v2 1.0
 x288_v2_t1 teammax_t1 1.0
 x288_v2_t1 teammin_t1 -1.0
 x288_v2_t1 slots_t1 -1.0
 x288_v2_t1 window_x288 1.0
 x288_v2_t1 bottleneck_x288 0.5609219352832338
 x289_v2_t1 obj 0.019504462036567725
 x289_v2_t1 one_v2 1.0
 x289_v2_t1 teammax_t1 1.0
 x289_v2_t1 teammin_t1 -1.0
 x289_v2_t1 slots_t1 -1.0
 x289_v2_t1 window_x289 1.0
 x289_v2_t1 bottleneck_x289 0.5609219352832338
 x290_v3_t1 obj 0.039612207327784275
 x290_v3_t1 one_v3 1.0
 x290_v3_t1 teammax_t1 1.0
 x290_v3_t1 teammin_t1 -1.0
 x290_v3_t1 slots_t1 -1.0
 x290_v3_t1 window_x290 1.0
 x290_v3_t1 bottleneck_x290 0.653445193734699
 x291_v3_t1 obj 0.039612207327784275
 x291_v3_t1 one_v3 1.0
 x291_v3_t1 teammax_t1 1.0
 x291_v3_t1 teammin_t1 -1.0
 x291_v3_t1 slots_t1 -1.0
 x291_v3_t1 window_x291 1.0
 x291_v3_t1 bottleneck_x291 0.653445193734699
 x292_v3_t1 obj 0.039612207327784275
 x292_v3_t1 one_v3 1.0
 x292_v3_t1 teammax_t1 1.0
 x292_v3_t1 teammin_t1 -1.0
 x292_v3_t1 slots_t1 -1.0
 x292_v3_t1 window_x292 1.0
 x292_v3_t1 bottleneck_x292 0.653445193734699
 x293_v3_t1 obj 0.039612207327784275
 x293_v3_t1 one_v3 1.0
 x293_v3_t1 teammax_t1 1.0
 x293_v3_t1 teammin_t1 -1.0
 x293_v3_t1 slots_t1 -1.0
 x293_v3_t1 window_x293 1.0
 x293_v3_t1 bottleneck_x293 0.653445193734699
 x294_v3_t1 obj 0.039612207327784275
 x294_v3_t1 one_v3 1.0
 x294_v3_t1 teammax_t1 1.0
 x294_v3_t1 teammin_t1 -1.0
 x294_v3_t1 slots_t1 -1.0
 x294_v3_t1 window_x294 1.0
 x294_v3_t1 bottleneck_x294 0.653445193734699
 x295_v4_t1 obj 0.15078693598729676
 x295_v4_t1 one_v4 1.0
 x295_v4_t1 teammax_t1 1.0
 x295_v4_t1 teammin_t1 -1.0
 x295_v4_t1 slots_t1 -1.0
 x295_v4_t1 window_x295 1.0
 x295_v4_t1 bottleneck_x295 0.7442861406286991
 x296_v4_t1 obj 0.15078693598729676
 x296_v4_t1 one_v4 1.0
 x296_v4_t1 teammax_t1 1.0
 x296_v4_t1 teammin_t1 -1.0
 x296_v4_t1 slots_t1 -1.0
 x296_v4_t1 window_x296 1.0
 x296_v4_t1 bottleneck_x296 0.7442861406286991
 x297_v4_t1 obj 0.15078693598729676
 x297_v4_t1 one_v4 1.0
 x297_v4_t1 teammax_t1 1.0
 x297_v4_t1 teammin_t1 -1.0
 x297_v4_t1 slots_t1 -1.0
 x297_v4_t1 window_x297 1.0
 x297_v4_t1 bottleneck_x297 0.7442861406286991
 x298_v4_t1 obj 0.15078693598729676
 x298_v4_t1 one_v4 1.0
 x298_v4_t1 teammax_t1 1.0
 x298_v4_t1 teammin_t1 -1.0
 x298_v4_t1 slots_t1 -1.0
 x298_v4_t1 window_x298 1.0
 x298_v4_t1 bottleneck_x298 0.7442861406286991
 x299_v4_t1 obj 0.15078693598729676
 x299_v4_t1 one_v4 1.0
 x299_v4_t1 teammax_t1 1.0
 x299_v4_t1 teammin_t1 -1.0
 x299_v4_t1 slots_t1 -1.0
 x299_v4_t1 window_x299 1.0
 x299_v4_t1 bottleneck_x299 0.7442861406286991
 x300_v5_t1 obj 0.02657720106286065
 x300_v5_t1 one_v5 1.0
 x300_v5_t1 teammax_t1 1.0
 x300_v5_t1 teammin_t1 -1.0
 x300_v5_t1 slots_t1 -1.0
 x300_v5_t1 window_x300 1.0
 x300_v5_t1 bottleneck_x300 0.6878743183649347
 x301_v5_t1 obj 0.02657720106286065
 x301_v5_t1 one_v5 1.0
 x301_v5_t1 teammax_t1 1.0
 x301_v5_t1 teammin_t1 -1.0
 x301_v5_t1 slots_t1 -1.0
 x301_v5_t1 window_x301 1.0
 x301_v5_t1 bottleneck_x301 0.6878743183649347
 x302_v5_t1 obj 0.02657720106286065
 x302_v5_t1 one_v5 1.0
 x302_v5_t1 teammax_t1 1.0
 x302_v5_t1 teammin_t1 -1.0
 x302_v5_t1 slots_t1 -1.0
 x302_v5_t1 window_x302 1.0
 x302_v5_t1 bottleneck_x302 0.6878743183649347
 x303_v5_t1 obj 0.02657720106286065
 x303_v5_t1 one_v5 1.0
 x303_v5_t1 teammax_t1 1.0
 x303_v5_t1 teammin_t1 -1.0
 x303_v5_t1 slots_t1 -1.0
 x303_v5_t1 window_x303 1.0
 x303_v5_t1 bottleneck_x303 0.6878743183649347
 x304_v5_t1 obj 0.02657720106286065
 x304_v5_t1 one_v5 1.0
 x304_v5_t1 teammax_t1 1.0
 x304_v5_t1 teammin_t1 -1.0
 x304_v5_t1 slots_t1 -1.0
 x304_v5_t1 window_x304 1.0
 x304_v5_t1 bottleneck_x304 0.6878743183649347
 x305_v0_t2 obj 0.016045189114601028
 x305_v0_t2 one_v0 1.0
 x305_v0_t2 teammax_t2 1.0
 x305_v0_t2 teammin_t2 -1.0
 x305_v0_t2 slots_t2 -1.0
 x305_v0_t2 window_x305 1.0
 x305_v0_t2 bottleneck_x305 0.8212868451184162
 x306_v0_t2 obj 0.015101213091199944
 x306_v0_t2 one_v0 1.0
 x306_v0_t2 teammax_t2 1.0
 x306_v0_t2 teammin_t2 -1.0
 x306_v0_t2 slots_t2 -1.0
 x306_v0_t2 window_x306 1.0
 x306_v0_t2 bottleneck_x306 0.8248608783554482
 x307_v0_t2 obj 0.016045189114601028
 x307_v0_t2 one_v0 1.0
 x307_v0_t2 teammax_t2 1.0
 x307_v0_t2 teammin_t2 -1.0
 x307_v0_t2 slots_t2 -1.0
 x307_v0_t2 window_x307 1.0
 x307_v0_t2 bottleneck_x307 0.8212868451184162
 x308_v0_t2 obj 0.018279956521724115
 x308_v0_t2 one_v0 1.0
 x308_v0_t2 teammax_t2 1.0
 x308_v0_t2 teammin_t2 -1.0
 x308_v0_t2 slots_t2 -1.0
 x308_v0_t2 window_x308 1.0
 x308_v0_t2 bottleneck_x308 0.8608372559465336
 x309_v0_t2 obj 0.016045189114601028
 x309_v0_t2 one_v0 1.0
 x309_v0_t2 teammax_t2 1.0
 x309_v0_t2 teammin_t2 -1.0
 x309_v0_t2 slots_t2 -1.0
 x309_v0_t2 window_x309 1.0
 x309_v0_t2 bottleneck_x309 0.8212868451184162
 x310_v1_t2 obj 0.44145385356995204
 x310_v1_t2 one_v1 1.0
 x310_v1_t2 teammax_t2 1.0
 x310_v1_t2 teammin_t2 -1.0
 x310_v1_t2 slots_t2 -1.0
 x310_v1_t2 window_x310 1.0
 x310_v1_t2 bottleneck_x310 0.6034219924741274
 x311_v1_t2 obj 0.44145385356995204
 x311_v1_t2 one_v1 1.0
 x311_v1_t2 teammax_t2 1.0
 x311_v1_t2 teammin_t2 -1.0
 x311_v1_t2 slots_t2 -1.0
 x311_v1_t2 window_x311 1.0
 x311_v1_t2 bottleneck_x311 0.6034219924741274
 x312_v1_t2 obj 0.44145385356995204
 x312_v1_t2 one_v1 1.0
 x312_v1_t2 teammax_t2 1.0
 x312_v1_t2 teammin_t2 -1.0
 x312_v1_t2 slots_t2 -1.0
 x312_v1_t2 window_x312 1.0
 x312_v1_t2 bottleneck_x312 0.6034219924741274
 x313_v1_t2 obj 0.44145385356995204
 x313_v1_t2 one_v1 1.0
 x313_v1_t2 teammax_t2 1.0
 x313_v1_t2 teammin_t2 -1.0
 x313_v1_t2 slots_t2 -1.0
 x313_v1_t2 window_x313 1.0
 x313_v1_t2 bottleneck_x313 0.6034219924741274
 x314_v1_t2 obj 0.44145385356995204
 x314_v1_t2 one_v1 1.0
 x314_v1_t2 teammax_t2 1.0
 x314_v1_t2 teammin_t2 -1.0
 x314_v1_t2 slots_t2 -1.0
 x314_v1_t2 window_x314 1.0
 x314_v1_t2 bottleneck_x314 0.6034219924741274
 x315_v2_t2 obj 0.022863086789624478
 x315_v2_t2 one_v2 1.0
 x315_v2_t2 teammax_t2 1.0
 x315_v2_t2 teammin_t2 -1.0
 x315_v2_t2 slots_t2 -1.0
 x315_v2_t2 window_x315 1.0
 x315_v2_t2 bottleneck_x315 0.6371008805550781
 x316_v2_t2 obj 0.022863086789624478
 x316_v2_t2 one_v2 1.0
 x316_v2_t2 teammax_t2 1.0
 x316_v2_t2 teammin_t2 -1.0
 x316_v2_t2 slots_t2 -1.0
 x316_v2_t2 window_x316 1.0
 x316_v2_t2 bottleneck_x316 0.6371008805550781
 x317_v2_t2 obj 0.022863086789624478
 x317_v2_t2 one_v2 1.0
 x317_v2_t2 teammax_t2 1.0
 x317_v2_t2 teammin_t2 -1.0
 x317_v2_t2 slots_t2 -1.0
 x317_v2_t2 window_x317 1.0
 x317_v2_t2 bottleneck_x317 0.6371008805550781
 x318_v2_t2 obj 0.022863086789624478
 x318_v2_t2 one_v2 1.0
 x318_v2_t2 teammax_t2 1.0
 x318_v2_t2 teammin_t2 -1.0
 x318_v2_t2 slots_t2 -1.0
 x318_v2_t2 window_x318 1.0
 x318_v2_t2 bottleneck_x318 0.6371008805550781
 x319_v2_t2 obj 0.022863086789624478
 x319_v2_t2 one_v2 1.0
 x319_v2_t2 teammax_t2 1.0
 x319_v2_t2 teammin_t2 -1.0
 x319_v2_t2 slots_t2 -1.0
 x319_v2_t2 window_x319 1.0
 x319_v2_t2 bottleneck_x319 0.6371008805550781
 x320_v3_t2 obj 0.04141518235899366
 x320_v3_t2 one_v3 1.0
 x320_v3_t2 teammax_t2 1.0
 x320_v3_t2 teammin_t2 -1.0
 x320_v3_t2 slots_t2 -1.0
 x320_v3_t2 window_x320 1.0
 x320_v3_t2 bottleneck_x320 0.7298289807917171
 x321_v3_t2 obj 0.04141518235899366
 x321_v3_t2 one_v3 1.0
 x321_v3_t2 teammax_t2 1.0
 x321_v3_t2 teammin_t2 -1.0
 x321_v3_t2 slots_t2 -1.0
 x321_v3_t2 window_x321 1.0
 x321_v3_t2 bottleneck_x321 0.7298289807917171
 x322_v3_t2 obj 0.04141518235899366
 x322_v3_t2 one_v3 1.0
 x322_v3_t2 teammax_t2 1.0
 x322_v3_t2 teammin_t2 -1.0
 x322_v3_t2 slots_t2 -1.0
 x322_v3_t2 window_x322 1.0
 x322_v3_t2 bottleneck_x322 0.7298289807917171
 x323_v3_t2 obj 0.04141518235899366
 x323_v3_t2 one_v3 1.0
 x323_v3_t2 teammax_t2 1.0
 x323_v3_t2 teammin_t2 -1.0
 x323_v3_t2 slots_t2 -1.0
 x323_v3_t2 window_x323 1.0
 x323_v3_t2 bottleneck_x323 0.7298289807917171
 x324_v3_t2 obj 0.04141518235899366
 x324_v3_t2 one_v3 1.0
 x324_v3_t2 teammax_t2 1.0
 x324_v3_t2 teammin_t2 -1.0
 x324_v3_t2 slots_t2 -1.0
 x324_v3_t2 window_x324 1.0
 x324_v3_t2 bottleneck_x324 0.7298289807917171
 x325_v4_t2 obj 0.017089913474228578
 x325_v4_t2 one_v4 1.0
 x325_v4_t2 teammax_t2 1.0
 x325_v4_t2 teammin_t2 -1.0
 x325_v4_t2 slots_t2 -1.0
 x325_v4_t2 window_x325 1.0
 x325_v4_t2 bottleneck_x325 0.9093627679047583
 x326_v4_t2 obj 0.03317680772095709
 x326_v4_t2 one_v4 1.0
 x326_v4_t2 teammax_t2 1.0
 x326_v4_t2 teammin_t2 -1.0
 x326_v4_t2 slots_t2 -1.0
 x326_v4_t2 window_x326 1.0
 x326_v4_t2 bottleneck_x326 0.920581185229487
 x327_v4_t2 obj 0.015352897258337246
 x327_v4_t2 one_v4 1.0
 x327_v4_t2 teammax_t2 1.0
 x327_v4_t2 teammin_t2 -1.0
 x327_v4_t2 slots_t2 -1.0
 x327_v4_t2 window_x327 1.0
 x327_v4_t2 bottleneck_x327 0.9912212688850995
 x328_v4_t2 obj 0.015352897258337246
 x328_v4_t2 one_v4 1.0
 x328_v4_t2 teammax_t2 1.0
 x328_v4_t2 teammin_t2 -1.0
 x328_v4_t2 slots_t2 -1.0
 x328_v4_t2 window_x328 1.0
 x328_v4_t2 bottleneck_x328 0.9912212688850995
 x329_v4_t2 obj 0.017089913474228578
 x329_v4_t2 one_v4 1.0
 x329_v4_t2 teammax_t2 1.0
 x329_v4_t2 teammin_t2 -1.0
 x329_v4_t2 slots_t2 -1.0
 x329_v4_t2 window_x329 1.0
 x329_v4_t2 bottleneck_x329 0.9093627679047583
 x330_v5_t2 obj 0.028002992694900527
 x330_v5_t2 one_v5 1.0
 x330_v5_t2 teammax_t2 1.0
 x330_v5_t2 teammin_t2 -1.0
 x330_v5_t2 slots_t2 -1.0
 x330_v5_t2 window_x330 1.0
 x330_v5_t2 bottleneck_x330 0.7640497899471601
 x331_v5_t2 obj 0.028002992694900527
 x331_v5_t2 one_v5 1.0
 x331_v5_t2 teammax_t2 1.0
 x331_v5_t2 teammin_t2 -1.0
 x331_v5_t2 slots_t2 -1.0
 x331_v5_t2 window_x331 1.0
 x331_v5_t2 bottleneck_x331 0.7640497899471601
 x332_v5_t2 obj 0.028002992694900527
 x332_v5_t2 one_v5 1.0
 x332_v5_t2 teammax_t2 1.0
 x332_v5_t2 teammin_t2 -1.0
 x332_v5_t2 slots_t2 -1.0
 x332_v5_t2 window_x332 1.0
 x332_v5_t2 bottleneck_x332 0.7640497899471601
 x333_v5_t2 obj 0.028002992694900527
 x333_v5_t2 one_v5 1.0
 x333_v5_t2 teammax_t2 1.0
 x333_v5_t2 teammin_t2 -1.0
 x333_v5_t2 slots_t2 -1.0
 x333_v5_t2 window_x333 1.0
 x333_v5_t2 bottleneck_x333 0.7640497899471601
 x334_v5_t2 obj 0.028002992694900527
 x334_v5_t2 one_v5 1.0
 x334_v5_t2 teammax_t2 1.0
 x334_v5_t2 teammin_t2 -1.0
 x334_v5_t2 slots_t2 -1.0
 x334_v5_t2 window_x334 1.0
 x334_v5_t2 bottleneck_x334 0.7640497899471601
 x335_v0_t3 obj 0.03368283513882875
 x335_v0_t3 one_v0 1.0
 x335_v0_t3 teammax_t3 1.0
 x335_v0_t3 teammin_t3 -1.0
 x335_v0_t3 slots_t3 -1.0
 x335_v0_t3 window_x335 1.0
 x335_v0_t3 bottleneck_x335 0.785815455827052
 x336_v0_t3 obj 0.033990126416054485
 x336_v0_t3 one_v0 1.0
 x336_v0_t3 teammax_t3 1.0
 x336_v0_t3 teammin_t3 -1.0
 x336_v0_t3 slots_t3 -1.0
 x336_v0_t3 window_x336 1.0
 x336_v0_t3 bottleneck_x336 0.7858285364838896
 x337_v0_t3 obj 0.03368403757308937
 x337_v0_t3 one_v0 1.0
 x337_v0_t3 teammax_t3 1.0
 x337_v0_t3 teammin_t3 -1.0
 x337_v0_t3 slots_t3 -1.0
 x337_v0_t3 window_x337 1.0
 x337_v0_t3 bottleneck_x337 0.7858160312337565
 x338_v0_t3 obj 0.04859262162180839
 x338_v0_t3 one_v0 1.0
 x338_v0_t3 teammax_t3 1.0
 x338_v0_t3 teammin_t3 -1.0
 x338_v0_t3 slots_t3 -1.0
 x338_v0_t3 window_x338 1.0
 x338_v0_t3 bottleneck_x338 0.8106661256556174
 x339_v0_t3 obj 0.03368403757308937
 x339_v0_t3 one_v0 1.0
 x339_v0_t3 teammax_t3 1.0
 x339_v0_t3 teammin_t3 -1.0
 x339_v0_t3 slots_t3 -1.0
 x339_v0_t3 window_x339 1.0
 x339_v0_t3 bottleneck_x339 0.7858160312337565
 x340_v1_t3 obj 0.047591963698618824
 x340_v1_t3 one_v1 1.0
 x340_v1_t3 teammax_t3 1.0
 x340_v1_t3 teammin_t3 -1.0
 x340_v1_t3 slots_t3 -1.0
 x340_v1_t3 window_x340 1.0
 x340_v1_t3 bottleneck_x340 0.6715387210193635
 x341_v1_t3 obj 0.0324379882367672
 x341_v1_t3 one_v1 1.0
 x341_v1_t3 teammax_t3 1.0
 x341_v1_t3 teammin_t3 -1.0
 x341_v1_t3 slots_t3 -1.0
 x341_v1_t3 window_x341 1.0
 x341_v1_t3 bottleneck_x341 0.7843006613301161
 x342_v1_t3 obj 0.031097054196500638
 x342_v1_t3 one_v1 1.0
 x342_v1_t3 teammax_t3 1.0
 x342_v1_t3 teammin_t3 -1.0
 x342_v1_t3 slots_t3 -1.0
 x342_v1_t3 window_x342 1.0
 x342_v1_t3 bottleneck_x342 0.775112427529624
 x343_v1_t3 obj 0.0324379882367672
 x343_v1_t3 one_v1 1.0
 x343_v1_t3 teammax_t3 1.0
 x343_v1_t3 teammin_t3 -1.0
 x343_v1_t3 slots_t3 -1.0
 x343_v1_t3 window_x343 1.0
 x343_v1_t3 bottleneck_x343 0.7843006613301161
 x344_v1_t3 obj 0.047591963698618824
 x344_v1_t3 one_v1 1.0
 x344_v1_t3 teammax_t3 1.0
 x344_v1_t3 teammin_t3 -1.0
 x344_v1_t3 slots_t3 -1.0
 x344_v1_t3 window_x344 1.0
 x344_v1_t3 bottleneck_x344 0.6715387210193635
 x345_v2_t3 obj 0.08368632824489543
 x345_v2_t3 one_v2 1.0
 x345_v2_t3 teammax_t3 1.0
 x345_v2_t3 teammin_t3 -1.0
 x345_v2_t3 slots_t3 -1.0
 x345_v2_t3 window_x345 1.0
 x345_v2_t3 bottleneck_x345 0.5809545220926892
 x346_v2_t3 obj 0.08368632824489543
 x346_v2_t3 one_v2 1.0
 x346_v2_t3 teammax_t3 1.0
 x346_v2_t3 teammin_t3 -1.0
 x346_v2_t3 slots_t3 -1.0
 x346_v2_t3 window_x346 1.0
 x346_v2_t3 bottleneck_x346 0.5809545220926892
 x347_v2_t3 obj 0.08368632824489543
 x347_v2_t3 one_v2 1.0
 x347_v2_t3 teammax_t3 1.0
 x347_v2_t3 teammin_t3 -1.0
 x347_v2_t3 slots_t3 -1.0
 x347_v2_t3 window_x347 1.0
 x347_v2_t3 bottleneck_x347 0.5809545220926892
 x348_v2_t3 obj 0.08368632824489543
 x348_v2_t3 one_v2 1.0
 x348_v2_t3 teammax_t3 1.0
 x348_v2_t3 teammin_t3 -1.0
 x348_v2_t3 slots_t3 -1.0
 x348_v2_t3 window_x348 1.0
 x348_v2_t3 bottleneck_x348 0.5809545220926892
 x349_v2_t3 obj 0.08368632824489543
 x349_v2_t3 one_v2 1.0
 x349_v2_t3 teammax_t3 1.0
 x349_v2_t3 teammin_t3 -1.0
 x349_v2_t3 slots_t3 -1.0
 x349_v2_t3 window_x349 1.0
 x349_v2_t3 bottleneck_x349 0.5809545220926892
 x350_v3_t3 obj 0.09655750918488565
 x350_v3_t3 one_v3 1.0
 x350_v3_t3 teammax_t3 1.0
 x350_v3_t3 teammin_t3 -1.0
 x350_v3_t3 slots_t3 -1.0
 x350_v3_t3 window_x350 1.0
 x350_v3_t3 bottleneck_x350 0.6827119580931129
 x351_v3_t3 obj 0.09655750918488565
 x351_v3_t3 one_v3 1.0
 x351_v3_t3 teammax_t3 1.0
 x351_v3_t3 teammin_t3 -1.0
 x351_v3_t3 slots_t3 -1.0
 x351_v3_t3 window_x351 1.0
 x351_v3_t3 bottleneck_x351 0.6827119580931129
 x352_v3_t3 obj 0.09655750918488565
 x352_v3_t3 one_v3 1.0
 x352_v3_t3 teammax_t3 1.0
 x352_v3_t3 teammin_t3 -1.0
 x352_v3_t3 slots_t3 -1.0
 x352_v3_t3 window_x352 1.0
 x352_v3_t3 bottleneck_x352 0.6827119580931129
 x353_v3_t3 obj 0.09655750918488565
 x353_v3_t3 one_v3 1.0
 x353_v3_t3 teammax_t3 1.0
 x353_v3_t3 teammin_t3 -1.0
 x353_v3_t3 slots_t3 -1.0
 x353_v3_t3 window_x353 1.0
 x353_v3_t3 bottleneck_x353 0.6827119580931129
 x354_v3_t3 obj 0.09655750918488565
 x354_v3_t3 one_v3 1.0
 x354_v3_t3 teammax_t3 1.0
 x354_v3_t3 teammin_t3 -1.0
 x354_v3_t3 slots_t3 -1.0
 x354_v3_t3 window_x354 1.0
 x354_v3_t3 bottleneck_x354 0.6827119580931129
 x355_v4_t3 obj 0.05615957071433719
 x355_v4_t3 one_v4 1.0
 x355_v4_t3 teammax_t3 1.0
 x355_v4_t3 teammin_t3 -1.0
 x355_v4_t3 slots_t3 -1.0
 x355_v4_t3 window_x355 1.0
 x355_v4_t3 bottleneck_x355 0.8591916376138421
 x356_v4_t3 obj 0.03969860776592756
 x356_v4_t3 one_v4 1.0
 x356_v4_t3 teammax_t3 1.0
 x356_v4_t3 teammin_t3 -1.0
 x356_v4_t3 slots_t3 -1.0
 x356_v4_t3 window_x356 1.0
 x356_v4_t3 bottleneck_x356 0.9521889270135409
 x357_v4_t3 obj 0.03943110964095424
 x357_v4_t3 one_v4 1.0
 x357_v4_t3 teammax_t3 1.0
 x357_v4_t3 teammin_t3 -1.0
 x357_v4_t3 slots_t3 -1.0
 x357_v4_t3 window_x357 1.0
 x357_v4_t3 bottleneck_x357 0.9846976200610007
 x358_v4_t3 obj 0.03969860776592756
 x358_v4_t3 one_v4 1.0
 x358_v4_t3 teammax_t3 1.0
 x358_v4_t3 teammin_t3 -1.0
 x358_v4_t3 slots_t3 -1.0
 x358_v4_t3 window_x358 1.0
 x358_v4_t3 bottleneck_x358 0.9521889270135409
 x359_v4_t3 obj 0.05615957071433719
 x359_v4_t3 one_v4 1.0
 x359_v4_t3 teammax_t3 1.0
 x359_v4_t3 teammin_t3 -1.0
 x359_v4_t3 slots_t3 -1.0
 x359_v4_t3 window_x359 1.0
 x359_v4_t3 bottleneck_x359 0.8591916376138421
 x360_v5_t3 obj 0.07334607718547495
 x360_v5_t3 one_v5 1.0
 x360_v5_t3 teammax_t3 1.0
 x360_v5_t3 teammin_t3 -1.0
 x360_v5_t3 slots_t3 -1.0
 x360_v5_t3 window_x360 1.0
 x360_v5_t3 bottleneck_x360 0.7198210376520152
 x361_v5_t3 obj 0.07334607718547495
 x361_v5_t3 one_v5 1.0
 x361_v5_t3 teammax_t3 1.0
 x361_v5_t3 teammin_t3 -1.0
 x361_v5_t3 slots_t3 -1.0
 x361_v5_t3 window_x361 1.0
 x361_v5_t3 bottleneck_x361 0.7198210376520152
 x362_v5_t3 obj 0.07334607718547495
 x362_v5_t3 one_v5 1.0
 x362_v5_t3 teammax_t3 1.0
 x362_v5_t3 teammin_t3 -1.0
 x362_v5_t3 slots_t3 -1.0
 x362_v5_t3 window_x362 1.0
 x362_v5_t3 bottleneck_x362 0.7198210376520152
 x363_v5_t3 obj 0.07334607718547495
 x363_v5_t3 one_v5 1.0
 x363_v5_t3 teammax_t3 1.0
 x363_v5_t3 teammin_t3 -1.0
 x363_v5_t3 slots_t3 -1.0
 x363_v5_t3 window_x363 1.0
 x363_v5_t3 bottleneck_x363 0.7198210376520152
 x364_v5_t3 obj 0.07334607718547495
 x364_v5_t3 one_v5 1.0
 x364_v5_t3 teammax_t3 1.0
 x364_v5_t3 teammin_t3 -1.0
 x364_v5_t3 slots_t3 -1.0
 x364_v5_t3 window_x364 1.0
 x364_v5_t3 bottleneck_x364 0.7198210376520152
 y0 obj -4.0
 y0 teammax_t0 -6.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.0
 y1 teammax_t1 -6.0
 y1 teammin_t1 2.0
 y1 tot_t1 -1.0
 y2 obj -2.0
 y2 teammax_t2 -6.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.0
 y3 teammax_t3 -6.0
 y3 teammin_t3 2.0
 y3 tot_t3 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t0_1 obj -1.0
 z_t0_1 slots_t0 1.0
 z_t0_2 obj -0.5
 z_t0_2 slots_t0 1.0
 z_t0_3 obj -0.3333333333333333
 z_t0_3 slots_t0 1.0
 z_t0_4 obj -0.25
 z_t0_4 slots_t0 1.0
 z_t0_5 obj -0.2
 z_t0_5 slots_t0 1.0
 z_t0_6 obj -0.16666666666666666
 z_t0_6 slots_t0 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t0_0 obj 0.0
 tot_t0_0 tot_t0 1.0
 tot_t0_0 window_x0 -1.0
 tot_t0_0 window_x1 -1.0
 tot_t0_0 window_x2 -1.0
 tot_t0_0 window_x3 -1.0
 tot_t0_0 window_x4 -1.0
 tot_t0_0 window_x5 -1.0
 tot_t0_0 window_x6 -1.0
 tot_t0_0 window_x7 -1.0
 tot_t0_0 window_x8 -1.0
 tot_t0_0 window_x9 -1.0
 tot_t0_0 window_x10 -1.0
 tot_t0_0 window_x11 -1.0
 tot_t0_0 window_x12 -1.0
 tot_t0_0 window_x13 -1.0
 tot_t0_0 window_x14 -1.0
 tot_t0_0 window_x15 -1.0
 tot_t0_0 window_x16 -1.0
 tot_t0_0 window_x17 -1.0
 tot_t0_0 window_x18 -1.0
 tot_t0_0 window_x19 -1.0
 tot_t0_0 window_x20 -1.0
 tot_t0_0 window_x21 -1.0
 tot_t0_0 window_x22 -1.0
 tot_t0_0 window_x23 -1.0
 tot_t0_0 window_x24 -1.0
 tot_t0_0 window_x25 -1.0
 tot_t0_0 window_x26 -1.0
 tot_t0_0 window_x27 -1.0
 tot_t0_0 window_x28 -1.0
 tot_t0_0 window_x29 -1.0
 tot_t0_0 window_x30 -1.0
 tot_t0_0 window_x31 -1.0
 tot_t0_0 window_x32 -1.0
 tot_t0_0 window_x33 -1.0
 tot_t0_0 window_x34 -1.0
 tot_t0_0 window_x35 -1.0
 tot_t0_0 window_x36 -1.0
 tot_t0_0 window_x37 -1.0
 tot_t0_0 window_x38 -1.0
 tot_t0_0 window_x39 -1.0
 tot_t0_0 window_x40 -1.0
 tot_t0_0 window_x41 -1.0
 tot_t0_0 window_x42 -1.0
 tot_t0_0 window_x43 -1.0
 tot_t0_0 window_x44 -1.0
 tot_t0_0 window_x45 -1.0
 tot_t0_0 window_x46 -1.0
 tot_t0_0 window_x47 -1.0
 tot_t0_0 window_x48 -1.0
 tot_t0_0 window_x49 -1.0
 tot_t0_0 window_x50 -1.0
 tot_t0_0 window_x51 -1.0
 tot_t0_0 window_x52 -1.0
 tot_t0_0 window_x53 -1.0
 tot_t0_0 window_x54 -1.0
 tot_t0_0 window_x55 -1.0
 tot_t0_0 window_x56 -1.0
 tot_t0_0 window_x57 -1.0
 tot_t0_0 window_x58 -1.0
 tot_t0_0 window_x59 -1.0
 tot_t0_0 window_x60 -1.0
 tot_t0_0 window_x61 -1.0
 tot_t0_0 window_x62 -1.0
 tot_t0_0 window_x63 -1.0
 tot_t0_0 window_x245 -1.0
 tot_t0_0 window_x246 -1.0
 tot_t0_0 window_x247 -1.0
 tot_t0_0 window_x248 -1.0
 tot_t0_0 window_x249 -1.0
 tot_t0_0 window_x250 -1.0
 tot_t0_0 window_x251 -1.0
 tot_t0_0 window_x252 -1.0
 tot_t0_0 window_x253 -1.0
 tot_t0_0 window_x254 -1.0
 tot_t0_0 window_x255 -1.0
 tot_t0_0 window_x256 -1.0
 tot_t0_0 window_x257 -1.0
 tot_t0_0 window_x258 -1.0
 tot_t0_0 window_x259 -1.0
 tot_t0_0 window_x260 -1.0
 tot_t0_0 window_x261 -1.0
 tot_t0_0 window_x262 -1.0
 tot_t0_0 window_x263 -1.0
 tot_t0_0 window_x264 -1.0
 tot_t0_0 window_x265 -1.0
 tot_t0_0 window_x266 -1.0
 tot_t0_0 window_x267 -1.0
 tot_t0_0 window_x268 -1.0
 tot_t0_0 window_x269 -1.0
 tot_t0_0 window_x270 -1.0
 tot_t0_0 window_x271 -1.0
 tot_t0_0 window_x272 -1.0
 tot_t0_0 window_x273 -1.0
 tot_t0_0 window_x274 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 z_t1_3 obj -0.3333333333333333
 z_t1_3 slots_t1 1.0
 z_t1_4 obj -0.25
 z_t1_4 slots_t1 1.0
 z_t1_5 obj -0.2
 z_t1_5 slots_t1 1.0
 z_t1_6 obj -0.16666666666666666
 z_t1_6 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
 tot_t1_0 window_x64 -1.0
 tot_t1_0 window_x65 -1.0
 tot_t1_0 window_x66 -1.0
 tot_t1_0 window_x67 -1.0
 tot_t1_0 window_x68 -1.0
 tot_t1_0 window_x69 -1.0
 tot_t1_0 window_x70 -1.0
 tot_t1_0 window_x71 -1.0
 tot_t1_0 window_x72 -1.0
 tot_t1_0 window_x73 -1.0
 tot_t1_0 window_x74 -1.0
 tot_t1_0 window_x75 -1.0
 tot_t1_0 window_x76 -1.0
 tot_t1_0 window_x77 -1.0
 tot_t1_0 window_x78 -1.0
 tot_t1_0 window_x79 -1.0
 tot_t1_0 window_x80 -1.0
 tot_t1_0 window_x81 -1.0
 tot_t1_0 window_x82 -1.0
 tot_t1_0 window_x83 -1.0
 tot_t1_0 window_x84 -1.0
 tot_t1_0 window_x85 -1.0
 tot_t1_0 window_x86 -1.0
 tot_t1_0 window_x87 -1.0
 tot_t1_0 window_x88 -1.0
 tot_t1_0 window_x89 -1.0
 tot_t1_0 window_x90 -1.0
 tot_t1_0 window_x91 -1.0
 tot_t1_0 window_x92 -1.0
 tot_t1_0 window_x93 -1.0
 tot_t1_0 window_x94 -1.0
 tot_t1_0 window_x95 -1.0
 tot_t1_0 window_x96 -1.0
 tot_t1_0 window_x97 -1.0
 tot_t1_0 window_x98 -1.0
 tot_t1_0 window_x99 -1.0
 tot_t1_0 window_x100 -1.0
 tot_t1_0 window_x101 -1.0
 tot_t1_0 window_x102 -1.0
 tot_t1_0 window_x103 -1.0
 tot_t1_0 window_x104 -1.0
 tot_t1_0 window_x105 -1.0
 tot_t1_0 window_x106 -1.0
 tot_t1_0 window_x107 -1.0
 tot_t1_0 window_x108 -1.0
 tot_t1_0 window_x109 -1.0
 tot_t1_0 window_x110 -1.0
 tot_t1_0 window_x111 -1.0
 tot_t1_0 window_x112 -1.0
 tot_t1_0 window_x113 -1.0
 tot_t1_0 window_x114 -1.0
 tot_t1_0 window_x115 -1.0
 tot_t1_0 window_x116 -1.0
 tot_t1_0 window_x117 -1.0
 tot_t1_0 window_x118 -1.0
 tot_t1_0 window_x119 -1.0
 tot_t1_0 window_x120 -1.0
 tot_t1_0 window_x121 -1.0
 tot_t1_0 window_x122 -1.0
 tot_t1_0 window_x275 -1.0
 tot_t1_0 window_x276 -1.0
 tot_t1_0 window_x277 -1.0
 tot_t1_0 window_x278 -1.0
 tot_t1_0 window_x279 -1.0
 tot_t1_0 window_x280 -1.0
 tot_t1_0 window_x281 -1.0
 tot_t1_0 window_x282 -1.0
 tot_t1_0 window_x283 -1.0
 tot_t1_0 window_x284 -1.0
 tot_t1_0 window_x285 -1.0
 tot_t1_0 window_x286 -1.0
 tot_t1_0 window_x287 -1.0
 tot_t1_0 window_x288 -1.0
 tot_t1_0 window_x289 -1.0
 tot_t1_0 window_x290 -1.0
 tot_t1_0 window_x291 -1.0
 tot_t1_0 window_x292 -1.0
 tot_t1_0 window_x293 -1.0
 tot_t1_0 window_x294 -1.0
 tot_t1_0 window_x295 -1.0
 tot_t1_0 window_x296 -1.0
 tot_t1_0 window_x297 -1.0
 tot_t1_0 window_x298 -1.0
 tot_t1_0 window_x299 -1.0
 tot_t1_0 window_x300 -1.0
 tot_t1_0 window_x301 -1.0
 tot_t1_0 window_x302 -1.0
 tot_t1_0 window_x303 -1.0
 tot_t1_0 window_x304 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t2_1 obj -1.0
 z_t2_1 slots_t2 1.0
 z_t2_2 obj -0.5
 z_t2_2 slots_t2 1.0
 z_t2_3 obj -0.3333333333333333
 z_t2_3 slots_t2 1.0
 z_t2_4 obj -0.25
 z_t2_4 slots_t2 1.0
 z_t2_5 obj -0.2
 z_t2_5 slots_t2 1.0
 z_t2_6 obj -0.16666666666666666
 z_t2_6 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
 tot_t2_0 window_x123 -1.0
 tot_t2_0 window_x124 -1.0
 tot_t2_0 window_x125 -1.0
 tot_t2_0 window_x126 -1.0
 tot_t2_0 window_x127 -1.0
 tot_t2_0 window_x128 -1.0
 tot_t2_0 window_x129 -1.0
 tot_t2_0 window_x130 -1.0
 tot_t2_0 window_x131 -1.0
 tot_t2_0 window_x132 -1.0
 tot_t2_0 window_x133 -1.0
 tot_t2_0 window_x134 -1.0
 tot_t2_0 window_x135 -1.0
 tot_t2_0 window_x136 -1.0
 tot_t2_0 window_x137 -1.0
 tot_t2_0 window_x138 -1.0
 tot_t2_0 window_x139 -1.0
 tot_t2_0 window_x140 -1.0
 tot_t2_0 window_x141 -1.0
 tot_t2_0 window_x142 -1.0
 tot_t2_0 window_x143 -1.0
 tot_t2_0 window_x144 -1.0
 tot_t2_0 window_x145 -1.0
 tot_t2_0 window_x146 -1.0
 tot_t2_0 window_x147 -1.0
 tot_t2_0 window_x148 -1.0
 tot_t2_0 window_x149 -1.0
 tot_t2_0 window_x150 -1.0
 tot_t2_0 window_x151 -1.0
 tot_t2_0 window_x152 -1.0
 tot_t2_0 window_x153 -1.0
 tot_t2_0 window_x154 -1.0
 tot_t2_0 window_x155 -1.0
 tot_t2_0 window_x156 -1.0
 tot_t2_0 window_x157 -1.0
 tot_t2_0 window_x158 -1.0
 tot_t2_0 window_x159 -1.0
 tot_t2_0 window_x160 -1.0
 tot_t2_0 window_x161 -1.0
 tot_t2_0 window_x162 -1.0
 tot_t2_0 window_x163 -1.0
 tot_t2_0 window_x164 -1.0
 tot_t2_0 window_x165 -1.0
 tot_t2_0 window_x166 -1.0
 tot_t2_0 window_x167 -1.0
 tot_t2_0 window_x168 -1.0
 tot_t2_0 window_x169 -1.0
 tot_t2_0 window_x170 -1.0
 tot_t2_0 window_x171 -1.0
 tot_t2_0 window_x172 -1.0
 tot_t2_0 window_x173 -1.0
 tot_t2_0 window_x174 -1.0
 tot_t2_0 window_x175 -1.0
 tot_t2_0 window_x176 -1.0
 tot_t2_0 window_x177 -1.0
 tot_t2_0 window_x178 -1.0
 tot_t2_0 window_x179 -1.0
 tot_t2_0 window_x180 -1.0
 tot_t2_0 window_x181 -1.0
 tot_t2_0 window_x182 -1.0
 tot_t2_0 window_x305 -1.0
 tot_t2_0 window_x306 -1.0
 tot_t2_0 window_x307 -1.0
 tot_t2_0 window_x308 -1.0
 tot_t2_0 window_x309 -1.0
 tot_t2_0 window_x310 -1.0
 tot_t2_0 window_x311 -1.0
 tot_t2_0 window_x312 -1.0
 tot_t2_0 window_x313 -1.0
 tot_t2_0 window_x314 -1.0
 tot_t2_0 window_x315 -1.0
 tot_t2_0 window_x316 -1.0
 tot_t2_0 window_x317 -1.0
 tot_t2_0 window_x318 -1.0
 tot_t2_0 window_x319 -1.0
 tot_t2_0 window_x320 -1.0
 tot_t2_0 window_x321 -1.0
 tot_t2_0 window_x322 -1.0
 tot_t2_0 window_x323 -1.0
 tot_t2_0 window_x324 -1.0
 tot_t2_0 window_x325 -1.0
 tot_t2_0 window_x326 -1.0
 tot_t2_0 window_x327 -1.0
 tot_t2_0 window_x328 -1.0
 tot_t2_0 window_x329 -1.0
 tot_t2_0 window_x330 -1.0
 tot_t2_0 window_x331 -1.0
 tot_t2_0 window_x332 -1.0
 tot_t2_0 window_x333 -1.0
 tot_t2_0 window_x334 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t3_1 obj -1.0
 z_t3_1 slots_t3 1.0
 z_t3_2 obj -0.5
 z_t3_2 slots_t3 1.0
 z_t3_3 obj -0.3333333333333333
 z_t3_3 slots_t3 1.0
 z_t3_4 obj -0.25
 z_t3_4 slots_t3 1.0
 z_t3_5 obj -0.2
 z_t3_5 slots_t3 1.0
 z_t3_6 obj -0.16666666666666666
 z_t3_6 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
 tot_t3_0 window_x183 -1.0
 tot_t3_0 window_x184 -1.0
 tot_t3_0 window_x185 -1.0
 tot_t3_0 window_x186 -1.0
 tot_t3_0 window_x187 -1.0
 tot_t3_0 window_x188 -1.0
 tot_t3_0 window_x189 -1.0
 tot_t3_0 window_x190 -1.0
 tot_t3_0 window_x191 -1.0
 tot_t3_0 window_x192 -1.0
 tot_t3_0 window_x193 -1.0
 tot_t3_0 window_x194 -1.0
 tot_t3_0 window_x195 -1.0
 tot_t3_0 window_x196 -1.0
 tot_t3_0 window_x197 -1.0
 tot_t3_0 window_x198 -1.0
 tot_t3_0 window_x199 -1.0
 tot_t3_0 window_x200 -1.0
 tot_t3_0 window_x201 -1.0
 tot_t3_0 window_x202 -1.0
 tot_t3_0 window_x203 -1.0
 tot_t3_0 window_x204 -1.0
 tot_t3_0 window_x205 -1.0
 tot_t3_0 window_x206 -1.0
 tot_t3_0 window_x207 -1.0
 tot_t3_0 window_x208 -1.0
 tot_t3_0 window_x209 -1.0
 tot_t3_0 window_x210 -1.0
 tot_t3_0 window_x211 -1.0
 tot_t3_0 window_x212 -1.0
 tot_t3_0 window_x213 -1.0
 tot_t3_0 window_x214 -1.0
 tot_t3_0 window_x215 -1.0
 tot_t3_0 window_x216 -1.0
 tot_t3_0 window_x217 -1.0
 tot_t3_0 window_x218 -1.0
 tot_t3_0 window_x219 -1.0
 tot_t3_0 window_x220 -1.0
 tot_t3_0 window_x221 -1.0
 tot_t3_0 window_x222 -1.0
 tot_t3_0 window_x223 -1.0
 tot_t3_0 window_x224 -1.0
 tot_t3_0 window_x225 -1.0
 tot_t3_0 window_x226 -1.0
 tot_t3_0 window_x227 -1.0
 tot_t3_0 window_x228 -1.0
 tot_t3_0 window_x229 -1.0
 tot_t3_0 window_x230 -1.0
 tot_t3_0 window_x231 -1.0
 tot_t3_0 window_x232 -1.0
 tot_t3_0 window_x233 -1.0
 tot_t3_0 window_x234 -1.0
 tot_t3_0 window_x235 -1.0
 tot_t3_0 window_x236 -1.0
 tot_t3_0 window_x237 -1.0
 tot_t3_0 window_x238 -1.0
 tot_t3_0 window_x239 -1.0
 tot_t3_0 window_x240 -1.0
 tot_t3_0 window_x241 -1.0
 tot_t3_0 window_x242 -1.0
 tot_t3_0 window_x243 -1.0
 tot_t3_0 window_x244 -1.0
 tot_t3_0 window_x335 -1.0
 tot_t3_0 window_x336 -1.0
 tot_t3_0 window_x337 -1.0
 tot_t3_0 window_x338 -1.0
 tot_t3_0 window_x339 -1.0
 tot_t3_0 window_x340 -1.0
 tot_t3_0 window_x341 -1.0
 tot_t3_0 window_x342 -1.0
 tot_t3_0 window_x343 -1.0
 tot_t3_0 window_x344 -1.0
 tot_t3_0 window_x345 -1.0
 tot_t3_0 window_x346 -1.0
 tot_t3_0 window_x347 -1.0
 tot_t3_0 window_x348 -1.0
 tot_t3_0 window_x349 -1.0
 tot_t3_0 window_x350 -1.0
 tot_t3_0 window_x351 -1.0
 tot_t3_0 window_x352 -1.0
 tot_t3_0 window_x353 -1.0
 tot_t3_0 window_x354 -1.0
 tot_t3_0 window_x355 -1.0
 tot_t3_0 window_x356 -1.0
 tot_t3_0 window_x357 -1.0
 tot_t3_0 window_x358 -1.0
 tot_t3_0 window_x359 -1.0
 tot_t3_0 window_x360 -1.0
 tot_t3_0 window_x361 -1.0
 tot_t3_0 window_x362 -1.0
 tot_t3_0 window_x363 -1.0
 tot_t3_0 window_x364 -1.0
 MARKER 'MARKER' 'INTEND'
 bottleneck obj 1.0
 bottleneck bottleneck_x0 -1.0
 bottleneck bottleneck_x1 -1.0
 bottleneck bottleneck_x2 -1.0
 bottleneck bottleneck_x3 -1.0
 bottleneck bottleneck_x4 -1.0
 bottleneck bottleneck_x5 -1.0
 bottleneck bottleneck_x6 -1.0
 bottleneck bottleneck_x7 -1.0
 bottleneck bottleneck_x8 -1.0
 bottleneck bottleneck_x9 -1.0
 bottleneck bottleneck_x10 -1.0
 bottleneck bottleneck_x11 -1.0
 bottleneck bottleneck_x12 -1.0
 bottleneck bottleneck_x13 -1.0
 bottleneck bottleneck_x14 -1.0
 bottleneck bottleneck_x15 -1.0
 bottleneck bottleneck_x16 -1.0
 bottleneck bottleneck_x17 -1.0
 bottleneck bottleneck_x18 -1.0
 bottleneck bottleneck_x19 -1.0
 bottleneck bottleneck_x20 -1.0
 bottleneck bottleneck_x21 -1.0
 bottleneck bottleneck_x22 -1.0
 bottleneck bottleneck_x23 -1.0
 bottleneck bottleneck_x24 -1.0
 bottleneck bottleneck_x25 -1.0
 bottleneck bottleneck_x26 -1.0
 bottleneck bottleneck_x27 -1.0
 bottleneck bottleneck_x28 -1.0
 bottleneck bottleneck_x29 -1.0
 bottleneck bottleneck_x30 -1.0
 bottleneck bottleneck_x31 -1.0
 bottleneck bottleneck_x32 -1.0
 bottleneck bottleneck_x33 -1.0
 bottleneck bottleneck_x34 -1.0
 bottleneck bottleneck_x35 -1.0
 bottleneck bottleneck_x36 -1.0
 bottleneck bottleneck_x37 -1.0
 bottleneck bottleneck_x38 -1.0
 bottleneck bottleneck_x39 -1.0
 bottleneck bottleneck_x40 -1.0
 bottleneck bottleneck_x41 -1.0
 bottleneck bottleneck_x42 -1.0
 bottleneck bottleneck_x43 -1.0
 bottleneck bottleneck_x44 -1.0
 bottleneck bottleneck_x45 -1.0
 bottleneck bottleneck_x46 -1.0
 bottleneck bottleneck_x47 -1.0
 bottleneck bottleneck_x48 -1.0
 bottleneck bottleneck_x49 -1.0
 bottleneck bottleneck_x50 -1.0
 bottleneck bottleneck_x51 -1.0
 bottleneck bottleneck_x52 -1.0
 bottleneck bottleneck_x53 -1.0
 bottleneck bottleneck_x54 -1.0
 bottleneck bottleneck_x55 -1.0
 bottleneck bottleneck_x56 -1.0
 bottleneck bottleneck_x57 -1.0
 bottleneck bottleneck_x58 -1.0
 bottleneck bottleneck_x59 -1.0
 bottleneck bottleneck_x60 -1.0
 bottleneck bottleneck_x61 -1.0
 bottleneck bottleneck_x62 -1.0
 bottleneck bottleneck_x63 -1.0
 bottleneck bottleneck_x64 -1.0
 bottleneck bottleneck_x65 -1.0
 bottleneck bottleneck_x66 -1.0
 bottleneck bottleneck_x67 -1.0
 bottleneck bottleneck_x68 -1.0
 bottleneck bottleneck_x69 -1.0
 bottleneck bottleneck_x70 -1.0
 bottleneck bottleneck_x71 -1.0
 bottleneck bottleneck_x72 -1.0
 bottleneck bottleneck_x73 -1.0
 bottleneck bottleneck_x74 -1.0
 bottleneck bottleneck_x75 -1.0
 bottleneck bottleneck_x76 -1.0
 bottleneck bottleneck_x77 -1.0
 bottleneck bottleneck_x78 -1.0
 bottleneck bottleneck_x79 -1.0
 bottleneck bottleneck_x80 -1.0
 bottleneck bottleneck_x81 -1.0
 bottleneck bottleneck_x82 -1.0
 bottleneck bottleneck_x83 -1.0
 bottleneck bottleneck_x84 -1.0
 bottleneck bottleneck_x85 -1.0
 bottleneck bottleneck_x86 -1.0
 bottleneck bottleneck_x87 -1.0
 bottleneck bottleneck_x88 -1.0
 bottleneck bottleneck_x89 -1.0
 bottleneck bottleneck_x90 -1.0
 bottleneck bottleneck_x91 -1.0
 bottleneck bottleneck_x92 -1.0
 bottleneck bottleneck_x93 -1.0
 bottleneck bottleneck_x94 -1.0
 bottleneck bottleneck_x95 -1.0
 bottleneck bottleneck_x96 -1.0
 bottleneck bottleneck_x97 -1.0
 bottleneck bottleneck_x98 -1.0
 bottleneck bottleneck_x99 -1.0
 bottleneck bottleneck_x100 -1.0
 bottleneck bottleneck_x101 -1.0
 bottleneck bottleneck_x102 -1.0
 bottleneck bottleneck_x103 -1.0
 bottleneck bottleneck_x104 -1.0
 bottleneck bottleneck_x105 -1.0
 bottleneck bottleneck_x106 -1.0
 bottleneck bottleneck_x107 -1.0
 bottleneck bottleneck_x108 -1.0
 bottleneck bottleneck_x109 -1.0
 bottleneck bottleneck_x110 -1.0
 bottleneck bottleneck_x111 -1.0
 bottleneck bottleneck_x112 -1.0
 bottleneck bottleneck_x113 -1.0
 bottleneck bottleneck_x114 -1.0
 bottleneck bottleneck_x115 -1.0
 bottleneck bottleneck_x116 -1.0
 bottleneck bottleneck_x117 -1.0
 bottleneck bottleneck_x118 -1.0
 bottleneck bottleneck_x119 -1.0
 bottleneck bottleneck_x120 -1.0
 bottleneck bottleneck_x121 -1.0
 bottleneck bottleneck_x122 -1.0
 bottleneck bottleneck_x123 -1.0
 bottleneck bottleneck_x124 -1.0
 bottleneck bottleneck_x125 -1.0
 bottleneck bottleneck_x126 -1.0
 bottleneck bottleneck_x127 -1.0
 bottleneck bottleneck_x128 -1.0
 bottleneck bottleneck_x129 -1.0
 bottleneck bottleneck_x130 -1.0
 bottleneck bottleneck_x131 -1.0
 bottleneck bottleneck_x132 -1.0
 bottleneck bottleneck_x133 -1.0
 bottleneck bottleneck_x134 -1.0
 bottleneck bottleneck_x135 -1.0
 bottleneck bottleneck_x136 -1.0
 bottleneck bottleneck_x137 -1.0
 bottleneck bottleneck_x138 -1.0
 bottleneck bottleneck_x139 -1.0
 bottleneck bottleneck_x140 -1.0
 bottleneck bottleneck_x141 -1.0
 bottleneck bottleneck_x142 -1.0
 bottleneck bottleneck_x143 -1.0
 bottleneck bottleneck_x144 -1.0
 bottleneck bottleneck_x145 -1.0
 bottleneck bottleneck_x146 -1.0
 bottleneck bottleneck_x147 -1.0
 bottleneck bottleneck_x148 -1.0
 bottleneck bottleneck_x149 -1.0
 bottleneck bottleneck_x150 -1.0
 bottleneck bottleneck_x151 -1.0
 bottleneck bottleneck_x152 -1.0
 bottleneck bottleneck_x153 -1.0
 bottleneck bottleneck_x154 -1.0
 bottleneck bottleneck_x155 -1.0
 bottleneck bottleneck_x156 -1.0
 bottleneck bottleneck_x157 -1.0
 bottleneck bottleneck_x158 -1.0
 bottleneck bottleneck_x159 -1.0
 bottleneck bottleneck_x160 -1.0
 bottleneck bottleneck_x161 -1.0
 bottleneck bottleneck_x162 -1.0
 bottleneck bottleneck_x163 -1.0
 bottleneck bottleneck_x164 -1.0
 bottleneck bottleneck_x165 -1.0
 bottleneck bottleneck_x166 -1.0
 bottleneck bottleneck_x167 -1.0
 bottleneck bottleneck_x168 -1.0
 bottleneck bottleneck_x169 -1.0
 bottleneck bottleneck_x170 -1.0
 bottleneck bottleneck_x171 -1.0
 bottleneck bottleneck_x172 -1.0
 bottleneck bottleneck_x173 -1.0
 bottleneck bottleneck_x174 -1.0
 bottleneck bottleneck_x175 -1.0
 bottleneck bottleneck_x176 -1.0
 bottleneck bottleneck_x177 -1.0
 bottleneck bottleneck_x178 -1.0
 bottleneck bottleneck_x179 -1.0
 bottleneck bottleneck_x180 -1.0
 bottleneck bottleneck_x181 -1.0
 bottleneck bottleneck_x182 -1.0
 bottleneck bottleneck_x183 -1.0
 bottleneck bottleneck_x184 -1.0
 bottleneck bottleneck_x185 -1.0
 bottleneck bottleneck_x186 -1.0
 bottleneck bottleneck_x187 -1.0
 bottleneck bottleneck_x188 -1.0
 bottleneck bottleneck_x189 -1.0
 bottleneck bottleneck_x190 -1.0
 bottleneck bottleneck_x191 -1.0
 bottleneck bottleneck_x192 -1.0
 bottleneck bottleneck_x193 -1.0
 bottleneck bottleneck_x194 -1.0
 bottleneck bottleneck_x195 -1.0
 bottleneck bottleneck_x196 -1.0
 bottleneck bottleneck_x197 -1.0
 bottleneck bottleneck_x198 -1.0
 bottleneck bottleneck_x199 -1.0
 bottleneck bottleneck_x200 -1.0
 bottleneck bottleneck_x201 -1.0
 bottleneck bottleneck_x202 -1.0
 bottleneck bottleneck_x203 -1.0
 bottleneck bottleneck_x204 -1.0
 bottleneck bottleneck_x205 -1.0
 bottleneck bottleneck_x206 -1.0
 bottleneck bottleneck_x207 -1.0
 bottleneck bottleneck_x208 -1.0
 bottleneck bottleneck_x209 -1.0
 bottleneck bottleneck_x210 -1.0
 bottleneck bottleneck_x211 -1.0
 bottleneck bottleneck_x212 -1.0
 bottleneck bottleneck_x213 -1.0
 bottleneck bottleneck_x214 -1.0
 bottleneck bottleneck_x215 -1.0
 bottleneck bottleneck_x216 -1.0
 bottleneck bottleneck_x217 -1.0
 bottleneck bottleneck_x218 -1.0
 bottleneck bottleneck_x219 -1.0
 bottleneck bottleneck_x220 -1.0
 bottleneck bottleneck_x221 -1.0
 bottleneck bottleneck_x222 -1.0
 bottleneck bottleneck_x223 -1.0
 bottleneck bottleneck_x224 -1.0
 bottleneck bottleneck_x225 -1.0
 bottleneck bottleneck_x226 -1.0
 bottleneck bottleneck_x227 -1.0
 bottleneck bottleneck_x228 -1.0
 bottleneck bottleneck_x229 -1.0
 bottleneck bottleneck_x230 -1.0
 bottleneck bottleneck_x231 -1.0
 bottleneck bottleneck_x232 -1.0
 bottleneck bottleneck_x233 -1.0
 bottleneck bottleneck_x234 -1.0
 bottleneck bottleneck_x235 -1.0
 bottleneck bottleneck_x236 -1.0
 bottleneck bottleneck_x237 -1.0
 bottleneck bottleneck_x238 -1.0
 bottleneck bottleneck_x239 -1.0
 bottleneck bottleneck_x240 -1.0
 bottleneck bottleneck_x241 -1.0
 bottleneck bottleneck_x242 -1.0
 bottleneck bottleneck_x243 -1.0
 bottleneck bottleneck_x244 -1.0
 bottleneck bottleneck_x245 -1.0
 bottleneck bottleneck_x246 -1.0
 bottleneck bottleneck_x247 -1.0
 bottleneck bottleneck_x248 -1.0
 bottleneck bottleneck_x249 -1.0
 bottleneck bottleneck_x250 -1.0
 bottleneck bottleneck_x251 -1.0
 bottleneck bottleneck_x252 -1.0
 bottleneck bottleneck_x253 -1.0
 bottleneck bottleneck_x254 -1.0
 bottleneck bottleneck_x255 -1.0
 bottleneck bottleneck_x256 -1.0
 bottleneck bottleneck_x257 -1.0
 bottleneck bottleneck_x258 -1.0
 bottleneck bottleneck_x259 -1.0
 bottleneck bottleneck_x260 -1.0
 bottleneck bottleneck_x261 -1.0
 bottleneck bottleneck_x262 -1.0
 bottleneck bottleneck_x263 -1.0
 bottleneck bottleneck_x264 -1.0
 bottleneck bottleneck_x265 -1.0
 bottleneck bottleneck_x266 -1.0
 bottleneck bottleneck_x267 -1.0
 bottleneck bottleneck_x268 -1.0
 bottleneck bottleneck_x269 -1.0
 bottleneck bottleneck_x270 -1.0
 bottleneck bottleneck_x271 -1.0
 bottleneck bottleneck_x272 -1.0
 bottleneck bottleneck_x273 -1.0
 bottleneck bottleneck_x274 -1.0
 bottleneck bottleneck_x275 -1.0
 bottleneck bottleneck_x276 -1.0
 bottleneck bottleneck_x277 -1.0
 bottleneck bottleneck_x278 -1.0
 bottleneck bottleneck_x279 -1.0
 bottleneck bottleneck_x280 -1.0
 bottleneck bottleneck_x281 -1.0
 bottleneck bottleneck_x282 -1.0
 bottleneck bottleneck_x283 -1.0
 bottleneck bottleneck_x284 -1.0
 bottleneck bottleneck_x285 -1.0
 bottleneck bottleneck_x286 -1.0
 bottleneck bottleneck_x287 -1.0
 bottleneck bottleneck_x288 -1.0
 bottleneck bottleneck_x289 -1.0
 bottleneck bottleneck_x290 -1.0
 bottleneck bottleneck_x291 -1.0
 bottleneck bottleneck_x292 -1.0
 bottleneck bottleneck_x293 -1.0
 bottleneck bottleneck_x294 -1.0
 bottleneck bottleneck_x295 -1.0
 bottleneck bottleneck_x296 -1.0
 bottleneck bottleneck_x297 -1.0
 bottleneck bottleneck_x298 -1.0
 bottleneck bottleneck_x299 -1.0
 bottleneck bottleneck_x300 -1.0
 bottleneck bottleneck_x301 -1.0
 bottleneck bottleneck_x302 -1.0
 bottleneck bottleneck_x303 -1.0
 bottleneck bottleneck_x304 -1.0
 bottleneck bottleneck_x305 -1.0
 bottleneck bottleneck_x306 -1.0
 bottleneck bottleneck_x307 -1.0
 bottleneck bottleneck_x308 -1.0
 bottleneck bottleneck_x309 -1.0
 bottleneck bottleneck_x310 -1.0
 bottleneck bottleneck_x311 -1.0
 bottleneck bottleneck_x312 -1.0
 bottleneck bottleneck_x313 -1.0
 bottleneck bottleneck_x314 -1.0
 bottleneck bottleneck_x315 -1.0
 bottleneck bottleneck_x316 -1.0
 bottleneck bottleneck_x317 -1.0
 bottleneck bottleneck_x318 -1.0
 bottleneck bottleneck_x319 -1.0
 bottleneck bottleneck_x320 -1.0
 bottleneck bottleneck_x321 -1.0
 bottleneck bottleneck_x322 -1.0
 bottleneck bottleneck_x323 -1.0
 bottleneck bottleneck_x324 -1.0
 bottleneck bottleneck_x325 -1.0
 bottleneck bottleneck_x326 -1.0
 bottleneck bottleneck_x327 -1.0
 bottleneck bottleneck_x328 -1.0
 bottleneck bottleneck_x329 -1.0
 bottleneck bottleneck_x330 -1.0
 bottleneck bottleneck_x331 -1.0
 bottleneck bottleneck_x332 -1.0
 bottleneck bottleneck_x333 -1.0
 bottleneck bottleneck_x334 -1.0
 bottleneck bottleneck_x335 -1.0
 bottleneck bottleneck_x336 -1.0
 bottleneck bottleneck_x337 -1.0
 bottleneck bottleneck_x338 -1.0
 bottleneck bottleneck_x339 -1.0
 bottleneck bottleneck_x340 -1.0
 bottleneck bottleneck_x341 -1.0
 bottleneck bottleneck_x342 -1.0
 bottleneck bottleneck_x343 -1.0
 bottleneck bottleneck_x344 -1.0
 bottleneck bottleneck_x345 -1.0
 bottleneck bottleneck_x346 -1.0
 bottleneck bottleneck_x347 -1.0
 bottleneck bottleneck_x348 -1.0
 bottleneck bottleneck_x349 -1.0
 bottleneck bottleneck_x350 -1.0
 bottleneck bottleneck_x351 -1.0
 bottleneck bottleneck_x352 -1.0
 bottleneck bottleneck_x353 -1.0
 bottleneck bottleneck_x354 -1.0
 bottleneck bottleneck_x355 -1.0
 bottleneck bottleneck_x356 -1.0
 bottleneck bottleneck_x357 -1.0
 bottleneck bottleneck_x358 -1.0
 bottleneck bottleneck_x359 -1.0
 bottleneck bottleneck_x360 -1.0
 bottleneck bottleneck_x361 -1.0
 bottleneck bottleneck_x362 -1.0
 bottleneck bottleneck_x363 -1.0
 bottleneck bottleneck_x364 -1.0
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
 rhs one_v5 1.0
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v0_t0
 BV bnd x2_v0_t0
 BV bnd x3_v0_t0
 BV bnd x4_v0_t0
 BV bnd x5_v0_t0
 BV bnd x6_v0_t0
 BV bnd x7_v0_t0
 BV bnd x8_v0_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v1_t0
 BV bnd x15_v1_t0
 BV bnd x16_v1_t0
 BV bnd x17_v1_t0
 BV bnd x18_v1_t0
 BV bnd x19_v1_t0
 BV bnd x20_v1_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v2_t0
 BV bnd x27_v2_t0
 BV bnd x28_v2_t0
 BV bnd x29_v2_t0
 BV bnd x30_v2_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 BV bnd x38_v3_t0
 BV bnd x39_v3_t0
 BV bnd x40_v3_t0
 BV bnd x41_v3_t0
 BV bnd x42_v4_t0
 BV bnd x43_v4_t0
 BV bnd x44_v4_t0
 BV bnd x45_v4_t0
 BV bnd x46_v4_t0
 BV bnd x47_v4_t0
 BV bnd x48_v4_t0
 BV bnd x49_v4_t0
 BV bnd x50_v4_t0
 BV bnd x51_v4_t0
 BV bnd x52_v4_t0
 BV bnd x53_v5_t0
 BV bnd x54_v5_t0
 BV bnd x55_v5_t0
 BV bnd x56_v5_t0
 BV bnd x57_v5_t0
 BV bnd x58_v5_t0
 BV bnd x59_v5_t0
 BV bnd x60_v5_t0
 BV bnd x61_v5_t0
 BV bnd x62_v5_t0
 BV bnd x63_v5_t0
 BV bnd x64_v0_t1
 BV bnd x65_v0_t1
 BV bnd x66_v0_t1
 BV bnd x67_v0_t1
 BV bnd x68_v0_t1
 BV bnd x69_v0_t1
 BV bnd x70_v0_t1
 BV bnd x71_v0_t1
 BV bnd x72_v1_t1
 BV bnd x73_v1_t1
 BV bnd x74_v1_t1
 BV bnd x75_v1_t1
 BV bnd x76_v1_t1
 BV bnd x77_v1_t1
 BV bnd x78_v1_t1
 BV bnd x79_v1_t1
 BV bnd x80_v1_t1
 BV bnd x81_v1_t1
 BV bnd x82_v1_t1
 BV bnd x83_v2_t1
 BV bnd x84_v2_t1
 BV bnd x85_v2_t1
 BV bnd x86_v2_t1
 BV bnd x87_v2_t1
 BV bnd x88_v2_t1
 BV bnd x89_v2_t1
 BV bnd x90_v2_t1
 BV bnd x91_v2_t1
 BV bnd x92_v2_t1
 BV bnd x93_v3_t1
 BV bnd x94_v3_t1
 BV bnd x95_v3_t1
 BV bnd x96_v3_t1
 BV bnd x97_v3_t1
 BV bnd x98_v3_t1
 BV bnd x99_v3_t1
 BV bnd x100_v3_t1
 BV bnd x101_v3_t1
 BV bnd x102_v3_t1
 BV bnd x103_v4_t1
 BV bnd x104_v4_t1
 BV bnd x105_v4_t1
 BV bnd x106_v4_t1
 BV bnd x107_v4_t1
 BV bnd x108_v4_t1
 BV bnd x109_v4_t1
 BV bnd x110_v4_t1
 BV bnd x111_v4_t1
 BV bnd x112_v4_t1
 BV bnd x113_v5_t1
 BV bnd x114_v5_t1
 BV bnd x115_v5_t1
 BV bnd x116_v5_t1
 BV bnd x117_v5_t1
 BV bnd x118_v5_t1
 BV bnd x119_v5_t1
 BV bnd x120_v5_t1
 BV bnd x121_v5_t1
 BV bnd x122_v5_t1
 BV bnd x123_v0_t2
 BV bnd x124_v0_t2
 BV bnd x125_v0_t2
 BV bnd x126_v0_t2
 BV bnd x127_v0_t2
 BV bnd x128_v0_t2
 BV bnd x129_v0_t2
 BV bnd x130_v0_t2
 BV bnd x131_v1_t2
 BV bnd x132_v1_t2
 BV bnd x133_v1_t2
 BV bnd x134_v1_t2
 BV bnd x135_v1_t2
 BV bnd x136_v1_t2
 BV bnd x137_v1_t2
 BV bnd x138_v1_t2
 BV bnd x139_v1_t2
 BV bnd x140_v1_t2
 BV bnd x141_v1_t2
 BV bnd x142_v2_t2
 BV bnd x143_v2_t2
 BV bnd x144_v2_t2
 BV bnd x145_v2_t2
 BV bnd x146_v2_t2
 BV bnd x147_v2_t2
 BV bnd x148_v2_t2
 BV bnd x149_v2_t2
 BV bnd x150_v2_t2
 BV bnd x151_v2_t2
 BV bnd x152_v3_t2
 BV bnd x153_v3_t2
 BV bnd x154_v3_t2
 BV bnd x155_v3_t2
 BV bnd x156_v3_t2
 BV bnd x157_v3_t2
 BV bnd x158_v3_t2
 BV bnd x159_v3_t2
 BV bnd x160_v3_t2
 BV bnd x161_v3_t2
 BV bnd x162_v3_t2
 BV bnd x163_v4_t2
 BV bnd x164_v4_t2
 BV bnd x165_v4_t2
 BV bnd x166_v4_t2
 BV bnd x167_v4_t2
 BV bnd x168_v4_t2
 BV bnd x169_v4_t2
 BV bnd x170_v4_t2
 BV bnd x171_v4_t2
 BV bnd x172_v4_t2
 BV bnd x173_v5_t2
 BV bnd x174_v5_t2
 BV bnd x175_v5_t2
 BV bnd x176_v5_t2
 BV bnd x177_v5_t2
 BV bnd x178_v5_t2
 BV bnd x179_v5_t2
 BV bnd x180_v5_t2
 BV bnd x181_v5_t2
 BV bnd x182_v5_t2
 BV bnd x183_v0_t3
 BV bnd x184_v0_t3
 BV bnd x185_v0_t3
 BV bnd x186_v0_t3
 BV bnd x187_v0_t3
 BV bnd x188_v0_t3
 BV bnd x189_v0_t3
 BV bnd x190_v0_t3
 BV bnd x191_v1_t3
 BV bnd x192_v1_t3
 BV bnd x193_v1_t3
 BV bnd x194_v1_t3
 BV bnd x195_v1_t3
 BV bnd x196_v1_t3
 BV bnd x197_v1_t3
 BV bnd x198_v1_t3
 BV bnd x199_v1_t3
 BV bnd x200_v1_t3
 BV bnd x201_v1_t3
 BV bnd x202_v1_t3
 BV bnd x203_v2_t3
 BV bnd x204_v2_t3
 BV bnd x205_v2_t3
 BV bnd x206_v2_t3
 BV bnd x207_v2_t3
 BV bnd x208_v2_t3
 BV bnd x209_v2_t3
 BV bnd x210_v2_t3
 BV bnd x211_v2_t3
 BV bnd x212_v2_t3
 BV bnd x213_v3_t3
 BV bnd x214_v3_t3
 BV bnd x215_v3_t3
 BV bnd x216_v3_t3
 BV bnd x217_v3_t3
 BV bnd x218_v3_t3
 BV bnd x219_v3_t3
 BV bnd x220_v3_t3
 BV bnd x221_v3_t3
 BV bnd x222_v3_t3
 BV bnd x223_v3_t3
 BV bnd x224_v3_t3
 BV bnd x225_v4_t3
 BV bnd x226_v4_t3
 BV bnd x227_v4_t3
 BV bnd x228_v4_t3
 BV bnd x229_v4_t3
 BV bnd x230_v4_t3
 BV bnd x231_v4_t3
 BV bnd x232_v4_t3
 BV bnd x233_v4_t3
 BV bnd x234_v4_t3
 BV bnd x235_v5_t3
 BV bnd x236_v5_t3
 BV bnd x237_v5_t3
 BV bnd x238_v5_t3
 BV bnd x239_v5_t3
 BV bnd x240_v5_t3
 BV bnd x241_v5_t3
 BV bnd x242_v5_t3
 BV bnd x243_v5_t3
 BV bnd x244_v5_t3
 BV bnd x245_v0_t0
 BV bnd x246_v0_t0
 BV bnd x247_v0_t0
 BV bnd x248_v0_t0
 BV bnd x249_v0_t0
 BV bnd x250_v1_t0
 BV bnd x251_v1_t0
 BV bnd x252_v1_t0
 BV bnd x253_v1_t0
 BV bnd x254_v1_t0
 BV bnd x255_v2_t0
 BV bnd x256_v2_t0
 BV bnd x257_v2_t0
 BV bnd x258_v2_t0
 BV bnd x259_v2_t0
 BV bnd x260_v3_t0
 BV bnd x261_v3_t0
 BV bnd x262_v3_t0
 BV bnd x263_v3_t0
 BV bnd x264_v3_t0
 BV bnd x265_v4_t0
 BV bnd x266_v4_t0
 BV bnd x267_v4_t0
 BV bnd x268_v4_t0
 BV bnd x269_v4_t0
 BV bnd x270_v5_t0
 BV bnd x271_v5_t0
 BV bnd x272_v5_t0
 BV bnd x273_v5_t0
 BV bnd x274_v5_t0
 BV bnd x275_v0_t1
 BV bnd x276_v0_t1
 BV bnd x277_v0_t1
 BV bnd x278_v0_t1
 BV bnd x279_v0_t1
 BV bnd x280_v1_t1
 BV bnd x281_v1_t1
 BV bnd x282_v1_t1
 BV bnd x283_v1_t1
 BV bnd x284_v1_t1
 BV bnd x285_v2_t1
 BV bnd x286_v2_t1
 BV bnd x287_v2_t1
 BV bnd x288_v2_t1
 BV bnd x289_v2_t1
 BV bnd x290_v3_t1
 BV bnd x291_v3_t1
 BV bnd x292_v3_t1
 BV bnd x293_v3_t1
 BV bnd x294_v3_t1
 BV bnd x295_v4_t1
 BV bnd x296_v4_t1
 BV bnd x297_v4_t1
 BV bnd x298_v4_t1
 BV bnd x299_v4_t1
 BV bnd x300_v5_t1
 BV bnd x301_v5_t1
 BV bnd x302_v5_t1
 BV bnd x303_v5_t1
 BV bnd x304_v5_t1
 BV bnd x305_v0_t2
 BV bnd x306_v0_t2
 BV bnd x307_v0_t2
 BV bnd x308_v0_t2
 BV bnd x309_v0_t2
 BV bnd x310_v1_t2
 BV bnd x311_v1_t2
 BV bnd x312_v1_t2
 BV bnd x313_v1_t2
 BV bnd x314_v1_t2
 BV bnd x315_v2_t2
 BV bnd x316_v2_t2
 BV bnd x317_v2_t2
 BV bnd x318_v2_t2
 BV bnd x319_v2_t2
 BV bnd x320_v3_t2
 BV bnd x321_v3_t2
 BV bnd x322_v3_t2
 BV bnd x323_v3_t2
 BV bnd x324_v3_t2
 BV bnd x325_v4_t2
 BV bnd x326_v4_t2
 BV bnd x327_v4_t2
 BV bnd x328_v4_t2
 BV bnd x329_v4_t2
 BV bnd x330_v5_t2
 BV bnd x331_v5_t2
 BV bnd x332_v5_t2
 BV bnd x333_v5_t2
 BV bnd x334_v5_t2
 BV bnd x335_v0_t3
 BV bnd x336_v0_t3
 BV bnd x337_v0_t3
 BV bnd x338_v0_t3
 BV bnd x339_v0_t3
 BV bnd x340_v1_t3
 BV bnd x341_v1_t3
 BV bnd x342_v1_t3
 BV bnd x343_v1_t3
 BV bnd x344_v1_t3
 BV bnd x345_v2_t3
 BV bnd x346_v2_t3
 BV bnd x347_v2_t3
 BV bnd x348_v2_t3
 BV bnd x349_v2_t3
 BV bnd x350_v3_t3
 BV bnd x351_v3_t3
 BV bnd x352_v3_t3
 BV bnd x353_v3_t3
 BV bnd x354_v3_t3
 BV bnd x355_v4_t3
 BV bnd x356_v4_t3
 BV bnd x357_v4_t3
 BV bnd x358_v4_t3
 BV bnd x359_v4_t3
 BV bnd x360_v5_t3
 BV bnd x361_v5_t3
 BV bnd x362_v5_t3
 BV bnd x363_v5_t3
 BV bnd x364_v5_t3
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 LO bnd y2 1.0
 UP bnd y2 1.0
 LO bnd y3 1.0
 UP bnd y3 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 UP bnd z_t0_4 1.0
 UP bnd z_t0_5 1.0
 UP bnd z_t0_6 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 UP bnd z_t1_5 1.0
 UP bnd z_t1_6 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 UP bnd z_t2_5 1.0
 UP bnd z_t2_6 1.0
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 UP bnd z_t3_5 1.0
 UP bnd z_t3_6 1.0
 BV bnd tot_t3_0
ENDATA
