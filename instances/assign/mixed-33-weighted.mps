NAME mixed-33-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.31856414950668066
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.5309167814542495
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.382366553612943
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.3413222296447209
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.32966205273349086
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.5714355786380054
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v1_t0 obj 1.021726861074745
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v1_t0 obj 1.0811489726771901
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 1.050538828759875
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 1.5800284611035555
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 1.6799901488886013
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v2_t0 obj 0.6668803684663047
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x12_v2_t0 obj 0.6595060491255936
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x13_v2_t0 obj 0.705634818747748
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x14_v2_t0 obj 0.6850954400004731
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v2_t0 obj 0.7043730251849099
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.8232806346769544
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.7369267941503981
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v3_t0 obj 0.9622230297561949
 x18_v3_t0 one_v3 1.0
 x18_v3_t0 teammax_t0 1.0
 x18_v3_t0 teammin_t0 -1.0
 x18_v3_t0 slots_t0 -1.0
 x18_v3_t0 window_x18 1.0
 x19_v3_t0 obj 0.8036984889571372
 x19_v3_t0 one_v3 1.0
 x19_v3_t0 teammax_t0 1.0
 x19_v3_t0 teammin_t0 -1.0
 x19_v3_t0 slots_t0 -1.0
 x19_v3_t0 window_x19 1.0
 x20_v3_t0 obj 1.0200141248623078
 x20_v3_t0 one_v3 1.0
 x20_v3_t0 teammax_t0 1.0
 x20_v3_t0 teammin_t0 -1.0
 x20_v3_t0 slots_t0 -1.0
 x20_v3_t0 window_x20 1.0
 x21_v3_t0 obj 0.9781612043220392
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x22_v3_t0 obj 0.9719522333492256
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x23_v3_t0 obj 0.9924743081302589
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x24_v3_t0 obj 1.0381466819500118
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v4_t0 obj 0.8324955519160662
 x25_v4_t0 one_v4 1.0
 x25_v4_t0 teammax_t0 1.0
 x25_v4_t0 teammin_t0 -1.0
 x25_v4_t0 slots_t0 -1.0
 x25_v4_t0 window_x25 1.0
 x26_v4_t0 obj 0.8581151625700552
 x26_v4_t0 one_v4 1.0
 x26_v4_t0 teammax_t0 1.0
 x26_v4_t0 teammin_t0 -1.0
 x26_v4_t0 slots_t0 -1.0
 x26_v4_t0 window_x26 1.0
 x27_v4_t0 obj 0.8809055842557479
 x27_v4_t0 one_v4 1.0
 x27_v4_t0 teammax_t0 1.0
 x27_v4_t0 teammin_t0 -1.0
 x27_v4_t0 slots_t0 -1.0
 x27_v4_t0 window_x27 1.0
 x28_v4_t0 obj 0.8537046946619584
 x28_v4_t0 one_v4 1.0
 x28_v4_t0 teammax_t0 1.0
 x28_v4_t0 teammin_t0 -1.0
 x28_v4_t0 slots_t0 -1.0
 x28_v4_t0 window_x28 1.0
 x29_v4_t0 obj 0.839874315743266
 x29_v4_t0 one_v4 1.0
 x29_v4_t0 teammax_t0 1.0
 x29_v4_t0 teammin_t0 -1.0
 x29_v4_t0 slots_t0 -1.0
 x29_v4_t0 window_x29 1.0
 x30_v4_t0 obj 0.8331784181748664
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x31_v4_t0 obj 0.8471416859666133
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x32_v4_t0 obj 0.8736315506648935
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x33_v4_t0 obj 0.837266722770299
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x34_v5_t0 obj 0.4077872498089034
 x34_v5_t0 one_v5 1.0
 x34_v5_t0 teammax_t0 1.0
 x34_v5_t0 teammin_t0 -1.0
 x34_v5_t0 slots_t0 -1.0
 x34_v5_t0 window_x34 1.0
 x35_v5_t0 obj 0.40934023131181907
 x35_v5_t0 one_v5 1.0
 x35_v5_t0 teammax_t0 1.0
 x35_v5_t0 teammin_t0 -1.0
 x35_v5_t0 slots_t0 -1.0
 x35_v5_t0 window_x35 1.0
 x36_v5_t0 obj 0.41818597331624274
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x37_v5_t0 obj 0.43093854859639147
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x38_v5_t0 obj 0.4519868470221876
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x39_v5_t0 obj 0.49688889126995517
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x40_v5_t0 obj 0.4541524291567972
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x41_v6_t0 obj 0.8721741734141314
 x41_v6_t0 one_v6 1.0
 x41_v6_t0 teammax_t0 1.0
 x41_v6_t0 teammin_t0 -1.0
 x41_v6_t0 slots_t0 -1.0
 x41_v6_t0 window_x41 1.0
 x42_v6_t0 obj 0.9283820472419515
 x42_v6_t0 one_v6 1.0
 x42_v6_t0 teammax_t0 1.0
 x42_v6_t0 teammin_t0 -1.0
 x42_v6_t0 slots_t0 -1.0
 x42_v6_t0 window_x42 1.0
 x43_v6_t0 obj 0.9489940786131674
 x43_v6_t0 one_v6 1.0
 x43_v6_t0 teammax_t0 1.0
 x43_v6_t0 teammin_t0 -1.0
 x43_v6_t0 slots_t0 -1.0
 x43_v6_t0 window_x43 1.0
 x44_v6_t0 obj 1.5059246180286938
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x45_v7_t0 obj 0.516977316762872
 x45_v7_t0 one_v7 1.0
 x45_v7_t0 teammax_t0 1.0
 x45_v7_t0 teammin_t0 -1.0
 x45_v7_t0 slots_t0 -1.0
 x45_v7_t0 window_x45 1.0
 x46_v7_t0 obj 0.5285212638490415
 x46_v7_t0 one_v7 1.0
 x46_v7_t0 teammax_t0 1.0
 x46_v7_t0 teammin_t0 -1.0
 x46_v7_t0 slots_t0 -1.0
 x46_v7_t0 window_x46 1.0
 x47_v7_t0 obj 0.5994975480546963
 x47_v7_t0 one_v7 1.0
 x47_v7_t0 teammax_t0 1.0
 x47_v7_t0 teammin_t0 -1.0
 x47_v7_t0 slots_t0 -1.0
 x47_v7_t0 window_x47 1.0
 x48_v7_t0 obj 0.5592303608267812
 x48_v7_t0 one_v7 1.0
 x48_v7_t0 teammax_t0 1.0
 x48_v7_t0 teammin_t0 -1.0
 x48_v7_t0 slots_t0 -1.0
 x48_v7_t0 window_x48 1.0
 x49_v7_t0 obj 0.537080946436865
 x49_v7_t0 one_v7 1.0
 x49_v7_t0 teammax_t0 1.0
 x49_v7_t0 teammin_t0 -1.0
 x49_v7_t0 slots_t0 -1.0
 x49_v7_t0 window_x49 1.0
 x50_v7_t0 obj 0.5227154382245981
 x50_v7_t0 one_v7 1.0
 x50_v7_t0 teammax_t0 1.0
 x50_v7_t0 teammin_t0 -1.0
 x50_v7_t0 slots_t0 -1.0
 x50_v7_t0 window_x50 1.0
 x51_v7_t0 obj 0.5210597265418297
 x51_v7_t0 one_v7 1.0
 x51_v7_t0 teammax_t0 1.0
 x51_v7_t0 teammin_t0 -1.0
 x51_v7_t0 slots_t0 -1.0
 x51_v7_t0 window_x51 1.0
 x52_v7_t0 obj 0.5623239108859621
 x52_v7_t0 one_v7 1.0
 x52_v7_t0 teammax_t0 1.0
 x52_v7_t0 teammin_t0 -1.0
 x52_v7_t0 slots_t0 -1.0
 x52_v7_t0 window_x52 1.0
 x53_v7_t0 obj 0.7512454340861975
 x53_v7_t0 one_v7 1.0
 x53_v7_t0 teammax_t0 1.0
 x53_v7_t0 teammin_t0 -1.0
 x53_v7_t0 slots_t0 -1.0
 x53_v7_t0 window_x53 1.0
 x54_v8_t0 obj 0.3379161532491224
 x54_v8_t0 one_v8 1.0
 x54_v8_t0 teammax_t0 1.0
 x54_v8_t0 teammin_t0 -1.0
 x54_v8_t0 slots_t0 -1.0
 x54_v8_t0 window_x54 1.0
 x55_v8_t0 obj 0.5450623723297359
 x55_v8_t0 one_v8 1.0
 x55_v8_t0 teammax_t0 1.0
 x55_v8_t0 teammin_t0 -1.0
 x55_v8_t0 slots_t0 -1.0
 x55_v8_t0 window_x55 1.0
 x56_v8_t0 obj 0.37794282735083323
 x56_v8_t0 one_v8 1.0
 x56_v8_t0 teammax_t0 1.0
 x56_v8_t0 teammin_t0 -1.0
 x56_v8_t0 slots_t0 -1.0
 x56_v8_t0 window_x56 1.0
 x57_v8_t0 obj 0.3526776477496694
 x57_v8_t0 one_v8 1.0
 x57_v8_t0 teammax_t0 1.0
 x57_v8_t0 teammin_t0 -1.0
 x57_v8_t0 slots_t0 -1.0
 x57_v8_t0 window_x57 1.0
 x58_v8_t0 obj 0.34725473290318687
 x58_v8_t0 one_v8 1.0
 x58_v8_t0 teammax_t0 1.0
 x58_v8_t0 teammin_t0 -1.0
 x58_v8_t0 slots_t0 -1.0
 x58_v8_t0 window_x58 1.0
 x59_v8_t0 obj 0.42887171649713063
 x59_v8_t0 one_v8 1.0
 x59_v8_t0 teammax_t0 1.0
 x59_v8_t0 teammin_t0 -1.0
 x59_v8_t0 slots_t0 -1.0
 x59_v8_t0 window_x59 1.0
 x60_v9_t0 obj 1.0202719451595814
 x60_v9_t0 one_v9 1.0
 x60_v9_t0 teammax_t0 1.0
 x60_v9_t0 teammin_t0 -1.0
 x60_v9_t0 slots_t0 -1.0
 x60_v9_t0 window_x60 1.0
 x61_v9_t0 obj 1.1368905726793468
 x61_v9_t0 one_v9 1.0
 x61_v9_t0 teammax_t0 1.0
 x61_v9_t0 teammin_t0 -1.0
 x61_v9_t0 slots_t0 -1.0
 x61_v9_t0 window_x61 1.0
 x62_v9_t0 obj 1.0240068554173631
 x62_v9_t0 one_v9 1.0
 x62_v9_t0 teammax_t0 1.0
 x62_v9_t0 teammin_t0 -1.0
 x62_v9_t0 slots_t0 -1.0
 x62_v9_t0 window_x62 1.0
 x63_v9_t0 obj 1.020062452456409
 x63_v9_t0 one_v9 1.0
 x63_v9_t0 teammax_t0 1.0
 x63_v9_t0 teammin_t0 -1.0
 x63_v9_t0 slots_t0 -1.0
 x63_v9_t0 window_x63 1.0
 x64_v9_t0 obj 0.8819989998746901
 x64_v9_t0 one_v9 1.0
 x64_v9_t0 teammax_t0 1.0
 x64_v9_t0 teammin_t0 -1.0
 x64_v9_t0 slots_t0 -1.0
 x64_v9_t0 window_x64 1.0
 x65_v10_t0 obj 0.1396757468319056
 x65_v10_t0 one_v10 1.0
 x65_v10_t0 teammax_t0 1.0
 x65_v10_t0 teammin_t0 -1.0
 x65_v10_t0 slots_t0 -1.0
 x65_v10_t0 window_x65 1.0
 x66_v10_t0 obj 0.14621642320622752
 x66_v10_t0 one_v10 1.0
 x66_v10_t0 teammax_t0 1.0
 x66_v10_t0 teammin_t0 -1.0
 x66_v10_t0 slots_t0 -1.0
 x66_v10_t0 window_x66 1.0
 x67_v10_t0 obj 0.15923398612615328
 x67_v10_t0 one_v10 1.0
 x67_v10_t0 teammax_t0 1.0
 x67_v10_t0 teammin_t0 -1.0
 x67_v10_t0 slots_t0 -1.0
 x67_v10_t0 window_x67 1.0
 x68_v10_t0 obj 0.17042747625131266
 x68_v10_t0 one_v10 1.0
 x68_v10_t0 teammax_t0 1.0
 x68_v10_t0 teammin_t0 -1.0
 x68_v10_t0 slots_t0 -1.0
 x68_v10_t0 window_x68 1.0
 x69_v10_t0 obj 0.15124498824922192
 x69_v10_t0 one_v10 1.0
 x69_v10_t0 teammax_t0 1.0
 x69_v10_t0 teammin_t0 -1.0
 x69_v10_t0 slots_t0 -1.0
 x69_v10_t0 window_x69 1.0
 x70_v0_t1 obj 1.0794373082997204
 x70_v0_t1 one_v0 1.0
 x70_v0_t1 teammax_t1 1.0
 x70_v0_t1 teammin_t1 -1.0
 x70_v0_t1 slots_t1 -1.0
 x70_v0_t1 window_x70 1.0
 x71_v0_t1 obj 0.9743042264474582
 x71_v0_t1 one_v0 1.0
 x71_v0_t1 teammax_t1 1.0
 x71_v0_t1 teammin_t1 -1.0
 x71_v0_t1 slots_t1 -1.0
 x71_v0_t1 window_x71 1.0
 x72_v0_t1 obj 0.9620681632279944
 x72_v0_t1 one_v0 1.0
 x72_v0_t1 teammax_t1 1.0
 x72_v0_t1 teammin_t1 -1.0
 x72_v0_t1 slots_t1 -1.0
 x72_v0_t1 window_x72 1.0
 x73_v0_t1 obj 1.0934580832074479
 x73_v0_t1 one_v0 1.0
 x73_v0_t1 teammax_t1 1.0
 x73_v0_t1 teammin_t1 -1.0
 x73_v0_t1 slots_t1 -1.0
 x73_v0_t1 window_x73 1.0
 x74_v0_t1 obj 1.0855436938368248
 x74_v0_t1 one_v0 1.0
 x74_v0_t1 teammax_t1 1.0
 x74_v0_t1 teammin_t1 -1.0
 x74_v0_t1 slots_t1 -1.0
 x74_v0_t1 window_x74 1.0
 x75_v0_t1 obj 1.0990633631022253
 x75_v0_t1 one_v0 1.0
 x75_v0_t1 teammax_t1 1.0
 x75_v0_t1 teammin_t1 -1.0
 x75_v0_t1 slots_t1 -1.0
 x75_v0_t1 window_x75 1.0
 x76_v0_t1 obj 1.1282675242720086
 x76_v0_t1 one_v0 1.0
 x76_v0_t1 teammax_t1 1.0
 x76_v0_t1 teammin_t1 -1.0
 x76_v0_t1 slots_t1 -1.0
 x76_v0_t1 window_x76 1.0
 x77_v0_t1 obj 1.2496424679024725
 x77_v0_t1 one_v0 1.0
 x77_v0_t1 teammax_t1 1.0
 x77_v0_t1 teammin_t1 -1.0
 x77_v0_t1 slots_t1 -1.0
 x77_v0_t1 window_x77 1.0
 x78_v0_t1 obj 0.9854191159125592
 x78_v0_t1 one_v0 1.0
 x78_v0_t1 teammax_t1 1.0
 x78_v0_t1 teammin_t1 -1.0
 x78_v0_t1 slots_t1 -1.0
 x78_v0_t1 window_x78 1.0
 x79_v0_t1 obj 0.9589123030103621
 x79_v0_t1 one_v0 1.0
 x79_v0_t1 teammax_t1 1.0
 x79_v0_t1 teammin_t1 -1.0
 x79_v0_t1 slots_t1 -1.0
 x79_v0_t1 window_x79 1.0
 x80_v1_t1 obj 0.2975904967687544
 x80_v1_t1 one_v1 1.0
 x80_v1_t1 teammax_t1 1.0
 x80_v1_t1 teammin_t1 -1.0
 x80_v1_t1 slots_t1 -1.0
 x80_v1_t1 window_x80 1.0
 x81_v1_t1 obj 0.4233467641616103
 x81_v1_t1 one_v1 1.0
 x81_v1_t1 teammax_t1 1.0
 x81_v1_t1 teammin_t1 -1.0
 x81_v1_t1 slots_t1 -1.0
 x81_v1_t1 window_x81 1.0
 x82_v1_t1 obj 0.6184274176514395
 x82_v1_t1 one_v1 1.0
 x82_v1_t1 teammax_t1 1.0
 x82_v1_t1 teammin_t1 -1.0
 x82_v1_t1 slots_t1 -1.0
 x82_v1_t1 window_x82 1.0
 x83_v1_t1 obj 0.37073968270833446
 x83_v1_t1 one_v1 1.0
 x83_v1_t1 teammax_t1 1.0
 x83_v1_t1 teammin_t1 -1.0
 x83_v1_t1 slots_t1 -1.0
 x83_v1_t1 window_x83 1.0
 x84_v1_t1 obj 0.3409005284676379
 x84_v1_t1 one_v1 1.0
 x84_v1_t1 teammax_t1 1.0
 x84_v1_t1 teammin_t1 -1.0
 x84_v1_t1 slots_t1 -1.0
 x84_v1_t1 window_x84 1.0
 x85_v2_t1 obj 0.6160968521880237
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x86_v2_t1 obj 0.6269019243722599
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x87_v2_t1 obj 0.6770541348426875
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x88_v2_t1 obj 0.7641408337055229
 x88_v2_t1 one_v2 1.0
 x88_v2_t1 teammax_t1 1.0
 x88_v2_t1 teammin_t1 -1.0
 x88_v2_t1 slots_t1 -1.0
 x88_v2_t1 window_x88 1.0
 x89_v2_t1 obj 0.6916090880783916
 x89_v2_t1 one_v2 1.0
 x89_v2_t1 teammax_t1 1.0
 x89_v2_t1 teammin_t1 -1.0
 x89_v2_t1 slots_t1 -1.0
 x89_v2_t1 window_x89 1.0
 x90_v2_t1 obj 0.6270383229758607
 x90_v2_t1 one_v2 1.0
 x90_v2_t1 teammax_t1 1.0
 x90_v2_t1 teammin_t1 -1.0
 x90_v2_t1 slots_t1 -1.0
 x90_v2_t1 window_x90 1.0
 x91_v3_t1 obj 0.3662898105205805
 x91_v3_t1 one_v3 1.0
 x91_v3_t1 teammax_t1 1.0
 x91_v3_t1 teammin_t1 -1.0
 x91_v3_t1 slots_t1 -1.0
 x91_v3_t1 window_x91 1.0
 x92_v3_t1 obj 0.4470065127892108
 x92_v3_t1 one_v3 1.0
 x92_v3_t1 teammax_t1 1.0
 x92_v3_t1 teammin_t1 -1.0
 x92_v3_t1 slots_t1 -1.0
 x92_v3_t1 window_x92 1.0
 x93_v3_t1 obj 0.40572400346972937
 x93_v3_t1 one_v3 1.0
 x93_v3_t1 teammax_t1 1.0
 x93_v3_t1 teammin_t1 -1.0
 x93_v3_t1 slots_t1 -1.0
 x93_v3_t1 window_x93 1.0
 x94_v3_t1 obj 0.3678661344136056
 x94_v3_t1 one_v3 1.0
 x94_v3_t1 teammax_t1 1.0
 x94_v3_t1 teammin_t1 -1.0
 x94_v3_t1 slots_t1 -1.0
 x94_v3_t1 window_x94 1.0
 x95_v3_t1 obj 0.41341228064088614
 x95_v3_t1 one_v3 1.0
 x95_v3_t1 teammax_t1 1.0
 x95_v3_t1 teammin_t1 -1.0
 x95_v3_t1 slots_t1 -1.0
 x95_v3_t1 window_x95 1.0
 x96_v4_t1 obj 0.6492404186628575
 x96_v4_t1 one_v4 1.0
 x96_v4_t1 teammax_t1 1.0
 x96_v4_t1 teammin_t1 -1.0
 x96_v4_t1 slots_t1 -1.0
 x96_v4_t1 window_x96 1.0
 x97_v4_t1 obj 0.6558214800273615
 x97_v4_t1 one_v4 1.0
 x97_v4_t1 teammax_t1 1.0
 x97_v4_t1 teammin_t1 -1.0
 x97_v4_t1 slots_t1 -1.0
 x97_v4_t1 window_x97 1.0
 x98_v4_t1 obj 0.8337965949310016
 x98_v4_t1 one_v4 1.0
 x98_v4_t1 teammax_t1 1.0
 x98_v4_t1 teammin_t1 -1.0
 x98_v4_t1 slots_t1 -1.0
 x98_v4_t1 window_x98 1.0
 x99_v4_t1 obj 0.7210921036992879
 x99_v4_t1 one_v4 1.0
 x99_v4_t1 teammax_t1 1.0
 x99_v4_t1 teammin_t1 -1.0
 x99_v4_t1 slots_t1 -1.0
 x99_v4_t1 window_x99 1.0
 x100_v4_t1 obj 0.6847844131852964
 x100_v4_t1 one_v4 1.0
 x100_v4_t1 teammax_t1 1.0
 x100_v4_t1 teammin_t1 -1.0
 x100_v4_t1 slots_t1 -1.0
 x100_v4_t1 window_x100 1.0
 x101_v4_t1 obj 0.6598687320727528
 x101_v4_t1 one_v4 1.0
 x101_v4_t1 teammax_t1 1.0
 x101_v4_t1 teammin_t1 -1.0
 x101_v4_t1 slots_t1 -1.0
 x101_v4_t1 window_x101 1.0
 x102_v4_t1 obj 0.6586823558415347
 x102_v4_t1 one_v4 1.0
 x102_v4_t1 teammax_t1 1.0
 x102_v4_t1 teammin_t1 -1.0
 x102_v4_t1 slots_t1 -1.0
 x102_v4_t1 window_x102 1.0
 x103_v4_t1 obj 0.7116391167101307
 x103_v4_t1 one_v4 1.0
 x103_v4_t1 teammax_t1 1.0
 x103_v4_t1 teammin_t1 -1.0
 x103_v4_t1 slots_t1 -1.0
 x103_v4_t1 window_x103 1.0
 x104_v5_t1 obj 1.1297729887765722
 x104_v5_t1 one_v5 1.0
 x104_v5_t1 teammax_t1 1.0
 x104_v5_t1 teammin_t1 -1.0
 x104_v5_t1 slots_t1 -1.0
 x104_v5_t1 window_x104 1.0
 x105_v5_t1 obj 1.0723925056584416
 x105_v5_t1 one_v5 1.0
 x105_v5_t1 teammax_t1 1.0
 x105_v5_t1 teammin_t1 -1.0
 x105_v5_t1 slots_t1 -1.0
 x105_v5_t1 window_x105 1.0
 x106_v5_t1 obj 1.1305706960382453
 x106_v5_t1 one_v5 1.0
 x106_v5_t1 teammax_t1 1.0
 x106_v5_t1 teammin_t1 -1.0
 x106_v5_t1 slots_t1 -1.0
 x106_v5_t1 window_x106 1.0
 x107_v5_t1 obj 1.1371669979367702
 x107_v5_t1 one_v5 1.0
 x107_v5_t1 teammax_t1 1.0
 x107_v5_t1 teammin_t1 -1.0
 x107_v5_t1 slots_t1 -1.0
 x107_v5_t1 window_x107 1.0
 x108_v5_t1 obj 1.1573346719952105
 x108_v5_t1 one_v5 1.0
 x108_v5_t1 teammax_t1 1.0
 x108_v5_t1 teammin_t1 -1.0
 x108_v5_t1 slots_t1 -1.0
 x108_v5_t1 window_x108 1.0
 x109_v5_t1 obj 1.226219459364244
 x109_v5_t1 one_v5 1.0
 x109_v5_t1 teammax_t1 1.0
 x109_v5_t1 teammin_t1 -1.0
 x109_v5_t1 slots_t1 -1.0
 x109_v5_t1 window_x109 1.0
 x110_v5_t1 obj 1.3512344380770571
 x110_v5_t1 one_v5 1.0
 x110_v5_t1 teammax_t1 1.0
 x110_v5_t1 teammin_t1 -1.0
 x110_v5_t1 slots_t1 -1.0
 x110_v5_t1 window_x110 1.0
 x111_v5_t1 obj 1.2045048575777755
 x111_v5_t1 one_v5 1.0
 x111_v5_t1 teammax_t1 1.0
 x111_v5_t1 teammin_t1 -1.0
 x111_v5_t1 slots_t1 -1.0
 x111_v5_t1 window_x111 1.0
 x112_v5_t1 obj 1.1684443470197463
 x112_v5_t1 one_v5 1.0
 x112_v5_t1 teammax_t1 1.0
 x112_v5_t1 teammin_t1 -1.0
 x112_v5_t1 slots_t1 -1.0
 x112_v5_t1 window_x112 1.0
 x113_v5_t1 obj 1.15019031280147
 x113_v5_t1 one_v5 1.0
 x113_v5_t1 teammax_t1 1.0
 x113_v5_t1 teammin_t1 -1.0
 x113_v5_t1 slots_t1 -1.0
 x113_v5_t1 window_x113 1.0
 x114_v6_t1 obj 0.34410212218714137
 x114_v6_t1 one_v6 1.0
 x114_v6_t1 teammax_t1 1.0
 x114_v6_t1 teammin_t1 -1.0
 x114_v6_t1 slots_t1 -1.0
 x114_v6_t1 window_x114 1.0
 x115_v6_t1 obj 0.378875087908932
 x115_v6_t1 one_v6 1.0
 x115_v6_t1 teammax_t1 1.0
 x115_v6_t1 teammin_t1 -1.0
 x115_v6_t1 slots_t1 -1.0
 x115_v6_t1 window_x115 1.0
 x116_v6_t1 obj 0.5270851830096548
 x116_v6_t1 one_v6 1.0
 x116_v6_t1 teammax_t1 1.0
 x116_v6_t1 teammin_t1 -1.0
 x116_v6_t1 slots_t1 -1.0
 x116_v6_t1 window_x116 1.0
 x117_v6_t1 obj 0.45744089082899075
 x117_v6_t1 one_v6 1.0
 x117_v6_t1 teammax_t1 1.0
 x117_v6_t1 teammin_t1 -1.0
 x117_v6_t1 slots_t1 -1.0
 x117_v6_t1 window_x117 1.0
 x118_v6_t1 obj 0.37825826098202464
 x118_v6_t1 one_v6 1.0
 x118_v6_t1 teammax_t1 1.0
 x118_v6_t1 teammin_t1 -1.0
 x118_v6_t1 slots_t1 -1.0
 x118_v6_t1 window_x118 1.0
 x119_v7_t1 obj 0.9991088848044158
 x119_v7_t1 one_v7 1.0
 x119_v7_t1 teammax_t1 1.0
 x119_v7_t1 teammin_t1 -1.0
 x119_v7_t1 slots_t1 -1.0
 x119_v7_t1 window_x119 1.0
 x120_v7_t1 obj 1.0822990079601085
 x120_v7_t1 one_v7 1.0
 x120_v7_t1 teammax_t1 1.0
 x120_v7_t1 teammin_t1 -1.0
 x120_v7_t1 slots_t1 -1.0
 x120_v7_t1 window_x120 1.0
 x121_v7_t1 obj 1.0031687713849584
 x121_v7_t1 one_v7 1.0
 x121_v7_t1 teammax_t1 1.0
 x121_v7_t1 teammin_t1 -1.0
 x121_v7_t1 slots_t1 -1.0
 x121_v7_t1 window_x121 1.0
 x122_v7_t1 obj 1.0242963579913509
 x122_v7_t1 one_v7 1.0
 x122_v7_t1 teammax_t1 1.0
 x122_v7_t1 teammin_t1 -1.0
 x122_v7_t1 slots_t1 -1.0
 x122_v7_t1 window_x122 1.0
 x123_v7_t1 obj 1.0446023579114938
 x123_v7_t1 one_v7 1.0
 x123_v7_t1 teammax_t1 1.0
 x123_v7_t1 teammin_t1 -1.0
 x123_v7_t1 slots_t1 -1.0
 x123_v7_t1 window_x123 1.0
 x124_v7_t1 obj 1.084113602495032
 x124_v7_t1 one_v7 1.0
 x124_v7_t1 teammax_t1 1.0
 x124_v7_t1 teammin_t1 -1.0
 x124_v7_t1 slots_t1 -1.0
 x124_v7_t1 window_x124 1.0
 x125_v7_t1 obj 1.0707624836046719
 x125_v7_t1 one_v7 1.0
 x125_v7_t1 teammax_t1 1.0
 x125_v7_t1 teammin_t1 -1.0
 x125_v7_t1 slots_t1 -1.0
 x125_v7_t1 window_x125 1.0
 x126_v7_t1 obj 1.0724839264970953
 x126_v7_t1 one_v7 1.0
 x126_v7_t1 teammax_t1 1.0
 x126_v7_t1 teammin_t1 -1.0
 x126_v7_t1 slots_t1 -1.0
 x126_v7_t1 window_x126 1.0
 x127_v7_t1 obj 1.0227904341664744
 x127_v7_t1 one_v7 1.0
 x127_v7_t1 teammax_t1 1.0
 x127_v7_t1 teammin_t1 -1.0
 x127_v7_t1 slots_t1 -1.0
 x127_v7_t1 window_x127 1.0
 x128_v8_t1 obj 1.00045967914154
 x128_v8_t1 one_v8 1.0
 x128_v8_t1 teammax_t1 1.0
 x128_v8_t1 teammin_t1 -1.0
 x128_v8_t1 slots_t1 -1.0
 x128_v8_t1 window_x128 1.0
 x129_v8_t1 obj 0.8846079602091046
 x129_v8_t1 one_v8 1.0
 x129_v8_t1 teammax_t1 1.0
 x129_v8_t1 teammin_t1 -1.0
 x129_v8_t1 slots_t1 -1.0
 x129_v8_t1 window_x129 1.0
 x130_v8_t1 obj 1.0202361276522025
 x130_v8_t1 one_v8 1.0
 x130_v8_t1 teammax_t1 1.0
 x130_v8_t1 teammin_t1 -1.0
 x130_v8_t1 slots_t1 -1.0
 x130_v8_t1 window_x130 1.0
 x131_v8_t1 obj 1.0030348869469994
 x131_v8_t1 one_v8 1.0
 x131_v8_t1 teammax_t1 1.0
 x131_v8_t1 teammin_t1 -1.0
 x131_v8_t1 slots_t1 -1.0
 x131_v8_t1 window_x131 1.0
 x132_v8_t1 obj 1.013255333490517
 x132_v8_t1 one_v8 1.0
 x132_v8_t1 teammax_t1 1.0
 x132_v8_t1 teammin_t1 -1.0
 x132_v8_t1 slots_t1 -1.0
 x132_v8_t1 window_x132 1.0
 x133_v8_t1 obj 1.0328049750683075
 x133_v8_t1 one_v8 1.0
 x133_v8_t1 teammax_t1 1.0
 x133_v8_t1 teammin_t1 -1.0
 x133_v8_t1 slots_t1 -1.0
 x133_v8_t1 window_x133 1.0
 x134_v8_t1 obj 1.0833911724799152
 x134_v8_t1 one_v8 1.0
 x134_v8_t1 teammax_t1 1.0
 x134_v8_t1 teammin_t1 -1.0
 x134_v8_t1 slots_t1 -1.0
 x134_v8_t1 window_x134 1.0
 x135_v8_t1 obj 1.1287052477238038
 x135_v8_t1 one_v8 1.0
 x135_v8_t1 teammax_t1 1.0
 x135_v8_t1 teammin_t1 -1.0
 x135_v8_t1 slots_t1 -1.0
 x135_v8_t1 window_x135 1.0
 x136_v8_t1 obj 0.924511766509715
 x136_v8_t1 one_v8 1.0
 x136_v8_t1 teammax_t1 1.0
 x136_v8_t1 teammin_t1 -1.0
 x136_v8_t1 slots_t1 -1.0
 x136_v8_t1 window_x136 1.0
 x137_v8_t1 obj 0.8875465541270832
 x137_v8_t1 one_v8 1.0
 x137_v8_t1 teammax_t1 1.0
 x137_v8_t1 teammin_t1 -1.0
 x137_v8_t1 slots_t1 -1.0
 x137_v8_t1 window_x137 1.0
 x138_v8_t1 obj 0.8814683058510404
 x138_v8_t1 one_v8 1.0
 x138_v8_t1 teammax_t1 1.0
 x138_v8_t1 teammin_t1 -1.0
 x138_v8_t1 slots_t1 -1.0
 x138_v8_t1 window_x138 1.0
 x139_v8_t1 obj 0.8949289962680926
 x139_v8_t1 one_v8 1.0
 x139_v8_t1 teammax_t1 1.0
 x139_v8_t1 teammin_t1 -1.0
 x139_v8_t1 slots_t1 -1.0
 x139_v8_t1 window_x139 1.0
 x140_v9_t1 obj 1.1342915567984033
 x140_v9_t1 one_v9 1.0
 x140_v9_t1 teammax_t1 1.0
 x140_v9_t1 teammin_t1 -1.0
 x140_v9_t1 slots_t1 -1.0
 x140_v9_t1 window_x140 1.0
 x141_v9_t1 obj 1.10637053251436
 x141_v9_t1 one_v9 1.0
 x141_v9_t1 teammax_t1 1.0
 x141_v9_t1 teammin_t1 -1.0
 x141_v9_t1 slots_t1 -1.0
 x141_v9_t1 window_x141 1.0
 x142_v9_t1 obj 1.2732203936681996
 x142_v9_t1 one_v9 1.0
 x142_v9_t1 teammax_t1 1.0
 x142_v9_t1 teammin_t1 -1.0
 x142_v9_t1 slots_t1 -1.0
 x142_v9_t1 window_x142 1.0
 x143_v9_t1 obj 0.9322678688546987
 x143_v9_t1 one_v9 1.0
 x143_v9_t1 teammax_t1 1.0
 x143_v9_t1 teammin_t1 -1.0
 x143_v9_t1 slots_t1 -1.0
 x143_v9_t1 window_x143 1.0
 x144_v9_t1 obj 1.145278812180551
 x144_v9_t1 one_v9 1.0
 x144_v9_t1 teammax_t1 1.0
 x144_v9_t1 teammin_t1 -1.0
 x144_v9_t1 slots_t1 -1.0
 x144_v9_t1 window_x144 1.0
 x145_v10_t1 obj 1.124816304475619
 x145_v10_t1 one_v10 1.0
 x145_v10_t1 teammax_t1 1.0
 x145_v10_t1 teammin_t1 -1.0
 x145_v10_t1 slots_t1 -1.0
 x145_v10_t1 window_x145 1.0
 x146_v10_t1 obj 1.1463551910996346
 x146_v10_t1 one_v10 1.0
 x146_v10_t1 teammax_t1 1.0
 x146_v10_t1 teammin_t1 -1.0
 x146_v10_t1 slots_t1 -1.0
 x146_v10_t1 window_x146 1.0
 x147_v10_t1 obj 1.12565728716458
 x147_v10_t1 one_v10 1.0
 x147_v10_t1 teammax_t1 1.0
 x147_v10_t1 teammin_t1 -1.0
 x147_v10_t1 slots_t1 -1.0
 x147_v10_t1 window_x147 1.0
 x148_v10_t1 obj 1.182841207754695
 x148_v10_t1 one_v10 1.0
 x148_v10_t1 teammax_t1 1.0
 x148_v10_t1 teammin_t1 -1.0
 x148_v10_t1 slots_t1 -1.0
 x148_v10_t1 window_x148 1.0
 x149_v10_t1 obj 1.1488898481785643
 x149_v10_t1 one_v10 1.0
 x149_v10_t1 teammax_t1 1.0
 x149_v10_t1 teammin_t1 -1.0
 x149_v10_t1 slots_t1 -1.0
 x149_v10_t1 window_x149 1.0
 x150_v0_t2 obj 0.1649516225363708
 x150_v0_t2 one_v0 1.0
 x150_v0_t2 teammax_t2 1.0
 x150_v0_t2 teammin_t2 -1.0
 x150_v0_t2 slots_t2 -1.0
 x150_v0_t2 window_x150 1.0
 x151_v0_t2 obj 0.27923920257173146
 x151_v0_t2 one_v0 1.0
 x151_v0_t2 teammax_t2 1.0
 x151_v0_t2 teammin_t2 -1.0
 x151_v0_t2 slots_t2 -1.0
 x151_v0_t2 window_x151 1.0
 x152_v0_t2 obj 0.21367509602026538
 x152_v0_t2 one_v0 1.0
 x152_v0_t2 teammax_t2 1.0
 x152_v0_t2 teammin_t2 -1.0
 x152_v0_t2 slots_t2 -1.0
 x152_v0_t2 window_x152 1.0
 x153_v0_t2 obj 0.18730668034463807
 x153_v0_t2 one_v0 1.0
 x153_v0_t2 teammax_t2 1.0
 x153_v0_t2 teammin_t2 -1.0
 x153_v0_t2 slots_t2 -1.0
 x153_v0_t2 window_x153 1.0
 x154_v0_t2 obj 0.1737094714869662
 x154_v0_t2 one_v0 1.0
 x154_v0_t2 teammax_t2 1.0
 x154_v0_t2 teammin_t2 -1.0
 x154_v0_t2 slots_t2 -1.0
 x154_v0_t2 window_x154 1.0
 x155_v0_t2 obj 0.16888030314123179
 x155_v0_t2 one_v0 1.0
 x155_v0_t2 teammax_t2 1.0
 x155_v0_t2 teammin_t2 -1.0
 x155_v0_t2 slots_t2 -1.0
 x155_v0_t2 window_x155 1.0
 x156_v0_t2 obj 0.18288781980419572
 x156_v0_t2 one_v0 1.0
 x156_v0_t2 teammax_t2 1.0
 x156_v0_t2 teammin_t2 -1.0
 x156_v0_t2 slots_t2 -1.0
 x156_v0_t2 window_x156 1.0
 x157_v0_t2 obj 0.22945347935334437
 x157_v0_t2 one_v0 1.0
 x157_v0_t2 teammax_t2 1.0
 x157_v0_t2 teammin_t2 -1.0
 x157_v0_t2 slots_t2 -1.0
 x157_v0_t2 window_x157 1.0
 x158_v1_t2 obj 0.9397738560084711
 x158_v1_t2 one_v1 1.0
 x158_v1_t2 teammax_t2 1.0
 x158_v1_t2 teammin_t2 -1.0
 x158_v1_t2 slots_t2 -1.0
 x158_v1_t2 window_x158 1.0
 x159_v1_t2 obj 0.9364646543534485
 x159_v1_t2 one_v1 1.0
 x159_v1_t2 teammax_t2 1.0
 x159_v1_t2 teammin_t2 -1.0
 x159_v1_t2 slots_t2 -1.0
 x159_v1_t2 window_x159 1.0
 x160_v1_t2 obj 1.3696565877463351
 x160_v1_t2 one_v1 1.0
 x160_v1_t2 teammax_t2 1.0
 x160_v1_t2 teammin_t2 -1.0
 x160_v1_t2 slots_t2 -1.0
 x160_v1_t2 window_x160 1.0
 x161_v1_t2 obj 1.007656025213612
 x161_v1_t2 one_v1 1.0
 x161_v1_t2 teammax_t2 1.0
 x161_v1_t2 teammin_t2 -1.0
 x161_v1_t2 slots_t2 -1.0
 x161_v1_t2 window_x161 1.0
 x162_v1_t2 obj 0.9765887681047132
 x162_v1_t2 one_v1 1.0
 x162_v1_t2 teammax_t2 1.0
 x162_v1_t2 teammin_t2 -1.0
 x162_v1_t2 slots_t2 -1.0
 x162_v1_t2 window_x162 1.0
 x163_v1_t2 obj 1.0493095866946855
 x163_v1_t2 one_v1 1.0
 x163_v1_t2 teammax_t2 1.0
 x163_v1_t2 teammin_t2 -1.0
 x163_v1_t2 slots_t2 -1.0
 x163_v1_t2 window_x163 1.0
 x164_v1_t2 obj 1.1923047399265914
 x164_v1_t2 one_v1 1.0
 x164_v1_t2 teammax_t2 1.0
 x164_v1_t2 teammin_t2 -1.0
 x164_v1_t2 slots_t2 -1.0
 x164_v1_t2 window_x164 1.0
 x165_v1_t2 obj 1.1282649599451666
 x165_v1_t2 one_v1 1.0
 x165_v1_t2 teammax_t2 1.0
 x165_v1_t2 teammin_t2 -1.0
 x165_v1_t2 slots_t2 -1.0
 x165_v1_t2 window_x165 1.0
 x166_v2_t2 obj 0.5975357156673202
 x166_v2_t2 one_v2 1.0
 x166_v2_t2 teammax_t2 1.0
 x166_v2_t2 teammin_t2 -1.0
 x166_v2_t2 slots_t2 -1.0
 x166_v2_t2 window_x166 1.0
 x167_v2_t2 obj 0.5998987651423877
 x167_v2_t2 one_v2 1.0
 x167_v2_t2 teammax_t2 1.0
 x167_v2_t2 teammin_t2 -1.0
 x167_v2_t2 slots_t2 -1.0
 x167_v2_t2 window_x167 1.0
 x168_v2_t2 obj 0.6410278642055828
 x168_v2_t2 one_v2 1.0
 x168_v2_t2 teammax_t2 1.0
 x168_v2_t2 teammin_t2 -1.0
 x168_v2_t2 slots_t2 -1.0
 x168_v2_t2 window_x168 1.0
 x169_v2_t2 obj 0.6183077654111198
 x169_v2_t2 one_v2 1.0
 x169_v2_t2 teammax_t2 1.0
 x169_v2_t2 teammin_t2 -1.0
 x169_v2_t2 slots_t2 -1.0
 x169_v2_t2 window_x169 1.0
 x170_v2_t2 obj 0.7468420539056672
 x170_v2_t2 one_v2 1.0
 x170_v2_t2 teammax_t2 1.0
 x170_v2_t2 teammin_t2 -1.0
 x170_v2_t2 slots_t2 -1.0
 x170_v2_t2 window_x170 1.0
 x171_v2_t2 obj 0.6738195275405663
 x171_v2_t2 one_v2 1.0
 x171_v2_t2 teammax_t2 1.0
 x171_v2_t2 teammin_t2 -1.0
 x171_v2_t2 slots_t2 -1.0
 x171_v2_t2 window_x171 1.0
 x172_v3_t2 obj 0.6886026129767578
 x172_v3_t2 one_v3 1.0
 x172_v3_t2 teammax_t2 1.0
 x172_v3_t2 teammin_t2 -1.0
 x172_v3_t2 slots_t2 -1.0
 x172_v3_t2 window_x172 1.0
 x173_v3_t2 obj 0.6898516135547436
 x173_v3_t2 one_v3 1.0
 x173_v3_t2 teammax_t2 1.0
 x173_v3_t2 teammin_t2 -1.0
 x173_v3_t2 slots_t2 -1.0
 x173_v3_t2 window_x173 1.0
 x174_v3_t2 obj 0.7501514168807089
 x174_v3_t2 one_v3 1.0
 x174_v3_t2 teammax_t2 1.0
 x174_v3_t2 teammin_t2 -1.0
 x174_v3_t2 slots_t2 -1.0
 x174_v3_t2 window_x174 1.0
 x175_v3_t2 obj 0.7048038758482701
 x175_v3_t2 one_v3 1.0
 x175_v3_t2 teammax_t2 1.0
 x175_v3_t2 teammin_t2 -1.0
 x175_v3_t2 slots_t2 -1.0
 x175_v3_t2 window_x175 1.0
 x176_v3_t2 obj 0.6980905120022625
 x176_v3_t2 one_v3 1.0
 x176_v3_t2 teammax_t2 1.0
 x176_v3_t2 teammin_t2 -1.0
 x176_v3_t2 slots_t2 -1.0
 x176_v3_t2 window_x176 1.0
 x177_v3_t2 obj 0.7185680176138011
 x177_v3_t2 one_v3 1.0
 x177_v3_t2 teammax_t2 1.0
 x177_v3_t2 teammin_t2 -1.0
 x177_v3_t2 slots_t2 -1.0
 x177_v3_t2 window_x177 1.0
 x178_v3_t2 obj 0.766136484455103
 x178_v3_t2 one_v3 1.0
 x178_v3_t2 teammax_t2 1.0
 x178_v3_t2 teammin_t2 -1.0
 x178_v3_t2 slots_t2 -1.0
 x178_v3_t2 window_x178 1.0
 x179_v4_t2 obj 0.5253996133411207
 x179_v4_t2 one_v4 1.0
 x179_v4_t2 teammax_t2 1.0
 x179_v4_t2 teammin_t2 -1.0
 x179_v4_t2 slots_t2 -1.0
 x179_v4_t2 window_x179 1.0
 x180_v4_t2 obj 0.5277739013952585
 x180_v4_t2 one_v4 1.0
 x180_v4_t2 teammax_t2 1.0
 x180_v4_t2 teammin_t2 -1.0
 x180_v4_t2 slots_t2 -1.0
 x180_v4_t2 window_x180 1.0
 x181_v4_t2 obj 0.6761036094998739
 x181_v4_t2 one_v4 1.0
 x181_v4_t2 teammax_t2 1.0
 x181_v4_t2 teammin_t2 -1.0
 x181_v4_t2 slots_t2 -1.0
 x181_v4_t2 window_x181 1.0
 x182_v4_t2 obj 0.570374566845115
 x182_v4_t2 one_v4 1.0
 x182_v4_t2 teammax_t2 1.0
 x182_v4_t2 teammin_t2 -1.0
 x182_v4_t2 slots_t2 -1.0
 x182_v4_t2 window_x182 1.0
 x183_v4_t2 obj 0.5457870147643242
 x183_v4_t2 one_v4 1.0
 x183_v4_t2 teammax_t2 1.0
 x183_v4_t2 teammin_t2 -1.0
 x183_v4_t2 slots_t2 -1.0
 x183_v4_t2 window_x183 1.0
 x184_v4_t2 obj 0.5329386128944185
 x184_v4_t2 one_v4 1.0
 x184_v4_t2 teammax_t2 1.0
 x184_v4_t2 teammin_t2 -1.0
 x184_v4_t2 slots_t2 -1.0
 x184_v4_t2 window_x184 1.0
 x185_v4_t2 obj 0.5265231767476501
 x185_v4_t2 one_v4 1.0
 x185_v4_t2 teammax_t2 1.0
 x185_v4_t2 teammin_t2 -1.0
 x185_v4_t2 slots_t2 -1.0
 x185_v4_t2 window_x185 1.0
 x186_v4_t2 obj 0.5388164080363198
 x186_v4_t2 one_v4 1.0
 x186_v4_t2 teammax_t2 1.0
 x186_v4_t2 teammin_t2 -1.0
 x186_v4_t2 slots_t2 -1.0
 x186_v4_t2 window_x186 1.0
 x187_v4_t2 obj 0.5611956806553602
 x187_v4_t2 one_v4 1.0
 x187_v4_t2 teammax_t2 1.0
 x187_v4_t2 teammin_t2 -1.0
 x187_v4_t2 slots_t2 -1.0
 x187_v4_t2 window_x187 1.0
 x188_v4_t2 obj 0.6570874195144479
 x188_v4_t2 one_v4 1.0
 x188_v4_t2 teammax_t2 1.0
 x188_v4_t2 teammin_t2 -1.0
 x188_v4_t2 slots_t2 -1.0
 x188_v4_t2 window_x188 1.0
 x189_v5_t2 obj 0.09196903254350648
 x189_v5_t2 one_v5 1.0
 x189_v5_t2 teammax_t2 1.0
 x189_v5_t2 teammin_t2 -1.0
 x189_v5_t2 slots_t2 -1.0
 x189_v5_t2 window_x189 1.0
 x190_v5_t2 obj 0.12977710852051066
 x190_v5_t2 one_v5 1.0
 x190_v5_t2 teammax_t2 1.0
 x190_v5_t2 teammin_t2 -1.0
 x190_v5_t2 slots_t2 -1.0
 x190_v5_t2 window_x190 1.0
 x191_v5_t2 obj 0.11050615225579716
 x191_v5_t2 one_v5 1.0
 x191_v5_t2 teammax_t2 1.0
 x191_v5_t2 teammin_t2 -1.0
 x191_v5_t2 slots_t2 -1.0
 x191_v5_t2 window_x191 1.0
 x192_v5_t2 obj 0.10301176450994641
 x192_v5_t2 one_v5 1.0
 x192_v5_t2 teammax_t2 1.0
 x192_v5_t2 teammin_t2 -1.0
 x192_v5_t2 slots_t2 -1.0
 x192_v5_t2 window_x192 1.0
 x193_v5_t2 obj 0.149886660894854
 x193_v5_t2 one_v5 1.0
 x193_v5_t2 teammax_t2 1.0
 x193_v5_t2 teammin_t2 -1.0
 x193_v5_t2 slots_t2 -1.0
 x193_v5_t2 window_x193 1.0
 x194_v5_t2 obj 0.17262745517165795
 x194_v5_t2 one_v5 1.0
 x194_v5_t2 teammax_t2 1.0
 x194_v5_t2 teammin_t2 -1.0
 x194_v5_t2 slots_t2 -1.0
 x194_v5_t2 window_x194 1.0
 x195_v6_t2 obj 0.8049592353263781
 x195_v6_t2 one_v6 1.0
 x195_v6_t2 teammax_t2 1.0
 x195_v6_t2 teammin_t2 -1.0
 x195_v6_t2 slots_t2 -1.0
 x195_v6_t2 window_x195 1.0
 x196_v6_t2 obj 0.8001898652667125
 x196_v6_t2 one_v6 1.0
 x196_v6_t2 teammax_t2 1.0
 x196_v6_t2 teammin_t2 -1.0
 x196_v6_t2 slots_t2 -1.0
 x196_v6_t2 window_x196 1.0
 x197_v6_t2 obj 0.8625795458672882
 x197_v6_t2 one_v6 1.0
 x197_v6_t2 teammax_t2 1.0
 x197_v6_t2 teammin_t2 -1.0
 x197_v6_t2 slots_t2 -1.0
 x197_v6_t2 window_x197 1.0
 x198_v6_t2 obj 0.8886420961572523
 x198_v6_t2 one_v6 1.0
 x198_v6_t2 teammax_t2 1.0
 x198_v6_t2 teammin_t2 -1.0
 x198_v6_t2 slots_t2 -1.0
 x198_v6_t2 window_x198 1.0
 x199_v6_t2 obj 1.1821688453571837
 x199_v6_t2 one_v6 1.0
 x199_v6_t2 teammax_t2 1.0
 x199_v6_t2 teammin_t2 -1.0
 x199_v6_t2 slots_t2 -1.0
 x199_v6_t2 window_x199 1.0
 x200_v7_t2 obj 0.2021140061093675
 x200_v7_t2 one_v7 1.0
 x200_v7_t2 teammax_t2 1.0
 x200_v7_t2 teammin_t2 -1.0
 x200_v7_t2 slots_t2 -1.0
 x200_v7_t2 window_x200 1.0
 x201_v7_t2 obj 0.23089331146386358
 x201_v7_t2 one_v7 1.0
 x201_v7_t2 teammax_t2 1.0
 x201_v7_t2 teammin_t2 -1.0
 x201_v7_t2 slots_t2 -1.0
 x201_v7_t2 window_x201 1.0
 x202_v7_t2 obj 0.20213247197288742
 x202_v7_t2 one_v7 1.0
 x202_v7_t2 teammax_t2 1.0
 x202_v7_t2 teammin_t2 -1.0
 x202_v7_t2 slots_t2 -1.0
 x202_v7_t2 window_x202 1.0
 x203_v7_t2 obj 0.1924196122265512
 x203_v7_t2 one_v7 1.0
 x203_v7_t2 teammax_t2 1.0
 x203_v7_t2 teammin_t2 -1.0
 x203_v7_t2 slots_t2 -1.0
 x203_v7_t2 window_x203 1.0
 x204_v7_t2 obj 0.19898381786221842
 x204_v7_t2 one_v7 1.0
 x204_v7_t2 teammax_t2 1.0
 x204_v7_t2 teammin_t2 -1.0
 x204_v7_t2 slots_t2 -1.0
 x204_v7_t2 window_x204 1.0
 x205_v7_t2 obj 0.20986433826487894
 x205_v7_t2 one_v7 1.0
 x205_v7_t2 teammax_t2 1.0
 x205_v7_t2 teammin_t2 -1.0
 x205_v7_t2 slots_t2 -1.0
 x205_v7_t2 window_x205 1.0
 x206_v7_t2 obj 0.23247754362517983
 x206_v7_t2 one_v7 1.0
 x206_v7_t2 teammax_t2 1.0
 x206_v7_t2 teammin_t2 -1.0
 x206_v7_t2 slots_t2 -1.0
 x206_v7_t2 window_x206 1.0
 x207_v7_t2 obj 0.35248460943117443
 x207_v7_t2 one_v7 1.0
 x207_v7_t2 teammax_t2 1.0
 x207_v7_t2 teammin_t2 -1.0
 x207_v7_t2 slots_t2 -1.0
 x207_v7_t2 window_x207 1.0
 x208_v8_t2 obj 0.13793557810421925
 x208_v8_t2 one_v8 1.0
 x208_v8_t2 teammax_t2 1.0
 x208_v8_t2 teammin_t2 -1.0
 x208_v8_t2 slots_t2 -1.0
 x208_v8_t2 window_x208 1.0
 x209_v8_t2 obj 0.23371310382154775
 x209_v8_t2 one_v8 1.0
 x209_v8_t2 teammax_t2 1.0
 x209_v8_t2 teammin_t2 -1.0
 x209_v8_t2 slots_t2 -1.0
 x209_v8_t2 window_x209 1.0
 x210_v8_t2 obj 0.17883402470248633
 x210_v8_t2 one_v8 1.0
 x210_v8_t2 teammax_t2 1.0
 x210_v8_t2 teammin_t2 -1.0
 x210_v8_t2 slots_t2 -1.0
 x210_v8_t2 window_x210 1.0
 x211_v8_t2 obj 0.156367097437246
 x211_v8_t2 one_v8 1.0
 x211_v8_t2 teammax_t2 1.0
 x211_v8_t2 teammin_t2 -1.0
 x211_v8_t2 slots_t2 -1.0
 x211_v8_t2 window_x211 1.0
 x212_v8_t2 obj 0.14348289878685047
 x212_v8_t2 one_v8 1.0
 x212_v8_t2 teammax_t2 1.0
 x212_v8_t2 teammin_t2 -1.0
 x212_v8_t2 slots_t2 -1.0
 x212_v8_t2 window_x212 1.0
 x213_v8_t2 obj 0.15474539522841796
 x213_v8_t2 one_v8 1.0
 x213_v8_t2 teammax_t2 1.0
 x213_v8_t2 teammin_t2 -1.0
 x213_v8_t2 slots_t2 -1.0
 x213_v8_t2 window_x213 1.0
 x214_v8_t2 obj 0.19145396848457577
 x214_v8_t2 one_v8 1.0
 x214_v8_t2 teammax_t2 1.0
 x214_v8_t2 teammin_t2 -1.0
 x214_v8_t2 slots_t2 -1.0
 x214_v8_t2 window_x214 1.0
 x215_v9_t2 obj 0.7930168187589768
 x215_v9_t2 one_v9 1.0
 x215_v9_t2 teammax_t2 1.0
 x215_v9_t2 teammin_t2 -1.0
 x215_v9_t2 slots_t2 -1.0
 x215_v9_t2 window_x215 1.0
 x216_v9_t2 obj 0.7930168187589768
 x216_v9_t2 one_v9 1.0
 x216_v9_t2 teammax_t2 1.0
 x216_v9_t2 teammin_t2 -1.0
 x216_v9_t2 slots_t2 -1.0
 x216_v9_t2 window_x216 1.0
 x217_v9_t2 obj 0.7930168187589768
 x217_v9_t2 one_v9 1.0
 x217_v9_t2 teammax_t2 1.0
 x217_v9_t2 teammin_t2 -1.0
 x217_v9_t2 slots_t2 -1.0
 x217_v9_t2 window_x217 1.0
 x218_v9_t2 obj 0.7930168187589768
 x218_v9_t2 one_v9 1.0
 x218_v9_t2 teammax_t2 1.0
 x218_v9_t2 teammin_t2 -1.0
 x218_v9_t2 slots_t2 -1.0
 x218_v9_t2 window_x218 1.0
 x219_v9_t2 obj 0.7930168187589768
 x219_v9_t2 one_v9 1.0
 x219_v9_t2 teammax_t2 1.0
 x219_v9_t2 teammin_t2 -1.0
 x219_v9_t2 slots_t2 -1.0
 x219_v9_t2 window_x219 1.0
 x220_v10_t2 obj 0.4684655433621955
 x220_v10_t2 one_v10 1.0
 x220_v10_t2 teammax_t2 1.0
 x220_v10_t2 teammin_t2 -1.0
 x220_v10_t2 slots_t2 -1.0
 x220_v10_t2 window_x220 1.0
 x221_v10_t2 obj 0.4679156270664013
 x221_v10_t2 one_v10 1.0
 x221_v10_t2 teammax_t2 1.0
 x221_v10_t2 teammin_t2 -1.0
 x221_v10_t2 slots_t2 -1.0
 x221_v10_t2 window_x221 1.0
 x222_v10_t2 obj 0.4687269598684624
 x222_v10_t2 one_v10 1.0
 x222_v10_t2 teammax_t2 1.0
 x222_v10_t2 teammin_t2 -1.0
 x222_v10_t2 slots_t2 -1.0
 x222_v10_t2 window_x222 1.0
 x223_v10_t2 obj 0.5287337608461024
 x223_v10_t2 one_v10 1.0
 x223_v10_t2 teammax_t2 1.0
 x223_v10_t2 teammin_t2 -1.0
 x223_v10_t2 slots_t2 -1.0
 x223_v10_t2 window_x223 1.0
 x224_v10_t2 obj 0.4952869978287663
 x224_v10_t2 one_v10 1.0
 x224_v10_t2 teammax_t2 1.0
 x224_v10_t2 teammin_t2 -1.0
 x224_v10_t2 slots_t2 -1.0
 x224_v10_t2 window_x224 1.0
 x225_v0_t3 obj 0.13915846864161563
 x225_v0_t3 one_v0 1.0
 x225_v0_t3 teammax_t3 1.0
 x225_v0_t3 teammin_t3 -1.0
 x225_v0_t3 slots_t3 -1.0
 x225_v0_t3 window_x225 1.0
 x226_v0_t3 obj 0.19401946634630068
 x226_v0_t3 one_v0 1.0
 x226_v0_t3 teammax_t3 1.0
 x226_v0_t3 teammin_t3 -1.0
 x226_v0_t3 slots_t3 -1.0
 x226_v0_t3 window_x226 1.0
 x227_v0_t3 obj 0.16393080143071911
 x227_v0_t3 one_v0 1.0
 x227_v0_t3 teammax_t3 1.0
 x227_v0_t3 teammin_t3 -1.0
 x227_v0_t3 slots_t3 -1.0
 x227_v0_t3 window_x227 1.0
 x228_v0_t3 obj 0.14878132922889378
 x228_v0_t3 one_v0 1.0
 x228_v0_t3 teammax_t3 1.0
 x228_v0_t3 teammin_t3 -1.0
 x228_v0_t3 slots_t3 -1.0
 x228_v0_t3 window_x228 1.0
 x229_v0_t3 obj 0.1411228633379885
 x229_v0_t3 one_v0 1.0
 x229_v0_t3 teammax_t3 1.0
 x229_v0_t3 teammin_t3 -1.0
 x229_v0_t3 slots_t3 -1.0
 x229_v0_t3 window_x229 1.0
 x230_v0_t3 obj 0.15097964068089417
 x230_v0_t3 one_v0 1.0
 x230_v0_t3 teammax_t3 1.0
 x230_v0_t3 teammin_t3 -1.0
 x230_v0_t3 slots_t3 -1.0
 x230_v0_t3 window_x230 1.0
 x231_v0_t3 obj 0.17762537037563478
 x231_v0_t3 one_v0 1.0
 x231_v0_t3 teammax_t3 1.0
 x231_v0_t3 teammin_t3 -1.0
 x231_v0_t3 slots_t3 -1.0
 x231_v0_t3 window_x231 1.0
 x232_v0_t3 obj 0.2683779706445383
 x232_v0_t3 one_v0 1.0
 x232_v0_t3 teammax_t3 1.0
 x232_v0_t3 teammin_t3 -1.0
 x232_v0_t3 slots_t3 -1.0
 x232_v0_t3 window_x232 1.0
 x233_v1_t3 obj 0.8907076499707333
 x233_v1_t3 one_v1 1.0
 x233_v1_t3 teammax_t3 1.0
 x233_v1_t3 teammin_t3 -1.0
 x233_v1_t3 slots_t3 -1.0
 x233_v1_t3 window_x233 1.0
 x234_v1_t3 obj 0.8772100608484703
 x234_v1_t3 one_v1 1.0
 x234_v1_t3 teammax_t3 1.0
 x234_v1_t3 teammin_t3 -1.0
 x234_v1_t3 slots_t3 -1.0
 x234_v1_t3 window_x234 1.0
 x235_v1_t3 obj 1.2518535415219723
 x235_v1_t3 one_v1 1.0
 x235_v1_t3 teammax_t3 1.0
 x235_v1_t3 teammin_t3 -1.0
 x235_v1_t3 slots_t3 -1.0
 x235_v1_t3 window_x235 1.0
 x236_v1_t3 obj 0.9654036776071065
 x236_v1_t3 one_v1 1.0
 x236_v1_t3 teammax_t3 1.0
 x236_v1_t3 teammin_t3 -1.0
 x236_v1_t3 slots_t3 -1.0
 x236_v1_t3 window_x236 1.0
 x237_v1_t3 obj 0.9301089717964177
 x237_v1_t3 one_v1 1.0
 x237_v1_t3 teammax_t3 1.0
 x237_v1_t3 teammin_t3 -1.0
 x237_v1_t3 slots_t3 -1.0
 x237_v1_t3 window_x237 1.0
 x238_v1_t3 obj 1.023549672650908
 x238_v1_t3 one_v1 1.0
 x238_v1_t3 teammax_t3 1.0
 x238_v1_t3 teammin_t3 -1.0
 x238_v1_t3 slots_t3 -1.0
 x238_v1_t3 window_x238 1.0
 x239_v1_t3 obj 1.0808111517927994
 x239_v1_t3 one_v1 1.0
 x239_v1_t3 teammax_t3 1.0
 x239_v1_t3 teammin_t3 -1.0
 x239_v1_t3 slots_t3 -1.0
 x239_v1_t3 window_x239 1.0
 x240_v1_t3 obj 1.0481320077267027
 x240_v1_t3 one_v1 1.0
 x240_v1_t3 teammax_t3 1.0
 x240_v1_t3 teammin_t3 -1.0
 x240_v1_t3 slots_t3 -1.0
 x240_v1_t3 window_x240 1.0
 x241_v2_t3 obj 0.5444300035384998
 x241_v2_t3 one_v2 1.0
 x241_v2_t3 teammax_t3 1.0
 x241_v2_t3 teammin_t3 -1.0
 x241_v2_t3 slots_t3 -1.0
 x241_v2_t3 window_x241 1.0
 x242_v2_t3 obj 0.5420786522398133
 x242_v2_t3 one_v2 1.0
 x242_v2_t3 teammax_t3 1.0
 x242_v2_t3 teammin_t3 -1.0
 x242_v2_t3 slots_t3 -1.0
 x242_v2_t3 window_x242 1.0
 x243_v2_t3 obj 0.5914191303687399
 x243_v2_t3 one_v2 1.0
 x243_v2_t3 teammax_t3 1.0
 x243_v2_t3 teammin_t3 -1.0
 x243_v2_t3 slots_t3 -1.0
 x243_v2_t3 window_x243 1.0
 x244_v2_t3 obj 0.5670388657452883
 x244_v2_t3 one_v2 1.0
 x244_v2_t3 teammax_t3 1.0
 x244_v2_t3 teammin_t3 -1.0
 x244_v2_t3 slots_t3 -1.0
 x244_v2_t3 window_x244 1.0
 x245_v2_t3 obj 0.5821678240384679
 x245_v2_t3 one_v2 1.0
 x245_v2_t3 teammax_t3 1.0
 x245_v2_t3 teammin_t3 -1.0
 x245_v2_t3 slots_t3 -1.0
 x245_v2_t3 window_x245 1.0
 x246_v2_t3 obj 0.700443281538599
 x246_v2_t3 one_v2 1.0
 x246_v2_t3 teammax_t3 1.0
 x246_v2_t3 teammin_t3 -1.0
 x246_v2_t3 slots_t3 -1.0
 x246_v2_t3 window_x246 1.0
 x247_v2_t3 obj 0.6262954319479617
 x247_v2_t3 one_v2 1.0
 x247_v2_t3 teammax_t3 1.0
 x247_v2_t3 teammin_t3 -1.0
 x247_v2_t3 slots_t3 -1.0
 x247_v2_t3 window_x247 1.0
 x248_v3_t3 obj 0.6117091432379311
 x248_v3_t3 one_v3 1.0
 x248_v3_t3 teammax_t3 1.0
 x248_v3_t3 teammin_t3 -1.0
 x248_v3_t3 slots_t3 -1.0
 x248_v3_t3 window_x248 1.0
 x249_v3_t3 obj 0.61211212694569
 x249_v3_t3 one_v3 1.0
 x249_v3_t3 teammax_t3 1.0
 x249_v3_t3 teammin_t3 -1.0
 x249_v3_t3 slots_t3 -1.0
 x249_v3_t3 window_x249 1.0
 x250_v3_t3 obj 0.6732179811860701
 x250_v3_t3 one_v3 1.0
 x250_v3_t3 teammax_t3 1.0
 x250_v3_t3 teammin_t3 -1.0
 x250_v3_t3 slots_t3 -1.0
 x250_v3_t3 window_x250 1.0
 x251_v3_t3 obj 0.6279253415082664
 x251_v3_t3 one_v3 1.0
 x251_v3_t3 teammax_t3 1.0
 x251_v3_t3 teammin_t3 -1.0
 x251_v3_t3 slots_t3 -1.0
 x251_v3_t3 window_x251 1.0
 x252_v3_t3 obj 0.6212121637980431
 x252_v3_t3 one_v3 1.0
 x252_v3_t3 teammax_t3 1.0
 x252_v3_t3 teammin_t3 -1.0
 x252_v3_t3 slots_t3 -1.0
 x252_v3_t3 window_x252 1.0
 x253_v3_t3 obj 0.6416827626379623
 x253_v3_t3 one_v3 1.0
 x253_v3_t3 teammax_t3 1.0
 x253_v3_t3 teammin_t3 -1.0
 x253_v3_t3 slots_t3 -1.0
 x253_v3_t3 window_x253 1.0
 x254_v3_t3 obj 0.68933712723494
 x254_v3_t3 one_v3 1.0
 x254_v3_t3 teammax_t3 1.0
 x254_v3_t3 teammin_t3 -1.0
 x254_v3_t3 slots_t3 -1.0
 x254_v3_t3 window_x254 1.0
 x255_v4_t3 obj 0.4453266152114562
 x255_v4_t3 one_v4 1.0
 x255_v4_t3 teammax_t3 1.0
 x255_v4_t3 teammin_t3 -1.0
 x255_v4_t3 slots_t3 -1.0
 x255_v4_t3 window_x255 1.0
 x256_v4_t3 obj 0.44700458717373986
 x256_v4_t3 one_v4 1.0
 x256_v4_t3 teammax_t3 1.0
 x256_v4_t3 teammin_t3 -1.0
 x256_v4_t3 slots_t3 -1.0
 x256_v4_t3 window_x256 1.0
 x257_v4_t3 obj 0.5951379302103749
 x257_v4_t3 one_v4 1.0
 x257_v4_t3 teammax_t3 1.0
 x257_v4_t3 teammin_t3 -1.0
 x257_v4_t3 slots_t3 -1.0
 x257_v4_t3 window_x257 1.0
 x258_v4_t3 obj 0.49006749226117907
 x258_v4_t3 one_v4 1.0
 x258_v4_t3 teammax_t3 1.0
 x258_v4_t3 teammin_t3 -1.0
 x258_v4_t3 slots_t3 -1.0
 x258_v4_t3 window_x258 1.0
 x259_v4_t3 obj 0.46558664897163327
 x259_v4_t3 one_v4 1.0
 x259_v4_t3 teammax_t3 1.0
 x259_v4_t3 teammin_t3 -1.0
 x259_v4_t3 slots_t3 -1.0
 x259_v4_t3 window_x259 1.0
 x260_v4_t3 obj 0.4527377693692415
 x260_v4_t3 one_v4 1.0
 x260_v4_t3 teammax_t3 1.0
 x260_v4_t3 teammin_t3 -1.0
 x260_v4_t3 slots_t3 -1.0
 x260_v4_t3 window_x260 1.0
 x261_v4_t3 obj 0.44641899773233096
 x261_v4_t3 one_v4 1.0
 x261_v4_t3 teammax_t3 1.0
 x261_v4_t3 teammin_t3 -1.0
 x261_v4_t3 slots_t3 -1.0
 x261_v4_t3 window_x261 1.0
 x262_v4_t3 obj 0.458798999402749
 x262_v4_t3 one_v4 1.0
 x262_v4_t3 teammax_t3 1.0
 x262_v4_t3 teammin_t3 -1.0
 x262_v4_t3 slots_t3 -1.0
 x262_v4_t3 window_x262 1.0
 x263_v4_t3 obj 0.48115622794034363
 x263_v4_t3 one_v4 1.0
 x263_v4_t3 teammax_t3 1.0
 x263_v4_t3 teammin_t3 -1.0
 x263_v4_t3 slots_t3 -1.0
 x263_v4_t3 window_x263 1.0
 x264_v4_t3 obj 0.5766054157356215
 x264_v4_t3 one_v4 1.0
 x264_v4_t3 teammax_t3 1.0
 x264_v4_t3 teammin_t3 -1.0
 x264_v4_t3 slots_t3 -1.0
 x264_v4_t3 window_x264 1.0
 x265_v5_t3 obj 0.10975203499404465
 x265_v5_t3 one_v5 1.0
 x265_v5_t3 teammax_t3 1.0
 x265_v5_t3 teammin_t3 -1.0
 x265_v5_t3 slots_t3 -1.0
 x265_v5_t3 window_x265 1.0
 x266_v5_t3 obj 0.1200156041975607
 x266_v5_t3 one_v5 1.0
 x266_v5_t3 teammax_t3 1.0
 x266_v5_t3 teammin_t3 -1.0
 x266_v5_t3 slots_t3 -1.0
 x266_v5_t3 window_x266 1.0
 x267_v5_t3 obj 0.11089412127784597
 x267_v5_t3 one_v5 1.0
 x267_v5_t3 teammax_t3 1.0
 x267_v5_t3 teammin_t3 -1.0
 x267_v5_t3 slots_t3 -1.0
 x267_v5_t3 window_x267 1.0
 x268_v5_t3 obj 0.12130240199694949
 x268_v5_t3 one_v5 1.0
 x268_v5_t3 teammax_t3 1.0
 x268_v5_t3 teammin_t3 -1.0
 x268_v5_t3 slots_t3 -1.0
 x268_v5_t3 window_x268 1.0
 x269_v5_t3 obj 0.14652020021658757
 x269_v5_t3 one_v5 1.0
 x269_v5_t3 teammax_t3 1.0
 x269_v5_t3 teammin_t3 -1.0
 x269_v5_t3 slots_t3 -1.0
 x269_v5_t3 window_x269 1.0
 x270_v5_t3 obj 0.19483064263967312
 x270_v5_t3 one_v5 1.0
 x270_v5_t3 teammax_t3 1.0
 x270_v5_t3 teammin_t3 -1.0
 x270_v5_t3 slots_t3 -1.0
 x270_v5_t3 window_x270 1.0
 x271_v5_t3 obj 0.15381122820488174
 x271_v5_t3 one_v5 1.0
 x271_v5_t3 teammax_t3 1.0
 x271_v5_t3 teammin_t3 -1.0
 x271_v5_t3 slots_t3 -1.0
 x271_v5_t3 window_x271 1.0
 x272_v6_t3 obj 0.756652438722976
 x272_v6_t3 one_v6 1.0
 x272_v6_t3 teammax_t3 1.0
 x272_v6_t3 teammin_t3 -1.0
 x272_v6_t3 slots_t3 -1.0
 x272_v6_t3 window_x272 1.0
 x273_v6_t3 obj 0.7432551849748475
 x273_v6_t3 one_v6 1.0
 x273_v6_t3 teammax_t3 1.0
 x273_v6_t3 teammin_t3 -1.0
 x273_v6_t3 slots_t3 -1.0
 x273_v6_t3 window_x273 1.0
 x274_v6_t3 obj 0.8155235562421856
 x274_v6_t3 one_v6 1.0
 x274_v6_t3 teammax_t3 1.0
 x274_v6_t3 teammin_t3 -1.0
 x274_v6_t3 slots_t3 -1.0
 x274_v6_t3 window_x274 1.0
 x275_v6_t3 obj 0.8515442531201205
 x275_v6_t3 one_v6 1.0
 x275_v6_t3 teammax_t3 1.0
 x275_v6_t3 teammin_t3 -1.0
 x275_v6_t3 slots_t3 -1.0
 x275_v6_t3 window_x275 1.0
 x276_v6_t3 obj 1.1010804231229838
 x276_v6_t3 one_v6 1.0
 x276_v6_t3 teammax_t3 1.0
 x276_v6_t3 teammin_t3 -1.0
 x276_v6_t3 slots_t3 -1.0
 x276_v6_t3 window_x276 1.0
 x277_v7_t3 obj 0.12460751246017154
 x277_v7_t3 one_v7 1.0
 x277_v7_t3 teammax_t3 1.0
 x277_v7_t3 teammin_t3 -1.0
 x277_v7_t3 slots_t3 -1.0
 x277_v7_t3 window_x277 1.0
 x278_v7_t3 obj 0.17990726313200578
 x278_v7_t3 one_v7 1.0
 x278_v7_t3 teammax_t3 1.0
 x278_v7_t3 teammin_t3 -1.0
 x278_v7_t3 slots_t3 -1.0
 x278_v7_t3 window_x278 1.0
 x279_v7_t3 obj 0.14821464708621995
 x279_v7_t3 one_v7 1.0
 x279_v7_t3 teammax_t3 1.0
 x279_v7_t3 teammin_t3 -1.0
 x279_v7_t3 slots_t3 -1.0
 x279_v7_t3 window_x279 1.0
 x280_v7_t3 obj 0.13401703070697202
 x280_v7_t3 one_v7 1.0
 x280_v7_t3 teammax_t3 1.0
 x280_v7_t3 teammin_t3 -1.0
 x280_v7_t3 slots_t3 -1.0
 x280_v7_t3 window_x280 1.0
 x281_v7_t3 obj 0.1255798693587375
 x281_v7_t3 one_v7 1.0
 x281_v7_t3 teammax_t3 1.0
 x281_v7_t3 teammin_t3 -1.0
 x281_v7_t3 slots_t3 -1.0
 x281_v7_t3 window_x281 1.0
 x282_v7_t3 obj 0.13664517473896093
 x282_v7_t3 one_v7 1.0
 x282_v7_t3 teammax_t3 1.0
 x282_v7_t3 teammin_t3 -1.0
 x282_v7_t3 slots_t3 -1.0
 x282_v7_t3 window_x282 1.0
 x283_v7_t3 obj 0.16472831001979568
 x283_v7_t3 one_v7 1.0
 x283_v7_t3 teammax_t3 1.0
 x283_v7_t3 teammin_t3 -1.0
 x283_v7_t3 slots_t3 -1.0
 x283_v7_t3 window_x283 1.0
 x284_v8_t3 obj 0.10514672326535925
 x284_v8_t3 one_v8 1.0
 x284_v8_t3 teammax_t3 1.0
 x284_v8_t3 teammin_t3 -1.0
 x284_v8_t3 slots_t3 -1.0
 x284_v8_t3 window_x284 1.0
 x285_v8_t3 obj 0.17599017752433427
 x285_v8_t3 one_v8 1.0
 x285_v8_t3 teammax_t3 1.0
 x285_v8_t3 teammin_t3 -1.0
 x285_v8_t3 slots_t3 -1.0
 x285_v8_t3 window_x285 1.0
 x286_v8_t3 obj 0.1404212742336897
 x286_v8_t3 one_v8 1.0
 x286_v8_t3 teammax_t3 1.0
 x286_v8_t3 teammin_t3 -1.0
 x286_v8_t3 slots_t3 -1.0
 x286_v8_t3 window_x286 1.0
 x287_v8_t3 obj 0.12048245097883374
 x287_v8_t3 one_v8 1.0
 x287_v8_t3 teammax_t3 1.0
 x287_v8_t3 teammin_t3 -1.0
 x287_v8_t3 slots_t3 -1.0
 x287_v8_t3 window_x287 1.0
 x288_v8_t3 obj 0.11040735287499959
 x288_v8_t3 one_v8 1.0
 x288_v8_t3 teammax_t3 1.0
 x288_v8_t3 teammin_t3 -1.0
 x288_v8_t3 slots_t3 -1.0
 x288_v8_t3 window_x288 1.0
 x289_v8_t3 obj 0.11473585909678176
 x289_v8_t3 one_v8 1.0
 x289_v8_t3 teammax_t3 1.0
 x289_v8_t3 teammin_t3 -1.0
 x289_v8_t3 slots_t3 -1.0
 x289_v8_t3 window_x289 1.0
 x290_v8_t3 obj 0.15564797658375712
 x290_v8_t3 one_v8 1.0
 x290_v8_t3 teammax_t3 1.0
 x290_v8_t3 teammin_t3 -1.0
 x290_v8_t3 slots_t3 -1.0
 x290_v8_t3 window_x290 1.0
 x291_v8_t3 obj 0.2919131776238694
 x291_v8_t3 one_v8 1.0
 x291_v8_t3 teammax_t3 1.0
 x291_v8_t3 teammin_t3 -1.0
 x291_v8_t3 slots_t3 -1.0
 x291_v8_t3 window_x291 1.0
 x292_v9_t3 obj 0.6579623482228575
 x292_v9_t3 one_v9 1.0
 x292_v9_t3 teammax_t3 1.0
 x292_v9_t3 teammin_t3 -1.0
 x292_v9_t3 slots_t3 -1.0
 x292_v9_t3 window_x292 1.0
 x293_v9_t3 obj 0.6579623482228575
 x293_v9_t3 one_v9 1.0
 x293_v9_t3 teammax_t3 1.0
 x293_v9_t3 teammin_t3 -1.0
 x293_v9_t3 slots_t3 -1.0
 x293_v9_t3 window_x293 1.0
 x294_v9_t3 obj 0.6579623482228575
 x294_v9_t3 one_v9 1.0
 x294_v9_t3 teammax_t3 1.0
 x294_v9_t3 teammin_t3 -1.0
 x294_v9_t3 slots_t3 -1.0
 x294_v9_t3 window_x294 1.0
 x295_v9_t3 obj 0.6579623482228575
 x295_v9_t3 one_v9 1.0
 x295_v9_t3 teammax_t3 1.0
 x295_v9_t3 teammin_t3 -1.0
 x295_v9_t3 slots_t3 -1.0
 x295_v9_t3 window_x295 1.0
 x296_v9_t3 obj 0.6579623482228575
 x296_v9_t3 one_v9 1.0
 x296_v9_t3 teammax_t3 1.0
 x296_v9_t3 teammin_t3 -1.0
 x296_v9_t3 slots_t3 -1.0
 x296_v9_t3 window_x296 1.0
 x297_v10_t3 obj 0.45074613422746995
 x297_v10_t3 one_v10 1.0
 x297_v10_t3 teammax_t3 1.0
 x297_v10_t3 teammin_t3 -1.0
 x297_v10_t3 slots_t3 -1.0
 x297_v10_t3 window_x297 1.0
 x298_v10_t3 obj 0.44809614965989797
 x298_v10_t3 one_v10 1.0
 x298_v10_t3 teammax_t3 1.0
 x298_v10_t3 teammin_t3 -1.0
 x298_v10_t3 slots_t3 -1.0
 x298_v10_t3 window_x298 1.0
 x299_v10_t3 obj 0.45033478468489896
 x299_v10_t3 one_v10 1.0
 x299_v10_t3 teammax_t3 1.0
 x299_v10_t3 teammin_t3 -1.0
 x299_v10_t3 slots_t3 -1.0
 x299_v10_t3 window_x299 1.0
 x300_v10_t3 obj 0.5113944682125395
 x300_v10_t3 one_v10 1.0
 x300_v10_t3 teammax_t3 1.0
 x300_v10_t3 teammin_t3 -1.0
 x300_v10_t3 slots_t3 -1.0
 x300_v10_t3 window_x300 1.0
 x301_v10_t3 obj 0.47706207769045245
 x301_v10_t3 one_v10 1.0
 x301_v10_t3 teammax_t3 1.0
 x301_v10_t3 teammin_t3 -1.0
 x301_v10_t3 slots_t3 -1.0
 x301_v10_t3 window_x301 1.0
 x302_v0_t0 obj 0.357923037975341
 x302_v0_t0 one_v0 1.0
 x302_v0_t0 teammax_t0 1.0
 x302_v0_t0 teammin_t0 -1.0
 x302_v0_t0 slots_t0 -1.0
 x302_v0_t0 window_x302 1.0
 x303_v0_t0 obj 0.3880993490054479
 x303_v0_t0 one_v0 1.0
 x303_v0_t0 teammax_t0 1.0
 x303_v0_t0 teammin_t0 -1.0
 x303_v0_t0 slots_t0 -1.0
 x303_v0_t0 window_x303 1.0
 x304_v0_t0 obj 0.49494941435701356
 x304_v0_t0 one_v0 1.0
 x304_v0_t0 teammax_t0 1.0
 x304_v0_t0 teammin_t0 -1.0
 x304_v0_t0 slots_t0 -1.0
 x304_v0_t0 window_x304 1.0
 x305_v0_t0 obj 0.3880993490054479
 x305_v0_t0 one_v0 1.0
 x305_v0_t0 teammax_t0 1.0
 x305_v0_t0 teammin_t0 -1.0
 x305_v0_t0 slots_t0 -1.0
 x305_v0_t0 window_x305 1.0
 x306_v0_t0 obj 0.3908792513668933
 x306_v0_t0 one_v0 1.0
 x306_v0_t0 teammax_t0 1.0
 x306_v0_t0 teammin_t0 -1.0
 x306_v0_t0 slots_t0 -1.0
 x306_v0_t0 window_x306 1.0
 x307_v1_t0 obj 1.0792360517969108
 x307_v1_t0 one_v1 1.0
 x307_v1_t0 teammax_t0 1.0
 x307_v1_t0 teammin_t0 -1.0
 x307_v1_t0 slots_t0 -1.0
 x307_v1_t0 window_x307 1.0
 x308_v1_t0 obj 1.0797697986993815
 x308_v1_t0 one_v1 1.0
 x308_v1_t0 teammax_t0 1.0
 x308_v1_t0 teammin_t0 -1.0
 x308_v1_t0 slots_t0 -1.0
 x308_v1_t0 window_x308 1.0
 x309_v1_t0 obj 1.2389460598381747
 x309_v1_t0 one_v1 1.0
 x309_v1_t0 teammax_t0 1.0
 x309_v1_t0 teammin_t0 -1.0
 x309_v1_t0 slots_t0 -1.0
 x309_v1_t0 window_x309 1.0
 x310_v1_t0 obj 1.2389460598381747
 x310_v1_t0 one_v1 1.0
 x310_v1_t0 teammax_t0 1.0
 x310_v1_t0 teammin_t0 -1.0
 x310_v1_t0 slots_t0 -1.0
 x310_v1_t0 window_x310 1.0
 x311_v1_t0 obj 1.2389460598381747
 x311_v1_t0 one_v1 1.0
 x311_v1_t0 teammax_t0 1.0
 x311_v1_t0 teammin_t0 -1.0
 x311_v1_t0 slots_t0 -1.0
 x311_v1_t0 window_x311 1.0
 x312_v2_t0 obj 0.7077384374016358
 x312_v2_t0 one_v2 1.0
 x312_v2_t0 teammax_t0 1.0
 x312_v2_t0 teammin_t0 -1.0
 x312_v2_t0 slots_t0 -1.0
 x312_v2_t0 window_x312 1.0
 x313_v2_t0 obj 0.7258930707804538
 x313_v2_t0 one_v2 1.0
 x313_v2_t0 teammax_t0 1.0
 x313_v2_t0 teammin_t0 -1.0
 x313_v2_t0 slots_t0 -1.0
 x313_v2_t0 window_x313 1.0
 x314_v2_t0 obj 0.739744730637782
 x314_v2_t0 one_v2 1.0
 x314_v2_t0 teammax_t0 1.0
 x314_v2_t0 teammin_t0 -1.0
 x314_v2_t0 slots_t0 -1.0
 x314_v2_t0 window_x314 1.0
 x315_v2_t0 obj 0.7329037298964964
 x315_v2_t0 one_v2 1.0
 x315_v2_t0 teammax_t0 1.0
 x315_v2_t0 teammin_t0 -1.0
 x315_v2_t0 slots_t0 -1.0
 x315_v2_t0 window_x315 1.0
 x316_v2_t0 obj 0.7527106879638095
 x316_v2_t0 one_v2 1.0
 x316_v2_t0 teammax_t0 1.0
 x316_v2_t0 teammin_t0 -1.0
 x316_v2_t0 slots_t0 -1.0
 x316_v2_t0 window_x316 1.0
 x317_v3_t0 obj 0.8763143183266136
 x317_v3_t0 one_v3 1.0
 x317_v3_t0 teammax_t0 1.0
 x317_v3_t0 teammin_t0 -1.0
 x317_v3_t0 slots_t0 -1.0
 x317_v3_t0 window_x317 1.0
 x318_v3_t0 obj 0.8777974424607
 x318_v3_t0 one_v3 1.0
 x318_v3_t0 teammax_t0 1.0
 x318_v3_t0 teammin_t0 -1.0
 x318_v3_t0 slots_t0 -1.0
 x318_v3_t0 window_x318 1.0
 x319_v3_t0 obj 0.8732756006383356
 x319_v3_t0 one_v3 1.0
 x319_v3_t0 teammax_t0 1.0
 x319_v3_t0 teammin_t0 -1.0
 x319_v3_t0 slots_t0 -1.0
 x319_v3_t0 window_x319 1.0
 x320_v3_t0 obj 0.8732756006383356
 x320_v3_t0 one_v3 1.0
 x320_v3_t0 teammax_t0 1.0
 x320_v3_t0 teammin_t0 -1.0
 x320_v3_t0 slots_t0 -1.0
 x320_v3_t0 window_x320 1.0
 x321_v3_t0 obj 0.8732756006383356
 x321_v3_t0 one_v3 1.0
 x321_v3_t0 teammax_t0 1.0
 x321_v3_t0 teammin_t0 -1.0
 x321_v3_t0 slots_t0 -1.0
 x321_v3_t0 window_x321 1.0
 x322_v4_t0 obj 0.8664950160329383
 x322_v4_t0 one_v4 1.0
 x322_v4_t0 teammax_t0 1.0
 x322_v4_t0 teammin_t0 -1.0
 x322_v4_t0 slots_t0 -1.0
 x322_v4_t0 window_x322 1.0
 x323_v4_t0 obj 0.8850507473371664
 x323_v4_t0 one_v4 1.0
 x323_v4_t0 teammax_t0 1.0
 x323_v4_t0 teammin_t0 -1.0
 x323_v4_t0 slots_t0 -1.0
 x323_v4_t0 window_x323 1.0
 x324_v4_t0 obj 0.8973788647574986
 x324_v4_t0 one_v4 1.0
 x324_v4_t0 teammax_t0 1.0
 x324_v4_t0 teammin_t0 -1.0
 x324_v4_t0 slots_t0 -1.0
 x324_v4_t0 window_x324 1.0
 x325_v4_t0 obj 0.8810902534544486
 x325_v4_t0 one_v4 1.0
 x325_v4_t0 teammax_t0 1.0
 x325_v4_t0 teammin_t0 -1.0
 x325_v4_t0 slots_t0 -1.0
 x325_v4_t0 window_x325 1.0
 x326_v4_t0 obj 0.9159345960617268
 x326_v4_t0 one_v4 1.0
 x326_v4_t0 teammax_t0 1.0
 x326_v4_t0 teammin_t0 -1.0
 x326_v4_t0 slots_t0 -1.0
 x326_v4_t0 window_x326 1.0
 x327_v5_t0 obj 0.4125824670733699
 x327_v5_t0 one_v5 1.0
 x327_v5_t0 teammax_t0 1.0
 x327_v5_t0 teammin_t0 -1.0
 x327_v5_t0 slots_t0 -1.0
 x327_v5_t0 window_x327 1.0
 x328_v5_t0 obj 0.4226042527969812
 x328_v5_t0 one_v5 1.0
 x328_v5_t0 teammax_t0 1.0
 x328_v5_t0 teammin_t0 -1.0
 x328_v5_t0 slots_t0 -1.0
 x328_v5_t0 window_x328 1.0
 x329_v5_t0 obj 0.4460903162239941
 x329_v5_t0 one_v5 1.0
 x329_v5_t0 teammax_t0 1.0
 x329_v5_t0 teammin_t0 -1.0
 x329_v5_t0 slots_t0 -1.0
 x329_v5_t0 window_x329 1.0
 x330_v5_t0 obj 0.4313971930380058
 x330_v5_t0 one_v5 1.0
 x330_v5_t0 teammax_t0 1.0
 x330_v5_t0 teammin_t0 -1.0
 x330_v5_t0 slots_t0 -1.0
 x330_v5_t0 window_x330 1.0
 x331_v5_t0 obj 0.4463523128147482
 x331_v5_t0 one_v5 1.0
 x331_v5_t0 teammax_t0 1.0
 x331_v5_t0 teammin_t0 -1.0
 x331_v5_t0 slots_t0 -1.0
 x331_v5_t0 window_x331 1.0
 x332_v6_t0 obj 0.919873469849738
 x332_v6_t0 one_v6 1.0
 x332_v6_t0 teammax_t0 1.0
 x332_v6_t0 teammin_t0 -1.0
 x332_v6_t0 slots_t0 -1.0
 x332_v6_t0 window_x332 1.0
 x333_v6_t0 obj 0.9276477258553728
 x333_v6_t0 one_v6 1.0
 x333_v6_t0 teammax_t0 1.0
 x333_v6_t0 teammin_t0 -1.0
 x333_v6_t0 slots_t0 -1.0
 x333_v6_t0 window_x333 1.0
 x334_v6_t0 obj 0.9088126044125657
 x334_v6_t0 one_v6 1.0
 x334_v6_t0 teammax_t0 1.0
 x334_v6_t0 teammin_t0 -1.0
 x334_v6_t0 slots_t0 -1.0
 x334_v6_t0 window_x334 1.0
 x335_v6_t0 obj 0.9088126044125657
 x335_v6_t0 one_v6 1.0
 x335_v6_t0 teammax_t0 1.0
 x335_v6_t0 teammin_t0 -1.0
 x335_v6_t0 slots_t0 -1.0
 x335_v6_t0 window_x335 1.0
 x336_v6_t0 obj 0.9088126044125657
 x336_v6_t0 one_v6 1.0
 x336_v6_t0 teammax_t0 1.0
 x336_v6_t0 teammin_t0 -1.0
 x336_v6_t0 slots_t0 -1.0
 x336_v6_t0 window_x336 1.0
 x337_v7_t0 obj 0.567165239588818
 x337_v7_t0 one_v7 1.0
 x337_v7_t0 teammax_t0 1.0
 x337_v7_t0 teammin_t0 -1.0
 x337_v7_t0 slots_t0 -1.0
 x337_v7_t0 window_x337 1.0
 x338_v7_t0 obj 0.5758427826910459
 x338_v7_t0 one_v7 1.0
 x338_v7_t0 teammax_t0 1.0
 x338_v7_t0 teammin_t0 -1.0
 x338_v7_t0 slots_t0 -1.0
 x338_v7_t0 window_x338 1.0
 x339_v7_t0 obj 0.6592042557365494
 x339_v7_t0 one_v7 1.0
 x339_v7_t0 teammax_t0 1.0
 x339_v7_t0 teammin_t0 -1.0
 x339_v7_t0 slots_t0 -1.0
 x339_v7_t0 window_x339 1.0
 x340_v7_t0 obj 0.6005090841411231
 x340_v7_t0 one_v7 1.0
 x340_v7_t0 teammax_t0 1.0
 x340_v7_t0 teammin_t0 -1.0
 x340_v7_t0 slots_t0 -1.0
 x340_v7_t0 window_x340 1.0
 x341_v7_t0 obj 0.6005090841411231
 x341_v7_t0 one_v7 1.0
 x341_v7_t0 teammax_t0 1.0
 x341_v7_t0 teammin_t0 -1.0
 x341_v7_t0 slots_t0 -1.0
 x341_v7_t0 window_x341 1.0
 x342_v8_t0 obj 0.36162216141682246
 x342_v8_t0 one_v8 1.0
 x342_v8_t0 teammax_t0 1.0
 x342_v8_t0 teammin_t0 -1.0
 x342_v8_t0 slots_t0 -1.0
 x342_v8_t0 window_x342 1.0
 x343_v8_t0 obj 0.3901898227261018
 x343_v8_t0 one_v8 1.0
 x343_v8_t0 teammax_t0 1.0
 x343_v8_t0 teammin_t0 -1.0
 x343_v8_t0 slots_t0 -1.0
 x343_v8_t0 window_x343 1.0
 x344_v8_t0 obj 0.3901898227261018
 x344_v8_t0 one_v8 1.0
 x344_v8_t0 teammax_t0 1.0
 x344_v8_t0 teammin_t0 -1.0
 x344_v8_t0 slots_t0 -1.0
 x344_v8_t0 window_x344 1.0
 x345_v8_t0 obj 0.3914432832401744
 x345_v8_t0 one_v8 1.0
 x345_v8_t0 teammax_t0 1.0
 x345_v8_t0 teammin_t0 -1.0
 x345_v8_t0 slots_t0 -1.0
 x345_v8_t0 window_x345 1.0
 x346_v8_t0 obj 0.4455717858042568
 x346_v8_t0 one_v8 1.0
 x346_v8_t0 teammax_t0 1.0
 x346_v8_t0 teammin_t0 -1.0
 x346_v8_t0 slots_t0 -1.0
 x346_v8_t0 window_x346 1.0
 x347_v9_t0 obj 0.8498483309473732
 x347_v9_t0 one_v9 1.0
 x347_v9_t0 teammax_t0 1.0
 x347_v9_t0 teammin_t0 -1.0
 x347_v9_t0 slots_t0 -1.0
 x347_v9_t0 window_x347 1.0
 x348_v9_t0 obj 0.8498483309473732
 x348_v9_t0 one_v9 1.0
 x348_v9_t0 teammax_t0 1.0
 x348_v9_t0 teammin_t0 -1.0
 x348_v9_t0 slots_t0 -1.0
 x348_v9_t0 window_x348 1.0
 x349_v9_t0 obj 0.8091631603185981
 x349_v9_t0 one_v9 1.0
 x349_v9_t0 teammax_t0 1.0
 x349_v9_t0 teammin_t0 -1.0
 x349_v9_t0 slots_t0 -1.0
 x349_v9_t0 window_x349 1.0
 x350_v9_t0 obj 0.8091631603185981
 x350_v9_t0 one_v9 1.0
 x350_v9_t0 teammax_t0 1.0
 x350_v9_t0 teammin_t0 -1.0
 x350_v9_t0 slots_t0 -1.0
 x350_v9_t0 window_x350 1.0
 x351_v9_t0 obj 0.8091631603185981
 x351_v9_t0 one_v9 1.0
 x351_v9_t0 teammax_t0 1.0
 x351_v9_t0 teammin_t0 -1.0
 x351_v9_t0 slots_t0 -1.0
 x351_v9_t0 window_x351 1.0
 x352_v10_t0 obj 0.1400480574104029
 x352_v10_t0 one_v10 1.0
 x352_v10_t0 teammax_t0 1.0
 x352_v10_t0 teammin_t0 -1.0
 x352_v10_t0 slots_t0 -1.0
 x352_v10_t0 window_x352 1.0
 x353_v10_t0 obj 0.1609294001100971
 x353_v10_t0 one_v10 1.0
 x353_v10_t0 teammax_t0 1.0
 x353_v10_t0 teammin_t0 -1.0
 x353_v10_t0 slots_t0 -1.0
 x353_v10_t0 window_x353 1.0
 x354_v10_t0 obj 0.17955622965185503
 x354_v10_t0 one_v10 1.0
 x354_v10_t0 teammax_t0 1.0
 x354_v10_t0 teammin_t0 -1.0
 x354_v10_t0 slots_t0 -1.0
 x354_v10_t0 window_x354 1.0
 x355_v10_t0 obj 0.1897477281029449
 x355_v10_t0 one_v10 1.0
 x355_v10_t0 teammax_t0 1.0
 x355_v10_t0 teammin_t0 -1.0
 x355_v10_t0 slots_t0 -1.0
 x355_v10_t0 window_x355 1.0
 x356_v10_t0 obj 0.20310235019510298
 x356_v10_t0 one_v10 1.0
 x356_v10_t0 teammax_t0 1.0
 x356_v10_t0 teammin_t0 -1.0
 x356_v10_t0 slots_t0 -1.0
 x356_v10_t0 window_x356 1.0
 x357_v0_t1 obj 1.0367116609407976
 x357_v0_t1 one_v0 1.0
 x357_v0_t1 teammax_t1 1.0
 x357_v0_t1 teammin_t1 -1.0
 x357_v0_t1 slots_t1 -1.0
 x357_v0_t1 window_x357 1.0
 x358_v0_t1 obj 1.0317052774007256
 x358_v0_t1 one_v0 1.0
 x358_v0_t1 teammax_t1 1.0
 x358_v0_t1 teammin_t1 -1.0
 x358_v0_t1 slots_t1 -1.0
 x358_v0_t1 window_x358 1.0
 x359_v0_t1 obj 1.0925638545234955
 x359_v0_t1 one_v0 1.0
 x359_v0_t1 teammax_t1 1.0
 x359_v0_t1 teammin_t1 -1.0
 x359_v0_t1 slots_t1 -1.0
 x359_v0_t1 window_x359 1.0
 x360_v0_t1 obj 1.162361077446485
 x360_v0_t1 one_v0 1.0
 x360_v0_t1 teammax_t1 1.0
 x360_v0_t1 teammin_t1 -1.0
 x360_v0_t1 slots_t1 -1.0
 x360_v0_t1 window_x360 1.0
 x361_v0_t1 obj 1.2884524357812923
 x361_v0_t1 one_v0 1.0
 x361_v0_t1 teammax_t1 1.0
 x361_v0_t1 teammin_t1 -1.0
 x361_v0_t1 slots_t1 -1.0
 x361_v0_t1 window_x361 1.0
 x362_v1_t1 obj 0.31016053283733824
 x362_v1_t1 one_v1 1.0
 x362_v1_t1 teammax_t1 1.0
 x362_v1_t1 teammin_t1 -1.0
 x362_v1_t1 slots_t1 -1.0
 x362_v1_t1 window_x362 1.0
 x363_v1_t1 obj 0.32269494306174173
 x363_v1_t1 one_v1 1.0
 x363_v1_t1 teammax_t1 1.0
 x363_v1_t1 teammin_t1 -1.0
 x363_v1_t1 slots_t1 -1.0
 x363_v1_t1 window_x363 1.0
 x364_v1_t1 obj 0.30950666126055404
 x364_v1_t1 one_v1 1.0
 x364_v1_t1 teammax_t1 1.0
 x364_v1_t1 teammin_t1 -1.0
 x364_v1_t1 slots_t1 -1.0
 x364_v1_t1 window_x364 1.0
 x365_v1_t1 obj 0.31016053283733824
 x365_v1_t1 one_v1 1.0
 x365_v1_t1 teammax_t1 1.0
 x365_v1_t1 teammin_t1 -1.0
 x365_v1_t1 slots_t1 -1.0
 x365_v1_t1 window_x365 1.0
 x366_v1_t1 obj 0.30456168969370434
 x366_v1_t1 one_v1 1.0
 x366_v1_t1 teammax_t1 1.0
 x366_v1_t1 teammin_t1 -1.0
 x366_v1_t1 slots_t1 -1.0
 x366_v1_t1 window_x366 1.0
 x367_v2_t1 obj 0.6659231524475078
 x367_v2_t1 one_v2 1.0
 x367_v2_t1 teammax_t1 1.0
 x367_v2_t1 teammin_t1 -1.0
 x367_v2_t1 slots_t1 -1.0
 x367_v2_t1 window_x367 1.0
 x368_v2_t1 obj 0.6566158418569026
 x368_v2_t1 one_v2 1.0
 x368_v2_t1 teammax_t1 1.0
 x368_v2_t1 teammin_t1 -1.0
 x368_v2_t1 slots_t1 -1.0
 x368_v2_t1 window_x368 1.0
 x369_v2_t1 obj 0.6785805958682598
 x369_v2_t1 one_v2 1.0
 x369_v2_t1 teammax_t1 1.0
 x369_v2_t1 teammin_t1 -1.0
 x369_v2_t1 slots_t1 -1.0
 x369_v2_t1 window_x369 1.0
 x370_v2_t1 obj 0.6692732852776545
 x370_v2_t1 one_v2 1.0
 x370_v2_t1 teammax_t1 1.0
 x370_v2_t1 teammin_t1 -1.0
 x370_v2_t1 slots_t1 -1.0
 x370_v2_t1 window_x370 1.0
 x371_v2_t1 obj 0.6883843013545142
 x371_v2_t1 one_v2 1.0
 x371_v2_t1 teammax_t1 1.0
 x371_v2_t1 teammin_t1 -1.0
 x371_v2_t1 slots_t1 -1.0
 x371_v2_t1 window_x371 1.0
 x372_v3_t1 obj 0.39146553986552546
 x372_v3_t1 one_v3 1.0
 x372_v3_t1 teammax_t1 1.0
 x372_v3_t1 teammin_t1 -1.0
 x372_v3_t1 slots_t1 -1.0
 x372_v3_t1 window_x372 1.0
 x373_v3_t1 obj 0.39177940544105605
 x373_v3_t1 one_v3 1.0
 x373_v3_t1 teammax_t1 1.0
 x373_v3_t1 teammin_t1 -1.0
 x373_v3_t1 slots_t1 -1.0
 x373_v3_t1 window_x373 1.0
 x374_v3_t1 obj 0.47335548033736774
 x374_v3_t1 one_v3 1.0
 x374_v3_t1 teammax_t1 1.0
 x374_v3_t1 teammin_t1 -1.0
 x374_v3_t1 slots_t1 -1.0
 x374_v3_t1 window_x374 1.0
 x375_v3_t1 obj 0.44090677526343
 x375_v3_t1 one_v3 1.0
 x375_v3_t1 teammax_t1 1.0
 x375_v3_t1 teammin_t1 -1.0
 x375_v3_t1 slots_t1 -1.0
 x375_v3_t1 window_x375 1.0
 x376_v3_t1 obj 0.5459822465073353
 x376_v3_t1 one_v3 1.0
 x376_v3_t1 teammax_t1 1.0
 x376_v3_t1 teammin_t1 -1.0
 x376_v3_t1 slots_t1 -1.0
 x376_v3_t1 window_x376 1.0
 x377_v4_t1 obj 0.7196696828326126
 x377_v4_t1 one_v4 1.0
 x377_v4_t1 teammax_t1 1.0
 x377_v4_t1 teammin_t1 -1.0
 x377_v4_t1 slots_t1 -1.0
 x377_v4_t1 window_x377 1.0
 x378_v4_t1 obj 0.7119632728663725
 x378_v4_t1 one_v4 1.0
 x378_v4_t1 teammax_t1 1.0
 x378_v4_t1 teammin_t1 -1.0
 x378_v4_t1 slots_t1 -1.0
 x378_v4_t1 window_x378 1.0
 x379_v4_t1 obj 0.851538111232417
 x379_v4_t1 one_v4 1.0
 x379_v4_t1 teammax_t1 1.0
 x379_v4_t1 teammin_t1 -1.0
 x379_v4_t1 slots_t1 -1.0
 x379_v4_t1 window_x379 1.0
 x380_v4_t1 obj 0.7505535315571727
 x380_v4_t1 one_v4 1.0
 x380_v4_t1 teammax_t1 1.0
 x380_v4_t1 teammin_t1 -1.0
 x380_v4_t1 slots_t1 -1.0
 x380_v4_t1 window_x380 1.0
 x381_v4_t1 obj 0.7428471215909327
 x381_v4_t1 one_v4 1.0
 x381_v4_t1 teammax_t1 1.0
 x381_v4_t1 teammin_t1 -1.0
 x381_v4_t1 slots_t1 -1.0
 x381_v4_t1 window_x381 1.0
 x382_v5_t1 obj 1.1809446571311137
 x382_v5_t1 one_v5 1.0
 x382_v5_t1 teammax_t1 1.0
 x382_v5_t1 teammin_t1 -1.0
 x382_v5_t1 slots_t1 -1.0
 x382_v5_t1 window_x382 1.0
 x383_v5_t1 obj 1.1742719715680354
 x383_v5_t1 one_v5 1.0
 x383_v5_t1 teammax_t1 1.0
 x383_v5_t1 teammin_t1 -1.0
 x383_v5_t1 slots_t1 -1.0
 x383_v5_t1 window_x383 1.0
 x384_v5_t1 obj 1.2076087143247287
 x384_v5_t1 one_v5 1.0
 x384_v5_t1 teammax_t1 1.0
 x384_v5_t1 teammin_t1 -1.0
 x384_v5_t1 slots_t1 -1.0
 x384_v5_t1 window_x384 1.0
 x385_v5_t1 obj 1.3692997324306746
 x385_v5_t1 one_v5 1.0
 x385_v5_t1 teammax_t1 1.0
 x385_v5_t1 teammin_t1 -1.0
 x385_v5_t1 slots_t1 -1.0
 x385_v5_t1 window_x385 1.0
 x386_v5_t1 obj 1.2984318575334326
 x386_v5_t1 one_v5 1.0
 x386_v5_t1 teammax_t1 1.0
 x386_v5_t1 teammin_t1 -1.0
 x386_v5_t1 slots_t1 -1.0
 x386_v5_t1 window_x386 1.0
 x387_v6_t1 obj 0.35414272873976693
 x387_v6_t1 one_v6 1.0
 x387_v6_t1 teammax_t1 1.0
 x387_v6_t1 teammin_t1 -1.0
 x387_v6_t1 slots_t1 -1.0
 x387_v6_t1 window_x387 1.0
 x388_v6_t1 obj 0.36896493081222326
 x388_v6_t1 one_v6 1.0
 x388_v6_t1 teammax_t1 1.0
 x388_v6_t1 teammin_t1 -1.0
 x388_v6_t1 slots_t1 -1.0
 x388_v6_t1 window_x388 1.0
 x389_v6_t1 obj 0.3594125844117662
 x389_v6_t1 one_v6 1.0
 x389_v6_t1 teammax_t1 1.0
 x389_v6_t1 teammin_t1 -1.0
 x389_v6_t1 slots_t1 -1.0
 x389_v6_t1 window_x389 1.0
 x390_v6_t1 obj 0.4058477476071468
 x390_v6_t1 one_v6 1.0
 x390_v6_t1 teammax_t1 1.0
 x390_v6_t1 teammin_t1 -1.0
 x390_v6_t1 slots_t1 -1.0
 x390_v6_t1 window_x390 1.0
 x391_v6_t1 obj 0.5026907130767942
 x391_v6_t1 one_v6 1.0
 x391_v6_t1 teammax_t1 1.0
 x391_v6_t1 teammin_t1 -1.0
 x391_v6_t1 slots_t1 -1.0
 x391_v6_t1 window_x391 1.0
 x392_v7_t1 obj 1.149607853878917
 x392_v7_t1 one_v7 1.0
 x392_v7_t1 teammax_t1 1.0
 x392_v7_t1 teammin_t1 -1.0
 x392_v7_t1 slots_t1 -1.0
 x392_v7_t1 window_x392 1.0
 x393_v7_t1 obj 1.1379255808235942
 x393_v7_t1 one_v7 1.0
 x393_v7_t1 teammax_t1 1.0
 x393_v7_t1 teammin_t1 -1.0
 x393_v7_t1 slots_t1 -1.0
 x393_v7_t1 window_x393 1.0
 x394_v7_t1 obj 1.1729862922680225
 x394_v7_t1 one_v7 1.0
 x394_v7_t1 teammax_t1 1.0
 x394_v7_t1 teammin_t1 -1.0
 x394_v7_t1 slots_t1 -1.0
 x394_v7_t1 window_x394 1.0
 x395_v7_t1 obj 1.2538690653398779
 x395_v7_t1 one_v7 1.0
 x395_v7_t1 teammax_t1 1.0
 x395_v7_t1 teammin_t1 -1.0
 x395_v7_t1 slots_t1 -1.0
 x395_v7_t1 window_x395 1.0
 x396_v7_t1 obj 1.242186792284555
 x396_v7_t1 one_v7 1.0
 x396_v7_t1 teammax_t1 1.0
 x396_v7_t1 teammin_t1 -1.0
 x396_v7_t1 slots_t1 -1.0
 x396_v7_t1 window_x396 1.0
 x397_v8_t1 obj 1.0208898745249755
 x397_v8_t1 one_v8 1.0
 x397_v8_t1 teammax_t1 1.0
 x397_v8_t1 teammin_t1 -1.0
 x397_v8_t1 slots_t1 -1.0
 x397_v8_t1 window_x397 1.0
 x398_v8_t1 obj 1.0578717126498716
 x398_v8_t1 one_v8 1.0
 x398_v8_t1 teammax_t1 1.0
 x398_v8_t1 teammin_t1 -1.0
 x398_v8_t1 slots_t1 -1.0
 x398_v8_t1 window_x398 1.0
 x399_v8_t1 obj 1.0562557171608573
 x399_v8_t1 one_v8 1.0
 x399_v8_t1 teammax_t1 1.0
 x399_v8_t1 teammin_t1 -1.0
 x399_v8_t1 slots_t1 -1.0
 x399_v8_t1 window_x399 1.0
 x400_v8_t1 obj 1.070267931132225
 x400_v8_t1 one_v8 1.0
 x400_v8_t1 teammax_t1 1.0
 x400_v8_t1 teammin_t1 -1.0
 x400_v8_t1 slots_t1 -1.0
 x400_v8_t1 window_x400 1.0
 x401_v8_t1 obj 1.0686519356432107
 x401_v8_t1 one_v8 1.0
 x401_v8_t1 teammax_t1 1.0
 x401_v8_t1 teammin_t1 -1.0
 x401_v8_t1 slots_t1 -1.0
 x401_v8_t1 window_x401 1.0
 x402_v9_t1 obj 0.9718325028447812
 x402_v9_t1 one_v9 1.0
 x402_v9_t1 teammax_t1 1.0
 x402_v9_t1 teammin_t1 -1.0
 x402_v9_t1 slots_t1 -1.0
 x402_v9_t1 window_x402 1.0
 x403_v9_t1 obj 0.9718325028447812
 x403_v9_t1 one_v9 1.0
 x403_v9_t1 teammax_t1 1.0
 x403_v9_t1 teammin_t1 -1.0
 x403_v9_t1 slots_t1 -1.0
 x403_v9_t1 window_x403 1.0
 x404_v9_t1 obj 0.9664754665220905
 x404_v9_t1 one_v9 1.0
 x404_v9_t1 teammax_t1 1.0
 x404_v9_t1 teammin_t1 -1.0
 x404_v9_t1 slots_t1 -1.0
 x404_v9_t1 window_x404 1.0
 x405_v9_t1 obj 0.9664754665220905
 x405_v9_t1 one_v9 1.0
 x405_v9_t1 teammax_t1 1.0
 x405_v9_t1 teammin_t1 -1.0
 x405_v9_t1 slots_t1 -1.0
 x405_v9_t1 window_x405 1.0
 x406_v9_t1 obj 0.9718325028447812
 x406_v9_t1 one_v9 1.0
 x406_v9_t1 teammax_t1 1.0
 x406_v9_t1 teammin_t1 -1.0
 x406_v9_t1 slots_t1 -1.0
 x406_v9_t1 window_x406 1.0
 x407_v10_t1 obj 1.1711630142548588
 x407_v10_t1 one_v10 1.0
 x407_v10_t1 teammax_t1 1.0
 x407_v10_t1 teammin_t1 -1.0
 x407_v10_t1 slots_t1 -1.0
 x407_v10_t1 window_x407 1.0
 x408_v10_t1 obj 1.17222447741441
 x408_v10_t1 one_v10 1.0
 x408_v10_t1 teammax_t1 1.0
 x408_v10_t1 teammin_t1 -1.0
 x408_v10_t1 slots_t1 -1.0
 x408_v10_t1 window_x408 1.0
 x409_v10_t1 obj 1.1671484771570528
 x409_v10_t1 one_v10 1.0
 x409_v10_t1 teammax_t1 1.0
 x409_v10_t1 teammin_t1 -1.0
 x409_v10_t1 slots_t1 -1.0
 x409_v10_t1 window_x409 1.0
 x410_v10_t1 obj 1.168209940316604
 x410_v10_t1 one_v10 1.0
 x410_v10_t1 teammax_t1 1.0
 x410_v10_t1 teammin_t1 -1.0
 x410_v10_t1 slots_t1 -1.0
 x410_v10_t1 window_x410 1.0
 x411_v10_t1 obj 1.1957705979576578
 x411_v10_t1 one_v10 1.0
 x411_v10_t1 teammax_t1 1.0
 x411_v10_t1 teammin_t1 -1.0
 x411_v10_t1 slots_t1 -1.0
 x411_v10_t1 window_x411 1.0
 x412_v0_t2 obj 0.1657795343003304
 x412_v0_t2 one_v0 1.0
 x412_v0_t2 teammax_t2 1.0
 x412_v0_t2 teammin_t2 -1.0
 x412_v0_t2 slots_t2 -1.0
 x412_v0_t2 window_x412 1.0
 x413_v0_t2 obj 0.17381201279603825
 x413_v0_t2 one_v0 1.0
 x413_v0_t2 teammax_t2 1.0
 x413_v0_t2 teammin_t2 -1.0
 x413_v0_t2 slots_t2 -1.0
 x413_v0_t2 window_x413 1.0
 x414_v0_t2 obj 0.22011893897175797
 x414_v0_t2 one_v0 1.0
 x414_v0_t2 teammax_t2 1.0
 x414_v0_t2 teammin_t2 -1.0
 x414_v0_t2 slots_t2 -1.0
 x414_v0_t2 window_x414 1.0
 x415_v0_t2 obj 0.23159541733546485
 x415_v0_t2 one_v0 1.0
 x415_v0_t2 teammax_t2 1.0
 x415_v0_t2 teammin_t2 -1.0
 x415_v0_t2 slots_t2 -1.0
 x415_v0_t2 window_x415 1.0
 x416_v0_t2 obj 0.26990058446090576
 x416_v0_t2 one_v0 1.0
 x416_v0_t2 teammax_t2 1.0
 x416_v0_t2 teammin_t2 -1.0
 x416_v0_t2 slots_t2 -1.0
 x416_v0_t2 window_x416 1.0
 x417_v1_t2 obj 0.9907217903712758
 x417_v1_t2 one_v1 1.0
 x417_v1_t2 teammax_t2 1.0
 x417_v1_t2 teammin_t2 -1.0
 x417_v1_t2 slots_t2 -1.0
 x417_v1_t2 window_x417 1.0
 x418_v1_t2 obj 0.9912555372737467
 x418_v1_t2 one_v1 1.0
 x418_v1_t2 teammax_t2 1.0
 x418_v1_t2 teammin_t2 -1.0
 x418_v1_t2 slots_t2 -1.0
 x418_v1_t2 window_x418 1.0
 x419_v1_t2 obj 1.021620223915085
 x419_v1_t2 one_v1 1.0
 x419_v1_t2 teammax_t2 1.0
 x419_v1_t2 teammin_t2 -1.0
 x419_v1_t2 slots_t2 -1.0
 x419_v1_t2 window_x419 1.0
 x420_v1_t2 obj 1.0221539708175558
 x420_v1_t2 one_v1 1.0
 x420_v1_t2 teammax_t2 1.0
 x420_v1_t2 teammin_t2 -1.0
 x420_v1_t2 slots_t2 -1.0
 x420_v1_t2 window_x420 1.0
 x421_v1_t2 obj 0.9790051841179161
 x421_v1_t2 one_v1 1.0
 x421_v1_t2 teammax_t2 1.0
 x421_v1_t2 teammin_t2 -1.0
 x421_v1_t2 slots_t2 -1.0
 x421_v1_t2 window_x421 1.0
 x422_v2_t2 obj 0.6593490226048423
 x422_v2_t2 one_v2 1.0
 x422_v2_t2 teammax_t2 1.0
 x422_v2_t2 teammin_t2 -1.0
 x422_v2_t2 slots_t2 -1.0
 x422_v2_t2 window_x422 1.0
 x423_v2_t2 obj 0.6367666268454135
 x423_v2_t2 one_v2 1.0
 x423_v2_t2 teammax_t2 1.0
 x423_v2_t2 teammin_t2 -1.0
 x423_v2_t2 slots_t2 -1.0
 x423_v2_t2 window_x423 1.0
 x424_v2_t2 obj 0.6670841960652526
 x424_v2_t2 one_v2 1.0
 x424_v2_t2 teammax_t2 1.0
 x424_v2_t2 teammin_t2 -1.0
 x424_v2_t2 slots_t2 -1.0
 x424_v2_t2 window_x424 1.0
 x425_v2_t2 obj 0.6619319193402742
 x425_v2_t2 one_v2 1.0
 x425_v2_t2 teammax_t2 1.0
 x425_v2_t2 teammin_t2 -1.0
 x425_v2_t2 slots_t2 -1.0
 x425_v2_t2 window_x425 1.0
 x426_v2_t2 obj 0.6817388774075871
 x426_v2_t2 one_v2 1.0
 x426_v2_t2 teammax_t2 1.0
 x426_v2_t2 teammin_t2 -1.0
 x426_v2_t2 slots_t2 -1.0
 x426_v2_t2 window_x426 1.0
 x427_v3_t2 obj 0.8488313668838489
 x427_v3_t2 one_v3 1.0
 x427_v3_t2 teammax_t2 1.0
 x427_v3_t2 teammin_t2 -1.0
 x427_v3_t2 slots_t2 -1.0
 x427_v3_t2 window_x427 1.0
 x428_v3_t2 obj 0.8503144910179353
 x428_v3_t2 one_v3 1.0
 x428_v3_t2 teammax_t2 1.0
 x428_v3_t2 teammin_t2 -1.0
 x428_v3_t2 slots_t2 -1.0
 x428_v3_t2 window_x428 1.0
 x429_v3_t2 obj 0.8777089362463588
 x429_v3_t2 one_v3 1.0
 x429_v3_t2 teammax_t2 1.0
 x429_v3_t2 teammin_t2 -1.0
 x429_v3_t2 slots_t2 -1.0
 x429_v3_t2 window_x429 1.0
 x430_v3_t2 obj 0.8791920603804453
 x430_v3_t2 one_v3 1.0
 x430_v3_t2 teammax_t2 1.0
 x430_v3_t2 teammin_t2 -1.0
 x430_v3_t2 slots_t2 -1.0
 x430_v3_t2 window_x430 1.0
 x431_v3_t2 obj 0.8444006433808388
 x431_v3_t2 one_v3 1.0
 x431_v3_t2 teammax_t2 1.0
 x431_v3_t2 teammin_t2 -1.0
 x431_v3_t2 slots_t2 -1.0
 x431_v3_t2 window_x431 1.0
 x432_v4_t2 obj 0.6783040774667933
 x432_v4_t2 one_v4 1.0
 x432_v4_t2 teammax_t2 1.0
 x432_v4_t2 teammin_t2 -1.0
 x432_v4_t2 slots_t2 -1.0
 x432_v4_t2 window_x432 1.0
 x433_v4_t2 obj 0.8027594664603488
 x433_v4_t2 one_v4 1.0
 x433_v4_t2 teammax_t2 1.0
 x433_v4_t2 teammin_t2 -1.0
 x433_v4_t2 slots_t2 -1.0
 x433_v4_t2 window_x433 1.0
 x434_v4_t2 obj 0.8328374291465502
 x434_v4_t2 one_v4 1.0
 x434_v4_t2 teammax_t2 1.0
 x434_v4_t2 teammin_t2 -1.0
 x434_v4_t2 slots_t2 -1.0
 x434_v4_t2 window_x434 1.0
 x435_v4_t2 obj 0.833643315184909
 x435_v4_t2 one_v4 1.0
 x435_v4_t2 teammax_t2 1.0
 x435_v4_t2 teammin_t2 -1.0
 x435_v4_t2 slots_t2 -1.0
 x435_v4_t2 window_x435 1.0
 x436_v4_t2 obj 0.8637212778711105
 x436_v4_t2 one_v4 1.0
 x436_v4_t2 teammax_t2 1.0
 x436_v4_t2 teammin_t2 -1.0
 x436_v4_t2 slots_t2 -1.0
 x436_v4_t2 window_x436 1.0
 x437_v5_t2 obj 0.09322124547368685
 x437_v5_t2 one_v5 1.0
 x437_v5_t2 teammax_t2 1.0
 x437_v5_t2 teammin_t2 -1.0
 x437_v5_t2 slots_t2 -1.0
 x437_v5_t2 window_x437 1.0
 x438_v5_t2 obj 0.16311979976034835
 x438_v5_t2 one_v5 1.0
 x438_v5_t2 teammax_t2 1.0
 x438_v5_t2 teammin_t2 -1.0
 x438_v5_t2 slots_t2 -1.0
 x438_v5_t2 window_x438 1.0
 x439_v5_t2 obj 0.20945543215728835
 x439_v5_t2 one_v5 1.0
 x439_v5_t2 teammax_t2 1.0
 x439_v5_t2 teammin_t2 -1.0
 x439_v5_t2 slots_t2 -1.0
 x439_v5_t2 window_x439 1.0
 x440_v5_t2 obj 0.28060700016266693
 x440_v5_t2 one_v5 1.0
 x440_v5_t2 teammax_t2 1.0
 x440_v5_t2 teammin_t2 -1.0
 x440_v5_t2 slots_t2 -1.0
 x440_v5_t2 window_x440 1.0
 x441_v5_t2 obj 0.31411484931329126
 x441_v5_t2 one_v5 1.0
 x441_v5_t2 teammax_t2 1.0
 x441_v5_t2 teammin_t2 -1.0
 x441_v5_t2 slots_t2 -1.0
 x441_v5_t2 window_x441 1.0
 x442_v6_t2 obj 0.847794068326633
 x442_v6_t2 one_v6 1.0
 x442_v6_t2 teammax_t2 1.0
 x442_v6_t2 teammin_t2 -1.0
 x442_v6_t2 slots_t2 -1.0
 x442_v6_t2 window_x442 1.0
 x443_v6_t2 obj 0.9597631906361286
 x443_v6_t2 one_v6 1.0
 x443_v6_t2 teammax_t2 1.0
 x443_v6_t2 teammin_t2 -1.0
 x443_v6_t2 slots_t2 -1.0
 x443_v6_t2 window_x443 1.0
 x444_v6_t2 obj 0.8555683243322679
 x444_v6_t2 one_v6 1.0
 x444_v6_t2 teammax_t2 1.0
 x444_v6_t2 teammin_t2 -1.0
 x444_v6_t2 slots_t2 -1.0
 x444_v6_t2 window_x444 1.0
 x445_v6_t2 obj 0.8781483120159064
 x445_v6_t2 one_v6 1.0
 x445_v6_t2 teammax_t2 1.0
 x445_v6_t2 teammin_t2 -1.0
 x445_v6_t2 slots_t2 -1.0
 x445_v6_t2 window_x445 1.0
 x446_v6_t2 obj 0.8859225680215415
 x446_v6_t2 one_v6 1.0
 x446_v6_t2 teammax_t2 1.0
 x446_v6_t2 teammin_t2 -1.0
 x446_v6_t2 slots_t2 -1.0
 x446_v6_t2 window_x446 1.0
 x447_v7_t2 obj 0.1924196122265512
 x447_v7_t2 one_v7 1.0
 x447_v7_t2 teammax_t2 1.0
 x447_v7_t2 teammin_t2 -1.0
 x447_v7_t2 slots_t2 -1.0
 x447_v7_t2 window_x447 1.0
 x448_v7_t2 obj 0.19445109954504441
 x448_v7_t2 one_v7 1.0
 x448_v7_t2 teammax_t2 1.0
 x448_v7_t2 teammin_t2 -1.0
 x448_v7_t2 slots_t2 -1.0
 x448_v7_t2 window_x448 1.0
 x449_v7_t2 obj 0.21644658590486526
 x449_v7_t2 one_v7 1.0
 x449_v7_t2 teammax_t2 1.0
 x449_v7_t2 teammin_t2 -1.0
 x449_v7_t2 slots_t2 -1.0
 x449_v7_t2 window_x449 1.0
 x450_v7_t2 obj 0.2251241290070931
 x450_v7_t2 one_v7 1.0
 x450_v7_t2 teammax_t2 1.0
 x450_v7_t2 teammin_t2 -1.0
 x450_v7_t2 slots_t2 -1.0
 x450_v7_t2 window_x450 1.0
 x451_v7_t2 obj 0.23096224983067254
 x451_v7_t2 one_v7 1.0
 x451_v7_t2 teammax_t2 1.0
 x451_v7_t2 teammin_t2 -1.0
 x451_v7_t2 slots_t2 -1.0
 x451_v7_t2 window_x451 1.0
 x452_v8_t2 obj 0.13800623234613302
 x452_v8_t2 one_v8 1.0
 x452_v8_t2 teammax_t2 1.0
 x452_v8_t2 teammin_t2 -1.0
 x452_v8_t2 slots_t2 -1.0
 x452_v8_t2 window_x452 1.0
 x453_v8_t2 obj 0.14128567757230673
 x453_v8_t2 one_v8 1.0
 x453_v8_t2 teammax_t2 1.0
 x453_v8_t2 teammin_t2 -1.0
 x453_v8_t2 slots_t2 -1.0
 x453_v8_t2 window_x453 1.0
 x454_v8_t2 obj 0.17513797734917758
 x454_v8_t2 one_v8 1.0
 x454_v8_t2 teammax_t2 1.0
 x454_v8_t2 teammin_t2 -1.0
 x454_v8_t2 slots_t2 -1.0
 x454_v8_t2 window_x454 1.0
 x455_v8_t2 obj 0.18753419583153083
 x455_v8_t2 one_v8 1.0
 x455_v8_t2 teammax_t2 1.0
 x455_v8_t2 teammin_t2 -1.0
 x455_v8_t2 slots_t2 -1.0
 x455_v8_t2 window_x455 1.0
 x456_v8_t2 obj 0.20430438870040313
 x456_v8_t2 one_v8 1.0
 x456_v8_t2 teammax_t2 1.0
 x456_v8_t2 teammin_t2 -1.0
 x456_v8_t2 slots_t2 -1.0
 x456_v8_t2 window_x456 1.0
 x457_v9_t2 obj 0.7930168187589768
 x457_v9_t2 one_v9 1.0
 x457_v9_t2 teammax_t2 1.0
 x457_v9_t2 teammin_t2 -1.0
 x457_v9_t2 slots_t2 -1.0
 x457_v9_t2 window_x457 1.0
 x458_v9_t2 obj 0.7930168187589768
 x458_v9_t2 one_v9 1.0
 x458_v9_t2 teammax_t2 1.0
 x458_v9_t2 teammin_t2 -1.0
 x458_v9_t2 slots_t2 -1.0
 x458_v9_t2 window_x458 1.0
 x459_v9_t2 obj 0.7930168187589768
 x459_v9_t2 one_v9 1.0
 x459_v9_t2 teammax_t2 1.0
 x459_v9_t2 teammin_t2 -1.0
 x459_v9_t2 slots_t2 -1.0
 x459_v9_t2 window_x459 1.0
 x460_v9_t2 obj 0.7930168187589768
 x460_v9_t2 one_v9 1.0
 x460_v9_t2 teammax_t2 1.0
 x460_v9_t2 teammin_t2 -1.0
 x460_v9_t2 slots_t2 -1.0
 x460_v9_t2 window_x460 1.0
 x461_v9_t2 obj 0.7930168187589768
 x461_v9_t2 one_v9 1.0
 x461_v9_t2 teammax_t2 1.0
 x461_v9_t2 teammin_t2 -1.0
 x461_v9_t2 slots_t2 -1.0
 x461_v9_t2 window_x461 1.0
 x462_v10_t2 obj 0.49796987872140414
 x462_v10_t2 one_v10 1.0
 x462_v10_t2 teammax_t2 1.0
 x462_v10_t2 teammin_t2 -1.0
 x462_v10_t2 slots_t2 -1.0
 x462_v10_t2 window_x462 1.0
 x463_v10_t2 obj 0.49903134188095527
 x463_v10_t2 one_v10 1.0
 x463_v10_t2 teammax_t2 1.0
 x463_v10_t2 teammin_t2 -1.0
 x463_v10_t2 slots_t2 -1.0
 x463_v10_t2 window_x463 1.0
 x464_v10_t2 obj 0.5225774624242031
 x464_v10_t2 one_v10 1.0
 x464_v10_t2 teammax_t2 1.0
 x464_v10_t2 teammin_t2 -1.0
 x464_v10_t2 slots_t2 -1.0
 x464_v10_t2 window_x464 1.0
 x465_v10_t2 obj 0.5442597178606833
 x465_v10_t2 one_v10 1.0
 x465_v10_t2 teammax_t2 1.0
 x465_v10_t2 teammin_t2 -1.0
 x465_v10_t2 slots_t2 -1.0
 x465_v10_t2 window_x465 1.0
 x466_v10_t2 obj 0.5453211810202343
 x466_v10_t2 one_v10 1.0
 x466_v10_t2 teammax_t2 1.0
 x466_v10_t2 teammin_t2 -1.0
 x466_v10_t2 slots_t2 -1.0
 x466_v10_t2 window_x466 1.0
 x467_v0_t3 obj 0.13734534959623973
 x467_v0_t3 one_v0 1.0
 x467_v0_t3 teammax_t3 1.0
 x467_v0_t3 teammin_t3 -1.0
 x467_v0_t3 slots_t3 -1.0
 x467_v0_t3 window_x467 1.0
 x468_v0_t3 obj 0.1376563190661254
 x468_v0_t3 one_v0 1.0
 x468_v0_t3 teammax_t3 1.0
 x468_v0_t3 teammin_t3 -1.0
 x468_v0_t3 slots_t3 -1.0
 x468_v0_t3 window_x468 1.0
 x469_v0_t3 obj 0.15731076305076688
 x469_v0_t3 one_v0 1.0
 x469_v0_t3 teammax_t3 1.0
 x469_v0_t3 teammin_t3 -1.0
 x469_v0_t3 slots_t3 -1.0
 x469_v0_t3 window_x469 1.0
 x470_v0_t3 obj 0.1945358151903527
 x470_v0_t3 one_v0 1.0
 x470_v0_t3 teammax_t3 1.0
 x470_v0_t3 teammin_t3 -1.0
 x470_v0_t3 slots_t3 -1.0
 x470_v0_t3 window_x470 1.0
 x471_v0_t3 obj 0.195439723605552
 x471_v0_t3 one_v0 1.0
 x471_v0_t3 teammax_t3 1.0
 x471_v0_t3 teammin_t3 -1.0
 x471_v0_t3 slots_t3 -1.0
 x471_v0_t3 window_x471 1.0
 x472_v1_t3 obj 0.9259228940586004
 x472_v1_t3 one_v1 1.0
 x472_v1_t3 teammax_t3 1.0
 x472_v1_t3 teammin_t3 -1.0
 x472_v1_t3 slots_t3 -1.0
 x472_v1_t3 window_x472 1.0
 x473_v1_t3 obj 0.9264566409610712
 x473_v1_t3 one_v1 1.0
 x473_v1_t3 teammax_t3 1.0
 x473_v1_t3 teammin_t3 -1.0
 x473_v1_t3 slots_t3 -1.0
 x473_v1_t3 window_x473 1.0
 x474_v1_t3 obj 0.9833806467579749
 x474_v1_t3 one_v1 1.0
 x474_v1_t3 teammax_t3 1.0
 x474_v1_t3 teammin_t3 -1.0
 x474_v1_t3 slots_t3 -1.0
 x474_v1_t3 window_x474 1.0
 x475_v1_t3 obj 0.9839143936604456
 x475_v1_t3 one_v1 1.0
 x475_v1_t3 teammax_t3 1.0
 x475_v1_t3 teammin_t3 -1.0
 x475_v1_t3 slots_t3 -1.0
 x475_v1_t3 window_x475 1.0
 x476_v1_t3 obj 0.9149554899745469
 x476_v1_t3 one_v1 1.0
 x476_v1_t3 teammax_t3 1.0
 x476_v1_t3 teammin_t3 -1.0
 x476_v1_t3 slots_t3 -1.0
 x476_v1_t3 window_x476 1.0
 x477_v2_t3 obj 0.5653557455914529
 x477_v2_t3 one_v2 1.0
 x477_v2_t3 teammax_t3 1.0
 x477_v2_t3 teammin_t3 -1.0
 x477_v2_t3 slots_t3 -1.0
 x477_v2_t3 window_x477 1.0
 x478_v2_t3 obj 0.5729120014441919
 x478_v2_t3 one_v2 1.0
 x478_v2_t3 teammax_t3 1.0
 x478_v2_t3 teammin_t3 -1.0
 x478_v2_t3 slots_t3 -1.0
 x478_v2_t3 window_x478 1.0
 x479_v2_t3 obj 0.5980772939390525
 x479_v2_t3 one_v2 1.0
 x479_v2_t3 teammax_t3 1.0
 x479_v2_t3 teammin_t3 -1.0
 x479_v2_t3 slots_t3 -1.0
 x479_v2_t3 window_x479 1.0
 x480_v2_t3 obj 0.6298330804275919
 x480_v2_t3 one_v2 1.0
 x480_v2_t3 teammax_t3 1.0
 x480_v2_t3 teammin_t3 -1.0
 x480_v2_t3 slots_t3 -1.0
 x480_v2_t3 window_x480 1.0
 x481_v2_t3 obj 0.6178842520063654
 x481_v2_t3 one_v2 1.0
 x481_v2_t3 teammax_t3 1.0
 x481_v2_t3 teammin_t3 -1.0
 x481_v2_t3 slots_t3 -1.0
 x481_v2_t3 window_x481 1.0
 x482_v3_t3 obj 0.7873176495426722
 x482_v3_t3 one_v3 1.0
 x482_v3_t3 teammax_t3 1.0
 x482_v3_t3 teammin_t3 -1.0
 x482_v3_t3 slots_t3 -1.0
 x482_v3_t3 window_x482 1.0
 x483_v3_t3 obj 0.7888007736767588
 x483_v3_t3 one_v3 1.0
 x483_v3_t3 teammax_t3 1.0
 x483_v3_t3 teammin_t3 -1.0
 x483_v3_t3 slots_t3 -1.0
 x483_v3_t3 window_x483 1.0
 x484_v3_t3 obj 0.7817057695857892
 x484_v3_t3 one_v3 1.0
 x484_v3_t3 teammax_t3 1.0
 x484_v3_t3 teammin_t3 -1.0
 x484_v3_t3 slots_t3 -1.0
 x484_v3_t3 window_x484 1.0
 x485_v3_t3 obj 0.8429082800159041
 x485_v3_t3 one_v3 1.0
 x485_v3_t3 teammax_t3 1.0
 x485_v3_t3 teammin_t3 -1.0
 x485_v3_t3 slots_t3 -1.0
 x485_v3_t3 window_x485 1.0
 x486_v3_t3 obj 0.8443914041499906
 x486_v3_t3 one_v3 1.0
 x486_v3_t3 teammax_t3 1.0
 x486_v3_t3 teammin_t3 -1.0
 x486_v3_t3 slots_t3 -1.0
 x486_v3_t3 window_x486 1.0
 x487_v4_t3 obj 0.5307283110822352
 x487_v4_t3 one_v4 1.0
 x487_v4_t3 teammax_t3 1.0
 x487_v4_t3 teammin_t3 -1.0
 x487_v4_t3 slots_t3 -1.0
 x487_v4_t3 window_x487 1.0
 x488_v4_t3 obj 0.7392943528101017
 x488_v4_t3 one_v4 1.0
 x488_v4_t3 teammax_t3 1.0
 x488_v4_t3 teammin_t3 -1.0
 x488_v4_t3 slots_t3 -1.0
 x488_v4_t3 window_x488 1.0
 x489_v4_t3 obj 0.7701782015346621
 x489_v4_t3 one_v4 1.0
 x489_v4_t3 teammax_t3 1.0
 x489_v4_t3 teammin_t3 -1.0
 x489_v4_t3 slots_t3 -1.0
 x489_v4_t3 window_x489 1.0
 x490_v4_t3 obj 0.7959940538856624
 x490_v4_t3 one_v4 1.0
 x490_v4_t3 teammax_t3 1.0
 x490_v4_t3 teammin_t3 -1.0
 x490_v4_t3 slots_t3 -1.0
 x490_v4_t3 window_x490 1.0
 x491_v4_t3 obj 0.8202975597102966
 x491_v4_t3 one_v4 1.0
 x491_v4_t3 teammax_t3 1.0
 x491_v4_t3 teammin_t3 -1.0
 x491_v4_t3 slots_t3 -1.0
 x491_v4_t3 window_x491 1.0
 x492_v5_t3 obj 0.10598307392084383
 x492_v5_t3 one_v5 1.0
 x492_v5_t3 teammax_t3 1.0
 x492_v5_t3 teammin_t3 -1.0
 x492_v5_t3 slots_t3 -1.0
 x492_v5_t3 window_x492 1.0
 x493_v5_t3 obj 0.12653970828560518
 x493_v5_t3 one_v5 1.0
 x493_v5_t3 teammax_t3 1.0
 x493_v5_t3 teammin_t3 -1.0
 x493_v5_t3 slots_t3 -1.0
 x493_v5_t3 window_x493 1.0
 x494_v5_t3 obj 0.14624183180909933
 x494_v5_t3 one_v5 1.0
 x494_v5_t3 teammax_t3 1.0
 x494_v5_t3 teammin_t3 -1.0
 x494_v5_t3 slots_t3 -1.0
 x494_v5_t3 window_x494 1.0
 x495_v5_t3 obj 0.24317837393093317
 x495_v5_t3 one_v5 1.0
 x495_v5_t3 teammax_t3 1.0
 x495_v5_t3 teammin_t3 -1.0
 x495_v5_t3 slots_t3 -1.0
 x495_v5_t3 window_x495 1.0
 x496_v5_t3 obj 0.2440269086879238
 x496_v5_t3 one_v5 1.0
 x496_v5_t3 teammax_t3 1.0
 x496_v5_t3 teammin_t3 -1.0
 x496_v5_t3 slots_t3 -1.0
 x496_v5_t3 window_x496 1.0
 x497_v6_t3 obj 0.7838798237798539
 x497_v6_t3 one_v6 1.0
 x497_v6_t3 teammax_t3 1.0
 x497_v6_t3 teammin_t3 -1.0
 x497_v6_t3 slots_t3 -1.0
 x497_v6_t3 window_x497 1.0
 x498_v6_t3 obj 0.7916540797854889
 x498_v6_t3 one_v6 1.0
 x498_v6_t3 teammax_t3 1.0
 x498_v6_t3 teammin_t3 -1.0
 x498_v6_t3 slots_t3 -1.0
 x498_v6_t3 window_x498 1.0
 x499_v6_t3 obj 0.8408347871369029
 x499_v6_t3 one_v6 1.0
 x499_v6_t3 teammax_t3 1.0
 x499_v6_t3 teammin_t3 -1.0
 x499_v6_t3 slots_t3 -1.0
 x499_v6_t3 window_x499 1.0
 x500_v6_t3 obj 0.7774758220493214
 x500_v6_t3 one_v6 1.0
 x500_v6_t3 teammax_t3 1.0
 x500_v6_t3 teammin_t3 -1.0
 x500_v6_t3 slots_t3 -1.0
 x500_v6_t3 window_x500 1.0
 x501_v6_t3 obj 0.8486090431425379
 x501_v6_t3 one_v6 1.0
 x501_v6_t3 teammax_t3 1.0
 x501_v6_t3 teammin_t3 -1.0
 x501_v6_t3 slots_t3 -1.0
 x501_v6_t3 window_x501 1.0
 x502_v7_t3 obj 0.1221939873943834
 x502_v7_t3 one_v7 1.0
 x502_v7_t3 teammax_t3 1.0
 x502_v7_t3 teammin_t3 -1.0
 x502_v7_t3 slots_t3 -1.0
 x502_v7_t3 window_x502 1.0
 x503_v7_t3 obj 0.13001862704072836
 x503_v7_t3 one_v7 1.0
 x503_v7_t3 teammax_t3 1.0
 x503_v7_t3 teammin_t3 -1.0
 x503_v7_t3 slots_t3 -1.0
 x503_v7_t3 window_x503 1.0
 x504_v7_t3 obj 0.17380679489404466
 x504_v7_t3 one_v7 1.0
 x504_v7_t3 teammax_t3 1.0
 x504_v7_t3 teammin_t3 -1.0
 x504_v7_t3 slots_t3 -1.0
 x504_v7_t3 window_x504 1.0
 x505_v7_t3 obj 0.17859058069726685
 x505_v7_t3 one_v7 1.0
 x505_v7_t3 teammax_t3 1.0
 x505_v7_t3 teammin_t3 -1.0
 x505_v7_t3 slots_t3 -1.0
 x505_v7_t3 window_x505 1.0
 x506_v7_t3 obj 0.18726812379949473
 x506_v7_t3 one_v7 1.0
 x506_v7_t3 teammax_t3 1.0
 x506_v7_t3 teammin_t3 -1.0
 x506_v7_t3 slots_t3 -1.0
 x506_v7_t3 window_x506 1.0
 x507_v8_t3 obj 0.10417490821997605
 x507_v8_t3 one_v8 1.0
 x507_v8_t3 teammax_t3 1.0
 x507_v8_t3 teammin_t3 -1.0
 x507_v8_t3 slots_t3 -1.0
 x507_v8_t3 window_x507 1.0
 x508_v8_t3 obj 0.10599349659284478
 x508_v8_t3 one_v8 1.0
 x508_v8_t3 teammax_t3 1.0
 x508_v8_t3 teammin_t3 -1.0
 x508_v8_t3 slots_t3 -1.0
 x508_v8_t3 window_x508 1.0
 x509_v8_t3 obj 0.11315470958685177
 x509_v8_t3 one_v8 1.0
 x509_v8_t3 teammax_t3 1.0
 x509_v8_t3 teammin_t3 -1.0
 x509_v8_t3 slots_t3 -1.0
 x509_v8_t3 window_x509 1.0
 x510_v8_t3 obj 0.125550928069205
 x510_v8_t3 one_v8 1.0
 x510_v8_t3 teammax_t3 1.0
 x510_v8_t3 teammin_t3 -1.0
 x510_v8_t3 slots_t3 -1.0
 x510_v8_t3 window_x510 1.0
 x511_v8_t3 obj 0.1690122077209412
 x511_v8_t3 one_v8 1.0
 x511_v8_t3 teammax_t3 1.0
 x511_v8_t3 teammin_t3 -1.0
 x511_v8_t3 slots_t3 -1.0
 x511_v8_t3 window_x511 1.0
 x512_v9_t3 obj 0.6579623482228575
 x512_v9_t3 one_v9 1.0
 x512_v9_t3 teammax_t3 1.0
 x512_v9_t3 teammin_t3 -1.0
 x512_v9_t3 slots_t3 -1.0
 x512_v9_t3 window_x512 1.0
 x513_v9_t3 obj 0.6579623482228575
 x513_v9_t3 one_v9 1.0
 x513_v9_t3 teammax_t3 1.0
 x513_v9_t3 teammin_t3 -1.0
 x513_v9_t3 slots_t3 -1.0
 x513_v9_t3 window_x513 1.0
 x514_v9_t3 obj 0.6579623482228575
 x514_v9_t3 one_v9 1.0
 x514_v9_t3 teammax_t3 1.0
 x514_v9_t3 teammin_t3 -1.0
 x514_v9_t3 slots_t3 -1.0
 x514_v9_t3 window_x514 1.0
 x515_v9_t3 obj 0.6579623482228575
 x515_v9_t3 one_v9 1.0
 x515_v9_t3 teammax_t3 1.0
 x515_v9_t3 teammin_t3 -1.0
 x515_v9_t3 slots_t3 -1.0
 x515_v9_t3 window_x515 1.0
 x516_v9_t3 obj 0.6579623482228575
 x516_v9_t3 one_v9 1.0
 x516_v9_t3 teammax_t3 1.0
 x516_v9_t3 teammin_t3 -1.0
 x516_v9_t3 slots_t3 -1.0
 x516_v9_t3 window_x516 1.0
 x517_v10_t3 obj 0.4611299337707096
 x517_v10_t3 one_v10 1.0
 x517_v10_t3 teammax_t3 1.0
 x517_v10_t3 teammin_t3 -1.0
 x517_v10_t3 slots_t3 -1.0
 x517_v10_t3 window_x517 1.0
 x518_v10_t3 obj 0.4621913969302608
 x518_v10_t3 one_v10 1.0
 x518_v10_t3 teammax_t3 1.0
 x518_v10_t3 teammin_t3 -1.0
 x518_v10_t3 slots_t3 -1.0
 x518_v10_t3 window_x518 1.0
 x519_v10_t3 obj 0.46206680269674744
 x519_v10_t3 one_v10 1.0
 x519_v10_t3 teammax_t3 1.0
 x519_v10_t3 teammin_t3 -1.0
 x519_v10_t3 slots_t3 -1.0
 x519_v10_t3 window_x519 1.0
 x520_v10_t3 obj 0.46312826585629857
 x520_v10_t3 one_v10 1.0
 x520_v10_t3 teammax_t3 1.0
 x520_v10_t3 teammin_t3 -1.0
 x520_v10_t3 slots_t3 -1.0
 x520_v10_t3 window_x520 1.0
 x521_v10_t3 obj 0.4994527348726603
 x521_v10_t3 one_v10 1.0
 x521_v10_t3 teammax_t3 1.0
 x521_v10_t3 teammin_t3 -1.0
 x521_v10_t3 slots_t3 -1.0
 x521_v10_t3 window_x521 1.0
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
