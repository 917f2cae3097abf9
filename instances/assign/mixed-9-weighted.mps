NAME mixed-9-weighted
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x315
 L window_x316
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.1283277081509973
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.0944425862572627
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.1494816199377238
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.1181203414795584
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.1668511537470119
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 1.1863879856849802
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v1_t0 obj 0.760648823849849
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v1_t0 obj 0.7821492821624163
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.7604957208951333
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.7206547378285657
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 1.3129101222808768
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 1.0666825063312495
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.7393265892802244
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.7585793242584286
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v2_t0 obj 0.5405806344447749
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v2_t0 obj 0.6591101883734173
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.6594455099927231
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.5698864991515876
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.5415567162429558
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.5771205281304341
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.7692891781715394
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v3_t0 obj 0.7943033835909277
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x22_v3_t0 obj 0.9059691459790293
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x23_v3_t0 obj 0.9027735120191964
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x24_v3_t0 obj 0.7976356826403893
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.8062341337851529
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.8277333476235519
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.8526277907442013
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.9042456160459224
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 1.068661825302044
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v4_t0 obj 0.5170779992707999
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x31_v4_t0 obj 0.5680677016452781
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x32_v4_t0 obj 0.5378192493662146
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x33_v4_t0 obj 0.5383535278141176
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x34_v4_t0 obj 0.5989332928487826
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x35_v4_t0 obj 0.6457690502295772
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v5_t0 obj 0.7706414025114525
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x37_v5_t0 obj 0.7673144115392447
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x38_v5_t0 obj 0.6394447009107432
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x39_v5_t0 obj 0.7840311823149643
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x40_v5_t0 obj 1.5833810386863916
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x41_v5_t0 obj 0.7960115976026124
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x42_v5_t0 obj 0.7774911795514576
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x43_v5_t0 obj 0.7648873917685466
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x44_v6_t0 obj 0.7149073137277093
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x45_v6_t0 obj 0.814474492268128
 x45_v6_t0 one_v6 1.0
 x45_v6_t0 teammax_t0 1.0
 x45_v6_t0 teammin_t0 -1.0
 x45_v6_t0 slots_t0 -1.0
 x45_v6_t0 window_x45 1.0
 x46_v6_t0 obj 0.8005771656784857
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x47_v6_t0 obj 0.7277580790694247
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x48_v6_t0 obj 0.7350461828431616
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x49_v6_t0 obj 0.7649890915585708
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x50_v6_t0 obj 0.8199487206465149
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x51_v6_t0 obj 0.9625200213252758
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x52_v7_t0 obj 0.6562038969718018
 x52_v7_t0 one_v7 1.0
 x52_v7_t0 teammax_t0 1.0
 x52_v7_t0 teammin_t0 -1.0
 x52_v7_t0 slots_t0 -1.0
 x52_v7_t0 window_x52 1.0
 x53_v7_t0 obj 0.7150509476323642
 x53_v7_t0 one_v7 1.0
 x53_v7_t0 teammax_t0 1.0
 x53_v7_t0 teammin_t0 -1.0
 x53_v7_t0 slots_t0 -1.0
 x53_v7_t0 window_x53 1.0
 x54_v7_t0 obj 0.6867566550082763
 x54_v7_t0 one_v7 1.0
 x54_v7_t0 teammax_t0 1.0
 x54_v7_t0 teammin_t0 -1.0
 x54_v7_t0 slots_t0 -1.0
 x54_v7_t0 window_x54 1.0
 x55_v7_t0 obj 0.6715371073113522
 x55_v7_t0 one_v7 1.0
 x55_v7_t0 teammax_t0 1.0
 x55_v7_t0 teammin_t0 -1.0
 x55_v7_t0 slots_t0 -1.0
 x55_v7_t0 window_x55 1.0
 x56_v7_t0 obj 0.6838881437164228
 x56_v7_t0 one_v7 1.0
 x56_v7_t0 teammax_t0 1.0
 x56_v7_t0 teammin_t0 -1.0
 x56_v7_t0 slots_t0 -1.0
 x56_v7_t0 window_x56 1.0
 x57_v7_t0 obj 0.684371193006118
 x57_v7_t0 one_v7 1.0
 x57_v7_t0 teammax_t0 1.0
 x57_v7_t0 teammin_t0 -1.0
 x57_v7_t0 slots_t0 -1.0
 x57_v7_t0 window_x57 1.0
 x58_v7_t0 obj 0.7529012631220221
 x58_v7_t0 one_v7 1.0
 x58_v7_t0 teammax_t0 1.0
 x58_v7_t0 teammin_t0 -1.0
 x58_v7_t0 slots_t0 -1.0
 x58_v7_t0 window_x58 1.0
 x59_v8_t0 obj 0.5620182661534321
 x59_v8_t0 one_v8 1.0
 x59_v8_t0 teammax_t0 1.0
 x59_v8_t0 teammin_t0 -1.0
 x59_v8_t0 slots_t0 -1.0
 x59_v8_t0 window_x59 1.0
 x60_v8_t0 obj 0.7788951982849277
 x60_v8_t0 one_v8 1.0
 x60_v8_t0 teammax_t0 1.0
 x60_v8_t0 teammin_t0 -1.0
 x60_v8_t0 slots_t0 -1.0
 x60_v8_t0 window_x60 1.0
 x61_v8_t0 obj 0.5945156757004714
 x61_v8_t0 one_v8 1.0
 x61_v8_t0 teammax_t0 1.0
 x61_v8_t0 teammin_t0 -1.0
 x61_v8_t0 slots_t0 -1.0
 x61_v8_t0 window_x61 1.0
 x62_v8_t0 obj 0.5744307909922143
 x62_v8_t0 one_v8 1.0
 x62_v8_t0 teammax_t0 1.0
 x62_v8_t0 teammin_t0 -1.0
 x62_v8_t0 slots_t0 -1.0
 x62_v8_t0 window_x62 1.0
 x63_v8_t0 obj 0.5820757680991177
 x63_v8_t0 one_v8 1.0
 x63_v8_t0 teammax_t0 1.0
 x63_v8_t0 teammin_t0 -1.0
 x63_v8_t0 slots_t0 -1.0
 x63_v8_t0 window_x63 1.0
 x64_v8_t0 obj 0.6497044158679397
 x64_v8_t0 one_v8 1.0
 x64_v8_t0 teammax_t0 1.0
 x64_v8_t0 teammin_t0 -1.0
 x64_v8_t0 slots_t0 -1.0
 x64_v8_t0 window_x64 1.0
 x65_v8_t0 obj 0.8364075254906712
 x65_v8_t0 one_v8 1.0
 x65_v8_t0 teammax_t0 1.0
 x65_v8_t0 teammin_t0 -1.0
 x65_v8_t0 slots_t0 -1.0
 x65_v8_t0 window_x65 1.0
 x66_v9_t0 obj 0.9580174389700735
 x66_v9_t0 one_v9 1.0
 x66_v9_t0 teammax_t0 1.0
 x66_v9_t0 teammin_t0 -1.0
 x66_v9_t0 slots_t0 -1.0
 x66_v9_t0 window_x66 1.0
 x67_v9_t0 obj 0.9573142205617011
 x67_v9_t0 one_v9 1.0
 x67_v9_t0 teammax_t0 1.0
 x67_v9_t0 teammin_t0 -1.0
 x67_v9_t0 slots_t0 -1.0
 x67_v9_t0 window_x67 1.0
 x68_v9_t0 obj 0.9842844536235205
 x68_v9_t0 one_v9 1.0
 x68_v9_t0 teammax_t0 1.0
 x68_v9_t0 teammin_t0 -1.0
 x68_v9_t0 slots_t0 -1.0
 x68_v9_t0 window_x68 1.0
 x69_v9_t0 obj 0.9621209523022978
 x69_v9_t0 one_v9 1.0
 x69_v9_t0 teammax_t0 1.0
 x69_v9_t0 teammin_t0 -1.0
 x69_v9_t0 slots_t0 -1.0
 x69_v9_t0 window_x69 1.0
 x70_v9_t0 obj 0.9880182146676486
 x70_v9_t0 one_v9 1.0
 x70_v9_t0 teammax_t0 1.0
 x70_v9_t0 teammin_t0 -1.0
 x70_v9_t0 slots_t0 -1.0
 x70_v9_t0 window_x70 1.0
 x71_v0_t1 obj 0.3220614331373973
 x71_v0_t1 one_v0 1.0
 x71_v0_t1 teammax_t1 1.0
 x71_v0_t1 teammin_t1 -1.0
 x71_v0_t1 slots_t1 -1.0
 x71_v0_t1 window_x71 1.0
 x72_v0_t1 obj 0.35421973157040787
 x72_v0_t1 one_v0 1.0
 x72_v0_t1 teammax_t1 1.0
 x72_v0_t1 teammin_t1 -1.0
 x72_v0_t1 slots_t1 -1.0
 x72_v0_t1 window_x72 1.0
 x73_v0_t1 obj 0.3144899969131596
 x73_v0_t1 one_v0 1.0
 x73_v0_t1 teammax_t1 1.0
 x73_v0_t1 teammin_t1 -1.0
 x73_v0_t1 slots_t1 -1.0
 x73_v0_t1 window_x73 1.0
 x74_v0_t1 obj 0.3534145008134508
 x74_v0_t1 one_v0 1.0
 x74_v0_t1 teammax_t1 1.0
 x74_v0_t1 teammin_t1 -1.0
 x74_v0_t1 slots_t1 -1.0
 x74_v0_t1 window_x74 1.0
 x75_v0_t1 obj 0.39581860569300514
 x75_v0_t1 one_v0 1.0
 x75_v0_t1 teammax_t1 1.0
 x75_v0_t1 teammin_t1 -1.0
 x75_v0_t1 slots_t1 -1.0
 x75_v0_t1 window_x75 1.0
 x76_v1_t1 obj 0.20662953457971867
 x76_v1_t1 one_v1 1.0
 x76_v1_t1 teammax_t1 1.0
 x76_v1_t1 teammin_t1 -1.0
 x76_v1_t1 slots_t1 -1.0
 x76_v1_t1 window_x76 1.0
 x77_v1_t1 obj 0.20662953457971867
 x77_v1_t1 one_v1 1.0
 x77_v1_t1 teammax_t1 1.0
 x77_v1_t1 teammin_t1 -1.0
 x77_v1_t1 slots_t1 -1.0
 x77_v1_t1 window_x77 1.0
 x78_v1_t1 obj 0.20662953457971867
 x78_v1_t1 one_v1 1.0
 x78_v1_t1 teammax_t1 1.0
 x78_v1_t1 teammin_t1 -1.0
 x78_v1_t1 slots_t1 -1.0
 x78_v1_t1 window_x78 1.0
 x79_v1_t1 obj 0.20662953457971867
 x79_v1_t1 one_v1 1.0
 x79_v1_t1 teammax_t1 1.0
 x79_v1_t1 teammin_t1 -1.0
 x79_v1_t1 slots_t1 -1.0
 x79_v1_t1 window_x79 1.0
 x80_v1_t1 obj 0.22796664772994601
 x80_v1_t1 one_v1 1.0
 x80_v1_t1 teammax_t1 1.0
 x80_v1_t1 teammin_t1 -1.0
 x80_v1_t1 slots_t1 -1.0
 x80_v1_t1 window_x80 1.0
 x81_v1_t1 obj 0.20662953457971867
 x81_v1_t1 one_v1 1.0
 x81_v1_t1 teammax_t1 1.0
 x81_v1_t1 teammin_t1 -1.0
 x81_v1_t1 slots_t1 -1.0
 x81_v1_t1 window_x81 1.0
 x82_v2_t1 obj 0.44290540158932007
 x82_v2_t1 one_v2 1.0
 x82_v2_t1 teammax_t1 1.0
 x82_v2_t1 teammin_t1 -1.0
 x82_v2_t1 slots_t1 -1.0
 x82_v2_t1 window_x82 1.0
 x83_v2_t1 obj 0.49412884501452153
 x83_v2_t1 one_v2 1.0
 x83_v2_t1 teammax_t1 1.0
 x83_v2_t1 teammin_t1 -1.0
 x83_v2_t1 slots_t1 -1.0
 x83_v2_t1 window_x83 1.0
 x84_v2_t1 obj 0.5600943646802827
 x84_v2_t1 one_v2 1.0
 x84_v2_t1 teammax_t1 1.0
 x84_v2_t1 teammin_t1 -1.0
 x84_v2_t1 slots_t1 -1.0
 x84_v2_t1 window_x84 1.0
 x85_v2_t1 obj 0.6006314152694683
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x86_v2_t1 obj 0.5389429402832461
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x87_v2_t1 obj 0.5230621419812699
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x88_v2_t1 obj 0.45374341636335275
 x88_v2_t1 one_v2 1.0
 x88_v2_t1 teammax_t1 1.0
 x88_v2_t1 teammin_t1 -1.0
 x88_v2_t1 slots_t1 -1.0
 x88_v2_t1 window_x88 1.0
 x89_v2_t1 obj 0.4419788559564633
 x89_v2_t1 one_v2 1.0
 x89_v2_t1 teammax_t1 1.0
 x89_v2_t1 teammin_t1 -1.0
 x89_v2_t1 slots_t1 -1.0
 x89_v2_t1 window_x89 1.0
 x90_v2_t1 obj 0.46229807147857255
 x90_v2_t1 one_v2 1.0
 x90_v2_t1 teammax_t1 1.0
 x90_v2_t1 teammin_t1 -1.0
 x90_v2_t1 slots_t1 -1.0
 x90_v2_t1 window_x90 1.0
 x91_v3_t1 obj 0.20480439810005993
 x91_v3_t1 one_v3 1.0
 x91_v3_t1 teammax_t1 1.0
 x91_v3_t1 teammin_t1 -1.0
 x91_v3_t1 slots_t1 -1.0
 x91_v3_t1 window_x91 1.0
 x92_v3_t1 obj 0.4030469056537654
 x92_v3_t1 one_v3 1.0
 x92_v3_t1 teammax_t1 1.0
 x92_v3_t1 teammin_t1 -1.0
 x92_v3_t1 slots_t1 -1.0
 x92_v3_t1 window_x92 1.0
 x93_v3_t1 obj 0.2668043633431681
 x93_v3_t1 one_v3 1.0
 x93_v3_t1 teammax_t1 1.0
 x93_v3_t1 teammin_t1 -1.0
 x93_v3_t1 slots_t1 -1.0
 x93_v3_t1 window_x93 1.0
 x94_v3_t1 obj 0.23165045057297173
 x94_v3_t1 one_v3 1.0
 x94_v3_t1 teammax_t1 1.0
 x94_v3_t1 teammin_t1 -1.0
 x94_v3_t1 slots_t1 -1.0
 x94_v3_t1 window_x94 1.0
 x95_v3_t1 obj 0.2050666356308937
 x95_v3_t1 one_v3 1.0
 x95_v3_t1 teammax_t1 1.0
 x95_v3_t1 teammin_t1 -1.0
 x95_v3_t1 slots_t1 -1.0
 x95_v3_t1 window_x95 1.0
 x96_v3_t1 obj 0.2317846702737685
 x96_v3_t1 one_v3 1.0
 x96_v3_t1 teammax_t1 1.0
 x96_v3_t1 teammin_t1 -1.0
 x96_v3_t1 slots_t1 -1.0
 x96_v3_t1 window_x96 1.0
 x97_v3_t1 obj 0.2647368350140983
 x97_v3_t1 one_v3 1.0
 x97_v3_t1 teammax_t1 1.0
 x97_v3_t1 teammin_t1 -1.0
 x97_v3_t1 slots_t1 -1.0
 x97_v3_t1 window_x97 1.0
 x98_v4_t1 obj 0.6413507254081475
 x98_v4_t1 one_v4 1.0
 x98_v4_t1 teammax_t1 1.0
 x98_v4_t1 teammin_t1 -1.0
 x98_v4_t1 slots_t1 -1.0
 x98_v4_t1 window_x98 1.0
 x99_v4_t1 obj 0.647622038529751
 x99_v4_t1 one_v4 1.0
 x99_v4_t1 teammax_t1 1.0
 x99_v4_t1 teammin_t1 -1.0
 x99_v4_t1 slots_t1 -1.0
 x99_v4_t1 window_x99 1.0
 x100_v4_t1 obj 0.6829520348312152
 x100_v4_t1 one_v4 1.0
 x100_v4_t1 teammax_t1 1.0
 x100_v4_t1 teammin_t1 -1.0
 x100_v4_t1 slots_t1 -1.0
 x100_v4_t1 window_x100 1.0
 x101_v4_t1 obj 0.7584019351723923
 x101_v4_t1 one_v4 1.0
 x101_v4_t1 teammax_t1 1.0
 x101_v4_t1 teammin_t1 -1.0
 x101_v4_t1 slots_t1 -1.0
 x101_v4_t1 window_x101 1.0
 x102_v4_t1 obj 0.827066803714043
 x102_v4_t1 one_v4 1.0
 x102_v4_t1 teammax_t1 1.0
 x102_v4_t1 teammin_t1 -1.0
 x102_v4_t1 slots_t1 -1.0
 x102_v4_t1 window_x102 1.0
 x103_v4_t1 obj 0.72917618308293
 x103_v4_t1 one_v4 1.0
 x103_v4_t1 teammax_t1 1.0
 x103_v4_t1 teammin_t1 -1.0
 x103_v4_t1 slots_t1 -1.0
 x103_v4_t1 window_x103 1.0
 x104_v4_t1 obj 0.6880029592048336
 x104_v4_t1 one_v4 1.0
 x104_v4_t1 teammax_t1 1.0
 x104_v4_t1 teammin_t1 -1.0
 x104_v4_t1 slots_t1 -1.0
 x104_v4_t1 window_x104 1.0
 x105_v4_t1 obj 0.6630028820548208
 x105_v4_t1 one_v4 1.0
 x105_v4_t1 teammax_t1 1.0
 x105_v4_t1 teammin_t1 -1.0
 x105_v4_t1 slots_t1 -1.0
 x105_v4_t1 window_x105 1.0
 x106_v4_t1 obj 0.6522636549259723
 x106_v4_t1 one_v4 1.0
 x106_v4_t1 teammax_t1 1.0
 x106_v4_t1 teammin_t1 -1.0
 x106_v4_t1 slots_t1 -1.0
 x106_v4_t1 window_x106 1.0
 x107_v5_t1 obj 0.24637284292080885
 x107_v5_t1 one_v5 1.0
 x107_v5_t1 teammax_t1 1.0
 x107_v5_t1 teammin_t1 -1.0
 x107_v5_t1 slots_t1 -1.0
 x107_v5_t1 window_x107 1.0
 x108_v5_t1 obj 0.24637284292080885
 x108_v5_t1 one_v5 1.0
 x108_v5_t1 teammax_t1 1.0
 x108_v5_t1 teammin_t1 -1.0
 x108_v5_t1 slots_t1 -1.0
 x108_v5_t1 window_x108 1.0
 x109_v5_t1 obj 0.24637284292080885
 x109_v5_t1 one_v5 1.0
 x109_v5_t1 teammax_t1 1.0
 x109_v5_t1 teammin_t1 -1.0
 x109_v5_t1 slots_t1 -1.0
 x109_v5_t1 window_x109 1.0
 x110_v5_t1 obj 0.24637284292080885
 x110_v5_t1 one_v5 1.0
 x110_v5_t1 teammax_t1 1.0
 x110_v5_t1 teammin_t1 -1.0
 x110_v5_t1 slots_t1 -1.0
 x110_v5_t1 window_x110 1.0
 x111_v5_t1 obj 0.24637284292080885
 x111_v5_t1 one_v5 1.0
 x111_v5_t1 teammax_t1 1.0
 x111_v5_t1 teammin_t1 -1.0
 x111_v5_t1 slots_t1 -1.0
 x111_v5_t1 window_x111 1.0
 x112_v5_t1 obj 0.24637284292080885
 x112_v5_t1 one_v5 1.0
 x112_v5_t1 teammax_t1 1.0
 x112_v5_t1 teammin_t1 -1.0
 x112_v5_t1 slots_t1 -1.0
 x112_v5_t1 window_x112 1.0
 x113_v5_t1 obj 0.24637284292080885
 x113_v5_t1 one_v5 1.0
 x113_v5_t1 teammax_t1 1.0
 x113_v5_t1 teammin_t1 -1.0
 x113_v5_t1 slots_t1 -1.0
 x113_v5_t1 window_x113 1.0
 x114_v5_t1 obj 0.24637284292080885
 x114_v5_t1 one_v5 1.0
 x114_v5_t1 teammax_t1 1.0
 x114_v5_t1 teammin_t1 -1.0
 x114_v5_t1 slots_t1 -1.0
 x114_v5_t1 window_x114 1.0
 x115_v6_t1 obj 0.1730855349794271
 x115_v6_t1 one_v6 1.0
 x115_v6_t1 teammax_t1 1.0
 x115_v6_t1 teammin_t1 -1.0
 x115_v6_t1 slots_t1 -1.0
 x115_v6_t1 window_x115 1.0
 x116_v6_t1 obj 0.40926744949334354
 x116_v6_t1 one_v6 1.0
 x116_v6_t1 teammax_t1 1.0
 x116_v6_t1 teammin_t1 -1.0
 x116_v6_t1 slots_t1 -1.0
 x116_v6_t1 window_x116 1.0
 x117_v6_t1 obj 0.2560916180266997
 x117_v6_t1 one_v6 1.0
 x117_v6_t1 teammax_t1 1.0
 x117_v6_t1 teammin_t1 -1.0
 x117_v6_t1 slots_t1 -1.0
 x117_v6_t1 window_x117 1.0
 x118_v6_t1 obj 0.20436061024020508
 x118_v6_t1 one_v6 1.0
 x118_v6_t1 teammax_t1 1.0
 x118_v6_t1 teammin_t1 -1.0
 x118_v6_t1 slots_t1 -1.0
 x118_v6_t1 window_x118 1.0
 x119_v6_t1 obj 0.18406762555033573
 x119_v6_t1 one_v6 1.0
 x119_v6_t1 teammax_t1 1.0
 x119_v6_t1 teammin_t1 -1.0
 x119_v6_t1 slots_t1 -1.0
 x119_v6_t1 window_x119 1.0
 x120_v6_t1 obj 0.18319543175811567
 x120_v6_t1 one_v6 1.0
 x120_v6_t1 teammax_t1 1.0
 x120_v6_t1 teammin_t1 -1.0
 x120_v6_t1 slots_t1 -1.0
 x120_v6_t1 window_x120 1.0
 x121_v6_t1 obj 0.2064053876409625
 x121_v6_t1 one_v6 1.0
 x121_v6_t1 teammax_t1 1.0
 x121_v6_t1 teammin_t1 -1.0
 x121_v6_t1 slots_t1 -1.0
 x121_v6_t1 window_x121 1.0
 x122_v6_t1 obj 0.2544698469129621
 x122_v6_t1 one_v6 1.0
 x122_v6_t1 teammax_t1 1.0
 x122_v6_t1 teammin_t1 -1.0
 x122_v6_t1 slots_t1 -1.0
 x122_v6_t1 window_x122 1.0
 x123_v7_t1 obj 0.30230416261619086
 x123_v7_t1 one_v7 1.0
 x123_v7_t1 teammax_t1 1.0
 x123_v7_t1 teammin_t1 -1.0
 x123_v7_t1 slots_t1 -1.0
 x123_v7_t1 window_x123 1.0
 x124_v7_t1 obj 0.36790666751533707
 x124_v7_t1 one_v7 1.0
 x124_v7_t1 teammax_t1 1.0
 x124_v7_t1 teammin_t1 -1.0
 x124_v7_t1 slots_t1 -1.0
 x124_v7_t1 window_x124 1.0
 x125_v7_t1 obj 0.33479792707301365
 x125_v7_t1 one_v7 1.0
 x125_v7_t1 teammax_t1 1.0
 x125_v7_t1 teammin_t1 -1.0
 x125_v7_t1 slots_t1 -1.0
 x125_v7_t1 window_x125 1.0
 x126_v7_t1 obj 0.3176517753140742
 x126_v7_t1 one_v7 1.0
 x126_v7_t1 teammax_t1 1.0
 x126_v7_t1 teammin_t1 -1.0
 x126_v7_t1 slots_t1 -1.0
 x126_v7_t1 window_x126 1.0
 x127_v7_t1 obj 0.3085243105793067
 x127_v7_t1 one_v7 1.0
 x127_v7_t1 teammax_t1 1.0
 x127_v7_t1 teammin_t1 -1.0
 x127_v7_t1 slots_t1 -1.0
 x127_v7_t1 window_x127 1.0
 x128_v7_t1 obj 0.32789798895186517
 x128_v7_t1 one_v7 1.0
 x128_v7_t1 teammax_t1 1.0
 x128_v7_t1 teammin_t1 -1.0
 x128_v7_t1 slots_t1 -1.0
 x128_v7_t1 window_x128 1.0
 x129_v8_t1 obj 0.18391499042423112
 x129_v8_t1 one_v8 1.0
 x129_v8_t1 teammax_t1 1.0
 x129_v8_t1 teammin_t1 -1.0
 x129_v8_t1 slots_t1 -1.0
 x129_v8_t1 window_x129 1.0
 x130_v8_t1 obj 0.3273083287571997
 x130_v8_t1 one_v8 1.0
 x130_v8_t1 teammax_t1 1.0
 x130_v8_t1 teammin_t1 -1.0
 x130_v8_t1 slots_t1 -1.0
 x130_v8_t1 window_x130 1.0
 x131_v8_t1 obj 0.25843346494901853
 x131_v8_t1 one_v8 1.0
 x131_v8_t1 teammax_t1 1.0
 x131_v8_t1 teammin_t1 -1.0
 x131_v8_t1 slots_t1 -1.0
 x131_v8_t1 window_x131 1.0
 x132_v8_t1 obj 0.20873601000864792
 x132_v8_t1 one_v8 1.0
 x132_v8_t1 teammax_t1 1.0
 x132_v8_t1 teammin_t1 -1.0
 x132_v8_t1 slots_t1 -1.0
 x132_v8_t1 window_x132 1.0
 x133_v8_t1 obj 0.1834569834235439
 x133_v8_t1 one_v8 1.0
 x133_v8_t1 teammax_t1 1.0
 x133_v8_t1 teammin_t1 -1.0
 x133_v8_t1 slots_t1 -1.0
 x133_v8_t1 window_x133 1.0
 x134_v8_t1 obj 0.19952990308533514
 x134_v8_t1 one_v8 1.0
 x134_v8_t1 teammax_t1 1.0
 x134_v8_t1 teammin_t1 -1.0
 x134_v8_t1 slots_t1 -1.0
 x134_v8_t1 window_x134 1.0
 x135_v8_t1 obj 0.24634264005138126
 x135_v8_t1 one_v8 1.0
 x135_v8_t1 teammax_t1 1.0
 x135_v8_t1 teammin_t1 -1.0
 x135_v8_t1 slots_t1 -1.0
 x135_v8_t1 window_x135 1.0
 x136_v9_t1 obj 0.5552850508881234
 x136_v9_t1 one_v9 1.0
 x136_v9_t1 teammax_t1 1.0
 x136_v9_t1 teammin_t1 -1.0
 x136_v9_t1 slots_t1 -1.0
 x136_v9_t1 window_x136 1.0
 x137_v9_t1 obj 0.5295932730670356
 x137_v9_t1 one_v9 1.0
 x137_v9_t1 teammax_t1 1.0
 x137_v9_t1 teammin_t1 -1.0
 x137_v9_t1 slots_t1 -1.0
 x137_v9_t1 window_x137 1.0
 x138_v9_t1 obj 0.5514077618710643
 x138_v9_t1 one_v9 1.0
 x138_v9_t1 teammax_t1 1.0
 x138_v9_t1 teammin_t1 -1.0
 x138_v9_t1 slots_t1 -1.0
 x138_v9_t1 window_x138 1.0
 x139_v9_t1 obj 0.6043577395330878
 x139_v9_t1 one_v9 1.0
 x139_v9_t1 teammax_t1 1.0
 x139_v9_t1 teammin_t1 -1.0
 x139_v9_t1 slots_t1 -1.0
 x139_v9_t1 window_x139 1.0
 x140_v9_t1 obj 0.6742255110982135
 x140_v9_t1 one_v9 1.0
 x140_v9_t1 teammax_t1 1.0
 x140_v9_t1 teammin_t1 -1.0
 x140_v9_t1 slots_t1 -1.0
 x140_v9_t1 window_x140 1.0
 x141_v0_t2 obj 0.8620004786445785
 x141_v0_t2 one_v0 1.0
 x141_v0_t2 teammax_t2 1.0
 x141_v0_t2 teammin_t2 -1.0
 x141_v0_t2 slots_t2 -1.0
 x141_v0_t2 window_x141 1.0
 x142_v0_t2 obj 0.8964995269593659
 x142_v0_t2 one_v0 1.0
 x142_v0_t2 teammax_t2 1.0
 x142_v0_t2 teammin_t2 -1.0
 x142_v0_t2 slots_t2 -1.0
 x142_v0_t2 window_x142 1.0
 x143_v0_t2 obj 0.8935081531448582
 x143_v0_t2 one_v0 1.0
 x143_v0_t2 teammax_t2 1.0
 x143_v0_t2 teammin_t2 -1.0
 x143_v0_t2 slots_t2 -1.0
 x143_v0_t2 window_x143 1.0
 x144_v0_t2 obj 0.854181872391306
 x144_v0_t2 one_v0 1.0
 x144_v0_t2 teammax_t2 1.0
 x144_v0_t2 teammin_t2 -1.0
 x144_v0_t2 slots_t2 -1.0
 x144_v0_t2 window_x144 1.0
 x145_v0_t2 obj 0.8887940057295455
 x145_v0_t2 one_v0 1.0
 x145_v0_t2 teammax_t2 1.0
 x145_v0_t2 teammin_t2 -1.0
 x145_v0_t2 slots_t2 -1.0
 x145_v0_t2 window_x145 1.0
 x146_v0_t2 obj 1.309292487769658
 x146_v0_t2 one_v0 1.0
 x146_v0_t2 teammax_t2 1.0
 x146_v0_t2 teammin_t2 -1.0
 x146_v0_t2 slots_t2 -1.0
 x146_v0_t2 window_x146 1.0
 x147_v0_t2 obj 0.8202433047858584
 x147_v0_t2 one_v0 1.0
 x147_v0_t2 teammax_t2 1.0
 x147_v0_t2 teammin_t2 -1.0
 x147_v0_t2 slots_t2 -1.0
 x147_v0_t2 window_x147 1.0
 x148_v0_t2 obj 0.9342813985857196
 x148_v0_t2 one_v0 1.0
 x148_v0_t2 teammax_t2 1.0
 x148_v0_t2 teammin_t2 -1.0
 x148_v0_t2 slots_t2 -1.0
 x148_v0_t2 window_x148 1.0
 x149_v1_t2 obj 0.4341741469151217
 x149_v1_t2 one_v1 1.0
 x149_v1_t2 teammax_t2 1.0
 x149_v1_t2 teammin_t2 -1.0
 x149_v1_t2 slots_t2 -1.0
 x149_v1_t2 window_x149 1.0
 x150_v1_t2 obj 0.4341741469151217
 x150_v1_t2 one_v1 1.0
 x150_v1_t2 teammax_t2 1.0
 x150_v1_t2 teammin_t2 -1.0
 x150_v1_t2 slots_t2 -1.0
 x150_v1_t2 window_x150 1.0
 x151_v1_t2 obj 0.4341741469151217
 x151_v1_t2 one_v1 1.0
 x151_v1_t2 teammax_t2 1.0
 x151_v1_t2 teammin_t2 -1.0
 x151_v1_t2 slots_t2 -1.0
 x151_v1_t2 window_x151 1.0
 x152_v1_t2 obj 0.4341741469151217
 x152_v1_t2 one_v1 1.0
 x152_v1_t2 teammax_t2 1.0
 x152_v1_t2 teammin_t2 -1.0
 x152_v1_t2 slots_t2 -1.0
 x152_v1_t2 window_x152 1.0
 x153_v1_t2 obj 0.4341741469151217
 x153_v1_t2 one_v1 1.0
 x153_v1_t2 teammax_t2 1.0
 x153_v1_t2 teammin_t2 -1.0
 x153_v1_t2 slots_t2 -1.0
 x153_v1_t2 window_x153 1.0
 x154_v2_t2 obj 0.8611887299487293
 x154_v2_t2 one_v2 1.0
 x154_v2_t2 teammax_t2 1.0
 x154_v2_t2 teammin_t2 -1.0
 x154_v2_t2 slots_t2 -1.0
 x154_v2_t2 window_x154 1.0
 x155_v2_t2 obj 0.8350338632974519
 x155_v2_t2 one_v2 1.0
 x155_v2_t2 teammax_t2 1.0
 x155_v2_t2 teammin_t2 -1.0
 x155_v2_t2 slots_t2 -1.0
 x155_v2_t2 window_x155 1.0
 x156_v2_t2 obj 0.9198304356800603
 x156_v2_t2 one_v2 1.0
 x156_v2_t2 teammax_t2 1.0
 x156_v2_t2 teammin_t2 -1.0
 x156_v2_t2 slots_t2 -1.0
 x156_v2_t2 window_x156 1.0
 x157_v2_t2 obj 0.9971096700016531
 x157_v2_t2 one_v2 1.0
 x157_v2_t2 teammax_t2 1.0
 x157_v2_t2 teammin_t2 -1.0
 x157_v2_t2 slots_t2 -1.0
 x157_v2_t2 window_x157 1.0
 x158_v2_t2 obj 1.088515868974936
 x158_v2_t2 one_v2 1.0
 x158_v2_t2 teammax_t2 1.0
 x158_v2_t2 teammin_t2 -1.0
 x158_v2_t2 slots_t2 -1.0
 x158_v2_t2 window_x158 1.0
 x159_v2_t2 obj 0.9370089509593466
 x159_v2_t2 one_v2 1.0
 x159_v2_t2 teammax_t2 1.0
 x159_v2_t2 teammin_t2 -1.0
 x159_v2_t2 slots_t2 -1.0
 x159_v2_t2 window_x159 1.0
 x160_v2_t2 obj 0.8953206229731876
 x160_v2_t2 one_v2 1.0
 x160_v2_t2 teammax_t2 1.0
 x160_v2_t2 teammin_t2 -1.0
 x160_v2_t2 slots_t2 -1.0
 x160_v2_t2 window_x160 1.0
 x161_v2_t2 obj 0.8753196864289636
 x161_v2_t2 one_v2 1.0
 x161_v2_t2 teammax_t2 1.0
 x161_v2_t2 teammin_t2 -1.0
 x161_v2_t2 slots_t2 -1.0
 x161_v2_t2 window_x161 1.0
 x162_v2_t2 obj 0.8690766153013355
 x162_v2_t2 one_v2 1.0
 x162_v2_t2 teammax_t2 1.0
 x162_v2_t2 teammin_t2 -1.0
 x162_v2_t2 slots_t2 -1.0
 x162_v2_t2 window_x162 1.0
 x163_v2_t2 obj 0.8572255723549225
 x163_v2_t2 one_v2 1.0
 x163_v2_t2 teammax_t2 1.0
 x163_v2_t2 teammin_t2 -1.0
 x163_v2_t2 slots_t2 -1.0
 x163_v2_t2 window_x163 1.0
 x164_v2_t2 obj 0.8838074751007106
 x164_v2_t2 one_v2 1.0
 x164_v2_t2 teammax_t2 1.0
 x164_v2_t2 teammin_t2 -1.0
 x164_v2_t2 slots_t2 -1.0
 x164_v2_t2 window_x164 1.0
 x165_v3_t2 obj 0.6878568172380046
 x165_v3_t2 one_v3 1.0
 x165_v3_t2 teammax_t2 1.0
 x165_v3_t2 teammin_t2 -1.0
 x165_v3_t2 slots_t2 -1.0
 x165_v3_t2 window_x165 1.0
 x166_v3_t2 obj 0.6758716300633002
 x166_v3_t2 one_v3 1.0
 x166_v3_t2 teammax_t2 1.0
 x166_v3_t2 teammin_t2 -1.0
 x166_v3_t2 slots_t2 -1.0
 x166_v3_t2 window_x166 1.0
 x167_v3_t2 obj 0.7889156430138262
 x167_v3_t2 one_v3 1.0
 x167_v3_t2 teammax_t2 1.0
 x167_v3_t2 teammin_t2 -1.0
 x167_v3_t2 slots_t2 -1.0
 x167_v3_t2 window_x167 1.0
 x168_v3_t2 obj 0.7233668138865424
 x168_v3_t2 one_v3 1.0
 x168_v3_t2 teammax_t2 1.0
 x168_v3_t2 teammin_t2 -1.0
 x168_v3_t2 slots_t2 -1.0
 x168_v3_t2 window_x168 1.0
 x169_v3_t2 obj 0.7009095540800854
 x169_v3_t2 one_v3 1.0
 x169_v3_t2 teammax_t2 1.0
 x169_v3_t2 teammin_t2 -1.0
 x169_v3_t2 slots_t2 -1.0
 x169_v3_t2 window_x169 1.0
 x170_v3_t2 obj 0.6951606752442331
 x170_v3_t2 one_v3 1.0
 x170_v3_t2 teammax_t2 1.0
 x170_v3_t2 teammin_t2 -1.0
 x170_v3_t2 slots_t2 -1.0
 x170_v3_t2 window_x170 1.0
 x171_v3_t2 obj 0.7090530970658637
 x171_v3_t2 one_v3 1.0
 x171_v3_t2 teammax_t2 1.0
 x171_v3_t2 teammin_t2 -1.0
 x171_v3_t2 slots_t2 -1.0
 x171_v3_t2 window_x171 1.0
 x172_v3_t2 obj 0.7405280146892003
 x172_v3_t2 one_v3 1.0
 x172_v3_t2 teammax_t2 1.0
 x172_v3_t2 teammin_t2 -1.0
 x172_v3_t2 slots_t2 -1.0
 x172_v3_t2 window_x172 1.0
 x173_v4_t2 obj 0.38154886380495545
 x173_v4_t2 one_v4 1.0
 x173_v4_t2 teammax_t2 1.0
 x173_v4_t2 teammin_t2 -1.0
 x173_v4_t2 slots_t2 -1.0
 x173_v4_t2 window_x173 1.0
 x174_v4_t2 obj 0.46775735620227965
 x174_v4_t2 one_v4 1.0
 x174_v4_t2 teammax_t2 1.0
 x174_v4_t2 teammin_t2 -1.0
 x174_v4_t2 slots_t2 -1.0
 x174_v4_t2 window_x174 1.0
 x175_v4_t2 obj 0.6070076968906071
 x175_v4_t2 one_v4 1.0
 x175_v4_t2 teammax_t2 1.0
 x175_v4_t2 teammin_t2 -1.0
 x175_v4_t2 slots_t2 -1.0
 x175_v4_t2 window_x175 1.0
 x176_v4_t2 obj 0.7080781323166875
 x176_v4_t2 one_v4 1.0
 x176_v4_t2 teammax_t2 1.0
 x176_v4_t2 teammin_t2 -1.0
 x176_v4_t2 slots_t2 -1.0
 x176_v4_t2 window_x176 1.0
 x177_v4_t2 obj 0.47839761892068955
 x177_v4_t2 one_v4 1.0
 x177_v4_t2 teammax_t2 1.0
 x177_v4_t2 teammin_t2 -1.0
 x177_v4_t2 slots_t2 -1.0
 x177_v4_t2 window_x177 1.0
 x178_v4_t2 obj 0.4230103839733867
 x178_v4_t2 one_v4 1.0
 x178_v4_t2 teammax_t2 1.0
 x178_v4_t2 teammin_t2 -1.0
 x178_v4_t2 slots_t2 -1.0
 x178_v4_t2 window_x178 1.0
 x179_v4_t2 obj 0.3987723401978739
 x179_v4_t2 one_v4 1.0
 x179_v4_t2 teammax_t2 1.0
 x179_v4_t2 teammin_t2 -1.0
 x179_v4_t2 slots_t2 -1.0
 x179_v4_t2 window_x179 1.0
 x180_v4_t2 obj 0.3961309019074403
 x180_v4_t2 one_v4 1.0
 x180_v4_t2 teammax_t2 1.0
 x180_v4_t2 teammin_t2 -1.0
 x180_v4_t2 slots_t2 -1.0
 x180_v4_t2 window_x180 1.0
 x181_v5_t2 obj 0.7908950946930098
 x181_v5_t2 one_v5 1.0
 x181_v5_t2 teammax_t2 1.0
 x181_v5_t2 teammin_t2 -1.0
 x181_v5_t2 slots_t2 -1.0
 x181_v5_t2 window_x181 1.0
 x182_v5_t2 obj 0.7908950946930098
 x182_v5_t2 one_v5 1.0
 x182_v5_t2 teammax_t2 1.0
 x182_v5_t2 teammin_t2 -1.0
 x182_v5_t2 slots_t2 -1.0
 x182_v5_t2 window_x182 1.0
 x183_v5_t2 obj 0.7908950946930098
 x183_v5_t2 one_v5 1.0
 x183_v5_t2 teammax_t2 1.0
 x183_v5_t2 teammin_t2 -1.0
 x183_v5_t2 slots_t2 -1.0
 x183_v5_t2 window_x183 1.0
 x184_v5_t2 obj 0.7908950946930098
 x184_v5_t2 one_v5 1.0
 x184_v5_t2 teammax_t2 1.0
 x184_v5_t2 teammin_t2 -1.0
 x184_v5_t2 slots_t2 -1.0
 x184_v5_t2 window_x184 1.0
 x185_v5_t2 obj 0.7908950946930098
 x185_v5_t2 one_v5 1.0
 x185_v5_t2 teammax_t2 1.0
 x185_v5_t2 teammin_t2 -1.0
 x185_v5_t2 slots_t2 -1.0
 x185_v5_t2 window_x185 1.0
 x186_v5_t2 obj 0.7908950946930098
 x186_v5_t2 one_v5 1.0
 x186_v5_t2 teammax_t2 1.0
 x186_v5_t2 teammin_t2 -1.0
 x186_v5_t2 slots_t2 -1.0
 x186_v5_t2 window_x186 1.0
 x187_v5_t2 obj 0.7908950946930098
 x187_v5_t2 one_v5 1.0
 x187_v5_t2 teammax_t2 1.0
 x187_v5_t2 teammin_t2 -1.0
 x187_v5_t2 slots_t2 -1.0
 x187_v5_t2 window_x187 1.0
 x188_v6_t2 obj 0.6356722343782845
 x188_v6_t2 one_v6 1.0
 x188_v6_t2 teammax_t2 1.0
 x188_v6_t2 teammin_t2 -1.0
 x188_v6_t2 slots_t2 -1.0
 x188_v6_t2 window_x188 1.0
 x189_v6_t2 obj 0.8845080888704109
 x189_v6_t2 one_v6 1.0
 x189_v6_t2 teammax_t2 1.0
 x189_v6_t2 teammin_t2 -1.0
 x189_v6_t2 slots_t2 -1.0
 x189_v6_t2 window_x189 1.0
 x190_v6_t2 obj 0.7206818150362952
 x190_v6_t2 one_v6 1.0
 x190_v6_t2 teammax_t2 1.0
 x190_v6_t2 teammin_t2 -1.0
 x190_v6_t2 slots_t2 -1.0
 x190_v6_t2 window_x190 1.0
 x191_v6_t2 obj 0.6705737720847218
 x191_v6_t2 one_v6 1.0
 x191_v6_t2 teammax_t2 1.0
 x191_v6_t2 teammin_t2 -1.0
 x191_v6_t2 slots_t2 -1.0
 x191_v6_t2 window_x191 1.0
 x192_v6_t2 obj 0.6459884602802051
 x192_v6_t2 one_v6 1.0
 x192_v6_t2 teammax_t2 1.0
 x192_v6_t2 teammin_t2 -1.0
 x192_v6_t2 slots_t2 -1.0
 x192_v6_t2 window_x192 1.0
 x193_v6_t2 obj 0.6342240709759819
 x193_v6_t2 one_v6 1.0
 x193_v6_t2 teammax_t2 1.0
 x193_v6_t2 teammin_t2 -1.0
 x193_v6_t2 slots_t2 -1.0
 x193_v6_t2 window_x193 1.0
 x194_v6_t2 obj 0.6403292570882316
 x194_v6_t2 one_v6 1.0
 x194_v6_t2 teammax_t2 1.0
 x194_v6_t2 teammin_t2 -1.0
 x194_v6_t2 slots_t2 -1.0
 x194_v6_t2 window_x194 1.0
 x195_v6_t2 obj 0.6610764437949498
 x195_v6_t2 one_v6 1.0
 x195_v6_t2 teammax_t2 1.0
 x195_v6_t2 teammin_t2 -1.0
 x195_v6_t2 slots_t2 -1.0
 x195_v6_t2 window_x195 1.0
 x196_v6_t2 obj 0.7099944281784007
 x196_v6_t2 one_v6 1.0
 x196_v6_t2 teammax_t2 1.0
 x196_v6_t2 teammin_t2 -1.0
 x196_v6_t2 slots_t2 -1.0
 x196_v6_t2 window_x196 1.0
 x197_v7_t2 obj 0.7221603089769587
 x197_v7_t2 one_v7 1.0
 x197_v7_t2 teammax_t2 1.0
 x197_v7_t2 teammin_t2 -1.0
 x197_v7_t2 slots_t2 -1.0
 x197_v7_t2 window_x197 1.0
 x198_v7_t2 obj 0.7213236332460354
 x198_v7_t2 one_v7 1.0
 x198_v7_t2 teammax_t2 1.0
 x198_v7_t2 teammin_t2 -1.0
 x198_v7_t2 slots_t2 -1.0
 x198_v7_t2 window_x198 1.0
 x199_v7_t2 obj 1.0892628109441809
 x199_v7_t2 one_v7 1.0
 x199_v7_t2 teammax_t2 1.0
 x199_v7_t2 teammin_t2 -1.0
 x199_v7_t2 slots_t2 -1.0
 x199_v7_t2 window_x199 1.0
 x200_v7_t2 obj 0.8000579627302508
 x200_v7_t2 one_v7 1.0
 x200_v7_t2 teammax_t2 1.0
 x200_v7_t2 teammin_t2 -1.0
 x200_v7_t2 slots_t2 -1.0
 x200_v7_t2 window_x200 1.0
 x201_v7_t2 obj 0.7539030716099441
 x201_v7_t2 one_v7 1.0
 x201_v7_t2 teammax_t2 1.0
 x201_v7_t2 teammin_t2 -1.0
 x201_v7_t2 slots_t2 -1.0
 x201_v7_t2 window_x201 1.0
 x202_v7_t2 obj 0.733560554930681
 x202_v7_t2 one_v7 1.0
 x202_v7_t2 teammax_t2 1.0
 x202_v7_t2 teammin_t2 -1.0
 x202_v7_t2 slots_t2 -1.0
 x202_v7_t2 window_x202 1.0
 x203_v7_t2 obj 0.7440041999194716
 x203_v7_t2 one_v7 1.0
 x203_v7_t2 teammax_t2 1.0
 x203_v7_t2 teammin_t2 -1.0
 x203_v7_t2 slots_t2 -1.0
 x203_v7_t2 window_x203 1.0
 x204_v7_t2 obj 0.7763700387675634
 x204_v7_t2 one_v7 1.0
 x204_v7_t2 teammax_t2 1.0
 x204_v7_t2 teammin_t2 -1.0
 x204_v7_t2 slots_t2 -1.0
 x204_v7_t2 window_x204 1.0
 x205_v8_t2 obj 0.5378930351853664
 x205_v8_t2 one_v8 1.0
 x205_v8_t2 teammax_t2 1.0
 x205_v8_t2 teammin_t2 -1.0
 x205_v8_t2 slots_t2 -1.0
 x205_v8_t2 window_x205 1.0
 x206_v8_t2 obj 0.7761962747491548
 x206_v8_t2 one_v8 1.0
 x206_v8_t2 teammax_t2 1.0
 x206_v8_t2 teammin_t2 -1.0
 x206_v8_t2 slots_t2 -1.0
 x206_v8_t2 window_x206 1.0
 x207_v8_t2 obj 0.5994100868449754
 x207_v8_t2 one_v8 1.0
 x207_v8_t2 teammax_t2 1.0
 x207_v8_t2 teammin_t2 -1.0
 x207_v8_t2 slots_t2 -1.0
 x207_v8_t2 window_x207 1.0
 x208_v8_t2 obj 0.5637922452350791
 x208_v8_t2 one_v8 1.0
 x208_v8_t2 teammax_t2 1.0
 x208_v8_t2 teammin_t2 -1.0
 x208_v8_t2 slots_t2 -1.0
 x208_v8_t2 window_x208 1.0
 x209_v8_t2 obj 0.544872230667239
 x209_v8_t2 one_v8 1.0
 x209_v8_t2 teammax_t2 1.0
 x209_v8_t2 teammin_t2 -1.0
 x209_v8_t2 slots_t2 -1.0
 x209_v8_t2 window_x209 1.0
 x210_v8_t2 obj 0.5610868956487302
 x210_v8_t2 one_v8 1.0
 x210_v8_t2 teammax_t2 1.0
 x210_v8_t2 teammin_t2 -1.0
 x210_v8_t2 slots_t2 -1.0
 x210_v8_t2 window_x210 1.0
 x211_v8_t2 obj 0.6180037153296545
 x211_v8_t2 one_v8 1.0
 x211_v8_t2 teammax_t2 1.0
 x211_v8_t2 teammin_t2 -1.0
 x211_v8_t2 slots_t2 -1.0
 x211_v8_t2 window_x211 1.0
 x212_v9_t2 obj 0.21370355006834266
 x212_v9_t2 one_v9 1.0
 x212_v9_t2 teammax_t2 1.0
 x212_v9_t2 teammin_t2 -1.0
 x212_v9_t2 slots_t2 -1.0
 x212_v9_t2 window_x212 1.0
 x213_v9_t2 obj 0.2798225922561217
 x213_v9_t2 one_v9 1.0
 x213_v9_t2 teammax_t2 1.0
 x213_v9_t2 teammin_t2 -1.0
 x213_v9_t2 slots_t2 -1.0
 x213_v9_t2 window_x213 1.0
 x214_v9_t2 obj 0.23019671031368907
 x214_v9_t2 one_v9 1.0
 x214_v9_t2 teammax_t2 1.0
 x214_v9_t2 teammin_t2 -1.0
 x214_v9_t2 slots_t2 -1.0
 x214_v9_t2 window_x214 1.0
 x215_v9_t2 obj 0.27450702174196656
 x215_v9_t2 one_v9 1.0
 x215_v9_t2 teammax_t2 1.0
 x215_v9_t2 teammin_t2 -1.0
 x215_v9_t2 slots_t2 -1.0
 x215_v9_t2 window_x215 1.0
 x216_v9_t2 obj 0.566218967810417
 x216_v9_t2 one_v9 1.0
 x216_v9_t2 teammax_t2 1.0
 x216_v9_t2 teammin_t2 -1.0
 x216_v9_t2 slots_t2 -1.0
 x216_v9_t2 window_x216 1.0
 x217_v0_t0 obj 1.1503666747499786
 x217_v0_t0 one_v0 1.0
 x217_v0_t0 teammax_t0 1.0
 x217_v0_t0 teammin_t0 -1.0
 x217_v0_t0 slots_t0 -1.0
 x217_v0_t0 window_x217 1.0
 x218_v0_t0 obj 1.1523694713311978
 x218_v0_t0 one_v0 1.0
 x218_v0_t0 teammax_t0 1.0
 x218_v0_t0 teammin_t0 -1.0
 x218_v0_t0 slots_t0 -1.0
 x218_v0_t0 window_x218 1.0
 x219_v0_t0 obj 1.1525590340202003
 x219_v0_t0 one_v0 1.0
 x219_v0_t0 teammax_t0 1.0
 x219_v0_t0 teammin_t0 -1.0
 x219_v0_t0 slots_t0 -1.0
 x219_v0_t0 window_x219 1.0
 x220_v0_t0 obj 1.151965911371887
 x220_v0_t0 one_v0 1.0
 x220_v0_t0 teammax_t0 1.0
 x220_v0_t0 teammin_t0 -1.0
 x220_v0_t0 slots_t0 -1.0
 x220_v0_t0 window_x220 1.0
 x221_v0_t0 obj 1.1535610857158445
 x221_v0_t0 one_v0 1.0
 x221_v0_t0 teammax_t0 1.0
 x221_v0_t0 teammin_t0 -1.0
 x221_v0_t0 slots_t0 -1.0
 x221_v0_t0 window_x221 1.0
 x222_v1_t0 obj 0.7493105402182304
 x222_v1_t0 one_v1 1.0
 x222_v1_t0 teammax_t0 1.0
 x222_v1_t0 teammin_t0 -1.0
 x222_v1_t0 slots_t0 -1.0
 x222_v1_t0 window_x222 1.0
 x223_v1_t0 obj 0.7493105402182304
 x223_v1_t0 one_v1 1.0
 x223_v1_t0 teammax_t0 1.0
 x223_v1_t0 teammin_t0 -1.0
 x223_v1_t0 slots_t0 -1.0
 x223_v1_t0 window_x223 1.0
 x224_v1_t0 obj 0.7767864551680451
 x224_v1_t0 one_v1 1.0
 x224_v1_t0 teammax_t0 1.0
 x224_v1_t0 teammin_t0 -1.0
 x224_v1_t0 slots_t0 -1.0
 x224_v1_t0 window_x224 1.0
 x225_v1_t0 obj 0.8027992236805374
 x225_v1_t0 one_v1 1.0
 x225_v1_t0 teammax_t0 1.0
 x225_v1_t0 teammin_t0 -1.0
 x225_v1_t0 slots_t0 -1.0
 x225_v1_t0 window_x225 1.0
 x226_v1_t0 obj 0.8035190072579741
 x226_v1_t0 one_v1 1.0
 x226_v1_t0 teammax_t0 1.0
 x226_v1_t0 teammin_t0 -1.0
 x226_v1_t0 slots_t0 -1.0
 x226_v1_t0 window_x226 1.0
 x227_v2_t0 obj 0.5905008583048488
 x227_v2_t0 one_v2 1.0
 x227_v2_t0 teammax_t0 1.0
 x227_v2_t0 teammin_t0 -1.0
 x227_v2_t0 slots_t0 -1.0
 x227_v2_t0 window_x227 1.0
 x228_v2_t0 obj 0.6359247633010545
 x228_v2_t0 one_v2 1.0
 x228_v2_t0 teammax_t0 1.0
 x228_v2_t0 teammin_t0 -1.0
 x228_v2_t0 slots_t0 -1.0
 x228_v2_t0 window_x228 1.0
 x229_v2_t0 obj 0.6359940721580355
 x229_v2_t0 one_v2 1.0
 x229_v2_t0 teammax_t0 1.0
 x229_v2_t0 teammin_t0 -1.0
 x229_v2_t0 slots_t0 -1.0
 x229_v2_t0 window_x229 1.0
 x230_v2_t0 obj 0.6304737852835886
 x230_v2_t0 one_v2 1.0
 x230_v2_t0 teammax_t0 1.0
 x230_v2_t0 teammin_t0 -1.0
 x230_v2_t0 slots_t0 -1.0
 x230_v2_t0 window_x230 1.0
 x231_v2_t0 obj 0.6467243541570263
 x231_v2_t0 one_v2 1.0
 x231_v2_t0 teammax_t0 1.0
 x231_v2_t0 teammin_t0 -1.0
 x231_v2_t0 slots_t0 -1.0
 x231_v2_t0 window_x231 1.0
 x232_v3_t0 obj 0.802126898914946
 x232_v3_t0 one_v3 1.0
 x232_v3_t0 teammax_t0 1.0
 x232_v3_t0 teammin_t0 -1.0
 x232_v3_t0 slots_t0 -1.0
 x232_v3_t0 window_x232 1.0
 x233_v3_t0 obj 0.8208614972733402
 x233_v3_t0 one_v3 1.0
 x233_v3_t0 teammax_t0 1.0
 x233_v3_t0 teammin_t0 -1.0
 x233_v3_t0 slots_t0 -1.0
 x233_v3_t0 window_x233 1.0
 x234_v3_t0 obj 0.8196306806097041
 x234_v3_t0 one_v3 1.0
 x234_v3_t0 teammax_t0 1.0
 x234_v3_t0 teammin_t0 -1.0
 x234_v3_t0 slots_t0 -1.0
 x234_v3_t0 window_x234 1.0
 x235_v3_t0 obj 0.8453962148393835
 x235_v3_t0 one_v3 1.0
 x235_v3_t0 teammax_t0 1.0
 x235_v3_t0 teammin_t0 -1.0
 x235_v3_t0 slots_t0 -1.0
 x235_v3_t0 window_x235 1.0
 x236_v3_t0 obj 0.8553753572594129
 x236_v3_t0 one_v3 1.0
 x236_v3_t0 teammax_t0 1.0
 x236_v3_t0 teammin_t0 -1.0
 x236_v3_t0 slots_t0 -1.0
 x236_v3_t0 window_x236 1.0
 x237_v4_t0 obj 0.5443970408690383
 x237_v4_t0 one_v4 1.0
 x237_v4_t0 teammax_t0 1.0
 x237_v4_t0 teammin_t0 -1.0
 x237_v4_t0 slots_t0 -1.0
 x237_v4_t0 window_x237 1.0
 x238_v4_t0 obj 0.5988540520543343
 x238_v4_t0 one_v4 1.0
 x238_v4_t0 teammax_t0 1.0
 x238_v4_t0 teammin_t0 -1.0
 x238_v4_t0 slots_t0 -1.0
 x238_v4_t0 window_x238 1.0
 x239_v4_t0 obj 0.5355211289290174
 x239_v4_t0 one_v4 1.0
 x239_v4_t0 teammax_t0 1.0
 x239_v4_t0 teammin_t0 -1.0
 x239_v4_t0 slots_t0 -1.0
 x239_v4_t0 window_x239 1.0
 x240_v4_t0 obj 0.5988540520543344
 x240_v4_t0 one_v4 1.0
 x240_v4_t0 teammax_t0 1.0
 x240_v4_t0 teammin_t0 -1.0
 x240_v4_t0 slots_t0 -1.0
 x240_v4_t0 window_x240 1.0
 x241_v4_t0 obj 0.6044478643699267
 x241_v4_t0 one_v4 1.0
 x241_v4_t0 teammax_t0 1.0
 x241_v4_t0 teammin_t0 -1.0
 x241_v4_t0 slots_t0 -1.0
 x241_v4_t0 window_x241 1.0
 x242_v5_t0 obj 0.7083608273453412
 x242_v5_t0 one_v5 1.0
 x242_v5_t0 teammax_t0 1.0
 x242_v5_t0 teammin_t0 -1.0
 x242_v5_t0 slots_t0 -1.0
 x242_v5_t0 window_x242 1.0
 x243_v5_t0 obj 0.7083608273453412
 x243_v5_t0 one_v5 1.0
 x243_v5_t0 teammax_t0 1.0
 x243_v5_t0 teammin_t0 -1.0
 x243_v5_t0 slots_t0 -1.0
 x243_v5_t0 window_x243 1.0
 x244_v5_t0 obj 0.7536730830576864
 x244_v5_t0 one_v5 1.0
 x244_v5_t0 teammax_t0 1.0
 x244_v5_t0 teammin_t0 -1.0
 x244_v5_t0 slots_t0 -1.0
 x244_v5_t0 window_x244 1.0
 x245_v5_t0 obj 0.7658952369755024
 x245_v5_t0 one_v5 1.0
 x245_v5_t0 teammax_t0 1.0
 x245_v5_t0 teammin_t0 -1.0
 x245_v5_t0 slots_t0 -1.0
 x245_v5_t0 window_x245 1.0
 x246_v5_t0 obj 0.7558688762933853
 x246_v5_t0 one_v5 1.0
 x246_v5_t0 teammax_t0 1.0
 x246_v5_t0 teammin_t0 -1.0
 x246_v5_t0 slots_t0 -1.0
 x246_v5_t0 window_x246 1.0
 x247_v6_t0 obj 0.7142884883097504
 x247_v6_t0 one_v6 1.0
 x247_v6_t0 teammax_t0 1.0
 x247_v6_t0 teammin_t0 -1.0
 x247_v6_t0 slots_t0 -1.0
 x247_v6_t0 window_x247 1.0
 x248_v6_t0 obj 0.7541482826237585
 x248_v6_t0 one_v6 1.0
 x248_v6_t0 teammax_t0 1.0
 x248_v6_t0 teammin_t0 -1.0
 x248_v6_t0 slots_t0 -1.0
 x248_v6_t0 window_x248 1.0
 x249_v6_t0 obj 0.7579270603178847
 x249_v6_t0 one_v6 1.0
 x249_v6_t0 teammax_t0 1.0
 x249_v6_t0 teammin_t0 -1.0
 x249_v6_t0 slots_t0 -1.0
 x249_v6_t0 window_x249 1.0
 x250_v6_t0 obj 0.7712135429484529
 x250_v6_t0 one_v6 1.0
 x250_v6_t0 teammax_t0 1.0
 x250_v6_t0 teammin_t0 -1.0
 x250_v6_t0 slots_t0 -1.0
 x250_v6_t0 window_x250 1.0
 x251_v6_t0 obj 0.7825975760209991
 x251_v6_t0 one_v6 1.0
 x251_v6_t0 teammax_t0 1.0
 x251_v6_t0 teammin_t0 -1.0
 x251_v6_t0 slots_t0 -1.0
 x251_v6_t0 window_x251 1.0
 x252_v7_t0 obj 0.6341353748252123
 x252_v7_t0 one_v7 1.0
 x252_v7_t0 teammax_t0 1.0
 x252_v7_t0 teammin_t0 -1.0
 x252_v7_t0 slots_t0 -1.0
 x252_v7_t0 window_x252 1.0
 x253_v7_t0 obj 0.6623817677093496
 x253_v7_t0 one_v7 1.0
 x253_v7_t0 teammax_t0 1.0
 x253_v7_t0 teammin_t0 -1.0
 x253_v7_t0 slots_t0 -1.0
 x253_v7_t0 window_x253 1.0
 x254_v7_t0 obj 0.6645049993945201
 x254_v7_t0 one_v7 1.0
 x254_v7_t0 teammax_t0 1.0
 x254_v7_t0 teammin_t0 -1.0
 x254_v7_t0 slots_t0 -1.0
 x254_v7_t0 window_x254 1.0
 x255_v7_t0 obj 0.6693406184232573
 x255_v7_t0 one_v7 1.0
 x255_v7_t0 teammax_t0 1.0
 x255_v7_t0 teammin_t0 -1.0
 x255_v7_t0 slots_t0 -1.0
 x255_v7_t0 window_x255 1.0
 x256_v7_t0 obj 0.6745001192669746
 x256_v7_t0 one_v7 1.0
 x256_v7_t0 teammax_t0 1.0
 x256_v7_t0 teammin_t0 -1.0
 x256_v7_t0 slots_t0 -1.0
 x256_v7_t0 window_x256 1.0
 x257_v8_t0 obj 0.6153919607629471
 x257_v8_t0 one_v8 1.0
 x257_v8_t0 teammax_t0 1.0
 x257_v8_t0 teammin_t0 -1.0
 x257_v8_t0 slots_t0 -1.0
 x257_v8_t0 window_x257 1.0
 x258_v8_t0 obj 0.6416583868109227
 x258_v8_t0 one_v8 1.0
 x258_v8_t0 teammax_t0 1.0
 x258_v8_t0 teammin_t0 -1.0
 x258_v8_t0 slots_t0 -1.0
 x258_v8_t0 window_x258 1.0
 x259_v8_t0 obj 0.6232183878580873
 x259_v8_t0 one_v8 1.0
 x259_v8_t0 teammax_t0 1.0
 x259_v8_t0 teammin_t0 -1.0
 x259_v8_t0 slots_t0 -1.0
 x259_v8_t0 window_x259 1.0
 x260_v8_t0 obj 0.6420667704941562
 x260_v8_t0 one_v8 1.0
 x260_v8_t0 teammax_t0 1.0
 x260_v8_t0 teammin_t0 -1.0
 x260_v8_t0 slots_t0 -1.0
 x260_v8_t0 window_x260 1.0
 x261_v8_t0 obj 0.6703263914001076
 x261_v8_t0 one_v8 1.0
 x261_v8_t0 teammax_t0 1.0
 x261_v8_t0 teammin_t0 -1.0
 x261_v8_t0 slots_t0 -1.0
 x261_v8_t0 window_x261 1.0
 x262_v9_t0 obj 1.0945700888939591
 x262_v9_t0 one_v9 1.0
 x262_v9_t0 teammax_t0 1.0
 x262_v9_t0 teammin_t0 -1.0
 x262_v9_t0 slots_t0 -1.0
 x262_v9_t0 window_x262 1.0
 x263_v9_t0 obj 1.104510654373118
 x263_v9_t0 one_v9 1.0
 x263_v9_t0 teammax_t0 1.0
 x263_v9_t0 teammin_t0 -1.0
 x263_v9_t0 slots_t0 -1.0
 x263_v9_t0 window_x263 1.0
 x264_v9_t0 obj 1.1193925383827161
 x264_v9_t0 one_v9 1.0
 x264_v9_t0 teammax_t0 1.0
 x264_v9_t0 teammin_t0 -1.0
 x264_v9_t0 slots_t0 -1.0
 x264_v9_t0 window_x264 1.0
 x265_v9_t0 obj 1.1070019268435836
 x265_v9_t0 one_v9 1.0
 x265_v9_t0 teammax_t0 1.0
 x265_v9_t0 teammin_t0 -1.0
 x265_v9_t0 slots_t0 -1.0
 x265_v9_t0 window_x265 1.0
 x266_v9_t0 obj 1.1787252770311876
 x266_v9_t0 one_v9 1.0
 x266_v9_t0 teammax_t0 1.0
 x266_v9_t0 teammin_t0 -1.0
 x266_v9_t0 slots_t0 -1.0
 x266_v9_t0 window_x266 1.0
 x267_v0_t1 obj 0.28931834052870914
 x267_v0_t1 one_v0 1.0
 x267_v0_t1 teammax_t1 1.0
 x267_v0_t1 teammin_t1 -1.0
 x267_v0_t1 slots_t1 -1.0
 x267_v0_t1 window_x267 1.0
 x268_v0_t1 obj 0.2994732037468813
 x268_v0_t1 one_v0 1.0
 x268_v0_t1 teammax_t1 1.0
 x268_v0_t1 teammin_t1 -1.0
 x268_v0_t1 slots_t1 -1.0
 x268_v0_t1 window_x268 1.0
 x269_v0_t1 obj 0.30085740248878445
 x269_v0_t1 one_v0 1.0
 x269_v0_t1 teammax_t1 1.0
 x269_v0_t1 teammin_t1 -1.0
 x269_v0_t1 slots_t1 -1.0
 x269_v0_t1 window_x269 1.0
 x270_v0_t1 obj 0.3028601990700038
 x270_v0_t1 one_v0 1.0
 x270_v0_t1 teammax_t1 1.0
 x270_v0_t1 teammin_t1 -1.0
 x270_v0_t1 slots_t1 -1.0
 x270_v0_t1 window_x270 1.0
 x271_v0_t1 obj 0.40849778857865165
 x271_v0_t1 one_v0 1.0
 x271_v0_t1 teammax_t1 1.0
 x271_v0_t1 teammin_t1 -1.0
 x271_v0_t1 slots_t1 -1.0
 x271_v0_t1 window_x271 1.0
 x272_v1_t1 obj 0.20662953457971867
 x272_v1_t1 one_v1 1.0
 x272_v1_t1 teammax_t1 1.0
 x272_v1_t1 teammin_t1 -1.0
 x272_v1_t1 slots_t1 -1.0
 x272_v1_t1 window_x272 1.0
 x273_v1_t1 obj 0.20662953457971867
 x273_v1_t1 one_v1 1.0
 x273_v1_t1 teammax_t1 1.0
 x273_v1_t1 teammin_t1 -1.0
 x273_v1_t1 slots_t1 -1.0
 x273_v1_t1 window_x273 1.0
 x274_v1_t1 obj 0.2824978627310337
 x274_v1_t1 one_v1 1.0
 x274_v1_t1 teammax_t1 1.0
 x274_v1_t1 teammin_t1 -1.0
 x274_v1_t1 slots_t1 -1.0
 x274_v1_t1 window_x274 1.0
 x275_v1_t1 obj 0.2978047132887102
 x275_v1_t1 one_v1 1.0
 x275_v1_t1 teammax_t1 1.0
 x275_v1_t1 teammin_t1 -1.0
 x275_v1_t1 slots_t1 -1.0
 x275_v1_t1 window_x275 1.0
 x276_v1_t1 obj 0.20662953457971867
 x276_v1_t1 one_v1 1.0
 x276_v1_t1 teammax_t1 1.0
 x276_v1_t1 teammin_t1 -1.0
 x276_v1_t1 slots_t1 -1.0
 x276_v1_t1 window_x276 1.0
 x277_v2_t1 obj 0.4244683928790075
 x277_v2_t1 one_v2 1.0
 x277_v2_t1 teammax_t1 1.0
 x277_v2_t1 teammin_t1 -1.0
 x277_v2_t1 slots_t1 -1.0
 x277_v2_t1 window_x277 1.0
 x278_v2_t1 obj 0.4552429567990543
 x278_v2_t1 one_v2 1.0
 x278_v2_t1 teammax_t1 1.0
 x278_v2_t1 teammin_t1 -1.0
 x278_v2_t1 slots_t1 -1.0
 x278_v2_t1 window_x278 1.0
 x279_v2_t1 obj 0.45691573526581386
 x279_v2_t1 one_v2 1.0
 x279_v2_t1 teammax_t1 1.0
 x279_v2_t1 teammin_t1 -1.0
 x279_v2_t1 slots_t1 -1.0
 x279_v2_t1 window_x279 1.0
 x280_v2_t1 obj 0.45763331397877294
 x280_v2_t1 one_v2 1.0
 x280_v2_t1 teammax_t1 1.0
 x280_v2_t1 teammin_t1 -1.0
 x280_v2_t1 slots_t1 -1.0
 x280_v2_t1 window_x280 1.0
 x281_v2_t1 obj 0.4244683928790075
 x281_v2_t1 one_v2 1.0
 x281_v2_t1 teammax_t1 1.0
 x281_v2_t1 teammin_t1 -1.0
 x281_v2_t1 slots_t1 -1.0
 x281_v2_t1 window_x281 1.0
 x282_v3_t1 obj 0.20204945397565058
 x282_v3_t1 one_v3 1.0
 x282_v3_t1 teammax_t1 1.0
 x282_v3_t1 teammin_t1 -1.0
 x282_v3_t1 slots_t1 -1.0
 x282_v3_t1 window_x282 1.0
 x283_v3_t1 obj 0.21328666177504133
 x283_v3_t1 one_v3 1.0
 x283_v3_t1 teammax_t1 1.0
 x283_v3_t1 teammin_t1 -1.0
 x283_v3_t1 slots_t1 -1.0
 x283_v3_t1 window_x283 1.0
 x284_v3_t1 obj 0.20204945397565058
 x284_v3_t1 one_v3 1.0
 x284_v3_t1 teammax_t1 1.0
 x284_v3_t1 teammin_t1 -1.0
 x284_v3_t1 slots_t1 -1.0
 x284_v3_t1 window_x284 1.0
 x285_v3_t1 obj 0.3003323059393793
 x285_v3_t1 one_v3 1.0
 x285_v3_t1 teammax_t1 1.0
 x285_v3_t1 teammin_t1 -1.0
 x285_v3_t1 slots_t1 -1.0
 x285_v3_t1 window_x285 1.0
 x286_v3_t1 obj 0.20204945397565058
 x286_v3_t1 one_v3 1.0
 x286_v3_t1 teammax_t1 1.0
 x286_v3_t1 teammin_t1 -1.0
 x286_v3_t1 slots_t1 -1.0
 x286_v3_t1 window_x286 1.0
 x287_v4_t1 obj 0.6815493374658255
 x287_v4_t1 one_v4 1.0
 x287_v4_t1 teammax_t1 1.0
 x287_v4_t1 teammin_t1 -1.0
 x287_v4_t1 slots_t1 -1.0
 x287_v4_t1 window_x287 1.0
 x288_v4_t1 obj 0.6922259199617915
 x288_v4_t1 one_v4 1.0
 x288_v4_t1 teammax_t1 1.0
 x288_v4_t1 teammin_t1 -1.0
 x288_v4_t1 slots_t1 -1.0
 x288_v4_t1 window_x288 1.0
 x289_v4_t1 obj 0.6968196186281346
 x289_v4_t1 one_v4 1.0
 x289_v4_t1 teammax_t1 1.0
 x289_v4_t1 teammin_t1 -1.0
 x289_v4_t1 slots_t1 -1.0
 x289_v4_t1 window_x289 1.0
 x290_v4_t1 obj 0.6974642828345394
 x290_v4_t1 one_v4 1.0
 x290_v4_t1 teammax_t1 1.0
 x290_v4_t1 teammin_t1 -1.0
 x290_v4_t1 slots_t1 -1.0
 x290_v4_t1 window_x290 1.0
 x291_v4_t1 obj 0.7081408653305052
 x291_v4_t1 one_v4 1.0
 x291_v4_t1 teammax_t1 1.0
 x291_v4_t1 teammin_t1 -1.0
 x291_v4_t1 slots_t1 -1.0
 x291_v4_t1 window_x291 1.0
 x292_v5_t1 obj 0.24637284292080885
 x292_v5_t1 one_v5 1.0
 x292_v5_t1 teammax_t1 1.0
 x292_v5_t1 teammin_t1 -1.0
 x292_v5_t1 slots_t1 -1.0
 x292_v5_t1 window_x292 1.0
 x293_v5_t1 obj 0.24637284292080885
 x293_v5_t1 one_v5 1.0
 x293_v5_t1 teammax_t1 1.0
 x293_v5_t1 teammin_t1 -1.0
 x293_v5_t1 slots_t1 -1.0
 x293_v5_t1 window_x293 1.0
 x294_v5_t1 obj 0.24637284292080885
 x294_v5_t1 one_v5 1.0
 x294_v5_t1 teammax_t1 1.0
 x294_v5_t1 teammin_t1 -1.0
 x294_v5_t1 slots_t1 -1.0
 x294_v5_t1 window_x294 1.0
 x295_v5_t1 obj 0.24637284292080885
 x295_v5_t1 one_v5 1.0
 x295_v5_t1 teammax_t1 1.0
 x295_v5_t1 teammin_t1 -1.0
 x295_v5_t1 slots_t1 -1.0
 x295_v5_t1 window_x295 1.0
 x296_v5_t1 obj 0.24637284292080885
 x296_v5_t1 one_v5 1.0
 x296_v5_t1 teammax_t1 1.0
 x296_v5_t1 teammin_t1 -1.0
 x296_v5_t1 slots_t1 -1.0
 x296_v5_t1 window_x296 1.0
 x297_v6_t1 obj 0.17170856242782115
 x297_v6_t1 one_v6 1.0
 x297_v6_t1 teammax_t1 1.0
 x297_v6_t1 teammin_t1 -1.0
 x297_v6_t1 slots_t1 -1.0
 x297_v6_t1 window_x297 1.0
 x298_v6_t1 obj 0.17427508101728562
 x298_v6_t1 one_v6 1.0
 x298_v6_t1 teammax_t1 1.0
 x298_v6_t1 teammin_t1 -1.0
 x298_v6_t1 slots_t1 -1.0
 x298_v6_t1 window_x298 1.0
 x299_v6_t1 obj 0.25624551581658983
 x299_v6_t1 one_v6 1.0
 x299_v6_t1 teammax_t1 1.0
 x299_v6_t1 teammin_t1 -1.0
 x299_v6_t1 slots_t1 -1.0
 x299_v6_t1 window_x299 1.0
 x300_v6_t1 obj 0.2606374170251533
 x300_v6_t1 one_v6 1.0
 x300_v6_t1 teammax_t1 1.0
 x300_v6_t1 teammin_t1 -1.0
 x300_v6_t1 slots_t1 -1.0
 x300_v6_t1 window_x300 1.0
 x301_v6_t1 obj 0.31945763103034847
 x301_v6_t1 one_v6 1.0
 x301_v6_t1 teammax_t1 1.0
 x301_v6_t1 teammin_t1 -1.0
 x301_v6_t1 slots_t1 -1.0
 x301_v6_t1 window_x301 1.0
 x302_v7_t1 obj 0.30093665279084586
 x302_v7_t1 one_v7 1.0
 x302_v7_t1 teammax_t1 1.0
 x302_v7_t1 teammin_t1 -1.0
 x302_v7_t1 slots_t1 -1.0
 x302_v7_t1 window_x302 1.0
 x303_v7_t1 obj 0.4312869645753197
 x303_v7_t1 one_v7 1.0
 x303_v7_t1 teammax_t1 1.0
 x303_v7_t1 teammin_t1 -1.0
 x303_v7_t1 slots_t1 -1.0
 x303_v7_t1 window_x303 1.0
 x304_v7_t1 obj 0.43539658120201746
 x304_v7_t1 one_v7 1.0
 x304_v7_t1 teammax_t1 1.0
 x304_v7_t1 teammin_t1 -1.0
 x304_v7_t1 slots_t1 -1.0
 x304_v7_t1 window_x304 1.0
 x305_v7_t1 obj 0.43539658120201746
 x305_v7_t1 one_v7 1.0
 x305_v7_t1 teammax_t1 1.0
 x305_v7_t1 teammin_t1 -1.0
 x305_v7_t1 slots_t1 -1.0
 x305_v7_t1 window_x305 1.0
 x306_v7_t1 obj 0.4852923716833685
 x306_v7_t1 one_v7 1.0
 x306_v7_t1 teammax_t1 1.0
 x306_v7_t1 teammin_t1 -1.0
 x306_v7_t1 slots_t1 -1.0
 x306_v7_t1 window_x306 1.0
 x307_v8_t1 obj 0.1834569834235439
 x307_v8_t1 one_v8 1.0
 x307_v8_t1 teammax_t1 1.0
 x307_v8_t1 teammin_t1 -1.0
 x307_v8_t1 slots_t1 -1.0
 x307_v8_t1 window_x307 1.0
 x308_v8_t1 obj 0.2628802470894155
 x308_v8_t1 one_v8 1.0
 x308_v8_t1 teammax_t1 1.0
 x308_v8_t1 teammin_t1 -1.0
 x308_v8_t1 slots_t1 -1.0
 x308_v8_t1 window_x308 1.0
 x309_v8_t1 obj 0.34940570365343304
 x309_v8_t1 one_v8 1.0
 x309_v8_t1 teammax_t1 1.0
 x309_v8_t1 teammin_t1 -1.0
 x309_v8_t1 slots_t1 -1.0
 x309_v8_t1 window_x309 1.0
 x310_v8_t1 obj 0.42927368228724916
 x310_v8_t1 one_v8 1.0
 x310_v8_t1 teammax_t1 1.0
 x310_v8_t1 teammin_t1 -1.0
 x310_v8_t1 slots_t1 -1.0
 x310_v8_t1 window_x310 1.0
 x311_v8_t1 obj 0.4382567484444578
 x311_v8_t1 one_v8 1.0
 x311_v8_t1 teammax_t1 1.0
 x311_v8_t1 teammin_t1 -1.0
 x311_v8_t1 slots_t1 -1.0
 x311_v8_t1 window_x311 1.0
 x312_v9_t1 obj 0.503710437522298
 x312_v9_t1 one_v9 1.0
 x312_v9_t1 teammax_t1 1.0
 x312_v9_t1 teammin_t1 -1.0
 x312_v9_t1 slots_t1 -1.0
 x312_v9_t1 window_x312 1.0
 x313_v9_t1 obj 0.5161422754719227
 x313_v9_t1 one_v9 1.0
 x313_v9_t1 teammax_t1 1.0
 x313_v9_t1 teammin_t1 -1.0
 x313_v9_t1 slots_t1 -1.0
 x313_v9_t1 window_x313 1.0
 x314_v9_t1 obj 0.5191797027776422
 x314_v9_t1 one_v9 1.0
 x314_v9_t1 teammax_t1 1.0
 x314_v9_t1 teammin_t1 -1.0
 x314_v9_t1 slots_t1 -1.0
 x314_v9_t1 window_x314 1.0
 x315_v9_t1 obj 0.531611540727267
 x315_v9_t1 one_v9 1.0
 x315_v9_t1 teammax_t1 1.0
 x315_v9_t1 teammin_t1 -1.0
 x315_v9_t1 slots_t1 -1.0
 x315_v9_t1 window_x315 1.0
 x316_v9_t1 obj 0.5466363284468396
 x316_v9_t1 one_v9 1.0
 x316_v9_t1 teammax_t1 1.0
 x316_v9_t1 teammin_t1 -1.0
 x316_v9_t1 slots_t1 -1.0
 x316_v9_t1 window_x316 1.0
 x317_v0_t2 obj 0.80624090579917
 x317_v0_t2 one_v0 1.0
 x317_v0_t2 teammax_t2 1.0
 x317_v0_t2 teammin_t2 -1.0
 x317_v0_t2 slots_t2 -1.0
 x317_v0_t2 window_x317 1.0
 x318_v0_t2 obj 0.779271184922233
 x318_v0_t2 one_v0 1.0
 x318_v0_t2 teammax_t2 1.0
 x318_v0_t2 teammin_t2 -1.0
 x318_v0_t2 slots_t2 -1.0
 x318_v0_t2 window_x318 1.0
 x319_v0_t2 obj 0.7812739815034524
 x319_v0_t2 one_v0 1.0
 x319_v0_t2 teammax_t2 1.0
 x319_v0_t2 teammin_t2 -1.0
 x319_v0_t2 slots_t2 -1.0
 x319_v0_t2 window_x319 1.0
 x320_v0_t2 obj 0.8169076448532484
 x320_v0_t2 one_v0 1.0
 x320_v0_t2 teammax_t2 1.0
 x320_v0_t2 teammin_t2 -1.0
 x320_v0_t2 slots_t2 -1.0
 x320_v0_t2 window_x320 1.0
 x321_v0_t2 obj 0.7854339705821352
 x321_v0_t2 one_v0 1.0
 x321_v0_t2 teammax_t2 1.0
 x321_v0_t2 teammin_t2 -1.0
 x321_v0_t2 slots_t2 -1.0
 x321_v0_t2 window_x321 1.0
 x322_v1_t2 obj 0.4341741469151217
 x322_v1_t2 one_v1 1.0
 x322_v1_t2 teammax_t2 1.0
 x322_v1_t2 teammin_t2 -1.0
 x322_v1_t2 slots_t2 -1.0
 x322_v1_t2 window_x322 1.0
 x323_v1_t2 obj 0.6158436355215091
 x323_v1_t2 one_v1 1.0
 x323_v1_t2 teammax_t2 1.0
 x323_v1_t2 teammin_t2 -1.0
 x323_v1_t2 slots_t2 -1.0
 x323_v1_t2 window_x323 1.0
 x324_v1_t2 obj 0.6401292074638751
 x324_v1_t2 one_v1 1.0
 x324_v1_t2 teammax_t2 1.0
 x324_v1_t2 teammin_t2 -1.0
 x324_v1_t2 slots_t2 -1.0
 x324_v1_t2 window_x324 1.0
 x325_v1_t2 obj 0.6506752073749678
 x325_v1_t2 one_v1 1.0
 x325_v1_t2 teammax_t2 1.0
 x325_v1_t2 teammin_t2 -1.0
 x325_v1_t2 slots_t2 -1.0
 x325_v1_t2 window_x325 1.0
 x326_v1_t2 obj 0.671186437904534
 x326_v1_t2 one_v1 1.0
 x326_v1_t2 teammax_t2 1.0
 x326_v1_t2 teammin_t2 -1.0
 x326_v1_t2 slots_t2 -1.0
 x326_v1_t2 window_x326 1.0
 x327_v2_t2 obj 0.9290280313715957
 x327_v2_t2 one_v2 1.0
 x327_v2_t2 teammax_t2 1.0
 x327_v2_t2 teammin_t2 -1.0
 x327_v2_t2 slots_t2 -1.0
 x327_v2_t2 window_x327 1.0
 x328_v2_t2 obj 0.9297456100845549
 x328_v2_t2 one_v2 1.0
 x328_v2_t2 teammax_t2 1.0
 x328_v2_t2 teammin_t2 -1.0
 x328_v2_t2 slots_t2 -1.0
 x328_v2_t2 window_x328 1.0
 x329_v2_t2 obj 0.9316777625762127
 x329_v2_t2 one_v2 1.0
 x329_v2_t2 teammax_t2 1.0
 x329_v2_t2 teammin_t2 -1.0
 x329_v2_t2 slots_t2 -1.0
 x329_v2_t2 window_x329 1.0
 x330_v2_t2 obj 0.932395341289172
 x330_v2_t2 one_v2 1.0
 x330_v2_t2 teammax_t2 1.0
 x330_v2_t2 teammin_t2 -1.0
 x330_v2_t2 slots_t2 -1.0
 x330_v2_t2 window_x330 1.0
 x331_v2_t2 obj 0.9518352801466854
 x331_v2_t2 one_v2 1.0
 x331_v2_t2 teammax_t2 1.0
 x331_v2_t2 teammin_t2 -1.0
 x331_v2_t2 slots_t2 -1.0
 x331_v2_t2 window_x331 1.0
 x332_v3_t2 obj 0.6687052635703827
 x332_v3_t2 one_v3 1.0
 x332_v3_t2 teammax_t2 1.0
 x332_v3_t2 teammin_t2 -1.0
 x332_v3_t2 slots_t2 -1.0
 x332_v3_t2 window_x332 1.0
 x333_v3_t2 obj 0.7465440691504205
 x333_v3_t2 one_v3 1.0
 x333_v3_t2 teammax_t2 1.0
 x333_v3_t2 teammin_t2 -1.0
 x333_v3_t2 slots_t2 -1.0
 x333_v3_t2 window_x333 1.0
 x334_v3_t2 obj 0.7630362486478899
 x334_v3_t2 one_v3 1.0
 x334_v3_t2 teammax_t2 1.0
 x334_v3_t2 teammin_t2 -1.0
 x334_v3_t2 slots_t2 -1.0
 x334_v3_t2 window_x334 1.0
 x335_v3_t2 obj 0.7508941940649165
 x335_v3_t2 one_v3 1.0
 x335_v3_t2 teammax_t2 1.0
 x335_v3_t2 teammin_t2 -1.0
 x335_v3_t2 slots_t2 -1.0
 x335_v3_t2 window_x335 1.0
 x336_v3_t2 obj 0.7599750587958505
 x336_v3_t2 one_v3 1.0
 x336_v3_t2 teammax_t2 1.0
 x336_v3_t2 teammin_t2 -1.0
 x336_v3_t2 slots_t2 -1.0
 x336_v3_t2 window_x336 1.0
 x337_v4_t2 obj 0.3671868816458533
 x337_v4_t2 one_v4 1.0
 x337_v4_t2 teammax_t2 1.0
 x337_v4_t2 teammin_t2 -1.0
 x337_v4_t2 slots_t2 -1.0
 x337_v4_t2 window_x337 1.0
 x338_v4_t2 obj 0.38023057930812176
 x338_v4_t2 one_v4 1.0
 x338_v4_t2 teammax_t2 1.0
 x338_v4_t2 teammin_t2 -1.0
 x338_v4_t2 slots_t2 -1.0
 x338_v4_t2 window_x338 1.0
 x339_v4_t2 obj 0.3671868816458533
 x339_v4_t2 one_v4 1.0
 x339_v4_t2 teammax_t2 1.0
 x339_v4_t2 teammin_t2 -1.0
 x339_v4_t2 slots_t2 -1.0
 x339_v4_t2 window_x339 1.0
 x340_v4_t2 obj 0.40370506119057903
 x340_v4_t2 one_v4 1.0
 x340_v4_t2 teammax_t2 1.0
 x340_v4_t2 teammin_t2 -1.0
 x340_v4_t2 slots_t2 -1.0
 x340_v4_t2 window_x340 1.0
 x341_v4_t2 obj 0.44519432897183153
 x341_v4_t2 one_v4 1.0
 x341_v4_t2 teammax_t2 1.0
 x341_v4_t2 teammin_t2 -1.0
 x341_v4_t2 slots_t2 -1.0
 x341_v4_t2 window_x341 1.0
 x342_v5_t2 obj 0.7908950946930098
 x342_v5_t2 one_v5 1.0
 x342_v5_t2 teammax_t2 1.0
 x342_v5_t2 teammin_t2 -1.0
 x342_v5_t2 slots_t2 -1.0
 x342_v5_t2 window_x342 1.0
 x343_v5_t2 obj 0.7908950946930098
 x343_v5_t2 one_v5 1.0
 x343_v5_t2 teammax_t2 1.0
 x343_v5_t2 teammin_t2 -1.0
 x343_v5_t2 slots_t2 -1.0
 x343_v5_t2 window_x343 1.0
 x344_v5_t2 obj 0.7908950946930098
 x344_v5_t2 one_v5 1.0
 x344_v5_t2 teammax_t2 1.0
 x344_v5_t2 teammin_t2 -1.0
 x344_v5_t2 slots_t2 -1.0
 x344_v5_t2 window_x344 1.0
 x345_v5_t2 obj 0.7908950946930098
 x345_v5_t2 one_v5 1.0
 x345_v5_t2 teammax_t2 1.0
 x345_v5_t2 teammin_t2 -1.0
 x345_v5_t2 slots_t2 -1.0
 x345_v5_t2 window_x345 1.0
 x346_v5_t2 obj 0.7908950946930098
 x346_v5_t2 one_v5 1.0
 x346_v5_t2 teammax_t2 1.0
 x346_v5_t2 teammin_t2 -1.0
 x346_v5_t2 slots_t2 -1.0
 x346_v5_t2 window_x346 1.0
 x347_v6_t2 obj 0.6224872554500318
 x347_v6_t2 one_v6 1.0
 x347_v6_t2 teammax_t2 1.0
 x347_v6_t2 teammin_t2 -1.0
 x347_v6_t2 slots_t2 -1.0
 x347_v6_t2 window_x347 1.0
 x348_v6_t2 obj 0.6888666085329826
 x348_v6_t2 one_v6 1.0
 x348_v6_t2 teammax_t2 1.0
 x348_v6_t2 teammin_t2 -1.0
 x348_v6_t2 slots_t2 -1.0
 x348_v6_t2 window_x348 1.0
 x349_v6_t2 obj 0.7007910172380964
 x349_v6_t2 one_v6 1.0
 x349_v6_t2 teammax_t2 1.0
 x349_v6_t2 teammin_t2 -1.0
 x349_v6_t2 slots_t2 -1.0
 x349_v6_t2 window_x349 1.0
 x350_v6_t2 obj 0.7051829184466598
 x350_v6_t2 one_v6 1.0
 x350_v6_t2 teammax_t2 1.0
 x350_v6_t2 teammin_t2 -1.0
 x350_v6_t2 slots_t2 -1.0
 x350_v6_t2 window_x350 1.0
 x351_v6_t2 obj 0.7016755677987895
 x351_v6_t2 one_v6 1.0
 x351_v6_t2 teammax_t2 1.0
 x351_v6_t2 teammin_t2 -1.0
 x351_v6_t2 slots_t2 -1.0
 x351_v6_t2 window_x351 1.0
 x352_v7_t2 obj 0.7282370978068752
 x352_v7_t2 one_v7 1.0
 x352_v7_t2 teammax_t2 1.0
 x352_v7_t2 teammin_t2 -1.0
 x352_v7_t2 slots_t2 -1.0
 x352_v7_t2 window_x352 1.0
 x353_v7_t2 obj 0.8790769920401468
 x353_v7_t2 one_v7 1.0
 x353_v7_t2 teammax_t2 1.0
 x353_v7_t2 teammin_t2 -1.0
 x353_v7_t2 slots_t2 -1.0
 x353_v7_t2 window_x353 1.0
 x354_v7_t2 obj 0.8862702009188074
 x354_v7_t2 one_v7 1.0
 x354_v7_t2 teammax_t2 1.0
 x354_v7_t2 teammin_t2 -1.0
 x354_v7_t2 slots_t2 -1.0
 x354_v7_t2 window_x354 1.0
 x355_v7_t2 obj 0.8999211118429559
 x355_v7_t2 one_v7 1.0
 x355_v7_t2 teammax_t2 1.0
 x355_v7_t2 teammin_t2 -1.0
 x355_v7_t2 slots_t2 -1.0
 x355_v7_t2 window_x355 1.0
 x356_v7_t2 obj 0.9093190800085235
 x356_v7_t2 one_v7 1.0
 x356_v7_t2 teammax_t2 1.0
 x356_v7_t2 teammin_t2 -1.0
 x356_v7_t2 slots_t2 -1.0
 x356_v7_t2 window_x356 1.0
 x357_v8_t2 obj 0.56148674139434
 x357_v8_t2 one_v8 1.0
 x357_v8_t2 teammax_t2 1.0
 x357_v8_t2 teammin_t2 -1.0
 x357_v8_t2 slots_t2 -1.0
 x357_v8_t2 window_x357 1.0
 x358_v8_t2 obj 0.7819277271280065
 x358_v8_t2 one_v8 1.0
 x358_v8_t2 teammax_t2 1.0
 x358_v8_t2 teammin_t2 -1.0
 x358_v8_t2 slots_t2 -1.0
 x358_v8_t2 window_x358 1.0
 x359_v8_t2 obj 0.7982860209460853
 x359_v8_t2 one_v8 1.0
 x359_v8_t2 teammax_t2 1.0
 x359_v8_t2 teammin_t2 -1.0
 x359_v8_t2 slots_t2 -1.0
 x359_v8_t2 window_x359 1.0
 x360_v8_t2 obj 0.7927173781934065
 x360_v8_t2 one_v8 1.0
 x360_v8_t2 teammax_t2 1.0
 x360_v8_t2 teammin_t2 -1.0
 x360_v8_t2 slots_t2 -1.0
 x360_v8_t2 window_x360 1.0
 x361_v8_t2 obj 0.8013427548940062
 x361_v8_t2 one_v8 1.0
 x361_v8_t2 teammax_t2 1.0
 x361_v8_t2 teammin_t2 -1.0
 x361_v8_t2 slots_t2 -1.0
 x361_v8_t2 window_x361 1.0
 x362_v9_t2 obj 0.27427268841572444
 x362_v9_t2 one_v9 1.0
 x362_v9_t2 teammax_t2 1.0
 x362_v9_t2 teammin_t2 -1.0
 x362_v9_t2 slots_t2 -1.0
 x362_v9_t2 window_x362 1.0
 x363_v9_t2 obj 0.28962988682623964
 x363_v9_t2 one_v9 1.0
 x363_v9_t2 teammax_t2 1.0
 x363_v9_t2 teammin_t2 -1.0
 x363_v9_t2 slots_t2 -1.0
 x363_v9_t2 window_x363 1.0
 x364_v9_t2 obj 0.3020617247758644
 x364_v9_t2 one_v9 1.0
 x364_v9_t2 teammax_t2 1.0
 x364_v9_t2 teammin_t2 -1.0
 x364_v9_t2 slots_t2 -1.0
 x364_v9_t2 window_x364 1.0
 x365_v9_t2 obj 0.34430841629437514
 x365_v9_t2 one_v9 1.0
 x365_v9_t2 teammax_t2 1.0
 x365_v9_t2 teammin_t2 -1.0
 x365_v9_t2 slots_t2 -1.0
 x365_v9_t2 window_x365 1.0
 x366_v9_t2 obj 0.34473776438239007
 x366_v9_t2 one_v9 1.0
 x366_v9_t2 teammax_t2 1.0
 x366_v9_t2 teammin_t2 -1.0
 x366_v9_t2 slots_t2 -1.0
 x366_v9_t2 window_x366 1.0
 y0 obj -3.3333333333333335
 y0 teammax_t0 -10.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -3.3333333333333335
 y1 teammax_t1 -10.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -3.3333333333333335
 y2 teammax_t2 -10.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x311 -1.0
 tot_t1_0 window_x312 -1.0
 tot_t1_0 window_x313 -1.0
 tot_t1_0 window_x314 -1.0
 tot_t1_0 window_x315 -1.0
 tot_t1_0 window_x316 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 BV bnd x21_v3_t0
 BV bnd x22_v3_t0
 BV bnd x23_v3_t0
 BV bnd x24_v3_t0
 BV bnd x25_v3_t0
 BV bnd x26_v3_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v4_t0
 BV bnd x31_v4_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v5_t0
 BV bnd x37_v5_t0
 BV bnd x38_v5_t0
 BV bnd x39_v5_t0
 BV bnd x40_v5_t0
 BV bnd x41_v5_t0
 BV bnd x42_v5_t0
 BV bnd x43_v5_t0
 BV bnd x44_v6_t0
 BV bnd x45_v6_t0
 BV bnd x46_v6_t0
 BV bnd x47_v6_t0
 BV bnd x48_v6_t0
 BV bnd x49_v6_t0
 BV bnd x50_v6_t0
 BV bnd x51_v6_t0
 BV bnd x52_v7_t0
 BV bnd x53_v7_t0
 BV bnd x54_v7_t0
 BV bnd x55_v7_t0
 BV bnd x56_v7_t0
 BV bnd x57_v7_t0
 BV bnd x58_v7_t0
 BV bnd x59_v8_t0
 BV bnd x60_v8_t0
 BV bnd x61_v8_t0
 BV bnd x62_v8_t0
 BV bnd x63_v8_t0
 BV bnd x64_v8_t0
 BV bnd x65_v8_t0
 BV bnd x66_v9_t0
 BV bnd x67_v9_t0
 BV bnd x68_v9_t0
 BV bnd x69_v9_t0
 BV bnd x70_v9_t0
 BV bnd x71_v0_t1
 BV bnd x72_v0_t1
 BV bnd x73_v0_t1
 BV bnd x74_v0_t1
 BV bnd x75_v0_t1
 BV bnd x76_v1_t1
 BV bnd x77_v1_t1
 BV bnd x78_v1_t1
 BV bnd x79_v1_t1
 BV bnd x80_v1_t1
 BV bnd x81_v1_t1
 BV bnd x82_v2_t1
 BV bnd x83_v2_t1
 BV bnd x84_v2_t1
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
 BV bnd x96_v3_t1
 BV bnd x97_v3_t1
 BV bnd x98_v4_t1
 BV bnd x99_v4_t1
 BV bnd x100_v4_t1
 BV bnd x101_v4_t1
 BV bnd x102_v4_t1
 BV bnd x103_v4_t1
 BV bnd x104_v4_t1
 BV bnd x105_v4_t1
 BV bnd x106_v4_t1
 BV bnd x107_v5_t1
 BV bnd x108_v5_t1
 BV bnd x109_v5_t1
 BV bnd x110_v5_t1
 BV bnd x111_v5_t1
 BV bnd x112_v5_t1
 BV bnd x113_v5_t1
 BV bnd x114_v5_t1
 BV bnd x115_v6_t1
 BV bnd x116_v6_t1
 BV bnd x117_v6_t1
 BV bnd x118_v6_t1
 BV bnd x119_v6_t1
 BV bnd x120_v6_t1
 BV bnd x121_v6_t1
 BV bnd x122_v6_t1
 BV bnd x123_v7_t1
 BV bnd x124_v7_t1
 BV bnd x125_v7_t1
 BV bnd x126_v7_t1
 BV bnd x127_v7_t1
 BV bnd x128_v7_t1
 BV bnd x129_v8_t1
 BV bnd x130_v8_t1
 BV bnd x131_v8_t1
 BV bnd x132_v8_t1
 BV bnd x133_v8_t1
 BV bnd x134_v8_t1
 BV bnd x135_v8_t1
 BV bnd x136_v9_t1
 BV bnd x137_v9_t1
 BV bnd x138_v9_t1
 BV bnd x139_v9_t1
 BV bnd x140_v9_t1
 BV bnd x141_v0_t2
 BV bnd x142_v0_t2
 BV bnd x143_v0_t2
 BV bnd x144_v0_t2
 BV bnd x145_v0_t2
 BV bnd x146_v0_t2
 BV bnd x147_v0_t2
 BV bnd x148_v0_t2
 BV bnd x149_v1_t2
 BV bnd x150_v1_t2
 BV bnd x151_v1_t2
 BV bnd x152_v1_t2
 BV bnd x153_v1_t2
 BV bnd x154_v2_t2
 BV bnd x155_v2_t2
 BV bnd x156_v2_t2
 BV bnd x157_v2_t2
 BV bnd x158_v2_t2
 BV bnd x159_v2_t2
 BV bnd x160_v2_t2
 BV bnd x161_v2_t2
 BV bnd x162_v2_t2
 BV bnd x163_v2_t2
 BV bnd x164_v2_t2
 BV bnd x165_v3_t2
 BV bnd x166_v3_t2
 BV bnd x167_v3_t2
 BV bnd x168_v3_t2
 BV bnd x169_v3_t2
 BV bnd x170_v3_t2
 BV bnd x171_v3_t2
 BV bnd x172_v3_t2
 BV bnd x173_v4_t2
 BV bnd x174_v4_t2
 BV bnd x175_v4_t2
 BV bnd x176_v4_t2
 BV bnd x177_v4_t2
 BV bnd x178_v4_t2
 BV bnd x179_v4_t2
 BV bnd x180_v4_t2
 BV bnd x181_v5_t2
 BV bnd x182_v5_t2
 BV bnd x183_v5_t2
 BV bnd x184_v5_t2
 BV bnd x185_v5_t2
 BV bnd x186_v5_t2
 BV bnd x187_v5_t2
 BV bnd x188_v6_t2
 BV bnd x189_v6_t2
 BV bnd x190_v6_t2
 BV bnd x191_v6_t2
 BV bnd x192_v6_t2
 BV bnd x193_v6_t2
 BV bnd x194_v6_t2
 BV bnd x195_v6_t2
 BV bnd x196_v6_t2
 BV bnd x197_v7_t2
 BV bnd x198_v7_t2
 BV bnd x199_v7_t2
 BV bnd x200_v7_t2
 BV bnd x201_v7_t2
 BV bnd x202_v7_t2
 BV bnd x203_v7_t2
 BV bnd x204_v7_t2
 BV bnd x205_v8_t2
 BV bnd x206_v8_t2
 BV bnd x207_v8_t2
 BV bnd x208_v8_t2
 BV bnd x209_v8_t2
 BV bnd x210_v8_t2
 BV bnd x211_v8_t2
 BV bnd x212_v9_t2
 BV bnd x213_v9_t2
 BV bnd x214_v9_t2
 BV bnd x215_v9_t2
 BV bnd x216_v9_t2
 BV bnd x217_v0_t0
 BV bnd x218_v0_t0
 BV bnd x219_v0_t0
 BV bnd x220_v0_t0
 BV bnd x221_v0_t0
 BV bnd x222_v1_t0
 BV bnd x223_v1_t0
 BV bnd x224_v1_t0
 BV bnd x225_v1_t0
 BV bnd x226_v1_t0
 BV bnd x227_v2_t0
 BV bnd x228_v2_t0
 BV bnd x229_v2_t0
 BV bnd x230_v2_t0
 BV bnd x231_v2_t0
 BV bnd x232_v3_t0
 BV bnd x233_v3_t0
 BV bnd x234_v3_t0
 BV bnd x235_v3_t0
 BV bnd x236_v3_t0
 BV bnd x237_v4_t0
 BV bnd x238_v4_t0
 BV bnd x239_v4_t0
 BV bnd x240_v4_t0
 BV bnd x241_v4_t0
 BV bnd x242_v5_t0
 BV bnd x243_v5_t0
 BV bnd x244_v5_t0
 BV bnd x245_v5_t0
 BV bnd x246_v5_t0
 BV bnd x247_v6_t0
 BV bnd x248_v6_t0
 BV bnd x249_v6_t0
 BV bnd x250_v6_t0
 BV bnd x251_v6_t0
 BV bnd x252_v7_t0
 BV bnd x253_v7_t0
 BV bnd x254_v7_t0
 BV bnd x255_v7_t0
 BV bnd x256_v7_t0
 BV bnd x257_v8_t0
 BV bnd x258_v8_t0
 BV bnd x259_v8_t0
 BV bnd x260_v8_t0
 BV bnd x261_v8_t0
 BV bnd x262_v9_t0
 BV bnd x263_v9_t0
 BV bnd x264_v9_t0
 BV bnd x265_v9_t0
 BV bnd x266_v9_t0
 BV bnd x267_v0_t1
 BV bnd x268_v0_t1
 BV bnd x269_v0_t1
 BV bnd x270_v0_t1
 BV bnd x271_v0_t1
 BV bnd x272_v1_t1
 BV bnd x273_v1_t1
 BV bnd x274_v1_t1
 BV bnd x275_v1_t1
 BV bnd x276_v1_t1
 BV bnd x277_v2_t1
 BV bnd x278_v2_t1
 BV bnd x279_v2_t1
 BV bnd x280_v2_t1
 BV bnd x281_v2_t1
 BV bnd x282_v3_t1
 BV bnd x283_v3_t1
 BV bnd x284_v3_t1
 BV bnd x285_v3_t1
 BV bnd x286_v3_t1
 BV bnd x287_v4_t1
 BV bnd x288_v4_t1
 BV bnd x289_v4_t1
 BV bnd x290_v4_t1
 BV bnd x291_v4_t1
 BV bnd x292_v5_t1
 BV bnd x293_v5_t1
 BV bnd x294_v5_t1
 BV bnd x295_v5_t1
 BV bnd x296_v5_t1
 BV bnd x297_v6_t1
 BV bnd x298_v6_t1
 BV bnd x299_v6_t1
 BV bnd x300_v6_t1
 BV bnd x301_v6_t1
 BV bnd x302_v7_t1
 BV bnd x303_v7_t1
 BV bnd x304_v7_t1
 BV bnd x305_v7_t1
 BV bnd x306_v7_t1
 BV bnd x307_v8_t1
 BV bnd x308_v8_t1
 BV bnd x309_v8_t1
 BV bnd x310_v8_t1
 BV bnd x311_v8_t1
 BV bnd x312_v9_t1
 BV bnd x313_v9_t1
 BV bnd x314_v9_t1
 BV bnd x315_v9_t1
 BV bnd x316_v9_t1
 BV bnd x317_v0_t2
 BV bnd x318_v0_t2
 BV bnd x319_v0_t2
 BV bnd x320_v0_t2
 BV bnd x321_v0_t2
 BV bnd x322_v1_t2
 BV bnd x323_v1_t2
 BV bnd x324_v1_t2
 BV bnd x325_v1_t2
 BV bnd x326_v1_t2
 BV bnd x327_v2_t2
 BV bnd x328_v2_t2
 BV bnd x329_v2_t2
 BV bnd x330_v2_t2
 BV bnd x331_v2_t2
 BV bnd x332_v3_t2
 BV bnd x333_v3_t2
 BV bnd x334_v3_t2
 BV bnd x335_v3_t2
 BV bnd x336_v3_t2
 BV bnd x337_v4_t2
 BV bnd x338_v4_t2
 BV bnd x339_v4_t2
 BV bnd x340_v4_t2
 BV bnd x341_v4_t2
 BV bnd x342_v5_t2
 BV bnd x343_v5_t2
 BV bnd x344_v5_t2
 BV bnd x345_v5_t2
 BV bnd x346_v5_t2
 BV bnd x347_v6_t2
 BV bnd x348_v6_t2
 BV bnd x349_v6_t2
 BV bnd x350_v6_t2
 BV bnd x351_v6_t2
 BV bnd x352_v7_t2
 BV bnd x353_v7_t2
 BV bnd x354_v7_t2
 BV bnd x355_v7_t2
 BV bnd x356_v7_t2
 BV bnd x357_v8_t2
 BV bnd x358_v8_t2
 BV bnd x359_v8_t2
 BV bnd x360_v8_t2
 BV bnd x361_v8_t2
 BV bnd x362_v9_t2
 BV bnd x363_v9_t2
 BV bnd x364_v9_t2
 BV bnd x365_v9_t2
 BV bnd x366_v9_t2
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
 BV bnd tot_t2_0
ENDATA
