NAME teams-25-weighted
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x120
 L window_x121
 L window_x122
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.8647817718987411
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.8647817718987411
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.8647817718987411
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.8647817718987411
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.8647817718987411
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.8647817718987411
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.8647817718987411
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.8647817718987411
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v0_t0 obj 0.8647817718987411
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x9_v1_t0 obj 1.316332333906265
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 1.601276552500944
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 1.601276552500944
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 1.3897206726523113
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.7599782251293218
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 1.3232412761416659
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 1.601276552500944
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 1.601276552500944
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v2_t0 obj 0.7115598291970295
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.7115598291970295
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.7115598291970295
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.7115598291970295
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.7115598291970295
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 0.7115598291970295
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 0.7115598291970295
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v3_t0 obj 0.8310444440911646
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.8310444440911646
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.8310444440911646
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.8310444440911646
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.8310444440911646
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.8310444440911646
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 0.8310444440911646
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v3_t0 obj 0.8310444440911646
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v4_t0 obj 0.7136891185663448
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x33_v4_t0 obj 0.7136891185663448
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x34_v4_t0 obj 0.7136891185663448
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x35_v4_t0 obj 0.7136891185663448
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v4_t0 obj 0.7136891185663448
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v4_t0 obj 0.7136891185663448
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x38_v4_t0 obj 0.7136891185663448
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x39_v4_t0 obj 0.7136891185663448
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x40_v0_t1 obj 0.7670136455756055
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x41_v0_t1 obj 0.7670136455756055
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x42_v0_t1 obj 0.7670136455756055
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x43_v0_t1 obj 0.7670136455756055
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x44_v0_t1 obj 0.7670136455756055
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x45_v0_t1 obj 0.7670136455756055
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x46_v0_t1 obj 0.7670136455756055
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x47_v0_t1 obj 0.7670136455756055
 x47_v0_t1 one_v0 1.0
 x47_v0_t1 teammax_t1 1.0
 x47_v0_t1 teammin_t1 -1.0
 x47_v0_t1 slots_t1 -1.0
 x47_v0_t1 window_x47 1.0
 x48_v0_t1 obj 0.7670136455756055
 x48_v0_t1 one_v0 1.0
 x48_v0_t1 teammax_t1 1.0
 x48_v0_t1 teammin_t1 -1.0
 x48_v0_t1 slots_t1 -1.0
 x48_v0_t1 window_x48 1.0
 x49_v0_t1 obj 0.7670136455756055
 x49_v0_t1 one_v0 1.0
 x49_v0_t1 teammax_t1 1.0
 x49_v0_t1 teammin_t1 -1.0
 x49_v0_t1 slots_t1 -1.0
 x49_v0_t1 window_x49 1.0
 x50_v1_t1 obj 1.4109498105911507
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x51_v1_t1 obj 1.5725138126188538
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x52_v1_t1 obj 1.6753830637335851
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x53_v1_t1 obj 1.262048956570181
 x53_v1_t1 one_v1 1.0
 x53_v1_t1 teammax_t1 1.0
 x53_v1_t1 teammin_t1 -1.0
 x53_v1_t1 slots_t1 -1.0
 x53_v1_t1 window_x53 1.0
 x54_v1_t1 obj 1.4430978797150127
 x54_v1_t1 one_v1 1.0
 x54_v1_t1 teammax_t1 1.0
 x54_v1_t1 teammin_t1 -1.0
 x54_v1_t1 slots_t1 -1.0
 x54_v1_t1 window_x54 1.0
 x55_v1_t1 obj 1.3329065786734025
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x56_v1_t1 obj 1.6653706552820489
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x57_v1_t1 obj 1.5258324941440375
 x57_v1_t1 one_v1 1.0
 x57_v1_t1 teammax_t1 1.0
 x57_v1_t1 teammin_t1 -1.0
 x57_v1_t1 slots_t1 -1.0
 x57_v1_t1 window_x57 1.0
 x58_v2_t1 obj 0.6045772683273092
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x59_v2_t1 obj 0.6045772683273092
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x60_v2_t1 obj 0.6045772683273092
 x60_v2_t1 one_v2 1.0
 x60_v2_t1 teammax_t1 1.0
 x60_v2_t1 teammin_t1 -1.0
 x60_v2_t1 slots_t1 -1.0
 x60_v2_t1 window_x60 1.0
 x61_v2_t1 obj 0.6045772683273092
 x61_v2_t1 one_v2 1.0
 x61_v2_t1 teammax_t1 1.0
 x61_v2_t1 teammin_t1 -1.0
 x61_v2_t1 slots_t1 -1.0
 x61_v2_t1 window_x61 1.0
 x62_v2_t1 obj 0.6045772683273092
 x62_v2_t1 one_v2 1.0
 x62_v2_t1 teammax_t1 1.0
 x62_v2_t1 teammin_t1 -1.0
 x62_v2_t1 slots_t1 -1.0
 x62_v2_t1 window_x62 1.0
 x63_v2_t1 obj 0.6045772683273092
 x63_v2_t1 one_v2 1.0
 x63_v2_t1 teammax_t1 1.0
 x63_v2_t1 teammin_t1 -1.0
 x63_v2_t1 slots_t1 -1.0
 x63_v2_t1 window_x63 1.0
 x64_v2_t1 obj 0.6045772683273092
 x64_v2_t1 one_v2 1.0
 x64_v2_t1 teammax_t1 1.0
 x64_v2_t1 teammin_t1 -1.0
 x64_v2_t1 slots_t1 -1.0
 x64_v2_t1 window_x64 1.0
 x65_v3_t1 obj 0.7420972601071953
 x65_v3_t1 one_v3 1.0
 x65_v3_t1 teammax_t1 1.0
 x65_v3_t1 teammin_t1 -1.0
 x65_v3_t1 slots_t1 -1.0
 x65_v3_t1 window_x65 1.0
 x66_v3_t1 obj 0.7420972601071953
 x66_v3_t1 one_v3 1.0
 x66_v3_t1 teammax_t1 1.0
 x66_v3_t1 teammin_t1 -1.0
 x66_v3_t1 slots_t1 -1.0
 x66_v3_t1 window_x66 1.0
 x67_v3_t1 obj 0.7420972601071953
 x67_v3_t1 one_v3 1.0
 x67_v3_t1 teammax_t1 1.0
 x67_v3_t1 teammin_t1 -1.0
 x67_v3_t1 slots_t1 -1.0
 x67_v3_t1 window_x67 1.0
 x68_v3_t1 obj 0.7420972601071953
 x68_v3_t1 one_v3 1.0
 x68_v3_t1 teammax_t1 1.0
 x68_v3_t1 teammin_t1 -1.0
 x68_v3_t1 slots_t1 -1.0
 x68_v3_t1 window_x68 1.0
 x69_v3_t1 obj 0.7420972601071953
 x69_v3_t1 one_v3 1.0
 x69_v3_t1 teammax_t1 1.0
 x69_v3_t1 teammin_t1 -1.0
 x69_v3_t1 slots_t1 -1.0
 x69_v3_t1 window_x69 1.0
 x70_v3_t1 obj 0.7420972601071953
 x70_v3_t1 one_v3 1.0
 x70_v3_t1 teammax_t1 1.0
 x70_v3_t1 teammin_t1 -1.0
 x70_v3_t1 slots_t1 -1.0
 x70_v3_t1 window_x70 1.0
 x71_v3_t1 obj 0.7420972601071953
 x71_v3_t1 one_v3 1.0
 x71_v3_t1 teammax_t1 1.0
 x71_v3_t1 teammin_t1 -1.0
 x71_v3_t1 slots_t1 -1.0
 x71_v3_t1 window_x71 1.0
 x72_v3_t1 obj 0.7420972601071953
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x73_v4_t1 obj 0.6204851124369737
 x73_v4_t1 one_v4 1.0
 x73_v4_t1 teammax_t1 1.0
 x73_v4_t1 teammin_t1 -1.0
 x73_v4_t1 slots_t1 -1.0
 x73_v4_t1 window_x73 1.0
 x74_v4_t1 obj 0.6204851124369737
 x74_v4_t1 one_v4 1.0
 x74_v4_t1 teammax_t1 1.0
 x74_v4_t1 teammin_t1 -1.0
 x74_v4_t1 slots_t1 -1.0
 x74_v4_t1 window_x74 1.0
 x75_v4_t1 obj 0.6204851124369737
 x75_v4_t1 one_v4 1.0
 x75_v4_t1 teammax_t1 1.0
 x75_v4_t1 teammin_t1 -1.0
 x75_v4_t1 slots_t1 -1.0
 x75_v4_t1 window_x75 1.0
 x76_v4_t1 obj 0.6204851124369737
 x76_v4_t1 one_v4 1.0
 x76_v4_t1 teammax_t1 1.0
 x76_v4_t1 teammin_t1 -1.0
 x76_v4_t1 slots_t1 -1.0
 x76_v4_t1 window_x76 1.0
 x77_v4_t1 obj 0.6204851124369737
 x77_v4_t1 one_v4 1.0
 x77_v4_t1 teammax_t1 1.0
 x77_v4_t1 teammin_t1 -1.0
 x77_v4_t1 slots_t1 -1.0
 x77_v4_t1 window_x77 1.0
 x78_v4_t1 obj 0.6204851124369737
 x78_v4_t1 one_v4 1.0
 x78_v4_t1 teammax_t1 1.0
 x78_v4_t1 teammin_t1 -1.0
 x78_v4_t1 slots_t1 -1.0
 x78_v4_t1 window_x78 1.0
 x79_v4_t1 obj 0.6204851124369737
 x79_v4_t1 one_v4 1.0
 x79_v4_t1 teammax_t1 1.0
 x79_v4_t1 teammin_t1 -1.0
 x79_v4_t1 slots_t1 -1.0
 x79_v4_t1 window_x79 1.0
 x80_v4_t1 obj 0.6204851124369737
 x80_v4_t1 one_v4 1.0
 x80_v4_t1 teammax_t1 1.0
 x80_v4_t1 teammin_t1 -1.0
 x80_v4_t1 slots_t1 -1.0
 x80_v4_t1 window_x80 1.0
 x81_v0_t2 obj 1.0253525178945542
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x82_v0_t2 obj 1.0253525178945542
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x83_v0_t2 obj 1.0253525178945542
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x84_v0_t2 obj 1.0253525178945542
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x85_v0_t2 obj 1.0253525178945542
 x85_v0_t2 one_v0 1.0
 x85_v0_t2 teammax_t2 1.0
 x85_v0_t2 teammin_t2 -1.0
 x85_v0_t2 slots_t2 -1.0
 x85_v0_t2 window_x85 1.0
 x86_v0_t2 obj 1.0253525178945542
 x86_v0_t2 one_v0 1.0
 x86_v0_t2 teammax_t2 1.0
 x86_v0_t2 teammin_t2 -1.0
 x86_v0_t2 slots_t2 -1.0
 x86_v0_t2 window_x86 1.0
 x87_v0_t2 obj 1.0253525178945542
 x87_v0_t2 one_v0 1.0
 x87_v0_t2 teammax_t2 1.0
 x87_v0_t2 teammin_t2 -1.0
 x87_v0_t2 slots_t2 -1.0
 x87_v0_t2 window_x87 1.0
 x88_v0_t2 obj 1.0253525178945542
 x88_v0_t2 one_v0 1.0
 x88_v0_t2 teammax_t2 1.0
 x88_v0_t2 teammin_t2 -1.0
 x88_v0_t2 slots_t2 -1.0
 x88_v0_t2 window_x88 1.0
 x89_v0_t2 obj 1.0253525178945542
 x89_v0_t2 one_v0 1.0
 x89_v0_t2 teammax_t2 1.0
 x89_v0_t2 teammin_t2 -1.0
 x89_v0_t2 slots_t2 -1.0
 x89_v0_t2 window_x89 1.0
 x90_v0_t2 obj 1.0253525178945542
 x90_v0_t2 one_v0 1.0
 x90_v0_t2 teammax_t2 1.0
 x90_v0_t2 teammin_t2 -1.0
 x90_v0_t2 slots_t2 -1.0
 x90_v0_t2 window_x90 1.0
 x91_v1_t2 obj 1.237546064800136
 x91_v1_t2 one_v1 1.0
 x91_v1_t2 teammax_t2 1.0
 x91_v1_t2 teammin_t2 -1.0
 x91_v1_t2 slots_t2 -1.0
 x91_v1_t2 window_x91 1.0
 x92_v1_t2 obj 1.237546064800136
 x92_v1_t2 one_v1 1.0
 x92_v1_t2 teammax_t2 1.0
 x92_v1_t2 teammin_t2 -1.0
 x92_v1_t2 slots_t2 -1.0
 x92_v1_t2 window_x92 1.0
 x93_v1_t2 obj 1.237546064800136
 x93_v1_t2 one_v1 1.0
 x93_v1_t2 teammax_t2 1.0
 x93_v1_t2 teammin_t2 -1.0
 x93_v1_t2 slots_t2 -1.0
 x93_v1_t2 window_x93 1.0
 x94_v1_t2 obj 1.237546064800136
 x94_v1_t2 one_v1 1.0
 x94_v1_t2 teammax_t2 1.0
 x94_v1_t2 teammin_t2 -1.0
 x94_v1_t2 slots_t2 -1.0
 x94_v1_t2 window_x94 1.0
 x95_v1_t2 obj 1.237546064800136
 x95_v1_t2 one_v1 1.0
 x95_v1_t2 teammax_t2 1.0
 x95_v1_t2 teammin_t2 -1.0
 x95_v1_t2 slots_t2 -1.0
 x95_v1_t2 window_x95 1.0
 x96_v1_t2 obj 1.237546064800136
 x96_v1_t2 one_v1 1.0
 x96_v1_t2 teammax_t2 1.0
 x96_v1_t2 teammin_t2 -1.0
 x96_v1_t2 slots_t2 -1.0
 x96_v1_t2 window_x96 1.0
 x97_v1_t2 obj 1.237546064800136
 x97_v1_t2 one_v1 1.0
 x97_v1_t2 teammax_t2 1.0
 x97_v1_t2 teammin_t2 -1.0
 x97_v1_t2 slots_t2 -1.0
 x97_v1_t2 window_x97 1.0
 x98_v1_t2 obj 1.237546064800136
 x98_v1_t2 one_v1 1.0
 x98_v1_t2 teammax_t2 1.0
 x98_v1_t2 teammin_t2 -1.0
 x98_v1_t2 slots_t2 -1.0
 x98_v1_t2 window_x98 1.0
 x99_v2_t2 obj 0.8734096414560197
 x99_v2_t2 one_v2 1.0
 x99_v2_t2 teammax_t2 1.0
 x99_v2_t2 teammin_t2 -1.0
 x99_v2_t2 slots_t2 -1.0
 x99_v2_t2 window_x99 1.0
 x100_v2_t2 obj 0.8734096414560197
 x100_v2_t2 one_v2 1.0
 x100_v2_t2 teammax_t2 1.0
 x100_v2_t2 teammin_t2 -1.0
 x100_v2_t2 slots_t2 -1.0
 x100_v2_t2 window_x100 1.0
 x101_v2_t2 obj 0.8734096414560197
 x101_v2_t2 one_v2 1.0
 x101_v2_t2 teammax_t2 1.0
 x101_v2_t2 teammin_t2 -1.0
 x101_v2_t2 slots_t2 -1.0
 x101_v2_t2 window_x101 1.0
 x102_v2_t2 obj 0.8734096414560197
 x102_v2_t2 one_v2 1.0
 x102_v2_t2 teammax_t2 1.0
 x102_v2_t2 teammin_t2 -1.0
 x102_v2_t2 slots_t2 -1.0
 x102_v2_t2 window_x102 1.0
 x103_v2_t2 obj 0.8734096414560197
 x103_v2_t2 one_v2 1.0
 x103_v2_t2 teammax_t2 1.0
 x103_v2_t2 teammin_t2 -1.0
 x103_v2_t2 slots_t2 -1.0
 x103_v2_t2 window_x103 1.0
 x104_v2_t2 obj 0.8734096414560197
 x104_v2_t2 one_v2 1.0
 x104_v2_t2 teammax_t2 1.0
 x104_v2_t2 teammin_t2 -1.0
 x104_v2_t2 slots_t2 -1.0
 x104_v2_t2 window_x104 1.0
 x105_v2_t2 obj 0.8734096414560197
 x105_v2_t2 one_v2 1.0
 x105_v2_t2 teammax_t2 1.0
 x105_v2_t2 teammin_t2 -1.0
 x105_v2_t2 slots_t2 -1.0
 x105_v2_t2 window_x105 1.0
 x106_v2_t2 obj 0.8734096414560197
 x106_v2_t2 one_v2 1.0
 x106_v2_t2 teammax_t2 1.0
 x106_v2_t2 teammin_t2 -1.0
 x106_v2_t2 slots_t2 -1.0
 x106_v2_t2 window_x106 1.0
 x107_v3_t2 obj 0.9949864378233673
 x107_v3_t2 one_v3 1.0
 x107_v3_t2 teammax_t2 1.0
 x107_v3_t2 teammin_t2 -1.0
 x107_v3_t2 slots_t2 -1.0
 x107_v3_t2 window_x107 1.0
 x108_v3_t2 obj 0.9949864378233673
 x108_v3_t2 one_v3 1.0
 x108_v3_t2 teammax_t2 1.0
 x108_v3_t2 teammin_t2 -1.0
 x108_v3_t2 slots_t2 -1.0
 x108_v3_t2 window_x108 1.0
 x109_v3_t2 obj 0.9949864378233673
 x109_v3_t2 one_v3 1.0
 x109_v3_t2 teammax_t2 1.0
 x109_v3_t2 teammin_t2 -1.0
 x109_v3_t2 slots_t2 -1.0
 x109_v3_t2 window_x109 1.0
 x110_v3_t2 obj 0.9949864378233673
 x110_v3_t2 one_v3 1.0
 x110_v3_t2 teammax_t2 1.0
 x110_v3_t2 teammin_t2 -1.0
 x110_v3_t2 slots_t2 -1.0
 x110_v3_t2 window_x110 1.0
 x111_v3_t2 obj 0.9949864378233673
 x111_v3_t2 one_v3 1.0
 x111_v3_t2 teammax_t2 1.0
 x111_v3_t2 teammin_t2 -1.0
 x111_v3_t2 slots_t2 -1.0
 x111_v3_t2 window_x111 1.0
 x112_v3_t2 obj 0.9949864378233673
 x112_v3_t2 one_v3 1.0
 x112_v3_t2 teammax_t2 1.0
 x112_v3_t2 teammin_t2 -1.0
 x112_v3_t2 slots_t2 -1.0
 x112_v3_t2 window_x112 1.0
 x113_v3_t2 obj 0.9949864378233673
 x113_v3_t2 one_v3 1.0
 x113_v3_t2 teammax_t2 1.0
 x113_v3_t2 teammin_t2 -1.0
 x113_v3_t2 slots_t2 -1.0
 x113_v3_t2 window_x113 1.0
 x114_v3_t2 obj 0.9949864378233673
 x114_v3_t2 one_v3 1.0
 x114_v3_t2 teammax_t2 1.0
 x114_v3_t2 teammin_t2 -1.0
 x114_v3_t2 slots_t2 -1.0
 x114_v3_t2 window_x114 1.0
 x115_v4_t2 obj 0.8758245436841304
 x115_v4_t2 one_v4 1.0
 x115_v4_t2 teammax_t2 1.0
 x115_v4_t2 teammin_t2 -1.0
 x115_v4_t2 slots_t2 -1.0
 x115_v4_t2 window_x115 1.0
 x116_v4_t2 obj 0.8758245436841304
 x116_v4_t2 one_v4 1.0
 x116_v4_t2 teammax_t2 1.0
 x116_v4_t2 teammin_t2 -1.0
 x116_v4_t2 slots_t2 -1.0
 x116_v4_t2 window_x116 1.0
 x117_v4_t2 obj 0.8758245436841304
 x117_v4_t2 one_v4 1.0
 x117_v4_t2 teammax_t2 1.0
 x117_v4_t2 teammin_t2 -1.0
 x117_v4_t2 slots_t2 -1.0
 x117_v4_t2 window_x117 1.0
 x118_v4_t2 obj 0.8758245436841304
 x118_v4_t2 one_v4 1.0
 x118_v4_t2 teammax_t2 1.0
 x118_v4_t2 teammin_t2 -1.0
 x118_v4_t2 slots_t2 -1.0
 x118_v4_t2 window_x118 1.0
 x119_v4_t2 obj 0.8758245436841304
 x119_v4_t2 one_v4 1.0
 x119_v4_t2 teammax_t2 1.0
 x119_v4_t2 teammin_t2 -1.0
 x119_v4_t2 slots_t2 -1.0
 x119_v4_t2 window_x119 1.0
 x120_v4_t2 obj 0.8758245436841304
 x120_v4_t2 one_v4 1.0
 x120_v4_t2 teammax_t2 1.0
 x120_v4_t2 teammin_t2 -1.0
 x120_v4_t2 slots_t2 -1.0
 x120_v4_t2 window_x120 1.0
 x121_v4_t2 obj 0.8758245436841304
 x121_v4_t2 one_v4 1.0
 x121_v4_t2 teammax_t2 1.0
 x121_v4_t2 teammin_t2 -1.0
 x121_v4_t2 slots_t2 -1.0
 x121_v4_t2 window_x121 1.0
 x122_v4_t2 obj 0.8758245436841304
 x122_v4_t2 one_v4 1.0
 x122_v4_t2 teammax_t2 1.0
 x122_v4_t2 teammin_t2 -1.0
 x122_v4_t2 slots_t2 -1.0
 x122_v4_t2 window_x122 1.0
 x123_v0_t3 obj 0.7733651041788168
 x123_v0_t3 one_v0 1.0
 x123_v0_t3 teammax_t3 1.0
 x123_v0_t3 teammin_t3 -1.0
 x123_v0_t3 slots_t3 -1.0
 x123_v0_t3 window_x123 1.0
 x124_v0_t3 obj 0.7733651041788168
 x124_v0_t3 one_v0 1.0
 x124_v0_t3 teammax_t3 1.0
 x124_v0_t3 teammin_t3 -1.0
 x124_v0_t3 slots_t3 -1.0
 x124_v0_t3 window_x124 1.0
 x125_v0_t3 obj 0.7733651041788168
 x125_v0_t3 one_v0 1.0
 x125_v0_t3 teammax_t3 1.0
 x125_v0_t3 teammin_t3 -1.0
 x125_v0_t3 slots_t3 -1.0
 x125_v0_t3 window_x125 1.0
 x126_v0_t3 obj 0.7733651041788168
 x126_v0_t3 one_v0 1.0
 x126_v0_t3 teammax_t3 1.0
 x126_v0_t3 teammin_t3 -1.0
 x126_v0_t3 slots_t3 -1.0
 x126_v0_t3 window_x126 1.0
 x127_v0_t3 obj 0.7733651041788168
 x127_v0_t3 one_v0 1.0
 x127_v0_t3 teammax_t3 1.0
 x127_v0_t3 teammin_t3 -1.0
 x127_v0_t3 slots_t3 -1.0
 x127_v0_t3 window_x127 1.0
 x128_v0_t3 obj 0.7733651041788168
 x128_v0_t3 one_v0 1.0
 x128_v0_t3 teammax_t3 1.0
 x128_v0_t3 teammin_t3 -1.0
 x128_v0_t3 slots_t3 -1.0
 x128_v0_t3 window_x128 1.0
 x129_v0_t3 obj 0.7733651041788168
 x129_v0_t3 one_v0 1.0
 x129_v0_t3 teammax_t3 1.0
 x129_v0_t3 teammin_t3 -1.0
 x129_v0_t3 slots_t3 -1.0
 x129_v0_t3 window_x129 1.0
 x130_v0_t3 obj 0.7733651041788168
 x130_v0_t3 one_v0 1.0
 x130_v0_t3 teammax_t3 1.0
 x130_v0_t3 teammin_t3 -1.0
 x130_v0_t3 slots_t3 -1.0
 x130_v0_t3 window_x130 1.0
 x131_v0_t3 obj 0.7733651041788168
 x131_v0_t3 one_v0 1.0
 x131_v0_t3 teammax_t3 1.0
 x131_v0_t3 teammin_t3 -1.0
 x131_v0_t3 slots_t3 -1.0
 x131_v0_t3 window_x131 1.0
 x132_v0_t3 obj 0.7733651041788168
 x132_v0_t3 one_v0 1.0
 x132_v0_t3 teammax_t3 1.0
 x132_v0_t3 teammin_t3 -1.0
 x132_v0_t3 slots_t3 -1.0
 x132_v0_t3 window_x132 1.0
 x133_v1_t3 obj 1.3812559642210325
 x133_v1_t3 one_v1 1.0
 x133_v1_t3 teammax_t3 1.0
 x133_v1_t3 teammin_t3 -1.0
 x133_v1_t3 slots_t3 -1.0
 x133_v1_t3 window_x133 1.0
 x134_v1_t3 obj 1.6732725355403752
 x134_v1_t3 one_v1 1.0
 x134_v1_t3 teammax_t3 1.0
 x134_v1_t3 teammin_t3 -1.0
 x134_v1_t3 slots_t3 -1.0
 x134_v1_t3 window_x134 1.0
 x135_v1_t3 obj 1.168979545462589
 x135_v1_t3 one_v1 1.0
 x135_v1_t3 teammax_t3 1.0
 x135_v1_t3 teammin_t3 -1.0
 x135_v1_t3 slots_t3 -1.0
 x135_v1_t3 window_x135 1.0
 x136_v1_t3 obj 1.2003511559415314
 x136_v1_t3 one_v1 1.0
 x136_v1_t3 teammax_t3 1.0
 x136_v1_t3 teammin_t3 -1.0
 x136_v1_t3 slots_t3 -1.0
 x136_v1_t3 window_x136 1.0
 x137_v1_t3 obj 1.404127045254057
 x137_v1_t3 one_v1 1.0
 x137_v1_t3 teammax_t3 1.0
 x137_v1_t3 teammin_t3 -1.0
 x137_v1_t3 slots_t3 -1.0
 x137_v1_t3 window_x137 1.0
 x138_v1_t3 obj 1.3560653140296868
 x138_v1_t3 one_v1 1.0
 x138_v1_t3 teammax_t3 1.0
 x138_v1_t3 teammin_t3 -1.0
 x138_v1_t3 slots_t3 -1.0
 x138_v1_t3 window_x138 1.0
 x139_v1_t3 obj 1.1604218587219957
 x139_v1_t3 one_v1 1.0
 x139_v1_t3 teammax_t3 1.0
 x139_v1_t3 teammin_t3 -1.0
 x139_v1_t3 slots_t3 -1.0
 x139_v1_t3 window_x139 1.0
 x140_v1_t3 obj 1.5472794806340686
 x140_v1_t3 one_v1 1.0
 x140_v1_t3 teammax_t3 1.0
 x140_v1_t3 teammin_t3 -1.0
 x140_v1_t3 slots_t3 -1.0
 x140_v1_t3 window_x140 1.0
 x141_v1_t3 obj 1.5891143956268279
 x141_v1_t3 one_v1 1.0
 x141_v1_t3 teammax_t3 1.0
 x141_v1_t3 teammin_t3 -1.0
 x141_v1_t3 slots_t3 -1.0
 x141_v1_t3 window_x141 1.0
 x142_v2_t3 obj 0.6099050420808544
 x142_v2_t3 one_v2 1.0
 x142_v2_t3 teammax_t3 1.0
 x142_v2_t3 teammin_t3 -1.0
 x142_v2_t3 slots_t3 -1.0
 x142_v2_t3 window_x142 1.0
 x143_v2_t3 obj 0.6099050420808544
 x143_v2_t3 one_v2 1.0
 x143_v2_t3 teammax_t3 1.0
 x143_v2_t3 teammin_t3 -1.0
 x143_v2_t3 slots_t3 -1.0
 x143_v2_t3 window_x143 1.0
 x144_v2_t3 obj 0.6099050420808544
 x144_v2_t3 one_v2 1.0
 x144_v2_t3 teammax_t3 1.0
 x144_v2_t3 teammin_t3 -1.0
 x144_v2_t3 slots_t3 -1.0
 x144_v2_t3 window_x144 1.0
 x145_v2_t3 obj 0.6099050420808544
 x145_v2_t3 one_v2 1.0
 x145_v2_t3 teammax_t3 1.0
 x145_v2_t3 teammin_t3 -1.0
 x145_v2_t3 slots_t3 -1.0
 x145_v2_t3 window_x145 1.0
 x146_v2_t3 obj 0.6099050420808544
 x146_v2_t3 one_v2 1.0
 x146_v2_t3 teammax_t3 1.0
 x146_v2_t3 teammin_t3 -1.0
 x146_v2_t3 slots_t3 -1.0
 x146_v2_t3 window_x146 1.0
 x147_v2_t3 obj 0.6099050420808544
 x147_v2_t3 one_v2 1.0
 x147_v2_t3 teammax_t3 1.0
 x147_v2_t3 teammin_t3 -1.0
 x147_v2_t3 slots_t3 -1.0
 x147_v2_t3 window_x147 1.0
 x148_v2_t3 obj 0.6099050420808544
 x148_v2_t3 one_v2 1.0
 x148_v2_t3 teammax_t3 1.0
 x148_v2_t3 teammin_t3 -1.0
 x148_v2_t3 slots_t3 -1.0
 x148_v2_t3 window_x148 1.0
 x149_v3_t3 obj 0.7489441804213095
 x149_v3_t3 one_v3 1.0
 x149_v3_t3 teammax_t3 1.0
 x149_v3_t3 teammin_t3 -1.0
 x149_v3_t3 slots_t3 -1.0
 x149_v3_t3 window_x149 1.0
 x150_v3_t3 obj 0.7489441804213095
 x150_v3_t3 one_v3 1.0
 x150_v3_t3 teammax_t3 1.0
 x150_v3_t3 teammin_t3 -1.0
 x150_v3_t3 slots_t3 -1.0
 x150_v3_t3 window_x150 1.0
 x151_v3_t3 obj 0.7489441804213095
 x151_v3_t3 one_v3 1.0
 x151_v3_t3 teammax_t3 1.0
 x151_v3_t3 teammin_t3 -1.0
 x151_v3_t3 slots_t3 -1.0
 x151_v3_t3 window_x151 1.0
 x152_v3_t3 obj 0.7489441804213095
 x152_v3_t3 one_v3 1.0
 x152_v3_t3 teammax_t3 1.0
 x152_v3_t3 teammin_t3 -1.0
 x152_v3_t3 slots_t3 -1.0
 x152_v3_t3 window_x152 1.0
 x153_v3_t3 obj 0.7489441804213095
 x153_v3_t3 one_v3 1.0
 x153_v3_t3 teammax_t3 1.0
 x153_v3_t3 teammin_t3 -1.0
 x153_v3_t3 slots_t3 -1.0
 x153_v3_t3 window_x153 1.0
 x154_v3_t3 obj 0.7489441804213095
 x154_v3_t3 one_v3 1.0
 x154_v3_t3 teammax_t3 1.0
 x154_v3_t3 teammin_t3 -1.0
 x154_v3_t3 slots_t3 -1.0
 x154_v3_t3 window_x154 1.0
 x155_v3_t3 obj 0.7489441804213095
 x155_v3_t3 one_v3 1.0
 x155_v3_t3 teammax_t3 1.0
 x155_v3_t3 teammin_t3 -1.0
 x155_v3_t3 slots_t3 -1.0
 x155_v3_t3 window_x155 1.0
 x156_v3_t3 obj 0.7489441804213095
 x156_v3_t3 one_v3 1.0
 x156_v3_t3 teammax_t3 1.0
 x156_v3_t3 teammin_t3 -1.0
 x156_v3_t3 slots_t3 -1.0
 x156_v3_t3 window_x156 1.0
 x157_v4_t3 obj 0.6274046401887912
 x157_v4_t3 one_v4 1.0
 x157_v4_t3 teammax_t3 1.0
 x157_v4_t3 teammin_t3 -1.0
 x157_v4_t3 slots_t3 -1.0
 x157_v4_t3 window_x157 1.0
 x158_v4_t3 obj 0.6274046401887912
 x158_v4_t3 one_v4 1.0
 x158_v4_t3 teammax_t3 1.0
 x158_v4_t3 teammin_t3 -1.0
 x158_v4_t3 slots_t3 -1.0
 x158_v4_t3 window_x158 1.0
 x159_v4_t3 obj 0.6274046401887912
 x159_v4_t3 one_v4 1.0
 x159_v4_t3 teammax_t3 1.0
 x159_v4_t3 teammin_t3 -1.0
 x159_v4_t3 slots_t3 -1.0
 x159_v4_t3 window_x159 1.0
 x160_v4_t3 obj 0.6274046401887912
 x160_v4_t3 one_v4 1.0
 x160_v4_t3 teammax_t3 1.0
 x160_v4_t3 teammin_t3 -1.0
 x160_v4_t3 slots_t3 -1.0
 x160_v4_t3 window_x160 1.0
 x161_v4_t3 obj 0.6274046401887912
 x161_v4_t3 one_v4 1.0
 x161_v4_t3 teammax_t3 1.0
 x161_v4_t3 teammin_t3 -1.0
 x161_v4_t3 slots_t3 -1.0
 x161_v4_t3 window_x161 1.0
 x162_v4_t3 obj 0.6274046401887912
 x162_v4_t3 one_v4 1.0
 x162_v4_t3 teammax_t3 1.0
 x162_v4_t3 teammin_t3 -1.0
 x162_v4_t3 slots_t3 -1.0
 x162_v4_t3 window_x162 1.0
 x163_v4_t3 obj 0.6274046401887912
 x163_v4_t3 one_v4 1.0
 x163_v4_t3 teammax_t3 1.0
 x163_v4_t3 teammin_t3 -1.0
 x163_v4_t3 slots_t3 -1.0
 x163_v4_t3 window_x163 1.0
 x164_v4_t3 obj 0.6274046401887912
 x164_v4_t3 one_v4 1.0
 x164_v4_t3 teammax_t3 1.0
 x164_v4_t3 teammin_t3 -1.0
 x164_v4_t3 slots_t3 -1.0
 x164_v4_t3 window_x164 1.0
 x165_v0_t0 obj 0.8647817718987411
 x165_v0_t0 one_v0 1.0
 x165_v0_t0 teammax_t0 1.0
 x165_v0_t0 teammin_t0 -1.0
 x165_v0_t0 slots_t0 -1.0
 x165_v0_t0 window_x165 1.0
 x166_v0_t0 obj 0.8647817718987411
 x166_v0_t0 one_v0 1.0
 x166_v0_t0 teammax_t0 1.0
 x166_v0_t0 teammin_t0 -1.0
 x166_v0_t0 slots_t0 -1.0
 x166_v0_t0 window_x166 1.0
 x167_v0_t0 obj 0.8647817718987411
 x167_v0_t0 one_v0 1.0
 x167_v0_t0 teammax_t0 1.0
 x167_v0_t0 teammin_t0 -1.0
 x167_v0_t0 slots_t0 -1.0
 x167_v0_t0 window_x167 1.0
 x168_v0_t0 obj 0.8647817718987411
 x168_v0_t0 one_v0 1.0
 x168_v0_t0 teammax_t0 1.0
 x168_v0_t0 teammin_t0 -1.0
 x168_v0_t0 slots_t0 -1.0
 x168_v0_t0 window_x168 1.0
 x169_v0_t0 obj 0.8647817718987411
 x169_v0_t0 one_v0 1.0
 x169_v0_t0 teammax_t0 1.0
 x169_v0_t0 teammin_t0 -1.0
 x169_v0_t0 slots_t0 -1.0
 x169_v0_t0 window_x169 1.0
 x170_v1_t0 obj 1.601276552500944
 x170_v1_t0 one_v1 1.0
 x170_v1_t0 teammax_t0 1.0
 x170_v1_t0 teammin_t0 -1.0
 x170_v1_t0 slots_t0 -1.0
 x170_v1_t0 window_x170 1.0
 x171_v1_t0 obj 1.601276552500944
 x171_v1_t0 one_v1 1.0
 x171_v1_t0 teammax_t0 1.0
 x171_v1_t0 teammin_t0 -1.0
 x171_v1_t0 slots_t0 -1.0
 x171_v1_t0 window_x171 1.0
 x172_v1_t0 obj 1.601276552500944
 x172_v1_t0 one_v1 1.0
 x172_v1_t0 teammax_t0 1.0
 x172_v1_t0 teammin_t0 -1.0
 x172_v1_t0 slots_t0 -1.0
 x172_v1_t0 window_x172 1.0
 x173_v1_t0 obj 1.601276552500944
 x173_v1_t0 one_v1 1.0
 x173_v1_t0 teammax_t0 1.0
 x173_v1_t0 teammin_t0 -1.0
 x173_v1_t0 slots_t0 -1.0
 x173_v1_t0 window_x173 1.0
 x174_v1_t0 obj 1.601276552500944
 x174_v1_t0 one_v1 1.0
 x174_v1_t0 teammax_t0 1.0
 x174_v1_t0 teammin_t0 -1.0
 x174_v1_t0 slots_t0 -1.0
 x174_v1_t0 window_x174 1.0
 x175_v2_t0 obj 0.7115598291970295
 x175_v2_t0 one_v2 1.0
 x175_v2_t0 teammax_t0 1.0
 x175_v2_t0 teammin_t0 -1.0
 x175_v2_t0 slots_t0 -1.0
 x175_v2_t0 window_x175 1.0
 x176_v2_t0 obj 0.8748497990940169
 x176_v2_t0 one_v2 1.0
 x176_v2_t0 teammax_t0 1.0
 x176_v2_t0 teammin_t0 -1.0
 x176_v2_t0 slots_t0 -1.0
 x176_v2_t0 window_x176 1.0
 x177_v2_t0 obj 0.7115598291970295
 x177_v2_t0 one_v2 1.0
 x177_v2_t0 teammax_t0 1.0
 x177_v2_t0 teammin_t0 -1.0
 x177_v2_t0 slots_t0 -1.0
 x177_v2_t0 window_x177 1.0
 x178_v2_t0 obj 0.8890025549958798
 x178_v2_t0 one_v2 1.0
 x178_v2_t0 teammax_t0 1.0
 x178_v2_t0 teammin_t0 -1.0
 x178_v2_t0 slots_t0 -1.0
 x178_v2_t0 window_x178 1.0
 x179_v2_t0 obj 0.7115598291970295
 x179_v2_t0 one_v2 1.0
 x179_v2_t0 teammax_t0 1.0
 x179_v2_t0 teammin_t0 -1.0
 x179_v2_t0 slots_t0 -1.0
 x179_v2_t0 window_x179 1.0
 x180_v3_t0 obj 0.8310444440911646
 x180_v3_t0 one_v3 1.0
 x180_v3_t0 teammax_t0 1.0
 x180_v3_t0 teammin_t0 -1.0
 x180_v3_t0 slots_t0 -1.0
 x180_v3_t0 window_x180 1.0
 x181_v3_t0 obj 0.8310444440911646
 x181_v3_t0 one_v3 1.0
 x181_v3_t0 teammax_t0 1.0
 x181_v3_t0 teammin_t0 -1.0
 x181_v3_t0 slots_t0 -1.0
 x181_v3_t0 window_x181 1.0
 x182_v3_t0 obj 0.8310444440911646
 x182_v3_t0 one_v3 1.0
 x182_v3_t0 teammax_t0 1.0
 x182_v3_t0 teammin_t0 -1.0
 x182_v3_t0 slots_t0 -1.0
 x182_v3_t0 window_x182 1.0
 x183_v3_t0 obj 0.8310444440911646
 x183_v3_t0 one_v3 1.0
 x183_v3_t0 teammax_t0 1.0
 x183_v3_t0 teammin_t0 -1.0
 x183_v3_t0 slots_t0 -1.0
 x183_v3_t0 window_x183 1.0
 x184_v3_t0 obj 0.8310444440911646
 x184_v3_t0 one_v3 1.0
 x184_v3_t0 teammax_t0 1.0
 x184_v3_t0 teammin_t0 -1.0
 x184_v3_t0 slots_t0 -1.0
 x184_v3_t0 window_x184 1.0
 x185_v4_t0 obj 0.7136891185663448
 x185_v4_t0 one_v4 1.0
 x185_v4_t0 teammax_t0 1.0
 x185_v4_t0 teammin_t0 -1.0
 x185_v4_t0 slots_t0 -1.0
 x185_v4_t0 window_x185 1.0
 x186_v4_t0 obj 0.7136891185663448
 x186_v4_t0 one_v4 1.0
 x186_v4_t0 teammax_t0 1.0
 x186_v4_t0 teammin_t0 -1.0
 x186_v4_t0 slots_t0 -1.0
 x186_v4_t0 window_x186 1.0
 x187_v4_t0 obj 0.8776700135784468
 x187_v4_t0 one_v4 1.0
 x187_v4_t0 teammax_t0 1.0
 x187_v4_t0 teammin_t0 -1.0
 x187_v4_t0 slots_t0 -1.0
 x187_v4_t0 window_x187 1.0
 x188_v4_t0 obj 0.7136891185663448
 x188_v4_t0 one_v4 1.0
 x188_v4_t0 teammax_t0 1.0
 x188_v4_t0 teammin_t0 -1.0
 x188_v4_t0 slots_t0 -1.0
 x188_v4_t0 window_x188 1.0
 x189_v4_t0 obj 0.7136891185663448
 x189_v4_t0 one_v4 1.0
 x189_v4_t0 teammax_t0 1.0
 x189_v4_t0 teammin_t0 -1.0
 x189_v4_t0 slots_t0 -1.0
 x189_v4_t0 window_x189 1.0
 x190_v0_t1 obj 0.7670136455756055
 x190_v0_t1 one_v0 1.0
 x190_v0_t1 teammax_t1 1.0
 x190_v0_t1 teammin_t1 -1.0
 x190_v0_t1 slots_t1 -1.0
 x190_v0_t1 window_x190 1.0
 x191_v0_t1 obj 0.7670136455756055
 x191_v0_t1 one_v0 1.0
 x191_v0_t1 teammax_t1 1.0
 x191_v0_t1 teammin_t1 -1.0
 x191_v0_t1 slots_t1 -1.0
 x191_v0_t1 window_x191 1.0
 x192_v0_t1 obj 0.7670136455756055
 x192_v0_t1 one_v0 1.0
 x192_v0_t1 teammax_t1 1.0
 x192_v0_t1 teammin_t1 -1.0
 x192_v0_t1 slots_t1 -1.0
 x192_v0_t1 window_x192 1.0
 x193_v0_t1 obj 0.7670136455756055
 x193_v0_t1 one_v0 1.0
 x193_v0_t1 teammax_t1 1.0
 x193_v0_t1 teammin_t1 -1.0
 x193_v0_t1 slots_t1 -1.0
 x193_v0_t1 window_x193 1.0
 x194_v0_t1 obj 0.7670136455756055
 x194_v0_t1 one_v0 1.0
 x194_v0_t1 teammax_t1 1.0
 x194_v0_t1 teammin_t1 -1.0
 x194_v0_t1 slots_t1 -1.0
 x194_v0_t1 window_x194 1.0
 x195_v1_t1 obj 1.2778502682701003
 x195_v1_t1 one_v1 1.0
 x195_v1_t1 teammax_t1 1.0
 x195_v1_t1 teammin_t1 -1.0
 x195_v1_t1 slots_t1 -1.0
 x195_v1_t1 window_x195 1.0
 x196_v1_t1 obj 1.2778502682701003
 x196_v1_t1 one_v1 1.0
 x196_v1_t1 teammax_t1 1.0
 x196_v1_t1 teammin_t1 -1.0
 x196_v1_t1 slots_t1 -1.0
 x196_v1_t1 window_x196 1.0
 x197_v1_t1 obj 1.6910998231333974
 x197_v1_t1 one_v1 1.0
 x197_v1_t1 teammax_t1 1.0
 x197_v1_t1 teammin_t1 -1.0
 x197_v1_t1 slots_t1 -1.0
 x197_v1_t1 window_x197 1.0
 x198_v1_t1 obj 1.6910998231333974
 x198_v1_t1 one_v1 1.0
 x198_v1_t1 teammax_t1 1.0
 x198_v1_t1 teammin_t1 -1.0
 x198_v1_t1 slots_t1 -1.0
 x198_v1_t1 window_x198 1.0
 x199_v1_t1 obj 1.6910998231333974
 x199_v1_t1 one_v1 1.0
 x199_v1_t1 teammax_t1 1.0
 x199_v1_t1 teammin_t1 -1.0
 x199_v1_t1 slots_t1 -1.0
 x199_v1_t1 window_x199 1.0
 x200_v2_t1 obj 0.6045772683273092
 x200_v2_t1 one_v2 1.0
 x200_v2_t1 teammax_t1 1.0
 x200_v2_t1 teammin_t1 -1.0
 x200_v2_t1 slots_t1 -1.0
 x200_v2_t1 window_x200 1.0
 x201_v2_t1 obj 0.6045772683273092
 x201_v2_t1 one_v2 1.0
 x201_v2_t1 teammax_t1 1.0
 x201_v2_t1 teammin_t1 -1.0
 x201_v2_t1 slots_t1 -1.0
 x201_v2_t1 window_x201 1.0
 x202_v2_t1 obj 0.7172430460786695
 x202_v2_t1 one_v2 1.0
 x202_v2_t1 teammax_t1 1.0
 x202_v2_t1 teammin_t1 -1.0
 x202_v2_t1 slots_t1 -1.0
 x202_v2_t1 window_x202 1.0
 x203_v2_t1 obj 0.7597986331036368
 x203_v2_t1 one_v2 1.0
 x203_v2_t1 teammax_t1 1.0
 x203_v2_t1 teammin_t1 -1.0
 x203_v2_t1 slots_t1 -1.0
 x203_v2_t1 window_x203 1.0
 x204_v2_t1 obj 0.6045772683273092
 x204_v2_t1 one_v2 1.0
 x204_v2_t1 teammax_t1 1.0
 x204_v2_t1 teammin_t1 -1.0
 x204_v2_t1 slots_t1 -1.0
 x204_v2_t1 window_x204 1.0
 x205_v3_t1 obj 0.7420972601071953
 x205_v3_t1 one_v3 1.0
 x205_v3_t1 teammax_t1 1.0
 x205_v3_t1 teammin_t1 -1.0
 x205_v3_t1 slots_t1 -1.0
 x205_v3_t1 window_x205 1.0
 x206_v3_t1 obj 0.7420972601071953
 x206_v3_t1 one_v3 1.0
 x206_v3_t1 teammax_t1 1.0
 x206_v3_t1 teammin_t1 -1.0
 x206_v3_t1 slots_t1 -1.0
 x206_v3_t1 window_x206 1.0
 x207_v3_t1 obj 0.7420972601071953
 x207_v3_t1 one_v3 1.0
 x207_v3_t1 teammax_t1 1.0
 x207_v3_t1 teammin_t1 -1.0
 x207_v3_t1 slots_t1 -1.0
 x207_v3_t1 window_x207 1.0
 x208_v3_t1 obj 0.7420972601071953
 x208_v3_t1 one_v3 1.0
 x208_v3_t1 teammax_t1 1.0
 x208_v3_t1 teammin_t1 -1.0
 x208_v3_t1 slots_t1 -1.0
 x208_v3_t1 window_x208 1.0
 x209_v3_t1 obj 0.7420972601071953
 x209_v3_t1 one_v3 1.0
 x209_v3_t1 teammax_t1 1.0
 x209_v3_t1 teammin_t1 -1.0
 x209_v3_t1 slots_t1 -1.0
 x209_v3_t1 window_x209 1.0
 x210_v4_t1 obj 0.6204851124369737
 x210_v4_t1 one_v4 1.0
 x210_v4_t1 teammax_t1 1.0
 x210_v4_t1 teammin_t1 -1.0
 x210_v4_t1 slots_t1 -1.0
 x210_v4_t1 window_x210 1.0
 x211_v4_t1 obj 0.7042626308330201
 x211_v4_t1 one_v4 1.0
 x211_v4_t1 teammax_t1 1.0
 x211_v4_t1 teammin_t1 -1.0
 x211_v4_t1 slots_t1 -1.0
 x211_v4_t1 window_x211 1.0
 x212_v4_t1 obj 0.6204851124369737
 x212_v4_t1 one_v4 1.0
 x212_v4_t1 teammax_t1 1.0
 x212_v4_t1 teammin_t1 -1.0
 x212_v4_t1 slots_t1 -1.0
 x212_v4_t1 window_x212 1.0
 x213_v4_t1 obj 0.6204851124369737
 x213_v4_t1 one_v4 1.0
 x213_v4_t1 teammax_t1 1.0
 x213_v4_t1 teammin_t1 -1.0
 x213_v4_t1 slots_t1 -1.0
 x213_v4_t1 window_x213 1.0
 x214_v4_t1 obj 0.762188544335764
 x214_v4_t1 one_v4 1.0
 x214_v4_t1 teammax_t1 1.0
 x214_v4_t1 teammin_t1 -1.0
 x214_v4_t1 slots_t1 -1.0
 x214_v4_t1 window_x214 1.0
 x215_v0_t2 obj 1.0253525178945542
 x215_v0_t2 one_v0 1.0
 x215_v0_t2 teammax_t2 1.0
 x215_v0_t2 teammin_t2 -1.0
 x215_v0_t2 slots_t2 -1.0
 x215_v0_t2 window_x215 1.0
 x216_v0_t2 obj 1.0253525178945542
 x216_v0_t2 one_v0 1.0
 x216_v0_t2 teammax_t2 1.0
 x216_v0_t2 teammin_t2 -1.0
 x216_v0_t2 slots_t2 -1.0
 x216_v0_t2 window_x216 1.0
 x217_v0_t2 obj 1.0253525178945542
 x217_v0_t2 one_v0 1.0
 x217_v0_t2 teammax_t2 1.0
 x217_v0_t2 teammin_t2 -1.0
 x217_v0_t2 slots_t2 -1.0
 x217_v0_t2 window_x217 1.0
 x218_v0_t2 obj 1.0253525178945542
 x218_v0_t2 one_v0 1.0
 x218_v0_t2 teammax_t2 1.0
 x218_v0_t2 teammin_t2 -1.0
 x218_v0_t2 slots_t2 -1.0
 x218_v0_t2 window_x218 1.0
 x219_v0_t2 obj 1.0253525178945542
 x219_v0_t2 one_v0 1.0
 x219_v0_t2 teammax_t2 1.0
 x219_v0_t2 teammin_t2 -1.0
 x219_v0_t2 slots_t2 -1.0
 x219_v0_t2 window_x219 1.0
 x220_v1_t2 obj 1.237546064800136
 x220_v1_t2 one_v1 1.0
 x220_v1_t2 teammax_t2 1.0
 x220_v1_t2 teammin_t2 -1.0
 x220_v1_t2 slots_t2 -1.0
 x220_v1_t2 window_x220 1.0
 x221_v1_t2 obj 1.237546064800136
 x221_v1_t2 one_v1 1.0
 x221_v1_t2 teammax_t2 1.0
 x221_v1_t2 teammin_t2 -1.0
 x221_v1_t2 slots_t2 -1.0
 x221_v1_t2 window_x221 1.0
 x222_v1_t2 obj 1.237546064800136
 x222_v1_t2 one_v1 1.0
 x222_v1_t2 teammax_t2 1.0
 x222_v1_t2 teammin_t2 -1.0
 x222_v1_t2 slots_t2 -1.0
 x222_v1_t2 window_x222 1.0
 x223_v1_t2 obj 1.237546064800136
 x223_v1_t2 one_v1 1.0
 x223_v1_t2 teammax_t2 1.0
 x223_v1_t2 teammin_t2 -1.0
 x223_v1_t2 slots_t2 -1.0
 x223_v1_t2 window_x223 1.0
 x224_v1_t2 obj 1.237546064800136
 x224_v1_t2 one_v1 1.0
 x224_v1_t2 teammax_t2 1.0
 x224_v1_t2 teammin_t2 -1.0
 x224_v1_t2 slots_t2 -1.0
 x224_v1_t2 window_x224 1.0
 x225_v2_t2 obj 0.8734096414560197
 x225_v2_t2 one_v2 1.0
 x225_v2_t2 teammax_t2 1.0
 x225_v2_t2 teammin_t2 -1.0
 x225_v2_t2 slots_t2 -1.0
 x225_v2_t2 window_x225 1.0
 x226_v2_t2 obj 1.0149012311130514
 x226_v2_t2 one_v2 1.0
 x226_v2_t2 teammax_t2 1.0
 x226_v2_t2 teammin_t2 -1.0
 x226_v2_t2 slots_t2 -1.0
 x226_v2_t2 window_x226 1.0
 x227_v2_t2 obj 0.8734096414560197
 x227_v2_t2 one_v2 1.0
 x227_v2_t2 teammax_t2 1.0
 x227_v2_t2 teammin_t2 -1.0
 x227_v2_t2 slots_t2 -1.0
 x227_v2_t2 window_x227 1.0
 x228_v2_t2 obj 1.029053987014914
 x228_v2_t2 one_v2 1.0
 x228_v2_t2 teammax_t2 1.0
 x228_v2_t2 teammin_t2 -1.0
 x228_v2_t2 slots_t2 -1.0
 x228_v2_t2 window_x228 1.0
 x229_v2_t2 obj 1.031781023925516
 x229_v2_t2 one_v2 1.0
 x229_v2_t2 teammax_t2 1.0
 x229_v2_t2 teammin_t2 -1.0
 x229_v2_t2 slots_t2 -1.0
 x229_v2_t2 window_x229 1.0
 x230_v3_t2 obj 0.9949864378233673
 x230_v3_t2 one_v3 1.0
 x230_v3_t2 teammax_t2 1.0
 x230_v3_t2 teammin_t2 -1.0
 x230_v3_t2 slots_t2 -1.0
 x230_v3_t2 window_x230 1.0
 x231_v3_t2 obj 0.9949864378233673
 x231_v3_t2 one_v3 1.0
 x231_v3_t2 teammax_t2 1.0
 x231_v3_t2 teammin_t2 -1.0
 x231_v3_t2 slots_t2 -1.0
 x231_v3_t2 window_x231 1.0
 x232_v3_t2 obj 0.9949864378233673
 x232_v3_t2 one_v3 1.0
 x232_v3_t2 teammax_t2 1.0
 x232_v3_t2 teammin_t2 -1.0
 x232_v3_t2 slots_t2 -1.0
 x232_v3_t2 window_x232 1.0
 x233_v3_t2 obj 0.9949864378233673
 x233_v3_t2 one_v3 1.0
 x233_v3_t2 teammax_t2 1.0
 x233_v3_t2 teammin_t2 -1.0
 x233_v3_t2 slots_t2 -1.0
 x233_v3_t2 window_x233 1.0
 x234_v3_t2 obj 0.9949864378233673
 x234_v3_t2 one_v3 1.0
 x234_v3_t2 teammax_t2 1.0
 x234_v3_t2 teammin_t2 -1.0
 x234_v3_t2 slots_t2 -1.0
 x234_v3_t2 window_x234 1.0
 x235_v4_t2 obj 0.8758245436841304
 x235_v4_t2 one_v4 1.0
 x235_v4_t2 teammax_t2 1.0
 x235_v4_t2 teammin_t2 -1.0
 x235_v4_t2 slots_t2 -1.0
 x235_v4_t2 window_x235 1.0
 x236_v4_t2 obj 0.8758245436841304
 x236_v4_t2 one_v4 1.0
 x236_v4_t2 teammax_t2 1.0
 x236_v4_t2 teammin_t2 -1.0
 x236_v4_t2 slots_t2 -1.0
 x236_v4_t2 window_x236 1.0
 x237_v4_t2 obj 1.0175934736186447
 x237_v4_t2 one_v4 1.0
 x237_v4_t2 teammax_t2 1.0
 x237_v4_t2 teammin_t2 -1.0
 x237_v4_t2 slots_t2 -1.0
 x237_v4_t2 window_x237 1.0
 x238_v4_t2 obj 0.8758245436841304
 x238_v4_t2 one_v4 1.0
 x238_v4_t2 teammax_t2 1.0
 x238_v4_t2 teammin_t2 -1.0
 x238_v4_t2 slots_t2 -1.0
 x238_v4_t2 window_x238 1.0
 x239_v4_t2 obj 0.8758245436841304
 x239_v4_t2 one_v4 1.0
 x239_v4_t2 teammax_t2 1.0
 x239_v4_t2 teammin_t2 -1.0
 x239_v4_t2 slots_t2 -1.0
 x239_v4_t2 window_x239 1.0
 x240_v0_t3 obj 0.7733651041788168
 x240_v0_t3 one_v0 1.0
 x240_v0_t3 teammax_t3 1.0
 x240_v0_t3 teammin_t3 -1.0
 x240_v0_t3 slots_t3 -1.0
 x240_v0_t3 window_x240 1.0
 x241_v0_t3 obj 0.7733651041788168
 x241_v0_t3 one_v0 1.0
 x241_v0_t3 teammax_t3 1.0
 x241_v0_t3 teammin_t3 -1.0
 x241_v0_t3 slots_t3 -1.0
 x241_v0_t3 window_x241 1.0
 x242_v0_t3 obj 0.7733651041788168
 x242_v0_t3 one_v0 1.0
 x242_v0_t3 teammax_t3 1.0
 x242_v0_t3 teammin_t3 -1.0
 x242_v0_t3 slots_t3 -1.0
 x242_v0_t3 window_x242 1.0
 x243_v0_t3 obj 0.7733651041788168
 x243_v0_t3 one_v0 1.0
 x243_v0_t3 teammax_t3 1.0
 x243_v0_t3 teammin_t3 -1.0
 x243_v0_t3 slots_t3 -1.0
 x243_v0_t3 window_x243 1.0
 x244_v0_t3 obj 0.7733651041788168
 x244_v0_t3 one_v0 1.0
 x244_v0_t3 teammax_t3 1.0
 x244_v0_t3 teammin_t3 -1.0
 x244_v0_t3 slots_t3 -1.0
 x244_v0_t3 window_x244 1.0
 x245_v1_t3 obj 1.291420255041026
 x245_v1_t3 one_v1 1.0
 x245_v1_t3 teammax_t3 1.0
 x245_v1_t3 teammin_t3 -1.0
 x245_v1_t3 slots_t3 -1.0
 x245_v1_t3 window_x245 1.0
 x246_v1_t3 obj 1.701330649399044
 x246_v1_t3 one_v1 1.0
 x246_v1_t3 teammax_t3 1.0
 x246_v1_t3 teammin_t3 -1.0
 x246_v1_t3 slots_t3 -1.0
 x246_v1_t3 window_x246 1.0
 x247_v1_t3 obj 1.291420255041026
 x247_v1_t3 one_v1 1.0
 x247_v1_t3 teammax_t3 1.0
 x247_v1_t3 teammin_t3 -1.0
 x247_v1_t3 slots_t3 -1.0
 x247_v1_t3 window_x247 1.0
 x248_v1_t3 obj 1.701330649399044
 x248_v1_t3 one_v1 1.0
 x248_v1_t3 teammax_t3 1.0
 x248_v1_t3 teammin_t3 -1.0
 x248_v1_t3 slots_t3 -1.0
 x248_v1_t3 window_x248 1.0
 x249_v1_t3 obj 1.701330649399044
 x249_v1_t3 one_v1 1.0
 x249_v1_t3 teammax_t3 1.0
 x249_v1_t3 teammin_t3 -1.0
 x249_v1_t3 slots_t3 -1.0
 x249_v1_t3 window_x249 1.0
 x250_v2_t3 obj 0.6099050420808544
 x250_v2_t3 one_v2 1.0
 x250_v2_t3 teammax_t3 1.0
 x250_v2_t3 teammin_t3 -1.0
 x250_v2_t3 slots_t3 -1.0
 x250_v2_t3 window_x250 1.0
 x251_v2_t3 obj 0.6099050420808544
 x251_v2_t3 one_v2 1.0
 x251_v2_t3 teammax_t3 1.0
 x251_v2_t3 teammin_t3 -1.0
 x251_v2_t3 slots_t3 -1.0
 x251_v2_t3 window_x251 1.0
 x252_v2_t3 obj 0.7275111804513017
 x252_v2_t3 one_v2 1.0
 x252_v2_t3 teammax_t3 1.0
 x252_v2_t3 teammin_t3 -1.0
 x252_v2_t3 slots_t3 -1.0
 x252_v2_t3 window_x252 1.0
 x253_v2_t3 obj 0.7733958892940023
 x253_v2_t3 one_v2 1.0
 x253_v2_t3 teammax_t3 1.0
 x253_v2_t3 teammin_t3 -1.0
 x253_v2_t3 slots_t3 -1.0
 x253_v2_t3 window_x253 1.0
 x254_v2_t3 obj 0.6099050420808544
 x254_v2_t3 one_v2 1.0
 x254_v2_t3 teammax_t3 1.0
 x254_v2_t3 teammin_t3 -1.0
 x254_v2_t3 slots_t3 -1.0
 x254_v2_t3 window_x254 1.0
 x255_v3_t3 obj 0.7489441804213095
 x255_v3_t3 one_v3 1.0
 x255_v3_t3 teammax_t3 1.0
 x255_v3_t3 teammin_t3 -1.0
 x255_v3_t3 slots_t3 -1.0
 x255_v3_t3 window_x255 1.0
 x256_v3_t3 obj 0.7489441804213095
 x256_v3_t3 one_v3 1.0
 x256_v3_t3 teammax_t3 1.0
 x256_v3_t3 teammin_t3 -1.0
 x256_v3_t3 slots_t3 -1.0
 x256_v3_t3 window_x256 1.0
 x257_v3_t3 obj 0.7489441804213095
 x257_v3_t3 one_v3 1.0
 x257_v3_t3 teammax_t3 1.0
 x257_v3_t3 teammin_t3 -1.0
 x257_v3_t3 slots_t3 -1.0
 x257_v3_t3 window_x257 1.0
 x258_v3_t3 obj 0.7489441804213095
 x258_v3_t3 one_v3 1.0
 x258_v3_t3 teammax_t3 1.0
 x258_v3_t3 teammin_t3 -1.0
 x258_v3_t3 slots_t3 -1.0
 x258_v3_t3 window_x258 1.0
 x259_v3_t3 obj 0.7489441804213095
 x259_v3_t3 one_v3 1.0
 x259_v3_t3 teammax_t3 1.0
 x259_v3_t3 teammin_t3 -1.0
 x259_v3_t3 slots_t3 -1.0
 x259_v3_t3 window_x259 1.0
 x260_v4_t3 obj 0.6274046401887912
 x260_v4_t3 one_v4 1.0
 x260_v4_t3 teammax_t3 1.0
 x260_v4_t3 teammin_t3 -1.0
 x260_v4_t3 slots_t3 -1.0
 x260_v4_t3 window_x260 1.0
 x261_v4_t3 obj 0.7145454623387066
 x261_v4_t3 one_v4 1.0
 x261_v4_t3 teammax_t3 1.0
 x261_v4_t3 teammin_t3 -1.0
 x261_v4_t3 slots_t3 -1.0
 x261_v4_t3 window_x261 1.0
 x262_v4_t3 obj 0.6274046401887912
 x262_v4_t3 one_v4 1.0
 x262_v4_t3 teammax_t3 1.0
 x262_v4_t3 teammin_t3 -1.0
 x262_v4_t3 slots_t3 -1.0
 x262_v4_t3 window_x262 1.0
 x263_v4_t3 obj 0.6274046401887912
 x263_v4_t3 one_v4 1.0
 x263_v4_t3 teammax_t3 1.0
 x263_v4_t3 teammin_t3 -1.0
 x263_v4_t3 slots_t3 -1.0
 x263_v4_t3 window_x263 1.0
 x264_v4_t3 obj 0.7757965430246966
 x264_v4_t3 one_v4 1.0
 x264_v4_t3 teammax_t3 1.0
 x264_v4_t3 teammin_t3 -1.0
 x264_v4_t3 slots_t3 -1.0
 x264_v4_t3 window_x264 1.0
 y0 obj -1.4285714285714286
 y0 teammax_t0 -5.0
 y0 teammin_t0 2.0
 y0 tot_t0 -1.0
 y1 obj -2.857142857142857
 y1 teammax_t1 -4.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.857142857142857
 y2 teammax_t2 -5.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.857142857142857
 y3 teammax_t3 -2.0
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
 tot_t1_0 window_x40 -1.0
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
 tot_t1_0 window_x190 -1.0
 tot_t1_0 window_x191 -1.0
 tot_t1_0 window_x192 -1.0
 tot_t1_0 window_x193 -1.0
 tot_t1_0 window_x194 -1.0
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
 tot_t2_0 window_x120 -1.0
 tot_t2_0 window_x121 -1.0
 tot_t2_0 window_x122 -1.0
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
 MARKER 'MARKER' 'INTEND'
 z_t3_1 obj -1.0
 z_t3_1 slots_t3 1.0
 z_t3_2 obj -0.5
 z_t3_2 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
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
 tot_t3_0 window_x160 -1.0
 tot_t3_0 window_x161 -1.0
 tot_t3_0 window_x162 -1.0
 tot_t3_0 window_x163 -1.0
 tot_t3_0 window_x164 -1.0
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
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v1_t0
 BV bnd x15_v1_t0
 BV bnd x16_v1_t0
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
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v0_t1
 BV bnd x45_v0_t1
 BV bnd x46_v0_t1
 BV bnd x47_v0_t1
 BV bnd x48_v0_t1
 BV bnd x49_v0_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v1_t1
 BV bnd x53_v1_t1
 BV bnd x54_v1_t1
 BV bnd x55_v1_t1
 BV bnd x56_v1_t1
 BV bnd x57_v1_t1
 BV bnd x58_v2_t1
 BV bnd x59_v2_t1
 BV bnd x60_v2_t1
 BV bnd x61_v2_t1
 BV bnd x62_v2_t1
 BV bnd x63_v2_t1
 BV bnd x64_v2_t1
 BV bnd x65_v3_t1
 BV bnd x66_v3_t1
 BV bnd x67_v3_t1
 BV bnd x68_v3_t1
 BV bnd x69_v3_t1
 BV bnd x70_v3_t1
 BV bnd x71_v3_t1
 BV bnd x72_v3_t1
 BV bnd x73_v4_t1
 BV bnd x74_v4_t1
 BV bnd x75_v4_t1
 BV bnd x76_v4_t1
 BV bnd x77_v4_t1
 BV bnd x78_v4_t1
 BV bnd x79_v4_t1
 BV bnd x80_v4_t1
 BV bnd x81_v0_t2
 BV bnd x82_v0_t2
 BV bnd x83_v0_t2
 BV bnd x84_v0_t2
 BV bnd x85_v0_t2
 BV bnd x86_v0_t2
 BV bnd x87_v0_t2
 BV bnd x88_v0_t2
 BV bnd x89_v0_t2
 BV bnd x90_v0_t2
 BV bnd x91_v1_t2
 BV bnd x92_v1_t2
 BV bnd x93_v1_t2
 BV bnd x94_v1_t2
 BV bnd x95_v1_t2
 BV bnd x96_v1_t2
 BV bnd x97_v1_t2
 BV bnd x98_v1_t2
 BV bnd x99_v2_t2
 BV bnd x100_v2_t2
 BV bnd x101_v2_t2
 BV bnd x102_v2_t2
 BV bnd x103_v2_t2
 BV bnd x104_v2_t2
 BV bnd x105_v2_t2
 BV bnd x106_v2_t2
 BV bnd x107_v3_t2
 BV bnd x108_v3_t2
 BV bnd x109_v3_t2
 BV bnd x110_v3_t2
 BV bnd x111_v3_t2
 BV bnd x112_v3_t2
 BV bnd x113_v3_t2
 BV bnd x114_v3_t2
 BV bnd x115_v4_t2
 BV bnd x116_v4_t2
 BV bnd x117_v4_t2
 BV bnd x118_v4_t2
 BV bnd x119_v4_t2
 BV bnd x120_v4_t2
 BV bnd x121_v4_t2
 BV bnd x122_v4_t2
 BV bnd x123_v0_t3
 BV bnd x124_v0_t3
 BV bnd x125_v0_t3
 BV bnd x126_v0_t3
 BV bnd x127_v0_t3
 BV bnd x128_v0_t3
 BV bnd x129_v0_t3
 BV bnd x130_v0_t3
 BV bnd x131_v0_t3
 BV bnd x132_v0_t3
 BV bnd x133_v1_t3
 BV bnd x134_v1_t3
 BV bnd x135_v1_t3
 BV bnd x136_v1_t3
 BV bnd x137_v1_t3
 BV bnd x138_v1_t3
 BV bnd x139_v1_t3
 BV bnd x140_v1_t3
 BV bnd x141_v1_t3
 BV bnd x142_v2_t3
 BV bnd x143_v2_t3
 BV bnd x144_v2_t3
 BV bnd x145_v2_t3
 BV bnd x146_v2_t3
 BV bnd x147_v2_t3
 BV bnd x148_v2_t3
 BV bnd x149_v3_t3
 BV bnd x150_v3_t3
 BV bnd x151_v3_t3
 BV bnd x152_v3_t3
 BV bnd x153_v3_t3
 BV bnd x154_v3_t3
 BV bnd x155_v3_t3
 BV bnd x156_v3_t3
 BV bnd x157_v4_t3
 BV bnd x158_v4_t3
 BV bnd x159_v4_t3
 BV bnd x160_v4_t3
 BV bnd x161_v4_t3
 BV bnd x162_v4_t3
 BV bnd x163_v4_t3
 BV bnd x164_v4_t3
 BV bnd x165_v0_t0
 BV bnd x166_v0_t0
 BV bnd x167_v0_t0
 BV bnd x168_v0_t0
 BV bnd x169_v0_t0
 BV bnd x170_v1_t0
 BV bnd x171_v1_t0
 BV bnd x172_v1_t0
 BV bnd x173_v1_t0
 BV bnd x174_v1_t0
 BV bnd x175_v2_t0
 BV bnd x176_v2_t0
 BV bnd x177_v2_t0
 BV bnd x178_v2_t0
 BV bnd x179_v2_t0
 BV bnd x180_v3_t0
 BV bnd x181_v3_t0
 BV bnd x182_v3_t0
 BV bnd x183_v3_t0
 BV bnd x184_v3_t0
 BV bnd x185_v4_t0
 BV bnd x186_v4_t0
 BV bnd x187_v4_t0
 BV bnd x188_v4_t0
 BV bnd x189_v4_t0
 BV bnd x190_v0_t1
 BV bnd x191_v0_t1
 BV bnd x192_v0_t1
 BV bnd x193_v0_t1
 BV bnd x194_v0_t1
 BV bnd x195_v1_t1
 BV bnd x196_v1_t1
 BV bnd x197_v1_t1
 BV bnd x198_v1_t1
 BV bnd x199_v1_t1
 BV bnd x200_v2_t1
 BV bnd x201_v2_t1
 BV bnd x202_v2_t1
 BV bnd x203_v2_t1
 BV bnd x204_v2_t1
 BV bnd x205_v3_t1
 BV bnd x206_v3_t1
 BV bnd x207_v3_t1
 BV bnd x208_v3_t1
 BV bnd x209_v3_t1
 BV bnd x210_v4_t1
 BV bnd x211_v4_t1
 BV bnd x212_v4_t1
 BV bnd x213_v4_t1
 BV bnd x214_v4_t1
 BV bnd x215_v0_t2
 BV bnd x216_v0_t2
 BV bnd x217_v0_t2
 BV bnd x218_v0_t2
 BV bnd x219_v0_t2
 BV bnd x220_v1_t2
 BV bnd x221_v1_t2
 BV bnd x222_v1_t2
 BV bnd x223_v1_t2
 BV bnd x224_v1_t2
 BV bnd x225_v2_t2
 BV bnd x226_v2_t2
 BV bnd x227_v2_t2
 BV bnd x228_v2_t2
 BV bnd x229_v2_t2
 BV bnd x230_v3_t2
 BV bnd x231_v3_t2
 BV bnd x232_v3_t2
 BV bnd x233_v3_t2
 BV bnd x234_v3_t2
 BV bnd x235_v4_t2
 BV bnd x236_v4_t2
 BV bnd x237_v4_t2
 BV bnd x238_v4_t2
 BV bnd x239_v4_t2
 BV bnd x240_v0_t3
 BV bnd x241_v0_t3
 BV bnd x242_v0_t3
 BV bnd x243_v0_t3
 BV bnd x244_v0_t3
 BV bnd x245_v1_t3
 BV bnd x246_v1_t3
 BV bnd x247_v1_t3
 BV bnd x248_v1_t3
 BV bnd x249_v1_t3
 BV bnd x250_v2_t3
 BV bnd x251_v2_t3
 BV bnd x252_v2_t3
 BV bnd x253_v2_t3
 BV bnd x254_v2_t3
 BV bnd x255_v3_t3
 BV bnd x256_v3_t3
 BV bnd x257_v3_t3
 BV bnd x258_v3_t3
 BV bnd x259_v3_t3
 BV bnd x260_v4_t3
 BV bnd x261_v4_t3
 BV bnd x262_v4_t3
 BV bnd x263_v4_t3
 BV bnd x264_v4_t3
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
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 BV bnd tot_t3_0
ENDATA
