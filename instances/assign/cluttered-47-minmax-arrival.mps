NAME cluttered-47-minmax-arrival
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
 x0_v0_t0 bottleneck_x0 0.22869397428852054
 x1_v0_t0 obj 0.04443599014274711
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.21900374859836197
 x2_v0_t0 obj 0.05217863621804353
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.22588921345269766
 x3_v0_t0 obj 0.06391494480626522
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.24242927996447117
 x4_v0_t0 obj 0.04576441117475386
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.41872696817938154
 x5_v0_t0 obj 0.04015529743876332
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.2945967899725506
 x6_v0_t0 obj 0.0404016093074888
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.2561873120104786
 x7_v1_t0 obj 0.050675611347453554
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.3537407707535313
 x8_v1_t0 obj 0.056602931596120704
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.33415067772370927
 x9_v1_t0 obj 0.055440678998916464
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.3537254960002431
 x10_v1_t0 obj 0.061342507424088054
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.36195595120367213
 x11_v1_t0 obj 0.07759152304630017
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.37614270519748544
 x12_v1_t0 obj 0.06968710684597666
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.4550712429889601
 x13_v1_t0 obj 0.05315980023341749
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.3974297108809569
 x14_v1_t0 obj 0.05091142185890251
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.3770977809952067
 x15_v2_t0 obj 0.046407838429844965
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.2725207105451823
 x16_v2_t0 obj 0.07240307677127505
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.3329084588252708
 x17_v2_t0 obj 0.05236179396674624
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.3000267639258201
 x18_v2_t0 obj 0.04820190729461126
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.2833613266678838
 x19_v2_t0 obj 0.047046132957501666
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.2843043447850264
 x20_v2_t0 obj 0.04873812070557935
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.30974285893441045
 x21_v2_t0 obj 0.054875770667072395
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.3914375399721414
 x22_v3_t0 obj 0.05288772933821334
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.36250497848138985
 x23_v3_t0 obj 0.051920326610581546
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.41137070335777687
 x24_v3_t0 obj 0.051765035479477306
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.37926547194197624
 x25_v3_t0 obj 0.05503114864405724
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.36111875407298016
 x26_v3_t0 obj 0.05773162007718754
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.3703120634078078
 x27_v3_t0 obj 0.06417472826525693
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.3987480394451773
 x28_v3_t0 obj 0.08707035289233506
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.46460300772335283
 x29_v3_t0 obj 0.055227939472982705
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.4785168243793478
 x30_v4_t0 obj 0.6973388918913388
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.40427281314751723
 x31_v4_t0 obj 0.6629809940581652
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.40429338448452173
 x32_v4_t0 obj 0.9596722542863733
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.40417582534604446
 x33_v4_t0 obj 0.8803103310785895
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.40419698160434764
 x34_v4_t0 obj 0.6914196107381932
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.4042761713666382
 x35_v4_t0 obj 1.0
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.40416688767551917
 x36_v4_t0 obj 0.7376283839010144
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.404251782166853
 x37_v0_t1 obj 0.061658486227619734
 x37_v0_t1 one_v0 1.0
 x37_v0_t1 teammax_t1 1.0
 x37_v0_t1 teammin_t1 -1.0
 x37_v0_t1 slots_t1 -1.0
 x37_v0_t1 window_x37 1.0
 x37_v0_t1 bottleneck_x37 0.3490635232207438
 x38_v0_t1 obj 0.06789318666699337
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x38_v0_t1 bottleneck_x38 0.3425585902602665
 x39_v0_t1 obj 0.07018065296843395
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x39_v0_t1 bottleneck_x39 0.3439626335222761
 x40_v0_t1 obj 0.08110632209502981
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.3744105473511867
 x41_v0_t1 obj 0.06591447161278238
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.5590532286744557
 x42_v0_t1 obj 0.0579168197540801
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.4171047413469576
 x43_v0_t1 obj 0.05884464397851016
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x43_v0_t1 bottleneck_x43 0.3775503087254342
 x44_v1_t1 obj 0.07018179730260483
 x44_v1_t1 one_v1 1.0
 x44_v1_t1 teammax_t1 1.0
 x44_v1_t1 teammin_t1 -1.0
 x44_v1_t1 slots_t1 -1.0
 x44_v1_t1 window_x44 1.0
 x44_v1_t1 bottleneck_x44 0.4567083996121423
 x45_v1_t1 obj 0.082766347325736
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x45_v1_t1 bottleneck_x45 0.4380469248453193
 x46_v1_t1 obj 0.08977979722279211
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x46_v1_t1 bottleneck_x46 0.45036439362671005
 x47_v1_t1 obj 0.08110537398607928
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x47_v1_t1 bottleneck_x47 0.46433223720707056
 x48_v1_t1 obj 0.1095837425403206
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x48_v1_t1 bottleneck_x48 0.4714155301996975
 x49_v1_t1 obj 0.10203709165331801
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x49_v1_t1 bottleneck_x49 0.5588930821182584
 x50_v1_t1 obj 0.08839078532983659
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x50_v1_t1 bottleneck_x50 0.4941523980241222
 x51_v1_t1 obj 0.07016046291739178
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x51_v1_t1 bottleneck_x51 0.48071386292640944
 x52_v2_t1 obj 0.07987102988492331
 x52_v2_t1 one_v2 1.0
 x52_v2_t1 teammax_t1 1.0
 x52_v2_t1 teammin_t1 -1.0
 x52_v2_t1 slots_t1 -1.0
 x52_v2_t1 window_x52 1.0
 x52_v2_t1 bottleneck_x52 0.39295975801655014
 x53_v2_t1 obj 0.09506434227034408
 x53_v2_t1 one_v2 1.0
 x53_v2_t1 teammax_t1 1.0
 x53_v2_t1 teammin_t1 -1.0
 x53_v2_t1 slots_t1 -1.0
 x53_v2_t1 window_x53 1.0
 x53_v2_t1 bottleneck_x53 0.45931264467591265
 x54_v2_t1 obj 0.0725669241168753
 x54_v2_t1 one_v2 1.0
 x54_v2_t1 teammax_t1 1.0
 x54_v2_t1 teammin_t1 -1.0
 x54_v2_t1 slots_t1 -1.0
 x54_v2_t1 window_x54 1.0
 x54_v2_t1 bottleneck_x54 0.4238599538348385
 x55_v2_t1 obj 0.06844014191331449
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x55_v2_t1 bottleneck_x55 0.4065826010303468
 x56_v2_t1 obj 0.06731191221532326
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x56_v2_t1 bottleneck_x56 0.3978367694689766
 x57_v2_t1 obj 0.0690651725290507
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x57_v2_t1 bottleneck_x57 0.40772325723253766
 x58_v2_t1 obj 0.07160443744584691
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x58_v2_t1 bottleneck_x58 0.4326385271416143
 x59_v2_t1 obj 0.07837676125719213
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x59_v2_t1 bottleneck_x59 0.5090961281667898
 x60_v3_t1 obj 0.07760494972162596
 x60_v3_t1 one_v3 1.0
 x60_v3_t1 teammax_t1 1.0
 x60_v3_t1 teammin_t1 -1.0
 x60_v3_t1 slots_t1 -1.0
 x60_v3_t1 window_x60 1.0
 x60_v3_t1 bottleneck_x60 0.5162082082676939
 x61_v3_t1 obj 0.08809481716628807
 x61_v3_t1 one_v3 1.0
 x61_v3_t1 teammax_t1 1.0
 x61_v3_t1 teammin_t1 -1.0
 x61_v3_t1 slots_t1 -1.0
 x61_v3_t1 window_x61 1.0
 x61_v3_t1 bottleneck_x61 0.5605168134185442
 x62_v3_t1 obj 0.07570994807537694
 x62_v3_t1 one_v3 1.0
 x62_v3_t1 teammax_t1 1.0
 x62_v3_t1 teammin_t1 -1.0
 x62_v3_t1 slots_t1 -1.0
 x62_v3_t1 window_x62 1.0
 x62_v3_t1 bottleneck_x62 0.5337045173962238
 x63_v3_t1 obj 0.08072298923277338
 x63_v3_t1 one_v3 1.0
 x63_v3_t1 teammax_t1 1.0
 x63_v3_t1 teammin_t1 -1.0
 x63_v3_t1 slots_t1 -1.0
 x63_v3_t1 window_x63 1.0
 x63_v3_t1 bottleneck_x63 0.5151627346949895
 x64_v3_t1 obj 0.08422883685647255
 x64_v3_t1 one_v3 1.0
 x64_v3_t1 teammax_t1 1.0
 x64_v3_t1 teammin_t1 -1.0
 x64_v3_t1 slots_t1 -1.0
 x64_v3_t1 window_x64 1.0
 x64_v3_t1 bottleneck_x64 0.5240734210953081
 x65_v3_t1 obj 0.13010190462747173
 x65_v3_t1 one_v3 1.0
 x65_v3_t1 teammax_t1 1.0
 x65_v3_t1 teammin_t1 -1.0
 x65_v3_t1 slots_t1 -1.0
 x65_v3_t1 window_x65 1.0
 x65_v3_t1 bottleneck_x65 0.5349625282319366
 x66_v3_t1 obj 0.11155566628936259
 x66_v3_t1 one_v3 1.0
 x66_v3_t1 teammax_t1 1.0
 x66_v3_t1 teammin_t1 -1.0
 x66_v3_t1 slots_t1 -1.0
 x66_v3_t1 window_x66 1.0
 x66_v3_t1 bottleneck_x66 0.610776285240983
 x67_v3_t1 obj 0.07827047218213895
 x67_v3_t1 one_v3 1.0
 x67_v3_t1 teammax_t1 1.0
 x67_v3_t1 teammin_t1 -1.0
 x67_v3_t1 slots_t1 -1.0
 x67_v3_t1 window_x67 1.0
 x67_v3_t1 bottleneck_x67 0.6379950064074507
 x68_v4_t1 obj 0.427196048584019
 x68_v4_t1 one_v4 1.0
 x68_v4_t1 teammax_t1 1.0
 x68_v4_t1 teammin_t1 -1.0
 x68_v4_t1 slots_t1 -1.0
 x68_v4_t1 window_x68 1.0
 x68_v4_t1 bottleneck_x68 0.49855935682112873
 x69_v4_t1 obj 0.427196048584019
 x69_v4_t1 one_v4 1.0
 x69_v4_t1 teammax_t1 1.0
 x69_v4_t1 teammin_t1 -1.0
 x69_v4_t1 slots_t1 -1.0
 x69_v4_t1 window_x69 1.0
 x69_v4_t1 bottleneck_x69 0.49855935682112873
 x70_v4_t1 obj 0.427196048584019
 x70_v4_t1 one_v4 1.0
 x70_v4_t1 teammax_t1 1.0
 x70_v4_t1 teammin_t1 -1.0
 x70_v4_t1 slots_t1 -1.0
 x70_v4_t1 window_x70 1.0
 x70_v4_t1 bottleneck_x70 0.49855935682112873
 x71_v4_t1 obj 0.427196048584019
 x71_v4_t1 one_v4 1.0
 x71_v4_t1 teammax_t1 1.0
 x71_v4_t1 teammin_t1 -1.0
 x71_v4_t1 slots_t1 -1.0
 x71_v4_t1 window_x71 1.0
 x71_v4_t1 bottleneck_x71 0.49855935682112873
 x72_v4_t1 obj 0.427196048584019
 x72_v4_t1 one_v4 1.0
 x72_v4_t1 teammax_t1 1.0
 x72_v4_t1 teammin_t1 -1.0
 x72_v4_t1 slots_t1 -1.0
 x72_v4_t1 window_x72 1.0
 x72_v4_t1 bottleneck_x72 0.49855935682112873
 x73_v4_t1 obj 0.427196048584019
 x73_v4_t1 one_v4 1.0
 x73_v4_t1 teammax_t1 1.0
 x73_v4_t1 teammin_t1 -1.0
 x73_v4_t1 slots_t1 -1.0
 x73_v4_t1 window_x73 1.0
 x73_v4_t1 bottleneck_x73 0.49855935682112873
 x74_v4_t1 obj 0.427196048584019
 x74_v4_t1 one_v4 1.0
 x74_v4_t1 teammax_t1 1.0
 x74_v4_t1 teammin_t1 -1.0
 x74_v4_t1 slots_t1 -1.0
 x74_v4_t1 window_x74 1.0
 x74_v4_t1 bottleneck_x74 0.49855935682112873
 x75_v0_t2 obj 0.07869264456729537
 x75_v0_t2 one_v0 1.0
 x75_v0_t2 teammax_t2 1.0
 x75_v0_t2 teammin_t2 -1.0
 x75_v0_t2 slots_t2 -1.0
 x75_v0_t2 window_x75 1.0
 x75_v0_t2 bottleneck_x75 0.4836264420577325
 x76_v0_t2 obj 0.07519697178186067
 x76_v0_t2 one_v0 1.0
 x76_v0_t2 teammax_t2 1.0
 x76_v0_t2 teammin_t2 -1.0
 x76_v0_t2 slots_t2 -1.0
 x76_v0_t2 window_x76 1.0
 x76_v0_t2 bottleneck_x76 0.6584164340842095
 x77_v0_t2 obj 0.0716167309095829
 x77_v0_t2 one_v0 1.0
 x77_v0_t2 teammax_t2 1.0
 x77_v0_t2 teammin_t2 -1.0
 x77_v0_t2 slots_t2 -1.0
 x77_v0_t2 window_x77 1.0
 x77_v0_t2 bottleneck_x77 0.564886259060606
 x78_v0_t2 obj 0.08039193881964678
 x78_v0_t2 one_v0 1.0
 x78_v0_t2 teammax_t2 1.0
 x78_v0_t2 teammin_t2 -1.0
 x78_v0_t2 slots_t2 -1.0
 x78_v0_t2 window_x78 1.0
 x78_v0_t2 bottleneck_x78 0.5459096473712116
 x79_v0_t2 obj 0.1233259708000101
 x79_v0_t2 one_v0 1.0
 x79_v0_t2 teammax_t2 1.0
 x79_v0_t2 teammin_t2 -1.0
 x79_v0_t2 slots_t2 -1.0
 x79_v0_t2 window_x79 1.0
 x79_v0_t2 bottleneck_x79 0.5147443654471234
 x80_v0_t2 obj 0.0935106402023835
 x80_v0_t2 one_v0 1.0
 x80_v0_t2 teammax_t2 1.0
 x80_v0_t2 teammin_t2 -1.0
 x80_v0_t2 slots_t2 -1.0
 x80_v0_t2 window_x80 1.0
 x80_v0_t2 bottleneck_x80 0.48787725010754374
 x81_v0_t2 obj 0.08508479480244759
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x81_v0_t2 bottleneck_x81 0.47762950822828915
 x82_v0_t2 obj 0.07764831766172992
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x82_v0_t2 bottleneck_x82 0.4991350072936271
 x83_v0_t2 obj 0.0774634564361639
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x83_v0_t2 bottleneck_x83 0.5349439798647152
 x84_v0_t2 obj 0.07856966010407018
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x84_v0_t2 bottleneck_x84 0.5962729764771784
 x85_v1_t2 obj 0.06991527177858618
 x85_v1_t2 one_v1 1.0
 x85_v1_t2 teammax_t2 1.0
 x85_v1_t2 teammin_t2 -1.0
 x85_v1_t2 slots_t2 -1.0
 x85_v1_t2 window_x85 1.0
 x85_v1_t2 bottleneck_x85 0.290802342962766
 x86_v1_t2 obj 0.1145718180793132
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x86_v1_t2 bottleneck_x86 0.3593802549138744
 x87_v1_t2 obj 0.08347355997809298
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x87_v1_t2 bottleneck_x87 0.31173028087317467
 x88_v1_t2 obj 0.07582218622324587
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x88_v1_t2 bottleneck_x88 0.3024909827489371
 x89_v1_t2 obj 0.08662405522917561
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x89_v1_t2 bottleneck_x89 0.30085986951879123
 x90_v2_t2 obj 0.08955357890617023
 x90_v2_t2 one_v2 1.0
 x90_v2_t2 teammax_t2 1.0
 x90_v2_t2 teammin_t2 -1.0
 x90_v2_t2 slots_t2 -1.0
 x90_v2_t2 window_x90 1.0
 x90_v2_t2 bottleneck_x90 0.5724295833511949
 x91_v2_t2 obj 0.09016069124446326
 x91_v2_t2 one_v2 1.0
 x91_v2_t2 teammax_t2 1.0
 x91_v2_t2 teammin_t2 -1.0
 x91_v2_t2 slots_t2 -1.0
 x91_v2_t2 window_x91 1.0
 x91_v2_t2 bottleneck_x91 0.7182794324989729
 x92_v2_t2 obj 0.08243615814159817
 x92_v2_t2 one_v2 1.0
 x92_v2_t2 teammax_t2 1.0
 x92_v2_t2 teammin_t2 -1.0
 x92_v2_t2 slots_t2 -1.0
 x92_v2_t2 window_x92 1.0
 x92_v2_t2 bottleneck_x92 0.6480775532430152
 x93_v2_t2 obj 0.10475921029768662
 x93_v2_t2 one_v2 1.0
 x93_v2_t2 teammax_t2 1.0
 x93_v2_t2 teammin_t2 -1.0
 x93_v2_t2 slots_t2 -1.0
 x93_v2_t2 window_x93 1.0
 x93_v2_t2 bottleneck_x93 0.7019523164184917
 x94_v2_t2 obj 0.09517059688670515
 x94_v2_t2 one_v2 1.0
 x94_v2_t2 teammax_t2 1.0
 x94_v2_t2 teammin_t2 -1.0
 x94_v2_t2 slots_t2 -1.0
 x94_v2_t2 window_x94 1.0
 x94_v2_t2 bottleneck_x94 0.625507392401418
 x95_v2_t2 obj 0.09182449765749476
 x95_v2_t2 one_v2 1.0
 x95_v2_t2 teammax_t2 1.0
 x95_v2_t2 teammin_t2 -1.0
 x95_v2_t2 slots_t2 -1.0
 x95_v2_t2 window_x95 1.0
 x95_v2_t2 bottleneck_x95 0.5909343483931339
 x96_v2_t2 obj 0.08870975014398452
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x96_v2_t2 bottleneck_x96 0.5707049856000302
 x97_v2_t2 obj 0.0884058864998856
 x97_v2_t2 one_v2 1.0
 x97_v2_t2 teammax_t2 1.0
 x97_v2_t2 teammin_t2 -1.0
 x97_v2_t2 slots_t2 -1.0
 x97_v2_t2 window_x97 1.0
 x97_v2_t2 bottleneck_x97 0.5808255381103359
 x98_v2_t2 obj 0.08904034610588177
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x98_v2_t2 bottleneck_x98 0.6365125649692287
 x99_v3_t2 obj 0.09757667495955878
 x99_v3_t2 one_v3 1.0
 x99_v3_t2 teammax_t2 1.0
 x99_v3_t2 teammin_t2 -1.0
 x99_v3_t2 slots_t2 -1.0
 x99_v3_t2 window_x99 1.0
 x99_v3_t2 bottleneck_x99 0.600043201563646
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
 x101_v3_t2 bottleneck_x101 0.7848428612950132
 x102_v3_t2 obj 0.1266310043994434
 x102_v3_t2 one_v3 1.0
 x102_v3_t2 teammax_t2 1.0
 x102_v3_t2 teammin_t2 -1.0
 x102_v3_t2 slots_t2 -1.0
 x102_v3_t2 window_x102 1.0
 x102_v3_t2 bottleneck_x102 0.7132854997829655
 x103_v3_t2 obj 0.10855456414464018
 x103_v3_t2 one_v3 1.0
 x103_v3_t2 teammax_t2 1.0
 x103_v3_t2 teammin_t2 -1.0
 x103_v3_t2 slots_t2 -1.0
 x103_v3_t2 window_x103 1.0
 x103_v3_t2 bottleneck_x103 0.6483361342630006
 x104_v3_t2 obj 0.10182707956743786
 x104_v3_t2 one_v3 1.0
 x104_v3_t2 teammax_t2 1.0
 x104_v3_t2 teammin_t2 -1.0
 x104_v3_t2 slots_t2 -1.0
 x104_v3_t2 window_x104 1.0
 x104_v3_t2 bottleneck_x104 0.6164187468508221
 x105_v3_t2 obj 0.09722933634618759
 x105_v3_t2 one_v3 1.0
 x105_v3_t2 teammax_t2 1.0
 x105_v3_t2 teammin_t2 -1.0
 x105_v3_t2 slots_t2 -1.0
 x105_v3_t2 window_x105 1.0
 x105_v3_t2 bottleneck_x105 0.6131402711510591
 x106_v3_t2 obj 0.09827582411277229
 x106_v3_t2 one_v3 1.0
 x106_v3_t2 teammax_t2 1.0
 x106_v3_t2 teammin_t2 -1.0
 x106_v3_t2 slots_t2 -1.0
 x106_v3_t2 window_x106 1.0
 x106_v3_t2 bottleneck_x106 0.6331698814684019
 x107_v3_t2 obj 0.10043339194518534
 x107_v3_t2 one_v3 1.0
 x107_v3_t2 teammax_t2 1.0
 x107_v3_t2 teammin_t2 -1.0
 x107_v3_t2 slots_t2 -1.0
 x107_v3_t2 window_x107 1.0
 x107_v3_t2 bottleneck_x107 0.670088843661875
 x108_v4_t2 obj 0.20086501806216137
 x108_v4_t2 one_v4 1.0
 x108_v4_t2 teammax_t2 1.0
 x108_v4_t2 teammin_t2 -1.0
 x108_v4_t2 slots_t2 -1.0
 x108_v4_t2 window_x108 1.0
 x108_v4_t2 bottleneck_x108 0.431058552179135
 x109_v4_t2 obj 0.1922207140690694
 x109_v4_t2 one_v4 1.0
 x109_v4_t2 teammax_t2 1.0
 x109_v4_t2 teammin_t2 -1.0
 x109_v4_t2 slots_t2 -1.0
 x109_v4_t2 window_x109 1.0
 x109_v4_t2 bottleneck_x109 0.43148871623243046
 x110_v4_t2 obj 0.20271885846453788
 x110_v4_t2 one_v4 1.0
 x110_v4_t2 teammax_t2 1.0
 x110_v4_t2 teammin_t2 -1.0
 x110_v4_t2 slots_t2 -1.0
 x110_v4_t2 window_x110 1.0
 x110_v4_t2 bottleneck_x110 0.4309422305913556
 x111_v4_t2 obj 0.18351803816111992
 x111_v4_t2 one_v4 1.0
 x111_v4_t2 teammax_t2 1.0
 x111_v4_t2 teammin_t2 -1.0
 x111_v4_t2 slots_t2 -1.0
 x111_v4_t2 window_x111 1.0
 x111_v4_t2 bottleneck_x111 0.43209453976088863
 x112_v4_t2 obj 0.09598704897398662
 x112_v4_t2 one_v4 1.0
 x112_v4_t2 teammax_t2 1.0
 x112_v4_t2 teammin_t2 -1.0
 x112_v4_t2 slots_t2 -1.0
 x112_v4_t2 window_x112 1.0
 x112_v4_t2 bottleneck_x112 0.5714339088064072
 x113_v0_t3 obj 0.04535337312463136
 x113_v0_t3 one_v0 1.0
 x113_v0_t3 teammax_t3 1.0
 x113_v0_t3 teammin_t3 -1.0
 x113_v0_t3 slots_t3 -1.0
 x113_v0_t3 window_x113 1.0
 x113_v0_t3 bottleneck_x113 0.33580193825165505
 x114_v0_t3 obj 0.04632616719132122
 x114_v0_t3 one_v0 1.0
 x114_v0_t3 teammax_t3 1.0
 x114_v0_t3 teammin_t3 -1.0
 x114_v0_t3 slots_t3 -1.0
 x114_v0_t3 window_x114 1.0
 x114_v0_t3 bottleneck_x114 0.3178191394157447
 x115_v0_t3 obj 0.05163247084063513
 x115_v0_t3 one_v0 1.0
 x115_v0_t3 teammax_t3 1.0
 x115_v0_t3 teammin_t3 -1.0
 x115_v0_t3 slots_t3 -1.0
 x115_v0_t3 window_x115 1.0
 x115_v0_t3 bottleneck_x115 0.3207213585843837
 x116_v0_t3 obj 0.05855939328228313
 x116_v0_t3 one_v0 1.0
 x116_v0_t3 teammax_t3 1.0
 x116_v0_t3 teammin_t3 -1.0
 x116_v0_t3 slots_t3 -1.0
 x116_v0_t3 window_x116 1.0
 x116_v0_t3 bottleneck_x116 0.3294648881898311
 x117_v0_t3 obj 0.11773305596254137
 x117_v0_t3 one_v0 1.0
 x117_v0_t3 teammax_t3 1.0
 x117_v0_t3 teammin_t3 -1.0
 x117_v0_t3 slots_t3 -1.0
 x117_v0_t3 window_x117 1.0
 x117_v0_t3 bottleneck_x117 0.6637400364175534
 x118_v0_t3 obj 0.04567981699806608
 x118_v0_t3 one_v0 1.0
 x118_v0_t3 teammax_t3 1.0
 x118_v0_t3 teammin_t3 -1.0
 x118_v0_t3 slots_t3 -1.0
 x118_v0_t3 window_x118 1.0
 x118_v0_t3 bottleneck_x118 0.4340857805123475
 x119_v0_t3 obj 0.04485322999169134
 x119_v0_t3 one_v0 1.0
 x119_v0_t3 teammax_t3 1.0
 x119_v0_t3 teammin_t3 -1.0
 x119_v0_t3 slots_t3 -1.0
 x119_v0_t3 window_x119 1.0
 x119_v0_t3 bottleneck_x119 0.3809344017291724
 x120_v1_t3 obj 0.054871564273741284
 x120_v1_t3 one_v1 1.0
 x120_v1_t3 teammax_t3 1.0
 x120_v1_t3 teammin_t3 -1.0
 x120_v1_t3 slots_t3 -1.0
 x120_v1_t3 window_x120 1.0
 x120_v1_t3 bottleneck_x120 0.4455298750565408
 x121_v1_t3 obj 0.08519068345609626
 x121_v1_t3 one_v1 1.0
 x121_v1_t3 teammax_t3 1.0
 x121_v1_t3 teammin_t3 -1.0
 x121_v1_t3 slots_t3 -1.0
 x121_v1_t3 window_x121 1.0
 x121_v1_t3 bottleneck_x121 0.31738609660948486
 x122_v1_t3 obj 0.06008352070857358
 x122_v1_t3 one_v1 1.0
 x122_v1_t3 teammax_t3 1.0
 x122_v1_t3 teammin_t3 -1.0
 x122_v1_t3 slots_t3 -1.0
 x122_v1_t3 window_x122 1.0
 x122_v1_t3 bottleneck_x122 0.44380334905977686
 x123_v1_t3 obj 0.067424924083412
 x123_v1_t3 one_v1 1.0
 x123_v1_t3 teammax_t3 1.0
 x123_v1_t3 teammin_t3 -1.0
 x123_v1_t3 slots_t3 -1.0
 x123_v1_t3 window_x123 1.0
 x123_v1_t3 bottleneck_x123 0.45264118646246737
 x124_v1_t3 obj 0.09338991862616049
 x124_v1_t3 one_v1 1.0
 x124_v1_t3 teammax_t3 1.0
 x124_v1_t3 teammin_t3 -1.0
 x124_v1_t3 slots_t3 -1.0
 x124_v1_t3 window_x124 1.0
 x124_v1_t3 bottleneck_x124 0.474226912306286
 x125_v1_t3 obj 0.05741572450867151
 x125_v1_t3 one_v1 1.0
 x125_v1_t3 teammax_t3 1.0
 x125_v1_t3 teammin_t3 -1.0
 x125_v1_t3 slots_t3 -1.0
 x125_v1_t3 window_x125 1.0
 x125_v1_t3 bottleneck_x125 0.4974510894245826
 x126_v1_t3 obj 0.055028731511527235
 x126_v1_t3 one_v1 1.0
 x126_v1_t3 teammax_t3 1.0
 x126_v1_t3 teammin_t3 -1.0
 x126_v1_t3 slots_t3 -1.0
 x126_v1_t3 window_x126 1.0
 x126_v1_t3 bottleneck_x126 0.47359909020291346
 x127_v2_t3 obj 0.051451362112825805
 x127_v2_t3 one_v2 1.0
 x127_v2_t3 teammax_t3 1.0
 x127_v2_t3 teammin_t3 -1.0
 x127_v2_t3 slots_t3 -1.0
 x127_v2_t3 window_x127 1.0
 x127_v2_t3 bottleneck_x127 0.40317517036912864
 x128_v2_t3 obj 0.09312644384695451
 x128_v2_t3 one_v2 1.0
 x128_v2_t3 teammax_t3 1.0
 x128_v2_t3 teammin_t3 -1.0
 x128_v2_t3 slots_t3 -1.0
 x128_v2_t3 window_x128 1.0
 x128_v2_t3 bottleneck_x128 0.5036890148084777
 x129_v2_t3 obj 0.05981658496597858
 x129_v2_t3 one_v2 1.0
 x129_v2_t3 teammax_t3 1.0
 x129_v2_t3 teammin_t3 -1.0
 x129_v2_t3 slots_t3 -1.0
 x129_v2_t3 window_x129 1.0
 x129_v2_t3 bottleneck_x129 0.45404656902020624
 x130_v2_t3 obj 0.05457546968863165
 x130_v2_t3 one_v2 1.0
 x130_v2_t3 teammax_t3 1.0
 x130_v2_t3 teammin_t3 -1.0
 x130_v2_t3 slots_t3 -1.0
 x130_v2_t3 window_x130 1.0
 x130_v2_t3 bottleneck_x130 0.42919235004039824
 x131_v2_t3 obj 0.05258226546735163
 x131_v2_t3 one_v2 1.0
 x131_v2_t3 teammax_t3 1.0
 x131_v2_t3 teammin_t3 -1.0
 x131_v2_t3 slots_t3 -1.0
 x131_v2_t3 window_x131 1.0
 x131_v2_t3 bottleneck_x131 0.41451673640436626
 x132_v2_t3 obj 0.05177763795343966
 x132_v2_t3 one_v2 1.0
 x132_v2_t3 teammax_t3 1.0
 x132_v2_t3 teammin_t3 -1.0
 x132_v2_t3 slots_t3 -1.0
 x132_v2_t3 window_x132 1.0
 x132_v2_t3 bottleneck_x132 0.4083655411740329
 x133_v2_t3 obj 0.052673737654629356
 x133_v2_t3 one_v2 1.0
 x133_v2_t3 teammax_t3 1.0
 x133_v2_t3 teammin_t3 -1.0
 x133_v2_t3 slots_t3 -1.0
 x133_v2_t3 window_x133 1.0
 x133_v2_t3 bottleneck_x133 0.42612664958778584
 x134_v2_t3 obj 0.05694114822364419
 x134_v2_t3 one_v2 1.0
 x134_v2_t3 teammax_t3 1.0
 x134_v2_t3 teammin_t3 -1.0
 x134_v2_t3 slots_t3 -1.0
 x134_v2_t3 window_x134 1.0
 x134_v2_t3 bottleneck_x134 0.4883549518883659
 x135_v3_t3 obj 0.058118943879143826
 x135_v3_t3 one_v3 1.0
 x135_v3_t3 teammax_t3 1.0
 x135_v3_t3 teammin_t3 -1.0
 x135_v3_t3 slots_t3 -1.0
 x135_v3_t3 window_x135 1.0
 x135_v3_t3 bottleneck_x135 0.5087047690534989
 x136_v3_t3 obj 0.0589686643264082
 x136_v3_t3 one_v3 1.0
 x136_v3_t3 teammax_t3 1.0
 x136_v3_t3 teammin_t3 -1.0
 x136_v3_t3 slots_t3 -1.0
 x136_v3_t3 window_x136 1.0
 x136_v3_t3 bottleneck_x136 0.49051954481403776
 x137_v3_t3 obj 0.058276734951659324
 x137_v3_t3 one_v3 1.0
 x137_v3_t3 teammax_t3 1.0
 x137_v3_t3 teammin_t3 -1.0
 x137_v3_t3 slots_t3 -1.0
 x137_v3_t3 window_x137 1.0
 x137_v3_t3 bottleneck_x137 0.5823028563240996
 x138_v3_t3 obj 0.05743371143094295
 x138_v3_t3 one_v3 1.0
 x138_v3_t3 teammax_t3 1.0
 x138_v3_t3 teammin_t3 -1.0
 x138_v3_t3 slots_t3 -1.0
 x138_v3_t3 window_x138 1.0
 x138_v3_t3 bottleneck_x138 0.5378850142931407
 x139_v3_t3 obj 0.06011872055474281
 x139_v3_t3 one_v3 1.0
 x139_v3_t3 teammax_t3 1.0
 x139_v3_t3 teammin_t3 -1.0
 x139_v3_t3 slots_t3 -1.0
 x139_v3_t3 window_x139 1.0
 x139_v3_t3 bottleneck_x139 0.5012114231035929
 x140_v3_t3 obj 0.06656820994350399
 x140_v3_t3 one_v3 1.0
 x140_v3_t3 teammax_t3 1.0
 x140_v3_t3 teammin_t3 -1.0
 x140_v3_t3 slots_t3 -1.0
 x140_v3_t3 window_x140 1.0
 x140_v3_t3 bottleneck_x140 0.5240812745320051
 x141_v3_t3 obj 0.07920153887580611
 x141_v3_t3 one_v3 1.0
 x141_v3_t3 teammax_t3 1.0
 x141_v3_t3 teammin_t3 -1.0
 x141_v3_t3 slots_t3 -1.0
 x141_v3_t3 window_x141 1.0
 x141_v3_t3 bottleneck_x141 0.56659727221206
 x142_v3_t3 obj 0.13770101749773786
 x142_v3_t3 one_v3 1.0
 x142_v3_t3 teammax_t3 1.0
 x142_v3_t3 teammin_t3 -1.0
 x142_v3_t3 slots_t3 -1.0
 x142_v3_t3 window_x142 1.0
 x142_v3_t3 bottleneck_x142 0.6857427665814144
 x143_v3_t3 obj 0.06348739714698749
 x143_v3_t3 one_v3 1.0
 x143_v3_t3 teammax_t3 1.0
 x143_v3_t3 teammin_t3 -1.0
 x143_v3_t3 slots_t3 -1.0
 x143_v3_t3 window_x143 1.0
 x143_v3_t3 bottleneck_x143 0.672403892561252
 x144_v4_t3 obj 0.10199843540349048
 x144_v4_t3 one_v4 1.0
 x144_v4_t3 teammax_t3 1.0
 x144_v4_t3 teammin_t3 -1.0
 x144_v4_t3 slots_t3 -1.0
 x144_v4_t3 window_x144 1.0
 x144_v4_t3 bottleneck_x144 0.5179157674176751
 x145_v4_t3 obj 0.289506826424624
 x145_v4_t3 one_v4 1.0
 x145_v4_t3 teammax_t3 1.0
 x145_v4_t3 teammin_t3 -1.0
 x145_v4_t3 slots_t3 -1.0
 x145_v4_t3 window_x145 1.0
 x145_v4_t3 bottleneck_x145 0.4611549452723884
 x146_v4_t3 obj 0.1019545579065991
 x146_v4_t3 one_v4 1.0
 x146_v4_t3 teammax_t3 1.0
 x146_v4_t3 teammin_t3 -1.0
 x146_v4_t3 slots_t3 -1.0
 x146_v4_t3 window_x146 1.0
 x146_v4_t3 bottleneck_x146 0.5178425997153457
 x147_v4_t3 obj 0.10216816996133145
 x147_v4_t3 one_v4 1.0
 x147_v4_t3 teammax_t3 1.0
 x147_v4_t3 teammin_t3 -1.0
 x147_v4_t3 slots_t3 -1.0
 x147_v4_t3 window_x147 1.0
 x147_v4_t3 bottleneck_x147 0.51767421146478
 x148_v4_t3 obj 0.10483600407500132
 x148_v4_t3 one_v4 1.0
 x148_v4_t3 teammax_t3 1.0
 x148_v4_t3 teammin_t3 -1.0
 x148_v4_t3 slots_t3 -1.0
 x148_v4_t3 window_x148 1.0
 x148_v4_t3 bottleneck_x148 0.516430387711363
 x149_v4_t3 obj 0.1027826235321113
 x149_v4_t3 one_v4 1.0
 x149_v4_t3 teammax_t3 1.0
 x149_v4_t3 teammin_t3 -1.0
 x149_v4_t3 slots_t3 -1.0
 x149_v4_t3 window_x149 1.0
 x149_v4_t3 bottleneck_x149 0.5177558431743987
 x150_v4_t3 obj 0.10239984214971588
 x150_v4_t3 one_v4 1.0
 x150_v4_t3 teammax_t3 1.0
 x150_v4_t3 teammin_t3 -1.0
 x150_v4_t3 slots_t3 -1.0
 x150_v4_t3 window_x150 1.0
 x150_v4_t3 bottleneck_x150 0.5178957932233615
 x151_v0_t0 obj 0.10734315377820372
 x151_v0_t0 one_v0 1.0
 x151_v0_t0 teammax_t0 1.0
 x151_v0_t0 teammin_t0 -1.0
 x151_v0_t0 slots_t0 -1.0
 x151_v0_t0 window_x151 1.0
 x151_v0_t0 bottleneck_x151 0.3019568218227219
 x152_v0_t0 obj 0.08350069255689982
 x152_v0_t0 one_v0 1.0
 x152_v0_t0 teammax_t0 1.0
 x152_v0_t0 teammin_t0 -1.0
 x152_v0_t0 slots_t0 -1.0
 x152_v0_t0 window_x152 1.0
 x152_v0_t0 bottleneck_x152 0.5254748130503961
 x153_v0_t0 obj 0.10787780554755827
 x153_v0_t0 one_v0 1.0
 x153_v0_t0 teammax_t0 1.0
 x153_v0_t0 teammin_t0 -1.0
 x153_v0_t0 slots_t0 -1.0
 x153_v0_t0 window_x153 1.0
 x153_v0_t0 bottleneck_x153 0.3783254092004533
 x154_v0_t0 obj 0.064644380370832
 x154_v0_t0 one_v0 1.0
 x154_v0_t0 teammax_t0 1.0
 x154_v0_t0 teammin_t0 -1.0
 x154_v0_t0 slots_t0 -1.0
 x154_v0_t0 window_x154 1.0
 x154_v0_t0 bottleneck_x154 0.6125977613511441
 x155_v0_t0 obj 0.08403534432625438
 x155_v0_t0 one_v0 1.0
 x155_v0_t0 teammax_t0 1.0
 x155_v0_t0 teammin_t0 -1.0
 x155_v0_t0 slots_t0 -1.0
 x155_v0_t0 window_x155 1.0
 x155_v0_t0 bottleneck_x155 0.6018434004281275
 x156_v1_t0 obj 0.16270926032051486
 x156_v1_t0 one_v1 1.0
 x156_v1_t0 teammax_t0 1.0
 x156_v1_t0 teammin_t0 -1.0
 x156_v1_t0 slots_t0 -1.0
 x156_v1_t0 window_x156 1.0
 x156_v1_t0 bottleneck_x156 0.5310690487927935
 x157_v1_t0 obj 0.16394487430328186
 x157_v1_t0 one_v1 1.0
 x157_v1_t0 teammax_t0 1.0
 x157_v1_t0 teammin_t0 -1.0
 x157_v1_t0 slots_t0 -1.0
 x157_v1_t0 window_x157 1.0
 x157_v1_t0 bottleneck_x157 0.5334115164217296
 x158_v1_t0 obj 0.1388660686784054
 x158_v1_t0 one_v1 1.0
 x158_v1_t0 teammax_t0 1.0
 x158_v1_t0 teammin_t0 -1.0
 x158_v1_t0 slots_t0 -1.0
 x158_v1_t0 window_x158 1.0
 x158_v1_t0 bottleneck_x158 0.5601522127899983
 x159_v1_t0 obj 0.1418994493404502
 x159_v1_t0 one_v1 1.0
 x159_v1_t0 teammax_t0 1.0
 x159_v1_t0 teammin_t0 -1.0
 x159_v1_t0 slots_t0 -1.0
 x159_v1_t0 window_x159 1.0
 x159_v1_t0 bottleneck_x159 0.552391017855343
 x160_v1_t0 obj 0.11395548506554497
 x160_v1_t0 one_v1 1.0
 x160_v1_t0 teammax_t0 1.0
 x160_v1_t0 teammin_t0 -1.0
 x160_v1_t0 slots_t0 -1.0
 x160_v1_t0 window_x160 1.0
 x160_v1_t0 bottleneck_x160 0.46165516199832807
 x161_v2_t0 obj 0.14692572414608515
 x161_v2_t0 one_v2 1.0
 x161_v2_t0 teammax_t0 1.0
 x161_v2_t0 teammin_t0 -1.0
 x161_v2_t0 slots_t0 -1.0
 x161_v2_t0 window_x161 1.0
 x161_v2_t0 bottleneck_x161 0.2680199895148859
 x162_v2_t0 obj 0.12382592539070979
 x162_v2_t0 one_v2 1.0
 x162_v2_t0 teammax_t0 1.0
 x162_v2_t0 teammin_t0 -1.0
 x162_v2_t0 slots_t0 -1.0
 x162_v2_t0 window_x162 1.0
 x162_v2_t0 bottleneck_x162 0.5791258857852443
 x163_v2_t0 obj 0.12397614982686835
 x163_v2_t0 one_v2 1.0
 x163_v2_t0 teammax_t0 1.0
 x163_v2_t0 teammin_t0 -1.0
 x163_v2_t0 slots_t0 -1.0
 x163_v2_t0 window_x163 1.0
 x163_v2_t0 bottleneck_x163 0.5909126787202548
 x164_v2_t0 obj 0.09610579201817601
 x164_v2_t0 one_v2 1.0
 x164_v2_t0 teammax_t0 1.0
 x164_v2_t0 teammin_t0 -1.0
 x164_v2_t0 slots_t0 -1.0
 x164_v2_t0 window_x164 1.0
 x164_v2_t0 bottleneck_x164 0.6126267455794928
 x165_v2_t0 obj 0.09625601645433454
 x165_v2_t0 one_v2 1.0
 x165_v2_t0 teammax_t0 1.0
 x165_v2_t0 teammin_t0 -1.0
 x165_v2_t0 slots_t0 -1.0
 x165_v2_t0 window_x165 1.0
 x165_v2_t0 bottleneck_x165 0.6244135385145033
 x166_v3_t0 obj 0.4922201653464337
 x166_v3_t0 one_v3 1.0
 x166_v3_t0 teammax_t0 1.0
 x166_v3_t0 teammin_t0 -1.0
 x166_v3_t0 slots_t0 -1.0
 x166_v3_t0 window_x166 1.0
 x166_v3_t0 bottleneck_x166 0.34048766950462445
 x167_v3_t0 obj 0.13711264438874105
 x167_v3_t0 one_v3 1.0
 x167_v3_t0 teammax_t0 1.0
 x167_v3_t0 teammin_t0 -1.0
 x167_v3_t0 slots_t0 -1.0
 x167_v3_t0 window_x167 1.0
 x167_v3_t0 bottleneck_x167 0.43975350852031886
 x168_v3_t0 obj 0.13711264438874105
 x168_v3_t0 one_v3 1.0
 x168_v3_t0 teammax_t0 1.0
 x168_v3_t0 teammin_t0 -1.0
 x168_v3_t0 slots_t0 -1.0
 x168_v3_t0 window_x168 1.0
 x168_v3_t0 bottleneck_x168 0.43975350852031886
 x169_v3_t0 obj 0.10643534503208454
 x169_v3_t0 one_v3 1.0
 x169_v3_t0 teammax_t0 1.0
 x169_v3_t0 teammin_t0 -1.0
 x169_v3_t0 slots_t0 -1.0
 x169_v3_t0 window_x169 1.0
 x169_v3_t0 bottleneck_x169 0.7222527874840535
 x170_v3_t0 obj 0.10645437714155226
 x170_v3_t0 one_v3 1.0
 x170_v3_t0 teammax_t0 1.0
 x170_v3_t0 teammin_t0 -1.0
 x170_v3_t0 slots_t0 -1.0
 x170_v3_t0 window_x170 1.0
 x170_v3_t0 bottleneck_x170 0.7244935732223937
 x171_v4_t0 obj 0.13308585636914733
 x171_v4_t0 one_v4 1.0
 x171_v4_t0 teammax_t0 1.0
 x171_v4_t0 teammin_t0 -1.0
 x171_v4_t0 slots_t0 -1.0
 x171_v4_t0 window_x171 1.0
 x171_v4_t0 bottleneck_x171 0.5147383107361229
 x172_v4_t0 obj 0.13116895036751677
 x172_v4_t0 one_v4 1.0
 x172_v4_t0 teammax_t0 1.0
 x172_v4_t0 teammin_t0 -1.0
 x172_v4_t0 slots_t0 -1.0
 x172_v4_t0 window_x172 1.0
 x172_v4_t0 bottleneck_x172 0.6395886635787406
 x173_v4_t0 obj 0.1962399251152106
 x173_v4_t0 one_v4 1.0
 x173_v4_t0 teammax_t0 1.0
 x173_v4_t0 teammin_t0 -1.0
 x173_v4_t0 slots_t0 -1.0
 x173_v4_t0 window_x173 1.0
 x173_v4_t0 bottleneck_x173 0.7450426618671687
 x174_v4_t0 obj 0.5433483231929433
 x174_v4_t0 one_v4 1.0
 x174_v4_t0 teammax_t0 1.0
 x174_v4_t0 teammin_t0 -1.0
 x174_v4_t0 slots_t0 -1.0
 x174_v4_t0 window_x174 1.0
 x174_v4_t0 bottleneck_x174 0.7463341080196388
 x175_v4_t0 obj 0.1685197917426768
 x175_v4_t0 one_v4 1.0
 x175_v4_t0 teammax_t0 1.0
 x175_v4_t0 teammin_t0 -1.0
 x175_v4_t0 slots_t0 -1.0
 x175_v4_t0 window_x175 1.0
 x175_v4_t0 bottleneck_x175 0.7803302341837772
 x176_v0_t1 obj 0.04585167634826785
 x176_v0_t1 one_v0 1.0
 x176_v0_t1 teammax_t1 1.0
 x176_v0_t1 teammin_t1 -1.0
 x176_v0_t1 slots_t1 -1.0
 x176_v0_t1 window_x176 1.0
 x176_v0_t1 bottleneck_x176 0.5184435267747942
 x177_v0_t1 obj 0.04474691202180814
 x177_v0_t1 one_v0 1.0
 x177_v0_t1 teammax_t1 1.0
 x177_v0_t1 teammin_t1 -1.0
 x177_v0_t1 slots_t1 -1.0
 x177_v0_t1 window_x177 1.0
 x177_v0_t1 bottleneck_x177 0.5404422776237968
 x178_v0_t1 obj 0.04638632811762243
 x178_v0_t1 one_v0 1.0
 x178_v0_t1 teammax_t1 1.0
 x178_v0_t1 teammin_t1 -1.0
 x178_v0_t1 slots_t1 -1.0
 x178_v0_t1 window_x178 1.0
 x178_v0_t1 bottleneck_x178 0.5948121141525257
 x179_v0_t1 obj 0.04454767636051311
 x179_v0_t1 one_v0 1.0
 x179_v0_t1 teammax_t1 1.0
 x179_v0_t1 teammin_t1 -1.0
 x179_v0_t1 slots_t1 -1.0
 x179_v0_t1 window_x179 1.0
 x179_v0_t1 bottleneck_x179 0.6053081685778817
 x180_v0_t1 obj 0.046696888297167456
 x180_v0_t1 one_v0 1.0
 x180_v0_t1 teammax_t1 1.0
 x180_v0_t1 teammin_t1 -1.0
 x180_v0_t1 slots_t1 -1.0
 x180_v0_t1 window_x180 1.0
 x180_v0_t1 bottleneck_x180 0.6139844676274648
 x181_v1_t1 obj 0.10174361213702704
 x181_v1_t1 one_v1 1.0
 x181_v1_t1 teammax_t1 1.0
 x181_v1_t1 teammin_t1 -1.0
 x181_v1_t1 slots_t1 -1.0
 x181_v1_t1 window_x181 1.0
 x181_v1_t1 bottleneck_x181 0.5541253959823396
 x182_v1_t1 obj 0.10297922611979406
 x182_v1_t1 one_v1 1.0
 x182_v1_t1 teammax_t1 1.0
 x182_v1_t1 teammin_t1 -1.0
 x182_v1_t1 slots_t1 -1.0
 x182_v1_t1 window_x182 1.0
 x182_v1_t1 bottleneck_x182 0.5564678636112756
 x183_v1_t1 obj 0.10065429905988844
 x183_v1_t1 one_v1 1.0
 x183_v1_t1 teammax_t1 1.0
 x183_v1_t1 teammin_t1 -1.0
 x183_v1_t1 slots_t1 -1.0
 x183_v1_t1 window_x183 1.0
 x183_v1_t1 bottleneck_x183 0.5729814681386275
 x184_v1_t1 obj 0.10188991304265543
 x184_v1_t1 one_v1 1.0
 x184_v1_t1 teammax_t1 1.0
 x184_v1_t1 teammin_t1 -1.0
 x184_v1_t1 slots_t1 -1.0
 x184_v1_t1 window_x184 1.0
 x184_v1_t1 bottleneck_x184 0.5753239357675636
 x185_v1_t1 obj 0.053495784815471153
 x185_v1_t1 one_v1 1.0
 x185_v1_t1 teammax_t1 1.0
 x185_v1_t1 teammin_t1 -1.0
 x185_v1_t1 slots_t1 -1.0
 x185_v1_t1 window_x185 1.0
 x185_v1_t1 bottleneck_x185 0.6492111728720538
 x186_v2_t1 obj 0.052947163681451574
 x186_v2_t1 one_v2 1.0
 x186_v2_t1 teammax_t1 1.0
 x186_v2_t1 teammin_t1 -1.0
 x186_v2_t1 slots_t1 -1.0
 x186_v2_t1 window_x186 1.0
 x186_v2_t1 bottleneck_x186 0.6056844629276327
 x187_v2_t1 obj 0.053097388117610125
 x187_v2_t1 one_v2 1.0
 x187_v2_t1 teammax_t1 1.0
 x187_v2_t1 teammin_t1 -1.0
 x187_v2_t1 slots_t1 -1.0
 x187_v2_t1 window_x187 1.0
 x187_v2_t1 bottleneck_x187 0.6174712558626432
 x188_v2_t1 obj 0.05168072652672946
 x188_v2_t1 one_v2 1.0
 x188_v2_t1 teammax_t1 1.0
 x188_v2_t1 teammin_t1 -1.0
 x188_v2_t1 slots_t1 -1.0
 x188_v2_t1 window_x188 1.0
 x188_v2_t1 bottleneck_x188 0.627404748576015
 x189_v2_t1 obj 0.05183095096288801
 x189_v2_t1 one_v2 1.0
 x189_v2_t1 teammax_t1 1.0
 x189_v2_t1 teammin_t1 -1.0
 x189_v2_t1 slots_t1 -1.0
 x189_v2_t1 window_x189 1.0
 x189_v2_t1 bottleneck_x189 0.6391915415110256
 x190_v2_t1 obj 0.053863792236671273
 x190_v2_t1 one_v2 1.0
 x190_v2_t1 teammax_t1 1.0
 x190_v2_t1 teammin_t1 -1.0
 x190_v2_t1 slots_t1 -1.0
 x190_v2_t1 window_x190 1.0
 x190_v2_t1 bottleneck_x190 0.673632802051691
 x191_v3_t1 obj 0.058176151528292676
 x191_v3_t1 one_v3 1.0
 x191_v3_t1 teammax_t1 1.0
 x191_v3_t1 teammin_t1 -1.0
 x191_v3_t1 slots_t1 -1.0
 x191_v3_t1 window_x191 1.0
 x191_v3_t1 bottleneck_x191 0.7134069757179737
 x192_v3_t1 obj 0.05819518363776039
 x192_v3_t1 one_v3 1.0
 x192_v3_t1 teammax_t1 1.0
 x192_v3_t1 teammin_t1 -1.0
 x192_v3_t1 slots_t1 -1.0
 x192_v3_t1 window_x192 1.0
 x192_v3_t1 bottleneck_x192 0.7156477614563138
 x193_v3_t1 obj 0.05676004452801249
 x193_v3_t1 one_v3 1.0
 x193_v3_t1 teammax_t1 1.0
 x193_v3_t1 teammin_t1 -1.0
 x193_v3_t1 slots_t1 -1.0
 x193_v3_t1 window_x193 1.0
 x193_v3_t1 bottleneck_x193 0.7410828235602674
 x194_v3_t1 obj 0.056779076637480205
 x194_v3_t1 one_v3 1.0
 x194_v3_t1 teammax_t1 1.0
 x194_v3_t1 teammin_t1 -1.0
 x194_v3_t1 slots_t1 -1.0
 x194_v3_t1 window_x194 1.0
 x194_v3_t1 bottleneck_x194 0.7433236092986075
 x195_v3_t1 obj 0.05785730175020684
 x195_v3_t1 one_v3 1.0
 x195_v3_t1 teammax_t1 1.0
 x195_v3_t1 teammin_t1 -1.0
 x195_v3_t1 slots_t1 -1.0
 x195_v3_t1 window_x195 1.0
 x195_v3_t1 bottleneck_x195 0.7095415650169228
 x196_v4_t1 obj 0.427196048584019
 x196_v4_t1 one_v4 1.0
 x196_v4_t1 teammax_t1 1.0
 x196_v4_t1 teammin_t1 -1.0
 x196_v4_t1 slots_t1 -1.0
 x196_v4_t1 window_x196 1.0
 x196_v4_t1 bottleneck_x196 0.49855935682112873
 x197_v4_t1 obj 0.427196048584019
 x197_v4_t1 one_v4 1.0
 x197_v4_t1 teammax_t1 1.0
 x197_v4_t1 teammin_t1 -1.0
 x197_v4_t1 slots_t1 -1.0
 x197_v4_t1 window_x197 1.0
 x197_v4_t1 bottleneck_x197 0.49855935682112873
 x198_v4_t1 obj 0.427196048584019
 x198_v4_t1 one_v4 1.0
 x198_v4_t1 teammax_t1 1.0
 x198_v4_t1 teammin_t1 -1.0
 x198_v4_t1 slots_t1 -1.0
 x198_v4_t1 window_x198 1.0
 x198_v4_t1 bottleneck_x198 0.49855935682112873
 x199_v4_t1 obj 0.427196048584019
 x199_v4_t1 one_v4 1.0
 x199_v4_t1 teammax_t1 1.0
 x199_v4_t1 teammin_t1 -1.0
 x199_v4_t1 slots_t1 -1.0
 x199_v4_t1 window_x199 1.0
 x199_v4_t1 bottleneck_x199 0.49855935682112873
 x200_v4_t1 obj 0.427196048584019
 x200_v4_t1 one_v4 1.0
 x200_v4_t1 teammax_t1 1.0
 x200_v4_t1 teammin_t1 -1.0
 x200_v4_t1 slots_t1 -1.0
 x200_v4_t1 window_x200 1.0
 x200_v4_t1 bottleneck_x200 0.49855935682112873
 x201_v0_t2 obj 0.07862172584789008
 x201_v0_t2 one_v0 1.0
 x201_v0_t2 teammax_t2 1.0
 x201_v0_t2 teammin_t2 -1.0
 x201_v0_t2 slots_t2 -1.0
 x201_v0_t2 window_x201 1.0
 x201_v0_t2 bottleneck_x201 0.6554233510830061
 x202_v0_t2 obj 0.07860559185720202
 x202_v0_t2 one_v0 1.0
 x202_v0_t2 teammax_t2 1.0
 x202_v0_t2 teammin_t2 -1.0
 x202_v0_t2 slots_t2 -1.0
 x202_v0_t2 window_x202 1.0
 x202_v0_t2 bottleneck_x202 0.6615589496714795
 x203_v0_t2 obj 0.07865742919332498
 x203_v0_t2 one_v0 1.0
 x203_v0_t2 teammax_t2 1.0
 x203_v0_t2 teammin_t2 -1.0
 x203_v0_t2 slots_t2 -1.0
 x203_v0_t2 window_x203 1.0
 x203_v0_t2 bottleneck_x203 0.6660450922121496
 x204_v0_t2 obj 0.07956755679150317
 x204_v0_t2 one_v0 1.0
 x204_v0_t2 teammax_t2 1.0
 x204_v0_t2 teammin_t2 -1.0
 x204_v0_t2 slots_t2 -1.0
 x204_v0_t2 window_x204 1.0
 x204_v0_t2 bottleneck_x204 0.6557610869258971
 x205_v0_t2 obj 0.07955142280081509
 x205_v0_t2 one_v0 1.0
 x205_v0_t2 teammax_t2 1.0
 x205_v0_t2 teammin_t2 -1.0
 x205_v0_t2 slots_t2 -1.0
 x205_v0_t2 window_x205 1.0
 x205_v0_t2 bottleneck_x205 0.6618966855143705
 x206_v1_t2 obj 0.07540952206429909
 x206_v1_t2 one_v1 1.0
 x206_v1_t2 teammax_t2 1.0
 x206_v1_t2 teammin_t2 -1.0
 x206_v1_t2 slots_t2 -1.0
 x206_v1_t2 window_x206 1.0
 x206_v1_t2 bottleneck_x206 0.3270818901828052
 x207_v1_t2 obj 0.07664513604706606
 x207_v1_t2 one_v1 1.0
 x207_v1_t2 teammax_t2 1.0
 x207_v1_t2 teammin_t2 -1.0
 x207_v1_t2 slots_t2 -1.0
 x207_v1_t2 window_x207 1.0
 x207_v1_t2 bottleneck_x207 0.3294243578117413
 x208_v1_t2 obj 0.07634212460310638
 x208_v1_t2 one_v1 1.0
 x208_v1_t2 teammax_t2 1.0
 x208_v1_t2 teammin_t2 -1.0
 x208_v1_t2 slots_t2 -1.0
 x208_v1_t2 window_x208 1.0
 x208_v1_t2 bottleneck_x208 0.32737137804814037
 x209_v1_t2 obj 0.07757773858587333
 x209_v1_t2 one_v1 1.0
 x209_v1_t2 teammax_t2 1.0
 x209_v1_t2 teammin_t2 -1.0
 x209_v1_t2 slots_t2 -1.0
 x209_v1_t2 window_x209 1.0
 x209_v1_t2 bottleneck_x209 0.32971384567707646
 x210_v1_t2 obj 0.07807337519611313
 x210_v1_t2 one_v1 1.0
 x210_v1_t2 teammax_t2 1.0
 x210_v1_t2 teammin_t2 -1.0
 x210_v1_t2 slots_t2 -1.0
 x210_v1_t2 window_x210 1.0
 x210_v1_t2 bottleneck_x210 0.32737137804814037
 x211_v2_t2 obj 0.08890943032406824
 x211_v2_t2 one_v2 1.0
 x211_v2_t2 teammax_t2 1.0
 x211_v2_t2 teammin_t2 -1.0
 x211_v2_t2 slots_t2 -1.0
 x211_v2_t2 window_x211 1.0
 x211_v2_t2 bottleneck_x211 0.6273351944342107
 x212_v2_t2 obj 0.0899936755521125
 x212_v2_t2 one_v2 1.0
 x212_v2_t2 teammax_t2 1.0
 x212_v2_t2 teammin_t2 -1.0
 x212_v2_t2 slots_t2 -1.0
 x212_v2_t2 window_x212 1.0
 x212_v2_t2 bottleneck_x212 0.62766865513985
 x213_v2_t2 obj 0.08967565805228392
 x213_v2_t2 one_v2 1.0
 x213_v2_t2 teammax_t2 1.0
 x213_v2_t2 teammin_t2 -1.0
 x213_v2_t2 slots_t2 -1.0
 x213_v2_t2 window_x213 1.0
 x213_v2_t2 bottleneck_x213 0.6644435292731893
 x214_v2_t2 obj 0.08986649889916723
 x214_v2_t2 one_v2 1.0
 x214_v2_t2 teammax_t2 1.0
 x214_v2_t2 teammin_t2 -1.0
 x214_v2_t2 slots_t2 -1.0
 x214_v2_t2 window_x214 1.0
 x214_v2_t2 bottleneck_x214 0.675493029663338
 x215_v2_t2 obj 0.09075990328032818
 x215_v2_t2 one_v2 1.0
 x215_v2_t2 teammax_t2 1.0
 x215_v2_t2 teammin_t2 -1.0
 x215_v2_t2 slots_t2 -1.0
 x215_v2_t2 window_x215 1.0
 x215_v2_t2 bottleneck_x215 0.6647769899788285
 x216_v3_t2 obj 0.0979632454199772
 x216_v3_t2 one_v3 1.0
 x216_v3_t2 teammax_t2 1.0
 x216_v3_t2 teammin_t2 -1.0
 x216_v3_t2 slots_t2 -1.0
 x216_v3_t2 window_x216 1.0
 x216_v3_t2 bottleneck_x216 0.6628299032044518
 x217_v3_t2 obj 0.0979632454199772
 x217_v3_t2 one_v3 1.0
 x217_v3_t2 teammax_t2 1.0
 x217_v3_t2 teammin_t2 -1.0
 x217_v3_t2 slots_t2 -1.0
 x217_v3_t2 window_x217 1.0
 x217_v3_t2 bottleneck_x217 0.6628299032044518
 x218_v3_t2 obj 0.0979632454199772
 x218_v3_t2 one_v3 1.0
 x218_v3_t2 teammax_t2 1.0
 x218_v3_t2 teammin_t2 -1.0
 x218_v3_t2 slots_t2 -1.0
 x218_v3_t2 window_x218 1.0
 x218_v3_t2 bottleneck_x218 0.6628299032044518
 x219_v3_t2 obj 0.0979632454199772
 x219_v3_t2 one_v3 1.0
 x219_v3_t2 teammax_t2 1.0
 x219_v3_t2 teammin_t2 -1.0
 x219_v3_t2 slots_t2 -1.0
 x219_v3_t2 window_x219 1.0
 x219_v3_t2 bottleneck_x219 0.6628299032044518
 x220_v3_t2 obj 0.0979632454199772
 x220_v3_t2 one_v3 1.0
 x220_v3_t2 teammax_t2 1.0
 x220_v3_t2 teammin_t2 -1.0
 x220_v3_t2 slots_t2 -1.0
 x220_v3_t2 window_x220 1.0
 x220_v3_t2 bottleneck_x220 0.6628299032044518
 x221_v4_t2 obj 0.3090284063759954
 x221_v4_t2 one_v4 1.0
 x221_v4_t2 teammax_t2 1.0
 x221_v4_t2 teammin_t2 -1.0
 x221_v4_t2 slots_t2 -1.0
 x221_v4_t2 window_x221 1.0
 x221_v4_t2 bottleneck_x221 0.4861084351240139
 x222_v4_t2 obj 0.3090284063759954
 x222_v4_t2 one_v4 1.0
 x222_v4_t2 teammax_t2 1.0
 x222_v4_t2 teammin_t2 -1.0
 x222_v4_t2 slots_t2 -1.0
 x222_v4_t2 window_x222 1.0
 x222_v4_t2 bottleneck_x222 0.4861084351240139
 x223_v4_t2 obj 0.3090284063759954
 x223_v4_t2 one_v4 1.0
 x223_v4_t2 teammax_t2 1.0
 x223_v4_t2 teammin_t2 -1.0
 x223_v4_t2 slots_t2 -1.0
 x223_v4_t2 window_x223 1.0
 x223_v4_t2 bottleneck_x223 0.4861084351240139
 x224_v4_t2 obj 0.3090284063759954
 x224_v4_t2 one_v4 1.0
 x224_v4_t2 teammax_t2 1.0
 x224_v4_t2 teammin_t2 -1.0
 x224_v4_t2 slots_t2 -1.0
 x224_v4_t2 window_x224 1.0
 x224_v4_t2 bottleneck_x224 0.4861084351240139
 x225_v4_t2 obj 0.3090284063759954
 x225_v4_t2 one_v4 1.0
 x225_v4_t2 teammax_t2 1.0
 x225_v4_t2 teammin_t2 -1.0
 x225_v4_t2 slots_t2 -1.0
 x225_v4_t2 window_x225 1.0
 x225_v4_t2 bottleneck_x225 0.4861084351240139
 x226_v0_t3 obj 0.04026239368499571
 x226_v0_t3 one_v0 1.0
 x226_v0_t3 teammax_t3 1.0
 x226_v0_t3 teammin_t3 -1.0
 x226_v0_t3 slots_t3 -1.0
 x226_v0_t3 window_x226 1.0
 x226_v0_t3 bottleneck_x226 0.3891489625139661
 x227_v0_t3 obj 0.042500786316473756
 x227_v0_t3 one_v0 1.0
 x227_v0_t3 teammax_t3 1.0
 x227_v0_t3 teammin_t3 -1.0
 x227_v0_t3 slots_t3 -1.0
 x227_v0_t3 window_x227 1.0
 x227_v0_t3 bottleneck_x227 0.3891489625139661
 x228_v0_t3 obj 0.04079704545435028
 x228_v0_t3 one_v0 1.0
 x228_v0_t3 teammax_t3 1.0
 x228_v0_t3 teammin_t3 -1.0
 x228_v0_t3 slots_t3 -1.0
 x228_v0_t3 window_x228 1.0
 x228_v0_t3 bottleneck_x228 0.46551754989169747
 x229_v0_t3 obj 0.04110760563389532
 x229_v0_t3 one_v0 1.0
 x229_v0_t3 teammax_t3 1.0
 x229_v0_t3 teammin_t3 -1.0
 x229_v0_t3 slots_t3 -1.0
 x229_v0_t3 window_x229 1.0
 x229_v0_t3 bottleneck_x229 0.48468990336663664
 x230_v0_t3 obj 0.043035438085828326
 x230_v0_t3 one_v0 1.0
 x230_v0_t3 teammax_t3 1.0
 x230_v0_t3 teammin_t3 -1.0
 x230_v0_t3 slots_t3 -1.0
 x230_v0_t3 window_x230 1.0
 x230_v0_t3 bottleneck_x230 0.46551754989169747
 x231_v1_t3 obj 0.09060370406337792
 x231_v1_t3 one_v1 1.0
 x231_v1_t3 teammax_t3 1.0
 x231_v1_t3 teammin_t3 -1.0
 x231_v1_t3 slots_t3 -1.0
 x231_v1_t3 window_x231 1.0
 x231_v1_t3 bottleneck_x231 0.36852575548501854
 x232_v1_t3 obj 0.09183931804614492
 x232_v1_t3 one_v1 1.0
 x232_v1_t3 teammax_t3 1.0
 x232_v1_t3 teammin_t3 -1.0
 x232_v1_t3 slots_t3 -1.0
 x232_v1_t3 window_x232 1.0
 x232_v1_t3 bottleneck_x232 0.3708682231139547
 x233_v1_t3 obj 0.13605376148075496
 x233_v1_t3 one_v1 1.0
 x233_v1_t3 teammax_t3 1.0
 x233_v1_t3 teammin_t3 -1.0
 x233_v1_t3 slots_t3 -1.0
 x233_v1_t3 window_x233 1.0
 x233_v1_t3 bottleneck_x233 0.40814042124886485
 x234_v1_t3 obj 0.13079333978191168
 x234_v1_t3 one_v1 1.0
 x234_v1_t3 teammax_t3 1.0
 x234_v1_t3 teammin_t3 -1.0
 x234_v1_t3 slots_t3 -1.0
 x234_v1_t3 window_x234 1.0
 x234_v1_t3 bottleneck_x234 0.43419109616737483
 x235_v1_t3 obj 0.13202895376467866
 x235_v1_t3 one_v1 1.0
 x235_v1_t3 teammax_t3 1.0
 x235_v1_t3 teammin_t3 -1.0
 x235_v1_t3 slots_t3 -1.0
 x235_v1_t3 window_x235 1.0
 x235_v1_t3 bottleneck_x235 0.436533563796311
 x236_v2_t3 obj 0.046539937213798135
 x236_v2_t3 one_v2 1.0
 x236_v2_t3 teammax_t3 1.0
 x236_v2_t3 teammin_t3 -1.0
 x236_v2_t3 slots_t3 -1.0
 x236_v2_t3 window_x236 1.0
 x236_v2_t3 bottleneck_x236 0.4780265387207391
 x237_v2_t3 obj 0.0466901616499567
 x237_v2_t3 one_v2 1.0
 x237_v2_t3 teammax_t3 1.0
 x237_v2_t3 teammin_t3 -1.0
 x237_v2_t3 slots_t3 -1.0
 x237_v2_t3 window_x237 1.0
 x237_v2_t3 bottleneck_x237 0.4898133316557497
 x238_v2_t3 obj 0.04910589949866322
 x238_v2_t3 one_v2 1.0
 x238_v2_t3 teammax_t3 1.0
 x238_v2_t3 teammin_t3 -1.0
 x238_v2_t3 slots_t3 -1.0
 x238_v2_t3 window_x238 1.0
 x238_v2_t3 bottleneck_x238 0.4780265387207391
 x239_v2_t3 obj 0.04925612393482177
 x239_v2_t3 one_v2 1.0
 x239_v2_t3 teammax_t3 1.0
 x239_v2_t3 teammin_t3 -1.0
 x239_v2_t3 slots_t3 -1.0
 x239_v2_t3 window_x239 1.0
 x239_v2_t3 bottleneck_x239 0.4898133316557497
 x240_v2_t3 obj 0.047456565769017835
 x240_v2_t3 one_v2 1.0
 x240_v2_t3 teammax_t3 1.0
 x240_v2_t3 teammin_t3 -1.0
 x240_v2_t3 slots_t3 -1.0
 x240_v2_t3 window_x240 1.0
 x240_v2_t3 bottleneck_x240 0.5459748778447974
 x241_v3_t3 obj 0.051011707387189284
 x241_v3_t3 one_v3 1.0
 x241_v3_t3 teammax_t3 1.0
 x241_v3_t3 teammin_t3 -1.0
 x241_v3_t3 slots_t3 -1.0
 x241_v3_t3 window_x241 1.0
 x241_v3_t3 bottleneck_x241 0.5507460722930609
 x242_v3_t3 obj 0.051030739496657006
 x242_v3_t3 one_v3 1.0
 x242_v3_t3 teammax_t3 1.0
 x242_v3_t3 teammin_t3 -1.0
 x242_v3_t3 slots_t3 -1.0
 x242_v3_t3 window_x242 1.0
 x242_v3_t3 bottleneck_x242 0.552986858031401
 x243_v3_t3 obj 0.053880919760265704
 x243_v3_t3 one_v3 1.0
 x243_v3_t3 teammax_t3 1.0
 x243_v3_t3 teammin_t3 -1.0
 x243_v3_t3 slots_t3 -1.0
 x243_v3_t3 window_x243 1.0
 x243_v3_t3 bottleneck_x243 0.5507460722930609
 x244_v3_t3 obj 0.05389995186973342
 x244_v3_t3 one_v3 1.0
 x244_v3_t3 teammax_t3 1.0
 x244_v3_t3 teammin_t3 -1.0
 x244_v3_t3 slots_t3 -1.0
 x244_v3_t3 window_x244 1.0
 x244_v3_t3 bottleneck_x244 0.552986858031401
 x245_v3_t3 obj 0.050692857609103456
 x245_v3_t3 one_v3 1.0
 x245_v3_t3 teammax_t3 1.0
 x245_v3_t3 teammin_t3 -1.0
 x245_v3_t3 slots_t3 -1.0
 x245_v3_t3 window_x245 1.0
 x245_v3_t3 bottleneck_x245 0.5525415193928147
 x246_v4_t3 obj 0.11240988816585627
 x246_v4_t3 one_v4 1.0
 x246_v4_t3 teammax_t3 1.0
 x246_v4_t3 teammin_t3 -1.0
 x246_v4_t3 slots_t3 -1.0
 x246_v4_t3 window_x246 1.0
 x246_v4_t3 bottleneck_x246 0.5478234659870685
 x247_v4_t3 obj 0.4595182862435889
 x247_v4_t3 one_v4 1.0
 x247_v4_t3 teammax_t3 1.0
 x247_v4_t3 teammin_t3 -1.0
 x247_v4_t3 slots_t3 -1.0
 x247_v4_t3 window_x247 1.0
 x247_v4_t3 bottleneck_x247 0.5491149121395387
 x248_v4_t3 obj 0.08160309556313897
 x248_v4_t3 one_v4 1.0
 x248_v4_t3 teammax_t3 1.0
 x248_v4_t3 teammin_t3 -1.0
 x248_v4_t3 slots_t3 -1.0
 x248_v4_t3 window_x248 1.0
 x248_v4_t3 bottleneck_x248 0.49780977902085344
 x249_v4_t3 obj 0.15913442400122477
 x249_v4_t3 one_v4 1.0
 x249_v4_t3 teammax_t3 1.0
 x249_v4_t3 teammin_t3 -1.0
 x249_v4_t3 slots_t3 -1.0
 x249_v4_t3 window_x249 1.0
 x249_v4_t3 bottleneck_x249 0.6274974126816608
 x250_v4_t3 obj 0.5062428220789573
 x250_v4_t3 one_v4 1.0
 x250_v4_t3 teammax_t3 1.0
 x250_v4_t3 teammin_t3 -1.0
 x250_v4_t3 slots_t3 -1.0
 x250_v4_t3 window_x250 1.0
 x250_v4_t3 bottleneck_x250 0.6287888588341309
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
