NAME cluttered-11-minmax-arrival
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
 L window_x71
 L window_x72
 L window_x73
 L window_x74
 L window_x75
 L window_x76
 L window_x77
 L window_x78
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
 L window_x317
 L window_x318
 L window_x319
 L window_x320
 L window_x321
 L window_x322
 L window_x323
 L window_x324
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x141
 L window_x142
 L window_x143
 L window_x144
 L window_x145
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
 L window_x274
 L window_x275
 L window_x276
 L window_x277
 L window_x278
 L window_x279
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
 L window_x434
 L window_x435
 L window_x436
 L window_x437
 L window_x438
 L window_x439
 L window_x440
 L window_x441
 L window_x442
 L window_x443
 L window_x444
 L window_x445
 L window_x446
 L window_x447
 L window_x448
 L window_x449
 L window_x450
 L window_x451
 L window_x452
 L window_x453
 L window_x454
 L window_x455
 L window_x456
 L window_x457
 L window_x458
 L window_x459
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
 L bottleneck_x434
 L bottleneck_x435
 L bottleneck_x436
 L bottleneck_x437
 L bottleneck_x438
 L bottleneck_x439
 L bottleneck_x440
 L bottleneck_x441
 L bottleneck_x442
 L bottleneck_x443
 L bottleneck_x444
 L bottleneck_x445
 L bottleneck_x446
 L bottleneck_x447
 L bottleneck_x448
 L bottleneck_x449
 L bottleneck_x450
 L bottleneck_x451
 L bottleneck_x452
 L bottleneck_x453
 L bottleneck_x454
 L bottleneck_x455
 L bottleneck_x456
 L bottleneck_x457
 L bottleneck_x458
 L bottleneck_x459
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.09623002005748219
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.5973417548947763
 x1_v0_t0 obj 0.1291040454330485
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.4949140635668919
 x2_v0_t0 obj 0.09591773611382234
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.6064527540302092
 x3_v0_t0 obj 0.09589334131900087
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5982984813334704
 x4_v0_t0 obj 0.09596055684511054
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.5958949491246716
 x5_v0_t0 obj 0.09696294064100423
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.6067215829033692
 x6_v0_t0 obj 0.09783126360225727
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.6175412543433829
 x7_v0_t0 obj 0.1190117757753963
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.5271939729614565
 x8_v1_t0 obj 0.1844931730214076
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.5361229516966761
 x9_v1_t0 obj 0.15707608809800427
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.49826709651556744
 x10_v1_t0 obj 0.19371021426779653
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5476835622821477
 x11_v1_t0 obj 0.18916205996686053
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.5445511813770674
 x12_v1_t0 obj 0.20319489351412104
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.5564070022203309
 x13_v1_t0 obj 0.2225598833175347
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.5938720096225206
 x14_v2_t0 obj 0.12032659281548663
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.426308603624718
 x15_v2_t0 obj 0.20430644611383747
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.3738727619007125
 x16_v2_t0 obj 0.1182643149909112
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.4386487286656674
 x17_v2_t0 obj 0.13182819283853528
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.41308991889744506
 x18_v2_t0 obj 0.15322799082473146
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.4110642563134106
 x19_v2_t0 obj 0.22025288835205098
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.3794167717454215
 x20_v2_t0 obj 0.1666419107893334
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.4036637631031405
 x21_v2_t0 obj 0.1196791690709575
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.5062482617877899
 x22_v2_t0 obj 0.11710223671692087
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.4722596811803119
 x23_v2_t0 obj 0.1173541632515319
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.45352045209657527
 x24_v3_t0 obj 0.1445219224695768
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.49428321714830775
 x25_v3_t0 obj 0.21349872001833764
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.4018486973309354
 x26_v3_t0 obj 0.15887787139765458
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.4827220711504471
 x27_v3_t0 obj 0.28063382288414807
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.47855339719116596
 x28_v3_t0 obj 0.27879546880252437
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.40806541047612094
 x29_v3_t0 obj 0.19833082844945718
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.4150089935716435
 x30_v3_t0 obj 0.16801010109627368
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.4425779258916507
 x31_v3_t0 obj 0.14558725185175544
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.5354832645627253
 x32_v3_t0 obj 0.14199233639581846
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.5178483720030305
 x33_v3_t0 obj 0.14177073027096002
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.5064959884890308
 x34_v4_t0 obj 0.21572347901496733
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.7080136852101103
 x35_v4_t0 obj 0.23485210543240226
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.6960889615916664
 x36_v4_t0 obj 0.2100077828202526
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.7071240993198965
 x37_v4_t0 obj 0.21361196578442226
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.7081221042885755
 x38_v4_t0 obj 0.21534284092682238
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.7080298703281284
 x39_v4_t0 obj 0.21612295001942783
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.7079848594894291
 x40_v4_t0 obj 0.18518336183621456
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x40_v4_t0 bottleneck_x40 0.7128427820850062
 x41_v4_t0 obj 0.855470572630697
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x41_v4_t0 bottleneck_x41 0.7313122951573958
 x42_v5_t0 obj 0.17760537190367076
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x42_v5_t0 bottleneck_x42 0.444966542528855
 x43_v5_t0 obj 0.18814400001899698
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x43_v5_t0 bottleneck_x43 0.4259123720167533
 x44_v5_t0 obj 0.21293139265298613
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x44_v5_t0 bottleneck_x44 0.45499129601736404
 x45_v5_t0 obj 0.20162254508282065
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x45_v5_t0 bottleneck_x45 0.4442971471608572
 x46_v6_t0 obj 0.17033616559638634
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x46_v6_t0 bottleneck_x46 0.6642419347119027
 x47_v6_t0 obj 0.18844364716300233
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x47_v6_t0 bottleneck_x47 0.6488221174620408
 x48_v6_t0 obj 0.18592713633659522
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x48_v6_t0 bottleneck_x48 0.7017033620525156
 x49_v6_t0 obj 0.17480063018547448
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x49_v6_t0 bottleneck_x49 0.6818352870418001
 x50_v6_t0 obj 0.2501336166008215
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x50_v6_t0 bottleneck_x50 0.6520369984102221
 x51_v6_t0 obj 0.1794139242844203
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x51_v6_t0 bottleneck_x51 0.6772131657902689
 x52_v6_t0 obj 0.2053318532556349
 x52_v6_t0 one_v6 1.0
 x52_v6_t0 teammax_t0 1.0
 x52_v6_t0 teammin_t0 -1.0
 x52_v6_t0 slots_t0 -1.0
 x52_v6_t0 window_x52 1.0
 x52_v6_t0 bottleneck_x52 0.7055190675471382
 x53_v7_t0 obj 0.13517162591072399
 x53_v7_t0 one_v7 1.0
 x53_v7_t0 teammax_t0 1.0
 x53_v7_t0 teammin_t0 -1.0
 x53_v7_t0 slots_t0 -1.0
 x53_v7_t0 window_x53 1.0
 x53_v7_t0 bottleneck_x53 0.5326771136609821
 x54_v7_t0 obj 0.15712574263549586
 x54_v7_t0 one_v7 1.0
 x54_v7_t0 teammax_t0 1.0
 x54_v7_t0 teammin_t0 -1.0
 x54_v7_t0 slots_t0 -1.0
 x54_v7_t0 window_x54 1.0
 x54_v7_t0 bottleneck_x54 0.5092004303369445
 x55_v7_t0 obj 0.11229252239787314
 x55_v7_t0 one_v7 1.0
 x55_v7_t0 teammax_t0 1.0
 x55_v7_t0 teammin_t0 -1.0
 x55_v7_t0 slots_t0 -1.0
 x55_v7_t0 window_x55 1.0
 x55_v7_t0 bottleneck_x55 0.697819669775002
 x56_v7_t0 obj 0.11199077812466941
 x56_v7_t0 one_v7 1.0
 x56_v7_t0 teammax_t0 1.0
 x56_v7_t0 teammin_t0 -1.0
 x56_v7_t0 slots_t0 -1.0
 x56_v7_t0 window_x56 1.0
 x56_v7_t0 bottleneck_x56 0.6788419902150129
 x57_v7_t0 obj 0.11323608825877536
 x57_v7_t0 one_v7 1.0
 x57_v7_t0 teammax_t0 1.0
 x57_v7_t0 teammin_t0 -1.0
 x57_v7_t0 slots_t0 -1.0
 x57_v7_t0 window_x57 1.0
 x57_v7_t0 bottleneck_x57 0.6752665504044755
 x58_v7_t0 obj 0.13980079665359474
 x58_v7_t0 one_v7 1.0
 x58_v7_t0 teammax_t0 1.0
 x58_v7_t0 teammin_t0 -1.0
 x58_v7_t0 slots_t0 -1.0
 x58_v7_t0 window_x58 1.0
 x58_v7_t0 bottleneck_x58 0.5547192139373591
 x59_v7_t0 obj 0.13496440776245885
 x59_v7_t0 one_v7 1.0
 x59_v7_t0 teammax_t0 1.0
 x59_v7_t0 teammin_t0 -1.0
 x59_v7_t0 slots_t0 -1.0
 x59_v7_t0 window_x59 1.0
 x59_v7_t0 bottleneck_x59 0.5261482508652262
 x60_v7_t0 obj 0.13483665245599097
 x60_v7_t0 one_v7 1.0
 x60_v7_t0 teammax_t0 1.0
 x60_v7_t0 teammin_t0 -1.0
 x60_v7_t0 slots_t0 -1.0
 x60_v7_t0 window_x60 1.0
 x60_v7_t0 bottleneck_x60 0.5214057715192498
 x61_v7_t0 obj 0.13587170904371662
 x61_v7_t0 one_v7 1.0
 x61_v7_t0 teammax_t0 1.0
 x61_v7_t0 teammin_t0 -1.0
 x61_v7_t0 slots_t0 -1.0
 x61_v7_t0 window_x61 1.0
 x61_v7_t0 bottleneck_x61 0.5200453627723293
 x62_v7_t0 obj 0.1383735721931415
 x62_v7_t0 one_v7 1.0
 x62_v7_t0 teammax_t0 1.0
 x62_v7_t0 teammin_t0 -1.0
 x62_v7_t0 slots_t0 -1.0
 x62_v7_t0 window_x62 1.0
 x62_v7_t0 bottleneck_x62 0.5222735061394282
 x63_v7_t0 obj 0.1442704487993524
 x63_v7_t0 one_v7 1.0
 x63_v7_t0 teammax_t0 1.0
 x63_v7_t0 teammin_t0 -1.0
 x63_v7_t0 slots_t0 -1.0
 x63_v7_t0 window_x63 1.0
 x63_v7_t0 bottleneck_x63 0.5294676512320544
 x64_v7_t0 obj 0.1764422280571657
 x64_v7_t0 one_v7 1.0
 x64_v7_t0 teammax_t0 1.0
 x64_v7_t0 teammin_t0 -1.0
 x64_v7_t0 slots_t0 -1.0
 x64_v7_t0 window_x64 1.0
 x64_v7_t0 bottleneck_x64 0.5529177878304218
 x65_v7_t0 obj 0.11403780498843594
 x65_v7_t0 one_v7 1.0
 x65_v7_t0 teammax_t0 1.0
 x65_v7_t0 teammin_t0 -1.0
 x65_v7_t0 slots_t0 -1.0
 x65_v7_t0 window_x65 1.0
 x65_v7_t0 bottleneck_x65 0.7555737981652698
 x66_v8_t0 obj 0.5984494719480505
 x66_v8_t0 one_v8 1.0
 x66_v8_t0 teammax_t0 1.0
 x66_v8_t0 teammin_t0 -1.0
 x66_v8_t0 slots_t0 -1.0
 x66_v8_t0 window_x66 1.0
 x66_v8_t0 bottleneck_x66 0.7552927099292199
 x67_v8_t0 obj 0.7256359167050624
 x67_v8_t0 one_v8 1.0
 x67_v8_t0 teammax_t0 1.0
 x67_v8_t0 teammin_t0 -1.0
 x67_v8_t0 slots_t0 -1.0
 x67_v8_t0 window_x67 1.0
 x67_v8_t0 bottleneck_x67 0.7552718080255945
 x68_v8_t0 obj 0.19685447868856493
 x68_v8_t0 one_v8 1.0
 x68_v8_t0 teammax_t0 1.0
 x68_v8_t0 teammin_t0 -1.0
 x68_v8_t0 slots_t0 -1.0
 x68_v8_t0 window_x68 1.0
 x68_v8_t0 bottleneck_x68 0.9993149330152136
 x69_v8_t0 obj 0.1970220389198231
 x69_v8_t0 one_v8 1.0
 x69_v8_t0 teammax_t0 1.0
 x69_v8_t0 teammin_t0 -1.0
 x69_v8_t0 slots_t0 -1.0
 x69_v8_t0 window_x69 1.0
 x69_v8_t0 bottleneck_x69 0.9992958734105485
 x70_v8_t0 obj 0.19370518904651812
 x70_v8_t0 one_v8 1.0
 x70_v8_t0 teammax_t0 1.0
 x70_v8_t0 teammin_t0 -1.0
 x70_v8_t0 slots_t0 -1.0
 x70_v8_t0 window_x70 1.0
 x70_v8_t0 bottleneck_x70 0.9996498795108156
 x71_v8_t0 obj 0.1943411053443414
 x71_v8_t0 one_v8 1.0
 x71_v8_t0 teammax_t0 1.0
 x71_v8_t0 teammin_t0 -1.0
 x71_v8_t0 slots_t0 -1.0
 x71_v8_t0 window_x71 1.0
 x71_v8_t0 bottleneck_x71 0.9995809336711698
 x72_v8_t0 obj 0.19756729180472135
 x72_v8_t0 one_v8 1.0
 x72_v8_t0 teammax_t0 1.0
 x72_v8_t0 teammin_t0 -1.0
 x72_v8_t0 slots_t0 -1.0
 x72_v8_t0 window_x72 1.0
 x72_v8_t0 bottleneck_x72 0.9992435902370798
 x73_v8_t0 obj 0.1811299247233783
 x73_v8_t0 one_v8 1.0
 x73_v8_t0 teammax_t0 1.0
 x73_v8_t0 teammin_t0 -1.0
 x73_v8_t0 slots_t0 -1.0
 x73_v8_t0 window_x73 1.0
 x73_v8_t0 bottleneck_x73 1.0
 x74_v8_t0 obj 0.8077824144337067
 x74_v8_t0 one_v8 1.0
 x74_v8_t0 teammax_t0 1.0
 x74_v8_t0 teammin_t0 -1.0
 x74_v8_t0 slots_t0 -1.0
 x74_v8_t0 window_x74 1.0
 x74_v8_t0 bottleneck_x74 0.7555566834479671
 x75_v8_t0 obj 0.7910847095694109
 x75_v8_t0 one_v8 1.0
 x75_v8_t0 teammax_t0 1.0
 x75_v8_t0 teammin_t0 -1.0
 x75_v8_t0 slots_t0 -1.0
 x75_v8_t0 window_x75 1.0
 x75_v8_t0 bottleneck_x75 0.7556243740341291
 x76_v8_t0 obj 0.8240449626797814
 x76_v8_t0 one_v8 1.0
 x76_v8_t0 teammax_t0 1.0
 x76_v8_t0 teammin_t0 -1.0
 x76_v8_t0 slots_t0 -1.0
 x76_v8_t0 window_x76 1.0
 x76_v8_t0 bottleneck_x76 0.7554884375172433
 x77_v8_t0 obj 0.8219516025739232
 x77_v8_t0 one_v8 1.0
 x77_v8_t0 teammax_t0 1.0
 x77_v8_t0 teammin_t0 -1.0
 x77_v8_t0 slots_t0 -1.0
 x77_v8_t0 window_x77 1.0
 x77_v8_t0 bottleneck_x77 0.7554960887061263
 x78_v8_t0 obj 0.20012522563281215
 x78_v8_t0 one_v8 1.0
 x78_v8_t0 teammax_t0 1.0
 x78_v8_t0 teammin_t0 -1.0
 x78_v8_t0 slots_t0 -1.0
 x78_v8_t0 window_x78 1.0
 x78_v8_t0 bottleneck_x78 0.9989702508349133
 x79_v0_t1 obj 0.08066600710003555
 x79_v0_t1 one_v0 1.0
 x79_v0_t1 teammax_t1 1.0
 x79_v0_t1 teammin_t1 -1.0
 x79_v0_t1 slots_t1 -1.0
 x79_v0_t1 window_x79 1.0
 x79_v0_t1 bottleneck_x79 0.5250542760569599
 x80_v0_t1 obj 0.08985736017486756
 x80_v0_t1 one_v0 1.0
 x80_v0_t1 teammax_t1 1.0
 x80_v0_t1 teammin_t1 -1.0
 x80_v0_t1 slots_t1 -1.0
 x80_v0_t1 window_x80 1.0
 x80_v0_t1 bottleneck_x80 0.4688259656156675
 x81_v0_t1 obj 0.08092932516671628
 x81_v0_t1 one_v0 1.0
 x81_v0_t1 teammax_t1 1.0
 x81_v0_t1 teammin_t1 -1.0
 x81_v0_t1 slots_t1 -1.0
 x81_v0_t1 window_x81 1.0
 x81_v0_t1 bottleneck_x81 0.5361641541099506
 x82_v0_t1 obj 0.08081570283722532
 x82_v0_t1 one_v0 1.0
 x82_v0_t1 teammax_t1 1.0
 x82_v0_t1 teammin_t1 -1.0
 x82_v0_t1 slots_t1 -1.0
 x82_v0_t1 window_x82 1.0
 x82_v0_t1 bottleneck_x82 0.5281048932598488
 x83_v0_t1 obj 0.08069498205247509
 x83_v0_t1 one_v0 1.0
 x83_v0_t1 teammax_t1 1.0
 x83_v0_t1 teammin_t1 -1.0
 x83_v0_t1 slots_t1 -1.0
 x83_v0_t1 window_x83 1.0
 x83_v0_t1 bottleneck_x83 0.5251572673495529
 x84_v0_t1 obj 0.08082043080814912
 x84_v0_t1 one_v0 1.0
 x84_v0_t1 teammax_t1 1.0
 x84_v0_t1 teammin_t1 -1.0
 x84_v0_t1 slots_t1 -1.0
 x84_v0_t1 window_x84 1.0
 x84_v0_t1 bottleneck_x84 0.5321312156132287
 x85_v0_t1 obj 0.08080549048332596
 x85_v0_t1 one_v0 1.0
 x85_v0_t1 teammax_t1 1.0
 x85_v0_t1 teammin_t1 -1.0
 x85_v0_t1 slots_t1 -1.0
 x85_v0_t1 window_x85 1.0
 x85_v0_t1 bottleneck_x85 0.5406948828482374
 x86_v0_t1 obj 0.0809738115792623
 x86_v0_t1 one_v0 1.0
 x86_v0_t1 teammax_t1 1.0
 x86_v0_t1 teammin_t1 -1.0
 x86_v0_t1 slots_t1 -1.0
 x86_v0_t1 window_x86 1.0
 x86_v0_t1 bottleneck_x86 0.5547521190007766
 x87_v1_t1 obj 0.2619615194646643
 x87_v1_t1 one_v1 1.0
 x87_v1_t1 teammax_t1 1.0
 x87_v1_t1 teammin_t1 -1.0
 x87_v1_t1 slots_t1 -1.0
 x87_v1_t1 window_x87 1.0
 x87_v1_t1 bottleneck_x87 0.5246169261664396
 x88_v1_t1 obj 0.2783030555800342
 x88_v1_t1 one_v1 1.0
 x88_v1_t1 teammax_t1 1.0
 x88_v1_t1 teammin_t1 -1.0
 x88_v1_t1 slots_t1 -1.0
 x88_v1_t1 window_x88 1.0
 x88_v1_t1 bottleneck_x88 0.5158032324529911
 x89_v1_t1 obj 0.2711461486268447
 x89_v1_t1 one_v1 1.0
 x89_v1_t1 teammax_t1 1.0
 x89_v1_t1 teammin_t1 -1.0
 x89_v1_t1 slots_t1 -1.0
 x89_v1_t1 window_x89 1.0
 x89_v1_t1 bottleneck_x89 0.5361237945214623
 x90_v1_t1 obj 0.2660052055768711
 x90_v1_t1 one_v1 1.0
 x90_v1_t1 teammax_t1 1.0
 x90_v1_t1 teammin_t1 -1.0
 x90_v1_t1 slots_t1 -1.0
 x90_v1_t1 window_x90 1.0
 x90_v1_t1 bottleneck_x90 0.5331674122719673
 x91_v1_t1 obj 0.2807051754076701
 x91_v1_t1 one_v1 1.0
 x91_v1_t1 teammax_t1 1.0
 x91_v1_t1 teammin_t1 -1.0
 x91_v1_t1 slots_t1 -1.0
 x91_v1_t1 window_x91 1.0
 x91_v1_t1 bottleneck_x91 0.5449260521524478
 x92_v1_t1 obj 0.2990174912156707
 x92_v1_t1 one_v1 1.0
 x92_v1_t1 teammax_t1 1.0
 x92_v1_t1 teammin_t1 -1.0
 x92_v1_t1 slots_t1 -1.0
 x92_v1_t1 window_x92 1.0
 x92_v1_t1 bottleneck_x92 0.5805949437076766
 x93_v2_t1 obj 0.08607338304583659
 x93_v2_t1 one_v2 1.0
 x93_v2_t1 teammax_t1 1.0
 x93_v2_t1 teammin_t1 -1.0
 x93_v2_t1 slots_t1 -1.0
 x93_v2_t1 window_x93 1.0
 x93_v2_t1 bottleneck_x93 0.5121860796075255
 x94_v2_t1 obj 0.25161298150577205
 x94_v2_t1 one_v2 1.0
 x94_v2_t1 teammax_t1 1.0
 x94_v2_t1 teammin_t1 -1.0
 x94_v2_t1 slots_t1 -1.0
 x94_v2_t1 window_x94 1.0
 x94_v2_t1 bottleneck_x94 0.35299548992329266
 x95_v2_t1 obj 0.08950907432901314
 x95_v2_t1 one_v2 1.0
 x95_v2_t1 teammax_t1 1.0
 x95_v2_t1 teammin_t1 -1.0
 x95_v2_t1 slots_t1 -1.0
 x95_v2_t1 window_x95 1.0
 x95_v2_t1 bottleneck_x95 0.5083606234697728
 x96_v2_t1 obj 0.09783459860044927
 x96_v2_t1 one_v2 1.0
 x96_v2_t1 teammax_t1 1.0
 x96_v2_t1 teammin_t1 -1.0
 x96_v2_t1 slots_t1 -1.0
 x96_v2_t1 window_x96 1.0
 x96_v2_t1 bottleneck_x96 0.5073006093647
 x97_v2_t1 obj 0.12612959495668524
 x97_v2_t1 one_v2 1.0
 x97_v2_t1 teammax_t1 1.0
 x97_v2_t1 teammin_t1 -1.0
 x97_v2_t1 slots_t1 -1.0
 x97_v2_t1 window_x97 1.0
 x97_v2_t1 bottleneck_x97 0.5098580833141777
 x98_v2_t1 obj 0.08357676500383458
 x98_v2_t1 one_v2 1.0
 x98_v2_t1 teammax_t1 1.0
 x98_v2_t1 teammin_t1 -1.0
 x98_v2_t1 slots_t1 -1.0
 x98_v2_t1 window_x98 1.0
 x98_v2_t1 bottleneck_x98 0.5543067484688646
 x99_v2_t1 obj 0.08344753822769702
 x99_v2_t1 one_v2 1.0
 x99_v2_t1 teammax_t1 1.0
 x99_v2_t1 teammin_t1 -1.0
 x99_v2_t1 slots_t1 -1.0
 x99_v2_t1 window_x99 1.0
 x99_v2_t1 bottleneck_x99 0.5351930793725803
 x100_v2_t1 obj 0.0838010109034662
 x100_v2_t1 one_v2 1.0
 x100_v2_t1 teammax_t1 1.0
 x100_v2_t1 teammin_t1 -1.0
 x100_v2_t1 slots_t1 -1.0
 x100_v2_t1 window_x100 1.0
 x100_v2_t1 bottleneck_x100 0.5248046287414276
 x101_v3_t1 obj 0.10785235651387606
 x101_v3_t1 one_v3 1.0
 x101_v3_t1 teammax_t1 1.0
 x101_v3_t1 teammin_t1 -1.0
 x101_v3_t1 slots_t1 -1.0
 x101_v3_t1 window_x101 1.0
 x101_v3_t1 bottleneck_x101 0.5948256882433309
 x102_v3_t1 obj 0.2626824252398499
 x102_v3_t1 one_v3 1.0
 x102_v3_t1 teammax_t1 1.0
 x102_v3_t1 teammin_t1 -1.0
 x102_v3_t1 slots_t1 -1.0
 x102_v3_t1 window_x102 1.0
 x102_v3_t1 bottleneck_x102 0.3782310781953216
 x103_v3_t1 obj 0.1213366729689849
 x103_v3_t1 one_v3 1.0
 x103_v3_t1 teammax_t1 1.0
 x103_v3_t1 teammin_t1 -1.0
 x103_v3_t1 slots_t1 -1.0
 x103_v3_t1 window_x103 1.0
 x103_v3_t1 bottleneck_x103 0.5868743443637857
 x104_v3_t1 obj 0.22816913729846336
 x104_v3_t1 one_v3 1.0
 x104_v3_t1 teammax_t1 1.0
 x104_v3_t1 teammin_t1 -1.0
 x104_v3_t1 slots_t1 -1.0
 x104_v3_t1 window_x104 1.0
 x104_v3_t1 bottleneck_x104 0.5866176910552775
 x105_v3_t1 obj 0.10879925151807054
 x105_v3_t1 one_v3 1.0
 x105_v3_t1 teammax_t1 1.0
 x105_v3_t1 teammin_t1 -1.0
 x105_v3_t1 slots_t1 -1.0
 x105_v3_t1 window_x105 1.0
 x105_v3_t1 bottleneck_x105 0.6260921644525687
 x106_v3_t1 obj 0.1057464425886885
 x106_v3_t1 one_v3 1.0
 x106_v3_t1 teammax_t1 1.0
 x106_v3_t1 teammin_t1 -1.0
 x106_v3_t1 slots_t1 -1.0
 x106_v3_t1 window_x106 1.0
 x106_v3_t1 bottleneck_x106 0.6128384061549004
 x107_v3_t1 obj 0.10547128984529432
 x107_v3_t1 one_v3 1.0
 x107_v3_t1 teammax_t1 1.0
 x107_v3_t1 teammin_t1 -1.0
 x107_v3_t1 slots_t1 -1.0
 x107_v3_t1 window_x107 1.0
 x107_v3_t1 bottleneck_x107 0.6040209077866846
 x108_v4_t1 obj 0.6353548009665306
 x108_v4_t1 one_v4 1.0
 x108_v4_t1 teammax_t1 1.0
 x108_v4_t1 teammin_t1 -1.0
 x108_v4_t1 slots_t1 -1.0
 x108_v4_t1 window_x108 1.0
 x108_v4_t1 bottleneck_x108 0.8373420547715457
 x109_v4_t1 obj 0.27461811258865354
 x109_v4_t1 one_v4 1.0
 x109_v4_t1 teammax_t1 1.0
 x109_v4_t1 teammin_t1 -1.0
 x109_v4_t1 slots_t1 -1.0
 x109_v4_t1 window_x109 1.0
 x109_v4_t1 bottleneck_x109 0.6652265720583248
 x110_v4_t1 obj 0.9592976881966498
 x110_v4_t1 one_v4 1.0
 x110_v4_t1 teammax_t1 1.0
 x110_v4_t1 teammin_t1 -1.0
 x110_v4_t1 slots_t1 -1.0
 x110_v4_t1 window_x110 1.0
 x110_v4_t1 bottleneck_x110 0.8393917871545623
 x111_v4_t1 obj 0.6425552946900583
 x111_v4_t1 one_v4 1.0
 x111_v4_t1 teammax_t1 1.0
 x111_v4_t1 teammin_t1 -1.0
 x111_v4_t1 slots_t1 -1.0
 x111_v4_t1 window_x111 1.0
 x111_v4_t1 bottleneck_x111 0.8374477707624812
 x112_v4_t1 obj 0.6541298643101922
 x112_v4_t1 one_v4 1.0
 x112_v4_t1 teammax_t1 1.0
 x112_v4_t1 teammin_t1 -1.0
 x112_v4_t1 slots_t1 -1.0
 x112_v4_t1 window_x112 1.0
 x112_v4_t1 bottleneck_x112 0.8376090784194163
 x113_v4_t1 obj 0.6687523317446736
 x113_v4_t1 one_v4 1.0
 x113_v4_t1 teammax_t1 1.0
 x113_v4_t1 teammin_t1 -1.0
 x113_v4_t1 slots_t1 -1.0
 x113_v4_t1 window_x113 1.0
 x113_v4_t1 bottleneck_x113 0.8377951243704237
 x114_v4_t1 obj 0.9590660538135581
 x114_v4_t1 one_v4 1.0
 x114_v4_t1 teammax_t1 1.0
 x114_v4_t1 teammin_t1 -1.0
 x114_v4_t1 slots_t1 -1.0
 x114_v4_t1 window_x114 1.0
 x114_v4_t1 bottleneck_x114 0.8393908290492413
 x115_v5_t1 obj 0.23162008247470225
 x115_v5_t1 one_v5 1.0
 x115_v5_t1 teammax_t1 1.0
 x115_v5_t1 teammin_t1 -1.0
 x115_v5_t1 slots_t1 -1.0
 x115_v5_t1 window_x115 1.0
 x115_v5_t1 bottleneck_x115 0.43714442586902563
 x116_v5_t1 obj 0.2721047839203825
 x116_v5_t1 one_v5 1.0
 x116_v5_t1 teammax_t1 1.0
 x116_v5_t1 teammin_t1 -1.0
 x116_v5_t1 slots_t1 -1.0
 x116_v5_t1 window_x116 1.0
 x116_v5_t1 bottleneck_x116 0.4177769456873857
 x117_v5_t1 obj 0.24879789759530646
 x117_v5_t1 one_v5 1.0
 x117_v5_t1 teammax_t1 1.0
 x117_v5_t1 teammin_t1 -1.0
 x117_v5_t1 slots_t1 -1.0
 x117_v5_t1 window_x117 1.0
 x117_v5_t1 bottleneck_x117 0.42919318612084995
 x118_v5_t1 obj 0.2827586675994179
 x118_v5_t1 one_v5 1.0
 x118_v5_t1 teammax_t1 1.0
 x118_v5_t1 teammin_t1 -1.0
 x118_v5_t1 slots_t1 -1.0
 x118_v5_t1 window_x118 1.0
 x118_v5_t1 bottleneck_x118 0.45310631223190756
 x119_v5_t1 obj 0.27194232325962575
 x119_v5_t1 one_v5 1.0
 x119_v5_t1 teammax_t1 1.0
 x119_v5_t1 teammin_t1 -1.0
 x119_v5_t1 slots_t1 -1.0
 x119_v5_t1 window_x119 1.0
 x119_v5_t1 bottleneck_x119 0.44276550962719846
 x120_v6_t1 obj 0.14661903785554142
 x120_v6_t1 one_v6 1.0
 x120_v6_t1 teammax_t1 1.0
 x120_v6_t1 teammin_t1 -1.0
 x120_v6_t1 slots_t1 -1.0
 x120_v6_t1 window_x120 1.0
 x120_v6_t1 bottleneck_x120 0.8583105840802804
 x121_v6_t1 obj 0.2705167543984073
 x121_v6_t1 one_v6 1.0
 x121_v6_t1 teammax_t1 1.0
 x121_v6_t1 teammin_t1 -1.0
 x121_v6_t1 slots_t1 -1.0
 x121_v6_t1 window_x121 1.0
 x121_v6_t1 bottleneck_x121 0.6078534774722317
 x122_v6_t1 obj 0.16318834510467073
 x122_v6_t1 one_v6 1.0
 x122_v6_t1 teammax_t1 1.0
 x122_v6_t1 teammin_t1 -1.0
 x122_v6_t1 slots_t1 -1.0
 x122_v6_t1 window_x122 1.0
 x122_v6_t1 bottleneck_x122 0.8860409960940752
 x123_v6_t1 obj 0.15221446093236016
 x123_v6_t1 one_v6 1.0
 x123_v6_t1 teammax_t1 1.0
 x123_v6_t1 teammin_t1 -1.0
 x123_v6_t1 slots_t1 -1.0
 x123_v6_t1 window_x123 1.0
 x123_v6_t1 bottleneck_x123 0.8693363013838752
 x124_v6_t1 obj 0.14810368568092724
 x124_v6_t1 one_v6 1.0
 x124_v6_t1 teammax_t1 1.0
 x124_v6_t1 teammin_t1 -1.0
 x124_v6_t1 slots_t1 -1.0
 x124_v6_t1 window_x124 1.0
 x124_v6_t1 bottleneck_x124 0.8606204450878009
 x125_v6_t1 obj 0.15468369732828702
 x125_v6_t1 one_v6 1.0
 x125_v6_t1 teammax_t1 1.0
 x125_v6_t1 teammin_t1 -1.0
 x125_v6_t1 slots_t1 -1.0
 x125_v6_t1 window_x125 1.0
 x125_v6_t1 bottleneck_x125 0.878272782903923
 x126_v6_t1 obj 0.18148293135387575
 x126_v6_t1 one_v6 1.0
 x126_v6_t1 teammax_t1 1.0
 x126_v6_t1 teammin_t1 -1.0
 x126_v6_t1 slots_t1 -1.0
 x126_v6_t1 window_x126 1.0
 x126_v6_t1 bottleneck_x126 0.9115071124094808
 x127_v7_t1 obj 0.0946417583213331
 x127_v7_t1 one_v7 1.0
 x127_v7_t1 teammax_t1 1.0
 x127_v7_t1 teammin_t1 -1.0
 x127_v7_t1 slots_t1 -1.0
 x127_v7_t1 window_x127 1.0
 x127_v7_t1 bottleneck_x127 0.593359528557808
 x128_v7_t1 obj 0.21366651608184953
 x128_v7_t1 one_v7 1.0
 x128_v7_t1 teammax_t1 1.0
 x128_v7_t1 teammin_t1 -1.0
 x128_v7_t1 slots_t1 -1.0
 x128_v7_t1 window_x128 1.0
 x128_v7_t1 bottleneck_x128 0.48333916856365466
 x129_v7_t1 obj 0.09466688353662327
 x129_v7_t1 one_v7 1.0
 x129_v7_t1 teammax_t1 1.0
 x129_v7_t1 teammin_t1 -1.0
 x129_v7_t1 slots_t1 -1.0
 x129_v7_t1 window_x129 1.0
 x129_v7_t1 bottleneck_x129 0.616424779459334
 x130_v7_t1 obj 0.09428191959244198
 x130_v7_t1 one_v7 1.0
 x130_v7_t1 teammax_t1 1.0
 x130_v7_t1 teammin_t1 -1.0
 x130_v7_t1 slots_t1 -1.0
 x130_v7_t1 window_x130 1.0
 x130_v7_t1 bottleneck_x130 0.6013025537823817
 x131_v7_t1 obj 0.09526729711621257
 x131_v7_t1 one_v7 1.0
 x131_v7_t1 teammax_t1 1.0
 x131_v7_t1 teammin_t1 -1.0
 x131_v7_t1 slots_t1 -1.0
 x131_v7_t1 window_x131 1.0
 x131_v7_t1 bottleneck_x131 0.59367595105736
 x132_v7_t1 obj 0.09626027470859334
 x132_v7_t1 one_v7 1.0
 x132_v7_t1 teammax_t1 1.0
 x132_v7_t1 teammin_t1 -1.0
 x132_v7_t1 slots_t1 -1.0
 x132_v7_t1 window_x132 1.0
 x132_v7_t1 bottleneck_x132 0.5973582759262257
 x133_v7_t1 obj 0.09773750830983567
 x133_v7_t1 one_v7 1.0
 x133_v7_t1 teammax_t1 1.0
 x133_v7_t1 teammin_t1 -1.0
 x133_v7_t1 slots_t1 -1.0
 x133_v7_t1 window_x133 1.0
 x133_v7_t1 bottleneck_x133 0.6045672993504265
 x134_v7_t1 obj 0.10086039871277261
 x134_v7_t1 one_v7 1.0
 x134_v7_t1 teammax_t1 1.0
 x134_v7_t1 teammin_t1 -1.0
 x134_v7_t1 slots_t1 -1.0
 x134_v7_t1 window_x134 1.0
 x134_v7_t1 bottleneck_x134 0.6178889396171798
 x135_v7_t1 obj 0.11197590150888174
 x135_v7_t1 one_v7 1.0
 x135_v7_t1 teammax_t1 1.0
 x135_v7_t1 teammin_t1 -1.0
 x135_v7_t1 slots_t1 -1.0
 x135_v7_t1 window_x135 1.0
 x135_v7_t1 bottleneck_x135 0.6463593907394021
 x136_v7_t1 obj 0.09513499096222056
 x136_v7_t1 one_v7 1.0
 x136_v7_t1 teammax_t1 1.0
 x136_v7_t1 teammin_t1 -1.0
 x136_v7_t1 slots_t1 -1.0
 x136_v7_t1 window_x136 1.0
 x136_v7_t1 bottleneck_x136 0.646497564643127
 x137_v8_t1 obj 0.16839479915782649
 x137_v8_t1 one_v8 1.0
 x137_v8_t1 teammax_t1 1.0
 x137_v8_t1 teammin_t1 -1.0
 x137_v8_t1 slots_t1 -1.0
 x137_v8_t1 window_x137 1.0
 x137_v8_t1 bottleneck_x137 0.8735336993929066
 x138_v8_t1 obj 0.32555006779584056
 x138_v8_t1 one_v8 1.0
 x138_v8_t1 teammax_t1 1.0
 x138_v8_t1 teammin_t1 -1.0
 x138_v8_t1 slots_t1 -1.0
 x138_v8_t1 window_x138 1.0
 x138_v8_t1 bottleneck_x138 0.7474017841332697
 x139_v8_t1 obj 0.17211145083198318
 x139_v8_t1 one_v8 1.0
 x139_v8_t1 teammax_t1 1.0
 x139_v8_t1 teammin_t1 -1.0
 x139_v8_t1 slots_t1 -1.0
 x139_v8_t1 window_x139 1.0
 x139_v8_t1 bottleneck_x139 0.8731635097270397
 x140_v8_t1 obj 0.17143450864507315
 x140_v8_t1 one_v8 1.0
 x140_v8_t1 teammax_t1 1.0
 x140_v8_t1 teammin_t1 -1.0
 x140_v8_t1 slots_t1 -1.0
 x140_v8_t1 window_x140 1.0
 x140_v8_t1 bottleneck_x140 0.8732283892652051
 x141_v8_t1 obj 0.1681323083852702
 x141_v8_t1 one_v8 1.0
 x141_v8_t1 teammax_t1 1.0
 x141_v8_t1 teammin_t1 -1.0
 x141_v8_t1 slots_t1 -1.0
 x141_v8_t1 window_x141 1.0
 x141_v8_t1 bottleneck_x141 0.8735646572816469
 x142_v8_t1 obj 0.16981400155597057
 x142_v8_t1 one_v8 1.0
 x142_v8_t1 teammax_t1 1.0
 x142_v8_t1 teammin_t1 -1.0
 x142_v8_t1 slots_t1 -1.0
 x142_v8_t1 window_x142 1.0
 x142_v8_t1 bottleneck_x142 0.8733879668449999
 x143_v8_t1 obj 0.4495230694358765
 x143_v8_t1 one_v8 1.0
 x143_v8_t1 teammax_t1 1.0
 x143_v8_t1 teammin_t1 -1.0
 x143_v8_t1 slots_t1 -1.0
 x143_v8_t1 window_x143 1.0
 x143_v8_t1 bottleneck_x143 0.9041754530611483
 x144_v8_t1 obj 0.17087619462288742
 x144_v8_t1 one_v8 1.0
 x144_v8_t1 teammax_t1 1.0
 x144_v8_t1 teammin_t1 -1.0
 x144_v8_t1 slots_t1 -1.0
 x144_v8_t1 window_x144 1.0
 x144_v8_t1 bottleneck_x144 0.8732854451134897
 x145_v8_t1 obj 0.17055305538636167
 x145_v8_t1 one_v8 1.0
 x145_v8_t1 teammax_t1 1.0
 x145_v8_t1 teammin_t1 -1.0
 x145_v8_t1 slots_t1 -1.0
 x145_v8_t1 window_x145 1.0
 x145_v8_t1 bottleneck_x145 0.8733172565455061
 x146_v0_t2 obj 0.0684935313913094
 x146_v0_t2 one_v0 1.0
 x146_v0_t2 teammax_t2 1.0
 x146_v0_t2 teammin_t2 -1.0
 x146_v0_t2 slots_t2 -1.0
 x146_v0_t2 window_x146 1.0
 x146_v0_t2 bottleneck_x146 0.4785754600909566
 x147_v0_t2 obj 0.07359734212799367
 x147_v0_t2 one_v0 1.0
 x147_v0_t2 teammax_t2 1.0
 x147_v0_t2 teammin_t2 -1.0
 x147_v0_t2 slots_t2 -1.0
 x147_v0_t2 window_x147 1.0
 x147_v0_t2 bottleneck_x147 0.4288054752502114
 x148_v0_t2 obj 0.06878677505410272
 x148_v0_t2 one_v0 1.0
 x148_v0_t2 teammax_t2 1.0
 x148_v0_t2 teammin_t2 -1.0
 x148_v0_t2 slots_t2 -1.0
 x148_v0_t2 window_x148 1.0
 x148_v0_t2 bottleneck_x148 0.48968335113261224
 x149_v0_t2 obj 0.06863443557354926
 x149_v0_t2 one_v0 1.0
 x149_v0_t2 teammax_t2 1.0
 x149_v0_t2 teammin_t2 -1.0
 x149_v0_t2 slots_t2 -1.0
 x149_v0_t2 window_x149 1.0
 x149_v0_t2 bottleneck_x149 0.4816268570459812
 x150_v0_t2 obj 0.06855220294846
 x150_v0_t2 one_v0 1.0
 x150_v0_t2 teammax_t2 1.0
 x150_v0_t2 teammin_t2 -1.0
 x150_v0_t2 slots_t2 -1.0
 x150_v0_t2 window_x150 1.0
 x150_v0_t2 bottleneck_x150 0.47867921422431725
 x151_v0_t2 obj 0.06856983278855014
 x151_v0_t2 one_v0 1.0
 x151_v0_t2 teammax_t2 1.0
 x151_v0_t2 teammin_t2 -1.0
 x151_v0_t2 slots_t2 -1.0
 x151_v0_t2 window_x151 1.0
 x151_v0_t2 bottleneck_x151 0.4856471351793868
 x152_v0_t2 obj 0.06862280913109302
 x152_v0_t2 one_v0 1.0
 x152_v0_t2 teammax_t2 1.0
 x152_v0_t2 teammin_t2 -1.0
 x152_v0_t2 slots_t2 -1.0
 x152_v0_t2 window_x152 1.0
 x152_v0_t2 bottleneck_x152 0.4942152679371268
 x153_v0_t2 obj 0.06881042819312651
 x153_v0_t2 one_v0 1.0
 x153_v0_t2 teammax_t2 1.0
 x153_v0_t2 teammin_t2 -1.0
 x153_v0_t2 slots_t2 -1.0
 x153_v0_t2 window_x153 1.0
 x153_v0_t2 bottleneck_x153 0.5082855392707571
 x154_v1_t2 obj 0.25748573201763114
 x154_v1_t2 one_v1 1.0
 x154_v1_t2 teammax_t2 1.0
 x154_v1_t2 teammin_t2 -1.0
 x154_v1_t2 slots_t2 -1.0
 x154_v1_t2 window_x154 1.0
 x154_v1_t2 bottleneck_x154 0.5787643727411848
 x155_v1_t2 obj 0.2699065137544504
 x155_v1_t2 one_v1 1.0
 x155_v1_t2 teammax_t2 1.0
 x155_v1_t2 teammin_t2 -1.0
 x155_v1_t2 slots_t2 -1.0
 x155_v1_t2 window_x155 1.0
 x155_v1_t2 bottleneck_x155 0.5650258364800024
 x156_v1_t2 obj 0.2667992823003728
 x156_v1_t2 one_v1 1.0
 x156_v1_t2 teammax_t2 1.0
 x156_v1_t2 teammin_t2 -1.0
 x156_v1_t2 slots_t2 -1.0
 x156_v1_t2 window_x156 1.0
 x156_v1_t2 bottleneck_x156 0.5902606409013359
 x157_v1_t2 obj 0.2620280597908128
 x157_v1_t2 one_v1 1.0
 x157_v1_t2 teammax_t2 1.0
 x157_v1_t2 teammin_t2 -1.0
 x157_v1_t2 slots_t2 -1.0
 x157_v1_t2 window_x157 1.0
 x157_v1_t2 bottleneck_x157 0.5873520816286317
 x158_v1_t2 obj 0.2765334963933815
 x158_v1_t2 one_v1 1.0
 x158_v1_t2 teammax_t2 1.0
 x158_v1_t2 teammin_t2 -1.0
 x158_v1_t2 slots_t2 -1.0
 x158_v1_t2 window_x158 1.0
 x158_v1_t2 bottleneck_x158 0.5996870547660259
 x159_v1_t2 obj 0.2949252418710148
 x159_v1_t2 one_v1 1.0
 x159_v1_t2 teammax_t2 1.0
 x159_v1_t2 teammin_t2 -1.0
 x159_v1_t2 slots_t2 -1.0
 x159_v1_t2 window_x159 1.0
 x159_v1_t2 bottleneck_x159 0.6347362705155986
 x160_v2_t2 obj 0.07428698484573842
 x160_v2_t2 one_v2 1.0
 x160_v2_t2 teammax_t2 1.0
 x160_v2_t2 teammin_t2 -1.0
 x160_v2_t2 slots_t2 -1.0
 x160_v2_t2 window_x160 1.0
 x160_v2_t2 bottleneck_x160 0.46737252571987287
 x161_v2_t2 obj 0.19257563541891487
 x161_v2_t2 one_v2 1.0
 x161_v2_t2 teammax_t2 1.0
 x161_v2_t2 teammin_t2 -1.0
 x161_v2_t2 slots_t2 -1.0
 x161_v2_t2 window_x161 1.0
 x161_v2_t2 bottleneck_x161 0.3523437061203187
 x162_v2_t2 obj 0.07764968445225949
 x162_v2_t2 one_v2 1.0
 x162_v2_t2 teammax_t2 1.0
 x162_v2_t2 teammin_t2 -1.0
 x162_v2_t2 slots_t2 -1.0
 x162_v2_t2 window_x162 1.0
 x162_v2_t2 bottleneck_x162 0.4635514449333408
 x163_v2_t2 obj 0.08599562124858037
 x163_v2_t2 one_v2 1.0
 x163_v2_t2 teammax_t2 1.0
 x163_v2_t2 teammin_t2 -1.0
 x163_v2_t2 slots_t2 -1.0
 x163_v2_t2 window_x163 1.0
 x163_v2_t2 bottleneck_x163 0.46249950101622445
 x164_v2_t2 obj 0.11433567169177357
 x164_v2_t2 one_v2 1.0
 x164_v2_t2 teammax_t2 1.0
 x164_v2_t2 teammin_t2 -1.0
 x164_v2_t2 slots_t2 -1.0
 x164_v2_t2 window_x164 1.0
 x164_v2_t2 bottleneck_x164 0.46507431643950475
 x165_v2_t2 obj 0.07177698340212305
 x165_v2_t2 one_v2 1.0
 x165_v2_t2 teammax_t2 1.0
 x165_v2_t2 teammin_t2 -1.0
 x165_v2_t2 slots_t2 -1.0
 x165_v2_t2 window_x165 1.0
 x165_v2_t2 bottleneck_x165 0.5093624018435341
 x166_v2_t2 obj 0.07171217712323032
 x166_v2_t2 one_v2 1.0
 x166_v2_t2 teammax_t2 1.0
 x166_v2_t2 teammin_t2 -1.0
 x166_v2_t2 slots_t2 -1.0
 x166_v2_t2 window_x166 1.0
 x166_v2_t2 bottleneck_x166 0.49032626777047494
 x167_v2_t2 obj 0.07211343268995063
 x167_v2_t2 one_v2 1.0
 x167_v2_t2 teammax_t2 1.0
 x167_v2_t2 teammin_t2 -1.0
 x167_v2_t2 slots_t2 -1.0
 x167_v2_t2 window_x167 1.0
 x167_v2_t2 bottleneck_x167 0.4799650293383192
 x168_v3_t2 obj 0.09523674215442697
 x168_v3_t2 one_v3 1.0
 x168_v3_t2 teammax_t2 1.0
 x168_v3_t2 teammin_t2 -1.0
 x168_v3_t2 slots_t2 -1.0
 x168_v3_t2 window_x168 1.0
 x168_v3_t2 bottleneck_x168 0.5440559954931254
 x169_v3_t2 obj 0.2533427408350734
 x169_v3_t2 one_v3 1.0
 x169_v3_t2 teammax_t2 1.0
 x169_v3_t2 teammin_t2 -1.0
 x169_v3_t2 slots_t2 -1.0
 x169_v3_t2 window_x169 1.0
 x169_v3_t2 bottleneck_x169 0.3817621586382128
 x170_v3_t2 obj 0.1086509922239335
 x170_v3_t2 one_v3 1.0
 x170_v3_t2 teammax_t2 1.0
 x170_v3_t2 teammin_t2 -1.0
 x170_v3_t2 slots_t2 -1.0
 x170_v3_t2 window_x170 1.0
 x170_v3_t2 bottleneck_x170 0.5361193345326634
 x171_v3_t2 obj 0.21663111979525013
 x171_v3_t2 one_v3 1.0
 x171_v3_t2 teammax_t2 1.0
 x171_v3_t2 teammin_t2 -1.0
 x171_v3_t2 slots_t2 -1.0
 x171_v3_t2 window_x171 1.0
 x171_v3_t2 bottleneck_x171 0.5359912010435386
 x172_v3_t2 obj 0.09620538808866992
 x172_v3_t2 one_v3 1.0
 x172_v3_t2 teammax_t2 1.0
 x172_v3_t2 teammin_t2 -1.0
 x172_v3_t2 slots_t2 -1.0
 x172_v3_t2 window_x172 1.0
 x172_v3_t2 bottleneck_x172 0.5752532576228393
 x173_v3_t2 obj 0.09309610321277273
 x173_v3_t2 one_v3 1.0
 x173_v3_t2 teammax_t2 1.0
 x173_v3_t2 teammin_t2 -1.0
 x173_v3_t2 slots_t2 -1.0
 x173_v3_t2 window_x173 1.0
 x173_v3_t2 bottleneck_x173 0.5620345509354349
 x174_v3_t2 obj 0.09278349719868764
 x174_v3_t2 one_v3 1.0
 x174_v3_t2 teammax_t2 1.0
 x174_v3_t2 teammin_t2 -1.0
 x174_v3_t2 slots_t2 -1.0
 x174_v3_t2 window_x174 1.0
 x174_v3_t2 bottleneck_x174 0.5532361089130404
 x175_v4_t2 obj 0.5571790180356807
 x175_v4_t2 one_v4 1.0
 x175_v4_t2 teammax_t2 1.0
 x175_v4_t2 teammin_t2 -1.0
 x175_v4_t2 slots_t2 -1.0
 x175_v4_t2 window_x175 1.0
 x175_v4_t2 bottleneck_x175 0.7503439869858219
 x176_v4_t2 obj 0.2704549443548423
 x176_v4_t2 one_v4 1.0
 x176_v4_t2 teammax_t2 1.0
 x176_v4_t2 teammin_t2 -1.0
 x176_v4_t2 slots_t2 -1.0
 x176_v4_t2 window_x176 1.0
 x176_v4_t2 bottleneck_x176 0.7150700484838584
 x177_v4_t2 obj 0.5732506887139316
 x177_v4_t2 one_v4 1.0
 x177_v4_t2 teammax_t2 1.0
 x177_v4_t2 teammin_t2 -1.0
 x177_v4_t2 slots_t2 -1.0
 x177_v4_t2 window_x177 1.0
 x177_v4_t2 bottleneck_x177 0.75003872613904
 x178_v4_t2 obj 0.5627993981752941
 x178_v4_t2 one_v4 1.0
 x178_v4_t2 teammax_t2 1.0
 x178_v4_t2 teammin_t2 -1.0
 x178_v4_t2 slots_t2 -1.0
 x178_v4_t2 window_x178 1.0
 x178_v4_t2 bottleneck_x178 0.7504656470981412
 x179_v4_t2 obj 0.57166114729271
 x179_v4_t2 one_v4 1.0
 x179_v4_t2 teammax_t2 1.0
 x179_v4_t2 teammin_t2 -1.0
 x179_v4_t2 slots_t2 -1.0
 x179_v4_t2 window_x179 1.0
 x179_v4_t2 bottleneck_x179 0.7506445063350985
 x180_v4_t2 obj 0.5834398626283993
 x180_v4_t2 one_v4 1.0
 x180_v4_t2 teammax_t2 1.0
 x180_v4_t2 teammin_t2 -1.0
 x180_v4_t2 slots_t2 -1.0
 x180_v4_t2 window_x180 1.0
 x180_v4_t2 bottleneck_x180 0.7508715955786134
 x181_v4_t2 obj 0.5737119473891975
 x181_v4_t2 one_v4 1.0
 x181_v4_t2 teammax_t2 1.0
 x181_v4_t2 teammin_t2 -1.0
 x181_v4_t2 slots_t2 -1.0
 x181_v4_t2 window_x181 1.0
 x181_v4_t2 bottleneck_x181 0.7503195031382187
 x182_v5_t2 obj 0.22819303384394576
 x182_v5_t2 one_v5 1.0
 x182_v5_t2 teammax_t2 1.0
 x182_v5_t2 teammin_t2 -1.0
 x182_v5_t2 slots_t2 -1.0
 x182_v5_t2 window_x182 1.0
 x182_v5_t2 bottleneck_x182 0.4751233266859939
 x183_v5_t2 obj 0.26272390632789594
 x183_v5_t2 one_v5 1.0
 x183_v5_t2 teammax_t2 1.0
 x183_v5_t2 teammin_t2 -1.0
 x183_v5_t2 slots_t2 -1.0
 x183_v5_t2 window_x183 1.0
 x183_v5_t2 bottleneck_x183 0.45118765399818767
 x184_v5_t2 obj 0.24486785543360742
 x184_v5_t2 one_v5 1.0
 x184_v5_t2 teammax_t2 1.0
 x184_v5_t2 teammin_t2 -1.0
 x184_v5_t2 slots_t2 -1.0
 x184_v5_t2 window_x184 1.0
 x184_v5_t2 bottleneck_x184 0.4676239906678362
 x185_v5_t2 obj 0.2768274123937499
 x185_v5_t2 one_v5 1.0
 x185_v5_t2 teammax_t2 1.0
 x185_v5_t2 teammin_t2 -1.0
 x185_v5_t2 slots_t2 -1.0
 x185_v5_t2 window_x185 1.0
 x185_v5_t2 bottleneck_x185 0.47072597570174113
 x186_v5_t2 obj 0.27574185549739294
 x186_v5_t2 one_v5 1.0
 x186_v5_t2 teammax_t2 1.0
 x186_v5_t2 teammin_t2 -1.0
 x186_v5_t2 slots_t2 -1.0
 x186_v5_t2 window_x186 1.0
 x186_v5_t2 bottleneck_x186 0.47958963567174157
 x187_v6_t2 obj 0.12613803557541073
 x187_v6_t2 one_v6 1.0
 x187_v6_t2 teammax_t2 1.0
 x187_v6_t2 teammin_t2 -1.0
 x187_v6_t2 slots_t2 -1.0
 x187_v6_t2 window_x187 1.0
 x187_v6_t2 bottleneck_x187 0.7506605377900581
 x188_v6_t2 obj 0.25549722754672305
 x188_v6_t2 one_v6 1.0
 x188_v6_t2 teammax_t2 1.0
 x188_v6_t2 teammin_t2 -1.0
 x188_v6_t2 slots_t2 -1.0
 x188_v6_t2 window_x188 1.0
 x188_v6_t2 bottleneck_x188 0.6682859594500627
 x189_v6_t2 obj 0.14290398817419886
 x189_v6_t2 one_v6 1.0
 x189_v6_t2 teammax_t2 1.0
 x189_v6_t2 teammin_t2 -1.0
 x189_v6_t2 slots_t2 -1.0
 x189_v6_t2 window_x189 1.0
 x189_v6_t2 bottleneck_x189 0.7775679705176972
 x190_v6_t2 obj 0.13209964555525924
 x190_v6_t2 one_v6 1.0
 x190_v6_t2 teammax_t2 1.0
 x190_v6_t2 teammin_t2 -1.0
 x190_v6_t2 slots_t2 -1.0
 x190_v6_t2 window_x190 1.0
 x190_v6_t2 bottleneck_x190 0.7612575177944115
 x191_v6_t2 obj 0.12773871684270302
 x191_v6_t2 one_v6 1.0
 x191_v6_t2 teammax_t2 1.0
 x191_v6_t2 teammin_t2 -1.0
 x191_v6_t2 slots_t2 -1.0
 x191_v6_t2 window_x191 1.0
 x191_v6_t2 bottleneck_x191 0.7527655768323416
 x192_v6_t2 obj 0.13370591244259902
 x192_v6_t2 one_v6 1.0
 x192_v6_t2 teammax_t2 1.0
 x192_v6_t2 teammin_t2 -1.0
 x192_v6_t2 slots_t2 -1.0
 x192_v6_t2 window_x192 1.0
 x192_v6_t2 bottleneck_x192 0.77129585052703
 x193_v6_t2 obj 0.16318417173630817
 x193_v6_t2 one_v6 1.0
 x193_v6_t2 teammax_t2 1.0
 x193_v6_t2 teammin_t2 -1.0
 x193_v6_t2 slots_t2 -1.0
 x193_v6_t2 window_x193 1.0
 x193_v6_t2 bottleneck_x193 0.8009019137289265
 x194_v7_t2 obj 0.08037799608625286
 x194_v7_t2 one_v7 1.0
 x194_v7_t2 teammax_t2 1.0
 x194_v7_t2 teammin_t2 -1.0
 x194_v7_t2 slots_t2 -1.0
 x194_v7_t2 window_x194 1.0
 x194_v7_t2 bottleneck_x194 0.5365221619691125
 x195_v7_t2 obj 0.1911765494198113
 x195_v7_t2 one_v7 1.0
 x195_v7_t2 teammax_t2 1.0
 x195_v7_t2 teammin_t2 -1.0
 x195_v7_t2 slots_t2 -1.0
 x195_v7_t2 window_x195 1.0
 x195_v7_t2 bottleneck_x195 0.45415284593685246
 x196_v7_t2 obj 0.08043139638756418
 x196_v7_t2 one_v7 1.0
 x196_v7_t2 teammax_t2 1.0
 x196_v7_t2 teammin_t2 -1.0
 x196_v7_t2 slots_t2 -1.0
 x196_v7_t2 window_x196 1.0
 x196_v7_t2 bottleneck_x196 0.5595633986486682
 x197_v7_t2 obj 0.08017121160961836
 x197_v7_t2 one_v7 1.0
 x197_v7_t2 teammax_t2 1.0
 x197_v7_t2 teammin_t2 -1.0
 x197_v7_t2 slots_t2 -1.0
 x197_v7_t2 window_x197 1.0
 x197_v7_t2 bottleneck_x197 0.5444660486730715
 x198_v7_t2 obj 0.0811205609446719
 x198_v7_t2 one_v7 1.0
 x198_v7_t2 teammax_t2 1.0
 x198_v7_t2 teammin_t2 -1.0
 x198_v7_t2 slots_t2 -1.0
 x198_v7_t2 window_x198 1.0
 x198_v7_t2 bottleneck_x198 0.5368224344143495
 x199_v7_t2 obj 0.08207920481622291
 x199_v7_t2 one_v7 1.0
 x199_v7_t2 teammax_t2 1.0
 x199_v7_t2 teammin_t2 -1.0
 x199_v7_t2 slots_t2 -1.0
 x199_v7_t2 window_x199 1.0
 x199_v7_t2 bottleneck_x199 0.5404824448974764
 x200_v7_t2 obj 0.08363006491509428
 x200_v7_t2 one_v7 1.0
 x200_v7_t2 teammax_t2 1.0
 x200_v7_t2 teammin_t2 -1.0
 x200_v7_t2 slots_t2 -1.0
 x200_v7_t2 window_x200 1.0
 x200_v7_t2 bottleneck_x200 0.5476733172840907
 x201_v7_t2 obj 0.08684814897653148
 x201_v7_t2 one_v7 1.0
 x201_v7_t2 teammax_t2 1.0
 x201_v7_t2 teammin_t2 -1.0
 x201_v7_t2 slots_t2 -1.0
 x201_v7_t2 window_x201 1.0
 x201_v7_t2 bottleneck_x201 0.5609161587002294
 x202_v7_t2 obj 0.09771534059974239
 x202_v7_t2 one_v7 1.0
 x202_v7_t2 teammax_t2 1.0
 x202_v7_t2 teammin_t2 -1.0
 x202_v7_t2 slots_t2 -1.0
 x202_v7_t2 window_x202 1.0
 x202_v7_t2 bottleneck_x202 0.5892029269483775
 x203_v7_t2 obj 0.08115092177303525
 x203_v7_t2 one_v7 1.0
 x203_v7_t2 teammax_t2 1.0
 x203_v7_t2 teammin_t2 -1.0
 x203_v7_t2 slots_t2 -1.0
 x203_v7_t2 window_x203 1.0
 x203_v7_t2 bottleneck_x203 0.5895602411324022
 x204_v8_t2 obj 0.14068156892776107
 x204_v8_t2 one_v8 1.0
 x204_v8_t2 teammax_t2 1.0
 x204_v8_t2 teammin_t2 -1.0
 x204_v8_t2 slots_t2 -1.0
 x204_v8_t2 window_x204 1.0
 x204_v8_t2 bottleneck_x204 0.7836332942488471
 x205_v8_t2 obj 0.3903229592562827
 x205_v8_t2 one_v8 1.0
 x205_v8_t2 teammax_t2 1.0
 x205_v8_t2 teammin_t2 -1.0
 x205_v8_t2 slots_t2 -1.0
 x205_v8_t2 window_x205 1.0
 x205_v8_t2 bottleneck_x205 0.6708563475206216
 x206_v8_t2 obj 0.1382809401156425
 x206_v8_t2 one_v8 1.0
 x206_v8_t2 teammax_t2 1.0
 x206_v8_t2 teammin_t2 -1.0
 x206_v8_t2 slots_t2 -1.0
 x206_v8_t2 window_x206 1.0
 x206_v8_t2 bottleneck_x206 0.7839385181663141
 x207_v8_t2 obj 0.14303254693987574
 x207_v8_t2 one_v8 1.0
 x207_v8_t2 teammax_t2 1.0
 x207_v8_t2 teammin_t2 -1.0
 x207_v8_t2 slots_t2 -1.0
 x207_v8_t2 window_x207 1.0
 x207_v8_t2 bottleneck_x207 0.7833527956422338
 x208_v8_t2 obj 0.14054812430293695
 x208_v8_t2 one_v8 1.0
 x208_v8_t2 teammax_t2 1.0
 x208_v8_t2 teammin_t2 -1.0
 x208_v8_t2 slots_t2 -1.0
 x208_v8_t2 window_x208 1.0
 x208_v8_t2 bottleneck_x208 0.783648617314255
 x209_v8_t2 obj 0.1419768456171006
 x209_v8_t2 one_v8 1.0
 x209_v8_t2 teammax_t2 1.0
 x209_v8_t2 teammin_t2 -1.0
 x209_v8_t2 slots_t2 -1.0
 x209_v8_t2 window_x209 1.0
 x209_v8_t2 bottleneck_x209 0.7834764508056372
 x210_v8_t2 obj 0.6341862550186479
 x210_v8_t2 one_v8 1.0
 x210_v8_t2 teammax_t2 1.0
 x210_v8_t2 teammin_t2 -1.0
 x210_v8_t2 slots_t2 -1.0
 x210_v8_t2 window_x210 1.0
 x210_v8_t2 bottleneck_x210 0.6644814502621158
 x211_v8_t2 obj 0.14326289309760254
 x211_v8_t2 one_v8 1.0
 x211_v8_t2 teammax_t2 1.0
 x211_v8_t2 teammin_t2 -1.0
 x211_v8_t2 slots_t2 -1.0
 x211_v8_t2 window_x211 1.0
 x211_v8_t2 bottleneck_x211 0.7833279878447896
 x212_v8_t2 obj 0.14253642368062783
 x212_v8_t2 one_v8 1.0
 x212_v8_t2 teammax_t2 1.0
 x212_v8_t2 teammin_t2 -1.0
 x212_v8_t2 slots_t2 -1.0
 x212_v8_t2 window_x212 1.0
 x212_v8_t2 bottleneck_x212 0.7834135359320269
 x213_v0_t3 obj 0.06482154979460028
 x213_v0_t3 one_v0 1.0
 x213_v0_t3 teammax_t3 1.0
 x213_v0_t3 teammin_t3 -1.0
 x213_v0_t3 slots_t3 -1.0
 x213_v0_t3 window_x213 1.0
 x213_v0_t3 bottleneck_x213 0.4241851810424447
 x214_v0_t3 obj 0.06687920975896648
 x214_v0_t3 one_v0 1.0
 x214_v0_t3 teammax_t3 1.0
 x214_v0_t3 teammin_t3 -1.0
 x214_v0_t3 slots_t3 -1.0
 x214_v0_t3 window_x214 1.0
 x214_v0_t3 bottleneck_x214 0.3735500337151323
 x215_v0_t3 obj 0.06510916992354975
 x215_v0_t3 one_v0 1.0
 x215_v0_t3 teammax_t3 1.0
 x215_v0_t3 teammin_t3 -1.0
 x215_v0_t3 slots_t3 -1.0
 x215_v0_t3 window_x215 1.0
 x215_v0_t3 bottleneck_x215 0.4353163761938923
 x216_v0_t3 obj 0.0649607339458218
 x216_v0_t3 one_v0 1.0
 x216_v0_t3 teammax_t3 1.0
 x216_v0_t3 teammin_t3 -1.0
 x216_v0_t3 slots_t3 -1.0
 x216_v0_t3 window_x216 1.0
 x216_v0_t3 bottleneck_x216 0.42724510156944423
 x217_v0_t3 obj 0.06487585187602254
 x217_v0_t3 one_v0 1.0
 x217_v0_t3 teammax_t3 1.0
 x217_v0_t3 teammin_t3 -1.0
 x217_v0_t3 slots_t3 -1.0
 x217_v0_t3 window_x217 1.0
 x217_v0_t3 bottleneck_x217 0.42429505553060937
 x218_v0_t3 obj 0.06487150507877155
 x218_v0_t3 one_v0 1.0
 x218_v0_t3 teammax_t3 1.0
 x218_v0_t3 teammin_t3 -1.0
 x218_v0_t3 slots_t3 -1.0
 x218_v0_t3 window_x218 1.0
 x218_v0_t3 bottleneck_x218 0.43124763255129545
 x219_v0_t3 obj 0.06495793049814
 x219_v0_t3 one_v0 1.0
 x219_v0_t3 teammax_t3 1.0
 x219_v0_t3 teammin_t3 -1.0
 x219_v0_t3 slots_t3 -1.0
 x219_v0_t3 window_x219 1.0
 x219_v0_t3 bottleneck_x219 0.43980496417141884
 x220_v0_t3 obj 0.06511352726308825
 x220_v0_t3 one_v0 1.0
 x220_v0_t3 teammax_t3 1.0
 x220_v0_t3 teammin_t3 -1.0
 x220_v0_t3 slots_t3 -1.0
 x220_v0_t3 window_x220 1.0
 x220_v0_t3 bottleneck_x220 0.45385338465900793
 x221_v1_t3 obj 0.17917133532014784
 x221_v1_t3 one_v1 1.0
 x221_v1_t3 teammax_t3 1.0
 x221_v1_t3 teammin_t3 -1.0
 x221_v1_t3 slots_t3 -1.0
 x221_v1_t3 window_x221 1.0
 x221_v1_t3 bottleneck_x221 0.6710536442791465
 x222_v1_t3 obj 0.20201705211470525
 x222_v1_t3 one_v1 1.0
 x222_v1_t3 teammax_t3 1.0
 x222_v1_t3 teammin_t3 -1.0
 x222_v1_t3 slots_t3 -1.0
 x222_v1_t3 window_x222 1.0
 x222_v1_t3 bottleneck_x222 0.6571318039640115
 x223_v1_t3 obj 0.18861607786548137
 x223_v1_t3 one_v1 1.0
 x223_v1_t3 teammax_t3 1.0
 x223_v1_t3 teammin_t3 -1.0
 x223_v1_t3 slots_t3 -1.0
 x223_v1_t3 window_x223 1.0
 x223_v1_t3 bottleneck_x223 0.6825021203947667
 x224_v1_t3 obj 0.18357410419700504
 x224_v1_t3 one_v1 1.0
 x224_v1_t3 teammax_t3 1.0
 x224_v1_t3 teammin_t3 -1.0
 x224_v1_t3 slots_t3 -1.0
 x224_v1_t3 window_x224 1.0
 x224_v1_t3 bottleneck_x224 0.6797062244085409
 x225_v1_t3 obj 0.19836876116335406
 x225_v1_t3 one_v1 1.0
 x225_v1_t3 teammax_t3 1.0
 x225_v1_t3 teammin_t3 -1.0
 x225_v1_t3 slots_t3 -1.0
 x225_v1_t3 window_x225 1.0
 x225_v1_t3 bottleneck_x225 0.6921919539219182
 x226_v1_t3 obj 0.21679747617062722
 x226_v1_t3 one_v1 1.0
 x226_v1_t3 teammax_t3 1.0
 x226_v1_t3 teammin_t3 -1.0
 x226_v1_t3 slots_t3 -1.0
 x226_v1_t3 window_x226 1.0
 x226_v1_t3 bottleneck_x226 0.7270784799563467
 x227_v2_t3 obj 0.07061300926539504
 x227_v2_t3 one_v2 1.0
 x227_v2_t3 teammax_t3 1.0
 x227_v2_t3 teammin_t3 -1.0
 x227_v2_t3 slots_t3 -1.0
 x227_v2_t3 window_x227 1.0
 x227_v2_t3 bottleneck_x227 0.41466846026384474
 x228_v2_t3 obj 0.18195159106353287
 x228_v2_t3 one_v2 1.0
 x228_v2_t3 teammax_t3 1.0
 x228_v2_t3 teammin_t3 -1.0
 x228_v2_t3 slots_t3 -1.0
 x228_v2_t3 window_x228 1.0
 x228_v2_t3 bottleneck_x228 0.297111386661109
 x229_v2_t3 obj 0.07403211214770125
 x229_v2_t3 one_v2 1.0
 x229_v2_t3 teammax_t3 1.0
 x229_v2_t3 teammin_t3 -1.0
 x229_v2_t3 slots_t3 -1.0
 x229_v2_t3 window_x229 1.0
 x229_v2_t3 bottleneck_x229 0.4108364258283896
 x230_v2_t3 obj 0.08238757226029067
 x230_v2_t3 one_v2 1.0
 x230_v2_t3 teammax_t3 1.0
 x230_v2_t3 teammin_t3 -1.0
 x230_v2_t3 slots_t3 -1.0
 x230_v2_t3 window_x230 1.0
 x230_v2_t3 bottleneck_x230 0.4097815723076779
 x231_v2_t3 obj 0.11070802553032467
 x231_v2_t3 one_v2 1.0
 x231_v2_t3 teammax_t3 1.0
 x231_v2_t3 teammin_t3 -1.0
 x231_v2_t3 slots_t3 -1.0
 x231_v2_t3 window_x231 1.0
 x231_v2_t3 bottleneck_x231 0.41231722908372936
 x232_v2_t3 obj 0.0681284121879923
 x232_v2_t3 one_v2 1.0
 x232_v2_t3 teammax_t3 1.0
 x232_v2_t3 teammin_t3 -1.0
 x232_v2_t3 slots_t3 -1.0
 x232_v2_t3 window_x232 1.0
 x232_v2_t3 bottleneck_x232 0.4567756112221143
 x233_v2_t3 obj 0.06802709553030169
 x233_v2_t3 one_v2 1.0
 x233_v2_t3 teammax_t3 1.0
 x233_v2_t3 teammin_t3 -1.0
 x233_v2_t3 slots_t3 -1.0
 x233_v2_t3 window_x233 1.0
 x233_v2_t3 bottleneck_x233 0.4376869014707489
 x234_v2_t3 obj 0.06845331690454785
 x234_v2_t3 one_v2 1.0
 x234_v2_t3 teammax_t3 1.0
 x234_v2_t3 teammin_t3 -1.0
 x234_v2_t3 slots_t3 -1.0
 x234_v2_t3 window_x234 1.0
 x234_v2_t3 bottleneck_x234 0.42729885428190306
 x235_v3_t3 obj 0.09139193752031541
 x235_v3_t3 one_v3 1.0
 x235_v3_t3 teammax_t3 1.0
 x235_v3_t3 teammin_t3 -1.0
 x235_v3_t3 slots_t3 -1.0
 x235_v3_t3 window_x235 1.0
 x235_v3_t3 bottleneck_x235 0.48429991614246853
 x236_v3_t3 obj 0.24703731356631792
 x236_v3_t3 one_v3 1.0
 x236_v3_t3 teammax_t3 1.0
 x236_v3_t3 teammin_t3 -1.0
 x236_v3_t3 slots_t3 -1.0
 x236_v3_t3 window_x236 1.0
 x236_v3_t3 bottleneck_x236 0.31842039277327505
 x237_v3_t3 obj 0.10493083458308418
 x237_v3_t3 one_v3 1.0
 x237_v3_t3 teammax_t3 1.0
 x237_v3_t3 teammin_t3 -1.0
 x237_v3_t3 slots_t3 -1.0
 x237_v3_t3 window_x237 1.0
 x237_v3_t3 bottleneck_x237 0.47635070066324503
 x238_v3_t3 obj 0.21271980637654886
 x238_v3_t3 one_v3 1.0
 x238_v3_t3 teammax_t3 1.0
 x238_v3_t3 teammin_t3 -1.0
 x238_v3_t3 slots_t3 -1.0
 x238_v3_t3 window_x238 1.0
 x238_v3_t3 bottleneck_x238 0.4762070305548325
 x239_v3_t3 obj 0.09236072955802345
 x239_v3_t3 one_v3 1.0
 x239_v3_t3 teammax_t3 1.0
 x239_v3_t3 teammin_t3 -1.0
 x239_v3_t3 slots_t3 -1.0
 x239_v3_t3 window_x239 1.0
 x239_v3_t3 bottleneck_x239 0.515540792576923
 x240_v3_t3 obj 0.08936227014556117
 x240_v3_t3 one_v3 1.0
 x240_v3_t3 teammax_t3 1.0
 x240_v3_t3 teammin_t3 -1.0
 x240_v3_t3 slots_t3 -1.0
 x240_v3_t3 window_x240 1.0
 x240_v3_t3 bottleneck_x240 0.5023019179294035
 x241_v3_t3 obj 0.08906541830169067
 x241_v3_t3 one_v3 1.0
 x241_v3_t3 teammax_t3 1.0
 x241_v3_t3 teammin_t3 -1.0
 x241_v3_t3 slots_t3 -1.0
 x241_v3_t3 window_x241 1.0
 x241_v3_t3 bottleneck_x241 0.4934830990263503
 x242_v4_t3 obj 0.5241702478493244
 x242_v4_t3 one_v4 1.0
 x242_v4_t3 teammax_t3 1.0
 x242_v4_t3 teammin_t3 -1.0
 x242_v4_t3 slots_t3 -1.0
 x242_v4_t3 window_x242 1.0
 x242_v4_t3 bottleneck_x242 0.6382472279746567
 x243_v4_t3 obj 0.5735393593550882
 x243_v4_t3 one_v4 1.0
 x243_v4_t3 teammax_t3 1.0
 x243_v4_t3 teammin_t3 -1.0
 x243_v4_t3 slots_t3 -1.0
 x243_v4_t3 window_x243 1.0
 x243_v4_t3 bottleneck_x243 0.6375891766388233
 x244_v4_t3 obj 0.849404450398927
 x244_v4_t3 one_v4 1.0
 x244_v4_t3 teammax_t3 1.0
 x244_v4_t3 teammin_t3 -1.0
 x244_v4_t3 slots_t3 -1.0
 x244_v4_t3 window_x244 1.0
 x244_v4_t3 bottleneck_x244 0.6416942492768313
 x245_v4_t3 obj 0.5291966524644385
 x245_v4_t3 one_v4 1.0
 x245_v4_t3 teammax_t3 1.0
 x245_v4_t3 teammin_t3 -1.0
 x245_v4_t3 slots_t3 -1.0
 x245_v4_t3 window_x245 1.0
 x245_v4_t3 bottleneck_x245 0.6383980815229858
 x246_v4_t3 obj 0.6144981066150396
 x246_v4_t3 one_v4 1.0
 x246_v4_t3 teammax_t3 1.0
 x246_v4_t3 teammin_t3 -1.0
 x246_v4_t3 slots_t3 -1.0
 x246_v4_t3 window_x246 1.0
 x246_v4_t3 bottleneck_x246 0.6401767153270621
 x247_v4_t3 obj 0.5167183701381544
 x247_v4_t3 one_v4 1.0
 x247_v4_t3 teammax_t3 1.0
 x247_v4_t3 teammin_t3 -1.0
 x247_v4_t3 slots_t3 -1.0
 x247_v4_t3 window_x247 1.0
 x247_v4_t3 bottleneck_x247 0.6380157546840545
 x248_v4_t3 obj 0.8497132182069183
 x248_v4_t3 one_v4 1.0
 x248_v4_t3 teammax_t3 1.0
 x248_v4_t3 teammin_t3 -1.0
 x248_v4_t3 slots_t3 -1.0
 x248_v4_t3 window_x248 1.0
 x248_v4_t3 bottleneck_x248 0.6418434968233866
 x249_v5_t3 obj 0.1763031937542165
 x249_v5_t3 one_v5 1.0
 x249_v5_t3 teammax_t3 1.0
 x249_v5_t3 teammin_t3 -1.0
 x249_v5_t3 slots_t3 -1.0
 x249_v5_t3 window_x249 1.0
 x249_v5_t3 bottleneck_x249 0.537192450849209
 x250_v5_t3 obj 0.21297477131956855
 x250_v5_t3 one_v5 1.0
 x250_v5_t3 teammax_t3 1.0
 x250_v5_t3 teammin_t3 -1.0
 x250_v5_t3 slots_t3 -1.0
 x250_v5_t3 window_x250 1.0
 x250_v5_t3 bottleneck_x250 0.5175718220553688
 x251_v5_t3 obj 0.1926441812873336
 x251_v5_t3 one_v5 1.0
 x251_v5_t3 teammax_t3 1.0
 x251_v5_t3 teammin_t3 -1.0
 x251_v5_t3 slots_t3 -1.0
 x251_v5_t3 window_x251 1.0
 x251_v5_t3 bottleneck_x251 0.5311551032872983
 x252_v5_t3 obj 0.23422740396850902
 x252_v5_t3 one_v5 1.0
 x252_v5_t3 teammax_t3 1.0
 x252_v5_t3 teammin_t3 -1.0
 x252_v5_t3 slots_t3 -1.0
 x252_v5_t3 window_x252 1.0
 x252_v5_t3 bottleneck_x252 0.528144468409757
 x253_v5_t3 obj 0.1833832411528231
 x253_v5_t3 one_v5 1.0
 x253_v5_t3 teammax_t3 1.0
 x253_v5_t3 teammin_t3 -1.0
 x253_v5_t3 slots_t3 -1.0
 x253_v5_t3 window_x253 1.0
 x253_v5_t3 bottleneck_x253 0.5509988344437543
 x254_v6_t3 obj 0.1195550431961358
 x254_v6_t3 one_v6 1.0
 x254_v6_t3 teammax_t3 1.0
 x254_v6_t3 teammin_t3 -1.0
 x254_v6_t3 slots_t3 -1.0
 x254_v6_t3 window_x254 1.0
 x254_v6_t3 bottleneck_x254 0.6177358458298396
 x255_v6_t3 obj 0.1382838241168115
 x255_v6_t3 one_v6 1.0
 x255_v6_t3 teammax_t3 1.0
 x255_v6_t3 teammin_t3 -1.0
 x255_v6_t3 slots_t3 -1.0
 x255_v6_t3 window_x255 1.0
 x255_v6_t3 bottleneck_x255 0.6036766711390705
 x256_v6_t3 obj 0.13631331064284422
 x256_v6_t3 one_v6 1.0
 x256_v6_t3 teammax_t3 1.0
 x256_v6_t3 teammin_t3 -1.0
 x256_v6_t3 slots_t3 -1.0
 x256_v6_t3 window_x256 1.0
 x256_v6_t3 bottleneck_x256 0.6445641400049237
 x257_v6_t3 obj 0.12555172353103383
 x257_v6_t3 one_v6 1.0
 x257_v6_t3 teammax_t3 1.0
 x257_v6_t3 teammin_t3 -1.0
 x257_v6_t3 slots_t3 -1.0
 x257_v6_t3 window_x257 1.0
 x257_v6_t3 bottleneck_x257 0.6282759828471437
 x258_v6_t3 obj 0.12114814649095275
 x258_v6_t3 one_v6 1.0
 x258_v6_t3 teammax_t3 1.0
 x258_v6_t3 teammin_t3 -1.0
 x258_v6_t3 slots_t3 -1.0
 x258_v6_t3 window_x258 1.0
 x258_v6_t3 bottleneck_x258 0.6198506698679862
 x259_v6_t3 obj 0.12708336960424696
 x259_v6_t3 one_v6 1.0
 x259_v6_t3 teammax_t3 1.0
 x259_v6_t3 teammin_t3 -1.0
 x259_v6_t3 slots_t3 -1.0
 x259_v6_t3 window_x259 1.0
 x259_v6_t3 bottleneck_x259 0.6384507789812494
 x260_v6_t3 obj 0.15476961522061208
 x260_v6_t3 one_v6 1.0
 x260_v6_t3 teammax_t3 1.0
 x260_v6_t3 teammin_t3 -1.0
 x260_v6_t3 slots_t3 -1.0
 x260_v6_t3 window_x260 1.0
 x260_v6_t3 bottleneck_x260 0.6721608427341369
 x261_v7_t3 obj 0.07610542902416406
 x261_v7_t3 one_v7 1.0
 x261_v7_t3 teammax_t3 1.0
 x261_v7_t3 teammin_t3 -1.0
 x261_v7_t3 slots_t3 -1.0
 x261_v7_t3 window_x261 1.0
 x261_v7_t3 bottleneck_x261 0.4698988945627031
 x262_v7_t3 obj 0.18186839742957633
 x262_v7_t3 one_v7 1.0
 x262_v7_t3 teammax_t3 1.0
 x262_v7_t3 teammin_t3 -1.0
 x262_v7_t3 slots_t3 -1.0
 x262_v7_t3 window_x262 1.0
 x262_v7_t3 bottleneck_x262 0.383709634492818
 x263_v7_t3 obj 0.07613034706472245
 x263_v7_t3 one_v7 1.0
 x263_v7_t3 teammax_t3 1.0
 x263_v7_t3 teammin_t3 -1.0
 x263_v7_t3 slots_t3 -1.0
 x263_v7_t3 window_x263 1.0
 x263_v7_t3 bottleneck_x263 0.4930128403650618
 x264_v7_t3 obj 0.07589655634925781
 x264_v7_t3 one_v7 1.0
 x264_v7_t3 teammax_t3 1.0
 x264_v7_t3 teammin_t3 -1.0
 x264_v7_t3 slots_t3 -1.0
 x264_v7_t3 window_x264 1.0
 x264_v7_t3 bottleneck_x264 0.47787529901898507
 x265_v7_t3 obj 0.0768272948602761
 x265_v7_t3 one_v7 1.0
 x265_v7_t3 teammax_t3 1.0
 x265_v7_t3 teammin_t3 -1.0
 x265_v7_t3 slots_t3 -1.0
 x265_v7_t3 window_x265 1.0
 x265_v7_t3 bottleneck_x265 0.4702005674546244
 x266_v7_t3 obj 0.07779968766805138
 x266_v7_t3 one_v7 1.0
 x266_v7_t3 teammax_t3 1.0
 x266_v7_t3 teammin_t3 -1.0
 x266_v7_t3 slots_t3 -1.0
 x266_v7_t3 window_x266 1.0
 x266_v7_t3 bottleneck_x266 0.47386461099238686
 x267_v7_t3 obj 0.07943576366466279
 x267_v7_t3 one_v7 1.0
 x267_v7_t3 teammax_t3 1.0
 x267_v7_t3 teammin_t3 -1.0
 x267_v7_t3 slots_t3 -1.0
 x267_v7_t3 window_x267 1.0
 x267_v7_t3 bottleneck_x267 0.4810736766481217
 x268_v7_t3 obj 0.08259657536219066
 x268_v7_t3 one_v7 1.0
 x268_v7_t3 teammax_t3 1.0
 x268_v7_t3 teammin_t3 -1.0
 x268_v7_t3 slots_t3 -1.0
 x268_v7_t3 window_x268 1.0
 x268_v7_t3 bottleneck_x268 0.49434488871688587
 x269_v7_t3 obj 0.09356160814762873
 x269_v7_t3 one_v7 1.0
 x269_v7_t3 teammax_t3 1.0
 x269_v7_t3 teammin_t3 -1.0
 x269_v7_t3 slots_t3 -1.0
 x269_v7_t3 window_x269 1.0
 x269_v7_t3 bottleneck_x269 0.5226932174715446
 x270_v7_t3 obj 0.07683422011983831
 x270_v7_t3 one_v7 1.0
 x270_v7_t3 teammax_t3 1.0
 x270_v7_t3 teammin_t3 -1.0
 x270_v7_t3 slots_t3 -1.0
 x270_v7_t3 window_x270 1.0
 x270_v7_t3 bottleneck_x270 0.5231189110428217
 x271_v8_t3 obj 0.12953020032555407
 x271_v8_t3 one_v8 1.0
 x271_v8_t3 teammax_t3 1.0
 x271_v8_t3 teammin_t3 -1.0
 x271_v8_t3 slots_t3 -1.0
 x271_v8_t3 window_x271 1.0
 x271_v8_t3 bottleneck_x271 0.678154714334726
 x272_v8_t3 obj 0.3028067237447065
 x272_v8_t3 one_v8 1.0
 x272_v8_t3 teammax_t3 1.0
 x272_v8_t3 teammin_t3 -1.0
 x272_v8_t3 slots_t3 -1.0
 x272_v8_t3 window_x272 1.0
 x272_v8_t3 bottleneck_x272 0.5585205578658423
 x273_v8_t3 obj 0.12742465561861968
 x273_v8_t3 one_v8 1.0
 x273_v8_t3 teammax_t3 1.0
 x273_v8_t3 teammin_t3 -1.0
 x273_v8_t3 slots_t3 -1.0
 x273_v8_t3 window_x273 1.0
 x273_v8_t3 bottleneck_x273 0.6784484990860369
 x274_v8_t3 obj 0.1272186635789153
 x274_v8_t3 one_v8 1.0
 x274_v8_t3 teammax_t3 1.0
 x274_v8_t3 teammin_t3 -1.0
 x274_v8_t3 slots_t3 -1.0
 x274_v8_t3 window_x274 1.0
 x274_v8_t3 bottleneck_x274 0.6784769451080381
 x275_v8_t3 obj 0.129504751795074
 x275_v8_t3 one_v8 1.0
 x275_v8_t3 teammax_t3 1.0
 x275_v8_t3 teammin_t3 -1.0
 x275_v8_t3 slots_t3 -1.0
 x275_v8_t3 window_x275 1.0
 x275_v8_t3 bottleneck_x275 0.6781566317396694
 x276_v8_t3 obj 0.130679879034273
 x276_v8_t3 one_v8 1.0
 x276_v8_t3 teammax_t3 1.0
 x276_v8_t3 teammin_t3 -1.0
 x276_v8_t3 slots_t3 -1.0
 x276_v8_t3 window_x276 1.0
 x276_v8_t3 bottleneck_x276 0.6779977355776396
 x277_v8_t3 obj 0.9949106290376838
 x277_v8_t3 one_v8 1.0
 x277_v8_t3 teammax_t3 1.0
 x277_v8_t3 teammin_t3 -1.0
 x277_v8_t3 slots_t3 -1.0
 x277_v8_t3 window_x277 1.0
 x277_v8_t3 bottleneck_x277 0.539793594176948
 x278_v8_t3 obj 0.1266411180024928
 x278_v8_t3 one_v8 1.0
 x278_v8_t3 teammax_t3 1.0
 x278_v8_t3 teammin_t3 -1.0
 x278_v8_t3 slots_t3 -1.0
 x278_v8_t3 window_x278 1.0
 x278_v8_t3 bottleneck_x278 0.6785721440310288
 x279_v8_t3 obj 0.12659122269270712
 x279_v8_t3 one_v8 1.0
 x279_v8_t3 teammax_t3 1.0
 x279_v8_t3 teammin_t3 -1.0
 x279_v8_t3 slots_t3 -1.0
 x279_v8_t3 window_x279 1.0
 x279_v8_t3 bottleneck_x279 0.6785791046899536
 x280_v0_t0 obj 0.10933275889502075
 x280_v0_t0 one_v0 1.0
 x280_v0_t0 teammax_t0 1.0
 x280_v0_t0 teammin_t0 -1.0
 x280_v0_t0 slots_t0 -1.0
 x280_v0_t0 window_x280 1.0
 x280_v0_t0 bottleneck_x280 0.5630107135199273
 x281_v0_t0 obj 0.109579610887917
 x281_v0_t0 one_v0 1.0
 x281_v0_t0 teammax_t0 1.0
 x281_v0_t0 teammin_t0 -1.0
 x281_v0_t0 slots_t0 -1.0
 x281_v0_t0 window_x281 1.0
 x281_v0_t0 bottleneck_x281 0.5816527301602212
 x282_v0_t0 obj 0.09205978804653644
 x282_v0_t0 one_v0 1.0
 x282_v0_t0 teammax_t0 1.0
 x282_v0_t0 teammin_t0 -1.0
 x282_v0_t0 slots_t0 -1.0
 x282_v0_t0 window_x282 1.0
 x282_v0_t0 bottleneck_x282 0.6196846430611475
 x283_v0_t0 obj 0.10946374688702724
 x283_v0_t0 one_v0 1.0
 x283_v0_t0 teammax_t0 1.0
 x283_v0_t0 teammin_t0 -1.0
 x283_v0_t0 slots_t0 -1.0
 x283_v0_t0 window_x283 1.0
 x283_v0_t0 bottleneck_x283 0.6134719343422083
 x284_v0_t0 obj 0.09202196117292478
 x284_v0_t0 one_v0 1.0
 x284_v0_t0 teammax_t0 1.0
 x284_v0_t0 teammin_t0 -1.0
 x284_v0_t0 slots_t0 -1.0
 x284_v0_t0 window_x284 1.0
 x284_v0_t0 bottleneck_x284 0.6216275695679284
 x285_v1_t0 obj 0.1743878879721508
 x285_v1_t0 one_v1 1.0
 x285_v1_t0 teammax_t0 1.0
 x285_v1_t0 teammin_t0 -1.0
 x285_v1_t0 slots_t0 -1.0
 x285_v1_t0 window_x285 1.0
 x285_v1_t0 bottleneck_x285 0.6753136560207093
 x286_v1_t0 obj 0.17759810433563186
 x286_v1_t0 one_v1 1.0
 x286_v1_t0 teammax_t0 1.0
 x286_v1_t0 teammin_t0 -1.0
 x286_v1_t0 slots_t0 -1.0
 x286_v1_t0 window_x286 1.0
 x286_v1_t0 bottleneck_x286 0.6874811834532455
 x287_v1_t0 obj 0.17481341378847656
 x287_v1_t0 one_v1 1.0
 x287_v1_t0 teammax_t0 1.0
 x287_v1_t0 teammin_t0 -1.0
 x287_v1_t0 slots_t0 -1.0
 x287_v1_t0 window_x287 1.0
 x287_v1_t0 bottleneck_x287 0.7098915901115775
 x288_v1_t0 obj 0.17527861734413722
 x288_v1_t0 one_v1 1.0
 x288_v1_t0 teammax_t0 1.0
 x288_v1_t0 teammin_t0 -1.0
 x288_v1_t0 slots_t0 -1.0
 x288_v1_t0 window_x288 1.0
 x288_v1_t0 bottleneck_x288 0.719646804486723
 x289_v1_t0 obj 0.265503233992065
 x289_v1_t0 one_v1 1.0
 x289_v1_t0 teammax_t0 1.0
 x289_v1_t0 teammin_t0 -1.0
 x289_v1_t0 slots_t0 -1.0
 x289_v1_t0 window_x289 1.0
 x289_v1_t0 bottleneck_x289 0.7518426408839821
 x290_v2_t0 obj 0.1505075305087665
 x290_v2_t0 one_v2 1.0
 x290_v2_t0 teammax_t0 1.0
 x290_v2_t0 teammin_t0 -1.0
 x290_v2_t0 slots_t0 -1.0
 x290_v2_t0 window_x290 1.0
 x290_v2_t0 bottleneck_x290 0.45259865843908126
 x291_v2_t0 obj 0.16992547613519873
 x291_v2_t0 one_v2 1.0
 x291_v2_t0 teammax_t0 1.0
 x291_v2_t0 teammin_t0 -1.0
 x291_v2_t0 slots_t0 -1.0
 x291_v2_t0 window_x291 1.0
 x291_v2_t0 bottleneck_x291 0.44949076241594244
 x292_v2_t0 obj 0.16905367676616898
 x292_v2_t0 one_v2 1.0
 x292_v2_t0 teammax_t0 1.0
 x292_v2_t0 teammin_t0 -1.0
 x292_v2_t0 slots_t0 -1.0
 x292_v2_t0 window_x292 1.0
 x292_v2_t0 bottleneck_x292 0.4519601695549696
 x293_v2_t0 obj 0.15074904516127574
 x293_v2_t0 one_v2 1.0
 x293_v2_t0 teammax_t0 1.0
 x293_v2_t0 teammin_t0 -1.0
 x293_v2_t0 slots_t0 -1.0
 x293_v2_t0 window_x293 1.0
 x293_v2_t0 bottleneck_x293 0.47061405267129836
 x294_v2_t0 obj 0.17016699078770797
 x294_v2_t0 one_v2 1.0
 x294_v2_t0 teammax_t0 1.0
 x294_v2_t0 teammin_t0 -1.0
 x294_v2_t0 slots_t0 -1.0
 x294_v2_t0 window_x294 1.0
 x294_v2_t0 bottleneck_x294 0.46750615664815953
 x295_v3_t0 obj 0.16017244753081208
 x295_v3_t0 one_v3 1.0
 x295_v3_t0 teammax_t0 1.0
 x295_v3_t0 teammin_t0 -1.0
 x295_v3_t0 slots_t0 -1.0
 x295_v3_t0 window_x295 1.0
 x295_v3_t0 bottleneck_x295 0.49438377411901696
 x296_v3_t0 obj 0.1613070638867361
 x296_v3_t0 one_v3 1.0
 x296_v3_t0 teammax_t0 1.0
 x296_v3_t0 teammin_t0 -1.0
 x296_v3_t0 slots_t0 -1.0
 x296_v3_t0 window_x296 1.0
 x296_v3_t0 bottleneck_x296 0.494656186661289
 x297_v3_t0 obj 0.18102566766615824
 x297_v3_t0 one_v3 1.0
 x297_v3_t0 teammax_t0 1.0
 x297_v3_t0 teammin_t0 -1.0
 x297_v3_t0 slots_t0 -1.0
 x297_v3_t0 window_x297 1.0
 x297_v3_t0 bottleneck_x297 0.4939325659259624
 x298_v3_t0 obj 0.16042923035100867
 x298_v3_t0 one_v3 1.0
 x298_v3_t0 teammax_t0 1.0
 x298_v3_t0 teammin_t0 -1.0
 x298_v3_t0 slots_t0 -1.0
 x298_v3_t0 window_x298 1.0
 x298_v3_t0 bottleneck_x298 0.5148012209155296
 x299_v3_t0 obj 0.16156384670693266
 x299_v3_t0 one_v3 1.0
 x299_v3_t0 teammax_t0 1.0
 x299_v3_t0 teammin_t0 -1.0
 x299_v3_t0 slots_t0 -1.0
 x299_v3_t0 window_x299 1.0
 x299_v3_t0 bottleneck_x299 0.5150736334578017
 x300_v4_t0 obj 0.9734167301581347
 x300_v4_t0 one_v4 1.0
 x300_v4_t0 teammax_t0 1.0
 x300_v4_t0 teammin_t0 -1.0
 x300_v4_t0 slots_t0 -1.0
 x300_v4_t0 window_x300 1.0
 x300_v4_t0 bottleneck_x300 0.7480120500029303
 x301_v4_t0 obj 0.9738192545789827
 x301_v4_t0 one_v4 1.0
 x301_v4_t0 teammax_t0 1.0
 x301_v4_t0 teammin_t0 -1.0
 x301_v4_t0 slots_t0 -1.0
 x301_v4_t0 window_x301 1.0
 x301_v4_t0 bottleneck_x301 0.7825899840937985
 x302_v4_t0 obj 0.9734167301581347
 x302_v4_t0 one_v4 1.0
 x302_v4_t0 teammax_t0 1.0
 x302_v4_t0 teammin_t0 -1.0
 x302_v4_t0 slots_t0 -1.0
 x302_v4_t0 window_x302 1.0
 x302_v4_t0 bottleneck_x302 0.7480120500029303
 x303_v4_t0 obj 0.9712226208418551
 x303_v4_t0 one_v4 1.0
 x303_v4_t0 teammax_t0 1.0
 x303_v4_t0 teammin_t0 -1.0
 x303_v4_t0 slots_t0 -1.0
 x303_v4_t0 window_x303 1.0
 x303_v4_t0 bottleneck_x303 0.7801776710364077
 x304_v4_t0 obj 0.9734167301581347
 x304_v4_t0 one_v4 1.0
 x304_v4_t0 teammax_t0 1.0
 x304_v4_t0 teammin_t0 -1.0
 x304_v4_t0 slots_t0 -1.0
 x304_v4_t0 window_x304 1.0
 x304_v4_t0 bottleneck_x304 0.7480120500029303
 x305_v5_t0 obj 0.16998087182927304
 x305_v5_t0 one_v5 1.0
 x305_v5_t0 teammax_t0 1.0
 x305_v5_t0 teammin_t0 -1.0
 x305_v5_t0 slots_t0 -1.0
 x305_v5_t0 window_x305 1.0
 x305_v5_t0 bottleneck_x305 0.5516221389788919
 x306_v5_t0 obj 0.19082754483887765
 x306_v5_t0 one_v5 1.0
 x306_v5_t0 teammax_t0 1.0
 x306_v5_t0 teammin_t0 -1.0
 x306_v5_t0 slots_t0 -1.0
 x306_v5_t0 window_x306 1.0
 x306_v5_t0 bottleneck_x306 0.5619068488465364
 x307_v5_t0 obj 0.16924583236574617
 x307_v5_t0 one_v5 1.0
 x307_v5_t0 teammax_t0 1.0
 x307_v5_t0 teammin_t0 -1.0
 x307_v5_t0 slots_t0 -1.0
 x307_v5_t0 window_x307 1.0
 x307_v5_t0 bottleneck_x307 0.5747363051448535
 x308_v5_t0 obj 0.17027873990070108
 x308_v5_t0 one_v5 1.0
 x308_v5_t0 teammax_t0 1.0
 x308_v5_t0 teammin_t0 -1.0
 x308_v5_t0 slots_t0 -1.0
 x308_v5_t0 window_x308 1.0
 x308_v5_t0 bottleneck_x308 0.5751807314364066
 x309_v5_t0 obj 0.16924583236574622
 x309_v5_t0 one_v5 1.0
 x309_v5_t0 teammax_t0 1.0
 x309_v5_t0 teammin_t0 -1.0
 x309_v5_t0 slots_t0 -1.0
 x309_v5_t0 window_x309 1.0
 x309_v5_t0 bottleneck_x309 0.5747363051448535
 x310_v6_t0 obj 0.16388911570034184
 x310_v6_t0 one_v6 1.0
 x310_v6_t0 teammax_t0 1.0
 x310_v6_t0 teammin_t0 -1.0
 x310_v6_t0 slots_t0 -1.0
 x310_v6_t0 window_x310 1.0
 x310_v6_t0 bottleneck_x310 0.7584539545717686
 x311_v6_t0 obj 0.16405659743995846
 x311_v6_t0 one_v6 1.0
 x311_v6_t0 teammax_t0 1.0
 x311_v6_t0 teammin_t0 -1.0
 x311_v6_t0 slots_t0 -1.0
 x311_v6_t0 window_x311 1.0
 x311_v6_t0 bottleneck_x311 0.7595273018640922
 x312_v6_t0 obj 0.1643594337078598
 x312_v6_t0 one_v6 1.0
 x312_v6_t0 teammax_t0 1.0
 x312_v6_t0 teammin_t0 -1.0
 x312_v6_t0 slots_t0 -1.0
 x312_v6_t0 window_x312 1.0
 x312_v6_t0 bottleneck_x312 0.7996814913724191
 x313_v6_t0 obj 0.16452691544747658
 x313_v6_t0 one_v6 1.0
 x313_v6_t0 teammax_t0 1.0
 x313_v6_t0 teammin_t0 -1.0
 x313_v6_t0 slots_t0 -1.0
 x313_v6_t0 window_x313 1.0
 x313_v6_t0 bottleneck_x313 0.8007548386647428
 x314_v6_t0 obj 0.1912963931794236
 x314_v6_t0 one_v6 1.0
 x314_v6_t0 teammax_t0 1.0
 x314_v6_t0 teammin_t0 -1.0
 x314_v6_t0 slots_t0 -1.0
 x314_v6_t0 window_x314 1.0
 x314_v6_t0 bottleneck_x314 0.8275716516276899
 x315_v7_t0 obj 0.12976519915692772
 x315_v7_t0 one_v7 1.0
 x315_v7_t0 teammax_t0 1.0
 x315_v7_t0 teammin_t0 -1.0
 x315_v7_t0 slots_t0 -1.0
 x315_v7_t0 window_x315 1.0
 x315_v7_t0 bottleneck_x315 0.587457271546267
 x316_v7_t0 obj 0.13005345858089043
 x316_v7_t0 one_v7 1.0
 x316_v7_t0 teammax_t0 1.0
 x316_v7_t0 teammin_t0 -1.0
 x316_v7_t0 slots_t0 -1.0
 x316_v7_t0 window_x316 1.0
 x316_v7_t0 bottleneck_x316 0.6102639940317333
 x317_v7_t0 obj 0.12773401003947044
 x317_v7_t0 one_v7 1.0
 x317_v7_t0 teammax_t0 1.0
 x317_v7_t0 teammin_t0 -1.0
 x317_v7_t0 slots_t0 -1.0
 x317_v7_t0 window_x317 1.0
 x317_v7_t0 bottleneck_x317 0.644841466290463
 x318_v7_t0 obj 0.12802226946343315
 x318_v7_t0 one_v7 1.0
 x318_v7_t0 teammax_t0 1.0
 x318_v7_t0 teammin_t0 -1.0
 x318_v7_t0 slots_t0 -1.0
 x318_v7_t0 window_x318 1.0
 x318_v7_t0 bottleneck_x318 0.6676481887759294
 x319_v7_t0 obj 0.19148849807364385
 x319_v7_t0 one_v7 1.0
 x319_v7_t0 teammax_t0 1.0
 x319_v7_t0 teammin_t0 -1.0
 x319_v7_t0 slots_t0 -1.0
 x319_v7_t0 window_x319 1.0
 x319_v7_t0 bottleneck_x319 0.6379338360305532
 x320_v8_t0 obj 0.1951300611564862
 x320_v8_t0 one_v8 1.0
 x320_v8_t0 teammax_t0 1.0
 x320_v8_t0 teammin_t0 -1.0
 x320_v8_t0 slots_t0 -1.0
 x320_v8_t0 window_x320 1.0
 x320_v8_t0 bottleneck_x320 0.8802889776498157
 x321_v8_t0 obj 0.1951300611564862
 x321_v8_t0 one_v8 1.0
 x321_v8_t0 teammax_t0 1.0
 x321_v8_t0 teammin_t0 -1.0
 x321_v8_t0 slots_t0 -1.0
 x321_v8_t0 window_x321 1.0
 x321_v8_t0 bottleneck_x321 0.8802889776498157
 x322_v8_t0 obj 0.19557686326362844
 x322_v8_t0 one_v8 1.0
 x322_v8_t0 teammax_t0 1.0
 x322_v8_t0 teammin_t0 -1.0
 x322_v8_t0 slots_t0 -1.0
 x322_v8_t0 window_x322 1.0
 x322_v8_t0 bottleneck_x322 0.9166251117792027
 x323_v8_t0 obj 0.19557686326362844
 x323_v8_t0 one_v8 1.0
 x323_v8_t0 teammax_t0 1.0
 x323_v8_t0 teammin_t0 -1.0
 x323_v8_t0 slots_t0 -1.0
 x323_v8_t0 window_x323 1.0
 x323_v8_t0 bottleneck_x323 0.9166251117792027
 x324_v8_t0 obj 0.29080117447739623
 x324_v8_t0 one_v8 1.0
 x324_v8_t0 teammax_t0 1.0
 x324_v8_t0 teammin_t0 -1.0
 x324_v8_t0 slots_t0 -1.0
 x324_v8_t0 window_x324 1.0
 x324_v8_t0 bottleneck_x324 0.9607092668281703
 x325_v0_t1 obj 0.07474726848312334
 x325_v0_t1 one_v0 1.0
 x325_v0_t1 teammax_t1 1.0
 x325_v0_t1 teammin_t1 -1.0
 x325_v0_t1 slots_t1 -1.0
 x325_v0_t1 window_x325 1.0
 x325_v0_t1 bottleneck_x325 0.5516273781365545
 x326_v0_t1 obj 0.07458315426512183
 x326_v0_t1 one_v0 1.0
 x326_v0_t1 teammax_t1 1.0
 x326_v0_t1 teammin_t1 -1.0
 x326_v0_t1 slots_t1 -1.0
 x326_v0_t1 window_x326 1.0
 x326_v0_t1 bottleneck_x326 0.5527759582424122
 x327_v0_t1 obj 0.08153840115357953
 x327_v0_t1 one_v0 1.0
 x327_v0_t1 teammax_t1 1.0
 x327_v0_t1 teammin_t1 -1.0
 x327_v0_t1 slots_t1 -1.0
 x327_v0_t1 window_x327 1.0
 x327_v0_t1 bottleneck_x327 0.5751320224773196
 x328_v0_t1 obj 0.08137428693557805
 x328_v0_t1 one_v0 1.0
 x328_v0_t1 teammax_t1 1.0
 x328_v0_t1 teammin_t1 -1.0
 x328_v0_t1 slots_t1 -1.0
 x328_v0_t1 window_x328 1.0
 x328_v0_t1 bottleneck_x328 0.5762806025831774
 x329_v0_t1 obj 0.0853115963082855
 x329_v0_t1 one_v0 1.0
 x329_v0_t1 teammax_t1 1.0
 x329_v0_t1 teammin_t1 -1.0
 x329_v0_t1 slots_t1 -1.0
 x329_v0_t1 window_x329 1.0
 x329_v0_t1 bottleneck_x329 0.5527759582424122
 x330_v1_t1 obj 0.2574071472319022
 x330_v1_t1 one_v1 1.0
 x330_v1_t1 teammax_t1 1.0
 x330_v1_t1 teammin_t1 -1.0
 x330_v1_t1 slots_t1 -1.0
 x330_v1_t1 window_x330 1.0
 x330_v1_t1 bottleneck_x330 0.6256063332286133
 x331_v1_t1 obj 0.28191339505840735
 x331_v1_t1 one_v1 1.0
 x331_v1_t1 teammax_t1 1.0
 x331_v1_t1 teammin_t1 -1.0
 x331_v1_t1 slots_t1 -1.0
 x331_v1_t1 window_x331 1.0
 x331_v1_t1 bottleneck_x331 0.6337420278576462
 x332_v1_t1 obj 0.27590093780154634
 x332_v1_t1 one_v1 1.0
 x332_v1_t1 teammax_t1 1.0
 x332_v1_t1 teammin_t1 -1.0
 x332_v1_t1 slots_t1 -1.0
 x332_v1_t1 window_x332 1.0
 x332_v1_t1 bottleneck_x332 0.6256063332286133
 x333_v1_t1 obj 0.20249020180498037
 x333_v1_t1 one_v1 1.0
 x333_v1_t1 teammax_t1 1.0
 x333_v1_t1 teammin_t1 -1.0
 x333_v1_t1 slots_t1 -1.0
 x333_v1_t1 window_x333 1.0
 x333_v1_t1 bottleneck_x333 0.7768400639292213
 x334_v1_t1 obj 0.20435831348167313
 x334_v1_t1 one_v1 1.0
 x334_v1_t1 teammax_t1 1.0
 x334_v1_t1 teammin_t1 -1.0
 x334_v1_t1 slots_t1 -1.0
 x334_v1_t1 window_x334 1.0
 x334_v1_t1 bottleneck_x334 0.7768400639292213
 x335_v2_t1 obj 0.19762656954808488
 x335_v2_t1 one_v2 1.0
 x335_v2_t1 teammax_t1 1.0
 x335_v2_t1 teammin_t1 -1.0
 x335_v2_t1 slots_t1 -1.0
 x335_v2_t1 window_x335 1.0
 x335_v2_t1 bottleneck_x335 0.4267007255558044
 x336_v2_t1 obj 0.22876800852303894
 x336_v2_t1 one_v2 1.0
 x336_v2_t1 teammax_t1 1.0
 x336_v2_t1 teammin_t1 -1.0
 x336_v2_t1 slots_t1 -1.0
 x336_v2_t1 window_x336 1.0
 x336_v2_t1 bottleneck_x336 0.45314286377503843
 x337_v2_t1 obj 0.21704451517451712
 x337_v2_t1 one_v2 1.0
 x337_v2_t1 teammax_t1 1.0
 x337_v2_t1 teammin_t1 -1.0
 x337_v2_t1 slots_t1 -1.0
 x337_v2_t1 window_x337 1.0
 x337_v2_t1 bottleneck_x337 0.4235928295326655
 x338_v2_t1 obj 0.22860744272056163
 x338_v2_t1 one_v2 1.0
 x338_v2_t1 teammax_t1 1.0
 x338_v2_t1 teammin_t1 -1.0
 x338_v2_t1 slots_t1 -1.0
 x338_v2_t1 window_x338 1.0
 x338_v2_t1 bottleneck_x338 0.4542528361462455
 x339_v2_t1 obj 0.21617271580548733
 x339_v2_t1 one_v2 1.0
 x339_v2_t1 teammax_t1 1.0
 x339_v2_t1 teammin_t1 -1.0
 x339_v2_t1 slots_t1 -1.0
 x339_v2_t1 window_x339 1.0
 x339_v2_t1 bottleneck_x339 0.42606223667169263
 x340_v3_t1 obj 0.21027027639445522
 x340_v3_t1 one_v3 1.0
 x340_v3_t1 teammax_t1 1.0
 x340_v3_t1 teammin_t1 -1.0
 x340_v3_t1 slots_t1 -1.0
 x340_v3_t1 window_x340 1.0
 x340_v3_t1 bottleneck_x340 0.4650327835179698
 x341_v3_t1 obj 0.2114048927503792
 x341_v3_t1 one_v3 1.0
 x341_v3_t1 teammax_t1 1.0
 x341_v3_t1 teammin_t1 -1.0
 x341_v3_t1 slots_t1 -1.0
 x341_v3_t1 window_x341 1.0
 x341_v3_t1 bottleneck_x341 0.4653051960602419
 x342_v3_t1 obj 0.2445150433846694
 x342_v3_t1 one_v3 1.0
 x342_v3_t1 teammax_t1 1.0
 x342_v3_t1 teammin_t1 -1.0
 x342_v3_t1 slots_t1 -1.0
 x342_v3_t1 window_x342 1.0
 x342_v3_t1 bottleneck_x342 0.49527295270870714
 x343_v3_t1 obj 0.24434432687054125
 x343_v3_t1 one_v3 1.0
 x343_v3_t1 teammax_t1 1.0
 x343_v3_t1 teammin_t1 -1.0
 x343_v3_t1 slots_t1 -1.0
 x343_v3_t1 window_x343 1.0
 x343_v3_t1 bottleneck_x343 0.4965309213960752
 x344_v3_t1 obj 0.23112349652980133
 x344_v3_t1 one_v3 1.0
 x344_v3_t1 teammax_t1 1.0
 x344_v3_t1 teammin_t1 -1.0
 x344_v3_t1 slots_t1 -1.0
 x344_v3_t1 window_x344 1.0
 x344_v3_t1 bottleneck_x344 0.46458157532491523
 x345_v4_t1 obj 0.6591934518841815
 x345_v4_t1 one_v4 1.0
 x345_v4_t1 teammax_t1 1.0
 x345_v4_t1 teammin_t1 -1.0
 x345_v4_t1 slots_t1 -1.0
 x345_v4_t1 window_x345 1.0
 x345_v4_t1 bottleneck_x345 0.6963136142728931
 x346_v4_t1 obj 0.6766875780987103
 x346_v4_t1 one_v4 1.0
 x346_v4_t1 teammax_t1 1.0
 x346_v4_t1 teammin_t1 -1.0
 x346_v4_t1 slots_t1 -1.0
 x346_v4_t1 window_x346 1.0
 x346_v4_t1 bottleneck_x346 0.6963136142728931
 x347_v4_t1 obj 1.0
 x347_v4_t1 one_v4 1.0
 x347_v4_t1 teammax_t1 1.0
 x347_v4_t1 teammin_t1 -1.0
 x347_v4_t1 slots_t1 -1.0
 x347_v4_t1 window_x347 1.0
 x347_v4_t1 bottleneck_x347 0.8495384579114423
 x348_v4_t1 obj 0.6591934518841815
 x348_v4_t1 one_v4 1.0
 x348_v4_t1 teammax_t1 1.0
 x348_v4_t1 teammin_t1 -1.0
 x348_v4_t1 slots_t1 -1.0
 x348_v4_t1 window_x348 1.0
 x348_v4_t1 bottleneck_x348 0.6963136142728931
 x349_v4_t1 obj 0.29080885268882256
 x349_v4_t1 one_v4 1.0
 x349_v4_t1 teammax_t1 1.0
 x349_v4_t1 teammin_t1 -1.0
 x349_v4_t1 slots_t1 -1.0
 x349_v4_t1 window_x349 1.0
 x349_v4_t1 bottleneck_x349 0.7701042074988084
 x350_v5_t1 obj 0.228094353311099
 x350_v5_t1 one_v5 1.0
 x350_v5_t1 teammax_t1 1.0
 x350_v5_t1 teammin_t1 -1.0
 x350_v5_t1 slots_t1 -1.0
 x350_v5_t1 window_x350 1.0
 x350_v5_t1 bottleneck_x350 0.5177556113622991
 x351_v5_t1 obj 0.24894102632070364
 x351_v5_t1 one_v5 1.0
 x351_v5_t1 teammax_t1 1.0
 x351_v5_t1 teammin_t1 -1.0
 x351_v5_t1 slots_t1 -1.0
 x351_v5_t1 window_x351 1.0
 x351_v5_t1 bottleneck_x351 0.5280403212299435
 x352_v5_t1 obj 0.22735931384757213
 x352_v5_t1 one_v5 1.0
 x352_v5_t1 teammax_t1 1.0
 x352_v5_t1 teammin_t1 -1.0
 x352_v5_t1 slots_t1 -1.0
 x352_v5_t1 window_x352 1.0
 x352_v5_t1 bottleneck_x352 0.5408697775282606
 x353_v5_t1 obj 0.22735931384757205
 x353_v5_t1 one_v5 1.0
 x353_v5_t1 teammax_t1 1.0
 x353_v5_t1 teammin_t1 -1.0
 x353_v5_t1 slots_t1 -1.0
 x353_v5_t1 window_x353 1.0
 x353_v5_t1 bottleneck_x353 0.5408697775282606
 x354_v5_t1 obj 0.24505240941603718
 x354_v5_t1 one_v5 1.0
 x354_v5_t1 teammax_t1 1.0
 x354_v5_t1 teammin_t1 -1.0
 x354_v5_t1 slots_t1 -1.0
 x354_v5_t1 window_x354 1.0
 x354_v5_t1 bottleneck_x354 0.5456051779796236
 x355_v6_t1 obj 0.25564724435585656
 x355_v6_t1 one_v6 1.0
 x355_v6_t1 teammax_t1 1.0
 x355_v6_t1 teammin_t1 -1.0
 x355_v6_t1 slots_t1 -1.0
 x355_v6_t1 window_x355 1.0
 x355_v6_t1 bottleneck_x355 0.6991875312427311
 x356_v6_t1 obj 0.2558147260954734
 x356_v6_t1 one_v6 1.0
 x356_v6_t1 teammax_t1 1.0
 x356_v6_t1 teammin_t1 -1.0
 x356_v6_t1 slots_t1 -1.0
 x356_v6_t1 window_x356 1.0
 x356_v6_t1 bottleneck_x356 0.7002608785350547
 x357_v6_t1 obj 0.2760877497223053
 x357_v6_t1 one_v6 1.0
 x357_v6_t1 teammax_t1 1.0
 x357_v6_t1 teammin_t1 -1.0
 x357_v6_t1 slots_t1 -1.0
 x357_v6_t1 window_x357 1.0
 x357_v6_t1 bottleneck_x357 0.6991875312427311
 x358_v6_t1 obj 0.27625523146192216
 x358_v6_t1 one_v6 1.0
 x358_v6_t1 teammax_t1 1.0
 x358_v6_t1 teammin_t1 -1.0
 x358_v6_t1 slots_t1 -1.0
 x358_v6_t1 window_x358 1.0
 x358_v6_t1 bottleneck_x358 0.7002608785350547
 x359_v6_t1 obj 0.194949567831364
 x359_v6_t1 one_v6 1.0
 x359_v6_t1 teammax_t1 1.0
 x359_v6_t1 teammin_t1 -1.0
 x359_v6_t1 slots_t1 -1.0
 x359_v6_t1 window_x359 1.0
 x359_v6_t1 bottleneck_x359 0.8795046716934559
 x360_v7_t1 obj 0.08734708252622249
 x360_v7_t1 one_v7 1.0
 x360_v7_t1 teammax_t1 1.0
 x360_v7_t1 teammin_t1 -1.0
 x360_v7_t1 slots_t1 -1.0
 x360_v7_t1 window_x360 1.0
 x360_v7_t1 bottleneck_x360 0.63091504534272
 x361_v7_t1 obj 0.08715543947165298
 x361_v7_t1 one_v7 1.0
 x361_v7_t1 teammax_t1 1.0
 x361_v7_t1 teammin_t1 -1.0
 x361_v7_t1 slots_t1 -1.0
 x361_v7_t1 window_x361 1.0
 x361_v7_t1 bottleneck_x361 0.6323202231318014
 x362_v7_t1 obj 0.20004474005512735
 x362_v7_t1 one_v7 1.0
 x362_v7_t1 teammax_t1 1.0
 x362_v7_t1 teammin_t1 -1.0
 x362_v7_t1 slots_t1 -1.0
 x362_v7_t1 window_x362 1.0
 x362_v7_t1 bottleneck_x362 0.5871307133799498
 x363_v7_t1 obj 0.19985309700055784
 x363_v7_t1 one_v7 1.0
 x363_v7_t1 teammax_t1 1.0
 x363_v7_t1 teammin_t1 -1.0
 x363_v7_t1 slots_t1 -1.0
 x363_v7_t1 window_x363 1.0
 x363_v7_t1 bottleneck_x363 0.5885358911690312
 x364_v7_t1 obj 0.18600405220385624
 x364_v7_t1 one_v7 1.0
 x364_v7_t1 teammax_t1 1.0
 x364_v7_t1 teammin_t1 -1.0
 x364_v7_t1 slots_t1 -1.0
 x364_v7_t1 window_x364 1.0
 x364_v7_t1 bottleneck_x364 0.5546715905557356
 x365_v8_t1 obj 0.1359674948807281
 x365_v8_t1 one_v8 1.0
 x365_v8_t1 teammax_t1 1.0
 x365_v8_t1 teammin_t1 -1.0
 x365_v8_t1 slots_t1 -1.0
 x365_v8_t1 window_x365 1.0
 x365_v8_t1 bottleneck_x365 0.9209393007813084
 x366_v8_t1 obj 0.13567044814614532
 x366_v8_t1 one_v8 1.0
 x366_v8_t1 teammax_t1 1.0
 x366_v8_t1 teammin_t1 -1.0
 x366_v8_t1 slots_t1 -1.0
 x366_v8_t1 window_x366 1.0
 x366_v8_t1 bottleneck_x366 0.92317805861476
 x367_v8_t1 obj 0.6875753430005522
 x367_v8_t1 one_v8 1.0
 x367_v8_t1 teammax_t1 1.0
 x367_v8_t1 teammin_t1 -1.0
 x367_v8_t1 slots_t1 -1.0
 x367_v8_t1 window_x367 1.0
 x367_v8_t1 bottleneck_x367 0.817397446280351
 x368_v8_t1 obj 0.6872782962659693
 x368_v8_t1 one_v8 1.0
 x368_v8_t1 teammax_t1 1.0
 x368_v8_t1 teammin_t1 -1.0
 x368_v8_t1 slots_t1 -1.0
 x368_v8_t1 window_x368 1.0
 x368_v8_t1 bottleneck_x368 0.8196362041138026
 x369_v8_t1 obj 0.6875753430005522
 x369_v8_t1 one_v8 1.0
 x369_v8_t1 teammax_t1 1.0
 x369_v8_t1 teammin_t1 -1.0
 x369_v8_t1 slots_t1 -1.0
 x369_v8_t1 window_x369 1.0
 x369_v8_t1 bottleneck_x369 0.817397446280351
 x370_v0_t2 obj 0.06252369449363439
 x370_v0_t2 one_v0 1.0
 x370_v0_t2 teammax_t2 1.0
 x370_v0_t2 teammin_t2 -1.0
 x370_v0_t2 slots_t2 -1.0
 x370_v0_t2 window_x370 1.0
 x370_v0_t2 bottleneck_x370 0.4944853741327699
 x371_v0_t2 obj 0.06350896862409568
 x371_v0_t2 one_v0 1.0
 x371_v0_t2 teammax_t2 1.0
 x371_v0_t2 teammin_t2 -1.0
 x371_v0_t2 slots_t2 -1.0
 x371_v0_t2 window_x371 1.0
 x371_v0_t2 bottleneck_x371 0.4970745968382741
 x372_v0_t2 obj 0.06931482716409063
 x372_v0_t2 one_v0 1.0
 x372_v0_t2 teammax_t2 1.0
 x372_v0_t2 teammin_t2 -1.0
 x372_v0_t2 slots_t2 -1.0
 x372_v0_t2 window_x372 1.0
 x372_v0_t2 bottleneck_x372 0.517990018473535
 x373_v0_t2 obj 0.17385506989790392
 x373_v0_t2 one_v0 1.0
 x373_v0_t2 teammax_t2 1.0
 x373_v0_t2 teammin_t2 -1.0
 x373_v0_t2 slots_t2 -1.0
 x373_v0_t2 window_x373 1.0
 x373_v0_t2 bottleneck_x373 0.48598842136347514
 x374_v0_t2 obj 0.07030010129455186
 x374_v0_t2 one_v0 1.0
 x374_v0_t2 teammax_t2 1.0
 x374_v0_t2 teammin_t2 -1.0
 x374_v0_t2 slots_t2 -1.0
 x374_v0_t2 window_x374 1.0
 x374_v0_t2 bottleneck_x374 0.5205792411790393
 x375_v1_t2 obj 0.24446719700305372
 x375_v1_t2 one_v1 1.0
 x375_v1_t2 teammax_t2 1.0
 x375_v1_t2 teammin_t2 -1.0
 x375_v1_t2 slots_t2 -1.0
 x375_v1_t2 window_x375 1.0
 x375_v1_t2 bottleneck_x375 0.6874768636430462
 x376_v1_t2 obj 0.268973444829559
 x376_v1_t2 one_v1 1.0
 x376_v1_t2 teammax_t2 1.0
 x376_v1_t2 teammin_t2 -1.0
 x376_v1_t2 slots_t2 -1.0
 x376_v1_t2 window_x376 1.0
 x376_v1_t2 bottleneck_x376 0.6956125582720791
 x377_v1_t2 obj 0.24744193678773335
 x377_v1_t2 one_v1 1.0
 x377_v1_t2 teammax_t2 1.0
 x377_v1_t2 teammin_t2 -1.0
 x377_v1_t2 slots_t2 -1.0
 x377_v1_t2 window_x377 1.0
 x377_v1_t2 bottleneck_x377 0.6874768636430462
 x378_v1_t2 obj 0.2719481846142387
 x378_v1_t2 one_v1 1.0
 x378_v1_t2 teammax_t2 1.0
 x378_v1_t2 teammin_t2 -1.0
 x378_v1_t2 slots_t2 -1.0
 x378_v1_t2 window_x378 1.0
 x378_v1_t2 bottleneck_x378 0.6956125582720791
 x379_v1_t2 obj 0.35856902116528877
 x379_v1_t2 one_v1 1.0
 x379_v1_t2 teammax_t2 1.0
 x379_v1_t2 teammin_t2 -1.0
 x379_v1_t2 slots_t2 -1.0
 x379_v1_t2 window_x379 1.0
 x379_v1_t2 bottleneck_x379 0.7682768379757794
 x380_v2_t2 obj 0.21680872802521442
 x380_v2_t2 one_v2 1.0
 x380_v2_t2 teammax_t2 1.0
 x380_v2_t2 teammin_t2 -1.0
 x380_v2_t2 slots_t2 -1.0
 x380_v2_t2 window_x380 1.0
 x380_v2_t2 bottleneck_x380 0.39792159940163313
 x381_v2_t2 obj 0.21777269893123338
 x381_v2_t2 one_v2 1.0
 x381_v2_t2 teammax_t2 1.0
 x381_v2_t2 teammin_t2 -1.0
 x381_v2_t2 slots_t2 -1.0
 x381_v2_t2 window_x381 1.0
 x381_v2_t2 bottleneck_x381 0.40042378941115403
 x382_v2_t2 obj 0.2038523830570923
 x382_v2_t2 one_v2 1.0
 x382_v2_t2 teammax_t2 1.0
 x382_v2_t2 teammin_t2 -1.0
 x382_v2_t2 slots_t2 -1.0
 x382_v2_t2 window_x382 1.0
 x382_v2_t2 bottleneck_x382 0.43514491085306306
 x383_v2_t2 obj 0.06799222480673957
 x383_v2_t2 one_v2 1.0
 x383_v2_t2 teammax_t2 1.0
 x383_v2_t2 teammin_t2 -1.0
 x383_v2_t2 slots_t2 -1.0
 x383_v2_t2 window_x383 1.0
 x383_v2_t2 bottleneck_x383 0.5013972147295109
 x384_v2_t2 obj 0.22327032868352456
 x384_v2_t2 one_v2 1.0
 x384_v2_t2 teammax_t2 1.0
 x384_v2_t2 teammin_t2 -1.0
 x384_v2_t2 slots_t2 -1.0
 x384_v2_t2 window_x384 1.0
 x384_v2_t2 bottleneck_x384 0.43203701482992424
 x385_v3_t2 obj 0.2317997164185916
 x385_v3_t2 one_v3 1.0
 x385_v3_t2 teammax_t2 1.0
 x385_v3_t2 teammin_t2 -1.0
 x385_v3_t2 slots_t2 -1.0
 x385_v3_t2 window_x385 1.0
 x385_v3_t2 bottleneck_x385 0.4326888530855145
 x386_v3_t2 obj 0.23282462801407156
 x386_v3_t2 one_v3 1.0
 x386_v3_t2 teammax_t2 1.0
 x386_v3_t2 teammin_t2 -1.0
 x386_v3_t2 slots_t2 -1.0
 x386_v3_t2 window_x386 1.0
 x386_v3_t2 bottleneck_x386 0.43552466842963816
 x387_v3_t2 obj 0.2168896758149516
 x387_v3_t2 one_v3 1.0
 x387_v3_t2 teammax_t2 1.0
 x387_v3_t2 teammin_t2 -1.0
 x387_v3_t2 slots_t2 -1.0
 x387_v3_t2 window_x387 1.0
 x387_v3_t2 bottleneck_x387 0.4746028601881963
 x388_v3_t2 obj 0.2180242921708756
 x388_v3_t2 one_v3 1.0
 x388_v3_t2 teammax_t2 1.0
 x388_v3_t2 teammin_t2 -1.0
 x388_v3_t2 slots_t2 -1.0
 x388_v3_t2 window_x388 1.0
 x388_v3_t2 bottleneck_x388 0.47487527273046837
 x389_v3_t2 obj 0.23774289595029774
 x389_v3_t2 one_v3 1.0
 x389_v3_t2 teammax_t2 1.0
 x389_v3_t2 teammin_t2 -1.0
 x389_v3_t2 slots_t2 -1.0
 x389_v3_t2 window_x389 1.0
 x389_v3_t2 bottleneck_x389 0.4741516519951418
 x390_v4_t2 obj 0.5405039594646052
 x390_v4_t2 one_v4 1.0
 x390_v4_t2 teammax_t2 1.0
 x390_v4_t2 teammin_t2 -1.0
 x390_v4_t2 slots_t2 -1.0
 x390_v4_t2 window_x390 1.0
 x390_v4_t2 bottleneck_x390 0.7191291430401736
 x391_v4_t2 obj 0.9644550160433596
 x391_v4_t2 one_v4 1.0
 x391_v4_t2 teammax_t2 1.0
 x391_v4_t2 teammin_t2 -1.0
 x391_v4_t2 slots_t2 -1.0
 x391_v4_t2 window_x391 1.0
 x391_v4_t2 bottleneck_x391 0.7861440181647462
 x392_v4_t2 obj 0.5402345640915501
 x392_v4_t2 one_v4 1.0
 x392_v4_t2 teammax_t2 1.0
 x392_v4_t2 teammin_t2 -1.0
 x392_v4_t2 slots_t2 -1.0
 x392_v4_t2 window_x392 1.0
 x392_v4_t2 bottleneck_x392 0.7535145358423465
 x393_v4_t2 obj 0.6469529584244598
 x393_v4_t2 one_v4 1.0
 x393_v4_t2 teammax_t2 1.0
 x393_v4_t2 teammin_t2 -1.0
 x393_v4_t2 slots_t2 -1.0
 x393_v4_t2 window_x393 1.0
 x393_v4_t2 bottleneck_x393 0.758184144687326
 x394_v4_t2 obj 0.9660616342200578
 x394_v4_t2 one_v4 1.0
 x394_v4_t2 teammax_t2 1.0
 x394_v4_t2 teammin_t2 -1.0
 x394_v4_t2 slots_t2 -1.0
 x394_v4_t2 window_x394 1.0
 x394_v4_t2 bottleneck_x394 0.7909466086668911
 x395_v5_t2 obj 0.2190363881509051
 x395_v5_t2 one_v5 1.0
 x395_v5_t2 teammax_t2 1.0
 x395_v5_t2 teammin_t2 -1.0
 x395_v5_t2 slots_t2 -1.0
 x395_v5_t2 window_x395 1.0
 x395_v5_t2 bottleneck_x395 0.5599091595567478
 x396_v5_t2 obj 0.25273091274381315
 x396_v5_t2 one_v5 1.0
 x396_v5_t2 teammax_t2 1.0
 x396_v5_t2 teammin_t2 -1.0
 x396_v5_t2 slots_t2 -1.0
 x396_v5_t2 window_x396 1.0
 x396_v5_t2 bottleneck_x396 0.5566475741375773
 x397_v5_t2 obj 0.25233400757889685
 x397_v5_t2 one_v5 1.0
 x397_v5_t2 teammax_t2 1.0
 x397_v5_t2 teammin_t2 -1.0
 x397_v5_t2 slots_t2 -1.0
 x397_v5_t2 window_x397 1.0
 x397_v5_t2 bottleneck_x397 0.5576250128446718
 x398_v5_t2 obj 0.23988306116050967
 x398_v5_t2 one_v5 1.0
 x398_v5_t2 teammax_t2 1.0
 x398_v5_t2 teammin_t2 -1.0
 x398_v5_t2 slots_t2 -1.0
 x398_v5_t2 window_x398 1.0
 x398_v5_t2 bottleneck_x398 0.5701938694243923
 x399_v5_t2 obj 0.21830134868737816
 x399_v5_t2 one_v5 1.0
 x399_v5_t2 teammax_t2 1.0
 x399_v5_t2 teammin_t2 -1.0
 x399_v5_t2 slots_t2 -1.0
 x399_v5_t2 window_x399 1.0
 x399_v5_t2 bottleneck_x399 0.5830233257227093
 x400_v6_t2 obj 0.2677711969786605
 x400_v6_t2 one_v6 1.0
 x400_v6_t2 teammax_t2 1.0
 x400_v6_t2 teammin_t2 -1.0
 x400_v6_t2 slots_t2 -1.0
 x400_v6_t2 window_x400 1.0
 x400_v6_t2 bottleneck_x400 0.7185117245191498
 x401_v6_t2 obj 0.26793867871827737
 x401_v6_t2 one_v6 1.0
 x401_v6_t2 teammax_t2 1.0
 x401_v6_t2 teammin_t2 -1.0
 x401_v6_t2 slots_t2 -1.0
 x401_v6_t2 window_x401 1.0
 x401_v6_t2 bottleneck_x401 0.7195850718114736
 x402_v6_t2 obj 0.12917406402411402
 x402_v6_t2 one_v6 1.0
 x402_v6_t2 teammax_t2 1.0
 x402_v6_t2 teammin_t2 -1.0
 x402_v6_t2 slots_t2 -1.0
 x402_v6_t2 window_x402 1.0
 x402_v6_t2 bottleneck_x402 0.8301678952452175
 x403_v6_t2 obj 0.1293415457637308
 x403_v6_t2 one_v6 1.0
 x403_v6_t2 teammax_t2 1.0
 x403_v6_t2 teammin_t2 -1.0
 x403_v6_t2 slots_t2 -1.0
 x403_v6_t2 window_x403 1.0
 x403_v6_t2 bottleneck_x403 0.8312412425375414
 x404_v6_t2 obj 0.2674564297533012
 x404_v6_t2 one_v6 1.0
 x404_v6_t2 teammax_t2 1.0
 x404_v6_t2 teammin_t2 -1.0
 x404_v6_t2 slots_t2 -1.0
 x404_v6_t2 window_x404 1.0
 x404_v6_t2 bottleneck_x404 0.7595096928602021
 x405_v7_t2 obj 0.07307310257720635
 x405_v7_t2 one_v7 1.0
 x405_v7_t2 teammax_t2 1.0
 x405_v7_t2 teammin_t2 -1.0
 x405_v7_t2 slots_t2 -1.0
 x405_v7_t2 window_x405 1.0
 x405_v7_t2 bottleneck_x405 0.5610072744870261
 x406_v7_t2 obj 0.18577076010611118
 x406_v7_t2 one_v7 1.0
 x406_v7_t2 teammax_t2 1.0
 x406_v7_t2 teammin_t2 -1.0
 x406_v7_t2 slots_t2 -1.0
 x406_v7_t2 window_x406 1.0
 x406_v7_t2 bottleneck_x406 0.5172229425242559
 x407_v7_t2 obj 0.07422364849729342
 x407_v7_t2 one_v7 1.0
 x407_v7_t2 teammax_t2 1.0
 x407_v7_t2 teammin_t2 -1.0
 x407_v7_t2 slots_t2 -1.0
 x407_v7_t2 window_x407 1.0
 x407_v7_t2 bottleneck_x407 0.564174940562909
 x408_v7_t2 obj 0.08100339298593268
 x408_v7_t2 one_v7 1.0
 x408_v7_t2 teammax_t2 1.0
 x408_v7_t2 teammin_t2 -1.0
 x408_v7_t2 slots_t2 -1.0
 x408_v7_t2 window_x408 1.0
 x408_v7_t2 bottleneck_x408 0.5897629563932812
 x409_v7_t2 obj 0.18692130602619825
 x409_v7_t2 one_v7 1.0
 x409_v7_t2 teammax_t2 1.0
 x409_v7_t2 teammin_t2 -1.0
 x409_v7_t2 slots_t2 -1.0
 x409_v7_t2 window_x409 1.0
 x409_v7_t2 bottleneck_x409 0.5203906086001387
 x410_v8_t2 obj 0.11384282595975305
 x410_v8_t2 one_v8 1.0
 x410_v8_t2 teammax_t2 1.0
 x410_v8_t2 teammin_t2 -1.0
 x410_v8_t2 slots_t2 -1.0
 x410_v8_t2 window_x410 1.0
 x410_v8_t2 bottleneck_x410 0.8095608184010503
 x411_v8_t2 obj 0.115626172135888
 x411_v8_t2 one_v8 1.0
 x411_v8_t2 teammax_t2 1.0
 x411_v8_t2 teammin_t2 -1.0
 x411_v8_t2 slots_t2 -1.0
 x411_v8_t2 window_x411 1.0
 x411_v8_t2 bottleneck_x411 0.8146076084202535
 x412_v8_t2 obj 0.6654506740795768
 x412_v8_t2 one_v8 1.0
 x412_v8_t2 teammax_t2 1.0
 x412_v8_t2 teammin_t2 -1.0
 x412_v8_t2 slots_t2 -1.0
 x412_v8_t2 window_x412 1.0
 x412_v8_t2 bottleneck_x412 0.7060189639000929
 x413_v8_t2 obj 0.6654506740795768
 x413_v8_t2 one_v8 1.0
 x413_v8_t2 teammax_t2 1.0
 x413_v8_t2 teammin_t2 -1.0
 x413_v8_t2 slots_t2 -1.0
 x413_v8_t2 window_x413 1.0
 x413_v8_t2 bottleneck_x413 0.7060189639000929
 x414_v8_t2 obj 0.6654506740795768
 x414_v8_t2 one_v8 1.0
 x414_v8_t2 teammax_t2 1.0
 x414_v8_t2 teammin_t2 -1.0
 x414_v8_t2 slots_t2 -1.0
 x414_v8_t2 window_x414 1.0
 x414_v8_t2 bottleneck_x414 0.7060189639000929
 x415_v0_t3 obj 0.058884805822767415
 x415_v0_t3 one_v0 1.0
 x415_v0_t3 teammax_t3 1.0
 x415_v0_t3 teammin_t3 -1.0
 x415_v0_t3 slots_t3 -1.0
 x415_v0_t3 window_x415 1.0
 x415_v0_t3 bottleneck_x415 0.438619345151269
 x416_v0_t3 obj 0.06071954685133698
 x416_v0_t3 one_v0 1.0
 x416_v0_t3 teammax_t3 1.0
 x416_v0_t3 teammin_t3 -1.0
 x416_v0_t3 slots_t3 -1.0
 x416_v0_t3 window_x416 1.0
 x416_v0_t3 bottleneck_x416 0.4391011226331715
 x417_v0_t3 obj 0.06567593849322356
 x417_v0_t3 one_v0 1.0
 x417_v0_t3 teammax_t3 1.0
 x417_v0_t3 teammin_t3 -1.0
 x417_v0_t3 slots_t3 -1.0
 x417_v0_t3 window_x417 1.0
 x417_v0_t3 bottleneck_x417 0.4621239894920342
 x418_v0_t3 obj 0.1702161812270369
 x418_v0_t3 one_v0 1.0
 x418_v0_t3 teammax_t3 1.0
 x418_v0_t3 teammin_t3 -1.0
 x418_v0_t3 slots_t3 -1.0
 x418_v0_t3 window_x418 1.0
 x418_v0_t3 bottleneck_x418 0.43012239238197425
 x419_v0_t3 obj 0.06751067952179321
 x419_v0_t3 one_v0 1.0
 x419_v0_t3 teammax_t3 1.0
 x419_v0_t3 teammin_t3 -1.0
 x419_v0_t3 slots_t3 -1.0
 x419_v0_t3 window_x419 1.0
 x419_v0_t3 bottleneck_x419 0.46260576697393674
 x420_v1_t3 obj 0.35230930117132436
 x420_v1_t3 one_v1 1.0
 x420_v1_t3 teammax_t3 1.0
 x420_v1_t3 teammin_t3 -1.0
 x420_v1_t3 slots_t3 -1.0
 x420_v1_t3 window_x420 1.0
 x420_v1_t3 bottleneck_x420 0.7000981463636714
 x421_v1_t3 obj 0.46430377739532114
 x421_v1_t3 one_v1 1.0
 x421_v1_t3 teammax_t3 1.0
 x421_v1_t3 teammin_t3 -1.0
 x421_v1_t3 slots_t3 -1.0
 x421_v1_t3 window_x421 1.0
 x421_v1_t3 bottleneck_x421 0.6430299659020725
 x422_v1_t3 obj 0.35609690878334743
 x422_v1_t3 one_v1 1.0
 x422_v1_t3 teammax_t3 1.0
 x422_v1_t3 teammin_t3 -1.0
 x422_v1_t3 slots_t3 -1.0
 x422_v1_t3 window_x422 1.0
 x422_v1_t3 bottleneck_x422 0.7122372885518782
 x423_v1_t3 obj 0.4683338492238112
 x423_v1_t3 one_v1 1.0
 x423_v1_t3 teammax_t3 1.0
 x423_v1_t3 teammin_t3 -1.0
 x423_v1_t3 slots_t3 -1.0
 x423_v1_t3 window_x423 1.0
 x423_v1_t3 bottleneck_x423 0.6559886901566933
 x424_v1_t3 obj 0.35517422488276523
 x424_v1_t3 one_v1 1.0
 x424_v1_t3 teammax_t3 1.0
 x424_v1_t3 teammin_t3 -1.0
 x424_v1_t3 slots_t3 -1.0
 x424_v1_t3 window_x424 1.0
 x424_v1_t3 bottleneck_x424 0.7000981463636714
 x425_v2_t3 obj 0.21324851802831213
 x425_v2_t3 one_v2 1.0
 x425_v2_t3 teammax_t3 1.0
 x425_v2_t3 teammin_t3 -1.0
 x425_v2_t3 slots_t3 -1.0
 x425_v2_t3 window_x425 1.0
 x425_v2_t3 bottleneck_x425 0.3439334201337962
 x426_v2_t3 obj 0.21504358898058837
 x426_v2_t3 one_v2 1.0
 x426_v2_t3 teammax_t3 1.0
 x426_v2_t3 teammin_t3 -1.0
 x426_v2_t3 slots_t3 -1.0
 x426_v2_t3 window_x426 1.0
 x426_v2_t3 bottleneck_x426 0.34439900341462637
 x427_v2_t3 obj 0.06478295532327367
 x427_v2_t3 one_v2 1.0
 x427_v2_t3 teammax_t3 1.0
 x427_v2_t3 teammin_t3 -1.0
 x427_v2_t3 slots_t3 -1.0
 x427_v2_t3 window_x427 1.0
 x427_v2_t3 bottleneck_x427 0.4471489439294842
 x428_v2_t3 obj 0.12912067235380126
 x428_v2_t3 one_v2 1.0
 x428_v2_t3 teammax_t3 1.0
 x428_v2_t3 teammin_t3 -1.0
 x428_v2_t3 slots_t3 -1.0
 x428_v2_t3 window_x428 1.0
 x428_v2_t3 bottleneck_x428 0.4299476633310708
 x429_v2_t3 obj 0.2002995690064639
 x429_v2_t3 one_v2 1.0
 x429_v2_t3 teammax_t3 1.0
 x429_v2_t3 teammin_t3 -1.0
 x429_v2_t3 slots_t3 -1.0
 x429_v2_t3 window_x429 1.0
 x429_v2_t3 bottleneck_x429 0.3996232395929731
 x430_v3_t3 obj 0.22801443567475874
 x430_v3_t3 one_v3 1.0
 x430_v3_t3 teammax_t3 1.0
 x430_v3_t3 teammin_t3 -1.0
 x430_v3_t3 slots_t3 -1.0
 x430_v3_t3 window_x430 1.0
 x430_v3_t3 bottleneck_x430 0.37150224991529923
 x431_v3_t3 obj 0.22992298812401796
 x431_v3_t3 one_v3 1.0
 x431_v3_t3 teammax_t3 1.0
 x431_v3_t3 teammin_t3 -1.0
 x431_v3_t3 slots_t3 -1.0
 x431_v3_t3 window_x431 1.0
 x431_v3_t3 bottleneck_x431 0.37202991096690685
 x432_v3_t3 obj 0.13743354661892376
 x432_v3_t3 one_v3 1.0
 x432_v3_t3 teammax_t3 1.0
 x432_v3_t3 teammin_t3 -1.0
 x432_v3_t3 slots_t3 -1.0
 x432_v3_t3 window_x432 1.0
 x432_v3_t3 bottleneck_x432 0.4687126463299385
 x433_v3_t3 obj 0.13856816297484778
 x433_v3_t3 one_v3 1.0
 x433_v3_t3 teammax_t3 1.0
 x433_v3_t3 teammin_t3 -1.0
 x433_v3_t3 slots_t3 -1.0
 x433_v3_t3 window_x433 1.0
 x433_v3_t3 bottleneck_x433 0.4689850588722105
 x434_v3_t3 obj 0.2131122585772145
 x434_v3_t3 one_v3 1.0
 x434_v3_t3 teammax_t3 1.0
 x434_v3_t3 teammin_t3 -1.0
 x434_v3_t3 slots_t3 -1.0
 x434_v3_t3 window_x434 1.0
 x434_v3_t3 bottleneck_x434 0.43434496609342765
 x435_v4_t3 obj 0.9585213327151896
 x435_v4_t3 one_v4 1.0
 x435_v4_t3 teammax_t3 1.0
 x435_v4_t3 teammin_t3 -1.0
 x435_v4_t3 slots_t3 -1.0
 x435_v4_t3 window_x435 1.0
 x435_v4_t3 bottleneck_x435 0.6825215450538978
 x436_v4_t3 obj 0.5345826027135576
 x436_v4_t3 one_v4 1.0
 x436_v4_t3 teammax_t3 1.0
 x436_v4_t3 teammin_t3 -1.0
 x436_v4_t3 slots_t3 -1.0
 x436_v4_t3 window_x436 1.0
 x436_v4_t3 bottleneck_x436 0.6509504514280654
 x437_v4_t3 obj 0.9615131176356492
 x437_v4_t3 one_v4 1.0
 x437_v4_t3 teammax_t3 1.0
 x437_v4_t3 teammin_t3 -1.0
 x437_v4_t3 slots_t3 -1.0
 x437_v4_t3 window_x437 1.0
 x437_v4_t3 bottleneck_x437 0.6834151645767815
 x438_v4_t3 obj 0.5372926656838403
 x438_v4_t3 one_v4 1.0
 x438_v4_t3 teammax_t3 1.0
 x438_v4_t3 teammin_t3 -1.0
 x438_v4_t3 slots_t3 -1.0
 x438_v4_t3 window_x438 1.0
 x438_v4_t3 bottleneck_x438 0.6509504514280654
 x439_v4_t3 obj 0.9585213327151896
 x439_v4_t3 one_v4 1.0
 x439_v4_t3 teammax_t3 1.0
 x439_v4_t3 teammin_t3 -1.0
 x439_v4_t3 slots_t3 -1.0
 x439_v4_t3 window_x439 1.0
 x439_v4_t3 bottleneck_x439 0.6825215450538978
 x440_v5_t3 obj 0.16049438988903822
 x440_v5_t3 one_v5 1.0
 x440_v5_t3 teammax_t3 1.0
 x440_v5_t3 teammin_t3 -1.0
 x440_v5_t3 slots_t3 -1.0
 x440_v5_t3 window_x440 1.0
 x440_v5_t3 bottleneck_x440 0.5495914550911157
 x441_v5_t3 obj 0.16009748472412189
 x441_v5_t3 one_v5 1.0
 x441_v5_t3 teammax_t3 1.0
 x441_v5_t3 teammin_t3 -1.0
 x441_v5_t3 slots_t3 -1.0
 x441_v5_t3 window_x441 1.0
 x441_v5_t3 bottleneck_x441 0.5505688937982103
 x442_v5_t3 obj 0.24875328262201732
 x442_v5_t3 one_v5 1.0
 x442_v5_t3 teammax_t3 1.0
 x442_v5_t3 teammin_t3 -1.0
 x442_v5_t3 slots_t3 -1.0
 x442_v5_t3 window_x442 1.0
 x442_v5_t3 bottleneck_x442 0.5101768184771472
 x443_v5_t3 obj 0.248356377457101
 x443_v5_t3 one_v5 1.0
 x443_v5_t3 teammax_t3 1.0
 x443_v5_t3 teammin_t3 -1.0
 x443_v5_t3 slots_t3 -1.0
 x443_v5_t3 window_x443 1.0
 x443_v5_t3 bottleneck_x443 0.5111542571842417
 x444_v5_t3 obj 0.15926256597439759
 x444_v5_t3 one_v5 1.0
 x444_v5_t3 teammax_t3 1.0
 x444_v5_t3 teammin_t3 -1.0
 x444_v5_t3 slots_t3 -1.0
 x444_v5_t3 window_x444 1.0
 x444_v5_t3 bottleneck_x444 0.5482553407557018
 x445_v6_t3 obj 0.12224102350383059
 x445_v6_t3 one_v6 1.0
 x445_v6_t3 teammax_t3 1.0
 x445_v6_t3 teammin_t3 -1.0
 x445_v6_t3 slots_t3 -1.0
 x445_v6_t3 window_x445 1.0
 x445_v6_t3 bottleneck_x445 0.7066180234592059
 x446_v6_t3 obj 0.12240850524344726
 x446_v6_t3 one_v6 1.0
 x446_v6_t3 teammax_t3 1.0
 x446_v6_t3 teammin_t3 -1.0
 x446_v6_t3 slots_t3 -1.0
 x446_v6_t3 window_x446 1.0
 x446_v6_t3 bottleneck_x446 0.7076913707515298
 x447_v6_t3 obj 0.2608525590905946
 x447_v6_t3 one_v6 1.0
 x447_v6_t3 teammax_t3 1.0
 x447_v6_t3 teammin_t3 -1.0
 x447_v6_t3 slots_t3 -1.0
 x447_v6_t3 window_x447 1.0
 x447_v6_t3 bottleneck_x447 0.6372217460585593
 x448_v6_t3 obj 0.2616582101049158
 x448_v6_t3 one_v6 1.0
 x448_v6_t3 teammax_t3 1.0
 x448_v6_t3 teammin_t3 -1.0
 x448_v6_t3 slots_t3 -1.0
 x448_v6_t3 window_x448 1.0
 x448_v6_t3 bottleneck_x448 0.638261249405721
 x449_v6_t3 obj 0.12573668798984214
 x449_v6_t3 one_v6 1.0
 x449_v6_t3 teammax_t3 1.0
 x449_v6_t3 teammin_t3 -1.0
 x449_v6_t3 slots_t3 -1.0
 x449_v6_t3 window_x449 1.0
 x449_v6_t3 bottleneck_x449 0.7076834928903366
 x450_v7_t3 obj 0.06882381967767782
 x450_v7_t3 one_v7 1.0
 x450_v7_t3 teammax_t3 1.0
 x450_v7_t3 teammin_t3 -1.0
 x450_v7_t3 slots_t3 -1.0
 x450_v7_t3 window_x450 1.0
 x450_v7_t3 bottleneck_x450 0.492660536903275
 x451_v7_t3 obj 0.18152147720658263
 x451_v7_t3 one_v7 1.0
 x451_v7_t3 teammax_t3 1.0
 x451_v7_t3 teammin_t3 -1.0
 x451_v7_t3 slots_t3 -1.0
 x451_v7_t3 window_x451 1.0
 x451_v7_t3 bottleneck_x451 0.4488762049405049
 x452_v7_t3 obj 0.07096632371749133
 x452_v7_t3 one_v7 1.0
 x452_v7_t3 teammax_t3 1.0
 x452_v7_t3 teammin_t3 -1.0
 x452_v7_t3 slots_t3 -1.0
 x452_v7_t3 window_x452 1.0
 x452_v7_t3 bottleneck_x452 0.49324994552475154
 x453_v7_t3 obj 0.07669586971557542
 x453_v7_t3 one_v7 1.0
 x453_v7_t3 teammax_t3 1.0
 x453_v7_t3 teammin_t3 -1.0
 x453_v7_t3 slots_t3 -1.0
 x453_v7_t3 window_x453 1.0
 x453_v7_t3 bottleneck_x453 0.5211423604004947
 x454_v7_t3 obj 0.18366398124639616
 x454_v7_t3 one_v7 1.0
 x454_v7_t3 teammax_t3 1.0
 x454_v7_t3 teammin_t3 -1.0
 x454_v7_t3 slots_t3 -1.0
 x454_v7_t3 window_x454 1.0
 x454_v7_t3 bottleneck_x454 0.4494656135619814
 x455_v8_t3 obj 0.10725643746548383
 x455_v8_t3 one_v8 1.0
 x455_v8_t3 teammax_t3 1.0
 x455_v8_t3 teammin_t3 -1.0
 x455_v8_t3 slots_t3 -1.0
 x455_v8_t3 window_x455 1.0
 x455_v8_t3 bottleneck_x455 0.7006694059794807
 x456_v8_t3 obj 0.11057731872719474
 x456_v8_t3 one_v8 1.0
 x456_v8_t3 teammax_t3 1.0
 x456_v8_t3 teammin_t3 -1.0
 x456_v8_t3 slots_t3 -1.0
 x456_v8_t3 window_x456 1.0
 x456_v8_t3 bottleneck_x456 0.7016084637831891
 x457_v8_t3 obj 0.6588642855853077
 x457_v8_t3 one_v8 1.0
 x457_v8_t3 teammax_t3 1.0
 x457_v8_t3 teammin_t3 -1.0
 x457_v8_t3 slots_t3 -1.0
 x457_v8_t3 window_x457 1.0
 x457_v8_t3 bottleneck_x457 0.5971275514785234
 x458_v8_t3 obj 0.6588642855853077
 x458_v8_t3 one_v8 1.0
 x458_v8_t3 teammax_t3 1.0
 x458_v8_t3 teammin_t3 -1.0
 x458_v8_t3 slots_t3 -1.0
 x458_v8_t3 window_x458 1.0
 x458_v8_t3 bottleneck_x458 0.5971275514785234
 x459_v8_t3 obj 0.6588642855853077
 x459_v8_t3 one_v8 1.0
 x459_v8_t3 teammax_t3 1.0
 x459_v8_t3 teammin_t3 -1.0
 x459_v8_t3 slots_t3 -1.0
 x459_v8_t3 window_x459 1.0
 x459_v8_t3 bottleneck_x459 0.5971275514785234
 y0 obj -2.0
 y0 teammax_t0 -9.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.0
 y1 teammax_t1 -9.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -4.0
 y2 teammax_t2 -9.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.0
 y3 teammax_t3 -9.0
 y3 teammin_t3 1.0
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
 z_t0_7 obj -0.14285714285714285
 z_t0_7 slots_t0 1.0
 z_t0_8 obj -0.125
 z_t0_8 slots_t0 1.0
 z_t0_9 obj -0.1111111111111111
 z_t0_9 slots_t0 1.0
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
 tot_t0_0 window_x71 -1.0
 tot_t0_0 window_x72 -1.0
 tot_t0_0 window_x73 -1.0
 tot_t0_0 window_x74 -1.0
 tot_t0_0 window_x75 -1.0
 tot_t0_0 window_x76 -1.0
 tot_t0_0 window_x77 -1.0
 tot_t0_0 window_x78 -1.0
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
 tot_t0_0 window_x314 -1.0
 tot_t0_0 window_x315 -1.0
 tot_t0_0 window_x316 -1.0
 tot_t0_0 window_x317 -1.0
 tot_t0_0 window_x318 -1.0
 tot_t0_0 window_x319 -1.0
 tot_t0_0 window_x320 -1.0
 tot_t0_0 window_x321 -1.0
 tot_t0_0 window_x322 -1.0
 tot_t0_0 window_x323 -1.0
 tot_t0_0 window_x324 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x141 -1.0
 tot_t1_0 window_x142 -1.0
 tot_t1_0 window_x143 -1.0
 tot_t1_0 window_x144 -1.0
 tot_t1_0 window_x145 -1.0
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
 tot_t1_0 window_x354 -1.0
 tot_t1_0 window_x355 -1.0
 tot_t1_0 window_x356 -1.0
 tot_t1_0 window_x357 -1.0
 tot_t1_0 window_x358 -1.0
 tot_t1_0 window_x359 -1.0
 tot_t1_0 window_x360 -1.0
 tot_t1_0 window_x361 -1.0
 tot_t1_0 window_x362 -1.0
 tot_t1_0 window_x363 -1.0
 tot_t1_0 window_x364 -1.0
 tot_t1_0 window_x365 -1.0
 tot_t1_0 window_x366 -1.0
 tot_t1_0 window_x367 -1.0
 tot_t1_0 window_x368 -1.0
 tot_t1_0 window_x369 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t2_0 window_x394 -1.0
 tot_t2_0 window_x395 -1.0
 tot_t2_0 window_x396 -1.0
 tot_t2_0 window_x397 -1.0
 tot_t2_0 window_x398 -1.0
 tot_t2_0 window_x399 -1.0
 tot_t2_0 window_x400 -1.0
 tot_t2_0 window_x401 -1.0
 tot_t2_0 window_x402 -1.0
 tot_t2_0 window_x403 -1.0
 tot_t2_0 window_x404 -1.0
 tot_t2_0 window_x405 -1.0
 tot_t2_0 window_x406 -1.0
 tot_t2_0 window_x407 -1.0
 tot_t2_0 window_x408 -1.0
 tot_t2_0 window_x409 -1.0
 tot_t2_0 window_x410 -1.0
 tot_t2_0 window_x411 -1.0
 tot_t2_0 window_x412 -1.0
 tot_t2_0 window_x413 -1.0
 tot_t2_0 window_x414 -1.0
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
 z_t3_7 obj -0.14285714285714285
 z_t3_7 slots_t3 1.0
 z_t3_8 obj -0.125
 z_t3_8 slots_t3 1.0
 z_t3_9 obj -0.1111111111111111
 z_t3_9 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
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
 tot_t3_0 window_x274 -1.0
 tot_t3_0 window_x275 -1.0
 tot_t3_0 window_x276 -1.0
 tot_t3_0 window_x277 -1.0
 tot_t3_0 window_x278 -1.0
 tot_t3_0 window_x279 -1.0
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
 tot_t3_0 window_x434 -1.0
 tot_t3_0 window_x435 -1.0
 tot_t3_0 window_x436 -1.0
 tot_t3_0 window_x437 -1.0
 tot_t3_0 window_x438 -1.0
 tot_t3_0 window_x439 -1.0
 tot_t3_0 window_x440 -1.0
 tot_t3_0 window_x441 -1.0
 tot_t3_0 window_x442 -1.0
 tot_t3_0 window_x443 -1.0
 tot_t3_0 window_x444 -1.0
 tot_t3_0 window_x445 -1.0
 tot_t3_0 window_x446 -1.0
 tot_t3_0 window_x447 -1.0
 tot_t3_0 window_x448 -1.0
 tot_t3_0 window_x449 -1.0
 tot_t3_0 window_x450 -1.0
 tot_t3_0 window_x451 -1.0
 tot_t3_0 window_x452 -1.0
 tot_t3_0 window_x453 -1.0
 tot_t3_0 window_x454 -1.0
 tot_t3_0 window_x455 -1.0
 tot_t3_0 window_x456 -1.0
 tot_t3_0 window_x457 -1.0
 tot_t3_0 window_x458 -1.0
 tot_t3_0 window_x459 -1.0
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
 bottleneck bottleneck_x434 -1.0
 bottleneck bottleneck_x435 -1.0
 bottleneck bottleneck_x436 -1.0
 bottleneck bottleneck_x437 -1.0
 bottleneck bottleneck_x438 -1.0
 bottleneck bottleneck_x439 -1.0
 bottleneck bottleneck_x440 -1.0
 bottleneck bottleneck_x441 -1.0
 bottleneck bottleneck_x442 -1.0
 bottleneck bottleneck_x443 -1.0
 bottleneck bottleneck_x444 -1.0
 bottleneck bottleneck_x445 -1.0
 bottleneck bottleneck_x446 -1.0
 bottleneck bottleneck_x447 -1.0
 bottleneck bottleneck_x448 -1.0
 bottleneck bottleneck_x449 -1.0
 bottleneck bottleneck_x450 -1.0
 bottleneck bottleneck_x451 -1.0
 bottleneck bottleneck_x452 -1.0
 bottleneck bottleneck_x453 -1.0
 bottleneck bottleneck_x454 -1.0
 bottleneck bottleneck_x455 -1.0
 bottleneck bottleneck_x456 -1.0
 bottleneck bottleneck_x457 -1.0
 bottleneck bottleneck_x458 -1.0
 bottleneck bottleneck_x459 -1.0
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
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v0_t0
 BV bnd x2_v0_t0
 BV bnd x3_v0_t0
 BV bnd x4_v0_t0
 BV bnd x5_v0_t0
 BV bnd x6_v0_t0
 BV bnd x7_v0_t0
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
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v4_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v4_t0
 BV bnd x41_v4_t0
 BV bnd x42_v5_t0
 BV bnd x43_v5_t0
 BV bnd x44_v5_t0
 BV bnd x45_v5_t0
 BV bnd x46_v6_t0
 BV bnd x47_v6_t0
 BV bnd x48_v6_t0
 BV bnd x49_v6_t0
 BV bnd x50_v6_t0
 BV bnd x51_v6_t0
 BV bnd x52_v6_t0
 BV bnd x53_v7_t0
 BV bnd x54_v7_t0
 BV bnd x55_v7_t0
 BV bnd x56_v7_t0
 BV bnd x57_v7_t0
 BV bnd x58_v7_t0
 BV bnd x59_v7_t0
 BV bnd x60_v7_t0
 BV bnd x61_v7_t0
 BV bnd x62_v7_t0
 BV bnd x63_v7_t0
 BV bnd x64_v7_t0
 BV bnd x65_v7_t0
 BV bnd x66_v8_t0
 BV bnd x67_v8_t0
 BV bnd x68_v8_t0
 BV bnd x69_v8_t0
 BV bnd x70_v8_t0
 BV bnd x71_v8_t0
 BV bnd x72_v8_t0
 BV bnd x73_v8_t0
 BV bnd x74_v8_t0
 BV bnd x75_v8_t0
 BV bnd x76_v8_t0
 BV bnd x77_v8_t0
 BV bnd x78_v8_t0
 BV bnd x79_v0_t1
 BV bnd x80_v0_t1
 BV bnd x81_v0_t1
 BV bnd x82_v0_t1
 BV bnd x83_v0_t1
 BV bnd x84_v0_t1
 BV bnd x85_v0_t1
 BV bnd x86_v0_t1
 BV bnd x87_v1_t1
 BV bnd x88_v1_t1
 BV bnd x89_v1_t1
 BV bnd x90_v1_t1
 BV bnd x91_v1_t1
 BV bnd x92_v1_t1
 BV bnd x93_v2_t1
 BV bnd x94_v2_t1
 BV bnd x95_v2_t1
 BV bnd x96_v2_t1
 BV bnd x97_v2_t1
 BV bnd x98_v2_t1
 BV bnd x99_v2_t1
 BV bnd x100_v2_t1
 BV bnd x101_v3_t1
 BV bnd x102_v3_t1
 BV bnd x103_v3_t1
 BV bnd x104_v3_t1
 BV bnd x105_v3_t1
 BV bnd x106_v3_t1
 BV bnd x107_v3_t1
 BV bnd x108_v4_t1
 BV bnd x109_v4_t1
 BV bnd x110_v4_t1
 BV bnd x111_v4_t1
 BV bnd x112_v4_t1
 BV bnd x113_v4_t1
 BV bnd x114_v4_t1
 BV bnd x115_v5_t1
 BV bnd x116_v5_t1
 BV bnd x117_v5_t1
 BV bnd x118_v5_t1
 BV bnd x119_v5_t1
 BV bnd x120_v6_t1
 BV bnd x121_v6_t1
 BV bnd x122_v6_t1
 BV bnd x123_v6_t1
 BV bnd x124_v6_t1
 BV bnd x125_v6_t1
 BV bnd x126_v6_t1
 BV bnd x127_v7_t1
 BV bnd x128_v7_t1
 BV bnd x129_v7_t1
 BV bnd x130_v7_t1
 BV bnd x131_v7_t1
 BV bnd x132_v7_t1
 BV bnd x133_v7_t1
 BV bnd x134_v7_t1
 BV bnd x135_v7_t1
 BV bnd x136_v7_t1
 BV bnd x137_v8_t1
 BV bnd x138_v8_t1
 BV bnd x139_v8_t1
 BV bnd x140_v8_t1
 BV bnd x141_v8_t1
 BV bnd x142_v8_t1
 BV bnd x143_v8_t1
 BV bnd x144_v8_t1
 BV bnd x145_v8_t1
 BV bnd x146_v0_t2
 BV bnd x147_v0_t2
 BV bnd x148_v0_t2
 BV bnd x149_v0_t2
 BV bnd x150_v0_t2
 BV bnd x151_v0_t2
 BV bnd x152_v0_t2
 BV bnd x153_v0_t2
 BV bnd x154_v1_t2
 BV bnd x155_v1_t2
 BV bnd x156_v1_t2
 BV bnd x157_v1_t2
 BV bnd x158_v1_t2
 BV bnd x159_v1_t2
 BV bnd x160_v2_t2
 BV bnd x161_v2_t2
 BV bnd x162_v2_t2
 BV bnd x163_v2_t2
 BV bnd x164_v2_t2
 BV bnd x165_v2_t2
 BV bnd x166_v2_t2
 BV bnd x167_v2_t2
 BV bnd x168_v3_t2
 BV bnd x169_v3_t2
 BV bnd x170_v3_t2
 BV bnd x171_v3_t2
 BV bnd x172_v3_t2
 BV bnd x173_v3_t2
 BV bnd x174_v3_t2
 BV bnd x175_v4_t2
 BV bnd x176_v4_t2
 BV bnd x177_v4_t2
 BV bnd x178_v4_t2
 BV bnd x179_v4_t2
 BV bnd x180_v4_t2
 BV bnd x181_v4_t2
 BV bnd x182_v5_t2
 BV bnd x183_v5_t2
 BV bnd x184_v5_t2
 BV bnd x185_v5_t2
 BV bnd x186_v5_t2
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
 BV bnd x203_v7_t2
 BV bnd x204_v8_t2
 BV bnd x205_v8_t2
 BV bnd x206_v8_t2
 BV bnd x207_v8_t2
 BV bnd x208_v8_t2
 BV bnd x209_v8_t2
 BV bnd x210_v8_t2
 BV bnd x211_v8_t2
 BV bnd x212_v8_t2
 BV bnd x213_v0_t3
 BV bnd x214_v0_t3
 BV bnd x215_v0_t3
 BV bnd x216_v0_t3
 BV bnd x217_v0_t3
 BV bnd x218_v0_t3
 BV bnd x219_v0_t3
 BV bnd x220_v0_t3
 BV bnd x221_v1_t3
 BV bnd x222_v1_t3
 BV bnd x223_v1_t3
 BV bnd x224_v1_t3
 BV bnd x225_v1_t3
 BV bnd x226_v1_t3
 BV bnd x227_v2_t3
 BV bnd x228_v2_t3
 BV bnd x229_v2_t3
 BV bnd x230_v2_t3
 BV bnd x231_v2_t3
 BV bnd x232_v2_t3
 BV bnd x233_v2_t3
 BV bnd x234_v2_t3
 BV bnd x235_v3_t3
 BV bnd x236_v3_t3
 BV bnd x237_v3_t3
 BV bnd x238_v3_t3
 BV bnd x239_v3_t3
 BV bnd x240_v3_t3
 BV bnd x241_v3_t3
 BV bnd x242_v4_t3
 BV bnd x243_v4_t3
 BV bnd x244_v4_t3
 BV bnd x245_v4_t3
 BV bnd x246_v4_t3
 BV bnd x247_v4_t3
 BV bnd x248_v4_t3
 BV bnd x249_v5_t3
 BV bnd x250_v5_t3
 BV bnd x251_v5_t3
 BV bnd x252_v5_t3
 BV bnd x253_v5_t3
 BV bnd x254_v6_t3
 BV bnd x255_v6_t3
 BV bnd x256_v6_t3
 BV bnd x257_v6_t3
 BV bnd x258_v6_t3
 BV bnd x259_v6_t3
 BV bnd x260_v6_t3
 BV bnd x261_v7_t3
 BV bnd x262_v7_t3
 BV bnd x263_v7_t3
 BV bnd x264_v7_t3
 BV bnd x265_v7_t3
 BV bnd x266_v7_t3
 BV bnd x267_v7_t3
 BV bnd x268_v7_t3
 BV bnd x269_v7_t3
 BV bnd x270_v7_t3
 BV bnd x271_v8_t3
 BV bnd x272_v8_t3
 BV bnd x273_v8_t3
 BV bnd x274_v8_t3
 BV bnd x275_v8_t3
 BV bnd x276_v8_t3
 BV bnd x277_v8_t3
 BV bnd x278_v8_t3
 BV bnd x279_v8_t3
 BV bnd x280_v0_t0
 BV bnd x281_v0_t0
 BV bnd x282_v0_t0
 BV bnd x283_v0_t0
 BV bnd x284_v0_t0
 BV bnd x285_v1_t0
 BV bnd x286_v1_t0
 BV bnd x287_v1_t0
 BV bnd x288_v1_t0
 BV bnd x289_v1_t0
 BV bnd x290_v2_t0
 BV bnd x291_v2_t0
 BV bnd x292_v2_t0
 BV bnd x293_v2_t0
 BV bnd x294_v2_t0
 BV bnd x295_v3_t0
 BV bnd x296_v3_t0
 BV bnd x297_v3_t0
 BV bnd x298_v3_t0
 BV bnd x299_v3_t0
 BV bnd x300_v4_t0
 BV bnd x301_v4_t0
 BV bnd x302_v4_t0
 BV bnd x303_v4_t0
 BV bnd x304_v4_t0
 BV bnd x305_v5_t0
 BV bnd x306_v5_t0
 BV bnd x307_v5_t0
 BV bnd x308_v5_t0
 BV bnd x309_v5_t0
 BV bnd x310_v6_t0
 BV bnd x311_v6_t0
 BV bnd x312_v6_t0
 BV bnd x313_v6_t0
 BV bnd x314_v6_t0
 BV bnd x315_v7_t0
 BV bnd x316_v7_t0
 BV bnd x317_v7_t0
 BV bnd x318_v7_t0
 BV bnd x319_v7_t0
 BV bnd x320_v8_t0
 BV bnd x321_v8_t0
 BV bnd x322_v8_t0
 BV bnd x323_v8_t0
 BV bnd x324_v8_t0
 BV bnd x325_v0_t1
 BV bnd x326_v0_t1
 BV bnd x327_v0_t1
 BV bnd x328_v0_t1
 BV bnd x329_v0_t1
 BV bnd x330_v1_t1
 BV bnd x331_v1_t1
 BV bnd x332_v1_t1
 BV bnd x333_v1_t1
 BV bnd x334_v1_t1
 BV bnd x335_v2_t1
 BV bnd x336_v2_t1
 BV bnd x337_v2_t1
 BV bnd x338_v2_t1
 BV bnd x339_v2_t1
 BV bnd x340_v3_t1
 BV bnd x341_v3_t1
 BV bnd x342_v3_t1
 BV bnd x343_v3_t1
 BV bnd x344_v3_t1
 BV bnd x345_v4_t1
 BV bnd x346_v4_t1
 BV bnd x347_v4_t1
 BV bnd x348_v4_t1
 BV bnd x349_v4_t1
 BV bnd x350_v5_t1
 BV bnd x351_v5_t1
 BV bnd x352_v5_t1
 BV bnd x353_v5_t1
 BV bnd x354_v5_t1
 BV bnd x355_v6_t1
 BV bnd x356_v6_t1
 BV bnd x357_v6_t1
 BV bnd x358_v6_t1
 BV bnd x359_v6_t1
 BV bnd x360_v7_t1
 BV bnd x361_v7_t1
 BV bnd x362_v7_t1
 BV bnd x363_v7_t1
 BV bnd x364_v7_t1
 BV bnd x365_v8_t1
 BV bnd x366_v8_t1
 BV bnd x367_v8_t1
 BV bnd x368_v8_t1
 BV bnd x369_v8_t1
 BV bnd x370_v0_t2
 BV bnd x371_v0_t2
 BV bnd x372_v0_t2
 BV bnd x373_v0_t2
 BV bnd x374_v0_t2
 BV bnd x375_v1_t2
 BV bnd x376_v1_t2
 BV bnd x377_v1_t2
 BV bnd x378_v1_t2
 BV bnd x379_v1_t2
 BV bnd x380_v2_t2
 BV bnd x381_v2_t2
 BV bnd x382_v2_t2
 BV bnd x383_v2_t2
 BV bnd x384_v2_t2
 BV bnd x385_v3_t2
 BV bnd x386_v3_t2
 BV bnd x387_v3_t2
 BV bnd x388_v3_t2
 BV bnd x389_v3_t2
 BV bnd x390_v4_t2
 BV bnd x391_v4_t2
 BV bnd x392_v4_t2
 BV bnd x393_v4_t2
 BV bnd x394_v4_t2
 BV bnd x395_v5_t2
 BV bnd x396_v5_t2
 BV bnd x397_v5_t2
 BV bnd x398_v5_t2
 BV bnd x399_v5_t2
 BV bnd x400_v6_t2
 BV bnd x401_v6_t2
 BV bnd x402_v6_t2
 BV bnd x403_v6_t2
 BV bnd x404_v6_t2
 BV bnd x405_v7_t2
 BV bnd x406_v7_t2
 BV bnd x407_v7_t2
 BV bnd x408_v7_t2
 BV bnd x409_v7_t2
 BV bnd x410_v8_t2
 BV bnd x411_v8_t2
 BV bnd x412_v8_t2
 BV bnd x413_v8_t2
 BV bnd x414_v8_t2
 BV bnd x415_v0_t3
 BV bnd x416_v0_t3
 BV bnd x417_v0_t3
 BV bnd x418_v0_t3
 BV bnd x419_v0_t3
 BV bnd x420_v1_t3
 BV bnd x421_v1_t3
 BV bnd x422_v1_t3
 BV bnd x423_v1_t3
 BV bnd x424_v1_t3
 BV bnd x425_v2_t3
 BV bnd x426_v2_t3
 BV bnd x427_v2_t3
 BV bnd x428_v2_t3
 BV bnd x429_v2_t3
 BV bnd x430_v3_t3
 BV bnd x431_v3_t3
 BV bnd x432_v3_t3
 BV bnd x433_v3_t3
 BV bnd x434_v3_t3
 BV bnd x435_v4_t3
 BV bnd x436_v4_t3
 BV bnd x437_v4_t3
 BV bnd x438_v4_t3
 BV bnd x439_v4_t3
 BV bnd x440_v5_t3
 BV bnd x441_v5_t3
 BV bnd x442_v5_t3
 BV bnd x443_v5_t3
 BV bnd x444_v5_t3
 BV bnd x445_v6_t3
 BV bnd x446_v6_t3
 BV bnd x447_v6_t3
 BV bnd x448_v6_t3
 BV bnd x449_v6_t3
 BV bnd x450_v7_t3
 BV bnd x451_v7_t3
 BV bnd x452_v7_t3
 BV bnd x453_v7_t3
 BV bnd x454_v7_t3
 BV bnd x455_v8_t3
 BV bnd x456_v8_t3
 BV bnd x457_v8_t3
 BV bnd x458_v8_t3
 BV bnd x459_v8_t3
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
 UP bnd z_t0_7 1.0
 UP bnd z_t0_8 1.0
 UP bnd z_t0_9 1.0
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
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 UP bnd z_t3_5 1.0
 UP bnd z_t3_6 1.0
 UP bnd z_t3_7 1.0
 UP bnd z_t3_8 1.0
 UP bnd z_t3_9 1.0
 BV bnd tot_t3_0
ENDATA
