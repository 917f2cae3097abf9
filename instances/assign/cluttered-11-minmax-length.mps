NAME cluttered-11-minmax-length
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
 x0_v0_t0 bottleneck_x0 0.9649254777738072
 x1_v0_t0 obj 0.1291040454330485
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.8074437927545383
 x2_v0_t0 obj 0.09591773611382234
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.978962648748677
 x3_v0_t0 obj 0.09589334131900087
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.966499566355029
 x4_v0_t0 obj 0.09596055684511054
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.9626824387855557
 x5_v0_t0 obj 0.09696294064100423
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.9793289528206297
 x6_v0_t0 obj 0.09783126360225727
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.9959703288874796
 x7_v0_t0 obj 0.1190117757753963
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.8567717355767355
 x8_v1_t0 obj 0.1844931730214076
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.4917828845832482
 x9_v1_t0 obj 0.15707608809800427
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.4604085784161665
 x10_v1_t0 obj 0.19371021426779653
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5010036516413928
 x11_v1_t0 obj 0.18916205996686053
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.4984293882020713
 x12_v1_t0 obj 0.20319489351412104
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.5082254293717178
 x13_v1_t0 obj 0.2225598833175347
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.5392547107014328
 x14_v2_t0 obj 0.12032659281548663
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.7249450581398307
 x15_v2_t0 obj 0.20430644611383747
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.6415302565767067
 x16_v2_t0 obj 0.1182643149909112
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.7445021315475965
 x17_v2_t0 obj 0.13182819283853528
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.7038692877984851
 x18_v2_t0 obj 0.15322799082473146
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.7007491995303383
 x19_v2_t0 obj 0.22025288835205098
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.6502290955965851
 x20_v2_t0 obj 0.1666419107893334
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.6889483176429435
 x21_v2_t0 obj 0.1196791690709575
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.8516215235162029
 x22_v2_t0 obj 0.11710223671692087
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.7978467315387312
 x23_v2_t0 obj 0.1173541632515319
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.768205367320131
 x24_v3_t0 obj 0.1445219224695768
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.7404081477471058
 x25_v3_t0 obj 0.21349872001833764
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.611061733383783
 x26_v3_t0 obj 0.15887787139765458
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.7244491220710354
 x27_v3_t0 obj 0.28063382288414807
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.7185240227934059
 x28_v3_t0 obj 0.27879546880252437
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.6196910796401894
 x29_v3_t0 obj 0.19833082844945718
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.6293320763582978
 x30_v3_t0 obj 0.16801010109627368
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.6679747624322911
 x31_v3_t0 obj 0.14558725185175544
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.7981504156650351
 x32_v3_t0 obj 0.14199233639581846
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.7735161462085004
 x33_v3_t0 obj 0.14177073027096002
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.7575217671689791
 x34_v4_t0 obj 0.21572347901496733
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.633748326815502
 x35_v4_t0 obj 0.23485210543240226
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.623924668688077
 x36_v4_t0 obj 0.2100077828202526
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.6328129293975546
 x37_v4_t0 obj 0.21361196578442226
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.6337858287480482
 x38_v4_t0 obj 0.21534284092682238
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.6336514479225045
 x39_v4_t0 obj 0.21612295001942783
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.6338128729747642
 x40_v4_t0 obj 0.18518336183621456
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x40_v4_t0 bottleneck_x40 0.6375486224013746
 x41_v4_t0 obj 0.855470572630697
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x41_v4_t0 bottleneck_x41 0.6532063750502667
 x42_v5_t0 obj 0.17760537190367076
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x42_v5_t0 bottleneck_x42 0.5885625340728752
 x43_v5_t0 obj 0.18814400001899698
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x43_v5_t0 bottleneck_x43 0.5652111727252421
 x44_v5_t0 obj 0.21293139265298613
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x44_v5_t0 bottleneck_x44 0.5985972686125963
 x45_v5_t0 obj 0.20162254508282065
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x45_v5_t0 bottleneck_x45 0.5856121076523298
 x46_v6_t0 obj 0.17033616559638634
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x46_v6_t0 bottleneck_x46 0.5090418780823546
 x47_v6_t0 obj 0.18844364716300233
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x47_v6_t0 bottleneck_x47 0.4981093336964378
 x48_v6_t0 obj 0.18592713633659522
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x48_v6_t0 bottleneck_x48 0.5347573202066959
 x49_v6_t0 obj 0.17480063018547448
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x49_v6_t0 bottleneck_x49 0.521215198682357
 x50_v6_t0 obj 0.2501336166008215
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x50_v6_t0 bottleneck_x50 0.4985462287534092
 x51_v6_t0 obj 0.1794139242844203
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x51_v6_t0 bottleneck_x51 0.5177654523580599
 x52_v6_t0 obj 0.2053318532556349
 x52_v6_t0 one_v6 1.0
 x52_v6_t0 teammax_t0 1.0
 x52_v6_t0 teammin_t0 -1.0
 x52_v6_t0 slots_t0 -1.0
 x52_v6_t0 window_x52 1.0
 x52_v6_t0 bottleneck_x52 0.5373822701928406
 x53_v7_t0 obj 0.13517162591072399
 x53_v7_t0 one_v7 1.0
 x53_v7_t0 teammax_t0 1.0
 x53_v7_t0 teammin_t0 -1.0
 x53_v7_t0 slots_t0 -1.0
 x53_v7_t0 window_x53 1.0
 x53_v7_t0 bottleneck_x53 0.7160289408985779
 x54_v7_t0 obj 0.15712574263549586
 x54_v7_t0 one_v7 1.0
 x54_v7_t0 teammax_t0 1.0
 x54_v7_t0 teammin_t0 -1.0
 x54_v7_t0 slots_t0 -1.0
 x54_v7_t0 window_x54 1.0
 x54_v7_t0 bottleneck_x54 0.6862111595227189
 x55_v7_t0 obj 0.11229252239787314
 x55_v7_t0 one_v7 1.0
 x55_v7_t0 teammax_t0 1.0
 x55_v7_t0 teammin_t0 -1.0
 x55_v7_t0 slots_t0 -1.0
 x55_v7_t0 window_x55 1.0
 x55_v7_t0 bottleneck_x55 0.923584667705368
 x56_v7_t0 obj 0.11199077812466941
 x56_v7_t0 one_v7 1.0
 x56_v7_t0 teammax_t0 1.0
 x56_v7_t0 teammin_t0 -1.0
 x56_v7_t0 slots_t0 -1.0
 x56_v7_t0 window_x56 1.0
 x56_v7_t0 bottleneck_x56 0.8997536241845677
 x57_v7_t0 obj 0.11323608825877536
 x57_v7_t0 one_v7 1.0
 x57_v7_t0 teammax_t0 1.0
 x57_v7_t0 teammin_t0 -1.0
 x57_v7_t0 slots_t0 -1.0
 x57_v7_t0 window_x57 1.0
 x57_v7_t0 bottleneck_x57 0.8952210009708618
 x58_v7_t0 obj 0.13980079665359474
 x58_v7_t0 one_v7 1.0
 x58_v7_t0 teammax_t0 1.0
 x58_v7_t0 teammin_t0 -1.0
 x58_v7_t0 slots_t0 -1.0
 x58_v7_t0 window_x58 1.0
 x58_v7_t0 bottleneck_x58 0.7438923901012324
 x59_v7_t0 obj 0.13496440776245885
 x59_v7_t0 one_v7 1.0
 x59_v7_t0 teammax_t0 1.0
 x59_v7_t0 teammin_t0 -1.0
 x59_v7_t0 slots_t0 -1.0
 x59_v7_t0 window_x59 1.0
 x59_v7_t0 bottleneck_x59 0.7079792431087424
 x60_v7_t0 obj 0.13483665245599097
 x60_v7_t0 one_v7 1.0
 x60_v7_t0 teammax_t0 1.0
 x60_v7_t0 teammin_t0 -1.0
 x60_v7_t0 slots_t0 -1.0
 x60_v7_t0 window_x60 1.0
 x60_v7_t0 bottleneck_x60 0.7018899012621894
 x61_v7_t0 obj 0.13587170904371662
 x61_v7_t0 one_v7 1.0
 x61_v7_t0 teammax_t0 1.0
 x61_v7_t0 teammin_t0 -1.0
 x61_v7_t0 slots_t0 -1.0
 x61_v7_t0 window_x61 1.0
 x61_v7_t0 bottleneck_x61 0.7003906238272815
 x62_v7_t0 obj 0.1383735721931415
 x62_v7_t0 one_v7 1.0
 x62_v7_t0 teammax_t0 1.0
 x62_v7_t0 teammin_t0 -1.0
 x62_v7_t0 slots_t0 -1.0
 x62_v7_t0 window_x62 1.0
 x62_v7_t0 bottleneck_x62 0.7031137790937636
 x63_v7_t0 obj 0.1442704487993524
 x63_v7_t0 one_v7 1.0
 x63_v7_t0 teammax_t0 1.0
 x63_v7_t0 teammin_t0 -1.0
 x63_v7_t0 slots_t0 -1.0
 x63_v7_t0 window_x63 1.0
 x63_v7_t0 bottleneck_x63 0.71228142520745
 x64_v7_t0 obj 0.1764422280571657
 x64_v7_t0 one_v7 1.0
 x64_v7_t0 teammax_t0 1.0
 x64_v7_t0 teammin_t0 -1.0
 x64_v7_t0 slots_t0 -1.0
 x64_v7_t0 window_x64 1.0
 x64_v7_t0 bottleneck_x64 0.7415857653860113
 x65_v7_t0 obj 0.11403780498843594
 x65_v7_t0 one_v7 1.0
 x65_v7_t0 teammax_t0 1.0
 x65_v7_t0 teammin_t0 -1.0
 x65_v7_t0 slots_t0 -1.0
 x65_v7_t0 window_x65 1.0
 x65_v7_t0 bottleneck_x65 0.9959122833414866
 x66_v8_t0 obj 0.5984494719480505
 x66_v8_t0 one_v8 1.0
 x66_v8_t0 teammax_t0 1.0
 x66_v8_t0 teammin_t0 -1.0
 x66_v8_t0 slots_t0 -1.0
 x66_v8_t0 window_x66 1.0
 x66_v8_t0 bottleneck_x66 0.6424017332741702
 x67_v8_t0 obj 0.7256359167050624
 x67_v8_t0 one_v8 1.0
 x67_v8_t0 teammax_t0 1.0
 x67_v8_t0 teammin_t0 -1.0
 x67_v8_t0 slots_t0 -1.0
 x67_v8_t0 window_x67 1.0
 x67_v8_t0 bottleneck_x67 0.6424434238297374
 x68_v8_t0 obj 0.19685447868856493
 x68_v8_t0 one_v8 1.0
 x68_v8_t0 teammax_t0 1.0
 x68_v8_t0 teammin_t0 -1.0
 x68_v8_t0 slots_t0 -1.0
 x68_v8_t0 window_x68 1.0
 x68_v8_t0 bottleneck_x68 0.8350049409505915
 x69_v8_t0 obj 0.1970220389198231
 x69_v8_t0 one_v8 1.0
 x69_v8_t0 teammax_t0 1.0
 x69_v8_t0 teammin_t0 -1.0
 x69_v8_t0 slots_t0 -1.0
 x69_v8_t0 window_x69 1.0
 x69_v8_t0 bottleneck_x69 0.834993832807371
 x70_v8_t0 obj 0.19370518904651812
 x70_v8_t0 one_v8 1.0
 x70_v8_t0 teammax_t0 1.0
 x70_v8_t0 teammin_t0 -1.0
 x70_v8_t0 slots_t0 -1.0
 x70_v8_t0 window_x70 1.0
 x70_v8_t0 bottleneck_x70 0.835411500290948
 x71_v8_t0 obj 0.1943411053443414
 x71_v8_t0 one_v8 1.0
 x71_v8_t0 teammax_t0 1.0
 x71_v8_t0 teammin_t0 -1.0
 x71_v8_t0 slots_t0 -1.0
 x71_v8_t0 window_x71 1.0
 x71_v8_t0 bottleneck_x71 0.8354096623092109
 x72_v8_t0 obj 0.19756729180472135
 x72_v8_t0 one_v8 1.0
 x72_v8_t0 teammax_t0 1.0
 x72_v8_t0 teammin_t0 -1.0
 x72_v8_t0 slots_t0 -1.0
 x72_v8_t0 window_x72 1.0
 x72_v8_t0 bottleneck_x72 0.8349685621981631
 x73_v8_t0 obj 0.1811299247233783
 x73_v8_t0 one_v8 1.0
 x73_v8_t0 teammax_t0 1.0
 x73_v8_t0 teammin_t0 -1.0
 x73_v8_t0 slots_t0 -1.0
 x73_v8_t0 window_x73 1.0
 x73_v8_t0 bottleneck_x73 0.8351798937342336
 x74_v8_t0 obj 0.8077824144337067
 x74_v8_t0 one_v8 1.0
 x74_v8_t0 teammax_t0 1.0
 x74_v8_t0 teammin_t0 -1.0
 x74_v8_t0 slots_t0 -1.0
 x74_v8_t0 window_x74 1.0
 x74_v8_t0 bottleneck_x74 0.642964900846301
 x75_v8_t0 obj 0.7910847095694109
 x75_v8_t0 one_v8 1.0
 x75_v8_t0 teammax_t0 1.0
 x75_v8_t0 teammin_t0 -1.0
 x75_v8_t0 slots_t0 -1.0
 x75_v8_t0 window_x75 1.0
 x75_v8_t0 bottleneck_x75 0.6428746926670611
 x76_v8_t0 obj 0.8240449626797814
 x76_v8_t0 one_v8 1.0
 x76_v8_t0 teammax_t0 1.0
 x76_v8_t0 teammin_t0 -1.0
 x76_v8_t0 slots_t0 -1.0
 x76_v8_t0 window_x76 1.0
 x76_v8_t0 bottleneck_x76 0.6426937020266917
 x77_v8_t0 obj 0.8219516025739232
 x77_v8_t0 one_v8 1.0
 x77_v8_t0 teammax_t0 1.0
 x77_v8_t0 teammin_t0 -1.0
 x77_v8_t0 slots_t0 -1.0
 x77_v8_t0 window_x77 1.0
 x77_v8_t0 bottleneck_x77 0.6426942643859495
 x78_v8_t0 obj 0.20012522563281215
 x78_v8_t0 one_v8 1.0
 x78_v8_t0 teammax_t0 1.0
 x78_v8_t0 teammin_t0 -1.0
 x78_v8_t0 slots_t0 -1.0
 x78_v8_t0 window_x78 1.0
 x78_v8_t0 bottleneck_x78 0.8348564555097168
 x79_v0_t1 obj 0.08066600710003555
 x79_v0_t1 one_v0 1.0
 x79_v0_t1 teammax_t1 1.0
 x79_v0_t1 teammin_t1 -1.0
 x79_v0_t1 slots_t1 -1.0
 x79_v0_t1 window_x79 1.0
 x79_v0_t1 bottleneck_x79 0.8732753635223418
 x80_v0_t1 obj 0.08985736017486756
 x80_v0_t1 one_v0 1.0
 x80_v0_t1 teammax_t1 1.0
 x80_v0_t1 teammin_t1 -1.0
 x80_v0_t1 slots_t1 -1.0
 x80_v0_t1 window_x80 1.0
 x80_v0_t1 bottleneck_x80 0.787824581500428
 x81_v0_t1 obj 0.08092932516671628
 x81_v0_t1 one_v0 1.0
 x81_v0_t1 teammax_t1 1.0
 x81_v0_t1 teammin_t1 -1.0
 x81_v0_t1 slots_t1 -1.0
 x81_v0_t1 window_x81 1.0
 x81_v0_t1 bottleneck_x81 0.8902550559371593
 x82_v0_t1 obj 0.08081570283722532
 x82_v0_t1 one_v0 1.0
 x82_v0_t1 teammax_t1 1.0
 x82_v0_t1 teammin_t1 -1.0
 x82_v0_t1 slots_t1 -1.0
 x82_v0_t1 window_x82 1.0
 x82_v0_t1 bottleneck_x82 0.8780024390577624
 x83_v0_t1 obj 0.08069498205247509
 x83_v0_t1 one_v0 1.0
 x83_v0_t1 teammax_t1 1.0
 x83_v0_t1 teammin_t1 -1.0
 x83_v0_t1 slots_t1 -1.0
 x83_v0_t1 window_x83 1.0
 x83_v0_t1 bottleneck_x83 0.8733643458657554
 x84_v0_t1 obj 0.08082043080814912
 x84_v0_t1 one_v0 1.0
 x84_v0_t1 teammax_t1 1.0
 x84_v0_t1 teammin_t1 -1.0
 x84_v0_t1 slots_t1 -1.0
 x84_v0_t1 window_x84 1.0
 x84_v0_t1 bottleneck_x84 0.8846402855587878
 x85_v0_t1 obj 0.08080549048332596
 x85_v0_t1 one_v0 1.0
 x85_v0_t1 teammax_t1 1.0
 x85_v0_t1 teammin_t1 -1.0
 x85_v0_t1 slots_t1 -1.0
 x85_v0_t1 window_x85 1.0
 x85_v0_t1 bottleneck_x85 0.8973456280056663
 x86_v0_t1 obj 0.0809738115792623
 x86_v0_t1 one_v0 1.0
 x86_v0_t1 teammax_t1 1.0
 x86_v0_t1 teammin_t1 -1.0
 x86_v0_t1 slots_t1 -1.0
 x86_v0_t1 window_x86 1.0
 x86_v0_t1 bottleneck_x86 0.9189931472494383
 x87_v1_t1 obj 0.2619615194646643
 x87_v1_t1 one_v1 1.0
 x87_v1_t1 teammax_t1 1.0
 x87_v1_t1 teammin_t1 -1.0
 x87_v1_t1 slots_t1 -1.0
 x87_v1_t1 window_x87 1.0
 x87_v1_t1 bottleneck_x87 0.518901817931706
 x88_v1_t1 obj 0.2783030555800342
 x88_v1_t1 one_v1 1.0
 x88_v1_t1 teammax_t1 1.0
 x88_v1_t1 teammin_t1 -1.0
 x88_v1_t1 slots_t1 -1.0
 x88_v1_t1 window_x88 1.0
 x88_v1_t1 bottleneck_x88 0.5100289729728519
 x89_v1_t1 obj 0.2711461486268447
 x89_v1_t1 one_v1 1.0
 x89_v1_t1 teammax_t1 1.0
 x89_v1_t1 teammin_t1 -1.0
 x89_v1_t1 slots_t1 -1.0
 x89_v1_t1 window_x89 1.0
 x89_v1_t1 bottleneck_x89 0.5284841397465699
 x90_v1_t1 obj 0.2660052055768711
 x90_v1_t1 one_v1 1.0
 x90_v1_t1 teammax_t1 1.0
 x90_v1_t1 teammin_t1 -1.0
 x90_v1_t1 slots_t1 -1.0
 x90_v1_t1 window_x90 1.0
 x90_v1_t1 bottleneck_x90 0.5252184080166611
 x91_v1_t1 obj 0.2807051754076701
 x91_v1_t1 one_v1 1.0
 x91_v1_t1 teammax_t1 1.0
 x91_v1_t1 teammin_t1 -1.0
 x91_v1_t1 slots_t1 -1.0
 x91_v1_t1 window_x91 1.0
 x91_v1_t1 bottleneck_x91 0.5359198919350365
 x92_v1_t1 obj 0.2990174912156707
 x92_v1_t1 one_v1 1.0
 x92_v1_t1 teammax_t1 1.0
 x92_v1_t1 teammin_t1 -1.0
 x92_v1_t1 slots_t1 -1.0
 x92_v1_t1 window_x92 1.0
 x92_v1_t1 bottleneck_x92 0.5652027922404662
 x93_v2_t1 obj 0.08607338304583659
 x93_v2_t1 one_v2 1.0
 x93_v2_t1 teammax_t1 1.0
 x93_v2_t1 teammin_t1 -1.0
 x93_v2_t1 slots_t1 -1.0
 x93_v2_t1 window_x93 1.0
 x93_v2_t1 bottleneck_x93 0.8807526616205843
 x94_v2_t1 obj 0.25161298150577205
 x94_v2_t1 one_v2 1.0
 x94_v2_t1 teammax_t1 1.0
 x94_v2_t1 teammin_t1 -1.0
 x94_v2_t1 slots_t1 -1.0
 x94_v2_t1 window_x94 1.0
 x94_v2_t1 bottleneck_x94 0.6436387764532098
 x95_v2_t1 obj 0.08950907432901314
 x95_v2_t1 one_v2 1.0
 x95_v2_t1 teammax_t1 1.0
 x95_v2_t1 teammin_t1 -1.0
 x95_v2_t1 slots_t1 -1.0
 x95_v2_t1 window_x95 1.0
 x95_v2_t1 bottleneck_x95 0.8751400192612644
 x96_v2_t1 obj 0.09783459860044927
 x96_v2_t1 one_v2 1.0
 x96_v2_t1 teammax_t1 1.0
 x96_v2_t1 teammin_t1 -1.0
 x96_v2_t1 slots_t1 -1.0
 x96_v2_t1 window_x96 1.0
 x96_v2_t1 bottleneck_x96 0.8731430623943116
 x97_v2_t1 obj 0.12612959495668524
 x97_v2_t1 one_v2 1.0
 x97_v2_t1 teammax_t1 1.0
 x97_v2_t1 teammin_t1 -1.0
 x97_v2_t1 slots_t1 -1.0
 x97_v2_t1 window_x97 1.0
 x97_v2_t1 bottleneck_x97 0.8775136731282882
 x98_v2_t1 obj 0.08357676500383458
 x98_v2_t1 one_v2 1.0
 x98_v2_t1 teammax_t1 1.0
 x98_v2_t1 teammin_t1 -1.0
 x98_v2_t1 slots_t1 -1.0
 x98_v2_t1 window_x98 1.0
 x98_v2_t1 bottleneck_x98 0.9479240647699948
 x99_v2_t1 obj 0.08344753822769702
 x99_v2_t1 one_v2 1.0
 x99_v2_t1 teammax_t1 1.0
 x99_v2_t1 teammin_t1 -1.0
 x99_v2_t1 slots_t1 -1.0
 x99_v2_t1 window_x99 1.0
 x99_v2_t1 bottleneck_x99 0.9172033882083445
 x100_v2_t1 obj 0.0838010109034662
 x100_v2_t1 one_v2 1.0
 x100_v2_t1 teammax_t1 1.0
 x100_v2_t1 teammin_t1 -1.0
 x100_v2_t1 slots_t1 -1.0
 x100_v2_t1 window_x100 1.0
 x100_v2_t1 bottleneck_x100 0.9005893458949125
 x101_v3_t1 obj 0.10785235651387606
 x101_v3_t1 one_v3 1.0
 x101_v3_t1 teammax_t1 1.0
 x101_v3_t1 teammin_t1 -1.0
 x101_v3_t1 slots_t1 -1.0
 x101_v3_t1 window_x101 1.0
 x101_v3_t1 bottleneck_x101 0.9014952462564165
 x102_v3_t1 obj 0.2626824252398499
 x102_v3_t1 one_v3 1.0
 x102_v3_t1 teammax_t1 1.0
 x102_v3_t1 teammin_t1 -1.0
 x102_v3_t1 slots_t1 -1.0
 x102_v3_t1 window_x102 1.0
 x102_v3_t1 bottleneck_x102 0.6135615190644603
 x103_v3_t1 obj 0.1213366729689849
 x103_v3_t1 one_v3 1.0
 x103_v3_t1 teammax_t1 1.0
 x103_v3_t1 teammin_t1 -1.0
 x103_v3_t1 slots_t1 -1.0
 x103_v3_t1 window_x103 1.0
 x103_v3_t1 bottleneck_x103 0.8899471532532496
 x104_v3_t1 obj 0.22816913729846336
 x104_v3_t1 one_v3 1.0
 x104_v3_t1 teammax_t1 1.0
 x104_v3_t1 teammin_t1 -1.0
 x104_v3_t1 slots_t1 -1.0
 x104_v3_t1 window_x104 1.0
 x104_v3_t1 bottleneck_x104 0.8893191212476703
 x105_v3_t1 obj 0.10879925151807054
 x105_v3_t1 one_v3 1.0
 x105_v3_t1 teammax_t1 1.0
 x105_v3_t1 teammin_t1 -1.0
 x105_v3_t1 slots_t1 -1.0
 x105_v3_t1 window_x105 1.0
 x105_v3_t1 bottleneck_x105 0.9451871525584262
 x106_v3_t1 obj 0.1057464425886885
 x106_v3_t1 one_v3 1.0
 x106_v3_t1 teammax_t1 1.0
 x106_v3_t1 teammin_t1 -1.0
 x106_v3_t1 slots_t1 -1.0
 x106_v3_t1 window_x106 1.0
 x106_v3_t1 bottleneck_x106 0.9262867608367561
 x107_v3_t1 obj 0.10547128984529432
 x107_v3_t1 one_v3 1.0
 x107_v3_t1 teammax_t1 1.0
 x107_v3_t1 teammin_t1 -1.0
 x107_v3_t1 slots_t1 -1.0
 x107_v3_t1 window_x107 1.0
 x107_v3_t1 bottleneck_x107 0.9140233727803148
 x108_v4_t1 obj 0.6353548009665306
 x108_v4_t1 one_v4 1.0
 x108_v4_t1 teammax_t1 1.0
 x108_v4_t1 teammin_t1 -1.0
 x108_v4_t1 slots_t1 -1.0
 x108_v4_t1 window_x108 1.0
 x108_v4_t1 bottleneck_x108 0.7602024858735174
 x109_v4_t1 obj 0.27461811258865354
 x109_v4_t1 one_v4 1.0
 x109_v4_t1 teammax_t1 1.0
 x109_v4_t1 teammin_t1 -1.0
 x109_v4_t1 slots_t1 -1.0
 x109_v4_t1 window_x109 1.0
 x109_v4_t1 bottleneck_x109 0.6341021896970094
 x110_v4_t1 obj 0.9592976881966498
 x110_v4_t1 one_v4 1.0
 x110_v4_t1 teammax_t1 1.0
 x110_v4_t1 teammin_t1 -1.0
 x110_v4_t1 slots_t1 -1.0
 x110_v4_t1 window_x110 1.0
 x110_v4_t1 bottleneck_x110 0.7623476664442886
 x111_v4_t1 obj 0.6425552946900583
 x111_v4_t1 one_v4 1.0
 x111_v4_t1 teammax_t1 1.0
 x111_v4_t1 teammin_t1 -1.0
 x111_v4_t1 slots_t1 -1.0
 x111_v4_t1 window_x111 1.0
 x111_v4_t1 bottleneck_x111 0.7601837497362385
 x112_v4_t1 obj 0.6541298643101922
 x112_v4_t1 one_v4 1.0
 x112_v4_t1 teammax_t1 1.0
 x112_v4_t1 teammin_t1 -1.0
 x112_v4_t1 slots_t1 -1.0
 x112_v4_t1 window_x112 1.0
 x112_v4_t1 bottleneck_x112 0.7609494040928363
 x113_v4_t1 obj 0.6687523317446736
 x113_v4_t1 one_v4 1.0
 x113_v4_t1 teammax_t1 1.0
 x113_v4_t1 teammin_t1 -1.0
 x113_v4_t1 slots_t1 -1.0
 x113_v4_t1 window_x113 1.0
 x113_v4_t1 bottleneck_x113 0.7607804726943906
 x114_v4_t1 obj 0.9590660538135581
 x114_v4_t1 one_v4 1.0
 x114_v4_t1 teammax_t1 1.0
 x114_v4_t1 teammin_t1 -1.0
 x114_v4_t1 slots_t1 -1.0
 x114_v4_t1 window_x114 1.0
 x114_v4_t1 bottleneck_x114 0.7623497672163988
 x115_v5_t1 obj 0.23162008247470225
 x115_v5_t1 one_v5 1.0
 x115_v5_t1 teammax_t1 1.0
 x115_v5_t1 teammin_t1 -1.0
 x115_v5_t1 slots_t1 -1.0
 x115_v5_t1 window_x115 1.0
 x115_v5_t1 bottleneck_x115 0.6157119540885289
 x116_v5_t1 obj 0.2721047839203825
 x116_v5_t1 one_v5 1.0
 x116_v5_t1 teammax_t1 1.0
 x116_v5_t1 teammin_t1 -1.0
 x116_v5_t1 slots_t1 -1.0
 x116_v5_t1 window_x116 1.0
 x116_v5_t1 bottleneck_x116 0.5896206679257477
 x117_v5_t1 obj 0.24879789759530646
 x117_v5_t1 one_v5 1.0
 x117_v5_t1 teammax_t1 1.0
 x117_v5_t1 teammin_t1 -1.0
 x117_v5_t1 slots_t1 -1.0
 x117_v5_t1 window_x117 1.0
 x117_v5_t1 bottleneck_x117 0.6059290365483309
 x118_v5_t1 obj 0.2827586675994179
 x118_v5_t1 one_v5 1.0
 x118_v5_t1 teammax_t1 1.0
 x118_v5_t1 teammin_t1 -1.0
 x118_v5_t1 slots_t1 -1.0
 x118_v5_t1 window_x118 1.0
 x118_v5_t1 bottleneck_x118 0.6297759091653322
 x119_v5_t1 obj 0.27194232325962575
 x119_v5_t1 one_v5 1.0
 x119_v5_t1 teammax_t1 1.0
 x119_v5_t1 teammin_t1 -1.0
 x119_v5_t1 slots_t1 -1.0
 x119_v5_t1 window_x119 1.0
 x119_v5_t1 bottleneck_x119 0.6169708243492222
 x120_v6_t1 obj 0.14661903785554142
 x120_v6_t1 one_v6 1.0
 x120_v6_t1 teammax_t1 1.0
 x120_v6_t1 teammin_t1 -1.0
 x120_v6_t1 slots_t1 -1.0
 x120_v6_t1 window_x120 1.0
 x120_v6_t1 bottleneck_x120 0.6629758523736732
 x121_v6_t1 obj 0.2705167543984073
 x121_v6_t1 one_v6 1.0
 x121_v6_t1 teammax_t1 1.0
 x121_v6_t1 teammin_t1 -1.0
 x121_v6_t1 slots_t1 -1.0
 x121_v6_t1 window_x121 1.0
 x121_v6_t1 bottleneck_x121 0.5051037740236066
 x122_v6_t1 obj 0.16318834510467073
 x122_v6_t1 one_v6 1.0
 x122_v6_t1 teammax_t1 1.0
 x122_v6_t1 teammin_t1 -1.0
 x122_v6_t1 slots_t1 -1.0
 x122_v6_t1 window_x122 1.0
 x122_v6_t1 bottleneck_x122 0.6822353985466479
 x123_v6_t1 obj 0.15221446093236016
 x123_v6_t1 one_v6 1.0
 x123_v6_t1 teammax_t1 1.0
 x123_v6_t1 teammin_t1 -1.0
 x123_v6_t1 slots_t1 -1.0
 x123_v6_t1 window_x123 1.0
 x123_v6_t1 bottleneck_x123 0.6705090594890981
 x124_v6_t1 obj 0.14810368568092724
 x124_v6_t1 one_v6 1.0
 x124_v6_t1 teammax_t1 1.0
 x124_v6_t1 teammin_t1 -1.0
 x124_v6_t1 slots_t1 -1.0
 x124_v6_t1 window_x124 1.0
 x124_v6_t1 bottleneck_x124 0.6648351064274719
 x125_v6_t1 obj 0.15468369732828702
 x125_v6_t1 one_v6 1.0
 x125_v6_t1 teammax_t1 1.0
 x125_v6_t1 teammin_t1 -1.0
 x125_v6_t1 slots_t1 -1.0
 x125_v6_t1 window_x125 1.0
 x125_v6_t1 bottleneck_x125 0.6770279212147424
 x126_v6_t1 obj 0.18148293135387575
 x126_v6_t1 one_v6 1.0
 x126_v6_t1 teammax_t1 1.0
 x126_v6_t1 teammin_t1 -1.0
 x126_v6_t1 slots_t1 -1.0
 x126_v6_t1 window_x126 1.0
 x126_v6_t1 bottleneck_x126 0.7000216606037608
 x127_v7_t1 obj 0.0946417583213331
 x127_v7_t1 one_v7 1.0
 x127_v7_t1 teammax_t1 1.0
 x127_v7_t1 teammin_t1 -1.0
 x127_v7_t1 slots_t1 -1.0
 x127_v7_t1 window_x127 1.0
 x127_v7_t1 bottleneck_x127 0.8121961280630395
 x128_v7_t1 obj 0.21366651608184953
 x128_v7_t1 one_v7 1.0
 x128_v7_t1 teammax_t1 1.0
 x128_v7_t1 teammin_t1 -1.0
 x128_v7_t1 slots_t1 -1.0
 x128_v7_t1 window_x128 1.0
 x128_v7_t1 bottleneck_x128 0.6894417732527016
 x129_v7_t1 obj 0.09466688353662327
 x129_v7_t1 one_v7 1.0
 x129_v7_t1 teammax_t1 1.0
 x129_v7_t1 teammin_t1 -1.0
 x129_v7_t1 slots_t1 -1.0
 x129_v7_t1 window_x129 1.0
 x129_v7_t1 bottleneck_x129 0.8411529788774564
 x130_v7_t1 obj 0.09428191959244198
 x130_v7_t1 one_v7 1.0
 x130_v7_t1 teammax_t1 1.0
 x130_v7_t1 teammin_t1 -1.0
 x130_v7_t1 slots_t1 -1.0
 x130_v7_t1 window_x130 1.0
 x130_v7_t1 bottleneck_x130 0.8220237530753667
 x131_v7_t1 obj 0.09526729711621257
 x131_v7_t1 one_v7 1.0
 x131_v7_t1 teammax_t1 1.0
 x131_v7_t1 teammin_t1 -1.0
 x131_v7_t1 slots_t1 -1.0
 x131_v7_t1 window_x131 1.0
 x131_v7_t1 bottleneck_x131 0.8124023930515097
 x132_v7_t1 obj 0.09626027470859334
 x132_v7_t1 one_v7 1.0
 x132_v7_t1 teammax_t1 1.0
 x132_v7_t1 teammin_t1 -1.0
 x132_v7_t1 slots_t1 -1.0
 x132_v7_t1 window_x132 1.0
 x132_v7_t1 bottleneck_x132 0.8171210365459027
 x133_v7_t1 obj 0.09773750830983567
 x133_v7_t1 one_v7 1.0
 x133_v7_t1 teammax_t1 1.0
 x133_v7_t1 teammin_t1 -1.0
 x133_v7_t1 slots_t1 -1.0
 x133_v7_t1 window_x133 1.0
 x133_v7_t1 bottleneck_x133 0.8255633528937293
 x134_v7_t1 obj 0.10086039871277261
 x134_v7_t1 one_v7 1.0
 x134_v7_t1 teammax_t1 1.0
 x134_v7_t1 teammin_t1 -1.0
 x134_v7_t1 slots_t1 -1.0
 x134_v7_t1 window_x134 1.0
 x134_v7_t1 bottleneck_x134 0.8423385942335082
 x135_v7_t1 obj 0.11197590150888174
 x135_v7_t1 one_v7 1.0
 x135_v7_t1 teammax_t1 1.0
 x135_v7_t1 teammin_t1 -1.0
 x135_v7_t1 slots_t1 -1.0
 x135_v7_t1 window_x135 1.0
 x135_v7_t1 bottleneck_x135 0.8782110175923021
 x136_v7_t1 obj 0.09513499096222056
 x136_v7_t1 one_v7 1.0
 x136_v7_t1 teammax_t1 1.0
 x136_v7_t1 teammin_t1 -1.0
 x136_v7_t1 slots_t1 -1.0
 x136_v7_t1 window_x136 1.0
 x136_v7_t1 bottleneck_x136 0.8783395610189024
 x137_v8_t1 obj 0.16839479915782649
 x137_v8_t1 one_v8 1.0
 x137_v8_t1 teammax_t1 1.0
 x137_v8_t1 teammin_t1 -1.0
 x137_v8_t1 slots_t1 -1.0
 x137_v8_t1 window_x137 1.0
 x137_v8_t1 bottleneck_x137 0.7551764991734198
 x138_v8_t1 obj 0.32555006779584056
 x138_v8_t1 one_v8 1.0
 x138_v8_t1 teammax_t1 1.0
 x138_v8_t1 teammin_t1 -1.0
 x138_v8_t1 slots_t1 -1.0
 x138_v8_t1 window_x138 1.0
 x138_v8_t1 bottleneck_x138 0.6566101236127854
 x139_v8_t1 obj 0.17211145083198318
 x139_v8_t1 one_v8 1.0
 x139_v8_t1 teammax_t1 1.0
 x139_v8_t1 teammin_t1 -1.0
 x139_v8_t1 slots_t1 -1.0
 x139_v8_t1 window_x139 1.0
 x139_v8_t1 bottleneck_x139 0.755360440865324
 x140_v8_t1 obj 0.17143450864507315
 x140_v8_t1 one_v8 1.0
 x140_v8_t1 teammax_t1 1.0
 x140_v8_t1 teammin_t1 -1.0
 x140_v8_t1 slots_t1 -1.0
 x140_v8_t1 window_x140 1.0
 x140_v8_t1 bottleneck_x140 0.7553173653708104
 x141_v8_t1 obj 0.1681323083852702
 x141_v8_t1 one_v8 1.0
 x141_v8_t1 teammax_t1 1.0
 x141_v8_t1 teammin_t1 -1.0
 x141_v8_t1 slots_t1 -1.0
 x141_v8_t1 window_x141 1.0
 x141_v8_t1 bottleneck_x141 0.7551724427919869
 x142_v8_t1 obj 0.16981400155597057
 x142_v8_t1 one_v8 1.0
 x142_v8_t1 teammax_t1 1.0
 x142_v8_t1 teammin_t1 -1.0
 x142_v8_t1 slots_t1 -1.0
 x142_v8_t1 window_x142 1.0
 x142_v8_t1 bottleneck_x142 0.7552391594116895
 x143_v8_t1 obj 0.4495230694358765
 x143_v8_t1 one_v8 1.0
 x143_v8_t1 teammax_t1 1.0
 x143_v8_t1 teammin_t1 -1.0
 x143_v8_t1 slots_t1 -1.0
 x143_v8_t1 window_x143 1.0
 x143_v8_t1 bottleneck_x143 0.779542718968569
 x144_v8_t1 obj 0.17087619462288742
 x144_v8_t1 one_v8 1.0
 x144_v8_t1 teammax_t1 1.0
 x144_v8_t1 teammin_t1 -1.0
 x144_v8_t1 slots_t1 -1.0
 x144_v8_t1 window_x144 1.0
 x144_v8_t1 bottleneck_x144 0.7552897764285936
 x145_v8_t1 obj 0.17055305538636167
 x145_v8_t1 one_v8 1.0
 x145_v8_t1 teammax_t1 1.0
 x145_v8_t1 teammin_t1 -1.0
 x145_v8_t1 slots_t1 -1.0
 x145_v8_t1 window_x145 1.0
 x145_v8_t1 bottleneck_x145 0.7552742308764424
 x146_v0_t2 obj 0.0684935313913094
 x146_v0_t2 one_v0 1.0
 x146_v0_t2 teammax_t2 1.0
 x146_v0_t2 teammin_t2 -1.0
 x146_v0_t2 slots_t2 -1.0
 x146_v0_t2 window_x146 1.0
 x146_v0_t2 bottleneck_x146 0.7713242788865523
 x147_v0_t2 obj 0.07359734212799367
 x147_v0_t2 one_v0 1.0
 x147_v0_t2 teammax_t2 1.0
 x147_v0_t2 teammin_t2 -1.0
 x147_v0_t2 slots_t2 -1.0
 x147_v0_t2 window_x147 1.0
 x147_v0_t2 bottleneck_x147 0.6949316937095738
 x148_v0_t2 obj 0.06878677505410272
 x148_v0_t2 one_v0 1.0
 x148_v0_t2 teammax_t2 1.0
 x148_v0_t2 teammin_t2 -1.0
 x148_v0_t2 slots_t2 -1.0
 x148_v0_t2 window_x148 1.0
 x148_v0_t2 bottleneck_x148 0.788381816318022
 x149_v0_t2 obj 0.06863443557354926
 x149_v0_t2 one_v0 1.0
 x149_v0_t2 teammax_t2 1.0
 x149_v0_t2 teammin_t2 -1.0
 x149_v0_t2 slots_t2 -1.0
 x149_v0_t2 window_x149 1.0
 x149_v0_t2 bottleneck_x149 0.7760081829438059
 x150_v0_t2 obj 0.06855220294846
 x150_v0_t2 one_v0 1.0
 x150_v0_t2 teammax_t2 1.0
 x150_v0_t2 teammin_t2 -1.0
 x150_v0_t2 slots_t2 -1.0
 x150_v0_t2 window_x150 1.0
 x150_v0_t2 bottleneck_x150 0.7714963281497074
 x151_v0_t2 obj 0.06856983278855014
 x151_v0_t2 one_v0 1.0
 x151_v0_t2 teammax_t2 1.0
 x151_v0_t2 teammin_t2 -1.0
 x151_v0_t2 slots_t2 -1.0
 x151_v0_t2 window_x151 1.0
 x151_v0_t2 bottleneck_x151 0.782187545771874
 x152_v0_t2 obj 0.06862280913109302
 x152_v0_t2 one_v0 1.0
 x152_v0_t2 teammax_t2 1.0
 x152_v0_t2 teammin_t2 -1.0
 x152_v0_t2 slots_t2 -1.0
 x152_v0_t2 window_x152 1.0
 x152_v0_t2 bottleneck_x152 0.7953252949739719
 x153_v0_t2 obj 0.06881042819312651
 x153_v0_t2 one_v0 1.0
 x153_v0_t2 teammax_t2 1.0
 x153_v0_t2 teammin_t2 -1.0
 x153_v0_t2 slots_t2 -1.0
 x153_v0_t2 window_x153 1.0
 x153_v0_t2 bottleneck_x153 0.8169174597185884
 x154_v1_t2 obj 0.25748573201763114
 x154_v1_t2 one_v1 1.0
 x154_v1_t2 teammax_t2 1.0
 x154_v1_t2 teammin_t2 -1.0
 x154_v1_t2 slots_t2 -1.0
 x154_v1_t2 window_x154 1.0
 x154_v1_t2 bottleneck_x154 0.5164316905738899
 x155_v1_t2 obj 0.2699065137544504
 x155_v1_t2 one_v1 1.0
 x155_v1_t2 teammax_t2 1.0
 x155_v1_t2 teammin_t2 -1.0
 x155_v1_t2 slots_t2 -1.0
 x155_v1_t2 window_x155 1.0
 x155_v1_t2 bottleneck_x155 0.5049518921414559
 x156_v1_t2 obj 0.2667992823003728
 x156_v1_t2 one_v1 1.0
 x156_v1_t2 teammax_t2 1.0
 x156_v1_t2 teammin_t2 -1.0
 x156_v1_t2 slots_t2 -1.0
 x156_v1_t2 window_x156 1.0
 x156_v1_t2 bottleneck_x156 0.5259819069300946
 x157_v1_t2 obj 0.2620280597908128
 x157_v1_t2 one_v1 1.0
 x157_v1_t2 teammax_t2 1.0
 x157_v1_t2 teammin_t2 -1.0
 x157_v1_t2 slots_t2 -1.0
 x157_v1_t2 window_x157 1.0
 x157_v1_t2 bottleneck_x157 0.5235840128210337
 x158_v1_t2 obj 0.2765334963933815
 x158_v1_t2 one_v1 1.0
 x158_v1_t2 teammax_t2 1.0
 x158_v1_t2 teammin_t2 -1.0
 x158_v1_t2 slots_t2 -1.0
 x158_v1_t2 window_x158 1.0
 x158_v1_t2 bottleneck_x158 0.5336531196837971
 x159_v1_t2 obj 0.2949252418710148
 x159_v1_t2 one_v1 1.0
 x159_v1_t2 teammax_t2 1.0
 x159_v1_t2 teammin_t2 -1.0
 x159_v1_t2 slots_t2 -1.0
 x159_v1_t2 window_x159 1.0
 x159_v1_t2 bottleneck_x159 0.5626414143800037
 x160_v2_t2 obj 0.07428698484573842
 x160_v2_t2 one_v2 1.0
 x160_v2_t2 teammax_t2 1.0
 x160_v2_t2 teammin_t2 -1.0
 x160_v2_t2 slots_t2 -1.0
 x160_v2_t2 window_x160 1.0
 x160_v2_t2 bottleneck_x160 0.7790911552770696
 x161_v2_t2 obj 0.19257563541891487
 x161_v2_t2 one_v2 1.0
 x161_v2_t2 teammax_t2 1.0
 x161_v2_t2 teammin_t2 -1.0
 x161_v2_t2 slots_t2 -1.0
 x161_v2_t2 window_x161 1.0
 x161_v2_t2 bottleneck_x161 0.5964163891807173
 x162_v2_t2 obj 0.07764968445225949
 x162_v2_t2 one_v2 1.0
 x162_v2_t2 teammax_t2 1.0
 x162_v2_t2 teammin_t2 -1.0
 x162_v2_t2 slots_t2 -1.0
 x162_v2_t2 window_x162 1.0
 x162_v2_t2 bottleneck_x162 0.7730185313950677
 x163_v2_t2 obj 0.08599562124858037
 x163_v2_t2 one_v2 1.0
 x163_v2_t2 teammax_t2 1.0
 x163_v2_t2 teammin_t2 -1.0
 x163_v2_t2 slots_t2 -1.0
 x163_v2_t2 window_x163 1.0
 x163_v2_t2 bottleneck_x163 0.7713422768645866
 x164_v2_t2 obj 0.11433567169177357
 x164_v2_t2 one_v2 1.0
 x164_v2_t2 teammax_t2 1.0
 x164_v2_t2 teammin_t2 -1.0
 x164_v2_t2 slots_t2 -1.0
 x164_v2_t2 window_x164 1.0
 x164_v2_t2 bottleneck_x164 0.7754359582720359
 x165_v2_t2 obj 0.07177698340212305
 x165_v2_t2 one_v2 1.0
 x165_v2_t2 teammax_t2 1.0
 x165_v2_t2 teammin_t2 -1.0
 x165_v2_t2 slots_t2 -1.0
 x165_v2_t2 window_x165 1.0
 x165_v2_t2 bottleneck_x165 0.8457571948329781
 x166_v2_t2 obj 0.07171217712323032
 x166_v2_t2 one_v2 1.0
 x166_v2_t2 teammax_t2 1.0
 x166_v2_t2 teammin_t2 -1.0
 x166_v2_t2 slots_t2 -1.0
 x166_v2_t2 window_x166 1.0
 x166_v2_t2 bottleneck_x166 0.81553752259779
 x167_v2_t2 obj 0.07211343268995063
 x167_v2_t2 one_v2 1.0
 x167_v2_t2 teammax_t2 1.0
 x167_v2_t2 teammin_t2 -1.0
 x167_v2_t2 slots_t2 -1.0
 x167_v2_t2 window_x167 1.0
 x167_v2_t2 bottleneck_x167 0.7990856728967887
 x168_v3_t2 obj 0.09523674215442697
 x168_v3_t2 one_v3 1.0
 x168_v3_t2 teammax_t2 1.0
 x168_v3_t2 teammin_t2 -1.0
 x168_v3_t2 slots_t2 -1.0
 x168_v3_t2 window_x168 1.0
 x168_v3_t2 bottleneck_x168 0.7992180638937648
 x169_v3_t2 obj 0.2533427408350734
 x169_v3_t2 one_v3 1.0
 x169_v3_t2 teammax_t2 1.0
 x169_v3_t2 teammin_t2 -1.0
 x169_v3_t2 slots_t2 -1.0
 x169_v3_t2 window_x169 1.0
 x169_v3_t2 bottleneck_x169 0.5718149798915072
 x170_v3_t2 obj 0.1086509922239335
 x170_v3_t2 one_v3 1.0
 x170_v3_t2 teammax_t2 1.0
 x170_v3_t2 teammin_t2 -1.0
 x170_v3_t2 slots_t2 -1.0
 x170_v3_t2 window_x170 1.0
 x170_v3_t2 bottleneck_x170 0.7880897456696857
 x171_v3_t2 obj 0.21663111979525013
 x171_v3_t2 one_v3 1.0
 x171_v3_t2 teammax_t2 1.0
 x171_v3_t2 teammin_t2 -1.0
 x171_v3_t2 slots_t2 -1.0
 x171_v3_t2 window_x171 1.0
 x171_v3_t2 bottleneck_x171 0.7878246685254072
 x172_v3_t2 obj 0.09620538808866992
 x172_v3_t2 one_v3 1.0
 x172_v3_t2 teammax_t2 1.0
 x172_v3_t2 teammin_t2 -1.0
 x172_v3_t2 slots_t2 -1.0
 x172_v3_t2 window_x172 1.0
 x172_v3_t2 bottleneck_x172 0.8429250627456606
 x173_v3_t2 obj 0.09309610321277273
 x173_v3_t2 one_v3 1.0
 x173_v3_t2 teammax_t2 1.0
 x173_v3_t2 teammin_t2 -1.0
 x173_v3_t2 slots_t2 -1.0
 x173_v3_t2 window_x173 1.0
 x173_v3_t2 bottleneck_x173 0.824397447236091
 x174_v3_t2 obj 0.09278349719868764
 x174_v3_t2 one_v3 1.0
 x174_v3_t2 teammax_t2 1.0
 x174_v3_t2 teammin_t2 -1.0
 x174_v3_t2 slots_t2 -1.0
 x174_v3_t2 window_x174 1.0
 x174_v3_t2 bottleneck_x174 0.8120726720650168
 x175_v4_t2 obj 0.5571790180356807
 x175_v4_t2 one_v4 1.0
 x175_v4_t2 teammax_t2 1.0
 x175_v4_t2 teammin_t2 -1.0
 x175_v4_t2 slots_t2 -1.0
 x175_v4_t2 window_x175 1.0
 x175_v4_t2 bottleneck_x175 0.6577162849089998
 x176_v4_t2 obj 0.2704549443548423
 x176_v4_t2 one_v4 1.0
 x176_v4_t2 teammax_t2 1.0
 x176_v4_t2 teammin_t2 -1.0
 x176_v4_t2 slots_t2 -1.0
 x176_v4_t2 window_x176 1.0
 x176_v4_t2 bottleneck_x176 0.6289584465012611
 x177_v4_t2 obj 0.5732506887139316
 x177_v4_t2 one_v4 1.0
 x177_v4_t2 teammax_t2 1.0
 x177_v4_t2 teammin_t2 -1.0
 x177_v4_t2 slots_t2 -1.0
 x177_v4_t2 window_x177 1.0
 x177_v4_t2 bottleneck_x177 0.6573726202469614
 x178_v4_t2 obj 0.5627993981752941
 x178_v4_t2 one_v4 1.0
 x178_v4_t2 teammax_t2 1.0
 x178_v4_t2 teammin_t2 -1.0
 x178_v4_t2 slots_t2 -1.0
 x178_v4_t2 window_x178 1.0
 x178_v4_t2 bottleneck_x178 0.6578170571859242
 x179_v4_t2 obj 0.57166114729271
 x179_v4_t2 one_v4 1.0
 x179_v4_t2 teammax_t2 1.0
 x179_v4_t2 teammin_t2 -1.0
 x179_v4_t2 slots_t2 -1.0
 x179_v4_t2 window_x179 1.0
 x179_v4_t2 bottleneck_x179 0.6579659295540845
 x180_v4_t2 obj 0.5834398626283993
 x180_v4_t2 one_v4 1.0
 x180_v4_t2 teammax_t2 1.0
 x180_v4_t2 teammin_t2 -1.0
 x180_v4_t2 slots_t2 -1.0
 x180_v4_t2 window_x180 1.0
 x180_v4_t2 bottleneck_x180 0.6581573644834644
 x181_v4_t2 obj 0.5737119473891975
 x181_v4_t2 one_v4 1.0
 x181_v4_t2 teammax_t2 1.0
 x181_v4_t2 teammin_t2 -1.0
 x181_v4_t2 slots_t2 -1.0
 x181_v4_t2 window_x181 1.0
 x181_v4_t2 bottleneck_x181 0.6576049008462227
 x182_v5_t2 obj 0.22819303384394576
 x182_v5_t2 one_v5 1.0
 x182_v5_t2 teammax_t2 1.0
 x182_v5_t2 teammin_t2 -1.0
 x182_v5_t2 slots_t2 -1.0
 x182_v5_t2 window_x182 1.0
 x182_v5_t2 bottleneck_x182 0.6142511432047677
 x183_v5_t2 obj 0.26272390632789594
 x183_v5_t2 one_v5 1.0
 x183_v5_t2 teammax_t2 1.0
 x183_v5_t2 teammin_t2 -1.0
 x183_v5_t2 slots_t2 -1.0
 x183_v5_t2 window_x183 1.0
 x183_v5_t2 bottleneck_x183 0.5847279555791807
 x184_v5_t2 obj 0.24486785543360742
 x184_v5_t2 one_v5 1.0
 x184_v5_t2 teammax_t2 1.0
 x184_v5_t2 teammin_t2 -1.0
 x184_v5_t2 slots_t2 -1.0
 x184_v5_t2 window_x184 1.0
 x184_v5_t2 bottleneck_x184 0.6046854557146552
 x185_v5_t2 obj 0.2768274123937499
 x185_v5_t2 one_v5 1.0
 x185_v5_t2 teammax_t2 1.0
 x185_v5_t2 teammin_t2 -1.0
 x185_v5_t2 slots_t2 -1.0
 x185_v5_t2 window_x185 1.0
 x185_v5_t2 bottleneck_x185 0.6084519803349933
 x186_v5_t2 obj 0.27574185549739294
 x186_v5_t2 one_v5 1.0
 x186_v5_t2 teammax_t2 1.0
 x186_v5_t2 teammin_t2 -1.0
 x186_v5_t2 slots_t2 -1.0
 x186_v5_t2 window_x186 1.0
 x186_v5_t2 bottleneck_x186 0.619214505988215
 x187_v6_t2 obj 0.12613803557541073
 x187_v6_t2 one_v6 1.0
 x187_v6_t2 teammax_t2 1.0
 x187_v6_t2 teammin_t2 -1.0
 x187_v6_t2 slots_t2 -1.0
 x187_v6_t2 window_x187 1.0
 x187_v6_t2 bottleneck_x187 0.5578189173115997
 x188_v6_t2 obj 0.25549722754672305
 x188_v6_t2 one_v6 1.0
 x188_v6_t2 teammax_t2 1.0
 x188_v6_t2 teammin_t2 -1.0
 x188_v6_t2 slots_t2 -1.0
 x188_v6_t2 window_x188 1.0
 x188_v6_t2 bottleneck_x188 0.5009705373914959
 x189_v6_t2 obj 0.14290398817419886
 x189_v6_t2 one_v6 1.0
 x189_v6_t2 teammax_t2 1.0
 x189_v6_t2 teammin_t2 -1.0
 x189_v6_t2 slots_t2 -1.0
 x189_v6_t2 window_x189 1.0
 x189_v6_t2 bottleneck_x189 0.5764903486189649
 x190_v6_t2 obj 0.13209964555525924
 x190_v6_t2 one_v6 1.0
 x190_v6_t2 teammax_t2 1.0
 x190_v6_t2 teammin_t2 -1.0
 x190_v6_t2 slots_t2 -1.0
 x190_v6_t2 window_x190 1.0
 x190_v6_t2 bottleneck_x190 0.5651713365404719
 x191_v6_t2 obj 0.12773871684270302
 x191_v6_t2 one_v6 1.0
 x191_v6_t2 teammax_t2 1.0
 x191_v6_t2 teammin_t2 -1.0
 x191_v6_t2 slots_t2 -1.0
 x191_v6_t2 window_x191 1.0
 x191_v6_t2 bottleneck_x191 0.5592811933560237
 x192_v6_t2 obj 0.13370591244259902
 x192_v6_t2 one_v6 1.0
 x192_v6_t2 teammax_t2 1.0
 x192_v6_t2 teammin_t2 -1.0
 x192_v6_t2 slots_t2 -1.0
 x192_v6_t2 window_x192 1.0
 x192_v6_t2 bottleneck_x192 0.572135697623174
 x193_v6_t2 obj 0.16318417173630817
 x193_v6_t2 one_v6 1.0
 x193_v6_t2 teammax_t2 1.0
 x193_v6_t2 teammin_t2 -1.0
 x193_v6_t2 slots_t2 -1.0
 x193_v6_t2 window_x193 1.0
 x193_v6_t2 bottleneck_x193 0.5925847336487805
 x194_v7_t2 obj 0.08037799608625286
 x194_v7_t2 one_v7 1.0
 x194_v7_t2 teammax_t2 1.0
 x194_v7_t2 teammin_t2 -1.0
 x194_v7_t2 slots_t2 -1.0
 x194_v7_t2 window_x194 1.0
 x194_v7_t2 bottleneck_x194 0.7099131148882988
 x195_v7_t2 obj 0.1911765494198113
 x195_v7_t2 one_v7 1.0
 x195_v7_t2 teammax_t2 1.0
 x195_v7_t2 teammin_t2 -1.0
 x195_v7_t2 slots_t2 -1.0
 x195_v7_t2 window_x195 1.0
 x195_v7_t2 bottleneck_x195 0.60657355662656
 x196_v7_t2 obj 0.08043139638756418
 x196_v7_t2 one_v7 1.0
 x196_v7_t2 teammax_t2 1.0
 x196_v7_t2 teammin_t2 -1.0
 x196_v7_t2 slots_t2 -1.0
 x196_v7_t2 window_x196 1.0
 x196_v7_t2 bottleneck_x196 0.7388136831696722
 x197_v7_t2 obj 0.08017121160961836
 x197_v7_t2 one_v7 1.0
 x197_v7_t2 teammax_t2 1.0
 x197_v7_t2 teammin_t2 -1.0
 x197_v7_t2 slots_t2 -1.0
 x197_v7_t2 window_x197 1.0
 x197_v7_t2 bottleneck_x197 0.7198738919958622
 x198_v7_t2 obj 0.0811205609446719
 x198_v7_t2 one_v7 1.0
 x198_v7_t2 teammax_t2 1.0
 x198_v7_t2 teammin_t2 -1.0
 x198_v7_t2 slots_t2 -1.0
 x198_v7_t2 window_x198 1.0
 x198_v7_t2 bottleneck_x198 0.7102860544799198
 x199_v7_t2 obj 0.08207920481622291
 x199_v7_t2 one_v7 1.0
 x199_v7_t2 teammax_t2 1.0
 x199_v7_t2 teammin_t2 -1.0
 x199_v7_t2 slots_t2 -1.0
 x199_v7_t2 window_x199 1.0
 x199_v7_t2 bottleneck_x199 0.7148788597867116
 x200_v7_t2 obj 0.08363006491509428
 x200_v7_t2 one_v7 1.0
 x200_v7_t2 teammax_t2 1.0
 x200_v7_t2 teammin_t2 -1.0
 x200_v7_t2 slots_t2 -1.0
 x200_v7_t2 window_x200 1.0
 x200_v7_t2 bottleneck_x200 0.7239031801679423
 x201_v7_t2 obj 0.08684814897653148
 x201_v7_t2 one_v7 1.0
 x201_v7_t2 teammax_t2 1.0
 x201_v7_t2 teammin_t2 -1.0
 x201_v7_t2 slots_t2 -1.0
 x201_v7_t2 window_x201 1.0
 x201_v7_t2 bottleneck_x201 0.7405125891128712
 x202_v7_t2 obj 0.09771534059974239
 x202_v7_t2 one_v7 1.0
 x202_v7_t2 teammax_t2 1.0
 x202_v7_t2 teammin_t2 -1.0
 x202_v7_t2 slots_t2 -1.0
 x202_v7_t2 window_x202 1.0
 x202_v7_t2 bottleneck_x202 0.7759809778185933
 x203_v7_t2 obj 0.08115092177303525
 x203_v7_t2 one_v7 1.0
 x203_v7_t2 teammax_t2 1.0
 x203_v7_t2 teammin_t2 -1.0
 x203_v7_t2 slots_t2 -1.0
 x203_v7_t2 window_x203 1.0
 x203_v7_t2 bottleneck_x203 0.7764405818800244
 x204_v8_t2 obj 0.14068156892776107
 x204_v8_t2 one_v8 1.0
 x204_v8_t2 teammax_t2 1.0
 x204_v8_t2 teammin_t2 -1.0
 x204_v8_t2 slots_t2 -1.0
 x204_v8_t2 window_x204 1.0
 x204_v8_t2 bottleneck_x204 0.6538927445464572
 x205_v8_t2 obj 0.3903229592562827
 x205_v8_t2 one_v8 1.0
 x205_v8_t2 teammax_t2 1.0
 x205_v8_t2 teammin_t2 -1.0
 x205_v8_t2 slots_t2 -1.0
 x205_v8_t2 window_x205 1.0
 x205_v8_t2 bottleneck_x205 0.5650723566557323
 x206_v8_t2 obj 0.1382809401156425
 x206_v8_t2 one_v8 1.0
 x206_v8_t2 teammax_t2 1.0
 x206_v8_t2 teammin_t2 -1.0
 x206_v8_t2 slots_t2 -1.0
 x206_v8_t2 window_x206 1.0
 x206_v8_t2 bottleneck_x206 0.6541295696820707
 x207_v8_t2 obj 0.14303254693987574
 x207_v8_t2 one_v8 1.0
 x207_v8_t2 teammax_t2 1.0
 x207_v8_t2 teammin_t2 -1.0
 x207_v8_t2 slots_t2 -1.0
 x207_v8_t2 window_x207 1.0
 x207_v8_t2 bottleneck_x207 0.6536660902951257
 x208_v8_t2 obj 0.14054812430293695
 x208_v8_t2 one_v8 1.0
 x208_v8_t2 teammax_t2 1.0
 x208_v8_t2 teammin_t2 -1.0
 x208_v8_t2 slots_t2 -1.0
 x208_v8_t2 window_x208 1.0
 x208_v8_t2 bottleneck_x208 0.653904727260955
 x209_v8_t2 obj 0.1419768456171006
 x209_v8_t2 one_v8 1.0
 x209_v8_t2 teammax_t2 1.0
 x209_v8_t2 teammin_t2 -1.0
 x209_v8_t2 slots_t2 -1.0
 x209_v8_t2 window_x209 1.0
 x209_v8_t2 bottleneck_x209 0.6537592234025782
 x210_v8_t2 obj 0.6341862550186479
 x210_v8_t2 one_v8 1.0
 x210_v8_t2 teammax_t2 1.0
 x210_v8_t2 teammin_t2 -1.0
 x210_v8_t2 slots_t2 -1.0
 x210_v8_t2 window_x210 1.0
 x210_v8_t2 bottleneck_x210 0.560081061048611
 x211_v8_t2 obj 0.14326289309760254
 x211_v8_t2 one_v8 1.0
 x211_v8_t2 teammax_t2 1.0
 x211_v8_t2 teammin_t2 -1.0
 x211_v8_t2 slots_t2 -1.0
 x211_v8_t2 window_x211 1.0
 x211_v8_t2 bottleneck_x211 0.6536474948278763
 x212_v8_t2 obj 0.14253642368062783
 x212_v8_t2 one_v8 1.0
 x212_v8_t2 teammax_t2 1.0
 x212_v8_t2 teammin_t2 -1.0
 x212_v8_t2 slots_t2 -1.0
 x212_v8_t2 window_x212 1.0
 x212_v8_t2 bottleneck_x212 0.6537119339347754
 x213_v0_t3 obj 0.06482154979460028
 x213_v0_t3 one_v0 1.0
 x213_v0_t3 teammax_t3 1.0
 x213_v0_t3 teammin_t3 -1.0
 x213_v0_t3 slots_t3 -1.0
 x213_v0_t3 window_x213 1.0
 x213_v0_t3 bottleneck_x213 0.7014027783047202
 x214_v0_t3 obj 0.06687920975896648
 x214_v0_t3 one_v0 1.0
 x214_v0_t3 teammax_t3 1.0
 x214_v0_t3 teammin_t3 -1.0
 x214_v0_t3 slots_t3 -1.0
 x214_v0_t3 window_x214 1.0
 x214_v0_t3 bottleneck_x214 0.6243828741001188
 x215_v0_t3 obj 0.06510916992354975
 x215_v0_t3 one_v0 1.0
 x215_v0_t3 teammax_t3 1.0
 x215_v0_t3 teammin_t3 -1.0
 x215_v0_t3 slots_t3 -1.0
 x215_v0_t3 window_x215 1.0
 x215_v0_t3 bottleneck_x215 0.7184660092454533
 x216_v0_t3 obj 0.0649607339458218
 x216_v0_t3 one_v0 1.0
 x216_v0_t3 teammax_t3 1.0
 x216_v0_t3 teammin_t3 -1.0
 x216_v0_t3 slots_t3 -1.0
 x216_v0_t3 window_x216 1.0
 x216_v0_t3 bottleneck_x216 0.7061080911035229
 x217_v0_t3 obj 0.06487585187602254
 x217_v0_t3 one_v0 1.0
 x217_v0_t3 teammax_t3 1.0
 x217_v0_t3 teammin_t3 -1.0
 x217_v0_t3 slots_t3 -1.0
 x217_v0_t3 window_x217 1.0
 x217_v0_t3 bottleneck_x217 0.7015553761977513
 x218_v0_t3 obj 0.06487150507877155
 x218_v0_t3 one_v0 1.0
 x218_v0_t3 teammax_t3 1.0
 x218_v0_t3 teammin_t3 -1.0
 x218_v0_t3 slots_t3 -1.0
 x218_v0_t3 window_x218 1.0
 x218_v0_t3 bottleneck_x218 0.7124368179947356
 x219_v0_t3 obj 0.06495793049814
 x219_v0_t3 one_v0 1.0
 x219_v0_t3 teammax_t3 1.0
 x219_v0_t3 teammin_t3 -1.0
 x219_v0_t3 slots_t3 -1.0
 x219_v0_t3 window_x219 1.0
 x219_v0_t3 bottleneck_x219 0.7253916541862765
 x220_v0_t3 obj 0.06511352726308825
 x220_v0_t3 one_v0 1.0
 x220_v0_t3 teammax_t3 1.0
 x220_v0_t3 teammin_t3 -1.0
 x220_v0_t3 slots_t3 -1.0
 x220_v0_t3 window_x220 1.0
 x220_v0_t3 bottleneck_x220 0.746972251850853
 x221_v1_t3 obj 0.17917133532014784
 x221_v1_t3 one_v1 1.0
 x221_v1_t3 teammax_t3 1.0
 x221_v1_t3 teammin_t3 -1.0
 x221_v1_t3 slots_t3 -1.0
 x221_v1_t3 window_x221 1.0
 x221_v1_t3 bottleneck_x221 0.6064577076352148
 x222_v1_t3 obj 0.20201705211470525
 x222_v1_t3 one_v1 1.0
 x222_v1_t3 teammax_t3 1.0
 x222_v1_t3 teammin_t3 -1.0
 x222_v1_t3 slots_t3 -1.0
 x222_v1_t3 window_x222 1.0
 x222_v1_t3 bottleneck_x222 0.5948422508685959
 x223_v1_t3 obj 0.18861607786548137
 x223_v1_t3 one_v1 1.0
 x223_v1_t3 teammax_t3 1.0
 x223_v1_t3 teammin_t3 -1.0
 x223_v1_t3 slots_t3 -1.0
 x223_v1_t3 window_x223 1.0
 x223_v1_t3 bottleneck_x223 0.6159450683221067
 x224_v1_t3 obj 0.18357410419700504
 x224_v1_t3 one_v1 1.0
 x224_v1_t3 teammax_t3 1.0
 x224_v1_t3 teammin_t3 -1.0
 x224_v1_t3 slots_t3 -1.0
 x224_v1_t3 window_x224 1.0
 x224_v1_t3 bottleneck_x224 0.6136240274171191
 x225_v1_t3 obj 0.19836876116335406
 x225_v1_t3 one_v1 1.0
 x225_v1_t3 teammax_t3 1.0
 x225_v1_t3 teammin_t3 -1.0
 x225_v1_t3 slots_t3 -1.0
 x225_v1_t3 window_x225 1.0
 x225_v1_t3 bottleneck_x225 0.6238968740578641
 x226_v1_t3 obj 0.21679747617062722
 x226_v1_t3 one_v1 1.0
 x226_v1_t3 teammax_t3 1.0
 x226_v1_t3 teammin_t3 -1.0
 x226_v1_t3 slots_t3 -1.0
 x226_v1_t3 window_x226 1.0
 x226_v1_t3 bottleneck_x226 0.6527639991525104
 x227_v2_t3 obj 0.07061300926539504
 x227_v2_t3 one_v2 1.0
 x227_v2_t3 teammax_t3 1.0
 x227_v2_t3 teammin_t3 -1.0
 x227_v2_t3 slots_t3 -1.0
 x227_v2_t3 window_x227 1.0
 x227_v2_t3 bottleneck_x227 0.7089082783516586
 x228_v2_t3 obj 0.18195159106353287
 x228_v2_t3 one_v2 1.0
 x228_v2_t3 teammax_t3 1.0
 x228_v2_t3 teammin_t3 -1.0
 x228_v2_t3 slots_t3 -1.0
 x228_v2_t3 window_x228 1.0
 x228_v2_t3 bottleneck_x228 0.5231887722159025
 x229_v2_t3 obj 0.07403211214770125
 x229_v2_t3 one_v2 1.0
 x229_v2_t3 teammax_t3 1.0
 x229_v2_t3 teammin_t3 -1.0
 x229_v2_t3 slots_t3 -1.0
 x229_v2_t3 window_x229 1.0
 x229_v2_t3 bottleneck_x229 0.7029736844113734
 x230_v2_t3 obj 0.08238757226029067
 x230_v2_t3 one_v2 1.0
 x230_v2_t3 teammax_t3 1.0
 x230_v2_t3 teammin_t3 -1.0
 x230_v2_t3 slots_t3 -1.0
 x230_v2_t3 window_x230 1.0
 x230_v2_t3 bottleneck_x230 0.7011902072396254
 x231_v2_t3 obj 0.11070802553032467
 x231_v2_t3 one_v2 1.0
 x231_v2_t3 teammax_t3 1.0
 x231_v2_t3 teammin_t3 -1.0
 x231_v2_t3 slots_t3 -1.0
 x231_v2_t3 window_x231 1.0
 x231_v2_t3 bottleneck_x231 0.7053248024453663
 x232_v2_t3 obj 0.0681284121879923
 x232_v2_t3 one_v2 1.0
 x232_v2_t3 teammax_t3 1.0
 x232_v2_t3 teammin_t3 -1.0
 x232_v2_t3 slots_t3 -1.0
 x232_v2_t3 window_x232 1.0
 x232_v2_t3 bottleneck_x232 0.7758546089322982
 x233_v2_t3 obj 0.06802709553030169
 x233_v2_t3 one_v2 1.0
 x233_v2_t3 teammax_t3 1.0
 x233_v2_t3 teammin_t3 -1.0
 x233_v2_t3 slots_t3 -1.0
 x233_v2_t3 window_x233 1.0
 x233_v2_t3 bottleneck_x233 0.7454362722731044
 x234_v2_t3 obj 0.06845331690454785
 x234_v2_t3 one_v2 1.0
 x234_v2_t3 teammax_t3 1.0
 x234_v2_t3 teammin_t3 -1.0
 x234_v2_t3 slots_t3 -1.0
 x234_v2_t3 window_x234 1.0
 x234_v2_t3 bottleneck_x234 0.7292312651158732
 x235_v3_t3 obj 0.09139193752031541
 x235_v3_t3 one_v3 1.0
 x235_v3_t3 teammax_t3 1.0
 x235_v3_t3 teammin_t3 -1.0
 x235_v3_t3 slots_t3 -1.0
 x235_v3_t3 window_x235 1.0
 x235_v3_t3 bottleneck_x235 0.7292476023458114
 x236_v3_t3 obj 0.24703731356631792
 x236_v3_t3 one_v3 1.0
 x236_v3_t3 teammax_t3 1.0
 x236_v3_t3 teammin_t3 -1.0
 x236_v3_t3 slots_t3 -1.0
 x236_v3_t3 window_x236 1.0
 x236_v3_t3 bottleneck_x236 0.4973747668991422
 x237_v3_t3 obj 0.10493083458308418
 x237_v3_t3 one_v3 1.0
 x237_v3_t3 teammax_t3 1.0
 x237_v3_t3 teammin_t3 -1.0
 x237_v3_t3 slots_t3 -1.0
 x237_v3_t3 window_x237 1.0
 x237_v3_t3 bottleneck_x237 0.7179308306314943
 x238_v3_t3 obj 0.21271980637654886
 x238_v3_t3 one_v3 1.0
 x238_v3_t3 teammax_t3 1.0
 x238_v3_t3 teammin_t3 -1.0
 x238_v3_t3 slots_t3 -1.0
 x238_v3_t3 window_x238 1.0
 x238_v3_t3 bottleneck_x238 0.7175052670250192
 x239_v3_t3 obj 0.09236072955802345
 x239_v3_t3 one_v3 1.0
 x239_v3_t3 teammax_t3 1.0
 x239_v3_t3 teammin_t3 -1.0
 x239_v3_t3 slots_t3 -1.0
 x239_v3_t3 window_x239 1.0
 x239_v3_t3 bottleneck_x239 0.7729525613001246
 x240_v3_t3 obj 0.08936227014556117
 x240_v3_t3 one_v3 1.0
 x240_v3_t3 teammax_t3 1.0
 x240_v3_t3 teammin_t3 -1.0
 x240_v3_t3 slots_t3 -1.0
 x240_v3_t3 window_x240 1.0
 x240_v3_t3 bottleneck_x240 0.7542787913632653
 x241_v3_t3 obj 0.08906541830169067
 x241_v3_t3 one_v3 1.0
 x241_v3_t3 teammax_t3 1.0
 x241_v3_t3 teammin_t3 -1.0
 x241_v3_t3 slots_t3 -1.0
 x241_v3_t3 window_x241 1.0
 x241_v3_t3 bottleneck_x241 0.741954670816355
 x242_v4_t3 obj 0.5241702478493244
 x242_v4_t3 one_v4 1.0
 x242_v4_t3 teammax_t3 1.0
 x242_v4_t3 teammin_t3 -1.0
 x242_v4_t3 slots_t3 -1.0
 x242_v4_t3 window_x242 1.0
 x242_v4_t3 bottleneck_x242 0.5794965182609718
 x243_v4_t3 obj 0.5735393593550882
 x243_v4_t3 one_v4 1.0
 x243_v4_t3 teammax_t3 1.0
 x243_v4_t3 teammin_t3 -1.0
 x243_v4_t3 slots_t3 -1.0
 x243_v4_t3 window_x243 1.0
 x243_v4_t3 bottleneck_x243 0.5786936521654338
 x244_v4_t3 obj 0.849404450398927
 x244_v4_t3 one_v4 1.0
 x244_v4_t3 teammax_t3 1.0
 x244_v4_t3 teammin_t3 -1.0
 x244_v4_t3 slots_t3 -1.0
 x244_v4_t3 window_x244 1.0
 x244_v4_t3 bottleneck_x244 0.5811819520891496
 x245_v4_t3 obj 0.5291966524644385
 x245_v4_t3 one_v4 1.0
 x245_v4_t3 teammax_t3 1.0
 x245_v4_t3 teammin_t3 -1.0
 x245_v4_t3 slots_t3 -1.0
 x245_v4_t3 window_x245 1.0
 x245_v4_t3 bottleneck_x245 0.5795556622645104
 x246_v4_t3 obj 0.6144981066150396
 x246_v4_t3 one_v4 1.0
 x246_v4_t3 teammax_t3 1.0
 x246_v4_t3 teammin_t3 -1.0
 x246_v4_t3 slots_t3 -1.0
 x246_v4_t3 window_x246 1.0
 x246_v4_t3 bottleneck_x246 0.5809476405372482
 x247_v4_t3 obj 0.5167183701381544
 x247_v4_t3 one_v4 1.0
 x247_v4_t3 teammax_t3 1.0
 x247_v4_t3 teammin_t3 -1.0
 x247_v4_t3 slots_t3 -1.0
 x247_v4_t3 window_x247 1.0
 x247_v4_t3 bottleneck_x247 0.5790699759554316
 x248_v4_t3 obj 0.8497132182069183
 x248_v4_t3 one_v4 1.0
 x248_v4_t3 teammax_t3 1.0
 x248_v4_t3 teammin_t3 -1.0
 x248_v4_t3 slots_t3 -1.0
 x248_v4_t3 window_x248 1.0
 x248_v4_t3 bottleneck_x248 0.5820174547182416
 x249_v5_t3 obj 0.1763031937542165
 x249_v5_t3 one_v5 1.0
 x249_v5_t3 teammax_t3 1.0
 x249_v5_t3 teammin_t3 -1.0
 x249_v5_t3 slots_t3 -1.0
 x249_v5_t3 window_x249 1.0
 x249_v5_t3 bottleneck_x249 0.7038161816454505
 x250_v5_t3 obj 0.21297477131956855
 x250_v5_t3 one_v5 1.0
 x250_v5_t3 teammax_t3 1.0
 x250_v5_t3 teammin_t3 -1.0
 x250_v5_t3 slots_t3 -1.0
 x250_v5_t3 window_x250 1.0
 x250_v5_t3 bottleneck_x250 0.6796460915570177
 x251_v5_t3 obj 0.1926441812873336
 x251_v5_t3 one_v5 1.0
 x251_v5_t3 teammax_t3 1.0
 x251_v5_t3 teammin_t3 -1.0
 x251_v5_t3 slots_t3 -1.0
 x251_v5_t3 window_x251 1.0
 x251_v5_t3 bottleneck_x251 0.6964694874458774
 x252_v5_t3 obj 0.23422740396850902
 x252_v5_t3 one_v5 1.0
 x252_v5_t3 teammax_t3 1.0
 x252_v5_t3 teammin_t3 -1.0
 x252_v5_t3 slots_t3 -1.0
 x252_v5_t3 window_x252 1.0
 x252_v5_t3 bottleneck_x252 0.6916115818440128
 x253_v5_t3 obj 0.1833832411528231
 x253_v5_t3 one_v5 1.0
 x253_v5_t3 teammax_t3 1.0
 x253_v5_t3 teammin_t3 -1.0
 x253_v5_t3 slots_t3 -1.0
 x253_v5_t3 window_x253 1.0
 x253_v5_t3 bottleneck_x253 0.7205789583456829
 x254_v6_t3 obj 0.1195550431961358
 x254_v6_t3 one_v6 1.0
 x254_v6_t3 teammax_t3 1.0
 x254_v6_t3 teammin_t3 -1.0
 x254_v6_t3 slots_t3 -1.0
 x254_v6_t3 window_x254 1.0
 x254_v6_t3 bottleneck_x254 0.4800511782685586
 x255_v6_t3 obj 0.1382838241168115
 x255_v6_t3 one_v6 1.0
 x255_v6_t3 teammax_t3 1.0
 x255_v6_t3 teammin_t3 -1.0
 x255_v6_t3 slots_t3 -1.0
 x255_v6_t3 window_x255 1.0
 x255_v6_t3 bottleneck_x255 0.47021105732797736
 x256_v6_t3 obj 0.13631331064284422
 x256_v6_t3 one_v6 1.0
 x256_v6_t3 teammax_t3 1.0
 x256_v6_t3 teammin_t3 -1.0
 x256_v6_t3 slots_t3 -1.0
 x256_v6_t3 window_x256 1.0
 x256_v6_t3 bottleneck_x256 0.49844544281251024
 x257_v6_t3 obj 0.12555172353103383
 x257_v6_t3 one_v6 1.0
 x257_v6_t3 teammax_t3 1.0
 x257_v6_t3 teammin_t3 -1.0
 x257_v6_t3 slots_t3 -1.0
 x257_v6_t3 window_x257 1.0
 x257_v6_t3 bottleneck_x257 0.4873456590630109
 x258_v6_t3 obj 0.12114814649095275
 x258_v6_t3 one_v6 1.0
 x258_v6_t3 teammax_t3 1.0
 x258_v6_t3 teammin_t3 -1.0
 x258_v6_t3 slots_t3 -1.0
 x258_v6_t3 window_x258 1.0
 x258_v6_t3 bottleneck_x258 0.4813240957889029
 x259_v6_t3 obj 0.12708336960424696
 x259_v6_t3 one_v6 1.0
 x259_v6_t3 teammax_t3 1.0
 x259_v6_t3 teammin_t3 -1.0
 x259_v6_t3 slots_t3 -1.0
 x259_v6_t3 window_x259 1.0
 x259_v6_t3 bottleneck_x259 0.4944441259235063
 x260_v6_t3 obj 0.15476961522061208
 x260_v6_t3 one_v6 1.0
 x260_v6_t3 teammax_t3 1.0
 x260_v6_t3 teammin_t3 -1.0
 x260_v6_t3 slots_t3 -1.0
 x260_v6_t3 window_x260 1.0
 x260_v6_t3 bottleneck_x260 0.5175838420026231
 x261_v7_t3 obj 0.07610542902416406
 x261_v7_t3 one_v7 1.0
 x261_v7_t3 teammax_t3 1.0
 x261_v7_t3 teammin_t3 -1.0
 x261_v7_t3 slots_t3 -1.0
 x261_v7_t3 window_x261 1.0
 x261_v7_t3 bottleneck_x261 0.6400116432901765
 x262_v7_t3 obj 0.18186839742957633
 x262_v7_t3 one_v7 1.0
 x262_v7_t3 teammax_t3 1.0
 x262_v7_t3 teammin_t3 -1.0
 x262_v7_t3 slots_t3 -1.0
 x262_v7_t3 window_x262 1.0
 x262_v7_t3 bottleneck_x262 0.5324626771293784
 x263_v7_t3 obj 0.07613034706472245
 x263_v7_t3 one_v7 1.0
 x263_v7_t3 teammax_t3 1.0
 x263_v7_t3 teammin_t3 -1.0
 x263_v7_t3 slots_t3 -1.0
 x263_v7_t3 window_x263 1.0
 x263_v7_t3 bottleneck_x263 0.6690031808624954
 x264_v7_t3 obj 0.07589655634925781
 x264_v7_t3 one_v7 1.0
 x264_v7_t3 teammax_t3 1.0
 x264_v7_t3 teammin_t3 -1.0
 x264_v7_t3 slots_t3 -1.0
 x264_v7_t3 window_x264 1.0
 x264_v7_t3 bottleneck_x264 0.649958345251981
 x265_v7_t3 obj 0.0768272948602761
 x265_v7_t3 one_v7 1.0
 x265_v7_t3 teammax_t3 1.0
 x265_v7_t3 teammin_t3 -1.0
 x265_v7_t3 slots_t3 -1.0
 x265_v7_t3 window_x265 1.0
 x265_v7_t3 bottleneck_x265 0.6403252376416189
 x266_v7_t3 obj 0.07779968766805138
 x266_v7_t3 one_v7 1.0
 x266_v7_t3 teammax_t3 1.0
 x266_v7_t3 teammin_t3 -1.0
 x266_v7_t3 slots_t3 -1.0
 x266_v7_t3 window_x266 1.0
 x266_v7_t3 bottleneck_x266 0.6449565031171254
 x267_v7_t3 obj 0.07943576366466279
 x267_v7_t3 one_v7 1.0
 x267_v7_t3 teammax_t3 1.0
 x267_v7_t3 teammin_t3 -1.0
 x267_v7_t3 slots_t3 -1.0
 x267_v7_t3 window_x267 1.0
 x267_v7_t3 bottleneck_x267 0.6541506778573161
 x268_v7_t3 obj 0.08259657536219066
 x268_v7_t3 one_v7 1.0
 x268_v7_t3 teammax_t3 1.0
 x268_v7_t3 teammin_t3 -1.0
 x268_v7_t3 slots_t3 -1.0
 x268_v7_t3 window_x268 1.0
 x268_v7_t3 bottleneck_x268 0.6704880192256936
 x269_v7_t3 obj 0.09356160814762873
 x269_v7_t3 one_v7 1.0
 x269_v7_t3 teammax_t3 1.0
 x269_v7_t3 teammin_t3 -1.0
 x269_v7_t3 slots_t3 -1.0
 x269_v7_t3 window_x269 1.0
 x269_v7_t3 bottleneck_x269 0.7061012197590988
 x270_v7_t3 obj 0.07683422011983831
 x270_v7_t3 one_v7 1.0
 x270_v7_t3 teammax_t3 1.0
 x270_v7_t3 teammin_t3 -1.0
 x270_v7_t3 slots_t3 -1.0
 x270_v7_t3 window_x270 1.0
 x270_v7_t3 bottleneck_x270 0.706593904914768
 x271_v8_t3 obj 0.12953020032555407
 x271_v8_t3 one_v8 1.0
 x271_v8_t3 teammax_t3 1.0
 x271_v8_t3 teammin_t3 -1.0
 x271_v8_t3 slots_t3 -1.0
 x271_v8_t3 window_x271 1.0
 x271_v8_t3 bottleneck_x271 0.5843652884300761
 x272_v8_t3 obj 0.3028067237447065
 x272_v8_t3 one_v8 1.0
 x272_v8_t3 teammax_t3 1.0
 x272_v8_t3 teammin_t3 -1.0
 x272_v8_t3 slots_t3 -1.0
 x272_v8_t3 window_x272 1.0
 x272_v8_t3 bottleneck_x272 0.4910429755693868
 x273_v8_t3 obj 0.12742465561861968
 x273_v8_t3 one_v8 1.0
 x273_v8_t3 teammax_t3 1.0
 x273_v8_t3 teammin_t3 -1.0
 x273_v8_t3 slots_t3 -1.0
 x273_v8_t3 window_x273 1.0
 x273_v8_t3 bottleneck_x273 0.5847414246254424
 x274_v8_t3 obj 0.1272186635789153
 x274_v8_t3 one_v8 1.0
 x274_v8_t3 teammax_t3 1.0
 x274_v8_t3 teammin_t3 -1.0
 x274_v8_t3 slots_t3 -1.0
 x274_v8_t3 window_x274 1.0
 x274_v8_t3 bottleneck_x274 0.5847406515893797
 x275_v8_t3 obj 0.129504751795074
 x275_v8_t3 one_v8 1.0
 x275_v8_t3 teammax_t3 1.0
 x275_v8_t3 teammin_t3 -1.0
 x275_v8_t3 slots_t3 -1.0
 x275_v8_t3 window_x275 1.0
 x275_v8_t3 bottleneck_x275 0.5843655301932059
 x276_v8_t3 obj 0.130679879034273
 x276_v8_t3 one_v8 1.0
 x276_v8_t3 teammax_t3 1.0
 x276_v8_t3 teammin_t3 -1.0
 x276_v8_t3 slots_t3 -1.0
 x276_v8_t3 window_x276 1.0
 x276_v8_t3 bottleneck_x276 0.5843013519074395
 x277_v8_t3 obj 0.9949106290376838
 x277_v8_t3 one_v8 1.0
 x277_v8_t3 teammax_t3 1.0
 x277_v8_t3 teammin_t3 -1.0
 x277_v8_t3 slots_t3 -1.0
 x277_v8_t3 window_x277 1.0
 x277_v8_t3 bottleneck_x277 0.4762945466748862
 x278_v8_t3 obj 0.1266411180024928
 x278_v8_t3 one_v8 1.0
 x278_v8_t3 teammax_t3 1.0
 x278_v8_t3 teammin_t3 -1.0
 x278_v8_t3 slots_t3 -1.0
 x278_v8_t3 window_x278 1.0
 x278_v8_t3 bottleneck_x278 0.584759491040316
 x279_v8_t3 obj 0.12659122269270712
 x279_v8_t3 one_v8 1.0
 x279_v8_t3 teammax_t3 1.0
 x279_v8_t3 teammin_t3 -1.0
 x279_v8_t3 slots_t3 -1.0
 x279_v8_t3 window_x279 1.0
 x279_v8_t3 bottleneck_x279 0.5847607773247283
 x280_v0_t0 obj 0.10933275889502075
 x280_v0_t0 one_v0 1.0
 x280_v0_t0 teammax_t0 1.0
 x280_v0_t0 teammin_t0 -1.0
 x280_v0_t0 slots_t0 -1.0
 x280_v0_t0 window_x280 1.0
 x280_v0_t0 bottleneck_x280 0.9100543672019101
 x281_v0_t0 obj 0.109579610887917
 x281_v0_t0 one_v0 1.0
 x281_v0_t0 teammax_t0 1.0
 x281_v0_t0 teammin_t0 -1.0
 x281_v0_t0 slots_t0 -1.0
 x281_v0_t0 window_x281 1.0
 x281_v0_t0 bottleneck_x281 0.9386599270424221
 x282_v0_t0 obj 0.09205978804653644
 x282_v0_t0 one_v0 1.0
 x282_v0_t0 teammax_t0 1.0
 x282_v0_t0 teammin_t0 -1.0
 x282_v0_t0 slots_t0 -1.0
 x282_v0_t0 window_x282 1.0
 x282_v0_t0 bottleneck_x282 0.9970186433405864
 x283_v0_t0 obj 0.10946374688702724
 x283_v0_t0 one_v0 1.0
 x283_v0_t0 teammax_t0 1.0
 x283_v0_t0 teammin_t0 -1.0
 x283_v0_t0 slots_t0 -1.0
 x283_v0_t0 window_x283 1.0
 x283_v0_t0 bottleneck_x283 0.9874854466666195
 x284_v0_t0 obj 0.09202196117292478
 x284_v0_t0 one_v0 1.0
 x284_v0_t0 teammax_t0 1.0
 x284_v0_t0 teammin_t0 -1.0
 x284_v0_t0 slots_t0 -1.0
 x284_v0_t0 window_x284 1.0
 x284_v0_t0 bottleneck_x284 1.0
 x285_v1_t0 obj 0.1743878879721508
 x285_v1_t0 one_v1 1.0
 x285_v1_t0 teammax_t0 1.0
 x285_v1_t0 teammin_t0 -1.0
 x285_v1_t0 slots_t0 -1.0
 x285_v1_t0 window_x285 1.0
 x285_v1_t0 bottleneck_x285 0.604805038172171
 x286_v1_t0 obj 0.17759810433563186
 x286_v1_t0 one_v1 1.0
 x286_v1_t0 teammax_t0 1.0
 x286_v1_t0 teammin_t0 -1.0
 x286_v1_t0 slots_t0 -1.0
 x286_v1_t0 window_x286 1.0
 x286_v1_t0 bottleneck_x286 0.6148709644119461
 x287_v1_t0 obj 0.17481341378847656
 x287_v1_t0 one_v1 1.0
 x287_v1_t0 teammax_t0 1.0
 x287_v1_t0 teammin_t0 -1.0
 x287_v1_t0 slots_t0 -1.0
 x287_v1_t0 window_x287 1.0
 x287_v1_t0 bottleneck_x287 0.6334105980126831
 x288_v1_t0 obj 0.17527861734413722
 x288_v1_t0 one_v1 1.0
 x288_v1_t0 teammax_t0 1.0
 x288_v1_t0 teammin_t0 -1.0
 x288_v1_t0 slots_t0 -1.0
 x288_v1_t0 window_x288 1.0
 x288_v1_t0 bottleneck_x288 0.6414808710322312
 x289_v1_t0 obj 0.265503233992065
 x289_v1_t0 one_v1 1.0
 x289_v1_t0 teammax_t0 1.0
 x289_v1_t0 teammin_t0 -1.0
 x289_v1_t0 slots_t0 -1.0
 x289_v1_t0 window_x289 1.0
 x289_v1_t0 bottleneck_x289 0.6681157741544612
 x290_v2_t0 obj 0.1505075305087665
 x290_v2_t0 one_v2 1.0
 x290_v2_t0 teammax_t0 1.0
 x290_v2_t0 teammin_t0 -1.0
 x290_v2_t0 slots_t0 -1.0
 x290_v2_t0 window_x290 1.0
 x290_v2_t0 bottleneck_x290 0.7647871517115381
 x291_v2_t0 obj 0.16992547613519873
 x291_v2_t0 one_v2 1.0
 x291_v2_t0 teammax_t0 1.0
 x291_v2_t0 teammin_t0 -1.0
 x291_v2_t0 slots_t0 -1.0
 x291_v2_t0 window_x291 1.0
 x291_v2_t0 bottleneck_x291 0.7598523107348694
 x292_v2_t0 obj 0.16905367676616898
 x292_v2_t0 one_v2 1.0
 x292_v2_t0 teammax_t0 1.0
 x292_v2_t0 teammin_t0 -1.0
 x292_v2_t0 slots_t0 -1.0
 x292_v2_t0 window_x292 1.0
 x292_v2_t0 bottleneck_x292 0.7637733336542404
 x293_v2_t0 obj 0.15074904516127574
 x293_v2_t0 one_v2 1.0
 x293_v2_t0 teammax_t0 1.0
 x293_v2_t0 teammin_t0 -1.0
 x293_v2_t0 slots_t0 -1.0
 x293_v2_t0 window_x293 1.0
 x293_v2_t0 bottleneck_x293 0.7933927115520502
 x294_v2_t0 obj 0.17016699078770797
 x294_v2_t0 one_v2 1.0
 x294_v2_t0 teammax_t0 1.0
 x294_v2_t0 teammin_t0 -1.0
 x294_v2_t0 slots_t0 -1.0
 x294_v2_t0 window_x294 1.0
 x294_v2_t0 bottleneck_x294 0.7884578705753814
 x295_v3_t0 obj 0.16017244753081208
 x295_v3_t0 one_v3 1.0
 x295_v3_t0 teammax_t0 1.0
 x295_v3_t0 teammin_t0 -1.0
 x295_v3_t0 slots_t0 -1.0
 x295_v3_t0 window_x295 1.0
 x295_v3_t0 bottleneck_x295 0.7387820176728955
 x296_v3_t0 obj 0.1613070638867361
 x296_v3_t0 one_v3 1.0
 x296_v3_t0 teammax_t0 1.0
 x296_v3_t0 teammin_t0 -1.0
 x296_v3_t0 slots_t0 -1.0
 x296_v3_t0 window_x296 1.0
 x296_v3_t0 bottleneck_x296 0.7391636772093172
 x297_v3_t0 obj 0.18102566766615824
 x297_v3_t0 one_v3 1.0
 x297_v3_t0 teammax_t0 1.0
 x297_v3_t0 teammin_t0 -1.0
 x297_v3_t0 slots_t0 -1.0
 x297_v3_t0 window_x297 1.0
 x297_v3_t0 bottleneck_x297 0.7381498591520195
 x298_v3_t0 obj 0.16042923035100867
 x298_v3_t0 one_v3 1.0
 x298_v3_t0 teammax_t0 1.0
 x298_v3_t0 teammin_t0 -1.0
 x298_v3_t0 slots_t0 -1.0
 x298_v3_t0 window_x298 1.0
 x298_v3_t0 bottleneck_x298 0.7673875775134076
 x299_v3_t0 obj 0.16156384670693266
 x299_v3_t0 one_v3 1.0
 x299_v3_t0 teammax_t0 1.0
 x299_v3_t0 teammin_t0 -1.0
 x299_v3_t0 slots_t0 -1.0
 x299_v3_t0 window_x299 1.0
 x299_v3_t0 bottleneck_x299 0.7677692370498292
 x300_v4_t0 obj 0.9734167301581347
 x300_v4_t0 one_v4 1.0
 x300_v4_t0 teammax_t0 1.0
 x300_v4_t0 teammin_t0 -1.0
 x300_v4_t0 slots_t0 -1.0
 x300_v4_t0 window_x300 1.0
 x300_v4_t0 bottleneck_x300 0.6649468110699551
 x301_v4_t0 obj 0.9738192545789827
 x301_v4_t0 one_v4 1.0
 x301_v4_t0 teammax_t0 1.0
 x301_v4_t0 teammin_t0 -1.0
 x301_v4_t0 slots_t0 -1.0
 x301_v4_t0 window_x301 1.0
 x301_v4_t0 bottleneck_x301 0.6935523709104672
 x302_v4_t0 obj 0.9734167301581347
 x302_v4_t0 one_v4 1.0
 x302_v4_t0 teammax_t0 1.0
 x302_v4_t0 teammin_t0 -1.0
 x302_v4_t0 slots_t0 -1.0
 x302_v4_t0 window_x302 1.0
 x302_v4_t0 bottleneck_x302 0.6649468110699551
 x303_v4_t0 obj 0.9712226208418551
 x303_v4_t0 one_v4 1.0
 x303_v4_t0 teammax_t0 1.0
 x303_v4_t0 teammin_t0 -1.0
 x303_v4_t0 slots_t0 -1.0
 x303_v4_t0 window_x303 1.0
 x303_v4_t0 bottleneck_x303 0.6915567176902401
 x304_v4_t0 obj 0.9734167301581347
 x304_v4_t0 one_v4 1.0
 x304_v4_t0 teammax_t0 1.0
 x304_v4_t0 teammin_t0 -1.0
 x304_v4_t0 slots_t0 -1.0
 x304_v4_t0 window_x304 1.0
 x304_v4_t0 bottleneck_x304 0.6649468110699551
 x305_v5_t0 obj 0.16998087182927304
 x305_v5_t0 one_v5 1.0
 x305_v5_t0 teammax_t0 1.0
 x305_v5_t0 teammin_t0 -1.0
 x305_v5_t0 slots_t0 -1.0
 x305_v5_t0 window_x305 1.0
 x305_v5_t0 bottleneck_x305 0.715929378574599
 x306_v5_t0 obj 0.19082754483887765
 x306_v5_t0 one_v5 1.0
 x306_v5_t0 teammax_t0 1.0
 x306_v5_t0 teammin_t0 -1.0
 x306_v5_t0 slots_t0 -1.0
 x306_v5_t0 window_x306 1.0
 x306_v5_t0 bottleneck_x306 0.7284173862555233
 x307_v5_t0 obj 0.16924583236574617
 x307_v5_t0 one_v5 1.0
 x307_v5_t0 teammax_t0 1.0
 x307_v5_t0 teammin_t0 -1.0
 x307_v5_t0 slots_t0 -1.0
 x307_v5_t0 window_x307 1.0
 x307_v5_t0 bottleneck_x307 0.743995302488192
 x308_v5_t0 obj 0.17027873990070108
 x308_v5_t0 one_v5 1.0
 x308_v5_t0 teammax_t0 1.0
 x308_v5_t0 teammin_t0 -1.0
 x308_v5_t0 slots_t0 -1.0
 x308_v5_t0 window_x308 1.0
 x308_v5_t0 bottleneck_x308 0.7445349384151111
 x309_v5_t0 obj 0.16924583236574622
 x309_v5_t0 one_v5 1.0
 x309_v5_t0 teammax_t0 1.0
 x309_v5_t0 teammin_t0 -1.0
 x309_v5_t0 slots_t0 -1.0
 x309_v5_t0 window_x309 1.0
 x309_v5_t0 bottleneck_x309 0.743995302488192
 x310_v6_t0 obj 0.16388911570034184
 x310_v6_t0 one_v6 1.0
 x310_v6_t0 teammax_t0 1.0
 x310_v6_t0 teammin_t0 -1.0
 x310_v6_t0 slots_t0 -1.0
 x310_v6_t0 window_x310 1.0
 x310_v6_t0 bottleneck_x310 0.5723832038374076
 x311_v6_t0 obj 0.16405659743995846
 x311_v6_t0 one_v6 1.0
 x311_v6_t0 teammax_t0 1.0
 x311_v6_t0 teammin_t0 -1.0
 x311_v6_t0 slots_t0 -1.0
 x311_v6_t0 window_x311 1.0
 x311_v6_t0 bottleneck_x311 0.5731279415196193
 x312_v6_t0 obj 0.1643594337078598
 x312_v6_t0 one_v6 1.0
 x312_v6_t0 teammax_t0 1.0
 x312_v6_t0 teammin_t0 -1.0
 x312_v6_t0 slots_t0 -1.0
 x312_v6_t0 window_x312 1.0
 x312_v6_t0 bottleneck_x312 0.6009887636779196
 x313_v6_t0 obj 0.16452691544747658
 x313_v6_t0 one_v6 1.0
 x313_v6_t0 teammax_t0 1.0
 x313_v6_t0 teammin_t0 -1.0
 x313_v6_t0 slots_t0 -1.0
 x313_v6_t0 window_x313 1.0
 x313_v6_t0 bottleneck_x313 0.6017335013601314
 x314_v6_t0 obj 0.1912963931794236
 x314_v6_t0 one_v6 1.0
 x314_v6_t0 teammax_t0 1.0
 x314_v6_t0 teammin_t0 -1.0
 x314_v6_t0 slots_t0 -1.0
 x314_v6_t0 window_x314 1.0
 x314_v6_t0 bottleneck_x314 0.6203402386884526
 x315_v7_t0 obj 0.12976519915692772
 x315_v7_t0 one_v7 1.0
 x315_v7_t0 teammax_t0 1.0
 x315_v7_t0 teammin_t0 -1.0
 x315_v7_t0 slots_t0 -1.0
 x315_v7_t0 window_x315 1.0
 x315_v7_t0 bottleneck_x315 0.7829571516637442
 x316_v7_t0 obj 0.13005345858089043
 x316_v7_t0 one_v7 1.0
 x316_v7_t0 teammax_t0 1.0
 x316_v7_t0 teammin_t0 -1.0
 x316_v7_t0 slots_t0 -1.0
 x316_v7_t0 window_x316 1.0
 x316_v7_t0 bottleneck_x316 0.8115627115042563
 x317_v7_t0 obj 0.12773401003947044
 x317_v7_t0 one_v7 1.0
 x317_v7_t0 teammax_t0 1.0
 x317_v7_t0 teammin_t0 -1.0
 x317_v7_t0 slots_t0 -1.0
 x317_v7_t0 window_x317 1.0
 x317_v7_t0 bottleneck_x317 0.8549318520048721
 x318_v7_t0 obj 0.12802226946343315
 x318_v7_t0 one_v7 1.0
 x318_v7_t0 teammax_t0 1.0
 x318_v7_t0 teammin_t0 -1.0
 x318_v7_t0 slots_t0 -1.0
 x318_v7_t0 window_x318 1.0
 x318_v7_t0 bottleneck_x318 0.8835374118453841
 x319_v7_t0 obj 0.19148849807364385
 x319_v7_t0 one_v7 1.0
 x319_v7_t0 teammax_t0 1.0
 x319_v7_t0 teammin_t0 -1.0
 x319_v7_t0 slots_t0 -1.0
 x319_v7_t0 window_x319 1.0
 x319_v7_t0 bottleneck_x319 0.8462678876460343
 x320_v8_t0 obj 0.1951300611564862
 x320_v8_t0 one_v8 1.0
 x320_v8_t0 teammax_t0 1.0
 x320_v8_t0 teammin_t0 -1.0
 x320_v8_t0 slots_t0 -1.0
 x320_v8_t0 window_x320 1.0
 x320_v8_t0 bottleneck_x320 0.739138993397837
 x321_v8_t0 obj 0.1951300611564862
 x321_v8_t0 one_v8 1.0
 x321_v8_t0 teammax_t0 1.0
 x321_v8_t0 teammin_t0 -1.0
 x321_v8_t0 slots_t0 -1.0
 x321_v8_t0 window_x321 1.0
 x321_v8_t0 bottleneck_x321 0.739138993397837
 x322_v8_t0 obj 0.19557686326362844
 x322_v8_t0 one_v8 1.0
 x322_v8_t0 teammax_t0 1.0
 x322_v8_t0 teammin_t0 -1.0
 x322_v8_t0 slots_t0 -1.0
 x322_v8_t0 window_x322 1.0
 x322_v8_t0 bottleneck_x322 0.767744553238349
 x323_v8_t0 obj 0.19557686326362844
 x323_v8_t0 one_v8 1.0
 x323_v8_t0 teammax_t0 1.0
 x323_v8_t0 teammin_t0 -1.0
 x323_v8_t0 slots_t0 -1.0
 x323_v8_t0 window_x323 1.0
 x323_v8_t0 bottleneck_x323 0.767744553238349
 x324_v8_t0 obj 0.29080117447739623
 x324_v8_t0 one_v8 1.0
 x324_v8_t0 teammax_t0 1.0
 x324_v8_t0 teammin_t0 -1.0
 x324_v8_t0 slots_t0 -1.0
 x324_v8_t0 window_x324 1.0
 x324_v8_t0 bottleneck_x324 0.8024497293801273
 x325_v0_t1 obj 0.07474726848312334
 x325_v0_t1 one_v0 1.0
 x325_v0_t1 teammax_t1 1.0
 x325_v0_t1 teammin_t1 -1.0
 x325_v0_t1 slots_t1 -1.0
 x325_v0_t1 window_x325 1.0
 x325_v0_t1 bottleneck_x325 0.9113065958485633
 x326_v0_t1 obj 0.07458315426512183
 x326_v0_t1 one_v0 1.0
 x326_v0_t1 teammax_t1 1.0
 x326_v0_t1 teammin_t1 -1.0
 x326_v0_t1 slots_t1 -1.0
 x326_v0_t1 window_x326 1.0
 x326_v0_t1 bottleneck_x326 0.9131251785406327
 x327_v0_t1 obj 0.08153840115357953
 x327_v0_t1 one_v0 1.0
 x327_v0_t1 teammax_t1 1.0
 x327_v0_t1 teammin_t1 -1.0
 x327_v0_t1 slots_t1 -1.0
 x327_v0_t1 window_x327 1.0
 x327_v0_t1 bottleneck_x327 0.9473736975572067
 x328_v0_t1 obj 0.08137428693557805
 x328_v0_t1 one_v0 1.0
 x328_v0_t1 teammax_t1 1.0
 x328_v0_t1 teammin_t1 -1.0
 x328_v0_t1 slots_t1 -1.0
 x328_v0_t1 window_x328 1.0
 x328_v0_t1 bottleneck_x328 0.949192280249276
 x329_v0_t1 obj 0.0853115963082855
 x329_v0_t1 one_v0 1.0
 x329_v0_t1 teammax_t1 1.0
 x329_v0_t1 teammin_t1 -1.0
 x329_v0_t1 slots_t1 -1.0
 x329_v0_t1 window_x329 1.0
 x329_v0_t1 bottleneck_x329 0.9587799267330582
 x330_v1_t1 obj 0.2574071472319022
 x330_v1_t1 one_v1 1.0
 x330_v1_t1 teammax_t1 1.0
 x330_v1_t1 teammin_t1 -1.0
 x330_v1_t1 slots_t1 -1.0
 x330_v1_t1 window_x330 1.0
 x330_v1_t1 bottleneck_x330 0.6388430575841032
 x331_v1_t1 obj 0.28191339505840735
 x331_v1_t1 one_v1 1.0
 x331_v1_t1 teammax_t1 1.0
 x331_v1_t1 teammin_t1 -1.0
 x331_v1_t1 slots_t1 -1.0
 x331_v1_t1 window_x331 1.0
 x331_v1_t1 bottleneck_x331 0.6455735377493829
 x332_v1_t1 obj 0.27590093780154634
 x332_v1_t1 one_v1 1.0
 x332_v1_t1 teammax_t1 1.0
 x332_v1_t1 teammin_t1 -1.0
 x332_v1_t1 slots_t1 -1.0
 x332_v1_t1 window_x332 1.0
 x332_v1_t1 bottleneck_x332 0.6844978057765287
 x333_v1_t1 obj 0.20249020180498037
 x333_v1_t1 one_v1 1.0
 x333_v1_t1 teammax_t1 1.0
 x333_v1_t1 teammin_t1 -1.0
 x333_v1_t1 slots_t1 -1.0
 x333_v1_t1 window_x333 1.0
 x333_v1_t1 bottleneck_x333 0.7180073159301733
 x334_v1_t1 obj 0.20435831348167313
 x334_v1_t1 one_v1 1.0
 x334_v1_t1 teammax_t1 1.0
 x334_v1_t1 teammin_t1 -1.0
 x334_v1_t1 slots_t1 -1.0
 x334_v1_t1 window_x334 1.0
 x334_v1_t1 bottleneck_x334 0.7225220446054662
 x335_v2_t1 obj 0.19762656954808488
 x335_v2_t1 one_v2 1.0
 x335_v2_t1 teammax_t1 1.0
 x335_v2_t1 teammin_t1 -1.0
 x335_v2_t1 slots_t1 -1.0
 x335_v2_t1 window_x335 1.0
 x335_v2_t1 bottleneck_x335 0.7988251711234704
 x336_v2_t1 obj 0.22876800852303894
 x336_v2_t1 one_v2 1.0
 x336_v2_t1 teammax_t1 1.0
 x336_v2_t1 teammin_t1 -1.0
 x336_v2_t1 slots_t1 -1.0
 x336_v2_t1 window_x336 1.0
 x336_v2_t1 bottleneck_x336 0.784370844042416
 x337_v2_t1 obj 0.21704451517451712
 x337_v2_t1 one_v2 1.0
 x337_v2_t1 teammax_t1 1.0
 x337_v2_t1 teammin_t1 -1.0
 x337_v2_t1 slots_t1 -1.0
 x337_v2_t1 window_x337 1.0
 x337_v2_t1 bottleneck_x337 0.7938903301468015
 x338_v2_t1 obj 0.22860744272056163
 x338_v2_t1 one_v2 1.0
 x338_v2_t1 teammax_t1 1.0
 x338_v2_t1 teammin_t1 -1.0
 x338_v2_t1 slots_t1 -1.0
 x338_v2_t1 window_x338 1.0
 x338_v2_t1 bottleneck_x338 0.7861894267344853
 x339_v2_t1 obj 0.21617271580548733
 x339_v2_t1 one_v2 1.0
 x339_v2_t1 teammax_t1 1.0
 x339_v2_t1 teammin_t1 -1.0
 x339_v2_t1 slots_t1 -1.0
 x339_v2_t1 window_x339 1.0
 x339_v2_t1 bottleneck_x339 0.7978113530661726
 x340_v3_t1 obj 0.21027027639445522
 x340_v3_t1 one_v3 1.0
 x340_v3_t1 teammax_t1 1.0
 x340_v3_t1 teammin_t1 -1.0
 x340_v3_t1 slots_t1 -1.0
 x340_v3_t1 window_x340 1.0
 x340_v3_t1 bottleneck_x340 0.7728200370848277
 x341_v3_t1 obj 0.2114048927503792
 x341_v3_t1 one_v3 1.0
 x341_v3_t1 teammax_t1 1.0
 x341_v3_t1 teammin_t1 -1.0
 x341_v3_t1 slots_t1 -1.0
 x341_v3_t1 window_x341 1.0
 x341_v3_t1 bottleneck_x341 0.7732016966212495
 x342_v3_t1 obj 0.2445150433846694
 x342_v3_t1 one_v3 1.0
 x342_v3_t1 teammax_t1 1.0
 x342_v3_t1 teammin_t1 -1.0
 x342_v3_t1 slots_t1 -1.0
 x342_v3_t1 window_x342 1.0
 x342_v3_t1 bottleneck_x342 0.7587473695401952
 x343_v3_t1 obj 0.24434432687054125
 x343_v3_t1 one_v3 1.0
 x343_v3_t1 teammax_t1 1.0
 x343_v3_t1 teammin_t1 -1.0
 x343_v3_t1 slots_t1 -1.0
 x343_v3_t1 window_x343 1.0
 x343_v3_t1 bottleneck_x343 0.7605659522322644
 x344_v3_t1 obj 0.23112349652980133
 x344_v3_t1 one_v3 1.0
 x344_v3_t1 teammax_t1 1.0
 x344_v3_t1 teammin_t1 -1.0
 x344_v3_t1 slots_t1 -1.0
 x344_v3_t1 window_x344 1.0
 x344_v3_t1 bottleneck_x344 0.7721878785639517
 x345_v4_t1 obj 0.6591934518841815
 x345_v4_t1 one_v4 1.0
 x345_v4_t1 teammax_t1 1.0
 x345_v4_t1 teammin_t1 -1.0
 x345_v4_t1 slots_t1 -1.0
 x345_v4_t1 window_x345 1.0
 x345_v4_t1 bottleneck_x345 0.6973376268014762
 x346_v4_t1 obj 0.6766875780987103
 x346_v4_t1 one_v4 1.0
 x346_v4_t1 teammax_t1 1.0
 x346_v4_t1 teammin_t1 -1.0
 x346_v4_t1 slots_t1 -1.0
 x346_v4_t1 window_x346 1.0
 x346_v4_t1 bottleneck_x346 0.7429923749939018
 x347_v4_t1 obj 1.0
 x347_v4_t1 one_v4 1.0
 x347_v4_t1 teammax_t1 1.0
 x347_v4_t1 teammin_t1 -1.0
 x347_v4_t1 slots_t1 -1.0
 x347_v4_t1 window_x347 1.0
 x347_v4_t1 bottleneck_x347 0.7781490888279573
 x348_v4_t1 obj 0.6591934518841815
 x348_v4_t1 one_v4 1.0
 x348_v4_t1 teammax_t1 1.0
 x348_v4_t1 teammin_t1 -1.0
 x348_v4_t1 slots_t1 -1.0
 x348_v4_t1 window_x348 1.0
 x348_v4_t1 bottleneck_x348 0.6973376268014762
 x349_v4_t1 obj 0.29080885268882256
 x349_v4_t1 one_v4 1.0
 x349_v4_t1 teammax_t1 1.0
 x349_v4_t1 teammin_t1 -1.0
 x349_v4_t1 slots_t1 -1.0
 x349_v4_t1 window_x349 1.0
 x349_v4_t1 bottleneck_x349 0.7431957301196596
 x350_v5_t1 obj 0.228094353311099
 x350_v5_t1 one_v5 1.0
 x350_v5_t1 teammax_t1 1.0
 x350_v5_t1 teammin_t1 -1.0
 x350_v5_t1 slots_t1 -1.0
 x350_v5_t1 window_x350 1.0
 x350_v5_t1 bottleneck_x350 0.7499673979865312
 x351_v5_t1 obj 0.24894102632070364
 x351_v5_t1 one_v5 1.0
 x351_v5_t1 teammax_t1 1.0
 x351_v5_t1 teammin_t1 -1.0
 x351_v5_t1 slots_t1 -1.0
 x351_v5_t1 window_x351 1.0
 x351_v5_t1 bottleneck_x351 0.7624554056674555
 x352_v5_t1 obj 0.22735931384757213
 x352_v5_t1 one_v5 1.0
 x352_v5_t1 teammax_t1 1.0
 x352_v5_t1 teammin_t1 -1.0
 x352_v5_t1 slots_t1 -1.0
 x352_v5_t1 window_x352 1.0
 x352_v5_t1 bottleneck_x352 0.7780333219001243
 x353_v5_t1 obj 0.22735931384757205
 x353_v5_t1 one_v5 1.0
 x353_v5_t1 teammax_t1 1.0
 x353_v5_t1 teammin_t1 -1.0
 x353_v5_t1 slots_t1 -1.0
 x353_v5_t1 window_x353 1.0
 x353_v5_t1 bottleneck_x353 0.7780333219001243
 x354_v5_t1 obj 0.24505240941603718
 x354_v5_t1 one_v5 1.0
 x354_v5_t1 teammax_t1 1.0
 x354_v5_t1 teammin_t1 -1.0
 x354_v5_t1 slots_t1 -1.0
 x354_v5_t1 window_x354 1.0
 x354_v5_t1 bottleneck_x354 0.7837831892245213
 x355_v6_t1 obj 0.25564724435585656
 x355_v6_t1 one_v6 1.0
 x355_v6_t1 teammax_t1 1.0
 x355_v6_t1 teammin_t1 -1.0
 x355_v6_t1 slots_t1 -1.0
 x355_v6_t1 window_x355 1.0
 x355_v6_t1 bottleneck_x355 0.6064212232493399
 x356_v6_t1 obj 0.2558147260954734
 x356_v6_t1 one_v6 1.0
 x356_v6_t1 teammax_t1 1.0
 x356_v6_t1 teammin_t1 -1.0
 x356_v6_t1 slots_t1 -1.0
 x356_v6_t1 window_x356 1.0
 x356_v6_t1 bottleneck_x356 0.6071659609315516
 x357_v6_t1 obj 0.2760877497223053
 x357_v6_t1 one_v6 1.0
 x357_v6_t1 teammax_t1 1.0
 x357_v6_t1 teammin_t1 -1.0
 x357_v6_t1 slots_t1 -1.0
 x357_v6_t1 window_x357 1.0
 x357_v6_t1 bottleneck_x357 0.6520759714417654
 x358_v6_t1 obj 0.27625523146192216
 x358_v6_t1 one_v6 1.0
 x358_v6_t1 teammax_t1 1.0
 x358_v6_t1 teammin_t1 -1.0
 x358_v6_t1 slots_t1 -1.0
 x358_v6_t1 window_x358 1.0
 x358_v6_t1 bottleneck_x358 0.6528207091239772
 x359_v6_t1 obj 0.194949567831364
 x359_v6_t1 one_v6 1.0
 x359_v6_t1 teammax_t1 1.0
 x359_v6_t1 teammin_t1 -1.0
 x359_v6_t1 slots_t1 -1.0
 x359_v6_t1 window_x359 1.0
 x359_v6_t1 bottleneck_x359 0.6855854815954098
 x360_v7_t1 obj 0.08734708252622249
 x360_v7_t1 one_v7 1.0
 x360_v7_t1 teammax_t1 1.0
 x360_v7_t1 teammin_t1 -1.0
 x360_v7_t1 slots_t1 -1.0
 x360_v7_t1 window_x360 1.0
 x360_v7_t1 bottleneck_x360 0.8561840806515255
 x361_v7_t1 obj 0.08715543947165298
 x361_v7_t1 one_v7 1.0
 x361_v7_t1 teammax_t1 1.0
 x361_v7_t1 teammin_t1 -1.0
 x361_v7_t1 slots_t1 -1.0
 x361_v7_t1 window_x361 1.0
 x361_v7_t1 bottleneck_x361 0.8580026633435949
 x362_v7_t1 obj 0.20004474005512735
 x362_v7_t1 one_v7 1.0
 x362_v7_t1 teammax_t1 1.0
 x362_v7_t1 teammin_t1 -1.0
 x362_v7_t1 slots_t1 -1.0
 x362_v7_t1 window_x362 1.0
 x362_v7_t1 bottleneck_x362 0.8012671442598096
 x363_v7_t1 obj 0.19985309700055784
 x363_v7_t1 one_v7 1.0
 x363_v7_t1 teammax_t1 1.0
 x363_v7_t1 teammin_t1 -1.0
 x363_v7_t1 slots_t1 -1.0
 x363_v7_t1 window_x363 1.0
 x363_v7_t1 bottleneck_x363 0.803085726951879
 x364_v7_t1 obj 0.18600405220385624
 x364_v7_t1 one_v7 1.0
 x364_v7_t1 teammax_t1 1.0
 x364_v7_t1 teammin_t1 -1.0
 x364_v7_t1 slots_t1 -1.0
 x364_v7_t1 window_x364 1.0
 x364_v7_t1 bottleneck_x364 0.8169951710756764
 x365_v8_t1 obj 0.1359674948807281
 x365_v8_t1 one_v8 1.0
 x365_v8_t1 teammax_t1 1.0
 x365_v8_t1 teammin_t1 -1.0
 x365_v8_t1 slots_t1 -1.0
 x365_v8_t1 window_x365 1.0
 x365_v8_t1 bottleneck_x365 0.7898604726414649
 x366_v8_t1 obj 0.13567044814614532
 x366_v8_t1 one_v8 1.0
 x366_v8_t1 teammax_t1 1.0
 x366_v8_t1 teammin_t1 -1.0
 x366_v8_t1 slots_t1 -1.0
 x366_v8_t1 window_x366 1.0
 x366_v8_t1 bottleneck_x366 0.7916790553335342
 x367_v8_t1 obj 0.6875753430005522
 x367_v8_t1 one_v8 1.0
 x367_v8_t1 teammax_t1 1.0
 x367_v8_t1 teammin_t1 -1.0
 x367_v8_t1 slots_t1 -1.0
 x367_v8_t1 window_x367 1.0
 x367_v8_t1 bottleneck_x367 0.7083473236537935
 x368_v8_t1 obj 0.6872782962659693
 x368_v8_t1 one_v8 1.0
 x368_v8_t1 teammax_t1 1.0
 x368_v8_t1 teammin_t1 -1.0
 x368_v8_t1 slots_t1 -1.0
 x368_v8_t1 window_x368 1.0
 x368_v8_t1 bottleneck_x368 0.7101659063458629
 x369_v8_t1 obj 0.6875753430005522
 x369_v8_t1 one_v8 1.0
 x369_v8_t1 teammax_t1 1.0
 x369_v8_t1 teammin_t1 -1.0
 x369_v8_t1 slots_t1 -1.0
 x369_v8_t1 window_x369 1.0
 x369_v8_t1 bottleneck_x369 0.7083473236537935
 x370_v0_t2 obj 0.06252369449363439
 x370_v0_t2 one_v0 1.0
 x370_v0_t2 teammax_t2 1.0
 x370_v0_t2 teammin_t2 -1.0
 x370_v0_t2 slots_t2 -1.0
 x370_v0_t2 window_x370 1.0
 x370_v0_t2 bottleneck_x370 0.7956536782876312
 x371_v0_t2 obj 0.06350896862409568
 x371_v0_t2 one_v0 1.0
 x371_v0_t2 teammax_t2 1.0
 x371_v0_t2 teammin_t2 -1.0
 x371_v0_t2 slots_t2 -1.0
 x371_v0_t2 window_x371 1.0
 x371_v0_t2 bottleneck_x371 0.8238906592876309
 x372_v0_t2 obj 0.06931482716409063
 x372_v0_t2 one_v0 1.0
 x372_v0_t2 teammax_t2 1.0
 x372_v0_t2 teammin_t2 -1.0
 x372_v0_t2 slots_t2 -1.0
 x372_v0_t2 window_x372 1.0
 x372_v0_t2 bottleneck_x372 0.8317207799962746
 x373_v0_t2 obj 0.17385506989790392
 x373_v0_t2 one_v0 1.0
 x373_v0_t2 teammax_t2 1.0
 x373_v0_t2 teammin_t2 -1.0
 x373_v0_t2 slots_t2 -1.0
 x373_v0_t2 window_x373 1.0
 x373_v0_t2 bottleneck_x373 0.7826153844380969
 x374_v0_t2 obj 0.07030010129455186
 x374_v0_t2 one_v0 1.0
 x374_v0_t2 teammax_t2 1.0
 x374_v0_t2 teammin_t2 -1.0
 x374_v0_t2 slots_t2 -1.0
 x374_v0_t2 window_x374 1.0
 x374_v0_t2 bottleneck_x374 0.8599577609962743
 x375_v1_t2 obj 0.24446719700305372
 x375_v1_t2 one_v1 1.0
 x375_v1_t2 teammax_t2 1.0
 x375_v1_t2 teammin_t2 -1.0
 x375_v1_t2 slots_t2 -1.0
 x375_v1_t2 window_x375 1.0
 x375_v1_t2 bottleneck_x375 0.6092638314814907
 x376_v1_t2 obj 0.268973444829559
 x376_v1_t2 one_v1 1.0
 x376_v1_t2 teammax_t2 1.0
 x376_v1_t2 teammin_t2 -1.0
 x376_v1_t2 slots_t2 -1.0
 x376_v1_t2 window_x376 1.0
 x376_v1_t2 bottleneck_x376 0.6159943116467703
 x377_v1_t2 obj 0.24744193678773335
 x377_v1_t2 one_v1 1.0
 x377_v1_t2 teammax_t2 1.0
 x377_v1_t2 teammin_t2 -1.0
 x377_v1_t2 slots_t2 -1.0
 x377_v1_t2 window_x377 1.0
 x377_v1_t2 bottleneck_x377 0.650866617718718
 x378_v1_t2 obj 0.2719481846142387
 x378_v1_t2 one_v1 1.0
 x378_v1_t2 teammax_t2 1.0
 x378_v1_t2 teammin_t2 -1.0
 x378_v1_t2 slots_t2 -1.0
 x378_v1_t2 window_x378 1.0
 x378_v1_t2 bottleneck_x378 0.6575970978839977
 x379_v1_t2 obj 0.35856902116528877
 x379_v1_t2 one_v1 1.0
 x379_v1_t2 teammax_t2 1.0
 x379_v1_t2 teammin_t2 -1.0
 x379_v1_t2 slots_t2 -1.0
 x379_v1_t2 window_x379 1.0
 x379_v1_t2 bottleneck_x379 0.6724606066533436
 x380_v2_t2 obj 0.21680872802521442
 x380_v2_t2 one_v2 1.0
 x380_v2_t2 teammax_t2 1.0
 x380_v2_t2 teammin_t2 -1.0
 x380_v2_t2 slots_t2 -1.0
 x380_v2_t2 window_x380 1.0
 x380_v2_t2 bottleneck_x380 0.6687179264814839
 x381_v2_t2 obj 0.21777269893123338
 x381_v2_t2 one_v2 1.0
 x381_v2_t2 teammax_t2 1.0
 x381_v2_t2 teammin_t2 -1.0
 x381_v2_t2 slots_t2 -1.0
 x381_v2_t2 window_x381 1.0
 x381_v2_t2 bottleneck_x381 0.6969549074814836
 x382_v2_t2 obj 0.2038523830570923
 x382_v2_t2 one_v2 1.0
 x382_v2_t2 teammax_t2 1.0
 x382_v2_t2 teammin_t2 -1.0
 x382_v2_t2 slots_t2 -1.0
 x382_v2_t2 window_x382 1.0
 x382_v2_t2 bottleneck_x382 0.7278225816147986
 x383_v2_t2 obj 0.06799222480673957
 x383_v2_t2 one_v2 1.0
 x383_v2_t2 teammax_t2 1.0
 x383_v2_t2 teammin_t2 -1.0
 x383_v2_t2 slots_t2 -1.0
 x383_v2_t2 window_x383 1.0
 x383_v2_t2 bottleneck_x383 0.833020626058386
 x384_v2_t2 obj 0.22327032868352456
 x384_v2_t2 one_v2 1.0
 x384_v2_t2 teammax_t2 1.0
 x384_v2_t2 teammin_t2 -1.0
 x384_v2_t2 slots_t2 -1.0
 x384_v2_t2 window_x384 1.0
 x384_v2_t2 bottleneck_x384 0.7228877406381299
 x385_v3_t2 obj 0.2317997164185916
 x385_v3_t2 one_v3 1.0
 x385_v3_t2 teammax_t2 1.0
 x385_v3_t2 teammin_t2 -1.0
 x385_v3_t2 slots_t2 -1.0
 x385_v3_t2 window_x385 1.0
 x385_v3_t2 bottleneck_x385 0.6430944519792631
 x386_v3_t2 obj 0.23282462801407156
 x386_v3_t2 one_v3 1.0
 x386_v3_t2 teammax_t2 1.0
 x386_v3_t2 teammin_t2 -1.0
 x386_v3_t2 slots_t2 -1.0
 x386_v3_t2 window_x386 1.0
 x386_v3_t2 bottleneck_x386 0.6713314329792627
 x387_v3_t2 obj 0.2168896758149516
 x387_v3_t2 one_v3 1.0
 x387_v3_t2 teammax_t2 1.0
 x387_v3_t2 teammin_t2 -1.0
 x387_v3_t2 slots_t2 -1.0
 x387_v3_t2 window_x387 1.0
 x387_v3_t2 bottleneck_x387 0.701817447576156
 x388_v3_t2 obj 0.2180242921708756
 x388_v3_t2 one_v3 1.0
 x388_v3_t2 teammax_t2 1.0
 x388_v3_t2 teammin_t2 -1.0
 x388_v3_t2 slots_t2 -1.0
 x388_v3_t2 window_x388 1.0
 x388_v3_t2 bottleneck_x388 0.7021991071125777
 x389_v3_t2 obj 0.23774289595029774
 x389_v3_t2 one_v3 1.0
 x389_v3_t2 teammax_t2 1.0
 x389_v3_t2 teammin_t2 -1.0
 x389_v3_t2 slots_t2 -1.0
 x389_v3_t2 window_x389 1.0
 x389_v3_t2 bottleneck_x389 0.70118528905528
 x390_v4_t2 obj 0.5405039594646052
 x390_v4_t2 one_v4 1.0
 x390_v4_t2 teammax_t2 1.0
 x390_v4_t2 teammin_t2 -1.0
 x390_v4_t2 slots_t2 -1.0
 x390_v4_t2 window_x390 1.0
 x390_v4_t2 bottleneck_x390 0.6318018060202835
 x391_v4_t2 obj 0.9644550160433596
 x391_v4_t2 one_v4 1.0
 x391_v4_t2 teammax_t2 1.0
 x391_v4_t2 teammin_t2 -1.0
 x391_v4_t2 slots_t2 -1.0
 x391_v4_t2 window_x391 1.0
 x391_v4_t2 bottleneck_x391 0.6872417295143441
 x392_v4_t2 obj 0.5402345640915501
 x392_v4_t2 one_v4 1.0
 x392_v4_t2 teammax_t2 1.0
 x392_v4_t2 teammin_t2 -1.0
 x392_v4_t2 slots_t2 -1.0
 x392_v4_t2 window_x392 1.0
 x392_v4_t2 bottleneck_x392 0.6602480807126121
 x393_v4_t2 obj 0.6469529584244598
 x393_v4_t2 one_v4 1.0
 x393_v4_t2 teammax_t2 1.0
 x393_v4_t2 teammin_t2 -1.0
 x393_v4_t2 slots_t2 -1.0
 x393_v4_t2 window_x393 1.0
 x393_v4_t2 bottleneck_x393 0.6677584006988636
 x394_v4_t2 obj 0.9660616342200578
 x394_v4_t2 one_v4 1.0
 x394_v4_t2 teammax_t2 1.0
 x394_v4_t2 teammin_t2 -1.0
 x394_v4_t2 slots_t2 -1.0
 x394_v4_t2 window_x394 1.0
 x394_v4_t2 bottleneck_x394 0.7154787105143438
 x395_v5_t2 obj 0.2190363881509051
 x395_v5_t2 one_v5 1.0
 x395_v5_t2 teammax_t2 1.0
 x395_v5_t2 teammin_t2 -1.0
 x395_v5_t2 slots_t2 -1.0
 x395_v5_t2 window_x395 1.0
 x395_v5_t2 bottleneck_x395 0.7203881718839187
 x396_v5_t2 obj 0.25273091274381315
 x396_v5_t2 one_v5 1.0
 x396_v5_t2 teammax_t2 1.0
 x396_v5_t2 teammin_t2 -1.0
 x396_v5_t2 slots_t2 -1.0
 x396_v5_t2 window_x396 1.0
 x396_v5_t2 bottleneck_x396 0.7127805997158496
 x397_v5_t2 obj 0.25233400757889685
 x397_v5_t2 one_v5 1.0
 x397_v5_t2 teammax_t2 1.0
 x397_v5_t2 teammin_t2 -1.0
 x397_v5_t2 slots_t2 -1.0
 x397_v5_t2 window_x397 1.0
 x397_v5_t2 bottleneck_x397 0.7139674355370748
 x398_v5_t2 obj 0.23988306116050967
 x398_v5_t2 one_v5 1.0
 x398_v5_t2 teammax_t2 1.0
 x398_v5_t2 teammin_t2 -1.0
 x398_v5_t2 slots_t2 -1.0
 x398_v5_t2 window_x398 1.0
 x398_v5_t2 bottleneck_x398 0.732876179564843
 x399_v5_t2 obj 0.21830134868737816
 x399_v5_t2 one_v5 1.0
 x399_v5_t2 teammax_t2 1.0
 x399_v5_t2 teammin_t2 -1.0
 x399_v5_t2 slots_t2 -1.0
 x399_v5_t2 window_x399 1.0
 x399_v5_t2 bottleneck_x399 0.7484540957975118
 x400_v6_t2 obj 0.2677711969786605
 x400_v6_t2 one_v6 1.0
 x400_v6_t2 teammax_t2 1.0
 x400_v6_t2 teammin_t2 -1.0
 x400_v6_t2 slots_t2 -1.0
 x400_v6_t2 window_x400 1.0
 x400_v6_t2 bottleneck_x400 0.535418633740668
 x401_v6_t2 obj 0.26793867871827737
 x401_v6_t2 one_v6 1.0
 x401_v6_t2 teammax_t2 1.0
 x401_v6_t2 teammin_t2 -1.0
 x401_v6_t2 slots_t2 -1.0
 x401_v6_t2 window_x401 1.0
 x401_v6_t2 bottleneck_x401 0.5361633714228798
 x402_v6_t2 obj 0.12917406402411402
 x402_v6_t2 one_v6 1.0
 x402_v6_t2 teammax_t2 1.0
 x402_v6_t2 teammin_t2 -1.0
 x402_v6_t2 slots_t2 -1.0
 x402_v6_t2 window_x402 1.0
 x402_v6_t2 bottleneck_x402 0.6128908166826418
 x403_v6_t2 obj 0.1293415457637308
 x403_v6_t2 one_v6 1.0
 x403_v6_t2 teammax_t2 1.0
 x403_v6_t2 teammin_t2 -1.0
 x403_v6_t2 slots_t2 -1.0
 x403_v6_t2 window_x403 1.0
 x403_v6_t2 bottleneck_x403 0.6136355543648537
 x404_v6_t2 obj 0.2674564297533012
 x404_v6_t2 one_v6 1.0
 x404_v6_t2 teammax_t2 1.0
 x404_v6_t2 teammin_t2 -1.0
 x404_v6_t2 slots_t2 -1.0
 x404_v6_t2 window_x404 1.0
 x404_v6_t2 bottleneck_x404 0.5638649084329965
 x405_v7_t2 obj 0.07307310257720635
 x405_v7_t2 one_v7 1.0
 x405_v7_t2 teammax_t2 1.0
 x405_v7_t2 teammin_t2 -1.0
 x405_v7_t2 slots_t2 -1.0
 x405_v7_t2 window_x405 1.0
 x405_v7_t2 bottleneck_x405 0.7405311630905934
 x406_v7_t2 obj 0.18577076010611118
 x406_v7_t2 one_v7 1.0
 x406_v7_t2 teammax_t2 1.0
 x406_v7_t2 teammin_t2 -1.0
 x406_v7_t2 slots_t2 -1.0
 x406_v7_t2 window_x406 1.0
 x406_v7_t2 bottleneck_x406 0.6856142266988776
 x407_v7_t2 obj 0.07422364849729342
 x407_v7_t2 one_v7 1.0
 x407_v7_t2 teammax_t2 1.0
 x407_v7_t2 teammin_t2 -1.0
 x407_v7_t2 slots_t2 -1.0
 x407_v7_t2 window_x407 1.0
 x407_v7_t2 bottleneck_x407 0.7687681440905931
 x408_v7_t2 obj 0.08100339298593268
 x408_v7_t2 one_v7 1.0
 x408_v7_t2 teammax_t2 1.0
 x408_v7_t2 teammin_t2 -1.0
 x408_v7_t2 slots_t2 -1.0
 x408_v7_t2 window_x408 1.0
 x408_v7_t2 bottleneck_x408 0.7765982647992367
 x409_v7_t2 obj 0.18692130602619825
 x409_v7_t2 one_v7 1.0
 x409_v7_t2 teammax_t2 1.0
 x409_v7_t2 teammin_t2 -1.0
 x409_v7_t2 slots_t2 -1.0
 x409_v7_t2 window_x409 1.0
 x409_v7_t2 bottleneck_x409 0.7138512076988772
 x410_v8_t2 obj 0.11384282595975305
 x410_v8_t2 one_v8 1.0
 x410_v8_t2 teammax_t2 1.0
 x410_v8_t2 teammin_t2 -1.0
 x410_v8_t2 slots_t2 -1.0
 x410_v8_t2 window_x410 1.0
 x410_v8_t2 bottleneck_x410 0.6742075550805328
 x411_v8_t2 obj 0.115626172135888
 x411_v8_t2 one_v8 1.0
 x411_v8_t2 teammax_t2 1.0
 x411_v8_t2 teammin_t2 -1.0
 x411_v8_t2 slots_t2 -1.0
 x411_v8_t2 window_x411 1.0
 x411_v8_t2 bottleneck_x411 0.7024445360805325
 x412_v8_t2 obj 0.6654506740795768
 x412_v8_t2 one_v8 1.0
 x412_v8_t2 teammax_t2 1.0
 x412_v8_t2 teammin_t2 -1.0
 x412_v8_t2 slots_t2 -1.0
 x412_v8_t2 window_x412 1.0
 x412_v8_t2 bottleneck_x412 0.5926944060928615
 x413_v8_t2 obj 0.6654506740795768
 x413_v8_t2 one_v8 1.0
 x413_v8_t2 teammax_t2 1.0
 x413_v8_t2 teammin_t2 -1.0
 x413_v8_t2 slots_t2 -1.0
 x413_v8_t2 window_x413 1.0
 x413_v8_t2 bottleneck_x413 0.5926944060928615
 x414_v8_t2 obj 0.6654506740795768
 x414_v8_t2 one_v8 1.0
 x414_v8_t2 teammax_t2 1.0
 x414_v8_t2 teammin_t2 -1.0
 x414_v8_t2 slots_t2 -1.0
 x414_v8_t2 window_x414 1.0
 x414_v8_t2 bottleneck_x414 0.5926944060928615
 x415_v0_t3 obj 0.058884805822767415
 x415_v0_t3 one_v0 1.0
 x415_v0_t3 teammax_t3 1.0
 x415_v0_t3 teammin_t3 -1.0
 x415_v0_t3 slots_t3 -1.0
 x415_v0_t3 window_x415 1.0
 x415_v0_t3 bottleneck_x415 0.7233694193595234
 x416_v0_t3 obj 0.06071954685133698
 x416_v0_t3 one_v0 1.0
 x416_v0_t3 teammax_t3 1.0
 x416_v0_t3 teammin_t3 -1.0
 x416_v0_t3 slots_t3 -1.0
 x416_v0_t3 window_x416 1.0
 x416_v0_t3 bottleneck_x416 0.7552010301604078
 x417_v0_t3 obj 0.06567593849322356
 x417_v0_t3 one_v0 1.0
 x417_v0_t3 teammax_t3 1.0
 x417_v0_t3 teammin_t3 -1.0
 x417_v0_t3 slots_t3 -1.0
 x417_v0_t3 window_x417 1.0
 x417_v0_t3 bottleneck_x417 0.7594365210681668
 x418_v0_t3 obj 0.1702161812270369
 x418_v0_t3 one_v0 1.0
 x418_v0_t3 teammax_t3 1.0
 x418_v0_t3 teammin_t3 -1.0
 x418_v0_t3 slots_t3 -1.0
 x418_v0_t3 window_x418 1.0
 x418_v0_t3 bottleneck_x418 0.710331125509989
 x419_v0_t3 obj 0.06751067952179321
 x419_v0_t3 one_v0 1.0
 x419_v0_t3 teammax_t3 1.0
 x419_v0_t3 teammin_t3 -1.0
 x419_v0_t3 slots_t3 -1.0
 x419_v0_t3 window_x419 1.0
 x419_v0_t3 bottleneck_x419 0.7912681318690512
 x420_v1_t3 obj 0.35230930117132436
 x420_v1_t3 one_v1 1.0
 x420_v1_t3 teammax_t3 1.0
 x420_v1_t3 teammin_t3 -1.0
 x420_v1_t3 slots_t3 -1.0
 x420_v1_t3 window_x420 1.0
 x420_v1_t3 bottleneck_x420 0.6295122984800083
 x421_v1_t3 obj 0.46430377739532114
 x421_v1_t3 one_v1 1.0
 x421_v1_t3 teammax_t3 1.0
 x421_v1_t3 teammin_t3 -1.0
 x421_v1_t3 slots_t3 -1.0
 x421_v1_t3 window_x421 1.0
 x421_v1_t3 bottleneck_x421 0.5823010554111366
 x422_v1_t3 obj 0.35609690878334743
 x422_v1_t3 one_v1 1.0
 x422_v1_t3 teammax_t3 1.0
 x422_v1_t3 teammin_t3 -1.0
 x422_v1_t3 slots_t3 -1.0
 x422_v1_t3 window_x422 1.0
 x422_v1_t3 bottleneck_x422 0.6395406477246666
 x423_v1_t3 obj 0.4683338492238112
 x423_v1_t3 one_v1 1.0
 x423_v1_t3 teammax_t3 1.0
 x423_v1_t3 teammin_t3 -1.0
 x423_v1_t3 slots_t3 -1.0
 x423_v1_t3 window_x423 1.0
 x423_v1_t3 bottleneck_x423 0.593007426766179
 x424_v1_t3 obj 0.35517422488276523
 x424_v1_t3 one_v1 1.0
 x424_v1_t3 teammax_t3 1.0
 x424_v1_t3 teammin_t3 -1.0
 x424_v1_t3 slots_t3 -1.0
 x424_v1_t3 window_x424 1.0
 x424_v1_t3 bottleneck_x424 0.6604542332184489
 x425_v2_t3 obj 0.21324851802831213
 x425_v2_t3 one_v2 1.0
 x425_v2_t3 teammax_t3 1.0
 x425_v2_t3 teammin_t3 -1.0
 x425_v2_t3 slots_t3 -1.0
 x425_v2_t3 window_x425 1.0
 x425_v2_t3 bottleneck_x425 0.596433667553376
 x426_v2_t3 obj 0.21504358898058837
 x426_v2_t3 one_v2 1.0
 x426_v2_t3 teammax_t3 1.0
 x426_v2_t3 teammin_t3 -1.0
 x426_v2_t3 slots_t3 -1.0
 x426_v2_t3 window_x426 1.0
 x426_v2_t3 bottleneck_x426 0.6282652783542605
 x427_v2_t3 obj 0.06478295532327367
 x427_v2_t3 one_v2 1.0
 x427_v2_t3 teammax_t3 1.0
 x427_v2_t3 teammin_t3 -1.0
 x427_v2_t3 slots_t3 -1.0
 x427_v2_t3 window_x427 1.0
 x427_v2_t3 bottleneck_x427 0.7603233834457601
 x428_v2_t3 obj 0.12912067235380126
 x428_v2_t3 one_v2 1.0
 x428_v2_t3 teammax_t3 1.0
 x428_v2_t3 teammin_t3 -1.0
 x428_v2_t3 slots_t3 -1.0
 x428_v2_t3 window_x428 1.0
 x428_v2_t3 bottleneck_x428 0.7330105056286647
 x429_v2_t3 obj 0.2002995690064639
 x429_v2_t3 one_v2 1.0
 x429_v2_t3 teammax_t3 1.0
 x429_v2_t3 teammin_t3 -1.0
 x429_v2_t3 slots_t3 -1.0
 x429_v2_t3 window_x429 1.0
 x429_v2_t3 bottleneck_x429 0.6848742734414632
 x430_v3_t3 obj 0.22801443567475874
 x430_v3_t3 one_v3 1.0
 x430_v3_t3 teammax_t3 1.0
 x430_v3_t3 teammin_t3 -1.0
 x430_v3_t3 slots_t3 -1.0
 x430_v3_t3 window_x430 1.0
 x430_v3_t3 bottleneck_x430 0.5708101930511552
 x431_v3_t3 obj 0.22992298812401796
 x431_v3_t3 one_v3 1.0
 x431_v3_t3 teammax_t3 1.0
 x431_v3_t3 teammin_t3 -1.0
 x431_v3_t3 slots_t3 -1.0
 x431_v3_t3 window_x431 1.0
 x431_v3_t3 bottleneck_x431 0.6026418038520397
 x432_v3_t3 obj 0.13743354661892376
 x432_v3_t3 one_v3 1.0
 x432_v3_t3 teammax_t3 1.0
 x432_v3_t3 teammin_t3 -1.0
 x432_v3_t3 slots_t3 -1.0
 x432_v3_t3 window_x432 1.0
 x432_v3_t3 bottleneck_x432 0.7070053715900222
 x433_v3_t3 obj 0.13856816297484778
 x433_v3_t3 one_v3 1.0
 x433_v3_t3 teammax_t3 1.0
 x433_v3_t3 teammin_t3 -1.0
 x433_v3_t3 slots_t3 -1.0
 x433_v3_t3 window_x433 1.0
 x433_v3_t3 bottleneck_x433 0.7073870311264437
 x434_v3_t3 obj 0.2131122585772145
 x434_v3_t3 one_v3 1.0
 x434_v3_t3 teammax_t3 1.0
 x434_v3_t3 teammin_t3 -1.0
 x434_v3_t3 slots_t3 -1.0
 x434_v3_t3 window_x434 1.0
 x434_v3_t3 bottleneck_x434 0.6588691394028207
 x435_v4_t3 obj 0.9585213327151896
 x435_v4_t3 one_v4 1.0
 x435_v4_t3 teammax_t3 1.0
 x435_v4_t3 teammin_t3 -1.0
 x435_v4_t3 slots_t3 -1.0
 x435_v4_t3 window_x435 1.0
 x435_v4_t3 bottleneck_x435 0.6149574705862363
 x436_v4_t3 obj 0.5345826027135576
 x436_v4_t3 one_v4 1.0
 x436_v4_t3 teammax_t3 1.0
 x436_v4_t3 teammin_t3 -1.0
 x436_v4_t3 slots_t3 -1.0
 x436_v4_t3 window_x436 1.0
 x436_v4_t3 bottleneck_x436 0.5888534978469481
 x437_v4_t3 obj 0.9615131176356492
 x437_v4_t3 one_v4 1.0
 x437_v4_t3 teammax_t3 1.0
 x437_v4_t3 teammin_t3 -1.0
 x437_v4_t3 slots_t3 -1.0
 x437_v4_t3 window_x437 1.0
 x437_v4_t3 bottleneck_x437 0.6467890813871207
 x438_v4_t3 obj 0.5372926656838403
 x438_v4_t3 one_v4 1.0
 x438_v4_t3 teammax_t3 1.0
 x438_v4_t3 teammin_t3 -1.0
 x438_v4_t3 slots_t3 -1.0
 x438_v4_t3 window_x438 1.0
 x438_v4_t3 bottleneck_x438 0.6197954325853886
 x439_v4_t3 obj 0.9585213327151896
 x439_v4_t3 one_v4 1.0
 x439_v4_t3 teammax_t3 1.0
 x439_v4_t3 teammin_t3 -1.0
 x439_v4_t3 slots_t3 -1.0
 x439_v4_t3 window_x439 1.0
 x439_v4_t3 bottleneck_x439 0.6149574705862363
 x440_v5_t3 obj 0.16049438988903822
 x440_v5_t3 one_v5 1.0
 x440_v5_t3 teammax_t3 1.0
 x440_v5_t3 teammin_t3 -1.0
 x440_v5_t3 slots_t3 -1.0
 x440_v5_t3 window_x440 1.0
 x440_v5_t3 bottleneck_x440 0.7176531656957926
 x441_v5_t3 obj 0.16009748472412189
 x441_v5_t3 one_v5 1.0
 x441_v5_t3 teammax_t3 1.0
 x441_v5_t3 teammin_t3 -1.0
 x441_v5_t3 slots_t3 -1.0
 x441_v5_t3 window_x441 1.0
 x441_v5_t3 bottleneck_x441 0.7188400015170178
 x442_v5_t3 obj 0.24875328262201732
 x442_v5_t3 one_v5 1.0
 x442_v5_t3 teammax_t3 1.0
 x442_v5_t3 teammin_t3 -1.0
 x442_v5_t3 slots_t3 -1.0
 x442_v5_t3 window_x442 1.0
 x442_v5_t3 bottleneck_x442 0.6697947145473974
 x443_v5_t3 obj 0.248356377457101
 x443_v5_t3 one_v5 1.0
 x443_v5_t3 teammax_t3 1.0
 x443_v5_t3 teammin_t3 -1.0
 x443_v5_t3 slots_t3 -1.0
 x443_v5_t3 window_x443 1.0
 x443_v5_t3 bottleneck_x443 0.6709815503686225
 x444_v5_t3 obj 0.15926256597439759
 x444_v5_t3 one_v5 1.0
 x444_v5_t3 teammax_t3 1.0
 x444_v5_t3 teammin_t3 -1.0
 x444_v5_t3 slots_t3 -1.0
 x444_v5_t3 window_x444 1.0
 x444_v5_t3 bottleneck_x444 0.7160308150123051
 x445_v6_t3 obj 0.12224102350383059
 x445_v6_t3 one_v6 1.0
 x445_v6_t3 teammax_t3 1.0
 x445_v6_t3 teammin_t3 -1.0
 x445_v6_t3 slots_t3 -1.0
 x445_v6_t3 window_x445 1.0
 x445_v6_t3 bottleneck_x445 0.5406065577545339
 x446_v6_t3 obj 0.12240850524344726
 x446_v6_t3 one_v6 1.0
 x446_v6_t3 teammax_t3 1.0
 x446_v6_t3 teammin_t3 -1.0
 x446_v6_t3 slots_t3 -1.0
 x446_v6_t3 window_x446 1.0
 x446_v6_t3 bottleneck_x446 0.5413512954367458
 x447_v6_t3 obj 0.2608525590905946
 x447_v6_t3 one_v6 1.0
 x447_v6_t3 teammax_t3 1.0
 x447_v6_t3 teammin_t3 -1.0
 x447_v6_t3 slots_t3 -1.0
 x447_v6_t3 window_x447 1.0
 x447_v6_t3 bottleneck_x447 0.4924703255673326
 x448_v6_t3 obj 0.2616582101049158
 x448_v6_t3 one_v6 1.0
 x448_v6_t3 teammax_t3 1.0
 x448_v6_t3 teammin_t3 -1.0
 x448_v6_t3 slots_t3 -1.0
 x448_v6_t3 window_x448 1.0
 x448_v6_t3 bottleneck_x448 0.4931774862544276
 x449_v6_t3 obj 0.12573668798984214
 x449_v6_t3 one_v6 1.0
 x449_v6_t3 teammax_t3 1.0
 x449_v6_t3 teammin_t3 -1.0
 x449_v6_t3 slots_t3 -1.0
 x449_v6_t3 window_x449 1.0
 x449_v6_t3 bottleneck_x449 0.5724381685554184
 x450_v7_t3 obj 0.06882381967767782
 x450_v7_t3 one_v7 1.0
 x450_v7_t3 teammax_t3 1.0
 x450_v7_t3 teammin_t3 -1.0
 x450_v7_t3 slots_t3 -1.0
 x450_v7_t3 window_x450 1.0
 x450_v7_t3 bottleneck_x450 0.6682469041624854
 x451_v7_t3 obj 0.18152147720658263
 x451_v7_t3 one_v7 1.0
 x451_v7_t3 teammax_t3 1.0
 x451_v7_t3 teammin_t3 -1.0
 x451_v7_t3 slots_t3 -1.0
 x451_v7_t3 window_x451 1.0
 x451_v7_t3 bottleneck_x451 0.6133299677707698
 x452_v7_t3 obj 0.07096632371749133
 x452_v7_t3 one_v7 1.0
 x452_v7_t3 teammax_t3 1.0
 x452_v7_t3 teammin_t3 -1.0
 x452_v7_t3 slots_t3 -1.0
 x452_v7_t3 window_x452 1.0
 x452_v7_t3 bottleneck_x452 0.70007851496337
 x453_v7_t3 obj 0.07669586971557542
 x453_v7_t3 one_v7 1.0
 x453_v7_t3 teammax_t3 1.0
 x453_v7_t3 teammin_t3 -1.0
 x453_v7_t3 slots_t3 -1.0
 x453_v7_t3 window_x453 1.0
 x453_v7_t3 bottleneck_x453 0.7039705162218604
 x454_v7_t3 obj 0.18366398124639616
 x454_v7_t3 one_v7 1.0
 x454_v7_t3 teammax_t3 1.0
 x454_v7_t3 teammin_t3 -1.0
 x454_v7_t3 slots_t3 -1.0
 x454_v7_t3 window_x454 1.0
 x454_v7_t3 bottleneck_x454 0.6451615785716541
 x455_v8_t3 obj 0.10725643746548383
 x455_v8_t3 one_v8 1.0
 x455_v8_t3 teammax_t3 1.0
 x455_v8_t3 teammin_t3 -1.0
 x455_v8_t3 slots_t3 -1.0
 x455_v8_t3 window_x455 1.0
 x455_v8_t3 bottleneck_x455 0.6019232961524248
 x456_v8_t3 obj 0.11057731872719474
 x456_v8_t3 one_v8 1.0
 x456_v8_t3 teammax_t3 1.0
 x456_v8_t3 teammin_t3 -1.0
 x456_v8_t3 slots_t3 -1.0
 x456_v8_t3 window_x456 1.0
 x456_v8_t3 bottleneck_x456 0.6337549069533094
 x457_v8_t3 obj 0.6588642855853077
 x457_v8_t3 one_v8 1.0
 x457_v8_t3 teammax_t3 1.0
 x457_v8_t3 teammin_t3 -1.0
 x457_v8_t3 slots_t3 -1.0
 x457_v8_t3 window_x457 1.0
 x457_v8_t3 bottleneck_x457 0.5204101471647535
 x458_v8_t3 obj 0.6588642855853077
 x458_v8_t3 one_v8 1.0
 x458_v8_t3 teammax_t3 1.0
 x458_v8_t3 teammin_t3 -1.0
 x458_v8_t3 slots_t3 -1.0
 x458_v8_t3 window_x458 1.0
 x458_v8_t3 bottleneck_x458 0.5204101471647535
 x459_v8_t3 obj 0.6588642855853077
 x459_v8_t3 one_v8 1.0
 x459_v8_t3 teammax_t3 1.0
 x459_v8_t3 teammin_t3 -1.0
 x459_v8_t3 slots_t3 -1.0
 x459_v8_t3 window_x459 1.0
 x459_v8_t3 bottleneck_x459 0.5204101471647535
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
