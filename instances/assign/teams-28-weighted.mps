NAME teams-28-weighted
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
 L one_v4
 L one_v5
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x179
 L window_x180
 L window_x181
 L window_x182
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.9229862086559458
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.6863527713421801
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.2437404766654758
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.9343792220458815
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.2497818467914188
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.9187474982835588
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.911881265024607
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.9118349370195411
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v0_t0 obj 0.9961538262866412
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x9_v1_t0 obj 0.7880283253468544
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.7880283253468544
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.7880283253468544
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.7880283253468544
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.7880283253468544
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.7880283253468544
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 0.7880283253468544
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 0.7880283253468544
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v1_t0 obj 0.7880283253468544
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x18_v1_t0 obj 0.7880283253468544
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x19_v1_t0 obj 0.7880283253468544
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x20_v1_t0 obj 0.7880283253468544
 x20_v1_t0 one_v1 1.0
 x20_v1_t0 teammax_t0 1.0
 x20_v1_t0 teammin_t0 -1.0
 x20_v1_t0 slots_t0 -1.0
 x20_v1_t0 window_x20 1.0
 x21_v2_t0 obj 0.6098027567511197
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 0.6098027567511197
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 0.6098027567511197
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v2_t0 obj 0.6098027567511197
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x25_v2_t0 obj 0.6098027567511197
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x26_v2_t0 obj 0.6098027567511197
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x27_v2_t0 obj 0.6098027567511197
 x27_v2_t0 one_v2 1.0
 x27_v2_t0 teammax_t0 1.0
 x27_v2_t0 teammin_t0 -1.0
 x27_v2_t0 slots_t0 -1.0
 x27_v2_t0 window_x27 1.0
 x28_v2_t0 obj 0.6098027567511197
 x28_v2_t0 one_v2 1.0
 x28_v2_t0 teammax_t0 1.0
 x28_v2_t0 teammin_t0 -1.0
 x28_v2_t0 slots_t0 -1.0
 x28_v2_t0 window_x28 1.0
 x29_v2_t0 obj 0.6098027567511197
 x29_v2_t0 one_v2 1.0
 x29_v2_t0 teammax_t0 1.0
 x29_v2_t0 teammin_t0 -1.0
 x29_v2_t0 slots_t0 -1.0
 x29_v2_t0 window_x29 1.0
 x30_v2_t0 obj 1.0241507350000505
 x30_v2_t0 one_v2 1.0
 x30_v2_t0 teammax_t0 1.0
 x30_v2_t0 teammin_t0 -1.0
 x30_v2_t0 slots_t0 -1.0
 x30_v2_t0 window_x30 1.0
 x31_v3_t0 obj 0.6220345033430682
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v3_t0 obj 0.6220345033430682
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x33_v3_t0 obj 0.6220345033430682
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x34_v3_t0 obj 0.6220345033430682
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x35_v3_t0 obj 0.6365582464724581
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x36_v3_t0 obj 0.6220345033430682
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x37_v3_t0 obj 0.6220345033430682
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x38_v3_t0 obj 0.6220345033430682
 x38_v3_t0 one_v3 1.0
 x38_v3_t0 teammax_t0 1.0
 x38_v3_t0 teammin_t0 -1.0
 x38_v3_t0 slots_t0 -1.0
 x38_v3_t0 window_x38 1.0
 x39_v3_t0 obj 0.6220345033430682
 x39_v3_t0 one_v3 1.0
 x39_v3_t0 teammax_t0 1.0
 x39_v3_t0 teammin_t0 -1.0
 x39_v3_t0 slots_t0 -1.0
 x39_v3_t0 window_x39 1.0
 x40_v3_t0 obj 0.6220345033430682
 x40_v3_t0 one_v3 1.0
 x40_v3_t0 teammax_t0 1.0
 x40_v3_t0 teammin_t0 -1.0
 x40_v3_t0 slots_t0 -1.0
 x40_v3_t0 window_x40 1.0
 x41_v3_t0 obj 0.6220345033430682
 x41_v3_t0 one_v3 1.0
 x41_v3_t0 teammax_t0 1.0
 x41_v3_t0 teammin_t0 -1.0
 x41_v3_t0 slots_t0 -1.0
 x41_v3_t0 window_x41 1.0
 x42_v4_t0 obj 0.9440579227327957
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x43_v4_t0 obj 0.9440579227327957
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x44_v4_t0 obj 0.9440579227327957
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x45_v4_t0 obj 0.9440579227327957
 x45_v4_t0 one_v4 1.0
 x45_v4_t0 teammax_t0 1.0
 x45_v4_t0 teammin_t0 -1.0
 x45_v4_t0 slots_t0 -1.0
 x45_v4_t0 window_x45 1.0
 x46_v4_t0 obj 0.9440579227327957
 x46_v4_t0 one_v4 1.0
 x46_v4_t0 teammax_t0 1.0
 x46_v4_t0 teammin_t0 -1.0
 x46_v4_t0 slots_t0 -1.0
 x46_v4_t0 window_x46 1.0
 x47_v4_t0 obj 0.9440579227327957
 x47_v4_t0 one_v4 1.0
 x47_v4_t0 teammax_t0 1.0
 x47_v4_t0 teammin_t0 -1.0
 x47_v4_t0 slots_t0 -1.0
 x47_v4_t0 window_x47 1.0
 x48_v4_t0 obj 0.9440579227327957
 x48_v4_t0 one_v4 1.0
 x48_v4_t0 teammax_t0 1.0
 x48_v4_t0 teammin_t0 -1.0
 x48_v4_t0 slots_t0 -1.0
 x48_v4_t0 window_x48 1.0
 x49_v4_t0 obj 0.984854146567933
 x49_v4_t0 one_v4 1.0
 x49_v4_t0 teammax_t0 1.0
 x49_v4_t0 teammin_t0 -1.0
 x49_v4_t0 slots_t0 -1.0
 x49_v4_t0 window_x49 1.0
 x50_v4_t0 obj 0.9440579227327957
 x50_v4_t0 one_v4 1.0
 x50_v4_t0 teammax_t0 1.0
 x50_v4_t0 teammin_t0 -1.0
 x50_v4_t0 slots_t0 -1.0
 x50_v4_t0 window_x50 1.0
 x51_v4_t0 obj 0.9440579227327957
 x51_v4_t0 one_v4 1.0
 x51_v4_t0 teammax_t0 1.0
 x51_v4_t0 teammin_t0 -1.0
 x51_v4_t0 slots_t0 -1.0
 x51_v4_t0 window_x51 1.0
 x52_v4_t0 obj 0.9440579227327957
 x52_v4_t0 one_v4 1.0
 x52_v4_t0 teammax_t0 1.0
 x52_v4_t0 teammin_t0 -1.0
 x52_v4_t0 slots_t0 -1.0
 x52_v4_t0 window_x52 1.0
 x53_v5_t0 obj 0.6374914292801553
 x53_v5_t0 one_v5 1.0
 x53_v5_t0 teammax_t0 1.0
 x53_v5_t0 teammin_t0 -1.0
 x53_v5_t0 slots_t0 -1.0
 x53_v5_t0 window_x53 1.0
 x54_v5_t0 obj 0.6374914292801553
 x54_v5_t0 one_v5 1.0
 x54_v5_t0 teammax_t0 1.0
 x54_v5_t0 teammin_t0 -1.0
 x54_v5_t0 slots_t0 -1.0
 x54_v5_t0 window_x54 1.0
 x55_v5_t0 obj 0.6374914292801553
 x55_v5_t0 one_v5 1.0
 x55_v5_t0 teammax_t0 1.0
 x55_v5_t0 teammin_t0 -1.0
 x55_v5_t0 slots_t0 -1.0
 x55_v5_t0 window_x55 1.0
 x56_v5_t0 obj 0.6374914292801553
 x56_v5_t0 one_v5 1.0
 x56_v5_t0 teammax_t0 1.0
 x56_v5_t0 teammin_t0 -1.0
 x56_v5_t0 slots_t0 -1.0
 x56_v5_t0 window_x56 1.0
 x57_v5_t0 obj 0.6374914292801553
 x57_v5_t0 one_v5 1.0
 x57_v5_t0 teammax_t0 1.0
 x57_v5_t0 teammin_t0 -1.0
 x57_v5_t0 slots_t0 -1.0
 x57_v5_t0 window_x57 1.0
 x58_v5_t0 obj 0.6374914292801553
 x58_v5_t0 one_v5 1.0
 x58_v5_t0 teammax_t0 1.0
 x58_v5_t0 teammin_t0 -1.0
 x58_v5_t0 slots_t0 -1.0
 x58_v5_t0 window_x58 1.0
 x59_v5_t0 obj 0.6374914292801553
 x59_v5_t0 one_v5 1.0
 x59_v5_t0 teammax_t0 1.0
 x59_v5_t0 teammin_t0 -1.0
 x59_v5_t0 slots_t0 -1.0
 x59_v5_t0 window_x59 1.0
 x60_v5_t0 obj 0.6374914292801553
 x60_v5_t0 one_v5 1.0
 x60_v5_t0 teammax_t0 1.0
 x60_v5_t0 teammin_t0 -1.0
 x60_v5_t0 slots_t0 -1.0
 x60_v5_t0 window_x60 1.0
 x61_v5_t0 obj 0.6374914292801553
 x61_v5_t0 one_v5 1.0
 x61_v5_t0 teammax_t0 1.0
 x61_v5_t0 teammin_t0 -1.0
 x61_v5_t0 slots_t0 -1.0
 x61_v5_t0 window_x61 1.0
 x62_v5_t0 obj 0.6374914292801553
 x62_v5_t0 one_v5 1.0
 x62_v5_t0 teammax_t0 1.0
 x62_v5_t0 teammin_t0 -1.0
 x62_v5_t0 slots_t0 -1.0
 x62_v5_t0 window_x62 1.0
 x63_v5_t0 obj 0.6374914292801553
 x63_v5_t0 one_v5 1.0
 x63_v5_t0 teammax_t0 1.0
 x63_v5_t0 teammin_t0 -1.0
 x63_v5_t0 slots_t0 -1.0
 x63_v5_t0 window_x63 1.0
 x64_v0_t1 obj 0.7661018972550555
 x64_v0_t1 one_v0 1.0
 x64_v0_t1 teammax_t1 1.0
 x64_v0_t1 teammin_t1 -1.0
 x64_v0_t1 slots_t1 -1.0
 x64_v0_t1 window_x64 1.0
 x65_v0_t1 obj 0.7612327569520944
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x66_v0_t1 obj 0.7612327569520944
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x67_v0_t1 obj 0.7612327569520944
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x68_v0_t1 obj 0.7612327569520944
 x68_v0_t1 one_v0 1.0
 x68_v0_t1 teammax_t1 1.0
 x68_v0_t1 teammin_t1 -1.0
 x68_v0_t1 slots_t1 -1.0
 x68_v0_t1 window_x68 1.0
 x69_v0_t1 obj 0.7612327569520944
 x69_v0_t1 one_v0 1.0
 x69_v0_t1 teammax_t1 1.0
 x69_v0_t1 teammin_t1 -1.0
 x69_v0_t1 slots_t1 -1.0
 x69_v0_t1 window_x69 1.0
 x70_v0_t1 obj 0.7612327569520944
 x70_v0_t1 one_v0 1.0
 x70_v0_t1 teammax_t1 1.0
 x70_v0_t1 teammin_t1 -1.0
 x70_v0_t1 slots_t1 -1.0
 x70_v0_t1 window_x70 1.0
 x71_v0_t1 obj 0.7612327569520944
 x71_v0_t1 one_v0 1.0
 x71_v0_t1 teammax_t1 1.0
 x71_v0_t1 teammin_t1 -1.0
 x71_v0_t1 slots_t1 -1.0
 x71_v0_t1 window_x71 1.0
 x72_v1_t1 obj 0.6231485188290923
 x72_v1_t1 one_v1 1.0
 x72_v1_t1 teammax_t1 1.0
 x72_v1_t1 teammin_t1 -1.0
 x72_v1_t1 slots_t1 -1.0
 x72_v1_t1 window_x72 1.0
 x73_v1_t1 obj 0.6231485188290923
 x73_v1_t1 one_v1 1.0
 x73_v1_t1 teammax_t1 1.0
 x73_v1_t1 teammin_t1 -1.0
 x73_v1_t1 slots_t1 -1.0
 x73_v1_t1 window_x73 1.0
 x74_v1_t1 obj 0.6231485188290923
 x74_v1_t1 one_v1 1.0
 x74_v1_t1 teammax_t1 1.0
 x74_v1_t1 teammin_t1 -1.0
 x74_v1_t1 slots_t1 -1.0
 x74_v1_t1 window_x74 1.0
 x75_v1_t1 obj 0.6231485188290923
 x75_v1_t1 one_v1 1.0
 x75_v1_t1 teammax_t1 1.0
 x75_v1_t1 teammin_t1 -1.0
 x75_v1_t1 slots_t1 -1.0
 x75_v1_t1 window_x75 1.0
 x76_v1_t1 obj 0.6231485188290923
 x76_v1_t1 one_v1 1.0
 x76_v1_t1 teammax_t1 1.0
 x76_v1_t1 teammin_t1 -1.0
 x76_v1_t1 slots_t1 -1.0
 x76_v1_t1 window_x76 1.0
 x77_v1_t1 obj 0.6231485188290923
 x77_v1_t1 one_v1 1.0
 x77_v1_t1 teammax_t1 1.0
 x77_v1_t1 teammin_t1 -1.0
 x77_v1_t1 slots_t1 -1.0
 x77_v1_t1 window_x77 1.0
 x78_v1_t1 obj 0.6231485188290923
 x78_v1_t1 one_v1 1.0
 x78_v1_t1 teammax_t1 1.0
 x78_v1_t1 teammin_t1 -1.0
 x78_v1_t1 slots_t1 -1.0
 x78_v1_t1 window_x78 1.0
 x79_v1_t1 obj 0.6231485188290923
 x79_v1_t1 one_v1 1.0
 x79_v1_t1 teammax_t1 1.0
 x79_v1_t1 teammin_t1 -1.0
 x79_v1_t1 slots_t1 -1.0
 x79_v1_t1 window_x79 1.0
 x80_v1_t1 obj 0.6231485188290923
 x80_v1_t1 one_v1 1.0
 x80_v1_t1 teammax_t1 1.0
 x80_v1_t1 teammin_t1 -1.0
 x80_v1_t1 slots_t1 -1.0
 x80_v1_t1 window_x80 1.0
 x81_v1_t1 obj 0.6231485188290923
 x81_v1_t1 one_v1 1.0
 x81_v1_t1 teammax_t1 1.0
 x81_v1_t1 teammin_t1 -1.0
 x81_v1_t1 slots_t1 -1.0
 x81_v1_t1 window_x81 1.0
 x82_v1_t1 obj 0.6231485188290923
 x82_v1_t1 one_v1 1.0
 x82_v1_t1 teammax_t1 1.0
 x82_v1_t1 teammin_t1 -1.0
 x82_v1_t1 slots_t1 -1.0
 x82_v1_t1 window_x82 1.0
 x83_v2_t1 obj 0.5804263973198015
 x83_v2_t1 one_v2 1.0
 x83_v2_t1 teammax_t1 1.0
 x83_v2_t1 teammin_t1 -1.0
 x83_v2_t1 slots_t1 -1.0
 x83_v2_t1 window_x83 1.0
 x84_v2_t1 obj 0.5804263973198015
 x84_v2_t1 one_v2 1.0
 x84_v2_t1 teammax_t1 1.0
 x84_v2_t1 teammin_t1 -1.0
 x84_v2_t1 slots_t1 -1.0
 x84_v2_t1 window_x84 1.0
 x85_v2_t1 obj 0.5804263973198015
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x86_v2_t1 obj 0.5804263973198015
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x87_v2_t1 obj 0.5804263973198015
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x88_v2_t1 obj 0.5804263973198015
 x88_v2_t1 one_v2 1.0
 x88_v2_t1 teammax_t1 1.0
 x88_v2_t1 teammin_t1 -1.0
 x88_v2_t1 slots_t1 -1.0
 x88_v2_t1 window_x88 1.0
 x89_v2_t1 obj 0.5804263973198015
 x89_v2_t1 one_v2 1.0
 x89_v2_t1 teammax_t1 1.0
 x89_v2_t1 teammin_t1 -1.0
 x89_v2_t1 slots_t1 -1.0
 x89_v2_t1 window_x89 1.0
 x90_v2_t1 obj 0.5804263973198015
 x90_v2_t1 one_v2 1.0
 x90_v2_t1 teammax_t1 1.0
 x90_v2_t1 teammin_t1 -1.0
 x90_v2_t1 slots_t1 -1.0
 x90_v2_t1 window_x90 1.0
 x91_v2_t1 obj 0.5804263973198015
 x91_v2_t1 one_v2 1.0
 x91_v2_t1 teammax_t1 1.0
 x91_v2_t1 teammin_t1 -1.0
 x91_v2_t1 slots_t1 -1.0
 x91_v2_t1 window_x91 1.0
 x92_v2_t1 obj 0.5804263973198015
 x92_v2_t1 one_v2 1.0
 x92_v2_t1 teammax_t1 1.0
 x92_v2_t1 teammin_t1 -1.0
 x92_v2_t1 slots_t1 -1.0
 x92_v2_t1 window_x92 1.0
 x93_v3_t1 obj 0.6930574010624833
 x93_v3_t1 one_v3 1.0
 x93_v3_t1 teammax_t1 1.0
 x93_v3_t1 teammin_t1 -1.0
 x93_v3_t1 slots_t1 -1.0
 x93_v3_t1 window_x93 1.0
 x94_v3_t1 obj 0.6930574010624833
 x94_v3_t1 one_v3 1.0
 x94_v3_t1 teammax_t1 1.0
 x94_v3_t1 teammin_t1 -1.0
 x94_v3_t1 slots_t1 -1.0
 x94_v3_t1 window_x94 1.0
 x95_v3_t1 obj 0.6930574010624833
 x95_v3_t1 one_v3 1.0
 x95_v3_t1 teammax_t1 1.0
 x95_v3_t1 teammin_t1 -1.0
 x95_v3_t1 slots_t1 -1.0
 x95_v3_t1 window_x95 1.0
 x96_v3_t1 obj 0.6930574010624833
 x96_v3_t1 one_v3 1.0
 x96_v3_t1 teammax_t1 1.0
 x96_v3_t1 teammin_t1 -1.0
 x96_v3_t1 slots_t1 -1.0
 x96_v3_t1 window_x96 1.0
 x97_v3_t1 obj 0.6930574010624833
 x97_v3_t1 one_v3 1.0
 x97_v3_t1 teammax_t1 1.0
 x97_v3_t1 teammin_t1 -1.0
 x97_v3_t1 slots_t1 -1.0
 x97_v3_t1 window_x97 1.0
 x98_v3_t1 obj 0.6930574010624833
 x98_v3_t1 one_v3 1.0
 x98_v3_t1 teammax_t1 1.0
 x98_v3_t1 teammin_t1 -1.0
 x98_v3_t1 slots_t1 -1.0
 x98_v3_t1 window_x98 1.0
 x99_v3_t1 obj 0.6930574010624833
 x99_v3_t1 one_v3 1.0
 x99_v3_t1 teammax_t1 1.0
 x99_v3_t1 teammin_t1 -1.0
 x99_v3_t1 slots_t1 -1.0
 x99_v3_t1 window_x99 1.0
 x100_v3_t1 obj 0.6930574010624833
 x100_v3_t1 one_v3 1.0
 x100_v3_t1 teammax_t1 1.0
 x100_v3_t1 teammin_t1 -1.0
 x100_v3_t1 slots_t1 -1.0
 x100_v3_t1 window_x100 1.0
 x101_v3_t1 obj 0.6930574010624833
 x101_v3_t1 one_v3 1.0
 x101_v3_t1 teammax_t1 1.0
 x101_v3_t1 teammin_t1 -1.0
 x101_v3_t1 slots_t1 -1.0
 x101_v3_t1 window_x101 1.0
 x102_v3_t1 obj 0.6930574010624833
 x102_v3_t1 one_v3 1.0
 x102_v3_t1 teammax_t1 1.0
 x102_v3_t1 teammin_t1 -1.0
 x102_v3_t1 slots_t1 -1.0
 x102_v3_t1 window_x102 1.0
 x103_v4_t1 obj 0.8950730766159959
 x103_v4_t1 one_v4 1.0
 x103_v4_t1 teammax_t1 1.0
 x103_v4_t1 teammin_t1 -1.0
 x103_v4_t1 slots_t1 -1.0
 x103_v4_t1 window_x103 1.0
 x104_v4_t1 obj 0.8950730766159959
 x104_v4_t1 one_v4 1.0
 x104_v4_t1 teammax_t1 1.0
 x104_v4_t1 teammin_t1 -1.0
 x104_v4_t1 slots_t1 -1.0
 x104_v4_t1 window_x104 1.0
 x105_v4_t1 obj 0.8950730766159959
 x105_v4_t1 one_v4 1.0
 x105_v4_t1 teammax_t1 1.0
 x105_v4_t1 teammin_t1 -1.0
 x105_v4_t1 slots_t1 -1.0
 x105_v4_t1 window_x105 1.0
 x106_v4_t1 obj 0.8950730766159959
 x106_v4_t1 one_v4 1.0
 x106_v4_t1 teammax_t1 1.0
 x106_v4_t1 teammin_t1 -1.0
 x106_v4_t1 slots_t1 -1.0
 x106_v4_t1 window_x106 1.0
 x107_v4_t1 obj 0.8950730766159959
 x107_v4_t1 one_v4 1.0
 x107_v4_t1 teammax_t1 1.0
 x107_v4_t1 teammin_t1 -1.0
 x107_v4_t1 slots_t1 -1.0
 x107_v4_t1 window_x107 1.0
 x108_v4_t1 obj 0.8950730766159959
 x108_v4_t1 one_v4 1.0
 x108_v4_t1 teammax_t1 1.0
 x108_v4_t1 teammin_t1 -1.0
 x108_v4_t1 slots_t1 -1.0
 x108_v4_t1 window_x108 1.0
 x109_v4_t1 obj 0.8166933522456264
 x109_v4_t1 one_v4 1.0
 x109_v4_t1 teammax_t1 1.0
 x109_v4_t1 teammin_t1 -1.0
 x109_v4_t1 slots_t1 -1.0
 x109_v4_t1 window_x109 1.0
 x110_v4_t1 obj 0.8950730766159959
 x110_v4_t1 one_v4 1.0
 x110_v4_t1 teammax_t1 1.0
 x110_v4_t1 teammin_t1 -1.0
 x110_v4_t1 slots_t1 -1.0
 x110_v4_t1 window_x110 1.0
 x111_v4_t1 obj 0.8950730766159959
 x111_v4_t1 one_v4 1.0
 x111_v4_t1 teammax_t1 1.0
 x111_v4_t1 teammin_t1 -1.0
 x111_v4_t1 slots_t1 -1.0
 x111_v4_t1 window_x111 1.0
 x112_v4_t1 obj 0.8950730766159959
 x112_v4_t1 one_v4 1.0
 x112_v4_t1 teammax_t1 1.0
 x112_v4_t1 teammin_t1 -1.0
 x112_v4_t1 slots_t1 -1.0
 x112_v4_t1 window_x112 1.0
 x113_v5_t1 obj 0.7144515194277954
 x113_v5_t1 one_v5 1.0
 x113_v5_t1 teammax_t1 1.0
 x113_v5_t1 teammin_t1 -1.0
 x113_v5_t1 slots_t1 -1.0
 x113_v5_t1 window_x113 1.0
 x114_v5_t1 obj 0.7144515194277954
 x114_v5_t1 one_v5 1.0
 x114_v5_t1 teammax_t1 1.0
 x114_v5_t1 teammin_t1 -1.0
 x114_v5_t1 slots_t1 -1.0
 x114_v5_t1 window_x114 1.0
 x115_v5_t1 obj 0.7144515194277954
 x115_v5_t1 one_v5 1.0
 x115_v5_t1 teammax_t1 1.0
 x115_v5_t1 teammin_t1 -1.0
 x115_v5_t1 slots_t1 -1.0
 x115_v5_t1 window_x115 1.0
 x116_v5_t1 obj 0.7144515194277954
 x116_v5_t1 one_v5 1.0
 x116_v5_t1 teammax_t1 1.0
 x116_v5_t1 teammin_t1 -1.0
 x116_v5_t1 slots_t1 -1.0
 x116_v5_t1 window_x116 1.0
 x117_v5_t1 obj 0.7144515194277954
 x117_v5_t1 one_v5 1.0
 x117_v5_t1 teammax_t1 1.0
 x117_v5_t1 teammin_t1 -1.0
 x117_v5_t1 slots_t1 -1.0
 x117_v5_t1 window_x117 1.0
 x118_v5_t1 obj 0.7144515194277954
 x118_v5_t1 one_v5 1.0
 x118_v5_t1 teammax_t1 1.0
 x118_v5_t1 teammin_t1 -1.0
 x118_v5_t1 slots_t1 -1.0
 x118_v5_t1 window_x118 1.0
 x119_v5_t1 obj 0.7144515194277954
 x119_v5_t1 one_v5 1.0
 x119_v5_t1 teammax_t1 1.0
 x119_v5_t1 teammin_t1 -1.0
 x119_v5_t1 slots_t1 -1.0
 x119_v5_t1 window_x119 1.0
 x120_v5_t1 obj 0.7144515194277954
 x120_v5_t1 one_v5 1.0
 x120_v5_t1 teammax_t1 1.0
 x120_v5_t1 teammin_t1 -1.0
 x120_v5_t1 slots_t1 -1.0
 x120_v5_t1 window_x120 1.0
 x121_v5_t1 obj 0.7144515194277954
 x121_v5_t1 one_v5 1.0
 x121_v5_t1 teammax_t1 1.0
 x121_v5_t1 teammin_t1 -1.0
 x121_v5_t1 slots_t1 -1.0
 x121_v5_t1 window_x121 1.0
 x122_v5_t1 obj 0.7144515194277954
 x122_v5_t1 one_v5 1.0
 x122_v5_t1 teammax_t1 1.0
 x122_v5_t1 teammin_t1 -1.0
 x122_v5_t1 slots_t1 -1.0
 x122_v5_t1 window_x122 1.0
 x123_v0_t2 obj 0.8437570240690251
 x123_v0_t2 one_v0 1.0
 x123_v0_t2 teammax_t2 1.0
 x123_v0_t2 teammin_t2 -1.0
 x123_v0_t2 slots_t2 -1.0
 x123_v0_t2 window_x123 1.0
 x124_v0_t2 obj 0.8373320342330173
 x124_v0_t2 one_v0 1.0
 x124_v0_t2 teammax_t2 1.0
 x124_v0_t2 teammin_t2 -1.0
 x124_v0_t2 slots_t2 -1.0
 x124_v0_t2 window_x124 1.0
 x125_v0_t2 obj 0.8373320342330173
 x125_v0_t2 one_v0 1.0
 x125_v0_t2 teammax_t2 1.0
 x125_v0_t2 teammin_t2 -1.0
 x125_v0_t2 slots_t2 -1.0
 x125_v0_t2 window_x125 1.0
 x126_v0_t2 obj 0.8373320342330173
 x126_v0_t2 one_v0 1.0
 x126_v0_t2 teammax_t2 1.0
 x126_v0_t2 teammin_t2 -1.0
 x126_v0_t2 slots_t2 -1.0
 x126_v0_t2 window_x126 1.0
 x127_v0_t2 obj 0.8373320342330173
 x127_v0_t2 one_v0 1.0
 x127_v0_t2 teammax_t2 1.0
 x127_v0_t2 teammin_t2 -1.0
 x127_v0_t2 slots_t2 -1.0
 x127_v0_t2 window_x127 1.0
 x128_v0_t2 obj 0.8373320342330173
 x128_v0_t2 one_v0 1.0
 x128_v0_t2 teammax_t2 1.0
 x128_v0_t2 teammin_t2 -1.0
 x128_v0_t2 slots_t2 -1.0
 x128_v0_t2 window_x128 1.0
 x129_v0_t2 obj 0.8373320342330173
 x129_v0_t2 one_v0 1.0
 x129_v0_t2 teammax_t2 1.0
 x129_v0_t2 teammin_t2 -1.0
 x129_v0_t2 slots_t2 -1.0
 x129_v0_t2 window_x129 1.0
 x130_v0_t2 obj 0.8373320342330173
 x130_v0_t2 one_v0 1.0
 x130_v0_t2 teammax_t2 1.0
 x130_v0_t2 teammin_t2 -1.0
 x130_v0_t2 slots_t2 -1.0
 x130_v0_t2 window_x130 1.0
 x131_v1_t2 obj 1.0448758460440795
 x131_v1_t2 one_v1 1.0
 x131_v1_t2 teammax_t2 1.0
 x131_v1_t2 teammin_t2 -1.0
 x131_v1_t2 slots_t2 -1.0
 x131_v1_t2 window_x131 1.0
 x132_v1_t2 obj 1.0448758460440795
 x132_v1_t2 one_v1 1.0
 x132_v1_t2 teammax_t2 1.0
 x132_v1_t2 teammin_t2 -1.0
 x132_v1_t2 slots_t2 -1.0
 x132_v1_t2 window_x132 1.0
 x133_v1_t2 obj 1.0448758460440795
 x133_v1_t2 one_v1 1.0
 x133_v1_t2 teammax_t2 1.0
 x133_v1_t2 teammin_t2 -1.0
 x133_v1_t2 slots_t2 -1.0
 x133_v1_t2 window_x133 1.0
 x134_v1_t2 obj 1.0448758460440795
 x134_v1_t2 one_v1 1.0
 x134_v1_t2 teammax_t2 1.0
 x134_v1_t2 teammin_t2 -1.0
 x134_v1_t2 slots_t2 -1.0
 x134_v1_t2 window_x134 1.0
 x135_v1_t2 obj 1.0448758460440795
 x135_v1_t2 one_v1 1.0
 x135_v1_t2 teammax_t2 1.0
 x135_v1_t2 teammin_t2 -1.0
 x135_v1_t2 slots_t2 -1.0
 x135_v1_t2 window_x135 1.0
 x136_v1_t2 obj 1.0448758460440795
 x136_v1_t2 one_v1 1.0
 x136_v1_t2 teammax_t2 1.0
 x136_v1_t2 teammin_t2 -1.0
 x136_v1_t2 slots_t2 -1.0
 x136_v1_t2 window_x136 1.0
 x137_v1_t2 obj 1.0448758460440795
 x137_v1_t2 one_v1 1.0
 x137_v1_t2 teammax_t2 1.0
 x137_v1_t2 teammin_t2 -1.0
 x137_v1_t2 slots_t2 -1.0
 x137_v1_t2 window_x137 1.0
 x138_v1_t2 obj 1.0448758460440795
 x138_v1_t2 one_v1 1.0
 x138_v1_t2 teammax_t2 1.0
 x138_v1_t2 teammin_t2 -1.0
 x138_v1_t2 slots_t2 -1.0
 x138_v1_t2 window_x138 1.0
 x139_v1_t2 obj 1.0448758460440795
 x139_v1_t2 one_v1 1.0
 x139_v1_t2 teammax_t2 1.0
 x139_v1_t2 teammin_t2 -1.0
 x139_v1_t2 slots_t2 -1.0
 x139_v1_t2 window_x139 1.0
 x140_v1_t2 obj 1.0448758460440795
 x140_v1_t2 one_v1 1.0
 x140_v1_t2 teammax_t2 1.0
 x140_v1_t2 teammin_t2 -1.0
 x140_v1_t2 slots_t2 -1.0
 x140_v1_t2 window_x140 1.0
 x141_v1_t2 obj 1.0448758460440795
 x141_v1_t2 one_v1 1.0
 x141_v1_t2 teammax_t2 1.0
 x141_v1_t2 teammin_t2 -1.0
 x141_v1_t2 slots_t2 -1.0
 x141_v1_t2 window_x141 1.0
 x142_v2_t2 obj 0.6599639673447025
 x142_v2_t2 one_v2 1.0
 x142_v2_t2 teammax_t2 1.0
 x142_v2_t2 teammin_t2 -1.0
 x142_v2_t2 slots_t2 -1.0
 x142_v2_t2 window_x142 1.0
 x143_v2_t2 obj 0.6599639673447025
 x143_v2_t2 one_v2 1.0
 x143_v2_t2 teammax_t2 1.0
 x143_v2_t2 teammin_t2 -1.0
 x143_v2_t2 slots_t2 -1.0
 x143_v2_t2 window_x143 1.0
 x144_v2_t2 obj 0.6599639673447025
 x144_v2_t2 one_v2 1.0
 x144_v2_t2 teammax_t2 1.0
 x144_v2_t2 teammin_t2 -1.0
 x144_v2_t2 slots_t2 -1.0
 x144_v2_t2 window_x144 1.0
 x145_v2_t2 obj 0.6599639673447025
 x145_v2_t2 one_v2 1.0
 x145_v2_t2 teammax_t2 1.0
 x145_v2_t2 teammin_t2 -1.0
 x145_v2_t2 slots_t2 -1.0
 x145_v2_t2 window_x145 1.0
 x146_v2_t2 obj 0.6599639673447025
 x146_v2_t2 one_v2 1.0
 x146_v2_t2 teammax_t2 1.0
 x146_v2_t2 teammin_t2 -1.0
 x146_v2_t2 slots_t2 -1.0
 x146_v2_t2 window_x146 1.0
 x147_v2_t2 obj 0.6599639673447025
 x147_v2_t2 one_v2 1.0
 x147_v2_t2 teammax_t2 1.0
 x147_v2_t2 teammin_t2 -1.0
 x147_v2_t2 slots_t2 -1.0
 x147_v2_t2 window_x147 1.0
 x148_v2_t2 obj 0.6599639673447025
 x148_v2_t2 one_v2 1.0
 x148_v2_t2 teammax_t2 1.0
 x148_v2_t2 teammin_t2 -1.0
 x148_v2_t2 slots_t2 -1.0
 x148_v2_t2 window_x148 1.0
 x149_v2_t2 obj 0.6599639673447025
 x149_v2_t2 one_v2 1.0
 x149_v2_t2 teammax_t2 1.0
 x149_v2_t2 teammin_t2 -1.0
 x149_v2_t2 slots_t2 -1.0
 x149_v2_t2 window_x149 1.0
 x150_v2_t2 obj 0.6599639673447025
 x150_v2_t2 one_v2 1.0
 x150_v2_t2 teammax_t2 1.0
 x150_v2_t2 teammin_t2 -1.0
 x150_v2_t2 slots_t2 -1.0
 x150_v2_t2 window_x150 1.0
 x151_v2_t2 obj 0.6599639673447025
 x151_v2_t2 one_v2 1.0
 x151_v2_t2 teammax_t2 1.0
 x151_v2_t2 teammin_t2 -1.0
 x151_v2_t2 slots_t2 -1.0
 x151_v2_t2 window_x151 1.0
 x152_v3_t2 obj 0.7712441631507108
 x152_v3_t2 one_v3 1.0
 x152_v3_t2 teammax_t2 1.0
 x152_v3_t2 teammin_t2 -1.0
 x152_v3_t2 slots_t2 -1.0
 x152_v3_t2 window_x152 1.0
 x153_v3_t2 obj 0.7712441631507108
 x153_v3_t2 one_v3 1.0
 x153_v3_t2 teammax_t2 1.0
 x153_v3_t2 teammin_t2 -1.0
 x153_v3_t2 slots_t2 -1.0
 x153_v3_t2 window_x153 1.0
 x154_v3_t2 obj 0.7712441631507108
 x154_v3_t2 one_v3 1.0
 x154_v3_t2 teammax_t2 1.0
 x154_v3_t2 teammin_t2 -1.0
 x154_v3_t2 slots_t2 -1.0
 x154_v3_t2 window_x154 1.0
 x155_v3_t2 obj 0.7712441631507108
 x155_v3_t2 one_v3 1.0
 x155_v3_t2 teammax_t2 1.0
 x155_v3_t2 teammin_t2 -1.0
 x155_v3_t2 slots_t2 -1.0
 x155_v3_t2 window_x155 1.0
 x156_v3_t2 obj 0.7712441631507108
 x156_v3_t2 one_v3 1.0
 x156_v3_t2 teammax_t2 1.0
 x156_v3_t2 teammin_t2 -1.0
 x156_v3_t2 slots_t2 -1.0
 x156_v3_t2 window_x156 1.0
 x157_v3_t2 obj 0.7712441631507108
 x157_v3_t2 one_v3 1.0
 x157_v3_t2 teammax_t2 1.0
 x157_v3_t2 teammin_t2 -1.0
 x157_v3_t2 slots_t2 -1.0
 x157_v3_t2 window_x157 1.0
 x158_v3_t2 obj 0.7712441631507108
 x158_v3_t2 one_v3 1.0
 x158_v3_t2 teammax_t2 1.0
 x158_v3_t2 teammin_t2 -1.0
 x158_v3_t2 slots_t2 -1.0
 x158_v3_t2 window_x158 1.0
 x159_v3_t2 obj 0.7712441631507108
 x159_v3_t2 one_v3 1.0
 x159_v3_t2 teammax_t2 1.0
 x159_v3_t2 teammin_t2 -1.0
 x159_v3_t2 slots_t2 -1.0
 x159_v3_t2 window_x159 1.0
 x160_v3_t2 obj 0.7712441631507108
 x160_v3_t2 one_v3 1.0
 x160_v3_t2 teammax_t2 1.0
 x160_v3_t2 teammin_t2 -1.0
 x160_v3_t2 slots_t2 -1.0
 x160_v3_t2 window_x160 1.0
 x161_v3_t2 obj 0.7712441631507108
 x161_v3_t2 one_v3 1.0
 x161_v3_t2 teammax_t2 1.0
 x161_v3_t2 teammin_t2 -1.0
 x161_v3_t2 slots_t2 -1.0
 x161_v3_t2 window_x161 1.0
 x162_v3_t2 obj 0.7712441631507108
 x162_v3_t2 one_v3 1.0
 x162_v3_t2 teammax_t2 1.0
 x162_v3_t2 teammin_t2 -1.0
 x162_v3_t2 slots_t2 -1.0
 x162_v3_t2 window_x162 1.0
 x163_v4_t2 obj 1.8074268219521967
 x163_v4_t2 one_v4 1.0
 x163_v4_t2 teammax_t2 1.0
 x163_v4_t2 teammin_t2 -1.0
 x163_v4_t2 slots_t2 -1.0
 x163_v4_t2 window_x163 1.0
 x164_v4_t2 obj 0.963269650200965
 x164_v4_t2 one_v4 1.0
 x164_v4_t2 teammax_t2 1.0
 x164_v4_t2 teammin_t2 -1.0
 x164_v4_t2 slots_t2 -1.0
 x164_v4_t2 window_x164 1.0
 x165_v4_t2 obj 1.7832400018748533
 x165_v4_t2 one_v4 1.0
 x165_v4_t2 teammax_t2 1.0
 x165_v4_t2 teammin_t2 -1.0
 x165_v4_t2 slots_t2 -1.0
 x165_v4_t2 window_x165 1.0
 x166_v4_t2 obj 1.755470380629588
 x166_v4_t2 one_v4 1.0
 x166_v4_t2 teammax_t2 1.0
 x166_v4_t2 teammin_t2 -1.0
 x166_v4_t2 slots_t2 -1.0
 x166_v4_t2 window_x166 1.0
 x167_v4_t2 obj 1.802207936292442
 x167_v4_t2 one_v4 1.0
 x167_v4_t2 teammax_t2 1.0
 x167_v4_t2 teammin_t2 -1.0
 x167_v4_t2 slots_t2 -1.0
 x167_v4_t2 window_x167 1.0
 x168_v4_t2 obj 1.7806929656839685
 x168_v4_t2 one_v4 1.0
 x168_v4_t2 teammax_t2 1.0
 x168_v4_t2 teammin_t2 -1.0
 x168_v4_t2 slots_t2 -1.0
 x168_v4_t2 window_x168 1.0
 x169_v4_t2 obj 0.8972947145194934
 x169_v4_t2 one_v4 1.0
 x169_v4_t2 teammax_t2 1.0
 x169_v4_t2 teammin_t2 -1.0
 x169_v4_t2 slots_t2 -1.0
 x169_v4_t2 window_x169 1.0
 x170_v4_t2 obj 1.8141389090483948
 x170_v4_t2 one_v4 1.0
 x170_v4_t2 teammax_t2 1.0
 x170_v4_t2 teammin_t2 -1.0
 x170_v4_t2 slots_t2 -1.0
 x170_v4_t2 window_x170 1.0
 x171_v4_t2 obj 1.7873894536544637
 x171_v4_t2 one_v4 1.0
 x171_v4_t2 teammax_t2 1.0
 x171_v4_t2 teammin_t2 -1.0
 x171_v4_t2 slots_t2 -1.0
 x171_v4_t2 window_x171 1.0
 x172_v4_t2 obj 1.7965451931524519
 x172_v4_t2 one_v4 1.0
 x172_v4_t2 teammax_t2 1.0
 x172_v4_t2 teammin_t2 -1.0
 x172_v4_t2 slots_t2 -1.0
 x172_v4_t2 window_x172 1.0
 x173_v5_t2 obj 0.7920527826420606
 x173_v5_t2 one_v5 1.0
 x173_v5_t2 teammax_t2 1.0
 x173_v5_t2 teammin_t2 -1.0
 x173_v5_t2 slots_t2 -1.0
 x173_v5_t2 window_x173 1.0
 x174_v5_t2 obj 0.7920527826420606
 x174_v5_t2 one_v5 1.0
 x174_v5_t2 teammax_t2 1.0
 x174_v5_t2 teammin_t2 -1.0
 x174_v5_t2 slots_t2 -1.0
 x174_v5_t2 window_x174 1.0
 x175_v5_t2 obj 0.7920527826420606
 x175_v5_t2 one_v5 1.0
 x175_v5_t2 teammax_t2 1.0
 x175_v5_t2 teammin_t2 -1.0
 x175_v5_t2 slots_t2 -1.0
 x175_v5_t2 window_x175 1.0
 x176_v5_t2 obj 0.7920527826420606
 x176_v5_t2 one_v5 1.0
 x176_v5_t2 teammax_t2 1.0
 x176_v5_t2 teammin_t2 -1.0
 x176_v5_t2 slots_t2 -1.0
 x176_v5_t2 window_x176 1.0
 x177_v5_t2 obj 0.7920527826420606
 x177_v5_t2 one_v5 1.0
 x177_v5_t2 teammax_t2 1.0
 x177_v5_t2 teammin_t2 -1.0
 x177_v5_t2 slots_t2 -1.0
 x177_v5_t2 window_x177 1.0
 x178_v5_t2 obj 0.7920527826420606
 x178_v5_t2 one_v5 1.0
 x178_v5_t2 teammax_t2 1.0
 x178_v5_t2 teammin_t2 -1.0
 x178_v5_t2 slots_t2 -1.0
 x178_v5_t2 window_x178 1.0
 x179_v5_t2 obj 0.7920527826420606
 x179_v5_t2 one_v5 1.0
 x179_v5_t2 teammax_t2 1.0
 x179_v5_t2 teammin_t2 -1.0
 x179_v5_t2 slots_t2 -1.0
 x179_v5_t2 window_x179 1.0
 x180_v5_t2 obj 0.7920527826420606
 x180_v5_t2 one_v5 1.0
 x180_v5_t2 teammax_t2 1.0
 x180_v5_t2 teammin_t2 -1.0
 x180_v5_t2 slots_t2 -1.0
 x180_v5_t2 window_x180 1.0
 x181_v5_t2 obj 0.7920527826420606
 x181_v5_t2 one_v5 1.0
 x181_v5_t2 teammax_t2 1.0
 x181_v5_t2 teammin_t2 -1.0
 x181_v5_t2 slots_t2 -1.0
 x181_v5_t2 window_x181 1.0
 x182_v5_t2 obj 0.7920527826420606
 x182_v5_t2 one_v5 1.0
 x182_v5_t2 teammax_t2 1.0
 x182_v5_t2 teammin_t2 -1.0
 x182_v5_t2 slots_t2 -1.0
 x182_v5_t2 window_x182 1.0
 x183_v0_t3 obj 0.820507684492239
 x183_v0_t3 one_v0 1.0
 x183_v0_t3 teammax_t3 1.0
 x183_v0_t3 teammin_t3 -1.0
 x183_v0_t3 slots_t3 -1.0
 x183_v0_t3 window_x183 1.0
 x184_v0_t3 obj 0.8195000688068459
 x184_v0_t3 one_v0 1.0
 x184_v0_t3 teammax_t3 1.0
 x184_v0_t3 teammin_t3 -1.0
 x184_v0_t3 slots_t3 -1.0
 x184_v0_t3 window_x184 1.0
 x185_v0_t3 obj 0.8195000688068459
 x185_v0_t3 one_v0 1.0
 x185_v0_t3 teammax_t3 1.0
 x185_v0_t3 teammin_t3 -1.0
 x185_v0_t3 slots_t3 -1.0
 x185_v0_t3 window_x185 1.0
 x186_v0_t3 obj 0.8195000688068459
 x186_v0_t3 one_v0 1.0
 x186_v0_t3 teammax_t3 1.0
 x186_v0_t3 teammin_t3 -1.0
 x186_v0_t3 slots_t3 -1.0
 x186_v0_t3 window_x186 1.0
 x187_v0_t3 obj 0.8195000688068459
 x187_v0_t3 one_v0 1.0
 x187_v0_t3 teammax_t3 1.0
 x187_v0_t3 teammin_t3 -1.0
 x187_v0_t3 slots_t3 -1.0
 x187_v0_t3 window_x187 1.0
 x188_v0_t3 obj 0.8195000688068459
 x188_v0_t3 one_v0 1.0
 x188_v0_t3 teammax_t3 1.0
 x188_v0_t3 teammin_t3 -1.0
 x188_v0_t3 slots_t3 -1.0
 x188_v0_t3 window_x188 1.0
 x189_v0_t3 obj 0.8195000688068459
 x189_v0_t3 one_v0 1.0
 x189_v0_t3 teammax_t3 1.0
 x189_v0_t3 teammin_t3 -1.0
 x189_v0_t3 slots_t3 -1.0
 x189_v0_t3 window_x189 1.0
 x190_v0_t3 obj 0.8195000688068459
 x190_v0_t3 one_v0 1.0
 x190_v0_t3 teammax_t3 1.0
 x190_v0_t3 teammin_t3 -1.0
 x190_v0_t3 slots_t3 -1.0
 x190_v0_t3 window_x190 1.0
 x191_v1_t3 obj 1.5006665581477936
 x191_v1_t3 one_v1 1.0
 x191_v1_t3 teammax_t3 1.0
 x191_v1_t3 teammin_t3 -1.0
 x191_v1_t3 slots_t3 -1.0
 x191_v1_t3 window_x191 1.0
 x192_v1_t3 obj 1.0665547822667392
 x192_v1_t3 one_v1 1.0
 x192_v1_t3 teammax_t3 1.0
 x192_v1_t3 teammin_t3 -1.0
 x192_v1_t3 slots_t3 -1.0
 x192_v1_t3 window_x192 1.0
 x193_v1_t3 obj 1.2881971900908864
 x193_v1_t3 one_v1 1.0
 x193_v1_t3 teammax_t3 1.0
 x193_v1_t3 teammin_t3 -1.0
 x193_v1_t3 slots_t3 -1.0
 x193_v1_t3 window_x193 1.0
 x194_v1_t3 obj 0.9731380576119062
 x194_v1_t3 one_v1 1.0
 x194_v1_t3 teammax_t3 1.0
 x194_v1_t3 teammin_t3 -1.0
 x194_v1_t3 slots_t3 -1.0
 x194_v1_t3 window_x194 1.0
 x195_v1_t3 obj 1.3515196608831124
 x195_v1_t3 one_v1 1.0
 x195_v1_t3 teammax_t3 1.0
 x195_v1_t3 teammin_t3 -1.0
 x195_v1_t3 slots_t3 -1.0
 x195_v1_t3 window_x195 1.0
 x196_v1_t3 obj 0.9154731863507601
 x196_v1_t3 one_v1 1.0
 x196_v1_t3 teammax_t3 1.0
 x196_v1_t3 teammin_t3 -1.0
 x196_v1_t3 slots_t3 -1.0
 x196_v1_t3 window_x196 1.0
 x197_v1_t3 obj 0.9280001700437017
 x197_v1_t3 one_v1 1.0
 x197_v1_t3 teammax_t3 1.0
 x197_v1_t3 teammin_t3 -1.0
 x197_v1_t3 slots_t3 -1.0
 x197_v1_t3 window_x197 1.0
 x198_v1_t3 obj 0.971144027964929
 x198_v1_t3 one_v1 1.0
 x198_v1_t3 teammax_t3 1.0
 x198_v1_t3 teammin_t3 -1.0
 x198_v1_t3 slots_t3 -1.0
 x198_v1_t3 window_x198 1.0
 x199_v1_t3 obj 1.1621769463327287
 x199_v1_t3 one_v1 1.0
 x199_v1_t3 teammax_t3 1.0
 x199_v1_t3 teammin_t3 -1.0
 x199_v1_t3 slots_t3 -1.0
 x199_v1_t3 window_x199 1.0
 x200_v1_t3 obj 1.0517204048087547
 x200_v1_t3 one_v1 1.0
 x200_v1_t3 teammax_t3 1.0
 x200_v1_t3 teammin_t3 -1.0
 x200_v1_t3 slots_t3 -1.0
 x200_v1_t3 window_x200 1.0
 x201_v1_t3 obj 1.1806536734584
 x201_v1_t3 one_v1 1.0
 x201_v1_t3 teammax_t3 1.0
 x201_v1_t3 teammin_t3 -1.0
 x201_v1_t3 slots_t3 -1.0
 x201_v1_t3 window_x201 1.0
 x202_v1_t3 obj 1.168080303662943
 x202_v1_t3 one_v1 1.0
 x202_v1_t3 teammax_t3 1.0
 x202_v1_t3 teammin_t3 -1.0
 x202_v1_t3 slots_t3 -1.0
 x202_v1_t3 window_x202 1.0
 x203_v2_t3 obj 0.6646408503375846
 x203_v2_t3 one_v2 1.0
 x203_v2_t3 teammax_t3 1.0
 x203_v2_t3 teammin_t3 -1.0
 x203_v2_t3 slots_t3 -1.0
 x203_v2_t3 window_x203 1.0
 x204_v2_t3 obj 0.6646408503375846
 x204_v2_t3 one_v2 1.0
 x204_v2_t3 teammax_t3 1.0
 x204_v2_t3 teammin_t3 -1.0
 x204_v2_t3 slots_t3 -1.0
 x204_v2_t3 window_x204 1.0
 x205_v2_t3 obj 0.6646408503375846
 x205_v2_t3 one_v2 1.0
 x205_v2_t3 teammax_t3 1.0
 x205_v2_t3 teammin_t3 -1.0
 x205_v2_t3 slots_t3 -1.0
 x205_v2_t3 window_x205 1.0
 x206_v2_t3 obj 0.6646408503375846
 x206_v2_t3 one_v2 1.0
 x206_v2_t3 teammax_t3 1.0
 x206_v2_t3 teammin_t3 -1.0
 x206_v2_t3 slots_t3 -1.0
 x206_v2_t3 window_x206 1.0
 x207_v2_t3 obj 0.6646408503375846
 x207_v2_t3 one_v2 1.0
 x207_v2_t3 teammax_t3 1.0
 x207_v2_t3 teammin_t3 -1.0
 x207_v2_t3 slots_t3 -1.0
 x207_v2_t3 window_x207 1.0
 x208_v2_t3 obj 0.6646408503375846
 x208_v2_t3 one_v2 1.0
 x208_v2_t3 teammax_t3 1.0
 x208_v2_t3 teammin_t3 -1.0
 x208_v2_t3 slots_t3 -1.0
 x208_v2_t3 window_x208 1.0
 x209_v2_t3 obj 0.6646408503375846
 x209_v2_t3 one_v2 1.0
 x209_v2_t3 teammax_t3 1.0
 x209_v2_t3 teammin_t3 -1.0
 x209_v2_t3 slots_t3 -1.0
 x209_v2_t3 window_x209 1.0
 x210_v2_t3 obj 0.6646408503375846
 x210_v2_t3 one_v2 1.0
 x210_v2_t3 teammax_t3 1.0
 x210_v2_t3 teammin_t3 -1.0
 x210_v2_t3 slots_t3 -1.0
 x210_v2_t3 window_x210 1.0
 x211_v2_t3 obj 0.6646408503375846
 x211_v2_t3 one_v2 1.0
 x211_v2_t3 teammax_t3 1.0
 x211_v2_t3 teammin_t3 -1.0
 x211_v2_t3 slots_t3 -1.0
 x211_v2_t3 window_x211 1.0
 x212_v2_t3 obj 0.6646408503375846
 x212_v2_t3 one_v2 1.0
 x212_v2_t3 teammax_t3 1.0
 x212_v2_t3 teammin_t3 -1.0
 x212_v2_t3 slots_t3 -1.0
 x212_v2_t3 window_x212 1.0
 x213_v3_t3 obj 0.7792694672779985
 x213_v3_t3 one_v3 1.0
 x213_v3_t3 teammax_t3 1.0
 x213_v3_t3 teammin_t3 -1.0
 x213_v3_t3 slots_t3 -1.0
 x213_v3_t3 window_x213 1.0
 x214_v3_t3 obj 0.7792694672779985
 x214_v3_t3 one_v3 1.0
 x214_v3_t3 teammax_t3 1.0
 x214_v3_t3 teammin_t3 -1.0
 x214_v3_t3 slots_t3 -1.0
 x214_v3_t3 window_x214 1.0
 x215_v3_t3 obj 0.7792694672779985
 x215_v3_t3 one_v3 1.0
 x215_v3_t3 teammax_t3 1.0
 x215_v3_t3 teammin_t3 -1.0
 x215_v3_t3 slots_t3 -1.0
 x215_v3_t3 window_x215 1.0
 x216_v3_t3 obj 0.7792694672779985
 x216_v3_t3 one_v3 1.0
 x216_v3_t3 teammax_t3 1.0
 x216_v3_t3 teammin_t3 -1.0
 x216_v3_t3 slots_t3 -1.0
 x216_v3_t3 window_x216 1.0
 x217_v3_t3 obj 0.7792694672779985
 x217_v3_t3 one_v3 1.0
 x217_v3_t3 teammax_t3 1.0
 x217_v3_t3 teammin_t3 -1.0
 x217_v3_t3 slots_t3 -1.0
 x217_v3_t3 window_x217 1.0
 x218_v3_t3 obj 0.7792694672779985
 x218_v3_t3 one_v3 1.0
 x218_v3_t3 teammax_t3 1.0
 x218_v3_t3 teammin_t3 -1.0
 x218_v3_t3 slots_t3 -1.0
 x218_v3_t3 window_x218 1.0
 x219_v3_t3 obj 0.7792694672779985
 x219_v3_t3 one_v3 1.0
 x219_v3_t3 teammax_t3 1.0
 x219_v3_t3 teammin_t3 -1.0
 x219_v3_t3 slots_t3 -1.0
 x219_v3_t3 window_x219 1.0
 x220_v3_t3 obj 0.7792694672779985
 x220_v3_t3 one_v3 1.0
 x220_v3_t3 teammax_t3 1.0
 x220_v3_t3 teammin_t3 -1.0
 x220_v3_t3 slots_t3 -1.0
 x220_v3_t3 window_x220 1.0
 x221_v3_t3 obj 0.7792694672779985
 x221_v3_t3 one_v3 1.0
 x221_v3_t3 teammax_t3 1.0
 x221_v3_t3 teammin_t3 -1.0
 x221_v3_t3 slots_t3 -1.0
 x221_v3_t3 window_x221 1.0
 x222_v3_t3 obj 0.7792694672779985
 x222_v3_t3 one_v3 1.0
 x222_v3_t3 teammax_t3 1.0
 x222_v3_t3 teammin_t3 -1.0
 x222_v3_t3 slots_t3 -1.0
 x222_v3_t3 window_x222 1.0
 x223_v3_t3 obj 0.7792694672779985
 x223_v3_t3 one_v3 1.0
 x223_v3_t3 teammax_t3 1.0
 x223_v3_t3 teammin_t3 -1.0
 x223_v3_t3 slots_t3 -1.0
 x223_v3_t3 window_x223 1.0
 x224_v3_t3 obj 0.7792694672779985
 x224_v3_t3 one_v3 1.0
 x224_v3_t3 teammax_t3 1.0
 x224_v3_t3 teammin_t3 -1.0
 x224_v3_t3 slots_t3 -1.0
 x224_v3_t3 window_x224 1.0
 x225_v4_t3 obj 1.3202031659213702
 x225_v4_t3 one_v4 1.0
 x225_v4_t3 teammax_t3 1.0
 x225_v4_t3 teammin_t3 -1.0
 x225_v4_t3 slots_t3 -1.0
 x225_v4_t3 window_x225 1.0
 x226_v4_t3 obj 1.0974201330084854
 x226_v4_t3 one_v4 1.0
 x226_v4_t3 teammax_t3 1.0
 x226_v4_t3 teammin_t3 -1.0
 x226_v4_t3 slots_t3 -1.0
 x226_v4_t3 window_x226 1.0
 x227_v4_t3 obj 1.1758237773698512
 x227_v4_t3 one_v4 1.0
 x227_v4_t3 teammax_t3 1.0
 x227_v4_t3 teammin_t3 -1.0
 x227_v4_t3 slots_t3 -1.0
 x227_v4_t3 window_x227 1.0
 x228_v4_t3 obj 1.1684536942109605
 x228_v4_t3 one_v4 1.0
 x228_v4_t3 teammax_t3 1.0
 x228_v4_t3 teammin_t3 -1.0
 x228_v4_t3 slots_t3 -1.0
 x228_v4_t3 window_x228 1.0
 x229_v4_t3 obj 1.4489988741385762
 x229_v4_t3 one_v4 1.0
 x229_v4_t3 teammax_t3 1.0
 x229_v4_t3 teammin_t3 -1.0
 x229_v4_t3 slots_t3 -1.0
 x229_v4_t3 window_x229 1.0
 x230_v4_t3 obj 1.4596226759553885
 x230_v4_t3 one_v4 1.0
 x230_v4_t3 teammax_t3 1.0
 x230_v4_t3 teammin_t3 -1.0
 x230_v4_t3 slots_t3 -1.0
 x230_v4_t3 window_x230 1.0
 x231_v4_t3 obj 0.8633443776734295
 x231_v4_t3 one_v4 1.0
 x231_v4_t3 teammax_t3 1.0
 x231_v4_t3 teammin_t3 -1.0
 x231_v4_t3 slots_t3 -1.0
 x231_v4_t3 window_x231 1.0
 x232_v4_t3 obj 1.3653630657014892
 x232_v4_t3 one_v4 1.0
 x232_v4_t3 teammax_t3 1.0
 x232_v4_t3 teammin_t3 -1.0
 x232_v4_t3 slots_t3 -1.0
 x232_v4_t3 window_x232 1.0
 x233_v4_t3 obj 1.3580506807005734
 x233_v4_t3 one_v4 1.0
 x233_v4_t3 teammax_t3 1.0
 x233_v4_t3 teammin_t3 -1.0
 x233_v4_t3 slots_t3 -1.0
 x233_v4_t3 window_x233 1.0
 x234_v4_t3 obj 1.1739357910932036
 x234_v4_t3 one_v4 1.0
 x234_v4_t3 teammax_t3 1.0
 x234_v4_t3 teammin_t3 -1.0
 x234_v4_t3 slots_t3 -1.0
 x234_v4_t3 window_x234 1.0
 x235_v5_t3 obj 0.7931671148374901
 x235_v5_t3 one_v5 1.0
 x235_v5_t3 teammax_t3 1.0
 x235_v5_t3 teammin_t3 -1.0
 x235_v5_t3 slots_t3 -1.0
 x235_v5_t3 window_x235 1.0
 x236_v5_t3 obj 0.7931671148374901
 x236_v5_t3 one_v5 1.0
 x236_v5_t3 teammax_t3 1.0
 x236_v5_t3 teammin_t3 -1.0
 x236_v5_t3 slots_t3 -1.0
 x236_v5_t3 window_x236 1.0
 x237_v5_t3 obj 0.7931671148374901
 x237_v5_t3 one_v5 1.0
 x237_v5_t3 teammax_t3 1.0
 x237_v5_t3 teammin_t3 -1.0
 x237_v5_t3 slots_t3 -1.0
 x237_v5_t3 window_x237 1.0
 x238_v5_t3 obj 0.7931671148374901
 x238_v5_t3 one_v5 1.0
 x238_v5_t3 teammax_t3 1.0
 x238_v5_t3 teammin_t3 -1.0
 x238_v5_t3 slots_t3 -1.0
 x238_v5_t3 window_x238 1.0
 x239_v5_t3 obj 0.7931671148374901
 x239_v5_t3 one_v5 1.0
 x239_v5_t3 teammax_t3 1.0
 x239_v5_t3 teammin_t3 -1.0
 x239_v5_t3 slots_t3 -1.0
 x239_v5_t3 window_x239 1.0
 x240_v5_t3 obj 0.7931671148374901
 x240_v5_t3 one_v5 1.0
 x240_v5_t3 teammax_t3 1.0
 x240_v5_t3 teammin_t3 -1.0
 x240_v5_t3 slots_t3 -1.0
 x240_v5_t3 window_x240 1.0
 x241_v5_t3 obj 0.7931671148374901
 x241_v5_t3 one_v5 1.0
 x241_v5_t3 teammax_t3 1.0
 x241_v5_t3 teammin_t3 -1.0
 x241_v5_t3 slots_t3 -1.0
 x241_v5_t3 window_x241 1.0
 x242_v5_t3 obj 0.7931671148374901
 x242_v5_t3 one_v5 1.0
 x242_v5_t3 teammax_t3 1.0
 x242_v5_t3 teammin_t3 -1.0
 x242_v5_t3 slots_t3 -1.0
 x242_v5_t3 window_x242 1.0
 x243_v5_t3 obj 0.7931671148374901
 x243_v5_t3 one_v5 1.0
 x243_v5_t3 teammax_t3 1.0
 x243_v5_t3 teammin_t3 -1.0
 x243_v5_t3 slots_t3 -1.0
 x243_v5_t3 window_x243 1.0
 x244_v5_t3 obj 0.7931671148374901
 x244_v5_t3 one_v5 1.0
 x244_v5_t3 teammax_t3 1.0
 x244_v5_t3 teammin_t3 -1.0
 x244_v5_t3 slots_t3 -1.0
 x244_v5_t3 window_x244 1.0
 x245_v0_t0 obj 0.928881624357326
 x245_v0_t0 one_v0 1.0
 x245_v0_t0 teammax_t0 1.0
 x245_v0_t0 teammin_t0 -1.0
 x245_v0_t0 slots_t0 -1.0
 x245_v0_t0 window_x245 1.0
 x246_v0_t0 obj 1.2017390509683383
 x246_v0_t0 one_v0 1.0
 x246_v0_t0 teammax_t0 1.0
 x246_v0_t0 teammin_t0 -1.0
 x246_v0_t0 slots_t0 -1.0
 x246_v0_t0 window_x246 1.0
 x247_v0_t0 obj 0.8232740938313126
 x247_v0_t0 one_v0 1.0
 x247_v0_t0 teammax_t0 1.0
 x247_v0_t0 teammin_t0 -1.0
 x247_v0_t0 slots_t0 -1.0
 x247_v0_t0 window_x247 1.0
 x248_v0_t0 obj 1.2017390509683383
 x248_v0_t0 one_v0 1.0
 x248_v0_t0 teammax_t0 1.0
 x248_v0_t0 teammin_t0 -1.0
 x248_v0_t0 slots_t0 -1.0
 x248_v0_t0 window_x248 1.0
 x249_v0_t0 obj 0.8232740938313126
 x249_v0_t0 one_v0 1.0
 x249_v0_t0 teammax_t0 1.0
 x249_v0_t0 teammin_t0 -1.0
 x249_v0_t0 slots_t0 -1.0
 x249_v0_t0 window_x249 1.0
 x250_v1_t0 obj 0.7880283253468544
 x250_v1_t0 one_v1 1.0
 x250_v1_t0 teammax_t0 1.0
 x250_v1_t0 teammin_t0 -1.0
 x250_v1_t0 slots_t0 -1.0
 x250_v1_t0 window_x250 1.0
 x251_v1_t0 obj 0.7880283253468544
 x251_v1_t0 one_v1 1.0
 x251_v1_t0 teammax_t0 1.0
 x251_v1_t0 teammin_t0 -1.0
 x251_v1_t0 slots_t0 -1.0
 x251_v1_t0 window_x251 1.0
 x252_v1_t0 obj 0.7880283253468544
 x252_v1_t0 one_v1 1.0
 x252_v1_t0 teammax_t0 1.0
 x252_v1_t0 teammin_t0 -1.0
 x252_v1_t0 slots_t0 -1.0
 x252_v1_t0 window_x252 1.0
 x253_v1_t0 obj 0.7880283253468544
 x253_v1_t0 one_v1 1.0
 x253_v1_t0 teammax_t0 1.0
 x253_v1_t0 teammin_t0 -1.0
 x253_v1_t0 slots_t0 -1.0
 x253_v1_t0 window_x253 1.0
 x254_v1_t0 obj 0.7880283253468544
 x254_v1_t0 one_v1 1.0
 x254_v1_t0 teammax_t0 1.0
 x254_v1_t0 teammin_t0 -1.0
 x254_v1_t0 slots_t0 -1.0
 x254_v1_t0 window_x254 1.0
 x255_v2_t0 obj 0.6098027567511197
 x255_v2_t0 one_v2 1.0
 x255_v2_t0 teammax_t0 1.0
 x255_v2_t0 teammin_t0 -1.0
 x255_v2_t0 slots_t0 -1.0
 x255_v2_t0 window_x255 1.0
 x256_v2_t0 obj 0.6098027567511197
 x256_v2_t0 one_v2 1.0
 x256_v2_t0 teammax_t0 1.0
 x256_v2_t0 teammin_t0 -1.0
 x256_v2_t0 slots_t0 -1.0
 x256_v2_t0 window_x256 1.0
 x257_v2_t0 obj 0.6098027567511197
 x257_v2_t0 one_v2 1.0
 x257_v2_t0 teammax_t0 1.0
 x257_v2_t0 teammin_t0 -1.0
 x257_v2_t0 slots_t0 -1.0
 x257_v2_t0 window_x257 1.0
 x258_v2_t0 obj 0.6098027567511197
 x258_v2_t0 one_v2 1.0
 x258_v2_t0 teammax_t0 1.0
 x258_v2_t0 teammin_t0 -1.0
 x258_v2_t0 slots_t0 -1.0
 x258_v2_t0 window_x258 1.0
 x259_v2_t0 obj 0.6098027567511197
 x259_v2_t0 one_v2 1.0
 x259_v2_t0 teammax_t0 1.0
 x259_v2_t0 teammin_t0 -1.0
 x259_v2_t0 slots_t0 -1.0
 x259_v2_t0 window_x259 1.0
 x260_v3_t0 obj 0.6220345033430682
 x260_v3_t0 one_v3 1.0
 x260_v3_t0 teammax_t0 1.0
 x260_v3_t0 teammin_t0 -1.0
 x260_v3_t0 slots_t0 -1.0
 x260_v3_t0 window_x260 1.0
 x261_v3_t0 obj 0.6220345033430682
 x261_v3_t0 one_v3 1.0
 x261_v3_t0 teammax_t0 1.0
 x261_v3_t0 teammin_t0 -1.0
 x261_v3_t0 slots_t0 -1.0
 x261_v3_t0 window_x261 1.0
 x262_v3_t0 obj 0.6220345033430682
 x262_v3_t0 one_v3 1.0
 x262_v3_t0 teammax_t0 1.0
 x262_v3_t0 teammin_t0 -1.0
 x262_v3_t0 slots_t0 -1.0
 x262_v3_t0 window_x262 1.0
 x263_v3_t0 obj 0.6220345033430682
 x263_v3_t0 one_v3 1.0
 x263_v3_t0 teammax_t0 1.0
 x263_v3_t0 teammin_t0 -1.0
 x263_v3_t0 slots_t0 -1.0
 x263_v3_t0 window_x263 1.0
 x264_v3_t0 obj 0.6220345033430682
 x264_v3_t0 one_v3 1.0
 x264_v3_t0 teammax_t0 1.0
 x264_v3_t0 teammin_t0 -1.0
 x264_v3_t0 slots_t0 -1.0
 x264_v3_t0 window_x264 1.0
 x265_v4_t0 obj 0.9440579227327957
 x265_v4_t0 one_v4 1.0
 x265_v4_t0 teammax_t0 1.0
 x265_v4_t0 teammin_t0 -1.0
 x265_v4_t0 slots_t0 -1.0
 x265_v4_t0 window_x265 1.0
 x266_v4_t0 obj 0.9440579227327957
 x266_v4_t0 one_v4 1.0
 x266_v4_t0 teammax_t0 1.0
 x266_v4_t0 teammin_t0 -1.0
 x266_v4_t0 slots_t0 -1.0
 x266_v4_t0 window_x266 1.0
 x267_v4_t0 obj 0.9440579227327957
 x267_v4_t0 one_v4 1.0
 x267_v4_t0 teammax_t0 1.0
 x267_v4_t0 teammin_t0 -1.0
 x267_v4_t0 slots_t0 -1.0
 x267_v4_t0 window_x267 1.0
 x268_v4_t0 obj 0.9440579227327957
 x268_v4_t0 one_v4 1.0
 x268_v4_t0 teammax_t0 1.0
 x268_v4_t0 teammin_t0 -1.0
 x268_v4_t0 slots_t0 -1.0
 x268_v4_t0 window_x268 1.0
 x269_v4_t0 obj 0.9440579227327957
 x269_v4_t0 one_v4 1.0
 x269_v4_t0 teammax_t0 1.0
 x269_v4_t0 teammin_t0 -1.0
 x269_v4_t0 slots_t0 -1.0
 x269_v4_t0 window_x269 1.0
 x270_v5_t0 obj 0.6374914292801553
 x270_v5_t0 one_v5 1.0
 x270_v5_t0 teammax_t0 1.0
 x270_v5_t0 teammin_t0 -1.0
 x270_v5_t0 slots_t0 -1.0
 x270_v5_t0 window_x270 1.0
 x271_v5_t0 obj 0.6374914292801553
 x271_v5_t0 one_v5 1.0
 x271_v5_t0 teammax_t0 1.0
 x271_v5_t0 teammin_t0 -1.0
 x271_v5_t0 slots_t0 -1.0
 x271_v5_t0 window_x271 1.0
 x272_v5_t0 obj 0.6374914292801553
 x272_v5_t0 one_v5 1.0
 x272_v5_t0 teammax_t0 1.0
 x272_v5_t0 teammin_t0 -1.0
 x272_v5_t0 slots_t0 -1.0
 x272_v5_t0 window_x272 1.0
 x273_v5_t0 obj 0.6374914292801553
 x273_v5_t0 one_v5 1.0
 x273_v5_t0 teammax_t0 1.0
 x273_v5_t0 teammin_t0 -1.0
 x273_v5_t0 slots_t0 -1.0
 x273_v5_t0 window_x273 1.0
 x274_v5_t0 obj 0.6374914292801553
 x274_v5_t0 one_v5 1.0
 x274_v5_t0 teammax_t0 1.0
 x274_v5_t0 teammin_t0 -1.0
 x274_v5_t0 slots_t0 -1.0
 x274_v5_t0 window_x274 1.0
 x275_v0_t1 obj 0.7612327569520944
 x275_v0_t1 one_v0 1.0
 x275_v0_t1 teammax_t1 1.0
 x275_v0_t1 teammin_t1 -1.0
 x275_v0_t1 slots_t1 -1.0
 x275_v0_t1 window_x275 1.0
 x276_v0_t1 obj 0.7631309022886221
 x276_v0_t1 one_v0 1.0
 x276_v0_t1 teammax_t1 1.0
 x276_v0_t1 teammin_t1 -1.0
 x276_v0_t1 slots_t1 -1.0
 x276_v0_t1 window_x276 1.0
 x277_v0_t1 obj 0.7612327569520944
 x277_v0_t1 one_v0 1.0
 x277_v0_t1 teammax_t1 1.0
 x277_v0_t1 teammin_t1 -1.0
 x277_v0_t1 slots_t1 -1.0
 x277_v0_t1 window_x277 1.0
 x278_v0_t1 obj 0.8006180964400833
 x278_v0_t1 one_v0 1.0
 x278_v0_t1 teammax_t1 1.0
 x278_v0_t1 teammin_t1 -1.0
 x278_v0_t1 slots_t1 -1.0
 x278_v0_t1 window_x278 1.0
 x279_v0_t1 obj 0.7612327569520944
 x279_v0_t1 one_v0 1.0
 x279_v0_t1 teammax_t1 1.0
 x279_v0_t1 teammin_t1 -1.0
 x279_v0_t1 slots_t1 -1.0
 x279_v0_t1 window_x279 1.0
 x280_v1_t1 obj 0.6231485188290923
 x280_v1_t1 one_v1 1.0
 x280_v1_t1 teammax_t1 1.0
 x280_v1_t1 teammin_t1 -1.0
 x280_v1_t1 slots_t1 -1.0
 x280_v1_t1 window_x280 1.0
 x281_v1_t1 obj 0.6231485188290923
 x281_v1_t1 one_v1 1.0
 x281_v1_t1 teammax_t1 1.0
 x281_v1_t1 teammin_t1 -1.0
 x281_v1_t1 slots_t1 -1.0
 x281_v1_t1 window_x281 1.0
 x282_v1_t1 obj 0.6231485188290923
 x282_v1_t1 one_v1 1.0
 x282_v1_t1 teammax_t1 1.0
 x282_v1_t1 teammin_t1 -1.0
 x282_v1_t1 slots_t1 -1.0
 x282_v1_t1 window_x282 1.0
 x283_v1_t1 obj 0.6231485188290923
 x283_v1_t1 one_v1 1.0
 x283_v1_t1 teammax_t1 1.0
 x283_v1_t1 teammin_t1 -1.0
 x283_v1_t1 slots_t1 -1.0
 x283_v1_t1 window_x283 1.0
 x284_v1_t1 obj 0.6231485188290923
 x284_v1_t1 one_v1 1.0
 x284_v1_t1 teammax_t1 1.0
 x284_v1_t1 teammin_t1 -1.0
 x284_v1_t1 slots_t1 -1.0
 x284_v1_t1 window_x284 1.0
 x285_v2_t1 obj 0.5804263973198015
 x285_v2_t1 one_v2 1.0
 x285_v2_t1 teammax_t1 1.0
 x285_v2_t1 teammin_t1 -1.0
 x285_v2_t1 slots_t1 -1.0
 x285_v2_t1 window_x285 1.0
 x286_v2_t1 obj 0.5804263973198015
 x286_v2_t1 one_v2 1.0
 x286_v2_t1 teammax_t1 1.0
 x286_v2_t1 teammin_t1 -1.0
 x286_v2_t1 slots_t1 -1.0
 x286_v2_t1 window_x286 1.0
 x287_v2_t1 obj 0.5804263973198015
 x287_v2_t1 one_v2 1.0
 x287_v2_t1 teammax_t1 1.0
 x287_v2_t1 teammin_t1 -1.0
 x287_v2_t1 slots_t1 -1.0
 x287_v2_t1 window_x287 1.0
 x288_v2_t1 obj 0.5804263973198015
 x288_v2_t1 one_v2 1.0
 x288_v2_t1 teammax_t1 1.0
 x288_v2_t1 teammin_t1 -1.0
 x288_v2_t1 slots_t1 -1.0
 x288_v2_t1 window_x288 1.0
 x289_v2_t1 obj 0.5804263973198015
 x289_v2_t1 one_v2 1.0
 x289_v2_t1 teammax_t1 1.0
 x289_v2_t1 teammin_t1 -1.0
 x289_v2_t1 slots_t1 -1.0
 x289_v2_t1 window_x289 1.0
 x290_v3_t1 obj 0.6930574010624833
 x290_v3_t1 one_v3 1.0
 x290_v3_t1 teammax_t1 1.0
 x290_v3_t1 teammin_t1 -1.0
 x290_v3_t1 slots_t1 -1.0
 x290_v3_t1 window_x290 1.0
 x291_v3_t1 obj 0.6930574010624833
 x291_v3_t1 one_v3 1.0
 x291_v3_t1 teammax_t1 1.0
 x291_v3_t1 teammin_t1 -1.0
 x291_v3_t1 slots_t1 -1.0
 x291_v3_t1 window_x291 1.0
 x292_v3_t1 obj 0.6930574010624833
 x292_v3_t1 one_v3 1.0
 x292_v3_t1 teammax_t1 1.0
 x292_v3_t1 teammin_t1 -1.0
 x292_v3_t1 slots_t1 -1.0
 x292_v3_t1 window_x292 1.0
 x293_v3_t1 obj 0.6930574010624833
 x293_v3_t1 one_v3 1.0
 x293_v3_t1 teammax_t1 1.0
 x293_v3_t1 teammin_t1 -1.0
 x293_v3_t1 slots_t1 -1.0
 x293_v3_t1 window_x293 1.0
 x294_v3_t1 obj 0.6930574010624833
 x294_v3_t1 one_v3 1.0
 x294_v3_t1 teammax_t1 1.0
 x294_v3_t1 teammin_t1 -1.0
 x294_v3_t1 slots_t1 -1.0
 x294_v3_t1 window_x294 1.0
 x295_v4_t1 obj 0.8950730766159959
 x295_v4_t1 one_v4 1.0
 x295_v4_t1 teammax_t1 1.0
 x295_v4_t1 teammin_t1 -1.0
 x295_v4_t1 slots_t1 -1.0
 x295_v4_t1 window_x295 1.0
 x296_v4_t1 obj 0.8950730766159959
 x296_v4_t1 one_v4 1.0
 x296_v4_t1 teammax_t1 1.0
 x296_v4_t1 teammin_t1 -1.0
 x296_v4_t1 slots_t1 -1.0
 x296_v4_t1 window_x296 1.0
 x297_v4_t1 obj 0.8950730766159959
 x297_v4_t1 one_v4 1.0
 x297_v4_t1 teammax_t1 1.0
 x297_v4_t1 teammin_t1 -1.0
 x297_v4_t1 slots_t1 -1.0
 x297_v4_t1 window_x297 1.0
 x298_v4_t1 obj 0.8950730766159959
 x298_v4_t1 one_v4 1.0
 x298_v4_t1 teammax_t1 1.0
 x298_v4_t1 teammin_t1 -1.0
 x298_v4_t1 slots_t1 -1.0
 x298_v4_t1 window_x298 1.0
 x299_v4_t1 obj 0.8950730766159959
 x299_v4_t1 one_v4 1.0
 x299_v4_t1 teammax_t1 1.0
 x299_v4_t1 teammin_t1 -1.0
 x299_v4_t1 slots_t1 -1.0
 x299_v4_t1 window_x299 1.0
 x300_v5_t1 obj 0.7144515194277954
 x300_v5_t1 one_v5 1.0
 x300_v5_t1 teammax_t1 1.0
 x300_v5_t1 teammin_t1 -1.0
 x300_v5_t1 slots_t1 -1.0
 x300_v5_t1 window_x300 1.0
 x301_v5_t1 obj 0.7144515194277954
 x301_v5_t1 one_v5 1.0
 x301_v5_t1 teammax_t1 1.0
 x301_v5_t1 teammin_t1 -1.0
 x301_v5_t1 slots_t1 -1.0
 x301_v5_t1 window_x301 1.0
 x302_v5_t1 obj 0.7144515194277954
 x302_v5_t1 one_v5 1.0
 x302_v5_t1 teammax_t1 1.0
 x302_v5_t1 teammin_t1 -1.0
 x302_v5_t1 slots_t1 -1.0
 x302_v5_t1 window_x302 1.0
 x303_v5_t1 obj 0.7144515194277954
 x303_v5_t1 one_v5 1.0
 x303_v5_t1 teammax_t1 1.0
 x303_v5_t1 teammin_t1 -1.0
 x303_v5_t1 slots_t1 -1.0
 x303_v5_t1 window_x303 1.0
 x304_v5_t1 obj 0.7144515194277954
 x304_v5_t1 one_v5 1.0
 x304_v5_t1 teammax_t1 1.0
 x304_v5_t1 teammin_t1 -1.0
 x304_v5_t1 slots_t1 -1.0
 x304_v5_t1 window_x304 1.0
 x305_v0_t2 obj 0.8373320342330173
 x305_v0_t2 one_v0 1.0
 x305_v0_t2 teammax_t2 1.0
 x305_v0_t2 teammin_t2 -1.0
 x305_v0_t2 slots_t2 -1.0
 x305_v0_t2 window_x305 1.0
 x306_v0_t2 obj 0.8399620914466481
 x306_v0_t2 one_v0 1.0
 x306_v0_t2 teammax_t2 1.0
 x306_v0_t2 teammin_t2 -1.0
 x306_v0_t2 slots_t2 -1.0
 x306_v0_t2 window_x306 1.0
 x307_v0_t2 obj 0.8373320342330173
 x307_v0_t2 one_v0 1.0
 x307_v0_t2 teammax_t2 1.0
 x307_v0_t2 teammin_t2 -1.0
 x307_v0_t2 slots_t2 -1.0
 x307_v0_t2 window_x307 1.0
 x308_v0_t2 obj 0.8791172124682577
 x308_v0_t2 one_v0 1.0
 x308_v0_t2 teammax_t2 1.0
 x308_v0_t2 teammin_t2 -1.0
 x308_v0_t2 slots_t2 -1.0
 x308_v0_t2 window_x308 1.0
 x309_v0_t2 obj 0.8373320342330173
 x309_v0_t2 one_v0 1.0
 x309_v0_t2 teammax_t2 1.0
 x309_v0_t2 teammin_t2 -1.0
 x309_v0_t2 slots_t2 -1.0
 x309_v0_t2 window_x309 1.0
 x310_v1_t2 obj 1.0448758460440795
 x310_v1_t2 one_v1 1.0
 x310_v1_t2 teammax_t2 1.0
 x310_v1_t2 teammin_t2 -1.0
 x310_v1_t2 slots_t2 -1.0
 x310_v1_t2 window_x310 1.0
 x311_v1_t2 obj 1.0448758460440795
 x311_v1_t2 one_v1 1.0
 x311_v1_t2 teammax_t2 1.0
 x311_v1_t2 teammin_t2 -1.0
 x311_v1_t2 slots_t2 -1.0
 x311_v1_t2 window_x311 1.0
 x312_v1_t2 obj 1.0448758460440795
 x312_v1_t2 one_v1 1.0
 x312_v1_t2 teammax_t2 1.0
 x312_v1_t2 teammin_t2 -1.0
 x312_v1_t2 slots_t2 -1.0
 x312_v1_t2 window_x312 1.0
 x313_v1_t2 obj 1.0448758460440795
 x313_v1_t2 one_v1 1.0
 x313_v1_t2 teammax_t2 1.0
 x313_v1_t2 teammin_t2 -1.0
 x313_v1_t2 slots_t2 -1.0
 x313_v1_t2 window_x313 1.0
 x314_v1_t2 obj 1.0448758460440795
 x314_v1_t2 one_v1 1.0
 x314_v1_t2 teammax_t2 1.0
 x314_v1_t2 teammin_t2 -1.0
 x314_v1_t2 slots_t2 -1.0
 x314_v1_t2 window_x314 1.0
 x315_v2_t2 obj 0.6599639673447025
 x315_v2_t2 one_v2 1.0
 x315_v2_t2 teammax_t2 1.0
 x315_v2_t2 teammin_t2 -1.0
 x315_v2_t2 slots_t2 -1.0
 x315_v2_t2 window_x315 1.0
 x316_v2_t2 obj 0.6599639673447025
 x316_v2_t2 one_v2 1.0
 x316_v2_t2 teammax_t2 1.0
 x316_v2_t2 teammin_t2 -1.0
 x316_v2_t2 slots_t2 -1.0
 x316_v2_t2 window_x316 1.0
 x317_v2_t2 obj 0.6599639673447025
 x317_v2_t2 one_v2 1.0
 x317_v2_t2 teammax_t2 1.0
 x317_v2_t2 teammin_t2 -1.0
 x317_v2_t2 slots_t2 -1.0
 x317_v2_t2 window_x317 1.0
 x318_v2_t2 obj 0.6599639673447025
 x318_v2_t2 one_v2 1.0
 x318_v2_t2 teammax_t2 1.0
 x318_v2_t2 teammin_t2 -1.0
 x318_v2_t2 slots_t2 -1.0
 x318_v2_t2 window_x318 1.0
 x319_v2_t2 obj 0.6599639673447025
 x319_v2_t2 one_v2 1.0
 x319_v2_t2 teammax_t2 1.0
 x319_v2_t2 teammin_t2 -1.0
 x319_v2_t2 slots_t2 -1.0
 x319_v2_t2 window_x319 1.0
 x320_v3_t2 obj 0.7712441631507108
 x320_v3_t2 one_v3 1.0
 x320_v3_t2 teammax_t2 1.0
 x320_v3_t2 teammin_t2 -1.0
 x320_v3_t2 slots_t2 -1.0
 x320_v3_t2 window_x320 1.0
 x321_v3_t2 obj 0.7712441631507108
 x321_v3_t2 one_v3 1.0
 x321_v3_t2 teammax_t2 1.0
 x321_v3_t2 teammin_t2 -1.0
 x321_v3_t2 slots_t2 -1.0
 x321_v3_t2 window_x321 1.0
 x322_v3_t2 obj 0.7712441631507108
 x322_v3_t2 one_v3 1.0
 x322_v3_t2 teammax_t2 1.0
 x322_v3_t2 teammin_t2 -1.0
 x322_v3_t2 slots_t2 -1.0
 x322_v3_t2 window_x322 1.0
 x323_v3_t2 obj 0.7712441631507108
 x323_v3_t2 one_v3 1.0
 x323_v3_t2 teammax_t2 1.0
 x323_v3_t2 teammin_t2 -1.0
 x323_v3_t2 slots_t2 -1.0
 x323_v3_t2 window_x323 1.0
 x324_v3_t2 obj 0.7712441631507108
 x324_v3_t2 one_v3 1.0
 x324_v3_t2 teammax_t2 1.0
 x324_v3_t2 teammin_t2 -1.0
 x324_v3_t2 slots_t2 -1.0
 x324_v3_t2 window_x324 1.0
 x325_v4_t2 obj 0.926452681378987
 x325_v4_t2 one_v4 1.0
 x325_v4_t2 teammax_t2 1.0
 x325_v4_t2 teammin_t2 -1.0
 x325_v4_t2 slots_t2 -1.0
 x325_v4_t2 window_x325 1.0
 x326_v4_t2 obj 0.9537579929504441
 x326_v4_t2 one_v4 1.0
 x326_v4_t2 teammax_t2 1.0
 x326_v4_t2 teammin_t2 -1.0
 x326_v4_t2 slots_t2 -1.0
 x326_v4_t2 window_x326 1.0
 x327_v4_t2 obj 1.0065741661434369
 x327_v4_t2 one_v4 1.0
 x327_v4_t2 teammax_t2 1.0
 x327_v4_t2 teammin_t2 -1.0
 x327_v4_t2 slots_t2 -1.0
 x327_v4_t2 window_x327 1.0
 x328_v4_t2 obj 1.0065741661434369
 x328_v4_t2 one_v4 1.0
 x328_v4_t2 teammax_t2 1.0
 x328_v4_t2 teammin_t2 -1.0
 x328_v4_t2 slots_t2 -1.0
 x328_v4_t2 window_x328 1.0
 x329_v4_t2 obj 0.926452681378987
 x329_v4_t2 one_v4 1.0
 x329_v4_t2 teammax_t2 1.0
 x329_v4_t2 teammin_t2 -1.0
 x329_v4_t2 slots_t2 -1.0
 x329_v4_t2 window_x329 1.0
 x330_v5_t2 obj 0.7920527826420606
 x330_v5_t2 one_v5 1.0
 x330_v5_t2 teammax_t2 1.0
 x330_v5_t2 teammin_t2 -1.0
 x330_v5_t2 slots_t2 -1.0
 x330_v5_t2 window_x330 1.0
 x331_v5_t2 obj 0.7920527826420606
 x331_v5_t2 one_v5 1.0
 x331_v5_t2 teammax_t2 1.0
 x331_v5_t2 teammin_t2 -1.0
 x331_v5_t2 slots_t2 -1.0
 x331_v5_t2 window_x331 1.0
 x332_v5_t2 obj 0.7920527826420606
 x332_v5_t2 one_v5 1.0
 x332_v5_t2 teammax_t2 1.0
 x332_v5_t2 teammin_t2 -1.0
 x332_v5_t2 slots_t2 -1.0
 x332_v5_t2 window_x332 1.0
 x333_v5_t2 obj 0.7920527826420606
 x333_v5_t2 one_v5 1.0
 x333_v5_t2 teammax_t2 1.0
 x333_v5_t2 teammin_t2 -1.0
 x333_v5_t2 slots_t2 -1.0
 x333_v5_t2 window_x333 1.0
 x334_v5_t2 obj 0.7920527826420606
 x334_v5_t2 one_v5 1.0
 x334_v5_t2 teammax_t2 1.0
 x334_v5_t2 teammin_t2 -1.0
 x334_v5_t2 slots_t2 -1.0
 x334_v5_t2 window_x334 1.0
 x335_v0_t3 obj 0.8194982909658808
 x335_v0_t3 one_v0 1.0
 x335_v0_t3 teammax_t3 1.0
 x335_v0_t3 teammin_t3 -1.0
 x335_v0_t3 slots_t3 -1.0
 x335_v0_t3 window_x335 1.0
 x336_v0_t3 obj 0.8198186628999441
 x336_v0_t3 one_v0 1.0
 x336_v0_t3 teammax_t3 1.0
 x336_v0_t3 teammin_t3 -1.0
 x336_v0_t3 slots_t3 -1.0
 x336_v0_t3 window_x336 1.0
 x337_v0_t3 obj 0.8195000688068459
 x337_v0_t3 one_v0 1.0
 x337_v0_t3 teammax_t3 1.0
 x337_v0_t3 teammin_t3 -1.0
 x337_v0_t3 slots_t3 -1.0
 x337_v0_t3 window_x337 1.0
 x338_v0_t3 obj 0.8592587472774258
 x338_v0_t3 one_v0 1.0
 x338_v0_t3 teammax_t3 1.0
 x338_v0_t3 teammin_t3 -1.0
 x338_v0_t3 slots_t3 -1.0
 x338_v0_t3 window_x338 1.0
 x339_v0_t3 obj 0.8195000688068459
 x339_v0_t3 one_v0 1.0
 x339_v0_t3 teammax_t3 1.0
 x339_v0_t3 teammin_t3 -1.0
 x339_v0_t3 slots_t3 -1.0
 x339_v0_t3 window_x339 1.0
 x340_v1_t3 obj 0.7191306847179824
 x340_v1_t3 one_v1 1.0
 x340_v1_t3 teammax_t3 1.0
 x340_v1_t3 teammin_t3 -1.0
 x340_v1_t3 slots_t3 -1.0
 x340_v1_t3 window_x340 1.0
 x341_v1_t3 obj 0.8167386495668834
 x341_v1_t3 one_v1 1.0
 x341_v1_t3 teammax_t3 1.0
 x341_v1_t3 teammin_t3 -1.0
 x341_v1_t3 slots_t3 -1.0
 x341_v1_t3 window_x341 1.0
 x342_v1_t3 obj 0.8062094817261246
 x342_v1_t3 one_v1 1.0
 x342_v1_t3 teammax_t3 1.0
 x342_v1_t3 teammin_t3 -1.0
 x342_v1_t3 slots_t3 -1.0
 x342_v1_t3 window_x342 1.0
 x343_v1_t3 obj 0.8167386495668834
 x343_v1_t3 one_v1 1.0
 x343_v1_t3 teammax_t3 1.0
 x343_v1_t3 teammin_t3 -1.0
 x343_v1_t3 slots_t3 -1.0
 x343_v1_t3 window_x343 1.0
 x344_v1_t3 obj 0.7191306847179824
 x344_v1_t3 one_v1 1.0
 x344_v1_t3 teammax_t3 1.0
 x344_v1_t3 teammin_t3 -1.0
 x344_v1_t3 slots_t3 -1.0
 x344_v1_t3 window_x344 1.0
 x345_v2_t3 obj 0.6646408503375846
 x345_v2_t3 one_v2 1.0
 x345_v2_t3 teammax_t3 1.0
 x345_v2_t3 teammin_t3 -1.0
 x345_v2_t3 slots_t3 -1.0
 x345_v2_t3 window_x345 1.0
 x346_v2_t3 obj 0.6646408503375846
 x346_v2_t3 one_v2 1.0
 x346_v2_t3 teammax_t3 1.0
 x346_v2_t3 teammin_t3 -1.0
 x346_v2_t3 slots_t3 -1.0
 x346_v2_t3 window_x346 1.0
 x347_v2_t3 obj 0.6646408503375846
 x347_v2_t3 one_v2 1.0
 x347_v2_t3 teammax_t3 1.0
 x347_v2_t3 teammin_t3 -1.0
 x347_v2_t3 slots_t3 -1.0
 x347_v2_t3 window_x347 1.0
 x348_v2_t3 obj 0.6646408503375846
 x348_v2_t3 one_v2 1.0
 x348_v2_t3 teammax_t3 1.0
 x348_v2_t3 teammin_t3 -1.0
 x348_v2_t3 slots_t3 -1.0
 x348_v2_t3 window_x348 1.0
 x349_v2_t3 obj 0.6646408503375846
 x349_v2_t3 one_v2 1.0
 x349_v2_t3 teammax_t3 1.0
 x349_v2_t3 teammin_t3 -1.0
 x349_v2_t3 slots_t3 -1.0
 x349_v2_t3 window_x349 1.0
 x350_v3_t3 obj 0.7792694672779985
 x350_v3_t3 one_v3 1.0
 x350_v3_t3 teammax_t3 1.0
 x350_v3_t3 teammin_t3 -1.0
 x350_v3_t3 slots_t3 -1.0
 x350_v3_t3 window_x350 1.0
 x351_v3_t3 obj 0.7792694672779985
 x351_v3_t3 one_v3 1.0
 x351_v3_t3 teammax_t3 1.0
 x351_v3_t3 teammin_t3 -1.0
 x351_v3_t3 slots_t3 -1.0
 x351_v3_t3 window_x351 1.0
 x352_v3_t3 obj 0.7792694672779985
 x352_v3_t3 one_v3 1.0
 x352_v3_t3 teammax_t3 1.0
 x352_v3_t3 teammin_t3 -1.0
 x352_v3_t3 slots_t3 -1.0
 x352_v3_t3 window_x352 1.0
 x353_v3_t3 obj 0.7792694672779985
 x353_v3_t3 one_v3 1.0
 x353_v3_t3 teammax_t3 1.0
 x353_v3_t3 teammin_t3 -1.0
 x353_v3_t3 slots_t3 -1.0
 x353_v3_t3 window_x353 1.0
 x354_v3_t3 obj 0.7792694672779985
 x354_v3_t3 one_v3 1.0
 x354_v3_t3 teammax_t3 1.0
 x354_v3_t3 teammin_t3 -1.0
 x354_v3_t3 slots_t3 -1.0
 x354_v3_t3 window_x354 1.0
 x355_v4_t3 obj 0.9153512083281793
 x355_v4_t3 one_v4 1.0
 x355_v4_t3 teammax_t3 1.0
 x355_v4_t3 teammin_t3 -1.0
 x355_v4_t3 slots_t3 -1.0
 x355_v4_t3 window_x355 1.0
 x356_v4_t3 obj 0.9918875347794684
 x356_v4_t3 one_v4 1.0
 x356_v4_t3 teammax_t3 1.0
 x356_v4_t3 teammin_t3 -1.0
 x356_v4_t3 slots_t3 -1.0
 x356_v4_t3 window_x356 1.0
 x357_v4_t3 obj 1.024128729701955
 x357_v4_t3 one_v4 1.0
 x357_v4_t3 teammax_t3 1.0
 x357_v4_t3 teammin_t3 -1.0
 x357_v4_t3 slots_t3 -1.0
 x357_v4_t3 window_x357 1.0
 x358_v4_t3 obj 0.9918875347794684
 x358_v4_t3 one_v4 1.0
 x358_v4_t3 teammax_t3 1.0
 x358_v4_t3 teammin_t3 -1.0
 x358_v4_t3 slots_t3 -1.0
 x358_v4_t3 window_x358 1.0
 x359_v4_t3 obj 0.9153512083281793
 x359_v4_t3 one_v4 1.0
 x359_v4_t3 teammax_t3 1.0
 x359_v4_t3 teammin_t3 -1.0
 x359_v4_t3 slots_t3 -1.0
 x359_v4_t3 window_x359 1.0
 x360_v5_t3 obj 0.7931671148374901
 x360_v5_t3 one_v5 1.0
 x360_v5_t3 teammax_t3 1.0
 x360_v5_t3 teammin_t3 -1.0
 x360_v5_t3 slots_t3 -1.0
 x360_v5_t3 window_x360 1.0
 x361_v5_t3 obj 0.7931671148374901
 x361_v5_t3 one_v5 1.0
 x361_v5_t3 teammax_t3 1.0
 x361_v5_t3 teammin_t3 -1.0
 x361_v5_t3 slots_t3 -1.0
 x361_v5_t3 window_x361 1.0
 x362_v5_t3 obj 0.7931671148374901
 x362_v5_t3 one_v5 1.0
 x362_v5_t3 teammax_t3 1.0
 x362_v5_t3 teammin_t3 -1.0
 x362_v5_t3 slots_t3 -1.0
 x362_v5_t3 window_x362 1.0
 x363_v5_t3 obj 0.7931671148374901
 x363_v5_t3 one_v5 1.0
 x363_v5_t3 teammax_t3 1.0
 x363_v5_t3 teammin_t3 -1.0
 x363_v5_t3 slots_t3 -1.0
 x363_v5_t3 window_x363 1.0
 x364_v5_t3 obj 0.7931671148374901
 x364_v5_t3 one_v5 1.0
 x364_v5_t3 teammax_t3 1.0
 x364_v5_t3 teammin_t3 -1.0
 x364_v5_t3 slots_t3 -1.0
 x364_v5_t3 window_x364 1.0
 y0 obj -4.0
 y0 teammax_t0 -6.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.0
 y1 teammax_t1 -6.0
 y1 teammin_t1 2.0
 y1 tot_t1 -1.0
 y2 obj -2.0
 y2 teammax_t2 -6.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.0
 y3 teammax_t3 -6.0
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
 tot_t0_0 window_x245 -1.0
 tot_t0_0 window_x246 -1.0
 tot_t0_0 window_x247 -1.0
 tot_t0_0 window_x248 -1.0
 tot_t0_0 window_x249 -1.0
 tot_t0_0 window_x250 -1.0
 tot_t0_0 window_x251 -1.0
 tot_t0_0 window_x252 -1.0
 tot_t0_0 window_x253 -1.0
 tot_t0_0 window_x254 -1.0
 tot_t0_0 window_x255 -1.0
 tot_t0_0 window_x256 -1.0
 tot_t0_0 window_x257 -1.0
 tot_t0_0 window_x258 -1.0
 tot_t0_0 window_x259 -1.0
 tot_t0_0 window_x260 -1.0
 tot_t0_0 window_x261 -1.0
 tot_t0_0 window_x262 -1.0
 tot_t0_0 window_x263 -1.0
 tot_t0_0 window_x264 -1.0
 tot_t0_0 window_x265 -1.0
 tot_t0_0 window_x266 -1.0
 tot_t0_0 window_x267 -1.0
 tot_t0_0 window_x268 -1.0
 tot_t0_0 window_x269 -1.0
 tot_t0_0 window_x270 -1.0
 tot_t0_0 window_x271 -1.0
 tot_t0_0 window_x272 -1.0
 tot_t0_0 window_x273 -1.0
 tot_t0_0 window_x274 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
 tot_t2_0 window_x123 -1.0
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
 tot_t2_0 window_x305 -1.0
 tot_t2_0 window_x306 -1.0
 tot_t2_0 window_x307 -1.0
 tot_t2_0 window_x308 -1.0
 tot_t2_0 window_x309 -1.0
 tot_t2_0 window_x310 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
 tot_t3_0 window_x183 -1.0
 tot_t3_0 window_x184 -1.0
 tot_t3_0 window_x185 -1.0
 tot_t3_0 window_x186 -1.0
 tot_t3_0 window_x187 -1.0
 tot_t3_0 window_x188 -1.0
 tot_t3_0 window_x189 -1.0
 tot_t3_0 window_x190 -1.0
 tot_t3_0 window_x191 -1.0
 tot_t3_0 window_x192 -1.0
 tot_t3_0 window_x193 -1.0
 tot_t3_0 window_x194 -1.0
 tot_t3_0 window_x195 -1.0
 tot_t3_0 window_x196 -1.0
 tot_t3_0 window_x197 -1.0
 tot_t3_0 window_x198 -1.0
 tot_t3_0 window_x199 -1.0
 tot_t3_0 window_x200 -1.0
 tot_t3_0 window_x201 -1.0
 tot_t3_0 window_x202 -1.0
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
 tot_t3_0 window_x355 -1.0
 tot_t3_0 window_x356 -1.0
 tot_t3_0 window_x357 -1.0
 tot_t3_0 window_x358 -1.0
 tot_t3_0 window_x359 -1.0
 tot_t3_0 window_x360 -1.0
 tot_t3_0 window_x361 -1.0
 tot_t3_0 window_x362 -1.0
 tot_t3_0 window_x363 -1.0
 tot_t3_0 window_x364 -1.0
 MARKER 'MARKER' 'INTEND'
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
 rhs one_v5 1.0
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
 BV bnd x17_v1_t0
 BV bnd x18_v1_t0
 BV bnd x19_v1_t0
 BV bnd x20_v1_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v2_t0
 BV bnd x27_v2_t0
 BV bnd x28_v2_t0
 BV bnd x29_v2_t0
 BV bnd x30_v2_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 BV bnd x38_v3_t0
 BV bnd x39_v3_t0
 BV bnd x40_v3_t0
 BV bnd x41_v3_t0
 BV bnd x42_v4_t0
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
 BV bnd x53_v5_t0
 BV bnd x54_v5_t0
 BV bnd x55_v5_t0
 BV bnd x56_v5_t0
 BV bnd x57_v5_t0
 BV bnd x58_v5_t0
 BV bnd x59_v5_t0
 BV bnd x60_v5_t0
 BV bnd x61_v5_t0
 BV bnd x62_v5_t0
 BV bnd x63_v5_t0
 BV bnd x64_v0_t1
 BV bnd x65_v0_t1
 BV bnd x66_v0_t1
 BV bnd x67_v0_t1
 BV bnd x68_v0_t1
 BV bnd x69_v0_t1
 BV bnd x70_v0_t1
 BV bnd x71_v0_t1
 BV bnd x72_v1_t1
 BV bnd x73_v1_t1
 BV bnd x74_v1_t1
 BV bnd x75_v1_t1
 BV bnd x76_v1_t1
 BV bnd x77_v1_t1
 BV bnd x78_v1_t1
 BV bnd x79_v1_t1
 BV bnd x80_v1_t1
 BV bnd x81_v1_t1
 BV bnd x82_v1_t1
 BV bnd x83_v2_t1
 BV bnd x84_v2_t1
 BV bnd x85_v2_t1
 BV bnd x86_v2_t1
 BV bnd x87_v2_t1
 BV bnd x88_v2_t1
 BV bnd x89_v2_t1
 BV bnd x90_v2_t1
 BV bnd x91_v2_t1
 BV bnd x92_v2_t1
 BV bnd x93_v3_t1
 BV bnd x94_v3_t1
 BV bnd x95_v3_t1
 BV bnd x96_v3_t1
 BV bnd x97_v3_t1
 BV bnd x98_v3_t1
 BV bnd x99_v3_t1
 BV bnd x100_v3_t1
 BV bnd x101_v3_t1
 BV bnd x102_v3_t1
 BV bnd x103_v4_t1
 BV bnd x104_v4_t1
 BV bnd x105_v4_t1
 BV bnd x106_v4_t1
 BV bnd x107_v4_t1
 BV bnd x108_v4_t1
 BV bnd x109_v4_t1
 BV bnd x110_v4_t1
 BV bnd x111_v4_t1
 BV bnd x112_v4_t1
 BV bnd x113_v5_t1
 BV bnd x114_v5_t1
 BV bnd x115_v5_t1
 BV bnd x116_v5_t1
 BV bnd x117_v5_t1
 BV bnd x118_v5_t1
 BV bnd x119_v5_t1
 BV bnd x120_v5_t1
 BV bnd x121_v5_t1
 BV bnd x122_v5_t1
 BV bnd x123_v0_t2
 BV bnd x124_v0_t2
 BV bnd x125_v0_t2
 BV bnd x126_v0_t2
 BV bnd x127_v0_t2
 BV bnd x128_v0_t2
 BV bnd x129_v0_t2
 BV bnd x130_v0_t2
 BV bnd x131_v1_t2
 BV bnd x132_v1_t2
 BV bnd x133_v1_t2
 BV bnd x134_v1_t2
 BV bnd x135_v1_t2
 BV bnd x136_v1_t2
 BV bnd x137_v1_t2
 BV bnd x138_v1_t2
 BV bnd x139_v1_t2
 BV bnd x140_v1_t2
 BV bnd x141_v1_t2
 BV bnd x142_v2_t2
 BV bnd x143_v2_t2
 BV bnd x144_v2_t2
 BV bnd x145_v2_t2
 BV bnd x146_v2_t2
 BV bnd x147_v2_t2
 BV bnd x148_v2_t2
 BV bnd x149_v2_t2
 BV bnd x150_v2_t2
 BV bnd x151_v2_t2
 BV bnd x152_v3_t2
 BV bnd x153_v3_t2
 BV bnd x154_v3_t2
 BV bnd x155_v3_t2
 BV bnd x156_v3_t2
 BV bnd x157_v3_t2
 BV bnd x158_v3_t2
 BV bnd x159_v3_t2
 BV bnd x160_v3_t2
 BV bnd x161_v3_t2
 BV bnd x162_v3_t2
 BV bnd x163_v4_t2
 BV bnd x164_v4_t2
 BV bnd x165_v4_t2
 BV bnd x166_v4_t2
 BV bnd x167_v4_t2
 BV bnd x168_v4_t2
 BV bnd x169_v4_t2
 BV bnd x170_v4_t2
 BV bnd x171_v4_t2
 BV bnd x172_v4_t2
 BV bnd x173_v5_t2
 BV bnd x174_v5_t2
 BV bnd x175_v5_t2
 BV bnd x176_v5_t2
 BV bnd x177_v5_t2
 BV bnd x178_v5_t2
 BV bnd x179_v5_t2
 BV bnd x180_v5_t2
 BV bnd x181_v5_t2
 BV bnd x182_v5_t2
 BV bnd x183_v0_t3
 BV bnd x184_v0_t3
 BV bnd x185_v0_t3
 BV bnd x186_v0_t3
 BV bnd x187_v0_t3
 BV bnd x188_v0_t3
 BV bnd x189_v0_t3
 BV bnd x190_v0_t3
 BV bnd x191_v1_t3
 BV bnd x192_v1_t3
 BV bnd x193_v1_t3
 BV bnd x194_v1_t3
 BV bnd x195_v1_t3
 BV bnd x196_v1_t3
 BV bnd x197_v1_t3
 BV bnd x198_v1_t3
 BV bnd x199_v1_t3
 BV bnd x200_v1_t3
 BV bnd x201_v1_t3
 BV bnd x202_v1_t3
 BV bnd x203_v2_t3
 BV bnd x204_v2_t3
 BV bnd x205_v2_t3
 BV bnd x206_v2_t3
 BV bnd x207_v2_t3
 BV bnd x208_v2_t3
 BV bnd x209_v2_t3
 BV bnd x210_v2_t3
 BV bnd x211_v2_t3
 BV bnd x212_v2_t3
 BV bnd x213_v3_t3
 BV bnd x214_v3_t3
 BV bnd x215_v3_t3
 BV bnd x216_v3_t3
 BV bnd x217_v3_t3
 BV bnd x218_v3_t3
 BV bnd x219_v3_t3
 BV bnd x220_v3_t3
 BV bnd x221_v3_t3
 BV bnd x222_v3_t3
 BV bnd x223_v3_t3
 BV bnd x224_v3_t3
 BV bnd x225_v4_t3
 BV bnd x226_v4_t3
 BV bnd x227_v4_t3
 BV bnd x228_v4_t3
 BV bnd x229_v4_t3
 BV bnd x230_v4_t3
 BV bnd x231_v4_t3
 BV bnd x232_v4_t3
 BV bnd x233_v4_t3
 BV bnd x234_v4_t3
 BV bnd x235_v5_t3
 BV bnd x236_v5_t3
 BV bnd x237_v5_t3
 BV bnd x238_v5_t3
 BV bnd x239_v5_t3
 BV bnd x240_v5_t3
 BV bnd x241_v5_t3
 BV bnd x242_v5_t3
 BV bnd x243_v5_t3
 BV bnd x244_v5_t3
 BV bnd x245_v0_t0
 BV bnd x246_v0_t0
 BV bnd x247_v0_t0
 BV bnd x248_v0_t0
 BV bnd x249_v0_t0
 BV bnd x250_v1_t0
 BV bnd x251_v1_t0
 BV bnd x252_v1_t0
 BV bnd x253_v1_t0
 BV bnd x254_v1_t0
 BV bnd x255_v2_t0
 BV bnd x256_v2_t0
 BV bnd x257_v2_t0
 BV bnd x258_v2_t0
 BV bnd x259_v2_t0
 BV bnd x260_v3_t0
 BV bnd x261_v3_t0
 BV bnd x262_v3_t0
 BV bnd x263_v3_t0
 BV bnd x264_v3_t0
 BV bnd x265_v4_t0
 BV bnd x266_v4_t0
 BV bnd x267_v4_t0
 BV bnd x268_v4_t0
 BV bnd x269_v4_t0
 BV bnd x270_v5_t0
 BV bnd x271_v5_t0
 BV bnd x272_v5_t0
 BV bnd x273_v5_t0
 BV bnd x274_v5_t0
 BV bnd x275_v0_t1
 BV bnd x276_v0_t1
 BV bnd x277_v0_t1
 BV bnd x278_v0_t1
 BV bnd x279_v0_t1
 BV bnd x280_v1_t1
 BV bnd x281_v1_t1
 BV bnd x282_v1_t1
 BV bnd x283_v1_t1
 BV bnd x284_v1_t1
 BV bnd x285_v2_t1
 BV bnd x286_v2_t1
 BV bnd x287_v2_t1
 BV bnd x288_v2_t1
 BV bnd x289_v2_t1
 BV bnd x290_v3_t1
 BV bnd x291_v3_t1
 BV bnd x292_v3_t1
 BV bnd x293_v3_t1
 BV bnd x294_v3_t1
 BV bnd x295_v4_t1
 BV bnd x296_v4_t1
 BV bnd x297_v4_t1
 BV bnd x298_v4_t1
 BV bnd x299_v4_t1
 BV bnd x300_v5_t1
 BV bnd x301_v5_t1
 BV bnd x302_v5_t1
 BV bnd x303_v5_t1
 BV bnd x304_v5_t1
 BV bnd x305_v0_t2
 BV bnd x306_v0_t2
 BV bnd x307_v0_t2
 BV bnd x308_v0_t2
 BV bnd x309_v0_t2
 BV bnd x310_v1_t2
 BV bnd x311_v1_t2
 BV bnd x312_v1_t2
 BV bnd x313_v1_t2
 BV bnd x314_v1_t2
 BV bnd x315_v2_t2
 BV bnd x316_v2_t2
 BV bnd x317_v2_t2
 BV bnd x318_v2_t2
 BV bnd x319_v2_t2
 BV bnd x320_v3_t2
 BV bnd x321_v3_t2
 BV bnd x322_v3_t2
 BV bnd x323_v3_t2
 BV bnd x324_v3_t2
 BV bnd x325_v4_t2
 BV bnd x326_v4_t2
 BV bnd x327_v4_t2
 BV bnd x328_v4_t2
 BV bnd x329_v4_t2
 BV bnd x330_v5_t2
 BV bnd x331_v5_t2
 BV bnd x332_v5_t2
 BV bnd x333_v5_t2
 BV bnd x334_v5_t2
 BV bnd x335_v0_t3
 BV bnd x336_v0_t3
 BV bnd x337_v0_t3
 BV bnd x338_v0_t3
 BV bnd x339_v0_t3
 BV bnd x340_v1_t3
 BV bnd x341_v1_t3
 BV bnd x342_v1_t3
 BV bnd x343_v1_t3
 BV bnd x344_v1_t3
 BV bnd x345_v2_t3
 BV bnd x346_v2_t3
 BV bnd x347_v2_t3
 BV bnd x348_v2_t3
 BV bnd x349_v2_t3
 BV bnd x350_v3_t3
 BV bnd x351_v3_t3
 BV bnd x352_v3_t3
 BV bnd x353_v3_t3
 BV bnd x354_v3_t3
 BV bnd x355_v4_t3
 BV bnd x356_v4_t3
 BV bnd x357_v4_t3
 BV bnd x358_v4_t3
 BV bnd x359_v4_t3
 BV bnd x360_v5_t3
 BV bnd x361_v5_t3
 BV bnd x362_v5_t3
 BV bnd x363_v5_t3
 BV bnd x364_v5_t3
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
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 UP bnd z_t1_5 1.0
 UP bnd z_t1_6 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 UP bnd z_t2_5 1.0
 UP bnd z_t2_6 1.0
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 UP bnd z_t3_5 1.0
 UP bnd z_t3_6 1.0
 BV bnd tot_t3_0
ENDATA
