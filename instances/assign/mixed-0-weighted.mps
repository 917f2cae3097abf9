NAME mixed-0-weighted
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.8813856887434046
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.9093658655907323
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.197330274089845
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.0194288737258144
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.9358381465541328
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.9025297148811096
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.890029662453373
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.8806911543530114
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v0_t0 obj 0.8887737948840291
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x9_v0_t0 obj 0.9072787562639277
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x10_v0_t0 obj 0.9826915548029858
 x10_v0_t0 one_v0 1.0
 x10_v0_t0 teammax_t0 1.0
 x10_v0_t0 teammin_t0 -1.0
 x10_v0_t0 slots_t0 -1.0
 x10_v0_t0 window_x10 1.0
 x11_v1_t0 obj 1.0574912547888204
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 1.0690140140801887
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 1.394130084478351
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 1.0711907914916916
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 1.0564057452702778
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 1.0631904616674088
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v1_t0 obj 1.0770699684378877
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x18_v1_t0 obj 1.1013287959398608
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x19_v1_t0 obj 1.1724123034868716
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x20_v1_t0 obj 1.3484865558589365
 x20_v1_t0 one_v1 1.0
 x20_v1_t0 teammax_t0 1.0
 x20_v1_t0 teammin_t0 -1.0
 x20_v1_t0 slots_t0 -1.0
 x20_v1_t0 window_x20 1.0
 x21_v1_t0 obj 1.3353888011432071
 x21_v1_t0 one_v1 1.0
 x21_v1_t0 teammax_t0 1.0
 x21_v1_t0 teammin_t0 -1.0
 x21_v1_t0 slots_t0 -1.0
 x21_v1_t0 window_x21 1.0
 x22_v1_t0 obj 1.378457496443043
 x22_v1_t0 one_v1 1.0
 x22_v1_t0 teammax_t0 1.0
 x22_v1_t0 teammin_t0 -1.0
 x22_v1_t0 slots_t0 -1.0
 x22_v1_t0 window_x22 1.0
 x23_v2_t0 obj 0.5948418035045949
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v2_t0 obj 0.5823734707852875
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x25_v2_t0 obj 0.5969941369862715
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x26_v2_t0 obj 0.583655454823323
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x27_v3_t0 obj 1.234403930380617
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 1.2629607406320762
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 1.597288328130205
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 1.2691310406912502
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v3_t0 obj 1.315948856942594
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v3_t0 obj 1.2747768687365186
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x33_v3_t0 obj 1.2532278348509651
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x34_v3_t0 obj 1.2442479061881853
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x35_v3_t0 obj 1.2279087627772278
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x36_v3_t0 obj 1.2352033042440904
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x37_v3_t0 obj 1.252327613494483
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x38_v4_t0 obj 0.9415756027301982
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x39_v4_t0 obj 0.9673578577669899
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x40_v4_t0 obj 1.3407636979216346
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x41_v4_t0 obj 1.0320199752638377
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x42_v4_t0 obj 0.9761815782853922
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x43_v4_t0 obj 0.9571287595167399
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x44_v4_t0 obj 0.9456399505218341
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x45_v4_t0 obj 0.9431991734846157
 x45_v4_t0 one_v4 1.0
 x45_v4_t0 teammax_t0 1.0
 x45_v4_t0 teammin_t0 -1.0
 x45_v4_t0 slots_t0 -1.0
 x45_v4_t0 window_x45 1.0
 x46_v4_t0 obj 0.9497390475633911
 x46_v4_t0 one_v4 1.0
 x46_v4_t0 teammax_t0 1.0
 x46_v4_t0 teammin_t0 -1.0
 x46_v4_t0 slots_t0 -1.0
 x46_v4_t0 window_x46 1.0
 x47_v4_t0 obj 0.9694262389685654
 x47_v4_t0 one_v4 1.0
 x47_v4_t0 teammax_t0 1.0
 x47_v4_t0 teammin_t0 -1.0
 x47_v4_t0 slots_t0 -1.0
 x47_v4_t0 window_x47 1.0
 x48_v5_t0 obj 0.1126272191533793
 x48_v5_t0 one_v5 1.0
 x48_v5_t0 teammax_t0 1.0
 x48_v5_t0 teammin_t0 -1.0
 x48_v5_t0 slots_t0 -1.0
 x48_v5_t0 window_x48 1.0
 x49_v5_t0 obj 0.11363028766685133
 x49_v5_t0 one_v5 1.0
 x49_v5_t0 teammax_t0 1.0
 x49_v5_t0 teammin_t0 -1.0
 x49_v5_t0 slots_t0 -1.0
 x49_v5_t0 window_x49 1.0
 x50_v5_t0 obj 0.1202994152048714
 x50_v5_t0 one_v5 1.0
 x50_v5_t0 teammax_t0 1.0
 x50_v5_t0 teammin_t0 -1.0
 x50_v5_t0 slots_t0 -1.0
 x50_v5_t0 window_x50 1.0
 x51_v5_t0 obj 0.22132821771208402
 x51_v5_t0 one_v5 1.0
 x51_v5_t0 teammax_t0 1.0
 x51_v5_t0 teammin_t0 -1.0
 x51_v5_t0 slots_t0 -1.0
 x51_v5_t0 window_x51 1.0
 x52_v5_t0 obj 0.11425162404176586
 x52_v5_t0 one_v5 1.0
 x52_v5_t0 teammax_t0 1.0
 x52_v5_t0 teammin_t0 -1.0
 x52_v5_t0 slots_t0 -1.0
 x52_v5_t0 window_x52 1.0
 x53_v5_t0 obj 0.1312913425989088
 x53_v5_t0 one_v5 1.0
 x53_v5_t0 teammax_t0 1.0
 x53_v5_t0 teammin_t0 -1.0
 x53_v5_t0 slots_t0 -1.0
 x53_v5_t0 window_x53 1.0
 x54_v6_t0 obj 0.11977942846658678
 x54_v6_t0 one_v6 1.0
 x54_v6_t0 teammax_t0 1.0
 x54_v6_t0 teammin_t0 -1.0
 x54_v6_t0 slots_t0 -1.0
 x54_v6_t0 window_x54 1.0
 x55_v6_t0 obj 0.11695364095511704
 x55_v6_t0 one_v6 1.0
 x55_v6_t0 teammax_t0 1.0
 x55_v6_t0 teammin_t0 -1.0
 x55_v6_t0 slots_t0 -1.0
 x55_v6_t0 window_x55 1.0
 x56_v6_t0 obj 0.1191103867577699
 x56_v6_t0 one_v6 1.0
 x56_v6_t0 teammax_t0 1.0
 x56_v6_t0 teammin_t0 -1.0
 x56_v6_t0 slots_t0 -1.0
 x56_v6_t0 window_x56 1.0
 x57_v6_t0 obj 0.15693940986618224
 x57_v6_t0 one_v6 1.0
 x57_v6_t0 teammax_t0 1.0
 x57_v6_t0 teammin_t0 -1.0
 x57_v6_t0 slots_t0 -1.0
 x57_v6_t0 window_x57 1.0
 x58_v6_t0 obj 0.13230609360083923
 x58_v6_t0 one_v6 1.0
 x58_v6_t0 teammax_t0 1.0
 x58_v6_t0 teammin_t0 -1.0
 x58_v6_t0 slots_t0 -1.0
 x58_v6_t0 window_x58 1.0
 x59_v0_t1 obj 0.8250163010103436
 x59_v0_t1 one_v0 1.0
 x59_v0_t1 teammax_t1 1.0
 x59_v0_t1 teammin_t1 -1.0
 x59_v0_t1 slots_t1 -1.0
 x59_v0_t1 window_x59 1.0
 x60_v0_t1 obj 0.890774266794134
 x60_v0_t1 one_v0 1.0
 x60_v0_t1 teammax_t1 1.0
 x60_v0_t1 teammin_t1 -1.0
 x60_v0_t1 slots_t1 -1.0
 x60_v0_t1 window_x60 1.0
 x61_v0_t1 obj 0.8211142952113711
 x61_v0_t1 one_v0 1.0
 x61_v0_t1 teammax_t1 1.0
 x61_v0_t1 teammin_t1 -1.0
 x61_v0_t1 slots_t1 -1.0
 x61_v0_t1 window_x61 1.0
 x62_v0_t1 obj 0.8317715207321186
 x62_v0_t1 one_v0 1.0
 x62_v0_t1 teammax_t1 1.0
 x62_v0_t1 teammin_t1 -1.0
 x62_v0_t1 slots_t1 -1.0
 x62_v0_t1 window_x62 1.0
 x63_v0_t1 obj 0.8486134753598078
 x63_v0_t1 one_v0 1.0
 x63_v0_t1 teammax_t1 1.0
 x63_v0_t1 teammin_t1 -1.0
 x63_v0_t1 slots_t1 -1.0
 x63_v0_t1 window_x63 1.0
 x64_v0_t1 obj 0.8818677534553827
 x64_v0_t1 one_v0 1.0
 x64_v0_t1 teammax_t1 1.0
 x64_v0_t1 teammin_t1 -1.0
 x64_v0_t1 slots_t1 -1.0
 x64_v0_t1 window_x64 1.0
 x65_v0_t1 obj 0.9807288209352103
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x66_v0_t1 obj 0.8357551063230538
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x67_v0_t1 obj 0.8248899864761763
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x68_v0_t1 obj 0.8211111687480344
 x68_v0_t1 one_v0 1.0
 x68_v0_t1 teammax_t1 1.0
 x68_v0_t1 teammin_t1 -1.0
 x68_v0_t1 slots_t1 -1.0
 x68_v0_t1 window_x68 1.0
 x69_v1_t1 obj 0.43733153408236847
 x69_v1_t1 one_v1 1.0
 x69_v1_t1 teammax_t1 1.0
 x69_v1_t1 teammin_t1 -1.0
 x69_v1_t1 slots_t1 -1.0
 x69_v1_t1 window_x69 1.0
 x70_v1_t1 obj 0.48634690986816037
 x70_v1_t1 one_v1 1.0
 x70_v1_t1 teammax_t1 1.0
 x70_v1_t1 teammin_t1 -1.0
 x70_v1_t1 slots_t1 -1.0
 x70_v1_t1 window_x70 1.0
 x71_v1_t1 obj 0.44991627854984095
 x71_v1_t1 one_v1 1.0
 x71_v1_t1 teammax_t1 1.0
 x71_v1_t1 teammin_t1 -1.0
 x71_v1_t1 slots_t1 -1.0
 x71_v1_t1 window_x71 1.0
 x72_v1_t1 obj 0.43641487678502244
 x72_v1_t1 one_v1 1.0
 x72_v1_t1 teammax_t1 1.0
 x72_v1_t1 teammin_t1 -1.0
 x72_v1_t1 slots_t1 -1.0
 x72_v1_t1 window_x72 1.0
 x73_v1_t1 obj 0.4428536477454533
 x73_v1_t1 one_v1 1.0
 x73_v1_t1 teammax_t1 1.0
 x73_v1_t1 teammin_t1 -1.0
 x73_v1_t1 slots_t1 -1.0
 x73_v1_t1 window_x73 1.0
 x74_v1_t1 obj 0.4557785784445929
 x74_v1_t1 one_v1 1.0
 x74_v1_t1 teammax_t1 1.0
 x74_v1_t1 teammin_t1 -1.0
 x74_v1_t1 slots_t1 -1.0
 x74_v1_t1 window_x74 1.0
 x75_v1_t1 obj 0.4768267247676658
 x75_v1_t1 one_v1 1.0
 x75_v1_t1 teammax_t1 1.0
 x75_v1_t1 teammin_t1 -1.0
 x75_v1_t1 slots_t1 -1.0
 x75_v1_t1 window_x75 1.0
 x76_v1_t1 obj 0.5269100439827725
 x76_v1_t1 one_v1 1.0
 x76_v1_t1 teammax_t1 1.0
 x76_v1_t1 teammin_t1 -1.0
 x76_v1_t1 slots_t1 -1.0
 x76_v1_t1 window_x76 1.0
 x77_v2_t1 obj 0.3832138950192781
 x77_v2_t1 one_v2 1.0
 x77_v2_t1 teammax_t1 1.0
 x77_v2_t1 teammin_t1 -1.0
 x77_v2_t1 slots_t1 -1.0
 x77_v2_t1 window_x77 1.0
 x78_v2_t1 obj 0.36693899314534717
 x78_v2_t1 one_v2 1.0
 x78_v2_t1 teammax_t1 1.0
 x78_v2_t1 teammin_t1 -1.0
 x78_v2_t1 slots_t1 -1.0
 x78_v2_t1 window_x78 1.0
 x79_v2_t1 obj 0.37813972007764735
 x79_v2_t1 one_v2 1.0
 x79_v2_t1 teammax_t1 1.0
 x79_v2_t1 teammin_t1 -1.0
 x79_v2_t1 slots_t1 -1.0
 x79_v2_t1 window_x79 1.0
 x80_v2_t1 obj 0.3745006788402073
 x80_v2_t1 one_v2 1.0
 x80_v2_t1 teammax_t1 1.0
 x80_v2_t1 teammin_t1 -1.0
 x80_v2_t1 slots_t1 -1.0
 x80_v2_t1 window_x80 1.0
 x81_v3_t1 obj 0.6094468643770444
 x81_v3_t1 one_v3 1.0
 x81_v3_t1 teammax_t1 1.0
 x81_v3_t1 teammin_t1 -1.0
 x81_v3_t1 slots_t1 -1.0
 x81_v3_t1 window_x81 1.0
 x82_v3_t1 obj 0.6620026881776422
 x82_v3_t1 one_v3 1.0
 x82_v3_t1 teammax_t1 1.0
 x82_v3_t1 teammin_t1 -1.0
 x82_v3_t1 slots_t1 -1.0
 x82_v3_t1 window_x82 1.0
 x83_v3_t1 obj 0.6276979354840031
 x83_v3_t1 one_v3 1.0
 x83_v3_t1 teammax_t1 1.0
 x83_v3_t1 teammin_t1 -1.0
 x83_v3_t1 slots_t1 -1.0
 x83_v3_t1 window_x83 1.0
 x84_v3_t1 obj 0.613920407087087
 x84_v3_t1 one_v3 1.0
 x84_v3_t1 teammax_t1 1.0
 x84_v3_t1 teammin_t1 -1.0
 x84_v3_t1 slots_t1 -1.0
 x84_v3_t1 window_x84 1.0
 x85_v3_t1 obj 0.6126211521980878
 x85_v3_t1 one_v3 1.0
 x85_v3_t1 teammax_t1 1.0
 x85_v3_t1 teammin_t1 -1.0
 x85_v3_t1 slots_t1 -1.0
 x85_v3_t1 window_x85 1.0
 x86_v3_t1 obj 0.6188895372554423
 x86_v3_t1 one_v3 1.0
 x86_v3_t1 teammax_t1 1.0
 x86_v3_t1 teammin_t1 -1.0
 x86_v3_t1 slots_t1 -1.0
 x86_v3_t1 window_x86 1.0
 x87_v3_t1 obj 0.629615427922084
 x87_v3_t1 one_v3 1.0
 x87_v3_t1 teammax_t1 1.0
 x87_v3_t1 teammin_t1 -1.0
 x87_v3_t1 slots_t1 -1.0
 x87_v3_t1 window_x87 1.0
 x88_v3_t1 obj 0.6491562640082131
 x88_v3_t1 one_v3 1.0
 x88_v3_t1 teammax_t1 1.0
 x88_v3_t1 teammin_t1 -1.0
 x88_v3_t1 slots_t1 -1.0
 x88_v3_t1 window_x88 1.0
 x89_v3_t1 obj 0.7303971330236736
 x89_v3_t1 one_v3 1.0
 x89_v3_t1 teammax_t1 1.0
 x89_v3_t1 teammin_t1 -1.0
 x89_v3_t1 slots_t1 -1.0
 x89_v3_t1 window_x89 1.0
 x90_v3_t1 obj 0.6556252521450638
 x90_v3_t1 one_v3 1.0
 x90_v3_t1 teammax_t1 1.0
 x90_v3_t1 teammin_t1 -1.0
 x90_v3_t1 slots_t1 -1.0
 x90_v3_t1 window_x90 1.0
 x91_v4_t1 obj 0.7180024628881091
 x91_v4_t1 one_v4 1.0
 x91_v4_t1 teammax_t1 1.0
 x91_v4_t1 teammin_t1 -1.0
 x91_v4_t1 slots_t1 -1.0
 x91_v4_t1 window_x91 1.0
 x92_v4_t1 obj 0.7957779647802281
 x92_v4_t1 one_v4 1.0
 x92_v4_t1 teammax_t1 1.0
 x92_v4_t1 teammin_t1 -1.0
 x92_v4_t1 slots_t1 -1.0
 x92_v4_t1 window_x92 1.0
 x93_v4_t1 obj 0.7238157976100721
 x93_v4_t1 one_v4 1.0
 x93_v4_t1 teammax_t1 1.0
 x93_v4_t1 teammin_t1 -1.0
 x93_v4_t1 slots_t1 -1.0
 x93_v4_t1 window_x93 1.0
 x94_v4_t1 obj 0.7449328268992812
 x94_v4_t1 one_v4 1.0
 x94_v4_t1 teammax_t1 1.0
 x94_v4_t1 teammin_t1 -1.0
 x94_v4_t1 slots_t1 -1.0
 x94_v4_t1 window_x94 1.0
 x95_v4_t1 obj 0.7810906207383992
 x95_v4_t1 one_v4 1.0
 x95_v4_t1 teammax_t1 1.0
 x95_v4_t1 teammin_t1 -1.0
 x95_v4_t1 slots_t1 -1.0
 x95_v4_t1 window_x95 1.0
 x96_v4_t1 obj 0.7468735940165643
 x96_v4_t1 one_v4 1.0
 x96_v4_t1 teammax_t1 1.0
 x96_v4_t1 teammin_t1 -1.0
 x96_v4_t1 slots_t1 -1.0
 x96_v4_t1 window_x96 1.0
 x97_v4_t1 obj 0.7300836918376252
 x97_v4_t1 one_v4 1.0
 x97_v4_t1 teammax_t1 1.0
 x97_v4_t1 teammin_t1 -1.0
 x97_v4_t1 slots_t1 -1.0
 x97_v4_t1 window_x97 1.0
 x98_v4_t1 obj 0.7225835465753773
 x98_v4_t1 one_v4 1.0
 x98_v4_t1 teammax_t1 1.0
 x98_v4_t1 teammin_t1 -1.0
 x98_v4_t1 slots_t1 -1.0
 x98_v4_t1 window_x98 1.0
 x99_v5_t1 obj 0.6930816518248983
 x99_v5_t1 one_v5 1.0
 x99_v5_t1 teammax_t1 1.0
 x99_v5_t1 teammin_t1 -1.0
 x99_v5_t1 slots_t1 -1.0
 x99_v5_t1 window_x99 1.0
 x100_v5_t1 obj 0.6941359161780273
 x100_v5_t1 one_v5 1.0
 x100_v5_t1 teammax_t1 1.0
 x100_v5_t1 teammin_t1 -1.0
 x100_v5_t1 slots_t1 -1.0
 x100_v5_t1 window_x100 1.0
 x101_v5_t1 obj 0.6898211618564148
 x101_v5_t1 one_v5 1.0
 x101_v5_t1 teammax_t1 1.0
 x101_v5_t1 teammin_t1 -1.0
 x101_v5_t1 slots_t1 -1.0
 x101_v5_t1 window_x101 1.0
 x102_v5_t1 obj 0.6930966845145947
 x102_v5_t1 one_v5 1.0
 x102_v5_t1 teammax_t1 1.0
 x102_v5_t1 teammin_t1 -1.0
 x102_v5_t1 slots_t1 -1.0
 x102_v5_t1 window_x102 1.0
 x103_v5_t1 obj 0.6986569224808594
 x103_v5_t1 one_v5 1.0
 x103_v5_t1 teammax_t1 1.0
 x103_v5_t1 teammin_t1 -1.0
 x103_v5_t1 slots_t1 -1.0
 x103_v5_t1 window_x103 1.0
 x104_v5_t1 obj 0.7375839151236698
 x104_v5_t1 one_v5 1.0
 x104_v5_t1 teammax_t1 1.0
 x104_v5_t1 teammin_t1 -1.0
 x104_v5_t1 slots_t1 -1.0
 x104_v5_t1 window_x104 1.0
 x105_v5_t1 obj 0.7135419460787313
 x105_v5_t1 one_v5 1.0
 x105_v5_t1 teammax_t1 1.0
 x105_v5_t1 teammin_t1 -1.0
 x105_v5_t1 slots_t1 -1.0
 x105_v5_t1 window_x105 1.0
 x106_v5_t1 obj 0.7023369333756291
 x106_v5_t1 one_v5 1.0
 x106_v5_t1 teammax_t1 1.0
 x106_v5_t1 teammin_t1 -1.0
 x106_v5_t1 slots_t1 -1.0
 x106_v5_t1 window_x106 1.0
 x107_v6_t1 obj 0.7474406909858874
 x107_v6_t1 one_v6 1.0
 x107_v6_t1 teammax_t1 1.0
 x107_v6_t1 teammin_t1 -1.0
 x107_v6_t1 slots_t1 -1.0
 x107_v6_t1 window_x107 1.0
 x108_v6_t1 obj 0.7440389202536373
 x108_v6_t1 one_v6 1.0
 x108_v6_t1 teammax_t1 1.0
 x108_v6_t1 teammin_t1 -1.0
 x108_v6_t1 slots_t1 -1.0
 x108_v6_t1 window_x108 1.0
 x109_v6_t1 obj 0.742039186614492
 x109_v6_t1 one_v6 1.0
 x109_v6_t1 teammax_t1 1.0
 x109_v6_t1 teammin_t1 -1.0
 x109_v6_t1 slots_t1 -1.0
 x109_v6_t1 window_x109 1.0
 x110_v6_t1 obj 0.7434971740282128
 x110_v6_t1 one_v6 1.0
 x110_v6_t1 teammax_t1 1.0
 x110_v6_t1 teammin_t1 -1.0
 x110_v6_t1 slots_t1 -1.0
 x110_v6_t1 window_x110 1.0
 x111_v6_t1 obj 0.7469969769916649
 x111_v6_t1 one_v6 1.0
 x111_v6_t1 teammax_t1 1.0
 x111_v6_t1 teammin_t1 -1.0
 x111_v6_t1 slots_t1 -1.0
 x111_v6_t1 window_x111 1.0
 x112_v6_t1 obj 0.7872932353696838
 x112_v6_t1 one_v6 1.0
 x112_v6_t1 teammax_t1 1.0
 x112_v6_t1 teammin_t1 -1.0
 x112_v6_t1 slots_t1 -1.0
 x112_v6_t1 window_x112 1.0
 x113_v6_t1 obj 0.7613515277743392
 x113_v6_t1 one_v6 1.0
 x113_v6_t1 teammax_t1 1.0
 x113_v6_t1 teammin_t1 -1.0
 x113_v6_t1 slots_t1 -1.0
 x113_v6_t1 window_x113 1.0
 x114_v0_t2 obj 0.17753975462013896
 x114_v0_t2 one_v0 1.0
 x114_v0_t2 teammax_t2 1.0
 x114_v0_t2 teammin_t2 -1.0
 x114_v0_t2 slots_t2 -1.0
 x114_v0_t2 window_x114 1.0
 x115_v0_t2 obj 0.23514863947215017
 x115_v0_t2 one_v0 1.0
 x115_v0_t2 teammax_t2 1.0
 x115_v0_t2 teammin_t2 -1.0
 x115_v0_t2 slots_t2 -1.0
 x115_v0_t2 window_x115 1.0
 x116_v0_t2 obj 0.19980169522828248
 x116_v0_t2 one_v0 1.0
 x116_v0_t2 teammax_t2 1.0
 x116_v0_t2 teammin_t2 -1.0
 x116_v0_t2 slots_t2 -1.0
 x116_v0_t2 window_x116 1.0
 x117_v0_t2 obj 0.18501624393980348
 x117_v0_t2 one_v0 1.0
 x117_v0_t2 teammax_t2 1.0
 x117_v0_t2 teammin_t2 -1.0
 x117_v0_t2 slots_t2 -1.0
 x117_v0_t2 window_x117 1.0
 x118_v0_t2 obj 0.18043010725312883
 x118_v0_t2 one_v0 1.0
 x118_v0_t2 teammax_t2 1.0
 x118_v0_t2 teammin_t2 -1.0
 x118_v0_t2 slots_t2 -1.0
 x118_v0_t2 window_x118 1.0
 x119_v0_t2 obj 0.18720263401679677
 x119_v0_t2 one_v0 1.0
 x119_v0_t2 teammax_t2 1.0
 x119_v0_t2 teammin_t2 -1.0
 x119_v0_t2 slots_t2 -1.0
 x119_v0_t2 window_x119 1.0
 x120_v0_t2 obj 0.19904173068049943
 x120_v0_t2 one_v0 1.0
 x120_v0_t2 teammax_t2 1.0
 x120_v0_t2 teammin_t2 -1.0
 x120_v0_t2 slots_t2 -1.0
 x120_v0_t2 window_x120 1.0
 x121_v0_t2 obj 0.23024631479213736
 x121_v0_t2 one_v0 1.0
 x121_v0_t2 teammax_t2 1.0
 x121_v0_t2 teammin_t2 -1.0
 x121_v0_t2 slots_t2 -1.0
 x121_v0_t2 window_x121 1.0
 x122_v1_t2 obj 0.6082149017002161
 x122_v1_t2 one_v1 1.0
 x122_v1_t2 teammax_t2 1.0
 x122_v1_t2 teammin_t2 -1.0
 x122_v1_t2 slots_t2 -1.0
 x122_v1_t2 window_x122 1.0
 x123_v1_t2 obj 0.6294669171498182
 x123_v1_t2 one_v1 1.0
 x123_v1_t2 teammax_t2 1.0
 x123_v1_t2 teammin_t2 -1.0
 x123_v1_t2 slots_t2 -1.0
 x123_v1_t2 window_x123 1.0
 x124_v1_t2 obj 0.7543993673372392
 x124_v1_t2 one_v1 1.0
 x124_v1_t2 teammax_t2 1.0
 x124_v1_t2 teammin_t2 -1.0
 x124_v1_t2 slots_t2 -1.0
 x124_v1_t2 window_x124 1.0
 x125_v1_t2 obj 0.6545701099203571
 x125_v1_t2 one_v1 1.0
 x125_v1_t2 teammax_t2 1.0
 x125_v1_t2 teammin_t2 -1.0
 x125_v1_t2 slots_t2 -1.0
 x125_v1_t2 window_x125 1.0
 x126_v1_t2 obj 0.6327696916839036
 x126_v1_t2 one_v1 1.0
 x126_v1_t2 teammax_t2 1.0
 x126_v1_t2 teammin_t2 -1.0
 x126_v1_t2 slots_t2 -1.0
 x126_v1_t2 window_x126 1.0
 x127_v1_t2 obj 0.6207885343361625
 x127_v1_t2 one_v1 1.0
 x127_v1_t2 teammax_t2 1.0
 x127_v1_t2 teammin_t2 -1.0
 x127_v1_t2 slots_t2 -1.0
 x127_v1_t2 window_x127 1.0
 x128_v1_t2 obj 0.6140332686496195
 x128_v1_t2 one_v1 1.0
 x128_v1_t2 teammax_t2 1.0
 x128_v1_t2 teammin_t2 -1.0
 x128_v1_t2 slots_t2 -1.0
 x128_v1_t2 window_x128 1.0
 x129_v1_t2 obj 0.6070967290249382
 x129_v1_t2 one_v1 1.0
 x129_v1_t2 teammax_t2 1.0
 x129_v1_t2 teammin_t2 -1.0
 x129_v1_t2 slots_t2 -1.0
 x129_v1_t2 window_x129 1.0
 x130_v1_t2 obj 0.6169078991336838
 x130_v1_t2 one_v1 1.0
 x130_v1_t2 teammax_t2 1.0
 x130_v1_t2 teammin_t2 -1.0
 x130_v1_t2 slots_t2 -1.0
 x130_v1_t2 window_x130 1.0
 x131_v1_t2 obj 0.6318577768298365
 x131_v1_t2 one_v1 1.0
 x131_v1_t2 teammax_t2 1.0
 x131_v1_t2 teammin_t2 -1.0
 x131_v1_t2 slots_t2 -1.0
 x131_v1_t2 window_x131 1.0
 x132_v2_t2 obj 1.3695255850291321
 x132_v2_t2 one_v2 1.0
 x132_v2_t2 teammax_t2 1.0
 x132_v2_t2 teammin_t2 -1.0
 x132_v2_t2 slots_t2 -1.0
 x132_v2_t2 window_x132 1.0
 x133_v2_t2 obj 1.632910425459131
 x133_v2_t2 one_v2 1.0
 x133_v2_t2 teammax_t2 1.0
 x133_v2_t2 teammin_t2 -1.0
 x133_v2_t2 slots_t2 -1.0
 x133_v2_t2 window_x133 1.0
 x134_v2_t2 obj 1.3730216200535088
 x134_v2_t2 one_v2 1.0
 x134_v2_t2 teammax_t2 1.0
 x134_v2_t2 teammin_t2 -1.0
 x134_v2_t2 slots_t2 -1.0
 x134_v2_t2 window_x134 1.0
 x135_v2_t2 obj 1.3738051686972053
 x135_v2_t2 one_v2 1.0
 x135_v2_t2 teammax_t2 1.0
 x135_v2_t2 teammin_t2 -1.0
 x135_v2_t2 slots_t2 -1.0
 x135_v2_t2 window_x135 1.0
 x136_v2_t2 obj 1.3737694918881562
 x136_v2_t2 one_v2 1.0
 x136_v2_t2 teammax_t2 1.0
 x136_v2_t2 teammin_t2 -1.0
 x136_v2_t2 slots_t2 -1.0
 x136_v2_t2 window_x136 1.0
 x137_v3_t2 obj 0.47244268633782643
 x137_v3_t2 one_v3 1.0
 x137_v3_t2 teammax_t2 1.0
 x137_v3_t2 teammin_t2 -1.0
 x137_v3_t2 slots_t2 -1.0
 x137_v3_t2 window_x137 1.0
 x138_v3_t2 obj 0.5554306263327398
 x138_v3_t2 one_v3 1.0
 x138_v3_t2 teammax_t2 1.0
 x138_v3_t2 teammin_t2 -1.0
 x138_v3_t2 slots_t2 -1.0
 x138_v3_t2 window_x138 1.0
 x139_v3_t2 obj 0.5135778624743514
 x139_v3_t2 one_v3 1.0
 x139_v3_t2 teammax_t2 1.0
 x139_v3_t2 teammin_t2 -1.0
 x139_v3_t2 slots_t2 -1.0
 x139_v3_t2 window_x139 1.0
 x140_v3_t2 obj 0.4931770889931492
 x140_v3_t2 one_v3 1.0
 x140_v3_t2 teammax_t2 1.0
 x140_v3_t2 teammin_t2 -1.0
 x140_v3_t2 slots_t2 -1.0
 x140_v3_t2 window_x140 1.0
 x141_v3_t2 obj 0.48263526849308125
 x141_v3_t2 one_v3 1.0
 x141_v3_t2 teammax_t2 1.0
 x141_v3_t2 teammin_t2 -1.0
 x141_v3_t2 slots_t2 -1.0
 x141_v3_t2 window_x141 1.0
 x142_v3_t2 obj 0.471905720819812
 x142_v3_t2 one_v3 1.0
 x142_v3_t2 teammax_t2 1.0
 x142_v3_t2 teammin_t2 -1.0
 x142_v3_t2 slots_t2 -1.0
 x142_v3_t2 window_x142 1.0
 x143_v3_t2 obj 0.47517831551793344
 x143_v3_t2 one_v3 1.0
 x143_v3_t2 teammax_t2 1.0
 x143_v3_t2 teammin_t2 -1.0
 x143_v3_t2 slots_t2 -1.0
 x143_v3_t2 window_x143 1.0
 x144_v3_t2 obj 0.48972299973558614
 x144_v3_t2 one_v3 1.0
 x144_v3_t2 teammax_t2 1.0
 x144_v3_t2 teammin_t2 -1.0
 x144_v3_t2 slots_t2 -1.0
 x144_v3_t2 window_x144 1.0
 x145_v4_t2 obj 0.281063926571796
 x145_v4_t2 one_v4 1.0
 x145_v4_t2 teammax_t2 1.0
 x145_v4_t2 teammin_t2 -1.0
 x145_v4_t2 slots_t2 -1.0
 x145_v4_t2 window_x145 1.0
 x146_v4_t2 obj 0.277783440063616
 x146_v4_t2 one_v4 1.0
 x146_v4_t2 teammax_t2 1.0
 x146_v4_t2 teammin_t2 -1.0
 x146_v4_t2 slots_t2 -1.0
 x146_v4_t2 window_x146 1.0
 x147_v4_t2 obj 0.3413721485260025
 x147_v4_t2 one_v4 1.0
 x147_v4_t2 teammax_t2 1.0
 x147_v4_t2 teammin_t2 -1.0
 x147_v4_t2 slots_t2 -1.0
 x147_v4_t2 window_x147 1.0
 x148_v4_t2 obj 0.3113394021714878
 x148_v4_t2 one_v4 1.0
 x148_v4_t2 teammax_t2 1.0
 x148_v4_t2 teammin_t2 -1.0
 x148_v4_t2 slots_t2 -1.0
 x148_v4_t2 window_x148 1.0
 x149_v4_t2 obj 0.2926797354168858
 x149_v4_t2 one_v4 1.0
 x149_v4_t2 teammax_t2 1.0
 x149_v4_t2 teammin_t2 -1.0
 x149_v4_t2 slots_t2 -1.0
 x149_v4_t2 window_x149 1.0
 x150_v4_t2 obj 0.2794735757319256
 x150_v4_t2 one_v4 1.0
 x150_v4_t2 teammax_t2 1.0
 x150_v4_t2 teammin_t2 -1.0
 x150_v4_t2 slots_t2 -1.0
 x150_v4_t2 window_x150 1.0
 x151_v4_t2 obj 0.28698158796349194
 x151_v4_t2 one_v4 1.0
 x151_v4_t2 teammax_t2 1.0
 x151_v4_t2 teammin_t2 -1.0
 x151_v4_t2 slots_t2 -1.0
 x151_v4_t2 window_x151 1.0
 x152_v5_t2 obj 0.9110045362191926
 x152_v5_t2 one_v5 1.0
 x152_v5_t2 teammax_t2 1.0
 x152_v5_t2 teammin_t2 -1.0
 x152_v5_t2 slots_t2 -1.0
 x152_v5_t2 window_x152 1.0
 x153_v5_t2 obj 0.9417402788793305
 x153_v5_t2 one_v5 1.0
 x153_v5_t2 teammax_t2 1.0
 x153_v5_t2 teammin_t2 -1.0
 x153_v5_t2 slots_t2 -1.0
 x153_v5_t2 window_x153 1.0
 x154_v5_t2 obj 0.8753901086560039
 x154_v5_t2 one_v5 1.0
 x154_v5_t2 teammax_t2 1.0
 x154_v5_t2 teammin_t2 -1.0
 x154_v5_t2 slots_t2 -1.0
 x154_v5_t2 window_x154 1.0
 x155_v5_t2 obj 0.9843544743845608
 x155_v5_t2 one_v5 1.0
 x155_v5_t2 teammax_t2 1.0
 x155_v5_t2 teammin_t2 -1.0
 x155_v5_t2 slots_t2 -1.0
 x155_v5_t2 window_x155 1.0
 x156_v5_t2 obj 0.9312307211933561
 x156_v5_t2 one_v5 1.0
 x156_v5_t2 teammax_t2 1.0
 x156_v5_t2 teammin_t2 -1.0
 x156_v5_t2 slots_t2 -1.0
 x156_v5_t2 window_x156 1.0
 x157_v5_t2 obj 0.9151432285877352
 x157_v5_t2 one_v5 1.0
 x157_v5_t2 teammax_t2 1.0
 x157_v5_t2 teammin_t2 -1.0
 x157_v5_t2 slots_t2 -1.0
 x157_v5_t2 window_x157 1.0
 x158_v5_t2 obj 0.9248243379087859
 x158_v5_t2 one_v5 1.0
 x158_v5_t2 teammax_t2 1.0
 x158_v5_t2 teammin_t2 -1.0
 x158_v5_t2 slots_t2 -1.0
 x158_v5_t2 window_x158 1.0
 x159_v5_t2 obj 0.9405401376829488
 x159_v5_t2 one_v5 1.0
 x159_v5_t2 teammax_t2 1.0
 x159_v5_t2 teammin_t2 -1.0
 x159_v5_t2 slots_t2 -1.0
 x159_v5_t2 window_x159 1.0
 x160_v6_t2 obj 0.9773181015885481
 x160_v6_t2 one_v6 1.0
 x160_v6_t2 teammax_t2 1.0
 x160_v6_t2 teammin_t2 -1.0
 x160_v6_t2 slots_t2 -1.0
 x160_v6_t2 window_x160 1.0
 x161_v6_t2 obj 1.0145707782855335
 x161_v6_t2 one_v6 1.0
 x161_v6_t2 teammax_t2 1.0
 x161_v6_t2 teammin_t2 -1.0
 x161_v6_t2 slots_t2 -1.0
 x161_v6_t2 window_x161 1.0
 x162_v6_t2 obj 0.9410023636431288
 x162_v6_t2 one_v6 1.0
 x162_v6_t2 teammax_t2 1.0
 x162_v6_t2 teammin_t2 -1.0
 x162_v6_t2 slots_t2 -1.0
 x162_v6_t2 window_x162 1.0
 x163_v6_t2 obj 0.9830623046514766
 x163_v6_t2 one_v6 1.0
 x163_v6_t2 teammax_t2 1.0
 x163_v6_t2 teammin_t2 -1.0
 x163_v6_t2 slots_t2 -1.0
 x163_v6_t2 window_x163 1.0
 x164_v6_t2 obj 0.998003552577828
 x164_v6_t2 one_v6 1.0
 x164_v6_t2 teammax_t2 1.0
 x164_v6_t2 teammin_t2 -1.0
 x164_v6_t2 slots_t2 -1.0
 x164_v6_t2 window_x164 1.0
 x165_v6_t2 obj 1.0206608651179594
 x165_v6_t2 one_v6 1.0
 x165_v6_t2 teammax_t2 1.0
 x165_v6_t2 teammin_t2 -1.0
 x165_v6_t2 slots_t2 -1.0
 x165_v6_t2 window_x165 1.0
 x166_v0_t0 obj 0.9426945365543193
 x166_v0_t0 one_v0 1.0
 x166_v0_t0 teammax_t0 1.0
 x166_v0_t0 teammin_t0 -1.0
 x166_v0_t0 slots_t0 -1.0
 x166_v0_t0 window_x166 1.0
 x167_v0_t0 obj 0.9442368702344269
 x167_v0_t0 one_v0 1.0
 x167_v0_t0 teammax_t0 1.0
 x167_v0_t0 teammin_t0 -1.0
 x167_v0_t0 slots_t0 -1.0
 x167_v0_t0 window_x167 1.0
 x168_v0_t0 obj 0.9503831214530523
 x168_v0_t0 one_v0 1.0
 x168_v0_t0 teammax_t0 1.0
 x168_v0_t0 teammin_t0 -1.0
 x168_v0_t0 slots_t0 -1.0
 x168_v0_t0 window_x168 1.0
 x169_v0_t0 obj 0.9519254551331598
 x169_v0_t0 one_v0 1.0
 x169_v0_t0 teammax_t0 1.0
 x169_v0_t0 teammin_t0 -1.0
 x169_v0_t0 slots_t0 -1.0
 x169_v0_t0 window_x169 1.0
 x170_v0_t0 obj 0.9483548791878147
 x170_v0_t0 one_v0 1.0
 x170_v0_t0 teammax_t0 1.0
 x170_v0_t0 teammin_t0 -1.0
 x170_v0_t0 slots_t0 -1.0
 x170_v0_t0 window_x170 1.0
 x171_v1_t0 obj 1.290843789325981
 x171_v1_t0 one_v1 1.0
 x171_v1_t0 teammax_t0 1.0
 x171_v1_t0 teammin_t0 -1.0
 x171_v1_t0 slots_t0 -1.0
 x171_v1_t0 window_x171 1.0
 x172_v1_t0 obj 1.2908357724364636
 x172_v1_t0 one_v1 1.0
 x172_v1_t0 teammax_t0 1.0
 x172_v1_t0 teammin_t0 -1.0
 x172_v1_t0 slots_t0 -1.0
 x172_v1_t0 window_x172 1.0
 x173_v1_t0 obj 1.2935645630347317
 x173_v1_t0 one_v1 1.0
 x173_v1_t0 teammax_t0 1.0
 x173_v1_t0 teammin_t0 -1.0
 x173_v1_t0 slots_t0 -1.0
 x173_v1_t0 window_x173 1.0
 x174_v1_t0 obj 1.2939062210510932
 x174_v1_t0 one_v1 1.0
 x174_v1_t0 teammax_t0 1.0
 x174_v1_t0 teammin_t0 -1.0
 x174_v1_t0 slots_t0 -1.0
 x174_v1_t0 window_x174 1.0
 x175_v1_t0 obj 1.2935645630347317
 x175_v1_t0 one_v1 1.0
 x175_v1_t0 teammax_t0 1.0
 x175_v1_t0 teammin_t0 -1.0
 x175_v1_t0 slots_t0 -1.0
 x175_v1_t0 window_x175 1.0
 x176_v2_t0 obj 0.575570108089789
 x176_v2_t0 one_v2 1.0
 x176_v2_t0 teammax_t0 1.0
 x176_v2_t0 teammin_t0 -1.0
 x176_v2_t0 slots_t0 -1.0
 x176_v2_t0 window_x176 1.0
 x177_v2_t0 obj 0.575570108089789
 x177_v2_t0 one_v2 1.0
 x177_v2_t0 teammax_t0 1.0
 x177_v2_t0 teammin_t0 -1.0
 x177_v2_t0 slots_t0 -1.0
 x177_v2_t0 window_x177 1.0
 x178_v2_t0 obj 0.575570108089789
 x178_v2_t0 one_v2 1.0
 x178_v2_t0 teammax_t0 1.0
 x178_v2_t0 teammin_t0 -1.0
 x178_v2_t0 slots_t0 -1.0
 x178_v2_t0 window_x178 1.0
 x179_v2_t0 obj 0.575570108089789
 x179_v2_t0 one_v2 1.0
 x179_v2_t0 teammax_t0 1.0
 x179_v2_t0 teammin_t0 -1.0
 x179_v2_t0 slots_t0 -1.0
 x179_v2_t0 window_x179 1.0
 x180_v2_t0 obj 0.575570108089789
 x180_v2_t0 one_v2 1.0
 x180_v2_t0 teammax_t0 1.0
 x180_v2_t0 teammin_t0 -1.0
 x180_v2_t0 slots_t0 -1.0
 x180_v2_t0 window_x180 1.0
 x181_v3_t0 obj 1.478768007720912
 x181_v3_t0 one_v3 1.0
 x181_v3_t0 teammax_t0 1.0
 x181_v3_t0 teammin_t0 -1.0
 x181_v3_t0 slots_t0 -1.0
 x181_v3_t0 window_x181 1.0
 x182_v3_t0 obj 1.4816912833329723
 x182_v3_t0 one_v3 1.0
 x182_v3_t0 teammax_t0 1.0
 x182_v3_t0 teammin_t0 -1.0
 x182_v3_t0 slots_t0 -1.0
 x182_v3_t0 window_x182 1.0
 x183_v3_t0 obj 1.4820628465003352
 x183_v3_t0 one_v3 1.0
 x183_v3_t0 teammax_t0 1.0
 x183_v3_t0 teammin_t0 -1.0
 x183_v3_t0 slots_t0 -1.0
 x183_v3_t0 window_x183 1.0
 x184_v3_t0 obj 1.4816912833329723
 x184_v3_t0 one_v3 1.0
 x184_v3_t0 teammax_t0 1.0
 x184_v3_t0 teammin_t0 -1.0
 x184_v3_t0 slots_t0 -1.0
 x184_v3_t0 window_x184 1.0
 x185_v3_t0 obj 1.4816912833329723
 x185_v3_t0 one_v3 1.0
 x185_v3_t0 teammax_t0 1.0
 x185_v3_t0 teammin_t0 -1.0
 x185_v3_t0 slots_t0 -1.0
 x185_v3_t0 window_x185 1.0
 x186_v4_t0 obj 1.0311092554685175
 x186_v4_t0 one_v4 1.0
 x186_v4_t0 teammax_t0 1.0
 x186_v4_t0 teammin_t0 -1.0
 x186_v4_t0 slots_t0 -1.0
 x186_v4_t0 window_x186 1.0
 x187_v4_t0 obj 1.0347793267397605
 x187_v4_t0 one_v4 1.0
 x187_v4_t0 teammax_t0 1.0
 x187_v4_t0 teammin_t0 -1.0
 x187_v4_t0 slots_t0 -1.0
 x187_v4_t0 window_x187 1.0
 x188_v4_t0 obj 1.0384350505059583
 x188_v4_t0 one_v4 1.0
 x188_v4_t0 teammax_t0 1.0
 x188_v4_t0 teammin_t0 -1.0
 x188_v4_t0 slots_t0 -1.0
 x188_v4_t0 window_x188 1.0
 x189_v4_t0 obj 1.0377108674297963
 x189_v4_t0 one_v4 1.0
 x189_v4_t0 teammax_t0 1.0
 x189_v4_t0 teammin_t0 -1.0
 x189_v4_t0 slots_t0 -1.0
 x189_v4_t0 window_x189 1.0
 x190_v4_t0 obj 1.0421051217772013
 x190_v4_t0 one_v4 1.0
 x190_v4_t0 teammax_t0 1.0
 x190_v4_t0 teammin_t0 -1.0
 x190_v4_t0 slots_t0 -1.0
 x190_v4_t0 window_x190 1.0
 x191_v5_t0 obj 0.11425162404176586
 x191_v5_t0 one_v5 1.0
 x191_v5_t0 teammax_t0 1.0
 x191_v5_t0 teammin_t0 -1.0
 x191_v5_t0 slots_t0 -1.0
 x191_v5_t0 window_x191 1.0
 x192_v5_t0 obj 0.11680604170896391
 x192_v5_t0 one_v5 1.0
 x192_v5_t0 teammax_t0 1.0
 x192_v5_t0 teammin_t0 -1.0
 x192_v5_t0 slots_t0 -1.0
 x192_v5_t0 window_x192 1.0
 x193_v5_t0 obj 0.13225759626921274
 x193_v5_t0 one_v5 1.0
 x193_v5_t0 teammax_t0 1.0
 x193_v5_t0 teammin_t0 -1.0
 x193_v5_t0 slots_t0 -1.0
 x193_v5_t0 window_x193 1.0
 x194_v5_t0 obj 0.13486583874177724
 x194_v5_t0 one_v5 1.0
 x194_v5_t0 teammax_t0 1.0
 x194_v5_t0 teammin_t0 -1.0
 x194_v5_t0 slots_t0 -1.0
 x194_v5_t0 window_x194 1.0
 x195_v5_t0 obj 0.1536433063795078
 x195_v5_t0 one_v5 1.0
 x195_v5_t0 teammax_t0 1.0
 x195_v5_t0 teammin_t0 -1.0
 x195_v5_t0 slots_t0 -1.0
 x195_v5_t0 window_x195 1.0
 x196_v6_t0 obj 0.1191103867577699
 x196_v6_t0 one_v6 1.0
 x196_v6_t0 teammax_t0 1.0
 x196_v6_t0 teammin_t0 -1.0
 x196_v6_t0 slots_t0 -1.0
 x196_v6_t0 window_x196 1.0
 x197_v6_t0 obj 0.11829785607256998
 x197_v6_t0 one_v6 1.0
 x197_v6_t0 teammax_t0 1.0
 x197_v6_t0 teammin_t0 -1.0
 x197_v6_t0 slots_t0 -1.0
 x197_v6_t0 window_x197 1.0
 x198_v6_t0 obj 0.13026880123876558
 x198_v6_t0 one_v6 1.0
 x198_v6_t0 teammax_t0 1.0
 x198_v6_t0 teammin_t0 -1.0
 x198_v6_t0 slots_t0 -1.0
 x198_v6_t0 window_x198 1.0
 x199_v6_t0 obj 0.13631337517503128
 x199_v6_t0 one_v6 1.0
 x199_v6_t0 teammax_t0 1.0
 x199_v6_t0 teammin_t0 -1.0
 x199_v6_t0 slots_t0 -1.0
 x199_v6_t0 window_x199 1.0
 x200_v6_t0 obj 0.15287723040745077
 x200_v6_t0 one_v6 1.0
 x200_v6_t0 teammax_t0 1.0
 x200_v6_t0 teammin_t0 -1.0
 x200_v6_t0 slots_t0 -1.0
 x200_v6_t0 window_x200 1.0
 x201_v0_t1 obj 1.0689538803252105
 x201_v0_t1 one_v0 1.0
 x201_v0_t1 teammax_t1 1.0
 x201_v0_t1 teammin_t1 -1.0
 x201_v0_t1 slots_t1 -1.0
 x201_v0_t1 window_x201 1.0
 x202_v0_t1 obj 1.0689538803252105
 x202_v0_t1 one_v0 1.0
 x202_v0_t1 teammax_t1 1.0
 x202_v0_t1 teammin_t1 -1.0
 x202_v0_t1 slots_t1 -1.0
 x202_v0_t1 window_x202 1.0
 x203_v0_t1 obj 1.0689538803252105
 x203_v0_t1 one_v0 1.0
 x203_v0_t1 teammax_t1 1.0
 x203_v0_t1 teammin_t1 -1.0
 x203_v0_t1 slots_t1 -1.0
 x203_v0_t1 window_x203 1.0
 x204_v0_t1 obj 1.0704962140053182
 x204_v0_t1 one_v0 1.0
 x204_v0_t1 teammax_t1 1.0
 x204_v0_t1 teammin_t1 -1.0
 x204_v0_t1 slots_t1 -1.0
 x204_v0_t1 window_x204 1.0
 x205_v0_t1 obj 1.0704962140053182
 x205_v0_t1 one_v0 1.0
 x205_v0_t1 teammax_t1 1.0
 x205_v0_t1 teammin_t1 -1.0
 x205_v0_t1 slots_t1 -1.0
 x205_v0_t1 window_x205 1.0
 x206_v1_t1 obj 1.086124790509182
 x206_v1_t1 one_v1 1.0
 x206_v1_t1 teammax_t1 1.0
 x206_v1_t1 teammin_t1 -1.0
 x206_v1_t1 slots_t1 -1.0
 x206_v1_t1 window_x206 1.0
 x207_v1_t1 obj 1.0861167736196644
 x207_v1_t1 one_v1 1.0
 x207_v1_t1 teammax_t1 1.0
 x207_v1_t1 teammin_t1 -1.0
 x207_v1_t1 slots_t1 -1.0
 x207_v1_t1 window_x207 1.0
 x208_v1_t1 obj 1.086124790509182
 x208_v1_t1 one_v1 1.0
 x208_v1_t1 teammax_t1 1.0
 x208_v1_t1 teammin_t1 -1.0
 x208_v1_t1 slots_t1 -1.0
 x208_v1_t1 window_x208 1.0
 x209_v1_t1 obj 1.0861167736196644
 x209_v1_t1 one_v1 1.0
 x209_v1_t1 teammax_t1 1.0
 x209_v1_t1 teammin_t1 -1.0
 x209_v1_t1 slots_t1 -1.0
 x209_v1_t1 window_x209 1.0
 x210_v1_t1 obj 1.086124790509182
 x210_v1_t1 one_v1 1.0
 x210_v1_t1 teammax_t1 1.0
 x210_v1_t1 teammin_t1 -1.0
 x210_v1_t1 slots_t1 -1.0
 x210_v1_t1 window_x210 1.0
 x211_v2_t1 obj 0.41691209087476055
 x211_v2_t1 one_v2 1.0
 x211_v2_t1 teammax_t1 1.0
 x211_v2_t1 teammin_t1 -1.0
 x211_v2_t1 slots_t1 -1.0
 x211_v2_t1 window_x211 1.0
 x212_v2_t1 obj 0.41691130085150124
 x212_v2_t1 one_v2 1.0
 x212_v2_t1 teammax_t1 1.0
 x212_v2_t1 teammin_t1 -1.0
 x212_v2_t1 slots_t1 -1.0
 x212_v2_t1 window_x212 1.0
 x213_v2_t1 obj 0.43295724978778916
 x213_v2_t1 one_v2 1.0
 x213_v2_t1 teammax_t1 1.0
 x213_v2_t1 teammin_t1 -1.0
 x213_v2_t1 slots_t1 -1.0
 x213_v2_t1 window_x213 1.0
 x214_v2_t1 obj 0.4329564597645298
 x214_v2_t1 one_v2 1.0
 x214_v2_t1 teammax_t1 1.0
 x214_v2_t1 teammin_t1 -1.0
 x214_v2_t1 slots_t1 -1.0
 x214_v2_t1 window_x214 1.0
 x215_v2_t1 obj 0.5039460504253194
 x215_v2_t1 one_v2 1.0
 x215_v2_t1 teammax_t1 1.0
 x215_v2_t1 teammin_t1 -1.0
 x215_v2_t1 slots_t1 -1.0
 x215_v2_t1 window_x215 1.0
 x216_v3_t1 obj 1.2654127528213297
 x216_v3_t1 one_v3 1.0
 x216_v3_t1 teammax_t1 1.0
 x216_v3_t1 teammin_t1 -1.0
 x216_v3_t1 slots_t1 -1.0
 x216_v3_t1 window_x216 1.0
 x217_v3_t1 obj 1.2654127528213297
 x217_v3_t1 one_v3 1.0
 x217_v3_t1 teammax_t1 1.0
 x217_v3_t1 teammin_t1 -1.0
 x217_v3_t1 slots_t1 -1.0
 x217_v3_t1 window_x217 1.0
 x218_v3_t1 obj 1.2654127528213297
 x218_v3_t1 one_v3 1.0
 x218_v3_t1 teammax_t1 1.0
 x218_v3_t1 teammin_t1 -1.0
 x218_v3_t1 slots_t1 -1.0
 x218_v3_t1 window_x218 1.0
 x219_v3_t1 obj 1.2675444153922373
 x219_v3_t1 one_v3 1.0
 x219_v3_t1 teammax_t1 1.0
 x219_v3_t1 teammin_t1 -1.0
 x219_v3_t1 slots_t1 -1.0
 x219_v3_t1 window_x219 1.0
 x220_v3_t1 obj 1.2675444153922373
 x220_v3_t1 one_v3 1.0
 x220_v3_t1 teammax_t1 1.0
 x220_v3_t1 teammin_t1 -1.0
 x220_v3_t1 slots_t1 -1.0
 x220_v3_t1 window_x220 1.0
 x221_v4_t1 obj 1.157973671436048
 x221_v4_t1 one_v4 1.0
 x221_v4_t1 teammax_t1 1.0
 x221_v4_t1 teammin_t1 -1.0
 x221_v4_t1 slots_t1 -1.0
 x221_v4_t1 window_x221 1.0
 x222_v4_t1 obj 1.157973671436048
 x222_v4_t1 one_v4 1.0
 x222_v4_t1 teammax_t1 1.0
 x222_v4_t1 teammin_t1 -1.0
 x222_v4_t1 slots_t1 -1.0
 x222_v4_t1 window_x222 1.0
 x223_v4_t1 obj 1.157973671436048
 x223_v4_t1 one_v4 1.0
 x223_v4_t1 teammax_t1 1.0
 x223_v4_t1 teammin_t1 -1.0
 x223_v4_t1 slots_t1 -1.0
 x223_v4_t1 window_x223 1.0
 x224_v4_t1 obj 1.161643742707291
 x224_v4_t1 one_v4 1.0
 x224_v4_t1 teammax_t1 1.0
 x224_v4_t1 teammin_t1 -1.0
 x224_v4_t1 slots_t1 -1.0
 x224_v4_t1 window_x224 1.0
 x225_v4_t1 obj 1.1556729479810743
 x225_v4_t1 one_v4 1.0
 x225_v4_t1 teammax_t1 1.0
 x225_v4_t1 teammin_t1 -1.0
 x225_v4_t1 slots_t1 -1.0
 x225_v4_t1 window_x225 1.0
 x226_v5_t1 obj 0.7325862927280617
 x226_v5_t1 one_v5 1.0
 x226_v5_t1 teammax_t1 1.0
 x226_v5_t1 teammin_t1 -1.0
 x226_v5_t1 slots_t1 -1.0
 x226_v5_t1 window_x226 1.0
 x227_v5_t1 obj 0.7325906515516941
 x227_v5_t1 one_v5 1.0
 x227_v5_t1 teammax_t1 1.0
 x227_v5_t1 teammin_t1 -1.0
 x227_v5_t1 slots_t1 -1.0
 x227_v5_t1 window_x227 1.0
 x228_v5_t1 obj 0.7327393493391229
 x228_v5_t1 one_v5 1.0
 x228_v5_t1 teammax_t1 1.0
 x228_v5_t1 teammin_t1 -1.0
 x228_v5_t1 slots_t1 -1.0
 x228_v5_t1 window_x228 1.0
 x229_v5_t1 obj 0.7330430976336386
 x229_v5_t1 one_v5 1.0
 x229_v5_t1 teammax_t1 1.0
 x229_v5_t1 teammin_t1 -1.0
 x229_v5_t1 slots_t1 -1.0
 x229_v5_t1 window_x229 1.0
 x230_v5_t1 obj 0.7331917954210673
 x230_v5_t1 one_v5 1.0
 x230_v5_t1 teammax_t1 1.0
 x230_v5_t1 teammin_t1 -1.0
 x230_v5_t1 slots_t1 -1.0
 x230_v5_t1 window_x230 1.0
 x231_v6_t1 obj 0.7799247907741387
 x231_v6_t1 one_v6 1.0
 x231_v6_t1 teammax_t1 1.0
 x231_v6_t1 teammin_t1 -1.0
 x231_v6_t1 slots_t1 -1.0
 x231_v6_t1 window_x231 1.0
 x232_v6_t1 obj 0.7798920756252488
 x232_v6_t1 one_v6 1.0
 x232_v6_t1 teammax_t1 1.0
 x232_v6_t1 teammin_t1 -1.0
 x232_v6_t1 slots_t1 -1.0
 x232_v6_t1 window_x232 1.0
 x233_v6_t1 obj 0.7800497185613473
 x233_v6_t1 one_v6 1.0
 x233_v6_t1 teammax_t1 1.0
 x233_v6_t1 teammin_t1 -1.0
 x233_v6_t1 slots_t1 -1.0
 x233_v6_t1 window_x233 1.0
 x234_v6_t1 obj 0.7804214731523231
 x234_v6_t1 one_v6 1.0
 x234_v6_t1 teammax_t1 1.0
 x234_v6_t1 teammin_t1 -1.0
 x234_v6_t1 slots_t1 -1.0
 x234_v6_t1 window_x234 1.0
 x235_v6_t1 obj 0.7805791160884217
 x235_v6_t1 one_v6 1.0
 x235_v6_t1 teammax_t1 1.0
 x235_v6_t1 teammin_t1 -1.0
 x235_v6_t1 slots_t1 -1.0
 x235_v6_t1 window_x235 1.0
 x236_v0_t2 obj 0.17842584409709678
 x236_v0_t2 one_v0 1.0
 x236_v0_t2 teammax_t2 1.0
 x236_v0_t2 teammin_t2 -1.0
 x236_v0_t2 slots_t2 -1.0
 x236_v0_t2 window_x236 1.0
 x237_v0_t2 obj 0.17854921771280896
 x237_v0_t2 one_v0 1.0
 x237_v0_t2 teammax_t2 1.0
 x237_v0_t2 teammin_t2 -1.0
 x237_v0_t2 slots_t2 -1.0
 x237_v0_t2 window_x237 1.0
 x238_v0_t2 obj 0.19273491555493386
 x238_v0_t2 one_v0 1.0
 x238_v0_t2 teammax_t2 1.0
 x238_v0_t2 teammin_t2 -1.0
 x238_v0_t2 slots_t2 -1.0
 x238_v0_t2 window_x238 1.0
 x239_v0_t2 obj 0.19427724923504144
 x239_v0_t2 one_v0 1.0
 x239_v0_t2 teammax_t2 1.0
 x239_v0_t2 teammin_t2 -1.0
 x239_v0_t2 slots_t2 -1.0
 x239_v0_t2 window_x239 1.0
 x240_v0_t2 obj 0.19683027757031935
 x240_v0_t2 one_v0 1.0
 x240_v0_t2 teammax_t2 1.0
 x240_v0_t2 teammin_t2 -1.0
 x240_v0_t2 slots_t2 -1.0
 x240_v0_t2 window_x240 1.0
 x241_v1_t2 obj 1.3393637491844665
 x241_v1_t2 one_v1 1.0
 x241_v1_t2 teammax_t2 1.0
 x241_v1_t2 teammin_t2 -1.0
 x241_v1_t2 slots_t2 -1.0
 x241_v1_t2 window_x241 1.0
 x242_v1_t2 obj 1.354560601964319
 x242_v1_t2 one_v1 1.0
 x242_v1_t2 teammax_t2 1.0
 x242_v1_t2 teammin_t2 -1.0
 x242_v1_t2 slots_t2 -1.0
 x242_v1_t2 window_x242 1.0
 x243_v1_t2 obj 1.356599455782523
 x243_v1_t2 one_v1 1.0
 x243_v1_t2 teammax_t2 1.0
 x243_v1_t2 teammin_t2 -1.0
 x243_v1_t2 slots_t2 -1.0
 x243_v1_t2 window_x243 1.0
 x244_v1_t2 obj 1.3686827138688826
 x244_v1_t2 one_v1 1.0
 x244_v1_t2 teammax_t2 1.0
 x244_v1_t2 teammin_t2 -1.0
 x244_v1_t2 slots_t2 -1.0
 x244_v1_t2 window_x244 1.0
 x245_v1_t2 obj 1.3680761644870114
 x245_v1_t2 one_v1 1.0
 x245_v1_t2 teammax_t2 1.0
 x245_v1_t2 teammin_t2 -1.0
 x245_v1_t2 slots_t2 -1.0
 x245_v1_t2 window_x245 1.0
 x246_v2_t2 obj 1.4500491229171688
 x246_v2_t2 one_v2 1.0
 x246_v2_t2 teammax_t2 1.0
 x246_v2_t2 teammin_t2 -1.0
 x246_v2_t2 slots_t2 -1.0
 x246_v2_t2 window_x246 1.0
 x247_v2_t2 obj 1.4536392508000087
 x247_v2_t2 one_v2 1.0
 x247_v2_t2 teammax_t2 1.0
 x247_v2_t2 teammin_t2 -1.0
 x247_v2_t2 slots_t2 -1.0
 x247_v2_t2 window_x247 1.0
 x248_v2_t2 obj 1.4550446870330762
 x248_v2_t2 one_v2 1.0
 x248_v2_t2 teammax_t2 1.0
 x248_v2_t2 teammin_t2 -1.0
 x248_v2_t2 slots_t2 -1.0
 x248_v2_t2 window_x248 1.0
 x249_v2_t2 obj 1.4582817936032666
 x249_v2_t2 one_v2 1.0
 x249_v2_t2 teammax_t2 1.0
 x249_v2_t2 teammin_t2 -1.0
 x249_v2_t2 slots_t2 -1.0
 x249_v2_t2 window_x249 1.0
 x250_v2_t2 obj 1.4608450069364711
 x250_v2_t2 one_v2 1.0
 x250_v2_t2 teammax_t2 1.0
 x250_v2_t2 teammin_t2 -1.0
 x250_v2_t2 slots_t2 -1.0
 x250_v2_t2 window_x250 1.0
 x251_v3_t2 obj 0.5163113263487151
 x251_v3_t2 one_v3 1.0
 x251_v3_t2 teammax_t2 1.0
 x251_v3_t2 teammin_t2 -1.0
 x251_v3_t2 slots_t2 -1.0
 x251_v3_t2 window_x251 1.0
 x252_v3_t2 obj 1.4494672141749168
 x252_v3_t2 one_v3 1.0
 x252_v3_t2 teammax_t2 1.0
 x252_v3_t2 teammin_t2 -1.0
 x252_v3_t2 slots_t2 -1.0
 x252_v3_t2 window_x252 1.0
 x253_v3_t2 obj 1.4643749286502459
 x253_v3_t2 one_v3 1.0
 x253_v3_t2 teammax_t2 1.0
 x253_v3_t2 teammin_t2 -1.0
 x253_v3_t2 slots_t2 -1.0
 x253_v3_t2 window_x253 1.0
 x254_v3_t2 obj 1.4661866538877373
 x254_v3_t2 one_v3 1.0
 x254_v3_t2 teammax_t2 1.0
 x254_v3_t2 teammin_t2 -1.0
 x254_v3_t2 slots_t2 -1.0
 x254_v3_t2 window_x254 1.0
 x255_v3_t2 obj 1.4785653239613836
 x255_v3_t2 one_v3 1.0
 x255_v3_t2 teammax_t2 1.0
 x255_v3_t2 teammin_t2 -1.0
 x255_v3_t2 slots_t2 -1.0
 x255_v3_t2 window_x255 1.0
 x256_v4_t2 obj 0.27792826737883464
 x256_v4_t2 one_v4 1.0
 x256_v4_t2 teammax_t2 1.0
 x256_v4_t2 teammin_t2 -1.0
 x256_v4_t2 slots_t2 -1.0
 x256_v4_t2 window_x256 1.0
 x257_v4_t2 obj 0.27847048551453674
 x257_v4_t2 one_v4 1.0
 x257_v4_t2 teammax_t2 1.0
 x257_v4_t2 teammin_t2 -1.0
 x257_v4_t2 slots_t2 -1.0
 x257_v4_t2 window_x257 1.0
 x258_v4_t2 obj 0.28640744461168455
 x258_v4_t2 one_v4 1.0
 x258_v4_t2 teammax_t2 1.0
 x258_v4_t2 teammin_t2 -1.0
 x258_v4_t2 slots_t2 -1.0
 x258_v4_t2 window_x258 1.0
 x259_v4_t2 obj 0.294357064577179
 x259_v4_t2 one_v4 1.0
 x259_v4_t2 teammax_t2 1.0
 x259_v4_t2 teammin_t2 -1.0
 x259_v4_t2 slots_t2 -1.0
 x259_v4_t2 window_x259 1.0
 x260_v4_t2 obj 0.2978634621261403
 x260_v4_t2 one_v4 1.0
 x260_v4_t2 teammax_t2 1.0
 x260_v4_t2 teammin_t2 -1.0
 x260_v4_t2 slots_t2 -1.0
 x260_v4_t2 window_x260 1.0
 x261_v5_t2 obj 0.8845267128133549
 x261_v5_t2 one_v5 1.0
 x261_v5_t2 teammax_t2 1.0
 x261_v5_t2 teammin_t2 -1.0
 x261_v5_t2 slots_t2 -1.0
 x261_v5_t2 window_x261 1.0
 x262_v5_t2 obj 0.8952331163496616
 x262_v5_t2 one_v5 1.0
 x262_v5_t2 teammax_t2 1.0
 x262_v5_t2 teammin_t2 -1.0
 x262_v5_t2 slots_t2 -1.0
 x262_v5_t2 window_x262 1.0
 x263_v5_t2 obj 0.89885615180285
 x263_v5_t2 one_v5 1.0
 x263_v5_t2 teammax_t2 1.0
 x263_v5_t2 teammin_t2 -1.0
 x263_v5_t2 slots_t2 -1.0
 x263_v5_t2 window_x263 1.0
 x264_v5_t2 obj 0.9056188439519959
 x264_v5_t2 one_v5 1.0
 x264_v5_t2 teammax_t2 1.0
 x264_v5_t2 teammin_t2 -1.0
 x264_v5_t2 slots_t2 -1.0
 x264_v5_t2 window_x264 1.0
 x265_v5_t2 obj 0.9126078063189091
 x265_v5_t2 one_v5 1.0
 x265_v5_t2 teammax_t2 1.0
 x265_v5_t2 teammin_t2 -1.0
 x265_v5_t2 slots_t2 -1.0
 x265_v5_t2 window_x265 1.0
 x266_v6_t2 obj 0.9496919464481478
 x266_v6_t2 one_v6 1.0
 x266_v6_t2 teammax_t2 1.0
 x266_v6_t2 teammin_t2 -1.0
 x266_v6_t2 slots_t2 -1.0
 x266_v6_t2 window_x266 1.0
 x267_v6_t2 obj 0.9602476744080066
 x267_v6_t2 one_v6 1.0
 x267_v6_t2 teammax_t2 1.0
 x267_v6_t2 teammin_t2 -1.0
 x267_v6_t2 slots_t2 -1.0
 x267_v6_t2 window_x267 1.0
 x268_v6_t2 obj 0.9641074399711217
 x268_v6_t2 one_v6 1.0
 x268_v6_t2 teammax_t2 1.0
 x268_v6_t2 teammin_t2 -1.0
 x268_v6_t2 slots_t2 -1.0
 x268_v6_t2 window_x268 1.0
 x269_v6_t2 obj 0.9599642954404572
 x269_v6_t2 one_v6 1.0
 x269_v6_t2 teammax_t2 1.0
 x269_v6_t2 teammin_t2 -1.0
 x269_v6_t2 slots_t2 -1.0
 x269_v6_t2 window_x269 1.0
 x270_v6_t2 obj 0.9775644370380956
 x270_v6_t2 one_v6 1.0
 x270_v6_t2 teammax_t2 1.0
 x270_v6_t2 teammin_t2 -1.0
 x270_v6_t2 slots_t2 -1.0
 x270_v6_t2 window_x270 1.0
 y0 obj -5.0
 y0 teammax_t0 -7.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -7.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.5
 y2 teammax_t2 -7.0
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
 tot_t0_0 window_x195 -1.0
 tot_t0_0 window_x196 -1.0
 tot_t0_0 window_x197 -1.0
 tot_t0_0 window_x198 -1.0
 tot_t0_0 window_x199 -1.0
 tot_t0_0 window_x200 -1.0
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
 tot_t1_0 window_x230 -1.0
 tot_t1_0 window_x231 -1.0
 tot_t1_0 window_x232 -1.0
 tot_t1_0 window_x233 -1.0
 tot_t1_0 window_x234 -1.0
 tot_t1_0 window_x235 -1.0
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
 tot_t2_0 window_x114 -1.0
 tot_t2_0 window_x115 -1.0
 tot_t2_0 window_x116 -1.0
 tot_t2_0 window_x117 -1.0
 tot_t2_0 window_x118 -1.0
 tot_t2_0 window_x119 -1.0
 tot_t2_0 window_x120 -1.0
 tot_t2_0 window_x121 -1.0
 tot_t2_0 window_x122 -1.0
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
 tot_t2_0 window_x268 -1.0
 tot_t2_0 window_x269 -1.0
 tot_t2_0 window_x270 -1.0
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
 BV bnd x22_v1_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v2_t0
 BV bnd x27_v3_t0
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
 BV bnd x48_v5_t0
 BV bnd x49_v5_t0
 BV bnd x50_v5_t0
 BV bnd x51_v5_t0
 BV bnd x52_v5_t0
 BV bnd x53_v5_t0
 BV bnd x54_v6_t0
 BV bnd x55_v6_t0
 BV bnd x56_v6_t0
 BV bnd x57_v6_t0
 BV bnd x58_v6_t0
 BV bnd x59_v0_t1
 BV bnd x60_v0_t1
 BV bnd x61_v0_t1
 BV bnd x62_v0_t1
 BV bnd x63_v0_t1
 BV bnd x64_v0_t1
 BV bnd x65_v0_t1
 BV bnd x66_v0_t1
 BV bnd x67_v0_t1
 BV bnd x68_v0_t1
 BV bnd x69_v1_t1
 BV bnd x70_v1_t1
 BV bnd x71_v1_t1
 BV bnd x72_v1_t1
 BV bnd x73_v1_t1
 BV bnd x74_v1_t1
 BV bnd x75_v1_t1
 BV bnd x76_v1_t1
 BV bnd x77_v2_t1
 BV bnd x78_v2_t1
 BV bnd x79_v2_t1
 BV bnd x80_v2_t1
 BV bnd x81_v3_t1
 BV bnd x82_v3_t1
 BV bnd x83_v3_t1
 BV bnd x84_v3_t1
 BV bnd x85_v3_t1
 BV bnd x86_v3_t1
 BV bnd x87_v3_t1
 BV bnd x88_v3_t1
 BV bnd x89_v3_t1
 BV bnd x90_v3_t1
 BV bnd x91_v4_t1
 BV bnd x92_v4_t1
 BV bnd x93_v4_t1
 BV bnd x94_v4_t1
 BV bnd x95_v4_t1
 BV bnd x96_v4_t1
 BV bnd x97_v4_t1
 BV bnd x98_v4_t1
 BV bnd x99_v5_t1
 BV bnd x100_v5_t1
 BV bnd x101_v5_t1
 BV bnd x102_v5_t1
 BV bnd x103_v5_t1
 BV bnd x104_v5_t1
 BV bnd x105_v5_t1
 BV bnd x106_v5_t1
 BV bnd x107_v6_t1
 BV bnd x108_v6_t1
 BV bnd x109_v6_t1
 BV bnd x110_v6_t1
 BV bnd x111_v6_t1
 BV bnd x112_v6_t1
 BV bnd x113_v6_t1
 BV bnd x114_v0_t2
 BV bnd x115_v0_t2
 BV bnd x116_v0_t2
 BV bnd x117_v0_t2
 BV bnd x118_v0_t2
 BV bnd x119_v0_t2
 BV bnd x120_v0_t2
 BV bnd x121_v0_t2
 BV bnd x122_v1_t2
 BV bnd x123_v1_t2
 BV bnd x124_v1_t2
 BV bnd x125_v1_t2
 BV bnd x126_v1_t2
 BV bnd x127_v1_t2
 BV bnd x128_v1_t2
 BV bnd x129_v1_t2
 BV bnd x130_v1_t2
 BV bnd x131_v1_t2
 BV bnd x132_v2_t2
 BV bnd x133_v2_t2
 BV bnd x134_v2_t2
 BV bnd x135_v2_t2
 BV bnd x136_v2_t2
 BV bnd x137_v3_t2
 BV bnd x138_v3_t2
 BV bnd x139_v3_t2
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
 BV bnd x157_v5_t2
 BV bnd x158_v5_t2
 BV bnd x159_v5_t2
 BV bnd x160_v6_t2
 BV bnd x161_v6_t2
 BV bnd x162_v6_t2
 BV bnd x163_v6_t2
 BV bnd x164_v6_t2
 BV bnd x165_v6_t2
 BV bnd x166_v0_t0
 BV bnd x167_v0_t0
 BV bnd x168_v0_t0
 BV bnd x169_v0_t0
 BV bnd x170_v0_t0
 BV bnd x171_v1_t0
 BV bnd x172_v1_t0
 BV bnd x173_v1_t0
 BV bnd x174_v1_t0
 BV bnd x175_v1_t0
 BV bnd x176_v2_t0
 BV bnd x177_v2_t0
 BV bnd x178_v2_t0
 BV bnd x179_v2_t0
 BV bnd x180_v2_t0
 BV bnd x181_v3_t0
 BV bnd x182_v3_t0
 BV bnd x183_v3_t0
 BV bnd x184_v3_t0
 BV bnd x185_v3_t0
 BV bnd x186_v4_t0
 BV bnd x187_v4_t0
 BV bnd x188_v4_t0
 BV bnd x189_v4_t0
 BV bnd x190_v4_t0
 BV bnd x191_v5_t0
 BV bnd x192_v5_t0
 BV bnd x193_v5_t0
 BV bnd x194_v5_t0
 BV bnd x195_v5_t0
 BV bnd x196_v6_t0
 BV bnd x197_v6_t0
 BV bnd x198_v6_t0
 BV bnd x199_v6_t0
 BV bnd x200_v6_t0
 BV bnd x201_v0_t1
 BV bnd x202_v0_t1
 BV bnd x203_v0_t1
 BV bnd x204_v0_t1
 BV bnd x205_v0_t1
 BV bnd x206_v1_t1
 BV bnd x207_v1_t1
 BV bnd x208_v1_t1
 BV bnd x209_v1_t1
 BV bnd x210_v1_t1
 BV bnd x211_v2_t1
 BV bnd x212_v2_t1
 BV bnd x213_v2_t1
 BV bnd x214_v2_t1
 BV bnd x215_v2_t1
 BV bnd x216_v3_t1
 BV bnd x217_v3_t1
 BV bnd x218_v3_t1
 BV bnd x219_v3_t1
 BV bnd x220_v3_t1
 BV bnd x221_v4_t1
 BV bnd x222_v4_t1
 BV bnd x223_v4_t1
 BV bnd x224_v4_t1
 BV bnd x225_v4_t1
 BV bnd x226_v5_t1
 BV bnd x227_v5_t1
 BV bnd x228_v5_t1
 BV bnd x229_v5_t1
 BV bnd x230_v5_t1
 BV bnd x231_v6_t1
 BV bnd x232_v6_t1
 BV bnd x233_v6_t1
 BV bnd x234_v6_t1
 BV bnd x235_v6_t1
 BV bnd x236_v0_t2
 BV bnd x237_v0_t2
 BV bnd x238_v0_t2
 BV bnd x239_v0_t2
 BV bnd x240_v0_t2
 BV bnd x241_v1_t2
 BV bnd x242_v1_t2
 BV bnd x243_v1_t2
 BV bnd x244_v1_t2
 BV bnd x245_v1_t2
 BV bnd x246_v2_t2
 BV bnd x247_v2_t2
 BV bnd x248_v2_t2
 BV bnd x249_v2_t2
 BV bnd x250_v2_t2
 BV bnd x251_v3_t2
 BV bnd x252_v3_t2
 BV bnd x253_v3_t2
 BV bnd x254_v3_t2
 BV bnd x255_v3_t2
 BV bnd x256_v4_t2
 BV bnd x257_v4_t2
 BV bnd x258_v4_t2
 BV bnd x259_v4_t2
 BV bnd x260_v4_t2
 BV bnd x261_v5_t2
 BV bnd x262_v5_t2
 BV bnd x263_v5_t2
 BV bnd x264_v5_t2
 BV bnd x265_v5_t2
 BV bnd x266_v6_t2
 BV bnd x267_v6_t2
 BV bnd x268_v6_t2
 BV bnd x269_v6_t2
 BV bnd x270_v6_t2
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
ENDATA
