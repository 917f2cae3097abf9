NAME cluttered-20-minmax-arrival
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
 L one_v4
 L one_v5
 L one_v6
 L one_v7
 L one_v8
 L one_v9
 L one_v10
 L one_v11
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
 L window_x245
 L window_x246
 L window_x247
 L window_x248
 L window_x249
 L window_x250
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
 L window_x60
 L window_x61
 L window_x62
 L window_x63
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
 L window_x123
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
 L window_x305
 L window_x306
 L window_x307
 L window_x308
 L window_x309
 L window_x310
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x183
 L window_x184
 L window_x185
 L window_x186
 L window_x187
 L window_x188
 L window_x189
 L window_x190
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
 L window_x365
 L window_x366
 L window_x367
 L window_x368
 L window_x369
 L window_x370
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
 L bottleneck_x365
 L bottleneck_x366
 L bottleneck_x367
 L bottleneck_x368
 L bottleneck_x369
 L bottleneck_x370
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.5273575431237906
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.45713953617246056
 x1_v1_t0 obj 0.712515129787305
 x1_v1_t0 one_v1 1.0
 x1_v1_t0 teammax_t0 1.0
 x1_v1_t0 teammin_t0 -1.0
 x1_v1_t0 slots_t0 -1.0
 x1_v1_t0 window_x1 1.0
 x1_v1_t0 bottleneck_x1 0.4361336794629139
 x2_v1_t0 obj 0.7229940779016744
 x2_v1_t0 one_v1 1.0
 x2_v1_t0 teammax_t0 1.0
 x2_v1_t0 teammin_t0 -1.0
 x2_v1_t0 slots_t0 -1.0
 x2_v1_t0 window_x2 1.0
 x2_v1_t0 bottleneck_x2 0.5556103572173393
 x3_v1_t0 obj 0.7153724924582705
 x3_v1_t0 one_v1 1.0
 x3_v1_t0 teammax_t0 1.0
 x3_v1_t0 teammin_t0 -1.0
 x3_v1_t0 slots_t0 -1.0
 x3_v1_t0 window_x3 1.0
 x3_v1_t0 bottleneck_x3 0.4660467515839806
 x4_v1_t0 obj 0.7136534194698332
 x4_v1_t0 one_v1 1.0
 x4_v1_t0 teammax_t0 1.0
 x4_v1_t0 teammin_t0 -1.0
 x4_v1_t0 slots_t0 -1.0
 x4_v1_t0 window_x4 1.0
 x4_v1_t0 bottleneck_x4 0.4500092729731766
 x5_v1_t0 obj 0.7147194058183273
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x5_v1_t0 bottleneck_x5 0.43893658071902203
 x6_v1_t0 obj 0.7218377379686337
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.4591734209510621
 x7_v2_t0 obj 0.6259127558152591
 x7_v2_t0 one_v2 1.0
 x7_v2_t0 teammax_t0 1.0
 x7_v2_t0 teammin_t0 -1.0
 x7_v2_t0 slots_t0 -1.0
 x7_v2_t0 window_x7 1.0
 x7_v2_t0 bottleneck_x7 0.4164201849019136
 x8_v2_t0 obj 0.639767695219634
 x8_v2_t0 one_v2 1.0
 x8_v2_t0 teammax_t0 1.0
 x8_v2_t0 teammin_t0 -1.0
 x8_v2_t0 slots_t0 -1.0
 x8_v2_t0 window_x8 1.0
 x8_v2_t0 bottleneck_x8 0.44412219385281443
 x9_v2_t0 obj 0.6311279817393913
 x9_v2_t0 one_v2 1.0
 x9_v2_t0 teammax_t0 1.0
 x9_v2_t0 teammin_t0 -1.0
 x9_v2_t0 slots_t0 -1.0
 x9_v2_t0 window_x9 1.0
 x9_v2_t0 bottleneck_x9 0.42302802307529375
 x10_v2_t0 obj 0.6253562026563718
 x10_v2_t0 one_v2 1.0
 x10_v2_t0 teammax_t0 1.0
 x10_v2_t0 teammin_t0 -1.0
 x10_v2_t0 slots_t0 -1.0
 x10_v2_t0 window_x10 1.0
 x10_v2_t0 bottleneck_x10 0.42860395070026946
 x11_v2_t0 obj 0.6255654940747377
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x11_v2_t0 bottleneck_x11 0.4408842148708363
 x12_v2_t0 obj 0.6269655802045185
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x12_v2_t0 bottleneck_x12 0.46687842515027894
 x13_v3_t0 obj 0.4096668524799899
 x13_v3_t0 one_v3 1.0
 x13_v3_t0 teammax_t0 1.0
 x13_v3_t0 teammin_t0 -1.0
 x13_v3_t0 slots_t0 -1.0
 x13_v3_t0 window_x13 1.0
 x13_v3_t0 bottleneck_x13 0.5118481384155008
 x14_v3_t0 obj 0.45533147419776365
 x14_v3_t0 one_v3 1.0
 x14_v3_t0 teammax_t0 1.0
 x14_v3_t0 teammin_t0 -1.0
 x14_v3_t0 slots_t0 -1.0
 x14_v3_t0 window_x14 1.0
 x14_v3_t0 bottleneck_x14 0.4938533674488957
 x15_v3_t0 obj 0.4268889878108702
 x15_v3_t0 one_v3 1.0
 x15_v3_t0 teammax_t0 1.0
 x15_v3_t0 teammin_t0 -1.0
 x15_v3_t0 slots_t0 -1.0
 x15_v3_t0 window_x15 1.0
 x15_v3_t0 bottleneck_x15 0.5427020311101938
 x16_v3_t0 obj 0.4124730414304469
 x16_v3_t0 one_v3 1.0
 x16_v3_t0 teammax_t0 1.0
 x16_v3_t0 teammin_t0 -1.0
 x16_v3_t0 slots_t0 -1.0
 x16_v3_t0 window_x16 1.0
 x16_v3_t0 bottleneck_x16 0.5243942143283922
 x17_v3_t0 obj 0.44678459211786353
 x17_v3_t0 one_v3 1.0
 x17_v3_t0 teammax_t0 1.0
 x17_v3_t0 teammin_t0 -1.0
 x17_v3_t0 slots_t0 -1.0
 x17_v3_t0 window_x17 1.0
 x17_v3_t0 bottleneck_x17 0.518847993486528
 x18_v3_t0 obj 0.6268630803272723
 x18_v3_t0 one_v3 1.0
 x18_v3_t0 teammax_t0 1.0
 x18_v3_t0 teammin_t0 -1.0
 x18_v3_t0 slots_t0 -1.0
 x18_v3_t0 window_x18 1.0
 x18_v3_t0 bottleneck_x18 0.5396586007582351
 x19_v4_t0 obj 0.584004654220747
 x19_v4_t0 one_v4 1.0
 x19_v4_t0 teammax_t0 1.0
 x19_v4_t0 teammin_t0 -1.0
 x19_v4_t0 slots_t0 -1.0
 x19_v4_t0 window_x19 1.0
 x19_v4_t0 bottleneck_x19 0.2841651933099541
 x20_v4_t0 obj 0.7314364635041342
 x20_v4_t0 one_v4 1.0
 x20_v4_t0 teammax_t0 1.0
 x20_v4_t0 teammin_t0 -1.0
 x20_v4_t0 slots_t0 -1.0
 x20_v4_t0 window_x20 1.0
 x20_v4_t0 bottleneck_x20 0.30280918623102265
 x21_v4_t0 obj 0.6277911495006382
 x21_v4_t0 one_v4 1.0
 x21_v4_t0 teammax_t0 1.0
 x21_v4_t0 teammin_t0 -1.0
 x21_v4_t0 slots_t0 -1.0
 x21_v4_t0 window_x21 1.0
 x21_v4_t0 bottleneck_x21 0.2887517868497982
 x22_v4_t0 obj 0.5822172970718577
 x22_v4_t0 one_v4 1.0
 x22_v4_t0 teammax_t0 1.0
 x22_v4_t0 teammin_t0 -1.0
 x22_v4_t0 slots_t0 -1.0
 x22_v4_t0 window_x22 1.0
 x22_v4_t0 bottleneck_x22 0.29384589278836887
 x23_v4_t0 obj 0.6099838488971431
 x23_v4_t0 one_v4 1.0
 x23_v4_t0 teammax_t0 1.0
 x23_v4_t0 teammin_t0 -1.0
 x23_v4_t0 slots_t0 -1.0
 x23_v4_t0 window_x23 1.0
 x23_v4_t0 bottleneck_x23 0.31467726104309324
 x24_v5_t0 obj 0.545047820255223
 x24_v5_t0 one_v5 1.0
 x24_v5_t0 teammax_t0 1.0
 x24_v5_t0 teammin_t0 -1.0
 x24_v5_t0 slots_t0 -1.0
 x24_v5_t0 window_x24 1.0
 x24_v5_t0 bottleneck_x24 0.39647915334089406
 x25_v5_t0 obj 0.5474535028146259
 x25_v5_t0 one_v5 1.0
 x25_v5_t0 teammax_t0 1.0
 x25_v5_t0 teammin_t0 -1.0
 x25_v5_t0 slots_t0 -1.0
 x25_v5_t0 window_x25 1.0
 x25_v5_t0 bottleneck_x25 0.4326358653441347
 x26_v5_t0 obj 0.5467497418792024
 x26_v5_t0 one_v5 1.0
 x26_v5_t0 teammax_t0 1.0
 x26_v5_t0 teammin_t0 -1.0
 x26_v5_t0 slots_t0 -1.0
 x26_v5_t0 window_x26 1.0
 x26_v5_t0 bottleneck_x26 0.41549725253692166
 x27_v5_t0 obj 0.5447253777831145
 x27_v5_t0 one_v5 1.0
 x27_v5_t0 teammax_t0 1.0
 x27_v5_t0 teammin_t0 -1.0
 x27_v5_t0 slots_t0 -1.0
 x27_v5_t0 window_x27 1.0
 x27_v5_t0 bottleneck_x27 0.39866524410412507
 x28_v6_t0 obj 0.3547692847395011
 x28_v6_t0 one_v6 1.0
 x28_v6_t0 teammax_t0 1.0
 x28_v6_t0 teammin_t0 -1.0
 x28_v6_t0 slots_t0 -1.0
 x28_v6_t0 window_x28 1.0
 x28_v6_t0 bottleneck_x28 0.4092809002991701
 x29_v6_t0 obj 0.424497289480047
 x29_v6_t0 one_v6 1.0
 x29_v6_t0 teammax_t0 1.0
 x29_v6_t0 teammin_t0 -1.0
 x29_v6_t0 slots_t0 -1.0
 x29_v6_t0 window_x29 1.0
 x29_v6_t0 bottleneck_x29 0.4100639901032653
 x30_v6_t0 obj 0.47256562230322735
 x30_v6_t0 one_v6 1.0
 x30_v6_t0 teammax_t0 1.0
 x30_v6_t0 teammin_t0 -1.0
 x30_v6_t0 slots_t0 -1.0
 x30_v6_t0 window_x30 1.0
 x30_v6_t0 bottleneck_x30 0.3949629455058144
 x31_v7_t0 obj 0.6512467778915098
 x31_v7_t0 one_v7 1.0
 x31_v7_t0 teammax_t0 1.0
 x31_v7_t0 teammin_t0 -1.0
 x31_v7_t0 slots_t0 -1.0
 x31_v7_t0 window_x31 1.0
 x31_v7_t0 bottleneck_x31 0.4303299371264669
 x32_v7_t0 obj 0.5354113595866696
 x32_v7_t0 one_v7 1.0
 x32_v7_t0 teammax_t0 1.0
 x32_v7_t0 teammin_t0 -1.0
 x32_v7_t0 slots_t0 -1.0
 x32_v7_t0 window_x32 1.0
 x32_v7_t0 bottleneck_x32 0.4307863799356988
 x33_v7_t0 obj 0.4965866774204302
 x33_v7_t0 one_v7 1.0
 x33_v7_t0 teammax_t0 1.0
 x33_v7_t0 teammin_t0 -1.0
 x33_v7_t0 slots_t0 -1.0
 x33_v7_t0 window_x33 1.0
 x33_v7_t0 bottleneck_x33 0.4406050903760666
 x34_v7_t0 obj 0.5711101188694739
 x34_v7_t0 one_v7 1.0
 x34_v7_t0 teammax_t0 1.0
 x34_v7_t0 teammin_t0 -1.0
 x34_v7_t0 slots_t0 -1.0
 x34_v7_t0 window_x34 1.0
 x34_v7_t0 bottleneck_x34 0.4344364234120889
 x35_v7_t0 obj 0.5568439813851483
 x35_v7_t0 one_v7 1.0
 x35_v7_t0 teammax_t0 1.0
 x35_v7_t0 teammin_t0 -1.0
 x35_v7_t0 slots_t0 -1.0
 x35_v7_t0 window_x35 1.0
 x35_v7_t0 bottleneck_x35 0.43550060673132945
 x36_v7_t0 obj 0.6418379008541754
 x36_v7_t0 one_v7 1.0
 x36_v7_t0 teammax_t0 1.0
 x36_v7_t0 teammin_t0 -1.0
 x36_v7_t0 slots_t0 -1.0
 x36_v7_t0 window_x36 1.0
 x36_v7_t0 bottleneck_x36 0.430889430336946
 x37_v7_t0 obj 0.5687858398208185
 x37_v7_t0 one_v7 1.0
 x37_v7_t0 teammax_t0 1.0
 x37_v7_t0 teammin_t0 -1.0
 x37_v7_t0 slots_t0 -1.0
 x37_v7_t0 window_x37 1.0
 x37_v7_t0 bottleneck_x37 0.4346890006433788
 x38_v8_t0 obj 0.5208023461616762
 x38_v8_t0 one_v8 1.0
 x38_v8_t0 teammax_t0 1.0
 x38_v8_t0 teammin_t0 -1.0
 x38_v8_t0 slots_t0 -1.0
 x38_v8_t0 window_x38 1.0
 x38_v8_t0 bottleneck_x38 0.2405680405707647
 x39_v8_t0 obj 0.5349497549552045
 x39_v8_t0 one_v8 1.0
 x39_v8_t0 teammax_t0 1.0
 x39_v8_t0 teammin_t0 -1.0
 x39_v8_t0 slots_t0 -1.0
 x39_v8_t0 window_x39 1.0
 x39_v8_t0 bottleneck_x39 0.26219268706002624
 x40_v8_t0 obj 0.5244034282504488
 x40_v8_t0 one_v8 1.0
 x40_v8_t0 teammax_t0 1.0
 x40_v8_t0 teammin_t0 -1.0
 x40_v8_t0 slots_t0 -1.0
 x40_v8_t0 window_x40 1.0
 x40_v8_t0 bottleneck_x40 0.2489262693923282
 x41_v8_t0 obj 0.5342321414226306
 x41_v8_t0 one_v8 1.0
 x41_v8_t0 teammax_t0 1.0
 x41_v8_t0 teammin_t0 -1.0
 x41_v8_t0 slots_t0 -1.0
 x41_v8_t0 window_x41 1.0
 x41_v8_t0 bottleneck_x41 0.2454371335414236
 x42_v8_t0 obj 0.5850963184177939
 x42_v8_t0 one_v8 1.0
 x42_v8_t0 teammax_t0 1.0
 x42_v8_t0 teammin_t0 -1.0
 x42_v8_t0 slots_t0 -1.0
 x42_v8_t0 window_x42 1.0
 x42_v8_t0 bottleneck_x42 0.251658313687774
 x43_v8_t0 obj 0.5658508766996312
 x43_v8_t0 one_v8 1.0
 x43_v8_t0 teammax_t0 1.0
 x43_v8_t0 teammin_t0 -1.0
 x43_v8_t0 slots_t0 -1.0
 x43_v8_t0 window_x43 1.0
 x43_v8_t0 bottleneck_x43 0.290913383962765
 x44_v9_t0 obj 0.35085291734059776
 x44_v9_t0 one_v9 1.0
 x44_v9_t0 teammax_t0 1.0
 x44_v9_t0 teammin_t0 -1.0
 x44_v9_t0 slots_t0 -1.0
 x44_v9_t0 window_x44 1.0
 x44_v9_t0 bottleneck_x44 0.4182730354626237
 x45_v9_t0 obj 0.43210583464308533
 x45_v9_t0 one_v9 1.0
 x45_v9_t0 teammax_t0 1.0
 x45_v9_t0 teammin_t0 -1.0
 x45_v9_t0 slots_t0 -1.0
 x45_v9_t0 window_x45 1.0
 x45_v9_t0 bottleneck_x45 0.4424240272694513
 x46_v9_t0 obj 0.3672098666023698
 x46_v9_t0 one_v9 1.0
 x46_v9_t0 teammax_t0 1.0
 x46_v9_t0 teammin_t0 -1.0
 x46_v9_t0 slots_t0 -1.0
 x46_v9_t0 window_x46 1.0
 x46_v9_t0 bottleneck_x46 0.4242142127427402
 x47_v9_t0 obj 0.35550720288223925
 x47_v9_t0 one_v9 1.0
 x47_v9_t0 teammax_t0 1.0
 x47_v9_t0 teammin_t0 -1.0
 x47_v9_t0 slots_t0 -1.0
 x47_v9_t0 window_x47 1.0
 x47_v9_t0 bottleneck_x47 0.43266732355501136
 x48_v9_t0 obj 0.3645681631844648
 x48_v9_t0 one_v9 1.0
 x48_v9_t0 teammax_t0 1.0
 x48_v9_t0 teammin_t0 -1.0
 x48_v9_t0 slots_t0 -1.0
 x48_v9_t0 window_x48 1.0
 x48_v9_t0 bottleneck_x48 0.44949577579211386
 x49_v9_t0 obj 0.47333360138982444
 x49_v9_t0 one_v9 1.0
 x49_v9_t0 teammax_t0 1.0
 x49_v9_t0 teammin_t0 -1.0
 x49_v9_t0 slots_t0 -1.0
 x49_v9_t0 window_x49 1.0
 x49_v9_t0 bottleneck_x49 0.5046129305237045
 x50_v10_t0 obj 0.8448678531271426
 x50_v10_t0 one_v10 1.0
 x50_v10_t0 teammax_t0 1.0
 x50_v10_t0 teammin_t0 -1.0
 x50_v10_t0 slots_t0 -1.0
 x50_v10_t0 window_x50 1.0
 x50_v10_t0 bottleneck_x50 0.5817799283328808
 x51_v10_t0 obj 0.8684990953905658
 x51_v10_t0 one_v10 1.0
 x51_v10_t0 teammax_t0 1.0
 x51_v10_t0 teammin_t0 -1.0
 x51_v10_t0 slots_t0 -1.0
 x51_v10_t0 window_x51 1.0
 x51_v10_t0 bottleneck_x51 0.6017987863580118
 x52_v10_t0 obj 0.8550404578592096
 x52_v10_t0 one_v10 1.0
 x52_v10_t0 teammax_t0 1.0
 x52_v10_t0 teammin_t0 -1.0
 x52_v10_t0 slots_t0 -1.0
 x52_v10_t0 window_x52 1.0
 x52_v10_t0 bottleneck_x52 0.5836966804259667
 x53_v10_t0 obj 0.8436876826147662
 x53_v10_t0 one_v10 1.0
 x53_v10_t0 teammax_t0 1.0
 x53_v10_t0 teammin_t0 -1.0
 x53_v10_t0 slots_t0 -1.0
 x53_v10_t0 window_x53 1.0
 x53_v10_t0 bottleneck_x53 0.6015669346767725
 x54_v10_t0 obj 0.8459928218401904
 x54_v10_t0 one_v10 1.0
 x54_v10_t0 teammax_t0 1.0
 x54_v10_t0 teammin_t0 -1.0
 x54_v10_t0 slots_t0 -1.0
 x54_v10_t0 window_x54 1.0
 x54_v10_t0 bottleneck_x54 0.6501280305125559
 x55_v11_t0 obj 0.8000822480430421
 x55_v11_t0 one_v11 1.0
 x55_v11_t0 teammax_t0 1.0
 x55_v11_t0 teammin_t0 -1.0
 x55_v11_t0 slots_t0 -1.0
 x55_v11_t0 window_x55 1.0
 x55_v11_t0 bottleneck_x55 0.4652091849893262
 x56_v11_t0 obj 0.7909742966103601
 x56_v11_t0 one_v11 1.0
 x56_v11_t0 teammax_t0 1.0
 x56_v11_t0 teammin_t0 -1.0
 x56_v11_t0 slots_t0 -1.0
 x56_v11_t0 window_x56 1.0
 x56_v11_t0 bottleneck_x56 0.4654367411150138
 x57_v11_t0 obj 0.8497206047088746
 x57_v11_t0 one_v11 1.0
 x57_v11_t0 teammax_t0 1.0
 x57_v11_t0 teammin_t0 -1.0
 x57_v11_t0 slots_t0 -1.0
 x57_v11_t0 window_x57 1.0
 x57_v11_t0 bottleneck_x57 0.46156288623281644
 x58_v11_t0 obj 0.8398411503704173
 x58_v11_t0 one_v11 1.0
 x58_v11_t0 teammax_t0 1.0
 x58_v11_t0 teammin_t0 -1.0
 x58_v11_t0 slots_t0 -1.0
 x58_v11_t0 window_x58 1.0
 x58_v11_t0 bottleneck_x58 0.4623129430810785
 x59_v11_t0 obj 0.8142620548701675
 x59_v11_t0 one_v11 1.0
 x59_v11_t0 teammax_t0 1.0
 x59_v11_t0 teammin_t0 -1.0
 x59_v11_t0 slots_t0 -1.0
 x59_v11_t0 window_x59 1.0
 x59_v11_t0 bottleneck_x59 0.4641511814182019
 x60_v0_t1 obj 0.5545341505737558
 x60_v0_t1 one_v0 1.0
 x60_v0_t1 teammax_t1 1.0
 x60_v0_t1 teammin_t1 -1.0
 x60_v0_t1 slots_t1 -1.0
 x60_v0_t1 window_x60 1.0
 x60_v0_t1 bottleneck_x60 0.46494772667291706
 x61_v0_t1 obj 0.5899879352239195
 x61_v0_t1 one_v0 1.0
 x61_v0_t1 teammax_t1 1.0
 x61_v0_t1 teammin_t1 -1.0
 x61_v0_t1 slots_t1 -1.0
 x61_v0_t1 window_x61 1.0
 x61_v0_t1 bottleneck_x61 0.461002036275108
 x62_v1_t1 obj 0.7259636174557664
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x62_v1_t1 bottleneck_x62 0.4463471708492191
 x63_v1_t1 obj 0.7377206417969507
 x63_v1_t1 one_v1 1.0
 x63_v1_t1 teammax_t1 1.0
 x63_v1_t1 teammin_t1 -1.0
 x63_v1_t1 slots_t1 -1.0
 x63_v1_t1 window_x63 1.0
 x63_v1_t1 bottleneck_x63 0.5627013455163189
 x64_v1_t1 obj 0.7278961614261206
 x64_v1_t1 one_v1 1.0
 x64_v1_t1 teammax_t1 1.0
 x64_v1_t1 teammin_t1 -1.0
 x64_v1_t1 slots_t1 -1.0
 x64_v1_t1 window_x64 1.0
 x64_v1_t1 bottleneck_x64 0.4763266677642834
 x65_v1_t1 obj 0.7261695751323748
 x65_v1_t1 one_v1 1.0
 x65_v1_t1 teammax_t1 1.0
 x65_v1_t1 teammin_t1 -1.0
 x65_v1_t1 slots_t1 -1.0
 x65_v1_t1 window_x65 1.0
 x65_v1_t1 bottleneck_x65 0.4602755764503292
 x66_v1_t1 obj 0.7280206711397961
 x66_v1_t1 one_v1 1.0
 x66_v1_t1 teammax_t1 1.0
 x66_v1_t1 teammin_t1 -1.0
 x66_v1_t1 slots_t1 -1.0
 x66_v1_t1 window_x66 1.0
 x66_v1_t1 bottleneck_x66 0.4491662520874624
 x67_v1_t1 obj 0.7343789847547297
 x67_v1_t1 one_v1 1.0
 x67_v1_t1 teammax_t1 1.0
 x67_v1_t1 teammin_t1 -1.0
 x67_v1_t1 slots_t1 -1.0
 x67_v1_t1 window_x67 1.0
 x67_v1_t1 bottleneck_x67 0.4694392930751892
 x68_v2_t1 obj 0.6472045771700278
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x68_v2_t1 bottleneck_x68 0.42412859910055123
 x69_v2_t1 obj 0.6616931550338814
 x69_v2_t1 one_v2 1.0
 x69_v2_t1 teammax_t1 1.0
 x69_v2_t1 teammin_t1 -1.0
 x69_v2_t1 slots_t1 -1.0
 x69_v2_t1 window_x69 1.0
 x69_v2_t1 bottleneck_x69 0.45099317974964165
 x70_v2_t1 obj 0.641387633329206
 x70_v2_t1 one_v2 1.0
 x70_v2_t1 teammax_t1 1.0
 x70_v2_t1 teammin_t1 -1.0
 x70_v2_t1 slots_t1 -1.0
 x70_v2_t1 window_x70 1.0
 x70_v2_t1 bottleneck_x70 0.4322275474283486
 x71_v2_t1 obj 0.6357106867341531
 x71_v2_t1 one_v2 1.0
 x71_v2_t1 teammax_t1 1.0
 x71_v2_t1 teammin_t1 -1.0
 x71_v2_t1 slots_t1 -1.0
 x71_v2_t1 window_x71 1.0
 x71_v2_t1 bottleneck_x71 0.4377968557150658
 x72_v2_t1 obj 0.6363105456826611
 x72_v2_t1 one_v2 1.0
 x72_v2_t1 teammax_t1 1.0
 x72_v2_t1 teammin_t1 -1.0
 x72_v2_t1 slots_t1 -1.0
 x72_v2_t1 window_x72 1.0
 x72_v2_t1 bottleneck_x72 0.4500757415056121
 x73_v2_t1 obj 0.6476690439361393
 x73_v2_t1 one_v2 1.0
 x73_v2_t1 teammax_t1 1.0
 x73_v2_t1 teammin_t1 -1.0
 x73_v2_t1 slots_t1 -1.0
 x73_v2_t1 window_x73 1.0
 x73_v2_t1 bottleneck_x73 0.4744101766610037
 x74_v3_t1 obj 0.4190893047122663
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x74_v3_t1 bottleneck_x74 0.5209904462114855
 x75_v3_t1 obj 0.6912914752657369
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x75_v3_t1 bottleneck_x75 0.42957390930328065
 x76_v3_t1 obj 0.4363498891923278
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x76_v3_t1 bottleneck_x76 0.5518295493295194
 x77_v3_t1 obj 0.4219738561289306
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x77_v3_t1 bottleneck_x77 0.5335057753682578
 x78_v3_t1 obj 0.4562659546921628
 x78_v3_t1 one_v3 1.0
 x78_v3_t1 teammax_t1 1.0
 x78_v3_t1 teammin_t1 -1.0
 x78_v3_t1 slots_t1 -1.0
 x78_v3_t1 window_x78 1.0
 x78_v3_t1 bottleneck_x78 0.5279683709213204
 x79_v3_t1 obj 0.6366388896116874
 x79_v3_t1 one_v3 1.0
 x79_v3_t1 teammax_t1 1.0
 x79_v3_t1 teammin_t1 -1.0
 x79_v3_t1 slots_t1 -1.0
 x79_v3_t1 window_x79 1.0
 x79_v3_t1 bottleneck_x79 0.5489113151964733
 x80_v4_t1 obj 0.594461793508298
 x80_v4_t1 one_v4 1.0
 x80_v4_t1 teammax_t1 1.0
 x80_v4_t1 teammin_t1 -1.0
 x80_v4_t1 slots_t1 -1.0
 x80_v4_t1 window_x80 1.0
 x80_v4_t1 bottleneck_x80 0.293045161371376
 x81_v4_t1 obj 0.741913047241626
 x81_v4_t1 one_v4 1.0
 x81_v4_t1 teammax_t1 1.0
 x81_v4_t1 teammin_t1 -1.0
 x81_v4_t1 slots_t1 -1.0
 x81_v4_t1 window_x81 1.0
 x81_v4_t1 bottleneck_x81 0.3115695229078118
 x82_v4_t1 obj 0.6379501136238168
 x82_v4_t1 one_v4 1.0
 x82_v4_t1 teammax_t1 1.0
 x82_v4_t1 teammin_t1 -1.0
 x82_v4_t1 slots_t1 -1.0
 x82_v4_t1 window_x82 1.0
 x82_v4_t1 bottleneck_x82 0.29762376399993096
 x83_v4_t1 obj 0.5926241624056703
 x83_v4_t1 one_v4 1.0
 x83_v4_t1 teammax_t1 1.0
 x83_v4_t1 teammin_t1 -1.0
 x83_v4_t1 slots_t1 -1.0
 x83_v4_t1 window_x83 1.0
 x83_v4_t1 bottleneck_x83 0.30268381106069703
 x84_v4_t1 obj 0.8504153864650071
 x84_v4_t1 one_v4 1.0
 x84_v4_t1 teammax_t1 1.0
 x84_v4_t1 teammin_t1 -1.0
 x84_v4_t1 slots_t1 -1.0
 x84_v4_t1 window_x84 1.0
 x84_v4_t1 bottleneck_x84 0.3173368591969677
 x85_v5_t1 obj 0.55433814303258
 x85_v5_t1 one_v5 1.0
 x85_v5_t1 teammax_t1 1.0
 x85_v5_t1 teammin_t1 -1.0
 x85_v5_t1 slots_t1 -1.0
 x85_v5_t1 window_x85 1.0
 x85_v5_t1 bottleneck_x85 0.40497021564836694
 x86_v5_t1 obj 0.5565264343133622
 x86_v5_t1 one_v5 1.0
 x86_v5_t1 teammax_t1 1.0
 x86_v5_t1 teammin_t1 -1.0
 x86_v5_t1 slots_t1 -1.0
 x86_v5_t1 window_x86 1.0
 x86_v5_t1 bottleneck_x86 0.44115950300434464
 x87_v5_t1 obj 0.5557769053658894
 x87_v5_t1 one_v5 1.0
 x87_v5_t1 teammax_t1 1.0
 x87_v5_t1 teammin_t1 -1.0
 x87_v5_t1 slots_t1 -1.0
 x87_v5_t1 window_x87 1.0
 x87_v5_t1 bottleneck_x87 0.4240151378998473
 x88_v5_t1 obj 0.563354521016641
 x88_v5_t1 one_v5 1.0
 x88_v5_t1 teammax_t1 1.0
 x88_v5_t1 teammin_t1 -1.0
 x88_v5_t1 slots_t1 -1.0
 x88_v5_t1 window_x88 1.0
 x88_v5_t1 bottleneck_x88 0.40610655944868956
 x89_v6_t1 obj 0.36628040380882293
 x89_v6_t1 one_v6 1.0
 x89_v6_t1 teammax_t1 1.0
 x89_v6_t1 teammin_t1 -1.0
 x89_v6_t1 slots_t1 -1.0
 x89_v6_t1 window_x89 1.0
 x89_v6_t1 bottleneck_x89 0.419299433159987
 x90_v6_t1 obj 0.3722744841898476
 x90_v6_t1 one_v6 1.0
 x90_v6_t1 teammax_t1 1.0
 x90_v6_t1 teammin_t1 -1.0
 x90_v6_t1 slots_t1 -1.0
 x90_v6_t1 window_x90 1.0
 x90_v6_t1 bottleneck_x90 0.40699410702058986
 x91_v6_t1 obj 0.4865625951523932
 x91_v6_t1 one_v6 1.0
 x91_v6_t1 teammax_t1 1.0
 x91_v6_t1 teammin_t1 -1.0
 x91_v6_t1 slots_t1 -1.0
 x91_v6_t1 window_x91 1.0
 x91_v6_t1 bottleneck_x91 0.40460568680307757
 x92_v7_t1 obj 0.6615898694753828
 x92_v7_t1 one_v7 1.0
 x92_v7_t1 teammax_t1 1.0
 x92_v7_t1 teammin_t1 -1.0
 x92_v7_t1 slots_t1 -1.0
 x92_v7_t1 window_x92 1.0
 x92_v7_t1 bottleneck_x92 0.44000227771824324
 x93_v7_t1 obj 0.8573167944288784
 x93_v7_t1 one_v7 1.0
 x93_v7_t1 teammax_t1 1.0
 x93_v7_t1 teammin_t1 -1.0
 x93_v7_t1 slots_t1 -1.0
 x93_v7_t1 window_x93 1.0
 x93_v7_t1 bottleneck_x93 0.3849144537836772
 x94_v7_t1 obj 0.5015570260299722
 x94_v7_t1 one_v7 1.0
 x94_v7_t1 teammax_t1 1.0
 x94_v7_t1 teammin_t1 -1.0
 x94_v7_t1 slots_t1 -1.0
 x94_v7_t1 window_x94 1.0
 x94_v7_t1 bottleneck_x94 0.45078112177702745
 x95_v7_t1 obj 0.5819732171666365
 x95_v7_t1 one_v7 1.0
 x95_v7_t1 teammax_t1 1.0
 x95_v7_t1 teammin_t1 -1.0
 x95_v7_t1 slots_t1 -1.0
 x95_v7_t1 window_x95 1.0
 x95_v7_t1 bottleneck_x95 0.4441301583813169
 x96_v7_t1 obj 0.5833280906683006
 x96_v7_t1 one_v7 1.0
 x96_v7_t1 teammax_t1 1.0
 x96_v7_t1 teammin_t1 -1.0
 x96_v7_t1 slots_t1 -1.0
 x96_v7_t1 window_x96 1.0
 x96_v7_t1 bottleneck_x96 0.4440892668082572
 x97_v7_t1 obj 0.6521554973432498
 x97_v7_t1 one_v7 1.0
 x97_v7_t1 teammax_t1 1.0
 x97_v7_t1 teammin_t1 -1.0
 x97_v7_t1 slots_t1 -1.0
 x97_v7_t1 window_x97 1.0
 x97_v7_t1 bottleneck_x97 0.4405683863306701
 x98_v7_t1 obj 0.5797030169176044
 x98_v7_t1 one_v7 1.0
 x98_v7_t1 teammax_t1 1.0
 x98_v7_t1 teammin_t1 -1.0
 x98_v7_t1 slots_t1 -1.0
 x98_v7_t1 window_x98 1.0
 x98_v7_t1 bottleneck_x98 0.44438073988711135
 x99_v8_t1 obj 0.5306795365178516
 x99_v8_t1 one_v8 1.0
 x99_v8_t1 teammax_t1 1.0
 x99_v8_t1 teammin_t1 -1.0
 x99_v8_t1 slots_t1 -1.0
 x99_v8_t1 window_x99 1.0
 x99_v8_t1 bottleneck_x99 0.2492540325946108
 x100_v8_t1 obj 0.5449411514434092
 x100_v8_t1 one_v8 1.0
 x100_v8_t1 teammax_t1 1.0
 x100_v8_t1 teammin_t1 -1.0
 x100_v8_t1 slots_t1 -1.0
 x100_v8_t1 window_x100 1.0
 x100_v8_t1 bottleneck_x100 0.2708700984142362
 x101_v8_t1 obj 0.5348005650092631
 x101_v8_t1 one_v8 1.0
 x101_v8_t1 teammax_t1 1.0
 x101_v8_t1 teammin_t1 -1.0
 x101_v8_t1 slots_t1 -1.0
 x101_v8_t1 window_x101 1.0
 x101_v8_t1 bottleneck_x101 0.25757999381756164
 x102_v8_t1 obj 0.5631100089542413
 x102_v8_t1 one_v8 1.0
 x102_v8_t1 teammax_t1 1.0
 x102_v8_t1 teammin_t1 -1.0
 x102_v8_t1 slots_t1 -1.0
 x102_v8_t1 window_x102 1.0
 x102_v8_t1 bottleneck_x102 0.25188946134987744
 x103_v8_t1 obj 0.5870133687821715
 x103_v8_t1 one_v8 1.0
 x103_v8_t1 teammax_t1 1.0
 x103_v8_t1 teammin_t1 -1.0
 x103_v8_t1 slots_t1 -1.0
 x103_v8_t1 window_x103 1.0
 x103_v8_t1 bottleneck_x103 0.2623692974034698
 x104_v8_t1 obj 0.5763038030773039
 x104_v8_t1 one_v8 1.0
 x104_v8_t1 teammax_t1 1.0
 x104_v8_t1 teammin_t1 -1.0
 x104_v8_t1 slots_t1 -1.0
 x104_v8_t1 window_x104 1.0
 x104_v8_t1 bottleneck_x104 0.29747250207441545
 x105_v9_t1 obj 0.3602671353173872
 x105_v9_t1 one_v9 1.0
 x105_v9_t1 teammax_t1 1.0
 x105_v9_t1 teammin_t1 -1.0
 x105_v9_t1 slots_t1 -1.0
 x105_v9_t1 window_x105 1.0
 x105_v9_t1 bottleneck_x105 0.4269077599127463
 x106_v9_t1 obj 0.3652042284771343
 x106_v9_t1 one_v9 1.0
 x106_v9_t1 teammax_t1 1.0
 x106_v9_t1 teammin_t1 -1.0
 x106_v9_t1 slots_t1 -1.0
 x106_v9_t1 window_x106 1.0
 x106_v9_t1 bottleneck_x106 0.41565544425692175
 x107_v9_t1 obj 0.4430783335680242
 x107_v9_t1 one_v9 1.0
 x107_v9_t1 teammax_t1 1.0
 x107_v9_t1 teammin_t1 -1.0
 x107_v9_t1 slots_t1 -1.0
 x107_v9_t1 window_x107 1.0
 x107_v9_t1 bottleneck_x107 0.4510508584728852
 x108_v9_t1 obj 0.3766359538394834
 x108_v9_t1 one_v9 1.0
 x108_v9_t1 teammax_t1 1.0
 x108_v9_t1 teammin_t1 -1.0
 x108_v9_t1 slots_t1 -1.0
 x108_v9_t1 window_x108 1.0
 x108_v9_t1 bottleneck_x108 0.4328729859849688
 x109_v9_t1 obj 0.36494155246456167
 x109_v9_t1 one_v9 1.0
 x109_v9_t1 teammax_t1 1.0
 x109_v9_t1 teammin_t1 -1.0
 x109_v9_t1 slots_t1 -1.0
 x109_v9_t1 window_x109 1.0
 x109_v9_t1 bottleneck_x109 0.44132478239938083
 x110_v9_t1 obj 0.37556199225241443
 x110_v9_t1 one_v9 1.0
 x110_v9_t1 teammax_t1 1.0
 x110_v9_t1 teammin_t1 -1.0
 x110_v9_t1 slots_t1 -1.0
 x110_v9_t1 window_x110 1.0
 x110_v9_t1 bottleneck_x110 0.4584479676610829
 x111_v9_t1 obj 0.4826332210290675
 x111_v9_t1 one_v9 1.0
 x111_v9_t1 teammax_t1 1.0
 x111_v9_t1 teammin_t1 -1.0
 x111_v9_t1 slots_t1 -1.0
 x111_v9_t1 window_x111 1.0
 x111_v9_t1 bottleneck_x111 0.5132553579728708
 x112_v10_t1 obj 0.8586865039014697
 x112_v10_t1 one_v10 1.0
 x112_v10_t1 teammax_t1 1.0
 x112_v10_t1 teammin_t1 -1.0
 x112_v10_t1 slots_t1 -1.0
 x112_v10_t1 window_x112 1.0
 x112_v10_t1 bottleneck_x112 0.5949780201324543
 x113_v10_t1 obj 0.8827219126310377
 x113_v10_t1 one_v10 1.0
 x113_v10_t1 teammax_t1 1.0
 x113_v10_t1 teammin_t1 -1.0
 x113_v10_t1 slots_t1 -1.0
 x113_v10_t1 window_x113 1.0
 x113_v10_t1 bottleneck_x113 0.6152349930616278
 x114_v10_t1 obj 0.878907729456433
 x114_v10_t1 one_v10 1.0
 x114_v10_t1 teammax_t1 1.0
 x114_v10_t1 teammin_t1 -1.0
 x114_v10_t1 slots_t1 -1.0
 x114_v10_t1 window_x114 1.0
 x114_v10_t1 bottleneck_x114 0.595183823087551
 x115_v10_t1 obj 0.8576687223734398
 x115_v10_t1 one_v10 1.0
 x115_v10_t1 teammax_t1 1.0
 x115_v10_t1 teammin_t1 -1.0
 x115_v10_t1 slots_t1 -1.0
 x115_v10_t1 window_x115 1.0
 x115_v10_t1 bottleneck_x115 0.6148376102899594
 x116_v10_t1 obj 0.8604842231870216
 x116_v10_t1 one_v10 1.0
 x116_v10_t1 teammax_t1 1.0
 x116_v10_t1 teammin_t1 -1.0
 x116_v10_t1 slots_t1 -1.0
 x116_v10_t1 window_x116 1.0
 x116_v10_t1 bottleneck_x116 0.6635476861689247
 x117_v11_t1 obj 0.8125213787250442
 x117_v11_t1 one_v11 1.0
 x117_v11_t1 teammax_t1 1.0
 x117_v11_t1 teammin_t1 -1.0
 x117_v11_t1 slots_t1 -1.0
 x117_v11_t1 window_x117 1.0
 x117_v11_t1 bottleneck_x117 0.4758344371628032
 x118_v11_t1 obj 0.9598995734286703
 x118_v11_t1 one_v11 1.0
 x118_v11_t1 teammax_t1 1.0
 x118_v11_t1 teammin_t1 -1.0
 x118_v11_t1 slots_t1 -1.0
 x118_v11_t1 window_x118 1.0
 x118_v11_t1 bottleneck_x118 0.38667652412257497
 x119_v11_t1 obj 0.8381535186095324
 x119_v11_t1 one_v11 1.0
 x119_v11_t1 teammax_t1 1.0
 x119_v11_t1 teammin_t1 -1.0
 x119_v11_t1 slots_t1 -1.0
 x119_v11_t1 window_x119 1.0
 x119_v11_t1 bottleneck_x119 0.4734515033778514
 x120_v11_t1 obj 0.8624586343126127
 x120_v11_t1 one_v11 1.0
 x120_v11_t1 teammax_t1 1.0
 x120_v11_t1 teammin_t1 -1.0
 x120_v11_t1 slots_t1 -1.0
 x120_v11_t1 window_x120 1.0
 x120_v11_t1 bottleneck_x120 0.4721811459376746
 x121_v11_t1 obj 0.8509352074817269
 x121_v11_t1 one_v11 1.0
 x121_v11_t1 teammax_t1 1.0
 x121_v11_t1 teammin_t1 -1.0
 x121_v11_t1 slots_t1 -1.0
 x121_v11_t1 window_x121 1.0
 x121_v11_t1 bottleneck_x121 0.473016047867515
 x122_v11_t1 obj 0.8320169036084245
 x122_v11_t1 one_v11 1.0
 x122_v11_t1 teammax_t1 1.0
 x122_v11_t1 teammin_t1 -1.0
 x122_v11_t1 slots_t1 -1.0
 x122_v11_t1 window_x122 1.0
 x122_v11_t1 bottleneck_x122 0.4742689026495043
 x123_v11_t1 obj 0.8132402830745882
 x123_v11_t1 one_v11 1.0
 x123_v11_t1 teammax_t1 1.0
 x123_v11_t1 teammin_t1 -1.0
 x123_v11_t1 slots_t1 -1.0
 x123_v11_t1 window_x123 1.0
 x123_v11_t1 bottleneck_x123 0.4758883574121859
 x124_v0_t2 obj 0.5857578858374572
 x124_v0_t2 one_v0 1.0
 x124_v0_t2 teammax_t2 1.0
 x124_v0_t2 teammin_t2 -1.0
 x124_v0_t2 slots_t2 -1.0
 x124_v0_t2 window_x124 1.0
 x124_v0_t2 bottleneck_x124 0.2544134038140322
 x125_v0_t2 obj 0.5857578858374572
 x125_v0_t2 one_v0 1.0
 x125_v0_t2 teammax_t2 1.0
 x125_v0_t2 teammin_t2 -1.0
 x125_v0_t2 slots_t2 -1.0
 x125_v0_t2 window_x125 1.0
 x125_v0_t2 bottleneck_x125 0.2544134038140322
 x126_v1_t2 obj 0.5394364767473233
 x126_v1_t2 one_v1 1.0
 x126_v1_t2 teammax_t2 1.0
 x126_v1_t2 teammin_t2 -1.0
 x126_v1_t2 slots_t2 -1.0
 x126_v1_t2 window_x126 1.0
 x126_v1_t2 bottleneck_x126 0.5880078713932722
 x127_v1_t2 obj 0.8392290857935062
 x127_v1_t2 one_v1 1.0
 x127_v1_t2 teammax_t2 1.0
 x127_v1_t2 teammin_t2 -1.0
 x127_v1_t2 slots_t2 -1.0
 x127_v1_t2 window_x127 1.0
 x127_v1_t2 bottleneck_x127 0.5189778299561483
 x128_v1_t2 obj 0.5507494004266231
 x128_v1_t2 one_v1 1.0
 x128_v1_t2 teammax_t2 1.0
 x128_v1_t2 teammin_t2 -1.0
 x128_v1_t2 slots_t2 -1.0
 x128_v1_t2 window_x128 1.0
 x128_v1_t2 bottleneck_x128 0.7111692961934021
 x129_v1_t2 obj 0.5427128211804517
 x129_v1_t2 one_v1 1.0
 x129_v1_t2 teammax_t2 1.0
 x129_v1_t2 teammin_t2 -1.0
 x129_v1_t2 slots_t2 -1.0
 x129_v1_t2 window_x129 1.0
 x129_v1_t2 bottleneck_x129 0.6191529471435414
 x130_v1_t2 obj 0.5407399494887919
 x130_v1_t2 one_v1 1.0
 x130_v1_t2 teammax_t2 1.0
 x130_v1_t2 teammin_t2 -1.0
 x130_v1_t2 slots_t2 -1.0
 x130_v1_t2 window_x130 1.0
 x130_v1_t2 bottleneck_x130 0.6027555277097393
 x131_v1_t2 obj 0.5417303080026078
 x131_v1_t2 one_v1 1.0
 x131_v1_t2 teammax_t2 1.0
 x131_v1_t2 teammin_t2 -1.0
 x131_v1_t2 slots_t2 -1.0
 x131_v1_t2 window_x131 1.0
 x131_v1_t2 bottleneck_x131 0.5899679351916322
 x132_v1_t2 obj 0.548771974231293
 x132_v1_t2 one_v1 1.0
 x132_v1_t2 teammax_t2 1.0
 x132_v1_t2 teammin_t2 -1.0
 x132_v1_t2 slots_t2 -1.0
 x132_v1_t2 window_x132 1.0
 x132_v1_t2 bottleneck_x132 0.6094511079259759
 x133_v2_t2 obj 0.47388446984587695
 x133_v2_t2 one_v2 1.0
 x133_v2_t2 teammax_t2 1.0
 x133_v2_t2 teammin_t2 -1.0
 x133_v2_t2 slots_t2 -1.0
 x133_v2_t2 window_x133 1.0
 x133_v2_t2 bottleneck_x133 0.5538245041559189
 x134_v2_t2 obj 0.7403840987648896
 x134_v2_t2 one_v2 1.0
 x134_v2_t2 teammax_t2 1.0
 x134_v2_t2 teammin_t2 -1.0
 x134_v2_t2 slots_t2 -1.0
 x134_v2_t2 window_x134 1.0
 x134_v2_t2 bottleneck_x134 0.4876938057925995
 x135_v2_t2 obj 0.48762641347371544
 x135_v2_t2 one_v2 1.0
 x135_v2_t2 teammax_t2 1.0
 x135_v2_t2 teammin_t2 -1.0
 x135_v2_t2 slots_t2 -1.0
 x135_v2_t2 window_x135 1.0
 x135_v2_t2 bottleneck_x135 0.5792922638962196
 x136_v2_t2 obj 0.47927090032787856
 x136_v2_t2 one_v2 1.0
 x136_v2_t2 teammax_t2 1.0
 x136_v2_t2 teammin_t2 -1.0
 x136_v2_t2 slots_t2 -1.0
 x136_v2_t2 window_x136 1.0
 x136_v2_t2 bottleneck_x136 0.5610831095203945
 x137_v2_t2 obj 0.47331024241419156
 x137_v2_t2 one_v2 1.0
 x137_v2_t2 teammax_t2 1.0
 x137_v2_t2 teammin_t2 -1.0
 x137_v2_t2 slots_t2 -1.0
 x137_v2_t2 window_x137 1.0
 x137_v2_t2 bottleneck_x137 0.5629649101573576
 x138_v2_t2 obj 0.47393429784407265
 x138_v2_t2 one_v2 1.0
 x138_v2_t2 teammax_t2 1.0
 x138_v2_t2 teammin_t2 -1.0
 x138_v2_t2 slots_t2 -1.0
 x138_v2_t2 window_x138 1.0
 x138_v2_t2 bottleneck_x138 0.577331489129253
 x139_v2_t2 obj 0.475051603264472
 x139_v2_t2 one_v2 1.0
 x139_v2_t2 teammax_t2 1.0
 x139_v2_t2 teammin_t2 -1.0
 x139_v2_t2 slots_t2 -1.0
 x139_v2_t2 window_x139 1.0
 x139_v2_t2 bottleneck_x139 0.6029346803938003
 x140_v3_t2 obj 0.2814089388283463
 x140_v3_t2 one_v3 1.0
 x140_v3_t2 teammax_t2 1.0
 x140_v3_t2 teammin_t2 -1.0
 x140_v3_t2 slots_t2 -1.0
 x140_v3_t2 window_x140 1.0
 x140_v3_t2 bottleneck_x140 0.336650005576587
 x141_v3_t2 obj 0.2982074724550073
 x141_v3_t2 one_v3 1.0
 x141_v3_t2 teammax_t2 1.0
 x141_v3_t2 teammin_t2 -1.0
 x141_v3_t2 slots_t2 -1.0
 x141_v3_t2 window_x141 1.0
 x141_v3_t2 bottleneck_x141 0.3671366377406503
 x142_v3_t2 obj 0.28422310718890215
 x142_v3_t2 one_v3 1.0
 x142_v3_t2 teammax_t2 1.0
 x142_v3_t2 teammin_t2 -1.0
 x142_v3_t2 slots_t2 -1.0
 x142_v3_t2 window_x142 1.0
 x142_v3_t2 bottleneck_x142 0.34908406233926337
 x143_v3_t2 obj 0.31856988294839306
 x143_v3_t2 one_v3 1.0
 x143_v3_t2 teammax_t2 1.0
 x143_v3_t2 teammin_t2 -1.0
 x143_v3_t2 slots_t2 -1.0
 x143_v3_t2 window_x143 1.0
 x143_v3_t2 bottleneck_x143 0.34362225057120976
 x144_v3_t2 obj 0.49510075542631615
 x144_v3_t2 one_v3 1.0
 x144_v3_t2 teammax_t2 1.0
 x144_v3_t2 teammin_t2 -1.0
 x144_v3_t2 slots_t2 -1.0
 x144_v3_t2 window_x144 1.0
 x144_v3_t2 bottleneck_x144 0.36383149874456366
 x145_v4_t2 obj 0.43669150291596476
 x145_v4_t2 one_v4 1.0
 x145_v4_t2 teammax_t2 1.0
 x145_v4_t2 teammin_t2 -1.0
 x145_v4_t2 slots_t2 -1.0
 x145_v4_t2 window_x145 1.0
 x145_v4_t2 bottleneck_x145 0.4170236678636347
 x146_v4_t2 obj 0.6916737054664731
 x146_v4_t2 one_v4 1.0
 x146_v4_t2 teammax_t2 1.0
 x146_v4_t2 teammin_t2 -1.0
 x146_v4_t2 slots_t2 -1.0
 x146_v4_t2 window_x146 1.0
 x146_v4_t2 bottleneck_x146 0.3565387870799836
 x147_v4_t2 obj 0.8995726024524088
 x147_v4_t2 one_v4 1.0
 x147_v4_t2 teammax_t2 1.0
 x147_v4_t2 teammin_t2 -1.0
 x147_v4_t2 slots_t2 -1.0
 x147_v4_t2 window_x147 1.0
 x147_v4_t2 bottleneck_x147 0.3895429084349044
 x148_v4_t2 obj 0.754724013834784
 x148_v4_t2 one_v4 1.0
 x148_v4_t2 teammax_t2 1.0
 x148_v4_t2 teammin_t2 -1.0
 x148_v4_t2 slots_t2 -1.0
 x148_v4_t2 window_x148 1.0
 x148_v4_t2 bottleneck_x148 0.3775388583446176
 x149_v4_t2 obj 0.46344867667291073
 x149_v4_t2 one_v4 1.0
 x149_v4_t2 teammax_t2 1.0
 x149_v4_t2 teammin_t2 -1.0
 x149_v4_t2 slots_t2 -1.0
 x149_v4_t2 window_x149 1.0
 x149_v4_t2 bottleneck_x149 0.43622436714263063
 x150_v4_t2 obj 0.434266543205892
 x150_v4_t2 one_v4 1.0
 x150_v4_t2 teammax_t2 1.0
 x150_v4_t2 teammin_t2 -1.0
 x150_v4_t2 slots_t2 -1.0
 x150_v4_t2 window_x150 1.0
 x150_v4_t2 bottleneck_x150 0.41135212177024333
 x151_v4_t2 obj 0.4544303050512032
 x151_v4_t2 one_v4 1.0
 x151_v4_t2 teammax_t2 1.0
 x151_v4_t2 teammin_t2 -1.0
 x151_v4_t2 slots_t2 -1.0
 x151_v4_t2 window_x151 1.0
 x151_v4_t2 bottleneck_x151 0.4192295801979192
 x152_v5_t2 obj 0.4127306439736232
 x152_v5_t2 one_v5 1.0
 x152_v5_t2 teammax_t2 1.0
 x152_v5_t2 teammin_t2 -1.0
 x152_v5_t2 slots_t2 -1.0
 x152_v5_t2 window_x152 1.0
 x152_v5_t2 bottleneck_x152 0.5233864109266123
 x153_v5_t2 obj 0.6419474822568255
 x153_v5_t2 one_v5 1.0
 x153_v5_t2 teammax_t2 1.0
 x153_v5_t2 teammin_t2 -1.0
 x153_v5_t2 slots_t2 -1.0
 x153_v5_t2 window_x153 1.0
 x153_v5_t2 bottleneck_x153 0.4641648415819976
 x154_v5_t2 obj 0.4155641250682202
 x154_v5_t2 one_v5 1.0
 x154_v5_t2 teammax_t2 1.0
 x154_v5_t2 teammin_t2 -1.0
 x154_v5_t2 slots_t2 -1.0
 x154_v5_t2 window_x154 1.0
 x154_v5_t2 bottleneck_x154 0.5599571100568832
 x155_v5_t2 obj 0.4144504008815936
 x155_v5_t2 one_v5 1.0
 x155_v5_t2 teammax_t2 1.0
 x155_v5_t2 teammin_t2 -1.0
 x155_v5_t2 slots_t2 -1.0
 x155_v5_t2 window_x155 1.0
 x155_v5_t2 bottleneck_x155 0.5427013571731066
 x156_v5_t2 obj 0.41261550652408235
 x156_v5_t2 one_v5 1.0
 x156_v5_t2 teammax_t2 1.0
 x156_v5_t2 teammin_t2 -1.0
 x156_v5_t2 slots_t2 -1.0
 x156_v5_t2 window_x156 1.0
 x156_v5_t2 bottleneck_x156 0.5252476675827928
 x157_v6_t2 obj 0.19855739077347648
 x157_v6_t2 one_v6 1.0
 x157_v6_t2 teammax_t2 1.0
 x157_v6_t2 teammin_t2 -1.0
 x157_v6_t2 slots_t2 -1.0
 x157_v6_t2 window_x157 1.0
 x157_v6_t2 bottleneck_x157 0.21698875473284748
 x158_v6_t2 obj 0.2191278347271621
 x158_v6_t2 one_v6 1.0
 x158_v6_t2 teammax_t2 1.0
 x158_v6_t2 teammin_t2 -1.0
 x158_v6_t2 slots_t2 -1.0
 x158_v6_t2 window_x158 1.0
 x158_v6_t2 bottleneck_x158 0.21228371955191805
 x159_v6_t2 obj 0.250209032220944
 x159_v6_t2 one_v6 1.0
 x159_v6_t2 teammax_t2 1.0
 x159_v6_t2 teammin_t2 -1.0
 x159_v6_t2 slots_t2 -1.0
 x159_v6_t2 window_x159 1.0
 x159_v6_t2 bottleneck_x159 0.22961142823768146
 x160_v7_t2 obj 0.3735279526358036
 x160_v7_t2 one_v7 1.0
 x160_v7_t2 teammax_t2 1.0
 x160_v7_t2 teammin_t2 -1.0
 x160_v7_t2 slots_t2 -1.0
 x160_v7_t2 window_x160 1.0
 x160_v7_t2 bottleneck_x160 0.25765135737268063
 x161_v7_t2 obj 0.3735279526358036
 x161_v7_t2 one_v7 1.0
 x161_v7_t2 teammax_t2 1.0
 x161_v7_t2 teammin_t2 -1.0
 x161_v7_t2 slots_t2 -1.0
 x161_v7_t2 window_x161 1.0
 x161_v7_t2 bottleneck_x161 0.25765135737268063
 x162_v7_t2 obj 0.3735279526358036
 x162_v7_t2 one_v7 1.0
 x162_v7_t2 teammax_t2 1.0
 x162_v7_t2 teammin_t2 -1.0
 x162_v7_t2 slots_t2 -1.0
 x162_v7_t2 window_x162 1.0
 x162_v7_t2 bottleneck_x162 0.25765135737268063
 x163_v7_t2 obj 0.3735279526358036
 x163_v7_t2 one_v7 1.0
 x163_v7_t2 teammax_t2 1.0
 x163_v7_t2 teammin_t2 -1.0
 x163_v7_t2 slots_t2 -1.0
 x163_v7_t2 window_x163 1.0
 x163_v7_t2 bottleneck_x163 0.25765135737268063
 x164_v7_t2 obj 0.3735279526358036
 x164_v7_t2 one_v7 1.0
 x164_v7_t2 teammax_t2 1.0
 x164_v7_t2 teammin_t2 -1.0
 x164_v7_t2 slots_t2 -1.0
 x164_v7_t2 window_x164 1.0
 x164_v7_t2 bottleneck_x164 0.25765135737268063
 x165_v7_t2 obj 0.3735279526358036
 x165_v7_t2 one_v7 1.0
 x165_v7_t2 teammax_t2 1.0
 x165_v7_t2 teammin_t2 -1.0
 x165_v7_t2 slots_t2 -1.0
 x165_v7_t2 window_x165 1.0
 x165_v7_t2 bottleneck_x165 0.25765135737268063
 x166_v8_t2 obj 0.360490475788536
 x166_v8_t2 one_v8 1.0
 x166_v8_t2 teammax_t2 1.0
 x166_v8_t2 teammin_t2 -1.0
 x166_v8_t2 slots_t2 -1.0
 x166_v8_t2 window_x166 1.0
 x166_v8_t2 bottleneck_x166 0.31176351494028437
 x167_v8_t2 obj 0.6225145366896495
 x167_v8_t2 one_v8 1.0
 x167_v8_t2 teammax_t2 1.0
 x167_v8_t2 teammin_t2 -1.0
 x167_v8_t2 slots_t2 -1.0
 x167_v8_t2 window_x167 1.0
 x167_v8_t2 bottleneck_x167 0.3165142943472798
 x168_v8_t2 obj 0.6396108565859824
 x168_v8_t2 one_v8 1.0
 x168_v8_t2 teammax_t2 1.0
 x168_v8_t2 teammin_t2 -1.0
 x168_v8_t2 slots_t2 -1.0
 x168_v8_t2 window_x168 1.0
 x168_v8_t2 bottleneck_x168 0.3137682622788245
 x169_v8_t2 obj 0.4047602561002008
 x169_v8_t2 one_v8 1.0
 x169_v8_t2 teammax_t2 1.0
 x169_v8_t2 teammin_t2 -1.0
 x169_v8_t2 slots_t2 -1.0
 x169_v8_t2 window_x169 1.0
 x169_v8_t2 bottleneck_x169 0.3226184747593228
 x170_v8_t2 obj 0.37334150035685076
 x170_v8_t2 one_v8 1.0
 x170_v8_t2 teammax_t2 1.0
 x170_v8_t2 teammin_t2 -1.0
 x170_v8_t2 slots_t2 -1.0
 x170_v8_t2 window_x170 1.0
 x170_v8_t2 bottleneck_x170 0.3164808024083222
 x171_v8_t2 obj 0.36887101007343837
 x171_v8_t2 one_v8 1.0
 x171_v8_t2 teammax_t2 1.0
 x171_v8_t2 teammin_t2 -1.0
 x171_v8_t2 slots_t2 -1.0
 x171_v8_t2 window_x171 1.0
 x171_v8_t2 bottleneck_x171 0.32278777329722125
 x172_v8_t2 obj 0.44449756265855106
 x172_v8_t2 one_v8 1.0
 x172_v8_t2 teammax_t2 1.0
 x172_v8_t2 teammin_t2 -1.0
 x172_v8_t2 slots_t2 -1.0
 x172_v8_t2 window_x172 1.0
 x172_v8_t2 bottleneck_x172 0.35103872124374963
 x173_v9_t2 obj 0.22425246425201073
 x173_v9_t2 one_v9 1.0
 x173_v9_t2 teammax_t2 1.0
 x173_v9_t2 teammin_t2 -1.0
 x173_v9_t2 slots_t2 -1.0
 x173_v9_t2 window_x173 1.0
 x173_v9_t2 bottleneck_x173 0.252283449596107
 x174_v9_t2 obj 0.30692582529707
 x174_v9_t2 one_v9 1.0
 x174_v9_t2 teammax_t2 1.0
 x174_v9_t2 teammin_t2 -1.0
 x174_v9_t2 slots_t2 -1.0
 x174_v9_t2 window_x174 1.0
 x174_v9_t2 bottleneck_x174 0.2775542069780795
 x175_v9_t2 obj 0.24063223001454878
 x175_v9_t2 one_v9 1.0
 x175_v9_t2 teammax_t2 1.0
 x175_v9_t2 teammin_t2 -1.0
 x175_v9_t2 slots_t2 -1.0
 x175_v9_t2 window_x175 1.0
 x175_v9_t2 bottleneck_x175 0.2582304552300725
 x176_v9_t2 obj 0.2289673873146158
 x176_v9_t2 one_v9 1.0
 x176_v9_t2 teammax_t2 1.0
 x176_v9_t2 teammin_t2 -1.0
 x176_v9_t2 slots_t2 -1.0
 x176_v9_t2 window_x176 1.0
 x176_v9_t2 bottleneck_x176 0.26667789517240614
 x177_v9_t2 obj 0.24291525032458247
 x177_v9_t2 one_v9 1.0
 x177_v9_t2 teammax_t2 1.0
 x177_v9_t2 teammin_t2 -1.0
 x177_v9_t2 slots_t2 -1.0
 x177_v9_t2 window_x177 1.0
 x177_v9_t2 bottleneck_x177 0.28415988834868844
 x178_v9_t2 obj 0.34687044347310375
 x178_v9_t2 one_v9 1.0
 x178_v9_t2 teammax_t2 1.0
 x178_v9_t2 teammin_t2 -1.0
 x178_v9_t2 slots_t2 -1.0
 x178_v9_t2 window_x178 1.0
 x178_v9_t2 bottleneck_x178 0.3390897659272803
 x179_v10_t2 obj 0.6399050647311046
 x179_v10_t2 one_v10 1.0
 x179_v10_t2 teammax_t2 1.0
 x179_v10_t2 teammin_t2 -1.0
 x179_v10_t2 slots_t2 -1.0
 x179_v10_t2 window_x179 1.0
 x179_v10_t2 bottleneck_x179 0.7801516708932213
 x180_v10_t2 obj 1.0
 x180_v10_t2 one_v10 1.0
 x180_v10_t2 teammax_t2 1.0
 x180_v10_t2 teammin_t2 -1.0
 x180_v10_t2 slots_t2 -1.0
 x180_v10_t2 window_x180 1.0
 x180_v10_t2 bottleneck_x180 0.6814679411006321
 x181_v10_t2 obj 0.6639993420817738
 x181_v10_t2 one_v10 1.0
 x181_v10_t2 teammax_t2 1.0
 x181_v10_t2 teammin_t2 -1.0
 x181_v10_t2 slots_t2 -1.0
 x181_v10_t2 window_x181 1.0
 x181_v10_t2 bottleneck_x181 0.8022662804207796
 x182_v10_t2 obj 0.6505346683193486
 x182_v10_t2 one_v10 1.0
 x182_v10_t2 teammax_t2 1.0
 x182_v10_t2 teammin_t2 -1.0
 x182_v10_t2 slots_t2 -1.0
 x182_v10_t2 window_x182 1.0
 x182_v10_t2 bottleneck_x182 0.7835409193089184
 x183_v10_t2 obj 0.6385232624430929
 x183_v10_t2 one_v10 1.0
 x183_v10_t2 teammax_t2 1.0
 x183_v10_t2 teammin_t2 -1.0
 x183_v10_t2 slots_t2 -1.0
 x183_v10_t2 window_x183 1.0
 x183_v10_t2 bottleneck_x183 0.798985887469841
 x184_v10_t2 obj 0.6413704631106909
 x184_v10_t2 one_v10 1.0
 x184_v10_t2 teammax_t2 1.0
 x184_v10_t2 teammin_t2 -1.0
 x184_v10_t2 slots_t2 -1.0
 x184_v10_t2 window_x184 1.0
 x184_v10_t2 bottleneck_x184 0.8463826994594398
 x185_v11_t2 obj 0.8291020572859167
 x185_v11_t2 one_v11 1.0
 x185_v11_t2 teammax_t2 1.0
 x185_v11_t2 teammin_t2 -1.0
 x185_v11_t2 slots_t2 -1.0
 x185_v11_t2 window_x185 1.0
 x185_v11_t2 bottleneck_x185 0.5651535595588517
 x186_v11_t2 obj 0.9622765651583236
 x186_v11_t2 one_v11 1.0
 x186_v11_t2 teammax_t2 1.0
 x186_v11_t2 teammin_t2 -1.0
 x186_v11_t2 slots_t2 -1.0
 x186_v11_t2 window_x186 1.0
 x186_v11_t2 bottleneck_x186 0.5475073577768944
 x187_v11_t2 obj 0.8023071444893923
 x187_v11_t2 one_v11 1.0
 x187_v11_t2 teammax_t2 1.0
 x187_v11_t2 teammin_t2 -1.0
 x187_v11_t2 slots_t2 -1.0
 x187_v11_t2 window_x187 1.0
 x187_v11_t2 bottleneck_x187 0.5645791274775824
 x188_v11_t2 obj 0.8006598361489979
 x188_v11_t2 one_v11 1.0
 x188_v11_t2 teammax_t2 1.0
 x188_v11_t2 teammin_t2 -1.0
 x188_v11_t2 slots_t2 -1.0
 x188_v11_t2 window_x188 1.0
 x188_v11_t2 bottleneck_x188 0.5649671235182981
 x189_v11_t2 obj 0.8245569514318692
 x189_v11_t2 one_v11 1.0
 x189_v11_t2 teammax_t2 1.0
 x189_v11_t2 teammin_t2 -1.0
 x189_v11_t2 slots_t2 -1.0
 x189_v11_t2 window_x189 1.0
 x189_v11_t2 bottleneck_x189 0.5650649766343229
 x190_v11_t2 obj 0.833519458081601
 x190_v11_t2 one_v11 1.0
 x190_v11_t2 teammax_t2 1.0
 x190_v11_t2 teammin_t2 -1.0
 x190_v11_t2 slots_t2 -1.0
 x190_v11_t2 window_x190 1.0
 x190_v11_t2 bottleneck_x190 0.5652369881938373
 x191_v0_t0 obj 0.7052095692871985
 x191_v0_t0 one_v0 1.0
 x191_v0_t0 teammax_t0 1.0
 x191_v0_t0 teammin_t0 -1.0
 x191_v0_t0 slots_t0 -1.0
 x191_v0_t0 window_x191 1.0
 x191_v0_t0 bottleneck_x191 0.48696904930122054
 x192_v0_t0 obj 0.7053985527216252
 x192_v0_t0 one_v0 1.0
 x192_v0_t0 teammax_t0 1.0
 x192_v0_t0 teammin_t0 -1.0
 x192_v0_t0 slots_t0 -1.0
 x192_v0_t0 window_x192 1.0
 x192_v0_t0 bottleneck_x192 0.48711389806728256
 x193_v0_t0 obj 0.7052095692871985
 x193_v0_t0 one_v0 1.0
 x193_v0_t0 teammax_t0 1.0
 x193_v0_t0 teammin_t0 -1.0
 x193_v0_t0 slots_t0 -1.0
 x193_v0_t0 window_x193 1.0
 x193_v0_t0 bottleneck_x193 0.48696904930122054
 x194_v0_t0 obj 0.7053985527216252
 x194_v0_t0 one_v0 1.0
 x194_v0_t0 teammax_t0 1.0
 x194_v0_t0 teammin_t0 -1.0
 x194_v0_t0 slots_t0 -1.0
 x194_v0_t0 window_x194 1.0
 x194_v0_t0 bottleneck_x194 0.48711389806728256
 x195_v0_t0 obj 0.7223120908176892
 x195_v0_t0 one_v0 1.0
 x195_v0_t0 teammax_t0 1.0
 x195_v0_t0 teammin_t0 -1.0
 x195_v0_t0 slots_t0 -1.0
 x195_v0_t0 window_x195 1.0
 x195_v0_t0 bottleneck_x195 0.48711389806728256
 x196_v1_t0 obj 0.6697200818200589
 x196_v1_t0 one_v1 1.0
 x196_v1_t0 teammax_t0 1.0
 x196_v1_t0 teammin_t0 -1.0
 x196_v1_t0 slots_t0 -1.0
 x196_v1_t0 window_x196 1.0
 x196_v1_t0 bottleneck_x196 0.49539381128681836
 x197_v1_t0 obj 0.6699181364593382
 x197_v1_t0 one_v1 1.0
 x197_v1_t0 teammax_t0 1.0
 x197_v1_t0 teammin_t0 -1.0
 x197_v1_t0 slots_t0 -1.0
 x197_v1_t0 window_x197 1.0
 x197_v1_t0 bottleneck_x197 0.49552582535209005
 x198_v1_t0 obj 0.7616143827010674
 x198_v1_t0 one_v1 1.0
 x198_v1_t0 teammax_t0 1.0
 x198_v1_t0 teammin_t0 -1.0
 x198_v1_t0 slots_t0 -1.0
 x198_v1_t0 window_x198 1.0
 x198_v1_t0 bottleneck_x198 0.45696290922781513
 x199_v1_t0 obj 0.7536425718458664
 x199_v1_t0 one_v1 1.0
 x199_v1_t0 teammax_t0 1.0
 x199_v1_t0 teammin_t0 -1.0
 x199_v1_t0 slots_t0 -1.0
 x199_v1_t0 window_x199 1.0
 x199_v1_t0 bottleneck_x199 0.4820938661682989
 x200_v1_t0 obj 0.6876435243840133
 x200_v1_t0 one_v1 1.0
 x200_v1_t0 teammax_t0 1.0
 x200_v1_t0 teammin_t0 -1.0
 x200_v1_t0 slots_t0 -1.0
 x200_v1_t0 window_x200 1.0
 x200_v1_t0 bottleneck_x200 0.49552582535209005
 x201_v2_t0 obj 0.6528629239576047
 x201_v2_t0 one_v2 1.0
 x201_v2_t0 teammax_t0 1.0
 x201_v2_t0 teammin_t0 -1.0
 x201_v2_t0 slots_t0 -1.0
 x201_v2_t0 window_x201 1.0
 x201_v2_t0 bottleneck_x201 0.3540999224363965
 x202_v2_t0 obj 0.6509140226791783
 x202_v2_t0 one_v2 1.0
 x202_v2_t0 teammax_t0 1.0
 x202_v2_t0 teammin_t0 -1.0
 x202_v2_t0 slots_t0 -1.0
 x202_v2_t0 window_x202 1.0
 x202_v2_t0 bottleneck_x202 0.3696022514591911
 x203_v2_t0 obj 0.5883985923393653
 x203_v2_t0 one_v2 1.0
 x203_v2_t0 teammax_t0 1.0
 x203_v2_t0 teammin_t0 -1.0
 x203_v2_t0 slots_t0 -1.0
 x203_v2_t0 window_x203 1.0
 x203_v2_t0 bottleneck_x203 0.4685374434408891
 x204_v2_t0 obj 0.58857171702405
 x204_v2_t0 one_v2 1.0
 x204_v2_t0 teammax_t0 1.0
 x204_v2_t0 teammin_t0 -1.0
 x204_v2_t0 slots_t0 -1.0
 x204_v2_t0 window_x204 1.0
 x204_v2_t0 bottleneck_x204 0.4686559560676671
 x205_v2_t0 obj 0.6683571441714815
 x205_v2_t0 one_v2 1.0
 x205_v2_t0 teammax_t0 1.0
 x205_v2_t0 teammin_t0 -1.0
 x205_v2_t0 slots_t0 -1.0
 x205_v2_t0 window_x205 1.0
 x205_v2_t0 bottleneck_x205 0.3540999224363965
 x206_v3_t0 obj 0.43092339059990814
 x206_v3_t0 one_v3 1.0
 x206_v3_t0 teammax_t0 1.0
 x206_v3_t0 teammin_t0 -1.0
 x206_v3_t0 slots_t0 -1.0
 x206_v3_t0 window_x206 1.0
 x206_v3_t0 bottleneck_x206 0.536688407318008
 x207_v3_t0 obj 0.43092339059990814
 x207_v3_t0 one_v3 1.0
 x207_v3_t0 teammax_t0 1.0
 x207_v3_t0 teammin_t0 -1.0
 x207_v3_t0 slots_t0 -1.0
 x207_v3_t0 window_x207 1.0
 x207_v3_t0 bottleneck_x207 0.536688407318008
 x208_v3_t0 obj 0.4312669073795916
 x208_v3_t0 one_v3 1.0
 x208_v3_t0 teammax_t0 1.0
 x208_v3_t0 teammin_t0 -1.0
 x208_v3_t0 slots_t0 -1.0
 x208_v3_t0 window_x208 1.0
 x208_v3_t0 bottleneck_x208 0.5370908623143774
 x209_v3_t0 obj 0.43130195739381
 x209_v3_t0 one_v3 1.0
 x209_v3_t0 teammax_t0 1.0
 x209_v3_t0 teammin_t0 -1.0
 x209_v3_t0 slots_t0 -1.0
 x209_v3_t0 window_x209 1.0
 x209_v3_t0 bottleneck_x209 0.5371513624900134
 x210_v3_t0 obj 0.4573416324087991
 x210_v3_t0 one_v3 1.0
 x210_v3_t0 teammax_t0 1.0
 x210_v3_t0 teammin_t0 -1.0
 x210_v3_t0 slots_t0 -1.0
 x210_v3_t0 window_x210 1.0
 x210_v3_t0 bottleneck_x210 0.5667303839172241
 x211_v4_t0 obj 0.5485446776811796
 x211_v4_t0 one_v4 1.0
 x211_v4_t0 teammax_t0 1.0
 x211_v4_t0 teammin_t0 -1.0
 x211_v4_t0 slots_t0 -1.0
 x211_v4_t0 window_x211 1.0
 x211_v4_t0 bottleneck_x211 0.3288567238402461
 x212_v4_t0 obj 0.5487130914900905
 x212_v4_t0 one_v4 1.0
 x212_v4_t0 teammax_t0 1.0
 x212_v4_t0 teammin_t0 -1.0
 x212_v4_t0 slots_t0 -1.0
 x212_v4_t0 window_x212 1.0
 x212_v4_t0 bottleneck_x212 0.3289713294573502
 x213_v4_t0 obj 0.547413419906147
 x213_v4_t0 one_v4 1.0
 x213_v4_t0 teammax_t0 1.0
 x213_v4_t0 teammin_t0 -1.0
 x213_v4_t0 slots_t0 -1.0
 x213_v4_t0 window_x213 1.0
 x213_v4_t0 bottleneck_x213 0.33086669076977154
 x214_v4_t0 obj 0.547581833715058
 x214_v4_t0 one_v4 1.0
 x214_v4_t0 teammax_t0 1.0
 x214_v4_t0 teammin_t0 -1.0
 x214_v4_t0 slots_t0 -1.0
 x214_v4_t0 window_x214 1.0
 x214_v4_t0 bottleneck_x214 0.33098129638687557
 x215_v4_t0 obj 0.5470505586587051
 x215_v4_t0 one_v4 1.0
 x215_v4_t0 teammax_t0 1.0
 x215_v4_t0 teammin_t0 -1.0
 x215_v4_t0 slots_t0 -1.0
 x215_v4_t0 window_x215 1.0
 x215_v4_t0 bottleneck_x215 0.33572800300743844
 x216_v5_t0 obj 0.5711868336454979
 x216_v5_t0 one_v5 1.0
 x216_v5_t0 teammax_t0 1.0
 x216_v5_t0 teammin_t0 -1.0
 x216_v5_t0 slots_t0 -1.0
 x216_v5_t0 window_x216 1.0
 x216_v5_t0 bottleneck_x216 0.36816435049466373
 x217_v5_t0 obj 0.5687047270810038
 x217_v5_t0 one_v5 1.0
 x217_v5_t0 teammax_t0 1.0
 x217_v5_t0 teammin_t0 -1.0
 x217_v5_t0 slots_t0 -1.0
 x217_v5_t0 window_x217 1.0
 x217_v5_t0 bottleneck_x217 0.38214904093752633
 x218_v5_t0 obj 0.5114662681794602
 x218_v5_t0 one_v5 1.0
 x218_v5_t0 teammax_t0 1.0
 x218_v5_t0 teammin_t0 -1.0
 x218_v5_t0 slots_t0 -1.0
 x218_v5_t0 window_x218 1.0
 x218_v5_t0 bottleneck_x218 0.4440508169172598
 x219_v5_t0 obj 0.5116172244593986
 x219_v5_t0 one_v5 1.0
 x219_v5_t0 teammax_t0 1.0
 x219_v5_t0 teammin_t0 -1.0
 x219_v5_t0 slots_t0 -1.0
 x219_v5_t0 window_x219 1.0
 x219_v5_t0 bottleneck_x219 0.44416059703469624
 x220_v5_t0 obj 0.518684845708101
 x220_v5_t0 one_v5 1.0
 x220_v5_t0 teammax_t0 1.0
 x220_v5_t0 teammin_t0 -1.0
 x220_v5_t0 slots_t0 -1.0
 x220_v5_t0 window_x220 1.0
 x220_v5_t0 bottleneck_x220 0.43915582058971997
 x221_v6_t0 obj 0.35290070590521866
 x221_v6_t0 one_v6 1.0
 x221_v6_t0 teammax_t0 1.0
 x221_v6_t0 teammin_t0 -1.0
 x221_v6_t0 slots_t0 -1.0
 x221_v6_t0 window_x221 1.0
 x221_v6_t0 bottleneck_x221 0.45724220701884966
 x222_v6_t0 obj 0.35290070590521866
 x222_v6_t0 one_v6 1.0
 x222_v6_t0 teammax_t0 1.0
 x222_v6_t0 teammin_t0 -1.0
 x222_v6_t0 slots_t0 -1.0
 x222_v6_t0 window_x222 1.0
 x222_v6_t0 bottleneck_x222 0.45724220701884966
 x223_v6_t0 obj 0.35290070590521866
 x223_v6_t0 one_v6 1.0
 x223_v6_t0 teammax_t0 1.0
 x223_v6_t0 teammin_t0 -1.0
 x223_v6_t0 slots_t0 -1.0
 x223_v6_t0 window_x223 1.0
 x223_v6_t0 bottleneck_x223 0.45724220701884966
 x224_v6_t0 obj 0.35309261931537334
 x224_v6_t0 one_v6 1.0
 x224_v6_t0 teammax_t0 1.0
 x224_v6_t0 teammin_t0 -1.0
 x224_v6_t0 slots_t0 -1.0
 x224_v6_t0 window_x224 1.0
 x224_v6_t0 bottleneck_x224 0.4573693913012456
 x225_v6_t0 obj 0.37026838280827545
 x225_v6_t0 one_v6 1.0
 x225_v6_t0 teammax_t0 1.0
 x225_v6_t0 teammin_t0 -1.0
 x225_v6_t0 slots_t0 -1.0
 x225_v6_t0 window_x225 1.0
 x225_v6_t0 bottleneck_x225 0.4573693913012456
 x226_v7_t0 obj 0.4749011130919251
 x226_v7_t0 one_v7 1.0
 x226_v7_t0 teammax_t0 1.0
 x226_v7_t0 teammin_t0 -1.0
 x226_v7_t0 slots_t0 -1.0
 x226_v7_t0 window_x226 1.0
 x226_v7_t0 bottleneck_x226 0.4562791796848957
 x227_v7_t0 obj 0.4749011130919251
 x227_v7_t0 one_v7 1.0
 x227_v7_t0 teammax_t0 1.0
 x227_v7_t0 teammin_t0 -1.0
 x227_v7_t0 slots_t0 -1.0
 x227_v7_t0 window_x227 1.0
 x227_v7_t0 bottleneck_x227 0.4562791796848957
 x228_v7_t0 obj 0.4904596569842469
 x228_v7_t0 one_v7 1.0
 x228_v7_t0 teammax_t0 1.0
 x228_v7_t0 teammin_t0 -1.0
 x228_v7_t0 slots_t0 -1.0
 x228_v7_t0 window_x228 1.0
 x228_v7_t0 bottleneck_x228 0.45640187511026586
 x229_v7_t0 obj 0.8948568173092946
 x229_v7_t0 one_v7 1.0
 x229_v7_t0 teammax_t0 1.0
 x229_v7_t0 teammin_t0 -1.0
 x229_v7_t0 slots_t0 -1.0
 x229_v7_t0 window_x229 1.0
 x229_v7_t0 bottleneck_x229 0.4095441773160201
 x230_v7_t0 obj 0.8948568173092946
 x230_v7_t0 one_v7 1.0
 x230_v7_t0 teammax_t0 1.0
 x230_v7_t0 teammin_t0 -1.0
 x230_v7_t0 slots_t0 -1.0
 x230_v7_t0 window_x230 1.0
 x230_v7_t0 bottleneck_x230 0.4095441773160201
 x231_v8_t0 obj 0.48538105866902537
 x231_v8_t0 one_v8 1.0
 x231_v8_t0 teammax_t0 1.0
 x231_v8_t0 teammin_t0 -1.0
 x231_v8_t0 slots_t0 -1.0
 x231_v8_t0 window_x231 1.0
 x231_v8_t0 bottleneck_x231 0.27047302215258984
 x232_v8_t0 obj 0.48538105866902537
 x232_v8_t0 one_v8 1.0
 x232_v8_t0 teammax_t0 1.0
 x232_v8_t0 teammin_t0 -1.0
 x232_v8_t0 slots_t0 -1.0
 x232_v8_t0 window_x232 1.0
 x232_v8_t0 bottleneck_x232 0.27047302215258984
 x233_v8_t0 obj 0.48554078015231533
 x233_v8_t0 one_v8 1.0
 x233_v8_t0 teammax_t0 1.0
 x233_v8_t0 teammin_t0 -1.0
 x233_v8_t0 slots_t0 -1.0
 x233_v8_t0 window_x233 1.0
 x233_v8_t0 bottleneck_x233 0.27058516313276687
 x234_v8_t0 obj 0.48554078015231533
 x234_v8_t0 one_v8 1.0
 x234_v8_t0 teammax_t0 1.0
 x234_v8_t0 teammin_t0 -1.0
 x234_v8_t0 slots_t0 -1.0
 x234_v8_t0 window_x234 1.0
 x234_v8_t0 bottleneck_x234 0.27058516313276687
 x235_v8_t0 obj 0.48765049918187914
 x235_v8_t0 one_v8 1.0
 x235_v8_t0 teammax_t0 1.0
 x235_v8_t0 teammin_t0 -1.0
 x235_v8_t0 slots_t0 -1.0
 x235_v8_t0 window_x235 1.0
 x235_v8_t0 bottleneck_x235 0.27605624258645634
 x236_v9_t0 obj 0.35485887882141703
 x236_v9_t0 one_v9 1.0
 x236_v9_t0 teammax_t0 1.0
 x236_v9_t0 teammin_t0 -1.0
 x236_v9_t0 slots_t0 -1.0
 x236_v9_t0 window_x236 1.0
 x236_v9_t0 bottleneck_x236 0.4828080353141172
 x237_v9_t0 obj 0.35501458215418413
 x237_v9_t0 one_v9 1.0
 x237_v9_t0 teammax_t0 1.0
 x237_v9_t0 teammin_t0 -1.0
 x237_v9_t0 slots_t0 -1.0
 x237_v9_t0 window_x237 1.0
 x237_v9_t0 bottleneck_x237 0.48291781543155365
 x238_v9_t0 obj 0.42696920188309667
 x238_v9_t0 one_v9 1.0
 x238_v9_t0 teammax_t0 1.0
 x238_v9_t0 teammin_t0 -1.0
 x238_v9_t0 slots_t0 -1.0
 x238_v9_t0 window_x238 1.0
 x238_v9_t0 bottleneck_x238 0.5046874212611664
 x239_v9_t0 obj 0.42696920188309667
 x239_v9_t0 one_v9 1.0
 x239_v9_t0 teammax_t0 1.0
 x239_v9_t0 teammin_t0 -1.0
 x239_v9_t0 slots_t0 -1.0
 x239_v9_t0 window_x239 1.0
 x239_v9_t0 bottleneck_x239 0.5046874212611664
 x240_v9_t0 obj 0.3689496355540858
 x240_v9_t0 one_v9 1.0
 x240_v9_t0 teammax_t0 1.0
 x240_v9_t0 teammin_t0 -1.0
 x240_v9_t0 slots_t0 -1.0
 x240_v9_t0 window_x240 1.0
 x240_v9_t0 bottleneck_x240 0.48291781543155365
 x241_v10_t0 obj 0.8848814326994031
 x241_v10_t0 one_v10 1.0
 x241_v10_t0 teammax_t0 1.0
 x241_v10_t0 teammin_t0 -1.0
 x241_v10_t0 slots_t0 -1.0
 x241_v10_t0 window_x241 1.0
 x241_v10_t0 bottleneck_x241 0.4946006912137396
 x242_v10_t0 obj 0.881644443604715
 x242_v10_t0 one_v10 1.0
 x242_v10_t0 teammax_t0 1.0
 x242_v10_t0 teammin_t0 -1.0
 x242_v10_t0 slots_t0 -1.0
 x242_v10_t0 window_x242 1.0
 x242_v10_t0 bottleneck_x242 0.5227547128616294
 x243_v10_t0 obj 0.7947861298300742
 x243_v10_t0 one_v10 1.0
 x243_v10_t0 teammax_t0 1.0
 x243_v10_t0 teammin_t0 -1.0
 x243_v10_t0 slots_t0 -1.0
 x243_v10_t0 window_x243 1.0
 x243_v10_t0 bottleneck_x243 0.6556962413729029
 x244_v10_t0 obj 0.7950196848292244
 x244_v10_t0 one_v10 1.0
 x244_v10_t0 teammax_t0 1.0
 x244_v10_t0 teammin_t0 -1.0
 x244_v10_t0 slots_t0 -1.0
 x244_v10_t0 window_x244 1.0
 x244_v10_t0 bottleneck_x244 0.6558672104082549
 x245_v10_t0 obj 0.9057840127992555
 x245_v10_t0 one_v10 1.0
 x245_v10_t0 teammax_t0 1.0
 x245_v10_t0 teammin_t0 -1.0
 x245_v10_t0 slots_t0 -1.0
 x245_v10_t0 window_x245 1.0
 x245_v10_t0 bottleneck_x245 0.4946006912137396
 x246_v11_t0 obj 0.8660177467700446
 x246_v11_t0 one_v11 1.0
 x246_v11_t0 teammax_t0 1.0
 x246_v11_t0 teammin_t0 -1.0
 x246_v11_t0 slots_t0 -1.0
 x246_v11_t0 window_x246 1.0
 x246_v11_t0 bottleneck_x246 0.35069495072825774
 x247_v11_t0 obj 0.8660177467700446
 x247_v11_t0 one_v11 1.0
 x247_v11_t0 teammax_t0 1.0
 x247_v11_t0 teammin_t0 -1.0
 x247_v11_t0 slots_t0 -1.0
 x247_v11_t0 window_x247 1.0
 x247_v11_t0 bottleneck_x247 0.35069495072825774
 x248_v11_t0 obj 0.8838860813715317
 x248_v11_t0 one_v11 1.0
 x248_v11_t0 teammax_t0 1.0
 x248_v11_t0 teammin_t0 -1.0
 x248_v11_t0 slots_t0 -1.0
 x248_v11_t0 window_x248 1.0
 x248_v11_t0 bottleneck_x248 0.35069495072825774
 x249_v11_t0 obj 0.8838860813715317
 x249_v11_t0 one_v11 1.0
 x249_v11_t0 teammax_t0 1.0
 x249_v11_t0 teammin_t0 -1.0
 x249_v11_t0 slots_t0 -1.0
 x249_v11_t0 window_x249 1.0
 x249_v11_t0 bottleneck_x249 0.35069495072825774
 x250_v11_t0 obj 0.7932462471581778
 x250_v11_t0 one_v11 1.0
 x250_v11_t0 teammax_t0 1.0
 x250_v11_t0 teammin_t0 -1.0
 x250_v11_t0 slots_t0 -1.0
 x250_v11_t0 window_x250 1.0
 x250_v11_t0 bottleneck_x250 0.5291781263572367
 x251_v0_t1 obj 0.7164907930421314
 x251_v0_t1 one_v0 1.0
 x251_v0_t1 teammax_t1 1.0
 x251_v0_t1 teammin_t1 -1.0
 x251_v0_t1 slots_t1 -1.0
 x251_v0_t1 window_x251 1.0
 x251_v0_t1 bottleneck_x251 0.4985713373475789
 x252_v0_t1 obj 0.7167781798536911
 x252_v0_t1 one_v0 1.0
 x252_v0_t1 teammax_t1 1.0
 x252_v0_t1 teammin_t1 -1.0
 x252_v0_t1 slots_t1 -1.0
 x252_v0_t1 window_x252 1.0
 x252_v0_t1 bottleneck_x252 0.4984471739314169
 x253_v0_t1 obj 0.7164907930421314
 x253_v0_t1 one_v0 1.0
 x253_v0_t1 teammax_t1 1.0
 x253_v0_t1 teammin_t1 -1.0
 x253_v0_t1 slots_t1 -1.0
 x253_v0_t1 window_x253 1.0
 x253_v0_t1 bottleneck_x253 0.4985713373475789
 x254_v0_t1 obj 0.7167781798536911
 x254_v0_t1 one_v0 1.0
 x254_v0_t1 teammax_t1 1.0
 x254_v0_t1 teammin_t1 -1.0
 x254_v0_t1 slots_t1 -1.0
 x254_v0_t1 window_x254 1.0
 x254_v0_t1 bottleneck_x254 0.4984471739314169
 x255_v0_t1 obj 0.7196424343879825
 x255_v0_t1 one_v0 1.0
 x255_v0_t1 teammax_t1 1.0
 x255_v0_t1 teammin_t1 -1.0
 x255_v0_t1 slots_t1 -1.0
 x255_v0_t1 window_x255 1.0
 x255_v0_t1 bottleneck_x255 0.4985713373475789
 x256_v1_t1 obj 0.6815428043152287
 x256_v1_t1 one_v1 1.0
 x256_v1_t1 teammax_t1 1.0
 x256_v1_t1 teammin_t1 -1.0
 x256_v1_t1 slots_t1 -1.0
 x256_v1_t1 window_x256 1.0
 x256_v1_t1 bottleneck_x256 0.5059680484936259
 x257_v1_t1 obj 0.6818439856937433
 x257_v1_t1 one_v1 1.0
 x257_v1_t1 teammax_t1 1.0
 x257_v1_t1 teammin_t1 -1.0
 x257_v1_t1 slots_t1 -1.0
 x257_v1_t1 window_x257 1.0
 x257_v1_t1 bottleneck_x257 0.5058548868991493
 x258_v1_t1 obj 0.6848457244456807
 x258_v1_t1 one_v1 1.0
 x258_v1_t1 teammax_t1 1.0
 x258_v1_t1 teammin_t1 -1.0
 x258_v1_t1 slots_t1 -1.0
 x258_v1_t1 window_x258 1.0
 x258_v1_t1 bottleneck_x258 0.5059680484936259
 x259_v1_t1 obj 0.773239050556958
 x259_v1_t1 one_v1 1.0
 x259_v1_t1 teammax_t1 1.0
 x259_v1_t1 teammin_t1 -1.0
 x259_v1_t1 slots_t1 -1.0
 x259_v1_t1 window_x259 1.0
 x259_v1_t1 bottleneck_x259 0.44619987444106096
 x260_v1_t1 obj 0.7652672397017568
 x260_v1_t1 one_v1 1.0
 x260_v1_t1 teammax_t1 1.0
 x260_v1_t1 teammin_t1 -1.0
 x260_v1_t1 slots_t1 -1.0
 x260_v1_t1 window_x260 1.0
 x260_v1_t1 bottleneck_x260 0.4713308313815448
 x261_v2_t1 obj 0.6630243469085579
 x261_v2_t1 one_v2 1.0
 x261_v2_t1 teammax_t1 1.0
 x261_v2_t1 teammin_t1 -1.0
 x261_v2_t1 slots_t1 -1.0
 x261_v2_t1 window_x261 1.0
 x261_v2_t1 bottleneck_x261 0.34443765257101494
 x262_v2_t1 obj 0.6610754456301315
 x262_v2_t1 one_v2 1.0
 x262_v2_t1 teammax_t1 1.0
 x262_v2_t1 teammin_t1 -1.0
 x262_v2_t1 slots_t1 -1.0
 x262_v2_t1 window_x262 1.0
 x262_v2_t1 bottleneck_x262 0.3599399815938097
 x263_v2_t1 obj 0.6659115148547572
 x263_v2_t1 one_v2 1.0
 x263_v2_t1 teammax_t1 1.0
 x263_v2_t1 teammin_t1 -1.0
 x263_v2_t1 slots_t1 -1.0
 x263_v2_t1 window_x263 1.0
 x263_v2_t1 bottleneck_x263 0.34443765257101494
 x264_v2_t1 obj 0.6639626135763308
 x264_v2_t1 one_v2 1.0
 x264_v2_t1 teammax_t1 1.0
 x264_v2_t1 teammin_t1 -1.0
 x264_v2_t1 slots_t1 -1.0
 x264_v2_t1 window_x264 1.0
 x264_v2_t1 bottleneck_x264 0.3599399815938097
 x265_v2_t1 obj 0.5987331399750032
 x265_v2_t1 one_v2 1.0
 x265_v2_t1 teammax_t1 1.0
 x265_v2_t1 teammin_t1 -1.0
 x265_v2_t1 slots_t1 -1.0
 x265_v2_t1 window_x265 1.0
 x265_v2_t1 bottleneck_x265 0.4780302245697277
 x266_v3_t1 obj 0.440522216182052
 x266_v3_t1 one_v3 1.0
 x266_v3_t1 teammax_t1 1.0
 x266_v3_t1 teammin_t1 -1.0
 x266_v3_t1 slots_t1 -1.0
 x266_v3_t1 window_x266 1.0
 x266_v3_t1 bottleneck_x266 0.5462454655825751
 x267_v3_t1 obj 0.44057618030825596
 x267_v3_t1 one_v3 1.0
 x267_v3_t1 teammax_t1 1.0
 x267_v3_t1 teammin_t1 -1.0
 x267_v3_t1 slots_t1 -1.0
 x267_v3_t1 window_x267 1.0
 x267_v3_t1 bottleneck_x267 0.5458709070221651
 x268_v3_t1 obj 0.44055726619627045
 x268_v3_t1 one_v3 1.0
 x268_v3_t1 teammax_t1 1.0
 x268_v3_t1 teammin_t1 -1.0
 x268_v3_t1 slots_t1 -1.0
 x268_v3_t1 window_x268 1.0
 x268_v3_t1 bottleneck_x268 0.5463059657582112
 x269_v3_t1 obj 0.44057618030825596
 x269_v3_t1 one_v3 1.0
 x269_v3_t1 teammax_t1 1.0
 x269_v3_t1 teammin_t1 -1.0
 x269_v3_t1 slots_t1 -1.0
 x269_v3_t1 window_x269 1.0
 x269_v3_t1 bottleneck_x269 0.5458709070221651
 x270_v3_t1 obj 0.4431519296617114
 x270_v3_t1 one_v3 1.0
 x270_v3_t1 teammax_t1 1.0
 x270_v3_t1 teammin_t1 -1.0
 x270_v3_t1 slots_t1 -1.0
 x270_v3_t1 window_x270 1.0
 x270_v3_t1 bottleneck_x270 0.5462454655825751
 x271_v4_t1 obj 0.5585980131362559
 x271_v4_t1 one_v4 1.0
 x271_v4_t1 teammax_t1 1.0
 x271_v4_t1 teammin_t1 -1.0
 x271_v4_t1 slots_t1 -1.0
 x271_v4_t1 window_x271 1.0
 x271_v4_t1 bottleneck_x271 0.3380365561406616
 x272_v4_t1 obj 0.5588541197506391
 x272_v4_t1 one_v4 1.0
 x272_v4_t1 teammax_t1 1.0
 x272_v4_t1 teammin_t1 -1.0
 x272_v4_t1 slots_t1 -1.0
 x272_v4_t1 window_x272 1.0
 x272_v4_t1 bottleneck_x272 0.3379383169542477
 x273_v4_t1 obj 0.5574667553612234
 x273_v4_t1 one_v4 1.0
 x273_v4_t1 teammax_t1 1.0
 x273_v4_t1 teammin_t1 -1.0
 x273_v4_t1 slots_t1 -1.0
 x273_v4_t1 window_x273 1.0
 x273_v4_t1 bottleneck_x273 0.34004652307018696
 x274_v4_t1 obj 0.5577228619756065
 x274_v4_t1 one_v4 1.0
 x274_v4_t1 teammax_t1 1.0
 x274_v4_t1 teammin_t1 -1.0
 x274_v4_t1 slots_t1 -1.0
 x274_v4_t1 window_x274 1.0
 x274_v4_t1 bottleneck_x274 0.3399482838837731
 x275_v4_t1 obj 0.5571038941137815
 x275_v4_t1 one_v4 1.0
 x275_v4_t1 teammax_t1 1.0
 x275_v4_t1 teammin_t1 -1.0
 x275_v4_t1 slots_t1 -1.0
 x275_v4_t1 window_x275 1.0
 x275_v4_t1 bottleneck_x275 0.3449078353078539
 x276_v5_t1 obj 0.5800470987795608
 x276_v5_t1 one_v5 1.0
 x276_v5_t1 teammax_t1 1.0
 x276_v5_t1 teammin_t1 -1.0
 x276_v5_t1 slots_t1 -1.0
 x276_v5_t1 window_x276 1.0
 x276_v5_t1 bottleneck_x276 0.359214037356205
 x277_v5_t1 obj 0.5775649922150666
 x277_v5_t1 one_v5 1.0
 x277_v5_t1 teammax_t1 1.0
 x277_v5_t1 teammin_t1 -1.0
 x277_v5_t1 slots_t1 -1.0
 x277_v5_t1 window_x277 1.0
 x277_v5_t1 bottleneck_x277 0.3731987277990677
 x278_v5_t1 obj 0.5202631280543779
 x278_v5_t1 one_v5 1.0
 x278_v5_t1 teammax_t1 1.0
 x278_v5_t1 teammin_t1 -1.0
 x278_v5_t1 slots_t1 -1.0
 x278_v5_t1 window_x278 1.0
 x278_v5_t1 bottleneck_x278 0.45266778354158965
 x279_v5_t1 obj 0.5204926870319043
 x279_v5_t1 one_v5 1.0
 x279_v5_t1 teammax_t1 1.0
 x279_v5_t1 teammin_t1 -1.0
 x279_v5_t1 slots_t1 -1.0
 x279_v5_t1 window_x279 1.0
 x279_v5_t1 bottleneck_x279 0.4525736807419721
 x280_v5_t1 obj 0.5825645683911858
 x280_v5_t1 one_v5 1.0
 x280_v5_t1 teammax_t1 1.0
 x280_v5_t1 teammin_t1 -1.0
 x280_v5_t1 slots_t1 -1.0
 x280_v5_t1 window_x280 1.0
 x280_v5_t1 bottleneck_x280 0.359214037356205
 x281_v6_t1 obj 0.36464867477506835
 x281_v6_t1 one_v6 1.0
 x281_v6_t1 teammax_t1 1.0
 x281_v6_t1 teammin_t1 -1.0
 x281_v6_t1 slots_t1 -1.0
 x281_v6_t1 window_x281 1.0
 x281_v6_t1 bottleneck_x281 0.46732056035268066
 x282_v6_t1 obj 0.36464867477506835
 x282_v6_t1 one_v6 1.0
 x282_v6_t1 teammax_t1 1.0
 x282_v6_t1 teammin_t1 -1.0
 x282_v6_t1 slots_t1 -1.0
 x282_v6_t1 window_x282 1.0
 x282_v6_t1 bottleneck_x282 0.46732056035268066
 x283_v6_t1 obj 0.36464867477506835
 x283_v6_t1 one_v6 1.0
 x283_v6_t1 teammax_t1 1.0
 x283_v6_t1 teammin_t1 -1.0
 x283_v6_t1 slots_t1 -1.0
 x283_v6_t1 window_x283 1.0
 x283_v6_t1 bottleneck_x283 0.46732056035268066
 x284_v6_t1 obj 0.36464867477506835
 x284_v6_t1 one_v6 1.0
 x284_v6_t1 teammax_t1 1.0
 x284_v6_t1 teammin_t1 -1.0
 x284_v6_t1 slots_t1 -1.0
 x284_v6_t1 window_x284 1.0
 x284_v6_t1 bottleneck_x284 0.46732056035268066
 x285_v6_t1 obj 0.3675573363564028
 x285_v6_t1 one_v6 1.0
 x285_v6_t1 teammax_t1 1.0
 x285_v6_t1 teammin_t1 -1.0
 x285_v6_t1 slots_t1 -1.0
 x285_v6_t1 window_x285 1.0
 x285_v6_t1 bottleneck_x285 0.4674295818888229
 x286_v7_t1 obj 0.4854253352044989
 x286_v7_t1 one_v7 1.0
 x286_v7_t1 teammax_t1 1.0
 x286_v7_t1 teammin_t1 -1.0
 x286_v7_t1 slots_t1 -1.0
 x286_v7_t1 window_x286 1.0
 x286_v7_t1 bottleneck_x286 0.4660018264304738
 x287_v7_t1 obj 0.4854253352044989
 x287_v7_t1 one_v7 1.0
 x287_v7_t1 teammax_t1 1.0
 x287_v7_t1 teammin_t1 -1.0
 x287_v7_t1 slots_t1 -1.0
 x287_v7_t1 window_x287 1.0
 x287_v7_t1 bottleneck_x287 0.4660018264304738
 x288_v7_t1 obj 0.4880310112044443
 x288_v7_t1 one_v7 1.0
 x288_v7_t1 teammax_t1 1.0
 x288_v7_t1 teammin_t1 -1.0
 x288_v7_t1 slots_t1 -1.0
 x288_v7_t1 window_x288 1.0
 x288_v7_t1 bottleneck_x288 0.46610700014769335
 x289_v7_t1 obj 0.9051195972530184
 x289_v7_t1 one_v7 1.0
 x289_v7_t1 teammax_t1 1.0
 x289_v7_t1 teammin_t1 -1.0
 x289_v7_t1 slots_t1 -1.0
 x289_v7_t1 window_x289 1.0
 x289_v7_t1 bottleneck_x289 0.4193719977788178
 x290_v7_t1 obj 0.9053810394218679
 x290_v7_t1 one_v7 1.0
 x290_v7_t1 teammax_t1 1.0
 x290_v7_t1 teammin_t1 -1.0
 x290_v7_t1 slots_t1 -1.0
 x290_v7_t1 window_x290 1.0
 x290_v7_t1 bottleneck_x290 0.4192668240615982
 x291_v8_t1 obj 0.4951584005026422
 x291_v8_t1 one_v8 1.0
 x291_v8_t1 teammax_t1 1.0
 x291_v8_t1 teammin_t1 -1.0
 x291_v8_t1 slots_t1 -1.0
 x291_v8_t1 window_x291 1.0
 x291_v8_t1 bottleneck_x291 0.27935931218887095
 x292_v8_t1 obj 0.4951584005026422
 x292_v8_t1 one_v8 1.0
 x292_v8_t1 teammax_t1 1.0
 x292_v8_t1 teammin_t1 -1.0
 x292_v8_t1 slots_t1 -1.0
 x292_v8_t1 window_x292 1.0
 x292_v8_t1 bottleneck_x292 0.27935931218887095
 x293_v8_t1 obj 0.4951584005026422
 x293_v8_t1 one_v8 1.0
 x293_v8_t1 teammax_t1 1.0
 x293_v8_t1 teammin_t1 -1.0
 x293_v8_t1 slots_t1 -1.0
 x293_v8_t1 window_x293 1.0
 x293_v8_t1 bottleneck_x293 0.27935931218887095
 x294_v8_t1 obj 0.4951584005026422
 x294_v8_t1 one_v8 1.0
 x294_v8_t1 teammax_t1 1.0
 x294_v8_t1 teammin_t1 -1.0
 x294_v8_t1 slots_t1 -1.0
 x294_v8_t1 window_x294 1.0
 x294_v8_t1 bottleneck_x294 0.27935931218887095
 x295_v8_t1 obj 0.49742784101549586
 x295_v8_t1 one_v8 1.0
 x295_v8_t1 teammax_t1 1.0
 x295_v8_t1 teammin_t1 -1.0
 x295_v8_t1 slots_t1 -1.0
 x295_v8_t1 window_x295 1.0
 x295_v8_t1 bottleneck_x295 0.2849425326227374
 x296_v9_t1 obj 0.36415347197799713
 x296_v9_t1 one_v9 1.0
 x296_v9_t1 teammax_t1 1.0
 x296_v9_t1 teammin_t1 -1.0
 x296_v9_t1 slots_t1 -1.0
 x296_v9_t1 window_x296 1.0
 x296_v9_t1 bottleneck_x296 0.49160134835977826
 x297_v9_t1 obj 0.36439024979129514
 x297_v9_t1 one_v9 1.0
 x297_v9_t1 teammax_t1 1.0
 x297_v9_t1 teammin_t1 -1.0
 x297_v9_t1 slots_t1 -1.0
 x297_v9_t1 window_x297 1.0
 x297_v9_t1 bottleneck_x297 0.4915072455601607
 x298_v9_t1 obj 0.3667501073006797
 x298_v9_t1 one_v9 1.0
 x298_v9_t1 teammax_t1 1.0
 x298_v9_t1 teammin_t1 -1.0
 x298_v9_t1 slots_t1 -1.0
 x298_v9_t1 window_x298 1.0
 x298_v9_t1 bottleneck_x298 0.49160134835977826
 x299_v9_t1 obj 0.43645129382544634
 x299_v9_t1 one_v9 1.0
 x299_v9_t1 teammax_t1 1.0
 x299_v9_t1 teammin_t1 -1.0
 x299_v9_t1 slots_t1 -1.0
 x299_v9_t1 window_x299 1.0
 x299_v9_t1 bottleneck_x299 0.5132244236216926
 x300_v9_t1 obj 0.43645129382544634
 x300_v9_t1 one_v9 1.0
 x300_v9_t1 teammax_t1 1.0
 x300_v9_t1 teammin_t1 -1.0
 x300_v9_t1 slots_t1 -1.0
 x300_v9_t1 window_x300 1.0
 x300_v9_t1 bottleneck_x300 0.5132244236216926
 x301_v10_t1 obj 0.8985897674351228
 x301_v10_t1 one_v10 1.0
 x301_v10_t1 teammax_t1 1.0
 x301_v10_t1 teammin_t1 -1.0
 x301_v10_t1 slots_t1 -1.0
 x301_v10_t1 window_x301 1.0
 x301_v10_t1 bottleneck_x301 0.480661678948927
 x302_v10_t1 obj 0.8953527783404346
 x302_v10_t1 one_v10 1.0
 x302_v10_t1 teammax_t1 1.0
 x302_v10_t1 teammin_t1 -1.0
 x302_v10_t1 slots_t1 -1.0
 x302_v10_t1 window_x302 1.0
 x302_v10_t1 bottleneck_x302 0.5088157005968167
 x303_v10_t1 obj 0.9024847204191465
 x303_v10_t1 one_v10 1.0
 x303_v10_t1 teammax_t1 1.0
 x303_v10_t1 teammin_t1 -1.0
 x303_v10_t1 slots_t1 -1.0
 x303_v10_t1 window_x303 1.0
 x303_v10_t1 bottleneck_x303 0.480661678948927
 x304_v10_t1 obj 0.8992477313244583
 x304_v10_t1 one_v10 1.0
 x304_v10_t1 teammax_t1 1.0
 x304_v10_t1 teammin_t1 -1.0
 x304_v10_t1 slots_t1 -1.0
 x304_v10_t1 window_x304 1.0
 x304_v10_t1 bottleneck_x304 0.5088157005968167
 x305_v10_t1 obj 0.8087280195649442
 x305_v10_t1 one_v10 1.0
 x305_v10_t1 teammax_t1 1.0
 x305_v10_t1 teammin_t1 -1.0
 x305_v10_t1 slots_t1 -1.0
 x305_v10_t1 window_x305 1.0
 x305_v10_t1 bottleneck_x305 0.6693907452964735
 x306_v11_t1 obj 0.8777361619473535
 x306_v11_t1 one_v11 1.0
 x306_v11_t1 teammax_t1 1.0
 x306_v11_t1 teammin_t1 -1.0
 x306_v11_t1 slots_t1 -1.0
 x306_v11_t1 window_x306 1.0
 x306_v11_t1 bottleneck_x306 0.33950705930518443
 x307_v11_t1 obj 0.8777361619473535
 x307_v11_t1 one_v11 1.0
 x307_v11_t1 teammax_t1 1.0
 x307_v11_t1 teammin_t1 -1.0
 x307_v11_t1 slots_t1 -1.0
 x307_v11_t1 window_x307 1.0
 x307_v11_t1 bottleneck_x307 0.33950705930518443
 x308_v11_t1 obj 0.8810657185304704
 x308_v11_t1 one_v11 1.0
 x308_v11_t1 teammax_t1 1.0
 x308_v11_t1 teammin_t1 -1.0
 x308_v11_t1 slots_t1 -1.0
 x308_v11_t1 window_x308 1.0
 x308_v11_t1 bottleneck_x308 0.33950705930518443
 x309_v11_t1 obj 0.8810657185304704
 x309_v11_t1 one_v11 1.0
 x309_v11_t1 teammax_t1 1.0
 x309_v11_t1 teammin_t1 -1.0
 x309_v11_t1 slots_t1 -1.0
 x309_v11_t1 window_x309 1.0
 x309_v11_t1 bottleneck_x309 0.33950705930518443
 x310_v11_t1 obj 0.893076363999387
 x310_v11_t1 one_v11 1.0
 x310_v11_t1 teammax_t1 1.0
 x310_v11_t1 teammin_t1 -1.0
 x310_v11_t1 slots_t1 -1.0
 x310_v11_t1 window_x310 1.0
 x310_v11_t1 bottleneck_x310 0.33950705930518443
 x311_v0_t2 obj 0.5857578858374572
 x311_v0_t2 one_v0 1.0
 x311_v0_t2 teammax_t2 1.0
 x311_v0_t2 teammin_t2 -1.0
 x311_v0_t2 slots_t2 -1.0
 x311_v0_t2 window_x311 1.0
 x311_v0_t2 bottleneck_x311 0.2544134038140322
 x312_v0_t2 obj 0.5857578858374572
 x312_v0_t2 one_v0 1.0
 x312_v0_t2 teammax_t2 1.0
 x312_v0_t2 teammin_t2 -1.0
 x312_v0_t2 slots_t2 -1.0
 x312_v0_t2 window_x312 1.0
 x312_v0_t2 bottleneck_x312 0.2544134038140322
 x313_v0_t2 obj 0.5857578858374572
 x313_v0_t2 one_v0 1.0
 x313_v0_t2 teammax_t2 1.0
 x313_v0_t2 teammin_t2 -1.0
 x313_v0_t2 slots_t2 -1.0
 x313_v0_t2 window_x313 1.0
 x313_v0_t2 bottleneck_x313 0.2544134038140322
 x314_v0_t2 obj 0.5857578858374572
 x314_v0_t2 one_v0 1.0
 x314_v0_t2 teammax_t2 1.0
 x314_v0_t2 teammin_t2 -1.0
 x314_v0_t2 slots_t2 -1.0
 x314_v0_t2 window_x314 1.0
 x314_v0_t2 bottleneck_x314 0.2544134038140322
 x315_v0_t2 obj 0.5857578858374572
 x315_v0_t2 one_v0 1.0
 x315_v0_t2 teammax_t2 1.0
 x315_v0_t2 teammin_t2 -1.0
 x315_v0_t2 slots_t2 -1.0
 x315_v0_t2 window_x315 1.0
 x315_v0_t2 bottleneck_x315 0.2544134038140322
 x316_v1_t2 obj 0.5463832193930372
 x316_v1_t2 one_v1 1.0
 x316_v1_t2 teammax_t2 1.0
 x316_v1_t2 teammin_t2 -1.0
 x316_v1_t2 slots_t2 -1.0
 x316_v1_t2 window_x316 1.0
 x316_v1_t2 bottleneck_x316 0.63503574392281
 x317_v1_t2 obj 0.5467313625628394
 x317_v1_t2 one_v1 1.0
 x317_v1_t2 teammax_t2 1.0
 x317_v1_t2 teammin_t2 -1.0
 x317_v1_t2 slots_t2 -1.0
 x317_v1_t2 window_x317 1.0
 x317_v1_t2 bottleneck_x317 0.6397050922424955
 x318_v1_t2 obj 0.5474373095728787
 x318_v1_t2 one_v1 1.0
 x318_v1_t2 teammax_t2 1.0
 x318_v1_t2 teammin_t2 -1.0
 x318_v1_t2 slots_t2 -1.0
 x318_v1_t2 window_x318 1.0
 x318_v1_t2 bottleneck_x318 0.642143789264248
 x319_v1_t2 obj 0.5505886019692424
 x319_v1_t2 one_v1 1.0
 x319_v1_t2 teammax_t2 1.0
 x319_v1_t2 teammin_t2 -1.0
 x319_v1_t2 slots_t2 -1.0
 x319_v1_t2 window_x319 1.0
 x319_v1_t2 bottleneck_x319 0.7432473990185576
 x320_v1_t2 obj 0.5509367451390446
 x320_v1_t2 one_v1 1.0
 x320_v1_t2 teammax_t2 1.0
 x320_v1_t2 teammin_t2 -1.0
 x320_v1_t2 slots_t2 -1.0
 x320_v1_t2 window_x320 1.0
 x320_v1_t2 bottleneck_x320 0.747916747338243
 x321_v2_t2 obj 0.48034080845273985
 x321_v2_t2 one_v2 1.0
 x321_v2_t2 teammax_t2 1.0
 x321_v2_t2 teammin_t2 -1.0
 x321_v2_t2 slots_t2 -1.0
 x321_v2_t2 window_x321 1.0
 x321_v2_t2 bottleneck_x321 0.5937074408069899
 x322_v2_t2 obj 0.48064512940536414
 x322_v2_t2 one_v2 1.0
 x322_v2_t2 teammax_t2 1.0
 x322_v2_t2 teammin_t2 -1.0
 x322_v2_t2 slots_t2 -1.0
 x322_v2_t2 window_x322 1.0
 x322_v2_t2 bottleneck_x322 0.5978992421394348
 x323_v2_t2 obj 0.48126221595260127
 x323_v2_t2 one_v2 1.0
 x323_v2_t2 teammax_t2 1.0
 x323_v2_t2 teammin_t2 -1.0
 x323_v2_t2 slots_t2 -1.0
 x323_v2_t2 window_x323 1.0
 x323_v2_t2 bottleneck_x323 0.6000885269657809
 x324_v2_t2 obj 0.4811714230921975
 x324_v2_t2 one_v2 1.0
 x324_v2_t2 teammax_t2 1.0
 x324_v2_t2 teammin_t2 -1.0
 x324_v2_t2 slots_t2 -1.0
 x324_v2_t2 window_x324 1.0
 x324_v2_t2 bottleneck_x324 0.6744630260839034
 x325_v2_t2 obj 0.48147574404482174
 x325_v2_t2 one_v2 1.0
 x325_v2_t2 teammax_t2 1.0
 x325_v2_t2 teammin_t2 -1.0
 x325_v2_t2 slots_t2 -1.0
 x325_v2_t2 window_x325 1.0
 x325_v2_t2 bottleneck_x325 0.6786548274163482
 x326_v3_t2 obj 0.31038573874615977
 x326_v3_t2 one_v3 1.0
 x326_v3_t2 teammax_t2 1.0
 x326_v3_t2 teammin_t2 -1.0
 x326_v3_t2 slots_t2 -1.0
 x326_v3_t2 window_x326 1.0
 x326_v3_t2 bottleneck_x326 0.3443101731894109
 x327_v3_t2 obj 0.3104207887603782
 x327_v3_t2 one_v3 1.0
 x327_v3_t2 teammax_t2 1.0
 x327_v3_t2 teammin_t2 -1.0
 x327_v3_t2 slots_t2 -1.0
 x327_v3_t2 window_x327 1.0
 x327_v3_t2 bottleneck_x327 0.34437067336504684
 x328_v3_t2 obj 0.31066292279855007
 x328_v3_t2 one_v3 1.0
 x328_v3_t2 teammax_t2 1.0
 x328_v3_t2 teammin_t2 -1.0
 x328_v3_t2 slots_t2 -1.0
 x328_v3_t2 window_x328 1.0
 x328_v3_t2 bottleneck_x328 0.34840882338113466
 x329_v3_t2 obj 0.3106979728127685
 x329_v3_t2 one_v3 1.0
 x329_v3_t2 teammax_t2 1.0
 x329_v3_t2 teammin_t2 -1.0
 x329_v3_t2 slots_t2 -1.0
 x329_v3_t2 window_x329 1.0
 x329_v3_t2 bottleneck_x329 0.3484693235567706
 x330_v3_t2 obj 0.311224982519919
 x330_v3_t2 one_v3 1.0
 x330_v3_t2 teammax_t2 1.0
 x330_v3_t2 teammin_t2 -1.0
 x330_v3_t2 slots_t2 -1.0
 x330_v3_t2 window_x330 1.0
 x330_v3_t2 bottleneck_x330 0.35054945743356186
 x331_v4_t2 obj 0.44193312263294005
 x331_v4_t2 one_v4 1.0
 x331_v4_t2 teammax_t2 1.0
 x331_v4_t2 teammin_t2 -1.0
 x331_v4_t2 slots_t2 -1.0
 x331_v4_t2 window_x331 1.0
 x331_v4_t2 bottleneck_x331 0.4567715169438877
 x332_v4_t2 obj 0.44222916274331603
 x332_v4_t2 one_v4 1.0
 x332_v4_t2 teammax_t2 1.0
 x332_v4_t2 teammin_t2 -1.0
 x332_v4_t2 slots_t2 -1.0
 x332_v4_t2 window_x332 1.0
 x332_v4_t2 bottleneck_x332 0.4608251270236146
 x333_v4_t2 obj 0.44282945781988015
 x333_v4_t2 one_v4 1.0
 x333_v4_t2 teammax_t2 1.0
 x333_v4_t2 teammin_t2 -1.0
 x333_v4_t2 slots_t2 -1.0
 x333_v4_t2 window_x333 1.0
 x333_v4_t2 bottleneck_x333 0.4629422376249162
 x334_v4_t2 obj 0.4612100809688804
 x334_v4_t2 one_v4 1.0
 x334_v4_t2 teammax_t2 1.0
 x334_v4_t2 teammin_t2 -1.0
 x334_v4_t2 slots_t2 -1.0
 x334_v4_t2 window_x334 1.0
 x334_v4_t2 bottleneck_x334 0.47974445774730484
 x335_v4_t2 obj 0.446565725031867
 x335_v4_t2 one_v4 1.0
 x335_v4_t2 teammax_t2 1.0
 x335_v4_t2 teammin_t2 -1.0
 x335_v4_t2 slots_t2 -1.0
 x335_v4_t2 window_x335 1.0
 x335_v4_t2 bottleneck_x335 0.4497844610290388
 x336_v5_t2 obj 0.4172451517417319
 x336_v5_t2 one_v5 1.0
 x336_v5_t2 teammax_t2 1.0
 x336_v5_t2 teammin_t2 -1.0
 x336_v5_t2 slots_t2 -1.0
 x336_v5_t2 window_x336 1.0
 x336_v5_t2 bottleneck_x336 0.5599977618458585
 x337_v5_t2 obj 0.41751050476749574
 x337_v5_t2 one_v5 1.0
 x337_v5_t2 teammax_t2 1.0
 x337_v5_t2 teammin_t2 -1.0
 x337_v5_t2 slots_t2 -1.0
 x337_v5_t2 window_x337 1.0
 x337_v5_t2 bottleneck_x337 0.563880693606439
 x338_v5_t2 obj 0.4180485741349038
 x338_v5_t2 one_v5 1.0
 x338_v5_t2 teammax_t2 1.0
 x338_v5_t2 teammin_t2 -1.0
 x338_v5_t2 slots_t2 -1.0
 x338_v5_t2 window_x338 1.0
 x338_v5_t2 bottleneck_x338 0.5659086627087385
 x339_v5_t2 obj 0.4215372647218402
 x339_v5_t2 one_v5 1.0
 x339_v5_t2 teammax_t2 1.0
 x339_v5_t2 teammin_t2 -1.0
 x339_v5_t2 slots_t2 -1.0
 x339_v5_t2 window_x339 1.0
 x339_v5_t2 bottleneck_x339 0.5529318013371
 x340_v5_t2 obj 0.4215372647218402
 x340_v5_t2 one_v5 1.0
 x340_v5_t2 teammax_t2 1.0
 x340_v5_t2 teammin_t2 -1.0
 x340_v5_t2 slots_t2 -1.0
 x340_v5_t2 window_x340 1.0
 x340_v5_t2 bottleneck_x340 0.5529318013371
 x341_v6_t2 obj 0.20367262882235587
 x341_v6_t2 one_v6 1.0
 x341_v6_t2 teammax_t2 1.0
 x341_v6_t2 teammin_t2 -1.0
 x341_v6_t2 slots_t2 -1.0
 x341_v6_t2 window_x341 1.0
 x341_v6_t2 bottleneck_x341 0.247469982184083
 x342_v6_t2 obj 0.2062620159455421
 x342_v6_t2 one_v6 1.0
 x342_v6_t2 teammax_t2 1.0
 x342_v6_t2 teammin_t2 -1.0
 x342_v6_t2 slots_t2 -1.0
 x342_v6_t2 window_x342 1.0
 x342_v6_t2 bottleneck_x342 0.24622995915042503
 x343_v6_t2 obj 0.20400997685510996
 x343_v6_t2 one_v6 1.0
 x343_v6_t2 teammax_t2 1.0
 x343_v6_t2 teammin_t2 -1.0
 x343_v6_t2 slots_t2 -1.0
 x343_v6_t2 window_x343 1.0
 x343_v6_t2 bottleneck_x343 0.2519685006871945
 x344_v6_t2 obj 0.2065993639782962
 x344_v6_t2 one_v6 1.0
 x344_v6_t2 teammax_t2 1.0
 x344_v6_t2 teammin_t2 -1.0
 x344_v6_t2 slots_t2 -1.0
 x344_v6_t2 window_x344 1.0
 x344_v6_t2 bottleneck_x344 0.2507284776535365
 x345_v6_t2 obj 0.20469403403538067
 x345_v6_t2 one_v6 1.0
 x345_v6_t2 teammax_t2 1.0
 x345_v6_t2 teammin_t2 -1.0
 x345_v6_t2 slots_t2 -1.0
 x345_v6_t2 window_x345 1.0
 x345_v6_t2 bottleneck_x345 0.25431797708619996
 x346_v7_t2 obj 0.3735279526358036
 x346_v7_t2 one_v7 1.0
 x346_v7_t2 teammax_t2 1.0
 x346_v7_t2 teammin_t2 -1.0
 x346_v7_t2 slots_t2 -1.0
 x346_v7_t2 window_x346 1.0
 x346_v7_t2 bottleneck_x346 0.25765135737268063
 x347_v7_t2 obj 0.3735279526358036
 x347_v7_t2 one_v7 1.0
 x347_v7_t2 teammax_t2 1.0
 x347_v7_t2 teammin_t2 -1.0
 x347_v7_t2 slots_t2 -1.0
 x347_v7_t2 window_x347 1.0
 x347_v7_t2 bottleneck_x347 0.25765135737268063
 x348_v7_t2 obj 0.3735279526358036
 x348_v7_t2 one_v7 1.0
 x348_v7_t2 teammax_t2 1.0
 x348_v7_t2 teammin_t2 -1.0
 x348_v7_t2 slots_t2 -1.0
 x348_v7_t2 window_x348 1.0
 x348_v7_t2 bottleneck_x348 0.25765135737268063
 x349_v7_t2 obj 0.3735279526358036
 x349_v7_t2 one_v7 1.0
 x349_v7_t2 teammax_t2 1.0
 x349_v7_t2 teammin_t2 -1.0
 x349_v7_t2 slots_t2 -1.0
 x349_v7_t2 window_x349 1.0
 x349_v7_t2 bottleneck_x349 0.25765135737268063
 x350_v7_t2 obj 0.4468667861805422
 x350_v7_t2 one_v7 1.0
 x350_v7_t2 teammax_t2 1.0
 x350_v7_t2 teammin_t2 -1.0
 x350_v7_t2 slots_t2 -1.0
 x350_v7_t2 window_x350 1.0
 x350_v7_t2 bottleneck_x350 0.28199951052947736
 x351_v8_t2 obj 0.3655489089231729
 x351_v8_t2 one_v8 1.0
 x351_v8_t2 teammax_t2 1.0
 x351_v8_t2 teammin_t2 -1.0
 x351_v8_t2 slots_t2 -1.0
 x351_v8_t2 window_x351 1.0
 x351_v8_t2 bottleneck_x351 0.35004927940275365
 x352_v8_t2 obj 0.3658296695439813
 x352_v8_t2 one_v8 1.0
 x352_v8_t2 teammax_t2 1.0
 x352_v8_t2 teammin_t2 -1.0
 x352_v8_t2 slots_t2 -1.0
 x352_v8_t2 window_x352 1.0
 x352_v8_t2 bottleneck_x352 0.35401571507216384
 x353_v8_t2 obj 0.36634723754407633
 x353_v8_t2 one_v8 1.0
 x353_v8_t2 teammax_t2 1.0
 x353_v8_t2 teammin_t2 -1.0
 x353_v8_t2 slots_t2 -1.0
 x353_v8_t2 window_x353 1.0
 x353_v8_t2 bottleneck_x353 0.3558933777587756
 x354_v8_t2 obj 0.36844723584128114
 x354_v8_t2 one_v8 1.0
 x354_v8_t2 teammax_t2 1.0
 x354_v8_t2 teammin_t2 -1.0
 x354_v8_t2 slots_t2 -1.0
 x354_v8_t2 window_x354 1.0
 x354_v8_t2 bottleneck_x354 0.34368420228371005
 x355_v8_t2 obj 0.36844723584128114
 x355_v8_t2 one_v8 1.0
 x355_v8_t2 teammax_t2 1.0
 x355_v8_t2 teammin_t2 -1.0
 x355_v8_t2 slots_t2 -1.0
 x355_v8_t2 window_x355 1.0
 x355_v8_t2 bottleneck_x355 0.34368420228371005
 x356_v9_t2 obj 0.23588786621262298
 x356_v9_t2 one_v9 1.0
 x356_v9_t2 teammax_t2 1.0
 x356_v9_t2 teammin_t2 -1.0
 x356_v9_t2 slots_t2 -1.0
 x356_v9_t2 window_x356 1.0
 x356_v9_t2 bottleneck_x356 0.300671147680319
 x357_v9_t2 obj 0.23616156367315932
 x357_v9_t2 one_v9 1.0
 x357_v9_t2 teammax_t2 1.0
 x357_v9_t2 teammin_t2 -1.0
 x357_v9_t2 slots_t2 -1.0
 x357_v9_t2 window_x357 1.0
 x357_v9_t2 bottleneck_x357 0.30455407944089946
 x358_v9_t2 obj 0.2367165534609261
 x358_v9_t2 one_v9 1.0
 x358_v9_t2 teammax_t2 1.0
 x358_v9_t2 teammin_t2 -1.0
 x358_v9_t2 slots_t2 -1.0
 x358_v9_t2 window_x358 1.0
 x358_v9_t2 bottleneck_x358 0.30658204854319887
 x359_v9_t2 obj 0.2719136602111556
 x359_v9_t2 one_v9 1.0
 x359_v9_t2 teammax_t2 1.0
 x359_v9_t2 teammin_t2 -1.0
 x359_v9_t2 slots_t2 -1.0
 x359_v9_t2 window_x359 1.0
 x359_v9_t2 bottleneck_x359 0.32634692046977376
 x360_v9_t2 obj 0.2719136602111556
 x360_v9_t2 one_v9 1.0
 x360_v9_t2 teammax_t2 1.0
 x360_v9_t2 teammin_t2 -1.0
 x360_v9_t2 slots_t2 -1.0
 x360_v9_t2 window_x360 1.0
 x360_v9_t2 bottleneck_x360 0.32634692046977376
 x361_v10_t2 obj 0.6490100628886832
 x361_v10_t2 one_v10 1.0
 x361_v10_t2 teammax_t2 1.0
 x361_v10_t2 teammin_t2 -1.0
 x361_v10_t2 slots_t2 -1.0
 x361_v10_t2 window_x361 1.0
 x361_v10_t2 bottleneck_x361 0.8362693523272781
 x362_v10_t2 obj 0.6494206090794877
 x362_v10_t2 one_v10 1.0
 x362_v10_t2 teammax_t2 1.0
 x362_v10_t2 teammin_t2 -1.0
 x362_v10_t2 slots_t2 -1.0
 x362_v10_t2 window_x362 1.0
 x362_v10_t2 bottleneck_x362 0.8423165411347395
 x363_v10_t2 obj 0.6502530937611379
 x363_v10_t2 one_v10 1.0
 x363_v10_t2 teammax_t2 1.0
 x363_v10_t2 teammin_t2 -1.0
 x363_v10_t2 slots_t2 -1.0
 x363_v10_t2 window_x363 1.0
 x363_v10_t2 bottleneck_x363 0.8454748536711075
 x364_v10_t2 obj 0.6508797564886806
 x364_v10_t2 one_v10 1.0
 x364_v10_t2 teammax_t2 1.0
 x364_v10_t2 teammin_t2 -1.0
 x364_v10_t2 slots_t2 -1.0
 x364_v10_t2 window_x364 1.0
 x364_v10_t2 bottleneck_x364 0.9939528111925385
 x365_v10_t2 obj 0.651290302679485
 x365_v10_t2 one_v10 1.0
 x365_v10_t2 teammax_t2 1.0
 x365_v10_t2 teammin_t2 -1.0
 x365_v10_t2 slots_t2 -1.0
 x365_v10_t2 window_x365 1.0
 x365_v10_t2 bottleneck_x365 1.0
 x366_v11_t2 obj 0.6075747579966931
 x366_v11_t2 one_v11 1.0
 x366_v11_t2 teammax_t2 1.0
 x366_v11_t2 teammin_t2 -1.0
 x366_v11_t2 slots_t2 -1.0
 x366_v11_t2 window_x366 1.0
 x366_v11_t2 bottleneck_x366 0.6479243382003452
 x367_v11_t2 obj 0.6079257087727035
 x367_v11_t2 one_v11 1.0
 x367_v11_t2 teammax_t2 1.0
 x367_v11_t2 teammin_t2 -1.0
 x367_v11_t2 slots_t2 -1.0
 x367_v11_t2 window_x367 1.0
 x367_v11_t2 bottleneck_x367 0.652778002901071
 x368_v11_t2 obj 0.6086373489037917
 x368_v11_t2 one_v11 1.0
 x368_v11_t2 teammax_t2 1.0
 x368_v11_t2 teammin_t2 -1.0
 x368_v11_t2 slots_t2 -1.0
 x368_v11_t2 window_x368 1.0
 x368_v11_t2 bottleneck_x368 0.6553129642789454
 x369_v11_t2 obj 0.6075747579966931
 x369_v11_t2 one_v11 1.0
 x369_v11_t2 teammax_t2 1.0
 x369_v11_t2 teammin_t2 -1.0
 x369_v11_t2 slots_t2 -1.0
 x369_v11_t2 window_x369 1.0
 x369_v11_t2 bottleneck_x369 0.6479243382003452
 x370_v11_t2 obj 0.6079257087727035
 x370_v11_t2 one_v11 1.0
 x370_v11_t2 teammax_t2 1.0
 x370_v11_t2 teammin_t2 -1.0
 x370_v11_t2 slots_t2 -1.0
 x370_v11_t2 window_x370 1.0
 x370_v11_t2 bottleneck_x370 0.652778002901071
 y0 obj -2.5
 y0 teammax_t0 -12.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -12.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -5.0
 y2 teammax_t2 -12.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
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
 z_t0_7 obj -0.14285714285714285
 z_t0_7 slots_t0 1.0
 z_t0_8 obj -0.125
 z_t0_8 slots_t0 1.0
 z_t0_9 obj -0.1111111111111111
 z_t0_9 slots_t0 1.0
 z_t0_10 obj -0.1
 z_t0_10 slots_t0 1.0
 z_t0_11 obj -0.09090909090909091
 z_t0_11 slots_t0 1.0
 z_t0_12 obj -0.08333333333333333
 z_t0_12 slots_t0 1.0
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
 tot_t0_0 window_x191 -1.0
 tot_t0_0 window_x192 -1.0
 tot_t0_0 window_x193 -1.0
 tot_t0_0 window_x194 -1.0
 tot_t0_0 window_x195 -1.0
 tot_t0_0 window_x196 -1.0
 tot_t0_0 window_x197 -1.0
 tot_t0_0 window_x198 -1.0
 tot_t0_0 window_x199 -1.0
 tot_t0_0 window_x200 -1.0
 tot_t0_0 window_x201 -1.0
 tot_t0_0 window_x202 -1.0
 tot_t0_0 window_x203 -1.0
 tot_t0_0 window_x204 -1.0
 tot_t0_0 window_x205 -1.0
 tot_t0_0 window_x206 -1.0
 tot_t0_0 window_x207 -1.0
 tot_t0_0 window_x208 -1.0
 tot_t0_0 window_x209 -1.0
 tot_t0_0 window_x210 -1.0
 tot_t0_0 window_x211 -1.0
 tot_t0_0 window_x212 -1.0
 tot_t0_0 window_x213 -1.0
 tot_t0_0 window_x214 -1.0
 tot_t0_0 window_x215 -1.0
 tot_t0_0 window_x216 -1.0
 tot_t0_0 window_x217 -1.0
 tot_t0_0 window_x218 -1.0
 tot_t0_0 window_x219 -1.0
 tot_t0_0 window_x220 -1.0
 tot_t0_0 window_x221 -1.0
 tot_t0_0 window_x222 -1.0
 tot_t0_0 window_x223 -1.0
 tot_t0_0 window_x224 -1.0
 tot_t0_0 window_x225 -1.0
 tot_t0_0 window_x226 -1.0
 tot_t0_0 window_x227 -1.0
 tot_t0_0 window_x228 -1.0
 tot_t0_0 window_x229 -1.0
 tot_t0_0 window_x230 -1.0
 tot_t0_0 window_x231 -1.0
 tot_t0_0 window_x232 -1.0
 tot_t0_0 window_x233 -1.0
 tot_t0_0 window_x234 -1.0
 tot_t0_0 window_x235 -1.0
 tot_t0_0 window_x236 -1.0
 tot_t0_0 window_x237 -1.0
 tot_t0_0 window_x238 -1.0
 tot_t0_0 window_x239 -1.0
 tot_t0_0 window_x240 -1.0
 tot_t0_0 window_x241 -1.0
 tot_t0_0 window_x242 -1.0
 tot_t0_0 window_x243 -1.0
 tot_t0_0 window_x244 -1.0
 tot_t0_0 window_x245 -1.0
 tot_t0_0 window_x246 -1.0
 tot_t0_0 window_x247 -1.0
 tot_t0_0 window_x248 -1.0
 tot_t0_0 window_x249 -1.0
 tot_t0_0 window_x250 -1.0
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
 z_t1_7 obj -0.14285714285714285
 z_t1_7 slots_t1 1.0
 z_t1_8 obj -0.125
 z_t1_8 slots_t1 1.0
 z_t1_9 obj -0.1111111111111111
 z_t1_9 slots_t1 1.0
 z_t1_10 obj -0.1
 z_t1_10 slots_t1 1.0
 z_t1_11 obj -0.09090909090909091
 z_t1_11 slots_t1 1.0
 z_t1_12 obj -0.08333333333333333
 z_t1_12 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
 tot_t1_0 window_x60 -1.0
 tot_t1_0 window_x61 -1.0
 tot_t1_0 window_x62 -1.0
 tot_t1_0 window_x63 -1.0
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
 tot_t1_0 window_x123 -1.0
 tot_t1_0 window_x251 -1.0
 tot_t1_0 window_x252 -1.0
 tot_t1_0 window_x253 -1.0
 tot_t1_0 window_x254 -1.0
 tot_t1_0 window_x255 -1.0
 tot_t1_0 window_x256 -1.0
 tot_t1_0 window_x257 -1.0
 tot_t1_0 window_x258 -1.0
 tot_t1_0 window_x259 -1.0
 tot_t1_0 window_x260 -1.0
 tot_t1_0 window_x261 -1.0
 tot_t1_0 window_x262 -1.0
 tot_t1_0 window_x263 -1.0
 tot_t1_0 window_x264 -1.0
 tot_t1_0 window_x265 -1.0
 tot_t1_0 window_x266 -1.0
 tot_t1_0 window_x267 -1.0
 tot_t1_0 window_x268 -1.0
 tot_t1_0 window_x269 -1.0
 tot_t1_0 window_x270 -1.0
 tot_t1_0 window_x271 -1.0
 tot_t1_0 window_x272 -1.0
 tot_t1_0 window_x273 -1.0
 tot_t1_0 window_x274 -1.0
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
 tot_t1_0 window_x305 -1.0
 tot_t1_0 window_x306 -1.0
 tot_t1_0 window_x307 -1.0
 tot_t1_0 window_x308 -1.0
 tot_t1_0 window_x309 -1.0
 tot_t1_0 window_x310 -1.0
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
 z_t2_7 obj -0.14285714285714285
 z_t2_7 slots_t2 1.0
 z_t2_8 obj -0.125
 z_t2_8 slots_t2 1.0
 z_t2_9 obj -0.1111111111111111
 z_t2_9 slots_t2 1.0
 z_t2_10 obj -0.1
 z_t2_10 slots_t2 1.0
 z_t2_11 obj -0.09090909090909091
 z_t2_11 slots_t2 1.0
 z_t2_12 obj -0.08333333333333333
 z_t2_12 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t2_0 window_x183 -1.0
 tot_t2_0 window_x184 -1.0
 tot_t2_0 window_x185 -1.0
 tot_t2_0 window_x186 -1.0
 tot_t2_0 window_x187 -1.0
 tot_t2_0 window_x188 -1.0
 tot_t2_0 window_x189 -1.0
 tot_t2_0 window_x190 -1.0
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
 tot_t2_0 window_x335 -1.0
 tot_t2_0 window_x336 -1.0
 tot_t2_0 window_x337 -1.0
 tot_t2_0 window_x338 -1.0
 tot_t2_0 window_x339 -1.0
 tot_t2_0 window_x340 -1.0
 tot_t2_0 window_x341 -1.0
 tot_t2_0 window_x342 -1.0
 tot_t2_0 window_x343 -1.0
 tot_t2_0 window_x344 -1.0
 tot_t2_0 window_x345 -1.0
 tot_t2_0 window_x346 -1.0
 tot_t2_0 window_x347 -1.0
 tot_t2_0 window_x348 -1.0
 tot_t2_0 window_x349 -1.0
 tot_t2_0 window_x350 -1.0
 tot_t2_0 window_x351 -1.0
 tot_t2_0 window_x352 -1.0
 tot_t2_0 window_x353 -1.0
 tot_t2_0 window_x354 -1.0
 tot_t2_0 window_x355 -1.0
 tot_t2_0 window_x356 -1.0
 tot_t2_0 window_x357 -1.0
 tot_t2_0 window_x358 -1.0
 tot_t2_0 window_x359 -1.0
 tot_t2_0 window_x360 -1.0
 tot_t2_0 window_x361 -1.0
 tot_t2_0 window_x362 -1.0
 tot_t2_0 window_x363 -1.0
 tot_t2_0 window_x364 -1.0
 tot_t2_0 window_x365 -1.0
 tot_t2_0 window_x366 -1.0
 tot_t2_0 window_x367 -1.0
 tot_t2_0 window_x368 -1.0
 tot_t2_0 window_x369 -1.0
 tot_t2_0 window_x370 -1.0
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
 bottleneck bottleneck_x365 -1.0
 bottleneck bottleneck_x366 -1.0
 bottleneck bottleneck_x367 -1.0
 bottleneck bottleneck_x368 -1.0
 bottleneck bottleneck_x369 -1.0
 bottleneck bottleneck_x370 -1.0
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
 rhs one_v5 1.0
 rhs one_v6 1.0
 rhs one_v7 1.0
 rhs one_v8 1.0
 rhs one_v9 1.0
 rhs one_v10 1.0
 rhs one_v11 1.0
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v1_t0
 BV bnd x2_v1_t0
 BV bnd x3_v1_t0
 BV bnd x4_v1_t0
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v2_t0
 BV bnd x8_v2_t0
 BV bnd x9_v2_t0
 BV bnd x10_v2_t0
 BV bnd x11_v2_t0
 BV bnd x12_v2_t0
 BV bnd x13_v3_t0
 BV bnd x14_v3_t0
 BV bnd x15_v3_t0
 BV bnd x16_v3_t0
 BV bnd x17_v3_t0
 BV bnd x18_v3_t0
 BV bnd x19_v4_t0
 BV bnd x20_v4_t0
 BV bnd x21_v4_t0
 BV bnd x22_v4_t0
 BV bnd x23_v4_t0
 BV bnd x24_v5_t0
 BV bnd x25_v5_t0
 BV bnd x26_v5_t0
 BV bnd x27_v5_t0
 BV bnd x28_v6_t0
 BV bnd x29_v6_t0
 BV bnd x30_v6_t0
 BV bnd x31_v7_t0
 BV bnd x32_v7_t0
 BV bnd x33_v7_t0
 BV bnd x34_v7_t0
 BV bnd x35_v7_t0
 BV bnd x36_v7_t0
 BV bnd x37_v7_t0
 BV bnd x38_v8_t0
 BV bnd x39_v8_t0
 BV bnd x40_v8_t0
 BV bnd x41_v8_t0
 BV bnd x42_v8_t0
 BV bnd x43_v8_t0
 BV bnd x44_v9_t0
 BV bnd x45_v9_t0
 BV bnd x46_v9_t0
 BV bnd x47_v9_t0
 BV bnd x48_v9_t0
 BV bnd x49_v9_t0
 BV bnd x50_v10_t0
 BV bnd x51_v10_t0
 BV bnd x52_v10_t0
 BV bnd x53_v10_t0
 BV bnd x54_v10_t0
 BV bnd x55_v11_t0
 BV bnd x56_v11_t0
 BV bnd x57_v11_t0
 BV bnd x58_v11_t0
 BV bnd x59_v11_t0
 BV bnd x60_v0_t1
 BV bnd x61_v0_t1
 BV bnd x62_v1_t1
 BV bnd x63_v1_t1
 BV bnd x64_v1_t1
 BV bnd x65_v1_t1
 BV bnd x66_v1_t1
 BV bnd x67_v1_t1
 BV bnd x68_v2_t1
 BV bnd x69_v2_t1
 BV bnd x70_v2_t1
 BV bnd x71_v2_t1
 BV bnd x72_v2_t1
 BV bnd x73_v2_t1
 BV bnd x74_v3_t1
 BV bnd x75_v3_t1
 BV bnd x76_v3_t1
 BV bnd x77_v3_t1
 BV bnd x78_v3_t1
 BV bnd x79_v3_t1
 BV bnd x80_v4_t1
 BV bnd x81_v4_t1
 BV bnd x82_v4_t1
 BV bnd x83_v4_t1
 BV bnd x84_v4_t1
 BV bnd x85_v5_t1
 BV bnd x86_v5_t1
 BV bnd x87_v5_t1
 BV bnd x88_v5_t1
 BV bnd x89_v6_t1
 BV bnd x90_v6_t1
 BV bnd x91_v6_t1
 BV bnd x92_v7_t1
 BV bnd x93_v7_t1
 BV bnd x94_v7_t1
 BV bnd x95_v7_t1
 BV bnd x96_v7_t1
 BV bnd x97_v7_t1
 BV bnd x98_v7_t1
 BV bnd x99_v8_t1
 BV bnd x100_v8_t1
 BV bnd x101_v8_t1
 BV bnd x102_v8_t1
 BV bnd x103_v8_t1
 BV bnd x104_v8_t1
 BV bnd x105_v9_t1
 BV bnd x106_v9_t1
 BV bnd x107_v9_t1
 BV bnd x108_v9_t1
 BV bnd x109_v9_t1
 BV bnd x110_v9_t1
 BV bnd x111_v9_t1
 BV bnd x112_v10_t1
 BV bnd x113_v10_t1
 BV bnd x114_v10_t1
 BV bnd x115_v10_t1
 BV bnd x116_v10_t1
 BV bnd x117_v11_t1
 BV bnd x118_v11_t1
 BV bnd x119_v11_t1
 BV bnd x120_v11_t1
 BV bnd x121_v11_t1
 BV bnd x122_v11_t1
 BV bnd x123_v11_t1
 BV bnd x124_v0_t2
 BV bnd x125_v0_t2
 BV bnd x126_v1_t2
 BV bnd x127_v1_t2
 BV bnd x128_v1_t2
 BV bnd x129_v1_t2
 BV bnd x130_v1_t2
 BV bnd x131_v1_t2
 BV bnd x132_v1_t2
 BV bnd x133_v2_t2
 BV bnd x134_v2_t2
 BV bnd x135_v2_t2
 BV bnd x136_v2_t2
 BV bnd x137_v2_t2
 BV bnd x138_v2_t2
 BV bnd x139_v2_t2
 BV bnd x140_v3_t2
 BV bnd x141_v3_t2
 BV bnd x142_v3_t2
 BV bnd x143_v3_t2
 BV bnd x144_v3_t2
 BV bnd x145_v4_t2
 BV bnd x146_v4_t2
 BV bnd x147_v4_t2
 BV bnd x148_v4_t2
 BV bnd x149_v4_t2
 BV bnd x150_v4_t2
 BV bnd x151_v4_t2
 BV bnd x152_v5_t2
 BV bnd x153_v5_t2
 BV bnd x154_v5_t2
 BV bnd x155_v5_t2
 BV bnd x156_v5_t2
 BV bnd x157_v6_t2
 BV bnd x158_v6_t2
 BV bnd x159_v6_t2
 BV bnd x160_v7_t2
 BV bnd x161_v7_t2
 BV bnd x162_v7_t2
 BV bnd x163_v7_t2
 BV bnd x164_v7_t2
 BV bnd x165_v7_t2
 BV bnd x166_v8_t2
 BV bnd x167_v8_t2
 BV bnd x168_v8_t2
 BV bnd x169_v8_t2
 BV bnd x170_v8_t2
 BV bnd x171_v8_t2
 BV bnd x172_v8_t2
 BV bnd x173_v9_t2
 BV bnd x174_v9_t2
 BV bnd x175_v9_t2
 BV bnd x176_v9_t2
 BV bnd x177_v9_t2
 BV bnd x178_v9_t2
 BV bnd x179_v10_t2
 BV bnd x180_v10_t2
 BV bnd x181_v10_t2
 BV bnd x182_v10_t2
 BV bnd x183_v10_t2
 BV bnd x184_v10_t2
 BV bnd x185_v11_t2
 BV bnd x186_v11_t2
 BV bnd x187_v11_t2
 BV bnd x188_v11_t2
 BV bnd x189_v11_t2
 BV bnd x190_v11_t2
 BV bnd x191_v0_t0
 BV bnd x192_v0_t0
 BV bnd x193_v0_t0
 BV bnd x194_v0_t0
 BV bnd x195_v0_t0
 BV bnd x196_v1_t0
 BV bnd x197_v1_t0
 BV bnd x198_v1_t0
 BV bnd x199_v1_t0
 BV bnd x200_v1_t0
 BV bnd x201_v2_t0
 BV bnd x202_v2_t0
 BV bnd x203_v2_t0
 BV bnd x204_v2_t0
 BV bnd x205_v2_t0
 BV bnd x206_v3_t0
 BV bnd x207_v3_t0
 BV bnd x208_v3_t0
 BV bnd x209_v3_t0
 BV bnd x210_v3_t0
 BV bnd x211_v4_t0
 BV bnd x212_v4_t0
 BV bnd x213_v4_t0
 BV bnd x214_v4_t0
 BV bnd x215_v4_t0
 BV bnd x216_v5_t0
 BV bnd x217_v5_t0
 BV bnd x218_v5_t0
 BV bnd x219_v5_t0
 BV bnd x220_v5_t0
 BV bnd x221_v6_t0
 BV bnd x222_v6_t0
 BV bnd x223_v6_t0
 BV bnd x224_v6_t0
 BV bnd x225_v6_t0
 BV bnd x226_v7_t0
 BV bnd x227_v7_t0
 BV bnd x228_v7_t0
 BV bnd x229_v7_t0
 BV bnd x230_v7_t0
 BV bnd x231_v8_t0
 BV bnd x232_v8_t0
 BV bnd x233_v8_t0
 BV bnd x234_v8_t0
 BV bnd x235_v8_t0
 BV bnd x236_v9_t0
 BV bnd x237_v9_t0
 BV bnd x238_v9_t0
 BV bnd x239_v9_t0
 BV bnd x240_v9_t0
 BV bnd x241_v10_t0
 BV bnd x242_v10_t0
 BV bnd x243_v10_t0
 BV bnd x244_v10_t0
 BV bnd x245_v10_t0
 BV bnd x246_v11_t0
 BV bnd x247_v11_t0
 BV bnd x248_v11_t0
 BV bnd x249_v11_t0
 BV bnd x250_v11_t0
 BV bnd x251_v0_t1
 BV bnd x252_v0_t1
 BV bnd x253_v0_t1
 BV bnd x254_v0_t1
 BV bnd x255_v0_t1
 BV bnd x256_v1_t1
 BV bnd x257_v1_t1
 BV bnd x258_v1_t1
 BV bnd x259_v1_t1
 BV bnd x260_v1_t1
 BV bnd x261_v2_t1
 BV bnd x262_v2_t1
 BV bnd x263_v2_t1
 BV bnd x264_v2_t1
 BV bnd x265_v2_t1
 BV bnd x266_v3_t1
 BV bnd x267_v3_t1
 BV bnd x268_v3_t1
 BV bnd x269_v3_t1
 BV bnd x270_v3_t1
 BV bnd x271_v4_t1
 BV bnd x272_v4_t1
 BV bnd x273_v4_t1
 BV bnd x274_v4_t1
 BV bnd x275_v4_t1
 BV bnd x276_v5_t1
 BV bnd x277_v5_t1
 BV bnd x278_v5_t1
 BV bnd x279_v5_t1
 BV bnd x280_v5_t1
 BV bnd x281_v6_t1
 BV bnd x282_v6_t1
 BV bnd x283_v6_t1
 BV bnd x284_v6_t1
 BV bnd x285_v6_t1
 BV bnd x286_v7_t1
 BV bnd x287_v7_t1
 BV bnd x288_v7_t1
 BV bnd x289_v7_t1
 BV bnd x290_v7_t1
 BV bnd x291_v8_t1
 BV bnd x292_v8_t1
 BV bnd x293_v8_t1
 BV bnd x294_v8_t1
 BV bnd x295_v8_t1
 BV bnd x296_v9_t1
 BV bnd x297_v9_t1
 BV bnd x298_v9_t1
 BV bnd x299_v9_t1
 BV bnd x300_v9_t1
 BV bnd x301_v10_t1
 BV bnd x302_v10_t1
 BV bnd x303_v10_t1
 BV bnd x304_v10_t1
 BV bnd x305_v10_t1
 BV bnd x306_v11_t1
 BV bnd x307_v11_t1
 BV bnd x308_v11_t1
 BV bnd x309_v11_t1
 BV bnd x310_v11_t1
 BV bnd x311_v0_t2
 BV bnd x312_v0_t2
 BV bnd x313_v0_t2
 BV bnd x314_v0_t2
 BV bnd x315_v0_t2
 BV bnd x316_v1_t2
 BV bnd x317_v1_t2
 BV bnd x318_v1_t2
 BV bnd x319_v1_t2
 BV bnd x320_v1_t2
 BV bnd x321_v2_t2
 BV bnd x322_v2_t2
 BV bnd x323_v2_t2
 BV bnd x324_v2_t2
 BV bnd x325_v2_t2
 BV bnd x326_v3_t2
 BV bnd x327_v3_t2
 BV bnd x328_v3_t2
 BV bnd x329_v3_t2
 BV bnd x330_v3_t2
 BV bnd x331_v4_t2
 BV bnd x332_v4_t2
 BV bnd x333_v4_t2
 BV bnd x334_v4_t2
 BV bnd x335_v4_t2
 BV bnd x336_v5_t2
 BV bnd x337_v5_t2
 BV bnd x338_v5_t2
 BV bnd x339_v5_t2
 BV bnd x340_v5_t2
 BV bnd x341_v6_t2
 BV bnd x342_v6_t2
 BV bnd x343_v6_t2
 BV bnd x344_v6_t2
 BV bnd x345_v6_t2
 BV bnd x346_v7_t2
 BV bnd x347_v7_t2
 BV bnd x348_v7_t2
 BV bnd x349_v7_t2
 BV bnd x350_v7_t2
 BV bnd x351_v8_t2
 BV bnd x352_v8_t2
 BV bnd x353_v8_t2
 BV bnd x354_v8_t2
 BV bnd x355_v8_t2
 BV bnd x356_v9_t2
 BV bnd x357_v9_t2
 BV bnd x358_v9_t2
 BV bnd x359_v9_t2
 BV bnd x360_v9_t2
 BV bnd x361_v10_t2
 BV bnd x362_v10_t2
 BV bnd x363_v10_t2
 BV bnd x364_v10_t2
 BV bnd x365_v10_t2
 BV bnd x366_v11_t2
 BV bnd x367_v11_t2
 BV bnd x368_v11_t2
 BV bnd x369_v11_t2
 BV bnd x370_v11_t2
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 LO bnd y2 1.0
 UP bnd y2 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 UP bnd z_t0_4 1.0
 UP bnd z_t0_5 1.0
 UP bnd z_t0_6 1.0
 UP bnd z_t0_7 1.0
 UP bnd z_t0_8 1.0
 UP bnd z_t0_9 1.0
 UP bnd z_t0_10 1.0
 UP bnd z_t0_11 1.0
 UP bnd z_t0_12 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 UP bnd z_t1_5 1.0
 UP bnd z_t1_6 1.0
 UP bnd z_t1_7 1.0
 UP bnd z_t1_8 1.0
 UP bnd z_t1_9 1.0
 UP bnd z_t1_10 1.0
 UP bnd z_t1_11 1.0
 UP bnd z_t1_12 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 UP bnd z_t2_5 1.0
 UP bnd z_t2_6 1.0
 UP bnd z_t2_7 1.0
 UP bnd z_t2_8 1.0
 UP bnd z_t2_9 1.0
 UP bnd z_t2_10 1.0
 UP bnd z_t2_11 1.0
 UP bnd z_t2_12 1.0
 BV bnd tot_t2_0
ENDATA
