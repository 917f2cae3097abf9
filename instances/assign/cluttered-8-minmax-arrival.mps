NAME cluttered-8-minmax-arrival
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x97
 L window_x98
 L window_x99
 L window_x100
 L window_x101
 L window_x102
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.04656875260684243
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.48485292396124485
 x1_v0_t0 obj 0.045579217466282754
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.46213952098259586
 x2_v0_t0 obj 0.042704635315300575
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5434363910906417
 x3_v0_t0 obj 0.04325640731514559
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.506309913004364
 x4_v0_t0 obj 0.04324639806881857
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.4938567223286235
 x5_v0_t0 obj 0.05305981740851284
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.4875445154142805
 x6_v0_t0 obj 0.06341271061567456
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.4982653693714351
 x7_v0_t0 obj 0.08945224083689979
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.5254869452140167
 x8_v1_t0 obj 0.04955573809181732
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.5727904536436811
 x9_v1_t0 obj 0.03978137753128308
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.41724130296566386
 x10_v1_t0 obj 0.06179275338831399
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5899539680452587
 x11_v1_t0 obj 0.050597606201828065
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.5691390208038043
 x12_v1_t0 obj 0.05046996352276691
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.599323989566806
 x13_v1_t0 obj 0.051656206849292056
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.6244004967373556
 x14_v1_t0 obj 0.0535388218701328
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.6768844618543085
 x15_v2_t0 obj 0.06374024252724918
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.8461083930355972
 x16_v2_t0 obj 0.06493996137196306
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.8370133994734703
 x17_v2_t0 obj 0.07468906413452017
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.8663864441421103
 x18_v2_t0 obj 0.06272942419229204
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.8644422598038431
 x19_v2_t0 obj 0.06673862656179988
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.8940652700180073
 x20_v2_t0 obj 0.1297044409488468
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 1.0
 x21_v2_t0 obj 0.09737764924653008
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.9110694045949858
 x22_v3_t0 obj 0.06571114805306388
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.36994025114328377
 x23_v3_t0 obj 0.06537132942991376
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.3603992503494598
 x24_v3_t0 obj 0.06775706651495375
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.3859755794777921
 x25_v3_t0 obj 0.06472525810565537
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.3734827593593988
 x26_v3_t0 obj 0.08516872784431608
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.37864686145864207
 x27_v3_t0 obj 0.18925082786678638
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.40489892407790157
 x28_v3_t0 obj 1.0
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.42870791082968535
 x29_v3_t0 obj 0.07681218022999743
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.4081488368721248
 x30_v4_t0 obj 0.05731182875312873
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.34845606746130925
 x31_v4_t0 obj 0.05731182875312873
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.34845606746130925
 x32_v4_t0 obj 0.05731182875312873
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.34845606746130925
 x33_v4_t0 obj 0.05731182875312873
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.34845606746130925
 x34_v4_t0 obj 0.04140095749602406
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.4712697432277864
 x35_v4_t0 obj 0.05731182875312873
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.34845606746130925
 x36_v4_t0 obj 0.05731182875312873
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.34845606746130925
 x37_v4_t0 obj 0.05731182875312873
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.34845606746130925
 x38_v5_t0 obj 0.03817828721786013
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x38_v5_t0 bottleneck_x38 0.3404975387888143
 x39_v5_t0 obj 0.09891797947591709
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x39_v5_t0 bottleneck_x39 0.38380247157606495
 x40_v5_t0 obj 0.05856593606627126
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.3587951889142731
 x41_v5_t0 obj 0.04567642384850779
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x41_v5_t0 bottleneck_x41 0.346199959733615
 x42_v5_t0 obj 0.03745142830298559
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x42_v5_t0 bottleneck_x42 0.3496154220244943
 x43_v5_t0 obj 0.040974898791088725
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x43_v5_t0 bottleneck_x43 0.37722398618446373
 x44_v6_t0 obj 0.11056843061996964
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x44_v6_t0 bottleneck_x44 0.41944676425214494
 x45_v6_t0 obj 0.14600887376658492
 x45_v6_t0 one_v6 1.0
 x45_v6_t0 teammax_t0 1.0
 x45_v6_t0 teammin_t0 -1.0
 x45_v6_t0 slots_t0 -1.0
 x45_v6_t0 window_x45 1.0
 x45_v6_t0 bottleneck_x45 0.39863782705891454
 x46_v6_t0 obj 0.17449554296445727
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x46_v6_t0 bottleneck_x46 0.42481530509396076
 x47_v6_t0 obj 0.22205224894713751
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x47_v6_t0 bottleneck_x47 0.49298516721606106
 x48_v6_t0 obj 0.09925523316401123
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x48_v6_t0 bottleneck_x48 0.4930051687164399
 x49_v6_t0 obj 0.08305772604002151
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x49_v6_t0 bottleneck_x49 0.5027075268936936
 x50_v6_t0 obj 0.08832545657945878
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x50_v6_t0 bottleneck_x50 0.44087587678794066
 x51_v6_t0 obj 0.08998701786762979
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x51_v6_t0 bottleneck_x51 0.4289246882246018
 x52_v0_t1 obj 0.030426627421221753
 x52_v0_t1 one_v0 1.0
 x52_v0_t1 teammax_t1 1.0
 x52_v0_t1 teammin_t1 -1.0
 x52_v0_t1 slots_t1 -1.0
 x52_v0_t1 window_x52 1.0
 x52_v0_t1 bottleneck_x52 0.4349298961972043
 x53_v0_t1 obj 0.02983995142879976
 x53_v0_t1 one_v0 1.0
 x53_v0_t1 teammax_t1 1.0
 x53_v0_t1 teammin_t1 -1.0
 x53_v0_t1 slots_t1 -1.0
 x53_v0_t1 window_x53 1.0
 x53_v0_t1 bottleneck_x53 0.4109742802909258
 x54_v0_t1 obj 0.026685385385482322
 x54_v0_t1 one_v0 1.0
 x54_v0_t1 teammax_t1 1.0
 x54_v0_t1 teammin_t1 -1.0
 x54_v0_t1 slots_t1 -1.0
 x54_v0_t1 window_x54 1.0
 x54_v0_t1 bottleneck_x54 0.49324570271570656
 x55_v0_t1 obj 0.026425634946684085
 x55_v0_t1 one_v0 1.0
 x55_v0_t1 teammax_t1 1.0
 x55_v0_t1 teammin_t1 -1.0
 x55_v0_t1 slots_t1 -1.0
 x55_v0_t1 window_x55 1.0
 x55_v0_t1 bottleneck_x55 0.4584711612756122
 x56_v0_t1 obj 0.027170295655055892
 x56_v0_t1 one_v0 1.0
 x56_v0_t1 teammax_t1 1.0
 x56_v0_t1 teammin_t1 -1.0
 x56_v0_t1 slots_t1 -1.0
 x56_v0_t1 window_x56 1.0
 x56_v0_t1 bottleneck_x56 0.4438403153880451
 x57_v0_t1 obj 0.03688113712771936
 x57_v0_t1 one_v0 1.0
 x57_v0_t1 teammax_t1 1.0
 x57_v0_t1 teammin_t1 -1.0
 x57_v0_t1 slots_t1 -1.0
 x57_v0_t1 window_x57 1.0
 x57_v0_t1 bottleneck_x57 0.4377716608001285
 x58_v0_t1 obj 0.04722818664601818
 x58_v0_t1 one_v0 1.0
 x58_v0_t1 teammax_t1 1.0
 x58_v0_t1 teammin_t1 -1.0
 x58_v0_t1 slots_t1 -1.0
 x58_v0_t1 window_x58 1.0
 x58_v0_t1 bottleneck_x58 0.44860079674276443
 x59_v0_t1 obj 0.07373898200530342
 x59_v0_t1 one_v0 1.0
 x59_v0_t1 teammax_t1 1.0
 x59_v0_t1 teammin_t1 -1.0
 x59_v0_t1 slots_t1 -1.0
 x59_v0_t1 window_x59 1.0
 x59_v0_t1 bottleneck_x59 0.4782714476537686
 x60_v1_t1 obj 0.03081300243701
 x60_v1_t1 one_v1 1.0
 x60_v1_t1 teammax_t1 1.0
 x60_v1_t1 teammin_t1 -1.0
 x60_v1_t1 slots_t1 -1.0
 x60_v1_t1 window_x60 1.0
 x60_v1_t1 bottleneck_x60 0.5171476782043251
 x61_v1_t1 obj 0.024016576209940074
 x61_v1_t1 one_v1 1.0
 x61_v1_t1 teammax_t1 1.0
 x61_v1_t1 teammin_t1 -1.0
 x61_v1_t1 slots_t1 -1.0
 x61_v1_t1 window_x61 1.0
 x61_v1_t1 bottleneck_x61 0.3508367386322569
 x62_v1_t1 obj 0.04600031974443186
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x62_v1_t1 bottleneck_x62 0.5424318258827294
 x63_v1_t1 obj 0.031912914275332965
 x63_v1_t1 one_v1 1.0
 x63_v1_t1 teammax_t1 1.0
 x63_v1_t1 teammin_t1 -1.0
 x63_v1_t1 slots_t1 -1.0
 x63_v1_t1 window_x63 1.0
 x63_v1_t1 bottleneck_x63 0.5134758530153133
 x64_v1_t1 obj 0.031705943786722486
 x64_v1_t1 one_v1 1.0
 x64_v1_t1 teammax_t1 1.0
 x64_v1_t1 teammin_t1 -1.0
 x64_v1_t1 slots_t1 -1.0
 x64_v1_t1 window_x64 1.0
 x64_v1_t1 bottleneck_x64 0.5441130641680212
 x65_v1_t1 obj 0.03291026437402398
 x65_v1_t1 one_v1 1.0
 x65_v1_t1 teammax_t1 1.0
 x65_v1_t1 teammin_t1 -1.0
 x65_v1_t1 slots_t1 -1.0
 x65_v1_t1 window_x65 1.0
 x65_v1_t1 bottleneck_x65 0.5696106227480963
 x66_v1_t1 obj 0.034814958221691325
 x66_v1_t1 one_v1 1.0
 x66_v1_t1 teammax_t1 1.0
 x66_v1_t1 teammin_t1 -1.0
 x66_v1_t1 slots_t1 -1.0
 x66_v1_t1 window_x66 1.0
 x66_v1_t1 bottleneck_x66 0.6237393500861479
 x67_v2_t1 obj 0.03900631073682788
 x67_v2_t1 one_v2 1.0
 x67_v2_t1 teammax_t1 1.0
 x67_v2_t1 teammin_t1 -1.0
 x67_v2_t1 slots_t1 -1.0
 x67_v2_t1 window_x67 1.0
 x67_v2_t1 bottleneck_x67 0.7731967951708599
 x68_v2_t1 obj 0.05013320305539392
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x68_v2_t1 bottleneck_x68 0.7929848298241499
 x69_v2_t1 obj 0.037937433102110625
 x69_v2_t1 one_v2 1.0
 x69_v2_t1 teammax_t1 1.0
 x69_v2_t1 teammin_t1 -1.0
 x69_v2_t1 slots_t1 -1.0
 x69_v2_t1 window_x69 1.0
 x69_v2_t1 bottleneck_x69 0.7920195752678736
 x70_v2_t1 obj 0.041913246496297754
 x70_v2_t1 one_v2 1.0
 x70_v2_t1 teammax_t1 1.0
 x70_v2_t1 teammin_t1 -1.0
 x70_v2_t1 slots_t1 -1.0
 x70_v2_t1 window_x70 1.0
 x70_v2_t1 bottleneck_x70 0.8217995873250467
 x71_v2_t1 obj 0.10350435658293523
 x71_v2_t1 one_v2 1.0
 x71_v2_t1 teammax_t1 1.0
 x71_v2_t1 teammin_t1 -1.0
 x71_v2_t1 slots_t1 -1.0
 x71_v2_t1 window_x71 1.0
 x71_v2_t1 bottleneck_x71 0.9288398348327532
 x72_v2_t1 obj 0.0725780034547939
 x72_v2_t1 one_v2 1.0
 x72_v2_t1 teammax_t1 1.0
 x72_v2_t1 teammin_t1 -1.0
 x72_v2_t1 slots_t1 -1.0
 x72_v2_t1 window_x72 1.0
 x72_v2_t1 bottleneck_x72 0.8374980807226377
 x73_v3_t1 obj 0.050190660768466136
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x73_v3_t1 bottleneck_x73 0.32254775922136353
 x74_v3_t1 obj 0.050090129897210164
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x74_v3_t1 bottleneck_x74 0.31025436148509067
 x75_v3_t1 obj 0.052436791321719516
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x75_v3_t1 bottleneck_x75 0.3375601750486853
 x76_v3_t1 obj 0.048854697673022175
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x76_v3_t1 bottleneck_x76 0.32749681290950794
 x77_v3_t1 obj 0.06953216612342412
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x77_v3_t1 bottleneck_x77 0.33207032657531177
 x78_v3_t1 obj 0.17668585231987863
 x78_v3_t1 one_v3 1.0
 x78_v3_t1 teammax_t1 1.0
 x78_v3_t1 teammin_t1 -1.0
 x78_v3_t1 slots_t1 -1.0
 x78_v3_t1 window_x78 1.0
 x78_v3_t1 bottleneck_x78 0.3604443276860345
 x79_v3_t1 obj 0.9757686900667842
 x79_v3_t1 one_v3 1.0
 x79_v3_t1 teammax_t1 1.0
 x79_v3_t1 teammin_t1 -1.0
 x79_v3_t1 slots_t1 -1.0
 x79_v3_t1 window_x79 1.0
 x79_v3_t1 bottleneck_x79 0.38397055999995133
 x80_v3_t1 obj 0.061549576198233986
 x80_v3_t1 one_v3 1.0
 x80_v3_t1 teammax_t1 1.0
 x80_v3_t1 teammin_t1 -1.0
 x80_v3_t1 slots_t1 -1.0
 x80_v3_t1 window_x80 1.0
 x80_v3_t1 bottleneck_x80 0.3592829832682122
 x81_v4_t1 obj 0.049211953686758104
 x81_v4_t1 one_v4 1.0
 x81_v4_t1 teammax_t1 1.0
 x81_v4_t1 teammin_t1 -1.0
 x81_v4_t1 slots_t1 -1.0
 x81_v4_t1 window_x81 1.0
 x81_v4_t1 bottleneck_x81 0.29354181558707826
 x82_v4_t1 obj 0.049211953686758104
 x82_v4_t1 one_v4 1.0
 x82_v4_t1 teammax_t1 1.0
 x82_v4_t1 teammin_t1 -1.0
 x82_v4_t1 slots_t1 -1.0
 x82_v4_t1 window_x82 1.0
 x82_v4_t1 bottleneck_x82 0.29354181558707826
 x83_v4_t1 obj 0.049211953686758104
 x83_v4_t1 one_v4 1.0
 x83_v4_t1 teammax_t1 1.0
 x83_v4_t1 teammin_t1 -1.0
 x83_v4_t1 slots_t1 -1.0
 x83_v4_t1 window_x83 1.0
 x83_v4_t1 bottleneck_x83 0.29354181558707826
 x84_v4_t1 obj 0.026504215555697538
 x84_v4_t1 one_v4 1.0
 x84_v4_t1 teammax_t1 1.0
 x84_v4_t1 teammin_t1 -1.0
 x84_v4_t1 slots_t1 -1.0
 x84_v4_t1 window_x84 1.0
 x84_v4_t1 bottleneck_x84 0.427007031484937
 x85_v4_t1 obj 0.049211953686758104
 x85_v4_t1 one_v4 1.0
 x85_v4_t1 teammax_t1 1.0
 x85_v4_t1 teammin_t1 -1.0
 x85_v4_t1 slots_t1 -1.0
 x85_v4_t1 window_x85 1.0
 x85_v4_t1 bottleneck_x85 0.29354181558707826
 x86_v4_t1 obj 0.049211953686758104
 x86_v4_t1 one_v4 1.0
 x86_v4_t1 teammax_t1 1.0
 x86_v4_t1 teammin_t1 -1.0
 x86_v4_t1 slots_t1 -1.0
 x86_v4_t1 window_x86 1.0
 x86_v4_t1 bottleneck_x86 0.29354181558707826
 x87_v4_t1 obj 0.049211953686758104
 x87_v4_t1 one_v4 1.0
 x87_v4_t1 teammax_t1 1.0
 x87_v4_t1 teammin_t1 -1.0
 x87_v4_t1 slots_t1 -1.0
 x87_v4_t1 window_x87 1.0
 x87_v4_t1 bottleneck_x87 0.29354181558707826
 x88_v5_t1 obj 0.02329021230910088
 x88_v5_t1 one_v5 1.0
 x88_v5_t1 teammax_t1 1.0
 x88_v5_t1 teammin_t1 -1.0
 x88_v5_t1 slots_t1 -1.0
 x88_v5_t1 window_x88 1.0
 x88_v5_t1 bottleneck_x88 0.298354185833228
 x89_v5_t1 obj 0.024497579352068356
 x89_v5_t1 one_v5 1.0
 x89_v5_t1 teammax_t1 1.0
 x89_v5_t1 teammin_t1 -1.0
 x89_v5_t1 slots_t1 -1.0
 x89_v5_t1 window_x89 1.0
 x89_v5_t1 bottleneck_x89 0.29515034009938124
 x90_v5_t1 obj 0.08377272737333874
 x90_v5_t1 one_v5 1.0
 x90_v5_t1 teammax_t1 1.0
 x90_v5_t1 teammin_t1 -1.0
 x90_v5_t1 slots_t1 -1.0
 x90_v5_t1 window_x90 1.0
 x90_v5_t1 bottleneck_x90 0.33832523593029346
 x91_v5_t1 obj 0.043985410611643974
 x91_v5_t1 one_v5 1.0
 x91_v5_t1 teammax_t1 1.0
 x91_v5_t1 teammin_t1 -1.0
 x91_v5_t1 slots_t1 -1.0
 x91_v5_t1 window_x91 1.0
 x91_v5_t1 bottleneck_x91 0.31430032322356377
 x92_v5_t1 obj 0.030988052286156222
 x92_v5_t1 one_v5 1.0
 x92_v5_t1 teammax_t1 1.0
 x92_v5_t1 teammin_t1 -1.0
 x92_v5_t1 slots_t1 -1.0
 x92_v5_t1 window_x92 1.0
 x92_v5_t1 bottleneck_x92 0.30253003073909435
 x93_v5_t1 obj 0.02241221866056031
 x93_v5_t1 one_v5 1.0
 x93_v5_t1 teammax_t1 1.0
 x93_v5_t1 teammin_t1 -1.0
 x93_v5_t1 slots_t1 -1.0
 x93_v5_t1 window_x93 1.0
 x93_v5_t1 bottleneck_x93 0.30865134415387996
 x94_v5_t1 obj 0.025752427786603693
 x94_v5_t1 one_v5 1.0
 x94_v5_t1 teammax_t1 1.0
 x94_v5_t1 teammin_t1 -1.0
 x94_v5_t1 slots_t1 -1.0
 x94_v5_t1 window_x94 1.0
 x94_v5_t1 bottleneck_x94 0.33769458079043757
 x95_v6_t1 obj 0.09706581558558598
 x95_v6_t1 one_v6 1.0
 x95_v6_t1 teammax_t1 1.0
 x95_v6_t1 teammin_t1 -1.0
 x95_v6_t1 slots_t1 -1.0
 x95_v6_t1 window_x95 1.0
 x95_v6_t1 bottleneck_x95 0.380362527533766
 x96_v6_t1 obj 0.12338591790740126
 x96_v6_t1 one_v6 1.0
 x96_v6_t1 teammax_t1 1.0
 x96_v6_t1 teammin_t1 -1.0
 x96_v6_t1 slots_t1 -1.0
 x96_v6_t1 window_x96 1.0
 x96_v6_t1 bottleneck_x96 0.35894620849659564
 x97_v6_t1 obj 0.1609090879673672
 x97_v6_t1 one_v6 1.0
 x97_v6_t1 teammax_t1 1.0
 x97_v6_t1 teammin_t1 -1.0
 x97_v6_t1 slots_t1 -1.0
 x97_v6_t1 window_x97 1.0
 x97_v6_t1 bottleneck_x97 0.3856809187292773
 x98_v6_t1 obj 0.21440406018451957
 x98_v6_t1 one_v6 1.0
 x98_v6_t1 teammax_t1 1.0
 x98_v6_t1 teammin_t1 -1.0
 x98_v6_t1 slots_t1 -1.0
 x98_v6_t1 window_x98 1.0
 x98_v6_t1 bottleneck_x98 0.4567982656537907
 x99_v6_t1 obj 0.08563353155051845
 x99_v6_t1 one_v6 1.0
 x99_v6_t1 teammax_t1 1.0
 x99_v6_t1 teammin_t1 -1.0
 x99_v6_t1 slots_t1 -1.0
 x99_v6_t1 window_x99 1.0
 x99_v6_t1 bottleneck_x99 0.4569440908904714
 x100_v6_t1 obj 0.06929752321762425
 x100_v6_t1 one_v6 1.0
 x100_v6_t1 teammax_t1 1.0
 x100_v6_t1 teammin_t1 -1.0
 x100_v6_t1 slots_t1 -1.0
 x100_v6_t1 window_x100 1.0
 x100_v6_t1 bottleneck_x100 0.4668532004119705
 x101_v6_t1 obj 0.07453867545306035
 x101_v6_t1 one_v6 1.0
 x101_v6_t1 teammax_t1 1.0
 x101_v6_t1 teammin_t1 -1.0
 x101_v6_t1 slots_t1 -1.0
 x101_v6_t1 window_x101 1.0
 x101_v6_t1 bottleneck_x101 0.4018503597198137
 x102_v6_t1 obj 0.07654212741308099
 x102_v6_t1 one_v6 1.0
 x102_v6_t1 teammax_t1 1.0
 x102_v6_t1 teammin_t1 -1.0
 x102_v6_t1 slots_t1 -1.0
 x102_v6_t1 window_x102 1.0
 x102_v6_t1 bottleneck_x102 0.3897989720527844
 x103_v0_t0 obj 0.10967611486372997
 x103_v0_t0 one_v0 1.0
 x103_v0_t0 teammax_t0 1.0
 x103_v0_t0 teammin_t0 -1.0
 x103_v0_t0 slots_t0 -1.0
 x103_v0_t0 window_x103 1.0
 x103_v0_t0 bottleneck_x103 0.5105607225778866
 x104_v0_t0 obj 0.11047894433871677
 x104_v0_t0 one_v0 1.0
 x104_v0_t0 teammax_t0 1.0
 x104_v0_t0 teammin_t0 -1.0
 x104_v0_t0 slots_t0 -1.0
 x104_v0_t0 window_x104 1.0
 x104_v0_t0 bottleneck_x104 0.5105776662825687
 x105_v0_t0 obj 0.25968778124231795
 x105_v0_t0 one_v0 1.0
 x105_v0_t0 teammax_t0 1.0
 x105_v0_t0 teammin_t0 -1.0
 x105_v0_t0 slots_t0 -1.0
 x105_v0_t0 window_x105 1.0
 x105_v0_t0 bottleneck_x105 0.5850786475810892
 x106_v0_t0 obj 0.2604906107173047
 x106_v0_t0 one_v0 1.0
 x106_v0_t0 teammax_t0 1.0
 x106_v0_t0 teammin_t0 -1.0
 x106_v0_t0 slots_t0 -1.0
 x106_v0_t0 window_x106 1.0
 x106_v0_t0 bottleneck_x106 0.5850955912857713
 x107_v0_t0 obj 0.09823986334220927
 x107_v0_t0 one_v0 1.0
 x107_v0_t0 teammax_t0 1.0
 x107_v0_t0 teammin_t0 -1.0
 x107_v0_t0 slots_t0 -1.0
 x107_v0_t0 window_x107 1.0
 x107_v0_t0 bottleneck_x107 0.6697438371508517
 x108_v1_t0 obj 0.05796722915511102
 x108_v1_t0 one_v1 1.0
 x108_v1_t0 teammax_t0 1.0
 x108_v1_t0 teammin_t0 -1.0
 x108_v1_t0 slots_t0 -1.0
 x108_v1_t0 window_x108 1.0
 x108_v1_t0 bottleneck_x108 0.4131379789786343
 x109_v1_t0 obj 0.02215261527482597
 x109_v1_t0 one_v1 1.0
 x109_v1_t0 teammax_t0 1.0
 x109_v1_t0 teammin_t0 -1.0
 x109_v1_t0 slots_t0 -1.0
 x109_v1_t0 window_x109 1.0
 x109_v1_t0 bottleneck_x109 0.4420681214336936
 x110_v1_t0 obj 0.12855523965416918
 x110_v1_t0 one_v1 1.0
 x110_v1_t0 teammax_t0 1.0
 x110_v1_t0 teammin_t0 -1.0
 x110_v1_t0 slots_t0 -1.0
 x110_v1_t0 window_x110 1.0
 x110_v1_t0 bottleneck_x110 0.592825186486381
 x111_v1_t0 obj 0.12949289545319956
 x111_v1_t0 one_v1 1.0
 x111_v1_t0 teammax_t0 1.0
 x111_v1_t0 teammin_t0 -1.0
 x111_v1_t0 slots_t0 -1.0
 x111_v1_t0 window_x111 1.0
 x111_v1_t0 bottleneck_x111 0.5928439455879932
 x112_v1_t0 obj 0.13254840047713534
 x112_v1_t0 one_v1 1.0
 x112_v1_t0 teammax_t0 1.0
 x112_v1_t0 teammin_t0 -1.0
 x112_v1_t0 slots_t0 -1.0
 x112_v1_t0 window_x112 1.0
 x112_v1_t0 bottleneck_x112 0.7125409575426401
 x113_v2_t0 obj 0.20675016172084634
 x113_v2_t0 one_v2 1.0
 x113_v2_t0 teammax_t0 1.0
 x113_v2_t0 teammin_t0 -1.0
 x113_v2_t0 slots_t0 -1.0
 x113_v2_t0 window_x113 1.0
 x113_v2_t0 bottleneck_x113 0.8155928382340704
 x114_v2_t0 obj 0.14237050705886076
 x114_v2_t0 one_v2 1.0
 x114_v2_t0 teammax_t0 1.0
 x114_v2_t0 teammin_t0 -1.0
 x114_v2_t0 slots_t0 -1.0
 x114_v2_t0 window_x114 1.0
 x114_v2_t0 bottleneck_x114 0.8492221901639948
 x115_v2_t0 obj 0.14357475127134092
 x115_v2_t0 one_v2 1.0
 x115_v2_t0 teammax_t0 1.0
 x115_v2_t0 teammin_t0 -1.0
 x115_v2_t0 slots_t0 -1.0
 x115_v2_t0 window_x115 1.0
 x115_v2_t0 bottleneck_x115 0.849249358518054
 x116_v2_t0 obj 0.14102194515870953
 x116_v2_t0 one_v2 1.0
 x116_v2_t0 teammax_t0 1.0
 x116_v2_t0 teammin_t0 -1.0
 x116_v2_t0 slots_t0 -1.0
 x116_v2_t0 window_x116 1.0
 x116_v2_t0 bottleneck_x116 0.8586603785821008
 x117_v2_t0 obj 0.14222618937118972
 x117_v2_t0 one_v2 1.0
 x117_v2_t0 teammax_t0 1.0
 x117_v2_t0 teammin_t0 -1.0
 x117_v2_t0 slots_t0 -1.0
 x117_v2_t0 window_x117 1.0
 x117_v2_t0 bottleneck_x117 0.85868754693616
 x118_v3_t0 obj 0.07856104023463215
 x118_v3_t0 one_v3 1.0
 x118_v3_t0 teammax_t0 1.0
 x118_v3_t0 teammin_t0 -1.0
 x118_v3_t0 slots_t0 -1.0
 x118_v3_t0 window_x118 1.0
 x118_v3_t0 bottleneck_x118 0.3563404098819545
 x119_v3_t0 obj 0.12474908723607174
 x119_v3_t0 one_v3 1.0
 x119_v3_t0 teammax_t0 1.0
 x119_v3_t0 teammin_t0 -1.0
 x119_v3_t0 slots_t0 -1.0
 x119_v3_t0 window_x119 1.0
 x119_v3_t0 bottleneck_x119 0.37992664843627616
 x120_v3_t0 obj 0.12551679292152787
 x120_v3_t0 one_v3 1.0
 x120_v3_t0 teammax_t0 1.0
 x120_v3_t0 teammin_t0 -1.0
 x120_v3_t0 slots_t0 -1.0
 x120_v3_t0 window_x120 1.0
 x120_v3_t0 bottleneck_x120 0.37994306265018696
 x121_v3_t0 obj 0.16899037632913322
 x121_v3_t0 one_v3 1.0
 x121_v3_t0 teammax_t0 1.0
 x121_v3_t0 teammin_t0 -1.0
 x121_v3_t0 slots_t0 -1.0
 x121_v3_t0 window_x121 1.0
 x121_v3_t0 bottleneck_x121 0.4411057008338547
 x122_v3_t0 obj 0.16975808201458933
 x122_v3_t0 one_v3 1.0
 x122_v3_t0 teammax_t0 1.0
 x122_v3_t0 teammin_t0 -1.0
 x122_v3_t0 slots_t0 -1.0
 x122_v3_t0 window_x122 1.0
 x122_v3_t0 bottleneck_x122 0.44112211504776544
 x123_v4_t0 obj 0.05731182875312873
 x123_v4_t0 one_v4 1.0
 x123_v4_t0 teammax_t0 1.0
 x123_v4_t0 teammin_t0 -1.0
 x123_v4_t0 slots_t0 -1.0
 x123_v4_t0 window_x123 1.0
 x123_v4_t0 bottleneck_x123 0.34845606746130925
 x124_v4_t0 obj 0.05731182875312873
 x124_v4_t0 one_v4 1.0
 x124_v4_t0 teammax_t0 1.0
 x124_v4_t0 teammin_t0 -1.0
 x124_v4_t0 slots_t0 -1.0
 x124_v4_t0 window_x124 1.0
 x124_v4_t0 bottleneck_x124 0.34845606746130925
 x125_v4_t0 obj 0.05731182875312873
 x125_v4_t0 one_v4 1.0
 x125_v4_t0 teammax_t0 1.0
 x125_v4_t0 teammin_t0 -1.0
 x125_v4_t0 slots_t0 -1.0
 x125_v4_t0 window_x125 1.0
 x125_v4_t0 bottleneck_x125 0.34845606746130925
 x126_v4_t0 obj 0.05731182875312873
 x126_v4_t0 one_v4 1.0
 x126_v4_t0 teammax_t0 1.0
 x126_v4_t0 teammin_t0 -1.0
 x126_v4_t0 slots_t0 -1.0
 x126_v4_t0 window_x126 1.0
 x126_v4_t0 bottleneck_x126 0.34845606746130925
 x127_v4_t0 obj 0.05731182875312873
 x127_v4_t0 one_v4 1.0
 x127_v4_t0 teammax_t0 1.0
 x127_v4_t0 teammin_t0 -1.0
 x127_v4_t0 slots_t0 -1.0
 x127_v4_t0 window_x127 1.0
 x127_v4_t0 bottleneck_x127 0.34845606746130925
 x128_v5_t0 obj 0.06820032982940652
 x128_v5_t0 one_v5 1.0
 x128_v5_t0 teammax_t0 1.0
 x128_v5_t0 teammin_t0 -1.0
 x128_v5_t0 slots_t0 -1.0
 x128_v5_t0 window_x128 1.0
 x128_v5_t0 bottleneck_x128 0.3331183590973613
 x129_v5_t0 obj 0.08634803367042143
 x129_v5_t0 one_v5 1.0
 x129_v5_t0 teammax_t0 1.0
 x129_v5_t0 teammin_t0 -1.0
 x129_v5_t0 slots_t0 -1.0
 x129_v5_t0 window_x129 1.0
 x129_v5_t0 bottleneck_x129 0.3368163225385975
 x130_v5_t0 obj 0.08707918194228441
 x130_v5_t0 one_v5 1.0
 x130_v5_t0 teammax_t0 1.0
 x130_v5_t0 teammin_t0 -1.0
 x130_v5_t0 slots_t0 -1.0
 x130_v5_t0 window_x130 1.0
 x130_v5_t0 bottleneck_x130 0.3368316212234075
 x131_v5_t0 obj 0.08501831433829879
 x131_v5_t0 one_v5 1.0
 x131_v5_t0 teammax_t0 1.0
 x131_v5_t0 teammin_t0 -1.0
 x131_v5_t0 slots_t0 -1.0
 x131_v5_t0 window_x131 1.0
 x131_v5_t0 bottleneck_x131 0.35453663337988695
 x132_v5_t0 obj 0.08574946261016175
 x132_v5_t0 one_v5 1.0
 x132_v5_t0 teammax_t0 1.0
 x132_v5_t0 teammin_t0 -1.0
 x132_v5_t0 slots_t0 -1.0
 x132_v5_t0 window_x132 1.0
 x132_v5_t0 bottleneck_x132 0.35455193206469693
 x133_v6_t0 obj 0.10315153193841126
 x133_v6_t0 one_v6 1.0
 x133_v6_t0 teammax_t0 1.0
 x133_v6_t0 teammin_t0 -1.0
 x133_v6_t0 slots_t0 -1.0
 x133_v6_t0 window_x133 1.0
 x133_v6_t0 bottleneck_x133 0.6325332575848182
 x134_v6_t0 obj 0.10381910209967747
 x134_v6_t0 one_v6 1.0
 x134_v6_t0 teammax_t0 1.0
 x134_v6_t0 teammin_t0 -1.0
 x134_v6_t0 slots_t0 -1.0
 x134_v6_t0 window_x134 1.0
 x134_v6_t0 bottleneck_x134 0.6325466115215589
 x135_v6_t0 obj 0.10761926066732233
 x135_v6_t0 one_v6 1.0
 x135_v6_t0 teammax_t0 1.0
 x135_v6_t0 teammin_t0 -1.0
 x135_v6_t0 slots_t0 -1.0
 x135_v6_t0 window_x135 1.0
 x135_v6_t0 bottleneck_x135 0.7103846490673325
 x136_v6_t0 obj 0.10828683082858852
 x136_v6_t0 one_v6 1.0
 x136_v6_t0 teammax_t0 1.0
 x136_v6_t0 teammin_t0 -1.0
 x136_v6_t0 slots_t0 -1.0
 x136_v6_t0 window_x136 1.0
 x136_v6_t0 bottleneck_x136 0.7103980030040733
 x137_v6_t0 obj 0.05282567717010613
 x137_v6_t0 one_v6 1.0
 x137_v6_t0 teammax_t0 1.0
 x137_v6_t0 teammin_t0 -1.0
 x137_v6_t0 slots_t0 -1.0
 x137_v6_t0 window_x137 1.0
 x137_v6_t0 bottleneck_x137 0.7719947564553888
 x138_v0_t1 obj 0.0425204803383909
 x138_v0_t1 one_v0 1.0
 x138_v0_t1 teammax_t1 1.0
 x138_v0_t1 teammin_t1 -1.0
 x138_v0_t1 slots_t1 -1.0
 x138_v0_t1 window_x138 1.0
 x138_v0_t1 bottleneck_x138 0.480281824150951
 x139_v0_t1 obj 0.04280933457545652
 x139_v0_t1 one_v0 1.0
 x139_v0_t1 teammax_t1 1.0
 x139_v0_t1 teammin_t1 -1.0
 x139_v0_t1 slots_t1 -1.0
 x139_v0_t1 window_x139 1.0
 x139_v0_t1 bottleneck_x139 0.48160617256153554
 x140_v0_t1 obj 0.19253214671697885
 x140_v0_t1 one_v0 1.0
 x140_v0_t1 teammax_t1 1.0
 x140_v0_t1 teammin_t1 -1.0
 x140_v0_t1 slots_t1 -1.0
 x140_v0_t1 window_x140 1.0
 x140_v0_t1 bottleneck_x140 0.5547997491541535
 x141_v0_t1 obj 0.19282100095404447
 x141_v0_t1 one_v0 1.0
 x141_v0_t1 teammax_t1 1.0
 x141_v0_t1 teammin_t1 -1.0
 x141_v0_t1 slots_t1 -1.0
 x141_v0_t1 window_x141 1.0
 x141_v0_t1 bottleneck_x141 0.556124097564738
 x142_v0_t1 obj 0.031084228816870185
 x142_v0_t1 one_v0 1.0
 x142_v0_t1 teammax_t1 1.0
 x142_v0_t1 teammin_t1 -1.0
 x142_v0_t1 slots_t1 -1.0
 x142_v0_t1 window_x142 1.0
 x142_v0_t1 bottleneck_x142 0.6394649387239162
 x143_v1_t1 obj 0.047718036962046496
 x143_v1_t1 one_v1 1.0
 x143_v1_t1 teammax_t1 1.0
 x143_v1_t1 teammin_t1 -1.0
 x143_v1_t1 slots_t1 -1.0
 x143_v1_t1 window_x143 1.0
 x143_v1_t1 bottleneck_x143 0.34458610486272256
 x144_v1_t1 obj 0.014108163274578651
 x144_v1_t1 one_v1 1.0
 x144_v1_t1 teammax_t1 1.0
 x144_v1_t1 teammin_t1 -1.0
 x144_v1_t1 slots_t1 -1.0
 x144_v1_t1 window_x144 1.0
 x144_v1_t1 bottleneck_x144 0.39883198459232044
 x145_v1_t1 obj 0.05012155963602505
 x145_v1_t1 one_v1 1.0
 x145_v1_t1 teammax_t1 1.0
 x145_v1_t1 teammin_t1 -1.0
 x145_v1_t1 slots_t1 -1.0
 x145_v1_t1 window_x145 1.0
 x145_v1_t1 bottleneck_x145 0.559302120370845
 x146_v1_t1 obj 0.05045892374496429
 x146_v1_t1 one_v1 1.0
 x146_v1_t1 teammax_t1 1.0
 x146_v1_t1 teammin_t1 -1.0
 x146_v1_t1 slots_t1 -1.0
 x146_v1_t1 window_x146 1.0
 x146_v1_t1 bottleneck_x146 0.5607683632539923
 x147_v1_t1 obj 0.054114720458991204
 x147_v1_t1 one_v1 1.0
 x147_v1_t1 teammax_t1 1.0
 x147_v1_t1 teammin_t1 -1.0
 x147_v1_t1 slots_t1 -1.0
 x147_v1_t1 window_x147 1.0
 x147_v1_t1 bottleneck_x147 0.6790178914271041
 x148_v2_t1 obj 0.03736199580812822
 x148_v2_t1 one_v2 1.0
 x148_v2_t1 teammax_t1 1.0
 x148_v2_t1 teammin_t1 -1.0
 x148_v2_t1 slots_t1 -1.0
 x148_v2_t1 window_x148 1.0
 x148_v2_t1 bottleneck_x148 0.7686276852730138
 x149_v2_t1 obj 0.041637055270852125
 x149_v2_t1 one_v2 1.0
 x149_v2_t1 teammax_t1 1.0
 x149_v2_t1 teammin_t1 -1.0
 x149_v2_t1 slots_t1 -1.0
 x149_v2_t1 window_x149 1.0
 x149_v2_t1 bottleneck_x149 0.8006715426863221
 x150_v2_t1 obj 0.04207033662645055
 x150_v2_t1 one_v2 1.0
 x150_v2_t1 teammax_t1 1.0
 x150_v2_t1 teammin_t1 -1.0
 x150_v2_t1 slots_t1 -1.0
 x150_v2_t1 window_x150 1.0
 x150_v2_t1 bottleneck_x150 0.8027950668619145
 x151_v2_t1 obj 0.040288493370700895
 x151_v2_t1 one_v2 1.0
 x151_v2_t1 teammax_t1 1.0
 x151_v2_t1 teammin_t1 -1.0
 x151_v2_t1 slots_t1 -1.0
 x151_v2_t1 window_x151 1.0
 x151_v2_t1 bottleneck_x151 0.8101097311044281
 x152_v2_t1 obj 0.04072177472629933
 x152_v2_t1 one_v2 1.0
 x152_v2_t1 teammax_t1 1.0
 x152_v2_t1 teammin_t1 -1.0
 x152_v2_t1 slots_t1 -1.0
 x152_v2_t1 window_x152 1.0
 x152_v2_t1 bottleneck_x152 0.8122332552800205
 x153_v3_t1 obj 0.0525563338105285
 x153_v3_t1 one_v3 1.0
 x153_v3_t1 teammax_t1 1.0
 x153_v3_t1 teammin_t1 -1.0
 x153_v3_t1 slots_t1 -1.0
 x153_v3_t1 window_x153 1.0
 x153_v3_t1 bottleneck_x153 0.3055883303338572
 x154_v3_t1 obj 0.06053151172121624
 x154_v3_t1 one_v3 1.0
 x154_v3_t1 teammax_t1 1.0
 x154_v3_t1 teammin_t1 -1.0
 x154_v3_t1 slots_t1 -1.0
 x154_v3_t1 window_x154 1.0
 x154_v3_t1 bottleneck_x154 0.3505939655851823
 x155_v3_t1 obj 0.06080772858541024
 x155_v3_t1 one_v3 1.0
 x155_v3_t1 teammax_t1 1.0
 x155_v3_t1 teammin_t1 -1.0
 x155_v3_t1 slots_t1 -1.0
 x155_v3_t1 window_x155 1.0
 x155_v3_t1 bottleneck_x155 0.35187692810793597
 x156_v3_t1 obj 0.10477280081427774
 x156_v3_t1 one_v3 1.0
 x156_v3_t1 teammax_t1 1.0
 x156_v3_t1 teammin_t1 -1.0
 x156_v3_t1 slots_t1 -1.0
 x156_v3_t1 window_x156 1.0
 x156_v3_t1 bottleneck_x156 0.41177301798276084
 x157_v3_t1 obj 0.10504901767847173
 x157_v3_t1 one_v3 1.0
 x157_v3_t1 teammax_t1 1.0
 x157_v3_t1 teammin_t1 -1.0
 x157_v3_t1 slots_t1 -1.0
 x157_v3_t1 window_x157 1.0
 x157_v3_t1 bottleneck_x157 0.4130559805055145
 x158_v4_t1 obj 0.049211953686758104
 x158_v4_t1 one_v4 1.0
 x158_v4_t1 teammax_t1 1.0
 x158_v4_t1 teammin_t1 -1.0
 x158_v4_t1 slots_t1 -1.0
 x158_v4_t1 window_x158 1.0
 x158_v4_t1 bottleneck_x158 0.29354181558707826
 x159_v4_t1 obj 0.049211953686758104
 x159_v4_t1 one_v4 1.0
 x159_v4_t1 teammax_t1 1.0
 x159_v4_t1 teammin_t1 -1.0
 x159_v4_t1 slots_t1 -1.0
 x159_v4_t1 window_x159 1.0
 x159_v4_t1 bottleneck_x159 0.29354181558707826
 x160_v4_t1 obj 0.049211953686758104
 x160_v4_t1 one_v4 1.0
 x160_v4_t1 teammax_t1 1.0
 x160_v4_t1 teammin_t1 -1.0
 x160_v4_t1 slots_t1 -1.0
 x160_v4_t1 window_x160 1.0
 x160_v4_t1 bottleneck_x160 0.29354181558707826
 x161_v4_t1 obj 0.049211953686758104
 x161_v4_t1 one_v4 1.0
 x161_v4_t1 teammax_t1 1.0
 x161_v4_t1 teammin_t1 -1.0
 x161_v4_t1 slots_t1 -1.0
 x161_v4_t1 window_x161 1.0
 x161_v4_t1 bottleneck_x161 0.29354181558707826
 x162_v4_t1 obj 0.049211953686758104
 x162_v4_t1 one_v4 1.0
 x162_v4_t1 teammax_t1 1.0
 x162_v4_t1 teammin_t1 -1.0
 x162_v4_t1 slots_t1 -1.0
 x162_v4_t1 window_x162 1.0
 x162_v4_t1 bottleneck_x162 0.29354181558707826
 x163_v5_t1 obj 0.02554943509812316
 x163_v5_t1 one_v5 1.0
 x163_v5_t1 teammax_t1 1.0
 x163_v5_t1 teammin_t1 -1.0
 x163_v5_t1 slots_t1 -1.0
 x163_v5_t1 window_x163 1.0
 x163_v5_t1 bottleneck_x163 0.29465885443077694
 x164_v5_t1 obj 0.025188437941987624
 x164_v5_t1 one_v5 1.0
 x164_v5_t1 teammax_t1 1.0
 x164_v5_t1 teammin_t1 -1.0
 x164_v5_t1 slots_t1 -1.0
 x164_v5_t1 window_x164 1.0
 x164_v5_t1 bottleneck_x164 0.3094771229880634
 x165_v5_t1 obj 0.02545150162217239
 x165_v5_t1 one_v5 1.0
 x165_v5_t1 teammax_t1 1.0
 x165_v5_t1 teammin_t1 -1.0
 x165_v5_t1 slots_t1 -1.0
 x165_v5_t1 window_x165 1.0
 x165_v5_t1 bottleneck_x165 0.31067289388305713
 x166_v5_t1 obj 0.023858718609864975
 x166_v5_t1 one_v5 1.0
 x166_v5_t1 teammax_t1 1.0
 x166_v5_t1 teammin_t1 -1.0
 x166_v5_t1 slots_t1 -1.0
 x166_v5_t1 window_x166 1.0
 x166_v5_t1 bottleneck_x166 0.3271974338293528
 x167_v5_t1 obj 0.024121782290049736
 x167_v5_t1 one_v5 1.0
 x167_v5_t1 teammax_t1 1.0
 x167_v5_t1 teammin_t1 -1.0
 x167_v5_t1 slots_t1 -1.0
 x167_v5_t1 window_x167 1.0
 x167_v5_t1 bottleneck_x167 0.3283932047243465
 x168_v6_t1 obj 0.047310161925493435
 x168_v6_t1 one_v6 1.0
 x168_v6_t1 teammax_t1 1.0
 x168_v6_t1 teammin_t1 -1.0
 x168_v6_t1 slots_t1 -1.0
 x168_v6_t1 window_x168 1.0
 x168_v6_t1 bottleneck_x168 0.6086693800110468
 x169_v6_t1 obj 0.04755035050305344
 x169_v6_t1 one_v6 1.0
 x169_v6_t1 teammax_t1 1.0
 x169_v6_t1 teammin_t1 -1.0
 x169_v6_t1 slots_t1 -1.0
 x169_v6_t1 window_x169 1.0
 x169_v6_t1 bottleneck_x169 0.6097131461312532
 x170_v6_t1 obj 0.05177789065440452
 x170_v6_t1 one_v6 1.0
 x170_v6_t1 teammax_t1 1.0
 x170_v6_t1 teammin_t1 -1.0
 x170_v6_t1 slots_t1 -1.0
 x170_v6_t1 window_x170 1.0
 x170_v6_t1 bottleneck_x170 0.6865207714935612
 x171_v6_t1 obj 0.05201807923196452
 x171_v6_t1 one_v6 1.0
 x171_v6_t1 teammax_t1 1.0
 x171_v6_t1 teammin_t1 -1.0
 x171_v6_t1 slots_t1 -1.0
 x171_v6_t1 window_x171 1.0
 x171_v6_t1 bottleneck_x171 0.6875645376137675
 x172_v6_t1 obj 0.04709837710471265
 x172_v6_t1 one_v6 1.0
 x172_v6_t1 teammax_t1 1.0
 x172_v6_t1 teammin_t1 -1.0
 x172_v6_t1 slots_t1 -1.0
 x172_v6_t1 window_x172 1.0
 x172_v6_t1 bottleneck_x172 0.7412164895513604
 y0 obj -3.3333333333333335
 y0 teammax_t0 -7.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -6.666666666666667
 y1 teammax_t1 -7.0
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
 tot_t1_0 window_x97 -1.0
 tot_t1_0 window_x98 -1.0
 tot_t1_0 window_x99 -1.0
 tot_t1_0 window_x100 -1.0
 tot_t1_0 window_x101 -1.0
 tot_t1_0 window_x102 -1.0
 tot_t1_0 window_x138 -1.0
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
 BV bnd x37_v4_t0
 BV bnd x38_v5_t0
 BV bnd x39_v5_t0
 BV bnd x40_v5_t0
 BV bnd x41_v5_t0
 BV bnd x42_v5_t0
 BV bnd x43_v5_t0
 BV bnd x44_v6_t0
 BV bnd x45_v6_t0
 BV bnd x46_v6_t0
 BV bnd x47_v6_t0
 BV bnd x48_v6_t0
 BV bnd x49_v6_t0
 BV bnd x50_v6_t0
 BV bnd x51_v6_t0
 BV bnd x52_v0_t1
 BV bnd x53_v0_t1
 BV bnd x54_v0_t1
 BV bnd x55_v0_t1
 BV bnd x56_v0_t1
 BV bnd x57_v0_t1
 BV bnd x58_v0_t1
 BV bnd x59_v0_t1
 BV bnd x60_v1_t1
 BV bnd x61_v1_t1
 BV bnd x62_v1_t1
 BV bnd x63_v1_t1
 BV bnd x64_v1_t1
 BV bnd x65_v1_t1
 BV bnd x66_v1_t1
 BV bnd x67_v2_t1
 BV bnd x68_v2_t1
 BV bnd x69_v2_t1
 BV bnd x70_v2_t1
 BV bnd x71_v2_t1
 BV bnd x72_v2_t1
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
 BV bnd x88_v5_t1
 BV bnd x89_v5_t1
 BV bnd x90_v5_t1
 BV bnd x91_v5_t1
 BV bnd x92_v5_t1
 BV bnd x93_v5_t1
 BV bnd x94_v5_t1
 BV bnd x95_v6_t1
 BV bnd x96_v6_t1
 BV bnd x97_v6_t1
 BV bnd x98_v6_t1
 BV bnd x99_v6_t1
 BV bnd x100_v6_t1
 BV bnd x101_v6_t1
 BV bnd x102_v6_t1
 BV bnd x103_v0_t0
 BV bnd x104_v0_t0
 BV bnd x105_v0_t0
 BV bnd x106_v0_t0
 BV bnd x107_v0_t0
 BV bnd x108_v1_t0
 BV bnd x109_v1_t0
 BV bnd x110_v1_t0
 BV bnd x111_v1_t0
 BV bnd x112_v1_t0
 BV bnd x113_v2_t0
 BV bnd x114_v2_t0
 BV bnd x115_v2_t0
 BV bnd x116_v2_t0
 BV bnd x117_v2_t0
 BV bnd x118_v3_t0
 BV bnd x119_v3_t0
 BV bnd x120_v3_t0
 BV bnd x121_v3_t0
 BV bnd x122_v3_t0
 BV bnd x123_v4_t0
 BV bnd x124_v4_t0
 BV bnd x125_v4_t0
 BV bnd x126_v4_t0
 BV bnd x127_v4_t0
 BV bnd x128_v5_t0
 BV bnd x129_v5_t0
 BV bnd x130_v5_t0
 BV bnd x131_v5_t0
 BV bnd x132_v5_t0
 BV bnd x133_v6_t0
 BV bnd x134_v6_t0
 BV bnd x135_v6_t0
 BV bnd x136_v6_t0
 BV bnd x137_v6_t0
 BV bnd x138_v0_t1
 BV bnd x139_v0_t1
 BV bnd x140_v0_t1
 BV bnd x141_v0_t1
 BV bnd x142_v0_t1
 BV bnd x143_v1_t1
 BV bnd x144_v1_t1
 BV bnd x145_v1_t1
 BV bnd x146_v1_t1
 BV bnd x147_v1_t1
 BV bnd x148_v2_t1
 BV bnd x149_v2_t1
 BV bnd x150_v2_t1
 BV bnd x151_v2_t1
 BV bnd x152_v2_t1
 BV bnd x153_v3_t1
 BV bnd x154_v3_t1
 BV bnd x155_v3_t1
 BV bnd x156_v3_t1
 BV bnd x157_v3_t1
 BV bnd x158_v4_t1
 BV bnd x159_v4_t1
 BV bnd x160_v4_t1
 BV bnd x161_v4_t1
 BV bnd x162_v4_t1
 BV bnd x163_v5_t1
 BV bnd x164_v5_t1
 BV bnd x165_v5_t1
 BV bnd x166_v5_t1
 BV bnd x167_v5_t1
 BV bnd x168_v6_t1
 BV bnd x169_v6_t1
 BV bnd x170_v6_t1
 BV bnd x171_v6_t1
 BV bnd x172_v6_t1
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
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 UP bnd z_t1_5 1.0
 UP bnd z_t1_6 1.0
 UP bnd z_t1_7 1.0
 BV bnd tot_t1_0
ENDATA
