NAME teams-40-minmax-length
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.05122292469598918
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.6645545132426282
 x1_v0_t0 obj 0.05122292469598918
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.6645545132426282
 x2_v0_t0 obj 0.05122292469598918
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.6645545132426282
 x3_v0_t0 obj 0.05122292469598918
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.6645545132426282
 x4_v0_t0 obj 0.05122292469598918
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.6645545132426282
 x5_v0_t0 obj 0.05122292469598918
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.6645545132426282
 x6_v0_t0 obj 0.05122292469598918
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.6645545132426282
 x7_v0_t0 obj 0.05122292469598918
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.6645545132426282
 x8_v0_t0 obj 0.05122292469598918
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.6645545132426282
 x9_v1_t0 obj 0.2402713046374626
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.8164830301845104
 x10_v1_t0 obj 0.2402713046374626
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.8164830301845104
 x11_v1_t0 obj 0.2402713046374626
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.8164830301845104
 x12_v1_t0 obj 0.2402713046374626
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.8164830301845104
 x13_v1_t0 obj 0.2402713046374626
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.8164830301845104
 x14_v1_t0 obj 0.2402713046374626
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.8164830301845104
 x15_v1_t0 obj 0.2402713046374626
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.8164830301845104
 x16_v1_t0 obj 0.2402713046374626
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.8164830301845104
 x17_v2_t0 obj 0.05063715263957057
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.5896872181381627
 x18_v2_t0 obj 0.07100558735106756
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.5863733648009133
 x19_v2_t0 obj 0.12242126848750692
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.592805017993001
 x20_v2_t0 obj 0.1241352758947711
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.592693725711874
 x21_v2_t0 obj 0.05486186580805483
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.5892498788513509
 x22_v2_t0 obj 0.053906299442346046
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.589350504969678
 x23_v2_t0 obj 0.05058544711084455
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.5896949867176973
 x24_v2_t0 obj 0.052677823401997156
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.589509650299225
 x25_v2_t0 obj 0.05782359889342765
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.5890524721267357
 x26_v2_t0 obj 0.13073364352575179
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x26_v2_t0 bottleneck_x26 0.592357649074583
 x27_v2_t0 obj 0.12468671814238824
 x27_v2_t0 one_v2 1.0
 x27_v2_t0 teammax_t0 1.0
 x27_v2_t0 teammin_t0 -1.0
 x27_v2_t0 slots_t0 -1.0
 x27_v2_t0 window_x27 1.0
 x27_v2_t0 bottleneck_x27 0.5926755148754004
 x28_v3_t0 obj 0.210041241294353
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.7245356749948785
 x29_v3_t0 obj 0.05704568115003622
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.727644640737772
 x30_v3_t0 obj 0.04295584113429503
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.730635513765756
 x31_v3_t0 obj 0.042990979994297136
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.7306317679979593
 x32_v3_t0 obj 0.04359299382545004
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.7305343851924891
 x33_v3_t0 obj 0.046421842604804246
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.7301126055528595
 x34_v3_t0 obj 0.020537020020811984
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.775703553113075
 x35_v3_t0 obj 0.04711579642007298
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x35_v3_t0 bottleneck_x35 0.7300207553608841
 x36_v3_t0 obj 0.047120711667408256
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x36_v3_t0 bottleneck_x36 0.730021424757288
 x37_v3_t0 obj 0.21038871401953524
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x37_v3_t0 bottleneck_x37 0.7245342489470419
 x38_v4_t0 obj 0.06656794059547448
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.5573694220523184
 x39_v4_t0 obj 0.08257666014100684
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.5547357380434612
 x40_v4_t0 obj 0.05773870026505202
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x40_v4_t0 bottleneck_x40 0.5580700571719813
 x41_v4_t0 obj 0.06786313274001222
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x41_v4_t0 bottleneck_x41 0.557257403737894
 x42_v4_t0 obj 0.06513866676380699
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x42_v4_t0 bottleneck_x42 0.5574840672456979
 x43_v4_t0 obj 0.06695906588123329
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x43_v4_t0 bottleneck_x43 0.55735845697637
 x44_v4_t0 obj 0.06442610022854751
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x44_v4_t0 bottleneck_x44 0.5575625213362291
 x45_v4_t0 obj 0.06474138889849908
 x45_v4_t0 one_v4 1.0
 x45_v4_t0 teammax_t0 1.0
 x45_v4_t0 teammin_t0 -1.0
 x45_v4_t0 slots_t0 -1.0
 x45_v4_t0 window_x45 1.0
 x45_v4_t0 bottleneck_x45 0.5575495645342201
 x46_v4_t0 obj 0.07430989039773155
 x46_v4_t0 one_v4 1.0
 x46_v4_t0 teammax_t0 1.0
 x46_v4_t0 teammin_t0 -1.0
 x46_v4_t0 slots_t0 -1.0
 x46_v4_t0 window_x46 1.0
 x46_v4_t0 bottleneck_x46 0.5568850374019175
 x47_v4_t0 obj 0.033662544295868714
 x47_v4_t0 one_v4 1.0
 x47_v4_t0 teammax_t0 1.0
 x47_v4_t0 teammin_t0 -1.0
 x47_v4_t0 slots_t0 -1.0
 x47_v4_t0 window_x47 1.0
 x47_v4_t0 bottleneck_x47 0.5624965354408776
 x48_v4_t0 obj 0.1424921792315381
 x48_v4_t0 one_v4 1.0
 x48_v4_t0 teammax_t0 1.0
 x48_v4_t0 teammin_t0 -1.0
 x48_v4_t0 slots_t0 -1.0
 x48_v4_t0 window_x48 1.0
 x48_v4_t0 bottleneck_x48 0.5600734982294977
 x49_v4_t0 obj 0.15350437753180776
 x49_v4_t0 one_v4 1.0
 x49_v4_t0 teammax_t0 1.0
 x49_v4_t0 teammin_t0 -1.0
 x49_v4_t0 slots_t0 -1.0
 x49_v4_t0 window_x49 1.0
 x49_v4_t0 bottleneck_x49 0.5595511737683281
 x50_v4_t0 obj 0.15357496086685557
 x50_v4_t0 one_v4 1.0
 x50_v4_t0 teammax_t0 1.0
 x50_v4_t0 teammin_t0 -1.0
 x50_v4_t0 slots_t0 -1.0
 x50_v4_t0 window_x50 1.0
 x50_v4_t0 bottleneck_x50 0.5595405804050909
 x51_v5_t0 obj 0.24779561423885973
 x51_v5_t0 one_v5 1.0
 x51_v5_t0 teammax_t0 1.0
 x51_v5_t0 teammin_t0 -1.0
 x51_v5_t0 slots_t0 -1.0
 x51_v5_t0 window_x51 1.0
 x51_v5_t0 bottleneck_x51 0.6091987701273514
 x52_v5_t0 obj 0.24779561423885973
 x52_v5_t0 one_v5 1.0
 x52_v5_t0 teammax_t0 1.0
 x52_v5_t0 teammin_t0 -1.0
 x52_v5_t0 slots_t0 -1.0
 x52_v5_t0 window_x52 1.0
 x52_v5_t0 bottleneck_x52 0.6091987701273514
 x53_v5_t0 obj 0.24779561423885973
 x53_v5_t0 one_v5 1.0
 x53_v5_t0 teammax_t0 1.0
 x53_v5_t0 teammin_t0 -1.0
 x53_v5_t0 slots_t0 -1.0
 x53_v5_t0 window_x53 1.0
 x53_v5_t0 bottleneck_x53 0.6091987701273514
 x54_v5_t0 obj 0.24779561423885973
 x54_v5_t0 one_v5 1.0
 x54_v5_t0 teammax_t0 1.0
 x54_v5_t0 teammin_t0 -1.0
 x54_v5_t0 slots_t0 -1.0
 x54_v5_t0 window_x54 1.0
 x54_v5_t0 bottleneck_x54 0.6091987701273514
 x55_v5_t0 obj 0.24779561423885973
 x55_v5_t0 one_v5 1.0
 x55_v5_t0 teammax_t0 1.0
 x55_v5_t0 teammin_t0 -1.0
 x55_v5_t0 slots_t0 -1.0
 x55_v5_t0 window_x55 1.0
 x55_v5_t0 bottleneck_x55 0.6091987701273514
 x56_v5_t0 obj 0.24779561423885973
 x56_v5_t0 one_v5 1.0
 x56_v5_t0 teammax_t0 1.0
 x56_v5_t0 teammin_t0 -1.0
 x56_v5_t0 slots_t0 -1.0
 x56_v5_t0 window_x56 1.0
 x56_v5_t0 bottleneck_x56 0.6091987701273514
 x57_v5_t0 obj 0.24779561423885973
 x57_v5_t0 one_v5 1.0
 x57_v5_t0 teammax_t0 1.0
 x57_v5_t0 teammin_t0 -1.0
 x57_v5_t0 slots_t0 -1.0
 x57_v5_t0 window_x57 1.0
 x57_v5_t0 bottleneck_x57 0.6091987701273514
 x58_v5_t0 obj 0.24779561423885973
 x58_v5_t0 one_v5 1.0
 x58_v5_t0 teammax_t0 1.0
 x58_v5_t0 teammin_t0 -1.0
 x58_v5_t0 slots_t0 -1.0
 x58_v5_t0 window_x58 1.0
 x58_v5_t0 bottleneck_x58 0.6091987701273514
 x59_v5_t0 obj 0.24779561423885973
 x59_v5_t0 one_v5 1.0
 x59_v5_t0 teammax_t0 1.0
 x59_v5_t0 teammin_t0 -1.0
 x59_v5_t0 slots_t0 -1.0
 x59_v5_t0 window_x59 1.0
 x59_v5_t0 bottleneck_x59 0.6091987701273514
 x60_v6_t0 obj 0.07154088272114553
 x60_v6_t0 one_v6 1.0
 x60_v6_t0 teammax_t0 1.0
 x60_v6_t0 teammin_t0 -1.0
 x60_v6_t0 slots_t0 -1.0
 x60_v6_t0 window_x60 1.0
 x60_v6_t0 bottleneck_x60 0.571758948037064
 x61_v6_t0 obj 0.08781090426169463
 x61_v6_t0 one_v6 1.0
 x61_v6_t0 teammax_t0 1.0
 x61_v6_t0 teammin_t0 -1.0
 x61_v6_t0 slots_t0 -1.0
 x61_v6_t0 window_x61 1.0
 x61_v6_t0 bottleneck_x61 0.568546758669156
 x62_v6_t0 obj 0.11093093760906801
 x62_v6_t0 one_v6 1.0
 x62_v6_t0 teammax_t0 1.0
 x62_v6_t0 teammin_t0 -1.0
 x62_v6_t0 slots_t0 -1.0
 x62_v6_t0 window_x62 1.0
 x62_v6_t0 bottleneck_x62 0.5652838622214967
 x63_v6_t0 obj 0.11125666432493195
 x63_v6_t0 one_v6 1.0
 x63_v6_t0 teammax_t0 1.0
 x63_v6_t0 teammin_t0 -1.0
 x63_v6_t0 slots_t0 -1.0
 x63_v6_t0 window_x63 1.0
 x63_v6_t0 bottleneck_x63 0.5652603337757554
 x64_v6_t0 obj 0.10883063986618359
 x64_v6_t0 one_v6 1.0
 x64_v6_t0 teammax_t0 1.0
 x64_v6_t0 teammin_t0 -1.0
 x64_v6_t0 slots_t0 -1.0
 x64_v6_t0 window_x64 1.0
 x64_v6_t0 bottleneck_x64 0.5653877723850771
 x65_v6_t0 obj 0.07535891745809063
 x65_v6_t0 one_v6 1.0
 x65_v6_t0 teammax_t0 1.0
 x65_v6_t0 teammin_t0 -1.0
 x65_v6_t0 slots_t0 -1.0
 x65_v6_t0 window_x65 1.0
 x65_v6_t0 bottleneck_x65 0.5714998215663165
 x66_v6_t0 obj 0.07619421903208352
 x66_v6_t0 one_v6 1.0
 x66_v6_t0 teammax_t0 1.0
 x66_v6_t0 teammin_t0 -1.0
 x66_v6_t0 slots_t0 -1.0
 x66_v6_t0 window_x66 1.0
 x66_v6_t0 bottleneck_x66 0.5714740133539483
 x67_v6_t0 obj 0.0707077737285074
 x67_v6_t0 one_v6 1.0
 x67_v6_t0 teammax_t0 1.0
 x67_v6_t0 teammin_t0 -1.0
 x67_v6_t0 slots_t0 -1.0
 x67_v6_t0 window_x67 1.0
 x67_v6_t0 bottleneck_x67 0.5718377577899959
 x68_v6_t0 obj 0.07099294343214495
 x68_v6_t0 one_v6 1.0
 x68_v6_t0 teammax_t0 1.0
 x68_v6_t0 teammin_t0 -1.0
 x68_v6_t0 slots_t0 -1.0
 x68_v6_t0 window_x68 1.0
 x68_v6_t0 bottleneck_x68 0.5718475768883129
 x69_v6_t0 obj 0.08152915878851538
 x69_v6_t0 one_v6 1.0
 x69_v6_t0 teammax_t0 1.0
 x69_v6_t0 teammin_t0 -1.0
 x69_v6_t0 slots_t0 -1.0
 x69_v6_t0 window_x69 1.0
 x69_v6_t0 bottleneck_x69 0.5712454566721258
 x70_v6_t0 obj 0.11737322807692147
 x70_v6_t0 one_v6 1.0
 x70_v6_t0 teammax_t0 1.0
 x70_v6_t0 teammin_t0 -1.0
 x70_v6_t0 slots_t0 -1.0
 x70_v6_t0 window_x70 1.0
 x70_v6_t0 bottleneck_x70 0.5649439958619398
 x71_v6_t0 obj 0.10681514777441632
 x71_v6_t0 one_v6 1.0
 x71_v6_t0 teammax_t0 1.0
 x71_v6_t0 teammin_t0 -1.0
 x71_v6_t0 slots_t0 -1.0
 x71_v6_t0 window_x71 1.0
 x71_v6_t0 bottleneck_x71 0.5655233534775711
 x72_v7_t0 obj 0.18116772745518445
 x72_v7_t0 one_v7 1.0
 x72_v7_t0 teammax_t0 1.0
 x72_v7_t0 teammin_t0 -1.0
 x72_v7_t0 slots_t0 -1.0
 x72_v7_t0 window_x72 1.0
 x72_v7_t0 bottleneck_x72 0.5864600287866665
 x73_v7_t0 obj 0.2096757207644143
 x73_v7_t0 one_v7 1.0
 x73_v7_t0 teammax_t0 1.0
 x73_v7_t0 teammin_t0 -1.0
 x73_v7_t0 slots_t0 -1.0
 x73_v7_t0 window_x73 1.0
 x73_v7_t0 bottleneck_x73 0.583205891010416
 x74_v7_t0 obj 0.1797957910104326
 x74_v7_t0 one_v7 1.0
 x74_v7_t0 teammax_t0 1.0
 x74_v7_t0 teammin_t0 -1.0
 x74_v7_t0 slots_t0 -1.0
 x74_v7_t0 window_x74 1.0
 x74_v7_t0 bottleneck_x74 0.571956301660071
 x75_v7_t0 obj 0.18588415643930534
 x75_v7_t0 one_v7 1.0
 x75_v7_t0 teammax_t0 1.0
 x75_v7_t0 teammin_t0 -1.0
 x75_v7_t0 slots_t0 -1.0
 x75_v7_t0 window_x75 1.0
 x75_v7_t0 bottleneck_x75 0.5718027749967958
 x76_v7_t0 obj 0.18717698989222883
 x76_v7_t0 one_v7 1.0
 x76_v7_t0 teammax_t0 1.0
 x76_v7_t0 teammin_t0 -1.0
 x76_v7_t0 slots_t0 -1.0
 x76_v7_t0 window_x76 1.0
 x76_v7_t0 bottleneck_x76 0.5717681369950927
 x77_v7_t0 obj 0.17194581801976067
 x77_v7_t0 one_v7 1.0
 x77_v7_t0 teammax_t0 1.0
 x77_v7_t0 teammin_t0 -1.0
 x77_v7_t0 slots_t0 -1.0
 x77_v7_t0 window_x77 1.0
 x77_v7_t0 bottleneck_x77 0.5866532280374643
 x78_v7_t0 obj 0.162498816976773
 x78_v7_t0 one_v7 1.0
 x78_v7_t0 teammax_t0 1.0
 x78_v7_t0 teammin_t0 -1.0
 x78_v7_t0 slots_t0 -1.0
 x78_v7_t0 window_x78 1.0
 x78_v7_t0 bottleneck_x78 0.5869002888810385
 x79_v7_t0 obj 0.15674017608896104
 x79_v7_t0 one_v7 1.0
 x79_v7_t0 teammax_t0 1.0
 x79_v7_t0 teammin_t0 -1.0
 x79_v7_t0 slots_t0 -1.0
 x79_v7_t0 window_x79 1.0
 x79_v7_t0 bottleneck_x79 0.5870716810556271
 x80_v7_t0 obj 0.15216085907018398
 x80_v7_t0 one_v7 1.0
 x80_v7_t0 teammax_t0 1.0
 x80_v7_t0 teammin_t0 -1.0
 x80_v7_t0 slots_t0 -1.0
 x80_v7_t0 window_x80 1.0
 x80_v7_t0 bottleneck_x80 0.5872133882116385
 x81_v7_t0 obj 0.22936179142608262
 x81_v7_t0 one_v7 1.0
 x81_v7_t0 teammax_t0 1.0
 x81_v7_t0 teammin_t0 -1.0
 x81_v7_t0 slots_t0 -1.0
 x81_v7_t0 window_x81 1.0
 x81_v7_t0 bottleneck_x81 0.585640863546202
 x82_v7_t0 obj 0.19945103166873637
 x82_v7_t0 one_v7 1.0
 x82_v7_t0 teammax_t0 1.0
 x82_v7_t0 teammin_t0 -1.0
 x82_v7_t0 slots_t0 -1.0
 x82_v7_t0 window_x82 1.0
 x82_v7_t0 bottleneck_x82 0.5714986925228008
 x83_v0_t1 obj 0.1210551195516622
 x83_v0_t1 one_v0 1.0
 x83_v0_t1 teammax_t1 1.0
 x83_v0_t1 teammin_t1 -1.0
 x83_v0_t1 slots_t1 -1.0
 x83_v0_t1 window_x83 1.0
 x83_v0_t1 bottleneck_x83 0.6747007927460958
 x84_v0_t1 obj 0.1210551195516622
 x84_v0_t1 one_v0 1.0
 x84_v0_t1 teammax_t1 1.0
 x84_v0_t1 teammin_t1 -1.0
 x84_v0_t1 slots_t1 -1.0
 x84_v0_t1 window_x84 1.0
 x84_v0_t1 bottleneck_x84 0.6747007927460958
 x85_v0_t1 obj 0.1210551195516622
 x85_v0_t1 one_v0 1.0
 x85_v0_t1 teammax_t1 1.0
 x85_v0_t1 teammin_t1 -1.0
 x85_v0_t1 slots_t1 -1.0
 x85_v0_t1 window_x85 1.0
 x85_v0_t1 bottleneck_x85 0.6747007927460958
 x86_v0_t1 obj 0.1210551195516622
 x86_v0_t1 one_v0 1.0
 x86_v0_t1 teammax_t1 1.0
 x86_v0_t1 teammin_t1 -1.0
 x86_v0_t1 slots_t1 -1.0
 x86_v0_t1 window_x86 1.0
 x86_v0_t1 bottleneck_x86 0.6747007927460958
 x87_v0_t1 obj 0.1210551195516622
 x87_v0_t1 one_v0 1.0
 x87_v0_t1 teammax_t1 1.0
 x87_v0_t1 teammin_t1 -1.0
 x87_v0_t1 slots_t1 -1.0
 x87_v0_t1 window_x87 1.0
 x87_v0_t1 bottleneck_x87 0.6747007927460958
 x88_v0_t1 obj 0.1210551195516622
 x88_v0_t1 one_v0 1.0
 x88_v0_t1 teammax_t1 1.0
 x88_v0_t1 teammin_t1 -1.0
 x88_v0_t1 slots_t1 -1.0
 x88_v0_t1 window_x88 1.0
 x88_v0_t1 bottleneck_x88 0.6747007927460958
 x89_v0_t1 obj 0.1210551195516622
 x89_v0_t1 one_v0 1.0
 x89_v0_t1 teammax_t1 1.0
 x89_v0_t1 teammin_t1 -1.0
 x89_v0_t1 slots_t1 -1.0
 x89_v0_t1 window_x89 1.0
 x89_v0_t1 bottleneck_x89 0.6747007927460958
 x90_v0_t1 obj 0.1210551195516622
 x90_v0_t1 one_v0 1.0
 x90_v0_t1 teammax_t1 1.0
 x90_v0_t1 teammin_t1 -1.0
 x90_v0_t1 slots_t1 -1.0
 x90_v0_t1 window_x90 1.0
 x90_v0_t1 bottleneck_x90 0.6747007927460958
 x91_v0_t1 obj 0.1210551195516622
 x91_v0_t1 one_v0 1.0
 x91_v0_t1 teammax_t1 1.0
 x91_v0_t1 teammin_t1 -1.0
 x91_v0_t1 slots_t1 -1.0
 x91_v0_t1 window_x91 1.0
 x91_v0_t1 bottleneck_x91 0.6747007927460958
 x92_v0_t1 obj 0.1210551195516622
 x92_v0_t1 one_v0 1.0
 x92_v0_t1 teammax_t1 1.0
 x92_v0_t1 teammin_t1 -1.0
 x92_v0_t1 slots_t1 -1.0
 x92_v0_t1 window_x92 1.0
 x92_v0_t1 bottleneck_x92 0.6747007927460958
 x93_v1_t1 obj 0.14452496900849235
 x93_v1_t1 one_v1 1.0
 x93_v1_t1 teammax_t1 1.0
 x93_v1_t1 teammin_t1 -1.0
 x93_v1_t1 slots_t1 -1.0
 x93_v1_t1 window_x93 1.0
 x93_v1_t1 bottleneck_x93 0.8779536828993286
 x94_v1_t1 obj 0.23571647251499195
 x94_v1_t1 one_v1 1.0
 x94_v1_t1 teammax_t1 1.0
 x94_v1_t1 teammin_t1 -1.0
 x94_v1_t1 slots_t1 -1.0
 x94_v1_t1 window_x94 1.0
 x94_v1_t1 bottleneck_x94 0.8729482318630253
 x95_v1_t1 obj 0.1455418266847838
 x95_v1_t1 one_v1 1.0
 x95_v1_t1 teammax_t1 1.0
 x95_v1_t1 teammin_t1 -1.0
 x95_v1_t1 slots_t1 -1.0
 x95_v1_t1 window_x95 1.0
 x95_v1_t1 bottleneck_x95 0.8779076475630407
 x96_v1_t1 obj 0.14482779496881154
 x96_v1_t1 one_v1 1.0
 x96_v1_t1 teammax_t1 1.0
 x96_v1_t1 teammin_t1 -1.0
 x96_v1_t1 slots_t1 -1.0
 x96_v1_t1 window_x96 1.0
 x96_v1_t1 bottleneck_x96 0.8779400523131654
 x97_v1_t1 obj 0.3715339992959116
 x97_v1_t1 one_v1 1.0
 x97_v1_t1 teammax_t1 1.0
 x97_v1_t1 teammin_t1 -1.0
 x97_v1_t1 slots_t1 -1.0
 x97_v1_t1 window_x97 1.0
 x97_v1_t1 bottleneck_x97 0.8728050607545458
 x98_v1_t1 obj 0.2838739998711879
 x98_v1_t1 one_v1 1.0
 x98_v1_t1 teammax_t1 1.0
 x98_v1_t1 teammin_t1 -1.0
 x98_v1_t1 slots_t1 -1.0
 x98_v1_t1 window_x98 1.0
 x98_v1_t1 bottleneck_x98 0.8740297436099386
 x99_v1_t1 obj 0.28389987886012436
 x99_v1_t1 one_v1 1.0
 x99_v1_t1 teammax_t1 1.0
 x99_v1_t1 teammin_t1 -1.0
 x99_v1_t1 slots_t1 -1.0
 x99_v1_t1 window_x99 1.0
 x99_v1_t1 bottleneck_x99 0.8740293386381385
 x100_v1_t1 obj 0.14623894091698209
 x100_v1_t1 one_v1 1.0
 x100_v1_t1 teammax_t1 1.0
 x100_v1_t1 teammin_t1 -1.0
 x100_v1_t1 slots_t1 -1.0
 x100_v1_t1 window_x100 1.0
 x100_v1_t1 bottleneck_x100 0.8778753826019394
 x101_v2_t1 obj 0.04433949642229046
 x101_v2_t1 one_v2 1.0
 x101_v2_t1 teammax_t1 1.0
 x101_v2_t1 teammin_t1 -1.0
 x101_v2_t1 slots_t1 -1.0
 x101_v2_t1 window_x101 1.0
 x101_v2_t1 bottleneck_x101 0.5218288409509859
 x102_v2_t1 obj 0.04433949642229046
 x102_v2_t1 one_v2 1.0
 x102_v2_t1 teammax_t1 1.0
 x102_v2_t1 teammin_t1 -1.0
 x102_v2_t1 slots_t1 -1.0
 x102_v2_t1 window_x102 1.0
 x102_v2_t1 bottleneck_x102 0.5218288409509859
 x103_v2_t1 obj 0.04433949642229046
 x103_v2_t1 one_v2 1.0
 x103_v2_t1 teammax_t1 1.0
 x103_v2_t1 teammin_t1 -1.0
 x103_v2_t1 slots_t1 -1.0
 x103_v2_t1 window_x103 1.0
 x103_v2_t1 bottleneck_x103 0.5218288409509859
 x104_v2_t1 obj 0.04433949642229046
 x104_v2_t1 one_v2 1.0
 x104_v2_t1 teammax_t1 1.0
 x104_v2_t1 teammin_t1 -1.0
 x104_v2_t1 slots_t1 -1.0
 x104_v2_t1 window_x104 1.0
 x104_v2_t1 bottleneck_x104 0.5218288409509859
 x105_v2_t1 obj 0.04433949642229046
 x105_v2_t1 one_v2 1.0
 x105_v2_t1 teammax_t1 1.0
 x105_v2_t1 teammin_t1 -1.0
 x105_v2_t1 slots_t1 -1.0
 x105_v2_t1 window_x105 1.0
 x105_v2_t1 bottleneck_x105 0.5218288409509859
 x106_v2_t1 obj 0.04433949642229046
 x106_v2_t1 one_v2 1.0
 x106_v2_t1 teammax_t1 1.0
 x106_v2_t1 teammin_t1 -1.0
 x106_v2_t1 slots_t1 -1.0
 x106_v2_t1 window_x106 1.0
 x106_v2_t1 bottleneck_x106 0.5218288409509859
 x107_v2_t1 obj 0.04433949642229046
 x107_v2_t1 one_v2 1.0
 x107_v2_t1 teammax_t1 1.0
 x107_v2_t1 teammin_t1 -1.0
 x107_v2_t1 slots_t1 -1.0
 x107_v2_t1 window_x107 1.0
 x107_v2_t1 bottleneck_x107 0.5218288409509859
 x108_v2_t1 obj 0.04433949642229046
 x108_v2_t1 one_v2 1.0
 x108_v2_t1 teammax_t1 1.0
 x108_v2_t1 teammin_t1 -1.0
 x108_v2_t1 slots_t1 -1.0
 x108_v2_t1 window_x108 1.0
 x108_v2_t1 bottleneck_x108 0.5218288409509859
 x109_v2_t1 obj 0.04433949642229046
 x109_v2_t1 one_v2 1.0
 x109_v2_t1 teammax_t1 1.0
 x109_v2_t1 teammin_t1 -1.0
 x109_v2_t1 slots_t1 -1.0
 x109_v2_t1 window_x109 1.0
 x109_v2_t1 bottleneck_x109 0.5218288409509859
 x110_v2_t1 obj 0.04433949642229046
 x110_v2_t1 one_v2 1.0
 x110_v2_t1 teammax_t1 1.0
 x110_v2_t1 teammin_t1 -1.0
 x110_v2_t1 slots_t1 -1.0
 x110_v2_t1 window_x110 1.0
 x110_v2_t1 bottleneck_x110 0.5218288409509859
 x111_v3_t1 obj 0.8563766566191165
 x111_v3_t1 one_v3 1.0
 x111_v3_t1 teammax_t1 1.0
 x111_v3_t1 teammin_t1 -1.0
 x111_v3_t1 slots_t1 -1.0
 x111_v3_t1 window_x111 1.0
 x111_v3_t1 bottleneck_x111 0.6551734424473371
 x112_v3_t1 obj 0.35570484036074285
 x112_v3_t1 one_v3 1.0
 x112_v3_t1 teammax_t1 1.0
 x112_v3_t1 teammin_t1 -1.0
 x112_v3_t1 slots_t1 -1.0
 x112_v3_t1 window_x112 1.0
 x112_v3_t1 bottleneck_x112 0.6579393945026366
 x113_v3_t1 obj 0.8327472689052885
 x113_v3_t1 one_v3 1.0
 x113_v3_t1 teammax_t1 1.0
 x113_v3_t1 teammin_t1 -1.0
 x113_v3_t1 slots_t1 -1.0
 x113_v3_t1 window_x113 1.0
 x113_v3_t1 bottleneck_x113 0.6552975249402325
 x114_v3_t1 obj 1.0
 x114_v3_t1 one_v3 1.0
 x114_v3_t1 teammax_t1 1.0
 x114_v3_t1 teammin_t1 -1.0
 x114_v3_t1 slots_t1 -1.0
 x114_v3_t1 window_x114 1.0
 x114_v3_t1 bottleneck_x114 0.654588127016974
 x115_v3_t1 obj 0.9149049138861257
 x115_v3_t1 one_v3 1.0
 x115_v3_t1 teammax_t1 1.0
 x115_v3_t1 teammin_t1 -1.0
 x115_v3_t1 slots_t1 -1.0
 x115_v3_t1 window_x115 1.0
 x115_v3_t1 bottleneck_x115 0.6548983505099568
 x116_v3_t1 obj 0.8247026183386239
 x116_v3_t1 one_v3 1.0
 x116_v3_t1 teammax_t1 1.0
 x116_v3_t1 teammin_t1 -1.0
 x116_v3_t1 slots_t1 -1.0
 x116_v3_t1 window_x116 1.0
 x116_v3_t1 bottleneck_x116 0.6553411044352465
 x117_v3_t1 obj 0.02208470975661642
 x117_v3_t1 one_v3 1.0
 x117_v3_t1 teammax_t1 1.0
 x117_v3_t1 teammin_t1 -1.0
 x117_v3_t1 slots_t1 -1.0
 x117_v3_t1 window_x117 1.0
 x117_v3_t1 bottleneck_x117 0.6976635522865025
 x118_v3_t1 obj 0.9426200774052251
 x118_v3_t1 one_v3 1.0
 x118_v3_t1 teammax_t1 1.0
 x118_v3_t1 teammin_t1 -1.0
 x118_v3_t1 slots_t1 -1.0
 x118_v3_t1 window_x118 1.0
 x118_v3_t1 bottleneck_x118 0.6547898498317486
 x119_v3_t1 obj 0.8110504988176116
 x119_v3_t1 one_v3 1.0
 x119_v3_t1 teammax_t1 1.0
 x119_v3_t1 teammin_t1 -1.0
 x119_v3_t1 slots_t1 -1.0
 x119_v3_t1 window_x119 1.0
 x119_v3_t1 bottleneck_x119 0.655416978837152
 x120_v3_t1 obj 0.8150964082770028
 x120_v3_t1 one_v3 1.0
 x120_v3_t1 teammax_t1 1.0
 x120_v3_t1 teammin_t1 -1.0
 x120_v3_t1 slots_t1 -1.0
 x120_v3_t1 window_x120 1.0
 x120_v3_t1 bottleneck_x120 0.6553941944295643
 x121_v4_t1 obj 0.03342025694856923
 x121_v4_t1 one_v4 1.0
 x121_v4_t1 teammax_t1 1.0
 x121_v4_t1 teammin_t1 -1.0
 x121_v4_t1 slots_t1 -1.0
 x121_v4_t1 window_x121 1.0
 x121_v4_t1 bottleneck_x121 0.492333080428416
 x122_v4_t1 obj 0.03342025694856923
 x122_v4_t1 one_v4 1.0
 x122_v4_t1 teammax_t1 1.0
 x122_v4_t1 teammin_t1 -1.0
 x122_v4_t1 slots_t1 -1.0
 x122_v4_t1 window_x122 1.0
 x122_v4_t1 bottleneck_x122 0.492333080428416
 x123_v4_t1 obj 0.03342025694856923
 x123_v4_t1 one_v4 1.0
 x123_v4_t1 teammax_t1 1.0
 x123_v4_t1 teammin_t1 -1.0
 x123_v4_t1 slots_t1 -1.0
 x123_v4_t1 window_x123 1.0
 x123_v4_t1 bottleneck_x123 0.492333080428416
 x124_v4_t1 obj 0.03342025694856923
 x124_v4_t1 one_v4 1.0
 x124_v4_t1 teammax_t1 1.0
 x124_v4_t1 teammin_t1 -1.0
 x124_v4_t1 slots_t1 -1.0
 x124_v4_t1 window_x124 1.0
 x124_v4_t1 bottleneck_x124 0.492333080428416
 x125_v4_t1 obj 0.03342025694856923
 x125_v4_t1 one_v4 1.0
 x125_v4_t1 teammax_t1 1.0
 x125_v4_t1 teammin_t1 -1.0
 x125_v4_t1 slots_t1 -1.0
 x125_v4_t1 window_x125 1.0
 x125_v4_t1 bottleneck_x125 0.492333080428416
 x126_v4_t1 obj 0.03342025694856923
 x126_v4_t1 one_v4 1.0
 x126_v4_t1 teammax_t1 1.0
 x126_v4_t1 teammin_t1 -1.0
 x126_v4_t1 slots_t1 -1.0
 x126_v4_t1 window_x126 1.0
 x126_v4_t1 bottleneck_x126 0.492333080428416
 x127_v4_t1 obj 0.03342025694856923
 x127_v4_t1 one_v4 1.0
 x127_v4_t1 teammax_t1 1.0
 x127_v4_t1 teammin_t1 -1.0
 x127_v4_t1 slots_t1 -1.0
 x127_v4_t1 window_x127 1.0
 x127_v4_t1 bottleneck_x127 0.492333080428416
 x128_v4_t1 obj 0.03342025694856923
 x128_v4_t1 one_v4 1.0
 x128_v4_t1 teammax_t1 1.0
 x128_v4_t1 teammin_t1 -1.0
 x128_v4_t1 slots_t1 -1.0
 x128_v4_t1 window_x128 1.0
 x128_v4_t1 bottleneck_x128 0.492333080428416
 x129_v4_t1 obj 0.03342025694856923
 x129_v4_t1 one_v4 1.0
 x129_v4_t1 teammax_t1 1.0
 x129_v4_t1 teammin_t1 -1.0
 x129_v4_t1 slots_t1 -1.0
 x129_v4_t1 window_x129 1.0
 x129_v4_t1 bottleneck_x129 0.492333080428416
 x130_v4_t1 obj 0.03342025694856923
 x130_v4_t1 one_v4 1.0
 x130_v4_t1 teammax_t1 1.0
 x130_v4_t1 teammin_t1 -1.0
 x130_v4_t1 slots_t1 -1.0
 x130_v4_t1 window_x130 1.0
 x130_v4_t1 bottleneck_x130 0.492333080428416
 x131_v4_t1 obj 0.03342025694856923
 x131_v4_t1 one_v4 1.0
 x131_v4_t1 teammax_t1 1.0
 x131_v4_t1 teammin_t1 -1.0
 x131_v4_t1 slots_t1 -1.0
 x131_v4_t1 window_x131 1.0
 x131_v4_t1 bottleneck_x131 0.492333080428416
 x132_v5_t1 obj 0.10722074716696524
 x132_v5_t1 one_v5 1.0
 x132_v5_t1 teammax_t1 1.0
 x132_v5_t1 teammin_t1 -1.0
 x132_v5_t1 slots_t1 -1.0
 x132_v5_t1 window_x132 1.0
 x132_v5_t1 bottleneck_x132 0.6668009639450271
 x133_v5_t1 obj 0.10722074716696524
 x133_v5_t1 one_v5 1.0
 x133_v5_t1 teammax_t1 1.0
 x133_v5_t1 teammin_t1 -1.0
 x133_v5_t1 slots_t1 -1.0
 x133_v5_t1 window_x133 1.0
 x133_v5_t1 bottleneck_x133 0.6668009639450271
 x134_v5_t1 obj 0.10722074716696524
 x134_v5_t1 one_v5 1.0
 x134_v5_t1 teammax_t1 1.0
 x134_v5_t1 teammin_t1 -1.0
 x134_v5_t1 slots_t1 -1.0
 x134_v5_t1 window_x134 1.0
 x134_v5_t1 bottleneck_x134 0.6668009639450271
 x135_v5_t1 obj 0.10722074716696524
 x135_v5_t1 one_v5 1.0
 x135_v5_t1 teammax_t1 1.0
 x135_v5_t1 teammin_t1 -1.0
 x135_v5_t1 slots_t1 -1.0
 x135_v5_t1 window_x135 1.0
 x135_v5_t1 bottleneck_x135 0.6668009639450271
 x136_v5_t1 obj 0.10722074716696524
 x136_v5_t1 one_v5 1.0
 x136_v5_t1 teammax_t1 1.0
 x136_v5_t1 teammin_t1 -1.0
 x136_v5_t1 slots_t1 -1.0
 x136_v5_t1 window_x136 1.0
 x136_v5_t1 bottleneck_x136 0.6668009639450271
 x137_v5_t1 obj 0.10722074716696524
 x137_v5_t1 one_v5 1.0
 x137_v5_t1 teammax_t1 1.0
 x137_v5_t1 teammin_t1 -1.0
 x137_v5_t1 slots_t1 -1.0
 x137_v5_t1 window_x137 1.0
 x137_v5_t1 bottleneck_x137 0.6668009639450271
 x138_v5_t1 obj 0.10722074716696524
 x138_v5_t1 one_v5 1.0
 x138_v5_t1 teammax_t1 1.0
 x138_v5_t1 teammin_t1 -1.0
 x138_v5_t1 slots_t1 -1.0
 x138_v5_t1 window_x138 1.0
 x138_v5_t1 bottleneck_x138 0.6668009639450271
 x139_v5_t1 obj 0.10722074716696524
 x139_v5_t1 one_v5 1.0
 x139_v5_t1 teammax_t1 1.0
 x139_v5_t1 teammin_t1 -1.0
 x139_v5_t1 slots_t1 -1.0
 x139_v5_t1 window_x139 1.0
 x139_v5_t1 bottleneck_x139 0.6668009639450271
 x140_v5_t1 obj 0.10722074716696524
 x140_v5_t1 one_v5 1.0
 x140_v5_t1 teammax_t1 1.0
 x140_v5_t1 teammin_t1 -1.0
 x140_v5_t1 slots_t1 -1.0
 x140_v5_t1 window_x140 1.0
 x140_v5_t1 bottleneck_x140 0.6668009639450271
 x141_v5_t1 obj 0.10722074716696524
 x141_v5_t1 one_v5 1.0
 x141_v5_t1 teammax_t1 1.0
 x141_v5_t1 teammin_t1 -1.0
 x141_v5_t1 slots_t1 -1.0
 x141_v5_t1 window_x141 1.0
 x141_v5_t1 bottleneck_x141 0.6668009639450271
 x142_v5_t1 obj 0.10722074716696524
 x142_v5_t1 one_v5 1.0
 x142_v5_t1 teammax_t1 1.0
 x142_v5_t1 teammin_t1 -1.0
 x142_v5_t1 slots_t1 -1.0
 x142_v5_t1 window_x142 1.0
 x142_v5_t1 bottleneck_x142 0.6668009639450271
 x143_v6_t1 obj 0.023579932206397758
 x143_v6_t1 one_v6 1.0
 x143_v6_t1 teammax_t1 1.0
 x143_v6_t1 teammin_t1 -1.0
 x143_v6_t1 slots_t1 -1.0
 x143_v6_t1 window_x143 1.0
 x143_v6_t1 bottleneck_x143 0.5091374962467108
 x144_v6_t1 obj 0.023579932206397758
 x144_v6_t1 one_v6 1.0
 x144_v6_t1 teammax_t1 1.0
 x144_v6_t1 teammin_t1 -1.0
 x144_v6_t1 slots_t1 -1.0
 x144_v6_t1 window_x144 1.0
 x144_v6_t1 bottleneck_x144 0.5091374962467108
 x145_v6_t1 obj 0.023579932206397758
 x145_v6_t1 one_v6 1.0
 x145_v6_t1 teammax_t1 1.0
 x145_v6_t1 teammin_t1 -1.0
 x145_v6_t1 slots_t1 -1.0
 x145_v6_t1 window_x145 1.0
 x145_v6_t1 bottleneck_x145 0.5091374962467108
 x146_v6_t1 obj 0.023579932206397758
 x146_v6_t1 one_v6 1.0
 x146_v6_t1 teammax_t1 1.0
 x146_v6_t1 teammin_t1 -1.0
 x146_v6_t1 slots_t1 -1.0
 x146_v6_t1 window_x146 1.0
 x146_v6_t1 bottleneck_x146 0.5091374962467108
 x147_v6_t1 obj 0.023579932206397758
 x147_v6_t1 one_v6 1.0
 x147_v6_t1 teammax_t1 1.0
 x147_v6_t1 teammin_t1 -1.0
 x147_v6_t1 slots_t1 -1.0
 x147_v6_t1 window_x147 1.0
 x147_v6_t1 bottleneck_x147 0.5091374962467108
 x148_v6_t1 obj 0.023579932206397758
 x148_v6_t1 one_v6 1.0
 x148_v6_t1 teammax_t1 1.0
 x148_v6_t1 teammin_t1 -1.0
 x148_v6_t1 slots_t1 -1.0
 x148_v6_t1 window_x148 1.0
 x148_v6_t1 bottleneck_x148 0.5091374962467108
 x149_v6_t1 obj 0.023579932206397758
 x149_v6_t1 one_v6 1.0
 x149_v6_t1 teammax_t1 1.0
 x149_v6_t1 teammin_t1 -1.0
 x149_v6_t1 slots_t1 -1.0
 x149_v6_t1 window_x149 1.0
 x149_v6_t1 bottleneck_x149 0.5091374962467108
 x150_v6_t1 obj 0.023579932206397758
 x150_v6_t1 one_v6 1.0
 x150_v6_t1 teammax_t1 1.0
 x150_v6_t1 teammin_t1 -1.0
 x150_v6_t1 slots_t1 -1.0
 x150_v6_t1 window_x150 1.0
 x150_v6_t1 bottleneck_x150 0.5091374962467108
 x151_v6_t1 obj 0.023579932206397758
 x151_v6_t1 one_v6 1.0
 x151_v6_t1 teammax_t1 1.0
 x151_v6_t1 teammin_t1 -1.0
 x151_v6_t1 slots_t1 -1.0
 x151_v6_t1 window_x151 1.0
 x151_v6_t1 bottleneck_x151 0.5091374962467108
 x152_v6_t1 obj 0.023579932206397758
 x152_v6_t1 one_v6 1.0
 x152_v6_t1 teammax_t1 1.0
 x152_v6_t1 teammin_t1 -1.0
 x152_v6_t1 slots_t1 -1.0
 x152_v6_t1 window_x152 1.0
 x152_v6_t1 bottleneck_x152 0.5091374962467108
 x153_v7_t1 obj 0.03046361006747478
 x153_v7_t1 one_v7 1.0
 x153_v7_t1 teammax_t1 1.0
 x153_v7_t1 teammin_t1 -1.0
 x153_v7_t1 slots_t1 -1.0
 x153_v7_t1 window_x153 1.0
 x153_v7_t1 bottleneck_x153 0.5272345892095943
 x154_v7_t1 obj 0.03046361006747478
 x154_v7_t1 one_v7 1.0
 x154_v7_t1 teammax_t1 1.0
 x154_v7_t1 teammin_t1 -1.0
 x154_v7_t1 slots_t1 -1.0
 x154_v7_t1 window_x154 1.0
 x154_v7_t1 bottleneck_x154 0.5272345892095943
 x155_v7_t1 obj 0.03046361006747478
 x155_v7_t1 one_v7 1.0
 x155_v7_t1 teammax_t1 1.0
 x155_v7_t1 teammin_t1 -1.0
 x155_v7_t1 slots_t1 -1.0
 x155_v7_t1 window_x155 1.0
 x155_v7_t1 bottleneck_x155 0.5272345892095943
 x156_v7_t1 obj 0.03046361006747478
 x156_v7_t1 one_v7 1.0
 x156_v7_t1 teammax_t1 1.0
 x156_v7_t1 teammin_t1 -1.0
 x156_v7_t1 slots_t1 -1.0
 x156_v7_t1 window_x156 1.0
 x156_v7_t1 bottleneck_x156 0.5272345892095943
 x157_v7_t1 obj 0.03046361006747478
 x157_v7_t1 one_v7 1.0
 x157_v7_t1 teammax_t1 1.0
 x157_v7_t1 teammin_t1 -1.0
 x157_v7_t1 slots_t1 -1.0
 x157_v7_t1 window_x157 1.0
 x157_v7_t1 bottleneck_x157 0.5272345892095943
 x158_v7_t1 obj 0.03046361006747478
 x158_v7_t1 one_v7 1.0
 x158_v7_t1 teammax_t1 1.0
 x158_v7_t1 teammin_t1 -1.0
 x158_v7_t1 slots_t1 -1.0
 x158_v7_t1 window_x158 1.0
 x158_v7_t1 bottleneck_x158 0.5272345892095943
 x159_v7_t1 obj 0.03046361006747478
 x159_v7_t1 one_v7 1.0
 x159_v7_t1 teammax_t1 1.0
 x159_v7_t1 teammin_t1 -1.0
 x159_v7_t1 slots_t1 -1.0
 x159_v7_t1 window_x159 1.0
 x159_v7_t1 bottleneck_x159 0.5272345892095943
 x160_v7_t1 obj 0.03046361006747478
 x160_v7_t1 one_v7 1.0
 x160_v7_t1 teammax_t1 1.0
 x160_v7_t1 teammin_t1 -1.0
 x160_v7_t1 slots_t1 -1.0
 x160_v7_t1 window_x160 1.0
 x160_v7_t1 bottleneck_x160 0.5272345892095943
 x161_v7_t1 obj 0.03046361006747478
 x161_v7_t1 one_v7 1.0
 x161_v7_t1 teammax_t1 1.0
 x161_v7_t1 teammin_t1 -1.0
 x161_v7_t1 slots_t1 -1.0
 x161_v7_t1 window_x161 1.0
 x161_v7_t1 bottleneck_x161 0.5272345892095943
 x162_v0_t2 obj 0.16206547412812852
 x162_v0_t2 one_v0 1.0
 x162_v0_t2 teammax_t2 1.0
 x162_v0_t2 teammin_t2 -1.0
 x162_v0_t2 slots_t2 -1.0
 x162_v0_t2 window_x162 1.0
 x162_v0_t2 bottleneck_x162 0.5933182378580799
 x163_v0_t2 obj 0.16089809522807647
 x163_v0_t2 one_v0 1.0
 x163_v0_t2 teammax_t2 1.0
 x163_v0_t2 teammin_t2 -1.0
 x163_v0_t2 slots_t2 -1.0
 x163_v0_t2 window_x163 1.0
 x163_v0_t2 bottleneck_x163 0.5934445443753141
 x164_v0_t2 obj 0.11935739702777441
 x164_v0_t2 one_v0 1.0
 x164_v0_t2 teammax_t2 1.0
 x164_v0_t2 teammin_t2 -1.0
 x164_v0_t2 slots_t2 -1.0
 x164_v0_t2 window_x164 1.0
 x164_v0_t2 bottleneck_x164 0.6165650474904326
 x165_v0_t2 obj 0.11935739702777441
 x165_v0_t2 one_v0 1.0
 x165_v0_t2 teammax_t2 1.0
 x165_v0_t2 teammin_t2 -1.0
 x165_v0_t2 slots_t2 -1.0
 x165_v0_t2 window_x165 1.0
 x165_v0_t2 bottleneck_x165 0.6165650474904326
 x166_v0_t2 obj 0.12281255348673926
 x166_v0_t2 one_v0 1.0
 x166_v0_t2 teammax_t2 1.0
 x166_v0_t2 teammin_t2 -1.0
 x166_v0_t2 slots_t2 -1.0
 x166_v0_t2 window_x166 1.0
 x166_v0_t2 bottleneck_x166 0.593970783858533
 x167_v0_t2 obj 0.14926344468589609
 x167_v0_t2 one_v0 1.0
 x167_v0_t2 teammax_t2 1.0
 x167_v0_t2 teammin_t2 -1.0
 x167_v0_t2 slots_t2 -1.0
 x167_v0_t2 window_x167 1.0
 x167_v0_t2 bottleneck_x167 0.5934954688129509
 x168_v0_t2 obj 0.15463257119674592
 x168_v0_t2 one_v0 1.0
 x168_v0_t2 teammax_t2 1.0
 x168_v0_t2 teammin_t2 -1.0
 x168_v0_t2 slots_t2 -1.0
 x168_v0_t2 window_x168 1.0
 x168_v0_t2 bottleneck_x168 0.5934471159589826
 x169_v0_t2 obj 0.15211106102188893
 x169_v0_t2 one_v0 1.0
 x169_v0_t2 teammax_t2 1.0
 x169_v0_t2 teammin_t2 -1.0
 x169_v0_t2 slots_t2 -1.0
 x169_v0_t2 window_x169 1.0
 x169_v0_t2 bottleneck_x169 0.5934711916769032
 x170_v0_t2 obj 0.14310430058294535
 x170_v0_t2 one_v0 1.0
 x170_v0_t2 teammax_t2 1.0
 x170_v0_t2 teammin_t2 -1.0
 x170_v0_t2 slots_t2 -1.0
 x170_v0_t2 window_x170 1.0
 x170_v0_t2 bottleneck_x170 0.5936419612632048
 x171_v1_t2 obj 0.24522061389134828
 x171_v1_t2 one_v1 1.0
 x171_v1_t2 teammax_t2 1.0
 x171_v1_t2 teammin_t2 -1.0
 x171_v1_t2 slots_t2 -1.0
 x171_v1_t2 window_x171 1.0
 x171_v1_t2 bottleneck_x171 0.8121157592214303
 x172_v1_t2 obj 0.15513903123622172
 x172_v1_t2 one_v1 1.0
 x172_v1_t2 teammax_t2 1.0
 x172_v1_t2 teammin_t2 -1.0
 x172_v1_t2 slots_t2 -1.0
 x172_v1_t2 window_x172 1.0
 x172_v1_t2 bottleneck_x172 0.7970546935135946
 x173_v1_t2 obj 0.23172123939606923
 x173_v1_t2 one_v1 1.0
 x173_v1_t2 teammax_t2 1.0
 x173_v1_t2 teammin_t2 -1.0
 x173_v1_t2 slots_t2 -1.0
 x173_v1_t2 window_x173 1.0
 x173_v1_t2 bottleneck_x173 0.812429391389094
 x174_v1_t2 obj 0.23520279843105377
 x174_v1_t2 one_v1 1.0
 x174_v1_t2 teammax_t2 1.0
 x174_v1_t2 teammin_t2 -1.0
 x174_v1_t2 slots_t2 -1.0
 x174_v1_t2 window_x174 1.0
 x174_v1_t2 bottleneck_x174 0.8123439850948965
 x175_v1_t2 obj 0.2506173323893261
 x175_v1_t2 one_v1 1.0
 x175_v1_t2 teammax_t2 1.0
 x175_v1_t2 teammin_t2 -1.0
 x175_v1_t2 slots_t2 -1.0
 x175_v1_t2 window_x175 1.0
 x175_v1_t2 bottleneck_x175 0.8119920411742971
 x176_v1_t2 obj 0.2601700493313208
 x176_v1_t2 one_v1 1.0
 x176_v1_t2 teammax_t2 1.0
 x176_v1_t2 teammin_t2 -1.0
 x176_v1_t2 slots_t2 -1.0
 x176_v1_t2 window_x176 1.0
 x176_v1_t2 bottleneck_x176 0.8117137011749407
 x177_v1_t2 obj 0.2384126980401249
 x177_v1_t2 one_v1 1.0
 x177_v1_t2 teammax_t2 1.0
 x177_v1_t2 teammin_t2 -1.0
 x177_v1_t2 slots_t2 -1.0
 x177_v1_t2 window_x177 1.0
 x177_v1_t2 bottleneck_x177 0.8122747610650033
 x178_v1_t2 obj 0.21987956203164954
 x178_v1_t2 one_v1 1.0
 x178_v1_t2 teammax_t2 1.0
 x178_v1_t2 teammin_t2 -1.0
 x178_v1_t2 slots_t2 -1.0
 x178_v1_t2 window_x178 1.0
 x178_v1_t2 bottleneck_x178 0.8127506392097968
 x179_v2_t2 obj 0.020128003527263662
 x179_v2_t2 one_v2 1.0
 x179_v2_t2 teammax_t2 1.0
 x179_v2_t2 teammin_t2 -1.0
 x179_v2_t2 slots_t2 -1.0
 x179_v2_t2 window_x179 1.0
 x179_v2_t2 bottleneck_x179 0.4498528971438341
 x180_v2_t2 obj 0.020128003527263662
 x180_v2_t2 one_v2 1.0
 x180_v2_t2 teammax_t2 1.0
 x180_v2_t2 teammin_t2 -1.0
 x180_v2_t2 slots_t2 -1.0
 x180_v2_t2 window_x180 1.0
 x180_v2_t2 bottleneck_x180 0.4498528971438341
 x181_v2_t2 obj 0.020128003527263662
 x181_v2_t2 one_v2 1.0
 x181_v2_t2 teammax_t2 1.0
 x181_v2_t2 teammin_t2 -1.0
 x181_v2_t2 slots_t2 -1.0
 x181_v2_t2 window_x181 1.0
 x181_v2_t2 bottleneck_x181 0.4498528971438341
 x182_v2_t2 obj 0.020128003527263662
 x182_v2_t2 one_v2 1.0
 x182_v2_t2 teammax_t2 1.0
 x182_v2_t2 teammin_t2 -1.0
 x182_v2_t2 slots_t2 -1.0
 x182_v2_t2 window_x182 1.0
 x182_v2_t2 bottleneck_x182 0.4498528971438341
 x183_v2_t2 obj 0.020128003527263662
 x183_v2_t2 one_v2 1.0
 x183_v2_t2 teammax_t2 1.0
 x183_v2_t2 teammin_t2 -1.0
 x183_v2_t2 slots_t2 -1.0
 x183_v2_t2 window_x183 1.0
 x183_v2_t2 bottleneck_x183 0.4498528971438341
 x184_v2_t2 obj 0.020128003527263662
 x184_v2_t2 one_v2 1.0
 x184_v2_t2 teammax_t2 1.0
 x184_v2_t2 teammin_t2 -1.0
 x184_v2_t2 slots_t2 -1.0
 x184_v2_t2 window_x184 1.0
 x184_v2_t2 bottleneck_x184 0.4498528971438341
 x185_v2_t2 obj 0.020128003527263662
 x185_v2_t2 one_v2 1.0
 x185_v2_t2 teammax_t2 1.0
 x185_v2_t2 teammin_t2 -1.0
 x185_v2_t2 slots_t2 -1.0
 x185_v2_t2 window_x185 1.0
 x185_v2_t2 bottleneck_x185 0.4498528971438341
 x186_v2_t2 obj 0.020128003527263662
 x186_v2_t2 one_v2 1.0
 x186_v2_t2 teammax_t2 1.0
 x186_v2_t2 teammin_t2 -1.0
 x186_v2_t2 slots_t2 -1.0
 x186_v2_t2 window_x186 1.0
 x186_v2_t2 bottleneck_x186 0.4498528971438341
 x187_v2_t2 obj 0.020128003527263662
 x187_v2_t2 one_v2 1.0
 x187_v2_t2 teammax_t2 1.0
 x187_v2_t2 teammin_t2 -1.0
 x187_v2_t2 slots_t2 -1.0
 x187_v2_t2 window_x187 1.0
 x187_v2_t2 bottleneck_x187 0.4498528971438341
 x188_v3_t2 obj 0.053810145530694166
 x188_v3_t2 one_v3 1.0
 x188_v3_t2 teammax_t2 1.0
 x188_v3_t2 teammin_t2 -1.0
 x188_v3_t2 slots_t2 -1.0
 x188_v3_t2 window_x188 1.0
 x188_v3_t2 bottleneck_x188 0.5867862858143719
 x189_v3_t2 obj 0.053810145530694166
 x189_v3_t2 one_v3 1.0
 x189_v3_t2 teammax_t2 1.0
 x189_v3_t2 teammin_t2 -1.0
 x189_v3_t2 slots_t2 -1.0
 x189_v3_t2 window_x189 1.0
 x189_v3_t2 bottleneck_x189 0.5867862858143719
 x190_v3_t2 obj 0.053810145530694166
 x190_v3_t2 one_v3 1.0
 x190_v3_t2 teammax_t2 1.0
 x190_v3_t2 teammin_t2 -1.0
 x190_v3_t2 slots_t2 -1.0
 x190_v3_t2 window_x190 1.0
 x190_v3_t2 bottleneck_x190 0.5867862858143719
 x191_v3_t2 obj 0.053810145530694166
 x191_v3_t2 one_v3 1.0
 x191_v3_t2 teammax_t2 1.0
 x191_v3_t2 teammin_t2 -1.0
 x191_v3_t2 slots_t2 -1.0
 x191_v3_t2 window_x191 1.0
 x191_v3_t2 bottleneck_x191 0.5867862858143719
 x192_v3_t2 obj 0.053810145530694166
 x192_v3_t2 one_v3 1.0
 x192_v3_t2 teammax_t2 1.0
 x192_v3_t2 teammin_t2 -1.0
 x192_v3_t2 slots_t2 -1.0
 x192_v3_t2 window_x192 1.0
 x192_v3_t2 bottleneck_x192 0.5867862858143719
 x193_v3_t2 obj 0.053810145530694166
 x193_v3_t2 one_v3 1.0
 x193_v3_t2 teammax_t2 1.0
 x193_v3_t2 teammin_t2 -1.0
 x193_v3_t2 slots_t2 -1.0
 x193_v3_t2 window_x193 1.0
 x193_v3_t2 bottleneck_x193 0.5867862858143719
 x194_v3_t2 obj 0.018625025429716262
 x194_v3_t2 one_v3 1.0
 x194_v3_t2 teammax_t2 1.0
 x194_v3_t2 teammin_t2 -1.0
 x194_v3_t2 slots_t2 -1.0
 x194_v3_t2 window_x194 1.0
 x194_v3_t2 bottleneck_x194 0.611155623687767
 x195_v3_t2 obj 0.053810145530694166
 x195_v3_t2 one_v3 1.0
 x195_v3_t2 teammax_t2 1.0
 x195_v3_t2 teammin_t2 -1.0
 x195_v3_t2 slots_t2 -1.0
 x195_v3_t2 window_x195 1.0
 x195_v3_t2 bottleneck_x195 0.5867862858143719
 x196_v3_t2 obj 0.053810145530694166
 x196_v3_t2 one_v3 1.0
 x196_v3_t2 teammax_t2 1.0
 x196_v3_t2 teammin_t2 -1.0
 x196_v3_t2 slots_t2 -1.0
 x196_v3_t2 window_x196 1.0
 x196_v3_t2 bottleneck_x196 0.5867862858143719
 x197_v3_t2 obj 0.053810145530694166
 x197_v3_t2 one_v3 1.0
 x197_v3_t2 teammax_t2 1.0
 x197_v3_t2 teammin_t2 -1.0
 x197_v3_t2 slots_t2 -1.0
 x197_v3_t2 window_x197 1.0
 x197_v3_t2 bottleneck_x197 0.5867862858143719
 x198_v4_t2 obj 0.01955143461468993
 x198_v4_t2 one_v4 1.0
 x198_v4_t2 teammax_t2 1.0
 x198_v4_t2 teammin_t2 -1.0
 x198_v4_t2 slots_t2 -1.0
 x198_v4_t2 window_x198 1.0
 x198_v4_t2 bottleneck_x198 0.41908945852901175
 x199_v4_t2 obj 0.01955143461468993
 x199_v4_t2 one_v4 1.0
 x199_v4_t2 teammax_t2 1.0
 x199_v4_t2 teammin_t2 -1.0
 x199_v4_t2 slots_t2 -1.0
 x199_v4_t2 window_x199 1.0
 x199_v4_t2 bottleneck_x199 0.41908945852901175
 x200_v4_t2 obj 0.01955143461468993
 x200_v4_t2 one_v4 1.0
 x200_v4_t2 teammax_t2 1.0
 x200_v4_t2 teammin_t2 -1.0
 x200_v4_t2 slots_t2 -1.0
 x200_v4_t2 window_x200 1.0
 x200_v4_t2 bottleneck_x200 0.41908945852901175
 x201_v4_t2 obj 0.01955143461468993
 x201_v4_t2 one_v4 1.0
 x201_v4_t2 teammax_t2 1.0
 x201_v4_t2 teammin_t2 -1.0
 x201_v4_t2 slots_t2 -1.0
 x201_v4_t2 window_x201 1.0
 x201_v4_t2 bottleneck_x201 0.41908945852901175
 x202_v4_t2 obj 0.01955143461468993
 x202_v4_t2 one_v4 1.0
 x202_v4_t2 teammax_t2 1.0
 x202_v4_t2 teammin_t2 -1.0
 x202_v4_t2 slots_t2 -1.0
 x202_v4_t2 window_x202 1.0
 x202_v4_t2 bottleneck_x202 0.41908945852901175
 x203_v4_t2 obj 0.01955143461468993
 x203_v4_t2 one_v4 1.0
 x203_v4_t2 teammax_t2 1.0
 x203_v4_t2 teammin_t2 -1.0
 x203_v4_t2 slots_t2 -1.0
 x203_v4_t2 window_x203 1.0
 x203_v4_t2 bottleneck_x203 0.41908945852901175
 x204_v4_t2 obj 0.01955143461468993
 x204_v4_t2 one_v4 1.0
 x204_v4_t2 teammax_t2 1.0
 x204_v4_t2 teammin_t2 -1.0
 x204_v4_t2 slots_t2 -1.0
 x204_v4_t2 window_x204 1.0
 x204_v4_t2 bottleneck_x204 0.41908945852901175
 x205_v4_t2 obj 0.01955143461468993
 x205_v4_t2 one_v4 1.0
 x205_v4_t2 teammax_t2 1.0
 x205_v4_t2 teammin_t2 -1.0
 x205_v4_t2 slots_t2 -1.0
 x205_v4_t2 window_x205 1.0
 x205_v4_t2 bottleneck_x205 0.41908945852901175
 x206_v4_t2 obj 0.01955143461468993
 x206_v4_t2 one_v4 1.0
 x206_v4_t2 teammax_t2 1.0
 x206_v4_t2 teammin_t2 -1.0
 x206_v4_t2 slots_t2 -1.0
 x206_v4_t2 window_x206 1.0
 x206_v4_t2 bottleneck_x206 0.41908945852901175
 x207_v4_t2 obj 0.01955143461468993
 x207_v4_t2 one_v4 1.0
 x207_v4_t2 teammax_t2 1.0
 x207_v4_t2 teammin_t2 -1.0
 x207_v4_t2 slots_t2 -1.0
 x207_v4_t2 window_x207 1.0
 x207_v4_t2 bottleneck_x207 0.41908945852901175
 x208_v5_t2 obj 0.17102289662456274
 x208_v5_t2 one_v5 1.0
 x208_v5_t2 teammax_t2 1.0
 x208_v5_t2 teammin_t2 -1.0
 x208_v5_t2 slots_t2 -1.0
 x208_v5_t2 window_x208 1.0
 x208_v5_t2 bottleneck_x208 0.5894506768061151
 x209_v5_t2 obj 0.18265074421637717
 x209_v5_t2 one_v5 1.0
 x209_v5_t2 teammax_t2 1.0
 x209_v5_t2 teammin_t2 -1.0
 x209_v5_t2 slots_t2 -1.0
 x209_v5_t2 window_x209 1.0
 x209_v5_t2 bottleneck_x209 0.5863306086633465
 x210_v5_t2 obj 0.15958394032643353
 x210_v5_t2 one_v5 1.0
 x210_v5_t2 teammax_t2 1.0
 x210_v5_t2 teammin_t2 -1.0
 x210_v5_t2 slots_t2 -1.0
 x210_v5_t2 window_x210 1.0
 x210_v5_t2 bottleneck_x210 0.5898649761779313
 x211_v5_t2 obj 0.16476714533797407
 x211_v5_t2 one_v5 1.0
 x211_v5_t2 teammax_t2 1.0
 x211_v5_t2 teammin_t2 -1.0
 x211_v5_t2 slots_t2 -1.0
 x211_v5_t2 window_x211 1.0
 x211_v5_t2 bottleneck_x211 0.5896707725246804
 x212_v5_t2 obj 0.1754556461033396
 x212_v5_t2 one_v5 1.0
 x212_v5_t2 teammax_t2 1.0
 x212_v5_t2 teammin_t2 -1.0
 x212_v5_t2 slots_t2 -1.0
 x212_v5_t2 window_x212 1.0
 x212_v5_t2 bottleneck_x212 0.5893215974227719
 x213_v5_t2 obj 0.1612000269621993
 x213_v5_t2 one_v5 1.0
 x213_v5_t2 teammax_t2 1.0
 x213_v5_t2 teammin_t2 -1.0
 x213_v5_t2 slots_t2 -1.0
 x213_v5_t2 window_x213 1.0
 x213_v5_t2 bottleneck_x213 0.5898057581668702
 x214_v5_t2 obj 0.12772492223369186
 x214_v5_t2 one_v5 1.0
 x214_v5_t2 teammax_t2 1.0
 x214_v5_t2 teammin_t2 -1.0
 x214_v5_t2 slots_t2 -1.0
 x214_v5_t2 window_x214 1.0
 x214_v5_t2 bottleneck_x214 0.6272264272897601
 x215_v5_t2 obj 0.12595244725140134
 x215_v5_t2 one_v5 1.0
 x215_v5_t2 teammax_t2 1.0
 x215_v5_t2 teammin_t2 -1.0
 x215_v5_t2 slots_t2 -1.0
 x215_v5_t2 window_x215 1.0
 x215_v5_t2 bottleneck_x215 0.6273624528810888
 x216_v5_t2 obj 0.18589275857080834
 x216_v5_t2 one_v5 1.0
 x216_v5_t2 teammax_t2 1.0
 x216_v5_t2 teammin_t2 -1.0
 x216_v5_t2 slots_t2 -1.0
 x216_v5_t2 window_x216 1.0
 x216_v5_t2 bottleneck_x216 0.6251150700921737
 x217_v5_t2 obj 0.18440233394337135
 x217_v5_t2 one_v5 1.0
 x217_v5_t2 teammax_t2 1.0
 x217_v5_t2 teammin_t2 -1.0
 x217_v5_t2 slots_t2 -1.0
 x217_v5_t2 window_x217 1.0
 x217_v5_t2 bottleneck_x217 0.6251995738816596
 x218_v5_t2 obj 0.08807848060598701
 x218_v5_t2 one_v5 1.0
 x218_v5_t2 teammax_t2 1.0
 x218_v5_t2 teammin_t2 -1.0
 x218_v5_t2 slots_t2 -1.0
 x218_v5_t2 window_x218 1.0
 x218_v5_t2 bottleneck_x218 0.6299136086185536
 x219_v6_t2 obj 0.01588109289847695
 x219_v6_t2 one_v6 1.0
 x219_v6_t2 teammax_t2 1.0
 x219_v6_t2 teammin_t2 -1.0
 x219_v6_t2 slots_t2 -1.0
 x219_v6_t2 window_x219 1.0
 x219_v6_t2 bottleneck_x219 0.43477849443447714
 x220_v6_t2 obj 0.01588109289847695
 x220_v6_t2 one_v6 1.0
 x220_v6_t2 teammax_t2 1.0
 x220_v6_t2 teammin_t2 -1.0
 x220_v6_t2 slots_t2 -1.0
 x220_v6_t2 window_x220 1.0
 x220_v6_t2 bottleneck_x220 0.43477849443447714
 x221_v6_t2 obj 0.01588109289847695
 x221_v6_t2 one_v6 1.0
 x221_v6_t2 teammax_t2 1.0
 x221_v6_t2 teammin_t2 -1.0
 x221_v6_t2 slots_t2 -1.0
 x221_v6_t2 window_x221 1.0
 x221_v6_t2 bottleneck_x221 0.43477849443447714
 x222_v6_t2 obj 0.01588109289847695
 x222_v6_t2 one_v6 1.0
 x222_v6_t2 teammax_t2 1.0
 x222_v6_t2 teammin_t2 -1.0
 x222_v6_t2 slots_t2 -1.0
 x222_v6_t2 window_x222 1.0
 x222_v6_t2 bottleneck_x222 0.43477849443447714
 x223_v6_t2 obj 0.01588109289847695
 x223_v6_t2 one_v6 1.0
 x223_v6_t2 teammax_t2 1.0
 x223_v6_t2 teammin_t2 -1.0
 x223_v6_t2 slots_t2 -1.0
 x223_v6_t2 window_x223 1.0
 x223_v6_t2 bottleneck_x223 0.43477849443447714
 x224_v6_t2 obj 0.01588109289847695
 x224_v6_t2 one_v6 1.0
 x224_v6_t2 teammax_t2 1.0
 x224_v6_t2 teammin_t2 -1.0
 x224_v6_t2 slots_t2 -1.0
 x224_v6_t2 window_x224 1.0
 x224_v6_t2 bottleneck_x224 0.43477849443447714
 x225_v6_t2 obj 0.01588109289847695
 x225_v6_t2 one_v6 1.0
 x225_v6_t2 teammax_t2 1.0
 x225_v6_t2 teammin_t2 -1.0
 x225_v6_t2 slots_t2 -1.0
 x225_v6_t2 window_x225 1.0
 x225_v6_t2 bottleneck_x225 0.43477849443447714
 x226_v6_t2 obj 0.01588109289847695
 x226_v6_t2 one_v6 1.0
 x226_v6_t2 teammax_t2 1.0
 x226_v6_t2 teammin_t2 -1.0
 x226_v6_t2 slots_t2 -1.0
 x226_v6_t2 window_x226 1.0
 x226_v6_t2 bottleneck_x226 0.43477849443447714
 x227_v7_t2 obj 0.02468404870420754
 x227_v7_t2 one_v7 1.0
 x227_v7_t2 teammax_t2 1.0
 x227_v7_t2 teammin_t2 -1.0
 x227_v7_t2 slots_t2 -1.0
 x227_v7_t2 window_x227 1.0
 x227_v7_t2 bottleneck_x227 0.4516757362199271
 x228_v7_t2 obj 0.02468404870420754
 x228_v7_t2 one_v7 1.0
 x228_v7_t2 teammax_t2 1.0
 x228_v7_t2 teammin_t2 -1.0
 x228_v7_t2 slots_t2 -1.0
 x228_v7_t2 window_x228 1.0
 x228_v7_t2 bottleneck_x228 0.4516757362199271
 x229_v7_t2 obj 0.02468404870420754
 x229_v7_t2 one_v7 1.0
 x229_v7_t2 teammax_t2 1.0
 x229_v7_t2 teammin_t2 -1.0
 x229_v7_t2 slots_t2 -1.0
 x229_v7_t2 window_x229 1.0
 x229_v7_t2 bottleneck_x229 0.4516757362199271
 x230_v7_t2 obj 0.02468404870420754
 x230_v7_t2 one_v7 1.0
 x230_v7_t2 teammax_t2 1.0
 x230_v7_t2 teammin_t2 -1.0
 x230_v7_t2 slots_t2 -1.0
 x230_v7_t2 window_x230 1.0
 x230_v7_t2 bottleneck_x230 0.4516757362199271
 x231_v7_t2 obj 0.02468404870420754
 x231_v7_t2 one_v7 1.0
 x231_v7_t2 teammax_t2 1.0
 x231_v7_t2 teammin_t2 -1.0
 x231_v7_t2 slots_t2 -1.0
 x231_v7_t2 window_x231 1.0
 x231_v7_t2 bottleneck_x231 0.4516757362199271
 x232_v7_t2 obj 0.02468404870420754
 x232_v7_t2 one_v7 1.0
 x232_v7_t2 teammax_t2 1.0
 x232_v7_t2 teammin_t2 -1.0
 x232_v7_t2 slots_t2 -1.0
 x232_v7_t2 window_x232 1.0
 x232_v7_t2 bottleneck_x232 0.4516757362199271
 x233_v7_t2 obj 0.02468404870420754
 x233_v7_t2 one_v7 1.0
 x233_v7_t2 teammax_t2 1.0
 x233_v7_t2 teammin_t2 -1.0
 x233_v7_t2 slots_t2 -1.0
 x233_v7_t2 window_x233 1.0
 x233_v7_t2 bottleneck_x233 0.4516757362199271
 x234_v7_t2 obj 0.02468404870420754
 x234_v7_t2 one_v7 1.0
 x234_v7_t2 teammax_t2 1.0
 x234_v7_t2 teammin_t2 -1.0
 x234_v7_t2 slots_t2 -1.0
 x234_v7_t2 window_x234 1.0
 x234_v7_t2 bottleneck_x234 0.4516757362199271
 x235_v7_t2 obj 0.02468404870420754
 x235_v7_t2 one_v7 1.0
 x235_v7_t2 teammax_t2 1.0
 x235_v7_t2 teammin_t2 -1.0
 x235_v7_t2 slots_t2 -1.0
 x235_v7_t2 window_x235 1.0
 x235_v7_t2 bottleneck_x235 0.4516757362199271
 x236_v0_t3 obj 0.11542912481793723
 x236_v0_t3 one_v0 1.0
 x236_v0_t3 teammax_t3 1.0
 x236_v0_t3 teammin_t3 -1.0
 x236_v0_t3 slots_t3 -1.0
 x236_v0_t3 window_x236 1.0
 x236_v0_t3 bottleneck_x236 0.6626413192181043
 x237_v0_t3 obj 0.1059006884245242
 x237_v0_t3 one_v0 1.0
 x237_v0_t3 teammax_t3 1.0
 x237_v0_t3 teammin_t3 -1.0
 x237_v0_t3 slots_t3 -1.0
 x237_v0_t3 window_x237 1.0
 x237_v0_t3 bottleneck_x237 0.6615108203592698
 x238_v0_t3 obj 0.17100602977239815
 x238_v0_t3 one_v0 1.0
 x238_v0_t3 teammax_t3 1.0
 x238_v0_t3 teammin_t3 -1.0
 x238_v0_t3 slots_t3 -1.0
 x238_v0_t3 window_x238 1.0
 x238_v0_t3 bottleneck_x238 0.6973890820416149
 x239_v0_t3 obj 0.07256032991555741
 x239_v0_t3 one_v0 1.0
 x239_v0_t3 teammax_t3 1.0
 x239_v0_t3 teammin_t3 -1.0
 x239_v0_t3 slots_t3 -1.0
 x239_v0_t3 window_x239 1.0
 x239_v0_t3 bottleneck_x239 0.7035552296610911
 x240_v0_t3 obj 0.0895684589674201
 x240_v0_t3 one_v0 1.0
 x240_v0_t3 teammax_t3 1.0
 x240_v0_t3 teammin_t3 -1.0
 x240_v0_t3 slots_t3 -1.0
 x240_v0_t3 window_x240 1.0
 x240_v0_t3 bottleneck_x240 0.7017336911827229
 x241_v0_t3 obj 0.020429350934421303
 x241_v0_t3 one_v0 1.0
 x241_v0_t3 teammax_t3 1.0
 x241_v0_t3 teammin_t3 -1.0
 x241_v0_t3 slots_t3 -1.0
 x241_v0_t3 window_x241 1.0
 x241_v0_t3 bottleneck_x241 0.6748961581638055
 x242_v0_t3 obj 0.10686204957922664
 x242_v0_t3 one_v0 1.0
 x242_v0_t3 teammax_t3 1.0
 x242_v0_t3 teammin_t3 -1.0
 x242_v0_t3 slots_t3 -1.0
 x242_v0_t3 window_x242 1.0
 x242_v0_t3 bottleneck_x242 0.6628422520255944
 x243_v0_t3 obj 0.11101421770590436
 x243_v0_t3 one_v0 1.0
 x243_v0_t3 teammax_t3 1.0
 x243_v0_t3 teammin_t3 -1.0
 x243_v0_t3 slots_t3 -1.0
 x243_v0_t3 window_x243 1.0
 x243_v0_t3 bottleneck_x243 0.662763671840773
 x244_v0_t3 obj 0.030083385513752545
 x244_v0_t3 one_v0 1.0
 x244_v0_t3 teammax_t3 1.0
 x244_v0_t3 teammin_t3 -1.0
 x244_v0_t3 slots_t3 -1.0
 x244_v0_t3 window_x244 1.0
 x244_v0_t3 bottleneck_x244 0.6710707760130726
 x245_v0_t3 obj 0.09367081265682072
 x245_v0_t3 one_v0 1.0
 x245_v0_t3 teammax_t3 1.0
 x245_v0_t3 teammin_t3 -1.0
 x245_v0_t3 slots_t3 -1.0
 x245_v0_t3 window_x245 1.0
 x245_v0_t3 bottleneck_x245 0.6634695298897859
 x246_v1_t3 obj 0.09191506080972417
 x246_v1_t3 one_v1 1.0
 x246_v1_t3 teammax_t3 1.0
 x246_v1_t3 teammin_t3 -1.0
 x246_v1_t3 slots_t3 -1.0
 x246_v1_t3 window_x246 1.0
 x246_v1_t3 bottleneck_x246 0.8413568946996363
 x247_v1_t3 obj 0.09191506080972417
 x247_v1_t3 one_v1 1.0
 x247_v1_t3 teammax_t3 1.0
 x247_v1_t3 teammin_t3 -1.0
 x247_v1_t3 slots_t3 -1.0
 x247_v1_t3 window_x247 1.0
 x247_v1_t3 bottleneck_x247 0.8413568946996363
 x248_v1_t3 obj 0.09191506080972417
 x248_v1_t3 one_v1 1.0
 x248_v1_t3 teammax_t3 1.0
 x248_v1_t3 teammin_t3 -1.0
 x248_v1_t3 slots_t3 -1.0
 x248_v1_t3 window_x248 1.0
 x248_v1_t3 bottleneck_x248 0.8413568946996363
 x249_v1_t3 obj 0.09191506080972417
 x249_v1_t3 one_v1 1.0
 x249_v1_t3 teammax_t3 1.0
 x249_v1_t3 teammin_t3 -1.0
 x249_v1_t3 slots_t3 -1.0
 x249_v1_t3 window_x249 1.0
 x249_v1_t3 bottleneck_x249 0.8413568946996363
 x250_v1_t3 obj 0.09191506080972417
 x250_v1_t3 one_v1 1.0
 x250_v1_t3 teammax_t3 1.0
 x250_v1_t3 teammin_t3 -1.0
 x250_v1_t3 slots_t3 -1.0
 x250_v1_t3 window_x250 1.0
 x250_v1_t3 bottleneck_x250 0.8413568946996363
 x251_v1_t3 obj 0.09191506080972417
 x251_v1_t3 one_v1 1.0
 x251_v1_t3 teammax_t3 1.0
 x251_v1_t3 teammin_t3 -1.0
 x251_v1_t3 slots_t3 -1.0
 x251_v1_t3 window_x251 1.0
 x251_v1_t3 bottleneck_x251 0.8413568946996363
 x252_v1_t3 obj 0.09191506080972417
 x252_v1_t3 one_v1 1.0
 x252_v1_t3 teammax_t3 1.0
 x252_v1_t3 teammin_t3 -1.0
 x252_v1_t3 slots_t3 -1.0
 x252_v1_t3 window_x252 1.0
 x252_v1_t3 bottleneck_x252 0.8413568946996363
 x253_v1_t3 obj 0.09191506080972417
 x253_v1_t3 one_v1 1.0
 x253_v1_t3 teammax_t3 1.0
 x253_v1_t3 teammin_t3 -1.0
 x253_v1_t3 slots_t3 -1.0
 x253_v1_t3 window_x253 1.0
 x253_v1_t3 bottleneck_x253 0.8413568946996363
 x254_v2_t3 obj 0.02157634893370943
 x254_v2_t3 one_v2 1.0
 x254_v2_t3 teammax_t3 1.0
 x254_v2_t3 teammin_t3 -1.0
 x254_v2_t3 slots_t3 -1.0
 x254_v2_t3 window_x254 1.0
 x254_v2_t3 bottleneck_x254 0.5173568144580142
 x255_v2_t3 obj 0.02157634893370943
 x255_v2_t3 one_v2 1.0
 x255_v2_t3 teammax_t3 1.0
 x255_v2_t3 teammin_t3 -1.0
 x255_v2_t3 slots_t3 -1.0
 x255_v2_t3 window_x255 1.0
 x255_v2_t3 bottleneck_x255 0.5173568144580142
 x256_v2_t3 obj 0.02157634893370943
 x256_v2_t3 one_v2 1.0
 x256_v2_t3 teammax_t3 1.0
 x256_v2_t3 teammin_t3 -1.0
 x256_v2_t3 slots_t3 -1.0
 x256_v2_t3 window_x256 1.0
 x256_v2_t3 bottleneck_x256 0.5173568144580142
 x257_v2_t3 obj 0.02157634893370943
 x257_v2_t3 one_v2 1.0
 x257_v2_t3 teammax_t3 1.0
 x257_v2_t3 teammin_t3 -1.0
 x257_v2_t3 slots_t3 -1.0
 x257_v2_t3 window_x257 1.0
 x257_v2_t3 bottleneck_x257 0.5173568144580142
 x258_v2_t3 obj 0.02157634893370943
 x258_v2_t3 one_v2 1.0
 x258_v2_t3 teammax_t3 1.0
 x258_v2_t3 teammin_t3 -1.0
 x258_v2_t3 slots_t3 -1.0
 x258_v2_t3 window_x258 1.0
 x258_v2_t3 bottleneck_x258 0.5173568144580142
 x259_v2_t3 obj 0.02157634893370943
 x259_v2_t3 one_v2 1.0
 x259_v2_t3 teammax_t3 1.0
 x259_v2_t3 teammin_t3 -1.0
 x259_v2_t3 slots_t3 -1.0
 x259_v2_t3 window_x259 1.0
 x259_v2_t3 bottleneck_x259 0.5173568144580142
 x260_v2_t3 obj 0.02157634893370943
 x260_v2_t3 one_v2 1.0
 x260_v2_t3 teammax_t3 1.0
 x260_v2_t3 teammin_t3 -1.0
 x260_v2_t3 slots_t3 -1.0
 x260_v2_t3 window_x260 1.0
 x260_v2_t3 bottleneck_x260 0.5173568144580142
 x261_v2_t3 obj 0.02157634893370943
 x261_v2_t3 one_v2 1.0
 x261_v2_t3 teammax_t3 1.0
 x261_v2_t3 teammin_t3 -1.0
 x261_v2_t3 slots_t3 -1.0
 x261_v2_t3 window_x261 1.0
 x261_v2_t3 bottleneck_x261 0.5173568144580142
 x262_v2_t3 obj 0.02157634893370943
 x262_v2_t3 one_v2 1.0
 x262_v2_t3 teammax_t3 1.0
 x262_v2_t3 teammin_t3 -1.0
 x262_v2_t3 slots_t3 -1.0
 x262_v2_t3 window_x262 1.0
 x262_v2_t3 bottleneck_x262 0.5173568144580142
 x263_v2_t3 obj 0.02157634893370943
 x263_v2_t3 one_v2 1.0
 x263_v2_t3 teammax_t3 1.0
 x263_v2_t3 teammin_t3 -1.0
 x263_v2_t3 slots_t3 -1.0
 x263_v2_t3 window_x263 1.0
 x263_v2_t3 bottleneck_x263 0.5173568144580142
 x264_v3_t3 obj 0.06642965342440638
 x264_v3_t3 one_v3 1.0
 x264_v3_t3 teammax_t3 1.0
 x264_v3_t3 teammin_t3 -1.0
 x264_v3_t3 slots_t3 -1.0
 x264_v3_t3 window_x264 1.0
 x264_v3_t3 bottleneck_x264 0.6541001036074444
 x265_v3_t3 obj 0.06642965342440638
 x265_v3_t3 one_v3 1.0
 x265_v3_t3 teammax_t3 1.0
 x265_v3_t3 teammin_t3 -1.0
 x265_v3_t3 slots_t3 -1.0
 x265_v3_t3 window_x265 1.0
 x265_v3_t3 bottleneck_x265 0.6541001036074444
 x266_v3_t3 obj 0.06642965342440638
 x266_v3_t3 one_v3 1.0
 x266_v3_t3 teammax_t3 1.0
 x266_v3_t3 teammin_t3 -1.0
 x266_v3_t3 slots_t3 -1.0
 x266_v3_t3 window_x266 1.0
 x266_v3_t3 bottleneck_x266 0.6541001036074444
 x267_v3_t3 obj 0.06642965342440638
 x267_v3_t3 one_v3 1.0
 x267_v3_t3 teammax_t3 1.0
 x267_v3_t3 teammin_t3 -1.0
 x267_v3_t3 slots_t3 -1.0
 x267_v3_t3 window_x267 1.0
 x267_v3_t3 bottleneck_x267 0.6541001036074444
 x268_v3_t3 obj 0.06642965342440638
 x268_v3_t3 one_v3 1.0
 x268_v3_t3 teammax_t3 1.0
 x268_v3_t3 teammin_t3 -1.0
 x268_v3_t3 slots_t3 -1.0
 x268_v3_t3 window_x268 1.0
 x268_v3_t3 bottleneck_x268 0.6541001036074444
 x269_v3_t3 obj 0.06642965342440638
 x269_v3_t3 one_v3 1.0
 x269_v3_t3 teammax_t3 1.0
 x269_v3_t3 teammin_t3 -1.0
 x269_v3_t3 slots_t3 -1.0
 x269_v3_t3 window_x269 1.0
 x269_v3_t3 bottleneck_x269 0.6541001036074444
 x270_v3_t3 obj 0.02011533007377457
 x270_v3_t3 one_v3 1.0
 x270_v3_t3 teammax_t3 1.0
 x270_v3_t3 teammin_t3 -1.0
 x270_v3_t3 slots_t3 -1.0
 x270_v3_t3 window_x270 1.0
 x270_v3_t3 bottleneck_x270 0.683517769141224
 x271_v3_t3 obj 0.06642965342440638
 x271_v3_t3 one_v3 1.0
 x271_v3_t3 teammax_t3 1.0
 x271_v3_t3 teammin_t3 -1.0
 x271_v3_t3 slots_t3 -1.0
 x271_v3_t3 window_x271 1.0
 x271_v3_t3 bottleneck_x271 0.6541001036074444
 x272_v3_t3 obj 0.06642965342440638
 x272_v3_t3 one_v3 1.0
 x272_v3_t3 teammax_t3 1.0
 x272_v3_t3 teammin_t3 -1.0
 x272_v3_t3 slots_t3 -1.0
 x272_v3_t3 window_x272 1.0
 x272_v3_t3 bottleneck_x272 0.6541001036074444
 x273_v3_t3 obj 0.06642965342440638
 x273_v3_t3 one_v3 1.0
 x273_v3_t3 teammax_t3 1.0
 x273_v3_t3 teammin_t3 -1.0
 x273_v3_t3 slots_t3 -1.0
 x273_v3_t3 window_x273 1.0
 x273_v3_t3 bottleneck_x273 0.6541001036074444
 x274_v4_t3 obj 0.021251344125605642
 x274_v4_t3 one_v4 1.0
 x274_v4_t3 teammax_t3 1.0
 x274_v4_t3 teammin_t3 -1.0
 x274_v4_t3 slots_t3 -1.0
 x274_v4_t3 window_x274 1.0
 x274_v4_t3 bottleneck_x274 0.4865446718060313
 x275_v4_t3 obj 0.021251344125605642
 x275_v4_t3 one_v4 1.0
 x275_v4_t3 teammax_t3 1.0
 x275_v4_t3 teammin_t3 -1.0
 x275_v4_t3 slots_t3 -1.0
 x275_v4_t3 window_x275 1.0
 x275_v4_t3 bottleneck_x275 0.4865446718060313
 x276_v4_t3 obj 0.021251344125605642
 x276_v4_t3 one_v4 1.0
 x276_v4_t3 teammax_t3 1.0
 x276_v4_t3 teammin_t3 -1.0
 x276_v4_t3 slots_t3 -1.0
 x276_v4_t3 window_x276 1.0
 x276_v4_t3 bottleneck_x276 0.4865446718060313
 x277_v4_t3 obj 0.021251344125605642
 x277_v4_t3 one_v4 1.0
 x277_v4_t3 teammax_t3 1.0
 x277_v4_t3 teammin_t3 -1.0
 x277_v4_t3 slots_t3 -1.0
 x277_v4_t3 window_x277 1.0
 x277_v4_t3 bottleneck_x277 0.4865446718060313
 x278_v4_t3 obj 0.021251344125605642
 x278_v4_t3 one_v4 1.0
 x278_v4_t3 teammax_t3 1.0
 x278_v4_t3 teammin_t3 -1.0
 x278_v4_t3 slots_t3 -1.0
 x278_v4_t3 window_x278 1.0
 x278_v4_t3 bottleneck_x278 0.4865446718060313
 x279_v4_t3 obj 0.021251344125605642
 x279_v4_t3 one_v4 1.0
 x279_v4_t3 teammax_t3 1.0
 x279_v4_t3 teammin_t3 -1.0
 x279_v4_t3 slots_t3 -1.0
 x279_v4_t3 window_x279 1.0
 x279_v4_t3 bottleneck_x279 0.4865446718060313
 x280_v4_t3 obj 0.021251344125605642
 x280_v4_t3 one_v4 1.0
 x280_v4_t3 teammax_t3 1.0
 x280_v4_t3 teammin_t3 -1.0
 x280_v4_t3 slots_t3 -1.0
 x280_v4_t3 window_x280 1.0
 x280_v4_t3 bottleneck_x280 0.4865446718060313
 x281_v4_t3 obj 0.021251344125605642
 x281_v4_t3 one_v4 1.0
 x281_v4_t3 teammax_t3 1.0
 x281_v4_t3 teammin_t3 -1.0
 x281_v4_t3 slots_t3 -1.0
 x281_v4_t3 window_x281 1.0
 x281_v4_t3 bottleneck_x281 0.4865446718060313
 x282_v4_t3 obj 0.021251344125605642
 x282_v4_t3 one_v4 1.0
 x282_v4_t3 teammax_t3 1.0
 x282_v4_t3 teammin_t3 -1.0
 x282_v4_t3 slots_t3 -1.0
 x282_v4_t3 window_x282 1.0
 x282_v4_t3 bottleneck_x282 0.4865446718060313
 x283_v4_t3 obj 0.021251344125605642
 x283_v4_t3 one_v4 1.0
 x283_v4_t3 teammax_t3 1.0
 x283_v4_t3 teammin_t3 -1.0
 x283_v4_t3 slots_t3 -1.0
 x283_v4_t3 window_x283 1.0
 x283_v4_t3 bottleneck_x283 0.4865446718060313
 x284_v4_t3 obj 0.021251344125605642
 x284_v4_t3 one_v4 1.0
 x284_v4_t3 teammax_t3 1.0
 x284_v4_t3 teammin_t3 -1.0
 x284_v4_t3 slots_t3 -1.0
 x284_v4_t3 window_x284 1.0
 x284_v4_t3 bottleneck_x284 0.4865446718060313
 x285_v4_t3 obj 0.021251344125605642
 x285_v4_t3 one_v4 1.0
 x285_v4_t3 teammax_t3 1.0
 x285_v4_t3 teammin_t3 -1.0
 x285_v4_t3 slots_t3 -1.0
 x285_v4_t3 window_x285 1.0
 x285_v4_t3 bottleneck_x285 0.4865446718060313
 x286_v5_t3 obj 0.05368540705313861
 x286_v5_t3 one_v5 1.0
 x286_v5_t3 teammax_t3 1.0
 x286_v5_t3 teammin_t3 -1.0
 x286_v5_t3 slots_t3 -1.0
 x286_v5_t3 window_x286 1.0
 x286_v5_t3 bottleneck_x286 0.6359146687969752
 x287_v5_t3 obj 0.05368540705313861
 x287_v5_t3 one_v5 1.0
 x287_v5_t3 teammax_t3 1.0
 x287_v5_t3 teammin_t3 -1.0
 x287_v5_t3 slots_t3 -1.0
 x287_v5_t3 window_x287 1.0
 x287_v5_t3 bottleneck_x287 0.6359146687969752
 x288_v5_t3 obj 0.05368540705313861
 x288_v5_t3 one_v5 1.0
 x288_v5_t3 teammax_t3 1.0
 x288_v5_t3 teammin_t3 -1.0
 x288_v5_t3 slots_t3 -1.0
 x288_v5_t3 window_x288 1.0
 x288_v5_t3 bottleneck_x288 0.6359146687969752
 x289_v5_t3 obj 0.05368540705313861
 x289_v5_t3 one_v5 1.0
 x289_v5_t3 teammax_t3 1.0
 x289_v5_t3 teammin_t3 -1.0
 x289_v5_t3 slots_t3 -1.0
 x289_v5_t3 window_x289 1.0
 x289_v5_t3 bottleneck_x289 0.6359146687969752
 x290_v5_t3 obj 0.05368540705313861
 x290_v5_t3 one_v5 1.0
 x290_v5_t3 teammax_t3 1.0
 x290_v5_t3 teammin_t3 -1.0
 x290_v5_t3 slots_t3 -1.0
 x290_v5_t3 window_x290 1.0
 x290_v5_t3 bottleneck_x290 0.6359146687969752
 x291_v5_t3 obj 0.05368540705313861
 x291_v5_t3 one_v5 1.0
 x291_v5_t3 teammax_t3 1.0
 x291_v5_t3 teammin_t3 -1.0
 x291_v5_t3 slots_t3 -1.0
 x291_v5_t3 window_x291 1.0
 x291_v5_t3 bottleneck_x291 0.6359146687969752
 x292_v5_t3 obj 0.05368540705313861
 x292_v5_t3 one_v5 1.0
 x292_v5_t3 teammax_t3 1.0
 x292_v5_t3 teammin_t3 -1.0
 x292_v5_t3 slots_t3 -1.0
 x292_v5_t3 window_x292 1.0
 x292_v5_t3 bottleneck_x292 0.6359146687969752
 x293_v5_t3 obj 0.05368540705313861
 x293_v5_t3 one_v5 1.0
 x293_v5_t3 teammax_t3 1.0
 x293_v5_t3 teammin_t3 -1.0
 x293_v5_t3 slots_t3 -1.0
 x293_v5_t3 window_x293 1.0
 x293_v5_t3 bottleneck_x293 0.6359146687969752
 x294_v5_t3 obj 0.05368540705313861
 x294_v5_t3 one_v5 1.0
 x294_v5_t3 teammax_t3 1.0
 x294_v5_t3 teammin_t3 -1.0
 x294_v5_t3 slots_t3 -1.0
 x294_v5_t3 window_x294 1.0
 x294_v5_t3 bottleneck_x294 0.6359146687969752
 x295_v5_t3 obj 0.05368540705313861
 x295_v5_t3 one_v5 1.0
 x295_v5_t3 teammax_t3 1.0
 x295_v5_t3 teammin_t3 -1.0
 x295_v5_t3 slots_t3 -1.0
 x295_v5_t3 window_x295 1.0
 x295_v5_t3 bottleneck_x295 0.6359146687969752
 x296_v6_t3 obj 0.017882969644960268
 x296_v6_t3 one_v6 1.0
 x296_v6_t3 teammax_t3 1.0
 x296_v6_t3 teammin_t3 -1.0
 x296_v6_t3 slots_t3 -1.0
 x296_v6_t3 window_x296 1.0
 x296_v6_t3 bottleneck_x296 0.5021054017618194
 x297_v6_t3 obj 0.017882969644960268
 x297_v6_t3 one_v6 1.0
 x297_v6_t3 teammax_t3 1.0
 x297_v6_t3 teammin_t3 -1.0
 x297_v6_t3 slots_t3 -1.0
 x297_v6_t3 window_x297 1.0
 x297_v6_t3 bottleneck_x297 0.5021054017618194
 x298_v6_t3 obj 0.017882969644960268
 x298_v6_t3 one_v6 1.0
 x298_v6_t3 teammax_t3 1.0
 x298_v6_t3 teammin_t3 -1.0
 x298_v6_t3 slots_t3 -1.0
 x298_v6_t3 window_x298 1.0
 x298_v6_t3 bottleneck_x298 0.5021054017618194
 x299_v6_t3 obj 0.017882969644960268
 x299_v6_t3 one_v6 1.0
 x299_v6_t3 teammax_t3 1.0
 x299_v6_t3 teammin_t3 -1.0
 x299_v6_t3 slots_t3 -1.0
 x299_v6_t3 window_x299 1.0
 x299_v6_t3 bottleneck_x299 0.5021054017618194
 x300_v6_t3 obj 0.017882969644960268
 x300_v6_t3 one_v6 1.0
 x300_v6_t3 teammax_t3 1.0
 x300_v6_t3 teammin_t3 -1.0
 x300_v6_t3 slots_t3 -1.0
 x300_v6_t3 window_x300 1.0
 x300_v6_t3 bottleneck_x300 0.5021054017618194
 x301_v6_t3 obj 0.017882969644960268
 x301_v6_t3 one_v6 1.0
 x301_v6_t3 teammax_t3 1.0
 x301_v6_t3 teammin_t3 -1.0
 x301_v6_t3 slots_t3 -1.0
 x301_v6_t3 window_x301 1.0
 x301_v6_t3 bottleneck_x301 0.5021054017618194
 x302_v6_t3 obj 0.017882969644960268
 x302_v6_t3 one_v6 1.0
 x302_v6_t3 teammax_t3 1.0
 x302_v6_t3 teammin_t3 -1.0
 x302_v6_t3 slots_t3 -1.0
 x302_v6_t3 window_x302 1.0
 x302_v6_t3 bottleneck_x302 0.5021054017618194
 x303_v6_t3 obj 0.017882969644960268
 x303_v6_t3 one_v6 1.0
 x303_v6_t3 teammax_t3 1.0
 x303_v6_t3 teammin_t3 -1.0
 x303_v6_t3 slots_t3 -1.0
 x303_v6_t3 window_x303 1.0
 x303_v6_t3 bottleneck_x303 0.5021054017618194
 x304_v6_t3 obj 0.017882969644960268
 x304_v6_t3 one_v6 1.0
 x304_v6_t3 teammax_t3 1.0
 x304_v6_t3 teammin_t3 -1.0
 x304_v6_t3 slots_t3 -1.0
 x304_v6_t3 window_x304 1.0
 x304_v6_t3 bottleneck_x304 0.5021054017618194
 x305_v6_t3 obj 0.017882969644960268
 x305_v6_t3 one_v6 1.0
 x305_v6_t3 teammax_t3 1.0
 x305_v6_t3 teammin_t3 -1.0
 x305_v6_t3 slots_t3 -1.0
 x305_v6_t3 window_x305 1.0
 x305_v6_t3 bottleneck_x305 0.5021054017618194
 x306_v7_t3 obj 0.029758043490946653
 x306_v7_t3 one_v7 1.0
 x306_v7_t3 teammax_t3 1.0
 x306_v7_t3 teammin_t3 -1.0
 x306_v7_t3 slots_t3 -1.0
 x306_v7_t3 window_x306 1.0
 x306_v7_t3 bottleneck_x306 0.5187788077180546
 x307_v7_t3 obj 0.029758043490946653
 x307_v7_t3 one_v7 1.0
 x307_v7_t3 teammax_t3 1.0
 x307_v7_t3 teammin_t3 -1.0
 x307_v7_t3 slots_t3 -1.0
 x307_v7_t3 window_x307 1.0
 x307_v7_t3 bottleneck_x307 0.5187788077180546
 x308_v7_t3 obj 0.029758043490946653
 x308_v7_t3 one_v7 1.0
 x308_v7_t3 teammax_t3 1.0
 x308_v7_t3 teammin_t3 -1.0
 x308_v7_t3 slots_t3 -1.0
 x308_v7_t3 window_x308 1.0
 x308_v7_t3 bottleneck_x308 0.5187788077180546
 x309_v7_t3 obj 0.029758043490946653
 x309_v7_t3 one_v7 1.0
 x309_v7_t3 teammax_t3 1.0
 x309_v7_t3 teammin_t3 -1.0
 x309_v7_t3 slots_t3 -1.0
 x309_v7_t3 window_x309 1.0
 x309_v7_t3 bottleneck_x309 0.5187788077180546
 x310_v7_t3 obj 0.029758043490946653
 x310_v7_t3 one_v7 1.0
 x310_v7_t3 teammax_t3 1.0
 x310_v7_t3 teammin_t3 -1.0
 x310_v7_t3 slots_t3 -1.0
 x310_v7_t3 window_x310 1.0
 x310_v7_t3 bottleneck_x310 0.5187788077180546
 x311_v7_t3 obj 0.029758043490946653
 x311_v7_t3 one_v7 1.0
 x311_v7_t3 teammax_t3 1.0
 x311_v7_t3 teammin_t3 -1.0
 x311_v7_t3 slots_t3 -1.0
 x311_v7_t3 window_x311 1.0
 x311_v7_t3 bottleneck_x311 0.5187788077180546
 x312_v7_t3 obj 0.029758043490946653
 x312_v7_t3 one_v7 1.0
 x312_v7_t3 teammax_t3 1.0
 x312_v7_t3 teammin_t3 -1.0
 x312_v7_t3 slots_t3 -1.0
 x312_v7_t3 window_x312 1.0
 x312_v7_t3 bottleneck_x312 0.5187788077180546
 x313_v7_t3 obj 0.029758043490946653
 x313_v7_t3 one_v7 1.0
 x313_v7_t3 teammax_t3 1.0
 x313_v7_t3 teammin_t3 -1.0
 x313_v7_t3 slots_t3 -1.0
 x313_v7_t3 window_x313 1.0
 x313_v7_t3 bottleneck_x313 0.5187788077180546
 x314_v7_t3 obj 0.029758043490946653
 x314_v7_t3 one_v7 1.0
 x314_v7_t3 teammax_t3 1.0
 x314_v7_t3 teammin_t3 -1.0
 x314_v7_t3 slots_t3 -1.0
 x314_v7_t3 window_x314 1.0
 x314_v7_t3 bottleneck_x314 0.5187788077180546
 x315_v0_t0 obj 0.05122292469598918
 x315_v0_t0 one_v0 1.0
 x315_v0_t0 teammax_t0 1.0
 x315_v0_t0 teammin_t0 -1.0
 x315_v0_t0 slots_t0 -1.0
 x315_v0_t0 window_x315 1.0
 x315_v0_t0 bottleneck_x315 0.6645545132426282
 x316_v0_t0 obj 0.05122292469598918
 x316_v0_t0 one_v0 1.0
 x316_v0_t0 teammax_t0 1.0
 x316_v0_t0 teammin_t0 -1.0
 x316_v0_t0 slots_t0 -1.0
 x316_v0_t0 window_x316 1.0
 x316_v0_t0 bottleneck_x316 0.6645545132426282
 x317_v0_t0 obj 0.05122292469598918
 x317_v0_t0 one_v0 1.0
 x317_v0_t0 teammax_t0 1.0
 x317_v0_t0 teammin_t0 -1.0
 x317_v0_t0 slots_t0 -1.0
 x317_v0_t0 window_x317 1.0
 x317_v0_t0 bottleneck_x317 0.6645545132426282
 x318_v0_t0 obj 0.05122292469598918
 x318_v0_t0 one_v0 1.0
 x318_v0_t0 teammax_t0 1.0
 x318_v0_t0 teammin_t0 -1.0
 x318_v0_t0 slots_t0 -1.0
 x318_v0_t0 window_x318 1.0
 x318_v0_t0 bottleneck_x318 0.6645545132426282
 x319_v0_t0 obj 0.05122292469598918
 x319_v0_t0 one_v0 1.0
 x319_v0_t0 teammax_t0 1.0
 x319_v0_t0 teammin_t0 -1.0
 x319_v0_t0 slots_t0 -1.0
 x319_v0_t0 window_x319 1.0
 x319_v0_t0 bottleneck_x319 0.6645545132426282
 x320_v1_t0 obj 0.2402713046374626
 x320_v1_t0 one_v1 1.0
 x320_v1_t0 teammax_t0 1.0
 x320_v1_t0 teammin_t0 -1.0
 x320_v1_t0 slots_t0 -1.0
 x320_v1_t0 window_x320 1.0
 x320_v1_t0 bottleneck_x320 0.8164830301845104
 x321_v1_t0 obj 0.2402713046374626
 x321_v1_t0 one_v1 1.0
 x321_v1_t0 teammax_t0 1.0
 x321_v1_t0 teammin_t0 -1.0
 x321_v1_t0 slots_t0 -1.0
 x321_v1_t0 window_x321 1.0
 x321_v1_t0 bottleneck_x321 0.8164830301845104
 x322_v1_t0 obj 0.2402713046374626
 x322_v1_t0 one_v1 1.0
 x322_v1_t0 teammax_t0 1.0
 x322_v1_t0 teammin_t0 -1.0
 x322_v1_t0 slots_t0 -1.0
 x322_v1_t0 window_x322 1.0
 x322_v1_t0 bottleneck_x322 0.8164830301845104
 x323_v1_t0 obj 0.2402713046374626
 x323_v1_t0 one_v1 1.0
 x323_v1_t0 teammax_t0 1.0
 x323_v1_t0 teammin_t0 -1.0
 x323_v1_t0 slots_t0 -1.0
 x323_v1_t0 window_x323 1.0
 x323_v1_t0 bottleneck_x323 0.8164830301845104
 x324_v1_t0 obj 0.2402713046374626
 x324_v1_t0 one_v1 1.0
 x324_v1_t0 teammax_t0 1.0
 x324_v1_t0 teammin_t0 -1.0
 x324_v1_t0 slots_t0 -1.0
 x324_v1_t0 window_x324 1.0
 x324_v1_t0 bottleneck_x324 0.8164830301845104
 x325_v2_t0 obj 0.026061040052613917
 x325_v2_t0 one_v2 1.0
 x325_v2_t0 teammax_t0 1.0
 x325_v2_t0 teammin_t0 -1.0
 x325_v2_t0 slots_t0 -1.0
 x325_v2_t0 window_x325 1.0
 x325_v2_t0 bottleneck_x325 0.6121734441874656
 x326_v2_t0 obj 0.02615342426026953
 x326_v2_t0 one_v2 1.0
 x326_v2_t0 teammax_t0 1.0
 x326_v2_t0 teammin_t0 -1.0
 x326_v2_t0 slots_t0 -1.0
 x326_v2_t0 window_x326 1.0
 x326_v2_t0 bottleneck_x326 0.6381036845119586
 x327_v2_t0 obj 0.0828342761375959
 x327_v2_t0 one_v2 1.0
 x327_v2_t0 teammax_t0 1.0
 x327_v2_t0 teammin_t0 -1.0
 x327_v2_t0 slots_t0 -1.0
 x327_v2_t0 window_x327 1.0
 x327_v2_t0 bottleneck_x327 0.6391498316866141
 x328_v2_t0 obj 0.026061040052613917
 x328_v2_t0 one_v2 1.0
 x328_v2_t0 teammax_t0 1.0
 x328_v2_t0 teammin_t0 -1.0
 x328_v2_t0 slots_t0 -1.0
 x328_v2_t0 window_x328 1.0
 x328_v2_t0 bottleneck_x328 0.6121734441874656
 x329_v2_t0 obj 0.02615342426026953
 x329_v2_t0 one_v2 1.0
 x329_v2_t0 teammax_t0 1.0
 x329_v2_t0 teammin_t0 -1.0
 x329_v2_t0 slots_t0 -1.0
 x329_v2_t0 window_x329 1.0
 x329_v2_t0 bottleneck_x329 0.6381036845119586
 x330_v3_t0 obj 0.034484071394915945
 x330_v3_t0 one_v3 1.0
 x330_v3_t0 teammax_t0 1.0
 x330_v3_t0 teammin_t0 -1.0
 x330_v3_t0 slots_t0 -1.0
 x330_v3_t0 window_x330 1.0
 x330_v3_t0 bottleneck_x330 0.7512823296080314
 x331_v3_t0 obj 0.034484071394915945
 x331_v3_t0 one_v3 1.0
 x331_v3_t0 teammax_t0 1.0
 x331_v3_t0 teammin_t0 -1.0
 x331_v3_t0 slots_t0 -1.0
 x331_v3_t0 window_x331 1.0
 x331_v3_t0 bottleneck_x331 0.7512823296080314
 x332_v3_t0 obj 0.034594462693894254
 x332_v3_t0 one_v3 1.0
 x332_v3_t0 teammax_t0 1.0
 x332_v3_t0 teammin_t0 -1.0
 x332_v3_t0 slots_t0 -1.0
 x332_v3_t0 window_x332 1.0
 x332_v3_t0 bottleneck_x332 0.7772125699325246
 x333_v3_t0 obj 0.034594462693894254
 x333_v3_t0 one_v3 1.0
 x333_v3_t0 teammax_t0 1.0
 x333_v3_t0 teammin_t0 -1.0
 x333_v3_t0 slots_t0 -1.0
 x333_v3_t0 window_x333 1.0
 x333_v3_t0 bottleneck_x333 0.7772125699325246
 x334_v3_t0 obj 0.034484071394915945
 x334_v3_t0 one_v3 1.0
 x334_v3_t0 teammax_t0 1.0
 x334_v3_t0 teammin_t0 -1.0
 x334_v3_t0 slots_t0 -1.0
 x334_v3_t0 window_x334 1.0
 x334_v3_t0 bottleneck_x334 0.7512823296080314
 x335_v4_t0 obj 0.029704395632784514
 x335_v4_t0 one_v4 1.0
 x335_v4_t0 teammax_t0 1.0
 x335_v4_t0 teammin_t0 -1.0
 x335_v4_t0 slots_t0 -1.0
 x335_v4_t0 window_x335 1.0
 x335_v4_t0 bottleneck_x335 0.5807266149254215
 x336_v4_t0 obj 0.029802336785261525
 x336_v4_t0 one_v4 1.0
 x336_v4_t0 teammax_t0 1.0
 x336_v4_t0 teammin_t0 -1.0
 x336_v4_t0 slots_t0 -1.0
 x336_v4_t0 window_x336 1.0
 x336_v4_t0 bottleneck_x336 0.6066568552499148
 x337_v4_t0 obj 0.07288365544907657
 x337_v4_t0 one_v4 1.0
 x337_v4_t0 teammax_t0 1.0
 x337_v4_t0 teammin_t0 -1.0
 x337_v4_t0 slots_t0 -1.0
 x337_v4_t0 window_x337 1.0
 x337_v4_t0 bottleneck_x337 0.6072418337838266
 x338_v4_t0 obj 0.029704395632784514
 x338_v4_t0 one_v4 1.0
 x338_v4_t0 teammax_t0 1.0
 x338_v4_t0 teammin_t0 -1.0
 x338_v4_t0 slots_t0 -1.0
 x338_v4_t0 window_x338 1.0
 x338_v4_t0 bottleneck_x338 0.5807266149254215
 x339_v4_t0 obj 0.029704395632784514
 x339_v4_t0 one_v4 1.0
 x339_v4_t0 teammax_t0 1.0
 x339_v4_t0 teammin_t0 -1.0
 x339_v4_t0 slots_t0 -1.0
 x339_v4_t0 window_x339 1.0
 x339_v4_t0 bottleneck_x339 0.5807266149254215
 x340_v5_t0 obj 0.24779561423885973
 x340_v5_t0 one_v5 1.0
 x340_v5_t0 teammax_t0 1.0
 x340_v5_t0 teammin_t0 -1.0
 x340_v5_t0 slots_t0 -1.0
 x340_v5_t0 window_x340 1.0
 x340_v5_t0 bottleneck_x340 0.6091987701273514
 x341_v5_t0 obj 0.24779561423885973
 x341_v5_t0 one_v5 1.0
 x341_v5_t0 teammax_t0 1.0
 x341_v5_t0 teammin_t0 -1.0
 x341_v5_t0 slots_t0 -1.0
 x341_v5_t0 window_x341 1.0
 x341_v5_t0 bottleneck_x341 0.6091987701273514
 x342_v5_t0 obj 0.24779561423885973
 x342_v5_t0 one_v5 1.0
 x342_v5_t0 teammax_t0 1.0
 x342_v5_t0 teammin_t0 -1.0
 x342_v5_t0 slots_t0 -1.0
 x342_v5_t0 window_x342 1.0
 x342_v5_t0 bottleneck_x342 0.6091987701273514
 x343_v5_t0 obj 0.24779561423885973
 x343_v5_t0 one_v5 1.0
 x343_v5_t0 teammax_t0 1.0
 x343_v5_t0 teammin_t0 -1.0
 x343_v5_t0 slots_t0 -1.0
 x343_v5_t0 window_x343 1.0
 x343_v5_t0 bottleneck_x343 0.6091987701273514
 x344_v5_t0 obj 0.24779561423885973
 x344_v5_t0 one_v5 1.0
 x344_v5_t0 teammax_t0 1.0
 x344_v5_t0 teammin_t0 -1.0
 x344_v5_t0 slots_t0 -1.0
 x344_v5_t0 window_x344 1.0
 x344_v5_t0 bottleneck_x344 0.6091987701273514
 x345_v6_t0 obj 0.03094372323832037
 x345_v6_t0 one_v6 1.0
 x345_v6_t0 teammax_t0 1.0
 x345_v6_t0 teammin_t0 -1.0
 x345_v6_t0 slots_t0 -1.0
 x345_v6_t0 window_x345 1.0
 x345_v6_t0 bottleneck_x345 0.5953432874367195
 x346_v6_t0 obj 0.14180795041526684
 x346_v6_t0 one_v6 1.0
 x346_v6_t0 teammax_t0 1.0
 x346_v6_t0 teammin_t0 -1.0
 x346_v6_t0 slots_t0 -1.0
 x346_v6_t0 window_x346 1.0
 x346_v6_t0 bottleneck_x346 0.6114288935680121
 x347_v6_t0 obj 0.14180795041526684
 x347_v6_t0 one_v6 1.0
 x347_v6_t0 teammax_t0 1.0
 x347_v6_t0 teammin_t0 -1.0
 x347_v6_t0 slots_t0 -1.0
 x347_v6_t0 window_x347 1.0
 x347_v6_t0 bottleneck_x347 0.6114288935680121
 x348_v6_t0 obj 0.03094372323832037
 x348_v6_t0 one_v6 1.0
 x348_v6_t0 teammax_t0 1.0
 x348_v6_t0 teammin_t0 -1.0
 x348_v6_t0 slots_t0 -1.0
 x348_v6_t0 window_x348 1.0
 x348_v6_t0 bottleneck_x348 0.5953432874367195
 x349_v6_t0 obj 0.14180795041526684
 x349_v6_t0 one_v6 1.0
 x349_v6_t0 teammax_t0 1.0
 x349_v6_t0 teammin_t0 -1.0
 x349_v6_t0 slots_t0 -1.0
 x349_v6_t0 window_x349 1.0
 x349_v6_t0 bottleneck_x349 0.6114288935680121
 x350_v7_t0 obj 0.06445308816428708
 x350_v7_t0 one_v7 1.0
 x350_v7_t0 teammax_t0 1.0
 x350_v7_t0 teammin_t0 -1.0
 x350_v7_t0 slots_t0 -1.0
 x350_v7_t0 window_x350 1.0
 x350_v7_t0 bottleneck_x350 0.611044160186012
 x351_v7_t0 obj 0.20669178815951983
 x351_v7_t0 one_v7 1.0
 x351_v7_t0 teammax_t0 1.0
 x351_v7_t0 teammin_t0 -1.0
 x351_v7_t0 slots_t0 -1.0
 x351_v7_t0 window_x351 1.0
 x351_v7_t0 bottleneck_x351 0.5857464674686962
 x352_v7_t0 obj 0.20669178815951983
 x352_v7_t0 one_v7 1.0
 x352_v7_t0 teammax_t0 1.0
 x352_v7_t0 teammin_t0 -1.0
 x352_v7_t0 slots_t0 -1.0
 x352_v7_t0 window_x352 1.0
 x352_v7_t0 bottleneck_x352 0.5857464674686962
 x353_v7_t0 obj 0.06445308816428708
 x353_v7_t0 one_v7 1.0
 x353_v7_t0 teammax_t0 1.0
 x353_v7_t0 teammin_t0 -1.0
 x353_v7_t0 slots_t0 -1.0
 x353_v7_t0 window_x353 1.0
 x353_v7_t0 bottleneck_x353 0.611044160186012
 x354_v7_t0 obj 0.13756639270352872
 x354_v7_t0 one_v7 1.0
 x354_v7_t0 teammax_t0 1.0
 x354_v7_t0 teammin_t0 -1.0
 x354_v7_t0 slots_t0 -1.0
 x354_v7_t0 window_x354 1.0
 x354_v7_t0 bottleneck_x354 0.6282142787500903
 x355_v0_t1 obj 0.1210551195516622
 x355_v0_t1 one_v0 1.0
 x355_v0_t1 teammax_t1 1.0
 x355_v0_t1 teammin_t1 -1.0
 x355_v0_t1 slots_t1 -1.0
 x355_v0_t1 window_x355 1.0
 x355_v0_t1 bottleneck_x355 0.6747007927460958
 x356_v0_t1 obj 0.1210551195516622
 x356_v0_t1 one_v0 1.0
 x356_v0_t1 teammax_t1 1.0
 x356_v0_t1 teammin_t1 -1.0
 x356_v0_t1 slots_t1 -1.0
 x356_v0_t1 window_x356 1.0
 x356_v0_t1 bottleneck_x356 0.6747007927460958
 x357_v0_t1 obj 0.1210551195516622
 x357_v0_t1 one_v0 1.0
 x357_v0_t1 teammax_t1 1.0
 x357_v0_t1 teammin_t1 -1.0
 x357_v0_t1 slots_t1 -1.0
 x357_v0_t1 window_x357 1.0
 x357_v0_t1 bottleneck_x357 0.6747007927460958
 x358_v0_t1 obj 0.1210551195516622
 x358_v0_t1 one_v0 1.0
 x358_v0_t1 teammax_t1 1.0
 x358_v0_t1 teammin_t1 -1.0
 x358_v0_t1 slots_t1 -1.0
 x358_v0_t1 window_x358 1.0
 x358_v0_t1 bottleneck_x358 0.6747007927460958
 x359_v0_t1 obj 0.1210551195516622
 x359_v0_t1 one_v0 1.0
 x359_v0_t1 teammax_t1 1.0
 x359_v0_t1 teammin_t1 -1.0
 x359_v0_t1 slots_t1 -1.0
 x359_v0_t1 window_x359 1.0
 x359_v0_t1 bottleneck_x359 0.6747007927460958
 x360_v1_t1 obj 0.11054962789898741
 x360_v1_t1 one_v1 1.0
 x360_v1_t1 teammax_t1 1.0
 x360_v1_t1 teammin_t1 -1.0
 x360_v1_t1 slots_t1 -1.0
 x360_v1_t1 window_x360 1.0
 x360_v1_t1 bottleneck_x360 1.0
 x361_v1_t1 obj 0.11054962789898741
 x361_v1_t1 one_v1 1.0
 x361_v1_t1 teammax_t1 1.0
 x361_v1_t1 teammin_t1 -1.0
 x361_v1_t1 slots_t1 -1.0
 x361_v1_t1 window_x361 1.0
 x361_v1_t1 bottleneck_x361 1.0
 x362_v1_t1 obj 0.11054962789898741
 x362_v1_t1 one_v1 1.0
 x362_v1_t1 teammax_t1 1.0
 x362_v1_t1 teammin_t1 -1.0
 x362_v1_t1 slots_t1 -1.0
 x362_v1_t1 window_x362 1.0
 x362_v1_t1 bottleneck_x362 1.0
 x363_v1_t1 obj 0.11054962789898741
 x363_v1_t1 one_v1 1.0
 x363_v1_t1 teammax_t1 1.0
 x363_v1_t1 teammin_t1 -1.0
 x363_v1_t1 slots_t1 -1.0
 x363_v1_t1 window_x363 1.0
 x363_v1_t1 bottleneck_x363 1.0
 x364_v1_t1 obj 0.11054962789898741
 x364_v1_t1 one_v1 1.0
 x364_v1_t1 teammax_t1 1.0
 x364_v1_t1 teammin_t1 -1.0
 x364_v1_t1 slots_t1 -1.0
 x364_v1_t1 window_x364 1.0
 x364_v1_t1 bottleneck_x364 1.0
 x365_v2_t1 obj 0.04433949642229046
 x365_v2_t1 one_v2 1.0
 x365_v2_t1 teammax_t1 1.0
 x365_v2_t1 teammin_t1 -1.0
 x365_v2_t1 slots_t1 -1.0
 x365_v2_t1 window_x365 1.0
 x365_v2_t1 bottleneck_x365 0.5218288409509859
 x366_v2_t1 obj 0.04433949642229046
 x366_v2_t1 one_v2 1.0
 x366_v2_t1 teammax_t1 1.0
 x366_v2_t1 teammin_t1 -1.0
 x366_v2_t1 slots_t1 -1.0
 x366_v2_t1 window_x366 1.0
 x366_v2_t1 bottleneck_x366 0.5218288409509859
 x367_v2_t1 obj 0.04433949642229046
 x367_v2_t1 one_v2 1.0
 x367_v2_t1 teammax_t1 1.0
 x367_v2_t1 teammin_t1 -1.0
 x367_v2_t1 slots_t1 -1.0
 x367_v2_t1 window_x367 1.0
 x367_v2_t1 bottleneck_x367 0.5218288409509859
 x368_v2_t1 obj 0.04433949642229046
 x368_v2_t1 one_v2 1.0
 x368_v2_t1 teammax_t1 1.0
 x368_v2_t1 teammin_t1 -1.0
 x368_v2_t1 slots_t1 -1.0
 x368_v2_t1 window_x368 1.0
 x368_v2_t1 bottleneck_x368 0.5218288409509859
 x369_v2_t1 obj 0.04433949642229046
 x369_v2_t1 one_v2 1.0
 x369_v2_t1 teammax_t1 1.0
 x369_v2_t1 teammin_t1 -1.0
 x369_v2_t1 slots_t1 -1.0
 x369_v2_t1 window_x369 1.0
 x369_v2_t1 bottleneck_x369 0.5218288409509859
 x370_v3_t1 obj 0.03630791153970422
 x370_v3_t1 one_v3 1.0
 x370_v3_t1 teammax_t1 1.0
 x370_v3_t1 teammin_t1 -1.0
 x370_v3_t1 slots_t1 -1.0
 x370_v3_t1 window_x370 1.0
 x370_v3_t1 bottleneck_x370 0.710630794671942
 x371_v3_t1 obj 0.03630791153970422
 x371_v3_t1 one_v3 1.0
 x371_v3_t1 teammax_t1 1.0
 x371_v3_t1 teammin_t1 -1.0
 x371_v3_t1 slots_t1 -1.0
 x371_v3_t1 window_x371 1.0
 x371_v3_t1 bottleneck_x371 0.710630794671942
 x372_v3_t1 obj 0.04706428182820481
 x372_v3_t1 one_v3 1.0
 x372_v3_t1 teammax_t1 1.0
 x372_v3_t1 teammin_t1 -1.0
 x372_v3_t1 slots_t1 -1.0
 x372_v3_t1 window_x372 1.0
 x372_v3_t1 bottleneck_x372 0.7660377553787515
 x373_v3_t1 obj 0.04706428182820481
 x373_v3_t1 one_v3 1.0
 x373_v3_t1 teammax_t1 1.0
 x373_v3_t1 teammin_t1 -1.0
 x373_v3_t1 slots_t1 -1.0
 x373_v3_t1 window_x373 1.0
 x373_v3_t1 bottleneck_x373 0.7660377553787515
 x374_v3_t1 obj 0.8285305343363317
 x374_v3_t1 one_v3 1.0
 x374_v3_t1 teammax_t1 1.0
 x374_v3_t1 teammin_t1 -1.0
 x374_v3_t1 slots_t1 -1.0
 x374_v3_t1 window_x374 1.0
 x374_v3_t1 bottleneck_x374 0.6544239241287908
 x375_v4_t1 obj 0.03342025694856923
 x375_v4_t1 one_v4 1.0
 x375_v4_t1 teammax_t1 1.0
 x375_v4_t1 teammin_t1 -1.0
 x375_v4_t1 slots_t1 -1.0
 x375_v4_t1 window_x375 1.0
 x375_v4_t1 bottleneck_x375 0.492333080428416
 x376_v4_t1 obj 0.03342025694856923
 x376_v4_t1 one_v4 1.0
 x376_v4_t1 teammax_t1 1.0
 x376_v4_t1 teammin_t1 -1.0
 x376_v4_t1 slots_t1 -1.0
 x376_v4_t1 window_x376 1.0
 x376_v4_t1 bottleneck_x376 0.492333080428416
 x377_v4_t1 obj 0.03342025694856923
 x377_v4_t1 one_v4 1.0
 x377_v4_t1 teammax_t1 1.0
 x377_v4_t1 teammin_t1 -1.0
 x377_v4_t1 slots_t1 -1.0
 x377_v4_t1 window_x377 1.0
 x377_v4_t1 bottleneck_x377 0.492333080428416
 x378_v4_t1 obj 0.03342025694856923
 x378_v4_t1 one_v4 1.0
 x378_v4_t1 teammax_t1 1.0
 x378_v4_t1 teammin_t1 -1.0
 x378_v4_t1 slots_t1 -1.0
 x378_v4_t1 window_x378 1.0
 x378_v4_t1 bottleneck_x378 0.492333080428416
 x379_v4_t1 obj 0.03342025694856923
 x379_v4_t1 one_v4 1.0
 x379_v4_t1 teammax_t1 1.0
 x379_v4_t1 teammin_t1 -1.0
 x379_v4_t1 slots_t1 -1.0
 x379_v4_t1 window_x379 1.0
 x379_v4_t1 bottleneck_x379 0.492333080428416
 x380_v5_t1 obj 0.10722074716696524
 x380_v5_t1 one_v5 1.0
 x380_v5_t1 teammax_t1 1.0
 x380_v5_t1 teammin_t1 -1.0
 x380_v5_t1 slots_t1 -1.0
 x380_v5_t1 window_x380 1.0
 x380_v5_t1 bottleneck_x380 0.6668009639450271
 x381_v5_t1 obj 0.10722074716696524
 x381_v5_t1 one_v5 1.0
 x381_v5_t1 teammax_t1 1.0
 x381_v5_t1 teammin_t1 -1.0
 x381_v5_t1 slots_t1 -1.0
 x381_v5_t1 window_x381 1.0
 x381_v5_t1 bottleneck_x381 0.6668009639450271
 x382_v5_t1 obj 0.10722074716696524
 x382_v5_t1 one_v5 1.0
 x382_v5_t1 teammax_t1 1.0
 x382_v5_t1 teammin_t1 -1.0
 x382_v5_t1 slots_t1 -1.0
 x382_v5_t1 window_x382 1.0
 x382_v5_t1 bottleneck_x382 0.6668009639450271
 x383_v5_t1 obj 0.10722074716696524
 x383_v5_t1 one_v5 1.0
 x383_v5_t1 teammax_t1 1.0
 x383_v5_t1 teammin_t1 -1.0
 x383_v5_t1 slots_t1 -1.0
 x383_v5_t1 window_x383 1.0
 x383_v5_t1 bottleneck_x383 0.6668009639450271
 x384_v5_t1 obj 0.10722074716696524
 x384_v5_t1 one_v5 1.0
 x384_v5_t1 teammax_t1 1.0
 x384_v5_t1 teammin_t1 -1.0
 x384_v5_t1 slots_t1 -1.0
 x384_v5_t1 window_x384 1.0
 x384_v5_t1 bottleneck_x384 0.6668009639450271
 x385_v6_t1 obj 0.023579932206397758
 x385_v6_t1 one_v6 1.0
 x385_v6_t1 teammax_t1 1.0
 x385_v6_t1 teammin_t1 -1.0
 x385_v6_t1 slots_t1 -1.0
 x385_v6_t1 window_x385 1.0
 x385_v6_t1 bottleneck_x385 0.5091374962467108
 x386_v6_t1 obj 0.023579932206397758
 x386_v6_t1 one_v6 1.0
 x386_v6_t1 teammax_t1 1.0
 x386_v6_t1 teammin_t1 -1.0
 x386_v6_t1 slots_t1 -1.0
 x386_v6_t1 window_x386 1.0
 x386_v6_t1 bottleneck_x386 0.5091374962467108
 x387_v6_t1 obj 0.023579932206397758
 x387_v6_t1 one_v6 1.0
 x387_v6_t1 teammax_t1 1.0
 x387_v6_t1 teammin_t1 -1.0
 x387_v6_t1 slots_t1 -1.0
 x387_v6_t1 window_x387 1.0
 x387_v6_t1 bottleneck_x387 0.5091374962467108
 x388_v6_t1 obj 0.023579932206397758
 x388_v6_t1 one_v6 1.0
 x388_v6_t1 teammax_t1 1.0
 x388_v6_t1 teammin_t1 -1.0
 x388_v6_t1 slots_t1 -1.0
 x388_v6_t1 window_x388 1.0
 x388_v6_t1 bottleneck_x388 0.5091374962467108
 x389_v6_t1 obj 0.023579932206397758
 x389_v6_t1 one_v6 1.0
 x389_v6_t1 teammax_t1 1.0
 x389_v6_t1 teammin_t1 -1.0
 x389_v6_t1 slots_t1 -1.0
 x389_v6_t1 window_x389 1.0
 x389_v6_t1 bottleneck_x389 0.5091374962467108
 x390_v7_t1 obj 0.03046361006747478
 x390_v7_t1 one_v7 1.0
 x390_v7_t1 teammax_t1 1.0
 x390_v7_t1 teammin_t1 -1.0
 x390_v7_t1 slots_t1 -1.0
 x390_v7_t1 window_x390 1.0
 x390_v7_t1 bottleneck_x390 0.5272345892095943
 x391_v7_t1 obj 0.03046361006747478
 x391_v7_t1 one_v7 1.0
 x391_v7_t1 teammax_t1 1.0
 x391_v7_t1 teammin_t1 -1.0
 x391_v7_t1 slots_t1 -1.0
 x391_v7_t1 window_x391 1.0
 x391_v7_t1 bottleneck_x391 0.5272345892095943
 x392_v7_t1 obj 0.03046361006747478
 x392_v7_t1 one_v7 1.0
 x392_v7_t1 teammax_t1 1.0
 x392_v7_t1 teammin_t1 -1.0
 x392_v7_t1 slots_t1 -1.0
 x392_v7_t1 window_x392 1.0
 x392_v7_t1 bottleneck_x392 0.5272345892095943
 x393_v7_t1 obj 0.03046361006747478
 x393_v7_t1 one_v7 1.0
 x393_v7_t1 teammax_t1 1.0
 x393_v7_t1 teammin_t1 -1.0
 x393_v7_t1 slots_t1 -1.0
 x393_v7_t1 window_x393 1.0
 x393_v7_t1 bottleneck_x393 0.5272345892095943
 x394_v7_t1 obj 0.03046361006747478
 x394_v7_t1 one_v7 1.0
 x394_v7_t1 teammax_t1 1.0
 x394_v7_t1 teammin_t1 -1.0
 x394_v7_t1 slots_t1 -1.0
 x394_v7_t1 window_x394 1.0
 x394_v7_t1 bottleneck_x394 0.5272345892095943
 x395_v0_t2 obj 0.11935739702777441
 x395_v0_t2 one_v0 1.0
 x395_v0_t2 teammax_t2 1.0
 x395_v0_t2 teammin_t2 -1.0
 x395_v0_t2 slots_t2 -1.0
 x395_v0_t2 window_x395 1.0
 x395_v0_t2 bottleneck_x395 0.6165650474904326
 x396_v0_t2 obj 0.11935739702777441
 x396_v0_t2 one_v0 1.0
 x396_v0_t2 teammax_t2 1.0
 x396_v0_t2 teammin_t2 -1.0
 x396_v0_t2 slots_t2 -1.0
 x396_v0_t2 window_x396 1.0
 x396_v0_t2 bottleneck_x396 0.6165650474904326
 x397_v0_t2 obj 0.11935739702777441
 x397_v0_t2 one_v0 1.0
 x397_v0_t2 teammax_t2 1.0
 x397_v0_t2 teammin_t2 -1.0
 x397_v0_t2 slots_t2 -1.0
 x397_v0_t2 window_x397 1.0
 x397_v0_t2 bottleneck_x397 0.6165650474904326
 x398_v0_t2 obj 0.11935739702777441
 x398_v0_t2 one_v0 1.0
 x398_v0_t2 teammax_t2 1.0
 x398_v0_t2 teammin_t2 -1.0
 x398_v0_t2 slots_t2 -1.0
 x398_v0_t2 window_x398 1.0
 x398_v0_t2 bottleneck_x398 0.6165650474904326
 x399_v0_t2 obj 0.11935739702777441
 x399_v0_t2 one_v0 1.0
 x399_v0_t2 teammax_t2 1.0
 x399_v0_t2 teammin_t2 -1.0
 x399_v0_t2 slots_t2 -1.0
 x399_v0_t2 window_x399 1.0
 x399_v0_t2 bottleneck_x399 0.6165650474904326
 x400_v1_t2 obj 0.10840956496195382
 x400_v1_t2 one_v1 1.0
 x400_v1_t2 teammax_t2 1.0
 x400_v1_t2 teammin_t2 -1.0
 x400_v1_t2 slots_t2 -1.0
 x400_v1_t2 window_x400 1.0
 x400_v1_t2 bottleneck_x400 0.9911838163027976
 x401_v1_t2 obj 0.07832697117627041
 x401_v1_t2 one_v1 1.0
 x401_v1_t2 teammax_t2 1.0
 x401_v1_t2 teammin_t2 -1.0
 x401_v1_t2 slots_t2 -1.0
 x401_v1_t2 window_x401 1.0
 x401_v1_t2 bottleneck_x401 0.8554305699139301
 x402_v1_t2 obj 0.031939246612988054
 x402_v1_t2 one_v1 1.0
 x402_v1_t2 teammax_t2 1.0
 x402_v1_t2 teammin_t2 -1.0
 x402_v1_t2 slots_t2 -1.0
 x402_v1_t2 window_x402 1.0
 x402_v1_t2 bottleneck_x402 0.850084511065468
 x403_v1_t2 obj 0.10840956496195382
 x403_v1_t2 one_v1 1.0
 x403_v1_t2 teammax_t2 1.0
 x403_v1_t2 teammin_t2 -1.0
 x403_v1_t2 slots_t2 -1.0
 x403_v1_t2 window_x403 1.0
 x403_v1_t2 bottleneck_x403 0.9911838163027976
 x404_v1_t2 obj 0.07832697117627041
 x404_v1_t2 one_v1 1.0
 x404_v1_t2 teammax_t2 1.0
 x404_v1_t2 teammin_t2 -1.0
 x404_v1_t2 slots_t2 -1.0
 x404_v1_t2 window_x404 1.0
 x404_v1_t2 bottleneck_x404 0.8554305699139301
 x405_v2_t2 obj 0.020128003527263662
 x405_v2_t2 one_v2 1.0
 x405_v2_t2 teammax_t2 1.0
 x405_v2_t2 teammin_t2 -1.0
 x405_v2_t2 slots_t2 -1.0
 x405_v2_t2 window_x405 1.0
 x405_v2_t2 bottleneck_x405 0.4498528971438341
 x406_v2_t2 obj 0.020128003527263662
 x406_v2_t2 one_v2 1.0
 x406_v2_t2 teammax_t2 1.0
 x406_v2_t2 teammin_t2 -1.0
 x406_v2_t2 slots_t2 -1.0
 x406_v2_t2 window_x406 1.0
 x406_v2_t2 bottleneck_x406 0.4498528971438341
 x407_v2_t2 obj 0.020128003527263662
 x407_v2_t2 one_v2 1.0
 x407_v2_t2 teammax_t2 1.0
 x407_v2_t2 teammin_t2 -1.0
 x407_v2_t2 slots_t2 -1.0
 x407_v2_t2 window_x407 1.0
 x407_v2_t2 bottleneck_x407 0.4498528971438341
 x408_v2_t2 obj 0.020128003527263662
 x408_v2_t2 one_v2 1.0
 x408_v2_t2 teammax_t2 1.0
 x408_v2_t2 teammin_t2 -1.0
 x408_v2_t2 slots_t2 -1.0
 x408_v2_t2 window_x408 1.0
 x408_v2_t2 bottleneck_x408 0.4498528971438341
 x409_v2_t2 obj 0.020128003527263662
 x409_v2_t2 one_v2 1.0
 x409_v2_t2 teammax_t2 1.0
 x409_v2_t2 teammin_t2 -1.0
 x409_v2_t2 slots_t2 -1.0
 x409_v2_t2 window_x409 1.0
 x409_v2_t2 bottleneck_x409 0.4498528971438341
 x410_v3_t2 obj 0.053810145530694166
 x410_v3_t2 one_v3 1.0
 x410_v3_t2 teammax_t2 1.0
 x410_v3_t2 teammin_t2 -1.0
 x410_v3_t2 slots_t2 -1.0
 x410_v3_t2 window_x410 1.0
 x410_v3_t2 bottleneck_x410 0.5867862858143719
 x411_v3_t2 obj 0.053810145530694166
 x411_v3_t2 one_v3 1.0
 x411_v3_t2 teammax_t2 1.0
 x411_v3_t2 teammin_t2 -1.0
 x411_v3_t2 slots_t2 -1.0
 x411_v3_t2 window_x411 1.0
 x411_v3_t2 bottleneck_x411 0.5867862858143719
 x412_v3_t2 obj 0.053810145530694166
 x412_v3_t2 one_v3 1.0
 x412_v3_t2 teammax_t2 1.0
 x412_v3_t2 teammin_t2 -1.0
 x412_v3_t2 slots_t2 -1.0
 x412_v3_t2 window_x412 1.0
 x412_v3_t2 bottleneck_x412 0.5867862858143719
 x413_v3_t2 obj 0.053810145530694166
 x413_v3_t2 one_v3 1.0
 x413_v3_t2 teammax_t2 1.0
 x413_v3_t2 teammin_t2 -1.0
 x413_v3_t2 slots_t2 -1.0
 x413_v3_t2 window_x413 1.0
 x413_v3_t2 bottleneck_x413 0.5867862858143719
 x414_v3_t2 obj 0.053810145530694166
 x414_v3_t2 one_v3 1.0
 x414_v3_t2 teammax_t2 1.0
 x414_v3_t2 teammin_t2 -1.0
 x414_v3_t2 slots_t2 -1.0
 x414_v3_t2 window_x414 1.0
 x414_v3_t2 bottleneck_x414 0.5867862858143719
 x415_v4_t2 obj 0.01955143461468993
 x415_v4_t2 one_v4 1.0
 x415_v4_t2 teammax_t2 1.0
 x415_v4_t2 teammin_t2 -1.0
 x415_v4_t2 slots_t2 -1.0
 x415_v4_t2 window_x415 1.0
 x415_v4_t2 bottleneck_x415 0.41908945852901175
 x416_v4_t2 obj 0.01955143461468993
 x416_v4_t2 one_v4 1.0
 x416_v4_t2 teammax_t2 1.0
 x416_v4_t2 teammin_t2 -1.0
 x416_v4_t2 slots_t2 -1.0
 x416_v4_t2 window_x416 1.0
 x416_v4_t2 bottleneck_x416 0.41908945852901175
 x417_v4_t2 obj 0.01955143461468993
 x417_v4_t2 one_v4 1.0
 x417_v4_t2 teammax_t2 1.0
 x417_v4_t2 teammin_t2 -1.0
 x417_v4_t2 slots_t2 -1.0
 x417_v4_t2 window_x417 1.0
 x417_v4_t2 bottleneck_x417 0.41908945852901175
 x418_v4_t2 obj 0.01955143461468993
 x418_v4_t2 one_v4 1.0
 x418_v4_t2 teammax_t2 1.0
 x418_v4_t2 teammin_t2 -1.0
 x418_v4_t2 slots_t2 -1.0
 x418_v4_t2 window_x418 1.0
 x418_v4_t2 bottleneck_x418 0.41908945852901175
 x419_v4_t2 obj 0.01955143461468993
 x419_v4_t2 one_v4 1.0
 x419_v4_t2 teammax_t2 1.0
 x419_v4_t2 teammin_t2 -1.0
 x419_v4_t2 slots_t2 -1.0
 x419_v4_t2 window_x419 1.0
 x419_v4_t2 bottleneck_x419 0.41908945852901175
 x420_v5_t2 obj 0.1215545592972838
 x420_v5_t2 one_v5 1.0
 x420_v5_t2 teammax_t2 1.0
 x420_v5_t2 teammin_t2 -1.0
 x420_v5_t2 slots_t2 -1.0
 x420_v5_t2 window_x420 1.0
 x420_v5_t2 bottleneck_x420 0.6346936099348234
 x421_v5_t2 obj 0.1215545592972838
 x421_v5_t2 one_v5 1.0
 x421_v5_t2 teammax_t2 1.0
 x421_v5_t2 teammin_t2 -1.0
 x421_v5_t2 slots_t2 -1.0
 x421_v5_t2 window_x421 1.0
 x421_v5_t2 bottleneck_x421 0.6346936099348234
 x422_v5_t2 obj 0.1215545592972838
 x422_v5_t2 one_v5 1.0
 x422_v5_t2 teammax_t2 1.0
 x422_v5_t2 teammin_t2 -1.0
 x422_v5_t2 slots_t2 -1.0
 x422_v5_t2 window_x422 1.0
 x422_v5_t2 bottleneck_x422 0.6346936099348234
 x423_v5_t2 obj 0.1215545592972838
 x423_v5_t2 one_v5 1.0
 x423_v5_t2 teammax_t2 1.0
 x423_v5_t2 teammin_t2 -1.0
 x423_v5_t2 slots_t2 -1.0
 x423_v5_t2 window_x423 1.0
 x423_v5_t2 bottleneck_x423 0.6346936099348234
 x424_v5_t2 obj 0.1215545592972838
 x424_v5_t2 one_v5 1.0
 x424_v5_t2 teammax_t2 1.0
 x424_v5_t2 teammin_t2 -1.0
 x424_v5_t2 slots_t2 -1.0
 x424_v5_t2 window_x424 1.0
 x424_v5_t2 bottleneck_x424 0.6346936099348234
 x425_v6_t2 obj 0.01588109289847695
 x425_v6_t2 one_v6 1.0
 x425_v6_t2 teammax_t2 1.0
 x425_v6_t2 teammin_t2 -1.0
 x425_v6_t2 slots_t2 -1.0
 x425_v6_t2 window_x425 1.0
 x425_v6_t2 bottleneck_x425 0.43477849443447714
 x426_v6_t2 obj 0.01588109289847695
 x426_v6_t2 one_v6 1.0
 x426_v6_t2 teammax_t2 1.0
 x426_v6_t2 teammin_t2 -1.0
 x426_v6_t2 slots_t2 -1.0
 x426_v6_t2 window_x426 1.0
 x426_v6_t2 bottleneck_x426 0.43477849443447714
 x427_v6_t2 obj 0.01588109289847695
 x427_v6_t2 one_v6 1.0
 x427_v6_t2 teammax_t2 1.0
 x427_v6_t2 teammin_t2 -1.0
 x427_v6_t2 slots_t2 -1.0
 x427_v6_t2 window_x427 1.0
 x427_v6_t2 bottleneck_x427 0.43477849443447714
 x428_v6_t2 obj 0.01588109289847695
 x428_v6_t2 one_v6 1.0
 x428_v6_t2 teammax_t2 1.0
 x428_v6_t2 teammin_t2 -1.0
 x428_v6_t2 slots_t2 -1.0
 x428_v6_t2 window_x428 1.0
 x428_v6_t2 bottleneck_x428 0.43477849443447714
 x429_v6_t2 obj 0.01588109289847695
 x429_v6_t2 one_v6 1.0
 x429_v6_t2 teammax_t2 1.0
 x429_v6_t2 teammin_t2 -1.0
 x429_v6_t2 slots_t2 -1.0
 x429_v6_t2 window_x429 1.0
 x429_v6_t2 bottleneck_x429 0.43477849443447714
 x430_v7_t2 obj 0.02468404870420754
 x430_v7_t2 one_v7 1.0
 x430_v7_t2 teammax_t2 1.0
 x430_v7_t2 teammin_t2 -1.0
 x430_v7_t2 slots_t2 -1.0
 x430_v7_t2 window_x430 1.0
 x430_v7_t2 bottleneck_x430 0.4516757362199271
 x431_v7_t2 obj 0.02468404870420754
 x431_v7_t2 one_v7 1.0
 x431_v7_t2 teammax_t2 1.0
 x431_v7_t2 teammin_t2 -1.0
 x431_v7_t2 slots_t2 -1.0
 x431_v7_t2 window_x431 1.0
 x431_v7_t2 bottleneck_x431 0.4516757362199271
 x432_v7_t2 obj 0.02468404870420754
 x432_v7_t2 one_v7 1.0
 x432_v7_t2 teammax_t2 1.0
 x432_v7_t2 teammin_t2 -1.0
 x432_v7_t2 slots_t2 -1.0
 x432_v7_t2 window_x432 1.0
 x432_v7_t2 bottleneck_x432 0.4516757362199271
 x433_v7_t2 obj 0.02468404870420754
 x433_v7_t2 one_v7 1.0
 x433_v7_t2 teammax_t2 1.0
 x433_v7_t2 teammin_t2 -1.0
 x433_v7_t2 slots_t2 -1.0
 x433_v7_t2 window_x433 1.0
 x433_v7_t2 bottleneck_x433 0.4516757362199271
 x434_v7_t2 obj 0.02468404870420754
 x434_v7_t2 one_v7 1.0
 x434_v7_t2 teammax_t2 1.0
 x434_v7_t2 teammin_t2 -1.0
 x434_v7_t2 slots_t2 -1.0
 x434_v7_t2 window_x434 1.0
 x434_v7_t2 bottleneck_x434 0.4516757362199271
 x435_v0_t3 obj 0.039255298641842754
 x435_v0_t3 one_v0 1.0
 x435_v0_t3 teammax_t3 1.0
 x435_v0_t3 teammin_t3 -1.0
 x435_v0_t3 slots_t3 -1.0
 x435_v0_t3 window_x435 1.0
 x435_v0_t3 bottleneck_x435 0.8089359171511871
 x436_v0_t3 obj 0.03947405886725856
 x436_v0_t3 one_v0 1.0
 x436_v0_t3 teammax_t3 1.0
 x436_v0_t3 teammin_t3 -1.0
 x436_v0_t3 slots_t3 -1.0
 x436_v0_t3 window_x436 1.0
 x436_v0_t3 bottleneck_x436 0.8326763206928345
 x437_v0_t3 obj 0.014821757700688368
 x437_v0_t3 one_v0 1.0
 x437_v0_t3 teammax_t3 1.0
 x437_v0_t3 teammin_t3 -1.0
 x437_v0_t3 slots_t3 -1.0
 x437_v0_t3 window_x437 1.0
 x437_v0_t3 bottleneck_x437 0.7153285133728561
 x438_v0_t3 obj 0.039255298641842754
 x438_v0_t3 one_v0 1.0
 x438_v0_t3 teammax_t3 1.0
 x438_v0_t3 teammin_t3 -1.0
 x438_v0_t3 slots_t3 -1.0
 x438_v0_t3 window_x438 1.0
 x438_v0_t3 bottleneck_x438 0.8089359171511871
 x439_v0_t3 obj 0.039255298641842754
 x439_v0_t3 one_v0 1.0
 x439_v0_t3 teammax_t3 1.0
 x439_v0_t3 teammin_t3 -1.0
 x439_v0_t3 slots_t3 -1.0
 x439_v0_t3 window_x439 1.0
 x439_v0_t3 bottleneck_x439 0.8089359171511871
 x440_v1_t3 obj 0.09191506080972417
 x440_v1_t3 one_v1 1.0
 x440_v1_t3 teammax_t3 1.0
 x440_v1_t3 teammin_t3 -1.0
 x440_v1_t3 slots_t3 -1.0
 x440_v1_t3 window_x440 1.0
 x440_v1_t3 bottleneck_x440 0.8413568946996363
 x441_v1_t3 obj 0.09191506080972417
 x441_v1_t3 one_v1 1.0
 x441_v1_t3 teammax_t3 1.0
 x441_v1_t3 teammin_t3 -1.0
 x441_v1_t3 slots_t3 -1.0
 x441_v1_t3 window_x441 1.0
 x441_v1_t3 bottleneck_x441 0.8413568946996363
 x442_v1_t3 obj 0.09191506080972417
 x442_v1_t3 one_v1 1.0
 x442_v1_t3 teammax_t3 1.0
 x442_v1_t3 teammin_t3 -1.0
 x442_v1_t3 slots_t3 -1.0
 x442_v1_t3 window_x442 1.0
 x442_v1_t3 bottleneck_x442 0.8413568946996363
 x443_v1_t3 obj 0.09191506080972417
 x443_v1_t3 one_v1 1.0
 x443_v1_t3 teammax_t3 1.0
 x443_v1_t3 teammin_t3 -1.0
 x443_v1_t3 slots_t3 -1.0
 x443_v1_t3 window_x443 1.0
 x443_v1_t3 bottleneck_x443 0.8413568946996363
 x444_v1_t3 obj 0.09191506080972417
 x444_v1_t3 one_v1 1.0
 x444_v1_t3 teammax_t3 1.0
 x444_v1_t3 teammin_t3 -1.0
 x444_v1_t3 slots_t3 -1.0
 x444_v1_t3 window_x444 1.0
 x444_v1_t3 bottleneck_x444 0.8413568946996363
 x445_v2_t3 obj 0.02157634893370943
 x445_v2_t3 one_v2 1.0
 x445_v2_t3 teammax_t3 1.0
 x445_v2_t3 teammin_t3 -1.0
 x445_v2_t3 slots_t3 -1.0
 x445_v2_t3 window_x445 1.0
 x445_v2_t3 bottleneck_x445 0.5173568144580142
 x446_v2_t3 obj 0.02157634893370943
 x446_v2_t3 one_v2 1.0
 x446_v2_t3 teammax_t3 1.0
 x446_v2_t3 teammin_t3 -1.0
 x446_v2_t3 slots_t3 -1.0
 x446_v2_t3 window_x446 1.0
 x446_v2_t3 bottleneck_x446 0.5173568144580142
 x447_v2_t3 obj 0.02157634893370943
 x447_v2_t3 one_v2 1.0
 x447_v2_t3 teammax_t3 1.0
 x447_v2_t3 teammin_t3 -1.0
 x447_v2_t3 slots_t3 -1.0
 x447_v2_t3 window_x447 1.0
 x447_v2_t3 bottleneck_x447 0.5173568144580142
 x448_v2_t3 obj 0.02157634893370943
 x448_v2_t3 one_v2 1.0
 x448_v2_t3 teammax_t3 1.0
 x448_v2_t3 teammin_t3 -1.0
 x448_v2_t3 slots_t3 -1.0
 x448_v2_t3 window_x448 1.0
 x448_v2_t3 bottleneck_x448 0.5173568144580142
 x449_v2_t3 obj 0.02157634893370943
 x449_v2_t3 one_v2 1.0
 x449_v2_t3 teammax_t3 1.0
 x449_v2_t3 teammin_t3 -1.0
 x449_v2_t3 slots_t3 -1.0
 x449_v2_t3 window_x449 1.0
 x449_v2_t3 bottleneck_x449 0.5173568144580142
 x450_v3_t3 obj 0.06642965342440638
 x450_v3_t3 one_v3 1.0
 x450_v3_t3 teammax_t3 1.0
 x450_v3_t3 teammin_t3 -1.0
 x450_v3_t3 slots_t3 -1.0
 x450_v3_t3 window_x450 1.0
 x450_v3_t3 bottleneck_x450 0.6541001036074444
 x451_v3_t3 obj 0.06642965342440638
 x451_v3_t3 one_v3 1.0
 x451_v3_t3 teammax_t3 1.0
 x451_v3_t3 teammin_t3 -1.0
 x451_v3_t3 slots_t3 -1.0
 x451_v3_t3 window_x451 1.0
 x451_v3_t3 bottleneck_x451 0.6541001036074444
 x452_v3_t3 obj 0.06642965342440638
 x452_v3_t3 one_v3 1.0
 x452_v3_t3 teammax_t3 1.0
 x452_v3_t3 teammin_t3 -1.0
 x452_v3_t3 slots_t3 -1.0
 x452_v3_t3 window_x452 1.0
 x452_v3_t3 bottleneck_x452 0.6541001036074444
 x453_v3_t3 obj 0.06642965342440638
 x453_v3_t3 one_v3 1.0
 x453_v3_t3 teammax_t3 1.0
 x453_v3_t3 teammin_t3 -1.0
 x453_v3_t3 slots_t3 -1.0
 x453_v3_t3 window_x453 1.0
 x453_v3_t3 bottleneck_x453 0.6541001036074444
 x454_v3_t3 obj 0.06642965342440638
 x454_v3_t3 one_v3 1.0
 x454_v3_t3 teammax_t3 1.0
 x454_v3_t3 teammin_t3 -1.0
 x454_v3_t3 slots_t3 -1.0
 x454_v3_t3 window_x454 1.0
 x454_v3_t3 bottleneck_x454 0.6541001036074444
 x455_v4_t3 obj 0.021251344125605642
 x455_v4_t3 one_v4 1.0
 x455_v4_t3 teammax_t3 1.0
 x455_v4_t3 teammin_t3 -1.0
 x455_v4_t3 slots_t3 -1.0
 x455_v4_t3 window_x455 1.0
 x455_v4_t3 bottleneck_x455 0.4865446718060313
 x456_v4_t3 obj 0.021251344125605642
 x456_v4_t3 one_v4 1.0
 x456_v4_t3 teammax_t3 1.0
 x456_v4_t3 teammin_t3 -1.0
 x456_v4_t3 slots_t3 -1.0
 x456_v4_t3 window_x456 1.0
 x456_v4_t3 bottleneck_x456 0.4865446718060313
 x457_v4_t3 obj 0.021251344125605642
 x457_v4_t3 one_v4 1.0
 x457_v4_t3 teammax_t3 1.0
 x457_v4_t3 teammin_t3 -1.0
 x457_v4_t3 slots_t3 -1.0
 x457_v4_t3 window_x457 1.0
 x457_v4_t3 bottleneck_x457 0.4865446718060313
 x458_v4_t3 obj 0.021251344125605642
 x458_v4_t3 one_v4 1.0
 x458_v4_t3 teammax_t3 1.0
 x458_v4_t3 teammin_t3 -1.0
 x458_v4_t3 slots_t3 -1.0
 x458_v4_t3 window_x458 1.0
 x458_v4_t3 bottleneck_x458 0.4865446718060313
 x459_v4_t3 obj 0.021251344125605642
 x459_v4_t3 one_v4 1.0
 x459_v4_t3 teammax_t3 1.0
 x459_v4_t3 teammin_t3 -1.0
 x459_v4_t3 slots_t3 -1.0
 x459_v4_t3 window_x459 1.0
 x459_v4_t3 bottleneck_x459 0.4865446718060313
 x460_v5_t3 obj 0.05368540705313861
 x460_v5_t3 one_v5 1.0
 x460_v5_t3 teammax_t3 1.0
 x460_v5_t3 teammin_t3 -1.0
 x460_v5_t3 slots_t3 -1.0
 x460_v5_t3 window_x460 1.0
 x460_v5_t3 bottleneck_x460 0.6359146687969752
 x461_v5_t3 obj 0.05368540705313861
 x461_v5_t3 one_v5 1.0
 x461_v5_t3 teammax_t3 1.0
 x461_v5_t3 teammin_t3 -1.0
 x461_v5_t3 slots_t3 -1.0
 x461_v5_t3 window_x461 1.0
 x461_v5_t3 bottleneck_x461 0.6359146687969752
 x462_v5_t3 obj 0.05368540705313861
 x462_v5_t3 one_v5 1.0
 x462_v5_t3 teammax_t3 1.0
 x462_v5_t3 teammin_t3 -1.0
 x462_v5_t3 slots_t3 -1.0
 x462_v5_t3 window_x462 1.0
 x462_v5_t3 bottleneck_x462 0.6359146687969752
 x463_v5_t3 obj 0.05368540705313861
 x463_v5_t3 one_v5 1.0
 x463_v5_t3 teammax_t3 1.0
 x463_v5_t3 teammin_t3 -1.0
 x463_v5_t3 slots_t3 -1.0
 x463_v5_t3 window_x463 1.0
 x463_v5_t3 bottleneck_x463 0.6359146687969752
 x464_v5_t3 obj 0.05368540705313861
 x464_v5_t3 one_v5 1.0
 x464_v5_t3 teammax_t3 1.0
 x464_v5_t3 teammin_t3 -1.0
 x464_v5_t3 slots_t3 -1.0
 x464_v5_t3 window_x464 1.0
 x464_v5_t3 bottleneck_x464 0.6359146687969752
 x465_v6_t3 obj 0.017882969644960268
 x465_v6_t3 one_v6 1.0
 x465_v6_t3 teammax_t3 1.0
 x465_v6_t3 teammin_t3 -1.0
 x465_v6_t3 slots_t3 -1.0
 x465_v6_t3 window_x465 1.0
 x465_v6_t3 bottleneck_x465 0.5021054017618194
 x466_v6_t3 obj 0.017882969644960268
 x466_v6_t3 one_v6 1.0
 x466_v6_t3 teammax_t3 1.0
 x466_v6_t3 teammin_t3 -1.0
 x466_v6_t3 slots_t3 -1.0
 x466_v6_t3 window_x466 1.0
 x466_v6_t3 bottleneck_x466 0.5021054017618194
 x467_v6_t3 obj 0.017882969644960268
 x467_v6_t3 one_v6 1.0
 x467_v6_t3 teammax_t3 1.0
 x467_v6_t3 teammin_t3 -1.0
 x467_v6_t3 slots_t3 -1.0
 x467_v6_t3 window_x467 1.0
 x467_v6_t3 bottleneck_x467 0.5021054017618194
 x468_v6_t3 obj 0.017882969644960268
 x468_v6_t3 one_v6 1.0
 x468_v6_t3 teammax_t3 1.0
 x468_v6_t3 teammin_t3 -1.0
 x468_v6_t3 slots_t3 -1.0
 x468_v6_t3 window_x468 1.0
 x468_v6_t3 bottleneck_x468 0.5021054017618194
 x469_v6_t3 obj 0.017882969644960268
 x469_v6_t3 one_v6 1.0
 x469_v6_t3 teammax_t3 1.0
 x469_v6_t3 teammin_t3 -1.0
 x469_v6_t3 slots_t3 -1.0
 x469_v6_t3 window_x469 1.0
 x469_v6_t3 bottleneck_x469 0.5021054017618194
 x470_v7_t3 obj 0.029758043490946653
 x470_v7_t3 one_v7 1.0
 x470_v7_t3 teammax_t3 1.0
 x470_v7_t3 teammin_t3 -1.0
 x470_v7_t3 slots_t3 -1.0
 x470_v7_t3 window_x470 1.0
 x470_v7_t3 bottleneck_x470 0.5187788077180546
 x471_v7_t3 obj 0.029758043490946653
 x471_v7_t3 one_v7 1.0
 x471_v7_t3 teammax_t3 1.0
 x471_v7_t3 teammin_t3 -1.0
 x471_v7_t3 slots_t3 -1.0
 x471_v7_t3 window_x471 1.0
 x471_v7_t3 bottleneck_x471 0.5187788077180546
 x472_v7_t3 obj 0.029758043490946653
 x472_v7_t3 one_v7 1.0
 x472_v7_t3 teammax_t3 1.0
 x472_v7_t3 teammin_t3 -1.0
 x472_v7_t3 slots_t3 -1.0
 x472_v7_t3 window_x472 1.0
 x472_v7_t3 bottleneck_x472 0.5187788077180546
 x473_v7_t3 obj 0.029758043490946653
 x473_v7_t3 one_v7 1.0
 x473_v7_t3 teammax_t3 1.0
 x473_v7_t3 teammin_t3 -1.0
 x473_v7_t3 slots_t3 -1.0
 x473_v7_t3 window_x473 1.0
 x473_v7_t3 bottleneck_x473 0.5187788077180546
 x474_v7_t3 obj 0.029758043490946653
 x474_v7_t3 one_v7 1.0
 x474_v7_t3 teammax_t3 1.0
 x474_v7_t3 teammin_t3 -1.0
 x474_v7_t3 slots_t3 -1.0
 x474_v7_t3 window_x474 1.0
 x474_v7_t3 bottleneck_x474 0.5187788077180546
 y0 obj -2.5
 y0 teammax_t0 -8.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -3.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.5
 y2 teammax_t2 -3.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.5
 y3 teammax_t3 -4.0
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
 z_t0_7 obj -0.14285714285714285
 z_t0_7 slots_t0 1.0
 z_t0_8 obj -0.125
 z_t0_8 slots_t0 1.0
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
 MARKER 'MARKER' 'INTEND'
 z_t2_1 obj -1.0
 z_t2_1 slots_t2 1.0
 z_t2_2 obj -0.5
 z_t2_2 slots_t2 1.0
 z_t2_3 obj -0.3333333333333333
 z_t2_3 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t3_0 window_x460 -1.0
 tot_t3_0 window_x461 -1.0
 tot_t3_0 window_x462 -1.0
 tot_t3_0 window_x463 -1.0
 tot_t3_0 window_x464 -1.0
 tot_t3_0 window_x465 -1.0
 tot_t3_0 window_x466 -1.0
 tot_t3_0 window_x467 -1.0
 tot_t3_0 window_x468 -1.0
 tot_t3_0 window_x469 -1.0
 tot_t3_0 window_x470 -1.0
 tot_t3_0 window_x471 -1.0
 tot_t3_0 window_x472 -1.0
 tot_t3_0 window_x473 -1.0
 tot_t3_0 window_x474 -1.0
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
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v1_t0
 BV bnd x15_v1_t0
 BV bnd x16_v1_t0
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v2_t0
 BV bnd x27_v2_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v4_t0
 BV bnd x41_v4_t0
 BV bnd x42_v4_t0
 BV bnd x43_v4_t0
 BV bnd x44_v4_t0
 BV bnd x45_v4_t0
 BV bnd x46_v4_t0
 BV bnd x47_v4_t0
 BV bnd x48_v4_t0
 BV bnd x49_v4_t0
 BV bnd x50_v4_t0
 BV bnd x51_v5_t0
 BV bnd x52_v5_t0
 BV bnd x53_v5_t0
 BV bnd x54_v5_t0
 BV bnd x55_v5_t0
 BV bnd x56_v5_t0
 BV bnd x57_v5_t0
 BV bnd x58_v5_t0
 BV bnd x59_v5_t0
 BV bnd x60_v6_t0
 BV bnd x61_v6_t0
 BV bnd x62_v6_t0
 BV bnd x63_v6_t0
 BV bnd x64_v6_t0
 BV bnd x65_v6_t0
 BV bnd x66_v6_t0
 BV bnd x67_v6_t0
 BV bnd x68_v6_t0
 BV bnd x69_v6_t0
 BV bnd x70_v6_t0
 BV bnd x71_v6_t0
 BV bnd x72_v7_t0
 BV bnd x73_v7_t0
 BV bnd x74_v7_t0
 BV bnd x75_v7_t0
 BV bnd x76_v7_t0
 BV bnd x77_v7_t0
 BV bnd x78_v7_t0
 BV bnd x79_v7_t0
 BV bnd x80_v7_t0
 BV bnd x81_v7_t0
 BV bnd x82_v7_t0
 BV bnd x83_v0_t1
 BV bnd x84_v0_t1
 BV bnd x85_v0_t1
 BV bnd x86_v0_t1
 BV bnd x87_v0_t1
 BV bnd x88_v0_t1
 BV bnd x89_v0_t1
 BV bnd x90_v0_t1
 BV bnd x91_v0_t1
 BV bnd x92_v0_t1
 BV bnd x93_v1_t1
 BV bnd x94_v1_t1
 BV bnd x95_v1_t1
 BV bnd x96_v1_t1
 BV bnd x97_v1_t1
 BV bnd x98_v1_t1
 BV bnd x99_v1_t1
 BV bnd x100_v1_t1
 BV bnd x101_v2_t1
 BV bnd x102_v2_t1
 BV bnd x103_v2_t1
 BV bnd x104_v2_t1
 BV bnd x105_v2_t1
 BV bnd x106_v2_t1
 BV bnd x107_v2_t1
 BV bnd x108_v2_t1
 BV bnd x109_v2_t1
 BV bnd x110_v2_t1
 BV bnd x111_v3_t1
 BV bnd x112_v3_t1
 BV bnd x113_v3_t1
 BV bnd x114_v3_t1
 BV bnd x115_v3_t1
 BV bnd x116_v3_t1
 BV bnd x117_v3_t1
 BV bnd x118_v3_t1
 BV bnd x119_v3_t1
 BV bnd x120_v3_t1
 BV bnd x121_v4_t1
 BV bnd x122_v4_t1
 BV bnd x123_v4_t1
 BV bnd x124_v4_t1
 BV bnd x125_v4_t1
 BV bnd x126_v4_t1
 BV bnd x127_v4_t1
 BV bnd x128_v4_t1
 BV bnd x129_v4_t1
 BV bnd x130_v4_t1
 BV bnd x131_v4_t1
 BV bnd x132_v5_t1
 BV bnd x133_v5_t1
 BV bnd x134_v5_t1
 BV bnd x135_v5_t1
 BV bnd x136_v5_t1
 BV bnd x137_v5_t1
 BV bnd x138_v5_t1
 BV bnd x139_v5_t1
 BV bnd x140_v5_t1
 BV bnd x141_v5_t1
 BV bnd x142_v5_t1
 BV bnd x143_v6_t1
 BV bnd x144_v6_t1
 BV bnd x145_v6_t1
 BV bnd x146_v6_t1
 BV bnd x147_v6_t1
 BV bnd x148_v6_t1
 BV bnd x149_v6_t1
 BV bnd x150_v6_t1
 BV bnd x151_v6_t1
 BV bnd x152_v6_t1
 BV bnd x153_v7_t1
 BV bnd x154_v7_t1
 BV bnd x155_v7_t1
 BV bnd x156_v7_t1
 BV bnd x157_v7_t1
 BV bnd x158_v7_t1
 BV bnd x159_v7_t1
 BV bnd x160_v7_t1
 BV bnd x161_v7_t1
 BV bnd x162_v0_t2
 BV bnd x163_v0_t2
 BV bnd x164_v0_t2
 BV bnd x165_v0_t2
 BV bnd x166_v0_t2
 BV bnd x167_v0_t2
 BV bnd x168_v0_t2
 BV bnd x169_v0_t2
 BV bnd x170_v0_t2
 BV bnd x171_v1_t2
 BV bnd x172_v1_t2
 BV bnd x173_v1_t2
 BV bnd x174_v1_t2
 BV bnd x175_v1_t2
 BV bnd x176_v1_t2
 BV bnd x177_v1_t2
 BV bnd x178_v1_t2
 BV bnd x179_v2_t2
 BV bnd x180_v2_t2
 BV bnd x181_v2_t2
 BV bnd x182_v2_t2
 BV bnd x183_v2_t2
 BV bnd x184_v2_t2
 BV bnd x185_v2_t2
 BV bnd x186_v2_t2
 BV bnd x187_v2_t2
 BV bnd x188_v3_t2
 BV bnd x189_v3_t2
 BV bnd x190_v3_t2
 BV bnd x191_v3_t2
 BV bnd x192_v3_t2
 BV bnd x193_v3_t2
 BV bnd x194_v3_t2
 BV bnd x195_v3_t2
 BV bnd x196_v3_t2
 BV bnd x197_v3_t2
 BV bnd x198_v4_t2
 BV bnd x199_v4_t2
 BV bnd x200_v4_t2
 BV bnd x201_v4_t2
 BV bnd x202_v4_t2
 BV bnd x203_v4_t2
 BV bnd x204_v4_t2
 BV bnd x205_v4_t2
 BV bnd x206_v4_t2
 BV bnd x207_v4_t2
 BV bnd x208_v5_t2
 BV bnd x209_v5_t2
 BV bnd x210_v5_t2
 BV bnd x211_v5_t2
 BV bnd x212_v5_t2
 BV bnd x213_v5_t2
 BV bnd x214_v5_t2
 BV bnd x215_v5_t2
 BV bnd x216_v5_t2
 BV bnd x217_v5_t2
 BV bnd x218_v5_t2
 BV bnd x219_v6_t2
 BV bnd x220_v6_t2
 BV bnd x221_v6_t2
 BV bnd x222_v6_t2
 BV bnd x223_v6_t2
 BV bnd x224_v6_t2
 BV bnd x225_v6_t2
 BV bnd x226_v6_t2
 BV bnd x227_v7_t2
 BV bnd x228_v7_t2
 BV bnd x229_v7_t2
 BV bnd x230_v7_t2
 BV bnd x231_v7_t2
 BV bnd x232_v7_t2
 BV bnd x233_v7_t2
 BV bnd x234_v7_t2
 BV bnd x235_v7_t2
 BV bnd x236_v0_t3
 BV bnd x237_v0_t3
 BV bnd x238_v0_t3
 BV bnd x239_v0_t3
 BV bnd x240_v0_t3
 BV bnd x241_v0_t3
 BV bnd x242_v0_t3
 BV bnd x243_v0_t3
 BV bnd x244_v0_t3
 BV bnd x245_v0_t3
 BV bnd x246_v1_t3
 BV bnd x247_v1_t3
 BV bnd x248_v1_t3
 BV bnd x249_v1_t3
 BV bnd x250_v1_t3
 BV bnd x251_v1_t3
 BV bnd x252_v1_t3
 BV bnd x253_v1_t3
 BV bnd x254_v2_t3
 BV bnd x255_v2_t3
 BV bnd x256_v2_t3
 BV bnd x257_v2_t3
 BV bnd x258_v2_t3
 BV bnd x259_v2_t3
 BV bnd x260_v2_t3
 BV bnd x261_v2_t3
 BV bnd x262_v2_t3
 BV bnd x263_v2_t3
 BV bnd x264_v3_t3
 BV bnd x265_v3_t3
 BV bnd x266_v3_t3
 BV bnd x267_v3_t3
 BV bnd x268_v3_t3
 BV bnd x269_v3_t3
 BV bnd x270_v3_t3
 BV bnd x271_v3_t3
 BV bnd x272_v3_t3
 BV bnd x273_v3_t3
 BV bnd x274_v4_t3
 BV bnd x275_v4_t3
 BV bnd x276_v4_t3
 BV bnd x277_v4_t3
 BV bnd x278_v4_t3
 BV bnd x279_v4_t3
 BV bnd x280_v4_t3
 BV bnd x281_v4_t3
 BV bnd x282_v4_t3
 BV bnd x283_v4_t3
 BV bnd x284_v4_t3
 BV bnd x285_v4_t3
 BV bnd x286_v5_t3
 BV bnd x287_v5_t3
 BV bnd x288_v5_t3
 BV bnd x289_v5_t3
 BV bnd x290_v5_t3
 BV bnd x291_v5_t3
 BV bnd x292_v5_t3
 BV bnd x293_v5_t3
 BV bnd x294_v5_t3
 BV bnd x295_v5_t3
 BV bnd x296_v6_t3
 BV bnd x297_v6_t3
 BV bnd x298_v6_t3
 BV bnd x299_v6_t3
 BV bnd x300_v6_t3
 BV bnd x301_v6_t3
 BV bnd x302_v6_t3
 BV bnd x303_v6_t3
 BV bnd x304_v6_t3
 BV bnd x305_v6_t3
 BV bnd x306_v7_t3
 BV bnd x307_v7_t3
 BV bnd x308_v7_t3
 BV bnd x309_v7_t3
 BV bnd x310_v7_t3
 BV bnd x311_v7_t3
 BV bnd x312_v7_t3
 BV bnd x313_v7_t3
 BV bnd x314_v7_t3
 BV bnd x315_v0_t0
 BV bnd x316_v0_t0
 BV bnd x317_v0_t0
 BV bnd x318_v0_t0
 BV bnd x319_v0_t0
 BV bnd x320_v1_t0
 BV bnd x321_v1_t0
 BV bnd x322_v1_t0
 BV bnd x323_v1_t0
 BV bnd x324_v1_t0
 BV bnd x325_v2_t0
 BV bnd x326_v2_t0
 BV bnd x327_v2_t0
 BV bnd x328_v2_t0
 BV bnd x329_v2_t0
 BV bnd x330_v3_t0
 BV bnd x331_v3_t0
 BV bnd x332_v3_t0
 BV bnd x333_v3_t0
 BV bnd x334_v3_t0
 BV bnd x335_v4_t0
 BV bnd x336_v4_t0
 BV bnd x337_v4_t0
 BV bnd x338_v4_t0
 BV bnd x339_v4_t0
 BV bnd x340_v5_t0
 BV bnd x341_v5_t0
 BV bnd x342_v5_t0
 BV bnd x343_v5_t0
 BV bnd x344_v5_t0
 BV bnd x345_v6_t0
 BV bnd x346_v6_t0
 BV bnd x347_v6_t0
 BV bnd x348_v6_t0
 BV bnd x349_v6_t0
 BV bnd x350_v7_t0
 BV bnd x351_v7_t0
 BV bnd x352_v7_t0
 BV bnd x353_v7_t0
 BV bnd x354_v7_t0
 BV bnd x355_v0_t1
 BV bnd x356_v0_t1
 BV bnd x357_v0_t1
 BV bnd x358_v0_t1
 BV bnd x359_v0_t1
 BV bnd x360_v1_t1
 BV bnd x361_v1_t1
 BV bnd x362_v1_t1
 BV bnd x363_v1_t1
 BV bnd x364_v1_t1
 BV bnd x365_v2_t1
 BV bnd x366_v2_t1
 BV bnd x367_v2_t1
 BV bnd x368_v2_t1
 BV bnd x369_v2_t1
 BV bnd x370_v3_t1
 BV bnd x371_v3_t1
 BV bnd x372_v3_t1
 BV bnd x373_v3_t1
 BV bnd x374_v3_t1
 BV bnd x375_v4_t1
 BV bnd x376_v4_t1
 BV bnd x377_v4_t1
 BV bnd x378_v4_t1
 BV bnd x379_v4_t1
 BV bnd x380_v5_t1
 BV bnd x381_v5_t1
 BV bnd x382_v5_t1
 BV bnd x383_v5_t1
 BV bnd x384_v5_t1
 BV bnd x385_v6_t1
 BV bnd x386_v6_t1
 BV bnd x387_v6_t1
 BV bnd x388_v6_t1
 BV bnd x389_v6_t1
 BV bnd x390_v7_t1
 BV bnd x391_v7_t1
 BV bnd x392_v7_t1
 BV bnd x393_v7_t1
 BV bnd x394_v7_t1
 BV bnd x395_v0_t2
 BV bnd x396_v0_t2
 BV bnd x397_v0_t2
 BV bnd x398_v0_t2
 BV bnd x399_v0_t2
 BV bnd x400_v1_t2
 BV bnd x401_v1_t2
 BV bnd x402_v1_t2
 BV bnd x403_v1_t2
 BV bnd x404_v1_t2
 BV bnd x405_v2_t2
 BV bnd x406_v2_t2
 BV bnd x407_v2_t2
 BV bnd x408_v2_t2
 BV bnd x409_v2_t2
 BV bnd x410_v3_t2
 BV bnd x411_v3_t2
 BV bnd x412_v3_t2
 BV bnd x413_v3_t2
 BV bnd x414_v3_t2
 BV bnd x415_v4_t2
 BV bnd x416_v4_t2
 BV bnd x417_v4_t2
 BV bnd x418_v4_t2
 BV bnd x419_v4_t2
 BV bnd x420_v5_t2
 BV bnd x421_v5_t2
 BV bnd x422_v5_t2
 BV bnd x423_v5_t2
 BV bnd x424_v5_t2
 BV bnd x425_v6_t2
 BV bnd x426_v6_t2
 BV bnd x427_v6_t2
 BV bnd x428_v6_t2
 BV bnd x429_v6_t2
 BV bnd x430_v7_t2
 BV bnd x431_v7_t2
 BV bnd x432_v7_t2
 BV bnd x433_v7_t2
 BV bnd x434_v7_t2
 BV bnd x435_v0_t3
 BV bnd x436_v0_t3
 BV bnd x437_v0_t3
 BV bnd x438_v0_t3
 BV bnd x439_v0_t3
 BV bnd x440_v1_t3
 BV bnd x441_v1_t3
 BV bnd x442_v1_t3
 BV bnd x443_v1_t3
 BV bnd x444_v1_t3
 BV bnd x445_v2_t3
 BV bnd x446_v2_t3
 BV bnd x447_v2_t3
 BV bnd x448_v2_t3
 BV bnd x449_v2_t3
 BV bnd x450_v3_t3
 BV bnd x451_v3_t3
 BV bnd x452_v3_t3
 BV bnd x453_v3_t3
 BV bnd x454_v3_t3
 BV bnd x455_v4_t3
 BV bnd x456_v4_t3
 BV bnd x457_v4_t3
 BV bnd x458_v4_t3
 BV bnd x459_v4_t3
 BV bnd x460_v5_t3
 BV bnd x461_v5_t3
 BV bnd x462_v5_t3
 BV bnd x463_v5_t3
 BV bnd x464_v5_t3
 BV bnd x465_v6_t3
 BV bnd x466_v6_t3
 BV bnd x467_v6_t3
 BV bnd x468_v6_t3
 BV bnd x469_v6_t3
 BV bnd x470_v7_t3
 BV bnd x471_v7_t3
 BV bnd x472_v7_t3
 BV bnd x473_v7_t3
 BV bnd x474_v7_t3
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
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 BV bnd tot_t3_0
ENDATA
