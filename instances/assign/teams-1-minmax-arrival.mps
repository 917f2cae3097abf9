NAME teams-1-minmax-arrival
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
 L window_x394
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x434
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x467
 L window_x468
 L window_x469
 L window_x470
 L window_x471
 L window_x472
 L window_x473
 L window_x474
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.012526446170099039
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.428769519707305
 x1_v0_t0 obj 0.013557549830565499
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.4072356595572395
 x2_v0_t0 obj 0.010804044815437713
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.432450819229864
 x3_v0_t0 obj 0.010601989250813763
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.43314628699746827
 x4_v0_t0 obj 0.01066331007833527
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.43293054343439163
 x5_v0_t0 obj 0.01059620556440847
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.43320356856938336
 x6_v0_t0 obj 0.011864883220735763
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.43039916336329
 x7_v0_t0 obj 0.006116986451489823
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.5027280147079257
 x8_v0_t0 obj 0.011585199463710212
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.4309980781933683
 x9_v0_t0 obj 0.011458846450579346
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x9_v0_t0 bottleneck_x9 0.4312920221107807
 x10_v0_t0 obj 0.04598556916388397
 x10_v0_t0 one_v0 1.0
 x10_v0_t0 teammax_t0 1.0
 x10_v0_t0 teammin_t0 -1.0
 x10_v0_t0 slots_t0 -1.0
 x10_v0_t0 window_x10 1.0
 x10_v0_t0 bottleneck_x10 0.47417183407266056
 x11_v1_t0 obj 0.05808181807972488
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.3384901208323609
 x12_v1_t0 obj 0.05808181807972488
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.3384901208323609
 x13_v1_t0 obj 0.05808181807972488
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.3384901208323609
 x14_v1_t0 obj 0.05808181807972488
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.3384901208323609
 x15_v1_t0 obj 0.05808181807972488
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.3384901208323609
 x16_v1_t0 obj 0.05808181807972488
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.3384901208323609
 x17_v1_t0 obj 0.05808181807972488
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.3384901208323609
 x18_v1_t0 obj 0.012760079852001636
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x18_v1_t0 bottleneck_x18 0.39712757343446187
 x19_v1_t0 obj 0.05808181807972488
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x19_v1_t0 bottleneck_x19 0.3384901208323609
 x20_v1_t0 obj 0.05808181807972488
 x20_v1_t0 one_v1 1.0
 x20_v1_t0 teammax_t0 1.0
 x20_v1_t0 teammin_t0 -1.0
 x20_v1_t0 slots_t0 -1.0
 x20_v1_t0 window_x20 1.0
 x20_v1_t0 bottleneck_x20 0.3384901208323609
 x21_v1_t0 obj 0.05808181807972488
 x21_v1_t0 one_v1 1.0
 x21_v1_t0 teammax_t0 1.0
 x21_v1_t0 teammin_t0 -1.0
 x21_v1_t0 slots_t0 -1.0
 x21_v1_t0 window_x21 1.0
 x21_v1_t0 bottleneck_x21 0.3384901208323609
 x22_v2_t0 obj 0.17084506320991202
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.4907826587449855
 x23_v2_t0 obj 0.08599327682820475
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.49943131569617355
 x24_v2_t0 obj 0.06920527570827163
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.5313129674747215
 x25_v2_t0 obj 0.051118852132766845
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.6108096561002042
 x26_v2_t0 obj 0.1803643004183771
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x26_v2_t0 bottleneck_x26 0.49164818444485003
 x27_v2_t0 obj 0.09363432341856284
 x27_v2_t0 one_v2 1.0
 x27_v2_t0 teammax_t0 1.0
 x27_v2_t0 teammin_t0 -1.0
 x27_v2_t0 slots_t0 -1.0
 x27_v2_t0 window_x27 1.0
 x27_v2_t0 bottleneck_x27 0.6067253457373302
 x28_v2_t0 obj 0.17696680192025363
 x28_v2_t0 one_v2 1.0
 x28_v2_t0 teammax_t0 1.0
 x28_v2_t0 teammin_t0 -1.0
 x28_v2_t0 slots_t0 -1.0
 x28_v2_t0 window_x28 1.0
 x28_v2_t0 bottleneck_x28 0.49134977676943625
 x29_v2_t0 obj 0.17023906206628453
 x29_v2_t0 one_v2 1.0
 x29_v2_t0 teammax_t0 1.0
 x29_v2_t0 teammin_t0 -1.0
 x29_v2_t0 slots_t0 -1.0
 x29_v2_t0 window_x29 1.0
 x29_v2_t0 bottleneck_x29 0.4907241221009312
 x30_v2_t0 obj 0.17820749805646505
 x30_v2_t0 one_v2 1.0
 x30_v2_t0 teammax_t0 1.0
 x30_v2_t0 teammin_t0 -1.0
 x30_v2_t0 slots_t0 -1.0
 x30_v2_t0 window_x30 1.0
 x30_v2_t0 bottleneck_x30 0.4914595810117363
 x31_v2_t0 obj 0.14998095779176784
 x31_v2_t0 one_v2 1.0
 x31_v2_t0 teammax_t0 1.0
 x31_v2_t0 teammin_t0 -1.0
 x31_v2_t0 slots_t0 -1.0
 x31_v2_t0 window_x31 1.0
 x31_v2_t0 bottleneck_x31 0.6029761621985603
 x32_v2_t0 obj 0.10453584396470267
 x32_v2_t0 one_v2 1.0
 x32_v2_t0 teammax_t0 1.0
 x32_v2_t0 teammin_t0 -1.0
 x32_v2_t0 slots_t0 -1.0
 x32_v2_t0 window_x32 1.0
 x32_v2_t0 bottleneck_x32 0.6065326941754297
 x33_v2_t0 obj 0.06617457314138525
 x33_v2_t0 one_v2 1.0
 x33_v2_t0 teammax_t0 1.0
 x33_v2_t0 teammin_t0 -1.0
 x33_v2_t0 slots_t0 -1.0
 x33_v2_t0 window_x33 1.0
 x33_v2_t0 bottleneck_x33 0.5323890303352997
 x34_v3_t0 obj 0.13476239317002248
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.4693667487427358
 x35_v3_t0 obj 0.13476239317002248
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x35_v3_t0 bottleneck_x35 0.4693667487427358
 x36_v3_t0 obj 0.13476239317002248
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x36_v3_t0 bottleneck_x36 0.4693667487427358
 x37_v3_t0 obj 0.13476239317002248
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x37_v3_t0 bottleneck_x37 0.4693667487427358
 x38_v3_t0 obj 0.13476239317002248
 x38_v3_t0 one_v3 1.0
 x38_v3_t0 teammax_t0 1.0
 x38_v3_t0 teammin_t0 -1.0
 x38_v3_t0 slots_t0 -1.0
 x38_v3_t0 window_x38 1.0
 x38_v3_t0 bottleneck_x38 0.4693667487427358
 x39_v3_t0 obj 0.13476239317002248
 x39_v3_t0 one_v3 1.0
 x39_v3_t0 teammax_t0 1.0
 x39_v3_t0 teammin_t0 -1.0
 x39_v3_t0 slots_t0 -1.0
 x39_v3_t0 window_x39 1.0
 x39_v3_t0 bottleneck_x39 0.4693667487427358
 x40_v3_t0 obj 0.13476239317002248
 x40_v3_t0 one_v3 1.0
 x40_v3_t0 teammax_t0 1.0
 x40_v3_t0 teammin_t0 -1.0
 x40_v3_t0 slots_t0 -1.0
 x40_v3_t0 window_x40 1.0
 x40_v3_t0 bottleneck_x40 0.4693667487427358
 x41_v3_t0 obj 0.13476239317002248
 x41_v3_t0 one_v3 1.0
 x41_v3_t0 teammax_t0 1.0
 x41_v3_t0 teammin_t0 -1.0
 x41_v3_t0 slots_t0 -1.0
 x41_v3_t0 window_x41 1.0
 x41_v3_t0 bottleneck_x41 0.4693667487427358
 x42_v3_t0 obj 0.13476239317002248
 x42_v3_t0 one_v3 1.0
 x42_v3_t0 teammax_t0 1.0
 x42_v3_t0 teammin_t0 -1.0
 x42_v3_t0 slots_t0 -1.0
 x42_v3_t0 window_x42 1.0
 x42_v3_t0 bottleneck_x42 0.4693667487427358
 x43_v4_t0 obj 0.09763484296506371
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x43_v4_t0 bottleneck_x43 0.7056112097979728
 x44_v4_t0 obj 0.10447146333557118
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x44_v4_t0 bottleneck_x44 0.6920363189556082
 x45_v4_t0 obj 0.09762482591061573
 x45_v4_t0 one_v4 1.0
 x45_v4_t0 teammax_t0 1.0
 x45_v4_t0 teammin_t0 -1.0
 x45_v4_t0 slots_t0 -1.0
 x45_v4_t0 window_x45 1.0
 x45_v4_t0 bottleneck_x45 0.7057423689904656
 x46_v4_t0 obj 0.09752312216352878
 x46_v4_t0 one_v4 1.0
 x46_v4_t0 teammax_t0 1.0
 x46_v4_t0 teammin_t0 -1.0
 x46_v4_t0 slots_t0 -1.0
 x46_v4_t0 window_x46 1.0
 x46_v4_t0 bottleneck_x46 0.7078587753332979
 x47_v4_t0 obj 0.09766585486581103
 x47_v4_t0 one_v4 1.0
 x47_v4_t0 teammax_t0 1.0
 x47_v4_t0 teammin_t0 -1.0
 x47_v4_t0 slots_t0 -1.0
 x47_v4_t0 window_x47 1.0
 x47_v4_t0 bottleneck_x47 0.7052622488371821
 x48_v4_t0 obj 0.09750166081356791
 x48_v4_t0 one_v4 1.0
 x48_v4_t0 teammax_t0 1.0
 x48_v4_t0 teammin_t0 -1.0
 x48_v4_t0 slots_t0 -1.0
 x48_v4_t0 window_x48 1.0
 x48_v4_t0 bottleneck_x48 0.7098362724971007
 x49_v4_t0 obj 0.09770663268279113
 x49_v4_t0 one_v4 1.0
 x49_v4_t0 teammax_t0 1.0
 x49_v4_t0 teammin_t0 -1.0
 x49_v4_t0 slots_t0 -1.0
 x49_v4_t0 window_x49 1.0
 x49_v4_t0 bottleneck_x49 0.7048581335484423
 x50_v4_t0 obj 0.09756570775254605
 x50_v4_t0 one_v4 1.0
 x50_v4_t0 teammax_t0 1.0
 x50_v4_t0 teammin_t0 -1.0
 x50_v4_t0 slots_t0 -1.0
 x50_v4_t0 window_x50 1.0
 x50_v4_t0 bottleneck_x50 0.706626405046059
 x51_v4_t0 obj 0.09761850703135078
 x51_v4_t0 one_v4 1.0
 x51_v4_t0 teammax_t0 1.0
 x51_v4_t0 teammin_t0 -1.0
 x51_v4_t0 slots_t0 -1.0
 x51_v4_t0 window_x51 1.0
 x51_v4_t0 bottleneck_x51 0.7058148651196191
 x52_v4_t0 obj 0.20840043236374692
 x52_v4_t0 one_v4 1.0
 x52_v4_t0 teammax_t0 1.0
 x52_v4_t0 teammin_t0 -1.0
 x52_v4_t0 slots_t0 -1.0
 x52_v4_t0 window_x52 1.0
 x52_v4_t0 bottleneck_x52 1.0
 x53_v4_t0 obj 0.09762611307929166
 x53_v4_t0 one_v4 1.0
 x53_v4_t0 teammax_t0 1.0
 x53_v4_t0 teammin_t0 -1.0
 x53_v4_t0 slots_t0 -1.0
 x53_v4_t0 window_x53 1.0
 x53_v4_t0 bottleneck_x53 0.7057265655404038
 x54_v4_t0 obj 0.09750194892603316
 x54_v4_t0 one_v4 1.0
 x54_v4_t0 teammax_t0 1.0
 x54_v4_t0 teammin_t0 -1.0
 x54_v4_t0 slots_t0 -1.0
 x54_v4_t0 window_x54 1.0
 x54_v4_t0 bottleneck_x54 0.7097504469343274
 x55_v5_t0 obj 0.04028964324265721
 x55_v5_t0 one_v5 1.0
 x55_v5_t0 teammax_t0 1.0
 x55_v5_t0 teammin_t0 -1.0
 x55_v5_t0 slots_t0 -1.0
 x55_v5_t0 window_x55 1.0
 x55_v5_t0 bottleneck_x55 0.643079381636911
 x56_v5_t0 obj 0.038917812639535435
 x56_v5_t0 one_v5 1.0
 x56_v5_t0 teammax_t0 1.0
 x56_v5_t0 teammin_t0 -1.0
 x56_v5_t0 slots_t0 -1.0
 x56_v5_t0 window_x56 1.0
 x56_v5_t0 bottleneck_x56 0.6172234510551433
 x57_v5_t0 obj 0.03467456733663141
 x57_v5_t0 one_v5 1.0
 x57_v5_t0 teammax_t0 1.0
 x57_v5_t0 teammin_t0 -1.0
 x57_v5_t0 slots_t0 -1.0
 x57_v5_t0 window_x57 1.0
 x57_v5_t0 bottleneck_x57 0.6456039579188669
 x58_v5_t0 obj 0.03429728834886534
 x58_v5_t0 one_v5 1.0
 x58_v5_t0 teammax_t0 1.0
 x58_v5_t0 teammin_t0 -1.0
 x58_v5_t0 slots_t0 -1.0
 x58_v5_t0 window_x58 1.0
 x58_v5_t0 bottleneck_x58 0.6458229539027395
 x59_v5_t0 obj 0.042092883662337696
 x59_v5_t0 one_v5 1.0
 x59_v5_t0 teammax_t0 1.0
 x59_v5_t0 teammin_t0 -1.0
 x59_v5_t0 slots_t0 -1.0
 x59_v5_t0 window_x59 1.0
 x59_v5_t0 bottleneck_x59 0.6424199584815374
 x60_v5_t0 obj 0.03173822891937688
 x60_v5_t0 one_v5 1.0
 x60_v5_t0 teammax_t0 1.0
 x60_v5_t0 teammin_t0 -1.0
 x60_v5_t0 slots_t0 -1.0
 x60_v5_t0 window_x60 1.0
 x60_v5_t0 bottleneck_x60 0.6473947719381264
 x61_v5_t0 obj 0.031132007483995673
 x61_v5_t0 one_v5 1.0
 x61_v5_t0 teammax_t0 1.0
 x61_v5_t0 teammin_t0 -1.0
 x61_v5_t0 slots_t0 -1.0
 x61_v5_t0 window_x61 1.0
 x61_v5_t0 bottleneck_x61 0.6478130309572334
 x62_v5_t0 obj 0.03259465760354876
 x62_v5_t0 one_v5 1.0
 x62_v5_t0 teammax_t0 1.0
 x62_v5_t0 teammin_t0 -1.0
 x62_v5_t0 slots_t0 -1.0
 x62_v5_t0 window_x62 1.0
 x62_v5_t0 bottleneck_x62 0.6472840513135037
 x63_v5_t0 obj 0.03288031348380627
 x63_v5_t0 one_v5 1.0
 x63_v5_t0 teammax_t0 1.0
 x63_v5_t0 teammin_t0 -1.0
 x63_v5_t0 slots_t0 -1.0
 x63_v5_t0 window_x63 1.0
 x63_v5_t0 bottleneck_x63 0.6471287551880186
 x64_v5_t0 obj 0.04170183328685965
 x64_v5_t0 one_v5 1.0
 x64_v5_t0 teammax_t0 1.0
 x64_v5_t0 teammin_t0 -1.0
 x64_v5_t0 slots_t0 -1.0
 x64_v5_t0 window_x64 1.0
 x64_v5_t0 bottleneck_x64 0.6429702018734367
 x65_v5_t0 obj 0.30644972747940147
 x65_v5_t0 one_v5 1.0
 x65_v5_t0 teammax_t0 1.0
 x65_v5_t0 teammin_t0 -1.0
 x65_v5_t0 slots_t0 -1.0
 x65_v5_t0 window_x65 1.0
 x65_v5_t0 bottleneck_x65 0.7023226498360593
 x66_v5_t0 obj 0.3284047101545856
 x66_v5_t0 one_v5 1.0
 x66_v5_t0 teammax_t0 1.0
 x66_v5_t0 teammin_t0 -1.0
 x66_v5_t0 slots_t0 -1.0
 x66_v5_t0 window_x66 1.0
 x66_v5_t0 bottleneck_x66 0.7037960936837212
 x67_v5_t0 obj 0.0343066177579089
 x67_v5_t0 one_v5 1.0
 x67_v5_t0 teammax_t0 1.0
 x67_v5_t0 teammin_t0 -1.0
 x67_v5_t0 slots_t0 -1.0
 x67_v5_t0 window_x67 1.0
 x67_v5_t0 bottleneck_x67 0.6457861150600623
 x68_v6_t0 obj 0.03198795119459741
 x68_v6_t0 one_v6 1.0
 x68_v6_t0 teammax_t0 1.0
 x68_v6_t0 teammin_t0 -1.0
 x68_v6_t0 slots_t0 -1.0
 x68_v6_t0 window_x68 1.0
 x68_v6_t0 bottleneck_x68 0.38266841942417706
 x69_v6_t0 obj 0.031298402247503784
 x69_v6_t0 one_v6 1.0
 x69_v6_t0 teammax_t0 1.0
 x69_v6_t0 teammin_t0 -1.0
 x69_v6_t0 slots_t0 -1.0
 x69_v6_t0 window_x69 1.0
 x69_v6_t0 bottleneck_x69 0.3720811011893221
 x70_v6_t0 obj 0.032186725958173575
 x70_v6_t0 one_v6 1.0
 x70_v6_t0 teammax_t0 1.0
 x70_v6_t0 teammin_t0 -1.0
 x70_v6_t0 slots_t0 -1.0
 x70_v6_t0 window_x70 1.0
 x70_v6_t0 bottleneck_x70 0.3819038452817759
 x71_v6_t0 obj 0.0330442612515242
 x71_v6_t0 one_v6 1.0
 x71_v6_t0 teammax_t0 1.0
 x71_v6_t0 teammin_t0 -1.0
 x71_v6_t0 slots_t0 -1.0
 x71_v6_t0 window_x71 1.0
 x71_v6_t0 bottleneck_x71 0.3796549424295506
 x72_v6_t0 obj 0.031955476429210414
 x72_v6_t0 one_v6 1.0
 x72_v6_t0 teammax_t0 1.0
 x72_v6_t0 teammin_t0 -1.0
 x72_v6_t0 slots_t0 -1.0
 x72_v6_t0 window_x72 1.0
 x72_v6_t0 bottleneck_x72 0.38281087763064725
 x73_v6_t0 obj 0.03337056274894009
 x73_v6_t0 one_v6 1.0
 x73_v6_t0 teammax_t0 1.0
 x73_v6_t0 teammin_t0 -1.0
 x73_v6_t0 slots_t0 -1.0
 x73_v6_t0 window_x73 1.0
 x73_v6_t0 bottleneck_x73 0.3790344724281672
 x74_v6_t0 obj 0.03212802949019962
 x74_v6_t0 one_v6 1.0
 x74_v6_t0 teammax_t0 1.0
 x74_v6_t0 teammin_t0 -1.0
 x74_v6_t0 slots_t0 -1.0
 x74_v6_t0 window_x74 1.0
 x74_v6_t0 bottleneck_x74 0.38211322394990394
 x75_v6_t0 obj 0.07083759845996176
 x75_v6_t0 one_v6 1.0
 x75_v6_t0 teammax_t0 1.0
 x75_v6_t0 teammin_t0 -1.0
 x75_v6_t0 slots_t0 -1.0
 x75_v6_t0 window_x75 1.0
 x75_v6_t0 bottleneck_x75 0.4982015859849014
 x76_v6_t0 obj 0.06902327275827894
 x76_v6_t0 one_v6 1.0
 x76_v6_t0 teammax_t0 1.0
 x76_v6_t0 teammin_t0 -1.0
 x76_v6_t0 slots_t0 -1.0
 x76_v6_t0 window_x76 1.0
 x76_v6_t0 bottleneck_x76 0.49839709103873037
 x77_v6_t0 obj 0.0676830759871933
 x77_v6_t0 one_v6 1.0
 x77_v6_t0 teammax_t0 1.0
 x77_v6_t0 teammin_t0 -1.0
 x77_v6_t0 slots_t0 -1.0
 x77_v6_t0 window_x77 1.0
 x77_v6_t0 bottleneck_x77 0.4985399973010156
 x78_v6_t0 obj 0.02928437690082208
 x78_v6_t0 one_v6 1.0
 x78_v6_t0 teammax_t0 1.0
 x78_v6_t0 teammin_t0 -1.0
 x78_v6_t0 slots_t0 -1.0
 x78_v6_t0 window_x78 1.0
 x78_v6_t0 bottleneck_x78 0.3868250755836507
 x79_v7_t0 obj 0.04155160851574093
 x79_v7_t0 one_v7 1.0
 x79_v7_t0 teammax_t0 1.0
 x79_v7_t0 teammin_t0 -1.0
 x79_v7_t0 slots_t0 -1.0
 x79_v7_t0 window_x79 1.0
 x79_v7_t0 bottleneck_x79 0.2946789590663819
 x80_v7_t0 obj 0.04155160851574093
 x80_v7_t0 one_v7 1.0
 x80_v7_t0 teammax_t0 1.0
 x80_v7_t0 teammin_t0 -1.0
 x80_v7_t0 slots_t0 -1.0
 x80_v7_t0 window_x80 1.0
 x80_v7_t0 bottleneck_x80 0.2946789590663819
 x81_v7_t0 obj 0.04155160851574093
 x81_v7_t0 one_v7 1.0
 x81_v7_t0 teammax_t0 1.0
 x81_v7_t0 teammin_t0 -1.0
 x81_v7_t0 slots_t0 -1.0
 x81_v7_t0 window_x81 1.0
 x81_v7_t0 bottleneck_x81 0.2946789590663819
 x82_v7_t0 obj 0.04155160851574093
 x82_v7_t0 one_v7 1.0
 x82_v7_t0 teammax_t0 1.0
 x82_v7_t0 teammin_t0 -1.0
 x82_v7_t0 slots_t0 -1.0
 x82_v7_t0 window_x82 1.0
 x82_v7_t0 bottleneck_x82 0.2946789590663819
 x83_v7_t0 obj 0.04155160851574093
 x83_v7_t0 one_v7 1.0
 x83_v7_t0 teammax_t0 1.0
 x83_v7_t0 teammin_t0 -1.0
 x83_v7_t0 slots_t0 -1.0
 x83_v7_t0 window_x83 1.0
 x83_v7_t0 bottleneck_x83 0.2946789590663819
 x84_v7_t0 obj 0.04155160851574093
 x84_v7_t0 one_v7 1.0
 x84_v7_t0 teammax_t0 1.0
 x84_v7_t0 teammin_t0 -1.0
 x84_v7_t0 slots_t0 -1.0
 x84_v7_t0 window_x84 1.0
 x84_v7_t0 bottleneck_x84 0.2946789590663819
 x85_v7_t0 obj 0.04155160851574093
 x85_v7_t0 one_v7 1.0
 x85_v7_t0 teammax_t0 1.0
 x85_v7_t0 teammin_t0 -1.0
 x85_v7_t0 slots_t0 -1.0
 x85_v7_t0 window_x85 1.0
 x85_v7_t0 bottleneck_x85 0.2946789590663819
 x86_v7_t0 obj 0.04155160851574093
 x86_v7_t0 one_v7 1.0
 x86_v7_t0 teammax_t0 1.0
 x86_v7_t0 teammin_t0 -1.0
 x86_v7_t0 slots_t0 -1.0
 x86_v7_t0 window_x86 1.0
 x86_v7_t0 bottleneck_x86 0.2946789590663819
 x87_v7_t0 obj 0.01362286057286664
 x87_v7_t0 one_v7 1.0
 x87_v7_t0 teammax_t0 1.0
 x87_v7_t0 teammin_t0 -1.0
 x87_v7_t0 slots_t0 -1.0
 x87_v7_t0 window_x87 1.0
 x87_v7_t0 bottleneck_x87 0.36875570321986706
 x88_v7_t0 obj 0.04155160851574093
 x88_v7_t0 one_v7 1.0
 x88_v7_t0 teammax_t0 1.0
 x88_v7_t0 teammin_t0 -1.0
 x88_v7_t0 slots_t0 -1.0
 x88_v7_t0 window_x88 1.0
 x88_v7_t0 bottleneck_x88 0.2946789590663819
 x89_v7_t0 obj 0.04155160851574093
 x89_v7_t0 one_v7 1.0
 x89_v7_t0 teammax_t0 1.0
 x89_v7_t0 teammin_t0 -1.0
 x89_v7_t0 slots_t0 -1.0
 x89_v7_t0 window_x89 1.0
 x89_v7_t0 bottleneck_x89 0.2946789590663819
 x90_v0_t1 obj 0.050151010432498505
 x90_v0_t1 one_v0 1.0
 x90_v0_t1 teammax_t1 1.0
 x90_v0_t1 teammin_t1 -1.0
 x90_v0_t1 slots_t1 -1.0
 x90_v0_t1 window_x90 1.0
 x90_v0_t1 bottleneck_x90 0.4310293012719261
 x91_v0_t1 obj 0.03741643348176452
 x91_v0_t1 one_v0 1.0
 x91_v0_t1 teammax_t1 1.0
 x91_v0_t1 teammin_t1 -1.0
 x91_v0_t1 slots_t1 -1.0
 x91_v0_t1 window_x91 1.0
 x91_v0_t1 bottleneck_x91 0.3805637301456318
 x92_v0_t1 obj 0.02662511042734099
 x92_v0_t1 one_v0 1.0
 x92_v0_t1 teammax_t1 1.0
 x92_v0_t1 teammin_t1 -1.0
 x92_v0_t1 slots_t1 -1.0
 x92_v0_t1 window_x92 1.0
 x92_v0_t1 bottleneck_x92 0.4337383255201813
 x93_v0_t1 obj 0.048821892167183155
 x93_v0_t1 one_v0 1.0
 x93_v0_t1 teammax_t1 1.0
 x93_v0_t1 teammin_t1 -1.0
 x93_v0_t1 slots_t1 -1.0
 x93_v0_t1 window_x93 1.0
 x93_v0_t1 bottleneck_x93 0.43118527253047656
 x94_v0_t1 obj 0.05085254562788708
 x94_v0_t1 one_v0 1.0
 x94_v0_t1 teammax_t1 1.0
 x94_v0_t1 teammin_t1 -1.0
 x94_v0_t1 slots_t1 -1.0
 x94_v0_t1 window_x94 1.0
 x94_v0_t1 bottleneck_x94 0.4309341826920371
 x95_v0_t1 obj 0.013341614555005292
 x95_v0_t1 one_v0 1.0
 x95_v0_t1 teammax_t1 1.0
 x95_v0_t1 teammin_t1 -1.0
 x95_v0_t1 slots_t1 -1.0
 x95_v0_t1 window_x95 1.0
 x95_v0_t1 bottleneck_x95 0.4715606452964352
 x96_v0_t1 obj 0.01266029006195182
 x96_v0_t1 one_v0 1.0
 x96_v0_t1 teammax_t1 1.0
 x96_v0_t1 teammin_t1 -1.0
 x96_v0_t1 slots_t1 -1.0
 x96_v0_t1 window_x96 1.0
 x96_v0_t1 bottleneck_x96 0.47337083934597823
 x97_v0_t1 obj 0.00719649689594205
 x97_v0_t1 one_v0 1.0
 x97_v0_t1 teammax_t1 1.0
 x97_v0_t1 teammin_t1 -1.0
 x97_v0_t1 slots_t1 -1.0
 x97_v0_t1 window_x97 1.0
 x97_v0_t1 bottleneck_x97 0.5452254052845343
 x98_v0_t1 obj 0.012331855740587167
 x98_v0_t1 one_v0 1.0
 x98_v0_t1 teammax_t1 1.0
 x98_v0_t1 teammin_t1 -1.0
 x98_v0_t1 slots_t1 -1.0
 x98_v0_t1 window_x98 1.0
 x98_v0_t1 bottleneck_x98 0.4742025653759624
 x99_v0_t1 obj 0.048295990702513635
 x99_v0_t1 one_v0 1.0
 x99_v0_t1 teammax_t1 1.0
 x99_v0_t1 teammin_t1 -1.0
 x99_v0_t1 slots_t1 -1.0
 x99_v0_t1 window_x99 1.0
 x99_v0_t1 bottleneck_x99 0.431271994378522
 x100_v0_t1 obj 0.051402295812790884
 x100_v0_t1 one_v0 1.0
 x100_v0_t1 teammax_t1 1.0
 x100_v0_t1 teammin_t1 -1.0
 x100_v0_t1 slots_t1 -1.0
 x100_v0_t1 window_x100 1.0
 x100_v0_t1 bottleneck_x100 0.4309111361686422
 x101_v1_t1 obj 0.20475034920271956
 x101_v1_t1 one_v1 1.0
 x101_v1_t1 teammax_t1 1.0
 x101_v1_t1 teammin_t1 -1.0
 x101_v1_t1 slots_t1 -1.0
 x101_v1_t1 window_x101 1.0
 x101_v1_t1 bottleneck_x101 0.30666085410606664
 x102_v1_t1 obj 0.25816853004586665
 x102_v1_t1 one_v1 1.0
 x102_v1_t1 teammax_t1 1.0
 x102_v1_t1 teammin_t1 -1.0
 x102_v1_t1 slots_t1 -1.0
 x102_v1_t1 window_x102 1.0
 x102_v1_t1 bottleneck_x102 0.30633529908494483
 x103_v1_t1 obj 0.07924477338157726
 x103_v1_t1 one_v1 1.0
 x103_v1_t1 teammax_t1 1.0
 x103_v1_t1 teammin_t1 -1.0
 x103_v1_t1 slots_t1 -1.0
 x103_v1_t1 window_x103 1.0
 x103_v1_t1 bottleneck_x103 0.3092426540934719
 x104_v1_t1 obj 0.22791205625884697
 x104_v1_t1 one_v1 1.0
 x104_v1_t1 teammax_t1 1.0
 x104_v1_t1 teammin_t1 -1.0
 x104_v1_t1 slots_t1 -1.0
 x104_v1_t1 window_x104 1.0
 x104_v1_t1 bottleneck_x104 0.30650032810728
 x105_v1_t1 obj 0.23016358387672234
 x105_v1_t1 one_v1 1.0
 x105_v1_t1 teammax_t1 1.0
 x105_v1_t1 teammin_t1 -1.0
 x105_v1_t1 slots_t1 -1.0
 x105_v1_t1 window_x105 1.0
 x105_v1_t1 bottleneck_x105 0.30648650164122765
 x106_v1_t1 obj 0.18724831450576254
 x106_v1_t1 one_v1 1.0
 x106_v1_t1 teammax_t1 1.0
 x106_v1_t1 teammin_t1 -1.0
 x106_v1_t1 slots_t1 -1.0
 x106_v1_t1 window_x106 1.0
 x106_v1_t1 bottleneck_x106 0.3068110998614429
 x107_v1_t1 obj 0.011178142209853994
 x107_v1_t1 one_v1 1.0
 x107_v1_t1 teammax_t1 1.0
 x107_v1_t1 teammin_t1 -1.0
 x107_v1_t1 slots_t1 -1.0
 x107_v1_t1 window_x107 1.0
 x107_v1_t1 bottleneck_x107 0.34736852845168176
 x108_v1_t1 obj 0.20972559481909034
 x108_v1_t1 one_v1 1.0
 x108_v1_t1 teammax_t1 1.0
 x108_v1_t1 teammin_t1 -1.0
 x108_v1_t1 slots_t1 -1.0
 x108_v1_t1 window_x108 1.0
 x108_v1_t1 bottleneck_x108 0.30662328338908623
 x109_v1_t1 obj 0.17559112809761454
 x109_v1_t1 one_v1 1.0
 x109_v1_t1 teammax_t1 1.0
 x109_v1_t1 teammin_t1 -1.0
 x109_v1_t1 slots_t1 -1.0
 x109_v1_t1 window_x109 1.0
 x109_v1_t1 bottleneck_x109 0.3069269083972306
 x110_v1_t1 obj 0.1364016708199915
 x110_v1_t1 one_v1 1.0
 x110_v1_t1 teammax_t1 1.0
 x110_v1_t1 teammin_t1 -1.0
 x110_v1_t1 slots_t1 -1.0
 x110_v1_t1 window_x110 1.0
 x110_v1_t1 bottleneck_x110 0.30746532580989133
 x111_v2_t1 obj 0.0639822425613811
 x111_v2_t1 one_v2 1.0
 x111_v2_t1 teammax_t1 1.0
 x111_v2_t1 teammin_t1 -1.0
 x111_v2_t1 slots_t1 -1.0
 x111_v2_t1 window_x111 1.0
 x111_v2_t1 bottleneck_x111 0.4779021293078315
 x112_v2_t1 obj 0.0639822425613811
 x112_v2_t1 one_v2 1.0
 x112_v2_t1 teammax_t1 1.0
 x112_v2_t1 teammin_t1 -1.0
 x112_v2_t1 slots_t1 -1.0
 x112_v2_t1 window_x112 1.0
 x112_v2_t1 bottleneck_x112 0.4779021293078315
 x113_v2_t1 obj 0.0639822425613811
 x113_v2_t1 one_v2 1.0
 x113_v2_t1 teammax_t1 1.0
 x113_v2_t1 teammin_t1 -1.0
 x113_v2_t1 slots_t1 -1.0
 x113_v2_t1 window_x113 1.0
 x113_v2_t1 bottleneck_x113 0.4779021293078315
 x114_v2_t1 obj 0.0639822425613811
 x114_v2_t1 one_v2 1.0
 x114_v2_t1 teammax_t1 1.0
 x114_v2_t1 teammin_t1 -1.0
 x114_v2_t1 slots_t1 -1.0
 x114_v2_t1 window_x114 1.0
 x114_v2_t1 bottleneck_x114 0.4779021293078315
 x115_v2_t1 obj 0.0639822425613811
 x115_v2_t1 one_v2 1.0
 x115_v2_t1 teammax_t1 1.0
 x115_v2_t1 teammin_t1 -1.0
 x115_v2_t1 slots_t1 -1.0
 x115_v2_t1 window_x115 1.0
 x115_v2_t1 bottleneck_x115 0.4779021293078315
 x116_v2_t1 obj 0.0639822425613811
 x116_v2_t1 one_v2 1.0
 x116_v2_t1 teammax_t1 1.0
 x116_v2_t1 teammin_t1 -1.0
 x116_v2_t1 slots_t1 -1.0
 x116_v2_t1 window_x116 1.0
 x116_v2_t1 bottleneck_x116 0.4779021293078315
 x117_v2_t1 obj 0.0639822425613811
 x117_v2_t1 one_v2 1.0
 x117_v2_t1 teammax_t1 1.0
 x117_v2_t1 teammin_t1 -1.0
 x117_v2_t1 slots_t1 -1.0
 x117_v2_t1 window_x117 1.0
 x117_v2_t1 bottleneck_x117 0.4779021293078315
 x118_v2_t1 obj 0.0639822425613811
 x118_v2_t1 one_v2 1.0
 x118_v2_t1 teammax_t1 1.0
 x118_v2_t1 teammin_t1 -1.0
 x118_v2_t1 slots_t1 -1.0
 x118_v2_t1 window_x118 1.0
 x118_v2_t1 bottleneck_x118 0.4779021293078315
 x119_v2_t1 obj 0.0639822425613811
 x119_v2_t1 one_v2 1.0
 x119_v2_t1 teammax_t1 1.0
 x119_v2_t1 teammin_t1 -1.0
 x119_v2_t1 slots_t1 -1.0
 x119_v2_t1 window_x119 1.0
 x119_v2_t1 bottleneck_x119 0.4779021293078315
 x120_v2_t1 obj 0.0639822425613811
 x120_v2_t1 one_v2 1.0
 x120_v2_t1 teammax_t1 1.0
 x120_v2_t1 teammin_t1 -1.0
 x120_v2_t1 slots_t1 -1.0
 x120_v2_t1 window_x120 1.0
 x120_v2_t1 bottleneck_x120 0.4779021293078315
 x121_v2_t1 obj 0.0639822425613811
 x121_v2_t1 one_v2 1.0
 x121_v2_t1 teammax_t1 1.0
 x121_v2_t1 teammin_t1 -1.0
 x121_v2_t1 slots_t1 -1.0
 x121_v2_t1 window_x121 1.0
 x121_v2_t1 bottleneck_x121 0.4779021293078315
 x122_v3_t1 obj 0.28510213868042983
 x122_v3_t1 one_v3 1.0
 x122_v3_t1 teammax_t1 1.0
 x122_v3_t1 teammin_t1 -1.0
 x122_v3_t1 slots_t1 -1.0
 x122_v3_t1 window_x122 1.0
 x122_v3_t1 bottleneck_x122 0.44137349811720983
 x123_v3_t1 obj 0.28510213868042983
 x123_v3_t1 one_v3 1.0
 x123_v3_t1 teammax_t1 1.0
 x123_v3_t1 teammin_t1 -1.0
 x123_v3_t1 slots_t1 -1.0
 x123_v3_t1 window_x123 1.0
 x123_v3_t1 bottleneck_x123 0.44137349811720983
 x124_v3_t1 obj 0.28510213868042983
 x124_v3_t1 one_v3 1.0
 x124_v3_t1 teammax_t1 1.0
 x124_v3_t1 teammin_t1 -1.0
 x124_v3_t1 slots_t1 -1.0
 x124_v3_t1 window_x124 1.0
 x124_v3_t1 bottleneck_x124 0.44137349811720983
 x125_v3_t1 obj 0.28510213868042983
 x125_v3_t1 one_v3 1.0
 x125_v3_t1 teammax_t1 1.0
 x125_v3_t1 teammin_t1 -1.0
 x125_v3_t1 slots_t1 -1.0
 x125_v3_t1 window_x125 1.0
 x125_v3_t1 bottleneck_x125 0.44137349811720983
 x126_v3_t1 obj 0.28510213868042983
 x126_v3_t1 one_v3 1.0
 x126_v3_t1 teammax_t1 1.0
 x126_v3_t1 teammin_t1 -1.0
 x126_v3_t1 slots_t1 -1.0
 x126_v3_t1 window_x126 1.0
 x126_v3_t1 bottleneck_x126 0.44137349811720983
 x127_v3_t1 obj 0.28510213868042983
 x127_v3_t1 one_v3 1.0
 x127_v3_t1 teammax_t1 1.0
 x127_v3_t1 teammin_t1 -1.0
 x127_v3_t1 slots_t1 -1.0
 x127_v3_t1 window_x127 1.0
 x127_v3_t1 bottleneck_x127 0.44137349811720983
 x128_v3_t1 obj 0.28510213868042983
 x128_v3_t1 one_v3 1.0
 x128_v3_t1 teammax_t1 1.0
 x128_v3_t1 teammin_t1 -1.0
 x128_v3_t1 slots_t1 -1.0
 x128_v3_t1 window_x128 1.0
 x128_v3_t1 bottleneck_x128 0.44137349811720983
 x129_v3_t1 obj 0.28510213868042983
 x129_v3_t1 one_v3 1.0
 x129_v3_t1 teammax_t1 1.0
 x129_v3_t1 teammin_t1 -1.0
 x129_v3_t1 slots_t1 -1.0
 x129_v3_t1 window_x129 1.0
 x129_v3_t1 bottleneck_x129 0.44137349811720983
 x130_v3_t1 obj 0.28510213868042983
 x130_v3_t1 one_v3 1.0
 x130_v3_t1 teammax_t1 1.0
 x130_v3_t1 teammin_t1 -1.0
 x130_v3_t1 slots_t1 -1.0
 x130_v3_t1 window_x130 1.0
 x130_v3_t1 bottleneck_x130 0.44137349811720983
 x131_v4_t1 obj 0.14314538023384724
 x131_v4_t1 one_v4 1.0
 x131_v4_t1 teammax_t1 1.0
 x131_v4_t1 teammin_t1 -1.0
 x131_v4_t1 slots_t1 -1.0
 x131_v4_t1 window_x131 1.0
 x131_v4_t1 bottleneck_x131 0.6605166987849088
 x132_v4_t1 obj 0.14314538023384724
 x132_v4_t1 one_v4 1.0
 x132_v4_t1 teammax_t1 1.0
 x132_v4_t1 teammin_t1 -1.0
 x132_v4_t1 slots_t1 -1.0
 x132_v4_t1 window_x132 1.0
 x132_v4_t1 bottleneck_x132 0.6605166987849088
 x133_v4_t1 obj 0.14314538023384724
 x133_v4_t1 one_v4 1.0
 x133_v4_t1 teammax_t1 1.0
 x133_v4_t1 teammin_t1 -1.0
 x133_v4_t1 slots_t1 -1.0
 x133_v4_t1 window_x133 1.0
 x133_v4_t1 bottleneck_x133 0.6605166987849088
 x134_v4_t1 obj 0.14314538023384724
 x134_v4_t1 one_v4 1.0
 x134_v4_t1 teammax_t1 1.0
 x134_v4_t1 teammin_t1 -1.0
 x134_v4_t1 slots_t1 -1.0
 x134_v4_t1 window_x134 1.0
 x134_v4_t1 bottleneck_x134 0.6605166987849088
 x135_v4_t1 obj 0.14314538023384724
 x135_v4_t1 one_v4 1.0
 x135_v4_t1 teammax_t1 1.0
 x135_v4_t1 teammin_t1 -1.0
 x135_v4_t1 slots_t1 -1.0
 x135_v4_t1 window_x135 1.0
 x135_v4_t1 bottleneck_x135 0.6605166987849088
 x136_v4_t1 obj 0.14314538023384724
 x136_v4_t1 one_v4 1.0
 x136_v4_t1 teammax_t1 1.0
 x136_v4_t1 teammin_t1 -1.0
 x136_v4_t1 slots_t1 -1.0
 x136_v4_t1 window_x136 1.0
 x136_v4_t1 bottleneck_x136 0.6605166987849088
 x137_v4_t1 obj 0.14314538023384724
 x137_v4_t1 one_v4 1.0
 x137_v4_t1 teammax_t1 1.0
 x137_v4_t1 teammin_t1 -1.0
 x137_v4_t1 slots_t1 -1.0
 x137_v4_t1 window_x137 1.0
 x137_v4_t1 bottleneck_x137 0.6605166987849088
 x138_v4_t1 obj 0.14314538023384724
 x138_v4_t1 one_v4 1.0
 x138_v4_t1 teammax_t1 1.0
 x138_v4_t1 teammin_t1 -1.0
 x138_v4_t1 slots_t1 -1.0
 x138_v4_t1 window_x138 1.0
 x138_v4_t1 bottleneck_x138 0.6605166987849088
 x139_v4_t1 obj 0.14314538023384724
 x139_v4_t1 one_v4 1.0
 x139_v4_t1 teammax_t1 1.0
 x139_v4_t1 teammin_t1 -1.0
 x139_v4_t1 slots_t1 -1.0
 x139_v4_t1 window_x139 1.0
 x139_v4_t1 bottleneck_x139 0.6605166987849088
 x140_v4_t1 obj 0.14314538023384724
 x140_v4_t1 one_v4 1.0
 x140_v4_t1 teammax_t1 1.0
 x140_v4_t1 teammin_t1 -1.0
 x140_v4_t1 slots_t1 -1.0
 x140_v4_t1 window_x140 1.0
 x140_v4_t1 bottleneck_x140 0.6605166987849088
 x141_v4_t1 obj 0.14314538023384724
 x141_v4_t1 one_v4 1.0
 x141_v4_t1 teammax_t1 1.0
 x141_v4_t1 teammin_t1 -1.0
 x141_v4_t1 slots_t1 -1.0
 x141_v4_t1 window_x141 1.0
 x141_v4_t1 bottleneck_x141 0.6605166987849088
 x142_v4_t1 obj 0.14314538023384724
 x142_v4_t1 one_v4 1.0
 x142_v4_t1 teammax_t1 1.0
 x142_v4_t1 teammin_t1 -1.0
 x142_v4_t1 slots_t1 -1.0
 x142_v4_t1 window_x142 1.0
 x142_v4_t1 bottleneck_x142 0.6605166987849088
 x143_v4_t1 obj 0.14314538023384724
 x143_v4_t1 one_v4 1.0
 x143_v4_t1 teammax_t1 1.0
 x143_v4_t1 teammin_t1 -1.0
 x143_v4_t1 slots_t1 -1.0
 x143_v4_t1 window_x143 1.0
 x143_v4_t1 bottleneck_x143 0.6605166987849088
 x144_v5_t1 obj 0.27427508981603704
 x144_v5_t1 one_v5 1.0
 x144_v5_t1 teammax_t1 1.0
 x144_v5_t1 teammin_t1 -1.0
 x144_v5_t1 slots_t1 -1.0
 x144_v5_t1 window_x144 1.0
 x144_v5_t1 bottleneck_x144 0.62678674303815
 x145_v5_t1 obj 0.13362416030092739
 x145_v5_t1 one_v5 1.0
 x145_v5_t1 teammax_t1 1.0
 x145_v5_t1 teammin_t1 -1.0
 x145_v5_t1 slots_t1 -1.0
 x145_v5_t1 window_x145 1.0
 x145_v5_t1 bottleneck_x145 0.587094743751896
 x146_v5_t1 obj 0.07588403877134287
 x146_v5_t1 one_v5 1.0
 x146_v5_t1 teammax_t1 1.0
 x146_v5_t1 teammin_t1 -1.0
 x146_v5_t1 slots_t1 -1.0
 x146_v5_t1 window_x146 1.0
 x146_v5_t1 bottleneck_x146 0.7262674652599473
 x147_v5_t1 obj 0.03630036686995195
 x147_v5_t1 one_v5 1.0
 x147_v5_t1 teammax_t1 1.0
 x147_v5_t1 teammin_t1 -1.0
 x147_v5_t1 slots_t1 -1.0
 x147_v5_t1 window_x147 1.0
 x147_v5_t1 bottleneck_x147 0.7122512272562213
 x148_v5_t1 obj 0.03659614475654284
 x148_v5_t1 one_v5 1.0
 x148_v5_t1 teammax_t1 1.0
 x148_v5_t1 teammin_t1 -1.0
 x148_v5_t1 slots_t1 -1.0
 x148_v5_t1 window_x148 1.0
 x148_v5_t1 bottleneck_x148 0.7121270652106683
 x149_v5_t1 obj 0.03655857097326743
 x149_v5_t1 one_v5 1.0
 x149_v5_t1 teammax_t1 1.0
 x149_v5_t1 teammin_t1 -1.0
 x149_v5_t1 slots_t1 -1.0
 x149_v5_t1 window_x149 1.0
 x149_v5_t1 bottleneck_x149 0.7121779647642861
 x150_v5_t1 obj 0.03675150724022298
 x150_v5_t1 one_v5 1.0
 x150_v5_t1 teammax_t1 1.0
 x150_v5_t1 teammin_t1 -1.0
 x150_v5_t1 slots_t1 -1.0
 x150_v5_t1 window_x150 1.0
 x150_v5_t1 bottleneck_x150 0.7121094777569311
 x151_v5_t1 obj 0.03661473459414879
 x151_v5_t1 one_v5 1.0
 x151_v5_t1 teammax_t1 1.0
 x151_v5_t1 teammin_t1 -1.0
 x151_v5_t1 slots_t1 -1.0
 x151_v5_t1 window_x151 1.0
 x151_v5_t1 bottleneck_x151 0.7122077430098469
 x152_v5_t1 obj 0.04007972799358689
 x152_v5_t1 one_v5 1.0
 x152_v5_t1 teammax_t1 1.0
 x152_v5_t1 teammin_t1 -1.0
 x152_v5_t1 slots_t1 -1.0
 x152_v5_t1 window_x152 1.0
 x152_v5_t1 bottleneck_x152 0.7109330507092263
 x153_v5_t1 obj 0.037952776743663076
 x153_v5_t1 one_v5 1.0
 x153_v5_t1 teammax_t1 1.0
 x153_v5_t1 teammin_t1 -1.0
 x153_v5_t1 slots_t1 -1.0
 x153_v5_t1 window_x153 1.0
 x153_v5_t1 bottleneck_x153 0.7119408770611586
 x154_v5_t1 obj 0.03344958318144751
 x154_v5_t1 one_v5 1.0
 x154_v5_t1 teammax_t1 1.0
 x154_v5_t1 teammin_t1 -1.0
 x154_v5_t1 slots_t1 -1.0
 x154_v5_t1 window_x154 1.0
 x154_v5_t1 bottleneck_x154 0.7145052116314042
 x155_v5_t1 obj 0.2757679525204801
 x155_v5_t1 one_v5 1.0
 x155_v5_t1 teammax_t1 1.0
 x155_v5_t1 teammin_t1 -1.0
 x155_v5_t1 slots_t1 -1.0
 x155_v5_t1 window_x155 1.0
 x155_v5_t1 bottleneck_x155 0.6260998598803491
 x156_v5_t1 obj 0.2930671531652193
 x156_v5_t1 one_v5 1.0
 x156_v5_t1 teammax_t1 1.0
 x156_v5_t1 teammin_t1 -1.0
 x156_v5_t1 slots_t1 -1.0
 x156_v5_t1 window_x156 1.0
 x156_v5_t1 bottleneck_x156 0.6330516350182328
 x157_v5_t1 obj 0.2962008015507416
 x157_v5_t1 one_v5 1.0
 x157_v5_t1 teammax_t1 1.0
 x157_v5_t1 teammin_t1 -1.0
 x157_v5_t1 slots_t1 -1.0
 x157_v5_t1 window_x157 1.0
 x157_v5_t1 bottleneck_x157 0.633385664360524
 x158_v5_t1 obj 0.2920468943736018
 x158_v5_t1 one_v5 1.0
 x158_v5_t1 teammax_t1 1.0
 x158_v5_t1 teammin_t1 -1.0
 x158_v5_t1 slots_t1 -1.0
 x158_v5_t1 window_x158 1.0
 x158_v5_t1 bottleneck_x158 0.632927328199017
 x159_v6_t1 obj 0.033313086635407226
 x159_v6_t1 one_v6 1.0
 x159_v6_t1 teammax_t1 1.0
 x159_v6_t1 teammin_t1 -1.0
 x159_v6_t1 slots_t1 -1.0
 x159_v6_t1 window_x159 1.0
 x159_v6_t1 bottleneck_x159 0.3561609023126191
 x160_v6_t1 obj 0.033313086635407226
 x160_v6_t1 one_v6 1.0
 x160_v6_t1 teammax_t1 1.0
 x160_v6_t1 teammin_t1 -1.0
 x160_v6_t1 slots_t1 -1.0
 x160_v6_t1 window_x160 1.0
 x160_v6_t1 bottleneck_x160 0.3561609023126191
 x161_v6_t1 obj 0.033313086635407226
 x161_v6_t1 one_v6 1.0
 x161_v6_t1 teammax_t1 1.0
 x161_v6_t1 teammin_t1 -1.0
 x161_v6_t1 slots_t1 -1.0
 x161_v6_t1 window_x161 1.0
 x161_v6_t1 bottleneck_x161 0.3561609023126191
 x162_v6_t1 obj 0.033313086635407226
 x162_v6_t1 one_v6 1.0
 x162_v6_t1 teammax_t1 1.0
 x162_v6_t1 teammin_t1 -1.0
 x162_v6_t1 slots_t1 -1.0
 x162_v6_t1 window_x162 1.0
 x162_v6_t1 bottleneck_x162 0.3561609023126191
 x163_v6_t1 obj 0.033313086635407226
 x163_v6_t1 one_v6 1.0
 x163_v6_t1 teammax_t1 1.0
 x163_v6_t1 teammin_t1 -1.0
 x163_v6_t1 slots_t1 -1.0
 x163_v6_t1 window_x163 1.0
 x163_v6_t1 bottleneck_x163 0.3561609023126191
 x164_v6_t1 obj 0.033313086635407226
 x164_v6_t1 one_v6 1.0
 x164_v6_t1 teammax_t1 1.0
 x164_v6_t1 teammin_t1 -1.0
 x164_v6_t1 slots_t1 -1.0
 x164_v6_t1 window_x164 1.0
 x164_v6_t1 bottleneck_x164 0.3561609023126191
 x165_v6_t1 obj 0.033313086635407226
 x165_v6_t1 one_v6 1.0
 x165_v6_t1 teammax_t1 1.0
 x165_v6_t1 teammin_t1 -1.0
 x165_v6_t1 slots_t1 -1.0
 x165_v6_t1 window_x165 1.0
 x165_v6_t1 bottleneck_x165 0.3561609023126191
 x166_v6_t1 obj 0.033313086635407226
 x166_v6_t1 one_v6 1.0
 x166_v6_t1 teammax_t1 1.0
 x166_v6_t1 teammin_t1 -1.0
 x166_v6_t1 slots_t1 -1.0
 x166_v6_t1 window_x166 1.0
 x166_v6_t1 bottleneck_x166 0.3561609023126191
 x167_v6_t1 obj 0.033313086635407226
 x167_v6_t1 one_v6 1.0
 x167_v6_t1 teammax_t1 1.0
 x167_v6_t1 teammin_t1 -1.0
 x167_v6_t1 slots_t1 -1.0
 x167_v6_t1 window_x167 1.0
 x167_v6_t1 bottleneck_x167 0.3561609023126191
 x168_v6_t1 obj 0.033313086635407226
 x168_v6_t1 one_v6 1.0
 x168_v6_t1 teammax_t1 1.0
 x168_v6_t1 teammin_t1 -1.0
 x168_v6_t1 slots_t1 -1.0
 x168_v6_t1 window_x168 1.0
 x168_v6_t1 bottleneck_x168 0.3561609023126191
 x169_v6_t1 obj 0.033313086635407226
 x169_v6_t1 one_v6 1.0
 x169_v6_t1 teammax_t1 1.0
 x169_v6_t1 teammin_t1 -1.0
 x169_v6_t1 slots_t1 -1.0
 x169_v6_t1 window_x169 1.0
 x169_v6_t1 bottleneck_x169 0.3561609023126191
 x170_v7_t1 obj 0.12087459808412233
 x170_v7_t1 one_v7 1.0
 x170_v7_t1 teammax_t1 1.0
 x170_v7_t1 teammin_t1 -1.0
 x170_v7_t1 slots_t1 -1.0
 x170_v7_t1 window_x170 1.0
 x170_v7_t1 bottleneck_x170 0.271463234102535
 x171_v7_t1 obj 0.13831874163449326
 x171_v7_t1 one_v7 1.0
 x171_v7_t1 teammax_t1 1.0
 x171_v7_t1 teammin_t1 -1.0
 x171_v7_t1 slots_t1 -1.0
 x171_v7_t1 window_x171 1.0
 x171_v7_t1 bottleneck_x171 0.27071161963034107
 x172_v7_t1 obj 0.23193475875514746
 x172_v7_t1 one_v7 1.0
 x172_v7_t1 teammax_t1 1.0
 x172_v7_t1 teammin_t1 -1.0
 x172_v7_t1 slots_t1 -1.0
 x172_v7_t1 window_x172 1.0
 x172_v7_t1 bottleneck_x172 0.2686148364437423
 x173_v7_t1 obj 0.12167132322147345
 x173_v7_t1 one_v7 1.0
 x173_v7_t1 teammax_t1 1.0
 x173_v7_t1 teammin_t1 -1.0
 x173_v7_t1 slots_t1 -1.0
 x173_v7_t1 window_x173 1.0
 x173_v7_t1 bottleneck_x173 0.2714241976484751
 x174_v7_t1 obj 0.11672964037747022
 x174_v7_t1 one_v7 1.0
 x174_v7_t1 teammax_t1 1.0
 x174_v7_t1 teammin_t1 -1.0
 x174_v7_t1 slots_t1 -1.0
 x174_v7_t1 window_x174 1.0
 x174_v7_t1 bottleneck_x174 0.27167611045971535
 x175_v7_t1 obj 0.13994203992081725
 x175_v7_t1 one_v7 1.0
 x175_v7_t1 teammax_t1 1.0
 x175_v7_t1 teammin_t1 -1.0
 x175_v7_t1 slots_t1 -1.0
 x175_v7_t1 window_x175 1.0
 x175_v7_t1 bottleneck_x175 0.2706530319823074
 x176_v7_t1 obj 0.15122889623186933
 x176_v7_t1 one_v7 1.0
 x176_v7_t1 teammax_t1 1.0
 x176_v7_t1 teammin_t1 -1.0
 x176_v7_t1 slots_t1 -1.0
 x176_v7_t1 window_x176 1.0
 x176_v7_t1 bottleneck_x176 0.27027181581973164
 x177_v7_t1 obj 0.011716548965807629
 x177_v7_t1 one_v7 1.0
 x177_v7_t1 teammax_t1 1.0
 x177_v7_t1 teammin_t1 -1.0
 x177_v7_t1 slots_t1 -1.0
 x177_v7_t1 window_x177 1.0
 x177_v7_t1 bottleneck_x177 0.32118327698518156
 x178_v7_t1 obj 0.0875396091179436
 x178_v7_t1 one_v7 1.0
 x178_v7_t1 teammax_t1 1.0
 x178_v7_t1 teammin_t1 -1.0
 x178_v7_t1 slots_t1 -1.0
 x178_v7_t1 window_x178 1.0
 x178_v7_t1 bottleneck_x178 0.27381051544394985
 x179_v0_t2 obj 0.2661082496538404
 x179_v0_t2 one_v0 1.0
 x179_v0_t2 teammax_t2 1.0
 x179_v0_t2 teammin_t2 -1.0
 x179_v0_t2 slots_t2 -1.0
 x179_v0_t2 window_x179 1.0
 x179_v0_t2 bottleneck_x179 0.30866329676366727
 x180_v0_t2 obj 0.02877329462584882
 x180_v0_t2 one_v0 1.0
 x180_v0_t2 teammax_t2 1.0
 x180_v0_t2 teammin_t2 -1.0
 x180_v0_t2 slots_t2 -1.0
 x180_v0_t2 window_x180 1.0
 x180_v0_t2 bottleneck_x180 0.30670631609960586
 x181_v0_t2 obj 0.22343645834983675
 x181_v0_t2 one_v0 1.0
 x181_v0_t2 teammax_t2 1.0
 x181_v0_t2 teammin_t2 -1.0
 x181_v0_t2 slots_t2 -1.0
 x181_v0_t2 window_x181 1.0
 x181_v0_t2 bottleneck_x181 0.30471846679414244
 x182_v0_t2 obj 0.2779431817977712
 x182_v0_t2 one_v0 1.0
 x182_v0_t2 teammax_t2 1.0
 x182_v0_t2 teammin_t2 -1.0
 x182_v0_t2 slots_t2 -1.0
 x182_v0_t2 window_x182 1.0
 x182_v0_t2 bottleneck_x182 0.3045368589426408
 x183_v0_t2 obj 0.34400918295704236
 x183_v0_t2 one_v0 1.0
 x183_v0_t2 teammax_t2 1.0
 x183_v0_t2 teammin_t2 -1.0
 x183_v0_t2 slots_t2 -1.0
 x183_v0_t2 window_x183 1.0
 x183_v0_t2 bottleneck_x183 0.3043789130657325
 x184_v0_t2 obj 0.27617823184673695
 x184_v0_t2 one_v0 1.0
 x184_v0_t2 teammax_t2 1.0
 x184_v0_t2 teammin_t2 -1.0
 x184_v0_t2 slots_t2 -1.0
 x184_v0_t2 window_x184 1.0
 x184_v0_t2 bottleneck_x184 0.3044852220921085
 x185_v0_t2 obj 0.35167706108701535
 x185_v0_t2 one_v0 1.0
 x185_v0_t2 teammax_t2 1.0
 x185_v0_t2 teammin_t2 -1.0
 x185_v0_t2 slots_t2 -1.0
 x185_v0_t2 window_x185 1.0
 x185_v0_t2 bottleneck_x185 0.30814300259387867
 x186_v0_t2 obj 0.3003358799627093
 x186_v0_t2 one_v0 1.0
 x186_v0_t2 teammax_t2 1.0
 x186_v0_t2 teammin_t2 -1.0
 x186_v0_t2 slots_t2 -1.0
 x186_v0_t2 window_x186 1.0
 x186_v0_t2 bottleneck_x186 0.3084585204062805
 x187_v0_t2 obj 0.0034679312126230026
 x187_v0_t2 one_v0 1.0
 x187_v0_t2 teammax_t2 1.0
 x187_v0_t2 teammin_t2 -1.0
 x187_v0_t2 slots_t2 -1.0
 x187_v0_t2 window_x187 1.0
 x187_v0_t2 bottleneck_x187 0.3269494909423425
 x188_v0_t2 obj 0.184737945075053
 x188_v0_t2 one_v0 1.0
 x188_v0_t2 teammax_t2 1.0
 x188_v0_t2 teammin_t2 -1.0
 x188_v0_t2 slots_t2 -1.0
 x188_v0_t2 window_x188 1.0
 x188_v0_t2 bottleneck_x188 0.30948179240618945
 x189_v0_t2 obj 0.14394037439200638
 x189_v0_t2 one_v0 1.0
 x189_v0_t2 teammax_t2 1.0
 x189_v0_t2 teammin_t2 -1.0
 x189_v0_t2 slots_t2 -1.0
 x189_v0_t2 window_x189 1.0
 x189_v0_t2 bottleneck_x189 0.31006148165571606
 x190_v0_t2 obj 0.2792119559724472
 x190_v0_t2 one_v0 1.0
 x190_v0_t2 teammax_t2 1.0
 x190_v0_t2 teammin_t2 -1.0
 x190_v0_t2 slots_t2 -1.0
 x190_v0_t2 window_x190 1.0
 x190_v0_t2 bottleneck_x190 0.30457761178437226
 x191_v1_t2 obj 0.05950797528002878
 x191_v1_t2 one_v1 1.0
 x191_v1_t2 teammax_t2 1.0
 x191_v1_t2 teammin_t2 -1.0
 x191_v1_t2 slots_t2 -1.0
 x191_v1_t2 window_x191 1.0
 x191_v1_t2 bottleneck_x191 0.4907029011516054
 x192_v1_t2 obj 0.05950797528002878
 x192_v1_t2 one_v1 1.0
 x192_v1_t2 teammax_t2 1.0
 x192_v1_t2 teammin_t2 -1.0
 x192_v1_t2 slots_t2 -1.0
 x192_v1_t2 window_x192 1.0
 x192_v1_t2 bottleneck_x192 0.4907029011516054
 x193_v1_t2 obj 0.05950797528002878
 x193_v1_t2 one_v1 1.0
 x193_v1_t2 teammax_t2 1.0
 x193_v1_t2 teammin_t2 -1.0
 x193_v1_t2 slots_t2 -1.0
 x193_v1_t2 window_x193 1.0
 x193_v1_t2 bottleneck_x193 0.4907029011516054
 x194_v1_t2 obj 0.05950797528002878
 x194_v1_t2 one_v1 1.0
 x194_v1_t2 teammax_t2 1.0
 x194_v1_t2 teammin_t2 -1.0
 x194_v1_t2 slots_t2 -1.0
 x194_v1_t2 window_x194 1.0
 x194_v1_t2 bottleneck_x194 0.4907029011516054
 x195_v1_t2 obj 0.05950797528002878
 x195_v1_t2 one_v1 1.0
 x195_v1_t2 teammax_t2 1.0
 x195_v1_t2 teammin_t2 -1.0
 x195_v1_t2 slots_t2 -1.0
 x195_v1_t2 window_x195 1.0
 x195_v1_t2 bottleneck_x195 0.4907029011516054
 x196_v1_t2 obj 0.008772587014391695
 x196_v1_t2 one_v1 1.0
 x196_v1_t2 teammax_t2 1.0
 x196_v1_t2 teammin_t2 -1.0
 x196_v1_t2 slots_t2 -1.0
 x196_v1_t2 window_x196 1.0
 x196_v1_t2 bottleneck_x196 0.5799281632419594
 x197_v1_t2 obj 0.05950797528002878
 x197_v1_t2 one_v1 1.0
 x197_v1_t2 teammax_t2 1.0
 x197_v1_t2 teammin_t2 -1.0
 x197_v1_t2 slots_t2 -1.0
 x197_v1_t2 window_x197 1.0
 x197_v1_t2 bottleneck_x197 0.4907029011516054
 x198_v1_t2 obj 0.05950797528002878
 x198_v1_t2 one_v1 1.0
 x198_v1_t2 teammax_t2 1.0
 x198_v1_t2 teammin_t2 -1.0
 x198_v1_t2 slots_t2 -1.0
 x198_v1_t2 window_x198 1.0
 x198_v1_t2 bottleneck_x198 0.4907029011516054
 x199_v1_t2 obj 0.05950797528002878
 x199_v1_t2 one_v1 1.0
 x199_v1_t2 teammax_t2 1.0
 x199_v1_t2 teammin_t2 -1.0
 x199_v1_t2 slots_t2 -1.0
 x199_v1_t2 window_x199 1.0
 x199_v1_t2 bottleneck_x199 0.4907029011516054
 x200_v1_t2 obj 0.05950797528002878
 x200_v1_t2 one_v1 1.0
 x200_v1_t2 teammax_t2 1.0
 x200_v1_t2 teammin_t2 -1.0
 x200_v1_t2 slots_t2 -1.0
 x200_v1_t2 window_x200 1.0
 x200_v1_t2 bottleneck_x200 0.4907029011516054
 x201_v2_t2 obj 0.019224926028702818
 x201_v2_t2 one_v2 1.0
 x201_v2_t2 teammax_t2 1.0
 x201_v2_t2 teammin_t2 -1.0
 x201_v2_t2 slots_t2 -1.0
 x201_v2_t2 window_x201 1.0
 x201_v2_t2 bottleneck_x201 0.460576734177965
 x202_v2_t2 obj 0.019224926028702818
 x202_v2_t2 one_v2 1.0
 x202_v2_t2 teammax_t2 1.0
 x202_v2_t2 teammin_t2 -1.0
 x202_v2_t2 slots_t2 -1.0
 x202_v2_t2 window_x202 1.0
 x202_v2_t2 bottleneck_x202 0.460576734177965
 x203_v2_t2 obj 0.019224926028702818
 x203_v2_t2 one_v2 1.0
 x203_v2_t2 teammax_t2 1.0
 x203_v2_t2 teammin_t2 -1.0
 x203_v2_t2 slots_t2 -1.0
 x203_v2_t2 window_x203 1.0
 x203_v2_t2 bottleneck_x203 0.460576734177965
 x204_v2_t2 obj 0.019224926028702818
 x204_v2_t2 one_v2 1.0
 x204_v2_t2 teammax_t2 1.0
 x204_v2_t2 teammin_t2 -1.0
 x204_v2_t2 slots_t2 -1.0
 x204_v2_t2 window_x204 1.0
 x204_v2_t2 bottleneck_x204 0.460576734177965
 x205_v2_t2 obj 0.019224926028702818
 x205_v2_t2 one_v2 1.0
 x205_v2_t2 teammax_t2 1.0
 x205_v2_t2 teammin_t2 -1.0
 x205_v2_t2 slots_t2 -1.0
 x205_v2_t2 window_x205 1.0
 x205_v2_t2 bottleneck_x205 0.460576734177965
 x206_v2_t2 obj 0.019224926028702818
 x206_v2_t2 one_v2 1.0
 x206_v2_t2 teammax_t2 1.0
 x206_v2_t2 teammin_t2 -1.0
 x206_v2_t2 slots_t2 -1.0
 x206_v2_t2 window_x206 1.0
 x206_v2_t2 bottleneck_x206 0.460576734177965
 x207_v2_t2 obj 0.019224926028702818
 x207_v2_t2 one_v2 1.0
 x207_v2_t2 teammax_t2 1.0
 x207_v2_t2 teammin_t2 -1.0
 x207_v2_t2 slots_t2 -1.0
 x207_v2_t2 window_x207 1.0
 x207_v2_t2 bottleneck_x207 0.460576734177965
 x208_v2_t2 obj 0.019224926028702818
 x208_v2_t2 one_v2 1.0
 x208_v2_t2 teammax_t2 1.0
 x208_v2_t2 teammin_t2 -1.0
 x208_v2_t2 slots_t2 -1.0
 x208_v2_t2 window_x208 1.0
 x208_v2_t2 bottleneck_x208 0.460576734177965
 x209_v2_t2 obj 0.019224926028702818
 x209_v2_t2 one_v2 1.0
 x209_v2_t2 teammax_t2 1.0
 x209_v2_t2 teammin_t2 -1.0
 x209_v2_t2 slots_t2 -1.0
 x209_v2_t2 window_x209 1.0
 x209_v2_t2 bottleneck_x209 0.460576734177965
 x210_v2_t2 obj 0.019224926028702818
 x210_v2_t2 one_v2 1.0
 x210_v2_t2 teammax_t2 1.0
 x210_v2_t2 teammin_t2 -1.0
 x210_v2_t2 slots_t2 -1.0
 x210_v2_t2 window_x210 1.0
 x210_v2_t2 bottleneck_x210 0.460576734177965
 x211_v2_t2 obj 0.019224926028702818
 x211_v2_t2 one_v2 1.0
 x211_v2_t2 teammax_t2 1.0
 x211_v2_t2 teammin_t2 -1.0
 x211_v2_t2 slots_t2 -1.0
 x211_v2_t2 window_x211 1.0
 x211_v2_t2 bottleneck_x211 0.460576734177965
 x212_v3_t2 obj 0.9877552997648948
 x212_v3_t2 one_v3 1.0
 x212_v3_t2 teammax_t2 1.0
 x212_v3_t2 teammin_t2 -1.0
 x212_v3_t2 slots_t2 -1.0
 x212_v3_t2 window_x212 1.0
 x212_v3_t2 bottleneck_x212 0.6364100147427186
 x213_v3_t2 obj 0.6722089292611167
 x213_v3_t2 one_v3 1.0
 x213_v3_t2 teammax_t2 1.0
 x213_v3_t2 teammin_t2 -1.0
 x213_v3_t2 slots_t2 -1.0
 x213_v3_t2 window_x213 1.0
 x213_v3_t2 bottleneck_x213 0.6230199942109753
 x214_v3_t2 obj 0.9955564421805038
 x214_v3_t2 one_v3 1.0
 x214_v3_t2 teammax_t2 1.0
 x214_v3_t2 teammin_t2 -1.0
 x214_v3_t2 slots_t2 -1.0
 x214_v3_t2 window_x214 1.0
 x214_v3_t2 bottleneck_x214 0.6363291063033776
 x215_v3_t2 obj 0.9963206121720071
 x215_v3_t2 one_v3 1.0
 x215_v3_t2 teammax_t2 1.0
 x215_v3_t2 teammin_t2 -1.0
 x215_v3_t2 slots_t2 -1.0
 x215_v3_t2 window_x215 1.0
 x215_v3_t2 bottleneck_x215 0.6363310873849088
 x216_v3_t2 obj 0.9734695511010842
 x216_v3_t2 one_v3 1.0
 x216_v3_t2 teammax_t2 1.0
 x216_v3_t2 teammin_t2 -1.0
 x216_v3_t2 slots_t2 -1.0
 x216_v3_t2 window_x216 1.0
 x216_v3_t2 bottleneck_x216 0.6365344445075716
 x217_v3_t2 obj 0.9716858466449387
 x217_v3_t2 one_v3 1.0
 x217_v3_t2 teammax_t2 1.0
 x217_v3_t2 teammin_t2 -1.0
 x217_v3_t2 slots_t2 -1.0
 x217_v3_t2 window_x217 1.0
 x217_v3_t2 bottleneck_x217 0.6365562185483374
 x218_v3_t2 obj 0.979759252673363
 x218_v3_t2 one_v3 1.0
 x218_v3_t2 teammax_t2 1.0
 x218_v3_t2 teammin_t2 -1.0
 x218_v3_t2 slots_t2 -1.0
 x218_v3_t2 window_x218 1.0
 x218_v3_t2 bottleneck_x218 0.6364943738719862
 x219_v3_t2 obj 0.7026334665247916
 x219_v3_t2 one_v3 1.0
 x219_v3_t2 teammax_t2 1.0
 x219_v3_t2 teammin_t2 -1.0
 x219_v3_t2 slots_t2 -1.0
 x219_v3_t2 window_x219 1.0
 x219_v3_t2 bottleneck_x219 0.6390154702366667
 x220_v3_t2 obj 0.8635968126105933
 x220_v3_t2 one_v3 1.0
 x220_v3_t2 teammax_t2 1.0
 x220_v3_t2 teammin_t2 -1.0
 x220_v3_t2 slots_t2 -1.0
 x220_v3_t2 window_x220 1.0
 x220_v3_t2 bottleneck_x220 0.637869923355005
 x221_v3_t2 obj 0.9985556269578449
 x221_v3_t2 one_v3 1.0
 x221_v3_t2 teammax_t2 1.0
 x221_v3_t2 teammin_t2 -1.0
 x221_v3_t2 slots_t2 -1.0
 x221_v3_t2 window_x221 1.0
 x221_v3_t2 bottleneck_x221 0.6366214641244874
 x222_v3_t2 obj 1.0
 x222_v3_t2 one_v3 1.0
 x222_v3_t2 teammax_t2 1.0
 x222_v3_t2 teammin_t2 -1.0
 x222_v3_t2 slots_t2 -1.0
 x222_v3_t2 window_x222 1.0
 x222_v3_t2 bottleneck_x222 0.6366201278863634
 x223_v3_t2 obj 0.019307642928743943
 x223_v3_t2 one_v3 1.0
 x223_v3_t2 teammax_t2 1.0
 x223_v3_t2 teammin_t2 -1.0
 x223_v3_t2 slots_t2 -1.0
 x223_v3_t2 window_x223 1.0
 x223_v3_t2 bottleneck_x223 0.6713184253144147
 x224_v3_t2 obj 0.8567824977240894
 x224_v3_t2 one_v3 1.0
 x224_v3_t2 teammax_t2 1.0
 x224_v3_t2 teammin_t2 -1.0
 x224_v3_t2 slots_t2 -1.0
 x224_v3_t2 window_x224 1.0
 x224_v3_t2 bottleneck_x224 0.6379708291252574
 x225_v3_t2 obj 0.9868645695264757
 x225_v3_t2 one_v3 1.0
 x225_v3_t2 teammax_t2 1.0
 x225_v3_t2 teammin_t2 -1.0
 x225_v3_t2 slots_t2 -1.0
 x225_v3_t2 window_x225 1.0
 x225_v3_t2 bottleneck_x225 0.636396661078404
 x226_v4_t2 obj 0.011677661836413656
 x226_v4_t2 one_v4 1.0
 x226_v4_t2 teammax_t2 1.0
 x226_v4_t2 teammin_t2 -1.0
 x226_v4_t2 slots_t2 -1.0
 x226_v4_t2 window_x226 1.0
 x226_v4_t2 bottleneck_x226 0.8088372424583116
 x227_v4_t2 obj 0.011435731303693943
 x227_v4_t2 one_v4 1.0
 x227_v4_t2 teammax_t2 1.0
 x227_v4_t2 teammin_t2 -1.0
 x227_v4_t2 slots_t2 -1.0
 x227_v4_t2 window_x227 1.0
 x227_v4_t2 bottleneck_x227 0.8019615938001052
 x228_v4_t2 obj 0.012035269572844665
 x228_v4_t2 one_v4 1.0
 x228_v4_t2 teammax_t2 1.0
 x228_v4_t2 teammin_t2 -1.0
 x228_v4_t2 slots_t2 -1.0
 x228_v4_t2 window_x228 1.0
 x228_v4_t2 bottleneck_x228 0.8066467733926603
 x229_v4_t2 obj 0.011731139587828199
 x229_v4_t2 one_v4 1.0
 x229_v4_t2 teammax_t2 1.0
 x229_v4_t2 teammin_t2 -1.0
 x229_v4_t2 slots_t2 -1.0
 x229_v4_t2 window_x229 1.0
 x229_v4_t2 bottleneck_x229 0.8084281581036538
 x230_v4_t2 obj 0.01172705025381251
 x230_v4_t2 one_v4 1.0
 x230_v4_t2 teammax_t2 1.0
 x230_v4_t2 teammin_t2 -1.0
 x230_v4_t2 slots_t2 -1.0
 x230_v4_t2 window_x230 1.0
 x230_v4_t2 bottleneck_x230 0.8084723665919472
 x231_v4_t2 obj 0.011706648667178708
 x231_v4_t2 one_v4 1.0
 x231_v4_t2 teammax_t2 1.0
 x231_v4_t2 teammin_t2 -1.0
 x231_v4_t2 slots_t2 -1.0
 x231_v4_t2 window_x231 1.0
 x231_v4_t2 bottleneck_x231 0.8086166912531768
 x232_v4_t2 obj 0.011974758490826028
 x232_v4_t2 one_v4 1.0
 x232_v4_t2 teammax_t2 1.0
 x232_v4_t2 teammin_t2 -1.0
 x232_v4_t2 slots_t2 -1.0
 x232_v4_t2 window_x232 1.0
 x232_v4_t2 bottleneck_x232 0.8071135718903205
 x233_v4_t2 obj 0.011926550191559712
 x233_v4_t2 one_v4 1.0
 x233_v4_t2 teammax_t2 1.0
 x233_v4_t2 teammin_t2 -1.0
 x233_v4_t2 slots_t2 -1.0
 x233_v4_t2 window_x233 1.0
 x233_v4_t2 bottleneck_x233 0.8073978298461083
 x234_v4_t2 obj 0.011966445082109934
 x234_v4_t2 one_v4 1.0
 x234_v4_t2 teammax_t2 1.0
 x234_v4_t2 teammin_t2 -1.0
 x234_v4_t2 slots_t2 -1.0
 x234_v4_t2 window_x234 1.0
 x234_v4_t2 bottleneck_x234 0.8071982296403349
 x235_v5_t2 obj 0.04200102058268964
 x235_v5_t2 one_v5 1.0
 x235_v5_t2 teammax_t2 1.0
 x235_v5_t2 teammin_t2 -1.0
 x235_v5_t2 slots_t2 -1.0
 x235_v5_t2 window_x235 1.0
 x235_v5_t2 bottleneck_x235 0.46633039179066965
 x236_v5_t2 obj 0.04200102058268964
 x236_v5_t2 one_v5 1.0
 x236_v5_t2 teammax_t2 1.0
 x236_v5_t2 teammin_t2 -1.0
 x236_v5_t2 slots_t2 -1.0
 x236_v5_t2 window_x236 1.0
 x236_v5_t2 bottleneck_x236 0.46633039179066965
 x237_v5_t2 obj 0.04200102058268964
 x237_v5_t2 one_v5 1.0
 x237_v5_t2 teammax_t2 1.0
 x237_v5_t2 teammin_t2 -1.0
 x237_v5_t2 slots_t2 -1.0
 x237_v5_t2 window_x237 1.0
 x237_v5_t2 bottleneck_x237 0.46633039179066965
 x238_v5_t2 obj 0.04200102058268964
 x238_v5_t2 one_v5 1.0
 x238_v5_t2 teammax_t2 1.0
 x238_v5_t2 teammin_t2 -1.0
 x238_v5_t2 slots_t2 -1.0
 x238_v5_t2 window_x238 1.0
 x238_v5_t2 bottleneck_x238 0.46633039179066965
 x239_v5_t2 obj 0.04200102058268964
 x239_v5_t2 one_v5 1.0
 x239_v5_t2 teammax_t2 1.0
 x239_v5_t2 teammin_t2 -1.0
 x239_v5_t2 slots_t2 -1.0
 x239_v5_t2 window_x239 1.0
 x239_v5_t2 bottleneck_x239 0.46633039179066965
 x240_v5_t2 obj 0.04200102058268964
 x240_v5_t2 one_v5 1.0
 x240_v5_t2 teammax_t2 1.0
 x240_v5_t2 teammin_t2 -1.0
 x240_v5_t2 slots_t2 -1.0
 x240_v5_t2 window_x240 1.0
 x240_v5_t2 bottleneck_x240 0.46633039179066965
 x241_v5_t2 obj 0.04200102058268964
 x241_v5_t2 one_v5 1.0
 x241_v5_t2 teammax_t2 1.0
 x241_v5_t2 teammin_t2 -1.0
 x241_v5_t2 slots_t2 -1.0
 x241_v5_t2 window_x241 1.0
 x241_v5_t2 bottleneck_x241 0.46633039179066965
 x242_v5_t2 obj 0.04200102058268964
 x242_v5_t2 one_v5 1.0
 x242_v5_t2 teammax_t2 1.0
 x242_v5_t2 teammin_t2 -1.0
 x242_v5_t2 slots_t2 -1.0
 x242_v5_t2 window_x242 1.0
 x242_v5_t2 bottleneck_x242 0.46633039179066965
 x243_v5_t2 obj 0.04200102058268964
 x243_v5_t2 one_v5 1.0
 x243_v5_t2 teammax_t2 1.0
 x243_v5_t2 teammin_t2 -1.0
 x243_v5_t2 slots_t2 -1.0
 x243_v5_t2 window_x243 1.0
 x243_v5_t2 bottleneck_x243 0.46633039179066965
 x244_v5_t2 obj 0.04200102058268964
 x244_v5_t2 one_v5 1.0
 x244_v5_t2 teammax_t2 1.0
 x244_v5_t2 teammin_t2 -1.0
 x244_v5_t2 slots_t2 -1.0
 x244_v5_t2 window_x244 1.0
 x244_v5_t2 bottleneck_x244 0.46633039179066965
 x245_v5_t2 obj 0.04200102058268964
 x245_v5_t2 one_v5 1.0
 x245_v5_t2 teammax_t2 1.0
 x245_v5_t2 teammin_t2 -1.0
 x245_v5_t2 slots_t2 -1.0
 x245_v5_t2 window_x245 1.0
 x245_v5_t2 bottleneck_x245 0.46633039179066965
 x246_v5_t2 obj 0.04200102058268964
 x246_v5_t2 one_v5 1.0
 x246_v5_t2 teammax_t2 1.0
 x246_v5_t2 teammin_t2 -1.0
 x246_v5_t2 slots_t2 -1.0
 x246_v5_t2 window_x246 1.0
 x246_v5_t2 bottleneck_x246 0.46633039179066965
 x247_v6_t2 obj 0.002716993602563516
 x247_v6_t2 one_v6 1.0
 x247_v6_t2 teammax_t2 1.0
 x247_v6_t2 teammin_t2 -1.0
 x247_v6_t2 slots_t2 -1.0
 x247_v6_t2 window_x247 1.0
 x247_v6_t2 bottleneck_x247 0.40382489214273654
 x248_v6_t2 obj 0.002716993602563516
 x248_v6_t2 one_v6 1.0
 x248_v6_t2 teammax_t2 1.0
 x248_v6_t2 teammin_t2 -1.0
 x248_v6_t2 slots_t2 -1.0
 x248_v6_t2 window_x248 1.0
 x248_v6_t2 bottleneck_x248 0.40382489214273654
 x249_v6_t2 obj 0.002716993602563516
 x249_v6_t2 one_v6 1.0
 x249_v6_t2 teammax_t2 1.0
 x249_v6_t2 teammin_t2 -1.0
 x249_v6_t2 slots_t2 -1.0
 x249_v6_t2 window_x249 1.0
 x249_v6_t2 bottleneck_x249 0.40382489214273654
 x250_v6_t2 obj 0.002716993602563516
 x250_v6_t2 one_v6 1.0
 x250_v6_t2 teammax_t2 1.0
 x250_v6_t2 teammin_t2 -1.0
 x250_v6_t2 slots_t2 -1.0
 x250_v6_t2 window_x250 1.0
 x250_v6_t2 bottleneck_x250 0.40382489214273654
 x251_v6_t2 obj 0.002716993602563516
 x251_v6_t2 one_v6 1.0
 x251_v6_t2 teammax_t2 1.0
 x251_v6_t2 teammin_t2 -1.0
 x251_v6_t2 slots_t2 -1.0
 x251_v6_t2 window_x251 1.0
 x251_v6_t2 bottleneck_x251 0.40382489214273654
 x252_v6_t2 obj 0.002716993602563516
 x252_v6_t2 one_v6 1.0
 x252_v6_t2 teammax_t2 1.0
 x252_v6_t2 teammin_t2 -1.0
 x252_v6_t2 slots_t2 -1.0
 x252_v6_t2 window_x252 1.0
 x252_v6_t2 bottleneck_x252 0.40382489214273654
 x253_v6_t2 obj 0.002716993602563516
 x253_v6_t2 one_v6 1.0
 x253_v6_t2 teammax_t2 1.0
 x253_v6_t2 teammin_t2 -1.0
 x253_v6_t2 slots_t2 -1.0
 x253_v6_t2 window_x253 1.0
 x253_v6_t2 bottleneck_x253 0.40382489214273654
 x254_v6_t2 obj 0.002716993602563516
 x254_v6_t2 one_v6 1.0
 x254_v6_t2 teammax_t2 1.0
 x254_v6_t2 teammin_t2 -1.0
 x254_v6_t2 slots_t2 -1.0
 x254_v6_t2 window_x254 1.0
 x254_v6_t2 bottleneck_x254 0.40382489214273654
 x255_v7_t2 obj 0.011689108026744712
 x255_v7_t2 one_v7 1.0
 x255_v7_t2 teammax_t2 1.0
 x255_v7_t2 teammin_t2 -1.0
 x255_v7_t2 slots_t2 -1.0
 x255_v7_t2 window_x255 1.0
 x255_v7_t2 bottleneck_x255 0.44812149832198983
 x256_v7_t2 obj 0.011689108026744712
 x256_v7_t2 one_v7 1.0
 x256_v7_t2 teammax_t2 1.0
 x256_v7_t2 teammin_t2 -1.0
 x256_v7_t2 slots_t2 -1.0
 x256_v7_t2 window_x256 1.0
 x256_v7_t2 bottleneck_x256 0.44812149832198983
 x257_v7_t2 obj 0.011689108026744712
 x257_v7_t2 one_v7 1.0
 x257_v7_t2 teammax_t2 1.0
 x257_v7_t2 teammin_t2 -1.0
 x257_v7_t2 slots_t2 -1.0
 x257_v7_t2 window_x257 1.0
 x257_v7_t2 bottleneck_x257 0.44812149832198983
 x258_v7_t2 obj 0.011689108026744712
 x258_v7_t2 one_v7 1.0
 x258_v7_t2 teammax_t2 1.0
 x258_v7_t2 teammin_t2 -1.0
 x258_v7_t2 slots_t2 -1.0
 x258_v7_t2 window_x258 1.0
 x258_v7_t2 bottleneck_x258 0.44812149832198983
 x259_v7_t2 obj 0.011689108026744712
 x259_v7_t2 one_v7 1.0
 x259_v7_t2 teammax_t2 1.0
 x259_v7_t2 teammin_t2 -1.0
 x259_v7_t2 slots_t2 -1.0
 x259_v7_t2 window_x259 1.0
 x259_v7_t2 bottleneck_x259 0.44812149832198983
 x260_v7_t2 obj 0.011689108026744712
 x260_v7_t2 one_v7 1.0
 x260_v7_t2 teammax_t2 1.0
 x260_v7_t2 teammin_t2 -1.0
 x260_v7_t2 slots_t2 -1.0
 x260_v7_t2 window_x260 1.0
 x260_v7_t2 bottleneck_x260 0.44812149832198983
 x261_v7_t2 obj 0.011689108026744712
 x261_v7_t2 one_v7 1.0
 x261_v7_t2 teammax_t2 1.0
 x261_v7_t2 teammin_t2 -1.0
 x261_v7_t2 slots_t2 -1.0
 x261_v7_t2 window_x261 1.0
 x261_v7_t2 bottleneck_x261 0.44812149832198983
 x262_v7_t2 obj 0.011689108026744712
 x262_v7_t2 one_v7 1.0
 x262_v7_t2 teammax_t2 1.0
 x262_v7_t2 teammin_t2 -1.0
 x262_v7_t2 slots_t2 -1.0
 x262_v7_t2 window_x262 1.0
 x262_v7_t2 bottleneck_x262 0.44812149832198983
 x263_v7_t2 obj 0.006225141049819563
 x263_v7_t2 one_v7 1.0
 x263_v7_t2 teammax_t2 1.0
 x263_v7_t2 teammin_t2 -1.0
 x263_v7_t2 slots_t2 -1.0
 x263_v7_t2 window_x263 1.0
 x263_v7_t2 bottleneck_x263 0.5606152820727135
 x264_v7_t2 obj 0.011689108026744712
 x264_v7_t2 one_v7 1.0
 x264_v7_t2 teammax_t2 1.0
 x264_v7_t2 teammin_t2 -1.0
 x264_v7_t2 slots_t2 -1.0
 x264_v7_t2 window_x264 1.0
 x264_v7_t2 bottleneck_x264 0.44812149832198983
 x265_v7_t2 obj 0.011689108026744712
 x265_v7_t2 one_v7 1.0
 x265_v7_t2 teammax_t2 1.0
 x265_v7_t2 teammin_t2 -1.0
 x265_v7_t2 slots_t2 -1.0
 x265_v7_t2 window_x265 1.0
 x265_v7_t2 bottleneck_x265 0.44812149832198983
 x266_v7_t2 obj 0.011689108026744712
 x266_v7_t2 one_v7 1.0
 x266_v7_t2 teammax_t2 1.0
 x266_v7_t2 teammin_t2 -1.0
 x266_v7_t2 slots_t2 -1.0
 x266_v7_t2 window_x266 1.0
 x266_v7_t2 bottleneck_x266 0.44812149832198983
 x267_v7_t2 obj 0.011689108026744712
 x267_v7_t2 one_v7 1.0
 x267_v7_t2 teammax_t2 1.0
 x267_v7_t2 teammin_t2 -1.0
 x267_v7_t2 slots_t2 -1.0
 x267_v7_t2 window_x267 1.0
 x267_v7_t2 bottleneck_x267 0.44812149832198983
 x268_v0_t3 obj 0.2806453731969393
 x268_v0_t3 one_v0 1.0
 x268_v0_t3 teammax_t3 1.0
 x268_v0_t3 teammin_t3 -1.0
 x268_v0_t3 slots_t3 -1.0
 x268_v0_t3 window_x268 1.0
 x268_v0_t3 bottleneck_x268 0.22151411570451587
 x269_v0_t3 obj 0.35139687224924443
 x269_v0_t3 one_v0 1.0
 x269_v0_t3 teammax_t3 1.0
 x269_v0_t3 teammin_t3 -1.0
 x269_v0_t3 slots_t3 -1.0
 x269_v0_t3 window_x269 1.0
 x269_v0_t3 bottleneck_x269 0.22145349410174112
 x270_v0_t3 obj 0.3712551148345179
 x270_v0_t3 one_v0 1.0
 x270_v0_t3 teammax_t3 1.0
 x270_v0_t3 teammin_t3 -1.0
 x270_v0_t3 slots_t3 -1.0
 x270_v0_t3 window_x270 1.0
 x270_v0_t3 bottleneck_x270 0.22144550440459754
 x271_v0_t3 obj 0.37290133039682516
 x271_v0_t3 one_v0 1.0
 x271_v0_t3 teammax_t3 1.0
 x271_v0_t3 teammin_t3 -1.0
 x271_v0_t3 slots_t3 -1.0
 x271_v0_t3 window_x271 1.0
 x271_v0_t3 bottleneck_x271 0.22144506393309393
 x272_v0_t3 obj 0.37347005412489986
 x272_v0_t3 one_v0 1.0
 x272_v0_t3 teammax_t3 1.0
 x272_v0_t3 teammin_t3 -1.0
 x272_v0_t3 slots_t3 -1.0
 x272_v0_t3 window_x272 1.0
 x272_v0_t3 bottleneck_x272 0.22144491904393937
 x273_v0_t3 obj 0.37494267284203686
 x273_v0_t3 one_v0 1.0
 x273_v0_t3 teammax_t3 1.0
 x273_v0_t3 teammin_t3 -1.0
 x273_v0_t3 slots_t3 -1.0
 x273_v0_t3 window_x273 1.0
 x273_v0_t3 bottleneck_x273 0.2214445610940141
 x274_v0_t3 obj 0.08087639960798376
 x274_v0_t3 one_v0 1.0
 x274_v0_t3 teammax_t3 1.0
 x274_v0_t3 teammin_t3 -1.0
 x274_v0_t3 slots_t3 -1.0
 x274_v0_t3 window_x274 1.0
 x274_v0_t3 bottleneck_x274 0.2345873471295494
 x275_v0_t3 obj 0.28309157927680834
 x275_v0_t3 one_v0 1.0
 x275_v0_t3 teammax_t3 1.0
 x275_v0_t3 teammin_t3 -1.0
 x275_v0_t3 slots_t3 -1.0
 x275_v0_t3 window_x275 1.0
 x275_v0_t3 bottleneck_x275 0.23214194578926867
 x276_v0_t3 obj 0.003698593676332807
 x276_v0_t3 one_v0 1.0
 x276_v0_t3 teammax_t3 1.0
 x276_v0_t3 teammin_t3 -1.0
 x276_v0_t3 slots_t3 -1.0
 x276_v0_t3 window_x276 1.0
 x276_v0_t3 bottleneck_x276 0.25126613491180216
 x277_v0_t3 obj 0.06810544918888357
 x277_v0_t3 one_v0 1.0
 x277_v0_t3 teammax_t3 1.0
 x277_v0_t3 teammin_t3 -1.0
 x277_v0_t3 slots_t3 -1.0
 x277_v0_t3 window_x277 1.0
 x277_v0_t3 bottleneck_x277 0.23625865132498833
 x278_v0_t3 obj 0.28010908032401094
 x278_v0_t3 one_v0 1.0
 x278_v0_t3 teammax_t3 1.0
 x278_v0_t3 teammin_t3 -1.0
 x278_v0_t3 slots_t3 -1.0
 x278_v0_t3 window_x278 1.0
 x278_v0_t3 bottleneck_x278 0.23292263009171452
 x279_v0_t3 obj 0.36897907278967984
 x279_v0_t3 one_v0 1.0
 x279_v0_t3 teammax_t3 1.0
 x279_v0_t3 teammin_t3 -1.0
 x279_v0_t3 slots_t3 -1.0
 x279_v0_t3 window_x279 1.0
 x279_v0_t3 bottleneck_x279 0.2214461659241939
 x280_v1_t3 obj 0.014447930419210381
 x280_v1_t3 one_v1 1.0
 x280_v1_t3 teammax_t3 1.0
 x280_v1_t3 teammin_t3 -1.0
 x280_v1_t3 slots_t3 -1.0
 x280_v1_t3 window_x280 1.0
 x280_v1_t3 bottleneck_x280 0.44784767722320246
 x281_v1_t3 obj 0.06639448180898481
 x281_v1_t3 one_v1 1.0
 x281_v1_t3 teammax_t3 1.0
 x281_v1_t3 teammin_t3 -1.0
 x281_v1_t3 slots_t3 -1.0
 x281_v1_t3 window_x281 1.0
 x281_v1_t3 bottleneck_x281 0.42418726101505677
 x282_v1_t3 obj 0.014461540068819636
 x282_v1_t3 one_v1 1.0
 x282_v1_t3 teammax_t3 1.0
 x282_v1_t3 teammin_t3 -1.0
 x282_v1_t3 slots_t3 -1.0
 x282_v1_t3 window_x282 1.0
 x282_v1_t3 bottleneck_x282 0.4477929721031712
 x283_v1_t3 obj 0.014409835236212828
 x283_v1_t3 one_v1 1.0
 x283_v1_t3 teammax_t3 1.0
 x283_v1_t3 teammin_t3 -1.0
 x283_v1_t3 slots_t3 -1.0
 x283_v1_t3 window_x283 1.0
 x283_v1_t3 bottleneck_x283 0.44795675895178344
 x284_v1_t3 obj 0.014514717050627526
 x284_v1_t3 one_v1 1.0
 x284_v1_t3 teammax_t3 1.0
 x284_v1_t3 teammin_t3 -1.0
 x284_v1_t3 slots_t3 -1.0
 x284_v1_t3 window_x284 1.0
 x284_v1_t3 bottleneck_x284 0.4476454364789687
 x285_v1_t3 obj 0.008942994055004297
 x285_v1_t3 one_v1 1.0
 x285_v1_t3 teammax_t3 1.0
 x285_v1_t3 teammin_t3 -1.0
 x285_v1_t3 slots_t3 -1.0
 x285_v1_t3 window_x285 1.0
 x285_v1_t3 bottleneck_x285 0.4830276457223945
 x286_v1_t3 obj 0.014474334360538002
 x286_v1_t3 one_v1 1.0
 x286_v1_t3 teammax_t3 1.0
 x286_v1_t3 teammin_t3 -1.0
 x286_v1_t3 slots_t3 -1.0
 x286_v1_t3 window_x286 1.0
 x286_v1_t3 bottleneck_x286 0.44777775584041457
 x287_v1_t3 obj 0.014442600578364526
 x287_v1_t3 one_v1 1.0
 x287_v1_t3 teammax_t3 1.0
 x287_v1_t3 teammin_t3 -1.0
 x287_v1_t3 slots_t3 -1.0
 x287_v1_t3 window_x287 1.0
 x287_v1_t3 bottleneck_x287 0.4478763870943174
 x288_v1_t3 obj 0.014439916711468756
 x288_v1_t3 one_v1 1.0
 x288_v1_t3 teammax_t3 1.0
 x288_v1_t3 teammin_t3 -1.0
 x288_v1_t3 slots_t3 -1.0
 x288_v1_t3 window_x288 1.0
 x288_v1_t3 bottleneck_x288 0.44788807043408757
 x289_v1_t3 obj 0.014526962551248742
 x289_v1_t3 one_v1 1.0
 x289_v1_t3 teammax_t3 1.0
 x289_v1_t3 teammin_t3 -1.0
 x289_v1_t3 slots_t3 -1.0
 x289_v1_t3 window_x289 1.0
 x289_v1_t3 bottleneck_x289 0.4479217515984465
 x290_v2_t3 obj 0.015112298302630351
 x290_v2_t3 one_v2 1.0
 x290_v2_t3 teammax_t3 1.0
 x290_v2_t3 teammin_t3 -1.0
 x290_v2_t3 slots_t3 -1.0
 x290_v2_t3 window_x290 1.0
 x290_v2_t3 bottleneck_x290 0.3581447468549007
 x291_v2_t3 obj 0.015112298302630351
 x291_v2_t3 one_v2 1.0
 x291_v2_t3 teammax_t3 1.0
 x291_v2_t3 teammin_t3 -1.0
 x291_v2_t3 slots_t3 -1.0
 x291_v2_t3 window_x291 1.0
 x291_v2_t3 bottleneck_x291 0.3581447468549007
 x292_v2_t3 obj 0.015112298302630351
 x292_v2_t3 one_v2 1.0
 x292_v2_t3 teammax_t3 1.0
 x292_v2_t3 teammin_t3 -1.0
 x292_v2_t3 slots_t3 -1.0
 x292_v2_t3 window_x292 1.0
 x292_v2_t3 bottleneck_x292 0.3581447468549007
 x293_v2_t3 obj 0.015112298302630351
 x293_v2_t3 one_v2 1.0
 x293_v2_t3 teammax_t3 1.0
 x293_v2_t3 teammin_t3 -1.0
 x293_v2_t3 slots_t3 -1.0
 x293_v2_t3 window_x293 1.0
 x293_v2_t3 bottleneck_x293 0.3581447468549007
 x294_v2_t3 obj 0.015112298302630351
 x294_v2_t3 one_v2 1.0
 x294_v2_t3 teammax_t3 1.0
 x294_v2_t3 teammin_t3 -1.0
 x294_v2_t3 slots_t3 -1.0
 x294_v2_t3 window_x294 1.0
 x294_v2_t3 bottleneck_x294 0.3581447468549007
 x295_v2_t3 obj 0.015112298302630351
 x295_v2_t3 one_v2 1.0
 x295_v2_t3 teammax_t3 1.0
 x295_v2_t3 teammin_t3 -1.0
 x295_v2_t3 slots_t3 -1.0
 x295_v2_t3 window_x295 1.0
 x295_v2_t3 bottleneck_x295 0.3581447468549007
 x296_v2_t3 obj 0.015112298302630351
 x296_v2_t3 one_v2 1.0
 x296_v2_t3 teammax_t3 1.0
 x296_v2_t3 teammin_t3 -1.0
 x296_v2_t3 slots_t3 -1.0
 x296_v2_t3 window_x296 1.0
 x296_v2_t3 bottleneck_x296 0.3581447468549007
 x297_v2_t3 obj 0.015112298302630351
 x297_v2_t3 one_v2 1.0
 x297_v2_t3 teammax_t3 1.0
 x297_v2_t3 teammin_t3 -1.0
 x297_v2_t3 slots_t3 -1.0
 x297_v2_t3 window_x297 1.0
 x297_v2_t3 bottleneck_x297 0.3581447468549007
 x298_v2_t3 obj 0.015112298302630351
 x298_v2_t3 one_v2 1.0
 x298_v2_t3 teammax_t3 1.0
 x298_v2_t3 teammin_t3 -1.0
 x298_v2_t3 slots_t3 -1.0
 x298_v2_t3 window_x298 1.0
 x298_v2_t3 bottleneck_x298 0.3581447468549007
 x299_v2_t3 obj 0.015112298302630351
 x299_v2_t3 one_v2 1.0
 x299_v2_t3 teammax_t3 1.0
 x299_v2_t3 teammin_t3 -1.0
 x299_v2_t3 slots_t3 -1.0
 x299_v2_t3 window_x299 1.0
 x299_v2_t3 bottleneck_x299 0.3581447468549007
 x300_v2_t3 obj 0.015112298302630351
 x300_v2_t3 one_v2 1.0
 x300_v2_t3 teammax_t3 1.0
 x300_v2_t3 teammin_t3 -1.0
 x300_v2_t3 slots_t3 -1.0
 x300_v2_t3 window_x300 1.0
 x300_v2_t3 bottleneck_x300 0.3581447468549007
 x301_v2_t3 obj 0.015112298302630351
 x301_v2_t3 one_v2 1.0
 x301_v2_t3 teammax_t3 1.0
 x301_v2_t3 teammin_t3 -1.0
 x301_v2_t3 slots_t3 -1.0
 x301_v2_t3 window_x301 1.0
 x301_v2_t3 bottleneck_x301 0.3581447468549007
 x302_v3_t3 obj 0.5601282797723073
 x302_v3_t3 one_v3 1.0
 x302_v3_t3 teammax_t3 1.0
 x302_v3_t3 teammin_t3 -1.0
 x302_v3_t3 slots_t3 -1.0
 x302_v3_t3 window_x302 1.0
 x302_v3_t3 bottleneck_x302 0.5164005533162835
 x303_v3_t3 obj 0.9789583605594894
 x303_v3_t3 one_v3 1.0
 x303_v3_t3 teammax_t3 1.0
 x303_v3_t3 teammin_t3 -1.0
 x303_v3_t3 slots_t3 -1.0
 x303_v3_t3 window_x303 1.0
 x303_v3_t3 bottleneck_x303 0.5032072173682391
 x304_v3_t3 obj 0.5566475689607607
 x304_v3_t3 one_v3 1.0
 x304_v3_t3 teammax_t3 1.0
 x304_v3_t3 teammin_t3 -1.0
 x304_v3_t3 slots_t3 -1.0
 x304_v3_t3 window_x304 1.0
 x304_v3_t3 bottleneck_x304 0.516419660812216
 x305_v3_t3 obj 0.8804238799154807
 x305_v3_t3 one_v3 1.0
 x305_v3_t3 teammax_t3 1.0
 x305_v3_t3 teammin_t3 -1.0
 x305_v3_t3 slots_t3 -1.0
 x305_v3_t3 window_x305 1.0
 x305_v3_t3 bottleneck_x305 0.5130453808564625
 x306_v3_t3 obj 0.8845757779917068
 x306_v3_t3 one_v3 1.0
 x306_v3_t3 teammax_t3 1.0
 x306_v3_t3 teammin_t3 -1.0
 x306_v3_t3 slots_t3 -1.0
 x306_v3_t3 window_x306 1.0
 x306_v3_t3 bottleneck_x306 0.5130121345054814
 x307_v3_t3 obj 0.8785018804214478
 x307_v3_t3 one_v3 1.0
 x307_v3_t3 teammax_t3 1.0
 x307_v3_t3 teammin_t3 -1.0
 x307_v3_t3 slots_t3 -1.0
 x307_v3_t3 window_x307 1.0
 x307_v3_t3 bottleneck_x307 0.5130776415226473
 x308_v3_t3 obj 0.8543979057122845
 x308_v3_t3 one_v3 1.0
 x308_v3_t3 teammax_t3 1.0
 x308_v3_t3 teammin_t3 -1.0
 x308_v3_t3 slots_t3 -1.0
 x308_v3_t3 window_x308 1.0
 x308_v3_t3 bottleneck_x308 0.5133178323505604
 x309_v3_t3 obj 0.5317304855215784
 x309_v3_t3 one_v3 1.0
 x309_v3_t3 teammax_t3 1.0
 x309_v3_t3 teammin_t3 -1.0
 x309_v3_t3 slots_t3 -1.0
 x309_v3_t3 window_x309 1.0
 x309_v3_t3 bottleneck_x309 0.5167804825687273
 x310_v3_t3 obj 0.8934878738807333
 x310_v3_t3 one_v3 1.0
 x310_v3_t3 teammax_t3 1.0
 x310_v3_t3 teammin_t3 -1.0
 x310_v3_t3 slots_t3 -1.0
 x310_v3_t3 window_x310 1.0
 x310_v3_t3 bottleneck_x310 0.5132514870504562
 x311_v3_t3 obj 0.9069045108975263
 x311_v3_t3 one_v3 1.0
 x311_v3_t3 teammax_t3 1.0
 x311_v3_t3 teammin_t3 -1.0
 x311_v3_t3 slots_t3 -1.0
 x311_v3_t3 window_x311 1.0
 x311_v3_t3 bottleneck_x311 0.5131229863469992
 x312_v3_t3 obj 0.9089451482258094
 x312_v3_t3 one_v3 1.0
 x312_v3_t3 teammax_t3 1.0
 x312_v3_t3 teammin_t3 -1.0
 x312_v3_t3 slots_t3 -1.0
 x312_v3_t3 window_x312 1.0
 x312_v3_t3 bottleneck_x312 0.5131151357132883
 x313_v3_t3 obj 0.015788291130195604
 x313_v3_t3 one_v3 1.0
 x313_v3_t3 teammax_t3 1.0
 x313_v3_t3 teammin_t3 -1.0
 x313_v3_t3 slots_t3 -1.0
 x313_v3_t3 window_x313 1.0
 x313_v3_t3 bottleneck_x313 0.5585241637179624
 x314_v3_t3 obj 0.8610215598748685
 x314_v3_t3 one_v3 1.0
 x314_v3_t3 teammax_t3 1.0
 x314_v3_t3 teammin_t3 -1.0
 x314_v3_t3 slots_t3 -1.0
 x314_v3_t3 window_x314 1.0
 x314_v3_t3 bottleneck_x314 0.5132163832490345
 x315_v4_t3 obj 0.013465169970437398
 x315_v4_t3 one_v4 1.0
 x315_v4_t3 teammax_t3 1.0
 x315_v4_t3 teammin_t3 -1.0
 x315_v4_t3 slots_t3 -1.0
 x315_v4_t3 window_x315 1.0
 x315_v4_t3 bottleneck_x315 0.6422830441694631
 x316_v4_t3 obj 0.013465169970437398
 x316_v4_t3 one_v4 1.0
 x316_v4_t3 teammax_t3 1.0
 x316_v4_t3 teammin_t3 -1.0
 x316_v4_t3 slots_t3 -1.0
 x316_v4_t3 window_x316 1.0
 x316_v4_t3 bottleneck_x316 0.6422830441694631
 x317_v4_t3 obj 0.013465169970437398
 x317_v4_t3 one_v4 1.0
 x317_v4_t3 teammax_t3 1.0
 x317_v4_t3 teammin_t3 -1.0
 x317_v4_t3 slots_t3 -1.0
 x317_v4_t3 window_x317 1.0
 x317_v4_t3 bottleneck_x317 0.6422830441694631
 x318_v4_t3 obj 0.013465169970437398
 x318_v4_t3 one_v4 1.0
 x318_v4_t3 teammax_t3 1.0
 x318_v4_t3 teammin_t3 -1.0
 x318_v4_t3 slots_t3 -1.0
 x318_v4_t3 window_x318 1.0
 x318_v4_t3 bottleneck_x318 0.6422830441694631
 x319_v4_t3 obj 0.013465169970437398
 x319_v4_t3 one_v4 1.0
 x319_v4_t3 teammax_t3 1.0
 x319_v4_t3 teammin_t3 -1.0
 x319_v4_t3 slots_t3 -1.0
 x319_v4_t3 window_x319 1.0
 x319_v4_t3 bottleneck_x319 0.6422830441694631
 x320_v4_t3 obj 0.013465169970437398
 x320_v4_t3 one_v4 1.0
 x320_v4_t3 teammax_t3 1.0
 x320_v4_t3 teammin_t3 -1.0
 x320_v4_t3 slots_t3 -1.0
 x320_v4_t3 window_x320 1.0
 x320_v4_t3 bottleneck_x320 0.6422830441694631
 x321_v4_t3 obj 0.013465169970437398
 x321_v4_t3 one_v4 1.0
 x321_v4_t3 teammax_t3 1.0
 x321_v4_t3 teammin_t3 -1.0
 x321_v4_t3 slots_t3 -1.0
 x321_v4_t3 window_x321 1.0
 x321_v4_t3 bottleneck_x321 0.6422830441694631
 x322_v4_t3 obj 0.00935693872844497
 x322_v4_t3 one_v4 1.0
 x322_v4_t3 teammax_t3 1.0
 x322_v4_t3 teammin_t3 -1.0
 x322_v4_t3 slots_t3 -1.0
 x322_v4_t3 window_x322 1.0
 x322_v4_t3 bottleneck_x322 0.7023517794139816
 x323_v4_t3 obj 0.013465169970437398
 x323_v4_t3 one_v4 1.0
 x323_v4_t3 teammax_t3 1.0
 x323_v4_t3 teammin_t3 -1.0
 x323_v4_t3 slots_t3 -1.0
 x323_v4_t3 window_x323 1.0
 x323_v4_t3 bottleneck_x323 0.6422830441694631
 x324_v5_t3 obj 0.03597130252228218
 x324_v5_t3 one_v5 1.0
 x324_v5_t3 teammax_t3 1.0
 x324_v5_t3 teammin_t3 -1.0
 x324_v5_t3 slots_t3 -1.0
 x324_v5_t3 window_x324 1.0
 x324_v5_t3 bottleneck_x324 0.33556555920444847
 x325_v5_t3 obj 0.03597130252228218
 x325_v5_t3 one_v5 1.0
 x325_v5_t3 teammax_t3 1.0
 x325_v5_t3 teammin_t3 -1.0
 x325_v5_t3 slots_t3 -1.0
 x325_v5_t3 window_x325 1.0
 x325_v5_t3 bottleneck_x325 0.33556555920444847
 x326_v5_t3 obj 0.03597130252228218
 x326_v5_t3 one_v5 1.0
 x326_v5_t3 teammax_t3 1.0
 x326_v5_t3 teammin_t3 -1.0
 x326_v5_t3 slots_t3 -1.0
 x326_v5_t3 window_x326 1.0
 x326_v5_t3 bottleneck_x326 0.33556555920444847
 x327_v5_t3 obj 0.03597130252228218
 x327_v5_t3 one_v5 1.0
 x327_v5_t3 teammax_t3 1.0
 x327_v5_t3 teammin_t3 -1.0
 x327_v5_t3 slots_t3 -1.0
 x327_v5_t3 window_x327 1.0
 x327_v5_t3 bottleneck_x327 0.33556555920444847
 x328_v5_t3 obj 0.03597130252228218
 x328_v5_t3 one_v5 1.0
 x328_v5_t3 teammax_t3 1.0
 x328_v5_t3 teammin_t3 -1.0
 x328_v5_t3 slots_t3 -1.0
 x328_v5_t3 window_x328 1.0
 x328_v5_t3 bottleneck_x328 0.33556555920444847
 x329_v5_t3 obj 0.03597130252228218
 x329_v5_t3 one_v5 1.0
 x329_v5_t3 teammax_t3 1.0
 x329_v5_t3 teammin_t3 -1.0
 x329_v5_t3 slots_t3 -1.0
 x329_v5_t3 window_x329 1.0
 x329_v5_t3 bottleneck_x329 0.33556555920444847
 x330_v5_t3 obj 0.03597130252228218
 x330_v5_t3 one_v5 1.0
 x330_v5_t3 teammax_t3 1.0
 x330_v5_t3 teammin_t3 -1.0
 x330_v5_t3 slots_t3 -1.0
 x330_v5_t3 window_x330 1.0
 x330_v5_t3 bottleneck_x330 0.33556555920444847
 x331_v5_t3 obj 0.03597130252228218
 x331_v5_t3 one_v5 1.0
 x331_v5_t3 teammax_t3 1.0
 x331_v5_t3 teammin_t3 -1.0
 x331_v5_t3 slots_t3 -1.0
 x331_v5_t3 window_x331 1.0
 x331_v5_t3 bottleneck_x331 0.33556555920444847
 x332_v5_t3 obj 0.03597130252228218
 x332_v5_t3 one_v5 1.0
 x332_v5_t3 teammax_t3 1.0
 x332_v5_t3 teammin_t3 -1.0
 x332_v5_t3 slots_t3 -1.0
 x332_v5_t3 window_x332 1.0
 x332_v5_t3 bottleneck_x332 0.33556555920444847
 x333_v5_t3 obj 0.03597130252228218
 x333_v5_t3 one_v5 1.0
 x333_v5_t3 teammax_t3 1.0
 x333_v5_t3 teammin_t3 -1.0
 x333_v5_t3 slots_t3 -1.0
 x333_v5_t3 window_x333 1.0
 x333_v5_t3 bottleneck_x333 0.33556555920444847
 x334_v5_t3 obj 0.03597130252228218
 x334_v5_t3 one_v5 1.0
 x334_v5_t3 teammax_t3 1.0
 x334_v5_t3 teammin_t3 -1.0
 x334_v5_t3 slots_t3 -1.0
 x334_v5_t3 window_x334 1.0
 x334_v5_t3 bottleneck_x334 0.33556555920444847
 x335_v6_t3 obj 0.0024298608023858286
 x335_v6_t3 one_v6 1.0
 x335_v6_t3 teammax_t3 1.0
 x335_v6_t3 teammin_t3 -1.0
 x335_v6_t3 slots_t3 -1.0
 x335_v6_t3 window_x335 1.0
 x335_v6_t3 bottleneck_x335 0.328271073256121
 x336_v6_t3 obj 0.0024298608023858286
 x336_v6_t3 one_v6 1.0
 x336_v6_t3 teammax_t3 1.0
 x336_v6_t3 teammin_t3 -1.0
 x336_v6_t3 slots_t3 -1.0
 x336_v6_t3 window_x336 1.0
 x336_v6_t3 bottleneck_x336 0.328271073256121
 x337_v6_t3 obj 0.0024298608023858286
 x337_v6_t3 one_v6 1.0
 x337_v6_t3 teammax_t3 1.0
 x337_v6_t3 teammin_t3 -1.0
 x337_v6_t3 slots_t3 -1.0
 x337_v6_t3 window_x337 1.0
 x337_v6_t3 bottleneck_x337 0.328271073256121
 x338_v6_t3 obj 0.0024298608023858286
 x338_v6_t3 one_v6 1.0
 x338_v6_t3 teammax_t3 1.0
 x338_v6_t3 teammin_t3 -1.0
 x338_v6_t3 slots_t3 -1.0
 x338_v6_t3 window_x338 1.0
 x338_v6_t3 bottleneck_x338 0.328271073256121
 x339_v6_t3 obj 0.0024298608023858286
 x339_v6_t3 one_v6 1.0
 x339_v6_t3 teammax_t3 1.0
 x339_v6_t3 teammin_t3 -1.0
 x339_v6_t3 slots_t3 -1.0
 x339_v6_t3 window_x339 1.0
 x339_v6_t3 bottleneck_x339 0.328271073256121
 x340_v6_t3 obj 0.0024298608023858286
 x340_v6_t3 one_v6 1.0
 x340_v6_t3 teammax_t3 1.0
 x340_v6_t3 teammin_t3 -1.0
 x340_v6_t3 slots_t3 -1.0
 x340_v6_t3 window_x340 1.0
 x340_v6_t3 bottleneck_x340 0.328271073256121
 x341_v6_t3 obj 0.0024298608023858286
 x341_v6_t3 one_v6 1.0
 x341_v6_t3 teammax_t3 1.0
 x341_v6_t3 teammin_t3 -1.0
 x341_v6_t3 slots_t3 -1.0
 x341_v6_t3 window_x341 1.0
 x341_v6_t3 bottleneck_x341 0.328271073256121
 x342_v6_t3 obj 0.0024298608023858286
 x342_v6_t3 one_v6 1.0
 x342_v6_t3 teammax_t3 1.0
 x342_v6_t3 teammin_t3 -1.0
 x342_v6_t3 slots_t3 -1.0
 x342_v6_t3 window_x342 1.0
 x342_v6_t3 bottleneck_x342 0.328271073256121
 x343_v7_t3 obj 0.03021039325060789
 x343_v7_t3 one_v7 1.0
 x343_v7_t3 teammax_t3 1.0
 x343_v7_t3 teammin_t3 -1.0
 x343_v7_t3 slots_t3 -1.0
 x343_v7_t3 window_x343 1.0
 x343_v7_t3 bottleneck_x343 0.4372451521409396
 x344_v7_t3 obj 0.031928493220967843
 x344_v7_t3 one_v7 1.0
 x344_v7_t3 teammax_t3 1.0
 x344_v7_t3 teammin_t3 -1.0
 x344_v7_t3 slots_t3 -1.0
 x344_v7_t3 window_x344 1.0
 x344_v7_t3 bottleneck_x344 0.38562576387115266
 x345_v7_t3 obj 0.08987219996223679
 x345_v7_t3 one_v7 1.0
 x345_v7_t3 teammax_t3 1.0
 x345_v7_t3 teammin_t3 -1.0
 x345_v7_t3 slots_t3 -1.0
 x345_v7_t3 window_x345 1.0
 x345_v7_t3 bottleneck_x345 0.383925917717448
 x346_v7_t3 obj 0.09591672398363033
 x346_v7_t3 one_v7 1.0
 x346_v7_t3 teammax_t3 1.0
 x346_v7_t3 teammin_t3 -1.0
 x346_v7_t3 slots_t3 -1.0
 x346_v7_t3 window_x346 1.0
 x346_v7_t3 bottleneck_x346 0.3837786338775661
 x347_v7_t3 obj 0.06623549694111397
 x347_v7_t3 one_v7 1.0
 x347_v7_t3 teammax_t3 1.0
 x347_v7_t3 teammin_t3 -1.0
 x347_v7_t3 slots_t3 -1.0
 x347_v7_t3 window_x347 1.0
 x347_v7_t3 bottleneck_x347 0.3849104769803828
 x348_v7_t3 obj 0.06586537229778708
 x348_v7_t3 one_v7 1.0
 x348_v7_t3 teammax_t3 1.0
 x348_v7_t3 teammin_t3 -1.0
 x348_v7_t3 slots_t3 -1.0
 x348_v7_t3 window_x348 1.0
 x348_v7_t3 bottleneck_x348 0.3849339433853285
 x349_v7_t3 obj 0.032574938807514026
 x349_v7_t3 one_v7 1.0
 x349_v7_t3 teammax_t3 1.0
 x349_v7_t3 teammin_t3 -1.0
 x349_v7_t3 slots_t3 -1.0
 x349_v7_t3 window_x349 1.0
 x349_v7_t3 bottleneck_x349 0.43658096296957866
 x350_v7_t3 obj 0.030352733085292065
 x350_v7_t3 one_v7 1.0
 x350_v7_t3 teammax_t3 1.0
 x350_v7_t3 teammin_t3 -1.0
 x350_v7_t3 slots_t3 -1.0
 x350_v7_t3 window_x350 1.0
 x350_v7_t3 bottleneck_x350 0.43717380498946107
 x351_v7_t3 obj 0.031032288126207317
 x351_v7_t3 one_v7 1.0
 x351_v7_t3 teammax_t3 1.0
 x351_v7_t3 teammin_t3 -1.0
 x351_v7_t3 slots_t3 -1.0
 x351_v7_t3 window_x351 1.0
 x351_v7_t3 bottleneck_x351 0.43704313094579067
 x352_v7_t3 obj 0.030037538336351945
 x352_v7_t3 one_v7 1.0
 x352_v7_t3 teammax_t3 1.0
 x352_v7_t3 teammin_t3 -1.0
 x352_v7_t3 slots_t3 -1.0
 x352_v7_t3 window_x352 1.0
 x352_v7_t3 bottleneck_x352 0.4373390191307232
 x353_v7_t3 obj 0.028599932345107854
 x353_v7_t3 one_v7 1.0
 x353_v7_t3 teammax_t3 1.0
 x353_v7_t3 teammin_t3 -1.0
 x353_v7_t3 slots_t3 -1.0
 x353_v7_t3 window_x353 1.0
 x353_v7_t3 bottleneck_x353 0.43778377854766193
 x354_v7_t3 obj 0.026506843698852273
 x354_v7_t3 one_v7 1.0
 x354_v7_t3 teammax_t3 1.0
 x354_v7_t3 teammin_t3 -1.0
 x354_v7_t3 slots_t3 -1.0
 x354_v7_t3 window_x354 1.0
 x354_v7_t3 bottleneck_x354 0.4389719517225703
 x355_v0_t0 obj 0.03421245982000877
 x355_v0_t0 one_v0 1.0
 x355_v0_t0 teammax_t0 1.0
 x355_v0_t0 teammin_t0 -1.0
 x355_v0_t0 slots_t0 -1.0
 x355_v0_t0 window_x355 1.0
 x355_v0_t0 bottleneck_x355 0.3655890321722194
 x356_v0_t0 obj 0.03627094003830951
 x356_v0_t0 one_v0 1.0
 x356_v0_t0 teammax_t0 1.0
 x356_v0_t0 teammin_t0 -1.0
 x356_v0_t0 slots_t0 -1.0
 x356_v0_t0 window_x356 1.0
 x356_v0_t0 bottleneck_x356 0.3651928945364035
 x357_v0_t0 obj 0.03438547901387512
 x357_v0_t0 one_v0 1.0
 x357_v0_t0 teammax_t0 1.0
 x357_v0_t0 teammin_t0 -1.0
 x357_v0_t0 slots_t0 -1.0
 x357_v0_t0 window_x357 1.0
 x357_v0_t0 bottleneck_x357 0.36559365333427063
 x358_v0_t0 obj 0.03644395923217585
 x358_v0_t0 one_v0 1.0
 x358_v0_t0 teammax_t0 1.0
 x358_v0_t0 teammin_t0 -1.0
 x358_v0_t0 slots_t0 -1.0
 x358_v0_t0 window_x358 1.0
 x358_v0_t0 bottleneck_x358 0.36519751569845477
 x359_v0_t0 obj 0.03421245982000877
 x359_v0_t0 one_v0 1.0
 x359_v0_t0 teammax_t0 1.0
 x359_v0_t0 teammin_t0 -1.0
 x359_v0_t0 slots_t0 -1.0
 x359_v0_t0 window_x359 1.0
 x359_v0_t0 bottleneck_x359 0.3655890321722194
 x360_v1_t0 obj 0.05808181807972488
 x360_v1_t0 one_v1 1.0
 x360_v1_t0 teammax_t0 1.0
 x360_v1_t0 teammin_t0 -1.0
 x360_v1_t0 slots_t0 -1.0
 x360_v1_t0 window_x360 1.0
 x360_v1_t0 bottleneck_x360 0.3384901208323609
 x361_v1_t0 obj 0.05808181807972488
 x361_v1_t0 one_v1 1.0
 x361_v1_t0 teammax_t0 1.0
 x361_v1_t0 teammin_t0 -1.0
 x361_v1_t0 slots_t0 -1.0
 x361_v1_t0 window_x361 1.0
 x361_v1_t0 bottleneck_x361 0.3384901208323609
 x362_v1_t0 obj 0.05808181807972488
 x362_v1_t0 one_v1 1.0
 x362_v1_t0 teammax_t0 1.0
 x362_v1_t0 teammin_t0 -1.0
 x362_v1_t0 slots_t0 -1.0
 x362_v1_t0 window_x362 1.0
 x362_v1_t0 bottleneck_x362 0.3384901208323609
 x363_v1_t0 obj 0.05808181807972488
 x363_v1_t0 one_v1 1.0
 x363_v1_t0 teammax_t0 1.0
 x363_v1_t0 teammin_t0 -1.0
 x363_v1_t0 slots_t0 -1.0
 x363_v1_t0 window_x363 1.0
 x363_v1_t0 bottleneck_x363 0.3384901208323609
 x364_v1_t0 obj 0.05808181807972488
 x364_v1_t0 one_v1 1.0
 x364_v1_t0 teammax_t0 1.0
 x364_v1_t0 teammin_t0 -1.0
 x364_v1_t0 slots_t0 -1.0
 x364_v1_t0 window_x364 1.0
 x364_v1_t0 bottleneck_x364 0.3384901208323609
 x365_v2_t0 obj 0.03934917092652456
 x365_v2_t0 one_v2 1.0
 x365_v2_t0 teammax_t0 1.0
 x365_v2_t0 teammin_t0 -1.0
 x365_v2_t0 slots_t0 -1.0
 x365_v2_t0 window_x365 1.0
 x365_v2_t0 bottleneck_x365 0.5214341639201455
 x366_v2_t0 obj 0.04191116429174778
 x366_v2_t0 one_v2 1.0
 x366_v2_t0 teammax_t0 1.0
 x366_v2_t0 teammin_t0 -1.0
 x366_v2_t0 slots_t0 -1.0
 x366_v2_t0 window_x366 1.0
 x366_v2_t0 bottleneck_x366 0.5209469601611536
 x367_v2_t0 obj 0.03934917092652456
 x367_v2_t0 one_v2 1.0
 x367_v2_t0 teammax_t0 1.0
 x367_v2_t0 teammin_t0 -1.0
 x367_v2_t0 slots_t0 -1.0
 x367_v2_t0 window_x367 1.0
 x367_v2_t0 bottleneck_x367 0.5214341639201455
 x368_v2_t0 obj 0.03934917092652456
 x368_v2_t0 one_v2 1.0
 x368_v2_t0 teammax_t0 1.0
 x368_v2_t0 teammin_t0 -1.0
 x368_v2_t0 slots_t0 -1.0
 x368_v2_t0 window_x368 1.0
 x368_v2_t0 bottleneck_x368 0.5214341639201455
 x369_v2_t0 obj 0.04191116429174778
 x369_v2_t0 one_v2 1.0
 x369_v2_t0 teammax_t0 1.0
 x369_v2_t0 teammin_t0 -1.0
 x369_v2_t0 slots_t0 -1.0
 x369_v2_t0 window_x369 1.0
 x369_v2_t0 bottleneck_x369 0.5209469601611536
 x370_v3_t0 obj 0.13476239317002248
 x370_v3_t0 one_v3 1.0
 x370_v3_t0 teammax_t0 1.0
 x370_v3_t0 teammin_t0 -1.0
 x370_v3_t0 slots_t0 -1.0
 x370_v3_t0 window_x370 1.0
 x370_v3_t0 bottleneck_x370 0.4693667487427358
 x371_v3_t0 obj 0.13476239317002248
 x371_v3_t0 one_v3 1.0
 x371_v3_t0 teammax_t0 1.0
 x371_v3_t0 teammin_t0 -1.0
 x371_v3_t0 slots_t0 -1.0
 x371_v3_t0 window_x371 1.0
 x371_v3_t0 bottleneck_x371 0.4693667487427358
 x372_v3_t0 obj 0.13476239317002248
 x372_v3_t0 one_v3 1.0
 x372_v3_t0 teammax_t0 1.0
 x372_v3_t0 teammin_t0 -1.0
 x372_v3_t0 slots_t0 -1.0
 x372_v3_t0 window_x372 1.0
 x372_v3_t0 bottleneck_x372 0.4693667487427358
 x373_v3_t0 obj 0.13476239317002248
 x373_v3_t0 one_v3 1.0
 x373_v3_t0 teammax_t0 1.0
 x373_v3_t0 teammin_t0 -1.0
 x373_v3_t0 slots_t0 -1.0
 x373_v3_t0 window_x373 1.0
 x373_v3_t0 bottleneck_x373 0.4693667487427358
 x374_v3_t0 obj 0.13476239317002248
 x374_v3_t0 one_v3 1.0
 x374_v3_t0 teammax_t0 1.0
 x374_v3_t0 teammin_t0 -1.0
 x374_v3_t0 slots_t0 -1.0
 x374_v3_t0 window_x374 1.0
 x374_v3_t0 bottleneck_x374 0.4693667487427358
 x375_v4_t0 obj 0.06368516516312385
 x375_v4_t0 one_v4 1.0
 x375_v4_t0 teammax_t0 1.0
 x375_v4_t0 teammin_t0 -1.0
 x375_v4_t0 slots_t0 -1.0
 x375_v4_t0 window_x375 1.0
 x375_v4_t0 bottleneck_x375 0.8677321383221902
 x376_v4_t0 obj 0.06368516516312385
 x376_v4_t0 one_v4 1.0
 x376_v4_t0 teammax_t0 1.0
 x376_v4_t0 teammin_t0 -1.0
 x376_v4_t0 slots_t0 -1.0
 x376_v4_t0 window_x376 1.0
 x376_v4_t0 bottleneck_x376 0.8677321383221902
 x377_v4_t0 obj 0.06728230736278068
 x377_v4_t0 one_v4 1.0
 x377_v4_t0 teammax_t0 1.0
 x377_v4_t0 teammin_t0 -1.0
 x377_v4_t0 slots_t0 -1.0
 x377_v4_t0 window_x377 1.0
 x377_v4_t0 bottleneck_x377 0.8669885115321498
 x378_v4_t0 obj 0.06728230736278068
 x378_v4_t0 one_v4 1.0
 x378_v4_t0 teammax_t0 1.0
 x378_v4_t0 teammin_t0 -1.0
 x378_v4_t0 slots_t0 -1.0
 x378_v4_t0 window_x378 1.0
 x378_v4_t0 bottleneck_x378 0.8669885115321498
 x379_v4_t0 obj 0.11905537093378485
 x379_v4_t0 one_v4 1.0
 x379_v4_t0 teammax_t0 1.0
 x379_v4_t0 teammin_t0 -1.0
 x379_v4_t0 slots_t0 -1.0
 x379_v4_t0 window_x379 1.0
 x379_v4_t0 bottleneck_x379 0.844128791491624
 x380_v5_t0 obj 0.055214932501147694
 x380_v5_t0 one_v5 1.0
 x380_v5_t0 teammax_t0 1.0
 x380_v5_t0 teammin_t0 -1.0
 x380_v5_t0 slots_t0 -1.0
 x380_v5_t0 window_x380 1.0
 x380_v5_t0 bottleneck_x380 0.5589369593159365
 x381_v5_t0 obj 0.0583945492669158
 x381_v5_t0 one_v5 1.0
 x381_v5_t0 teammax_t0 1.0
 x381_v5_t0 teammin_t0 -1.0
 x381_v5_t0 slots_t0 -1.0
 x381_v5_t0 window_x381 1.0
 x381_v5_t0 bottleneck_x381 0.5583136250948733
 x382_v5_t0 obj 0.05548218536310196
 x382_v5_t0 one_v5 1.0
 x382_v5_t0 teammax_t0 1.0
 x382_v5_t0 teammin_t0 -1.0
 x382_v5_t0 slots_t0 -1.0
 x382_v5_t0 window_x382 1.0
 x382_v5_t0 bottleneck_x382 0.5589442308503406
 x383_v5_t0 obj 0.055214932501147694
 x383_v5_t0 one_v5 1.0
 x383_v5_t0 teammax_t0 1.0
 x383_v5_t0 teammin_t0 -1.0
 x383_v5_t0 slots_t0 -1.0
 x383_v5_t0 window_x383 1.0
 x383_v5_t0 bottleneck_x383 0.5589369593159365
 x384_v5_t0 obj 0.05866180212887007
 x384_v5_t0 one_v5 1.0
 x384_v5_t0 teammax_t0 1.0
 x384_v5_t0 teammin_t0 -1.0
 x384_v5_t0 slots_t0 -1.0
 x384_v5_t0 window_x384 1.0
 x384_v5_t0 bottleneck_x384 0.5583208966292774
 x385_v6_t0 obj 0.15104688165501162
 x385_v6_t0 one_v6 1.0
 x385_v6_t0 teammax_t0 1.0
 x385_v6_t0 teammin_t0 -1.0
 x385_v6_t0 slots_t0 -1.0
 x385_v6_t0 window_x385 1.0
 x385_v6_t0 bottleneck_x385 0.3923856363897178
 x386_v6_t0 obj 0.15104688165501162
 x386_v6_t0 one_v6 1.0
 x386_v6_t0 teammax_t0 1.0
 x386_v6_t0 teammin_t0 -1.0
 x386_v6_t0 slots_t0 -1.0
 x386_v6_t0 window_x386 1.0
 x386_v6_t0 bottleneck_x386 0.3923856363897178
 x387_v6_t0 obj 0.15104688165501162
 x387_v6_t0 one_v6 1.0
 x387_v6_t0 teammax_t0 1.0
 x387_v6_t0 teammin_t0 -1.0
 x387_v6_t0 slots_t0 -1.0
 x387_v6_t0 window_x387 1.0
 x387_v6_t0 bottleneck_x387 0.3923856363897178
 x388_v6_t0 obj 0.15104688165501162
 x388_v6_t0 one_v6 1.0
 x388_v6_t0 teammax_t0 1.0
 x388_v6_t0 teammin_t0 -1.0
 x388_v6_t0 slots_t0 -1.0
 x388_v6_t0 window_x388 1.0
 x388_v6_t0 bottleneck_x388 0.3923856363897178
 x389_v6_t0 obj 0.15104688165501162
 x389_v6_t0 one_v6 1.0
 x389_v6_t0 teammax_t0 1.0
 x389_v6_t0 teammin_t0 -1.0
 x389_v6_t0 slots_t0 -1.0
 x389_v6_t0 window_x389 1.0
 x389_v6_t0 bottleneck_x389 0.3923856363897178
 x390_v7_t0 obj 0.04155160851574093
 x390_v7_t0 one_v7 1.0
 x390_v7_t0 teammax_t0 1.0
 x390_v7_t0 teammin_t0 -1.0
 x390_v7_t0 slots_t0 -1.0
 x390_v7_t0 window_x390 1.0
 x390_v7_t0 bottleneck_x390 0.2946789590663819
 x391_v7_t0 obj 0.04155160851574093
 x391_v7_t0 one_v7 1.0
 x391_v7_t0 teammax_t0 1.0
 x391_v7_t0 teammin_t0 -1.0
 x391_v7_t0 slots_t0 -1.0
 x391_v7_t0 window_x391 1.0
 x391_v7_t0 bottleneck_x391 0.2946789590663819
 x392_v7_t0 obj 0.04155160851574093
 x392_v7_t0 one_v7 1.0
 x392_v7_t0 teammax_t0 1.0
 x392_v7_t0 teammin_t0 -1.0
 x392_v7_t0 slots_t0 -1.0
 x392_v7_t0 window_x392 1.0
 x392_v7_t0 bottleneck_x392 0.2946789590663819
 x393_v7_t0 obj 0.04155160851574093
 x393_v7_t0 one_v7 1.0
 x393_v7_t0 teammax_t0 1.0
 x393_v7_t0 teammin_t0 -1.0
 x393_v7_t0 slots_t0 -1.0
 x393_v7_t0 window_x393 1.0
 x393_v7_t0 bottleneck_x393 0.2946789590663819
 x394_v7_t0 obj 0.04155160851574093
 x394_v7_t0 one_v7 1.0
 x394_v7_t0 teammax_t0 1.0
 x394_v7_t0 teammin_t0 -1.0
 x394_v7_t0 slots_t0 -1.0
 x394_v7_t0 window_x394 1.0
 x394_v7_t0 bottleneck_x394 0.2946789590663819
 x395_v0_t1 obj 0.03547203841575213
 x395_v0_t1 one_v0 1.0
 x395_v0_t1 teammax_t1 1.0
 x395_v0_t1 teammin_t1 -1.0
 x395_v0_t1 slots_t1 -1.0
 x395_v0_t1 window_x395 1.0
 x395_v0_t1 bottleneck_x395 0.40936189427925246
 x396_v0_t1 obj 0.03547600801196869
 x396_v0_t1 one_v0 1.0
 x396_v0_t1 teammax_t1 1.0
 x396_v0_t1 teammin_t1 -1.0
 x396_v0_t1 slots_t1 -1.0
 x396_v0_t1 window_x396 1.0
 x396_v0_t1 bottleneck_x396 0.4096558138910482
 x397_v0_t1 obj 0.03753051863405287
 x397_v0_t1 one_v0 1.0
 x397_v0_t1 teammax_t1 1.0
 x397_v0_t1 teammin_t1 -1.0
 x397_v0_t1 slots_t1 -1.0
 x397_v0_t1 window_x397 1.0
 x397_v0_t1 bottleneck_x397 0.4089657566434366
 x398_v0_t1 obj 0.037534488230269426
 x398_v0_t1 one_v0 1.0
 x398_v0_t1 teammax_t1 1.0
 x398_v0_t1 teammin_t1 -1.0
 x398_v0_t1 slots_t1 -1.0
 x398_v0_t1 window_x398 1.0
 x398_v0_t1 bottleneck_x398 0.4092596762552324
 x399_v0_t1 obj 0.04292122466012356
 x399_v0_t1 one_v0 1.0
 x399_v0_t1 teammax_t1 1.0
 x399_v0_t1 teammin_t1 -1.0
 x399_v0_t1 slots_t1 -1.0
 x399_v0_t1 window_x399 1.0
 x399_v0_t1 bottleneck_x399 0.40767822265659254
 x400_v1_t1 obj 0.24523645379872006
 x400_v1_t1 one_v1 1.0
 x400_v1_t1 teammax_t1 1.0
 x400_v1_t1 teammin_t1 -1.0
 x400_v1_t1 slots_t1 -1.0
 x400_v1_t1 window_x400 1.0
 x400_v1_t1 bottleneck_x400 0.31662090121022596
 x401_v1_t1 obj 0.24523645379872006
 x401_v1_t1 one_v1 1.0
 x401_v1_t1 teammax_t1 1.0
 x401_v1_t1 teammin_t1 -1.0
 x401_v1_t1 slots_t1 -1.0
 x401_v1_t1 window_x401 1.0
 x401_v1_t1 bottleneck_x401 0.31662090121022596
 x402_v1_t1 obj 0.09440754684138103
 x402_v1_t1 one_v1 1.0
 x402_v1_t1 teammax_t1 1.0
 x402_v1_t1 teammin_t1 -1.0
 x402_v1_t1 slots_t1 -1.0
 x402_v1_t1 window_x402 1.0
 x402_v1_t1 bottleneck_x402 0.38556666675865
 x403_v1_t1 obj 0.09440754684138103
 x403_v1_t1 one_v1 1.0
 x403_v1_t1 teammax_t1 1.0
 x403_v1_t1 teammin_t1 -1.0
 x403_v1_t1 slots_t1 -1.0
 x403_v1_t1 window_x403 1.0
 x403_v1_t1 bottleneck_x403 0.38556666675865
 x404_v1_t1 obj 0.24523645379872006
 x404_v1_t1 one_v1 1.0
 x404_v1_t1 teammax_t1 1.0
 x404_v1_t1 teammin_t1 -1.0
 x404_v1_t1 slots_t1 -1.0
 x404_v1_t1 window_x404 1.0
 x404_v1_t1 bottleneck_x404 0.31662090121022596
 x405_v2_t1 obj 0.0639822425613811
 x405_v2_t1 one_v2 1.0
 x405_v2_t1 teammax_t1 1.0
 x405_v2_t1 teammin_t1 -1.0
 x405_v2_t1 slots_t1 -1.0
 x405_v2_t1 window_x405 1.0
 x405_v2_t1 bottleneck_x405 0.4779021293078315
 x406_v2_t1 obj 0.0639822425613811
 x406_v2_t1 one_v2 1.0
 x406_v2_t1 teammax_t1 1.0
 x406_v2_t1 teammin_t1 -1.0
 x406_v2_t1 slots_t1 -1.0
 x406_v2_t1 window_x406 1.0
 x406_v2_t1 bottleneck_x406 0.4779021293078315
 x407_v2_t1 obj 0.0639822425613811
 x407_v2_t1 one_v2 1.0
 x407_v2_t1 teammax_t1 1.0
 x407_v2_t1 teammin_t1 -1.0
 x407_v2_t1 slots_t1 -1.0
 x407_v2_t1 window_x407 1.0
 x407_v2_t1 bottleneck_x407 0.4779021293078315
 x408_v2_t1 obj 0.0639822425613811
 x408_v2_t1 one_v2 1.0
 x408_v2_t1 teammax_t1 1.0
 x408_v2_t1 teammin_t1 -1.0
 x408_v2_t1 slots_t1 -1.0
 x408_v2_t1 window_x408 1.0
 x408_v2_t1 bottleneck_x408 0.4779021293078315
 x409_v2_t1 obj 0.0639822425613811
 x409_v2_t1 one_v2 1.0
 x409_v2_t1 teammax_t1 1.0
 x409_v2_t1 teammin_t1 -1.0
 x409_v2_t1 slots_t1 -1.0
 x409_v2_t1 window_x409 1.0
 x409_v2_t1 bottleneck_x409 0.4779021293078315
 x410_v3_t1 obj 0.28510213868042983
 x410_v3_t1 one_v3 1.0
 x410_v3_t1 teammax_t1 1.0
 x410_v3_t1 teammin_t1 -1.0
 x410_v3_t1 slots_t1 -1.0
 x410_v3_t1 window_x410 1.0
 x410_v3_t1 bottleneck_x410 0.44137349811720983
 x411_v3_t1 obj 0.28510213868042983
 x411_v3_t1 one_v3 1.0
 x411_v3_t1 teammax_t1 1.0
 x411_v3_t1 teammin_t1 -1.0
 x411_v3_t1 slots_t1 -1.0
 x411_v3_t1 window_x411 1.0
 x411_v3_t1 bottleneck_x411 0.44137349811720983
 x412_v3_t1 obj 0.28510213868042983
 x412_v3_t1 one_v3 1.0
 x412_v3_t1 teammax_t1 1.0
 x412_v3_t1 teammin_t1 -1.0
 x412_v3_t1 slots_t1 -1.0
 x412_v3_t1 window_x412 1.0
 x412_v3_t1 bottleneck_x412 0.44137349811720983
 x413_v3_t1 obj 0.28510213868042983
 x413_v3_t1 one_v3 1.0
 x413_v3_t1 teammax_t1 1.0
 x413_v3_t1 teammin_t1 -1.0
 x413_v3_t1 slots_t1 -1.0
 x413_v3_t1 window_x413 1.0
 x413_v3_t1 bottleneck_x413 0.44137349811720983
 x414_v3_t1 obj 0.28510213868042983
 x414_v3_t1 one_v3 1.0
 x414_v3_t1 teammax_t1 1.0
 x414_v3_t1 teammin_t1 -1.0
 x414_v3_t1 slots_t1 -1.0
 x414_v3_t1 window_x414 1.0
 x414_v3_t1 bottleneck_x414 0.44137349811720983
 x415_v4_t1 obj 0.14314538023384724
 x415_v4_t1 one_v4 1.0
 x415_v4_t1 teammax_t1 1.0
 x415_v4_t1 teammin_t1 -1.0
 x415_v4_t1 slots_t1 -1.0
 x415_v4_t1 window_x415 1.0
 x415_v4_t1 bottleneck_x415 0.6605166987849088
 x416_v4_t1 obj 0.14314538023384724
 x416_v4_t1 one_v4 1.0
 x416_v4_t1 teammax_t1 1.0
 x416_v4_t1 teammin_t1 -1.0
 x416_v4_t1 slots_t1 -1.0
 x416_v4_t1 window_x416 1.0
 x416_v4_t1 bottleneck_x416 0.6605166987849088
 x417_v4_t1 obj 0.14314538023384724
 x417_v4_t1 one_v4 1.0
 x417_v4_t1 teammax_t1 1.0
 x417_v4_t1 teammin_t1 -1.0
 x417_v4_t1 slots_t1 -1.0
 x417_v4_t1 window_x417 1.0
 x417_v4_t1 bottleneck_x417 0.6605166987849088
 x418_v4_t1 obj 0.14314538023384724
 x418_v4_t1 one_v4 1.0
 x418_v4_t1 teammax_t1 1.0
 x418_v4_t1 teammin_t1 -1.0
 x418_v4_t1 slots_t1 -1.0
 x418_v4_t1 window_x418 1.0
 x418_v4_t1 bottleneck_x418 0.6605166987849088
 x419_v4_t1 obj 0.14314538023384724
 x419_v4_t1 one_v4 1.0
 x419_v4_t1 teammax_t1 1.0
 x419_v4_t1 teammin_t1 -1.0
 x419_v4_t1 slots_t1 -1.0
 x419_v4_t1 window_x419 1.0
 x419_v4_t1 bottleneck_x419 0.6605166987849088
 x420_v5_t1 obj 0.05716053158207272
 x420_v5_t1 one_v5 1.0
 x420_v5_t1 teammax_t1 1.0
 x420_v5_t1 teammin_t1 -1.0
 x420_v5_t1 slots_t1 -1.0
 x420_v5_t1 window_x420 1.0
 x420_v5_t1 bottleneck_x420 0.6278148452784738
 x421_v5_t1 obj 0.05716666319051436
 x421_v5_t1 one_v5 1.0
 x421_v5_t1 teammax_t1 1.0
 x421_v5_t1 teammin_t1 -1.0
 x421_v5_t1 slots_t1 -1.0
 x421_v5_t1 window_x421 1.0
 x421_v5_t1 bottleneck_x421 0.6282773364323289
 x422_v5_t1 obj 0.060340148347840815
 x422_v5_t1 one_v5 1.0
 x422_v5_t1 teammax_t1 1.0
 x422_v5_t1 teammin_t1 -1.0
 x422_v5_t1 slots_t1 -1.0
 x422_v5_t1 window_x422 1.0
 x422_v5_t1 bottleneck_x422 0.6271915110574106
 x423_v5_t1 obj 0.06034627995628246
 x423_v5_t1 one_v5 1.0
 x423_v5_t1 teammax_t1 1.0
 x423_v5_t1 teammin_t1 -1.0
 x423_v5_t1 slots_t1 -1.0
 x423_v5_t1 window_x423 1.0
 x423_v5_t1 bottleneck_x423 0.6276540022112657
 x424_v5_t1 obj 0.06866686390596786
 x424_v5_t1 one_v5 1.0
 x424_v5_t1 teammax_t1 1.0
 x424_v5_t1 teammin_t1 -1.0
 x424_v5_t1 slots_t1 -1.0
 x424_v5_t1 window_x424 1.0
 x424_v5_t1 bottleneck_x424 0.6251655384604649
 x425_v6_t1 obj 0.033313086635407226
 x425_v6_t1 one_v6 1.0
 x425_v6_t1 teammax_t1 1.0
 x425_v6_t1 teammin_t1 -1.0
 x425_v6_t1 slots_t1 -1.0
 x425_v6_t1 window_x425 1.0
 x425_v6_t1 bottleneck_x425 0.3561609023126191
 x426_v6_t1 obj 0.033313086635407226
 x426_v6_t1 one_v6 1.0
 x426_v6_t1 teammax_t1 1.0
 x426_v6_t1 teammin_t1 -1.0
 x426_v6_t1 slots_t1 -1.0
 x426_v6_t1 window_x426 1.0
 x426_v6_t1 bottleneck_x426 0.3561609023126191
 x427_v6_t1 obj 0.033313086635407226
 x427_v6_t1 one_v6 1.0
 x427_v6_t1 teammax_t1 1.0
 x427_v6_t1 teammin_t1 -1.0
 x427_v6_t1 slots_t1 -1.0
 x427_v6_t1 window_x427 1.0
 x427_v6_t1 bottleneck_x427 0.3561609023126191
 x428_v6_t1 obj 0.033313086635407226
 x428_v6_t1 one_v6 1.0
 x428_v6_t1 teammax_t1 1.0
 x428_v6_t1 teammin_t1 -1.0
 x428_v6_t1 slots_t1 -1.0
 x428_v6_t1 window_x428 1.0
 x428_v6_t1 bottleneck_x428 0.3561609023126191
 x429_v6_t1 obj 0.033313086635407226
 x429_v6_t1 one_v6 1.0
 x429_v6_t1 teammax_t1 1.0
 x429_v6_t1 teammin_t1 -1.0
 x429_v6_t1 slots_t1 -1.0
 x429_v6_t1 window_x429 1.0
 x429_v6_t1 bottleneck_x429 0.3561609023126191
 x430_v7_t1 obj 0.11837244959150459
 x430_v7_t1 one_v7 1.0
 x430_v7_t1 teammax_t1 1.0
 x430_v7_t1 teammin_t1 -1.0
 x430_v7_t1 slots_t1 -1.0
 x430_v7_t1 window_x430 1.0
 x430_v7_t1 bottleneck_x430 0.27630132589148443
 x431_v7_t1 obj 0.11837244959150459
 x431_v7_t1 one_v7 1.0
 x431_v7_t1 teammax_t1 1.0
 x431_v7_t1 teammin_t1 -1.0
 x431_v7_t1 slots_t1 -1.0
 x431_v7_t1 window_x431 1.0
 x431_v7_t1 bottleneck_x431 0.27630132589148443
 x432_v7_t1 obj 0.05925949024393267
 x432_v7_t1 one_v7 1.0
 x432_v7_t1 teammax_t1 1.0
 x432_v7_t1 teammin_t1 -1.0
 x432_v7_t1 slots_t1 -1.0
 x432_v7_t1 window_x432 1.0
 x432_v7_t1 bottleneck_x432 0.3394877256705899
 x433_v7_t1 obj 0.05925949024393267
 x433_v7_t1 one_v7 1.0
 x433_v7_t1 teammax_t1 1.0
 x433_v7_t1 teammin_t1 -1.0
 x433_v7_t1 slots_t1 -1.0
 x433_v7_t1 window_x433 1.0
 x433_v7_t1 bottleneck_x433 0.3394877256705899
 x434_v7_t1 obj 0.041579395972525544
 x434_v7_t1 one_v7 1.0
 x434_v7_t1 teammax_t1 1.0
 x434_v7_t1 teammin_t1 -1.0
 x434_v7_t1 slots_t1 -1.0
 x434_v7_t1 window_x434 1.0
 x434_v7_t1 bottleneck_x434 0.4118268678336828
 x435_v0_t2 obj 0.0035841180386369954
 x435_v0_t2 one_v0 1.0
 x435_v0_t2 teammax_t2 1.0
 x435_v0_t2 teammin_t2 -1.0
 x435_v0_t2 slots_t2 -1.0
 x435_v0_t2 window_x435 1.0
 x435_v0_t2 bottleneck_x435 0.3422779965674356
 x436_v0_t2 obj 0.005321783631274524
 x436_v0_t2 one_v0 1.0
 x436_v0_t2 teammax_t2 1.0
 x436_v0_t2 teammin_t2 -1.0
 x436_v0_t2 slots_t2 -1.0
 x436_v0_t2 window_x436 1.0
 x436_v0_t2 bottleneck_x436 0.33297509301356426
 x437_v0_t2 obj 0.0025994509129919387
 x437_v0_t2 one_v0 1.0
 x437_v0_t2 teammax_t2 1.0
 x437_v0_t2 teammin_t2 -1.0
 x437_v0_t2 slots_t2 -1.0
 x437_v0_t2 window_x437 1.0
 x437_v0_t2 bottleneck_x437 0.35250182565499305
 x438_v0_t2 obj 0.005321783631274524
 x438_v0_t2 one_v0 1.0
 x438_v0_t2 teammax_t2 1.0
 x438_v0_t2 teammin_t2 -1.0
 x438_v0_t2 slots_t2 -1.0
 x438_v0_t2 window_x438 1.0
 x438_v0_t2 bottleneck_x438 0.33297509301356426
 x439_v0_t2 obj 0.0035841180386369954
 x439_v0_t2 one_v0 1.0
 x439_v0_t2 teammax_t2 1.0
 x439_v0_t2 teammin_t2 -1.0
 x439_v0_t2 slots_t2 -1.0
 x439_v0_t2 window_x439 1.0
 x439_v0_t2 bottleneck_x439 0.3422779965674356
 x440_v1_t2 obj 0.05950797528002878
 x440_v1_t2 one_v1 1.0
 x440_v1_t2 teammax_t2 1.0
 x440_v1_t2 teammin_t2 -1.0
 x440_v1_t2 slots_t2 -1.0
 x440_v1_t2 window_x440 1.0
 x440_v1_t2 bottleneck_x440 0.4907029011516054
 x441_v1_t2 obj 0.05950797528002878
 x441_v1_t2 one_v1 1.0
 x441_v1_t2 teammax_t2 1.0
 x441_v1_t2 teammin_t2 -1.0
 x441_v1_t2 slots_t2 -1.0
 x441_v1_t2 window_x441 1.0
 x441_v1_t2 bottleneck_x441 0.4907029011516054
 x442_v1_t2 obj 0.05950797528002878
 x442_v1_t2 one_v1 1.0
 x442_v1_t2 teammax_t2 1.0
 x442_v1_t2 teammin_t2 -1.0
 x442_v1_t2 slots_t2 -1.0
 x442_v1_t2 window_x442 1.0
 x442_v1_t2 bottleneck_x442 0.4907029011516054
 x443_v1_t2 obj 0.05950797528002878
 x443_v1_t2 one_v1 1.0
 x443_v1_t2 teammax_t2 1.0
 x443_v1_t2 teammin_t2 -1.0
 x443_v1_t2 slots_t2 -1.0
 x443_v1_t2 window_x443 1.0
 x443_v1_t2 bottleneck_x443 0.4907029011516054
 x444_v1_t2 obj 0.05950797528002878
 x444_v1_t2 one_v1 1.0
 x444_v1_t2 teammax_t2 1.0
 x444_v1_t2 teammin_t2 -1.0
 x444_v1_t2 slots_t2 -1.0
 x444_v1_t2 window_x444 1.0
 x444_v1_t2 bottleneck_x444 0.4907029011516054
 x445_v2_t2 obj 0.019224926028702818
 x445_v2_t2 one_v2 1.0
 x445_v2_t2 teammax_t2 1.0
 x445_v2_t2 teammin_t2 -1.0
 x445_v2_t2 slots_t2 -1.0
 x445_v2_t2 window_x445 1.0
 x445_v2_t2 bottleneck_x445 0.460576734177965
 x446_v2_t2 obj 0.019224926028702818
 x446_v2_t2 one_v2 1.0
 x446_v2_t2 teammax_t2 1.0
 x446_v2_t2 teammin_t2 -1.0
 x446_v2_t2 slots_t2 -1.0
 x446_v2_t2 window_x446 1.0
 x446_v2_t2 bottleneck_x446 0.460576734177965
 x447_v2_t2 obj 0.019224926028702818
 x447_v2_t2 one_v2 1.0
 x447_v2_t2 teammax_t2 1.0
 x447_v2_t2 teammin_t2 -1.0
 x447_v2_t2 slots_t2 -1.0
 x447_v2_t2 window_x447 1.0
 x447_v2_t2 bottleneck_x447 0.460576734177965
 x448_v2_t2 obj 0.019224926028702818
 x448_v2_t2 one_v2 1.0
 x448_v2_t2 teammax_t2 1.0
 x448_v2_t2 teammin_t2 -1.0
 x448_v2_t2 slots_t2 -1.0
 x448_v2_t2 window_x448 1.0
 x448_v2_t2 bottleneck_x448 0.460576734177965
 x449_v2_t2 obj 0.019224926028702818
 x449_v2_t2 one_v2 1.0
 x449_v2_t2 teammax_t2 1.0
 x449_v2_t2 teammin_t2 -1.0
 x449_v2_t2 slots_t2 -1.0
 x449_v2_t2 window_x449 1.0
 x449_v2_t2 bottleneck_x449 0.460576734177965
 x450_v3_t2 obj 0.4151265485514948
 x450_v3_t2 one_v3 1.0
 x450_v3_t2 teammax_t2 1.0
 x450_v3_t2 teammin_t2 -1.0
 x450_v3_t2 slots_t2 -1.0
 x450_v3_t2 window_x450 1.0
 x450_v3_t2 bottleneck_x450 0.6946416204713212
 x451_v3_t2 obj 0.4151265485514948
 x451_v3_t2 one_v3 1.0
 x451_v3_t2 teammax_t2 1.0
 x451_v3_t2 teammin_t2 -1.0
 x451_v3_t2 slots_t2 -1.0
 x451_v3_t2 window_x451 1.0
 x451_v3_t2 bottleneck_x451 0.6946416204713212
 x452_v3_t2 obj 0.4243419034607998
 x452_v3_t2 one_v3 1.0
 x452_v3_t2 teammax_t2 1.0
 x452_v3_t2 teammin_t2 -1.0
 x452_v3_t2 slots_t2 -1.0
 x452_v3_t2 window_x452 1.0
 x452_v3_t2 bottleneck_x452 0.7312825208119869
 x453_v3_t2 obj 0.42413408296291727
 x453_v3_t2 one_v3 1.0
 x453_v3_t2 teammax_t2 1.0
 x453_v3_t2 teammin_t2 -1.0
 x453_v3_t2 slots_t2 -1.0
 x453_v3_t2 window_x453 1.0
 x453_v3_t2 bottleneck_x453 0.7517474405928065
 x454_v3_t2 obj 0.4243419034607998
 x454_v3_t2 one_v3 1.0
 x454_v3_t2 teammax_t2 1.0
 x454_v3_t2 teammin_t2 -1.0
 x454_v3_t2 slots_t2 -1.0
 x454_v3_t2 window_x454 1.0
 x454_v3_t2 bottleneck_x454 0.7312825208119869
 x455_v4_t2 obj 0.012557170839847531
 x455_v4_t2 one_v4 1.0
 x455_v4_t2 teammax_t2 1.0
 x455_v4_t2 teammin_t2 -1.0
 x455_v4_t2 slots_t2 -1.0
 x455_v4_t2 window_x455 1.0
 x455_v4_t2 bottleneck_x455 0.8063223623377457
 x456_v4_t2 obj 0.012557170839847531
 x456_v4_t2 one_v4 1.0
 x456_v4_t2 teammax_t2 1.0
 x456_v4_t2 teammin_t2 -1.0
 x456_v4_t2 slots_t2 -1.0
 x456_v4_t2 window_x456 1.0
 x456_v4_t2 bottleneck_x456 0.8063223623377457
 x457_v4_t2 obj 0.012557170839847531
 x457_v4_t2 one_v4 1.0
 x457_v4_t2 teammax_t2 1.0
 x457_v4_t2 teammin_t2 -1.0
 x457_v4_t2 slots_t2 -1.0
 x457_v4_t2 window_x457 1.0
 x457_v4_t2 bottleneck_x457 0.8063223623377457
 x458_v4_t2 obj 0.012557170839847531
 x458_v4_t2 one_v4 1.0
 x458_v4_t2 teammax_t2 1.0
 x458_v4_t2 teammin_t2 -1.0
 x458_v4_t2 slots_t2 -1.0
 x458_v4_t2 window_x458 1.0
 x458_v4_t2 bottleneck_x458 0.8063223623377457
 x459_v4_t2 obj 0.012557170839847531
 x459_v4_t2 one_v4 1.0
 x459_v4_t2 teammax_t2 1.0
 x459_v4_t2 teammin_t2 -1.0
 x459_v4_t2 slots_t2 -1.0
 x459_v4_t2 window_x459 1.0
 x459_v4_t2 bottleneck_x459 0.8063223623377457
 x460_v5_t2 obj 0.04200102058268964
 x460_v5_t2 one_v5 1.0
 x460_v5_t2 teammax_t2 1.0
 x460_v5_t2 teammin_t2 -1.0
 x460_v5_t2 slots_t2 -1.0
 x460_v5_t2 window_x460 1.0
 x460_v5_t2 bottleneck_x460 0.46633039179066965
 x461_v5_t2 obj 0.04200102058268964
 x461_v5_t2 one_v5 1.0
 x461_v5_t2 teammax_t2 1.0
 x461_v5_t2 teammin_t2 -1.0
 x461_v5_t2 slots_t2 -1.0
 x461_v5_t2 window_x461 1.0
 x461_v5_t2 bottleneck_x461 0.46633039179066965
 x462_v5_t2 obj 0.04200102058268964
 x462_v5_t2 one_v5 1.0
 x462_v5_t2 teammax_t2 1.0
 x462_v5_t2 teammin_t2 -1.0
 x462_v5_t2 slots_t2 -1.0
 x462_v5_t2 window_x462 1.0
 x462_v5_t2 bottleneck_x462 0.46633039179066965
 x463_v5_t2 obj 0.04200102058268964
 x463_v5_t2 one_v5 1.0
 x463_v5_t2 teammax_t2 1.0
 x463_v5_t2 teammin_t2 -1.0
 x463_v5_t2 slots_t2 -1.0
 x463_v5_t2 window_x463 1.0
 x463_v5_t2 bottleneck_x463 0.46633039179066965
 x464_v5_t2 obj 0.04200102058268964
 x464_v5_t2 one_v5 1.0
 x464_v5_t2 teammax_t2 1.0
 x464_v5_t2 teammin_t2 -1.0
 x464_v5_t2 slots_t2 -1.0
 x464_v5_t2 window_x464 1.0
 x464_v5_t2 bottleneck_x464 0.46633039179066965
 x465_v6_t2 obj 0.002716993602563516
 x465_v6_t2 one_v6 1.0
 x465_v6_t2 teammax_t2 1.0
 x465_v6_t2 teammin_t2 -1.0
 x465_v6_t2 slots_t2 -1.0
 x465_v6_t2 window_x465 1.0
 x465_v6_t2 bottleneck_x465 0.40382489214273654
 x466_v6_t2 obj 0.002716993602563516
 x466_v6_t2 one_v6 1.0
 x466_v6_t2 teammax_t2 1.0
 x466_v6_t2 teammin_t2 -1.0
 x466_v6_t2 slots_t2 -1.0
 x466_v6_t2 window_x466 1.0
 x466_v6_t2 bottleneck_x466 0.40382489214273654
 x467_v6_t2 obj 0.002716993602563516
 x467_v6_t2 one_v6 1.0
 x467_v6_t2 teammax_t2 1.0
 x467_v6_t2 teammin_t2 -1.0
 x467_v6_t2 slots_t2 -1.0
 x467_v6_t2 window_x467 1.0
 x467_v6_t2 bottleneck_x467 0.40382489214273654
 x468_v6_t2 obj 0.002716993602563516
 x468_v6_t2 one_v6 1.0
 x468_v6_t2 teammax_t2 1.0
 x468_v6_t2 teammin_t2 -1.0
 x468_v6_t2 slots_t2 -1.0
 x468_v6_t2 window_x468 1.0
 x468_v6_t2 bottleneck_x468 0.40382489214273654
 x469_v6_t2 obj 0.002716993602563516
 x469_v6_t2 one_v6 1.0
 x469_v6_t2 teammax_t2 1.0
 x469_v6_t2 teammin_t2 -1.0
 x469_v6_t2 slots_t2 -1.0
 x469_v6_t2 window_x469 1.0
 x469_v6_t2 bottleneck_x469 0.40382489214273654
 x470_v7_t2 obj 0.011689108026744712
 x470_v7_t2 one_v7 1.0
 x470_v7_t2 teammax_t2 1.0
 x470_v7_t2 teammin_t2 -1.0
 x470_v7_t2 slots_t2 -1.0
 x470_v7_t2 window_x470 1.0
 x470_v7_t2 bottleneck_x470 0.44812149832198983
 x471_v7_t2 obj 0.011689108026744712
 x471_v7_t2 one_v7 1.0
 x471_v7_t2 teammax_t2 1.0
 x471_v7_t2 teammin_t2 -1.0
 x471_v7_t2 slots_t2 -1.0
 x471_v7_t2 window_x471 1.0
 x471_v7_t2 bottleneck_x471 0.44812149832198983
 x472_v7_t2 obj 0.011689108026744712
 x472_v7_t2 one_v7 1.0
 x472_v7_t2 teammax_t2 1.0
 x472_v7_t2 teammin_t2 -1.0
 x472_v7_t2 slots_t2 -1.0
 x472_v7_t2 window_x472 1.0
 x472_v7_t2 bottleneck_x472 0.44812149832198983
 x473_v7_t2 obj 0.011689108026744712
 x473_v7_t2 one_v7 1.0
 x473_v7_t2 teammax_t2 1.0
 x473_v7_t2 teammin_t2 -1.0
 x473_v7_t2 slots_t2 -1.0
 x473_v7_t2 window_x473 1.0
 x473_v7_t2 bottleneck_x473 0.44812149832198983
 x474_v7_t2 obj 0.011689108026744712
 x474_v7_t2 one_v7 1.0
 x474_v7_t2 teammax_t2 1.0
 x474_v7_t2 teammin_t2 -1.0
 x474_v7_t2 slots_t2 -1.0
 x474_v7_t2 window_x474 1.0
 x474_v7_t2 bottleneck_x474 0.44812149832198983
 x475_v0_t3 obj 0.005263492217567791
 x475_v0_t3 one_v0 1.0
 x475_v0_t3 teammax_t3 1.0
 x475_v0_t3 teammin_t3 -1.0
 x475_v0_t3 slots_t3 -1.0
 x475_v0_t3 window_x475 1.0
 x475_v0_t3 bottleneck_x475 0.24551490610745713
 x476_v0_t3 obj 0.005263492217567791
 x476_v0_t3 one_v0 1.0
 x476_v0_t3 teammax_t3 1.0
 x476_v0_t3 teammin_t3 -1.0
 x476_v0_t3 slots_t3 -1.0
 x476_v0_t3 window_x476 1.0
 x476_v0_t3 bottleneck_x476 0.24551490610745713
 x477_v0_t3 obj 0.005263492217567791
 x477_v0_t3 one_v0 1.0
 x477_v0_t3 teammax_t3 1.0
 x477_v0_t3 teammin_t3 -1.0
 x477_v0_t3 slots_t3 -1.0
 x477_v0_t3 window_x477 1.0
 x477_v0_t3 bottleneck_x477 0.24551490610745713
 x478_v0_t3 obj 0.19978354318120287
 x478_v0_t3 one_v0 1.0
 x478_v0_t3 teammax_t3 1.0
 x478_v0_t3 teammin_t3 -1.0
 x478_v0_t3 slots_t3 -1.0
 x478_v0_t3 window_x478 1.0
 x478_v0_t3 bottleneck_x478 0.258207000901183
 x479_v0_t3 obj 0.19978354318120287
 x479_v0_t3 one_v0 1.0
 x479_v0_t3 teammax_t3 1.0
 x479_v0_t3 teammin_t3 -1.0
 x479_v0_t3 slots_t3 -1.0
 x479_v0_t3 window_x479 1.0
 x479_v0_t3 bottleneck_x479 0.258207000901183
 x480_v1_t3 obj 0.013394611533414506
 x480_v1_t3 one_v1 1.0
 x480_v1_t3 teammax_t3 1.0
 x480_v1_t3 teammin_t3 -1.0
 x480_v1_t3 slots_t3 -1.0
 x480_v1_t3 window_x480 1.0
 x480_v1_t3 bottleneck_x480 0.43717599665982265
 x481_v1_t3 obj 0.013394611533414506
 x481_v1_t3 one_v1 1.0
 x481_v1_t3 teammax_t3 1.0
 x481_v1_t3 teammin_t3 -1.0
 x481_v1_t3 slots_t3 -1.0
 x481_v1_t3 window_x481 1.0
 x481_v1_t3 bottleneck_x481 0.43717599665982265
 x482_v1_t3 obj 0.020699257684563283
 x482_v1_t3 one_v1 1.0
 x482_v1_t3 teammax_t3 1.0
 x482_v1_t3 teammin_t3 -1.0
 x482_v1_t3 slots_t3 -1.0
 x482_v1_t3 window_x482 1.0
 x482_v1_t3 bottleneck_x482 0.48398460066464966
 x483_v1_t3 obj 0.020699257684563283
 x483_v1_t3 one_v1 1.0
 x483_v1_t3 teammax_t3 1.0
 x483_v1_t3 teammin_t3 -1.0
 x483_v1_t3 slots_t3 -1.0
 x483_v1_t3 window_x483 1.0
 x483_v1_t3 bottleneck_x483 0.48398460066464966
 x484_v1_t3 obj 0.020702611150228846
 x484_v1_t3 one_v1 1.0
 x484_v1_t3 teammax_t3 1.0
 x484_v1_t3 teammin_t3 -1.0
 x484_v1_t3 slots_t3 -1.0
 x484_v1_t3 window_x484 1.0
 x484_v1_t3 bottleneck_x484 0.48452463927054196
 x485_v2_t3 obj 0.015112298302630351
 x485_v2_t3 one_v2 1.0
 x485_v2_t3 teammax_t3 1.0
 x485_v2_t3 teammin_t3 -1.0
 x485_v2_t3 slots_t3 -1.0
 x485_v2_t3 window_x485 1.0
 x485_v2_t3 bottleneck_x485 0.3581447468549007
 x486_v2_t3 obj 0.015112298302630351
 x486_v2_t3 one_v2 1.0
 x486_v2_t3 teammax_t3 1.0
 x486_v2_t3 teammin_t3 -1.0
 x486_v2_t3 slots_t3 -1.0
 x486_v2_t3 window_x486 1.0
 x486_v2_t3 bottleneck_x486 0.3581447468549007
 x487_v2_t3 obj 0.015112298302630351
 x487_v2_t3 one_v2 1.0
 x487_v2_t3 teammax_t3 1.0
 x487_v2_t3 teammin_t3 -1.0
 x487_v2_t3 slots_t3 -1.0
 x487_v2_t3 window_x487 1.0
 x487_v2_t3 bottleneck_x487 0.3581447468549007
 x488_v2_t3 obj 0.015112298302630351
 x488_v2_t3 one_v2 1.0
 x488_v2_t3 teammax_t3 1.0
 x488_v2_t3 teammin_t3 -1.0
 x488_v2_t3 slots_t3 -1.0
 x488_v2_t3 window_x488 1.0
 x488_v2_t3 bottleneck_x488 0.3581447468549007
 x489_v2_t3 obj 0.015112298302630351
 x489_v2_t3 one_v2 1.0
 x489_v2_t3 teammax_t3 1.0
 x489_v2_t3 teammin_t3 -1.0
 x489_v2_t3 slots_t3 -1.0
 x489_v2_t3 window_x489 1.0
 x489_v2_t3 bottleneck_x489 0.3581447468549007
 x490_v3_t3 obj 0.41504858685049867
 x490_v3_t3 one_v3 1.0
 x490_v3_t3 teammax_t3 1.0
 x490_v3_t3 teammin_t3 -1.0
 x490_v3_t3 slots_t3 -1.0
 x490_v3_t3 window_x490 1.0
 x490_v3_t3 bottleneck_x490 0.5577848169124324
 x491_v3_t3 obj 0.41504858685049867
 x491_v3_t3 one_v3 1.0
 x491_v3_t3 teammax_t3 1.0
 x491_v3_t3 teammin_t3 -1.0
 x491_v3_t3 slots_t3 -1.0
 x491_v3_t3 window_x491 1.0
 x491_v3_t3 bottleneck_x491 0.5577848169124324
 x492_v3_t3 obj 0.4240519879205194
 x492_v3_t3 one_v3 1.0
 x492_v3_t3 teammax_t3 1.0
 x492_v3_t3 teammin_t3 -1.0
 x492_v3_t3 slots_t3 -1.0
 x492_v3_t3 window_x492 1.0
 x492_v3_t3 bottleneck_x492 0.6188960499187344
 x493_v3_t3 obj 0.10151049300164774
 x493_v3_t3 one_v3 1.0
 x493_v3_t3 teammax_t3 1.0
 x493_v3_t3 teammin_t3 -1.0
 x493_v3_t3 slots_t3 -1.0
 x493_v3_t3 window_x493 1.0
 x493_v3_t3 bottleneck_x493 0.5242362652745595
 x494_v3_t3 obj 0.527789767919421
 x494_v3_t3 one_v3 1.0
 x494_v3_t3 teammax_t3 1.0
 x494_v3_t3 teammin_t3 -1.0
 x494_v3_t3 slots_t3 -1.0
 x494_v3_t3 window_x494 1.0
 x494_v3_t3 bottleneck_x494 0.5021134709534526
 x495_v4_t3 obj 0.013465169970437398
 x495_v4_t3 one_v4 1.0
 x495_v4_t3 teammax_t3 1.0
 x495_v4_t3 teammin_t3 -1.0
 x495_v4_t3 slots_t3 -1.0
 x495_v4_t3 window_x495 1.0
 x495_v4_t3 bottleneck_x495 0.6422830441694631
 x496_v4_t3 obj 0.013465169970437398
 x496_v4_t3 one_v4 1.0
 x496_v4_t3 teammax_t3 1.0
 x496_v4_t3 teammin_t3 -1.0
 x496_v4_t3 slots_t3 -1.0
 x496_v4_t3 window_x496 1.0
 x496_v4_t3 bottleneck_x496 0.6422830441694631
 x497_v4_t3 obj 0.013465169970437398
 x497_v4_t3 one_v4 1.0
 x497_v4_t3 teammax_t3 1.0
 x497_v4_t3 teammin_t3 -1.0
 x497_v4_t3 slots_t3 -1.0
 x497_v4_t3 window_x497 1.0
 x497_v4_t3 bottleneck_x497 0.6422830441694631
 x498_v4_t3 obj 0.013465169970437398
 x498_v4_t3 one_v4 1.0
 x498_v4_t3 teammax_t3 1.0
 x498_v4_t3 teammin_t3 -1.0
 x498_v4_t3 slots_t3 -1.0
 x498_v4_t3 window_x498 1.0
 x498_v4_t3 bottleneck_x498 0.6422830441694631
 x499_v4_t3 obj 0.013465169970437398
 x499_v4_t3 one_v4 1.0
 x499_v4_t3 teammax_t3 1.0
 x499_v4_t3 teammin_t3 -1.0
 x499_v4_t3 slots_t3 -1.0
 x499_v4_t3 window_x499 1.0
 x499_v4_t3 bottleneck_x499 0.6422830441694631
 x500_v5_t3 obj 0.03597130252228218
 x500_v5_t3 one_v5 1.0
 x500_v5_t3 teammax_t3 1.0
 x500_v5_t3 teammin_t3 -1.0
 x500_v5_t3 slots_t3 -1.0
 x500_v5_t3 window_x500 1.0
 x500_v5_t3 bottleneck_x500 0.33556555920444847
 x501_v5_t3 obj 0.03597130252228218
 x501_v5_t3 one_v5 1.0
 x501_v5_t3 teammax_t3 1.0
 x501_v5_t3 teammin_t3 -1.0
 x501_v5_t3 slots_t3 -1.0
 x501_v5_t3 window_x501 1.0
 x501_v5_t3 bottleneck_x501 0.33556555920444847
 x502_v5_t3 obj 0.03597130252228218
 x502_v5_t3 one_v5 1.0
 x502_v5_t3 teammax_t3 1.0
 x502_v5_t3 teammin_t3 -1.0
 x502_v5_t3 slots_t3 -1.0
 x502_v5_t3 window_x502 1.0
 x502_v5_t3 bottleneck_x502 0.33556555920444847
 x503_v5_t3 obj 0.03597130252228218
 x503_v5_t3 one_v5 1.0
 x503_v5_t3 teammax_t3 1.0
 x503_v5_t3 teammin_t3 -1.0
 x503_v5_t3 slots_t3 -1.0
 x503_v5_t3 window_x503 1.0
 x503_v5_t3 bottleneck_x503 0.33556555920444847
 x504_v5_t3 obj 0.03597130252228218
 x504_v5_t3 one_v5 1.0
 x504_v5_t3 teammax_t3 1.0
 x504_v5_t3 teammin_t3 -1.0
 x504_v5_t3 slots_t3 -1.0
 x504_v5_t3 window_x504 1.0
 x504_v5_t3 bottleneck_x504 0.33556555920444847
 x505_v6_t3 obj 0.0024298608023858286
 x505_v6_t3 one_v6 1.0
 x505_v6_t3 teammax_t3 1.0
 x505_v6_t3 teammin_t3 -1.0
 x505_v6_t3 slots_t3 -1.0
 x505_v6_t3 window_x505 1.0
 x505_v6_t3 bottleneck_x505 0.328271073256121
 x506_v6_t3 obj 0.0024298608023858286
 x506_v6_t3 one_v6 1.0
 x506_v6_t3 teammax_t3 1.0
 x506_v6_t3 teammin_t3 -1.0
 x506_v6_t3 slots_t3 -1.0
 x506_v6_t3 window_x506 1.0
 x506_v6_t3 bottleneck_x506 0.328271073256121
 x507_v6_t3 obj 0.0024298608023858286
 x507_v6_t3 one_v6 1.0
 x507_v6_t3 teammax_t3 1.0
 x507_v6_t3 teammin_t3 -1.0
 x507_v6_t3 slots_t3 -1.0
 x507_v6_t3 window_x507 1.0
 x507_v6_t3 bottleneck_x507 0.328271073256121
 x508_v6_t3 obj 0.0024298608023858286
 x508_v6_t3 one_v6 1.0
 x508_v6_t3 teammax_t3 1.0
 x508_v6_t3 teammin_t3 -1.0
 x508_v6_t3 slots_t3 -1.0
 x508_v6_t3 window_x508 1.0
 x508_v6_t3 bottleneck_x508 0.328271073256121
 x509_v6_t3 obj 0.0024298608023858286
 x509_v6_t3 one_v6 1.0
 x509_v6_t3 teammax_t3 1.0
 x509_v6_t3 teammin_t3 -1.0
 x509_v6_t3 slots_t3 -1.0
 x509_v6_t3 window_x509 1.0
 x509_v6_t3 bottleneck_x509 0.328271073256121
 x510_v7_t3 obj 0.010256987396572919
 x510_v7_t3 one_v7 1.0
 x510_v7_t3 teammax_t3 1.0
 x510_v7_t3 teammin_t3 -1.0
 x510_v7_t3 slots_t3 -1.0
 x510_v7_t3 window_x510 1.0
 x510_v7_t3 bottleneck_x510 0.3945641032770503
 x511_v7_t3 obj 0.010256987396572919
 x511_v7_t3 one_v7 1.0
 x511_v7_t3 teammax_t3 1.0
 x511_v7_t3 teammin_t3 -1.0
 x511_v7_t3 slots_t3 -1.0
 x511_v7_t3 window_x511 1.0
 x511_v7_t3 bottleneck_x511 0.3945641032770503
 x512_v7_t3 obj 0.010256987396572919
 x512_v7_t3 one_v7 1.0
 x512_v7_t3 teammax_t3 1.0
 x512_v7_t3 teammin_t3 -1.0
 x512_v7_t3 slots_t3 -1.0
 x512_v7_t3 window_x512 1.0
 x512_v7_t3 bottleneck_x512 0.3945641032770503
 x513_v7_t3 obj 0.017296010051316292
 x513_v7_t3 one_v7 1.0
 x513_v7_t3 teammax_t3 1.0
 x513_v7_t3 teammin_t3 -1.0
 x513_v7_t3 slots_t3 -1.0
 x513_v7_t3 window_x513 1.0
 x513_v7_t3 bottleneck_x513 0.4390086363725426
 x514_v7_t3 obj 0.017296010051316292
 x514_v7_t3 one_v7 1.0
 x514_v7_t3 teammax_t3 1.0
 x514_v7_t3 teammin_t3 -1.0
 x514_v7_t3 slots_t3 -1.0
 x514_v7_t3 window_x514 1.0
 x514_v7_t3 bottleneck_x514 0.4390086363725426
 y0 obj -2.0
 y0 teammax_t0 -3.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.0
 y1 teammax_t1 -4.0
 y1 teammin_t1 2.0
 y1 tot_t1 -1.0
 y2 obj -4.0
 y2 teammax_t2 -8.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.0
 y3 teammax_t3 -2.0
 y3 teammin_t3 2.0
 y3 tot_t3 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t0_1 obj -1.0
 z_t0_1 slots_t0 1.0
 z_t0_2 obj -0.5
 z_t0_2 slots_t0 1.0
 z_t0_3 obj -0.3333333333333333
 z_t0_3 slots_t0 1.0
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
 tot_t0_0 window_x79 -1.0
 tot_t0_0 window_x80 -1.0
 tot_t0_0 window_x81 -1.0
 tot_t0_0 window_x82 -1.0
 tot_t0_0 window_x83 -1.0
 tot_t0_0 window_x84 -1.0
 tot_t0_0 window_x85 -1.0
 tot_t0_0 window_x86 -1.0
 tot_t0_0 window_x87 -1.0
 tot_t0_0 window_x88 -1.0
 tot_t0_0 window_x89 -1.0
 tot_t0_0 window_x355 -1.0
 tot_t0_0 window_x356 -1.0
 tot_t0_0 window_x357 -1.0
 tot_t0_0 window_x358 -1.0
 tot_t0_0 window_x359 -1.0
 tot_t0_0 window_x360 -1.0
 tot_t0_0 window_x361 -1.0
 tot_t0_0 window_x362 -1.0
 tot_t0_0 window_x363 -1.0
 tot_t0_0 window_x364 -1.0
 tot_t0_0 window_x365 -1.0
 tot_t0_0 window_x366 -1.0
 tot_t0_0 window_x367 -1.0
 tot_t0_0 window_x368 -1.0
 tot_t0_0 window_x369 -1.0
 tot_t0_0 window_x370 -1.0
 tot_t0_0 window_x371 -1.0
 tot_t0_0 window_x372 -1.0
 tot_t0_0 window_x373 -1.0
 tot_t0_0 window_x374 -1.0
 tot_t0_0 window_x375 -1.0
 tot_t0_0 window_x376 -1.0
 tot_t0_0 window_x377 -1.0
 tot_t0_0 window_x378 -1.0
 tot_t0_0 window_x379 -1.0
 tot_t0_0 window_x380 -1.0
 tot_t0_0 window_x381 -1.0
 tot_t0_0 window_x382 -1.0
 tot_t0_0 window_x383 -1.0
 tot_t0_0 window_x384 -1.0
 tot_t0_0 window_x385 -1.0
 tot_t0_0 window_x386 -1.0
 tot_t0_0 window_x387 -1.0
 tot_t0_0 window_x388 -1.0
 tot_t0_0 window_x389 -1.0
 tot_t0_0 window_x390 -1.0
 tot_t0_0 window_x391 -1.0
 tot_t0_0 window_x392 -1.0
 tot_t0_0 window_x393 -1.0
 tot_t0_0 window_x394 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 z_t1_3 obj -0.3333333333333333
 z_t1_3 slots_t1 1.0
 z_t1_4 obj -0.25
 z_t1_4 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x150 -1.0
 tot_t1_0 window_x151 -1.0
 tot_t1_0 window_x152 -1.0
 tot_t1_0 window_x153 -1.0
 tot_t1_0 window_x154 -1.0
 tot_t1_0 window_x155 -1.0
 tot_t1_0 window_x156 -1.0
 tot_t1_0 window_x157 -1.0
 tot_t1_0 window_x158 -1.0
 tot_t1_0 window_x159 -1.0
 tot_t1_0 window_x160 -1.0
 tot_t1_0 window_x161 -1.0
 tot_t1_0 window_x162 -1.0
 tot_t1_0 window_x163 -1.0
 tot_t1_0 window_x164 -1.0
 tot_t1_0 window_x165 -1.0
 tot_t1_0 window_x166 -1.0
 tot_t1_0 window_x167 -1.0
 tot_t1_0 window_x168 -1.0
 tot_t1_0 window_x169 -1.0
 tot_t1_0 window_x170 -1.0
 tot_t1_0 window_x171 -1.0
 tot_t1_0 window_x172 -1.0
 tot_t1_0 window_x173 -1.0
 tot_t1_0 window_x174 -1.0
 tot_t1_0 window_x175 -1.0
 tot_t1_0 window_x176 -1.0
 tot_t1_0 window_x177 -1.0
 tot_t1_0 window_x178 -1.0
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
 tot_t1_0 window_x412 -1.0
 tot_t1_0 window_x413 -1.0
 tot_t1_0 window_x414 -1.0
 tot_t1_0 window_x415 -1.0
 tot_t1_0 window_x416 -1.0
 tot_t1_0 window_x417 -1.0
 tot_t1_0 window_x418 -1.0
 tot_t1_0 window_x419 -1.0
 tot_t1_0 window_x420 -1.0
 tot_t1_0 window_x421 -1.0
 tot_t1_0 window_x422 -1.0
 tot_t1_0 window_x423 -1.0
 tot_t1_0 window_x424 -1.0
 tot_t1_0 window_x425 -1.0
 tot_t1_0 window_x426 -1.0
 tot_t1_0 window_x427 -1.0
 tot_t1_0 window_x428 -1.0
 tot_t1_0 window_x429 -1.0
 tot_t1_0 window_x430 -1.0
 tot_t1_0 window_x431 -1.0
 tot_t1_0 window_x432 -1.0
 tot_t1_0 window_x433 -1.0
 tot_t1_0 window_x434 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t2_0 window_x225 -1.0
 tot_t2_0 window_x226 -1.0
 tot_t2_0 window_x227 -1.0
 tot_t2_0 window_x228 -1.0
 tot_t2_0 window_x229 -1.0
 tot_t2_0 window_x230 -1.0
 tot_t2_0 window_x231 -1.0
 tot_t2_0 window_x232 -1.0
 tot_t2_0 window_x233 -1.0
 tot_t2_0 window_x234 -1.0
 tot_t2_0 window_x235 -1.0
 tot_t2_0 window_x236 -1.0
 tot_t2_0 window_x237 -1.0
 tot_t2_0 window_x238 -1.0
 tot_t2_0 window_x239 -1.0
 tot_t2_0 window_x240 -1.0
 tot_t2_0 window_x241 -1.0
 tot_t2_0 window_x242 -1.0
 tot_t2_0 window_x243 -1.0
 tot_t2_0 window_x244 -1.0
 tot_t2_0 window_x245 -1.0
 tot_t2_0 window_x246 -1.0
 tot_t2_0 window_x247 -1.0
 tot_t2_0 window_x248 -1.0
 tot_t2_0 window_x249 -1.0
 tot_t2_0 window_x250 -1.0
 tot_t2_0 window_x251 -1.0
 tot_t2_0 window_x252 -1.0
 tot_t2_0 window_x253 -1.0
 tot_t2_0 window_x254 -1.0
 tot_t2_0 window_x255 -1.0
 tot_t2_0 window_x256 -1.0
 tot_t2_0 window_x257 -1.0
 tot_t2_0 window_x258 -1.0
 tot_t2_0 window_x259 -1.0
 tot_t2_0 window_x260 -1.0
 tot_t2_0 window_x261 -1.0
 tot_t2_0 window_x262 -1.0
 tot_t2_0 window_x263 -1.0
 tot_t2_0 window_x264 -1.0
 tot_t2_0 window_x265 -1.0
 tot_t2_0 window_x266 -1.0
 tot_t2_0 window_x267 -1.0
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
 tot_t2_0 window_x467 -1.0
 tot_t2_0 window_x468 -1.0
 tot_t2_0 window_x469 -1.0
 tot_t2_0 window_x470 -1.0
 tot_t2_0 window_x471 -1.0
 tot_t2_0 window_x472 -1.0
 tot_t2_0 window_x473 -1.0
 tot_t2_0 window_x474 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t3_1 obj -1.0
 z_t3_1 slots_t3 1.0
 z_t3_2 obj -0.5
 z_t3_2 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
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
 tot_t3_0 window_x302 -1.0
 tot_t3_0 window_x303 -1.0
 tot_t3_0 window_x304 -1.0
 tot_t3_0 window_x305 -1.0
 tot_t3_0 window_x306 -1.0
 tot_t3_0 window_x307 -1.0
 tot_t3_0 window_x308 -1.0
 tot_t3_0 window_x309 -1.0
 tot_t3_0 window_x310 -1.0
 tot_t3_0 window_x311 -1.0
 tot_t3_0 window_x312 -1.0
 tot_t3_0 window_x313 -1.0
 tot_t3_0 window_x314 -1.0
 tot_t3_0 window_x315 -1.0
 tot_t3_0 window_x316 -1.0
 tot_t3_0 window_x317 -1.0
 tot_t3_0 window_x318 -1.0
 tot_t3_0 window_x319 -1.0
 tot_t3_0 window_x320 -1.0
 tot_t3_0 window_x321 -1.0
 tot_t3_0 window_x322 -1.0
 tot_t3_0 window_x323 -1.0
 tot_t3_0 window_x324 -1.0
 tot_t3_0 window_x325 -1.0
 tot_t3_0 window_x326 -1.0
 tot_t3_0 window_x327 -1.0
 tot_t3_0 window_x328 -1.0
 tot_t3_0 window_x329 -1.0
 tot_t3_0 window_x330 -1.0
 tot_t3_0 window_x331 -1.0
 tot_t3_0 window_x332 -1.0
 tot_t3_0 window_x333 -1.0
 tot_t3_0 window_x334 -1.0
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
 BV bnd x7_v0_t0
 BV bnd x8_v0_t0
 BV bnd x9_v0_t0
 BV bnd x10_v0_t0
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
 BV bnd x21_v1_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v2_t0
 BV bnd x27_v2_t0
 BV bnd x28_v2_t0
 BV bnd x29_v2_t0
 BV bnd x30_v2_t0
 BV bnd x31_v2_t0
 BV bnd x32_v2_t0
 BV bnd x33_v2_t0
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 BV bnd x38_v3_t0
 BV bnd x39_v3_t0
 BV bnd x40_v3_t0
 BV bnd x41_v3_t0
 BV bnd x42_v3_t0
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
 BV bnd x53_v4_t0
 BV bnd x54_v4_t0
 BV bnd x55_v5_t0
 BV bnd x56_v5_t0
 BV bnd x57_v5_t0
 BV bnd x58_v5_t0
 BV bnd x59_v5_t0
 BV bnd x60_v5_t0
 BV bnd x61_v5_t0
 BV bnd x62_v5_t0
 BV bnd x63_v5_t0
 BV bnd x64_v5_t0
 BV bnd x65_v5_t0
 BV bnd x66_v5_t0
 BV bnd x67_v5_t0
 BV bnd x68_v6_t0
 BV bnd x69_v6_t0
 BV bnd x70_v6_t0
 BV bnd x71_v6_t0
 BV bnd x72_v6_t0
 BV bnd x73_v6_t0
 BV bnd x74_v6_t0
 BV bnd x75_v6_t0
 BV bnd x76_v6_t0
 BV bnd x77_v6_t0
 BV bnd x78_v6_t0
 BV bnd x79_v7_t0
 BV bnd x80_v7_t0
 BV bnd x81_v7_t0
 BV bnd x82_v7_t0
 BV bnd x83_v7_t0
 BV bnd x84_v7_t0
 BV bnd x85_v7_t0
 BV bnd x86_v7_t0
 BV bnd x87_v7_t0
 BV bnd x88_v7_t0
 BV bnd x89_v7_t0
 BV bnd x90_v0_t1
 BV bnd x91_v0_t1
 BV bnd x92_v0_t1
 BV bnd x93_v0_t1
 BV bnd x94_v0_t1
 BV bnd x95_v0_t1
 BV bnd x96_v0_t1
 BV bnd x97_v0_t1
 BV bnd x98_v0_t1
 BV bnd x99_v0_t1
 BV bnd x100_v0_t1
 BV bnd x101_v1_t1
 BV bnd x102_v1_t1
 BV bnd x103_v1_t1
 BV bnd x104_v1_t1
 BV bnd x105_v1_t1
 BV bnd x106_v1_t1
 BV bnd x107_v1_t1
 BV bnd x108_v1_t1
 BV bnd x109_v1_t1
 BV bnd x110_v1_t1
 BV bnd x111_v2_t1
 BV bnd x112_v2_t1
 BV bnd x113_v2_t1
 BV bnd x114_v2_t1
 BV bnd x115_v2_t1
 BV bnd x116_v2_t1
 BV bnd x117_v2_t1
 BV bnd x118_v2_t1
 BV bnd x119_v2_t1
 BV bnd x120_v2_t1
 BV bnd x121_v2_t1
 BV bnd x122_v3_t1
 BV bnd x123_v3_t1
 BV bnd x124_v3_t1
 BV bnd x125_v3_t1
 BV bnd x126_v3_t1
 BV bnd x127_v3_t1
 BV bnd x128_v3_t1
 BV bnd x129_v3_t1
 BV bnd x130_v3_t1
 BV bnd x131_v4_t1
 BV bnd x132_v4_t1
 BV bnd x133_v4_t1
 BV bnd x134_v4_t1
 BV bnd x135_v4_t1
 BV bnd x136_v4_t1
 BV bnd x137_v4_t1
 BV bnd x138_v4_t1
 BV bnd x139_v4_t1
 BV bnd x140_v4_t1
 BV bnd x141_v4_t1
 BV bnd x142_v4_t1
 BV bnd x143_v4_t1
 BV bnd x144_v5_t1
 BV bnd x145_v5_t1
 BV bnd x146_v5_t1
 BV bnd x147_v5_t1
 BV bnd x148_v5_t1
 BV bnd x149_v5_t1
 BV bnd x150_v5_t1
 BV bnd x151_v5_t1
 BV bnd x152_v5_t1
 BV bnd x153_v5_t1
 BV bnd x154_v5_t1
 BV bnd x155_v5_t1
 BV bnd x156_v5_t1
 BV bnd x157_v5_t1
 BV bnd x158_v5_t1
 BV bnd x159_v6_t1
 BV bnd x160_v6_t1
 BV bnd x161_v6_t1
 BV bnd x162_v6_t1
 BV bnd x163_v6_t1
 BV bnd x164_v6_t1
 BV bnd x165_v6_t1
 BV bnd x166_v6_t1
 BV bnd x167_v6_t1
 BV bnd x168_v6_t1
 BV bnd x169_v6_t1
 BV bnd x170_v7_t1
 BV bnd x171_v7_t1
 BV bnd x172_v7_t1
 BV bnd x173_v7_t1
 BV bnd x174_v7_t1
 BV bnd x175_v7_t1
 BV bnd x176_v7_t1
 BV bnd x177_v7_t1
 BV bnd x178_v7_t1
 BV bnd x179_v0_t2
 BV bnd x180_v0_t2
 BV bnd x181_v0_t2
 BV bnd x182_v0_t2
 BV bnd x183_v0_t2
 BV bnd x184_v0_t2
 BV bnd x185_v0_t2
 BV bnd x186_v0_t2
 BV bnd x187_v0_t2
 BV bnd x188_v0_t2
 BV bnd x189_v0_t2
 BV bnd x190_v0_t2
 BV bnd x191_v1_t2
 BV bnd x192_v1_t2
 BV bnd x193_v1_t2
 BV bnd x194_v1_t2
 BV bnd x195_v1_t2
 BV bnd x196_v1_t2
 BV bnd x197_v1_t2
 BV bnd x198_v1_t2
 BV bnd x199_v1_t2
 BV bnd x200_v1_t2
 BV bnd x201_v2_t2
 BV bnd x202_v2_t2
 BV bnd x203_v2_t2
 BV bnd x204_v2_t2
 BV bnd x205_v2_t2
 BV bnd x206_v2_t2
 BV bnd x207_v2_t2
 BV bnd x208_v2_t2
 BV bnd x209_v2_t2
 BV bnd x210_v2_t2
 BV bnd x211_v2_t2
 BV bnd x212_v3_t2
 BV bnd x213_v3_t2
 BV bnd x214_v3_t2
 BV bnd x215_v3_t2
 BV bnd x216_v3_t2
 BV bnd x217_v3_t2
 BV bnd x218_v3_t2
 BV bnd x219_v3_t2
 BV bnd x220_v3_t2
 BV bnd x221_v3_t2
 BV bnd x222_v3_t2
 BV bnd x223_v3_t2
 BV bnd x224_v3_t2
 BV bnd x225_v3_t2
 BV bnd x226_v4_t2
 BV bnd x227_v4_t2
 BV bnd x228_v4_t2
 BV bnd x229_v4_t2
 BV bnd x230_v4_t2
 BV bnd x231_v4_t2
 BV bnd x232_v4_t2
 BV bnd x233_v4_t2
 BV bnd x234_v4_t2
 BV bnd x235_v5_t2
 BV bnd x236_v5_t2
 BV bnd x237_v5_t2
 BV bnd x238_v5_t2
 BV bnd x239_v5_t2
 BV bnd x240_v5_t2
 BV bnd x241_v5_t2
 BV bnd x242_v5_t2
 BV bnd x243_v5_t2
 BV bnd x244_v5_t2
 BV bnd x245_v5_t2
 BV bnd x246_v5_t2
 BV bnd x247_v6_t2
 BV bnd x248_v6_t2
 BV bnd x249_v6_t2
 BV bnd x250_v6_t2
 BV bnd x251_v6_t2
 BV bnd x252_v6_t2
 BV bnd x253_v6_t2
 BV bnd x254_v6_t2
 BV bnd x255_v7_t2
 BV bnd x256_v7_t2
 BV bnd x257_v7_t2
 BV bnd x258_v7_t2
 BV bnd x259_v7_t2
 BV bnd x260_v7_t2
 BV bnd x261_v7_t2
 BV bnd x262_v7_t2
 BV bnd x263_v7_t2
 BV bnd x264_v7_t2
 BV bnd x265_v7_t2
 BV bnd x266_v7_t2
 BV bnd x267_v7_t2
 BV bnd x268_v0_t3
 BV bnd x269_v0_t3
 BV bnd x270_v0_t3
 BV bnd x271_v0_t3
 BV bnd x272_v0_t3
 BV bnd x273_v0_t3
 BV bnd x274_v0_t3
 BV bnd x275_v0_t3
 BV bnd x276_v0_t3
 BV bnd x277_v0_t3
 BV bnd x278_v0_t3
 BV bnd x279_v0_t3
 BV bnd x280_v1_t3
 BV bnd x281_v1_t3
 BV bnd x282_v1_t3
 BV bnd x283_v1_t3
 BV bnd x284_v1_t3
 BV bnd x285_v1_t3
 BV bnd x286_v1_t3
 BV bnd x287_v1_t3
 BV bnd x288_v1_t3
 BV bnd x289_v1_t3
 BV bnd x290_v2_t3
 BV bnd x291_v2_t3
 BV bnd x292_v2_t3
 BV bnd x293_v2_t3
 BV bnd x294_v2_t3
 BV bnd x295_v2_t3
 BV bnd x296_v2_t3
 BV bnd x297_v2_t3
 BV bnd x298_v2_t3
 BV bnd x299_v2_t3
 BV bnd x300_v2_t3
 BV bnd x301_v2_t3
 BV bnd x302_v3_t3
 BV bnd x303_v3_t3
 BV bnd x304_v3_t3
 BV bnd x305_v3_t3
 BV bnd x306_v3_t3
 BV bnd x307_v3_t3
 BV bnd x308_v3_t3
 BV bnd x309_v3_t3
 BV bnd x310_v3_t3
 BV bnd x311_v3_t3
 BV bnd x312_v3_t3
 BV bnd x313_v3_t3
 BV bnd x314_v3_t3
 BV bnd x315_v4_t3
 BV bnd x316_v4_t3
 BV bnd x317_v4_t3
 BV bnd x318_v4_t3
 BV bnd x319_v4_t3
 BV bnd x320_v4_t3
 BV bnd x321_v4_t3
 BV bnd x322_v4_t3
 BV bnd x323_v4_t3
 BV bnd x324_v5_t3
 BV bnd x325_v5_t3
 BV bnd x326_v5_t3
 BV bnd x327_v5_t3
 BV bnd x328_v5_t3
 BV bnd x329_v5_t3
 BV bnd x330_v5_t3
 BV bnd x331_v5_t3
 BV bnd x332_v5_t3
 BV bnd x333_v5_t3
 BV bnd x334_v5_t3
 BV bnd x335_v6_t3
 BV bnd x336_v6_t3
 BV bnd x337_v6_t3
 BV bnd x338_v6_t3
 BV bnd x339_v6_t3
 BV bnd x340_v6_t3
 BV bnd x341_v6_t3
 BV bnd x342_v6_t3
 BV bnd x343_v7_t3
 BV bnd x344_v7_t3
 BV bnd x345_v7_t3
 BV bnd x346_v7_t3
 BV bnd x347_v7_t3
 BV bnd x348_v7_t3
 BV bnd x349_v7_t3
 BV bnd x350_v7_t3
 BV bnd x351_v7_t3
 BV bnd x352_v7_t3
 BV bnd x353_v7_t3
 BV bnd x354_v7_t3
 BV bnd x355_v0_t0
 BV bnd x356_v0_t0
 BV bnd x357_v0_t0
 BV bnd x358_v0_t0
 BV bnd x359_v0_t0
 BV bnd x360_v1_t0
 BV bnd x361_v1_t0
 BV bnd x362_v1_t0
 BV bnd x363_v1_t0
 BV bnd x364_v1_t0
 BV bnd x365_v2_t0
 BV bnd x366_v2_t0
 BV bnd x367_v2_t0
 BV bnd x368_v2_t0
 BV bnd x369_v2_t0
 BV bnd x370_v3_t0
 BV bnd x371_v3_t0
 BV bnd x372_v3_t0
 BV bnd x373_v3_t0
 BV bnd x374_v3_t0
 BV bnd x375_v4_t0
 BV bnd x376_v4_t0
 BV bnd x377_v4_t0
 BV bnd x378_v4_t0
 BV bnd x379_v4_t0
 BV bnd x380_v5_t0
 BV bnd x381_v5_t0
 BV bnd x382_v5_t0
 BV bnd x383_v5_t0
 BV bnd x384_v5_t0
 BV bnd x385_v6_t0
 BV bnd x386_v6_t0
 BV bnd x387_v6_t0
 BV bnd x388_v6_t0
 BV bnd x389_v6_t0
 BV bnd x390_v7_t0
 BV bnd x391_v7_t0
 BV bnd x392_v7_t0
 BV bnd x393_v7_t0
 BV bnd x394_v7_t0
 BV bnd x395_v0_t1
 BV bnd x396_v0_t1
 BV bnd x397_v0_t1
 BV bnd x398_v0_t1
 BV bnd x399_v0_t1
 BV bnd x400_v1_t1
 BV bnd x401_v1_t1
 BV bnd x402_v1_t1
 BV bnd x403_v1_t1
 BV bnd x404_v1_t1
 BV bnd x405_v2_t1
 BV bnd x406_v2_t1
 BV bnd x407_v2_t1
 BV bnd x408_v2_t1
 BV bnd x409_v2_t1
 BV bnd x410_v3_t1
 BV bnd x411_v3_t1
 BV bnd x412_v3_t1
 BV bnd x413_v3_t1
 BV bnd x414_v3_t1
 BV bnd x415_v4_t1
 BV bnd x416_v4_t1
 BV bnd x417_v4_t1
 BV bnd x418_v4_t1
 BV bnd x419_v4_t1
 BV bnd x420_v5_t1
 BV bnd x421_v5_t1
 BV bnd x422_v5_t1
 BV bnd x423_v5_t1
 BV bnd x424_v5_t1
 BV bnd x425_v6_t1
 BV bnd x426_v6_t1
 BV bnd x427_v6_t1
 BV bnd x428_v6_t1
 BV bnd x429_v6_t1
 BV bnd x430_v7_t1
 BV bnd x431_v7_t1
 BV bnd x432_v7_t1
 BV bnd x433_v7_t1
 BV bnd x434_v7_t1
 BV bnd x435_v0_t2
 BV bnd x436_v0_t2
 BV bnd x437_v0_t2
 BV bnd x438_v0_t2
 BV bnd x439_v0_t2
 BV bnd x440_v1_t2
 BV bnd x441_v1_t2
 BV bnd x442_v1_t2
 BV bnd x443_v1_t2
 BV bnd x444_v1_t2
 BV bnd x445_v2_t2
 BV bnd x446_v2_t2
 BV bnd x447_v2_t2
 BV bnd x448_v2_t2
 BV bnd x449_v2_t2
 BV bnd x450_v3_t2
 BV bnd x451_v3_t2
 BV bnd x452_v3_t2
 BV bnd x453_v3_t2
 BV bnd x454_v3_t2
 BV bnd x455_v4_t2
 BV bnd x456_v4_t2
 BV bnd x457_v4_t2
 BV bnd x458_v4_t2
 BV bnd x459_v4_t2
 BV bnd x460_v5_t2
 BV bnd x461_v5_t2
 BV bnd x462_v5_t2
 BV bnd x463_v5_t2
 BV bnd x464_v5_t2
 BV bnd x465_v6_t2
 BV bnd x466_v6_t2
 BV bnd x467_v6_t2
 BV bnd x468_v6_t2
 BV bnd x469_v6_t2
 BV bnd x470_v7_t2
 BV bnd x471_v7_t2
 BV bnd x472_v7_t2
 BV bnd x473_v7_t2
 BV bnd x474_v7_t2
 BV bnd x475_v0_t3
 BV bnd x476_v0_t3
 BV bnd x477_v0_t3
 BV bnd x478_v0_t3
 BV bnd x479_v0_t3
 BV bnd x480_v1_t3
 BV bnd x481_v1_t3
 BV bnd x482_v1_t3
 BV bnd x483_v1_t3
 BV bnd x484_v1_t3
 BV bnd x485_v2_t3
 BV bnd x486_v2_t3
 BV bnd x487_v2_t3
 BV bnd x488_v2_t3
 BV bnd x489_v2_t3
 BV bnd x490_v3_t3
 BV bnd x491_v3_t3
 BV bnd x492_v3_t3
 BV bnd x493_v3_t3
 BV bnd x494_v3_t3
 BV bnd x495_v4_t3
 BV bnd x496_v4_t3
 BV bnd x497_v4_t3
 BV bnd x498_v4_t3
 BV bnd x499_v4_t3
 BV bnd x500_v5_t3
 BV bnd x501_v5_t3
 BV bnd x502_v5_t3
 BV bnd x503_v5_t3
 BV bnd x504_v5_t3
 BV bnd x505_v6_t3
 BV bnd x506_v6_t3
 BV bnd x507_v6_t3
 BV bnd x508_v6_t3
 BV bnd x509_v6_t3
 BV bnd x510_v7_t3
 BV bnd x511_v7_t3
 BV bnd x512_v7_t3
 BV bnd x513_v7_t3
 BV bnd x514_v7_t3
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
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 UP bnd z_t2_5 1.0
 UP bnd z_t2_6 1.0
 UP bnd z_t2_7 1.0
 UP bnd z_t2_8 1.0
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 BV bnd tot_t3_0
ENDATA
