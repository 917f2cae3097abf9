NAME mixed-15-minmax-length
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x217
 L window_x218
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.20013588044631353
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.807942195186556
 x1_v0_t0 obj 0.21260135857664073
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.8216108153340185
 x2_v0_t0 obj 0.2223518428587429
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.837064557634591
 x3_v0_t0 obj 0.20383740504992112
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.8183818896467802
 x4_v1_t0 obj 0.05401600319760744
 x4_v1_t0 one_v1 1.0
 x4_v1_t0 teammax_t0 1.0
 x4_v1_t0 teammin_t0 -1.0
 x4_v1_t0 slots_t0 -1.0
 x4_v1_t0 window_x4 1.0
 x4_v1_t0 bottleneck_x4 0.3051997611676475
 x5_v1_t0 obj 0.05384270740617893
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x5_v1_t0 bottleneck_x5 0.311611109340432
 x6_v1_t0 obj 0.059706376862271184
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.3476136944477661
 x7_v1_t0 obj 0.06860564101996895
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.3318079763033301
 x8_v2_t0 obj 0.20245366397242076
 x8_v2_t0 one_v2 1.0
 x8_v2_t0 teammax_t0 1.0
 x8_v2_t0 teammin_t0 -1.0
 x8_v2_t0 slots_t0 -1.0
 x8_v2_t0 window_x8 1.0
 x8_v2_t0 bottleneck_x8 0.7319146803176395
 x9_v3_t0 obj 0.49969913090579654
 x9_v3_t0 one_v3 1.0
 x9_v3_t0 teammax_t0 1.0
 x9_v3_t0 teammin_t0 -1.0
 x9_v3_t0 slots_t0 -1.0
 x9_v3_t0 window_x9 1.0
 x9_v3_t0 bottleneck_x9 0.2821534150304826
 x10_v3_t0 obj 0.6075393502824677
 x10_v3_t0 one_v3 1.0
 x10_v3_t0 teammax_t0 1.0
 x10_v3_t0 teammin_t0 -1.0
 x10_v3_t0 slots_t0 -1.0
 x10_v3_t0 window_x10 1.0
 x10_v3_t0 bottleneck_x10 0.2807865364482635
 x11_v3_t0 obj 0.23212949255160634
 x11_v3_t0 one_v3 1.0
 x11_v3_t0 teammax_t0 1.0
 x11_v3_t0 teammin_t0 -1.0
 x11_v3_t0 slots_t0 -1.0
 x11_v3_t0 window_x11 1.0
 x11_v3_t0 bottleneck_x11 0.2885881456359127
 x12_v3_t0 obj 0.4894025593243409
 x12_v3_t0 one_v3 1.0
 x12_v3_t0 teammax_t0 1.0
 x12_v3_t0 teammin_t0 -1.0
 x12_v3_t0 slots_t0 -1.0
 x12_v3_t0 window_x12 1.0
 x12_v3_t0 bottleneck_x12 0.2823893276201313
 x13_v3_t0 obj 0.2105073859053927
 x13_v3_t0 one_v3 1.0
 x13_v3_t0 teammax_t0 1.0
 x13_v3_t0 teammin_t0 -1.0
 x13_v3_t0 slots_t0 -1.0
 x13_v3_t0 window_x13 1.0
 x13_v3_t0 bottleneck_x13 0.3386494866930983
 x14_v4_t0 obj 0.9771842162436638
 x14_v4_t0 one_v4 1.0
 x14_v4_t0 teammax_t0 1.0
 x14_v4_t0 teammin_t0 -1.0
 x14_v4_t0 slots_t0 -1.0
 x14_v4_t0 window_x14 1.0
 x14_v4_t0 bottleneck_x14 0.6873479313700912
 x15_v4_t0 obj 0.8709488856627933
 x15_v4_t0 one_v4 1.0
 x15_v4_t0 teammax_t0 1.0
 x15_v4_t0 teammin_t0 -1.0
 x15_v4_t0 slots_t0 -1.0
 x15_v4_t0 window_x15 1.0
 x15_v4_t0 bottleneck_x15 0.68782995818053
 x16_v4_t0 obj 1.0
 x16_v4_t0 one_v4 1.0
 x16_v4_t0 teammax_t0 1.0
 x16_v4_t0 teammin_t0 -1.0
 x16_v4_t0 slots_t0 -1.0
 x16_v4_t0 window_x16 1.0
 x16_v4_t0 bottleneck_x16 0.6872516152748837
 x17_v4_t0 obj 0.9270635627042652
 x17_v4_t0 one_v4 1.0
 x17_v4_t0 teammax_t0 1.0
 x17_v4_t0 teammin_t0 -1.0
 x17_v4_t0 slots_t0 -1.0
 x17_v4_t0 window_x17 1.0
 x17_v4_t0 bottleneck_x17 0.6875836366890075
 x18_v4_t0 obj 0.47863029682961405
 x18_v4_t0 one_v4 1.0
 x18_v4_t0 teammax_t0 1.0
 x18_v4_t0 teammin_t0 -1.0
 x18_v4_t0 slots_t0 -1.0
 x18_v4_t0 window_x18 1.0
 x18_v4_t0 bottleneck_x18 0.6898610205941956
 x19_v4_t0 obj 0.9533289665803484
 x19_v4_t0 one_v4 1.0
 x19_v4_t0 teammax_t0 1.0
 x19_v4_t0 teammin_t0 -1.0
 x19_v4_t0 slots_t0 -1.0
 x19_v4_t0 window_x19 1.0
 x19_v4_t0 bottleneck_x19 0.6874601392055185
 x20_v5_t0 obj 0.0656696462657602
 x20_v5_t0 one_v5 1.0
 x20_v5_t0 teammax_t0 1.0
 x20_v5_t0 teammin_t0 -1.0
 x20_v5_t0 slots_t0 -1.0
 x20_v5_t0 window_x20 1.0
 x20_v5_t0 bottleneck_x20 0.5320094702979072
 x21_v5_t0 obj 0.06227146104892449
 x21_v5_t0 one_v5 1.0
 x21_v5_t0 teammax_t0 1.0
 x21_v5_t0 teammin_t0 -1.0
 x21_v5_t0 slots_t0 -1.0
 x21_v5_t0 window_x21 1.0
 x21_v5_t0 bottleneck_x21 0.5460397380894024
 x22_v5_t0 obj 0.06426204515504153
 x22_v5_t0 one_v5 1.0
 x22_v5_t0 teammax_t0 1.0
 x22_v5_t0 teammin_t0 -1.0
 x22_v5_t0 slots_t0 -1.0
 x22_v5_t0 window_x22 1.0
 x22_v5_t0 bottleneck_x22 0.5594568389977185
 x23_v5_t0 obj 0.07692558799297963
 x23_v5_t0 one_v5 1.0
 x23_v5_t0 teammax_t0 1.0
 x23_v5_t0 teammin_t0 -1.0
 x23_v5_t0 slots_t0 -1.0
 x23_v5_t0 window_x23 1.0
 x23_v5_t0 bottleneck_x23 0.552730808965663
 x24_v5_t0 obj 0.07072908330678106
 x24_v5_t0 one_v5 1.0
 x24_v5_t0 teammax_t0 1.0
 x24_v5_t0 teammin_t0 -1.0
 x24_v5_t0 slots_t0 -1.0
 x24_v5_t0 window_x24 1.0
 x24_v5_t0 bottleneck_x24 0.5391457917617319
 x25_v6_t0 obj 0.017092361243775115
 x25_v6_t0 one_v6 1.0
 x25_v6_t0 teammax_t0 1.0
 x25_v6_t0 teammin_t0 -1.0
 x25_v6_t0 slots_t0 -1.0
 x25_v6_t0 window_x25 1.0
 x25_v6_t0 bottleneck_x25 0.13201495760156304
 x26_v6_t0 obj 0.017092361243775115
 x26_v6_t0 one_v6 1.0
 x26_v6_t0 teammax_t0 1.0
 x26_v6_t0 teammin_t0 -1.0
 x26_v6_t0 slots_t0 -1.0
 x26_v6_t0 window_x26 1.0
 x26_v6_t0 bottleneck_x26 0.13201495760156304
 x27_v6_t0 obj 0.017092361243775115
 x27_v6_t0 one_v6 1.0
 x27_v6_t0 teammax_t0 1.0
 x27_v6_t0 teammin_t0 -1.0
 x27_v6_t0 slots_t0 -1.0
 x27_v6_t0 window_x27 1.0
 x27_v6_t0 bottleneck_x27 0.13201495760156304
 x28_v6_t0 obj 0.017092361243775115
 x28_v6_t0 one_v6 1.0
 x28_v6_t0 teammax_t0 1.0
 x28_v6_t0 teammin_t0 -1.0
 x28_v6_t0 slots_t0 -1.0
 x28_v6_t0 window_x28 1.0
 x28_v6_t0 bottleneck_x28 0.13201495760156304
 x29_v7_t0 obj 0.15812724680477175
 x29_v7_t0 one_v7 1.0
 x29_v7_t0 teammax_t0 1.0
 x29_v7_t0 teammin_t0 -1.0
 x29_v7_t0 slots_t0 -1.0
 x29_v7_t0 window_x29 1.0
 x29_v7_t0 bottleneck_x29 0.6534456053849594
 x30_v7_t0 obj 0.1630980243650891
 x30_v7_t0 one_v7 1.0
 x30_v7_t0 teammax_t0 1.0
 x30_v7_t0 teammin_t0 -1.0
 x30_v7_t0 slots_t0 -1.0
 x30_v7_t0 window_x30 1.0
 x30_v7_t0 bottleneck_x30 0.6594919585956861
 x31_v7_t0 obj 0.1786398293577169
 x31_v7_t0 one_v7 1.0
 x31_v7_t0 teammax_t0 1.0
 x31_v7_t0 teammin_t0 -1.0
 x31_v7_t0 slots_t0 -1.0
 x31_v7_t0 window_x31 1.0
 x31_v7_t0 bottleneck_x31 0.7128570608880126
 x32_v7_t0 obj 0.164395656338445
 x32_v7_t0 one_v7 1.0
 x32_v7_t0 teammax_t0 1.0
 x32_v7_t0 teammin_t0 -1.0
 x32_v7_t0 slots_t0 -1.0
 x32_v7_t0 window_x32 1.0
 x32_v7_t0 bottleneck_x32 0.6817750311614124
 x33_v0_t1 obj 0.23389831275654427
 x33_v0_t1 one_v0 1.0
 x33_v0_t1 teammax_t1 1.0
 x33_v0_t1 teammin_t1 -1.0
 x33_v0_t1 slots_t1 -1.0
 x33_v0_t1 window_x33 1.0
 x33_v0_t1 bottleneck_x33 0.6953630657456976
 x34_v0_t1 obj 0.23917988956670216
 x34_v0_t1 one_v0 1.0
 x34_v0_t1 teammax_t1 1.0
 x34_v0_t1 teammin_t1 -1.0
 x34_v0_t1 slots_t1 -1.0
 x34_v0_t1 window_x34 1.0
 x34_v0_t1 bottleneck_x34 0.7087355671270283
 x35_v0_t1 obj 0.236370086704641
 x35_v0_t1 one_v0 1.0
 x35_v0_t1 teammax_t1 1.0
 x35_v0_t1 teammin_t1 -1.0
 x35_v0_t1 slots_t1 -1.0
 x35_v0_t1 window_x35 1.0
 x35_v0_t1 bottleneck_x35 0.7227651352809015
 x36_v0_t1 obj 0.2302545246785893
 x36_v0_t1 one_v0 1.0
 x36_v0_t1 teammax_t1 1.0
 x36_v0_t1 teammin_t1 -1.0
 x36_v0_t1 slots_t1 -1.0
 x36_v0_t1 window_x36 1.0
 x36_v0_t1 bottleneck_x36 0.7056923065974517
 x37_v1_t1 obj 0.24471093122830698
 x37_v1_t1 one_v1 1.0
 x37_v1_t1 teammax_t1 1.0
 x37_v1_t1 teammin_t1 -1.0
 x37_v1_t1 slots_t1 -1.0
 x37_v1_t1 window_x37 1.0
 x37_v1_t1 bottleneck_x37 0.3985297543470325
 x38_v1_t1 obj 0.24540107308664078
 x38_v1_t1 one_v1 1.0
 x38_v1_t1 teammax_t1 1.0
 x38_v1_t1 teammin_t1 -1.0
 x38_v1_t1 slots_t1 -1.0
 x38_v1_t1 window_x38 1.0
 x38_v1_t1 bottleneck_x38 0.42180948421699227
 x39_v1_t1 obj 0.24724773263595254
 x39_v1_t1 one_v1 1.0
 x39_v1_t1 teammax_t1 1.0
 x39_v1_t1 teammin_t1 -1.0
 x39_v1_t1 slots_t1 -1.0
 x39_v1_t1 window_x39 1.0
 x39_v1_t1 bottleneck_x39 0.44478232057757444
 x40_v1_t1 obj 0.25157619604256254
 x40_v1_t1 one_v1 1.0
 x40_v1_t1 teammax_t1 1.0
 x40_v1_t1 teammin_t1 -1.0
 x40_v1_t1 slots_t1 -1.0
 x40_v1_t1 window_x40 1.0
 x40_v1_t1 bottleneck_x40 0.4858194023336817
 x41_v1_t1 obj 0.2501357502608519
 x41_v1_t1 one_v1 1.0
 x41_v1_t1 teammax_t1 1.0
 x41_v1_t1 teammin_t1 -1.0
 x41_v1_t1 slots_t1 -1.0
 x41_v1_t1 window_x41 1.0
 x41_v1_t1 bottleneck_x41 0.38088001363227164
 x42_v2_t1 obj 0.23490743710990147
 x42_v2_t1 one_v2 1.0
 x42_v2_t1 teammax_t1 1.0
 x42_v2_t1 teammin_t1 -1.0
 x42_v2_t1 slots_t1 -1.0
 x42_v2_t1 window_x42 1.0
 x42_v2_t1 bottleneck_x42 0.6191600781302842
 x43_v3_t1 obj 0.26485247427800174
 x43_v3_t1 one_v3 1.0
 x43_v3_t1 teammax_t1 1.0
 x43_v3_t1 teammin_t1 -1.0
 x43_v3_t1 slots_t1 -1.0
 x43_v3_t1 window_x43 1.0
 x43_v3_t1 bottleneck_x43 0.382838615829402
 x44_v3_t1 obj 0.26485247427800174
 x44_v3_t1 one_v3 1.0
 x44_v3_t1 teammax_t1 1.0
 x44_v3_t1 teammin_t1 -1.0
 x44_v3_t1 slots_t1 -1.0
 x44_v3_t1 window_x44 1.0
 x44_v3_t1 bottleneck_x44 0.382838615829402
 x45_v3_t1 obj 0.26485247427800174
 x45_v3_t1 one_v3 1.0
 x45_v3_t1 teammax_t1 1.0
 x45_v3_t1 teammin_t1 -1.0
 x45_v3_t1 slots_t1 -1.0
 x45_v3_t1 window_x45 1.0
 x45_v3_t1 bottleneck_x45 0.382838615829402
 x46_v3_t1 obj 0.26485247427800174
 x46_v3_t1 one_v3 1.0
 x46_v3_t1 teammax_t1 1.0
 x46_v3_t1 teammin_t1 -1.0
 x46_v3_t1 slots_t1 -1.0
 x46_v3_t1 window_x46 1.0
 x46_v3_t1 bottleneck_x46 0.382838615829402
 x47_v4_t1 obj 0.36382091761544827
 x47_v4_t1 one_v4 1.0
 x47_v4_t1 teammax_t1 1.0
 x47_v4_t1 teammin_t1 -1.0
 x47_v4_t1 slots_t1 -1.0
 x47_v4_t1 window_x47 1.0
 x47_v4_t1 bottleneck_x47 0.5867024063764565
 x48_v4_t1 obj 0.36339417689022663
 x48_v4_t1 one_v4 1.0
 x48_v4_t1 teammax_t1 1.0
 x48_v4_t1 teammin_t1 -1.0
 x48_v4_t1 slots_t1 -1.0
 x48_v4_t1 window_x48 1.0
 x48_v4_t1 bottleneck_x48 0.5858595522374721
 x49_v4_t1 obj 0.3635949497128091
 x49_v4_t1 one_v4 1.0
 x49_v4_t1 teammax_t1 1.0
 x49_v4_t1 teammin_t1 -1.0
 x49_v4_t1 slots_t1 -1.0
 x49_v4_t1 window_x49 1.0
 x49_v4_t1 bottleneck_x49 0.5854009271914947
 x50_v4_t1 obj 0.36318126801693634
 x50_v4_t1 one_v4 1.0
 x50_v4_t1 teammax_t1 1.0
 x50_v4_t1 teammin_t1 -1.0
 x50_v4_t1 slots_t1 -1.0
 x50_v4_t1 window_x50 1.0
 x50_v4_t1 bottleneck_x50 0.5868073867023486
 x51_v4_t1 obj 0.36890524660844487
 x51_v4_t1 one_v4 1.0
 x51_v4_t1 teammax_t1 1.0
 x51_v4_t1 teammin_t1 -1.0
 x51_v4_t1 slots_t1 -1.0
 x51_v4_t1 window_x51 1.0
 x51_v4_t1 bottleneck_x51 0.5883900299910894
 x52_v4_t1 obj 0.3637184538989836
 x52_v4_t1 one_v4 1.0
 x52_v4_t1 teammax_t1 1.0
 x52_v4_t1 teammin_t1 -1.0
 x52_v4_t1 slots_t1 -1.0
 x52_v4_t1 window_x52 1.0
 x52_v4_t1 bottleneck_x52 0.5867753306043528
 x53_v5_t1 obj 0.24709460350863927
 x53_v5_t1 one_v5 1.0
 x53_v5_t1 teammax_t1 1.0
 x53_v5_t1 teammin_t1 -1.0
 x53_v5_t1 slots_t1 -1.0
 x53_v5_t1 window_x53 1.0
 x53_v5_t1 bottleneck_x53 0.6565946758189574
 x54_v5_t1 obj 0.24531665437418088
 x54_v5_t1 one_v5 1.0
 x54_v5_t1 teammax_t1 1.0
 x54_v5_t1 teammin_t1 -1.0
 x54_v5_t1 slots_t1 -1.0
 x54_v5_t1 window_x54 1.0
 x54_v5_t1 bottleneck_x54 0.6703760476998114
 x55_v5_t1 obj 0.25784697644284915
 x55_v5_t1 one_v5 1.0
 x55_v5_t1 teammax_t1 1.0
 x55_v5_t1 teammin_t1 -1.0
 x55_v5_t1 slots_t1 -1.0
 x55_v5_t1 window_x55 1.0
 x55_v5_t1 bottleneck_x55 0.6770095506289447
 x56_v5_t1 obj 0.2516304671252073
 x56_v5_t1 one_v5 1.0
 x56_v5_t1 teammax_t1 1.0
 x56_v5_t1 teammin_t1 -1.0
 x56_v5_t1 slots_t1 -1.0
 x56_v5_t1 window_x56 1.0
 x56_v5_t1 bottleneck_x56 0.6637714051317223
 x57_v6_t1 obj 0.733308502831317
 x57_v6_t1 one_v6 1.0
 x57_v6_t1 teammax_t1 1.0
 x57_v6_t1 teammin_t1 -1.0
 x57_v6_t1 slots_t1 -1.0
 x57_v6_t1 window_x57 1.0
 x57_v6_t1 bottleneck_x57 0.5767793541235786
 x58_v6_t1 obj 0.3972136875134222
 x58_v6_t1 one_v6 1.0
 x58_v6_t1 teammax_t1 1.0
 x58_v6_t1 teammin_t1 -1.0
 x58_v6_t1 slots_t1 -1.0
 x58_v6_t1 window_x58 1.0
 x58_v6_t1 bottleneck_x58 0.581433820762173
 x59_v6_t1 obj 0.7421837372626602
 x59_v6_t1 one_v6 1.0
 x59_v6_t1 teammax_t1 1.0
 x59_v6_t1 teammin_t1 -1.0
 x59_v6_t1 slots_t1 -1.0
 x59_v6_t1 window_x59 1.0
 x59_v6_t1 bottleneck_x59 0.5767102160206278
 x60_v6_t1 obj 0.6700153325649936
 x60_v6_t1 one_v6 1.0
 x60_v6_t1 teammax_t1 1.0
 x60_v6_t1 teammin_t1 -1.0
 x60_v6_t1 slots_t1 -1.0
 x60_v6_t1 window_x60 1.0
 x60_v6_t1 bottleneck_x60 0.5773681848273065
 x61_v6_t1 obj 0.6747272028494102
 x61_v6_t1 one_v6 1.0
 x61_v6_t1 teammax_t1 1.0
 x61_v6_t1 teammin_t1 -1.0
 x61_v6_t1 slots_t1 -1.0
 x61_v6_t1 window_x61 1.0
 x61_v6_t1 bottleneck_x61 0.5763735691608103
 x62_v7_t1 obj 0.1870321789929321
 x62_v7_t1 one_v7 1.0
 x62_v7_t1 teammax_t1 1.0
 x62_v7_t1 teammin_t1 -1.0
 x62_v7_t1 slots_t1 -1.0
 x62_v7_t1 window_x62 1.0
 x62_v7_t1 bottleneck_x62 0.5409014126333304
 x63_v7_t1 obj 0.18736293117633762
 x63_v7_t1 one_v7 1.0
 x63_v7_t1 teammax_t1 1.0
 x63_v7_t1 teammin_t1 -1.0
 x63_v7_t1 slots_t1 -1.0
 x63_v7_t1 window_x63 1.0
 x63_v7_t1 bottleneck_x63 0.546184081959024
 x64_v7_t1 obj 0.20223610011543602
 x64_v7_t1 one_v7 1.0
 x64_v7_t1 teammax_t1 1.0
 x64_v7_t1 teammin_t1 -1.0
 x64_v7_t1 slots_t1 -1.0
 x64_v7_t1 window_x64 1.0
 x64_v7_t1 bottleneck_x64 0.6004043305677073
 x65_v7_t1 obj 0.1930957225187637
 x65_v7_t1 one_v7 1.0
 x65_v7_t1 teammax_t1 1.0
 x65_v7_t1 teammin_t1 -1.0
 x65_v7_t1 slots_t1 -1.0
 x65_v7_t1 window_x65 1.0
 x65_v7_t1 bottleneck_x65 0.5690441179852931
 x66_v0_t2 obj 0.10518982882008852
 x66_v0_t2 one_v0 1.0
 x66_v0_t2 teammax_t2 1.0
 x66_v0_t2 teammin_t2 -1.0
 x66_v0_t2 slots_t2 -1.0
 x66_v0_t2 window_x66 1.0
 x66_v0_t2 bottleneck_x66 0.7055693243814422
 x67_v0_t2 obj 0.1107662143009829
 x67_v0_t2 one_v0 1.0
 x67_v0_t2 teammax_t2 1.0
 x67_v0_t2 teammin_t2 -1.0
 x67_v0_t2 slots_t2 -1.0
 x67_v0_t2 window_x67 1.0
 x67_v0_t2 bottleneck_x67 0.7202616825527121
 x68_v0_t2 obj 0.11703242835172828
 x68_v0_t2 one_v0 1.0
 x68_v0_t2 teammax_t2 1.0
 x68_v0_t2 teammin_t2 -1.0
 x68_v0_t2 slots_t2 -1.0
 x68_v0_t2 window_x68 1.0
 x68_v0_t2 bottleneck_x68 0.7304342202006294
 x69_v0_t2 obj 0.10244493340452134
 x69_v0_t2 one_v0 1.0
 x69_v0_t2 teammax_t2 1.0
 x69_v0_t2 teammin_t2 -1.0
 x69_v0_t2 slots_t2 -1.0
 x69_v0_t2 window_x69 1.0
 x69_v0_t2 bottleneck_x69 0.7171858384512246
 x70_v1_t2 obj 0.02150909567419956
 x70_v1_t2 one_v1 1.0
 x70_v1_t2 teammax_t2 1.0
 x70_v1_t2 teammin_t2 -1.0
 x70_v1_t2 slots_t2 -1.0
 x70_v1_t2 window_x70 1.0
 x70_v1_t2 bottleneck_x70 0.1498677971543356
 x71_v1_t2 obj 0.021488139133644557
 x71_v1_t2 one_v1 1.0
 x71_v1_t2 teammax_t2 1.0
 x71_v1_t2 teammin_t2 -1.0
 x71_v1_t2 slots_t2 -1.0
 x71_v1_t2 window_x71 1.0
 x71_v1_t2 bottleneck_x71 0.15569663036119308
 x72_v1_t2 obj 0.027317829414468826
 x72_v1_t2 one_v1 1.0
 x72_v1_t2 teammax_t2 1.0
 x72_v1_t2 teammin_t2 -1.0
 x72_v1_t2 slots_t2 -1.0
 x72_v1_t2 window_x72 1.0
 x72_v1_t2 bottleneck_x72 0.1907898783943116
 x73_v1_t2 obj 0.03602033075183361
 x73_v1_t2 one_v1 1.0
 x73_v1_t2 teammax_t2 1.0
 x73_v1_t2 teammin_t2 -1.0
 x73_v1_t2 slots_t2 -1.0
 x73_v1_t2 window_x73 1.0
 x73_v1_t2 bottleneck_x73 0.17827527654027756
 x74_v2_t2 obj 0.10962170091742458
 x74_v2_t2 one_v2 1.0
 x74_v2_t2 teammax_t2 1.0
 x74_v2_t2 teammin_t2 -1.0
 x74_v2_t2 slots_t2 -1.0
 x74_v2_t2 window_x74 1.0
 x74_v2_t2 bottleneck_x74 0.6293800096823055
 x75_v3_t2 obj 0.1310551481696544
 x75_v3_t2 one_v3 1.0
 x75_v3_t2 teammax_t2 1.0
 x75_v3_t2 teammin_t2 -1.0
 x75_v3_t2 slots_t2 -1.0
 x75_v3_t2 window_x75 1.0
 x75_v3_t2 bottleneck_x75 0.3321840100060876
 x76_v3_t2 obj 0.09921552306290303
 x76_v3_t2 one_v3 1.0
 x76_v3_t2 teammax_t2 1.0
 x76_v3_t2 teammin_t2 -1.0
 x76_v3_t2 slots_t2 -1.0
 x76_v3_t2 window_x76 1.0
 x76_v3_t2 bottleneck_x76 0.33886873668507433
 x77_v3_t2 obj 0.11766955190326066
 x77_v3_t2 one_v3 1.0
 x77_v3_t2 teammax_t2 1.0
 x77_v3_t2 teammin_t2 -1.0
 x77_v3_t2 slots_t2 -1.0
 x77_v3_t2 window_x77 1.0
 x77_v3_t2 bottleneck_x77 0.3356430407265588
 x78_v3_t2 obj 0.1160859625342586
 x78_v3_t2 one_v3 1.0
 x78_v3_t2 teammax_t2 1.0
 x78_v3_t2 teammin_t2 -1.0
 x78_v3_t2 slots_t2 -1.0
 x78_v3_t2 window_x78 1.0
 x78_v3_t2 bottleneck_x78 0.33622878228392417
 x79_v4_t2 obj 0.15975844643447204
 x79_v4_t2 one_v4 1.0
 x79_v4_t2 teammax_t2 1.0
 x79_v4_t2 teammin_t2 -1.0
 x79_v4_t2 slots_t2 -1.0
 x79_v4_t2 window_x79 1.0
 x79_v4_t2 bottleneck_x79 0.596572207508866
 x80_v4_t2 obj 0.16001602941225224
 x80_v4_t2 one_v4 1.0
 x80_v4_t2 teammax_t2 1.0
 x80_v4_t2 teammin_t2 -1.0
 x80_v4_t2 slots_t2 -1.0
 x80_v4_t2 window_x80 1.0
 x80_v4_t2 bottleneck_x80 0.5961716900343031
 x81_v4_t2 obj 0.15979239773612286
 x81_v4_t2 one_v4 1.0
 x81_v4_t2 teammax_t2 1.0
 x81_v4_t2 teammin_t2 -1.0
 x81_v4_t2 slots_t2 -1.0
 x81_v4_t2 window_x81 1.0
 x81_v4_t2 bottleneck_x81 0.5965024253593723
 x82_v4_t2 obj 0.1596986350872764
 x82_v4_t2 one_v4 1.0
 x82_v4_t2 teammax_t2 1.0
 x82_v4_t2 teammin_t2 -1.0
 x82_v4_t2 slots_t2 -1.0
 x82_v4_t2 window_x82 1.0
 x82_v4_t2 bottleneck_x82 0.5969120454444491
 x83_v4_t2 obj 0.17108229331713248
 x83_v4_t2 one_v4 1.0
 x83_v4_t2 teammax_t2 1.0
 x83_v4_t2 teammin_t2 -1.0
 x83_v4_t2 slots_t2 -1.0
 x83_v4_t2 window_x83 1.0
 x83_v4_t2 bottleneck_x83 0.6010826611445984
 x84_v4_t2 obj 0.15972206066366426
 x84_v4_t2 one_v4 1.0
 x84_v4_t2 teammax_t2 1.0
 x84_v4_t2 teammin_t2 -1.0
 x84_v4_t2 slots_t2 -1.0
 x84_v4_t2 window_x84 1.0
 x84_v4_t2 bottleneck_x84 0.5966524032088234
 x85_v5_t2 obj 0.03552906999713504
 x85_v5_t2 one_v5 1.0
 x85_v5_t2 teammax_t2 1.0
 x85_v5_t2 teammin_t2 -1.0
 x85_v5_t2 slots_t2 -1.0
 x85_v5_t2 window_x85 1.0
 x85_v5_t2 bottleneck_x85 0.37594093076081264
 x86_v5_t2 obj 0.03218798878092812
 x86_v5_t2 one_v5 1.0
 x86_v5_t2 teammax_t2 1.0
 x86_v5_t2 teammin_t2 -1.0
 x86_v5_t2 slots_t2 -1.0
 x86_v5_t2 window_x86 1.0
 x86_v5_t2 bottleneck_x86 0.38843127045339726
 x87_v5_t2 obj 0.03392674651716344
 x87_v5_t2 one_v5 1.0
 x87_v5_t2 teammax_t2 1.0
 x87_v5_t2 teammin_t2 -1.0
 x87_v5_t2 slots_t2 -1.0
 x87_v5_t2 window_x87 1.0
 x87_v5_t2 bottleneck_x87 0.40203461916022887
 x88_v5_t2 obj 0.046777753929263775
 x88_v5_t2 one_v5 1.0
 x88_v5_t2 teammax_t2 1.0
 x88_v5_t2 teammin_t2 -1.0
 x88_v5_t2 slots_t2 -1.0
 x88_v5_t2 window_x88 1.0
 x88_v5_t2 bottleneck_x88 0.3966687716572815
 x89_v5_t2 obj 0.04060016457773901
 x89_v5_t2 one_v5 1.0
 x89_v5_t2 teammax_t2 1.0
 x89_v5_t2 teammin_t2 -1.0
 x89_v5_t2 slots_t2 -1.0
 x89_v5_t2 window_x89 1.0
 x89_v5_t2 bottleneck_x89 0.3830785561065277
 x90_v6_t2 obj 0.10342080729311749
 x90_v6_t2 one_v6 1.0
 x90_v6_t2 teammax_t2 1.0
 x90_v6_t2 teammin_t2 -1.0
 x90_v6_t2 slots_t2 -1.0
 x90_v6_t2 window_x90 1.0
 x90_v6_t2 bottleneck_x90 0.2695623596442235
 x91_v6_t2 obj 0.09816718899492663
 x91_v6_t2 one_v6 1.0
 x91_v6_t2 teammax_t2 1.0
 x91_v6_t2 teammin_t2 -1.0
 x91_v6_t2 slots_t2 -1.0
 x91_v6_t2 window_x91 1.0
 x91_v6_t2 bottleneck_x91 0.2702257450520996
 x92_v6_t2 obj 0.04155736744076796
 x92_v6_t2 one_v6 1.0
 x92_v6_t2 teammax_t2 1.0
 x92_v6_t2 teammin_t2 -1.0
 x92_v6_t2 slots_t2 -1.0
 x92_v6_t2 window_x92 1.0
 x92_v6_t2 bottleneck_x92 0.29164612505538534
 x93_v6_t2 obj 0.10227322261465283
 x93_v6_t2 one_v6 1.0
 x93_v6_t2 teammax_t2 1.0
 x93_v6_t2 teammin_t2 -1.0
 x93_v6_t2 slots_t2 -1.0
 x93_v6_t2 window_x93 1.0
 x93_v6_t2 bottleneck_x93 0.2696942846529243
 x94_v6_t2 obj 0.10188165642040684
 x94_v6_t2 one_v6 1.0
 x94_v6_t2 teammax_t2 1.0
 x94_v6_t2 teammin_t2 -1.0
 x94_v6_t2 slots_t2 -1.0
 x94_v6_t2 window_x94 1.0
 x94_v6_t2 bottleneck_x94 0.2696339203394675
 x95_v7_t2 obj 0.07769645856057844
 x95_v7_t2 one_v7 1.0
 x95_v7_t2 teammax_t2 1.0
 x95_v7_t2 teammin_t2 -1.0
 x95_v7_t2 slots_t2 -1.0
 x95_v7_t2 window_x95 1.0
 x95_v7_t2 bottleneck_x95 0.5509042283715371
 x96_v7_t2 obj 0.07832343323721636
 x96_v7_t2 one_v7 1.0
 x96_v7_t2 teammax_t2 1.0
 x96_v7_t2 teammin_t2 -1.0
 x96_v7_t2 slots_t2 -1.0
 x96_v7_t2 window_x96 1.0
 x96_v7_t2 bottleneck_x96 0.557782961054458
 x97_v7_t2 obj 0.09423949989562044
 x97_v7_t2 one_v7 1.0
 x97_v7_t2 teammax_t2 1.0
 x97_v7_t2 teammin_t2 -1.0
 x97_v7_t2 slots_t2 -1.0
 x97_v7_t2 window_x97 1.0
 x97_v7_t2 bottleneck_x97 0.6153084512470203
 x98_v7_t2 obj 0.08397510466643829
 x98_v7_t2 one_v7 1.0
 x98_v7_t2 teammax_t2 1.0
 x98_v7_t2 teammin_t2 -1.0
 x98_v7_t2 slots_t2 -1.0
 x98_v7_t2 window_x98 1.0
 x98_v7_t2 bottleneck_x98 0.5792830460527235
 x99_v0_t0 obj 0.11931008503691991
 x99_v0_t0 one_v0 1.0
 x99_v0_t0 teammax_t0 1.0
 x99_v0_t0 teammin_t0 -1.0
 x99_v0_t0 slots_t0 -1.0
 x99_v0_t0 window_x99 1.0
 x99_v0_t0 bottleneck_x99 0.9826201890355164
 x100_v0_t0 obj 0.12016629803740671
 x100_v0_t0 one_v0 1.0
 x100_v0_t0 teammax_t0 1.0
 x100_v0_t0 teammin_t0 -1.0
 x100_v0_t0 slots_t0 -1.0
 x100_v0_t0 window_x100 1.0
 x100_v0_t0 bottleneck_x100 0.9914588218943344
 x101_v0_t0 obj 0.12016629803740671
 x101_v0_t0 one_v0 1.0
 x101_v0_t0 teammax_t0 1.0
 x101_v0_t0 teammin_t0 -1.0
 x101_v0_t0 slots_t0 -1.0
 x101_v0_t0 window_x101 1.0
 x101_v0_t0 bottleneck_x101 0.9914588218943344
 x102_v0_t0 obj 0.14428305110583406
 x102_v0_t0 one_v0 1.0
 x102_v0_t0 teammax_t0 1.0
 x102_v0_t0 teammin_t0 -1.0
 x102_v0_t0 slots_t0 -1.0
 x102_v0_t0 window_x102 1.0
 x102_v0_t0 bottleneck_x102 0.939946229808131
 x103_v0_t0 obj 0.11825569086145322
 x103_v0_t0 one_v0 1.0
 x103_v0_t0 teammax_t0 1.0
 x103_v0_t0 teammin_t0 -1.0
 x103_v0_t0 slots_t0 -1.0
 x103_v0_t0 window_x103 1.0
 x103_v0_t0 bottleneck_x103 1.0
 x104_v1_t0 obj 0.04320789265181248
 x104_v1_t0 one_v1 1.0
 x104_v1_t0 teammax_t0 1.0
 x104_v1_t0 teammin_t0 -1.0
 x104_v1_t0 slots_t0 -1.0
 x104_v1_t0 window_x104 1.0
 x104_v1_t0 bottleneck_x104 0.3527110903782775
 x105_v1_t0 obj 0.043730559260354185
 x105_v1_t0 one_v1 1.0
 x105_v1_t0 teammax_t0 1.0
 x105_v1_t0 teammin_t0 -1.0
 x105_v1_t0 slots_t0 -1.0
 x105_v1_t0 window_x105 1.0
 x105_v1_t0 bottleneck_x105 0.3576727099522711
 x106_v1_t0 obj 0.04411032235576493
 x106_v1_t0 one_v1 1.0
 x106_v1_t0 teammax_t0 1.0
 x106_v1_t0 teammin_t0 -1.0
 x106_v1_t0 slots_t0 -1.0
 x106_v1_t0 window_x106 1.0
 x106_v1_t0 bottleneck_x106 0.36184434945929445
 x107_v1_t0 obj 0.07745653183203761
 x107_v1_t0 one_v1 1.0
 x107_v1_t0 teammax_t0 1.0
 x107_v1_t0 teammin_t0 -1.0
 x107_v1_t0 slots_t0 -1.0
 x107_v1_t0 window_x107 1.0
 x107_v1_t0 bottleneck_x107 0.31003713115089215
 x108_v1_t0 obj 0.043730559260354185
 x108_v1_t0 one_v1 1.0
 x108_v1_t0 teammax_t0 1.0
 x108_v1_t0 teammin_t0 -1.0
 x108_v1_t0 slots_t0 -1.0
 x108_v1_t0 window_x108 1.0
 x108_v1_t0 bottleneck_x108 0.3576727099522711
 x109_v2_t0 obj 0.12809017636001868
 x109_v2_t0 one_v2 1.0
 x109_v2_t0 teammax_t0 1.0
 x109_v2_t0 teammin_t0 -1.0
 x109_v2_t0 slots_t0 -1.0
 x109_v2_t0 window_x109 1.0
 x109_v2_t0 bottleneck_x109 0.9528377899158946
 x110_v2_t0 obj 0.12795207314084997
 x110_v2_t0 one_v2 1.0
 x110_v2_t0 teammax_t0 1.0
 x110_v2_t0 teammin_t0 -1.0
 x110_v2_t0 slots_t0 -1.0
 x110_v2_t0 window_x110 1.0
 x110_v2_t0 bottleneck_x110 0.9531717282712999
 x111_v2_t0 obj 0.12854113423719715
 x111_v2_t0 one_v2 1.0
 x111_v2_t0 teammax_t0 1.0
 x111_v2_t0 teammin_t0 -1.0
 x111_v2_t0 slots_t0 -1.0
 x111_v2_t0 window_x111 1.0
 x111_v2_t0 bottleneck_x111 0.9541908153882649
 x112_v2_t0 obj 0.12865717621178874
 x112_v2_t0 one_v2 1.0
 x112_v2_t0 teammax_t0 1.0
 x112_v2_t0 teammin_t0 -1.0
 x112_v2_t0 slots_t0 -1.0
 x112_v2_t0 window_x112 1.0
 x112_v2_t0 bottleneck_x112 0.9617749944924072
 x113_v2_t0 obj 0.12851907299262003
 x113_v2_t0 one_v2 1.0
 x113_v2_t0 teammax_t0 1.0
 x113_v2_t0 teammin_t0 -1.0
 x113_v2_t0 slots_t0 -1.0
 x113_v2_t0 window_x113 1.0
 x113_v2_t0 bottleneck_x113 0.9621089328478124
 x114_v3_t0 obj 0.15676709916376405
 x114_v3_t0 one_v3 1.0
 x114_v3_t0 teammax_t0 1.0
 x114_v3_t0 teammin_t0 -1.0
 x114_v3_t0 slots_t0 -1.0
 x114_v3_t0 window_x114 1.0
 x114_v3_t0 bottleneck_x114 0.4027019415413883
 x115_v3_t0 obj 0.15676709916376405
 x115_v3_t0 one_v3 1.0
 x115_v3_t0 teammax_t0 1.0
 x115_v3_t0 teammin_t0 -1.0
 x115_v3_t0 slots_t0 -1.0
 x115_v3_t0 window_x115 1.0
 x115_v3_t0 bottleneck_x115 0.4027019415413883
 x116_v3_t0 obj 0.4156417774088787
 x116_v3_t0 one_v3 1.0
 x116_v3_t0 teammax_t0 1.0
 x116_v3_t0 teammin_t0 -1.0
 x116_v3_t0 slots_t0 -1.0
 x116_v3_t0 window_x116 1.0
 x116_v3_t0 bottleneck_x116 0.44543425069939885
 x117_v3_t0 obj 0.15676709916376405
 x117_v3_t0 one_v3 1.0
 x117_v3_t0 teammax_t0 1.0
 x117_v3_t0 teammin_t0 -1.0
 x117_v3_t0 slots_t0 -1.0
 x117_v3_t0 window_x117 1.0
 x117_v3_t0 bottleneck_x117 0.4027019415413883
 x118_v3_t0 obj 0.09908147597892933
 x118_v3_t0 one_v3 1.0
 x118_v3_t0 teammax_t0 1.0
 x118_v3_t0 teammin_t0 -1.0
 x118_v3_t0 slots_t0 -1.0
 x118_v3_t0 window_x118 1.0
 x118_v3_t0 bottleneck_x118 0.6291539764081101
 x119_v4_t0 obj 0.2083556039662299
 x119_v4_t0 one_v4 1.0
 x119_v4_t0 teammax_t0 1.0
 x119_v4_t0 teammin_t0 -1.0
 x119_v4_t0 slots_t0 -1.0
 x119_v4_t0 window_x119 1.0
 x119_v4_t0 bottleneck_x119 0.8831599113480131
 x120_v4_t0 obj 0.20927775757130612
 x120_v4_t0 one_v4 1.0
 x120_v4_t0 teammax_t0 1.0
 x120_v4_t0 teammin_t0 -1.0
 x120_v4_t0 slots_t0 -1.0
 x120_v4_t0 window_x120 1.0
 x120_v4_t0 bottleneck_x120 0.8920971159245256
 x121_v4_t0 obj 0.20927775757130612
 x121_v4_t0 one_v4 1.0
 x121_v4_t0 teammax_t0 1.0
 x121_v4_t0 teammin_t0 -1.0
 x121_v4_t0 slots_t0 -1.0
 x121_v4_t0 window_x121 1.0
 x121_v4_t0 bottleneck_x121 0.8920971159245256
 x122_v4_t0 obj 0.24787326455879727
 x122_v4_t0 one_v4 1.0
 x122_v4_t0 teammax_t0 1.0
 x122_v4_t0 teammin_t0 -1.0
 x122_v4_t0 slots_t0 -1.0
 x122_v4_t0 window_x122 1.0
 x122_v4_t0 bottleneck_x122 0.8404859521206277
 x123_v4_t0 obj 0.3395214442242492
 x123_v4_t0 one_v4 1.0
 x123_v4_t0 teammax_t0 1.0
 x123_v4_t0 teammin_t0 -1.0
 x123_v4_t0 slots_t0 -1.0
 x123_v4_t0 window_x123 1.0
 x123_v4_t0 bottleneck_x123 0.7775428742605025
 x124_v5_t0 obj 0.046448827508641266
 x124_v5_t0 one_v5 1.0
 x124_v5_t0 teammax_t0 1.0
 x124_v5_t0 teammin_t0 -1.0
 x124_v5_t0 slots_t0 -1.0
 x124_v5_t0 window_x124 1.0
 x124_v5_t0 bottleneck_x124 0.6150380841527089
 x125_v5_t0 obj 0.0464988926454754
 x125_v5_t0 one_v5 1.0
 x125_v5_t0 teammax_t0 1.0
 x125_v5_t0 teammin_t0 -1.0
 x125_v5_t0 slots_t0 -1.0
 x125_v5_t0 window_x125 1.0
 x125_v5_t0 bottleneck_x125 0.616606421390161
 x126_v5_t0 obj 0.0464988926454754
 x126_v5_t0 one_v5 1.0
 x126_v5_t0 teammax_t0 1.0
 x126_v5_t0 teammin_t0 -1.0
 x126_v5_t0 slots_t0 -1.0
 x126_v5_t0 window_x126 1.0
 x126_v5_t0 bottleneck_x126 0.616606421390161
 x127_v5_t0 obj 0.04674130332020956
 x127_v5_t0 one_v5 1.0
 x127_v5_t0 teammax_t0 1.0
 x127_v5_t0 teammin_t0 -1.0
 x127_v5_t0 slots_t0 -1.0
 x127_v5_t0 window_x127 1.0
 x127_v5_t0 bottleneck_x127 0.6224793331777646
 x128_v5_t0 obj 0.04678126716177681
 x128_v5_t0 one_v5 1.0
 x128_v5_t0 teammax_t0 1.0
 x128_v5_t0 teammin_t0 -1.0
 x128_v5_t0 slots_t0 -1.0
 x128_v5_t0 window_x128 1.0
 x128_v5_t0 bottleneck_x128 0.6234349572760466
 x129_v6_t0 obj 0.017092361243775115
 x129_v6_t0 one_v6 1.0
 x129_v6_t0 teammax_t0 1.0
 x129_v6_t0 teammin_t0 -1.0
 x129_v6_t0 slots_t0 -1.0
 x129_v6_t0 window_x129 1.0
 x129_v6_t0 bottleneck_x129 0.13201495760156304
 x130_v6_t0 obj 0.017092361243775115
 x130_v6_t0 one_v6 1.0
 x130_v6_t0 teammax_t0 1.0
 x130_v6_t0 teammin_t0 -1.0
 x130_v6_t0 slots_t0 -1.0
 x130_v6_t0 window_x130 1.0
 x130_v6_t0 bottleneck_x130 0.13201495760156304
 x131_v6_t0 obj 0.017092361243775115
 x131_v6_t0 one_v6 1.0
 x131_v6_t0 teammax_t0 1.0
 x131_v6_t0 teammin_t0 -1.0
 x131_v6_t0 slots_t0 -1.0
 x131_v6_t0 window_x131 1.0
 x131_v6_t0 bottleneck_x131 0.13201495760156304
 x132_v6_t0 obj 0.017092361243775115
 x132_v6_t0 one_v6 1.0
 x132_v6_t0 teammax_t0 1.0
 x132_v6_t0 teammin_t0 -1.0
 x132_v6_t0 slots_t0 -1.0
 x132_v6_t0 window_x132 1.0
 x132_v6_t0 bottleneck_x132 0.13201495760156304
 x133_v6_t0 obj 0.017092361243775115
 x133_v6_t0 one_v6 1.0
 x133_v6_t0 teammax_t0 1.0
 x133_v6_t0 teammin_t0 -1.0
 x133_v6_t0 slots_t0 -1.0
 x133_v6_t0 window_x133 1.0
 x133_v6_t0 bottleneck_x133 0.13201495760156304
 x134_v7_t0 obj 0.09073397483632885
 x134_v7_t0 one_v7 1.0
 x134_v7_t0 teammax_t0 1.0
 x134_v7_t0 teammin_t0 -1.0
 x134_v7_t0 slots_t0 -1.0
 x134_v7_t0 window_x134 1.0
 x134_v7_t0 bottleneck_x134 0.8295752670341655
 x135_v7_t0 obj 0.0912275982366933
 x135_v7_t0 one_v7 1.0
 x135_v7_t0 teammax_t0 1.0
 x135_v7_t0 teammin_t0 -1.0
 x135_v7_t0 slots_t0 -1.0
 x135_v7_t0 window_x135 1.0
 x135_v7_t0 bottleneck_x135 0.838512471610678
 x136_v7_t0 obj 0.0912275982366933
 x136_v7_t0 one_v7 1.0
 x136_v7_t0 teammax_t0 1.0
 x136_v7_t0 teammin_t0 -1.0
 x136_v7_t0 slots_t0 -1.0
 x136_v7_t0 window_x136 1.0
 x136_v7_t0 bottleneck_x136 0.838512471610678
 x137_v7_t0 obj 0.1118875460947032
 x137_v7_t0 one_v7 1.0
 x137_v7_t0 teammax_t0 1.0
 x137_v7_t0 teammin_t0 -1.0
 x137_v7_t0 slots_t0 -1.0
 x137_v7_t0 window_x137 1.0
 x137_v7_t0 bottleneck_x137 0.7869013078067802
 x138_v7_t0 obj 0.1328208532391104
 x138_v7_t0 one_v7 1.0
 x138_v7_t0 teammax_t0 1.0
 x138_v7_t0 teammin_t0 -1.0
 x138_v7_t0 slots_t0 -1.0
 x138_v7_t0 window_x138 1.0
 x138_v7_t0 bottleneck_x138 0.734491595656017
 x139_v0_t1 obj 0.21877918638727042
 x139_v0_t1 one_v0 1.0
 x139_v0_t1 teammax_t1 1.0
 x139_v0_t1 teammin_t1 -1.0
 x139_v0_t1 slots_t1 -1.0
 x139_v0_t1 window_x139 1.0
 x139_v0_t1 bottleneck_x139 0.745559411633201
 x140_v0_t1 obj 0.22319827917567905
 x140_v0_t1 one_v0 1.0
 x140_v0_t1 teammax_t1 1.0
 x140_v0_t1 teammin_t1 -1.0
 x140_v0_t1 slots_t1 -1.0
 x140_v0_t1 window_x140 1.0
 x140_v0_t1 bottleneck_x140 0.746211644271812
 x141_v0_t1 obj 0.22329023349494076
 x141_v0_t1 one_v0 1.0
 x141_v0_t1 teammax_t1 1.0
 x141_v0_t1 teammin_t1 -1.0
 x141_v0_t1 slots_t1 -1.0
 x141_v0_t1 window_x141 1.0
 x141_v0_t1 bottleneck_x141 0.7462075480578821
 x142_v0_t1 obj 0.21772479221180369
 x142_v0_t1 one_v0 1.0
 x142_v0_t1 teammax_t1 1.0
 x142_v0_t1 teammin_t1 -1.0
 x142_v0_t1 slots_t1 -1.0
 x142_v0_t1 window_x142 1.0
 x142_v0_t1 bottleneck_x142 0.7629392225976847
 x143_v0_t1 obj 0.22214388500021232
 x143_v0_t1 one_v0 1.0
 x143_v0_t1 teammax_t1 1.0
 x143_v0_t1 teammin_t1 -1.0
 x143_v0_t1 slots_t1 -1.0
 x143_v0_t1 window_x143 1.0
 x143_v0_t1 bottleneck_x143 0.7635914552362956
 x144_v1_t1 obj 0.23412264633330535
 x144_v1_t1 one_v1 1.0
 x144_v1_t1 teammax_t1 1.0
 x144_v1_t1 teammin_t1 -1.0
 x144_v1_t1 slots_t1 -1.0
 x144_v1_t1 window_x144 1.0
 x144_v1_t1 bottleneck_x144 0.4514851772565019
 x145_v1_t1 obj 0.17328422615076902
 x145_v1_t1 one_v1 1.0
 x145_v1_t1 teammax_t1 1.0
 x145_v1_t1 teammin_t1 -1.0
 x145_v1_t1 slots_t1 -1.0
 x145_v1_t1 window_x145 1.0
 x145_v1_t1 bottleneck_x145 0.5613171826745414
 x146_v1_t1 obj 0.2401831164431229
 x146_v1_t1 one_v1 1.0
 x146_v1_t1 teammax_t1 1.0
 x146_v1_t1 teammin_t1 -1.0
 x146_v1_t1 slots_t1 -1.0
 x146_v1_t1 window_x146 1.0
 x146_v1_t1 bottleneck_x146 0.45213740989511275
 x147_v1_t1 obj 0.24030922522382464
 x147_v1_t1 one_v1 1.0
 x147_v1_t1 teammax_t1 1.0
 x147_v1_t1 teammin_t1 -1.0
 x147_v1_t1 slots_t1 -1.0
 x147_v1_t1 window_x147 1.0
 x147_v1_t1 bottleneck_x147 0.4521333136811831
 x148_v1_t1 obj 0.17333008761355093
 x148_v1_t1 one_v1 1.0
 x148_v1_t1 teammax_t1 1.0
 x148_v1_t1 teammin_t1 -1.0
 x148_v1_t1 slots_t1 -1.0
 x148_v1_t1 window_x148 1.0
 x148_v1_t1 bottleneck_x148 0.5655583378218823
 x149_v2_t1 obj 0.22487092361981914
 x149_v2_t1 one_v2 1.0
 x149_v2_t1 teammax_t1 1.0
 x149_v2_t1 teammin_t1 -1.0
 x149_v2_t1 slots_t1 -1.0
 x149_v2_t1 window_x149 1.0
 x149_v2_t1 bottleneck_x149 0.7157770125135793
 x150_v2_t1 obj 0.22473282040065043
 x150_v2_t1 one_v2 1.0
 x150_v2_t1 teammax_t1 1.0
 x150_v2_t1 teammin_t1 -1.0
 x150_v2_t1 slots_t1 -1.0
 x150_v2_t1 window_x150 1.0
 x150_v2_t1 bottleneck_x150 0.7161109508689846
 x151_v2_t1 obj 0.2253218814969976
 x151_v2_t1 one_v2 1.0
 x151_v2_t1 teammax_t1 1.0
 x151_v2_t1 teammin_t1 -1.0
 x151_v2_t1 slots_t1 -1.0
 x151_v2_t1 window_x151 1.0
 x151_v2_t1 bottleneck_x151 0.7171300379859494
 x152_v2_t1 obj 0.2291705814680005
 x152_v2_t1 one_v2 1.0
 x152_v2_t1 teammax_t1 1.0
 x152_v2_t1 teammin_t1 -1.0
 x152_v2_t1 slots_t1 -1.0
 x152_v2_t1 window_x152 1.0
 x152_v2_t1 bottleneck_x152 0.7164292451521902
 x153_v2_t1 obj 0.2290324782488318
 x153_v2_t1 one_v2 1.0
 x153_v2_t1 teammax_t1 1.0
 x153_v2_t1 teammin_t1 -1.0
 x153_v2_t1 slots_t1 -1.0
 x153_v2_t1 window_x153 1.0
 x153_v2_t1 bottleneck_x153 0.7167631835075955
 x154_v3_t1 obj 0.26485247427800174
 x154_v3_t1 one_v3 1.0
 x154_v3_t1 teammax_t1 1.0
 x154_v3_t1 teammin_t1 -1.0
 x154_v3_t1 slots_t1 -1.0
 x154_v3_t1 window_x154 1.0
 x154_v3_t1 bottleneck_x154 0.382838615829402
 x155_v3_t1 obj 0.26485247427800174
 x155_v3_t1 one_v3 1.0
 x155_v3_t1 teammax_t1 1.0
 x155_v3_t1 teammin_t1 -1.0
 x155_v3_t1 slots_t1 -1.0
 x155_v3_t1 window_x155 1.0
 x155_v3_t1 bottleneck_x155 0.382838615829402
 x156_v3_t1 obj 0.26485247427800174
 x156_v3_t1 one_v3 1.0
 x156_v3_t1 teammax_t1 1.0
 x156_v3_t1 teammin_t1 -1.0
 x156_v3_t1 slots_t1 -1.0
 x156_v3_t1 window_x156 1.0
 x156_v3_t1 bottleneck_x156 0.382838615829402
 x157_v3_t1 obj 0.26485247427800174
 x157_v3_t1 one_v3 1.0
 x157_v3_t1 teammax_t1 1.0
 x157_v3_t1 teammin_t1 -1.0
 x157_v3_t1 slots_t1 -1.0
 x157_v3_t1 window_x157 1.0
 x157_v3_t1 bottleneck_x157 0.382838615829402
 x158_v3_t1 obj 0.26485247427800174
 x158_v3_t1 one_v3 1.0
 x158_v3_t1 teammax_t1 1.0
 x158_v3_t1 teammin_t1 -1.0
 x158_v3_t1 slots_t1 -1.0
 x158_v3_t1 window_x158 1.0
 x158_v3_t1 bottleneck_x158 0.382838615829402
 x159_v4_t1 obj 0.36575725885030075
 x159_v4_t1 one_v4 1.0
 x159_v4_t1 teammax_t1 1.0
 x159_v4_t1 teammin_t1 -1.0
 x159_v4_t1 slots_t1 -1.0
 x159_v4_t1 window_x159 1.0
 x159_v4_t1 bottleneck_x159 0.6460991339456974
 x160_v4_t1 obj 0.3727501089770131
 x160_v4_t1 one_v4 1.0
 x160_v4_t1 teammax_t1 1.0
 x160_v4_t1 teammin_t1 -1.0
 x160_v4_t1 slots_t1 -1.0
 x160_v4_t1 window_x160 1.0
 x160_v4_t1 bottleneck_x160 0.6467513665843083
 x161_v4_t1 obj 0.3728956191085923
 x161_v4_t1 one_v4 1.0
 x161_v4_t1 teammax_t1 1.0
 x161_v4_t1 teammin_t1 -1.0
 x161_v4_t1 slots_t1 -1.0
 x161_v4_t1 window_x161 1.0
 x161_v4_t1 bottleneck_x161 0.6467472703703787
 x162_v4_t1 obj 0.36575725885030075
 x162_v4_t1 one_v4 1.0
 x162_v4_t1 teammax_t1 1.0
 x162_v4_t1 teammin_t1 -1.0
 x162_v4_t1 slots_t1 -1.0
 x162_v4_t1 window_x162 1.0
 x162_v4_t1 bottleneck_x162 0.6460991339456974
 x163_v4_t1 obj 0.3727501089770131
 x163_v4_t1 one_v4 1.0
 x163_v4_t1 teammax_t1 1.0
 x163_v4_t1 teammin_t1 -1.0
 x163_v4_t1 slots_t1 -1.0
 x163_v4_t1 window_x163 1.0
 x163_v4_t1 bottleneck_x163 0.6467513665843083
 x164_v5_t1 obj 0.13192508094291353
 x164_v5_t1 one_v5 1.0
 x164_v5_t1 teammax_t1 1.0
 x164_v5_t1 teammin_t1 -1.0
 x164_v5_t1 slots_t1 -1.0
 x164_v5_t1 window_x164 1.0
 x164_v5_t1 bottleneck_x164 0.14210718925961455
 x165_v5_t1 obj 0.13192508094291353
 x165_v5_t1 one_v5 1.0
 x165_v5_t1 teammax_t1 1.0
 x165_v5_t1 teammin_t1 -1.0
 x165_v5_t1 slots_t1 -1.0
 x165_v5_t1 window_x165 1.0
 x165_v5_t1 bottleneck_x165 0.14210718925961455
 x166_v5_t1 obj 0.24879024657583343
 x166_v5_t1 one_v5 1.0
 x166_v5_t1 teammax_t1 1.0
 x166_v5_t1 teammin_t1 -1.0
 x166_v5_t1 slots_t1 -1.0
 x166_v5_t1 window_x166 1.0
 x166_v5_t1 bottleneck_x166 0.29946232027741665
 x167_v5_t1 obj 0.251410808442283
 x167_v5_t1 one_v5 1.0
 x167_v5_t1 teammax_t1 1.0
 x167_v5_t1 teammin_t1 -1.0
 x167_v5_t1 slots_t1 -1.0
 x167_v5_t1 window_x167 1.0
 x167_v5_t1 bottleneck_x167 0.30198470136006245
 x168_v5_t1 obj 0.299067958232039
 x168_v5_t1 one_v5 1.0
 x168_v5_t1 teammax_t1 1.0
 x168_v5_t1 teammin_t1 -1.0
 x168_v5_t1 slots_t1 -1.0
 x168_v5_t1 window_x168 1.0
 x168_v5_t1 bottleneck_x168 0.37151621223520515
 x169_v6_t1 obj 0.6373483466700962
 x169_v6_t1 one_v6 1.0
 x169_v6_t1 teammax_t1 1.0
 x169_v6_t1 teammin_t1 -1.0
 x169_v6_t1 slots_t1 -1.0
 x169_v6_t1 window_x169 1.0
 x169_v6_t1 bottleneck_x169 0.6016172932313948
 x170_v6_t1 obj 0.6418614627093226
 x170_v6_t1 one_v6 1.0
 x170_v6_t1 teammax_t1 1.0
 x170_v6_t1 teammin_t1 -1.0
 x170_v6_t1 slots_t1 -1.0
 x170_v6_t1 window_x170 1.0
 x170_v6_t1 bottleneck_x170 0.6022695258700057
 x171_v6_t1 obj 0.6419553735034617
 x171_v6_t1 one_v6 1.0
 x171_v6_t1 teammax_t1 1.0
 x171_v6_t1 teammin_t1 -1.0
 x171_v6_t1 slots_t1 -1.0
 x171_v6_t1 window_x171 1.0
 x171_v6_t1 bottleneck_x171 0.602265429656076
 x172_v6_t1 obj 0.6373483466700962
 x172_v6_t1 one_v6 1.0
 x172_v6_t1 teammax_t1 1.0
 x172_v6_t1 teammin_t1 -1.0
 x172_v6_t1 slots_t1 -1.0
 x172_v6_t1 window_x172 1.0
 x172_v6_t1 bottleneck_x172 0.6016172932313948
 x173_v6_t1 obj 0.6373483466700962
 x173_v6_t1 one_v6 1.0
 x173_v6_t1 teammax_t1 1.0
 x173_v6_t1 teammin_t1 -1.0
 x173_v6_t1 slots_t1 -1.0
 x173_v6_t1 window_x173 1.0
 x173_v6_t1 bottleneck_x173 0.6016172932313948
 x174_v7_t1 obj 0.17499015480368454
 x174_v7_t1 one_v7 1.0
 x174_v7_t1 teammax_t1 1.0
 x174_v7_t1 teammin_t1 -1.0
 x174_v7_t1 slots_t1 -1.0
 x174_v7_t1 window_x174 1.0
 x174_v7_t1 bottleneck_x174 0.5925144896318499
 x175_v7_t1 obj 0.17873338634210129
 x175_v7_t1 one_v7 1.0
 x175_v7_t1 teammax_t1 1.0
 x175_v7_t1 teammin_t1 -1.0
 x175_v7_t1 slots_t1 -1.0
 x175_v7_t1 window_x175 1.0
 x175_v7_t1 bottleneck_x175 0.5931667222704607
 x176_v7_t1 obj 0.17881127705959357
 x176_v7_t1 one_v7 1.0
 x176_v7_t1 teammax_t1 1.0
 x176_v7_t1 teammin_t1 -1.0
 x176_v7_t1 slots_t1 -1.0
 x176_v7_t1 window_x176 1.0
 x176_v7_t1 bottleneck_x176 0.5931626260565311
 x177_v7_t1 obj 0.18584506359891292
 x177_v7_t1 one_v7 1.0
 x177_v7_t1 teammax_t1 1.0
 x177_v7_t1 teammin_t1 -1.0
 x177_v7_t1 slots_t1 -1.0
 x177_v7_t1 window_x177 1.0
 x177_v7_t1 bottleneck_x177 0.6136480380532896
 x178_v7_t1 obj 0.17923722524875874
 x178_v7_t1 one_v7 1.0
 x178_v7_t1 teammax_t1 1.0
 x178_v7_t1 teammin_t1 -1.0
 x178_v7_t1 slots_t1 -1.0
 x178_v7_t1 window_x178 1.0
 x178_v7_t1 bottleneck_x178 0.6523855784084639
 x179_v0_t2 obj 0.09986720361534532
 x179_v0_t2 one_v0 1.0
 x179_v0_t2 teammax_t2 1.0
 x179_v0_t2 teammin_t2 -1.0
 x179_v0_t2 slots_t2 -1.0
 x179_v0_t2 window_x179 1.0
 x179_v0_t2 bottleneck_x179 0.7562706159313252
 x180_v0_t2 obj 0.10316727403855284
 x180_v0_t2 one_v0 1.0
 x180_v0_t2 teammax_t2 1.0
 x180_v0_t2 teammin_t2 -1.0
 x180_v0_t2 slots_t2 -1.0
 x180_v0_t2 window_x180 1.0
 x180_v0_t2 bottleneck_x180 0.7909532030799606
 x181_v0_t2 obj 0.10075522499177852
 x181_v0_t2 one_v0 1.0
 x181_v0_t2 teammax_t2 1.0
 x181_v0_t2 teammin_t2 -1.0
 x181_v0_t2 slots_t2 -1.0
 x181_v0_t2 window_x181 1.0
 x181_v0_t2 bottleneck_x181 0.7670741498139765
 x182_v0_t2 obj 0.10075522499177852
 x182_v0_t2 one_v0 1.0
 x182_v0_t2 teammax_t2 1.0
 x182_v0_t2 teammin_t2 -1.0
 x182_v0_t2 slots_t2 -1.0
 x182_v0_t2 window_x182 1.0
 x182_v0_t2 bottleneck_x182 0.7670741498139765
 x183_v0_t2 obj 0.09912545727708136
 x183_v0_t2 one_v0 1.0
 x183_v0_t2 teammax_t2 1.0
 x183_v0_t2 teammin_t2 -1.0
 x183_v0_t2 slots_t2 -1.0
 x183_v0_t2 window_x183 1.0
 x183_v0_t2 bottleneck_x183 0.7667510030960313
 x184_v1_t2 obj 0.020551483365163617
 x184_v1_t2 one_v1 1.0
 x184_v1_t2 teammax_t2 1.0
 x184_v1_t2 teammin_t2 -1.0
 x184_v1_t2 slots_t2 -1.0
 x184_v1_t2 window_x184 1.0
 x184_v1_t2 bottleneck_x184 0.14773307769018798
 x185_v1_t2 obj 0.020224746226697538
 x185_v1_t2 one_v1 1.0
 x185_v1_t2 teammax_t2 1.0
 x185_v1_t2 teammin_t2 -1.0
 x185_v1_t2 slots_t2 -1.0
 x185_v1_t2 window_x185 1.0
 x185_v1_t2 bottleneck_x185 0.1553471080533777
 x186_v1_t2 obj 0.021069180425480494
 x186_v1_t2 one_v1 1.0
 x186_v1_t2 teammax_t2 1.0
 x186_v1_t2 teammin_t2 -1.0
 x186_v1_t2 slots_t2 -1.0
 x186_v1_t2 window_x186 1.0
 x186_v1_t2 bottleneck_x186 0.16104410442272166
 x187_v1_t2 obj 0.0208359136221562
 x187_v1_t2 one_v1 1.0
 x187_v1_t2 teammax_t2 1.0
 x187_v1_t2 teammin_t2 -1.0
 x187_v1_t2 slots_t2 -1.0
 x187_v1_t2 window_x187 1.0
 x187_v1_t2 bottleneck_x187 0.1623491508140959
 x188_v1_t2 obj 0.0208359136221562
 x188_v1_t2 one_v1 1.0
 x188_v1_t2 teammax_t2 1.0
 x188_v1_t2 teammin_t2 -1.0
 x188_v1_t2 slots_t2 -1.0
 x188_v1_t2 window_x188 1.0
 x188_v1_t2 bottleneck_x188 0.1623491508140959
 x189_v2_t2 obj 0.11337253116234286
 x189_v2_t2 one_v2 1.0
 x189_v2_t2 teammax_t2 1.0
 x189_v2_t2 teammin_t2 -1.0
 x189_v2_t2 slots_t2 -1.0
 x189_v2_t2 window_x189 1.0
 x189_v2_t2 bottleneck_x189 0.7456064042450636
 x190_v2_t2 obj 0.11337253116234286
 x190_v2_t2 one_v2 1.0
 x190_v2_t2 teammax_t2 1.0
 x190_v2_t2 teammin_t2 -1.0
 x190_v2_t2 slots_t2 -1.0
 x190_v2_t2 window_x190 1.0
 x190_v2_t2 bottleneck_x190 0.7456064042450636
 x191_v2_t2 obj 0.11337253116234286
 x191_v2_t2 one_v2 1.0
 x191_v2_t2 teammax_t2 1.0
 x191_v2_t2 teammin_t2 -1.0
 x191_v2_t2 slots_t2 -1.0
 x191_v2_t2 window_x191 1.0
 x191_v2_t2 bottleneck_x191 0.7456064042450636
 x192_v2_t2 obj 0.11337253116234286
 x192_v2_t2 one_v2 1.0
 x192_v2_t2 teammax_t2 1.0
 x192_v2_t2 teammin_t2 -1.0
 x192_v2_t2 slots_t2 -1.0
 x192_v2_t2 window_x192 1.0
 x192_v2_t2 bottleneck_x192 0.7456064042450636
 x193_v2_t2 obj 0.11337253116234286
 x193_v2_t2 one_v2 1.0
 x193_v2_t2 teammax_t2 1.0
 x193_v2_t2 teammin_t2 -1.0
 x193_v2_t2 slots_t2 -1.0
 x193_v2_t2 window_x193 1.0
 x193_v2_t2 bottleneck_x193 0.7456064042450636
 x194_v3_t2 obj 0.08214201372081477
 x194_v3_t2 one_v3 1.0
 x194_v3_t2 teammax_t2 1.0
 x194_v3_t2 teammin_t2 -1.0
 x194_v3_t2 slots_t2 -1.0
 x194_v3_t2 window_x194 1.0
 x194_v3_t2 bottleneck_x194 0.42553415848228643
 x195_v3_t2 obj 0.08214201372081477
 x195_v3_t2 one_v3 1.0
 x195_v3_t2 teammax_t2 1.0
 x195_v3_t2 teammin_t2 -1.0
 x195_v3_t2 slots_t2 -1.0
 x195_v3_t2 window_x195 1.0
 x195_v3_t2 bottleneck_x195 0.42553415848228643
 x196_v3_t2 obj 0.08214201372081477
 x196_v3_t2 one_v3 1.0
 x196_v3_t2 teammax_t2 1.0
 x196_v3_t2 teammin_t2 -1.0
 x196_v3_t2 slots_t2 -1.0
 x196_v3_t2 window_x196 1.0
 x196_v3_t2 bottleneck_x196 0.42553415848228643
 x197_v3_t2 obj 0.08214201372081477
 x197_v3_t2 one_v3 1.0
 x197_v3_t2 teammax_t2 1.0
 x197_v3_t2 teammin_t2 -1.0
 x197_v3_t2 slots_t2 -1.0
 x197_v3_t2 window_x197 1.0
 x197_v3_t2 bottleneck_x197 0.42553415848228643
 x198_v3_t2 obj 0.08214201372081477
 x198_v3_t2 one_v3 1.0
 x198_v3_t2 teammax_t2 1.0
 x198_v3_t2 teammin_t2 -1.0
 x198_v3_t2 slots_t2 -1.0
 x198_v3_t2 window_x198 1.0
 x198_v3_t2 bottleneck_x198 0.42553415848228643
 x199_v4_t2 obj 0.18683299708368414
 x199_v4_t2 one_v4 1.0
 x199_v4_t2 teammax_t2 1.0
 x199_v4_t2 teammin_t2 -1.0
 x199_v4_t2 slots_t2 -1.0
 x199_v4_t2 window_x199 1.0
 x199_v4_t2 bottleneck_x199 0.6793518057317794
 x200_v4_t2 obj 0.18683299708368414
 x200_v4_t2 one_v4 1.0
 x200_v4_t2 teammax_t2 1.0
 x200_v4_t2 teammin_t2 -1.0
 x200_v4_t2 slots_t2 -1.0
 x200_v4_t2 window_x200 1.0
 x200_v4_t2 bottleneck_x200 0.6793518057317794
 x201_v4_t2 obj 0.18917687701947677
 x201_v4_t2 one_v4 1.0
 x201_v4_t2 teammax_t2 1.0
 x201_v4_t2 teammin_t2 -1.0
 x201_v4_t2 slots_t2 -1.0
 x201_v4_t2 window_x201 1.0
 x201_v4_t2 bottleneck_x201 0.6897865723573272
 x202_v4_t2 obj 0.18917687701947677
 x202_v4_t2 one_v4 1.0
 x202_v4_t2 teammax_t2 1.0
 x202_v4_t2 teammin_t2 -1.0
 x202_v4_t2 slots_t2 -1.0
 x202_v4_t2 window_x202 1.0
 x202_v4_t2 bottleneck_x202 0.6897865723573272
 x203_v4_t2 obj 0.18917687701947677
 x203_v4_t2 one_v4 1.0
 x203_v4_t2 teammax_t2 1.0
 x203_v4_t2 teammin_t2 -1.0
 x203_v4_t2 slots_t2 -1.0
 x203_v4_t2 window_x203 1.0
 x203_v4_t2 bottleneck_x203 0.6897865723573272
 x204_v5_t2 obj 0.025175041738634295
 x204_v5_t2 one_v5 1.0
 x204_v5_t2 teammax_t2 1.0
 x204_v5_t2 teammin_t2 -1.0
 x204_v5_t2 slots_t2 -1.0
 x204_v5_t2 window_x204 1.0
 x204_v5_t2 bottleneck_x204 0.4197145250145336
 x205_v5_t2 obj 0.02522510687546843
 x205_v5_t2 one_v5 1.0
 x205_v5_t2 teammax_t2 1.0
 x205_v5_t2 teammin_t2 -1.0
 x205_v5_t2 slots_t2 -1.0
 x205_v5_t2 window_x205 1.0
 x205_v5_t2 bottleneck_x205 0.42128286225198575
 x206_v5_t2 obj 0.02522510687546842
 x206_v5_t2 one_v5 1.0
 x206_v5_t2 teammax_t2 1.0
 x206_v5_t2 teammin_t2 -1.0
 x206_v5_t2 slots_t2 -1.0
 x206_v5_t2 window_x206 1.0
 x206_v5_t2 bottleneck_x206 0.42128286225198575
 x207_v5_t2 obj 0.025849265802769437
 x207_v5_t2 one_v5 1.0
 x207_v5_t2 teammax_t2 1.0
 x207_v5_t2 teammin_t2 -1.0
 x207_v5_t2 slots_t2 -1.0
 x207_v5_t2 window_x207 1.0
 x207_v5_t2 bottleneck_x207 0.42337401365807964
 x208_v5_t2 obj 0.025383604967370757
 x208_v5_t2 one_v5 1.0
 x208_v5_t2 teammax_t2 1.0
 x208_v5_t2 teammin_t2 -1.0
 x208_v5_t2 slots_t2 -1.0
 x208_v5_t2 window_x208 1.0
 x208_v5_t2 bottleneck_x208 0.4250406720841651
 x209_v6_t2 obj 0.1598720449825687
 x209_v6_t2 one_v6 1.0
 x209_v6_t2 teammax_t2 1.0
 x209_v6_t2 teammin_t2 -1.0
 x209_v6_t2 slots_t2 -1.0
 x209_v6_t2 window_x209 1.0
 x209_v6_t2 bottleneck_x209 0.6762177734232461
 x210_v6_t2 obj 0.5192766063990659
 x210_v6_t2 one_v6 1.0
 x210_v6_t2 teammax_t2 1.0
 x210_v6_t2 teammin_t2 -1.0
 x210_v6_t2 slots_t2 -1.0
 x210_v6_t2 window_x210 1.0
 x210_v6_t2 bottleneck_x210 0.6470110846781546
 x211_v6_t2 obj 0.16040548215766784
 x211_v6_t2 one_v6 1.0
 x211_v6_t2 teammax_t2 1.0
 x211_v6_t2 teammin_t2 -1.0
 x211_v6_t2 slots_t2 -1.0
 x211_v6_t2 window_x211 1.0
 x211_v6_t2 bottleneck_x211 0.6871892156632856
 x212_v6_t2 obj 0.16040548215766784
 x212_v6_t2 one_v6 1.0
 x212_v6_t2 teammax_t2 1.0
 x212_v6_t2 teammin_t2 -1.0
 x212_v6_t2 slots_t2 -1.0
 x212_v6_t2 window_x212 1.0
 x212_v6_t2 bottleneck_x212 0.6871892156632856
 x213_v6_t2 obj 0.5199237649500714
 x213_v6_t2 one_v6 1.0
 x213_v6_t2 teammax_t2 1.0
 x213_v6_t2 teammin_t2 -1.0
 x213_v6_t2 slots_t2 -1.0
 x213_v6_t2 window_x213 1.0
 x213_v6_t2 bottleneck_x213 0.6561394924060036
 x214_v7_t2 obj 0.13310828944620867
 x214_v7_t2 one_v7 1.0
 x214_v7_t2 teammax_t2 1.0
 x214_v7_t2 teammin_t2 -1.0
 x214_v7_t2 slots_t2 -1.0
 x214_v7_t2 window_x214 1.0
 x214_v7_t2 bottleneck_x214 0.5511196617842432
 x215_v7_t2 obj 0.13310828944620867
 x215_v7_t2 one_v7 1.0
 x215_v7_t2 teammax_t2 1.0
 x215_v7_t2 teammin_t2 -1.0
 x215_v7_t2 slots_t2 -1.0
 x215_v7_t2 window_x215 1.0
 x215_v7_t2 bottleneck_x215 0.5511196617842432
 x216_v7_t2 obj 0.07897128291981666
 x216_v7_t2 one_v7 1.0
 x216_v7_t2 teammax_t2 1.0
 x216_v7_t2 teammin_t2 -1.0
 x216_v7_t2 slots_t2 -1.0
 x216_v7_t2 window_x216 1.0
 x216_v7_t2 bottleneck_x216 0.6292046249716811
 x217_v7_t2 obj 0.07897128291981666
 x217_v7_t2 one_v7 1.0
 x217_v7_t2 teammax_t2 1.0
 x217_v7_t2 teammin_t2 -1.0
 x217_v7_t2 slots_t2 -1.0
 x217_v7_t2 window_x217 1.0
 x217_v7_t2 bottleneck_x217 0.6292046249716811
 x218_v7_t2 obj 0.07897128291981666
 x218_v7_t2 one_v7 1.0
 x218_v7_t2 teammax_t2 1.0
 x218_v7_t2 teammin_t2 -1.0
 x218_v7_t2 slots_t2 -1.0
 x218_v7_t2 window_x218 1.0
 x218_v7_t2 bottleneck_x218 0.6292046249716811
 y0 obj -2.5
 y0 teammax_t0 -8.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -8.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -5.0
 y2 teammax_t2 -8.0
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
 tot_t0_0 window_x99 -1.0
 tot_t0_0 window_x100 -1.0
 tot_t0_0 window_x101 -1.0
 tot_t0_0 window_x102 -1.0
 tot_t0_0 window_x103 -1.0
 tot_t0_0 window_x104 -1.0
 tot_t0_0 window_x105 -1.0
 tot_t0_0 window_x106 -1.0
 tot_t0_0 window_x107 -1.0
 tot_t0_0 window_x108 -1.0
 tot_t0_0 window_x109 -1.0
 tot_t0_0 window_x110 -1.0
 tot_t0_0 window_x111 -1.0
 tot_t0_0 window_x112 -1.0
 tot_t0_0 window_x113 -1.0
 tot_t0_0 window_x114 -1.0
 tot_t0_0 window_x115 -1.0
 tot_t0_0 window_x116 -1.0
 tot_t0_0 window_x117 -1.0
 tot_t0_0 window_x118 -1.0
 tot_t0_0 window_x119 -1.0
 tot_t0_0 window_x120 -1.0
 tot_t0_0 window_x121 -1.0
 tot_t0_0 window_x122 -1.0
 tot_t0_0 window_x123 -1.0
 tot_t0_0 window_x124 -1.0
 tot_t0_0 window_x125 -1.0
 tot_t0_0 window_x126 -1.0
 tot_t0_0 window_x127 -1.0
 tot_t0_0 window_x128 -1.0
 tot_t0_0 window_x129 -1.0
 tot_t0_0 window_x130 -1.0
 tot_t0_0 window_x131 -1.0
 tot_t0_0 window_x132 -1.0
 tot_t0_0 window_x133 -1.0
 tot_t0_0 window_x134 -1.0
 tot_t0_0 window_x135 -1.0
 tot_t0_0 window_x136 -1.0
 tot_t0_0 window_x137 -1.0
 tot_t0_0 window_x138 -1.0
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
 tot_t1_0 window_x33 -1.0
 tot_t1_0 window_x34 -1.0
 tot_t1_0 window_x35 -1.0
 tot_t1_0 window_x36 -1.0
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
 tot_t1_0 window_x139 -1.0
 tot_t1_0 window_x140 -1.0
 tot_t1_0 window_x141 -1.0
 tot_t1_0 window_x142 -1.0
 tot_t1_0 window_x143 -1.0
 tot_t1_0 window_x144 -1.0
 tot_t1_0 window_x145 -1.0
 tot_t1_0 window_x146 -1.0
 tot_t1_0 window_x147 -1.0
 tot_t1_0 window_x148 -1.0
 tot_t1_0 window_x149 -1.0
 tot_t1_0 window_x150 -1.0
 tot_t1_0 window_x151 -1.0
 tot_t1_0 window_x152 -1.0
 tot_t1_0 window_x153 -1.0
 tot_t1_0 window_x154 -1.0
 tot_t1_0 window_x155 -1.0
 tot_t1_0 window_x156 -1.0
 tot_t1_0 window_x157 -1.0
 tot_t1_0 window_x158 -1.0
 tot_t1_0 window_x159 -1.0
 tot_t1_0 window_x160 -1.0
 tot_t1_0 window_x161 -1.0
 tot_t1_0 window_x162 -1.0
 tot_t1_0 window_x163 -1.0
 tot_t1_0 window_x164 -1.0
 tot_t1_0 window_x165 -1.0
 tot_t1_0 window_x166 -1.0
 tot_t1_0 window_x167 -1.0
 tot_t1_0 window_x168 -1.0
 tot_t1_0 window_x169 -1.0
 tot_t1_0 window_x170 -1.0
 tot_t1_0 window_x171 -1.0
 tot_t1_0 window_x172 -1.0
 tot_t1_0 window_x173 -1.0
 tot_t1_0 window_x174 -1.0
 tot_t1_0 window_x175 -1.0
 tot_t1_0 window_x176 -1.0
 tot_t1_0 window_x177 -1.0
 tot_t1_0 window_x178 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
 tot_t2_0 window_x66 -1.0
 tot_t2_0 window_x67 -1.0
 tot_t2_0 window_x68 -1.0
 tot_t2_0 window_x69 -1.0
 tot_t2_0 window_x70 -1.0
 tot_t2_0 window_x71 -1.0
 tot_t2_0 window_x72 -1.0
 tot_t2_0 window_x73 -1.0
 tot_t2_0 window_x74 -1.0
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
 tot_t2_0 window_x217 -1.0
 tot_t2_0 window_x218 -1.0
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
 BV bnd x4_v1_t0
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v2_t0
 BV bnd x9_v3_t0
 BV bnd x10_v3_t0
 BV bnd x11_v3_t0
 BV bnd x12_v3_t0
 BV bnd x13_v3_t0
 BV bnd x14_v4_t0
 BV bnd x15_v4_t0
 BV bnd x16_v4_t0
 BV bnd x17_v4_t0
 BV bnd x18_v4_t0
 BV bnd x19_v4_t0
 BV bnd x20_v5_t0
 BV bnd x21_v5_t0
 BV bnd x22_v5_t0
 BV bnd x23_v5_t0
 BV bnd x24_v5_t0
 BV bnd x25_v6_t0
 BV bnd x26_v6_t0
 BV bnd x27_v6_t0
 BV bnd x28_v6_t0
 BV bnd x29_v7_t0
 BV bnd x30_v7_t0
 BV bnd x31_v7_t0
 BV bnd x32_v7_t0
 BV bnd x33_v0_t1
 BV bnd x34_v0_t1
 BV bnd x35_v0_t1
 BV bnd x36_v0_t1
 BV bnd x37_v1_t1
 BV bnd x38_v1_t1
 BV bnd x39_v1_t1
 BV bnd x40_v1_t1
 BV bnd x41_v1_t1
 BV bnd x42_v2_t1
 BV bnd x43_v3_t1
 BV bnd x44_v3_t1
 BV bnd x45_v3_t1
 BV bnd x46_v3_t1
 BV bnd x47_v4_t1
 BV bnd x48_v4_t1
 BV bnd x49_v4_t1
 BV bnd x50_v4_t1
 BV bnd x51_v4_t1
 BV bnd x52_v4_t1
 BV bnd x53_v5_t1
 BV bnd x54_v5_t1
 BV bnd x55_v5_t1
 BV bnd x56_v5_t1
 BV bnd x57_v6_t1
 BV bnd x58_v6_t1
 BV bnd x59_v6_t1
 BV bnd x60_v6_t1
 BV bnd x61_v6_t1
 BV bnd x62_v7_t1
 BV bnd x63_v7_t1
 BV bnd x64_v7_t1
 BV bnd x65_v7_t1
 BV bnd x66_v0_t2
 BV bnd x67_v0_t2
 BV bnd x68_v0_t2
 BV bnd x69_v0_t2
 BV bnd x70_v1_t2
 BV bnd x71_v1_t2
 BV bnd x72_v1_t2
 BV bnd x73_v1_t2
 BV bnd x74_v2_t2
 BV bnd x75_v3_t2
 BV bnd x76_v3_t2
 BV bnd x77_v3_t2
 BV bnd x78_v3_t2
 BV bnd x79_v4_t2
 BV bnd x80_v4_t2
 BV bnd x81_v4_t2
 BV bnd x82_v4_t2
 BV bnd x83_v4_t2
 BV bnd x84_v4_t2
 BV bnd x85_v5_t2
 BV bnd x86_v5_t2
 BV bnd x87_v5_t2
 BV bnd x88_v5_t2
 BV bnd x89_v5_t2
 BV bnd x90_v6_t2
 BV bnd x91_v6_t2
 BV bnd x92_v6_t2
 BV bnd x93_v6_t2
 BV bnd x94_v6_t2
 BV bnd x95_v7_t2
 BV bnd x96_v7_t2
 BV bnd x97_v7_t2
 BV bnd x98_v7_t2
 BV bnd x99_v0_t0
 BV bnd x100_v0_t0
 BV bnd x101_v0_t0
 BV bnd x102_v0_t0
 BV bnd x103_v0_t0
 BV bnd x104_v1_t0
 BV bnd x105_v1_t0
 BV bnd x106_v1_t0
 BV bnd x107_v1_t0
 BV bnd x108_v1_t0
 BV bnd x109_v2_t0
 BV bnd x110_v2_t0
 BV bnd x111_v2_t0
 BV bnd x112_v2_t0
 BV bnd x113_v2_t0
 BV bnd x114_v3_t0
 BV bnd x115_v3_t0
 BV bnd x116_v3_t0
 BV bnd x117_v3_t0
 BV bnd x118_v3_t0
 BV bnd x119_v4_t0
 BV bnd x120_v4_t0
 BV bnd x121_v4_t0
 BV bnd x122_v4_t0
 BV bnd x123_v4_t0
 BV bnd x124_v5_t0
 BV bnd x125_v5_t0
 BV bnd x126_v5_t0
 BV bnd x127_v5_t0
 BV bnd x128_v5_t0
 BV bnd x129_v6_t0
 BV bnd x130_v6_t0
 BV bnd x131_v6_t0
 BV bnd x132_v6_t0
 BV bnd x133_v6_t0
 BV bnd x134_v7_t0
 BV bnd x135_v7_t0
 BV bnd x136_v7_t0
 BV bnd x137_v7_t0
 BV bnd x138_v7_t0
 BV bnd x139_v0_t1
 BV bnd x140_v0_t1
 BV bnd x141_v0_t1
 BV bnd x142_v0_t1
 BV bnd x143_v0_t1
 BV bnd x144_v1_t1
 BV bnd x145_v1_t1
 BV bnd x146_v1_t1
 BV bnd x147_v1_t1
 BV bnd x148_v1_t1
 BV bnd x149_v2_t1
 BV bnd x150_v2_t1
 BV bnd x151_v2_t1
 BV bnd x152_v2_t1
 BV bnd x153_v2_t1
 BV bnd x154_v3_t1
 BV bnd x155_v3_t1
 BV bnd x156_v3_t1
 BV bnd x157_v3_t1
 BV bnd x158_v3_t1
 BV bnd x159_v4_t1
 BV bnd x160_v4_t1
 BV bnd x161_v4_t1
 BV bnd x162_v4_t1
 BV bnd x163_v4_t1
 BV bnd x164_v5_t1
 BV bnd x165_v5_t1
 BV bnd x166_v5_t1
 BV bnd x167_v5_t1
 BV bnd x168_v5_t1
 BV bnd x169_v6_t1
 BV bnd x170_v6_t1
 BV bnd x171_v6_t1
 BV bnd x172_v6_t1
 BV bnd x173_v6_t1
 BV bnd x174_v7_t1
 BV bnd x175_v7_t1
 BV bnd x176_v7_t1
 BV bnd x177_v7_t1
 BV bnd x178_v7_t1
 BV bnd x179_v0_t2
 BV bnd x180_v0_t2
 BV bnd x181_v0_t2
 BV bnd x182_v0_t2
 BV bnd x183_v0_t2
 BV bnd x184_v1_t2
 BV bnd x185_v1_t2
 BV bnd x186_v1_t2
 BV bnd x187_v1_t2
 BV bnd x188_v1_t2
 BV bnd x189_v2_t2
 BV bnd x190_v2_t2
 BV bnd x191_v2_t2
 BV bnd x192_v2_t2
 BV bnd x193_v2_t2
 BV bnd x194_v3_t2
 BV bnd x195_v3_t2
 BV bnd x196_v3_t2
 BV bnd x197_v3_t2
 BV bnd x198_v3_t2
 BV bnd x199_v4_t2
 BV bnd x200_v4_t2
 BV bnd x201_v4_t2
 BV bnd x202_v4_t2
 BV bnd x203_v4_t2
 BV bnd x204_v5_t2
 BV bnd x205_v5_t2
 BV bnd x206_v5_t2
 BV bnd x207_v5_t2
 BV bnd x208_v5_t2
 BV bnd x209_v6_t2
 BV bnd x210_v6_t2
 BV bnd x211_v6_t2
 BV bnd x212_v6_t2
 BV bnd x213_v6_t2
 BV bnd x214_v7_t2
 BV bnd x215_v7_t2
 BV bnd x216_v7_t2
 BV bnd x217_v7_t2
 BV bnd x218_v7_t2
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
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 UP bnd z_t2_5 1.0
 UP bnd z_t2_6 1.0
 UP bnd z_t2_7 1.0
 UP bnd z_t2_8 1.0
 BV bnd tot_t2_0
ENDATA
