NAME teams-34-weighted
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
 L one_v4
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.9409401635459296
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.9460552310788833
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.9309162111011076
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.9362295590652614
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.9387646981756628
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.9351327317344591
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.9396441742216468
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.9345705018163848
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v0_t0 obj 0.9332197422138175
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x9_v0_t0 obj 0.9431898223553149
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x10_v1_t0 obj 0.8227513118890748
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.7757013689054475
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.8741642273149353
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.8723496750316344
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.6053468096120512
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 0.8263334142418037
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 0.8276635737081637
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v1_t0 obj 0.8240827991724035
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x18_v1_t0 obj 0.6634824802676009
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x19_v2_t0 obj 1.2923383551707204
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 1.2923383551707204
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 1.2923383551707204
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 1.2923383551707204
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 1.2923383551707204
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v3_t0 obj 0.5841584178709333
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.5841584178709333
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.5841584178709333
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.5841584178709333
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.5841584178709333
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.5841584178709333
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 0.5841584178709333
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v3_t0 obj 0.5841584178709333
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v3_t0 obj 0.5841584178709333
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x33_v3_t0 obj 0.5841584178709333
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x34_v3_t0 obj 0.5841584178709333
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x35_v4_t0 obj 0.7655494804298255
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v4_t0 obj 0.7655494804298255
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v4_t0 obj 0.7655494804298255
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x38_v4_t0 obj 0.7655494804298255
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x39_v4_t0 obj 0.7655494804298255
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x40_v4_t0 obj 0.7655494804298255
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x41_v4_t0 obj 0.7655494804298255
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x42_v4_t0 obj 0.7655494804298255
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x43_v4_t0 obj 0.7655494804298255
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x44_v0_t1 obj 0.9970645279357125
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x45_v0_t1 obj 1.002566175505702
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x46_v0_t1 obj 0.9893024803855206
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x47_v0_t1 obj 0.9598165823335457
 x47_v0_t1 one_v0 1.0
 x47_v0_t1 teammax_t1 1.0
 x47_v0_t1 teammin_t1 -1.0
 x47_v0_t1 slots_t1 -1.0
 x47_v0_t1 window_x47 1.0
 x48_v0_t1 obj 0.980481688726595
 x48_v0_t1 one_v0 1.0
 x48_v0_t1 teammax_t1 1.0
 x48_v0_t1 teammin_t1 -1.0
 x48_v0_t1 slots_t1 -1.0
 x48_v0_t1 window_x48 1.0
 x49_v0_t1 obj 1.0065812483499141
 x49_v0_t1 one_v0 1.0
 x49_v0_t1 teammax_t1 1.0
 x49_v0_t1 teammin_t1 -1.0
 x49_v0_t1 slots_t1 -1.0
 x49_v0_t1 window_x49 1.0
 x50_v0_t1 obj 0.9911556946746733
 x50_v0_t1 one_v0 1.0
 x50_v0_t1 teammax_t1 1.0
 x50_v0_t1 teammin_t1 -1.0
 x50_v0_t1 slots_t1 -1.0
 x50_v0_t1 window_x50 1.0
 x51_v0_t1 obj 0.9835172974722237
 x51_v0_t1 one_v0 1.0
 x51_v0_t1 teammax_t1 1.0
 x51_v0_t1 teammin_t1 -1.0
 x51_v0_t1 slots_t1 -1.0
 x51_v0_t1 window_x51 1.0
 x52_v0_t1 obj 0.9884091935119197
 x52_v0_t1 one_v0 1.0
 x52_v0_t1 teammax_t1 1.0
 x52_v0_t1 teammin_t1 -1.0
 x52_v0_t1 slots_t1 -1.0
 x52_v0_t1 window_x52 1.0
 x53_v0_t1 obj 0.9965990035042062
 x53_v0_t1 one_v0 1.0
 x53_v0_t1 teammax_t1 1.0
 x53_v0_t1 teammin_t1 -1.0
 x53_v0_t1 slots_t1 -1.0
 x53_v0_t1 window_x53 1.0
 x54_v0_t1 obj 0.9871312058779665
 x54_v0_t1 one_v0 1.0
 x54_v0_t1 teammax_t1 1.0
 x54_v0_t1 teammin_t1 -1.0
 x54_v0_t1 slots_t1 -1.0
 x54_v0_t1 window_x54 1.0
 x55_v1_t1 obj 0.9786640530645918
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x56_v1_t1 obj 1.162109403717524
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x57_v1_t1 obj 0.9906918570322594
 x57_v1_t1 one_v1 1.0
 x57_v1_t1 teammax_t1 1.0
 x57_v1_t1 teammin_t1 -1.0
 x57_v1_t1 slots_t1 -1.0
 x57_v1_t1 window_x57 1.0
 x58_v1_t1 obj 0.9887006942626015
 x58_v1_t1 one_v1 1.0
 x58_v1_t1 teammax_t1 1.0
 x58_v1_t1 teammin_t1 -1.0
 x58_v1_t1 slots_t1 -1.0
 x58_v1_t1 window_x58 1.0
 x59_v1_t1 obj 0.6650906846783063
 x59_v1_t1 one_v1 1.0
 x59_v1_t1 teammax_t1 1.0
 x59_v1_t1 teammin_t1 -1.0
 x59_v1_t1 slots_t1 -1.0
 x59_v1_t1 window_x59 1.0
 x60_v1_t1 obj 0.9512689972547321
 x60_v1_t1 one_v1 1.0
 x60_v1_t1 teammax_t1 1.0
 x60_v1_t1 teammin_t1 -1.0
 x60_v1_t1 slots_t1 -1.0
 x60_v1_t1 window_x60 1.0
 x61_v1_t1 obj 0.9525179068108478
 x61_v1_t1 one_v1 1.0
 x61_v1_t1 teammax_t1 1.0
 x61_v1_t1 teammin_t1 -1.0
 x61_v1_t1 slots_t1 -1.0
 x61_v1_t1 window_x61 1.0
 x62_v1_t1 obj 1.1068943834825098
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x63_v1_t1 obj 0.8923794356690371
 x63_v1_t1 one_v1 1.0
 x63_v1_t1 teammax_t1 1.0
 x63_v1_t1 teammin_t1 -1.0
 x63_v1_t1 slots_t1 -1.0
 x63_v1_t1 window_x63 1.0
 x64_v2_t1 obj 1.4193613063922959
 x64_v2_t1 one_v2 1.0
 x64_v2_t1 teammax_t1 1.0
 x64_v2_t1 teammin_t1 -1.0
 x64_v2_t1 slots_t1 -1.0
 x64_v2_t1 window_x64 1.0
 x65_v2_t1 obj 1.6652093705946163
 x65_v2_t1 one_v2 1.0
 x65_v2_t1 teammax_t1 1.0
 x65_v2_t1 teammin_t1 -1.0
 x65_v2_t1 slots_t1 -1.0
 x65_v2_t1 window_x65 1.0
 x66_v2_t1 obj 1.4332610339066663
 x66_v2_t1 one_v2 1.0
 x66_v2_t1 teammax_t1 1.0
 x66_v2_t1 teammin_t1 -1.0
 x66_v2_t1 slots_t1 -1.0
 x66_v2_t1 window_x66 1.0
 x67_v2_t1 obj 1.4196728122009081
 x67_v2_t1 one_v2 1.0
 x67_v2_t1 teammax_t1 1.0
 x67_v2_t1 teammin_t1 -1.0
 x67_v2_t1 slots_t1 -1.0
 x67_v2_t1 window_x67 1.0
 x68_v2_t1 obj 1.4254913461434002
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x69_v3_t1 obj 0.5780908221676254
 x69_v3_t1 one_v3 1.0
 x69_v3_t1 teammax_t1 1.0
 x69_v3_t1 teammin_t1 -1.0
 x69_v3_t1 slots_t1 -1.0
 x69_v3_t1 window_x69 1.0
 x70_v3_t1 obj 0.5780908221676254
 x70_v3_t1 one_v3 1.0
 x70_v3_t1 teammax_t1 1.0
 x70_v3_t1 teammin_t1 -1.0
 x70_v3_t1 slots_t1 -1.0
 x70_v3_t1 window_x70 1.0
 x71_v3_t1 obj 0.5780908221676254
 x71_v3_t1 one_v3 1.0
 x71_v3_t1 teammax_t1 1.0
 x71_v3_t1 teammin_t1 -1.0
 x71_v3_t1 slots_t1 -1.0
 x71_v3_t1 window_x71 1.0
 x72_v3_t1 obj 0.5780908221676254
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x73_v3_t1 obj 0.5780908221676254
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x74_v3_t1 obj 0.5780908221676254
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x75_v3_t1 obj 0.5780908221676254
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x76_v3_t1 obj 0.5780908221676254
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x77_v3_t1 obj 0.5780908221676254
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x78_v3_t1 obj 0.5780908221676254
 x78_v3_t1 one_v3 1.0
 x78_v3_t1 teammax_t1 1.0
 x78_v3_t1 teammin_t1 -1.0
 x78_v3_t1 slots_t1 -1.0
 x78_v3_t1 window_x78 1.0
 x79_v3_t1 obj 0.5780908221676254
 x79_v3_t1 one_v3 1.0
 x79_v3_t1 teammax_t1 1.0
 x79_v3_t1 teammin_t1 -1.0
 x79_v3_t1 slots_t1 -1.0
 x79_v3_t1 window_x79 1.0
 x80_v3_t1 obj 0.5780908221676254
 x80_v3_t1 one_v3 1.0
 x80_v3_t1 teammax_t1 1.0
 x80_v3_t1 teammin_t1 -1.0
 x80_v3_t1 slots_t1 -1.0
 x80_v3_t1 window_x80 1.0
 x81_v4_t1 obj 1.002147755750306
 x81_v4_t1 one_v4 1.0
 x81_v4_t1 teammax_t1 1.0
 x81_v4_t1 teammin_t1 -1.0
 x81_v4_t1 slots_t1 -1.0
 x81_v4_t1 window_x81 1.0
 x82_v4_t1 obj 0.755212982140015
 x82_v4_t1 one_v4 1.0
 x82_v4_t1 teammax_t1 1.0
 x82_v4_t1 teammin_t1 -1.0
 x82_v4_t1 slots_t1 -1.0
 x82_v4_t1 window_x82 1.0
 x83_v4_t1 obj 0.9985297455129132
 x83_v4_t1 one_v4 1.0
 x83_v4_t1 teammax_t1 1.0
 x83_v4_t1 teammin_t1 -1.0
 x83_v4_t1 slots_t1 -1.0
 x83_v4_t1 window_x83 1.0
 x84_v4_t1 obj 1.0066619222366113
 x84_v4_t1 one_v4 1.0
 x84_v4_t1 teammax_t1 1.0
 x84_v4_t1 teammin_t1 -1.0
 x84_v4_t1 slots_t1 -1.0
 x84_v4_t1 window_x84 1.0
 x85_v4_t1 obj 0.9943346867301273
 x85_v4_t1 one_v4 1.0
 x85_v4_t1 teammax_t1 1.0
 x85_v4_t1 teammin_t1 -1.0
 x85_v4_t1 slots_t1 -1.0
 x85_v4_t1 window_x85 1.0
 x86_v4_t1 obj 1.014501885199547
 x86_v4_t1 one_v4 1.0
 x86_v4_t1 teammax_t1 1.0
 x86_v4_t1 teammin_t1 -1.0
 x86_v4_t1 slots_t1 -1.0
 x86_v4_t1 window_x86 1.0
 x87_v4_t1 obj 1.0119837230394764
 x87_v4_t1 one_v4 1.0
 x87_v4_t1 teammax_t1 1.0
 x87_v4_t1 teammin_t1 -1.0
 x87_v4_t1 slots_t1 -1.0
 x87_v4_t1 window_x87 1.0
 x88_v4_t1 obj 1.0784513855025675
 x88_v4_t1 one_v4 1.0
 x88_v4_t1 teammax_t1 1.0
 x88_v4_t1 teammin_t1 -1.0
 x88_v4_t1 slots_t1 -1.0
 x88_v4_t1 window_x88 1.0
 x89_v4_t1 obj 0.9981503650022201
 x89_v4_t1 one_v4 1.0
 x89_v4_t1 teammax_t1 1.0
 x89_v4_t1 teammin_t1 -1.0
 x89_v4_t1 slots_t1 -1.0
 x89_v4_t1 window_x89 1.0
 x90_v0_t2 obj 0.8990797325120072
 x90_v0_t2 one_v0 1.0
 x90_v0_t2 teammax_t2 1.0
 x90_v0_t2 teammin_t2 -1.0
 x90_v0_t2 slots_t2 -1.0
 x90_v0_t2 window_x90 1.0
 x91_v0_t2 obj 0.8933747724809218
 x91_v0_t2 one_v0 1.0
 x91_v0_t2 teammax_t2 1.0
 x91_v0_t2 teammin_t2 -1.0
 x91_v0_t2 slots_t2 -1.0
 x91_v0_t2 window_x91 1.0
 x92_v0_t2 obj 0.8939939310864515
 x92_v0_t2 one_v0 1.0
 x92_v0_t2 teammax_t2 1.0
 x92_v0_t2 teammin_t2 -1.0
 x92_v0_t2 slots_t2 -1.0
 x92_v0_t2 window_x92 1.0
 x93_v0_t2 obj 0.8742863998923647
 x93_v0_t2 one_v0 1.0
 x93_v0_t2 teammax_t2 1.0
 x93_v0_t2 teammin_t2 -1.0
 x93_v0_t2 slots_t2 -1.0
 x93_v0_t2 window_x93 1.0
 x94_v0_t2 obj 0.8761982874755492
 x94_v0_t2 one_v0 1.0
 x94_v0_t2 teammax_t2 1.0
 x94_v0_t2 teammin_t2 -1.0
 x94_v0_t2 slots_t2 -1.0
 x94_v0_t2 window_x94 1.0
 x95_v0_t2 obj 1.0094578809631236
 x95_v0_t2 one_v0 1.0
 x95_v0_t2 teammax_t2 1.0
 x95_v0_t2 teammin_t2 -1.0
 x95_v0_t2 slots_t2 -1.0
 x95_v0_t2 window_x95 1.0
 x96_v0_t2 obj 1.0063104156048288
 x96_v0_t2 one_v0 1.0
 x96_v0_t2 teammax_t2 1.0
 x96_v0_t2 teammin_t2 -1.0
 x96_v0_t2 slots_t2 -1.0
 x96_v0_t2 window_x96 1.0
 x97_v0_t2 obj 1.010327912860013
 x97_v0_t2 one_v0 1.0
 x97_v0_t2 teammax_t2 1.0
 x97_v0_t2 teammin_t2 -1.0
 x97_v0_t2 slots_t2 -1.0
 x97_v0_t2 window_x97 1.0
 x98_v0_t2 obj 1.0164767426339154
 x98_v0_t2 one_v0 1.0
 x98_v0_t2 teammax_t2 1.0
 x98_v0_t2 teammin_t2 -1.0
 x98_v0_t2 slots_t2 -1.0
 x98_v0_t2 window_x98 1.0
 x99_v0_t2 obj 1.0114266491554604
 x99_v0_t2 one_v0 1.0
 x99_v0_t2 teammax_t2 1.0
 x99_v0_t2 teammin_t2 -1.0
 x99_v0_t2 slots_t2 -1.0
 x99_v0_t2 window_x99 1.0
 x100_v0_t2 obj 0.8835891650169465
 x100_v0_t2 one_v0 1.0
 x100_v0_t2 teammax_t2 1.0
 x100_v0_t2 teammin_t2 -1.0
 x100_v0_t2 slots_t2 -1.0
 x100_v0_t2 window_x100 1.0
 x101_v0_t2 obj 0.8959755647555391
 x101_v0_t2 one_v0 1.0
 x101_v0_t2 teammax_t2 1.0
 x101_v0_t2 teammin_t2 -1.0
 x101_v0_t2 slots_t2 -1.0
 x101_v0_t2 window_x101 1.0
 x102_v1_t2 obj 1.281912317367952
 x102_v1_t2 one_v1 1.0
 x102_v1_t2 teammax_t2 1.0
 x102_v1_t2 teammin_t2 -1.0
 x102_v1_t2 slots_t2 -1.0
 x102_v1_t2 window_x102 1.0
 x103_v1_t2 obj 0.831732807233869
 x103_v1_t2 one_v1 1.0
 x103_v1_t2 teammax_t2 1.0
 x103_v1_t2 teammin_t2 -1.0
 x103_v1_t2 slots_t2 -1.0
 x103_v1_t2 window_x103 1.0
 x104_v1_t2 obj 0.8493004032792931
 x104_v1_t2 one_v1 1.0
 x104_v1_t2 teammax_t2 1.0
 x104_v1_t2 teammin_t2 -1.0
 x104_v1_t2 slots_t2 -1.0
 x104_v1_t2 window_x104 1.0
 x105_v1_t2 obj 0.8495359987216275
 x105_v1_t2 one_v1 1.0
 x105_v1_t2 teammax_t2 1.0
 x105_v1_t2 teammin_t2 -1.0
 x105_v1_t2 slots_t2 -1.0
 x105_v1_t2 window_x105 1.0
 x106_v1_t2 obj 1.0063303576084923
 x106_v1_t2 one_v1 1.0
 x106_v1_t2 teammax_t2 1.0
 x106_v1_t2 teammin_t2 -1.0
 x106_v1_t2 slots_t2 -1.0
 x106_v1_t2 window_x106 1.0
 x107_v1_t2 obj 1.2142300261013936
 x107_v1_t2 one_v1 1.0
 x107_v1_t2 teammax_t2 1.0
 x107_v1_t2 teammin_t2 -1.0
 x107_v1_t2 slots_t2 -1.0
 x107_v1_t2 window_x107 1.0
 x108_v1_t2 obj 0.786244680178531
 x108_v1_t2 one_v1 1.0
 x108_v1_t2 teammax_t2 1.0
 x108_v1_t2 teammin_t2 -1.0
 x108_v1_t2 slots_t2 -1.0
 x108_v1_t2 window_x108 1.0
 x109_v1_t2 obj 1.2247209574350215
 x109_v1_t2 one_v1 1.0
 x109_v1_t2 teammax_t2 1.0
 x109_v1_t2 teammin_t2 -1.0
 x109_v1_t2 slots_t2 -1.0
 x109_v1_t2 window_x109 1.0
 x110_v1_t2 obj 1.211321630206259
 x110_v1_t2 one_v1 1.0
 x110_v1_t2 teammax_t2 1.0
 x110_v1_t2 teammin_t2 -1.0
 x110_v1_t2 slots_t2 -1.0
 x110_v1_t2 window_x110 1.0
 x111_v1_t2 obj 1.2534203452394574
 x111_v1_t2 one_v1 1.0
 x111_v1_t2 teammax_t2 1.0
 x111_v1_t2 teammin_t2 -1.0
 x111_v1_t2 slots_t2 -1.0
 x111_v1_t2 window_x111 1.0
 x112_v1_t2 obj 0.8470663732818808
 x112_v1_t2 one_v1 1.0
 x112_v1_t2 teammax_t2 1.0
 x112_v1_t2 teammin_t2 -1.0
 x112_v1_t2 slots_t2 -1.0
 x112_v1_t2 window_x112 1.0
 x113_v1_t2 obj 0.8486723528268768
 x113_v1_t2 one_v1 1.0
 x113_v1_t2 teammax_t2 1.0
 x113_v1_t2 teammin_t2 -1.0
 x113_v1_t2 slots_t2 -1.0
 x113_v1_t2 window_x113 1.0
 x114_v1_t2 obj 0.8501384008541422
 x114_v1_t2 one_v1 1.0
 x114_v1_t2 teammax_t2 1.0
 x114_v1_t2 teammin_t2 -1.0
 x114_v1_t2 slots_t2 -1.0
 x114_v1_t2 window_x114 1.0
 x115_v1_t2 obj 0.8489869408793038
 x115_v1_t2 one_v1 1.0
 x115_v1_t2 teammax_t2 1.0
 x115_v1_t2 teammin_t2 -1.0
 x115_v1_t2 slots_t2 -1.0
 x115_v1_t2 window_x115 1.0
 x116_v2_t2 obj 0.9820285344742334
 x116_v2_t2 one_v2 1.0
 x116_v2_t2 teammax_t2 1.0
 x116_v2_t2 teammin_t2 -1.0
 x116_v2_t2 slots_t2 -1.0
 x116_v2_t2 window_x116 1.0
 x117_v2_t2 obj 1.1593406795463848
 x117_v2_t2 one_v2 1.0
 x117_v2_t2 teammax_t2 1.0
 x117_v2_t2 teammin_t2 -1.0
 x117_v2_t2 slots_t2 -1.0
 x117_v2_t2 window_x117 1.0
 x118_v2_t2 obj 1.0505368492088936
 x118_v2_t2 one_v2 1.0
 x118_v2_t2 teammax_t2 1.0
 x118_v2_t2 teammin_t2 -1.0
 x118_v2_t2 slots_t2 -1.0
 x118_v2_t2 window_x118 1.0
 x119_v2_t2 obj 1.0219764765584483
 x119_v2_t2 one_v2 1.0
 x119_v2_t2 teammax_t2 1.0
 x119_v2_t2 teammin_t2 -1.0
 x119_v2_t2 slots_t2 -1.0
 x119_v2_t2 window_x119 1.0
 x120_v2_t2 obj 0.9479739373915217
 x120_v2_t2 one_v2 1.0
 x120_v2_t2 teammax_t2 1.0
 x120_v2_t2 teammin_t2 -1.0
 x120_v2_t2 slots_t2 -1.0
 x120_v2_t2 window_x120 1.0
 x121_v2_t2 obj 0.9233751772808019
 x121_v2_t2 one_v2 1.0
 x121_v2_t2 teammax_t2 1.0
 x121_v2_t2 teammin_t2 -1.0
 x121_v2_t2 slots_t2 -1.0
 x121_v2_t2 window_x121 1.0
 x122_v3_t2 obj 0.8241892338999948
 x122_v3_t2 one_v3 1.0
 x122_v3_t2 teammax_t2 1.0
 x122_v3_t2 teammin_t2 -1.0
 x122_v3_t2 slots_t2 -1.0
 x122_v3_t2 window_x122 1.0
 x123_v3_t2 obj 0.6582029864957115
 x123_v3_t2 one_v3 1.0
 x123_v3_t2 teammax_t2 1.0
 x123_v3_t2 teammin_t2 -1.0
 x123_v3_t2 slots_t2 -1.0
 x123_v3_t2 window_x123 1.0
 x124_v3_t2 obj 0.8776984097176859
 x124_v3_t2 one_v3 1.0
 x124_v3_t2 teammax_t2 1.0
 x124_v3_t2 teammin_t2 -1.0
 x124_v3_t2 slots_t2 -1.0
 x124_v3_t2 window_x124 1.0
 x125_v3_t2 obj 0.8626042342634364
 x125_v3_t2 one_v3 1.0
 x125_v3_t2 teammax_t2 1.0
 x125_v3_t2 teammin_t2 -1.0
 x125_v3_t2 slots_t2 -1.0
 x125_v3_t2 window_x125 1.0
 x126_v3_t2 obj 0.8307896898311299
 x126_v3_t2 one_v3 1.0
 x126_v3_t2 teammax_t2 1.0
 x126_v3_t2 teammin_t2 -1.0
 x126_v3_t2 slots_t2 -1.0
 x126_v3_t2 window_x126 1.0
 x127_v3_t2 obj 0.6420705756921172
 x127_v3_t2 one_v3 1.0
 x127_v3_t2 teammax_t2 1.0
 x127_v3_t2 teammin_t2 -1.0
 x127_v3_t2 slots_t2 -1.0
 x127_v3_t2 window_x127 1.0
 x128_v3_t2 obj 0.7143878917763324
 x128_v3_t2 one_v3 1.0
 x128_v3_t2 teammax_t2 1.0
 x128_v3_t2 teammin_t2 -1.0
 x128_v3_t2 slots_t2 -1.0
 x128_v3_t2 window_x128 1.0
 x129_v3_t2 obj 0.8400421203122515
 x129_v3_t2 one_v3 1.0
 x129_v3_t2 teammax_t2 1.0
 x129_v3_t2 teammin_t2 -1.0
 x129_v3_t2 slots_t2 -1.0
 x129_v3_t2 window_x129 1.0
 x130_v4_t2 obj 0.9953422305227326
 x130_v4_t2 one_v4 1.0
 x130_v4_t2 teammax_t2 1.0
 x130_v4_t2 teammin_t2 -1.0
 x130_v4_t2 slots_t2 -1.0
 x130_v4_t2 window_x130 1.0
 x131_v4_t2 obj 0.9903526192844464
 x131_v4_t2 one_v4 1.0
 x131_v4_t2 teammax_t2 1.0
 x131_v4_t2 teammin_t2 -1.0
 x131_v4_t2 slots_t2 -1.0
 x131_v4_t2 window_x131 1.0
 x132_v4_t2 obj 0.9971184928249548
 x132_v4_t2 one_v4 1.0
 x132_v4_t2 teammax_t2 1.0
 x132_v4_t2 teammin_t2 -1.0
 x132_v4_t2 slots_t2 -1.0
 x132_v4_t2 window_x132 1.0
 x133_v4_t2 obj 0.997121378270847
 x133_v4_t2 one_v4 1.0
 x133_v4_t2 teammax_t2 1.0
 x133_v4_t2 teammin_t2 -1.0
 x133_v4_t2 slots_t2 -1.0
 x133_v4_t2 window_x133 1.0
 x134_v4_t2 obj 0.996559764628544
 x134_v4_t2 one_v4 1.0
 x134_v4_t2 teammax_t2 1.0
 x134_v4_t2 teammin_t2 -1.0
 x134_v4_t2 slots_t2 -1.0
 x134_v4_t2 window_x134 1.0
 x135_v4_t2 obj 0.9945395868419749
 x135_v4_t2 one_v4 1.0
 x135_v4_t2 teammax_t2 1.0
 x135_v4_t2 teammin_t2 -1.0
 x135_v4_t2 slots_t2 -1.0
 x135_v4_t2 window_x135 1.0
 x136_v4_t2 obj 1.0529947807155366
 x136_v4_t2 one_v4 1.0
 x136_v4_t2 teammax_t2 1.0
 x136_v4_t2 teammin_t2 -1.0
 x136_v4_t2 slots_t2 -1.0
 x136_v4_t2 window_x136 1.0
 x137_v4_t2 obj 0.9611249030358026
 x137_v4_t2 one_v4 1.0
 x137_v4_t2 teammax_t2 1.0
 x137_v4_t2 teammin_t2 -1.0
 x137_v4_t2 slots_t2 -1.0
 x137_v4_t2 window_x137 1.0
 x138_v4_t2 obj 0.9734933951384922
 x138_v4_t2 one_v4 1.0
 x138_v4_t2 teammax_t2 1.0
 x138_v4_t2 teammin_t2 -1.0
 x138_v4_t2 slots_t2 -1.0
 x138_v4_t2 window_x138 1.0
 x139_v4_t2 obj 0.9780066187017242
 x139_v4_t2 one_v4 1.0
 x139_v4_t2 teammax_t2 1.0
 x139_v4_t2 teammin_t2 -1.0
 x139_v4_t2 slots_t2 -1.0
 x139_v4_t2 window_x139 1.0
 x140_v0_t3 obj 1.0375701083709399
 x140_v0_t3 one_v0 1.0
 x140_v0_t3 teammax_t3 1.0
 x140_v0_t3 teammin_t3 -1.0
 x140_v0_t3 slots_t3 -1.0
 x140_v0_t3 window_x140 1.0
 x141_v0_t3 obj 1.0375701083709399
 x141_v0_t3 one_v0 1.0
 x141_v0_t3 teammax_t3 1.0
 x141_v0_t3 teammin_t3 -1.0
 x141_v0_t3 slots_t3 -1.0
 x141_v0_t3 window_x141 1.0
 x142_v0_t3 obj 1.0375701083709399
 x142_v0_t3 one_v0 1.0
 x142_v0_t3 teammax_t3 1.0
 x142_v0_t3 teammin_t3 -1.0
 x142_v0_t3 slots_t3 -1.0
 x142_v0_t3 window_x142 1.0
 x143_v0_t3 obj 1.0375701083709399
 x143_v0_t3 one_v0 1.0
 x143_v0_t3 teammax_t3 1.0
 x143_v0_t3 teammin_t3 -1.0
 x143_v0_t3 slots_t3 -1.0
 x143_v0_t3 window_x143 1.0
 x144_v0_t3 obj 1.0375701083709399
 x144_v0_t3 one_v0 1.0
 x144_v0_t3 teammax_t3 1.0
 x144_v0_t3 teammin_t3 -1.0
 x144_v0_t3 slots_t3 -1.0
 x144_v0_t3 window_x144 1.0
 x145_v0_t3 obj 1.0375701083709399
 x145_v0_t3 one_v0 1.0
 x145_v0_t3 teammax_t3 1.0
 x145_v0_t3 teammin_t3 -1.0
 x145_v0_t3 slots_t3 -1.0
 x145_v0_t3 window_x145 1.0
 x146_v0_t3 obj 1.0375701083709399
 x146_v0_t3 one_v0 1.0
 x146_v0_t3 teammax_t3 1.0
 x146_v0_t3 teammin_t3 -1.0
 x146_v0_t3 slots_t3 -1.0
 x146_v0_t3 window_x146 1.0
 x147_v0_t3 obj 1.0375701083709399
 x147_v0_t3 one_v0 1.0
 x147_v0_t3 teammax_t3 1.0
 x147_v0_t3 teammin_t3 -1.0
 x147_v0_t3 slots_t3 -1.0
 x147_v0_t3 window_x147 1.0
 x148_v0_t3 obj 1.0375701083709399
 x148_v0_t3 one_v0 1.0
 x148_v0_t3 teammax_t3 1.0
 x148_v0_t3 teammin_t3 -1.0
 x148_v0_t3 slots_t3 -1.0
 x148_v0_t3 window_x148 1.0
 x149_v0_t3 obj 1.0375701083709399
 x149_v0_t3 one_v0 1.0
 x149_v0_t3 teammax_t3 1.0
 x149_v0_t3 teammin_t3 -1.0
 x149_v0_t3 slots_t3 -1.0
 x149_v0_t3 window_x149 1.0
 x150_v1_t3 obj 1.037114194835034
 x150_v1_t3 one_v1 1.0
 x150_v1_t3 teammax_t3 1.0
 x150_v1_t3 teammin_t3 -1.0
 x150_v1_t3 slots_t3 -1.0
 x150_v1_t3 window_x150 1.0
 x151_v1_t3 obj 1.037114194835034
 x151_v1_t3 one_v1 1.0
 x151_v1_t3 teammax_t3 1.0
 x151_v1_t3 teammin_t3 -1.0
 x151_v1_t3 slots_t3 -1.0
 x151_v1_t3 window_x151 1.0
 x152_v1_t3 obj 1.037114194835034
 x152_v1_t3 one_v1 1.0
 x152_v1_t3 teammax_t3 1.0
 x152_v1_t3 teammin_t3 -1.0
 x152_v1_t3 slots_t3 -1.0
 x152_v1_t3 window_x152 1.0
 x153_v1_t3 obj 1.037114194835034
 x153_v1_t3 one_v1 1.0
 x153_v1_t3 teammax_t3 1.0
 x153_v1_t3 teammin_t3 -1.0
 x153_v1_t3 slots_t3 -1.0
 x153_v1_t3 window_x153 1.0
 x154_v1_t3 obj 0.554285484674216
 x154_v1_t3 one_v1 1.0
 x154_v1_t3 teammax_t3 1.0
 x154_v1_t3 teammin_t3 -1.0
 x154_v1_t3 slots_t3 -1.0
 x154_v1_t3 window_x154 1.0
 x155_v1_t3 obj 1.037114194835034
 x155_v1_t3 one_v1 1.0
 x155_v1_t3 teammax_t3 1.0
 x155_v1_t3 teammin_t3 -1.0
 x155_v1_t3 slots_t3 -1.0
 x155_v1_t3 window_x155 1.0
 x156_v1_t3 obj 1.037114194835034
 x156_v1_t3 one_v1 1.0
 x156_v1_t3 teammax_t3 1.0
 x156_v1_t3 teammin_t3 -1.0
 x156_v1_t3 slots_t3 -1.0
 x156_v1_t3 window_x156 1.0
 x157_v1_t3 obj 1.037114194835034
 x157_v1_t3 one_v1 1.0
 x157_v1_t3 teammax_t3 1.0
 x157_v1_t3 teammin_t3 -1.0
 x157_v1_t3 slots_t3 -1.0
 x157_v1_t3 window_x157 1.0
 x158_v1_t3 obj 1.037114194835034
 x158_v1_t3 one_v1 1.0
 x158_v1_t3 teammax_t3 1.0
 x158_v1_t3 teammin_t3 -1.0
 x158_v1_t3 slots_t3 -1.0
 x158_v1_t3 window_x158 1.0
 x159_v2_t3 obj 0.8889374635107924
 x159_v2_t3 one_v2 1.0
 x159_v2_t3 teammax_t3 1.0
 x159_v2_t3 teammin_t3 -1.0
 x159_v2_t3 slots_t3 -1.0
 x159_v2_t3 window_x159 1.0
 x160_v2_t3 obj 0.9231029090311699
 x160_v2_t3 one_v2 1.0
 x160_v2_t3 teammax_t3 1.0
 x160_v2_t3 teammin_t3 -1.0
 x160_v2_t3 slots_t3 -1.0
 x160_v2_t3 window_x160 1.0
 x161_v2_t3 obj 0.9455240844495394
 x161_v2_t3 one_v2 1.0
 x161_v2_t3 teammax_t3 1.0
 x161_v2_t3 teammin_t3 -1.0
 x161_v2_t3 slots_t3 -1.0
 x161_v2_t3 window_x161 1.0
 x162_v2_t3 obj 0.9533837689244797
 x162_v2_t3 one_v2 1.0
 x162_v2_t3 teammax_t3 1.0
 x162_v2_t3 teammin_t3 -1.0
 x162_v2_t3 slots_t3 -1.0
 x162_v2_t3 window_x162 1.0
 x163_v2_t3 obj 0.944527842932172
 x163_v2_t3 one_v2 1.0
 x163_v2_t3 teammax_t3 1.0
 x163_v2_t3 teammin_t3 -1.0
 x163_v2_t3 slots_t3 -1.0
 x163_v2_t3 window_x163 1.0
 x164_v3_t3 obj 0.8108471894011692
 x164_v3_t3 one_v3 1.0
 x164_v3_t3 teammax_t3 1.0
 x164_v3_t3 teammin_t3 -1.0
 x164_v3_t3 slots_t3 -1.0
 x164_v3_t3 window_x164 1.0
 x165_v3_t3 obj 0.7979181789065357
 x165_v3_t3 one_v3 1.0
 x165_v3_t3 teammax_t3 1.0
 x165_v3_t3 teammin_t3 -1.0
 x165_v3_t3 slots_t3 -1.0
 x165_v3_t3 window_x165 1.0
 x166_v3_t3 obj 0.6831106688548315
 x166_v3_t3 one_v3 1.0
 x166_v3_t3 teammax_t3 1.0
 x166_v3_t3 teammin_t3 -1.0
 x166_v3_t3 slots_t3 -1.0
 x166_v3_t3 window_x166 1.0
 x167_v3_t3 obj 0.6887769203760322
 x167_v3_t3 one_v3 1.0
 x167_v3_t3 teammax_t3 1.0
 x167_v3_t3 teammin_t3 -1.0
 x167_v3_t3 slots_t3 -1.0
 x167_v3_t3 window_x167 1.0
 x168_v3_t3 obj 0.6936945183273099
 x168_v3_t3 one_v3 1.0
 x168_v3_t3 teammax_t3 1.0
 x168_v3_t3 teammin_t3 -1.0
 x168_v3_t3 slots_t3 -1.0
 x168_v3_t3 window_x168 1.0
 x169_v3_t3 obj 0.6995536146329864
 x169_v3_t3 one_v3 1.0
 x169_v3_t3 teammax_t3 1.0
 x169_v3_t3 teammin_t3 -1.0
 x169_v3_t3 slots_t3 -1.0
 x169_v3_t3 window_x169 1.0
 x170_v3_t3 obj 0.7075159413876801
 x170_v3_t3 one_v3 1.0
 x170_v3_t3 teammax_t3 1.0
 x170_v3_t3 teammin_t3 -1.0
 x170_v3_t3 slots_t3 -1.0
 x170_v3_t3 window_x170 1.0
 x171_v3_t3 obj 0.8826071133267945
 x171_v3_t3 one_v3 1.0
 x171_v3_t3 teammax_t3 1.0
 x171_v3_t3 teammin_t3 -1.0
 x171_v3_t3 slots_t3 -1.0
 x171_v3_t3 window_x171 1.0
 x172_v3_t3 obj 0.8768393857915926
 x172_v3_t3 one_v3 1.0
 x172_v3_t3 teammax_t3 1.0
 x172_v3_t3 teammin_t3 -1.0
 x172_v3_t3 slots_t3 -1.0
 x172_v3_t3 window_x172 1.0
 x173_v3_t3 obj 0.8537633067688335
 x173_v3_t3 one_v3 1.0
 x173_v3_t3 teammax_t3 1.0
 x173_v3_t3 teammin_t3 -1.0
 x173_v3_t3 slots_t3 -1.0
 x173_v3_t3 window_x173 1.0
 x174_v3_t3 obj 0.8347164011444663
 x174_v3_t3 one_v3 1.0
 x174_v3_t3 teammax_t3 1.0
 x174_v3_t3 teammin_t3 -1.0
 x174_v3_t3 slots_t3 -1.0
 x174_v3_t3 window_x174 1.0
 x175_v4_t3 obj 0.9307461936684283
 x175_v4_t3 one_v4 1.0
 x175_v4_t3 teammax_t3 1.0
 x175_v4_t3 teammin_t3 -1.0
 x175_v4_t3 slots_t3 -1.0
 x175_v4_t3 window_x175 1.0
 x176_v4_t3 obj 0.9174983498340736
 x176_v4_t3 one_v4 1.0
 x176_v4_t3 teammax_t3 1.0
 x176_v4_t3 teammin_t3 -1.0
 x176_v4_t3 slots_t3 -1.0
 x176_v4_t3 window_x176 1.0
 x177_v4_t3 obj 0.8922990449950183
 x177_v4_t3 one_v4 1.0
 x177_v4_t3 teammax_t3 1.0
 x177_v4_t3 teammin_t3 -1.0
 x177_v4_t3 slots_t3 -1.0
 x177_v4_t3 window_x177 1.0
 x178_v4_t3 obj 0.9221123164689002
 x178_v4_t3 one_v4 1.0
 x178_v4_t3 teammax_t3 1.0
 x178_v4_t3 teammin_t3 -1.0
 x178_v4_t3 slots_t3 -1.0
 x178_v4_t3 window_x178 1.0
 x179_v4_t3 obj 0.9322005771267722
 x179_v4_t3 one_v4 1.0
 x179_v4_t3 teammax_t3 1.0
 x179_v4_t3 teammin_t3 -1.0
 x179_v4_t3 slots_t3 -1.0
 x179_v4_t3 window_x179 1.0
 x180_v4_t3 obj 0.9056200336084226
 x180_v4_t3 one_v4 1.0
 x180_v4_t3 teammax_t3 1.0
 x180_v4_t3 teammin_t3 -1.0
 x180_v4_t3 slots_t3 -1.0
 x180_v4_t3 window_x180 1.0
 x181_v4_t3 obj 0.9225842291481228
 x181_v4_t3 one_v4 1.0
 x181_v4_t3 teammax_t3 1.0
 x181_v4_t3 teammin_t3 -1.0
 x181_v4_t3 slots_t3 -1.0
 x181_v4_t3 window_x181 1.0
 x182_v4_t3 obj 0.8014836963854948
 x182_v4_t3 one_v4 1.0
 x182_v4_t3 teammax_t3 1.0
 x182_v4_t3 teammin_t3 -1.0
 x182_v4_t3 slots_t3 -1.0
 x182_v4_t3 window_x182 1.0
 x183_v4_t3 obj 0.975124721287228
 x183_v4_t3 one_v4 1.0
 x183_v4_t3 teammax_t3 1.0
 x183_v4_t3 teammin_t3 -1.0
 x183_v4_t3 slots_t3 -1.0
 x183_v4_t3 window_x183 1.0
 x184_v0_t0 obj 0.8874797979394984
 x184_v0_t0 one_v0 1.0
 x184_v0_t0 teammax_t0 1.0
 x184_v0_t0 teammin_t0 -1.0
 x184_v0_t0 slots_t0 -1.0
 x184_v0_t0 window_x184 1.0
 x185_v0_t0 obj 0.8874797979394984
 x185_v0_t0 one_v0 1.0
 x185_v0_t0 teammax_t0 1.0
 x185_v0_t0 teammin_t0 -1.0
 x185_v0_t0 slots_t0 -1.0
 x185_v0_t0 window_x185 1.0
 x186_v0_t0 obj 0.8874797979394984
 x186_v0_t0 one_v0 1.0
 x186_v0_t0 teammax_t0 1.0
 x186_v0_t0 teammin_t0 -1.0
 x186_v0_t0 slots_t0 -1.0
 x186_v0_t0 window_x186 1.0
 x187_v0_t0 obj 0.8874797979394984
 x187_v0_t0 one_v0 1.0
 x187_v0_t0 teammax_t0 1.0
 x187_v0_t0 teammin_t0 -1.0
 x187_v0_t0 slots_t0 -1.0
 x187_v0_t0 window_x187 1.0
 x188_v0_t0 obj 0.8876963403122062
 x188_v0_t0 one_v0 1.0
 x188_v0_t0 teammax_t0 1.0
 x188_v0_t0 teammin_t0 -1.0
 x188_v0_t0 slots_t0 -1.0
 x188_v0_t0 window_x188 1.0
 x189_v1_t0 obj 0.7412154942094868
 x189_v1_t0 one_v1 1.0
 x189_v1_t0 teammax_t0 1.0
 x189_v1_t0 teammin_t0 -1.0
 x189_v1_t0 slots_t0 -1.0
 x189_v1_t0 window_x189 1.0
 x190_v1_t0 obj 0.7411805989207663
 x190_v1_t0 one_v1 1.0
 x190_v1_t0 teammax_t0 1.0
 x190_v1_t0 teammin_t0 -1.0
 x190_v1_t0 slots_t0 -1.0
 x190_v1_t0 window_x190 1.0
 x191_v1_t0 obj 0.7412317978042852
 x191_v1_t0 one_v1 1.0
 x191_v1_t0 teammax_t0 1.0
 x191_v1_t0 teammin_t0 -1.0
 x191_v1_t0 slots_t0 -1.0
 x191_v1_t0 window_x191 1.0
 x192_v1_t0 obj 0.7412338901881476
 x192_v1_t0 one_v1 1.0
 x192_v1_t0 teammax_t0 1.0
 x192_v1_t0 teammin_t0 -1.0
 x192_v1_t0 slots_t0 -1.0
 x192_v1_t0 window_x192 1.0
 x193_v1_t0 obj 0.741366170262357
 x193_v1_t0 one_v1 1.0
 x193_v1_t0 teammax_t0 1.0
 x193_v1_t0 teammin_t0 -1.0
 x193_v1_t0 slots_t0 -1.0
 x193_v1_t0 window_x193 1.0
 x194_v2_t0 obj 1.2923383551707204
 x194_v2_t0 one_v2 1.0
 x194_v2_t0 teammax_t0 1.0
 x194_v2_t0 teammin_t0 -1.0
 x194_v2_t0 slots_t0 -1.0
 x194_v2_t0 window_x194 1.0
 x195_v2_t0 obj 1.2923383551707204
 x195_v2_t0 one_v2 1.0
 x195_v2_t0 teammax_t0 1.0
 x195_v2_t0 teammin_t0 -1.0
 x195_v2_t0 slots_t0 -1.0
 x195_v2_t0 window_x195 1.0
 x196_v2_t0 obj 1.2923383551707204
 x196_v2_t0 one_v2 1.0
 x196_v2_t0 teammax_t0 1.0
 x196_v2_t0 teammin_t0 -1.0
 x196_v2_t0 slots_t0 -1.0
 x196_v2_t0 window_x196 1.0
 x197_v2_t0 obj 1.2923383551707204
 x197_v2_t0 one_v2 1.0
 x197_v2_t0 teammax_t0 1.0
 x197_v2_t0 teammin_t0 -1.0
 x197_v2_t0 slots_t0 -1.0
 x197_v2_t0 window_x197 1.0
 x198_v2_t0 obj 1.2923383551707204
 x198_v2_t0 one_v2 1.0
 x198_v2_t0 teammax_t0 1.0
 x198_v2_t0 teammin_t0 -1.0
 x198_v2_t0 slots_t0 -1.0
 x198_v2_t0 window_x198 1.0
 x199_v3_t0 obj 0.5841584178709333
 x199_v3_t0 one_v3 1.0
 x199_v3_t0 teammax_t0 1.0
 x199_v3_t0 teammin_t0 -1.0
 x199_v3_t0 slots_t0 -1.0
 x199_v3_t0 window_x199 1.0
 x200_v3_t0 obj 0.5841584178709333
 x200_v3_t0 one_v3 1.0
 x200_v3_t0 teammax_t0 1.0
 x200_v3_t0 teammin_t0 -1.0
 x200_v3_t0 slots_t0 -1.0
 x200_v3_t0 window_x200 1.0
 x201_v3_t0 obj 0.5841584178709333
 x201_v3_t0 one_v3 1.0
 x201_v3_t0 teammax_t0 1.0
 x201_v3_t0 teammin_t0 -1.0
 x201_v3_t0 slots_t0 -1.0
 x201_v3_t0 window_x201 1.0
 x202_v3_t0 obj 0.5841584178709333
 x202_v3_t0 one_v3 1.0
 x202_v3_t0 teammax_t0 1.0
 x202_v3_t0 teammin_t0 -1.0
 x202_v3_t0 slots_t0 -1.0
 x202_v3_t0 window_x202 1.0
 x203_v3_t0 obj 0.5841584178709333
 x203_v3_t0 one_v3 1.0
 x203_v3_t0 teammax_t0 1.0
 x203_v3_t0 teammin_t0 -1.0
 x203_v3_t0 slots_t0 -1.0
 x203_v3_t0 window_x203 1.0
 x204_v4_t0 obj 0.7655494804298255
 x204_v4_t0 one_v4 1.0
 x204_v4_t0 teammax_t0 1.0
 x204_v4_t0 teammin_t0 -1.0
 x204_v4_t0 slots_t0 -1.0
 x204_v4_t0 window_x204 1.0
 x205_v4_t0 obj 0.7655494804298255
 x205_v4_t0 one_v4 1.0
 x205_v4_t0 teammax_t0 1.0
 x205_v4_t0 teammin_t0 -1.0
 x205_v4_t0 slots_t0 -1.0
 x205_v4_t0 window_x205 1.0
 x206_v4_t0 obj 0.8723157554844123
 x206_v4_t0 one_v4 1.0
 x206_v4_t0 teammax_t0 1.0
 x206_v4_t0 teammin_t0 -1.0
 x206_v4_t0 slots_t0 -1.0
 x206_v4_t0 window_x206 1.0
 x207_v4_t0 obj 0.8722819858442303
 x207_v4_t0 one_v4 1.0
 x207_v4_t0 teammax_t0 1.0
 x207_v4_t0 teammin_t0 -1.0
 x207_v4_t0 slots_t0 -1.0
 x207_v4_t0 window_x207 1.0
 x208_v4_t0 obj 0.8723330594635451
 x208_v4_t0 one_v4 1.0
 x208_v4_t0 teammax_t0 1.0
 x208_v4_t0 teammin_t0 -1.0
 x208_v4_t0 slots_t0 -1.0
 x208_v4_t0 window_x208 1.0
 x209_v0_t1 obj 0.9275911645902513
 x209_v0_t1 one_v0 1.0
 x209_v0_t1 teammax_t1 1.0
 x209_v0_t1 teammin_t1 -1.0
 x209_v0_t1 slots_t1 -1.0
 x209_v0_t1 window_x209 1.0
 x210_v0_t1 obj 0.9275911645902513
 x210_v0_t1 one_v0 1.0
 x210_v0_t1 teammax_t1 1.0
 x210_v0_t1 teammin_t1 -1.0
 x210_v0_t1 slots_t1 -1.0
 x210_v0_t1 window_x210 1.0
 x211_v0_t1 obj 0.9275911645902513
 x211_v0_t1 one_v0 1.0
 x211_v0_t1 teammax_t1 1.0
 x211_v0_t1 teammin_t1 -1.0
 x211_v0_t1 slots_t1 -1.0
 x211_v0_t1 window_x211 1.0
 x212_v0_t1 obj 0.9275911645902513
 x212_v0_t1 one_v0 1.0
 x212_v0_t1 teammax_t1 1.0
 x212_v0_t1 teammin_t1 -1.0
 x212_v0_t1 slots_t1 -1.0
 x212_v0_t1 window_x212 1.0
 x213_v0_t1 obj 0.9275911645902513
 x213_v0_t1 one_v0 1.0
 x213_v0_t1 teammax_t1 1.0
 x213_v0_t1 teammin_t1 -1.0
 x213_v0_t1 slots_t1 -1.0
 x213_v0_t1 window_x213 1.0
 x214_v1_t1 obj 0.780022243313581
 x214_v1_t1 one_v1 1.0
 x214_v1_t1 teammax_t1 1.0
 x214_v1_t1 teammin_t1 -1.0
 x214_v1_t1 slots_t1 -1.0
 x214_v1_t1 window_x214 1.0
 x215_v1_t1 obj 0.7799873480248604
 x215_v1_t1 one_v1 1.0
 x215_v1_t1 teammax_t1 1.0
 x215_v1_t1 teammin_t1 -1.0
 x215_v1_t1 slots_t1 -1.0
 x215_v1_t1 window_x215 1.0
 x216_v1_t1 obj 0.7800385469083794
 x216_v1_t1 one_v1 1.0
 x216_v1_t1 teammax_t1 1.0
 x216_v1_t1 teammin_t1 -1.0
 x216_v1_t1 slots_t1 -1.0
 x216_v1_t1 window_x216 1.0
 x217_v1_t1 obj 0.7800406392922419
 x217_v1_t1 one_v1 1.0
 x217_v1_t1 teammax_t1 1.0
 x217_v1_t1 teammin_t1 -1.0
 x217_v1_t1 slots_t1 -1.0
 x217_v1_t1 window_x217 1.0
 x218_v1_t1 obj 0.7876883229373717
 x218_v1_t1 one_v1 1.0
 x218_v1_t1 teammax_t1 1.0
 x218_v1_t1 teammin_t1 -1.0
 x218_v1_t1 slots_t1 -1.0
 x218_v1_t1 window_x218 1.0
 x219_v2_t1 obj 1.382679302514882
 x219_v2_t1 one_v2 1.0
 x219_v2_t1 teammax_t1 1.0
 x219_v2_t1 teammin_t1 -1.0
 x219_v2_t1 slots_t1 -1.0
 x219_v2_t1 window_x219 1.0
 x220_v2_t1 obj 1.382679302514882
 x220_v2_t1 one_v2 1.0
 x220_v2_t1 teammax_t1 1.0
 x220_v2_t1 teammin_t1 -1.0
 x220_v2_t1 slots_t1 -1.0
 x220_v2_t1 window_x220 1.0
 x221_v2_t1 obj 1.382679302514882
 x221_v2_t1 one_v2 1.0
 x221_v2_t1 teammax_t1 1.0
 x221_v2_t1 teammin_t1 -1.0
 x221_v2_t1 slots_t1 -1.0
 x221_v2_t1 window_x221 1.0
 x222_v2_t1 obj 1.382679302514882
 x222_v2_t1 one_v2 1.0
 x222_v2_t1 teammax_t1 1.0
 x222_v2_t1 teammin_t1 -1.0
 x222_v2_t1 slots_t1 -1.0
 x222_v2_t1 window_x222 1.0
 x223_v2_t1 obj 1.382679302514882
 x223_v2_t1 one_v2 1.0
 x223_v2_t1 teammax_t1 1.0
 x223_v2_t1 teammin_t1 -1.0
 x223_v2_t1 slots_t1 -1.0
 x223_v2_t1 window_x223 1.0
 x224_v3_t1 obj 0.5780908221676254
 x224_v3_t1 one_v3 1.0
 x224_v3_t1 teammax_t1 1.0
 x224_v3_t1 teammin_t1 -1.0
 x224_v3_t1 slots_t1 -1.0
 x224_v3_t1 window_x224 1.0
 x225_v3_t1 obj 0.5780908221676254
 x225_v3_t1 one_v3 1.0
 x225_v3_t1 teammax_t1 1.0
 x225_v3_t1 teammin_t1 -1.0
 x225_v3_t1 slots_t1 -1.0
 x225_v3_t1 window_x225 1.0
 x226_v3_t1 obj 0.5780908221676254
 x226_v3_t1 one_v3 1.0
 x226_v3_t1 teammax_t1 1.0
 x226_v3_t1 teammin_t1 -1.0
 x226_v3_t1 slots_t1 -1.0
 x226_v3_t1 window_x226 1.0
 x227_v3_t1 obj 0.5780908221676254
 x227_v3_t1 one_v3 1.0
 x227_v3_t1 teammax_t1 1.0
 x227_v3_t1 teammin_t1 -1.0
 x227_v3_t1 slots_t1 -1.0
 x227_v3_t1 window_x227 1.0
 x228_v3_t1 obj 0.5780908221676254
 x228_v3_t1 one_v3 1.0
 x228_v3_t1 teammax_t1 1.0
 x228_v3_t1 teammin_t1 -1.0
 x228_v3_t1 slots_t1 -1.0
 x228_v3_t1 window_x228 1.0
 x229_v4_t1 obj 1.174203448877913
 x229_v4_t1 one_v4 1.0
 x229_v4_t1 teammax_t1 1.0
 x229_v4_t1 teammin_t1 -1.0
 x229_v4_t1 slots_t1 -1.0
 x229_v4_t1 window_x229 1.0
 x230_v4_t1 obj 0.9110906350330529
 x230_v4_t1 one_v4 1.0
 x230_v4_t1 teammax_t1 1.0
 x230_v4_t1 teammin_t1 -1.0
 x230_v4_t1 slots_t1 -1.0
 x230_v4_t1 window_x230 1.0
 x231_v4_t1 obj 0.9110568653928709
 x231_v4_t1 one_v4 1.0
 x231_v4_t1 teammax_t1 1.0
 x231_v4_t1 teammin_t1 -1.0
 x231_v4_t1 slots_t1 -1.0
 x231_v4_t1 window_x231 1.0
 x232_v4_t1 obj 0.9111079390121857
 x232_v4_t1 one_v4 1.0
 x232_v4_t1 teammax_t1 1.0
 x232_v4_t1 teammin_t1 -1.0
 x232_v4_t1 slots_t1 -1.0
 x232_v4_t1 window_x232 1.0
 x233_v4_t1 obj 0.911110004073989
 x233_v4_t1 one_v4 1.0
 x233_v4_t1 teammax_t1 1.0
 x233_v4_t1 teammin_t1 -1.0
 x233_v4_t1 slots_t1 -1.0
 x233_v4_t1 window_x233 1.0
 x234_v0_t2 obj 0.8563408559888559
 x234_v0_t2 one_v0 1.0
 x234_v0_t2 teammax_t2 1.0
 x234_v0_t2 teammin_t2 -1.0
 x234_v0_t2 slots_t2 -1.0
 x234_v0_t2 window_x234 1.0
 x235_v0_t2 obj 0.8563408559888559
 x235_v0_t2 one_v0 1.0
 x235_v0_t2 teammax_t2 1.0
 x235_v0_t2 teammin_t2 -1.0
 x235_v0_t2 slots_t2 -1.0
 x235_v0_t2 window_x235 1.0
 x236_v0_t2 obj 0.8563408559888559
 x236_v0_t2 one_v0 1.0
 x236_v0_t2 teammax_t2 1.0
 x236_v0_t2 teammin_t2 -1.0
 x236_v0_t2 slots_t2 -1.0
 x236_v0_t2 window_x236 1.0
 x237_v0_t2 obj 0.8563408559888559
 x237_v0_t2 one_v0 1.0
 x237_v0_t2 teammax_t2 1.0
 x237_v0_t2 teammin_t2 -1.0
 x237_v0_t2 slots_t2 -1.0
 x237_v0_t2 window_x237 1.0
 x238_v0_t2 obj 0.8563408559888559
 x238_v0_t2 one_v0 1.0
 x238_v0_t2 teammax_t2 1.0
 x238_v0_t2 teammin_t2 -1.0
 x238_v0_t2 slots_t2 -1.0
 x238_v0_t2 window_x238 1.0
 x239_v1_t2 obj 0.8429328626147099
 x239_v1_t2 one_v1 1.0
 x239_v1_t2 teammax_t2 1.0
 x239_v1_t2 teammin_t2 -1.0
 x239_v1_t2 slots_t2 -1.0
 x239_v1_t2 window_x239 1.0
 x240_v1_t2 obj 0.8429328626147099
 x240_v1_t2 one_v1 1.0
 x240_v1_t2 teammax_t2 1.0
 x240_v1_t2 teammin_t2 -1.0
 x240_v1_t2 slots_t2 -1.0
 x240_v1_t2 window_x240 1.0
 x241_v1_t2 obj 0.8429328626147099
 x241_v1_t2 one_v1 1.0
 x241_v1_t2 teammax_t2 1.0
 x241_v1_t2 teammin_t2 -1.0
 x241_v1_t2 slots_t2 -1.0
 x241_v1_t2 window_x241 1.0
 x242_v1_t2 obj 0.8429328626147099
 x242_v1_t2 one_v1 1.0
 x242_v1_t2 teammax_t2 1.0
 x242_v1_t2 teammin_t2 -1.0
 x242_v1_t2 slots_t2 -1.0
 x242_v1_t2 window_x242 1.0
 x243_v1_t2 obj 0.8429328626147099
 x243_v1_t2 one_v1 1.0
 x243_v1_t2 teammax_t2 1.0
 x243_v1_t2 teammin_t2 -1.0
 x243_v1_t2 slots_t2 -1.0
 x243_v1_t2 window_x243 1.0
 x244_v2_t2 obj 0.9822088967221961
 x244_v2_t2 one_v2 1.0
 x244_v2_t2 teammax_t2 1.0
 x244_v2_t2 teammin_t2 -1.0
 x244_v2_t2 slots_t2 -1.0
 x244_v2_t2 window_x244 1.0
 x245_v2_t2 obj 1.011211393220846
 x245_v2_t2 one_v2 1.0
 x245_v2_t2 teammax_t2 1.0
 x245_v2_t2 teammin_t2 -1.0
 x245_v2_t2 slots_t2 -1.0
 x245_v2_t2 window_x245 1.0
 x246_v2_t2 obj 1.0108118365179783
 x246_v2_t2 one_v2 1.0
 x246_v2_t2 teammax_t2 1.0
 x246_v2_t2 teammin_t2 -1.0
 x246_v2_t2 slots_t2 -1.0
 x246_v2_t2 window_x246 1.0
 x247_v2_t2 obj 1.0135192554714458
 x247_v2_t2 one_v2 1.0
 x247_v2_t2 teammax_t2 1.0
 x247_v2_t2 teammin_t2 -1.0
 x247_v2_t2 slots_t2 -1.0
 x247_v2_t2 window_x247 1.0
 x248_v2_t2 obj 1.2341864040507318
 x248_v2_t2 one_v2 1.0
 x248_v2_t2 teammax_t2 1.0
 x248_v2_t2 teammin_t2 -1.0
 x248_v2_t2 slots_t2 -1.0
 x248_v2_t2 window_x248 1.0
 x249_v3_t2 obj 0.6277564656343672
 x249_v3_t2 one_v3 1.0
 x249_v3_t2 teammax_t2 1.0
 x249_v3_t2 teammin_t2 -1.0
 x249_v3_t2 slots_t2 -1.0
 x249_v3_t2 window_x249 1.0
 x250_v3_t2 obj 0.6277564656343672
 x250_v3_t2 one_v3 1.0
 x250_v3_t2 teammax_t2 1.0
 x250_v3_t2 teammin_t2 -1.0
 x250_v3_t2 slots_t2 -1.0
 x250_v3_t2 window_x250 1.0
 x251_v3_t2 obj 0.6277564656343672
 x251_v3_t2 one_v3 1.0
 x251_v3_t2 teammax_t2 1.0
 x251_v3_t2 teammin_t2 -1.0
 x251_v3_t2 slots_t2 -1.0
 x251_v3_t2 window_x251 1.0
 x252_v3_t2 obj 0.6277564656343672
 x252_v3_t2 one_v3 1.0
 x252_v3_t2 teammax_t2 1.0
 x252_v3_t2 teammin_t2 -1.0
 x252_v3_t2 slots_t2 -1.0
 x252_v3_t2 window_x252 1.0
 x253_v3_t2 obj 0.6277564656343672
 x253_v3_t2 one_v3 1.0
 x253_v3_t2 teammax_t2 1.0
 x253_v3_t2 teammin_t2 -1.0
 x253_v3_t2 slots_t2 -1.0
 x253_v3_t2 window_x253 1.0
 x254_v4_t2 obj 0.9177653955861009
 x254_v4_t2 one_v4 1.0
 x254_v4_t2 teammax_t2 1.0
 x254_v4_t2 teammin_t2 -1.0
 x254_v4_t2 slots_t2 -1.0
 x254_v4_t2 window_x254 1.0
 x255_v4_t2 obj 0.9467340138753279
 x255_v4_t2 one_v4 1.0
 x255_v4_t2 teammax_t2 1.0
 x255_v4_t2 teammin_t2 -1.0
 x255_v4_t2 slots_t2 -1.0
 x255_v4_t2 window_x255 1.0
 x256_v4_t2 obj 0.946479300175133
 x256_v4_t2 one_v4 1.0
 x256_v4_t2 teammax_t2 1.0
 x256_v4_t2 teammin_t2 -1.0
 x256_v4_t2 slots_t2 -1.0
 x256_v4_t2 window_x256 1.0
 x257_v4_t2 obj 0.9490064839718095
 x257_v4_t2 one_v4 1.0
 x257_v4_t2 teammax_t2 1.0
 x257_v4_t2 teammin_t2 -1.0
 x257_v4_t2 slots_t2 -1.0
 x257_v4_t2 window_x257 1.0
 x258_v4_t2 obj 0.9713747052177448
 x258_v4_t2 one_v4 1.0
 x258_v4_t2 teammax_t2 1.0
 x258_v4_t2 teammin_t2 -1.0
 x258_v4_t2 slots_t2 -1.0
 x258_v4_t2 window_x258 1.0
 x259_v0_t3 obj 1.0375701083709399
 x259_v0_t3 one_v0 1.0
 x259_v0_t3 teammax_t3 1.0
 x259_v0_t3 teammin_t3 -1.0
 x259_v0_t3 slots_t3 -1.0
 x259_v0_t3 window_x259 1.0
 x260_v0_t3 obj 1.0375701083709399
 x260_v0_t3 one_v0 1.0
 x260_v0_t3 teammax_t3 1.0
 x260_v0_t3 teammin_t3 -1.0
 x260_v0_t3 slots_t3 -1.0
 x260_v0_t3 window_x260 1.0
 x261_v0_t3 obj 1.0375701083709399
 x261_v0_t3 one_v0 1.0
 x261_v0_t3 teammax_t3 1.0
 x261_v0_t3 teammin_t3 -1.0
 x261_v0_t3 slots_t3 -1.0
 x261_v0_t3 window_x261 1.0
 x262_v0_t3 obj 1.0375701083709399
 x262_v0_t3 one_v0 1.0
 x262_v0_t3 teammax_t3 1.0
 x262_v0_t3 teammin_t3 -1.0
 x262_v0_t3 slots_t3 -1.0
 x262_v0_t3 window_x262 1.0
 x263_v0_t3 obj 1.0375701083709399
 x263_v0_t3 one_v0 1.0
 x263_v0_t3 teammax_t3 1.0
 x263_v0_t3 teammin_t3 -1.0
 x263_v0_t3 slots_t3 -1.0
 x263_v0_t3 window_x263 1.0
 x264_v1_t3 obj 1.037114194835034
 x264_v1_t3 one_v1 1.0
 x264_v1_t3 teammax_t3 1.0
 x264_v1_t3 teammin_t3 -1.0
 x264_v1_t3 slots_t3 -1.0
 x264_v1_t3 window_x264 1.0
 x265_v1_t3 obj 1.037114194835034
 x265_v1_t3 one_v1 1.0
 x265_v1_t3 teammax_t3 1.0
 x265_v1_t3 teammin_t3 -1.0
 x265_v1_t3 slots_t3 -1.0
 x265_v1_t3 window_x265 1.0
 x266_v1_t3 obj 1.037114194835034
 x266_v1_t3 one_v1 1.0
 x266_v1_t3 teammax_t3 1.0
 x266_v1_t3 teammin_t3 -1.0
 x266_v1_t3 slots_t3 -1.0
 x266_v1_t3 window_x266 1.0
 x267_v1_t3 obj 1.037114194835034
 x267_v1_t3 one_v1 1.0
 x267_v1_t3 teammax_t3 1.0
 x267_v1_t3 teammin_t3 -1.0
 x267_v1_t3 slots_t3 -1.0
 x267_v1_t3 window_x267 1.0
 x268_v1_t3 obj 1.037114194835034
 x268_v1_t3 one_v1 1.0
 x268_v1_t3 teammax_t3 1.0
 x268_v1_t3 teammin_t3 -1.0
 x268_v1_t3 slots_t3 -1.0
 x268_v1_t3 window_x268 1.0
 x269_v2_t3 obj 1.1615874150491052
 x269_v2_t3 one_v2 1.0
 x269_v2_t3 teammax_t3 1.0
 x269_v2_t3 teammin_t3 -1.0
 x269_v2_t3 slots_t3 -1.0
 x269_v2_t3 window_x269 1.0
 x270_v2_t3 obj 1.1615874150491052
 x270_v2_t3 one_v2 1.0
 x270_v2_t3 teammax_t3 1.0
 x270_v2_t3 teammin_t3 -1.0
 x270_v2_t3 slots_t3 -1.0
 x270_v2_t3 window_x270 1.0
 x271_v2_t3 obj 1.204190500912923
 x271_v2_t3 one_v2 1.0
 x271_v2_t3 teammax_t3 1.0
 x271_v2_t3 teammin_t3 -1.0
 x271_v2_t3 slots_t3 -1.0
 x271_v2_t3 window_x271 1.0
 x272_v2_t3 obj 1.204190500912923
 x272_v2_t3 one_v2 1.0
 x272_v2_t3 teammax_t3 1.0
 x272_v2_t3 teammin_t3 -1.0
 x272_v2_t3 slots_t3 -1.0
 x272_v2_t3 window_x272 1.0
 x273_v2_t3 obj 1.309491457582762
 x273_v2_t3 one_v2 1.0
 x273_v2_t3 teammax_t3 1.0
 x273_v2_t3 teammin_t3 -1.0
 x273_v2_t3 slots_t3 -1.0
 x273_v2_t3 window_x273 1.0
 x274_v3_t3 obj 0.9330985922665246
 x274_v3_t3 one_v3 1.0
 x274_v3_t3 teammax_t3 1.0
 x274_v3_t3 teammin_t3 -1.0
 x274_v3_t3 slots_t3 -1.0
 x274_v3_t3 window_x274 1.0
 x275_v3_t3 obj 0.9330985922665246
 x275_v3_t3 one_v3 1.0
 x275_v3_t3 teammax_t3 1.0
 x275_v3_t3 teammin_t3 -1.0
 x275_v3_t3 slots_t3 -1.0
 x275_v3_t3 window_x275 1.0
 x276_v3_t3 obj 0.9642774839587298
 x276_v3_t3 one_v3 1.0
 x276_v3_t3 teammax_t3 1.0
 x276_v3_t3 teammin_t3 -1.0
 x276_v3_t3 slots_t3 -1.0
 x276_v3_t3 window_x276 1.0
 x277_v3_t3 obj 0.9578261478018069
 x277_v3_t3 one_v3 1.0
 x277_v3_t3 teammax_t3 1.0
 x277_v3_t3 teammin_t3 -1.0
 x277_v3_t3 slots_t3 -1.0
 x277_v3_t3 window_x277 1.0
 x278_v3_t3 obj 0.8809506379037912
 x278_v3_t3 one_v3 1.0
 x278_v3_t3 teammax_t3 1.0
 x278_v3_t3 teammin_t3 -1.0
 x278_v3_t3 slots_t3 -1.0
 x278_v3_t3 window_x278 1.0
 x279_v4_t3 obj 0.7289785886567318
 x279_v4_t3 one_v4 1.0
 x279_v4_t3 teammax_t3 1.0
 x279_v4_t3 teammin_t3 -1.0
 x279_v4_t3 slots_t3 -1.0
 x279_v4_t3 window_x279 1.0
 x280_v4_t3 obj 0.7289785886567318
 x280_v4_t3 one_v4 1.0
 x280_v4_t3 teammax_t3 1.0
 x280_v4_t3 teammin_t3 -1.0
 x280_v4_t3 slots_t3 -1.0
 x280_v4_t3 window_x280 1.0
 x281_v4_t3 obj 0.7796338653602334
 x281_v4_t3 one_v4 1.0
 x281_v4_t3 teammax_t3 1.0
 x281_v4_t3 teammin_t3 -1.0
 x281_v4_t3 slots_t3 -1.0
 x281_v4_t3 window_x281 1.0
 x282_v4_t3 obj 0.7796338653602334
 x282_v4_t3 one_v4 1.0
 x282_v4_t3 teammax_t3 1.0
 x282_v4_t3 teammin_t3 -1.0
 x282_v4_t3 slots_t3 -1.0
 x282_v4_t3 window_x282 1.0
 x283_v4_t3 obj 0.8511690933899257
 x283_v4_t3 one_v4 1.0
 x283_v4_t3 teammax_t3 1.0
 x283_v4_t3 teammin_t3 -1.0
 x283_v4_t3 slots_t3 -1.0
 x283_v4_t3 window_x283 1.0
 y0 obj -2.5
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -5.0
 y1 teammin_t1 2.0
 y1 tot_t1 -1.0
 y2 obj -2.5
 y2 teammax_t2 -5.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.5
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
 tot_t0_0 window_x201 -1.0
 tot_t0_0 window_x202 -1.0
 tot_t0_0 window_x203 -1.0
 tot_t0_0 window_x204 -1.0
 tot_t0_0 window_x205 -1.0
 tot_t0_0 window_x206 -1.0
 tot_t0_0 window_x207 -1.0
 tot_t0_0 window_x208 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x81 -1.0
 tot_t1_0 window_x82 -1.0
 tot_t1_0 window_x83 -1.0
 tot_t1_0 window_x84 -1.0
 tot_t1_0 window_x85 -1.0
 tot_t1_0 window_x86 -1.0
 tot_t1_0 window_x87 -1.0
 tot_t1_0 window_x88 -1.0
 tot_t1_0 window_x89 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t3_0 window_x160 -1.0
 tot_t3_0 window_x161 -1.0
 tot_t3_0 window_x162 -1.0
 tot_t3_0 window_x163 -1.0
 tot_t3_0 window_x164 -1.0
 tot_t3_0 window_x165 -1.0
 tot_t3_0 window_x166 -1.0
 tot_t3_0 window_x167 -1.0
 tot_t3_0 window_x168 -1.0
 tot_t3_0 window_x169 -1.0
 tot_t3_0 window_x170 -1.0
 tot_t3_0 window_x171 -1.0
 tot_t3_0 window_x172 -1.0
 tot_t3_0 window_x173 -1.0
 tot_t3_0 window_x174 -1.0
 tot_t3_0 window_x175 -1.0
 tot_t3_0 window_x176 -1.0
 tot_t3_0 window_x177 -1.0
 tot_t3_0 window_x178 -1.0
 tot_t3_0 window_x179 -1.0
 tot_t3_0 window_x180 -1.0
 tot_t3_0 window_x181 -1.0
 tot_t3_0 window_x182 -1.0
 tot_t3_0 window_x183 -1.0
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
 MARKER 'MARKER' 'INTEND'
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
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
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v1_t0
 BV bnd x15_v1_t0
 BV bnd x16_v1_t0
 BV bnd x17_v1_t0
 BV bnd x18_v1_t0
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
 BV bnd x34_v3_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v4_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v4_t0
 BV bnd x41_v4_t0
 BV bnd x42_v4_t0
 BV bnd x43_v4_t0
 BV bnd x44_v0_t1
 BV bnd x45_v0_t1
 BV bnd x46_v0_t1
 BV bnd x47_v0_t1
 BV bnd x48_v0_t1
 BV bnd x49_v0_t1
 BV bnd x50_v0_t1
 BV bnd x51_v0_t1
 BV bnd x52_v0_t1
 BV bnd x53_v0_t1
 BV bnd x54_v0_t1
 BV bnd x55_v1_t1
 BV bnd x56_v1_t1
 BV bnd x57_v1_t1
 BV bnd x58_v1_t1
 BV bnd x59_v1_t1
 BV bnd x60_v1_t1
 BV bnd x61_v1_t1
 BV bnd x62_v1_t1
 BV bnd x63_v1_t1
 BV bnd x64_v2_t1
 BV bnd x65_v2_t1
 BV bnd x66_v2_t1
 BV bnd x67_v2_t1
 BV bnd x68_v2_t1
 BV bnd x69_v3_t1
 BV bnd x70_v3_t1
 BV bnd x71_v3_t1
 BV bnd x72_v3_t1
 BV bnd x73_v3_t1
 BV bnd x74_v3_t1
 BV bnd x75_v3_t1
 BV bnd x76_v3_t1
 BV bnd x77_v3_t1
 BV bnd x78_v3_t1
 BV bnd x79_v3_t1
 BV bnd x80_v3_t1
 BV bnd x81_v4_t1
 BV bnd x82_v4_t1
 BV bnd x83_v4_t1
 BV bnd x84_v4_t1
 BV bnd x85_v4_t1
 BV bnd x86_v4_t1
 BV bnd x87_v4_t1
 BV bnd x88_v4_t1
 BV bnd x89_v4_t1
 BV bnd x90_v0_t2
 BV bnd x91_v0_t2
 BV bnd x92_v0_t2
 BV bnd x93_v0_t2
 BV bnd x94_v0_t2
 BV bnd x95_v0_t2
 BV bnd x96_v0_t2
 BV bnd x97_v0_t2
 BV bnd x98_v0_t2
 BV bnd x99_v0_t2
 BV bnd x100_v0_t2
 BV bnd x101_v0_t2
 BV bnd x102_v1_t2
 BV bnd x103_v1_t2
 BV bnd x104_v1_t2
 BV bnd x105_v1_t2
 BV bnd x106_v1_t2
 BV bnd x107_v1_t2
 BV bnd x108_v1_t2
 BV bnd x109_v1_t2
 BV bnd x110_v1_t2
 BV bnd x111_v1_t2
 BV bnd x112_v1_t2
 BV bnd x113_v1_t2
 BV bnd x114_v1_t2
 BV bnd x115_v1_t2
 BV bnd x116_v2_t2
 BV bnd x117_v2_t2
 BV bnd x118_v2_t2
 BV bnd x119_v2_t2
 BV bnd x120_v2_t2
 BV bnd x121_v2_t2
 BV bnd x122_v3_t2
 BV bnd x123_v3_t2
 BV bnd x124_v3_t2
 BV bnd x125_v3_t2
 BV bnd x126_v3_t2
 BV bnd x127_v3_t2
 BV bnd x128_v3_t2
 BV bnd x129_v3_t2
 BV bnd x130_v4_t2
 BV bnd x131_v4_t2
 BV bnd x132_v4_t2
 BV bnd x133_v4_t2
 BV bnd x134_v4_t2
 BV bnd x135_v4_t2
 BV bnd x136_v4_t2
 BV bnd x137_v4_t2
 BV bnd x138_v4_t2
 BV bnd x139_v4_t2
 BV bnd x140_v0_t3
 BV bnd x141_v0_t3
 BV bnd x142_v0_t3
 BV bnd x143_v0_t3
 BV bnd x144_v0_t3
 BV bnd x145_v0_t3
 BV bnd x146_v0_t3
 BV bnd x147_v0_t3
 BV bnd x148_v0_t3
 BV bnd x149_v0_t3
 BV bnd x150_v1_t3
 BV bnd x151_v1_t3
 BV bnd x152_v1_t3
 BV bnd x153_v1_t3
 BV bnd x154_v1_t3
 BV bnd x155_v1_t3
 BV bnd x156_v1_t3
 BV bnd x157_v1_t3
 BV bnd x158_v1_t3
 BV bnd x159_v2_t3
 BV bnd x160_v2_t3
 BV bnd x161_v2_t3
 BV bnd x162_v2_t3
 BV bnd x163_v2_t3
 BV bnd x164_v3_t3
 BV bnd x165_v3_t3
 BV bnd x166_v3_t3
 BV bnd x167_v3_t3
 BV bnd x168_v3_t3
 BV bnd x169_v3_t3
 BV bnd x170_v3_t3
 BV bnd x171_v3_t3
 BV bnd x172_v3_t3
 BV bnd x173_v3_t3
 BV bnd x174_v3_t3
 BV bnd x175_v4_t3
 BV bnd x176_v4_t3
 BV bnd x177_v4_t3
 BV bnd x178_v4_t3
 BV bnd x179_v4_t3
 BV bnd x180_v4_t3
 BV bnd x181_v4_t3
 BV bnd x182_v4_t3
 BV bnd x183_v4_t3
 BV bnd x184_v0_t0
 BV bnd x185_v0_t0
 BV bnd x186_v0_t0
 BV bnd x187_v0_t0
 BV bnd x188_v0_t0
 BV bnd x189_v1_t0
 BV bnd x190_v1_t0
 BV bnd x191_v1_t0
 BV bnd x192_v1_t0
 BV bnd x193_v1_t0
 BV bnd x194_v2_t0
 BV bnd x195_v2_t0
 BV bnd x196_v2_t0
 BV bnd x197_v2_t0
 BV bnd x198_v2_t0
 BV bnd x199_v3_t0
 BV bnd x200_v3_t0
 BV bnd x201_v3_t0
 BV bnd x202_v3_t0
 BV bnd x203_v3_t0
 BV bnd x204_v4_t0
 BV bnd x205_v4_t0
 BV bnd x206_v4_t0
 BV bnd x207_v4_t0
 BV bnd x208_v4_t0
 BV bnd x209_v0_t1
 BV bnd x210_v0_t1
 BV bnd x211_v0_t1
 BV bnd x212_v0_t1
 BV bnd x213_v0_t1
 BV bnd x214_v1_t1
 BV bnd x215_v1_t1
 BV bnd x216_v1_t1
 BV bnd x217_v1_t1
 BV bnd x218_v1_t1
 BV bnd x219_v2_t1
 BV bnd x220_v2_t1
 BV bnd x221_v2_t1
 BV bnd x222_v2_t1
 BV bnd x223_v2_t1
 BV bnd x224_v3_t1
 BV bnd x225_v3_t1
 BV bnd x226_v3_t1
 BV bnd x227_v3_t1
 BV bnd x228_v3_t1
 BV bnd x229_v4_t1
 BV bnd x230_v4_t1
 BV bnd x231_v4_t1
 BV bnd x232_v4_t1
 BV bnd x233_v4_t1
 BV bnd x234_v0_t2
 BV bnd x235_v0_t2
 BV bnd x236_v0_t2
 BV bnd x237_v0_t2
 BV bnd x238_v0_t2
 BV bnd x239_v1_t2
 BV bnd x240_v1_t2
 BV bnd x241_v1_t2
 BV bnd x242_v1_t2
 BV bnd x243_v1_t2
 BV bnd x244_v2_t2
 BV bnd x245_v2_t2
 BV bnd x246_v2_t2
 BV bnd x247_v2_t2
 BV bnd x248_v2_t2
 BV bnd x249_v3_t2
 BV bnd x250_v3_t2
 BV bnd x251_v3_t2
 BV bnd x252_v3_t2
 BV bnd x253_v3_t2
 BV bnd x254_v4_t2
 BV bnd x255_v4_t2
 BV bnd x256_v4_t2
 BV bnd x257_v4_t2
 BV bnd x258_v4_t2
 BV bnd x259_v0_t3
 BV bnd x260_v0_t3
 BV bnd x261_v0_t3
 BV bnd x262_v0_t3
 BV bnd x263_v0_t3
 BV bnd x264_v1_t3
 BV bnd x265_v1_t3
 BV bnd x266_v1_t3
 BV bnd x267_v1_t3
 BV bnd x268_v1_t3
 BV bnd x269_v2_t3
 BV bnd x270_v2_t3
 BV bnd x271_v2_t3
 BV bnd x272_v2_t3
 BV bnd x273_v2_t3
 BV bnd x274_v3_t3
 BV bnd x275_v3_t3
 BV bnd x276_v3_t3
 BV bnd x277_v3_t3
 BV bnd x278_v3_t3
 BV bnd x279_v4_t3
 BV bnd x280_v4_t3
 BV bnd x281_v4_t3
 BV bnd x282_v4_t3
 BV bnd x283_v4_t3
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
 UP bnd z_t1_4 1.0
 UP bnd z_t1_5 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 UP bnd z_t2_5 1.0
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 BV bnd tot_t3_0
ENDATA
