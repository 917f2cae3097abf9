NAME cluttered-47-minmax-length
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
 L bottleneck_x0
 L bottleneck_x1
 L bottleneck_x2
 L bottleneck_x3
 L bottleneck_x4
 L bottleneck_x5
 L bottleneck_x6
 L bottleneck_x7
 L bottleneck_x8
 L bottleneck_x9
 L bottleneck_x10
 L bottleneck_x11
 L bottleneck_x12
 L bottleneck_x13
 L bottleneck_x14
 L bottleneck_x15
 L bottleneck_x16
 L bottleneck_x17
 L bottleneck_x18
 L bottleneck_x19
 L bottleneck_x20
 L bottleneck_x21
 L bottleneck_x22
 L bottleneck_x23
 L bottleneck_x24
 L bottleneck_x25
 L bottleneck_x26
 L bottleneck_x27
 L bottleneck_x28
 L bottleneck_x29
 L bottleneck_x30
 L bottleneck_x31
 L bottleneck_x32
 L bottleneck_x33
 L bottleneck_x34
 L bottleneck_x35
 L bottleneck_x36
 L bottleneck_x37
 L bottleneck_x38
 L bottleneck_x39
 L bottleneck_x40
 L bottleneck_x41
 L bottleneck_x42
 L bottleneck_x43
 L bottleneck_x44
 L bottleneck_x45
 L bottleneck_x46
 L bottleneck_x47
 L bottleneck_x48
 L bottleneck_x49
 L bottleneck_x50
 L bottleneck_x51
 L bottleneck_x52
 L bottleneck_x53
 L bottleneck_x54
 L bottleneck_x55
 L bottleneck_x56
 L bottleneck_x57
 L bottleneck_x58
 L bottleneck_x59
 L bottleneck_x60
 L bottleneck_x61
 L bottleneck_x62
 L bottleneck_x63
 L bottleneck_x64
 L bottleneck_x65
 L bottleneck_x66
 L bottleneck_x67
 L bottleneck_x68
 L bottleneck_x69
 L bottleneck_x70
 L bottleneck_x71
 L bottleneck_x72
 L bottleneck_x73
 L bottleneck_x74
 L bottleneck_x75
 L bottleneck_x76
 L bottleneck_x77
 L bottleneck_x78
 L bottleneck_x79
 L bottleneck_x80
 L bottleneck_x81
 L bottleneck_x82
 L bottleneck_x83
 L bottleneck_x84
 L bottleneck_x85
 L bottleneck_x86
 L bottleneck_x87
 L bottleneck_x88
 L bottleneck_x89
 L bottleneck_x90
 L bottleneck_x91
 L bottleneck_x92
 L bottleneck_x93
 L bottleneck_x94
 L bottleneck_x95
 L bottleneck_x96
 L bottleneck_x97
 L bottleneck_x98
 L bottleneck_x99
 L bottleneck_x100
 L bottleneck_x101
 L bottleneck_x102
 L bottleneck_x103
 L bottleneck_x104
 L bottleneck_x105
 L bottleneck_x106
 L bottleneck_x107
 L bottleneck_x108
 L bottleneck_x109
 L bottleneck_x110
 L bottleneck_x111
 L bottleneck_x112
 L bottleneck_x113
 L bottleneck_x114
 L bottleneck_x115
 L bottleneck_x116
 L bottleneck_x117
 L bottleneck_x118
 L bottleneck_x119
 L bottleneck_x120
 L bottleneck_x121
 L bottleneck_x122
 L bottleneck_x123
 L bottleneck_x124
 L bottleneck_x125
 L bottleneck_x126
 L bottleneck_x127
 L bottleneck_x128
 L bottleneck_x129
 L bottleneck_x130
 L bottleneck_x131
 L bottleneck_x132
 L bottleneck_x133
 L bottleneck_x134
 L bottleneck_x135
 L bottleneck_x136
 L bottleneck_x137
 L bottleneck_x138
 L bottleneck_x139
 L bottleneck_x140
 L bottleneck_x141
 L bottleneck_x142
 L bottleneck_x143
 L bottleneck_x144
 L bottleneck_x145
 L bottleneck_x146
 L bottleneck_x147
 L bottleneck_x148
 L bottleneck_x149
 L bottleneck_x150
 L bottleneck_x151
 L bottleneck_x152
 L bottleneck_x153
 L bottleneck_x154
 L bottleneck_x155
 L bottleneck_x156
 L bottleneck_x157
 L bottleneck_x158
 L bottleneck_x159
 L bottleneck_x160
 L bottleneck_x161
 L bottleneck_x162
 L bottleneck_x163
 L bottleneck_x164
 L bottleneck_x165
 L bottleneck_x166
 L bottleneck_x167
 L bottleneck_x168
 L bottleneck_x169
 L bottleneck_x170
 L bottleneck_x171
 L bottleneck_x172
 L bottleneck_x173
 L bottleneck_x174
 L bottleneck_x175
 L bottleneck_x176
 L bottleneck_x177
 L bottleneck_x178
 L bottleneck_x179
 L bottleneck_x180
 L bottleneck_x181
 L bottleneck_x182
 L bottleneck_x183
 L bottleneck_x184
 L bottleneck_x185
 L bottleneck_x186
 L bottleneck_x187
 L bottleneck_x188
 L bottleneck_x189
 L bottleneck_x190
 L bottleneck_x191
 L bottleneck_x192
 L bottleneck_x193
 L bottleneck_x194
 L bottleneck_x195
 L bottleneck_x196
 L bottleneck_x197
 L bottleneck_x198
 L bottleneck_x199
 L bottleneck_x200
 L bottleneck_x201
 L bottleneck_x202
 L bottleneck_x203
 L bottleneck_x204
 L bottleneck_x205
 L bottleneck_x206
 L bottleneck_x207
 L bottleneck_x208
 L bottleneck_x209
 L bottleneck_x210
 L bottleneck_x211
 L bottleneck_x212
 L bottleneck_x213
 L bottleneck_x214
 L bottleneck_x215
 L bottleneck_x216
 L bottleneck_x217
 L bottleneck_x218
 L bottleneck_x219
 L bottleneck_x220
 L bottleneck_x221
 L bottleneck_x222
 L bottleneck_x223
 L bottleneck_x224
 L bottleneck_x225
 L bottleneck_x226
 L bottleneck_x227
 L bottleneck_x228
 L bottleneck_x229
 L bottleneck_x230
 L bottleneck_x231
 L bottleneck_x232
 L bottleneck_x233
 L bottleneck_x234
 L bottleneck_x235
 L bottleneck_x236
 L bottleneck_x237
 L bottleneck_x238
 L bottleneck_x239
 L bottleneck_x240
 L bottleneck_x241
 L bottleneck_x242
 L bottleneck_x243
 L bottleneck_x244
 L bottleneck_x245
 L bottleneck_x246
 L bottleneck_x247
 L bottleneck_x248
 L bottleneck_x249
 L bottleneck_x250
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.041843069476454255
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.4108380182327541
 x1_v0_t0 obj 0.04443599014274711
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.40223463540943405
 x2_v0_t0 obj 0.05217863621804353
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.4126313642689618
 x3_v0_t0 obj 0.06391494480626522
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.43243373585607114
 x4_v0_t0 obj 0.04576441117475386
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.6166350414588683
 x5_v0_t0 obj 0.04015529743876332
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.48078034701342687
 x6_v0_t0 obj 0.0404016093074888
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.4396117540174508
 x7_v1_t0 obj 0.050675611347453554
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.6133737963621162
 x8_v1_t0 obj 0.056602931596120704
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.5907684803244576
 x9_v1_t0 obj 0.055440678998916464
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.6135424931843905
 x10_v1_t0 obj 0.061342507424088054
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.6242510756661438
 x11_v1_t0 obj 0.07759152304630017
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.641455963062693
 x12_v1_t0 obj 0.06968710684597666
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.7436413894934362
 x13_v1_t0 obj 0.05315980023341749
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.6691873804007001
 x14_v1_t0 obj 0.05091142185890251
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.6431981577685976
 x15_v2_t0 obj 0.046407838429844965
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.46174272613335143
 x16_v2_t0 obj 0.07240307677127505
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.5268596199445424
 x17_v2_t0 obj 0.05236179396674624
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.4903295404551939
 x18_v2_t0 obj 0.04820190729461126
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.47235709678421367
 x19_v2_t0 obj 0.047046132957501666
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.47544695719715835
 x20_v2_t0 obj 0.04873812070557935
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.504755512164888
 x21_v2_t0 obj 0.054875770667072395
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.597202541260279
 x22_v3_t0 obj 0.05288772933821334
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.47565256197995465
 x23_v3_t0 obj 0.051920326610581546
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.5171979471889135
 x24_v3_t0 obj 0.051765035479477306
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.4895567984017676
 x25_v3_t0 obj 0.05503114864405724
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.4754032443265501
 x26_v3_t0 obj 0.05773162007718754
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.4842833763112136
 x27_v3_t0 obj 0.06417472826525693
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.5100665123218024
 x28_v3_t0 obj 0.08707035289233506
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.5685630953459868
 x29_v3_t0 obj 0.055227939472982705
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.5751193173714371
 x30_v4_t0 obj 0.6973388918913388
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.5843859949718053
 x31_v4_t0 obj 0.6629809940581652
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.5846577958809439
 x32_v4_t0 obj 0.9596722542863733
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.5825870166350311
 x33_v4_t0 obj 0.8803103310785895
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.5830394969937275
 x34_v4_t0 obj 0.6914196107381932
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.5844329402966658
 x35_v4_t0 obj 1.0
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.5823618708450645
 x36_v4_t0 obj 0.7376283839010144
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.5840595582420806
 x37_v0_t1 obj 0.061658486227619734
 x37_v0_t1 one_v0 1.0
 x37_v0_t1 teammax_t1 1.0
 x37_v0_t1 teammin_t1 -1.0
 x37_v0_t1 slots_t1 -1.0
 x37_v0_t1 window_x37 1.0
 x37_v0_t1 bottleneck_x37 0.47416498569128007
 x38_v0_t1 obj 0.06789318666699337
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x38_v0_t1 bottleneck_x38 0.4670503563080024
 x39_v0_t1 obj 0.07018065296843395
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x39_v0_t1 bottleneck_x39 0.4685428774978167
 x40_v0_t1 obj 0.08110632209502981
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.5048513482214411
 x41_v0_t1 obj 0.06591447161278238
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.7056377486746046
 x42_v0_t1 obj 0.0579168197540801
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.5491212889674817
 x43_v0_t1 obj 0.05884464397851016
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x43_v0_t1 bottleneck_x43 0.5055100628043547
 x44_v1_t1 obj 0.07018179730260483
 x44_v1_t1 one_v1 1.0
 x44_v1_t1 teammax_t1 1.0
 x44_v1_t1 teammin_t1 -1.0
 x44_v1_t1 slots_t1 -1.0
 x44_v1_t1 window_x44 1.0
 x44_v1_t1 bottleneck_x44 0.6766920609002848
 x45_v1_t1 obj 0.082766347325736
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x45_v1_t1 bottleneck_x45 0.6526554969656508
 x46_v1_t1 obj 0.08977979722279211
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x46_v1_t1 bottleneck_x46 0.6682265875151282
 x47_v1_t1 obj 0.08110537398607928
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x47_v1_t1 bottleneck_x47 0.6864936627350623
 x48_v1_t1 obj 0.1095837425403206
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x48_v1_t1 bottleneck_x48 0.6952935253734853
 x49_v1_t1 obj 0.10203709165331801
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x49_v1_t1 bottleneck_x49 0.8077696120480246
 x50_v1_t1 obj 0.08839078532983659
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x50_v1_t1 bottleneck_x50 0.724527927343357
 x51_v1_t1 obj 0.07016046291739178
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x51_v1_t1 bottleneck_x51 0.7075311467007485
 x52_v2_t1 obj 0.07987102988492331
 x52_v2_t1 one_v2 1.0
 x52_v2_t1 teammax_t1 1.0
 x52_v2_t1 teammin_t1 -1.0
 x52_v2_t1 slots_t1 -1.0
 x52_v2_t1 window_x52 1.0
 x52_v2_t1 bottleneck_x52 0.527790188424722
 x53_v2_t1 obj 0.09506434227034408
 x53_v2_t1 one_v2 1.0
 x53_v2_t1 teammax_t1 1.0
 x53_v2_t1 teammin_t1 -1.0
 x53_v2_t1 slots_t1 -1.0
 x53_v2_t1 window_x53 1.0
 x53_v2_t1 bottleneck_x53 0.6021878683322173
 x54_v2_t1 obj 0.0725669241168753
 x54_v2_t1 one_v2 1.0
 x54_v2_t1 teammax_t1 1.0
 x54_v2_t1 teammin_t1 -1.0
 x54_v2_t1 slots_t1 -1.0
 x54_v2_t1 window_x54 1.0
 x54_v2_t1 bottleneck_x54 0.5626124998340183
 x55_v2_t1 obj 0.06844014191331449
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x55_v2_t1 bottleneck_x55 0.5432939425105896
 x56_v2_t1 obj 0.06731191221532326
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x56_v2_t1 bottleneck_x56 0.5335312164775643
 x57_v2_t1 obj 0.0690651725290507
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x57_v2_t1 bottleneck_x57 0.5445396934237581
 x58_v2_t1 obj 0.07160443744584691
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x58_v2_t1 bottleneck_x58 0.5723891763996957
 x59_v2_t1 obj 0.07837676125719213
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x59_v2_t1 bottleneck_x59 0.6577038329219226
 x60_v3_t1 obj 0.07760494972162596
 x60_v3_t1 one_v3 1.0
 x60_v3_t1 teammax_t1 1.0
 x60_v3_t1 teammin_t1 -1.0
 x60_v3_t1 slots_t1 -1.0
 x60_v3_t1 window_x60 1.0
 x60_v3_t1 bottleneck_x60 0.5417257481444124
 x61_v3_t1 obj 0.08809481716628807
 x61_v3_t1 one_v3 1.0
 x61_v3_t1 teammax_t1 1.0
 x61_v3_t1 teammin_t1 -1.0
 x61_v3_t1 slots_t1 -1.0
 x61_v3_t1 window_x61 1.0
 x61_v3_t1 bottleneck_x61 0.5801849487439089
 x62_v3_t1 obj 0.07570994807537694
 x62_v3_t1 one_v3 1.0
 x62_v3_t1 teammax_t1 1.0
 x62_v3_t1 teammin_t1 -1.0
 x62_v3_t1 slots_t1 -1.0
 x62_v3_t1 window_x62 1.0
 x62_v3_t1 bottleneck_x62 0.5570339281746923
 x63_v3_t1 obj 0.08072298923277338
 x63_v3_t1 one_v3 1.0
 x63_v3_t1 teammax_t1 1.0
 x63_v3_t1 teammin_t1 -1.0
 x63_v3_t1 slots_t1 -1.0
 x63_v3_t1 window_x63 1.0
 x63_v3_t1 bottleneck_x63 0.5408471620784875
 x64_v3_t1 obj 0.08422883685647255
 x64_v3_t1 one_v3 1.0
 x64_v3_t1 teammax_t1 1.0
 x64_v3_t1 teammin_t1 -1.0
 x64_v3_t1 slots_t1 -1.0
 x64_v3_t1 window_x64 1.0
 x64_v3_t1 bottleneck_x64 0.5485658396234013
 x65_v3_t1 obj 0.13010190462747173
 x65_v3_t1 one_v3 1.0
 x65_v3_t1 teammax_t1 1.0
 x65_v3_t1 teammin_t1 -1.0
 x65_v3_t1 slots_t1 -1.0
 x65_v3_t1 window_x65 1.0
 x65_v3_t1 bottleneck_x65 0.557798891423741
 x66_v3_t1 obj 0.11155566628936259
 x66_v3_t1 one_v3 1.0
 x66_v3_t1 teammax_t1 1.0
 x66_v3_t1 teammin_t1 -1.0
 x66_v3_t1 slots_t1 -1.0
 x66_v3_t1 window_x66 1.0
 x66_v3_t1 bottleneck_x66 0.624487526267825
 x67_v3_t1 obj 0.07827047218213895
 x67_v3_t1 one_v3 1.0
 x67_v3_t1 teammax_t1 1.0
 x67_v3_t1 teammin_t1 -1.0
 x67_v3_t1 slots_t1 -1.0
 x67_v3_t1 window_x67 1.0
 x67_v3_t1 bottleneck_x67 0.6483311689248558
 x68_v4_t1 obj 0.427196048584019
 x68_v4_t1 one_v4 1.0
 x68_v4_t1 teammax_t1 1.0
 x68_v4_t1 teammin_t1 -1.0
 x68_v4_t1 slots_t1 -1.0
 x68_v4_t1 window_x68 1.0
 x68_v4_t1 bottleneck_x68 0.6174851517593543
 x69_v4_t1 obj 0.427196048584019
 x69_v4_t1 one_v4 1.0
 x69_v4_t1 teammax_t1 1.0
 x69_v4_t1 teammin_t1 -1.0
 x69_v4_t1 slots_t1 -1.0
 x69_v4_t1 window_x69 1.0
 x69_v4_t1 bottleneck_x69 0.6174851517593543
 x70_v4_t1 obj 0.427196048584019
 x70_v4_t1 one_v4 1.0
 x70_v4_t1 teammax_t1 1.0
 x70_v4_t1 teammin_t1 -1.0
 x70_v4_t1 slots_t1 -1.0
 x70_v4_t1 window_x70 1.0
 x70_v4_t1 bottleneck_x70 0.6174851517593543
 x71_v4_t1 obj 0.427196048584019
 x71_v4_t1 one_v4 1.0
 x71_v4_t1 teammax_t1 1.0
 x71_v4_t1 teammin_t1 -1.0
 x71_v4_t1 slots_t1 -1.0
 x71_v4_t1 window_x71 1.0
 x71_v4_t1 bottleneck_x71 0.6174851517593543
 x72_v4_t1 obj 0.427196048584019
 x72_v4_t1 one_v4 1.0
 x72_v4_t1 teammax_t1 1.0
 x72_v4_t1 teammin_t1 -1.0
 x72_v4_t1 slots_t1 -1.0
 x72_v4_t1 window_x72 1.0
 x72_v4_t1 bottleneck_x72 0.6174851517593543
 x73_v4_t1 obj 0.427196048584019
 x73_v4_t1 one_v4 1.0
 x73_v4_t1 teammax_t1 1.0
 x73_v4_t1 teammin_t1 -1.0
 x73_v4_t1 slots_t1 -1.0
 x73_v4_t1 window_x73 1.0
 x73_v4_t1 bottleneck_x73 0.6174851517593543
 x74_v4_t1 obj 0.427196048584019
 x74_v4_t1 one_v4 1.0
 x74_v4_t1 teammax_t1 1.0
 x74_v4_t1 teammin_t1 -1.0
 x74_v4_t1 slots_t1 -1.0
 x74_v4_t1 window_x74 1.0
 x74_v4_t1 bottleneck_x74 0.6174851517593543
 x75_v0_t2 obj 0.07869264456729537
 x75_v0_t2 one_v0 1.0
 x75_v0_t2 teammax_t2 1.0
 x75_v0_t2 teammin_t2 -1.0
 x75_v0_t2 slots_t2 -1.0
 x75_v0_t2 window_x75 1.0
 x75_v0_t2 bottleneck_x75 0.6563671657207039
 x76_v0_t2 obj 0.07519697178186067
 x76_v0_t2 one_v0 1.0
 x76_v0_t2 teammax_t2 1.0
 x76_v0_t2 teammin_t2 -1.0
 x76_v0_t2 slots_t2 -1.0
 x76_v0_t2 window_x76 1.0
 x76_v0_t2 bottleneck_x76 0.8496556839746572
 x77_v0_t2 obj 0.0716167309095829
 x77_v0_t2 one_v0 1.0
 x77_v0_t2 teammax_t2 1.0
 x77_v0_t2 teammin_t2 -1.0
 x77_v0_t2 slots_t2 -1.0
 x77_v0_t2 window_x77 1.0
 x77_v0_t2 bottleneck_x77 0.7465809916575864
 x78_v0_t2 obj 0.08039193881964678
 x78_v0_t2 one_v0 1.0
 x78_v0_t2 teammax_t2 1.0
 x78_v0_t2 teammin_t2 -1.0
 x78_v0_t2 slots_t2 -1.0
 x78_v0_t2 window_x78 1.0
 x78_v0_t2 bottleneck_x78 0.7256627851486502
 x79_v0_t2 obj 0.1233259708000101
 x79_v0_t2 one_v0 1.0
 x79_v0_t2 teammax_t2 1.0
 x79_v0_t2 teammin_t2 -1.0
 x79_v0_t2 slots_t2 -1.0
 x79_v0_t2 window_x79 1.0
 x79_v0_t2 bottleneck_x79 0.6907519016348611
 x80_v0_t2 obj 0.0935106402023835
 x80_v0_t2 one_v0 1.0
 x80_v0_t2 teammax_t2 1.0
 x80_v0_t2 teammin_t2 -1.0
 x80_v0_t2 slots_t2 -1.0
 x80_v0_t2 window_x80 1.0
 x80_v0_t2 bottleneck_x80 0.6610451350126146
 x81_v0_t2 obj 0.08508479480244759
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x81_v0_t2 bottleneck_x81 0.6497784712985141
 x82_v0_t2 obj 0.07764831766172992
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x82_v0_t2 bottleneck_x82 0.6734813057371675
 x83_v0_t2 obj 0.0774634564361639
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x83_v0_t2 bottleneck_x83 0.7129471935320556
 x84_v0_t2 obj 0.07856966010407018
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x84_v0_t2 bottleneck_x84 0.7805044405440912
 x85_v1_t2 obj 0.06991527177858618
 x85_v1_t2 one_v1 1.0
 x85_v1_t2 teammax_t2 1.0
 x85_v1_t2 teammin_t2 -1.0
 x85_v1_t2 slots_t2 -1.0
 x85_v1_t2 window_x85 1.0
 x85_v1_t2 bottleneck_x85 0.49726726486537565
 x86_v1_t2 obj 0.1145718180793132
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x86_v1_t2 bottleneck_x86 0.5855942767926873
 x87_v1_t2 obj 0.08347355997809298
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x87_v1_t2 bottleneck_x87 0.5237142291960202
 x88_v1_t2 obj 0.07582218622324587
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x88_v1_t2 bottleneck_x88 0.5123853288961927
 x89_v1_t2 obj 0.08662405522917561
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x89_v1_t2 bottleneck_x89 0.510345664450443
 x90_v2_t2 obj 0.08955357890617023
 x90_v2_t2 one_v2 1.0
 x90_v2_t2 teammax_t2 1.0
 x90_v2_t2 teammin_t2 -1.0
 x90_v2_t2 slots_t2 -1.0
 x90_v2_t2 window_x90 1.0
 x90_v2_t2 bottleneck_x90 0.762309764647335
 x91_v2_t2 obj 0.09016069124446326
 x91_v2_t2 one_v2 1.0
 x91_v2_t2 teammax_t2 1.0
 x91_v2_t2 teammin_t2 -1.0
 x91_v2_t2 slots_t2 -1.0
 x91_v2_t2 window_x91 1.0
 x91_v2_t2 bottleneck_x91 0.9257836496800448
 x92_v2_t2 obj 0.08243615814159817
 x92_v2_t2 one_v2 1.0
 x92_v2_t2 teammax_t2 1.0
 x92_v2_t2 teammin_t2 -1.0
 x92_v2_t2 slots_t2 -1.0
 x92_v2_t2 window_x92 1.0
 x92_v2_t2 bottleneck_x92 0.8473942975502142
 x93_v2_t2 obj 0.10475921029768662
 x93_v2_t2 one_v2 1.0
 x93_v2_t2 teammax_t2 1.0
 x93_v2_t2 teammin_t2 -1.0
 x93_v2_t2 slots_t2 -1.0
 x93_v2_t2 window_x93 1.0
 x93_v2_t2 bottleneck_x93 0.9069684615476474
 x94_v2_t2 obj 0.09517059688670515
 x94_v2_t2 one_v2 1.0
 x94_v2_t2 teammax_t2 1.0
 x94_v2_t2 teammin_t2 -1.0
 x94_v2_t2 slots_t2 -1.0
 x94_v2_t2 window_x94 1.0
 x94_v2_t2 bottleneck_x94 0.8215567721271975
 x95_v2_t2 obj 0.09182449765749476
 x95_v2_t2 one_v2 1.0
 x95_v2_t2 teammax_t2 1.0
 x95_v2_t2 teammin_t2 -1.0
 x95_v2_t2 slots_t2 -1.0
 x95_v2_t2 window_x95 1.0
 x95_v2_t2 bottleneck_x95 0.7830003989549758
 x96_v2_t2 obj 0.08870975014398452
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x96_v2_t2 bottleneck_x96 0.7603924652316834
 x97_v2_t2 obj 0.0884058864998856
 x97_v2_t2 one_v2 1.0
 x97_v2_t2 teammax_t2 1.0
 x97_v2_t2 teammin_t2 -1.0
 x97_v2_t2 slots_t2 -1.0
 x97_v2_t2 window_x97 1.0
 x97_v2_t2 bottleneck_x97 0.7716826431648218
 x98_v2_t2 obj 0.08904034610588177
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x98_v2_t2 bottleneck_x98 0.8338496508362931
 x99_v3_t2 obj 0.09757667495955878
 x99_v3_t2 one_v3 1.0
 x99_v3_t2 teammax_t2 1.0
 x99_v3_t2 teammin_t2 -1.0
 x99_v3_t2 slots_t2 -1.0
 x99_v3_t2 window_x99 1.0
 x99_v3_t2 bottleneck_x99 0.6490387000080087
 x100_v3_t2 obj 0.10019346937798736
 x100_v3_t2 one_v3 1.0
 x100_v3_t2 teammax_t2 1.0
 x100_v3_t2 teammin_t2 -1.0
 x100_v3_t2 slots_t2 -1.0
 x100_v3_t2 window_x100 1.0
 x100_v3_t2 bottleneck_x100 1.0
 x101_v3_t2 obj 0.09816527247127287
 x101_v3_t2 one_v3 1.0
 x101_v3_t2 teammax_t2 1.0
 x101_v3_t2 teammin_t2 -1.0
 x101_v3_t2 slots_t2 -1.0
 x101_v3_t2 window_x101 1.0
 x101_v3_t2 bottleneck_x101 0.8115226335636119
 x102_v3_t2 obj 0.1266310043994434
 x102_v3_t2 one_v3 1.0
 x102_v3_t2 teammax_t2 1.0
 x102_v3_t2 teammin_t2 -1.0
 x102_v3_t2 slots_t2 -1.0
 x102_v3_t2 window_x102 1.0
 x102_v3_t2 bottleneck_x102 0.748240102663405
 x103_v3_t2 obj 0.10855456414464018
 x103_v3_t2 one_v3 1.0
 x103_v3_t2 teammax_t2 1.0
 x103_v3_t2 teammin_t2 -1.0
 x103_v3_t2 slots_t2 -1.0
 x103_v3_t2 window_x103 1.0
 x103_v3_t2 bottleneck_x103 0.6913128401258636
 x104_v3_t2 obj 0.10182707956743786
 x104_v3_t2 one_v3 1.0
 x104_v3_t2 teammax_t2 1.0
 x104_v3_t2 teammin_t2 -1.0
 x104_v3_t2 slots_t2 -1.0
 x104_v3_t2 window_x104 1.0
 x104_v3_t2 bottleneck_x104 0.6633858885706543
 x105_v3_t2 obj 0.09722933634618759
 x105_v3_t2 one_v3 1.0
 x105_v3_t2 teammax_t2 1.0
 x105_v3_t2 teammin_t2 -1.0
 x105_v3_t2 slots_t2 -1.0
 x105_v3_t2 window_x105 1.0
 x105_v3_t2 bottleneck_x105 0.66050695722232
 x106_v3_t2 obj 0.09827582411277229
 x106_v3_t2 one_v3 1.0
 x106_v3_t2 teammax_t2 1.0
 x106_v3_t2 teammin_t2 -1.0
 x106_v3_t2 slots_t2 -1.0
 x106_v3_t2 window_x106 1.0
 x106_v3_t2 bottleneck_x106 0.678022075312203
 x107_v3_t2 obj 0.10043339194518534
 x107_v3_t2 one_v3 1.0
 x107_v3_t2 teammax_t2 1.0
 x107_v3_t2 teammin_t2 -1.0
 x107_v3_t2 slots_t2 -1.0
 x107_v3_t2 window_x107 1.0
 x107_v3_t2 bottleneck_x107 0.7103734855765326
 x108_v4_t2 obj 0.20086501806216137
 x108_v4_t2 one_v4 1.0
 x108_v4_t2 teammax_t2 1.0
 x108_v4_t2 teammin_t2 -1.0
 x108_v4_t2 slots_t2 -1.0
 x108_v4_t2 window_x108 1.0
 x108_v4_t2 bottleneck_x108 0.5801511790735869
 x109_v4_t2 obj 0.1922207140690694
 x109_v4_t2 one_v4 1.0
 x109_v4_t2 teammax_t2 1.0
 x109_v4_t2 teammin_t2 -1.0
 x109_v4_t2 slots_t2 -1.0
 x109_v4_t2 window_x109 1.0
 x109_v4_t2 bottleneck_x109 0.5806391664471153
 x110_v4_t2 obj 0.20271885846453788
 x110_v4_t2 one_v4 1.0
 x110_v4_t2 teammax_t2 1.0
 x110_v4_t2 teammin_t2 -1.0
 x110_v4_t2 slots_t2 -1.0
 x110_v4_t2 window_x110 1.0
 x110_v4_t2 bottleneck_x110 0.5800291287830184
 x111_v4_t2 obj 0.18351803816111992
 x111_v4_t2 one_v4 1.0
 x111_v4_t2 teammax_t2 1.0
 x111_v4_t2 teammin_t2 -1.0
 x111_v4_t2 slots_t2 -1.0
 x111_v4_t2 window_x111 1.0
 x111_v4_t2 bottleneck_x111 0.5812754517034802
 x112_v4_t2 obj 0.09598704897398662
 x112_v4_t2 one_v4 1.0
 x112_v4_t2 teammax_t2 1.0
 x112_v4_t2 teammin_t2 -1.0
 x112_v4_t2 slots_t2 -1.0
 x112_v4_t2 window_x112 1.0
 x112_v4_t2 bottleneck_x112 0.7289389832797298
 x113_v0_t3 obj 0.04535337312463136
 x113_v0_t3 one_v0 1.0
 x113_v0_t3 teammax_t3 1.0
 x113_v0_t3 teammin_t3 -1.0
 x113_v0_t3 slots_t3 -1.0
 x113_v0_t3 window_x113 1.0
 x113_v0_t3 bottleneck_x113 0.4880899519703734
 x114_v0_t3 obj 0.04632616719132122
 x114_v0_t3 one_v0 1.0
 x114_v0_t3 teammax_t3 1.0
 x114_v0_t3 teammin_t3 -1.0
 x114_v0_t3 slots_t3 -1.0
 x114_v0_t3 window_x114 1.0
 x114_v0_t3 bottleneck_x114 0.46780068607448433
 x115_v0_t3 obj 0.05163247084063513
 x115_v0_t3 one_v0 1.0
 x115_v0_t3 teammax_t3 1.0
 x115_v0_t3 teammin_t3 -1.0
 x115_v0_t3 slots_t3 -1.0
 x115_v0_t3 window_x115 1.0
 x115_v0_t3 bottleneck_x115 0.4715478463384923
 x116_v0_t3 obj 0.05855939328228313
 x116_v0_t3 one_v0 1.0
 x116_v0_t3 teammax_t3 1.0
 x116_v0_t3 teammin_t3 -1.0
 x116_v0_t3 slots_t3 -1.0
 x116_v0_t3 window_x116 1.0
 x116_v0_t3 bottleneck_x116 0.4811972312766344
 x117_v0_t3 obj 0.11773305596254137
 x117_v0_t3 one_v0 1.0
 x117_v0_t3 teammax_t3 1.0
 x117_v0_t3 teammin_t3 -1.0
 x117_v0_t3 slots_t3 -1.0
 x117_v0_t3 window_x117 1.0
 x117_v0_t3 bottleneck_x117 0.8493261340390953
 x118_v0_t3 obj 0.04567981699806608
 x118_v0_t3 one_v0 1.0
 x118_v0_t3 teammax_t3 1.0
 x118_v0_t3 teammin_t3 -1.0
 x118_v0_t3 slots_t3 -1.0
 x118_v0_t3 window_x118 1.0
 x118_v0_t3 bottleneck_x118 0.5962275904700305
 x119_v0_t3 obj 0.04485322999169134
 x119_v0_t3 one_v0 1.0
 x119_v0_t3 teammax_t3 1.0
 x119_v0_t3 teammin_t3 -1.0
 x119_v0_t3 slots_t3 -1.0
 x119_v0_t3 window_x119 1.0
 x119_v0_t3 bottleneck_x119 0.5377232625187026
 x120_v1_t3 obj 0.054871564273741284
 x120_v1_t3 one_v1 1.0
 x120_v1_t3 teammax_t3 1.0
 x120_v1_t3 teammin_t3 -1.0
 x120_v1_t3 slots_t3 -1.0
 x120_v1_t3 window_x120 1.0
 x120_v1_t3 bottleneck_x120 0.6907748740700357
 x121_v1_t3 obj 0.08519068345609626
 x121_v1_t3 one_v1 1.0
 x121_v1_t3 teammax_t3 1.0
 x121_v1_t3 teammin_t3 -1.0
 x121_v1_t3 slots_t3 -1.0
 x121_v1_t3 window_x121 1.0
 x121_v1_t3 bottleneck_x121 0.5222147876673889
 x122_v1_t3 obj 0.06008352070857358
 x122_v1_t3 one_v1 1.0
 x122_v1_t3 teammax_t3 1.0
 x122_v1_t3 teammin_t3 -1.0
 x122_v1_t3 slots_t3 -1.0
 x122_v1_t3 window_x122 1.0
 x122_v1_t3 bottleneck_x122 0.6884511570352809
 x123_v1_t3 obj 0.067424924083412
 x123_v1_t3 one_v1 1.0
 x123_v1_t3 teammax_t3 1.0
 x123_v1_t3 teammin_t3 -1.0
 x123_v1_t3 slots_t3 -1.0
 x123_v1_t3 window_x123 1.0
 x123_v1_t3 bottleneck_x123 0.6999496986788103
 x124_v1_t3 obj 0.09338991862616049
 x124_v1_t3 one_v1 1.0
 x124_v1_t3 teammax_t3 1.0
 x124_v1_t3 teammin_t3 -1.0
 x124_v1_t3 slots_t3 -1.0
 x124_v1_t3 window_x124 1.0
 x124_v1_t3 bottleneck_x124 0.7266637848753659
 x125_v1_t3 obj 0.05741572450867151
 x125_v1_t3 one_v1 1.0
 x125_v1_t3 teammax_t3 1.0
 x125_v1_t3 teammin_t3 -1.0
 x125_v1_t3 slots_t3 -1.0
 x125_v1_t3 window_x125 1.0
 x125_v1_t3 bottleneck_x125 0.7574388529842933
 x126_v1_t3 obj 0.055028731511527235
 x126_v1_t3 one_v1 1.0
 x126_v1_t3 teammax_t3 1.0
 x126_v1_t3 teammin_t3 -1.0
 x126_v1_t3 slots_t3 -1.0
 x126_v1_t3 window_x126 1.0
 x126_v1_t3 bottleneck_x126 0.7266899819387763
 x127_v2_t3 obj 0.051451362112825805
 x127_v2_t3 one_v2 1.0
 x127_v2_t3 teammax_t3 1.0
 x127_v2_t3 teammin_t3 -1.0
 x127_v2_t3 slots_t3 -1.0
 x127_v2_t3 window_x127 1.0
 x127_v2_t3 bottleneck_x127 0.5680318577920518
 x128_v2_t3 obj 0.09312644384695451
 x128_v2_t3 one_v2 1.0
 x128_v2_t3 teammax_t3 1.0
 x128_v2_t3 teammin_t3 -1.0
 x128_v2_t3 slots_t3 -1.0
 x128_v2_t3 window_x128 1.0
 x128_v2_t3 bottleneck_x128 0.6800856336231332
 x129_v2_t3 obj 0.05981658496597858
 x129_v2_t3 one_v2 1.0
 x129_v2_t3 teammax_t3 1.0
 x129_v2_t3 teammin_t3 -1.0
 x129_v2_t3 slots_t3 -1.0
 x129_v2_t3 window_x129 1.0
 x129_v2_t3 bottleneck_x129 0.6245176021103995
 x130_v2_t3 obj 0.05457546968863165
 x130_v2_t3 one_v2 1.0
 x130_v2_t3 teammax_t3 1.0
 x130_v2_t3 teammin_t3 -1.0
 x130_v2_t3 slots_t3 -1.0
 x130_v2_t3 window_x130 1.0
 x130_v2_t3 bottleneck_x130 0.5969816286197809
 x131_v2_t3 obj 0.05258226546735163
 x131_v2_t3 one_v2 1.0
 x131_v2_t3 teammax_t3 1.0
 x131_v2_t3 teammin_t3 -1.0
 x131_v2_t3 slots_t3 -1.0
 x131_v2_t3 window_x131 1.0
 x131_v2_t3 bottleneck_x131 0.5806722169744429
 x132_v2_t3 obj 0.05177763795343966
 x132_v2_t3 one_v2 1.0
 x132_v2_t3 teammax_t3 1.0
 x132_v2_t3 teammin_t3 -1.0
 x132_v2_t3 slots_t3 -1.0
 x132_v2_t3 window_x132 1.0
 x132_v2_t3 bottleneck_x132 0.5738112898508189
 x133_v2_t3 obj 0.052673737654629356
 x133_v2_t3 one_v2 1.0
 x133_v2_t3 teammax_t3 1.0
 x133_v2_t3 teammin_t3 -1.0
 x133_v2_t3 slots_t3 -1.0
 x133_v2_t3 window_x133 1.0
 x133_v2_t3 bottleneck_x133 0.5935561616559569
 x134_v2_t3 obj 0.05694114822364419
 x134_v2_t3 one_v2 1.0
 x134_v2_t3 teammax_t3 1.0
 x134_v2_t3 teammin_t3 -1.0
 x134_v2_t3 slots_t3 -1.0
 x134_v2_t3 window_x134 1.0
 x134_v2_t3 bottleneck_x134 0.6630169786750449
 x135_v3_t3 obj 0.058118943879143826
 x135_v3_t3 one_v3 1.0
 x135_v3_t3 teammax_t3 1.0
 x135_v3_t3 teammin_t3 -1.0
 x135_v3_t3 slots_t3 -1.0
 x135_v3_t3 window_x135 1.0
 x135_v3_t3 bottleneck_x135 0.5635092443458856
 x136_v3_t3 obj 0.0589686643264082
 x136_v3_t3 one_v3 1.0
 x136_v3_t3 teammax_t3 1.0
 x136_v3_t3 teammin_t3 -1.0
 x136_v3_t3 slots_t3 -1.0
 x136_v3_t3 window_x136 1.0
 x136_v3_t3 bottleneck_x136 0.5472215746909588
 x137_v3_t3 obj 0.058276734951659324
 x137_v3_t3 one_v3 1.0
 x137_v3_t3 teammax_t3 1.0
 x137_v3_t3 teammin_t3 -1.0
 x137_v3_t3 slots_t3 -1.0
 x137_v3_t3 window_x137 1.0
 x137_v3_t3 bottleneck_x137 0.6278514659994938
 x138_v3_t3 obj 0.05743371143094295
 x138_v3_t3 one_v3 1.0
 x138_v3_t3 teammax_t3 1.0
 x138_v3_t3 teammin_t3 -1.0
 x138_v3_t3 slots_t3 -1.0
 x138_v3_t3 window_x138 1.0
 x138_v3_t3 bottleneck_x138 0.5890390568296973
 x139_v3_t3 obj 0.06011872055474281
 x139_v3_t3 one_v3 1.0
 x139_v3_t3 teammax_t3 1.0
 x139_v3_t3 teammin_t3 -1.0
 x139_v3_t3 slots_t3 -1.0
 x139_v3_t3 window_x139 1.0
 x139_v3_t3 bottleneck_x139 0.5568703410452496
 x140_v3_t3 obj 0.06656820994350399
 x140_v3_t3 one_v3 1.0
 x140_v3_t3 teammax_t3 1.0
 x140_v3_t3 teammin_t3 -1.0
 x140_v3_t3 slots_t3 -1.0
 x140_v3_t3 window_x140 1.0
 x140_v3_t3 bottleneck_x140 0.5769425067373982
 x141_v3_t3 obj 0.07920153887580611
 x141_v3_t3 one_v3 1.0
 x141_v3_t3 teammax_t3 1.0
 x141_v3_t3 teammin_t3 -1.0
 x141_v3_t3 slots_t3 -1.0
 x141_v3_t3 window_x141 1.0
 x141_v3_t3 bottleneck_x141 0.6141855831421882
 x142_v3_t3 obj 0.13770101749773786
 x142_v3_t3 one_v3 1.0
 x142_v3_t3 teammax_t3 1.0
 x142_v3_t3 teammin_t3 -1.0
 x142_v3_t3 slots_t3 -1.0
 x142_v3_t3 window_x142 1.0
 x142_v3_t3 bottleneck_x142 0.7144701545807485
 x143_v3_t3 obj 0.06348739714698749
 x143_v3_t3 one_v3 1.0
 x143_v3_t3 teammax_t3 1.0
 x143_v3_t3 teammin_t3 -1.0
 x143_v3_t3 slots_t3 -1.0
 x143_v3_t3 window_x143 1.0
 x143_v3_t3 bottleneck_x143 0.7068945949016976
 x144_v4_t3 obj 0.10199843540349048
 x144_v4_t3 one_v4 1.0
 x144_v4_t3 teammax_t3 1.0
 x144_v4_t3 teammin_t3 -1.0
 x144_v4_t3 slots_t3 -1.0
 x144_v4_t3 window_x144 1.0
 x144_v4_t3 bottleneck_x144 0.6666618626994736
 x145_v4_t3 obj 0.289506826424624
 x145_v4_t3 one_v4 1.0
 x145_v4_t3 teammax_t3 1.0
 x145_v4_t3 teammin_t3 -1.0
 x145_v4_t3 slots_t3 -1.0
 x145_v4_t3 window_x145 1.0
 x145_v4_t3 bottleneck_x145 0.6028225243436307
 x146_v4_t3 obj 0.1019545579065991
 x146_v4_t3 one_v4 1.0
 x146_v4_t3 teammax_t3 1.0
 x146_v4_t3 teammin_t3 -1.0
 x146_v4_t3 slots_t3 -1.0
 x146_v4_t3 window_x146 1.0
 x146_v4_t3 bottleneck_x146 0.6665843937786787
 x147_v4_t3 obj 0.10216816996133145
 x147_v4_t3 one_v4 1.0
 x147_v4_t3 teammax_t3 1.0
 x147_v4_t3 teammin_t3 -1.0
 x147_v4_t3 slots_t3 -1.0
 x147_v4_t3 window_x147 1.0
 x147_v4_t3 bottleneck_x147 0.6664082550753389
 x148_v4_t3 obj 0.10483600407500132
 x148_v4_t3 one_v4 1.0
 x148_v4_t3 teammax_t3 1.0
 x148_v4_t3 teammin_t3 -1.0
 x148_v4_t3 slots_t3 -1.0
 x148_v4_t3 window_x148 1.0
 x148_v4_t3 bottleneck_x148 0.6651641688161974
 x149_v4_t3 obj 0.1027826235321113
 x149_v4_t3 one_v4 1.0
 x149_v4_t3 teammax_t3 1.0
 x149_v4_t3 teammin_t3 -1.0
 x149_v4_t3 slots_t3 -1.0
 x149_v4_t3 window_x149 1.0
 x149_v4_t3 bottleneck_x149 0.6664905445150903
 x150_v4_t3 obj 0.10239984214971588
 x150_v4_t3 one_v4 1.0
 x150_v4_t3 teammax_t3 1.0
 x150_v4_t3 teammin_t3 -1.0
 x150_v4_t3 slots_t3 -1.0
 x150_v4_t3 window_x150 1.0
 x150_v4_t3 bottleneck_x150 0.6666234726868182
 x151_v0_t0 obj 0.10734315377820372
 x151_v0_t0 one_v0 1.0
 x151_v0_t0 teammax_t0 1.0
 x151_v0_t0 teammin_t0 -1.0
 x151_v0_t0 slots_t0 -1.0
 x151_v0_t0 window_x151 1.0
 x151_v0_t0 bottleneck_x151 0.6873355677490548
 x152_v0_t0 obj 0.08350069255689982
 x152_v0_t0 one_v0 1.0
 x152_v0_t0 teammax_t0 1.0
 x152_v0_t0 teammin_t0 -1.0
 x152_v0_t0 slots_t0 -1.0
 x152_v0_t0 window_x152 1.0
 x152_v0_t0 bottleneck_x152 0.726977881183482
 x153_v0_t0 obj 0.10787780554755827
 x153_v0_t0 one_v0 1.0
 x153_v0_t0 teammax_t0 1.0
 x153_v0_t0 teammin_t0 -1.0
 x153_v0_t0 slots_t0 -1.0
 x153_v0_t0 window_x153 1.0
 x153_v0_t0 bottleneck_x153 0.7715005710447235
 x154_v0_t0 obj 0.064644380370832
 x154_v0_t0 one_v0 1.0
 x154_v0_t0 teammax_t0 1.0
 x154_v0_t0 teammin_t0 -1.0
 x154_v0_t0 slots_t0 -1.0
 x154_v0_t0 window_x154 1.0
 x154_v0_t0 bottleneck_x154 0.822995150621662
 x155_v0_t0 obj 0.08403534432625438
 x155_v0_t0 one_v0 1.0
 x155_v0_t0 teammax_t0 1.0
 x155_v0_t0 teammin_t0 -1.0
 x155_v0_t0 slots_t0 -1.0
 x155_v0_t0 window_x155 1.0
 x155_v0_t0 bottleneck_x155 0.8111428844791508
 x156_v1_t0 obj 0.16270926032051486
 x156_v1_t0 one_v1 1.0
 x156_v1_t0 teammax_t0 1.0
 x156_v1_t0 teammin_t0 -1.0
 x156_v1_t0 slots_t0 -1.0
 x156_v1_t0 window_x156 1.0
 x156_v1_t0 bottleneck_x156 0.8306908149341812
 x157_v1_t0 obj 0.16394487430328186
 x157_v1_t0 one_v1 1.0
 x157_v1_t0 teammax_t0 1.0
 x157_v1_t0 teammin_t0 -1.0
 x157_v1_t0 slots_t0 -1.0
 x157_v1_t0 window_x157 1.0
 x157_v1_t0 bottleneck_x157 0.8337026915389335
 x158_v1_t0 obj 0.1388660686784054
 x158_v1_t0 one_v1 1.0
 x158_v1_t0 teammax_t0 1.0
 x158_v1_t0 teammin_t0 -1.0
 x158_v1_t0 slots_t0 -1.0
 x158_v1_t0 window_x158 1.0
 x158_v1_t0 bottleneck_x158 0.8680850995566499
 x159_v1_t0 obj 0.1418994493404502
 x159_v1_t0 one_v1 1.0
 x159_v1_t0 teammax_t0 1.0
 x159_v1_t0 teammin_t0 -1.0
 x159_v1_t0 slots_t0 -1.0
 x159_v1_t0 window_x159 1.0
 x159_v1_t0 bottleneck_x159 0.8581059813140522
 x160_v1_t0 obj 0.11395548506554497
 x160_v1_t0 one_v1 1.0
 x160_v1_t0 teammax_t0 1.0
 x160_v1_t0 teammin_t0 -1.0
 x160_v1_t0 slots_t0 -1.0
 x160_v1_t0 window_x160 1.0
 x160_v1_t0 bottleneck_x160 0.9481349363060406
 x161_v2_t0 obj 0.14692572414608515
 x161_v2_t0 one_v2 1.0
 x161_v2_t0 teammax_t0 1.0
 x161_v2_t0 teammin_t0 -1.0
 x161_v2_t0 slots_t0 -1.0
 x161_v2_t0 window_x161 1.0
 x161_v2_t0 bottleneck_x161 0.44702662220400785
 x162_v2_t0 obj 0.12382592539070979
 x162_v2_t0 one_v2 1.0
 x162_v2_t0 teammax_t0 1.0
 x162_v2_t0 teammin_t0 -1.0
 x162_v2_t0 slots_t0 -1.0
 x162_v2_t0 window_x162 1.0
 x162_v2_t0 bottleneck_x162 0.7942888269447717
 x163_v2_t0 obj 0.12397614982686835
 x163_v2_t0 one_v2 1.0
 x163_v2_t0 teammax_t0 1.0
 x163_v2_t0 teammin_t0 -1.0
 x163_v2_t0 slots_t0 -1.0
 x163_v2_t0 window_x163 1.0
 x163_v2_t0 bottleneck_x163 0.8074454650879381
 x164_v2_t0 obj 0.09610579201817601
 x164_v2_t0 one_v2 1.0
 x164_v2_t0 teammax_t0 1.0
 x164_v2_t0 teammin_t0 -1.0
 x164_v2_t0 slots_t0 -1.0
 x164_v2_t0 window_x164 1.0
 x164_v2_t0 bottleneck_x164 0.8316831115672404
 x165_v2_t0 obj 0.09625601645433454
 x165_v2_t0 one_v2 1.0
 x165_v2_t0 teammax_t0 1.0
 x165_v2_t0 teammin_t0 -1.0
 x165_v2_t0 slots_t0 -1.0
 x165_v2_t0 window_x165 1.0
 x165_v2_t0 bottleneck_x165 0.8448397497104069
 x166_v3_t0 obj 0.4922201653464337
 x166_v3_t0 one_v3 1.0
 x166_v3_t0 teammax_t0 1.0
 x166_v3_t0 teammin_t0 -1.0
 x166_v3_t0 slots_t0 -1.0
 x166_v3_t0 window_x166 1.0
 x166_v3_t0 bottleneck_x166 0.4461316174247382
 x167_v3_t0 obj 0.13711264438874105
 x167_v3_t0 one_v3 1.0
 x167_v3_t0 teammax_t0 1.0
 x167_v3_t0 teammin_t0 -1.0
 x167_v3_t0 slots_t0 -1.0
 x167_v3_t0 window_x167 1.0
 x167_v3_t0 bottleneck_x167 0.7397849221452102
 x168_v3_t0 obj 0.13711264438874105
 x168_v3_t0 one_v3 1.0
 x168_v3_t0 teammax_t0 1.0
 x168_v3_t0 teammin_t0 -1.0
 x168_v3_t0 slots_t0 -1.0
 x168_v3_t0 window_x168 1.0
 x168_v3_t0 bottleneck_x168 0.7397849221452102
 x169_v3_t0 obj 0.10643534503208454
 x169_v3_t0 one_v3 1.0
 x169_v3_t0 teammax_t0 1.0
 x169_v3_t0 teammin_t0 -1.0
 x169_v3_t0 slots_t0 -1.0
 x169_v3_t0 window_x169 1.0
 x169_v3_t0 bottleneck_x169 0.7805653827020802
 x170_v3_t0 obj 0.10645437714155226
 x170_v3_t0 one_v3 1.0
 x170_v3_t0 teammax_t0 1.0
 x170_v3_t0 teammin_t0 -1.0
 x170_v3_t0 slots_t0 -1.0
 x170_v3_t0 window_x170 1.0
 x170_v3_t0 bottleneck_x170 0.7825283551591218
 x171_v4_t0 obj 0.13308585636914733
 x171_v4_t0 one_v4 1.0
 x171_v4_t0 teammax_t0 1.0
 x171_v4_t0 teammin_t0 -1.0
 x171_v4_t0 slots_t0 -1.0
 x171_v4_t0 window_x171 1.0
 x171_v4_t0 bottleneck_x171 0.9000210174004207
 x172_v4_t0 obj 0.13116895036751677
 x172_v4_t0 one_v4 1.0
 x172_v4_t0 teammax_t0 1.0
 x172_v4_t0 teammin_t0 -1.0
 x172_v4_t0 slots_t0 -1.0
 x172_v4_t0 window_x172 1.0
 x172_v4_t0 bottleneck_x172 0.8256306189219317
 x173_v4_t0 obj 0.1962399251152106
 x173_v4_t0 one_v4 1.0
 x173_v4_t0 teammax_t0 1.0
 x173_v4_t0 teammin_t0 -1.0
 x173_v4_t0 slots_t0 -1.0
 x173_v4_t0 window_x173 1.0
 x173_v4_t0 bottleneck_x173 0.9373803531114613
 x174_v4_t0 obj 0.5433483231929433
 x174_v4_t0 one_v4 1.0
 x174_v4_t0 teammax_t0 1.0
 x174_v4_t0 teammin_t0 -1.0
 x174_v4_t0 slots_t0 -1.0
 x174_v4_t0 window_x174 1.0
 x174_v4_t0 bottleneck_x174 0.9387489002182661
 x175_v4_t0 obj 0.1685197917426768
 x175_v4_t0 one_v4 1.0
 x175_v4_t0 teammax_t0 1.0
 x175_v4_t0 teammin_t0 -1.0
 x175_v4_t0 slots_t0 -1.0
 x175_v4_t0 window_x175 1.0
 x175_v4_t0 bottleneck_x175 0.9747746377339298
 x176_v0_t1 obj 0.04585167634826785
 x176_v0_t1 one_v0 1.0
 x176_v0_t1 teammax_t1 1.0
 x176_v0_t1 teammin_t1 -1.0
 x176_v0_t1 slots_t1 -1.0
 x176_v0_t1 window_x176 1.0
 x176_v0_t1 bottleneck_x176 0.6605322417981804
 x177_v0_t1 obj 0.04474691202180814
 x177_v0_t1 one_v0 1.0
 x177_v0_t1 teammax_t1 1.0
 x177_v0_t1 teammin_t1 -1.0
 x177_v0_t1 slots_t1 -1.0
 x177_v0_t1 window_x177 1.0
 x177_v0_t1 bottleneck_x177 0.6847768298059297
 x178_v0_t1 obj 0.04638632811762243
 x178_v0_t1 one_v0 1.0
 x178_v0_t1 teammax_t1 1.0
 x178_v0_t1 teammin_t1 -1.0
 x178_v0_t1 slots_t1 -1.0
 x178_v0_t1 window_x178 1.0
 x178_v0_t1 bottleneck_x178 0.7446972450938492
 x179_v0_t1 obj 0.04454767636051311
 x179_v0_t1 one_v0 1.0
 x179_v0_t1 teammax_t1 1.0
 x179_v0_t1 teammin_t1 -1.0
 x179_v0_t1 slots_t1 -1.0
 x179_v0_t1 window_x179 1.0
 x179_v0_t1 bottleneck_x179 0.7562648344081856
 x180_v0_t1 obj 0.046696888297167456
 x180_v0_t1 one_v0 1.0
 x180_v0_t1 teammax_t1 1.0
 x180_v0_t1 teammin_t1 -1.0
 x180_v0_t1 slots_t1 -1.0
 x180_v0_t1 window_x180 1.0
 x180_v0_t1 bottleneck_x180 0.7658268907873416
 x181_v1_t1 obj 0.10174361213702704
 x181_v1_t1 one_v1 1.0
 x181_v1_t1 teammax_t1 1.0
 x181_v1_t1 teammin_t1 -1.0
 x181_v1_t1 slots_t1 -1.0
 x181_v1_t1 window_x181 1.0
 x181_v1_t1 bottleneck_x181 0.8016394601713481
 x182_v1_t1 obj 0.10297922611979406
 x182_v1_t1 one_v1 1.0
 x182_v1_t1 teammax_t1 1.0
 x182_v1_t1 teammin_t1 -1.0
 x182_v1_t1 slots_t1 -1.0
 x182_v1_t1 window_x182 1.0
 x182_v1_t1 bottleneck_x182 0.8046513367761006
 x183_v1_t1 obj 0.10065429905988844
 x183_v1_t1 one_v1 1.0
 x183_v1_t1 teammax_t1 1.0
 x183_v1_t1 teammin_t1 -1.0
 x183_v1_t1 slots_t1 -1.0
 x183_v1_t1 window_x183 1.0
 x183_v1_t1 bottleneck_x183 0.8258840481790974
 x184_v1_t1 obj 0.10188991304265543
 x184_v1_t1 one_v1 1.0
 x184_v1_t1 teammax_t1 1.0
 x184_v1_t1 teammin_t1 -1.0
 x184_v1_t1 slots_t1 -1.0
 x184_v1_t1 window_x184 1.0
 x184_v1_t1 bottleneck_x184 0.8288959247838498
 x185_v1_t1 obj 0.053495784815471153
 x185_v1_t1 one_v1 1.0
 x185_v1_t1 teammax_t1 1.0
 x185_v1_t1 teammin_t1 -1.0
 x185_v1_t1 slots_t1 -1.0
 x185_v1_t1 window_x185 1.0
 x185_v1_t1 bottleneck_x185 0.9238979807678094
 x186_v2_t1 obj 0.052947163681451574
 x186_v2_t1 one_v2 1.0
 x186_v2_t1 teammax_t1 1.0
 x186_v2_t1 teammin_t1 -1.0
 x186_v2_t1 slots_t1 -1.0
 x186_v2_t1 window_x186 1.0
 x186_v2_t1 bottleneck_x186 0.7652374721819386
 x187_v2_t1 obj 0.053097388117610125
 x187_v2_t1 one_v2 1.0
 x187_v2_t1 teammax_t1 1.0
 x187_v2_t1 teammin_t1 -1.0
 x187_v2_t1 slots_t1 -1.0
 x187_v2_t1 window_x187 1.0
 x187_v2_t1 bottleneck_x187 0.7783941103251052
 x188_v2_t1 obj 0.05168072652672946
 x188_v2_t1 one_v2 1.0
 x188_v2_t1 teammax_t1 1.0
 x188_v2_t1 teammin_t1 -1.0
 x188_v2_t1 slots_t1 -1.0
 x188_v2_t1 window_x188 1.0
 x188_v2_t1 bottleneck_x188 0.7894820601896879
 x189_v2_t1 obj 0.05183095096288801
 x189_v2_t1 one_v2 1.0
 x189_v2_t1 teammax_t1 1.0
 x189_v2_t1 teammin_t1 -1.0
 x189_v2_t1 slots_t1 -1.0
 x189_v2_t1 window_x189 1.0
 x189_v2_t1 bottleneck_x189 0.8026386983328545
 x190_v2_t1 obj 0.053863792236671273
 x190_v2_t1 one_v2 1.0
 x190_v2_t1 teammax_t1 1.0
 x190_v2_t1 teammin_t1 -1.0
 x190_v2_t1 slots_t1 -1.0
 x190_v2_t1 window_x190 1.0
 x190_v2_t1 bottleneck_x190 0.8410826758105712
 x191_v3_t1 obj 0.058176151528292676
 x191_v3_t1 one_v3 1.0
 x191_v3_t1 teammax_t1 1.0
 x191_v3_t1 teammin_t1 -1.0
 x191_v3_t1 slots_t1 -1.0
 x191_v3_t1 window_x191 1.0
 x191_v3_t1 bottleneck_x191 0.7141197433167785
 x192_v3_t1 obj 0.05819518363776039
 x192_v3_t1 one_v3 1.0
 x192_v3_t1 teammax_t1 1.0
 x192_v3_t1 teammin_t1 -1.0
 x192_v3_t1 slots_t1 -1.0
 x192_v3_t1 window_x192 1.0
 x192_v3_t1 bottleneck_x192 0.7160827157738201
 x193_v3_t1 obj 0.05676004452801249
 x193_v3_t1 one_v3 1.0
 x193_v3_t1 teammax_t1 1.0
 x193_v3_t1 teammin_t1 -1.0
 x193_v3_t1 slots_t1 -1.0
 x193_v3_t1 window_x193 1.0
 x193_v3_t1 bottleneck_x193 0.7383643313245278
 x194_v3_t1 obj 0.056779076637480205
 x194_v3_t1 one_v3 1.0
 x194_v3_t1 teammax_t1 1.0
 x194_v3_t1 teammin_t1 -1.0
 x194_v3_t1 slots_t1 -1.0
 x194_v3_t1 window_x194 1.0
 x194_v3_t1 bottleneck_x194 0.7403273037815694
 x195_v3_t1 obj 0.05785730175020684
 x195_v3_t1 one_v3 1.0
 x195_v3_t1 teammax_t1 1.0
 x195_v3_t1 teammin_t1 -1.0
 x195_v3_t1 slots_t1 -1.0
 x195_v3_t1 window_x195 1.0
 x195_v3_t1 bottleneck_x195 0.7107335673823771
 x196_v4_t1 obj 0.427196048584019
 x196_v4_t1 one_v4 1.0
 x196_v4_t1 teammax_t1 1.0
 x196_v4_t1 teammin_t1 -1.0
 x196_v4_t1 slots_t1 -1.0
 x196_v4_t1 window_x196 1.0
 x196_v4_t1 bottleneck_x196 0.6174851517593543
 x197_v4_t1 obj 0.427196048584019
 x197_v4_t1 one_v4 1.0
 x197_v4_t1 teammax_t1 1.0
 x197_v4_t1 teammin_t1 -1.0
 x197_v4_t1 slots_t1 -1.0
 x197_v4_t1 window_x197 1.0
 x197_v4_t1 bottleneck_x197 0.6174851517593543
 x198_v4_t1 obj 0.427196048584019
 x198_v4_t1 one_v4 1.0
 x198_v4_t1 teammax_t1 1.0
 x198_v4_t1 teammin_t1 -1.0
 x198_v4_t1 slots_t1 -1.0
 x198_v4_t1 window_x198 1.0
 x198_v4_t1 bottleneck_x198 0.6174851517593543
 x199_v4_t1 obj 0.427196048584019
 x199_v4_t1 one_v4 1.0
 x199_v4_t1 teammax_t1 1.0
 x199_v4_t1 teammin_t1 -1.0
 x199_v4_t1 slots_t1 -1.0
 x199_v4_t1 window_x199 1.0
 x199_v4_t1 bottleneck_x199 0.6174851517593543
 x200_v4_t1 obj 0.427196048584019
 x200_v4_t1 one_v4 1.0
 x200_v4_t1 teammax_t1 1.0
 x200_v4_t1 teammin_t1 -1.0
 x200_v4_t1 slots_t1 -1.0
 x200_v4_t1 window_x200 1.0
 x200_v4_t1 bottleneck_x200 0.6174851517593543
 x201_v0_t2 obj 0.07862172584789008
 x201_v0_t2 one_v0 1.0
 x201_v0_t2 teammax_t2 1.0
 x201_v0_t2 teammin_t2 -1.0
 x201_v0_t2 slots_t2 -1.0
 x201_v0_t2 window_x201 1.0
 x201_v0_t2 bottleneck_x201 0.8452355842956655
 x202_v0_t2 obj 0.07860559185720202
 x202_v0_t2 one_v0 1.0
 x202_v0_t2 teammax_t2 1.0
 x202_v0_t2 teammin_t2 -1.0
 x202_v0_t2 slots_t2 -1.0
 x202_v0_t2 window_x202 1.0
 x202_v0_t2 bottleneck_x202 0.851997561872461
 x203_v0_t2 obj 0.07865742919332498
 x203_v0_t2 one_v0 1.0
 x203_v0_t2 teammax_t2 1.0
 x203_v0_t2 teammin_t2 -1.0
 x203_v0_t2 slots_t2 -1.0
 x203_v0_t2 window_x203 1.0
 x203_v0_t2 bottleneck_x203 0.8569416915818765
 x204_v0_t2 obj 0.07956755679150317
 x204_v0_t2 one_v0 1.0
 x204_v0_t2 teammax_t2 1.0
 x204_v0_t2 teammin_t2 -1.0
 x204_v0_t2 slots_t2 -1.0
 x204_v0_t2 window_x204 1.0
 x204_v0_t2 bottleneck_x204 0.8589338540965645
 x205_v0_t2 obj 0.07955142280081509
 x205_v0_t2 one_v0 1.0
 x205_v0_t2 teammax_t2 1.0
 x205_v0_t2 teammin_t2 -1.0
 x205_v0_t2 slots_t2 -1.0
 x205_v0_t2 window_x205 1.0
 x205_v0_t2 bottleneck_x205 0.86569583167336
 x206_v1_t2 obj 0.07540952206429909
 x206_v1_t2 one_v1 1.0
 x206_v1_t2 teammax_t2 1.0
 x206_v1_t2 teammin_t2 -1.0
 x206_v1_t2 slots_t2 -1.0
 x206_v1_t2 window_x206 1.0
 x206_v1_t2 bottleneck_x206 0.5434528810150738
 x207_v1_t2 obj 0.07664513604706606
 x207_v1_t2 one_v1 1.0
 x207_v1_t2 teammax_t2 1.0
 x207_v1_t2 teammin_t2 -1.0
 x207_v1_t2 slots_t2 -1.0
 x207_v1_t2 window_x207 1.0
 x207_v1_t2 bottleneck_x207 0.5464647576198262
 x208_v1_t2 obj 0.07634212460310638
 x208_v1_t2 one_v1 1.0
 x208_v1_t2 teammax_t2 1.0
 x208_v1_t2 teammin_t2 -1.0
 x208_v1_t2 slots_t2 -1.0
 x208_v1_t2 window_x208 1.0
 x208_v1_t2 bottleneck_x208 0.5571511508159727
 x209_v1_t2 obj 0.07757773858587333
 x209_v1_t2 one_v1 1.0
 x209_v1_t2 teammax_t2 1.0
 x209_v1_t2 teammin_t2 -1.0
 x209_v1_t2 slots_t2 -1.0
 x209_v1_t2 window_x209 1.0
 x209_v1_t2 bottleneck_x209 0.560163027420725
 x210_v1_t2 obj 0.07807337519611313
 x210_v1_t2 one_v1 1.0
 x210_v1_t2 teammax_t2 1.0
 x210_v1_t2 teammin_t2 -1.0
 x210_v1_t2 slots_t2 -1.0
 x210_v1_t2 window_x210 1.0
 x210_v1_t2 bottleneck_x210 0.6026601915124062
 x211_v2_t2 obj 0.08890943032406824
 x211_v2_t2 one_v2 1.0
 x211_v2_t2 teammax_t2 1.0
 x211_v2_t2 teammin_t2 -1.0
 x211_v2_t2 slots_t2 -1.0
 x211_v2_t2 window_x211 1.0
 x211_v2_t2 bottleneck_x211 0.8231437658495175
 x212_v2_t2 obj 0.0899936755521125
 x212_v2_t2 one_v2 1.0
 x212_v2_t2 teammax_t2 1.0
 x212_v2_t2 teammin_t2 -1.0
 x212_v2_t2 slots_t2 -1.0
 x212_v2_t2 window_x212 1.0
 x212_v2_t2 bottleneck_x212 0.8368420356504166
 x213_v2_t2 obj 0.08967565805228392
 x213_v2_t2 one_v2 1.0
 x213_v2_t2 teammax_t2 1.0
 x213_v2_t2 teammin_t2 -1.0
 x213_v2_t2 slots_t2 -1.0
 x213_v2_t2 window_x213 1.0
 x213_v2_t2 bottleneck_x213 0.8645647814102245
 x214_v2_t2 obj 0.08986649889916723
 x214_v2_t2 one_v2 1.0
 x214_v2_t2 teammax_t2 1.0
 x214_v2_t2 teammin_t2 -1.0
 x214_v2_t2 slots_t2 -1.0
 x214_v2_t2 window_x214 1.0
 x214_v2_t2 bottleneck_x214 0.8768984398614693
 x215_v2_t2 obj 0.09075990328032818
 x215_v2_t2 one_v2 1.0
 x215_v2_t2 teammax_t2 1.0
 x215_v2_t2 teammin_t2 -1.0
 x215_v2_t2 slots_t2 -1.0
 x215_v2_t2 window_x215 1.0
 x215_v2_t2 bottleneck_x215 0.8782630512111235
 x216_v3_t2 obj 0.0979632454199772
 x216_v3_t2 one_v3 1.0
 x216_v3_t2 teammax_t2 1.0
 x216_v3_t2 teammin_t2 -1.0
 x216_v3_t2 slots_t2 -1.0
 x216_v3_t2 window_x216 1.0
 x216_v3_t2 bottleneck_x216 0.7035525745640135
 x217_v3_t2 obj 0.0979632454199772
 x217_v3_t2 one_v3 1.0
 x217_v3_t2 teammax_t2 1.0
 x217_v3_t2 teammin_t2 -1.0
 x217_v3_t2 slots_t2 -1.0
 x217_v3_t2 window_x217 1.0
 x217_v3_t2 bottleneck_x217 0.7035525745640135
 x218_v3_t2 obj 0.0979632454199772
 x218_v3_t2 one_v3 1.0
 x218_v3_t2 teammax_t2 1.0
 x218_v3_t2 teammin_t2 -1.0
 x218_v3_t2 slots_t2 -1.0
 x218_v3_t2 window_x218 1.0
 x218_v3_t2 bottleneck_x218 0.7035525745640135
 x219_v3_t2 obj 0.0979632454199772
 x219_v3_t2 one_v3 1.0
 x219_v3_t2 teammax_t2 1.0
 x219_v3_t2 teammin_t2 -1.0
 x219_v3_t2 slots_t2 -1.0
 x219_v3_t2 window_x219 1.0
 x219_v3_t2 bottleneck_x219 0.7035525745640135
 x220_v3_t2 obj 0.0979632454199772
 x220_v3_t2 one_v3 1.0
 x220_v3_t2 teammax_t2 1.0
 x220_v3_t2 teammin_t2 -1.0
 x220_v3_t2 slots_t2 -1.0
 x220_v3_t2 window_x220 1.0
 x220_v3_t2 bottleneck_x220 0.7035525745640135
 x221_v4_t2 obj 0.3090284063759954
 x221_v4_t2 one_v4 1.0
 x221_v4_t2 teammax_t2 1.0
 x221_v4_t2 teammin_t2 -1.0
 x221_v4_t2 slots_t2 -1.0
 x221_v4_t2 window_x221 1.0
 x221_v4_t2 bottleneck_x221 0.6380302377180848
 x222_v4_t2 obj 0.3090284063759954
 x222_v4_t2 one_v4 1.0
 x222_v4_t2 teammax_t2 1.0
 x222_v4_t2 teammin_t2 -1.0
 x222_v4_t2 slots_t2 -1.0
 x222_v4_t2 window_x222 1.0
 x222_v4_t2 bottleneck_x222 0.6380302377180848
 x223_v4_t2 obj 0.3090284063759954
 x223_v4_t2 one_v4 1.0
 x223_v4_t2 teammax_t2 1.0
 x223_v4_t2 teammin_t2 -1.0
 x223_v4_t2 slots_t2 -1.0
 x223_v4_t2 window_x223 1.0
 x223_v4_t2 bottleneck_x223 0.6380302377180848
 x224_v4_t2 obj 0.3090284063759954
 x224_v4_t2 one_v4 1.0
 x224_v4_t2 teammax_t2 1.0
 x224_v4_t2 teammin_t2 -1.0
 x224_v4_t2 slots_t2 -1.0
 x224_v4_t2 window_x224 1.0
 x224_v4_t2 bottleneck_x224 0.6380302377180848
 x225_v4_t2 obj 0.3090284063759954
 x225_v4_t2 one_v4 1.0
 x225_v4_t2 teammax_t2 1.0
 x225_v4_t2 teammin_t2 -1.0
 x225_v4_t2 slots_t2 -1.0
 x225_v4_t2 window_x225 1.0
 x225_v4_t2 bottleneck_x225 0.6380302377180848
 x226_v0_t3 obj 0.04026239368499571
 x226_v0_t3 one_v0 1.0
 x226_v0_t3 teammax_t3 1.0
 x226_v0_t3 teammin_t3 -1.0
 x226_v0_t3 slots_t3 -1.0
 x226_v0_t3 window_x226 1.0
 x226_v0_t3 bottleneck_x226 0.5743595315561291
 x227_v0_t3 obj 0.042500786316473756
 x227_v0_t3 one_v0 1.0
 x227_v0_t3 teammax_t3 1.0
 x227_v0_t3 teammin_t3 -1.0
 x227_v0_t3 slots_t3 -1.0
 x227_v0_t3 window_x227 1.0
 x227_v0_t3 bottleneck_x227 0.6347020276168404
 x228_v0_t3 obj 0.04079704545435028
 x228_v0_t3 one_v0 1.0
 x228_v0_t3 teammax_t3 1.0
 x228_v0_t3 teammin_t3 -1.0
 x228_v0_t3 slots_t3 -1.0
 x228_v0_t3 window_x228 1.0
 x228_v0_t3 bottleneck_x228 0.6585245348517978
 x229_v0_t3 obj 0.04110760563389532
 x229_v0_t3 one_v0 1.0
 x229_v0_t3 teammax_t3 1.0
 x229_v0_t3 teammin_t3 -1.0
 x229_v0_t3 slots_t3 -1.0
 x229_v0_t3 window_x229 1.0
 x229_v0_t3 bottleneck_x229 0.6796541805452903
 x230_v0_t3 obj 0.043035438085828326
 x230_v0_t3 one_v0 1.0
 x230_v0_t3 teammax_t3 1.0
 x230_v0_t3 teammin_t3 -1.0
 x230_v0_t3 slots_t3 -1.0
 x230_v0_t3 window_x230 1.0
 x230_v0_t3 bottleneck_x230 0.718867030912509
 x231_v1_t3 obj 0.09060370406337792
 x231_v1_t3 one_v1 1.0
 x231_v1_t3 teammax_t3 1.0
 x231_v1_t3 teammin_t3 -1.0
 x231_v1_t3 slots_t3 -1.0
 x231_v1_t3 window_x231 1.0
 x231_v1_t3 bottleneck_x231 0.5867672421727643
 x232_v1_t3 obj 0.09183931804614492
 x232_v1_t3 one_v1 1.0
 x232_v1_t3 teammax_t3 1.0
 x232_v1_t3 teammin_t3 -1.0
 x232_v1_t3 slots_t3 -1.0
 x232_v1_t3 window_x232 1.0
 x232_v1_t3 bottleneck_x232 0.5897791187775167
 x233_v1_t3 obj 0.13605376148075496
 x233_v1_t3 one_v1 1.0
 x233_v1_t3 teammax_t3 1.0
 x233_v1_t3 teammin_t3 -1.0
 x233_v1_t3 slots_t3 -1.0
 x233_v1_t3 window_x233 1.0
 x233_v1_t3 bottleneck_x233 0.6377026248202509
 x234_v1_t3 obj 0.13079333978191168
 x234_v1_t3 one_v1 1.0
 x234_v1_t3 teammax_t3 1.0
 x234_v1_t3 teammin_t3 -1.0
 x234_v1_t3 slots_t3 -1.0
 x234_v1_t3 window_x234 1.0
 x234_v1_t3 bottleneck_x234 0.6711978233689299
 x235_v1_t3 obj 0.13202895376467866
 x235_v1_t3 one_v1 1.0
 x235_v1_t3 teammax_t3 1.0
 x235_v1_t3 teammin_t3 -1.0
 x235_v1_t3 slots_t3 -1.0
 x235_v1_t3 window_x235 1.0
 x235_v1_t3 bottleneck_x235 0.6742096999736822
 x236_v2_t3 obj 0.046539937213798135
 x236_v2_t3 one_v2 1.0
 x236_v2_t3 teammax_t3 1.0
 x236_v2_t3 teammin_t3 -1.0
 x236_v2_t3 slots_t3 -1.0
 x236_v2_t3 window_x236 1.0
 x236_v2_t3 bottleneck_x236 0.6790647619398873
 x237_v2_t3 obj 0.0466901616499567
 x237_v2_t3 one_v2 1.0
 x237_v2_t3 teammax_t3 1.0
 x237_v2_t3 teammin_t3 -1.0
 x237_v2_t3 slots_t3 -1.0
 x237_v2_t3 window_x237 1.0
 x237_v2_t3 bottleneck_x237 0.6922214000830539
 x238_v2_t3 obj 0.04910589949866322
 x238_v2_t3 one_v2 1.0
 x238_v2_t3 teammax_t3 1.0
 x238_v2_t3 teammin_t3 -1.0
 x238_v2_t3 slots_t3 -1.0
 x238_v2_t3 window_x238 1.0
 x238_v2_t3 bottleneck_x238 0.7394072580005986
 x239_v2_t3 obj 0.04925612393482177
 x239_v2_t3 one_v2 1.0
 x239_v2_t3 teammax_t3 1.0
 x239_v2_t3 teammin_t3 -1.0
 x239_v2_t3 slots_t3 -1.0
 x239_v2_t3 window_x239 1.0
 x239_v2_t3 bottleneck_x239 0.7525638961437651
 x240_v2_t3 obj 0.047456565769017835
 x240_v2_t3 one_v2 1.0
 x240_v2_t3 teammax_t3 1.0
 x240_v2_t3 teammin_t3 -1.0
 x240_v2_t3 slots_t3 -1.0
 x240_v2_t3 window_x240 1.0
 x240_v2_t3 bottleneck_x240 0.75490996556852
 x241_v3_t3 obj 0.051011707387189284
 x241_v3_t3 one_v3 1.0
 x241_v3_t3 teammax_t3 1.0
 x241_v3_t3 teammin_t3 -1.0
 x241_v3_t3 slots_t3 -1.0
 x241_v3_t3 window_x241 1.0
 x241_v3_t3 bottleneck_x241 0.6279470330747272
 x242_v3_t3 obj 0.051030739496657006
 x242_v3_t3 one_v3 1.0
 x242_v3_t3 teammax_t3 1.0
 x242_v3_t3 teammin_t3 -1.0
 x242_v3_t3 slots_t3 -1.0
 x242_v3_t3 window_x242 1.0
 x242_v3_t3 bottleneck_x242 0.6299100055317689
 x243_v3_t3 obj 0.053880919760265704
 x243_v3_t3 one_v3 1.0
 x243_v3_t3 teammax_t3 1.0
 x243_v3_t3 teammin_t3 -1.0
 x243_v3_t3 slots_t3 -1.0
 x243_v3_t3 window_x243 1.0
 x243_v3_t3 bottleneck_x243 0.6882895291354385
 x244_v3_t3 obj 0.05389995186973342
 x244_v3_t3 one_v3 1.0
 x244_v3_t3 teammax_t3 1.0
 x244_v3_t3 teammin_t3 -1.0
 x244_v3_t3 slots_t3 -1.0
 x244_v3_t3 window_x244 1.0
 x244_v3_t3 bottleneck_x244 0.6902525015924801
 x245_v3_t3 obj 0.050692857609103456
 x245_v3_t3 one_v3 1.0
 x245_v3_t3 teammax_t3 1.0
 x245_v3_t3 teammin_t3 -1.0
 x245_v3_t3 slots_t3 -1.0
 x245_v3_t3 window_x245 1.0
 x245_v3_t3 bottleneck_x245 0.6245608571403259
 x246_v4_t3 obj 0.11240988816585627
 x246_v4_t3 one_v4 1.0
 x246_v4_t3 teammax_t3 1.0
 x246_v4_t3 teammin_t3 -1.0
 x246_v4_t3 slots_t3 -1.0
 x246_v4_t3 window_x246 1.0
 x246_v4_t3 bottleneck_x246 0.6934567803500443
 x247_v4_t3 obj 0.4595182862435889
 x247_v4_t3 one_v4 1.0
 x247_v4_t3 teammax_t3 1.0
 x247_v4_t3 teammin_t3 -1.0
 x247_v4_t3 slots_t3 -1.0
 x247_v4_t3 window_x247 1.0
 x247_v4_t3 bottleneck_x247 0.6948253274568492
 x248_v4_t3 obj 0.08160309556313897
 x248_v4_t3 one_v4 1.0
 x248_v4_t3 teammax_t3 1.0
 x248_v4_t3 teammin_t3 -1.0
 x248_v4_t3 slots_t3 -1.0
 x248_v4_t3 window_x248 1.0
 x248_v4_t3 bottleneck_x248 0.6730122692945788
 x249_v4_t3 obj 0.15913442400122477
 x249_v4_t3 one_v4 1.0
 x249_v4_t3 teammax_t3 1.0
 x249_v4_t3 teammin_t3 -1.0
 x249_v4_t3 slots_t3 -1.0
 x249_v4_t3 window_x249 1.0
 x249_v4_t3 bottleneck_x249 0.7778873615462099
 x250_v4_t3 obj 0.5062428220789573
 x250_v4_t3 one_v4 1.0
 x250_v4_t3 teammax_t3 1.0
 x250_v4_t3 teammin_t3 -1.0
 x250_v4_t3 slots_t3 -1.0
 x250_v4_t3 window_x250 1.0
 x250_v4_t3 bottleneck_x250 0.7792559086530148
 y0 obj -4.0
 y0 teammax_t0 -5.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.0
 y1 teammax_t1 -5.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.0
 y2 teammax_t2 -5.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.0
 y3 teammax_t3 -5.0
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
 tot_t0_0 window_x151 -1.0
 tot_t0_0 window_x152 -1.0
 tot_t0_0 window_x153 -1.0
 tot_t0_0 window_x154 -1.0
 tot_t0_0 window_x155 -1.0
 tot_t0_0 window_x156 -1.0
 tot_t0_0 window_x157 -1.0
 tot_t0_0 window_x158 -1.0
 tot_t0_0 window_x159 -1.0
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
 tot_t1_0 window_x37 -1.0
 tot_t1_0 window_x38 -1.0
 tot_t1_0 window_x39 -1.0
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
 tot_t1_0 window_x176 -1.0
 tot_t1_0 window_x177 -1.0
 tot_t1_0 window_x178 -1.0
 tot_t1_0 window_x179 -1.0
 tot_t1_0 window_x180 -1.0
 tot_t1_0 window_x181 -1.0
 tot_t1_0 window_x182 -1.0
 tot_t1_0 window_x183 -1.0
 tot_t1_0 window_x184 -1.0
 tot_t1_0 window_x185 -1.0
 tot_t1_0 window_x186 -1.0
 tot_t1_0 window_x187 -1.0
 tot_t1_0 window_x188 -1.0
 tot_t1_0 window_x189 -1.0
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
 tot_t2_0 window_x75 -1.0
 tot_t2_0 window_x76 -1.0
 tot_t2_0 window_x77 -1.0
 tot_t2_0 window_x78 -1.0
 tot_t2_0 window_x79 -1.0
 tot_t2_0 window_x80 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
 tot_t3_0 window_x113 -1.0
 tot_t3_0 window_x114 -1.0
 tot_t3_0 window_x115 -1.0
 tot_t3_0 window_x116 -1.0
 tot_t3_0 window_x117 -1.0
 tot_t3_0 window_x118 -1.0
 tot_t3_0 window_x119 -1.0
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
 MARKER 'MARKER' 'INTEND'
 bottleneck obj 1.0
 bottleneck bottleneck_x0 -1.0
 bottleneck bottleneck_x1 -1.0
 bottleneck bottleneck_x2 -1.0
 bottleneck bottleneck_x3 -1.0
 bottleneck bottleneck_x4 -1.0
 bottleneck bottleneck_x5 -1.0
 bottleneck bottleneck_x6 -1.0
 bottleneck bottleneck_x7 -1.0
 bottleneck bottleneck_x8 -1.0
 bottleneck bottleneck_x9 -1.0
 bottleneck bottleneck_x10 -1.0
 bottleneck bottleneck_x11 -1.0
 bottleneck bottleneck_x12 -1.0
 bottleneck bottleneck_x13 -1.0
 bottleneck bottleneck_x14 -1.0
 bottleneck bottleneck_x15 -1.0
 bottleneck bottleneck_x16 -1.0
 bottleneck bottleneck_x17 -1.0
 bottleneck bottleneck_x18 -1.0
 bottleneck bottleneck_x19 -1.0
 bottleneck bottleneck_x20 -1.0
 bottleneck bottleneck_x21 -1.0
 bottleneck bottleneck_x22 -1.0
 bottleneck bottleneck_x23 -1.0
 bottleneck bottleneck_x24 -1.0
 bottleneck bottleneck_x25 -1.0
 bottleneck bottleneck_x26 -1.0
 bottleneck bottleneck_x27 -1.0
 bottleneck bottleneck_x28 -1.0
 bottleneck bottleneck_x29 -1.0
 bottleneck bottleneck_x30 -1.0
 bottleneck bottleneck_x31 -1.0
 bottleneck bottleneck_x32 -1.0
 bottleneck bottleneck_x33 -1.0
 bottleneck bottleneck_x34 -1.0
 bottleneck bottleneck_x35 -1.0
 bottleneck bottleneck_x36 -1.0
 bottleneck bottleneck_x37 -1.0
 bottleneck bottleneck_x38 -1.0
 bottleneck bottleneck_x39 -1.0
 bottleneck bottleneck_x40 -1.0
 bottleneck bottleneck_x41 -1.0
 bottleneck bottleneck_x42 -1.0
 bottleneck bottleneck_x43 -1.0
 bottleneck bottleneck_x44 -1.0
 bottleneck bottleneck_x45 -1.0
 bottleneck bottleneck_x46 -1.0
 bottleneck bottleneck_x47 -1.0
 bottleneck bottleneck_x48 -1.0
 bottleneck bottleneck_x49 -1.0
 bottleneck bottleneck_x50 -1.0
 bottleneck bottleneck_x51 -1.0
 bottleneck bottleneck_x52 -1.0
 bottleneck bottleneck_x53 -1.0
 bottleneck bottleneck_x54 -1.0
 bottleneck bottleneck_x55 -1.0
 bottleneck bottleneck_x56 -1.0
 bottleneck bottleneck_x57 -1.0
 bottleneck bottleneck_x58 -1.0
 bottleneck bottleneck_x59 -1.0
 bottleneck bottleneck_x60 -1.0
 bottleneck bottleneck_x61 -1.0
 bottleneck bottleneck_x62 -1.0
 bottleneck bottleneck_x63 -1.0
 bottleneck bottleneck_x64 -1.0
 bottleneck bottleneck_x65 -1.0
 bottleneck bottleneck_x66 -1.0
 bottleneck bottleneck_x67 -1.0
 bottleneck bottleneck_x68 -1.0
 bottleneck bottleneck_x69 -1.0
 bottleneck bottleneck_x70 -1.0
 bottleneck bottleneck_x71 -1.0
 bottleneck bottleneck_x72 -1.0
 bottleneck bottleneck_x73 -1.0
 bottleneck bottleneck_x74 -1.0
 bottleneck bottleneck_x75 -1.0
 bottleneck bottleneck_x76 -1.0
 bottleneck bottleneck_x77 -1.0
 bottleneck bottleneck_x78 -1.0
 bottleneck bottleneck_x79 -1.0
 bottleneck bottleneck_x80 -1.0
 bottleneck bottleneck_x81 -1.0
 bottleneck bottleneck_x82 -1.0
 bottleneck bottleneck_x83 -1.0
 bottleneck bottleneck_x84 -1.0
 bottleneck bottleneck_x85 -1.0
 bottleneck bottleneck_x86 -1.0
 bottleneck bottleneck_x87 -1.0
 bottleneck bottleneck_x88 -1.0
 bottleneck bottleneck_x89 -1.0
 bottleneck bottleneck_x90 -1.0
 bottleneck bottleneck_x91 -1.0
 bottleneck bottleneck_x92 -1.0
 bottleneck bottleneck_x93 -1.0
 bottleneck bottleneck_x94 -1.0
 bottleneck bottleneck_x95 -1.0
 bottleneck bottleneck_x96 -1.0
 bottleneck bottleneck_x97 -1.0
 bottleneck bottleneck_x98 -1.0
 bottleneck bottleneck_x99 -1.0
 bottleneck bottleneck_x100 -1.0
 bottleneck bottleneck_x101 -1.0
 bottleneck bottleneck_x102 -1.0
 bottleneck bottleneck_x103 -1.0
 bottleneck bottleneck_x104 -1.0
 bottleneck bottleneck_x105 -1.0
 bottleneck bottleneck_x106 -1.0
 bottleneck bottleneck_x107 -1.0
 bottleneck bottleneck_x108 -1.0
 bottleneck bottleneck_x109 -1.0
 bottleneck bottleneck_x110 -1.0
 bottleneck bottleneck_x111 -1.0
 bottleneck bottleneck_x112 -1.0
 bottleneck bottleneck_x113 -1.0
 bottleneck bottleneck_x114 -1.0
 bottleneck bottleneck_x115 -1.0
 bottleneck bottleneck_x116 -1.0
 bottleneck bottleneck_x117 -1.0
 bottleneck bottleneck_x118 -1.0
 bottleneck bottleneck_x119 -1.0
 bottleneck bottleneck_x120 -1.0
 bottleneck bottleneck_x121 -1.0
 bottleneck bottleneck_x122 -1.0
 bottleneck bottleneck_x123 -1.0
 bottleneck bottleneck_x124 -1.0
 bottleneck bottleneck_x125 -1.0
 bottleneck bottleneck_x126 -1.0
 bottleneck bottleneck_x127 -1.0
 bottleneck bottleneck_x128 -1.0
 bottleneck bottleneck_x129 -1.0
 bottleneck bottleneck_x130 -1.0
 bottleneck bottleneck_x131 -1.0
 bottleneck bottleneck_x132 -1.0
 bottleneck bottleneck_x133 -1.0
 bottleneck bottleneck_x134 -1.0
 bottleneck bottleneck_x135 -1.0
 bottleneck bottleneck_x136 -1.0
 bottleneck bottleneck_x137 -1.0
 bottleneck bottleneck_x138 -1.0
 bottleneck bottleneck_x139 -1.0
 bottleneck bottleneck_x140 -1.0
 bottleneck bottleneck_x141 -1.0
 bottleneck bottleneck_x142 -1.0
 bottleneck bottleneck_x143 -1.0
 bottleneck bottleneck_x144 -1.0
 bottleneck bottleneck_x145 -1.0
 bottleneck bottleneck_x146 -1.0
 bottleneck bottleneck_x147 -1.0
 bottleneck bottleneck_x148 -1.0
 bottleneck bottleneck_x149 -1.0
 bottleneck bottleneck_x150 -1.0
 bottleneck bottleneck_x151 -1.0
 bottleneck bottleneck_x152 -1.0
 bottleneck bottleneck_x153 -1.0
 bottleneck bottleneck_x154 -1.0
 bottleneck bottleneck_x155 -1.0
 bottleneck bottleneck_x156 -1.0
 bottleneck bottleneck_x157 -1.0
 bottleneck bottleneck_x158 -1.0
 bottleneck bottleneck_x159 -1.0
 bottleneck bottleneck_x160 -1.0
 bottleneck bottleneck_x161 -1.0
 bottleneck bottleneck_x162 -1.0
 bottleneck bottleneck_x163 -1.0
 bottleneck bottleneck_x164 -1.0
 bottleneck bottleneck_x165 -1.0
 bottleneck bottleneck_x166 -1.0
 bottleneck bottleneck_x167 -1.0
 bottleneck bottleneck_x168 -1.0
 bottleneck bottleneck_x169 -1.0
 bottleneck bottleneck_x170 -1.0
 bottleneck bottleneck_x171 -1.0
 bottleneck bottleneck_x172 -1.0
 bottleneck bottleneck_x173 -1.0
 bottleneck bottleneck_x174 -1.0
 bottleneck bottleneck_x175 -1.0
 bottleneck bottleneck_x176 -1.0
 bottleneck bottleneck_x177 -1.0
 bottleneck bottleneck_x178 -1.0
 bottleneck bottleneck_x179 -1.0
 bottleneck bottleneck_x180 -1.0
 bottleneck bottleneck_x181 -1.0
 bottleneck bottleneck_x182 -1.0
 bottleneck bottleneck_x183 -1.0
 bottleneck bottleneck_x184 -1.0
 bottleneck bottleneck_x185 -1.0
 bottleneck bottleneck_x186 -1.0
 bottleneck bottleneck_x187 -1.0
 bottleneck bottleneck_x188 -1.0
 bottleneck bottleneck_x189 -1.0
 bottleneck bottleneck_x190 -1.0
 bottleneck bottleneck_x191 -1.0
 bottleneck bottleneck_x192 -1.0
 bottleneck bottleneck_x193 -1.0
 bottleneck bottleneck_x194 -1.0
 bottleneck bottleneck_x195 -1.0
 bottleneck bottleneck_x196 -1.0
 bottleneck bottleneck_x197 -1.0
 bottleneck bottleneck_x198 -1.0
 bottleneck bottleneck_x199 -1.0
 bottleneck bottleneck_x200 -1.0
 bottleneck bottleneck_x201 -1.0
 bottleneck bottleneck_x202 -1.0
 bottleneck bottleneck_x203 -1.0
 bottleneck bottleneck_x204 -1.0
 bottleneck bottleneck_x205 -1.0
 bottleneck bottleneck_x206 -1.0
 bottleneck bottleneck_x207 -1.0
 bottleneck bottleneck_x208 -1.0
 bottleneck bottleneck_x209 -1.0
 bottleneck bottleneck_x210 -1.0
 bottleneck bottleneck_x211 -1.0
 bottleneck bottleneck_x212 -1.0
 bottleneck bottleneck_x213 -1.0
 bottleneck bottleneck_x214 -1.0
 bottleneck bottleneck_x215 -1.0
 bottleneck bottleneck_x216 -1.0
 bottleneck bottleneck_x217 -1.0
 bottleneck bottleneck_x218 -1.0
 bottleneck bottleneck_x219 -1.0
 bottleneck bottleneck_x220 -1.0
 bottleneck bottleneck_x221 -1.0
 bottleneck bottleneck_x222 -1.0
 bottleneck bottleneck_x223 -1.0
 bottleneck bottleneck_x224 -1.0
 bottleneck bottleneck_x225 -1.0
 bottleneck bottleneck_x226 -1.0
 bottleneck bottleneck_x227 -1.0
 bottleneck bottleneck_x228 -1.0
 bottleneck bottleneck_x229 -1.0
 bottleneck bottleneck_x230 -1.0
 bottleneck bottleneck_x231 -1.0
 bottleneck bottleneck_x232 -1.0
 bottleneck bottleneck_x233 -1.0
 bottleneck bottleneck_x234 -1.0
 bottleneck bottleneck_x235 -1.0
 bottleneck bottleneck_x236 -1.0
 bottleneck bottleneck_x237 -1.0
 bottleneck bottleneck_x238 -1.0
 bottleneck bottleneck_x239 -1.0
 bottleneck bottleneck_x240 -1.0
 bottleneck bottleneck_x241 -1.0
 bottleneck bottleneck_x242 -1.0
 bottleneck bottleneck_x243 -1.0
 bottleneck bottleneck_x244 -1.0
 bottleneck bottleneck_x245 -1.0
 bottleneck bottleneck_x246 -1.0
 bottleneck bottleneck_x247 -1.0
 bottleneck bottleneck_x248 -1.0
 bottleneck bottleneck_x249 -1.0
 bottleneck bottleneck_x250 -1.0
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
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v1_t0
 BV bnd x15_v2_t0
 BV bnd x16_v2_t0
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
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
 BV bnd x36_v4_t0
 BV bnd x37_v0_t1
 BV bnd x38_v0_t1
 BV bnd x39_v0_t1
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v1_t1
 BV bnd x45_v1_t1
 BV bnd x46_v1_t1
 BV bnd x47_v1_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v2_t1
 BV bnd x53_v2_t1
 BV bnd x54_v2_t1
 BV bnd x55_v2_t1
 BV bnd x56_v2_t1
 BV bnd x57_v2_t1
 BV bnd x58_v2_t1
 BV bnd x59_v2_t1
 BV bnd x60_v3_t1
 BV bnd x61_v3_t1
 BV bnd x62_v3_t1
 BV bnd x63_v3_t1
 BV bnd x64_v3_t1
 BV bnd x65_v3_t1
 BV bnd x66_v3_t1
 BV bnd x67_v3_t1
 BV bnd x68_v4_t1
 BV bnd x69_v4_t1
 BV bnd x70_v4_t1
 BV bnd x71_v4_t1
 BV bnd x72_v4_t1
 BV bnd x73_v4_t1
 BV bnd x74_v4_t1
 BV bnd x75_v0_t2
 BV bnd x76_v0_t2
 BV bnd x77_v0_t2
 BV bnd x78_v0_t2
 BV bnd x79_v0_t2
 BV bnd x80_v0_t2
 BV bnd x81_v0_t2
 BV bnd x82_v0_t2
 BV bnd x83_v0_t2
 BV bnd x84_v0_t2
 BV bnd x85_v1_t2
 BV bnd x86_v1_t2
 BV bnd x87_v1_t2
 BV bnd x88_v1_t2
 BV bnd x89_v1_t2
 BV bnd x90_v2_t2
 BV bnd x91_v2_t2
 BV bnd x92_v2_t2
 BV bnd x93_v2_t2
 BV bnd x94_v2_t2
 BV bnd x95_v2_t2
 BV bnd x96_v2_t2
 BV bnd x97_v2_t2
 BV bnd x98_v2_t2
 BV bnd x99_v3_t2
 BV bnd x100_v3_t2
 BV bnd x101_v3_t2
 BV bnd x102_v3_t2
 BV bnd x103_v3_t2
 BV bnd x104_v3_t2
 BV bnd x105_v3_t2
 BV bnd x106_v3_t2
 BV bnd x107_v3_t2
 BV bnd x108_v4_t2
 BV bnd x109_v4_t2
 BV bnd x110_v4_t2
 BV bnd x111_v4_t2
 BV bnd x112_v4_t2
 BV bnd x113_v0_t3
 BV bnd x114_v0_t3
 BV bnd x115_v0_t3
 BV bnd x116_v0_t3
 BV bnd x117_v0_t3
 BV bnd x118_v0_t3
 BV bnd x119_v0_t3
 BV bnd x120_v1_t3
 BV bnd x121_v1_t3
 BV bnd x122_v1_t3
 BV bnd x123_v1_t3
 BV bnd x124_v1_t3
 BV bnd x125_v1_t3
 BV bnd x126_v1_t3
 BV bnd x127_v2_t3
 BV bnd x128_v2_t3
 BV bnd x129_v2_t3
 BV bnd x130_v2_t3
 BV bnd x131_v2_t3
 BV bnd x132_v2_t3
 BV bnd x133_v2_t3
 BV bnd x134_v2_t3
 BV bnd x135_v3_t3
 BV bnd x136_v3_t3
 BV bnd x137_v3_t3
 BV bnd x138_v3_t3
 BV bnd x139_v3_t3
 BV bnd x140_v3_t3
 BV bnd x141_v3_t3
 BV bnd x142_v3_t3
 BV bnd x143_v3_t3
 BV bnd x144_v4_t3
 BV bnd x145_v4_t3
 BV bnd x146_v4_t3
 BV bnd x147_v4_t3
 BV bnd x148_v4_t3
 BV bnd x149_v4_t3
 BV bnd x150_v4_t3
 BV bnd x151_v0_t0
 BV bnd x152_v0_t0
 BV bnd x153_v0_t0
 BV bnd x154_v0_t0
 BV bnd x155_v0_t0
 BV bnd x156_v1_t0
 BV bnd x157_v1_t0
 BV bnd x158_v1_t0
 BV bnd x159_v1_t0
 BV bnd x160_v1_t0
 BV bnd x161_v2_t0
 BV bnd x162_v2_t0
 BV bnd x163_v2_t0
 BV bnd x164_v2_t0
 BV bnd x165_v2_t0
 BV bnd x166_v3_t0
 BV bnd x167_v3_t0
 BV bnd x168_v3_t0
 BV bnd x169_v3_t0
 BV bnd x170_v3_t0
 BV bnd x171_v4_t0
 BV bnd x172_v4_t0
 BV bnd x173_v4_t0
 BV bnd x174_v4_t0
 BV bnd x175_v4_t0
 BV bnd x176_v0_t1
 BV bnd x177_v0_t1
 BV bnd x178_v0_t1
 BV bnd x179_v0_t1
 BV bnd x180_v0_t1
 BV bnd x181_v1_t1
 BV bnd x182_v1_t1
 BV bnd x183_v1_t1
 BV bnd x184_v1_t1
 BV bnd x185_v1_t1
 BV bnd x186_v2_t1
 BV bnd x187_v2_t1
 BV bnd x188_v2_t1
 BV bnd x189_v2_t1
 BV bnd x190_v2_t1
 BV bnd x191_v3_t1
 BV bnd x192_v3_t1
 BV bnd x193_v3_t1
 BV bnd x194_v3_t1
 BV bnd x195_v3_t1
 BV bnd x196_v4_t1
 BV bnd x197_v4_t1
 BV bnd x198_v4_t1
 BV bnd x199_v4_t1
 BV bnd x200_v4_t1
 BV bnd x201_v0_t2
 BV bnd x202_v0_t2
 BV bnd x203_v0_t2
 BV bnd x204_v0_t2
 BV bnd x205_v0_t2
 BV bnd x206_v1_t2
 BV bnd x207_v1_t2
 BV bnd x208_v1_t2
 BV bnd x209_v1_t2
 BV bnd x210_v1_t2
 BV bnd x211_v2_t2
 BV bnd x212_v2_t2
 BV bnd x213_v2_t2
 BV bnd x214_v2_t2
 BV bnd x215_v2_t2
 BV bnd x216_v3_t2
 BV bnd x217_v3_t2
 BV bnd x218_v3_t2
 BV bnd x219_v3_t2
 BV bnd x220_v3_t2
 BV bnd x221_v4_t2
 BV bnd x222_v4_t2
 BV bnd x223_v4_t2
 BV bnd x224_v4_t2
 BV bnd x225_v4_t2
 BV bnd x226_v0_t3
 BV bnd x227_v0_t3
 BV bnd x228_v0_t3
 BV bnd x229_v0_t3
 BV bnd x230_v0_t3
 BV bnd x231_v1_t3
 BV bnd x232_v1_t3
 BV bnd x233_v1_t3
 BV bnd x234_v1_t3
 BV bnd x235_v1_t3
 BV bnd x236_v2_t3
 BV bnd x237_v2_t3
 BV bnd x238_v2_t3
 BV bnd x239_v2_t3
 BV bnd x240_v2_t3
 BV bnd x241_v3_t3
 BV bnd x242_v3_t3
 BV bnd x243_v3_t3
 BV bnd x244_v3_t3
 BV bnd x245_v3_t3
 BV bnd x246_v4_t3
 BV bnd x247_v4_t3
 BV bnd x248_v4_t3
 BV bnd x249_v4_t3
 BV bnd x250_v4_t3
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
 UP bnd z_t3_5 1.0
 BV bnd tot_t3_0
ENDATA
