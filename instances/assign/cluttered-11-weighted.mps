NAME cluttered-11-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.0611554978312894
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.9365478381875867
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.0748803848624993
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.06239290767403
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.0586429956306662
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 1.076291893461634
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 1.0938015924897369
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.9757835113521318
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v1_t0 obj 0.6762760576046558
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.6174846665141708
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.6947138659091894
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.6875914481689318
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.7114203228858388
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.7618145940189676
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v2_t0 obj 0.8452716509553173
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v2_t0 obj 0.8458367026905442
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.8627664465385076
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.8356974806370204
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.8539771903550698
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.8704819839486362
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.855590228432277
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.9713006925871605
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 0.9149489682556521
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 0.8855595305716629
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v3_t0 obj 0.8849300702166827
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.8245604534021207
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.88332699346869
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.999157845677554
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.8984865484427138
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.827662904807755
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 0.8359848635285648
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v3_t0 obj 0.9437376675167906
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v3_t0 obj 0.9155084826043188
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x33_v3_t0 obj 0.8992924974399391
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x34_v4_t0 obj 0.8494718058304693
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x35_v4_t0 obj 0.8587767741204793
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v4_t0 obj 0.8428207122178072
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v4_t0 obj 0.8473977945324704
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x38_v4_t0 obj 0.8489942888493269
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x39_v4_t0 obj 0.849935822994192
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x40_v4_t0 obj 0.8227319842375891
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x41_v4_t0 obj 1.5086769476809638
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x42_v5_t0 obj 0.7661679059765459
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x43_v5_t0 obj 0.7533551727442391
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x44_v5_t0 obj 0.8115286612655824
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x45_v5_t0 obj 0.7872346527351505
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x46_v6_t0 obj 0.6793780436787409
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x47_v6_t0 obj 0.6865529808594402
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x48_v6_t0 obj 0.720684456543291
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x49_v6_t0 obj 0.6960158288678315
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x50_v6_t0 obj 0.7486798453542307
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x51_v6_t0 obj 0.6971793766424802
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x52_v6_t0 obj 0.7427141234484755
 x52_v6_t0 one_v6 1.0
 x52_v6_t0 teammax_t0 1.0
 x52_v6_t0 teammin_t0 -1.0
 x52_v6_t0 slots_t0 -1.0
 x52_v6_t0 window_x52 1.0
 x53_v7_t0 obj 0.8512005668093019
 x53_v7_t0 one_v7 1.0
 x53_v7_t0 teammax_t0 1.0
 x53_v7_t0 teammin_t0 -1.0
 x53_v7_t0 slots_t0 -1.0
 x53_v7_t0 window_x53 1.0
 x54_v7_t0 obj 0.8433369021582148
 x54_v7_t0 one_v7 1.0
 x54_v7_t0 teammax_t0 1.0
 x54_v7_t0 teammin_t0 -1.0
 x54_v7_t0 slots_t0 -1.0
 x54_v7_t0 window_x54 1.0
 x55_v7_t0 obj 1.035877190103241
 x55_v7_t0 one_v7 1.0
 x55_v7_t0 teammax_t0 1.0
 x55_v7_t0 teammin_t0 -1.0
 x55_v7_t0 slots_t0 -1.0
 x55_v7_t0 window_x55 1.0
 x56_v7_t0 obj 1.0117444023092372
 x56_v7_t0 one_v7 1.0
 x56_v7_t0 teammax_t0 1.0
 x56_v7_t0 teammin_t0 -1.0
 x56_v7_t0 slots_t0 -1.0
 x56_v7_t0 window_x56 1.0
 x57_v7_t0 obj 1.0084570892296372
 x57_v7_t0 one_v7 1.0
 x57_v7_t0 teammax_t0 1.0
 x57_v7_t0 teammin_t0 -1.0
 x57_v7_t0 slots_t0 -1.0
 x57_v7_t0 window_x57 1.0
 x58_v7_t0 obj 0.8836931867548272
 x58_v7_t0 one_v7 1.0
 x58_v7_t0 teammax_t0 1.0
 x58_v7_t0 teammin_t0 -1.0
 x58_v7_t0 slots_t0 -1.0
 x58_v7_t0 window_x58 1.0
 x59_v7_t0 obj 0.8429436508712013
 x59_v7_t0 one_v7 1.0
 x59_v7_t0 teammax_t0 1.0
 x59_v7_t0 teammin_t0 -1.0
 x59_v7_t0 slots_t0 -1.0
 x59_v7_t0 window_x59 1.0
 x60_v7_t0 obj 0.8367265537181804
 x60_v7_t0 one_v7 1.0
 x60_v7_t0 teammax_t0 1.0
 x60_v7_t0 teammin_t0 -1.0
 x60_v7_t0 slots_t0 -1.0
 x60_v7_t0 window_x60 1.0
 x61_v7_t0 obj 0.836262332870998
 x61_v7_t0 one_v7 1.0
 x61_v7_t0 teammax_t0 1.0
 x61_v7_t0 teammin_t0 -1.0
 x61_v7_t0 slots_t0 -1.0
 x61_v7_t0 window_x61 1.0
 x62_v7_t0 obj 0.8414873512869051
 x62_v7_t0 one_v7 1.0
 x62_v7_t0 teammax_t0 1.0
 x62_v7_t0 teammin_t0 -1.0
 x62_v7_t0 slots_t0 -1.0
 x62_v7_t0 window_x62 1.0
 x63_v7_t0 obj 0.8565518740068023
 x63_v7_t0 one_v7 1.0
 x63_v7_t0 teammax_t0 1.0
 x63_v7_t0 teammin_t0 -1.0
 x63_v7_t0 slots_t0 -1.0
 x63_v7_t0 window_x63 1.0
 x64_v7_t0 obj 0.918027993443177
 x64_v7_t0 one_v7 1.0
 x64_v7_t0 teammax_t0 1.0
 x64_v7_t0 teammin_t0 -1.0
 x64_v7_t0 slots_t0 -1.0
 x64_v7_t0 window_x64 1.0
 x65_v7_t0 obj 1.1099500883299225
 x65_v7_t0 one_v7 1.0
 x65_v7_t0 teammax_t0 1.0
 x65_v7_t0 teammin_t0 -1.0
 x65_v7_t0 slots_t0 -1.0
 x65_v7_t0 window_x65 1.0
 x66_v8_t0 obj 1.2408512052222207
 x66_v8_t0 one_v8 1.0
 x66_v8_t0 teammax_t0 1.0
 x66_v8_t0 teammin_t0 -1.0
 x66_v8_t0 slots_t0 -1.0
 x66_v8_t0 window_x66 1.0
 x67_v8_t0 obj 1.3680793405347997
 x67_v8_t0 one_v8 1.0
 x67_v8_t0 teammax_t0 1.0
 x67_v8_t0 teammin_t0 -1.0
 x67_v8_t0 slots_t0 -1.0
 x67_v8_t0 window_x67 1.0
 x68_v8_t0 obj 1.0318594196391564
 x68_v8_t0 one_v8 1.0
 x68_v8_t0 teammax_t0 1.0
 x68_v8_t0 teammin_t0 -1.0
 x68_v8_t0 slots_t0 -1.0
 x68_v8_t0 window_x68 1.0
 x69_v8_t0 obj 1.0320158717271941
 x69_v8_t0 one_v8 1.0
 x69_v8_t0 teammax_t0 1.0
 x69_v8_t0 teammin_t0 -1.0
 x69_v8_t0 slots_t0 -1.0
 x69_v8_t0 window_x69 1.0
 x70_v8_t0 obj 1.0291166893374661
 x70_v8_t0 one_v8 1.0
 x70_v8_t0 teammax_t0 1.0
 x70_v8_t0 teammin_t0 -1.0
 x70_v8_t0 slots_t0 -1.0
 x70_v8_t0 window_x70 1.0
 x71_v8_t0 obj 1.0297507676535522
 x71_v8_t0 one_v8 1.0
 x71_v8_t0 teammax_t0 1.0
 x71_v8_t0 teammin_t0 -1.0
 x71_v8_t0 slots_t0 -1.0
 x71_v8_t0 window_x71 1.0
 x72_v8_t0 obj 1.0325358540028844
 x72_v8_t0 one_v8 1.0
 x72_v8_t0 teammax_t0 1.0
 x72_v8_t0 teammin_t0 -1.0
 x72_v8_t0 slots_t0 -1.0
 x72_v8_t0 window_x72 1.0
 x73_v8_t0 obj 1.016309818457612
 x73_v8_t0 one_v8 1.0
 x73_v8_t0 teammax_t0 1.0
 x73_v8_t0 teammin_t0 -1.0
 x73_v8_t0 slots_t0 -1.0
 x73_v8_t0 window_x73 1.0
 x74_v8_t0 obj 1.4507473152800077
 x74_v8_t0 one_v8 1.0
 x74_v8_t0 teammax_t0 1.0
 x74_v8_t0 teammin_t0 -1.0
 x74_v8_t0 slots_t0 -1.0
 x74_v8_t0 window_x74 1.0
 x75_v8_t0 obj 1.433959402236472
 x75_v8_t0 one_v8 1.0
 x75_v8_t0 teammax_t0 1.0
 x75_v8_t0 teammin_t0 -1.0
 x75_v8_t0 slots_t0 -1.0
 x75_v8_t0 window_x75 1.0
 x76_v8_t0 obj 1.4667386647064733
 x76_v8_t0 one_v8 1.0
 x76_v8_t0 teammax_t0 1.0
 x76_v8_t0 teammin_t0 -1.0
 x76_v8_t0 slots_t0 -1.0
 x76_v8_t0 window_x76 1.0
 x77_v8_t0 obj 1.4646458669598728
 x77_v8_t0 one_v8 1.0
 x77_v8_t0 teammax_t0 1.0
 x77_v8_t0 teammin_t0 -1.0
 x77_v8_t0 slots_t0 -1.0
 x77_v8_t0 window_x77 1.0
 x78_v8_t0 obj 1.034981681142529
 x78_v8_t0 one_v8 1.0
 x78_v8_t0 teammax_t0 1.0
 x78_v8_t0 teammin_t0 -1.0
 x78_v8_t0 slots_t0 -1.0
 x78_v8_t0 window_x78 1.0
 x79_v0_t1 obj 0.9539413706223774
 x79_v0_t1 one_v0 1.0
 x79_v0_t1 teammax_t1 1.0
 x79_v0_t1 teammin_t1 -1.0
 x79_v0_t1 slots_t1 -1.0
 x79_v0_t1 window_x79 1.0
 x80_v0_t1 obj 0.8776819416752956
 x80_v0_t1 one_v0 1.0
 x80_v0_t1 teammax_t1 1.0
 x80_v0_t1 teammin_t1 -1.0
 x80_v0_t1 slots_t1 -1.0
 x80_v0_t1 window_x80 1.0
 x81_v0_t1 obj 0.9711843811038755
 x81_v0_t1 one_v0 1.0
 x81_v0_t1 teammax_t1 1.0
 x81_v0_t1 teammin_t1 -1.0
 x81_v0_t1 slots_t1 -1.0
 x81_v0_t1 window_x81 1.0
 x82_v0_t1 obj 0.9588181418949877
 x82_v0_t1 one_v0 1.0
 x82_v0_t1 teammax_t1 1.0
 x82_v0_t1 teammin_t1 -1.0
 x82_v0_t1 slots_t1 -1.0
 x82_v0_t1 window_x82 1.0
 x83_v0_t1 obj 0.9540593279182304
 x83_v0_t1 one_v0 1.0
 x83_v0_t1 teammax_t1 1.0
 x83_v0_t1 teammin_t1 -1.0
 x83_v0_t1 slots_t1 -1.0
 x83_v0_t1 window_x83 1.0
 x84_v0_t1 obj 0.965460716366937
 x84_v0_t1 one_v0 1.0
 x84_v0_t1 teammax_t1 1.0
 x84_v0_t1 teammin_t1 -1.0
 x84_v0_t1 slots_t1 -1.0
 x84_v0_t1 window_x84 1.0
 x85_v0_t1 obj 0.9781511184889923
 x85_v0_t1 one_v0 1.0
 x85_v0_t1 teammax_t1 1.0
 x85_v0_t1 teammin_t1 -1.0
 x85_v0_t1 slots_t1 -1.0
 x85_v0_t1 window_x85 1.0
 x86_v0_t1 obj 0.9999669588287006
 x86_v0_t1 one_v0 1.0
 x86_v0_t1 teammax_t1 1.0
 x86_v0_t1 teammin_t1 -1.0
 x86_v0_t1 slots_t1 -1.0
 x86_v0_t1 window_x86 1.0
 x87_v1_t1 obj 0.7808633373963703
 x87_v1_t1 one_v1 1.0
 x87_v1_t1 teammax_t1 1.0
 x87_v1_t1 teammin_t1 -1.0
 x87_v1_t1 slots_t1 -1.0
 x87_v1_t1 window_x87 1.0
 x88_v1_t1 obj 0.7883320285528861
 x88_v1_t1 one_v1 1.0
 x88_v1_t1 teammax_t1 1.0
 x88_v1_t1 teammin_t1 -1.0
 x88_v1_t1 slots_t1 -1.0
 x88_v1_t1 window_x88 1.0
 x89_v1_t1 obj 0.7996302883734147
 x89_v1_t1 one_v1 1.0
 x89_v1_t1 teammax_t1 1.0
 x89_v1_t1 teammin_t1 -1.0
 x89_v1_t1 slots_t1 -1.0
 x89_v1_t1 window_x89 1.0
 x90_v1_t1 obj 0.7912236135935322
 x90_v1_t1 one_v1 1.0
 x90_v1_t1 teammax_t1 1.0
 x90_v1_t1 teammin_t1 -1.0
 x90_v1_t1 slots_t1 -1.0
 x90_v1_t1 window_x90 1.0
 x91_v1_t1 obj 0.8166250673427067
 x91_v1_t1 one_v1 1.0
 x91_v1_t1 teammax_t1 1.0
 x91_v1_t1 teammin_t1 -1.0
 x91_v1_t1 slots_t1 -1.0
 x91_v1_t1 window_x91 1.0
 x92_v1_t1 obj 0.864220283456137
 x92_v1_t1 one_v1 1.0
 x92_v1_t1 teammax_t1 1.0
 x92_v1_t1 teammin_t1 -1.0
 x92_v1_t1 slots_t1 -1.0
 x92_v1_t1 window_x92 1.0
 x93_v2_t1 obj 0.9668260446664209
 x93_v2_t1 one_v2 1.0
 x93_v2_t1 teammax_t1 1.0
 x93_v2_t1 teammin_t1 -1.0
 x93_v2_t1 slots_t1 -1.0
 x93_v2_t1 window_x93 1.0
 x94_v2_t1 obj 0.8952517579589818
 x94_v2_t1 one_v2 1.0
 x94_v2_t1 teammax_t1 1.0
 x94_v2_t1 teammin_t1 -1.0
 x94_v2_t1 slots_t1 -1.0
 x94_v2_t1 window_x94 1.0
 x95_v2_t1 obj 0.9646490935902775
 x95_v2_t1 one_v2 1.0
 x95_v2_t1 teammax_t1 1.0
 x95_v2_t1 teammin_t1 -1.0
 x95_v2_t1 slots_t1 -1.0
 x95_v2_t1 window_x95 1.0
 x96_v2_t1 obj 0.9709776609947609
 x96_v2_t1 one_v2 1.0
 x96_v2_t1 teammax_t1 1.0
 x96_v2_t1 teammin_t1 -1.0
 x96_v2_t1 slots_t1 -1.0
 x96_v2_t1 window_x96 1.0
 x97_v2_t1 obj 1.0036432680849734
 x97_v2_t1 one_v2 1.0
 x97_v2_t1 teammax_t1 1.0
 x97_v2_t1 teammin_t1 -1.0
 x97_v2_t1 slots_t1 -1.0
 x97_v2_t1 window_x97 1.0
 x98_v2_t1 obj 1.0315008297738293
 x98_v2_t1 one_v2 1.0
 x98_v2_t1 teammax_t1 1.0
 x98_v2_t1 teammin_t1 -1.0
 x98_v2_t1 slots_t1 -1.0
 x98_v2_t1 window_x98 1.0
 x99_v2_t1 obj 1.0006509264360415
 x99_v2_t1 one_v2 1.0
 x99_v2_t1 teammax_t1 1.0
 x99_v2_t1 teammin_t1 -1.0
 x99_v2_t1 slots_t1 -1.0
 x99_v2_t1 window_x99 1.0
 x100_v2_t1 obj 0.9843903567983787
 x100_v2_t1 one_v2 1.0
 x100_v2_t1 teammax_t1 1.0
 x100_v2_t1 teammin_t1 -1.0
 x100_v2_t1 slots_t1 -1.0
 x100_v2_t1 window_x100 1.0
 x101_v3_t1 obj 1.0093476027702926
 x101_v3_t1 one_v3 1.0
 x101_v3_t1 teammax_t1 1.0
 x101_v3_t1 teammin_t1 -1.0
 x101_v3_t1 slots_t1 -1.0
 x101_v3_t1 window_x101 1.0
 x102_v3_t1 obj 0.8762439443043102
 x102_v3_t1 one_v3 1.0
 x102_v3_t1 teammax_t1 1.0
 x102_v3_t1 teammin_t1 -1.0
 x102_v3_t1 slots_t1 -1.0
 x102_v3_t1 window_x102 1.0
 x103_v3_t1 obj 1.0112838262222346
 x103_v3_t1 one_v3 1.0
 x103_v3_t1 teammax_t1 1.0
 x103_v3_t1 teammin_t1 -1.0
 x103_v3_t1 slots_t1 -1.0
 x103_v3_t1 window_x103 1.0
 x104_v3_t1 obj 1.1174882585461337
 x104_v3_t1 one_v3 1.0
 x104_v3_t1 teammax_t1 1.0
 x104_v3_t1 teammin_t1 -1.0
 x104_v3_t1 slots_t1 -1.0
 x104_v3_t1 window_x104 1.0
 x105_v3_t1 obj 1.0539864040764968
 x105_v3_t1 one_v3 1.0
 x105_v3_t1 teammax_t1 1.0
 x105_v3_t1 teammin_t1 -1.0
 x105_v3_t1 slots_t1 -1.0
 x105_v3_t1 window_x105 1.0
 x106_v3_t1 obj 1.0320332034254447
 x106_v3_t1 one_v3 1.0
 x106_v3_t1 teammax_t1 1.0
 x106_v3_t1 teammin_t1 -1.0
 x106_v3_t1 slots_t1 -1.0
 x106_v3_t1 window_x106 1.0
 x107_v3_t1 obj 1.0194946626256092
 x107_v3_t1 one_v3 1.0
 x107_v3_t1 teammax_t1 1.0
 x107_v3_t1 teammin_t1 -1.0
 x107_v3_t1 slots_t1 -1.0
 x107_v3_t1 window_x107 1.0
 x108_v4_t1 obj 1.3955572868400479
 x108_v4_t1 one_v4 1.0
 x108_v4_t1 teammax_t1 1.0
 x108_v4_t1 teammin_t1 -1.0
 x108_v4_t1 slots_t1 -1.0
 x108_v4_t1 window_x108 1.0
 x109_v4_t1 obj 0.9087203022856629
 x109_v4_t1 one_v4 1.0
 x109_v4_t1 teammax_t1 1.0
 x109_v4_t1 teammin_t1 -1.0
 x109_v4_t1 slots_t1 -1.0
 x109_v4_t1 window_x109 1.0
 x110_v4_t1 obj 1.7216453546409385
 x110_v4_t1 one_v4 1.0
 x110_v4_t1 teammax_t1 1.0
 x110_v4_t1 teammin_t1 -1.0
 x110_v4_t1 slots_t1 -1.0
 x110_v4_t1 window_x110 1.0
 x111_v4_t1 obj 1.4027390444262968
 x111_v4_t1 one_v4 1.0
 x111_v4_t1 teammax_t1 1.0
 x111_v4_t1 teammin_t1 -1.0
 x111_v4_t1 slots_t1 -1.0
 x111_v4_t1 window_x111 1.0
 x112_v4_t1 obj 1.4150792684030284
 x112_v4_t1 one_v4 1.0
 x112_v4_t1 teammax_t1 1.0
 x112_v4_t1 teammin_t1 -1.0
 x112_v4_t1 slots_t1 -1.0
 x112_v4_t1 window_x112 1.0
 x113_v4_t1 obj 1.4295328044390643
 x113_v4_t1 one_v4 1.0
 x113_v4_t1 teammax_t1 1.0
 x113_v4_t1 teammin_t1 -1.0
 x113_v4_t1 slots_t1 -1.0
 x113_v4_t1 window_x113 1.0
 x114_v4_t1 obj 1.7214158210299568
 x114_v4_t1 one_v4 1.0
 x114_v4_t1 teammax_t1 1.0
 x114_v4_t1 teammin_t1 -1.0
 x114_v4_t1 slots_t1 -1.0
 x114_v4_t1 window_x114 1.0
 x115_v5_t1 obj 0.8473320365632311
 x115_v5_t1 one_v5 1.0
 x115_v5_t1 teammax_t1 1.0
 x115_v5_t1 teammin_t1 -1.0
 x115_v5_t1 slots_t1 -1.0
 x115_v5_t1 window_x115 1.0
 x116_v5_t1 obj 0.8617254518461303
 x116_v5_t1 one_v5 1.0
 x116_v5_t1 teammax_t1 1.0
 x116_v5_t1 teammin_t1 -1.0
 x116_v5_t1 slots_t1 -1.0
 x116_v5_t1 window_x116 1.0
 x117_v5_t1 obj 0.8547269341436373
 x117_v5_t1 one_v5 1.0
 x117_v5_t1 teammax_t1 1.0
 x117_v5_t1 teammin_t1 -1.0
 x117_v5_t1 slots_t1 -1.0
 x117_v5_t1 window_x117 1.0
 x118_v5_t1 obj 0.9125345767647501
 x118_v5_t1 one_v5 1.0
 x118_v5_t1 teammax_t1 1.0
 x118_v5_t1 teammin_t1 -1.0
 x118_v5_t1 slots_t1 -1.0
 x118_v5_t1 window_x118 1.0
 x119_v5_t1 obj 0.888913147608848
 x119_v5_t1 one_v5 1.0
 x119_v5_t1 teammax_t1 1.0
 x119_v5_t1 teammin_t1 -1.0
 x119_v5_t1 slots_t1 -1.0
 x119_v5_t1 window_x119 1.0
 x120_v6_t1 obj 0.8095948902292146
 x120_v6_t1 one_v6 1.0
 x120_v6_t1 teammax_t1 1.0
 x120_v6_t1 teammin_t1 -1.0
 x120_v6_t1 slots_t1 -1.0
 x120_v6_t1 window_x120 1.0
 x121_v6_t1 obj 0.7756205284220139
 x121_v6_t1 one_v6 1.0
 x121_v6_t1 teammax_t1 1.0
 x121_v6_t1 teammin_t1 -1.0
 x121_v6_t1 slots_t1 -1.0
 x121_v6_t1 window_x121 1.0
 x122_v6_t1 obj 0.8454237436513187
 x122_v6_t1 one_v6 1.0
 x122_v6_t1 teammax_t1 1.0
 x122_v6_t1 teammin_t1 -1.0
 x122_v6_t1 slots_t1 -1.0
 x122_v6_t1 window_x122 1.0
 x123_v6_t1 obj 0.8227235204214582
 x123_v6_t1 one_v6 1.0
 x123_v6_t1 teammax_t1 1.0
 x123_v6_t1 teammin_t1 -1.0
 x123_v6_t1 slots_t1 -1.0
 x123_v6_t1 window_x123 1.0
 x124_v6_t1 obj 0.8129387921083991
 x124_v6_t1 one_v6 1.0
 x124_v6_t1 teammax_t1 1.0
 x124_v6_t1 teammin_t1 -1.0
 x124_v6_t1 slots_t1 -1.0
 x124_v6_t1 window_x124 1.0
 x125_v6_t1 obj 0.8317116185430294
 x125_v6_t1 one_v6 1.0
 x125_v6_t1 teammax_t1 1.0
 x125_v6_t1 teammin_t1 -1.0
 x125_v6_t1 slots_t1 -1.0
 x125_v6_t1 window_x125 1.0
 x126_v6_t1 obj 0.8815045919576365
 x126_v6_t1 one_v6 1.0
 x126_v6_t1 teammax_t1 1.0
 x126_v6_t1 teammin_t1 -1.0
 x126_v6_t1 slots_t1 -1.0
 x126_v6_t1 window_x126 1.0
 x127_v7_t1 obj 0.9068378863843727
 x127_v7_t1 one_v7 1.0
 x127_v7_t1 teammax_t1 1.0
 x127_v7_t1 teammin_t1 -1.0
 x127_v7_t1 slots_t1 -1.0
 x127_v7_t1 window_x127 1.0
 x128_v7_t1 obj 0.9031082893345511
 x128_v7_t1 one_v7 1.0
 x128_v7_t1 teammax_t1 1.0
 x128_v7_t1 teammin_t1 -1.0
 x128_v7_t1 slots_t1 -1.0
 x128_v7_t1 window_x128 1.0
 x129_v7_t1 obj 0.9358198624140797
 x129_v7_t1 one_v7 1.0
 x129_v7_t1 teammax_t1 1.0
 x129_v7_t1 teammin_t1 -1.0
 x129_v7_t1 slots_t1 -1.0
 x129_v7_t1 window_x129 1.0
 x130_v7_t1 obj 0.9163056726678087
 x130_v7_t1 one_v7 1.0
 x130_v7_t1 teammax_t1 1.0
 x130_v7_t1 teammin_t1 -1.0
 x130_v7_t1 slots_t1 -1.0
 x130_v7_t1 window_x130 1.0
 x131_v7_t1 obj 0.9076696901677224
 x131_v7_t1 one_v7 1.0
 x131_v7_t1 teammax_t1 1.0
 x131_v7_t1 teammin_t1 -1.0
 x131_v7_t1 slots_t1 -1.0
 x131_v7_t1 window_x131 1.0
 x132_v7_t1 obj 0.9133813112544961
 x132_v7_t1 one_v7 1.0
 x132_v7_t1 teammax_t1 1.0
 x132_v7_t1 teammin_t1 -1.0
 x132_v7_t1 slots_t1 -1.0
 x132_v7_t1 window_x132 1.0
 x133_v7_t1 obj 0.9233008612035649
 x133_v7_t1 one_v7 1.0
 x133_v7_t1 teammax_t1 1.0
 x133_v7_t1 teammin_t1 -1.0
 x133_v7_t1 slots_t1 -1.0
 x133_v7_t1 window_x133 1.0
 x134_v7_t1 obj 0.9431989929462808
 x134_v7_t1 one_v7 1.0
 x134_v7_t1 teammax_t1 1.0
 x134_v7_t1 teammin_t1 -1.0
 x134_v7_t1 slots_t1 -1.0
 x134_v7_t1 window_x134 1.0
 x135_v7_t1 obj 0.9901869191011838
 x135_v7_t1 one_v7 1.0
 x135_v7_t1 teammax_t1 1.0
 x135_v7_t1 teammin_t1 -1.0
 x135_v7_t1 slots_t1 -1.0
 x135_v7_t1 window_x135 1.0
 x136_v7_t1 obj 0.973474551981123
 x136_v7_t1 one_v7 1.0
 x136_v7_t1 teammax_t1 1.0
 x136_v7_t1 teammin_t1 -1.0
 x136_v7_t1 slots_t1 -1.0
 x136_v7_t1 window_x136 1.0
 x137_v8_t1 obj 0.9235712983312463
 x137_v8_t1 one_v8 1.0
 x137_v8_t1 teammax_t1 1.0
 x137_v8_t1 teammin_t1 -1.0
 x137_v8_t1 slots_t1 -1.0
 x137_v8_t1 window_x137 1.0
 x138_v8_t1 obj 0.982160191408626
 x138_v8_t1 one_v8 1.0
 x138_v8_t1 teammax_t1 1.0
 x138_v8_t1 teammin_t1 -1.0
 x138_v8_t1 slots_t1 -1.0
 x138_v8_t1 window_x138 1.0
 x139_v8_t1 obj 0.9274718916973071
 x139_v8_t1 one_v8 1.0
 x139_v8_t1 teammax_t1 1.0
 x139_v8_t1 teammin_t1 -1.0
 x139_v8_t1 slots_t1 -1.0
 x139_v8_t1 window_x139 1.0
 x140_v8_t1 obj 0.9267518740158835
 x140_v8_t1 one_v8 1.0
 x140_v8_t1 teammax_t1 1.0
 x140_v8_t1 teammin_t1 -1.0
 x140_v8_t1 slots_t1 -1.0
 x140_v8_t1 window_x140 1.0
 x141_v8_t1 obj 0.9233047511772572
 x141_v8_t1 one_v8 1.0
 x141_v8_t1 teammax_t1 1.0
 x141_v8_t1 teammin_t1 -1.0
 x141_v8_t1 slots_t1 -1.0
 x141_v8_t1 window_x141 1.0
 x142_v8_t1 obj 0.9250531609676601
 x142_v8_t1 one_v8 1.0
 x142_v8_t1 teammax_t1 1.0
 x142_v8_t1 teammin_t1 -1.0
 x142_v8_t1 slots_t1 -1.0
 x142_v8_t1 window_x142 1.0
 x143_v8_t1 obj 1.2290657884044456
 x143_v8_t1 one_v8 1.0
 x143_v8_t1 teammax_t1 1.0
 x143_v8_t1 teammin_t1 -1.0
 x143_v8_t1 slots_t1 -1.0
 x143_v8_t1 window_x143 1.0
 x144_v8_t1 obj 0.926165971051481
 x144_v8_t1 one_v8 1.0
 x144_v8_t1 teammax_t1 1.0
 x144_v8_t1 teammin_t1 -1.0
 x144_v8_t1 slots_t1 -1.0
 x144_v8_t1 window_x144 1.0
 x145_v8_t1 obj 0.9258272862628041
 x145_v8_t1 one_v8 1.0
 x145_v8_t1 teammax_t1 1.0
 x145_v8_t1 teammin_t1 -1.0
 x145_v8_t1 slots_t1 -1.0
 x145_v8_t1 window_x145 1.0
 x146_v0_t2 obj 0.8398178102778617
 x146_v0_t2 one_v0 1.0
 x146_v0_t2 teammax_t2 1.0
 x146_v0_t2 teammin_t2 -1.0
 x146_v0_t2 slots_t2 -1.0
 x146_v0_t2 window_x146 1.0
 x147_v0_t2 obj 0.7685290358375674
 x147_v0_t2 one_v0 1.0
 x147_v0_t2 teammax_t2 1.0
 x147_v0_t2 teammin_t2 -1.0
 x147_v0_t2 slots_t2 -1.0
 x147_v0_t2 window_x147 1.0
 x148_v0_t2 obj 0.8571685913721246
 x148_v0_t2 one_v0 1.0
 x148_v0_t2 teammax_t2 1.0
 x148_v0_t2 teammin_t2 -1.0
 x148_v0_t2 slots_t2 -1.0
 x148_v0_t2 window_x148 1.0
 x149_v0_t2 obj 0.8446426185173552
 x149_v0_t2 one_v0 1.0
 x149_v0_t2 teammax_t2 1.0
 x149_v0_t2 teammin_t2 -1.0
 x149_v0_t2 slots_t2 -1.0
 x149_v0_t2 window_x149 1.0
 x150_v0_t2 obj 0.8400485310981674
 x150_v0_t2 one_v0 1.0
 x150_v0_t2 teammax_t2 1.0
 x150_v0_t2 teammin_t2 -1.0
 x150_v0_t2 slots_t2 -1.0
 x150_v0_t2 window_x150 1.0
 x151_v0_t2 obj 0.8507573785604241
 x151_v0_t2 one_v0 1.0
 x151_v0_t2 teammax_t2 1.0
 x151_v0_t2 teammin_t2 -1.0
 x151_v0_t2 slots_t2 -1.0
 x151_v0_t2 window_x151 1.0
 x152_v0_t2 obj 0.8639481041050648
 x152_v0_t2 one_v0 1.0
 x152_v0_t2 teammax_t2 1.0
 x152_v0_t2 teammin_t2 -1.0
 x152_v0_t2 slots_t2 -1.0
 x152_v0_t2 window_x152 1.0
 x153_v0_t2 obj 0.885727887911715
 x153_v0_t2 one_v0 1.0
 x153_v0_t2 teammax_t2 1.0
 x153_v0_t2 teammin_t2 -1.0
 x153_v0_t2 slots_t2 -1.0
 x153_v0_t2 window_x153 1.0
 x154_v1_t2 obj 0.7739174225915211
 x154_v1_t2 one_v1 1.0
 x154_v1_t2 teammax_t2 1.0
 x154_v1_t2 teammin_t2 -1.0
 x154_v1_t2 slots_t2 -1.0
 x154_v1_t2 window_x154 1.0
 x155_v1_t2 obj 0.7748584058959063
 x155_v1_t2 one_v1 1.0
 x155_v1_t2 teammax_t2 1.0
 x155_v1_t2 teammin_t2 -1.0
 x155_v1_t2 slots_t2 -1.0
 x155_v1_t2 window_x155 1.0
 x156_v1_t2 obj 0.7927811892304675
 x156_v1_t2 one_v1 1.0
 x156_v1_t2 teammax_t2 1.0
 x156_v1_t2 teammin_t2 -1.0
 x156_v1_t2 slots_t2 -1.0
 x156_v1_t2 window_x156 1.0
 x157_v1_t2 obj 0.7856120726118465
 x157_v1_t2 one_v1 1.0
 x157_v1_t2 teammax_t2 1.0
 x157_v1_t2 teammin_t2 -1.0
 x157_v1_t2 slots_t2 -1.0
 x157_v1_t2 window_x157 1.0
 x158_v1_t2 obj 0.8101866160771787
 x158_v1_t2 one_v1 1.0
 x158_v1_t2 teammax_t2 1.0
 x158_v1_t2 teammin_t2 -1.0
 x158_v1_t2 slots_t2 -1.0
 x158_v1_t2 window_x158 1.0
 x159_v1_t2 obj 0.8575666562510185
 x159_v1_t2 one_v1 1.0
 x159_v1_t2 teammax_t2 1.0
 x159_v1_t2 teammin_t2 -1.0
 x159_v1_t2 slots_t2 -1.0
 x159_v1_t2 window_x159 1.0
 x160_v2_t2 obj 0.853378140122808
 x160_v2_t2 one_v2 1.0
 x160_v2_t2 teammax_t2 1.0
 x160_v2_t2 teammin_t2 -1.0
 x160_v2_t2 slots_t2 -1.0
 x160_v2_t2 window_x160 1.0
 x161_v2_t2 obj 0.7889920245996321
 x161_v2_t2 one_v2 1.0
 x161_v2_t2 teammax_t2 1.0
 x161_v2_t2 teammin_t2 -1.0
 x161_v2_t2 slots_t2 -1.0
 x161_v2_t2 window_x161 1.0
 x162_v2_t2 obj 0.8506682158473272
 x162_v2_t2 one_v2 1.0
 x162_v2_t2 teammax_t2 1.0
 x162_v2_t2 teammin_t2 -1.0
 x162_v2_t2 slots_t2 -1.0
 x162_v2_t2 window_x162 1.0
 x163_v2_t2 obj 0.857337898113167
 x163_v2_t2 one_v2 1.0
 x163_v2_t2 teammax_t2 1.0
 x163_v2_t2 teammin_t2 -1.0
 x163_v2_t2 slots_t2 -1.0
 x163_v2_t2 window_x163 1.0
 x164_v2_t2 obj 0.8897716299638095
 x164_v2_t2 one_v2 1.0
 x164_v2_t2 teammax_t2 1.0
 x164_v2_t2 teammin_t2 -1.0
 x164_v2_t2 slots_t2 -1.0
 x164_v2_t2 window_x164 1.0
 x165_v2_t2 obj 0.9175341782351011
 x165_v2_t2 one_v2 1.0
 x165_v2_t2 teammax_t2 1.0
 x165_v2_t2 teammin_t2 -1.0
 x165_v2_t2 slots_t2 -1.0
 x165_v2_t2 window_x165 1.0
 x166_v2_t2 obj 0.8872496997210203
 x166_v2_t2 one_v2 1.0
 x166_v2_t2 teammax_t2 1.0
 x166_v2_t2 teammin_t2 -1.0
 x166_v2_t2 slots_t2 -1.0
 x166_v2_t2 window_x166 1.0
 x167_v2_t2 obj 0.8711991055867393
 x167_v2_t2 one_v2 1.0
 x167_v2_t2 teammax_t2 1.0
 x167_v2_t2 teammin_t2 -1.0
 x167_v2_t2 slots_t2 -1.0
 x167_v2_t2 window_x167 1.0
 x168_v3_t2 obj 0.8944548060481918
 x168_v3_t2 one_v3 1.0
 x168_v3_t2 teammax_t2 1.0
 x168_v3_t2 teammin_t2 -1.0
 x168_v3_t2 slots_t2 -1.0
 x168_v3_t2 window_x168 1.0
 x169_v3_t2 obj 0.8251577207265806
 x169_v3_t2 one_v3 1.0
 x169_v3_t2 teammax_t2 1.0
 x169_v3_t2 teammin_t2 -1.0
 x169_v3_t2 slots_t2 -1.0
 x169_v3_t2 window_x169 1.0
 x170_v3_t2 obj 0.8967407378936192
 x170_v3_t2 one_v3 1.0
 x170_v3_t2 teammax_t2 1.0
 x170_v3_t2 teammin_t2 -1.0
 x170_v3_t2 slots_t2 -1.0
 x170_v3_t2 window_x170 1.0
 x171_v3_t2 obj 1.0044557883206573
 x171_v3_t2 one_v3 1.0
 x171_v3_t2 teammax_t2 1.0
 x171_v3_t2 teammin_t2 -1.0
 x171_v3_t2 slots_t2 -1.0
 x171_v3_t2 window_x171 1.0
 x172_v3_t2 obj 0.9391304508343306
 x172_v3_t2 one_v3 1.0
 x172_v3_t2 teammax_t2 1.0
 x172_v3_t2 teammin_t2 -1.0
 x172_v3_t2 slots_t2 -1.0
 x172_v3_t2 window_x172 1.0
 x173_v3_t2 obj 0.9174935504488637
 x173_v3_t2 one_v3 1.0
 x173_v3_t2 teammax_t2 1.0
 x173_v3_t2 teammin_t2 -1.0
 x173_v3_t2 slots_t2 -1.0
 x173_v3_t2 window_x173 1.0
 x174_v3_t2 obj 0.9048561692637044
 x174_v3_t2 one_v3 1.0
 x174_v3_t2 teammax_t2 1.0
 x174_v3_t2 teammin_t2 -1.0
 x174_v3_t2 slots_t2 -1.0
 x174_v3_t2 window_x174 1.0
 x175_v4_t2 obj 1.2148953029446805
 x175_v4_t2 one_v4 1.0
 x175_v4_t2 teammax_t2 1.0
 x175_v4_t2 teammin_t2 -1.0
 x175_v4_t2 slots_t2 -1.0
 x175_v4_t2 window_x175 1.0
 x176_v4_t2 obj 0.8994133908561034
 x176_v4_t2 one_v4 1.0
 x176_v4_t2 teammax_t2 1.0
 x176_v4_t2 teammin_t2 -1.0
 x176_v4_t2 slots_t2 -1.0
 x176_v4_t2 window_x176 1.0
 x177_v4_t2 obj 1.230623308960893
 x177_v4_t2 one_v4 1.0
 x177_v4_t2 teammax_t2 1.0
 x177_v4_t2 teammin_t2 -1.0
 x177_v4_t2 slots_t2 -1.0
 x177_v4_t2 window_x177 1.0
 x178_v4_t2 obj 1.2206164553612182
 x178_v4_t2 one_v4 1.0
 x178_v4_t2 teammax_t2 1.0
 x178_v4_t2 teammin_t2 -1.0
 x178_v4_t2 slots_t2 -1.0
 x178_v4_t2 window_x178 1.0
 x179_v4_t2 obj 1.2296270768467945
 x179_v4_t2 one_v4 1.0
 x179_v4_t2 teammax_t2 1.0
 x179_v4_t2 teammin_t2 -1.0
 x179_v4_t2 slots_t2 -1.0
 x179_v4_t2 window_x179 1.0
 x180_v4_t2 obj 1.2415972271118636
 x180_v4_t2 one_v4 1.0
 x180_v4_t2 teammax_t2 1.0
 x180_v4_t2 teammin_t2 -1.0
 x180_v4_t2 slots_t2 -1.0
 x180_v4_t2 window_x180 1.0
 x181_v4_t2 obj 1.2313168482354202
 x181_v4_t2 one_v4 1.0
 x181_v4_t2 teammax_t2 1.0
 x181_v4_t2 teammin_t2 -1.0
 x181_v4_t2 slots_t2 -1.0
 x181_v4_t2 window_x181 1.0
 x182_v5_t2 obj 0.8424441770487134
 x182_v5_t2 one_v5 1.0
 x182_v5_t2 teammax_t2 1.0
 x182_v5_t2 teammin_t2 -1.0
 x182_v5_t2 slots_t2 -1.0
 x182_v5_t2 window_x182 1.0
 x183_v5_t2 obj 0.8474518619070766
 x183_v5_t2 one_v5 1.0
 x183_v5_t2 teammax_t2 1.0
 x183_v5_t2 teammin_t2 -1.0
 x183_v5_t2 slots_t2 -1.0
 x183_v5_t2 window_x183 1.0
 x184_v5_t2 obj 0.8495533111482626
 x184_v5_t2 one_v5 1.0
 x184_v5_t2 teammax_t2 1.0
 x184_v5_t2 teammin_t2 -1.0
 x184_v5_t2 slots_t2 -1.0
 x184_v5_t2 window_x184 1.0
 x185_v5_t2 obj 0.8852793927287432
 x185_v5_t2 one_v5 1.0
 x185_v5_t2 teammax_t2 1.0
 x185_v5_t2 teammin_t2 -1.0
 x185_v5_t2 slots_t2 -1.0
 x185_v5_t2 window_x185 1.0
 x186_v5_t2 obj 0.894956361485608
 x186_v5_t2 one_v5 1.0
 x186_v5_t2 teammax_t2 1.0
 x186_v5_t2 teammin_t2 -1.0
 x186_v5_t2 slots_t2 -1.0
 x186_v5_t2 window_x186 1.0
 x187_v6_t2 obj 0.6839569528870104
 x187_v6_t2 one_v6 1.0
 x187_v6_t2 teammax_t2 1.0
 x187_v6_t2 teammin_t2 -1.0
 x187_v6_t2 slots_t2 -1.0
 x187_v6_t2 window_x187 1.0
 x188_v6_t2 obj 0.756467764938219
 x188_v6_t2 one_v6 1.0
 x188_v6_t2 teammax_t2 1.0
 x188_v6_t2 teammin_t2 -1.0
 x188_v6_t2 slots_t2 -1.0
 x188_v6_t2 window_x188 1.0
 x189_v6_t2 obj 0.7193943367931637
 x189_v6_t2 one_v6 1.0
 x189_v6_t2 teammax_t2 1.0
 x189_v6_t2 teammin_t2 -1.0
 x189_v6_t2 slots_t2 -1.0
 x189_v6_t2 window_x189 1.0
 x190_v6_t2 obj 0.6972709820957311
 x190_v6_t2 one_v6 1.0
 x190_v6_t2 teammax_t2 1.0
 x190_v6_t2 teammin_t2 -1.0
 x190_v6_t2 slots_t2 -1.0
 x190_v6_t2 window_x190 1.0
 x191_v6_t2 obj 0.6870199101987267
 x191_v6_t2 one_v6 1.0
 x191_v6_t2 teammax_t2 1.0
 x191_v6_t2 teammin_t2 -1.0
 x191_v6_t2 slots_t2 -1.0
 x191_v6_t2 window_x191 1.0
 x192_v6_t2 obj 0.705841610065773
 x192_v6_t2 one_v6 1.0
 x192_v6_t2 teammax_t2 1.0
 x192_v6_t2 teammin_t2 -1.0
 x192_v6_t2 slots_t2 -1.0
 x192_v6_t2 window_x192 1.0
 x193_v6_t2 obj 0.7557689053850887
 x193_v6_t2 one_v6 1.0
 x193_v6_t2 teammax_t2 1.0
 x193_v6_t2 teammin_t2 -1.0
 x193_v6_t2 slots_t2 -1.0
 x193_v6_t2 window_x193 1.0
 x194_v7_t2 obj 0.7902911109745516
 x194_v7_t2 one_v7 1.0
 x194_v7_t2 teammax_t2 1.0
 x194_v7_t2 teammin_t2 -1.0
 x194_v7_t2 slots_t2 -1.0
 x194_v7_t2 window_x194 1.0
 x195_v7_t2 obj 0.7977501060463713
 x195_v7_t2 one_v7 1.0
 x195_v7_t2 teammax_t2 1.0
 x195_v7_t2 teammin_t2 -1.0
 x195_v7_t2 slots_t2 -1.0
 x195_v7_t2 window_x195 1.0
 x196_v7_t2 obj 0.8192450795572364
 x196_v7_t2 one_v7 1.0
 x196_v7_t2 teammax_t2 1.0
 x196_v7_t2 teammin_t2 -1.0
 x196_v7_t2 slots_t2 -1.0
 x196_v7_t2 window_x196 1.0
 x197_v7_t2 obj 0.8000451036054805
 x197_v7_t2 one_v7 1.0
 x197_v7_t2 teammax_t2 1.0
 x197_v7_t2 teammin_t2 -1.0
 x197_v7_t2 slots_t2 -1.0
 x197_v7_t2 window_x197 1.0
 x198_v7_t2 obj 0.7914066154245917
 x198_v7_t2 one_v7 1.0
 x198_v7_t2 teammax_t2 1.0
 x198_v7_t2 teammin_t2 -1.0
 x198_v7_t2 slots_t2 -1.0
 x198_v7_t2 window_x198 1.0
 x199_v7_t2 obj 0.7969580646029345
 x199_v7_t2 one_v7 1.0
 x199_v7_t2 teammax_t2 1.0
 x199_v7_t2 teammin_t2 -1.0
 x199_v7_t2 slots_t2 -1.0
 x199_v7_t2 window_x199 1.0
 x200_v7_t2 obj 0.8075332450830366
 x200_v7_t2 one_v7 1.0
 x200_v7_t2 teammax_t2 1.0
 x200_v7_t2 teammin_t2 -1.0
 x200_v7_t2 slots_t2 -1.0
 x200_v7_t2 window_x200 1.0
 x201_v7_t2 obj 0.8273607380894027
 x201_v7_t2 one_v7 1.0
 x201_v7_t2 teammax_t2 1.0
 x201_v7_t2 teammin_t2 -1.0
 x201_v7_t2 slots_t2 -1.0
 x201_v7_t2 window_x201 1.0
 x202_v7_t2 obj 0.8736963184183357
 x202_v7_t2 one_v7 1.0
 x202_v7_t2 teammax_t2 1.0
 x202_v7_t2 teammin_t2 -1.0
 x202_v7_t2 slots_t2 -1.0
 x202_v7_t2 window_x202 1.0
 x203_v7_t2 obj 0.8575915036530597
 x203_v7_t2 one_v7 1.0
 x203_v7_t2 teammax_t2 1.0
 x203_v7_t2 teammin_t2 -1.0
 x203_v7_t2 slots_t2 -1.0
 x203_v7_t2 window_x203 1.0
 x204_v8_t2 obj 0.7945743134742183
 x204_v8_t2 one_v8 1.0
 x204_v8_t2 teammax_t2 1.0
 x204_v8_t2 teammin_t2 -1.0
 x204_v8_t2 slots_t2 -1.0
 x204_v8_t2 window_x204 1.0
 x205_v8_t2 obj 0.955395315912015
 x205_v8_t2 one_v8 1.0
 x205_v8_t2 teammax_t2 1.0
 x205_v8_t2 teammin_t2 -1.0
 x205_v8_t2 slots_t2 -1.0
 x205_v8_t2 window_x205 1.0
 x206_v8_t2 obj 0.7924105097977132
 x206_v8_t2 one_v8 1.0
 x206_v8_t2 teammax_t2 1.0
 x206_v8_t2 teammin_t2 -1.0
 x206_v8_t2 slots_t2 -1.0
 x206_v8_t2 window_x206 1.0
 x207_v8_t2 obj 0.7966986372350015
 x207_v8_t2 one_v8 1.0
 x207_v8_t2 teammax_t2 1.0
 x207_v8_t2 teammin_t2 -1.0
 x207_v8_t2 slots_t2 -1.0
 x207_v8_t2 window_x207 1.0
 x208_v8_t2 obj 0.794452851563892
 x208_v8_t2 one_v8 1.0
 x208_v8_t2 teammax_t2 1.0
 x208_v8_t2 teammin_t2 -1.0
 x208_v8_t2 slots_t2 -1.0
 x208_v8_t2 window_x208 1.0
 x209_v8_t2 obj 0.7957360690196789
 x209_v8_t2 one_v8 1.0
 x209_v8_t2 teammax_t2 1.0
 x209_v8_t2 teammin_t2 -1.0
 x209_v8_t2 slots_t2 -1.0
 x209_v8_t2 window_x209 1.0
 x210_v8_t2 obj 1.194267316067259
 x210_v8_t2 one_v8 1.0
 x210_v8_t2 teammax_t2 1.0
 x210_v8_t2 teammin_t2 -1.0
 x210_v8_t2 slots_t2 -1.0
 x210_v8_t2 window_x210 1.0
 x211_v8_t2 obj 0.7969103879254789
 x211_v8_t2 one_v8 1.0
 x211_v8_t2 teammax_t2 1.0
 x211_v8_t2 teammin_t2 -1.0
 x211_v8_t2 slots_t2 -1.0
 x211_v8_t2 window_x211 1.0
 x212_v8_t2 obj 0.7962483576154032
 x212_v8_t2 one_v8 1.0
 x212_v8_t2 teammax_t2 1.0
 x212_v8_t2 teammin_t2 -1.0
 x212_v8_t2 slots_t2 -1.0
 x212_v8_t2 window_x212 1.0
 x213_v0_t3 obj 0.7662243280993205
 x213_v0_t3 one_v0 1.0
 x213_v0_t3 teammax_t3 1.0
 x213_v0_t3 teammin_t3 -1.0
 x213_v0_t3 slots_t3 -1.0
 x213_v0_t3 window_x213 1.0
 x214_v0_t3 obj 0.6912620838590853
 x214_v0_t3 one_v0 1.0
 x214_v0_t3 teammax_t3 1.0
 x214_v0_t3 teammin_t3 -1.0
 x214_v0_t3 slots_t3 -1.0
 x214_v0_t3 window_x214 1.0
 x215_v0_t3 obj 0.7835751791690031
 x215_v0_t3 one_v0 1.0
 x215_v0_t3 teammax_t3 1.0
 x215_v0_t3 teammin_t3 -1.0
 x215_v0_t3 slots_t3 -1.0
 x215_v0_t3 window_x215 1.0
 x216_v0_t3 obj 0.7710688250493447
 x216_v0_t3 one_v0 1.0
 x216_v0_t3 teammax_t3 1.0
 x216_v0_t3 teammin_t3 -1.0
 x216_v0_t3 slots_t3 -1.0
 x216_v0_t3 window_x216 1.0
 x217_v0_t3 obj 0.7664312280737738
 x217_v0_t3 one_v0 1.0
 x217_v0_t3 teammax_t3 1.0
 x217_v0_t3 teammin_t3 -1.0
 x217_v0_t3 slots_t3 -1.0
 x217_v0_t3 window_x217 1.0
 x218_v0_t3 obj 0.7773083230735072
 x218_v0_t3 one_v0 1.0
 x218_v0_t3 teammax_t3 1.0
 x218_v0_t3 teammin_t3 -1.0
 x218_v0_t3 slots_t3 -1.0
 x218_v0_t3 window_x218 1.0
 x219_v0_t3 obj 0.7903495846844165
 x219_v0_t3 one_v0 1.0
 x219_v0_t3 teammax_t3 1.0
 x219_v0_t3 teammin_t3 -1.0
 x219_v0_t3 slots_t3 -1.0
 x219_v0_t3 window_x219 1.0
 x220_v0_t3 obj 0.8120857791139413
 x220_v0_t3 one_v0 1.0
 x220_v0_t3 teammax_t3 1.0
 x220_v0_t3 teammin_t3 -1.0
 x220_v0_t3 slots_t3 -1.0
 x220_v0_t3 window_x220 1.0
 x221_v1_t3 obj 0.7856290429553626
 x221_v1_t3 one_v1 1.0
 x221_v1_t3 teammax_t3 1.0
 x221_v1_t3 teammin_t3 -1.0
 x221_v1_t3 slots_t3 -1.0
 x221_v1_t3 window_x221 1.0
 x222_v1_t3 obj 0.7968593029833011
 x222_v1_t3 one_v1 1.0
 x222_v1_t3 teammax_t3 1.0
 x222_v1_t3 teammin_t3 -1.0
 x222_v1_t3 slots_t3 -1.0
 x222_v1_t3 window_x222 1.0
 x223_v1_t3 obj 0.8045611461875881
 x223_v1_t3 one_v1 1.0
 x223_v1_t3 teammax_t3 1.0
 x223_v1_t3 teammin_t3 -1.0
 x223_v1_t3 slots_t3 -1.0
 x223_v1_t3 window_x223 1.0
 x224_v1_t3 obj 0.7971981316141241
 x224_v1_t3 one_v1 1.0
 x224_v1_t3 teammax_t3 1.0
 x224_v1_t3 teammin_t3 -1.0
 x224_v1_t3 slots_t3 -1.0
 x224_v1_t3 window_x224 1.0
 x225_v1_t3 obj 0.8222656352212181
 x225_v1_t3 one_v1 1.0
 x225_v1_t3 teammax_t3 1.0
 x225_v1_t3 teammin_t3 -1.0
 x225_v1_t3 slots_t3 -1.0
 x225_v1_t3 window_x225 1.0
 x226_v1_t3 obj 0.8695614753231375
 x226_v1_t3 one_v1 1.0
 x226_v1_t3 teammax_t3 1.0
 x226_v1_t3 teammin_t3 -1.0
 x226_v1_t3 slots_t3 -1.0
 x226_v1_t3 window_x226 1.0
 x227_v2_t3 obj 0.7795212876170536
 x227_v2_t3 one_v2 1.0
 x227_v2_t3 teammax_t3 1.0
 x227_v2_t3 teammin_t3 -1.0
 x227_v2_t3 slots_t3 -1.0
 x227_v2_t3 window_x227 1.0
 x228_v2_t3 obj 0.7051403632794354
 x228_v2_t3 one_v2 1.0
 x228_v2_t3 teammax_t3 1.0
 x228_v2_t3 teammin_t3 -1.0
 x228_v2_t3 slots_t3 -1.0
 x228_v2_t3 window_x228 1.0
 x229_v2_t3 obj 0.7770057965590746
 x229_v2_t3 one_v2 1.0
 x229_v2_t3 teammax_t3 1.0
 x229_v2_t3 teammin_t3 -1.0
 x229_v2_t3 slots_t3 -1.0
 x229_v2_t3 window_x229 1.0
 x230_v2_t3 obj 0.7835777794999161
 x230_v2_t3 one_v2 1.0
 x230_v2_t3 teammax_t3 1.0
 x230_v2_t3 teammin_t3 -1.0
 x230_v2_t3 slots_t3 -1.0
 x230_v2_t3 window_x230 1.0
 x231_v2_t3 obj 0.816032827975691
 x231_v2_t3 one_v2 1.0
 x231_v2_t3 teammax_t3 1.0
 x231_v2_t3 teammin_t3 -1.0
 x231_v2_t3 slots_t3 -1.0
 x231_v2_t3 window_x231 1.0
 x232_v2_t3 obj 0.8439830211202904
 x232_v2_t3 one_v2 1.0
 x232_v2_t3 teammax_t3 1.0
 x232_v2_t3 teammin_t3 -1.0
 x232_v2_t3 slots_t3 -1.0
 x232_v2_t3 window_x232 1.0
 x233_v2_t3 obj 0.8134633678034061
 x233_v2_t3 one_v2 1.0
 x233_v2_t3 teammax_t3 1.0
 x233_v2_t3 teammin_t3 -1.0
 x233_v2_t3 slots_t3 -1.0
 x233_v2_t3 window_x233 1.0
 x234_v2_t3 obj 0.797684582020421
 x234_v2_t3 one_v2 1.0
 x234_v2_t3 teammax_t3 1.0
 x234_v2_t3 teammin_t3 -1.0
 x234_v2_t3 slots_t3 -1.0
 x234_v2_t3 window_x234 1.0
 x235_v3_t3 obj 0.8206395398661268
 x235_v3_t3 one_v3 1.0
 x235_v3_t3 teammax_t3 1.0
 x235_v3_t3 teammin_t3 -1.0
 x235_v3_t3 slots_t3 -1.0
 x235_v3_t3 window_x235 1.0
 x236_v3_t3 obj 0.7444120804654601
 x236_v3_t3 one_v3 1.0
 x236_v3_t3 teammax_t3 1.0
 x236_v3_t3 teammin_t3 -1.0
 x236_v3_t3 slots_t3 -1.0
 x236_v3_t3 window_x236 1.0
 x237_v3_t3 obj 0.8228616652145785
 x237_v3_t3 one_v3 1.0
 x237_v3_t3 teammax_t3 1.0
 x237_v3_t3 teammin_t3 -1.0
 x237_v3_t3 slots_t3 -1.0
 x237_v3_t3 window_x237 1.0
 x238_v3_t3 obj 0.930225073401568
 x238_v3_t3 one_v3 1.0
 x238_v3_t3 teammax_t3 1.0
 x238_v3_t3 teammin_t3 -1.0
 x238_v3_t3 slots_t3 -1.0
 x238_v3_t3 window_x238 1.0
 x239_v3_t3 obj 0.865313290858148
 x239_v3_t3 one_v3 1.0
 x239_v3_t3 teammax_t3 1.0
 x239_v3_t3 teammin_t3 -1.0
 x239_v3_t3 slots_t3 -1.0
 x239_v3_t3 window_x239 1.0
 x240_v3_t3 obj 0.8436410615088265
 x240_v3_t3 one_v3 1.0
 x240_v3_t3 teammax_t3 1.0
 x240_v3_t3 teammin_t3 -1.0
 x240_v3_t3 slots_t3 -1.0
 x240_v3_t3 window_x240 1.0
 x241_v3_t3 obj 0.8310200891180457
 x241_v3_t3 one_v3 1.0
 x241_v3_t3 teammax_t3 1.0
 x241_v3_t3 teammin_t3 -1.0
 x241_v3_t3 slots_t3 -1.0
 x241_v3_t3 window_x241 1.0
 x242_v4_t3 obj 1.1036667661102961
 x242_v4_t3 one_v4 1.0
 x242_v4_t3 teammax_t3 1.0
 x242_v4_t3 teammin_t3 -1.0
 x242_v4_t3 slots_t3 -1.0
 x242_v4_t3 window_x242 1.0
 x243_v4_t3 obj 1.152233011520522
 x243_v4_t3 one_v4 1.0
 x243_v4_t3 teammax_t3 1.0
 x243_v4_t3 teammin_t3 -1.0
 x243_v4_t3 slots_t3 -1.0
 x243_v4_t3 window_x243 1.0
 x244_v4_t3 obj 1.4305864024880766
 x244_v4_t3 one_v4 1.0
 x244_v4_t3 teammax_t3 1.0
 x244_v4_t3 teammin_t3 -1.0
 x244_v4_t3 slots_t3 -1.0
 x244_v4_t3 window_x244 1.0
 x245_v4_t3 obj 1.1087523147289489
 x245_v4_t3 one_v4 1.0
 x245_v4_t3 teammax_t3 1.0
 x245_v4_t3 teammin_t3 -1.0
 x245_v4_t3 slots_t3 -1.0
 x245_v4_t3 window_x245 1.0
 x246_v4_t3 obj 1.195445747152288
 x246_v4_t3 one_v4 1.0
 x246_v4_t3 teammax_t3 1.0
 x246_v4_t3 teammin_t3 -1.0
 x246_v4_t3 slots_t3 -1.0
 x246_v4_t3 window_x246 1.0
 x247_v4_t3 obj 1.095788346093586
 x247_v4_t3 one_v4 1.0
 x247_v4_t3 teammax_t3 1.0
 x247_v4_t3 teammin_t3 -1.0
 x247_v4_t3 slots_t3 -1.0
 x247_v4_t3 window_x247 1.0
 x248_v4_t3 obj 1.43173067292516
 x248_v4_t3 one_v4 1.0
 x248_v4_t3 teammax_t3 1.0
 x248_v4_t3 teammin_t3 -1.0
 x248_v4_t3 slots_t3 -1.0
 x248_v4_t3 window_x248 1.0
 x249_v5_t3 obj 0.880119375399667
 x249_v5_t3 one_v5 1.0
 x249_v5_t3 teammax_t3 1.0
 x249_v5_t3 teammin_t3 -1.0
 x249_v5_t3 slots_t3 -1.0
 x249_v5_t3 window_x249 1.0
 x250_v5_t3 obj 0.8926208628765863
 x250_v5_t3 one_v5 1.0
 x250_v5_t3 teammax_t3 1.0
 x250_v5_t3 teammin_t3 -1.0
 x250_v5_t3 slots_t3 -1.0
 x250_v5_t3 window_x250 1.0
 x251_v5_t3 obj 0.8891136687332111
 x251_v5_t3 one_v5 1.0
 x251_v5_t3 teammax_t3 1.0
 x251_v5_t3 teammin_t3 -1.0
 x251_v5_t3 slots_t3 -1.0
 x251_v5_t3 window_x251 1.0
 x252_v5_t3 obj 0.9258389858125219
 x252_v5_t3 one_v5 1.0
 x252_v5_t3 teammax_t3 1.0
 x252_v5_t3 teammin_t3 -1.0
 x252_v5_t3 slots_t3 -1.0
 x252_v5_t3 window_x252 1.0
 x253_v5_t3 obj 0.903962199498506
 x253_v5_t3 one_v5 1.0
 x253_v5_t3 teammax_t3 1.0
 x253_v5_t3 teammin_t3 -1.0
 x253_v5_t3 slots_t3 -1.0
 x253_v5_t3 window_x253 1.0
 x254_v6_t3 obj 0.5996062214646944
 x254_v6_t3 one_v6 1.0
 x254_v6_t3 teammax_t3 1.0
 x254_v6_t3 teammin_t3 -1.0
 x254_v6_t3 slots_t3 -1.0
 x254_v6_t3 window_x254 1.0
 x255_v6_t3 obj 0.6084948814447888
 x255_v6_t3 one_v6 1.0
 x255_v6_t3 teammax_t3 1.0
 x255_v6_t3 teammin_t3 -1.0
 x255_v6_t3 slots_t3 -1.0
 x255_v6_t3 window_x255 1.0
 x256_v6_t3 obj 0.6347587534553545
 x256_v6_t3 one_v6 1.0
 x256_v6_t3 teammax_t3 1.0
 x256_v6_t3 teammin_t3 -1.0
 x256_v6_t3 slots_t3 -1.0
 x256_v6_t3 window_x256 1.0
 x257_v6_t3 obj 0.6128973825940447
 x257_v6_t3 one_v6 1.0
 x257_v6_t3 teammax_t3 1.0
 x257_v6_t3 teammin_t3 -1.0
 x257_v6_t3 slots_t3 -1.0
 x257_v6_t3 window_x257 1.0
 x258_v6_t3 obj 0.6024722422798556
 x258_v6_t3 one_v6 1.0
 x258_v6_t3 teammax_t3 1.0
 x258_v6_t3 teammin_t3 -1.0
 x258_v6_t3 slots_t3 -1.0
 x258_v6_t3 window_x258 1.0
 x259_v6_t3 obj 0.6215274955277532
 x259_v6_t3 one_v6 1.0
 x259_v6_t3 teammax_t3 1.0
 x259_v6_t3 teammin_t3 -1.0
 x259_v6_t3 slots_t3 -1.0
 x259_v6_t3 window_x259 1.0
 x260_v6_t3 obj 0.6723534572232351
 x260_v6_t3 one_v6 1.0
 x260_v6_t3 teammax_t3 1.0
 x260_v6_t3 teammin_t3 -1.0
 x260_v6_t3 slots_t3 -1.0
 x260_v6_t3 window_x260 1.0
 x261_v7_t3 obj 0.7161170723143405
 x261_v7_t3 one_v7 1.0
 x261_v7_t3 teammax_t3 1.0
 x261_v7_t3 teammin_t3 -1.0
 x261_v7_t3 slots_t3 -1.0
 x261_v7_t3 window_x261 1.0
 x262_v7_t3 obj 0.7143310745589548
 x262_v7_t3 one_v7 1.0
 x262_v7_t3 teammax_t3 1.0
 x262_v7_t3 teammin_t3 -1.0
 x262_v7_t3 slots_t3 -1.0
 x262_v7_t3 window_x262 1.0
 x263_v7_t3 obj 0.7451335279272179
 x263_v7_t3 one_v7 1.0
 x263_v7_t3 teammax_t3 1.0
 x263_v7_t3 teammin_t3 -1.0
 x263_v7_t3 slots_t3 -1.0
 x263_v7_t3 window_x263 1.0
 x264_v7_t3 obj 0.7258549016012389
 x264_v7_t3 one_v7 1.0
 x264_v7_t3 teammax_t3 1.0
 x264_v7_t3 teammin_t3 -1.0
 x264_v7_t3 slots_t3 -1.0
 x264_v7_t3 window_x264 1.0
 x265_v7_t3 obj 0.7171525325018949
 x265_v7_t3 one_v7 1.0
 x265_v7_t3 teammax_t3 1.0
 x265_v7_t3 teammin_t3 -1.0
 x265_v7_t3 slots_t3 -1.0
 x265_v7_t3 window_x265 1.0
 x266_v7_t3 obj 0.7227561907851767
 x266_v7_t3 one_v7 1.0
 x266_v7_t3 teammax_t3 1.0
 x266_v7_t3 teammin_t3 -1.0
 x266_v7_t3 slots_t3 -1.0
 x266_v7_t3 window_x266 1.0
 x267_v7_t3 obj 0.7335864415219788
 x267_v7_t3 one_v7 1.0
 x267_v7_t3 teammax_t3 1.0
 x267_v7_t3 teammin_t3 -1.0
 x267_v7_t3 slots_t3 -1.0
 x267_v7_t3 window_x267 1.0
 x268_v7_t3 obj 0.7530845945878842
 x268_v7_t3 one_v7 1.0
 x268_v7_t3 teammax_t3 1.0
 x268_v7_t3 teammin_t3 -1.0
 x268_v7_t3 slots_t3 -1.0
 x268_v7_t3 window_x268 1.0
 x269_v7_t3 obj 0.7996628279067275
 x269_v7_t3 one_v7 1.0
 x269_v7_t3 teammax_t3 1.0
 x269_v7_t3 teammin_t3 -1.0
 x269_v7_t3 slots_t3 -1.0
 x269_v7_t3 window_x269 1.0
 x270_v7_t3 obj 0.7834281250346063
 x270_v7_t3 one_v7 1.0
 x270_v7_t3 teammax_t3 1.0
 x270_v7_t3 teammin_t3 -1.0
 x270_v7_t3 slots_t3 -1.0
 x270_v7_t3 window_x270 1.0
 x271_v8_t3 obj 0.7138954887556301
 x271_v8_t3 one_v8 1.0
 x271_v8_t3 teammax_t3 1.0
 x271_v8_t3 teammin_t3 -1.0
 x271_v8_t3 slots_t3 -1.0
 x271_v8_t3 window_x271 1.0
 x272_v8_t3 obj 0.7938496993140933
 x272_v8_t3 one_v8 1.0
 x272_v8_t3 teammax_t3 1.0
 x272_v8_t3 teammin_t3 -1.0
 x272_v8_t3 slots_t3 -1.0
 x272_v8_t3 window_x272 1.0
 x273_v8_t3 obj 0.7121660802440621
 x273_v8_t3 one_v8 1.0
 x273_v8_t3 teammax_t3 1.0
 x273_v8_t3 teammin_t3 -1.0
 x273_v8_t3 slots_t3 -1.0
 x273_v8_t3 window_x273 1.0
 x274_v8_t3 obj 0.711959315168295
 x274_v8_t3 one_v8 1.0
 x274_v8_t3 teammax_t3 1.0
 x274_v8_t3 teammin_t3 -1.0
 x274_v8_t3 slots_t3 -1.0
 x274_v8_t3 window_x274 1.0
 x275_v8_t3 obj 0.71387028198828
 x275_v8_t3 one_v8 1.0
 x275_v8_t3 teammax_t3 1.0
 x275_v8_t3 teammin_t3 -1.0
 x275_v8_t3 slots_t3 -1.0
 x275_v8_t3 window_x275 1.0
 x276_v8_t3 obj 0.7149812309417125
 x276_v8_t3 one_v8 1.0
 x276_v8_t3 teammax_t3 1.0
 x276_v8_t3 teammin_t3 -1.0
 x276_v8_t3 slots_t3 -1.0
 x276_v8_t3 window_x276 1.0
 x277_v8_t3 obj 1.47120517571257
 x277_v8_t3 one_v8 1.0
 x277_v8_t3 teammax_t3 1.0
 x277_v8_t3 teammin_t3 -1.0
 x277_v8_t3 slots_t3 -1.0
 x277_v8_t3 window_x277 1.0
 x278_v8_t3 obj 0.7114006090428088
 x278_v8_t3 one_v8 1.0
 x278_v8_t3 teammax_t3 1.0
 x278_v8_t3 teammin_t3 -1.0
 x278_v8_t3 slots_t3 -1.0
 x278_v8_t3 window_x278 1.0
 x279_v8_t3 obj 0.7113520000174354
 x279_v8_t3 one_v8 1.0
 x279_v8_t3 teammax_t3 1.0
 x279_v8_t3 teammin_t3 -1.0
 x279_v8_t3 slots_t3 -1.0
 x279_v8_t3 window_x279 1.0
 x280_v0_t0 obj 1.019387126096931
 x280_v0_t0 one_v0 1.0
 x280_v0_t0 teammax_t0 1.0
 x280_v0_t0 teammin_t0 -1.0
 x280_v0_t0 slots_t0 -1.0
 x280_v0_t0 window_x280 1.0
 x281_v0_t0 obj 1.048239537930339
 x281_v0_t0 one_v0 1.0
 x281_v0_t0 teammax_t0 1.0
 x281_v0_t0 teammin_t0 -1.0
 x281_v0_t0 slots_t0 -1.0
 x281_v0_t0 window_x281 1.0
 x282_v0_t0 obj 1.089078431387123
 x282_v0_t0 one_v0 1.0
 x282_v0_t0 teammax_t0 1.0
 x282_v0_t0 teammin_t0 -1.0
 x282_v0_t0 slots_t0 -1.0
 x282_v0_t0 window_x282 1.0
 x283_v0_t0 obj 1.0969491935536468
 x283_v0_t0 one_v0 1.0
 x283_v0_t0 teammax_t0 1.0
 x283_v0_t0 teammin_t0 -1.0
 x283_v0_t0 slots_t0 -1.0
 x283_v0_t0 window_x283 1.0
 x284_v0_t0 obj 1.0920219611729247
 x284_v0_t0 one_v0 1.0
 x284_v0_t0 teammax_t0 1.0
 x284_v0_t0 teammin_t0 -1.0
 x284_v0_t0 slots_t0 -1.0
 x284_v0_t0 window_x284 1.0
 x285_v1_t0 obj 0.7791929261443218
 x285_v1_t0 one_v1 1.0
 x285_v1_t0 teammax_t0 1.0
 x285_v1_t0 teammin_t0 -1.0
 x285_v1_t0 slots_t0 -1.0
 x285_v1_t0 window_x285 1.0
 x286_v1_t0 obj 0.7924690687475779
 x286_v1_t0 one_v1 1.0
 x286_v1_t0 teammax_t0 1.0
 x286_v1_t0 teammin_t0 -1.0
 x286_v1_t0 slots_t0 -1.0
 x286_v1_t0 window_x286 1.0
 x287_v1_t0 obj 0.8082240118011597
 x287_v1_t0 one_v1 1.0
 x287_v1_t0 teammax_t0 1.0
 x287_v1_t0 teammin_t0 -1.0
 x287_v1_t0 slots_t0 -1.0
 x287_v1_t0 window_x287 1.0
 x288_v1_t0 obj 0.8167594883763684
 x288_v1_t0 one_v1 1.0
 x288_v1_t0 teammax_t0 1.0
 x288_v1_t0 teammin_t0 -1.0
 x288_v1_t0 slots_t0 -1.0
 x288_v1_t0 window_x288 1.0
 x289_v1_t0 obj 0.9336190081465262
 x289_v1_t0 one_v1 1.0
 x289_v1_t0 teammax_t0 1.0
 x289_v1_t0 teammin_t0 -1.0
 x289_v1_t0 slots_t0 -1.0
 x289_v1_t0 window_x289 1.0
 x290_v2_t0 obj 0.9152946822203046
 x290_v2_t0 one_v2 1.0
 x290_v2_t0 teammax_t0 1.0
 x290_v2_t0 teammin_t0 -1.0
 x290_v2_t0 slots_t0 -1.0
 x290_v2_t0 window_x290 1.0
 x291_v2_t0 obj 0.9297777868700681
 x291_v2_t0 one_v2 1.0
 x291_v2_t0 teammax_t0 1.0
 x291_v2_t0 teammin_t0 -1.0
 x291_v2_t0 slots_t0 -1.0
 x291_v2_t0 window_x291 1.0
 x292_v2_t0 obj 0.9328270104204094
 x292_v2_t0 one_v2 1.0
 x292_v2_t0 teammax_t0 1.0
 x292_v2_t0 teammin_t0 -1.0
 x292_v2_t0 slots_t0 -1.0
 x292_v2_t0 window_x292 1.0
 x293_v2_t0 obj 0.9441417567133259
 x293_v2_t0 one_v2 1.0
 x293_v2_t0 teammax_t0 1.0
 x293_v2_t0 teammin_t0 -1.0
 x293_v2_t0 slots_t0 -1.0
 x293_v2_t0 window_x293 1.0
 x294_v2_t0 obj 0.9586248613630894
 x294_v2_t0 one_v2 1.0
 x294_v2_t0 teammax_t0 1.0
 x294_v2_t0 teammin_t0 -1.0
 x294_v2_t0 slots_t0 -1.0
 x294_v2_t0 window_x294 1.0
 x295_v3_t0 obj 0.8989544652037076
 x295_v3_t0 one_v3 1.0
 x295_v3_t0 teammax_t0 1.0
 x295_v3_t0 teammin_t0 -1.0
 x295_v3_t0 slots_t0 -1.0
 x295_v3_t0 window_x295 1.0
 x296_v3_t0 obj 0.9004707410960533
 x296_v3_t0 one_v3 1.0
 x296_v3_t0 teammax_t0 1.0
 x296_v3_t0 teammin_t0 -1.0
 x296_v3_t0 slots_t0 -1.0
 x296_v3_t0 window_x296 1.0
 x297_v3_t0 obj 0.9191755268181777
 x297_v3_t0 one_v3 1.0
 x297_v3_t0 teammax_t0 1.0
 x297_v3_t0 teammin_t0 -1.0
 x297_v3_t0 slots_t0 -1.0
 x297_v3_t0 window_x297 1.0
 x298_v3_t0 obj 0.9278168078644162
 x298_v3_t0 one_v3 1.0
 x298_v3_t0 teammax_t0 1.0
 x298_v3_t0 teammin_t0 -1.0
 x298_v3_t0 slots_t0 -1.0
 x298_v3_t0 window_x298 1.0
 x299_v3_t0 obj 0.9293330837567619
 x299_v3_t0 one_v3 1.0
 x299_v3_t0 teammax_t0 1.0
 x299_v3_t0 teammin_t0 -1.0
 x299_v3_t0 slots_t0 -1.0
 x299_v3_t0 window_x299 1.0
 x300_v4_t0 obj 1.63836354122809
 x300_v4_t0 one_v4 1.0
 x300_v4_t0 teammax_t0 1.0
 x300_v4_t0 teammin_t0 -1.0
 x300_v4_t0 slots_t0 -1.0
 x300_v4_t0 window_x300 1.0
 x301_v4_t0 obj 1.6673716254894497
 x301_v4_t0 one_v4 1.0
 x301_v4_t0 teammax_t0 1.0
 x301_v4_t0 teammin_t0 -1.0
 x301_v4_t0 slots_t0 -1.0
 x301_v4_t0 window_x301 1.0
 x302_v4_t0 obj 1.63836354122809
 x302_v4_t0 one_v4 1.0
 x302_v4_t0 teammax_t0 1.0
 x302_v4_t0 teammin_t0 -1.0
 x302_v4_t0 slots_t0 -1.0
 x302_v4_t0 window_x302 1.0
 x303_v4_t0 obj 1.6627793385320953
 x303_v4_t0 one_v4 1.0
 x303_v4_t0 teammax_t0 1.0
 x303_v4_t0 teammin_t0 -1.0
 x303_v4_t0 slots_t0 -1.0
 x303_v4_t0 window_x303 1.0
 x304_v4_t0 obj 1.63836354122809
 x304_v4_t0 one_v4 1.0
 x304_v4_t0 teammax_t0 1.0
 x304_v4_t0 teammin_t0 -1.0
 x304_v4_t0 slots_t0 -1.0
 x304_v4_t0 window_x304 1.0
 x305_v5_t0 obj 0.8859102504038721
 x305_v5_t0 one_v5 1.0
 x305_v5_t0 teammax_t0 1.0
 x305_v5_t0 teammin_t0 -1.0
 x305_v5_t0 slots_t0 -1.0
 x305_v5_t0 window_x305 1.0
 x306_v5_t0 obj 0.919244931094401
 x306_v5_t0 one_v5 1.0
 x306_v5_t0 teammax_t0 1.0
 x306_v5_t0 teammin_t0 -1.0
 x306_v5_t0 slots_t0 -1.0
 x306_v5_t0 window_x306 1.0
 x307_v5_t0 obj 0.9132411348539382
 x307_v5_t0 one_v5 1.0
 x307_v5_t0 teammax_t0 1.0
 x307_v5_t0 teammin_t0 -1.0
 x307_v5_t0 slots_t0 -1.0
 x307_v5_t0 window_x307 1.0
 x308_v5_t0 obj 0.9148136783158122
 x308_v5_t0 one_v5 1.0
 x308_v5_t0 teammax_t0 1.0
 x308_v5_t0 teammin_t0 -1.0
 x308_v5_t0 slots_t0 -1.0
 x308_v5_t0 window_x308 1.0
 x309_v5_t0 obj 0.9132411348539382
 x309_v5_t0 one_v5 1.0
 x309_v5_t0 teammax_t0 1.0
 x309_v5_t0 teammin_t0 -1.0
 x309_v5_t0 slots_t0 -1.0
 x309_v5_t0 window_x309 1.0
 x310_v6_t0 obj 0.7362723195377494
 x310_v6_t0 one_v6 1.0
 x310_v6_t0 teammax_t0 1.0
 x310_v6_t0 teammin_t0 -1.0
 x310_v6_t0 slots_t0 -1.0
 x310_v6_t0 window_x310 1.0
 x311_v6_t0 obj 0.7371845389595778
 x311_v6_t0 one_v6 1.0
 x311_v6_t0 teammax_t0 1.0
 x311_v6_t0 teammin_t0 -1.0
 x311_v6_t0 slots_t0 -1.0
 x311_v6_t0 window_x311 1.0
 x312_v6_t0 obj 0.7653481973857794
 x312_v6_t0 one_v6 1.0
 x312_v6_t0 teammax_t0 1.0
 x312_v6_t0 teammin_t0 -1.0
 x312_v6_t0 slots_t0 -1.0
 x312_v6_t0 window_x312 1.0
 x313_v6_t0 obj 0.7662604168076079
 x313_v6_t0 one_v6 1.0
 x313_v6_t0 teammax_t0 1.0
 x313_v6_t0 teammin_t0 -1.0
 x313_v6_t0 slots_t0 -1.0
 x313_v6_t0 window_x313 1.0
 x314_v6_t0 obj 0.8116366318678762
 x314_v6_t0 one_v6 1.0
 x314_v6_t0 teammax_t0 1.0
 x314_v6_t0 teammin_t0 -1.0
 x314_v6_t0 slots_t0 -1.0
 x314_v6_t0 window_x314 1.0
 x315_v7_t0 obj 0.912722350820672
 x315_v7_t0 one_v7 1.0
 x315_v7_t0 teammax_t0 1.0
 x315_v7_t0 teammin_t0 -1.0
 x315_v7_t0 slots_t0 -1.0
 x315_v7_t0 window_x315 1.0
 x316_v7_t0 obj 0.9416161700851468
 x316_v7_t0 one_v7 1.0
 x316_v7_t0 teammax_t0 1.0
 x316_v7_t0 teammin_t0 -1.0
 x316_v7_t0 slots_t0 -1.0
 x316_v7_t0 window_x316 1.0
 x317_v7_t0 obj 0.9826658620443425
 x317_v7_t0 one_v7 1.0
 x317_v7_t0 teammax_t0 1.0
 x317_v7_t0 teammin_t0 -1.0
 x317_v7_t0 slots_t0 -1.0
 x317_v7_t0 window_x317 1.0
 x318_v7_t0 obj 1.0115596813088172
 x318_v7_t0 one_v7 1.0
 x318_v7_t0 teammax_t0 1.0
 x318_v7_t0 teammin_t0 -1.0
 x318_v7_t0 slots_t0 -1.0
 x318_v7_t0 window_x318 1.0
 x319_v7_t0 obj 1.037756385719678
 x319_v7_t0 one_v7 1.0
 x319_v7_t0 teammax_t0 1.0
 x319_v7_t0 teammin_t0 -1.0
 x319_v7_t0 slots_t0 -1.0
 x319_v7_t0 window_x319 1.0
 x320_v8_t0 obj 0.9342690545543232
 x320_v8_t0 one_v8 1.0
 x320_v8_t0 teammax_t0 1.0
 x320_v8_t0 teammin_t0 -1.0
 x320_v8_t0 slots_t0 -1.0
 x320_v8_t0 window_x320 1.0
 x321_v8_t0 obj 0.9342690545543232
 x321_v8_t0 one_v8 1.0
 x321_v8_t0 teammax_t0 1.0
 x321_v8_t0 teammin_t0 -1.0
 x321_v8_t0 slots_t0 -1.0
 x321_v8_t0 window_x321 1.0
 x322_v8_t0 obj 0.9633214165019774
 x322_v8_t0 one_v8 1.0
 x322_v8_t0 teammax_t0 1.0
 x322_v8_t0 teammin_t0 -1.0
 x322_v8_t0 slots_t0 -1.0
 x322_v8_t0 window_x322 1.0
 x323_v8_t0 obj 0.9633214165019774
 x323_v8_t0 one_v8 1.0
 x323_v8_t0 teammax_t0 1.0
 x323_v8_t0 teammin_t0 -1.0
 x323_v8_t0 slots_t0 -1.0
 x323_v8_t0 window_x323 1.0
 x324_v8_t0 obj 1.0932509038575235
 x324_v8_t0 one_v8 1.0
 x324_v8_t0 teammax_t0 1.0
 x324_v8_t0 teammin_t0 -1.0
 x324_v8_t0 slots_t0 -1.0
 x324_v8_t0 window_x324 1.0
 x325_v0_t1 obj 0.9860538643316866
 x325_v0_t1 one_v0 1.0
 x325_v0_t1 teammax_t1 1.0
 x325_v0_t1 teammin_t1 -1.0
 x325_v0_t1 slots_t1 -1.0
 x325_v0_t1 window_x325 1.0
 x326_v0_t1 obj 0.9877083328057545
 x326_v0_t1 one_v0 1.0
 x326_v0_t1 teammax_t1 1.0
 x326_v0_t1 teammin_t1 -1.0
 x326_v0_t1 slots_t1 -1.0
 x326_v0_t1 window_x326 1.0
 x327_v0_t1 obj 1.0289120987107863
 x327_v0_t1 one_v0 1.0
 x327_v0_t1 teammax_t1 1.0
 x327_v0_t1 teammin_t1 -1.0
 x327_v0_t1 slots_t1 -1.0
 x327_v0_t1 window_x327 1.0
 x328_v0_t1 obj 1.030566567184854
 x328_v0_t1 one_v0 1.0
 x328_v0_t1 teammax_t1 1.0
 x328_v0_t1 teammin_t1 -1.0
 x328_v0_t1 slots_t1 -1.0
 x328_v0_t1 window_x328 1.0
 x329_v0_t1 obj 1.0440915230413437
 x329_v0_t1 one_v0 1.0
 x329_v0_t1 teammax_t1 1.0
 x329_v0_t1 teammin_t1 -1.0
 x329_v0_t1 slots_t1 -1.0
 x329_v0_t1 window_x329 1.0
 x330_v1_t1 obj 0.8962502048160055
 x330_v1_t1 one_v1 1.0
 x330_v1_t1 teammax_t1 1.0
 x330_v1_t1 teammin_t1 -1.0
 x330_v1_t1 slots_t1 -1.0
 x330_v1_t1 window_x330 1.0
 x331_v1_t1 obj 0.9274869328077902
 x331_v1_t1 one_v1 1.0
 x331_v1_t1 teammax_t1 1.0
 x331_v1_t1 teammin_t1 -1.0
 x331_v1_t1 slots_t1 -1.0
 x331_v1_t1 window_x331 1.0
 x332_v1_t1 obj 0.9603987435780751
 x332_v1_t1 one_v1 1.0
 x332_v1_t1 teammax_t1 1.0
 x332_v1_t1 teammin_t1 -1.0
 x332_v1_t1 slots_t1 -1.0
 x332_v1_t1 window_x332 1.0
 x333_v1_t1 obj 0.9204975177351536
 x333_v1_t1 one_v1 1.0
 x333_v1_t1 teammax_t1 1.0
 x333_v1_t1 teammin_t1 -1.0
 x333_v1_t1 slots_t1 -1.0
 x333_v1_t1 window_x333 1.0
 x334_v1_t1 obj 0.9268803580871393
 x334_v1_t1 one_v1 1.0
 x334_v1_t1 teammax_t1 1.0
 x334_v1_t1 teammin_t1 -1.0
 x334_v1_t1 slots_t1 -1.0
 x334_v1_t1 window_x334 1.0
 x335_v2_t1 obj 0.9964517406715553
 x335_v2_t1 one_v2 1.0
 x335_v2_t1 teammax_t1 1.0
 x335_v2_t1 teammin_t1 -1.0
 x335_v2_t1 slots_t1 -1.0
 x335_v2_t1 window_x335 1.0
 x336_v2_t1 obj 1.013138852565455
 x336_v2_t1 one_v2 1.0
 x336_v2_t1 teammax_t1 1.0
 x336_v2_t1 teammin_t1 -1.0
 x336_v2_t1 slots_t1 -1.0
 x336_v2_t1 window_x336 1.0
 x337_v2_t1 obj 1.0109348453213187
 x337_v2_t1 one_v2 1.0
 x337_v2_t1 teammax_t1 1.0
 x337_v2_t1 teammin_t1 -1.0
 x337_v2_t1 slots_t1 -1.0
 x337_v2_t1 window_x337 1.0
 x338_v2_t1 obj 1.0147968694550469
 x338_v2_t1 one_v2 1.0
 x338_v2_t1 teammax_t1 1.0
 x338_v2_t1 teammin_t1 -1.0
 x338_v2_t1 slots_t1 -1.0
 x338_v2_t1 window_x338 1.0
 x339_v2_t1 obj 1.01398406887166
 x339_v2_t1 one_v2 1.0
 x339_v2_t1 teammax_t1 1.0
 x339_v2_t1 teammin_t1 -1.0
 x339_v2_t1 slots_t1 -1.0
 x339_v2_t1 window_x339 1.0
 x340_v3_t1 obj 0.983090313479283
 x340_v3_t1 one_v3 1.0
 x340_v3_t1 teammax_t1 1.0
 x340_v3_t1 teammin_t1 -1.0
 x340_v3_t1 slots_t1 -1.0
 x340_v3_t1 window_x340 1.0
 x341_v3_t1 obj 0.9846065893716287
 x341_v3_t1 one_v3 1.0
 x341_v3_t1 teammax_t1 1.0
 x341_v3_t1 teammin_t1 -1.0
 x341_v3_t1 slots_t1 -1.0
 x341_v3_t1 window_x341 1.0
 x342_v3_t1 obj 1.0032624129248646
 x342_v3_t1 one_v3 1.0
 x342_v3_t1 teammax_t1 1.0
 x342_v3_t1 teammin_t1 -1.0
 x342_v3_t1 slots_t1 -1.0
 x342_v3_t1 window_x342 1.0
 x343_v3_t1 obj 1.0049102791028057
 x343_v3_t1 one_v3 1.0
 x343_v3_t1 teammax_t1 1.0
 x343_v3_t1 teammin_t1 -1.0
 x343_v3_t1 slots_t1 -1.0
 x343_v3_t1 window_x343 1.0
 x344_v3_t1 obj 1.003311375093753
 x344_v3_t1 one_v3 1.0
 x344_v3_t1 teammax_t1 1.0
 x344_v3_t1 teammin_t1 -1.0
 x344_v3_t1 slots_t1 -1.0
 x344_v3_t1 window_x344 1.0
 x345_v4_t1 obj 1.3565310786856577
 x345_v4_t1 one_v4 1.0
 x345_v4_t1 teammax_t1 1.0
 x345_v4_t1 teammin_t1 -1.0
 x345_v4_t1 slots_t1 -1.0
 x345_v4_t1 window_x345 1.0
 x346_v4_t1 obj 1.419679953092612
 x346_v4_t1 one_v4 1.0
 x346_v4_t1 teammax_t1 1.0
 x346_v4_t1 teammin_t1 -1.0
 x346_v4_t1 slots_t1 -1.0
 x346_v4_t1 window_x346 1.0
 x347_v4_t1 obj 1.7781490888279574
 x347_v4_t1 one_v4 1.0
 x347_v4_t1 teammax_t1 1.0
 x347_v4_t1 teammin_t1 -1.0
 x347_v4_t1 slots_t1 -1.0
 x347_v4_t1 window_x347 1.0
 x348_v4_t1 obj 1.3565310786856577
 x348_v4_t1 one_v4 1.0
 x348_v4_t1 teammax_t1 1.0
 x348_v4_t1 teammin_t1 -1.0
 x348_v4_t1 slots_t1 -1.0
 x348_v4_t1 window_x348 1.0
 x349_v4_t1 obj 1.034004582808482
 x349_v4_t1 one_v4 1.0
 x349_v4_t1 teammax_t1 1.0
 x349_v4_t1 teammin_t1 -1.0
 x349_v4_t1 slots_t1 -1.0
 x349_v4_t1 window_x349 1.0
 x350_v5_t1 obj 0.9780617512976302
 x350_v5_t1 one_v5 1.0
 x350_v5_t1 teammax_t1 1.0
 x350_v5_t1 teammin_t1 -1.0
 x350_v5_t1 slots_t1 -1.0
 x350_v5_t1 window_x350 1.0
 x351_v5_t1 obj 1.0113964319881592
 x351_v5_t1 one_v5 1.0
 x351_v5_t1 teammax_t1 1.0
 x351_v5_t1 teammin_t1 -1.0
 x351_v5_t1 slots_t1 -1.0
 x351_v5_t1 window_x351 1.0
 x352_v5_t1 obj 1.0053926357476963
 x352_v5_t1 one_v5 1.0
 x352_v5_t1 teammax_t1 1.0
 x352_v5_t1 teammin_t1 -1.0
 x352_v5_t1 slots_t1 -1.0
 x352_v5_t1 window_x352 1.0
 x353_v5_t1 obj 1.0053926357476963
 x353_v5_t1 one_v5 1.0
 x353_v5_t1 teammax_t1 1.0
 x353_v5_t1 teammin_t1 -1.0
 x353_v5_t1 slots_t1 -1.0
 x353_v5_t1 window_x353 1.0
 x354_v5_t1 obj 1.0288355986405584
 x354_v5_t1 one_v5 1.0
 x354_v5_t1 teammax_t1 1.0
 x354_v5_t1 teammin_t1 -1.0
 x354_v5_t1 slots_t1 -1.0
 x354_v5_t1 window_x354 1.0
 x355_v6_t1 obj 0.8620684676051964
 x355_v6_t1 one_v6 1.0
 x355_v6_t1 teammax_t1 1.0
 x355_v6_t1 teammin_t1 -1.0
 x355_v6_t1 slots_t1 -1.0
 x355_v6_t1 window_x355 1.0
 x356_v6_t1 obj 0.862980687027025
 x356_v6_t1 one_v6 1.0
 x356_v6_t1 teammax_t1 1.0
 x356_v6_t1 teammin_t1 -1.0
 x356_v6_t1 slots_t1 -1.0
 x356_v6_t1 window_x356 1.0
 x357_v6_t1 obj 0.9281637211640708
 x357_v6_t1 one_v6 1.0
 x357_v6_t1 teammax_t1 1.0
 x357_v6_t1 teammin_t1 -1.0
 x357_v6_t1 slots_t1 -1.0
 x357_v6_t1 window_x357 1.0
 x358_v6_t1 obj 0.9290759405858993
 x358_v6_t1 one_v6 1.0
 x358_v6_t1 teammax_t1 1.0
 x358_v6_t1 teammin_t1 -1.0
 x358_v6_t1 slots_t1 -1.0
 x358_v6_t1 window_x358 1.0
 x359_v6_t1 obj 0.8805350494267737
 x359_v6_t1 one_v6 1.0
 x359_v6_t1 teammax_t1 1.0
 x359_v6_t1 teammin_t1 -1.0
 x359_v6_t1 slots_t1 -1.0
 x359_v6_t1 window_x359 1.0
 x360_v7_t1 obj 0.943531163177748
 x360_v7_t1 one_v7 1.0
 x360_v7_t1 teammax_t1 1.0
 x360_v7_t1 teammin_t1 -1.0
 x360_v7_t1 slots_t1 -1.0
 x360_v7_t1 window_x360 1.0
 x361_v7_t1 obj 0.9451581028152478
 x361_v7_t1 one_v7 1.0
 x361_v7_t1 teammax_t1 1.0
 x361_v7_t1 teammin_t1 -1.0
 x361_v7_t1 slots_t1 -1.0
 x361_v7_t1 window_x361 1.0
 x362_v7_t1 obj 1.001311884314937
 x362_v7_t1 one_v7 1.0
 x362_v7_t1 teammax_t1 1.0
 x362_v7_t1 teammin_t1 -1.0
 x362_v7_t1 slots_t1 -1.0
 x362_v7_t1 window_x362 1.0
 x363_v7_t1 obj 1.0029388239524368
 x363_v7_t1 one_v7 1.0
 x363_v7_t1 teammax_t1 1.0
 x363_v7_t1 teammin_t1 -1.0
 x363_v7_t1 slots_t1 -1.0
 x363_v7_t1 window_x363 1.0
 x364_v7_t1 obj 1.0029992232795326
 x364_v7_t1 one_v7 1.0
 x364_v7_t1 teammax_t1 1.0
 x364_v7_t1 teammin_t1 -1.0
 x364_v7_t1 slots_t1 -1.0
 x364_v7_t1 window_x364 1.0
 x365_v8_t1 obj 0.925827967522193
 x365_v8_t1 one_v8 1.0
 x365_v8_t1 teammax_t1 1.0
 x365_v8_t1 teammin_t1 -1.0
 x365_v8_t1 slots_t1 -1.0
 x365_v8_t1 window_x365 1.0
 x366_v8_t1 obj 0.9273495034796795
 x366_v8_t1 one_v8 1.0
 x366_v8_t1 teammax_t1 1.0
 x366_v8_t1 teammin_t1 -1.0
 x366_v8_t1 slots_t1 -1.0
 x366_v8_t1 window_x366 1.0
 x367_v8_t1 obj 1.3959226666543456
 x367_v8_t1 one_v8 1.0
 x367_v8_t1 teammax_t1 1.0
 x367_v8_t1 teammin_t1 -1.0
 x367_v8_t1 slots_t1 -1.0
 x367_v8_t1 window_x367 1.0
 x368_v8_t1 obj 1.397444202611832
 x368_v8_t1 one_v8 1.0
 x368_v8_t1 teammax_t1 1.0
 x368_v8_t1 teammin_t1 -1.0
 x368_v8_t1 slots_t1 -1.0
 x368_v8_t1 window_x368 1.0
 x369_v8_t1 obj 1.3959226666543456
 x369_v8_t1 one_v8 1.0
 x369_v8_t1 teammax_t1 1.0
 x369_v8_t1 teammin_t1 -1.0
 x369_v8_t1 slots_t1 -1.0
 x369_v8_t1 window_x369 1.0
 x370_v0_t2 obj 0.8581773727812656
 x370_v0_t2 one_v0 1.0
 x370_v0_t2 teammax_t2 1.0
 x370_v0_t2 teammin_t2 -1.0
 x370_v0_t2 slots_t2 -1.0
 x370_v0_t2 window_x370 1.0
 x371_v0_t2 obj 0.8873996279117267
 x371_v0_t2 one_v0 1.0
 x371_v0_t2 teammax_t2 1.0
 x371_v0_t2 teammin_t2 -1.0
 x371_v0_t2 slots_t2 -1.0
 x371_v0_t2 window_x371 1.0
 x372_v0_t2 obj 0.9010356071603652
 x372_v0_t2 one_v0 1.0
 x372_v0_t2 teammax_t2 1.0
 x372_v0_t2 teammin_t2 -1.0
 x372_v0_t2 slots_t2 -1.0
 x372_v0_t2 window_x372 1.0
 x373_v0_t2 obj 0.9564704543360008
 x373_v0_t2 one_v0 1.0
 x373_v0_t2 teammax_t2 1.0
 x373_v0_t2 teammin_t2 -1.0
 x373_v0_t2 slots_t2 -1.0
 x373_v0_t2 window_x373 1.0
 x374_v0_t2 obj 0.9302578622908262
 x374_v0_t2 one_v0 1.0
 x374_v0_t2 teammax_t2 1.0
 x374_v0_t2 teammin_t2 -1.0
 x374_v0_t2 slots_t2 -1.0
 x374_v0_t2 window_x374 1.0
 x375_v1_t2 obj 0.8537310284845444
 x375_v1_t2 one_v1 1.0
 x375_v1_t2 teammax_t2 1.0
 x375_v1_t2 teammin_t2 -1.0
 x375_v1_t2 slots_t2 -1.0
 x375_v1_t2 window_x375 1.0
 x376_v1_t2 obj 0.8849677564763293
 x376_v1_t2 one_v1 1.0
 x376_v1_t2 teammax_t2 1.0
 x376_v1_t2 teammin_t2 -1.0
 x376_v1_t2 slots_t2 -1.0
 x376_v1_t2 window_x376 1.0
 x377_v1_t2 obj 0.8983085545064513
 x377_v1_t2 one_v1 1.0
 x377_v1_t2 teammax_t2 1.0
 x377_v1_t2 teammin_t2 -1.0
 x377_v1_t2 slots_t2 -1.0
 x377_v1_t2 window_x377 1.0
 x378_v1_t2 obj 0.9295452824982364
 x378_v1_t2 one_v1 1.0
 x378_v1_t2 teammax_t2 1.0
 x378_v1_t2 teammin_t2 -1.0
 x378_v1_t2 slots_t2 -1.0
 x378_v1_t2 window_x378 1.0
 x379_v1_t2 obj 1.0310296278186324
 x379_v1_t2 one_v1 1.0
 x379_v1_t2 teammax_t2 1.0
 x379_v1_t2 teammin_t2 -1.0
 x379_v1_t2 slots_t2 -1.0
 x379_v1_t2 window_x379 1.0
 x380_v2_t2 obj 0.8855266545066983
 x380_v2_t2 one_v2 1.0
 x380_v2_t2 teammax_t2 1.0
 x380_v2_t2 teammin_t2 -1.0
 x380_v2_t2 slots_t2 -1.0
 x380_v2_t2 window_x380 1.0
 x381_v2_t2 obj 0.914727606412717
 x381_v2_t2 one_v2 1.0
 x381_v2_t2 teammax_t2 1.0
 x381_v2_t2 teammin_t2 -1.0
 x381_v2_t2 slots_t2 -1.0
 x381_v2_t2 window_x381 1.0
 x382_v2_t2 obj 0.9316749646718909
 x382_v2_t2 one_v2 1.0
 x382_v2_t2 teammax_t2 1.0
 x382_v2_t2 teammin_t2 -1.0
 x382_v2_t2 slots_t2 -1.0
 x382_v2_t2 window_x382 1.0
 x383_v2_t2 obj 0.9010128508651256
 x383_v2_t2 one_v2 1.0
 x383_v2_t2 teammax_t2 1.0
 x383_v2_t2 teammin_t2 -1.0
 x383_v2_t2 slots_t2 -1.0
 x383_v2_t2 window_x383 1.0
 x384_v2_t2 obj 0.9461580693216545
 x384_v2_t2 one_v2 1.0
 x384_v2_t2 teammax_t2 1.0
 x384_v2_t2 teammin_t2 -1.0
 x384_v2_t2 slots_t2 -1.0
 x384_v2_t2 window_x384 1.0
 x385_v3_t2 obj 0.8748941683978546
 x385_v3_t2 one_v3 1.0
 x385_v3_t2 teammax_t2 1.0
 x385_v3_t2 teammin_t2 -1.0
 x385_v3_t2 slots_t2 -1.0
 x385_v3_t2 window_x385 1.0
 x386_v3_t2 obj 0.9041560609933342
 x386_v3_t2 one_v3 1.0
 x386_v3_t2 teammax_t2 1.0
 x386_v3_t2 teammin_t2 -1.0
 x386_v3_t2 slots_t2 -1.0
 x386_v3_t2 window_x386 1.0
 x387_v3_t2 obj 0.9187071233911077
 x387_v3_t2 one_v3 1.0
 x387_v3_t2 teammax_t2 1.0
 x387_v3_t2 teammin_t2 -1.0
 x387_v3_t2 slots_t2 -1.0
 x387_v3_t2 window_x387 1.0
 x388_v3_t2 obj 0.9202233992834533
 x388_v3_t2 one_v3 1.0
 x388_v3_t2 teammax_t2 1.0
 x388_v3_t2 teammin_t2 -1.0
 x388_v3_t2 slots_t2 -1.0
 x388_v3_t2 window_x388 1.0
 x389_v3_t2 obj 0.9389281850055777
 x389_v3_t2 one_v3 1.0
 x389_v3_t2 teammax_t2 1.0
 x389_v3_t2 teammin_t2 -1.0
 x389_v3_t2 slots_t2 -1.0
 x389_v3_t2 window_x389 1.0
 x390_v4_t2 obj 1.1723057654848885
 x390_v4_t2 one_v4 1.0
 x390_v4_t2 teammax_t2 1.0
 x390_v4_t2 teammin_t2 -1.0
 x390_v4_t2 slots_t2 -1.0
 x390_v4_t2 window_x390 1.0
 x391_v4_t2 obj 1.6516967455577038
 x391_v4_t2 one_v4 1.0
 x391_v4_t2 teammax_t2 1.0
 x391_v4_t2 teammin_t2 -1.0
 x391_v4_t2 slots_t2 -1.0
 x391_v4_t2 window_x391 1.0
 x392_v4_t2 obj 1.2004826448041621
 x392_v4_t2 one_v4 1.0
 x392_v4_t2 teammax_t2 1.0
 x392_v4_t2 teammin_t2 -1.0
 x392_v4_t2 slots_t2 -1.0
 x392_v4_t2 window_x392 1.0
 x393_v4_t2 obj 1.3147113591233235
 x393_v4_t2 one_v4 1.0
 x393_v4_t2 teammax_t2 1.0
 x393_v4_t2 teammin_t2 -1.0
 x393_v4_t2 slots_t2 -1.0
 x393_v4_t2 window_x393 1.0
 x394_v4_t2 obj 1.6815403447344015
 x394_v4_t2 one_v4 1.0
 x394_v4_t2 teammax_t2 1.0
 x394_v4_t2 teammin_t2 -1.0
 x394_v4_t2 slots_t2 -1.0
 x394_v4_t2 window_x394 1.0
 x395_v5_t2 obj 0.9394245600348238
 x395_v5_t2 one_v5 1.0
 x395_v5_t2 teammax_t2 1.0
 x395_v5_t2 teammin_t2 -1.0
 x395_v5_t2 slots_t2 -1.0
 x395_v5_t2 window_x395 1.0
 x396_v5_t2 obj 0.9655115124596627
 x396_v5_t2 one_v5 1.0
 x396_v5_t2 teammax_t2 1.0
 x396_v5_t2 teammin_t2 -1.0
 x396_v5_t2 slots_t2 -1.0
 x396_v5_t2 window_x396 1.0
 x397_v5_t2 obj 0.9663014431159715
 x397_v5_t2 one_v5 1.0
 x397_v5_t2 teammax_t2 1.0
 x397_v5_t2 teammin_t2 -1.0
 x397_v5_t2 slots_t2 -1.0
 x397_v5_t2 window_x397 1.0
 x398_v5_t2 obj 0.9727592407253527
 x398_v5_t2 one_v5 1.0
 x398_v5_t2 teammax_t2 1.0
 x398_v5_t2 teammin_t2 -1.0
 x398_v5_t2 slots_t2 -1.0
 x398_v5_t2 window_x398 1.0
 x399_v5_t2 obj 0.9667554444848899
 x399_v5_t2 one_v5 1.0
 x399_v5_t2 teammax_t2 1.0
 x399_v5_t2 teammin_t2 -1.0
 x399_v5_t2 slots_t2 -1.0
 x399_v5_t2 window_x399 1.0
 x400_v6_t2 obj 0.8031898307193285
 x400_v6_t2 one_v6 1.0
 x400_v6_t2 teammax_t2 1.0
 x400_v6_t2 teammin_t2 -1.0
 x400_v6_t2 slots_t2 -1.0
 x400_v6_t2 window_x400 1.0
 x401_v6_t2 obj 0.8041020501411572
 x401_v6_t2 one_v6 1.0
 x401_v6_t2 teammax_t2 1.0
 x401_v6_t2 teammin_t2 -1.0
 x401_v6_t2 slots_t2 -1.0
 x401_v6_t2 window_x401 1.0
 x402_v6_t2 obj 0.7420648807067558
 x402_v6_t2 one_v6 1.0
 x402_v6_t2 teammax_t2 1.0
 x402_v6_t2 teammin_t2 -1.0
 x402_v6_t2 slots_t2 -1.0
 x402_v6_t2 window_x402 1.0
 x403_v6_t2 obj 0.7429771001285845
 x403_v6_t2 one_v6 1.0
 x403_v6_t2 teammax_t2 1.0
 x403_v6_t2 teammin_t2 -1.0
 x403_v6_t2 slots_t2 -1.0
 x403_v6_t2 window_x403 1.0
 x404_v6_t2 obj 0.8313213381862977
 x404_v6_t2 one_v6 1.0
 x404_v6_t2 teammax_t2 1.0
 x404_v6_t2 teammin_t2 -1.0
 x404_v6_t2 slots_t2 -1.0
 x404_v6_t2 window_x404 1.0
 x405_v7_t2 obj 0.8136042656677998
 x405_v7_t2 one_v7 1.0
 x405_v7_t2 teammax_t2 1.0
 x405_v7_t2 teammin_t2 -1.0
 x405_v7_t2 slots_t2 -1.0
 x405_v7_t2 window_x405 1.0
 x406_v7_t2 obj 0.8713849868049888
 x406_v7_t2 one_v7 1.0
 x406_v7_t2 teammax_t2 1.0
 x406_v7_t2 teammin_t2 -1.0
 x406_v7_t2 slots_t2 -1.0
 x406_v7_t2 window_x406 1.0
 x407_v7_t2 obj 0.8429917925878866
 x407_v7_t2 one_v7 1.0
 x407_v7_t2 teammax_t2 1.0
 x407_v7_t2 teammin_t2 -1.0
 x407_v7_t2 slots_t2 -1.0
 x407_v7_t2 window_x407 1.0
 x408_v7_t2 obj 0.8576016577851693
 x408_v7_t2 one_v7 1.0
 x408_v7_t2 teammax_t2 1.0
 x408_v7_t2 teammin_t2 -1.0
 x408_v7_t2 slots_t2 -1.0
 x408_v7_t2 window_x408 1.0
 x409_v7_t2 obj 0.9007725137250755
 x409_v7_t2 one_v7 1.0
 x409_v7_t2 teammax_t2 1.0
 x409_v7_t2 teammin_t2 -1.0
 x409_v7_t2 slots_t2 -1.0
 x409_v7_t2 window_x409 1.0
 x410_v8_t2 obj 0.7880503810402858
 x410_v8_t2 one_v8 1.0
 x410_v8_t2 teammax_t2 1.0
 x410_v8_t2 teammin_t2 -1.0
 x410_v8_t2 slots_t2 -1.0
 x410_v8_t2 window_x410 1.0
 x411_v8_t2 obj 0.8180707082164205
 x411_v8_t2 one_v8 1.0
 x411_v8_t2 teammax_t2 1.0
 x411_v8_t2 teammin_t2 -1.0
 x411_v8_t2 slots_t2 -1.0
 x411_v8_t2 window_x411 1.0
 x412_v8_t2 obj 1.2581450801724383
 x412_v8_t2 one_v8 1.0
 x412_v8_t2 teammax_t2 1.0
 x412_v8_t2 teammin_t2 -1.0
 x412_v8_t2 slots_t2 -1.0
 x412_v8_t2 window_x412 1.0
 x413_v8_t2 obj 1.2581450801724383
 x413_v8_t2 one_v8 1.0
 x413_v8_t2 teammax_t2 1.0
 x413_v8_t2 teammin_t2 -1.0
 x413_v8_t2 slots_t2 -1.0
 x413_v8_t2 window_x413 1.0
 x414_v8_t2 obj 1.2581450801724383
 x414_v8_t2 one_v8 1.0
 x414_v8_t2 teammax_t2 1.0
 x414_v8_t2 teammin_t2 -1.0
 x414_v8_t2 slots_t2 -1.0
 x414_v8_t2 window_x414 1.0
 x415_v0_t3 obj 0.7822542251822908
 x415_v0_t3 one_v0 1.0
 x415_v0_t3 teammax_t3 1.0
 x415_v0_t3 teammin_t3 -1.0
 x415_v0_t3 slots_t3 -1.0
 x415_v0_t3 window_x415 1.0
 x416_v0_t3 obj 0.8159205770117448
 x416_v0_t3 one_v0 1.0
 x416_v0_t3 teammax_t3 1.0
 x416_v0_t3 teammin_t3 -1.0
 x416_v0_t3 slots_t3 -1.0
 x416_v0_t3 window_x416 1.0
 x417_v0_t3 obj 0.8251124595613903
 x417_v0_t3 one_v0 1.0
 x417_v0_t3 teammax_t3 1.0
 x417_v0_t3 teammin_t3 -1.0
 x417_v0_t3 slots_t3 -1.0
 x417_v0_t3 window_x417 1.0
 x418_v0_t3 obj 0.880547306737026
 x418_v0_t3 one_v0 1.0
 x418_v0_t3 teammax_t3 1.0
 x418_v0_t3 teammin_t3 -1.0
 x418_v0_t3 slots_t3 -1.0
 x418_v0_t3 window_x418 1.0
 x419_v0_t3 obj 0.8587788113908444
 x419_v0_t3 one_v0 1.0
 x419_v0_t3 teammax_t3 1.0
 x419_v0_t3 teammin_t3 -1.0
 x419_v0_t3 slots_t3 -1.0
 x419_v0_t3 window_x419 1.0
 x420_v1_t3 obj 0.9818215996513326
 x420_v1_t3 one_v1 1.0
 x420_v1_t3 teammax_t3 1.0
 x420_v1_t3 teammin_t3 -1.0
 x420_v1_t3 slots_t3 -1.0
 x420_v1_t3 window_x420 1.0
 x421_v1_t3 obj 1.0466048328064579
 x421_v1_t3 one_v1 1.0
 x421_v1_t3 teammax_t3 1.0
 x421_v1_t3 teammin_t3 -1.0
 x421_v1_t3 slots_t3 -1.0
 x421_v1_t3 window_x421 1.0
 x422_v1_t3 obj 0.995637556508014
 x422_v1_t3 one_v1 1.0
 x422_v1_t3 teammax_t3 1.0
 x422_v1_t3 teammin_t3 -1.0
 x422_v1_t3 slots_t3 -1.0
 x422_v1_t3 window_x422 1.0
 x423_v1_t3 obj 1.0613412759899903
 x423_v1_t3 one_v1 1.0
 x423_v1_t3 teammax_t3 1.0
 x423_v1_t3 teammin_t3 -1.0
 x423_v1_t3 slots_t3 -1.0
 x423_v1_t3 window_x423 1.0
 x424_v1_t3 obj 1.015628458101214
 x424_v1_t3 one_v1 1.0
 x424_v1_t3 teammax_t3 1.0
 x424_v1_t3 teammin_t3 -1.0
 x424_v1_t3 slots_t3 -1.0
 x424_v1_t3 window_x424 1.0
 x425_v2_t3 obj 0.8096821855816881
 x425_v2_t3 one_v2 1.0
 x425_v2_t3 teammax_t3 1.0
 x425_v2_t3 teammin_t3 -1.0
 x425_v2_t3 slots_t3 -1.0
 x425_v2_t3 window_x425 1.0
 x426_v2_t3 obj 0.8433088673348489
 x426_v2_t3 one_v2 1.0
 x426_v2_t3 teammax_t3 1.0
 x426_v2_t3 teammin_t3 -1.0
 x426_v2_t3 slots_t3 -1.0
 x426_v2_t3 window_x426 1.0
 x427_v2_t3 obj 0.8251063387690338
 x427_v2_t3 one_v2 1.0
 x427_v2_t3 teammax_t3 1.0
 x427_v2_t3 teammin_t3 -1.0
 x427_v2_t3 slots_t3 -1.0
 x427_v2_t3 window_x427 1.0
 x428_v2_t3 obj 0.8621311779824659
 x428_v2_t3 one_v2 1.0
 x428_v2_t3 teammax_t3 1.0
 x428_v2_t3 teammin_t3 -1.0
 x428_v2_t3 slots_t3 -1.0
 x428_v2_t3 window_x428 1.0
 x429_v2_t3 obj 0.8851738424479272
 x429_v2_t3 one_v2 1.0
 x429_v2_t3 teammax_t3 1.0
 x429_v2_t3 teammin_t3 -1.0
 x429_v2_t3 slots_t3 -1.0
 x429_v2_t3 window_x429 1.0
 x430_v3_t3 obj 0.798824628725914
 x430_v3_t3 one_v3 1.0
 x430_v3_t3 teammax_t3 1.0
 x430_v3_t3 teammin_t3 -1.0
 x430_v3_t3 slots_t3 -1.0
 x430_v3_t3 window_x430 1.0
 x431_v3_t3 obj 0.8325647919760577
 x431_v3_t3 one_v3 1.0
 x431_v3_t3 teammax_t3 1.0
 x431_v3_t3 teammin_t3 -1.0
 x431_v3_t3 slots_t3 -1.0
 x431_v3_t3 window_x431 1.0
 x432_v3_t3 obj 0.844438918208946
 x432_v3_t3 one_v3 1.0
 x432_v3_t3 teammax_t3 1.0
 x432_v3_t3 teammin_t3 -1.0
 x432_v3_t3 slots_t3 -1.0
 x432_v3_t3 window_x432 1.0
 x433_v3_t3 obj 0.8459551941012915
 x433_v3_t3 one_v3 1.0
 x433_v3_t3 teammax_t3 1.0
 x433_v3_t3 teammin_t3 -1.0
 x433_v3_t3 slots_t3 -1.0
 x433_v3_t3 window_x433 1.0
 x434_v3_t3 obj 0.8719813979800352
 x434_v3_t3 one_v3 1.0
 x434_v3_t3 teammax_t3 1.0
 x434_v3_t3 teammin_t3 -1.0
 x434_v3_t3 slots_t3 -1.0
 x434_v3_t3 window_x434 1.0
 x435_v4_t3 obj 1.573478803301426
 x435_v4_t3 one_v4 1.0
 x435_v4_t3 teammax_t3 1.0
 x435_v4_t3 teammin_t3 -1.0
 x435_v4_t3 slots_t3 -1.0
 x435_v4_t3 window_x435 1.0
 x436_v4_t3 obj 1.1234361005605056
 x436_v4_t3 one_v4 1.0
 x436_v4_t3 teammax_t3 1.0
 x436_v4_t3 teammin_t3 -1.0
 x436_v4_t3 slots_t3 -1.0
 x436_v4_t3 window_x436 1.0
 x437_v4_t3 obj 1.60830219902277
 x437_v4_t3 one_v4 1.0
 x437_v4_t3 teammax_t3 1.0
 x437_v4_t3 teammin_t3 -1.0
 x437_v4_t3 slots_t3 -1.0
 x437_v4_t3 window_x437 1.0
 x438_v4_t3 obj 1.1570880982692289
 x438_v4_t3 one_v4 1.0
 x438_v4_t3 teammax_t3 1.0
 x438_v4_t3 teammin_t3 -1.0
 x438_v4_t3 slots_t3 -1.0
 x438_v4_t3 window_x438 1.0
 x439_v4_t3 obj 1.573478803301426
 x439_v4_t3 one_v4 1.0
 x439_v4_t3 teammax_t3 1.0
 x439_v4_t3 teammin_t3 -1.0
 x439_v4_t3 slots_t3 -1.0
 x439_v4_t3 window_x439 1.0
 x440_v5_t3 obj 0.8781475555848308
 x440_v5_t3 one_v5 1.0
 x440_v5_t3 teammax_t3 1.0
 x440_v5_t3 teammin_t3 -1.0
 x440_v5_t3 slots_t3 -1.0
 x440_v5_t3 window_x440 1.0
 x441_v5_t3 obj 0.8789374862411397
 x441_v5_t3 one_v5 1.0
 x441_v5_t3 teammax_t3 1.0
 x441_v5_t3 teammin_t3 -1.0
 x441_v5_t3 slots_t3 -1.0
 x441_v5_t3 window_x441 1.0
 x442_v5_t3 obj 0.9185479971694147
 x442_v5_t3 one_v5 1.0
 x442_v5_t3 teammax_t3 1.0
 x442_v5_t3 teammin_t3 -1.0
 x442_v5_t3 slots_t3 -1.0
 x442_v5_t3 window_x442 1.0
 x443_v5_t3 obj 0.9193379278257235
 x443_v5_t3 one_v5 1.0
 x443_v5_t3 teammax_t3 1.0
 x443_v5_t3 teammin_t3 -1.0
 x443_v5_t3 slots_t3 -1.0
 x443_v5_t3 window_x443 1.0
 x444_v5_t3 obj 0.8752933809867027
 x444_v5_t3 one_v5 1.0
 x444_v5_t3 teammax_t3 1.0
 x444_v5_t3 teammin_t3 -1.0
 x444_v5_t3 slots_t3 -1.0
 x444_v5_t3 window_x444 1.0
 x445_v6_t3 obj 0.6628475812583645
 x445_v6_t3 one_v6 1.0
 x445_v6_t3 teammax_t3 1.0
 x445_v6_t3 teammin_t3 -1.0
 x445_v6_t3 slots_t3 -1.0
 x445_v6_t3 window_x445 1.0
 x446_v6_t3 obj 0.663759800680193
 x446_v6_t3 one_v6 1.0
 x446_v6_t3 teammax_t3 1.0
 x446_v6_t3 teammin_t3 -1.0
 x446_v6_t3 slots_t3 -1.0
 x446_v6_t3 window_x446 1.0
 x447_v6_t3 obj 0.7533228846579272
 x447_v6_t3 one_v6 1.0
 x447_v6_t3 teammax_t3 1.0
 x447_v6_t3 teammin_t3 -1.0
 x447_v6_t3 slots_t3 -1.0
 x447_v6_t3 window_x447 1.0
 x448_v6_t3 obj 0.7548356963593434
 x448_v6_t3 one_v6 1.0
 x448_v6_t3 teammax_t3 1.0
 x448_v6_t3 teammin_t3 -1.0
 x448_v6_t3 slots_t3 -1.0
 x448_v6_t3 window_x448 1.0
 x449_v6_t3 obj 0.6981748565452606
 x449_v6_t3 one_v6 1.0
 x449_v6_t3 teammax_t3 1.0
 x449_v6_t3 teammin_t3 -1.0
 x449_v6_t3 slots_t3 -1.0
 x449_v6_t3 window_x449 1.0
 x450_v7_t3 obj 0.7370707238401633
 x450_v7_t3 one_v7 1.0
 x450_v7_t3 teammax_t3 1.0
 x450_v7_t3 teammin_t3 -1.0
 x450_v7_t3 slots_t3 -1.0
 x450_v7_t3 window_x450 1.0
 x451_v7_t3 obj 0.7948514449773524
 x451_v7_t3 one_v7 1.0
 x451_v7_t3 teammax_t3 1.0
 x451_v7_t3 teammin_t3 -1.0
 x451_v7_t3 slots_t3 -1.0
 x451_v7_t3 window_x451 1.0
 x452_v7_t3 obj 0.7710448386808614
 x452_v7_t3 one_v7 1.0
 x452_v7_t3 teammax_t3 1.0
 x452_v7_t3 teammin_t3 -1.0
 x452_v7_t3 slots_t3 -1.0
 x452_v7_t3 window_x452 1.0
 x453_v7_t3 obj 0.7806663859374358
 x453_v7_t3 one_v7 1.0
 x453_v7_t3 teammax_t3 1.0
 x453_v7_t3 teammin_t3 -1.0
 x453_v7_t3 slots_t3 -1.0
 x453_v7_t3 window_x453 1.0
 x454_v7_t3 obj 0.8288255598180503
 x454_v7_t3 one_v7 1.0
 x454_v7_t3 teammax_t3 1.0
 x454_v7_t3 teammin_t3 -1.0
 x454_v7_t3 slots_t3 -1.0
 x454_v7_t3 window_x454 1.0
 x455_v8_t3 obj 0.7091797336179086
 x455_v8_t3 one_v8 1.0
 x455_v8_t3 teammax_t3 1.0
 x455_v8_t3 teammin_t3 -1.0
 x455_v8_t3 slots_t3 -1.0
 x455_v8_t3 window_x455 1.0
 x456_v8_t3 obj 0.7443322256805042
 x456_v8_t3 one_v8 1.0
 x456_v8_t3 teammax_t3 1.0
 x456_v8_t3 teammin_t3 -1.0
 x456_v8_t3 slots_t3 -1.0
 x456_v8_t3 window_x456 1.0
 x457_v8_t3 obj 1.1792744327500613
 x457_v8_t3 one_v8 1.0
 x457_v8_t3 teammax_t3 1.0
 x457_v8_t3 teammin_t3 -1.0
 x457_v8_t3 slots_t3 -1.0
 x457_v8_t3 window_x457 1.0
 x458_v8_t3 obj 1.1792744327500613
 x458_v8_t3 one_v8 1.0
 x458_v8_t3 teammax_t3 1.0
 x458_v8_t3 teammin_t3 -1.0
 x458_v8_t3 slots_t3 -1.0
 x458_v8_t3 window_x458 1.0
 x459_v8_t3 obj 1.1792744327500613
 x459_v8_t3 one_v8 1.0
 x459_v8_t3 teammax_t3 1.0
 x459_v8_t3 teammin_t3 -1.0
 x459_v8_t3 slots_t3 -1.0
 x459_v8_t3 window_x459 1.0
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
