NAME cluttered-41-minmax-length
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
 L window_x65
 L window_x66
 L window_x67
 L window_x68
 L window_x69
 L window_x70
 L window_x71
 L window_x72
 L window_x73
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x141
 L window_x142
 L window_x143
 L window_x144
 L window_x145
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.15144241615674162
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.6178782073727644
 x1_v0_t0 obj 0.11874154530636645
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5810920039487997
 x2_v0_t0 obj 0.16150809461836357
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.702950802328147
 x3_v0_t0 obj 0.15778303881501574
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.6575704455426715
 x4_v0_t0 obj 0.15398357079252203
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.6317783020890508
 x5_v0_t0 obj 0.1492498198626961
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.618999080530117
 x6_v0_t0 obj 0.1500541533402512
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.6265515108987282
 x7_v0_t0 obj 0.14466314792238572
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.6490713779352331
 x8_v0_t0 obj 0.15624988331229064
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.6981473429041025
 x9_v1_t0 obj 0.21094007675500387
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.5722087126720431
 x10_v1_t0 obj 0.2080052994788299
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5720931957642184
 x11_v1_t0 obj 0.1694495393270197
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.5746090817610178
 x12_v1_t0 obj 0.16943075634543725
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.5746451655689371
 x13_v1_t0 obj 0.1694202557410211
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.5746072527430521
 x14_v1_t0 obj 0.214297918643864
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.5720694085198
 x15_v1_t0 obj 0.21458232841372674
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.572064612145047
 x16_v1_t0 obj 0.21393309310548614
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.5720727217137294
 x17_v1_t0 obj 0.2165566897854224
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.5720738604865421
 x18_v2_t0 obj 0.3299952660041966
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.6279375992647267
 x19_v2_t0 obj 0.494821026514959
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.54277603815177
 x20_v2_t0 obj 0.4031048834530783
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.6167150849632553
 x21_v2_t0 obj 1.0
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.6130253931126091
 x22_v2_t0 obj 0.33213032904671924
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.6326010646012878
 x23_v2_t0 obj 0.3230026291247727
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.7145865436762657
 x24_v2_t0 obj 0.3059866130026354
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.6755519017165279
 x25_v2_t0 obj 0.30431651698154577
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.6499380370118056
 x26_v3_t0 obj 0.2782673622642975
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.6083672917159383
 x27_v3_t0 obj 0.2782673622642975
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.6083672917159383
 x28_v3_t0 obj 0.2782673622642975
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.6083672917159383
 x29_v3_t0 obj 0.2782673622642975
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.6083672917159383
 x30_v3_t0 obj 0.2782673622642975
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.6083672917159383
 x31_v3_t0 obj 0.2782673622642975
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.6083672917159383
 x32_v3_t0 obj 0.2782673622642975
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.6083672917159383
 x33_v3_t0 obj 0.21743784039790243
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.722156929372625
 x34_v4_t0 obj 0.12345275397897676
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.4658553943181633
 x35_v4_t0 obj 0.09888986456298093
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.43651221370428445
 x36_v4_t0 obj 0.12167277585613764
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.58608133820573
 x37_v4_t0 obj 0.11326069255877418
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.5273492517655815
 x38_v4_t0 obj 0.11557175200785547
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.5074219855900771
 x39_v4_t0 obj 0.12306896792221828
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.5010483420133967
 x40_v4_t0 obj 0.11827487508178318
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x40_v4_t0 bottleneck_x40 0.4589508251821045
 x41_v4_t0 obj 0.1153915101887237
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x41_v4_t0 bottleneck_x41 0.45930996748376884
 x42_v4_t0 obj 0.11478503970600976
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x42_v4_t0 bottleneck_x42 0.4668654834894266
 x43_v4_t0 obj 0.11720940873184663
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x43_v4_t0 bottleneck_x43 0.4859700777755269
 x44_v4_t0 obj 0.13028293664534638
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x44_v4_t0 bottleneck_x44 0.5230344575602803
 x45_v5_t0 obj 0.258100312472248
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x45_v5_t0 bottleneck_x45 0.8100876978097871
 x46_v5_t0 obj 0.3460887752484962
 x46_v5_t0 one_v5 1.0
 x46_v5_t0 teammax_t0 1.0
 x46_v5_t0 teammin_t0 -1.0
 x46_v5_t0 slots_t0 -1.0
 x46_v5_t0 window_x46 1.0
 x46_v5_t0 bottleneck_x46 0.7356845523247251
 x47_v5_t0 obj 0.17804681613806062
 x47_v5_t0 one_v5 1.0
 x47_v5_t0 teammax_t0 1.0
 x47_v5_t0 teammin_t0 -1.0
 x47_v5_t0 slots_t0 -1.0
 x47_v5_t0 window_x47 1.0
 x47_v5_t0 bottleneck_x47 0.9576204298334977
 x48_v5_t0 obj 0.40514090806752845
 x48_v5_t0 one_v5 1.0
 x48_v5_t0 teammax_t0 1.0
 x48_v5_t0 teammin_t0 -1.0
 x48_v5_t0 slots_t0 -1.0
 x48_v5_t0 window_x48 1.0
 x48_v5_t0 bottleneck_x48 0.8492464741078777
 x49_v5_t0 obj 0.2855685146930597
 x49_v5_t0 one_v5 1.0
 x49_v5_t0 teammax_t0 1.0
 x49_v5_t0 teammin_t0 -1.0
 x49_v5_t0 slots_t0 -1.0
 x49_v5_t0 window_x49 1.0
 x49_v5_t0 bottleneck_x49 0.8676236165584498
 x50_v5_t0 obj 0.26880972558482324
 x50_v5_t0 one_v5 1.0
 x50_v5_t0 teammax_t0 1.0
 x50_v5_t0 teammin_t0 -1.0
 x50_v5_t0 slots_t0 -1.0
 x50_v5_t0 window_x50 1.0
 x50_v5_t0 bottleneck_x50 0.8357036487047151
 x51_v5_t0 obj 0.2621104813297238
 x51_v5_t0 one_v5 1.0
 x51_v5_t0 teammax_t0 1.0
 x51_v5_t0 teammin_t0 -1.0
 x51_v5_t0 slots_t0 -1.0
 x51_v5_t0 window_x51 1.0
 x51_v5_t0 bottleneck_x51 0.8199541438150321
 x52_v5_t0 obj 0.2589995766533339
 x52_v5_t0 one_v5 1.0
 x52_v5_t0 teammax_t0 1.0
 x52_v5_t0 teammin_t0 -1.0
 x52_v5_t0 slots_t0 -1.0
 x52_v5_t0 window_x52 1.0
 x52_v5_t0 bottleneck_x52 0.805318933212636
 x53_v5_t0 obj 0.26448090804468105
 x53_v5_t0 one_v5 1.0
 x53_v5_t0 teammax_t0 1.0
 x53_v5_t0 teammin_t0 -1.0
 x53_v5_t0 slots_t0 -1.0
 x53_v5_t0 window_x53 1.0
 x53_v5_t0 bottleneck_x53 0.8077695552909746
 x54_v5_t0 obj 0.28065167942619396
 x54_v5_t0 one_v5 1.0
 x54_v5_t0 teammax_t0 1.0
 x54_v5_t0 teammin_t0 -1.0
 x54_v5_t0 slots_t0 -1.0
 x54_v5_t0 window_x54 1.0
 x54_v5_t0 bottleneck_x54 0.8176607374363126
 x55_v6_t0 obj 0.20520556634331424
 x55_v6_t0 one_v6 1.0
 x55_v6_t0 teammax_t0 1.0
 x55_v6_t0 teammin_t0 -1.0
 x55_v6_t0 slots_t0 -1.0
 x55_v6_t0 window_x55 1.0
 x55_v6_t0 bottleneck_x55 0.8636737239205174
 x56_v6_t0 obj 0.31590363071178407
 x56_v6_t0 one_v6 1.0
 x56_v6_t0 teammax_t0 1.0
 x56_v6_t0 teammin_t0 -1.0
 x56_v6_t0 slots_t0 -1.0
 x56_v6_t0 window_x56 1.0
 x56_v6_t0 bottleneck_x56 0.7436349608898667
 x57_v6_t0 obj 0.1258306032886927
 x57_v6_t0 one_v6 1.0
 x57_v6_t0 teammax_t0 1.0
 x57_v6_t0 teammin_t0 -1.0
 x57_v6_t0 slots_t0 -1.0
 x57_v6_t0 window_x57 1.0
 x57_v6_t0 bottleneck_x57 0.8598781256349448
 x58_v6_t0 obj 0.1304024125419655
 x58_v6_t0 one_v6 1.0
 x58_v6_t0 teammax_t0 1.0
 x58_v6_t0 teammin_t0 -1.0
 x58_v6_t0 slots_t0 -1.0
 x58_v6_t0 window_x58 1.0
 x58_v6_t0 bottleneck_x58 0.8321730402125429
 x59_v6_t0 obj 0.137671764874143
 x59_v6_t0 one_v6 1.0
 x59_v6_t0 teammax_t0 1.0
 x59_v6_t0 teammin_t0 -1.0
 x59_v6_t0 slots_t0 -1.0
 x59_v6_t0 window_x59 1.0
 x59_v6_t0 bottleneck_x59 0.8310828994834725
 x60_v6_t0 obj 0.2322488402761526
 x60_v6_t0 one_v6 1.0
 x60_v6_t0 teammax_t0 1.0
 x60_v6_t0 teammin_t0 -1.0
 x60_v6_t0 slots_t0 -1.0
 x60_v6_t0 window_x60 1.0
 x60_v6_t0 bottleneck_x60 0.890119778716575
 x61_v6_t0 obj 0.20156191379629693
 x61_v6_t0 one_v6 1.0
 x61_v6_t0 teammax_t0 1.0
 x61_v6_t0 teammin_t0 -1.0
 x61_v6_t0 slots_t0 -1.0
 x61_v6_t0 window_x61 1.0
 x61_v6_t0 bottleneck_x61 0.8608692371040957
 x62_v6_t0 obj 0.19834417797604537
 x62_v6_t0 one_v6 1.0
 x62_v6_t0 teammax_t0 1.0
 x62_v6_t0 teammin_t0 -1.0
 x62_v6_t0 slots_t0 -1.0
 x62_v6_t0 window_x62 1.0
 x62_v6_t0 bottleneck_x62 0.8665668678325064
 x63_v6_t0 obj 0.19853104067192817
 x63_v6_t0 one_v6 1.0
 x63_v6_t0 teammax_t0 1.0
 x63_v6_t0 teammin_t0 -1.0
 x63_v6_t0 slots_t0 -1.0
 x63_v6_t0 window_x63 1.0
 x63_v6_t0 bottleneck_x63 0.8839837941951746
 x64_v6_t0 obj 0.2000886024657997
 x64_v6_t0 one_v6 1.0
 x64_v6_t0 teammax_t0 1.0
 x64_v6_t0 teammin_t0 -1.0
 x64_v6_t0 slots_t0 -1.0
 x64_v6_t0 window_x64 1.0
 x64_v6_t0 bottleneck_x64 0.9297369988011231
 x65_v7_t0 obj 0.19416600318640506
 x65_v7_t0 one_v7 1.0
 x65_v7_t0 teammax_t0 1.0
 x65_v7_t0 teammin_t0 -1.0
 x65_v7_t0 slots_t0 -1.0
 x65_v7_t0 window_x65 1.0
 x65_v7_t0 bottleneck_x65 0.6103319230924784
 x66_v7_t0 obj 0.15445161797008647
 x66_v7_t0 one_v7 1.0
 x66_v7_t0 teammax_t0 1.0
 x66_v7_t0 teammin_t0 -1.0
 x66_v7_t0 slots_t0 -1.0
 x66_v7_t0 window_x66 1.0
 x66_v7_t0 bottleneck_x66 0.5793167504768679
 x67_v7_t0 obj 0.23778625680985319
 x67_v7_t0 one_v7 1.0
 x67_v7_t0 teammax_t0 1.0
 x67_v7_t0 teammin_t0 -1.0
 x67_v7_t0 slots_t0 -1.0
 x67_v7_t0 window_x67 1.0
 x67_v7_t0 bottleneck_x67 0.7596897344444579
 x68_v7_t0 obj 0.20298115694007876
 x68_v7_t0 one_v7 1.0
 x68_v7_t0 teammax_t0 1.0
 x68_v7_t0 teammin_t0 -1.0
 x68_v7_t0 slots_t0 -1.0
 x68_v7_t0 window_x68 1.0
 x68_v7_t0 bottleneck_x68 0.6716092558534413
 x69_v7_t0 obj 0.19871022915066133
 x69_v7_t0 one_v7 1.0
 x69_v7_t0 teammax_t0 1.0
 x69_v7_t0 teammin_t0 -1.0
 x69_v7_t0 slots_t0 -1.0
 x69_v7_t0 window_x69 1.0
 x69_v7_t0 bottleneck_x69 0.6173590918275924
 x70_v7_t0 obj 0.19098102637372727
 x70_v7_t0 one_v7 1.0
 x70_v7_t0 teammax_t0 1.0
 x70_v7_t0 teammin_t0 -1.0
 x70_v7_t0 slots_t0 -1.0
 x70_v7_t0 window_x70 1.0
 x70_v7_t0 bottleneck_x70 0.6128340486145057
 x71_v7_t0 obj 0.18978265285451823
 x71_v7_t0 one_v7 1.0
 x71_v7_t0 teammax_t0 1.0
 x71_v7_t0 teammin_t0 -1.0
 x71_v7_t0 slots_t0 -1.0
 x71_v7_t0 window_x71 1.0
 x71_v7_t0 bottleneck_x71 0.6246749164368653
 x72_v7_t0 obj 0.19009887292369537
 x72_v7_t0 one_v7 1.0
 x72_v7_t0 teammax_t0 1.0
 x72_v7_t0 teammin_t0 -1.0
 x72_v7_t0 slots_t0 -1.0
 x72_v7_t0 window_x72 1.0
 x72_v7_t0 bottleneck_x72 0.6469803259158732
 x73_v7_t0 obj 0.1928002948059238
 x73_v7_t0 one_v7 1.0
 x73_v7_t0 teammax_t0 1.0
 x73_v7_t0 teammin_t0 -1.0
 x73_v7_t0 slots_t0 -1.0
 x73_v7_t0 window_x73 1.0
 x73_v7_t0 bottleneck_x73 0.6901809029566359
 x74_v0_t1 obj 0.10577175650733563
 x74_v0_t1 one_v0 1.0
 x74_v0_t1 teammax_t1 1.0
 x74_v0_t1 teammin_t1 -1.0
 x74_v0_t1 slots_t1 -1.0
 x74_v0_t1 window_x74 1.0
 x74_v0_t1 bottleneck_x74 0.7161970744358399
 x75_v0_t1 obj 0.14796929407345946
 x75_v0_t1 one_v0 1.0
 x75_v0_t1 teammax_t1 1.0
 x75_v0_t1 teammin_t1 -1.0
 x75_v0_t1 slots_t1 -1.0
 x75_v0_t1 window_x75 1.0
 x75_v0_t1 bottleneck_x75 0.6820577462727341
 x76_v0_t1 obj 0.11267083568077785
 x76_v0_t1 one_v0 1.0
 x76_v0_t1 teammax_t1 1.0
 x76_v0_t1 teammin_t1 -1.0
 x76_v0_t1 slots_t1 -1.0
 x76_v0_t1 window_x76 1.0
 x76_v0_t1 bottleneck_x76 0.7826041491992602
 x77_v0_t1 obj 0.10952012224459758
 x77_v0_t1 one_v0 1.0
 x77_v0_t1 teammax_t1 1.0
 x77_v0_t1 teammin_t1 -1.0
 x77_v0_t1 slots_t1 -1.0
 x77_v0_t1 window_x77 1.0
 x77_v0_t1 bottleneck_x77 0.7468664459082252
 x78_v0_t1 obj 0.10721850417927332
 x78_v0_t1 one_v0 1.0
 x78_v0_t1 teammax_t1 1.0
 x78_v0_t1 teammin_t1 -1.0
 x78_v0_t1 slots_t1 -1.0
 x78_v0_t1 window_x78 1.0
 x78_v0_t1 bottleneck_x78 0.7260860348198298
 x79_v0_t1 obj 0.10552337140642813
 x79_v0_t1 one_v0 1.0
 x79_v0_t1 teammax_t1 1.0
 x79_v0_t1 teammin_t1 -1.0
 x79_v0_t1 slots_t1 -1.0
 x79_v0_t1 window_x79 1.0
 x79_v0_t1 bottleneck_x79 0.7208108899246888
 x80_v0_t1 obj 0.10641167216668973
 x80_v0_t1 one_v0 1.0
 x80_v0_t1 teammax_t1 1.0
 x80_v0_t1 teammin_t1 -1.0
 x80_v0_t1 slots_t1 -1.0
 x80_v0_t1 window_x80 1.0
 x80_v0_t1 bottleneck_x80 0.7323131623159159
 x81_v0_t1 obj 0.10880925705141055
 x81_v0_t1 one_v0 1.0
 x81_v0_t1 teammax_t1 1.0
 x81_v0_t1 teammin_t1 -1.0
 x81_v0_t1 slots_t1 -1.0
 x81_v0_t1 window_x81 1.0
 x81_v0_t1 bottleneck_x81 0.7584457562919056
 x82_v1_t1 obj 0.1667489347450185
 x82_v1_t1 one_v1 1.0
 x82_v1_t1 teammax_t1 1.0
 x82_v1_t1 teammin_t1 -1.0
 x82_v1_t1 slots_t1 -1.0
 x82_v1_t1 window_x82 1.0
 x82_v1_t1 bottleneck_x82 0.7000768257058022
 x83_v1_t1 obj 0.6099522434900803
 x83_v1_t1 one_v1 1.0
 x83_v1_t1 teammax_t1 1.0
 x83_v1_t1 teammin_t1 -1.0
 x83_v1_t1 slots_t1 -1.0
 x83_v1_t1 window_x83 1.0
 x83_v1_t1 bottleneck_x83 0.6705904816056233
 x84_v1_t1 obj 0.37457967653791563
 x84_v1_t1 one_v1 1.0
 x84_v1_t1 teammax_t1 1.0
 x84_v1_t1 teammin_t1 -1.0
 x84_v1_t1 slots_t1 -1.0
 x84_v1_t1 window_x84 1.0
 x84_v1_t1 bottleneck_x84 0.686758021106611
 x85_v1_t1 obj 0.3721480259599026
 x85_v1_t1 one_v1 1.0
 x85_v1_t1 teammax_t1 1.0
 x85_v1_t1 teammin_t1 -1.0
 x85_v1_t1 slots_t1 -1.0
 x85_v1_t1 window_x85 1.0
 x85_v1_t1 bottleneck_x85 0.6868614632148474
 x86_v1_t1 obj 0.3850970229873555
 x86_v1_t1 one_v1 1.0
 x86_v1_t1 teammax_t1 1.0
 x86_v1_t1 teammin_t1 -1.0
 x86_v1_t1 slots_t1 -1.0
 x86_v1_t1 window_x86 1.0
 x86_v1_t1 bottleneck_x86 0.686525283423459
 x87_v1_t1 obj 0.36602326192591833
 x87_v1_t1 one_v1 1.0
 x87_v1_t1 teammax_t1 1.0
 x87_v1_t1 teammin_t1 -1.0
 x87_v1_t1 slots_t1 -1.0
 x87_v1_t1 window_x87 1.0
 x87_v1_t1 bottleneck_x87 0.687149544227574
 x88_v1_t1 obj 0.16618683276216778
 x88_v1_t1 one_v1 1.0
 x88_v1_t1 teammax_t1 1.0
 x88_v1_t1 teammin_t1 -1.0
 x88_v1_t1 slots_t1 -1.0
 x88_v1_t1 window_x88 1.0
 x88_v1_t1 bottleneck_x88 0.7004033931382057
 x89_v1_t1 obj 0.34857790524285115
 x89_v1_t1 one_v1 1.0
 x89_v1_t1 teammax_t1 1.0
 x89_v1_t1 teammin_t1 -1.0
 x89_v1_t1 slots_t1 -1.0
 x89_v1_t1 window_x89 1.0
 x89_v1_t1 bottleneck_x89 0.6877049555579804
 x90_v1_t1 obj 0.3664710743321002
 x90_v1_t1 one_v1 1.0
 x90_v1_t1 teammax_t1 1.0
 x90_v1_t1 teammin_t1 -1.0
 x90_v1_t1 slots_t1 -1.0
 x90_v1_t1 window_x90 1.0
 x90_v1_t1 bottleneck_x90 0.6871709106071691
 x91_v2_t1 obj 0.28570813973621073
 x91_v2_t1 one_v2 1.0
 x91_v2_t1 teammax_t1 1.0
 x91_v2_t1 teammin_t1 -1.0
 x91_v2_t1 slots_t1 -1.0
 x91_v2_t1 window_x91 1.0
 x91_v2_t1 bottleneck_x91 0.7433157011763563
 x92_v2_t1 obj 0.4488684175233906
 x92_v2_t1 one_v2 1.0
 x92_v2_t1 teammax_t1 1.0
 x92_v2_t1 teammin_t1 -1.0
 x92_v2_t1 slots_t1 -1.0
 x92_v2_t1 window_x92 1.0
 x92_v2_t1 bottleneck_x92 0.6971572097528976
 x93_v2_t1 obj 0.3590187210957777
 x93_v2_t1 one_v2 1.0
 x93_v2_t1 teammax_t1 1.0
 x93_v2_t1 teammin_t1 -1.0
 x93_v2_t1 slots_t1 -1.0
 x93_v2_t1 window_x93 1.0
 x93_v2_t1 bottleneck_x93 0.7338733948261709
 x94_v2_t1 obj 0.9515601715879988
 x94_v2_t1 one_v2 1.0
 x94_v2_t1 teammax_t1 1.0
 x94_v2_t1 teammin_t1 -1.0
 x94_v2_t1 slots_t1 -1.0
 x94_v2_t1 window_x94 1.0
 x94_v2_t1 bottleneck_x94 0.732631209965167
 x95_v2_t1 obj 0.28534992407399645
 x95_v2_t1 one_v2 1.0
 x95_v2_t1 teammax_t1 1.0
 x95_v2_t1 teammin_t1 -1.0
 x95_v2_t1 slots_t1 -1.0
 x95_v2_t1 window_x95 1.0
 x95_v2_t1 bottleneck_x95 0.8085078407665126
 x96_v2_t1 obj 0.261940255733865
 x96_v2_t1 one_v2 1.0
 x96_v2_t1 teammax_t1 1.0
 x96_v2_t1 teammin_t1 -1.0
 x96_v2_t1 slots_t1 -1.0
 x96_v2_t1 window_x96 1.0
 x96_v2_t1 bottleneck_x96 0.7855550778082933
 x97_v2_t1 obj 0.27410941010599904
 x97_v2_t1 one_v2 1.0
 x97_v2_t1 teammax_t1 1.0
 x97_v2_t1 teammin_t1 -1.0
 x97_v2_t1 slots_t1 -1.0
 x97_v2_t1 window_x97 1.0
 x97_v2_t1 bottleneck_x97 0.755546151417197
 x98_v3_t1 obj 0.4271907672940782
 x98_v3_t1 one_v3 1.0
 x98_v3_t1 teammax_t1 1.0
 x98_v3_t1 teammin_t1 -1.0
 x98_v3_t1 slots_t1 -1.0
 x98_v3_t1 window_x98 1.0
 x98_v3_t1 bottleneck_x98 0.5702674042552132
 x99_v3_t1 obj 0.4271907672940782
 x99_v3_t1 one_v3 1.0
 x99_v3_t1 teammax_t1 1.0
 x99_v3_t1 teammin_t1 -1.0
 x99_v3_t1 slots_t1 -1.0
 x99_v3_t1 window_x99 1.0
 x99_v3_t1 bottleneck_x99 0.5702674042552132
 x100_v3_t1 obj 0.4271907672940782
 x100_v3_t1 one_v3 1.0
 x100_v3_t1 teammax_t1 1.0
 x100_v3_t1 teammin_t1 -1.0
 x100_v3_t1 slots_t1 -1.0
 x100_v3_t1 window_x100 1.0
 x100_v3_t1 bottleneck_x100 0.5702674042552132
 x101_v3_t1 obj 0.4271907672940782
 x101_v3_t1 one_v3 1.0
 x101_v3_t1 teammax_t1 1.0
 x101_v3_t1 teammin_t1 -1.0
 x101_v3_t1 slots_t1 -1.0
 x101_v3_t1 window_x101 1.0
 x101_v3_t1 bottleneck_x101 0.5702674042552132
 x102_v3_t1 obj 0.4271907672940782
 x102_v3_t1 one_v3 1.0
 x102_v3_t1 teammax_t1 1.0
 x102_v3_t1 teammin_t1 -1.0
 x102_v3_t1 slots_t1 -1.0
 x102_v3_t1 window_x102 1.0
 x102_v3_t1 bottleneck_x102 0.5702674042552132
 x103_v3_t1 obj 0.4271907672940782
 x103_v3_t1 one_v3 1.0
 x103_v3_t1 teammax_t1 1.0
 x103_v3_t1 teammin_t1 -1.0
 x103_v3_t1 slots_t1 -1.0
 x103_v3_t1 window_x103 1.0
 x103_v3_t1 bottleneck_x103 0.5702674042552132
 x104_v3_t1 obj 0.4271907672940782
 x104_v3_t1 one_v3 1.0
 x104_v3_t1 teammax_t1 1.0
 x104_v3_t1 teammin_t1 -1.0
 x104_v3_t1 slots_t1 -1.0
 x104_v3_t1 window_x104 1.0
 x104_v3_t1 bottleneck_x104 0.5702674042552132
 x105_v3_t1 obj 0.4271907672940782
 x105_v3_t1 one_v3 1.0
 x105_v3_t1 teammax_t1 1.0
 x105_v3_t1 teammin_t1 -1.0
 x105_v3_t1 slots_t1 -1.0
 x105_v3_t1 window_x105 1.0
 x105_v3_t1 bottleneck_x105 0.5702674042552132
 x106_v3_t1 obj 0.19034261610745695
 x106_v3_t1 one_v3 1.0
 x106_v3_t1 teammax_t1 1.0
 x106_v3_t1 teammin_t1 -1.0
 x106_v3_t1 slots_t1 -1.0
 x106_v3_t1 window_x106 1.0
 x106_v3_t1 bottleneck_x106 0.8216060004143767
 x107_v3_t1 obj 0.4271907672940782
 x107_v3_t1 one_v3 1.0
 x107_v3_t1 teammax_t1 1.0
 x107_v3_t1 teammin_t1 -1.0
 x107_v3_t1 slots_t1 -1.0
 x107_v3_t1 window_x107 1.0
 x107_v3_t1 bottleneck_x107 0.5702674042552132
 x108_v3_t1 obj 0.4271907672940782
 x108_v3_t1 one_v3 1.0
 x108_v3_t1 teammax_t1 1.0
 x108_v3_t1 teammin_t1 -1.0
 x108_v3_t1 slots_t1 -1.0
 x108_v3_t1 window_x108 1.0
 x108_v3_t1 bottleneck_x108 0.5702674042552132
 x109_v4_t1 obj 0.08931258072922937
 x109_v4_t1 one_v4 1.0
 x109_v4_t1 teammax_t1 1.0
 x109_v4_t1 teammin_t1 -1.0
 x109_v4_t1 slots_t1 -1.0
 x109_v4_t1 window_x109 1.0
 x109_v4_t1 bottleneck_x109 0.5571298080980268
 x110_v4_t1 obj 0.11394641909913819
 x110_v4_t1 one_v4 1.0
 x110_v4_t1 teammax_t1 1.0
 x110_v4_t1 teammin_t1 -1.0
 x110_v4_t1 slots_t1 -1.0
 x110_v4_t1 window_x110 1.0
 x110_v4_t1 bottleneck_x110 0.5241936151421556
 x111_v4_t1 obj 0.09112615713426647
 x111_v4_t1 one_v4 1.0
 x111_v4_t1 teammax_t1 1.0
 x111_v4_t1 teammin_t1 -1.0
 x111_v4_t1 slots_t1 -1.0
 x111_v4_t1 window_x111 1.0
 x111_v4_t1 bottleneck_x111 0.5844185004312008
 x112_v4_t1 obj 0.09766716258136955
 x112_v4_t1 one_v4 1.0
 x112_v4_t1 teammax_t1 1.0
 x112_v4_t1 teammin_t1 -1.0
 x112_v4_t1 slots_t1 -1.0
 x112_v4_t1 window_x112 1.0
 x112_v4_t1 bottleneck_x112 0.5869436178233883
 x113_v4_t1 obj 0.09452124693798167
 x113_v4_t1 one_v4 1.0
 x113_v4_t1 teammax_t1 1.0
 x113_v4_t1 teammin_t1 -1.0
 x113_v4_t1 slots_t1 -1.0
 x113_v4_t1 window_x113 1.0
 x113_v4_t1 bottleneck_x113 0.5623514278519575
 x114_v4_t1 obj 0.09581426817092653
 x114_v4_t1 one_v4 1.0
 x114_v4_t1 teammax_t1 1.0
 x114_v4_t1 teammin_t1 -1.0
 x114_v4_t1 slots_t1 -1.0
 x114_v4_t1 window_x114 1.0
 x114_v4_t1 bottleneck_x114 0.551438617903282
 x115_v4_t1 obj 0.08784619157538431
 x115_v4_t1 one_v4 1.0
 x115_v4_t1 teammax_t1 1.0
 x115_v4_t1 teammin_t1 -1.0
 x115_v4_t1 slots_t1 -1.0
 x115_v4_t1 window_x115 1.0
 x115_v4_t1 bottleneck_x115 0.5655449239215626
 x116_v4_t1 obj 0.08885906303104361
 x116_v4_t1 one_v4 1.0
 x116_v4_t1 teammax_t1 1.0
 x116_v4_t1 teammin_t1 -1.0
 x116_v4_t1 slots_t1 -1.0
 x116_v4_t1 window_x116 1.0
 x116_v4_t1 bottleneck_x116 0.581288407026044
 x117_v4_t1 obj 0.09224579367730504
 x117_v4_t1 one_v4 1.0
 x117_v4_t1 teammax_t1 1.0
 x117_v4_t1 teammin_t1 -1.0
 x117_v4_t1 slots_t1 -1.0
 x117_v4_t1 window_x117 1.0
 x117_v4_t1 bottleneck_x117 0.6081217494266921
 x118_v4_t1 obj 0.10899457929946206
 x118_v4_t1 one_v4 1.0
 x118_v4_t1 teammax_t1 1.0
 x118_v4_t1 teammin_t1 -1.0
 x118_v4_t1 slots_t1 -1.0
 x118_v4_t1 window_x118 1.0
 x118_v4_t1 bottleneck_x118 0.6605707394818061
 x119_v4_t1 obj 0.09406730987759292
 x119_v4_t1 one_v4 1.0
 x119_v4_t1 teammax_t1 1.0
 x119_v4_t1 teammin_t1 -1.0
 x119_v4_t1 slots_t1 -1.0
 x119_v4_t1 window_x119 1.0
 x119_v4_t1 bottleneck_x119 0.6025306990934274
 x120_v5_t1 obj 0.15429090294210548
 x120_v5_t1 one_v5 1.0
 x120_v5_t1 teammax_t1 1.0
 x120_v5_t1 teammin_t1 -1.0
 x120_v5_t1 slots_t1 -1.0
 x120_v5_t1 window_x120 1.0
 x120_v5_t1 bottleneck_x120 0.6412344635654452
 x121_v5_t1 obj 0.20338719173082528
 x121_v5_t1 one_v5 1.0
 x121_v5_t1 teammax_t1 1.0
 x121_v5_t1 teammin_t1 -1.0
 x121_v5_t1 slots_t1 -1.0
 x121_v5_t1 window_x121 1.0
 x121_v5_t1 bottleneck_x121 0.6278083036532665
 x122_v5_t1 obj 0.14215946396272927
 x122_v5_t1 one_v5 1.0
 x122_v5_t1 teammax_t1 1.0
 x122_v5_t1 teammin_t1 -1.0
 x122_v5_t1 slots_t1 -1.0
 x122_v5_t1 window_x122 1.0
 x122_v5_t1 bottleneck_x122 0.6801257132603333
 x123_v5_t1 obj 0.14416869608842137
 x123_v5_t1 one_v5 1.0
 x123_v5_t1 teammax_t1 1.0
 x123_v5_t1 teammin_t1 -1.0
 x123_v5_t1 slots_t1 -1.0
 x123_v5_t1 window_x123 1.0
 x123_v5_t1 bottleneck_x123 0.6543435038853059
 x124_v5_t1 obj 0.1463497697476553
 x124_v5_t1 one_v5 1.0
 x124_v5_t1 teammax_t1 1.0
 x124_v5_t1 teammin_t1 -1.0
 x124_v5_t1 slots_t1 -1.0
 x124_v5_t1 window_x124 1.0
 x124_v5_t1 bottleneck_x124 0.6427675450233293
 x125_v5_t1 obj 0.14989465751014314
 x125_v5_t1 one_v5 1.0
 x125_v5_t1 teammax_t1 1.0
 x125_v5_t1 teammin_t1 -1.0
 x125_v5_t1 slots_t1 -1.0
 x125_v5_t1 window_x125 1.0
 x125_v5_t1 bottleneck_x125 0.6388057096322022
 x126_v5_t1 obj 0.1609538907277082
 x126_v5_t1 one_v5 1.0
 x126_v5_t1 teammax_t1 1.0
 x126_v5_t1 teammin_t1 -1.0
 x126_v5_t1 slots_t1 -1.0
 x126_v5_t1 window_x126 1.0
 x126_v5_t1 bottleneck_x126 0.6481168425819709
 x127_v5_t1 obj 0.17901975598957223
 x127_v5_t1 one_v5 1.0
 x127_v5_t1 teammax_t1 1.0
 x127_v5_t1 teammin_t1 -1.0
 x127_v5_t1 slots_t1 -1.0
 x127_v5_t1 window_x127 1.0
 x127_v5_t1 bottleneck_x127 0.6735918926376544
 x128_v5_t1 obj 0.22060006523846107
 x128_v5_t1 one_v5 1.0
 x128_v5_t1 teammax_t1 1.0
 x128_v5_t1 teammin_t1 -1.0
 x128_v5_t1 slots_t1 -1.0
 x128_v5_t1 window_x128 1.0
 x128_v5_t1 bottleneck_x128 0.8053746512785741
 x129_v5_t1 obj 0.21396588475774114
 x129_v5_t1 one_v5 1.0
 x129_v5_t1 teammax_t1 1.0
 x129_v5_t1 teammin_t1 -1.0
 x129_v5_t1 slots_t1 -1.0
 x129_v5_t1 window_x129 1.0
 x129_v5_t1 bottleneck_x129 0.8000449058549579
 x130_v6_t1 obj 0.10698892801160136
 x130_v6_t1 one_v6 1.0
 x130_v6_t1 teammax_t1 1.0
 x130_v6_t1 teammin_t1 -1.0
 x130_v6_t1 slots_t1 -1.0
 x130_v6_t1 window_x130 1.0
 x130_v6_t1 bottleneck_x130 0.5753106411645024
 x131_v6_t1 obj 0.11273377807918622
 x131_v6_t1 one_v6 1.0
 x131_v6_t1 teammax_t1 1.0
 x131_v6_t1 teammin_t1 -1.0
 x131_v6_t1 slots_t1 -1.0
 x131_v6_t1 window_x131 1.0
 x131_v6_t1 bottleneck_x131 0.5676182374365799
 x132_v6_t1 obj 0.0983669768812462
 x132_v6_t1 one_v6 1.0
 x132_v6_t1 teammax_t1 1.0
 x132_v6_t1 teammin_t1 -1.0
 x132_v6_t1 slots_t1 -1.0
 x132_v6_t1 window_x132 1.0
 x132_v6_t1 bottleneck_x132 0.6003125751133721
 x133_v6_t1 obj 0.09975492177510221
 x133_v6_t1 one_v6 1.0
 x133_v6_t1 teammax_t1 1.0
 x133_v6_t1 teammin_t1 -1.0
 x133_v6_t1 slots_t1 -1.0
 x133_v6_t1 window_x133 1.0
 x133_v6_t1 bottleneck_x133 0.5812583937652526
 x134_v6_t1 obj 0.10210506316528926
 x134_v6_t1 one_v6 1.0
 x134_v6_t1 teammax_t1 1.0
 x134_v6_t1 teammin_t1 -1.0
 x134_v6_t1 slots_t1 -1.0
 x134_v6_t1 window_x134 1.0
 x134_v6_t1 bottleneck_x134 0.5741222282327615
 x135_v6_t1 obj 0.12083967734789794
 x135_v6_t1 one_v6 1.0
 x135_v6_t1 teammax_t1 1.0
 x135_v6_t1 teammin_t1 -1.0
 x135_v6_t1 slots_t1 -1.0
 x135_v6_t1 window_x135 1.0
 x135_v6_t1 bottleneck_x135 0.6021261831272976
 x136_v6_t1 obj 0.14166917092116244
 x136_v6_t1 one_v6 1.0
 x136_v6_t1 teammax_t1 1.0
 x136_v6_t1 teammin_t1 -1.0
 x136_v6_t1 slots_t1 -1.0
 x136_v6_t1 window_x136 1.0
 x136_v6_t1 bottleneck_x136 0.6468519568009662
 x137_v6_t1 obj 0.15735623505657886
 x137_v6_t1 one_v6 1.0
 x137_v6_t1 teammax_t1 1.0
 x137_v6_t1 teammin_t1 -1.0
 x137_v6_t1 slots_t1 -1.0
 x137_v6_t1 window_x137 1.0
 x137_v6_t1 bottleneck_x137 0.8624471409536961
 x138_v7_t1 obj 0.1444487720892683
 x138_v7_t1 one_v7 1.0
 x138_v7_t1 teammax_t1 1.0
 x138_v7_t1 teammin_t1 -1.0
 x138_v7_t1 slots_t1 -1.0
 x138_v7_t1 window_x138 1.0
 x138_v7_t1 bottleneck_x138 0.6962941827737154
 x139_v7_t1 obj 0.1771908047557387
 x139_v7_t1 one_v7 1.0
 x139_v7_t1 teammax_t1 1.0
 x139_v7_t1 teammin_t1 -1.0
 x139_v7_t1 slots_t1 -1.0
 x139_v7_t1 window_x139 1.0
 x139_v7_t1 bottleneck_x139 0.6354730648163082
 x140_v7_t1 obj 0.16873840488286745
 x140_v7_t1 one_v7 1.0
 x140_v7_t1 teammax_t1 1.0
 x140_v7_t1 teammin_t1 -1.0
 x140_v7_t1 slots_t1 -1.0
 x140_v7_t1 window_x140 1.0
 x140_v7_t1 bottleneck_x140 0.7150230687461709
 x141_v7_t1 obj 0.1486196962714544
 x141_v7_t1 one_v7 1.0
 x141_v7_t1 teammax_t1 1.0
 x141_v7_t1 teammin_t1 -1.0
 x141_v7_t1 slots_t1 -1.0
 x141_v7_t1 window_x141 1.0
 x141_v7_t1 bottleneck_x141 0.6834361450563499
 x142_v7_t1 obj 0.14916659555160994
 x142_v7_t1 one_v7 1.0
 x142_v7_t1 teammax_t1 1.0
 x142_v7_t1 teammin_t1 -1.0
 x142_v7_t1 slots_t1 -1.0
 x142_v7_t1 window_x142 1.0
 x142_v7_t1 bottleneck_x142 0.7031758858355566
 x143_v7_t1 obj 0.14098436682980092
 x143_v7_t1 one_v7 1.0
 x143_v7_t1 teammax_t1 1.0
 x143_v7_t1 teammin_t1 -1.0
 x143_v7_t1 slots_t1 -1.0
 x143_v7_t1 window_x143 1.0
 x143_v7_t1 bottleneck_x143 0.7023546992339039
 x144_v7_t1 obj 0.14050453698563106
 x144_v7_t1 one_v7 1.0
 x144_v7_t1 teammax_t1 1.0
 x144_v7_t1 teammin_t1 -1.0
 x144_v7_t1 slots_t1 -1.0
 x144_v7_t1 window_x144 1.0
 x144_v7_t1 bottleneck_x144 0.7209420198063368
 x145_v7_t1 obj 0.14220454927249543
 x145_v7_t1 one_v7 1.0
 x145_v7_t1 teammax_t1 1.0
 x145_v7_t1 teammin_t1 -1.0
 x145_v7_t1 slots_t1 -1.0
 x145_v7_t1 window_x145 1.0
 x145_v7_t1 bottleneck_x145 0.7546447062996694
 x146_v0_t0 obj 0.08539178746122057
 x146_v0_t0 one_v0 1.0
 x146_v0_t0 teammax_t0 1.0
 x146_v0_t0 teammin_t0 -1.0
 x146_v0_t0 slots_t0 -1.0
 x146_v0_t0 window_x146 1.0
 x146_v0_t0 bottleneck_x146 0.6300849654392241
 x147_v0_t0 obj 0.08530505435894171
 x147_v0_t0 one_v0 1.0
 x147_v0_t0 teammax_t0 1.0
 x147_v0_t0 teammin_t0 -1.0
 x147_v0_t0 slots_t0 -1.0
 x147_v0_t0 window_x147 1.0
 x147_v0_t0 bottleneck_x147 0.6358279022883359
 x148_v0_t0 obj 0.08682803431025791
 x148_v0_t0 one_v0 1.0
 x148_v0_t0 teammax_t0 1.0
 x148_v0_t0 teammin_t0 -1.0
 x148_v0_t0 slots_t0 -1.0
 x148_v0_t0 window_x148 1.0
 x148_v0_t0 bottleneck_x148 0.6438927464617181
 x149_v0_t0 obj 0.08674130120797907
 x149_v0_t0 one_v0 1.0
 x149_v0_t0 teammax_t0 1.0
 x149_v0_t0 teammin_t0 -1.0
 x149_v0_t0 slots_t0 -1.0
 x149_v0_t0 window_x149 1.0
 x149_v0_t0 bottleneck_x149 0.6496356833108298
 x150_v0_t0 obj 0.08946819197892039
 x150_v0_t0 one_v0 1.0
 x150_v0_t0 teammax_t0 1.0
 x150_v0_t0 teammin_t0 -1.0
 x150_v0_t0 slots_t0 -1.0
 x150_v0_t0 window_x150 1.0
 x150_v0_t0 bottleneck_x150 0.6652423567443154
 x151_v1_t0 obj 0.1119595126127439
 x151_v1_t0 one_v1 1.0
 x151_v1_t0 teammax_t0 1.0
 x151_v1_t0 teammin_t0 -1.0
 x151_v1_t0 slots_t0 -1.0
 x151_v1_t0 window_x151 1.0
 x151_v1_t0 bottleneck_x151 0.6227242453405515
 x152_v1_t0 obj 0.1119595126127439
 x152_v1_t0 one_v1 1.0
 x152_v1_t0 teammax_t0 1.0
 x152_v1_t0 teammin_t0 -1.0
 x152_v1_t0 slots_t0 -1.0
 x152_v1_t0 window_x152 1.0
 x152_v1_t0 bottleneck_x152 0.6227242453405515
 x153_v1_t0 obj 0.11383393646657233
 x153_v1_t0 one_v1 1.0
 x153_v1_t0 teammax_t0 1.0
 x153_v1_t0 teammin_t0 -1.0
 x153_v1_t0 slots_t0 -1.0
 x153_v1_t0 window_x153 1.0
 x153_v1_t0 bottleneck_x153 0.6365320263630455
 x154_v1_t0 obj 0.11383393646657233
 x154_v1_t0 one_v1 1.0
 x154_v1_t0 teammax_t0 1.0
 x154_v1_t0 teammin_t0 -1.0
 x154_v1_t0 slots_t0 -1.0
 x154_v1_t0 window_x154 1.0
 x154_v1_t0 bottleneck_x154 0.6365320263630455
 x155_v1_t0 obj 0.21408489482625676
 x155_v1_t0 one_v1 1.0
 x155_v1_t0 teammax_t0 1.0
 x155_v1_t0 teammin_t0 -1.0
 x155_v1_t0 slots_t0 -1.0
 x155_v1_t0 window_x155 1.0
 x155_v1_t0 bottleneck_x155 0.5883164002300918
 x156_v2_t0 obj 0.3683151410057037
 x156_v2_t0 one_v2 1.0
 x156_v2_t0 teammax_t0 1.0
 x156_v2_t0 teammin_t0 -1.0
 x156_v2_t0 slots_t0 -1.0
 x156_v2_t0 window_x156 1.0
 x156_v2_t0 bottleneck_x156 0.664019526082745
 x157_v2_t0 obj 0.2629098897265578
 x157_v2_t0 one_v2 1.0
 x157_v2_t0 teammax_t0 1.0
 x157_v2_t0 teammin_t0 -1.0
 x157_v2_t0 slots_t0 -1.0
 x157_v2_t0 window_x157 1.0
 x157_v2_t0 bottleneck_x157 0.7465952376406138
 x158_v2_t0 obj 0.37005673167304026
 x158_v2_t0 one_v2 1.0
 x158_v2_t0 teammax_t0 1.0
 x158_v2_t0 teammin_t0 -1.0
 x158_v2_t0 slots_t0 -1.0
 x158_v2_t0 window_x158 1.0
 x158_v2_t0 bottleneck_x158 0.677827307105239
 x159_v2_t0 obj 0.26465148039389447
 x159_v2_t0 one_v2 1.0
 x159_v2_t0 teammax_t0 1.0
 x159_v2_t0 teammin_t0 -1.0
 x159_v2_t0 slots_t0 -1.0
 x159_v2_t0 window_x159 1.0
 x159_v2_t0 bottleneck_x159 0.7604030186631078
 x160_v2_t0 obj 0.37325818270433175
 x160_v2_t0 one_v2 1.0
 x160_v2_t0 teammax_t0 1.0
 x160_v2_t0 teammin_t0 -1.0
 x160_v2_t0 slots_t0 -1.0
 x160_v2_t0 window_x160 1.0
 x160_v2_t0 bottleneck_x160 0.6991769173878363
 x161_v3_t0 obj 0.2782673622642975
 x161_v3_t0 one_v3 1.0
 x161_v3_t0 teammax_t0 1.0
 x161_v3_t0 teammin_t0 -1.0
 x161_v3_t0 slots_t0 -1.0
 x161_v3_t0 window_x161 1.0
 x161_v3_t0 bottleneck_x161 0.6083672917159383
 x162_v3_t0 obj 0.2782673622642975
 x162_v3_t0 one_v3 1.0
 x162_v3_t0 teammax_t0 1.0
 x162_v3_t0 teammin_t0 -1.0
 x162_v3_t0 slots_t0 -1.0
 x162_v3_t0 window_x162 1.0
 x162_v3_t0 bottleneck_x162 0.6083672917159383
 x163_v3_t0 obj 0.2782673622642975
 x163_v3_t0 one_v3 1.0
 x163_v3_t0 teammax_t0 1.0
 x163_v3_t0 teammin_t0 -1.0
 x163_v3_t0 slots_t0 -1.0
 x163_v3_t0 window_x163 1.0
 x163_v3_t0 bottleneck_x163 0.6083672917159383
 x164_v3_t0 obj 0.2782673622642975
 x164_v3_t0 one_v3 1.0
 x164_v3_t0 teammax_t0 1.0
 x164_v3_t0 teammin_t0 -1.0
 x164_v3_t0 slots_t0 -1.0
 x164_v3_t0 window_x164 1.0
 x164_v3_t0 bottleneck_x164 0.6083672917159383
 x165_v3_t0 obj 0.2782673622642975
 x165_v3_t0 one_v3 1.0
 x165_v3_t0 teammax_t0 1.0
 x165_v3_t0 teammin_t0 -1.0
 x165_v3_t0 slots_t0 -1.0
 x165_v3_t0 window_x165 1.0
 x165_v3_t0 bottleneck_x165 0.6083672917159383
 x166_v4_t0 obj 0.08481266446059288
 x166_v4_t0 one_v4 1.0
 x166_v4_t0 teammax_t0 1.0
 x166_v4_t0 teammin_t0 -1.0
 x166_v4_t0 slots_t0 -1.0
 x166_v4_t0 window_x166 1.0
 x166_v4_t0 bottleneck_x166 0.43295799589295986
 x167_v4_t0 obj 0.07194733685538164
 x167_v4_t0 one_v4 1.0
 x167_v4_t0 teammax_t0 1.0
 x167_v4_t0 teammin_t0 -1.0
 x167_v4_t0 slots_t0 -1.0
 x167_v4_t0 window_x167 1.0
 x167_v4_t0 bottleneck_x167 0.47128020025168704
 x168_v4_t0 obj 0.07321123408253452
 x168_v4_t0 one_v4 1.0
 x168_v4_t0 teammax_t0 1.0
 x168_v4_t0 teammin_t0 -1.0
 x168_v4_t0 slots_t0 -1.0
 x168_v4_t0 window_x168 1.0
 x168_v4_t0 bottleneck_x168 0.48508798127418085
 x169_v4_t0 obj 0.07192540151698751
 x169_v4_t0 one_v4 1.0
 x169_v4_t0 teammax_t0 1.0
 x169_v4_t0 teammin_t0 -1.0
 x169_v4_t0 slots_t0 -1.0
 x169_v4_t0 window_x169 1.0
 x169_v4_t0 bottleneck_x169 0.46932209625960286
 x170_v4_t0 obj 0.07318929874414039
 x170_v4_t0 one_v4 1.0
 x170_v4_t0 teammax_t0 1.0
 x170_v4_t0 teammin_t0 -1.0
 x170_v4_t0 slots_t0 -1.0
 x170_v4_t0 window_x170 1.0
 x170_v4_t0 bottleneck_x170 0.4831298772820969
 x171_v5_t0 obj 0.1689230430376808
 x171_v5_t0 one_v5 1.0
 x171_v5_t0 teammax_t0 1.0
 x171_v5_t0 teammin_t0 -1.0
 x171_v5_t0 slots_t0 -1.0
 x171_v5_t0 window_x171 1.0
 x171_v5_t0 bottleneck_x171 0.9128366661103339
 x172_v5_t0 obj 0.17079746689150924
 x172_v5_t0 one_v5 1.0
 x172_v5_t0 teammax_t0 1.0
 x172_v5_t0 teammin_t0 -1.0
 x172_v5_t0 slots_t0 -1.0
 x172_v5_t0 window_x172 1.0
 x172_v5_t0 bottleneck_x172 0.9266444471328279
 x173_v5_t0 obj 0.31003251709232654
 x173_v5_t0 one_v5 1.0
 x173_v5_t0 teammax_t0 1.0
 x173_v5_t0 teammin_t0 -1.0
 x173_v5_t0 slots_t0 -1.0
 x173_v5_t0 window_x173 1.0
 x173_v5_t0 bottleneck_x173 0.85313342981736
 x174_v5_t0 obj 0.17424309639128907
 x174_v5_t0 one_v5 1.0
 x174_v5_t0 teammax_t0 1.0
 x174_v5_t0 teammin_t0 -1.0
 x174_v5_t0 slots_t0 -1.0
 x174_v5_t0 window_x174 1.0
 x174_v5_t0 bottleneck_x174 0.9479940574154252
 x175_v5_t0 obj 0.30977081167144543
 x175_v5_t0 one_v5 1.0
 x175_v5_t0 teammax_t0 1.0
 x175_v5_t0 teammin_t0 -1.0
 x175_v5_t0 slots_t0 -1.0
 x175_v5_t0 window_x175 1.0
 x175_v5_t0 bottleneck_x175 0.858618591996744
 x176_v6_t0 obj 0.1288310160457773
 x176_v6_t0 one_v6 1.0
 x176_v6_t0 teammax_t0 1.0
 x176_v6_t0 teammin_t0 -1.0
 x176_v6_t0 slots_t0 -1.0
 x176_v6_t0 window_x176 1.0
 x176_v6_t0 bottleneck_x176 0.9300138569526222
 x177_v6_t0 obj 0.1302579967861112
 x177_v6_t0 one_v6 1.0
 x177_v6_t0 teammax_t0 1.0
 x177_v6_t0 teammin_t0 -1.0
 x177_v6_t0 slots_t0 -1.0
 x177_v6_t0 window_x177 1.0
 x177_v6_t0 bottleneck_x177 0.9438216379751162
 x178_v6_t0 obj 0.2359942447811263
 x178_v6_t0 one_v6 1.0
 x178_v6_t0 teammax_t0 1.0
 x178_v6_t0 teammin_t0 -1.0
 x178_v6_t0 slots_t0 -1.0
 x178_v6_t0 window_x178 1.0
 x178_v6_t0 bottleneck_x178 0.8573086528556185
 x179_v6_t0 obj 0.13288112117949197
 x179_v6_t0 one_v6 1.0
 x179_v6_t0 teammax_t0 1.0
 x179_v6_t0 teammin_t0 -1.0
 x179_v6_t0 slots_t0 -1.0
 x179_v6_t0 window_x179 1.0
 x179_v6_t0 bottleneck_x179 0.9651712482577135
 x180_v6_t0 obj 0.2374212255214602
 x180_v6_t0 one_v6 1.0
 x180_v6_t0 teammax_t0 1.0
 x180_v6_t0 teammin_t0 -1.0
 x180_v6_t0 slots_t0 -1.0
 x180_v6_t0 window_x180 1.0
 x180_v6_t0 bottleneck_x180 0.8711164338781126
 x181_v7_t0 obj 0.1617436201567578
 x181_v7_t0 one_v7 1.0
 x181_v7_t0 teammax_t0 1.0
 x181_v7_t0 teammin_t0 -1.0
 x181_v7_t0 slots_t0 -1.0
 x181_v7_t0 window_x181 1.0
 x181_v7_t0 bottleneck_x181 0.5742576551482624
 x182_v7_t0 obj 0.11384242555817123
 x182_v7_t0 one_v7 1.0
 x182_v7_t0 teammax_t0 1.0
 x182_v7_t0 teammin_t0 -1.0
 x182_v7_t0 slots_t0 -1.0
 x182_v7_t0 window_x182 1.0
 x182_v7_t0 bottleneck_x182 0.6128974409652306
 x183_v7_t0 obj 0.11403130950157529
 x183_v7_t0 one_v7 1.0
 x183_v7_t0 teammax_t0 1.0
 x183_v7_t0 teammin_t0 -1.0
 x183_v7_t0 slots_t0 -1.0
 x183_v7_t0 window_x183 1.0
 x183_v7_t0 bottleneck_x183 0.6200770717576821
 x184_v7_t0 obj 0.11414183662594793
 x184_v7_t0 one_v7 1.0
 x184_v7_t0 teammax_t0 1.0
 x184_v7_t0 teammin_t0 -1.0
 x184_v7_t0 slots_t0 -1.0
 x184_v7_t0 window_x184 1.0
 x184_v7_t0 bottleneck_x184 0.6273657414143006
 x185_v7_t0 obj 0.11576574742557777
 x185_v7_t0 one_v7 1.0
 x185_v7_t0 teammax_t0 1.0
 x185_v7_t0 teammin_t0 -1.0
 x185_v7_t0 slots_t0 -1.0
 x185_v7_t0 window_x185 1.0
 x185_v7_t0 bottleneck_x185 0.6267052219877246
 x186_v0_t1 obj 0.1032316057150393
 x186_v0_t1 one_v0 1.0
 x186_v0_t1 teammax_t1 1.0
 x186_v0_t1 teammin_t1 -1.0
 x186_v0_t1 slots_t1 -1.0
 x186_v0_t1 window_x186 1.0
 x186_v0_t1 bottleneck_x186 0.8834897277986103
 x187_v0_t1 obj 0.10895067155576489
 x187_v0_t1 one_v0 1.0
 x187_v0_t1 teammax_t1 1.0
 x187_v0_t1 teammin_t1 -1.0
 x187_v0_t1 slots_t1 -1.0
 x187_v0_t1 window_x187 1.0
 x187_v0_t1 bottleneck_x187 0.8787053134710326
 x188_v0_t1 obj 0.10314487261276045
 x188_v0_t1 one_v0 1.0
 x188_v0_t1 teammax_t1 1.0
 x188_v0_t1 teammin_t1 -1.0
 x188_v0_t1 slots_t1 -1.0
 x188_v0_t1 window_x188 1.0
 x188_v0_t1 bottleneck_x188 0.889232664647722
 x189_v0_t1 obj 0.10886393845348603
 x189_v0_t1 one_v0 1.0
 x189_v0_t1 teammax_t1 1.0
 x189_v0_t1 teammin_t1 -1.0
 x189_v0_t1 slots_t1 -1.0
 x189_v0_t1 window_x189 1.0
 x189_v0_t1 bottleneck_x189 0.8844482503201443
 x190_v0_t1 obj 0.11056454654991728
 x190_v0_t1 one_v0 1.0
 x190_v0_t1 teammax_t1 1.0
 x190_v0_t1 teammin_t1 -1.0
 x190_v0_t1 slots_t1 -1.0
 x190_v0_t1 window_x190 1.0
 x190_v0_t1 bottleneck_x190 0.9085361834064504
 x191_v1_t1 obj 0.1550840719580948
 x191_v1_t1 one_v1 1.0
 x191_v1_t1 teammax_t1 1.0
 x191_v1_t1 teammin_t1 -1.0
 x191_v1_t1 slots_t1 -1.0
 x191_v1_t1 window_x191 1.0
 x191_v1_t1 bottleneck_x191 0.8604723545597401
 x192_v1_t1 obj 0.15341685707483976
 x192_v1_t1 one_v1 1.0
 x192_v1_t1 teammax_t1 1.0
 x192_v1_t1 teammin_t1 -1.0
 x192_v1_t1 slots_t1 -1.0
 x192_v1_t1 window_x192 1.0
 x192_v1_t1 bottleneck_x192 0.8222343152430946
 x193_v1_t1 obj 0.1550840719580948
 x193_v1_t1 one_v1 1.0
 x193_v1_t1 teammax_t1 1.0
 x193_v1_t1 teammin_t1 -1.0
 x193_v1_t1 slots_t1 -1.0
 x193_v1_t1 window_x193 1.0
 x193_v1_t1 bottleneck_x193 0.8604723545597401
 x194_v1_t1 obj 0.15341685707483976
 x194_v1_t1 one_v1 1.0
 x194_v1_t1 teammax_t1 1.0
 x194_v1_t1 teammin_t1 -1.0
 x194_v1_t1 slots_t1 -1.0
 x194_v1_t1 window_x194 1.0
 x194_v1_t1 bottleneck_x194 0.8222343152430946
 x195_v1_t1 obj 0.16485589612613644
 x195_v1_t1 one_v1 1.0
 x195_v1_t1 teammax_t1 1.0
 x195_v1_t1 teammin_t1 -1.0
 x195_v1_t1 slots_t1 -1.0
 x195_v1_t1 window_x195 1.0
 x195_v1_t1 bottleneck_x195 0.8881020466453196
 x196_v2_t1 obj 0.38994767652608225
 x196_v2_t1 one_v2 1.0
 x196_v2_t1 teammax_t1 1.0
 x196_v2_t1 teammin_t1 -1.0
 x196_v2_t1 slots_t1 -1.0
 x196_v2_t1 window_x196 1.0
 x196_v2_t1 bottleneck_x196 0.917424288442131
 x197_v2_t1 obj 0.3968826067581432
 x197_v2_t1 one_v2 1.0
 x197_v2_t1 teammax_t1 1.0
 x197_v2_t1 teammin_t1 -1.0
 x197_v2_t1 slots_t1 -1.0
 x197_v2_t1 window_x197 1.0
 x197_v2_t1 bottleneck_x197 0.9126398741145533
 x198_v2_t1 obj 0.2845424252469364
 x198_v2_t1 one_v2 1.0
 x198_v2_t1 teammax_t1 1.0
 x198_v2_t1 teammin_t1 -1.0
 x198_v2_t1 slots_t1 -1.0
 x198_v2_t1 window_x198 1.0
 x198_v2_t1 bottleneck_x198 1.0
 x199_v2_t1 obj 0.2914773554789974
 x199_v2_t1 one_v2 1.0
 x199_v2_t1 teammax_t1 1.0
 x199_v2_t1 teammin_t1 -1.0
 x199_v2_t1 slots_t1 -1.0
 x199_v2_t1 window_x199 1.0
 x199_v2_t1 bottleneck_x199 0.9952155856724223
 x200_v2_t1 obj 0.39895195272084133
 x200_v2_t1 one_v2 1.0
 x200_v2_t1 teammax_t1 1.0
 x200_v2_t1 teammin_t1 -1.0
 x200_v2_t1 slots_t1 -1.0
 x200_v2_t1 window_x200 1.0
 x200_v2_t1 bottleneck_x200 0.9466364129253737
 x201_v3_t1 obj 0.4271907672940782
 x201_v3_t1 one_v3 1.0
 x201_v3_t1 teammax_t1 1.0
 x201_v3_t1 teammin_t1 -1.0
 x201_v3_t1 slots_t1 -1.0
 x201_v3_t1 window_x201 1.0
 x201_v3_t1 bottleneck_x201 0.5702674042552132
 x202_v3_t1 obj 0.4271907672940782
 x202_v3_t1 one_v3 1.0
 x202_v3_t1 teammax_t1 1.0
 x202_v3_t1 teammin_t1 -1.0
 x202_v3_t1 slots_t1 -1.0
 x202_v3_t1 window_x202 1.0
 x202_v3_t1 bottleneck_x202 0.5702674042552132
 x203_v3_t1 obj 0.4271907672940782
 x203_v3_t1 one_v3 1.0
 x203_v3_t1 teammax_t1 1.0
 x203_v3_t1 teammin_t1 -1.0
 x203_v3_t1 slots_t1 -1.0
 x203_v3_t1 window_x203 1.0
 x203_v3_t1 bottleneck_x203 0.5702674042552132
 x204_v3_t1 obj 0.4271907672940782
 x204_v3_t1 one_v3 1.0
 x204_v3_t1 teammax_t1 1.0
 x204_v3_t1 teammin_t1 -1.0
 x204_v3_t1 slots_t1 -1.0
 x204_v3_t1 window_x204 1.0
 x204_v3_t1 bottleneck_x204 0.5702674042552132
 x205_v3_t1 obj 0.4271907672940782
 x205_v3_t1 one_v3 1.0
 x205_v3_t1 teammax_t1 1.0
 x205_v3_t1 teammin_t1 -1.0
 x205_v3_t1 slots_t1 -1.0
 x205_v3_t1 window_x205 1.0
 x205_v3_t1 bottleneck_x205 0.5702674042552132
 x206_v4_t1 obj 0.08764637691874212
 x206_v4_t1 one_v4 1.0
 x206_v4_t1 teammax_t1 1.0
 x206_v4_t1 teammin_t1 -1.0
 x206_v4_t1 slots_t1 -1.0
 x206_v4_t1 window_x206 1.0
 x206_v4_t1 bottleneck_x206 0.7246849626110732
 x207_v4_t1 obj 0.09267915485858064
 x207_v4_t1 one_v4 1.0
 x207_v4_t1 teammax_t1 1.0
 x207_v4_t1 teammin_t1 -1.0
 x207_v4_t1 slots_t1 -1.0
 x207_v4_t1 window_x207 1.0
 x207_v4_t1 bottleneck_x207 0.7199005482834955
 x208_v4_t1 obj 0.08766792569976738
 x208_v4_t1 one_v4 1.0
 x208_v4_t1 teammax_t1 1.0
 x208_v4_t1 teammin_t1 -1.0
 x208_v4_t1 slots_t1 -1.0
 x208_v4_t1 window_x208 1.0
 x208_v4_t1 bottleneck_x208 0.7218556449679945
 x209_v4_t1 obj 0.09297221379583588
 x209_v4_t1 one_v4 1.0
 x209_v4_t1 teammax_t1 1.0
 x209_v4_t1 teammin_t1 -1.0
 x209_v4_t1 slots_t1 -1.0
 x209_v4_t1 window_x209 1.0
 x209_v4_t1 bottleneck_x209 0.7194305822534731
 x210_v4_t1 obj 0.09425692713878976
 x210_v4_t1 one_v4 1.0
 x210_v4_t1 teammax_t1 1.0
 x210_v4_t1 teammin_t1 -1.0
 x210_v4_t1 slots_t1 -1.0
 x210_v4_t1 window_x210 1.0
 x210_v4_t1 bottleneck_x210 0.7494853370535741
 x211_v5_t1 obj 0.31774722565953945
 x211_v5_t1 one_v5 1.0
 x211_v5_t1 teammax_t1 1.0
 x211_v5_t1 teammin_t1 -1.0
 x211_v5_t1 slots_t1 -1.0
 x211_v5_t1 window_x211 1.0
 x211_v5_t1 bottleneck_x211 0.8147454418368061
 x212_v5_t1 obj 0.3174855202386584
 x212_v5_t1 one_v5 1.0
 x212_v5_t1 teammax_t1 1.0
 x212_v5_t1 teammin_t1 -1.0
 x212_v5_t1 slots_t1 -1.0
 x212_v5_t1 window_x212 1.0
 x212_v5_t1 bottleneck_x212 0.8202306040161899
 x213_v5_t1 obj 0.32795367113283275
 x213_v5_t1 one_v5 1.0
 x213_v5_t1 teammax_t1 1.0
 x213_v5_t1 teammin_t1 -1.0
 x213_v5_t1 slots_t1 -1.0
 x213_v5_t1 window_x213 1.0
 x213_v5_t1 bottleneck_x213 0.8419051678923631
 x214_v5_t1 obj 0.3276919657119517
 x214_v5_t1 one_v5 1.0
 x214_v5_t1 teammax_t1 1.0
 x214_v5_t1 teammin_t1 -1.0
 x214_v5_t1 slots_t1 -1.0
 x214_v5_t1 window_x214 1.0
 x214_v5_t1 bottleneck_x214 0.8473903300717471
 x215_v5_t1 obj 0.39344098174892317
 x215_v5_t1 one_v5 1.0
 x215_v5_t1 teammax_t1 1.0
 x215_v5_t1 teammin_t1 -1.0
 x215_v5_t1 slots_t1 -1.0
 x215_v5_t1 window_x215 1.0
 x215_v5_t1 bottleneck_x215 0.9004876228523129
 x216_v6_t1 obj 0.23835838110435545
 x216_v6_t1 one_v6 1.0
 x216_v6_t1 teammax_t1 1.0
 x216_v6_t1 teammin_t1 -1.0
 x216_v6_t1 slots_t1 -1.0
 x216_v6_t1 window_x216 1.0
 x216_v6_t1 bottleneck_x216 0.56111781076429
 x217_v6_t1 obj 0.2418673777548755
 x217_v6_t1 one_v6 1.0
 x217_v6_t1 teammax_t1 1.0
 x217_v6_t1 teammin_t1 -1.0
 x217_v6_t1 slots_t1 -1.0
 x217_v6_t1 window_x217 1.0
 x217_v6_t1 bottleneck_x217 0.8189206648750644
 x218_v6_t1 obj 0.24193019223748924
 x218_v6_t1 one_v6 1.0
 x218_v6_t1 teammax_t1 1.0
 x218_v6_t1 teammin_t1 -1.0
 x218_v6_t1 slots_t1 -1.0
 x218_v6_t1 window_x218 1.0
 x218_v6_t1 bottleneck_x218 0.8374077948584782
 x219_v6_t1 obj 0.24924507502412968
 x219_v6_t1 one_v6 1.0
 x219_v6_t1 teammax_t1 1.0
 x219_v6_t1 teammin_t1 -1.0
 x219_v6_t1 slots_t1 -1.0
 x219_v6_t1 window_x219 1.0
 x219_v6_t1 bottleneck_x219 0.8481327893583072
 x220_v6_t1 obj 0.24930788950674343
 x220_v6_t1 one_v6 1.0
 x220_v6_t1 teammax_t1 1.0
 x220_v6_t1 teammin_t1 -1.0
 x220_v6_t1 slots_t1 -1.0
 x220_v6_t1 window_x220 1.0
 x220_v6_t1 bottleneck_x220 0.866619919341721
 x221_v7_t1 obj 0.13773226913285022
 x221_v7_t1 one_v7 1.0
 x221_v7_t1 teammax_t1 1.0
 x221_v7_t1 teammin_t1 -1.0
 x221_v7_t1 slots_t1 -1.0
 x221_v7_t1 window_x221 1.0
 x221_v7_t1 bottleneck_x221 0.8663022033246169
 x222_v7_t1 obj 0.14539084425869142
 x222_v7_t1 one_v7 1.0
 x222_v7_t1 teammax_t1 1.0
 x222_v7_t1 teammin_t1 -1.0
 x222_v7_t1 slots_t1 -1.0
 x222_v7_t1 window_x222 1.0
 x222_v7_t1 bottleneck_x222 0.8615177889970392
 x223_v7_t1 obj 0.13792115307625427
 x223_v7_t1 one_v7 1.0
 x223_v7_t1 teammax_t1 1.0
 x223_v7_t1 teammin_t1 -1.0
 x223_v7_t1 slots_t1 -1.0
 x223_v7_t1 window_x223 1.0
 x223_v7_t1 bottleneck_x223 0.8734818341170683
 x224_v7_t1 obj 0.14557972820209553
 x224_v7_t1 one_v7 1.0
 x224_v7_t1 teammax_t1 1.0
 x224_v7_t1 teammin_t1 -1.0
 x224_v7_t1 slots_t1 -1.0
 x224_v7_t1 window_x224 1.0
 x224_v7_t1 bottleneck_x224 0.8686974197894906
 x225_v7_t1 obj 0.1380316802006269
 x225_v7_t1 one_v7 1.0
 x225_v7_t1 teammax_t1 1.0
 x225_v7_t1 teammin_t1 -1.0
 x225_v7_t1 slots_t1 -1.0
 x225_v7_t1 window_x225 1.0
 x225_v7_t1 bottleneck_x225 0.8807705037736868
 y0 obj -5.0
 y0 teammax_t0 -8.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -5.0
 y1 teammax_t1 -8.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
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
 tot_t0_0 window_x71 -1.0
 tot_t0_0 window_x72 -1.0
 tot_t0_0 window_x73 -1.0
 tot_t0_0 window_x146 -1.0
 tot_t0_0 window_x147 -1.0
 tot_t0_0 window_x148 -1.0
 tot_t0_0 window_x149 -1.0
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
 tot_t0_0 window_x180 -1.0
 tot_t0_0 window_x181 -1.0
 tot_t0_0 window_x182 -1.0
 tot_t0_0 window_x183 -1.0
 tot_t0_0 window_x184 -1.0
 tot_t0_0 window_x185 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x141 -1.0
 tot_t1_0 window_x142 -1.0
 tot_t1_0 window_x143 -1.0
 tot_t1_0 window_x144 -1.0
 tot_t1_0 window_x145 -1.0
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
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v3_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v4_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v4_t0
 BV bnd x41_v4_t0
 BV bnd x42_v4_t0
 BV bnd x43_v4_t0
 BV bnd x44_v4_t0
 BV bnd x45_v5_t0
 BV bnd x46_v5_t0
 BV bnd x47_v5_t0
 BV bnd x48_v5_t0
 BV bnd x49_v5_t0
 BV bnd x50_v5_t0
 BV bnd x51_v5_t0
 BV bnd x52_v5_t0
 BV bnd x53_v5_t0
 BV bnd x54_v5_t0
 BV bnd x55_v6_t0
 BV bnd x56_v6_t0
 BV bnd x57_v6_t0
 BV bnd x58_v6_t0
 BV bnd x59_v6_t0
 BV bnd x60_v6_t0
 BV bnd x61_v6_t0
 BV bnd x62_v6_t0
 BV bnd x63_v6_t0
 BV bnd x64_v6_t0
 BV bnd x65_v7_t0
 BV bnd x66_v7_t0
 BV bnd x67_v7_t0
 BV bnd x68_v7_t0
 BV bnd x69_v7_t0
 BV bnd x70_v7_t0
 BV bnd x71_v7_t0
 BV bnd x72_v7_t0
 BV bnd x73_v7_t0
 BV bnd x74_v0_t1
 BV bnd x75_v0_t1
 BV bnd x76_v0_t1
 BV bnd x77_v0_t1
 BV bnd x78_v0_t1
 BV bnd x79_v0_t1
 BV bnd x80_v0_t1
 BV bnd x81_v0_t1
 BV bnd x82_v1_t1
 BV bnd x83_v1_t1
 BV bnd x84_v1_t1
 BV bnd x85_v1_t1
 BV bnd x86_v1_t1
 BV bnd x87_v1_t1
 BV bnd x88_v1_t1
 BV bnd x89_v1_t1
 BV bnd x90_v1_t1
 BV bnd x91_v2_t1
 BV bnd x92_v2_t1
 BV bnd x93_v2_t1
 BV bnd x94_v2_t1
 BV bnd x95_v2_t1
 BV bnd x96_v2_t1
 BV bnd x97_v2_t1
 BV bnd x98_v3_t1
 BV bnd x99_v3_t1
 BV bnd x100_v3_t1
 BV bnd x101_v3_t1
 BV bnd x102_v3_t1
 BV bnd x103_v3_t1
 BV bnd x104_v3_t1
 BV bnd x105_v3_t1
 BV bnd x106_v3_t1
 BV bnd x107_v3_t1
 BV bnd x108_v3_t1
 BV bnd x109_v4_t1
 BV bnd x110_v4_t1
 BV bnd x111_v4_t1
 BV bnd x112_v4_t1
 BV bnd x113_v4_t1
 BV bnd x114_v4_t1
 BV bnd x115_v4_t1
 BV bnd x116_v4_t1
 BV bnd x117_v4_t1
 BV bnd x118_v4_t1
 BV bnd x119_v4_t1
 BV bnd x120_v5_t1
 BV bnd x121_v5_t1
 BV bnd x122_v5_t1
 BV bnd x123_v5_t1
 BV bnd x124_v5_t1
 BV bnd x125_v5_t1
 BV bnd x126_v5_t1
 BV bnd x127_v5_t1
 BV bnd x128_v5_t1
 BV bnd x129_v5_t1
 BV bnd x130_v6_t1
 BV bnd x131_v6_t1
 BV bnd x132_v6_t1
 BV bnd x133_v6_t1
 BV bnd x134_v6_t1
 BV bnd x135_v6_t1
 BV bnd x136_v6_t1
 BV bnd x137_v6_t1
 BV bnd x138_v7_t1
 BV bnd x139_v7_t1
 BV bnd x140_v7_t1
 BV bnd x141_v7_t1
 BV bnd x142_v7_t1
 BV bnd x143_v7_t1
 BV bnd x144_v7_t1
 BV bnd x145_v7_t1
 BV bnd x146_v0_t0
 BV bnd x147_v0_t0
 BV bnd x148_v0_t0
 BV bnd x149_v0_t0
 BV bnd x150_v0_t0
 BV bnd x151_v1_t0
 BV bnd x152_v1_t0
 BV bnd x153_v1_t0
 BV bnd x154_v1_t0
 BV bnd x155_v1_t0
 BV bnd x156_v2_t0
 BV bnd x157_v2_t0
 BV bnd x158_v2_t0
 BV bnd x159_v2_t0
 BV bnd x160_v2_t0
 BV bnd x161_v3_t0
 BV bnd x162_v3_t0
 BV bnd x163_v3_t0
 BV bnd x164_v3_t0
 BV bnd x165_v3_t0
 BV bnd x166_v4_t0
 BV bnd x167_v4_t0
 BV bnd x168_v4_t0
 BV bnd x169_v4_t0
 BV bnd x170_v4_t0
 BV bnd x171_v5_t0
 BV bnd x172_v5_t0
 BV bnd x173_v5_t0
 BV bnd x174_v5_t0
 BV bnd x175_v5_t0
 BV bnd x176_v6_t0
 BV bnd x177_v6_t0
 BV bnd x178_v6_t0
 BV bnd x179_v6_t0
 BV bnd x180_v6_t0
 BV bnd x181_v7_t0
 BV bnd x182_v7_t0
 BV bnd x183_v7_t0
 BV bnd x184_v7_t0
 BV bnd x185_v7_t0
 BV bnd x186_v0_t1
 BV bnd x187_v0_t1
 BV bnd x188_v0_t1
 BV bnd x189_v0_t1
 BV bnd x190_v0_t1
 BV bnd x191_v1_t1
 BV bnd x192_v1_t1
 BV bnd x193_v1_t1
 BV bnd x194_v1_t1
 BV bnd x195_v1_t1
 BV bnd x196_v2_t1
 BV bnd x197_v2_t1
 BV bnd x198_v2_t1
 BV bnd x199_v2_t1
 BV bnd x200_v2_t1
 BV bnd x201_v3_t1
 BV bnd x202_v3_t1
 BV bnd x203_v3_t1
 BV bnd x204_v3_t1
 BV bnd x205_v3_t1
 BV bnd x206_v4_t1
 BV bnd x207_v4_t1
 BV bnd x208_v4_t1
 BV bnd x209_v4_t1
 BV bnd x210_v4_t1
 BV bnd x211_v5_t1
 BV bnd x212_v5_t1
 BV bnd x213_v5_t1
 BV bnd x214_v5_t1
 BV bnd x215_v5_t1
 BV bnd x216_v6_t1
 BV bnd x217_v6_t1
 BV bnd x218_v6_t1
 BV bnd x219_v6_t1
 BV bnd x220_v6_t1
 BV bnd x221_v7_t1
 BV bnd x222_v7_t1
 BV bnd x223_v7_t1
 BV bnd x224_v7_t1
 BV bnd x225_v7_t1
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 UP bnd z_t0_4 1.0
 UP bnd z_t0_5 1.0
 UP bnd z_t0_6 1.0
 UP bnd z_t0_7 1.0
 UP bnd z_t0_8 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 UP bnd z_t1_5 1.0
 UP bnd z_t1_6 1.0
 UP bnd z_t1_7 1.0
 UP bnd z_t1_8 1.0
 BV bnd tot_t1_0
ENDATA
