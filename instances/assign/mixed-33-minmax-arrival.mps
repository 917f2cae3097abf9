NAME mixed-33-minmax-arrival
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x217
 L window_x218
 L window_x219
 L window_x220
 L window_x221
 L window_x222
 L window_x223
 L window_x224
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
 L window_x460
 L window_x461
 L window_x462
 L window_x463
 L window_x464
 L window_x465
 L window_x466
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
 L window_x467
 L window_x468
 L window_x469
 L window_x470
 L window_x471
 L window_x472
 L window_x473
 L window_x474
 L window_x475
 L window_x476
 L window_x477
 L window_x478
 L window_x479
 L window_x480
 L window_x481
 L window_x482
 L window_x483
 L window_x484
 L window_x485
 L window_x486
 L window_x487
 L window_x488
 L window_x489
 L window_x490
 L window_x491
 L window_x492
 L window_x493
 L window_x494
 L window_x495
 L window_x496
 L window_x497
 L window_x498
 L window_x499
 L window_x500
 L window_x501
 L window_x502
 L window_x503
 L window_x504
 L window_x505
 L window_x506
 L window_x507
 L window_x508
 L window_x509
 L window_x510
 L window_x511
 L window_x512
 L window_x513
 L window_x514
 L window_x515
 L window_x516
 L window_x517
 L window_x518
 L window_x519
 L window_x520
 L window_x521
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
 L bottleneck_x460
 L bottleneck_x461
 L bottleneck_x462
 L bottleneck_x463
 L bottleneck_x464
 L bottleneck_x465
 L bottleneck_x466
 L bottleneck_x467
 L bottleneck_x468
 L bottleneck_x469
 L bottleneck_x470
 L bottleneck_x471
 L bottleneck_x472
 L bottleneck_x473
 L bottleneck_x474
 L bottleneck_x475
 L bottleneck_x476
 L bottleneck_x477
 L bottleneck_x478
 L bottleneck_x479
 L bottleneck_x480
 L bottleneck_x481
 L bottleneck_x482
 L bottleneck_x483
 L bottleneck_x484
 L bottleneck_x485
 L bottleneck_x486
 L bottleneck_x487
 L bottleneck_x488
 L bottleneck_x489
 L bottleneck_x490
 L bottleneck_x491
 L bottleneck_x492
 L bottleneck_x493
 L bottleneck_x494
 L bottleneck_x495
 L bottleneck_x496
 L bottleneck_x497
 L bottleneck_x498
 L bottleneck_x499
 L bottleneck_x500
 L bottleneck_x501
 L bottleneck_x502
 L bottleneck_x503
 L bottleneck_x504
 L bottleneck_x505
 L bottleneck_x506
 L bottleneck_x507
 L bottleneck_x508
 L bottleneck_x509
 L bottleneck_x510
 L bottleneck_x511
 L bottleneck_x512
 L bottleneck_x513
 L bottleneck_x514
 L bottleneck_x515
 L bottleneck_x516
 L bottleneck_x517
 L bottleneck_x518
 L bottleneck_x519
 L bottleneck_x520
 L bottleneck_x521
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.09656437387550136
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.12263505306077101
 x1_v0_t0 obj 0.21787209994341
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.19496685994877153
 x2_v0_t0 obj 0.12507561843235998
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.15118194035002105
 x3_v0_t0 obj 0.10425365643712392
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.1348483945145622
 x4_v0_t0 obj 0.11163065752434152
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.11936103569136983
 x5_v0_t0 obj 0.34188811946749065
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.12861985854121116
 x6_v1_t0 obj 0.510163635943026
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.47346081909209736
 x7_v1_t0 obj 0.572256348041871
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.4695378547648163
 x8_v1_t0 obj 0.5308211845182365
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.482190864607999
 x9_v1_t0 obj 0.5800284611035555
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 1.0
 x10_v1_t0 obj 0.7664519318145756
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.9071188939154881
 x11_v2_t0 obj 0.2913002951399632
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x11_v2_t0 bottleneck_x11 0.28263033697809153
 x12_v2_t0 obj 0.30049293103366753
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x12_v2_t0 bottleneck_x12 0.26708820125350996
 x13_v2_t0 obj 0.3002913130933558
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x13_v2_t0 bottleneck_x13 0.3102794495204424
 x14_v2_t0 obj 0.29352186462321533
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.29753080985847397
 x15_v2_t0 obj 0.33723333320270055
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.27483111938437993
 x16_v2_t0 obj 0.35513523089837723
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.3685923958807563
 x17_v2_t0 obj 0.3128160383977567
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.32774450820412104
 x18_v3_t0 obj 0.15904746289481705
 x18_v3_t0 one_v3 1.0
 x18_v3_t0 teammax_t0 1.0
 x18_v3_t0 teammin_t0 -1.0
 x18_v3_t0 slots_t0 -1.0
 x18_v3_t0 window_x18 1.0
 x18_v3_t0 bottleneck_x18 0.43213720704791103
 x19_v3_t0 obj 0.2514064427890977
 x19_v3_t0 one_v3 1.0
 x19_v3_t0 teammax_t0 1.0
 x19_v3_t0 teammin_t0 -1.0
 x19_v3_t0 slots_t0 -1.0
 x19_v3_t0 window_x19 1.0
 x19_v3_t0 bottleneck_x19 0.2834021924345974
 x20_v3_t0 obj 0.2147539751406063
 x20_v3_t0 one_v3 1.0
 x20_v3_t0 teammax_t0 1.0
 x20_v3_t0 teammin_t0 -1.0
 x20_v3_t0 slots_t0 -1.0
 x20_v3_t0 window_x20 1.0
 x20_v3_t0 bottleneck_x20 0.43336714960710315
 x21_v3_t0 obj 0.17651121731351993
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x21_v3_t0 bottleneck_x21 0.4312277973409104
 x22_v3_t0 obj 0.16140287014782229
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.4364820490602652
 x23_v3_t0 obj 0.1708986452836849
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.44297050977217417
 x24_v3_t0 obj 0.19830110059405492
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.4537260973024716
 x25_v4_t0 obj 0.16939403999488442
 x25_v4_t0 one_v4 1.0
 x25_v4_t0 teammax_t0 1.0
 x25_v4_t0 teammin_t0 -1.0
 x25_v4_t0 slots_t0 -1.0
 x25_v4_t0 window_x25 1.0
 x25_v4_t0 bottleneck_x25 0.47215673437096656
 x26_v4_t0 obj 0.3433700025593354
 x26_v4_t0 one_v4 1.0
 x26_v4_t0 teammax_t0 1.0
 x26_v4_t0 teammin_t0 -1.0
 x26_v4_t0 slots_t0 -1.0
 x26_v4_t0 window_x26 1.0
 x26_v4_t0 bottleneck_x26 0.35291722296014855
 x27_v4_t0 obj 0.1907992646382605
 x27_v4_t0 one_v4 1.0
 x27_v4_t0 teammax_t0 1.0
 x27_v4_t0 teammin_t0 -1.0
 x27_v4_t0 slots_t0 -1.0
 x27_v4_t0 window_x27 1.0
 x27_v4_t0 bottleneck_x27 0.4936555095949035
 x28_v4_t0 obj 0.1776776048539962
 x28_v4_t0 one_v4 1.0
 x28_v4_t0 teammax_t0 1.0
 x28_v4_t0 teammin_t0 -1.0
 x28_v4_t0 slots_t0 -1.0
 x28_v4_t0 window_x28 1.0
 x28_v4_t0 bottleneck_x28 0.48244316934882325
 x29_v4_t0 obj 0.17217513854675193
 x29_v4_t0 one_v4 1.0
 x29_v4_t0 teammax_t0 1.0
 x29_v4_t0 teammin_t0 -1.0
 x29_v4_t0 slots_t0 -1.0
 x29_v4_t0 window_x29 1.0
 x29_v4_t0 bottleneck_x29 0.475819031261846
 x30_v4_t0 obj 0.1697967812118842
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.47237851058686897
 x31_v4_t0 obj 0.1729841290124816
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.48095151776024875
 x32_v4_t0 obj 0.1795972690515162
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.4967727310772373
 x33_v4_t0 obj 0.2957121294116925
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.37433397026596804
 x34_v5_t0 obj 0.12110192335729157
 x34_v5_t0 one_v5 1.0
 x34_v5_t0 teammax_t0 1.0
 x34_v5_t0 teammin_t0 -1.0
 x34_v5_t0 slots_t0 -1.0
 x34_v5_t0 window_x34 1.0
 x34_v5_t0 bottleneck_x34 0.17951808762726024
 x35_v5_t0 obj 0.129641946238149
 x35_v5_t0 one_v5 1.0
 x35_v5_t0 teammax_t0 1.0
 x35_v5_t0 teammin_t0 -1.0
 x35_v5_t0 slots_t0 -1.0
 x35_v5_t0 window_x35 1.0
 x35_v5_t0 bottleneck_x35 0.1737956935218056
 x36_v5_t0 obj 0.1190194180736416
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x36_v5_t0 bottleneck_x36 0.18988953033495576
 x37_v5_t0 obj 0.11939053604328405
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x37_v5_t0 bottleneck_x37 0.2001258932791888
 x38_v5_t0 obj 0.12109121606982305
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x38_v5_t0 bottleneck_x38 0.2161472191595099
 x39_v5_t0 obj 0.12554809551137866
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x39_v5_t0 bottleneck_x39 0.24963832605261904
 x40_v5_t0 obj 0.16783155157983234
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.1792647719827367
 x41_v6_t0 obj 0.39119816723105016
 x41_v6_t0 one_v6 1.0
 x41_v6_t0 teammax_t0 1.0
 x41_v6_t0 teammin_t0 -1.0
 x41_v6_t0 slots_t0 -1.0
 x41_v6_t0 window_x41 1.0
 x41_v6_t0 bottleneck_x41 0.36395977163738
 x42_v6_t0 obj 0.4480068982624838
 x42_v6_t0 one_v6 1.0
 x42_v6_t0 teammax_t0 1.0
 x42_v6_t0 teammin_t0 -1.0
 x42_v6_t0 slots_t0 -1.0
 x42_v6_t0 window_x42 1.0
 x42_v6_t0 bottleneck_x42 0.36367251202450496
 x43_v6_t0 obj 0.45331374232730315
 x43_v6_t0 one_v6 1.0
 x43_v6_t0 teammax_t0 1.0
 x43_v6_t0 teammin_t0 -1.0
 x43_v6_t0 slots_t0 -1.0
 x43_v6_t0 window_x43 1.0
 x43_v6_t0 bottleneck_x43 0.3759598410959448
 x44_v6_t0 obj 0.5461669602136553
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x44_v6_t0 bottleneck_x44 0.7904287500168676
 x45_v7_t0 obj 0.14678721753796967
 x45_v7_t0 one_v7 1.0
 x45_v7_t0 teammax_t0 1.0
 x45_v7_t0 teammin_t0 -1.0
 x45_v7_t0 slots_t0 -1.0
 x45_v7_t0 window_x45 1.0
 x45_v7_t0 bottleneck_x45 0.2875401013737471
 x46_v7_t0 obj 0.17185826645490238
 x46_v7_t0 one_v7 1.0
 x46_v7_t0 teammax_t0 1.0
 x46_v7_t0 teammin_t0 -1.0
 x46_v7_t0 slots_t0 -1.0
 x46_v7_t0 window_x46 1.0
 x46_v7_t0 bottleneck_x46 0.27455650316172336
 x47_v7_t0 obj 0.14426053134921257
 x47_v7_t0 one_v7 1.0
 x47_v7_t0 teammax_t0 1.0
 x47_v7_t0 teammin_t0 -1.0
 x47_v7_t0 slots_t0 -1.0
 x47_v7_t0 window_x47 1.0
 x47_v7_t0 bottleneck_x47 0.36903704516023655
 x48_v7_t0 obj 0.1430203904612975
 x48_v7_t0 one_v7 1.0
 x48_v7_t0 teammax_t0 1.0
 x48_v7_t0 teammin_t0 -1.0
 x48_v7_t0 slots_t0 -1.0
 x48_v7_t0 window_x48 1.0
 x48_v7_t0 bottleneck_x48 0.33163659877193913
 x49_v7_t0 obj 0.14300276932052136
 x49_v7_t0 one_v7 1.0
 x49_v7_t0 teammax_t0 1.0
 x49_v7_t0 teammin_t0 -1.0
 x49_v7_t0 slots_t0 -1.0
 x49_v7_t0 window_x49 1.0
 x49_v7_t0 bottleneck_x49 0.3104222578269063
 x50_v7_t0 obj 0.14425032610983846
 x50_v7_t0 one_v7 1.0
 x50_v7_t0 teammax_t0 1.0
 x50_v7_t0 teammin_t0 -1.0
 x50_v7_t0 slots_t0 -1.0
 x50_v7_t0 window_x50 1.0
 x50_v7_t0 bottleneck_x50 0.29546773548129834
 x51_v7_t0 obj 0.15353428799366706
 x51_v7_t0 one_v7 1.0
 x51_v7_t0 teammax_t0 1.0
 x51_v7_t0 teammin_t0 -1.0
 x51_v7_t0 slots_t0 -1.0
 x51_v7_t0 window_x51 1.0
 x51_v7_t0 bottleneck_x51 0.28498521653671827
 x52_v7_t0 obj 0.1809049152051004
 x52_v7_t0 one_v7 1.0
 x52_v7_t0 teammax_t0 1.0
 x52_v7_t0 teammin_t0 -1.0
 x52_v7_t0 slots_t0 -1.0
 x52_v7_t0 window_x52 1.0
 x52_v7_t0 bottleneck_x52 0.298253153071031
 x53_v7_t0 obj 0.3293429337152562
 x53_v7_t0 one_v7 1.0
 x53_v7_t0 teammax_t0 1.0
 x53_v7_t0 teammin_t0 -1.0
 x53_v7_t0 slots_t0 -1.0
 x53_v7_t0 window_x53 1.0
 x53_v7_t0 bottleneck_x53 0.33705507299963033
 x54_v8_t0 obj 0.08602412209054047
 x54_v8_t0 one_v8 1.0
 x54_v8_t0 teammax_t0 1.0
 x54_v8_t0 teammin_t0 -1.0
 x54_v8_t0 slots_t0 -1.0
 x54_v8_t0 window_x54 1.0
 x54_v8_t0 bottleneck_x54 0.118635231900783
 x55_v8_t0 obj 0.16991337824642472
 x55_v8_t0 one_v8 1.0
 x55_v8_t0 teammax_t0 1.0
 x55_v8_t0 teammin_t0 -1.0
 x55_v8_t0 slots_t0 -1.0
 x55_v8_t0 window_x55 1.0
 x55_v8_t0 bottleneck_x55 0.19813244346776893
 x56_v8_t0 obj 0.09623625035224968
 x56_v8_t0 one_v8 1.0
 x56_v8_t0 teammax_t0 1.0
 x56_v8_t0 teammin_t0 -1.0
 x56_v8_t0 slots_t0 -1.0
 x56_v8_t0 window_x56 1.0
 x56_v8_t0 bottleneck_x56 0.13812520812622367
 x57_v8_t0 obj 0.08814760424126579
 x57_v8_t0 one_v8 1.0
 x57_v8_t0 teammax_t0 1.0
 x57_v8_t0 teammin_t0 -1.0
 x57_v8_t0 slots_t0 -1.0
 x57_v8_t0 window_x57 1.0
 x57_v8_t0 bottleneck_x57 0.1269155234262486
 x58_v8_t0 obj 0.09827385032805233
 x58_v8_t0 one_v8 1.0
 x58_v8_t0 teammax_t0 1.0
 x58_v8_t0 teammin_t0 -1.0
 x58_v8_t0 slots_t0 -1.0
 x58_v8_t0 window_x58 1.0
 x58_v8_t0 bottleneck_x58 0.11671186832325584
 x59_v8_t0 obj 0.16718475190563162
 x59_v8_t0 one_v8 1.0
 x59_v8_t0 teammax_t0 1.0
 x59_v8_t0 teammin_t0 -1.0
 x59_v8_t0 slots_t0 -1.0
 x59_v8_t0 window_x59 1.0
 x59_v8_t0 bottleneck_x59 0.12499531459907566
 x60_v9_t0 obj 0.6550668912082803
 x60_v9_t0 one_v9 1.0
 x60_v9_t0 teammax_t0 1.0
 x60_v9_t0 teammin_t0 -1.0
 x60_v9_t0 slots_t0 -1.0
 x60_v9_t0 window_x60 1.0
 x60_v9_t0 bottleneck_x60 0.21448887319946777
 x61_v9_t0 obj 0.7809890182364738
 x61_v9_t0 one_v9 1.0
 x61_v9_t0 teammax_t0 1.0
 x61_v9_t0 teammin_t0 -1.0
 x61_v9_t0 slots_t0 -1.0
 x61_v9_t0 window_x61 1.0
 x61_v9_t0 bottleneck_x61 0.2076311380683973
 x62_v9_t0 obj 0.6589489897733772
 x62_v9_t0 one_v9 1.0
 x62_v9_t0 teammax_t0 1.0
 x62_v9_t0 teammin_t0 -1.0
 x62_v9_t0 slots_t0 -1.0
 x62_v9_t0 window_x62 1.0
 x62_v9_t0 bottleneck_x62 0.21438796174193378
 x63_v9_t0 obj 0.6548307982104156
 x63_v9_t0 one_v9 1.0
 x63_v9_t0 teammax_t0 1.0
 x63_v9_t0 teammin_t0 -1.0
 x63_v9_t0 slots_t0 -1.0
 x63_v9_t0 window_x63 1.0
 x63_v9_t0 bottleneck_x63 0.2145081134645828
 x64_v9_t0 obj 0.5110456009368224
 x64_v9_t0 one_v9 1.0
 x64_v9_t0 teammax_t0 1.0
 x64_v9_t0 teammin_t0 -1.0
 x64_v9_t0 slots_t0 -1.0
 x64_v9_t0 window_x64 1.0
 x64_v9_t0 bottleneck_x64 0.2179676702792522
 x65_v10_t0 obj 0.028379480125950766
 x65_v10_t0 one_v10 1.0
 x65_v10_t0 teammax_t0 1.0
 x65_v10_t0 teammin_t0 -1.0
 x65_v10_t0 slots_t0 -1.0
 x65_v10_t0 window_x65 1.0
 x65_v10_t0 bottleneck_x65 0.02949067024518323
 x66_v10_t0 obj 0.02802962554001124
 x66_v10_t0 one_v10 1.0
 x66_v10_t0 teammax_t0 1.0
 x66_v10_t0 teammin_t0 -1.0
 x66_v10_t0 slots_t0 -1.0
 x66_v10_t0 window_x66 1.0
 x66_v10_t0 bottleneck_x66 0.03568544236149669
 x67_v10_t0 obj 0.028486666063792764
 x67_v10_t0 one_v10 1.0
 x67_v10_t0 teammax_t0 1.0
 x67_v10_t0 teammin_t0 -1.0
 x67_v10_t0 slots_t0 -1.0
 x67_v10_t0 window_x67 1.0
 x67_v10_t0 bottleneck_x67 0.045715318045305986
 x68_v10_t0 obj 0.03310084785278444
 x68_v10_t0 one_v10 1.0
 x68_v10_t0 teammax_t0 1.0
 x68_v10_t0 teammin_t0 -1.0
 x68_v10_t0 slots_t0 -1.0
 x68_v10_t0 window_x68 1.0
 x68_v10_t0 bottleneck_x68 0.04643238016974489
 x69_v10_t0 obj 0.030789479254597137
 x69_v10_t0 one_v10 1.0
 x69_v10_t0 teammax_t0 1.0
 x69_v10_t0 teammin_t0 -1.0
 x69_v10_t0 slots_t0 -1.0
 x69_v10_t0 window_x69 1.0
 x69_v10_t0 bottleneck_x69 0.03469098295791888
 x70_v0_t1 obj 0.3185293228676832
 x70_v0_t1 one_v0 1.0
 x70_v0_t1 teammax_t1 1.0
 x70_v0_t1 teammin_t1 -1.0
 x70_v0_t1 slots_t1 -1.0
 x70_v0_t1 window_x70 1.0
 x70_v0_t1 bottleneck_x70 0.5821028942794918
 x71_v0_t1 obj 0.4286800563901336
 x71_v0_t1 one_v0 1.0
 x71_v0_t1 teammax_t1 1.0
 x71_v0_t1 teammin_t1 -1.0
 x71_v0_t1 slots_t1 -1.0
 x71_v0_t1 window_x71 1.0
 x71_v0_t1 bottleneck_x71 0.4087624058424485
 x72_v0_t1 obj 0.38815464897826113
 x72_v0_t1 one_v0 1.0
 x72_v0_t1 teammax_t1 1.0
 x72_v0_t1 teammin_t1 -1.0
 x72_v0_t1 slots_t1 -1.0
 x72_v0_t1 window_x72 1.0
 x72_v0_t1 bottleneck_x72 0.43140941230211866
 x73_v0_t1 obj 0.32996631786964575
 x73_v0_t1 one_v0 1.0
 x73_v0_t1 teammax_t1 1.0
 x73_v0_t1 teammin_t1 -1.0
 x73_v0_t1 slots_t1 -1.0
 x73_v0_t1 window_x73 1.0
 x73_v0_t1 bottleneck_x73 0.584189203873954
 x74_v0_t1 obj 0.31284868228145296
 x74_v0_t1 one_v0 1.0
 x74_v0_t1 teammax_t1 1.0
 x74_v0_t1 teammin_t1 -1.0
 x74_v0_t1 slots_t1 -1.0
 x74_v0_t1 window_x74 1.0
 x74_v0_t1 bottleneck_x74 0.591577883881463
 x75_v0_t1 obj 0.3121427672913158
 x75_v0_t1 one_v0 1.0
 x75_v0_t1 teammax_t1 1.0
 x75_v0_t1 teammin_t1 -1.0
 x75_v0_t1 slots_t1 -1.0
 x75_v0_t1 window_x75 1.0
 x75_v0_t1 bottleneck_x75 0.6029231918866063
 x76_v0_t1 obj 0.3133260601821467
 x76_v0_t1 one_v0 1.0
 x76_v0_t1 teammax_t1 1.0
 x76_v0_t1 teammin_t1 -1.0
 x76_v0_t1 slots_t1 -1.0
 x76_v0_t1 window_x76 1.0
 x76_v0_t1 bottleneck_x76 0.6256223526077554
 x77_v0_t1 obj 0.691102460179434
 x77_v0_t1 one_v0 1.0
 x77_v0_t1 teammax_t1 1.0
 x77_v0_t1 teammin_t1 -1.0
 x77_v0_t1 slots_t1 -1.0
 x77_v0_t1 window_x77 1.0
 x77_v0_t1 bottleneck_x77 0.4192032462916008
 x78_v0_t1 obj 0.43039567757588526
 x78_v0_t1 one_v0 1.0
 x78_v0_t1 teammax_t1 1.0
 x78_v0_t1 teammin_t1 -1.0
 x78_v0_t1 slots_t1 -1.0
 x78_v0_t1 window_x78 1.0
 x78_v0_t1 bottleneck_x78 0.41630571256460025
 x79_v0_t1 obj 0.3979520808849973
 x79_v0_t1 one_v0 1.0
 x79_v0_t1 teammax_t1 1.0
 x79_v0_t1 teammin_t1 -1.0
 x79_v0_t1 slots_t1 -1.0
 x79_v0_t1 window_x79 1.0
 x79_v0_t1 bottleneck_x79 0.42112772701637136
 x80_v1_t1 obj 0.16815391943834931
 x80_v1_t1 one_v1 1.0
 x80_v1_t1 teammax_t1 1.0
 x80_v1_t1 teammin_t1 -1.0
 x80_v1_t1 slots_t1 -1.0
 x80_v1_t1 window_x80 1.0
 x80_v1_t1 bottleneck_x80 0.09743645921714386
 x81_v1_t1 obj 0.2740006991579506
 x81_v1_t1 one_v1 1.0
 x81_v1_t1 teammax_t1 1.0
 x81_v1_t1 teammin_t1 -1.0
 x81_v1_t1 slots_t1 -1.0
 x81_v1_t1 window_x81 1.0
 x81_v1_t1 bottleneck_x81 0.11858284842964693
 x82_v1_t1 obj 0.4543793948408794
 x82_v1_t1 one_v1 1.0
 x82_v1_t1 teammax_t1 1.0
 x82_v1_t1 teammin_t1 -1.0
 x82_v1_t1 slots_t1 -1.0
 x82_v1_t1 window_x82 1.0
 x82_v1_t1 bottleneck_x82 0.13495429328350228
 x83_v1_t1 obj 0.22773539446809257
 x83_v1_t1 one_v1 1.0
 x83_v1_t1 teammax_t1 1.0
 x83_v1_t1 teammin_t1 -1.0
 x83_v1_t1 slots_t1 -1.0
 x83_v1_t1 window_x83 1.0
 x83_v1_t1 bottleneck_x83 0.11197662531618613
 x84_v1_t1 obj 0.2033927807089193
 x84_v1_t1 one_v1 1.0
 x84_v1_t1 teammax_t1 1.0
 x84_v1_t1 teammin_t1 -1.0
 x84_v1_t1 slots_t1 -1.0
 x84_v1_t1 window_x84 1.0
 x84_v1_t1 bottleneck_x84 0.1059983393044212
 x85_v2_t1 obj 0.3381819721908139
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x85_v2_t1 bottleneck_x85 0.22208755799766836
 x86_v2_t1 obj 0.3398027615008728
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x86_v2_t1 bottleneck_x86 0.23058488886587208
 x87_v2_t1 obj 0.35948252601107533
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x87_v2_t1 bottleneck_x87 0.25890512248786385
 x88_v2_t1 obj 0.4006183303031996
 x88_v2_t1 one_v2 1.0
 x88_v2_t1 teammax_t1 1.0
 x88_v2_t1 teammin_t1 -1.0
 x88_v2_t1 slots_t1 -1.0
 x88_v2_t1 window_x88 1.0
 x88_v2_t1 bottleneck_x88 0.3014431107593854
 x89_v2_t1 obj 0.4080058906702835
 x89_v2_t1 one_v2 1.0
 x89_v2_t1 teammax_t1 1.0
 x89_v2_t1 teammin_t1 -1.0
 x89_v2_t1 slots_t1 -1.0
 x89_v2_t1 window_x89 1.0
 x89_v2_t1 bottleneck_x89 0.22726558481669024
 x90_v2_t1 obj 0.3519184706556255
 x90_v2_t1 one_v2 1.0
 x90_v2_t1 teammax_t1 1.0
 x90_v2_t1 teammin_t1 -1.0
 x90_v2_t1 slots_t1 -1.0
 x90_v2_t1 window_x90 1.0
 x90_v2_t1 bottleneck_x90 0.21948101668313574
 x91_v3_t1 obj 0.15356770089276867
 x91_v3_t1 one_v3 1.0
 x91_v3_t1 teammax_t1 1.0
 x91_v3_t1 teammin_t1 -1.0
 x91_v3_t1 slots_t1 -1.0
 x91_v3_t1 window_x91 1.0
 x91_v3_t1 bottleneck_x91 0.1023099841640447
 x92_v3_t1 obj 0.21219404474114167
 x92_v3_t1 one_v3 1.0
 x92_v3_t1 teammax_t1 1.0
 x92_v3_t1 teammin_t1 -1.0
 x92_v3_t1 slots_t1 -1.0
 x92_v3_t1 window_x92 1.0
 x92_v3_t1 bottleneck_x92 0.1153337822525292
 x93_v3_t1 obj 0.18477709705697154
 x93_v3_t1 one_v3 1.0
 x93_v3_t1 teammax_t1 1.0
 x93_v3_t1 teammin_t1 -1.0
 x93_v3_t1 slots_t1 -1.0
 x93_v3_t1 window_x93 1.0
 x93_v3_t1 bottleneck_x93 0.10706767785426852
 x94_v3_t1 obj 0.14902484592867285
 x94_v3_t1 one_v3 1.0
 x94_v3_t1 teammax_t1 1.0
 x94_v3_t1 teammin_t1 -1.0
 x94_v3_t1 slots_t1 -1.0
 x94_v3_t1 window_x94 1.0
 x94_v3_t1 bottleneck_x94 0.10588426659851828
 x95_v3_t1 obj 0.16757233453586926
 x95_v3_t1 one_v3 1.0
 x95_v3_t1 teammax_t1 1.0
 x95_v3_t1 teammin_t1 -1.0
 x95_v3_t1 slots_t1 -1.0
 x95_v3_t1 window_x95 1.0
 x95_v3_t1 bottleneck_x95 0.12182909846523549
 x96_v4_t1 obj 0.29065621651828755
 x96_v4_t1 one_v4 1.0
 x96_v4_t1 teammax_t1 1.0
 x96_v4_t1 teammin_t1 -1.0
 x96_v4_t1 slots_t1 -1.0
 x96_v4_t1 window_x96 1.0
 x96_v4_t1 bottleneck_x96 0.2541694088181305
 x97_v4_t1 obj 0.3043430826968585
 x97_v4_t1 one_v4 1.0
 x97_v4_t1 teammax_t1 1.0
 x97_v4_t1 teammin_t1 -1.0
 x97_v4_t1 slots_t1 -1.0
 x97_v4_t1 window_x97 1.0
 x97_v4_t1 bottleneck_x97 0.24856161453711367
 x98_v4_t1 obj 0.3300876967845319
 x98_v4_t1 one_v4 1.0
 x98_v4_t1 teammax_t1 1.0
 x98_v4_t1 teammin_t1 -1.0
 x98_v4_t1 slots_t1 -1.0
 x98_v4_t1 window_x98 1.0
 x98_v4_t1 bottleneck_x98 0.3696202878548855
 x99_v4_t1 obj 0.2995670898516125
 x99_v4_t1 one_v4 1.0
 x99_v4_t1 teammax_t1 1.0
 x99_v4_t1 teammin_t1 -1.0
 x99_v4_t1 slots_t1 -1.0
 x99_v4_t1 window_x99 1.0
 x99_v4_t1 bottleneck_x99 0.3043439153284764
 x100_v4_t1 obj 0.2934690277002485
 x100_v4_t1 one_v4 1.0
 x100_v4_t1 teammax_t1 1.0
 x100_v4_t1 teammin_t1 -1.0
 x100_v4_t1 slots_t1 -1.0
 x100_v4_t1 window_x100 1.0
 x100_v4_t1 bottleneck_x100 0.28026610898061804
 x101_v4_t1 obj 0.2901404632315015
 x101_v4_t1 one_v4 1.0
 x101_v4_t1 teammax_t1 1.0
 x101_v4_t1 teammin_t1 -1.0
 x101_v4_t1 slots_t1 -1.0
 x101_v4_t1 window_x101 1.0
 x101_v4_t1 bottleneck_x101 0.2631368034866604
 x102_v4_t1 obj 0.3036454550518532
 x102_v4_t1 one_v4 1.0
 x102_v4_t1 teammax_t1 1.0
 x102_v4_t1 teammin_t1 -1.0
 x102_v4_t1 slots_t1 -1.0
 x102_v4_t1 window_x102 1.0
 x102_v4_t1 bottleneck_x102 0.25144883645885824
 x103_v4_t1 obj 0.3447554836636039
 x103_v4_t1 one_v4 1.0
 x103_v4_t1 teammax_t1 1.0
 x103_v4_t1 teammin_t1 -1.0
 x103_v4_t1 slots_t1 -1.0
 x103_v4_t1 window_x103 1.0
 x103_v4_t1 bottleneck_x103 0.26088323707157945
 x104_v5_t1 obj 0.3360706388107725
 x104_v5_t1 one_v5 1.0
 x104_v5_t1 teammax_t1 1.0
 x104_v5_t1 teammin_t1 -1.0
 x104_v5_t1 slots_t1 -1.0
 x104_v5_t1 window_x104 1.0
 x104_v5_t1 bottleneck_x104 0.6249864654422647
 x105_v5_t1 obj 0.44656088742880273
 x105_v5_t1 one_v5 1.0
 x105_v5_t1 teammax_t1 1.0
 x105_v5_t1 teammin_t1 -1.0
 x105_v5_t1 slots_t1 -1.0
 x105_v5_t1 window_x105 1.0
 x105_v5_t1 bottleneck_x105 0.48624155469840846
 x106_v5_t1 obj 0.33441684075980693
 x106_v5_t1 one_v5 1.0
 x106_v5_t1 teammax_t1 1.0
 x106_v5_t1 teammin_t1 -1.0
 x106_v5_t1 slots_t1 -1.0
 x106_v5_t1 window_x106 1.0
 x106_v5_t1 bottleneck_x106 0.6270307629879621
 x107_v5_t1 obj 0.33482652243049804
 x107_v5_t1 one_v5 1.0
 x107_v5_t1 teammax_t1 1.0
 x107_v5_t1 teammin_t1 -1.0
 x107_v5_t1 slots_t1 -1.0
 x107_v5_t1 window_x107 1.0
 x107_v5_t1 bottleneck_x107 0.632087000599774
 x108_v5_t1 obj 0.3378063968028205
 x108_v5_t1 one_v5 1.0
 x108_v5_t1 teammax_t1 1.0
 x108_v5_t1 teammin_t1 -1.0
 x108_v5_t1 slots_t1 -1.0
 x108_v5_t1 window_x108 1.0
 x108_v5_t1 bottleneck_x108 0.6462614853463912
 x109_v5_t1 obj 0.35795272365950515
 x109_v5_t1 one_v5 1.0
 x109_v5_t1 teammax_t1 1.0
 x109_v5_t1 teammin_t1 -1.0
 x109_v5_t1 slots_t1 -1.0
 x109_v5_t1 window_x109 1.0
 x109_v5_t1 bottleneck_x109 0.6867454237652324
 x110_v5_t1 obj 0.4576782109505092
 x110_v5_t1 one_v5 1.0
 x110_v5_t1 teammax_t1 1.0
 x110_v5_t1 teammin_t1 -1.0
 x110_v5_t1 slots_t1 -1.0
 x110_v5_t1 window_x110 1.0
 x110_v5_t1 bottleneck_x110 0.7076987748546671
 x111_v5_t1 obj 0.36850418906151444
 x111_v5_t1 one_v5 1.0
 x111_v5_t1 teammax_t1 1.0
 x111_v5_t1 teammin_t1 -1.0
 x111_v5_t1 slots_t1 -1.0
 x111_v5_t1 window_x111 1.0
 x111_v5_t1 bottleneck_x111 0.6600301391687664
 x112_v5_t1 obj 0.35247793657267307
 x112_v5_t1 one_v5 1.0
 x112_v5_t1 teammax_t1 1.0
 x112_v5_t1 teammin_t1 -1.0
 x112_v5_t1 slots_t1 -1.0
 x112_v5_t1 window_x112 1.0
 x112_v5_t1 bottleneck_x112 0.6434354928170787
 x113_v5_t1 obj 0.34523167147367323
 x113_v5_t1 one_v5 1.0
 x113_v5_t1 teammax_t1 1.0
 x113_v5_t1 teammin_t1 -1.0
 x113_v5_t1 slots_t1 -1.0
 x113_v5_t1 window_x113 1.0
 x113_v5_t1 bottleneck_x113 0.6342637357081189
 x114_v6_t1 obj 0.19079439058386083
 x114_v6_t1 one_v6 1.0
 x114_v6_t1 teammax_t1 1.0
 x114_v6_t1 teammin_t1 -1.0
 x114_v6_t1 slots_t1 -1.0
 x114_v6_t1 window_x114 1.0
 x114_v6_t1 bottleneck_x114 0.1016209967454301
 x115_v6_t1 obj 0.21891454921049935
 x115_v6_t1 one_v6 1.0
 x115_v6_t1 teammax_t1 1.0
 x115_v6_t1 teammin_t1 -1.0
 x115_v6_t1 slots_t1 -1.0
 x115_v6_t1 window_x115 1.0
 x115_v6_t1 bottleneck_x115 0.10761748931034722
 x116_v6_t1 obj 0.3496084691055157
 x116_v6_t1 one_v6 1.0
 x116_v6_t1 teammax_t1 1.0
 x116_v6_t1 teammin_t1 -1.0
 x116_v6_t1 slots_t1 -1.0
 x116_v6_t1 window_x116 1.0
 x116_v6_t1 bottleneck_x116 0.12322574500531701
 x117_v6_t1 obj 0.29211685256720626
 x117_v6_t1 one_v6 1.0
 x117_v6_t1 teammax_t1 1.0
 x117_v6_t1 teammin_t1 -1.0
 x117_v6_t1 slots_t1 -1.0
 x117_v6_t1 window_x117 1.0
 x117_v6_t1 bottleneck_x117 0.11254790148661159
 x118_v6_t1 obj 0.2222353881921271
 x118_v6_t1 one_v6 1.0
 x118_v6_t1 teammax_t1 1.0
 x118_v6_t1 teammin_t1 -1.0
 x118_v6_t1 slots_t1 -1.0
 x118_v6_t1 window_x118 1.0
 x118_v6_t1 bottleneck_x118 0.10427032540599965
 x119_v7_t1 obj 0.38144642038104004
 x119_v7_t1 one_v7 1.0
 x119_v7_t1 teammax_t1 1.0
 x119_v7_t1 teammin_t1 -1.0
 x119_v7_t1 slots_t1 -1.0
 x119_v7_t1 window_x119 1.0
 x119_v7_t1 bottleneck_x119 0.5540491081341914
 x120_v7_t1 obj 0.5220177102256802
 x120_v7_t1 one_v7 1.0
 x120_v7_t1 teammax_t1 1.0
 x120_v7_t1 teammin_t1 -1.0
 x120_v7_t1 slots_t1 -1.0
 x120_v7_t1 window_x120 1.0
 x120_v7_t1 bottleneck_x120 0.49942668587361205
 x121_v7_t1 obj 0.3756675417215792
 x121_v7_t1 one_v7 1.0
 x121_v7_t1 teammax_t1 1.0
 x121_v7_t1 teammin_t1 -1.0
 x121_v7_t1 slots_t1 -1.0
 x121_v7_t1 window_x121 1.0
 x121_v7_t1 bottleneck_x121 0.5634612617744463
 x122_v7_t1 obj 0.37062206498944095
 x122_v7_t1 one_v7 1.0
 x122_v7_t1 teammax_t1 1.0
 x122_v7_t1 teammin_t1 -1.0
 x122_v7_t1 slots_t1 -1.0
 x122_v7_t1 window_x122 1.0
 x122_v7_t1 bottleneck_x122 0.5885662647314448
 x123_v7_t1 obj 0.3700519865243374
 x123_v7_t1 one_v7 1.0
 x123_v7_t1 teammax_t1 1.0
 x123_v7_t1 teammin_t1 -1.0
 x123_v7_t1 slots_t1 -1.0
 x123_v7_t1 window_x123 1.0
 x123_v7_t1 bottleneck_x123 0.6084746085152201
 x124_v7_t1 obj 0.36958193274707085
 x124_v7_t1 one_v7 1.0
 x124_v7_t1 teammax_t1 1.0
 x124_v7_t1 teammin_t1 -1.0
 x124_v7_t1 slots_t1 -1.0
 x124_v7_t1 window_x124 1.0
 x124_v7_t1 bottleneck_x124 0.6467510352752346
 x125_v7_t1 obj 0.4908667679171717
 x125_v7_t1 one_v7 1.0
 x125_v7_t1 teammax_t1 1.0
 x125_v7_t1 teammin_t1 -1.0
 x125_v7_t1 slots_t1 -1.0
 x125_v7_t1 window_x125 1.0
 x125_v7_t1 bottleneck_x125 0.5181588469302854
 x126_v7_t1 obj 0.4587829858953981
 x126_v7_t1 one_v7 1.0
 x126_v7_t1 teammax_t1 1.0
 x126_v7_t1 teammin_t1 -1.0
 x126_v7_t1 slots_t1 -1.0
 x126_v7_t1 window_x126 1.0
 x126_v7_t1 bottleneck_x126 0.550286532439499
 x127_v7_t1 obj 0.41202501275156594
 x127_v7_t1 one_v7 1.0
 x127_v7_t1 teammax_t1 1.0
 x127_v7_t1 teammin_t1 -1.0
 x127_v7_t1 slots_t1 -1.0
 x127_v7_t1 window_x127 1.0
 x127_v7_t1 bottleneck_x127 0.5474655083860647
 x128_v8_t1 obj 0.2640874766159358
 x128_v8_t1 one_v8 1.0
 x128_v8_t1 teammax_t1 1.0
 x128_v8_t1 teammin_t1 -1.0
 x128_v8_t1 slots_t1 -1.0
 x128_v8_t1 window_x128 1.0
 x128_v8_t1 bottleneck_x128 0.45464492915284815
 x129_v8_t1 obj 0.3361954768557453
 x129_v8_t1 one_v8 1.0
 x129_v8_t1 teammax_t1 1.0
 x129_v8_t1 teammin_t1 -1.0
 x129_v8_t1 slots_t1 -1.0
 x129_v8_t1 window_x129 1.0
 x129_v8_t1 bottleneck_x129 0.33231346289961045
 x130_v8_t1 obj 0.2805825314380745
 x130_v8_t1 one_v8 1.0
 x130_v8_t1 teammax_t1 1.0
 x130_v8_t1 teammin_t1 -1.0
 x130_v8_t1 slots_t1 -1.0
 x130_v8_t1 window_x130 1.0
 x130_v8_t1 bottleneck_x130 0.4566553180136676
 x131_v8_t1 obj 0.2609786387652177
 x131_v8_t1 one_v8 1.0
 x131_v8_t1 teammax_t1 1.0
 x131_v8_t1 teammin_t1 -1.0
 x131_v8_t1 slots_t1 -1.0
 x131_v8_t1 window_x131 1.0
 x131_v8_t1 bottleneck_x131 0.4582751627559658
 x132_v8_t1 obj 0.25888976334016855
 x132_v8_t1 one_v8 1.0
 x132_v8_t1 teammax_t1 1.0
 x132_v8_t1 teammin_t1 -1.0
 x132_v8_t1 slots_t1 -1.0
 x132_v8_t1 window_x132 1.0
 x132_v8_t1 bottleneck_x132 0.4662469137690313
 x133_v8_t1 obj 0.2573533186482213
 x133_v8_t1 one_v8 1.0
 x133_v8_t1 teammax_t1 1.0
 x133_v8_t1 teammin_t1 -1.0
 x133_v8_t1 slots_t1 -1.0
 x133_v8_t1 window_x133 1.0
 x133_v8_t1 bottleneck_x133 0.4801049335449783
 x134_v8_t1 obj 0.2585766824705334
 x134_v8_t1 one_v8 1.0
 x134_v8_t1 teammax_t1 1.0
 x134_v8_t1 teammin_t1 -1.0
 x134_v8_t1 slots_t1 -1.0
 x134_v8_t1 window_x134 1.0
 x134_v8_t1 bottleneck_x134 0.5122506595591182
 x135_v8_t1 obj 0.4339184786476781
 x135_v8_t1 one_v8 1.0
 x135_v8_t1 teammax_t1 1.0
 x135_v8_t1 teammin_t1 -1.0
 x135_v8_t1 slots_t1 -1.0
 x135_v8_t1 window_x135 1.0
 x135_v8_t1 bottleneck_x135 0.42769155985352325
 x136_v8_t1 obj 0.36812477777913244
 x136_v8_t1 one_v8 1.0
 x136_v8_t1 teammax_t1 1.0
 x136_v8_t1 teammin_t1 -1.0
 x136_v8_t1 slots_t1 -1.0
 x136_v8_t1 window_x136 1.0
 x136_v8_t1 bottleneck_x136 0.3373629348225956
 x137_v8_t1 obj 0.33312434705516725
 x137_v8_t1 one_v8 1.0
 x137_v8_t1 teammax_t1 1.0
 x137_v8_t1 teammin_t1 -1.0
 x137_v8_t1 slots_t1 -1.0
 x137_v8_t1 window_x137 1.0
 x137_v8_t1 bottleneck_x137 0.33615912345511856
 x138_v8_t1 obj 0.3228818934712852
 x138_v8_t1 one_v8 1.0
 x138_v8_t1 teammax_t1 1.0
 x138_v8_t1 teammin_t1 -1.0
 x138_v8_t1 slots_t1 -1.0
 x138_v8_t1 window_x138 1.0
 x138_v8_t1 bottleneck_x138 0.33894072133952435
 x139_v8_t1 obj 0.3216837599638963
 x139_v8_t1 one_v8 1.0
 x139_v8_t1 teammax_t1 1.0
 x139_v8_t1 teammin_t1 -1.0
 x139_v8_t1 slots_t1 -1.0
 x139_v8_t1 window_x139 1.0
 x139_v8_t1 bottleneck_x139 0.34849154520964426
 x140_v9_t1 obj 0.8596727916080472
 x140_v9_t1 one_v9 1.0
 x140_v9_t1 teammax_t1 1.0
 x140_v9_t1 teammin_t1 -1.0
 x140_v9_t1 slots_t1 -1.0
 x140_v9_t1 window_x140 1.0
 x140_v9_t1 bottleneck_x140 0.17207791637518652
 x141_v9_t1 obj 0.831317894720044
 x141_v9_t1 one_v9 1.0
 x141_v9_t1 teammax_t1 1.0
 x141_v9_t1 teammin_t1 -1.0
 x141_v9_t1 slots_t1 -1.0
 x141_v9_t1 window_x141 1.0
 x141_v9_t1 bottleneck_x141 0.17234621989176235
 x142_v9_t1 obj 1.0
 x142_v9_t1 one_v9 1.0
 x142_v9_t1 teammax_t1 1.0
 x142_v9_t1 teammin_t1 -1.0
 x142_v9_t1 slots_t1 -1.0
 x142_v9_t1 window_x142 1.0
 x142_v9_t1 bottleneck_x142 0.17101229321781403
 x143_v9_t1 obj 0.6544889748732541
 x143_v9_t1 one_v9 1.0
 x143_v9_t1 teammax_t1 1.0
 x143_v9_t1 teammin_t1 -1.0
 x143_v9_t1 slots_t1 -1.0
 x143_v9_t1 window_x143 1.0
 x143_v9_t1 bottleneck_x143 0.17446705311148816
 x144_v9_t1 obj 0.8707749709360959
 x144_v9_t1 one_v9 1.0
 x144_v9_t1 teammax_t1 1.0
 x144_v9_t1 teammin_t1 -1.0
 x144_v9_t1 slots_t1 -1.0
 x144_v9_t1 window_x144 1.0
 x144_v9_t1 bottleneck_x144 0.17197546156579904
 x145_v10_t1 obj 0.4486730080378066
 x145_v10_t1 one_v10 1.0
 x145_v10_t1 teammax_t1 1.0
 x145_v10_t1 teammin_t1 -1.0
 x145_v10_t1 slots_t1 -1.0
 x145_v10_t1 window_x145 1.0
 x145_v10_t1 bottleneck_x145 0.4822863078977425
 x146_v10_t1 obj 0.5772580325819178
 x146_v10_t1 one_v10 1.0
 x146_v10_t1 teammax_t1 1.0
 x146_v10_t1 teammin_t1 -1.0
 x146_v10_t1 slots_t1 -1.0
 x146_v10_t1 window_x146 1.0
 x146_v10_t1 bottleneck_x146 0.40031458643285867
 x147_v10_t1 obj 0.44853944433349985
 x147_v10_t1 one_v10 1.0
 x147_v10_t1 teammax_t1 1.0
 x147_v10_t1 teammin_t1 -1.0
 x147_v10_t1 slots_t1 -1.0
 x147_v10_t1 window_x147 1.0
 x147_v10_t1 bottleneck_x147 0.4829513784368941
 x148_v10_t1 obj 0.4609145538780076
 x148_v10_t1 one_v10 1.0
 x148_v10_t1 teammax_t1 1.0
 x148_v10_t1 teammin_t1 -1.0
 x148_v10_t1 slots_t1 -1.0
 x148_v10_t1 window_x148 1.0
 x148_v10_t1 bottleneck_x148 0.5170975047917766
 x149_v10_t1 obj 0.4517788651859886
 x149_v10_t1 one_v10 1.0
 x149_v10_t1 teammax_t1 1.0
 x149_v10_t1 teammin_t1 -1.0
 x149_v10_t1 slots_t1 -1.0
 x149_v10_t1 window_x149 1.0
 x149_v10_t1 bottleneck_x149 0.49808159770464533
 x150_v0_t2 obj 0.020804006963998624
 x150_v0_t2 one_v0 1.0
 x150_v0_t2 teammax_t2 1.0
 x150_v0_t2 teammin_t2 -1.0
 x150_v0_t2 slots_t2 -1.0
 x150_v0_t2 window_x150 1.0
 x150_v0_t2 bottleneck_x150 0.07486812641253864
 x151_v0_t2 obj 0.03606329759288599
 x151_v0_t2 one_v0 1.0
 x151_v0_t2 teammax_t2 1.0
 x151_v0_t2 teammin_t2 -1.0
 x151_v0_t2 slots_t2 -1.0
 x151_v0_t2 window_x151 1.0
 x151_v0_t2 bottleneck_x151 0.15435636932188485
 x152_v0_t2 obj 0.02388246963712672
 x152_v0_t2 one_v0 1.0
 x152_v0_t2 teammax_t2 1.0
 x152_v0_t2 teammin_t2 -1.0
 x152_v0_t2 slots_t2 -1.0
 x152_v0_t2 window_x152 1.0
 x152_v0_t2 bottleneck_x152 0.11148030624554633
 x153_v0_t2 obj 0.02064336742345423
 x153_v0_t2 one_v0 1.0
 x153_v0_t2 teammax_t2 1.0
 x153_v0_t2 teammin_t2 -1.0
 x153_v0_t2 slots_t2 -1.0
 x153_v0_t2 window_x153 1.0
 x153_v0_t2 bottleneck_x153 0.09291939233355972
 x154_v0_t2 obj 0.019754843207447158
 x154_v0_t2 one_v0 1.0
 x154_v0_t2 teammax_t2 1.0
 x154_v0_t2 teammin_t2 -1.0
 x154_v0_t2 slots_t2 -1.0
 x154_v0_t2 window_x154 1.0
 x154_v0_t2 bottleneck_x154 0.08273132685012659
 x155_v0_t2 obj 0.024769789369463
 x155_v0_t2 one_v0 1.0
 x155_v0_t2 teammax_t2 1.0
 x155_v0_t2 teammin_t2 -1.0
 x155_v0_t2 slots_t2 -1.0
 x155_v0_t2 window_x155 1.0
 x155_v0_t2 bottleneck_x155 0.07483043869748052
 x156_v0_t2 obj 0.031971783903036954
 x156_v0_t2 one_v0 1.0
 x156_v0_t2 teammax_t2 1.0
 x156_v0_t2 teammin_t2 -1.0
 x156_v0_t2 slots_t2 -1.0
 x156_v0_t2 window_x156 1.0
 x156_v0_t2 bottleneck_x156 0.08027160065803988
 x157_v0_t2 obj 0.056813561914256364
 x157_v0_t2 one_v0 1.0
 x157_v0_t2 teammax_t2 1.0
 x157_v0_t2 teammin_t2 -1.0
 x157_v0_t2 slots_t2 -1.0
 x157_v0_t2 window_x157 1.0
 x157_v0_t2 bottleneck_x157 0.09772316781429613
 x158_v1_t2 obj 0.38020608398082356
 x158_v1_t2 one_v1 1.0
 x158_v1_t2 teammax_t2 1.0
 x158_v1_t2 teammin_t2 -1.0
 x158_v1_t2 slots_t2 -1.0
 x158_v1_t2 window_x158 1.0
 x158_v1_t2 bottleneck_x158 0.5463763312506237
 x159_v1_t2 obj 0.3881152225418006
 x159_v1_t2 one_v1 1.0
 x159_v1_t2 teammax_t2 1.0
 x159_v1_t2 teammin_t2 -1.0
 x159_v1_t2 slots_t2 -1.0
 x159_v1_t2 window_x159 1.0
 x159_v1_t2 bottleneck_x159 0.5343590880198579
 x160_v1_t2 obj 0.6480965493902532
 x160_v1_t2 one_v1 1.0
 x160_v1_t2 teammax_t2 1.0
 x160_v1_t2 teammin_t2 -1.0
 x160_v1_t2 slots_t2 -1.0
 x160_v1_t2 window_x160 1.0
 x160_v1_t2 bottleneck_x160 0.7201345147434604
 x161_v1_t2 obj 0.4460788456163598
 x161_v1_t2 one_v1 1.0
 x161_v1_t2 teammax_t2 1.0
 x161_v1_t2 teammin_t2 -1.0
 x161_v1_t2 slots_t2 -1.0
 x161_v1_t2 window_x161 1.0
 x161_v1_t2 bottleneck_x161 0.5486083593431602
 x162_v1_t2 obj 0.40781344890210136
 x162_v1_t2 one_v1 1.0
 x162_v1_t2 teammax_t2 1.0
 x162_v1_t2 teammin_t2 -1.0
 x162_v1_t2 slots_t2 -1.0
 x162_v1_t2 window_x162 1.0
 x162_v1_t2 bottleneck_x162 0.5562431746146531
 x163_v1_t2 obj 0.47020167125626056
 x163_v1_t2 one_v1 1.0
 x163_v1_t2 teammax_t2 1.0
 x163_v1_t2 teammin_t2 -1.0
 x163_v1_t2 slots_t2 -1.0
 x163_v1_t2 window_x163 1.0
 x163_v1_t2 bottleneck_x163 0.5674578739620878
 x164_v1_t2 obj 0.38651018027144285
 x164_v1_t2 one_v1 1.0
 x164_v1_t2 teammax_t2 1.0
 x164_v1_t2 teammin_t2 -1.0
 x164_v1_t2 slots_t2 -1.0
 x164_v1_t2 window_x164 1.0
 x164_v1_t2 bottleneck_x164 0.810763966321467
 x165_v1_t2 obj 0.3807469632014594
 x165_v1_t2 one_v1 1.0
 x165_v1_t2 teammax_t2 1.0
 x165_v1_t2 teammin_t2 -1.0
 x165_v1_t2 slots_t2 -1.0
 x165_v1_t2 window_x165 1.0
 x165_v1_t2 bottleneck_x165 0.7480920222787512
 x166_v2_t2 obj 0.1748654729959853
 x166_v2_t2 one_v2 1.0
 x166_v2_t2 teammax_t2 1.0
 x166_v2_t2 teammin_t2 -1.0
 x166_v2_t2 slots_t2 -1.0
 x166_v2_t2 window_x166 1.0
 x166_v2_t2 bottleneck_x166 0.3447392617584057
 x167_v2_t2 obj 0.19034996548691374
 x167_v2_t2 one_v2 1.0
 x167_v2_t2 teammax_t2 1.0
 x167_v2_t2 teammin_t2 -1.0
 x167_v2_t2 slots_t2 -1.0
 x167_v2_t2 window_x167 1.0
 x167_v2_t2 bottleneck_x167 0.3325981817495507
 x168_v2_t2 obj 0.1868530418359766
 x168_v2_t2 one_v2 1.0
 x168_v2_t2 teammax_t2 1.0
 x168_v2_t2 teammin_t2 -1.0
 x168_v2_t2 slots_t2 -1.0
 x168_v2_t2 window_x168 1.0
 x168_v2_t2 bottleneck_x168 0.3740004721663733
 x169_v2_t2 obj 0.17888022458037614
 x169_v2_t2 one_v2 1.0
 x169_v2_t2 teammax_t2 1.0
 x169_v2_t2 teammin_t2 -1.0
 x169_v2_t2 slots_t2 -1.0
 x169_v2_t2 window_x169 1.0
 x169_v2_t2 bottleneck_x169 0.3603021289205043
 x170_v2_t2 obj 0.23677720064964325
 x170_v2_t2 one_v2 1.0
 x170_v2_t2 teammax_t2 1.0
 x170_v2_t2 teammin_t2 -1.0
 x170_v2_t2 slots_t2 -1.0
 x170_v2_t2 window_x170 1.0
 x170_v2_t2 bottleneck_x170 0.42589758587535975
 x171_v2_t2 obj 0.20049398635143773
 x171_v2_t2 one_v2 1.0
 x171_v2_t2 teammax_t2 1.0
 x171_v2_t2 teammin_t2 -1.0
 x171_v2_t2 slots_t2 -1.0
 x171_v2_t2 window_x171 1.0
 x171_v2_t2 bottleneck_x171 0.39178305017189136
 x172_v3_t2 obj 0.08019105919002521
 x172_v3_t2 one_v3 1.0
 x172_v3_t2 teammax_t2 1.0
 x172_v3_t2 teammin_t2 -1.0
 x172_v3_t2 slots_t2 -1.0
 x172_v3_t2 window_x172 1.0
 x172_v3_t2 bottleneck_x172 0.3280367651203857
 x173_v3_t2 obj 0.10759403897785734
 x173_v3_t2 one_v3 1.0
 x173_v3_t2 teammax_t2 1.0
 x173_v3_t2 teammin_t2 -1.0
 x173_v3_t2 slots_t2 -1.0
 x173_v3_t2 window_x173 1.0
 x173_v3_t2 bottleneck_x173 0.31257109926050214
 x174_v3_t2 obj 0.1382110508047704
 x174_v3_t2 one_v3 1.0
 x174_v3_t2 teammax_t2 1.0
 x174_v3_t2 teammin_t2 -1.0
 x174_v3_t2 slots_t2 -1.0
 x174_v3_t2 window_x174 1.0
 x174_v3_t2 bottleneck_x174 0.3301123392729924
 x175_v3_t2 obj 0.09814862211631449
 x175_v3_t2 one_v3 1.0
 x175_v3_t2 teammax_t2 1.0
 x175_v3_t2 teammin_t2 -1.0
 x175_v3_t2 slots_t2 -1.0
 x175_v3_t2 window_x175 1.0
 x175_v3_t2 bottleneck_x175 0.32699521940961707
 x176_v3_t2 obj 0.08184866928807075
 x176_v3_t2 one_v3 1.0
 x176_v3_t2 teammax_t2 1.0
 x176_v3_t2 teammin_t2 -1.0
 x176_v3_t2 slots_t2 -1.0
 x176_v3_t2 window_x176 1.0
 x176_v3_t2 bottleneck_x176 0.33264281447020244
 x177_v3_t2 obj 0.09094713781407249
 x177_v3_t2 one_v3 1.0
 x177_v3_t2 teammax_t2 1.0
 x177_v3_t2 teammin_t2 -1.0
 x177_v3_t2 slots_t2 -1.0
 x177_v3_t2 window_x177 1.0
 x177_v3_t2 bottleneck_x177 0.33935570318022173
 x178_v3_t2 obj 0.11949660715333565
 x178_v3_t2 one_v3 1.0
 x178_v3_t2 teammax_t2 1.0
 x178_v3_t2 teammin_t2 -1.0
 x178_v3_t2 slots_t2 -1.0
 x178_v3_t2 window_x178 1.0
 x178_v3_t2 bottleneck_x178 0.35055919578433553
 x179_v4_t2 obj 0.0563789784809641
 x179_v4_t2 one_v4 1.0
 x179_v4_t2 teammax_t2 1.0
 x179_v4_t2 teammin_t2 -1.0
 x179_v4_t2 slots_t2 -1.0
 x179_v4_t2 window_x179 1.0
 x179_v4_t2 bottleneck_x179 0.3321062387880641
 x180_v4_t2 obj 0.07206853110207664
 x180_v4_t2 one_v4 1.0
 x180_v4_t2 teammax_t2 1.0
 x180_v4_t2 teammin_t2 -1.0
 x180_v4_t2 slots_t2 -1.0
 x180_v4_t2 window_x180 1.0
 x180_v4_t2 bottleneck_x180 0.3214458937985734
 x181_v4_t2 obj 0.14992203439786958
 x181_v4_t2 one_v4 1.0
 x181_v4_t2 teammax_t2 1.0
 x181_v4_t2 teammin_t2 -1.0
 x181_v4_t2 slots_t2 -1.0
 x181_v4_t2 window_x181 1.0
 x181_v4_t2 bottleneck_x181 0.3775723812016328
 x182_v4_t2 obj 0.07592911502566534
 x182_v4_t2 one_v4 1.0
 x182_v4_t2 teammax_t2 1.0
 x182_v4_t2 teammin_t2 -1.0
 x182_v4_t2 slots_t2 -1.0
 x182_v4_t2 window_x182 1.0
 x182_v4_t2 bottleneck_x182 0.35231154141409327
 x183_v4_t2 obj 0.06439366513791117
 x183_v4_t2 one_v4 1.0
 x183_v4_t2 teammax_t2 1.0
 x183_v4_t2 teammin_t2 -1.0
 x183_v4_t2 slots_t2 -1.0
 x183_v4_t2 window_x183 1.0
 x183_v4_t2 bottleneck_x183 0.3419542920600029
 x184_v4_t2 obj 0.059277347898619485
 x184_v4_t2 one_v4 1.0
 x184_v4_t2 teammax_t2 1.0
 x184_v4_t2 teammin_t2 -1.0
 x184_v4_t2 slots_t2 -1.0
 x184_v4_t2 window_x184 1.0
 x184_v4_t2 bottleneck_x184 0.33576182216028727
 x185_v4_t2 obj 0.05694160255596408
 x185_v4_t2 one_v4 1.0
 x185_v4_t2 teammax_t2 1.0
 x185_v4_t2 teammin_t2 -1.0
 x185_v4_t2 slots_t2 -1.0
 x185_v4_t2 window_x185 1.0
 x185_v4_t2 bottleneck_x185 0.332553473292852
 x186_v4_t2 obj 0.05924525199289508
 x186_v4_t2 one_v4 1.0
 x186_v4_t2 teammax_t2 1.0
 x186_v4_t2 teammin_t2 -1.0
 x186_v4_t2 slots_t2 -1.0
 x186_v4_t2 window_x186 1.0
 x186_v4_t2 bottleneck_x186 0.3405061161178198
 x187_v4_t2 obj 0.06441702309380083
 x187_v4_t2 one_v4 1.0
 x187_v4_t2 teammax_t2 1.0
 x187_v4_t2 teammin_t2 -1.0
 x187_v4_t2 slots_t2 -1.0
 x187_v4_t2 window_x187 1.0
 x187_v4_t2 bottleneck_x187 0.3542015438568385
 x188_v4_t2 obj 0.08951584427590276
 x188_v4_t2 one_v4 1.0
 x188_v4_t2 teammax_t2 1.0
 x188_v4_t2 teammin_t2 -1.0
 x188_v4_t2 slots_t2 -1.0
 x188_v4_t2 window_x188 1.0
 x188_v4_t2 bottleneck_x188 0.41055491509350717
 x189_v5_t2 obj 0.018658315005846984
 x189_v5_t2 one_v5 1.0
 x189_v5_t2 teammax_t2 1.0
 x189_v5_t2 teammin_t2 -1.0
 x189_v5_t2 slots_t2 -1.0
 x189_v5_t2 window_x189 1.0
 x189_v5_t2 bottleneck_x189 0.01791701598063176
 x190_v5_t2 obj 0.017758534472557187
 x190_v5_t2 one_v5 1.0
 x190_v5_t2 teammax_t2 1.0
 x190_v5_t2 teammin_t2 -1.0
 x190_v5_t2 slots_t2 -1.0
 x190_v5_t2 window_x190 1.0
 x190_v5_t2 bottleneck_x190 0.049275761594879224
 x191_v5_t2 obj 0.016815114658494557
 x191_v5_t2 one_v5 1.0
 x191_v5_t2 teammax_t2 1.0
 x191_v5_t2 teammin_t2 -1.0
 x191_v5_t2 slots_t2 -1.0
 x191_v5_t2 window_x191 1.0
 x191_v5_t2 bottleneck_x191 0.0332928329925491
 x192_v5_t2 obj 0.028551960295056623
 x192_v5_t2 one_v5 1.0
 x192_v5_t2 teammax_t2 1.0
 x192_v5_t2 teammin_t2 -1.0
 x192_v5_t2 slots_t2 -1.0
 x192_v5_t2 window_x192 1.0
 x192_v5_t2 bottleneck_x192 0.018674693734898884
 x193_v5_t2 obj 0.05993899042094345
 x193_v5_t2 one_v5 1.0
 x193_v5_t2 teammax_t2 1.0
 x193_v5_t2 teammin_t2 -1.0
 x193_v5_t2 slots_t2 -1.0
 x193_v5_t2 window_x193 1.0
 x193_v5_t2 bottleneck_x193 0.03025799723498417
 x194_v5_t2 obj 0.020738223437734488
 x194_v5_t2 one_v5 1.0
 x194_v5_t2 teammax_t2 1.0
 x194_v5_t2 teammin_t2 -1.0
 x194_v5_t2 slots_t2 -1.0
 x194_v5_t2 window_x194 1.0
 x194_v5_t2 bottleneck_x194 0.0831246944678784
 x195_v6_t2 obj 0.2763195673452204
 x195_v6_t2 one_v6 1.0
 x195_v6_t2 teammax_t2 1.0
 x195_v6_t2 teammin_t2 -1.0
 x195_v6_t2 slots_t2 -1.0
 x195_v6_t2 window_x195 1.0
 x195_v6_t2 bottleneck_x195 0.42385157888037645
 x196_v6_t2 obj 0.2817110249249521
 x196_v6_t2 one_v6 1.0
 x196_v6_t2 teammax_t2 1.0
 x196_v6_t2 teammin_t2 -1.0
 x196_v6_t2 slots_t2 -1.0
 x196_v6_t2 window_x196 1.0
 x196_v6_t2 bottleneck_x196 0.41489412688620453
 x197_v6_t2 obj 0.3348204162822673
 x197_v6_t2 one_v6 1.0
 x197_v6_t2 teammax_t2 1.0
 x197_v6_t2 teammin_t2 -1.0
 x197_v6_t2 slots_t2 -1.0
 x197_v6_t2 window_x197 1.0
 x197_v6_t2 bottleneck_x197 0.42316335745993416
 x198_v6_t2 obj 0.34161962586034816
 x198_v6_t2 one_v6 1.0
 x198_v6_t2 teammax_t2 1.0
 x198_v6_t2 teammin_t2 -1.0
 x198_v6_t2 slots_t2 -1.0
 x198_v6_t2 window_x198 1.0
 x198_v6_t2 bottleneck_x198 0.4402734477607571
 x199_v6_t2 obj 0.4149451540653555
 x199_v6_t2 one_v6 1.0
 x199_v6_t2 teammax_t2 1.0
 x199_v6_t2 teammin_t2 -1.0
 x199_v6_t2 slots_t2 -1.0
 x199_v6_t2 window_x199 1.0
 x199_v6_t2 bottleneck_x199 0.6354955004868199
 x200_v7_t2 obj 0.0201205537770542
 x200_v7_t2 one_v7 1.0
 x200_v7_t2 teammax_t2 1.0
 x200_v7_t2 teammin_t2 -1.0
 x200_v7_t2 slots_t2 -1.0
 x200_v7_t2 window_x200 1.0
 x200_v7_t2 bottleneck_x200 0.12472997934451592
 x201_v7_t2 obj 0.017621411749907032
 x201_v7_t2 one_v7 1.0
 x201_v7_t2 teammax_t2 1.0
 x201_v7_t2 teammin_t2 -1.0
 x201_v7_t2 slots_t2 -1.0
 x201_v7_t2 window_x201 1.0
 x201_v7_t2 bottleneck_x201 0.15394188285621477
 x202_v7_t2 obj 0.015159580629260039
 x202_v7_t2 one_v7 1.0
 x202_v7_t2 teammax_t2 1.0
 x202_v7_t2 teammin_t2 -1.0
 x202_v7_t2 slots_t2 -1.0
 x202_v7_t2 window_x202 1.0
 x202_v7_t2 bottleneck_x202 0.12993304539369707
 x203_v7_t2 obj 0.01648098460824763
 x203_v7_t2 one_v7 1.0
 x203_v7_t2 teammax_t2 1.0
 x203_v7_t2 teammin_t2 -1.0
 x203_v7_t2 slots_t2 -1.0
 x203_v7_t2 window_x203 1.0
 x203_v7_t2 bottleneck_x203 0.11936597610860437
 x204_v7_t2 obj 0.018261188412652035
 x204_v7_t2 one_v7 1.0
 x204_v7_t2 teammax_t2 1.0
 x204_v7_t2 teammin_t2 -1.0
 x204_v7_t2 slots_t2 -1.0
 x204_v7_t2 window_x204 1.0
 x204_v7_t2 bottleneck_x204 0.123322190117642
 x205_v7_t2 obj 0.02256497359254192
 x205_v7_t2 one_v7 1.0
 x205_v7_t2 teammax_t2 1.0
 x205_v7_t2 teammin_t2 -1.0
 x205_v7_t2 slots_t2 -1.0
 x205_v7_t2 window_x205 1.0
 x205_v7_t2 bottleneck_x205 0.12991948635935144
 x206_v7_t2 obj 0.028791622190879766
 x206_v7_t2 one_v7 1.0
 x206_v7_t2 teammax_t2 1.0
 x206_v7_t2 teammin_t2 -1.0
 x206_v7_t2 slots_t2 -1.0
 x206_v7_t2 window_x206 1.0
 x206_v7_t2 bottleneck_x206 0.145754728038029
 x207_v7_t2 obj 0.0754768846156326
 x207_v7_t2 one_v7 1.0
 x207_v7_t2 teammax_t2 1.0
 x207_v7_t2 teammin_t2 -1.0
 x207_v7_t2 slots_t2 -1.0
 x207_v7_t2 window_x207 1.0
 x207_v7_t2 bottleneck_x207 0.21609915112463887
 x208_v8_t2 obj 0.0123858078813193
 x208_v8_t2 one_v8 1.0
 x208_v8_t2 teammax_t2 1.0
 x208_v8_t2 teammin_t2 -1.0
 x208_v8_t2 slots_t2 -1.0
 x208_v8_t2 window_x208 1.0
 x208_v8_t2 bottleneck_x208 0.048376290011824044
 x209_v8_t2 obj 0.01410475356241246
 x209_v8_t2 one_v8 1.0
 x209_v8_t2 teammax_t2 1.0
 x209_v8_t2 teammin_t2 -1.0
 x209_v8_t2 slots_t2 -1.0
 x209_v8_t2 window_x209 1.0
 x209_v8_t2 bottleneck_x209 0.10920671351350986
 x210_v8_t2 obj 0.011505269027899645
 x210_v8_t2 one_v8 1.0
 x210_v8_t2 teammax_t2 1.0
 x210_v8_t2 teammin_t2 -1.0
 x210_v8_t2 slots_t2 -1.0
 x210_v8_t2 window_x210 1.0
 x210_v8_t2 bottleneck_x210 0.07537334159692792
 x211_v8_t2 obj 0.01094150140776329
 x211_v8_t2 one_v8 1.0
 x211_v8_t2 teammax_t2 1.0
 x211_v8_t2 teammin_t2 -1.0
 x211_v8_t2 slots_t2 -1.0
 x211_v8_t2 window_x211 1.0
 x211_v8_t2 bottleneck_x211 0.06121719474915115
 x212_v8_t2 obj 0.011130180190156424
 x212_v8_t2 one_v8 1.0
 x212_v8_t2 teammax_t2 1.0
 x212_v8_t2 teammin_t2 -1.0
 x212_v8_t2 slots_t2 -1.0
 x212_v8_t2 window_x212 1.0
 x212_v8_t2 bottleneck_x212 0.05277544339982531
 x213_v8_t2 obj 0.019594821980750257
 x213_v8_t2 one_v8 1.0
 x213_v8_t2 teammax_t2 1.0
 x213_v8_t2 teammin_t2 -1.0
 x213_v8_t2 slots_t2 -1.0
 x213_v8_t2 window_x213 1.0
 x213_v8_t2 bottleneck_x213 0.05467331468044334
 x214_v8_t2 obj 0.03386524847274929
 x214_v8_t2 one_v8 1.0
 x214_v8_t2 teammax_t2 1.0
 x214_v8_t2 teammin_t2 -1.0
 x214_v8_t2 slots_t2 -1.0
 x214_v8_t2 window_x214 1.0
 x214_v8_t2 bottleneck_x214 0.06924805077120597
 x215_v9_t2 obj 0.37006338358000257
 x215_v9_t2 one_v9 1.0
 x215_v9_t2 teammax_t2 1.0
 x215_v9_t2 teammin_t2 -1.0
 x215_v9_t2 slots_t2 -1.0
 x215_v9_t2 window_x215 1.0
 x215_v9_t2 bottleneck_x215 0.27117873796014846
 x216_v9_t2 obj 0.37006338358000257
 x216_v9_t2 one_v9 1.0
 x216_v9_t2 teammax_t2 1.0
 x216_v9_t2 teammin_t2 -1.0
 x216_v9_t2 slots_t2 -1.0
 x216_v9_t2 window_x216 1.0
 x216_v9_t2 bottleneck_x216 0.27117873796014846
 x217_v9_t2 obj 0.37006338358000257
 x217_v9_t2 one_v9 1.0
 x217_v9_t2 teammax_t2 1.0
 x217_v9_t2 teammin_t2 -1.0
 x217_v9_t2 slots_t2 -1.0
 x217_v9_t2 window_x217 1.0
 x217_v9_t2 bottleneck_x217 0.27117873796014846
 x218_v9_t2 obj 0.37006338358000257
 x218_v9_t2 one_v9 1.0
 x218_v9_t2 teammax_t2 1.0
 x218_v9_t2 teammin_t2 -1.0
 x218_v9_t2 slots_t2 -1.0
 x218_v9_t2 window_x218 1.0
 x218_v9_t2 bottleneck_x218 0.27117873796014846
 x219_v9_t2 obj 0.37006338358000257
 x219_v9_t2 one_v9 1.0
 x219_v9_t2 teammax_t2 1.0
 x219_v9_t2 teammin_t2 -1.0
 x219_v9_t2 slots_t2 -1.0
 x219_v9_t2 window_x219 1.0
 x219_v9_t2 bottleneck_x219 0.27117873796014846
 x220_v10_t2 obj 0.09224619618644128
 x220_v10_t2 one_v10 1.0
 x220_v10_t2 teammax_t2 1.0
 x220_v10_t2 teammin_t2 -1.0
 x220_v10_t2 slots_t2 -1.0
 x220_v10_t2 window_x220 1.0
 x220_v10_t2 bottleneck_x220 0.2458445707679528
 x221_v10_t2 obj 0.10173466407705219
 x221_v10_t2 one_v10 1.0
 x221_v10_t2 teammax_t2 1.0
 x221_v10_t2 teammin_t2 -1.0
 x221_v10_t2 slots_t2 -1.0
 x221_v10_t2 window_x221 1.0
 x221_v10_t2 bottleneck_x221 0.23825378991212032
 x222_v10_t2 obj 0.092674950984753
 x222_v10_t2 one_v10 1.0
 x222_v10_t2 teammax_t2 1.0
 x222_v10_t2 teammin_t2 -1.0
 x222_v10_t2 slots_t2 -1.0
 x222_v10_t2 window_x222 1.0
 x222_v10_t2 bottleneck_x222 0.24573352253128247
 x223_v10_t2 obj 0.09901942969551879
 x223_v10_t2 one_v10 1.0
 x223_v10_t2 teammax_t2 1.0
 x223_v10_t2 teammin_t2 -1.0
 x223_v10_t2 slots_t2 -1.0
 x223_v10_t2 window_x223 1.0
 x223_v10_t2 bottleneck_x223 0.2863381577743554
 x224_v10_t2 obj 0.09547989628633516
 x224_v10_t2 one_v10 1.0
 x224_v10_t2 teammax_t2 1.0
 x224_v10_t2 teammin_t2 -1.0
 x224_v10_t2 slots_t2 -1.0
 x224_v10_t2 window_x224 1.0
 x224_v10_t2 bottleneck_x224 0.26369106646817003
 x225_v0_t3 obj 0.01290268667268351
 x225_v0_t3 one_v0 1.0
 x225_v0_t3 teammax_t3 1.0
 x225_v0_t3 teammin_t3 -1.0
 x225_v0_t3 slots_t3 -1.0
 x225_v0_t3 window_x225 1.0
 x225_v0_t3 bottleneck_x225 0.06805459537345711
 x226_v0_t3 obj 0.024989182039408336
 x226_v0_t3 one_v0 1.0
 x226_v0_t3 teammax_t3 1.0
 x226_v0_t3 teammin_t3 -1.0
 x226_v0_t3 slots_t3 -1.0
 x226_v0_t3 window_x226 1.0
 x226_v0_t3 bottleneck_x226 0.10354234049336845
 x227_v0_t3 obj 0.017399814665572007
 x227_v0_t3 one_v0 1.0
 x227_v0_t3 teammax_t3 1.0
 x227_v0_t3 teammin_t3 -1.0
 x227_v0_t3 slots_t3 -1.0
 x227_v0_t3 window_x227 1.0
 x227_v0_t3 bottleneck_x227 0.08523885306312146
 x228_v0_t3 obj 0.014364293647004749
 x228_v0_t3 one_v0 1.0
 x228_v0_t3 teammax_t3 1.0
 x228_v0_t3 teammin_t3 -1.0
 x228_v0_t3 slots_t3 -1.0
 x228_v0_t3 window_x228 1.0
 x228_v0_t3 bottleneck_x228 0.07530180643719539
 x229_v0_t3 obj 0.013726404958760074
 x229_v0_t3 one_v0 1.0
 x229_v0_t3 teammax_t3 1.0
 x229_v0_t3 teammin_t3 -1.0
 x229_v0_t3 slots_t3 -1.0
 x229_v0_t3 window_x229 1.0
 x229_v0_t3 bottleneck_x229 0.06947695384203542
 x230_v0_t3 obj 0.016208265526448867
 x230_v0_t3 one_v0 1.0
 x230_v0_t3 teammax_t3 1.0
 x230_v0_t3 teammin_t3 -1.0
 x230_v0_t3 slots_t3 -1.0
 x230_v0_t3 window_x230 1.0
 x230_v0_t3 bottleneck_x230 0.07521142967840733
 x231_v0_t3 obj 0.023770946976137484
 x231_v0_t3 one_v0 1.0
 x231_v0_t3 teammax_t3 1.0
 x231_v0_t3 teammin_t3 -1.0
 x231_v0_t3 slots_t3 -1.0
 x231_v0_t3 window_x231 1.0
 x231_v0_t3 bottleneck_x231 0.08983858983594942
 x232_v0_t3 obj 0.05288367364759841
 x232_v0_t3 one_v0 1.0
 x232_v0_t3 teammax_t3 1.0
 x232_v0_t3 teammin_t3 -1.0
 x232_v0_t3 slots_t3 -1.0
 x232_v0_t3 window_x232 1.0
 x232_v0_t3 bottleneck_x232 0.1411176033951536
 x233_v1_t3 obj 0.3717984430993634
 x233_v1_t3 one_v1 1.0
 x233_v1_t3 teammax_t3 1.0
 x233_v1_t3 teammin_t3 -1.0
 x233_v1_t3 slots_t3 -1.0
 x233_v1_t3 window_x233 1.0
 x233_v1_t3 bottleneck_x233 0.5141316663856723
 x234_v1_t3 obj 0.37089391345224904
 x234_v1_t3 one_v1 1.0
 x234_v1_t3 teammax_t3 1.0
 x234_v1_t3 teammin_t3 -1.0
 x234_v1_t3 slots_t3 -1.0
 x234_v1_t3 window_x234 1.0
 x234_v1_t3 bottleneck_x234 0.5005908527115785
 x235_v1_t3 obj 0.5992051795182057
 x235_v1_t3 one_v1 1.0
 x235_v1_t3 teammax_t3 1.0
 x235_v1_t3 teammin_t3 -1.0
 x235_v1_t3 slots_t3 -1.0
 x235_v1_t3 window_x235 1.0
 x235_v1_t3 bottleneck_x235 0.6579671991948898
 x236_v1_t3 obj 0.4446847167170982
 x236_v1_t3 one_v1 1.0
 x236_v1_t3 teammax_t3 1.0
 x236_v1_t3 teammin_t3 -1.0
 x236_v1_t3 slots_t3 -1.0
 x236_v1_t3 window_x236 1.0
 x236_v1_t3 bottleneck_x236 0.5164229732780142
 x237_v1_t3 obj 0.40176314382016326
 x237_v1_t3 one_v1 1.0
 x237_v1_t3 teammax_t3 1.0
 x237_v1_t3 teammin_t3 -1.0
 x237_v1_t3 slots_t3 -1.0
 x237_v1_t3 window_x237 1.0
 x237_v1_t3 bottleneck_x237 0.5242591326365263
 x238_v1_t3 obj 0.48374521807975157
 x238_v1_t3 one_v1 1.0
 x238_v1_t3 teammax_t3 1.0
 x238_v1_t3 teammin_t3 -1.0
 x238_v1_t3 slots_t3 -1.0
 x238_v1_t3 window_x238 1.0
 x238_v1_t3 bottleneck_x238 0.5369449746305105
 x239_v1_t3 obj 0.36208742314576814
 x239_v1_t3 one_v1 1.0
 x239_v1_t3 teammax_t3 1.0
 x239_v1_t3 teammin_t3 -1.0
 x239_v1_t3 slots_t3 -1.0
 x239_v1_t3 window_x239 1.0
 x239_v1_t3 bottleneck_x239 0.7290304891066524
 x240_v1_t3 obj 0.37221024406071435
 x240_v1_t3 one_v1 1.0
 x240_v1_t3 teammax_t3 1.0
 x240_v1_t3 teammin_t3 -1.0
 x240_v1_t3 slots_t3 -1.0
 x240_v1_t3 window_x240 1.0
 x240_v1_t3 bottleneck_x240 0.6830083997057124
 x241_v2_t3 obj 0.16444434027000182
 x241_v2_t3 one_v2 1.0
 x241_v2_t3 teammax_t3 1.0
 x241_v2_t3 teammin_t3 -1.0
 x241_v2_t3 slots_t3 -1.0
 x241_v2_t3 window_x241 1.0
 x241_v2_t3 bottleneck_x241 0.3149704389746772
 x242_v2_t3 obj 0.17432243558120297
 x242_v2_t3 one_v2 1.0
 x242_v2_t3 teammax_t3 1.0
 x242_v2_t3 teammin_t3 -1.0
 x242_v2_t3 slots_t3 -1.0
 x242_v2_t3 window_x242 1.0
 x242_v2_t3 bottleneck_x242 0.3036219534937759
 x243_v2_t3 obj 0.17835903371341916
 x243_v2_t3 one_v2 1.0
 x243_v2_t3 teammax_t3 1.0
 x243_v2_t3 teammin_t3 -1.0
 x243_v2_t3 slots_t3 -1.0
 x243_v2_t3 window_x243 1.0
 x243_v2_t3 bottleneck_x243 0.3457095939178287
 x244_v2_t3 obj 0.16949097192216997
 x244_v2_t3 one_v2 1.0
 x244_v2_t3 teammax_t3 1.0
 x244_v2_t3 teammin_t3 -1.0
 x244_v2_t3 slots_t3 -1.0
 x244_v2_t3 window_x244 1.0
 x244_v2_t3 bottleneck_x244 0.3312803806054328
 x245_v2_t3 obj 0.21255123208381044
 x245_v2_t3 one_v2 1.0
 x245_v2_t3 teammax_t3 1.0
 x245_v2_t3 teammin_t3 -1.0
 x245_v2_t3 slots_t3 -1.0
 x245_v2_t3 window_x245 1.0
 x245_v2_t3 bottleneck_x245 0.3053391697486144
 x246_v2_t3 obj 0.23044926532203386
 x246_v2_t3 one_v2 1.0
 x246_v2_t3 teammax_t3 1.0
 x246_v2_t3 teammin_t3 -1.0
 x246_v2_t3 slots_t3 -1.0
 x246_v2_t3 window_x246 1.0
 x246_v2_t3 bottleneck_x246 0.3985548017937989
 x247_v2_t3 obj 0.19324198084436772
 x247_v2_t3 one_v2 1.0
 x247_v2_t3 teammax_t3 1.0
 x247_v2_t3 teammin_t3 -1.0
 x247_v2_t3 slots_t3 -1.0
 x247_v2_t3 window_x247 1.0
 x247_v2_t3 bottleneck_x247 0.36427415359948184
 x248_v3_t3 obj 0.07325391888887044
 x248_v3_t3 one_v3 1.0
 x248_v3_t3 teammax_t3 1.0
 x248_v3_t3 teammin_t3 -1.0
 x248_v3_t3 slots_t3 -1.0
 x248_v3_t3 window_x248 1.0
 x248_v3_t3 bottleneck_x248 0.2933295804756438
 x249_v3_t3 obj 0.09336260159217466
 x249_v3_t3 one_v3 1.0
 x249_v3_t3 teammax_t3 1.0
 x249_v3_t3 teammin_t3 -1.0
 x249_v3_t3 slots_t3 -1.0
 x249_v3_t3 window_x249 1.0
 x249_v3_t3 bottleneck_x249 0.2817506117576817
 x250_v3_t3 obj 0.13127525030005696
 x250_v3_t3 one_v3 1.0
 x250_v3_t3 teammax_t3 1.0
 x250_v3_t3 teammin_t3 -1.0
 x250_v3_t3 slots_t3 -1.0
 x250_v3_t3 window_x250 1.0
 x250_v3_t3 bottleneck_x250 0.29537700305436543
 x251_v3_t3 obj 0.09125313821355807
 x251_v3_t3 one_v3 1.0
 x251_v3_t3 teammax_t3 1.0
 x251_v3_t3 teammin_t3 -1.0
 x251_v3_t3 slots_t3 -1.0
 x251_v3_t3 window_x251 1.0
 x251_v3_t3 bottleneck_x251 0.2922694744080053
 x252_v3_t3 obj 0.07491979701479902
 x252_v3_t3 one_v3 1.0
 x252_v3_t3 teammax_t3 1.0
 x252_v3_t3 teammin_t3 -1.0
 x252_v3_t3 slots_t3 -1.0
 x252_v3_t3 window_x252 1.0
 x252_v3_t3 bottleneck_x252 0.29795029783931287
 x253_v3_t3 obj 0.08398935545145407
 x253_v3_t3 one_v3 1.0
 x253_v3_t3 teammax_t3 1.0
 x253_v3_t3 teammin_t3 -1.0
 x253_v3_t3 slots_t3 -1.0
 x253_v3_t3 window_x253 1.0
 x253_v3_t3 bottleneck_x253 0.30466303828472496
 x254_v3_t3 obj 0.11260942743396461
 x254_v3_t3 one_v3 1.0
 x254_v3_t3 teammax_t3 1.0
 x254_v3_t3 teammin_t3 -1.0
 x254_v3_t3 slots_t3 -1.0
 x254_v3_t3 window_x254 1.0
 x254_v3_t3 bottleneck_x254 0.3158719063337807
 x255_v4_t3 obj 0.046347759477393856
 x255_v4_t3 one_v4 1.0
 x255_v4_t3 teammax_t3 1.0
 x255_v4_t3 teammin_t3 -1.0
 x255_v4_t3 slots_t3 -1.0
 x255_v4_t3 window_x255 1.0
 x255_v4_t3 bottleneck_x255 0.28517274926481356
 x256_v4_t3 obj 0.05643502689707382
 x256_v4_t3 one_v4 1.0
 x256_v4_t3 teammax_t3 1.0
 x256_v4_t3 teammin_t3 -1.0
 x256_v4_t3 slots_t3 -1.0
 x256_v4_t3 window_x256 1.0
 x256_v4_t3 bottleneck_x256 0.2785033808239848
 x257_v4_t3 obj 0.1387039705019764
 x257_v4_t3 one_v4 1.0
 x257_v4_t3 teammax_t3 1.0
 x257_v4_t3 teammin_t3 -1.0
 x257_v4_t3 slots_t3 -1.0
 x257_v4_t3 window_x257 1.0
 x257_v4_t3 bottleneck_x257 0.33090149361348276
 x258_v4_t3 obj 0.06591931377071927
 x258_v4_t3 one_v4 1.0
 x258_v4_t3 teammax_t3 1.0
 x258_v4_t3 teammin_t3 -1.0
 x258_v4_t3 slots_t3 -1.0
 x258_v4_t3 window_x258 1.0
 x258_v4_t3 bottleneck_x258 0.30519291056988773
 x259_v4_t3 obj 0.05438559782597344
 x259_v4_t3 one_v4 1.0
 x259_v4_t3 teammax_t3 1.0
 x259_v4_t3 teammin_t3 -1.0
 x259_v4_t3 slots_t3 -1.0
 x259_v4_t3 window_x259 1.0
 x259_v4_t3 bottleneck_x259 0.29488637823382907
 x260_v4_t3 obj 0.04926908748501752
 x260_v4_t3 one_v4 1.0
 x260_v4_t3 teammax_t3 1.0
 x260_v4_t3 teammin_t3 -1.0
 x260_v4_t3 slots_t3 -1.0
 x260_v4_t3 window_x260 1.0
 x260_v4_t3 bottleneck_x260 0.28873282289441166
 x261_v4_t3 obj 0.04692675610261106
 x261_v4_t3 one_v4 1.0
 x261_v4_t3 teammax_t3 1.0
 x261_v4_t3 teammin_t3 -1.0
 x261_v4_t3 slots_t3 -1.0
 x261_v4_t3 window_x261 1.0
 x261_v4_t3 bottleneck_x261 0.2855685735621687
 x262_v4_t3 obj 0.0491883090362326
 x262_v4_t3 one_v4 1.0
 x262_v4_t3 teammax_t3 1.0
 x262_v4_t3 teammin_t3 -1.0
 x262_v4_t3 slots_t3 -1.0
 x262_v4_t3 window_x262 1.0
 x262_v4_t3 bottleneck_x262 0.29362350366321877
 x263_v4_t3 obj 0.05430416518486583
 x263_v4_t3 one_v4 1.0
 x263_v4_t3 teammax_t3 1.0
 x263_v4_t3 teammin_t3 -1.0
 x263_v4_t3 slots_t3 -1.0
 x263_v4_t3 window_x263 1.0
 x263_v4_t3 bottleneck_x263 0.30734982644012854
 x264_v4_t3 obj 0.07919575338969295
 x264_v4_t3 one_v4 1.0
 x264_v4_t3 teammax_t3 1.0
 x264_v4_t3 teammin_t3 -1.0
 x264_v4_t3 slots_t3 -1.0
 x264_v4_t3 window_x264 1.0
 x264_v4_t3 bottleneck_x264 0.36350992250740144
 x265_v5_t3 obj 0.01281640075582427
 x265_v5_t3 one_v5 1.0
 x265_v5_t3 teammax_t3 1.0
 x265_v5_t3 teammin_t3 -1.0
 x265_v5_t3 slots_t3 -1.0
 x265_v5_t3 window_x265 1.0
 x265_v5_t3 bottleneck_x265 0.045186207563489955
 x266_v5_t3 obj 0.01366792993973943
 x266_v5_t3 one_v5 1.0
 x266_v5_t3 teammax_t3 1.0
 x266_v5_t3 teammin_t3 -1.0
 x266_v5_t3 slots_t3 -1.0
 x266_v5_t3 window_x266 1.0
 x266_v5_t3 bottleneck_x266 0.05292694115394218
 x267_v5_t3 obj 0.014140409265550349
 x267_v5_t3 one_v5 1.0
 x267_v5_t3 teammax_t3 1.0
 x267_v5_t3 teammin_t3 -1.0
 x267_v5_t3 slots_t3 -1.0
 x267_v5_t3 window_x267 1.0
 x267_v5_t3 bottleneck_x267 0.04476278248834751
 x268_v5_t3 obj 0.01755719180650898
 x268_v5_t3 one_v5 1.0
 x268_v5_t3 teammax_t3 1.0
 x268_v5_t3 teammin_t3 -1.0
 x268_v5_t3 slots_t3 -1.0
 x268_v5_t3 window_x268 1.0
 x268_v5_t3 bottleneck_x268 0.05017578786551021
 x269_v5_t3 obj 0.026986267336559837
 x269_v5_t3 one_v5 1.0
 x269_v5_t3 teammax_t3 1.0
 x269_v5_t3 teammin_t3 -1.0
 x269_v5_t3 slots_t3 -1.0
 x269_v5_t3 window_x269 1.0
 x269_v5_t3 bottleneck_x269 0.06425513141545919
 x270_v5_t3 obj 0.027284517881404586
 x270_v5_t3 one_v5 1.0
 x270_v5_t3 teammax_t3 1.0
 x270_v5_t3 teammin_t3 -1.0
 x270_v5_t3 slots_t3 -1.0
 x270_v5_t3 window_x270 1.0
 x270_v5_t3 bottleneck_x270 0.10453392068957618
 x271_v5_t3 obj 0.018913697258558678
 x271_v5_t3 one_v5 1.0
 x271_v5_t3 teammax_t3 1.0
 x271_v5_t3 teammin_t3 -1.0
 x271_v5_t3 slots_t3 -1.0
 x271_v5_t3 window_x271 1.0
 x271_v5_t3 bottleneck_x271 0.0773325944876686
 x272_v6_t3 obj 0.2688369085330385
 x272_v6_t3 one_v6 1.0
 x272_v6_t3 teammax_t3 1.0
 x272_v6_t3 teammin_t3 -1.0
 x272_v6_t3 slots_t3 -1.0
 x272_v6_t3 window_x272 1.0
 x272_v6_t3 bottleneck_x272 0.39705883968383104
 x273_v6_t3 obj 0.2669560240248361
 x273_v6_t3 one_v6 1.0
 x273_v6_t3 teammax_t3 1.0
 x273_v6_t3 teammin_t3 -1.0
 x273_v6_t3 slots_t3 -1.0
 x273_v6_t3 window_x273 1.0
 x273_v6_t3 bottleneck_x273 0.38687015574799544
 x274_v6_t3 obj 0.3288564350257139
 x274_v6_t3 one_v6 1.0
 x274_v6_t3 teammax_t3 1.0
 x274_v6_t3 teammin_t3 -1.0
 x274_v6_t3 slots_t3 -1.0
 x274_v6_t3 window_x274 1.0
 x274_v6_t3 bottleneck_x274 0.39636325774443787
 x275_v6_t3 obj 0.3433035804839342
 x275_v6_t3 one_v6 1.0
 x275_v6_t3 teammax_t3 1.0
 x275_v6_t3 teammin_t3 -1.0
 x275_v6_t3 slots_t3 -1.0
 x275_v6_t3 window_x275 1.0
 x275_v6_t3 bottleneck_x275 0.4152232107120141
 x276_v6_t3 obj 0.4036877893162752
 x276_v6_t3 one_v6 1.0
 x276_v6_t3 teammax_t3 1.0
 x276_v6_t3 teammin_t3 -1.0
 x276_v6_t3 slots_t3 -1.0
 x276_v6_t3 window_x276 1.0
 x276_v6_t3 bottleneck_x276 0.5832832231382304
 x277_v7_t3 obj 0.00964804449710492
 x277_v7_t3 one_v7 1.0
 x277_v7_t3 teammax_t3 1.0
 x277_v7_t3 teammin_t3 -1.0
 x277_v7_t3 slots_t3 -1.0
 x277_v7_t3 window_x277 1.0
 x277_v7_t3 bottleneck_x277 0.07117397729918667
 x278_v7_t3 obj 0.010643267949918775
 x278_v7_t3 one_v7 1.0
 x278_v7_t3 teammax_t3 1.0
 x278_v7_t3 teammin_t3 -1.0
 x278_v7_t3 slots_t3 -1.0
 x278_v7_t3 window_x278 1.0
 x278_v7_t3 bottleneck_x278 0.12218721705402606
 x279_v7_t3 obj 0.00930214010249132
 x279_v7_t3 one_v7 1.0
 x279_v7_t3 teammax_t3 1.0
 x279_v7_t3 teammin_t3 -1.0
 x279_v7_t3 slots_t3 -1.0
 x279_v7_t3 window_x279 1.0
 x279_v7_t3 bottleneck_x279 0.09333059838413493
 x280_v7_t3 obj 0.008757353473627702
 x280_v7_t3 one_v7 1.0
 x280_v7_t3 teammax_t3 1.0
 x280_v7_t3 teammin_t3 -1.0
 x280_v7_t3 slots_t3 -1.0
 x280_v7_t3 window_x280 1.0
 x280_v7_t3 bottleneck_x280 0.08053463463573143
 x281_v7_t3 obj 0.008662762235823955
 x281_v7_t3 one_v7 1.0
 x281_v7_t3 teammax_t3 1.0
 x281_v7_t3 teammin_t3 -1.0
 x281_v7_t3 slots_t3 -1.0
 x281_v7_t3 window_x281 1.0
 x281_v7_t3 bottleneck_x281 0.07283396497504291
 x282_v7_t3 obj 0.012190062986731797
 x282_v7_t3 one_v7 1.0
 x282_v7_t3 teammax_t3 1.0
 x282_v7_t3 teammin_t3 -1.0
 x282_v7_t3 slots_t3 -1.0
 x282_v7_t3 window_x282 1.0
 x282_v7_t3 bottleneck_x282 0.0801923361914443
 x283_v7_t3 obj 0.01759890368579961
 x283_v7_t3 one_v7 1.0
 x283_v7_t3 teammax_t3 1.0
 x283_v7_t3 teammin_t3 -1.0
 x283_v7_t3 slots_t3 -1.0
 x283_v7_t3 window_x283 1.0
 x283_v7_t3 bottleneck_x283 0.10172419260679731
 x284_v8_t3 obj 0.0058497712577681
 x284_v8_t3 one_v8 1.0
 x284_v8_t3 teammax_t3 1.0
 x284_v8_t3 teammin_t3 -1.0
 x284_v8_t3 slots_t3 -1.0
 x284_v8_t3 window_x284 1.0
 x284_v8_t3 bottleneck_x284 0.037874400875529665
 x285_v8_t3 obj 0.011290647842432017
 x285_v8_t3 one_v8 1.0
 x285_v8_t3 teammax_t3 1.0
 x285_v8_t3 teammin_t3 -1.0
 x285_v8_t3 slots_t3 -1.0
 x285_v8_t3 window_x285 1.0
 x285_v8_t3 bottleneck_x285 0.08097578248936423
 x286_v8_t3 obj 0.007968117059320746
 x286_v8_t3 one_v8 1.0
 x286_v8_t3 teammax_t3 1.0
 x286_v8_t3 teammin_t3 -1.0
 x286_v8_t3 slots_t3 -1.0
 x286_v8_t3 window_x286 1.0
 x286_v8_t3 bottleneck_x286 0.05991563850056323
 x287_v8_t3 obj 0.006528939641483256
 x287_v8_t3 one_v8 1.0
 x287_v8_t3 teammax_t3 1.0
 x287_v8_t3 teammin_t3 -1.0
 x287_v8_t3 slots_t3 -1.0
 x287_v8_t3 window_x287 1.0
 x287_v8_t3 bottleneck_x287 0.0477100637853344
 x288_v8_t3 obj 0.005958948281413293
 x288_v8_t3 one_v8 1.0
 x288_v8_t3 teammax_t3 1.0
 x288_v8_t3 teammin_t3 -1.0
 x288_v8_t3 slots_t3 -1.0
 x288_v8_t3 window_x288 1.0
 x288_v8_t3 bottleneck_x288 0.0412958625269791
 x289_v8_t3 obj 0.00739980749585463
 x289_v8_t3 one_v8 1.0
 x289_v8_t3 teammax_t3 1.0
 x289_v8_t3 teammin_t3 -1.0
 x289_v8_t3 slots_t3 -1.0
 x289_v8_t3 window_x289 1.0
 x289_v8_t3 bottleneck_x289 0.0430733583337631
 x290_v8_t3 obj 0.013880256056242945
 x290_v8_t3 one_v8 1.0
 x290_v8_t3 teammax_t3 1.0
 x290_v8_t3 teammin_t3 -1.0
 x290_v8_t3 slots_t3 -1.0
 x290_v8_t3 window_x290 1.0
 x290_v8_t3 bottleneck_x290 0.0651468805429105
 x291_v8_t3 obj 0.037760534780725816
 x291_v8_t3 one_v8 1.0
 x291_v8_t3 teammax_t3 1.0
 x291_v8_t3 teammin_t3 -1.0
 x291_v8_t3 slots_t3 -1.0
 x291_v8_t3 window_x291 1.0
 x291_v8_t3 bottleneck_x291 0.1391928299218892
 x292_v9_t3 obj 0.2766296076585501
 x292_v9_t3 one_v9 1.0
 x292_v9_t3 teammax_t3 1.0
 x292_v9_t3 teammin_t3 -1.0
 x292_v9_t3 slots_t3 -1.0
 x292_v9_t3 window_x292 1.0
 x292_v9_t3 bottleneck_x292 0.24872735217951578
 x293_v9_t3 obj 0.2766296076585501
 x293_v9_t3 one_v9 1.0
 x293_v9_t3 teammax_t3 1.0
 x293_v9_t3 teammin_t3 -1.0
 x293_v9_t3 slots_t3 -1.0
 x293_v9_t3 window_x293 1.0
 x293_v9_t3 bottleneck_x293 0.24872735217951578
 x294_v9_t3 obj 0.2766296076585501
 x294_v9_t3 one_v9 1.0
 x294_v9_t3 teammax_t3 1.0
 x294_v9_t3 teammin_t3 -1.0
 x294_v9_t3 slots_t3 -1.0
 x294_v9_t3 window_x294 1.0
 x294_v9_t3 bottleneck_x294 0.24872735217951578
 x295_v9_t3 obj 0.2766296076585501
 x295_v9_t3 one_v9 1.0
 x295_v9_t3 teammax_t3 1.0
 x295_v9_t3 teammin_t3 -1.0
 x295_v9_t3 slots_t3 -1.0
 x295_v9_t3 window_x295 1.0
 x295_v9_t3 bottleneck_x295 0.24872735217951578
 x296_v9_t3 obj 0.2766296076585501
 x296_v9_t3 one_v9 1.0
 x296_v9_t3 teammax_t3 1.0
 x296_v9_t3 teammin_t3 -1.0
 x296_v9_t3 slots_t3 -1.0
 x296_v9_t3 window_x296 1.0
 x296_v9_t3 bottleneck_x296 0.24872735217951578
 x297_v10_t3 obj 0.08397317788477272
 x297_v10_t3 one_v10 1.0
 x297_v10_t3 teammax_t3 1.0
 x297_v10_t3 teammin_t3 -1.0
 x297_v10_t3 slots_t3 -1.0
 x297_v10_t3 window_x297 1.0
 x297_v10_t3 bottleneck_x297 0.24586508685855807
 x298_v10_t3 obj 0.08801697821425725
 x298_v10_t3 one_v10 1.0
 x298_v10_t3 teammax_t3 1.0
 x298_v10_t3 teammin_t3 -1.0
 x298_v10_t3 slots_t3 -1.0
 x298_v10_t3 window_x298 1.0
 x298_v10_t3 bottleneck_x298 0.24123896420195182
 x299_v10_t3 obj 0.08357562275630644
 x299_v10_t3 one_v10 1.0
 x299_v10_t3 teammax_t3 1.0
 x299_v10_t3 teammin_t3 -1.0
 x299_v10_t3 slots_t3 -1.0
 x299_v10_t3 window_x299 1.0
 x299_v10_t3 bottleneck_x299 0.24664707248222217
 x300_v10_t3 obj 0.09065189564087478
 x300_v10_t3 one_v10 1.0
 x300_v10_t3 teammax_t3 1.0
 x300_v10_t3 teammin_t3 -1.0
 x300_v10_t3 slots_t3 -1.0
 x300_v10_t3 window_x300 1.0
 x300_v10_t3 bottleneck_x300 0.2866178374136081
 x301_v10_t3 obj 0.08719832944947047
 x301_v10_t3 one_v10 1.0
 x301_v10_t3 teammax_t3 1.0
 x301_v10_t3 teammin_t3 -1.0
 x301_v10_t3 slots_t3 -1.0
 x301_v10_t3 window_x301 1.0
 x301_v10_t3 bottleneck_x301 0.2636905383119603
 x302_v0_t0 obj 0.11142255685003924
 x302_v0_t0 one_v0 1.0
 x302_v0_t0 teammax_t0 1.0
 x302_v0_t0 teammin_t0 -1.0
 x302_v0_t0 slots_t0 -1.0
 x302_v0_t0 window_x302 1.0
 x302_v0_t0 bottleneck_x302 0.1433177282563986
 x303_v0_t0 obj 0.12240333972699263
 x303_v0_t0 one_v0 1.0
 x303_v0_t0 teammax_t0 1.0
 x303_v0_t0 teammin_t0 -1.0
 x303_v0_t0 slots_t0 -1.0
 x303_v0_t0 window_x303 1.0
 x303_v0_t0 bottleneck_x303 0.15879796659744314
 x304_v0_t0 obj 0.291577474668078
 x304_v0_t0 one_v0 1.0
 x304_v0_t0 teammax_t0 1.0
 x304_v0_t0 teammin_t0 -1.0
 x304_v0_t0 slots_t0 -1.0
 x304_v0_t0 window_x304 1.0
 x304_v0_t0 bottleneck_x304 0.10853670554060103
 x305_v0_t0 obj 0.12240333972699263
 x305_v0_t0 one_v0 1.0
 x305_v0_t0 teammax_t0 1.0
 x305_v0_t0 teammin_t0 -1.0
 x305_v0_t0 slots_t0 -1.0
 x305_v0_t0 window_x305 1.0
 x305_v0_t0 bottleneck_x305 0.15879796659744314
 x306_v0_t0 obj 0.13238958406198242
 x306_v0_t0 one_v0 1.0
 x306_v0_t0 teammax_t0 1.0
 x306_v0_t0 teammin_t0 -1.0
 x306_v0_t0 slots_t0 -1.0
 x306_v0_t0 window_x306 1.0
 x306_v0_t0 bottleneck_x306 0.15298641036270552
 x307_v1_t0 obj 0.5385648377758434
 x307_v1_t0 one_v1 1.0
 x307_v1_t0 teammax_t0 1.0
 x307_v1_t0 teammin_t0 -1.0
 x307_v1_t0 slots_t0 -1.0
 x307_v1_t0 window_x307 1.0
 x307_v1_t0 bottleneck_x307 0.5074023829921959
 x308_v1_t0 obj 0.5385560005927418
 x308_v1_t0 one_v1 1.0
 x308_v1_t0 teammax_t0 1.0
 x308_v1_t0 teammin_t0 -1.0
 x308_v1_t0 slots_t0 -1.0
 x308_v1_t0 window_x308 1.0
 x308_v1_t0 bottleneck_x308 0.5079858057489757
 x309_v1_t0 obj 0.7275441148647472
 x309_v1_t0 one_v1 1.0
 x309_v1_t0 teammax_t0 1.0
 x309_v1_t0 teammin_t0 -1.0
 x309_v1_t0 slots_t0 -1.0
 x309_v1_t0 window_x309 1.0
 x309_v1_t0 bottleneck_x309 0.4759301041495712
 x310_v1_t0 obj 0.7275441148647472
 x310_v1_t0 one_v1 1.0
 x310_v1_t0 teammax_t0 1.0
 x310_v1_t0 teammin_t0 -1.0
 x310_v1_t0 slots_t0 -1.0
 x310_v1_t0 window_x310 1.0
 x310_v1_t0 bottleneck_x310 0.4759301041495712
 x311_v1_t0 obj 0.7275441148647472
 x311_v1_t0 one_v1 1.0
 x311_v1_t0 teammax_t0 1.0
 x311_v1_t0 teammin_t0 -1.0
 x311_v1_t0 slots_t0 -1.0
 x311_v1_t0 window_x311 1.0
 x311_v1_t0 bottleneck_x311 0.4759301041495712
 x312_v2_t0 obj 0.33333962810132595
 x312_v2_t0 one_v2 1.0
 x312_v2_t0 teammax_t0 1.0
 x312_v2_t0 teammin_t0 -1.0
 x312_v2_t0 slots_t0 -1.0
 x312_v2_t0 window_x312 1.0
 x312_v2_t0 bottleneck_x312 0.2838039972987622
 x313_v2_t0 obj 0.32646366366572327
 x313_v2_t0 one_v2 1.0
 x313_v2_t0 teammax_t0 1.0
 x313_v2_t0 teammin_t0 -1.0
 x313_v2_t0 slots_t0 -1.0
 x313_v2_t0 window_x313 1.0
 x313_v2_t0 bottleneck_x313 0.3070484034832298
 x314_v2_t0 obj 0.3420615686895775
 x314_v2_t0 one_v2 1.0
 x314_v2_t0 teammax_t0 1.0
 x314_v2_t0 teammin_t0 -1.0
 x314_v2_t0 slots_t0 -1.0
 x314_v2_t0 window_x314 1.0
 x314_v2_t0 bottleneck_x314 0.3054267709417565
 x315_v2_t0 obj 0.3069562773405588
 x315_v2_t0 one_v2 1.0
 x315_v2_t0 teammax_t0 1.0
 x315_v2_t0 teammin_t0 -1.0
 x315_v2_t0 slots_t0 -1.0
 x315_v2_t0 window_x315 1.0
 x315_v2_t0 bottleneck_x315 0.3316741125463375
 x316_v2_t0 obj 0.3132097498547176
 x316_v2_t0 one_v2 1.0
 x316_v2_t0 teammax_t0 1.0
 x316_v2_t0 teammin_t0 -1.0
 x316_v2_t0 slots_t0 -1.0
 x316_v2_t0 window_x316 1.0
 x316_v2_t0 bottleneck_x316 0.3442604169465995
 x317_v3_t0 obj 0.23899862102494812
 x317_v3_t0 one_v3 1.0
 x317_v3_t0 teammax_t0 1.0
 x317_v3_t0 teammin_t0 -1.0
 x317_v3_t0 slots_t0 -1.0
 x317_v3_t0 window_x317 1.0
 x317_v3_t0 bottleneck_x317 0.33505093580349027
 x318_v3_t0 obj 0.23724643887553132
 x318_v3_t0 one_v3 1.0
 x318_v3_t0 teammax_t0 1.0
 x318_v3_t0 teammin_t0 -1.0
 x318_v3_t0 slots_t0 -1.0
 x318_v3_t0 window_x318 1.0
 x318_v3_t0 bottleneck_x318 0.3369575956966996
 x319_v3_t0 obj 0.24140266780437367
 x319_v3_t0 one_v3 1.0
 x319_v3_t0 teammax_t0 1.0
 x319_v3_t0 teammin_t0 -1.0
 x319_v3_t0 slots_t0 -1.0
 x319_v3_t0 window_x319 1.0
 x319_v3_t0 bottleneck_x319 0.3318433567338766
 x320_v3_t0 obj 0.24140266780437367
 x320_v3_t0 one_v3 1.0
 x320_v3_t0 teammax_t0 1.0
 x320_v3_t0 teammin_t0 -1.0
 x320_v3_t0 slots_t0 -1.0
 x320_v3_t0 window_x320 1.0
 x320_v3_t0 bottleneck_x320 0.3318433567338766
 x321_v3_t0 obj 0.24140266780437367
 x321_v3_t0 one_v3 1.0
 x321_v3_t0 teammax_t0 1.0
 x321_v3_t0 teammin_t0 -1.0
 x321_v3_t0 slots_t0 -1.0
 x321_v3_t0 window_x321 1.0
 x321_v3_t0 bottleneck_x321 0.3318433567338766
 x322_v4_t0 obj 0.2936956584384682
 x322_v4_t0 one_v4 1.0
 x322_v4_t0 teammax_t0 1.0
 x322_v4_t0 teammin_t0 -1.0
 x322_v4_t0 slots_t0 -1.0
 x322_v4_t0 window_x322 1.0
 x322_v4_t0 bottleneck_x322 0.4011828151793789
 x323_v4_t0 obj 0.28722079192827554
 x323_v4_t0 one_v4 1.0
 x323_v4_t0 teammax_t0 1.0
 x323_v4_t0 teammin_t0 -1.0
 x323_v4_t0 slots_t0 -1.0
 x323_v4_t0 window_x323 1.0
 x323_v4_t0 bottleneck_x323 0.4211065919089225
 x324_v4_t0 obj 0.29625541664591337
 x324_v4_t0 one_v4 1.0
 x324_v4_t0 teammax_t0 1.0
 x324_v4_t0 teammin_t0 -1.0
 x324_v4_t0 slots_t0 -1.0
 x324_v4_t0 window_x324 1.0
 x324_v4_t0 bottleneck_x324 0.42372813589901687
 x325_v4_t0 obj 0.28925602698709896
 x325_v4_t0 one_v4 1.0
 x325_v4_t0 teammax_t0 1.0
 x325_v4_t0 teammin_t0 -1.0
 x325_v4_t0 slots_t0 -1.0
 x325_v4_t0 window_x325 1.0
 x325_v4_t0 bottleneck_x325 0.41633413039410766
 x326_v4_t0 obj 0.2897805501357208
 x326_v4_t0 one_v4 1.0
 x326_v4_t0 teammax_t0 1.0
 x326_v4_t0 teammin_t0 -1.0
 x326_v4_t0 slots_t0 -1.0
 x326_v4_t0 window_x326 1.0
 x326_v4_t0 bottleneck_x326 0.4436519126285605
 x327_v5_t0 obj 0.13673091723634853
 x327_v5_t0 one_v5 1.0
 x327_v5_t0 teammax_t0 1.0
 x327_v5_t0 teammin_t0 -1.0
 x327_v5_t0 slots_t0 -1.0
 x327_v5_t0 window_x327 1.0
 x327_v5_t0 bottleneck_x327 0.17150109136212313
 x328_v5_t0 obj 0.14910676697981856
 x328_v5_t0 one_v5 1.0
 x328_v5_t0 teammax_t0 1.0
 x328_v5_t0 teammin_t0 -1.0
 x328_v5_t0 slots_t0 -1.0
 x328_v5_t0 window_x328 1.0
 x328_v5_t0 bottleneck_x328 0.16955134679400485
 x329_v5_t0 obj 0.1549871506804642
 x329_v5_t0 one_v5 1.0
 x329_v5_t0 teammax_t0 1.0
 x329_v5_t0 teammin_t0 -1.0
 x329_v5_t0 slots_t0 -1.0
 x329_v5_t0 window_x329 1.0
 x329_v5_t0 bottleneck_x329 0.18413318404436813
 x330_v5_t0 obj 0.13051504538656367
 x330_v5_t0 one_v5 1.0
 x330_v5_t0 teammax_t0 1.0
 x330_v5_t0 teammin_t0 -1.0
 x330_v5_t0 slots_t0 -1.0
 x330_v5_t0 window_x330 1.0
 x330_v5_t0 bottleneck_x330 0.19223258876989152
 x331_v5_t0 obj 0.14662883406058239
 x331_v5_t0 one_v5 1.0
 x331_v5_t0 teammax_t0 1.0
 x331_v5_t0 teammin_t0 -1.0
 x331_v5_t0 slots_t0 -1.0
 x331_v5_t0 window_x331 1.0
 x331_v5_t0 bottleneck_x331 0.19127292566402254
 x332_v6_t0 obj 0.41012472400989936
 x332_v6_t0 one_v6 1.0
 x332_v6_t0 teammax_t0 1.0
 x332_v6_t0 teammin_t0 -1.0
 x332_v6_t0 slots_t0 -1.0
 x332_v6_t0 window_x332 1.0
 x332_v6_t0 bottleneck_x332 0.3916911739199082
 x333_v6_t0 obj 0.41608694914122596
 x333_v6_t0 one_v6 1.0
 x333_v6_t0 teammax_t0 1.0
 x333_v6_t0 teammin_t0 -1.0
 x333_v6_t0 slots_t0 -1.0
 x333_v6_t0 window_x333 1.0
 x333_v6_t0 bottleneck_x333 0.3933007357769896
 x334_v6_t0 obj 0.42467690899538
 x334_v6_t0 one_v6 1.0
 x334_v6_t0 teammax_t0 1.0
 x334_v6_t0 teammin_t0 -1.0
 x334_v6_t0 slots_t0 -1.0
 x334_v6_t0 window_x334 1.0
 x334_v6_t0 bottleneck_x334 0.3689400223869414
 x335_v6_t0 obj 0.42467690899538
 x335_v6_t0 one_v6 1.0
 x335_v6_t0 teammax_t0 1.0
 x335_v6_t0 teammin_t0 -1.0
 x335_v6_t0 slots_t0 -1.0
 x335_v6_t0 window_x335 1.0
 x335_v6_t0 bottleneck_x335 0.3689400223869414
 x336_v6_t0 obj 0.42467690899538
 x336_v6_t0 one_v6 1.0
 x336_v6_t0 teammax_t0 1.0
 x336_v6_t0 teammin_t0 -1.0
 x336_v6_t0 slots_t0 -1.0
 x336_v6_t0 window_x336 1.0
 x336_v6_t0 bottleneck_x336 0.3689400223869414
 x337_v7_t0 obj 0.15991586585655565
 x337_v7_t0 one_v7 1.0
 x337_v7_t0 teammax_t0 1.0
 x337_v7_t0 teammin_t0 -1.0
 x337_v7_t0 slots_t0 -1.0
 x337_v7_t0 window_x337 1.0
 x337_v7_t0 bottleneck_x337 0.32413253269084846
 x338_v7_t0 obj 0.15905974637850143
 x338_v7_t0 one_v7 1.0
 x338_v7_t0 teammax_t0 1.0
 x338_v7_t0 teammin_t0 -1.0
 x338_v7_t0 slots_t0 -1.0
 x338_v7_t0 window_x338 1.0
 x338_v7_t0 bottleneck_x338 0.3332625367884785
 x339_v7_t0 obj 0.27624265086755195
 x339_v7_t0 one_v7 1.0
 x339_v7_t0 teammax_t0 1.0
 x339_v7_t0 teammin_t0 -1.0
 x339_v7_t0 slots_t0 -1.0
 x339_v7_t0 window_x339 1.0
 x339_v7_t0 bottleneck_x339 0.3008731161364461
 x340_v7_t0 obj 0.17406418225570716
 x340_v7_t0 one_v7 1.0
 x340_v7_t0 teammax_t0 1.0
 x340_v7_t0 teammin_t0 -1.0
 x340_v7_t0 slots_t0 -1.0
 x340_v7_t0 window_x340 1.0
 x340_v7_t0 bottleneck_x340 0.3425153157208389
 x341_v7_t0 obj 0.17406418225570716
 x341_v7_t0 one_v7 1.0
 x341_v7_t0 teammax_t0 1.0
 x341_v7_t0 teammin_t0 -1.0
 x341_v7_t0 slots_t0 -1.0
 x341_v7_t0 window_x341 1.0
 x341_v7_t0 bottleneck_x341 0.3425153157208389
 x342_v8_t0 obj 0.09625868142172184
 x342_v8_t0 one_v8 1.0
 x342_v8_t0 teammax_t0 1.0
 x342_v8_t0 teammin_t0 -1.0
 x342_v8_t0 slots_t0 -1.0
 x342_v8_t0 window_x342 1.0
 x342_v8_t0 bottleneck_x342 0.12817302839346023
 x343_v8_t0 obj 0.10563081457784766
 x343_v8_t0 one_v8 1.0
 x343_v8_t0 teammax_t0 1.0
 x343_v8_t0 teammin_t0 -1.0
 x343_v8_t0 slots_t0 -1.0
 x343_v8_t0 window_x343 1.0
 x343_v8_t0 bottleneck_x343 0.14068896577558135
 x344_v8_t0 obj 0.10563081457784766
 x344_v8_t0 one_v8 1.0
 x344_v8_t0 teammax_t0 1.0
 x344_v8_t0 teammin_t0 -1.0
 x344_v8_t0 slots_t0 -1.0
 x344_v8_t0 window_x344 1.0
 x344_v8_t0 bottleneck_x344 0.14068896577558135
 x345_v8_t0 obj 0.113851083637834
 x345_v8_t0 one_v8 1.0
 x345_v8_t0 teammax_t0 1.0
 x345_v8_t0 teammin_t0 -1.0
 x345_v8_t0 slots_t0 -1.0
 x345_v8_t0 window_x345 1.0
 x345_v8_t0 bottleneck_x345 0.13614644218268096
 x346_v8_t0 obj 0.15063920129591704
 x346_v8_t0 one_v8 1.0
 x346_v8_t0 teammax_t0 1.0
 x346_v8_t0 teammin_t0 -1.0
 x346_v8_t0 slots_t0 -1.0
 x346_v8_t0 window_x346 1.0
 x346_v8_t0 bottleneck_x346 0.14745278238513654
 x347_v9_t0 obj 0.4711737472303845
 x347_v9_t0 one_v9 1.0
 x347_v9_t0 teammax_t0 1.0
 x347_v9_t0 teammin_t0 -1.0
 x347_v9_t0 slots_t0 -1.0
 x347_v9_t0 window_x347 1.0
 x347_v9_t0 bottleneck_x347 0.22610865440229494
 x348_v9_t0 obj 0.4711737472303845
 x348_v9_t0 one_v9 1.0
 x348_v9_t0 teammax_t0 1.0
 x348_v9_t0 teammin_t0 -1.0
 x348_v9_t0 slots_t0 -1.0
 x348_v9_t0 window_x348 1.0
 x348_v9_t0 bottleneck_x348 0.22610865440229494
 x349_v9_t0 obj 0.41943263286895194
 x349_v9_t0 one_v9 1.0
 x349_v9_t0 teammax_t0 1.0
 x349_v9_t0 teammin_t0 -1.0
 x349_v9_t0 slots_t0 -1.0
 x349_v9_t0 window_x349 1.0
 x349_v9_t0 bottleneck_x349 0.23417557352886142
 x350_v9_t0 obj 0.41943263286895194
 x350_v9_t0 one_v9 1.0
 x350_v9_t0 teammax_t0 1.0
 x350_v9_t0 teammin_t0 -1.0
 x350_v9_t0 slots_t0 -1.0
 x350_v9_t0 window_x350 1.0
 x350_v9_t0 bottleneck_x350 0.23417557352886142
 x351_v9_t0 obj 0.41943263286895194
 x351_v9_t0 one_v9 1.0
 x351_v9_t0 teammax_t0 1.0
 x351_v9_t0 teammin_t0 -1.0
 x351_v9_t0 slots_t0 -1.0
 x351_v9_t0 window_x351 1.0
 x351_v9_t0 bottleneck_x351 0.23417557352886142
 x352_v10_t0 obj 0.034262255957219524
 x352_v10_t0 one_v10 1.0
 x352_v10_t0 teammax_t0 1.0
 x352_v10_t0 teammin_t0 -1.0
 x352_v10_t0 slots_t0 -1.0
 x352_v10_t0 window_x352 1.0
 x352_v10_t0 bottleneck_x352 0.027996467779809818
 x353_v10_t0 obj 0.03651212000832023
 x353_v10_t0 one_v10 1.0
 x353_v10_t0 teammax_t0 1.0
 x353_v10_t0 teammin_t0 -1.0
 x353_v10_t0 slots_t0 -1.0
 x353_v10_t0 window_x353 1.0
 x353_v10_t0 bottleneck_x353 0.02874524631159648
 x354_v10_t0 obj 0.03200660682564259
 x354_v10_t0 one_v10 1.0
 x354_v10_t0 teammax_t0 1.0
 x354_v10_t0 teammin_t0 -1.0
 x354_v10_t0 slots_t0 -1.0
 x354_v10_t0 window_x354 1.0
 x354_v10_t0 bottleneck_x354 0.059597871922834
 x355_v10_t0 obj 0.03723078025243165
 x355_v10_t0 one_v10 1.0
 x355_v10_t0 teammax_t0 1.0
 x355_v10_t0 teammin_t0 -1.0
 x355_v10_t0 slots_t0 -1.0
 x355_v10_t0 window_x355 1.0
 x355_v10_t0 bottleneck_x355 0.05963856261597782
 x356_v10_t0 obj 0.032667342408455764
 x356_v10_t0 one_v10 1.0
 x356_v10_t0 teammax_t0 1.0
 x356_v10_t0 teammin_t0 -1.0
 x356_v10_t0 slots_t0 -1.0
 x356_v10_t0 window_x356 1.0
 x356_v10_t0 bottleneck_x356 0.0769145415983353
 x357_v0_t1 obj 0.43719821176357665
 x357_v0_t1 one_v0 1.0
 x357_v0_t1 teammax_t1 1.0
 x357_v0_t1 teammin_t1 -1.0
 x357_v0_t1 slots_t1 -1.0
 x357_v0_t1 window_x357 1.0
 x357_v0_t1 bottleneck_x357 0.452396918815602
 x358_v0_t1 obj 0.41405512811070616
 x358_v0_t1 one_v0 1.0
 x358_v0_t1 teammax_t1 1.0
 x358_v0_t1 teammin_t1 -1.0
 x358_v0_t1 slots_t1 -1.0
 x358_v0_t1 window_x358 1.0
 x358_v0_t1 bottleneck_x358 0.46702326502634955
 x359_v0_t1 obj 0.43456251507288424
 x359_v0_t1 one_v0 1.0
 x359_v0_t1 teammax_t1 1.0
 x359_v0_t1 teammin_t1 -1.0
 x359_v0_t1 slots_t1 -1.0
 x359_v0_t1 window_x359 1.0
 x359_v0_t1 bottleneck_x359 0.46540755859781124
 x360_v0_t1 obj 0.4256332782785484
 x360_v0_t1 one_v0 1.0
 x360_v0_t1 teammax_t1 1.0
 x360_v0_t1 teammin_t1 -1.0
 x360_v0_t1 slots_t1 -1.0
 x360_v0_t1 window_x360 1.0
 x360_v0_t1 bottleneck_x360 0.5630534646902633
 x361_v0_t1 obj 0.631991802532166
 x361_v0_t1 one_v0 1.0
 x361_v0_t1 teammax_t1 1.0
 x361_v0_t1 teammin_t1 -1.0
 x361_v0_t1 slots_t1 -1.0
 x361_v0_t1 window_x361 1.0
 x361_v0_t1 bottleneck_x361 0.49832198924090354
 x362_v1_t1 obj 0.1817502341824192
 x362_v1_t1 one_v1 1.0
 x362_v1_t1 teammax_t1 1.0
 x362_v1_t1 teammin_t1 -1.0
 x362_v1_t1 slots_t1 -1.0
 x362_v1_t1 window_x362 1.0
 x362_v1_t1 bottleneck_x362 0.09663422488284265
 x363_v1_t1 obj 0.19367557354566964
 x363_v1_t1 one_v1 1.0
 x363_v1_t1 teammax_t1 1.0
 x363_v1_t1 teammin_t1 -1.0
 x363_v1_t1 slots_t1 -1.0
 x363_v1_t1 window_x363 1.0
 x363_v1_t1 bottleneck_x363 0.09728913867470831
 x364_v1_t1 obj 0.16235059163168328
 x364_v1_t1 one_v1 1.0
 x364_v1_t1 teammax_t1 1.0
 x364_v1_t1 teammin_t1 -1.0
 x364_v1_t1 slots_t1 -1.0
 x364_v1_t1 window_x364 1.0
 x364_v1_t1 bottleneck_x364 0.11679093362237158
 x365_v1_t1 obj 0.1817502341824192
 x365_v1_t1 one_v1 1.0
 x365_v1_t1 teammax_t1 1.0
 x365_v1_t1 teammin_t1 -1.0
 x365_v1_t1 slots_t1 -1.0
 x365_v1_t1 window_x365 1.0
 x365_v1_t1 bottleneck_x365 0.09663422488284265
 x366_v1_t1 obj 0.1665848512487404
 x366_v1_t1 one_v1 1.0
 x366_v1_t1 teammax_t1 1.0
 x366_v1_t1 teammin_t1 -1.0
 x366_v1_t1 slots_t1 -1.0
 x366_v1_t1 window_x366 1.0
 x366_v1_t1 bottleneck_x366 0.10692080933226313
 x367_v2_t1 obj 0.3881042173194441
 x367_v2_t1 one_v2 1.0
 x367_v2_t1 teammax_t1 1.0
 x367_v2_t1 teammin_t1 -1.0
 x367_v2_t1 slots_t1 -1.0
 x367_v2_t1 window_x367 1.0
 x367_v2_t1 bottleneck_x367 0.22220361798850294
 x368_v2_t1 obj 0.3606602066160402
 x368_v2_t1 one_v2 1.0
 x368_v2_t1 teammax_t1 1.0
 x368_v2_t1 teammin_t1 -1.0
 x368_v2_t1 slots_t1 -1.0
 x368_v2_t1 window_x368 1.0
 x368_v2_t1 bottleneck_x368 0.23904607726148486
 x369_v2_t1 obj 0.3799326895808558
 x369_v2_t1 one_v2 1.0
 x369_v2_t1 teammax_t1 1.0
 x369_v2_t1 teammin_t1 -1.0
 x369_v2_t1 slots_t1 -1.0
 x369_v2_t1 window_x369 1.0
 x369_v2_t1 bottleneck_x369 0.24154622696739558
 x370_v2_t1 obj 0.35248867887745183
 x370_v2_t1 one_v2 1.0
 x370_v2_t1 teammax_t1 1.0
 x370_v2_t1 teammin_t1 -1.0
 x370_v2_t1 slots_t1 -1.0
 x370_v2_t1 window_x370 1.0
 x370_v2_t1 bottleneck_x370 0.25838868624037753
 x371_v2_t1 obj 0.34740693638677916
 x371_v2_t1 one_v2 1.0
 x371_v2_t1 teammax_t1 1.0
 x371_v2_t1 teammin_t1 -1.0
 x371_v2_t1 slots_t1 -1.0
 x371_v2_t1 window_x371 1.0
 x371_v2_t1 bottleneck_x371 0.24152281516700297
 x372_v3_t1 obj 0.15762394274858726
 x372_v3_t1 one_v3 1.0
 x372_v3_t1 teammax_t1 1.0
 x372_v3_t1 teammin_t1 -1.0
 x372_v3_t1 slots_t1 -1.0
 x372_v3_t1 window_x372 1.0
 x372_v3_t1 bottleneck_x372 0.11509671282064766
 x373_v3_t1 obj 0.1398011082113192
 x373_v3_t1 one_v3 1.0
 x373_v3_t1 teammax_t1 1.0
 x373_v3_t1 teammin_t1 -1.0
 x373_v3_t1 slots_t1 -1.0
 x373_v3_t1 window_x373 1.0
 x373_v3_t1 bottleneck_x373 0.12578519659004003
 x374_v3_t1 obj 0.26868724925516957
 x374_v3_t1 one_v3 1.0
 x374_v3_t1 teammax_t1 1.0
 x374_v3_t1 teammin_t1 -1.0
 x374_v3_t1 slots_t1 -1.0
 x374_v3_t1 window_x374 1.0
 x374_v3_t1 bottleneck_x374 0.09790400149931873
 x375_v3_t1 obj 0.14130629399186717
 x375_v3_t1 one_v3 1.0
 x375_v3_t1 teammax_t1 1.0
 x375_v3_t1 teammin_t1 -1.0
 x375_v3_t1 slots_t1 -1.0
 x375_v3_t1 window_x375 1.0
 x375_v3_t1 bottleneck_x375 0.1538503318146599
 x376_v3_t1 obj 0.34381376671707453
 x376_v3_t1 one_v3 1.0
 x376_v3_t1 teammax_t1 1.0
 x376_v3_t1 teammin_t1 -1.0
 x376_v3_t1 slots_t1 -1.0
 x376_v3_t1 window_x376 1.0
 x376_v3_t1 bottleneck_x376 0.09643082551111702
 x377_v4_t1 obj 0.28719537893537705
 x377_v4_t1 one_v4 1.0
 x377_v4_t1 teammax_t1 1.0
 x377_v4_t1 teammin_t1 -1.0
 x377_v4_t1 slots_t1 -1.0
 x377_v4_t1 window_x377 1.0
 x377_v4_t1 bottleneck_x377 0.3135623392827712
 x378_v4_t1 obj 0.2613522688563383
 x378_v4_t1 one_v4 1.0
 x378_v4_t1 teammax_t1 1.0
 x378_v4_t1 teammin_t1 -1.0
 x378_v4_t1 slots_t1 -1.0
 x378_v4_t1 window_x378 1.0
 x378_v4_t1 bottleneck_x378 0.3279987329453272
 x379_v4_t1 obj 0.44823717336992147
 x379_v4_t1 one_v4 1.0
 x379_v4_t1 teammax_t1 1.0
 x379_v4_t1 teammin_t1 -1.0
 x379_v4_t1 slots_t1 -1.0
 x379_v4_t1 window_x379 1.0
 x379_v4_t1 bottleneck_x379 0.2903410149007166
 x380_v4_t1 obj 0.2897551371428223
 x380_v4_t1 one_v4 1.0
 x380_v4_t1 teammax_t1 1.0
 x380_v4_t1 teammin_t1 -1.0
 x380_v4_t1 slots_t1 -1.0
 x380_v4_t1 window_x380 1.0
 x380_v4_t1 bottleneck_x380 0.33610766000240916
 x381_v4_t1 obj 0.2639120270637835
 x381_v4_t1 one_v4 1.0
 x381_v4_t1 teammax_t1 1.0
 x381_v4_t1 teammin_t1 -1.0
 x381_v4_t1 slots_t1 -1.0
 x381_v4_t1 window_x381 1.0
 x381_v4_t1 bottleneck_x381 0.35054405366496516
 x382_v5_t1 obj 0.4561893584072033
 x382_v5_t1 one_v5 1.0
 x382_v5_t1 teammax_t1 1.0
 x382_v5_t1 teammin_t1 -1.0
 x382_v5_t1 slots_t1 -1.0
 x382_v5_t1 window_x382 1.0
 x382_v5_t1 bottleneck_x382 0.5683549479562121
 x383_v5_t1 obj 0.4313799727313261
 x383_v5_t1 one_v5 1.0
 x383_v5_t1 teammax_t1 1.0
 x383_v5_t1 teammin_t1 -1.0
 x383_v5_t1 slots_t1 -1.0
 x383_v5_t1 window_x383 1.0
 x383_v5_t1 bottleneck_x383 0.5833766008213042
 x384_v5_t1 obj 0.42415128307293043
 x384_v5_t1 one_v5 1.0
 x384_v5_t1 teammax_t1 1.0
 x384_v5_t1 teammin_t1 -1.0
 x384_v5_t1 slots_t1 -1.0
 x384_v5_t1 window_x384 1.0
 x384_v5_t1 bottleneck_x384 0.5818946719836302
 x385_v5_t1 obj 0.6105817794466292
 x385_v5_t1 one_v5 1.0
 x385_v5_t1 teammax_t1 1.0
 x385_v5_t1 teammin_t1 -1.0
 x385_v5_t1 slots_t1 -1.0
 x385_v5_t1 window_x385 1.0
 x385_v5_t1 bottleneck_x385 0.5964843871320226
 x386_v5_t1 obj 0.4885247865954525
 x386_v5_t1 one_v5 1.0
 x386_v5_t1 teammax_t1 1.0
 x386_v5_t1 teammin_t1 -1.0
 x386_v5_t1 slots_t1 -1.0
 x386_v5_t1 window_x386 1.0
 x386_v5_t1 bottleneck_x386 0.6388815793219967
 x387_v6_t1 obj 0.20378687709842325
 x387_v6_t1 one_v6 1.0
 x387_v6_t1 teammax_t1 1.0
 x387_v6_t1 teammin_t1 -1.0
 x387_v6_t1 slots_t1 -1.0
 x387_v6_t1 window_x387 1.0
 x387_v6_t1 bottleneck_x387 0.09932171818894119
 x388_v6_t1 obj 0.2146369964331568
 x388_v6_t1 one_v6 1.0
 x388_v6_t1 teammax_t1 1.0
 x388_v6_t1 teammin_t1 -1.0
 x388_v6_t1 slots_t1 -1.0
 x388_v6_t1 window_x388 1.0
 x388_v6_t1 bottleneck_x388 0.1028499764313678
 x389_v6_t1 obj 0.18694794991990107
 x389_v6_t1 one_v6 1.0
 x389_v6_t1 teammax_t1 1.0
 x389_v6_t1 teammin_t1 -1.0
 x389_v6_t1 slots_t1 -1.0
 x389_v6_t1 window_x389 1.0
 x389_v6_t1 bottleneck_x389 0.11896015486639397
 x390_v6_t1 obj 0.18720700654153644
 x390_v6_t1 one_v6 1.0
 x390_v6_t1 teammax_t1 1.0
 x390_v6_t1 teammin_t1 -1.0
 x390_v6_t1 slots_t1 -1.0
 x390_v6_t1 window_x390 1.0
 x390_v6_t1 bottleneck_x390 0.12235459995177984
 x391_v6_t1 obj 0.32831612501878626
 x391_v6_t1 one_v6 1.0
 x391_v6_t1 teammax_t1 1.0
 x391_v6_t1 teammin_t1 -1.0
 x391_v6_t1 slots_t1 -1.0
 x391_v6_t1 window_x391 1.0
 x391_v6_t1 bottleneck_x391 0.12065669792890299
 x392_v7_t1 obj 0.5521829318370736
 x392_v7_t1 one_v7 1.0
 x392_v7_t1 teammax_t1 1.0
 x392_v7_t1 teammin_t1 -1.0
 x392_v7_t1 slots_t1 -1.0
 x392_v7_t1 window_x392 1.0
 x392_v7_t1 bottleneck_x392 0.5352212429000539
 x393_v7_t1 obj 0.522363958668952
 x393_v7_t1 one_v7 1.0
 x393_v7_t1 teammax_t1 1.0
 x393_v7_t1 teammin_t1 -1.0
 x393_v7_t1 slots_t1 -1.0
 x393_v7_t1 window_x393 1.0
 x393_v7_t1 bottleneck_x393 0.5525900290253166
 x394_v7_t1 obj 0.5142075571719976
 x394_v7_t1 one_v7 1.0
 x394_v7_t1 teammax_t1 1.0
 x394_v7_t1 teammin_t1 -1.0
 x394_v7_t1 slots_t1 -1.0
 x394_v7_t1 window_x394 1.0
 x394_v7_t1 bottleneck_x394 0.5534159562870188
 x395_v7_t1 obj 0.5408352038693394
 x395_v7_t1 one_v7 1.0
 x395_v7_t1 teammax_t1 1.0
 x395_v7_t1 teammin_t1 -1.0
 x395_v7_t1 slots_t1 -1.0
 x395_v7_t1 window_x395 1.0
 x395_v7_t1 bottleneck_x395 0.6459352609197074
 x396_v7_t1 obj 0.5110162307012177
 x396_v7_t1 one_v7 1.0
 x396_v7_t1 teammax_t1 1.0
 x396_v7_t1 teammin_t1 -1.0
 x396_v7_t1 slots_t1 -1.0
 x396_v7_t1 window_x396 1.0
 x396_v7_t1 bottleneck_x396 0.6633040470449701
 x397_v8_t1 obj 0.4798553485389168
 x397_v8_t1 one_v8 1.0
 x397_v8_t1 teammax_t1 1.0
 x397_v8_t1 teammin_t1 -1.0
 x397_v8_t1 slots_t1 -1.0
 x397_v8_t1 window_x397 1.0
 x397_v8_t1 bottleneck_x397 0.32763808353641777
 x398_v8_t1 obj 0.35749432162440886
 x398_v8_t1 one_v8 1.0
 x398_v8_t1 teammax_t1 1.0
 x398_v8_t1 teammin_t1 -1.0
 x398_v8_t1 slots_t1 -1.0
 x398_v8_t1 window_x398 1.0
 x398_v8_t1 bottleneck_x398 0.43153339213168146
 x399_v8_t1 obj 0.33774162602259583
 x399_v8_t1 one_v8 1.0
 x399_v8_t1 teammax_t1 1.0
 x399_v8_t1 teammin_t1 -1.0
 x399_v8_t1 slots_t1 -1.0
 x399_v8_t1 window_x399 1.0
 x399_v8_t1 bottleneck_x399 0.44335894864249864
 x400_v8_t1 obj 0.3583112594165295
 x400_v8_t1 one_v8 1.0
 x400_v8_t1 teammax_t1 1.0
 x400_v8_t1 teammin_t1 -1.0
 x400_v8_t1 slots_t1 -1.0
 x400_v8_t1 window_x400 1.0
 x400_v8_t1 bottleneck_x400 0.43908335641985596
 x401_v8_t1 obj 0.3385585638147165
 x401_v8_t1 one_v8 1.0
 x401_v8_t1 teammax_t1 1.0
 x401_v8_t1 teammin_t1 -1.0
 x401_v8_t1 slots_t1 -1.0
 x401_v8_t1 window_x401 1.0
 x401_v8_t1 bottleneck_x401 0.4509089129306731
 x402_v9_t1 obj 0.6915851239405699
 x402_v9_t1 one_v9 1.0
 x402_v9_t1 teammax_t1 1.0
 x402_v9_t1 teammin_t1 -1.0
 x402_v9_t1 slots_t1 -1.0
 x402_v9_t1 window_x402 1.0
 x402_v9_t1 bottleneck_x402 0.17636045996183017
 x403_v9_t1 obj 0.6915851239405699
 x403_v9_t1 one_v9 1.0
 x403_v9_t1 teammax_t1 1.0
 x403_v9_t1 teammin_t1 -1.0
 x403_v9_t1 slots_t1 -1.0
 x403_v9_t1 window_x403 1.0
 x403_v9_t1 bottleneck_x403 0.17636045996183017
 x404_v9_t1 obj 0.6680913875050806
 x404_v9_t1 one_v9 1.0
 x404_v9_t1 teammax_t1 1.0
 x404_v9_t1 teammin_t1 -1.0
 x404_v9_t1 slots_t1 -1.0
 x404_v9_t1 window_x404 1.0
 x404_v9_t1 bottleneck_x404 0.18959382081917311
 x405_v9_t1 obj 0.6680913875050806
 x405_v9_t1 one_v9 1.0
 x405_v9_t1 teammax_t1 1.0
 x405_v9_t1 teammin_t1 -1.0
 x405_v9_t1 slots_t1 -1.0
 x405_v9_t1 window_x405 1.0
 x405_v9_t1 bottleneck_x405 0.18959382081917311
 x406_v9_t1 obj 0.6915851239405699
 x406_v9_t1 one_v9 1.0
 x406_v9_t1 teammax_t1 1.0
 x406_v9_t1 teammin_t1 -1.0
 x406_v9_t1 slots_t1 -1.0
 x406_v9_t1 window_x406 1.0
 x406_v9_t1 bottleneck_x406 0.17636045996183017
 x407_v10_t1 obj 0.4776330654181775
 x407_v10_t1 one_v10 1.0
 x407_v10_t1 teammax_t1 1.0
 x407_v10_t1 teammin_t1 -1.0
 x407_v10_t1 slots_t1 -1.0
 x407_v10_t1 window_x407 1.0
 x407_v10_t1 bottleneck_x407 0.495610588058649
 x408_v10_t1 obj 0.4780661507674853
 x408_v10_t1 one_v10 1.0
 x408_v10_t1 teammax_t1 1.0
 x408_v10_t1 teammin_t1 -1.0
 x408_v10_t1 slots_t1 -1.0
 x408_v10_t1 window_x408 1.0
 x408_v10_t1 bottleneck_x408 0.4960860622964742
 x409_v10_t1 obj 0.4554818282075728
 x409_v10_t1 one_v10 1.0
 x409_v10_t1 teammax_t1 1.0
 x409_v10_t1 teammin_t1 -1.0
 x409_v10_t1 slots_t1 -1.0
 x409_v10_t1 window_x409 1.0
 x409_v10_t1 bottleneck_x409 0.50933407339219
 x410_v10_t1 obj 0.4559149135568807
 x410_v10_t1 one_v10 1.0
 x410_v10_t1 teammax_t1 1.0
 x410_v10_t1 teammin_t1 -1.0
 x410_v10_t1 slots_t1 -1.0
 x410_v10_t1 window_x410 1.0
 x410_v10_t1 bottleneck_x410 0.5098095476300151
 x411_v10_t1 obj 0.4787268863502985
 x411_v10_t1 one_v10 1.0
 x411_v10_t1 teammax_t1 1.0
 x411_v10_t1 teammin_t1 -1.0
 x411_v10_t1 slots_t1 -1.0
 x411_v10_t1 window_x411 1.0
 x411_v10_t1 bottleneck_x411 0.5134027319719755
 x412_v0_t2 obj 0.023360649359577733
 x412_v0_t2 one_v0 1.0
 x412_v0_t2 teammax_t2 1.0
 x412_v0_t2 teammin_t2 -1.0
 x412_v0_t2 slots_t2 -1.0
 x412_v0_t2 window_x412 1.0
 x412_v0_t2 bottleneck_x412 0.07348671209993114
 x413_v0_t2 obj 0.01902504605189767
 x413_v0_t2 one_v0 1.0
 x413_v0_t2 teammax_t2 1.0
 x413_v0_t2 teammin_t2 -1.0
 x413_v0_t2 slots_t2 -1.0
 x413_v0_t2 window_x413 1.0
 x413_v0_t2 bottleneck_x413 0.08346095467405522
 x414_v0_t2 obj 0.01942374356884573
 x414_v0_t2 one_v0 1.0
 x414_v0_t2 teammax_t2 1.0
 x414_v0_t2 teammin_t2 -1.0
 x414_v0_t2 slots_t2 -1.0
 x414_v0_t2 window_x414 1.0
 x414_v0_t2 bottleneck_x414 0.12048365682545215
 x415_v0_t2 obj 0.032980247533000426
 x415_v0_t2 one_v0 1.0
 x415_v0_t2 teammax_t2 1.0
 x415_v0_t2 teammin_t2 -1.0
 x415_v0_t2 slots_t2 -1.0
 x415_v0_t2 window_x415 1.0
 x415_v0_t2 bottleneck_x415 0.11880621967480431
 x416_v0_t2 obj 0.046396213489982976
 x416_v0_t2 one_v0 1.0
 x416_v0_t2 teammax_t2 1.0
 x416_v0_t2 teammin_t2 -1.0
 x416_v0_t2 slots_t2 -1.0
 x416_v0_t2 window_x416 1.0
 x416_v0_t2 bottleneck_x416 0.13887812200183886
 x417_v1_t2 obj 0.3969721986155842
 x417_v1_t2 one_v1 1.0
 x417_v1_t2 teammax_t2 1.0
 x417_v1_t2 teammin_t2 -1.0
 x417_v1_t2 slots_t2 -1.0
 x417_v1_t2 window_x417 1.0
 x417_v1_t2 bottleneck_x417 0.5832832936314023
 x418_v1_t2 obj 0.3969633614324827
 x418_v1_t2 one_v1 1.0
 x418_v1_t2 teammax_t2 1.0
 x418_v1_t2 teammin_t2 -1.0
 x418_v1_t2 slots_t2 -1.0
 x418_v1_t2 window_x418 1.0
 x418_v1_t2 bottleneck_x418 0.583866716388182
 x419_v1_t2 obj 0.401660603516198
 x419_v1_t2 one_v1 1.0
 x419_v1_t2 teammax_t2 1.0
 x419_v1_t2 teammin_t2 -1.0
 x419_v1_t2 slots_t2 -1.0
 x419_v1_t2 window_x419 1.0
 x419_v1_t2 bottleneck_x419 0.6114660722511619
 x420_v1_t2 obj 0.40165176633309646
 x420_v1_t2 one_v1 1.0
 x420_v1_t2 teammax_t2 1.0
 x420_v1_t2 teammin_t2 -1.0
 x420_v1_t2 slots_t2 -1.0
 x420_v1_t2 window_x420 1.0
 x420_v1_t2 bottleneck_x420 0.6120494950079416
 x421_v1_t2 obj 0.3956504693279466
 x421_v1_t2 one_v1 1.0
 x421_v1_t2 teammax_t2 1.0
 x421_v1_t2 teammin_t2 -1.0
 x421_v1_t2 slots_t2 -1.0
 x421_v1_t2 window_x421 1.0
 x421_v1_t2 bottleneck_x421 0.5721060255599824
 x422_v2_t2 obj 0.25332364133708224
 x422_v2_t2 one_v2 1.0
 x422_v2_t2 teammax_t2 1.0
 x422_v2_t2 teammin_t2 -1.0
 x422_v2_t2 slots_t2 -1.0
 x422_v2_t2 window_x422 1.0
 x422_v2_t2 bottleneck_x422 0.3294165131268023
 x423_v2_t2 obj 0.20928943981047937
 x423_v2_t2 one_v2 1.0
 x423_v2_t2 teammax_t2 1.0
 x423_v2_t2 teammin_t2 -1.0
 x423_v2_t2 slots_t2 -1.0
 x423_v2_t2 window_x423 1.0
 x423_v2_t2 bottleneck_x423 0.3493375110326224
 x424_v2_t2 obj 0.2133969803871233
 x424_v2_t2 one_v2 1.0
 x424_v2_t2 teammax_t2 1.0
 x424_v2_t2 teammin_t2 -1.0
 x424_v2_t2 slots_t2 -1.0
 x424_v2_t2 window_x424 1.0
 x424_v2_t2 bottleneck_x424 0.3736771834769602
 x425_v2_t2 obj 0.18290608904971228
 x425_v2_t2 one_v2 1.0
 x425_v2_t2 teammax_t2 1.0
 x425_v2_t2 teammin_t2 -1.0
 x425_v2_t2 slots_t2 -1.0
 x425_v2_t2 window_x425 1.0
 x425_v2_t2 bottleneck_x425 0.3972076262801976
 x426_v2_t2 obj 0.18915956156387098
 x426_v2_t2 one_v2 1.0
 x426_v2_t2 teammax_t2 1.0
 x426_v2_t2 teammin_t2 -1.0
 x426_v2_t2 slots_t2 -1.0
 x426_v2_t2 window_x426 1.0
 x426_v2_t2 bottleneck_x426 0.4097939306804596
 x427_v3_t2 obj 0.15843729184755928
 x427_v3_t2 one_v3 1.0
 x427_v3_t2 teammax_t2 1.0
 x427_v3_t2 teammin_t2 -1.0
 x427_v3_t2 slots_t2 -1.0
 x427_v3_t2 window_x427 1.0
 x427_v3_t2 bottleneck_x427 0.3766395118269014
 x428_v3_t2 obj 0.15668510969814242
 x428_v3_t2 one_v3 1.0
 x428_v3_t2 teammax_t2 1.0
 x428_v3_t2 teammin_t2 -1.0
 x428_v3_t2 slots_t2 -1.0
 x428_v3_t2 window_x428 1.0
 x428_v3_t2 bottleneck_x428 0.3785461717201108
 x429_v3_t2 obj 0.161104832566874
 x429_v3_t2 one_v3 1.0
 x429_v3_t2 teammax_t2 1.0
 x429_v3_t2 teammin_t2 -1.0
 x429_v3_t2 slots_t2 -1.0
 x429_v3_t2 window_x429 1.0
 x429_v3_t2 bottleneck_x429 0.39208584241657735
 x430_v3_t2 obj 0.15935265041745716
 x430_v3_t2 one_v3 1.0
 x430_v3_t2 teammax_t2 1.0
 x430_v3_t2 teammin_t2 -1.0
 x430_v3_t2 slots_t2 -1.0
 x430_v3_t2 window_x430 1.0
 x430_v3_t2 bottleneck_x430 0.3939925023097867
 x431_v3_t2 obj 0.16100917365370768
 x431_v3_t2 one_v3 1.0
 x431_v3_t2 teammax_t2 1.0
 x431_v3_t2 teammin_t2 -1.0
 x431_v3_t2 slots_t2 -1.0
 x431_v3_t2 window_x431 1.0
 x431_v3_t2 bottleneck_x431 0.37251267327717075
 x432_v4_t2 obj 0.23011398033346878
 x432_v4_t2 one_v4 1.0
 x432_v4_t2 teammax_t2 1.0
 x432_v4_t2 teammin_t2 -1.0
 x432_v4_t2 slots_t2 -1.0
 x432_v4_t2 window_x432 1.0
 x432_v4_t2 bottleneck_x432 0.31591914951921984
 x433_v4_t2 obj 0.17688173113125435
 x433_v4_t2 one_v4 1.0
 x433_v4_t2 teammax_t2 1.0
 x433_v4_t2 teammin_t2 -1.0
 x433_v4_t2 slots_t2 -1.0
 x433_v4_t2 window_x433 1.0
 x433_v4_t2 bottleneck_x433 0.4573543983798304
 x434_v4_t2 obj 0.18074966517426064
 x434_v4_t2 one_v4 1.0
 x434_v4_t2 teammax_t2 1.0
 x434_v4_t2 teammin_t2 -1.0
 x434_v4_t2 slots_t2 -1.0
 x434_v4_t2 window_x434 1.0
 x434_v4_t2 bottleneck_x434 0.47821697476069136
 x435_v4_t2 obj 0.17944148933869955
 x435_v4_t2 one_v4 1.0
 x435_v4_t2 teammax_t2 1.0
 x435_v4_t2 teammin_t2 -1.0
 x435_v4_t2 slots_t2 -1.0
 x435_v4_t2 window_x435 1.0
 x435_v4_t2 bottleneck_x435 0.4798997190994683
 x436_v4_t2 obj 0.18330942338170592
 x436_v4_t2 one_v4 1.0
 x436_v4_t2 teammax_t2 1.0
 x436_v4_t2 teammin_t2 -1.0
 x436_v4_t2 slots_t2 -1.0
 x436_v4_t2 window_x436 1.0
 x436_v4_t2 bottleneck_x436 0.5007622954803294
 x437_v5_t2 obj 0.02159246761788415
 x437_v5_t2 one_v5 1.0
 x437_v5_t2 teammax_t2 1.0
 x437_v5_t2 teammin_t2 -1.0
 x437_v5_t2 slots_t2 -1.0
 x437_v5_t2 window_x437 1.0
 x437_v5_t2 bottleneck_x437 0.01684120259064902
 x438_v5_t2 obj 0.02030533346023379
 x438_v5_t2 one_v5 1.0
 x438_v5_t2 teammax_t2 1.0
 x438_v5_t2 teammin_t2 -1.0
 x438_v5_t2 slots_t2 -1.0
 x438_v5_t2 window_x438 1.0
 x438_v5_t2 bottleneck_x438 0.07580047820983629
 x439_v5_t2 obj 0.020732737198402115
 x439_v5_t2 one_v5 1.0
 x439_v5_t2 teammax_t2 1.0
 x439_v5_t2 teammin_t2 -1.0
 x439_v5_t2 slots_t2 -1.0
 x439_v5_t2 window_x439 1.0
 x439_v5_t2 bottleneck_x439 0.11382379393289259
 x440_v5_t2 obj 0.052640761648482935
 x440_v5_t2 one_v5 1.0
 x440_v5_t2 teammax_t2 1.0
 x440_v5_t2 teammin_t2 -1.0
 x440_v5_t2 slots_t2 -1.0
 x440_v5_t2 window_x440 1.0
 x440_v5_t2 bottleneck_x440 0.1463271095756209
 x441_v5_t2 obj 0.0708969950925986
 x441_v5_t2 one_v5 1.0
 x441_v5_t2 teammax_t2 1.0
 x441_v5_t2 teammin_t2 -1.0
 x441_v5_t2 slots_t2 -1.0
 x441_v5_t2 window_x441 1.0
 x441_v5_t2 bottleneck_x441 0.1589592022578659
 x442_v6_t2 obj 0.28496694475217016
 x442_v6_t2 one_v6 1.0
 x442_v6_t2 teammax_t2 1.0
 x442_v6_t2 teammin_t2 -1.0
 x442_v6_t2 slots_t2 -1.0
 x442_v6_t2 window_x442 1.0
 x442_v6_t2 bottleneck_x442 0.4543754044479483
 x443_v6_t2 obj 0.44669142554592717
 x443_v6_t2 one_v6 1.0
 x443_v6_t2 teammax_t2 1.0
 x443_v6_t2 teammin_t2 -1.0
 x443_v6_t2 slots_t2 -1.0
 x443_v6_t2 window_x443 1.0
 x443_v6_t2 bottleneck_x443 0.4101795089269931
 x444_v6_t2 obj 0.2909291698834968
 x444_v6_t2 one_v6 1.0
 x444_v6_t2 teammax_t2 1.0
 x444_v6_t2 teammin_t2 -1.0
 x444_v6_t2 slots_t2 -1.0
 x444_v6_t2 window_x444 1.0
 x444_v6_t2 bottleneck_x444 0.45598496630502966
 x445_v6_t2 obj 0.2891111597982484
 x445_v6_t2 one_v6 1.0
 x445_v6_t2 teammax_t2 1.0
 x445_v6_t2 teammin_t2 -1.0
 x445_v6_t2 slots_t2 -1.0
 x445_v6_t2 window_x445 1.0
 x445_v6_t2 bottleneck_x445 0.47765683026427136
 x446_v6_t2 obj 0.2950733849295751
 x446_v6_t2 one_v6 1.0
 x446_v6_t2 teammax_t2 1.0
 x446_v6_t2 teammin_t2 -1.0
 x446_v6_t2 slots_t2 -1.0
 x446_v6_t2 window_x446 1.0
 x446_v6_t2 bottleneck_x446 0.4792663921213528
 x447_v7_t2 obj 0.01648098460824763
 x447_v7_t2 one_v7 1.0
 x447_v7_t2 teammax_t2 1.0
 x447_v7_t2 teammin_t2 -1.0
 x447_v7_t2 slots_t2 -1.0
 x447_v7_t2 window_x447 1.0
 x447_v7_t2 bottleneck_x447 0.11936597610860437
 x448_v7_t2 obj 0.017449841839530255
 x448_v7_t2 one_v7 1.0
 x448_v7_t2 teammax_t2 1.0
 x448_v7_t2 teammin_t2 -1.0
 x448_v7_t2 slots_t2 -1.0
 x448_v7_t2 window_x448 1.0
 x448_v7_t2 bottleneck_x448 0.1203836140802443
 x449_v7_t2 obj 0.02276896213643798
 x449_v7_t2 one_v7 1.0
 x449_v7_t2 teammax_t2 1.0
 x449_v7_t2 teammin_t2 -1.0
 x449_v7_t2 slots_t2 -1.0
 x449_v7_t2 window_x449 1.0
 x449_v7_t2 bottleneck_x449 0.13635389719083763
 x450_v7_t2 obj 0.021912842658383738
 x450_v7_t2 one_v7 1.0
 x450_v7_t2 teammax_t2 1.0
 x450_v7_t2 teammin_t2 -1.0
 x450_v7_t2 slots_t2 -1.0
 x450_v7_t2 window_x450 1.0
 x450_v7_t2 bottleneck_x450 0.14548390128846767
 x451_v7_t2 obj 0.01471980732840969
 x451_v7_t2 one_v7 1.0
 x451_v7_t2 teammax_t2 1.0
 x451_v7_t2 teammin_t2 -1.0
 x451_v7_t2 slots_t2 -1.0
 x451_v7_t2 window_x451 1.0
 x451_v7_t2 bottleneck_x451 0.15796331390423066
 x452_v8_t2 obj 0.012908011942800814
 x452_v8_t2 one_v8 1.0
 x452_v8_t2 teammax_t2 1.0
 x452_v8_t2 teammin_t2 -1.0
 x452_v8_t2 slots_t2 -1.0
 x452_v8_t2 window_x452 1.0
 x452_v8_t2 bottleneck_x452 0.04812130644959807
 x453_v8_t2 obj 0.011269838280407245
 x453_v8_t2 one_v8 1.0
 x453_v8_t2 teammax_t2 1.0
 x453_v8_t2 teammin_t2 -1.0
 x453_v8_t2 slots_t2 -1.0
 x453_v8_t2 window_x453 1.0
 x453_v8_t2 bottleneck_x453 0.05132771002377282
 x454_v8_t2 obj 0.010793190088739128
 x454_v8_t2 one_v8 1.0
 x454_v8_t2 teammax_t2 1.0
 x454_v8_t2 teammin_t2 -1.0
 x454_v8_t2 slots_t2 -1.0
 x454_v8_t2 window_x454 1.0
 x454_v8_t2 bottleneck_x454 0.07371099428353632
 x455_v8_t2 obj 0.011610127880859729
 x455_v8_t2 one_v8 1.0
 x455_v8_t2 teammax_t2 1.0
 x455_v8_t2 teammin_t2 -1.0
 x455_v8_t2 slots_t2 -1.0
 x455_v8_t2 window_x455 1.0
 x455_v8_t2 bottleneck_x455 0.08126095857171077
 x456_v8_t2 obj 0.013749572796769461
 x456_v8_t2 one_v8 1.0
 x456_v8_t2 teammax_t2 1.0
 x456_v8_t2 teammin_t2 -1.0
 x456_v8_t2 slots_t2 -1.0
 x456_v8_t2 window_x456 1.0
 x456_v8_t2 bottleneck_x456 0.0908005515316884
 x457_v9_t2 obj 0.37006338358000257
 x457_v9_t2 one_v9 1.0
 x457_v9_t2 teammax_t2 1.0
 x457_v9_t2 teammin_t2 -1.0
 x457_v9_t2 slots_t2 -1.0
 x457_v9_t2 window_x457 1.0
 x457_v9_t2 bottleneck_x457 0.27117873796014846
 x458_v9_t2 obj 0.37006338358000257
 x458_v9_t2 one_v9 1.0
 x458_v9_t2 teammax_t2 1.0
 x458_v9_t2 teammin_t2 -1.0
 x458_v9_t2 slots_t2 -1.0
 x458_v9_t2 window_x458 1.0
 x458_v9_t2 bottleneck_x458 0.27117873796014846
 x459_v9_t2 obj 0.37006338358000257
 x459_v9_t2 one_v9 1.0
 x459_v9_t2 teammax_t2 1.0
 x459_v9_t2 teammin_t2 -1.0
 x459_v9_t2 slots_t2 -1.0
 x459_v9_t2 window_x459 1.0
 x459_v9_t2 bottleneck_x459 0.27117873796014846
 x460_v9_t2 obj 0.37006338358000257
 x460_v9_t2 one_v9 1.0
 x460_v9_t2 teammax_t2 1.0
 x460_v9_t2 teammin_t2 -1.0
 x460_v9_t2 slots_t2 -1.0
 x460_v9_t2 window_x460 1.0
 x460_v9_t2 bottleneck_x460 0.27117873796014846
 x461_v9_t2 obj 0.37006338358000257
 x461_v9_t2 one_v9 1.0
 x461_v9_t2 teammax_t2 1.0
 x461_v9_t2 teammin_t2 -1.0
 x461_v9_t2 slots_t2 -1.0
 x461_v9_t2 window_x461 1.0
 x461_v9_t2 bottleneck_x461 0.27117873796014846
 x462_v10_t2 obj 0.09352060596686425
 x462_v10_t2 one_v10 1.0
 x462_v10_t2 teammax_t2 1.0
 x462_v10_t2 teammin_t2 -1.0
 x462_v10_t2 slots_t2 -1.0
 x462_v10_t2 window_x462 1.0
 x462_v10_t2 bottleneck_x462 0.2672208621145742
 x463_v10_t2 obj 0.09395369131617204
 x463_v10_t2 one_v10 1.0
 x463_v10_t2 teammax_t2 1.0
 x463_v10_t2 teammin_t2 -1.0
 x463_v10_t2 slots_t2 -1.0
 x463_v10_t2 window_x463 1.0
 x463_v10_t2 bottleneck_x463 0.2676963363523994
 x464_v10_t2 obj 0.09461442689898522
 x464_v10_t2 one_v10 1.0
 x464_v10_t2 teammax_t2 1.0
 x464_v10_t2 teammin_t2 -1.0
 x464_v10_t2 slots_t2 -1.0
 x464_v10_t2 window_x464 1.0
 x464_v10_t2 bottleneck_x464 0.2850130060279007
 x465_v10_t2 obj 0.09390221644737169
 x465_v10_t2 one_v10 1.0
 x465_v10_t2 teammax_t2 1.0
 x465_v10_t2 teammin_t2 -1.0
 x465_v10_t2 slots_t2 -1.0
 x465_v10_t2 window_x465 1.0
 x465_v10_t2 bottleneck_x465 0.30195821228131703
 x466_v10_t2 obj 0.09433530179667948
 x466_v10_t2 one_v10 1.0
 x466_v10_t2 teammax_t2 1.0
 x466_v10_t2 teammin_t2 -1.0
 x466_v10_t2 slots_t2 -1.0
 x466_v10_t2 window_x466 1.0
 x466_v10_t2 bottleneck_x466 0.3024336865191422
 x467_v0_t3 obj 0.013000453493134764
 x467_v0_t3 one_v0 1.0
 x467_v0_t3 teammax_t3 1.0
 x467_v0_t3 teammin_t3 -1.0
 x467_v0_t3 slots_t3 -1.0
 x467_v0_t3 window_x467 1.0
 x467_v0_t3 bottleneck_x467 0.0676612691454786
 x468_v0_t3 obj 0.013130632929254395
 x468_v0_t3 one_v0 1.0
 x468_v0_t3 teammax_t3 1.0
 x468_v0_t3 teammin_t3 -1.0
 x468_v0_t3 slots_t3 -1.0
 x468_v0_t3 window_x468 1.0
 x468_v0_t3 bottleneck_x468 0.0678070673121169
 x469_v0_t3 obj 0.013792848746652448
 x469_v0_t3 one_v0 1.0
 x469_v0_t3 teammax_t3 1.0
 x469_v0_t3 teammin_t3 -1.0
 x469_v0_t3 slots_t3 -1.0
 x469_v0_t3 window_x469 1.0
 x469_v0_t3 bottleneck_x469 0.07180179146846734
 x470_v0_t3 obj 0.02785491299658873
 x470_v0_t3 one_v0 1.0
 x470_v0_t3 teammax_t3 1.0
 x470_v0_t3 teammin_t3 -1.0
 x470_v0_t3 slots_t3 -1.0
 x470_v0_t3 window_x470 1.0
 x470_v0_t3 bottleneck_x470 0.101803151539251
 x471_v0_t3 obj 0.02708583441035715
 x471_v0_t3 one_v0 1.0
 x471_v0_t3 teammax_t3 1.0
 x471_v0_t3 teammin_t3 -1.0
 x471_v0_t3 slots_t3 -1.0
 x471_v0_t3 window_x471 1.0
 x471_v0_t3 bottleneck_x471 0.103152332312866
 x472_v1_t3 obj 0.3893505834017064
 x472_v1_t3 one_v1 1.0
 x472_v1_t3 teammax_t3 1.0
 x472_v1_t3 teammin_t3 -1.0
 x472_v1_t3 slots_t3 -1.0
 x472_v1_t3 window_x472 1.0
 x472_v1_t3 bottleneck_x472 0.5334359345208856
 x473_v1_t3 obj 0.38934174621860484
 x473_v1_t3 one_v1 1.0
 x473_v1_t3 teammax_t3 1.0
 x473_v1_t3 teammin_t3 -1.0
 x473_v1_t3 slots_t3 -1.0
 x473_v1_t3 window_x473 1.0
 x473_v1_t3 bottleneck_x473 0.5340193572776654
 x474_v1_t3 obj 0.3936823069663576
 x474_v1_t3 one_v1 1.0
 x474_v1_t3 teammax_t3 1.0
 x474_v1_t3 teammin_t3 -1.0
 x474_v1_t3 slots_t3 -1.0
 x474_v1_t3 window_x474 1.0
 x474_v1_t3 bottleneck_x474 0.5334359345208856
 x475_v1_t3 obj 0.393673469783256
 x475_v1_t3 one_v1 1.0
 x475_v1_t3 teammax_t3 1.0
 x475_v1_t3 teammin_t3 -1.0
 x475_v1_t3 slots_t3 -1.0
 x475_v1_t3 window_x475 1.0
 x475_v1_t3 bottleneck_x475 0.5340193572776654
 x476_v1_t3 obj 0.3895166210269511
 x476_v1_t3 one_v1 1.0
 x476_v1_t3 teammax_t3 1.0
 x476_v1_t3 teammin_t3 -1.0
 x476_v1_t3 slots_t3 -1.0
 x476_v1_t3 window_x476 1.0
 x476_v1_t3 bottleneck_x476 0.5214981346104741
 x477_v2_t3 obj 0.20200140416997225
 x477_v2_t3 one_v2 1.0
 x477_v2_t3 teammax_t3 1.0
 x477_v2_t3 teammin_t3 -1.0
 x477_v2_t3 slots_t3 -1.0
 x477_v2_t3 window_x477 1.0
 x477_v2_t3 bottleneck_x477 0.2998666298802152
 x478_v2_t3 obj 0.20261209550805545
 x478_v2_t3 one_v2 1.0
 x478_v2_t3 teammax_t3 1.0
 x478_v2_t3 teammin_t3 -1.0
 x478_v2_t3 slots_t3 -1.0
 x478_v2_t3 window_x478 1.0
 x478_v2_t3 bottleneck_x478 0.3062875190735398
 x479_v2_t3 obj 0.17622874474728836
 x479_v2_t3 one_v2 1.0
 x479_v2_t3 teammax_t3 1.0
 x479_v2_t3 teammin_t3 -1.0
 x479_v2_t3 slots_t3 -1.0
 x479_v2_t3 window_x479 1.0
 x479_v2_t3 bottleneck_x479 0.354157634321115
 x480_v2_t3 obj 0.20640714535673216
 x480_v2_t3 one_v2 1.0
 x480_v2_t3 teammax_t3 1.0
 x480_v2_t3 teammin_t3 -1.0
 x480_v2_t3 slots_t3 -1.0
 x480_v2_t3 window_x480 1.0
 x480_v2_t3 bottleneck_x480 0.3062875190735398
 x481_v2_t3 obj 0.1824822172614471
 x481_v2_t3 one_v2 1.0
 x481_v2_t3 teammax_t3 1.0
 x481_v2_t3 teammin_t3 -1.0
 x481_v2_t3 slots_t3 -1.0
 x481_v2_t3 window_x481 1.0
 x481_v2_t3 bottleneck_x481 0.366743938721377
 x482_v3_t3 obj 0.1541008556051805
 x482_v3_t3 one_v3 1.0
 x482_v3_t3 teammax_t3 1.0
 x482_v3_t3 teammin_t3 -1.0
 x482_v3_t3 slots_t3 -1.0
 x482_v3_t3 window_x482 1.0
 x482_v3_t3 bottleneck_x482 0.349319324622099
 x483_v3_t3 obj 0.1523486734557637
 x483_v3_t3 one_v3 1.0
 x483_v3_t3 teammax_t3 1.0
 x483_v3_t3 teammin_t3 -1.0
 x483_v3_t3 slots_t3 -1.0
 x483_v3_t3 window_x483 1.0
 x483_v3_t3 bottleneck_x483 0.35122598451530834
 x484_v3_t3 obj 0.15575144009187375
 x484_v3_t3 one_v3 1.0
 x484_v3_t3 teammax_t3 1.0
 x484_v3_t3 teammin_t3 -1.0
 x484_v3_t3 slots_t3 -1.0
 x484_v3_t3 window_x484 1.0
 x484_v3_t3 bottleneck_x484 0.34505777123140435
 x485_v3_t3 obj 0.15656545694368895
 x485_v3_t3 one_v3 1.0
 x485_v3_t3 teammax_t3 1.0
 x485_v3_t3 teammin_t3 -1.0
 x485_v3_t3 slots_t3 -1.0
 x485_v3_t3 window_x485 1.0
 x485_v3_t3 bottleneck_x485 0.349319324622099
 x486_v3_t3 obj 0.15481327479427212
 x486_v3_t3 one_v3 1.0
 x486_v3_t3 teammax_t3 1.0
 x486_v3_t3 teammin_t3 -1.0
 x486_v3_t3 slots_t3 -1.0
 x486_v3_t3 window_x486 1.0
 x486_v3_t3 bottleneck_x486 0.35122598451530834
 x487_v4_t3 obj 0.1452501758509754
 x487_v4_t3 one_v4 1.0
 x487_v4_t3 teammax_t3 1.0
 x487_v4_t3 teammin_t3 -1.0
 x487_v4_t3 slots_t3 -1.0
 x487_v4_t3 window_x487 1.0
 x487_v4_t3 bottleneck_x487 0.2746385678936441
 x488_v4_t3 obj 0.17059389857980517
 x488_v4_t3 one_v4 1.0
 x488_v4_t3 teammax_t3 1.0
 x488_v4_t3 teammin_t3 -1.0
 x488_v4_t3 slots_t3 -1.0
 x488_v4_t3 window_x488 1.0
 x488_v4_t3 bottleneck_x488 0.4204544052720453
 x489_v4_t3 obj 0.17315365678725042
 x489_v4_t3 one_v4 1.0
 x489_v4_t3 teammax_t3 1.0
 x489_v4_t3 teammin_t3 -1.0
 x489_v4_t3 slots_t3 -1.0
 x489_v4_t3 window_x489 1.0
 x489_v4_t3 bottleneck_x489 0.44299972599168325
 x490_v4_t3 obj 0.17416757052064236
 x490_v4_t3 one_v4 1.0
 x490_v4_t3 teammax_t3 1.0
 x490_v4_t3 teammin_t3 -1.0
 x490_v4_t3 slots_t3 -1.0
 x490_v4_t3 window_x490 1.0
 x490_v4_t3 bottleneck_x490 0.4204544052720453
 x491_v4_t3 obj 0.17848128843008543
 x491_v4_t3 one_v4 1.0
 x491_v4_t3 teammax_t3 1.0
 x491_v4_t3 teammin_t3 -1.0
 x491_v4_t3 slots_t3 -1.0
 x491_v4_t3 window_x491 1.0
 x491_v4_t3 bottleneck_x491 0.4786529039695632
 x492_v5_t3 obj 0.013022788220664648
 x492_v5_t3 one_v5 1.0
 x492_v5_t3 teammax_t3 1.0
 x492_v5_t3 teammin_t3 -1.0
 x492_v5_t3 slots_t3 -1.0
 x492_v5_t3 window_x492 1.0
 x492_v5_t3 bottleneck_x492 0.04349576793579065
 x493_v5_t3 obj 0.013986522592760202
 x493_v5_t3 one_v5 1.0
 x493_v5_t3 teammax_t3 1.0
 x493_v5_t3 teammin_t3 -1.0
 x493_v5_t3 slots_t3 -1.0
 x493_v5_t3 window_x493 1.0
 x493_v5_t3 bottleneck_x493 0.059723512811088834
 x494_v5_t3 obj 0.014696417949010915
 x494_v5_t3 one_v5 1.0
 x494_v5_t3 teammax_t3 1.0
 x494_v5_t3 teammin_t3 -1.0
 x494_v5_t3 slots_t3 -1.0
 x494_v5_t3 window_x494 1.0
 x494_v5_t3 bottleneck_x494 0.06382620248517847
 x495_v5_t3 obj 0.04714640302544961
 x495_v5_t3 one_v5 1.0
 x495_v5_t3 teammax_t3 1.0
 x495_v5_t3 teammin_t3 -1.0
 x495_v5_t3 slots_t3 -1.0
 x495_v5_t3 window_x495 1.0
 x495_v5_t3 bottleneck_x495 0.1288644990580256
 x496_v5_t3 obj 0.04632195078100934
 x496_v5_t3 one_v5 1.0
 x496_v5_t3 teammax_t3 1.0
 x496_v5_t3 teammin_t3 -1.0
 x496_v5_t3 slots_t3 -1.0
 x496_v5_t3 window_x496 1.0
 x496_v5_t3 bottleneck_x496 0.13025014417687344
 x497_v6_t3 obj 0.2782299813041889
 x497_v6_t3 one_v6 1.0
 x497_v6_t3 teammax_t3 1.0
 x497_v6_t3 teammin_t3 -1.0
 x497_v6_t3 slots_t3 -1.0
 x497_v6_t3 window_x497 1.0
 x497_v6_t3 bottleneck_x497 0.41319715126969536
 x498_v6_t3 obj 0.28419220643551557
 x498_v6_t3 one_v6 1.0
 x498_v6_t3 teammax_t3 1.0
 x498_v6_t3 teammin_t3 -1.0
 x498_v6_t3 slots_t3 -1.0
 x498_v6_t3 window_x498 1.0
 x498_v6_t3 bottleneck_x498 0.41480671312677675
 x499_v6_t3 obj 0.2820589155265145
 x499_v6_t3 one_v6 1.0
 x499_v6_t3 teammax_t3 1.0
 x499_v6_t3 teammin_t3 -1.0
 x499_v6_t3 slots_t3 -1.0
 x499_v6_t3 window_x499 1.0
 x499_v6_t3 bottleneck_x499 0.41319715126969536
 x500_v6_t3 obj 0.281614240174199
 x500_v6_t3 one_v6 1.0
 x500_v6_t3 teammax_t3 1.0
 x500_v6_t3 teammin_t3 -1.0
 x500_v6_t3 slots_t3 -1.0
 x500_v6_t3 window_x500 1.0
 x500_v6_t3 bottleneck_x500 0.4045303664744412
 x501_v6_t3 obj 0.2880211406578412
 x501_v6_t3 one_v6 1.0
 x501_v6_t3 teammax_t3 1.0
 x501_v6_t3 teammin_t3 -1.0
 x501_v6_t3 slots_t3 -1.0
 x501_v6_t3 window_x501 1.0
 x501_v6_t3 bottleneck_x501 0.41480671312677675
 x502_v7_t3 obj 0.008989720574099583
 x502_v7_t3 one_v7 1.0
 x502_v7_t3 teammax_t3 1.0
 x502_v7_t3 teammin_t3 -1.0
 x502_v7_t3 slots_t3 -1.0
 x502_v7_t3 window_x502 1.0
 x502_v7_t3 bottleneck_x502 0.06967882582117255
 x503_v7_t3 obj 0.010194650434011984
 x503_v7_t3 one_v7 1.0
 x503_v7_t3 teammax_t3 1.0
 x503_v7_t3 teammin_t3 -1.0
 x503_v7_t3 slots_t3 -1.0
 x503_v7_t3 window_x503 1.0
 x503_v7_t3 bottleneck_x503 0.07415971535337
 x504_v7_t3 obj 0.009196564411097395
 x504_v7_t3 one_v7 1.0
 x504_v7_t3 teammax_t3 1.0
 x504_v7_t3 teammin_t3 -1.0
 x504_v7_t3 slots_t3 -1.0
 x504_v7_t3 window_x504 1.0
 x504_v7_t3 bottleneck_x504 0.1189082436792619
 x505_v7_t3 obj 0.015174237536109138
 x505_v7_t3 one_v7 1.0
 x505_v7_t3 teammax_t3 1.0
 x505_v7_t3 teammin_t3 -1.0
 x505_v7_t3 slots_t3 -1.0
 x505_v7_t3 window_x505 1.0
 x505_v7_t3 bottleneck_x505 0.11776490594853589
 x506_v7_t3 obj 0.0143181180580549
 x506_v7_t3 one_v7 1.0
 x506_v7_t3 teammax_t3 1.0
 x506_v7_t3 teammin_t3 -1.0
 x506_v7_t3 slots_t3 -1.0
 x506_v7_t3 window_x506 1.0
 x506_v7_t3 bottleneck_x506 0.07415971535337
 x507_v8_t3 obj 0.005912549902942066
 x507_v8_t3 one_v8 1.0
 x507_v8_t3 teammax_t3 1.0
 x507_v8_t3 teammin_t3 -1.0
 x507_v8_t3 slots_t3 -1.0
 x507_v8_t3 window_x507 1.0
 x507_v8_t3 bottleneck_x507 0.03769842570441053
 x508_v8_t3 obj 0.006238937908214893
 x508_v8_t3 one_v8 1.0
 x508_v8_t3 teammax_t3 1.0
 x508_v8_t3 teammin_t3 -1.0
 x508_v8_t3 slots_t3 -1.0
 x508_v8_t3 window_x508 1.0
 x508_v8_t3 bottleneck_x508 0.03867137556092909
 x509_v8_t3 obj 0.005987203425211102
 x509_v8_t3 one_v8 1.0
 x509_v8_t3 teammax_t3 1.0
 x509_v8_t3 teammin_t3 -1.0
 x509_v8_t3 slots_t3 -1.0
 x509_v8_t3 window_x509 1.0
 x509_v8_t3 bottleneck_x509 0.04157049428700072
 x510_v8_t3 obj 0.006804141217331705
 x510_v8_t3 one_v8 1.0
 x510_v8_t3 teammax_t3 1.0
 x510_v8_t3 teammin_t3 -1.0
 x510_v8_t3 slots_t3 -1.0
 x510_v8_t3 window_x510 1.0
 x510_v8_t3 bottleneck_x510 0.041901152538403895
 x511_v8_t3 obj 0.008718672424577112
 x511_v8_t3 one_v8 1.0
 x511_v8_t3 teammax_t3 1.0
 x511_v8_t3 teammin_t3 -1.0
 x511_v8_t3 slots_t3 -1.0
 x511_v8_t3 window_x511 1.0
 x511_v8_t3 bottleneck_x511 0.04157049428700072
 x512_v9_t3 obj 0.2766296076585501
 x512_v9_t3 one_v9 1.0
 x512_v9_t3 teammax_t3 1.0
 x512_v9_t3 teammin_t3 -1.0
 x512_v9_t3 slots_t3 -1.0
 x512_v9_t3 window_x512 1.0
 x512_v9_t3 bottleneck_x512 0.24872735217951578
 x513_v9_t3 obj 0.2766296076585501
 x513_v9_t3 one_v9 1.0
 x513_v9_t3 teammax_t3 1.0
 x513_v9_t3 teammin_t3 -1.0
 x513_v9_t3 slots_t3 -1.0
 x513_v9_t3 window_x513 1.0
 x513_v9_t3 bottleneck_x513 0.24872735217951578
 x514_v9_t3 obj 0.2766296076585501
 x514_v9_t3 one_v9 1.0
 x514_v9_t3 teammax_t3 1.0
 x514_v9_t3 teammin_t3 -1.0
 x514_v9_t3 slots_t3 -1.0
 x514_v9_t3 window_x514 1.0
 x514_v9_t3 bottleneck_x514 0.24872735217951578
 x515_v9_t3 obj 0.2766296076585501
 x515_v9_t3 one_v9 1.0
 x515_v9_t3 teammax_t3 1.0
 x515_v9_t3 teammin_t3 -1.0
 x515_v9_t3 slots_t3 -1.0
 x515_v9_t3 window_x515 1.0
 x515_v9_t3 bottleneck_x515 0.24872735217951578
 x516_v9_t3 obj 0.2766296076585501
 x516_v9_t3 one_v9 1.0
 x516_v9_t3 teammax_t3 1.0
 x516_v9_t3 teammin_t3 -1.0
 x516_v9_t3 slots_t3 -1.0
 x516_v9_t3 window_x516 1.0
 x516_v9_t3 bottleneck_x516 0.24872735217951578
 x517_v10_t3 obj 0.0886149286248702
 x517_v10_t3 one_v10 1.0
 x517_v10_t3 teammax_t3 1.0
 x517_v10_t3 teammin_t3 -1.0
 x517_v10_t3 slots_t3 -1.0
 x517_v10_t3 window_x517 1.0
 x517_v10_t3 bottleneck_x517 0.25126736608615385
 x518_v10_t3 obj 0.089048013974178
 x518_v10_t3 one_v10 1.0
 x518_v10_t3 teammax_t3 1.0
 x518_v10_t3 teammin_t3 -1.0
 x518_v10_t3 slots_t3 -1.0
 x518_v10_t3 window_x518 1.0
 x518_v10_t3 bottleneck_x518 0.2517428403239791
 x519_v10_t3 obj 0.08787881054947712
 x519_v10_t3 one_v10 1.0
 x519_v10_t3 teammax_t3 1.0
 x519_v10_t3 teammin_t3 -1.0
 x519_v10_t3 slots_t3 -1.0
 x519_v10_t3 window_x519 1.0
 x519_v10_t3 bottleneck_x519 0.25253326409596544
 x520_v10_t3 obj 0.08831189589878491
 x520_v10_t3 one_v10 1.0
 x520_v10_t3 teammax_t3 1.0
 x520_v10_t3 teammin_t3 -1.0
 x520_v10_t3 slots_t3 -1.0
 x520_v10_t3 window_x520 1.0
 x520_v10_t3 bottleneck_x520 0.2530087383337907
 x521_v10_t3 obj 0.14362799272407953
 x521_v10_t3 one_v10 1.0
 x521_v10_t3 teammax_t3 1.0
 x521_v10_t3 teammin_t3 -1.0
 x521_v10_t3 slots_t3 -1.0
 x521_v10_t3 window_x521 1.0
 x521_v10_t3 bottleneck_x521 0.23863835540442677
 y0 obj -1.6666666666666667
 y0 teammax_t0 -11.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -1.6666666666666667
 y1 teammax_t1 -11.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -3.3333333333333335
 y2 teammax_t2 -11.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -3.3333333333333335
 y3 teammax_t3 -11.0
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
 z_t0_10 obj -0.1
 z_t0_10 slots_t0 1.0
 z_t0_11 obj -0.09090909090909091
 z_t0_11 slots_t0 1.0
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
 tot_t0_0 window_x325 -1.0
 tot_t0_0 window_x326 -1.0
 tot_t0_0 window_x327 -1.0
 tot_t0_0 window_x328 -1.0
 tot_t0_0 window_x329 -1.0
 tot_t0_0 window_x330 -1.0
 tot_t0_0 window_x331 -1.0
 tot_t0_0 window_x332 -1.0
 tot_t0_0 window_x333 -1.0
 tot_t0_0 window_x334 -1.0
 tot_t0_0 window_x335 -1.0
 tot_t0_0 window_x336 -1.0
 tot_t0_0 window_x337 -1.0
 tot_t0_0 window_x338 -1.0
 tot_t0_0 window_x339 -1.0
 tot_t0_0 window_x340 -1.0
 tot_t0_0 window_x341 -1.0
 tot_t0_0 window_x342 -1.0
 tot_t0_0 window_x343 -1.0
 tot_t0_0 window_x344 -1.0
 tot_t0_0 window_x345 -1.0
 tot_t0_0 window_x346 -1.0
 tot_t0_0 window_x347 -1.0
 tot_t0_0 window_x348 -1.0
 tot_t0_0 window_x349 -1.0
 tot_t0_0 window_x350 -1.0
 tot_t0_0 window_x351 -1.0
 tot_t0_0 window_x352 -1.0
 tot_t0_0 window_x353 -1.0
 tot_t0_0 window_x354 -1.0
 tot_t0_0 window_x355 -1.0
 tot_t0_0 window_x356 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x146 -1.0
 tot_t1_0 window_x147 -1.0
 tot_t1_0 window_x148 -1.0
 tot_t1_0 window_x149 -1.0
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
 tot_t1_0 window_x370 -1.0
 tot_t1_0 window_x371 -1.0
 tot_t1_0 window_x372 -1.0
 tot_t1_0 window_x373 -1.0
 tot_t1_0 window_x374 -1.0
 tot_t1_0 window_x375 -1.0
 tot_t1_0 window_x376 -1.0
 tot_t1_0 window_x377 -1.0
 tot_t1_0 window_x378 -1.0
 tot_t1_0 window_x379 -1.0
 tot_t1_0 window_x380 -1.0
 tot_t1_0 window_x381 -1.0
 tot_t1_0 window_x382 -1.0
 tot_t1_0 window_x383 -1.0
 tot_t1_0 window_x384 -1.0
 tot_t1_0 window_x385 -1.0
 tot_t1_0 window_x386 -1.0
 tot_t1_0 window_x387 -1.0
 tot_t1_0 window_x388 -1.0
 tot_t1_0 window_x389 -1.0
 tot_t1_0 window_x390 -1.0
 tot_t1_0 window_x391 -1.0
 tot_t1_0 window_x392 -1.0
 tot_t1_0 window_x393 -1.0
 tot_t1_0 window_x394 -1.0
 tot_t1_0 window_x395 -1.0
 tot_t1_0 window_x396 -1.0
 tot_t1_0 window_x397 -1.0
 tot_t1_0 window_x398 -1.0
 tot_t1_0 window_x399 -1.0
 tot_t1_0 window_x400 -1.0
 tot_t1_0 window_x401 -1.0
 tot_t1_0 window_x402 -1.0
 tot_t1_0 window_x403 -1.0
 tot_t1_0 window_x404 -1.0
 tot_t1_0 window_x405 -1.0
 tot_t1_0 window_x406 -1.0
 tot_t1_0 window_x407 -1.0
 tot_t1_0 window_x408 -1.0
 tot_t1_0 window_x409 -1.0
 tot_t1_0 window_x410 -1.0
 tot_t1_0 window_x411 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t2_0 window_x217 -1.0
 tot_t2_0 window_x218 -1.0
 tot_t2_0 window_x219 -1.0
 tot_t2_0 window_x220 -1.0
 tot_t2_0 window_x221 -1.0
 tot_t2_0 window_x222 -1.0
 tot_t2_0 window_x223 -1.0
 tot_t2_0 window_x224 -1.0
 tot_t2_0 window_x412 -1.0
 tot_t2_0 window_x413 -1.0
 tot_t2_0 window_x414 -1.0
 tot_t2_0 window_x415 -1.0
 tot_t2_0 window_x416 -1.0
 tot_t2_0 window_x417 -1.0
 tot_t2_0 window_x418 -1.0
 tot_t2_0 window_x419 -1.0
 tot_t2_0 window_x420 -1.0
 tot_t2_0 window_x421 -1.0
 tot_t2_0 window_x422 -1.0
 tot_t2_0 window_x423 -1.0
 tot_t2_0 window_x424 -1.0
 tot_t2_0 window_x425 -1.0
 tot_t2_0 window_x426 -1.0
 tot_t2_0 window_x427 -1.0
 tot_t2_0 window_x428 -1.0
 tot_t2_0 window_x429 -1.0
 tot_t2_0 window_x430 -1.0
 tot_t2_0 window_x431 -1.0
 tot_t2_0 window_x432 -1.0
 tot_t2_0 window_x433 -1.0
 tot_t2_0 window_x434 -1.0
 tot_t2_0 window_x435 -1.0
 tot_t2_0 window_x436 -1.0
 tot_t2_0 window_x437 -1.0
 tot_t2_0 window_x438 -1.0
 tot_t2_0 window_x439 -1.0
 tot_t2_0 window_x440 -1.0
 tot_t2_0 window_x441 -1.0
 tot_t2_0 window_x442 -1.0
 tot_t2_0 window_x443 -1.0
 tot_t2_0 window_x444 -1.0
 tot_t2_0 window_x445 -1.0
 tot_t2_0 window_x446 -1.0
 tot_t2_0 window_x447 -1.0
 tot_t2_0 window_x448 -1.0
 tot_t2_0 window_x449 -1.0
 tot_t2_0 window_x450 -1.0
 tot_t2_0 window_x451 -1.0
 tot_t2_0 window_x452 -1.0
 tot_t2_0 window_x453 -1.0
 tot_t2_0 window_x454 -1.0
 tot_t2_0 window_x455 -1.0
 tot_t2_0 window_x456 -1.0
 tot_t2_0 window_x457 -1.0
 tot_t2_0 window_x458 -1.0
 tot_t2_0 window_x459 -1.0
 tot_t2_0 window_x460 -1.0
 tot_t2_0 window_x461 -1.0
 tot_t2_0 window_x462 -1.0
 tot_t2_0 window_x463 -1.0
 tot_t2_0 window_x464 -1.0
 tot_t2_0 window_x465 -1.0
 tot_t2_0 window_x466 -1.0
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
 z_t3_10 obj -0.1
 z_t3_10 slots_t3 1.0
 z_t3_11 obj -0.09090909090909091
 z_t3_11 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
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
 tot_t3_0 window_x280 -1.0
 tot_t3_0 window_x281 -1.0
 tot_t3_0 window_x282 -1.0
 tot_t3_0 window_x283 -1.0
 tot_t3_0 window_x284 -1.0
 tot_t3_0 window_x285 -1.0
 tot_t3_0 window_x286 -1.0
 tot_t3_0 window_x287 -1.0
 tot_t3_0 window_x288 -1.0
 tot_t3_0 window_x289 -1.0
 tot_t3_0 window_x290 -1.0
 tot_t3_0 window_x291 -1.0
 tot_t3_0 window_x292 -1.0
 tot_t3_0 window_x293 -1.0
 tot_t3_0 window_x294 -1.0
 tot_t3_0 window_x295 -1.0
 tot_t3_0 window_x296 -1.0
 tot_t3_0 window_x297 -1.0
 tot_t3_0 window_x298 -1.0
 tot_t3_0 window_x299 -1.0
 tot_t3_0 window_x300 -1.0
 tot_t3_0 window_x301 -1.0
 tot_t3_0 window_x467 -1.0
 tot_t3_0 window_x468 -1.0
 tot_t3_0 window_x469 -1.0
 tot_t3_0 window_x470 -1.0
 tot_t3_0 window_x471 -1.0
 tot_t3_0 window_x472 -1.0
 tot_t3_0 window_x473 -1.0
 tot_t3_0 window_x474 -1.0
 tot_t3_0 window_x475 -1.0
 tot_t3_0 window_x476 -1.0
 tot_t3_0 window_x477 -1.0
 tot_t3_0 window_x478 -1.0
 tot_t3_0 window_x479 -1.0
 tot_t3_0 window_x480 -1.0
 tot_t3_0 window_x481 -1.0
 tot_t3_0 window_x482 -1.0
 tot_t3_0 window_x483 -1.0
 tot_t3_0 window_x484 -1.0
 tot_t3_0 window_x485 -1.0
 tot_t3_0 window_x486 -1.0
 tot_t3_0 window_x487 -1.0
 tot_t3_0 window_x488 -1.0
 tot_t3_0 window_x489 -1.0
 tot_t3_0 window_x490 -1.0
 tot_t3_0 window_x491 -1.0
 tot_t3_0 window_x492 -1.0
 tot_t3_0 window_x493 -1.0
 tot_t3_0 window_x494 -1.0
 tot_t3_0 window_x495 -1.0
 tot_t3_0 window_x496 -1.0
 tot_t3_0 window_x497 -1.0
 tot_t3_0 window_x498 -1.0
 tot_t3_0 window_x499 -1.0
 tot_t3_0 window_x500 -1.0
 tot_t3_0 window_x501 -1.0
 tot_t3_0 window_x502 -1.0
 tot_t3_0 window_x503 -1.0
 tot_t3_0 window_x504 -1.0
 tot_t3_0 window_x505 -1.0
 tot_t3_0 window_x506 -1.0
 tot_t3_0 window_x507 -1.0
 tot_t3_0 window_x508 -1.0
 tot_t3_0 window_x509 -1.0
 tot_t3_0 window_x510 -1.0
 tot_t3_0 window_x511 -1.0
 tot_t3_0 window_x512 -1.0
 tot_t3_0 window_x513 -1.0
 tot_t3_0 window_x514 -1.0
 tot_t3_0 window_x515 -1.0
 tot_t3_0 window_x516 -1.0
 tot_t3_0 window_x517 -1.0
 tot_t3_0 window_x518 -1.0
 tot_t3_0 window_x519 -1.0
 tot_t3_0 window_x520 -1.0
 tot_t3_0 window_x521 -1.0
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
 bottleneck bottleneck_x460 -1.0
 bottleneck bottleneck_x461 -1.0
 bottleneck bottleneck_x462 -1.0
 bottleneck bottleneck_x463 -1.0
 bottleneck bottleneck_x464 -1.0
 bottleneck bottleneck_x465 -1.0
 bottleneck bottleneck_x466 -1.0
 bottleneck bottleneck_x467 -1.0
 bottleneck bottleneck_x468 -1.0
 bottleneck bottleneck_x469 -1.0
 bottleneck bottleneck_x470 -1.0
 bottleneck bottleneck_x471 -1.0
 bottleneck bottleneck_x472 -1.0
 bottleneck bottleneck_x473 -1.0
 bottleneck bottleneck_x474 -1.0
 bottleneck bottleneck_x475 -1.0
 bottleneck bottleneck_x476 -1.0
 bottleneck bottleneck_x477 -1.0
 bottleneck bottleneck_x478 -1.0
 bottleneck bottleneck_x479 -1.0
 bottleneck bottleneck_x480 -1.0
 bottleneck bottleneck_x481 -1.0
 bottleneck bottleneck_x482 -1.0
 bottleneck bottleneck_x483 -1.0
 bottleneck bottleneck_x484 -1.0
 bottleneck bottleneck_x485 -1.0
 bottleneck bottleneck_x486 -1.0
 bottleneck bottleneck_x487 -1.0
 bottleneck bottleneck_x488 -1.0
 bottleneck bottleneck_x489 -1.0
 bottleneck bottleneck_x490 -1.0
 bottleneck bottleneck_x491 -1.0
 bottleneck bottleneck_x492 -1.0
 bottleneck bottleneck_x493 -1.0
 bottleneck bottleneck_x494 -1.0
 bottleneck bottleneck_x495 -1.0
 bottleneck bottleneck_x496 -1.0
 bottleneck bottleneck_x497 -1.0
 bottleneck bottleneck_x498 -1.0
 bottleneck bottleneck_x499 -1.0
 bottleneck bottleneck_x500 -1.0
 bottleneck bottleneck_x501 -1.0
 bottleneck bottleneck_x502 -1.0
 bottleneck bottleneck_x503 -1.0
 bottleneck bottleneck_x504 -1.0
 bottleneck bottleneck_x505 -1.0
 bottleneck bottleneck_x506 -1.0
 bottleneck bottleneck_x507 -1.0
 bottleneck bottleneck_x508 -1.0
 bottleneck bottleneck_x509 -1.0
 bottleneck bottleneck_x510 -1.0
 bottleneck bottleneck_x511 -1.0
 bottleneck bottleneck_x512 -1.0
 bottleneck bottleneck_x513 -1.0
 bottleneck bottleneck_x514 -1.0
 bottleneck bottleneck_x515 -1.0
 bottleneck bottleneck_x516 -1.0
 bottleneck bottleneck_x517 -1.0
 bottleneck bottleneck_x518 -1.0
 bottleneck bottleneck_x519 -1.0
 bottleneck bottleneck_x520 -1.0
 bottleneck bottleneck_x521 -1.0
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
 BV bnd x11_v2_t0
 BV bnd x12_v2_t0
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
 BV bnd x15_v2_t0
 BV bnd x16_v2_t0
 BV bnd x17_v2_t0
 BV bnd x18_v3_t0
 BV bnd x19_v3_t0
 BV bnd x20_v3_t0
 BV bnd x21_v3_t0
 BV bnd x22_v3_t0
 BV bnd x23_v3_t0
 BV bnd x24_v3_t0
 BV bnd x25_v4_t0
 BV bnd x26_v4_t0
 BV bnd x27_v4_t0
 BV bnd x28_v4_t0
 BV bnd x29_v4_t0
 BV bnd x30_v4_t0
 BV bnd x31_v4_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v5_t0
 BV bnd x35_v5_t0
 BV bnd x36_v5_t0
 BV bnd x37_v5_t0
 BV bnd x38_v5_t0
 BV bnd x39_v5_t0
 BV bnd x40_v5_t0
 BV bnd x41_v6_t0
 BV bnd x42_v6_t0
 BV bnd x43_v6_t0
 BV bnd x44_v6_t0
 BV bnd x45_v7_t0
 BV bnd x46_v7_t0
 BV bnd x47_v7_t0
 BV bnd x48_v7_t0
 BV bnd x49_v7_t0
 BV bnd x50_v7_t0
 BV bnd x51_v7_t0
 BV bnd x52_v7_t0
 BV bnd x53_v7_t0
 BV bnd x54_v8_t0
 BV bnd x55_v8_t0
 BV bnd x56_v8_t0
 BV bnd x57_v8_t0
 BV bnd x58_v8_t0
 BV bnd x59_v8_t0
 BV bnd x60_v9_t0
 BV bnd x61_v9_t0
 BV bnd x62_v9_t0
 BV bnd x63_v9_t0
 BV bnd x64_v9_t0
 BV bnd x65_v10_t0
 BV bnd x66_v10_t0
 BV bnd x67_v10_t0
 BV bnd x68_v10_t0
 BV bnd x69_v10_t0
 BV bnd x70_v0_t1
 BV bnd x71_v0_t1
 BV bnd x72_v0_t1
 BV bnd x73_v0_t1
 BV bnd x74_v0_t1
 BV bnd x75_v0_t1
 BV bnd x76_v0_t1
 BV bnd x77_v0_t1
 BV bnd x78_v0_t1
 BV bnd x79_v0_t1
 BV bnd x80_v1_t1
 BV bnd x81_v1_t1
 BV bnd x82_v1_t1
 BV bnd x83_v1_t1
 BV bnd x84_v1_t1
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
 BV bnd x96_v4_t1
 BV bnd x97_v4_t1
 BV bnd x98_v4_t1
 BV bnd x99_v4_t1
 BV bnd x100_v4_t1
 BV bnd x101_v4_t1
 BV bnd x102_v4_t1
 BV bnd x103_v4_t1
 BV bnd x104_v5_t1
 BV bnd x105_v5_t1
 BV bnd x106_v5_t1
 BV bnd x107_v5_t1
 BV bnd x108_v5_t1
 BV bnd x109_v5_t1
 BV bnd x110_v5_t1
 BV bnd x111_v5_t1
 BV bnd x112_v5_t1
 BV bnd x113_v5_t1
 BV bnd x114_v6_t1
 BV bnd x115_v6_t1
 BV bnd x116_v6_t1
 BV bnd x117_v6_t1
 BV bnd x118_v6_t1
 BV bnd x119_v7_t1
 BV bnd x120_v7_t1
 BV bnd x121_v7_t1
 BV bnd x122_v7_t1
 BV bnd x123_v7_t1
 BV bnd x124_v7_t1
 BV bnd x125_v7_t1
 BV bnd x126_v7_t1
 BV bnd x127_v7_t1
 BV bnd x128_v8_t1
 BV bnd x129_v8_t1
 BV bnd x130_v8_t1
 BV bnd x131_v8_t1
 BV bnd x132_v8_t1
 BV bnd x133_v8_t1
 BV bnd x134_v8_t1
 BV bnd x135_v8_t1
 BV bnd x136_v8_t1
 BV bnd x137_v8_t1
 BV bnd x138_v8_t1
 BV bnd x139_v8_t1
 BV bnd x140_v9_t1
 BV bnd x141_v9_t1
 BV bnd x142_v9_t1
 BV bnd x143_v9_t1
 BV bnd x144_v9_t1
 BV bnd x145_v10_t1
 BV bnd x146_v10_t1
 BV bnd x147_v10_t1
 BV bnd x148_v10_t1
 BV bnd x149_v10_t1
 BV bnd x150_v0_t2
 BV bnd x151_v0_t2
 BV bnd x152_v0_t2
 BV bnd x153_v0_t2
 BV bnd x154_v0_t2
 BV bnd x155_v0_t2
 BV bnd x156_v0_t2
 BV bnd x157_v0_t2
 BV bnd x158_v1_t2
 BV bnd x159_v1_t2
 BV bnd x160_v1_t2
 BV bnd x161_v1_t2
 BV bnd x162_v1_t2
 BV bnd x163_v1_t2
 BV bnd x164_v1_t2
 BV bnd x165_v1_t2
 BV bnd x166_v2_t2
 BV bnd x167_v2_t2
 BV bnd x168_v2_t2
 BV bnd x169_v2_t2
 BV bnd x170_v2_t2
 BV bnd x171_v2_t2
 BV bnd x172_v3_t2
 BV bnd x173_v3_t2
 BV bnd x174_v3_t2
 BV bnd x175_v3_t2
 BV bnd x176_v3_t2
 BV bnd x177_v3_t2
 BV bnd x178_v3_t2
 BV bnd x179_v4_t2
 BV bnd x180_v4_t2
 BV bnd x181_v4_t2
 BV bnd x182_v4_t2
 BV bnd x183_v4_t2
 BV bnd x184_v4_t2
 BV bnd x185_v4_t2
 BV bnd x186_v4_t2
 BV bnd x187_v4_t2
 BV bnd x188_v4_t2
 BV bnd x189_v5_t2
 BV bnd x190_v5_t2
 BV bnd x191_v5_t2
 BV bnd x192_v5_t2
 BV bnd x193_v5_t2
 BV bnd x194_v5_t2
 BV bnd x195_v6_t2
 BV bnd x196_v6_t2
 BV bnd x197_v6_t2
 BV bnd x198_v6_t2
 BV bnd x199_v6_t2
 BV bnd x200_v7_t2
 BV bnd x201_v7_t2
 BV bnd x202_v7_t2
 BV bnd x203_v7_t2
 BV bnd x204_v7_t2
 BV bnd x205_v7_t2
 BV bnd x206_v7_t2
 BV bnd x207_v7_t2
 BV bnd x208_v8_t2
 BV bnd x209_v8_t2
 BV bnd x210_v8_t2
 BV bnd x211_v8_t2
 BV bnd x212_v8_t2
 BV bnd x213_v8_t2
 BV bnd x214_v8_t2
 BV bnd x215_v9_t2
 BV bnd x216_v9_t2
 BV bnd x217_v9_t2
 BV bnd x218_v9_t2
 BV bnd x219_v9_t2
 BV bnd x220_v10_t2
 BV bnd x221_v10_t2
 BV bnd x222_v10_t2
 BV bnd x223_v10_t2
 BV bnd x224_v10_t2
 BV bnd x225_v0_t3
 BV bnd x226_v0_t3
 BV bnd x227_v0_t3
 BV bnd x228_v0_t3
 BV bnd x229_v0_t3
 BV bnd x230_v0_t3
 BV bnd x231_v0_t3
 BV bnd x232_v0_t3
 BV bnd x233_v1_t3
 BV bnd x234_v1_t3
 BV bnd x235_v1_t3
 BV bnd x236_v1_t3
 BV bnd x237_v1_t3
 BV bnd x238_v1_t3
 BV bnd x239_v1_t3
 BV bnd x240_v1_t3
 BV bnd x241_v2_t3
 BV bnd x242_v2_t3
 BV bnd x243_v2_t3
 BV bnd x244_v2_t3
 BV bnd x245_v2_t3
 BV bnd x246_v2_t3
 BV bnd x247_v2_t3
 BV bnd x248_v3_t3
 BV bnd x249_v3_t3
 BV bnd x250_v3_t3
 BV bnd x251_v3_t3
 BV bnd x252_v3_t3
 BV bnd x253_v3_t3
 BV bnd x254_v3_t3
 BV bnd x255_v4_t3
 BV bnd x256_v4_t3
 BV bnd x257_v4_t3
 BV bnd x258_v4_t3
 BV bnd x259_v4_t3
 BV bnd x260_v4_t3
 BV bnd x261_v4_t3
 BV bnd x262_v4_t3
 BV bnd x263_v4_t3
 BV bnd x264_v4_t3
 BV bnd x265_v5_t3
 BV bnd x266_v5_t3
 BV bnd x267_v5_t3
 BV bnd x268_v5_t3
 BV bnd x269_v5_t3
 BV bnd x270_v5_t3
 BV bnd x271_v5_t3
 BV bnd x272_v6_t3
 BV bnd x273_v6_t3
 BV bnd x274_v6_t3
 BV bnd x275_v6_t3
 BV bnd x276_v6_t3
 BV bnd x277_v7_t3
 BV bnd x278_v7_t3
 BV bnd x279_v7_t3
 BV bnd x280_v7_t3
 BV bnd x281_v7_t3
 BV bnd x282_v7_t3
 BV bnd x283_v7_t3
 BV bnd x284_v8_t3
 BV bnd x285_v8_t3
 BV bnd x286_v8_t3
 BV bnd x287_v8_t3
 BV bnd x288_v8_t3
 BV bnd x289_v8_t3
 BV bnd x290_v8_t3
 BV bnd x291_v8_t3
 BV bnd x292_v9_t3
 BV bnd x293_v9_t3
 BV bnd x294_v9_t3
 BV bnd x295_v9_t3
 BV bnd x296_v9_t3
 BV bnd x297_v10_t3
 BV bnd x298_v10_t3
 BV bnd x299_v10_t3
 BV bnd x300_v10_t3
 BV bnd x301_v10_t3
 BV bnd x302_v0_t0
 BV bnd x303_v0_t0
 BV bnd x304_v0_t0
 BV bnd x305_v0_t0
 BV bnd x306_v0_t0
 BV bnd x307_v1_t0
 BV bnd x308_v1_t0
 BV bnd x309_v1_t0
 BV bnd x310_v1_t0
 BV bnd x311_v1_t0
 BV bnd x312_v2_t0
 BV bnd x313_v2_t0
 BV bnd x314_v2_t0
 BV bnd x315_v2_t0
 BV bnd x316_v2_t0
 BV bnd x317_v3_t0
 BV bnd x318_v3_t0
 BV bnd x319_v3_t0
 BV bnd x320_v3_t0
 BV bnd x321_v3_t0
 BV bnd x322_v4_t0
 BV bnd x323_v4_t0
 BV bnd x324_v4_t0
 BV bnd x325_v4_t0
 BV bnd x326_v4_t0
 BV bnd x327_v5_t0
 BV bnd x328_v5_t0
 BV bnd x329_v5_t0
 BV bnd x330_v5_t0
 BV bnd x331_v5_t0
 BV bnd x332_v6_t0
 BV bnd x333_v6_t0
 BV bnd x334_v6_t0
 BV bnd x335_v6_t0
 BV bnd x336_v6_t0
 BV bnd x337_v7_t0
 BV bnd x338_v7_t0
 BV bnd x339_v7_t0
 BV bnd x340_v7_t0
 BV bnd x341_v7_t0
 BV bnd x342_v8_t0
 BV bnd x343_v8_t0
 BV bnd x344_v8_t0
 BV bnd x345_v8_t0
 BV bnd x346_v8_t0
 BV bnd x347_v9_t0
 BV bnd x348_v9_t0
 BV bnd x349_v9_t0
 BV bnd x350_v9_t0
 BV bnd x351_v9_t0
 BV bnd x352_v10_t0
 BV bnd x353_v10_t0
 BV bnd x354_v10_t0
 BV bnd x355_v10_t0
 BV bnd x356_v10_t0
 BV bnd x357_v0_t1
 BV bnd x358_v0_t1
 BV bnd x359_v0_t1
 BV bnd x360_v0_t1
 BV bnd x361_v0_t1
 BV bnd x362_v1_t1
 BV bnd x363_v1_t1
 BV bnd x364_v1_t1
 BV bnd x365_v1_t1
 BV bnd x366_v1_t1
 BV bnd x367_v2_t1
 BV bnd x368_v2_t1
 BV bnd x369_v2_t1
 BV bnd x370_v2_t1
 BV bnd x371_v2_t1
 BV bnd x372_v3_t1
 BV bnd x373_v3_t1
 BV bnd x374_v3_t1
 BV bnd x375_v3_t1
 BV bnd x376_v3_t1
 BV bnd x377_v4_t1
 BV bnd x378_v4_t1
 BV bnd x379_v4_t1
 BV bnd x380_v4_t1
 BV bnd x381_v4_t1
 BV bnd x382_v5_t1
 BV bnd x383_v5_t1
 BV bnd x384_v5_t1
 BV bnd x385_v5_t1
 BV bnd x386_v5_t1
 BV bnd x387_v6_t1
 BV bnd x388_v6_t1
 BV bnd x389_v6_t1
 BV bnd x390_v6_t1
 BV bnd x391_v6_t1
 BV bnd x392_v7_t1
 BV bnd x393_v7_t1
 BV bnd x394_v7_t1
 BV bnd x395_v7_t1
 BV bnd x396_v7_t1
 BV bnd x397_v8_t1
 BV bnd x398_v8_t1
 BV bnd x399_v8_t1
 BV bnd x400_v8_t1
 BV bnd x401_v8_t1
 BV bnd x402_v9_t1
 BV bnd x403_v9_t1
 BV bnd x404_v9_t1
 BV bnd x405_v9_t1
 BV bnd x406_v9_t1
 BV bnd x407_v10_t1
 BV bnd x408_v10_t1
 BV bnd x409_v10_t1
 BV bnd x410_v10_t1
 BV bnd x411_v10_t1
 BV bnd x412_v0_t2
 BV bnd x413_v0_t2
 BV bnd x414_v0_t2
 BV bnd x415_v0_t2
 BV bnd x416_v0_t2
 BV bnd x417_v1_t2
 BV bnd x418_v1_t2
 BV bnd x419_v1_t2
 BV bnd x420_v1_t2
 BV bnd x421_v1_t2
 BV bnd x422_v2_t2
 BV bnd x423_v2_t2
 BV bnd x424_v2_t2
 BV bnd x425_v2_t2
 BV bnd x426_v2_t2
 BV bnd x427_v3_t2
 BV bnd x428_v3_t2
 BV bnd x429_v3_t2
 BV bnd x430_v3_t2
 BV bnd x431_v3_t2
 BV bnd x432_v4_t2
 BV bnd x433_v4_t2
 BV bnd x434_v4_t2
 BV bnd x435_v4_t2
 BV bnd x436_v4_t2
 BV bnd x437_v5_t2
 BV bnd x438_v5_t2
 BV bnd x439_v5_t2
 BV bnd x440_v5_t2
 BV bnd x441_v5_t2
 BV bnd x442_v6_t2
 BV bnd x443_v6_t2
 BV bnd x444_v6_t2
 BV bnd x445_v6_t2
 BV bnd x446_v6_t2
 BV bnd x447_v7_t2
 BV bnd x448_v7_t2
 BV bnd x449_v7_t2
 BV bnd x450_v7_t2
 BV bnd x451_v7_t2
 BV bnd x452_v8_t2
 BV bnd x453_v8_t2
 BV bnd x454_v8_t2
 BV bnd x455_v8_t2
 BV bnd x456_v8_t2
 BV bnd x457_v9_t2
 BV bnd x458_v9_t2
 BV bnd x459_v9_t2
 BV bnd x460_v9_t2
 BV bnd x461_v9_t2
 BV bnd x462_v10_t2
 BV bnd x463_v10_t2
 BV bnd x464_v10_t2
 BV bnd x465_v10_t2
 BV bnd x466_v10_t2
 BV bnd x467_v0_t3
 BV bnd x468_v0_t3
 BV bnd x469_v0_t3
 BV bnd x470_v0_t3
 BV bnd x471_v0_t3
 BV bnd x472_v1_t3
 BV bnd x473_v1_t3
 BV bnd x474_v1_t3
 BV bnd x475_v1_t3
 BV bnd x476_v1_t3
 BV bnd x477_v2_t3
 BV bnd x478_v2_t3
 BV bnd x479_v2_t3
 BV bnd x480_v2_t3
 BV bnd x481_v2_t3
 BV bnd x482_v3_t3
 BV bnd x483_v3_t3
 BV bnd x484_v3_t3
 BV bnd x485_v3_t3
 BV bnd x486_v3_t3
 BV bnd x487_v4_t3
 BV bnd x488_v4_t3
 BV bnd x489_v4_t3
 BV bnd x490_v4_t3
 BV bnd x491_v4_t3
 BV bnd x492_v5_t3
 BV bnd x493_v5_t3
 BV bnd x494_v5_t3
 BV bnd x495_v5_t3
 BV bnd x496_v5_t3
 BV bnd x497_v6_t3
 BV bnd x498_v6_t3
 BV bnd x499_v6_t3
 BV bnd x500_v6_t3
 BV bnd x501_v6_t3
 BV bnd x502_v7_t3
 BV bnd x503_v7_t3
 BV bnd x504_v7_t3
 BV bnd x505_v7_t3
 BV bnd x506_v7_t3
 BV bnd x507_v8_t3
 BV bnd x508_v8_t3
 BV bnd x509_v8_t3
 BV bnd x510_v8_t3
 BV bnd x511_v8_t3
 BV bnd x512_v9_t3
 BV bnd x513_v9_t3
 BV bnd x514_v9_t3
 BV bnd x515_v9_t3
 BV bnd x516_v9_t3
 BV bnd x517_v10_t3
 BV bnd x518_v10_t3
 BV bnd x519_v10_t3
 BV bnd x520_v10_t3
 BV bnd x521_v10_t3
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
 UP bnd z_t0_10 1.0
 UP bnd z_t0_11 1.0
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
 UP bnd z_t3_10 1.0
 UP bnd z_t3_11 1.0
 BV bnd tot_t3_0
ENDATA
