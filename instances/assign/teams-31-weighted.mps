NAME teams-31-weighted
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x124
 L window_x125
 L window_x126
 L window_x127
 L window_x128
 L window_x129
 L window_x130
 L window_x131
 L window_x132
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
 L window_x268
 L window_x269
 L window_x270
 L window_x271
 L window_x272
 L window_x273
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.8542347169009995
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.5980312122019
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.5980312122019
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.5980312122019
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.5980312122019
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.5980312122019
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.5980312122019
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v1_t0 obj 0.5070977816534874
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.5070977816534874
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.5070977816534874
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.5070977816534874
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.5070977816534874
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.5070977816534874
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.5070977816534874
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v2_t0 obj 0.6642670131723065
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v2_t0 obj 0.6369289072796569
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.6141907112241558
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.6081623523972756
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.5559563501089231
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.5999003712817752
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.6561981585282972
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.6414757198475911
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 0.6272247460797674
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 0.6693382517180531
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v3_t0 obj 0.8767944030670822
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.8631960146484353
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.9059418128953344
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.8870710817738423
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.8836898022719067
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.8536755551746266
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 0.8446939081037904
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v3_t0 obj 0.8023181757502553
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v4_t0 obj 0.7150875406069607
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x33_v4_t0 obj 0.6845933710553143
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x34_v4_t0 obj 0.7275309689598631
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x35_v4_t0 obj 0.7299516960793189
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v4_t0 obj 0.7239952104053822
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v4_t0 obj 0.7082693510309889
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x38_v4_t0 obj 0.7459192201953817
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x39_v4_t0 obj 0.7373358417798946
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x40_v5_t0 obj 0.5190376996952669
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x41_v5_t0 obj 0.5190376996952669
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x42_v5_t0 obj 0.5190376996952669
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x43_v5_t0 obj 0.5190376996952669
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x44_v5_t0 obj 0.5190376996952669
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x45_v5_t0 obj 0.5190376996952669
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x46_v5_t0 obj 0.5190376996952669
 x46_v5_t0 one_v5 1.0
 x46_v5_t0 teammax_t0 1.0
 x46_v5_t0 teammin_t0 -1.0
 x46_v5_t0 slots_t0 -1.0
 x46_v5_t0 window_x46 1.0
 x47_v5_t0 obj 0.5190376996952669
 x47_v5_t0 one_v5 1.0
 x47_v5_t0 teammax_t0 1.0
 x47_v5_t0 teammin_t0 -1.0
 x47_v5_t0 slots_t0 -1.0
 x47_v5_t0 window_x47 1.0
 x48_v6_t0 obj 0.8724698179676255
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x49_v6_t0 obj 0.5897927636248881
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x50_v6_t0 obj 0.5864869231059571
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x51_v6_t0 obj 0.8864782737522567
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x52_v6_t0 obj 0.8719921886410458
 x52_v6_t0 one_v6 1.0
 x52_v6_t0 teammax_t0 1.0
 x52_v6_t0 teammin_t0 -1.0
 x52_v6_t0 slots_t0 -1.0
 x52_v6_t0 window_x52 1.0
 x53_v6_t0 obj 0.883964384654344
 x53_v6_t0 one_v6 1.0
 x53_v6_t0 teammax_t0 1.0
 x53_v6_t0 teammin_t0 -1.0
 x53_v6_t0 slots_t0 -1.0
 x53_v6_t0 window_x53 1.0
 x54_v6_t0 obj 0.8743377290199432
 x54_v6_t0 one_v6 1.0
 x54_v6_t0 teammax_t0 1.0
 x54_v6_t0 teammin_t0 -1.0
 x54_v6_t0 slots_t0 -1.0
 x54_v6_t0 window_x54 1.0
 x55_v6_t0 obj 0.8770717341336716
 x55_v6_t0 one_v6 1.0
 x55_v6_t0 teammax_t0 1.0
 x55_v6_t0 teammin_t0 -1.0
 x55_v6_t0 slots_t0 -1.0
 x55_v6_t0 window_x55 1.0
 x56_v7_t0 obj 0.5651038937967334
 x56_v7_t0 one_v7 1.0
 x56_v7_t0 teammax_t0 1.0
 x56_v7_t0 teammin_t0 -1.0
 x56_v7_t0 slots_t0 -1.0
 x56_v7_t0 window_x56 1.0
 x57_v7_t0 obj 0.5651038937967334
 x57_v7_t0 one_v7 1.0
 x57_v7_t0 teammax_t0 1.0
 x57_v7_t0 teammin_t0 -1.0
 x57_v7_t0 slots_t0 -1.0
 x57_v7_t0 window_x57 1.0
 x58_v7_t0 obj 0.5651038937967334
 x58_v7_t0 one_v7 1.0
 x58_v7_t0 teammax_t0 1.0
 x58_v7_t0 teammin_t0 -1.0
 x58_v7_t0 slots_t0 -1.0
 x58_v7_t0 window_x58 1.0
 x59_v7_t0 obj 0.5651038937967334
 x59_v7_t0 one_v7 1.0
 x59_v7_t0 teammax_t0 1.0
 x59_v7_t0 teammin_t0 -1.0
 x59_v7_t0 slots_t0 -1.0
 x59_v7_t0 window_x59 1.0
 x60_v7_t0 obj 0.5651038937967334
 x60_v7_t0 one_v7 1.0
 x60_v7_t0 teammax_t0 1.0
 x60_v7_t0 teammin_t0 -1.0
 x60_v7_t0 slots_t0 -1.0
 x60_v7_t0 window_x60 1.0
 x61_v7_t0 obj 0.5651038937967334
 x61_v7_t0 one_v7 1.0
 x61_v7_t0 teammax_t0 1.0
 x61_v7_t0 teammin_t0 -1.0
 x61_v7_t0 slots_t0 -1.0
 x61_v7_t0 window_x61 1.0
 x62_v7_t0 obj 0.5651038937967334
 x62_v7_t0 one_v7 1.0
 x62_v7_t0 teammax_t0 1.0
 x62_v7_t0 teammin_t0 -1.0
 x62_v7_t0 slots_t0 -1.0
 x62_v7_t0 window_x62 1.0
 x63_v7_t0 obj 0.5651038937967334
 x63_v7_t0 one_v7 1.0
 x63_v7_t0 teammax_t0 1.0
 x63_v7_t0 teammin_t0 -1.0
 x63_v7_t0 slots_t0 -1.0
 x63_v7_t0 window_x63 1.0
 x64_v7_t0 obj 0.5651038937967334
 x64_v7_t0 one_v7 1.0
 x64_v7_t0 teammax_t0 1.0
 x64_v7_t0 teammin_t0 -1.0
 x64_v7_t0 slots_t0 -1.0
 x64_v7_t0 window_x64 1.0
 x65_v0_t1 obj 0.9390731155551452
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x66_v0_t1 obj 0.9691899936213864
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x67_v0_t1 obj 0.9691899936213864
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x68_v0_t1 obj 0.9691899936213864
 x68_v0_t1 one_v0 1.0
 x68_v0_t1 teammax_t1 1.0
 x68_v0_t1 teammin_t1 -1.0
 x68_v0_t1 slots_t1 -1.0
 x68_v0_t1 window_x68 1.0
 x69_v0_t1 obj 0.9691899936213864
 x69_v0_t1 one_v0 1.0
 x69_v0_t1 teammax_t1 1.0
 x69_v0_t1 teammin_t1 -1.0
 x69_v0_t1 slots_t1 -1.0
 x69_v0_t1 window_x69 1.0
 x70_v0_t1 obj 0.9691899936213864
 x70_v0_t1 one_v0 1.0
 x70_v0_t1 teammax_t1 1.0
 x70_v0_t1 teammin_t1 -1.0
 x70_v0_t1 slots_t1 -1.0
 x70_v0_t1 window_x70 1.0
 x71_v0_t1 obj 0.9691899936213864
 x71_v0_t1 one_v0 1.0
 x71_v0_t1 teammax_t1 1.0
 x71_v0_t1 teammin_t1 -1.0
 x71_v0_t1 slots_t1 -1.0
 x71_v0_t1 window_x71 1.0
 x72_v0_t1 obj 0.9691899936213864
 x72_v0_t1 one_v0 1.0
 x72_v0_t1 teammax_t1 1.0
 x72_v0_t1 teammin_t1 -1.0
 x72_v0_t1 slots_t1 -1.0
 x72_v0_t1 window_x72 1.0
 x73_v1_t1 obj 0.5922976668951626
 x73_v1_t1 one_v1 1.0
 x73_v1_t1 teammax_t1 1.0
 x73_v1_t1 teammin_t1 -1.0
 x73_v1_t1 slots_t1 -1.0
 x73_v1_t1 window_x73 1.0
 x74_v1_t1 obj 0.5922976668951626
 x74_v1_t1 one_v1 1.0
 x74_v1_t1 teammax_t1 1.0
 x74_v1_t1 teammin_t1 -1.0
 x74_v1_t1 slots_t1 -1.0
 x74_v1_t1 window_x74 1.0
 x75_v1_t1 obj 0.5922976668951626
 x75_v1_t1 one_v1 1.0
 x75_v1_t1 teammax_t1 1.0
 x75_v1_t1 teammin_t1 -1.0
 x75_v1_t1 slots_t1 -1.0
 x75_v1_t1 window_x75 1.0
 x76_v1_t1 obj 0.5922976668951626
 x76_v1_t1 one_v1 1.0
 x76_v1_t1 teammax_t1 1.0
 x76_v1_t1 teammin_t1 -1.0
 x76_v1_t1 slots_t1 -1.0
 x76_v1_t1 window_x76 1.0
 x77_v1_t1 obj 0.5922976668951626
 x77_v1_t1 one_v1 1.0
 x77_v1_t1 teammax_t1 1.0
 x77_v1_t1 teammin_t1 -1.0
 x77_v1_t1 slots_t1 -1.0
 x77_v1_t1 window_x77 1.0
 x78_v1_t1 obj 0.5922976668951626
 x78_v1_t1 one_v1 1.0
 x78_v1_t1 teammax_t1 1.0
 x78_v1_t1 teammin_t1 -1.0
 x78_v1_t1 slots_t1 -1.0
 x78_v1_t1 window_x78 1.0
 x79_v1_t1 obj 0.5922976668951626
 x79_v1_t1 one_v1 1.0
 x79_v1_t1 teammax_t1 1.0
 x79_v1_t1 teammin_t1 -1.0
 x79_v1_t1 slots_t1 -1.0
 x79_v1_t1 window_x79 1.0
 x80_v2_t1 obj 0.7263892208557029
 x80_v2_t1 one_v2 1.0
 x80_v2_t1 teammax_t1 1.0
 x80_v2_t1 teammin_t1 -1.0
 x80_v2_t1 slots_t1 -1.0
 x80_v2_t1 window_x80 1.0
 x81_v2_t1 obj 0.7356944775170278
 x81_v2_t1 one_v2 1.0
 x81_v2_t1 teammax_t1 1.0
 x81_v2_t1 teammin_t1 -1.0
 x81_v2_t1 slots_t1 -1.0
 x81_v2_t1 window_x81 1.0
 x82_v2_t1 obj 0.7057523871726237
 x82_v2_t1 one_v2 1.0
 x82_v2_t1 teammax_t1 1.0
 x82_v2_t1 teammin_t1 -1.0
 x82_v2_t1 slots_t1 -1.0
 x82_v2_t1 window_x82 1.0
 x83_v2_t1 obj 0.7422997893869685
 x83_v2_t1 one_v2 1.0
 x83_v2_t1 teammax_t1 1.0
 x83_v2_t1 teammin_t1 -1.0
 x83_v2_t1 slots_t1 -1.0
 x83_v2_t1 window_x83 1.0
 x84_v2_t1 obj 0.7324652201180483
 x84_v2_t1 one_v2 1.0
 x84_v2_t1 teammax_t1 1.0
 x84_v2_t1 teammin_t1 -1.0
 x84_v2_t1 slots_t1 -1.0
 x84_v2_t1 window_x84 1.0
 x85_v2_t1 obj 0.6404585171052439
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x86_v2_t1 obj 0.7300647567082887
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x87_v2_t1 obj 0.7097433899381057
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x88_v2_t1 obj 0.6990286980002115
 x88_v2_t1 one_v2 1.0
 x88_v2_t1 teammax_t1 1.0
 x88_v2_t1 teammin_t1 -1.0
 x88_v2_t1 slots_t1 -1.0
 x88_v2_t1 window_x88 1.0
 x89_v2_t1 obj 0.6959577263608344
 x89_v2_t1 one_v2 1.0
 x89_v2_t1 teammax_t1 1.0
 x89_v2_t1 teammin_t1 -1.0
 x89_v2_t1 slots_t1 -1.0
 x89_v2_t1 window_x89 1.0
 x90_v2_t1 obj 0.6998465598906547
 x90_v2_t1 one_v2 1.0
 x90_v2_t1 teammax_t1 1.0
 x90_v2_t1 teammin_t1 -1.0
 x90_v2_t1 slots_t1 -1.0
 x90_v2_t1 window_x90 1.0
 x91_v3_t1 obj 0.9870281265270857
 x91_v3_t1 one_v3 1.0
 x91_v3_t1 teammax_t1 1.0
 x91_v3_t1 teammin_t1 -1.0
 x91_v3_t1 slots_t1 -1.0
 x91_v3_t1 window_x91 1.0
 x92_v3_t1 obj 0.6262771038927633
 x92_v3_t1 one_v3 1.0
 x92_v3_t1 teammax_t1 1.0
 x92_v3_t1 teammin_t1 -1.0
 x92_v3_t1 slots_t1 -1.0
 x92_v3_t1 window_x92 1.0
 x93_v3_t1 obj 0.9912391545204395
 x93_v3_t1 one_v3 1.0
 x93_v3_t1 teammax_t1 1.0
 x93_v3_t1 teammin_t1 -1.0
 x93_v3_t1 slots_t1 -1.0
 x93_v3_t1 window_x93 1.0
 x94_v3_t1 obj 0.9726549268789159
 x94_v3_t1 one_v3 1.0
 x94_v3_t1 teammax_t1 1.0
 x94_v3_t1 teammin_t1 -1.0
 x94_v3_t1 slots_t1 -1.0
 x94_v3_t1 window_x94 1.0
 x95_v3_t1 obj 0.9694604730614443
 x95_v3_t1 one_v3 1.0
 x95_v3_t1 teammax_t1 1.0
 x95_v3_t1 teammin_t1 -1.0
 x95_v3_t1 slots_t1 -1.0
 x95_v3_t1 window_x95 1.0
 x96_v3_t1 obj 0.9827376644548
 x96_v3_t1 one_v3 1.0
 x96_v3_t1 teammax_t1 1.0
 x96_v3_t1 teammin_t1 -1.0
 x96_v3_t1 slots_t1 -1.0
 x96_v3_t1 window_x96 1.0
 x97_v3_t1 obj 0.96917086799119
 x97_v3_t1 one_v3 1.0
 x97_v3_t1 teammax_t1 1.0
 x97_v3_t1 teammin_t1 -1.0
 x97_v3_t1 slots_t1 -1.0
 x97_v3_t1 window_x97 1.0
 x98_v3_t1 obj 0.9493956634377269
 x98_v3_t1 one_v3 1.0
 x98_v3_t1 teammax_t1 1.0
 x98_v3_t1 teammin_t1 -1.0
 x98_v3_t1 slots_t1 -1.0
 x98_v3_t1 window_x98 1.0
 x99_v4_t1 obj 0.7509160051355819
 x99_v4_t1 one_v4 1.0
 x99_v4_t1 teammax_t1 1.0
 x99_v4_t1 teammin_t1 -1.0
 x99_v4_t1 slots_t1 -1.0
 x99_v4_t1 window_x99 1.0
 x100_v4_t1 obj 0.5183219619019193
 x100_v4_t1 one_v4 1.0
 x100_v4_t1 teammax_t1 1.0
 x100_v4_t1 teammin_t1 -1.0
 x100_v4_t1 slots_t1 -1.0
 x100_v4_t1 window_x100 1.0
 x101_v4_t1 obj 0.7485529799067281
 x101_v4_t1 one_v4 1.0
 x101_v4_t1 teammax_t1 1.0
 x101_v4_t1 teammin_t1 -1.0
 x101_v4_t1 slots_t1 -1.0
 x101_v4_t1 window_x101 1.0
 x102_v4_t1 obj 0.7466005737980277
 x102_v4_t1 one_v4 1.0
 x102_v4_t1 teammax_t1 1.0
 x102_v4_t1 teammin_t1 -1.0
 x102_v4_t1 slots_t1 -1.0
 x102_v4_t1 window_x102 1.0
 x103_v4_t1 obj 0.7537183944114157
 x103_v4_t1 one_v4 1.0
 x103_v4_t1 teammax_t1 1.0
 x103_v4_t1 teammin_t1 -1.0
 x103_v4_t1 slots_t1 -1.0
 x103_v4_t1 window_x103 1.0
 x104_v4_t1 obj 0.7468352546385282
 x104_v4_t1 one_v4 1.0
 x104_v4_t1 teammax_t1 1.0
 x104_v4_t1 teammin_t1 -1.0
 x104_v4_t1 slots_t1 -1.0
 x104_v4_t1 window_x104 1.0
 x105_v4_t1 obj 0.745750767064718
 x105_v4_t1 one_v4 1.0
 x105_v4_t1 teammax_t1 1.0
 x105_v4_t1 teammin_t1 -1.0
 x105_v4_t1 slots_t1 -1.0
 x105_v4_t1 window_x105 1.0
 x106_v4_t1 obj 0.7557356427728302
 x106_v4_t1 one_v4 1.0
 x106_v4_t1 teammax_t1 1.0
 x106_v4_t1 teammin_t1 -1.0
 x106_v4_t1 slots_t1 -1.0
 x106_v4_t1 window_x106 1.0
 x107_v5_t1 obj 0.6235699783681363
 x107_v5_t1 one_v5 1.0
 x107_v5_t1 teammax_t1 1.0
 x107_v5_t1 teammin_t1 -1.0
 x107_v5_t1 slots_t1 -1.0
 x107_v5_t1 window_x107 1.0
 x108_v5_t1 obj 0.6235699783681363
 x108_v5_t1 one_v5 1.0
 x108_v5_t1 teammax_t1 1.0
 x108_v5_t1 teammin_t1 -1.0
 x108_v5_t1 slots_t1 -1.0
 x108_v5_t1 window_x108 1.0
 x109_v5_t1 obj 0.6235699783681363
 x109_v5_t1 one_v5 1.0
 x109_v5_t1 teammax_t1 1.0
 x109_v5_t1 teammin_t1 -1.0
 x109_v5_t1 slots_t1 -1.0
 x109_v5_t1 window_x109 1.0
 x110_v5_t1 obj 0.6235699783681363
 x110_v5_t1 one_v5 1.0
 x110_v5_t1 teammax_t1 1.0
 x110_v5_t1 teammin_t1 -1.0
 x110_v5_t1 slots_t1 -1.0
 x110_v5_t1 window_x110 1.0
 x111_v5_t1 obj 0.6235699783681363
 x111_v5_t1 one_v5 1.0
 x111_v5_t1 teammax_t1 1.0
 x111_v5_t1 teammin_t1 -1.0
 x111_v5_t1 slots_t1 -1.0
 x111_v5_t1 window_x111 1.0
 x112_v5_t1 obj 0.6235699783681363
 x112_v5_t1 one_v5 1.0
 x112_v5_t1 teammax_t1 1.0
 x112_v5_t1 teammin_t1 -1.0
 x112_v5_t1 slots_t1 -1.0
 x112_v5_t1 window_x112 1.0
 x113_v5_t1 obj 0.6235699783681363
 x113_v5_t1 one_v5 1.0
 x113_v5_t1 teammax_t1 1.0
 x113_v5_t1 teammin_t1 -1.0
 x113_v5_t1 slots_t1 -1.0
 x113_v5_t1 window_x113 1.0
 x114_v5_t1 obj 0.6235699783681363
 x114_v5_t1 one_v5 1.0
 x114_v5_t1 teammax_t1 1.0
 x114_v5_t1 teammin_t1 -1.0
 x114_v5_t1 slots_t1 -1.0
 x114_v5_t1 window_x114 1.0
 x115_v5_t1 obj 0.6235699783681363
 x115_v5_t1 one_v5 1.0
 x115_v5_t1 teammax_t1 1.0
 x115_v5_t1 teammin_t1 -1.0
 x115_v5_t1 slots_t1 -1.0
 x115_v5_t1 window_x115 1.0
 x116_v6_t1 obj 0.6524968914998851
 x116_v6_t1 one_v6 1.0
 x116_v6_t1 teammax_t1 1.0
 x116_v6_t1 teammin_t1 -1.0
 x116_v6_t1 slots_t1 -1.0
 x116_v6_t1 window_x116 1.0
 x117_v6_t1 obj 0.6524968914998851
 x117_v6_t1 one_v6 1.0
 x117_v6_t1 teammax_t1 1.0
 x117_v6_t1 teammin_t1 -1.0
 x117_v6_t1 slots_t1 -1.0
 x117_v6_t1 window_x117 1.0
 x118_v6_t1 obj 0.6524968914998851
 x118_v6_t1 one_v6 1.0
 x118_v6_t1 teammax_t1 1.0
 x118_v6_t1 teammin_t1 -1.0
 x118_v6_t1 slots_t1 -1.0
 x118_v6_t1 window_x118 1.0
 x119_v6_t1 obj 0.6524968914998851
 x119_v6_t1 one_v6 1.0
 x119_v6_t1 teammax_t1 1.0
 x119_v6_t1 teammin_t1 -1.0
 x119_v6_t1 slots_t1 -1.0
 x119_v6_t1 window_x119 1.0
 x120_v6_t1 obj 0.6524968914998851
 x120_v6_t1 one_v6 1.0
 x120_v6_t1 teammax_t1 1.0
 x120_v6_t1 teammin_t1 -1.0
 x120_v6_t1 slots_t1 -1.0
 x120_v6_t1 window_x120 1.0
 x121_v6_t1 obj 0.6524968914998851
 x121_v6_t1 one_v6 1.0
 x121_v6_t1 teammax_t1 1.0
 x121_v6_t1 teammin_t1 -1.0
 x121_v6_t1 slots_t1 -1.0
 x121_v6_t1 window_x121 1.0
 x122_v6_t1 obj 0.6524968914998851
 x122_v6_t1 one_v6 1.0
 x122_v6_t1 teammax_t1 1.0
 x122_v6_t1 teammin_t1 -1.0
 x122_v6_t1 slots_t1 -1.0
 x122_v6_t1 window_x122 1.0
 x123_v6_t1 obj 0.6524968914998851
 x123_v6_t1 one_v6 1.0
 x123_v6_t1 teammax_t1 1.0
 x123_v6_t1 teammin_t1 -1.0
 x123_v6_t1 slots_t1 -1.0
 x123_v6_t1 window_x123 1.0
 x124_v7_t1 obj 0.6615475944449547
 x124_v7_t1 one_v7 1.0
 x124_v7_t1 teammax_t1 1.0
 x124_v7_t1 teammin_t1 -1.0
 x124_v7_t1 slots_t1 -1.0
 x124_v7_t1 window_x124 1.0
 x125_v7_t1 obj 0.6059089523962113
 x125_v7_t1 one_v7 1.0
 x125_v7_t1 teammax_t1 1.0
 x125_v7_t1 teammin_t1 -1.0
 x125_v7_t1 slots_t1 -1.0
 x125_v7_t1 window_x125 1.0
 x126_v7_t1 obj 0.6697453625923108
 x126_v7_t1 one_v7 1.0
 x126_v7_t1 teammax_t1 1.0
 x126_v7_t1 teammin_t1 -1.0
 x126_v7_t1 slots_t1 -1.0
 x126_v7_t1 window_x126 1.0
 x127_v7_t1 obj 0.6670878722776992
 x127_v7_t1 one_v7 1.0
 x127_v7_t1 teammax_t1 1.0
 x127_v7_t1 teammin_t1 -1.0
 x127_v7_t1 slots_t1 -1.0
 x127_v7_t1 window_x127 1.0
 x128_v7_t1 obj 0.6629975986926004
 x128_v7_t1 one_v7 1.0
 x128_v7_t1 teammax_t1 1.0
 x128_v7_t1 teammin_t1 -1.0
 x128_v7_t1 slots_t1 -1.0
 x128_v7_t1 window_x128 1.0
 x129_v7_t1 obj 0.6602156202138757
 x129_v7_t1 one_v7 1.0
 x129_v7_t1 teammax_t1 1.0
 x129_v7_t1 teammin_t1 -1.0
 x129_v7_t1 slots_t1 -1.0
 x129_v7_t1 window_x129 1.0
 x130_v7_t1 obj 0.6610567815103839
 x130_v7_t1 one_v7 1.0
 x130_v7_t1 teammax_t1 1.0
 x130_v7_t1 teammin_t1 -1.0
 x130_v7_t1 slots_t1 -1.0
 x130_v7_t1 window_x130 1.0
 x131_v7_t1 obj 0.6594874287374654
 x131_v7_t1 one_v7 1.0
 x131_v7_t1 teammax_t1 1.0
 x131_v7_t1 teammin_t1 -1.0
 x131_v7_t1 slots_t1 -1.0
 x131_v7_t1 window_x131 1.0
 x132_v7_t1 obj 0.6589431077806657
 x132_v7_t1 one_v7 1.0
 x132_v7_t1 teammax_t1 1.0
 x132_v7_t1 teammin_t1 -1.0
 x132_v7_t1 slots_t1 -1.0
 x132_v7_t1 window_x132 1.0
 x133_v0_t2 obj 1.0456339509286214
 x133_v0_t2 one_v0 1.0
 x133_v0_t2 teammax_t2 1.0
 x133_v0_t2 teammin_t2 -1.0
 x133_v0_t2 slots_t2 -1.0
 x133_v0_t2 window_x133 1.0
 x134_v0_t2 obj 1.2371626086076395
 x134_v0_t2 one_v0 1.0
 x134_v0_t2 teammax_t2 1.0
 x134_v0_t2 teammin_t2 -1.0
 x134_v0_t2 slots_t2 -1.0
 x134_v0_t2 window_x134 1.0
 x135_v0_t2 obj 1.4573679013083893
 x135_v0_t2 one_v0 1.0
 x135_v0_t2 teammax_t2 1.0
 x135_v0_t2 teammin_t2 -1.0
 x135_v0_t2 slots_t2 -1.0
 x135_v0_t2 window_x135 1.0
 x136_v0_t2 obj 0.7739198508096691
 x136_v0_t2 one_v0 1.0
 x136_v0_t2 teammax_t2 1.0
 x136_v0_t2 teammin_t2 -1.0
 x136_v0_t2 slots_t2 -1.0
 x136_v0_t2 window_x136 1.0
 x137_v0_t2 obj 0.7769094324888505
 x137_v0_t2 one_v0 1.0
 x137_v0_t2 teammax_t2 1.0
 x137_v0_t2 teammin_t2 -1.0
 x137_v0_t2 slots_t2 -1.0
 x137_v0_t2 window_x137 1.0
 x138_v0_t2 obj 0.7725056508193617
 x138_v0_t2 one_v0 1.0
 x138_v0_t2 teammax_t2 1.0
 x138_v0_t2 teammin_t2 -1.0
 x138_v0_t2 slots_t2 -1.0
 x138_v0_t2 window_x138 1.0
 x139_v0_t2 obj 0.7761251871417706
 x139_v0_t2 one_v0 1.0
 x139_v0_t2 teammax_t2 1.0
 x139_v0_t2 teammin_t2 -1.0
 x139_v0_t2 slots_t2 -1.0
 x139_v0_t2 window_x139 1.0
 x140_v0_t2 obj 0.7768597600786593
 x140_v0_t2 one_v0 1.0
 x140_v0_t2 teammax_t2 1.0
 x140_v0_t2 teammin_t2 -1.0
 x140_v0_t2 slots_t2 -1.0
 x140_v0_t2 window_x140 1.0
 x141_v1_t2 obj 0.7522017178965386
 x141_v1_t2 one_v1 1.0
 x141_v1_t2 teammax_t2 1.0
 x141_v1_t2 teammin_t2 -1.0
 x141_v1_t2 slots_t2 -1.0
 x141_v1_t2 window_x141 1.0
 x142_v1_t2 obj 0.7522017178965386
 x142_v1_t2 one_v1 1.0
 x142_v1_t2 teammax_t2 1.0
 x142_v1_t2 teammin_t2 -1.0
 x142_v1_t2 slots_t2 -1.0
 x142_v1_t2 window_x142 1.0
 x143_v1_t2 obj 0.7522017178965386
 x143_v1_t2 one_v1 1.0
 x143_v1_t2 teammax_t2 1.0
 x143_v1_t2 teammin_t2 -1.0
 x143_v1_t2 slots_t2 -1.0
 x143_v1_t2 window_x143 1.0
 x144_v1_t2 obj 0.7522017178965386
 x144_v1_t2 one_v1 1.0
 x144_v1_t2 teammax_t2 1.0
 x144_v1_t2 teammin_t2 -1.0
 x144_v1_t2 slots_t2 -1.0
 x144_v1_t2 window_x144 1.0
 x145_v1_t2 obj 0.7522017178965386
 x145_v1_t2 one_v1 1.0
 x145_v1_t2 teammax_t2 1.0
 x145_v1_t2 teammin_t2 -1.0
 x145_v1_t2 slots_t2 -1.0
 x145_v1_t2 window_x145 1.0
 x146_v1_t2 obj 0.7522017178965386
 x146_v1_t2 one_v1 1.0
 x146_v1_t2 teammax_t2 1.0
 x146_v1_t2 teammin_t2 -1.0
 x146_v1_t2 slots_t2 -1.0
 x146_v1_t2 window_x146 1.0
 x147_v1_t2 obj 0.7522017178965386
 x147_v1_t2 one_v1 1.0
 x147_v1_t2 teammax_t2 1.0
 x147_v1_t2 teammin_t2 -1.0
 x147_v1_t2 slots_t2 -1.0
 x147_v1_t2 window_x147 1.0
 x148_v1_t2 obj 0.7522017178965386
 x148_v1_t2 one_v1 1.0
 x148_v1_t2 teammax_t2 1.0
 x148_v1_t2 teammin_t2 -1.0
 x148_v1_t2 slots_t2 -1.0
 x148_v1_t2 window_x148 1.0
 x149_v2_t2 obj 0.8505776381441271
 x149_v2_t2 one_v2 1.0
 x149_v2_t2 teammax_t2 1.0
 x149_v2_t2 teammin_t2 -1.0
 x149_v2_t2 slots_t2 -1.0
 x149_v2_t2 window_x149 1.0
 x150_v2_t2 obj 0.7030156325413381
 x150_v2_t2 one_v2 1.0
 x150_v2_t2 teammax_t2 1.0
 x150_v2_t2 teammin_t2 -1.0
 x150_v2_t2 slots_t2 -1.0
 x150_v2_t2 window_x150 1.0
 x151_v2_t2 obj 0.6928986588321373
 x151_v2_t2 one_v2 1.0
 x151_v2_t2 teammax_t2 1.0
 x151_v2_t2 teammin_t2 -1.0
 x151_v2_t2 slots_t2 -1.0
 x151_v2_t2 window_x151 1.0
 x152_v2_t2 obj 0.8165770291772958
 x152_v2_t2 one_v2 1.0
 x152_v2_t2 teammax_t2 1.0
 x152_v2_t2 teammin_t2 -1.0
 x152_v2_t2 slots_t2 -1.0
 x152_v2_t2 window_x152 1.0
 x153_v2_t2 obj 0.8191933723099478
 x153_v2_t2 one_v2 1.0
 x153_v2_t2 teammax_t2 1.0
 x153_v2_t2 teammin_t2 -1.0
 x153_v2_t2 slots_t2 -1.0
 x153_v2_t2 window_x153 1.0
 x154_v2_t2 obj 0.7474582790816336
 x154_v2_t2 one_v2 1.0
 x154_v2_t2 teammax_t2 1.0
 x154_v2_t2 teammin_t2 -1.0
 x154_v2_t2 slots_t2 -1.0
 x154_v2_t2 window_x154 1.0
 x155_v2_t2 obj 0.8410745921288334
 x155_v2_t2 one_v2 1.0
 x155_v2_t2 teammax_t2 1.0
 x155_v2_t2 teammin_t2 -1.0
 x155_v2_t2 slots_t2 -1.0
 x155_v2_t2 window_x155 1.0
 x156_v2_t2 obj 0.8374803112752267
 x156_v2_t2 one_v2 1.0
 x156_v2_t2 teammax_t2 1.0
 x156_v2_t2 teammin_t2 -1.0
 x156_v2_t2 slots_t2 -1.0
 x156_v2_t2 window_x156 1.0
 x157_v2_t2 obj 0.8318813459518324
 x157_v2_t2 one_v2 1.0
 x157_v2_t2 teammax_t2 1.0
 x157_v2_t2 teammin_t2 -1.0
 x157_v2_t2 slots_t2 -1.0
 x157_v2_t2 window_x157 1.0
 x158_v2_t2 obj 0.8297578480369959
 x158_v2_t2 one_v2 1.0
 x158_v2_t2 teammax_t2 1.0
 x158_v2_t2 teammin_t2 -1.0
 x158_v2_t2 slots_t2 -1.0
 x158_v2_t2 window_x158 1.0
 x159_v3_t2 obj 1.4370767501639978
 x159_v3_t2 one_v3 1.0
 x159_v3_t2 teammax_t2 1.0
 x159_v3_t2 teammin_t2 -1.0
 x159_v3_t2 slots_t2 -1.0
 x159_v3_t2 window_x159 1.0
 x160_v3_t2 obj 0.6831653176486411
 x160_v3_t2 one_v3 1.0
 x160_v3_t2 teammax_t2 1.0
 x160_v3_t2 teammin_t2 -1.0
 x160_v3_t2 slots_t2 -1.0
 x160_v3_t2 window_x160 1.0
 x161_v3_t2 obj 0.7745774732185532
 x161_v3_t2 one_v3 1.0
 x161_v3_t2 teammax_t2 1.0
 x161_v3_t2 teammin_t2 -1.0
 x161_v3_t2 slots_t2 -1.0
 x161_v3_t2 window_x161 1.0
 x162_v3_t2 obj 1.428063836298028
 x162_v3_t2 one_v3 1.0
 x162_v3_t2 teammax_t2 1.0
 x162_v3_t2 teammin_t2 -1.0
 x162_v3_t2 slots_t2 -1.0
 x162_v3_t2 window_x162 1.0
 x163_v3_t2 obj 1.3279560510885942
 x163_v3_t2 one_v3 1.0
 x163_v3_t2 teammax_t2 1.0
 x163_v3_t2 teammin_t2 -1.0
 x163_v3_t2 slots_t2 -1.0
 x163_v3_t2 window_x163 1.0
 x164_v3_t2 obj 1.3173459869402557
 x164_v3_t2 one_v3 1.0
 x164_v3_t2 teammax_t2 1.0
 x164_v3_t2 teammin_t2 -1.0
 x164_v3_t2 slots_t2 -1.0
 x164_v3_t2 window_x164 1.0
 x165_v3_t2 obj 1.4069749323019196
 x165_v3_t2 one_v3 1.0
 x165_v3_t2 teammax_t2 1.0
 x165_v3_t2 teammin_t2 -1.0
 x165_v3_t2 slots_t2 -1.0
 x165_v3_t2 window_x165 1.0
 x166_v3_t2 obj 1.2939991830699942
 x166_v3_t2 one_v3 1.0
 x166_v3_t2 teammax_t2 1.0
 x166_v3_t2 teammin_t2 -1.0
 x166_v3_t2 slots_t2 -1.0
 x166_v3_t2 window_x166 1.0
 x167_v3_t2 obj 1.3866666820266822
 x167_v3_t2 one_v3 1.0
 x167_v3_t2 teammax_t2 1.0
 x167_v3_t2 teammin_t2 -1.0
 x167_v3_t2 slots_t2 -1.0
 x167_v3_t2 window_x167 1.0
 x168_v4_t2 obj 0.5411838808865197
 x168_v4_t2 one_v4 1.0
 x168_v4_t2 teammax_t2 1.0
 x168_v4_t2 teammin_t2 -1.0
 x168_v4_t2 slots_t2 -1.0
 x168_v4_t2 window_x168 1.0
 x169_v4_t2 obj 0.5303928900619551
 x169_v4_t2 one_v4 1.0
 x169_v4_t2 teammax_t2 1.0
 x169_v4_t2 teammin_t2 -1.0
 x169_v4_t2 slots_t2 -1.0
 x169_v4_t2 window_x169 1.0
 x170_v4_t2 obj 0.6624327301554772
 x170_v4_t2 one_v4 1.0
 x170_v4_t2 teammax_t2 1.0
 x170_v4_t2 teammin_t2 -1.0
 x170_v4_t2 slots_t2 -1.0
 x170_v4_t2 window_x170 1.0
 x171_v4_t2 obj 0.547333543719408
 x171_v4_t2 one_v4 1.0
 x171_v4_t2 teammax_t2 1.0
 x171_v4_t2 teammin_t2 -1.0
 x171_v4_t2 slots_t2 -1.0
 x171_v4_t2 window_x171 1.0
 x172_v4_t2 obj 0.5411716170047387
 x172_v4_t2 one_v4 1.0
 x172_v4_t2 teammax_t2 1.0
 x172_v4_t2 teammin_t2 -1.0
 x172_v4_t2 slots_t2 -1.0
 x172_v4_t2 window_x172 1.0
 x173_v4_t2 obj 0.5416710924973327
 x173_v4_t2 one_v4 1.0
 x173_v4_t2 teammax_t2 1.0
 x173_v4_t2 teammin_t2 -1.0
 x173_v4_t2 slots_t2 -1.0
 x173_v4_t2 window_x173 1.0
 x174_v4_t2 obj 0.5426744392392886
 x174_v4_t2 one_v4 1.0
 x174_v4_t2 teammax_t2 1.0
 x174_v4_t2 teammin_t2 -1.0
 x174_v4_t2 slots_t2 -1.0
 x174_v4_t2 window_x174 1.0
 x175_v4_t2 obj 0.5413081414470642
 x175_v4_t2 one_v4 1.0
 x175_v4_t2 teammax_t2 1.0
 x175_v4_t2 teammin_t2 -1.0
 x175_v4_t2 slots_t2 -1.0
 x175_v4_t2 window_x175 1.0
 x176_v4_t2 obj 0.541771164230473
 x176_v4_t2 one_v4 1.0
 x176_v4_t2 teammax_t2 1.0
 x176_v4_t2 teammin_t2 -1.0
 x176_v4_t2 slots_t2 -1.0
 x176_v4_t2 window_x176 1.0
 x177_v5_t2 obj 0.7916771443697642
 x177_v5_t2 one_v5 1.0
 x177_v5_t2 teammax_t2 1.0
 x177_v5_t2 teammin_t2 -1.0
 x177_v5_t2 slots_t2 -1.0
 x177_v5_t2 window_x177 1.0
 x178_v5_t2 obj 0.8077416624363322
 x178_v5_t2 one_v5 1.0
 x178_v5_t2 teammax_t2 1.0
 x178_v5_t2 teammin_t2 -1.0
 x178_v5_t2 slots_t2 -1.0
 x178_v5_t2 window_x178 1.0
 x179_v5_t2 obj 0.7925064828288682
 x179_v5_t2 one_v5 1.0
 x179_v5_t2 teammax_t2 1.0
 x179_v5_t2 teammin_t2 -1.0
 x179_v5_t2 slots_t2 -1.0
 x179_v5_t2 window_x179 1.0
 x180_v5_t2 obj 0.7917307054291401
 x180_v5_t2 one_v5 1.0
 x180_v5_t2 teammax_t2 1.0
 x180_v5_t2 teammin_t2 -1.0
 x180_v5_t2 slots_t2 -1.0
 x180_v5_t2 window_x180 1.0
 x181_v5_t2 obj 0.7842904606741453
 x181_v5_t2 one_v5 1.0
 x181_v5_t2 teammax_t2 1.0
 x181_v5_t2 teammin_t2 -1.0
 x181_v5_t2 slots_t2 -1.0
 x181_v5_t2 window_x181 1.0
 x182_v5_t2 obj 0.7858604797272123
 x182_v5_t2 one_v5 1.0
 x182_v5_t2 teammax_t2 1.0
 x182_v5_t2 teammin_t2 -1.0
 x182_v5_t2 slots_t2 -1.0
 x182_v5_t2 window_x182 1.0
 x183_v5_t2 obj 0.7816776419621743
 x183_v5_t2 one_v5 1.0
 x183_v5_t2 teammax_t2 1.0
 x183_v5_t2 teammin_t2 -1.0
 x183_v5_t2 slots_t2 -1.0
 x183_v5_t2 window_x183 1.0
 x184_v5_t2 obj 0.7835568446931531
 x184_v5_t2 one_v5 1.0
 x184_v5_t2 teammax_t2 1.0
 x184_v5_t2 teammin_t2 -1.0
 x184_v5_t2 slots_t2 -1.0
 x184_v5_t2 window_x184 1.0
 x185_v5_t2 obj 0.7997310317297849
 x185_v5_t2 one_v5 1.0
 x185_v5_t2 teammax_t2 1.0
 x185_v5_t2 teammin_t2 -1.0
 x185_v5_t2 slots_t2 -1.0
 x185_v5_t2 window_x185 1.0
 x186_v6_t2 obj 0.8826005713813332
 x186_v6_t2 one_v6 1.0
 x186_v6_t2 teammax_t2 1.0
 x186_v6_t2 teammin_t2 -1.0
 x186_v6_t2 slots_t2 -1.0
 x186_v6_t2 window_x186 1.0
 x187_v6_t2 obj 1.2636631092583852
 x187_v6_t2 one_v6 1.0
 x187_v6_t2 teammax_t2 1.0
 x187_v6_t2 teammin_t2 -1.0
 x187_v6_t2 slots_t2 -1.0
 x187_v6_t2 window_x187 1.0
 x188_v6_t2 obj 0.9853243655751314
 x188_v6_t2 one_v6 1.0
 x188_v6_t2 teammax_t2 1.0
 x188_v6_t2 teammin_t2 -1.0
 x188_v6_t2 slots_t2 -1.0
 x188_v6_t2 window_x188 1.0
 x189_v6_t2 obj 0.9533050362660642
 x189_v6_t2 one_v6 1.0
 x189_v6_t2 teammax_t2 1.0
 x189_v6_t2 teammin_t2 -1.0
 x189_v6_t2 slots_t2 -1.0
 x189_v6_t2 window_x189 1.0
 x190_v6_t2 obj 0.9938597915531385
 x190_v6_t2 one_v6 1.0
 x190_v6_t2 teammax_t2 1.0
 x190_v6_t2 teammin_t2 -1.0
 x190_v6_t2 slots_t2 -1.0
 x190_v6_t2 window_x190 1.0
 x191_v6_t2 obj 0.9828692077168037
 x191_v6_t2 one_v6 1.0
 x191_v6_t2 teammax_t2 1.0
 x191_v6_t2 teammin_t2 -1.0
 x191_v6_t2 slots_t2 -1.0
 x191_v6_t2 window_x191 1.0
 x192_v6_t2 obj 0.8490861679705962
 x192_v6_t2 one_v6 1.0
 x192_v6_t2 teammax_t2 1.0
 x192_v6_t2 teammin_t2 -1.0
 x192_v6_t2 slots_t2 -1.0
 x192_v6_t2 window_x192 1.0
 x193_v6_t2 obj 1.0142479617640845
 x193_v6_t2 one_v6 1.0
 x193_v6_t2 teammax_t2 1.0
 x193_v6_t2 teammin_t2 -1.0
 x193_v6_t2 slots_t2 -1.0
 x193_v6_t2 window_x193 1.0
 x194_v7_t2 obj 0.7392267753350424
 x194_v7_t2 one_v7 1.0
 x194_v7_t2 teammax_t2 1.0
 x194_v7_t2 teammin_t2 -1.0
 x194_v7_t2 slots_t2 -1.0
 x194_v7_t2 window_x194 1.0
 x195_v7_t2 obj 0.7598403593459124
 x195_v7_t2 one_v7 1.0
 x195_v7_t2 teammax_t2 1.0
 x195_v7_t2 teammin_t2 -1.0
 x195_v7_t2 slots_t2 -1.0
 x195_v7_t2 window_x195 1.0
 x196_v7_t2 obj 0.7519544383898336
 x196_v7_t2 one_v7 1.0
 x196_v7_t2 teammax_t2 1.0
 x196_v7_t2 teammin_t2 -1.0
 x196_v7_t2 slots_t2 -1.0
 x196_v7_t2 window_x196 1.0
 x197_v7_t2 obj 0.7471743874679949
 x197_v7_t2 one_v7 1.0
 x197_v7_t2 teammax_t2 1.0
 x197_v7_t2 teammin_t2 -1.0
 x197_v7_t2 slots_t2 -1.0
 x197_v7_t2 window_x197 1.0
 x198_v7_t2 obj 0.7415230584158072
 x198_v7_t2 one_v7 1.0
 x198_v7_t2 teammax_t2 1.0
 x198_v7_t2 teammin_t2 -1.0
 x198_v7_t2 slots_t2 -1.0
 x198_v7_t2 window_x198 1.0
 x199_v7_t2 obj 0.7806481744450326
 x199_v7_t2 one_v7 1.0
 x199_v7_t2 teammax_t2 1.0
 x199_v7_t2 teammin_t2 -1.0
 x199_v7_t2 slots_t2 -1.0
 x199_v7_t2 window_x199 1.0
 x200_v7_t2 obj 0.7810285329121692
 x200_v7_t2 one_v7 1.0
 x200_v7_t2 teammax_t2 1.0
 x200_v7_t2 teammin_t2 -1.0
 x200_v7_t2 slots_t2 -1.0
 x200_v7_t2 window_x200 1.0
 x201_v7_t2 obj 0.7768903229828137
 x201_v7_t2 one_v7 1.0
 x201_v7_t2 teammax_t2 1.0
 x201_v7_t2 teammin_t2 -1.0
 x201_v7_t2 slots_t2 -1.0
 x201_v7_t2 window_x201 1.0
 x202_v7_t2 obj 0.7734271760261633
 x202_v7_t2 one_v7 1.0
 x202_v7_t2 teammax_t2 1.0
 x202_v7_t2 teammin_t2 -1.0
 x202_v7_t2 slots_t2 -1.0
 x202_v7_t2 window_x202 1.0
 x203_v0_t3 obj 0.9822579457831191
 x203_v0_t3 one_v0 1.0
 x203_v0_t3 teammax_t3 1.0
 x203_v0_t3 teammin_t3 -1.0
 x203_v0_t3 slots_t3 -1.0
 x203_v0_t3 window_x203 1.0
 x204_v0_t3 obj 0.9201270389789056
 x204_v0_t3 one_v0 1.0
 x204_v0_t3 teammax_t3 1.0
 x204_v0_t3 teammin_t3 -1.0
 x204_v0_t3 slots_t3 -1.0
 x204_v0_t3 window_x204 1.0
 x205_v0_t3 obj 1.1305650667529696
 x205_v0_t3 one_v0 1.0
 x205_v0_t3 teammax_t3 1.0
 x205_v0_t3 teammin_t3 -1.0
 x205_v0_t3 slots_t3 -1.0
 x205_v0_t3 window_x205 1.0
 x206_v0_t3 obj 0.7935952526993684
 x206_v0_t3 one_v0 1.0
 x206_v0_t3 teammax_t3 1.0
 x206_v0_t3 teammin_t3 -1.0
 x206_v0_t3 slots_t3 -1.0
 x206_v0_t3 window_x206 1.0
 x207_v0_t3 obj 0.7885137899203932
 x207_v0_t3 one_v0 1.0
 x207_v0_t3 teammax_t3 1.0
 x207_v0_t3 teammin_t3 -1.0
 x207_v0_t3 slots_t3 -1.0
 x207_v0_t3 window_x207 1.0
 x208_v0_t3 obj 0.7742413127292668
 x208_v0_t3 one_v0 1.0
 x208_v0_t3 teammax_t3 1.0
 x208_v0_t3 teammin_t3 -1.0
 x208_v0_t3 slots_t3 -1.0
 x208_v0_t3 window_x208 1.0
 x209_v0_t3 obj 0.786044040579928
 x209_v0_t3 one_v0 1.0
 x209_v0_t3 teammax_t3 1.0
 x209_v0_t3 teammin_t3 -1.0
 x209_v0_t3 slots_t3 -1.0
 x209_v0_t3 window_x209 1.0
 x210_v0_t3 obj 0.7954229111589506
 x210_v0_t3 one_v0 1.0
 x210_v0_t3 teammax_t3 1.0
 x210_v0_t3 teammin_t3 -1.0
 x210_v0_t3 slots_t3 -1.0
 x210_v0_t3 window_x210 1.0
 x211_v1_t3 obj 0.7479113904286415
 x211_v1_t3 one_v1 1.0
 x211_v1_t3 teammax_t3 1.0
 x211_v1_t3 teammin_t3 -1.0
 x211_v1_t3 slots_t3 -1.0
 x211_v1_t3 window_x211 1.0
 x212_v1_t3 obj 0.7479113904286415
 x212_v1_t3 one_v1 1.0
 x212_v1_t3 teammax_t3 1.0
 x212_v1_t3 teammin_t3 -1.0
 x212_v1_t3 slots_t3 -1.0
 x212_v1_t3 window_x212 1.0
 x213_v1_t3 obj 0.7479113904286415
 x213_v1_t3 one_v1 1.0
 x213_v1_t3 teammax_t3 1.0
 x213_v1_t3 teammin_t3 -1.0
 x213_v1_t3 slots_t3 -1.0
 x213_v1_t3 window_x213 1.0
 x214_v1_t3 obj 0.7479113904286415
 x214_v1_t3 one_v1 1.0
 x214_v1_t3 teammax_t3 1.0
 x214_v1_t3 teammin_t3 -1.0
 x214_v1_t3 slots_t3 -1.0
 x214_v1_t3 window_x214 1.0
 x215_v1_t3 obj 0.7479113904286415
 x215_v1_t3 one_v1 1.0
 x215_v1_t3 teammax_t3 1.0
 x215_v1_t3 teammin_t3 -1.0
 x215_v1_t3 slots_t3 -1.0
 x215_v1_t3 window_x215 1.0
 x216_v1_t3 obj 0.7479113904286415
 x216_v1_t3 one_v1 1.0
 x216_v1_t3 teammax_t3 1.0
 x216_v1_t3 teammin_t3 -1.0
 x216_v1_t3 slots_t3 -1.0
 x216_v1_t3 window_x216 1.0
 x217_v1_t3 obj 0.7479113904286415
 x217_v1_t3 one_v1 1.0
 x217_v1_t3 teammax_t3 1.0
 x217_v1_t3 teammin_t3 -1.0
 x217_v1_t3 slots_t3 -1.0
 x217_v1_t3 window_x217 1.0
 x218_v1_t3 obj 0.7479113904286415
 x218_v1_t3 one_v1 1.0
 x218_v1_t3 teammax_t3 1.0
 x218_v1_t3 teammin_t3 -1.0
 x218_v1_t3 slots_t3 -1.0
 x218_v1_t3 window_x218 1.0
 x219_v2_t3 obj 0.7541924101492081
 x219_v2_t3 one_v2 1.0
 x219_v2_t3 teammax_t3 1.0
 x219_v2_t3 teammin_t3 -1.0
 x219_v2_t3 slots_t3 -1.0
 x219_v2_t3 window_x219 1.0
 x220_v2_t3 obj 0.6158981907578827
 x220_v2_t3 one_v2 1.0
 x220_v2_t3 teammax_t3 1.0
 x220_v2_t3 teammin_t3 -1.0
 x220_v2_t3 slots_t3 -1.0
 x220_v2_t3 window_x220 1.0
 x221_v2_t3 obj 0.6187773731664676
 x221_v2_t3 one_v2 1.0
 x221_v2_t3 teammax_t3 1.0
 x221_v2_t3 teammin_t3 -1.0
 x221_v2_t3 slots_t3 -1.0
 x221_v2_t3 window_x221 1.0
 x222_v2_t3 obj 0.7832096246761725
 x222_v2_t3 one_v2 1.0
 x222_v2_t3 teammax_t3 1.0
 x222_v2_t3 teammin_t3 -1.0
 x222_v2_t3 slots_t3 -1.0
 x222_v2_t3 window_x222 1.0
 x223_v2_t3 obj 0.7728030103288842
 x223_v2_t3 one_v2 1.0
 x223_v2_t3 teammax_t3 1.0
 x223_v2_t3 teammin_t3 -1.0
 x223_v2_t3 slots_t3 -1.0
 x223_v2_t3 window_x223 1.0
 x224_v2_t3 obj 0.6842062892209182
 x224_v2_t3 one_v2 1.0
 x224_v2_t3 teammax_t3 1.0
 x224_v2_t3 teammin_t3 -1.0
 x224_v2_t3 slots_t3 -1.0
 x224_v2_t3 window_x224 1.0
 x225_v2_t3 obj 0.7698367520043707
 x225_v2_t3 one_v2 1.0
 x225_v2_t3 teammax_t3 1.0
 x225_v2_t3 teammin_t3 -1.0
 x225_v2_t3 slots_t3 -1.0
 x225_v2_t3 window_x225 1.0
 x226_v2_t3 obj 0.7473718542738877
 x226_v2_t3 one_v2 1.0
 x226_v2_t3 teammax_t3 1.0
 x226_v2_t3 teammin_t3 -1.0
 x226_v2_t3 slots_t3 -1.0
 x226_v2_t3 window_x226 1.0
 x227_v2_t3 obj 0.7447873710212005
 x227_v2_t3 one_v2 1.0
 x227_v2_t3 teammax_t3 1.0
 x227_v2_t3 teammin_t3 -1.0
 x227_v2_t3 slots_t3 -1.0
 x227_v2_t3 window_x227 1.0
 x228_v2_t3 obj 0.7407225607097842
 x228_v2_t3 one_v2 1.0
 x228_v2_t3 teammax_t3 1.0
 x228_v2_t3 teammin_t3 -1.0
 x228_v2_t3 slots_t3 -1.0
 x228_v2_t3 window_x228 1.0
 x229_v2_t3 obj 0.7981325192115961
 x229_v2_t3 one_v2 1.0
 x229_v2_t3 teammax_t3 1.0
 x229_v2_t3 teammin_t3 -1.0
 x229_v2_t3 slots_t3 -1.0
 x229_v2_t3 window_x229 1.0
 x230_v3_t3 obj 1.5253014905029652
 x230_v3_t3 one_v3 1.0
 x230_v3_t3 teammax_t3 1.0
 x230_v3_t3 teammin_t3 -1.0
 x230_v3_t3 slots_t3 -1.0
 x230_v3_t3 window_x230 1.0
 x231_v3_t3 obj 0.5902155011705696
 x231_v3_t3 one_v3 1.0
 x231_v3_t3 teammax_t3 1.0
 x231_v3_t3 teammin_t3 -1.0
 x231_v3_t3 slots_t3 -1.0
 x231_v3_t3 window_x231 1.0
 x232_v3_t3 obj 0.6938179853432427
 x232_v3_t3 one_v3 1.0
 x232_v3_t3 teammax_t3 1.0
 x232_v3_t3 teammin_t3 -1.0
 x232_v3_t3 slots_t3 -1.0
 x232_v3_t3 window_x232 1.0
 x233_v3_t3 obj 1.5253014905029652
 x233_v3_t3 one_v3 1.0
 x233_v3_t3 teammax_t3 1.0
 x233_v3_t3 teammin_t3 -1.0
 x233_v3_t3 slots_t3 -1.0
 x233_v3_t3 window_x233 1.0
 x234_v3_t3 obj 1.5253014905029652
 x234_v3_t3 one_v3 1.0
 x234_v3_t3 teammax_t3 1.0
 x234_v3_t3 teammin_t3 -1.0
 x234_v3_t3 slots_t3 -1.0
 x234_v3_t3 window_x234 1.0
 x235_v3_t3 obj 1.5253014905029652
 x235_v3_t3 one_v3 1.0
 x235_v3_t3 teammax_t3 1.0
 x235_v3_t3 teammin_t3 -1.0
 x235_v3_t3 slots_t3 -1.0
 x235_v3_t3 window_x235 1.0
 x236_v3_t3 obj 1.5253014905029652
 x236_v3_t3 one_v3 1.0
 x236_v3_t3 teammax_t3 1.0
 x236_v3_t3 teammin_t3 -1.0
 x236_v3_t3 slots_t3 -1.0
 x236_v3_t3 window_x236 1.0
 x237_v3_t3 obj 1.5253014905029652
 x237_v3_t3 one_v3 1.0
 x237_v3_t3 teammax_t3 1.0
 x237_v3_t3 teammin_t3 -1.0
 x237_v3_t3 slots_t3 -1.0
 x237_v3_t3 window_x237 1.0
 x238_v3_t3 obj 1.5253014905029652
 x238_v3_t3 one_v3 1.0
 x238_v3_t3 teammax_t3 1.0
 x238_v3_t3 teammin_t3 -1.0
 x238_v3_t3 slots_t3 -1.0
 x238_v3_t3 window_x238 1.0
 x239_v4_t3 obj 0.4561907240390269
 x239_v4_t3 one_v4 1.0
 x239_v4_t3 teammax_t3 1.0
 x239_v4_t3 teammin_t3 -1.0
 x239_v4_t3 slots_t3 -1.0
 x239_v4_t3 window_x239 1.0
 x240_v4_t3 obj 0.4474618989419799
 x240_v4_t3 one_v4 1.0
 x240_v4_t3 teammax_t3 1.0
 x240_v4_t3 teammin_t3 -1.0
 x240_v4_t3 slots_t3 -1.0
 x240_v4_t3 window_x240 1.0
 x241_v4_t3 obj 0.5752244752151665
 x241_v4_t3 one_v4 1.0
 x241_v4_t3 teammax_t3 1.0
 x241_v4_t3 teammin_t3 -1.0
 x241_v4_t3 slots_t3 -1.0
 x241_v4_t3 window_x241 1.0
 x242_v4_t3 obj 0.44864987082572483
 x242_v4_t3 one_v4 1.0
 x242_v4_t3 teammax_t3 1.0
 x242_v4_t3 teammin_t3 -1.0
 x242_v4_t3 slots_t3 -1.0
 x242_v4_t3 window_x242 1.0
 x243_v4_t3 obj 0.45642170222965
 x243_v4_t3 one_v4 1.0
 x243_v4_t3 teammax_t3 1.0
 x243_v4_t3 teammin_t3 -1.0
 x243_v4_t3 slots_t3 -1.0
 x243_v4_t3 window_x243 1.0
 x244_v4_t3 obj 0.45685559310822194
 x244_v4_t3 one_v4 1.0
 x244_v4_t3 teammax_t3 1.0
 x244_v4_t3 teammin_t3 -1.0
 x244_v4_t3 slots_t3 -1.0
 x244_v4_t3 window_x244 1.0
 x245_v4_t3 obj 0.45611314565418715
 x245_v4_t3 one_v4 1.0
 x245_v4_t3 teammax_t3 1.0
 x245_v4_t3 teammin_t3 -1.0
 x245_v4_t3 slots_t3 -1.0
 x245_v4_t3 window_x245 1.0
 x246_v4_t3 obj 0.45655268528312337
 x246_v4_t3 one_v4 1.0
 x246_v4_t3 teammax_t3 1.0
 x246_v4_t3 teammin_t3 -1.0
 x246_v4_t3 slots_t3 -1.0
 x246_v4_t3 window_x246 1.0
 x247_v4_t3 obj 0.45774439856565674
 x247_v4_t3 one_v4 1.0
 x247_v4_t3 teammax_t3 1.0
 x247_v4_t3 teammin_t3 -1.0
 x247_v4_t3 slots_t3 -1.0
 x247_v4_t3 window_x247 1.0
 x248_v5_t3 obj 0.7266270201009244
 x248_v5_t3 one_v5 1.0
 x248_v5_t3 teammax_t3 1.0
 x248_v5_t3 teammin_t3 -1.0
 x248_v5_t3 slots_t3 -1.0
 x248_v5_t3 window_x248 1.0
 x249_v5_t3 obj 0.7864423507421451
 x249_v5_t3 one_v5 1.0
 x249_v5_t3 teammax_t3 1.0
 x249_v5_t3 teammin_t3 -1.0
 x249_v5_t3 slots_t3 -1.0
 x249_v5_t3 window_x249 1.0
 x250_v5_t3 obj 0.738871662956413
 x250_v5_t3 one_v5 1.0
 x250_v5_t3 teammax_t3 1.0
 x250_v5_t3 teammin_t3 -1.0
 x250_v5_t3 slots_t3 -1.0
 x250_v5_t3 window_x250 1.0
 x251_v5_t3 obj 0.7269251436523103
 x251_v5_t3 one_v5 1.0
 x251_v5_t3 teammax_t3 1.0
 x251_v5_t3 teammin_t3 -1.0
 x251_v5_t3 slots_t3 -1.0
 x251_v5_t3 window_x251 1.0
 x252_v5_t3 obj 0.7182824907914818
 x252_v5_t3 one_v5 1.0
 x252_v5_t3 teammax_t3 1.0
 x252_v5_t3 teammin_t3 -1.0
 x252_v5_t3 slots_t3 -1.0
 x252_v5_t3 window_x252 1.0
 x253_v5_t3 obj 0.7198298614940646
 x253_v5_t3 one_v5 1.0
 x253_v5_t3 teammax_t3 1.0
 x253_v5_t3 teammin_t3 -1.0
 x253_v5_t3 slots_t3 -1.0
 x253_v5_t3 window_x253 1.0
 x254_v5_t3 obj 0.7150889683912703
 x254_v5_t3 one_v5 1.0
 x254_v5_t3 teammax_t3 1.0
 x254_v5_t3 teammin_t3 -1.0
 x254_v5_t3 slots_t3 -1.0
 x254_v5_t3 window_x254 1.0
 x255_v5_t3 obj 0.7492255890990496
 x255_v5_t3 one_v5 1.0
 x255_v5_t3 teammax_t3 1.0
 x255_v5_t3 teammin_t3 -1.0
 x255_v5_t3 slots_t3 -1.0
 x255_v5_t3 window_x255 1.0
 x256_v5_t3 obj 0.7366425157168085
 x256_v5_t3 one_v5 1.0
 x256_v5_t3 teammax_t3 1.0
 x256_v5_t3 teammin_t3 -1.0
 x256_v5_t3 slots_t3 -1.0
 x256_v5_t3 window_x256 1.0
 x257_v6_t3 obj 0.8151648450573501
 x257_v6_t3 one_v6 1.0
 x257_v6_t3 teammax_t3 1.0
 x257_v6_t3 teammin_t3 -1.0
 x257_v6_t3 slots_t3 -1.0
 x257_v6_t3 window_x257 1.0
 x258_v6_t3 obj 1.1367149780857286
 x258_v6_t3 one_v6 1.0
 x258_v6_t3 teammax_t3 1.0
 x258_v6_t3 teammin_t3 -1.0
 x258_v6_t3 slots_t3 -1.0
 x258_v6_t3 window_x258 1.0
 x259_v6_t3 obj 0.818370441417366
 x259_v6_t3 one_v6 1.0
 x259_v6_t3 teammax_t3 1.0
 x259_v6_t3 teammin_t3 -1.0
 x259_v6_t3 slots_t3 -1.0
 x259_v6_t3 window_x259 1.0
 x260_v6_t3 obj 0.8517521801622324
 x260_v6_t3 one_v6 1.0
 x260_v6_t3 teammax_t3 1.0
 x260_v6_t3 teammin_t3 -1.0
 x260_v6_t3 slots_t3 -1.0
 x260_v6_t3 window_x260 1.0
 x261_v6_t3 obj 0.8469670871618659
 x261_v6_t3 one_v6 1.0
 x261_v6_t3 teammax_t3 1.0
 x261_v6_t3 teammin_t3 -1.0
 x261_v6_t3 slots_t3 -1.0
 x261_v6_t3 window_x261 1.0
 x262_v6_t3 obj 0.8404190500395838
 x262_v6_t3 one_v6 1.0
 x262_v6_t3 teammax_t3 1.0
 x262_v6_t3 teammin_t3 -1.0
 x262_v6_t3 slots_t3 -1.0
 x262_v6_t3 window_x262 1.0
 x263_v6_t3 obj 0.8197240748393801
 x263_v6_t3 one_v6 1.0
 x263_v6_t3 teammax_t3 1.0
 x263_v6_t3 teammin_t3 -1.0
 x263_v6_t3 slots_t3 -1.0
 x263_v6_t3 window_x263 1.0
 x264_v6_t3 obj 0.8114755392006892
 x264_v6_t3 one_v6 1.0
 x264_v6_t3 teammax_t3 1.0
 x264_v6_t3 teammin_t3 -1.0
 x264_v6_t3 slots_t3 -1.0
 x264_v6_t3 window_x264 1.0
 x265_v7_t3 obj 0.6931810278912758
 x265_v7_t3 one_v7 1.0
 x265_v7_t3 teammax_t3 1.0
 x265_v7_t3 teammin_t3 -1.0
 x265_v7_t3 slots_t3 -1.0
 x265_v7_t3 window_x265 1.0
 x266_v7_t3 obj 0.6875697510610568
 x266_v7_t3 one_v7 1.0
 x266_v7_t3 teammax_t3 1.0
 x266_v7_t3 teammin_t3 -1.0
 x266_v7_t3 slots_t3 -1.0
 x266_v7_t3 window_x266 1.0
 x267_v7_t3 obj 0.6907075672519307
 x267_v7_t3 one_v7 1.0
 x267_v7_t3 teammax_t3 1.0
 x267_v7_t3 teammin_t3 -1.0
 x267_v7_t3 slots_t3 -1.0
 x267_v7_t3 window_x267 1.0
 x268_v7_t3 obj 0.7153860425205643
 x268_v7_t3 one_v7 1.0
 x268_v7_t3 teammax_t3 1.0
 x268_v7_t3 teammin_t3 -1.0
 x268_v7_t3 slots_t3 -1.0
 x268_v7_t3 window_x268 1.0
 x269_v7_t3 obj 0.7066701100616096
 x269_v7_t3 one_v7 1.0
 x269_v7_t3 teammax_t3 1.0
 x269_v7_t3 teammin_t3 -1.0
 x269_v7_t3 slots_t3 -1.0
 x269_v7_t3 window_x269 1.0
 x270_v7_t3 obj 0.6896138089556383
 x270_v7_t3 one_v7 1.0
 x270_v7_t3 teammax_t3 1.0
 x270_v7_t3 teammin_t3 -1.0
 x270_v7_t3 slots_t3 -1.0
 x270_v7_t3 window_x270 1.0
 x271_v7_t3 obj 0.6814670385825204
 x271_v7_t3 one_v7 1.0
 x271_v7_t3 teammax_t3 1.0
 x271_v7_t3 teammin_t3 -1.0
 x271_v7_t3 slots_t3 -1.0
 x271_v7_t3 window_x271 1.0
 x272_v7_t3 obj 0.7169181796456269
 x272_v7_t3 one_v7 1.0
 x272_v7_t3 teammax_t3 1.0
 x272_v7_t3 teammin_t3 -1.0
 x272_v7_t3 slots_t3 -1.0
 x272_v7_t3 window_x272 1.0
 x273_v7_t3 obj 0.7127112340341833
 x273_v7_t3 one_v7 1.0
 x273_v7_t3 teammax_t3 1.0
 x273_v7_t3 teammin_t3 -1.0
 x273_v7_t3 slots_t3 -1.0
 x273_v7_t3 window_x273 1.0
 x274_v0_t0 obj 0.5980312122019
 x274_v0_t0 one_v0 1.0
 x274_v0_t0 teammax_t0 1.0
 x274_v0_t0 teammin_t0 -1.0
 x274_v0_t0 slots_t0 -1.0
 x274_v0_t0 window_x274 1.0
 x275_v0_t0 obj 0.5980312122019
 x275_v0_t0 one_v0 1.0
 x275_v0_t0 teammax_t0 1.0
 x275_v0_t0 teammin_t0 -1.0
 x275_v0_t0 slots_t0 -1.0
 x275_v0_t0 window_x275 1.0
 x276_v0_t0 obj 0.5980312122019
 x276_v0_t0 one_v0 1.0
 x276_v0_t0 teammax_t0 1.0
 x276_v0_t0 teammin_t0 -1.0
 x276_v0_t0 slots_t0 -1.0
 x276_v0_t0 window_x276 1.0
 x277_v0_t0 obj 0.5980312122019
 x277_v0_t0 one_v0 1.0
 x277_v0_t0 teammax_t0 1.0
 x277_v0_t0 teammin_t0 -1.0
 x277_v0_t0 slots_t0 -1.0
 x277_v0_t0 window_x277 1.0
 x278_v0_t0 obj 0.5980312122019
 x278_v0_t0 one_v0 1.0
 x278_v0_t0 teammax_t0 1.0
 x278_v0_t0 teammin_t0 -1.0
 x278_v0_t0 slots_t0 -1.0
 x278_v0_t0 window_x278 1.0
 x279_v1_t0 obj 0.5070977816534874
 x279_v1_t0 one_v1 1.0
 x279_v1_t0 teammax_t0 1.0
 x279_v1_t0 teammin_t0 -1.0
 x279_v1_t0 slots_t0 -1.0
 x279_v1_t0 window_x279 1.0
 x280_v1_t0 obj 0.5070977816534874
 x280_v1_t0 one_v1 1.0
 x280_v1_t0 teammax_t0 1.0
 x280_v1_t0 teammin_t0 -1.0
 x280_v1_t0 slots_t0 -1.0
 x280_v1_t0 window_x280 1.0
 x281_v1_t0 obj 0.5070977816534874
 x281_v1_t0 one_v1 1.0
 x281_v1_t0 teammax_t0 1.0
 x281_v1_t0 teammin_t0 -1.0
 x281_v1_t0 slots_t0 -1.0
 x281_v1_t0 window_x281 1.0
 x282_v1_t0 obj 0.5070977816534874
 x282_v1_t0 one_v1 1.0
 x282_v1_t0 teammax_t0 1.0
 x282_v1_t0 teammin_t0 -1.0
 x282_v1_t0 slots_t0 -1.0
 x282_v1_t0 window_x282 1.0
 x283_v1_t0 obj 0.5070977816534874
 x283_v1_t0 one_v1 1.0
 x283_v1_t0 teammax_t0 1.0
 x283_v1_t0 teammin_t0 -1.0
 x283_v1_t0 slots_t0 -1.0
 x283_v1_t0 window_x283 1.0
 x284_v2_t0 obj 0.5918235605433264
 x284_v2_t0 one_v2 1.0
 x284_v2_t0 teammax_t0 1.0
 x284_v2_t0 teammin_t0 -1.0
 x284_v2_t0 slots_t0 -1.0
 x284_v2_t0 window_x284 1.0
 x285_v2_t0 obj 0.6327316865329593
 x285_v2_t0 one_v2 1.0
 x285_v2_t0 teammax_t0 1.0
 x285_v2_t0 teammin_t0 -1.0
 x285_v2_t0 slots_t0 -1.0
 x285_v2_t0 window_x285 1.0
 x286_v2_t0 obj 0.5954785136166059
 x286_v2_t0 one_v2 1.0
 x286_v2_t0 teammax_t0 1.0
 x286_v2_t0 teammin_t0 -1.0
 x286_v2_t0 slots_t0 -1.0
 x286_v2_t0 window_x286 1.0
 x287_v2_t0 obj 0.6363866396062389
 x287_v2_t0 one_v2 1.0
 x287_v2_t0 teammax_t0 1.0
 x287_v2_t0 teammin_t0 -1.0
 x287_v2_t0 slots_t0 -1.0
 x287_v2_t0 window_x287 1.0
 x288_v2_t0 obj 0.6327316865329593
 x288_v2_t0 one_v2 1.0
 x288_v2_t0 teammax_t0 1.0
 x288_v2_t0 teammin_t0 -1.0
 x288_v2_t0 slots_t0 -1.0
 x288_v2_t0 window_x288 1.0
 x289_v3_t0 obj 0.5857959598107414
 x289_v3_t0 one_v3 1.0
 x289_v3_t0 teammax_t0 1.0
 x289_v3_t0 teammin_t0 -1.0
 x289_v3_t0 slots_t0 -1.0
 x289_v3_t0 window_x289 1.0
 x290_v3_t0 obj 0.5857959598107414
 x290_v3_t0 one_v3 1.0
 x290_v3_t0 teammax_t0 1.0
 x290_v3_t0 teammin_t0 -1.0
 x290_v3_t0 slots_t0 -1.0
 x290_v3_t0 window_x290 1.0
 x291_v3_t0 obj 0.5857959598107414
 x291_v3_t0 one_v3 1.0
 x291_v3_t0 teammax_t0 1.0
 x291_v3_t0 teammin_t0 -1.0
 x291_v3_t0 slots_t0 -1.0
 x291_v3_t0 window_x291 1.0
 x292_v3_t0 obj 0.5857959598107414
 x292_v3_t0 one_v3 1.0
 x292_v3_t0 teammax_t0 1.0
 x292_v3_t0 teammin_t0 -1.0
 x292_v3_t0 slots_t0 -1.0
 x292_v3_t0 window_x292 1.0
 x293_v3_t0 obj 0.5857959598107414
 x293_v3_t0 one_v3 1.0
 x293_v3_t0 teammax_t0 1.0
 x293_v3_t0 teammin_t0 -1.0
 x293_v3_t0 slots_t0 -1.0
 x293_v3_t0 window_x293 1.0
 x294_v4_t0 obj 0.47031609442317296
 x294_v4_t0 one_v4 1.0
 x294_v4_t0 teammax_t0 1.0
 x294_v4_t0 teammin_t0 -1.0
 x294_v4_t0 slots_t0 -1.0
 x294_v4_t0 window_x294 1.0
 x295_v4_t0 obj 0.47031609442317296
 x295_v4_t0 one_v4 1.0
 x295_v4_t0 teammax_t0 1.0
 x295_v4_t0 teammin_t0 -1.0
 x295_v4_t0 slots_t0 -1.0
 x295_v4_t0 window_x295 1.0
 x296_v4_t0 obj 0.47031609442317296
 x296_v4_t0 one_v4 1.0
 x296_v4_t0 teammax_t0 1.0
 x296_v4_t0 teammin_t0 -1.0
 x296_v4_t0 slots_t0 -1.0
 x296_v4_t0 window_x296 1.0
 x297_v4_t0 obj 0.47031609442317296
 x297_v4_t0 one_v4 1.0
 x297_v4_t0 teammax_t0 1.0
 x297_v4_t0 teammin_t0 -1.0
 x297_v4_t0 slots_t0 -1.0
 x297_v4_t0 window_x297 1.0
 x298_v4_t0 obj 0.47031609442317296
 x298_v4_t0 one_v4 1.0
 x298_v4_t0 teammax_t0 1.0
 x298_v4_t0 teammin_t0 -1.0
 x298_v4_t0 slots_t0 -1.0
 x298_v4_t0 window_x298 1.0
 x299_v5_t0 obj 0.5190376996952669
 x299_v5_t0 one_v5 1.0
 x299_v5_t0 teammax_t0 1.0
 x299_v5_t0 teammin_t0 -1.0
 x299_v5_t0 slots_t0 -1.0
 x299_v5_t0 window_x299 1.0
 x300_v5_t0 obj 0.5190376996952669
 x300_v5_t0 one_v5 1.0
 x300_v5_t0 teammax_t0 1.0
 x300_v5_t0 teammin_t0 -1.0
 x300_v5_t0 slots_t0 -1.0
 x300_v5_t0 window_x300 1.0
 x301_v5_t0 obj 0.5190376996952669
 x301_v5_t0 one_v5 1.0
 x301_v5_t0 teammax_t0 1.0
 x301_v5_t0 teammin_t0 -1.0
 x301_v5_t0 slots_t0 -1.0
 x301_v5_t0 window_x301 1.0
 x302_v5_t0 obj 0.5190376996952669
 x302_v5_t0 one_v5 1.0
 x302_v5_t0 teammax_t0 1.0
 x302_v5_t0 teammin_t0 -1.0
 x302_v5_t0 slots_t0 -1.0
 x302_v5_t0 window_x302 1.0
 x303_v5_t0 obj 0.5190376996952669
 x303_v5_t0 one_v5 1.0
 x303_v5_t0 teammax_t0 1.0
 x303_v5_t0 teammin_t0 -1.0
 x303_v5_t0 slots_t0 -1.0
 x303_v5_t0 window_x303 1.0
 x304_v6_t0 obj 0.5628300626285704
 x304_v6_t0 one_v6 1.0
 x304_v6_t0 teammax_t0 1.0
 x304_v6_t0 teammin_t0 -1.0
 x304_v6_t0 slots_t0 -1.0
 x304_v6_t0 window_x304 1.0
 x305_v6_t0 obj 0.5610903396167579
 x305_v6_t0 one_v6 1.0
 x305_v6_t0 teammax_t0 1.0
 x305_v6_t0 teammin_t0 -1.0
 x305_v6_t0 slots_t0 -1.0
 x305_v6_t0 window_x305 1.0
 x306_v6_t0 obj 0.5664860990270819
 x306_v6_t0 one_v6 1.0
 x306_v6_t0 teammax_t0 1.0
 x306_v6_t0 teammin_t0 -1.0
 x306_v6_t0 slots_t0 -1.0
 x306_v6_t0 window_x306 1.0
 x307_v6_t0 obj 0.5675676704640032
 x307_v6_t0 one_v6 1.0
 x307_v6_t0 teammax_t0 1.0
 x307_v6_t0 teammin_t0 -1.0
 x307_v6_t0 slots_t0 -1.0
 x307_v6_t0 window_x307 1.0
 x308_v6_t0 obj 0.5647463760152694
 x308_v6_t0 one_v6 1.0
 x308_v6_t0 teammax_t0 1.0
 x308_v6_t0 teammin_t0 -1.0
 x308_v6_t0 slots_t0 -1.0
 x308_v6_t0 window_x308 1.0
 x309_v7_t0 obj 0.5651038937967334
 x309_v7_t0 one_v7 1.0
 x309_v7_t0 teammax_t0 1.0
 x309_v7_t0 teammin_t0 -1.0
 x309_v7_t0 slots_t0 -1.0
 x309_v7_t0 window_x309 1.0
 x310_v7_t0 obj 0.5651038937967334
 x310_v7_t0 one_v7 1.0
 x310_v7_t0 teammax_t0 1.0
 x310_v7_t0 teammin_t0 -1.0
 x310_v7_t0 slots_t0 -1.0
 x310_v7_t0 window_x310 1.0
 x311_v7_t0 obj 0.5651038937967334
 x311_v7_t0 one_v7 1.0
 x311_v7_t0 teammax_t0 1.0
 x311_v7_t0 teammin_t0 -1.0
 x311_v7_t0 slots_t0 -1.0
 x311_v7_t0 window_x311 1.0
 x312_v7_t0 obj 0.5651038937967334
 x312_v7_t0 one_v7 1.0
 x312_v7_t0 teammax_t0 1.0
 x312_v7_t0 teammin_t0 -1.0
 x312_v7_t0 slots_t0 -1.0
 x312_v7_t0 window_x312 1.0
 x313_v7_t0 obj 0.5651038937967334
 x313_v7_t0 one_v7 1.0
 x313_v7_t0 teammax_t0 1.0
 x313_v7_t0 teammin_t0 -1.0
 x313_v7_t0 slots_t0 -1.0
 x313_v7_t0 window_x313 1.0
 x314_v0_t1 obj 0.9691899936213864
 x314_v0_t1 one_v0 1.0
 x314_v0_t1 teammax_t1 1.0
 x314_v0_t1 teammin_t1 -1.0
 x314_v0_t1 slots_t1 -1.0
 x314_v0_t1 window_x314 1.0
 x315_v0_t1 obj 0.9691899936213864
 x315_v0_t1 one_v0 1.0
 x315_v0_t1 teammax_t1 1.0
 x315_v0_t1 teammin_t1 -1.0
 x315_v0_t1 slots_t1 -1.0
 x315_v0_t1 window_x315 1.0
 x316_v0_t1 obj 0.9691899936213864
 x316_v0_t1 one_v0 1.0
 x316_v0_t1 teammax_t1 1.0
 x316_v0_t1 teammin_t1 -1.0
 x316_v0_t1 slots_t1 -1.0
 x316_v0_t1 window_x316 1.0
 x317_v0_t1 obj 0.9691899936213864
 x317_v0_t1 one_v0 1.0
 x317_v0_t1 teammax_t1 1.0
 x317_v0_t1 teammin_t1 -1.0
 x317_v0_t1 slots_t1 -1.0
 x317_v0_t1 window_x317 1.0
 x318_v0_t1 obj 0.9691899936213864
 x318_v0_t1 one_v0 1.0
 x318_v0_t1 teammax_t1 1.0
 x318_v0_t1 teammin_t1 -1.0
 x318_v0_t1 slots_t1 -1.0
 x318_v0_t1 window_x318 1.0
 x319_v1_t1 obj 0.5922976668951626
 x319_v1_t1 one_v1 1.0
 x319_v1_t1 teammax_t1 1.0
 x319_v1_t1 teammin_t1 -1.0
 x319_v1_t1 slots_t1 -1.0
 x319_v1_t1 window_x319 1.0
 x320_v1_t1 obj 0.5922976668951626
 x320_v1_t1 one_v1 1.0
 x320_v1_t1 teammax_t1 1.0
 x320_v1_t1 teammin_t1 -1.0
 x320_v1_t1 slots_t1 -1.0
 x320_v1_t1 window_x320 1.0
 x321_v1_t1 obj 0.5922976668951626
 x321_v1_t1 one_v1 1.0
 x321_v1_t1 teammax_t1 1.0
 x321_v1_t1 teammin_t1 -1.0
 x321_v1_t1 slots_t1 -1.0
 x321_v1_t1 window_x321 1.0
 x322_v1_t1 obj 0.5922976668951626
 x322_v1_t1 one_v1 1.0
 x322_v1_t1 teammax_t1 1.0
 x322_v1_t1 teammin_t1 -1.0
 x322_v1_t1 slots_t1 -1.0
 x322_v1_t1 window_x322 1.0
 x323_v1_t1 obj 0.5922976668951626
 x323_v1_t1 one_v1 1.0
 x323_v1_t1 teammax_t1 1.0
 x323_v1_t1 teammin_t1 -1.0
 x323_v1_t1 slots_t1 -1.0
 x323_v1_t1 window_x323 1.0
 x324_v2_t1 obj 0.630513883841279
 x324_v2_t1 one_v2 1.0
 x324_v2_t1 teammax_t1 1.0
 x324_v2_t1 teammin_t1 -1.0
 x324_v2_t1 slots_t1 -1.0
 x324_v2_t1 window_x324 1.0
 x325_v2_t1 obj 0.6714220098309122
 x325_v2_t1 one_v2 1.0
 x325_v2_t1 teammax_t1 1.0
 x325_v2_t1 teammin_t1 -1.0
 x325_v2_t1 slots_t1 -1.0
 x325_v2_t1 window_x325 1.0
 x326_v2_t1 obj 0.6714220098309122
 x326_v2_t1 one_v2 1.0
 x326_v2_t1 teammax_t1 1.0
 x326_v2_t1 teammin_t1 -1.0
 x326_v2_t1 slots_t1 -1.0
 x326_v2_t1 window_x326 1.0
 x327_v2_t1 obj 0.6424952743436906
 x327_v2_t1 one_v2 1.0
 x327_v2_t1 teammax_t1 1.0
 x327_v2_t1 teammin_t1 -1.0
 x327_v2_t1 slots_t1 -1.0
 x327_v2_t1 window_x327 1.0
 x328_v2_t1 obj 0.630513883841279
 x328_v2_t1 one_v2 1.0
 x328_v2_t1 teammax_t1 1.0
 x328_v2_t1 teammin_t1 -1.0
 x328_v2_t1 slots_t1 -1.0
 x328_v2_t1 window_x328 1.0
 x329_v3_t1 obj 0.62456304503017
 x329_v3_t1 one_v3 1.0
 x329_v3_t1 teammax_t1 1.0
 x329_v3_t1 teammin_t1 -1.0
 x329_v3_t1 slots_t1 -1.0
 x329_v3_t1 window_x329 1.0
 x330_v3_t1 obj 0.62456304503017
 x330_v3_t1 one_v3 1.0
 x330_v3_t1 teammax_t1 1.0
 x330_v3_t1 teammin_t1 -1.0
 x330_v3_t1 slots_t1 -1.0
 x330_v3_t1 window_x330 1.0
 x331_v3_t1 obj 0.62456304503017
 x331_v3_t1 one_v3 1.0
 x331_v3_t1 teammax_t1 1.0
 x331_v3_t1 teammin_t1 -1.0
 x331_v3_t1 slots_t1 -1.0
 x331_v3_t1 window_x331 1.0
 x332_v3_t1 obj 0.62456304503017
 x332_v3_t1 one_v3 1.0
 x332_v3_t1 teammax_t1 1.0
 x332_v3_t1 teammin_t1 -1.0
 x332_v3_t1 slots_t1 -1.0
 x332_v3_t1 window_x332 1.0
 x333_v3_t1 obj 0.62456304503017
 x333_v3_t1 one_v3 1.0
 x333_v3_t1 teammax_t1 1.0
 x333_v3_t1 teammin_t1 -1.0
 x333_v3_t1 slots_t1 -1.0
 x333_v3_t1 window_x333 1.0
 x334_v4_t1 obj 0.5089667351728028
 x334_v4_t1 one_v4 1.0
 x334_v4_t1 teammax_t1 1.0
 x334_v4_t1 teammin_t1 -1.0
 x334_v4_t1 slots_t1 -1.0
 x334_v4_t1 window_x334 1.0
 x335_v4_t1 obj 0.5089667351728028
 x335_v4_t1 one_v4 1.0
 x335_v4_t1 teammax_t1 1.0
 x335_v4_t1 teammin_t1 -1.0
 x335_v4_t1 slots_t1 -1.0
 x335_v4_t1 window_x335 1.0
 x336_v4_t1 obj 0.5089667351728028
 x336_v4_t1 one_v4 1.0
 x336_v4_t1 teammax_t1 1.0
 x336_v4_t1 teammin_t1 -1.0
 x336_v4_t1 slots_t1 -1.0
 x336_v4_t1 window_x336 1.0
 x337_v4_t1 obj 0.5089667351728028
 x337_v4_t1 one_v4 1.0
 x337_v4_t1 teammax_t1 1.0
 x337_v4_t1 teammin_t1 -1.0
 x337_v4_t1 slots_t1 -1.0
 x337_v4_t1 window_x337 1.0
 x338_v4_t1 obj 0.5089667351728028
 x338_v4_t1 one_v4 1.0
 x338_v4_t1 teammax_t1 1.0
 x338_v4_t1 teammin_t1 -1.0
 x338_v4_t1 slots_t1 -1.0
 x338_v4_t1 window_x338 1.0
 x339_v5_t1 obj 0.6235699783681363
 x339_v5_t1 one_v5 1.0
 x339_v5_t1 teammax_t1 1.0
 x339_v5_t1 teammin_t1 -1.0
 x339_v5_t1 slots_t1 -1.0
 x339_v5_t1 window_x339 1.0
 x340_v5_t1 obj 0.6235699783681363
 x340_v5_t1 one_v5 1.0
 x340_v5_t1 teammax_t1 1.0
 x340_v5_t1 teammin_t1 -1.0
 x340_v5_t1 slots_t1 -1.0
 x340_v5_t1 window_x340 1.0
 x341_v5_t1 obj 0.6235699783681363
 x341_v5_t1 one_v5 1.0
 x341_v5_t1 teammax_t1 1.0
 x341_v5_t1 teammin_t1 -1.0
 x341_v5_t1 slots_t1 -1.0
 x341_v5_t1 window_x341 1.0
 x342_v5_t1 obj 0.6235699783681363
 x342_v5_t1 one_v5 1.0
 x342_v5_t1 teammax_t1 1.0
 x342_v5_t1 teammin_t1 -1.0
 x342_v5_t1 slots_t1 -1.0
 x342_v5_t1 window_x342 1.0
 x343_v5_t1 obj 0.6235699783681363
 x343_v5_t1 one_v5 1.0
 x343_v5_t1 teammax_t1 1.0
 x343_v5_t1 teammin_t1 -1.0
 x343_v5_t1 slots_t1 -1.0
 x343_v5_t1 window_x343 1.0
 x344_v6_t1 obj 0.6524968914998851
 x344_v6_t1 one_v6 1.0
 x344_v6_t1 teammax_t1 1.0
 x344_v6_t1 teammin_t1 -1.0
 x344_v6_t1 slots_t1 -1.0
 x344_v6_t1 window_x344 1.0
 x345_v6_t1 obj 0.6524968914998851
 x345_v6_t1 one_v6 1.0
 x345_v6_t1 teammax_t1 1.0
 x345_v6_t1 teammin_t1 -1.0
 x345_v6_t1 slots_t1 -1.0
 x345_v6_t1 window_x345 1.0
 x346_v6_t1 obj 0.6524968914998851
 x346_v6_t1 one_v6 1.0
 x346_v6_t1 teammax_t1 1.0
 x346_v6_t1 teammin_t1 -1.0
 x346_v6_t1 slots_t1 -1.0
 x346_v6_t1 window_x346 1.0
 x347_v6_t1 obj 0.6524968914998851
 x347_v6_t1 one_v6 1.0
 x347_v6_t1 teammax_t1 1.0
 x347_v6_t1 teammin_t1 -1.0
 x347_v6_t1 slots_t1 -1.0
 x347_v6_t1 window_x347 1.0
 x348_v6_t1 obj 0.6524968914998851
 x348_v6_t1 one_v6 1.0
 x348_v6_t1 teammax_t1 1.0
 x348_v6_t1 teammin_t1 -1.0
 x348_v6_t1 slots_t1 -1.0
 x348_v6_t1 window_x348 1.0
 x349_v7_t1 obj 0.6397149797804723
 x349_v7_t1 one_v7 1.0
 x349_v7_t1 teammax_t1 1.0
 x349_v7_t1 teammin_t1 -1.0
 x349_v7_t1 slots_t1 -1.0
 x349_v7_t1 window_x349 1.0
 x350_v7_t1 obj 0.6397149797804723
 x350_v7_t1 one_v7 1.0
 x350_v7_t1 teammax_t1 1.0
 x350_v7_t1 teammin_t1 -1.0
 x350_v7_t1 slots_t1 -1.0
 x350_v7_t1 window_x350 1.0
 x351_v7_t1 obj 0.6397149797804723
 x351_v7_t1 one_v7 1.0
 x351_v7_t1 teammax_t1 1.0
 x351_v7_t1 teammin_t1 -1.0
 x351_v7_t1 slots_t1 -1.0
 x351_v7_t1 window_x351 1.0
 x352_v7_t1 obj 0.6397149797804723
 x352_v7_t1 one_v7 1.0
 x352_v7_t1 teammax_t1 1.0
 x352_v7_t1 teammin_t1 -1.0
 x352_v7_t1 slots_t1 -1.0
 x352_v7_t1 window_x352 1.0
 x353_v7_t1 obj 0.6397149797804723
 x353_v7_t1 one_v7 1.0
 x353_v7_t1 teammax_t1 1.0
 x353_v7_t1 teammin_t1 -1.0
 x353_v7_t1 slots_t1 -1.0
 x353_v7_t1 window_x353 1.0
 x354_v0_t2 obj 0.6572017655991008
 x354_v0_t2 one_v0 1.0
 x354_v0_t2 teammax_t2 1.0
 x354_v0_t2 teammin_t2 -1.0
 x354_v0_t2 slots_t2 -1.0
 x354_v0_t2 window_x354 1.0
 x355_v0_t2 obj 0.6572017655991008
 x355_v0_t2 one_v0 1.0
 x355_v0_t2 teammax_t2 1.0
 x355_v0_t2 teammin_t2 -1.0
 x355_v0_t2 slots_t2 -1.0
 x355_v0_t2 window_x355 1.0
 x356_v0_t2 obj 0.6572017655991008
 x356_v0_t2 one_v0 1.0
 x356_v0_t2 teammax_t2 1.0
 x356_v0_t2 teammin_t2 -1.0
 x356_v0_t2 slots_t2 -1.0
 x356_v0_t2 window_x356 1.0
 x357_v0_t2 obj 0.6572017655991008
 x357_v0_t2 one_v0 1.0
 x357_v0_t2 teammax_t2 1.0
 x357_v0_t2 teammin_t2 -1.0
 x357_v0_t2 slots_t2 -1.0
 x357_v0_t2 window_x357 1.0
 x358_v0_t2 obj 0.6572017655991008
 x358_v0_t2 one_v0 1.0
 x358_v0_t2 teammax_t2 1.0
 x358_v0_t2 teammin_t2 -1.0
 x358_v0_t2 slots_t2 -1.0
 x358_v0_t2 window_x358 1.0
 x359_v1_t2 obj 0.7522017178965386
 x359_v1_t2 one_v1 1.0
 x359_v1_t2 teammax_t2 1.0
 x359_v1_t2 teammin_t2 -1.0
 x359_v1_t2 slots_t2 -1.0
 x359_v1_t2 window_x359 1.0
 x360_v1_t2 obj 0.7522017178965386
 x360_v1_t2 one_v1 1.0
 x360_v1_t2 teammax_t2 1.0
 x360_v1_t2 teammin_t2 -1.0
 x360_v1_t2 slots_t2 -1.0
 x360_v1_t2 window_x360 1.0
 x361_v1_t2 obj 0.7522017178965386
 x361_v1_t2 one_v1 1.0
 x361_v1_t2 teammax_t2 1.0
 x361_v1_t2 teammin_t2 -1.0
 x361_v1_t2 slots_t2 -1.0
 x361_v1_t2 window_x361 1.0
 x362_v1_t2 obj 0.7522017178965386
 x362_v1_t2 one_v1 1.0
 x362_v1_t2 teammax_t2 1.0
 x362_v1_t2 teammin_t2 -1.0
 x362_v1_t2 slots_t2 -1.0
 x362_v1_t2 window_x362 1.0
 x363_v1_t2 obj 0.7522017178965386
 x363_v1_t2 one_v1 1.0
 x363_v1_t2 teammax_t2 1.0
 x363_v1_t2 teammin_t2 -1.0
 x363_v1_t2 slots_t2 -1.0
 x363_v1_t2 window_x363 1.0
 x364_v2_t2 obj 0.6432372600357414
 x364_v2_t2 one_v2 1.0
 x364_v2_t2 teammax_t2 1.0
 x364_v2_t2 teammin_t2 -1.0
 x364_v2_t2 slots_t2 -1.0
 x364_v2_t2 window_x364 1.0
 x365_v2_t2 obj 0.6841453860253744
 x365_v2_t2 one_v2 1.0
 x365_v2_t2 teammax_t2 1.0
 x365_v2_t2 teammin_t2 -1.0
 x365_v2_t2 slots_t2 -1.0
 x365_v2_t2 window_x365 1.0
 x366_v2_t2 obj 0.6841453860253744
 x366_v2_t2 one_v2 1.0
 x366_v2_t2 teammax_t2 1.0
 x366_v2_t2 teammin_t2 -1.0
 x366_v2_t2 slots_t2 -1.0
 x366_v2_t2 window_x366 1.0
 x367_v2_t2 obj 0.6552186505381529
 x367_v2_t2 one_v2 1.0
 x367_v2_t2 teammax_t2 1.0
 x367_v2_t2 teammin_t2 -1.0
 x367_v2_t2 slots_t2 -1.0
 x367_v2_t2 window_x367 1.0
 x368_v2_t2 obj 0.6432372600357414
 x368_v2_t2 one_v2 1.0
 x368_v2_t2 teammax_t2 1.0
 x368_v2_t2 teammin_t2 -1.0
 x368_v2_t2 slots_t2 -1.0
 x368_v2_t2 window_x368 1.0
 x369_v3_t2 obj 0.6387832047194076
 x369_v3_t2 one_v3 1.0
 x369_v3_t2 teammax_t2 1.0
 x369_v3_t2 teammin_t2 -1.0
 x369_v3_t2 slots_t2 -1.0
 x369_v3_t2 window_x369 1.0
 x370_v3_t2 obj 0.6387832047194076
 x370_v3_t2 one_v3 1.0
 x370_v3_t2 teammax_t2 1.0
 x370_v3_t2 teammin_t2 -1.0
 x370_v3_t2 slots_t2 -1.0
 x370_v3_t2 window_x370 1.0
 x371_v3_t2 obj 0.6387832047194076
 x371_v3_t2 one_v3 1.0
 x371_v3_t2 teammax_t2 1.0
 x371_v3_t2 teammin_t2 -1.0
 x371_v3_t2 slots_t2 -1.0
 x371_v3_t2 window_x371 1.0
 x372_v3_t2 obj 0.6387832047194076
 x372_v3_t2 one_v3 1.0
 x372_v3_t2 teammax_t2 1.0
 x372_v3_t2 teammin_t2 -1.0
 x372_v3_t2 slots_t2 -1.0
 x372_v3_t2 window_x372 1.0
 x373_v3_t2 obj 0.6387832047194076
 x373_v3_t2 one_v3 1.0
 x373_v3_t2 teammax_t2 1.0
 x373_v3_t2 teammin_t2 -1.0
 x373_v3_t2 slots_t2 -1.0
 x373_v3_t2 window_x373 1.0
 x374_v4_t2 obj 0.5209163399162853
 x374_v4_t2 one_v4 1.0
 x374_v4_t2 teammax_t2 1.0
 x374_v4_t2 teammin_t2 -1.0
 x374_v4_t2 slots_t2 -1.0
 x374_v4_t2 window_x374 1.0
 x375_v4_t2 obj 0.5209163399162853
 x375_v4_t2 one_v4 1.0
 x375_v4_t2 teammax_t2 1.0
 x375_v4_t2 teammin_t2 -1.0
 x375_v4_t2 slots_t2 -1.0
 x375_v4_t2 window_x375 1.0
 x376_v4_t2 obj 0.5209163399162853
 x376_v4_t2 one_v4 1.0
 x376_v4_t2 teammax_t2 1.0
 x376_v4_t2 teammin_t2 -1.0
 x376_v4_t2 slots_t2 -1.0
 x376_v4_t2 window_x376 1.0
 x377_v4_t2 obj 0.5209163399162853
 x377_v4_t2 one_v4 1.0
 x377_v4_t2 teammax_t2 1.0
 x377_v4_t2 teammin_t2 -1.0
 x377_v4_t2 slots_t2 -1.0
 x377_v4_t2 window_x377 1.0
 x378_v4_t2 obj 0.5209163399162853
 x378_v4_t2 one_v4 1.0
 x378_v4_t2 teammax_t2 1.0
 x378_v4_t2 teammin_t2 -1.0
 x378_v4_t2 slots_t2 -1.0
 x378_v4_t2 window_x378 1.0
 x379_v5_t2 obj 0.7310259618935109
 x379_v5_t2 one_v5 1.0
 x379_v5_t2 teammax_t2 1.0
 x379_v5_t2 teammin_t2 -1.0
 x379_v5_t2 slots_t2 -1.0
 x379_v5_t2 window_x379 1.0
 x380_v5_t2 obj 0.7310259618935109
 x380_v5_t2 one_v5 1.0
 x380_v5_t2 teammax_t2 1.0
 x380_v5_t2 teammin_t2 -1.0
 x380_v5_t2 slots_t2 -1.0
 x380_v5_t2 window_x380 1.0
 x381_v5_t2 obj 0.7310259618935109
 x381_v5_t2 one_v5 1.0
 x381_v5_t2 teammax_t2 1.0
 x381_v5_t2 teammin_t2 -1.0
 x381_v5_t2 slots_t2 -1.0
 x381_v5_t2 window_x381 1.0
 x382_v5_t2 obj 0.9228777590902342
 x382_v5_t2 one_v5 1.0
 x382_v5_t2 teammax_t2 1.0
 x382_v5_t2 teammin_t2 -1.0
 x382_v5_t2 slots_t2 -1.0
 x382_v5_t2 window_x382 1.0
 x383_v5_t2 obj 0.9228777590902342
 x383_v5_t2 one_v5 1.0
 x383_v5_t2 teammax_t2 1.0
 x383_v5_t2 teammin_t2 -1.0
 x383_v5_t2 slots_t2 -1.0
 x383_v5_t2 window_x383 1.0
 x384_v6_t2 obj 0.6141301213831726
 x384_v6_t2 one_v6 1.0
 x384_v6_t2 teammax_t2 1.0
 x384_v6_t2 teammin_t2 -1.0
 x384_v6_t2 slots_t2 -1.0
 x384_v6_t2 window_x384 1.0
 x385_v6_t2 obj 0.6123903983713601
 x385_v6_t2 one_v6 1.0
 x385_v6_t2 teammax_t2 1.0
 x385_v6_t2 teammin_t2 -1.0
 x385_v6_t2 slots_t2 -1.0
 x385_v6_t2 window_x385 1.0
 x386_v6_t2 obj 0.6185170640450047
 x386_v6_t2 one_v6 1.0
 x386_v6_t2 teammax_t2 1.0
 x386_v6_t2 teammin_t2 -1.0
 x386_v6_t2 slots_t2 -1.0
 x386_v6_t2 window_x386 1.0
 x387_v6_t2 obj 0.6185395475769687
 x387_v6_t2 one_v6 1.0
 x387_v6_t2 teammax_t2 1.0
 x387_v6_t2 teammin_t2 -1.0
 x387_v6_t2 slots_t2 -1.0
 x387_v6_t2 window_x387 1.0
 x388_v6_t2 obj 0.6183201276170414
 x388_v6_t2 one_v6 1.0
 x388_v6_t2 teammax_t2 1.0
 x388_v6_t2 teammin_t2 -1.0
 x388_v6_t2 slots_t2 -1.0
 x388_v6_t2 window_x388 1.0
 x389_v7_t2 obj 0.6994726329316785
 x389_v7_t2 one_v7 1.0
 x389_v7_t2 teammax_t2 1.0
 x389_v7_t2 teammin_t2 -1.0
 x389_v7_t2 slots_t2 -1.0
 x389_v7_t2 window_x389 1.0
 x390_v7_t2 obj 0.6994928672033923
 x390_v7_t2 one_v7 1.0
 x390_v7_t2 teammax_t2 1.0
 x390_v7_t2 teammin_t2 -1.0
 x390_v7_t2 slots_t2 -1.0
 x390_v7_t2 window_x390 1.0
 x391_v7_t2 obj 0.6928108735392405
 x391_v7_t2 one_v7 1.0
 x391_v7_t2 teammax_t2 1.0
 x391_v7_t2 teammin_t2 -1.0
 x391_v7_t2 slots_t2 -1.0
 x391_v7_t2 window_x391 1.0
 x392_v7_t2 obj 0.6928082554635049
 x392_v7_t2 one_v7 1.0
 x392_v7_t2 teammax_t2 1.0
 x392_v7_t2 teammin_t2 -1.0
 x392_v7_t2 slots_t2 -1.0
 x392_v7_t2 window_x392 1.0
 x393_v7_t2 obj 0.7406655148630719
 x393_v7_t2 one_v7 1.0
 x393_v7_t2 teammax_t2 1.0
 x393_v7_t2 teammin_t2 -1.0
 x393_v7_t2 slots_t2 -1.0
 x393_v7_t2 window_x393 1.0
 x394_v0_t3 obj 0.5713957499931152
 x394_v0_t3 one_v0 1.0
 x394_v0_t3 teammax_t3 1.0
 x394_v0_t3 teammin_t3 -1.0
 x394_v0_t3 slots_t3 -1.0
 x394_v0_t3 window_x394 1.0
 x395_v0_t3 obj 0.5713957499931152
 x395_v0_t3 one_v0 1.0
 x395_v0_t3 teammax_t3 1.0
 x395_v0_t3 teammin_t3 -1.0
 x395_v0_t3 slots_t3 -1.0
 x395_v0_t3 window_x395 1.0
 x396_v0_t3 obj 0.5713957499931152
 x396_v0_t3 one_v0 1.0
 x396_v0_t3 teammax_t3 1.0
 x396_v0_t3 teammin_t3 -1.0
 x396_v0_t3 slots_t3 -1.0
 x396_v0_t3 window_x396 1.0
 x397_v0_t3 obj 0.5713957499931152
 x397_v0_t3 one_v0 1.0
 x397_v0_t3 teammax_t3 1.0
 x397_v0_t3 teammin_t3 -1.0
 x397_v0_t3 slots_t3 -1.0
 x397_v0_t3 window_x397 1.0
 x398_v0_t3 obj 0.5713957499931152
 x398_v0_t3 one_v0 1.0
 x398_v0_t3 teammax_t3 1.0
 x398_v0_t3 teammin_t3 -1.0
 x398_v0_t3 slots_t3 -1.0
 x398_v0_t3 window_x398 1.0
 x399_v1_t3 obj 0.7479113904286415
 x399_v1_t3 one_v1 1.0
 x399_v1_t3 teammax_t3 1.0
 x399_v1_t3 teammin_t3 -1.0
 x399_v1_t3 slots_t3 -1.0
 x399_v1_t3 window_x399 1.0
 x400_v1_t3 obj 0.7479113904286415
 x400_v1_t3 one_v1 1.0
 x400_v1_t3 teammax_t3 1.0
 x400_v1_t3 teammin_t3 -1.0
 x400_v1_t3 slots_t3 -1.0
 x400_v1_t3 window_x400 1.0
 x401_v1_t3 obj 0.7479113904286415
 x401_v1_t3 one_v1 1.0
 x401_v1_t3 teammax_t3 1.0
 x401_v1_t3 teammin_t3 -1.0
 x401_v1_t3 slots_t3 -1.0
 x401_v1_t3 window_x401 1.0
 x402_v1_t3 obj 0.7479113904286415
 x402_v1_t3 one_v1 1.0
 x402_v1_t3 teammax_t3 1.0
 x402_v1_t3 teammin_t3 -1.0
 x402_v1_t3 slots_t3 -1.0
 x402_v1_t3 window_x402 1.0
 x403_v1_t3 obj 0.7479113904286415
 x403_v1_t3 one_v1 1.0
 x403_v1_t3 teammax_t3 1.0
 x403_v1_t3 teammin_t3 -1.0
 x403_v1_t3 slots_t3 -1.0
 x403_v1_t3 window_x403 1.0
 x404_v2_t3 obj 0.5575707817821249
 x404_v2_t3 one_v2 1.0
 x404_v2_t3 teammax_t3 1.0
 x404_v2_t3 teammin_t3 -1.0
 x404_v2_t3 slots_t3 -1.0
 x404_v2_t3 window_x404 1.0
 x405_v2_t3 obj 0.598478907771758
 x405_v2_t3 one_v2 1.0
 x405_v2_t3 teammax_t3 1.0
 x405_v2_t3 teammin_t3 -1.0
 x405_v2_t3 slots_t3 -1.0
 x405_v2_t3 window_x405 1.0
 x406_v2_t3 obj 0.598478907771758
 x406_v2_t3 one_v2 1.0
 x406_v2_t3 teammax_t3 1.0
 x406_v2_t3 teammin_t3 -1.0
 x406_v2_t3 slots_t3 -1.0
 x406_v2_t3 window_x406 1.0
 x407_v2_t3 obj 0.5695521722845365
 x407_v2_t3 one_v2 1.0
 x407_v2_t3 teammax_t3 1.0
 x407_v2_t3 teammin_t3 -1.0
 x407_v2_t3 slots_t3 -1.0
 x407_v2_t3 window_x407 1.0
 x408_v2_t3 obj 0.5575707817821249
 x408_v2_t3 one_v2 1.0
 x408_v2_t3 teammax_t3 1.0
 x408_v2_t3 teammin_t3 -1.0
 x408_v2_t3 slots_t3 -1.0
 x408_v2_t3 window_x408 1.0
 x409_v3_t3 obj 0.5525933218570543
 x409_v3_t3 one_v3 1.0
 x409_v3_t3 teammax_t3 1.0
 x409_v3_t3 teammin_t3 -1.0
 x409_v3_t3 slots_t3 -1.0
 x409_v3_t3 window_x409 1.0
 x410_v3_t3 obj 0.5525933218570543
 x410_v3_t3 one_v3 1.0
 x410_v3_t3 teammax_t3 1.0
 x410_v3_t3 teammin_t3 -1.0
 x410_v3_t3 slots_t3 -1.0
 x410_v3_t3 window_x410 1.0
 x411_v3_t3 obj 0.5525933218570543
 x411_v3_t3 one_v3 1.0
 x411_v3_t3 teammax_t3 1.0
 x411_v3_t3 teammin_t3 -1.0
 x411_v3_t3 slots_t3 -1.0
 x411_v3_t3 window_x411 1.0
 x412_v3_t3 obj 0.5525933218570543
 x412_v3_t3 one_v3 1.0
 x412_v3_t3 teammax_t3 1.0
 x412_v3_t3 teammin_t3 -1.0
 x412_v3_t3 slots_t3 -1.0
 x412_v3_t3 window_x412 1.0
 x413_v3_t3 obj 0.5525933218570543
 x413_v3_t3 one_v3 1.0
 x413_v3_t3 teammax_t3 1.0
 x413_v3_t3 teammin_t3 -1.0
 x413_v3_t3 slots_t3 -1.0
 x413_v3_t3 window_x413 1.0
 x414_v4_t3 obj 0.435520438900436
 x414_v4_t3 one_v4 1.0
 x414_v4_t3 teammax_t3 1.0
 x414_v4_t3 teammin_t3 -1.0
 x414_v4_t3 slots_t3 -1.0
 x414_v4_t3 window_x414 1.0
 x415_v4_t3 obj 0.435520438900436
 x415_v4_t3 one_v4 1.0
 x415_v4_t3 teammax_t3 1.0
 x415_v4_t3 teammin_t3 -1.0
 x415_v4_t3 slots_t3 -1.0
 x415_v4_t3 window_x415 1.0
 x416_v4_t3 obj 0.435520438900436
 x416_v4_t3 one_v4 1.0
 x416_v4_t3 teammax_t3 1.0
 x416_v4_t3 teammin_t3 -1.0
 x416_v4_t3 slots_t3 -1.0
 x416_v4_t3 window_x416 1.0
 x417_v4_t3 obj 0.435520438900436
 x417_v4_t3 one_v4 1.0
 x417_v4_t3 teammax_t3 1.0
 x417_v4_t3 teammin_t3 -1.0
 x417_v4_t3 slots_t3 -1.0
 x417_v4_t3 window_x417 1.0
 x418_v4_t3 obj 0.435520438900436
 x418_v4_t3 one_v4 1.0
 x418_v4_t3 teammax_t3 1.0
 x418_v4_t3 teammin_t3 -1.0
 x418_v4_t3 slots_t3 -1.0
 x418_v4_t3 window_x418 1.0
 x419_v5_t3 obj 0.6717224344962406
 x419_v5_t3 one_v5 1.0
 x419_v5_t3 teammax_t3 1.0
 x419_v5_t3 teammin_t3 -1.0
 x419_v5_t3 slots_t3 -1.0
 x419_v5_t3 window_x419 1.0
 x420_v5_t3 obj 0.6846268420379337
 x420_v5_t3 one_v5 1.0
 x420_v5_t3 teammax_t3 1.0
 x420_v5_t3 teammin_t3 -1.0
 x420_v5_t3 slots_t3 -1.0
 x420_v5_t3 window_x420 1.0
 x421_v5_t3 obj 0.6717224344962406
 x421_v5_t3 one_v5 1.0
 x421_v5_t3 teammax_t3 1.0
 x421_v5_t3 teammin_t3 -1.0
 x421_v5_t3 slots_t3 -1.0
 x421_v5_t3 window_x421 1.0
 x422_v5_t3 obj 0.6846268420379337
 x422_v5_t3 one_v5 1.0
 x422_v5_t3 teammax_t3 1.0
 x422_v5_t3 teammin_t3 -1.0
 x422_v5_t3 slots_t3 -1.0
 x422_v5_t3 window_x422 1.0
 x423_v5_t3 obj 0.6972014299972091
 x423_v5_t3 one_v5 1.0
 x423_v5_t3 teammax_t3 1.0
 x423_v5_t3 teammin_t3 -1.0
 x423_v5_t3 slots_t3 -1.0
 x423_v5_t3 window_x423 1.0
 x424_v6_t3 obj 0.5285014431735187
 x424_v6_t3 one_v6 1.0
 x424_v6_t3 teammax_t3 1.0
 x424_v6_t3 teammin_t3 -1.0
 x424_v6_t3 slots_t3 -1.0
 x424_v6_t3 window_x424 1.0
 x425_v6_t3 obj 0.5267617201617062
 x425_v6_t3 one_v6 1.0
 x425_v6_t3 teammax_t3 1.0
 x425_v6_t3 teammin_t3 -1.0
 x425_v6_t3 slots_t3 -1.0
 x425_v6_t3 window_x425 1.0
 x426_v6_t3 obj 0.5328883858353509
 x426_v6_t3 one_v6 1.0
 x426_v6_t3 teammax_t3 1.0
 x426_v6_t3 teammin_t3 -1.0
 x426_v6_t3 slots_t3 -1.0
 x426_v6_t3 window_x426 1.0
 x427_v6_t3 obj 0.5329108693673149
 x427_v6_t3 one_v6 1.0
 x427_v6_t3 teammax_t3 1.0
 x427_v6_t3 teammin_t3 -1.0
 x427_v6_t3 slots_t3 -1.0
 x427_v6_t3 window_x427 1.0
 x428_v6_t3 obj 0.5326914494073874
 x428_v6_t3 one_v6 1.0
 x428_v6_t3 teammax_t3 1.0
 x428_v6_t3 teammin_t3 -1.0
 x428_v6_t3 slots_t3 -1.0
 x428_v6_t3 window_x428 1.0
 x429_v7_t3 obj 0.613989926320366
 x429_v7_t3 one_v7 1.0
 x429_v7_t3 teammax_t3 1.0
 x429_v7_t3 teammin_t3 -1.0
 x429_v7_t3 slots_t3 -1.0
 x429_v7_t3 window_x429 1.0
 x430_v7_t3 obj 0.6140101605920797
 x430_v7_t3 one_v7 1.0
 x430_v7_t3 teammax_t3 1.0
 x430_v7_t3 teammin_t3 -1.0
 x430_v7_t3 slots_t3 -1.0
 x430_v7_t3 window_x430 1.0
 x431_v7_t3 obj 0.6073281669279281
 x431_v7_t3 one_v7 1.0
 x431_v7_t3 teammax_t3 1.0
 x431_v7_t3 teammin_t3 -1.0
 x431_v7_t3 slots_t3 -1.0
 x431_v7_t3 window_x431 1.0
 x432_v7_t3 obj 0.6073255488521924
 x432_v7_t3 one_v7 1.0
 x432_v7_t3 teammax_t3 1.0
 x432_v7_t3 teammin_t3 -1.0
 x432_v7_t3 slots_t3 -1.0
 x432_v7_t3 window_x432 1.0
 x433_v7_t3 obj 0.613989926320366
 x433_v7_t3 one_v7 1.0
 x433_v7_t3 teammax_t3 1.0
 x433_v7_t3 teammin_t3 -1.0
 x433_v7_t3 slots_t3 -1.0
 x433_v7_t3 window_x433 1.0
 y0 obj -3.3333333333333335
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -1.6666666666666667
 y1 teammax_t1 -3.0
 y1 teammin_t1 2.0
 y1 tot_t1 -1.0
 y2 obj -3.3333333333333335
 y2 teammax_t2 -2.0
 y2 teammin_t2 2.0
 y2 tot_t2 -1.0
 y3 obj -1.6666666666666667
 y3 teammax_t3 -4.0
 y3 teammin_t3 1.0
 y3 tot_t3 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t0_1 obj -1.0
 z_t0_1 slots_t0 1.0
 z_t0_2 obj -0.5
 z_t0_2 slots_t0 1.0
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
 tot_t0_0 window_x274 -1.0
 tot_t0_0 window_x275 -1.0
 tot_t0_0 window_x276 -1.0
 tot_t0_0 window_x277 -1.0
 tot_t0_0 window_x278 -1.0
 tot_t0_0 window_x279 -1.0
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
 tot_t1_0 window_x124 -1.0
 tot_t1_0 window_x125 -1.0
 tot_t1_0 window_x126 -1.0
 tot_t1_0 window_x127 -1.0
 tot_t1_0 window_x128 -1.0
 tot_t1_0 window_x129 -1.0
 tot_t1_0 window_x130 -1.0
 tot_t1_0 window_x131 -1.0
 tot_t1_0 window_x132 -1.0
 tot_t1_0 window_x314 -1.0
 tot_t1_0 window_x315 -1.0
 tot_t1_0 window_x316 -1.0
 tot_t1_0 window_x317 -1.0
 tot_t1_0 window_x318 -1.0
 tot_t1_0 window_x319 -1.0
 tot_t1_0 window_x320 -1.0
 tot_t1_0 window_x321 -1.0
 tot_t1_0 window_x322 -1.0
 tot_t1_0 window_x323 -1.0
 tot_t1_0 window_x324 -1.0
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
 MARKER 'MARKER' 'INTEND'
 z_t2_1 obj -1.0
 z_t2_1 slots_t2 1.0
 z_t2_2 obj -0.5
 z_t2_2 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t3_0 window_x394 -1.0
 tot_t3_0 window_x395 -1.0
 tot_t3_0 window_x396 -1.0
 tot_t3_0 window_x397 -1.0
 tot_t3_0 window_x398 -1.0
 tot_t3_0 window_x399 -1.0
 tot_t3_0 window_x400 -1.0
 tot_t3_0 window_x401 -1.0
 tot_t3_0 window_x402 -1.0
 tot_t3_0 window_x403 -1.0
 tot_t3_0 window_x404 -1.0
 tot_t3_0 window_x405 -1.0
 tot_t3_0 window_x406 -1.0
 tot_t3_0 window_x407 -1.0
 tot_t3_0 window_x408 -1.0
 tot_t3_0 window_x409 -1.0
 tot_t3_0 window_x410 -1.0
 tot_t3_0 window_x411 -1.0
 tot_t3_0 window_x412 -1.0
 tot_t3_0 window_x413 -1.0
 tot_t3_0 window_x414 -1.0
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
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v4_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v5_t0
 BV bnd x41_v5_t0
 BV bnd x42_v5_t0
 BV bnd x43_v5_t0
 BV bnd x44_v5_t0
 BV bnd x45_v5_t0
 BV bnd x46_v5_t0
 BV bnd x47_v5_t0
 BV bnd x48_v6_t0
 BV bnd x49_v6_t0
 BV bnd x50_v6_t0
 BV bnd x51_v6_t0
 BV bnd x52_v6_t0
 BV bnd x53_v6_t0
 BV bnd x54_v6_t0
 BV bnd x55_v6_t0
 BV bnd x56_v7_t0
 BV bnd x57_v7_t0
 BV bnd x58_v7_t0
 BV bnd x59_v7_t0
 BV bnd x60_v7_t0
 BV bnd x61_v7_t0
 BV bnd x62_v7_t0
 BV bnd x63_v7_t0
 BV bnd x64_v7_t0
 BV bnd x65_v0_t1
 BV bnd x66_v0_t1
 BV bnd x67_v0_t1
 BV bnd x68_v0_t1
 BV bnd x69_v0_t1
 BV bnd x70_v0_t1
 BV bnd x71_v0_t1
 BV bnd x72_v0_t1
 BV bnd x73_v1_t1
 BV bnd x74_v1_t1
 BV bnd x75_v1_t1
 BV bnd x76_v1_t1
 BV bnd x77_v1_t1
 BV bnd x78_v1_t1
 BV bnd x79_v1_t1
 BV bnd x80_v2_t1
 BV bnd x81_v2_t1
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
 BV bnd x98_v3_t1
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
 BV bnd x115_v5_t1
 BV bnd x116_v6_t1
 BV bnd x117_v6_t1
 BV bnd x118_v6_t1
 BV bnd x119_v6_t1
 BV bnd x120_v6_t1
 BV bnd x121_v6_t1
 BV bnd x122_v6_t1
 BV bnd x123_v6_t1
 BV bnd x124_v7_t1
 BV bnd x125_v7_t1
 BV bnd x126_v7_t1
 BV bnd x127_v7_t1
 BV bnd x128_v7_t1
 BV bnd x129_v7_t1
 BV bnd x130_v7_t1
 BV bnd x131_v7_t1
 BV bnd x132_v7_t1
 BV bnd x133_v0_t2
 BV bnd x134_v0_t2
 BV bnd x135_v0_t2
 BV bnd x136_v0_t2
 BV bnd x137_v0_t2
 BV bnd x138_v0_t2
 BV bnd x139_v0_t2
 BV bnd x140_v0_t2
 BV bnd x141_v1_t2
 BV bnd x142_v1_t2
 BV bnd x143_v1_t2
 BV bnd x144_v1_t2
 BV bnd x145_v1_t2
 BV bnd x146_v1_t2
 BV bnd x147_v1_t2
 BV bnd x148_v1_t2
 BV bnd x149_v2_t2
 BV bnd x150_v2_t2
 BV bnd x151_v2_t2
 BV bnd x152_v2_t2
 BV bnd x153_v2_t2
 BV bnd x154_v2_t2
 BV bnd x155_v2_t2
 BV bnd x156_v2_t2
 BV bnd x157_v2_t2
 BV bnd x158_v2_t2
 BV bnd x159_v3_t2
 BV bnd x160_v3_t2
 BV bnd x161_v3_t2
 BV bnd x162_v3_t2
 BV bnd x163_v3_t2
 BV bnd x164_v3_t2
 BV bnd x165_v3_t2
 BV bnd x166_v3_t2
 BV bnd x167_v3_t2
 BV bnd x168_v4_t2
 BV bnd x169_v4_t2
 BV bnd x170_v4_t2
 BV bnd x171_v4_t2
 BV bnd x172_v4_t2
 BV bnd x173_v4_t2
 BV bnd x174_v4_t2
 BV bnd x175_v4_t2
 BV bnd x176_v4_t2
 BV bnd x177_v5_t2
 BV bnd x178_v5_t2
 BV bnd x179_v5_t2
 BV bnd x180_v5_t2
 BV bnd x181_v5_t2
 BV bnd x182_v5_t2
 BV bnd x183_v5_t2
 BV bnd x184_v5_t2
 BV bnd x185_v5_t2
 BV bnd x186_v6_t2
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
 BV bnd x203_v0_t3
 BV bnd x204_v0_t3
 BV bnd x205_v0_t3
 BV bnd x206_v0_t3
 BV bnd x207_v0_t3
 BV bnd x208_v0_t3
 BV bnd x209_v0_t3
 BV bnd x210_v0_t3
 BV bnd x211_v1_t3
 BV bnd x212_v1_t3
 BV bnd x213_v1_t3
 BV bnd x214_v1_t3
 BV bnd x215_v1_t3
 BV bnd x216_v1_t3
 BV bnd x217_v1_t3
 BV bnd x218_v1_t3
 BV bnd x219_v2_t3
 BV bnd x220_v2_t3
 BV bnd x221_v2_t3
 BV bnd x222_v2_t3
 BV bnd x223_v2_t3
 BV bnd x224_v2_t3
 BV bnd x225_v2_t3
 BV bnd x226_v2_t3
 BV bnd x227_v2_t3
 BV bnd x228_v2_t3
 BV bnd x229_v2_t3
 BV bnd x230_v3_t3
 BV bnd x231_v3_t3
 BV bnd x232_v3_t3
 BV bnd x233_v3_t3
 BV bnd x234_v3_t3
 BV bnd x235_v3_t3
 BV bnd x236_v3_t3
 BV bnd x237_v3_t3
 BV bnd x238_v3_t3
 BV bnd x239_v4_t3
 BV bnd x240_v4_t3
 BV bnd x241_v4_t3
 BV bnd x242_v4_t3
 BV bnd x243_v4_t3
 BV bnd x244_v4_t3
 BV bnd x245_v4_t3
 BV bnd x246_v4_t3
 BV bnd x247_v4_t3
 BV bnd x248_v5_t3
 BV bnd x249_v5_t3
 BV bnd x250_v5_t3
 BV bnd x251_v5_t3
 BV bnd x252_v5_t3
 BV bnd x253_v5_t3
 BV bnd x254_v5_t3
 BV bnd x255_v5_t3
 BV bnd x256_v5_t3
 BV bnd x257_v6_t3
 BV bnd x258_v6_t3
 BV bnd x259_v6_t3
 BV bnd x260_v6_t3
 BV bnd x261_v6_t3
 BV bnd x262_v6_t3
 BV bnd x263_v6_t3
 BV bnd x264_v6_t3
 BV bnd x265_v7_t3
 BV bnd x266_v7_t3
 BV bnd x267_v7_t3
 BV bnd x268_v7_t3
 BV bnd x269_v7_t3
 BV bnd x270_v7_t3
 BV bnd x271_v7_t3
 BV bnd x272_v7_t3
 BV bnd x273_v7_t3
 BV bnd x274_v0_t0
 BV bnd x275_v0_t0
 BV bnd x276_v0_t0
 BV bnd x277_v0_t0
 BV bnd x278_v0_t0
 BV bnd x279_v1_t0
 BV bnd x280_v1_t0
 BV bnd x281_v1_t0
 BV bnd x282_v1_t0
 BV bnd x283_v1_t0
 BV bnd x284_v2_t0
 BV bnd x285_v2_t0
 BV bnd x286_v2_t0
 BV bnd x287_v2_t0
 BV bnd x288_v2_t0
 BV bnd x289_v3_t0
 BV bnd x290_v3_t0
 BV bnd x291_v3_t0
 BV bnd x292_v3_t0
 BV bnd x293_v3_t0
 BV bnd x294_v4_t0
 BV bnd x295_v4_t0
 BV bnd x296_v4_t0
 BV bnd x297_v4_t0
 BV bnd x298_v4_t0
 BV bnd x299_v5_t0
 BV bnd x300_v5_t0
 BV bnd x301_v5_t0
 BV bnd x302_v5_t0
 BV bnd x303_v5_t0
 BV bnd x304_v6_t0
 BV bnd x305_v6_t0
 BV bnd x306_v6_t0
 BV bnd x307_v6_t0
 BV bnd x308_v6_t0
 BV bnd x309_v7_t0
 BV bnd x310_v7_t0
 BV bnd x311_v7_t0
 BV bnd x312_v7_t0
 BV bnd x313_v7_t0
 BV bnd x314_v0_t1
 BV bnd x315_v0_t1
 BV bnd x316_v0_t1
 BV bnd x317_v0_t1
 BV bnd x318_v0_t1
 BV bnd x319_v1_t1
 BV bnd x320_v1_t1
 BV bnd x321_v1_t1
 BV bnd x322_v1_t1
 BV bnd x323_v1_t1
 BV bnd x324_v2_t1
 BV bnd x325_v2_t1
 BV bnd x326_v2_t1
 BV bnd x327_v2_t1
 BV bnd x328_v2_t1
 BV bnd x329_v3_t1
 BV bnd x330_v3_t1
 BV bnd x331_v3_t1
 BV bnd x332_v3_t1
 BV bnd x333_v3_t1
 BV bnd x334_v4_t1
 BV bnd x335_v4_t1
 BV bnd x336_v4_t1
 BV bnd x337_v4_t1
 BV bnd x338_v4_t1
 BV bnd x339_v5_t1
 BV bnd x340_v5_t1
 BV bnd x341_v5_t1
 BV bnd x342_v5_t1
 BV bnd x343_v5_t1
 BV bnd x344_v6_t1
 BV bnd x345_v6_t1
 BV bnd x346_v6_t1
 BV bnd x347_v6_t1
 BV bnd x348_v6_t1
 BV bnd x349_v7_t1
 BV bnd x350_v7_t1
 BV bnd x351_v7_t1
 BV bnd x352_v7_t1
 BV bnd x353_v7_t1
 BV bnd x354_v0_t2
 BV bnd x355_v0_t2
 BV bnd x356_v0_t2
 BV bnd x357_v0_t2
 BV bnd x358_v0_t2
 BV bnd x359_v1_t2
 BV bnd x360_v1_t2
 BV bnd x361_v1_t2
 BV bnd x362_v1_t2
 BV bnd x363_v1_t2
 BV bnd x364_v2_t2
 BV bnd x365_v2_t2
 BV bnd x366_v2_t2
 BV bnd x367_v2_t2
 BV bnd x368_v2_t2
 BV bnd x369_v3_t2
 BV bnd x370_v3_t2
 BV bnd x371_v3_t2
 BV bnd x372_v3_t2
 BV bnd x373_v3_t2
 BV bnd x374_v4_t2
 BV bnd x375_v4_t2
 BV bnd x376_v4_t2
 BV bnd x377_v4_t2
 BV bnd x378_v4_t2
 BV bnd x379_v5_t2
 BV bnd x380_v5_t2
 BV bnd x381_v5_t2
 BV bnd x382_v5_t2
 BV bnd x383_v5_t2
 BV bnd x384_v6_t2
 BV bnd x385_v6_t2
 BV bnd x386_v6_t2
 BV bnd x387_v6_t2
 BV bnd x388_v6_t2
 BV bnd x389_v7_t2
 BV bnd x390_v7_t2
 BV bnd x391_v7_t2
 BV bnd x392_v7_t2
 BV bnd x393_v7_t2
 BV bnd x394_v0_t3
 BV bnd x395_v0_t3
 BV bnd x396_v0_t3
 BV bnd x397_v0_t3
 BV bnd x398_v0_t3
 BV bnd x399_v1_t3
 BV bnd x400_v1_t3
 BV bnd x401_v1_t3
 BV bnd x402_v1_t3
 BV bnd x403_v1_t3
 BV bnd x404_v2_t3
 BV bnd x405_v2_t3
 BV bnd x406_v2_t3
 BV bnd x407_v2_t3
 BV bnd x408_v2_t3
 BV bnd x409_v3_t3
 BV bnd x410_v3_t3
 BV bnd x411_v3_t3
 BV bnd x412_v3_t3
 BV bnd x413_v3_t3
 BV bnd x414_v4_t3
 BV bnd x415_v4_t3
 BV bnd x416_v4_t3
 BV bnd x417_v4_t3
 BV bnd x418_v4_t3
 BV bnd x419_v5_t3
 BV bnd x420_v5_t3
 BV bnd x421_v5_t3
 BV bnd x422_v5_t3
 BV bnd x423_v5_t3
 BV bnd x424_v6_t3
 BV bnd x425_v6_t3
 BV bnd x426_v6_t3
 BV bnd x427_v6_t3
 BV bnd x428_v6_t3
 BV bnd x429_v7_t3
 BV bnd x430_v7_t3
 BV bnd x431_v7_t3
 BV bnd x432_v7_t3
 BV bnd x433_v7_t3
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
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 BV bnd tot_t3_0
ENDATA
