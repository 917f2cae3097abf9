NAME teams-43-minmax-length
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
 L window_x103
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.1773608084333714
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.7747205151452145
 x1_v0_t0 obj 0.09231848500499486
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.7826454573222601
 x2_v0_t0 obj 0.0786910197091074
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.7894735955235652
 x3_v0_t0 obj 0.17238803604189779
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.7750529796018202
 x4_v0_t0 obj 0.1737864852858467
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.7749533963206311
 x5_v0_t0 obj 0.1764987015676904
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.7747749746066737
 x6_v0_t0 obj 0.17499135517637057
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.7748705884043644
 x7_v0_t0 obj 0.1710686523425671
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.7751557347102325
 x8_v1_t0 obj 0.2621000242495849
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.6796688052840697
 x9_v1_t0 obj 0.2621000242495849
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.6796688052840697
 x10_v1_t0 obj 0.2621000242495849
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.6796688052840697
 x11_v1_t0 obj 0.2621000242495849
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.6796688052840697
 x12_v1_t0 obj 0.2621000242495849
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.6796688052840697
 x13_v2_t0 obj 0.14465483585800762
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x13_v2_t0 bottleneck_x13 0.784373601782864
 x14_v2_t0 obj 0.08520778083363213
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.7803149839421263
 x15_v2_t0 obj 0.06025541416173194
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.801017782950347
 x16_v2_t0 obj 0.12354912840182963
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.7861054093313041
 x17_v2_t0 obj 0.12958886067610606
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.785708664125891
 x18_v2_t0 obj 0.15192848577925927
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.7839552607507185
 x19_v2_t0 obj 0.1241752985448504
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.786410909971987
 x20_v3_t0 obj 0.12715710821232817
 x20_v3_t0 one_v3 1.0
 x20_v3_t0 teammax_t0 1.0
 x20_v3_t0 teammin_t0 -1.0
 x20_v3_t0 slots_t0 -1.0
 x20_v3_t0 window_x20 1.0
 x20_v3_t0 bottleneck_x20 0.7808637047789665
 x21_v3_t0 obj 0.13232048436585786
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x21_v3_t0 bottleneck_x21 0.7691099525279512
 x22_v3_t0 obj 0.13581193818780396
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.7800943442045464
 x23_v3_t0 obj 0.12716725070166682
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.780857822869063
 x24_v3_t0 obj 0.12732791648442945
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.7806165207046165
 x25_v3_t0 obj 0.13484035098506753
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.7801338298342091
 x26_v3_t0 obj 0.13772167334648172
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.7800691694064993
 x27_v3_t0 obj 0.1269937392142224
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.7808567236056416
 x28_v3_t0 obj 0.13177295946519135
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.7803837714284964
 x29_v4_t0 obj 0.19769140770018093
 x29_v4_t0 one_v4 1.0
 x29_v4_t0 teammax_t0 1.0
 x29_v4_t0 teammin_t0 -1.0
 x29_v4_t0 slots_t0 -1.0
 x29_v4_t0 window_x29 1.0
 x29_v4_t0 bottleneck_x29 0.7913440714099158
 x30_v4_t0 obj 0.19769140770018093
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.7913440714099158
 x31_v4_t0 obj 0.19769140770018093
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.7913440714099158
 x32_v4_t0 obj 0.19769140770018093
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.7913440714099158
 x33_v4_t0 obj 0.19769140770018093
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.7913440714099158
 x34_v4_t0 obj 0.19769140770018093
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.7913440714099158
 x35_v4_t0 obj 0.19769140770018093
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.7913440714099158
 x36_v5_t0 obj 0.29867189160852714
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x36_v5_t0 bottleneck_x36 0.8156191044645213
 x37_v5_t0 obj 0.281863595524881
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x37_v5_t0 bottleneck_x37 0.8098697258277714
 x38_v5_t0 obj 0.27577582583841326
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x38_v5_t0 bottleneck_x38 0.8185553891546161
 x39_v5_t0 obj 0.28036395085730775
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x39_v5_t0 bottleneck_x39 0.8177547699999954
 x40_v5_t0 obj 0.29586946454970664
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.8158279360522833
 x41_v5_t0 obj 0.3604460411052503
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x41_v5_t0 bottleneck_x41 0.9199235487602021
 x42_v5_t0 obj 0.33751710048695954
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x42_v5_t0 bottleneck_x42 0.9202608508537502
 x43_v5_t0 obj 0.2602221762569431
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x43_v5_t0 bottleneck_x43 0.8209453217612392
 x44_v6_t0 obj 0.09905395859391608
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x44_v6_t0 bottleneck_x44 0.8962750169942828
 x45_v6_t0 obj 0.05349156137651631
 x45_v6_t0 one_v6 1.0
 x45_v6_t0 teammax_t0 1.0
 x45_v6_t0 teammin_t0 -1.0
 x45_v6_t0 slots_t0 -1.0
 x45_v6_t0 window_x45 1.0
 x45_v6_t0 bottleneck_x45 0.8923664287787184
 x46_v6_t0 obj 0.037361350748993515
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x46_v6_t0 bottleneck_x46 0.9139614857704067
 x47_v6_t0 obj 0.09995760800793027
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x47_v6_t0 bottleneck_x47 0.8961946778439119
 x48_v6_t0 obj 0.09741356046953507
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x48_v6_t0 bottleneck_x48 0.8963711117909783
 x49_v6_t0 obj 0.09531213623776512
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x49_v6_t0 bottleneck_x49 0.8966539080377964
 x50_v6_t0 obj 0.09579043175634167
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x50_v6_t0 bottleneck_x50 0.8966701717213043
 x51_v6_t0 obj 0.09502912351008898
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x51_v6_t0 bottleneck_x51 0.8966786968053196
 x52_v0_t1 obj 0.15128104614789092
 x52_v0_t1 one_v0 1.0
 x52_v0_t1 teammax_t1 1.0
 x52_v0_t1 teammin_t1 -1.0
 x52_v0_t1 slots_t1 -1.0
 x52_v0_t1 window_x52 1.0
 x52_v0_t1 bottleneck_x52 0.7311000629018107
 x53_v0_t1 obj 0.14786614112840762
 x53_v0_t1 one_v0 1.0
 x53_v0_t1 teammax_t1 1.0
 x53_v0_t1 teammin_t1 -1.0
 x53_v0_t1 slots_t1 -1.0
 x53_v0_t1 window_x53 1.0
 x53_v0_t1 bottleneck_x53 0.7219576984634595
 x54_v0_t1 obj 0.15384551007975916
 x54_v0_t1 one_v0 1.0
 x54_v0_t1 teammax_t1 1.0
 x54_v0_t1 teammin_t1 -1.0
 x54_v0_t1 slots_t1 -1.0
 x54_v0_t1 window_x54 1.0
 x54_v0_t1 bottleneck_x54 0.7308075976631123
 x55_v0_t1 obj 0.14550742050581417
 x55_v0_t1 one_v0 1.0
 x55_v0_t1 teammax_t1 1.0
 x55_v0_t1 teammin_t1 -1.0
 x55_v0_t1 slots_t1 -1.0
 x55_v0_t1 window_x55 1.0
 x55_v0_t1 bottleneck_x55 0.7325613019486271
 x56_v0_t1 obj 0.14712316021781713
 x56_v0_t1 one_v0 1.0
 x56_v0_t1 teammax_t1 1.0
 x56_v0_t1 teammin_t1 -1.0
 x56_v0_t1 slots_t1 -1.0
 x56_v0_t1 window_x56 1.0
 x56_v0_t1 bottleneck_x56 0.7324119479842114
 x57_v0_t1 obj 0.08765230092624743
 x57_v0_t1 one_v0 1.0
 x57_v0_t1 teammax_t1 1.0
 x57_v0_t1 teammin_t1 -1.0
 x57_v0_t1 slots_t1 -1.0
 x57_v0_t1 window_x57 1.0
 x57_v0_t1 bottleneck_x57 0.7445770114210297
 x58_v0_t1 obj 0.14849942607490824
 x58_v0_t1 one_v0 1.0
 x58_v0_t1 teammax_t1 1.0
 x58_v0_t1 teammin_t1 -1.0
 x58_v0_t1 slots_t1 -1.0
 x58_v0_t1 window_x58 1.0
 x58_v0_t1 bottleneck_x58 0.7323027355118071
 x59_v0_t1 obj 0.1582132976333609
 x59_v0_t1 one_v0 1.0
 x59_v0_t1 teammax_t1 1.0
 x59_v0_t1 teammin_t1 -1.0
 x59_v0_t1 slots_t1 -1.0
 x59_v0_t1 window_x59 1.0
 x59_v0_t1 bottleneck_x59 0.7304112898771569
 x60_v1_t1 obj 0.4060155008336752
 x60_v1_t1 one_v1 1.0
 x60_v1_t1 teammax_t1 1.0
 x60_v1_t1 teammin_t1 -1.0
 x60_v1_t1 slots_t1 -1.0
 x60_v1_t1 window_x60 1.0
 x60_v1_t1 bottleneck_x60 0.6033239836349
 x61_v1_t1 obj 0.4060155008336752
 x61_v1_t1 one_v1 1.0
 x61_v1_t1 teammax_t1 1.0
 x61_v1_t1 teammin_t1 -1.0
 x61_v1_t1 slots_t1 -1.0
 x61_v1_t1 window_x61 1.0
 x61_v1_t1 bottleneck_x61 0.6033239836349
 x62_v1_t1 obj 0.4060155008336752
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x62_v1_t1 bottleneck_x62 0.6033239836349
 x63_v1_t1 obj 0.4060155008336752
 x63_v1_t1 one_v1 1.0
 x63_v1_t1 teammax_t1 1.0
 x63_v1_t1 teammin_t1 -1.0
 x63_v1_t1 slots_t1 -1.0
 x63_v1_t1 window_x63 1.0
 x63_v1_t1 bottleneck_x63 0.6033239836349
 x64_v1_t1 obj 0.4060155008336752
 x64_v1_t1 one_v1 1.0
 x64_v1_t1 teammax_t1 1.0
 x64_v1_t1 teammin_t1 -1.0
 x64_v1_t1 slots_t1 -1.0
 x64_v1_t1 window_x64 1.0
 x64_v1_t1 bottleneck_x64 0.6033239836349
 x65_v2_t1 obj 0.11619752394848334
 x65_v2_t1 one_v2 1.0
 x65_v2_t1 teammax_t1 1.0
 x65_v2_t1 teammin_t1 -1.0
 x65_v2_t1 slots_t1 -1.0
 x65_v2_t1 window_x65 1.0
 x65_v2_t1 bottleneck_x65 0.7469919742424105
 x66_v2_t1 obj 0.08598239639417754
 x66_v2_t1 one_v2 1.0
 x66_v2_t1 teammax_t1 1.0
 x66_v2_t1 teammin_t1 -1.0
 x66_v2_t1 slots_t1 -1.0
 x66_v2_t1 window_x66 1.0
 x66_v2_t1 bottleneck_x66 0.732441505302068
 x67_v2_t1 obj 0.06275863635127034
 x67_v2_t1 one_v2 1.0
 x67_v2_t1 teammax_t1 1.0
 x67_v2_t1 teammin_t1 -1.0
 x67_v2_t1 slots_t1 -1.0
 x67_v2_t1 window_x67 1.0
 x67_v2_t1 bottleneck_x67 0.7595211428098863
 x68_v2_t1 obj 0.12580585339071548
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x68_v2_t1 bottleneck_x68 0.746057292271437
 x69_v2_t1 obj 0.13186585624342684
 x69_v2_t1 one_v2 1.0
 x69_v2_t1 teammax_t1 1.0
 x69_v2_t1 teammin_t1 -1.0
 x69_v2_t1 slots_t1 -1.0
 x69_v2_t1 window_x69 1.0
 x69_v2_t1 bottleneck_x69 0.7456897130861532
 x70_v2_t1 obj 0.15426583546929745
 x70_v2_t1 one_v2 1.0
 x70_v2_t1 teammax_t1 1.0
 x70_v2_t1 teammin_t1 -1.0
 x70_v2_t1 slots_t1 -1.0
 x70_v2_t1 window_x70 1.0
 x70_v2_t1 bottleneck_x70 0.7436460421145316
 x71_v2_t1 obj 0.13408760311137408
 x71_v2_t1 one_v2 1.0
 x71_v2_t1 teammax_t1 1.0
 x71_v2_t1 teammin_t1 -1.0
 x71_v2_t1 slots_t1 -1.0
 x71_v2_t1 window_x71 1.0
 x71_v2_t1 bottleneck_x71 0.7448968805086712
 x72_v3_t1 obj 0.1390081571847974
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x72_v3_t1 bottleneck_x72 0.7394733085816518
 x73_v3_t1 obj 0.12860906350332862
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x73_v3_t1 bottleneck_x73 0.7199852811455896
 x74_v3_t1 obj 0.1255694054430343
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x74_v3_t1 bottleneck_x74 0.7406367121777683
 x75_v3_t1 obj 0.13901550287535533
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x75_v3_t1 bottleneck_x75 0.7394654014688625
 x76_v3_t1 obj 0.1392383898730519
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x76_v3_t1 bottleneck_x76 0.7395005269101482
 x77_v3_t1 obj 0.13943998406548933
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x77_v3_t1 bottleneck_x77 0.7395418504264556
 x78_v3_t1 obj 0.13804202600815202
 x78_v3_t1 one_v3 1.0
 x78_v3_t1 teammax_t1 1.0
 x78_v3_t1 teammin_t1 -1.0
 x78_v3_t1 slots_t1 -1.0
 x78_v3_t1 window_x78 1.0
 x78_v3_t1 bottleneck_x78 0.7393573735218941
 x79_v3_t1 obj 0.1387821580989439
 x79_v3_t1 one_v3 1.0
 x79_v3_t1 teammax_t1 1.0
 x79_v3_t1 teammin_t1 -1.0
 x79_v3_t1 slots_t1 -1.0
 x79_v3_t1 window_x79 1.0
 x79_v3_t1 bottleneck_x79 0.7394513489932419
 x80_v3_t1 obj 0.1254611124558293
 x80_v3_t1 one_v3 1.0
 x80_v3_t1 teammax_t1 1.0
 x80_v3_t1 teammin_t1 -1.0
 x80_v3_t1 slots_t1 -1.0
 x80_v3_t1 window_x80 1.0
 x80_v3_t1 bottleneck_x80 0.7406433057558375
 x81_v4_t1 obj 0.9158981443183581
 x81_v4_t1 one_v4 1.0
 x81_v4_t1 teammax_t1 1.0
 x81_v4_t1 teammin_t1 -1.0
 x81_v4_t1 slots_t1 -1.0
 x81_v4_t1 window_x81 1.0
 x81_v4_t1 bottleneck_x81 0.7155123214428141
 x82_v4_t1 obj 0.9993354704485505
 x82_v4_t1 one_v4 1.0
 x82_v4_t1 teammax_t1 1.0
 x82_v4_t1 teammin_t1 -1.0
 x82_v4_t1 slots_t1 -1.0
 x82_v4_t1 window_x82 1.0
 x82_v4_t1 bottleneck_x82 0.715076884382891
 x83_v4_t1 obj 1.0
 x83_v4_t1 one_v4 1.0
 x83_v4_t1 teammax_t1 1.0
 x83_v4_t1 teammin_t1 -1.0
 x83_v4_t1 slots_t1 -1.0
 x83_v4_t1 window_x83 1.0
 x83_v4_t1 bottleneck_x83 0.7150751853249548
 x84_v4_t1 obj 0.22179848285849688
 x84_v4_t1 one_v4 1.0
 x84_v4_t1 teammax_t1 1.0
 x84_v4_t1 teammin_t1 -1.0
 x84_v4_t1 slots_t1 -1.0
 x84_v4_t1 window_x84 1.0
 x84_v4_t1 bottleneck_x84 0.7204746749999242
 x85_v4_t1 obj 0.6339710127724193
 x85_v4_t1 one_v4 1.0
 x85_v4_t1 teammax_t1 1.0
 x85_v4_t1 teammin_t1 -1.0
 x85_v4_t1 slots_t1 -1.0
 x85_v4_t1 window_x85 1.0
 x85_v4_t1 bottleneck_x85 0.7195298864294909
 x86_v4_t1 obj 0.624097092800669
 x86_v4_t1 one_v4 1.0
 x86_v4_t1 teammax_t1 1.0
 x86_v4_t1 teammin_t1 -1.0
 x86_v4_t1 slots_t1 -1.0
 x86_v4_t1 window_x86 1.0
 x86_v4_t1 bottleneck_x86 0.719528111287543
 x87_v4_t1 obj 0.22611928000885068
 x87_v4_t1 one_v4 1.0
 x87_v4_t1 teammax_t1 1.0
 x87_v4_t1 teammin_t1 -1.0
 x87_v4_t1 slots_t1 -1.0
 x87_v4_t1 window_x87 1.0
 x87_v4_t1 bottleneck_x87 0.7189431072448896
 x88_v5_t1 obj 0.3010472650519288
 x88_v5_t1 one_v5 1.0
 x88_v5_t1 teammax_t1 1.0
 x88_v5_t1 teammin_t1 -1.0
 x88_v5_t1 slots_t1 -1.0
 x88_v5_t1 window_x88 1.0
 x88_v5_t1 bottleneck_x88 0.7537646482551943
 x89_v5_t1 obj 0.2842920274583935
 x89_v5_t1 one_v5 1.0
 x89_v5_t1 teammax_t1 1.0
 x89_v5_t1 teammin_t1 -1.0
 x89_v5_t1 slots_t1 -1.0
 x89_v5_t1 window_x89 1.0
 x89_v5_t1 bottleneck_x89 0.7438253045650794
 x90_v5_t1 obj 0.27935188443269854
 x90_v5_t1 one_v5 1.0
 x90_v5_t1 teammax_t1 1.0
 x90_v5_t1 teammin_t1 -1.0
 x90_v5_t1 slots_t1 -1.0
 x90_v5_t1 window_x90 1.0
 x90_v5_t1 bottleneck_x90 0.7565795581227938
 x91_v5_t1 obj 0.30765835072352216
 x91_v5_t1 one_v5 1.0
 x91_v5_t1 teammax_t1 1.0
 x91_v5_t1 teammin_t1 -1.0
 x91_v5_t1 slots_t1 -1.0
 x91_v5_t1 window_x91 1.0
 x91_v5_t1 bottleneck_x91 0.7531472372880758
 x92_v5_t1 obj 0.3018817396786913
 x92_v5_t1 one_v5 1.0
 x92_v5_t1 teammax_t1 1.0
 x92_v5_t1 teammin_t1 -1.0
 x92_v5_t1 slots_t1 -1.0
 x92_v5_t1 window_x92 1.0
 x92_v5_t1 bottleneck_x92 0.7535820078861157
 x93_v5_t1 obj 0.3189125380721872
 x93_v5_t1 one_v5 1.0
 x93_v5_t1 teammax_t1 1.0
 x93_v5_t1 teammin_t1 -1.0
 x93_v5_t1 slots_t1 -1.0
 x93_v5_t1 window_x93 1.0
 x93_v5_t1 bottleneck_x93 0.8788479869378322
 x94_v5_t1 obj 0.3319391315241771
 x94_v5_t1 one_v5 1.0
 x94_v5_t1 teammax_t1 1.0
 x94_v5_t1 teammin_t1 -1.0
 x94_v5_t1 slots_t1 -1.0
 x94_v5_t1 window_x94 1.0
 x94_v5_t1 bottleneck_x94 0.8788290189740234
 x95_v5_t1 obj 0.28575838596808034
 x95_v5_t1 one_v5 1.0
 x95_v5_t1 teammax_t1 1.0
 x95_v5_t1 teammin_t1 -1.0
 x95_v5_t1 slots_t1 -1.0
 x95_v5_t1 window_x95 1.0
 x95_v5_t1 bottleneck_x95 0.756031037484347
 x96_v6_t1 obj 0.0740068755140573
 x96_v6_t1 one_v6 1.0
 x96_v6_t1 teammax_t1 1.0
 x96_v6_t1 teammin_t1 -1.0
 x96_v6_t1 slots_t1 -1.0
 x96_v6_t1 window_x96 1.0
 x96_v6_t1 bottleneck_x96 0.8591676024307362
 x97_v6_t1 obj 0.05840152687696606
 x97_v6_t1 one_v6 1.0
 x97_v6_t1 teammax_t1 1.0
 x97_v6_t1 teammin_t1 -1.0
 x97_v6_t1 slots_t1 -1.0
 x97_v6_t1 window_x97 1.0
 x97_v6_t1 bottleneck_x97 0.8423109129038466
 x98_v6_t1 obj 0.046837104549565994
 x98_v6_t1 one_v6 1.0
 x98_v6_t1 teammax_t1 1.0
 x98_v6_t1 teammin_t1 -1.0
 x98_v6_t1 slots_t1 -1.0
 x98_v6_t1 window_x98 1.0
 x98_v6_t1 bottleneck_x98 0.8437722571655538
 x99_v6_t1 obj 0.046627796160032514
 x99_v6_t1 one_v6 1.0
 x99_v6_t1 teammax_t1 1.0
 x99_v6_t1 teammin_t1 -1.0
 x99_v6_t1 slots_t1 -1.0
 x99_v6_t1 window_x99 1.0
 x99_v6_t1 bottleneck_x99 0.8448704370849335
 x100_v6_t1 obj 0.09300431952163805
 x100_v6_t1 one_v6 1.0
 x100_v6_t1 teammax_t1 1.0
 x100_v6_t1 teammin_t1 -1.0
 x100_v6_t1 slots_t1 -1.0
 x100_v6_t1 window_x100 1.0
 x100_v6_t1 bottleneck_x100 0.8564804793816001
 x101_v6_t1 obj 0.09103331625611978
 x101_v6_t1 one_v6 1.0
 x101_v6_t1 teammax_t1 1.0
 x101_v6_t1 teammin_t1 -1.0
 x101_v6_t1 slots_t1 -1.0
 x101_v6_t1 window_x101 1.0
 x101_v6_t1 bottleneck_x101 0.8564346787500591
 x102_v6_t1 obj 0.10391378056542397
 x102_v6_t1 one_v6 1.0
 x102_v6_t1 teammax_t1 1.0
 x102_v6_t1 teammin_t1 -1.0
 x102_v6_t1 slots_t1 -1.0
 x102_v6_t1 window_x102 1.0
 x102_v6_t1 bottleneck_x102 0.8553605425883642
 x103_v6_t1 obj 0.10308317703831757
 x103_v6_t1 one_v6 1.0
 x103_v6_t1 teammax_t1 1.0
 x103_v6_t1 teammin_t1 -1.0
 x103_v6_t1 slots_t1 -1.0
 x103_v6_t1 window_x103 1.0
 x103_v6_t1 bottleneck_x103 0.8553675234675788
 x104_v0_t0 obj 0.03341092754512995
 x104_v0_t0 one_v0 1.0
 x104_v0_t0 teammax_t0 1.0
 x104_v0_t0 teammin_t0 -1.0
 x104_v0_t0 slots_t0 -1.0
 x104_v0_t0 window_x104 1.0
 x104_v0_t0 bottleneck_x104 0.9561645855030585
 x105_v0_t0 obj 0.03341092754512995
 x105_v0_t0 one_v0 1.0
 x105_v0_t0 teammax_t0 1.0
 x105_v0_t0 teammin_t0 -1.0
 x105_v0_t0 slots_t0 -1.0
 x105_v0_t0 window_x105 1.0
 x105_v0_t0 bottleneck_x105 0.9561645855030585
 x106_v0_t0 obj 0.03341092754512995
 x106_v0_t0 one_v0 1.0
 x106_v0_t0 teammax_t0 1.0
 x106_v0_t0 teammin_t0 -1.0
 x106_v0_t0 slots_t0 -1.0
 x106_v0_t0 window_x106 1.0
 x106_v0_t0 bottleneck_x106 0.9561645855030585
 x107_v0_t0 obj 0.03341092754512995
 x107_v0_t0 one_v0 1.0
 x107_v0_t0 teammax_t0 1.0
 x107_v0_t0 teammin_t0 -1.0
 x107_v0_t0 slots_t0 -1.0
 x107_v0_t0 window_x107 1.0
 x107_v0_t0 bottleneck_x107 0.9561645855030585
 x108_v0_t0 obj 0.03341092754512995
 x108_v0_t0 one_v0 1.0
 x108_v0_t0 teammax_t0 1.0
 x108_v0_t0 teammin_t0 -1.0
 x108_v0_t0 slots_t0 -1.0
 x108_v0_t0 window_x108 1.0
 x108_v0_t0 bottleneck_x108 0.9561645855030585
 x109_v1_t0 obj 0.2621000242495849
 x109_v1_t0 one_v1 1.0
 x109_v1_t0 teammax_t0 1.0
 x109_v1_t0 teammin_t0 -1.0
 x109_v1_t0 slots_t0 -1.0
 x109_v1_t0 window_x109 1.0
 x109_v1_t0 bottleneck_x109 0.6796688052840697
 x110_v1_t0 obj 0.2621000242495849
 x110_v1_t0 one_v1 1.0
 x110_v1_t0 teammax_t0 1.0
 x110_v1_t0 teammin_t0 -1.0
 x110_v1_t0 slots_t0 -1.0
 x110_v1_t0 window_x110 1.0
 x110_v1_t0 bottleneck_x110 0.6796688052840697
 x111_v1_t0 obj 0.2621000242495849
 x111_v1_t0 one_v1 1.0
 x111_v1_t0 teammax_t0 1.0
 x111_v1_t0 teammin_t0 -1.0
 x111_v1_t0 slots_t0 -1.0
 x111_v1_t0 window_x111 1.0
 x111_v1_t0 bottleneck_x111 0.6796688052840697
 x112_v1_t0 obj 0.2621000242495849
 x112_v1_t0 one_v1 1.0
 x112_v1_t0 teammax_t0 1.0
 x112_v1_t0 teammin_t0 -1.0
 x112_v1_t0 slots_t0 -1.0
 x112_v1_t0 window_x112 1.0
 x112_v1_t0 bottleneck_x112 0.6796688052840697
 x113_v1_t0 obj 0.2621000242495849
 x113_v1_t0 one_v1 1.0
 x113_v1_t0 teammax_t0 1.0
 x113_v1_t0 teammin_t0 -1.0
 x113_v1_t0 slots_t0 -1.0
 x113_v1_t0 window_x113 1.0
 x113_v1_t0 bottleneck_x113 0.6796688052840697
 x114_v2_t0 obj 0.06590142943967199
 x114_v2_t0 one_v2 1.0
 x114_v2_t0 teammax_t0 1.0
 x114_v2_t0 teammin_t0 -1.0
 x114_v2_t0 slots_t0 -1.0
 x114_v2_t0 window_x114 1.0
 x114_v2_t0 bottleneck_x114 0.9770457685442868
 x115_v2_t0 obj 0.05142653546502734
 x115_v2_t0 one_v2 1.0
 x115_v2_t0 teammax_t0 1.0
 x115_v2_t0 teammin_t0 -1.0
 x115_v2_t0 slots_t0 -1.0
 x115_v2_t0 window_x115 1.0
 x115_v2_t0 bottleneck_x115 0.9991467475578253
 x116_v2_t0 obj 0.05190151749722262
 x116_v2_t0 one_v2 1.0
 x116_v2_t0 teammax_t0 1.0
 x116_v2_t0 teammin_t0 -1.0
 x116_v2_t0 slots_t0 -1.0
 x116_v2_t0 window_x116 1.0
 x116_v2_t0 bottleneck_x116 1.0
 x117_v2_t0 obj 0.06635735436231577
 x117_v2_t0 one_v2 1.0
 x117_v2_t0 teammax_t0 1.0
 x117_v2_t0 teammin_t0 -1.0
 x117_v2_t0 slots_t0 -1.0
 x117_v2_t0 window_x117 1.0
 x117_v2_t0 bottleneck_x117 0.9781667768275073
 x118_v2_t0 obj 0.07340426113582706
 x118_v2_t0 one_v2 1.0
 x118_v2_t0 teammax_t0 1.0
 x118_v2_t0 teammin_t0 -1.0
 x118_v2_t0 slots_t0 -1.0
 x118_v2_t0 window_x118 1.0
 x118_v2_t0 bottleneck_x118 0.9848004585129179
 x119_v3_t0 obj 0.10684701590661222
 x119_v3_t0 one_v3 1.0
 x119_v3_t0 teammax_t0 1.0
 x119_v3_t0 teammin_t0 -1.0
 x119_v3_t0 slots_t0 -1.0
 x119_v3_t0 window_x119 1.0
 x119_v3_t0 bottleneck_x119 0.9335224137266109
 x120_v3_t0 obj 0.10684701590661222
 x120_v3_t0 one_v3 1.0
 x120_v3_t0 teammax_t0 1.0
 x120_v3_t0 teammin_t0 -1.0
 x120_v3_t0 slots_t0 -1.0
 x120_v3_t0 window_x120 1.0
 x120_v3_t0 bottleneck_x120 0.9335224137266109
 x121_v3_t0 obj 0.10684701590661222
 x121_v3_t0 one_v3 1.0
 x121_v3_t0 teammax_t0 1.0
 x121_v3_t0 teammin_t0 -1.0
 x121_v3_t0 slots_t0 -1.0
 x121_v3_t0 window_x121 1.0
 x121_v3_t0 bottleneck_x121 0.9335224137266109
 x122_v3_t0 obj 0.10684701590661222
 x122_v3_t0 one_v3 1.0
 x122_v3_t0 teammax_t0 1.0
 x122_v3_t0 teammin_t0 -1.0
 x122_v3_t0 slots_t0 -1.0
 x122_v3_t0 window_x122 1.0
 x122_v3_t0 bottleneck_x122 0.9335224137266109
 x123_v3_t0 obj 0.10684701590661222
 x123_v3_t0 one_v3 1.0
 x123_v3_t0 teammax_t0 1.0
 x123_v3_t0 teammin_t0 -1.0
 x123_v3_t0 slots_t0 -1.0
 x123_v3_t0 window_x123 1.0
 x123_v3_t0 bottleneck_x123 0.9335224137266109
 x124_v4_t0 obj 0.19769140770018093
 x124_v4_t0 one_v4 1.0
 x124_v4_t0 teammax_t0 1.0
 x124_v4_t0 teammin_t0 -1.0
 x124_v4_t0 slots_t0 -1.0
 x124_v4_t0 window_x124 1.0
 x124_v4_t0 bottleneck_x124 0.7913440714099158
 x125_v4_t0 obj 0.19769140770018093
 x125_v4_t0 one_v4 1.0
 x125_v4_t0 teammax_t0 1.0
 x125_v4_t0 teammin_t0 -1.0
 x125_v4_t0 slots_t0 -1.0
 x125_v4_t0 window_x125 1.0
 x125_v4_t0 bottleneck_x125 0.7913440714099158
 x126_v4_t0 obj 0.19769140770018093
 x126_v4_t0 one_v4 1.0
 x126_v4_t0 teammax_t0 1.0
 x126_v4_t0 teammin_t0 -1.0
 x126_v4_t0 slots_t0 -1.0
 x126_v4_t0 window_x126 1.0
 x126_v4_t0 bottleneck_x126 0.7913440714099158
 x127_v4_t0 obj 0.19769140770018093
 x127_v4_t0 one_v4 1.0
 x127_v4_t0 teammax_t0 1.0
 x127_v4_t0 teammin_t0 -1.0
 x127_v4_t0 slots_t0 -1.0
 x127_v4_t0 window_x127 1.0
 x127_v4_t0 bottleneck_x127 0.7913440714099158
 x128_v4_t0 obj 0.19769140770018093
 x128_v4_t0 one_v4 1.0
 x128_v4_t0 teammax_t0 1.0
 x128_v4_t0 teammin_t0 -1.0
 x128_v4_t0 slots_t0 -1.0
 x128_v4_t0 window_x128 1.0
 x128_v4_t0 bottleneck_x128 0.7913440714099158
 x129_v5_t0 obj 0.30095191121679893
 x129_v5_t0 one_v5 1.0
 x129_v5_t0 teammax_t0 1.0
 x129_v5_t0 teammin_t0 -1.0
 x129_v5_t0 slots_t0 -1.0
 x129_v5_t0 window_x129 1.0
 x129_v5_t0 bottleneck_x129 0.8708287527148242
 x130_v5_t0 obj 0.2515064227172304
 x130_v5_t0 one_v5 1.0
 x130_v5_t0 teammax_t0 1.0
 x130_v5_t0 teammin_t0 -1.0
 x130_v5_t0 slots_t0 -1.0
 x130_v5_t0 window_x130 1.0
 x130_v5_t0 bottleneck_x130 0.9332301893124051
 x131_v5_t0 obj 0.24739986248722573
 x131_v5_t0 one_v5 1.0
 x131_v5_t0 teammax_t0 1.0
 x131_v5_t0 teammin_t0 -1.0
 x131_v5_t0 slots_t0 -1.0
 x131_v5_t0 window_x131 1.0
 x131_v5_t0 bottleneck_x131 0.933198691720232
 x132_v5_t0 obj 0.30095191121679893
 x132_v5_t0 one_v5 1.0
 x132_v5_t0 teammax_t0 1.0
 x132_v5_t0 teammin_t0 -1.0
 x132_v5_t0 slots_t0 -1.0
 x132_v5_t0 window_x132 1.0
 x132_v5_t0 bottleneck_x132 0.8708287527148242
 x133_v5_t0 obj 0.30095191121679893
 x133_v5_t0 one_v5 1.0
 x133_v5_t0 teammax_t0 1.0
 x133_v5_t0 teammin_t0 -1.0
 x133_v5_t0 slots_t0 -1.0
 x133_v5_t0 window_x133 1.0
 x133_v5_t0 bottleneck_x133 0.8708287527148242
 x134_v6_t0 obj 0.23729584527421632
 x134_v6_t0 one_v6 1.0
 x134_v6_t0 teammax_t0 1.0
 x134_v6_t0 teammin_t0 -1.0
 x134_v6_t0 slots_t0 -1.0
 x134_v6_t0 window_x134 1.0
 x134_v6_t0 bottleneck_x134 0.9615448692566437
 x135_v6_t0 obj 0.23729584527421632
 x135_v6_t0 one_v6 1.0
 x135_v6_t0 teammax_t0 1.0
 x135_v6_t0 teammin_t0 -1.0
 x135_v6_t0 slots_t0 -1.0
 x135_v6_t0 window_x135 1.0
 x135_v6_t0 bottleneck_x135 0.9615448692566437
 x136_v6_t0 obj 0.23729584527421632
 x136_v6_t0 one_v6 1.0
 x136_v6_t0 teammax_t0 1.0
 x136_v6_t0 teammin_t0 -1.0
 x136_v6_t0 slots_t0 -1.0
 x136_v6_t0 window_x136 1.0
 x136_v6_t0 bottleneck_x136 0.9615448692566437
 x137_v6_t0 obj 0.23729584527421632
 x137_v6_t0 one_v6 1.0
 x137_v6_t0 teammax_t0 1.0
 x137_v6_t0 teammin_t0 -1.0
 x137_v6_t0 slots_t0 -1.0
 x137_v6_t0 window_x137 1.0
 x137_v6_t0 bottleneck_x137 0.9615448692566437
 x138_v6_t0 obj 0.23729584527421632
 x138_v6_t0 one_v6 1.0
 x138_v6_t0 teammax_t0 1.0
 x138_v6_t0 teammin_t0 -1.0
 x138_v6_t0 slots_t0 -1.0
 x138_v6_t0 window_x138 1.0
 x138_v6_t0 bottleneck_x138 0.9615448692566437
 x139_v0_t1 obj 0.2605059102676075
 x139_v0_t1 one_v0 1.0
 x139_v0_t1 teammax_t1 1.0
 x139_v0_t1 teammin_t1 -1.0
 x139_v0_t1 slots_t1 -1.0
 x139_v0_t1 window_x139 1.0
 x139_v0_t1 bottleneck_x139 0.7558497830052272
 x140_v0_t1 obj 0.2605059102676075
 x140_v0_t1 one_v0 1.0
 x140_v0_t1 teammax_t1 1.0
 x140_v0_t1 teammin_t1 -1.0
 x140_v0_t1 slots_t1 -1.0
 x140_v0_t1 window_x140 1.0
 x140_v0_t1 bottleneck_x140 0.7558497830052272
 x141_v0_t1 obj 0.2605059102676075
 x141_v0_t1 one_v0 1.0
 x141_v0_t1 teammax_t1 1.0
 x141_v0_t1 teammin_t1 -1.0
 x141_v0_t1 slots_t1 -1.0
 x141_v0_t1 window_x141 1.0
 x141_v0_t1 bottleneck_x141 0.7558497830052272
 x142_v0_t1 obj 0.2605059102676075
 x142_v0_t1 one_v0 1.0
 x142_v0_t1 teammax_t1 1.0
 x142_v0_t1 teammin_t1 -1.0
 x142_v0_t1 slots_t1 -1.0
 x142_v0_t1 window_x142 1.0
 x142_v0_t1 bottleneck_x142 0.7558497830052272
 x143_v0_t1 obj 0.2605059102676075
 x143_v0_t1 one_v0 1.0
 x143_v0_t1 teammax_t1 1.0
 x143_v0_t1 teammin_t1 -1.0
 x143_v0_t1 slots_t1 -1.0
 x143_v0_t1 window_x143 1.0
 x143_v0_t1 bottleneck_x143 0.7558497830052272
 x144_v1_t1 obj 0.4060155008336752
 x144_v1_t1 one_v1 1.0
 x144_v1_t1 teammax_t1 1.0
 x144_v1_t1 teammin_t1 -1.0
 x144_v1_t1 slots_t1 -1.0
 x144_v1_t1 window_x144 1.0
 x144_v1_t1 bottleneck_x144 0.6033239836349
 x145_v1_t1 obj 0.4060155008336752
 x145_v1_t1 one_v1 1.0
 x145_v1_t1 teammax_t1 1.0
 x145_v1_t1 teammin_t1 -1.0
 x145_v1_t1 slots_t1 -1.0
 x145_v1_t1 window_x145 1.0
 x145_v1_t1 bottleneck_x145 0.6033239836349
 x146_v1_t1 obj 0.4060155008336752
 x146_v1_t1 one_v1 1.0
 x146_v1_t1 teammax_t1 1.0
 x146_v1_t1 teammin_t1 -1.0
 x146_v1_t1 slots_t1 -1.0
 x146_v1_t1 window_x146 1.0
 x146_v1_t1 bottleneck_x146 0.6033239836349
 x147_v1_t1 obj 0.4060155008336752
 x147_v1_t1 one_v1 1.0
 x147_v1_t1 teammax_t1 1.0
 x147_v1_t1 teammin_t1 -1.0
 x147_v1_t1 slots_t1 -1.0
 x147_v1_t1 window_x147 1.0
 x147_v1_t1 bottleneck_x147 0.6033239836349
 x148_v1_t1 obj 0.4060155008336752
 x148_v1_t1 one_v1 1.0
 x148_v1_t1 teammax_t1 1.0
 x148_v1_t1 teammin_t1 -1.0
 x148_v1_t1 slots_t1 -1.0
 x148_v1_t1 window_x148 1.0
 x148_v1_t1 bottleneck_x148 0.6033239836349
 x149_v2_t1 obj 0.33962709145027015
 x149_v2_t1 one_v2 1.0
 x149_v2_t1 teammax_t1 1.0
 x149_v2_t1 teammin_t1 -1.0
 x149_v2_t1 slots_t1 -1.0
 x149_v2_t1 window_x149 1.0
 x149_v2_t1 bottleneck_x149 0.661451996526627
 x150_v2_t1 obj 0.33962709145027015
 x150_v2_t1 one_v2 1.0
 x150_v2_t1 teammax_t1 1.0
 x150_v2_t1 teammin_t1 -1.0
 x150_v2_t1 slots_t1 -1.0
 x150_v2_t1 window_x150 1.0
 x150_v2_t1 bottleneck_x150 0.661451996526627
 x151_v2_t1 obj 0.33962709145027015
 x151_v2_t1 one_v2 1.0
 x151_v2_t1 teammax_t1 1.0
 x151_v2_t1 teammin_t1 -1.0
 x151_v2_t1 slots_t1 -1.0
 x151_v2_t1 window_x151 1.0
 x151_v2_t1 bottleneck_x151 0.661451996526627
 x152_v2_t1 obj 0.33962709145027015
 x152_v2_t1 one_v2 1.0
 x152_v2_t1 teammax_t1 1.0
 x152_v2_t1 teammin_t1 -1.0
 x152_v2_t1 slots_t1 -1.0
 x152_v2_t1 window_x152 1.0
 x152_v2_t1 bottleneck_x152 0.661451996526627
 x153_v2_t1 obj 0.33962709145027015
 x153_v2_t1 one_v2 1.0
 x153_v2_t1 teammax_t1 1.0
 x153_v2_t1 teammin_t1 -1.0
 x153_v2_t1 slots_t1 -1.0
 x153_v2_t1 window_x153 1.0
 x153_v2_t1 bottleneck_x153 0.661451996526627
 x154_v3_t1 obj 0.30458777865401004
 x154_v3_t1 one_v3 1.0
 x154_v3_t1 teammax_t1 1.0
 x154_v3_t1 teammin_t1 -1.0
 x154_v3_t1 slots_t1 -1.0
 x154_v3_t1 window_x154 1.0
 x154_v3_t1 bottleneck_x154 0.6992530981512851
 x155_v3_t1 obj 0.30458777865401004
 x155_v3_t1 one_v3 1.0
 x155_v3_t1 teammax_t1 1.0
 x155_v3_t1 teammin_t1 -1.0
 x155_v3_t1 slots_t1 -1.0
 x155_v3_t1 window_x155 1.0
 x155_v3_t1 bottleneck_x155 0.6992530981512851
 x156_v3_t1 obj 0.30458777865401004
 x156_v3_t1 one_v3 1.0
 x156_v3_t1 teammax_t1 1.0
 x156_v3_t1 teammin_t1 -1.0
 x156_v3_t1 slots_t1 -1.0
 x156_v3_t1 window_x156 1.0
 x156_v3_t1 bottleneck_x156 0.6992530981512851
 x157_v3_t1 obj 0.30458777865401004
 x157_v3_t1 one_v3 1.0
 x157_v3_t1 teammax_t1 1.0
 x157_v3_t1 teammin_t1 -1.0
 x157_v3_t1 slots_t1 -1.0
 x157_v3_t1 window_x157 1.0
 x157_v3_t1 bottleneck_x157 0.6992530981512851
 x158_v3_t1 obj 0.30458777865401004
 x158_v3_t1 one_v3 1.0
 x158_v3_t1 teammax_t1 1.0
 x158_v3_t1 teammin_t1 -1.0
 x158_v3_t1 slots_t1 -1.0
 x158_v3_t1 window_x158 1.0
 x158_v3_t1 bottleneck_x158 0.6992530981512851
 x159_v4_t1 obj 0.28082987054106945
 x159_v4_t1 one_v4 1.0
 x159_v4_t1 teammax_t1 1.0
 x159_v4_t1 teammin_t1 -1.0
 x159_v4_t1 slots_t1 -1.0
 x159_v4_t1 window_x159 1.0
 x159_v4_t1 bottleneck_x159 0.9546995055722842
 x160_v4_t1 obj 0.27627633776902344
 x160_v4_t1 one_v4 1.0
 x160_v4_t1 teammax_t1 1.0
 x160_v4_t1 teammin_t1 -1.0
 x160_v4_t1 slots_t1 -1.0
 x160_v4_t1 window_x160 1.0
 x160_v4_t1 bottleneck_x160 0.9546680079801111
 x161_v4_t1 obj 0.27786067875841186
 x161_v4_t1 one_v4 1.0
 x161_v4_t1 teammax_t1 1.0
 x161_v4_t1 teammin_t1 -1.0
 x161_v4_t1 slots_t1 -1.0
 x161_v4_t1 window_x161 1.0
 x161_v4_t1 bottleneck_x161 0.956387450609178
 x162_v4_t1 obj 0.17745540537237872
 x162_v4_t1 one_v4 1.0
 x162_v4_t1 teammax_t1 1.0
 x162_v4_t1 teammin_t1 -1.0
 x162_v4_t1 slots_t1 -1.0
 x162_v4_t1 window_x162 1.0
 x162_v4_t1 bottleneck_x162 0.8929782919692676
 x163_v4_t1 obj 0.2737977433493335
 x163_v4_t1 one_v4 1.0
 x163_v4_t1 teammax_t1 1.0
 x163_v4_t1 teammin_t1 -1.0
 x163_v4_t1 slots_t1 -1.0
 x163_v4_t1 window_x163 1.0
 x163_v4_t1 bottleneck_x163 0.9747270459985564
 x164_v5_t1 obj 0.30115798050964737
 x164_v5_t1 one_v5 1.0
 x164_v5_t1 teammax_t1 1.0
 x164_v5_t1 teammin_t1 -1.0
 x164_v5_t1 slots_t1 -1.0
 x164_v5_t1 window_x164 1.0
 x164_v5_t1 bottleneck_x164 0.6527206874638952
 x165_v5_t1 obj 0.2517124920100788
 x165_v5_t1 one_v5 1.0
 x165_v5_t1 teammax_t1 1.0
 x165_v5_t1 teammin_t1 -1.0
 x165_v5_t1 slots_t1 -1.0
 x165_v5_t1 window_x165 1.0
 x165_v5_t1 bottleneck_x165 0.715122124061476
 x166_v5_t1 obj 0.24760593178007415
 x166_v5_t1 one_v5 1.0
 x166_v5_t1 teammax_t1 1.0
 x166_v5_t1 teammin_t1 -1.0
 x166_v5_t1 slots_t1 -1.0
 x166_v5_t1 window_x166 1.0
 x166_v5_t1 bottleneck_x166 0.7150906264693029
 x167_v5_t1 obj 0.30115798050964737
 x167_v5_t1 one_v5 1.0
 x167_v5_t1 teammax_t1 1.0
 x167_v5_t1 teammin_t1 -1.0
 x167_v5_t1 slots_t1 -1.0
 x167_v5_t1 window_x167 1.0
 x167_v5_t1 bottleneck_x167 0.6527206874638952
 x168_v5_t1 obj 0.30115798050964737
 x168_v5_t1 one_v5 1.0
 x168_v5_t1 teammax_t1 1.0
 x168_v5_t1 teammin_t1 -1.0
 x168_v5_t1 slots_t1 -1.0
 x168_v5_t1 window_x168 1.0
 x168_v5_t1 bottleneck_x168 0.6527206874638952
 x169_v6_t1 obj 0.23749697877561926
 x169_v6_t1 one_v6 1.0
 x169_v6_t1 teammax_t1 1.0
 x169_v6_t1 teammin_t1 -1.0
 x169_v6_t1 slots_t1 -1.0
 x169_v6_t1 window_x169 1.0
 x169_v6_t1 bottleneck_x169 0.7434368040057147
 x170_v6_t1 obj 0.23749697877561926
 x170_v6_t1 one_v6 1.0
 x170_v6_t1 teammax_t1 1.0
 x170_v6_t1 teammin_t1 -1.0
 x170_v6_t1 slots_t1 -1.0
 x170_v6_t1 window_x170 1.0
 x170_v6_t1 bottleneck_x170 0.7434368040057147
 x171_v6_t1 obj 0.23749697877561926
 x171_v6_t1 one_v6 1.0
 x171_v6_t1 teammax_t1 1.0
 x171_v6_t1 teammin_t1 -1.0
 x171_v6_t1 slots_t1 -1.0
 x171_v6_t1 window_x171 1.0
 x171_v6_t1 bottleneck_x171 0.7434368040057147
 x172_v6_t1 obj 0.23749697877561926
 x172_v6_t1 one_v6 1.0
 x172_v6_t1 teammax_t1 1.0
 x172_v6_t1 teammin_t1 -1.0
 x172_v6_t1 slots_t1 -1.0
 x172_v6_t1 window_x172 1.0
 x172_v6_t1 bottleneck_x172 0.7434368040057147
 x173_v6_t1 obj 0.23749697877561926
 x173_v6_t1 one_v6 1.0
 x173_v6_t1 teammax_t1 1.0
 x173_v6_t1 teammin_t1 -1.0
 x173_v6_t1 slots_t1 -1.0
 x173_v6_t1 window_x173 1.0
 x173_v6_t1 bottleneck_x173 0.7434368040057147
 y0 obj -6.666666666666667
 y0 teammax_t0 -7.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -3.3333333333333335
 y1 teammax_t1 -2.0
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
 tot_t1_0 window_x103 -1.0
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
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
 BV bnd x15_v2_t0
 BV bnd x16_v2_t0
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v3_t0
 BV bnd x21_v3_t0
 BV bnd x22_v3_t0
 BV bnd x23_v3_t0
 BV bnd x24_v3_t0
 BV bnd x25_v3_t0
 BV bnd x26_v3_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v4_t0
 BV bnd x30_v4_t0
 BV bnd x31_v4_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v5_t0
 BV bnd x37_v5_t0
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
 BV bnd x65_v2_t1
 BV bnd x66_v2_t1
 BV bnd x67_v2_t1
 BV bnd x68_v2_t1
 BV bnd x69_v2_t1
 BV bnd x70_v2_t1
 BV bnd x71_v2_t1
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
 BV bnd x88_v5_t1
 BV bnd x89_v5_t1
 BV bnd x90_v5_t1
 BV bnd x91_v5_t1
 BV bnd x92_v5_t1
 BV bnd x93_v5_t1
 BV bnd x94_v5_t1
 BV bnd x95_v5_t1
 BV bnd x96_v6_t1
 BV bnd x97_v6_t1
 BV bnd x98_v6_t1
 BV bnd x99_v6_t1
 BV bnd x100_v6_t1
 BV bnd x101_v6_t1
 BV bnd x102_v6_t1
 BV bnd x103_v6_t1
 BV bnd x104_v0_t0
 BV bnd x105_v0_t0
 BV bnd x106_v0_t0
 BV bnd x107_v0_t0
 BV bnd x108_v0_t0
 BV bnd x109_v1_t0
 BV bnd x110_v1_t0
 BV bnd x111_v1_t0
 BV bnd x112_v1_t0
 BV bnd x113_v1_t0
 BV bnd x114_v2_t0
 BV bnd x115_v2_t0
 BV bnd x116_v2_t0
 BV bnd x117_v2_t0
 BV bnd x118_v2_t0
 BV bnd x119_v3_t0
 BV bnd x120_v3_t0
 BV bnd x121_v3_t0
 BV bnd x122_v3_t0
 BV bnd x123_v3_t0
 BV bnd x124_v4_t0
 BV bnd x125_v4_t0
 BV bnd x126_v4_t0
 BV bnd x127_v4_t0
 BV bnd x128_v4_t0
 BV bnd x129_v5_t0
 BV bnd x130_v5_t0
 BV bnd x131_v5_t0
 BV bnd x132_v5_t0
 BV bnd x133_v5_t0
 BV bnd x134_v6_t0
 BV bnd x135_v6_t0
 BV bnd x136_v6_t0
 BV bnd x137_v6_t0
 BV bnd x138_v6_t0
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
 BV bnd tot_t1_0
ENDATA
