NAME teams-1-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.8076791386795108
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.7713166276830569
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.812198965475674
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.813529099166217
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.8129645443012362
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.8136139546958686
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.8096986120938705
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.9310168270220308
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v0_t0 obj 0.810522272426052
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x9_v0_t0 obj 0.8111708328818918
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x10_v0_t0 obj 0.9206890296661299
 x10_v0_t0 one_v0 1.0
 x10_v0_t0 teammax_t0 1.0
 x10_v0_t0 teammin_t0 -1.0
 x10_v0_t0 slots_t0 -1.0
 x10_v0_t0 window_x10 1.0
 x11_v1_t0 obj 0.6218881389705754
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.6218881389705754
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.6218881389705754
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.6218881389705754
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 0.6218881389705754
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 0.6218881389705754
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v1_t0 obj 0.6218881389705754
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x18_v1_t0 obj 0.6674856619275243
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x19_v1_t0 obj 0.6218881389705754
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x20_v1_t0 obj 0.6218881389705754
 x20_v1_t0 one_v1 1.0
 x20_v1_t0 teammax_t0 1.0
 x20_v1_t0 teammin_t0 -1.0
 x20_v1_t0 slots_t0 -1.0
 x20_v1_t0 window_x20 1.0
 x21_v1_t0 obj 0.6218881389705754
 x21_v1_t0 one_v1 1.0
 x21_v1_t0 teammax_t0 1.0
 x21_v1_t0 teammin_t0 -1.0
 x21_v1_t0 slots_t0 -1.0
 x21_v1_t0 window_x21 1.0
 x22_v2_t0 obj 0.9398833390336299
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 0.8408221247169719
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v2_t0 obj 0.8700278130725176
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x25_v2_t0 obj 0.9645106191367505
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x26_v2_t0 obj 0.9512731903497869
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x27_v2_t0 obj 1.0020005831370253
 x27_v2_t0 one_v2 1.0
 x27_v2_t0 teammax_t0 1.0
 x27_v2_t0 teammin_t0 -1.0
 x27_v2_t0 slots_t0 -1.0
 x27_v2_t0 window_x27 1.0
 x28_v2_t0 obj 0.9470211073793381
 x28_v2_t0 one_v2 1.0
 x28_v2_t0 teammax_t0 1.0
 x28_v2_t0 teammin_t0 -1.0
 x28_v2_t0 slots_t0 -1.0
 x28_v2_t0 window_x28 1.0
 x29_v2_t0 obj 0.9391701748373926
 x29_v2_t0 one_v2 1.0
 x29_v2_t0 teammax_t0 1.0
 x29_v2_t0 teammin_t0 -1.0
 x29_v2_t0 slots_t0 -1.0
 x29_v2_t0 window_x29 1.0
 x30_v2_t0 obj 0.9488402355786855
 x30_v2_t0 one_v2 1.0
 x30_v2_t0 teammax_t0 1.0
 x30_v2_t0 teammin_t0 -1.0
 x30_v2_t0 slots_t0 -1.0
 x30_v2_t0 window_x30 1.0
 x31_v2_t0 obj 1.0530345397246952
 x31_v2_t0 one_v2 1.0
 x31_v2_t0 teammax_t0 1.0
 x31_v2_t0 teammin_t0 -1.0
 x31_v2_t0 slots_t0 -1.0
 x31_v2_t0 window_x31 1.0
 x32_v2_t0 obj 1.012565676047312
 x32_v2_t0 one_v2 1.0
 x32_v2_t0 teammax_t0 1.0
 x32_v2_t0 teammin_t0 -1.0
 x32_v2_t0 slots_t0 -1.0
 x32_v2_t0 window_x32 1.0
 x33_v2_t0 obj 0.8682801672717684
 x33_v2_t0 one_v2 1.0
 x33_v2_t0 teammax_t0 1.0
 x33_v2_t0 teammin_t0 -1.0
 x33_v2_t0 slots_t0 -1.0
 x33_v2_t0 window_x33 1.0
 x34_v3_t0 obj 0.7309712020186965
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x35_v3_t0 obj 0.7309712020186965
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x36_v3_t0 obj 0.7309712020186965
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x37_v3_t0 obj 0.7309712020186965
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x38_v3_t0 obj 0.7309712020186965
 x38_v3_t0 one_v3 1.0
 x38_v3_t0 teammax_t0 1.0
 x38_v3_t0 teammin_t0 -1.0
 x38_v3_t0 slots_t0 -1.0
 x38_v3_t0 window_x38 1.0
 x39_v3_t0 obj 0.7309712020186965
 x39_v3_t0 one_v3 1.0
 x39_v3_t0 teammax_t0 1.0
 x39_v3_t0 teammin_t0 -1.0
 x39_v3_t0 slots_t0 -1.0
 x39_v3_t0 window_x39 1.0
 x40_v3_t0 obj 0.7309712020186965
 x40_v3_t0 one_v3 1.0
 x40_v3_t0 teammax_t0 1.0
 x40_v3_t0 teammin_t0 -1.0
 x40_v3_t0 slots_t0 -1.0
 x40_v3_t0 window_x40 1.0
 x41_v3_t0 obj 0.7309712020186965
 x41_v3_t0 one_v3 1.0
 x41_v3_t0 teammax_t0 1.0
 x41_v3_t0 teammin_t0 -1.0
 x41_v3_t0 slots_t0 -1.0
 x41_v3_t0 window_x41 1.0
 x42_v3_t0 obj 0.7309712020186965
 x42_v3_t0 one_v3 1.0
 x42_v3_t0 teammax_t0 1.0
 x42_v3_t0 teammin_t0 -1.0
 x42_v3_t0 slots_t0 -1.0
 x42_v3_t0 window_x42 1.0
 x43_v4_t0 obj 0.72870831976102
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x44_v4_t0 obj 0.7122997410643804
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x45_v4_t0 obj 0.7287674619423848
 x45_v4_t0 one_v4 1.0
 x45_v4_t0 teammax_t0 1.0
 x45_v4_t0 teammin_t0 -1.0
 x45_v4_t0 slots_t0 -1.0
 x45_v4_t0 window_x45 1.0
 x46_v4_t0 obj 0.7297363741933508
 x46_v4_t0 one_v4 1.0
 x46_v4_t0 teammax_t0 1.0
 x46_v4_t0 teammin_t0 -1.0
 x46_v4_t0 slots_t0 -1.0
 x46_v4_t0 window_x46 1.0
 x47_v4_t0 obj 0.7286183893008557
 x47_v4_t0 one_v4 1.0
 x47_v4_t0 teammax_t0 1.0
 x47_v4_t0 teammin_t0 -1.0
 x47_v4_t0 slots_t0 -1.0
 x47_v4_t0 window_x47 1.0
 x48_v4_t0 obj 0.7301924817964573
 x48_v4_t0 one_v4 1.0
 x48_v4_t0 teammax_t0 1.0
 x48_v4_t0 teammin_t0 -1.0
 x48_v4_t0 slots_t0 -1.0
 x48_v4_t0 window_x48 1.0
 x49_v4_t0 obj 0.7285124641365295
 x49_v4_t0 one_v4 1.0
 x49_v4_t0 teammax_t0 1.0
 x49_v4_t0 teammin_t0 -1.0
 x49_v4_t0 slots_t0 -1.0
 x49_v4_t0 window_x49 1.0
 x50_v4_t0 obj 0.7290128622694234
 x50_v4_t0 one_v4 1.0
 x50_v4_t0 teammax_t0 1.0
 x50_v4_t0 teammin_t0 -1.0
 x50_v4_t0 slots_t0 -1.0
 x50_v4_t0 window_x50 1.0
 x51_v4_t0 obj 0.7287620631458374
 x51_v4_t0 one_v4 1.0
 x51_v4_t0 teammax_t0 1.0
 x51_v4_t0 teammin_t0 -1.0
 x51_v4_t0 slots_t0 -1.0
 x51_v4_t0 window_x51 1.0
 x52_v4_t0 obj 1.1048074271630466
 x52_v4_t0 one_v4 1.0
 x52_v4_t0 teammax_t0 1.0
 x52_v4_t0 teammin_t0 -1.0
 x52_v4_t0 slots_t0 -1.0
 x52_v4_t0 window_x52 1.0
 x53_v4_t0 obj 0.7287643739935576
 x53_v4_t0 one_v4 1.0
 x53_v4_t0 teammax_t0 1.0
 x53_v4_t0 teammin_t0 -1.0
 x53_v4_t0 slots_t0 -1.0
 x53_v4_t0 window_x53 1.0
 x54_v4_t0 obj 0.7301945906784335
 x54_v4_t0 one_v4 1.0
 x54_v4_t0 teammax_t0 1.0
 x54_v4_t0 teammin_t0 -1.0
 x54_v4_t0 slots_t0 -1.0
 x54_v4_t0 window_x54 1.0
 x55_v5_t0 obj 0.7125684312557193
 x55_v5_t0 one_v5 1.0
 x55_v5_t0 teammax_t0 1.0
 x55_v5_t0 teammin_t0 -1.0
 x55_v5_t0 slots_t0 -1.0
 x55_v5_t0 window_x55 1.0
 x56_v5_t0 obj 0.6824714461876052
 x56_v5_t0 one_v5 1.0
 x56_v5_t0 teammax_t0 1.0
 x56_v5_t0 teammin_t0 -1.0
 x56_v5_t0 slots_t0 -1.0
 x56_v5_t0 window_x56 1.0
 x57_v5_t0 obj 0.7097964374903959
 x57_v5_t0 one_v5 1.0
 x57_v5_t0 teammax_t0 1.0
 x57_v5_t0 teammin_t0 -1.0
 x57_v5_t0 slots_t0 -1.0
 x57_v5_t0 window_x57 1.0
 x58_v5_t0 obj 0.7095971018842352
 x58_v5_t0 one_v5 1.0
 x58_v5_t0 teammax_t0 1.0
 x58_v5_t0 teammin_t0 -1.0
 x58_v5_t0 slots_t0 -1.0
 x58_v5_t0 window_x58 1.0
 x59_v5_t0 obj 0.7134732329528825
 x59_v5_t0 one_v5 1.0
 x59_v5_t0 teammax_t0 1.0
 x59_v5_t0 teammin_t0 -1.0
 x59_v5_t0 slots_t0 -1.0
 x59_v5_t0 window_x59 1.0
 x60_v5_t0 obj 0.7087314200674246
 x60_v5_t0 one_v5 1.0
 x60_v5_t0 teammax_t0 1.0
 x60_v5_t0 teammin_t0 -1.0
 x60_v5_t0 slots_t0 -1.0
 x60_v5_t0 window_x60 1.0
 x61_v5_t0 obj 0.708507781863659
 x61_v5_t0 one_v5 1.0
 x61_v5_t0 teammax_t0 1.0
 x61_v5_t0 teammin_t0 -1.0
 x61_v5_t0 slots_t0 -1.0
 x61_v5_t0 window_x61 1.0
 x62_v5_t0 obj 0.7096560358942086
 x62_v5_t0 one_v5 1.0
 x62_v5_t0 teammax_t0 1.0
 x62_v5_t0 teammin_t0 -1.0
 x62_v5_t0 slots_t0 -1.0
 x62_v5_t0 window_x62 1.0
 x63_v5_t0 obj 0.7094567143440484
 x63_v5_t0 one_v5 1.0
 x63_v5_t0 teammax_t0 1.0
 x63_v5_t0 teammin_t0 -1.0
 x63_v5_t0 slots_t0 -1.0
 x63_v5_t0 window_x63 1.0
 x64_v5_t0 obj 0.7136777119383515
 x64_v5_t0 one_v5 1.0
 x64_v5_t0 teammax_t0 1.0
 x64_v5_t0 teammin_t0 -1.0
 x64_v5_t0 slots_t0 -1.0
 x64_v5_t0 window_x64 1.0
 x65_v5_t0 obj 1.0445396054691658
 x65_v5_t0 one_v5 1.0
 x65_v5_t0 teammax_t0 1.0
 x65_v5_t0 teammin_t0 -1.0
 x65_v5_t0 slots_t0 -1.0
 x65_v5_t0 window_x65 1.0
 x66_v5_t0 obj 1.068276070398796
 x66_v5_t0 one_v5 1.0
 x66_v5_t0 teammax_t0 1.0
 x66_v5_t0 teammin_t0 -1.0
 x66_v5_t0 slots_t0 -1.0
 x66_v5_t0 window_x66 1.0
 x67_v5_t0 obj 0.7095658049317168
 x67_v5_t0 one_v5 1.0
 x67_v5_t0 teammax_t0 1.0
 x67_v5_t0 teammin_t0 -1.0
 x67_v5_t0 slots_t0 -1.0
 x67_v5_t0 window_x67 1.0
 x68_v6_t0 obj 0.6755910097203595
 x68_v6_t0 one_v6 1.0
 x68_v6_t0 teammax_t0 1.0
 x68_v6_t0 teammin_t0 -1.0
 x68_v6_t0 slots_t0 -1.0
 x68_v6_t0 window_x68 1.0
 x69_v6_t0 obj 0.6510063334356632
 x69_v6_t0 one_v6 1.0
 x69_v6_t0 teammax_t0 1.0
 x69_v6_t0 teammin_t0 -1.0
 x69_v6_t0 slots_t0 -1.0
 x69_v6_t0 window_x69 1.0
 x70_v6_t0 obj 0.6756000385421427
 x70_v6_t0 one_v6 1.0
 x70_v6_t0 teammax_t0 1.0
 x70_v6_t0 teammin_t0 -1.0
 x70_v6_t0 slots_t0 -1.0
 x70_v6_t0 window_x70 1.0
 x71_v6_t0 obj 0.6752862636044606
 x71_v6_t0 one_v6 1.0
 x71_v6_t0 teammax_t0 1.0
 x71_v6_t0 teammin_t0 -1.0
 x71_v6_t0 slots_t0 -1.0
 x71_v6_t0 window_x71 1.0
 x72_v6_t0 obj 0.6755940402146062
 x72_v6_t0 one_v6 1.0
 x72_v6_t0 teammax_t0 1.0
 x72_v6_t0 teammin_t0 -1.0
 x72_v6_t0 slots_t0 -1.0
 x72_v6_t0 window_x72 1.0
 x73_v6_t0 obj 0.6752914207879037
 x73_v6_t0 one_v6 1.0
 x73_v6_t0 teammax_t0 1.0
 x73_v6_t0 teammin_t0 -1.0
 x73_v6_t0 slots_t0 -1.0
 x73_v6_t0 window_x73 1.0
 x74_v6_t0 obj 0.6755912751252849
 x74_v6_t0 one_v6 1.0
 x74_v6_t0 teammax_t0 1.0
 x74_v6_t0 teammin_t0 -1.0
 x74_v6_t0 slots_t0 -1.0
 x74_v6_t0 window_x74 1.0
 x75_v6_t0 obj 0.930728798992105
 x75_v6_t0 one_v6 1.0
 x75_v6_t0 teammax_t0 1.0
 x75_v6_t0 teammin_t0 -1.0
 x75_v6_t0 slots_t0 -1.0
 x75_v6_t0 window_x75 1.0
 x76_v6_t0 obj 0.9296061467610804
 x76_v6_t0 one_v6 1.0
 x76_v6_t0 teammax_t0 1.0
 x76_v6_t0 teammin_t0 -1.0
 x76_v6_t0 slots_t0 -1.0
 x76_v6_t0 window_x76 1.0
 x77_v6_t0 obj 0.9284539615552119
 x77_v6_t0 one_v6 1.0
 x77_v6_t0 teammax_t0 1.0
 x77_v6_t0 teammin_t0 -1.0
 x77_v6_t0 slots_t0 -1.0
 x77_v6_t0 window_x77 1.0
 x78_v6_t0 obj 0.677362285875696
 x78_v6_t0 one_v6 1.0
 x78_v6_t0 teammax_t0 1.0
 x78_v6_t0 teammin_t0 -1.0
 x78_v6_t0 slots_t0 -1.0
 x78_v6_t0 window_x78 1.0
 x79_v7_t0 obj 0.46156323987831605
 x79_v7_t0 one_v7 1.0
 x79_v7_t0 teammax_t0 1.0
 x79_v7_t0 teammin_t0 -1.0
 x79_v7_t0 slots_t0 -1.0
 x79_v7_t0 window_x79 1.0
 x80_v7_t0 obj 0.46156323987831605
 x80_v7_t0 one_v7 1.0
 x80_v7_t0 teammax_t0 1.0
 x80_v7_t0 teammin_t0 -1.0
 x80_v7_t0 slots_t0 -1.0
 x80_v7_t0 window_x80 1.0
 x81_v7_t0 obj 0.46156323987831605
 x81_v7_t0 one_v7 1.0
 x81_v7_t0 teammax_t0 1.0
 x81_v7_t0 teammin_t0 -1.0
 x81_v7_t0 slots_t0 -1.0
 x81_v7_t0 window_x81 1.0
 x82_v7_t0 obj 0.46156323987831605
 x82_v7_t0 one_v7 1.0
 x82_v7_t0 teammax_t0 1.0
 x82_v7_t0 teammin_t0 -1.0
 x82_v7_t0 slots_t0 -1.0
 x82_v7_t0 window_x82 1.0
 x83_v7_t0 obj 0.46156323987831605
 x83_v7_t0 one_v7 1.0
 x83_v7_t0 teammax_t0 1.0
 x83_v7_t0 teammin_t0 -1.0
 x83_v7_t0 slots_t0 -1.0
 x83_v7_t0 window_x83 1.0
 x84_v7_t0 obj 0.46156323987831605
 x84_v7_t0 one_v7 1.0
 x84_v7_t0 teammax_t0 1.0
 x84_v7_t0 teammin_t0 -1.0
 x84_v7_t0 slots_t0 -1.0
 x84_v7_t0 window_x84 1.0
 x85_v7_t0 obj 0.46156323987831605
 x85_v7_t0 one_v7 1.0
 x85_v7_t0 teammax_t0 1.0
 x85_v7_t0 teammin_t0 -1.0
 x85_v7_t0 slots_t0 -1.0
 x85_v7_t0 window_x85 1.0
 x86_v7_t0 obj 0.46156323987831605
 x86_v7_t0 one_v7 1.0
 x86_v7_t0 teammax_t0 1.0
 x86_v7_t0 teammin_t0 -1.0
 x86_v7_t0 slots_t0 -1.0
 x86_v7_t0 window_x86 1.0
 x87_v7_t0 obj 0.5545788638091654
 x87_v7_t0 one_v7 1.0
 x87_v7_t0 teammax_t0 1.0
 x87_v7_t0 teammin_t0 -1.0
 x87_v7_t0 slots_t0 -1.0
 x87_v7_t0 window_x87 1.0
 x88_v7_t0 obj 0.46156323987831605
 x88_v7_t0 one_v7 1.0
 x88_v7_t0 teammax_t0 1.0
 x88_v7_t0 teammin_t0 -1.0
 x88_v7_t0 slots_t0 -1.0
 x88_v7_t0 window_x88 1.0
 x89_v7_t0 obj 0.46156323987831605
 x89_v7_t0 one_v7 1.0
 x89_v7_t0 teammax_t0 1.0
 x89_v7_t0 teammin_t0 -1.0
 x89_v7_t0 slots_t0 -1.0
 x89_v7_t0 window_x89 1.0
 x90_v0_t1 obj 0.8498569189881756
 x90_v0_t1 one_v0 1.0
 x90_v0_t1 teammax_t1 1.0
 x90_v0_t1 teammin_t1 -1.0
 x90_v0_t1 slots_t1 -1.0
 x90_v0_t1 window_x90 1.0
 x91_v0_t1 obj 0.7485409868240684
 x91_v0_t1 one_v0 1.0
 x91_v0_t1 teammax_t1 1.0
 x91_v0_t1 teammin_t1 -1.0
 x91_v0_t1 slots_t1 -1.0
 x91_v0_t1 window_x91 1.0
 x92_v0_t1 obj 0.8310131566889752
 x92_v0_t1 one_v0 1.0
 x92_v0_t1 teammax_t1 1.0
 x92_v0_t1 teammin_t1 -1.0
 x92_v0_t1 slots_t1 -1.0
 x92_v0_t1 window_x92 1.0
 x93_v0_t1 obj 0.8488053826416406
 x93_v0_t1 one_v0 1.0
 x93_v0_t1 teammax_t1 1.0
 x93_v0_t1 teammin_t1 -1.0
 x93_v0_t1 slots_t1 -1.0
 x93_v0_t1 window_x93 1.0
 x94_v0_t1 obj 0.8503957462629101
 x94_v0_t1 one_v0 1.0
 x94_v0_t1 teammax_t1 1.0
 x94_v0_t1 teammin_t1 -1.0
 x94_v0_t1 slots_t1 -1.0
 x94_v0_t1 window_x94 1.0
 x95_v0_t1 obj 0.8841175916113131
 x95_v0_t1 one_v0 1.0
 x95_v0_t1 teammax_t1 1.0
 x95_v0_t1 teammin_t1 -1.0
 x95_v0_t1 slots_t1 -1.0
 x95_v0_t1 window_x95 1.0
 x96_v0_t1 obj 0.8866055934865994
 x96_v0_t1 one_v0 1.0
 x96_v0_t1 teammax_t1 1.0
 x96_v0_t1 teammin_t1 -1.0
 x96_v0_t1 slots_t1 -1.0
 x96_v0_t1 window_x96 1.0
 x97_v0_t1 obj 1.0071964968959422
 x97_v0_t1 one_v0 1.0
 x97_v0_t1 teammax_t1 1.0
 x97_v0_t1 teammin_t1 -1.0
 x97_v0_t1 slots_t1 -1.0
 x97_v0_t1 window_x97 1.0
 x98_v0_t1 obj 0.8877358376416318
 x98_v0_t1 one_v0 1.0
 x98_v0_t1 teammax_t1 1.0
 x98_v0_t1 teammin_t1 -1.0
 x98_v0_t1 slots_t1 -1.0
 x98_v0_t1 window_x98 1.0
 x99_v0_t1 obj 0.848437986111097
 x99_v0_t1 one_v0 1.0
 x99_v0_t1 teammax_t1 1.0
 x99_v0_t1 teammin_t1 -1.0
 x99_v0_t1 slots_t1 -1.0
 x99_v0_t1 window_x99 1.0
 x100_v0_t1 obj 0.8509077707993855
 x100_v0_t1 one_v0 1.0
 x100_v0_t1 teammax_t1 1.0
 x100_v0_t1 teammin_t1 -1.0
 x100_v0_t1 slots_t1 -1.0
 x100_v0_t1 window_x100 1.0
 x101_v1_t1 obj 0.7248820100888047
 x101_v1_t1 one_v1 1.0
 x101_v1_t1 teammax_t1 1.0
 x101_v1_t1 teammin_t1 -1.0
 x101_v1_t1 slots_t1 -1.0
 x101_v1_t1 window_x101 1.0
 x102_v1_t1 obj 0.7766676667500689
 x102_v1_t1 one_v1 1.0
 x102_v1_t1 teammax_t1 1.0
 x102_v1_t1 teammin_t1 -1.0
 x102_v1_t1 slots_t1 -1.0
 x102_v1_t1 window_x102 1.0
 x103_v1_t1 obj 0.6033073231849311
 x103_v1_t1 one_v1 1.0
 x103_v1_t1 teammax_t1 1.0
 x103_v1_t1 teammin_t1 -1.0
 x103_v1_t1 slots_t1 -1.0
 x103_v1_t1 window_x103 1.0
 x104_v1_t1 obj 0.7476651471494158
 x104_v1_t1 one_v1 1.0
 x104_v1_t1 teammax_t1 1.0
 x104_v1_t1 teammin_t1 -1.0
 x104_v1_t1 slots_t1 -1.0
 x104_v1_t1 window_x104 1.0
 x105_v1_t1 obj 0.7498792316265422
 x105_v1_t1 one_v1 1.0
 x105_v1_t1 teammax_t1 1.0
 x105_v1_t1 teammin_t1 -1.0
 x105_v1_t1 slots_t1 -1.0
 x105_v1_t1 window_x105 1.0
 x106_v1_t1 obj 0.7077040309820262
 x106_v1_t1 one_v1 1.0
 x106_v1_t1 teammax_t1 1.0
 x106_v1_t1 teammin_t1 -1.0
 x106_v1_t1 slots_t1 -1.0
 x106_v1_t1 window_x106 1.0
 x107_v1_t1 obj 0.5901017017808198
 x107_v1_t1 one_v1 1.0
 x107_v1_t1 teammax_t1 1.0
 x107_v1_t1 teammin_t1 -1.0
 x107_v1_t1 slots_t1 -1.0
 x107_v1_t1 window_x107 1.0
 x108_v1_t1 obj 0.7297650924344953
 x108_v1_t1 one_v1 1.0
 x108_v1_t1 teammax_t1 1.0
 x108_v1_t1 teammin_t1 -1.0
 x108_v1_t1 slots_t1 -1.0
 x108_v1_t1 window_x108 1.0
 x109_v1_t1 obj 0.6962743388340392
 x109_v1_t1 one_v1 1.0
 x109_v1_t1 teammax_t1 1.0
 x109_v1_t1 teammin_t1 -1.0
 x109_v1_t1 slots_t1 -1.0
 x109_v1_t1 window_x109 1.0
 x110_v1_t1 obj 0.6580748650516437
 x110_v1_t1 one_v1 1.0
 x110_v1_t1 teammax_t1 1.0
 x110_v1_t1 teammin_t1 -1.0
 x110_v1_t1 slots_t1 -1.0
 x110_v1_t1 window_x110 1.0
 x111_v2_t1 obj 0.7891400148708929
 x111_v2_t1 one_v2 1.0
 x111_v2_t1 teammax_t1 1.0
 x111_v2_t1 teammin_t1 -1.0
 x111_v2_t1 slots_t1 -1.0
 x111_v2_t1 window_x111 1.0
 x112_v2_t1 obj 0.7891400148708929
 x112_v2_t1 one_v2 1.0
 x112_v2_t1 teammax_t1 1.0
 x112_v2_t1 teammin_t1 -1.0
 x112_v2_t1 slots_t1 -1.0
 x112_v2_t1 window_x112 1.0
 x113_v2_t1 obj 0.7891400148708929
 x113_v2_t1 one_v2 1.0
 x113_v2_t1 teammax_t1 1.0
 x113_v2_t1 teammin_t1 -1.0
 x113_v2_t1 slots_t1 -1.0
 x113_v2_t1 window_x113 1.0
 x114_v2_t1 obj 0.7891400148708929
 x114_v2_t1 one_v2 1.0
 x114_v2_t1 teammax_t1 1.0
 x114_v2_t1 teammin_t1 -1.0
 x114_v2_t1 slots_t1 -1.0
 x114_v2_t1 window_x114 1.0
 x115_v2_t1 obj 0.7891400148708929
 x115_v2_t1 one_v2 1.0
 x115_v2_t1 teammax_t1 1.0
 x115_v2_t1 teammin_t1 -1.0
 x115_v2_t1 slots_t1 -1.0
 x115_v2_t1 window_x115 1.0
 x116_v2_t1 obj 0.7891400148708929
 x116_v2_t1 one_v2 1.0
 x116_v2_t1 teammax_t1 1.0
 x116_v2_t1 teammin_t1 -1.0
 x116_v2_t1 slots_t1 -1.0
 x116_v2_t1 window_x116 1.0
 x117_v2_t1 obj 0.7891400148708929
 x117_v2_t1 one_v2 1.0
 x117_v2_t1 teammax_t1 1.0
 x117_v2_t1 teammin_t1 -1.0
 x117_v2_t1 slots_t1 -1.0
 x117_v2_t1 window_x117 1.0
 x118_v2_t1 obj 0.7891400148708929
 x118_v2_t1 one_v2 1.0
 x118_v2_t1 teammax_t1 1.0
 x118_v2_t1 teammin_t1 -1.0
 x118_v2_t1 slots_t1 -1.0
 x118_v2_t1 window_x118 1.0
 x119_v2_t1 obj 0.7891400148708929
 x119_v2_t1 one_v2 1.0
 x119_v2_t1 teammax_t1 1.0
 x119_v2_t1 teammin_t1 -1.0
 x119_v2_t1 slots_t1 -1.0
 x119_v2_t1 window_x119 1.0
 x120_v2_t1 obj 0.7891400148708929
 x120_v2_t1 one_v2 1.0
 x120_v2_t1 teammax_t1 1.0
 x120_v2_t1 teammin_t1 -1.0
 x120_v2_t1 slots_t1 -1.0
 x120_v2_t1 window_x120 1.0
 x121_v2_t1 obj 0.7891400148708929
 x121_v2_t1 one_v2 1.0
 x121_v2_t1 teammax_t1 1.0
 x121_v2_t1 teammin_t1 -1.0
 x121_v2_t1 slots_t1 -1.0
 x121_v2_t1 window_x121 1.0
 x122_v3_t1 obj 0.8496095777891417
 x122_v3_t1 one_v3 1.0
 x122_v3_t1 teammax_t1 1.0
 x122_v3_t1 teammin_t1 -1.0
 x122_v3_t1 slots_t1 -1.0
 x122_v3_t1 window_x122 1.0
 x123_v3_t1 obj 0.8496095777891417
 x123_v3_t1 one_v3 1.0
 x123_v3_t1 teammax_t1 1.0
 x123_v3_t1 teammin_t1 -1.0
 x123_v3_t1 slots_t1 -1.0
 x123_v3_t1 window_x123 1.0
 x124_v3_t1 obj 0.8496095777891417
 x124_v3_t1 one_v3 1.0
 x124_v3_t1 teammax_t1 1.0
 x124_v3_t1 teammin_t1 -1.0
 x124_v3_t1 slots_t1 -1.0
 x124_v3_t1 window_x124 1.0
 x125_v3_t1 obj 0.8496095777891417
 x125_v3_t1 one_v3 1.0
 x125_v3_t1 teammax_t1 1.0
 x125_v3_t1 teammin_t1 -1.0
 x125_v3_t1 slots_t1 -1.0
 x125_v3_t1 window_x125 1.0
 x126_v3_t1 obj 0.8496095777891417
 x126_v3_t1 one_v3 1.0
 x126_v3_t1 teammax_t1 1.0
 x126_v3_t1 teammin_t1 -1.0
 x126_v3_t1 slots_t1 -1.0
 x126_v3_t1 window_x126 1.0
 x127_v3_t1 obj 0.8496095777891417
 x127_v3_t1 one_v3 1.0
 x127_v3_t1 teammax_t1 1.0
 x127_v3_t1 teammin_t1 -1.0
 x127_v3_t1 slots_t1 -1.0
 x127_v3_t1 window_x127 1.0
 x128_v3_t1 obj 0.8496095777891417
 x128_v3_t1 one_v3 1.0
 x128_v3_t1 teammax_t1 1.0
 x128_v3_t1 teammin_t1 -1.0
 x128_v3_t1 slots_t1 -1.0
 x128_v3_t1 window_x128 1.0
 x129_v3_t1 obj 0.8496095777891417
 x129_v3_t1 one_v3 1.0
 x129_v3_t1 teammax_t1 1.0
 x129_v3_t1 teammin_t1 -1.0
 x129_v3_t1 slots_t1 -1.0
 x129_v3_t1 window_x129 1.0
 x130_v3_t1 obj 0.8496095777891417
 x130_v3_t1 one_v3 1.0
 x130_v3_t1 teammax_t1 1.0
 x130_v3_t1 teammin_t1 -1.0
 x130_v3_t1 slots_t1 -1.0
 x130_v3_t1 window_x130 1.0
 x131_v4_t1 obj 0.722635520193043
 x131_v4_t1 one_v4 1.0
 x131_v4_t1 teammax_t1 1.0
 x131_v4_t1 teammin_t1 -1.0
 x131_v4_t1 slots_t1 -1.0
 x131_v4_t1 window_x131 1.0
 x132_v4_t1 obj 0.722635520193043
 x132_v4_t1 one_v4 1.0
 x132_v4_t1 teammax_t1 1.0
 x132_v4_t1 teammin_t1 -1.0
 x132_v4_t1 slots_t1 -1.0
 x132_v4_t1 window_x132 1.0
 x133_v4_t1 obj 0.722635520193043
 x133_v4_t1 one_v4 1.0
 x133_v4_t1 teammax_t1 1.0
 x133_v4_t1 teammin_t1 -1.0
 x133_v4_t1 slots_t1 -1.0
 x133_v4_t1 window_x133 1.0
 x134_v4_t1 obj 0.722635520193043
 x134_v4_t1 one_v4 1.0
 x134_v4_t1 teammax_t1 1.0
 x134_v4_t1 teammin_t1 -1.0
 x134_v4_t1 slots_t1 -1.0
 x134_v4_t1 window_x134 1.0
 x135_v4_t1 obj 0.722635520193043
 x135_v4_t1 one_v4 1.0
 x135_v4_t1 teammax_t1 1.0
 x135_v4_t1 teammin_t1 -1.0
 x135_v4_t1 slots_t1 -1.0
 x135_v4_t1 window_x135 1.0
 x136_v4_t1 obj 0.722635520193043
 x136_v4_t1 one_v4 1.0
 x136_v4_t1 teammax_t1 1.0
 x136_v4_t1 teammin_t1 -1.0
 x136_v4_t1 slots_t1 -1.0
 x136_v4_t1 window_x136 1.0
 x137_v4_t1 obj 0.722635520193043
 x137_v4_t1 one_v4 1.0
 x137_v4_t1 teammax_t1 1.0
 x137_v4_t1 teammin_t1 -1.0
 x137_v4_t1 slots_t1 -1.0
 x137_v4_t1 window_x137 1.0
 x138_v4_t1 obj 0.722635520193043
 x138_v4_t1 one_v4 1.0
 x138_v4_t1 teammax_t1 1.0
 x138_v4_t1 teammin_t1 -1.0
 x138_v4_t1 slots_t1 -1.0
 x138_v4_t1 window_x138 1.0
 x139_v4_t1 obj 0.722635520193043
 x139_v4_t1 one_v4 1.0
 x139_v4_t1 teammax_t1 1.0
 x139_v4_t1 teammin_t1 -1.0
 x139_v4_t1 slots_t1 -1.0
 x139_v4_t1 window_x139 1.0
 x140_v4_t1 obj 0.722635520193043
 x140_v4_t1 one_v4 1.0
 x140_v4_t1 teammax_t1 1.0
 x140_v4_t1 teammin_t1 -1.0
 x140_v4_t1 slots_t1 -1.0
 x140_v4_t1 window_x140 1.0
 x141_v4_t1 obj 0.722635520193043
 x141_v4_t1 one_v4 1.0
 x141_v4_t1 teammax_t1 1.0
 x141_v4_t1 teammin_t1 -1.0
 x141_v4_t1 slots_t1 -1.0
 x141_v4_t1 window_x141 1.0
 x142_v4_t1 obj 0.722635520193043
 x142_v4_t1 one_v4 1.0
 x142_v4_t1 teammax_t1 1.0
 x142_v4_t1 teammin_t1 -1.0
 x142_v4_t1 slots_t1 -1.0
 x142_v4_t1 window_x142 1.0
 x143_v4_t1 obj 0.722635520193043
 x143_v4_t1 one_v4 1.0
 x143_v4_t1 teammax_t1 1.0
 x143_v4_t1 teammin_t1 -1.0
 x143_v4_t1 slots_t1 -1.0
 x143_v4_t1 window_x143 1.0
 x144_v5_t1 obj 0.9290031995923596
 x144_v5_t1 one_v5 1.0
 x144_v5_t1 teammax_t1 1.0
 x144_v5_t1 teammin_t1 -1.0
 x144_v5_t1 slots_t1 -1.0
 x144_v5_t1 window_x144 1.0
 x145_v5_t1 obj 0.7440394898163973
 x145_v5_t1 one_v5 1.0
 x145_v5_t1 teammax_t1 1.0
 x145_v5_t1 teammin_t1 -1.0
 x145_v5_t1 slots_t1 -1.0
 x145_v5_t1 window_x145 1.0
 x146_v5_t1 obj 0.8414398849218456
 x146_v5_t1 one_v5 1.0
 x146_v5_t1 teammax_t1 1.0
 x146_v5_t1 teammin_t1 -1.0
 x146_v5_t1 slots_t1 -1.0
 x146_v5_t1 window_x146 1.0
 x147_v5_t1 obj 0.7862665484909794
 x147_v5_t1 one_v5 1.0
 x147_v5_t1 teammax_t1 1.0
 x147_v5_t1 teammin_t1 -1.0
 x147_v5_t1 slots_t1 -1.0
 x147_v5_t1 window_x147 1.0
 x148_v5_t1 obj 0.7864220353717308
 x148_v5_t1 one_v5 1.0
 x148_v5_t1 teammax_t1 1.0
 x148_v5_t1 teammin_t1 -1.0
 x148_v5_t1 slots_t1 -1.0
 x148_v5_t1 window_x148 1.0
 x149_v5_t1 obj 0.7864411193800265
 x149_v5_t1 one_v5 1.0
 x149_v5_t1 teammax_t1 1.0
 x149_v5_t1 teammin_t1 -1.0
 x149_v5_t1 slots_t1 -1.0
 x149_v5_t1 window_x149 1.0
 x150_v5_t1 obj 0.7865580969599969
 x150_v5_t1 one_v5 1.0
 x150_v5_t1 teammax_t1 1.0
 x150_v5_t1 teammin_t1 -1.0
 x150_v5_t1 slots_t1 -1.0
 x150_v5_t1 window_x150 1.0
 x151_v5_t1 obj 0.7865306703500502
 x151_v5_t1 one_v5 1.0
 x151_v5_t1 teammax_t1 1.0
 x151_v5_t1 teammin_t1 -1.0
 x151_v5_t1 slots_t1 -1.0
 x151_v5_t1 window_x151 1.0
 x152_v5_t1 obj 0.788578114749352
 x152_v5_t1 one_v5 1.0
 x152_v5_t1 teammax_t1 1.0
 x152_v5_t1 teammin_t1 -1.0
 x152_v5_t1 slots_t1 -1.0
 x152_v5_t1 window_x152 1.0
 x153_v5_t1 obj 0.7875740463519683
 x153_v5_t1 one_v5 1.0
 x153_v5_t1 teammax_t1 1.0
 x153_v5_t1 teammin_t1 -1.0
 x153_v5_t1 slots_t1 -1.0
 x153_v5_t1 window_x153 1.0
 x154_v5_t1 obj 0.7859172631767171
 x154_v5_t1 one_v5 1.0
 x154_v5_t1 teammax_t1 1.0
 x154_v5_t1 teammin_t1 -1.0
 x154_v5_t1 slots_t1 -1.0
 x154_v5_t1 window_x154 1.0
 x155_v5_t1 obj 0.9297307844688365
 x155_v5_t1 one_v5 1.0
 x155_v5_t1 teammax_t1 1.0
 x155_v5_t1 teammin_t1 -1.0
 x155_v5_t1 slots_t1 -1.0
 x155_v5_t1 window_x155 1.0
 x156_v5_t1 obj 0.9547728347410209
 x156_v5_t1 one_v5 1.0
 x156_v5_t1 teammax_t1 1.0
 x156_v5_t1 teammin_t1 -1.0
 x156_v5_t1 slots_t1 -1.0
 x156_v5_t1 window_x156 1.0
 x157_v5_t1 obj 0.9582853983795276
 x157_v5_t1 one_v5 1.0
 x157_v5_t1 teammax_t1 1.0
 x157_v5_t1 teammin_t1 -1.0
 x157_v5_t1 slots_t1 -1.0
 x157_v5_t1 window_x157 1.0
 x158_v5_t1 obj 0.9536125181346533
 x158_v5_t1 one_v5 1.0
 x158_v5_t1 teammax_t1 1.0
 x158_v5_t1 teammin_t1 -1.0
 x158_v5_t1 slots_t1 -1.0
 x158_v5_t1 window_x158 1.0
 x159_v6_t1 obj 0.6237624650829064
 x159_v6_t1 one_v6 1.0
 x159_v6_t1 teammax_t1 1.0
 x159_v6_t1 teammin_t1 -1.0
 x159_v6_t1 slots_t1 -1.0
 x159_v6_t1 window_x159 1.0
 x160_v6_t1 obj 0.6237624650829064
 x160_v6_t1 one_v6 1.0
 x160_v6_t1 teammax_t1 1.0
 x160_v6_t1 teammin_t1 -1.0
 x160_v6_t1 slots_t1 -1.0
 x160_v6_t1 window_x160 1.0
 x161_v6_t1 obj 0.6237624650829064
 x161_v6_t1 one_v6 1.0
 x161_v6_t1 teammax_t1 1.0
 x161_v6_t1 teammin_t1 -1.0
 x161_v6_t1 slots_t1 -1.0
 x161_v6_t1 window_x161 1.0
 x162_v6_t1 obj 0.6237624650829064
 x162_v6_t1 one_v6 1.0
 x162_v6_t1 teammax_t1 1.0
 x162_v6_t1 teammin_t1 -1.0
 x162_v6_t1 slots_t1 -1.0
 x162_v6_t1 window_x162 1.0
 x163_v6_t1 obj 0.6237624650829064
 x163_v6_t1 one_v6 1.0
 x163_v6_t1 teammax_t1 1.0
 x163_v6_t1 teammin_t1 -1.0
 x163_v6_t1 slots_t1 -1.0
 x163_v6_t1 window_x163 1.0
 x164_v6_t1 obj 0.6237624650829064
 x164_v6_t1 one_v6 1.0
 x164_v6_t1 teammax_t1 1.0
 x164_v6_t1 teammin_t1 -1.0
 x164_v6_t1 slots_t1 -1.0
 x164_v6_t1 window_x164 1.0
 x165_v6_t1 obj 0.6237624650829064
 x165_v6_t1 one_v6 1.0
 x165_v6_t1 teammax_t1 1.0
 x165_v6_t1 teammin_t1 -1.0
 x165_v6_t1 slots_t1 -1.0
 x165_v6_t1 window_x165 1.0
 x166_v6_t1 obj 0.6237624650829064
 x166_v6_t1 one_v6 1.0
 x166_v6_t1 teammax_t1 1.0
 x166_v6_t1 teammin_t1 -1.0
 x166_v6_t1 slots_t1 -1.0
 x166_v6_t1 window_x166 1.0
 x167_v6_t1 obj 0.6237624650829064
 x167_v6_t1 one_v6 1.0
 x167_v6_t1 teammax_t1 1.0
 x167_v6_t1 teammin_t1 -1.0
 x167_v6_t1 slots_t1 -1.0
 x167_v6_t1 window_x167 1.0
 x168_v6_t1 obj 0.6237624650829064
 x168_v6_t1 one_v6 1.0
 x168_v6_t1 teammax_t1 1.0
 x168_v6_t1 teammin_t1 -1.0
 x168_v6_t1 slots_t1 -1.0
 x168_v6_t1 window_x168 1.0
 x169_v6_t1 obj 0.6237624650829064
 x169_v6_t1 one_v6 1.0
 x169_v6_t1 teammax_t1 1.0
 x169_v6_t1 teammin_t1 -1.0
 x169_v6_t1 slots_t1 -1.0
 x169_v6_t1 window_x169 1.0
 x170_v7_t1 obj 0.5080891943575578
 x170_v7_t1 one_v7 1.0
 x170_v7_t1 teammax_t1 1.0
 x170_v7_t1 teammin_t1 -1.0
 x170_v7_t1 slots_t1 -1.0
 x170_v7_t1 window_x170 1.0
 x171_v7_t1 obj 0.5228484926099061
 x171_v7_t1 one_v7 1.0
 x171_v7_t1 teammax_t1 1.0
 x171_v7_t1 teammin_t1 -1.0
 x171_v7_t1 slots_t1 -1.0
 x171_v7_t1 window_x171 1.0
 x172_v7_t1 obj 0.6163561208337769
 x172_v7_t1 one_v7 1.0
 x172_v7_t1 teammax_t1 1.0
 x172_v7_t1 teammin_t1 -1.0
 x172_v7_t1 slots_t1 -1.0
 x172_v7_t1 window_x172 1.0
 x173_v7_t1 obj 0.5089574736409321
 x173_v7_t1 one_v7 1.0
 x173_v7_t1 teammax_t1 1.0
 x173_v7_t1 teammin_t1 -1.0
 x173_v7_t1 slots_t1 -1.0
 x173_v7_t1 window_x173 1.0
 x174_v7_t1 obj 0.5041877818079811
 x174_v7_t1 one_v7 1.0
 x174_v7_t1 teammax_t1 1.0
 x174_v7_t1 teammin_t1 -1.0
 x174_v7_t1 slots_t1 -1.0
 x174_v7_t1 window_x174 1.0
 x175_v7_t1 obj 0.5264136182154135
 x175_v7_t1 one_v7 1.0
 x175_v7_t1 teammax_t1 1.0
 x175_v7_t1 teammin_t1 -1.0
 x175_v7_t1 slots_t1 -1.0
 x175_v7_t1 window_x175 1.0
 x176_v7_t1 obj 0.5373214330125351
 x176_v7_t1 one_v7 1.0
 x176_v7_t1 teammax_t1 1.0
 x176_v7_t1 teammin_t1 -1.0
 x176_v7_t1 slots_t1 -1.0
 x176_v7_t1 window_x176 1.0
 x177_v7_t1 obj 0.47617483197644334
 x177_v7_t1 one_v7 1.0
 x177_v7_t1 teammax_t1 1.0
 x177_v7_t1 teammin_t1 -1.0
 x177_v7_t1 slots_t1 -1.0
 x177_v7_t1 window_x177 1.0
 x178_v7_t1 obj 0.4762386551429313
 x178_v7_t1 one_v7 1.0
 x178_v7_t1 teammax_t1 1.0
 x178_v7_t1 teammin_t1 -1.0
 x178_v7_t1 slots_t1 -1.0
 x178_v7_t1 window_x178 1.0
 x179_v0_t2 obj 0.8878895353199249
 x179_v0_t2 one_v0 1.0
 x179_v0_t2 teammax_t2 1.0
 x179_v0_t2 teammin_t2 -1.0
 x179_v0_t2 slots_t2 -1.0
 x179_v0_t2 window_x179 1.0
 x180_v0_t2 obj 0.6471116747509191
 x180_v0_t2 one_v0 1.0
 x180_v0_t2 teammax_t2 1.0
 x180_v0_t2 teammin_t2 -1.0
 x180_v0_t2 slots_t2 -1.0
 x180_v0_t2 window_x180 1.0
 x181_v0_t2 obj 0.8382958824165102
 x181_v0_t2 one_v0 1.0
 x181_v0_t2 teammax_t2 1.0
 x181_v0_t2 teammin_t2 -1.0
 x181_v0_t2 slots_t2 -1.0
 x181_v0_t2 window_x181 1.0
 x182_v0_t2 obj 0.8925135986650156
 x182_v0_t2 one_v0 1.0
 x182_v0_t2 teammax_t2 1.0
 x182_v0_t2 teammin_t2 -1.0
 x182_v0_t2 slots_t2 -1.0
 x182_v0_t2 window_x182 1.0
 x183_v0_t2 obj 0.9582793495795634
 x183_v0_t2 one_v0 1.0
 x183_v0_t2 teammax_t2 1.0
 x183_v0_t2 teammin_t2 -1.0
 x183_v0_t2 slots_t2 -1.0
 x183_v0_t2 window_x183 1.0
 x184_v0_t2 obj 0.8906172022963621
 x184_v0_t2 one_v0 1.0
 x184_v0_t2 teammax_t2 1.0
 x184_v0_t2 teammin_t2 -1.0
 x184_v0_t2 slots_t2 -1.0
 x184_v0_t2 window_x184 1.0
 x185_v0_t2 obj 0.9726198046404482
 x185_v0_t2 one_v0 1.0
 x185_v0_t2 teammax_t2 1.0
 x185_v0_t2 teammin_t2 -1.0
 x185_v0_t2 slots_t2 -1.0
 x185_v0_t2 window_x185 1.0
 x186_v0_t2 obj 0.9217477286044609
 x186_v0_t2 one_v0 1.0
 x186_v0_t2 teammax_t2 1.0
 x186_v0_t2 teammin_t2 -1.0
 x186_v0_t2 slots_t2 -1.0
 x186_v0_t2 window_x186 1.0
 x187_v0_t2 obj 0.6573480950586968
 x187_v0_t2 one_v0 1.0
 x187_v0_t2 teammax_t2 1.0
 x187_v0_t2 teammin_t2 -1.0
 x187_v0_t2 slots_t2 -1.0
 x187_v0_t2 window_x187 1.0
 x188_v0_t2 obj 0.8080108301398292
 x188_v0_t2 one_v0 1.0
 x188_v0_t2 teammax_t2 1.0
 x188_v0_t2 teammin_t2 -1.0
 x188_v0_t2 slots_t2 -1.0
 x188_v0_t2 window_x188 1.0
 x189_v0_t2 obj 0.7682762035047012
 x189_v0_t2 one_v0 1.0
 x189_v0_t2 teammax_t2 1.0
 x189_v0_t2 teammin_t2 -1.0
 x189_v0_t2 slots_t2 -1.0
 x189_v0_t2 window_x189 1.0
 x190_v0_t2 obj 0.8938793401306175
 x190_v0_t2 one_v0 1.0
 x190_v0_t2 teammax_t2 1.0
 x190_v0_t2 teammin_t2 -1.0
 x190_v0_t2 slots_t2 -1.0
 x190_v0_t2 window_x190 1.0
 x191_v1_t2 obj 0.8958163881786098
 x191_v1_t2 one_v1 1.0
 x191_v1_t2 teammax_t2 1.0
 x191_v1_t2 teammin_t2 -1.0
 x191_v1_t2 slots_t2 -1.0
 x191_v1_t2 window_x191 1.0
 x192_v1_t2 obj 0.8958163881786098
 x192_v1_t2 one_v1 1.0
 x192_v1_t2 teammax_t2 1.0
 x192_v1_t2 teammin_t2 -1.0
 x192_v1_t2 slots_t2 -1.0
 x192_v1_t2 window_x192 1.0
 x193_v1_t2 obj 0.8958163881786098
 x193_v1_t2 one_v1 1.0
 x193_v1_t2 teammax_t2 1.0
 x193_v1_t2 teammin_t2 -1.0
 x193_v1_t2 slots_t2 -1.0
 x193_v1_t2 window_x193 1.0
 x194_v1_t2 obj 0.8958163881786098
 x194_v1_t2 one_v1 1.0
 x194_v1_t2 teammax_t2 1.0
 x194_v1_t2 teammin_t2 -1.0
 x194_v1_t2 slots_t2 -1.0
 x194_v1_t2 window_x194 1.0
 x195_v1_t2 obj 0.8958163881786098
 x195_v1_t2 one_v1 1.0
 x195_v1_t2 teammax_t2 1.0
 x195_v1_t2 teammin_t2 -1.0
 x195_v1_t2 slots_t2 -1.0
 x195_v1_t2 window_x195 1.0
 x196_v1_t2 obj 0.9828542879817986
 x196_v1_t2 one_v1 1.0
 x196_v1_t2 teammax_t2 1.0
 x196_v1_t2 teammin_t2 -1.0
 x196_v1_t2 slots_t2 -1.0
 x196_v1_t2 window_x196 1.0
 x197_v1_t2 obj 0.8958163881786098
 x197_v1_t2 one_v1 1.0
 x197_v1_t2 teammax_t2 1.0
 x197_v1_t2 teammin_t2 -1.0
 x197_v1_t2 slots_t2 -1.0
 x197_v1_t2 window_x197 1.0
 x198_v1_t2 obj 0.8958163881786098
 x198_v1_t2 one_v1 1.0
 x198_v1_t2 teammax_t2 1.0
 x198_v1_t2 teammin_t2 -1.0
 x198_v1_t2 slots_t2 -1.0
 x198_v1_t2 window_x198 1.0
 x199_v1_t2 obj 0.8958163881786098
 x199_v1_t2 one_v1 1.0
 x199_v1_t2 teammax_t2 1.0
 x199_v1_t2 teammin_t2 -1.0
 x199_v1_t2 slots_t2 -1.0
 x199_v1_t2 window_x199 1.0
 x200_v1_t2 obj 0.8958163881786098
 x200_v1_t2 one_v1 1.0
 x200_v1_t2 teammax_t2 1.0
 x200_v1_t2 teammin_t2 -1.0
 x200_v1_t2 slots_t2 -1.0
 x200_v1_t2 window_x200 1.0
 x201_v2_t2 obj 0.7562454303392534
 x201_v2_t2 one_v2 1.0
 x201_v2_t2 teammax_t2 1.0
 x201_v2_t2 teammin_t2 -1.0
 x201_v2_t2 slots_t2 -1.0
 x201_v2_t2 window_x201 1.0
 x202_v2_t2 obj 0.7562454303392534
 x202_v2_t2 one_v2 1.0
 x202_v2_t2 teammax_t2 1.0
 x202_v2_t2 teammin_t2 -1.0
 x202_v2_t2 slots_t2 -1.0
 x202_v2_t2 window_x202 1.0
 x203_v2_t2 obj 0.7562454303392534
 x203_v2_t2 one_v2 1.0
 x203_v2_t2 teammax_t2 1.0
 x203_v2_t2 teammin_t2 -1.0
 x203_v2_t2 slots_t2 -1.0
 x203_v2_t2 window_x203 1.0
 x204_v2_t2 obj 0.7562454303392534
 x204_v2_t2 one_v2 1.0
 x204_v2_t2 teammax_t2 1.0
 x204_v2_t2 teammin_t2 -1.0
 x204_v2_t2 slots_t2 -1.0
 x204_v2_t2 window_x204 1.0
 x205_v2_t2 obj 0.7562454303392534
 x205_v2_t2 one_v2 1.0
 x205_v2_t2 teammax_t2 1.0
 x205_v2_t2 teammin_t2 -1.0
 x205_v2_t2 slots_t2 -1.0
 x205_v2_t2 window_x205 1.0
 x206_v2_t2 obj 0.7562454303392534
 x206_v2_t2 one_v2 1.0
 x206_v2_t2 teammax_t2 1.0
 x206_v2_t2 teammin_t2 -1.0
 x206_v2_t2 slots_t2 -1.0
 x206_v2_t2 window_x206 1.0
 x207_v2_t2 obj 0.7562454303392534
 x207_v2_t2 one_v2 1.0
 x207_v2_t2 teammax_t2 1.0
 x207_v2_t2 teammin_t2 -1.0
 x207_v2_t2 slots_t2 -1.0
 x207_v2_t2 window_x207 1.0
 x208_v2_t2 obj 0.7562454303392534
 x208_v2_t2 one_v2 1.0
 x208_v2_t2 teammax_t2 1.0
 x208_v2_t2 teammin_t2 -1.0
 x208_v2_t2 slots_t2 -1.0
 x208_v2_t2 window_x208 1.0
 x209_v2_t2 obj 0.7562454303392534
 x209_v2_t2 one_v2 1.0
 x209_v2_t2 teammax_t2 1.0
 x209_v2_t2 teammin_t2 -1.0
 x209_v2_t2 slots_t2 -1.0
 x209_v2_t2 window_x209 1.0
 x210_v2_t2 obj 0.7562454303392534
 x210_v2_t2 one_v2 1.0
 x210_v2_t2 teammax_t2 1.0
 x210_v2_t2 teammin_t2 -1.0
 x210_v2_t2 slots_t2 -1.0
 x210_v2_t2 window_x210 1.0
 x211_v2_t2 obj 0.7562454303392534
 x211_v2_t2 one_v2 1.0
 x211_v2_t2 teammax_t2 1.0
 x211_v2_t2 teammin_t2 -1.0
 x211_v2_t2 slots_t2 -1.0
 x211_v2_t2 window_x211 1.0
 x212_v3_t2 obj 1.8193616680325997
 x212_v3_t2 one_v3 1.0
 x212_v3_t2 teammax_t2 1.0
 x212_v3_t2 teammin_t2 -1.0
 x212_v3_t2 slots_t2 -1.0
 x212_v3_t2 window_x212 1.0
 x213_v3_t2 obj 1.4877192705699278
 x213_v3_t2 one_v3 1.0
 x213_v3_t2 teammax_t2 1.0
 x213_v3_t2 teammin_t2 -1.0
 x213_v3_t2 slots_t2 -1.0
 x213_v3_t2 window_x213 1.0
 x214_v3_t2 obj 1.826961580119272
 x214_v3_t2 one_v3 1.0
 x214_v3_t2 teammax_t2 1.0
 x214_v3_t2 teammin_t2 -1.0
 x214_v3_t2 slots_t2 -1.0
 x214_v3_t2 window_x214 1.0
 x215_v3_t2 obj 1.827731666014447
 x215_v3_t2 one_v3 1.0
 x215_v3_t2 teammax_t2 1.0
 x215_v3_t2 teammin_t2 -1.0
 x215_v3_t2 slots_t2 -1.0
 x215_v3_t2 window_x215 1.0
 x216_v3_t2 obj 1.805153633535886
 x216_v3_t2 one_v3 1.0
 x216_v3_t2 teammax_t2 1.0
 x216_v3_t2 teammin_t2 -1.0
 x216_v3_t2 slots_t2 -1.0
 x216_v3_t2 window_x216 1.0
 x217_v3_t2 obj 1.8033898832932844
 x217_v3_t2 one_v3 1.0
 x217_v3_t2 teammax_t2 1.0
 x217_v3_t2 teammin_t2 -1.0
 x217_v3_t2 slots_t2 -1.0
 x217_v3_t2 window_x217 1.0
 x218_v3_t2 obj 1.811425088723523
 x218_v3_t2 one_v3 1.0
 x218_v3_t2 teammax_t2 1.0
 x218_v3_t2 teammin_t2 -1.0
 x218_v3_t2 slots_t2 -1.0
 x218_v3_t2 window_x218 1.0
 x219_v3_t2 obj 1.5370243104745562
 x219_v3_t2 one_v3 1.0
 x219_v3_t2 teammax_t2 1.0
 x219_v3_t2 teammin_t2 -1.0
 x219_v3_t2 slots_t2 -1.0
 x219_v3_t2 window_x219 1.0
 x220_v3_t2 obj 1.6968282032131126
 x220_v3_t2 one_v3 1.0
 x220_v3_t2 teammax_t2 1.0
 x220_v3_t2 teammin_t2 -1.0
 x220_v3_t2 slots_t2 -1.0
 x220_v3_t2 window_x220 1.0
 x221_v3_t2 obj 1.8303835106271418
 x221_v3_t2 one_v3 1.0
 x221_v3_t2 teammax_t2 1.0
 x221_v3_t2 teammin_t2 -1.0
 x221_v3_t2 slots_t2 -1.0
 x221_v3_t2 window_x221 1.0
 x222_v3_t2 obj 1.8318370948464282
 x222_v3_t2 one_v3 1.0
 x222_v3_t2 teammax_t2 1.0
 x222_v3_t2 teammin_t2 -1.0
 x222_v3_t2 slots_t2 -1.0
 x222_v3_t2 window_x222 1.0
 x223_v3_t2 obj 0.8920892644709958
 x223_v3_t2 one_v3 1.0
 x223_v3_t2 teammax_t2 1.0
 x223_v3_t2 teammin_t2 -1.0
 x223_v3_t2 slots_t2 -1.0
 x223_v3_t2 window_x223 1.0
 x224_v3_t2 obj 1.6902522591684725
 x224_v3_t2 one_v3 1.0
 x224_v3_t2 teammax_t2 1.0
 x224_v3_t2 teammin_t2 -1.0
 x224_v3_t2 slots_t2 -1.0
 x224_v3_t2 window_x224 1.0
 x225_v3_t2 obj 1.8184427429222174
 x225_v3_t2 one_v3 1.0
 x225_v3_t2 teammax_t2 1.0
 x225_v3_t2 teammin_t2 -1.0
 x225_v3_t2 slots_t2 -1.0
 x225_v3_t2 window_x225 1.0
 x226_v4_t2 obj 0.76654394588501
 x226_v4_t2 one_v4 1.0
 x226_v4_t2 teammax_t2 1.0
 x226_v4_t2 teammin_t2 -1.0
 x226_v4_t2 slots_t2 -1.0
 x226_v4_t2 window_x226 1.0
 x227_v4_t2 obj 0.7599265003792278
 x227_v4_t2 one_v4 1.0
 x227_v4_t2 teammax_t2 1.0
 x227_v4_t2 teammin_t2 -1.0
 x227_v4_t2 slots_t2 -1.0
 x227_v4_t2 window_x227 1.0
 x228_v4_t2 obj 0.7649022648712046
 x228_v4_t2 one_v4 1.0
 x228_v4_t2 teammax_t2 1.0
 x228_v4_t2 teammin_t2 -1.0
 x228_v4_t2 slots_t2 -1.0
 x228_v4_t2 window_x228 1.0
 x229_v4_t2 obj 0.7662053352030281
 x229_v4_t2 one_v4 1.0
 x229_v4_t2 teammax_t2 1.0
 x229_v4_t2 teammin_t2 -1.0
 x229_v4_t2 slots_t2 -1.0
 x229_v4_t2 window_x229 1.0
 x230_v4_t2 obj 0.766380778944719
 x230_v4_t2 one_v4 1.0
 x230_v4_t2 teammax_t2 1.0
 x230_v4_t2 teammin_t2 -1.0
 x230_v4_t2 slots_t2 -1.0
 x230_v4_t2 window_x230 1.0
 x231_v4_t2 obj 0.7664268668065375
 x231_v4_t2 one_v4 1.0
 x231_v4_t2 teammax_t2 1.0
 x231_v4_t2 teammin_t2 -1.0
 x231_v4_t2 slots_t2 -1.0
 x231_v4_t2 window_x231 1.0
 x232_v4_t2 obj 0.7653448502688863
 x232_v4_t2 one_v4 1.0
 x232_v4_t2 teammax_t2 1.0
 x232_v4_t2 teammin_t2 -1.0
 x232_v4_t2 slots_t2 -1.0
 x232_v4_t2 window_x232 1.0
 x233_v4_t2 obj 0.7654456853614628
 x233_v4_t2 one_v4 1.0
 x233_v4_t2 teammax_t2 1.0
 x233_v4_t2 teammin_t2 -1.0
 x233_v4_t2 slots_t2 -1.0
 x233_v4_t2 window_x233 1.0
 x234_v4_t2 obj 0.7654099458851661
 x234_v4_t2 one_v4 1.0
 x234_v4_t2 teammax_t2 1.0
 x234_v4_t2 teammin_t2 -1.0
 x234_v4_t2 slots_t2 -1.0
 x234_v4_t2 window_x234 1.0
 x235_v5_t2 obj 0.5543345388822742
 x235_v5_t2 one_v5 1.0
 x235_v5_t2 teammax_t2 1.0
 x235_v5_t2 teammin_t2 -1.0
 x235_v5_t2 slots_t2 -1.0
 x235_v5_t2 window_x235 1.0
 x236_v5_t2 obj 0.5543345388822742
 x236_v5_t2 one_v5 1.0
 x236_v5_t2 teammax_t2 1.0
 x236_v5_t2 teammin_t2 -1.0
 x236_v5_t2 slots_t2 -1.0
 x236_v5_t2 window_x236 1.0
 x237_v5_t2 obj 0.5543345388822742
 x237_v5_t2 one_v5 1.0
 x237_v5_t2 teammax_t2 1.0
 x237_v5_t2 teammin_t2 -1.0
 x237_v5_t2 slots_t2 -1.0
 x237_v5_t2 window_x237 1.0
 x238_v5_t2 obj 0.5543345388822742
 x238_v5_t2 one_v5 1.0
 x238_v5_t2 teammax_t2 1.0
 x238_v5_t2 teammin_t2 -1.0
 x238_v5_t2 slots_t2 -1.0
 x238_v5_t2 window_x238 1.0
 x239_v5_t2 obj 0.5543345388822742
 x239_v5_t2 one_v5 1.0
 x239_v5_t2 teammax_t2 1.0
 x239_v5_t2 teammin_t2 -1.0
 x239_v5_t2 slots_t2 -1.0
 x239_v5_t2 window_x239 1.0
 x240_v5_t2 obj 0.5543345388822742
 x240_v5_t2 one_v5 1.0
 x240_v5_t2 teammax_t2 1.0
 x240_v5_t2 teammin_t2 -1.0
 x240_v5_t2 slots_t2 -1.0
 x240_v5_t2 window_x240 1.0
 x241_v5_t2 obj 0.5543345388822742
 x241_v5_t2 one_v5 1.0
 x241_v5_t2 teammax_t2 1.0
 x241_v5_t2 teammin_t2 -1.0
 x241_v5_t2 slots_t2 -1.0
 x241_v5_t2 window_x241 1.0
 x242_v5_t2 obj 0.5543345388822742
 x242_v5_t2 one_v5 1.0
 x242_v5_t2 teammax_t2 1.0
 x242_v5_t2 teammin_t2 -1.0
 x242_v5_t2 slots_t2 -1.0
 x242_v5_t2 window_x242 1.0
 x243_v5_t2 obj 0.5543345388822742
 x243_v5_t2 one_v5 1.0
 x243_v5_t2 teammax_t2 1.0
 x243_v5_t2 teammin_t2 -1.0
 x243_v5_t2 slots_t2 -1.0
 x243_v5_t2 window_x243 1.0
 x244_v5_t2 obj 0.5543345388822742
 x244_v5_t2 one_v5 1.0
 x244_v5_t2 teammax_t2 1.0
 x244_v5_t2 teammin_t2 -1.0
 x244_v5_t2 slots_t2 -1.0
 x244_v5_t2 window_x244 1.0
 x245_v5_t2 obj 0.5543345388822742
 x245_v5_t2 one_v5 1.0
 x245_v5_t2 teammax_t2 1.0
 x245_v5_t2 teammin_t2 -1.0
 x245_v5_t2 slots_t2 -1.0
 x245_v5_t2 window_x245 1.0
 x246_v5_t2 obj 0.5543345388822742
 x246_v5_t2 one_v5 1.0
 x246_v5_t2 teammax_t2 1.0
 x246_v5_t2 teammin_t2 -1.0
 x246_v5_t2 slots_t2 -1.0
 x246_v5_t2 window_x246 1.0
 x247_v6_t2 obj 0.7203914900018215
 x247_v6_t2 one_v6 1.0
 x247_v6_t2 teammax_t2 1.0
 x247_v6_t2 teammin_t2 -1.0
 x247_v6_t2 slots_t2 -1.0
 x247_v6_t2 window_x247 1.0
 x248_v6_t2 obj 0.7203914900018215
 x248_v6_t2 one_v6 1.0
 x248_v6_t2 teammax_t2 1.0
 x248_v6_t2 teammin_t2 -1.0
 x248_v6_t2 slots_t2 -1.0
 x248_v6_t2 window_x248 1.0
 x249_v6_t2 obj 0.7203914900018215
 x249_v6_t2 one_v6 1.0
 x249_v6_t2 teammax_t2 1.0
 x249_v6_t2 teammin_t2 -1.0
 x249_v6_t2 slots_t2 -1.0
 x249_v6_t2 window_x249 1.0
 x250_v6_t2 obj 0.7203914900018215
 x250_v6_t2 one_v6 1.0
 x250_v6_t2 teammax_t2 1.0
 x250_v6_t2 teammin_t2 -1.0
 x250_v6_t2 slots_t2 -1.0
 x250_v6_t2 window_x250 1.0
 x251_v6_t2 obj 0.7203914900018215
 x251_v6_t2 one_v6 1.0
 x251_v6_t2 teammax_t2 1.0
 x251_v6_t2 teammin_t2 -1.0
 x251_v6_t2 slots_t2 -1.0
 x251_v6_t2 window_x251 1.0
 x252_v6_t2 obj 0.7203914900018215
 x252_v6_t2 one_v6 1.0
 x252_v6_t2 teammax_t2 1.0
 x252_v6_t2 teammin_t2 -1.0
 x252_v6_t2 slots_t2 -1.0
 x252_v6_t2 window_x252 1.0
 x253_v6_t2 obj 0.7203914900018215
 x253_v6_t2 one_v6 1.0
 x253_v6_t2 teammax_t2 1.0
 x253_v6_t2 teammin_t2 -1.0
 x253_v6_t2 slots_t2 -1.0
 x253_v6_t2 window_x253 1.0
 x254_v6_t2 obj 0.7203914900018215
 x254_v6_t2 one_v6 1.0
 x254_v6_t2 teammax_t2 1.0
 x254_v6_t2 teammin_t2 -1.0
 x254_v6_t2 slots_t2 -1.0
 x254_v6_t2 window_x254 1.0
 x255_v7_t2 obj 0.7186767176893581
 x255_v7_t2 one_v7 1.0
 x255_v7_t2 teammax_t2 1.0
 x255_v7_t2 teammin_t2 -1.0
 x255_v7_t2 slots_t2 -1.0
 x255_v7_t2 window_x255 1.0
 x256_v7_t2 obj 0.7186767176893581
 x256_v7_t2 one_v7 1.0
 x256_v7_t2 teammax_t2 1.0
 x256_v7_t2 teammin_t2 -1.0
 x256_v7_t2 slots_t2 -1.0
 x256_v7_t2 window_x256 1.0
 x257_v7_t2 obj 0.7186767176893581
 x257_v7_t2 one_v7 1.0
 x257_v7_t2 teammax_t2 1.0
 x257_v7_t2 teammin_t2 -1.0
 x257_v7_t2 slots_t2 -1.0
 x257_v7_t2 window_x257 1.0
 x258_v7_t2 obj 0.7186767176893581
 x258_v7_t2 one_v7 1.0
 x258_v7_t2 teammax_t2 1.0
 x258_v7_t2 teammin_t2 -1.0
 x258_v7_t2 slots_t2 -1.0
 x258_v7_t2 window_x258 1.0
 x259_v7_t2 obj 0.7186767176893581
 x259_v7_t2 one_v7 1.0
 x259_v7_t2 teammax_t2 1.0
 x259_v7_t2 teammin_t2 -1.0
 x259_v7_t2 slots_t2 -1.0
 x259_v7_t2 window_x259 1.0
 x260_v7_t2 obj 0.7186767176893581
 x260_v7_t2 one_v7 1.0
 x260_v7_t2 teammax_t2 1.0
 x260_v7_t2 teammin_t2 -1.0
 x260_v7_t2 slots_t2 -1.0
 x260_v7_t2 window_x260 1.0
 x261_v7_t2 obj 0.7186767176893581
 x261_v7_t2 one_v7 1.0
 x261_v7_t2 teammax_t2 1.0
 x261_v7_t2 teammin_t2 -1.0
 x261_v7_t2 slots_t2 -1.0
 x261_v7_t2 window_x261 1.0
 x262_v7_t2 obj 0.7186767176893581
 x262_v7_t2 one_v7 1.0
 x262_v7_t2 teammax_t2 1.0
 x262_v7_t2 teammin_t2 -1.0
 x262_v7_t2 slots_t2 -1.0
 x262_v7_t2 window_x262 1.0
 x263_v7_t2 obj 0.8960303089763316
 x263_v7_t2 one_v7 1.0
 x263_v7_t2 teammax_t2 1.0
 x263_v7_t2 teammin_t2 -1.0
 x263_v7_t2 slots_t2 -1.0
 x263_v7_t2 window_x263 1.0
 x264_v7_t2 obj 0.7186767176893581
 x264_v7_t2 one_v7 1.0
 x264_v7_t2 teammax_t2 1.0
 x264_v7_t2 teammin_t2 -1.0
 x264_v7_t2 slots_t2 -1.0
 x264_v7_t2 window_x264 1.0
 x265_v7_t2 obj 0.7186767176893581
 x265_v7_t2 one_v7 1.0
 x265_v7_t2 teammax_t2 1.0
 x265_v7_t2 teammin_t2 -1.0
 x265_v7_t2 slots_t2 -1.0
 x265_v7_t2 window_x265 1.0
 x266_v7_t2 obj 0.7186767176893581
 x266_v7_t2 one_v7 1.0
 x266_v7_t2 teammax_t2 1.0
 x266_v7_t2 teammin_t2 -1.0
 x266_v7_t2 slots_t2 -1.0
 x266_v7_t2 window_x266 1.0
 x267_v7_t2 obj 0.7186767176893581
 x267_v7_t2 one_v7 1.0
 x267_v7_t2 teammax_t2 1.0
 x267_v7_t2 teammin_t2 -1.0
 x267_v7_t2 slots_t2 -1.0
 x267_v7_t2 window_x267 1.0
 x268_v0_t3 obj 0.7338147079508643
 x268_v0_t3 one_v0 1.0
 x268_v0_t3 teammax_t3 1.0
 x268_v0_t3 teammin_t3 -1.0
 x268_v0_t3 slots_t3 -1.0
 x268_v0_t3 window_x268 1.0
 x269_v0_t3 obj 0.8048788204854819
 x269_v0_t3 one_v0 1.0
 x269_v0_t3 teammax_t3 1.0
 x269_v0_t3 teammin_t3 -1.0
 x269_v0_t3 slots_t3 -1.0
 x269_v0_t3 window_x269 1.0
 x270_v0_t3 obj 0.8244253596559674
 x270_v0_t3 one_v0 1.0
 x270_v0_t3 teammax_t3 1.0
 x270_v0_t3 teammin_t3 -1.0
 x270_v0_t3 slots_t3 -1.0
 x270_v0_t3 window_x270 1.0
 x271_v0_t3 obj 0.8260908345370619
 x271_v0_t3 one_v0 1.0
 x271_v0_t3 teammax_t3 1.0
 x271_v0_t3 teammin_t3 -1.0
 x271_v0_t3 slots_t3 -1.0
 x271_v0_t3 window_x271 1.0
 x272_v0_t3 obj 0.8266081305093107
 x272_v0_t3 one_v0 1.0
 x272_v0_t3 teammax_t3 1.0
 x272_v0_t3 teammin_t3 -1.0
 x272_v0_t3 slots_t3 -1.0
 x272_v0_t3 window_x272 1.0
 x273_v0_t3 obj 0.8280632824676207
 x273_v0_t3 one_v0 1.0
 x273_v0_t3 teammax_t3 1.0
 x273_v0_t3 teammin_t3 -1.0
 x273_v0_t3 slots_t3 -1.0
 x273_v0_t3 window_x273 1.0
 x274_v0_t3 obj 0.5569960799201849
 x274_v0_t3 one_v0 1.0
 x274_v0_t3 teammax_t3 1.0
 x274_v0_t3 teammin_t3 -1.0
 x274_v0_t3 slots_t3 -1.0
 x274_v0_t3 window_x274 1.0
 x275_v0_t3 obj 0.7549197004929459
 x275_v0_t3 one_v0 1.0
 x275_v0_t3 teammax_t3 1.0
 x275_v0_t3 teammin_t3 -1.0
 x275_v0_t3 slots_t3 -1.0
 x275_v0_t3 window_x275 1.0
 x276_v0_t3 obj 0.5090616324024104
 x276_v0_t3 one_v0 1.0
 x276_v0_t3 teammax_t3 1.0
 x276_v0_t3 teammin_t3 -1.0
 x276_v0_t3 slots_t3 -1.0
 x276_v0_t3 window_x276 1.0
 x277_v0_t3 obj 0.5471542691714383
 x277_v0_t3 one_v0 1.0
 x277_v0_t3 teammax_t3 1.0
 x277_v0_t3 teammin_t3 -1.0
 x277_v0_t3 slots_t3 -1.0
 x277_v0_t3 window_x277 1.0
 x278_v0_t3 obj 0.7533077666769316
 x278_v0_t3 one_v0 1.0
 x278_v0_t3 teammax_t3 1.0
 x278_v0_t3 teammin_t3 -1.0
 x278_v0_t3 slots_t3 -1.0
 x278_v0_t3 window_x278 1.0
 x279_v0_t3 obj 0.8221502556042497
 x279_v0_t3 one_v0 1.0
 x279_v0_t3 teammax_t3 1.0
 x279_v0_t3 teammin_t3 -1.0
 x279_v0_t3 slots_t3 -1.0
 x279_v0_t3 window_x279 1.0
 x280_v1_t3 obj 0.7692737830104266
 x280_v1_t3 one_v1 1.0
 x280_v1_t3 teammax_t3 1.0
 x280_v1_t3 teammin_t3 -1.0
 x280_v1_t3 slots_t3 -1.0
 x280_v1_t3 window_x280 1.0
 x281_v1_t3 obj 0.7847456202395743
 x281_v1_t3 one_v1 1.0
 x281_v1_t3 teammax_t3 1.0
 x281_v1_t3 teammin_t3 -1.0
 x281_v1_t3 slots_t3 -1.0
 x281_v1_t3 window_x281 1.0
 x282_v1_t3 obj 0.7692054020256136
 x282_v1_t3 one_v1 1.0
 x282_v1_t3 teammax_t3 1.0
 x282_v1_t3 teammin_t3 -1.0
 x282_v1_t3 slots_t3 -1.0
 x282_v1_t3 window_x282 1.0
 x283_v1_t3 obj 0.7694430224445623
 x283_v1_t3 one_v1 1.0
 x283_v1_t3 teammax_t3 1.0
 x283_v1_t3 teammin_t3 -1.0
 x283_v1_t3 slots_t3 -1.0
 x283_v1_t3 window_x283 1.0
 x284_v1_t3 obj 0.769044771056835
 x284_v1_t3 one_v1 1.0
 x284_v1_t3 teammax_t3 1.0
 x284_v1_t3 teammin_t3 -1.0
 x284_v1_t3 slots_t3 -1.0
 x284_v1_t3 window_x284 1.0
 x285_v1_t3 obj 0.8180310265075803
 x285_v1_t3 one_v1 1.0
 x285_v1_t3 teammax_t3 1.0
 x285_v1_t3 teammin_t3 -1.0
 x285_v1_t3 slots_t3 -1.0
 x285_v1_t3 window_x285 1.0
 x286_v1_t3 obj 0.7691979606565249
 x286_v1_t3 one_v1 1.0
 x286_v1_t3 teammax_t3 1.0
 x286_v1_t3 teammin_t3 -1.0
 x286_v1_t3 slots_t3 -1.0
 x286_v1_t3 window_x286 1.0
 x287_v1_t3 obj 0.7693119346264592
 x287_v1_t3 one_v1 1.0
 x287_v1_t3 teammax_t3 1.0
 x287_v1_t3 teammin_t3 -1.0
 x287_v1_t3 slots_t3 -1.0
 x287_v1_t3 window_x287 1.0
 x288_v1_t3 obj 0.7693268310125078
 x288_v1_t3 one_v1 1.0
 x288_v1_t3 teammax_t3 1.0
 x288_v1_t3 teammin_t3 -1.0
 x288_v1_t3 slots_t3 -1.0
 x288_v1_t3 window_x288 1.0
 x289_v1_t3 obj 0.7695016828920427
 x289_v1_t3 one_v1 1.0
 x289_v1_t3 teammax_t3 1.0
 x289_v1_t3 teammin_t3 -1.0
 x289_v1_t3 slots_t3 -1.0
 x289_v1_t3 window_x289 1.0
 x290_v2_t3 obj 0.5905341270091606
 x290_v2_t3 one_v2 1.0
 x290_v2_t3 teammax_t3 1.0
 x290_v2_t3 teammin_t3 -1.0
 x290_v2_t3 slots_t3 -1.0
 x290_v2_t3 window_x290 1.0
 x291_v2_t3 obj 0.5905341270091606
 x291_v2_t3 one_v2 1.0
 x291_v2_t3 teammax_t3 1.0
 x291_v2_t3 teammin_t3 -1.0
 x291_v2_t3 slots_t3 -1.0
 x291_v2_t3 window_x291 1.0
 x292_v2_t3 obj 0.5905341270091606
 x292_v2_t3 one_v2 1.0
 x292_v2_t3 teammax_t3 1.0
 x292_v2_t3 teammin_t3 -1.0
 x292_v2_t3 slots_t3 -1.0
 x292_v2_t3 window_x292 1.0
 x293_v2_t3 obj 0.5905341270091606
 x293_v2_t3 one_v2 1.0
 x293_v2_t3 teammax_t3 1.0
 x293_v2_t3 teammin_t3 -1.0
 x293_v2_t3 slots_t3 -1.0
 x293_v2_t3 window_x293 1.0
 x294_v2_t3 obj 0.5905341270091606
 x294_v2_t3 one_v2 1.0
 x294_v2_t3 teammax_t3 1.0
 x294_v2_t3 teammin_t3 -1.0
 x294_v2_t3 slots_t3 -1.0
 x294_v2_t3 window_x294 1.0
 x295_v2_t3 obj 0.5905341270091606
 x295_v2_t3 one_v2 1.0
 x295_v2_t3 teammax_t3 1.0
 x295_v2_t3 teammin_t3 -1.0
 x295_v2_t3 slots_t3 -1.0
 x295_v2_t3 window_x295 1.0
 x296_v2_t3 obj 0.5905341270091606
 x296_v2_t3 one_v2 1.0
 x296_v2_t3 teammax_t3 1.0
 x296_v2_t3 teammin_t3 -1.0
 x296_v2_t3 slots_t3 -1.0
 x296_v2_t3 window_x296 1.0
 x297_v2_t3 obj 0.5905341270091606
 x297_v2_t3 one_v2 1.0
 x297_v2_t3 teammax_t3 1.0
 x297_v2_t3 teammin_t3 -1.0
 x297_v2_t3 slots_t3 -1.0
 x297_v2_t3 window_x297 1.0
 x298_v2_t3 obj 0.5905341270091606
 x298_v2_t3 one_v2 1.0
 x298_v2_t3 teammax_t3 1.0
 x298_v2_t3 teammin_t3 -1.0
 x298_v2_t3 slots_t3 -1.0
 x298_v2_t3 window_x298 1.0
 x299_v2_t3 obj 0.5905341270091606
 x299_v2_t3 one_v2 1.0
 x299_v2_t3 teammax_t3 1.0
 x299_v2_t3 teammin_t3 -1.0
 x299_v2_t3 slots_t3 -1.0
 x299_v2_t3 window_x299 1.0
 x300_v2_t3 obj 0.5905341270091606
 x300_v2_t3 one_v2 1.0
 x300_v2_t3 teammax_t3 1.0
 x300_v2_t3 teammin_t3 -1.0
 x300_v2_t3 slots_t3 -1.0
 x300_v2_t3 window_x300 1.0
 x301_v2_t3 obj 0.5905341270091606
 x301_v2_t3 one_v2 1.0
 x301_v2_t3 teammax_t3 1.0
 x301_v2_t3 teammin_t3 -1.0
 x301_v2_t3 slots_t3 -1.0
 x301_v2_t3 window_x301 1.0
 x302_v3_t3 obj 1.2342863175462175
 x302_v3_t3 one_v3 1.0
 x302_v3_t3 teammax_t3 1.0
 x302_v3_t3 teammin_t3 -1.0
 x302_v3_t3 slots_t3 -1.0
 x302_v3_t3 window_x302 1.0
 x303_v3_t3 obj 1.6379134552282615
 x303_v3_t3 one_v3 1.0
 x303_v3_t3 teammax_t3 1.0
 x303_v3_t3 teammin_t3 -1.0
 x303_v3_t3 slots_t3 -1.0
 x303_v3_t3 window_x303 1.0
 x304_v3_t3 obj 1.2308281623233823
 x304_v3_t3 one_v3 1.0
 x304_v3_t3 teammax_t3 1.0
 x304_v3_t3 teammin_t3 -1.0
 x304_v3_t3 slots_t3 -1.0
 x304_v3_t3 window_x304 1.0
 x305_v3_t3 obj 1.550692206478447
 x305_v3_t3 one_v3 1.0
 x305_v3_t3 teammax_t3 1.0
 x305_v3_t3 teammin_t3 -1.0
 x305_v3_t3 slots_t3 -1.0
 x305_v3_t3 window_x305 1.0
 x306_v3_t3 obj 1.5548114666558623
 x306_v3_t3 one_v3 1.0
 x306_v3_t3 teammax_t3 1.0
 x306_v3_t3 teammin_t3 -1.0
 x306_v3_t3 slots_t3 -1.0
 x306_v3_t3 window_x306 1.0
 x307_v3_t3 obj 1.5488057781577464
 x307_v3_t3 one_v3 1.0
 x307_v3_t3 teammax_t3 1.0
 x307_v3_t3 teammin_t3 -1.0
 x307_v3_t3 slots_t3 -1.0
 x307_v3_t3 window_x307 1.0
 x308_v3_t3 obj 1.5249889622647887
 x308_v3_t3 one_v3 1.0
 x308_v3_t3 teammax_t3 1.0
 x308_v3_t3 teammin_t3 -1.0
 x308_v3_t3 slots_t3 -1.0
 x308_v3_t3 window_x308 1.0
 x309_v3_t3 obj 1.206337013667425
 x309_v3_t3 one_v3 1.0
 x309_v3_t3 teammax_t3 1.0
 x309_v3_t3 teammin_t3 -1.0
 x309_v3_t3 slots_t3 -1.0
 x309_v3_t3 window_x309 1.0
 x310_v3_t3 obj 1.563993199379349
 x310_v3_t3 one_v3 1.0
 x310_v3_t3 teammax_t3 1.0
 x310_v3_t3 teammin_t3 -1.0
 x310_v3_t3 slots_t3 -1.0
 x310_v3_t3 window_x310 1.0
 x311_v3_t3 obj 1.5772969513068276
 x311_v3_t3 one_v3 1.0
 x311_v3_t3 teammax_t3 1.0
 x311_v3_t3 teammin_t3 -1.0
 x311_v3_t3 slots_t3 -1.0
 x311_v3_t3 window_x311 1.0
 x312_v3_t3 obj 1.5792762512760166
 x312_v3_t3 one_v3 1.0
 x312_v3_t3 teammax_t3 1.0
 x312_v3_t3 teammin_t3 -1.0
 x312_v3_t3 slots_t3 -1.0
 x312_v3_t3 window_x312 1.0
 x313_v3_t3 obj 0.7396714647677585
 x313_v3_t3 one_v3 1.0
 x313_v3_t3 teammax_t3 1.0
 x313_v3_t3 teammin_t3 -1.0
 x313_v3_t3 slots_t3 -1.0
 x313_v3_t3 window_x313 1.0
 x314_v3_t3 obj 1.5315078778004574
 x314_v3_t3 one_v3 1.0
 x314_v3_t3 teammax_t3 1.0
 x314_v3_t3 teammin_t3 -1.0
 x314_v3_t3 slots_t3 -1.0
 x314_v3_t3 window_x314 1.0
 x315_v4_t3 obj 0.5969997736514178
 x315_v4_t3 one_v4 1.0
 x315_v4_t3 teammax_t3 1.0
 x315_v4_t3 teammin_t3 -1.0
 x315_v4_t3 slots_t3 -1.0
 x315_v4_t3 window_x315 1.0
 x316_v4_t3 obj 0.5969997736514178
 x316_v4_t3 one_v4 1.0
 x316_v4_t3 teammax_t3 1.0
 x316_v4_t3 teammin_t3 -1.0
 x316_v4_t3 slots_t3 -1.0
 x316_v4_t3 window_x316 1.0
 x317_v4_t3 obj 0.5969997736514178
 x317_v4_t3 one_v4 1.0
 x317_v4_t3 teammax_t3 1.0
 x317_v4_t3 teammin_t3 -1.0
 x317_v4_t3 slots_t3 -1.0
 x317_v4_t3 window_x317 1.0
 x318_v4_t3 obj 0.5969997736514178
 x318_v4_t3 one_v4 1.0
 x318_v4_t3 teammax_t3 1.0
 x318_v4_t3 teammin_t3 -1.0
 x318_v4_t3 slots_t3 -1.0
 x318_v4_t3 window_x318 1.0
 x319_v4_t3 obj 0.5969997736514178
 x319_v4_t3 one_v4 1.0
 x319_v4_t3 teammax_t3 1.0
 x319_v4_t3 teammin_t3 -1.0
 x319_v4_t3 slots_t3 -1.0
 x319_v4_t3 window_x319 1.0
 x320_v4_t3 obj 0.5969997736514178
 x320_v4_t3 one_v4 1.0
 x320_v4_t3 teammax_t3 1.0
 x320_v4_t3 teammin_t3 -1.0
 x320_v4_t3 slots_t3 -1.0
 x320_v4_t3 window_x320 1.0
 x321_v4_t3 obj 0.5969997736514178
 x321_v4_t3 one_v4 1.0
 x321_v4_t3 teammax_t3 1.0
 x321_v4_t3 teammin_t3 -1.0
 x321_v4_t3 slots_t3 -1.0
 x321_v4_t3 window_x321 1.0
 x322_v4_t3 obj 0.6490275132872283
 x322_v4_t3 one_v4 1.0
 x322_v4_t3 teammax_t3 1.0
 x322_v4_t3 teammin_t3 -1.0
 x322_v4_t3 slots_t3 -1.0
 x322_v4_t3 window_x322 1.0
 x323_v4_t3 obj 0.5969997736514178
 x323_v4_t3 one_v4 1.0
 x323_v4_t3 teammax_t3 1.0
 x323_v4_t3 teammin_t3 -1.0
 x323_v4_t3 slots_t3 -1.0
 x323_v4_t3 window_x323 1.0
 x324_v5_t3 obj 0.38702707034253264
 x324_v5_t3 one_v5 1.0
 x324_v5_t3 teammax_t3 1.0
 x324_v5_t3 teammin_t3 -1.0
 x324_v5_t3 slots_t3 -1.0
 x324_v5_t3 window_x324 1.0
 x325_v5_t3 obj 0.38702707034253264
 x325_v5_t3 one_v5 1.0
 x325_v5_t3 teammax_t3 1.0
 x325_v5_t3 teammin_t3 -1.0
 x325_v5_t3 slots_t3 -1.0
 x325_v5_t3 window_x325 1.0
 x326_v5_t3 obj 0.38702707034253264
 x326_v5_t3 one_v5 1.0
 x326_v5_t3 teammax_t3 1.0
 x326_v5_t3 teammin_t3 -1.0
 x326_v5_t3 slots_t3 -1.0
 x326_v5_t3 window_x326 1.0
 x327_v5_t3 obj 0.38702707034253264
 x327_v5_t3 one_v5 1.0
 x327_v5_t3 teammax_t3 1.0
 x327_v5_t3 teammin_t3 -1.0
 x327_v5_t3 slots_t3 -1.0
 x327_v5_t3 window_x327 1.0
 x328_v5_t3 obj 0.38702707034253264
 x328_v5_t3 one_v5 1.0
 x328_v5_t3 teammax_t3 1.0
 x328_v5_t3 teammin_t3 -1.0
 x328_v5_t3 slots_t3 -1.0
 x328_v5_t3 window_x328 1.0
 x329_v5_t3 obj 0.38702707034253264
 x329_v5_t3 one_v5 1.0
 x329_v5_t3 teammax_t3 1.0
 x329_v5_t3 teammin_t3 -1.0
 x329_v5_t3 slots_t3 -1.0
 x329_v5_t3 window_x329 1.0
 x330_v5_t3 obj 0.38702707034253264
 x330_v5_t3 one_v5 1.0
 x330_v5_t3 teammax_t3 1.0
 x330_v5_t3 teammin_t3 -1.0
 x330_v5_t3 slots_t3 -1.0
 x330_v5_t3 window_x330 1.0
 x331_v5_t3 obj 0.38702707034253264
 x331_v5_t3 one_v5 1.0
 x331_v5_t3 teammax_t3 1.0
 x331_v5_t3 teammin_t3 -1.0
 x331_v5_t3 slots_t3 -1.0
 x331_v5_t3 window_x331 1.0
 x332_v5_t3 obj 0.38702707034253264
 x332_v5_t3 one_v5 1.0
 x332_v5_t3 teammax_t3 1.0
 x332_v5_t3 teammin_t3 -1.0
 x332_v5_t3 slots_t3 -1.0
 x332_v5_t3 window_x332 1.0
 x333_v5_t3 obj 0.38702707034253264
 x333_v5_t3 one_v5 1.0
 x333_v5_t3 teammax_t3 1.0
 x333_v5_t3 teammin_t3 -1.0
 x333_v5_t3 slots_t3 -1.0
 x333_v5_t3 window_x333 1.0
 x334_v5_t3 obj 0.38702707034253264
 x334_v5_t3 one_v5 1.0
 x334_v5_t3 teammax_t3 1.0
 x334_v5_t3 teammin_t3 -1.0
 x334_v5_t3 slots_t3 -1.0
 x334_v5_t3 window_x334 1.0
 x335_v6_t3 obj 0.560921355368689
 x335_v6_t3 one_v6 1.0
 x335_v6_t3 teammax_t3 1.0
 x335_v6_t3 teammin_t3 -1.0
 x335_v6_t3 slots_t3 -1.0
 x335_v6_t3 window_x335 1.0
 x336_v6_t3 obj 0.560921355368689
 x336_v6_t3 one_v6 1.0
 x336_v6_t3 teammax_t3 1.0
 x336_v6_t3 teammin_t3 -1.0
 x336_v6_t3 slots_t3 -1.0
 x336_v6_t3 window_x336 1.0
 x337_v6_t3 obj 0.560921355368689
 x337_v6_t3 one_v6 1.0
 x337_v6_t3 teammax_t3 1.0
 x337_v6_t3 teammin_t3 -1.0
 x337_v6_t3 slots_t3 -1.0
 x337_v6_t3 window_x337 1.0
 x338_v6_t3 obj 0.560921355368689
 x338_v6_t3 one_v6 1.0
 x338_v6_t3 teammax_t3 1.0
 x338_v6_t3 teammin_t3 -1.0
 x338_v6_t3 slots_t3 -1.0
 x338_v6_t3 window_x338 1.0
 x339_v6_t3 obj 0.560921355368689
 x339_v6_t3 one_v6 1.0
 x339_v6_t3 teammax_t3 1.0
 x339_v6_t3 teammin_t3 -1.0
 x339_v6_t3 slots_t3 -1.0
 x339_v6_t3 window_x339 1.0
 x340_v6_t3 obj 0.560921355368689
 x340_v6_t3 one_v6 1.0
 x340_v6_t3 teammax_t3 1.0
 x340_v6_t3 teammin_t3 -1.0
 x340_v6_t3 slots_t3 -1.0
 x340_v6_t3 window_x340 1.0
 x341_v6_t3 obj 0.560921355368689
 x341_v6_t3 one_v6 1.0
 x341_v6_t3 teammax_t3 1.0
 x341_v6_t3 teammin_t3 -1.0
 x341_v6_t3 slots_t3 -1.0
 x341_v6_t3 window_x341 1.0
 x342_v6_t3 obj 0.560921355368689
 x342_v6_t3 one_v6 1.0
 x342_v6_t3 teammax_t3 1.0
 x342_v6_t3 teammin_t3 -1.0
 x342_v6_t3 slots_t3 -1.0
 x342_v6_t3 window_x342 1.0
 x343_v7_t3 obj 0.7041168695734011
 x343_v7_t3 one_v7 1.0
 x343_v7_t3 teammax_t3 1.0
 x343_v7_t3 teammin_t3 -1.0
 x343_v7_t3 slots_t3 -1.0
 x343_v7_t3 window_x343 1.0
 x344_v7_t3 obj 0.6220403315229324
 x344_v7_t3 one_v7 1.0
 x344_v7_t3 teammax_t3 1.0
 x344_v7_t3 teammin_t3 -1.0
 x344_v7_t3 slots_t3 -1.0
 x344_v7_t3 window_x344 1.0
 x345_v7_t3 obj 0.678117472136137
 x345_v7_t3 one_v7 1.0
 x345_v7_t3 teammax_t3 1.0
 x345_v7_t3 teammin_t3 -1.0
 x345_v7_t3 slots_t3 -1.0
 x345_v7_t3 window_x345 1.0
 x346_v7_t3 obj 0.6839495071155826
 x346_v7_t3 one_v7 1.0
 x346_v7_t3 teammax_t3 1.0
 x346_v7_t3 teammin_t3 -1.0
 x346_v7_t3 slots_t3 -1.0
 x346_v7_t3 window_x346 1.0
 x347_v7_t3 obj 0.6554033623708737
 x347_v7_t3 one_v7 1.0
 x347_v7_t3 teammax_t3 1.0
 x347_v7_t3 teammin_t3 -1.0
 x347_v7_t3 slots_t3 -1.0
 x347_v7_t3 window_x347 1.0
 x348_v7_t3 obj 0.6550391715844424
 x348_v7_t3 one_v7 1.0
 x348_v7_t3 teammax_t3 1.0
 x348_v7_t3 teammin_t3 -1.0
 x348_v7_t3 slots_t3 -1.0
 x348_v7_t3 window_x348 1.0
 x349_v7_t3 obj 0.7054041782124776
 x349_v7_t3 one_v7 1.0
 x349_v7_t3 teammax_t3 1.0
 x349_v7_t3 teammin_t3 -1.0
 x349_v7_t3 slots_t3 -1.0
 x349_v7_t3 window_x349 1.0
 x350_v7_t3 obj 0.7041457059887232
 x350_v7_t3 one_v7 1.0
 x350_v7_t3 teammax_t3 1.0
 x350_v7_t3 teammin_t3 -1.0
 x350_v7_t3 slots_t3 -1.0
 x350_v7_t3 window_x350 1.0
 x351_v7_t3 obj 0.7046310766152456
 x351_v7_t3 one_v7 1.0
 x351_v7_t3 teammax_t3 1.0
 x351_v7_t3 teammin_t3 -1.0
 x351_v7_t3 slots_t3 -1.0
 x351_v7_t3 window_x351 1.0
 x352_v7_t3 obj 0.7040938134691058
 x352_v7_t3 one_v7 1.0
 x352_v7_t3 teammax_t3 1.0
 x352_v7_t3 teammin_t3 -1.0
 x352_v7_t3 slots_t3 -1.0
 x352_v7_t3 window_x352 1.0
 x353_v7_t3 obj 0.703392730558588
 x353_v7_t3 one_v7 1.0
 x353_v7_t3 teammax_t3 1.0
 x353_v7_t3 teammin_t3 -1.0
 x353_v7_t3 slots_t3 -1.0
 x353_v7_t3 window_x353 1.0
 x354_v7_t3 obj 0.7032310358854065
 x354_v7_t3 one_v7 1.0
 x354_v7_t3 teammax_t3 1.0
 x354_v7_t3 teammin_t3 -1.0
 x354_v7_t3 slots_t3 -1.0
 x354_v7_t3 window_x354 1.0
 x355_v0_t0 obj 0.7177033283296622
 x355_v0_t0 one_v0 1.0
 x355_v0_t0 teammax_t0 1.0
 x355_v0_t0 teammin_t0 -1.0
 x355_v0_t0 slots_t0 -1.0
 x355_v0_t0 window_x355 1.0
 x356_v0_t0 obj 0.7190668677995067
 x356_v0_t0 one_v0 1.0
 x356_v0_t0 teammax_t0 1.0
 x356_v0_t0 teammin_t0 -1.0
 x356_v0_t0 slots_t0 -1.0
 x356_v0_t0 window_x356 1.0
 x357_v0_t0 obj 0.7327305587337056
 x357_v0_t0 one_v0 1.0
 x357_v0_t0 teammax_t0 1.0
 x357_v0_t0 teammin_t0 -1.0
 x357_v0_t0 slots_t0 -1.0
 x357_v0_t0 window_x357 1.0
 x358_v0_t0 obj 0.73409409820355
 x358_v0_t0 one_v0 1.0
 x358_v0_t0 teammax_t0 1.0
 x358_v0_t0 teammin_t0 -1.0
 x358_v0_t0 slots_t0 -1.0
 x358_v0_t0 window_x358 1.0
 x359_v0_t0 obj 0.7177033283296622
 x359_v0_t0 one_v0 1.0
 x359_v0_t0 teammax_t0 1.0
 x359_v0_t0 teammin_t0 -1.0
 x359_v0_t0 slots_t0 -1.0
 x359_v0_t0 window_x359 1.0
 x360_v1_t0 obj 0.6218881389705754
 x360_v1_t0 one_v1 1.0
 x360_v1_t0 teammax_t0 1.0
 x360_v1_t0 teammin_t0 -1.0
 x360_v1_t0 slots_t0 -1.0
 x360_v1_t0 window_x360 1.0
 x361_v1_t0 obj 0.6218881389705754
 x361_v1_t0 one_v1 1.0
 x361_v1_t0 teammax_t0 1.0
 x361_v1_t0 teammin_t0 -1.0
 x361_v1_t0 slots_t0 -1.0
 x361_v1_t0 window_x361 1.0
 x362_v1_t0 obj 0.6218881389705754
 x362_v1_t0 one_v1 1.0
 x362_v1_t0 teammax_t0 1.0
 x362_v1_t0 teammin_t0 -1.0
 x362_v1_t0 slots_t0 -1.0
 x362_v1_t0 window_x362 1.0
 x363_v1_t0 obj 0.6218881389705754
 x363_v1_t0 one_v1 1.0
 x363_v1_t0 teammax_t0 1.0
 x363_v1_t0 teammin_t0 -1.0
 x363_v1_t0 slots_t0 -1.0
 x363_v1_t0 window_x363 1.0
 x364_v1_t0 obj 0.6218881389705754
 x364_v1_t0 one_v1 1.0
 x364_v1_t0 teammax_t0 1.0
 x364_v1_t0 teammin_t0 -1.0
 x364_v1_t0 slots_t0 -1.0
 x364_v1_t0 window_x364 1.0
 x365_v2_t0 obj 0.8252569637555447
 x365_v2_t0 one_v2 1.0
 x365_v2_t0 teammax_t0 1.0
 x365_v2_t0 teammin_t0 -1.0
 x365_v2_t0 slots_t0 -1.0
 x365_v2_t0 window_x365 1.0
 x366_v2_t0 obj 0.8271240163723114
 x366_v2_t0 one_v2 1.0
 x366_v2_t0 teammax_t0 1.0
 x366_v2_t0 teammin_t0 -1.0
 x366_v2_t0 slots_t0 -1.0
 x366_v2_t0 window_x366 1.0
 x367_v2_t0 obj 0.8252569637555447
 x367_v2_t0 one_v2 1.0
 x367_v2_t0 teammax_t0 1.0
 x367_v2_t0 teammin_t0 -1.0
 x367_v2_t0 slots_t0 -1.0
 x367_v2_t0 window_x367 1.0
 x368_v2_t0 obj 0.8252569637555447
 x368_v2_t0 one_v2 1.0
 x368_v2_t0 teammax_t0 1.0
 x368_v2_t0 teammin_t0 -1.0
 x368_v2_t0 slots_t0 -1.0
 x368_v2_t0 window_x368 1.0
 x369_v2_t0 obj 0.8271240163723114
 x369_v2_t0 one_v2 1.0
 x369_v2_t0 teammax_t0 1.0
 x369_v2_t0 teammin_t0 -1.0
 x369_v2_t0 slots_t0 -1.0
 x369_v2_t0 window_x369 1.0
 x370_v3_t0 obj 0.7309712020186965
 x370_v3_t0 one_v3 1.0
 x370_v3_t0 teammax_t0 1.0
 x370_v3_t0 teammin_t0 -1.0
 x370_v3_t0 slots_t0 -1.0
 x370_v3_t0 window_x370 1.0
 x371_v3_t0 obj 0.7309712020186965
 x371_v3_t0 one_v3 1.0
 x371_v3_t0 teammax_t0 1.0
 x371_v3_t0 teammin_t0 -1.0
 x371_v3_t0 slots_t0 -1.0
 x371_v3_t0 window_x371 1.0
 x372_v3_t0 obj 0.7309712020186965
 x372_v3_t0 one_v3 1.0
 x372_v3_t0 teammax_t0 1.0
 x372_v3_t0 teammin_t0 -1.0
 x372_v3_t0 slots_t0 -1.0
 x372_v3_t0 window_x372 1.0
 x373_v3_t0 obj 0.7309712020186965
 x373_v3_t0 one_v3 1.0
 x373_v3_t0 teammax_t0 1.0
 x373_v3_t0 teammin_t0 -1.0
 x373_v3_t0 slots_t0 -1.0
 x373_v3_t0 window_x373 1.0
 x374_v3_t0 obj 0.7309712020186965
 x374_v3_t0 one_v3 1.0
 x374_v3_t0 teammax_t0 1.0
 x374_v3_t0 teammin_t0 -1.0
 x374_v3_t0 slots_t0 -1.0
 x374_v3_t0 window_x374 1.0
 x375_v4_t0 obj 0.8354806525302084
 x375_v4_t0 one_v4 1.0
 x375_v4_t0 teammax_t0 1.0
 x375_v4_t0 teammin_t0 -1.0
 x375_v4_t0 slots_t0 -1.0
 x375_v4_t0 window_x375 1.0
 x376_v4_t0 obj 0.8354806525302084
 x376_v4_t0 one_v4 1.0
 x376_v4_t0 teammax_t0 1.0
 x376_v4_t0 teammin_t0 -1.0
 x376_v4_t0 slots_t0 -1.0
 x376_v4_t0 window_x376 1.0
 x377_v4_t0 obj 0.8383828539814089
 x377_v4_t0 one_v4 1.0
 x377_v4_t0 teammax_t0 1.0
 x377_v4_t0 teammin_t0 -1.0
 x377_v4_t0 slots_t0 -1.0
 x377_v4_t0 window_x377 1.0
 x378_v4_t0 obj 0.8383828539814089
 x378_v4_t0 one_v4 1.0
 x378_v4_t0 teammax_t0 1.0
 x378_v4_t0 teammin_t0 -1.0
 x378_v4_t0 slots_t0 -1.0
 x378_v4_t0 window_x378 1.0
 x379_v4_t0 obj 0.8687928478415889
 x379_v4_t0 one_v4 1.0
 x379_v4_t0 teammax_t0 1.0
 x379_v4_t0 teammin_t0 -1.0
 x379_v4_t0 slots_t0 -1.0
 x379_v4_t0 window_x379 1.0
 x380_v5_t0 obj 0.6328744344508161
 x380_v5_t0 one_v5 1.0
 x380_v5_t0 teammax_t0 1.0
 x380_v5_t0 teammin_t0 -1.0
 x380_v5_t0 slots_t0 -1.0
 x380_v5_t0 window_x380 1.0
 x381_v5_t0 obj 0.6353591104681278
 x381_v5_t0 one_v5 1.0
 x381_v5_t0 teammax_t0 1.0
 x381_v5_t0 teammin_t0 -1.0
 x381_v5_t0 slots_t0 -1.0
 x381_v5_t0 window_x381 1.0
 x382_v5_t0 obj 0.6479958985229475
 x382_v5_t0 one_v5 1.0
 x382_v5_t0 teammax_t0 1.0
 x382_v5_t0 teammin_t0 -1.0
 x382_v5_t0 slots_t0 -1.0
 x382_v5_t0 window_x382 1.0
 x383_v5_t0 obj 0.6328744344508161
 x383_v5_t0 one_v5 1.0
 x383_v5_t0 teammax_t0 1.0
 x383_v5_t0 teammin_t0 -1.0
 x383_v5_t0 slots_t0 -1.0
 x383_v5_t0 window_x383 1.0
 x384_v5_t0 obj 0.6504805745402591
 x384_v5_t0 one_v5 1.0
 x384_v5_t0 teammax_t0 1.0
 x384_v5_t0 teammin_t0 -1.0
 x384_v5_t0 slots_t0 -1.0
 x384_v5_t0 window_x384 1.0
 x385_v6_t0 obj 0.8090467352020658
 x385_v6_t0 one_v6 1.0
 x385_v6_t0 teammax_t0 1.0
 x385_v6_t0 teammin_t0 -1.0
 x385_v6_t0 slots_t0 -1.0
 x385_v6_t0 window_x385 1.0
 x386_v6_t0 obj 0.8090467352020658
 x386_v6_t0 one_v6 1.0
 x386_v6_t0 teammax_t0 1.0
 x386_v6_t0 teammin_t0 -1.0
 x386_v6_t0 slots_t0 -1.0
 x386_v6_t0 window_x386 1.0
 x387_v6_t0 obj 0.8090467352020658
 x387_v6_t0 one_v6 1.0
 x387_v6_t0 teammax_t0 1.0
 x387_v6_t0 teammin_t0 -1.0
 x387_v6_t0 slots_t0 -1.0
 x387_v6_t0 window_x387 1.0
 x388_v6_t0 obj 0.8090467352020658
 x388_v6_t0 one_v6 1.0
 x388_v6_t0 teammax_t0 1.0
 x388_v6_t0 teammin_t0 -1.0
 x388_v6_t0 slots_t0 -1.0
 x388_v6_t0 window_x388 1.0
 x389_v6_t0 obj 0.8090467352020658
 x389_v6_t0 one_v6 1.0
 x389_v6_t0 teammax_t0 1.0
 x389_v6_t0 teammin_t0 -1.0
 x389_v6_t0 slots_t0 -1.0
 x389_v6_t0 window_x389 1.0
 x390_v7_t0 obj 0.46156323987831605
 x390_v7_t0 one_v7 1.0
 x390_v7_t0 teammax_t0 1.0
 x390_v7_t0 teammin_t0 -1.0
 x390_v7_t0 slots_t0 -1.0
 x390_v7_t0 window_x390 1.0
 x391_v7_t0 obj 0.46156323987831605
 x391_v7_t0 one_v7 1.0
 x391_v7_t0 teammax_t0 1.0
 x391_v7_t0 teammin_t0 -1.0
 x391_v7_t0 slots_t0 -1.0
 x391_v7_t0 window_x391 1.0
 x392_v7_t0 obj 0.46156323987831605
 x392_v7_t0 one_v7 1.0
 x392_v7_t0 teammax_t0 1.0
 x392_v7_t0 teammin_t0 -1.0
 x392_v7_t0 slots_t0 -1.0
 x392_v7_t0 window_x392 1.0
 x393_v7_t0 obj 0.46156323987831605
 x393_v7_t0 one_v7 1.0
 x393_v7_t0 teammax_t0 1.0
 x393_v7_t0 teammin_t0 -1.0
 x393_v7_t0 slots_t0 -1.0
 x393_v7_t0 window_x393 1.0
 x394_v7_t0 obj 0.46156323987831605
 x394_v7_t0 one_v7 1.0
 x394_v7_t0 teammax_t0 1.0
 x394_v7_t0 teammin_t0 -1.0
 x394_v7_t0 slots_t0 -1.0
 x394_v7_t0 window_x394 1.0
 x395_v0_t1 obj 0.7970967270974414
 x395_v0_t1 one_v0 1.0
 x395_v0_t1 teammax_t1 1.0
 x395_v0_t1 teammin_t1 -1.0
 x395_v0_t1 slots_t1 -1.0
 x395_v0_t1 window_x395 1.0
 x396_v0_t1 obj 0.7976163172672667
 x396_v0_t1 one_v0 1.0
 x396_v0_t1 teammax_t1 1.0
 x396_v0_t1 teammin_t1 -1.0
 x396_v0_t1 slots_t1 -1.0
 x396_v0_t1 window_x396 1.0
 x397_v0_t1 obj 0.7984602665672859
 x397_v0_t1 one_v0 1.0
 x397_v0_t1 teammax_t1 1.0
 x397_v0_t1 teammin_t1 -1.0
 x397_v0_t1 slots_t1 -1.0
 x397_v0_t1 window_x397 1.0
 x398_v0_t1 obj 0.798979856737111
 x398_v0_t1 one_v0 1.0
 x398_v0_t1 teammax_t1 1.0
 x398_v0_t1 teammin_t1 -1.0
 x398_v0_t1 slots_t1 -1.0
 x398_v0_t1 window_x398 1.0
 x399_v0_t1 obj 0.8015922631156829
 x399_v0_t1 one_v0 1.0
 x399_v0_t1 teammax_t1 1.0
 x399_v0_t1 teammin_t1 -1.0
 x399_v0_t1 slots_t1 -1.0
 x399_v0_t1 window_x399 1.0
 x400_v1_t1 obj 0.8444606530180292
 x400_v1_t1 one_v1 1.0
 x400_v1_t1 teammax_t1 1.0
 x400_v1_t1 teammin_t1 -1.0
 x400_v1_t1 slots_t1 -1.0
 x400_v1_t1 window_x400 1.0
 x401_v1_t1 obj 0.8444606530180292
 x401_v1_t1 one_v1 1.0
 x401_v1_t1 teammax_t1 1.0
 x401_v1_t1 teammin_t1 -1.0
 x401_v1_t1 slots_t1 -1.0
 x401_v1_t1 window_x401 1.0
 x402_v1_t1 obj 0.7321095020092074
 x402_v1_t1 one_v1 1.0
 x402_v1_t1 teammax_t1 1.0
 x402_v1_t1 teammin_t1 -1.0
 x402_v1_t1 slots_t1 -1.0
 x402_v1_t1 window_x402 1.0
 x403_v1_t1 obj 0.7321095020092074
 x403_v1_t1 one_v1 1.0
 x403_v1_t1 teammax_t1 1.0
 x403_v1_t1 teammin_t1 -1.0
 x403_v1_t1 slots_t1 -1.0
 x403_v1_t1 window_x403 1.0
 x404_v1_t1 obj 0.8444606530180292
 x404_v1_t1 one_v1 1.0
 x404_v1_t1 teammax_t1 1.0
 x404_v1_t1 teammin_t1 -1.0
 x404_v1_t1 slots_t1 -1.0
 x404_v1_t1 window_x404 1.0
 x405_v2_t1 obj 0.7891400148708929
 x405_v2_t1 one_v2 1.0
 x405_v2_t1 teammax_t1 1.0
 x405_v2_t1 teammin_t1 -1.0
 x405_v2_t1 slots_t1 -1.0
 x405_v2_t1 window_x405 1.0
 x406_v2_t1 obj 0.7891400148708929
 x406_v2_t1 one_v2 1.0
 x406_v2_t1 teammax_t1 1.0
 x406_v2_t1 teammin_t1 -1.0
 x406_v2_t1 slots_t1 -1.0
 x406_v2_t1 window_x406 1.0
 x407_v2_t1 obj 0.7891400148708929
 x407_v2_t1 one_v2 1.0
 x407_v2_t1 teammax_t1 1.0
 x407_v2_t1 teammin_t1 -1.0
 x407_v2_t1 slots_t1 -1.0
 x407_v2_t1 window_x407 1.0
 x408_v2_t1 obj 0.7891400148708929
 x408_v2_t1 one_v2 1.0
 x408_v2_t1 teammax_t1 1.0
 x408_v2_t1 teammin_t1 -1.0
 x408_v2_t1 slots_t1 -1.0
 x408_v2_t1 window_x408 1.0
 x409_v2_t1 obj 0.7891400148708929
 x409_v2_t1 one_v2 1.0
 x409_v2_t1 teammax_t1 1.0
 x409_v2_t1 teammin_t1 -1.0
 x409_v2_t1 slots_t1 -1.0
 x409_v2_t1 window_x409 1.0
 x410_v3_t1 obj 0.8496095777891417
 x410_v3_t1 one_v3 1.0
 x410_v3_t1 teammax_t1 1.0
 x410_v3_t1 teammin_t1 -1.0
 x410_v3_t1 slots_t1 -1.0
 x410_v3_t1 window_x410 1.0
 x411_v3_t1 obj 0.8496095777891417
 x411_v3_t1 one_v3 1.0
 x411_v3_t1 teammax_t1 1.0
 x411_v3_t1 teammin_t1 -1.0
 x411_v3_t1 slots_t1 -1.0
 x411_v3_t1 window_x411 1.0
 x412_v3_t1 obj 0.8496095777891417
 x412_v3_t1 one_v3 1.0
 x412_v3_t1 teammax_t1 1.0
 x412_v3_t1 teammin_t1 -1.0
 x412_v3_t1 slots_t1 -1.0
 x412_v3_t1 window_x412 1.0
 x413_v3_t1 obj 0.8496095777891417
 x413_v3_t1 one_v3 1.0
 x413_v3_t1 teammax_t1 1.0
 x413_v3_t1 teammin_t1 -1.0
 x413_v3_t1 slots_t1 -1.0
 x413_v3_t1 window_x413 1.0
 x414_v3_t1 obj 0.8496095777891417
 x414_v3_t1 one_v3 1.0
 x414_v3_t1 teammax_t1 1.0
 x414_v3_t1 teammin_t1 -1.0
 x414_v3_t1 slots_t1 -1.0
 x414_v3_t1 window_x414 1.0
 x415_v4_t1 obj 0.722635520193043
 x415_v4_t1 one_v4 1.0
 x415_v4_t1 teammax_t1 1.0
 x415_v4_t1 teammin_t1 -1.0
 x415_v4_t1 slots_t1 -1.0
 x415_v4_t1 window_x415 1.0
 x416_v4_t1 obj 0.722635520193043
 x416_v4_t1 one_v4 1.0
 x416_v4_t1 teammax_t1 1.0
 x416_v4_t1 teammin_t1 -1.0
 x416_v4_t1 slots_t1 -1.0
 x416_v4_t1 window_x416 1.0
 x417_v4_t1 obj 0.722635520193043
 x417_v4_t1 one_v4 1.0
 x417_v4_t1 teammax_t1 1.0
 x417_v4_t1 teammin_t1 -1.0
 x417_v4_t1 slots_t1 -1.0
 x417_v4_t1 window_x417 1.0
 x418_v4_t1 obj 0.722635520193043
 x418_v4_t1 one_v4 1.0
 x418_v4_t1 teammax_t1 1.0
 x418_v4_t1 teammin_t1 -1.0
 x418_v4_t1 slots_t1 -1.0
 x418_v4_t1 window_x418 1.0
 x419_v4_t1 obj 0.722635520193043
 x419_v4_t1 one_v4 1.0
 x419_v4_t1 teammax_t1 1.0
 x419_v4_t1 teammin_t1 -1.0
 x419_v4_t1 slots_t1 -1.0
 x419_v4_t1 window_x419 1.0
 x420_v5_t1 obj 0.712953853703777
 x420_v5_t1 one_v5 1.0
 x420_v5_t1 teammax_t1 1.0
 x420_v5_t1 teammin_t1 -1.0
 x420_v5_t1 slots_t1 -1.0
 x420_v5_t1 window_x420 1.0
 x421_v5_t1 obj 0.7134756058858273
 x421_v5_t1 one_v5 1.0
 x421_v5_t1 teammax_t1 1.0
 x421_v5_t1 teammin_t1 -1.0
 x421_v5_t1 slots_t1 -1.0
 x421_v5_t1 window_x421 1.0
 x422_v5_t1 obj 0.7154385297210887
 x422_v5_t1 one_v5 1.0
 x422_v5_t1 teammax_t1 1.0
 x422_v5_t1 teammin_t1 -1.0
 x422_v5_t1 slots_t1 -1.0
 x422_v5_t1 window_x422 1.0
 x423_v5_t1 obj 0.715960281903139
 x423_v5_t1 one_v5 1.0
 x423_v5_t1 teammax_t1 1.0
 x423_v5_t1 teammin_t1 -1.0
 x423_v5_t1 slots_t1 -1.0
 x423_v5_t1 window_x423 1.0
 x424_v5_t1 obj 0.7215065358015421
 x424_v5_t1 one_v5 1.0
 x424_v5_t1 teammax_t1 1.0
 x424_v5_t1 teammin_t1 -1.0
 x424_v5_t1 slots_t1 -1.0
 x424_v5_t1 window_x424 1.0
 x425_v6_t1 obj 0.6237624650829064
 x425_v6_t1 one_v6 1.0
 x425_v6_t1 teammax_t1 1.0
 x425_v6_t1 teammin_t1 -1.0
 x425_v6_t1 slots_t1 -1.0
 x425_v6_t1 window_x425 1.0
 x426_v6_t1 obj 0.6237624650829064
 x426_v6_t1 one_v6 1.0
 x426_v6_t1 teammax_t1 1.0
 x426_v6_t1 teammin_t1 -1.0
 x426_v6_t1 slots_t1 -1.0
 x426_v6_t1 window_x426 1.0
 x427_v6_t1 obj 0.6237624650829064
 x427_v6_t1 one_v6 1.0
 x427_v6_t1 teammax_t1 1.0
 x427_v6_t1 teammin_t1 -1.0
 x427_v6_t1 slots_t1 -1.0
 x427_v6_t1 window_x427 1.0
 x428_v6_t1 obj 0.6237624650829064
 x428_v6_t1 one_v6 1.0
 x428_v6_t1 teammax_t1 1.0
 x428_v6_t1 teammin_t1 -1.0
 x428_v6_t1 slots_t1 -1.0
 x428_v6_t1 window_x428 1.0
 x429_v6_t1 obj 0.6237624650829064
 x429_v6_t1 one_v6 1.0
 x429_v6_t1 teammax_t1 1.0
 x429_v6_t1 teammin_t1 -1.0
 x429_v6_t1 slots_t1 -1.0
 x429_v6_t1 window_x429 1.0
 x430_v7_t1 obj 0.5743249148423465
 x430_v7_t1 one_v7 1.0
 x430_v7_t1 teammax_t1 1.0
 x430_v7_t1 teammin_t1 -1.0
 x430_v7_t1 slots_t1 -1.0
 x430_v7_t1 window_x430 1.0
 x431_v7_t1 obj 0.5743249148423465
 x431_v7_t1 one_v7 1.0
 x431_v7_t1 teammax_t1 1.0
 x431_v7_t1 teammin_t1 -1.0
 x431_v7_t1 slots_t1 -1.0
 x431_v7_t1 window_x431 1.0
 x432_v7_t1 obj 0.5533450144363405
 x432_v7_t1 one_v7 1.0
 x432_v7_t1 teammax_t1 1.0
 x432_v7_t1 teammin_t1 -1.0
 x432_v7_t1 slots_t1 -1.0
 x432_v7_t1 window_x432 1.0
 x433_v7_t1 obj 0.5533450144363405
 x433_v7_t1 one_v7 1.0
 x433_v7_t1 teammax_t1 1.0
 x433_v7_t1 teammin_t1 -1.0
 x433_v7_t1 slots_t1 -1.0
 x433_v7_t1 window_x433 1.0
 x434_v7_t1 obj 0.6530806937008763
 x434_v7_t1 one_v7 1.0
 x434_v7_t1 teammax_t1 1.0
 x434_v7_t1 teammin_t1 -1.0
 x434_v7_t1 slots_t1 -1.0
 x434_v7_t1 window_x434 1.0
 x435_v0_t2 obj 0.6840995562893156
 x435_v0_t2 one_v0 1.0
 x435_v0_t2 teammax_t2 1.0
 x435_v0_t2 teammin_t2 -1.0
 x435_v0_t2 slots_t2 -1.0
 x435_v0_t2 window_x435 1.0
 x436_v0_t2 obj 0.669517220513665
 x436_v0_t2 one_v0 1.0
 x436_v0_t2 teammax_t2 1.0
 x436_v0_t2 teammin_t2 -1.0
 x436_v0_t2 slots_t2 -1.0
 x436_v0_t2 window_x436 1.0
 x437_v0_t2 obj 0.7010504620449617
 x437_v0_t2 one_v0 1.0
 x437_v0_t2 teammax_t2 1.0
 x437_v0_t2 teammin_t2 -1.0
 x437_v0_t2 slots_t2 -1.0
 x437_v0_t2 window_x437 1.0
 x438_v0_t2 obj 0.669517220513665
 x438_v0_t2 one_v0 1.0
 x438_v0_t2 teammax_t2 1.0
 x438_v0_t2 teammin_t2 -1.0
 x438_v0_t2 slots_t2 -1.0
 x438_v0_t2 window_x438 1.0
 x439_v0_t2 obj 0.6840995562893156
 x439_v0_t2 one_v0 1.0
 x439_v0_t2 teammax_t2 1.0
 x439_v0_t2 teammin_t2 -1.0
 x439_v0_t2 slots_t2 -1.0
 x439_v0_t2 window_x439 1.0
 x440_v1_t2 obj 0.8958163881786098
 x440_v1_t2 one_v1 1.0
 x440_v1_t2 teammax_t2 1.0
 x440_v1_t2 teammin_t2 -1.0
 x440_v1_t2 slots_t2 -1.0
 x440_v1_t2 window_x440 1.0
 x441_v1_t2 obj 0.8958163881786098
 x441_v1_t2 one_v1 1.0
 x441_v1_t2 teammax_t2 1.0
 x441_v1_t2 teammin_t2 -1.0
 x441_v1_t2 slots_t2 -1.0
 x441_v1_t2 window_x441 1.0
 x442_v1_t2 obj 0.8958163881786098
 x442_v1_t2 one_v1 1.0
 x442_v1_t2 teammax_t2 1.0
 x442_v1_t2 teammin_t2 -1.0
 x442_v1_t2 slots_t2 -1.0
 x442_v1_t2 window_x442 1.0
 x443_v1_t2 obj 0.8958163881786098
 x443_v1_t2 one_v1 1.0
 x443_v1_t2 teammax_t2 1.0
 x443_v1_t2 teammin_t2 -1.0
 x443_v1_t2 slots_t2 -1.0
 x443_v1_t2 window_x443 1.0
 x444_v1_t2 obj 0.8958163881786098
 x444_v1_t2 one_v1 1.0
 x444_v1_t2 teammax_t2 1.0
 x444_v1_t2 teammin_t2 -1.0
 x444_v1_t2 slots_t2 -1.0
 x444_v1_t2 window_x444 1.0
 x445_v2_t2 obj 0.7562454303392534
 x445_v2_t2 one_v2 1.0
 x445_v2_t2 teammax_t2 1.0
 x445_v2_t2 teammin_t2 -1.0
 x445_v2_t2 slots_t2 -1.0
 x445_v2_t2 window_x445 1.0
 x446_v2_t2 obj 0.7562454303392534
 x446_v2_t2 one_v2 1.0
 x446_v2_t2 teammax_t2 1.0
 x446_v2_t2 teammin_t2 -1.0
 x446_v2_t2 slots_t2 -1.0
 x446_v2_t2 window_x446 1.0
 x447_v2_t2 obj 0.7562454303392534
 x447_v2_t2 one_v2 1.0
 x447_v2_t2 teammax_t2 1.0
 x447_v2_t2 teammin_t2 -1.0
 x447_v2_t2 slots_t2 -1.0
 x447_v2_t2 window_x447 1.0
 x448_v2_t2 obj 0.7562454303392534
 x448_v2_t2 one_v2 1.0
 x448_v2_t2 teammax_t2 1.0
 x448_v2_t2 teammin_t2 -1.0
 x448_v2_t2 slots_t2 -1.0
 x448_v2_t2 window_x448 1.0
 x449_v2_t2 obj 0.7562454303392534
 x449_v2_t2 one_v2 1.0
 x449_v2_t2 teammax_t2 1.0
 x449_v2_t2 teammin_t2 -1.0
 x449_v2_t2 slots_t2 -1.0
 x449_v2_t2 window_x449 1.0
 x450_v3_t2 obj 1.3151817040741318
 x450_v3_t2 one_v3 1.0
 x450_v3_t2 teammax_t2 1.0
 x450_v3_t2 teammin_t2 -1.0
 x450_v3_t2 slots_t2 -1.0
 x450_v3_t2 window_x450 1.0
 x451_v3_t2 obj 1.3151817040741318
 x451_v3_t2 one_v3 1.0
 x451_v3_t2 teammax_t2 1.0
 x451_v3_t2 teammin_t2 -1.0
 x451_v3_t2 slots_t2 -1.0
 x451_v3_t2 window_x451 1.0
 x452_v3_t2 obj 1.3676500881096758
 x452_v3_t2 one_v3 1.0
 x452_v3_t2 teammax_t2 1.0
 x452_v3_t2 teammin_t2 -1.0
 x452_v3_t2 slots_t2 -1.0
 x452_v3_t2 window_x452 1.0
 x453_v3_t2 obj 1.3916002376156995
 x453_v3_t2 one_v3 1.0
 x453_v3_t2 teammax_t2 1.0
 x453_v3_t2 teammin_t2 -1.0
 x453_v3_t2 slots_t2 -1.0
 x453_v3_t2 window_x453 1.0
 x454_v3_t2 obj 1.3676500881096758
 x454_v3_t2 one_v3 1.0
 x454_v3_t2 teammax_t2 1.0
 x454_v3_t2 teammin_t2 -1.0
 x454_v3_t2 slots_t2 -1.0
 x454_v3_t2 window_x454 1.0
 x455_v4_t2 obj 0.7648823591471565
 x455_v4_t2 one_v4 1.0
 x455_v4_t2 teammax_t2 1.0
 x455_v4_t2 teammin_t2 -1.0
 x455_v4_t2 slots_t2 -1.0
 x455_v4_t2 window_x455 1.0
 x456_v4_t2 obj 0.7648823591471565
 x456_v4_t2 one_v4 1.0
 x456_v4_t2 teammax_t2 1.0
 x456_v4_t2 teammin_t2 -1.0
 x456_v4_t2 slots_t2 -1.0
 x456_v4_t2 window_x456 1.0
 x457_v4_t2 obj 0.7648823591471565
 x457_v4_t2 one_v4 1.0
 x457_v4_t2 teammax_t2 1.0
 x457_v4_t2 teammin_t2 -1.0
 x457_v4_t2 slots_t2 -1.0
 x457_v4_t2 window_x457 1.0
 x458_v4_t2 obj 0.7648823591471565
 x458_v4_t2 one_v4 1.0
 x458_v4_t2 teammax_t2 1.0
 x458_v4_t2 teammin_t2 -1.0
 x458_v4_t2 slots_t2 -1.0
 x458_v4_t2 window_x458 1.0
 x459_v4_t2 obj 0.7648823591471565
 x459_v4_t2 one_v4 1.0
 x459_v4_t2 teammax_t2 1.0
 x459_v4_t2 teammin_t2 -1.0
 x459_v4_t2 slots_t2 -1.0
 x459_v4_t2 window_x459 1.0
 x460_v5_t2 obj 0.5543345388822742
 x460_v5_t2 one_v5 1.0
 x460_v5_t2 teammax_t2 1.0
 x460_v5_t2 teammin_t2 -1.0
 x460_v5_t2 slots_t2 -1.0
 x460_v5_t2 window_x460 1.0
 x461_v5_t2 obj 0.5543345388822742
 x461_v5_t2 one_v5 1.0
 x461_v5_t2 teammax_t2 1.0
 x461_v5_t2 teammin_t2 -1.0
 x461_v5_t2 slots_t2 -1.0
 x461_v5_t2 window_x461 1.0
 x462_v5_t2 obj 0.5543345388822742
 x462_v5_t2 one_v5 1.0
 x462_v5_t2 teammax_t2 1.0
 x462_v5_t2 teammin_t2 -1.0
 x462_v5_t2 slots_t2 -1.0
 x462_v5_t2 window_x462 1.0
 x463_v5_t2 obj 0.5543345388822742
 x463_v5_t2 one_v5 1.0
 x463_v5_t2 teammax_t2 1.0
 x463_v5_t2 teammin_t2 -1.0
 x463_v5_t2 slots_t2 -1.0
 x463_v5_t2 window_x463 1.0
 x464_v5_t2 obj 0.5543345388822742
 x464_v5_t2 one_v5 1.0
 x464_v5_t2 teammax_t2 1.0
 x464_v5_t2 teammin_t2 -1.0
 x464_v5_t2 slots_t2 -1.0
 x464_v5_t2 window_x464 1.0
 x465_v6_t2 obj 0.7203914900018215
 x465_v6_t2 one_v6 1.0
 x465_v6_t2 teammax_t2 1.0
 x465_v6_t2 teammin_t2 -1.0
 x465_v6_t2 slots_t2 -1.0
 x465_v6_t2 window_x465 1.0
 x466_v6_t2 obj 0.7203914900018215
 x466_v6_t2 one_v6 1.0
 x466_v6_t2 teammax_t2 1.0
 x466_v6_t2 teammin_t2 -1.0
 x466_v6_t2 slots_t2 -1.0
 x466_v6_t2 window_x466 1.0
 x467_v6_t2 obj 0.7203914900018215
 x467_v6_t2 one_v6 1.0
 x467_v6_t2 teammax_t2 1.0
 x467_v6_t2 teammin_t2 -1.0
 x467_v6_t2 slots_t2 -1.0
 x467_v6_t2 window_x467 1.0
 x468_v6_t2 obj 0.7203914900018215
 x468_v6_t2 one_v6 1.0
 x468_v6_t2 teammax_t2 1.0
 x468_v6_t2 teammin_t2 -1.0
 x468_v6_t2 slots_t2 -1.0
 x468_v6_t2 window_x468 1.0
 x469_v6_t2 obj 0.7203914900018215
 x469_v6_t2 one_v6 1.0
 x469_v6_t2 teammax_t2 1.0
 x469_v6_t2 teammin_t2 -1.0
 x469_v6_t2 slots_t2 -1.0
 x469_v6_t2 window_x469 1.0
 x470_v7_t2 obj 0.7186767176893581
 x470_v7_t2 one_v7 1.0
 x470_v7_t2 teammax_t2 1.0
 x470_v7_t2 teammin_t2 -1.0
 x470_v7_t2 slots_t2 -1.0
 x470_v7_t2 window_x470 1.0
 x471_v7_t2 obj 0.7186767176893581
 x471_v7_t2 one_v7 1.0
 x471_v7_t2 teammax_t2 1.0
 x471_v7_t2 teammin_t2 -1.0
 x471_v7_t2 slots_t2 -1.0
 x471_v7_t2 window_x471 1.0
 x472_v7_t2 obj 0.7186767176893581
 x472_v7_t2 one_v7 1.0
 x472_v7_t2 teammax_t2 1.0
 x472_v7_t2 teammin_t2 -1.0
 x472_v7_t2 slots_t2 -1.0
 x472_v7_t2 window_x472 1.0
 x473_v7_t2 obj 0.7186767176893581
 x473_v7_t2 one_v7 1.0
 x473_v7_t2 teammax_t2 1.0
 x473_v7_t2 teammin_t2 -1.0
 x473_v7_t2 slots_t2 -1.0
 x473_v7_t2 window_x473 1.0
 x474_v7_t2 obj 0.7186767176893581
 x474_v7_t2 one_v7 1.0
 x474_v7_t2 teammax_t2 1.0
 x474_v7_t2 teammin_t2 -1.0
 x474_v7_t2 slots_t2 -1.0
 x474_v7_t2 window_x474 1.0
 x475_v0_t3 obj 0.5005372011540025
 x475_v0_t3 one_v0 1.0
 x475_v0_t3 teammax_t3 1.0
 x475_v0_t3 teammin_t3 -1.0
 x475_v0_t3 slots_t3 -1.0
 x475_v0_t3 window_x475 1.0
 x476_v0_t3 obj 0.5005372011540025
 x476_v0_t3 one_v0 1.0
 x476_v0_t3 teammax_t3 1.0
 x476_v0_t3 teammin_t3 -1.0
 x476_v0_t3 slots_t3 -1.0
 x476_v0_t3 window_x476 1.0
 x477_v0_t3 obj 0.5005372011540025
 x477_v0_t3 one_v0 1.0
 x477_v0_t3 teammax_t3 1.0
 x477_v0_t3 teammin_t3 -1.0
 x477_v0_t3 slots_t3 -1.0
 x477_v0_t3 window_x477 1.0
 x478_v0_t3 obj 0.71732288168163
 x478_v0_t3 one_v0 1.0
 x478_v0_t3 teammax_t3 1.0
 x478_v0_t3 teammin_t3 -1.0
 x478_v0_t3 slots_t3 -1.0
 x478_v0_t3 window_x478 1.0
 x479_v0_t3 obj 0.71732288168163
 x479_v0_t3 one_v0 1.0
 x479_v0_t3 teammax_t3 1.0
 x479_v0_t3 teammin_t3 -1.0
 x479_v0_t3 slots_t3 -1.0
 x479_v0_t3 window_x479 1.0
 x480_v1_t3 obj 0.78689274273293
 x480_v1_t3 one_v1 1.0
 x480_v1_t3 teammax_t3 1.0
 x480_v1_t3 teammin_t3 -1.0
 x480_v1_t3 slots_t3 -1.0
 x480_v1_t3 window_x480 1.0
 x481_v1_t3 obj 0.78689274273293
 x481_v1_t3 one_v1 1.0
 x481_v1_t3 teammax_t3 1.0
 x481_v1_t3 teammin_t3 -1.0
 x481_v1_t3 slots_t3 -1.0
 x481_v1_t3 window_x481 1.0
 x482_v1_t3 obj 0.831162645686781
 x482_v1_t3 one_v1 1.0
 x482_v1_t3 teammax_t3 1.0
 x482_v1_t3 teammin_t3 -1.0
 x482_v1_t3 slots_t3 -1.0
 x482_v1_t3 window_x482 1.0
 x483_v1_t3 obj 0.831162645686781
 x483_v1_t3 one_v1 1.0
 x483_v1_t3 teammax_t3 1.0
 x483_v1_t3 teammin_t3 -1.0
 x483_v1_t3 slots_t3 -1.0
 x483_v1_t3 window_x483 1.0
 x484_v1_t3 obj 0.8616117414798895
 x484_v1_t3 one_v1 1.0
 x484_v1_t3 teammax_t3 1.0
 x484_v1_t3 teammin_t3 -1.0
 x484_v1_t3 slots_t3 -1.0
 x484_v1_t3 window_x484 1.0
 x485_v2_t3 obj 0.5905341270091606
 x485_v2_t3 one_v2 1.0
 x485_v2_t3 teammax_t3 1.0
 x485_v2_t3 teammin_t3 -1.0
 x485_v2_t3 slots_t3 -1.0
 x485_v2_t3 window_x485 1.0
 x486_v2_t3 obj 0.5905341270091606
 x486_v2_t3 one_v2 1.0
 x486_v2_t3 teammax_t3 1.0
 x486_v2_t3 teammin_t3 -1.0
 x486_v2_t3 slots_t3 -1.0
 x486_v2_t3 window_x486 1.0
 x487_v2_t3 obj 0.5905341270091606
 x487_v2_t3 one_v2 1.0
 x487_v2_t3 teammax_t3 1.0
 x487_v2_t3 teammin_t3 -1.0
 x487_v2_t3 slots_t3 -1.0
 x487_v2_t3 window_x487 1.0
 x488_v2_t3 obj 0.5905341270091606
 x488_v2_t3 one_v2 1.0
 x488_v2_t3 teammax_t3 1.0
 x488_v2_t3 teammin_t3 -1.0
 x488_v2_t3 slots_t3 -1.0
 x488_v2_t3 window_x488 1.0
 x489_v2_t3 obj 0.5905341270091606
 x489_v2_t3 one_v2 1.0
 x489_v2_t3 teammax_t3 1.0
 x489_v2_t3 teammin_t3 -1.0
 x489_v2_t3 slots_t3 -1.0
 x489_v2_t3 window_x489 1.0
 x490_v3_t3 obj 1.1732329553273746
 x490_v3_t3 one_v3 1.0
 x490_v3_t3 teammax_t3 1.0
 x490_v3_t3 teammin_t3 -1.0
 x490_v3_t3 slots_t3 -1.0
 x490_v3_t3 window_x490 1.0
 x491_v3_t3 obj 1.1732329553273746
 x491_v3_t3 one_v3 1.0
 x491_v3_t3 teammax_t3 1.0
 x491_v3_t3 teammin_t3 -1.0
 x491_v3_t3 slots_t3 -1.0
 x491_v3_t3 window_x491 1.0
 x492_v3_t3 obj 1.2192016132000976
 x492_v3_t3 one_v3 1.0
 x492_v3_t3 teammax_t3 1.0
 x492_v3_t3 teammin_t3 -1.0
 x492_v3_t3 slots_t3 -1.0
 x492_v3_t3 window_x492 1.0
 x493_v3_t3 obj 0.7849182564756655
 x493_v3_t3 one_v3 1.0
 x493_v3_t3 teammax_t3 1.0
 x493_v3_t3 teammin_t3 -1.0
 x493_v3_t3 slots_t3 -1.0
 x493_v3_t3 window_x493 1.0
 x494_v3_t3 obj 1.1850825107954694
 x494_v3_t3 one_v3 1.0
 x494_v3_t3 teammax_t3 1.0
 x494_v3_t3 teammin_t3 -1.0
 x494_v3_t3 slots_t3 -1.0
 x494_v3_t3 window_x494 1.0
 x495_v4_t3 obj 0.5969997736514178
 x495_v4_t3 one_v4 1.0
 x495_v4_t3 teammax_t3 1.0
 x495_v4_t3 teammin_t3 -1.0
 x495_v4_t3 slots_t3 -1.0
 x495_v4_t3 window_x495 1.0
 x496_v4_t3 obj 0.5969997736514178
 x496_v4_t3 one_v4 1.0
 x496_v4_t3 teammax_t3 1.0
 x496_v4_t3 teammin_t3 -1.0
 x496_v4_t3 slots_t3 -1.0
 x496_v4_t3 window_x496 1.0
 x497_v4_t3 obj 0.5969997736514178
 x497_v4_t3 one_v4 1.0
 x497_v4_t3 teammax_t3 1.0
 x497_v4_t3 teammin_t3 -1.0
 x497_v4_t3 slots_t3 -1.0
 x497_v4_t3 window_x497 1.0
 x498_v4_t3 obj 0.5969997736514178
 x498_v4_t3 one_v4 1.0
 x498_v4_t3 teammax_t3 1.0
 x498_v4_t3 teammin_t3 -1.0
 x498_v4_t3 slots_t3 -1.0
 x498_v4_t3 window_x498 1.0
 x499_v4_t3 obj 0.5969997736514178
 x499_v4_t3 one_v4 1.0
 x499_v4_t3 teammax_t3 1.0
 x499_v4_t3 teammin_t3 -1.0
 x499_v4_t3 slots_t3 -1.0
 x499_v4_t3 window_x499 1.0
 x500_v5_t3 obj 0.38702707034253264
 x500_v5_t3 one_v5 1.0
 x500_v5_t3 teammax_t3 1.0
 x500_v5_t3 teammin_t3 -1.0
 x500_v5_t3 slots_t3 -1.0
 x500_v5_t3 window_x500 1.0
 x501_v5_t3 obj 0.38702707034253264
 x501_v5_t3 one_v5 1.0
 x501_v5_t3 teammax_t3 1.0
 x501_v5_t3 teammin_t3 -1.0
 x501_v5_t3 slots_t3 -1.0
 x501_v5_t3 window_x501 1.0
 x502_v5_t3 obj 0.38702707034253264
 x502_v5_t3 one_v5 1.0
 x502_v5_t3 teammax_t3 1.0
 x502_v5_t3 teammin_t3 -1.0
 x502_v5_t3 slots_t3 -1.0
 x502_v5_t3 window_x502 1.0
 x503_v5_t3 obj 0.38702707034253264
 x503_v5_t3 one_v5 1.0
 x503_v5_t3 teammax_t3 1.0
 x503_v5_t3 teammin_t3 -1.0
 x503_v5_t3 slots_t3 -1.0
 x503_v5_t3 window_x503 1.0
 x504_v5_t3 obj 0.38702707034253264
 x504_v5_t3 one_v5 1.0
 x504_v5_t3 teammax_t3 1.0
 x504_v5_t3 teammin_t3 -1.0
 x504_v5_t3 slots_t3 -1.0
 x504_v5_t3 window_x504 1.0
 x505_v6_t3 obj 0.560921355368689
 x505_v6_t3 one_v6 1.0
 x505_v6_t3 teammax_t3 1.0
 x505_v6_t3 teammin_t3 -1.0
 x505_v6_t3 slots_t3 -1.0
 x505_v6_t3 window_x505 1.0
 x506_v6_t3 obj 0.560921355368689
 x506_v6_t3 one_v6 1.0
 x506_v6_t3 teammax_t3 1.0
 x506_v6_t3 teammin_t3 -1.0
 x506_v6_t3 slots_t3 -1.0
 x506_v6_t3 window_x506 1.0
 x507_v6_t3 obj 0.560921355368689
 x507_v6_t3 one_v6 1.0
 x507_v6_t3 teammax_t3 1.0
 x507_v6_t3 teammin_t3 -1.0
 x507_v6_t3 slots_t3 -1.0
 x507_v6_t3 window_x507 1.0
 x508_v6_t3 obj 0.560921355368689
 x508_v6_t3 one_v6 1.0
 x508_v6_t3 teammax_t3 1.0
 x508_v6_t3 teammin_t3 -1.0
 x508_v6_t3 slots_t3 -1.0
 x508_v6_t3 window_x508 1.0
 x509_v6_t3 obj 0.560921355368689
 x509_v6_t3 one_v6 1.0
 x509_v6_t3 teammax_t3 1.0
 x509_v6_t3 teammin_t3 -1.0
 x509_v6_t3 slots_t3 -1.0
 x509_v6_t3 window_x509 1.0
 x510_v7_t3 obj 0.6499968918510487
 x510_v7_t3 one_v7 1.0
 x510_v7_t3 teammax_t3 1.0
 x510_v7_t3 teammin_t3 -1.0
 x510_v7_t3 slots_t3 -1.0
 x510_v7_t3 window_x510 1.0
 x511_v7_t3 obj 0.6499968918510487
 x511_v7_t3 one_v7 1.0
 x511_v7_t3 teammax_t3 1.0
 x511_v7_t3 teammin_t3 -1.0
 x511_v7_t3 slots_t3 -1.0
 x511_v7_t3 window_x511 1.0
 x512_v7_t3 obj 0.6499968918510487
 x512_v7_t3 one_v7 1.0
 x512_v7_t3 teammax_t3 1.0
 x512_v7_t3 teammin_t3 -1.0
 x512_v7_t3 slots_t3 -1.0
 x512_v7_t3 window_x512 1.0
 x513_v7_t3 obj 0.6940011713084945
 x513_v7_t3 one_v7 1.0
 x513_v7_t3 teammax_t3 1.0
 x513_v7_t3 teammin_t3 -1.0
 x513_v7_t3 slots_t3 -1.0
 x513_v7_t3 window_x513 1.0
 x514_v7_t3 obj 0.6940011713084945
 x514_v7_t3 one_v7 1.0
 x514_v7_t3 teammax_t3 1.0
 x514_v7_t3 teammin_t3 -1.0
 x514_v7_t3 slots_t3 -1.0
 x514_v7_t3 window_x514 1.0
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
