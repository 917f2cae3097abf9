NAME mixed-18-minmax-length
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x90
 L window_x91
 L window_x92
 L window_x93
 L window_x94
 L window_x95
 L window_x96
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x141
 L window_x142
 L window_x143
 L window_x144
 L window_x145
 L window_x146
 L window_x147
 L window_x148
 L window_x149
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.2727731580028196
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.20058608859486154
 x1_v0_t0 obj 0.30510229704352926
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.22491722787169086
 x2_v0_t0 obj 0.3650459678433408
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.26080402820837706
 x3_v0_t0 obj 0.6299433557222988
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5010484933389217
 x4_v0_t0 obj 0.31110854726878173
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.20140026604874506
 x5_v1_t0 obj 0.041056250906698726
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x5_v1_t0 bottleneck_x5 0.1561390776697161
 x6_v1_t0 obj 0.041056250906698726
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.1561390776697161
 x7_v1_t0 obj 0.041056250906698726
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.1561390776697161
 x8_v1_t0 obj 0.041056250906698726
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.1561390776697161
 x9_v1_t0 obj 0.041056250906698726
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.1561390776697161
 x10_v1_t0 obj 0.041056250906698726
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.1561390776697161
 x11_v1_t0 obj 0.041056250906698726
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.1561390776697161
 x12_v2_t0 obj 0.07605613029489676
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x12_v2_t0 bottleneck_x12 0.43370619125042276
 x13_v2_t0 obj 0.2531327358448371
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x13_v2_t0 bottleneck_x13 0.35624855853167114
 x14_v2_t0 obj 0.2147443415482447
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.40146349593671815
 x15_v2_t0 obj 0.2753086087869014
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.36164967592556196
 x16_v2_t0 obj 0.15352000820878156
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.46039830944535437
 x17_v2_t0 obj 0.09732037513526584
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.43537170851187545
 x18_v2_t0 obj 0.0828591514551553
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.43077057276217984
 x19_v2_t0 obj 0.07021928353171722
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.450348707052359
 x20_v2_t0 obj 0.06827628125267132
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.465029984003034
 x21_v2_t0 obj 0.06692902958897794
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.4899669205249759
 x22_v3_t0 obj 0.05817164277289239
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.3243111284945291
 x23_v3_t0 obj 0.08447073610710541
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.4334772176572807
 x24_v3_t0 obj 0.06671942455547206
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.36259030464357184
 x25_v3_t0 obj 0.061707693622017154
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.3407852140486608
 x26_v3_t0 obj 0.0588680312355258
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.32764071029848624
 x27_v3_t0 obj 0.059855200729299354
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.3314595492501861
 x28_v3_t0 obj 0.0634924492890464
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.3478754550955833
 x29_v3_t0 obj 0.08267565530754951
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.39711935444000035
 x30_v4_t0 obj 0.8390185450720153
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.35127532196552436
 x31_v4_t0 obj 0.8390185450720153
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.35127532196552436
 x32_v4_t0 obj 0.8390185450720153
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.35127532196552436
 x33_v4_t0 obj 0.8390185450720153
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.35127532196552436
 x34_v4_t0 obj 0.8390185450720153
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.35127532196552436
 x35_v4_t0 obj 0.8390185450720153
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.35127532196552436
 x36_v4_t0 obj 0.8390185450720153
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.35127532196552436
 x37_v4_t0 obj 0.8390185450720153
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.35127532196552436
 x38_v5_t0 obj 0.08768659990986653
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x38_v5_t0 bottleneck_x38 0.40608531679186205
 x39_v5_t0 obj 0.10092091297656214
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x39_v5_t0 bottleneck_x39 0.39524323970036035
 x40_v5_t0 obj 0.08822892705526761
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.4870158770218409
 x41_v5_t0 obj 0.08453497860783209
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x41_v5_t0 bottleneck_x41 0.4544565752629152
 x42_v5_t0 obj 0.08368479027030742
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x42_v5_t0 bottleneck_x42 0.4335614493900639
 x43_v5_t0 obj 0.08431940469763849
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x43_v5_t0 bottleneck_x43 0.41851247358802146
 x44_v5_t0 obj 0.20766755194042888
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x44_v5_t0 bottleneck_x44 0.4071185111348571
 x45_v0_t1 obj 0.22283702030589833
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x45_v0_t1 bottleneck_x45 0.6322045054142538
 x46_v0_t1 obj 0.30507538937967194
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x46_v0_t1 bottleneck_x46 0.5067182832130351
 x47_v0_t1 obj 0.31431710962005144
 x47_v0_t1 one_v0 1.0
 x47_v0_t1 teammax_t1 1.0
 x47_v0_t1 teammin_t1 -1.0
 x47_v0_t1 slots_t1 -1.0
 x47_v0_t1 window_x47 1.0
 x47_v0_t1 bottleneck_x47 0.5239611329664325
 x48_v0_t1 obj 0.35391665844468095
 x48_v0_t1 one_v0 1.0
 x48_v0_t1 teammax_t1 1.0
 x48_v0_t1 teammin_t1 -1.0
 x48_v0_t1 slots_t1 -1.0
 x48_v0_t1 window_x48 1.0
 x48_v0_t1 bottleneck_x48 0.5399963521897639
 x49_v0_t1 obj 0.41046863655369226
 x49_v0_t1 one_v0 1.0
 x49_v0_t1 teammax_t1 1.0
 x49_v0_t1 teammin_t1 -1.0
 x49_v0_t1 slots_t1 -1.0
 x49_v0_t1 window_x49 1.0
 x49_v0_t1 bottleneck_x49 0.8565188025833378
 x50_v0_t1 obj 0.3955627120469139
 x50_v0_t1 one_v0 1.0
 x50_v0_t1 teammax_t1 1.0
 x50_v0_t1 teammin_t1 -1.0
 x50_v0_t1 slots_t1 -1.0
 x50_v0_t1 window_x50 1.0
 x50_v0_t1 bottleneck_x50 0.6548923828844181
 x51_v0_t1 obj 0.22057586740326035
 x51_v0_t1 one_v0 1.0
 x51_v0_t1 teammax_t1 1.0
 x51_v0_t1 teammin_t1 -1.0
 x51_v0_t1 slots_t1 -1.0
 x51_v0_t1 window_x51 1.0
 x51_v0_t1 bottleneck_x51 0.6304943730409012
 x52_v0_t1 obj 0.3272905296895698
 x52_v0_t1 one_v0 1.0
 x52_v0_t1 teammax_t1 1.0
 x52_v0_t1 teammin_t1 -1.0
 x52_v0_t1 slots_t1 -1.0
 x52_v0_t1 window_x52 1.0
 x52_v0_t1 bottleneck_x52 0.5144133429037895
 x53_v1_t1 obj 0.13499909409985256
 x53_v1_t1 one_v1 1.0
 x53_v1_t1 teammax_t1 1.0
 x53_v1_t1 teammin_t1 -1.0
 x53_v1_t1 slots_t1 -1.0
 x53_v1_t1 window_x53 1.0
 x53_v1_t1 bottleneck_x53 0.38482578228898284
 x54_v1_t1 obj 0.13499909409985256
 x54_v1_t1 one_v1 1.0
 x54_v1_t1 teammax_t1 1.0
 x54_v1_t1 teammin_t1 -1.0
 x54_v1_t1 slots_t1 -1.0
 x54_v1_t1 window_x54 1.0
 x54_v1_t1 bottleneck_x54 0.38482578228898284
 x55_v1_t1 obj 0.13499909409985256
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x55_v1_t1 bottleneck_x55 0.38482578228898284
 x56_v1_t1 obj 0.13499909409985256
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x56_v1_t1 bottleneck_x56 0.38482578228898284
 x57_v1_t1 obj 0.13499909409985256
 x57_v1_t1 one_v1 1.0
 x57_v1_t1 teammax_t1 1.0
 x57_v1_t1 teammin_t1 -1.0
 x57_v1_t1 slots_t1 -1.0
 x57_v1_t1 window_x57 1.0
 x57_v1_t1 bottleneck_x57 0.38482578228898284
 x58_v1_t1 obj 0.13499909409985256
 x58_v1_t1 one_v1 1.0
 x58_v1_t1 teammax_t1 1.0
 x58_v1_t1 teammin_t1 -1.0
 x58_v1_t1 slots_t1 -1.0
 x58_v1_t1 window_x58 1.0
 x58_v1_t1 bottleneck_x58 0.38482578228898284
 x59_v1_t1 obj 0.13499909409985256
 x59_v1_t1 one_v1 1.0
 x59_v1_t1 teammax_t1 1.0
 x59_v1_t1 teammin_t1 -1.0
 x59_v1_t1 slots_t1 -1.0
 x59_v1_t1 window_x59 1.0
 x59_v1_t1 bottleneck_x59 0.38482578228898284
 x60_v1_t1 obj 0.13499909409985256
 x60_v1_t1 one_v1 1.0
 x60_v1_t1 teammax_t1 1.0
 x60_v1_t1 teammin_t1 -1.0
 x60_v1_t1 slots_t1 -1.0
 x60_v1_t1 window_x60 1.0
 x60_v1_t1 bottleneck_x60 0.38482578228898284
 x61_v1_t1 obj 0.13499909409985256
 x61_v1_t1 one_v1 1.0
 x61_v1_t1 teammax_t1 1.0
 x61_v1_t1 teammin_t1 -1.0
 x61_v1_t1 slots_t1 -1.0
 x61_v1_t1 window_x61 1.0
 x61_v1_t1 bottleneck_x61 0.38482578228898284
 x62_v1_t1 obj 0.13499909409985256
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x62_v1_t1 bottleneck_x62 0.38482578228898284
 x63_v2_t1 obj 0.05151480481004368
 x63_v2_t1 one_v2 1.0
 x63_v2_t1 teammax_t1 1.0
 x63_v2_t1 teammin_t1 -1.0
 x63_v2_t1 slots_t1 -1.0
 x63_v2_t1 window_x63 1.0
 x63_v2_t1 bottleneck_x63 0.6445250935802554
 x64_v2_t1 obj 0.08888703386331263
 x64_v2_t1 one_v2 1.0
 x64_v2_t1 teammax_t1 1.0
 x64_v2_t1 teammin_t1 -1.0
 x64_v2_t1 slots_t1 -1.0
 x64_v2_t1 window_x64 1.0
 x64_v2_t1 bottleneck_x64 0.625285386538363
 x65_v2_t1 obj 0.10453180214879754
 x65_v2_t1 one_v2 1.0
 x65_v2_t1 teammax_t1 1.0
 x65_v2_t1 teammin_t1 -1.0
 x65_v2_t1 slots_t1 -1.0
 x65_v2_t1 window_x65 1.0
 x65_v2_t1 bottleneck_x65 0.6719533619330977
 x66_v2_t1 obj 0.06940770474383567
 x66_v2_t1 one_v2 1.0
 x66_v2_t1 teammax_t1 1.0
 x66_v2_t1 teammin_t1 -1.0
 x66_v2_t1 slots_t1 -1.0
 x66_v2_t1 window_x66 1.0
 x66_v2_t1 bottleneck_x66 0.6503440365294572
 x67_v2_t1 obj 0.057512576917021954
 x67_v2_t1 one_v2 1.0
 x67_v2_t1 teammax_t1 1.0
 x67_v2_t1 teammin_t1 -1.0
 x67_v2_t1 slots_t1 -1.0
 x67_v2_t1 window_x67 1.0
 x67_v2_t1 bottleneck_x67 0.6439734599421265
 x68_v2_t1 obj 0.04685075689773026
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x68_v2_t1 bottleneck_x68 0.6561014241295738
 x69_v2_t1 obj 0.045335612833584636
 x69_v2_t1 one_v2 1.0
 x69_v2_t1 teammax_t1 1.0
 x69_v2_t1 teammin_t1 -1.0
 x69_v2_t1 slots_t1 -1.0
 x69_v2_t1 window_x69 1.0
 x69_v2_t1 bottleneck_x69 0.6676224026775416
 x70_v2_t1 obj 0.044183370652160776
 x70_v2_t1 one_v2 1.0
 x70_v2_t1 teammax_t1 1.0
 x70_v2_t1 teammin_t1 -1.0
 x70_v2_t1 slots_t1 -1.0
 x70_v2_t1 window_x70 1.0
 x70_v2_t1 bottleneck_x70 0.6871451073486731
 x71_v3_t1 obj 0.0355728101266108
 x71_v3_t1 one_v3 1.0
 x71_v3_t1 teammax_t1 1.0
 x71_v3_t1 teammin_t1 -1.0
 x71_v3_t1 slots_t1 -1.0
 x71_v3_t1 window_x71 1.0
 x71_v3_t1 bottleneck_x71 0.46110072663057494
 x72_v3_t1 obj 0.041190202888002944
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x72_v3_t1 bottleneck_x72 0.4440004550194367
 x73_v3_t1 obj 0.0663180095847666
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x73_v3_t1 bottleneck_x73 0.6156557000021867
 x74_v3_t1 obj 0.043423446009115366
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x74_v3_t1 bottleneck_x74 0.5409609927836763
 x75_v3_t1 obj 0.037752557623971054
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x75_v3_t1 bottleneck_x75 0.49663384636707925
 x76_v3_t1 obj 0.03565215228434298
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x76_v3_t1 bottleneck_x76 0.4701932399367797
 x77_v3_t1 obj 0.03799724554892955
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x77_v3_t1 bottleneck_x77 0.45511098635641273
 x78_v3_t1 obj 0.04551140325310099
 x78_v3_t1 one_v3 1.0
 x78_v3_t1 teammax_t1 1.0
 x78_v3_t1 teammin_t1 -1.0
 x78_v3_t1 slots_t1 -1.0
 x78_v3_t1 window_x78 1.0
 x78_v3_t1 bottleneck_x78 0.46090694990436915
 x79_v3_t1 obj 0.07967628749629177
 x79_v3_t1 one_v3 1.0
 x79_v3_t1 teammax_t1 1.0
 x79_v3_t1 teammin_t1 -1.0
 x79_v3_t1 slots_t1 -1.0
 x79_v3_t1 window_x79 1.0
 x79_v3_t1 bottleneck_x79 0.4912322929121327
 x80_v4_t1 obj 0.3370979917467501
 x80_v4_t1 one_v4 1.0
 x80_v4_t1 teammax_t1 1.0
 x80_v4_t1 teammin_t1 -1.0
 x80_v4_t1 slots_t1 -1.0
 x80_v4_t1 window_x80 1.0
 x80_v4_t1 bottleneck_x80 0.5714649933578567
 x81_v4_t1 obj 0.3370979917467501
 x81_v4_t1 one_v4 1.0
 x81_v4_t1 teammax_t1 1.0
 x81_v4_t1 teammin_t1 -1.0
 x81_v4_t1 slots_t1 -1.0
 x81_v4_t1 window_x81 1.0
 x81_v4_t1 bottleneck_x81 0.5714649933578567
 x82_v4_t1 obj 0.3370979917467501
 x82_v4_t1 one_v4 1.0
 x82_v4_t1 teammax_t1 1.0
 x82_v4_t1 teammin_t1 -1.0
 x82_v4_t1 slots_t1 -1.0
 x82_v4_t1 window_x82 1.0
 x82_v4_t1 bottleneck_x82 0.5714649933578567
 x83_v4_t1 obj 0.3370979917467501
 x83_v4_t1 one_v4 1.0
 x83_v4_t1 teammax_t1 1.0
 x83_v4_t1 teammin_t1 -1.0
 x83_v4_t1 slots_t1 -1.0
 x83_v4_t1 window_x83 1.0
 x83_v4_t1 bottleneck_x83 0.5714649933578567
 x84_v4_t1 obj 0.3370979917467501
 x84_v4_t1 one_v4 1.0
 x84_v4_t1 teammax_t1 1.0
 x84_v4_t1 teammin_t1 -1.0
 x84_v4_t1 slots_t1 -1.0
 x84_v4_t1 window_x84 1.0
 x84_v4_t1 bottleneck_x84 0.5714649933578567
 x85_v4_t1 obj 0.3370979917467501
 x85_v4_t1 one_v4 1.0
 x85_v4_t1 teammax_t1 1.0
 x85_v4_t1 teammin_t1 -1.0
 x85_v4_t1 slots_t1 -1.0
 x85_v4_t1 window_x85 1.0
 x85_v4_t1 bottleneck_x85 0.5714649933578567
 x86_v4_t1 obj 0.3370979917467501
 x86_v4_t1 one_v4 1.0
 x86_v4_t1 teammax_t1 1.0
 x86_v4_t1 teammin_t1 -1.0
 x86_v4_t1 slots_t1 -1.0
 x86_v4_t1 window_x86 1.0
 x86_v4_t1 bottleneck_x86 0.5714649933578567
 x87_v4_t1 obj 0.3370979917467501
 x87_v4_t1 one_v4 1.0
 x87_v4_t1 teammax_t1 1.0
 x87_v4_t1 teammin_t1 -1.0
 x87_v4_t1 slots_t1 -1.0
 x87_v4_t1 window_x87 1.0
 x87_v4_t1 bottleneck_x87 0.5714649933578567
 x88_v5_t1 obj 0.06579764983674069
 x88_v5_t1 one_v5 1.0
 x88_v5_t1 teammax_t1 1.0
 x88_v5_t1 teammin_t1 -1.0
 x88_v5_t1 slots_t1 -1.0
 x88_v5_t1 window_x88 1.0
 x88_v5_t1 bottleneck_x88 0.5172384358656393
 x89_v5_t1 obj 0.10914255815371268
 x89_v5_t1 one_v5 1.0
 x89_v5_t1 teammax_t1 1.0
 x89_v5_t1 teammin_t1 -1.0
 x89_v5_t1 slots_t1 -1.0
 x89_v5_t1 window_x89 1.0
 x89_v5_t1 bottleneck_x89 0.46007523865495353
 x90_v5_t1 obj 0.06559146852093954
 x90_v5_t1 one_v5 1.0
 x90_v5_t1 teammax_t1 1.0
 x90_v5_t1 teammin_t1 -1.0
 x90_v5_t1 slots_t1 -1.0
 x90_v5_t1 window_x90 1.0
 x90_v5_t1 bottleneck_x90 0.6317559655087162
 x91_v5_t1 obj 0.06167638455357937
 x91_v5_t1 one_v5 1.0
 x91_v5_t1 teammax_t1 1.0
 x91_v5_t1 teammin_t1 -1.0
 x91_v5_t1 slots_t1 -1.0
 x91_v5_t1 window_x91 1.0
 x91_v5_t1 bottleneck_x91 0.5854409616684139
 x92_v5_t1 obj 0.06068521149646978
 x92_v5_t1 one_v5 1.0
 x92_v5_t1 teammax_t1 1.0
 x92_v5_t1 teammin_t1 -1.0
 x92_v5_t1 slots_t1 -1.0
 x92_v5_t1 window_x92 1.0
 x92_v5_t1 bottleneck_x92 0.5579495085812389
 x93_v5_t1 obj 0.06167638659911421
 x93_v5_t1 one_v5 1.0
 x93_v5_t1 teammax_t1 1.0
 x93_v5_t1 teammin_t1 -1.0
 x93_v5_t1 slots_t1 -1.0
 x93_v5_t1 window_x93 1.0
 x93_v5_t1 bottleneck_x93 0.537961728381124
 x94_v5_t1 obj 0.08890142599680871
 x94_v5_t1 one_v5 1.0
 x94_v5_t1 teammax_t1 1.0
 x94_v5_t1 teammin_t1 -1.0
 x94_v5_t1 slots_t1 -1.0
 x94_v5_t1 window_x94 1.0
 x94_v5_t1 bottleneck_x94 0.49888404755655713
 x95_v5_t1 obj 0.17555303222794735
 x95_v5_t1 one_v5 1.0
 x95_v5_t1 teammax_t1 1.0
 x95_v5_t1 teammin_t1 -1.0
 x95_v5_t1 slots_t1 -1.0
 x95_v5_t1 window_x95 1.0
 x95_v5_t1 bottleneck_x95 0.50009058585533
 x96_v5_t1 obj 0.10373088290554358
 x96_v5_t1 one_v5 1.0
 x96_v5_t1 teammax_t1 1.0
 x96_v5_t1 teammin_t1 -1.0
 x96_v5_t1 slots_t1 -1.0
 x96_v5_t1 window_x96 1.0
 x96_v5_t1 bottleneck_x96 0.5285959859427929
 x97_v0_t2 obj 0.2375323905354443
 x97_v0_t2 one_v0 1.0
 x97_v0_t2 teammax_t2 1.0
 x97_v0_t2 teammin_t2 -1.0
 x97_v0_t2 slots_t2 -1.0
 x97_v0_t2 window_x97 1.0
 x97_v0_t2 bottleneck_x97 0.7587677001946012
 x98_v0_t2 obj 0.416841103607835
 x98_v0_t2 one_v0 1.0
 x98_v0_t2 teammax_t2 1.0
 x98_v0_t2 teammin_t2 -1.0
 x98_v0_t2 slots_t2 -1.0
 x98_v0_t2 window_x98 1.0
 x98_v0_t2 bottleneck_x98 0.5277867568357645
 x99_v0_t2 obj 0.35233110474426677
 x99_v0_t2 one_v0 1.0
 x99_v0_t2 teammax_t2 1.0
 x99_v0_t2 teammin_t2 -1.0
 x99_v0_t2 slots_t2 -1.0
 x99_v0_t2 window_x99 1.0
 x99_v0_t2 bottleneck_x99 0.5875131269841481
 x100_v0_t2 obj 0.37077515400513134
 x100_v0_t2 one_v0 1.0
 x100_v0_t2 teammax_t2 1.0
 x100_v0_t2 teammin_t2 -1.0
 x100_v0_t2 slots_t2 -1.0
 x100_v0_t2 window_x100 1.0
 x100_v0_t2 bottleneck_x100 0.5983859340594668
 x101_v0_t2 obj 0.44174628133282856
 x101_v0_t2 one_v0 1.0
 x101_v0_t2 teammax_t2 1.0
 x101_v0_t2 teammin_t2 -1.0
 x101_v0_t2 slots_t2 -1.0
 x101_v0_t2 window_x101 1.0
 x101_v0_t2 bottleneck_x101 0.6299223747629681
 x102_v0_t2 obj 0.30342653519844015
 x102_v0_t2 one_v0 1.0
 x102_v0_t2 teammax_t2 1.0
 x102_v0_t2 teammin_t2 -1.0
 x102_v0_t2 slots_t2 -1.0
 x102_v0_t2 window_x102 1.0
 x102_v0_t2 bottleneck_x102 1.0
 x103_v0_t2 obj 0.5971761388845029
 x103_v0_t2 one_v0 1.0
 x103_v0_t2 teammax_t2 1.0
 x103_v0_t2 teammin_t2 -1.0
 x103_v0_t2 slots_t2 -1.0
 x103_v0_t2 window_x103 1.0
 x103_v0_t2 bottleneck_x103 0.7885295275276948
 x104_v0_t2 obj 0.30375628228629936
 x104_v0_t2 one_v0 1.0
 x104_v0_t2 teammax_t2 1.0
 x104_v0_t2 teammin_t2 -1.0
 x104_v0_t2 slots_t2 -1.0
 x104_v0_t2 window_x104 1.0
 x104_v0_t2 bottleneck_x104 0.7685265127182378
 x105_v0_t2 obj 0.2229014093662875
 x105_v0_t2 one_v0 1.0
 x105_v0_t2 teammax_t2 1.0
 x105_v0_t2 teammin_t2 -1.0
 x105_v0_t2 slots_t2 -1.0
 x105_v0_t2 window_x105 1.0
 x105_v0_t2 bottleneck_x105 0.7539552323881273
 x106_v0_t2 obj 0.38615646094582123
 x106_v0_t2 one_v0 1.0
 x106_v0_t2 teammax_t2 1.0
 x106_v0_t2 teammin_t2 -1.0
 x106_v0_t2 slots_t2 -1.0
 x106_v0_t2 window_x106 1.0
 x106_v0_t2 bottleneck_x106 0.5827436181911465
 x107_v1_t2 obj 0.040350360510648935
 x107_v1_t2 one_v1 1.0
 x107_v1_t2 teammax_t2 1.0
 x107_v1_t2 teammin_t2 -1.0
 x107_v1_t2 slots_t2 -1.0
 x107_v1_t2 window_x107 1.0
 x107_v1_t2 bottleneck_x107 0.2512882180650455
 x108_v1_t2 obj 0.040350360510648935
 x108_v1_t2 one_v1 1.0
 x108_v1_t2 teammax_t2 1.0
 x108_v1_t2 teammin_t2 -1.0
 x108_v1_t2 slots_t2 -1.0
 x108_v1_t2 window_x108 1.0
 x108_v1_t2 bottleneck_x108 0.2512882180650455
 x109_v1_t2 obj 0.040350360510648935
 x109_v1_t2 one_v1 1.0
 x109_v1_t2 teammax_t2 1.0
 x109_v1_t2 teammin_t2 -1.0
 x109_v1_t2 slots_t2 -1.0
 x109_v1_t2 window_x109 1.0
 x109_v1_t2 bottleneck_x109 0.2512882180650455
 x110_v1_t2 obj 0.040350360510648935
 x110_v1_t2 one_v1 1.0
 x110_v1_t2 teammax_t2 1.0
 x110_v1_t2 teammin_t2 -1.0
 x110_v1_t2 slots_t2 -1.0
 x110_v1_t2 window_x110 1.0
 x110_v1_t2 bottleneck_x110 0.2512882180650455
 x111_v1_t2 obj 0.040350360510648935
 x111_v1_t2 one_v1 1.0
 x111_v1_t2 teammax_t2 1.0
 x111_v1_t2 teammin_t2 -1.0
 x111_v1_t2 slots_t2 -1.0
 x111_v1_t2 window_x111 1.0
 x111_v1_t2 bottleneck_x111 0.2512882180650455
 x112_v1_t2 obj 0.040350360510648935
 x112_v1_t2 one_v1 1.0
 x112_v1_t2 teammax_t2 1.0
 x112_v1_t2 teammin_t2 -1.0
 x112_v1_t2 slots_t2 -1.0
 x112_v1_t2 window_x112 1.0
 x112_v1_t2 bottleneck_x112 0.2512882180650455
 x113_v1_t2 obj 0.040350360510648935
 x113_v1_t2 one_v1 1.0
 x113_v1_t2 teammax_t2 1.0
 x113_v1_t2 teammin_t2 -1.0
 x113_v1_t2 slots_t2 -1.0
 x113_v1_t2 window_x113 1.0
 x113_v1_t2 bottleneck_x113 0.2512882180650455
 x114_v1_t2 obj 0.040350360510648935
 x114_v1_t2 one_v1 1.0
 x114_v1_t2 teammax_t2 1.0
 x114_v1_t2 teammin_t2 -1.0
 x114_v1_t2 slots_t2 -1.0
 x114_v1_t2 window_x114 1.0
 x114_v1_t2 bottleneck_x114 0.2512882180650455
 x115_v2_t2 obj 0.05113817765313091
 x115_v2_t2 one_v2 1.0
 x115_v2_t2 teammax_t2 1.0
 x115_v2_t2 teammin_t2 -1.0
 x115_v2_t2 slots_t2 -1.0
 x115_v2_t2 window_x115 1.0
 x115_v2_t2 bottleneck_x115 0.48754566566793206
 x116_v2_t2 obj 0.06992669279733418
 x116_v2_t2 one_v2 1.0
 x116_v2_t2 teammax_t2 1.0
 x116_v2_t2 teammin_t2 -1.0
 x116_v2_t2 slots_t2 -1.0
 x116_v2_t2 window_x116 1.0
 x116_v2_t2 bottleneck_x116 0.46531627393801556
 x117_v2_t2 obj 0.10426439034453573
 x117_v2_t2 one_v2 1.0
 x117_v2_t2 teammax_t2 1.0
 x117_v2_t2 teammin_t2 -1.0
 x117_v2_t2 slots_t2 -1.0
 x117_v2_t2 window_x117 1.0
 x117_v2_t2 bottleneck_x117 0.515462666082059
 x118_v2_t2 obj 0.06830003501385336
 x118_v2_t2 one_v2 1.0
 x118_v2_t2 teammax_t2 1.0
 x118_v2_t2 teammin_t2 -1.0
 x118_v2_t2 slots_t2 -1.0
 x118_v2_t2 window_x118 1.0
 x118_v2_t2 bottleneck_x118 0.49181051364765654
 x119_v2_t2 obj 0.05713154268600172
 x119_v2_t2 one_v2 1.0
 x119_v2_t2 teammax_t2 1.0
 x119_v2_t2 teammin_t2 -1.0
 x119_v2_t2 slots_t2 -1.0
 x119_v2_t2 window_x119 1.0
 x119_v2_t2 bottleneck_x119 0.48714678396179967
 x120_v2_t2 obj 0.04658848849075827
 x120_v2_t2 one_v2 1.0
 x120_v2_t2 teammax_t2 1.0
 x120_v2_t2 teammin_t2 -1.0
 x120_v2_t2 slots_t2 -1.0
 x120_v2_t2 window_x120 1.0
 x120_v2_t2 bottleneck_x120 0.49880175604948046
 x121_v2_t2 obj 0.04508188078018577
 x121_v2_t2 one_v2 1.0
 x121_v2_t2 teammax_t2 1.0
 x121_v2_t2 teammin_t2 -1.0
 x121_v2_t2 slots_t2 -1.0
 x121_v2_t2 window_x121 1.0
 x121_v2_t2 bottleneck_x121 0.5102113390235414
 x122_v2_t2 obj 0.043950160843722205
 x122_v2_t2 one_v2 1.0
 x122_v2_t2 teammax_t2 1.0
 x122_v2_t2 teammin_t2 -1.0
 x122_v2_t2 slots_t2 -1.0
 x122_v2_t2 window_x122 1.0
 x122_v2_t2 bottleneck_x122 0.5295430062331702
 x123_v3_t2 obj 0.036063093560633384
 x123_v3_t2 one_v3 1.0
 x123_v3_t2 teammax_t2 1.0
 x123_v3_t2 teammin_t2 -1.0
 x123_v3_t2 slots_t2 -1.0
 x123_v3_t2 window_x123 1.0
 x123_v3_t2 bottleneck_x123 0.2984808065113502
 x124_v3_t2 obj 0.04335622203206728
 x124_v3_t2 one_v3 1.0
 x124_v3_t2 teammax_t2 1.0
 x124_v3_t2 teammin_t2 -1.0
 x124_v3_t2 slots_t2 -1.0
 x124_v3_t2 window_x124 1.0
 x124_v3_t2 bottleneck_x124 0.27181365944884633
 x125_v3_t2 obj 0.07094357873686143
 x125_v3_t2 one_v3 1.0
 x125_v3_t2 teammax_t2 1.0
 x125_v3_t2 teammin_t2 -1.0
 x125_v3_t2 slots_t2 -1.0
 x125_v3_t2 window_x125 1.0
 x125_v3_t2 bottleneck_x125 0.4733664137768925
 x126_v3_t2 obj 0.04241790885283457
 x126_v3_t2 one_v3 1.0
 x126_v3_t2 teammax_t2 1.0
 x126_v3_t2 teammin_t2 -1.0
 x126_v3_t2 slots_t2 -1.0
 x126_v3_t2 window_x126 1.0
 x126_v3_t2 bottleneck_x126 0.38917265167369186
 x127_v3_t2 obj 0.03712090830104074
 x127_v3_t2 one_v3 1.0
 x127_v3_t2 teammax_t2 1.0
 x127_v3_t2 teammin_t2 -1.0
 x127_v3_t2 slots_t2 -1.0
 x127_v3_t2 window_x127 1.0
 x127_v3_t2 bottleneck_x127 0.34037197001972125
 x128_v3_t2 obj 0.0356614832086408
 x128_v3_t2 one_v3 1.0
 x128_v3_t2 teammax_t2 1.0
 x128_v3_t2 teammin_t2 -1.0
 x128_v3_t2 slots_t2 -1.0
 x128_v3_t2 window_x128 1.0
 x128_v3_t2 bottleneck_x128 0.3098944136554687
 x129_v3_t2 obj 0.03915840201723362
 x129_v3_t2 one_v3 1.0
 x129_v3_t2 teammax_t2 1.0
 x129_v3_t2 teammin_t2 -1.0
 x129_v3_t2 slots_t2 -1.0
 x129_v3_t2 window_x129 1.0
 x129_v3_t2 bottleneck_x129 0.28965394801906746
 x130_v3_t2 obj 0.04769964704463749
 x130_v3_t2 one_v3 1.0
 x130_v3_t2 teammax_t2 1.0
 x130_v3_t2 teammin_t2 -1.0
 x130_v3_t2 slots_t2 -1.0
 x130_v3_t2 window_x130 1.0
 x130_v3_t2 bottleneck_x130 0.2920048024497697
 x131_v3_t2 obj 0.07802586078164714
 x131_v3_t2 one_v3 1.0
 x131_v3_t2 teammax_t2 1.0
 x131_v3_t2 teammin_t2 -1.0
 x131_v3_t2 slots_t2 -1.0
 x131_v3_t2 window_x131 1.0
 x131_v3_t2 bottleneck_x131 0.31854216276377406
 x132_v4_t2 obj 0.44493000302068336
 x132_v4_t2 one_v4 1.0
 x132_v4_t2 teammax_t2 1.0
 x132_v4_t2 teammin_t2 -1.0
 x132_v4_t2 slots_t2 -1.0
 x132_v4_t2 window_x132 1.0
 x132_v4_t2 bottleneck_x132 0.6683978235469995
 x133_v4_t2 obj 0.4636354676614845
 x133_v4_t2 one_v4 1.0
 x133_v4_t2 teammax_t2 1.0
 x133_v4_t2 teammin_t2 -1.0
 x133_v4_t2 slots_t2 -1.0
 x133_v4_t2 window_x133 1.0
 x133_v4_t2 bottleneck_x133 0.6567284639207805
 x134_v4_t2 obj 0.4450694731000073
 x134_v4_t2 one_v4 1.0
 x134_v4_t2 teammax_t2 1.0
 x134_v4_t2 teammin_t2 -1.0
 x134_v4_t2 slots_t2 -1.0
 x134_v4_t2 window_x134 1.0
 x134_v4_t2 bottleneck_x134 0.6684123348032996
 x135_v4_t2 obj 0.441685799700074
 x135_v4_t2 one_v4 1.0
 x135_v4_t2 teammax_t2 1.0
 x135_v4_t2 teammin_t2 -1.0
 x135_v4_t2 slots_t2 -1.0
 x135_v4_t2 window_x135 1.0
 x135_v4_t2 bottleneck_x135 0.6680236747189232
 x136_v4_t2 obj 0.4429421496267233
 x136_v4_t2 one_v4 1.0
 x136_v4_t2 teammax_t2 1.0
 x136_v4_t2 teammin_t2 -1.0
 x136_v4_t2 slots_t2 -1.0
 x136_v4_t2 window_x136 1.0
 x136_v4_t2 bottleneck_x136 0.6681673016760173
 x137_v4_t2 obj 0.442474650852307
 x137_v4_t2 one_v4 1.0
 x137_v4_t2 teammax_t2 1.0
 x137_v4_t2 teammin_t2 -1.0
 x137_v4_t2 slots_t2 -1.0
 x137_v4_t2 window_x137 1.0
 x137_v4_t2 bottleneck_x137 0.6681121955486312
 x138_v4_t2 obj 0.4247804778543958
 x138_v4_t2 one_v4 1.0
 x138_v4_t2 teammax_t2 1.0
 x138_v4_t2 teammin_t2 -1.0
 x138_v4_t2 slots_t2 -1.0
 x138_v4_t2 window_x138 1.0
 x138_v4_t2 bottleneck_x138 0.7651792262901176
 x139_v4_t2 obj 0.4459410253450444
 x139_v4_t2 one_v4 1.0
 x139_v4_t2 teammax_t2 1.0
 x139_v4_t2 teammin_t2 -1.0
 x139_v4_t2 slots_t2 -1.0
 x139_v4_t2 window_x139 1.0
 x139_v4_t2 bottleneck_x139 0.6685136280218641
 x140_v4_t2 obj 0.4463799850211856
 x140_v4_t2 one_v4 1.0
 x140_v4_t2 teammax_t2 1.0
 x140_v4_t2 teammin_t2 -1.0
 x140_v4_t2 slots_t2 -1.0
 x140_v4_t2 window_x140 1.0
 x140_v4_t2 bottleneck_x140 0.6685650487350955
 x141_v5_t2 obj 0.06670611389212912
 x141_v5_t2 one_v5 1.0
 x141_v5_t2 teammax_t2 1.0
 x141_v5_t2 teammin_t2 -1.0
 x141_v5_t2 slots_t2 -1.0
 x141_v5_t2 window_x141 1.0
 x141_v5_t2 bottleneck_x141 0.3520469872618508
 x142_v5_t2 obj 0.09238164759357899
 x142_v5_t2 one_v5 1.0
 x142_v5_t2 teammax_t2 1.0
 x142_v5_t2 teammin_t2 -1.0
 x142_v5_t2 slots_t2 -1.0
 x142_v5_t2 window_x142 1.0
 x142_v5_t2 bottleneck_x142 0.29624225353091865
 x143_v5_t2 obj 0.06700536110215373
 x143_v5_t2 one_v5 1.0
 x143_v5_t2 teammax_t2 1.0
 x143_v5_t2 teammin_t2 -1.0
 x143_v5_t2 slots_t2 -1.0
 x143_v5_t2 window_x143 1.0
 x143_v5_t2 bottleneck_x143 0.4838184883368094
 x144_v5_t2 obj 0.06236013863178109
 x144_v5_t2 one_v5 1.0
 x144_v5_t2 teammax_t2 1.0
 x144_v5_t2 teammin_t2 -1.0
 x144_v5_t2 slots_t2 -1.0
 x144_v5_t2 window_x144 1.0
 x144_v5_t2 bottleneck_x144 0.42409209026766964
 x145_v5_t2 obj 0.06135920699253433
 x145_v5_t2 one_v5 1.0
 x145_v5_t2 teammax_t2 1.0
 x145_v5_t2 teammin_t2 -1.0
 x145_v5_t2 slots_t2 -1.0
 x145_v5_t2 window_x145 1.0
 x145_v5_t2 bottleneck_x145 0.39457546056923537
 x146_v5_t2 obj 0.06244439971127946
 x146_v5_t2 one_v5 1.0
 x146_v5_t2 teammax_t2 1.0
 x146_v5_t2 teammin_t2 -1.0
 x146_v5_t2 slots_t2 -1.0
 x146_v5_t2 window_x146 1.0
 x146_v5_t2 bottleneck_x146 0.3734989151745947
 x147_v5_t2 obj 0.09024556833919971
 x147_v5_t2 one_v5 1.0
 x147_v5_t2 teammax_t2 1.0
 x147_v5_t2 teammin_t2 -1.0
 x147_v5_t2 slots_t2 -1.0
 x147_v5_t2 window_x147 1.0
 x147_v5_t2 bottleneck_x147 0.3321640256055759
 x148_v5_t2 obj 0.17336914715664795
 x148_v5_t2 one_v5 1.0
 x148_v5_t2 teammax_t2 1.0
 x148_v5_t2 teammin_t2 -1.0
 x148_v5_t2 slots_t2 -1.0
 x148_v5_t2 window_x148 1.0
 x148_v5_t2 bottleneck_x148 0.3326687820883534
 x149_v5_t2 obj 0.10690289625904562
 x149_v5_t2 one_v5 1.0
 x149_v5_t2 teammax_t2 1.0
 x149_v5_t2 teammin_t2 -1.0
 x149_v5_t2 slots_t2 -1.0
 x149_v5_t2 window_x149 1.0
 x149_v5_t2 bottleneck_x149 0.3272046271358113
 x150_v0_t0 obj 0.28864125841075505
 x150_v0_t0 one_v0 1.0
 x150_v0_t0 teammax_t0 1.0
 x150_v0_t0 teammin_t0 -1.0
 x150_v0_t0 slots_t0 -1.0
 x150_v0_t0 window_x150 1.0
 x150_v0_t0 bottleneck_x150 0.30483289065681757
 x151_v0_t0 obj 0.31594884466208495
 x151_v0_t0 one_v0 1.0
 x151_v0_t0 teammax_t0 1.0
 x151_v0_t0 teammin_t0 -1.0
 x151_v0_t0 slots_t0 -1.0
 x151_v0_t0 window_x151 1.0
 x151_v0_t0 bottleneck_x151 0.31807823187546536
 x152_v0_t0 obj 0.3206612522629217
 x152_v0_t0 one_v0 1.0
 x152_v0_t0 teammax_t0 1.0
 x152_v0_t0 teammin_t0 -1.0
 x152_v0_t0 slots_t0 -1.0
 x152_v0_t0 window_x152 1.0
 x152_v0_t0 bottleneck_x152 0.3923770414668867
 x153_v0_t0 obj 0.32183066130796667
 x153_v0_t0 one_v0 1.0
 x153_v0_t0 teammax_t0 1.0
 x153_v0_t0 teammin_t0 -1.0
 x153_v0_t0 slots_t0 -1.0
 x153_v0_t0 window_x153 1.0
 x153_v0_t0 bottleneck_x153 0.395579103530988
 x154_v0_t0 obj 0.34701869390435375
 x154_v0_t0 one_v0 1.0
 x154_v0_t0 teammax_t0 1.0
 x154_v0_t0 teammin_t0 -1.0
 x154_v0_t0 slots_t0 -1.0
 x154_v0_t0 window_x154 1.0
 x154_v0_t0 bottleneck_x154 0.40690597628091824
 x155_v1_t0 obj 0.041056250906698726
 x155_v1_t0 one_v1 1.0
 x155_v1_t0 teammax_t0 1.0
 x155_v1_t0 teammin_t0 -1.0
 x155_v1_t0 slots_t0 -1.0
 x155_v1_t0 window_x155 1.0
 x155_v1_t0 bottleneck_x155 0.1561390776697161
 x156_v1_t0 obj 0.041056250906698726
 x156_v1_t0 one_v1 1.0
 x156_v1_t0 teammax_t0 1.0
 x156_v1_t0 teammin_t0 -1.0
 x156_v1_t0 slots_t0 -1.0
 x156_v1_t0 window_x156 1.0
 x156_v1_t0 bottleneck_x156 0.1561390776697161
 x157_v1_t0 obj 0.041056250906698726
 x157_v1_t0 one_v1 1.0
 x157_v1_t0 teammax_t0 1.0
 x157_v1_t0 teammin_t0 -1.0
 x157_v1_t0 slots_t0 -1.0
 x157_v1_t0 window_x157 1.0
 x157_v1_t0 bottleneck_x157 0.1561390776697161
 x158_v1_t0 obj 0.041056250906698726
 x158_v1_t0 one_v1 1.0
 x158_v1_t0 teammax_t0 1.0
 x158_v1_t0 teammin_t0 -1.0
 x158_v1_t0 slots_t0 -1.0
 x158_v1_t0 window_x158 1.0
 x158_v1_t0 bottleneck_x158 0.1561390776697161
 x159_v1_t0 obj 0.041056250906698726
 x159_v1_t0 one_v1 1.0
 x159_v1_t0 teammax_t0 1.0
 x159_v1_t0 teammin_t0 -1.0
 x159_v1_t0 slots_t0 -1.0
 x159_v1_t0 window_x159 1.0
 x159_v1_t0 bottleneck_x159 0.1561390776697161
 x160_v2_t0 obj 0.28045520764336146
 x160_v2_t0 one_v2 1.0
 x160_v2_t0 teammax_t0 1.0
 x160_v2_t0 teammin_t0 -1.0
 x160_v2_t0 slots_t0 -1.0
 x160_v2_t0 window_x160 1.0
 x160_v2_t0 bottleneck_x160 0.3948349943131583
 x161_v2_t0 obj 0.2804341019461004
 x161_v2_t0 one_v2 1.0
 x161_v2_t0 teammax_t0 1.0
 x161_v2_t0 teammin_t0 -1.0
 x161_v2_t0 slots_t0 -1.0
 x161_v2_t0 window_x161 1.0
 x161_v2_t0 bottleneck_x161 0.394869573511309
 x162_v2_t0 obj 0.06325456879899567
 x162_v2_t0 one_v2 1.0
 x162_v2_t0 teammax_t0 1.0
 x162_v2_t0 teammin_t0 -1.0
 x162_v2_t0 slots_t0 -1.0
 x162_v2_t0 window_x162 1.0
 x162_v2_t0 bottleneck_x162 0.6377326966729047
 x163_v2_t0 obj 0.06325456879899567
 x163_v2_t0 one_v2 1.0
 x163_v2_t0 teammax_t0 1.0
 x163_v2_t0 teammin_t0 -1.0
 x163_v2_t0 slots_t0 -1.0
 x163_v2_t0 window_x163 1.0
 x163_v2_t0 bottleneck_x163 0.6377326966729047
 x164_v2_t0 obj 0.3422389921288495
 x164_v2_t0 one_v2 1.0
 x164_v2_t0 teammax_t0 1.0
 x164_v2_t0 teammin_t0 -1.0
 x164_v2_t0 slots_t0 -1.0
 x164_v2_t0 window_x164 1.0
 x164_v2_t0 bottleneck_x164 0.5595523272692979
 x165_v3_t0 obj 0.0590077508421551
 x165_v3_t0 one_v3 1.0
 x165_v3_t0 teammax_t0 1.0
 x165_v3_t0 teammin_t0 -1.0
 x165_v3_t0 slots_t0 -1.0
 x165_v3_t0 window_x165 1.0
 x165_v3_t0 bottleneck_x165 0.32320890678937886
 x166_v3_t0 obj 0.059223125332979625
 x166_v3_t0 one_v3 1.0
 x166_v3_t0 teammax_t0 1.0
 x166_v3_t0 teammin_t0 -1.0
 x166_v3_t0 slots_t0 -1.0
 x166_v3_t0 window_x166 1.0
 x166_v3_t0 bottleneck_x166 0.33696333868483797
 x167_v3_t0 obj 0.059223125332979625
 x167_v3_t0 one_v3 1.0
 x167_v3_t0 teammax_t0 1.0
 x167_v3_t0 teammin_t0 -1.0
 x167_v3_t0 slots_t0 -1.0
 x167_v3_t0 window_x167 1.0
 x167_v3_t0 bottleneck_x167 0.33696333868483797
 x168_v3_t0 obj 0.059223125332979625
 x168_v3_t0 one_v3 1.0
 x168_v3_t0 teammax_t0 1.0
 x168_v3_t0 teammin_t0 -1.0
 x168_v3_t0 slots_t0 -1.0
 x168_v3_t0 window_x168 1.0
 x168_v3_t0 bottleneck_x168 0.33696333868483797
 x169_v3_t0 obj 0.059223125332979625
 x169_v3_t0 one_v3 1.0
 x169_v3_t0 teammax_t0 1.0
 x169_v3_t0 teammin_t0 -1.0
 x169_v3_t0 slots_t0 -1.0
 x169_v3_t0 window_x169 1.0
 x169_v3_t0 bottleneck_x169 0.33696333868483797
 x170_v4_t0 obj 0.8390185450720153
 x170_v4_t0 one_v4 1.0
 x170_v4_t0 teammax_t0 1.0
 x170_v4_t0 teammin_t0 -1.0
 x170_v4_t0 slots_t0 -1.0
 x170_v4_t0 window_x170 1.0
 x170_v4_t0 bottleneck_x170 0.35127532196552436
 x171_v4_t0 obj 0.8390185450720153
 x171_v4_t0 one_v4 1.0
 x171_v4_t0 teammax_t0 1.0
 x171_v4_t0 teammin_t0 -1.0
 x171_v4_t0 slots_t0 -1.0
 x171_v4_t0 window_x171 1.0
 x171_v4_t0 bottleneck_x171 0.35127532196552436
 x172_v4_t0 obj 0.8390185450720153
 x172_v4_t0 one_v4 1.0
 x172_v4_t0 teammax_t0 1.0
 x172_v4_t0 teammin_t0 -1.0
 x172_v4_t0 slots_t0 -1.0
 x172_v4_t0 window_x172 1.0
 x172_v4_t0 bottleneck_x172 0.35127532196552436
 x173_v4_t0 obj 0.8390185450720153
 x173_v4_t0 one_v4 1.0
 x173_v4_t0 teammax_t0 1.0
 x173_v4_t0 teammin_t0 -1.0
 x173_v4_t0 slots_t0 -1.0
 x173_v4_t0 window_x173 1.0
 x173_v4_t0 bottleneck_x173 0.35127532196552436
 x174_v4_t0 obj 0.8390185450720153
 x174_v4_t0 one_v4 1.0
 x174_v4_t0 teammax_t0 1.0
 x174_v4_t0 teammin_t0 -1.0
 x174_v4_t0 slots_t0 -1.0
 x174_v4_t0 window_x174 1.0
 x174_v4_t0 bottleneck_x174 0.35127532196552436
 x175_v5_t0 obj 0.11717770939002994
 x175_v5_t0 one_v5 1.0
 x175_v5_t0 teammax_t0 1.0
 x175_v5_t0 teammin_t0 -1.0
 x175_v5_t0 slots_t0 -1.0
 x175_v5_t0 window_x175 1.0
 x175_v5_t0 bottleneck_x175 0.3996744114308874
 x176_v5_t0 obj 0.11059264680431156
 x176_v5_t0 one_v5 1.0
 x176_v5_t0 teammax_t0 1.0
 x176_v5_t0 teammin_t0 -1.0
 x176_v5_t0 slots_t0 -1.0
 x176_v5_t0 window_x176 1.0
 x176_v5_t0 bottleneck_x176 0.39722987036755864
 x177_v5_t0 obj 0.1361928542555504
 x177_v5_t0 one_v5 1.0
 x177_v5_t0 teammax_t0 1.0
 x177_v5_t0 teammin_t0 -1.0
 x177_v5_t0 slots_t0 -1.0
 x177_v5_t0 window_x177 1.0
 x177_v5_t0 bottleneck_x177 0.3906382558477252
 x178_v5_t0 obj 0.10343960740873961
 x178_v5_t0 one_v5 1.0
 x178_v5_t0 teammax_t0 1.0
 x178_v5_t0 teammin_t0 -1.0
 x178_v5_t0 slots_t0 -1.0
 x178_v5_t0 window_x178 1.0
 x178_v5_t0 bottleneck_x178 0.41290044161598793
 x179_v5_t0 obj 0.10266050602488634
 x179_v5_t0 one_v5 1.0
 x179_v5_t0 teammax_t0 1.0
 x179_v5_t0 teammin_t0 -1.0
 x179_v5_t0 slots_t0 -1.0
 x179_v5_t0 window_x179 1.0
 x179_v5_t0 bottleneck_x179 0.4114414455267886
 x180_v0_t1 obj 0.324560226497028
 x180_v0_t1 one_v0 1.0
 x180_v0_t1 teammax_t1 1.0
 x180_v0_t1 teammin_t1 -1.0
 x180_v0_t1 slots_t1 -1.0
 x180_v0_t1 window_x180 1.0
 x180_v0_t1 bottleneck_x180 0.5687332754014259
 x181_v0_t1 obj 0.35039040604496
 x181_v0_t1 one_v0 1.0
 x181_v0_t1 teammax_t1 1.0
 x181_v0_t1 teammin_t1 -1.0
 x181_v0_t1 slots_t1 -1.0
 x181_v0_t1 window_x181 1.0
 x181_v0_t1 bottleneck_x181 0.5850837443911188
 x182_v0_t1 obj 0.3246242228826158
 x182_v0_t1 one_v0 1.0
 x182_v0_t1 teammax_t1 1.0
 x182_v0_t1 teammin_t1 -1.0
 x182_v0_t1 slots_t1 -1.0
 x182_v0_t1 window_x182 1.0
 x182_v0_t1 bottleneck_x182 0.6784709444939444
 x183_v0_t1 obj 0.35045440243054793
 x183_v0_t1 one_v0 1.0
 x183_v0_t1 teammax_t1 1.0
 x183_v0_t1 teammin_t1 -1.0
 x183_v0_t1 slots_t1 -1.0
 x183_v0_t1 window_x183 1.0
 x183_v0_t1 bottleneck_x183 0.6948214134836371
 x184_v0_t1 obj 0.4119077854020978
 x184_v0_t1 one_v0 1.0
 x184_v0_t1 teammax_t1 1.0
 x184_v0_t1 teammin_t1 -1.0
 x184_v0_t1 slots_t1 -1.0
 x184_v0_t1 window_x184 1.0
 x184_v0_t1 bottleneck_x184 0.7057808379066232
 x185_v1_t1 obj 0.13499909409985256
 x185_v1_t1 one_v1 1.0
 x185_v1_t1 teammax_t1 1.0
 x185_v1_t1 teammin_t1 -1.0
 x185_v1_t1 slots_t1 -1.0
 x185_v1_t1 window_x185 1.0
 x185_v1_t1 bottleneck_x185 0.38482578228898284
 x186_v1_t1 obj 0.13499909409985256
 x186_v1_t1 one_v1 1.0
 x186_v1_t1 teammax_t1 1.0
 x186_v1_t1 teammin_t1 -1.0
 x186_v1_t1 slots_t1 -1.0
 x186_v1_t1 window_x186 1.0
 x186_v1_t1 bottleneck_x186 0.38482578228898284
 x187_v1_t1 obj 0.13499909409985256
 x187_v1_t1 one_v1 1.0
 x187_v1_t1 teammax_t1 1.0
 x187_v1_t1 teammin_t1 -1.0
 x187_v1_t1 slots_t1 -1.0
 x187_v1_t1 window_x187 1.0
 x187_v1_t1 bottleneck_x187 0.38482578228898284
 x188_v1_t1 obj 0.13499909409985256
 x188_v1_t1 one_v1 1.0
 x188_v1_t1 teammax_t1 1.0
 x188_v1_t1 teammin_t1 -1.0
 x188_v1_t1 slots_t1 -1.0
 x188_v1_t1 window_x188 1.0
 x188_v1_t1 bottleneck_x188 0.38482578228898284
 x189_v1_t1 obj 0.13499909409985256
 x189_v1_t1 one_v1 1.0
 x189_v1_t1 teammax_t1 1.0
 x189_v1_t1 teammin_t1 -1.0
 x189_v1_t1 slots_t1 -1.0
 x189_v1_t1 window_x189 1.0
 x189_v1_t1 bottleneck_x189 0.38482578228898284
 x190_v2_t1 obj 0.04210070382961627
 x190_v2_t1 one_v2 1.0
 x190_v2_t1 teammax_t1 1.0
 x190_v2_t1 teammin_t1 -1.0
 x190_v2_t1 slots_t1 -1.0
 x190_v2_t1 window_x190 1.0
 x190_v2_t1 bottleneck_x190 0.7815244920123079
 x191_v2_t1 obj 0.041222284009822835
 x191_v2_t1 one_v2 1.0
 x191_v2_t1 teammax_t1 1.0
 x191_v2_t1 teammin_t1 -1.0
 x191_v2_t1 slots_t1 -1.0
 x191_v2_t1 window_x191 1.0
 x191_v2_t1 bottleneck_x191 0.7997547205519798
 x192_v2_t1 obj 0.042081761979244806
 x192_v2_t1 one_v2 1.0
 x192_v2_t1 teammax_t1 1.0
 x192_v2_t1 teammin_t1 -1.0
 x192_v2_t1 slots_t1 -1.0
 x192_v2_t1 window_x192 1.0
 x192_v2_t1 bottleneck_x192 0.8701819045411778
 x193_v2_t1 obj 0.525782876794639
 x193_v2_t1 one_v2 1.0
 x193_v2_t1 teammax_t1 1.0
 x193_v2_t1 teammin_t1 -1.0
 x193_v2_t1 slots_t1 -1.0
 x193_v2_t1 window_x193 1.0
 x193_v2_t1 bottleneck_x193 0.6180874631115686
 x194_v2_t1 obj 0.37531194427920533
 x194_v2_t1 one_v2 1.0
 x194_v2_t1 teammax_t1 1.0
 x194_v2_t1 teammin_t1 -1.0
 x194_v2_t1 slots_t1 -1.0
 x194_v2_t1 window_x194 1.0
 x194_v2_t1 bottleneck_x194 0.841300250355499
 x195_v3_t1 obj 0.09809719762341966
 x195_v3_t1 one_v3 1.0
 x195_v3_t1 teammax_t1 1.0
 x195_v3_t1 teammin_t1 -1.0
 x195_v3_t1 slots_t1 -1.0
 x195_v3_t1 window_x195 1.0
 x195_v3_t1 bottleneck_x195 0.4369552026471608
 x196_v3_t1 obj 0.03666317875119441
 x196_v3_t1 one_v3 1.0
 x196_v3_t1 teammax_t1 1.0
 x196_v3_t1 teammin_t1 -1.0
 x196_v3_t1 slots_t1 -1.0
 x196_v3_t1 window_x196 1.0
 x196_v3_t1 bottleneck_x196 0.4794365282935304
 x197_v3_t1 obj 0.03653695761716285
 x197_v3_t1 one_v3 1.0
 x197_v3_t1 teammax_t1 1.0
 x197_v3_t1 teammin_t1 -1.0
 x197_v3_t1 slots_t1 -1.0
 x197_v3_t1 window_x197 1.0
 x197_v3_t1 bottleneck_x197 0.4803244510050709
 x198_v3_t1 obj 0.0357293630869095
 x198_v3_t1 one_v3 1.0
 x198_v3_t1 teammax_t1 1.0
 x198_v3_t1 teammin_t1 -1.0
 x198_v3_t1 slots_t1 -1.0
 x198_v3_t1 window_x198 1.0
 x198_v3_t1 bottleneck_x198 0.4976667568332023
 x199_v3_t1 obj 0.03560314195287794
 x199_v3_t1 one_v3 1.0
 x199_v3_t1 teammax_t1 1.0
 x199_v3_t1 teammin_t1 -1.0
 x199_v3_t1 slots_t1 -1.0
 x199_v3_t1 window_x199 1.0
 x199_v3_t1 bottleneck_x199 0.4985546795447427
 x200_v4_t1 obj 0.3370979917467501
 x200_v4_t1 one_v4 1.0
 x200_v4_t1 teammax_t1 1.0
 x200_v4_t1 teammin_t1 -1.0
 x200_v4_t1 slots_t1 -1.0
 x200_v4_t1 window_x200 1.0
 x200_v4_t1 bottleneck_x200 0.5714649933578567
 x201_v4_t1 obj 0.3370979917467501
 x201_v4_t1 one_v4 1.0
 x201_v4_t1 teammax_t1 1.0
 x201_v4_t1 teammin_t1 -1.0
 x201_v4_t1 slots_t1 -1.0
 x201_v4_t1 window_x201 1.0
 x201_v4_t1 bottleneck_x201 0.5714649933578567
 x202_v4_t1 obj 0.3370979917467501
 x202_v4_t1 one_v4 1.0
 x202_v4_t1 teammax_t1 1.0
 x202_v4_t1 teammin_t1 -1.0
 x202_v4_t1 slots_t1 -1.0
 x202_v4_t1 window_x202 1.0
 x202_v4_t1 bottleneck_x202 0.5714649933578567
 x203_v4_t1 obj 0.3370979917467501
 x203_v4_t1 one_v4 1.0
 x203_v4_t1 teammax_t1 1.0
 x203_v4_t1 teammin_t1 -1.0
 x203_v4_t1 slots_t1 -1.0
 x203_v4_t1 window_x203 1.0
 x203_v4_t1 bottleneck_x203 0.5714649933578567
 x204_v4_t1 obj 0.3370979917467501
 x204_v4_t1 one_v4 1.0
 x204_v4_t1 teammax_t1 1.0
 x204_v4_t1 teammin_t1 -1.0
 x204_v4_t1 slots_t1 -1.0
 x204_v4_t1 window_x204 1.0
 x204_v4_t1 bottleneck_x204 0.5714649933578567
 x205_v5_t1 obj 0.09299529893535272
 x205_v5_t1 one_v5 1.0
 x205_v5_t1 teammax_t1 1.0
 x205_v5_t1 teammin_t1 -1.0
 x205_v5_t1 slots_t1 -1.0
 x205_v5_t1 window_x205 1.0
 x205_v5_t1 bottleneck_x205 0.5406886049503804
 x206_v5_t1 obj 0.07925719695406241
 x206_v5_t1 one_v5 1.0
 x206_v5_t1 teammax_t1 1.0
 x206_v5_t1 teammin_t1 -1.0
 x206_v5_t1 slots_t1 -1.0
 x206_v5_t1 window_x206 1.0
 x206_v5_t1 bottleneck_x206 0.5539146351354811
 x207_v5_t1 obj 0.09202657427427212
 x207_v5_t1 one_v5 1.0
 x207_v5_t1 teammax_t1 1.0
 x207_v5_t1 teammin_t1 -1.0
 x207_v5_t1 slots_t1 -1.0
 x207_v5_t1 window_x207 1.0
 x207_v5_t1 bottleneck_x207 0.5589188334900523
 x208_v5_t1 obj 0.0782884722929818
 x208_v5_t1 one_v5 1.0
 x208_v5_t1 teammax_t1 1.0
 x208_v5_t1 teammin_t1 -1.0
 x208_v5_t1 slots_t1 -1.0
 x208_v5_t1 window_x208 1.0
 x208_v5_t1 bottleneck_x208 0.5721448636751528
 x209_v5_t1 obj 0.09297440979195241
 x209_v5_t1 one_v5 1.0
 x209_v5_t1 teammax_t1 1.0
 x209_v5_t1 teammin_t1 -1.0
 x209_v5_t1 slots_t1 -1.0
 x209_v5_t1 window_x209 1.0
 x209_v5_t1 bottleneck_x209 0.6293460174792503
 x210_v0_t2 obj 0.3324313564787863
 x210_v0_t2 one_v0 1.0
 x210_v0_t2 teammax_t2 1.0
 x210_v0_t2 teammin_t2 -1.0
 x210_v0_t2 slots_t2 -1.0
 x210_v0_t2 window_x210 1.0
 x210_v0_t2 bottleneck_x210 0.745725258388438
 x211_v0_t2 obj 0.35826153602671823
 x211_v0_t2 one_v0 1.0
 x211_v0_t2 teammax_t2 1.0
 x211_v0_t2 teammin_t2 -1.0
 x211_v0_t2 slots_t2 -1.0
 x211_v0_t2 window_x211 1.0
 x211_v0_t2 bottleneck_x211 0.7620757273781307
 x212_v0_t2 obj 0.3701771927782903
 x212_v0_t2 one_v0 1.0
 x212_v0_t2 teammax_t2 1.0
 x212_v0_t2 teammin_t2 -1.0
 x212_v0_t2 slots_t2 -1.0
 x212_v0_t2 window_x212 1.0
 x212_v0_t2 bottleneck_x212 0.7598239702317378
 x213_v0_t2 obj 0.39651860491406554
 x213_v0_t2 one_v0 1.0
 x213_v0_t2 teammax_t2 1.0
 x213_v0_t2 teammin_t2 -1.0
 x213_v0_t2 slots_t2 -1.0
 x213_v0_t2 window_x213 1.0
 x213_v0_t2 bottleneck_x213 0.7743660946791995
 x214_v0_t2 obj 1.0
 x214_v0_t2 one_v0 1.0
 x214_v0_t2 teammax_t2 1.0
 x214_v0_t2 teammin_t2 -1.0
 x214_v0_t2 slots_t2 -1.0
 x214_v0_t2 window_x214 1.0
 x214_v0_t2 bottleneck_x214 0.5275647658062299
 x215_v1_t2 obj 0.040350360510648935
 x215_v1_t2 one_v1 1.0
 x215_v1_t2 teammax_t2 1.0
 x215_v1_t2 teammin_t2 -1.0
 x215_v1_t2 slots_t2 -1.0
 x215_v1_t2 window_x215 1.0
 x215_v1_t2 bottleneck_x215 0.2512882180650455
 x216_v1_t2 obj 0.040350360510648935
 x216_v1_t2 one_v1 1.0
 x216_v1_t2 teammax_t2 1.0
 x216_v1_t2 teammin_t2 -1.0
 x216_v1_t2 slots_t2 -1.0
 x216_v1_t2 window_x216 1.0
 x216_v1_t2 bottleneck_x216 0.2512882180650455
 x217_v1_t2 obj 0.040350360510648935
 x217_v1_t2 one_v1 1.0
 x217_v1_t2 teammax_t2 1.0
 x217_v1_t2 teammin_t2 -1.0
 x217_v1_t2 slots_t2 -1.0
 x217_v1_t2 window_x217 1.0
 x217_v1_t2 bottleneck_x217 0.2512882180650455
 x218_v1_t2 obj 0.040350360510648935
 x218_v1_t2 one_v1 1.0
 x218_v1_t2 teammax_t2 1.0
 x218_v1_t2 teammin_t2 -1.0
 x218_v1_t2 slots_t2 -1.0
 x218_v1_t2 window_x218 1.0
 x218_v1_t2 bottleneck_x218 0.2512882180650455
 x219_v1_t2 obj 0.040350360510648935
 x219_v1_t2 one_v1 1.0
 x219_v1_t2 teammax_t2 1.0
 x219_v1_t2 teammin_t2 -1.0
 x219_v1_t2 slots_t2 -1.0
 x219_v1_t2 window_x219 1.0
 x219_v1_t2 bottleneck_x219 0.2512882180650455
 x220_v2_t2 obj 0.16168154465828333
 x220_v2_t2 one_v2 1.0
 x220_v2_t2 teammax_t2 1.0
 x220_v2_t2 teammin_t2 -1.0
 x220_v2_t2 slots_t2 -1.0
 x220_v2_t2 window_x220 1.0
 x220_v2_t2 bottleneck_x220 0.4432530029188209
 x221_v2_t2 obj 0.04553105413178395
 x221_v2_t2 one_v2 1.0
 x221_v2_t2 teammax_t2 1.0
 x221_v2_t2 teammin_t2 -1.0
 x221_v2_t2 slots_t2 -1.0
 x221_v2_t2 window_x221 1.0
 x221_v2_t2 bottleneck_x221 0.6584609359245477
 x222_v2_t2 obj 0.04764001247447143
 x222_v2_t2 one_v2 1.0
 x222_v2_t2 teammax_t2 1.0
 x222_v2_t2 teammin_t2 -1.0
 x222_v2_t2 slots_t2 -1.0
 x222_v2_t2 window_x222 1.0
 x222_v2_t2 bottleneck_x222 0.8670090344464733
 x223_v2_t2 obj 0.32020352409787417
 x223_v2_t2 one_v2 1.0
 x223_v2_t2 teammax_t2 1.0
 x223_v2_t2 teammin_t2 -1.0
 x223_v2_t2 slots_t2 -1.0
 x223_v2_t2 window_x223 1.0
 x223_v2_t2 bottleneck_x223 0.7592154021051174
 x224_v2_t2 obj 0.32691967231224345
 x224_v2_t2 one_v2 1.0
 x224_v2_t2 teammax_t2 1.0
 x224_v2_t2 teammin_t2 -1.0
 x224_v2_t2 slots_t2 -1.0
 x224_v2_t2 window_x224 1.0
 x224_v2_t2 bottleneck_x224 0.8143235540248913
 x225_v3_t2 obj 0.0403098574507961
 x225_v3_t2 one_v3 1.0
 x225_v3_t2 teammax_t2 1.0
 x225_v3_t2 teammin_t2 -1.0
 x225_v3_t2 slots_t2 -1.0
 x225_v3_t2 window_x225 1.0
 x225_v3_t2 bottleneck_x225 0.3563729722057702
 x226_v3_t2 obj 0.04018363631676454
 x226_v3_t2 one_v3 1.0
 x226_v3_t2 teammax_t2 1.0
 x226_v3_t2 teammin_t2 -1.0
 x226_v3_t2 slots_t2 -1.0
 x226_v3_t2 window_x226 1.0
 x226_v3_t2 bottleneck_x226 0.3572608949173106
 x227_v3_t2 obj 0.07986012300202185
 x227_v3_t2 one_v3 1.0
 x227_v3_t2 teammax_t2 1.0
 x227_v3_t2 teammin_t2 -1.0
 x227_v3_t2 slots_t2 -1.0
 x227_v3_t2 window_x227 1.0
 x227_v3_t2 bottleneck_x227 0.5212992340693269
 x228_v3_t2 obj 0.04443455042732142
 x228_v3_t2 one_v3 1.0
 x228_v3_t2 teammax_t2 1.0
 x228_v3_t2 teammin_t2 -1.0
 x228_v3_t2 slots_t2 -1.0
 x228_v3_t2 window_x228 1.0
 x228_v3_t2 bottleneck_x228 0.5524263563271766
 x229_v3_t2 obj 0.042551813166445844
 x229_v3_t2 one_v3 1.0
 x229_v3_t2 teammax_t2 1.0
 x229_v3_t2 teammin_t2 -1.0
 x229_v3_t2 slots_t2 -1.0
 x229_v3_t2 window_x229 1.0
 x229_v3_t2 bottleneck_x229 0.5649210707276958
 x230_v4_t2 obj 0.31020080596383803
 x230_v4_t2 one_v4 1.0
 x230_v4_t2 teammax_t2 1.0
 x230_v4_t2 teammin_t2 -1.0
 x230_v4_t2 slots_t2 -1.0
 x230_v4_t2 window_x230 1.0
 x230_v4_t2 bottleneck_x230 0.7485116314093586
 x231_v4_t2 obj 0.31020080596383803
 x231_v4_t2 one_v4 1.0
 x231_v4_t2 teammax_t2 1.0
 x231_v4_t2 teammin_t2 -1.0
 x231_v4_t2 slots_t2 -1.0
 x231_v4_t2 window_x231 1.0
 x231_v4_t2 bottleneck_x231 0.7485116314093586
 x232_v4_t2 obj 0.9307506077983232
 x232_v4_t2 one_v4 1.0
 x232_v4_t2 teammax_t2 1.0
 x232_v4_t2 teammin_t2 -1.0
 x232_v4_t2 slots_t2 -1.0
 x232_v4_t2 window_x232 1.0
 x232_v4_t2 bottleneck_x232 0.8197225723143866
 x233_v4_t2 obj 0.9307506077983232
 x233_v4_t2 one_v4 1.0
 x233_v4_t2 teammax_t2 1.0
 x233_v4_t2 teammin_t2 -1.0
 x233_v4_t2 slots_t2 -1.0
 x233_v4_t2 window_x233 1.0
 x233_v4_t2 bottleneck_x233 0.8197225723143866
 x234_v4_t2 obj 0.7163605148518101
 x234_v4_t2 one_v4 1.0
 x234_v4_t2 teammax_t2 1.0
 x234_v4_t2 teammin_t2 -1.0
 x234_v4_t2 slots_t2 -1.0
 x234_v4_t2 window_x234 1.0
 x234_v4_t2 bottleneck_x234 0.6381268081465211
 x235_v5_t2 obj 0.0967783020723227
 x235_v5_t2 one_v5 1.0
 x235_v5_t2 teammax_t2 1.0
 x235_v5_t2 teammin_t2 -1.0
 x235_v5_t2 slots_t2 -1.0
 x235_v5_t2 window_x235 1.0
 x235_v5_t2 bottleneck_x235 0.41762504886262025
 x236_v5_t2 obj 0.0830402000910324
 x236_v5_t2 one_v5 1.0
 x236_v5_t2 teammax_t2 1.0
 x236_v5_t2 teammin_t2 -1.0
 x236_v5_t2 slots_t2 -1.0
 x236_v5_t2 window_x236 1.0
 x236_v5_t2 bottleneck_x236 0.43085107904772085
 x237_v5_t2 obj 0.09725223585579741
 x237_v5_t2 one_v5 1.0
 x237_v5_t2 teammax_t2 1.0
 x237_v5_t2 teammin_t2 -1.0
 x237_v5_t2 slots_t2 -1.0
 x237_v5_t2 window_x237 1.0
 x237_v5_t2 bottleneck_x237 0.4424873636871569
 x238_v5_t2 obj 0.06532131751948847
 x238_v5_t2 one_v5 1.0
 x238_v5_t2 teammax_t2 1.0
 x238_v5_t2 teammin_t2 -1.0
 x238_v5_t2 slots_t2 -1.0
 x238_v5_t2 window_x238 1.0
 x238_v5_t2 bottleneck_x238 0.610023647489297
 x239_v5_t2 obj 0.09910406921659486
 x239_v5_t2 one_v5 1.0
 x239_v5_t2 teammax_t2 1.0
 x239_v5_t2 teammin_t2 -1.0
 x239_v5_t2 slots_t2 -1.0
 x239_v5_t2 window_x239 1.0
 x239_v5_t2 bottleneck_x239 0.6261731473845459
 y0 obj -3.3333333333333335
 y0 teammax_t0 -6.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -3.3333333333333335
 y1 teammax_t1 -6.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -3.3333333333333335
 y2 teammax_t2 -6.0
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
 tot_t0_0 window_x150 -1.0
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
 tot_t0_0 window_x176 -1.0
 tot_t0_0 window_x177 -1.0
 tot_t0_0 window_x178 -1.0
 tot_t0_0 window_x179 -1.0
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
 tot_t1_0 window_x90 -1.0
 tot_t1_0 window_x91 -1.0
 tot_t1_0 window_x92 -1.0
 tot_t1_0 window_x93 -1.0
 tot_t1_0 window_x94 -1.0
 tot_t1_0 window_x95 -1.0
 tot_t1_0 window_x96 -1.0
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
 tot_t1_0 window_x201 -1.0
 tot_t1_0 window_x202 -1.0
 tot_t1_0 window_x203 -1.0
 tot_t1_0 window_x204 -1.0
 tot_t1_0 window_x205 -1.0
 tot_t1_0 window_x206 -1.0
 tot_t1_0 window_x207 -1.0
 tot_t1_0 window_x208 -1.0
 tot_t1_0 window_x209 -1.0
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
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v2_t0
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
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
 BV bnd x37_v4_t0
 BV bnd x38_v5_t0
 BV bnd x39_v5_t0
 BV bnd x40_v5_t0
 BV bnd x41_v5_t0
 BV bnd x42_v5_t0
 BV bnd x43_v5_t0
 BV bnd x44_v5_t0
 BV bnd x45_v0_t1
 BV bnd x46_v0_t1
 BV bnd x47_v0_t1
 BV bnd x48_v0_t1
 BV bnd x49_v0_t1
 BV bnd x50_v0_t1
 BV bnd x51_v0_t1
 BV bnd x52_v0_t1
 BV bnd x53_v1_t1
 BV bnd x54_v1_t1
 BV bnd x55_v1_t1
 BV bnd x56_v1_t1
 BV bnd x57_v1_t1
 BV bnd x58_v1_t1
 BV bnd x59_v1_t1
 BV bnd x60_v1_t1
 BV bnd x61_v1_t1
 BV bnd x62_v1_t1
 BV bnd x63_v2_t1
 BV bnd x64_v2_t1
 BV bnd x65_v2_t1
 BV bnd x66_v2_t1
 BV bnd x67_v2_t1
 BV bnd x68_v2_t1
 BV bnd x69_v2_t1
 BV bnd x70_v2_t1
 BV bnd x71_v3_t1
 BV bnd x72_v3_t1
 BV bnd x73_v3_t1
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
 BV bnd x85_v4_t1
 BV bnd x86_v4_t1
 BV bnd x87_v4_t1
 BV bnd x88_v5_t1
 BV bnd x89_v5_t1
 BV bnd x90_v5_t1
 BV bnd x91_v5_t1
 BV bnd x92_v5_t1
 BV bnd x93_v5_t1
 BV bnd x94_v5_t1
 BV bnd x95_v5_t1
 BV bnd x96_v5_t1
 BV bnd x97_v0_t2
 BV bnd x98_v0_t2
 BV bnd x99_v0_t2
 BV bnd x100_v0_t2
 BV bnd x101_v0_t2
 BV bnd x102_v0_t2
 BV bnd x103_v0_t2
 BV bnd x104_v0_t2
 BV bnd x105_v0_t2
 BV bnd x106_v0_t2
 BV bnd x107_v1_t2
 BV bnd x108_v1_t2
 BV bnd x109_v1_t2
 BV bnd x110_v1_t2
 BV bnd x111_v1_t2
 BV bnd x112_v1_t2
 BV bnd x113_v1_t2
 BV bnd x114_v1_t2
 BV bnd x115_v2_t2
 BV bnd x116_v2_t2
 BV bnd x117_v2_t2
 BV bnd x118_v2_t2
 BV bnd x119_v2_t2
 BV bnd x120_v2_t2
 BV bnd x121_v2_t2
 BV bnd x122_v2_t2
 BV bnd x123_v3_t2
 BV bnd x124_v3_t2
 BV bnd x125_v3_t2
 BV bnd x126_v3_t2
 BV bnd x127_v3_t2
 BV bnd x128_v3_t2
 BV bnd x129_v3_t2
 BV bnd x130_v3_t2
 BV bnd x131_v3_t2
 BV bnd x132_v4_t2
 BV bnd x133_v4_t2
 BV bnd x134_v4_t2
 BV bnd x135_v4_t2
 BV bnd x136_v4_t2
 BV bnd x137_v4_t2
 BV bnd x138_v4_t2
 BV bnd x139_v4_t2
 BV bnd x140_v4_t2
 BV bnd x141_v5_t2
 BV bnd x142_v5_t2
 BV bnd x143_v5_t2
 BV bnd x144_v5_t2
 BV bnd x145_v5_t2
 BV bnd x146_v5_t2
 BV bnd x147_v5_t2
 BV bnd x148_v5_t2
 BV bnd x149_v5_t2
 BV bnd x150_v0_t0
 BV bnd x151_v0_t0
 BV bnd x152_v0_t0
 BV bnd x153_v0_t0
 BV bnd x154_v0_t0
 BV bnd x155_v1_t0
 BV bnd x156_v1_t0
 BV bnd x157_v1_t0
 BV bnd x158_v1_t0
 BV bnd x159_v1_t0
 BV bnd x160_v2_t0
 BV bnd x161_v2_t0
 BV bnd x162_v2_t0
 BV bnd x163_v2_t0
 BV bnd x164_v2_t0
 BV bnd x165_v3_t0
 BV bnd x166_v3_t0
 BV bnd x167_v3_t0
 BV bnd x168_v3_t0
 BV bnd x169_v3_t0
 BV bnd x170_v4_t0
 BV bnd x171_v4_t0
 BV bnd x172_v4_t0
 BV bnd x173_v4_t0
 BV bnd x174_v4_t0
 BV bnd x175_v5_t0
 BV bnd x176_v5_t0
 BV bnd x177_v5_t0
 BV bnd x178_v5_t0
 BV bnd x179_v5_t0
 BV bnd x180_v0_t1
 BV bnd x181_v0_t1
 BV bnd x182_v0_t1
 BV bnd x183_v0_t1
 BV bnd x184_v0_t1
 BV bnd x185_v1_t1
 BV bnd x186_v1_t1
 BV bnd x187_v1_t1
 BV bnd x188_v1_t1
 BV bnd x189_v1_t1
 BV bnd x190_v2_t1
 BV bnd x191_v2_t1
 BV bnd x192_v2_t1
 BV bnd x193_v2_t1
 BV bnd x194_v2_t1
 BV bnd x195_v3_t1
 BV bnd x196_v3_t1
 BV bnd x197_v3_t1
 BV bnd x198_v3_t1
 BV bnd x199_v3_t1
 BV bnd x200_v4_t1
 BV bnd x201_v4_t1
 BV bnd x202_v4_t1
 BV bnd x203_v4_t1
 BV bnd x204_v4_t1
 BV bnd x205_v5_t1
 BV bnd x206_v5_t1
 BV bnd x207_v5_t1
 BV bnd x208_v5_t1
 BV bnd x209_v5_t1
 BV bnd x210_v0_t2
 BV bnd x211_v0_t2
 BV bnd x212_v0_t2
 BV bnd x213_v0_t2
 BV bnd x214_v0_t2
 BV bnd x215_v1_t2
 BV bnd x216_v1_t2
 BV bnd x217_v1_t2
 BV bnd x218_v1_t2
 BV bnd x219_v1_t2
 BV bnd x220_v2_t2
 BV bnd x221_v2_t2
 BV bnd x222_v2_t2
 BV bnd x223_v2_t2
 BV bnd x224_v2_t2
 BV bnd x225_v3_t2
 BV bnd x226_v3_t2
 BV bnd x227_v3_t2
 BV bnd x228_v3_t2
 BV bnd x229_v3_t2
 BV bnd x230_v4_t2
 BV bnd x231_v4_t2
 BV bnd x232_v4_t2
 BV bnd x233_v4_t2
 BV bnd x234_v4_t2
 BV bnd x235_v5_t2
 BV bnd x236_v5_t2
 BV bnd x237_v5_t2
 BV bnd x238_v5_t2
 BV bnd x239_v5_t2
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
ENDATA
