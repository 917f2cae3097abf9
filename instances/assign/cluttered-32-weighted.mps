NAME cluttered-32-weighted
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
 L one_v4
 L one_v5
 L one_v6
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.3617593569498467
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.3732436759086823
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.3599492206092436
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.7392334882271439
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.391526332077786
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v1_t0 obj 0.8256162140735765
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x6_v1_t0 obj 0.8423661770139277
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v1_t0 obj 0.8261238799351889
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.8442522624027878
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.9295280698821149
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.8609530334566491
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v2_t0 obj 0.9488868164682693
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x12_v2_t0 obj 0.8732365750206208
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x13_v2_t0 obj 0.9583596289187336
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x14_v2_t0 obj 1.1699852682460903
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v3_t0 obj 0.9382943234956931
 x15_v3_t0 one_v3 1.0
 x15_v3_t0 teammax_t0 1.0
 x15_v3_t0 teammin_t0 -1.0
 x15_v3_t0 slots_t0 -1.0
 x15_v3_t0 window_x15 1.0
 x16_v3_t0 obj 0.8481936217337752
 x16_v3_t0 one_v3 1.0
 x16_v3_t0 teammax_t0 1.0
 x16_v3_t0 teammin_t0 -1.0
 x16_v3_t0 slots_t0 -1.0
 x16_v3_t0 window_x16 1.0
 x17_v3_t0 obj 1.2379477733067112
 x17_v3_t0 one_v3 1.0
 x17_v3_t0 teammax_t0 1.0
 x17_v3_t0 teammin_t0 -1.0
 x17_v3_t0 slots_t0 -1.0
 x17_v3_t0 window_x17 1.0
 x18_v4_t0 obj 0.8306289236429867
 x18_v4_t0 one_v4 1.0
 x18_v4_t0 teammax_t0 1.0
 x18_v4_t0 teammin_t0 -1.0
 x18_v4_t0 slots_t0 -1.0
 x18_v4_t0 window_x18 1.0
 x19_v4_t0 obj 0.8325217309062082
 x19_v4_t0 one_v4 1.0
 x19_v4_t0 teammax_t0 1.0
 x19_v4_t0 teammin_t0 -1.0
 x19_v4_t0 slots_t0 -1.0
 x19_v4_t0 window_x19 1.0
 x20_v4_t0 obj 0.8744543914208875
 x20_v4_t0 one_v4 1.0
 x20_v4_t0 teammax_t0 1.0
 x20_v4_t0 teammin_t0 -1.0
 x20_v4_t0 slots_t0 -1.0
 x20_v4_t0 window_x20 1.0
 x21_v4_t0 obj 0.8464000153389015
 x21_v4_t0 one_v4 1.0
 x21_v4_t0 teammax_t0 1.0
 x21_v4_t0 teammin_t0 -1.0
 x21_v4_t0 slots_t0 -1.0
 x21_v4_t0 window_x21 1.0
 x22_v4_t0 obj 0.8495585370638605
 x22_v4_t0 one_v4 1.0
 x22_v4_t0 teammax_t0 1.0
 x22_v4_t0 teammin_t0 -1.0
 x22_v4_t0 slots_t0 -1.0
 x22_v4_t0 window_x22 1.0
 x23_v4_t0 obj 0.880412433083917
 x23_v4_t0 one_v4 1.0
 x23_v4_t0 teammax_t0 1.0
 x23_v4_t0 teammin_t0 -1.0
 x23_v4_t0 slots_t0 -1.0
 x23_v4_t0 window_x23 1.0
 x24_v5_t0 obj 0.8536004884326422
 x24_v5_t0 one_v5 1.0
 x24_v5_t0 teammax_t0 1.0
 x24_v5_t0 teammin_t0 -1.0
 x24_v5_t0 slots_t0 -1.0
 x24_v5_t0 window_x24 1.0
 x25_v5_t0 obj 0.8582108091938743
 x25_v5_t0 one_v5 1.0
 x25_v5_t0 teammax_t0 1.0
 x25_v5_t0 teammin_t0 -1.0
 x25_v5_t0 slots_t0 -1.0
 x25_v5_t0 window_x25 1.0
 x26_v5_t0 obj 0.8778881107218643
 x26_v5_t0 one_v5 1.0
 x26_v5_t0 teammax_t0 1.0
 x26_v5_t0 teammin_t0 -1.0
 x26_v5_t0 slots_t0 -1.0
 x26_v5_t0 window_x26 1.0
 x27_v5_t0 obj 0.8555490651823043
 x27_v5_t0 one_v5 1.0
 x27_v5_t0 teammax_t0 1.0
 x27_v5_t0 teammin_t0 -1.0
 x27_v5_t0 slots_t0 -1.0
 x27_v5_t0 window_x27 1.0
 x28_v5_t0 obj 0.8658502651750619
 x28_v5_t0 one_v5 1.0
 x28_v5_t0 teammax_t0 1.0
 x28_v5_t0 teammin_t0 -1.0
 x28_v5_t0 slots_t0 -1.0
 x28_v5_t0 window_x28 1.0
 x29_v5_t0 obj 0.8778131401180984
 x29_v5_t0 one_v5 1.0
 x29_v5_t0 teammax_t0 1.0
 x29_v5_t0 teammin_t0 -1.0
 x29_v5_t0 slots_t0 -1.0
 x29_v5_t0 window_x29 1.0
 x30_v5_t0 obj 0.8954658049796629
 x30_v5_t0 one_v5 1.0
 x30_v5_t0 teammax_t0 1.0
 x30_v5_t0 teammin_t0 -1.0
 x30_v5_t0 slots_t0 -1.0
 x30_v5_t0 window_x30 1.0
 x31_v5_t0 obj 0.9304871031827314
 x31_v5_t0 one_v5 1.0
 x31_v5_t0 teammax_t0 1.0
 x31_v5_t0 teammin_t0 -1.0
 x31_v5_t0 slots_t0 -1.0
 x31_v5_t0 window_x31 1.0
 x32_v6_t0 obj 1.1099968607929664
 x32_v6_t0 one_v6 1.0
 x32_v6_t0 teammax_t0 1.0
 x32_v6_t0 teammin_t0 -1.0
 x32_v6_t0 slots_t0 -1.0
 x32_v6_t0 window_x32 1.0
 x33_v6_t0 obj 1.615586645199877
 x33_v6_t0 one_v6 1.0
 x33_v6_t0 teammax_t0 1.0
 x33_v6_t0 teammin_t0 -1.0
 x33_v6_t0 slots_t0 -1.0
 x33_v6_t0 window_x33 1.0
 x34_v6_t0 obj 1.1516169374684448
 x34_v6_t0 one_v6 1.0
 x34_v6_t0 teammax_t0 1.0
 x34_v6_t0 teammin_t0 -1.0
 x34_v6_t0 slots_t0 -1.0
 x34_v6_t0 window_x34 1.0
 x35_v6_t0 obj 1.125008993198603
 x35_v6_t0 one_v6 1.0
 x35_v6_t0 teammax_t0 1.0
 x35_v6_t0 teammin_t0 -1.0
 x35_v6_t0 slots_t0 -1.0
 x35_v6_t0 window_x35 1.0
 x36_v6_t0 obj 1.1137146064588272
 x36_v6_t0 one_v6 1.0
 x36_v6_t0 teammax_t0 1.0
 x36_v6_t0 teammin_t0 -1.0
 x36_v6_t0 slots_t0 -1.0
 x36_v6_t0 window_x36 1.0
 x37_v6_t0 obj 1.1122119330283382
 x37_v6_t0 one_v6 1.0
 x37_v6_t0 teammax_t0 1.0
 x37_v6_t0 teammin_t0 -1.0
 x37_v6_t0 slots_t0 -1.0
 x37_v6_t0 window_x37 1.0
 x38_v6_t0 obj 1.1240032770410366
 x38_v6_t0 one_v6 1.0
 x38_v6_t0 teammax_t0 1.0
 x38_v6_t0 teammin_t0 -1.0
 x38_v6_t0 slots_t0 -1.0
 x38_v6_t0 window_x38 1.0
 x39_v6_t0 obj 1.1464247469043927
 x39_v6_t0 one_v6 1.0
 x39_v6_t0 teammax_t0 1.0
 x39_v6_t0 teammin_t0 -1.0
 x39_v6_t0 slots_t0 -1.0
 x39_v6_t0 window_x39 1.0
 x40_v6_t0 obj 1.2125258138397432
 x40_v6_t0 one_v6 1.0
 x40_v6_t0 teammax_t0 1.0
 x40_v6_t0 teammin_t0 -1.0
 x40_v6_t0 slots_t0 -1.0
 x40_v6_t0 window_x40 1.0
 x41_v0_t1 obj 1.2076677596896217
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x42_v0_t1 obj 1.1396663761190102
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x43_v0_t1 obj 1.2014153378233225
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x44_v0_t1 obj 1.593179911422499
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x45_v0_t1 obj 1.2440029341352061
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x46_v1_t1 obj 0.7464004276932935
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x47_v1_t1 obj 0.7439954151467048
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x48_v1_t1 obj 0.7609751763360573
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x49_v1_t1 obj 0.7537406710319484
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x50_v1_t1 obj 0.778514203792283
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x51_v1_t1 obj 0.8394641105542502
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x52_v1_t1 obj 0.7774773884091832
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x53_v2_t1 obj 0.6936783536057705
 x53_v2_t1 one_v2 1.0
 x53_v2_t1 teammax_t1 1.0
 x53_v2_t1 teammin_t1 -1.0
 x53_v2_t1 slots_t1 -1.0
 x53_v2_t1 window_x53 1.0
 x54_v2_t1 obj 0.6713464970052154
 x54_v2_t1 one_v2 1.0
 x54_v2_t1 teammax_t1 1.0
 x54_v2_t1 teammin_t1 -1.0
 x54_v2_t1 slots_t1 -1.0
 x54_v2_t1 window_x54 1.0
 x55_v2_t1 obj 0.6972480595342424
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x56_v2_t1 obj 0.9277706570467363
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x57_v3_t1 obj 0.7005296188527024
 x57_v3_t1 one_v3 1.0
 x57_v3_t1 teammax_t1 1.0
 x57_v3_t1 teammin_t1 -1.0
 x57_v3_t1 slots_t1 -1.0
 x57_v3_t1 window_x57 1.0
 x58_v3_t1 obj 0.6789337837278314
 x58_v3_t1 one_v3 1.0
 x58_v3_t1 teammax_t1 1.0
 x58_v3_t1 teammin_t1 -1.0
 x58_v3_t1 slots_t1 -1.0
 x58_v3_t1 window_x58 1.0
 x59_v3_t1 obj 0.9828292446017384
 x59_v3_t1 one_v3 1.0
 x59_v3_t1 teammax_t1 1.0
 x59_v3_t1 teammin_t1 -1.0
 x59_v3_t1 slots_t1 -1.0
 x59_v3_t1 window_x59 1.0
 x60_v4_t1 obj 0.7516902983845755
 x60_v4_t1 one_v4 1.0
 x60_v4_t1 teammax_t1 1.0
 x60_v4_t1 teammin_t1 -1.0
 x60_v4_t1 slots_t1 -1.0
 x60_v4_t1 window_x60 1.0
 x61_v4_t1 obj 0.7436499279314213
 x61_v4_t1 one_v4 1.0
 x61_v4_t1 teammax_t1 1.0
 x61_v4_t1 teammin_t1 -1.0
 x61_v4_t1 slots_t1 -1.0
 x61_v4_t1 window_x61 1.0
 x62_v4_t1 obj 0.7862575807800823
 x62_v4_t1 one_v4 1.0
 x62_v4_t1 teammax_t1 1.0
 x62_v4_t1 teammin_t1 -1.0
 x62_v4_t1 slots_t1 -1.0
 x62_v4_t1 window_x62 1.0
 x63_v4_t1 obj 0.762090314134181
 x63_v4_t1 one_v4 1.0
 x63_v4_t1 teammax_t1 1.0
 x63_v4_t1 teammin_t1 -1.0
 x63_v4_t1 slots_t1 -1.0
 x63_v4_t1 window_x63 1.0
 x64_v4_t1 obj 0.7763162658733564
 x64_v4_t1 one_v4 1.0
 x64_v4_t1 teammax_t1 1.0
 x64_v4_t1 teammin_t1 -1.0
 x64_v4_t1 slots_t1 -1.0
 x64_v4_t1 window_x64 1.0
 x65_v4_t1 obj 0.8108912521857564
 x65_v4_t1 one_v4 1.0
 x65_v4_t1 teammax_t1 1.0
 x65_v4_t1 teammin_t1 -1.0
 x65_v4_t1 slots_t1 -1.0
 x65_v4_t1 window_x65 1.0
 x66_v5_t1 obj 0.770167076314005
 x66_v5_t1 one_v5 1.0
 x66_v5_t1 teammax_t1 1.0
 x66_v5_t1 teammin_t1 -1.0
 x66_v5_t1 slots_t1 -1.0
 x66_v5_t1 window_x66 1.0
 x67_v5_t1 obj 0.764232028531708
 x67_v5_t1 one_v5 1.0
 x67_v5_t1 teammax_t1 1.0
 x67_v5_t1 teammin_t1 -1.0
 x67_v5_t1 slots_t1 -1.0
 x67_v5_t1 window_x67 1.0
 x68_v5_t1 obj 0.7883125833961835
 x68_v5_t1 one_v5 1.0
 x68_v5_t1 teammax_t1 1.0
 x68_v5_t1 teammin_t1 -1.0
 x68_v5_t1 slots_t1 -1.0
 x68_v5_t1 window_x68 1.0
 x69_v5_t1 obj 0.78636993792837
 x69_v5_t1 one_v5 1.0
 x69_v5_t1 teammax_t1 1.0
 x69_v5_t1 teammin_t1 -1.0
 x69_v5_t1 slots_t1 -1.0
 x69_v5_t1 window_x69 1.0
 x70_v5_t1 obj 0.8001684498489297
 x70_v5_t1 one_v5 1.0
 x70_v5_t1 teammax_t1 1.0
 x70_v5_t1 teammin_t1 -1.0
 x70_v5_t1 slots_t1 -1.0
 x70_v5_t1 window_x70 1.0
 x71_v5_t1 obj 0.8203593718723812
 x71_v5_t1 one_v5 1.0
 x71_v5_t1 teammax_t1 1.0
 x71_v5_t1 teammin_t1 -1.0
 x71_v5_t1 slots_t1 -1.0
 x71_v5_t1 window_x71 1.0
 x72_v5_t1 obj 0.8580882913709382
 x72_v5_t1 one_v5 1.0
 x72_v5_t1 teammax_t1 1.0
 x72_v5_t1 teammin_t1 -1.0
 x72_v5_t1 slots_t1 -1.0
 x72_v5_t1 window_x72 1.0
 x73_v6_t1 obj 0.9342501348528822
 x73_v6_t1 one_v6 1.0
 x73_v6_t1 teammax_t1 1.0
 x73_v6_t1 teammin_t1 -1.0
 x73_v6_t1 slots_t1 -1.0
 x73_v6_t1 window_x73 1.0
 x74_v6_t1 obj 1.4007469266120331
 x74_v6_t1 one_v6 1.0
 x74_v6_t1 teammax_t1 1.0
 x74_v6_t1 teammin_t1 -1.0
 x74_v6_t1 slots_t1 -1.0
 x74_v6_t1 window_x74 1.0
 x75_v6_t1 obj 0.9759913359021647
 x75_v6_t1 one_v6 1.0
 x75_v6_t1 teammax_t1 1.0
 x75_v6_t1 teammin_t1 -1.0
 x75_v6_t1 slots_t1 -1.0
 x75_v6_t1 window_x75 1.0
 x76_v6_t1 obj 0.9490775497614503
 x76_v6_t1 one_v6 1.0
 x76_v6_t1 teammax_t1 1.0
 x76_v6_t1 teammin_t1 -1.0
 x76_v6_t1 slots_t1 -1.0
 x76_v6_t1 window_x76 1.0
 x77_v6_t1 obj 0.9388122821847737
 x77_v6_t1 one_v6 1.0
 x77_v6_t1 teammax_t1 1.0
 x77_v6_t1 teammin_t1 -1.0
 x77_v6_t1 slots_t1 -1.0
 x77_v6_t1 window_x77 1.0
 x78_v6_t1 obj 0.948288890239964
 x78_v6_t1 one_v6 1.0
 x78_v6_t1 teammax_t1 1.0
 x78_v6_t1 teammin_t1 -1.0
 x78_v6_t1 slots_t1 -1.0
 x78_v6_t1 window_x78 1.0
 x79_v6_t1 obj 0.9707467000517984
 x79_v6_t1 one_v6 1.0
 x79_v6_t1 teammax_t1 1.0
 x79_v6_t1 teammin_t1 -1.0
 x79_v6_t1 slots_t1 -1.0
 x79_v6_t1 window_x79 1.0
 x80_v6_t1 obj 1.036180394123817
 x80_v6_t1 one_v6 1.0
 x80_v6_t1 teammax_t1 1.0
 x80_v6_t1 teammin_t1 -1.0
 x80_v6_t1 slots_t1 -1.0
 x80_v6_t1 window_x80 1.0
 x81_v0_t2 obj 1.3389220689089885
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x82_v0_t2 obj 1.314226350071758
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x83_v0_t2 obj 1.3272557775707416
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x84_v0_t2 obj 1.721782852268384
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x85_v0_t2 obj 1.3555556812168874
 x85_v0_t2 one_v0 1.0
 x85_v0_t2 teammax_t2 1.0
 x85_v0_t2 teammin_t2 -1.0
 x85_v0_t2 slots_t2 -1.0
 x85_v0_t2 window_x85 1.0
 x86_v1_t2 obj 0.7972463058317906
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x87_v1_t2 obj 0.7948471701389658
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x88_v1_t2 obj 0.8145359797414686
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x89_v1_t2 obj 0.7973279219276275
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x90_v1_t2 obj 0.8161822418807343
 x90_v1_t2 one_v1 1.0
 x90_v1_t2 teammax_t2 1.0
 x90_v1_t2 teammin_t2 -1.0
 x90_v1_t2 slots_t2 -1.0
 x90_v1_t2 window_x90 1.0
 x91_v1_t2 obj 0.902823723735835
 x91_v1_t2 one_v1 1.0
 x91_v1_t2 teammax_t2 1.0
 x91_v1_t2 teammin_t2 -1.0
 x91_v1_t2 slots_t2 -1.0
 x91_v1_t2 window_x91 1.0
 x92_v1_t2 obj 0.8334433482782263
 x92_v1_t2 one_v1 1.0
 x92_v1_t2 teammax_t2 1.0
 x92_v1_t2 teammin_t2 -1.0
 x92_v1_t2 slots_t2 -1.0
 x92_v1_t2 window_x92 1.0
 x93_v2_t2 obj 0.9520735794765048
 x93_v2_t2 one_v2 1.0
 x93_v2_t2 teammax_t2 1.0
 x93_v2_t2 teammin_t2 -1.0
 x93_v2_t2 slots_t2 -1.0
 x93_v2_t2 window_x93 1.0
 x94_v2_t2 obj 0.940087782019526
 x94_v2_t2 one_v2 1.0
 x94_v2_t2 teammax_t2 1.0
 x94_v2_t2 teammin_t2 -1.0
 x94_v2_t2 slots_t2 -1.0
 x94_v2_t2 window_x94 1.0
 x95_v2_t2 obj 0.9593198515136847
 x95_v2_t2 one_v2 1.0
 x95_v2_t2 teammax_t2 1.0
 x95_v2_t2 teammin_t2 -1.0
 x95_v2_t2 slots_t2 -1.0
 x95_v2_t2 window_x95 1.0
 x96_v2_t2 obj 1.1694379377953132
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x97_v3_t2 obj 0.92040921528951
 x97_v3_t2 one_v3 1.0
 x97_v3_t2 teammax_t2 1.0
 x97_v3_t2 teammin_t2 -1.0
 x97_v3_t2 slots_t2 -1.0
 x97_v3_t2 window_x97 1.0
 x98_v3_t2 obj 0.9038024401557114
 x98_v3_t2 one_v3 1.0
 x98_v3_t2 teammax_t2 1.0
 x98_v3_t2 teammin_t2 -1.0
 x98_v3_t2 slots_t2 -1.0
 x98_v3_t2 window_x98 1.0
 x99_v4_t2 obj 0.7998002046119017
 x99_v4_t2 one_v4 1.0
 x99_v4_t2 teammax_t2 1.0
 x99_v4_t2 teammin_t2 -1.0
 x99_v4_t2 slots_t2 -1.0
 x99_v4_t2 window_x99 1.0
 x100_v4_t2 obj 0.8001705054939279
 x100_v4_t2 one_v4 1.0
 x100_v4_t2 teammax_t2 1.0
 x100_v4_t2 teammin_t2 -1.0
 x100_v4_t2 slots_t2 -1.0
 x100_v4_t2 window_x100 1.0
 x101_v4_t2 obj 0.8440639135895536
 x101_v4_t2 one_v4 1.0
 x101_v4_t2 teammax_t2 1.0
 x101_v4_t2 teammin_t2 -1.0
 x101_v4_t2 slots_t2 -1.0
 x101_v4_t2 window_x101 1.0
 x102_v4_t2 obj 0.8172491119234929
 x102_v4_t2 one_v4 1.0
 x102_v4_t2 teammax_t2 1.0
 x102_v4_t2 teammin_t2 -1.0
 x102_v4_t2 slots_t2 -1.0
 x102_v4_t2 window_x102 1.0
 x103_v4_t2 obj 0.8180848934747285
 x103_v4_t2 one_v4 1.0
 x103_v4_t2 teammax_t2 1.0
 x103_v4_t2 teammin_t2 -1.0
 x103_v4_t2 slots_t2 -1.0
 x103_v4_t2 window_x103 1.0
 x104_v4_t2 obj 0.8484351997097598
 x104_v4_t2 one_v4 1.0
 x104_v4_t2 teammax_t2 1.0
 x104_v4_t2 teammin_t2 -1.0
 x104_v4_t2 slots_t2 -1.0
 x104_v4_t2 window_x104 1.0
 x105_v5_t2 obj 0.8313164711595649
 x105_v5_t2 one_v5 1.0
 x105_v5_t2 teammax_t2 1.0
 x105_v5_t2 teammin_t2 -1.0
 x105_v5_t2 slots_t2 -1.0
 x105_v5_t2 window_x105 1.0
 x106_v5_t2 obj 0.8329408113519414
 x106_v5_t2 one_v5 1.0
 x106_v5_t2 teammax_t2 1.0
 x106_v5_t2 teammin_t2 -1.0
 x106_v5_t2 slots_t2 -1.0
 x106_v5_t2 window_x106 1.0
 x107_v5_t2 obj 0.856317902508481
 x107_v5_t2 one_v5 1.0
 x107_v5_t2 teammax_t2 1.0
 x107_v5_t2 teammin_t2 -1.0
 x107_v5_t2 slots_t2 -1.0
 x107_v5_t2 window_x107 1.0
 x108_v5_t2 obj 0.8431595858789093
 x108_v5_t2 one_v5 1.0
 x108_v5_t2 teammax_t2 1.0
 x108_v5_t2 teammin_t2 -1.0
 x108_v5_t2 slots_t2 -1.0
 x108_v5_t2 window_x108 1.0
 x109_v5_t2 obj 0.8551100595586989
 x109_v5_t2 one_v5 1.0
 x109_v5_t2 teammax_t2 1.0
 x109_v5_t2 teammin_t2 -1.0
 x109_v5_t2 slots_t2 -1.0
 x109_v5_t2 window_x109 1.0
 x110_v5_t2 obj 0.8732158166964441
 x110_v5_t2 one_v5 1.0
 x110_v5_t2 teammax_t2 1.0
 x110_v5_t2 teammin_t2 -1.0
 x110_v5_t2 slots_t2 -1.0
 x110_v5_t2 window_x110 1.0
 x111_v5_t2 obj 0.9071780206923681
 x111_v5_t2 one_v5 1.0
 x111_v5_t2 teammax_t2 1.0
 x111_v5_t2 teammin_t2 -1.0
 x111_v5_t2 slots_t2 -1.0
 x111_v5_t2 window_x111 1.0
 x112_v6_t2 obj 1.2382273196601303
 x112_v6_t2 one_v6 1.0
 x112_v6_t2 teammax_t2 1.0
 x112_v6_t2 teammin_t2 -1.0
 x112_v6_t2 slots_t2 -1.0
 x112_v6_t2 window_x112 1.0
 x113_v6_t2 obj 1.2760716280625308
 x113_v6_t2 one_v6 1.0
 x113_v6_t2 teammax_t2 1.0
 x113_v6_t2 teammin_t2 -1.0
 x113_v6_t2 slots_t2 -1.0
 x113_v6_t2 window_x113 1.0
 x114_v6_t2 obj 1.2805217678552703
 x114_v6_t2 one_v6 1.0
 x114_v6_t2 teammax_t2 1.0
 x114_v6_t2 teammin_t2 -1.0
 x114_v6_t2 slots_t2 -1.0
 x114_v6_t2 window_x114 1.0
 x115_v6_t2 obj 1.2530598619667703
 x115_v6_t2 one_v6 1.0
 x115_v6_t2 teammax_t2 1.0
 x115_v6_t2 teammin_t2 -1.0
 x115_v6_t2 slots_t2 -1.0
 x115_v6_t2 window_x115 1.0
 x116_v6_t2 obj 1.242420501324863
 x116_v6_t2 one_v6 1.0
 x116_v6_t2 teammax_t2 1.0
 x116_v6_t2 teammin_t2 -1.0
 x116_v6_t2 slots_t2 -1.0
 x116_v6_t2 window_x116 1.0
 x117_v6_t2 obj 1.2524456277115217
 x117_v6_t2 one_v6 1.0
 x117_v6_t2 teammax_t2 1.0
 x117_v6_t2 teammin_t2 -1.0
 x117_v6_t2 slots_t2 -1.0
 x117_v6_t2 window_x117 1.0
 x118_v6_t2 obj 1.2749303414333046
 x118_v6_t2 one_v6 1.0
 x118_v6_t2 teammax_t2 1.0
 x118_v6_t2 teammin_t2 -1.0
 x118_v6_t2 slots_t2 -1.0
 x118_v6_t2 window_x118 1.0
 x119_v6_t2 obj 1.3395775751975696
 x119_v6_t2 one_v6 1.0
 x119_v6_t2 teammax_t2 1.0
 x119_v6_t2 teammin_t2 -1.0
 x119_v6_t2 slots_t2 -1.0
 x119_v6_t2 window_x119 1.0
 x120_v0_t3 obj 1.2643393375205685
 x120_v0_t3 one_v0 1.0
 x120_v0_t3 teammax_t3 1.0
 x120_v0_t3 teammin_t3 -1.0
 x120_v0_t3 slots_t3 -1.0
 x120_v0_t3 window_x120 1.0
 x121_v0_t3 obj 1.3197742462304949
 x121_v0_t3 one_v0 1.0
 x121_v0_t3 teammax_t3 1.0
 x121_v0_t3 teammin_t3 -1.0
 x121_v0_t3 slots_t3 -1.0
 x121_v0_t3 window_x121 1.0
 x122_v0_t3 obj 1.2548974376808255
 x122_v0_t3 one_v0 1.0
 x122_v0_t3 teammax_t3 1.0
 x122_v0_t3 teammin_t3 -1.0
 x122_v0_t3 slots_t3 -1.0
 x122_v0_t3 window_x122 1.0
 x123_v0_t3 obj 1.6426427143118734
 x123_v0_t3 one_v0 1.0
 x123_v0_t3 teammax_t3 1.0
 x123_v0_t3 teammin_t3 -1.0
 x123_v0_t3 slots_t3 -1.0
 x123_v0_t3 window_x123 1.0
 x124_v0_t3 obj 1.2801564416250335
 x124_v0_t3 one_v0 1.0
 x124_v0_t3 teammax_t3 1.0
 x124_v0_t3 teammin_t3 -1.0
 x124_v0_t3 slots_t3 -1.0
 x124_v0_t3 window_x124 1.0
 x125_v1_t3 obj 0.7238434142304453
 x125_v1_t3 one_v1 1.0
 x125_v1_t3 teammax_t3 1.0
 x125_v1_t3 teammin_t3 -1.0
 x125_v1_t3 slots_t3 -1.0
 x125_v1_t3 window_x125 1.0
 x126_v1_t3 obj 0.7407392051064134
 x126_v1_t3 one_v1 1.0
 x126_v1_t3 teammax_t3 1.0
 x126_v1_t3 teammin_t3 -1.0
 x126_v1_t3 slots_t3 -1.0
 x126_v1_t3 window_x126 1.0
 x127_v1_t3 obj 0.7242863987571453
 x127_v1_t3 one_v1 1.0
 x127_v1_t3 teammax_t3 1.0
 x127_v1_t3 teammin_t3 -1.0
 x127_v1_t3 slots_t3 -1.0
 x127_v1_t3 window_x127 1.0
 x128_v1_t3 obj 0.7435523405355604
 x128_v1_t3 one_v1 1.0
 x128_v1_t3 teammax_t3 1.0
 x128_v1_t3 teammin_t3 -1.0
 x128_v1_t3 slots_t3 -1.0
 x128_v1_t3 window_x128 1.0
 x129_v1_t3 obj 0.8279397260500608
 x129_v1_t3 one_v1 1.0
 x129_v1_t3 teammax_t3 1.0
 x129_v1_t3 teammin_t3 -1.0
 x129_v1_t3 slots_t3 -1.0
 x129_v1_t3 window_x129 1.0
 x130_v1_t3 obj 0.7591016035170358
 x130_v1_t3 one_v1 1.0
 x130_v1_t3 teammax_t3 1.0
 x130_v1_t3 teammin_t3 -1.0
 x130_v1_t3 slots_t3 -1.0
 x130_v1_t3 window_x130 1.0
 x131_v2_t3 obj 0.8399182612933379
 x131_v2_t3 one_v2 1.0
 x131_v2_t3 teammax_t3 1.0
 x131_v2_t3 teammin_t3 -1.0
 x131_v2_t3 slots_t3 -1.0
 x131_v2_t3 window_x131 1.0
 x132_v2_t3 obj 0.8105780358568011
 x132_v2_t3 one_v2 1.0
 x132_v2_t3 teammax_t3 1.0
 x132_v2_t3 teammin_t3 -1.0
 x132_v2_t3 slots_t3 -1.0
 x132_v2_t3 window_x132 1.0
 x133_v2_t3 obj 0.8473892473589775
 x133_v2_t3 one_v2 1.0
 x133_v2_t3 teammax_t3 1.0
 x133_v2_t3 teammin_t3 -1.0
 x133_v2_t3 slots_t3 -1.0
 x133_v2_t3 window_x133 1.0
 x134_v2_t3 obj 1.0587103999815537
 x134_v2_t3 one_v2 1.0
 x134_v2_t3 teammax_t3 1.0
 x134_v2_t3 teammin_t3 -1.0
 x134_v2_t3 slots_t3 -1.0
 x134_v2_t3 window_x134 1.0
 x135_v3_t3 obj 0.8416451876653661
 x135_v3_t3 one_v3 1.0
 x135_v3_t3 teammax_t3 1.0
 x135_v3_t3 teammin_t3 -1.0
 x135_v3_t3 slots_t3 -1.0
 x135_v3_t3 window_x135 1.0
 x136_v3_t3 obj 0.8054178760496711
 x136_v3_t3 one_v3 1.0
 x136_v3_t3 teammax_t3 1.0
 x136_v3_t3 teammin_t3 -1.0
 x136_v3_t3 slots_t3 -1.0
 x136_v3_t3 window_x136 1.0
 x137_v3_t3 obj 1.2932633695534281
 x137_v3_t3 one_v3 1.0
 x137_v3_t3 teammax_t3 1.0
 x137_v3_t3 teammin_t3 -1.0
 x137_v3_t3 slots_t3 -1.0
 x137_v3_t3 window_x137 1.0
 x138_v4_t3 obj 0.7311963394020742
 x138_v4_t3 one_v4 1.0
 x138_v4_t3 teammax_t3 1.0
 x138_v4_t3 teammin_t3 -1.0
 x138_v4_t3 slots_t3 -1.0
 x138_v4_t3 window_x138 1.0
 x139_v4_t3 obj 0.7304403083604614
 x139_v4_t3 one_v4 1.0
 x139_v4_t3 teammax_t3 1.0
 x139_v4_t3 teammin_t3 -1.0
 x139_v4_t3 slots_t3 -1.0
 x139_v4_t3 window_x139 1.0
 x140_v4_t3 obj 0.7749321933512907
 x140_v4_t3 one_v4 1.0
 x140_v4_t3 teammax_t3 1.0
 x140_v4_t3 teammin_t3 -1.0
 x140_v4_t3 slots_t3 -1.0
 x140_v4_t3 window_x140 1.0
 x141_v4_t3 obj 0.7476126089111881
 x141_v4_t3 one_v4 1.0
 x141_v4_t3 teammax_t3 1.0
 x141_v4_t3 teammin_t3 -1.0
 x141_v4_t3 slots_t3 -1.0
 x141_v4_t3 window_x141 1.0
 x142_v4_t3 obj 0.7494499165686918
 x142_v4_t3 one_v4 1.0
 x142_v4_t3 teammax_t3 1.0
 x142_v4_t3 teammin_t3 -1.0
 x142_v4_t3 slots_t3 -1.0
 x142_v4_t3 window_x142 1.0
 x143_v4_t3 obj 0.7803058090991428
 x143_v4_t3 one_v4 1.0
 x143_v4_t3 teammax_t3 1.0
 x143_v4_t3 teammin_t3 -1.0
 x143_v4_t3 slots_t3 -1.0
 x143_v4_t3 window_x143 1.0
 x144_v5_t3 obj 0.7484240757619786
 x144_v5_t3 one_v5 1.0
 x144_v5_t3 teammax_t3 1.0
 x144_v5_t3 teammin_t3 -1.0
 x144_v5_t3 slots_t3 -1.0
 x144_v5_t3 window_x144 1.0
 x145_v5_t3 obj 0.7489397736903745
 x145_v5_t3 one_v5 1.0
 x145_v5_t3 teammax_t3 1.0
 x145_v5_t3 teammin_t3 -1.0
 x145_v5_t3 slots_t3 -1.0
 x145_v5_t3 window_x145 1.0
 x146_v5_t3 obj 0.7728248829731639
 x146_v5_t3 one_v5 1.0
 x146_v5_t3 teammax_t3 1.0
 x146_v5_t3 teammin_t3 -1.0
 x146_v5_t3 slots_t3 -1.0
 x146_v5_t3 window_x146 1.0
 x147_v5_t3 obj 0.7505581498112612
 x147_v5_t3 one_v5 1.0
 x147_v5_t3 teammax_t3 1.0
 x147_v5_t3 teammin_t3 -1.0
 x147_v5_t3 slots_t3 -1.0
 x147_v5_t3 window_x147 1.0
 x148_v5_t3 obj 0.7602985595503031
 x148_v5_t3 one_v5 1.0
 x148_v5_t3 teammax_t3 1.0
 x148_v5_t3 teammin_t3 -1.0
 x148_v5_t3 slots_t3 -1.0
 x148_v5_t3 window_x148 1.0
 x149_v5_t3 obj 0.7721982863333521
 x149_v5_t3 one_v5 1.0
 x149_v5_t3 teammax_t3 1.0
 x149_v5_t3 teammin_t3 -1.0
 x149_v5_t3 slots_t3 -1.0
 x149_v5_t3 window_x149 1.0
 x150_v5_t3 obj 0.7908369600139495
 x150_v5_t3 one_v5 1.0
 x150_v5_t3 teammax_t3 1.0
 x150_v5_t3 teammin_t3 -1.0
 x150_v5_t3 slots_t3 -1.0
 x150_v5_t3 window_x150 1.0
 x151_v5_t3 obj 0.825267381875303
 x151_v5_t3 one_v5 1.0
 x151_v5_t3 teammax_t3 1.0
 x151_v5_t3 teammin_t3 -1.0
 x151_v5_t3 slots_t3 -1.0
 x151_v5_t3 window_x151 1.0
 x152_v6_t3 obj 1.0778561338108852
 x152_v6_t3 one_v6 1.0
 x152_v6_t3 teammax_t3 1.0
 x152_v6_t3 teammin_t3 -1.0
 x152_v6_t3 slots_t3 -1.0
 x152_v6_t3 window_x152 1.0
 x153_v6_t3 obj 1.5410567836990932
 x153_v6_t3 one_v6 1.0
 x153_v6_t3 teammax_t3 1.0
 x153_v6_t3 teammin_t3 -1.0
 x153_v6_t3 slots_t3 -1.0
 x153_v6_t3 window_x153 1.0
 x154_v6_t3 obj 1.1199811051478612
 x154_v6_t3 one_v6 1.0
 x154_v6_t3 teammax_t3 1.0
 x154_v6_t3 teammin_t3 -1.0
 x154_v6_t3 slots_t3 -1.0
 x154_v6_t3 window_x154 1.0
 x155_v6_t3 obj 1.0925188714947105
 x155_v6_t3 one_v6 1.0
 x155_v6_t3 teammax_t3 1.0
 x155_v6_t3 teammin_t3 -1.0
 x155_v6_t3 slots_t3 -1.0
 x155_v6_t3 window_x155 1.0
 x156_v6_t3 obj 1.0822166974695606
 x156_v6_t3 one_v6 1.0
 x156_v6_t3 teammax_t3 1.0
 x156_v6_t3 teammin_t3 -1.0
 x156_v6_t3 slots_t3 -1.0
 x156_v6_t3 window_x156 1.0
 x157_v6_t3 obj 1.0919906362058571
 x157_v6_t3 one_v6 1.0
 x157_v6_t3 teammax_t3 1.0
 x157_v6_t3 teammin_t3 -1.0
 x157_v6_t3 slots_t3 -1.0
 x157_v6_t3 window_x157 1.0
 x158_v6_t3 obj 1.1145923133123925
 x158_v6_t3 one_v6 1.0
 x158_v6_t3 teammax_t3 1.0
 x158_v6_t3 teammin_t3 -1.0
 x158_v6_t3 slots_t3 -1.0
 x158_v6_t3 window_x158 1.0
 x159_v6_t3 obj 1.179497465062427
 x159_v6_t3 one_v6 1.0
 x159_v6_t3 teammax_t3 1.0
 x159_v6_t3 teammin_t3 -1.0
 x159_v6_t3 slots_t3 -1.0
 x159_v6_t3 window_x159 1.0
 x160_v0_t0 obj 1.495951136962605
 x160_v0_t0 one_v0 1.0
 x160_v0_t0 teammax_t0 1.0
 x160_v0_t0 teammin_t0 -1.0
 x160_v0_t0 slots_t0 -1.0
 x160_v0_t0 window_x160 1.0
 x161_v0_t0 obj 1.495951136962605
 x161_v0_t0 one_v0 1.0
 x161_v0_t0 teammax_t0 1.0
 x161_v0_t0 teammin_t0 -1.0
 x161_v0_t0 slots_t0 -1.0
 x161_v0_t0 window_x161 1.0
 x162_v0_t0 obj 1.5602134605862403
 x162_v0_t0 one_v0 1.0
 x162_v0_t0 teammax_t0 1.0
 x162_v0_t0 teammin_t0 -1.0
 x162_v0_t0 slots_t0 -1.0
 x162_v0_t0 window_x162 1.0
 x163_v0_t0 obj 1.4211790274585656
 x163_v0_t0 one_v0 1.0
 x163_v0_t0 teammax_t0 1.0
 x163_v0_t0 teammin_t0 -1.0
 x163_v0_t0 slots_t0 -1.0
 x163_v0_t0 window_x163 1.0
 x164_v0_t0 obj 1.5963609270028645
 x164_v0_t0 one_v0 1.0
 x164_v0_t0 teammax_t0 1.0
 x164_v0_t0 teammin_t0 -1.0
 x164_v0_t0 slots_t0 -1.0
 x164_v0_t0 window_x164 1.0
 x165_v1_t0 obj 0.8402643115216932
 x165_v1_t0 one_v1 1.0
 x165_v1_t0 teammax_t0 1.0
 x165_v1_t0 teammin_t0 -1.0
 x165_v1_t0 slots_t0 -1.0
 x165_v1_t0 window_x165 1.0
 x166_v1_t0 obj 0.9032049160269731
 x166_v1_t0 one_v1 1.0
 x166_v1_t0 teammax_t0 1.0
 x166_v1_t0 teammin_t0 -1.0
 x166_v1_t0 slots_t0 -1.0
 x166_v1_t0 window_x166 1.0
 x167_v1_t0 obj 1.0478980728768879
 x167_v1_t0 one_v1 1.0
 x167_v1_t0 teammax_t0 1.0
 x167_v1_t0 teammin_t0 -1.0
 x167_v1_t0 slots_t0 -1.0
 x167_v1_t0 window_x167 1.0
 x168_v1_t0 obj 1.2362317923102348
 x168_v1_t0 one_v1 1.0
 x168_v1_t0 teammax_t0 1.0
 x168_v1_t0 teammin_t0 -1.0
 x168_v1_t0 slots_t0 -1.0
 x168_v1_t0 window_x168 1.0
 x169_v1_t0 obj 1.0670970694909194
 x169_v1_t0 one_v1 1.0
 x169_v1_t0 teammax_t0 1.0
 x169_v1_t0 teammin_t0 -1.0
 x169_v1_t0 slots_t0 -1.0
 x169_v1_t0 window_x169 1.0
 x170_v2_t0 obj 1.2223088810988516
 x170_v2_t0 one_v2 1.0
 x170_v2_t0 teammax_t0 1.0
 x170_v2_t0 teammin_t0 -1.0
 x170_v2_t0 slots_t0 -1.0
 x170_v2_t0 window_x170 1.0
 x171_v2_t0 obj 0.9730940926852848
 x171_v2_t0 one_v2 1.0
 x171_v2_t0 teammax_t0 1.0
 x171_v2_t0 teammin_t0 -1.0
 x171_v2_t0 slots_t0 -1.0
 x171_v2_t0 window_x171 1.0
 x172_v2_t0 obj 1.2359432619391013
 x172_v2_t0 one_v2 1.0
 x172_v2_t0 teammax_t0 1.0
 x172_v2_t0 teammin_t0 -1.0
 x172_v2_t0 slots_t0 -1.0
 x172_v2_t0 window_x172 1.0
 x173_v2_t0 obj 1.0035979307673408
 x173_v2_t0 one_v2 1.0
 x173_v2_t0 teammax_t0 1.0
 x173_v2_t0 teammin_t0 -1.0
 x173_v2_t0 slots_t0 -1.0
 x173_v2_t0 window_x173 1.0
 x174_v2_t0 obj 1.046690386556731
 x174_v2_t0 one_v2 1.0
 x174_v2_t0 teammax_t0 1.0
 x174_v2_t0 teammin_t0 -1.0
 x174_v2_t0 slots_t0 -1.0
 x174_v2_t0 window_x174 1.0
 x175_v3_t0 obj 0.964808609513065
 x175_v3_t0 one_v3 1.0
 x175_v3_t0 teammax_t0 1.0
 x175_v3_t0 teammin_t0 -1.0
 x175_v3_t0 slots_t0 -1.0
 x175_v3_t0 window_x175 1.0
 x176_v3_t0 obj 1.1438753248185078
 x176_v3_t0 one_v3 1.0
 x176_v3_t0 teammax_t0 1.0
 x176_v3_t0 teammin_t0 -1.0
 x176_v3_t0 slots_t0 -1.0
 x176_v3_t0 window_x176 1.0
 x177_v3_t0 obj 0.9943956419097786
 x177_v3_t0 one_v3 1.0
 x177_v3_t0 teammax_t0 1.0
 x177_v3_t0 teammin_t0 -1.0
 x177_v3_t0 slots_t0 -1.0
 x177_v3_t0 window_x177 1.0
 x178_v3_t0 obj 1.190762576322706
 x178_v3_t0 one_v3 1.0
 x178_v3_t0 teammax_t0 1.0
 x178_v3_t0 teammin_t0 -1.0
 x178_v3_t0 slots_t0 -1.0
 x178_v3_t0 window_x178 1.0
 x179_v3_t0 obj 1.0615709129810351
 x179_v3_t0 one_v3 1.0
 x179_v3_t0 teammax_t0 1.0
 x179_v3_t0 teammin_t0 -1.0
 x179_v3_t0 slots_t0 -1.0
 x179_v3_t0 window_x179 1.0
 x180_v4_t0 obj 0.9371133467366127
 x180_v4_t0 one_v4 1.0
 x180_v4_t0 teammax_t0 1.0
 x180_v4_t0 teammin_t0 -1.0
 x180_v4_t0 slots_t0 -1.0
 x180_v4_t0 window_x180 1.0
 x181_v4_t0 obj 1.133546493571784
 x181_v4_t0 one_v4 1.0
 x181_v4_t0 teammax_t0 1.0
 x181_v4_t0 teammin_t0 -1.0
 x181_v4_t0 slots_t0 -1.0
 x181_v4_t0 window_x181 1.0
 x182_v4_t0 obj 1.3178080417379237
 x182_v4_t0 one_v4 1.0
 x182_v4_t0 teammax_t0 1.0
 x182_v4_t0 teammin_t0 -1.0
 x182_v4_t0 slots_t0 -1.0
 x182_v4_t0 window_x182 1.0
 x183_v4_t0 obj 1.1608292051402322
 x183_v4_t0 one_v4 1.0
 x183_v4_t0 teammax_t0 1.0
 x183_v4_t0 teammin_t0 -1.0
 x183_v4_t0 slots_t0 -1.0
 x183_v4_t0 window_x183 1.0
 x184_v4_t0 obj 1.4689752205283795
 x184_v4_t0 one_v4 1.0
 x184_v4_t0 teammax_t0 1.0
 x184_v4_t0 teammin_t0 -1.0
 x184_v4_t0 slots_t0 -1.0
 x184_v4_t0 window_x184 1.0
 x185_v5_t0 obj 0.9662463430698414
 x185_v5_t0 one_v5 1.0
 x185_v5_t0 teammax_t0 1.0
 x185_v5_t0 teammin_t0 -1.0
 x185_v5_t0 slots_t0 -1.0
 x185_v5_t0 window_x185 1.0
 x186_v5_t0 obj 1.178625936135008
 x186_v5_t0 one_v5 1.0
 x186_v5_t0 teammax_t0 1.0
 x186_v5_t0 teammin_t0 -1.0
 x186_v5_t0 slots_t0 -1.0
 x186_v5_t0 window_x186 1.0
 x187_v5_t0 obj 1.3873222804853707
 x187_v5_t0 one_v5 1.0
 x187_v5_t0 teammax_t0 1.0
 x187_v5_t0 teammin_t0 -1.0
 x187_v5_t0 slots_t0 -1.0
 x187_v5_t0 window_x187 1.0
 x188_v5_t0 obj 1.1950842651395766
 x188_v5_t0 one_v5 1.0
 x188_v5_t0 teammax_t0 1.0
 x188_v5_t0 teammin_t0 -1.0
 x188_v5_t0 slots_t0 -1.0
 x188_v5_t0 window_x188 1.0
 x189_v5_t0 obj 1.5476308365153186
 x189_v5_t0 one_v5 1.0
 x189_v5_t0 teammax_t0 1.0
 x189_v5_t0 teammin_t0 -1.0
 x189_v5_t0 slots_t0 -1.0
 x189_v5_t0 window_x189 1.0
 x190_v6_t0 obj 1.2533704927503408
 x190_v6_t0 one_v6 1.0
 x190_v6_t0 teammax_t0 1.0
 x190_v6_t0 teammin_t0 -1.0
 x190_v6_t0 slots_t0 -1.0
 x190_v6_t0 window_x190 1.0
 x191_v6_t0 obj 1.260822022339783
 x191_v6_t0 one_v6 1.0
 x191_v6_t0 teammax_t0 1.0
 x191_v6_t0 teammin_t0 -1.0
 x191_v6_t0 slots_t0 -1.0
 x191_v6_t0 window_x191 1.0
 x192_v6_t0 obj 1.4126504962896087
 x192_v6_t0 one_v6 1.0
 x192_v6_t0 teammax_t0 1.0
 x192_v6_t0 teammin_t0 -1.0
 x192_v6_t0 slots_t0 -1.0
 x192_v6_t0 window_x192 1.0
 x193_v6_t0 obj 1.4207925246570485
 x193_v6_t0 one_v6 1.0
 x193_v6_t0 teammax_t0 1.0
 x193_v6_t0 teammin_t0 -1.0
 x193_v6_t0 slots_t0 -1.0
 x193_v6_t0 window_x193 1.0
 x194_v6_t0 obj 1.2785099913810294
 x194_v6_t0 one_v6 1.0
 x194_v6_t0 teammax_t0 1.0
 x194_v6_t0 teammin_t0 -1.0
 x194_v6_t0 slots_t0 -1.0
 x194_v6_t0 window_x194 1.0
 x195_v0_t1 obj 1.1745849488905846
 x195_v0_t1 one_v0 1.0
 x195_v0_t1 teammax_t1 1.0
 x195_v0_t1 teammin_t1 -1.0
 x195_v0_t1 slots_t1 -1.0
 x195_v0_t1 window_x195 1.0
 x196_v0_t1 obj 1.1788619573919066
 x196_v0_t1 one_v0 1.0
 x196_v0_t1 teammax_t1 1.0
 x196_v0_t1 teammin_t1 -1.0
 x196_v0_t1 slots_t1 -1.0
 x196_v0_t1 window_x196 1.0
 x197_v0_t1 obj 1.2107324153072092
 x197_v0_t1 one_v0 1.0
 x197_v0_t1 teammax_t1 1.0
 x197_v0_t1 teammin_t1 -1.0
 x197_v0_t1 slots_t1 -1.0
 x197_v0_t1 window_x197 1.0
 x198_v0_t1 obj 1.2150094238085312
 x198_v0_t1 one_v0 1.0
 x198_v0_t1 teammax_t1 1.0
 x198_v0_t1 teammin_t1 -1.0
 x198_v0_t1 slots_t1 -1.0
 x198_v0_t1 window_x198 1.0
 x199_v0_t1 obj 1.2511006563959302
 x199_v0_t1 one_v0 1.0
 x199_v0_t1 teammax_t1 1.0
 x199_v0_t1 teammin_t1 -1.0
 x199_v0_t1 slots_t1 -1.0
 x199_v0_t1 window_x199 1.0
 x200_v1_t1 obj 0.8110805243845872
 x200_v1_t1 one_v1 1.0
 x200_v1_t1 teammax_t1 1.0
 x200_v1_t1 teammin_t1 -1.0
 x200_v1_t1 slots_t1 -1.0
 x200_v1_t1 window_x200 1.0
 x201_v1_t1 obj 0.8156452460235659
 x201_v1_t1 one_v1 1.0
 x201_v1_t1 teammax_t1 1.0
 x201_v1_t1 teammin_t1 -1.0
 x201_v1_t1 slots_t1 -1.0
 x201_v1_t1 window_x201 1.0
 x202_v1_t1 obj 0.9073645711127625
 x202_v1_t1 one_v1 1.0
 x202_v1_t1 teammax_t1 1.0
 x202_v1_t1 teammin_t1 -1.0
 x202_v1_t1 slots_t1 -1.0
 x202_v1_t1 window_x202 1.0
 x203_v1_t1 obj 0.8726701020801187
 x203_v1_t1 one_v1 1.0
 x203_v1_t1 teammax_t1 1.0
 x203_v1_t1 teammin_t1 -1.0
 x203_v1_t1 slots_t1 -1.0
 x203_v1_t1 window_x203 1.0
 x204_v1_t1 obj 0.8772348237190973
 x204_v1_t1 one_v1 1.0
 x204_v1_t1 teammax_t1 1.0
 x204_v1_t1 teammin_t1 -1.0
 x204_v1_t1 slots_t1 -1.0
 x204_v1_t1 window_x204 1.0
 x205_v2_t1 obj 0.7277942059304708
 x205_v2_t1 one_v2 1.0
 x205_v2_t1 teammax_t1 1.0
 x205_v2_t1 teammin_t1 -1.0
 x205_v2_t1 slots_t1 -1.0
 x205_v2_t1 window_x205 1.0
 x206_v2_t1 obj 0.7329631251585284
 x206_v2_t1 one_v2 1.0
 x206_v2_t1 teammax_t1 1.0
 x206_v2_t1 teammin_t1 -1.0
 x206_v2_t1 slots_t1 -1.0
 x206_v2_t1 window_x206 1.0
 x207_v2_t1 obj 0.9298174557198708
 x207_v2_t1 one_v2 1.0
 x207_v2_t1 teammax_t1 1.0
 x207_v2_t1 teammin_t1 -1.0
 x207_v2_t1 slots_t1 -1.0
 x207_v2_t1 window_x207 1.0
 x208_v2_t1 obj 1.1213249854126617
 x208_v2_t1 one_v2 1.0
 x208_v2_t1 teammax_t1 1.0
 x208_v2_t1 teammin_t1 -1.0
 x208_v2_t1 slots_t1 -1.0
 x208_v2_t1 window_x208 1.0
 x209_v2_t1 obj 1.1264939046407192
 x209_v2_t1 one_v2 1.0
 x209_v2_t1 teammax_t1 1.0
 x209_v2_t1 teammin_t1 -1.0
 x209_v2_t1 slots_t1 -1.0
 x209_v2_t1 window_x209 1.0
 x210_v3_t1 obj 0.744531826819161
 x210_v3_t1 one_v3 1.0
 x210_v3_t1 teammax_t1 1.0
 x210_v3_t1 teammin_t1 -1.0
 x210_v3_t1 slots_t1 -1.0
 x210_v3_t1 window_x210 1.0
 x211_v3_t1 obj 0.7489086760734758
 x211_v3_t1 one_v3 1.0
 x211_v3_t1 teammax_t1 1.0
 x211_v3_t1 teammin_t1 -1.0
 x211_v3_t1 slots_t1 -1.0
 x211_v3_t1 window_x211 1.0
 x212_v3_t1 obj 0.9704857936288023
 x212_v3_t1 one_v3 1.0
 x212_v3_t1 teammax_t1 1.0
 x212_v3_t1 teammin_t1 -1.0
 x212_v3_t1 slots_t1 -1.0
 x212_v3_t1 window_x212 1.0
 x213_v3_t1 obj 0.9704857936288023
 x213_v3_t1 one_v3 1.0
 x213_v3_t1 teammax_t1 1.0
 x213_v3_t1 teammin_t1 -1.0
 x213_v3_t1 slots_t1 -1.0
 x213_v3_t1 window_x213 1.0
 x214_v3_t1 obj 0.9629524692801849
 x214_v3_t1 one_v3 1.0
 x214_v3_t1 teammax_t1 1.0
 x214_v3_t1 teammin_t1 -1.0
 x214_v3_t1 slots_t1 -1.0
 x214_v3_t1 window_x214 1.0
 x215_v4_t1 obj 0.8990987226642966
 x215_v4_t1 one_v4 1.0
 x215_v4_t1 teammax_t1 1.0
 x215_v4_t1 teammin_t1 -1.0
 x215_v4_t1 slots_t1 -1.0
 x215_v4_t1 window_x215 1.0
 x216_v4_t1 obj 0.9086178869051572
 x216_v4_t1 one_v4 1.0
 x216_v4_t1 teammax_t1 1.0
 x216_v4_t1 teammin_t1 -1.0
 x216_v4_t1 slots_t1 -1.0
 x216_v4_t1 window_x216 1.0
 x217_v4_t1 obj 0.9130664167000824
 x217_v4_t1 one_v4 1.0
 x217_v4_t1 teammax_t1 1.0
 x217_v4_t1 teammin_t1 -1.0
 x217_v4_t1 slots_t1 -1.0
 x217_v4_t1 window_x217 1.0
 x218_v4_t1 obj 1.002668658830962
 x218_v4_t1 one_v4 1.0
 x218_v4_t1 teammax_t1 1.0
 x218_v4_t1 teammin_t1 -1.0
 x218_v4_t1 slots_t1 -1.0
 x218_v4_t1 window_x218 1.0
 x219_v4_t1 obj 1.0597850656956136
 x219_v4_t1 one_v4 1.0
 x219_v4_t1 teammax_t1 1.0
 x219_v4_t1 teammin_t1 -1.0
 x219_v4_t1 slots_t1 -1.0
 x219_v4_t1 window_x219 1.0
 x220_v5_t1 obj 0.9318355636989835
 x220_v5_t1 one_v5 1.0
 x220_v5_t1 teammax_t1 1.0
 x220_v5_t1 teammin_t1 -1.0
 x220_v5_t1 slots_t1 -1.0
 x220_v5_t1 window_x220 1.0
 x221_v5_t1 obj 0.9366211177901109
 x221_v5_t1 one_v5 1.0
 x221_v5_t1 teammax_t1 1.0
 x221_v5_t1 teammin_t1 -1.0
 x221_v5_t1 slots_t1 -1.0
 x221_v5_t1 window_x221 1.0
 x222_v5_t1 obj 1.0330466793410173
 x222_v5_t1 one_v5 1.0
 x222_v5_t1 teammax_t1 1.0
 x222_v5_t1 teammin_t1 -1.0
 x222_v5_t1 slots_t1 -1.0
 x222_v5_t1 window_x222 1.0
 x223_v5_t1 obj 1.0921441197289314
 x223_v5_t1 one_v5 1.0
 x223_v5_t1 teammax_t1 1.0
 x223_v5_t1 teammin_t1 -1.0
 x223_v5_t1 slots_t1 -1.0
 x223_v5_t1 window_x223 1.0
 x224_v5_t1 obj 1.096929673820059
 x224_v5_t1 one_v5 1.0
 x224_v5_t1 teammax_t1 1.0
 x224_v5_t1 teammin_t1 -1.0
 x224_v5_t1 slots_t1 -1.0
 x224_v5_t1 window_x224 1.0
 x225_v6_t1 obj 1.0334478872677104
 x225_v6_t1 one_v6 1.0
 x225_v6_t1 teammax_t1 1.0
 x225_v6_t1 teammin_t1 -1.0
 x225_v6_t1 slots_t1 -1.0
 x225_v6_t1 window_x225 1.0
 x226_v6_t1 obj 1.0376781172344136
 x226_v6_t1 one_v6 1.0
 x226_v6_t1 teammax_t1 1.0
 x226_v6_t1 teammin_t1 -1.0
 x226_v6_t1 slots_t1 -1.0
 x226_v6_t1 window_x226 1.0
 x227_v6_t1 obj 1.0415899156351502
 x227_v6_t1 one_v6 1.0
 x227_v6_t1 teammax_t1 1.0
 x227_v6_t1 teammin_t1 -1.0
 x227_v6_t1 slots_t1 -1.0
 x227_v6_t1 window_x227 1.0
 x228_v6_t1 obj 1.0458201456018532
 x228_v6_t1 one_v6 1.0
 x228_v6_t1 teammax_t1 1.0
 x228_v6_t1 teammin_t1 -1.0
 x228_v6_t1 slots_t1 -1.0
 x228_v6_t1 window_x228 1.0
 x229_v6_t1 obj 1.453261179537725
 x229_v6_t1 one_v6 1.0
 x229_v6_t1 teammax_t1 1.0
 x229_v6_t1 teammin_t1 -1.0
 x229_v6_t1 slots_t1 -1.0
 x229_v6_t1 window_x229 1.0
 x230_v0_t2 obj 1.4933289615737726
 x230_v0_t2 one_v0 1.0
 x230_v0_t2 teammax_t2 1.0
 x230_v0_t2 teammin_t2 -1.0
 x230_v0_t2 slots_t2 -1.0
 x230_v0_t2 window_x230 1.0
 x231_v0_t2 obj 1.5294764279903967
 x231_v0_t2 one_v0 1.0
 x231_v0_t2 teammax_t2 1.0
 x231_v0_t2 teammin_t2 -1.0
 x231_v0_t2 slots_t2 -1.0
 x231_v0_t2 window_x231 1.0
 x232_v0_t2 obj 1.5251363127674495
 x232_v0_t2 one_v0 1.0
 x232_v0_t2 teammax_t2 1.0
 x232_v0_t2 teammin_t2 -1.0
 x232_v0_t2 slots_t2 -1.0
 x232_v0_t2 window_x232 1.0
 x233_v0_t2 obj 1.563384438122465
 x233_v0_t2 one_v0 1.0
 x233_v0_t2 teammax_t2 1.0
 x233_v0_t2 teammin_t2 -1.0
 x233_v0_t2 slots_t2 -1.0
 x233_v0_t2 window_x233 1.0
 x234_v0_t2 obj 1.5612837791840743
 x234_v0_t2 one_v0 1.0
 x234_v0_t2 teammax_t2 1.0
 x234_v0_t2 teammin_t2 -1.0
 x234_v0_t2 slots_t2 -1.0
 x234_v0_t2 window_x234 1.0
 x235_v1_t2 obj 0.8748193684101377
 x235_v1_t2 one_v1 1.0
 x235_v1_t2 teammax_t2 1.0
 x235_v1_t2 teammin_t2 -1.0
 x235_v1_t2 slots_t2 -1.0
 x235_v1_t2 window_x235 1.0
 x236_v1_t2 obj 0.9099814433317603
 x236_v1_t2 one_v1 1.0
 x236_v1_t2 teammax_t2 1.0
 x236_v1_t2 teammin_t2 -1.0
 x236_v1_t2 slots_t2 -1.0
 x236_v1_t2 window_x236 1.0
 x237_v1_t2 obj 0.9364089461056693
 x237_v1_t2 one_v1 1.0
 x237_v1_t2 teammax_t2 1.0
 x237_v1_t2 teammin_t2 -1.0
 x237_v1_t2 slots_t2 -1.0
 x237_v1_t2 window_x237 1.0
 x238_v1_t2 obj 0.9715710210272918
 x238_v1_t2 one_v1 1.0
 x238_v1_t2 teammax_t2 1.0
 x238_v1_t2 teammin_t2 -1.0
 x238_v1_t2 slots_t2 -1.0
 x238_v1_t2 window_x238 1.0
 x239_v1_t2 obj 1.0318702670061966
 x239_v1_t2 one_v1 1.0
 x239_v1_t2 teammax_t2 1.0
 x239_v1_t2 teammin_t2 -1.0
 x239_v1_t2 slots_t2 -1.0
 x239_v1_t2 window_x239 1.0
 x240_v2_t2 obj 1.1023525537870849
 x240_v2_t2 one_v2 1.0
 x240_v2_t2 teammax_t2 1.0
 x240_v2_t2 teammin_t2 -1.0
 x240_v2_t2 slots_t2 -1.0
 x240_v2_t2 window_x240 1.0
 x241_v2_t2 obj 1.1445595485373934
 x241_v2_t2 one_v2 1.0
 x241_v2_t2 teammax_t2 1.0
 x241_v2_t2 teammin_t2 -1.0
 x241_v2_t2 slots_t2 -1.0
 x241_v2_t2 window_x241 1.0
 x242_v2_t2 obj 1.1985711927166969
 x242_v2_t2 one_v2 1.0
 x242_v2_t2 teammax_t2 1.0
 x242_v2_t2 teammin_t2 -1.0
 x242_v2_t2 slots_t2 -1.0
 x242_v2_t2 window_x242 1.0
 x243_v2_t2 obj 1.2290777782683122
 x243_v2_t2 one_v2 1.0
 x243_v2_t2 teammax_t2 1.0
 x243_v2_t2 teammin_t2 -1.0
 x243_v2_t2 slots_t2 -1.0
 x243_v2_t2 window_x243 1.0
 x244_v2_t2 obj 1.2528959143968528
 x244_v2_t2 one_v2 1.0
 x244_v2_t2 teammax_t2 1.0
 x244_v2_t2 teammin_t2 -1.0
 x244_v2_t2 slots_t2 -1.0
 x244_v2_t2 window_x244 1.0
 x245_v3_t2 obj 1.300100288477494
 x245_v3_t2 one_v3 1.0
 x245_v3_t2 teammax_t2 1.0
 x245_v3_t2 teammin_t2 -1.0
 x245_v3_t2 slots_t2 -1.0
 x245_v3_t2 window_x245 1.0
 x246_v3_t2 obj 1.0695237128426576
 x246_v3_t2 one_v3 1.0
 x246_v3_t2 teammax_t2 1.0
 x246_v3_t2 teammin_t2 -1.0
 x246_v3_t2 slots_t2 -1.0
 x246_v3_t2 window_x246 1.0
 x247_v3_t2 obj 1.1024952032404352
 x247_v3_t2 one_v3 1.0
 x247_v3_t2 teammax_t2 1.0
 x247_v3_t2 teammin_t2 -1.0
 x247_v3_t2 slots_t2 -1.0
 x247_v3_t2 window_x247 1.0
 x248_v3_t2 obj 1.1425079015981703
 x248_v3_t2 one_v3 1.0
 x248_v3_t2 teammax_t2 1.0
 x248_v3_t2 teammin_t2 -1.0
 x248_v3_t2 slots_t2 -1.0
 x248_v3_t2 window_x248 1.0
 x249_v3_t2 obj 1.1646055223793457
 x249_v3_t2 one_v3 1.0
 x249_v3_t2 teammax_t2 1.0
 x249_v3_t2 teammin_t2 -1.0
 x249_v3_t2 slots_t2 -1.0
 x249_v3_t2 window_x249 1.0
 x250_v4_t2 obj 0.9662210609568375
 x250_v4_t2 one_v4 1.0
 x250_v4_t2 teammax_t2 1.0
 x250_v4_t2 teammin_t2 -1.0
 x250_v4_t2 slots_t2 -1.0
 x250_v4_t2 window_x250 1.0
 x251_v4_t2 obj 1.000028343603713
 x251_v4_t2 one_v4 1.0
 x251_v4_t2 teammax_t2 1.0
 x251_v4_t2 teammin_t2 -1.0
 x251_v4_t2 slots_t2 -1.0
 x251_v4_t2 window_x251 1.0
 x252_v4_t2 obj 1.1245234091656446
 x252_v4_t2 one_v4 1.0
 x252_v4_t2 teammax_t2 1.0
 x252_v4_t2 teammin_t2 -1.0
 x252_v4_t2 slots_t2 -1.0
 x252_v4_t2 window_x252 1.0
 x253_v4_t2 obj 1.3131822795128736
 x253_v4_t2 one_v4 1.0
 x253_v4_t2 teammax_t2 1.0
 x253_v4_t2 teammin_t2 -1.0
 x253_v4_t2 slots_t2 -1.0
 x253_v4_t2 window_x253 1.0
 x254_v4_t2 obj 1.3360408925809673
 x254_v4_t2 one_v4 1.0
 x254_v4_t2 teammax_t2 1.0
 x254_v4_t2 teammin_t2 -1.0
 x254_v4_t2 slots_t2 -1.0
 x254_v4_t2 window_x254 1.0
 x255_v5_t2 obj 1.0072357687859834
 x255_v5_t2 one_v5 1.0
 x255_v5_t2 teammax_t2 1.0
 x255_v5_t2 teammin_t2 -1.0
 x255_v5_t2 slots_t2 -1.0
 x255_v5_t2 window_x255 1.0
 x256_v5_t2 obj 1.0449727413058099
 x256_v5_t2 one_v5 1.0
 x256_v5_t2 teammax_t2 1.0
 x256_v5_t2 teammin_t2 -1.0
 x256_v5_t2 slots_t2 -1.0
 x256_v5_t2 window_x256 1.0
 x257_v5_t2 obj 1.1619081812759418
 x257_v5_t2 one_v5 1.0
 x257_v5_t2 teammax_t2 1.0
 x257_v5_t2 teammin_t2 -1.0
 x257_v5_t2 slots_t2 -1.0
 x257_v5_t2 window_x257 1.0
 x258_v5_t2 obj 1.3673766085539558
 x258_v5_t2 one_v5 1.0
 x258_v5_t2 teammax_t2 1.0
 x258_v5_t2 teammin_t2 -1.0
 x258_v5_t2 slots_t2 -1.0
 x258_v5_t2 window_x258 1.0
 x259_v5_t2 obj 1.3938132204447498
 x259_v5_t2 one_v5 1.0
 x259_v5_t2 teammax_t2 1.0
 x259_v5_t2 teammin_t2 -1.0
 x259_v5_t2 slots_t2 -1.0
 x259_v5_t2 window_x259 1.0
 x260_v6_t2 obj 1.4179478573970912
 x260_v6_t2 one_v6 1.0
 x260_v6_t2 teammax_t2 1.0
 x260_v6_t2 teammin_t2 -1.0
 x260_v6_t2 slots_t2 -1.0
 x260_v6_t2 window_x260 1.0
 x261_v6_t2 obj 1.438488903045935
 x261_v6_t2 one_v6 1.0
 x261_v6_t2 teammax_t2 1.0
 x261_v6_t2 teammin_t2 -1.0
 x261_v6_t2 slots_t2 -1.0
 x261_v6_t2 window_x261 1.0
 x262_v6_t2 obj 1.4260898857645308
 x262_v6_t2 one_v6 1.0
 x262_v6_t2 teammax_t2 1.0
 x262_v6_t2 teammin_t2 -1.0
 x262_v6_t2 slots_t2 -1.0
 x262_v6_t2 window_x262 1.0
 x263_v6_t2 obj 1.4466309314133747
 x263_v6_t2 one_v6 1.0
 x263_v6_t2 teammax_t2 1.0
 x263_v6_t2 teammin_t2 -1.0
 x263_v6_t2 slots_t2 -1.0
 x263_v6_t2 window_x263 1.0
 x264_v6_t2 obj 1.6405965525173254
 x264_v6_t2 one_v6 1.0
 x264_v6_t2 teammax_t2 1.0
 x264_v6_t2 teammin_t2 -1.0
 x264_v6_t2 slots_t2 -1.0
 x264_v6_t2 window_x264 1.0
 x265_v0_t3 obj 1.2909974714483667
 x265_v0_t3 one_v0 1.0
 x265_v0_t3 teammax_t3 1.0
 x265_v0_t3 teammin_t3 -1.0
 x265_v0_t3 slots_t3 -1.0
 x265_v0_t3 window_x265 1.0
 x266_v0_t3 obj 1.3079151104195024
 x266_v0_t3 one_v0 1.0
 x266_v0_t3 teammax_t3 1.0
 x266_v0_t3 teammin_t3 -1.0
 x266_v0_t3 slots_t3 -1.0
 x266_v0_t3 window_x266 1.0
 x267_v0_t3 obj 1.327144937864991
 x267_v0_t3 one_v0 1.0
 x267_v0_t3 teammax_t3 1.0
 x267_v0_t3 teammin_t3 -1.0
 x267_v0_t3 slots_t3 -1.0
 x267_v0_t3 window_x267 1.0
 x268_v0_t3 obj 1.3204689401032303
 x268_v0_t3 one_v0 1.0
 x268_v0_t3 teammax_t3 1.0
 x268_v0_t3 teammin_t3 -1.0
 x268_v0_t3 slots_t3 -1.0
 x268_v0_t3 window_x268 1.0
 x269_v0_t3 obj 1.3440625768361267
 x269_v0_t3 one_v0 1.0
 x269_v0_t3 teammax_t3 1.0
 x269_v0_t3 teammin_t3 -1.0
 x269_v0_t3 slots_t3 -1.0
 x269_v0_t3 window_x269 1.0
 x270_v1_t3 obj 0.7391398243688381
 x270_v1_t3 one_v1 1.0
 x270_v1_t3 teammax_t3 1.0
 x270_v1_t3 teammin_t3 -1.0
 x270_v1_t3 slots_t3 -1.0
 x270_v1_t3 window_x270 1.0
 x271_v1_t3 obj 0.8007294020643697
 x271_v1_t3 one_v1 1.0
 x271_v1_t3 teammax_t3 1.0
 x271_v1_t3 teammin_t3 -1.0
 x271_v1_t3 slots_t3 -1.0
 x271_v1_t3 window_x271 1.0
 x272_v1_t3 obj 0.9316470086881468
 x272_v1_t3 one_v1 1.0
 x272_v1_t3 teammax_t3 1.0
 x272_v1_t3 teammin_t3 -1.0
 x272_v1_t3 slots_t3 -1.0
 x272_v1_t3 window_x272 1.0
 x273_v1_t3 obj 0.9490150215881765
 x273_v1_t3 one_v1 1.0
 x273_v1_t3 teammax_t3 1.0
 x273_v1_t3 teammin_t3 -1.0
 x273_v1_t3 slots_t3 -1.0
 x273_v1_t3 window_x273 1.0
 x274_v1_t3 obj 0.9614514997388789
 x274_v1_t3 one_v1 1.0
 x274_v1_t3 teammax_t3 1.0
 x274_v1_t3 teammin_t3 -1.0
 x274_v1_t3 slots_t3 -1.0
 x274_v1_t3 window_x274 1.0
 x275_v2_t3 obj 0.8570840099001631
 x275_v2_t3 one_v2 1.0
 x275_v2_t3 teammax_t3 1.0
 x275_v2_t3 teammin_t3 -1.0
 x275_v2_t3 slots_t3 -1.0
 x275_v2_t3 window_x275 1.0
 x276_v2_t3 obj 0.8753978080508704
 x276_v2_t3 one_v2 1.0
 x276_v2_t3 teammax_t3 1.0
 x276_v2_t3 teammin_t3 -1.0
 x276_v2_t3 slots_t3 -1.0
 x276_v2_t3 window_x276 1.0
 x277_v2_t3 obj 0.8875878479822192
 x277_v2_t3 one_v2 1.0
 x277_v2_t3 teammax_t3 1.0
 x277_v2_t3 teammin_t3 -1.0
 x277_v2_t3 slots_t3 -1.0
 x277_v2_t3 window_x277 1.0
 x278_v2_t3 obj 0.9306803037716093
 x278_v2_t3 one_v2 1.0
 x278_v2_t3 teammax_t3 1.0
 x278_v2_t3 teammin_t3 -1.0
 x278_v2_t3 slots_t3 -1.0
 x278_v2_t3 window_x278 1.0
 x279_v2_t3 obj 1.2506147893823543
 x279_v2_t3 one_v2 1.0
 x279_v2_t3 teammax_t3 1.0
 x279_v2_t3 teammin_t3 -1.0
 x279_v2_t3 slots_t3 -1.0
 x279_v2_t3 window_x279 1.0
 x280_v3_t3 obj 0.8623858361021566
 x280_v3_t3 one_v3 1.0
 x280_v3_t3 teammax_t3 1.0
 x280_v3_t3 teammin_t3 -1.0
 x280_v3_t3 slots_t3 -1.0
 x280_v3_t3 window_x280 1.0
 x281_v3_t3 obj 0.8794597615486177
 x281_v3_t3 one_v3 1.0
 x281_v3_t3 teammax_t3 1.0
 x281_v3_t3 teammin_t3 -1.0
 x281_v3_t3 slots_t3 -1.0
 x281_v3_t3 window_x281 1.0
 x282_v3_t3 obj 0.8919728684988703
 x282_v3_t3 one_v3 1.0
 x282_v3_t3 teammax_t3 1.0
 x282_v3_t3 teammin_t3 -1.0
 x282_v3_t3 slots_t3 -1.0
 x282_v3_t3 window_x282 1.0
 x283_v3_t3 obj 1.0865210792259103
 x283_v3_t3 one_v3 1.0
 x283_v3_t3 teammax_t3 1.0
 x283_v3_t3 teammin_t3 -1.0
 x283_v3_t3 slots_t3 -1.0
 x283_v3_t3 window_x283 1.0
 x284_v3_t3 obj 0.9458925382930152
 x284_v3_t3 one_v3 1.0
 x284_v3_t3 teammax_t3 1.0
 x284_v3_t3 teammin_t3 -1.0
 x284_v3_t3 slots_t3 -1.0
 x284_v3_t3 window_x284 1.0
 x285_v4_t3 obj 0.8376041683428666
 x285_v4_t3 one_v4 1.0
 x285_v4_t3 teammax_t3 1.0
 x285_v4_t3 teammin_t3 -1.0
 x285_v4_t3 slots_t3 -1.0
 x285_v4_t3 window_x285 1.0
 x286_v4_t3 obj 1.0275068097344606
 x286_v4_t3 one_v4 1.0
 x286_v4_t3 teammax_t3 1.0
 x286_v4_t3 teammin_t3 -1.0
 x286_v4_t3 slots_t3 -1.0
 x286_v4_t3 window_x286 1.0
 x287_v4_t3 obj 1.044692940855514
 x287_v4_t3 one_v4 1.0
 x287_v4_t3 teammax_t3 1.0
 x287_v4_t3 teammin_t3 -1.0
 x287_v4_t3 slots_t3 -1.0
 x287_v4_t3 window_x287 1.0
 x288_v4_t3 obj 1.0571768109714765
 x288_v4_t3 one_v4 1.0
 x288_v4_t3 teammax_t3 1.0
 x288_v4_t3 teammin_t3 -1.0
 x288_v4_t3 slots_t3 -1.0
 x288_v4_t3 window_x288 1.0
 x289_v4_t3 obj 1.0655822872359348
 x289_v4_t3 one_v4 1.0
 x289_v4_t3 teammax_t3 1.0
 x289_v4_t3 teammin_t3 -1.0
 x289_v4_t3 slots_t3 -1.0
 x289_v4_t3 window_x289 1.0
 x290_v5_t3 obj 0.858815597607944
 x290_v5_t3 one_v5 1.0
 x290_v5_t3 teammax_t3 1.0
 x290_v5_t3 teammin_t3 -1.0
 x290_v5_t3 slots_t3 -1.0
 x290_v5_t3 window_x290 1.0
 x291_v5_t3 obj 1.055590395833732
 x291_v5_t3 one_v5 1.0
 x291_v5_t3 teammax_t3 1.0
 x291_v5_t3 teammin_t3 -1.0
 x291_v5_t3 slots_t3 -1.0
 x291_v5_t3 window_x291 1.0
 x292_v5_t3 obj 1.0733040904774303
 x292_v5_t3 one_v5 1.0
 x292_v5_t3 teammax_t3 1.0
 x292_v5_t3 teammin_t3 -1.0
 x292_v5_t3 slots_t3 -1.0
 x292_v5_t3 window_x292 1.0
 x293_v5_t3 obj 1.0856504961795386
 x293_v5_t3 one_v5 1.0
 x293_v5_t3 teammax_t3 1.0
 x293_v5_t3 teammin_t3 -1.0
 x293_v5_t3 slots_t3 -1.0
 x293_v5_t3 window_x293 1.0
 x294_v5_t3 obj 1.089217579842924
 x294_v5_t3 one_v5 1.0
 x294_v5_t3 teammax_t3 1.0
 x294_v5_t3 teammin_t3 -1.0
 x294_v5_t3 slots_t3 -1.0
 x294_v5_t3 window_x294 1.0
 x295_v6_t3 obj 1.1491850279332594
 x295_v6_t3 one_v6 1.0
 x295_v6_t3 teammax_t3 1.0
 x295_v6_t3 teammin_t3 -1.0
 x295_v6_t3 slots_t3 -1.0
 x295_v6_t3 window_x295 1.0
 x296_v6_t3 obj 1.1573270563006992
 x296_v6_t3 one_v6 1.0
 x296_v6_t3 teammax_t3 1.0
 x296_v6_t3 teammin_t3 -1.0
 x296_v6_t3 slots_t3 -1.0
 x296_v6_t3 window_x296 1.0
 x297_v6_t3 obj 1.1660294417725996
 x297_v6_t3 one_v6 1.0
 x297_v6_t3 teammax_t3 1.0
 x297_v6_t3 teammin_t3 -1.0
 x297_v6_t3 slots_t3 -1.0
 x297_v6_t3 window_x297 1.0
 x298_v6_t3 obj 1.1741714701400392
 x298_v6_t3 one_v6 1.0
 x298_v6_t3 teammax_t3 1.0
 x298_v6_t3 teammin_t3 -1.0
 x298_v6_t3 slots_t3 -1.0
 x298_v6_t3 window_x298 1.0
 x299_v6_t3 obj 1.1786023513384452
 x299_v6_t3 one_v6 1.0
 x299_v6_t3 teammax_t3 1.0
 x299_v6_t3 teammin_t3 -1.0
 x299_v6_t3 slots_t3 -1.0
 x299_v6_t3 window_x299 1.0
 y0 obj -2.0
 y0 teammax_t0 -7.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.0
 y1 teammax_t1 -7.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.0
 y2 teammax_t2 -7.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -4.0
 y3 teammax_t3 -7.0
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
 tot_t0_0 window_x160 -1.0
 tot_t0_0 window_x161 -1.0
 tot_t0_0 window_x162 -1.0
 tot_t0_0 window_x163 -1.0
 tot_t0_0 window_x164 -1.0
 tot_t0_0 window_x165 -1.0
 tot_t0_0 window_x166 -1.0
 tot_t0_0 window_x167 -1.0
 tot_t0_0 window_x168 -1.0
 tot_t0_0 window_x169 -1.0
 tot_t0_0 window_x170 -1.0
 tot_t0_0 window_x171 -1.0
 tot_t0_0 window_x172 -1.0
 tot_t0_0 window_x173 -1.0
 tot_t0_0 window_x174 -1.0
 tot_t0_0 window_x175 -1.0
 tot_t0_0 window_x176 -1.0
 tot_t0_0 window_x177 -1.0
 tot_t0_0 window_x178 -1.0
 tot_t0_0 window_x179 -1.0
 tot_t0_0 window_x180 -1.0
 tot_t0_0 window_x181 -1.0
 tot_t0_0 window_x182 -1.0
 tot_t0_0 window_x183 -1.0
 tot_t0_0 window_x184 -1.0
 tot_t0_0 window_x185 -1.0
 tot_t0_0 window_x186 -1.0
 tot_t0_0 window_x187 -1.0
 tot_t0_0 window_x188 -1.0
 tot_t0_0 window_x189 -1.0
 tot_t0_0 window_x190 -1.0
 tot_t0_0 window_x191 -1.0
 tot_t0_0 window_x192 -1.0
 tot_t0_0 window_x193 -1.0
 tot_t0_0 window_x194 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
 tot_t1_0 window_x41 -1.0
 tot_t1_0 window_x42 -1.0
 tot_t1_0 window_x43 -1.0
 tot_t1_0 window_x44 -1.0
 tot_t1_0 window_x45 -1.0
 tot_t1_0 window_x46 -1.0
 tot_t1_0 window_x47 -1.0
 tot_t1_0 window_x48 -1.0
 tot_t1_0 window_x49 -1.0
 tot_t1_0 window_x50 -1.0
 tot_t1_0 window_x51 -1.0
 tot_t1_0 window_x52 -1.0
 tot_t1_0 window_x53 -1.0
 tot_t1_0 window_x54 -1.0
 tot_t1_0 window_x55 -1.0
 tot_t1_0 window_x56 -1.0
 tot_t1_0 window_x57 -1.0
 tot_t1_0 window_x58 -1.0
 tot_t1_0 window_x59 -1.0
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
 tot_t1_0 window_x195 -1.0
 tot_t1_0 window_x196 -1.0
 tot_t1_0 window_x197 -1.0
 tot_t1_0 window_x198 -1.0
 tot_t1_0 window_x199 -1.0
 tot_t1_0 window_x200 -1.0
 tot_t1_0 window_x201 -1.0
 tot_t1_0 window_x202 -1.0
 tot_t1_0 window_x203 -1.0
 tot_t1_0 window_x204 -1.0
 tot_t1_0 window_x205 -1.0
 tot_t1_0 window_x206 -1.0
 tot_t1_0 window_x207 -1.0
 tot_t1_0 window_x208 -1.0
 tot_t1_0 window_x209 -1.0
 tot_t1_0 window_x210 -1.0
 tot_t1_0 window_x211 -1.0
 tot_t1_0 window_x212 -1.0
 tot_t1_0 window_x213 -1.0
 tot_t1_0 window_x214 -1.0
 tot_t1_0 window_x215 -1.0
 tot_t1_0 window_x216 -1.0
 tot_t1_0 window_x217 -1.0
 tot_t1_0 window_x218 -1.0
 tot_t1_0 window_x219 -1.0
 tot_t1_0 window_x220 -1.0
 tot_t1_0 window_x221 -1.0
 tot_t1_0 window_x222 -1.0
 tot_t1_0 window_x223 -1.0
 tot_t1_0 window_x224 -1.0
 tot_t1_0 window_x225 -1.0
 tot_t1_0 window_x226 -1.0
 tot_t1_0 window_x227 -1.0
 tot_t1_0 window_x228 -1.0
 tot_t1_0 window_x229 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
 tot_t2_0 window_x81 -1.0
 tot_t2_0 window_x82 -1.0
 tot_t2_0 window_x83 -1.0
 tot_t2_0 window_x84 -1.0
 tot_t2_0 window_x85 -1.0
 tot_t2_0 window_x86 -1.0
 tot_t2_0 window_x87 -1.0
 tot_t2_0 window_x88 -1.0
 tot_t2_0 window_x89 -1.0
 tot_t2_0 window_x90 -1.0
 tot_t2_0 window_x91 -1.0
 tot_t2_0 window_x92 -1.0
 tot_t2_0 window_x93 -1.0
 tot_t2_0 window_x94 -1.0
 tot_t2_0 window_x95 -1.0
 tot_t2_0 window_x96 -1.0
 tot_t2_0 window_x97 -1.0
 tot_t2_0 window_x98 -1.0
 tot_t2_0 window_x99 -1.0
 tot_t2_0 window_x100 -1.0
 tot_t2_0 window_x101 -1.0
 tot_t2_0 window_x102 -1.0
 tot_t2_0 window_x103 -1.0
 tot_t2_0 window_x104 -1.0
 tot_t2_0 window_x105 -1.0
 tot_t2_0 window_x106 -1.0
 tot_t2_0 window_x107 -1.0
 tot_t2_0 window_x108 -1.0
 tot_t2_0 window_x109 -1.0
 tot_t2_0 window_x110 -1.0
 tot_t2_0 window_x111 -1.0
 tot_t2_0 window_x112 -1.0
 tot_t2_0 window_x113 -1.0
 tot_t2_0 window_x114 -1.0
 tot_t2_0 window_x115 -1.0
 tot_t2_0 window_x116 -1.0
 tot_t2_0 window_x117 -1.0
 tot_t2_0 window_x118 -1.0
 tot_t2_0 window_x119 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
 tot_t3_0 window_x120 -1.0
 tot_t3_0 window_x121 -1.0
 tot_t3_0 window_x122 -1.0
 tot_t3_0 window_x123 -1.0
 tot_t3_0 window_x124 -1.0
 tot_t3_0 window_x125 -1.0
 tot_t3_0 window_x126 -1.0
 tot_t3_0 window_x127 -1.0
 tot_t3_0 window_x128 -1.0
 tot_t3_0 window_x129 -1.0
 tot_t3_0 window_x130 -1.0
 tot_t3_0 window_x131 -1.0
 tot_t3_0 window_x132 -1.0
 tot_t3_0 window_x133 -1.0
 tot_t3_0 window_x134 -1.0
 tot_t3_0 window_x135 -1.0
 tot_t3_0 window_x136 -1.0
 tot_t3_0 window_x137 -1.0
 tot_t3_0 window_x138 -1.0
 tot_t3_0 window_x139 -1.0
 tot_t3_0 window_x140 -1.0
 tot_t3_0 window_x141 -1.0
 tot_t3_0 window_x142 -1.0
 tot_t3_0 window_x143 -1.0
 tot_t3_0 window_x144 -1.0
 tot_t3_0 window_x145 -1.0
 tot_t3_0 window_x146 -1.0
 tot_t3_0 window_x147 -1.0
 tot_t3_0 window_x148 -1.0
 tot_t3_0 window_x149 -1.0
 tot_t3_0 window_x150 -1.0
 tot_t3_0 window_x151 -1.0
 tot_t3_0 window_x152 -1.0
 tot_t3_0 window_x153 -1.0
 tot_t3_0 window_x154 -1.0
 tot_t3_0 window_x155 -1.0
 tot_t3_0 window_x156 -1.0
 tot_t3_0 window_x157 -1.0
 tot_t3_0 window_x158 -1.0
 tot_t3_0 window_x159 -1.0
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
 MARKER 'MARKER' 'INTEND'
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
 rhs one_v5 1.0
 rhs one_v6 1.0
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v0_t0
 BV bnd x2_v0_t0
 BV bnd x3_v0_t0
 BV bnd x4_v0_t0
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v2_t0
 BV bnd x12_v2_t0
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
 BV bnd x15_v3_t0
 BV bnd x16_v3_t0
 BV bnd x17_v3_t0
 BV bnd x18_v4_t0
 BV bnd x19_v4_t0
 BV bnd x20_v4_t0
 BV bnd x21_v4_t0
 BV bnd x22_v4_t0
 BV bnd x23_v4_t0
 BV bnd x24_v5_t0
 BV bnd x25_v5_t0
 BV bnd x26_v5_t0
 BV bnd x27_v5_t0
 BV bnd x28_v5_t0
 BV bnd x29_v5_t0
 BV bnd x30_v5_t0
 BV bnd x31_v5_t0
 BV bnd x32_v6_t0
 BV bnd x33_v6_t0
 BV bnd x34_v6_t0
 BV bnd x35_v6_t0
 BV bnd x36_v6_t0
 BV bnd x37_v6_t0
 BV bnd x38_v6_t0
 BV bnd x39_v6_t0
 BV bnd x40_v6_t0
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v0_t1
 BV bnd x45_v0_t1
 BV bnd x46_v1_t1
 BV bnd x47_v1_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v1_t1
 BV bnd x53_v2_t1
 BV bnd x54_v2_t1
 BV bnd x55_v2_t1
 BV bnd x56_v2_t1
 BV bnd x57_v3_t1
 BV bnd x58_v3_t1
 BV bnd x59_v3_t1
 BV bnd x60_v4_t1
 BV bnd x61_v4_t1
 BV bnd x62_v4_t1
 BV bnd x63_v4_t1
 BV bnd x64_v4_t1
 BV bnd x65_v4_t1
 BV bnd x66_v5_t1
 BV bnd x67_v5_t1
 BV bnd x68_v5_t1
 BV bnd x69_v5_t1
 BV bnd x70_v5_t1
 BV bnd x71_v5_t1
 BV bnd x72_v5_t1
 BV bnd x73_v6_t1
 BV bnd x74_v6_t1
 BV bnd x75_v6_t1
 BV bnd x76_v6_t1
 BV bnd x77_v6_t1
 BV bnd x78_v6_t1
 BV bnd x79_v6_t1
 BV bnd x80_v6_t1
 BV bnd x81_v0_t2
 BV bnd x82_v0_t2
 BV bnd x83_v0_t2
 BV bnd x84_v0_t2
 BV bnd x85_v0_t2
 BV bnd x86_v1_t2
 BV bnd x87_v1_t2
 BV bnd x88_v1_t2
 BV bnd x89_v1_t2
 BV bnd x90_v1_t2
 BV bnd x91_v1_t2
 BV bnd x92_v1_t2
 BV bnd x93_v2_t2
 BV bnd x94_v2_t2
 BV bnd x95_v2_t2
 BV bnd x96_v2_t2
 BV bnd x97_v3_t2
 BV bnd x98_v3_t2
 BV bnd x99_v4_t2
 BV bnd x100_v4_t2
 BV bnd x101_v4_t2
 BV bnd x102_v4_t2
 BV bnd x103_v4_t2
 BV bnd x104_v4_t2
 BV bnd x105_v5_t2
 BV bnd x106_v5_t2
 BV bnd x107_v5_t2
 BV bnd x108_v5_t2
 BV bnd x109_v5_t2
 BV bnd x110_v5_t2
 BV bnd x111_v5_t2
 BV bnd x112_v6_t2
 BV bnd x113_v6_t2
 BV bnd x114_v6_t2
 BV bnd x115_v6_t2
 BV bnd x116_v6_t2
 BV bnd x117_v6_t2
 BV bnd x118_v6_t2
 BV bnd x119_v6_t2
 BV bnd x120_v0_t3
 BV bnd x121_v0_t3
 BV bnd x122_v0_t3
 BV bnd x123_v0_t3
 BV bnd x124_v0_t3
 BV bnd x125_v1_t3
 BV bnd x126_v1_t3
 BV bnd x127_v1_t3
 BV bnd x128_v1_t3
 BV bnd x129_v1_t3
 BV bnd x130_v1_t3
 BV bnd x131_v2_t3
 BV bnd x132_v2_t3
 BV bnd x133_v2_t3
 BV bnd x134_v2_t3
 BV bnd x135_v3_t3
 BV bnd x136_v3_t3
 BV bnd x137_v3_t3
 BV bnd x138_v4_t3
 BV bnd x139_v4_t3
 BV bnd x140_v4_t3
 BV bnd x141_v4_t3
 BV bnd x142_v4_t3
 BV bnd x143_v4_t3
 BV bnd x144_v5_t3
 BV bnd x145_v5_t3
 BV bnd x146_v5_t3
 BV bnd x147_v5_t3
 BV bnd x148_v5_t3
 BV bnd x149_v5_t3
 BV bnd x150_v5_t3
 BV bnd x151_v5_t3
 BV bnd x152_v6_t3
 BV bnd x153_v6_t3
 BV bnd x154_v6_t3
 BV bnd x155_v6_t3
 BV bnd x156_v6_t3
 BV bnd x157_v6_t3
 BV bnd x158_v6_t3
 BV bnd x159_v6_t3
 BV bnd x160_v0_t0
 BV bnd x161_v0_t0
 BV bnd x162_v0_t0
 BV bnd x163_v0_t0
 BV bnd x164_v0_t0
 BV bnd x165_v1_t0
 BV bnd x166_v1_t0
 BV bnd x167_v1_t0
 BV bnd x168_v1_t0
 BV bnd x169_v1_t0
 BV bnd x170_v2_t0
 BV bnd x171_v2_t0
 BV bnd x172_v2_t0
 BV bnd x173_v2_t0
 BV bnd x174_v2_t0
 BV bnd x175_v3_t0
 BV bnd x176_v3_t0
 BV bnd x177_v3_t0
 BV bnd x178_v3_t0
 BV bnd x179_v3_t0
 BV bnd x180_v4_t0
 BV bnd x181_v4_t0
 BV bnd x182_v4_t0
 BV bnd x183_v4_t0
 BV bnd x184_v4_t0
 BV bnd x185_v5_t0
 BV bnd x186_v5_t0
 BV bnd x187_v5_t0
 BV bnd x188_v5_t0
 BV bnd x189_v5_t0
 BV bnd x190_v6_t0
 BV bnd x191_v6_t0
 BV bnd x192_v6_t0
 BV bnd x193_v6_t0
 BV bnd x194_v6_t0
 BV bnd x195_v0_t1
 BV bnd x196_v0_t1
 BV bnd x197_v0_t1
 BV bnd x198_v0_t1
 BV bnd x199_v0_t1
 BV bnd x200_v1_t1
 BV bnd x201_v1_t1
 BV bnd x202_v1_t1
 BV bnd x203_v1_t1
 BV bnd x204_v1_t1
 BV bnd x205_v2_t1
 BV bnd x206_v2_t1
 BV bnd x207_v2_t1
 BV bnd x208_v2_t1
 BV bnd x209_v2_t1
 BV bnd x210_v3_t1
 BV bnd x211_v3_t1
 BV bnd x212_v3_t1
 BV bnd x213_v3_t1
 BV bnd x214_v3_t1
 BV bnd x215_v4_t1
 BV bnd x216_v4_t1
 BV bnd x217_v4_t1
 BV bnd x218_v4_t1
 BV bnd x219_v4_t1
 BV bnd x220_v5_t1
 BV bnd x221_v5_t1
 BV bnd x222_v5_t1
 BV bnd x223_v5_t1
 BV bnd x224_v5_t1
 BV bnd x225_v6_t1
 BV bnd x226_v6_t1
 BV bnd x227_v6_t1
 BV bnd x228_v6_t1
 BV bnd x229_v6_t1
 BV bnd x230_v0_t2
 BV bnd x231_v0_t2
 BV bnd x232_v0_t2
 BV bnd x233_v0_t2
 BV bnd x234_v0_t2
 BV bnd x235_v1_t2
 BV bnd x236_v1_t2
 BV bnd x237_v1_t2
 BV bnd x238_v1_t2
 BV bnd x239_v1_t2
 BV bnd x240_v2_t2
 BV bnd x241_v2_t2
 BV bnd x242_v2_t2
 BV bnd x243_v2_t2
 BV bnd x244_v2_t2
 BV bnd x245_v3_t2
 BV bnd x246_v3_t2
 BV bnd x247_v3_t2
 BV bnd x248_v3_t2
 BV bnd x249_v3_t2
 BV bnd x250_v4_t2
 BV bnd x251_v4_t2
 BV bnd x252_v4_t2
 BV bnd x253_v4_t2
 BV bnd x254_v4_t2
 BV bnd x255_v5_t2
 BV bnd x256_v5_t2
 BV bnd x257_v5_t2
 BV bnd x258_v5_t2
 BV bnd x259_v5_t2
 BV bnd x260_v6_t2
 BV bnd x261_v6_t2
 BV bnd x262_v6_t2
 BV bnd x263_v6_t2
 BV bnd x264_v6_t2
 BV bnd x265_v0_t3
 BV bnd x266_v0_t3
 BV bnd x267_v0_t3
 BV bnd x268_v0_t3
 BV bnd x269_v0_t3
 BV bnd x270_v1_t3
 BV bnd x271_v1_t3
 BV bnd x272_v1_t3
 BV bnd x273_v1_t3
 BV bnd x274_v1_t3
 BV bnd x275_v2_t3
 BV bnd x276_v2_t3
 BV bnd x277_v2_t3
 BV bnd x278_v2_t3
 BV bnd x279_v2_t3
 BV bnd x280_v3_t3
 BV bnd x281_v3_t3
 BV bnd x282_v3_t3
 BV bnd x283_v3_t3
 BV bnd x284_v3_t3
 BV bnd x285_v4_t3
 BV bnd x286_v4_t3
 BV bnd x287_v4_t3
 BV bnd x288_v4_t3
 BV bnd x289_v4_t3
 BV bnd x290_v5_t3
 BV bnd x291_v5_t3
 BV bnd x292_v5_t3
 BV bnd x293_v5_t3
 BV bnd x294_v5_t3
 BV bnd x295_v6_t3
 BV bnd x296_v6_t3
 BV bnd x297_v6_t3
 BV bnd x298_v6_t3
 BV bnd x299_v6_t3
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
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 UP bnd z_t1_5 1.0
 UP bnd z_t1_6 1.0
 UP bnd z_t1_7 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 UP bnd z_t2_5 1.0
 UP bnd z_t2_6 1.0
 UP bnd z_t2_7 1.0
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 UP bnd z_t3_5 1.0
 UP bnd z_t3_6 1.0
 UP bnd z_t3_7 1.0
 BV bnd tot_t3_0
ENDATA
