NAME mixed-9-minmax-length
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
 L window_x64
 L window_x65
 L window_x66
 L window_x67
 L window_x68
 L window_x69
 L window_x70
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x311
 L window_x312
 L window_x313
 L window_x314
 L window_x315
 L window_x316
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.22652885314447044
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.9017988550065269
 x1_v0_t0 obj 0.22940539191621673
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.865037194341046
 x2_v0_t0 obj 0.2155474745949954
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.9339341453427285
 x3_v0_t0 obj 0.22395492937142544
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.8941654121081329
 x4_v0_t0 obj 0.2565461747070688
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.910304979039943
 x5_v0_t0 obj 0.21502662109112525
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.9713613645938548
 x6_v1_t0 obj 0.25206590618047353
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.5085829176693755
 x7_v1_t0 obj 0.2783158069545092
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.5038334752079071
 x8_v1_t0 obj 0.2520103892311325
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.5084853316640008
 x9_v1_t0 obj 0.20269696525206726
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.5179577725764984
 x10_v1_t0 obj 0.6579191563866472
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.6549909658942296
 x11_v1_t0 obj 0.14472353058335835
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.9219589757478911
 x12_v1_t0 obj 0.2259495324077633
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.5133770568724612
 x13_v1_t0 obj 0.24959015783788174
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.5089891664205468
 x14_v2_t0 obj 0.15127191151178657
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.3893087229329883
 x15_v2_t0 obj 0.18013244745945547
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.47897774091396184
 x16_v2_t0 obj 0.2428307904855516
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.4166147195071715
 x17_v2_t0 obj 0.15984743719012687
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.4100390619614607
 x18_v2_t0 obj 0.14597651517725072
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.395580201065705
 x19_v2_t0 obj 0.15176264284281804
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.42535788528761603
 x20_v2_t0 obj 0.15963792013331962
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.6096512580382198
 x21_v3_t0 obj 0.16781367730974567
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x21_v3_t0 bottleneck_x21 0.6264897062811821
 x22_v3_t0 obj 0.19485773298182102
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.7111114129972084
 x23_v3_t0 obj 0.19579580645848485
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.7069777055607116
 x24_v3_t0 obj 0.16633434349737933
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.63130133914301
 x25_v3_t0 obj 0.1687805131071407
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.6374536206780121
 x26_v3_t0 obj 0.17705210351492748
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.6506812441086244
 x27_v3_t0 obj 0.17135227287670649
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.6812755178674947
 x28_v3_t0 obj 0.17960237434577997
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.7246432417001424
 x29_v3_t0 obj 0.17618399594205586
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.892477829359988
 x30_v4_t0 obj 0.152320329649565
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.36475766962123496
 x31_v4_t0 obj 0.17813810134296976
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.38992960030230833
 x32_v4_t0 obj 0.1632527895640208
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.37456645980219383
 x33_v4_t0 obj 0.15436914656768883
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.3839843812464288
 x34_v4_t0 obj 0.17115453370430234
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.42777875914448027
 x35_v4_t0 obj 0.22137373927432072
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.4243953109552565
 x36_v5_t0 obj 0.36934993231947083
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x36_v5_t0 bottleneck_x36 0.4012914701919817
 x37_v5_t0 obj 0.3653597397608034
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x37_v5_t0 bottleneck_x37 0.40195467177844135
 x38_v5_t0 obj 0.21297419051819963
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x38_v5_t0 bottleneck_x38 0.4264705103925436
 x39_v5_t0 obj 0.3845285599153464
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x39_v5_t0 bottleneck_x39 0.39950262239961787
 x40_v5_t0 obj 1.0
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.5833810386863917
 x41_v5_t0 obj 0.3973087961940981
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x41_v5_t0 bottleneck_x41 0.39870280140851433
 x42_v5_t0 obj 0.3767534660000041
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x42_v5_t0 bottleneck_x42 0.4007377135514536
 x43_v5_t0 obj 0.36265501349564644
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x43_v5_t0 bottleneck_x43 0.4022323782729002
 x44_v6_t0 obj 0.13139677902737515
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x44_v6_t0 bottleneck_x44 0.5835105347003342
 x45_v6_t0 obj 0.1256030950733555
 x45_v6_t0 one_v6 1.0
 x45_v6_t0 teammax_t0 1.0
 x45_v6_t0 teammin_t0 -1.0
 x45_v6_t0 slots_t0 -1.0
 x45_v6_t0 window_x45 1.0
 x45_v6_t0 bottleneck_x45 0.6888713971947725
 x46_v6_t0 obj 0.12586393653459896
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x46_v6_t0 bottleneck_x46 0.6747132291438868
 x47_v6_t0 obj 0.12925322568678863
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x47_v6_t0 bottleneck_x47 0.598504853382636
 x48_v6_t0 obj 0.13751723399674298
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x48_v6_t0 bottleneck_x48 0.5975289488464186
 x49_v6_t0 obj 0.13598091915632313
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x49_v6_t0 bottleneck_x49 0.6290081724022476
 x50_v6_t0 obj 0.13946396003049907
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x50_v6_t0 bottleneck_x50 0.6804847606160158
 x51_v6_t0 obj 0.1471043927982473
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x51_v6_t0 bottleneck_x51 0.8154156285270285
 x52_v7_t0 obj 0.11734914123143919
 x52_v7_t0 one_v7 1.0
 x52_v7_t0 teammax_t0 1.0
 x52_v7_t0 teammin_t0 -1.0
 x52_v7_t0 slots_t0 -1.0
 x52_v7_t0 window_x52 1.0
 x52_v7_t0 bottleneck_x52 0.5388547557403626
 x53_v7_t0 obj 0.11801335353205235
 x53_v7_t0 one_v7 1.0
 x53_v7_t0 teammax_t0 1.0
 x53_v7_t0 teammin_t0 -1.0
 x53_v7_t0 slots_t0 -1.0
 x53_v7_t0 window_x53 1.0
 x53_v7_t0 bottleneck_x53 0.5970375941003119
 x54_v7_t0 obj 0.11779732341760799
 x54_v7_t0 one_v7 1.0
 x54_v7_t0 teammax_t0 1.0
 x54_v7_t0 teammin_t0 -1.0
 x54_v7_t0 slots_t0 -1.0
 x54_v7_t0 window_x54 1.0
 x54_v7_t0 bottleneck_x54 0.5689593315906684
 x55_v7_t0 obj 0.13876515050388272
 x55_v7_t0 one_v7 1.0
 x55_v7_t0 teammax_t0 1.0
 x55_v7_t0 teammin_t0 -1.0
 x55_v7_t0 slots_t0 -1.0
 x55_v7_t0 window_x55 1.0
 x55_v7_t0 bottleneck_x55 0.5327719568074695
 x56_v7_t0 obj 0.11758396320504849
 x56_v7_t0 one_v7 1.0
 x56_v7_t0 teammax_t0 1.0
 x56_v7_t0 teammin_t0 -1.0
 x56_v7_t0 slots_t0 -1.0
 x56_v7_t0 window_x56 1.0
 x56_v7_t0 bottleneck_x56 0.5663041805113743
 x57_v7_t0 obj 0.12124295631888485
 x57_v7_t0 one_v7 1.0
 x57_v7_t0 teammax_t0 1.0
 x57_v7_t0 teammin_t0 -1.0
 x57_v7_t0 slots_t0 -1.0
 x57_v7_t0 window_x57 1.0
 x57_v7_t0 bottleneck_x57 0.5631282366872332
 x58_v7_t0 obj 0.1246191729414721
 x58_v7_t0 one_v7 1.0
 x58_v7_t0 teammax_t0 1.0
 x58_v7_t0 teammin_t0 -1.0
 x58_v7_t0 slots_t0 -1.0
 x58_v7_t0 window_x58 1.0
 x58_v7_t0 bottleneck_x58 0.62828209018055
 x59_v8_t0 obj 0.13980320786299955
 x59_v8_t0 one_v8 1.0
 x59_v8_t0 teammax_t0 1.0
 x59_v8_t0 teammin_t0 -1.0
 x59_v8_t0 slots_t0 -1.0
 x59_v8_t0 window_x59 1.0
 x59_v8_t0 bottleneck_x59 0.4222150582904326
 x60_v8_t0 obj 0.14138279893425618
 x60_v8_t0 one_v8 1.0
 x60_v8_t0 teammax_t0 1.0
 x60_v8_t0 teammin_t0 -1.0
 x60_v8_t0 slots_t0 -1.0
 x60_v8_t0 window_x60 1.0
 x60_v8_t0 bottleneck_x60 0.6375123993506715
 x61_v8_t0 obj 0.1331073626156609
 x61_v8_t0 one_v8 1.0
 x61_v8_t0 teammax_t0 1.0
 x61_v8_t0 teammin_t0 -1.0
 x61_v8_t0 slots_t0 -1.0
 x61_v8_t0 window_x61 1.0
 x61_v8_t0 bottleneck_x61 0.4614083130848105
 x62_v8_t0 obj 0.13466599592190046
 x62_v8_t0 one_v8 1.0
 x62_v8_t0 teammax_t0 1.0
 x62_v8_t0 teammin_t0 -1.0
 x62_v8_t0 slots_t0 -1.0
 x62_v8_t0 window_x62 1.0
 x62_v8_t0 bottleneck_x62 0.4397647950703138
 x63_v8_t0 obj 0.14984353394969566
 x63_v8_t0 one_v8 1.0
 x63_v8_t0 teammax_t0 1.0
 x63_v8_t0 teammin_t0 -1.0
 x63_v8_t0 slots_t0 -1.0
 x63_v8_t0 window_x63 1.0
 x63_v8_t0 bottleneck_x63 0.43223223414942197
 x64_v8_t0 obj 0.17892989256819986
 x64_v8_t0 one_v8 1.0
 x64_v8_t0 teammax_t0 1.0
 x64_v8_t0 teammin_t0 -1.0
 x64_v8_t0 slots_t0 -1.0
 x64_v8_t0 window_x64 1.0
 x64_v8_t0 bottleneck_x64 0.47077452329973984
 x65_v8_t0 obj 0.13749088350758
 x65_v8_t0 one_v8 1.0
 x65_v8_t0 teammax_t0 1.0
 x65_v8_t0 teammin_t0 -1.0
 x65_v8_t0 slots_t0 -1.0
 x65_v8_t0 window_x65 1.0
 x65_v8_t0 bottleneck_x65 0.6989166419830912
 x66_v9_t0 obj 0.16579943798476332
 x66_v9_t0 one_v9 1.0
 x66_v9_t0 teammax_t0 1.0
 x66_v9_t0 teammin_t0 -1.0
 x66_v9_t0 slots_t0 -1.0
 x66_v9_t0 window_x66 1.0
 x66_v9_t0 bottleneck_x66 0.7922180009853103
 x67_v9_t0 obj 0.18854019350232062
 x67_v9_t0 one_v9 1.0
 x67_v9_t0 teammax_t0 1.0
 x67_v9_t0 teammin_t0 -1.0
 x67_v9_t0 slots_t0 -1.0
 x67_v9_t0 window_x67 1.0
 x67_v9_t0 bottleneck_x67 0.7687740270593805
 x68_v9_t0 obj 0.15969874061115447
 x68_v9_t0 one_v9 1.0
 x68_v9_t0 teammax_t0 1.0
 x68_v9_t0 teammin_t0 -1.0
 x68_v9_t0 slots_t0 -1.0
 x68_v9_t0 window_x68 1.0
 x68_v9_t0 bottleneck_x68 0.824585713012366
 x69_v9_t0 obj 0.158148549385679
 x69_v9_t0 one_v9 1.0
 x69_v9_t0 teammax_t0 1.0
 x69_v9_t0 teammin_t0 -1.0
 x69_v9_t0 slots_t0 -1.0
 x69_v9_t0 window_x69 1.0
 x69_v9_t0 bottleneck_x69 0.8039724029166188
 x70_v9_t0 obj 0.19468169534133103
 x70_v9_t0 one_v9 1.0
 x70_v9_t0 teammax_t0 1.0
 x70_v9_t0 teammin_t0 -1.0
 x70_v9_t0 slots_t0 -1.0
 x70_v9_t0 window_x70 1.0
 x70_v9_t0 bottleneck_x70 0.7933365193263175
 x71_v0_t1 obj 0.015769830956688418
 x71_v0_t1 one_v0 1.0
 x71_v0_t1 teammax_t1 1.0
 x71_v0_t1 teammin_t1 -1.0
 x71_v0_t1 slots_t1 -1.0
 x71_v0_t1 window_x71 1.0
 x71_v0_t1 bottleneck_x71 0.3062916021807089
 x72_v0_t1 obj 0.013709668111606227
 x72_v0_t1 one_v0 1.0
 x72_v0_t1 teammax_t1 1.0
 x72_v0_t1 teammin_t1 -1.0
 x72_v0_t1 slots_t1 -1.0
 x72_v0_t1 window_x72 1.0
 x72_v0_t1 bottleneck_x72 0.34051006345880164
 x73_v0_t1 obj 0.02167924230099614
 x73_v0_t1 one_v0 1.0
 x73_v0_t1 teammax_t1 1.0
 x73_v0_t1 teammin_t1 -1.0
 x73_v0_t1 slots_t1 -1.0
 x73_v0_t1 window_x73 1.0
 x73_v0_t1 bottleneck_x73 0.29281075461216344
 x74_v0_t1 obj 0.045618931091149624
 x74_v0_t1 one_v0 1.0
 x74_v0_t1 teammax_t1 1.0
 x74_v0_t1 teammin_t1 -1.0
 x74_v0_t1 slots_t1 -1.0
 x74_v0_t1 window_x74 1.0
 x74_v0_t1 bottleneck_x74 0.3077955697223012
 x75_v0_t1 obj 0.013325001347708995
 x75_v0_t1 one_v0 1.0
 x75_v0_t1 teammax_t1 1.0
 x75_v0_t1 teammin_t1 -1.0
 x75_v0_t1 slots_t1 -1.0
 x75_v0_t1 window_x75 1.0
 x75_v0_t1 bottleneck_x75 0.38249360434529617
 x76_v1_t1 obj 0.01877018329489973
 x76_v1_t1 one_v1 1.0
 x76_v1_t1 teammax_t1 1.0
 x76_v1_t1 teammin_t1 -1.0
 x76_v1_t1 slots_t1 -1.0
 x76_v1_t1 window_x76 1.0
 x76_v1_t1 bottleneck_x76 0.18785935128481893
 x77_v1_t1 obj 0.01877018329489973
 x77_v1_t1 one_v1 1.0
 x77_v1_t1 teammax_t1 1.0
 x77_v1_t1 teammin_t1 -1.0
 x77_v1_t1 slots_t1 -1.0
 x77_v1_t1 window_x77 1.0
 x77_v1_t1 bottleneck_x77 0.18785935128481893
 x78_v1_t1 obj 0.01877018329489973
 x78_v1_t1 one_v1 1.0
 x78_v1_t1 teammax_t1 1.0
 x78_v1_t1 teammin_t1 -1.0
 x78_v1_t1 slots_t1 -1.0
 x78_v1_t1 window_x78 1.0
 x78_v1_t1 bottleneck_x78 0.18785935128481893
 x79_v1_t1 obj 0.01877018329489973
 x79_v1_t1 one_v1 1.0
 x79_v1_t1 teammax_t1 1.0
 x79_v1_t1 teammin_t1 -1.0
 x79_v1_t1 slots_t1 -1.0
 x79_v1_t1 window_x79 1.0
 x79_v1_t1 bottleneck_x79 0.18785935128481893
 x80_v1_t1 obj 0.02262761462620836
 x80_v1_t1 one_v1 1.0
 x80_v1_t1 teammax_t1 1.0
 x80_v1_t1 teammin_t1 -1.0
 x80_v1_t1 slots_t1 -1.0
 x80_v1_t1 window_x80 1.0
 x80_v1_t1 bottleneck_x80 0.20533903310373766
 x81_v1_t1 obj 0.01877018329489973
 x81_v1_t1 one_v1 1.0
 x81_v1_t1 teammax_t1 1.0
 x81_v1_t1 teammin_t1 -1.0
 x81_v1_t1 slots_t1 -1.0
 x81_v1_t1 window_x81 1.0
 x81_v1_t1 bottleneck_x81 0.18785935128481893
 x82_v2_t1 obj 0.007620685847320032
 x82_v2_t1 one_v2 1.0
 x82_v2_t1 teammax_t1 1.0
 x82_v2_t1 teammin_t1 -1.0
 x82_v2_t1 slots_t1 -1.0
 x82_v2_t1 window_x82 1.0
 x82_v2_t1 bottleneck_x82 0.43528471574200006
 x83_v2_t1 obj 0.007390157014908302
 x83_v2_t1 one_v2 1.0
 x83_v2_t1 teammax_t1 1.0
 x83_v2_t1 teammin_t1 -1.0
 x83_v2_t1 slots_t1 -1.0
 x83_v2_t1 window_x83 1.0
 x83_v2_t1 bottleneck_x83 0.48673868799961323
 x84_v2_t1 obj 0.007540102719694229
 x84_v2_t1 one_v2 1.0
 x84_v2_t1 teammax_t1 1.0
 x84_v2_t1 teammin_t1 -1.0
 x84_v2_t1 slots_t1 -1.0
 x84_v2_t1 window_x84 1.0
 x84_v2_t1 bottleneck_x84 0.5525542619605885
 x85_v2_t1 obj 0.05524255805043331
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x85_v2_t1 bottleneck_x85 0.545388857219035
 x86_v2_t1 obj 0.04191186037363036
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x86_v2_t1 bottleneck_x86 0.4970310799096157
 x87_v2_t1 obj 0.036739470775650034
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x87_v2_t1 bottleneck_x87 0.48632267120561984
 x88_v2_t1 obj 0.009309930646746152
 x88_v2_t1 one_v2 1.0
 x88_v2_t1 teammax_t1 1.0
 x88_v2_t1 teammin_t1 -1.0
 x88_v2_t1 slots_t1 -1.0
 x88_v2_t1 window_x88 1.0
 x88_v2_t1 bottleneck_x88 0.44443348571660657
 x89_v2_t1 obj 0.008532454911452996
 x89_v2_t1 one_v2 1.0
 x89_v2_t1 teammax_t1 1.0
 x89_v2_t1 teammin_t1 -1.0
 x89_v2_t1 slots_t1 -1.0
 x89_v2_t1 window_x89 1.0
 x89_v2_t1 bottleneck_x89 0.4334464010450103
 x90_v2_t1 obj 0.007425768376567787
 x90_v2_t1 one_v2 1.0
 x90_v2_t1 teammax_t1 1.0
 x90_v2_t1 teammin_t1 -1.0
 x90_v2_t1 slots_t1 -1.0
 x90_v2_t1 window_x90 1.0
 x90_v2_t1 bottleneck_x90 0.45487230310200477
 x91_v3_t1 obj 0.0031010641104300034
 x91_v3_t1 one_v3 1.0
 x91_v3_t1 teammax_t1 1.0
 x91_v3_t1 teammin_t1 -1.0
 x91_v3_t1 slots_t1 -1.0
 x91_v3_t1 window_x91 1.0
 x91_v3_t1 bottleneck_x91 0.20170333398962992
 x92_v3_t1 obj 0.007085321191152328
 x92_v3_t1 one_v3 1.0
 x92_v3_t1 teammax_t1 1.0
 x92_v3_t1 teammin_t1 -1.0
 x92_v3_t1 slots_t1 -1.0
 x92_v3_t1 window_x92 1.0
 x92_v3_t1 bottleneck_x92 0.39596158446261304
 x93_v3_t1 obj 0.00448797468719477
 x93_v3_t1 one_v3 1.0
 x93_v3_t1 teammax_t1 1.0
 x93_v3_t1 teammin_t1 -1.0
 x93_v3_t1 slots_t1 -1.0
 x93_v3_t1 window_x93 1.0
 x93_v3_t1 bottleneck_x93 0.26231638865597334
 x94_v3_t1 obj 0.0037333979844741613
 x94_v3_t1 one_v3 1.0
 x94_v3_t1 teammax_t1 1.0
 x94_v3_t1 teammin_t1 -1.0
 x94_v3_t1 slots_t1 -1.0
 x94_v3_t1 window_x94 1.0
 x94_v3_t1 bottleneck_x94 0.22791705258849757
 x95_v3_t1 obj 0.0029108664728797235
 x95_v3_t1 one_v3 1.0
 x95_v3_t1 teammax_t1 1.0
 x95_v3_t1 teammin_t1 -1.0
 x95_v3_t1 slots_t1 -1.0
 x95_v3_t1 window_x95 1.0
 x95_v3_t1 bottleneck_x95 0.20215576915801398
 x96_v3_t1 obj 0.0029966786023836543
 x96_v3_t1 one_v3 1.0
 x96_v3_t1 teammax_t1 1.0
 x96_v3_t1 teammin_t1 -1.0
 x96_v3_t1 slots_t1 -1.0
 x96_v3_t1 window_x96 1.0
 x96_v3_t1 bottleneck_x96 0.22878799167138486
 x97_v3_t1 obj 0.003174603617955379
 x97_v3_t1 one_v3 1.0
 x97_v3_t1 teammax_t1 1.0
 x97_v3_t1 teammin_t1 -1.0
 x97_v3_t1 slots_t1 -1.0
 x97_v3_t1 window_x97 1.0
 x97_v3_t1 bottleneck_x97 0.26156223139614293
 x98_v4_t1 obj 0.08857449212197345
 x98_v4_t1 one_v4 1.0
 x98_v4_t1 teammax_t1 1.0
 x98_v4_t1 teammin_t1 -1.0
 x98_v4_t1 slots_t1 -1.0
 x98_v4_t1 window_x98 1.0
 x98_v4_t1 bottleneck_x98 0.5527762332861741
 x99_v4_t1 obj 0.13064141917744934
 x99_v4_t1 one_v4 1.0
 x99_v4_t1 teammax_t1 1.0
 x99_v4_t1 teammin_t1 -1.0
 x99_v4_t1 slots_t1 -1.0
 x99_v4_t1 window_x99 1.0
 x99_v4_t1 bottleneck_x99 0.5169806193523017
 x100_v4_t1 obj 0.13422740120588755
 x100_v4_t1 one_v4 1.0
 x100_v4_t1 teammax_t1 1.0
 x100_v4_t1 teammin_t1 -1.0
 x100_v4_t1 slots_t1 -1.0
 x100_v4_t1 window_x100 1.0
 x100_v4_t1 bottleneck_x100 0.5487246336253276
 x101_v4_t1 obj 0.18930735604802199
 x101_v4_t1 one_v4 1.0
 x101_v4_t1 teammax_t1 1.0
 x101_v4_t1 teammin_t1 -1.0
 x101_v4_t1 slots_t1 -1.0
 x101_v4_t1 window_x101 1.0
 x101_v4_t1 bottleneck_x101 0.5690945791243703
 x102_v4_t1 obj 0.11468103244977348
 x102_v4_t1 one_v4 1.0
 x102_v4_t1 teammax_t1 1.0
 x102_v4_t1 teammin_t1 -1.0
 x102_v4_t1 slots_t1 -1.0
 x102_v4_t1 window_x102 1.0
 x102_v4_t1 bottleneck_x102 0.7123857712642695
 x103_v4_t1 obj 0.0854555008819172
 x103_v4_t1 one_v4 1.0
 x103_v4_t1 teammax_t1 1.0
 x103_v4_t1 teammin_t1 -1.0
 x103_v4_t1 slots_t1 -1.0
 x103_v4_t1 window_x103 1.0
 x103_v4_t1 bottleneck_x103 0.6437206822010128
 x104_v4_t1 obj 0.08103274365098224
 x104_v4_t1 one_v4 1.0
 x104_v4_t1 teammax_t1 1.0
 x104_v4_t1 teammin_t1 -1.0
 x104_v4_t1 slots_t1 -1.0
 x104_v4_t1 window_x104 1.0
 x104_v4_t1 bottleneck_x104 0.6069702155538513
 x105_v4_t1 obj 0.08118885356819597
 x105_v4_t1 one_v4 1.0
 x105_v4_t1 teammax_t1 1.0
 x105_v4_t1 teammin_t1 -1.0
 x105_v4_t1 slots_t1 -1.0
 x105_v4_t1 window_x105 1.0
 x105_v4_t1 bottleneck_x105 0.5818140284866249
 x106_v4_t1 obj 0.10921610386509807
 x106_v4_t1 one_v4 1.0
 x106_v4_t1 teammax_t1 1.0
 x106_v4_t1 teammin_t1 -1.0
 x106_v4_t1 slots_t1 -1.0
 x106_v4_t1 window_x106 1.0
 x106_v4_t1 bottleneck_x106 0.5430475510608742
 x107_v5_t1 obj 0.02533772807327743
 x107_v5_t1 one_v5 1.0
 x107_v5_t1 teammax_t1 1.0
 x107_v5_t1 teammin_t1 -1.0
 x107_v5_t1 slots_t1 -1.0
 x107_v5_t1 window_x107 1.0
 x107_v5_t1 bottleneck_x107 0.22103511484753144
 x108_v5_t1 obj 0.02533772807327743
 x108_v5_t1 one_v5 1.0
 x108_v5_t1 teammax_t1 1.0
 x108_v5_t1 teammin_t1 -1.0
 x108_v5_t1 slots_t1 -1.0
 x108_v5_t1 window_x108 1.0
 x108_v5_t1 bottleneck_x108 0.22103511484753144
 x109_v5_t1 obj 0.02533772807327743
 x109_v5_t1 one_v5 1.0
 x109_v5_t1 teammax_t1 1.0
 x109_v5_t1 teammin_t1 -1.0
 x109_v5_t1 slots_t1 -1.0
 x109_v5_t1 window_x109 1.0
 x109_v5_t1 bottleneck_x109 0.22103511484753144
 x110_v5_t1 obj 0.02533772807327743
 x110_v5_t1 one_v5 1.0
 x110_v5_t1 teammax_t1 1.0
 x110_v5_t1 teammin_t1 -1.0
 x110_v5_t1 slots_t1 -1.0
 x110_v5_t1 window_x110 1.0
 x110_v5_t1 bottleneck_x110 0.22103511484753144
 x111_v5_t1 obj 0.02533772807327743
 x111_v5_t1 one_v5 1.0
 x111_v5_t1 teammax_t1 1.0
 x111_v5_t1 teammin_t1 -1.0
 x111_v5_t1 slots_t1 -1.0
 x111_v5_t1 window_x111 1.0
 x111_v5_t1 bottleneck_x111 0.22103511484753144
 x112_v5_t1 obj 0.02533772807327743
 x112_v5_t1 one_v5 1.0
 x112_v5_t1 teammax_t1 1.0
 x112_v5_t1 teammin_t1 -1.0
 x112_v5_t1 slots_t1 -1.0
 x112_v5_t1 window_x112 1.0
 x112_v5_t1 bottleneck_x112 0.22103511484753144
 x113_v5_t1 obj 0.02533772807327743
 x113_v5_t1 one_v5 1.0
 x113_v5_t1 teammax_t1 1.0
 x113_v5_t1 teammin_t1 -1.0
 x113_v5_t1 slots_t1 -1.0
 x113_v5_t1 window_x113 1.0
 x113_v5_t1 bottleneck_x113 0.22103511484753144
 x114_v5_t1 obj 0.02533772807327743
 x114_v5_t1 one_v5 1.0
 x114_v5_t1 teammax_t1 1.0
 x114_v5_t1 teammin_t1 -1.0
 x114_v5_t1 slots_t1 -1.0
 x114_v5_t1 window_x114 1.0
 x114_v5_t1 bottleneck_x114 0.22103511484753144
 x115_v6_t1 obj 0.0023818528462883127
 x115_v6_t1 one_v6 1.0
 x115_v6_t1 teammax_t1 1.0
 x115_v6_t1 teammin_t1 -1.0
 x115_v6_t1 slots_t1 -1.0
 x115_v6_t1 window_x115 1.0
 x115_v6_t1 bottleneck_x115 0.1707036821331388
 x116_v6_t1 obj 0.01222720623958305
 x116_v6_t1 one_v6 1.0
 x116_v6_t1 teammax_t1 1.0
 x116_v6_t1 teammin_t1 -1.0
 x116_v6_t1 slots_t1 -1.0
 x116_v6_t1 window_x116 1.0
 x116_v6_t1 bottleneck_x116 0.39704024325376047
 x117_v6_t1 obj 0.004850774606852
 x117_v6_t1 one_v6 1.0
 x117_v6_t1 teammax_t1 1.0
 x117_v6_t1 teammin_t1 -1.0
 x117_v6_t1 slots_t1 -1.0
 x117_v6_t1 window_x117 1.0
 x117_v6_t1 bottleneck_x117 0.2512408434198477
 x118_v6_t1 obj 0.003296728228535405
 x118_v6_t1 one_v6 1.0
 x118_v6_t1 teammax_t1 1.0
 x118_v6_t1 teammin_t1 -1.0
 x118_v6_t1 slots_t1 -1.0
 x118_v6_t1 window_x118 1.0
 x118_v6_t1 bottleneck_x118 0.20106388201166966
 x119_v6_t1 obj 0.0027366200320069448
 x119_v6_t1 one_v6 1.0
 x119_v6_t1 teammax_t1 1.0
 x119_v6_t1 teammin_t1 -1.0
 x119_v6_t1 slots_t1 -1.0
 x119_v6_t1 window_x119 1.0
 x119_v6_t1 bottleneck_x119 0.18133100551832879
 x120_v6_t1 obj 0.0022241948668825146
 x120_v6_t1 one_v6 1.0
 x120_v6_t1 teammax_t1 1.0
 x120_v6_t1 teammin_t1 -1.0
 x120_v6_t1 slots_t1 -1.0
 x120_v6_t1 window_x120 1.0
 x120_v6_t1 bottleneck_x120 0.18097123689123315
 x121_v6_t1 obj 0.00235287007688716
 x121_v6_t1 one_v6 1.0
 x121_v6_t1 teammax_t1 1.0
 x121_v6_t1 teammin_t1 -1.0
 x121_v6_t1 slots_t1 -1.0
 x121_v6_t1 window_x121 1.0
 x121_v6_t1 bottleneck_x121 0.20405251756407533
 x122_v6_t1 obj 0.002684763033390221
 x122_v6_t1 one_v6 1.0
 x122_v6_t1 teammax_t1 1.0
 x122_v6_t1 teammin_t1 -1.0
 x122_v6_t1 slots_t1 -1.0
 x122_v6_t1 window_x122 1.0
 x122_v6_t1 bottleneck_x122 0.2517850838795719
 x123_v7_t1 obj 0.004003795002259237
 x123_v7_t1 one_v7 1.0
 x123_v7_t1 teammax_t1 1.0
 x123_v7_t1 teammin_t1 -1.0
 x123_v7_t1 slots_t1 -1.0
 x123_v7_t1 window_x123 1.0
 x123_v7_t1 bottleneck_x123 0.29830036761393164
 x124_v7_t1 obj 0.006735573158452276
 x124_v7_t1 one_v7 1.0
 x124_v7_t1 teammax_t1 1.0
 x124_v7_t1 teammin_t1 -1.0
 x124_v7_t1 slots_t1 -1.0
 x124_v7_t1 window_x124 1.0
 x124_v7_t1 bottleneck_x124 0.36117109435688477
 x125_v7_t1 obj 0.005564580158691734
 x125_v7_t1 one_v7 1.0
 x125_v7_t1 teammax_t1 1.0
 x125_v7_t1 teammin_t1 -1.0
 x125_v7_t1 slots_t1 -1.0
 x125_v7_t1 window_x125 1.0
 x125_v7_t1 bottleneck_x125 0.32923334691432193
 x126_v7_t1 obj 0.004866686965013165
 x126_v7_t1 one_v7 1.0
 x126_v7_t1 teammax_t1 1.0
 x126_v7_t1 teammin_t1 -1.0
 x126_v7_t1 slots_t1 -1.0
 x126_v7_t1 window_x126 1.0
 x126_v7_t1 bottleneck_x126 0.312785088349061
 x127_v7_t1 obj 0.003464429131091319
 x127_v7_t1 one_v7 1.0
 x127_v7_t1 teammax_t1 1.0
 x127_v7_t1 teammin_t1 -1.0
 x127_v7_t1 slots_t1 -1.0
 x127_v7_t1 window_x127 1.0
 x127_v7_t1 bottleneck_x127 0.3050598814482154
 x128_v7_t1 obj 0.0032964047958927564
 x128_v7_t1 one_v7 1.0
 x128_v7_t1 teammax_t1 1.0
 x128_v7_t1 teammin_t1 -1.0
 x128_v7_t1 slots_t1 -1.0
 x128_v7_t1 window_x128 1.0
 x128_v7_t1 bottleneck_x128 0.3246015841559724
 x129_v8_t1 obj 0.00665777091877449
 x129_v8_t1 one_v8 1.0
 x129_v8_t1 teammax_t1 1.0
 x129_v8_t1 teammin_t1 -1.0
 x129_v8_t1 slots_t1 -1.0
 x129_v8_t1 window_x129 1.0
 x129_v8_t1 bottleneck_x129 0.17725721950545664
 x130_v8_t1 obj 0.006693860574828522
 x130_v8_t1 one_v8 1.0
 x130_v8_t1 teammax_t1 1.0
 x130_v8_t1 teammin_t1 -1.0
 x130_v8_t1 slots_t1 -1.0
 x130_v8_t1 window_x130 1.0
 x130_v8_t1 bottleneck_x130 0.32061446818237116
 x131_v8_t1 obj 0.018332254610895257
 x131_v8_t1 one_v8 1.0
 x131_v8_t1 teammax_t1 1.0
 x131_v8_t1 teammin_t1 -1.0
 x131_v8_t1 slots_t1 -1.0
 x131_v8_t1 window_x131 1.0
 x131_v8_t1 bottleneck_x131 0.24010121033812326
 x132_v8_t1 obj 0.010701157623913887
 x132_v8_t1 one_v8 1.0
 x132_v8_t1 teammax_t1 1.0
 x132_v8_t1 teammin_t1 -1.0
 x132_v8_t1 slots_t1 -1.0
 x132_v8_t1 window_x132 1.0
 x132_v8_t1 bottleneck_x132 0.19803485238473403
 x133_v8_t1 obj 0.006904419535693365
 x133_v8_t1 one_v8 1.0
 x133_v8_t1 teammax_t1 1.0
 x133_v8_t1 teammin_t1 -1.0
 x133_v8_t1 slots_t1 -1.0
 x133_v8_t1 window_x133 1.0
 x133_v8_t1 bottleneck_x133 0.17655256388785054
 x134_v8_t1 obj 0.005969112510758355
 x134_v8_t1 one_v8 1.0
 x134_v8_t1 teammax_t1 1.0
 x134_v8_t1 teammin_t1 -1.0
 x134_v8_t1 slots_t1 -1.0
 x134_v8_t1 window_x134 1.0
 x134_v8_t1 bottleneck_x134 0.19356079057457679
 x135_v8_t1 obj 0.006085690853752268
 x135_v8_t1 one_v8 1.0
 x135_v8_t1 teammax_t1 1.0
 x135_v8_t1 teammin_t1 -1.0
 x135_v8_t1 slots_t1 -1.0
 x135_v8_t1 window_x135 1.0
 x135_v8_t1 bottleneck_x135 0.240256949197629
 x136_v9_t1 obj 0.05853452427814718
 x136_v9_t1 one_v9 1.0
 x136_v9_t1 teammax_t1 1.0
 x136_v9_t1 teammin_t1 -1.0
 x136_v9_t1 slots_t1 -1.0
 x136_v9_t1 window_x136 1.0
 x136_v9_t1 bottleneck_x136 0.49675052660997626
 x137_v9_t1 obj 0.0550958698911322
 x137_v9_t1 one_v9 1.0
 x137_v9_t1 teammax_t1 1.0
 x137_v9_t1 teammin_t1 -1.0
 x137_v9_t1 slots_t1 -1.0
 x137_v9_t1 window_x137 1.0
 x137_v9_t1 bottleneck_x137 0.47449740317590344
 x138_v9_t1 obj 0.051927061867313586
 x138_v9_t1 one_v9 1.0
 x138_v9_t1 teammax_t1 1.0
 x138_v9_t1 teammin_t1 -1.0
 x138_v9_t1 slots_t1 -1.0
 x138_v9_t1 window_x138 1.0
 x138_v9_t1 bottleneck_x138 0.4994807000037507
 x139_v9_t1 obj 0.08916822959394596
 x139_v9_t1 one_v9 1.0
 x139_v9_t1 teammax_t1 1.0
 x139_v9_t1 teammin_t1 -1.0
 x139_v9_t1 slots_t1 -1.0
 x139_v9_t1 window_x139 1.0
 x139_v9_t1 bottleneck_x139 0.5151895099391418
 x140_v9_t1 obj 0.1438534198499498
 x140_v9_t1 one_v9 1.0
 x140_v9_t1 teammax_t1 1.0
 x140_v9_t1 teammin_t1 -1.0
 x140_v9_t1 slots_t1 -1.0
 x140_v9_t1 window_x140 1.0
 x140_v9_t1 bottleneck_x140 0.5303720912482637
 x141_v0_t2 obj 0.0737574115752115
 x141_v0_t2 one_v0 1.0
 x141_v0_t2 teammax_t2 1.0
 x141_v0_t2 teammin_t2 -1.0
 x141_v0_t2 slots_t2 -1.0
 x141_v0_t2 window_x141 1.0
 x141_v0_t2 bottleneck_x141 0.788243067069367
 x142_v0_t2 obj 0.3575778056971743
 x142_v0_t2 one_v0 1.0
 x142_v0_t2 teammax_t2 1.0
 x142_v0_t2 teammin_t2 -1.0
 x142_v0_t2 slots_t2 -1.0
 x142_v0_t2 window_x142 1.0
 x142_v0_t2 bottleneck_x142 0.5389217212621915
 x143_v0_t2 obj 0.07163703580819994
 x143_v0_t2 one_v0 1.0
 x143_v0_t2 teammax_t2 1.0
 x143_v0_t2 teammin_t2 -1.0
 x143_v0_t2 slots_t2 -1.0
 x143_v0_t2 window_x143 1.0
 x143_v0_t2 bottleneck_x143 0.8218711173366583
 x144_v0_t2 obj 0.07986988590722413
 x144_v0_t2 one_v0 1.0
 x144_v0_t2 teammax_t2 1.0
 x144_v0_t2 teammin_t2 -1.0
 x144_v0_t2 slots_t2 -1.0
 x144_v0_t2 window_x144 1.0
 x144_v0_t2 bottleneck_x144 0.774311986484082
 x145_v0_t2 obj 0.10249809940985288
 x145_v0_t2 one_v0 1.0
 x145_v0_t2 teammax_t2 1.0
 x145_v0_t2 teammin_t2 -1.0
 x145_v0_t2 slots_t2 -1.0
 x145_v0_t2 window_x145 1.0
 x145_v0_t2 bottleneck_x145 0.7862959063196926
 x146_v0_t2 obj 0.76418175008714
 x146_v0_t2 one_v0 1.0
 x146_v0_t2 teammax_t2 1.0
 x146_v0_t2 teammin_t2 -1.0
 x146_v0_t2 slots_t2 -1.0
 x146_v0_t2 window_x146 1.0
 x146_v0_t2 bottleneck_x146 0.5451107376825179
 x147_v0_t2 obj 0.25548544882496604
 x147_v0_t2 one_v0 1.0
 x147_v0_t2 teammax_t2 1.0
 x147_v0_t2 teammin_t2 -1.0
 x147_v0_t2 slots_t2 -1.0
 x147_v0_t2 window_x147 1.0
 x147_v0_t2 bottleneck_x147 0.5647578559608923
 x148_v0_t2 obj 0.0712753651415743
 x148_v0_t2 one_v0 1.0
 x148_v0_t2 teammax_t2 1.0
 x148_v0_t2 teammin_t2 -1.0
 x148_v0_t2 slots_t2 -1.0
 x148_v0_t2 window_x148 1.0
 x148_v0_t2 bottleneck_x148 0.8630060334441453
 x149_v1_t2 obj 0.0688650952328765
 x149_v1_t2 one_v1 1.0
 x149_v1_t2 teammax_t2 1.0
 x149_v1_t2 teammin_t2 -1.0
 x149_v1_t2 slots_t2 -1.0
 x149_v1_t2 window_x149 1.0
 x149_v1_t2 bottleneck_x149 0.3653090516822452
 x150_v1_t2 obj 0.0688650952328765
 x150_v1_t2 one_v1 1.0
 x150_v1_t2 teammax_t2 1.0
 x150_v1_t2 teammin_t2 -1.0
 x150_v1_t2 slots_t2 -1.0
 x150_v1_t2 window_x150 1.0
 x150_v1_t2 bottleneck_x150 0.3653090516822452
 x151_v1_t2 obj 0.0688650952328765
 x151_v1_t2 one_v1 1.0
 x151_v1_t2 teammax_t2 1.0
 x151_v1_t2 teammin_t2 -1.0
 x151_v1_t2 slots_t2 -1.0
 x151_v1_t2 window_x151 1.0
 x151_v1_t2 bottleneck_x151 0.3653090516822452
 x152_v1_t2 obj 0.0688650952328765
 x152_v1_t2 one_v1 1.0
 x152_v1_t2 teammax_t2 1.0
 x152_v1_t2 teammin_t2 -1.0
 x152_v1_t2 slots_t2 -1.0
 x152_v1_t2 window_x152 1.0
 x152_v1_t2 bottleneck_x152 0.3653090516822452
 x153_v1_t2 obj 0.0688650952328765
 x153_v1_t2 one_v1 1.0
 x153_v1_t2 teammax_t2 1.0
 x153_v1_t2 teammin_t2 -1.0
 x153_v1_t2 slots_t2 -1.0
 x153_v1_t2 window_x153 1.0
 x153_v1_t2 bottleneck_x153 0.3653090516822452
 x154_v2_t2 obj 0.0586011195194131
 x154_v2_t2 one_v2 1.0
 x154_v2_t2 teammax_t2 1.0
 x154_v2_t2 teammin_t2 -1.0
 x154_v2_t2 slots_t2 -1.0
 x154_v2_t2 window_x154 1.0
 x154_v2_t2 bottleneck_x154 0.8025876104293161
 x155_v2_t2 obj 0.0699001049571796
 x155_v2_t2 one_v2 1.0
 x155_v2_t2 teammax_t2 1.0
 x155_v2_t2 teammin_t2 -1.0
 x155_v2_t2 slots_t2 -1.0
 x155_v2_t2 window_x155 1.0
 x155_v2_t2 bottleneck_x155 0.7651337583402723
 x156_v2_t2 obj 0.058230240036425296
 x156_v2_t2 one_v2 1.0
 x156_v2_t2 teammax_t2 1.0
 x156_v2_t2 teammin_t2 -1.0
 x156_v2_t2 slots_t2 -1.0
 x156_v2_t2 window_x156 1.0
 x156_v2_t2 bottleneck_x156 0.861600195643635
 x157_v2_t2 obj 0.05929021302864257
 x157_v2_t2 one_v2 1.0
 x157_v2_t2 teammax_t2 1.0
 x157_v2_t2 teammin_t2 -1.0
 x157_v2_t2 slots_t2 -1.0
 x157_v2_t2 window_x157 1.0
 x157_v2_t2 bottleneck_x157 0.9378194569730105
 x158_v2_t2 obj 0.1620565139556234
 x158_v2_t2 one_v2 1.0
 x158_v2_t2 teammax_t2 1.0
 x158_v2_t2 teammin_t2 -1.0
 x158_v2_t2 slots_t2 -1.0
 x158_v2_t2 window_x158 1.0
 x158_v2_t2 bottleneck_x158 0.9264593550193124
 x159_v2_t2 obj 0.11017914520275186
 x159_v2_t2 one_v2 1.0
 x159_v2_t2 teammax_t2 1.0
 x159_v2_t2 teammin_t2 -1.0
 x159_v2_t2 slots_t2 -1.0
 x159_v2_t2 window_x159 1.0
 x159_v2_t2 bottleneck_x159 0.8268298057565947
 x160_v2_t2 obj 0.10183180899773463
 x160_v2_t2 one_v2 1.0
 x160_v2_t2 teammax_t2 1.0
 x160_v2_t2 teammin_t2 -1.0
 x160_v2_t2 slots_t2 -1.0
 x160_v2_t2 window_x160 1.0
 x160_v2_t2 bottleneck_x160 0.793488813975453
 x161_v2_t2 obj 0.09837778293979432
 x161_v2_t2 one_v2 1.0
 x161_v2_t2 teammax_t2 1.0
 x161_v2_t2 teammin_t2 -1.0
 x161_v2_t2 slots_t2 -1.0
 x161_v2_t2 window_x161 1.0
 x161_v2_t2 bottleneck_x161 0.7769419034891692
 x162_v2_t2 obj 0.060231229123319
 x162_v2_t2 one_v2 1.0
 x162_v2_t2 teammax_t2 1.0
 x162_v2_t2 teammin_t2 -1.0
 x162_v2_t2 slots_t2 -1.0
 x162_v2_t2 window_x162 1.0
 x162_v2_t2 bottleneck_x162 0.8088453861780165
 x163_v2_t2 obj 0.05976406506934496
 x163_v2_t2 one_v2 1.0
 x163_v2_t2 teammax_t2 1.0
 x163_v2_t2 teammin_t2 -1.0
 x163_v2_t2 slots_t2 -1.0
 x163_v2_t2 window_x163 1.0
 x163_v2_t2 bottleneck_x163 0.7974615072855775
 x164_v2_t2 obj 0.058253441621665854
 x164_v2_t2 one_v2 1.0
 x164_v2_t2 teammax_t2 1.0
 x164_v2_t2 teammin_t2 -1.0
 x164_v2_t2 slots_t2 -1.0
 x164_v2_t2 window_x164 1.0
 x164_v2_t2 bottleneck_x164 0.8255540334790447
 x165_v3_t2 obj 0.054087857853247184
 x165_v3_t2 one_v3 1.0
 x165_v3_t2 teammax_t2 1.0
 x165_v3_t2 teammin_t2 -1.0
 x165_v3_t2 slots_t2 -1.0
 x165_v3_t2 window_x165 1.0
 x165_v3_t2 bottleneck_x165 0.6337689593847574
 x166_v3_t2 obj 0.04948345741939497
 x166_v3_t2 one_v3 1.0
 x166_v3_t2 teammax_t2 1.0
 x166_v3_t2 teammin_t2 -1.0
 x166_v3_t2 slots_t2 -1.0
 x166_v3_t2 window_x166 1.0
 x166_v3_t2 bottleneck_x166 0.6263881726439052
 x167_v3_t2 obj 0.05911637697801799
 x167_v3_t2 one_v3 1.0
 x167_v3_t2 teammax_t2 1.0
 x167_v3_t2 teammin_t2 -1.0
 x167_v3_t2 slots_t2 -1.0
 x167_v3_t2 window_x167 1.0
 x167_v3_t2 bottleneck_x167 0.7297992660358082
 x168_v3_t2 obj 0.056596888581670585
 x168_v3_t2 one_v3 1.0
 x168_v3_t2 teammax_t2 1.0
 x168_v3_t2 teammin_t2 -1.0
 x168_v3_t2 slots_t2 -1.0
 x168_v3_t2 window_x168 1.0
 x168_v3_t2 bottleneck_x168 0.6667699253048719
 x169_v3_t2 obj 0.05518494497854337
 x169_v3_t2 one_v3 1.0
 x169_v3_t2 teammax_t2 1.0
 x169_v3_t2 teammin_t2 -1.0
 x169_v3_t2 slots_t2 -1.0
 x169_v3_t2 window_x169 1.0
 x169_v3_t2 bottleneck_x169 0.645724609101542
 x170_v3_t2 obj 0.05289023324908085
 x170_v3_t2 one_v3 1.0
 x170_v3_t2 teammax_t2 1.0
 x170_v3_t2 teammin_t2 -1.0
 x170_v3_t2 slots_t2 -1.0
 x170_v3_t2 window_x170 1.0
 x170_v3_t2 bottleneck_x170 0.6422704419951523
 x171_v3_t2 obj 0.052338757145765025
 x171_v3_t2 one_v3 1.0
 x171_v3_t2 teammax_t2 1.0
 x171_v3_t2 teammin_t2 -1.0
 x171_v3_t2 slots_t2 -1.0
 x171_v3_t2 window_x171 1.0
 x171_v3_t2 bottleneck_x171 0.6567143399200986
 x172_v3_t2 obj 0.05223902643312686
 x172_v3_t2 one_v3 1.0
 x172_v3_t2 teammax_t2 1.0
 x172_v3_t2 teammin_t2 -1.0
 x172_v3_t2 slots_t2 -1.0
 x172_v3_t2 window_x172 1.0
 x172_v3_t2 bottleneck_x172 0.6882889882560734
 x173_v4_t2 obj 0.04587050053332196
 x173_v4_t2 one_v4 1.0
 x173_v4_t2 teammax_t2 1.0
 x173_v4_t2 teammin_t2 -1.0
 x173_v4_t2 slots_t2 -1.0
 x173_v4_t2 window_x173 1.0
 x173_v4_t2 bottleneck_x173 0.3356783632716335
 x174_v4_t2 obj 0.08795898337565364
 x174_v4_t2 one_v4 1.0
 x174_v4_t2 teammax_t2 1.0
 x174_v4_t2 teammin_t2 -1.0
 x174_v4_t2 slots_t2 -1.0
 x174_v4_t2 window_x174 1.0
 x174_v4_t2 bottleneck_x174 0.37979837282662604
 x175_v4_t2 obj 0.1827547913346173
 x175_v4_t2 one_v4 1.0
 x175_v4_t2 teammax_t2 1.0
 x175_v4_t2 teammin_t2 -1.0
 x175_v4_t2 slots_t2 -1.0
 x175_v4_t2 window_x175 1.0
 x175_v4_t2 bottleneck_x175 0.42425290555598977
 x176_v4_t2 obj 0.20346771390160534
 x176_v4_t2 one_v4 1.0
 x176_v4_t2 teammax_t2 1.0
 x176_v4_t2 teammin_t2 -1.0
 x176_v4_t2 slots_t2 -1.0
 x176_v4_t2 window_x176 1.0
 x176_v4_t2 bottleneck_x176 0.5046104184150821
 x177_v4_t2 obj 0.07018558588615638
 x177_v4_t2 one_v4 1.0
 x177_v4_t2 teammax_t2 1.0
 x177_v4_t2 teammin_t2 -1.0
 x177_v4_t2 slots_t2 -1.0
 x177_v4_t2 window_x177 1.0
 x177_v4_t2 bottleneck_x177 0.4082120330345332
 x178_v4_t2 obj 0.05272777919068173
 x178_v4_t2 one_v4 1.0
 x178_v4_t2 teammax_t2 1.0
 x178_v4_t2 teammin_t2 -1.0
 x178_v4_t2 slots_t2 -1.0
 x178_v4_t2 window_x178 1.0
 x178_v4_t2 bottleneck_x178 0.37028260478270497
 x179_v4_t2 obj 0.0473108444398691
 x179_v4_t2 one_v4 1.0
 x179_v4_t2 teammax_t2 1.0
 x179_v4_t2 teammin_t2 -1.0
 x179_v4_t2 slots_t2 -1.0
 x179_v4_t2 window_x179 1.0
 x179_v4_t2 bottleneck_x179 0.3514614957580048
 x180_v4_t2 obj 0.05281924879535981
 x180_v4_t2 one_v4 1.0
 x180_v4_t2 teammax_t2 1.0
 x180_v4_t2 teammin_t2 -1.0
 x180_v4_t2 slots_t2 -1.0
 x180_v4_t2 window_x180 1.0
 x180_v4_t2 bottleneck_x180 0.3433116531120805
 x181_v5_t2 obj 0.35488575762238256
 x181_v5_t2 one_v5 1.0
 x181_v5_t2 teammax_t2 1.0
 x181_v5_t2 teammin_t2 -1.0
 x181_v5_t2 slots_t2 -1.0
 x181_v5_t2 window_x181 1.0
 x181_v5_t2 bottleneck_x181 0.4360093370706272
 x182_v5_t2 obj 0.35488575762238256
 x182_v5_t2 one_v5 1.0
 x182_v5_t2 teammax_t2 1.0
 x182_v5_t2 teammin_t2 -1.0
 x182_v5_t2 slots_t2 -1.0
 x182_v5_t2 window_x182 1.0
 x182_v5_t2 bottleneck_x182 0.4360093370706272
 x183_v5_t2 obj 0.35488575762238256
 x183_v5_t2 one_v5 1.0
 x183_v5_t2 teammax_t2 1.0
 x183_v5_t2 teammin_t2 -1.0
 x183_v5_t2 slots_t2 -1.0
 x183_v5_t2 window_x183 1.0
 x183_v5_t2 bottleneck_x183 0.4360093370706272
 x184_v5_t2 obj 0.35488575762238256
 x184_v5_t2 one_v5 1.0
 x184_v5_t2 teammax_t2 1.0
 x184_v5_t2 teammin_t2 -1.0
 x184_v5_t2 slots_t2 -1.0
 x184_v5_t2 window_x184 1.0
 x184_v5_t2 bottleneck_x184 0.4360093370706272
 x185_v5_t2 obj 0.35488575762238256
 x185_v5_t2 one_v5 1.0
 x185_v5_t2 teammax_t2 1.0
 x185_v5_t2 teammin_t2 -1.0
 x185_v5_t2 slots_t2 -1.0
 x185_v5_t2 window_x185 1.0
 x185_v5_t2 bottleneck_x185 0.4360093370706272
 x186_v5_t2 obj 0.35488575762238256
 x186_v5_t2 one_v5 1.0
 x186_v5_t2 teammax_t2 1.0
 x186_v5_t2 teammin_t2 -1.0
 x186_v5_t2 slots_t2 -1.0
 x186_v5_t2 window_x186 1.0
 x186_v5_t2 bottleneck_x186 0.4360093370706272
 x187_v5_t2 obj 0.35488575762238256
 x187_v5_t2 one_v5 1.0
 x187_v5_t2 teammax_t2 1.0
 x187_v5_t2 teammin_t2 -1.0
 x187_v5_t2 slots_t2 -1.0
 x187_v5_t2 window_x187 1.0
 x187_v5_t2 bottleneck_x187 0.4360093370706272
 x188_v6_t2 obj 0.04238455803013715
 x188_v6_t2 one_v6 1.0
 x188_v6_t2 teammax_t2 1.0
 x188_v6_t2 teammin_t2 -1.0
 x188_v6_t2 slots_t2 -1.0
 x188_v6_t2 window_x188 1.0
 x188_v6_t2 bottleneck_x188 0.5932876763481473
 x189_v6_t2 obj 0.05732497438389508
 x189_v6_t2 one_v6 1.0
 x189_v6_t2 teammax_t2 1.0
 x189_v6_t2 teammin_t2 -1.0
 x189_v6_t2 slots_t2 -1.0
 x189_v6_t2 window_x189 1.0
 x189_v6_t2 bottleneck_x189 0.8271831144865158
 x190_v6_t2 obj 0.050079253678558075
 x190_v6_t2 one_v6 1.0
 x190_v6_t2 teammax_t2 1.0
 x190_v6_t2 teammin_t2 -1.0
 x190_v6_t2 slots_t2 -1.0
 x190_v6_t2 window_x190 1.0
 x190_v6_t2 bottleneck_x190 0.6706025613577372
 x191_v6_t2 obj 0.04644615100327276
 x191_v6_t2 one_v6 1.0
 x191_v6_t2 teammax_t2 1.0
 x191_v6_t2 teammin_t2 -1.0
 x191_v6_t2 slots_t2 -1.0
 x191_v6_t2 window_x191 1.0
 x191_v6_t2 bottleneck_x191 0.624127621081449
 x192_v6_t2 obj 0.04395245704347831
 x192_v6_t2 one_v6 1.0
 x192_v6_t2 teammax_t2 1.0
 x192_v6_t2 teammin_t2 -1.0
 x192_v6_t2 slots_t2 -1.0
 x192_v6_t2 window_x192 1.0
 x192_v6_t2 bottleneck_x192 0.6020360032367268
 x193_v6_t2 obj 0.04133687666608667
 x193_v6_t2 one_v6 1.0
 x193_v6_t2 teammax_t2 1.0
 x193_v6_t2 teammin_t2 -1.0
 x193_v6_t2 slots_t2 -1.0
 x193_v6_t2 window_x193 1.0
 x193_v6_t2 bottleneck_x193 0.5928871943098952
 x194_v6_t2 obj 0.040367813640145175
 x194_v6_t2 one_v6 1.0
 x194_v6_t2 teammax_t2 1.0
 x194_v6_t2 teammin_t2 -1.0
 x194_v6_t2 slots_t2 -1.0
 x194_v6_t2 window_x194 1.0
 x194_v6_t2 bottleneck_x194 0.5999614434480864
 x195_v6_t2 obj 0.039903800519070005
 x195_v6_t2 one_v6 1.0
 x195_v6_t2 teammax_t2 1.0
 x195_v6_t2 teammin_t2 -1.0
 x195_v6_t2 slots_t2 -1.0
 x195_v6_t2 window_x195 1.0
 x195_v6_t2 bottleneck_x195 0.6211726432758797
 x196_v6_t2 obj 0.039941835062669406
 x196_v6_t2 one_v6 1.0
 x196_v6_t2 teammax_t2 1.0
 x196_v6_t2 teammin_t2 -1.0
 x196_v6_t2 slots_t2 -1.0
 x196_v6_t2 window_x196 1.0
 x196_v6_t2 bottleneck_x196 0.6700525931157314
 x197_v7_t2 obj 0.043279235820769174
 x197_v7_t2 one_v7 1.0
 x197_v7_t2 teammax_t2 1.0
 x197_v7_t2 teammin_t2 -1.0
 x197_v7_t2 slots_t2 -1.0
 x197_v7_t2 window_x197 1.0
 x197_v7_t2 bottleneck_x197 0.6788810731561895
 x198_v7_t2 obj 0.04600827436725208
 x198_v7_t2 one_v7 1.0
 x198_v7_t2 teammax_t2 1.0
 x198_v7_t2 teammin_t2 -1.0
 x198_v7_t2 slots_t2 -1.0
 x198_v7_t2 window_x198 1.0
 x198_v7_t2 bottleneck_x198 0.6753153588787834
 x199_v7_t2 obj 0.08926281094418079
 x199_v7_t2 one_v7 1.0
 x199_v7_t2 teammax_t2 1.0
 x199_v7_t2 teammin_t2 -1.0
 x199_v7_t2 slots_t2 -1.0
 x199_v7_t2 window_x199 1.0
 x199_v7_t2 bottleneck_x199 1.0
 x200_v7_t2 obj 0.04880465227308063
 x200_v7_t2 one_v7 1.0
 x200_v7_t2 teammax_t2 1.0
 x200_v7_t2 teammin_t2 -1.0
 x200_v7_t2 slots_t2 -1.0
 x200_v7_t2 window_x200 1.0
 x200_v7_t2 bottleneck_x200 0.7512533104571701
 x201_v7_t2 obj 0.04676487651037479
 x201_v7_t2 one_v7 1.0
 x201_v7_t2 teammax_t2 1.0
 x201_v7_t2 teammin_t2 -1.0
 x201_v7_t2 slots_t2 -1.0
 x201_v7_t2 window_x201 1.0
 x201_v7_t2 bottleneck_x201 0.7071381950995693
 x202_v7_t2 obj 0.04555733900700234
 x202_v7_t2 one_v7 1.0
 x202_v7_t2 teammax_t2 1.0
 x202_v7_t2 teammin_t2 -1.0
 x202_v7_t2 slots_t2 -1.0
 x202_v7_t2 window_x202 1.0
 x202_v7_t2 bottleneck_x202 0.6880032159236786
 x203_v7_t2 obj 0.0417069681216
 x203_v7_t2 one_v7 1.0
 x203_v7_t2 teammax_t2 1.0
 x203_v7_t2 teammin_t2 -1.0
 x203_v7_t2 slots_t2 -1.0
 x203_v7_t2 window_x203 1.0
 x203_v7_t2 bottleneck_x203 0.7022972317978716
 x204_v7_t2 obj 0.04107647991273131
 x204_v7_t2 one_v7 1.0
 x204_v7_t2 teammax_t2 1.0
 x204_v7_t2 teammin_t2 -1.0
 x204_v7_t2 slots_t2 -1.0
 x204_v7_t2 window_x204 1.0
 x204_v7_t2 bottleneck_x204 0.735293558854832
 x205_v8_t2 obj 0.05166452677147791
 x205_v8_t2 one_v8 1.0
 x205_v8_t2 teammax_t2 1.0
 x205_v8_t2 teammin_t2 -1.0
 x205_v8_t2 slots_t2 -1.0
 x205_v8_t2 window_x205 1.0
 x205_v8_t2 bottleneck_x205 0.4862285084138884
 x206_v8_t2 obj 0.21124394620590303
 x206_v8_t2 one_v8 1.0
 x206_v8_t2 teammax_t2 1.0
 x206_v8_t2 teammin_t2 -1.0
 x206_v8_t2 slots_t2 -1.0
 x206_v8_t2 window_x206 1.0
 x206_v8_t2 bottleneck_x206 0.5649523285432517
 x207_v8_t2 obj 0.09508859028863302
 x207_v8_t2 one_v8 1.0
 x207_v8_t2 teammax_t2 1.0
 x207_v8_t2 teammin_t2 -1.0
 x207_v8_t2 slots_t2 -1.0
 x207_v8_t2 window_x207 1.0
 x207_v8_t2 bottleneck_x207 0.5043214965563424
 x208_v8_t2 obj 0.07443189429158333
 x208_v8_t2 one_v8 1.0
 x208_v8_t2 teammax_t2 1.0
 x208_v8_t2 teammin_t2 -1.0
 x208_v8_t2 slots_t2 -1.0
 x208_v8_t2 window_x208 1.0
 x208_v8_t2 bottleneck_x208 0.4893603509434957
 x209_v8_t2 obj 0.06177558427408194
 x209_v8_t2 one_v8 1.0
 x209_v8_t2 teammax_t2 1.0
 x209_v8_t2 teammin_t2 -1.0
 x209_v8_t2 slots_t2 -1.0
 x209_v8_t2 window_x209 1.0
 x209_v8_t2 bottleneck_x209 0.4830966463931571
 x210_v8_t2 obj 0.045946629319054896
 x210_v8_t2 one_v8 1.0
 x210_v8_t2 teammax_t2 1.0
 x210_v8_t2 teammin_t2 -1.0
 x210_v8_t2 slots_t2 -1.0
 x210_v8_t2 window_x210 1.0
 x210_v8_t2 bottleneck_x210 0.5151402663296752
 x211_v8_t2 obj 0.04386936333436481
 x211_v8_t2 one_v8 1.0
 x211_v8_t2 teammax_t2 1.0
 x211_v8_t2 teammin_t2 -1.0
 x211_v8_t2 slots_t2 -1.0
 x211_v8_t2 window_x211 1.0
 x211_v8_t2 bottleneck_x211 0.5741343519952897
 x212_v9_t2 obj 0.05532954952297334
 x212_v9_t2 one_v9 1.0
 x212_v9_t2 teammax_t2 1.0
 x212_v9_t2 teammin_t2 -1.0
 x212_v9_t2 slots_t2 -1.0
 x212_v9_t2 window_x212 1.0
 x212_v9_t2 bottleneck_x212 0.15837400054536932
 x213_v9_t2 obj 0.0447837965523073
 x213_v9_t2 one_v9 1.0
 x213_v9_t2 teammax_t2 1.0
 x213_v9_t2 teammin_t2 -1.0
 x213_v9_t2 slots_t2 -1.0
 x213_v9_t2 window_x213 1.0
 x213_v9_t2 bottleneck_x213 0.2350387957038144
 x214_v9_t2 obj 0.043370982123528364
 x214_v9_t2 one_v9 1.0
 x214_v9_t2 teammax_t2 1.0
 x214_v9_t2 teammin_t2 -1.0
 x214_v9_t2 slots_t2 -1.0
 x214_v9_t2 window_x214 1.0
 x214_v9_t2 bottleneck_x214 0.18682572819016072
 x215_v9_t2 obj 0.12246988053426909
 x215_v9_t2 one_v9 1.0
 x215_v9_t2 teammax_t2 1.0
 x215_v9_t2 teammin_t2 -1.0
 x215_v9_t2 slots_t2 -1.0
 x215_v9_t2 window_x215 1.0
 x215_v9_t2 bottleneck_x215 0.15203714120769746
 x216_v9_t2 obj 0.39273818911365005
 x216_v9_t2 one_v9 1.0
 x216_v9_t2 teammax_t2 1.0
 x216_v9_t2 teammin_t2 -1.0
 x216_v9_t2 slots_t2 -1.0
 x216_v9_t2 window_x216 1.0
 x216_v9_t2 bottleneck_x216 0.173480778696767
 x217_v0_t0 obj 0.24043256175287908
 x217_v0_t0 one_v0 1.0
 x217_v0_t0 teammax_t0 1.0
 x217_v0_t0 teammin_t0 -1.0
 x217_v0_t0 slots_t0 -1.0
 x217_v0_t0 window_x217 1.0
 x217_v0_t0 bottleneck_x217 0.9099341129970994
 x218_v0_t0 obj 0.24231786731544533
 x218_v0_t0 one_v0 1.0
 x218_v0_t0 teammax_t0 1.0
 x218_v0_t0 teammin_t0 -1.0
 x218_v0_t0 slots_t0 -1.0
 x218_v0_t0 window_x218 1.0
 x218_v0_t0 bottleneck_x218 0.9100516040157526
 x219_v0_t0 obj 0.2425180588746553
 x219_v0_t0 one_v0 1.0
 x219_v0_t0 teammax_t0 1.0
 x219_v0_t0 teammin_t0 -1.0
 x219_v0_t0 slots_t0 -1.0
 x219_v0_t0 window_x219 1.0
 x219_v0_t0 bottleneck_x219 0.9100409751455449
 x220_v0_t0 obj 0.23630380296765718
 x220_v0_t0 one_v0 1.0
 x220_v0_t0 teammax_t0 1.0
 x220_v0_t0 teammin_t0 -1.0
 x220_v0_t0 slots_t0 -1.0
 x220_v0_t0 window_x220 1.0
 x220_v0_t0 bottleneck_x220 0.9156621084042297
 x221_v0_t0 obj 0.2378422500548816
 x221_v0_t0 one_v0 1.0
 x221_v0_t0 teammax_t0 1.0
 x221_v0_t0 teammin_t0 -1.0
 x221_v0_t0 slots_t0 -1.0
 x221_v0_t0 window_x221 1.0
 x221_v0_t0 bottleneck_x221 0.9157188356609628
 x222_v1_t0 obj 0.14154590733719108
 x222_v1_t0 one_v1 1.0
 x222_v1_t0 teammax_t0 1.0
 x222_v1_t0 teammin_t0 -1.0
 x222_v1_t0 slots_t0 -1.0
 x222_v1_t0 window_x222 1.0
 x222_v1_t0 bottleneck_x222 0.6077646328810393
 x223_v1_t0 obj 0.14154590733719108
 x223_v1_t0 one_v1 1.0
 x223_v1_t0 teammax_t0 1.0
 x223_v1_t0 teammin_t0 -1.0
 x223_v1_t0 slots_t0 -1.0
 x223_v1_t0 window_x223 1.0
 x223_v1_t0 bottleneck_x223 0.6077646328810393
 x224_v1_t0 obj 0.16045266783616421
 x224_v1_t0 one_v1 1.0
 x224_v1_t0 teammax_t0 1.0
 x224_v1_t0 teammin_t0 -1.0
 x224_v1_t0 slots_t0 -1.0
 x224_v1_t0 window_x224 1.0
 x224_v1_t0 bottleneck_x224 0.6163337873318809
 x225_v1_t0 obj 0.14912361666745788
 x225_v1_t0 one_v1 1.0
 x225_v1_t0 teammax_t0 1.0
 x225_v1_t0 teammin_t0 -1.0
 x225_v1_t0 slots_t0 -1.0
 x225_v1_t0 window_x225 1.0
 x225_v1_t0 bottleneck_x225 0.6536756070130795
 x226_v1_t0 obj 0.1289959178955949
 x226_v1_t0 one_v1 1.0
 x226_v1_t0 teammax_t0 1.0
 x226_v1_t0 teammin_t0 -1.0
 x226_v1_t0 slots_t0 -1.0
 x226_v1_t0 window_x226 1.0
 x226_v1_t0 bottleneck_x226 0.6745230893623793
 x227_v2_t0 obj 0.12485553563613988
 x227_v2_t0 one_v2 1.0
 x227_v2_t0 teammax_t0 1.0
 x227_v2_t0 teammin_t0 -1.0
 x227_v2_t0 slots_t0 -1.0
 x227_v2_t0 window_x227 1.0
 x227_v2_t0 bottleneck_x227 0.46564532266870884
 x228_v2_t0 obj 0.14743462464039622
 x228_v2_t0 one_v2 1.0
 x228_v2_t0 teammax_t0 1.0
 x228_v2_t0 teammin_t0 -1.0
 x228_v2_t0 slots_t0 -1.0
 x228_v2_t0 window_x228 1.0
 x228_v2_t0 bottleneck_x228 0.48849013866065827
 x229_v2_t0 obj 0.14747340073267834
 x229_v2_t0 one_v2 1.0
 x229_v2_t0 teammax_t0 1.0
 x229_v2_t0 teammin_t0 -1.0
 x229_v2_t0 slots_t0 -1.0
 x229_v2_t0 window_x229 1.0
 x229_v2_t0 bottleneck_x229 0.4885206714253572
 x230_v2_t0 obj 0.12560045404611941
 x230_v2_t0 one_v2 1.0
 x230_v2_t0 teammax_t0 1.0
 x230_v2_t0 teammin_t0 -1.0
 x230_v2_t0 slots_t0 -1.0
 x230_v2_t0 window_x230 1.0
 x230_v2_t0 bottleneck_x230 0.5048733312374691
 x231_v2_t0 obj 0.13516805735627738
 x231_v2_t0 one_v2 1.0
 x231_v2_t0 teammax_t0 1.0
 x231_v2_t0 teammin_t0 -1.0
 x231_v2_t0 slots_t0 -1.0
 x231_v2_t0 window_x231 1.0
 x231_v2_t0 bottleneck_x231 0.511556296800749
 x232_v3_t0 obj 0.1993033809529813
 x232_v3_t0 one_v3 1.0
 x232_v3_t0 teammax_t0 1.0
 x232_v3_t0 teammin_t0 -1.0
 x232_v3_t0 slots_t0 -1.0
 x232_v3_t0 window_x232 1.0
 x232_v3_t0 bottleneck_x232 0.6028235179619648
 x233_v3_t0 obj 0.15734372340780464
 x233_v3_t0 one_v3 1.0
 x233_v3_t0 teammax_t0 1.0
 x233_v3_t0 teammin_t0 -1.0
 x233_v3_t0 slots_t0 -1.0
 x233_v3_t0 window_x233 1.0
 x233_v3_t0 bottleneck_x233 0.6635177738655356
 x234_v3_t0 obj 0.13415645809473364
 x234_v3_t0 one_v3 1.0
 x234_v3_t0 teammax_t0 1.0
 x234_v3_t0 teammin_t0 -1.0
 x234_v3_t0 slots_t0 -1.0
 x234_v3_t0 window_x234 1.0
 x234_v3_t0 bottleneck_x234 0.6854742225149705
 x235_v3_t0 obj 0.191916639782049
 x235_v3_t0 one_v3 1.0
 x235_v3_t0 teammax_t0 1.0
 x235_v3_t0 teammin_t0 -1.0
 x235_v3_t0 slots_t0 -1.0
 x235_v3_t0 window_x235 1.0
 x235_v3_t0 bottleneck_x235 0.6534795750573346
 x236_v3_t0 obj 0.15961478239284727
 x236_v3_t0 one_v3 1.0
 x236_v3_t0 teammax_t0 1.0
 x236_v3_t0 teammin_t0 -1.0
 x236_v3_t0 slots_t0 -1.0
 x236_v3_t0 window_x236 1.0
 x236_v3_t0 bottleneck_x236 0.6957605748665657
 x237_v4_t0 obj 0.16512340757474778
 x237_v4_t0 one_v4 1.0
 x237_v4_t0 teammax_t0 1.0
 x237_v4_t0 teammin_t0 -1.0
 x237_v4_t0 slots_t0 -1.0
 x237_v4_t0 window_x237 1.0
 x237_v4_t0 bottleneck_x237 0.37927363329429054
 x238_v4_t0 obj 0.25224901896257224
 x238_v4_t0 one_v4 1.0
 x238_v4_t0 teammax_t0 1.0
 x238_v4_t0 teammin_t0 -1.0
 x238_v4_t0 slots_t0 -1.0
 x238_v4_t0 window_x238 1.0
 x238_v4_t0 bottleneck_x238 0.34660503309176205
 x239_v4_t0 obj 0.15833660396836013
 x239_v4_t0 one_v4 1.0
 x239_v4_t0 teammax_t0 1.0
 x239_v4_t0 teammin_t0 -1.0
 x239_v4_t0 slots_t0 -1.0
 x239_v4_t0 window_x239 1.0
 x239_v4_t0 bottleneck_x239 0.3771845249606572
 x240_v4_t0 obj 0.2522490189625723
 x240_v4_t0 one_v4 1.0
 x240_v4_t0 teammax_t0 1.0
 x240_v4_t0 teammin_t0 -1.0
 x240_v4_t0 slots_t0 -1.0
 x240_v4_t0 window_x240 1.0
 x240_v4_t0 bottleneck_x240 0.34660503309176205
 x241_v4_t0 obj 0.17926325694359613
 x241_v4_t0 one_v4 1.0
 x241_v4_t0 teammax_t0 1.0
 x241_v4_t0 teammin_t0 -1.0
 x241_v4_t0 slots_t0 -1.0
 x241_v4_t0 window_x241 1.0
 x241_v4_t0 bottleneck_x241 0.42518460742633063
 x242_v5_t0 obj 0.19943272608687101
 x242_v5_t0 one_v5 1.0
 x242_v5_t0 teammax_t0 1.0
 x242_v5_t0 teammin_t0 -1.0
 x242_v5_t0 slots_t0 -1.0
 x242_v5_t0 window_x242 1.0
 x242_v5_t0 bottleneck_x242 0.5089281012584702
 x243_v5_t0 obj 0.19943272608687101
 x243_v5_t0 one_v5 1.0
 x243_v5_t0 teammax_t0 1.0
 x243_v5_t0 teammin_t0 -1.0
 x243_v5_t0 slots_t0 -1.0
 x243_v5_t0 window_x243 1.0
 x243_v5_t0 bottleneck_x243 0.5089281012584702
 x244_v5_t0 obj 0.2290051291722499
 x244_v5_t0 one_v5 1.0
 x244_v5_t0 teammax_t0 1.0
 x244_v5_t0 teammin_t0 -1.0
 x244_v5_t0 slots_t0 -1.0
 x244_v5_t0 window_x244 1.0
 x244_v5_t0 bottleneck_x244 0.5246679538854365
 x245_v5_t0 obj 0.2110561615849921
 x245_v5_t0 one_v5 1.0
 x245_v5_t0 teammax_t0 1.0
 x245_v5_t0 teammin_t0 -1.0
 x245_v5_t0 slots_t0 -1.0
 x245_v5_t0 window_x245 1.0
 x245_v5_t0 bottleneck_x245 0.5548390753905104
 x246_v5_t0 obj 0.18018231855357517
 x246_v5_t0 one_v5 1.0
 x246_v5_t0 teammax_t0 1.0
 x246_v5_t0 teammin_t0 -1.0
 x246_v5_t0 slots_t0 -1.0
 x246_v5_t0 window_x246 1.0
 x246_v5_t0 bottleneck_x246 0.5756865577398101
 x247_v6_t0 obj 0.1506792329235021
 x247_v6_t0 one_v6 1.0
 x247_v6_t0 teammax_t0 1.0
 x247_v6_t0 teammin_t0 -1.0
 x247_v6_t0 slots_t0 -1.0
 x247_v6_t0 window_x247 1.0
 x247_v6_t0 bottleneck_x247 0.5636092553862484
 x248_v6_t0 obj 0.12340705757006103
 x248_v6_t0 one_v6 1.0
 x248_v6_t0 teammax_t0 1.0
 x248_v6_t0 teammin_t0 -1.0
 x248_v6_t0 slots_t0 -1.0
 x248_v6_t0 window_x248 1.0
 x248_v6_t0 bottleneck_x248 0.6307412250536976
 x249_v6_t0 obj 0.10522938661475227
 x249_v6_t0 one_v6 1.0
 x249_v6_t0 teammax_t0 1.0
 x249_v6_t0 teammin_t0 -1.0
 x249_v6_t0 slots_t0 -1.0
 x249_v6_t0 window_x249 1.0
 x249_v6_t0 bottleneck_x249 0.6526976737031325
 x250_v6_t0 obj 0.15051051670295632
 x250_v6_t0 one_v6 1.0
 x250_v6_t0 teammax_t0 1.0
 x250_v6_t0 teammin_t0 -1.0
 x250_v6_t0 slots_t0 -1.0
 x250_v6_t0 window_x250 1.0
 x250_v6_t0 bottleneck_x250 0.6207030262454966
 x251_v6_t0 obj 0.12492645707913055
 x251_v6_t0 one_v6 1.0
 x251_v6_t0 teammax_t0 1.0
 x251_v6_t0 teammin_t0 -1.0
 x251_v6_t0 slots_t0 -1.0
 x251_v6_t0 window_x251 1.0
 x251_v6_t0 bottleneck_x251 0.6576711189418686
 x252_v7_t0 obj 0.0970671885313844
 x252_v7_t0 one_v7 1.0
 x252_v7_t0 teammax_t0 1.0
 x252_v7_t0 teammin_t0 -1.0
 x252_v7_t0 slots_t0 -1.0
 x252_v7_t0 window_x252 1.0
 x252_v7_t0 bottleneck_x252 0.5370681862938279
 x253_v7_t0 obj 0.11508127873484462
 x253_v7_t0 one_v7 1.0
 x253_v7_t0 teammax_t0 1.0
 x253_v7_t0 teammin_t0 -1.0
 x253_v7_t0 slots_t0 -1.0
 x253_v7_t0 window_x253 1.0
 x253_v7_t0 bottleneck_x253 0.547300488974505
 x254_v7_t0 obj 0.11511588533261712
 x254_v7_t0 one_v7 1.0
 x254_v7_t0 teammax_t0 1.0
 x254_v7_t0 teammin_t0 -1.0
 x254_v7_t0 slots_t0 -1.0
 x254_v7_t0 window_x254 1.0
 x254_v7_t0 bottleneck_x254 0.549389114061903
 x255_v7_t0 obj 0.09799505571191935
 x255_v7_t0 one_v7 1.0
 x255_v7_t0 teammax_t0 1.0
 x255_v7_t0 teammin_t0 -1.0
 x255_v7_t0 slots_t0 -1.0
 x255_v7_t0 window_x255 1.0
 x255_v7_t0 bottleneck_x255 0.571345562711338
 x256_v7_t0 obj 0.11455658421649843
 x256_v7_t0 one_v7 1.0
 x256_v7_t0 teammax_t0 1.0
 x256_v7_t0 teammin_t0 -1.0
 x256_v7_t0 slots_t0 -1.0
 x256_v7_t0 window_x256 1.0
 x256_v7_t0 bottleneck_x256 0.5599435350504762
 x257_v8_t0 obj 0.13493182846202947
 x257_v8_t0 one_v8 1.0
 x257_v8_t0 teammax_t0 1.0
 x257_v8_t0 teammin_t0 -1.0
 x257_v8_t0 slots_t0 -1.0
 x257_v8_t0 window_x257 1.0
 x257_v8_t0 bottleneck_x257 0.48046013230091766
 x258_v8_t0 obj 0.239699928586249
 x258_v8_t0 one_v8 1.0
 x258_v8_t0 teammax_t0 1.0
 x258_v8_t0 teammin_t0 -1.0
 x258_v8_t0 slots_t0 -1.0
 x258_v8_t0 window_x258 1.0
 x258_v8_t0 bottleneck_x258 0.4019584582246737
 x259_v8_t0 obj 0.133353015666264
 x259_v8_t0 one_v8 1.0
 x259_v8_t0 teammax_t0 1.0
 x259_v8_t0 teammin_t0 -1.0
 x259_v8_t0 slots_t0 -1.0
 x259_v8_t0 window_x259 1.0
 x259_v8_t0 bottleneck_x259 0.4898653721918232
 x260_v8_t0 obj 0.162239597110534
 x260_v8_t0 one_v8 1.0
 x260_v8_t0 teammax_t0 1.0
 x260_v8_t0 teammin_t0 -1.0
 x260_v8_t0 slots_t0 -1.0
 x260_v8_t0 window_x260 1.0
 x260_v8_t0 bottleneck_x260 0.4798271733836222
 x261_v8_t0 obj 0.1439552849671498
 x261_v8_t0 one_v8 1.0
 x261_v8_t0 teammax_t0 1.0
 x261_v8_t0 teammin_t0 -1.0
 x261_v8_t0 slots_t0 -1.0
 x261_v8_t0 window_x261 1.0
 x261_v8_t0 bottleneck_x261 0.5263711064329578
 x262_v9_t0 obj 0.16367945507720819
 x262_v9_t0 one_v9 1.0
 x262_v9_t0 teammax_t0 1.0
 x262_v9_t0 teammin_t0 -1.0
 x262_v9_t0 slots_t0 -1.0
 x262_v9_t0 window_x262 1.0
 x262_v9_t0 bottleneck_x262 0.9308906338167509
 x263_v9_t0 obj 0.16279043260768525
 x263_v9_t0 one_v9 1.0
 x263_v9_t0 teammax_t0 1.0
 x263_v9_t0 teammin_t0 -1.0
 x263_v9_t0 slots_t0 -1.0
 x263_v9_t0 window_x263 1.0
 x263_v9_t0 bottleneck_x263 0.9417202217654328
 x264_v9_t0 obj 0.22117050476849373
 x264_v9_t0 one_v9 1.0
 x264_v9_t0 teammax_t0 1.0
 x264_v9_t0 teammin_t0 -1.0
 x264_v9_t0 slots_t0 -1.0
 x264_v9_t0 window_x264 1.0
 x264_v9_t0 bottleneck_x264 0.8982220336142224
 x265_v9_t0 obj 0.16325738325609385
 x265_v9_t0 one_v9 1.0
 x265_v9_t0 teammax_t0 1.0
 x265_v9_t0 teammin_t0 -1.0
 x265_v9_t0 slots_t0 -1.0
 x265_v9_t0 window_x265 1.0
 x265_v9_t0 bottleneck_x265 0.9437445435874898
 x266_v9_t0 obj 0.438510371729384
 x266_v9_t0 one_v9 1.0
 x266_v9_t0 teammax_t0 1.0
 x266_v9_t0 teammin_t0 -1.0
 x266_v9_t0 slots_t0 -1.0
 x266_v9_t0 window_x266 1.0
 x266_v9_t0 bottleneck_x266 0.7402149053018036
 x267_v0_t1 obj 0.033392513355240676
 x267_v0_t1 one_v0 1.0
 x267_v0_t1 teammax_t1 1.0
 x267_v0_t1 teammin_t1 -1.0
 x267_v0_t1 slots_t1 -1.0
 x267_v0_t1 window_x267 1.0
 x267_v0_t1 bottleneck_x267 0.25592582717346846
 x268_v0_t1 obj 0.04153917283334679
 x268_v0_t1 one_v0 1.0
 x268_v0_t1 teammax_t1 1.0
 x268_v0_t1 teammin_t1 -1.0
 x268_v0_t1 slots_t1 -1.0
 x268_v0_t1 window_x268 1.0
 x268_v0_t1 bottleneck_x268 0.2579340309135345
 x269_v0_t1 obj 0.040306603946052684
 x269_v0_t1 one_v0 1.0
 x269_v0_t1 teammax_t1 1.0
 x269_v0_t1 teammin_t1 -1.0
 x269_v0_t1 slots_t1 -1.0
 x269_v0_t1 window_x269 1.0
 x269_v0_t1 bottleneck_x269 0.2605507985427318
 x270_v0_t1 obj 0.04219190950861896
 x270_v0_t1 one_v0 1.0
 x270_v0_t1 teammax_t1 1.0
 x270_v0_t1 teammin_t1 -1.0
 x270_v0_t1 slots_t1 -1.0
 x270_v0_t1 window_x270 1.0
 x270_v0_t1 bottleneck_x270 0.2606682895613848
 x271_v0_t1 obj 0.04851814210329862
 x271_v0_t1 one_v0 1.0
 x271_v0_t1 teammax_t1 1.0
 x271_v0_t1 teammin_t1 -1.0
 x271_v0_t1 slots_t1 -1.0
 x271_v0_t1 window_x271 1.0
 x271_v0_t1 bottleneck_x271 0.359979646475353
 x272_v1_t1 obj 0.01877018329489973
 x272_v1_t1 one_v1 1.0
 x272_v1_t1 teammax_t1 1.0
 x272_v1_t1 teammin_t1 -1.0
 x272_v1_t1 slots_t1 -1.0
 x272_v1_t1 window_x272 1.0
 x272_v1_t1 bottleneck_x272 0.18785935128481893
 x273_v1_t1 obj 0.01877018329489973
 x273_v1_t1 one_v1 1.0
 x273_v1_t1 teammax_t1 1.0
 x273_v1_t1 teammin_t1 -1.0
 x273_v1_t1 slots_t1 -1.0
 x273_v1_t1 window_x273 1.0
 x273_v1_t1 bottleneck_x273 0.18785935128481893
 x274_v1_t1 obj 0.025158305820291386
 x274_v1_t1 one_v1 1.0
 x274_v1_t1 teammax_t1 1.0
 x274_v1_t1 teammin_t1 -1.0
 x274_v1_t1 slots_t1 -1.0
 x274_v1_t1 window_x274 1.0
 x274_v1_t1 bottleneck_x274 0.25733955691074234
 x275_v1_t1 obj 0.025860510542560687
 x275_v1_t1 one_v1 1.0
 x275_v1_t1 teammax_t1 1.0
 x275_v1_t1 teammin_t1 -1.0
 x275_v1_t1 slots_t1 -1.0
 x275_v1_t1 window_x275 1.0
 x275_v1_t1 bottleneck_x275 0.27194420274614955
 x276_v1_t1 obj 0.01877018329489973
 x276_v1_t1 one_v1 1.0
 x276_v1_t1 teammax_t1 1.0
 x276_v1_t1 teammin_t1 -1.0
 x276_v1_t1 slots_t1 -1.0
 x276_v1_t1 window_x276 1.0
 x276_v1_t1 bottleneck_x276 0.18785935128481893
 x277_v2_t1 obj 0.010596450255473728
 x277_v2_t1 one_v2 1.0
 x277_v2_t1 teammax_t1 1.0
 x277_v2_t1 teammin_t1 -1.0
 x277_v2_t1 slots_t1 -1.0
 x277_v2_t1 window_x277 1.0
 x277_v2_t1 bottleneck_x277 0.4138719426235338
 x278_v2_t1 obj 0.009223378175792659
 x278_v2_t1 one_v2 1.0
 x278_v2_t1 teammax_t1 1.0
 x278_v2_t1 teammin_t1 -1.0
 x278_v2_t1 slots_t1 -1.0
 x278_v2_t1 window_x278 1.0
 x278_v2_t1 bottleneck_x278 0.44601957862326164
 x279_v2_t1 obj 0.009577027665344727
 x279_v2_t1 one_v2 1.0
 x279_v2_t1 teammax_t1 1.0
 x279_v2_t1 teammin_t1 -1.0
 x279_v2_t1 slots_t1 -1.0
 x279_v2_t1 window_x279 1.0
 x279_v2_t1 bottleneck_x279 0.4473387076004691
 x280_v2_t1 obj 0.009710700286457744
 x280_v2_t1 one_v2 1.0
 x280_v2_t1 teammax_t1 1.0
 x280_v2_t1 teammin_t1 -1.0
 x280_v2_t1 slots_t1 -1.0
 x280_v2_t1 window_x280 1.0
 x280_v2_t1 bottleneck_x280 0.4479226136923152
 x281_v2_t1 obj 0.010596450255473728
 x281_v2_t1 one_v2 1.0
 x281_v2_t1 teammax_t1 1.0
 x281_v2_t1 teammin_t1 -1.0
 x281_v2_t1 slots_t1 -1.0
 x281_v2_t1 window_x281 1.0
 x281_v2_t1 bottleneck_x281 0.4138719426235338
 x282_v3_t1 obj 0.0029461322874125
 x282_v3_t1 one_v3 1.0
 x282_v3_t1 teammax_t1 1.0
 x282_v3_t1 teammin_t1 -1.0
 x282_v3_t1 slots_t1 -1.0
 x282_v3_t1 window_x282 1.0
 x282_v3_t1 bottleneck_x282 0.19910332168823808
 x283_v3_t1 obj 0.0033255115966580634
 x283_v3_t1 one_v3 1.0
 x283_v3_t1 teammax_t1 1.0
 x283_v3_t1 teammin_t1 -1.0
 x283_v3_t1 slots_t1 -1.0
 x283_v3_t1 window_x283 1.0
 x283_v3_t1 bottleneck_x283 0.20996115017838327
 x284_v3_t1 obj 0.0029461322874125
 x284_v3_t1 one_v3 1.0
 x284_v3_t1 teammax_t1 1.0
 x284_v3_t1 teammin_t1 -1.0
 x284_v3_t1 slots_t1 -1.0
 x284_v3_t1 window_x284 1.0
 x284_v3_t1 bottleneck_x284 0.19910332168823808
 x285_v3_t1 obj 0.006488252206606453
 x285_v3_t1 one_v3 1.0
 x285_v3_t1 teammax_t1 1.0
 x285_v3_t1 teammin_t1 -1.0
 x285_v3_t1 slots_t1 -1.0
 x285_v3_t1 window_x285 1.0
 x285_v3_t1 bottleneck_x285 0.2938440537327729
 x286_v3_t1 obj 0.0029461322874125
 x286_v3_t1 one_v3 1.0
 x286_v3_t1 teammax_t1 1.0
 x286_v3_t1 teammin_t1 -1.0
 x286_v3_t1 slots_t1 -1.0
 x286_v3_t1 window_x286 1.0
 x286_v3_t1 bottleneck_x286 0.19910332168823808
 x287_v4_t1 obj 0.07355503084253928
 x287_v4_t1 one_v4 1.0
 x287_v4_t1 teammax_t1 1.0
 x287_v4_t1 teammin_t1 -1.0
 x287_v4_t1 slots_t1 -1.0
 x287_v4_t1 window_x287 1.0
 x287_v4_t1 bottleneck_x287 0.6079943066232861
 x288_v4_t1 obj 0.07383640522184977
 x288_v4_t1 one_v4 1.0
 x288_v4_t1 teammax_t1 1.0
 x288_v4_t1 teammin_t1 -1.0
 x288_v4_t1 slots_t1 -1.0
 x288_v4_t1 window_x288 1.0
 x288_v4_t1 bottleneck_x288 0.6183895147399417
 x289_v4_t1 obj 0.07441207254627413
 x289_v4_t1 one_v4 1.0
 x289_v4_t1 teammax_t1 1.0
 x289_v4_t1 teammin_t1 -1.0
 x289_v4_t1 slots_t1 -1.0
 x289_v4_t1 window_x289 1.0
 x289_v4_t1 bottleneck_x289 0.6224075460818604
 x290_v4_t1 obj 0.07486533037584592
 x290_v4_t1 one_v4 1.0
 x290_v4_t1 teammax_t1 1.0
 x290_v4_t1 teammin_t1 -1.0
 x290_v4_t1 slots_t1 -1.0
 x290_v4_t1 window_x290 1.0
 x290_v4_t1 bottleneck_x290 0.6225989524586935
 x291_v4_t1 obj 0.0751467047551564
 x291_v4_t1 one_v4 1.0
 x291_v4_t1 teammax_t1 1.0
 x291_v4_t1 teammin_t1 -1.0
 x291_v4_t1 slots_t1 -1.0
 x291_v4_t1 window_x291 1.0
 x291_v4_t1 bottleneck_x291 0.6329941605753489
 x292_v5_t1 obj 0.02533772807327743
 x292_v5_t1 one_v5 1.0
 x292_v5_t1 teammax_t1 1.0
 x292_v5_t1 teammin_t1 -1.0
 x292_v5_t1 slots_t1 -1.0
 x292_v5_t1 window_x292 1.0
 x292_v5_t1 bottleneck_x292 0.22103511484753144
 x293_v5_t1 obj 0.02533772807327743
 x293_v5_t1 one_v5 1.0
 x293_v5_t1 teammax_t1 1.0
 x293_v5_t1 teammin_t1 -1.0
 x293_v5_t1 slots_t1 -1.0
 x293_v5_t1 window_x293 1.0
 x293_v5_t1 bottleneck_x293 0.22103511484753144
 x294_v5_t1 obj 0.02533772807327743
 x294_v5_t1 one_v5 1.0
 x294_v5_t1 teammax_t1 1.0
 x294_v5_t1 teammin_t1 -1.0
 x294_v5_t1 slots_t1 -1.0
 x294_v5_t1 window_x294 1.0
 x294_v5_t1 bottleneck_x294 0.22103511484753144
 x295_v5_t1 obj 0.02533772807327743
 x295_v5_t1 one_v5 1.0
 x295_v5_t1 teammax_t1 1.0
 x295_v5_t1 teammin_t1 -1.0
 x295_v5_t1 slots_t1 -1.0
 x295_v5_t1 window_x295 1.0
 x295_v5_t1 bottleneck_x295 0.22103511484753144
 x296_v5_t1 obj 0.02533772807327743
 x296_v5_t1 one_v5 1.0
 x296_v5_t1 teammax_t1 1.0
 x296_v5_t1 teammin_t1 -1.0
 x296_v5_t1 slots_t1 -1.0
 x296_v5_t1 window_x296 1.0
 x296_v5_t1 bottleneck_x296 0.22103511484753144
 x297_v6_t1 obj 0.0022835582203775628
 x297_v6_t1 one_v6 1.0
 x297_v6_t1 teammax_t1 1.0
 x297_v6_t1 teammin_t1 -1.0
 x297_v6_t1 slots_t1 -1.0
 x297_v6_t1 window_x297 1.0
 x297_v6_t1 bottleneck_x297 0.16942500420744358
 x298_v6_t1 obj 0.0024033867635995083
 x298_v6_t1 one_v6 1.0
 x298_v6_t1 teammax_t1 1.0
 x298_v6_t1 teammin_t1 -1.0
 x298_v6_t1 slots_t1 -1.0
 x298_v6_t1 window_x298 1.0
 x298_v6_t1 bottleneck_x298 0.17187169425368612
 x299_v6_t1 obj 0.0046715702594270865
 x299_v6_t1 one_v6 1.0
 x299_v6_t1 teammax_t1 1.0
 x299_v6_t1 teammin_t1 -1.0
 x299_v6_t1 slots_t1 -1.0
 x299_v6_t1 window_x299 1.0
 x299_v6_t1 bottleneck_x299 0.2515739455571627
 x300_v6_t1 obj 0.004882819217077567
 x300_v6_t1 one_v6 1.0
 x300_v6_t1 teammax_t1 1.0
 x300_v6_t1 teammin_t1 -1.0
 x300_v6_t1 slots_t1 -1.0
 x300_v6_t1 window_x300 1.0
 x300_v6_t1 bottleneck_x300 0.25575459780807575
 x301_v6_t1 obj 0.002847940913784609
 x301_v6_t1 one_v6 1.0
 x301_v6_t1 teammax_t1 1.0
 x301_v6_t1 teammin_t1 -1.0
 x301_v6_t1 slots_t1 -1.0
 x301_v6_t1 window_x301 1.0
 x301_v6_t1 bottleneck_x301 0.31660969011656387
 x302_v7_t1 obj 0.003744365170874118
 x302_v7_t1 one_v7 1.0
 x302_v7_t1 teammax_t1 1.0
 x302_v7_t1 teammin_t1 -1.0
 x302_v7_t1 slots_t1 -1.0
 x302_v7_t1 window_x302 1.0
 x302_v7_t1 bottleneck_x302 0.29719228761997174
 x303_v7_t1 obj 0.006437878205533581
 x303_v7_t1 one_v7 1.0
 x303_v7_t1 teammax_t1 1.0
 x303_v7_t1 teammin_t1 -1.0
 x303_v7_t1 slots_t1 -1.0
 x303_v7_t1 window_x303 1.0
 x303_v7_t1 bottleneck_x303 0.4248490863697861
 x304_v7_t1 obj 0.011662798349921484
 x304_v7_t1 one_v7 1.0
 x304_v7_t1 teammax_t1 1.0
 x304_v7_t1 teammin_t1 -1.0
 x304_v7_t1 slots_t1 -1.0
 x304_v7_t1 window_x304 1.0
 x304_v7_t1 bottleneck_x304 0.42373378285209595
 x305_v7_t1 obj 0.011662798349921484
 x305_v7_t1 one_v7 1.0
 x305_v7_t1 teammax_t1 1.0
 x305_v7_t1 teammin_t1 -1.0
 x305_v7_t1 slots_t1 -1.0
 x305_v7_t1 window_x305 1.0
 x305_v7_t1 bottleneck_x305 0.42373378285209595
 x306_v7_t1 obj 0.007077938003748006
 x306_v7_t1 one_v7 1.0
 x306_v7_t1 teammax_t1 1.0
 x306_v7_t1 teammin_t1 -1.0
 x306_v7_t1 slots_t1 -1.0
 x306_v7_t1 window_x306 1.0
 x306_v7_t1 bottleneck_x306 0.47821443367962047
 x307_v8_t1 obj 0.006904419535693365
 x307_v8_t1 one_v8 1.0
 x307_v8_t1 teammax_t1 1.0
 x307_v8_t1 teammin_t1 -1.0
 x307_v8_t1 slots_t1 -1.0
 x307_v8_t1 window_x307 1.0
 x307_v8_t1 bottleneck_x307 0.17655256388785054
 x308_v8_t1 obj 0.006322268514230674
 x308_v8_t1 one_v8 1.0
 x308_v8_t1 teammax_t1 1.0
 x308_v8_t1 teammin_t1 -1.0
 x308_v8_t1 slots_t1 -1.0
 x308_v8_t1 window_x308 1.0
 x308_v8_t1 bottleneck_x308 0.2565579785751848
 x309_v8_t1 obj 0.008964821523858604
 x309_v8_t1 one_v8 1.0
 x309_v8_t1 teammax_t1 1.0
 x309_v8_t1 teammin_t1 -1.0
 x309_v8_t1 slots_t1 -1.0
 x309_v8_t1 window_x309 1.0
 x309_v8_t1 bottleneck_x309 0.34044088212957446
 x310_v8_t1 obj 0.01386722610464411
 x310_v8_t1 one_v8 1.0
 x310_v8_t1 teammax_t1 1.0
 x310_v8_t1 teammin_t1 -1.0
 x310_v8_t1 slots_t1 -1.0
 x310_v8_t1 window_x310 1.0
 x310_v8_t1 bottleneck_x310 0.415406456182605
 x311_v8_t1 obj 0.014065172949036265
 x311_v8_t1 one_v8 1.0
 x311_v8_t1 teammax_t1 1.0
 x311_v8_t1 teammin_t1 -1.0
 x311_v8_t1 slots_t1 -1.0
 x311_v8_t1 window_x311 1.0
 x311_v8_t1 bottleneck_x311 0.4241915754954215
 x312_v9_t1 obj 0.07261896641662484
 x312_v9_t1 one_v9 1.0
 x312_v9_t1 teammax_t1 1.0
 x312_v9_t1 teammin_t1 -1.0
 x312_v9_t1 slots_t1 -1.0
 x312_v9_t1 window_x312 1.0
 x312_v9_t1 bottleneck_x312 0.4310914711056732
 x313_v9_t1 obj 0.07219689459551049
 x313_v9_t1 one_v9 1.0
 x313_v9_t1 teammax_t1 1.0
 x313_v9_t1 teammin_t1 -1.0
 x313_v9_t1 slots_t1 -1.0
 x313_v9_t1 window_x313 1.0
 x313_v9_t1 bottleneck_x313 0.4439453808764122
 x314_v9_t1 obj 0.07348358583656187
 x314_v9_t1 one_v9 1.0
 x314_v9_t1 teammax_t1 1.0
 x314_v9_t1 teammin_t1 -1.0
 x314_v9_t1 slots_t1 -1.0
 x314_v9_t1 window_x314 1.0
 x314_v9_t1 bottleneck_x314 0.4456961169410804
 x315_v9_t1 obj 0.07306151401544751
 x315_v9_t1 one_v9 1.0
 x315_v9_t1 teammax_t1 1.0
 x315_v9_t1 teammin_t1 -1.0
 x315_v9_t1 slots_t1 -1.0
 x315_v9_t1 window_x315 1.0
 x315_v9_t1 bottleneck_x315 0.4585500267118195
 x316_v9_t1 obj 0.12315320197113401
 x316_v9_t1 one_v9 1.0
 x316_v9_t1 teammax_t1 1.0
 x316_v9_t1 teammin_t1 -1.0
 x316_v9_t1 slots_t1 -1.0
 x316_v9_t1 window_x316 1.0
 x316_v9_t1 bottleneck_x316 0.4234831264757056
 x317_v0_t2 obj 0.21245890101878664
 x317_v0_t2 one_v0 1.0
 x317_v0_t2 teammax_t2 1.0
 x317_v0_t2 teammin_t2 -1.0
 x317_v0_t2 slots_t2 -1.0
 x317_v0_t2 window_x317 1.0
 x317_v0_t2 bottleneck_x317 0.5937820047803833
 x318_v0_t2 obj 0.14006408619940894
 x318_v0_t2 one_v0 1.0
 x318_v0_t2 teammax_t2 1.0
 x318_v0_t2 teammin_t2 -1.0
 x318_v0_t2 slots_t2 -1.0
 x318_v0_t2 window_x318 1.0
 x318_v0_t2 bottleneck_x318 0.6392070987228241
 x319_v0_t2 obj 0.1419493917619752
 x319_v0_t2 one_v0 1.0
 x319_v0_t2 teammax_t2 1.0
 x319_v0_t2 teammin_t2 -1.0
 x319_v0_t2 slots_t2 -1.0
 x319_v0_t2 window_x319 1.0
 x319_v0_t2 bottleneck_x319 0.6393245897414772
 x320_v0_t2 obj 0.2207394088122475
 x320_v0_t2 one_v0 1.0
 x320_v0_t2 teammax_t2 1.0
 x320_v0_t2 teammin_t2 -1.0
 x320_v0_t2 slots_t2 -1.0
 x320_v0_t2 window_x320 1.0
 x320_v0_t2 bottleneck_x320 0.5961682360410009
 x321_v0_t2 obj 0.14870067382489688
 x321_v0_t2 one_v0 1.0
 x321_v0_t2 teammax_t2 1.0
 x321_v0_t2 teammin_t2 -1.0
 x321_v0_t2 slots_t2 -1.0
 x321_v0_t2 window_x321 1.0
 x321_v0_t2 bottleneck_x321 0.6367332967572383
 x322_v1_t2 obj 0.0688650952328765
 x322_v1_t2 one_v1 1.0
 x322_v1_t2 teammax_t2 1.0
 x322_v1_t2 teammin_t2 -1.0
 x322_v1_t2 slots_t2 -1.0
 x322_v1_t2 window_x322 1.0
 x322_v1_t2 bottleneck_x322 0.3653090516822452
 x323_v1_t2 obj 0.07927662636329583
 x323_v1_t2 one_v1 1.0
 x323_v1_t2 teammax_t2 1.0
 x323_v1_t2 teammin_t2 -1.0
 x323_v1_t2 slots_t2 -1.0
 x323_v1_t2 window_x323 1.0
 x323_v1_t2 bottleneck_x323 0.5365670091582133
 x324_v1_t2 obj 0.05374825688716861
 x324_v1_t2 one_v1 1.0
 x324_v1_t2 teammax_t2 1.0
 x324_v1_t2 teammin_t2 -1.0
 x324_v1_t2 slots_t2 -1.0
 x324_v1_t2 window_x324 1.0
 x324_v1_t2 bottleneck_x324 0.5863809505767066
 x325_v1_t2 obj 0.05389904868160573
 x325_v1_t2 one_v1 1.0
 x325_v1_t2 teammax_t2 1.0
 x325_v1_t2 teammin_t2 -1.0
 x325_v1_t2 slots_t2 -1.0
 x325_v1_t2 window_x325 1.0
 x325_v1_t2 bottleneck_x325 0.596776158693362
 x326_v1_t2 obj 0.060260932570243106
 x326_v1_t2 one_v1 1.0
 x326_v1_t2 teammax_t2 1.0
 x326_v1_t2 teammin_t2 -1.0
 x326_v1_t2 slots_t2 -1.0
 x326_v1_t2 window_x326 1.0
 x326_v1_t2 bottleneck_x326 0.6109255053342909
 x327_v2_t2 obj 0.11684446885109422
 x327_v2_t2 one_v2 1.0
 x327_v2_t2 teammax_t2 1.0
 x327_v2_t2 teammin_t2 -1.0
 x327_v2_t2 slots_t2 -1.0
 x327_v2_t2 window_x327 1.0
 x327_v2_t2 bottleneck_x327 0.8121835625205015
 x328_v2_t2 obj 0.11697814147220723
 x328_v2_t2 one_v2 1.0
 x328_v2_t2 teammax_t2 1.0
 x328_v2_t2 teammin_t2 -1.0
 x328_v2_t2 slots_t2 -1.0
 x328_v2_t2 window_x328 1.0
 x328_v2_t2 bottleneck_x328 0.8127674686123477
 x329_v2_t2 obj 0.09680656731428677
 x329_v2_t2 one_v2 1.0
 x329_v2_t2 teammax_t2 1.0
 x329_v2_t2 teammin_t2 -1.0
 x329_v2_t2 slots_t2 -1.0
 x329_v2_t2 window_x329 1.0
 x329_v2_t2 bottleneck_x329 0.834871195261926
 x330_v2_t2 obj 0.09694023993539978
 x330_v2_t2 one_v2 1.0
 x330_v2_t2 teammax_t2 1.0
 x330_v2_t2 teammin_t2 -1.0
 x330_v2_t2 slots_t2 -1.0
 x330_v2_t2 window_x330 1.0
 x330_v2_t2 bottleneck_x330 0.8354551013537722
 x331_v2_t2 obj 0.12550237098525485
 x331_v2_t2 one_v2 1.0
 x331_v2_t2 teammax_t2 1.0
 x331_v2_t2 teammin_t2 -1.0
 x331_v2_t2 slots_t2 -1.0
 x331_v2_t2 window_x331 1.0
 x331_v2_t2 bottleneck_x331 0.8263329091614305
 x332_v3_t2 obj 0.04703801797576722
 x332_v3_t2 one_v3 1.0
 x332_v3_t2 teammax_t2 1.0
 x332_v3_t2 teammin_t2 -1.0
 x332_v3_t2 slots_t2 -1.0
 x332_v3_t2 window_x332 1.0
 x332_v3_t2 bottleneck_x332 0.6216672455946155
 x333_v3_t2 obj 0.08972186980432935
 x333_v3_t2 one_v3 1.0
 x333_v3_t2 teammax_t2 1.0
 x333_v3_t2 teammin_t2 -1.0
 x333_v3_t2 slots_t2 -1.0
 x333_v3_t2 window_x333 1.0
 x333_v3_t2 bottleneck_x333 0.6568221993460911
 x334_v3_t2 obj 0.09053589473502471
 x334_v3_t2 one_v3 1.0
 x334_v3_t2 teammax_t2 1.0
 x334_v3_t2 teammin_t2 -1.0
 x334_v3_t2 slots_t2 -1.0
 x334_v3_t2 window_x334 1.0
 x334_v3_t2 bottleneck_x334 0.6725003539128651
 x335_v3_t2 obj 0.05056955080683398
 x335_v3_t2 one_v3 1.0
 x335_v3_t2 teammax_t2 1.0
 x335_v3_t2 teammin_t2 -1.0
 x335_v3_t2 slots_t2 -1.0
 x335_v3_t2 window_x335 1.0
 x335_v3_t2 bottleneck_x335 0.7003246432580825
 x336_v3_t2 obj 0.05333891803126616
 x336_v3_t2 one_v3 1.0
 x336_v3_t2 teammax_t2 1.0
 x336_v3_t2 teammin_t2 -1.0
 x336_v3_t2 slots_t2 -1.0
 x336_v3_t2 window_x336 1.0
 x336_v3_t2 bottleneck_x336 0.7066361407645844
 x337_v4_t2 obj 0.044121394002969015
 x337_v4_t2 one_v4 1.0
 x337_v4_t2 teammax_t2 1.0
 x337_v4_t2 teammin_t2 -1.0
 x337_v4_t2 slots_t2 -1.0
 x337_v4_t2 window_x337 1.0
 x337_v4_t2 bottleneck_x337 0.3230654876428843
 x338_v4_t2 obj 0.046194808048071044
 x338_v4_t2 one_v4 1.0
 x338_v4_t2 teammax_t2 1.0
 x338_v4_t2 teammin_t2 -1.0
 x338_v4_t2 slots_t2 -1.0
 x338_v4_t2 window_x338 1.0
 x338_v4_t2 bottleneck_x338 0.33403577126005074
 x339_v4_t2 obj 0.044121394002969015
 x339_v4_t2 one_v4 1.0
 x339_v4_t2 teammax_t2 1.0
 x339_v4_t2 teammin_t2 -1.0
 x339_v4_t2 slots_t2 -1.0
 x339_v4_t2 window_x339 1.0
 x339_v4_t2 bottleneck_x339 0.3230654876428843
 x340_v4_t2 obj 0.057464347342040305
 x340_v4_t2 one_v4 1.0
 x340_v4_t2 teammax_t2 1.0
 x340_v4_t2 teammin_t2 -1.0
 x340_v4_t2 slots_t2 -1.0
 x340_v4_t2 window_x340 1.0
 x340_v4_t2 bottleneck_x340 0.3462407138485387
 x341_v4_t2 obj 0.059171103680054155
 x341_v4_t2 one_v4 1.0
 x341_v4_t2 teammax_t2 1.0
 x341_v4_t2 teammin_t2 -1.0
 x341_v4_t2 slots_t2 -1.0
 x341_v4_t2 window_x341 1.0
 x341_v4_t2 bottleneck_x341 0.38602322529177735
 x342_v5_t2 obj 0.35488575762238256
 x342_v5_t2 one_v5 1.0
 x342_v5_t2 teammax_t2 1.0
 x342_v5_t2 teammin_t2 -1.0
 x342_v5_t2 slots_t2 -1.0
 x342_v5_t2 window_x342 1.0
 x342_v5_t2 bottleneck_x342 0.4360093370706272
 x343_v5_t2 obj 0.35488575762238256
 x343_v5_t2 one_v5 1.0
 x343_v5_t2 teammax_t2 1.0
 x343_v5_t2 teammin_t2 -1.0
 x343_v5_t2 slots_t2 -1.0
 x343_v5_t2 window_x343 1.0
 x343_v5_t2 bottleneck_x343 0.4360093370706272
 x344_v5_t2 obj 0.35488575762238256
 x344_v5_t2 one_v5 1.0
 x344_v5_t2 teammax_t2 1.0
 x344_v5_t2 teammin_t2 -1.0
 x344_v5_t2 slots_t2 -1.0
 x344_v5_t2 window_x344 1.0
 x344_v5_t2 bottleneck_x344 0.4360093370706272
 x345_v5_t2 obj 0.35488575762238256
 x345_v5_t2 one_v5 1.0
 x345_v5_t2 teammax_t2 1.0
 x345_v5_t2 teammin_t2 -1.0
 x345_v5_t2 slots_t2 -1.0
 x345_v5_t2 window_x345 1.0
 x345_v5_t2 bottleneck_x345 0.4360093370706272
 x346_v5_t2 obj 0.35488575762238256
 x346_v5_t2 one_v5 1.0
 x346_v5_t2 teammax_t2 1.0
 x346_v5_t2 teammin_t2 -1.0
 x346_v5_t2 slots_t2 -1.0
 x346_v5_t2 window_x346 1.0
 x346_v5_t2 bottleneck_x346 0.4360093370706272
 x347_v6_t2 obj 0.03658311621490073
 x347_v6_t2 one_v6 1.0
 x347_v6_t2 teammax_t2 1.0
 x347_v6_t2 teammin_t2 -1.0
 x347_v6_t2 slots_t2 -1.0
 x347_v6_t2 window_x347 1.0
 x347_v6_t2 bottleneck_x347 0.5859041392351311
 x348_v6_t2 obj 0.07013386511158873
 x348_v6_t2 one_v6 1.0
 x348_v6_t2 teammax_t2 1.0
 x348_v6_t2 teammin_t2 -1.0
 x348_v6_t2 slots_t2 -1.0
 x348_v6_t2 window_x348 1.0
 x348_v6_t2 bottleneck_x348 0.618732743421394
 x349_v6_t2 obj 0.0705607715008414
 x349_v6_t2 one_v6 1.0
 x349_v6_t2 teammax_t2 1.0
 x349_v6_t2 teammin_t2 -1.0
 x349_v6_t2 slots_t2 -1.0
 x349_v6_t2 window_x349 1.0
 x349_v6_t2 bottleneck_x349 0.6302302457372551
 x350_v6_t2 obj 0.07077202045849189
 x350_v6_t2 one_v6 1.0
 x350_v6_t2 teammax_t2 1.0
 x350_v6_t2 teammin_t2 -1.0
 x350_v6_t2 slots_t2 -1.0
 x350_v6_t2 window_x350 1.0
 x350_v6_t2 bottleneck_x350 0.634410897988168
 x351_v6_t2 obj 0.03944038046540408
 x351_v6_t2 one_v6 1.0
 x351_v6_t2 teammax_t2 1.0
 x351_v6_t2 teammin_t2 -1.0
 x351_v6_t2 slots_t2 -1.0
 x351_v6_t2 window_x351 1.0
 x351_v6_t2 bottleneck_x351 0.6622351873333854
 x352_v7_t2 obj 0.05463279198811393
 x352_v7_t2 one_v7 1.0
 x352_v7_t2 teammax_t2 1.0
 x352_v7_t2 teammin_t2 -1.0
 x352_v7_t2 slots_t2 -1.0
 x352_v7_t2 window_x352 1.0
 x352_v7_t2 bottleneck_x352 0.6736043058187613
 x353_v7_t2 obj 0.08938305075032824
 x353_v7_t2 one_v7 1.0
 x353_v7_t2 teammax_t2 1.0
 x353_v7_t2 teammin_t2 -1.0
 x353_v7_t2 slots_t2 -1.0
 x353_v7_t2 window_x353 1.0
 x353_v7_t2 bottleneck_x353 0.7896939412898185
 x354_v7_t2 obj 0.07388862688756435
 x354_v7_t2 one_v7 1.0
 x354_v7_t2 teammax_t2 1.0
 x354_v7_t2 teammin_t2 -1.0
 x354_v7_t2 slots_t2 -1.0
 x354_v7_t2 window_x354 1.0
 x354_v7_t2 bottleneck_x354 0.812381574031243
 x355_v7_t2 obj 0.09607782391220827
 x355_v7_t2 one_v7 1.0
 x355_v7_t2 teammax_t2 1.0
 x355_v7_t2 teammin_t2 -1.0
 x355_v7_t2 slots_t2 -1.0
 x355_v7_t2 window_x355 1.0
 x355_v7_t2 bottleneck_x355 0.8038432879307476
 x356_v7_t2 obj 0.10166816025414913
 x356_v7_t2 one_v7 1.0
 x356_v7_t2 teammax_t2 1.0
 x356_v7_t2 teammin_t2 -1.0
 x356_v7_t2 slots_t2 -1.0
 x356_v7_t2 window_x356 1.0
 x356_v7_t2 bottleneck_x356 0.8076509197543743
 x357_v8_t2 obj 0.08513531226017731
 x357_v8_t2 one_v8 1.0
 x357_v8_t2 teammax_t2 1.0
 x357_v8_t2 teammin_t2 -1.0
 x357_v8_t2 slots_t2 -1.0
 x357_v8_t2 window_x357 1.0
 x357_v8_t2 bottleneck_x357 0.4763514291341627
 x358_v8_t2 obj 0.07850869938511393
 x358_v8_t2 one_v8 1.0
 x358_v8_t2 teammax_t2 1.0
 x358_v8_t2 teammin_t2 -1.0
 x358_v8_t2 slots_t2 -1.0
 x358_v8_t2 window_x358 1.0
 x358_v8_t2 bottleneck_x358 0.7034190277428926
 x359_v8_t2 obj 0.0791888386364186
 x359_v8_t2 one_v8 1.0
 x359_v8_t2 teammax_t2 1.0
 x359_v8_t2 teammin_t2 -1.0
 x359_v8_t2 slots_t2 -1.0
 x359_v8_t2 window_x359 1.0
 x359_v8_t2 bottleneck_x359 0.7190971823096667
 x360_v8_t2 obj 0.04579590653852239
 x360_v8_t2 one_v8 1.0
 x360_v8_t2 teammax_t2 1.0
 x360_v8_t2 teammin_t2 -1.0
 x360_v8_t2 slots_t2 -1.0
 x360_v8_t2 window_x360 1.0
 x360_v8_t2 bottleneck_x360 0.7469214716548841
 x361_v8_t2 obj 0.04810978573262033
 x361_v8_t2 one_v8 1.0
 x361_v8_t2 teammax_t2 1.0
 x361_v8_t2 teammin_t2 -1.0
 x361_v8_t2 slots_t2 -1.0
 x361_v8_t2 window_x361 1.0
 x361_v8_t2 bottleneck_x361 0.7532329691613858
 x362_v9_t2 obj 0.13460409826569375
 x362_v9_t2 one_v9 1.0
 x362_v9_t2 teammax_t2 1.0
 x362_v9_t2 teammin_t2 -1.0
 x362_v9_t2 slots_t2 -1.0
 x362_v9_t2 window_x362 1.0
 x362_v9_t2 bottleneck_x362 0.1396685901500307
 x363_v9_t2 obj 0.04813093908880299
 x363_v9_t2 one_v9 1.0
 x363_v9_t2 teammax_t2 1.0
 x363_v9_t2 teammin_t2 -1.0
 x363_v9_t2 slots_t2 -1.0
 x363_v9_t2 window_x363 1.0
 x363_v9_t2 bottleneck_x363 0.24149894773743666
 x364_v9_t2 obj 0.04770886726768863
 x364_v9_t2 one_v9 1.0
 x364_v9_t2 teammax_t2 1.0
 x364_v9_t2 teammin_t2 -1.0
 x364_v9_t2 slots_t2 -1.0
 x364_v9_t2 window_x364 1.0
 x364_v9_t2 bottleneck_x364 0.25435285750817577
 x365_v9_t2 obj 0.05289933920015913
 x365_v9_t2 one_v9 1.0
 x365_v9_t2 teammax_t2 1.0
 x365_v9_t2 teammin_t2 -1.0
 x365_v9_t2 slots_t2 -1.0
 x365_v9_t2 window_x365 1.0
 x365_v9_t2 bottleneck_x365 0.29140907709421604
 x366_v9_t2 obj 0.05281093867838887
 x366_v9_t2 one_v9 1.0
 x366_v9_t2 teammax_t2 1.0
 x366_v9_t2 teammin_t2 -1.0
 x366_v9_t2 slots_t2 -1.0
 x366_v9_t2 window_x366 1.0
 x366_v9_t2 bottleneck_x366 0.2919268257040012
 y0 obj -3.3333333333333335
 y0 teammax_t0 -10.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -3.3333333333333335
 y1 teammax_t1 -10.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -3.3333333333333335
 y2 teammax_t2 -10.0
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
 tot_t0_0 window_x64 -1.0
 tot_t0_0 window_x65 -1.0
 tot_t0_0 window_x66 -1.0
 tot_t0_0 window_x67 -1.0
 tot_t0_0 window_x68 -1.0
 tot_t0_0 window_x69 -1.0
 tot_t0_0 window_x70 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x124 -1.0
 tot_t1_0 window_x125 -1.0
 tot_t1_0 window_x126 -1.0
 tot_t1_0 window_x127 -1.0
 tot_t1_0 window_x128 -1.0
 tot_t1_0 window_x129 -1.0
 tot_t1_0 window_x130 -1.0
 tot_t1_0 window_x131 -1.0
 tot_t1_0 window_x132 -1.0
 tot_t1_0 window_x133 -1.0
 tot_t1_0 window_x134 -1.0
 tot_t1_0 window_x135 -1.0
 tot_t1_0 window_x136 -1.0
 tot_t1_0 window_x137 -1.0
 tot_t1_0 window_x138 -1.0
 tot_t1_0 window_x139 -1.0
 tot_t1_0 window_x140 -1.0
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
 tot_t1_0 window_x311 -1.0
 tot_t1_0 window_x312 -1.0
 tot_t1_0 window_x313 -1.0
 tot_t1_0 window_x314 -1.0
 tot_t1_0 window_x315 -1.0
 tot_t1_0 window_x316 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t2_0 window_x191 -1.0
 tot_t2_0 window_x192 -1.0
 tot_t2_0 window_x193 -1.0
 tot_t2_0 window_x194 -1.0
 tot_t2_0 window_x195 -1.0
 tot_t2_0 window_x196 -1.0
 tot_t2_0 window_x197 -1.0
 tot_t2_0 window_x198 -1.0
 tot_t2_0 window_x199 -1.0
 tot_t2_0 window_x200 -1.0
 tot_t2_0 window_x201 -1.0
 tot_t2_0 window_x202 -1.0
 tot_t2_0 window_x203 -1.0
 tot_t2_0 window_x204 -1.0
 tot_t2_0 window_x205 -1.0
 tot_t2_0 window_x206 -1.0
 tot_t2_0 window_x207 -1.0
 tot_t2_0 window_x208 -1.0
 tot_t2_0 window_x209 -1.0
 tot_t2_0 window_x210 -1.0
 tot_t2_0 window_x211 -1.0
 tot_t2_0 window_x212 -1.0
 tot_t2_0 window_x213 -1.0
 tot_t2_0 window_x214 -1.0
 tot_t2_0 window_x215 -1.0
 tot_t2_0 window_x216 -1.0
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
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v0_t0
 BV bnd x2_v0_t0
 BV bnd x3_v0_t0
 BV bnd x4_v0_t0
 BV bnd x5_v0_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v2_t0
 BV bnd x15_v2_t0
 BV bnd x16_v2_t0
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v3_t0
 BV bnd x22_v3_t0
 BV bnd x23_v3_t0
 BV bnd x24_v3_t0
 BV bnd x25_v3_t0
 BV bnd x26_v3_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v4_t0
 BV bnd x31_v4_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v5_t0
 BV bnd x37_v5_t0
 BV bnd x38_v5_t0
 BV bnd x39_v5_t0
 BV bnd x40_v5_t0
 BV bnd x41_v5_t0
 BV bnd x42_v5_t0
 BV bnd x43_v5_t0
 BV bnd x44_v6_t0
 BV bnd x45_v6_t0
 BV bnd x46_v6_t0
 BV bnd x47_v6_t0
 BV bnd x48_v6_t0
 BV bnd x49_v6_t0
 BV bnd x50_v6_t0
 BV bnd x51_v6_t0
 BV bnd x52_v7_t0
 BV bnd x53_v7_t0
 BV bnd x54_v7_t0
 BV bnd x55_v7_t0
 BV bnd x56_v7_t0
 BV bnd x57_v7_t0
 BV bnd x58_v7_t0
 BV bnd x59_v8_t0
 BV bnd x60_v8_t0
 BV bnd x61_v8_t0
 BV bnd x62_v8_t0
 BV bnd x63_v8_t0
 BV bnd x64_v8_t0
 BV bnd x65_v8_t0
 BV bnd x66_v9_t0
 BV bnd x67_v9_t0
 BV bnd x68_v9_t0
 BV bnd x69_v9_t0
 BV bnd x70_v9_t0
 BV bnd x71_v0_t1
 BV bnd x72_v0_t1
 BV bnd x73_v0_t1
 BV bnd x74_v0_t1
 BV bnd x75_v0_t1
 BV bnd x76_v1_t1
 BV bnd x77_v1_t1
 BV bnd x78_v1_t1
 BV bnd x79_v1_t1
 BV bnd x80_v1_t1
 BV bnd x81_v1_t1
 BV bnd x82_v2_t1
 BV bnd x83_v2_t1
 BV bnd x84_v2_t1
 BV bnd x85_v2_t1
 BV bnd x86_v2_t1
 BV bnd x87_v2_t1
 BV bnd x88_v2_t1
 BV bnd x89_v2_t1
 BV bnd x90_v2_t1
 BV bnd x91_v3_t1
 BV bnd x92_v3_t1
 BV bnd x93_v3_t1
 BV bnd x94_v3_t1
 BV bnd x95_v3_t1
 BV bnd x96_v3_t1
 BV bnd x97_v3_t1
 BV bnd x98_v4_t1
 BV bnd x99_v4_t1
 BV bnd x100_v4_t1
 BV bnd x101_v4_t1
 BV bnd x102_v4_t1
 BV bnd x103_v4_t1
 BV bnd x104_v4_t1
 BV bnd x105_v4_t1
 BV bnd x106_v4_t1
 BV bnd x107_v5_t1
 BV bnd x108_v5_t1
 BV bnd x109_v5_t1
 BV bnd x110_v5_t1
 BV bnd x111_v5_t1
 BV bnd x112_v5_t1
 BV bnd x113_v5_t1
 BV bnd x114_v5_t1
 BV bnd x115_v6_t1
 BV bnd x116_v6_t1
 BV bnd x117_v6_t1
 BV bnd x118_v6_t1
 BV bnd x119_v6_t1
 BV bnd x120_v6_t1
 BV bnd x121_v6_t1
 BV bnd x122_v6_t1
 BV bnd x123_v7_t1
 BV bnd x124_v7_t1
 BV bnd x125_v7_t1
 BV bnd x126_v7_t1
 BV bnd x127_v7_t1
 BV bnd x128_v7_t1
 BV bnd x129_v8_t1
 BV bnd x130_v8_t1
 BV bnd x131_v8_t1
 BV bnd x132_v8_t1
 BV bnd x133_v8_t1
 BV bnd x134_v8_t1
 BV bnd x135_v8_t1
 BV bnd x136_v9_t1
 BV bnd x137_v9_t1
 BV bnd x138_v9_t1
 BV bnd x139_v9_t1
 BV bnd x140_v9_t1
 BV bnd x141_v0_t2
 BV bnd x142_v0_t2
 BV bnd x143_v0_t2
 BV bnd x144_v0_t2
 BV bnd x145_v0_t2
 BV bnd x146_v0_t2
 BV bnd x147_v0_t2
 BV bnd x148_v0_t2
 BV bnd x149_v1_t2
 BV bnd x150_v1_t2
 BV bnd x151_v1_t2
 BV bnd x152_v1_t2
 BV bnd x153_v1_t2
 BV bnd x154_v2_t2
 BV bnd x155_v2_t2
 BV bnd x156_v2_t2
 BV bnd x157_v2_t2
 BV bnd x158_v2_t2
 BV bnd x159_v2_t2
 BV bnd x160_v2_t2
 BV bnd x161_v2_t2
 BV bnd x162_v2_t2
 BV bnd x163_v2_t2
 BV bnd x164_v2_t2
 BV bnd x165_v3_t2
 BV bnd x166_v3_t2
 BV bnd x167_v3_t2
 BV bnd x168_v3_t2
 BV bnd x169_v3_t2
 BV bnd x170_v3_t2
 BV bnd x171_v3_t2
 BV bnd x172_v3_t2
 BV bnd x173_v4_t2
 BV bnd x174_v4_t2
 BV bnd x175_v4_t2
 BV bnd x176_v4_t2
 BV bnd x177_v4_t2
 BV bnd x178_v4_t2
 BV bnd x179_v4_t2
 BV bnd x180_v4_t2
 BV bnd x181_v5_t2
 BV bnd x182_v5_t2
 BV bnd x183_v5_t2
 BV bnd x184_v5_t2
 BV bnd x185_v5_t2
 BV bnd x186_v5_t2
 BV bnd x187_v5_t2
 BV bnd x188_v6_t2
 BV bnd x189_v6_t2
 BV bnd x190_v6_t2
 BV bnd x191_v6_t2
 BV bnd x192_v6_t2
 BV bnd x193_v6_t2
 BV bnd x194_v6_t2
 BV bnd x195_v6_t2
 BV bnd x196_v6_t2
 BV bnd x197_v7_t2
 BV bnd x198_v7_t2
 BV bnd x199_v7_t2
 BV bnd x200_v7_t2
 BV bnd x201_v7_t2
 BV bnd x202_v7_t2
 BV bnd x203_v7_t2
 BV bnd x204_v7_t2
 BV bnd x205_v8_t2
 BV bnd x206_v8_t2
 BV bnd x207_v8_t2
 BV bnd x208_v8_t2
 BV bnd x209_v8_t2
 BV bnd x210_v8_t2
 BV bnd x211_v8_t2
 BV bnd x212_v9_t2
 BV bnd x213_v9_t2
 BV bnd x214_v9_t2
 BV bnd x215_v9_t2
 BV bnd x216_v9_t2
 BV bnd x217_v0_t0
 BV bnd x218_v0_t0
 BV bnd x219_v0_t0
 BV bnd x220_v0_t0
 BV bnd x221_v0_t0
 BV bnd x222_v1_t0
 BV bnd x223_v1_t0
 BV bnd x224_v1_t0
 BV bnd x225_v1_t0
 BV bnd x226_v1_t0
 BV bnd x227_v2_t0
 BV bnd x228_v2_t0
 BV bnd x229_v2_t0
 BV bnd x230_v2_t0
 BV bnd x231_v2_t0
 BV bnd x232_v3_t0
 BV bnd x233_v3_t0
 BV bnd x234_v3_t0
 BV bnd x235_v3_t0
 BV bnd x236_v3_t0
 BV bnd x237_v4_t0
 BV bnd x238_v4_t0
 BV bnd x239_v4_t0
 BV bnd x240_v4_t0
 BV bnd x241_v4_t0
 BV bnd x242_v5_t0
 BV bnd x243_v5_t0
 BV bnd x244_v5_t0
 BV bnd x245_v5_t0
 BV bnd x246_v5_t0
 BV bnd x247_v6_t0
 BV bnd x248_v6_t0
 BV bnd x249_v6_t0
 BV bnd x250_v6_t0
 BV bnd x251_v6_t0
 BV bnd x252_v7_t0
 BV bnd x253_v7_t0
 BV bnd x254_v7_t0
 BV bnd x255_v7_t0
 BV bnd x256_v7_t0
 BV bnd x257_v8_t0
 BV bnd x258_v8_t0
 BV bnd x259_v8_t0
 BV bnd x260_v8_t0
 BV bnd x261_v8_t0
 BV bnd x262_v9_t0
 BV bnd x263_v9_t0
 BV bnd x264_v9_t0
 BV bnd x265_v9_t0
 BV bnd x266_v9_t0
 BV bnd x267_v0_t1
 BV bnd x268_v0_t1
 BV bnd x269_v0_t1
 BV bnd x270_v0_t1
 BV bnd x271_v0_t1
 BV bnd x272_v1_t1
 BV bnd x273_v1_t1
 BV bnd x274_v1_t1
 BV bnd x275_v1_t1
 BV bnd x276_v1_t1
 BV bnd x277_v2_t1
 BV bnd x278_v2_t1
 BV bnd x279_v2_t1
 BV bnd x280_v2_t1
 BV bnd x281_v2_t1
 BV bnd x282_v3_t1
 BV bnd x283_v3_t1
 BV bnd x284_v3_t1
 BV bnd x285_v3_t1
 BV bnd x286_v3_t1
 BV bnd x287_v4_t1
 BV bnd x288_v4_t1
 BV bnd x289_v4_t1
 BV bnd x290_v4_t1
 BV bnd x291_v4_t1
 BV bnd x292_v5_t1
 BV bnd x293_v5_t1
 BV bnd x294_v5_t1
 BV bnd x295_v5_t1
 BV bnd x296_v5_t1
 BV bnd x297_v6_t1
 BV bnd x298_v6_t1
 BV bnd x299_v6_t1
 BV bnd x300_v6_t1
 BV bnd x301_v6_t1
 BV bnd x302_v7_t1
 BV bnd x303_v7_t1
 BV bnd x304_v7_t1
 BV bnd x305_v7_t1
 BV bnd x306_v7_t1
 BV bnd x307_v8_t1
 BV bnd x308_v8_t1
 BV bnd x309_v8_t1
 BV bnd x310_v8_t1
 BV bnd x311_v8_t1
 BV bnd x312_v9_t1
 BV bnd x313_v9_t1
 BV bnd x314_v9_t1
 BV bnd x315_v9_t1
 BV bnd x316_v9_t1
 BV bnd x317_v0_t2
 BV bnd x318_v0_t2
 BV bnd x319_v0_t2
 BV bnd x320_v0_t2
 BV bnd x321_v0_t2
 BV bnd x322_v1_t2
 BV bnd x323_v1_t2
 BV bnd x324_v1_t2
 BV bnd x325_v1_t2
 BV bnd x326_v1_t2
 BV bnd x327_v2_t2
 BV bnd x328_v2_t2
 BV bnd x329_v2_t2
 BV bnd x330_v2_t2
 BV bnd x331_v2_t2
 BV bnd x332_v3_t2
 BV bnd x333_v3_t2
 BV bnd x334_v3_t2
 BV bnd x335_v3_t2
 BV bnd x336_v3_t2
 BV bnd x337_v4_t2
 BV bnd x338_v4_t2
 BV bnd x339_v4_t2
 BV bnd x340_v4_t2
 BV bnd x341_v4_t2
 BV bnd x342_v5_t2
 BV bnd x343_v5_t2
 BV bnd x344_v5_t2
 BV bnd x345_v5_t2
 BV bnd x346_v5_t2
 BV bnd x347_v6_t2
 BV bnd x348_v6_t2
 BV bnd x349_v6_t2
 BV bnd x350_v6_t2
 BV bnd x351_v6_t2
 BV bnd x352_v7_t2
 BV bnd x353_v7_t2
 BV bnd x354_v7_t2
 BV bnd x355_v7_t2
 BV bnd x356_v7_t2
 BV bnd x357_v8_t2
 BV bnd x358_v8_t2
 BV bnd x359_v8_t2
 BV bnd x360_v8_t2
 BV bnd x361_v8_t2
 BV bnd x362_v9_t2
 BV bnd x363_v9_t2
 BV bnd x364_v9_t2
 BV bnd x365_v9_t2
 BV bnd x366_v9_t2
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
 BV bnd tot_t2_0
ENDATA
