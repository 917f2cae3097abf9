NAME teams-31-minmax-length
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x124
 L window_x125
 L window_x126
 L window_x127
 L window_x128
 L window_x129
 L window_x130
 L window_x131
 L window_x132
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x371
 L window_x372
 L window_x373
 L window_x374
 L window_x375
 L window_x376
 L window_x377
 L window_x378
 L window_x379
 L window_x380
 L window_x381
 L window_x382
 L window_x383
 L window_x384
 L window_x385
 L window_x386
 L window_x387
 L window_x388
 L window_x389
 L window_x390
 L window_x391
 L window_x392
 L window_x393
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
 L window_x394
 L window_x395
 L window_x396
 L window_x397
 L window_x398
 L window_x399
 L window_x400
 L window_x401
 L window_x402
 L window_x403
 L window_x404
 L window_x405
 L window_x406
 L window_x407
 L window_x408
 L window_x409
 L window_x410
 L window_x411
 L window_x412
 L window_x413
 L window_x414
 L window_x415
 L window_x416
 L window_x417
 L window_x418
 L window_x419
 L window_x420
 L window_x421
 L window_x422
 L window_x423
 L window_x424
 L window_x425
 L window_x426
 L window_x427
 L window_x428
 L window_x429
 L window_x430
 L window_x431
 L window_x432
 L window_x433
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
 L bottleneck_x371
 L bottleneck_x372
 L bottleneck_x373
 L bottleneck_x374
 L bottleneck_x375
 L bottleneck_x376
 L bottleneck_x377
 L bottleneck_x378
 L bottleneck_x379
 L bottleneck_x380
 L bottleneck_x381
 L bottleneck_x382
 L bottleneck_x383
 L bottleneck_x384
 L bottleneck_x385
 L bottleneck_x386
 L bottleneck_x387
 L bottleneck_x388
 L bottleneck_x389
 L bottleneck_x390
 L bottleneck_x391
 L bottleneck_x392
 L bottleneck_x393
 L bottleneck_x394
 L bottleneck_x395
 L bottleneck_x396
 L bottleneck_x397
 L bottleneck_x398
 L bottleneck_x399
 L bottleneck_x400
 L bottleneck_x401
 L bottleneck_x402
 L bottleneck_x403
 L bottleneck_x404
 L bottleneck_x405
 L bottleneck_x406
 L bottleneck_x407
 L bottleneck_x408
 L bottleneck_x409
 L bottleneck_x410
 L bottleneck_x411
 L bottleneck_x412
 L bottleneck_x413
 L bottleneck_x414
 L bottleneck_x415
 L bottleneck_x416
 L bottleneck_x417
 L bottleneck_x418
 L bottleneck_x419
 L bottleneck_x420
 L bottleneck_x421
 L bottleneck_x422
 L bottleneck_x423
 L bottleneck_x424
 L bottleneck_x425
 L bottleneck_x426
 L bottleneck_x427
 L bottleneck_x428
 L bottleneck_x429
 L bottleneck_x430
 L bottleneck_x431
 L bottleneck_x432
 L bottleneck_x433
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.04190141940647421
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.8123332974945253
 x1_v0_t0 obj 0.07663020384822461
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5214010083536754
 x2_v0_t0 obj 0.07663020384822461
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5214010083536754
 x3_v0_t0 obj 0.07663020384822461
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5214010083536754
 x4_v0_t0 obj 0.07663020384822461
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.5214010083536754
 x5_v0_t0 obj 0.07663020384822461
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.5214010083536754
 x6_v0_t0 obj 0.07663020384822461
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.5214010083536754
 x7_v1_t0 obj 0.03552485215102111
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.47157292950246626
 x8_v1_t0 obj 0.03552485215102111
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.47157292950246626
 x9_v1_t0 obj 0.03552485215102111
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.47157292950246626
 x10_v1_t0 obj 0.03552485215102111
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.47157292950246626
 x11_v1_t0 obj 0.03552485215102111
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.47157292950246626
 x12_v1_t0 obj 0.03552485215102111
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.47157292950246626
 x13_v1_t0 obj 0.03552485215102111
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.47157292950246626
 x14_v2_t0 obj 0.18529102453691998
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.4789759886353865
 x15_v2_t0 obj 0.16252643827875546
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.47440246900090144
 x16_v2_t0 obj 0.1306404354506091
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.48355027577354665
 x17_v2_t0 obj 0.12352675769961491
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.48463559469766065
 x18_v2_t0 obj 0.03237324582602369
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.5235831042828993
 x19_v2_t0 obj 0.11358414792668374
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.4863162233550915
 x20_v2_t0 obj 0.17627305336727955
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.4799251051610177
 x21_v2_t0 obj 0.16003811268655113
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.48143760716103995
 x22_v2_t0 obj 0.14407797473395734
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.4831467713458101
 x23_v2_t0 obj 0.19001579744620148
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.4793224542718516
 x24_v3_t0 obj 0.2208615659110935
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.6559328371559887
 x25_v3_t0 obj 0.23347267690103413
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.6297233377474012
 x26_v3_t0 obj 0.25260340786738256
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.6533384050279518
 x27_v3_t0 obj 0.23210955136341904
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.6549615304104233
 x28_v3_t0 obj 0.22839723097478679
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.6552925712971199
 x29_v3_t0 obj 0.1953622931348202
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.6583132620398063
 x30_v3_t0 obj 0.1850558770978524
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.659638031005938
 x31_v3_t0 obj 0.16248174096302334
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.639836434787232
 x32_v4_t0 obj 0.12880401275387135
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.5862835278530893
 x33_v4_t0 obj 0.14936603790727207
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.5352273331480422
 x34_v4_t0 obj 0.1448534683791085
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.5826775005807546
 x35_v4_t0 obj 0.1476329790618953
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.5823187170174235
 x36_v4_t0 obj 0.14030475357010022
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.583690456835282
 x37_v4_t0 obj 0.12002044050010523
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.5882489105308837
 x38_v4_t0 obj 0.16402866261969237
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.5818905575756893
 x39_v4_t0 obj 0.15374878197427574
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.5835870598056189
 x40_v5_t0 obj 0.062199858770012065
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.45683784092525487
 x41_v5_t0 obj 0.062199858770012065
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x41_v5_t0 bottleneck_x41 0.45683784092525487
 x42_v5_t0 obj 0.062199858770012065
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x42_v5_t0 bottleneck_x42 0.45683784092525487
 x43_v5_t0 obj 0.062199858770012065
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x43_v5_t0 bottleneck_x43 0.45683784092525487
 x44_v5_t0 obj 0.062199858770012065
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x44_v5_t0 bottleneck_x44 0.45683784092525487
 x45_v5_t0 obj 0.062199858770012065
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x45_v5_t0 bottleneck_x45 0.45683784092525487
 x46_v5_t0 obj 0.062199858770012065
 x46_v5_t0 one_v5 1.0
 x46_v5_t0 teammax_t0 1.0
 x46_v5_t0 teammin_t0 -1.0
 x46_v5_t0 slots_t0 -1.0
 x46_v5_t0 window_x46 1.0
 x46_v5_t0 bottleneck_x46 0.45683784092525487
 x47_v5_t0 obj 0.062199858770012065
 x47_v5_t0 one_v5 1.0
 x47_v5_t0 teammax_t0 1.0
 x47_v5_t0 teammin_t0 -1.0
 x47_v5_t0 slots_t0 -1.0
 x47_v5_t0 window_x47 1.0
 x47_v5_t0 bottleneck_x47 0.45683784092525487
 x48_v6_t0 obj 0.1472123553689414
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x48_v6_t0 bottleneck_x48 0.7252574625986841
 x49_v6_t0 obj 0.08307021758057462
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x49_v6_t0 bottleneck_x49 0.5067225460443134
 x50_v6_t0 obj 0.07838727702911262
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x50_v6_t0 bottleneck_x50 0.5080996460768444
 x51_v6_t0 obj 0.16381150863753363
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x51_v6_t0 bottleneck_x51 0.7226667651147232
 x52_v6_t0 obj 0.14695202230072393
 x52_v6_t0 one_v6 1.0
 x52_v6_t0 teammax_t0 1.0
 x52_v6_t0 teammin_t0 -1.0
 x52_v6_t0 slots_t0 -1.0
 x52_v6_t0 window_x52 1.0
 x52_v6_t0 bottleneck_x52 0.7250401663403219
 x53_v6_t0 obj 0.1603980544193301
 x53_v6_t0 one_v6 1.0
 x53_v6_t0 teammax_t0 1.0
 x53_v6_t0 teammin_t0 -1.0
 x53_v6_t0 slots_t0 -1.0
 x53_v6_t0 window_x53 1.0
 x53_v6_t0 bottleneck_x53 0.7235663302350139
 x54_v6_t0 obj 0.14939522146555598
 x54_v6_t0 one_v6 1.0
 x54_v6_t0 teammax_t0 1.0
 x54_v6_t0 teammin_t0 -1.0
 x54_v6_t0 slots_t0 -1.0
 x54_v6_t0 window_x54 1.0
 x54_v6_t0 bottleneck_x54 0.7249425075543873
 x55_v6_t0 obj 0.15244181831387443
 x55_v6_t0 one_v6 1.0
 x55_v6_t0 teammax_t0 1.0
 x55_v6_t0 teammin_t0 -1.0
 x55_v6_t0 slots_t0 -1.0
 x55_v6_t0 window_x55 1.0
 x55_v6_t0 bottleneck_x55 0.7246299158197971
 x56_v7_t0 obj 0.13699079052789898
 x56_v7_t0 one_v7 1.0
 x56_v7_t0 teammax_t0 1.0
 x56_v7_t0 teammin_t0 -1.0
 x56_v7_t0 slots_t0 -1.0
 x56_v7_t0 window_x56 1.0
 x56_v7_t0 bottleneck_x56 0.4281131032688345
 x57_v7_t0 obj 0.13699079052789898
 x57_v7_t0 one_v7 1.0
 x57_v7_t0 teammax_t0 1.0
 x57_v7_t0 teammin_t0 -1.0
 x57_v7_t0 slots_t0 -1.0
 x57_v7_t0 window_x57 1.0
 x57_v7_t0 bottleneck_x57 0.4281131032688345
 x58_v7_t0 obj 0.13699079052789898
 x58_v7_t0 one_v7 1.0
 x58_v7_t0 teammax_t0 1.0
 x58_v7_t0 teammin_t0 -1.0
 x58_v7_t0 slots_t0 -1.0
 x58_v7_t0 window_x58 1.0
 x58_v7_t0 bottleneck_x58 0.4281131032688345
 x59_v7_t0 obj 0.13699079052789898
 x59_v7_t0 one_v7 1.0
 x59_v7_t0 teammax_t0 1.0
 x59_v7_t0 teammin_t0 -1.0
 x59_v7_t0 slots_t0 -1.0
 x59_v7_t0 window_x59 1.0
 x59_v7_t0 bottleneck_x59 0.4281131032688345
 x60_v7_t0 obj 0.13699079052789898
 x60_v7_t0 one_v7 1.0
 x60_v7_t0 teammax_t0 1.0
 x60_v7_t0 teammin_t0 -1.0
 x60_v7_t0 slots_t0 -1.0
 x60_v7_t0 window_x60 1.0
 x60_v7_t0 bottleneck_x60 0.4281131032688345
 x61_v7_t0 obj 0.13699079052789898
 x61_v7_t0 one_v7 1.0
 x61_v7_t0 teammax_t0 1.0
 x61_v7_t0 teammin_t0 -1.0
 x61_v7_t0 slots_t0 -1.0
 x61_v7_t0 window_x61 1.0
 x61_v7_t0 bottleneck_x61 0.4281131032688345
 x62_v7_t0 obj 0.13699079052789898
 x62_v7_t0 one_v7 1.0
 x62_v7_t0 teammax_t0 1.0
 x62_v7_t0 teammin_t0 -1.0
 x62_v7_t0 slots_t0 -1.0
 x62_v7_t0 window_x62 1.0
 x62_v7_t0 bottleneck_x62 0.4281131032688345
 x63_v7_t0 obj 0.13699079052789898
 x63_v7_t0 one_v7 1.0
 x63_v7_t0 teammax_t0 1.0
 x63_v7_t0 teammin_t0 -1.0
 x63_v7_t0 slots_t0 -1.0
 x63_v7_t0 window_x63 1.0
 x63_v7_t0 bottleneck_x63 0.4281131032688345
 x64_v7_t0 obj 0.13699079052789898
 x64_v7_t0 one_v7 1.0
 x64_v7_t0 teammax_t0 1.0
 x64_v7_t0 teammin_t0 -1.0
 x64_v7_t0 slots_t0 -1.0
 x64_v7_t0 window_x64 1.0
 x64_v7_t0 bottleneck_x64 0.4281131032688345
 x65_v0_t1 obj 0.04302390984709578
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x65_v0_t1 bottleneck_x65 0.8960492057080494
 x66_v0_t1 obj 0.417572869803118
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x66_v0_t1 bottleneck_x66 0.5516171238182684
 x67_v0_t1 obj 0.417572869803118
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x67_v0_t1 bottleneck_x67 0.5516171238182684
 x68_v0_t1 obj 0.417572869803118
 x68_v0_t1 one_v0 1.0
 x68_v0_t1 teammax_t1 1.0
 x68_v0_t1 teammin_t1 -1.0
 x68_v0_t1 slots_t1 -1.0
 x68_v0_t1 window_x68 1.0
 x68_v0_t1 bottleneck_x68 0.5516171238182684
 x69_v0_t1 obj 0.417572869803118
 x69_v0_t1 one_v0 1.0
 x69_v0_t1 teammax_t1 1.0
 x69_v0_t1 teammin_t1 -1.0
 x69_v0_t1 slots_t1 -1.0
 x69_v0_t1 window_x69 1.0
 x69_v0_t1 bottleneck_x69 0.5516171238182684
 x70_v0_t1 obj 0.417572869803118
 x70_v0_t1 one_v0 1.0
 x70_v0_t1 teammax_t1 1.0
 x70_v0_t1 teammin_t1 -1.0
 x70_v0_t1 slots_t1 -1.0
 x70_v0_t1 window_x70 1.0
 x70_v0_t1 bottleneck_x70 0.5516171238182684
 x71_v0_t1 obj 0.417572869803118
 x71_v0_t1 one_v0 1.0
 x71_v0_t1 teammax_t1 1.0
 x71_v0_t1 teammin_t1 -1.0
 x71_v0_t1 slots_t1 -1.0
 x71_v0_t1 window_x71 1.0
 x71_v0_t1 bottleneck_x71 0.5516171238182684
 x72_v0_t1 obj 0.417572869803118
 x72_v0_t1 one_v0 1.0
 x72_v0_t1 teammax_t1 1.0
 x72_v0_t1 teammin_t1 -1.0
 x72_v0_t1 slots_t1 -1.0
 x72_v0_t1 window_x72 1.0
 x72_v0_t1 bottleneck_x72 0.5516171238182684
 x73_v1_t1 obj 0.03804420578299329
 x73_v1_t1 one_v1 1.0
 x73_v1_t1 teammax_t1 1.0
 x73_v1_t1 teammin_t1 -1.0
 x73_v1_t1 slots_t1 -1.0
 x73_v1_t1 window_x73 1.0
 x73_v1_t1 bottleneck_x73 0.5542534611121693
 x74_v1_t1 obj 0.03804420578299329
 x74_v1_t1 one_v1 1.0
 x74_v1_t1 teammax_t1 1.0
 x74_v1_t1 teammin_t1 -1.0
 x74_v1_t1 slots_t1 -1.0
 x74_v1_t1 window_x74 1.0
 x74_v1_t1 bottleneck_x74 0.5542534611121693
 x75_v1_t1 obj 0.03804420578299329
 x75_v1_t1 one_v1 1.0
 x75_v1_t1 teammax_t1 1.0
 x75_v1_t1 teammin_t1 -1.0
 x75_v1_t1 slots_t1 -1.0
 x75_v1_t1 window_x75 1.0
 x75_v1_t1 bottleneck_x75 0.5542534611121693
 x76_v1_t1 obj 0.03804420578299329
 x76_v1_t1 one_v1 1.0
 x76_v1_t1 teammax_t1 1.0
 x76_v1_t1 teammin_t1 -1.0
 x76_v1_t1 slots_t1 -1.0
 x76_v1_t1 window_x76 1.0
 x76_v1_t1 bottleneck_x76 0.5542534611121693
 x77_v1_t1 obj 0.03804420578299329
 x77_v1_t1 one_v1 1.0
 x77_v1_t1 teammax_t1 1.0
 x77_v1_t1 teammin_t1 -1.0
 x77_v1_t1 slots_t1 -1.0
 x77_v1_t1 window_x77 1.0
 x77_v1_t1 bottleneck_x77 0.5542534611121693
 x78_v1_t1 obj 0.03804420578299329
 x78_v1_t1 one_v1 1.0
 x78_v1_t1 teammax_t1 1.0
 x78_v1_t1 teammin_t1 -1.0
 x78_v1_t1 slots_t1 -1.0
 x78_v1_t1 window_x78 1.0
 x78_v1_t1 bottleneck_x78 0.5542534611121693
 x79_v1_t1 obj 0.03804420578299329
 x79_v1_t1 one_v1 1.0
 x79_v1_t1 teammax_t1 1.0
 x79_v1_t1 teammin_t1 -1.0
 x79_v1_t1 slots_t1 -1.0
 x79_v1_t1 window_x79 1.0
 x79_v1_t1 bottleneck_x79 0.5542534611121693
 x80_v2_t1 obj 0.1616362071517583
 x80_v2_t1 one_v2 1.0
 x80_v2_t1 teammax_t1 1.0
 x80_v2_t1 teammin_t1 -1.0
 x80_v2_t1 slots_t1 -1.0
 x80_v2_t1 window_x80 1.0
 x80_v2_t1 bottleneck_x80 0.5647530137039446
 x81_v2_t1 obj 0.18203119575092014
 x81_v2_t1 one_v2 1.0
 x81_v2_t1 teammax_t1 1.0
 x81_v2_t1 teammin_t1 -1.0
 x81_v2_t1 slots_t1 -1.0
 x81_v2_t1 window_x81 1.0
 x81_v2_t1 bottleneck_x81 0.5536632817661077
 x82_v2_t1 obj 0.12719615345933258
 x82_v2_t1 one_v2 1.0
 x82_v2_t1 teammax_t1 1.0
 x82_v2_t1 teammin_t1 -1.0
 x82_v2_t1 slots_t1 -1.0
 x82_v2_t1 window_x82 1.0
 x82_v2_t1 bottleneck_x82 0.5785562337132911
 x83_v2_t1 obj 0.1796018700122748
 x83_v2_t1 one_v2 1.0
 x83_v2_t1 teammax_t1 1.0
 x83_v2_t1 teammin_t1 -1.0
 x83_v2_t1 slots_t1 -1.0
 x83_v2_t1 window_x83 1.0
 x83_v2_t1 bottleneck_x83 0.5626979193746937
 x84_v2_t1 obj 0.16872418408125453
 x84_v2_t1 one_v2 1.0
 x84_v2_t1 teammax_t1 1.0
 x84_v2_t1 teammin_t1 -1.0
 x84_v2_t1 slots_t1 -1.0
 x84_v2_t1 window_x84 1.0
 x84_v2_t1 bottleneck_x84 0.5637410360367937
 x85_v2_t1 obj 0.033399480934680106
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x85_v2_t1 bottleneck_x85 0.6070590361705638
 x86_v2_t1 obj 0.16580734257973276
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x86_v2_t1 bottleneck_x86 0.564257414128556
 x87_v2_t1 obj 0.14286641165907873
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x87_v2_t1 bottleneck_x87 0.5668769782790269
 x88_v2_t1 obj 0.13051134492223723
 x88_v2_t1 one_v2 1.0
 x88_v2_t1 teammax_t1 1.0
 x88_v2_t1 teammin_t1 -1.0
 x88_v2_t1 slots_t1 -1.0
 x88_v2_t1 window_x88 1.0
 x88_v2_t1 bottleneck_x88 0.5685173530779742
 x89_v2_t1 obj 0.12684437196949971
 x89_v2_t1 one_v2 1.0
 x89_v2_t1 teammax_t1 1.0
 x89_v2_t1 teammin_t1 -1.0
 x89_v2_t1 slots_t1 -1.0
 x89_v2_t1 window_x89 1.0
 x89_v2_t1 bottleneck_x89 0.5691133543913347
 x90_v2_t1 obj 0.13097278226337822
 x90_v2_t1 one_v2 1.0
 x90_v2_t1 teammax_t1 1.0
 x90_v2_t1 teammin_t1 -1.0
 x90_v2_t1 slots_t1 -1.0
 x90_v2_t1 window_x90 1.0
 x90_v2_t1 bottleneck_x90 0.5688737776272765
 x91_v3_t1 obj 0.2493046460808427
 x91_v3_t1 one_v3 1.0
 x91_v3_t1 teammax_t1 1.0
 x91_v3_t1 teammin_t1 -1.0
 x91_v3_t1 slots_t1 -1.0
 x91_v3_t1 window_x91 1.0
 x91_v3_t1 bottleneck_x91 0.737723480446243
 x92_v3_t1 obj 0.051946416786836806
 x92_v3_t1 one_v3 1.0
 x92_v3_t1 teammax_t1 1.0
 x92_v3_t1 teammin_t1 -1.0
 x92_v3_t1 slots_t1 -1.0
 x92_v3_t1 window_x92 1.0
 x92_v3_t1 bottleneck_x92 0.5743306871059265
 x93_v3_t1 obj 0.25412885260808293
 x93_v3_t1 one_v3 1.0
 x93_v3_t1 teammax_t1 1.0
 x93_v3_t1 teammin_t1 -1.0
 x93_v3_t1 slots_t1 -1.0
 x93_v3_t1 window_x93 1.0
 x93_v3_t1 bottleneck_x93 0.7371103019123566
 x94_v3_t1 obj 0.23400369541421484
 x94_v3_t1 one_v3 1.0
 x94_v3_t1 teammax_t1 1.0
 x94_v3_t1 teammin_t1 -1.0
 x94_v3_t1 slots_t1 -1.0
 x94_v3_t1 window_x94 1.0
 x94_v3_t1 bottleneck_x94 0.738651231464701
 x95_v3_t1 obj 0.23046575173809505
 x95_v3_t1 one_v3 1.0
 x95_v3_t1 teammax_t1 1.0
 x95_v3_t1 teammin_t1 -1.0
 x95_v3_t1 slots_t1 -1.0
 x95_v3_t1 window_x95 1.0
 x95_v3_t1 bottleneck_x95 0.7389947213233493
 x96_v3_t1 obj 0.2445867845404225
 x96_v3_t1 one_v3 1.0
 x96_v3_t1 teammax_t1 1.0
 x96_v3_t1 teammin_t1 -1.0
 x96_v3_t1 slots_t1 -1.0
 x96_v3_t1 window_x96 1.0
 x96_v3_t1 bottleneck_x96 0.7381508799143776
 x97_v3_t1 obj 0.22968744819085543
 x97_v3_t1 one_v3 1.0
 x97_v3_t1 teammax_t1 1.0
 x97_v3_t1 teammin_t1 -1.0
 x97_v3_t1 slots_t1 -1.0
 x97_v3_t1 window_x97 1.0
 x97_v3_t1 bottleneck_x97 0.7394834198003346
 x98_v3_t1 obj 0.20799425984550413
 x98_v3_t1 one_v3 1.0
 x98_v3_t1 teammax_t1 1.0
 x98_v3_t1 teammin_t1 -1.0
 x98_v3_t1 slots_t1 -1.0
 x98_v3_t1 window_x98 1.0
 x98_v3_t1 bottleneck_x98 0.7414014035922227
 x99_v4_t1 obj 0.13017184466614468
 x99_v4_t1 one_v4 1.0
 x99_v4_t1 teammax_t1 1.0
 x99_v4_t1 teammin_t1 -1.0
 x99_v4_t1 slots_t1 -1.0
 x99_v4_t1 window_x99 1.0
 x99_v4_t1 bottleneck_x99 0.6207441604694373
 x100_v4_t1 obj 0.03425291423103482
 x100_v4_t1 one_v4 1.0
 x100_v4_t1 teammax_t1 1.0
 x100_v4_t1 teammin_t1 -1.0
 x100_v4_t1 slots_t1 -1.0
 x100_v4_t1 window_x100 1.0
 x100_v4_t1 bottleneck_x100 0.4840690476708845
 x101_v4_t1 obj 0.1283869159027476
 x101_v4_t1 one_v4 1.0
 x101_v4_t1 teammax_t1 1.0
 x101_v4_t1 teammin_t1 -1.0
 x101_v4_t1 slots_t1 -1.0
 x101_v4_t1 window_x101 1.0
 x101_v4_t1 bottleneck_x101 0.6201660640039804
 x102_v4_t1 obj 0.12674713822174202
 x102_v4_t1 one_v4 1.0
 x102_v4_t1 teammax_t1 1.0
 x102_v4_t1 teammin_t1 -1.0
 x102_v4_t1 slots_t1 -1.0
 x102_v4_t1 window_x102 1.0
 x102_v4_t1 bottleneck_x102 0.6198534355762857
 x103_v4_t1 obj 0.13254911639720837
 x103_v4_t1 one_v4 1.0
 x103_v4_t1 teammax_t1 1.0
 x103_v4_t1 teammin_t1 -1.0
 x103_v4_t1 slots_t1 -1.0
 x103_v4_t1 window_x103 1.0
 x103_v4_t1 bottleneck_x103 0.6211692780142074
 x104_v4_t1 obj 0.12687292143178994
 x104_v4_t1 one_v4 1.0
 x104_v4_t1 teammax_t1 1.0
 x104_v4_t1 teammin_t1 -1.0
 x104_v4_t1 slots_t1 -1.0
 x104_v4_t1 window_x104 1.0
 x104_v4_t1 bottleneck_x104 0.6199623332067382
 x105_v4_t1 obj 0.12596171425852687
 x105_v4_t1 one_v4 1.0
 x105_v4_t1 teammax_t1 1.0
 x105_v4_t1 teammin_t1 -1.0
 x105_v4_t1 slots_t1 -1.0
 x105_v4_t1 window_x105 1.0
 x105_v4_t1 bottleneck_x105 0.6197890528061911
 x106_v4_t1 obj 0.13414960804355258
 x106_v4_t1 one_v4 1.0
 x106_v4_t1 teammax_t1 1.0
 x106_v4_t1 teammin_t1 -1.0
 x106_v4_t1 slots_t1 -1.0
 x106_v4_t1 window_x106 1.0
 x106_v4_t1 bottleneck_x106 0.6215860347292776
 x107_v5_t1 obj 0.08690247786078929
 x107_v5_t1 one_v5 1.0
 x107_v5_t1 teammax_t1 1.0
 x107_v5_t1 teammin_t1 -1.0
 x107_v5_t1 slots_t1 -1.0
 x107_v5_t1 window_x107 1.0
 x107_v5_t1 bottleneck_x107 0.536667500507347
 x108_v5_t1 obj 0.08690247786078929
 x108_v5_t1 one_v5 1.0
 x108_v5_t1 teammax_t1 1.0
 x108_v5_t1 teammin_t1 -1.0
 x108_v5_t1 slots_t1 -1.0
 x108_v5_t1 window_x108 1.0
 x108_v5_t1 bottleneck_x108 0.536667500507347
 x109_v5_t1 obj 0.08690247786078929
 x109_v5_t1 one_v5 1.0
 x109_v5_t1 teammax_t1 1.0
 x109_v5_t1 teammin_t1 -1.0
 x109_v5_t1 slots_t1 -1.0
 x109_v5_t1 window_x109 1.0
 x109_v5_t1 bottleneck_x109 0.536667500507347
 x110_v5_t1 obj 0.08690247786078929
 x110_v5_t1 one_v5 1.0
 x110_v5_t1 teammax_t1 1.0
 x110_v5_t1 teammin_t1 -1.0
 x110_v5_t1 slots_t1 -1.0
 x110_v5_t1 window_x110 1.0
 x110_v5_t1 bottleneck_x110 0.536667500507347
 x111_v5_t1 obj 0.08690247786078929
 x111_v5_t1 one_v5 1.0
 x111_v5_t1 teammax_t1 1.0
 x111_v5_t1 teammin_t1 -1.0
 x111_v5_t1 slots_t1 -1.0
 x111_v5_t1 window_x111 1.0
 x111_v5_t1 bottleneck_x111 0.536667500507347
 x112_v5_t1 obj 0.08690247786078929
 x112_v5_t1 one_v5 1.0
 x112_v5_t1 teammax_t1 1.0
 x112_v5_t1 teammin_t1 -1.0
 x112_v5_t1 slots_t1 -1.0
 x112_v5_t1 window_x112 1.0
 x112_v5_t1 bottleneck_x112 0.536667500507347
 x113_v5_t1 obj 0.08690247786078929
 x113_v5_t1 one_v5 1.0
 x113_v5_t1 teammax_t1 1.0
 x113_v5_t1 teammin_t1 -1.0
 x113_v5_t1 slots_t1 -1.0
 x113_v5_t1 window_x113 1.0
 x113_v5_t1 bottleneck_x113 0.536667500507347
 x114_v5_t1 obj 0.08690247786078929
 x114_v5_t1 one_v5 1.0
 x114_v5_t1 teammax_t1 1.0
 x114_v5_t1 teammin_t1 -1.0
 x114_v5_t1 slots_t1 -1.0
 x114_v5_t1 window_x114 1.0
 x114_v5_t1 bottleneck_x114 0.536667500507347
 x115_v5_t1 obj 0.08690247786078929
 x115_v5_t1 one_v5 1.0
 x115_v5_t1 teammax_t1 1.0
 x115_v5_t1 teammin_t1 -1.0
 x115_v5_t1 slots_t1 -1.0
 x115_v5_t1 window_x115 1.0
 x115_v5_t1 bottleneck_x115 0.536667500507347
 x116_v6_t1 obj 0.1239172624338944
 x116_v6_t1 one_v6 1.0
 x116_v6_t1 teammax_t1 1.0
 x116_v6_t1 teammin_t1 -1.0
 x116_v6_t1 slots_t1 -1.0
 x116_v6_t1 window_x116 1.0
 x116_v6_t1 bottleneck_x116 0.5285796290659907
 x117_v6_t1 obj 0.1239172624338944
 x117_v6_t1 one_v6 1.0
 x117_v6_t1 teammax_t1 1.0
 x117_v6_t1 teammin_t1 -1.0
 x117_v6_t1 slots_t1 -1.0
 x117_v6_t1 window_x117 1.0
 x117_v6_t1 bottleneck_x117 0.5285796290659907
 x118_v6_t1 obj 0.1239172624338944
 x118_v6_t1 one_v6 1.0
 x118_v6_t1 teammax_t1 1.0
 x118_v6_t1 teammin_t1 -1.0
 x118_v6_t1 slots_t1 -1.0
 x118_v6_t1 window_x118 1.0
 x118_v6_t1 bottleneck_x118 0.5285796290659907
 x119_v6_t1 obj 0.1239172624338944
 x119_v6_t1 one_v6 1.0
 x119_v6_t1 teammax_t1 1.0
 x119_v6_t1 teammin_t1 -1.0
 x119_v6_t1 slots_t1 -1.0
 x119_v6_t1 window_x119 1.0
 x119_v6_t1 bottleneck_x119 0.5285796290659907
 x120_v6_t1 obj 0.1239172624338944
 x120_v6_t1 one_v6 1.0
 x120_v6_t1 teammax_t1 1.0
 x120_v6_t1 teammin_t1 -1.0
 x120_v6_t1 slots_t1 -1.0
 x120_v6_t1 window_x120 1.0
 x120_v6_t1 bottleneck_x120 0.5285796290659907
 x121_v6_t1 obj 0.1239172624338944
 x121_v6_t1 one_v6 1.0
 x121_v6_t1 teammax_t1 1.0
 x121_v6_t1 teammin_t1 -1.0
 x121_v6_t1 slots_t1 -1.0
 x121_v6_t1 window_x121 1.0
 x121_v6_t1 bottleneck_x121 0.5285796290659907
 x122_v6_t1 obj 0.1239172624338944
 x122_v6_t1 one_v6 1.0
 x122_v6_t1 teammax_t1 1.0
 x122_v6_t1 teammin_t1 -1.0
 x122_v6_t1 slots_t1 -1.0
 x122_v6_t1 window_x122 1.0
 x122_v6_t1 bottleneck_x122 0.5285796290659907
 x123_v6_t1 obj 0.1239172624338944
 x123_v6_t1 one_v6 1.0
 x123_v6_t1 teammax_t1 1.0
 x123_v6_t1 teammin_t1 -1.0
 x123_v6_t1 slots_t1 -1.0
 x123_v6_t1 window_x123 1.0
 x123_v6_t1 bottleneck_x123 0.5285796290659907
 x124_v7_t1 obj 0.1514105236263603
 x124_v7_t1 one_v7 1.0
 x124_v7_t1 teammax_t1 1.0
 x124_v7_t1 teammin_t1 -1.0
 x124_v7_t1 slots_t1 -1.0
 x124_v7_t1 window_x124 1.0
 x124_v7_t1 bottleneck_x124 0.5101370708185944
 x125_v7_t1 obj 0.09162167960040041
 x125_v7_t1 one_v7 1.0
 x125_v7_t1 teammax_t1 1.0
 x125_v7_t1 teammin_t1 -1.0
 x125_v7_t1 slots_t1 -1.0
 x125_v7_t1 window_x125 1.0
 x125_v7_t1 bottleneck_x125 0.514287272795811
 x126_v7_t1 obj 0.16041503159287906
 x126_v7_t1 one_v7 1.0
 x126_v7_t1 teammax_t1 1.0
 x126_v7_t1 teammin_t1 -1.0
 x126_v7_t1 slots_t1 -1.0
 x126_v7_t1 window_x126 1.0
 x126_v7_t1 bottleneck_x126 0.5093303309994317
 x127_v7_t1 obj 0.15739161741313595
 x127_v7_t1 one_v7 1.0
 x127_v7_t1 teammax_t1 1.0
 x127_v7_t1 teammin_t1 -1.0
 x127_v7_t1 slots_t1 -1.0
 x127_v7_t1 window_x127 1.0
 x127_v7_t1 bottleneck_x127 0.5096962548645632
 x128_v7_t1 obj 0.15300538522277082
 x128_v7_t1 one_v7 1.0
 x128_v7_t1 teammax_t1 1.0
 x128_v7_t1 teammin_t1 -1.0
 x128_v7_t1 slots_t1 -1.0
 x128_v7_t1 window_x128 1.0
 x128_v7_t1 bottleneck_x128 0.5099922134698296
 x129_v7_t1 obj 0.14993549347627155
 x129_v7_t1 one_v7 1.0
 x129_v7_t1 teammax_t1 1.0
 x129_v7_t1 teammin_t1 -1.0
 x129_v7_t1 slots_t1 -1.0
 x129_v7_t1 window_x129 1.0
 x129_v7_t1 bottleneck_x129 0.5102801267376041
 x130_v7_t1 obj 0.15077571357575523
 x130_v7_t1 one_v7 1.0
 x130_v7_t1 teammax_t1 1.0
 x130_v7_t1 teammin_t1 -1.0
 x130_v7_t1 slots_t1 -1.0
 x130_v7_t1 window_x130 1.0
 x130_v7_t1 bottleneck_x130 0.5102810679346287
 x131_v7_t1 obj 0.149077794544505
 x131_v7_t1 one_v7 1.0
 x131_v7_t1 teammax_t1 1.0
 x131_v7_t1 teammin_t1 -1.0
 x131_v7_t1 slots_t1 -1.0
 x131_v7_t1 window_x131 1.0
 x131_v7_t1 bottleneck_x131 0.5104096341929604
 x132_v7_t1 obj 0.14829556643208142
 x132_v7_t1 one_v7 1.0
 x132_v7_t1 teammax_t1 1.0
 x132_v7_t1 teammin_t1 -1.0
 x132_v7_t1 slots_t1 -1.0
 x132_v7_t1 window_x132 1.0
 x132_v7_t1 bottleneck_x132 0.5106475413485843
 x133_v0_t2 obj 0.04563395092862133
 x133_v0_t2 one_v0 1.0
 x133_v0_t2 teammax_t2 1.0
 x133_v0_t2 teammin_t2 -1.0
 x133_v0_t2 slots_t2 -1.0
 x133_v0_t2 window_x133 1.0
 x133_v0_t2 bottleneck_x133 1.0
 x134_v0_t2 obj 0.7106879946876768
 x134_v0_t2 one_v0 1.0
 x134_v0_t2 teammax_t2 1.0
 x134_v0_t2 teammin_t2 -1.0
 x134_v0_t2 slots_t2 -1.0
 x134_v0_t2 window_x134 1.0
 x134_v0_t2 bottleneck_x134 0.5264746139199626
 x135_v0_t2 obj 0.9304556703641026
 x135_v0_t2 one_v0 1.0
 x135_v0_t2 teammax_t2 1.0
 x135_v0_t2 teammin_t2 -1.0
 x135_v0_t2 slots_t2 -1.0
 x135_v0_t2 window_x135 1.0
 x135_v0_t2 bottleneck_x135 0.5269122309442869
 x136_v0_t2 obj 0.131642204240073
 x136_v0_t2 one_v0 1.0
 x136_v0_t2 teammax_t2 1.0
 x136_v0_t2 teammin_t2 -1.0
 x136_v0_t2 slots_t2 -1.0
 x136_v0_t2 window_x136 1.0
 x136_v0_t2 bottleneck_x136 0.6422776465695961
 x137_v0_t2 obj 0.13680861396286023
 x137_v0_t2 one_v0 1.0
 x137_v0_t2 teammax_t2 1.0
 x137_v0_t2 teammin_t2 -1.0
 x137_v0_t2 slots_t2 -1.0
 x137_v0_t2 window_x137 1.0
 x137_v0_t2 bottleneck_x137 0.6401008185259902
 x138_v0_t2 obj 0.1291428822469616
 x138_v0_t2 one_v0 1.0
 x138_v0_t2 teammax_t2 1.0
 x138_v0_t2 teammin_t2 -1.0
 x138_v0_t2 slots_t2 -1.0
 x138_v0_t2 window_x138 1.0
 x138_v0_t2 bottleneck_x138 0.6433627685724002
 x139_v0_t2 obj 0.13552290550349713
 x139_v0_t2 one_v0 1.0
 x139_v0_t2 teammax_t2 1.0
 x139_v0_t2 teammin_t2 -1.0
 x139_v0_t2 slots_t2 -1.0
 x139_v0_t2 window_x139 1.0
 x139_v0_t2 bottleneck_x139 0.6406022816382735
 x140_v0_t2 obj 0.1367168600140027
 x140_v0_t2 one_v0 1.0
 x140_v0_t2 teammax_t2 1.0
 x140_v0_t2 teammin_t2 -1.0
 x140_v0_t2 slots_t2 -1.0
 x140_v0_t2 window_x140 1.0
 x140_v0_t2 bottleneck_x140 0.6401429000646566
 x141_v1_t2 obj 0.11638532439398767
 x141_v1_t2 one_v1 1.0
 x141_v1_t2 teammax_t2 1.0
 x141_v1_t2 teammin_t2 -1.0
 x141_v1_t2 slots_t2 -1.0
 x141_v1_t2 window_x141 1.0
 x141_v1_t2 bottleneck_x141 0.6358163935025509
 x142_v1_t2 obj 0.11638532439398767
 x142_v1_t2 one_v1 1.0
 x142_v1_t2 teammax_t2 1.0
 x142_v1_t2 teammin_t2 -1.0
 x142_v1_t2 slots_t2 -1.0
 x142_v1_t2 window_x142 1.0
 x142_v1_t2 bottleneck_x142 0.6358163935025509
 x143_v1_t2 obj 0.11638532439398767
 x143_v1_t2 one_v1 1.0
 x143_v1_t2 teammax_t2 1.0
 x143_v1_t2 teammin_t2 -1.0
 x143_v1_t2 slots_t2 -1.0
 x143_v1_t2 window_x143 1.0
 x143_v1_t2 bottleneck_x143 0.6358163935025509
 x144_v1_t2 obj 0.11638532439398767
 x144_v1_t2 one_v1 1.0
 x144_v1_t2 teammax_t2 1.0
 x144_v1_t2 teammin_t2 -1.0
 x144_v1_t2 slots_t2 -1.0
 x144_v1_t2 window_x144 1.0
 x144_v1_t2 bottleneck_x144 0.6358163935025509
 x145_v1_t2 obj 0.11638532439398767
 x145_v1_t2 one_v1 1.0
 x145_v1_t2 teammax_t2 1.0
 x145_v1_t2 teammin_t2 -1.0
 x145_v1_t2 slots_t2 -1.0
 x145_v1_t2 window_x145 1.0
 x145_v1_t2 bottleneck_x145 0.6358163935025509
 x146_v1_t2 obj 0.11638532439398767
 x146_v1_t2 one_v1 1.0
 x146_v1_t2 teammax_t2 1.0
 x146_v1_t2 teammin_t2 -1.0
 x146_v1_t2 slots_t2 -1.0
 x146_v1_t2 window_x146 1.0
 x146_v1_t2 bottleneck_x146 0.6358163935025509
 x147_v1_t2 obj 0.11638532439398767
 x147_v1_t2 one_v1 1.0
 x147_v1_t2 teammax_t2 1.0
 x147_v1_t2 teammin_t2 -1.0
 x147_v1_t2 slots_t2 -1.0
 x147_v1_t2 window_x147 1.0
 x147_v1_t2 bottleneck_x147 0.6358163935025509
 x148_v1_t2 obj 0.11638532439398767
 x148_v1_t2 one_v1 1.0
 x148_v1_t2 teammax_t2 1.0
 x148_v1_t2 teammin_t2 -1.0
 x148_v1_t2 slots_t2 -1.0
 x148_v1_t2 window_x148 1.0
 x148_v1_t2 bottleneck_x148 0.6358163935025509
 x149_v2_t2 obj 0.1842588166879776
 x149_v2_t2 one_v2 1.0
 x149_v2_t2 teammax_t2 1.0
 x149_v2_t2 teammin_t2 -1.0
 x149_v2_t2 slots_t2 -1.0
 x149_v2_t2 window_x149 1.0
 x149_v2_t2 bottleneck_x149 0.6663188214561495
 x150_v2_t2 obj 0.14590604486562767
 x150_v2_t2 one_v2 1.0
 x150_v2_t2 teammax_t2 1.0
 x150_v2_t2 teammin_t2 -1.0
 x150_v2_t2 slots_t2 -1.0
 x150_v2_t2 window_x150 1.0
 x150_v2_t2 bottleneck_x150 0.5571095876757105
 x151_v2_t2 obj 0.13404273628055868
 x151_v2_t2 one_v2 1.0
 x151_v2_t2 teammax_t2 1.0
 x151_v2_t2 teammin_t2 -1.0
 x151_v2_t2 slots_t2 -1.0
 x151_v2_t2 window_x151 1.0
 x151_v2_t2 bottleneck_x151 0.5588559225515787
 x152_v2_t2 obj 0.1475254456582005
 x152_v2_t2 one_v2 1.0
 x152_v2_t2 teammax_t2 1.0
 x152_v2_t2 teammin_t2 -1.0
 x152_v2_t2 slots_t2 -1.0
 x152_v2_t2 window_x152 1.0
 x152_v2_t2 bottleneck_x152 0.6690515835190953
 x153_v2_t2 obj 0.15019437378541933
 x153_v2_t2 one_v2 1.0
 x153_v2_t2 teammax_t2 1.0
 x153_v2_t2 teammin_t2 -1.0
 x153_v2_t2 slots_t2 -1.0
 x153_v2_t2 window_x153 1.0
 x153_v2_t2 bottleneck_x153 0.6689989985245285
 x154_v2_t2 obj 0.035705716389128145
 x154_v2_t2 one_v2 1.0
 x154_v2_t2 teammax_t2 1.0
 x154_v2_t2 teammin_t2 -1.0
 x154_v2_t2 slots_t2 -1.0
 x154_v2_t2 window_x154 1.0
 x154_v2_t2 bottleneck_x154 0.7117525626925055
 x155_v2_t2 obj 0.1734894836814742
 x155_v2_t2 one_v2 1.0
 x155_v2_t2 teammax_t2 1.0
 x155_v2_t2 teammin_t2 -1.0
 x155_v2_t2 slots_t2 -1.0
 x155_v2_t2 window_x155 1.0
 x155_v2_t2 bottleneck_x155 0.6675851084473592
 x156_v2_t2 obj 0.16923456359291883
 x156_v2_t2 one_v2 1.0
 x156_v2_t2 teammax_t2 1.0
 x156_v2_t2 teammin_t2 -1.0
 x156_v2_t2 slots_t2 -1.0
 x156_v2_t2 window_x156 1.0
 x156_v2_t2 bottleneck_x156 0.6682457476823079
 x157_v2_t2 obj 0.16272215941590487
 x157_v2_t2 one_v2 1.0
 x157_v2_t2 teammax_t2 1.0
 x157_v2_t2 teammin_t2 -1.0
 x157_v2_t2 slots_t2 -1.0
 x157_v2_t2 window_x157 1.0
 x157_v2_t2 bottleneck_x157 0.6691591865359275
 x158_v2_t2 obj 0.16003598431340346
 x158_v2_t2 one_v2 1.0
 x158_v2_t2 teammax_t2 1.0
 x158_v2_t2 teammin_t2 -1.0
 x158_v2_t2 slots_t2 -1.0
 x158_v2_t2 window_x158 1.0
 x158_v2_t2 bottleneck_x158 0.6697218637235924
 x159_v3_t2 obj 0.8136733296268284
 x159_v3_t2 one_v3 1.0
 x159_v3_t2 teammax_t2 1.0
 x159_v3_t2 teammin_t2 -1.0
 x159_v3_t2 slots_t2 -1.0
 x159_v3_t2 window_x159 1.0
 x159_v3_t2 bottleneck_x159 0.6234034205371694
 x160_v3_t2 obj 0.10345942090140768
 x160_v3_t2 one_v3 1.0
 x160_v3_t2 teammax_t2 1.0
 x160_v3_t2 teammin_t2 -1.0
 x160_v3_t2 slots_t2 -1.0
 x160_v3_t2 window_x160 1.0
 x160_v3_t2 bottleneck_x160 0.5797058967472334
 x161_v3_t2 obj 0.17185970185745578
 x161_v3_t2 one_v3 1.0
 x161_v3_t2 teammax_t2 1.0
 x161_v3_t2 teammin_t2 -1.0
 x161_v3_t2 slots_t2 -1.0
 x161_v3_t2 window_x161 1.0
 x161_v3_t2 bottleneck_x161 0.6027177713610974
 x162_v3_t2 obj 0.8045393346709816
 x162_v3_t2 one_v3 1.0
 x162_v3_t2 teammax_t2 1.0
 x162_v3_t2 teammin_t2 -1.0
 x162_v3_t2 slots_t2 -1.0
 x162_v3_t2 window_x162 1.0
 x162_v3_t2 bottleneck_x162 0.6235245016270463
 x163_v3_t2 obj 0.7028554742715781
 x163_v3_t2 one_v3 1.0
 x163_v3_t2 teammax_t2 1.0
 x163_v3_t2 teammin_t2 -1.0
 x163_v3_t2 slots_t2 -1.0
 x163_v3_t2 window_x163 1.0
 x163_v3_t2 bottleneck_x163 0.6251005768170161
 x164_v3_t2 obj 0.6920659247923198
 x164_v3_t2 one_v3 1.0
 x164_v3_t2 teammax_t2 1.0
 x164_v3_t2 teammin_t2 -1.0
 x164_v3_t2 slots_t2 -1.0
 x164_v3_t2 window_x164 1.0
 x164_v3_t2 bottleneck_x164 0.6252800621479359
 x165_v3_t2 obj 0.7831535240562048
 x165_v3_t2 one_v3 1.0
 x165_v3_t2 teammax_t2 1.0
 x165_v3_t2 teammin_t2 -1.0
 x165_v3_t2 slots_t2 -1.0
 x165_v3_t2 window_x165 1.0
 x165_v3_t2 bottleneck_x165 0.623821408245715
 x166_v3_t2 obj 0.6683049777489202
 x166_v3_t2 one_v3 1.0
 x166_v3_t2 teammax_t2 1.0
 x166_v3_t2 teammin_t2 -1.0
 x166_v3_t2 slots_t2 -1.0
 x166_v3_t2 window_x166 1.0
 x166_v3_t2 bottleneck_x166 0.6256942053210739
 x167_v3_t2 obj 0.7625451664752141
 x167_v3_t2 one_v3 1.0
 x167_v3_t2 teammax_t2 1.0
 x167_v3_t2 teammin_t2 -1.0
 x167_v3_t2 slots_t2 -1.0
 x167_v3_t2 window_x167 1.0
 x167_v3_t2 bottleneck_x167 0.624121515551468
 x168_v4_t2 obj 0.03701152920835964
 x168_v4_t2 one_v4 1.0
 x168_v4_t2 teammax_t2 1.0
 x168_v4_t2 teammin_t2 -1.0
 x168_v4_t2 slots_t2 -1.0
 x168_v4_t2 window_x168 1.0
 x168_v4_t2 bottleneck_x168 0.5041723516781601
 x169_v4_t2 obj 0.05822139553257315
 x169_v4_t2 one_v4 1.0
 x169_v4_t2 teammax_t2 1.0
 x169_v4_t2 teammin_t2 -1.0
 x169_v4_t2 slots_t2 -1.0
 x169_v4_t2 window_x169 1.0
 x169_v4_t2 bottleneck_x169 0.472171494529382
 x170_v4_t2 obj 0.12084722598312599
 x170_v4_t2 one_v4 1.0
 x170_v4_t2 teammax_t2 1.0
 x170_v4_t2 teammin_t2 -1.0
 x170_v4_t2 slots_t2 -1.0
 x170_v4_t2 window_x170 1.0
 x170_v4_t2 bottleneck_x170 0.5415855041723512
 x171_v4_t2 obj 0.06329667401646094
 x171_v4_t2 one_v4 1.0
 x171_v4_t2 teammax_t2 1.0
 x171_v4_t2 teammin_t2 -1.0
 x171_v4_t2 slots_t2 -1.0
 x171_v4_t2 window_x171 1.0
 x171_v4_t2 bottleneck_x171 0.48403686970294707
 x172_v4_t2 obj 0.03701626417121435
 x172_v4_t2 one_v4 1.0
 x172_v4_t2 teammax_t2 1.0
 x172_v4_t2 teammin_t2 -1.0
 x172_v4_t2 slots_t2 -1.0
 x172_v4_t2 window_x172 1.0
 x172_v4_t2 bottleneck_x172 0.5041553528335243
 x173_v4_t2 obj 0.03674240402026679
 x173_v4_t2 one_v4 1.0
 x173_v4_t2 teammax_t2 1.0
 x173_v4_t2 teammin_t2 -1.0
 x173_v4_t2 slots_t2 -1.0
 x173_v4_t2 window_x173 1.0
 x173_v4_t2 bottleneck_x173 0.504928688477066
 x174_v4_t2 obj 0.03619316349085256
 x174_v4_t2 one_v4 1.0
 x174_v4_t2 teammax_t2 1.0
 x174_v4_t2 teammin_t2 -1.0
 x174_v4_t2 slots_t2 -1.0
 x174_v4_t2 window_x174 1.0
 x174_v4_t2 bottleneck_x174 0.506481275748436
 x175_v4_t2 obj 0.036975850172928953
 x175_v4_t2 one_v4 1.0
 x175_v4_t2 teammax_t2 1.0
 x175_v4_t2 teammin_t2 -1.0
 x175_v4_t2 slots_t2 -1.0
 x175_v4_t2 window_x175 1.0
 x175_v4_t2 bottleneck_x175 0.5043322912741353
 x176_v4_t2 obj 0.036689338993088565
 x176_v4_t2 one_v4 1.0
 x176_v4_t2 teammax_t2 1.0
 x176_v4_t2 teammin_t2 -1.0
 x176_v4_t2 slots_t2 -1.0
 x176_v4_t2 window_x176 1.0
 x176_v4_t2 bottleneck_x176 0.5050818252373844
 x177_v5_t2 obj 0.16708809849399522
 x177_v5_t2 one_v5 1.0
 x177_v5_t2 teammax_t2 1.0
 x177_v5_t2 teammin_t2 -1.0
 x177_v5_t2 slots_t2 -1.0
 x177_v5_t2 window_x177 1.0
 x177_v5_t2 bottleneck_x177 0.624589045875769
 x178_v5_t2 obj 0.19016548895664595
 x178_v5_t2 one_v5 1.0
 x178_v5_t2 teammax_t2 1.0
 x178_v5_t2 teammin_t2 -1.0
 x178_v5_t2 slots_t2 -1.0
 x178_v5_t2 window_x178 1.0
 x178_v5_t2 bottleneck_x178 0.6175761734796862
 x179_v5_t2 obj 0.16818276097295198
 x179_v5_t2 one_v5 1.0
 x179_v5_t2 teammax_t2 1.0
 x179_v5_t2 teammin_t2 -1.0
 x179_v5_t2 slots_t2 -1.0
 x179_v5_t2 window_x179 1.0
 x179_v5_t2 bottleneck_x179 0.6243237218559162
 x180_v5_t2 obj 0.16723954789931772
 x180_v5_t2 one_v5 1.0
 x180_v5_t2 teammax_t2 1.0
 x180_v5_t2 teammin_t2 -1.0
 x180_v5_t2 slots_t2 -1.0
 x180_v5_t2 window_x180 1.0
 x180_v5_t2 bottleneck_x180 0.6244911575298224
 x181_v5_t2 obj 0.15877263355015525
 x181_v5_t2 one_v5 1.0
 x181_v5_t2 teammax_t2 1.0
 x181_v5_t2 teammin_t2 -1.0
 x181_v5_t2 slots_t2 -1.0
 x181_v5_t2 window_x181 1.0
 x181_v5_t2 bottleneck_x181 0.6255178271239901
 x182_v5_t2 obj 0.16045939759545338
 x182_v5_t2 one_v5 1.0
 x182_v5_t2 teammax_t2 1.0
 x182_v5_t2 teammin_t2 -1.0
 x182_v5_t2 slots_t2 -1.0
 x182_v5_t2 window_x182 1.0
 x182_v5_t2 bottleneck_x182 0.6254010821317589
 x183_v5_t2 obj 0.15566737249756904
 x183_v5_t2 one_v5 1.0
 x183_v5_t2 teammax_t2 1.0
 x183_v5_t2 teammin_t2 -1.0
 x183_v5_t2 slots_t2 -1.0
 x183_v5_t2 window_x183 1.0
 x183_v5_t2 bottleneck_x183 0.6260102694646053
 x184_v5_t2 obj 0.1578016565280966
 x184_v5_t2 one_v5 1.0
 x184_v5_t2 teammax_t2 1.0
 x184_v5_t2 teammin_t2 -1.0
 x184_v5_t2 slots_t2 -1.0
 x184_v5_t2 window_x184 1.0
 x184_v5_t2 bottleneck_x184 0.6257551881650565
 x185_v5_t2 obj 0.17627425934886162
 x185_v5_t2 one_v5 1.0
 x185_v5_t2 teammax_t2 1.0
 x185_v5_t2 teammin_t2 -1.0
 x185_v5_t2 slots_t2 -1.0
 x185_v5_t2 window_x185 1.0
 x185_v5_t2 bottleneck_x185 0.6234567723809232
 x186_v6_t2 obj 0.3323216048158359
 x186_v6_t2 one_v6 1.0
 x186_v6_t2 teammax_t2 1.0
 x186_v6_t2 teammin_t2 -1.0
 x186_v6_t2 slots_t2 -1.0
 x186_v6_t2 window_x186 1.0
 x186_v6_t2 bottleneck_x186 0.5502789665654974
 x187_v6_t2 obj 0.7622532902758904
 x187_v6_t2 one_v6 1.0
 x187_v6_t2 teammax_t2 1.0
 x187_v6_t2 teammin_t2 -1.0
 x187_v6_t2 slots_t2 -1.0
 x187_v6_t2 window_x187 1.0
 x187_v6_t2 bottleneck_x187 0.5014098189824947
 x188_v6_t2 obj 0.4806967988771102
 x188_v6_t2 one_v6 1.0
 x188_v6_t2 teammax_t2 1.0
 x188_v6_t2 teammin_t2 -1.0
 x188_v6_t2 slots_t2 -1.0
 x188_v6_t2 window_x188 1.0
 x188_v6_t2 bottleneck_x188 0.5046275666980212
 x189_v6_t2 obj 0.44842987344705704
 x189_v6_t2 one_v6 1.0
 x189_v6_t2 teammax_t2 1.0
 x189_v6_t2 teammin_t2 -1.0
 x189_v6_t2 slots_t2 -1.0
 x189_v6_t2 window_x189 1.0
 x189_v6_t2 bottleneck_x189 0.5048751628190071
 x190_v6_t2 obj 0.4496611945754835
 x190_v6_t2 one_v6 1.0
 x190_v6_t2 teammax_t2 1.0
 x190_v6_t2 teammin_t2 -1.0
 x190_v6_t2 slots_t2 -1.0
 x190_v6_t2 window_x190 1.0
 x190_v6_t2 bottleneck_x190 0.544198596977655
 x191_v6_t2 obj 0.43819280920756754
 x191_v6_t2 one_v6 1.0
 x191_v6_t2 teammax_t2 1.0
 x191_v6_t2 teammin_t2 -1.0
 x191_v6_t2 slots_t2 -1.0
 x191_v6_t2 window_x191 1.0
 x191_v6_t2 bottleneck_x191 0.5446763985092362
 x192_v6_t2 obj 0.2961796098492465
 x192_v6_t2 one_v6 1.0
 x192_v6_t2 teammax_t2 1.0
 x192_v6_t2 teammin_t2 -1.0
 x192_v6_t2 slots_t2 -1.0
 x192_v6_t2 window_x192 1.0
 x192_v6_t2 bottleneck_x192 0.5529065581213497
 x193_v6_t2 obj 0.4709503188791556
 x193_v6_t2 one_v6 1.0
 x193_v6_t2 teammax_t2 1.0
 x193_v6_t2 teammin_t2 -1.0
 x193_v6_t2 slots_t2 -1.0
 x193_v6_t2 window_x193 1.0
 x193_v6_t2 bottleneck_x193 0.5432976428849288
 x194_v7_t2 obj 0.12475608544051837
 x194_v7_t2 one_v7 1.0
 x194_v7_t2 teammax_t2 1.0
 x194_v7_t2 teammin_t2 -1.0
 x194_v7_t2 slots_t2 -1.0
 x194_v7_t2 window_x194 1.0
 x194_v7_t2 bottleneck_x194 0.614470689894524
 x195_v7_t2 obj 0.16410379701933864
 x195_v7_t2 one_v7 1.0
 x195_v7_t2 teammax_t2 1.0
 x195_v7_t2 teammin_t2 -1.0
 x195_v7_t2 slots_t2 -1.0
 x195_v7_t2 window_x195 1.0
 x195_v7_t2 bottleneck_x195 0.5957365623265738
 x196_v7_t2 obj 0.1405091389655063
 x196_v7_t2 one_v7 1.0
 x196_v7_t2 teammax_t2 1.0
 x196_v7_t2 teammin_t2 -1.0
 x196_v7_t2 slots_t2 -1.0
 x196_v7_t2 window_x196 1.0
 x196_v7_t2 bottleneck_x196 0.6114452994243272
 x197_v7_t2 obj 0.1346446401504471
 x197_v7_t2 one_v7 1.0
 x197_v7_t2 teammax_t2 1.0
 x197_v7_t2 teammin_t2 -1.0
 x197_v7_t2 slots_t2 -1.0
 x197_v7_t2 window_x197 1.0
 x197_v7_t2 bottleneck_x197 0.6125297473175478
 x198_v7_t2 obj 0.12785164727227355
 x198_v7_t2 one_v7 1.0
 x198_v7_t2 teammax_t2 1.0
 x198_v7_t2 teammin_t2 -1.0
 x198_v7_t2 slots_t2 -1.0
 x198_v7_t2 window_x198 1.0
 x198_v7_t2 bottleneck_x198 0.6136714111435337
 x199_v7_t2 obj 0.1716316945816455
 x199_v7_t2 one_v7 1.0
 x199_v7_t2 teammax_t2 1.0
 x199_v7_t2 teammin_t2 -1.0
 x199_v7_t2 slots_t2 -1.0
 x199_v7_t2 window_x199 1.0
 x199_v7_t2 bottleneck_x199 0.6090164798633871
 x200_v7_t2 obj 0.17188609888588346
 x200_v7_t2 one_v7 1.0
 x200_v7_t2 teammax_t2 1.0
 x200_v7_t2 teammin_t2 -1.0
 x200_v7_t2 slots_t2 -1.0
 x200_v7_t2 window_x200 1.0
 x200_v7_t2 bottleneck_x200 0.6091424340262858
 x201_v7_t2 obj 0.16713802329110028
 x201_v7_t2 one_v7 1.0
 x201_v7_t2 teammax_t2 1.0
 x201_v7_t2 teammin_t2 -1.0
 x201_v7_t2 slots_t2 -1.0
 x201_v7_t2 window_x201 1.0
 x201_v7_t2 bottleneck_x201 0.6097522996917134
 x202_v7_t2 obj 0.16314782887968876
 x202_v7_t2 one_v7 1.0
 x202_v7_t2 teammax_t2 1.0
 x202_v7_t2 teammin_t2 -1.0
 x202_v7_t2 slots_t2 -1.0
 x202_v7_t2 window_x202 1.0
 x202_v7_t2 bottleneck_x202 0.6102793471464746
 x203_v0_t3 obj 0.04565543467509202
 x203_v0_t3 one_v0 1.0
 x203_v0_t3 teammax_t3 1.0
 x203_v0_t3 teammin_t3 -1.0
 x203_v0_t3 slots_t3 -1.0
 x203_v0_t3 window_x203 1.0
 x203_v0_t3 bottleneck_x203 0.9366025111080271
 x204_v0_t3 obj 0.4730785736472674
 x204_v0_t3 one_v0 1.0
 x204_v0_t3 teammax_t3 1.0
 x204_v0_t3 teammin_t3 -1.0
 x204_v0_t3 slots_t3 -1.0
 x204_v0_t3 window_x204 1.0
 x204_v0_t3 bottleneck_x204 0.4470484653316381
 x205_v0_t3 obj 0.6846076039995175
 x205_v0_t3 one_v0 1.0
 x205_v0_t3 teammax_t3 1.0
 x205_v0_t3 teammin_t3 -1.0
 x205_v0_t3 slots_t3 -1.0
 x205_v0_t3 window_x205 1.0
 x205_v0_t3 bottleneck_x205 0.44595746275345216
 x206_v0_t3 obj 0.2607507069801972
 x206_v0_t3 one_v0 1.0
 x206_v0_t3 teammax_t3 1.0
 x206_v0_t3 teammin_t3 -1.0
 x206_v0_t3 slots_t3 -1.0
 x206_v0_t3 window_x206 1.0
 x206_v0_t3 bottleneck_x206 0.5328445457191712
 x207_v0_t3 obj 0.25467570637121406
 x207_v0_t3 one_v0 1.0
 x207_v0_t3 teammax_t3 1.0
 x207_v0_t3 teammin_t3 -1.0
 x207_v0_t3 slots_t3 -1.0
 x207_v0_t3 window_x207 1.0
 x207_v0_t3 bottleneck_x207 0.5338380835491792
 x208_v0_t3 obj 0.2373566341141082
 x208_v0_t3 one_v0 1.0
 x208_v0_t3 teammax_t3 1.0
 x208_v0_t3 teammin_t3 -1.0
 x208_v0_t3 slots_t3 -1.0
 x208_v0_t3 window_x208 1.0
 x208_v0_t3 bottleneck_x208 0.5368846786151585
 x209_v0_t3 obj 0.2517036859866126
 x209_v0_t3 one_v0 1.0
 x209_v0_t3 teammax_t3 1.0
 x209_v0_t3 teammin_t3 -1.0
 x209_v0_t3 slots_t3 -1.0
 x209_v0_t3 window_x209 1.0
 x209_v0_t3 bottleneck_x209 0.5343403545933155
 x210_v0_t3 obj 0.26291868546551944
 x210_v0_t3 one_v0 1.0
 x210_v0_t3 teammax_t3 1.0
 x210_v0_t3 teammin_t3 -1.0
 x210_v0_t3 slots_t3 -1.0
 x210_v0_t3 window_x210 1.0
 x210_v0_t3 bottleneck_x210 0.5325042256934311
 x211_v1_t3 obj 0.19134471516174548
 x211_v1_t3 one_v1 1.0
 x211_v1_t3 teammax_t3 1.0
 x211_v1_t3 teammin_t3 -1.0
 x211_v1_t3 slots_t3 -1.0
 x211_v1_t3 window_x211 1.0
 x211_v1_t3 bottleneck_x211 0.5565666752668961
 x212_v1_t3 obj 0.19134471516174548
 x212_v1_t3 one_v1 1.0
 x212_v1_t3 teammax_t3 1.0
 x212_v1_t3 teammin_t3 -1.0
 x212_v1_t3 slots_t3 -1.0
 x212_v1_t3 window_x212 1.0
 x212_v1_t3 bottleneck_x212 0.5565666752668961
 x213_v1_t3 obj 0.19134471516174548
 x213_v1_t3 one_v1 1.0
 x213_v1_t3 teammax_t3 1.0
 x213_v1_t3 teammin_t3 -1.0
 x213_v1_t3 slots_t3 -1.0
 x213_v1_t3 window_x213 1.0
 x213_v1_t3 bottleneck_x213 0.5565666752668961
 x214_v1_t3 obj 0.19134471516174548
 x214_v1_t3 one_v1 1.0
 x214_v1_t3 teammax_t3 1.0
 x214_v1_t3 teammin_t3 -1.0
 x214_v1_t3 slots_t3 -1.0
 x214_v1_t3 window_x214 1.0
 x214_v1_t3 bottleneck_x214 0.5565666752668961
 x215_v1_t3 obj 0.19134471516174548
 x215_v1_t3 one_v1 1.0
 x215_v1_t3 teammax_t3 1.0
 x215_v1_t3 teammin_t3 -1.0
 x215_v1_t3 slots_t3 -1.0
 x215_v1_t3 window_x215 1.0
 x215_v1_t3 bottleneck_x215 0.5565666752668961
 x216_v1_t3 obj 0.19134471516174548
 x216_v1_t3 one_v1 1.0
 x216_v1_t3 teammax_t3 1.0
 x216_v1_t3 teammin_t3 -1.0
 x216_v1_t3 slots_t3 -1.0
 x216_v1_t3 window_x216 1.0
 x216_v1_t3 bottleneck_x216 0.5565666752668961
 x217_v1_t3 obj 0.19134471516174548
 x217_v1_t3 one_v1 1.0
 x217_v1_t3 teammax_t3 1.0
 x217_v1_t3 teammin_t3 -1.0
 x217_v1_t3 slots_t3 -1.0
 x217_v1_t3 window_x217 1.0
 x217_v1_t3 bottleneck_x217 0.5565666752668961
 x218_v1_t3 obj 0.19134471516174548
 x218_v1_t3 one_v1 1.0
 x218_v1_t3 teammax_t3 1.0
 x218_v1_t3 teammin_t3 -1.0
 x218_v1_t3 slots_t3 -1.0
 x218_v1_t3 window_x218 1.0
 x218_v1_t3 bottleneck_x218 0.5565666752668961
 x219_v2_t3 obj 0.14762252515183205
 x219_v2_t3 one_v2 1.0
 x219_v2_t3 teammax_t3 1.0
 x219_v2_t3 teammin_t3 -1.0
 x219_v2_t3 slots_t3 -1.0
 x219_v2_t3 window_x219 1.0
 x219_v2_t3 bottleneck_x219 0.6065698849973761
 x220_v2_t3 obj 0.1408578762477488
 x220_v2_t3 one_v2 1.0
 x220_v2_t3 teammax_t3 1.0
 x220_v2_t3 teammin_t3 -1.0
 x220_v2_t3 slots_t3 -1.0
 x220_v2_t3 window_x220 1.0
 x220_v2_t3 bottleneck_x220 0.4750403145101339
 x221_v2_t3 obj 0.14371878015861933
 x221_v2_t3 one_v2 1.0
 x221_v2_t3 teammax_t3 1.0
 x221_v2_t3 teammin_t3 -1.0
 x221_v2_t3 slots_t3 -1.0
 x221_v2_t3 window_x221 1.0
 x221_v2_t3 bottleneck_x221 0.47505859300784825
 x222_v2_t3 obj 0.1810098076090352
 x222_v2_t3 one_v2 1.0
 x222_v2_t3 teammax_t3 1.0
 x222_v2_t3 teammin_t3 -1.0
 x222_v2_t3 slots_t3 -1.0
 x222_v2_t3 window_x222 1.0
 x222_v2_t3 bottleneck_x222 0.6021998170671373
 x223_v2_t3 obj 0.16930014891231457
 x223_v2_t3 one_v2 1.0
 x223_v2_t3 teammax_t3 1.0
 x223_v2_t3 teammin_t3 -1.0
 x223_v2_t3 slots_t3 -1.0
 x223_v2_t3 window_x223 1.0
 x223_v2_t3 bottleneck_x223 0.6035028614165696
 x224_v2_t3 obj 0.03568697348424713
 x224_v2_t3 one_v2 1.0
 x224_v2_t3 teammax_t3 1.0
 x224_v2_t3 teammin_t3 -1.0
 x224_v2_t3 slots_t3 -1.0
 x224_v2_t3 window_x224 1.0
 x224_v2_t3 bottleneck_x224 0.6485193157366711
 x225_v2_t3 obj 0.16547502462460323
 x225_v2_t3 one_v2 1.0
 x225_v2_t3 teammax_t3 1.0
 x225_v2_t3 teammin_t3 -1.0
 x225_v2_t3 slots_t3 -1.0
 x225_v2_t3 window_x225 1.0
 x225_v2_t3 bottleneck_x225 0.6043617273797675
 x226_v2_t3 obj 0.13947005729523634
 x226_v2_t3 one_v2 1.0
 x226_v2_t3 teammax_t3 1.0
 x226_v2_t3 teammin_t3 -1.0
 x226_v2_t3 slots_t3 -1.0
 x226_v2_t3 window_x226 1.0
 x226_v2_t3 bottleneck_x226 0.6079017969786514
 x227_v2_t3 obj 0.13612010223424503
 x227_v2_t3 one_v2 1.0
 x227_v2_t3 teammax_t3 1.0
 x227_v2_t3 teammin_t3 -1.0
 x227_v2_t3 slots_t3 -1.0
 x227_v2_t3 window_x227 1.0
 x227_v2_t3 bottleneck_x227 0.6086672687869554
 x228_v2_t3 obj 0.13106879429483673
 x228_v2_t3 one_v2 1.0
 x228_v2_t3 teammax_t3 1.0
 x228_v2_t3 teammin_t3 -1.0
 x228_v2_t3 slots_t3 -1.0
 x228_v2_t3 window_x228 1.0
 x228_v2_t3 bottleneck_x228 0.6096537664149474
 x229_v2_t3 obj 0.19512947735612032
 x229_v2_t3 one_v2 1.0
 x229_v2_t3 teammax_t3 1.0
 x229_v2_t3 teammin_t3 -1.0
 x229_v2_t3 slots_t3 -1.0
 x229_v2_t3 window_x229 1.0
 x229_v2_t3 bottleneck_x229 0.6030030418554758
 x230_v3_t3 obj 1.0
 x230_v3_t3 one_v3 1.0
 x230_v3_t3 teammax_t3 1.0
 x230_v3_t3 teammin_t3 -1.0
 x230_v3_t3 slots_t3 -1.0
 x230_v3_t3 window_x230 1.0
 x230_v3_t3 bottleneck_x230 0.5253014905029652
 x231_v3_t3 obj 0.09477521102334559
 x231_v3_t3 one_v3 1.0
 x231_v3_t3 teammax_t3 1.0
 x231_v3_t3 teammin_t3 -1.0
 x231_v3_t3 slots_t3 -1.0
 x231_v3_t3 window_x231 1.0
 x231_v3_t3 bottleneck_x231 0.49544029014722407
 x232_v3_t3 obj 0.17210131985220806
 x232_v3_t3 one_v3 1.0
 x232_v3_t3 teammax_t3 1.0
 x232_v3_t3 teammin_t3 -1.0
 x232_v3_t3 slots_t3 -1.0
 x232_v3_t3 window_x232 1.0
 x232_v3_t3 bottleneck_x232 0.5217166654910347
 x233_v3_t3 obj 1.0
 x233_v3_t3 one_v3 1.0
 x233_v3_t3 teammax_t3 1.0
 x233_v3_t3 teammin_t3 -1.0
 x233_v3_t3 slots_t3 -1.0
 x233_v3_t3 window_x233 1.0
 x233_v3_t3 bottleneck_x233 0.5253014905029652
 x234_v3_t3 obj 1.0
 x234_v3_t3 one_v3 1.0
 x234_v3_t3 teammax_t3 1.0
 x234_v3_t3 teammin_t3 -1.0
 x234_v3_t3 slots_t3 -1.0
 x234_v3_t3 window_x234 1.0
 x234_v3_t3 bottleneck_x234 0.5253014905029652
 x235_v3_t3 obj 1.0
 x235_v3_t3 one_v3 1.0
 x235_v3_t3 teammax_t3 1.0
 x235_v3_t3 teammin_t3 -1.0
 x235_v3_t3 slots_t3 -1.0
 x235_v3_t3 window_x235 1.0
 x235_v3_t3 bottleneck_x235 0.5253014905029652
 x236_v3_t3 obj 1.0
 x236_v3_t3 one_v3 1.0
 x236_v3_t3 teammax_t3 1.0
 x236_v3_t3 teammin_t3 -1.0
 x236_v3_t3 slots_t3 -1.0
 x236_v3_t3 window_x236 1.0
 x236_v3_t3 bottleneck_x236 0.5253014905029652
 x237_v3_t3 obj 1.0
 x237_v3_t3 one_v3 1.0
 x237_v3_t3 teammax_t3 1.0
 x237_v3_t3 teammin_t3 -1.0
 x237_v3_t3 slots_t3 -1.0
 x237_v3_t3 window_x237 1.0
 x237_v3_t3 bottleneck_x237 0.5253014905029652
 x238_v3_t3 obj 1.0
 x238_v3_t3 one_v3 1.0
 x238_v3_t3 teammax_t3 1.0
 x238_v3_t3 teammin_t3 -1.0
 x238_v3_t3 slots_t3 -1.0
 x238_v3_t3 window_x238 1.0
 x238_v3_t3 bottleneck_x238 0.5253014905029652
 x239_v4_t3 obj 0.03948182884011618
 x239_v4_t3 one_v4 1.0
 x239_v4_t3 teammax_t3 1.0
 x239_v4_t3 teammin_t3 -1.0
 x239_v4_t3 slots_t3 -1.0
 x239_v4_t3 window_x239 1.0
 x239_v4_t3 bottleneck_x239 0.4167088951989107
 x240_v4_t3 obj 0.05601572165451348
 x240_v4_t3 one_v4 1.0
 x240_v4_t3 teammax_t3 1.0
 x240_v4_t3 teammin_t3 -1.0
 x240_v4_t3 slots_t3 -1.0
 x240_v4_t3 window_x240 1.0
 x240_v4_t3 bottleneck_x240 0.39144617728746645
 x241_v4_t3 obj 0.11908564536883323
 x241_v4_t3 one_v4 1.0
 x241_v4_t3 teammax_t3 1.0
 x241_v4_t3 teammin_t3 -1.0
 x241_v4_t3 slots_t3 -1.0
 x241_v4_t3 window_x241 1.0
 x241_v4_t3 bottleneck_x241 0.45613882984633325
 x242_v4_t3 obj 0.05610587339708603
 x242_v4_t3 one_v4 1.0
 x242_v4_t3 teammax_t3 1.0
 x242_v4_t3 teammin_t3 -1.0
 x242_v4_t3 slots_t3 -1.0
 x242_v4_t3 window_x242 1.0
 x242_v4_t3 bottleneck_x242 0.39254399742863877
 x243_v4_t3 obj 0.039291591049106664
 x243_v4_t3 one_v4 1.0
 x243_v4_t3 teammax_t3 1.0
 x243_v4_t3 teammin_t3 -1.0
 x243_v4_t3 slots_t3 -1.0
 x243_v4_t3 window_x243 1.0
 x243_v4_t3 bottleneck_x243 0.41713011118054333
 x244_v4_t3 obj 0.03896149090640472
 x244_v4_t3 one_v4 1.0
 x244_v4_t3 teammax_t3 1.0
 x244_v4_t3 teammin_t3 -1.0
 x244_v4_t3 slots_t3 -1.0
 x244_v4_t3 window_x244 1.0
 x244_v4_t3 bottleneck_x244 0.4178941022018172
 x245_v4_t3 obj 0.039548242843389834
 x245_v4_t3 one_v4 1.0
 x245_v4_t3 teammax_t3 1.0
 x245_v4_t3 teammin_t3 -1.0
 x245_v4_t3 slots_t3 -1.0
 x245_v4_t3 window_x245 1.0
 x245_v4_t3 bottleneck_x245 0.41656490281079733
 x246_v4_t3 obj 0.03919745552007733
 x246_v4_t3 one_v4 1.0
 x246_v4_t3 teammax_t3 1.0
 x246_v4_t3 teammin_t3 -1.0
 x246_v4_t3 slots_t3 -1.0
 x246_v4_t3 window_x246 1.0
 x246_v4_t3 bottleneck_x246 0.41735522976304607
 x247_v4_t3 obj 0.038354280118036446
 x247_v4_t3 one_v4 1.0
 x247_v4_t3 teammax_t3 1.0
 x247_v4_t3 teammin_t3 -1.0
 x247_v4_t3 slots_t3 -1.0
 x247_v4_t3 window_x247 1.0
 x247_v4_t3 bottleneck_x247 0.4193901184476203
 x248_v5_t3 obj 0.1665030450175098
 x248_v5_t3 one_v5 1.0
 x248_v5_t3 teammax_t3 1.0
 x248_v5_t3 teammin_t3 -1.0
 x248_v5_t3 slots_t3 -1.0
 x248_v5_t3 window_x248 1.0
 x248_v5_t3 bottleneck_x248 0.5601239750834146
 x249_v5_t3 obj 0.240616942199841
 x249_v5_t3 one_v5 1.0
 x249_v5_t3 teammax_t3 1.0
 x249_v5_t3 teammin_t3 -1.0
 x249_v5_t3 slots_t3 -1.0
 x249_v5_t3 window_x249 1.0
 x249_v5_t3 bottleneck_x249 0.5458254085423041
 x250_v5_t3 obj 0.18058857093061167
 x250_v5_t3 one_v5 1.0
 x250_v5_t3 teammax_t3 1.0
 x250_v5_t3 teammin_t3 -1.0
 x250_v5_t3 slots_t3 -1.0
 x250_v5_t3 window_x250 1.0
 x250_v5_t3 bottleneck_x250 0.5582830920258014
 x251_v5_t3 obj 0.16700803506756645
 x251_v5_t3 one_v5 1.0
 x251_v5_t3 teammax_t3 1.0
 x251_v5_t3 teammin_t3 -1.0
 x251_v5_t3 slots_t3 -1.0
 x251_v5_t3 window_x251 1.0
 x251_v5_t3 bottleneck_x251 0.5599171085847439
 x252_v5_t3 obj 0.15684184137378449
 x252_v5_t3 one_v5 1.0
 x252_v5_t3 teammax_t3 1.0
 x252_v5_t3 teammin_t3 -1.0
 x252_v5_t3 slots_t3 -1.0
 x252_v5_t3 window_x252 1.0
 x252_v5_t3 bottleneck_x252 0.5614406494176973
 x253_v5_t3 obj 0.158518538842387
 x253_v5_t3 one_v5 1.0
 x253_v5_t3 teammax_t3 1.0
 x253_v5_t3 teammin_t3 -1.0
 x253_v5_t3 slots_t3 -1.0
 x253_v5_t3 window_x253 1.0
 x253_v5_t3 bottleneck_x253 0.5613113226516776
 x254_v5_t3 obj 0.15298143093948993
 x254_v5_t3 one_v5 1.0
 x254_v5_t3 teammax_t3 1.0
 x254_v5_t3 teammin_t3 -1.0
 x254_v5_t3 slots_t3 -1.0
 x254_v5_t3 window_x254 1.0
 x254_v5_t3 bottleneck_x254 0.5621075374517804
 x255_v5_t3 obj 0.19148283946346628
 x255_v5_t3 one_v5 1.0
 x255_v5_t3 teammax_t3 1.0
 x255_v5_t3 teammin_t3 -1.0
 x255_v5_t3 slots_t3 -1.0
 x255_v5_t3 window_x255 1.0
 x255_v5_t3 bottleneck_x255 0.5577427496355832
 x256_v5_t3 obj 0.17820274814462636
 x256_v5_t3 one_v5 1.0
 x256_v5_t3 teammax_t3 1.0
 x256_v5_t3 teammin_t3 -1.0
 x256_v5_t3 slots_t3 -1.0
 x256_v5_t3 window_x256 1.0
 x256_v5_t3 bottleneck_x256 0.5584397675721822
 x257_v6_t3 obj 0.3520805471408046
 x257_v6_t3 one_v6 1.0
 x257_v6_t3 teammax_t3 1.0
 x257_v6_t3 teammin_t3 -1.0
 x257_v6_t3 slots_t3 -1.0
 x257_v6_t3 window_x257 1.0
 x257_v6_t3 bottleneck_x257 0.46308429791654543
 x258_v6_t3 obj 0.7159112288792546
 x258_v6_t3 one_v6 1.0
 x258_v6_t3 teammax_t3 1.0
 x258_v6_t3 teammin_t3 -1.0
 x258_v6_t3 slots_t3 -1.0
 x258_v6_t3 window_x258 1.0
 x258_v6_t3 bottleneck_x258 0.42080374920647406
 x259_v6_t3 obj 0.39508002338888
 x259_v6_t3 one_v6 1.0
 x259_v6_t3 teammax_t3 1.0
 x259_v6_t3 teammin_t3 -1.0
 x259_v6_t3 slots_t3 -1.0
 x259_v6_t3 window_x259 1.0
 x259_v6_t3 bottleneck_x259 0.42329041802848605
 x260_v6_t3 obj 0.42879901449434726
 x260_v6_t3 one_v6 1.0
 x260_v6_t3 teammax_t3 1.0
 x260_v6_t3 teammin_t3 -1.0
 x260_v6_t3 slots_t3 -1.0
 x260_v6_t3 window_x260 1.0
 x260_v6_t3 bottleneck_x260 0.42295316566788516
 x261_v6_t3 obj 0.3863522044574835
 x261_v6_t3 one_v6 1.0
 x261_v6_t3 teammax_t3 1.0
 x261_v6_t3 teammin_t3 -1.0
 x261_v6_t3 slots_t3 -1.0
 x261_v6_t3 window_x261 1.0
 x261_v6_t3 bottleneck_x261 0.4606148827043824
 x262_v6_t3 obj 0.3793226241267451
 x262_v6_t3 one_v6 1.0
 x262_v6_t3 teammax_t3 1.0
 x262_v6_t3 teammin_t3 -1.0
 x262_v6_t3 slots_t3 -1.0
 x262_v6_t3 window_x262 1.0
 x262_v6_t3 bottleneck_x262 0.46109642591283867
 x263_v6_t3 obj 0.3570147921971075
 x263_v6_t3 one_v6 1.0
 x263_v6_t3 teammax_t3 1.0
 x263_v6_t3 teammin_t3 -1.0
 x263_v6_t3 slots_t3 -1.0
 x263_v6_t3 window_x263 1.0
 x263_v6_t3 bottleneck_x263 0.4627092826422727
 x264_v6_t3 obj 0.3480772076437478
 x264_v6_t3 one_v6 1.0
 x264_v6_t3 teammax_t3 1.0
 x264_v6_t3 teammin_t3 -1.0
 x264_v6_t3 slots_t3 -1.0
 x264_v6_t3 window_x264 1.0
 x264_v6_t3 bottleneck_x264 0.46339833155694143
 x265_v7_t3 obj 0.14527626150081946
 x265_v7_t3 one_v7 1.0
 x265_v7_t3 teammax_t3 1.0
 x265_v7_t3 teammin_t3 -1.0
 x265_v7_t3 slots_t3 -1.0
 x265_v7_t3 window_x265 1.0
 x265_v7_t3 bottleneck_x265 0.5479047663904564
 x266_v7_t3 obj 0.1587882193669068
 x266_v7_t3 one_v7 1.0
 x266_v7_t3 teammax_t3 1.0
 x266_v7_t3 teammin_t3 -1.0
 x266_v7_t3 slots_t3 -1.0
 x266_v7_t3 window_x266 1.0
 x266_v7_t3 bottleneck_x266 0.52878153169415
 x267_v7_t3 obj 0.14365403422824657
 x267_v7_t3 one_v7 1.0
 x267_v7_t3 teammax_t3 1.0
 x267_v7_t3 teammin_t3 -1.0
 x267_v7_t3 slots_t3 -1.0
 x267_v7_t3 window_x267 1.0
 x267_v7_t3 bottleneck_x267 0.5470535330236841
 x268_v7_t3 obj 0.17102619407456648
 x268_v7_t3 one_v7 1.0
 x268_v7_t3 teammax_t3 1.0
 x268_v7_t3 teammin_t3 -1.0
 x268_v7_t3 slots_t3 -1.0
 x268_v7_t3 window_x268 1.0
 x268_v7_t3 bottleneck_x268 0.5443598484459978
 x269_v7_t3 obj 0.16095973885037188
 x269_v7_t3 one_v7 1.0
 x269_v7_t3 teammax_t3 1.0
 x269_v7_t3 teammin_t3 -1.0
 x269_v7_t3 slots_t3 -1.0
 x269_v7_t3 window_x269 1.0
 x269_v7_t3 bottleneck_x269 0.5457103712112378
 x270_v7_t3 obj 0.1407124279805944
 x270_v7_t3 one_v7 1.0
 x270_v7_t3 teammax_t3 1.0
 x270_v7_t3 teammin_t3 -1.0
 x270_v7_t3 slots_t3 -1.0
 x270_v7_t3 window_x270 1.0
 x270_v7_t3 bottleneck_x270 0.5489013809750439
 x271_v7_t3 obj 0.1309496965324949
 x271_v7_t3 one_v7 1.0
 x271_v7_t3 teammax_t3 1.0
 x271_v7_t3 teammin_t3 -1.0
 x271_v7_t3 slots_t3 -1.0
 x271_v7_t3 window_x271 1.0
 x271_v7_t3 bottleneck_x271 0.5505173420500256
 x272_v7_t3 obj 0.17129626006726736
 x272_v7_t3 one_v7 1.0
 x272_v7_t3 teammax_t3 1.0
 x272_v7_t3 teammin_t3 -1.0
 x272_v7_t3 slots_t3 -1.0
 x272_v7_t3 window_x272 1.0
 x272_v7_t3 bottleneck_x272 0.5456219195783595
 x273_v7_t3 obj 0.1663910349255664
 x273_v7_t3 one_v7 1.0
 x273_v7_t3 teammax_t3 1.0
 x273_v7_t3 teammin_t3 -1.0
 x273_v7_t3 slots_t3 -1.0
 x273_v7_t3 window_x273 1.0
 x273_v7_t3 bottleneck_x273 0.546320199108617
 x274_v0_t0 obj 0.07663020384822461
 x274_v0_t0 one_v0 1.0
 x274_v0_t0 teammax_t0 1.0
 x274_v0_t0 teammin_t0 -1.0
 x274_v0_t0 slots_t0 -1.0
 x274_v0_t0 window_x274 1.0
 x274_v0_t0 bottleneck_x274 0.5214010083536754
 x275_v0_t0 obj 0.07663020384822461
 x275_v0_t0 one_v0 1.0
 x275_v0_t0 teammax_t0 1.0
 x275_v0_t0 teammin_t0 -1.0
 x275_v0_t0 slots_t0 -1.0
 x275_v0_t0 window_x275 1.0
 x275_v0_t0 bottleneck_x275 0.5214010083536754
 x276_v0_t0 obj 0.07663020384822461
 x276_v0_t0 one_v0 1.0
 x276_v0_t0 teammax_t0 1.0
 x276_v0_t0 teammin_t0 -1.0
 x276_v0_t0 slots_t0 -1.0
 x276_v0_t0 window_x276 1.0
 x276_v0_t0 bottleneck_x276 0.5214010083536754
 x277_v0_t0 obj 0.07663020384822461
 x277_v0_t0 one_v0 1.0
 x277_v0_t0 teammax_t0 1.0
 x277_v0_t0 teammin_t0 -1.0
 x277_v0_t0 slots_t0 -1.0
 x277_v0_t0 window_x277 1.0
 x277_v0_t0 bottleneck_x277 0.5214010083536754
 x278_v0_t0 obj 0.07663020384822461
 x278_v0_t0 one_v0 1.0
 x278_v0_t0 teammax_t0 1.0
 x278_v0_t0 teammin_t0 -1.0
 x278_v0_t0 slots_t0 -1.0
 x278_v0_t0 window_x278 1.0
 x278_v0_t0 bottleneck_x278 0.5214010083536754
 x279_v1_t0 obj 0.03552485215102111
 x279_v1_t0 one_v1 1.0
 x279_v1_t0 teammax_t0 1.0
 x279_v1_t0 teammin_t0 -1.0
 x279_v1_t0 slots_t0 -1.0
 x279_v1_t0 window_x279 1.0
 x279_v1_t0 bottleneck_x279 0.47157292950246626
 x280_v1_t0 obj 0.03552485215102111
 x280_v1_t0 one_v1 1.0
 x280_v1_t0 teammax_t0 1.0
 x280_v1_t0 teammin_t0 -1.0
 x280_v1_t0 slots_t0 -1.0
 x280_v1_t0 window_x280 1.0
 x280_v1_t0 bottleneck_x280 0.47157292950246626
 x281_v1_t0 obj 0.03552485215102111
 x281_v1_t0 one_v1 1.0
 x281_v1_t0 teammax_t0 1.0
 x281_v1_t0 teammin_t0 -1.0
 x281_v1_t0 slots_t0 -1.0
 x281_v1_t0 window_x281 1.0
 x281_v1_t0 bottleneck_x281 0.47157292950246626
 x282_v1_t0 obj 0.03552485215102111
 x282_v1_t0 one_v1 1.0
 x282_v1_t0 teammax_t0 1.0
 x282_v1_t0 teammin_t0 -1.0
 x282_v1_t0 slots_t0 -1.0
 x282_v1_t0 window_x282 1.0
 x282_v1_t0 bottleneck_x282 0.47157292950246626
 x283_v1_t0 obj 0.03552485215102111
 x283_v1_t0 one_v1 1.0
 x283_v1_t0 teammax_t0 1.0
 x283_v1_t0 teammin_t0 -1.0
 x283_v1_t0 slots_t0 -1.0
 x283_v1_t0 window_x283 1.0
 x283_v1_t0 bottleneck_x283 0.47157292950246626
 x284_v2_t0 obj 0.054674952638506594
 x284_v2_t0 one_v2 1.0
 x284_v2_t0 teammax_t0 1.0
 x284_v2_t0 teammin_t0 -1.0
 x284_v2_t0 slots_t0 -1.0
 x284_v2_t0 window_x284 1.0
 x284_v2_t0 bottleneck_x284 0.5371486079048198
 x285_v2_t0 obj 0.11513158854121343
 x285_v2_t0 one_v2 1.0
 x285_v2_t0 teammax_t0 1.0
 x285_v2_t0 teammin_t0 -1.0
 x285_v2_t0 slots_t0 -1.0
 x285_v2_t0 window_x285 1.0
 x285_v2_t0 bottleneck_x285 0.5176000979917459
 x286_v2_t0 obj 0.05462656411147939
 x286_v2_t0 one_v2 1.0
 x286_v2_t0 teammax_t0 1.0
 x286_v2_t0 teammin_t0 -1.0
 x286_v2_t0 slots_t0 -1.0
 x286_v2_t0 window_x286 1.0
 x286_v2_t0 bottleneck_x286 0.5408519495051265
 x287_v2_t0 obj 0.11508320001418627
 x287_v2_t0 one_v2 1.0
 x287_v2_t0 teammax_t0 1.0
 x287_v2_t0 teammin_t0 -1.0
 x287_v2_t0 slots_t0 -1.0
 x287_v2_t0 window_x287 1.0
 x287_v2_t0 bottleneck_x287 0.5213034395920526
 x288_v2_t0 obj 0.11513158854121343
 x288_v2_t0 one_v2 1.0
 x288_v2_t0 teammax_t0 1.0
 x288_v2_t0 teammin_t0 -1.0
 x288_v2_t0 slots_t0 -1.0
 x288_v2_t0 window_x288 1.0
 x288_v2_t0 bottleneck_x288 0.5176000979917459
 x289_v3_t0 obj 0.05136284467666469
 x289_v3_t0 one_v3 1.0
 x289_v3_t0 teammax_t0 1.0
 x289_v3_t0 teammin_t0 -1.0
 x289_v3_t0 slots_t0 -1.0
 x289_v3_t0 window_x289 1.0
 x289_v3_t0 bottleneck_x289 0.5344331151340767
 x290_v3_t0 obj 0.05136284467666469
 x290_v3_t0 one_v3 1.0
 x290_v3_t0 teammax_t0 1.0
 x290_v3_t0 teammin_t0 -1.0
 x290_v3_t0 slots_t0 -1.0
 x290_v3_t0 window_x290 1.0
 x290_v3_t0 bottleneck_x290 0.5344331151340767
 x291_v3_t0 obj 0.05136284467666469
 x291_v3_t0 one_v3 1.0
 x291_v3_t0 teammax_t0 1.0
 x291_v3_t0 teammin_t0 -1.0
 x291_v3_t0 slots_t0 -1.0
 x291_v3_t0 window_x291 1.0
 x291_v3_t0 bottleneck_x291 0.5344331151340767
 x292_v3_t0 obj 0.05136284467666469
 x292_v3_t0 one_v3 1.0
 x292_v3_t0 teammax_t0 1.0
 x292_v3_t0 teammin_t0 -1.0
 x292_v3_t0 slots_t0 -1.0
 x292_v3_t0 window_x292 1.0
 x292_v3_t0 bottleneck_x292 0.5344331151340767
 x293_v3_t0 obj 0.05136284467666469
 x293_v3_t0 one_v3 1.0
 x293_v3_t0 teammax_t0 1.0
 x293_v3_t0 teammin_t0 -1.0
 x293_v3_t0 slots_t0 -1.0
 x293_v3_t0 window_x293 1.0
 x293_v3_t0 bottleneck_x293 0.5344331151340767
 x294_v4_t0 obj 0.03222552577148668
 x294_v4_t0 one_v4 1.0
 x294_v4_t0 teammax_t0 1.0
 x294_v4_t0 teammin_t0 -1.0
 x294_v4_t0 slots_t0 -1.0
 x294_v4_t0 window_x294 1.0
 x294_v4_t0 bottleneck_x294 0.4380905686516863
 x295_v4_t0 obj 0.03222552577148668
 x295_v4_t0 one_v4 1.0
 x295_v4_t0 teammax_t0 1.0
 x295_v4_t0 teammin_t0 -1.0
 x295_v4_t0 slots_t0 -1.0
 x295_v4_t0 window_x295 1.0
 x295_v4_t0 bottleneck_x295 0.4380905686516863
 x296_v4_t0 obj 0.03222552577148668
 x296_v4_t0 one_v4 1.0
 x296_v4_t0 teammax_t0 1.0
 x296_v4_t0 teammin_t0 -1.0
 x296_v4_t0 slots_t0 -1.0
 x296_v4_t0 window_x296 1.0
 x296_v4_t0 bottleneck_x296 0.4380905686516863
 x297_v4_t0 obj 0.03222552577148668
 x297_v4_t0 one_v4 1.0
 x297_v4_t0 teammax_t0 1.0
 x297_v4_t0 teammin_t0 -1.0
 x297_v4_t0 slots_t0 -1.0
 x297_v4_t0 window_x297 1.0
 x297_v4_t0 bottleneck_x297 0.4380905686516863
 x298_v4_t0 obj 0.03222552577148668
 x298_v4_t0 one_v4 1.0
 x298_v4_t0 teammax_t0 1.0
 x298_v4_t0 teammin_t0 -1.0
 x298_v4_t0 slots_t0 -1.0
 x298_v4_t0 window_x298 1.0
 x298_v4_t0 bottleneck_x298 0.4380905686516863
 x299_v5_t0 obj 0.062199858770012065
 x299_v5_t0 one_v5 1.0
 x299_v5_t0 teammax_t0 1.0
 x299_v5_t0 teammin_t0 -1.0
 x299_v5_t0 slots_t0 -1.0
 x299_v5_t0 window_x299 1.0
 x299_v5_t0 bottleneck_x299 0.45683784092525487
 x300_v5_t0 obj 0.062199858770012065
 x300_v5_t0 one_v5 1.0
 x300_v5_t0 teammax_t0 1.0
 x300_v5_t0 teammin_t0 -1.0
 x300_v5_t0 slots_t0 -1.0
 x300_v5_t0 window_x300 1.0
 x300_v5_t0 bottleneck_x300 0.45683784092525487
 x301_v5_t0 obj 0.062199858770012065
 x301_v5_t0 one_v5 1.0
 x301_v5_t0 teammax_t0 1.0
 x301_v5_t0 teammin_t0 -1.0
 x301_v5_t0 slots_t0 -1.0
 x301_v5_t0 window_x301 1.0
 x301_v5_t0 bottleneck_x301 0.45683784092525487
 x302_v5_t0 obj 0.062199858770012065
 x302_v5_t0 one_v5 1.0
 x302_v5_t0 teammax_t0 1.0
 x302_v5_t0 teammin_t0 -1.0
 x302_v5_t0 slots_t0 -1.0
 x302_v5_t0 window_x302 1.0
 x302_v5_t0 bottleneck_x302 0.45683784092525487
 x303_v5_t0 obj 0.062199858770012065
 x303_v5_t0 one_v5 1.0
 x303_v5_t0 teammax_t0 1.0
 x303_v5_t0 teammin_t0 -1.0
 x303_v5_t0 slots_t0 -1.0
 x303_v5_t0 window_x303 1.0
 x303_v5_t0 bottleneck_x303 0.45683784092525487
 x304_v6_t0 obj 0.06720410238788956
 x304_v6_t0 one_v6 1.0
 x304_v6_t0 teammax_t0 1.0
 x304_v6_t0 teammin_t0 -1.0
 x304_v6_t0 slots_t0 -1.0
 x304_v6_t0 window_x304 1.0
 x304_v6_t0 bottleneck_x304 0.49562596024068084
 x305_v6_t0 obj 0.05681348085192095
 x305_v6_t0 one_v6 1.0
 x305_v6_t0 teammax_t0 1.0
 x305_v6_t0 teammin_t0 -1.0
 x305_v6_t0 slots_t0 -1.0
 x305_v6_t0 window_x305 1.0
 x305_v6_t0 bottleneck_x305 0.504276858764837
 x306_v6_t0 obj 0.06715679718609434
 x306_v6_t0 one_v6 1.0
 x306_v6_t0 teammax_t0 1.0
 x306_v6_t0 teammin_t0 -1.0
 x306_v6_t0 slots_t0 -1.0
 x306_v6_t0 window_x306 1.0
 x306_v6_t0 bottleneck_x306 0.49932930184098756
 x307_v6_t0 obj 0.06825777155508107
 x307_v6_t0 one_v6 1.0
 x307_v6_t0 teammax_t0 1.0
 x307_v6_t0 teammin_t0 -1.0
 x307_v6_t0 slots_t0 -1.0
 x307_v6_t0 window_x307 1.0
 x307_v6_t0 bottleneck_x307 0.4993098989089222
 x308_v6_t0 obj 0.05676617565012572
 x308_v6_t0 one_v6 1.0
 x308_v6_t0 teammax_t0 1.0
 x308_v6_t0 teammin_t0 -1.0
 x308_v6_t0 slots_t0 -1.0
 x308_v6_t0 window_x308 1.0
 x308_v6_t0 bottleneck_x308 0.5079802003651437
 x309_v7_t0 obj 0.13699079052789898
 x309_v7_t0 one_v7 1.0
 x309_v7_t0 teammax_t0 1.0
 x309_v7_t0 teammin_t0 -1.0
 x309_v7_t0 slots_t0 -1.0
 x309_v7_t0 window_x309 1.0
 x309_v7_t0 bottleneck_x309 0.4281131032688345
 x310_v7_t0 obj 0.13699079052789898
 x310_v7_t0 one_v7 1.0
 x310_v7_t0 teammax_t0 1.0
 x310_v7_t0 teammin_t0 -1.0
 x310_v7_t0 slots_t0 -1.0
 x310_v7_t0 window_x310 1.0
 x310_v7_t0 bottleneck_x310 0.4281131032688345
 x311_v7_t0 obj 0.13699079052789898
 x311_v7_t0 one_v7 1.0
 x311_v7_t0 teammax_t0 1.0
 x311_v7_t0 teammin_t0 -1.0
 x311_v7_t0 slots_t0 -1.0
 x311_v7_t0 window_x311 1.0
 x311_v7_t0 bottleneck_x311 0.4281131032688345
 x312_v7_t0 obj 0.13699079052789898
 x312_v7_t0 one_v7 1.0
 x312_v7_t0 teammax_t0 1.0
 x312_v7_t0 teammin_t0 -1.0
 x312_v7_t0 slots_t0 -1.0
 x312_v7_t0 window_x312 1.0
 x312_v7_t0 bottleneck_x312 0.4281131032688345
 x313_v7_t0 obj 0.13699079052789898
 x313_v7_t0 one_v7 1.0
 x313_v7_t0 teammax_t0 1.0
 x313_v7_t0 teammin_t0 -1.0
 x313_v7_t0 slots_t0 -1.0
 x313_v7_t0 window_x313 1.0
 x313_v7_t0 bottleneck_x313 0.4281131032688345
 x314_v0_t1 obj 0.417572869803118
 x314_v0_t1 one_v0 1.0
 x314_v0_t1 teammax_t1 1.0
 x314_v0_t1 teammin_t1 -1.0
 x314_v0_t1 slots_t1 -1.0
 x314_v0_t1 window_x314 1.0
 x314_v0_t1 bottleneck_x314 0.5516171238182684
 x315_v0_t1 obj 0.417572869803118
 x315_v0_t1 one_v0 1.0
 x315_v0_t1 teammax_t1 1.0
 x315_v0_t1 teammin_t1 -1.0
 x315_v0_t1 slots_t1 -1.0
 x315_v0_t1 window_x315 1.0
 x315_v0_t1 bottleneck_x315 0.5516171238182684
 x316_v0_t1 obj 0.417572869803118
 x316_v0_t1 one_v0 1.0
 x316_v0_t1 teammax_t1 1.0
 x316_v0_t1 teammin_t1 -1.0
 x316_v0_t1 slots_t1 -1.0
 x316_v0_t1 window_x316 1.0
 x316_v0_t1 bottleneck_x316 0.5516171238182684
 x317_v0_t1 obj 0.417572869803118
 x317_v0_t1 one_v0 1.0
 x317_v0_t1 teammax_t1 1.0
 x317_v0_t1 teammin_t1 -1.0
 x317_v0_t1 slots_t1 -1.0
 x317_v0_t1 window_x317 1.0
 x317_v0_t1 bottleneck_x317 0.5516171238182684
 x318_v0_t1 obj 0.417572869803118
 x318_v0_t1 one_v0 1.0
 x318_v0_t1 teammax_t1 1.0
 x318_v0_t1 teammin_t1 -1.0
 x318_v0_t1 slots_t1 -1.0
 x318_v0_t1 window_x318 1.0
 x318_v0_t1 bottleneck_x318 0.5516171238182684
 x319_v1_t1 obj 0.03804420578299329
 x319_v1_t1 one_v1 1.0
 x319_v1_t1 teammax_t1 1.0
 x319_v1_t1 teammin_t1 -1.0
 x319_v1_t1 slots_t1 -1.0
 x319_v1_t1 window_x319 1.0
 x319_v1_t1 bottleneck_x319 0.5542534611121693
 x320_v1_t1 obj 0.03804420578299329
 x320_v1_t1 one_v1 1.0
 x320_v1_t1 teammax_t1 1.0
 x320_v1_t1 teammin_t1 -1.0
 x320_v1_t1 slots_t1 -1.0
 x320_v1_t1 window_x320 1.0
 x320_v1_t1 bottleneck_x320 0.5542534611121693
 x321_v1_t1 obj 0.03804420578299329
 x321_v1_t1 one_v1 1.0
 x321_v1_t1 teammax_t1 1.0
 x321_v1_t1 teammin_t1 -1.0
 x321_v1_t1 slots_t1 -1.0
 x321_v1_t1 window_x321 1.0
 x321_v1_t1 bottleneck_x321 0.5542534611121693
 x322_v1_t1 obj 0.03804420578299329
 x322_v1_t1 one_v1 1.0
 x322_v1_t1 teammax_t1 1.0
 x322_v1_t1 teammin_t1 -1.0
 x322_v1_t1 slots_t1 -1.0
 x322_v1_t1 window_x322 1.0
 x322_v1_t1 bottleneck_x322 0.5542534611121693
 x323_v1_t1 obj 0.03804420578299329
 x323_v1_t1 one_v1 1.0
 x323_v1_t1 teammax_t1 1.0
 x323_v1_t1 teammin_t1 -1.0
 x323_v1_t1 slots_t1 -1.0
 x323_v1_t1 window_x323 1.0
 x323_v1_t1 bottleneck_x323 0.5542534611121693
 x324_v2_t1 obj 0.05492257174004204
 x324_v2_t1 one_v2 1.0
 x324_v2_t1 teammax_t1 1.0
 x324_v2_t1 teammin_t1 -1.0
 x324_v2_t1 slots_t1 -1.0
 x324_v2_t1 window_x324 1.0
 x324_v2_t1 bottleneck_x324 0.575591312101237
 x325_v2_t1 obj 0.11537920764274888
 x325_v2_t1 one_v2 1.0
 x325_v2_t1 teammax_t1 1.0
 x325_v2_t1 teammin_t1 -1.0
 x325_v2_t1 slots_t1 -1.0
 x325_v2_t1 window_x325 1.0
 x325_v2_t1 bottleneck_x325 0.5560428021881633
 x326_v2_t1 obj 0.11537920764274888
 x326_v2_t1 one_v2 1.0
 x326_v2_t1 teammax_t1 1.0
 x326_v2_t1 teammin_t1 -1.0
 x326_v2_t1 slots_t1 -1.0
 x326_v2_t1 window_x326 1.0
 x326_v2_t1 bottleneck_x326 0.5560428021881633
 x327_v2_t1 obj 0.04651791165182624
 x327_v2_t1 one_v2 1.0
 x327_v2_t1 teammax_t1 1.0
 x327_v2_t1 teammin_t1 -1.0
 x327_v2_t1 slots_t1 -1.0
 x327_v2_t1 window_x327 1.0
 x327_v2_t1 bottleneck_x327 0.5959773626918643
 x328_v2_t1 obj 0.05492257174004204
 x328_v2_t1 one_v2 1.0
 x328_v2_t1 teammax_t1 1.0
 x328_v2_t1 teammin_t1 -1.0
 x328_v2_t1 slots_t1 -1.0
 x328_v2_t1 window_x328 1.0
 x328_v2_t1 bottleneck_x328 0.575591312101237
 x329_v3_t1 obj 0.05168722569967612
 x329_v3_t1 one_v3 1.0
 x329_v3_t1 teammax_t1 1.0
 x329_v3_t1 teammin_t1 -1.0
 x329_v3_t1 slots_t1 -1.0
 x329_v3_t1 window_x329 1.0
 x329_v3_t1 bottleneck_x329 0.5728758193304939
 x330_v3_t1 obj 0.05168722569967612
 x330_v3_t1 one_v3 1.0
 x330_v3_t1 teammax_t1 1.0
 x330_v3_t1 teammin_t1 -1.0
 x330_v3_t1 slots_t1 -1.0
 x330_v3_t1 window_x330 1.0
 x330_v3_t1 bottleneck_x330 0.5728758193304939
 x331_v3_t1 obj 0.05168722569967612
 x331_v3_t1 one_v3 1.0
 x331_v3_t1 teammax_t1 1.0
 x331_v3_t1 teammin_t1 -1.0
 x331_v3_t1 slots_t1 -1.0
 x331_v3_t1 window_x331 1.0
 x331_v3_t1 bottleneck_x331 0.5728758193304939
 x332_v3_t1 obj 0.05168722569967612
 x332_v3_t1 one_v3 1.0
 x332_v3_t1 teammax_t1 1.0
 x332_v3_t1 teammin_t1 -1.0
 x332_v3_t1 slots_t1 -1.0
 x332_v3_t1 window_x332 1.0
 x332_v3_t1 bottleneck_x332 0.5728758193304939
 x333_v3_t1 obj 0.05168722569967612
 x333_v3_t1 one_v3 1.0
 x333_v3_t1 teammax_t1 1.0
 x333_v3_t1 teammin_t1 -1.0
 x333_v3_t1 slots_t1 -1.0
 x333_v3_t1 window_x333 1.0
 x333_v3_t1 bottleneck_x333 0.5728758193304939
 x334_v4_t1 obj 0.03243346232469913
 x334_v4_t1 one_v4 1.0
 x334_v4_t1 teammax_t1 1.0
 x334_v4_t1 teammin_t1 -1.0
 x334_v4_t1 slots_t1 -1.0
 x334_v4_t1 window_x334 1.0
 x334_v4_t1 bottleneck_x334 0.4765332728481036
 x335_v4_t1 obj 0.03243346232469913
 x335_v4_t1 one_v4 1.0
 x335_v4_t1 teammax_t1 1.0
 x335_v4_t1 teammin_t1 -1.0
 x335_v4_t1 slots_t1 -1.0
 x335_v4_t1 window_x335 1.0
 x335_v4_t1 bottleneck_x335 0.4765332728481036
 x336_v4_t1 obj 0.03243346232469913
 x336_v4_t1 one_v4 1.0
 x336_v4_t1 teammax_t1 1.0
 x336_v4_t1 teammin_t1 -1.0
 x336_v4_t1 slots_t1 -1.0
 x336_v4_t1 window_x336 1.0
 x336_v4_t1 bottleneck_x336 0.4765332728481036
 x337_v4_t1 obj 0.03243346232469913
 x337_v4_t1 one_v4 1.0
 x337_v4_t1 teammax_t1 1.0
 x337_v4_t1 teammin_t1 -1.0
 x337_v4_t1 slots_t1 -1.0
 x337_v4_t1 window_x337 1.0
 x337_v4_t1 bottleneck_x337 0.4765332728481036
 x338_v4_t1 obj 0.03243346232469913
 x338_v4_t1 one_v4 1.0
 x338_v4_t1 teammax_t1 1.0
 x338_v4_t1 teammin_t1 -1.0
 x338_v4_t1 slots_t1 -1.0
 x338_v4_t1 window_x338 1.0
 x338_v4_t1 bottleneck_x338 0.4765332728481036
 x339_v5_t1 obj 0.08690247786078929
 x339_v5_t1 one_v5 1.0
 x339_v5_t1 teammax_t1 1.0
 x339_v5_t1 teammin_t1 -1.0
 x339_v5_t1 slots_t1 -1.0
 x339_v5_t1 window_x339 1.0
 x339_v5_t1 bottleneck_x339 0.536667500507347
 x340_v5_t1 obj 0.08690247786078929
 x340_v5_t1 one_v5 1.0
 x340_v5_t1 teammax_t1 1.0
 x340_v5_t1 teammin_t1 -1.0
 x340_v5_t1 slots_t1 -1.0
 x340_v5_t1 window_x340 1.0
 x340_v5_t1 bottleneck_x340 0.536667500507347
 x341_v5_t1 obj 0.08690247786078929
 x341_v5_t1 one_v5 1.0
 x341_v5_t1 teammax_t1 1.0
 x341_v5_t1 teammin_t1 -1.0
 x341_v5_t1 slots_t1 -1.0
 x341_v5_t1 window_x341 1.0
 x341_v5_t1 bottleneck_x341 0.536667500507347
 x342_v5_t1 obj 0.08690247786078929
 x342_v5_t1 one_v5 1.0
 x342_v5_t1 teammax_t1 1.0
 x342_v5_t1 teammin_t1 -1.0
 x342_v5_t1 slots_t1 -1.0
 x342_v5_t1 window_x342 1.0
 x342_v5_t1 bottleneck_x342 0.536667500507347
 x343_v5_t1 obj 0.08690247786078929
 x343_v5_t1 one_v5 1.0
 x343_v5_t1 teammax_t1 1.0
 x343_v5_t1 teammin_t1 -1.0
 x343_v5_t1 slots_t1 -1.0
 x343_v5_t1 window_x343 1.0
 x343_v5_t1 bottleneck_x343 0.536667500507347
 x344_v6_t1 obj 0.1239172624338944
 x344_v6_t1 one_v6 1.0
 x344_v6_t1 teammax_t1 1.0
 x344_v6_t1 teammin_t1 -1.0
 x344_v6_t1 slots_t1 -1.0
 x344_v6_t1 window_x344 1.0
 x344_v6_t1 bottleneck_x344 0.5285796290659907
 x345_v6_t1 obj 0.1239172624338944
 x345_v6_t1 one_v6 1.0
 x345_v6_t1 teammax_t1 1.0
 x345_v6_t1 teammin_t1 -1.0
 x345_v6_t1 slots_t1 -1.0
 x345_v6_t1 window_x345 1.0
 x345_v6_t1 bottleneck_x345 0.5285796290659907
 x346_v6_t1 obj 0.1239172624338944
 x346_v6_t1 one_v6 1.0
 x346_v6_t1 teammax_t1 1.0
 x346_v6_t1 teammin_t1 -1.0
 x346_v6_t1 slots_t1 -1.0
 x346_v6_t1 window_x346 1.0
 x346_v6_t1 bottleneck_x346 0.5285796290659907
 x347_v6_t1 obj 0.1239172624338944
 x347_v6_t1 one_v6 1.0
 x347_v6_t1 teammax_t1 1.0
 x347_v6_t1 teammin_t1 -1.0
 x347_v6_t1 slots_t1 -1.0
 x347_v6_t1 window_x347 1.0
 x347_v6_t1 bottleneck_x347 0.5285796290659907
 x348_v6_t1 obj 0.1239172624338944
 x348_v6_t1 one_v6 1.0
 x348_v6_t1 teammax_t1 1.0
 x348_v6_t1 teammin_t1 -1.0
 x348_v6_t1 slots_t1 -1.0
 x348_v6_t1 window_x348 1.0
 x348_v6_t1 bottleneck_x348 0.5285796290659907
 x349_v7_t1 obj 0.09574652571395913
 x349_v7_t1 one_v7 1.0
 x349_v7_t1 teammax_t1 1.0
 x349_v7_t1 teammin_t1 -1.0
 x349_v7_t1 slots_t1 -1.0
 x349_v7_t1 window_x349 1.0
 x349_v7_t1 bottleneck_x349 0.5439684540665132
 x350_v7_t1 obj 0.09574652571395913
 x350_v7_t1 one_v7 1.0
 x350_v7_t1 teammax_t1 1.0
 x350_v7_t1 teammin_t1 -1.0
 x350_v7_t1 slots_t1 -1.0
 x350_v7_t1 window_x350 1.0
 x350_v7_t1 bottleneck_x350 0.5439684540665132
 x351_v7_t1 obj 0.09574652571395913
 x351_v7_t1 one_v7 1.0
 x351_v7_t1 teammax_t1 1.0
 x351_v7_t1 teammin_t1 -1.0
 x351_v7_t1 slots_t1 -1.0
 x351_v7_t1 window_x351 1.0
 x351_v7_t1 bottleneck_x351 0.5439684540665132
 x352_v7_t1 obj 0.09574652571395913
 x352_v7_t1 one_v7 1.0
 x352_v7_t1 teammax_t1 1.0
 x352_v7_t1 teammin_t1 -1.0
 x352_v7_t1 slots_t1 -1.0
 x352_v7_t1 window_x352 1.0
 x352_v7_t1 bottleneck_x352 0.5439684540665132
 x353_v7_t1 obj 0.09574652571395913
 x353_v7_t1 one_v7 1.0
 x353_v7_t1 teammax_t1 1.0
 x353_v7_t1 teammin_t1 -1.0
 x353_v7_t1 slots_t1 -1.0
 x353_v7_t1 window_x353 1.0
 x353_v7_t1 bottleneck_x353 0.5439684540665132
 x354_v0_t2 obj 0.08936502285662833
 x354_v0_t2 one_v0 1.0
 x354_v0_t2 teammax_t2 1.0
 x354_v0_t2 teammin_t2 -1.0
 x354_v0_t2 slots_t2 -1.0
 x354_v0_t2 window_x354 1.0
 x354_v0_t2 bottleneck_x354 0.5678367427424725
 x355_v0_t2 obj 0.08936502285662833
 x355_v0_t2 one_v0 1.0
 x355_v0_t2 teammax_t2 1.0
 x355_v0_t2 teammin_t2 -1.0
 x355_v0_t2 slots_t2 -1.0
 x355_v0_t2 window_x355 1.0
 x355_v0_t2 bottleneck_x355 0.5678367427424725
 x356_v0_t2 obj 0.08936502285662833
 x356_v0_t2 one_v0 1.0
 x356_v0_t2 teammax_t2 1.0
 x356_v0_t2 teammin_t2 -1.0
 x356_v0_t2 slots_t2 -1.0
 x356_v0_t2 window_x356 1.0
 x356_v0_t2 bottleneck_x356 0.5678367427424725
 x357_v0_t2 obj 0.08936502285662833
 x357_v0_t2 one_v0 1.0
 x357_v0_t2 teammax_t2 1.0
 x357_v0_t2 teammin_t2 -1.0
 x357_v0_t2 slots_t2 -1.0
 x357_v0_t2 window_x357 1.0
 x357_v0_t2 bottleneck_x357 0.5678367427424725
 x358_v0_t2 obj 0.08936502285662833
 x358_v0_t2 one_v0 1.0
 x358_v0_t2 teammax_t2 1.0
 x358_v0_t2 teammin_t2 -1.0
 x358_v0_t2 slots_t2 -1.0
 x358_v0_t2 window_x358 1.0
 x358_v0_t2 bottleneck_x358 0.5678367427424725
 x359_v1_t2 obj 0.11638532439398767
 x359_v1_t2 one_v1 1.0
 x359_v1_t2 teammax_t2 1.0
 x359_v1_t2 teammin_t2 -1.0
 x359_v1_t2 slots_t2 -1.0
 x359_v1_t2 window_x359 1.0
 x359_v1_t2 bottleneck_x359 0.6358163935025509
 x360_v1_t2 obj 0.11638532439398767
 x360_v1_t2 one_v1 1.0
 x360_v1_t2 teammax_t2 1.0
 x360_v1_t2 teammin_t2 -1.0
 x360_v1_t2 slots_t2 -1.0
 x360_v1_t2 window_x360 1.0
 x360_v1_t2 bottleneck_x360 0.6358163935025509
 x361_v1_t2 obj 0.11638532439398767
 x361_v1_t2 one_v1 1.0
 x361_v1_t2 teammax_t2 1.0
 x361_v1_t2 teammin_t2 -1.0
 x361_v1_t2 slots_t2 -1.0
 x361_v1_t2 window_x361 1.0
 x361_v1_t2 bottleneck_x361 0.6358163935025509
 x362_v1_t2 obj 0.11638532439398767
 x362_v1_t2 one_v1 1.0
 x362_v1_t2 teammax_t2 1.0
 x362_v1_t2 teammin_t2 -1.0
 x362_v1_t2 slots_t2 -1.0
 x362_v1_t2 window_x362 1.0
 x362_v1_t2 bottleneck_x362 0.6358163935025509
 x363_v1_t2 obj 0.11638532439398767
 x363_v1_t2 one_v1 1.0
 x363_v1_t2 teammax_t2 1.0
 x363_v1_t2 teammin_t2 -1.0
 x363_v1_t2 slots_t2 -1.0
 x363_v1_t2 window_x363 1.0
 x363_v1_t2 bottleneck_x363 0.6358163935025509
 x364_v2_t2 obj 0.05975090559415574
 x364_v2_t2 one_v2 1.0
 x364_v2_t2 teammax_t2 1.0
 x364_v2_t2 teammin_t2 -1.0
 x364_v2_t2 slots_t2 -1.0
 x364_v2_t2 window_x364 1.0
 x364_v2_t2 bottleneck_x364 0.5834863544415857
 x365_v2_t2 obj 0.12020754149686261
 x365_v2_t2 one_v2 1.0
 x365_v2_t2 teammax_t2 1.0
 x365_v2_t2 teammin_t2 -1.0
 x365_v2_t2 slots_t2 -1.0
 x365_v2_t2 window_x365 1.0
 x365_v2_t2 bottleneck_x365 0.5639378445285118
 x366_v2_t2 obj 0.12020754149686261
 x366_v2_t2 one_v2 1.0
 x366_v2_t2 teammax_t2 1.0
 x366_v2_t2 teammin_t2 -1.0
 x366_v2_t2 slots_t2 -1.0
 x366_v2_t2 window_x366 1.0
 x366_v2_t2 bottleneck_x366 0.5639378445285118
 x367_v2_t2 obj 0.05134624550593994
 x367_v2_t2 one_v2 1.0
 x367_v2_t2 teammax_t2 1.0
 x367_v2_t2 teammin_t2 -1.0
 x367_v2_t2 slots_t2 -1.0
 x367_v2_t2 window_x367 1.0
 x367_v2_t2 bottleneck_x367 0.603872405032213
 x368_v2_t2 obj 0.05975090559415574
 x368_v2_t2 one_v2 1.0
 x368_v2_t2 teammax_t2 1.0
 x368_v2_t2 teammin_t2 -1.0
 x368_v2_t2 slots_t2 -1.0
 x368_v2_t2 window_x368 1.0
 x368_v2_t2 bottleneck_x368 0.5834863544415857
 x369_v3_t2 obj 0.05801234304856507
 x369_v3_t2 one_v3 1.0
 x369_v3_t2 teammax_t2 1.0
 x369_v3_t2 teammin_t2 -1.0
 x369_v3_t2 slots_t2 -1.0
 x369_v3_t2 window_x369 1.0
 x369_v3_t2 bottleneck_x369 0.5807708616708426
 x370_v3_t2 obj 0.05801234304856507
 x370_v3_t2 one_v3 1.0
 x370_v3_t2 teammax_t2 1.0
 x370_v3_t2 teammin_t2 -1.0
 x370_v3_t2 slots_t2 -1.0
 x370_v3_t2 window_x370 1.0
 x370_v3_t2 bottleneck_x370 0.5807708616708426
 x371_v3_t2 obj 0.05801234304856507
 x371_v3_t2 one_v3 1.0
 x371_v3_t2 teammax_t2 1.0
 x371_v3_t2 teammin_t2 -1.0
 x371_v3_t2 slots_t2 -1.0
 x371_v3_t2 window_x371 1.0
 x371_v3_t2 bottleneck_x371 0.5807708616708426
 x372_v3_t2 obj 0.05801234304856507
 x372_v3_t2 one_v3 1.0
 x372_v3_t2 teammax_t2 1.0
 x372_v3_t2 teammin_t2 -1.0
 x372_v3_t2 slots_t2 -1.0
 x372_v3_t2 window_x372 1.0
 x372_v3_t2 bottleneck_x372 0.5807708616708426
 x373_v3_t2 obj 0.05801234304856507
 x373_v3_t2 one_v3 1.0
 x373_v3_t2 teammax_t2 1.0
 x373_v3_t2 teammin_t2 -1.0
 x373_v3_t2 slots_t2 -1.0
 x373_v3_t2 window_x373 1.0
 x373_v3_t2 bottleneck_x373 0.5807708616708426
 x374_v4_t2 obj 0.03648802472783307
 x374_v4_t2 one_v4 1.0
 x374_v4_t2 teammax_t2 1.0
 x374_v4_t2 teammin_t2 -1.0
 x374_v4_t2 slots_t2 -1.0
 x374_v4_t2 window_x374 1.0
 x374_v4_t2 bottleneck_x374 0.48442831518845225
 x375_v4_t2 obj 0.03648802472783307
 x375_v4_t2 one_v4 1.0
 x375_v4_t2 teammax_t2 1.0
 x375_v4_t2 teammin_t2 -1.0
 x375_v4_t2 slots_t2 -1.0
 x375_v4_t2 window_x375 1.0
 x375_v4_t2 bottleneck_x375 0.48442831518845225
 x376_v4_t2 obj 0.03648802472783307
 x376_v4_t2 one_v4 1.0
 x376_v4_t2 teammax_t2 1.0
 x376_v4_t2 teammin_t2 -1.0
 x376_v4_t2 slots_t2 -1.0
 x376_v4_t2 window_x376 1.0
 x376_v4_t2 bottleneck_x376 0.48442831518845225
 x377_v4_t2 obj 0.03648802472783307
 x377_v4_t2 one_v4 1.0
 x377_v4_t2 teammax_t2 1.0
 x377_v4_t2 teammin_t2 -1.0
 x377_v4_t2 slots_t2 -1.0
 x377_v4_t2 window_x377 1.0
 x377_v4_t2 bottleneck_x377 0.48442831518845225
 x378_v4_t2 obj 0.03648802472783307
 x378_v4_t2 one_v4 1.0
 x378_v4_t2 teammax_t2 1.0
 x378_v4_t2 teammin_t2 -1.0
 x378_v4_t2 slots_t2 -1.0
 x378_v4_t2 window_x378 1.0
 x378_v4_t2 bottleneck_x378 0.48442831518845225
 x379_v5_t2 obj 0.08501969922672593
 x379_v5_t2 one_v5 1.0
 x379_v5_t2 teammax_t2 1.0
 x379_v5_t2 teammin_t2 -1.0
 x379_v5_t2 slots_t2 -1.0
 x379_v5_t2 window_x379 1.0
 x379_v5_t2 bottleneck_x379 0.646006262666785
 x380_v5_t2 obj 0.08501969922672593
 x380_v5_t2 one_v5 1.0
 x380_v5_t2 teammax_t2 1.0
 x380_v5_t2 teammin_t2 -1.0
 x380_v5_t2 slots_t2 -1.0
 x380_v5_t2 window_x380 1.0
 x380_v5_t2 bottleneck_x380 0.646006262666785
 x381_v5_t2 obj 0.08501969922672593
 x381_v5_t2 one_v5 1.0
 x381_v5_t2 teammax_t2 1.0
 x381_v5_t2 teammin_t2 -1.0
 x381_v5_t2 slots_t2 -1.0
 x381_v5_t2 window_x381 1.0
 x381_v5_t2 bottleneck_x381 0.646006262666785
 x382_v5_t2 obj 0.23620296524609408
 x382_v5_t2 one_v5 1.0
 x382_v5_t2 teammax_t2 1.0
 x382_v5_t2 teammin_t2 -1.0
 x382_v5_t2 slots_t2 -1.0
 x382_v5_t2 window_x382 1.0
 x382_v5_t2 bottleneck_x382 0.6866747938441401
 x383_v5_t2 obj 0.23620296524609408
 x383_v5_t2 one_v5 1.0
 x383_v5_t2 teammax_t2 1.0
 x383_v5_t2 teammin_t2 -1.0
 x383_v5_t2 slots_t2 -1.0
 x383_v5_t2 window_x383 1.0
 x383_v5_t2 bottleneck_x383 0.6866747938441401
 x384_v6_t2 obj 0.07216641460572568
 x384_v6_t2 one_v6 1.0
 x384_v6_t2 teammax_t2 1.0
 x384_v6_t2 teammin_t2 -1.0
 x384_v6_t2 slots_t2 -1.0
 x384_v6_t2 window_x384 1.0
 x384_v6_t2 bottleneck_x384 0.5419637067774469
 x385_v6_t2 obj 0.06177579306975706
 x385_v6_t2 one_v6 1.0
 x385_v6_t2 teammax_t2 1.0
 x385_v6_t2 teammin_t2 -1.0
 x385_v6_t2 slots_t2 -1.0
 x385_v6_t2 window_x385 1.0
 x385_v6_t2 bottleneck_x385 0.550614605301603
 x386_v6_t2 obj 0.0441694485405981
 x386_v6_t2 one_v6 1.0
 x386_v6_t2 teammax_t2 1.0
 x386_v6_t2 teammin_t2 -1.0
 x386_v6_t2 slots_t2 -1.0
 x386_v6_t2 window_x386 1.0
 x386_v6_t2 bottleneck_x386 0.5743476155044066
 x387_v6_t2 obj 0.04419488248342691
 x387_v6_t2 one_v6 1.0
 x387_v6_t2 teammax_t2 1.0
 x387_v6_t2 teammin_t2 -1.0
 x387_v6_t2 slots_t2 -1.0
 x387_v6_t2 window_x387 1.0
 x387_v6_t2 bottleneck_x387 0.5743446650935418
 x388_v6_t2 obj 0.04368410274531792
 x388_v6_t2 one_v6 1.0
 x388_v6_t2 teammax_t2 1.0
 x388_v6_t2 teammin_t2 -1.0
 x388_v6_t2 slots_t2 -1.0
 x388_v6_t2 window_x388 1.0
 x388_v6_t2 bottleneck_x388 0.5746360248717234
 x389_v7_t2 obj 0.05087572193478653
 x389_v7_t2 one_v7 1.0
 x389_v7_t2 teammax_t2 1.0
 x389_v7_t2 teammin_t2 -1.0
 x389_v7_t2 slots_t2 -1.0
 x389_v7_t2 window_x389 1.0
 x389_v7_t2 bottleneck_x389 0.648596910996892
 x390_v7_t2 obj 0.050898906617365146
 x390_v7_t2 one_v7 1.0
 x390_v7_t2 teammax_t2 1.0
 x390_v7_t2 teammin_t2 -1.0
 x390_v7_t2 slots_t2 -1.0
 x390_v7_t2 window_x390 1.0
 x390_v7_t2 bottleneck_x390 0.6485939605860271
 x391_v7_t2 obj 0.0818259109839031
 x391_v7_t2 one_v7 1.0
 x391_v7_t2 teammax_t2 1.0
 x391_v7_t2 teammin_t2 -1.0
 x391_v7_t2 slots_t2 -1.0
 x391_v7_t2 window_x391 1.0
 x391_v7_t2 bottleneck_x391 0.6109849625553374
 x392_v7_t2 obj 0.08178133720697625
 x392_v7_t2 one_v7 1.0
 x392_v7_t2 teammax_t2 1.0
 x392_v7_t2 teammin_t2 -1.0
 x392_v7_t2 slots_t2 -1.0
 x392_v7_t2 window_x392 1.0
 x392_v7_t2 bottleneck_x392 0.6110269182565287
 x393_v7_t2 obj 0.08717875258495564
 x393_v7_t2 one_v7 1.0
 x393_v7_t2 teammax_t2 1.0
 x393_v7_t2 teammin_t2 -1.0
 x393_v7_t2 slots_t2 -1.0
 x393_v7_t2 window_x393 1.0
 x393_v7_t2 bottleneck_x393 0.6534867622781162
 x394_v0_t3 obj 0.08753708354059204
 x394_v0_t3 one_v0 1.0
 x394_v0_t3 teammax_t3 1.0
 x394_v0_t3 teammin_t3 -1.0
 x394_v0_t3 slots_t3 -1.0
 x394_v0_t3 window_x394 1.0
 x394_v0_t3 bottleneck_x394 0.4838586664525231
 x395_v0_t3 obj 0.08753708354059204
 x395_v0_t3 one_v0 1.0
 x395_v0_t3 teammax_t3 1.0
 x395_v0_t3 teammin_t3 -1.0
 x395_v0_t3 slots_t3 -1.0
 x395_v0_t3 window_x395 1.0
 x395_v0_t3 bottleneck_x395 0.4838586664525231
 x396_v0_t3 obj 0.08753708354059204
 x396_v0_t3 one_v0 1.0
 x396_v0_t3 teammax_t3 1.0
 x396_v0_t3 teammin_t3 -1.0
 x396_v0_t3 slots_t3 -1.0
 x396_v0_t3 window_x396 1.0
 x396_v0_t3 bottleneck_x396 0.4838586664525231
 x397_v0_t3 obj 0.08753708354059204
 x397_v0_t3 one_v0 1.0
 x397_v0_t3 teammax_t3 1.0
 x397_v0_t3 teammin_t3 -1.0
 x397_v0_t3 slots_t3 -1.0
 x397_v0_t3 window_x397 1.0
 x397_v0_t3 bottleneck_x397 0.4838586664525231
 x398_v0_t3 obj 0.08753708354059204
 x398_v0_t3 one_v0 1.0
 x398_v0_t3 teammax_t3 1.0
 x398_v0_t3 teammin_t3 -1.0
 x398_v0_t3 slots_t3 -1.0
 x398_v0_t3 window_x398 1.0
 x398_v0_t3 bottleneck_x398 0.4838586664525231
 x399_v1_t3 obj 0.19134471516174548
 x399_v1_t3 one_v1 1.0
 x399_v1_t3 teammax_t3 1.0
 x399_v1_t3 teammin_t3 -1.0
 x399_v1_t3 slots_t3 -1.0
 x399_v1_t3 window_x399 1.0
 x399_v1_t3 bottleneck_x399 0.5565666752668961
 x400_v1_t3 obj 0.19134471516174548
 x400_v1_t3 one_v1 1.0
 x400_v1_t3 teammax_t3 1.0
 x400_v1_t3 teammin_t3 -1.0
 x400_v1_t3 slots_t3 -1.0
 x400_v1_t3 window_x400 1.0
 x400_v1_t3 bottleneck_x400 0.5565666752668961
 x401_v1_t3 obj 0.19134471516174548
 x401_v1_t3 one_v1 1.0
 x401_v1_t3 teammax_t3 1.0
 x401_v1_t3 teammin_t3 -1.0
 x401_v1_t3 slots_t3 -1.0
 x401_v1_t3 window_x401 1.0
 x401_v1_t3 bottleneck_x401 0.5565666752668961
 x402_v1_t3 obj 0.19134471516174548
 x402_v1_t3 one_v1 1.0
 x402_v1_t3 teammax_t3 1.0
 x402_v1_t3 teammin_t3 -1.0
 x402_v1_t3 slots_t3 -1.0
 x402_v1_t3 window_x402 1.0
 x402_v1_t3 bottleneck_x402 0.5565666752668961
 x403_v1_t3 obj 0.19134471516174548
 x403_v1_t3 one_v1 1.0
 x403_v1_t3 teammax_t3 1.0
 x403_v1_t3 teammin_t3 -1.0
 x403_v1_t3 slots_t3 -1.0
 x403_v1_t3 window_x403 1.0
 x403_v1_t3 bottleneck_x403 0.5565666752668961
 x404_v2_t3 obj 0.058062503630488635
 x404_v2_t3 one_v2 1.0
 x404_v2_t3 teammax_t3 1.0
 x404_v2_t3 teammin_t3 -1.0
 x404_v2_t3 slots_t3 -1.0
 x404_v2_t3 window_x404 1.0
 x404_v2_t3 bottleneck_x404 0.49950827815163634
 x405_v2_t3 obj 0.11851913953319551
 x405_v2_t3 one_v2 1.0
 x405_v2_t3 teammax_t3 1.0
 x405_v2_t3 teammin_t3 -1.0
 x405_v2_t3 slots_t3 -1.0
 x405_v2_t3 window_x405 1.0
 x405_v2_t3 bottleneck_x405 0.4799597682385625
 x406_v2_t3 obj 0.11851913953319551
 x406_v2_t3 one_v2 1.0
 x406_v2_t3 teammax_t3 1.0
 x406_v2_t3 teammin_t3 -1.0
 x406_v2_t3 slots_t3 -1.0
 x406_v2_t3 window_x406 1.0
 x406_v2_t3 bottleneck_x406 0.4799597682385625
 x407_v2_t3 obj 0.04965784354227284
 x407_v2_t3 one_v2 1.0
 x407_v2_t3 teammax_t3 1.0
 x407_v2_t3 teammin_t3 -1.0
 x407_v2_t3 slots_t3 -1.0
 x407_v2_t3 window_x407 1.0
 x407_v2_t3 bottleneck_x407 0.5198943287422636
 x408_v2_t3 obj 0.058062503630488635
 x408_v2_t3 one_v2 1.0
 x408_v2_t3 teammax_t3 1.0
 x408_v2_t3 teammin_t3 -1.0
 x408_v2_t3 slots_t3 -1.0
 x408_v2_t3 window_x408 1.0
 x408_v2_t3 bottleneck_x408 0.49950827815163634
 x409_v3_t3 obj 0.055800536476161164
 x409_v3_t3 one_v3 1.0
 x409_v3_t3 teammax_t3 1.0
 x409_v3_t3 teammin_t3 -1.0
 x409_v3_t3 slots_t3 -1.0
 x409_v3_t3 window_x409 1.0
 x409_v3_t3 bottleneck_x409 0.4967927853808932
 x410_v3_t3 obj 0.055800536476161164
 x410_v3_t3 one_v3 1.0
 x410_v3_t3 teammax_t3 1.0
 x410_v3_t3 teammin_t3 -1.0
 x410_v3_t3 slots_t3 -1.0
 x410_v3_t3 window_x410 1.0
 x410_v3_t3 bottleneck_x410 0.4967927853808932
 x411_v3_t3 obj 0.055800536476161164
 x411_v3_t3 one_v3 1.0
 x411_v3_t3 teammax_t3 1.0
 x411_v3_t3 teammin_t3 -1.0
 x411_v3_t3 slots_t3 -1.0
 x411_v3_t3 window_x411 1.0
 x411_v3_t3 bottleneck_x411 0.4967927853808932
 x412_v3_t3 obj 0.055800536476161164
 x412_v3_t3 one_v3 1.0
 x412_v3_t3 teammax_t3 1.0
 x412_v3_t3 teammin_t3 -1.0
 x412_v3_t3 slots_t3 -1.0
 x412_v3_t3 window_x412 1.0
 x412_v3_t3 bottleneck_x412 0.4967927853808932
 x413_v3_t3 obj 0.055800536476161164
 x413_v3_t3 one_v3 1.0
 x413_v3_t3 teammax_t3 1.0
 x413_v3_t3 teammin_t3 -1.0
 x413_v3_t3 slots_t3 -1.0
 x413_v3_t3 window_x413 1.0
 x413_v3_t3 bottleneck_x413 0.4967927853808932
 x414_v4_t3 obj 0.03507020000193312
 x414_v4_t3 one_v4 1.0
 x414_v4_t3 teammax_t3 1.0
 x414_v4_t3 teammin_t3 -1.0
 x414_v4_t3 slots_t3 -1.0
 x414_v4_t3 window_x414 1.0
 x414_v4_t3 bottleneck_x414 0.4004502388985029
 x415_v4_t3 obj 0.03507020000193312
 x415_v4_t3 one_v4 1.0
 x415_v4_t3 teammax_t3 1.0
 x415_v4_t3 teammin_t3 -1.0
 x415_v4_t3 slots_t3 -1.0
 x415_v4_t3 window_x415 1.0
 x415_v4_t3 bottleneck_x415 0.4004502388985029
 x416_v4_t3 obj 0.03507020000193312
 x416_v4_t3 one_v4 1.0
 x416_v4_t3 teammax_t3 1.0
 x416_v4_t3 teammin_t3 -1.0
 x416_v4_t3 slots_t3 -1.0
 x416_v4_t3 window_x416 1.0
 x416_v4_t3 bottleneck_x416 0.4004502388985029
 x417_v4_t3 obj 0.03507020000193312
 x417_v4_t3 one_v4 1.0
 x417_v4_t3 teammax_t3 1.0
 x417_v4_t3 teammin_t3 -1.0
 x417_v4_t3 slots_t3 -1.0
 x417_v4_t3 window_x417 1.0
 x417_v4_t3 bottleneck_x417 0.4004502388985029
 x418_v4_t3 obj 0.03507020000193312
 x418_v4_t3 one_v4 1.0
 x418_v4_t3 teammax_t3 1.0
 x418_v4_t3 teammin_t3 -1.0
 x418_v4_t3 slots_t3 -1.0
 x418_v4_t3 window_x418 1.0
 x418_v4_t3 bottleneck_x418 0.4004502388985029
 x419_v5_t3 obj 0.04994865506868296
 x419_v5_t3 one_v5 1.0
 x419_v5_t3 teammax_t3 1.0
 x419_v5_t3 teammin_t3 -1.0
 x419_v5_t3 slots_t3 -1.0
 x419_v5_t3 window_x419 1.0
 x419_v5_t3 bottleneck_x419 0.6217737794275576
 x420_v5_t3 obj 0.0856560911496225
 x420_v5_t3 one_v5 1.0
 x420_v5_t3 teammax_t3 1.0
 x420_v5_t3 teammin_t3 -1.0
 x420_v5_t3 slots_t3 -1.0
 x420_v5_t3 window_x420 1.0
 x420_v5_t3 bottleneck_x420 0.5989707508883112
 x421_v5_t3 obj 0.04994865506868296
 x421_v5_t3 one_v5 1.0
 x421_v5_t3 teammax_t3 1.0
 x421_v5_t3 teammin_t3 -1.0
 x421_v5_t3 slots_t3 -1.0
 x421_v5_t3 window_x421 1.0
 x421_v5_t3 bottleneck_x421 0.6217737794275576
 x422_v5_t3 obj 0.0856560911496225
 x422_v5_t3 one_v5 1.0
 x422_v5_t3 teammax_t3 1.0
 x422_v5_t3 teammin_t3 -1.0
 x422_v5_t3 slots_t3 -1.0
 x422_v5_t3 window_x422 1.0
 x422_v5_t3 bottleneck_x422 0.5989707508883112
 x423_v5_t3 obj 0.052023556944718156
 x423_v5_t3 one_v5 1.0
 x423_v5_t3 teammax_t3 1.0
 x423_v5_t3 teammin_t3 -1.0
 x423_v5_t3 slots_t3 -1.0
 x423_v5_t3 window_x423 1.0
 x423_v5_t3 bottleneck_x423 0.645177873052491
 x424_v6_t3 obj 0.0705158126860213
 x424_v6_t3 one_v6 1.0
 x424_v6_t3 teammax_t3 1.0
 x424_v6_t3 teammin_t3 -1.0
 x424_v6_t3 slots_t3 -1.0
 x424_v6_t3 window_x424 1.0
 x424_v6_t3 bottleneck_x424 0.4579856304874974
 x425_v6_t3 obj 0.06012519115005264
 x425_v6_t3 one_v6 1.0
 x425_v6_t3 teammax_t3 1.0
 x425_v6_t3 teammin_t3 -1.0
 x425_v6_t3 slots_t3 -1.0
 x425_v6_t3 window_x425 1.0
 x425_v6_t3 bottleneck_x425 0.4666365290116536
 x426_v6_t3 obj 0.0425188466208937
 x426_v6_t3 one_v6 1.0
 x426_v6_t3 teammax_t3 1.0
 x426_v6_t3 teammin_t3 -1.0
 x426_v6_t3 slots_t3 -1.0
 x426_v6_t3 window_x426 1.0
 x426_v6_t3 bottleneck_x426 0.49036953921445725
 x427_v6_t3 obj 0.042544280563722496
 x427_v6_t3 one_v6 1.0
 x427_v6_t3 teammax_t3 1.0
 x427_v6_t3 teammin_t3 -1.0
 x427_v6_t3 slots_t3 -1.0
 x427_v6_t3 window_x427 1.0
 x427_v6_t3 bottleneck_x427 0.4903665888035924
 x428_v6_t3 obj 0.042033500825613516
 x428_v6_t3 one_v6 1.0
 x428_v6_t3 teammax_t3 1.0
 x428_v6_t3 teammin_t3 -1.0
 x428_v6_t3 slots_t3 -1.0
 x428_v6_t3 window_x428 1.0
 x428_v6_t3 bottleneck_x428 0.490657948581774
 x429_v7_t3 obj 0.04937109161342333
 x429_v7_t3 one_v7 1.0
 x429_v7_t3 teammax_t3 1.0
 x429_v7_t3 teammin_t3 -1.0
 x429_v7_t3 slots_t3 -1.0
 x429_v7_t3 window_x429 1.0
 x429_v7_t3 bottleneck_x429 0.5646188347069426
 x430_v7_t3 obj 0.04939427629600194
 x430_v7_t3 one_v7 1.0
 x430_v7_t3 teammax_t3 1.0
 x430_v7_t3 teammin_t3 -1.0
 x430_v7_t3 slots_t3 -1.0
 x430_v7_t3 window_x430 1.0
 x430_v7_t3 bottleneck_x430 0.5646158842960778
 x431_v7_t3 obj 0.08032128066253992
 x431_v7_t3 one_v7 1.0
 x431_v7_t3 teammax_t3 1.0
 x431_v7_t3 teammin_t3 -1.0
 x431_v7_t3 slots_t3 -1.0
 x431_v7_t3 window_x431 1.0
 x431_v7_t3 bottleneck_x431 0.5270068862653882
 x432_v7_t3 obj 0.08027670688561304
 x432_v7_t3 one_v7 1.0
 x432_v7_t3 teammax_t3 1.0
 x432_v7_t3 teammin_t3 -1.0
 x432_v7_t3 slots_t3 -1.0
 x432_v7_t3 window_x432 1.0
 x432_v7_t3 bottleneck_x432 0.5270488419665793
 x433_v7_t3 obj 0.04937109161342333
 x433_v7_t3 one_v7 1.0
 x433_v7_t3 teammax_t3 1.0
 x433_v7_t3 teammin_t3 -1.0
 x433_v7_t3 slots_t3 -1.0
 x433_v7_t3 window_x433 1.0
 x433_v7_t3 bottleneck_x433 0.5646188347069426
 y0 obj -3.3333333333333335
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -1.6666666666666667
 y1 teammax_t1 -3.0
 y1 teammin_t1 2.0
 y1 tot_t1 -1.0
 y2 obj -3.3333333333333335
 y2 teammax_t2 -2.0
 y2 teammin_t2 2.0
 y2 tot_t2 -1.0
 y3 obj -1.6666666666666667
 y3 teammax_t3 -4.0
 y3 teammin_t3 1.0
 y3 tot_t3 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t0_1 obj -1.0
 z_t0_1 slots_t0 1.0
 z_t0_2 obj -0.5
 z_t0_2 slots_t0 1.0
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
 tot_t0_0 window_x274 -1.0
 tot_t0_0 window_x275 -1.0
 tot_t0_0 window_x276 -1.0
 tot_t0_0 window_x277 -1.0
 tot_t0_0 window_x278 -1.0
 tot_t0_0 window_x279 -1.0
 tot_t0_0 window_x280 -1.0
 tot_t0_0 window_x281 -1.0
 tot_t0_0 window_x282 -1.0
 tot_t0_0 window_x283 -1.0
 tot_t0_0 window_x284 -1.0
 tot_t0_0 window_x285 -1.0
 tot_t0_0 window_x286 -1.0
 tot_t0_0 window_x287 -1.0
 tot_t0_0 window_x288 -1.0
 tot_t0_0 window_x289 -1.0
 tot_t0_0 window_x290 -1.0
 tot_t0_0 window_x291 -1.0
 tot_t0_0 window_x292 -1.0
 tot_t0_0 window_x293 -1.0
 tot_t0_0 window_x294 -1.0
 tot_t0_0 window_x295 -1.0
 tot_t0_0 window_x296 -1.0
 tot_t0_0 window_x297 -1.0
 tot_t0_0 window_x298 -1.0
 tot_t0_0 window_x299 -1.0
 tot_t0_0 window_x300 -1.0
 tot_t0_0 window_x301 -1.0
 tot_t0_0 window_x302 -1.0
 tot_t0_0 window_x303 -1.0
 tot_t0_0 window_x304 -1.0
 tot_t0_0 window_x305 -1.0
 tot_t0_0 window_x306 -1.0
 tot_t0_0 window_x307 -1.0
 tot_t0_0 window_x308 -1.0
 tot_t0_0 window_x309 -1.0
 tot_t0_0 window_x310 -1.0
 tot_t0_0 window_x311 -1.0
 tot_t0_0 window_x312 -1.0
 tot_t0_0 window_x313 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 z_t1_3 obj -0.3333333333333333
 z_t1_3 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x124 -1.0
 tot_t1_0 window_x125 -1.0
 tot_t1_0 window_x126 -1.0
 tot_t1_0 window_x127 -1.0
 tot_t1_0 window_x128 -1.0
 tot_t1_0 window_x129 -1.0
 tot_t1_0 window_x130 -1.0
 tot_t1_0 window_x131 -1.0
 tot_t1_0 window_x132 -1.0
 tot_t1_0 window_x314 -1.0
 tot_t1_0 window_x315 -1.0
 tot_t1_0 window_x316 -1.0
 tot_t1_0 window_x317 -1.0
 tot_t1_0 window_x318 -1.0
 tot_t1_0 window_x319 -1.0
 tot_t1_0 window_x320 -1.0
 tot_t1_0 window_x321 -1.0
 tot_t1_0 window_x322 -1.0
 tot_t1_0 window_x323 -1.0
 tot_t1_0 window_x324 -1.0
 tot_t1_0 window_x325 -1.0
 tot_t1_0 window_x326 -1.0
 tot_t1_0 window_x327 -1.0
 tot_t1_0 window_x328 -1.0
 tot_t1_0 window_x329 -1.0
 tot_t1_0 window_x330 -1.0
 tot_t1_0 window_x331 -1.0
 tot_t1_0 window_x332 -1.0
 tot_t1_0 window_x333 -1.0
 tot_t1_0 window_x334 -1.0
 tot_t1_0 window_x335 -1.0
 tot_t1_0 window_x336 -1.0
 tot_t1_0 window_x337 -1.0
 tot_t1_0 window_x338 -1.0
 tot_t1_0 window_x339 -1.0
 tot_t1_0 window_x340 -1.0
 tot_t1_0 window_x341 -1.0
 tot_t1_0 window_x342 -1.0
 tot_t1_0 window_x343 -1.0
 tot_t1_0 window_x344 -1.0
 tot_t1_0 window_x345 -1.0
 tot_t1_0 window_x346 -1.0
 tot_t1_0 window_x347 -1.0
 tot_t1_0 window_x348 -1.0
 tot_t1_0 window_x349 -1.0
 tot_t1_0 window_x350 -1.0
 tot_t1_0 window_x351 -1.0
 tot_t1_0 window_x352 -1.0
 tot_t1_0 window_x353 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t2_1 obj -1.0
 z_t2_1 slots_t2 1.0
 z_t2_2 obj -0.5
 z_t2_2 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t2_0 window_x371 -1.0
 tot_t2_0 window_x372 -1.0
 tot_t2_0 window_x373 -1.0
 tot_t2_0 window_x374 -1.0
 tot_t2_0 window_x375 -1.0
 tot_t2_0 window_x376 -1.0
 tot_t2_0 window_x377 -1.0
 tot_t2_0 window_x378 -1.0
 tot_t2_0 window_x379 -1.0
 tot_t2_0 window_x380 -1.0
 tot_t2_0 window_x381 -1.0
 tot_t2_0 window_x382 -1.0
 tot_t2_0 window_x383 -1.0
 tot_t2_0 window_x384 -1.0
 tot_t2_0 window_x385 -1.0
 tot_t2_0 window_x386 -1.0
 tot_t2_0 window_x387 -1.0
 tot_t2_0 window_x388 -1.0
 tot_t2_0 window_x389 -1.0
 tot_t2_0 window_x390 -1.0
 tot_t2_0 window_x391 -1.0
 tot_t2_0 window_x392 -1.0
 tot_t2_0 window_x393 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t3_1 obj -1.0
 z_t3_1 slots_t3 1.0
 z_t3_2 obj -0.5
 z_t3_2 slots_t3 1.0
 z_t3_3 obj -0.3333333333333333
 z_t3_3 slots_t3 1.0
 z_t3_4 obj -0.25
 z_t3_4 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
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
 tot_t3_0 window_x245 -1.0
 tot_t3_0 window_x246 -1.0
 tot_t3_0 window_x247 -1.0
 tot_t3_0 window_x248 -1.0
 tot_t3_0 window_x249 -1.0
 tot_t3_0 window_x250 -1.0
 tot_t3_0 window_x251 -1.0
 tot_t3_0 window_x252 -1.0
 tot_t3_0 window_x253 -1.0
 tot_t3_0 window_x254 -1.0
 tot_t3_0 window_x255 -1.0
 tot_t3_0 window_x256 -1.0
 tot_t3_0 window_x257 -1.0
 tot_t3_0 window_x258 -1.0
 tot_t3_0 window_x259 -1.0
 tot_t3_0 window_x260 -1.0
 tot_t3_0 window_x261 -1.0
 tot_t3_0 window_x262 -1.0
 tot_t3_0 window_x263 -1.0
 tot_t3_0 window_x264 -1.0
 tot_t3_0 window_x265 -1.0
 tot_t3_0 window_x266 -1.0
 tot_t3_0 window_x267 -1.0
 tot_t3_0 window_x268 -1.0
 tot_t3_0 window_x269 -1.0
 tot_t3_0 window_x270 -1.0
 tot_t3_0 window_x271 -1.0
 tot_t3_0 window_x272 -1.0
 tot_t3_0 window_x273 -1.0
 tot_t3_0 window_x394 -1.0
 tot_t3_0 window_x395 -1.0
 tot_t3_0 window_x396 -1.0
 tot_t3_0 window_x397 -1.0
 tot_t3_0 window_x398 -1.0
 tot_t3_0 window_x399 -1.0
 tot_t3_0 window_x400 -1.0
 tot_t3_0 window_x401 -1.0
 tot_t3_0 window_x402 -1.0
 tot_t3_0 window_x403 -1.0
 tot_t3_0 window_x404 -1.0
 tot_t3_0 window_x405 -1.0
 tot_t3_0 window_x406 -1.0
 tot_t3_0 window_x407 -1.0
 tot_t3_0 window_x408 -1.0
 tot_t3_0 window_x409 -1.0
 tot_t3_0 window_x410 -1.0
 tot_t3_0 window_x411 -1.0
 tot_t3_0 window_x412 -1.0
 tot_t3_0 window_x413 -1.0
 tot_t3_0 window_x414 -1.0
 tot_t3_0 window_x415 -1.0
 tot_t3_0 window_x416 -1.0
 tot_t3_0 window_x417 -1.0
 tot_t3_0 window_x418 -1.0
 tot_t3_0 window_x419 -1.0
 tot_t3_0 window_x420 -1.0
 tot_t3_0 window_x421 -1.0
 tot_t3_0 window_x422 -1.0
 tot_t3_0 window_x423 -1.0
 tot_t3_0 window_x424 -1.0
 tot_t3_0 window_x425 -1.0
 tot_t3_0 window_x426 -1.0
 tot_t3_0 window_x427 -1.0
 tot_t3_0 window_x428 -1.0
 tot_t3_0 window_x429 -1.0
 tot_t3_0 window_x430 -1.0
 tot_t3_0 window_x431 -1.0
 tot_t3_0 window_x432 -1.0
 tot_t3_0 window_x433 -1.0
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
 bottleneck bottleneck_x371 -1.0
 bottleneck bottleneck_x372 -1.0
 bottleneck bottleneck_x373 -1.0
 bottleneck bottleneck_x374 -1.0
 bottleneck bottleneck_x375 -1.0
 bottleneck bottleneck_x376 -1.0
 bottleneck bottleneck_x377 -1.0
 bottleneck bottleneck_x378 -1.0
 bottleneck bottleneck_x379 -1.0
 bottleneck bottleneck_x380 -1.0
 bottleneck bottleneck_x381 -1.0
 bottleneck bottleneck_x382 -1.0
 bottleneck bottleneck_x383 -1.0
 bottleneck bottleneck_x384 -1.0
 bottleneck bottleneck_x385 -1.0
 bottleneck bottleneck_x386 -1.0
 bottleneck bottleneck_x387 -1.0
 bottleneck bottleneck_x388 -1.0
 bottleneck bottleneck_x389 -1.0
 bottleneck bottleneck_x390 -1.0
 bottleneck bottleneck_x391 -1.0
 bottleneck bottleneck_x392 -1.0
 bottleneck bottleneck_x393 -1.0
 bottleneck bottleneck_x394 -1.0
 bottleneck bottleneck_x395 -1.0
 bottleneck bottleneck_x396 -1.0
 bottleneck bottleneck_x397 -1.0
 bottleneck bottleneck_x398 -1.0
 bottleneck bottleneck_x399 -1.0
 bottleneck bottleneck_x400 -1.0
 bottleneck bottleneck_x401 -1.0
 bottleneck bottleneck_x402 -1.0
 bottleneck bottleneck_x403 -1.0
 bottleneck bottleneck_x404 -1.0
 bottleneck bottleneck_x405 -1.0
 bottleneck bottleneck_x406 -1.0
 bottleneck bottleneck_x407 -1.0
 bottleneck bottleneck_x408 -1.0
 bottleneck bottleneck_x409 -1.0
 bottleneck bottleneck_x410 -1.0
 bottleneck bottleneck_x411 -1.0
 bottleneck bottleneck_x412 -1.0
 bottleneck bottleneck_x413 -1.0
 bottleneck bottleneck_x414 -1.0
 bottleneck bottleneck_x415 -1.0
 bottleneck bottleneck_x416 -1.0
 bottleneck bottleneck_x417 -1.0
 bottleneck bottleneck_x418 -1.0
 bottleneck bottleneck_x419 -1.0
 bottleneck bottleneck_x420 -1.0
 bottleneck bottleneck_x421 -1.0
 bottleneck bottleneck_x422 -1.0
 bottleneck bottleneck_x423 -1.0
 bottleneck bottleneck_x424 -1.0
 bottleneck bottleneck_x425 -1.0
 bottleneck bottleneck_x426 -1.0
 bottleneck bottleneck_x427 -1.0
 bottleneck bottleneck_x428 -1.0
 bottleneck bottleneck_x429 -1.0
 bottleneck bottleneck_x430 -1.0
 bottleneck bottleneck_x431 -1.0
 bottleneck bottleneck_x432 -1.0
 bottleneck bottleneck_x433 -1.0
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
 rhs one_v5 1.0
 rhs one_v6 1.0
 rhs one_v7 1.0
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v0_t0
 BV bnd x2_v0_t0
 BV bnd x3_v0_t0
 BV bnd x4_v0_t0
 BV bnd x5_v0_t0
 BV bnd x6_v0_t0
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
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v3_t0
 BV bnd x25_v3_t0
 BV bnd x26_v3_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v4_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v5_t0
 BV bnd x41_v5_t0
 BV bnd x42_v5_t0
 BV bnd x43_v5_t0
 BV bnd x44_v5_t0
 BV bnd x45_v5_t0
 BV bnd x46_v5_t0
 BV bnd x47_v5_t0
 BV bnd x48_v6_t0
 BV bnd x49_v6_t0
 BV bnd x50_v6_t0
 BV bnd x51_v6_t0
 BV bnd x52_v6_t0
 BV bnd x53_v6_t0
 BV bnd x54_v6_t0
 BV bnd x55_v6_t0
 BV bnd x56_v7_t0
 BV bnd x57_v7_t0
 BV bnd x58_v7_t0
 BV bnd x59_v7_t0
 BV bnd x60_v7_t0
 BV bnd x61_v7_t0
 BV bnd x62_v7_t0
 BV bnd x63_v7_t0
 BV bnd x64_v7_t0
 BV bnd x65_v0_t1
 BV bnd x66_v0_t1
 BV bnd x67_v0_t1
 BV bnd x68_v0_t1
 BV bnd x69_v0_t1
 BV bnd x70_v0_t1
 BV bnd x71_v0_t1
 BV bnd x72_v0_t1
 BV bnd x73_v1_t1
 BV bnd x74_v1_t1
 BV bnd x75_v1_t1
 BV bnd x76_v1_t1
 BV bnd x77_v1_t1
 BV bnd x78_v1_t1
 BV bnd x79_v1_t1
 BV bnd x80_v2_t1
 BV bnd x81_v2_t1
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
 BV bnd x98_v3_t1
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
 BV bnd x115_v5_t1
 BV bnd x116_v6_t1
 BV bnd x117_v6_t1
 BV bnd x118_v6_t1
 BV bnd x119_v6_t1
 BV bnd x120_v6_t1
 BV bnd x121_v6_t1
 BV bnd x122_v6_t1
 BV bnd x123_v6_t1
 BV bnd x124_v7_t1
 BV bnd x125_v7_t1
 BV bnd x126_v7_t1
 BV bnd x127_v7_t1
 BV bnd x128_v7_t1
 BV bnd x129_v7_t1
 BV bnd x130_v7_t1
 BV bnd x131_v7_t1
 BV bnd x132_v7_t1
 BV bnd x133_v0_t2
 BV bnd x134_v0_t2
 BV bnd x135_v0_t2
 BV bnd x136_v0_t2
 BV bnd x137_v0_t2
 BV bnd x138_v0_t2
 BV bnd x139_v0_t2
 BV bnd x140_v0_t2
 BV bnd x141_v1_t2
 BV bnd x142_v1_t2
 BV bnd x143_v1_t2
 BV bnd x144_v1_t2
 BV bnd x145_v1_t2
 BV bnd x146_v1_t2
 BV bnd x147_v1_t2
 BV bnd x148_v1_t2
 BV bnd x149_v2_t2
 BV bnd x150_v2_t2
 BV bnd x151_v2_t2
 BV bnd x152_v2_t2
 BV bnd x153_v2_t2
 BV bnd x154_v2_t2
 BV bnd x155_v2_t2
 BV bnd x156_v2_t2
 BV bnd x157_v2_t2
 BV bnd x158_v2_t2
 BV bnd x159_v3_t2
 BV bnd x160_v3_t2
 BV bnd x161_v3_t2
 BV bnd x162_v3_t2
 BV bnd x163_v3_t2
 BV bnd x164_v3_t2
 BV bnd x165_v3_t2
 BV bnd x166_v3_t2
 BV bnd x167_v3_t2
 BV bnd x168_v4_t2
 BV bnd x169_v4_t2
 BV bnd x170_v4_t2
 BV bnd x171_v4_t2
 BV bnd x172_v4_t2
 BV bnd x173_v4_t2
 BV bnd x174_v4_t2
 BV bnd x175_v4_t2
 BV bnd x176_v4_t2
 BV bnd x177_v5_t2
 BV bnd x178_v5_t2
 BV bnd x179_v5_t2
 BV bnd x180_v5_t2
 BV bnd x181_v5_t2
 BV bnd x182_v5_t2
 BV bnd x183_v5_t2
 BV bnd x184_v5_t2
 BV bnd x185_v5_t2
 BV bnd x186_v6_t2
 BV bnd x187_v6_t2
 BV bnd x188_v6_t2
 BV bnd x189_v6_t2
 BV bnd x190_v6_t2
 BV bnd x191_v6_t2
 BV bnd x192_v6_t2
 BV bnd x193_v6_t2
 BV bnd x194_v7_t2
 BV bnd x195_v7_t2
 BV bnd x196_v7_t2
 BV bnd x197_v7_t2
 BV bnd x198_v7_t2
 BV bnd x199_v7_t2
 BV bnd x200_v7_t2
 BV bnd x201_v7_t2
 BV bnd x202_v7_t2
 BV bnd x203_v0_t3
 BV bnd x204_v0_t3
 BV bnd x205_v0_t3
 BV bnd x206_v0_t3
 BV bnd x207_v0_t3
 BV bnd x208_v0_t3
 BV bnd x209_v0_t3
 BV bnd x210_v0_t3
 BV bnd x211_v1_t3
 BV bnd x212_v1_t3
 BV bnd x213_v1_t3
 BV bnd x214_v1_t3
 BV bnd x215_v1_t3
 BV bnd x216_v1_t3
 BV bnd x217_v1_t3
 BV bnd x218_v1_t3
 BV bnd x219_v2_t3
 BV bnd x220_v2_t3
 BV bnd x221_v2_t3
 BV bnd x222_v2_t3
 BV bnd x223_v2_t3
 BV bnd x224_v2_t3
 BV bnd x225_v2_t3
 BV bnd x226_v2_t3
 BV bnd x227_v2_t3
 BV bnd x228_v2_t3
 BV bnd x229_v2_t3
 BV bnd x230_v3_t3
 BV bnd x231_v3_t3
 BV bnd x232_v3_t3
 BV bnd x233_v3_t3
 BV bnd x234_v3_t3
 BV bnd x235_v3_t3
 BV bnd x236_v3_t3
 BV bnd x237_v3_t3
 BV bnd x238_v3_t3
 BV bnd x239_v4_t3
 BV bnd x240_v4_t3
 BV bnd x241_v4_t3
 BV bnd x242_v4_t3
 BV bnd x243_v4_t3
 BV bnd x244_v4_t3
 BV bnd x245_v4_t3
 BV bnd x246_v4_t3
 BV bnd x247_v4_t3
 BV bnd x248_v5_t3
 BV bnd x249_v5_t3
 BV bnd x250_v5_t3
 BV bnd x251_v5_t3
 BV bnd x252_v5_t3
 BV bnd x253_v5_t3
 BV bnd x254_v5_t3
 BV bnd x255_v5_t3
 BV bnd x256_v5_t3
 BV bnd x257_v6_t3
 BV bnd x258_v6_t3
 BV bnd x259_v6_t3
 BV bnd x260_v6_t3
 BV bnd x261_v6_t3
 BV bnd x262_v6_t3
 BV bnd x263_v6_t3
 BV bnd x264_v6_t3
 BV bnd x265_v7_t3
 BV bnd x266_v7_t3
 BV bnd x267_v7_t3
 BV bnd x268_v7_t3
 BV bnd x269_v7_t3
 BV bnd x270_v7_t3
 BV bnd x271_v7_t3
 BV bnd x272_v7_t3
 BV bnd x273_v7_t3
 BV bnd x274_v0_t0
 BV bnd x275_v0_t0
 BV bnd x276_v0_t0
 BV bnd x277_v0_t0
 BV bnd x278_v0_t0
 BV bnd x279_v1_t0
 BV bnd x280_v1_t0
 BV bnd x281_v1_t0
 BV bnd x282_v1_t0
 BV bnd x283_v1_t0
 BV bnd x284_v2_t0
 BV bnd x285_v2_t0
 BV bnd x286_v2_t0
 BV bnd x287_v2_t0
 BV bnd x288_v2_t0
 BV bnd x289_v3_t0
 BV bnd x290_v3_t0
 BV bnd x291_v3_t0
 BV bnd x292_v3_t0
 BV bnd x293_v3_t0
 BV bnd x294_v4_t0
 BV bnd x295_v4_t0
 BV bnd x296_v4_t0
 BV bnd x297_v4_t0
 BV bnd x298_v4_t0
 BV bnd x299_v5_t0
 BV bnd x300_v5_t0
 BV bnd x301_v5_t0
 BV bnd x302_v5_t0
 BV bnd x303_v5_t0
 BV bnd x304_v6_t0
 BV bnd x305_v6_t0
 BV bnd x306_v6_t0
 BV bnd x307_v6_t0
 BV bnd x308_v6_t0
 BV bnd x309_v7_t0
 BV bnd x310_v7_t0
 BV bnd x311_v7_t0
 BV bnd x312_v7_t0
 BV bnd x313_v7_t0
 BV bnd x314_v0_t1
 BV bnd x315_v0_t1
 BV bnd x316_v0_t1
 BV bnd x317_v0_t1
 BV bnd x318_v0_t1
 BV bnd x319_v1_t1
 BV bnd x320_v1_t1
 BV bnd x321_v1_t1
 BV bnd x322_v1_t1
 BV bnd x323_v1_t1
 BV bnd x324_v2_t1
 BV bnd x325_v2_t1
 BV bnd x326_v2_t1
 BV bnd x327_v2_t1
 BV bnd x328_v2_t1
 BV bnd x329_v3_t1
 BV bnd x330_v3_t1
 BV bnd x331_v3_t1
 BV bnd x332_v3_t1
 BV bnd x333_v3_t1
 BV bnd x334_v4_t1
 BV bnd x335_v4_t1
 BV bnd x336_v4_t1
 BV bnd x337_v4_t1
 BV bnd x338_v4_t1
 BV bnd x339_v5_t1
 BV bnd x340_v5_t1
 BV bnd x341_v5_t1
 BV bnd x342_v5_t1
 BV bnd x343_v5_t1
 BV bnd x344_v6_t1
 BV bnd x345_v6_t1
 BV bnd x346_v6_t1
 BV bnd x347_v6_t1
 BV bnd x348_v6_t1
 BV bnd x349_v7_t1
 BV bnd x350_v7_t1
 BV bnd x351_v7_t1
 BV bnd x352_v7_t1
 BV bnd x353_v7_t1
 BV bnd x354_v0_t2
 BV bnd x355_v0_t2
 BV bnd x356_v0_t2
 BV bnd x357_v0_t2
 BV bnd x358_v0_t2
 BV bnd x359_v1_t2
 BV bnd x360_v1_t2
 BV bnd x361_v1_t2
 BV bnd x362_v1_t2
 BV bnd x363_v1_t2
 BV bnd x364_v2_t2
 BV bnd x365_v2_t2
 BV bnd x366_v2_t2
 BV bnd x367_v2_t2
 BV bnd x368_v2_t2
 BV bnd x369_v3_t2
 BV bnd x370_v3_t2
 BV bnd x371_v3_t2
 BV bnd x372_v3_t2
 BV bnd x373_v3_t2
 BV bnd x374_v4_t2
 BV bnd x375_v4_t2
 BV bnd x376_v4_t2
 BV bnd x377_v4_t2
 BV bnd x378_v4_t2
 BV bnd x379_v5_t2
 BV bnd x380_v5_t2
 BV bnd x381_v5_t2
 BV bnd x382_v5_t2
 BV bnd x383_v5_t2
 BV bnd x384_v6_t2
 BV bnd x385_v6_t2
 BV bnd x386_v6_t2
 BV bnd x387_v6_t2
 BV bnd x388_v6_t2
 BV bnd x389_v7_t2
 BV bnd x390_v7_t2
 BV bnd x391_v7_t2
 BV bnd x392_v7_t2
 BV bnd x393_v7_t2
 BV bnd x394_v0_t3
 BV bnd x395_v0_t3
 BV bnd x396_v0_t3
 BV bnd x397_v0_t3
 BV bnd x398_v0_t3
 BV bnd x399_v1_t3
 BV bnd x400_v1_t3
 BV bnd x401_v1_t3
 BV bnd x402_v1_t3
 BV bnd x403_v1_t3
 BV bnd x404_v2_t3
 BV bnd x405_v2_t3
 BV bnd x406_v2_t3
 BV bnd x407_v2_t3
 BV bnd x408_v2_t3
 BV bnd x409_v3_t3
 BV bnd x410_v3_t3
 BV bnd x411_v3_t3
 BV bnd x412_v3_t3
 BV bnd x413_v3_t3
 BV bnd x414_v4_t3
 BV bnd x415_v4_t3
 BV bnd x416_v4_t3
 BV bnd x417_v4_t3
 BV bnd x418_v4_t3
 BV bnd x419_v5_t3
 BV bnd x420_v5_t3
 BV bnd x421_v5_t3
 BV bnd x422_v5_t3
 BV bnd x423_v5_t3
 BV bnd x424_v6_t3
 BV bnd x425_v6_t3
 BV bnd x426_v6_t3
 BV bnd x427_v6_t3
 BV bnd x428_v6_t3
 BV bnd x429_v7_t3
 BV bnd x430_v7_t3
 BV bnd x431_v7_t3
 BV bnd x432_v7_t3
 BV bnd x433_v7_t3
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
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 BV bnd tot_t3_0
ENDATA
