NAME cluttered-20-weighted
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
 L one_v11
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.0921463008718866
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v1_t0 obj 1.3010046986294954
 x1_v1_t0 one_v1 1.0
 x1_v1_t0 teammax_t0 1.0
 x1_v1_t0 teammin_t0 -1.0
 x1_v1_t0 slots_t0 -1.0
 x1_v1_t0 window_x1 1.0
 x2_v1_t0 obj 1.4563773290156048
 x2_v1_t0 one_v1 1.0
 x2_v1_t0 teammax_t0 1.0
 x2_v1_t0 teammin_t0 -1.0
 x2_v1_t0 slots_t0 -1.0
 x2_v1_t0 window_x2 1.0
 x3_v1_t0 obj 1.340130614373572
 x3_v1_t0 one_v1 1.0
 x3_v1_t0 teammax_t0 1.0
 x3_v1_t0 teammin_t0 -1.0
 x3_v1_t0 slots_t0 -1.0
 x3_v1_t0 window_x3 1.0
 x4_v1_t0 obj 1.3189596433928457
 x4_v1_t0 one_v1 1.0
 x4_v1_t0 teammax_t0 1.0
 x4_v1_t0 teammin_t0 -1.0
 x4_v1_t0 slots_t0 -1.0
 x4_v1_t0 window_x4 1.0
 x5_v1_t0 obj 1.3066001158323557
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x6_v1_t0 obj 1.3382587549456493
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v2_t0 obj 1.248022788191737
 x7_v2_t0 one_v2 1.0
 x7_v2_t0 teammax_t0 1.0
 x7_v2_t0 teammin_t0 -1.0
 x7_v2_t0 slots_t0 -1.0
 x7_v2_t0 window_x7 1.0
 x8_v2_t0 obj 1.2992993327293032
 x8_v2_t0 one_v2 1.0
 x8_v2_t0 teammax_t0 1.0
 x8_v2_t0 teammin_t0 -1.0
 x8_v2_t0 slots_t0 -1.0
 x8_v2_t0 window_x8 1.0
 x9_v2_t0 obj 1.2621706851910828
 x9_v2_t0 one_v2 1.0
 x9_v2_t0 teammax_t0 1.0
 x9_v2_t0 teammin_t0 -1.0
 x9_v2_t0 slots_t0 -1.0
 x9_v2_t0 window_x9 1.0
 x10_v2_t0 obj 1.2639319109374072
 x10_v2_t0 one_v2 1.0
 x10_v2_t0 teammax_t0 1.0
 x10_v2_t0 teammin_t0 -1.0
 x10_v2_t0 slots_t0 -1.0
 x10_v2_t0 window_x10 1.0
 x11_v2_t0 obj 1.280720277599833
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x12_v2_t0 obj 1.3172390710836122
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x13_v3_t0 obj 1.1763653618567746
 x13_v3_t0 one_v3 1.0
 x13_v3_t0 teammax_t0 1.0
 x13_v3_t0 teammin_t0 -1.0
 x13_v3_t0 slots_t0 -1.0
 x13_v3_t0 window_x13 1.0
 x14_v3_t0 obj 1.197124649616657
 x14_v3_t0 one_v3 1.0
 x14_v3_t0 teammax_t0 1.0
 x14_v3_t0 teammin_t0 -1.0
 x14_v3_t0 slots_t0 -1.0
 x14_v3_t0 window_x14 1.0
 x15_v3_t0 obj 1.2362169854926064
 x15_v3_t0 one_v3 1.0
 x15_v3_t0 teammax_t0 1.0
 x15_v3_t0 teammin_t0 -1.0
 x15_v3_t0 slots_t0 -1.0
 x15_v3_t0 window_x15 1.0
 x16_v3_t0 obj 1.1964978212853479
 x16_v3_t0 one_v3 1.0
 x16_v3_t0 teammax_t0 1.0
 x16_v3_t0 teammin_t0 -1.0
 x16_v3_t0 slots_t0 -1.0
 x16_v3_t0 window_x16 1.0
 x17_v3_t0 obj 1.2231462044736279
 x17_v3_t0 one_v3 1.0
 x17_v3_t0 teammax_t0 1.0
 x17_v3_t0 teammin_t0 -1.0
 x17_v3_t0 slots_t0 -1.0
 x17_v3_t0 window_x17 1.0
 x18_v3_t0 obj 1.4319431247545933
 x18_v3_t0 one_v3 1.0
 x18_v3_t0 teammax_t0 1.0
 x18_v3_t0 teammin_t0 -1.0
 x18_v3_t0 slots_t0 -1.0
 x18_v3_t0 window_x18 1.0
 x19_v4_t0 obj 1.040519446084823
 x19_v4_t0 one_v4 1.0
 x19_v4_t0 teammax_t0 1.0
 x19_v4_t0 teammin_t0 -1.0
 x19_v4_t0 slots_t0 -1.0
 x19_v4_t0 window_x19 1.0
 x20_v4_t0 obj 1.213921791348935
 x20_v4_t0 one_v4 1.0
 x20_v4_t0 teammax_t0 1.0
 x20_v4_t0 teammin_t0 -1.0
 x20_v4_t0 slots_t0 -1.0
 x20_v4_t0 window_x20 1.0
 x21_v4_t0 obj 1.0907164715610387
 x21_v4_t0 one_v4 1.0
 x21_v4_t0 teammax_t0 1.0
 x21_v4_t0 teammin_t0 -1.0
 x21_v4_t0 slots_t0 -1.0
 x21_v4_t0 window_x21 1.0
 x22_v4_t0 obj 1.0522642195576326
 x22_v4_t0 one_v4 1.0
 x22_v4_t0 teammax_t0 1.0
 x22_v4_t0 teammin_t0 -1.0
 x22_v4_t0 slots_t0 -1.0
 x22_v4_t0 window_x22 1.0
 x23_v4_t0 obj 1.1090489149555185
 x23_v4_t0 one_v4 1.0
 x23_v4_t0 teammax_t0 1.0
 x23_v4_t0 teammin_t0 -1.0
 x23_v4_t0 slots_t0 -1.0
 x23_v4_t0 window_x23 1.0
 x24_v5_t0 obj 1.1828242380777874
 x24_v5_t0 one_v5 1.0
 x24_v5_t0 teammax_t0 1.0
 x24_v5_t0 teammin_t0 -1.0
 x24_v5_t0 slots_t0 -1.0
 x24_v5_t0 window_x24 1.0
 x25_v5_t0 obj 1.2379612515852632
 x25_v5_t0 one_v5 1.0
 x25_v5_t0 teammax_t0 1.0
 x25_v5_t0 teammin_t0 -1.0
 x25_v5_t0 slots_t0 -1.0
 x25_v5_t0 window_x25 1.0
 x26_v5_t0 obj 1.2122690643092704
 x26_v5_t0 one_v5 1.0
 x26_v5_t0 teammax_t0 1.0
 x26_v5_t0 teammin_t0 -1.0
 x26_v5_t0 slots_t0 -1.0
 x26_v5_t0 window_x26 1.0
 x27_v5_t0 obj 1.185691286555079
 x27_v5_t0 one_v5 1.0
 x27_v5_t0 teammax_t0 1.0
 x27_v5_t0 teammin_t0 -1.0
 x27_v5_t0 slots_t0 -1.0
 x27_v5_t0 window_x27 1.0
 x28_v6_t0 obj 0.9294922515098571
 x28_v6_t0 one_v6 1.0
 x28_v6_t0 teammax_t0 1.0
 x28_v6_t0 teammin_t0 -1.0
 x28_v6_t0 slots_t0 -1.0
 x28_v6_t0 window_x28 1.0
 x29_v6_t0 obj 1.0001613666163782
 x29_v6_t0 one_v6 1.0
 x29_v6_t0 teammax_t0 1.0
 x29_v6_t0 teammin_t0 -1.0
 x29_v6_t0 slots_t0 -1.0
 x29_v6_t0 window_x29 1.0
 x30_v6_t0 obj 1.0292199302477187
 x30_v6_t0 one_v6 1.0
 x30_v6_t0 teammax_t0 1.0
 x30_v6_t0 teammin_t0 -1.0
 x30_v6_t0 slots_t0 -1.0
 x30_v6_t0 window_x30 1.0
 x31_v7_t0 obj 1.272275927844627
 x31_v7_t0 one_v7 1.0
 x31_v7_t0 teammax_t0 1.0
 x31_v7_t0 teammin_t0 -1.0
 x31_v7_t0 slots_t0 -1.0
 x31_v7_t0 window_x31 1.0
 x32_v7_t0 obj 1.1570014572342595
 x32_v7_t0 one_v7 1.0
 x32_v7_t0 teammax_t0 1.0
 x32_v7_t0 teammin_t0 -1.0
 x32_v7_t0 slots_t0 -1.0
 x32_v7_t0 window_x32 1.0
 x33_v7_t0 obj 1.1309891423479166
 x33_v7_t0 one_v7 1.0
 x33_v7_t0 teammax_t0 1.0
 x33_v7_t0 teammin_t0 -1.0
 x33_v7_t0 slots_t0 -1.0
 x33_v7_t0 window_x33 1.0
 x34_v7_t0 obj 1.1974631329805976
 x34_v7_t0 one_v7 1.0
 x34_v7_t0 teammax_t0 1.0
 x34_v7_t0 teammin_t0 -1.0
 x34_v7_t0 slots_t0 -1.0
 x34_v7_t0 window_x34 1.0
 x35_v7_t0 obj 1.1845856409423372
 x35_v7_t0 one_v7 1.0
 x35_v7_t0 teammax_t0 1.0
 x35_v7_t0 teammin_t0 -1.0
 x35_v7_t0 slots_t0 -1.0
 x35_v7_t0 window_x35 1.0
 x36_v7_t0 obj 1.2636020023232182
 x36_v7_t0 one_v7 1.0
 x36_v7_t0 teammax_t0 1.0
 x36_v7_t0 teammin_t0 -1.0
 x36_v7_t0 slots_t0 -1.0
 x36_v7_t0 window_x36 1.0
 x37_v7_t0 obj 1.1954684402124909
 x37_v7_t0 one_v7 1.0
 x37_v7_t0 teammax_t0 1.0
 x37_v7_t0 teammin_t0 -1.0
 x37_v7_t0 slots_t0 -1.0
 x37_v7_t0 window_x37 1.0
 x38_v8_t0 obj 0.9238122936400841
 x38_v8_t0 one_v8 1.0
 x38_v8_t0 teammax_t0 1.0
 x38_v8_t0 teammin_t0 -1.0
 x38_v8_t0 slots_t0 -1.0
 x38_v8_t0 window_x38 1.0
 x39_v8_t0 obj 0.9688333964228946
 x39_v8_t0 one_v8 1.0
 x39_v8_t0 teammax_t0 1.0
 x39_v8_t0 teammin_t0 -1.0
 x39_v8_t0 slots_t0 -1.0
 x39_v8_t0 window_x39 1.0
 x40_v8_t0 obj 0.939346590552871
 x40_v8_t0 one_v8 1.0
 x40_v8_t0 teammax_t0 1.0
 x40_v8_t0 teammin_t0 -1.0
 x40_v8_t0 slots_t0 -1.0
 x40_v8_t0 window_x40 1.0
 x41_v8_t0 obj 0.9441933578810326
 x41_v8_t0 one_v8 1.0
 x41_v8_t0 teammax_t0 1.0
 x41_v8_t0 teammin_t0 -1.0
 x41_v8_t0 slots_t0 -1.0
 x41_v8_t0 window_x41 1.0
 x42_v8_t0 obj 1.0038504722726558
 x42_v8_t0 one_v8 1.0
 x42_v8_t0 teammax_t0 1.0
 x42_v8_t0 teammin_t0 -1.0
 x42_v8_t0 slots_t0 -1.0
 x42_v8_t0 window_x42 1.0
 x43_v8_t0 obj 1.0406497512400124
 x43_v8_t0 one_v8 1.0
 x43_v8_t0 teammax_t0 1.0
 x43_v8_t0 teammin_t0 -1.0
 x43_v8_t0 slots_t0 -1.0
 x43_v8_t0 window_x43 1.0
 x44_v9_t0 obj 1.0203684252280576
 x44_v9_t0 one_v9 1.0
 x44_v9_t0 teammax_t0 1.0
 x44_v9_t0 teammin_t0 -1.0
 x44_v9_t0 slots_t0 -1.0
 x44_v9_t0 window_x44 1.0
 x45_v9_t0 obj 1.1368013530641323
 x45_v9_t0 one_v9 1.0
 x45_v9_t0 teammax_t0 1.0
 x45_v9_t0 teammin_t0 -1.0
 x45_v9_t0 slots_t0 -1.0
 x45_v9_t0 window_x45 1.0
 x46_v9_t0 obj 1.0453910357479124
 x46_v9_t0 one_v9 1.0
 x46_v9_t0 teammax_t0 1.0
 x46_v9_t0 teammin_t0 -1.0
 x46_v9_t0 slots_t0 -1.0
 x46_v9_t0 window_x46 1.0
 x47_v9_t0 obj 1.046015486619485
 x47_v9_t0 one_v9 1.0
 x47_v9_t0 teammax_t0 1.0
 x47_v9_t0 teammin_t0 -1.0
 x47_v9_t0 slots_t0 -1.0
 x47_v9_t0 window_x47 1.0
 x48_v9_t0 obj 1.079577189730039
 x48_v9_t0 one_v9 1.0
 x48_v9_t0 teammax_t0 1.0
 x48_v9_t0 teammin_t0 -1.0
 x48_v9_t0 slots_t0 -1.0
 x48_v9_t0 window_x48 1.0
 x49_v9_t0 obj 1.2687546832796675
 x49_v9_t0 one_v9 1.0
 x49_v9_t0 teammax_t0 1.0
 x49_v9_t0 teammin_t0 -1.0
 x49_v9_t0 slots_t0 -1.0
 x49_v9_t0 window_x49 1.0
 x50_v10_t0 obj 1.449226103414449
 x50_v10_t0 one_v10 1.0
 x50_v10_t0 teammax_t0 1.0
 x50_v10_t0 teammin_t0 -1.0
 x50_v10_t0 slots_t0 -1.0
 x50_v10_t0 window_x50 1.0
 x51_v10_t0 obj 1.4916091324507388
 x51_v10_t0 one_v10 1.0
 x51_v10_t0 teammax_t0 1.0
 x51_v10_t0 teammin_t0 -1.0
 x51_v10_t0 slots_t0 -1.0
 x51_v10_t0 window_x51 1.0
 x52_v10_t0 obj 1.461193379169512
 x52_v10_t0 one_v10 1.0
 x52_v10_t0 teammax_t0 1.0
 x52_v10_t0 teammin_t0 -1.0
 x52_v10_t0 slots_t0 -1.0
 x52_v10_t0 window_x52 1.0
 x53_v10_t0 obj 1.466581000774089
 x53_v10_t0 one_v10 1.0
 x53_v10_t0 teammax_t0 1.0
 x53_v10_t0 teammin_t0 -1.0
 x53_v10_t0 slots_t0 -1.0
 x53_v10_t0 window_x53 1.0
 x54_v10_t0 obj 1.5143545924472992
 x54_v10_t0 one_v10 1.0
 x54_v10_t0 teammax_t0 1.0
 x54_v10_t0 teammin_t0 -1.0
 x54_v10_t0 slots_t0 -1.0
 x54_v10_t0 window_x54 1.0
 x55_v11_t0 obj 1.4024025663342057
 x55_v11_t0 one_v11 1.0
 x55_v11_t0 teammax_t0 1.0
 x55_v11_t0 teammin_t0 -1.0
 x55_v11_t0 slots_t0 -1.0
 x55_v11_t0 window_x55 1.0
 x56_v11_t0 obj 1.3934722738350591
 x56_v11_t0 one_v11 1.0
 x56_v11_t0 teammax_t0 1.0
 x56_v11_t0 teammin_t0 -1.0
 x56_v11_t0 slots_t0 -1.0
 x56_v11_t0 window_x56 1.0
 x57_v11_t0 obj 1.4477877549483829
 x57_v11_t0 one_v11 1.0
 x57_v11_t0 teammax_t0 1.0
 x57_v11_t0 teammin_t0 -1.0
 x57_v11_t0 slots_t0 -1.0
 x57_v11_t0 window_x57 1.0
 x58_v11_t0 obj 1.4387819176225343
 x58_v11_t0 one_v11 1.0
 x58_v11_t0 teammax_t0 1.0
 x58_v11_t0 teammin_t0 -1.0
 x58_v11_t0 slots_t0 -1.0
 x58_v11_t0 window_x58 1.0
 x59_v11_t0 obj 1.4153540245828966
 x59_v11_t0 one_v11 1.0
 x59_v11_t0 teammax_t0 1.0
 x59_v11_t0 teammin_t0 -1.0
 x59_v11_t0 slots_t0 -1.0
 x59_v11_t0 window_x59 1.0
 x60_v0_t1 obj 1.1672101252719438
 x60_v0_t1 one_v0 1.0
 x60_v0_t1 teammax_t1 1.0
 x60_v0_t1 teammin_t1 -1.0
 x60_v0_t1 slots_t1 -1.0
 x60_v0_t1 window_x60 1.0
 x61_v0_t1 obj 1.1983207324477698
 x61_v0_t1 one_v0 1.0
 x61_v0_t1 teammax_t1 1.0
 x61_v0_t1 teammin_t1 -1.0
 x61_v0_t1 slots_t1 -1.0
 x61_v0_t1 window_x61 1.0
 x62_v1_t1 obj 1.3665135567512166
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x63_v1_t1 obj 1.5184607671334698
 x63_v1_t1 one_v1 1.0
 x63_v1_t1 teammax_t1 1.0
 x63_v1_t1 teammin_t1 -1.0
 x63_v1_t1 slots_t1 -1.0
 x63_v1_t1 window_x63 1.0
 x64_v1_t1 obj 1.4045948605928067
 x64_v1_t1 one_v1 1.0
 x64_v1_t1 teammax_t1 1.0
 x64_v1_t1 teammin_t1 -1.0
 x64_v1_t1 slots_t1 -1.0
 x64_v1_t1 window_x64 1.0
 x65_v1_t1 obj 1.3834260972601968
 x65_v1_t1 one_v1 1.0
 x65_v1_t1 teammax_t1 1.0
 x65_v1_t1 teammin_t1 -1.0
 x65_v1_t1 slots_t1 -1.0
 x65_v1_t1 window_x65 1.0
 x66_v1_t1 obj 1.371640286429661
 x66_v1_t1 one_v1 1.0
 x66_v1_t1 teammax_t1 1.0
 x66_v1_t1 teammin_t1 -1.0
 x66_v1_t1 slots_t1 -1.0
 x66_v1_t1 window_x66 1.0
 x67_v1_t1 obj 1.4027958393921642
 x67_v1_t1 one_v1 1.0
 x67_v1_t1 teammax_t1 1.0
 x67_v1_t1 teammin_t1 -1.0
 x67_v1_t1 slots_t1 -1.0
 x67_v1_t1 window_x67 1.0
 x68_v2_t1 obj 1.3184827157145855
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x69_v2_t1 obj 1.3692672287930192
 x69_v2_t1 one_v2 1.0
 x69_v2_t1 teammax_t1 1.0
 x69_v2_t1 teammin_t1 -1.0
 x69_v2_t1 slots_t1 -1.0
 x69_v2_t1 window_x69 1.0
 x70_v2_t1 obj 1.324484803809276
 x70_v2_t1 one_v2 1.0
 x70_v2_t1 teammax_t1 1.0
 x70_v2_t1 teammin_t1 -1.0
 x70_v2_t1 slots_t1 -1.0
 x70_v2_t1 window_x70 1.0
 x71_v2_t1 obj 1.3263616457748388
 x71_v2_t1 one_v2 1.0
 x71_v2_t1 teammax_t1 1.0
 x71_v2_t1 teammin_t1 -1.0
 x71_v2_t1 slots_t1 -1.0
 x71_v2_t1 window_x71 1.0
 x72_v2_t1 obj 1.343422659786663
 x72_v2_t1 one_v2 1.0
 x72_v2_t1 teammax_t1 1.0
 x72_v2_t1 teammin_t1 -1.0
 x72_v2_t1 slots_t1 -1.0
 x72_v2_t1 window_x72 1.0
 x73_v2_t1 obj 1.3868230265713999
 x73_v2_t1 one_v2 1.0
 x73_v2_t1 teammax_t1 1.0
 x73_v2_t1 teammin_t1 -1.0
 x73_v2_t1 slots_t1 -1.0
 x73_v2_t1 window_x73 1.0
 x74_v3_t1 obj 1.2376749897366077
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x75_v3_t1 obj 1.3838250837843742
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x76_v3_t1 obj 1.2975023771422936
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x77_v3_t1 obj 1.2576546535958768
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x78_v3_t1 obj 1.2843009784670403
 x78_v3_t1 one_v3 1.0
 x78_v3_t1 teammax_t1 1.0
 x78_v3_t1 teammin_t1 -1.0
 x78_v3_t1 slots_t1 -1.0
 x78_v3_t1 window_x78 1.0
 x79_v3_t1 obj 1.4929475476304677
 x79_v3_t1 one_v3 1.0
 x79_v3_t1 teammax_t1 1.0
 x79_v3_t1 teammin_t1 -1.0
 x79_v3_t1 slots_t1 -1.0
 x79_v3_t1 window_x79 1.0
 x80_v4_t1 obj 1.1027870160178352
 x80_v4_t1 one_v4 1.0
 x80_v4_t1 teammax_t1 1.0
 x80_v4_t1 teammin_t1 -1.0
 x80_v4_t1 slots_t1 -1.0
 x80_v4_t1 window_x80 1.0
 x81_v4_t1 obj 1.2756024847971763
 x81_v4_t1 one_v4 1.0
 x81_v4_t1 teammax_t1 1.0
 x81_v4_t1 teammin_t1 -1.0
 x81_v4_t1 slots_t1 -1.0
 x81_v4_t1 window_x81 1.0
 x82_v4_t1 obj 1.1527514482684023
 x82_v4_t1 one_v4 1.0
 x82_v4_t1 teammax_t1 1.0
 x82_v4_t1 teammin_t1 -1.0
 x82_v4_t1 slots_t1 -1.0
 x82_v4_t1 window_x82 1.0
 x83_v4_t1 obj 1.1145678524659242
 x83_v4_t1 one_v4 1.0
 x83_v4_t1 teammax_t1 1.0
 x83_v4_t1 teammin_t1 -1.0
 x83_v4_t1 slots_t1 -1.0
 x83_v4_t1 window_x83 1.0
 x84_v4_t1 obj 1.3916405064626984
 x84_v4_t1 one_v4 1.0
 x84_v4_t1 teammax_t1 1.0
 x84_v4_t1 teammin_t1 -1.0
 x84_v4_t1 slots_t1 -1.0
 x84_v4_t1 window_x84 1.0
 x85_v5_t1 obj 1.2438727413512607
 x85_v5_t1 one_v5 1.0
 x85_v5_t1 teammax_t1 1.0
 x85_v5_t1 teammin_t1 -1.0
 x85_v5_t1 slots_t1 -1.0
 x85_v5_t1 window_x85 1.0
 x86_v5_t1 obj 1.298909808936306
 x86_v5_t1 one_v5 1.0
 x86_v5_t1 teammax_t1 1.0
 x86_v5_t1 teammin_t1 -1.0
 x86_v5_t1 slots_t1 -1.0
 x86_v5_t1 window_x86 1.0
 x87_v5_t1 obj 1.273375555871742
 x87_v5_t1 one_v5 1.0
 x87_v5_t1 teammax_t1 1.0
 x87_v5_t1 teammin_t1 -1.0
 x87_v5_t1 slots_t1 -1.0
 x87_v5_t1 window_x87 1.0
 x88_v5_t1 obj 1.2539290493003943
 x88_v5_t1 one_v5 1.0
 x88_v5_t1 teammax_t1 1.0
 x88_v5_t1 teammin_t1 -1.0
 x88_v5_t1 slots_t1 -1.0
 x88_v5_t1 window_x88 1.0
 x89_v6_t1 obj 0.9927814721123085
 x89_v6_t1 one_v6 1.0
 x89_v6_t1 teammax_t1 1.0
 x89_v6_t1 teammin_t1 -1.0
 x89_v6_t1 slots_t1 -1.0
 x89_v6_t1 window_x89 1.0
 x90_v6_t1 obj 0.9832893630619135
 x90_v6_t1 one_v6 1.0
 x90_v6_t1 teammax_t1 1.0
 x90_v6_t1 teammin_t1 -1.0
 x90_v6_t1 slots_t1 -1.0
 x90_v6_t1 window_x90 1.0
 x91_v6_t1 obj 1.0938001393993417
 x91_v6_t1 one_v6 1.0
 x91_v6_t1 teammax_t1 1.0
 x91_v6_t1 teammin_t1 -1.0
 x91_v6_t1 slots_t1 -1.0
 x91_v6_t1 window_x91 1.0
 x92_v7_t1 obj 1.3343744602824814
 x92_v7_t1 one_v7 1.0
 x92_v7_t1 teammax_t1 1.0
 x92_v7_t1 teammin_t1 -1.0
 x92_v7_t1 slots_t1 -1.0
 x92_v7_t1 window_x92 1.0
 x93_v7_t1 obj 1.4579105499349874
 x93_v7_t1 one_v7 1.0
 x93_v7_t1 teammax_t1 1.0
 x93_v7_t1 teammin_t1 -1.0
 x93_v7_t1 slots_t1 -1.0
 x93_v7_t1 window_x93 1.0
 x94_v7_t1 obj 1.1876827107547965
 x94_v7_t1 one_v7 1.0
 x94_v7_t1 teammax_t1 1.0
 x94_v7_t1 teammin_t1 -1.0
 x94_v7_t1 slots_t1 -1.0
 x94_v7_t1 window_x94 1.0
 x95_v7_t1 obj 1.2594201058002095
 x95_v7_t1 one_v7 1.0
 x95_v7_t1 teammax_t1 1.0
 x95_v7_t1 teammin_t1 -1.0
 x95_v7_t1 slots_t1 -1.0
 x95_v7_t1 window_x95 1.0
 x96_v7_t1 obj 1.2607216201712754
 x96_v7_t1 one_v7 1.0
 x96_v7_t1 teammax_t1 1.0
 x96_v7_t1 teammin_t1 -1.0
 x96_v7_t1 slots_t1 -1.0
 x96_v7_t1 window_x96 1.0
 x97_v7_t1 obj 1.3255476115451235
 x97_v7_t1 one_v7 1.0
 x97_v7_t1 teammax_t1 1.0
 x97_v7_t1 teammin_t1 -1.0
 x97_v7_t1 slots_t1 -1.0
 x97_v7_t1 window_x97 1.0
 x98_v7_t1 obj 1.2574768876233433
 x98_v7_t1 one_v7 1.0
 x98_v7_t1 teammax_t1 1.0
 x98_v7_t1 teammin_t1 -1.0
 x98_v7_t1 slots_t1 -1.0
 x98_v7_t1 window_x98 1.0
 x99_v8_t1 obj 0.9854346593871959
 x99_v8_t1 one_v8 1.0
 x99_v8_t1 teammax_t1 1.0
 x99_v8_t1 teammin_t1 -1.0
 x99_v8_t1 slots_t1 -1.0
 x99_v8_t1 window_x99 1.0
 x100_v8_t1 obj 1.0309405223649626
 x100_v8_t1 one_v8 1.0
 x100_v8_t1 teammax_t1 1.0
 x100_v8_t1 teammin_t1 -1.0
 x100_v8_t1 slots_t1 -1.0
 x100_v8_t1 window_x100 1.0
 x101_v8_t1 obj 1.0017830650089699
 x101_v8_t1 one_v8 1.0
 x101_v8_t1 teammax_t1 1.0
 x101_v8_t1 teammin_t1 -1.0
 x101_v8_t1 slots_t1 -1.0
 x101_v8_t1 window_x101 1.0
 x102_v8_t1 obj 1.0215445745339409
 x102_v8_t1 one_v8 1.0
 x102_v8_t1 teammax_t1 1.0
 x102_v8_t1 teammin_t1 -1.0
 x102_v8_t1 slots_t1 -1.0
 x102_v8_t1 window_x102 1.0
 x103_v8_t1 obj 1.0604098770261443
 x103_v8_t1 one_v8 1.0
 x103_v8_t1 teammax_t1 1.0
 x103_v8_t1 teammin_t1 -1.0
 x103_v8_t1 slots_t1 -1.0
 x103_v8_t1 window_x103 1.0
 x104_v8_t1 obj 1.099817629146127
 x104_v8_t1 one_v8 1.0
 x104_v8_t1 teammax_t1 1.0
 x104_v8_t1 teammin_t1 -1.0
 x104_v8_t1 slots_t1 -1.0
 x104_v8_t1 window_x104 1.0
 x105_v9_t1 obj 1.081740450424638
 x105_v9_t1 one_v9 1.0
 x105_v9_t1 teammax_t1 1.0
 x105_v9_t1 teammin_t1 -1.0
 x105_v9_t1 slots_t1 -1.0
 x105_v9_t1 window_x105 1.0
 x106_v9_t1 obj 1.0699621315524488
 x106_v9_t1 one_v9 1.0
 x106_v9_t1 teammax_t1 1.0
 x106_v9_t1 teammin_t1 -1.0
 x106_v9_t1 slots_t1 -1.0
 x106_v9_t1 window_x106 1.0
 x107_v9_t1 obj 1.1987998949753287
 x107_v9_t1 one_v9 1.0
 x107_v9_t1 teammax_t1 1.0
 x107_v9_t1 teammin_t1 -1.0
 x107_v9_t1 slots_t1 -1.0
 x107_v9_t1 window_x107 1.0
 x108_v9_t1 obj 1.1066699739090324
 x108_v9_t1 one_v9 1.0
 x108_v9_t1 teammax_t1 1.0
 x108_v9_t1 teammin_t1 -1.0
 x108_v9_t1 slots_t1 -1.0
 x108_v9_t1 window_x108 1.0
 x109_v9_t1 obj 1.1072218543917307
 x109_v9_t1 one_v9 1.0
 x109_v9_t1 teammax_t1 1.0
 x109_v9_t1 teammin_t1 -1.0
 x109_v9_t1 slots_t1 -1.0
 x109_v9_t1 window_x109 1.0
 x110_v9_t1 obj 1.1420715710030973
 x110_v9_t1 one_v9 1.0
 x110_v9_t1 teammax_t1 1.0
 x110_v9_t1 teammin_t1 -1.0
 x110_v9_t1 slots_t1 -1.0
 x110_v9_t1 window_x110 1.0
 x111_v9_t1 obj 1.3297396740552812
 x111_v9_t1 one_v9 1.0
 x111_v9_t1 teammax_t1 1.0
 x111_v9_t1 teammin_t1 -1.0
 x111_v9_t1 slots_t1 -1.0
 x111_v9_t1 window_x111 1.0
 x112_v10_t1 obj 1.515018612986749
 x112_v10_t1 one_v10 1.0
 x112_v10_t1 teammax_t1 1.0
 x112_v10_t1 teammin_t1 -1.0
 x112_v10_t1 slots_t1 -1.0
 x112_v10_t1 window_x112 1.0
 x113_v10_t1 obj 1.5580416002100361
 x113_v10_t1 one_v10 1.0
 x113_v10_t1 teammax_t1 1.0
 x113_v10_t1 teammin_t1 -1.0
 x113_v10_t1 slots_t1 -1.0
 x113_v10_t1 window_x113 1.0
 x114_v10_t1 obj 1.5348420511075223
 x114_v10_t1 one_v10 1.0
 x114_v10_t1 teammax_t1 1.0
 x114_v10_t1 teammin_t1 -1.0
 x114_v10_t1 slots_t1 -1.0
 x114_v10_t1 window_x114 1.0
 x115_v10_t1 obj 1.5326795912068567
 x115_v10_t1 one_v10 1.0
 x115_v10_t1 teammax_t1 1.0
 x115_v10_t1 teammin_t1 -1.0
 x115_v10_t1 slots_t1 -1.0
 x115_v10_t1 window_x115 1.0
 x116_v10_t1 obj 1.5807790401588488
 x116_v10_t1 one_v10 1.0
 x116_v10_t1 teammax_t1 1.0
 x116_v10_t1 teammin_t1 -1.0
 x116_v10_t1 slots_t1 -1.0
 x116_v10_t1 window_x116 1.0
 x117_v11_t1 obj 1.4666311792514257
 x117_v11_t1 one_v11 1.0
 x117_v11_t1 teammax_t1 1.0
 x117_v11_t1 teammin_t1 -1.0
 x117_v11_t1 slots_t1 -1.0
 x117_v11_t1 window_x117 1.0
 x118_v11_t1 obj 1.510287241656322
 x118_v11_t1 one_v11 1.0
 x118_v11_t1 teammax_t1 1.0
 x118_v11_t1 teammin_t1 -1.0
 x118_v11_t1 slots_t1 -1.0
 x118_v11_t1 window_x118 1.0
 x119_v11_t1 obj 1.4887869054321143
 x119_v11_t1 one_v11 1.0
 x119_v11_t1 teammax_t1 1.0
 x119_v11_t1 teammin_t1 -1.0
 x119_v11_t1 slots_t1 -1.0
 x119_v11_t1 window_x119 1.0
 x120_v11_t1 obj 1.51253630250087
 x120_v11_t1 one_v11 1.0
 x120_v11_t1 teammax_t1 1.0
 x120_v11_t1 teammin_t1 -1.0
 x120_v11_t1 slots_t1 -1.0
 x120_v11_t1 window_x120 1.0
 x121_v11_t1 obj 1.5017032238285157
 x121_v11_t1 one_v11 1.0
 x121_v11_t1 teammax_t1 1.0
 x121_v11_t1 teammin_t1 -1.0
 x121_v11_t1 slots_t1 -1.0
 x121_v11_t1 window_x121 1.0
 x122_v11_t1 obj 1.4843869335576185
 x122_v11_t1 one_v11 1.0
 x122_v11_t1 teammax_t1 1.0
 x122_v11_t1 teammin_t1 -1.0
 x122_v11_t1 slots_t1 -1.0
 x122_v11_t1 window_x122 1.0
 x123_v11_t1 obj 1.467475393591938
 x123_v11_t1 one_v11 1.0
 x123_v11_t1 teammax_t1 1.0
 x123_v11_t1 teammin_t1 -1.0
 x123_v11_t1 slots_t1 -1.0
 x123_v11_t1 window_x123 1.0
 x124_v0_t2 obj 0.9305137344231631
 x124_v0_t2 one_v0 1.0
 x124_v0_t2 teammax_t2 1.0
 x124_v0_t2 teammin_t2 -1.0
 x124_v0_t2 slots_t2 -1.0
 x124_v0_t2 window_x124 1.0
 x125_v0_t2 obj 0.9305137344231631
 x125_v0_t2 one_v0 1.0
 x125_v0_t2 teammax_t2 1.0
 x125_v0_t2 teammin_t2 -1.0
 x125_v0_t2 slots_t2 -1.0
 x125_v0_t2 window_x125 1.0
 x126_v1_t2 obj 1.3161159410722223
 x126_v1_t2 one_v1 1.0
 x126_v1_t2 teammax_t2 1.0
 x126_v1_t2 teammin_t2 -1.0
 x126_v1_t2 slots_t2 -1.0
 x126_v1_t2 window_x126 1.0
 x127_v1_t2 obj 1.5338054268856829
 x127_v1_t2 one_v1 1.0
 x127_v1_t2 teammax_t2 1.0
 x127_v1_t2 teammin_t2 -1.0
 x127_v1_t2 slots_t2 -1.0
 x127_v1_t2 window_x127 1.0
 x128_v1_t2 obj 1.4767977906700454
 x128_v1_t2 one_v1 1.0
 x128_v1_t2 teammax_t2 1.0
 x128_v1_t2 teammin_t2 -1.0
 x128_v1_t2 slots_t2 -1.0
 x128_v1_t2 window_x128 1.0
 x129_v1_t2 obj 1.3571651836729868
 x129_v1_t2 one_v1 1.0
 x129_v1_t2 teammax_t2 1.0
 x129_v1_t2 teammin_t2 -1.0
 x129_v1_t2 slots_t2 -1.0
 x129_v1_t2 window_x129 1.0
 x130_v1_t2 obj 1.3353063655088278
 x130_v1_t2 one_v1 1.0
 x130_v1_t2 teammax_t2 1.0
 x130_v1_t2 teammin_t2 -1.0
 x130_v1_t2 slots_t2 -1.0
 x130_v1_t2 window_x130 1.0
 x131_v1_t2 obj 1.3207881795263554
 x131_v1_t2 one_v1 1.0
 x131_v1_t2 teammax_t2 1.0
 x131_v1_t2 teammin_t2 -1.0
 x131_v1_t2 slots_t2 -1.0
 x131_v1_t2 window_x131 1.0
 x132_v1_t2 obj 1.3514582649721267
 x132_v1_t2 one_v1 1.0
 x132_v1_t2 teammax_t2 1.0
 x132_v1_t2 teammin_t2 -1.0
 x132_v1_t2 slots_t2 -1.0
 x132_v1_t2 window_x132 1.0
 x133_v2_t2 obj 1.285625785525323
 x133_v2_t2 one_v2 1.0
 x133_v2_t2 teammax_t2 1.0
 x133_v2_t2 teammin_t2 -1.0
 x133_v2_t2 slots_t2 -1.0
 x133_v2_t2 window_x133 1.0
 x134_v2_t2 obj 1.4641256482669234
 x134_v2_t2 one_v2 1.0
 x134_v2_t2 teammax_t2 1.0
 x134_v2_t2 teammin_t2 -1.0
 x134_v2_t2 slots_t2 -1.0
 x134_v2_t2 window_x134 1.0
 x135_v2_t2 obj 1.3337675334378514
 x135_v2_t2 one_v2 1.0
 x135_v2_t2 teammax_t2 1.0
 x135_v2_t2 teammin_t2 -1.0
 x135_v2_t2 slots_t2 -1.0
 x135_v2_t2 window_x135 1.0
 x136_v2_t2 obj 1.3008197958690801
 x136_v2_t2 one_v2 1.0
 x136_v2_t2 teammax_t2 1.0
 x136_v2_t2 teammin_t2 -1.0
 x136_v2_t2 slots_t2 -1.0
 x136_v2_t2 window_x136 1.0
 x137_v2_t2 obj 1.2973939544275412
 x137_v2_t2 one_v2 1.0
 x137_v2_t2 teammax_t2 1.0
 x137_v2_t2 teammin_t2 -1.0
 x137_v2_t2 slots_t2 -1.0
 x137_v2_t2 window_x137 1.0
 x138_v2_t2 obj 1.3174308435364737
 x138_v2_t2 one_v2 1.0
 x138_v2_t2 teammax_t2 1.0
 x138_v2_t2 teammin_t2 -1.0
 x138_v2_t2 slots_t2 -1.0
 x138_v2_t2 window_x138 1.0
 x139_v2_t2 obj 1.353136790074868
 x139_v2_t2 one_v2 1.0
 x139_v2_t2 teammax_t2 1.0
 x139_v2_t2 teammin_t2 -1.0
 x139_v2_t2 slots_t2 -1.0
 x139_v2_t2 window_x139 1.0
 x140_v3_t2 obj 0.8100962415963394
 x140_v3_t2 one_v3 1.0
 x140_v3_t2 teammax_t2 1.0
 x140_v3_t2 teammin_t2 -1.0
 x140_v3_t2 slots_t2 -1.0
 x140_v3_t2 window_x140 1.0
 x141_v3_t2 obj 0.8690165929361622
 x141_v3_t2 one_v3 1.0
 x141_v3_t2 teammax_t2 1.0
 x141_v3_t2 teammin_t2 -1.0
 x141_v3_t2 slots_t2 -1.0
 x141_v3_t2 window_x141 1.0
 x142_v3_t2 obj 0.8300909259658285
 x142_v3_t2 one_v3 1.0
 x142_v3_t2 teammax_t2 1.0
 x142_v3_t2 teammin_t2 -1.0
 x142_v3_t2 slots_t2 -1.0
 x142_v3_t2 window_x142 1.0
 x143_v3_t2 obj 0.856891417532119
 x143_v3_t2 one_v3 1.0
 x143_v3_t2 teammax_t2 1.0
 x143_v3_t2 teammin_t2 -1.0
 x143_v3_t2 slots_t2 -1.0
 x143_v3_t2 window_x143 1.0
 x144_v3_t2 obj 1.061336410145552
 x144_v3_t2 one_v3 1.0
 x144_v3_t2 teammax_t2 1.0
 x144_v3_t2 teammin_t2 -1.0
 x144_v3_t2 slots_t2 -1.0
 x144_v3_t2 window_x144 1.0
 x145_v4_t2 obj 1.0828278286065436
 x145_v4_t2 one_v4 1.0
 x145_v4_t2 teammax_t2 1.0
 x145_v4_t2 teammin_t2 -1.0
 x145_v4_t2 slots_t2 -1.0
 x145_v4_t2 window_x145 1.0
 x146_v4_t2 obj 1.2550094107797385
 x146_v4_t2 one_v4 1.0
 x146_v4_t2 teammax_t2 1.0
 x146_v4_t2 teammin_t2 -1.0
 x146_v4_t2 slots_t2 -1.0
 x146_v4_t2 window_x146 1.0
 x147_v4_t2 obj 1.508093389848141
 x147_v4_t2 one_v4 1.0
 x147_v4_t2 teammax_t2 1.0
 x147_v4_t2 teammin_t2 -1.0
 x147_v4_t2 slots_t2 -1.0
 x147_v4_t2 window_x147 1.0
 x148_v4_t2 obj 1.3475923601428483
 x148_v4_t2 one_v4 1.0
 x148_v4_t2 teammax_t2 1.0
 x148_v4_t2 teammin_t2 -1.0
 x148_v4_t2 slots_t2 -1.0
 x148_v4_t2 window_x148 1.0
 x149_v4_t2 obj 1.1364085778322777
 x149_v4_t2 one_v4 1.0
 x149_v4_t2 teammax_t2 1.0
 x149_v4_t2 teammin_t2 -1.0
 x149_v4_t2 slots_t2 -1.0
 x149_v4_t2 window_x149 1.0
 x150_v4_t2 obj 1.0724797979006229
 x150_v4_t2 one_v4 1.0
 x150_v4_t2 teammax_t2 1.0
 x150_v4_t2 teammin_t2 -1.0
 x150_v4_t2 slots_t2 -1.0
 x150_v4_t2 window_x150 1.0
 x151_v4_t2 obj 1.1036490782650912
 x151_v4_t2 one_v4 1.0
 x151_v4_t2 teammax_t2 1.0
 x151_v4_t2 teammin_t2 -1.0
 x151_v4_t2 slots_t2 -1.0
 x151_v4_t2 window_x151 1.0
 x152_v5_t2 obj 1.2395960148077834
 x152_v5_t2 one_v5 1.0
 x152_v5_t2 teammax_t2 1.0
 x152_v5_t2 teammin_t2 -1.0
 x152_v5_t2 slots_t2 -1.0
 x152_v5_t2 window_x152 1.0
 x153_v5_t2 obj 1.3838923553260423
 x153_v5_t2 one_v5 1.0
 x153_v5_t2 teammax_t2 1.0
 x153_v5_t2 teammin_t2 -1.0
 x153_v5_t2 slots_t2 -1.0
 x153_v5_t2 window_x153 1.0
 x154_v5_t2 obj 1.295765044501831
 x154_v5_t2 one_v5 1.0
 x154_v5_t2 teammax_t2 1.0
 x154_v5_t2 teammin_t2 -1.0
 x154_v5_t2 slots_t2 -1.0
 x154_v5_t2 window_x154 1.0
 x155_v5_t2 obj 1.2694831342715998
 x155_v5_t2 one_v5 1.0
 x155_v5_t2 teammax_t2 1.0
 x155_v5_t2 teammin_t2 -1.0
 x155_v5_t2 slots_t2 -1.0
 x155_v5_t2 window_x155 1.0
 x156_v5_t2 obj 1.2421964162527912
 x156_v5_t2 one_v5 1.0
 x156_v5_t2 teammax_t2 1.0
 x156_v5_t2 teammin_t2 -1.0
 x156_v5_t2 slots_t2 -1.0
 x156_v5_t2 window_x156 1.0
 x157_v6_t2 obj 0.5352657476724376
 x157_v6_t2 one_v6 1.0
 x157_v6_t2 teammax_t2 1.0
 x157_v6_t2 teammin_t2 -1.0
 x157_v6_t2 slots_t2 -1.0
 x157_v6_t2 window_x157 1.0
 x158_v6_t2 obj 0.5499059746090182
 x158_v6_t2 one_v6 1.0
 x158_v6_t2 teammax_t2 1.0
 x158_v6_t2 teammin_t2 -1.0
 x158_v6_t2 slots_t2 -1.0
 x158_v6_t2 window_x158 1.0
 x159_v6_t2 obj 0.6027999507231216
 x159_v6_t2 one_v6 1.0
 x159_v6_t2 teammax_t2 1.0
 x159_v6_t2 teammin_t2 -1.0
 x159_v6_t2 slots_t2 -1.0
 x159_v6_t2 window_x159 1.0
 x160_v7_t2 obj 0.7732827463069372
 x160_v7_t2 one_v7 1.0
 x160_v7_t2 teammax_t2 1.0
 x160_v7_t2 teammin_t2 -1.0
 x160_v7_t2 slots_t2 -1.0
 x160_v7_t2 window_x160 1.0
 x161_v7_t2 obj 0.7732827463069372
 x161_v7_t2 one_v7 1.0
 x161_v7_t2 teammax_t2 1.0
 x161_v7_t2 teammin_t2 -1.0
 x161_v7_t2 slots_t2 -1.0
 x161_v7_t2 window_x161 1.0
 x162_v7_t2 obj 0.7732827463069372
 x162_v7_t2 one_v7 1.0
 x162_v7_t2 teammax_t2 1.0
 x162_v7_t2 teammin_t2 -1.0
 x162_v7_t2 slots_t2 -1.0
 x162_v7_t2 window_x162 1.0
 x163_v7_t2 obj 0.7732827463069372
 x163_v7_t2 one_v7 1.0
 x163_v7_t2 teammax_t2 1.0
 x163_v7_t2 teammin_t2 -1.0
 x163_v7_t2 slots_t2 -1.0
 x163_v7_t2 window_x163 1.0
 x164_v7_t2 obj 0.7732827463069372
 x164_v7_t2 one_v7 1.0
 x164_v7_t2 teammax_t2 1.0
 x164_v7_t2 teammin_t2 -1.0
 x164_v7_t2 slots_t2 -1.0
 x164_v7_t2 window_x164 1.0
 x165_v7_t2 obj 0.7732827463069372
 x165_v7_t2 one_v7 1.0
 x165_v7_t2 teammax_t2 1.0
 x165_v7_t2 teammin_t2 -1.0
 x165_v7_t2 slots_t2 -1.0
 x165_v7_t2 window_x165 1.0
 x166_v8_t2 obj 0.8691446071254756
 x166_v8_t2 one_v8 1.0
 x166_v8_t2 teammax_t2 1.0
 x166_v8_t2 teammin_t2 -1.0
 x166_v8_t2 slots_t2 -1.0
 x166_v8_t2 window_x166 1.0
 x167_v8_t2 obj 1.1397824760927255
 x167_v8_t2 one_v8 1.0
 x167_v8_t2 teammax_t2 1.0
 x167_v8_t2 teammin_t2 -1.0
 x167_v8_t2 slots_t2 -1.0
 x167_v8_t2 window_x167 1.0
 x168_v8_t2 obj 1.1529657601227492
 x168_v8_t2 one_v8 1.0
 x168_v8_t2 teammax_t2 1.0
 x168_v8_t2 teammin_t2 -1.0
 x168_v8_t2 slots_t2 -1.0
 x168_v8_t2 window_x168 1.0
 x169_v8_t2 obj 0.9289120845969929
 x169_v8_t2 one_v8 1.0
 x169_v8_t2 teammax_t2 1.0
 x169_v8_t2 teammin_t2 -1.0
 x169_v8_t2 slots_t2 -1.0
 x169_v8_t2 window_x169 1.0
 x170_v8_t2 obj 0.88873053387808
 x170_v8_t2 one_v8 1.0
 x170_v8_t2 teammax_t2 1.0
 x170_v8_t2 teammin_t2 -1.0
 x170_v8_t2 slots_t2 -1.0
 x170_v8_t2 window_x170 1.0
 x171_v8_t2 obj 0.8932645472005429
 x171_v8_t2 one_v8 1.0
 x171_v8_t2 teammax_t2 1.0
 x171_v8_t2 teammin_t2 -1.0
 x171_v8_t2 slots_t2 -1.0
 x171_v8_t2 window_x171 1.0
 x172_v8_t2 obj 1.0092251630206166
 x172_v8_t2 one_v8 1.0
 x172_v8_t2 teammax_t2 1.0
 x172_v8_t2 teammin_t2 -1.0
 x172_v8_t2 slots_t2 -1.0
 x172_v8_t2 window_x172 1.0
 x173_v9_t2 obj 0.6557390459754656
 x173_v9_t2 one_v9 1.0
 x173_v9_t2 teammax_t2 1.0
 x173_v9_t2 teammin_t2 -1.0
 x173_v9_t2 slots_t2 -1.0
 x173_v9_t2 window_x173 1.0
 x174_v9_t2 obj 0.7752609523640612
 x174_v9_t2 one_v9 1.0
 x174_v9_t2 teammax_t2 1.0
 x174_v9_t2 teammin_t2 -1.0
 x174_v9_t2 slots_t2 -1.0
 x174_v9_t2 window_x174 1.0
 x175_v9_t2 obj 0.6807923804027058
 x175_v9_t2 one_v9 1.0
 x175_v9_t2 teammax_t2 1.0
 x175_v9_t2 teammin_t2 -1.0
 x175_v9_t2 slots_t2 -1.0
 x175_v9_t2 window_x175 1.0
 x176_v9_t2 obj 0.6814479018057424
 x176_v9_t2 one_v9 1.0
 x176_v9_t2 teammax_t2 1.0
 x176_v9_t2 teammin_t2 -1.0
 x176_v9_t2 slots_t2 -1.0
 x176_v9_t2 window_x176 1.0
 x177_v9_t2 obj 0.7208841685629492
 x177_v9_t2 one_v9 1.0
 x177_v9_t2 teammax_t2 1.0
 x177_v9_t2 teammin_t2 -1.0
 x177_v9_t2 slots_t2 -1.0
 x177_v9_t2 window_x177 1.0
 x178_v9_t2 obj 0.9049578782345553
 x178_v9_t2 one_v9 1.0
 x178_v9_t2 teammax_t2 1.0
 x178_v9_t2 teammin_t2 -1.0
 x178_v9_t2 slots_t2 -1.0
 x178_v9_t2 window_x178 1.0
 x179_v10_t2 obj 1.4340307847737894
 x179_v10_t2 one_v10 1.0
 x179_v10_t2 teammax_t2 1.0
 x179_v10_t2 teammin_t2 -1.0
 x179_v10_t2 slots_t2 -1.0
 x179_v10_t2 window_x179 1.0
 x180_v10_t2 obj 1.7031961363047095
 x180_v10_t2 one_v10 1.0
 x180_v10_t2 teammax_t2 1.0
 x180_v10_t2 teammin_t2 -1.0
 x180_v10_t2 slots_t2 -1.0
 x180_v10_t2 window_x180 1.0
 x181_v10_t2 obj 1.478837563766264
 x181_v10_t2 one_v10 1.0
 x181_v10_t2 teammax_t2 1.0
 x181_v10_t2 teammin_t2 -1.0
 x181_v10_t2 slots_t2 -1.0
 x181_v10_t2 window_x181 1.0
 x182_v10_t2 obj 1.447835188745825
 x182_v10_t2 one_v10 1.0
 x182_v10_t2 teammax_t2 1.0
 x182_v10_t2 teammin_t2 -1.0
 x182_v10_t2 slots_t2 -1.0
 x182_v10_t2 window_x182 1.0
 x183_v10_t2 obj 1.4502887063455479
 x183_v10_t2 one_v10 1.0
 x183_v10_t2 teammax_t2 1.0
 x183_v10_t2 teammin_t2 -1.0
 x183_v10_t2 slots_t2 -1.0
 x183_v10_t2 window_x183 1.0
 x184_v10_t2 obj 1.4975225650848731
 x184_v10_t2 one_v10 1.0
 x184_v10_t2 teammax_t2 1.0
 x184_v10_t2 teammin_t2 -1.0
 x184_v10_t2 slots_t2 -1.0
 x184_v10_t2 window_x184 1.0
 x185_v11_t2 obj 1.5520298198316358
 x185_v11_t2 one_v11 1.0
 x185_v11_t2 teammax_t2 1.0
 x185_v11_t2 teammin_t2 -1.0
 x185_v11_t2 slots_t2 -1.0
 x185_v11_t2 window_x185 1.0
 x186_v11_t2 obj 1.6661452902418485
 x186_v11_t2 one_v11 1.0
 x186_v11_t2 teammax_t2 1.0
 x186_v11_t2 teammin_t2 -1.0
 x186_v11_t2 slots_t2 -1.0
 x186_v11_t2 window_x186 1.0
 x187_v11_t2 obj 1.5245647010832823
 x187_v11_t2 one_v11 1.0
 x187_v11_t2 teammax_t2 1.0
 x187_v11_t2 teammin_t2 -1.0
 x187_v11_t2 slots_t2 -1.0
 x187_v11_t2 window_x187 1.0
 x188_v11_t2 obj 1.523377223678091
 x188_v11_t2 one_v11 1.0
 x188_v11_t2 teammax_t2 1.0
 x188_v11_t2 teammin_t2 -1.0
 x188_v11_t2 slots_t2 -1.0
 x188_v11_t2 window_x188 1.0
 x189_v11_t2 obj 1.5473813618056163
 x189_v11_t2 one_v11 1.0
 x189_v11_t2 teammax_t2 1.0
 x189_v11_t2 teammin_t2 -1.0
 x189_v11_t2 slots_t2 -1.0
 x189_v11_t2 window_x189 1.0
 x190_v11_t2 obj 1.5565445591457343
 x190_v11_t2 one_v11 1.0
 x190_v11_t2 teammax_t2 1.0
 x190_v11_t2 teammin_t2 -1.0
 x190_v11_t2 slots_t2 -1.0
 x190_v11_t2 window_x190 1.0
 x191_v0_t0 obj 1.3029267134126186
 x191_v0_t0 one_v0 1.0
 x191_v0_t0 teammax_t0 1.0
 x191_v0_t0 teammin_t0 -1.0
 x191_v0_t0 slots_t0 -1.0
 x191_v0_t0 window_x191 1.0
 x192_v0_t0 obj 1.3039248615080206
 x192_v0_t0 one_v0 1.0
 x192_v0_t0 teammax_t0 1.0
 x192_v0_t0 teammin_t0 -1.0
 x192_v0_t0 slots_t0 -1.0
 x192_v0_t0 window_x192 1.0
 x193_v0_t0 obj 1.3029267134126186
 x193_v0_t0 one_v0 1.0
 x193_v0_t0 teammax_t0 1.0
 x193_v0_t0 teammin_t0 -1.0
 x193_v0_t0 slots_t0 -1.0
 x193_v0_t0 window_x193 1.0
 x194_v0_t0 obj 1.3039248615080206
 x194_v0_t0 one_v0 1.0
 x194_v0_t0 teammax_t0 1.0
 x194_v0_t0 teammin_t0 -1.0
 x194_v0_t0 slots_t0 -1.0
 x194_v0_t0 window_x194 1.0
 x195_v0_t0 obj 1.4129578869676562
 x195_v0_t0 one_v0 1.0
 x195_v0_t0 teammax_t0 1.0
 x195_v0_t0 teammin_t0 -1.0
 x195_v0_t0 slots_t0 -1.0
 x195_v0_t0 window_x195 1.0
 x196_v1_t0 obj 1.329985196088539
 x196_v1_t0 one_v1 1.0
 x196_v1_t0 teammax_t0 1.0
 x196_v1_t0 teammin_t0 -1.0
 x196_v1_t0 slots_t0 -1.0
 x196_v1_t0 window_x196 1.0
 x197_v1_t0 obj 1.3309924153887933
 x197_v1_t0 one_v1 1.0
 x197_v1_t0 teammax_t0 1.0
 x197_v1_t0 teammin_t0 -1.0
 x197_v1_t0 slots_t0 -1.0
 x197_v1_t0 window_x197 1.0
 x198_v1_t0 obj 1.3998628254563723
 x198_v1_t0 one_v1 1.0
 x198_v1_t0 teammax_t0 1.0
 x198_v1_t0 teammin_t0 -1.0
 x198_v1_t0 slots_t0 -1.0
 x198_v1_t0 window_x198 1.0
 x199_v1_t0 obj 1.4223694113883834
 x199_v1_t0 one_v1 1.0
 x199_v1_t0 teammax_t0 1.0
 x199_v1_t0 teammin_t0 -1.0
 x199_v1_t0 slots_t0 -1.0
 x199_v1_t0 window_x199 1.0
 x200_v1_t0 obj 1.4408372906770404
 x200_v1_t0 one_v1 1.0
 x200_v1_t0 teammax_t0 1.0
 x200_v1_t0 teammin_t0 -1.0
 x200_v1_t0 slots_t0 -1.0
 x200_v1_t0 window_x200 1.0
 x201_v2_t0 obj 1.2152851559768125
 x201_v2_t0 one_v2 1.0
 x201_v2_t0 teammax_t0 1.0
 x201_v2_t0 teammin_t0 -1.0
 x201_v2_t0 slots_t0 -1.0
 x201_v2_t0 window_x201 1.0
 x202_v2_t0 obj 1.2342790970543533
 x202_v2_t0 one_v2 1.0
 x202_v2_t0 teammax_t0 1.0
 x202_v2_t0 teammin_t0 -1.0
 x202_v2_t0 slots_t0 -1.0
 x202_v2_t0 window_x202 1.0
 x203_v2_t0 obj 1.280828306690672
 x203_v2_t0 one_v2 1.0
 x203_v2_t0 teammax_t0 1.0
 x203_v2_t0 teammin_t0 -1.0
 x203_v2_t0 slots_t0 -1.0
 x203_v2_t0 window_x203 1.0
 x204_v2_t0 obj 1.281810596036332
 x204_v2_t0 one_v2 1.0
 x204_v2_t0 teammax_t0 1.0
 x204_v2_t0 teammin_t0 -1.0
 x204_v2_t0 slots_t0 -1.0
 x204_v2_t0 window_x204 1.0
 x205_v2_t0 obj 1.322898863554261
 x205_v2_t0 one_v2 1.0
 x205_v2_t0 teammax_t0 1.0
 x205_v2_t0 teammin_t0 -1.0
 x205_v2_t0 slots_t0 -1.0
 x205_v2_t0 window_x205 1.0
 x206_v3_t0 obj 1.2318996628247847
 x206_v3_t0 one_v3 1.0
 x206_v3_t0 teammax_t0 1.0
 x206_v3_t0 teammin_t0 -1.0
 x206_v3_t0 slots_t0 -1.0
 x206_v3_t0 window_x206 1.0
 x207_v3_t0 obj 1.2318996628247847
 x207_v3_t0 one_v3 1.0
 x207_v3_t0 teammax_t0 1.0
 x207_v3_t0 teammin_t0 -1.0
 x207_v3_t0 slots_t0 -1.0
 x207_v3_t0 window_x207 1.0
 x208_v3_t0 obj 1.2334162126359327
 x208_v3_t0 one_v3 1.0
 x208_v3_t0 teammax_t0 1.0
 x208_v3_t0 teammin_t0 -1.0
 x208_v3_t0 slots_t0 -1.0
 x208_v3_t0 window_x208 1.0
 x209_v3_t0 obj 1.2335348528081709
 x209_v3_t0 one_v3 1.0
 x209_v3_t0 teammax_t0 1.0
 x209_v3_t0 teammin_t0 -1.0
 x209_v3_t0 slots_t0 -1.0
 x209_v3_t0 window_x209 1.0
 x210_v3_t0 obj 1.2998254464673547
 x210_v3_t0 one_v3 1.0
 x210_v3_t0 teammax_t0 1.0
 x210_v3_t0 teammin_t0 -1.0
 x210_v3_t0 slots_t0 -1.0
 x210_v3_t0 window_x210 1.0
 x211_v4_t0 obj 1.0674184983108366
 x211_v4_t0 one_v4 1.0
 x211_v4_t0 teammax_t0 1.0
 x211_v4_t0 teammin_t0 -1.0
 x211_v4_t0 slots_t0 -1.0
 x211_v4_t0 window_x211 1.0
 x212_v4_t0 obj 1.0683960767807226
 x212_v4_t0 one_v4 1.0
 x212_v4_t0 teammax_t0 1.0
 x212_v4_t0 teammin_t0 -1.0
 x212_v4_t0 slots_t0 -1.0
 x212_v4_t0 window_x212 1.0
 x213_v4_t0 obj 1.0690951707213787
 x213_v4_t0 one_v4 1.0
 x213_v4_t0 teammax_t0 1.0
 x213_v4_t0 teammin_t0 -1.0
 x213_v4_t0 slots_t0 -1.0
 x213_v4_t0 window_x213 1.0
 x214_v4_t0 obj 1.0700727491912647
 x214_v4_t0 one_v4 1.0
 x214_v4_t0 teammax_t0 1.0
 x214_v4_t0 teammin_t0 -1.0
 x214_v4_t0 slots_t0 -1.0
 x214_v4_t0 window_x214 1.0
 x215_v4_t0 obj 1.0755235781128056
 x215_v4_t0 one_v4 1.0
 x215_v4_t0 teammax_t0 1.0
 x215_v4_t0 teammin_t0 -1.0
 x215_v4_t0 slots_t0 -1.0
 x215_v4_t0 window_x215 1.0
 x216_v5_t0 obj 1.1921729758815496
 x216_v5_t0 one_v5 1.0
 x216_v5_t0 teammax_t0 1.0
 x216_v5_t0 teammin_t0 -1.0
 x216_v5_t0 slots_t0 -1.0
 x216_v5_t0 window_x216 1.0
 x217_v5_t0 obj 1.2100862804433494
 x217_v5_t0 one_v5 1.0
 x217_v5_t0 teammax_t0 1.0
 x217_v5_t0 teammin_t0 -1.0
 x217_v5_t0 slots_t0 -1.0
 x217_v5_t0 window_x217 1.0
 x218_v5_t0 obj 1.2185343127439072
 x218_v5_t0 one_v5 1.0
 x218_v5_t0 teammax_t0 1.0
 x218_v5_t0 teammin_t0 -1.0
 x218_v5_t0 slots_t0 -1.0
 x218_v5_t0 window_x218 1.0
 x219_v5_t0 obj 1.219494433684821
 x219_v5_t0 one_v5 1.0
 x219_v5_t0 teammax_t0 1.0
 x219_v5_t0 teammin_t0 -1.0
 x219_v5_t0 slots_t0 -1.0
 x219_v5_t0 window_x219 1.0
 x220_v5_t0 obj 1.2186139791204011
 x220_v5_t0 one_v5 1.0
 x220_v5_t0 teammax_t0 1.0
 x220_v5_t0 teammin_t0 -1.0
 x220_v5_t0 slots_t0 -1.0
 x220_v5_t0 window_x220 1.0
 x221_v6_t0 obj 0.9879545165570185
 x221_v6_t0 one_v6 1.0
 x221_v6_t0 teammax_t0 1.0
 x221_v6_t0 teammin_t0 -1.0
 x221_v6_t0 slots_t0 -1.0
 x221_v6_t0 window_x221 1.0
 x222_v6_t0 obj 0.9879545165570185
 x222_v6_t0 one_v6 1.0
 x222_v6_t0 teammax_t0 1.0
 x222_v6_t0 teammin_t0 -1.0
 x222_v6_t0 slots_t0 -1.0
 x222_v6_t0 window_x222 1.0
 x223_v6_t0 obj 0.9879545165570185
 x223_v6_t0 one_v6 1.0
 x223_v6_t0 teammax_t0 1.0
 x223_v6_t0 teammin_t0 -1.0
 x223_v6_t0 slots_t0 -1.0
 x223_v6_t0 window_x223 1.0
 x224_v6_t0 obj 0.9889555946281483
 x224_v6_t0 one_v6 1.0
 x224_v6_t0 teammax_t0 1.0
 x224_v6_t0 teammin_t0 -1.0
 x224_v6_t0 slots_t0 -1.0
 x224_v6_t0 window_x224 1.0
 x225_v6_t0 obj 1.098250845484622
 x225_v6_t0 one_v6 1.0
 x225_v6_t0 teammax_t0 1.0
 x225_v6_t0 teammin_t0 -1.0
 x225_v6_t0 slots_t0 -1.0
 x225_v6_t0 window_x225 1.0
 x226_v7_t0 obj 1.1297565886486869
 x226_v7_t0 one_v7 1.0
 x226_v7_t0 teammax_t0 1.0
 x226_v7_t0 teammin_t0 -1.0
 x226_v7_t0 slots_t0 -1.0
 x226_v7_t0 window_x226 1.0
 x227_v7_t0 obj 1.1297565886486869
 x227_v7_t0 one_v7 1.0
 x227_v7_t0 teammax_t0 1.0
 x227_v7_t0 teammin_t0 -1.0
 x227_v7_t0 slots_t0 -1.0
 x227_v7_t0 window_x227 1.0
 x228_v7_t0 obj 1.2382437845655554
 x228_v7_t0 one_v7 1.0
 x228_v7_t0 teammax_t0 1.0
 x228_v7_t0 teammin_t0 -1.0
 x228_v7_t0 slots_t0 -1.0
 x228_v7_t0 window_x228 1.0
 x229_v7_t0 obj 1.488728111815653
 x229_v7_t0 one_v7 1.0
 x229_v7_t0 teammax_t0 1.0
 x229_v7_t0 teammin_t0 -1.0
 x229_v7_t0 slots_t0 -1.0
 x229_v7_t0 window_x229 1.0
 x230_v7_t0 obj 1.488728111815653
 x230_v7_t0 one_v7 1.0
 x230_v7_t0 teammax_t0 1.0
 x230_v7_t0 teammin_t0 -1.0
 x230_v7_t0 slots_t0 -1.0
 x230_v7_t0 window_x230 1.0
 x231_v8_t0 obj 0.9309970949075719
 x231_v8_t0 one_v8 1.0
 x231_v8_t0 teammax_t0 1.0
 x231_v8_t0 teammin_t0 -1.0
 x231_v8_t0 slots_t0 -1.0
 x231_v8_t0 window_x231 1.0
 x232_v8_t0 obj 0.9309970949075719
 x232_v8_t0 one_v8 1.0
 x232_v8_t0 teammax_t0 1.0
 x232_v8_t0 teammin_t0 -1.0
 x232_v8_t0 slots_t0 -1.0
 x232_v8_t0 window_x232 1.0
 x233_v8_t0 obj 0.931965981051837
 x233_v8_t0 one_v8 1.0
 x233_v8_t0 teammax_t0 1.0
 x233_v8_t0 teammin_t0 -1.0
 x233_v8_t0 slots_t0 -1.0
 x233_v8_t0 window_x233 1.0
 x234_v8_t0 obj 0.931965981051837
 x234_v8_t0 one_v8 1.0
 x234_v8_t0 teammax_t0 1.0
 x234_v8_t0 teammin_t0 -1.0
 x234_v8_t0 slots_t0 -1.0
 x234_v8_t0 window_x234 1.0
 x235_v8_t0 obj 0.9412377357660044
 x235_v8_t0 one_v8 1.0
 x235_v8_t0 teammax_t0 1.0
 x235_v8_t0 teammin_t0 -1.0
 x235_v8_t0 slots_t0 -1.0
 x235_v8_t0 window_x235 1.0
 x236_v9_t0 obj 1.11845083476918
 x236_v9_t0 one_v9 1.0
 x236_v9_t0 teammax_t0 1.0
 x236_v9_t0 teammin_t0 -1.0
 x236_v9_t0 slots_t0 -1.0
 x236_v9_t0 window_x236 1.0
 x237_v9_t0 obj 1.1194157027629223
 x237_v9_t0 one_v9 1.0
 x237_v9_t0 teammax_t0 1.0
 x237_v9_t0 teammin_t0 -1.0
 x237_v9_t0 slots_t0 -1.0
 x237_v9_t0 window_x237 1.0
 x238_v9_t0 obj 1.2224702711147133
 x238_v9_t0 one_v9 1.0
 x238_v9_t0 teammax_t0 1.0
 x238_v9_t0 teammin_t0 -1.0
 x238_v9_t0 slots_t0 -1.0
 x238_v9_t0 window_x238 1.0
 x239_v9_t0 obj 1.2224702711147133
 x239_v9_t0 one_v9 1.0
 x239_v9_t0 teammax_t0 1.0
 x239_v9_t0 teammin_t0 -1.0
 x239_v9_t0 slots_t0 -1.0
 x239_v9_t0 window_x239 1.0
 x240_v9_t0 obj 1.2254702435263956
 x240_v9_t0 one_v9 1.0
 x240_v9_t0 teammax_t0 1.0
 x240_v9_t0 teammin_t0 -1.0
 x240_v9_t0 slots_t0 -1.0
 x240_v9_t0 window_x240 1.0
 x241_v10_t0 obj 1.4321031800276713
 x241_v10_t0 one_v10 1.0
 x241_v10_t0 teammax_t0 1.0
 x241_v10_t0 teammin_t0 -1.0
 x241_v10_t0 slots_t0 -1.0
 x241_v10_t0 window_x241 1.0
 x242_v10_t0 obj 1.4552310999262665
 x242_v10_t0 one_v10 1.0
 x242_v10_t0 teammax_t0 1.0
 x242_v10_t0 teammin_t0 -1.0
 x242_v10_t0 slots_t0 -1.0
 x242_v10_t0 window_x242 1.0
 x243_v10_t0 obj 1.468274564343544
 x243_v10_t0 one_v10 1.0
 x243_v10_t0 teammax_t0 1.0
 x243_v10_t0 teammin_t0 -1.0
 x243_v10_t0 slots_t0 -1.0
 x243_v10_t0 window_x243 1.0
 x244_v10_t0 obj 1.4693172840036692
 x244_v10_t0 one_v10 1.0
 x244_v10_t0 teammax_t0 1.0
 x244_v10_t0 teammin_t0 -1.0
 x244_v10_t0 slots_t0 -1.0
 x244_v10_t0 window_x244 1.0
 x245_v10_t0 obj 1.5451252474910953
 x245_v10_t0 one_v10 1.0
 x245_v10_t0 teammax_t0 1.0
 x245_v10_t0 teammin_t0 -1.0
 x245_v10_t0 slots_t0 -1.0
 x245_v10_t0 window_x245 1.0
 x246_v11_t0 obj 1.3592349449833838
 x246_v11_t0 one_v11 1.0
 x246_v11_t0 teammax_t0 1.0
 x246_v11_t0 teammin_t0 -1.0
 x246_v11_t0 slots_t0 -1.0
 x246_v11_t0 window_x246 1.0
 x247_v11_t0 obj 1.3592349449833838
 x247_v11_t0 one_v11 1.0
 x247_v11_t0 teammax_t0 1.0
 x247_v11_t0 teammin_t0 -1.0
 x247_v11_t0 slots_t0 -1.0
 x247_v11_t0 window_x247 1.0
 x248_v11_t0 obj 1.4692227669484426
 x248_v11_t0 one_v11 1.0
 x248_v11_t0 teammax_t0 1.0
 x248_v11_t0 teammin_t0 -1.0
 x248_v11_t0 slots_t0 -1.0
 x248_v11_t0 window_x248 1.0
 x249_v11_t0 obj 1.4692227669484426
 x249_v11_t0 one_v11 1.0
 x249_v11_t0 teammax_t0 1.0
 x249_v11_t0 teammin_t0 -1.0
 x249_v11_t0 slots_t0 -1.0
 x249_v11_t0 window_x249 1.0
 x250_v11_t0 obj 1.4701130787003134
 x250_v11_t0 one_v11 1.0
 x250_v11_t0 teammax_t0 1.0
 x250_v11_t0 teammin_t0 -1.0
 x250_v11_t0 slots_t0 -1.0
 x250_v11_t0 window_x250 1.0
 x251_v0_t1 obj 1.3656054408431595
 x251_v0_t1 one_v0 1.0
 x251_v0_t1 teammax_t1 1.0
 x251_v0_t1 teammin_t1 -1.0
 x251_v0_t1 slots_t1 -1.0
 x251_v0_t1 window_x251 1.0
 x252_v0_t1 obj 1.365626925278367
 x252_v0_t1 one_v0 1.0
 x252_v0_t1 teammax_t1 1.0
 x252_v0_t1 teammin_t1 -1.0
 x252_v0_t1 slots_t1 -1.0
 x252_v0_t1 window_x252 1.0
 x253_v0_t1 obj 1.3656054408431595
 x253_v0_t1 one_v0 1.0
 x253_v0_t1 teammax_t1 1.0
 x253_v0_t1 teammin_t1 -1.0
 x253_v0_t1 slots_t1 -1.0
 x253_v0_t1 window_x253 1.0
 x254_v0_t1 obj 1.365626925278367
 x254_v0_t1 one_v0 1.0
 x254_v0_t1 teammax_t1 1.0
 x254_v0_t1 teammin_t1 -1.0
 x254_v0_t1 slots_t1 -1.0
 x254_v0_t1 window_x254 1.0
 x255_v0_t1 obj 1.398800982457307
 x255_v0_t1 one_v0 1.0
 x255_v0_t1 teammax_t1 1.0
 x255_v0_t1 teammin_t1 -1.0
 x255_v0_t1 slots_t1 -1.0
 x255_v0_t1 window_x255 1.0
 x256_v1_t1 obj 1.3932054222593169
 x256_v1_t1 one_v1 1.0
 x256_v1_t1 teammax_t1 1.0
 x256_v1_t1 teammin_t1 -1.0
 x256_v1_t1 slots_t1 -1.0
 x256_v1_t1 window_x256 1.0
 x257_v1_t1 obj 1.3932407012614791
 x257_v1_t1 one_v1 1.0
 x257_v1_t1 teammax_t1 1.0
 x257_v1_t1 teammin_t1 -1.0
 x257_v1_t1 slots_t1 -1.0
 x257_v1_t1 window_x257 1.0
 x258_v1_t1 obj 1.4265522426580652
 x258_v1_t1 one_v1 1.0
 x258_v1_t1 teammax_t1 1.0
 x258_v1_t1 teammin_t1 -1.0
 x258_v1_t1 slots_t1 -1.0
 x258_v1_t1 window_x258 1.0
 x259_v1_t1 obj 1.4620758323268959
 x259_v1_t1 one_v1 1.0
 x259_v1_t1 teammax_t1 1.0
 x259_v1_t1 teammin_t1 -1.0
 x259_v1_t1 slots_t1 -1.0
 x259_v1_t1 window_x259 1.0
 x260_v1_t1 obj 1.4845824182589067
 x260_v1_t1 one_v1 1.0
 x260_v1_t1 teammax_t1 1.0
 x260_v1_t1 teammin_t1 -1.0
 x260_v1_t1 slots_t1 -1.0
 x260_v1_t1 window_x260 1.0
 x261_v2_t1 obj 1.2760349179423986
 x261_v2_t1 one_v2 1.0
 x261_v2_t1 teammax_t1 1.0
 x261_v2_t1 teammin_t1 -1.0
 x261_v2_t1 slots_t1 -1.0
 x261_v2_t1 window_x261 1.0
 x262_v2_t1 obj 1.2950288590199392
 x262_v2_t1 one_v2 1.0
 x262_v2_t1 teammax_t1 1.0
 x262_v2_t1 teammin_t1 -1.0
 x262_v2_t1 slots_t1 -1.0
 x262_v2_t1 window_x262 1.0
 x263_v2_t1 obj 1.3089659861568943
 x263_v2_t1 one_v2 1.0
 x263_v2_t1 teammax_t1 1.0
 x263_v2_t1 teammin_t1 -1.0
 x263_v2_t1 slots_t1 -1.0
 x263_v2_t1 window_x263 1.0
 x264_v2_t1 obj 1.327959927234435
 x264_v2_t1 one_v2 1.0
 x264_v2_t1 teammax_t1 1.0
 x264_v2_t1 teammin_t1 -1.0
 x264_v2_t1 slots_t1 -1.0
 x264_v2_t1 window_x264 1.0
 x265_v2_t1 obj 1.342560358001918
 x265_v2_t1 one_v2 1.0
 x265_v2_t1 teammax_t1 1.0
 x265_v2_t1 teammin_t1 -1.0
 x265_v2_t1 slots_t1 -1.0
 x265_v2_t1 window_x265 1.0
 x266_v3_t1 obj 1.2932598604530259
 x266_v3_t1 one_v3 1.0
 x266_v3_t1 teammax_t1 1.0
 x266_v3_t1 teammin_t1 -1.0
 x266_v3_t1 slots_t1 -1.0
 x266_v3_t1 window_x266 1.0
 x267_v3_t1 obj 1.2926840538323883
 x267_v3_t1 one_v3 1.0
 x267_v3_t1 teammax_t1 1.0
 x267_v3_t1 teammin_t1 -1.0
 x267_v3_t1 slots_t1 -1.0
 x267_v3_t1 window_x267 1.0
 x268_v3_t1 obj 1.293378500625264
 x268_v3_t1 one_v3 1.0
 x268_v3_t1 teammax_t1 1.0
 x268_v3_t1 teammin_t1 -1.0
 x268_v3_t1 slots_t1 -1.0
 x268_v3_t1 window_x268 1.0
 x269_v3_t1 obj 1.2926840538323883
 x269_v3_t1 one_v3 1.0
 x269_v3_t1 teammax_t1 1.0
 x269_v3_t1 teammin_t1 -1.0
 x269_v3_t1 slots_t1 -1.0
 x269_v3_t1 window_x269 1.0
 x270_v3_t1 obj 1.3259334742009818
 x270_v3_t1 one_v3 1.0
 x270_v3_t1 teammax_t1 1.0
 x270_v3_t1 teammin_t1 -1.0
 x270_v3_t1 slots_t1 -1.0
 x270_v3_t1 window_x270 1.0
 x271_v4_t1 obj 1.1288693374415208
 x271_v4_t1 one_v4 1.0
 x271_v4_t1 teammax_t1 1.0
 x271_v4_t1 teammin_t1 -1.0
 x271_v4_t1 slots_t1 -1.0
 x271_v4_t1 window_x271 1.0
 x272_v4_t1 obj 1.128859541679552
 x272_v4_t1 one_v4 1.0
 x272_v4_t1 teammax_t1 1.0
 x272_v4_t1 teammin_t1 -1.0
 x272_v4_t1 slots_t1 -1.0
 x272_v4_t1 window_x272 1.0
 x273_v4_t1 obj 1.130546009852063
 x273_v4_t1 one_v4 1.0
 x273_v4_t1 teammax_t1 1.0
 x273_v4_t1 teammin_t1 -1.0
 x273_v4_t1 slots_t1 -1.0
 x273_v4_t1 window_x273 1.0
 x274_v4_t1 obj 1.130536214090094
 x274_v4_t1 one_v4 1.0
 x274_v4_t1 teammax_t1 1.0
 x274_v4_t1 teammin_t1 -1.0
 x274_v4_t1 slots_t1 -1.0
 x274_v4_t1 window_x274 1.0
 x275_v4_t1 obj 1.13697441724349
 x275_v4_t1 one_v4 1.0
 x275_v4_t1 teammax_t1 1.0
 x275_v4_t1 teammin_t1 -1.0
 x275_v4_t1 slots_t1 -1.0
 x275_v4_t1 window_x275 1.0
 x276_v5_t1 obj 1.2516215800302453
 x276_v5_t1 one_v5 1.0
 x276_v5_t1 teammax_t1 1.0
 x276_v5_t1 teammin_t1 -1.0
 x276_v5_t1 slots_t1 -1.0
 x276_v5_t1 window_x276 1.0
 x277_v5_t1 obj 1.269534884592045
 x277_v5_t1 one_v5 1.0
 x277_v5_t1 teammax_t1 1.0
 x277_v5_t1 teammin_t1 -1.0
 x277_v5_t1 slots_t1 -1.0
 x277_v5_t1 window_x277 1.0
 x278_v5_t1 obj 1.2784714909260193
 x278_v5_t1 one_v5 1.0
 x278_v5_t1 teammax_t1 1.0
 x278_v5_t1 teammin_t1 -1.0
 x278_v5_t1 slots_t1 -1.0
 x278_v5_t1 window_x278 1.0
 x279_v5_t1 obj 1.2784351475271936
 x279_v5_t1 one_v5 1.0
 x279_v5_t1 teammax_t1 1.0
 x279_v5_t1 teammin_t1 -1.0
 x279_v5_t1 slots_t1 -1.0
 x279_v5_t1 window_x279 1.0
 x280_v5_t1 obj 1.284182949910167
 x280_v5_t1 one_v5 1.0
 x280_v5_t1 teammax_t1 1.0
 x280_v5_t1 teammin_t1 -1.0
 x280_v5_t1 slots_t1 -1.0
 x280_v5_t1 window_x280 1.0
 x281_v6_t1 obj 1.0508340867261239
 x281_v6_t1 one_v6 1.0
 x281_v6_t1 teammax_t1 1.0
 x281_v6_t1 teammin_t1 -1.0
 x281_v6_t1 slots_t1 -1.0
 x281_v6_t1 window_x281 1.0
 x282_v6_t1 obj 1.0508340867261239
 x282_v6_t1 one_v6 1.0
 x282_v6_t1 teammax_t1 1.0
 x282_v6_t1 teammin_t1 -1.0
 x282_v6_t1 slots_t1 -1.0
 x282_v6_t1 window_x282 1.0
 x283_v6_t1 obj 1.0508340867261239
 x283_v6_t1 one_v6 1.0
 x283_v6_t1 teammax_t1 1.0
 x283_v6_t1 teammin_t1 -1.0
 x283_v6_t1 slots_t1 -1.0
 x283_v6_t1 window_x283 1.0
 x284_v6_t1 obj 1.0508340867261239
 x284_v6_t1 one_v6 1.0
 x284_v6_t1 teammax_t1 1.0
 x284_v6_t1 teammin_t1 -1.0
 x284_v6_t1 slots_t1 -1.0
 x284_v6_t1 window_x284 1.0
 x285_v6_t1 obj 1.084052550952107
 x285_v6_t1 one_v6 1.0
 x285_v6_t1 teammax_t1 1.0
 x285_v6_t1 teammin_t1 -1.0
 x285_v6_t1 slots_t1 -1.0
 x285_v6_t1 window_x285 1.0
 x286_v7_t1 obj 1.1914124120605165
 x286_v7_t1 one_v7 1.0
 x286_v7_t1 teammax_t1 1.0
 x286_v7_t1 teammin_t1 -1.0
 x286_v7_t1 slots_t1 -1.0
 x286_v7_t1 window_x286 1.0
 x287_v7_t1 obj 1.1914124120605165
 x287_v7_t1 one_v7 1.0
 x287_v7_t1 teammax_t1 1.0
 x287_v7_t1 teammin_t1 -1.0
 x287_v7_t1 slots_t1 -1.0
 x287_v7_t1 window_x287 1.0
 x288_v7_t1 obj 1.2243278907051105
 x288_v7_t1 one_v7 1.0
 x288_v7_t1 teammax_t1 1.0
 x288_v7_t1 teammin_t1 -1.0
 x288_v7_t1 slots_t1 -1.0
 x288_v7_t1 window_x288 1.0
 x289_v7_t1 obj 1.550388395434985
 x289_v7_t1 one_v7 1.0
 x289_v7_t1 teammax_t1 1.0
 x289_v7_t1 teammin_t1 -1.0
 x289_v7_t1 slots_t1 -1.0
 x289_v7_t1 window_x289 1.0
 x290_v7_t1 obj 1.5503839352274822
 x290_v7_t1 one_v7 1.0
 x290_v7_t1 teammax_t1 1.0
 x290_v7_t1 teammin_t1 -1.0
 x290_v7_t1 slots_t1 -1.0
 x290_v7_t1 window_x290 1.0
 x291_v8_t1 obj 0.9919060380404447
 x291_v8_t1 one_v8 1.0
 x291_v8_t1 teammax_t1 1.0
 x291_v8_t1 teammin_t1 -1.0
 x291_v8_t1 slots_t1 -1.0
 x291_v8_t1 window_x291 1.0
 x292_v8_t1 obj 0.9919060380404447
 x292_v8_t1 one_v8 1.0
 x292_v8_t1 teammax_t1 1.0
 x292_v8_t1 teammin_t1 -1.0
 x292_v8_t1 slots_t1 -1.0
 x292_v8_t1 window_x292 1.0
 x293_v8_t1 obj 0.9919060380404447
 x293_v8_t1 one_v8 1.0
 x293_v8_t1 teammax_t1 1.0
 x293_v8_t1 teammin_t1 -1.0
 x293_v8_t1 slots_t1 -1.0
 x293_v8_t1 window_x293 1.0
 x294_v8_t1 obj 0.9919060380404447
 x294_v8_t1 one_v8 1.0
 x294_v8_t1 teammax_t1 1.0
 x294_v8_t1 teammin_t1 -1.0
 x294_v8_t1 slots_t1 -1.0
 x294_v8_t1 window_x294 1.0
 x295_v8_t1 obj 1.0021466788988773
 x295_v8_t1 one_v8 1.0
 x295_v8_t1 teammax_t1 1.0
 x295_v8_t1 teammin_t1 -1.0
 x295_v8_t1 slots_t1 -1.0
 x295_v8_t1 window_x295 1.0
 x296_v9_t1 obj 1.1791429316013682
 x296_v9_t1 one_v9 1.0
 x296_v9_t1 teammax_t1 1.0
 x296_v9_t1 teammin_t1 -1.0
 x296_v9_t1 slots_t1 -1.0
 x296_v9_t1 window_x296 1.0
 x297_v9_t1 obj 1.179113807038314
 x297_v9_t1 one_v9 1.0
 x297_v9_t1 teammax_t1 1.0
 x297_v9_t1 teammin_t1 -1.0
 x297_v9_t1 slots_t1 -1.0
 x297_v9_t1 window_x297 1.0
 x298_v9_t1 obj 1.211783467192347
 x298_v9_t1 one_v9 1.0
 x298_v9_t1 teammax_t1 1.0
 x298_v9_t1 teammin_t1 -1.0
 x298_v9_t1 slots_t1 -1.0
 x298_v9_t1 window_x298 1.0
 x299_v9_t1 obj 1.282847398768645
 x299_v9_t1 one_v9 1.0
 x299_v9_t1 teammax_t1 1.0
 x299_v9_t1 teammin_t1 -1.0
 x299_v9_t1 slots_t1 -1.0
 x299_v9_t1 window_x299 1.0
 x300_v9_t1 obj 1.282847398768645
 x300_v9_t1 one_v9 1.0
 x300_v9_t1 teammax_t1 1.0
 x300_v9_t1 teammin_t1 -1.0
 x300_v9_t1 slots_t1 -1.0
 x300_v9_t1 window_x300 1.0
 x301_v10_t1 obj 1.4963998537780236
 x301_v10_t1 one_v10 1.0
 x301_v10_t1 teammax_t1 1.0
 x301_v10_t1 teammin_t1 -1.0
 x301_v10_t1 slots_t1 -1.0
 x301_v10_t1 window_x301 1.0
 x302_v10_t1 obj 1.5195277736766188
 x302_v10_t1 one_v10 1.0
 x302_v10_t1 teammax_t1 1.0
 x302_v10_t1 teammin_t1 -1.0
 x302_v10_t1 slots_t1 -1.0
 x302_v10_t1 window_x302 1.0
 x303_v10_t1 obj 1.530338707030344
 x303_v10_t1 one_v10 1.0
 x303_v10_t1 teammax_t1 1.0
 x303_v10_t1 teammin_t1 -1.0
 x303_v10_t1 slots_t1 -1.0
 x303_v10_t1 window_x303 1.0
 x304_v10_t1 obj 1.5534666269289392
 x304_v10_t1 one_v10 1.0
 x304_v10_t1 teammax_t1 1.0
 x304_v10_t1 teammin_t1 -1.0
 x304_v10_t1 slots_t1 -1.0
 x304_v10_t1 window_x304 1.0
 x305_v10_t1 obj 1.533613957754022
 x305_v10_t1 one_v10 1.0
 x305_v10_t1 teammax_t1 1.0
 x305_v10_t1 teammin_t1 -1.0
 x305_v10_t1 slots_t1 -1.0
 x305_v10_t1 window_x305 1.0
 x306_v11_t1 obj 1.4215416991753256
 x306_v11_t1 one_v11 1.0
 x306_v11_t1 teammax_t1 1.0
 x306_v11_t1 teammin_t1 -1.0
 x306_v11_t1 slots_t1 -1.0
 x306_v11_t1 window_x306 1.0
 x307_v11_t1 obj 1.4215416991753256
 x307_v11_t1 one_v11 1.0
 x307_v11_t1 teammax_t1 1.0
 x307_v11_t1 teammin_t1 -1.0
 x307_v11_t1 slots_t1 -1.0
 x307_v11_t1 window_x307 1.0
 x308_v11_t1 obj 1.4549151560267388
 x308_v11_t1 one_v11 1.0
 x308_v11_t1 teammax_t1 1.0
 x308_v11_t1 teammin_t1 -1.0
 x308_v11_t1 slots_t1 -1.0
 x308_v11_t1 window_x308 1.0
 x309_v11_t1 obj 1.4549151560267388
 x309_v11_t1 one_v11 1.0
 x309_v11_t1 teammax_t1 1.0
 x309_v11_t1 teammin_t1 -1.0
 x309_v11_t1 slots_t1 -1.0
 x309_v11_t1 window_x309 1.0
 x310_v11_t1 obj 1.5593055965989717
 x310_v11_t1 one_v11 1.0
 x310_v11_t1 teammax_t1 1.0
 x310_v11_t1 teammin_t1 -1.0
 x310_v11_t1 slots_t1 -1.0
 x310_v11_t1 window_x310 1.0
 x311_v0_t2 obj 0.9305137344231631
 x311_v0_t2 one_v0 1.0
 x311_v0_t2 teammax_t2 1.0
 x311_v0_t2 teammin_t2 -1.0
 x311_v0_t2 slots_t2 -1.0
 x311_v0_t2 window_x311 1.0
 x312_v0_t2 obj 0.9305137344231631
 x312_v0_t2 one_v0 1.0
 x312_v0_t2 teammax_t2 1.0
 x312_v0_t2 teammin_t2 -1.0
 x312_v0_t2 slots_t2 -1.0
 x312_v0_t2 window_x312 1.0
 x313_v0_t2 obj 0.9305137344231631
 x313_v0_t2 one_v0 1.0
 x313_v0_t2 teammax_t2 1.0
 x313_v0_t2 teammin_t2 -1.0
 x313_v0_t2 slots_t2 -1.0
 x313_v0_t2 window_x313 1.0
 x314_v0_t2 obj 0.9305137344231631
 x314_v0_t2 one_v0 1.0
 x314_v0_t2 teammax_t2 1.0
 x314_v0_t2 teammin_t2 -1.0
 x314_v0_t2 slots_t2 -1.0
 x314_v0_t2 window_x314 1.0
 x315_v0_t2 obj 0.9305137344231631
 x315_v0_t2 one_v0 1.0
 x315_v0_t2 teammax_t2 1.0
 x315_v0_t2 teammin_t2 -1.0
 x315_v0_t2 slots_t2 -1.0
 x315_v0_t2 window_x315 1.0
 x316_v1_t2 obj 1.3800910808893303
 x316_v1_t2 one_v1 1.0
 x316_v1_t2 teammax_t2 1.0
 x316_v1_t2 teammin_t2 -1.0
 x316_v1_t2 slots_t2 -1.0
 x316_v1_t2 window_x316 1.0
 x317_v1_t2 obj 1.3861021302175454
 x317_v1_t2 one_v1 1.0
 x317_v1_t2 teammax_t2 1.0
 x317_v1_t2 teammin_t2 -1.0
 x317_v1_t2 slots_t2 -1.0
 x317_v1_t2 window_x317 1.0
 x318_v1_t2 obj 1.39000607864324
 x318_v1_t2 one_v1 1.0
 x318_v1_t2 teammax_t2 1.0
 x318_v1_t2 teammin_t2 -1.0
 x318_v1_t2 slots_t2 -1.0
 x318_v1_t2 window_x318 1.0
 x319_v1_t2 obj 1.515533716739251
 x319_v1_t2 one_v1 1.0
 x319_v1_t2 teammax_t2 1.0
 x319_v1_t2 teammin_t2 -1.0
 x319_v1_t2 slots_t2 -1.0
 x319_v1_t2 window_x319 1.0
 x320_v1_t2 obj 1.5215447660674664
 x320_v1_t2 one_v1 1.0
 x320_v1_t2 teammax_t2 1.0
 x320_v1_t2 teammin_t2 -1.0
 x320_v1_t2 slots_t2 -1.0
 x320_v1_t2 window_x320 1.0
 x321_v2_t2 obj 1.345956084663446
 x321_v2_t2 one_v2 1.0
 x321_v2_t2 teammax_t2 1.0
 x321_v2_t2 teammin_t2 -1.0
 x321_v2_t2 slots_t2 -1.0
 x321_v2_t2 window_x321 1.0
 x322_v2_t2 obj 1.351923311774483
 x322_v2_t2 one_v2 1.0
 x322_v2_t2 teammax_t2 1.0
 x322_v2_t2 teammin_t2 -1.0
 x322_v2_t2 slots_t2 -1.0
 x322_v2_t2 window_x322 1.0
 x323_v2_t2 obj 1.3557383997373758
 x323_v2_t2 one_v2 1.0
 x323_v2_t2 teammax_t2 1.0
 x323_v2_t2 teammin_t2 -1.0
 x323_v2_t2 slots_t2 -1.0
 x323_v2_t2 window_x323 1.0
 x324_v2_t2 obj 1.4558833059696465
 x324_v2_t2 one_v2 1.0
 x324_v2_t2 teammax_t2 1.0
 x324_v2_t2 teammin_t2 -1.0
 x324_v2_t2 slots_t2 -1.0
 x324_v2_t2 window_x324 1.0
 x325_v2_t2 obj 1.4618505330806837
 x325_v2_t2 one_v2 1.0
 x325_v2_t2 teammax_t2 1.0
 x325_v2_t2 teammin_t2 -1.0
 x325_v2_t2 slots_t2 -1.0
 x325_v2_t2 window_x325 1.0
 x326_v3_t2 obj 0.8496497248585264
 x326_v3_t2 one_v3 1.0
 x326_v3_t2 teammax_t2 1.0
 x326_v3_t2 teammin_t2 -1.0
 x326_v3_t2 slots_t2 -1.0
 x326_v3_t2 window_x326 1.0
 x327_v3_t2 obj 0.8497683650307646
 x327_v3_t2 one_v3 1.0
 x327_v3_t2 teammax_t2 1.0
 x327_v3_t2 teammin_t2 -1.0
 x327_v3_t2 slots_t2 -1.0
 x327_v3_t2 window_x327 1.0
 x328_v3_t2 obj 0.8555898150693295
 x328_v3_t2 one_v3 1.0
 x328_v3_t2 teammax_t2 1.0
 x328_v3_t2 teammin_t2 -1.0
 x328_v3_t2 slots_t2 -1.0
 x328_v3_t2 window_x328 1.0
 x329_v3_t2 obj 0.8557084552415677
 x329_v3_t2 one_v3 1.0
 x329_v3_t2 teammax_t2 1.0
 x329_v3_t2 teammin_t2 -1.0
 x329_v3_t2 slots_t2 -1.0
 x329_v3_t2 window_x329 1.0
 x330_v3_t2 obj 0.8593498762063538
 x330_v3_t2 one_v3 1.0
 x330_v3_t2 teammax_t2 1.0
 x330_v3_t2 teammin_t2 -1.0
 x330_v3_t2 slots_t2 -1.0
 x330_v3_t2 window_x330 1.0
 x331_v4_t2 obj 1.1435917039464398
 x331_v4_t2 one_v4 1.0
 x331_v4_t2 teammax_t2 1.0
 x331_v4_t2 teammin_t2 -1.0
 x331_v4_t2 slots_t2 -1.0
 x331_v4_t2 window_x331 1.0
 x332_v4_t2 obj 1.1495506502152286
 x332_v4_t2 one_v4 1.0
 x332_v4_t2 teammax_t2 1.0
 x332_v4_t2 teammin_t2 -1.0
 x332_v4_t2 slots_t2 -1.0
 x332_v4_t2 window_x332 1.0
 x333_v4_t2 obj 1.1533489467074483
 x333_v4_t2 one_v4 1.0
 x333_v4_t2 teammax_t2 1.0
 x333_v4_t2 teammin_t2 -1.0
 x333_v4_t2 slots_t2 -1.0
 x333_v4_t2 window_x333 1.0
 x334_v4_t2 obj 1.1949619335625052
 x334_v4_t2 one_v4 1.0
 x334_v4_t2 teammax_t2 1.0
 x334_v4_t2 teammin_t2 -1.0
 x334_v4_t2 slots_t2 -1.0
 x334_v4_t2 window_x334 1.0
 x335_v4_t2 obj 1.1384633670366608
 x335_v4_t2 one_v4 1.0
 x335_v4_t2 teammax_t2 1.0
 x335_v4_t2 teammin_t2 -1.0
 x335_v4_t2 slots_t2 -1.0
 x335_v4_t2 window_x335 1.0
 x336_v5_t2 obj 1.2974987581655784
 x336_v5_t2 one_v5 1.0
 x336_v5_t2 teammax_t2 1.0
 x336_v5_t2 teammin_t2 -1.0
 x336_v5_t2 slots_t2 -1.0
 x336_v5_t2 window_x336 1.0
 x337_v5_t2 obj 1.303427017349755
 x337_v5_t2 one_v5 1.0
 x337_v5_t2 teammax_t2 1.0
 x337_v5_t2 teammin_t2 -1.0
 x337_v5_t2 slots_t2 -1.0
 x337_v5_t2 window_x337 1.0
 x338_v5_t2 obj 1.3071630881328187
 x338_v5_t2 one_v5 1.0
 x338_v5_t2 teammax_t2 1.0
 x338_v5_t2 teammin_t2 -1.0
 x338_v5_t2 slots_t2 -1.0
 x338_v5_t2 window_x338 1.0
 x339_v5_t2 obj 1.2914858043179946
 x339_v5_t2 one_v5 1.0
 x339_v5_t2 teammax_t2 1.0
 x339_v5_t2 teammin_t2 -1.0
 x339_v5_t2 slots_t2 -1.0
 x339_v5_t2 window_x339 1.0
 x340_v5_t2 obj 1.2914858043179946
 x340_v5_t2 one_v5 1.0
 x340_v5_t2 teammax_t2 1.0
 x340_v5_t2 teammin_t2 -1.0
 x340_v5_t2 slots_t2 -1.0
 x340_v5_t2 window_x340 1.0
 x341_v6_t2 obj 0.5787445741455801
 x341_v6_t2 one_v6 1.0
 x341_v6_t2 teammax_t2 1.0
 x341_v6_t2 teammin_t2 -1.0
 x341_v6_t2 slots_t2 -1.0
 x341_v6_t2 window_x341 1.0
 x342_v6_t2 obj 0.5797729731192192
 x342_v6_t2 one_v6 1.0
 x342_v6_t2 teammax_t2 1.0
 x342_v6_t2 teammin_t2 -1.0
 x342_v6_t2 slots_t2 -1.0
 x342_v6_t2 window_x342 1.0
 x343_v6_t2 obj 0.584744828336747
 x343_v6_t2 one_v6 1.0
 x343_v6_t2 teammax_t2 1.0
 x343_v6_t2 teammin_t2 -1.0
 x343_v6_t2 slots_t2 -1.0
 x343_v6_t2 window_x343 1.0
 x344_v6_t2 obj 0.5857732273103862
 x344_v6_t2 one_v6 1.0
 x344_v6_t2 teammax_t2 1.0
 x344_v6_t2 teammin_t2 -1.0
 x344_v6_t2 slots_t2 -1.0
 x344_v6_t2 window_x344 1.0
 x345_v6_t2 obj 0.5886268869326732
 x345_v6_t2 one_v6 1.0
 x345_v6_t2 teammax_t2 1.0
 x345_v6_t2 teammin_t2 -1.0
 x345_v6_t2 slots_t2 -1.0
 x345_v6_t2 window_x345 1.0
 x346_v7_t2 obj 0.7732827463069372
 x346_v7_t2 one_v7 1.0
 x346_v7_t2 teammax_t2 1.0
 x346_v7_t2 teammin_t2 -1.0
 x346_v7_t2 slots_t2 -1.0
 x346_v7_t2 window_x346 1.0
 x347_v7_t2 obj 0.7732827463069372
 x347_v7_t2 one_v7 1.0
 x347_v7_t2 teammax_t2 1.0
 x347_v7_t2 teammin_t2 -1.0
 x347_v7_t2 slots_t2 -1.0
 x347_v7_t2 window_x347 1.0
 x348_v7_t2 obj 0.7732827463069372
 x348_v7_t2 one_v7 1.0
 x348_v7_t2 teammax_t2 1.0
 x348_v7_t2 teammin_t2 -1.0
 x348_v7_t2 slots_t2 -1.0
 x348_v7_t2 window_x348 1.0
 x349_v7_t2 obj 0.7732827463069372
 x349_v7_t2 one_v7 1.0
 x349_v7_t2 teammax_t2 1.0
 x349_v7_t2 teammin_t2 -1.0
 x349_v7_t2 slots_t2 -1.0
 x349_v7_t2 window_x349 1.0
 x350_v7_t2 obj 0.8783933163466742
 x350_v7_t2 one_v7 1.0
 x350_v7_t2 teammax_t2 1.0
 x350_v7_t2 teammin_t2 -1.0
 x350_v7_t2 slots_t2 -1.0
 x350_v7_t2 window_x350 1.0
 x351_v8_t2 obj 0.9288638766947293
 x351_v8_t2 one_v8 1.0
 x351_v8_t2 teammax_t2 1.0
 x351_v8_t2 teammin_t2 -1.0
 x351_v8_t2 slots_t2 -1.0
 x351_v8_t2 window_x351 1.0
 x352_v8_t2 obj 0.9348075434739505
 x352_v8_t2 one_v8 1.0
 x352_v8_t2 teammax_t2 1.0
 x352_v8_t2 teammin_t2 -1.0
 x352_v8_t2 slots_t2 -1.0
 x352_v8_t2 window_x352 1.0
 x353_v8_t2 obj 0.9383536802553136
 x353_v8_t2 one_v8 1.0
 x353_v8_t2 teammax_t2 1.0
 x353_v8_t2 teammin_t2 -1.0
 x353_v8_t2 slots_t2 -1.0
 x353_v8_t2 window_x353 1.0
 x354_v8_t2 obj 0.9226747413619839
 x354_v8_t2 one_v8 1.0
 x354_v8_t2 teammax_t2 1.0
 x354_v8_t2 teammin_t2 -1.0
 x354_v8_t2 slots_t2 -1.0
 x354_v8_t2 window_x354 1.0
 x355_v8_t2 obj 0.9226747413619839
 x355_v8_t2 one_v8 1.0
 x355_v8_t2 teammax_t2 1.0
 x355_v8_t2 teammin_t2 -1.0
 x355_v8_t2 slots_t2 -1.0
 x355_v8_t2 window_x355 1.0
 x356_v9_t2 obj 0.7379369686822634
 x356_v9_t2 one_v9 1.0
 x356_v9_t2 teammax_t2 1.0
 x356_v9_t2 teammin_t2 -1.0
 x356_v9_t2 slots_t2 -1.0
 x356_v9_t2 window_x356 1.0
 x357_v9_t2 obj 0.7438735723012124
 x357_v9_t2 one_v9 1.0
 x357_v9_t2 teammax_t2 1.0
 x357_v9_t2 teammin_t2 -1.0
 x357_v9_t2 slots_t2 -1.0
 x357_v9_t2 window_x357 1.0
 x358_v9_t2 obj 0.7476265635046346
 x358_v9_t2 one_v9 1.0
 x358_v9_t2 teammax_t2 1.0
 x358_v9_t2 teammin_t2 -1.0
 x358_v9_t2 slots_t2 -1.0
 x358_v9_t2 window_x358 1.0
 x359_v9_t2 obj 0.8114085641567598
 x359_v9_t2 one_v9 1.0
 x359_v9_t2 teammax_t2 1.0
 x359_v9_t2 teammin_t2 -1.0
 x359_v9_t2 slots_t2 -1.0
 x359_v9_t2 window_x359 1.0
 x360_v9_t2 obj 0.8114085641567598
 x360_v9_t2 one_v9 1.0
 x360_v9_t2 teammax_t2 1.0
 x360_v9_t2 teammin_t2 -1.0
 x360_v9_t2 slots_t2 -1.0
 x360_v9_t2 window_x360 1.0
 x361_v10_t2 obj 1.4956840592615523
 x361_v10_t2 one_v10 1.0
 x361_v10_t2 teammax_t2 1.0
 x361_v10_t2 teammin_t2 -1.0
 x361_v10_t2 slots_t2 -1.0
 x361_v10_t2 window_x361 1.0
 x362_v10_t2 obj 1.5017575116107698
 x362_v10_t2 one_v10 1.0
 x362_v10_t2 teammax_t2 1.0
 x362_v10_t2 teammin_t2 -1.0
 x362_v10_t2 slots_t2 -1.0
 x362_v10_t2 window_x362 1.0
 x363_v10_t2 obj 1.5057879977080755
 x363_v10_t2 one_v10 1.0
 x363_v10_t2 teammax_t2 1.0
 x363_v10_t2 teammin_t2 -1.0
 x363_v10_t2 slots_t2 -1.0
 x363_v10_t2 window_x363 1.0
 x364_v10_t2 obj 1.6452168503302678
 x364_v10_t2 one_v10 1.0
 x364_v10_t2 teammax_t2 1.0
 x364_v10_t2 teammin_t2 -1.0
 x364_v10_t2 slots_t2 -1.0
 x364_v10_t2 window_x364 1.0
 x365_v10_t2 obj 1.651290302679485
 x365_v10_t2 one_v10 1.0
 x365_v10_t2 teammax_t2 1.0
 x365_v10_t2 teammin_t2 -1.0
 x365_v10_t2 slots_t2 -1.0
 x365_v10_t2 window_x365 1.0
 x366_v11_t2 obj 1.4270734995874759
 x366_v11_t2 one_v11 1.0
 x366_v11_t2 teammax_t2 1.0
 x366_v11_t2 teammin_t2 -1.0
 x366_v11_t2 slots_t2 -1.0
 x366_v11_t2 window_x366 1.0
 x367_v11_t2 obj 1.4330873565218991
 x367_v11_t2 one_v11 1.0
 x367_v11_t2 teammax_t2 1.0
 x367_v11_t2 teammin_t2 -1.0
 x367_v11_t2 slots_t2 -1.0
 x367_v11_t2 window_x367 1.0
 x368_v11_t2 obj 1.4369969980686428
 x368_v11_t2 one_v11 1.0
 x368_v11_t2 teammax_t2 1.0
 x368_v11_t2 teammin_t2 -1.0
 x368_v11_t2 slots_t2 -1.0
 x368_v11_t2 window_x368 1.0
 x369_v11_t2 obj 1.4270734995874759
 x369_v11_t2 one_v11 1.0
 x369_v11_t2 teammax_t2 1.0
 x369_v11_t2 teammin_t2 -1.0
 x369_v11_t2 slots_t2 -1.0
 x369_v11_t2 window_x369 1.0
 x370_v11_t2 obj 1.4330873565218991
 x370_v11_t2 one_v11 1.0
 x370_v11_t2 teammax_t2 1.0
 x370_v11_t2 teammin_t2 -1.0
 x370_v11_t2 slots_t2 -1.0
 x370_v11_t2 window_x370 1.0
 y0 obj -2.5
 y0 teammax_t0 -12.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -12.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -5.0
 y2 teammax_t2 -12.0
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
 z_t0_11 obj -0.09090909090909091
 z_t0_11 slots_t0 1.0
 z_t0_12 obj -0.08333333333333333
 z_t0_12 slots_t0 1.0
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
 tot_t0_0 window_x191 -1.0
 tot_t0_0 window_x192 -1.0
 tot_t0_0 window_x193 -1.0
 tot_t0_0 window_x194 -1.0
 tot_t0_0 window_x195 -1.0
 tot_t0_0 window_x196 -1.0
 tot_t0_0 window_x197 -1.0
 tot_t0_0 window_x198 -1.0
 tot_t0_0 window_x199 -1.0
 tot_t0_0 window_x200 -1.0
 tot_t0_0 window_x201 -1.0
 tot_t0_0 window_x202 -1.0
 tot_t0_0 window_x203 -1.0
 tot_t0_0 window_x204 -1.0
 tot_t0_0 window_x205 -1.0
 tot_t0_0 window_x206 -1.0
 tot_t0_0 window_x207 -1.0
 tot_t0_0 window_x208 -1.0
 tot_t0_0 window_x209 -1.0
 tot_t0_0 window_x210 -1.0
 tot_t0_0 window_x211 -1.0
 tot_t0_0 window_x212 -1.0
 tot_t0_0 window_x213 -1.0
 tot_t0_0 window_x214 -1.0
 tot_t0_0 window_x215 -1.0
 tot_t0_0 window_x216 -1.0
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
 z_t1_12 obj -0.08333333333333333
 z_t1_12 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
 tot_t1_0 window_x60 -1.0
 tot_t1_0 window_x61 -1.0
 tot_t1_0 window_x62 -1.0
 tot_t1_0 window_x63 -1.0
 tot_t1_0 window_x64 -1.0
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
 tot_t1_0 window_x251 -1.0
 tot_t1_0 window_x252 -1.0
 tot_t1_0 window_x253 -1.0
 tot_t1_0 window_x254 -1.0
 tot_t1_0 window_x255 -1.0
 tot_t1_0 window_x256 -1.0
 tot_t1_0 window_x257 -1.0
 tot_t1_0 window_x258 -1.0
 tot_t1_0 window_x259 -1.0
 tot_t1_0 window_x260 -1.0
 tot_t1_0 window_x261 -1.0
 tot_t1_0 window_x262 -1.0
 tot_t1_0 window_x263 -1.0
 tot_t1_0 window_x264 -1.0
 tot_t1_0 window_x265 -1.0
 tot_t1_0 window_x266 -1.0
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
 z_t2_12 obj -0.08333333333333333
 z_t2_12 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
 tot_t2_0 window_x124 -1.0
 tot_t2_0 window_x125 -1.0
 tot_t2_0 window_x126 -1.0
 tot_t2_0 window_x127 -1.0
 tot_t2_0 window_x128 -1.0
 tot_t2_0 window_x129 -1.0
 tot_t2_0 window_x130 -1.0
 tot_t2_0 window_x131 -1.0
 tot_t2_0 window_x132 -1.0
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
 tot_t2_0 window_x311 -1.0
 tot_t2_0 window_x312 -1.0
 tot_t2_0 window_x313 -1.0
 tot_t2_0 window_x314 -1.0
 tot_t2_0 window_x315 -1.0
 tot_t2_0 window_x316 -1.0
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
 tot_t2_0 window_x367 -1.0
 tot_t2_0 window_x368 -1.0
 tot_t2_0 window_x369 -1.0
 tot_t2_0 window_x370 -1.0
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
 rhs one_v11 1.0
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v1_t0
 BV bnd x2_v1_t0
 BV bnd x3_v1_t0
 BV bnd x4_v1_t0
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v2_t0
 BV bnd x8_v2_t0
 BV bnd x9_v2_t0
 BV bnd x10_v2_t0
 BV bnd x11_v2_t0
 BV bnd x12_v2_t0
 BV bnd x13_v3_t0
 BV bnd x14_v3_t0
 BV bnd x15_v3_t0
 BV bnd x16_v3_t0
 BV bnd x17_v3_t0
 BV bnd x18_v3_t0
 BV bnd x19_v4_t0
 BV bnd x20_v4_t0
 BV bnd x21_v4_t0
 BV bnd x22_v4_t0
 BV bnd x23_v4_t0
 BV bnd x24_v5_t0
 BV bnd x25_v5_t0
 BV bnd x26_v5_t0
 BV bnd x27_v5_t0
 BV bnd x28_v6_t0
 BV bnd x29_v6_t0
 BV bnd x30_v6_t0
 BV bnd x31_v7_t0
 BV bnd x32_v7_t0
 BV bnd x33_v7_t0
 BV bnd x34_v7_t0
 BV bnd x35_v7_t0
 BV bnd x36_v7_t0
 BV bnd x37_v7_t0
 BV bnd x38_v8_t0
 BV bnd x39_v8_t0
 BV bnd x40_v8_t0
 BV bnd x41_v8_t0
 BV bnd x42_v8_t0
 BV bnd x43_v8_t0
 BV bnd x44_v9_t0
 BV bnd x45_v9_t0
 BV bnd x46_v9_t0
 BV bnd x47_v9_t0
 BV bnd x48_v9_t0
 BV bnd x49_v9_t0
 BV bnd x50_v10_t0
 BV bnd x51_v10_t0
 BV bnd x52_v10_t0
 BV bnd x53_v10_t0
 BV bnd x54_v10_t0
 BV bnd x55_v11_t0
 BV bnd x56_v11_t0
 BV bnd x57_v11_t0
 BV bnd x58_v11_t0
 BV bnd x59_v11_t0
 BV bnd x60_v0_t1
 BV bnd x61_v0_t1
 BV bnd x62_v1_t1
 BV bnd x63_v1_t1
 BV bnd x64_v1_t1
 BV bnd x65_v1_t1
 BV bnd x66_v1_t1
 BV bnd x67_v1_t1
 BV bnd x68_v2_t1
 BV bnd x69_v2_t1
 BV bnd x70_v2_t1
 BV bnd x71_v2_t1
 BV bnd x72_v2_t1
 BV bnd x73_v2_t1
 BV bnd x74_v3_t1
 BV bnd x75_v3_t1
 BV bnd x76_v3_t1
 BV bnd x77_v3_t1
 BV bnd x78_v3_t1
 BV bnd x79_v3_t1
 BV bnd x80_v4_t1
 BV bnd x81_v4_t1
 BV bnd x82_v4_t1
 BV bnd x83_v4_t1
 BV bnd x84_v4_t1
 BV bnd x85_v5_t1
 BV bnd x86_v5_t1
 BV bnd x87_v5_t1
 BV bnd x88_v5_t1
 BV bnd x89_v6_t1
 BV bnd x90_v6_t1
 BV bnd x91_v6_t1
 BV bnd x92_v7_t1
 BV bnd x93_v7_t1
 BV bnd x94_v7_t1
 BV bnd x95_v7_t1
 BV bnd x96_v7_t1
 BV bnd x97_v7_t1
 BV bnd x98_v7_t1
 BV bnd x99_v8_t1
 BV bnd x100_v8_t1
 BV bnd x101_v8_t1
 BV bnd x102_v8_t1
 BV bnd x103_v8_t1
 BV bnd x104_v8_t1
 BV bnd x105_v9_t1
 BV bnd x106_v9_t1
 BV bnd x107_v9_t1
 BV bnd x108_v9_t1
 BV bnd x109_v9_t1
 BV bnd x110_v9_t1
 BV bnd x111_v9_t1
 BV bnd x112_v10_t1
 BV bnd x113_v10_t1
 BV bnd x114_v10_t1
 BV bnd x115_v10_t1
 BV bnd x116_v10_t1
 BV bnd x117_v11_t1
 BV bnd x118_v11_t1
 BV bnd x119_v11_t1
 BV bnd x120_v11_t1
 BV bnd x121_v11_t1
 BV bnd x122_v11_t1
 BV bnd x123_v11_t1
 BV bnd x124_v0_t2
 BV bnd x125_v0_t2
 BV bnd x126_v1_t2
 BV bnd x127_v1_t2
 BV bnd x128_v1_t2
 BV bnd x129_v1_t2
 BV bnd x130_v1_t2
 BV bnd x131_v1_t2
 BV bnd x132_v1_t2
 BV bnd x133_v2_t2
 BV bnd x134_v2_t2
 BV bnd x135_v2_t2
 BV bnd x136_v2_t2
 BV bnd x137_v2_t2
 BV bnd x138_v2_t2
 BV bnd x139_v2_t2
 BV bnd x140_v3_t2
 BV bnd x141_v3_t2
 BV bnd x142_v3_t2
 BV bnd x143_v3_t2
 BV bnd x144_v3_t2
 BV bnd x145_v4_t2
 BV bnd x146_v4_t2
 BV bnd x147_v4_t2
 BV bnd x148_v4_t2
 BV bnd x149_v4_t2
 BV bnd x150_v4_t2
 BV bnd x151_v4_t2
 BV bnd x152_v5_t2
 BV bnd x153_v5_t2
 BV bnd x154_v5_t2
 BV bnd x155_v5_t2
 BV bnd x156_v5_t2
 BV bnd x157_v6_t2
 BV bnd x158_v6_t2
 BV bnd x159_v6_t2
 BV bnd x160_v7_t2
 BV bnd x161_v7_t2
 BV bnd x162_v7_t2
 BV bnd x163_v7_t2
 BV bnd x164_v7_t2
 BV bnd x165_v7_t2
 BV bnd x166_v8_t2
 BV bnd x167_v8_t2
 BV bnd x168_v8_t2
 BV bnd x169_v8_t2
 BV bnd x170_v8_t2
 BV bnd x171_v8_t2
 BV bnd x172_v8_t2
 BV bnd x173_v9_t2
 BV bnd x174_v9_t2
 BV bnd x175_v9_t2
 BV bnd x176_v9_t2
 BV bnd x177_v9_t2
 BV bnd x178_v9_t2
 BV bnd x179_v10_t2
 BV bnd x180_v10_t2
 BV bnd x181_v10_t2
 BV bnd x182_v10_t2
 BV bnd x183_v10_t2
 BV bnd x184_v10_t2
 BV bnd x185_v11_t2
 BV bnd x186_v11_t2
 BV bnd x187_v11_t2
 BV bnd x188_v11_t2
 BV bnd x189_v11_t2
 BV bnd x190_v11_t2
 BV bnd x191_v0_t0
 BV bnd x192_v0_t0
 BV bnd x193_v0_t0
 BV bnd x194_v0_t0
 BV bnd x195_v0_t0
 BV bnd x196_v1_t0
 BV bnd x197_v1_t0
 BV bnd x198_v1_t0
 BV bnd x199_v1_t0
 BV bnd x200_v1_t0
 BV bnd x201_v2_t0
 BV bnd x202_v2_t0
 BV bnd x203_v2_t0
 BV bnd x204_v2_t0
 BV bnd x205_v2_t0
 BV bnd x206_v3_t0
 BV bnd x207_v3_t0
 BV bnd x208_v3_t0
 BV bnd x209_v3_t0
 BV bnd x210_v3_t0
 BV bnd x211_v4_t0
 BV bnd x212_v4_t0
 BV bnd x213_v4_t0
 BV bnd x214_v4_t0
 BV bnd x215_v4_t0
 BV bnd x216_v5_t0
 BV bnd x217_v5_t0
 BV bnd x218_v5_t0
 BV bnd x219_v5_t0
 BV bnd x220_v5_t0
 BV bnd x221_v6_t0
 BV bnd x222_v6_t0
 BV bnd x223_v6_t0
 BV bnd x224_v6_t0
 BV bnd x225_v6_t0
 BV bnd x226_v7_t0
 BV bnd x227_v7_t0
 BV bnd x228_v7_t0
 BV bnd x229_v7_t0
 BV bnd x230_v7_t0
 BV bnd x231_v8_t0
 BV bnd x232_v8_t0
 BV bnd x233_v8_t0
 BV bnd x234_v8_t0
 BV bnd x235_v8_t0
 BV bnd x236_v9_t0
 BV bnd x237_v9_t0
 BV bnd x238_v9_t0
 BV bnd x239_v9_t0
 BV bnd x240_v9_t0
 BV bnd x241_v10_t0
 BV bnd x242_v10_t0
 BV bnd x243_v10_t0
 BV bnd x244_v10_t0
 BV bnd x245_v10_t0
 BV bnd x246_v11_t0
 BV bnd x247_v11_t0
 BV bnd x248_v11_t0
 BV bnd x249_v11_t0
 BV bnd x250_v11_t0
 BV bnd x251_v0_t1
 BV bnd x252_v0_t1
 BV bnd x253_v0_t1
 BV bnd x254_v0_t1
 BV bnd x255_v0_t1
 BV bnd x256_v1_t1
 BV bnd x257_v1_t1
 BV bnd x258_v1_t1
 BV bnd x259_v1_t1
 BV bnd x260_v1_t1
 BV bnd x261_v2_t1
 BV bnd x262_v2_t1
 BV bnd x263_v2_t1
 BV bnd x264_v2_t1
 BV bnd x265_v2_t1
 BV bnd x266_v3_t1
 BV bnd x267_v3_t1
 BV bnd x268_v3_t1
 BV bnd x269_v3_t1
 BV bnd x270_v3_t1
 BV bnd x271_v4_t1
 BV bnd x272_v4_t1
 BV bnd x273_v4_t1
 BV bnd x274_v4_t1
 BV bnd x275_v4_t1
 BV bnd x276_v5_t1
 BV bnd x277_v5_t1
 BV bnd x278_v5_t1
 BV bnd x279_v5_t1
 BV bnd x280_v5_t1
 BV bnd x281_v6_t1
 BV bnd x282_v6_t1
 BV bnd x283_v6_t1
 BV bnd x284_v6_t1
 BV bnd x285_v6_t1
 BV bnd x286_v7_t1
 BV bnd x287_v7_t1
 BV bnd x288_v7_t1
 BV bnd x289_v7_t1
 BV bnd x290_v7_t1
 BV bnd x291_v8_t1
 BV bnd x292_v8_t1
 BV bnd x293_v8_t1
 BV bnd x294_v8_t1
 BV bnd x295_v8_t1
 BV bnd x296_v9_t1
 BV bnd x297_v9_t1
 BV bnd x298_v9_t1
 BV bnd x299_v9_t1
 BV bnd x300_v9_t1
 BV bnd x301_v10_t1
 BV bnd x302_v10_t1
 BV bnd x303_v10_t1
 BV bnd x304_v10_t1
 BV bnd x305_v10_t1
 BV bnd x306_v11_t1
 BV bnd x307_v11_t1
 BV bnd x308_v11_t1
 BV bnd x309_v11_t1
 BV bnd x310_v11_t1
 BV bnd x311_v0_t2
 BV bnd x312_v0_t2
 BV bnd x313_v0_t2
 BV bnd x314_v0_t2
 BV bnd x315_v0_t2
 BV bnd x316_v1_t2
 BV bnd x317_v1_t2
 BV bnd x318_v1_t2
 BV bnd x319_v1_t2
 BV bnd x320_v1_t2
 BV bnd x321_v2_t2
 BV bnd x322_v2_t2
 BV bnd x323_v2_t2
 BV bnd x324_v2_t2
 BV bnd x325_v2_t2
 BV bnd x326_v3_t2
 BV bnd x327_v3_t2
 BV bnd x328_v3_t2
 BV bnd x329_v3_t2
 BV bnd x330_v3_t2
 BV bnd x331_v4_t2
 BV bnd x332_v4_t2
 BV bnd x333_v4_t2
 BV bnd x334_v4_t2
 BV bnd x335_v4_t2
 BV bnd x336_v5_t2
 BV bnd x337_v5_t2
 BV bnd x338_v5_t2
 BV bnd x339_v5_t2
 BV bnd x340_v5_t2
 BV bnd x341_v6_t2
 BV bnd x342_v6_t2
 BV bnd x343_v6_t2
 BV bnd x344_v6_t2
 BV bnd x345_v6_t2
 BV bnd x346_v7_t2
 BV bnd x347_v7_t2
 BV bnd x348_v7_t2
 BV bnd x349_v7_t2
 BV bnd x350_v7_t2
 BV bnd x351_v8_t2
 BV bnd x352_v8_t2
 BV bnd x353_v8_t2
 BV bnd x354_v8_t2
 BV bnd x355_v8_t2
 BV bnd x356_v9_t2
 BV bnd x357_v9_t2
 BV bnd x358_v9_t2
 BV bnd x359_v9_t2
 BV bnd x360_v9_t2
 BV bnd x361_v10_t2
 BV bnd x362_v10_t2
 BV bnd x363_v10_t2
 BV bnd x364_v10_t2
 BV bnd x365_v10_t2
 BV bnd x366_v11_t2
 BV bnd x367_v11_t2
 BV bnd x368_v11_t2
 BV bnd x369_v11_t2
 BV bnd x370_v11_t2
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
 UP bnd z_t0_11 1.0
 UP bnd z_t0_12 1.0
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
 UP bnd z_t1_12 1.0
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
 UP bnd z_t2_12 1.0
 BV bnd tot_t2_0
ENDATA
