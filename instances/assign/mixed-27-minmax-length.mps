NAME mixed-27-minmax-length
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.10889205881251413
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.6496254450550456
 x1_v0_t0 obj 0.13813328842178477
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.6140929123012863
 x2_v0_t0 obj 0.10611635271581048
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.6657279476592465
 x3_v0_t0 obj 0.10693432993662078
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.6838853720878277
 x4_v0_t0 obj 0.10982109786274176
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.7173489834692417
 x5_v0_t0 obj 0.24948638510748897
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.7130888411060367
 x6_v0_t0 obj 0.14624674509222824
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.6729678838601075
 x7_v0_t0 obj 0.12288778810245167
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.6551239840742116
 x8_v0_t0 obj 0.1137414062177656
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.6493134534084793
 x9_v1_t0 obj 0.09799906111693349
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.7563861137514787
 x10_v1_t0 obj 0.11619424617909295
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.7200552341330592
 x11_v1_t0 obj 0.09365674381542924
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.7561090811894703
 x12_v1_t0 obj 0.09344713435516384
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.7632384146944846
 x13_v1_t0 obj 0.1121175846282314
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.7931362888988834
 x14_v1_t0 obj 0.10415173710771145
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.7736520606242231
 x15_v2_t0 obj 0.12442549551342627
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.6895685332633394
 x16_v2_t0 obj 0.1425403587657765
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.6601030001008661
 x17_v2_t0 obj 0.12268770794688288
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.6895028557484503
 x18_v2_t0 obj 0.14030691153953276
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.7747863345332929
 x19_v2_t0 obj 0.13040954222144105
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.7196550419750101
 x20_v2_t0 obj 0.1268097466502027
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.7013698110333234
 x21_v2_t0 obj 0.12279090246159403
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.6844470599641355
 x22_v3_t0 obj 0.12154925121140239
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.531819140260379
 x23_v3_t0 obj 0.1341421956196722
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.5143957742554148
 x24_v3_t0 obj 0.19346273237829098
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.7009866728298186
 x25_v3_t0 obj 0.13203914742879258
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.5809111988547049
 x26_v3_t0 obj 0.12086551872312057
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.5436804679250001
 x27_v3_t0 obj 0.1272757397786369
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.529850889648769
 x28_v3_t0 obj 0.1486023415261479
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.5367055688449914
 x29_v3_t0 obj 0.20958911368357971
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.555062324723713
 x30_v0_t1 obj 0.3383748415665682
 x30_v0_t1 one_v0 1.0
 x30_v0_t1 teammax_t1 1.0
 x30_v0_t1 teammin_t1 -1.0
 x30_v0_t1 slots_t1 -1.0
 x30_v0_t1 window_x30 1.0
 x30_v0_t1 bottleneck_x30 0.6417844014132166
 x31_v0_t1 obj 0.37190132699210865
 x31_v0_t1 one_v0 1.0
 x31_v0_t1 teammax_t1 1.0
 x31_v0_t1 teammin_t1 -1.0
 x31_v0_t1 slots_t1 -1.0
 x31_v0_t1 window_x31 1.0
 x31_v0_t1 bottleneck_x31 0.619299618838826
 x32_v0_t1 obj 0.34326996712726326
 x32_v0_t1 one_v0 1.0
 x32_v0_t1 teammax_t1 1.0
 x32_v0_t1 teammin_t1 -1.0
 x32_v0_t1 slots_t1 -1.0
 x32_v0_t1 window_x32 1.0
 x32_v0_t1 bottleneck_x32 0.6953429353468461
 x33_v0_t1 obj 0.33656623003479674
 x33_v0_t1 one_v0 1.0
 x33_v0_t1 teammax_t1 1.0
 x33_v0_t1 teammin_t1 -1.0
 x33_v0_t1 slots_t1 -1.0
 x33_v0_t1 window_x33 1.0
 x33_v0_t1 bottleneck_x33 0.6673550600549619
 x34_v0_t1 obj 0.33449604849102144
 x34_v0_t1 one_v0 1.0
 x34_v0_t1 teammax_t1 1.0
 x34_v0_t1 teammin_t1 -1.0
 x34_v0_t1 slots_t1 -1.0
 x34_v0_t1 window_x34 1.0
 x34_v0_t1 bottleneck_x34 0.6515601225772614
 x35_v0_t1 obj 0.35613509239426794
 x35_v0_t1 one_v0 1.0
 x35_v0_t1 teammax_t1 1.0
 x35_v0_t1 teammin_t1 -1.0
 x35_v0_t1 slots_t1 -1.0
 x35_v0_t1 window_x35 1.0
 x35_v0_t1 bottleneck_x35 0.643344398891526
 x36_v0_t1 obj 0.3820133006074341
 x36_v0_t1 one_v0 1.0
 x36_v0_t1 teammax_t1 1.0
 x36_v0_t1 teammin_t1 -1.0
 x36_v0_t1 slots_t1 -1.0
 x36_v0_t1 window_x36 1.0
 x36_v0_t1 bottleneck_x36 0.6556558813978575
 x37_v0_t1 obj 0.4787572911739054
 x37_v0_t1 one_v0 1.0
 x37_v0_t1 teammax_t1 1.0
 x37_v0_t1 teammin_t1 -1.0
 x37_v0_t1 slots_t1 -1.0
 x37_v0_t1 window_x37 1.0
 x37_v0_t1 bottleneck_x37 0.6900196195192017
 x38_v1_t1 obj 0.2784534583490054
 x38_v1_t1 one_v1 1.0
 x38_v1_t1 teammax_t1 1.0
 x38_v1_t1 teammin_t1 -1.0
 x38_v1_t1 slots_t1 -1.0
 x38_v1_t1 window_x38 1.0
 x38_v1_t1 bottleneck_x38 0.6589355384894291
 x39_v1_t1 obj 0.2962153527285146
 x39_v1_t1 one_v1 1.0
 x39_v1_t1 teammax_t1 1.0
 x39_v1_t1 teammin_t1 -1.0
 x39_v1_t1 slots_t1 -1.0
 x39_v1_t1 window_x39 1.0
 x39_v1_t1 bottleneck_x39 0.7507901974224801
 x40_v1_t1 obj 0.33054658649134083
 x40_v1_t1 one_v1 1.0
 x40_v1_t1 teammax_t1 1.0
 x40_v1_t1 teammin_t1 -1.0
 x40_v1_t1 slots_t1 -1.0
 x40_v1_t1 window_x40 1.0
 x40_v1_t1 bottleneck_x40 0.672175308987454
 x41_v1_t1 obj 0.28583979519601793
 x41_v1_t1 one_v1 1.0
 x41_v1_t1 teammax_t1 1.0
 x41_v1_t1 teammin_t1 -1.0
 x41_v1_t1 slots_t1 -1.0
 x41_v1_t1 window_x41 1.0
 x41_v1_t1 bottleneck_x41 0.6580237516655488
 x42_v1_t1 obj 0.27793526780768574
 x42_v1_t1 one_v1 1.0
 x42_v1_t1 teammax_t1 1.0
 x42_v1_t1 teammin_t1 -1.0
 x42_v1_t1 slots_t1 -1.0
 x42_v1_t1 window_x42 1.0
 x42_v1_t1 bottleneck_x42 0.6706586423935867
 x43_v1_t1 obj 0.28013324548872004
 x43_v1_t1 one_v1 1.0
 x43_v1_t1 teammax_t1 1.0
 x43_v1_t1 teammin_t1 -1.0
 x43_v1_t1 slots_t1 -1.0
 x43_v1_t1 window_x43 1.0
 x43_v1_t1 bottleneck_x43 0.7094535787646018
 x44_v2_t1 obj 0.39667934345947814
 x44_v2_t1 one_v2 1.0
 x44_v2_t1 teammax_t1 1.0
 x44_v2_t1 teammin_t1 -1.0
 x44_v2_t1 slots_t1 -1.0
 x44_v2_t1 window_x44 1.0
 x44_v2_t1 bottleneck_x44 0.7049128212435812
 x45_v2_t1 obj 0.41280868499842416
 x45_v2_t1 one_v2 1.0
 x45_v2_t1 teammax_t1 1.0
 x45_v2_t1 teammin_t1 -1.0
 x45_v2_t1 slots_t1 -1.0
 x45_v2_t1 window_x45 1.0
 x45_v2_t1 bottleneck_x45 0.7150814102611245
 x46_v2_t1 obj 0.3944338522159682
 x46_v2_t1 one_v2 1.0
 x46_v2_t1 teammax_t1 1.0
 x46_v2_t1 teammin_t1 -1.0
 x46_v2_t1 slots_t1 -1.0
 x46_v2_t1 window_x46 1.0
 x46_v2_t1 bottleneck_x46 0.7061561108861228
 x47_v2_t1 obj 0.4016680452645807
 x47_v2_t1 one_v2 1.0
 x47_v2_t1 teammax_t1 1.0
 x47_v2_t1 teammin_t1 -1.0
 x47_v2_t1 slots_t1 -1.0
 x47_v2_t1 window_x47 1.0
 x47_v2_t1 bottleneck_x47 0.7234073991455889
 x48_v2_t1 obj 0.40519708787693287
 x48_v2_t1 one_v2 1.0
 x48_v2_t1 teammax_t1 1.0
 x48_v2_t1 teammin_t1 -1.0
 x48_v2_t1 slots_t1 -1.0
 x48_v2_t1 window_x48 1.0
 x48_v2_t1 bottleneck_x48 0.74246281595019
 x49_v2_t1 obj 0.4121506860329563
 x49_v2_t1 one_v2 1.0
 x49_v2_t1 teammax_t1 1.0
 x49_v2_t1 teammin_t1 -1.0
 x49_v2_t1 slots_t1 -1.0
 x49_v2_t1 window_x49 1.0
 x49_v2_t1 bottleneck_x49 0.7851000048770163
 x50_v3_t1 obj 0.4389828441188879
 x50_v3_t1 one_v3 1.0
 x50_v3_t1 teammax_t1 1.0
 x50_v3_t1 teammin_t1 -1.0
 x50_v3_t1 slots_t1 -1.0
 x50_v3_t1 window_x50 1.0
 x50_v3_t1 bottleneck_x50 0.815170744693662
 x51_v3_t1 obj 0.5008197360940985
 x51_v3_t1 one_v3 1.0
 x51_v3_t1 teammax_t1 1.0
 x51_v3_t1 teammin_t1 -1.0
 x51_v3_t1 slots_t1 -1.0
 x51_v3_t1 window_x51 1.0
 x51_v3_t1 bottleneck_x51 0.7820529927892066
 x52_v3_t1 obj 0.44709563823522513
 x52_v3_t1 one_v3 1.0
 x52_v3_t1 teammax_t1 1.0
 x52_v3_t1 teammin_t1 -1.0
 x52_v3_t1 slots_t1 -1.0
 x52_v3_t1 window_x52 1.0
 x52_v3_t1 bottleneck_x52 0.8515658843814741
 x53_v3_t1 obj 0.4380838808467927
 x53_v3_t1 one_v3 1.0
 x53_v3_t1 teammax_t1 1.0
 x53_v3_t1 teammin_t1 -1.0
 x53_v3_t1 slots_t1 -1.0
 x53_v3_t1 window_x53 1.0
 x53_v3_t1 bottleneck_x53 0.8299268214063836
 x54_v3_t1 obj 0.43576651784077247
 x54_v3_t1 one_v3 1.0
 x54_v3_t1 teammax_t1 1.0
 x54_v3_t1 teammin_t1 -1.0
 x54_v3_t1 slots_t1 -1.0
 x54_v3_t1 window_x54 1.0
 x54_v3_t1 bottleneck_x54 0.8184398171738317
 x55_v3_t1 obj 0.45137182919178653
 x55_v3_t1 one_v3 1.0
 x55_v3_t1 teammax_t1 1.0
 x55_v3_t1 teammin_t1 -1.0
 x55_v3_t1 slots_t1 -1.0
 x55_v3_t1 window_x55 1.0
 x55_v3_t1 bottleneck_x55 0.8330970355523827
 x56_v3_t1 obj 0.471917028038097
 x56_v3_t1 one_v3 1.0
 x56_v3_t1 teammax_t1 1.0
 x56_v3_t1 teammin_t1 -1.0
 x56_v3_t1 slots_t1 -1.0
 x56_v3_t1 window_x56 1.0
 x56_v3_t1 bottleneck_x56 0.8693731879484994
 x57_v3_t1 obj 0.5313413474329104
 x57_v3_t1 one_v3 1.0
 x57_v3_t1 teammax_t1 1.0
 x57_v3_t1 teammin_t1 -1.0
 x57_v3_t1 slots_t1 -1.0
 x57_v3_t1 window_x57 1.0
 x57_v3_t1 bottleneck_x57 0.9163606645911339
 x58_v0_t2 obj 0.06563120387253399
 x58_v0_t2 one_v0 1.0
 x58_v0_t2 teammax_t2 1.0
 x58_v0_t2 teammin_t2 -1.0
 x58_v0_t2 slots_t2 -1.0
 x58_v0_t2 window_x58 1.0
 x58_v0_t2 bottleneck_x58 0.2312953519922262
 x59_v0_t2 obj 0.0725065334955102
 x59_v0_t2 one_v0 1.0
 x59_v0_t2 teammax_t2 1.0
 x59_v0_t2 teammin_t2 -1.0
 x59_v0_t2 slots_t2 -1.0
 x59_v0_t2 window_x59 1.0
 x59_v0_t2 bottleneck_x59 0.2809100210375292
 x60_v0_t2 obj 0.06497119745025864
 x60_v0_t2 one_v0 1.0
 x60_v0_t2 teammax_t2 1.0
 x60_v0_t2 teammin_t2 -1.0
 x60_v0_t2 slots_t2 -1.0
 x60_v0_t2 window_x60 1.0
 x60_v0_t2 bottleneck_x60 0.2543328528390119
 x61_v0_t2 obj 0.06304071406898988
 x61_v0_t2 one_v0 1.0
 x61_v0_t2 teammax_t2 1.0
 x61_v0_t2 teammin_t2 -1.0
 x61_v0_t2 slots_t2 -1.0
 x61_v0_t2 window_x61 1.0
 x61_v0_t2 bottleneck_x61 0.23967199234987
 x62_v0_t2 obj 0.08303959144356692
 x62_v0_t2 one_v0 1.0
 x62_v0_t2 teammax_t2 1.0
 x62_v0_t2 teammin_t2 -1.0
 x62_v0_t2 slots_t2 -1.0
 x62_v0_t2 window_x62 1.0
 x62_v0_t2 bottleneck_x62 0.23470681032006752
 x63_v0_t2 obj 0.10844723173563757
 x63_v0_t2 one_v0 1.0
 x63_v0_t2 teammax_t2 1.0
 x63_v0_t2 teammin_t2 -1.0
 x63_v0_t2 slots_t2 -1.0
 x63_v0_t2 window_x63 1.0
 x63_v0_t2 bottleneck_x63 0.24782172949569883
 x64_v0_t2 obj 0.2126690490003252
 x64_v0_t2 one_v0 1.0
 x64_v0_t2 teammax_t2 1.0
 x64_v0_t2 teammin_t2 -1.0
 x64_v0_t2 slots_t2 -1.0
 x64_v0_t2 window_x64 1.0
 x64_v0_t2 bottleneck_x64 0.28183093957361777
 x65_v1_t2 obj 0.05494313386786658
 x65_v1_t2 one_v1 1.0
 x65_v1_t2 teammax_t2 1.0
 x65_v1_t2 teammin_t2 -1.0
 x65_v1_t2 slots_t2 -1.0
 x65_v1_t2 window_x65 1.0
 x65_v1_t2 bottleneck_x65 0.2458963778316532
 x66_v1_t2 obj 0.05818044436449472
 x66_v1_t2 one_v1 1.0
 x66_v1_t2 teammax_t2 1.0
 x66_v1_t2 teammin_t2 -1.0
 x66_v1_t2 slots_t2 -1.0
 x66_v1_t2 window_x66 1.0
 x66_v1_t2 bottleneck_x66 0.34137389673687873
 x67_v1_t2 obj 0.09287347364276764
 x67_v1_t2 one_v1 1.0
 x67_v1_t2 teammax_t2 1.0
 x67_v1_t2 teammin_t2 -1.0
 x67_v1_t2 slots_t2 -1.0
 x67_v1_t2 window_x67 1.0
 x67_v1_t2 bottleneck_x67 0.2608878822192949
 x68_v1_t2 obj 0.0625000486354726
 x68_v1_t2 one_v1 1.0
 x68_v1_t2 teammax_t2 1.0
 x68_v1_t2 teammin_t2 -1.0
 x68_v1_t2 slots_t2 -1.0
 x68_v1_t2 window_x68 1.0
 x68_v1_t2 bottleneck_x68 0.24403149831008017
 x69_v1_t2 obj 0.05346479629747039
 x69_v1_t2 one_v1 1.0
 x69_v1_t2 teammax_t2 1.0
 x69_v1_t2 teammin_t2 -1.0
 x69_v1_t2 slots_t2 -1.0
 x69_v1_t2 window_x69 1.0
 x69_v1_t2 bottleneck_x69 0.2582739300174273
 x70_v1_t2 obj 0.05585628058573424
 x70_v1_t2 one_v1 1.0
 x70_v1_t2 teammax_t2 1.0
 x70_v1_t2 teammin_t2 -1.0
 x70_v1_t2 slots_t2 -1.0
 x70_v1_t2 window_x70 1.0
 x70_v1_t2 bottleneck_x70 0.29825793077147694
 x71_v2_t2 obj 0.07723537480515526
 x71_v2_t2 one_v2 1.0
 x71_v2_t2 teammax_t2 1.0
 x71_v2_t2 teammin_t2 -1.0
 x71_v2_t2 slots_t2 -1.0
 x71_v2_t2 window_x71 1.0
 x71_v2_t2 bottleneck_x71 0.2936198516596236
 x72_v2_t2 obj 0.0764370592946462
 x72_v2_t2 one_v2 1.0
 x72_v2_t2 teammax_t2 1.0
 x72_v2_t2 teammin_t2 -1.0
 x72_v2_t2 slots_t2 -1.0
 x72_v2_t2 window_x72 1.0
 x72_v2_t2 bottleneck_x72 0.3041190224100345
 x73_v2_t2 obj 0.0757587023729045
 x73_v2_t2 one_v2 1.0
 x73_v2_t2 teammax_t2 1.0
 x73_v2_t2 teammin_t2 -1.0
 x73_v2_t2 slots_t2 -1.0
 x73_v2_t2 window_x73 1.0
 x73_v2_t2 bottleneck_x73 0.29413252346644664
 x74_v2_t2 obj 0.08202927406766031
 x74_v2_t2 one_v2 1.0
 x74_v2_t2 teammax_t2 1.0
 x74_v2_t2 teammin_t2 -1.0
 x74_v2_t2 slots_t2 -1.0
 x74_v2_t2 window_x74 1.0
 x74_v2_t2 bottleneck_x74 0.31257813716499333
 x75_v2_t2 obj 0.08575254151693837
 x75_v2_t2 one_v2 1.0
 x75_v2_t2 teammax_t2 1.0
 x75_v2_t2 teammin_t2 -1.0
 x75_v2_t2 slots_t2 -1.0
 x75_v2_t2 window_x75 1.0
 x75_v2_t2 bottleneck_x75 0.33175242888084777
 x76_v2_t2 obj 0.09232215665000142
 x76_v2_t2 one_v2 1.0
 x76_v2_t2 teammax_t2 1.0
 x76_v2_t2 teammin_t2 -1.0
 x76_v2_t2 slots_t2 -1.0
 x76_v2_t2 window_x76 1.0
 x76_v2_t2 bottleneck_x76 0.3750129233342491
 x77_v3_t2 obj 0.11616043285956848
 x77_v3_t2 one_v3 1.0
 x77_v3_t2 teammax_t2 1.0
 x77_v3_t2 teammin_t2 -1.0
 x77_v3_t2 slots_t2 -1.0
 x77_v3_t2 window_x77 1.0
 x77_v3_t2 bottleneck_x77 0.4046723618787623
 x78_v3_t2 obj 0.12426188097953947
 x78_v3_t2 one_v3 1.0
 x78_v3_t2 teammax_t2 1.0
 x78_v3_t2 teammin_t2 -1.0
 x78_v3_t2 slots_t2 -1.0
 x78_v3_t2 window_x78 1.0
 x78_v3_t2 bottleneck_x78 0.43881656272930764
 x79_v3_t2 obj 0.11594415900737394
 x79_v3_t2 one_v3 1.0
 x79_v3_t2 teammax_t2 1.0
 x79_v3_t2 teammin_t2 -1.0
 x79_v3_t2 slots_t2 -1.0
 x79_v3_t2 window_x79 1.0
 x79_v3_t2 bottleneck_x79 0.41883017243173426
 x80_v3_t2 obj 0.11332101330477001
 x80_v3_t2 one_v3 1.0
 x80_v3_t2 teammax_t2 1.0
 x80_v3_t2 teammin_t2 -1.0
 x80_v3_t2 slots_t2 -1.0
 x80_v3_t2 window_x80 1.0
 x80_v3_t2 bottleneck_x80 0.40799253922776807
 x81_v3_t2 obj 0.12758524602457694
 x81_v3_t2 one_v3 1.0
 x81_v3_t2 teammax_t2 1.0
 x81_v3_t2 teammin_t2 -1.0
 x81_v3_t2 slots_t2 -1.0
 x81_v3_t2 window_x81 1.0
 x81_v3_t2 bottleneck_x81 0.4218651236339958
 x82_v3_t2 obj 0.14543471174227515
 x82_v3_t2 one_v3 1.0
 x82_v3_t2 teammax_t2 1.0
 x82_v3_t2 teammin_t2 -1.0
 x82_v3_t2 slots_t2 -1.0
 x82_v3_t2 window_x82 1.0
 x82_v3_t2 bottleneck_x82 0.4540069306808068
 x83_v0_t3 obj 0.06353064473887442
 x83_v0_t3 one_v0 1.0
 x83_v0_t3 teammax_t3 1.0
 x83_v0_t3 teammin_t3 -1.0
 x83_v0_t3 slots_t3 -1.0
 x83_v0_t3 window_x83 1.0
 x83_v0_t3 bottleneck_x83 0.49948834379476253
 x84_v0_t3 obj 0.0610754932654565
 x84_v0_t3 one_v0 1.0
 x84_v0_t3 teammax_t3 1.0
 x84_v0_t3 teammin_t3 -1.0
 x84_v0_t3 slots_t3 -1.0
 x84_v0_t3 window_x84 1.0
 x84_v0_t3 bottleneck_x84 0.5144899621539122
 x85_v0_t3 obj 0.06199598875032347
 x85_v0_t3 one_v0 1.0
 x85_v0_t3 teammax_t3 1.0
 x85_v0_t3 teammin_t3 -1.0
 x85_v0_t3 slots_t3 -1.0
 x85_v0_t3 window_x85 1.0
 x85_v0_t3 bottleneck_x85 0.5318999970542011
 x86_v0_t3 obj 0.06499709159547773
 x86_v0_t3 one_v0 1.0
 x86_v0_t3 teammax_t3 1.0
 x86_v0_t3 teammin_t3 -1.0
 x86_v0_t3 slots_t3 -1.0
 x86_v0_t3 window_x86 1.0
 x86_v0_t3 bottleneck_x86 0.5644732423870763
 x87_v0_t3 obj 0.20700004641701228
 x87_v0_t3 one_v0 1.0
 x87_v0_t3 teammax_t3 1.0
 x87_v0_t3 teammin_t3 -1.0
 x87_v0_t3 slots_t3 -1.0
 x87_v0_t3 window_x87 1.0
 x87_v0_t3 bottleneck_x87 0.5667393839800273
 x88_v0_t3 obj 0.10072165934037469
 x88_v0_t3 one_v0 1.0
 x88_v0_t3 teammax_t3 1.0
 x88_v0_t3 teammin_t3 -1.0
 x88_v0_t3 slots_t3 -1.0
 x88_v0_t3 window_x88 1.0
 x88_v0_t3 bottleneck_x88 0.5253777813934547
 x89_v0_t3 obj 0.07738741114950609
 x89_v0_t3 one_v0 1.0
 x89_v0_t3 teammax_t3 1.0
 x89_v0_t3 teammin_t3 -1.0
 x89_v0_t3 slots_t3 -1.0
 x89_v0_t3 window_x89 1.0
 x89_v0_t3 bottleneck_x89 0.5067321940060258
 x90_v0_t3 obj 0.0682493036491434
 x90_v0_t3 one_v0 1.0
 x90_v0_t3 teammax_t3 1.0
 x90_v0_t3 teammin_t3 -1.0
 x90_v0_t3 slots_t3 -1.0
 x90_v0_t3 window_x90 1.0
 x90_v0_t3 bottleneck_x90 0.4997573929080948
 x91_v1_t3 obj 0.060634502685617916
 x91_v1_t3 one_v1 1.0
 x91_v1_t3 teammax_t3 1.0
 x91_v1_t3 teammin_t3 -1.0
 x91_v1_t3 slots_t3 -1.0
 x91_v1_t3 window_x91 1.0
 x91_v1_t3 bottleneck_x91 0.606221053979348
 x92_v1_t3 obj 0.0582109932948685
 x92_v1_t3 one_v1 1.0
 x92_v1_t3 teammax_t3 1.0
 x92_v1_t3 teammin_t3 -1.0
 x92_v1_t3 slots_t3 -1.0
 x92_v1_t3 window_x92 1.0
 x92_v1_t3 bottleneck_x92 0.5987373104089859
 x93_v1_t3 obj 0.05634510819623475
 x93_v1_t3 one_v1 1.0
 x93_v1_t3 teammax_t3 1.0
 x93_v1_t3 teammin_t3 -1.0
 x93_v1_t3 slots_t3 -1.0
 x93_v1_t3 window_x93 1.0
 x93_v1_t3 bottleneck_x93 0.6056473477518354
 x94_v1_t3 obj 0.05572405494593178
 x94_v1_t3 one_v1 1.0
 x94_v1_t3 teammax_t3 1.0
 x94_v1_t3 teammin_t3 -1.0
 x94_v1_t3 slots_t3 -1.0
 x94_v1_t3 window_x94 1.0
 x94_v1_t3 bottleneck_x94 0.61423170089241
 x95_v1_t3 obj 0.07471570668647283
 x95_v1_t3 one_v1 1.0
 x95_v1_t3 teammax_t3 1.0
 x95_v1_t3 teammin_t3 -1.0
 x95_v1_t3 slots_t3 -1.0
 x95_v1_t3 window_x95 1.0
 x95_v1_t3 bottleneck_x95 0.6432255672789442
 x96_v1_t3 obj 0.06667791412804158
 x96_v1_t3 one_v1 1.0
 x96_v1_t3 teammax_t3 1.0
 x96_v1_t3 teammin_t3 -1.0
 x96_v1_t3 slots_t3 -1.0
 x96_v1_t3 window_x96 1.0
 x96_v1_t3 bottleneck_x96 0.6233549547701543
 x97_v2_t3 obj 0.0713318252945967
 x97_v2_t3 one_v2 1.0
 x97_v2_t3 teammax_t3 1.0
 x97_v2_t3 teammin_t3 -1.0
 x97_v2_t3 slots_t3 -1.0
 x97_v2_t3 window_x97 1.0
 x97_v2_t3 bottleneck_x97 0.5384562601032898
 x98_v2_t3 obj 0.06941924171299838
 x98_v2_t3 one_v2 1.0
 x98_v2_t3 teammax_t3 1.0
 x98_v2_t3 teammin_t3 -1.0
 x98_v2_t3 slots_t3 -1.0
 x98_v2_t3 window_x98 1.0
 x98_v2_t3 bottleneck_x98 0.5310604875403776
 x99_v2_t3 obj 0.06959191799616879
 x99_v2_t3 one_v2 1.0
 x99_v2_t3 teammax_t3 1.0
 x99_v2_t3 teammin_t3 -1.0
 x99_v2_t3 slots_t3 -1.0
 x99_v2_t3 window_x99 1.0
 x99_v2_t3 bottleneck_x99 0.5383020723653077
 x100_v2_t3 obj 0.08671532584155543
 x100_v2_t3 one_v2 1.0
 x100_v2_t3 teammax_t3 1.0
 x100_v2_t3 teammin_t3 -1.0
 x100_v2_t3 slots_t3 -1.0
 x100_v2_t3 window_x100 1.0
 x100_v2_t3 bottleneck_x100 0.6225598065041203
 x101_v2_t3 obj 0.07726153458094465
 x101_v2_t3 one_v2 1.0
 x101_v2_t3 teammax_t3 1.0
 x101_v2_t3 teammin_t3 -1.0
 x101_v2_t3 slots_t3 -1.0
 x101_v2_t3 window_x101 1.0
 x101_v2_t3 bottleneck_x101 0.5693486369146209
 x102_v2_t3 obj 0.07353938166830483
 x102_v2_t3 one_v2 1.0
 x102_v2_t3 teammax_t3 1.0
 x102_v2_t3 teammin_t3 -1.0
 x102_v2_t3 slots_t3 -1.0
 x102_v2_t3 window_x102 1.0
 x102_v2_t3 bottleneck_x102 0.5494501577284003
 x103_v3_t3 obj 0.0687346921640796
 x103_v3_t3 one_v3 1.0
 x103_v3_t3 teammax_t3 1.0
 x103_v3_t3 teammin_t3 -1.0
 x103_v3_t3 slots_t3 -1.0
 x103_v3_t3 window_x103 1.0
 x103_v3_t3 bottleneck_x103 0.3756092574037155
 x104_v3_t3 obj 0.15616319302097403
 x104_v3_t3 one_v3 1.0
 x104_v3_t3 teammax_t3 1.0
 x104_v3_t3 teammin_t3 -1.0
 x104_v3_t3 slots_t3 -1.0
 x104_v3_t3 window_x104 1.0
 x104_v3_t3 bottleneck_x104 0.5735825725964492
 x105_v3_t3 obj 0.07808895994944401
 x105_v3_t3 one_v3 1.0
 x105_v3_t3 teammax_t3 1.0
 x105_v3_t3 teammin_t3 -1.0
 x105_v3_t3 slots_t3 -1.0
 x105_v3_t3 window_x105 1.0
 x105_v3_t3 bottleneck_x105 0.43529616380880426
 x106_v3_t3 obj 0.06724913375029151
 x106_v3_t3 one_v3 1.0
 x106_v3_t3 teammax_t3 1.0
 x106_v3_t3 teammin_t3 -1.0
 x106_v3_t3 slots_t3 -1.0
 x106_v3_t3 window_x106 1.0
 x106_v3_t3 bottleneck_x106 0.39243541848663926
 x107_v3_t3 obj 0.09660538718429884
 x107_v3_t3 one_v3 1.0
 x107_v3_t3 teammax_t3 1.0
 x107_v3_t3 teammin_t3 -1.0
 x107_v3_t3 slots_t3 -1.0
 x107_v3_t3 window_x107 1.0
 x107_v3_t3 bottleneck_x107 0.3743088100839425
 x108_v3_t3 obj 0.15508903808952748
 x108_v3_t3 one_v3 1.0
 x108_v3_t3 teammax_t3 1.0
 x108_v3_t3 teammin_t3 -1.0
 x108_v3_t3 slots_t3 -1.0
 x108_v3_t3 window_x108 1.0
 x108_v3_t3 bottleneck_x108 0.38882218910716204
 x109_v0_t0 obj 0.10665050015378978
 x109_v0_t0 one_v0 1.0
 x109_v0_t0 teammax_t0 1.0
 x109_v0_t0 teammin_t0 -1.0
 x109_v0_t0 slots_t0 -1.0
 x109_v0_t0 window_x109 1.0
 x109_v0_t0 bottleneck_x109 0.7032297652297683
 x110_v0_t0 obj 0.11314088980034047
 x110_v0_t0 one_v0 1.0
 x110_v0_t0 teammax_t0 1.0
 x110_v0_t0 teammin_t0 -1.0
 x110_v0_t0 slots_t0 -1.0
 x110_v0_t0 window_x110 1.0
 x110_v0_t0 bottleneck_x110 0.7202667101646758
 x111_v0_t0 obj 0.1174291693347884
 x111_v0_t0 one_v0 1.0
 x111_v0_t0 teammax_t0 1.0
 x111_v0_t0 teammin_t0 -1.0
 x111_v0_t0 slots_t0 -1.0
 x111_v0_t0 window_x111 1.0
 x111_v0_t0 bottleneck_x111 0.7428030220861942
 x112_v0_t0 obj 0.11235993947945783
 x112_v0_t0 one_v0 1.0
 x112_v0_t0 teammax_t0 1.0
 x112_v0_t0 teammin_t0 -1.0
 x112_v0_t0 slots_t0 -1.0
 x112_v0_t0 window_x112 1.0
 x112_v0_t0 bottleneck_x112 0.748819599056348
 x113_v0_t0 obj 0.14943593494837584
 x113_v0_t0 one_v0 1.0
 x113_v0_t0 teammax_t0 1.0
 x113_v0_t0 teammin_t0 -1.0
 x113_v0_t0 slots_t0 -1.0
 x113_v0_t0 window_x113 1.0
 x113_v0_t0 bottleneck_x113 0.7486485145531576
 x114_v1_t0 obj 0.09237390291516591
 x114_v1_t0 one_v1 1.0
 x114_v1_t0 teammax_t0 1.0
 x114_v1_t0 teammin_t0 -1.0
 x114_v1_t0 slots_t0 -1.0
 x114_v1_t0 window_x114 1.0
 x114_v1_t0 bottleneck_x114 0.8036039356561757
 x115_v1_t0 obj 0.09021572405085825
 x115_v1_t0 one_v1 1.0
 x115_v1_t0 teammax_t0 1.0
 x115_v1_t0 teammin_t0 -1.0
 x115_v1_t0 slots_t0 -1.0
 x115_v1_t0 window_x115 1.0
 x115_v1_t0 bottleneck_x115 0.8174502100914997
 x116_v1_t0 obj 0.09772355741171682
 x116_v1_t0 one_v1 1.0
 x116_v1_t0 teammax_t0 1.0
 x116_v1_t0 teammin_t0 -1.0
 x116_v1_t0 slots_t0 -1.0
 x116_v1_t0 window_x116 1.0
 x116_v1_t0 bottleneck_x116 0.8206408805910832
 x117_v1_t0 obj 0.09556537854740915
 x117_v1_t0 one_v1 1.0
 x117_v1_t0 teammax_t0 1.0
 x117_v1_t0 teammin_t0 -1.0
 x117_v1_t0 slots_t0 -1.0
 x117_v1_t0 window_x117 1.0
 x117_v1_t0 bottleneck_x117 0.8344871550264071
 x118_v1_t0 obj 0.09059042920372584
 x118_v1_t0 one_v1 1.0
 x118_v1_t0 teammax_t0 1.0
 x118_v1_t0 teammin_t0 -1.0
 x118_v1_t0 slots_t0 -1.0
 x118_v1_t0 window_x118 1.0
 x118_v1_t0 bottleneck_x118 0.8497337181726317
 x119_v2_t0 obj 0.12199891416010646
 x119_v2_t0 one_v2 1.0
 x119_v2_t0 teammax_t0 1.0
 x119_v2_t0 teammin_t0 -1.0
 x119_v2_t0 slots_t0 -1.0
 x119_v2_t0 window_x119 1.0
 x119_v2_t0 bottleneck_x119 0.7388940285362429
 x120_v2_t0 obj 0.12200521816961682
 x120_v2_t0 one_v2 1.0
 x120_v2_t0 teammax_t0 1.0
 x120_v2_t0 teammin_t0 -1.0
 x120_v2_t0 slots_t0 -1.0
 x120_v2_t0 window_x120 1.0
 x120_v2_t0 bottleneck_x120 0.7388948548841011
 x121_v2_t0 obj 0.1296083365043383
 x121_v2_t0 one_v2 1.0
 x121_v2_t0 teammax_t0 1.0
 x121_v2_t0 teammin_t0 -1.0
 x121_v2_t0 slots_t0 -1.0
 x121_v2_t0 window_x121 1.0
 x121_v2_t0 bottleneck_x121 0.7559309734711502
 x122_v2_t0 obj 0.1296146405138487
 x122_v2_t0 one_v2 1.0
 x122_v2_t0 teammax_t0 1.0
 x122_v2_t0 teammin_t0 -1.0
 x122_v2_t0 slots_t0 -1.0
 x122_v2_t0 window_x122 1.0
 x122_v2_t0 bottleneck_x122 0.7559317998190085
 x123_v2_t0 obj 0.11858190925165348
 x123_v2_t0 one_v2 1.0
 x123_v2_t0 teammax_t0 1.0
 x123_v2_t0 teammin_t0 -1.0
 x123_v2_t0 slots_t0 -1.0
 x123_v2_t0 window_x123 1.0
 x123_v2_t0 bottleneck_x123 0.7302322445723634
 x124_v3_t0 obj 0.12102754810763737
 x124_v3_t0 one_v3 1.0
 x124_v3_t0 teammax_t0 1.0
 x124_v3_t0 teammin_t0 -1.0
 x124_v3_t0 slots_t0 -1.0
 x124_v3_t0 window_x124 1.0
 x124_v3_t0 bottleneck_x124 0.5838776657712774
 x125_v3_t0 obj 0.12870313934181907
 x125_v3_t0 one_v3 1.0
 x125_v3_t0 teammax_t0 1.0
 x125_v3_t0 teammin_t0 -1.0
 x125_v3_t0 slots_t0 -1.0
 x125_v3_t0 window_x125 1.0
 x125_v3_t0 bottleneck_x125 0.6009146107061849
 x126_v3_t0 obj 0.1337744960086444
 x126_v3_t0 one_v3 1.0
 x126_v3_t0 teammax_t0 1.0
 x126_v3_t0 teammin_t0 -1.0
 x126_v3_t0 slots_t0 -1.0
 x126_v3_t0 window_x126 1.0
 x126_v3_t0 bottleneck_x126 0.6234509226277032
 x127_v3_t0 obj 0.12777958070147086
 x127_v3_t0 one_v3 1.0
 x127_v3_t0 teammax_t0 1.0
 x127_v3_t0 teammin_t0 -1.0
 x127_v3_t0 slots_t0 -1.0
 x127_v3_t0 window_x127 1.0
 x127_v3_t0 bottleneck_x127 0.6294674995978571
 x128_v3_t0 obj 0.1716259753429739
 x128_v3_t0 one_v3 1.0
 x128_v3_t0 teammax_t0 1.0
 x128_v3_t0 teammin_t0 -1.0
 x128_v3_t0 slots_t0 -1.0
 x128_v3_t0 window_x128 1.0
 x128_v3_t0 bottleneck_x128 0.6292964150946665
 x129_v0_t1 obj 0.7947653765552218
 x129_v0_t1 one_v0 1.0
 x129_v0_t1 teammax_t1 1.0
 x129_v0_t1 teammin_t1 -1.0
 x129_v0_t1 slots_t1 -1.0
 x129_v0_t1 window_x129 1.0
 x129_v0_t1 bottleneck_x129 0.7937983404758291
 x130_v0_t1 obj 0.8424371304783055
 x130_v0_t1 one_v0 1.0
 x130_v0_t1 teammax_t1 1.0
 x130_v0_t1 teammin_t1 -1.0
 x130_v0_t1 slots_t1 -1.0
 x130_v0_t1 window_x130 1.0
 x130_v0_t1 bottleneck_x130 0.766736055987275
 x131_v0_t1 obj 0.679372605948802
 x131_v0_t1 one_v0 1.0
 x131_v0_t1 teammax_t1 1.0
 x131_v0_t1 teammin_t1 -1.0
 x131_v0_t1 slots_t1 -1.0
 x131_v0_t1 window_x131 1.0
 x131_v0_t1 bottleneck_x131 0.8996258295735927
 x132_v0_t1 obj 0.7270443598718858
 x132_v0_t1 one_v0 1.0
 x132_v0_t1 teammax_t1 1.0
 x132_v0_t1 teammin_t1 -1.0
 x132_v0_t1 slots_t1 -1.0
 x132_v0_t1 window_x132 1.0
 x132_v0_t1 bottleneck_x132 0.8725635450850386
 x133_v0_t1 obj 0.7960397710829903
 x133_v0_t1 one_v0 1.0
 x133_v0_t1 teammax_t1 1.0
 x133_v0_t1 teammin_t1 -1.0
 x133_v0_t1 slots_t1 -1.0
 x133_v0_t1 window_x133 1.0
 x133_v0_t1 bottleneck_x133 0.8682602818334858
 x134_v1_t1 obj 0.6595473767975585
 x134_v1_t1 one_v1 1.0
 x134_v1_t1 teammax_t1 1.0
 x134_v1_t1 teammin_t1 -1.0
 x134_v1_t1 slots_t1 -1.0
 x134_v1_t1 window_x134 1.0
 x134_v1_t1 bottleneck_x134 0.8941725109022364
 x135_v1_t1 obj 0.6988404588190091
 x135_v1_t1 one_v1 1.0
 x135_v1_t1 teammax_t1 1.0
 x135_v1_t1 teammin_t1 -1.0
 x135_v1_t1 slots_t1 -1.0
 x135_v1_t1 window_x135 1.0
 x135_v1_t1 bottleneck_x135 0.8671102264136823
 x136_v1_t1 obj 0.6573891979332507
 x136_v1_t1 one_v1 1.0
 x136_v1_t1 teammax_t1 1.0
 x136_v1_t1 teammin_t1 -1.0
 x136_v1_t1 slots_t1 -1.0
 x136_v1_t1 window_x136 1.0
 x136_v1_t1 bottleneck_x136 0.9080187853375604
 x137_v1_t1 obj 0.6966822799547014
 x137_v1_t1 one_v1 1.0
 x137_v1_t1 teammax_t1 1.0
 x137_v1_t1 teammin_t1 -1.0
 x137_v1_t1 slots_t1 -1.0
 x137_v1_t1 window_x137 1.0
 x137_v1_t1 bottleneck_x137 0.8809565008490065
 x138_v1_t1 obj 0.5644357598128731
 x138_v1_t1 one_v1 1.0
 x138_v1_t1 teammax_t1 1.0
 x138_v1_t1 teammin_t1 -1.0
 x138_v1_t1 slots_t1 -1.0
 x138_v1_t1 window_x138 1.0
 x138_v1_t1 bottleneck_x138 1.0
 x139_v2_t1 obj 0.92875428649282
 x139_v2_t1 one_v2 1.0
 x139_v2_t1 teammax_t1 1.0
 x139_v2_t1 teammin_t1 -1.0
 x139_v2_t1 slots_t1 -1.0
 x139_v2_t1 window_x139 1.0
 x139_v2_t1 bottleneck_x139 0.8294626037823035
 x140_v2_t1 obj 0.9287605905023303
 x140_v2_t1 one_v2 1.0
 x140_v2_t1 teammax_t1 1.0
 x140_v2_t1 teammin_t1 -1.0
 x140_v2_t1 slots_t1 -1.0
 x140_v2_t1 window_x140 1.0
 x140_v2_t1 bottleneck_x140 0.8294634301301618
 x141_v2_t1 obj 0.9846453083336767
 x141_v2_t1 one_v2 1.0
 x141_v2_t1 teammax_t1 1.0
 x141_v2_t1 teammin_t1 -1.0
 x141_v2_t1 slots_t1 -1.0
 x141_v2_t1 window_x141 1.0
 x141_v2_t1 bottleneck_x141 0.8024003192937497
 x142_v2_t1 obj 0.9846516123431869
 x142_v2_t1 one_v2 1.0
 x142_v2_t1 teammax_t1 1.0
 x142_v2_t1 teammin_t1 -1.0
 x142_v2_t1 slots_t1 -1.0
 x142_v2_t1 window_x142 1.0
 x142_v2_t1 bottleneck_x142 0.8024011456416079
 x143_v2_t1 obj 0.9130970860191263
 x143_v2_t1 one_v2 1.0
 x143_v2_t1 teammax_t1 1.0
 x143_v2_t1 teammin_t1 -1.0
 x143_v2_t1 slots_t1 -1.0
 x143_v2_t1 window_x143 1.0
 x143_v2_t1 bottleneck_x143 0.8119513530966928
 x144_v3_t1 obj 0.7983336906130433
 x144_v3_t1 one_v3 1.0
 x144_v3_t1 teammax_t1 1.0
 x144_v3_t1 teammin_t1 -1.0
 x144_v3_t1 slots_t1 -1.0
 x144_v3_t1 window_x144 1.0
 x144_v3_t1 bottleneck_x144 0.7802737301151017
 x145_v3_t1 obj 0.8547107213394725
 x145_v3_t1 one_v3 1.0
 x145_v3_t1 teammax_t1 1.0
 x145_v3_t1 teammin_t1 -1.0
 x145_v3_t1 slots_t1 -1.0
 x145_v3_t1 window_x145 1.0
 x145_v3_t1 bottleneck_x145 0.7532114456265477
 x146_v3_t1 obj 0.9436229692735707
 x146_v3_t1 one_v3 1.0
 x146_v3_t1 teammax_t1 1.0
 x146_v3_t1 teammin_t1 -1.0
 x146_v3_t1 slots_t1 -1.0
 x146_v3_t1 window_x146 1.0
 x146_v3_t1 bottleneck_x146 0.7617940365442245
 x147_v3_t1 obj 1.0
 x147_v3_t1 one_v3 1.0
 x147_v3_t1 teammax_t1 1.0
 x147_v3_t1 teammin_t1 -1.0
 x147_v3_t1 slots_t1 -1.0
 x147_v3_t1 window_x147 1.0
 x147_v3_t1 bottleneck_x147 0.7347317520556707
 x148_v3_t1 obj 0.8071584753390223
 x148_v3_t1 one_v3 1.0
 x148_v3_t1 teammax_t1 1.0
 x148_v3_t1 teammin_t1 -1.0
 x148_v3_t1 slots_t1 -1.0
 x148_v3_t1 window_x148 1.0
 x148_v3_t1 bottleneck_x148 0.8676215256419882
 x149_v0_t2 obj 0.09791298954526705
 x149_v0_t2 one_v0 1.0
 x149_v0_t2 teammax_t2 1.0
 x149_v0_t2 teammin_t2 -1.0
 x149_v0_t2 slots_t2 -1.0
 x149_v0_t2 window_x149 1.0
 x149_v0_t2 bottleneck_x149 0.22455292405493532
 x150_v0_t2 obj 0.07127831037514346
 x150_v0_t2 one_v0 1.0
 x150_v0_t2 teammax_t2 1.0
 x150_v0_t2 teammin_t2 -1.0
 x150_v0_t2 slots_t2 -1.0
 x150_v0_t2 window_x150 1.0
 x150_v0_t2 bottleneck_x150 0.33555497710954213
 x151_v0_t2 obj 0.07610486138389162
 x151_v0_t2 one_v0 1.0
 x151_v0_t2 teammax_t2 1.0
 x151_v0_t2 teammin_t2 -1.0
 x151_v0_t2 slots_t2 -1.0
 x151_v0_t2 window_x151 1.0
 x151_v0_t2 bottleneck_x151 0.4522304549077547
 x152_v0_t2 obj 0.07769226715537528
 x152_v0_t2 one_v0 1.0
 x152_v0_t2 teammax_t2 1.0
 x152_v0_t2 teammin_t2 -1.0
 x152_v0_t2 slots_t2 -1.0
 x152_v0_t2 window_x152 1.0
 x152_v0_t2 bottleneck_x152 0.5048815394248367
 x153_v0_t2 obj 0.09989702662795828
 x153_v0_t2 one_v0 1.0
 x153_v0_t2 teammax_t2 1.0
 x153_v0_t2 teammin_t2 -1.0
 x153_v0_t2 slots_t2 -1.0
 x153_v0_t2 window_x153 1.0
 x153_v0_t2 bottleneck_x153 0.6234161497024673
 x154_v1_t2 obj 0.07326982594787096
 x154_v1_t2 one_v1 1.0
 x154_v1_t2 teammax_t2 1.0
 x154_v1_t2 teammin_t2 -1.0
 x154_v1_t2 slots_t2 -1.0
 x154_v1_t2 window_x154 1.0
 x154_v1_t2 bottleneck_x154 0.23857616742300328
 x155_v1_t2 obj 0.0638063726665058
 x155_v1_t2 one_v1 1.0
 x155_v1_t2 teammax_t2 1.0
 x155_v1_t2 teammin_t2 -1.0
 x155_v1_t2 slots_t2 -1.0
 x155_v1_t2 window_x155 1.0
 x155_v1_t2 bottleneck_x155 0.3967756082333243
 x156_v1_t2 obj 0.06662569631741712
 x156_v1_t2 one_v1 1.0
 x156_v1_t2 teammax_t2 1.0
 x156_v1_t2 teammin_t2 -1.0
 x156_v1_t2 slots_t2 -1.0
 x156_v1_t2 window_x156 1.0
 x156_v1_t2 bottleneck_x156 0.49259611130605174
 x157_v1_t2 obj 0.0670004014702847
 x157_v1_t2 one_v1 1.0
 x157_v1_t2 teammax_t2 1.0
 x157_v1_t2 teammin_t2 -1.0
 x157_v1_t2 slots_t2 -1.0
 x157_v1_t2 window_x157 1.0
 x157_v1_t2 bottleneck_x157 0.5248796193871836
 x158_v1_t2 obj 0.08680740352417753
 x158_v1_t2 one_v1 1.0
 x158_v1_t2 teammax_t2 1.0
 x158_v1_t2 teammin_t2 -1.0
 x158_v1_t2 slots_t2 -1.0
 x158_v1_t2 window_x158 1.0
 x158_v1_t2 bottleneck_x158 0.7237903201288746
 x159_v2_t2 obj 0.08084454085648983
 x159_v2_t2 one_v2 1.0
 x159_v2_t2 teammax_t2 1.0
 x159_v2_t2 teammin_t2 -1.0
 x159_v2_t2 slots_t2 -1.0
 x159_v2_t2 window_x159 1.0
 x159_v2_t2 bottleneck_x159 0.28871215195665556
 x160_v2_t2 obj 0.08700296260025406
 x160_v2_t2 one_v2 1.0
 x160_v2_t2 teammax_t2 1.0
 x160_v2_t2 teammin_t2 -1.0
 x160_v2_t2 slots_t2 -1.0
 x160_v2_t2 window_x160 1.0
 x160_v2_t2 bottleneck_x160 0.3939745728130917
 x161_v2_t2 obj 0.08845043734187726
 x161_v2_t2 one_v2 1.0
 x161_v2_t2 teammax_t2 1.0
 x161_v2_t2 teammin_t2 -1.0
 x161_v2_t2 slots_t2 -1.0
 x161_v2_t2 window_x161 1.0
 x161_v2_t2 bottleneck_x161 0.41404075609865315
 x162_v2_t2 obj 0.08244584088212722
 x162_v2_t2 one_v2 1.0
 x162_v2_t2 teammax_t2 1.0
 x162_v2_t2 teammin_t2 -1.0
 x162_v2_t2 slots_t2 -1.0
 x162_v2_t2 window_x162 1.0
 x162_v2_t2 bottleneck_x162 0.38717700673685274
 x163_v2_t2 obj 0.11032958353960703
 x163_v2_t2 one_v2 1.0
 x163_v2_t2 teammax_t2 1.0
 x163_v2_t2 teammin_t2 -1.0
 x163_v2_t2 slots_t2 -1.0
 x163_v2_t2 window_x163 1.0
 x163_v2_t2 bottleneck_x163 0.6584732601147193
 x164_v3_t2 obj 0.11687705766994923
 x164_v3_t2 one_v3 1.0
 x164_v3_t2 teammax_t2 1.0
 x164_v3_t2 teammin_t2 -1.0
 x164_v3_t2 slots_t2 -1.0
 x164_v3_t2 window_x164 1.0
 x164_v3_t2 bottleneck_x164 0.5423513266745821
 x165_v3_t2 obj 0.42521152422124425
 x165_v3_t2 one_v3 1.0
 x165_v3_t2 teammax_t2 1.0
 x165_v3_t2 teammin_t2 -1.0
 x165_v3_t2 slots_t2 -1.0
 x165_v3_t2 window_x165 1.0
 x165_v3_t2 bottleneck_x165 0.3827934884825285
 x166_v3_t2 obj 0.12186561631611127
 x166_v3_t2 one_v3 1.0
 x166_v3_t2 teammax_t2 1.0
 x166_v3_t2 teammin_t2 -1.0
 x166_v3_t2 slots_t2 -1.0
 x166_v3_t2 window_x166 1.0
 x166_v3_t2 bottleneck_x166 0.5914118457708628
 x167_v3_t2 obj 0.15272637018574142
 x167_v3_t2 one_v3 1.0
 x167_v3_t2 teammax_t2 1.0
 x167_v3_t2 teammin_t2 -1.0
 x167_v3_t2 slots_t2 -1.0
 x167_v3_t2 window_x167 1.0
 x167_v3_t2 bottleneck_x167 0.7097066367974554
 x168_v3_t2 obj 0.27102747768102836
 x168_v3_t2 one_v3 1.0
 x168_v3_t2 teammax_t2 1.0
 x168_v3_t2 teammin_t2 -1.0
 x168_v3_t2 slots_t2 -1.0
 x168_v3_t2 window_x168 1.0
 x168_v3_t2 bottleneck_x168 0.7952495428621305
 x169_v0_t3 obj 0.07005597061252983
 x169_v0_t3 one_v0 1.0
 x169_v0_t3 teammax_t3 1.0
 x169_v0_t3 teammin_t3 -1.0
 x169_v0_t3 slots_t3 -1.0
 x169_v0_t3 window_x169 1.0
 x169_v0_t3 bottleneck_x169 0.49300312041489736
 x170_v0_t3 obj 0.06473574537287415
 x170_v0_t3 one_v0 1.0
 x170_v0_t3 teammax_t3 1.0
 x170_v0_t3 teammin_t3 -1.0
 x170_v0_t3 slots_t3 -1.0
 x170_v0_t3 window_x170 1.0
 x170_v0_t3 bottleneck_x170 0.505448553802716
 x171_v0_t3 obj 0.06614150425409604
 x171_v0_t3 one_v0 1.0
 x171_v0_t3 teammax_t3 1.0
 x171_v0_t3 teammin_t3 -1.0
 x171_v0_t3 slots_t3 -1.0
 x171_v0_t3 window_x171 1.0
 x171_v0_t3 bottleneck_x171 0.5103309331321334
 x172_v0_t3 obj 0.06780397994107457
 x172_v0_t3 one_v0 1.0
 x172_v0_t3 teammax_t3 1.0
 x172_v0_t3 teammin_t3 -1.0
 x172_v0_t3 slots_t3 -1.0
 x172_v0_t3 window_x172 1.0
 x172_v0_t3 bottleneck_x172 0.5581401702180141
 x173_v0_t3 obj 0.06601013990064249
 x173_v0_t3 one_v0 1.0
 x173_v0_t3 teammax_t3 1.0
 x173_v0_t3 teammin_t3 -1.0
 x173_v0_t3 slots_t3 -1.0
 x173_v0_t3 window_x173 1.0
 x173_v0_t3 bottleneck_x173 0.5799104951603727
 x174_v1_t3 obj 0.056933332338681815
 x174_v1_t3 one_v1 1.0
 x174_v1_t3 teammax_t3 1.0
 x174_v1_t3 teammin_t3 -1.0
 x174_v1_t3 slots_t3 -1.0
 x174_v1_t3 window_x174 1.0
 x174_v1_t3 bottleneck_x174 0.5960289003026323
 x175_v1_t3 obj 0.05782598382301728
 x175_v1_t3 one_v1 1.0
 x175_v1_t3 teammax_t3 1.0
 x175_v1_t3 teammin_t3 -1.0
 x175_v1_t3 slots_t3 -1.0
 x175_v1_t3 window_x175 1.0
 x175_v1_t3 bottleneck_x175 0.6058227242291234
 x176_v1_t3 obj 0.05898466993117593
 x176_v1_t3 one_v1 1.0
 x176_v1_t3 teammax_t3 1.0
 x176_v1_t3 teammin_t3 -1.0
 x176_v1_t3 slots_t3 -1.0
 x176_v1_t3 window_x176 1.0
 x176_v1_t3 bottleneck_x176 0.6107051035585407
 x177_v1_t3 obj 0.05566780495870962
 x177_v1_t3 one_v1 1.0
 x177_v1_t3 teammax_t3 1.0
 x177_v1_t3 teammin_t3 -1.0
 x177_v1_t3 slots_t3 -1.0
 x177_v1_t3 window_x177 1.0
 x177_v1_t3 bottleneck_x177 0.6196689986644474
 x178_v1_t3 obj 0.05682649106686827
 x178_v1_t3 one_v1 1.0
 x178_v1_t3 teammax_t3 1.0
 x178_v1_t3 teammin_t3 -1.0
 x178_v1_t3 slots_t3 -1.0
 x178_v1_t3 window_x178 1.0
 x178_v1_t3 bottleneck_x178 0.6245513779938647
 x179_v2_t3 obj 0.0772465295466416
 x179_v2_t3 one_v2 1.0
 x179_v2_t3 teammax_t3 1.0
 x179_v2_t3 teammin_t3 -1.0
 x179_v2_t3 slots_t3 -1.0
 x179_v2_t3 window_x179 1.0
 x179_v2_t3 bottleneck_x179 0.5260784489330308
 x180_v2_t3 obj 0.07285747752041226
 x180_v2_t3 one_v2 1.0
 x180_v2_t3 teammax_t3 1.0
 x180_v2_t3 teammin_t3 -1.0
 x180_v2_t3 slots_t3 -1.0
 x180_v2_t3 window_x180 1.0
 x180_v2_t3 bottleneck_x180 0.5411128171091905
 x181_v2_t3 obj 0.07286378152992264
 x181_v2_t3 one_v2 1.0
 x181_v2_t3 teammax_t3 1.0
 x181_v2_t3 teammin_t3 -1.0
 x181_v2_t3 slots_t3 -1.0
 x181_v2_t3 window_x181 1.0
 x181_v2_t3 bottleneck_x181 0.5411136434570487
 x182_v2_t3 obj 0.07450560862253447
 x182_v2_t3 one_v2 1.0
 x182_v2_t3 teammax_t3 1.0
 x182_v2_t3 teammin_t3 -1.0
 x182_v2_t3 slots_t3 -1.0
 x182_v2_t3 window_x182 1.0
 x182_v2_t3 bottleneck_x182 0.5459951964386078
 x183_v2_t3 obj 0.07451191263204485
 x183_v2_t3 one_v2 1.0
 x183_v2_t3 teammax_t3 1.0
 x183_v2_t3 teammin_t3 -1.0
 x183_v2_t3 slots_t3 -1.0
 x183_v2_t3 window_x183 1.0
 x183_v2_t3 bottleneck_x183 0.5459960227864661
 x184_v3_t3 obj 0.1178290520594993
 x184_v3_t3 one_v3 1.0
 x184_v3_t3 teammax_t3 1.0
 x184_v3_t3 teammin_t3 -1.0
 x184_v3_t3 slots_t3 -1.0
 x184_v3_t3 window_x184 1.0
 x184_v3_t3 bottleneck_x184 0.35562172995722313
 x185_v3_t3 obj 0.07145879462759801
 x185_v3_t3 one_v3 1.0
 x185_v3_t3 teammax_t3 1.0
 x185_v3_t3 teammin_t3 -1.0
 x185_v3_t3 slots_t3 -1.0
 x185_v3_t3 window_x185 1.0
 x185_v3_t3 bottleneck_x185 0.38609645434422507
 x186_v3_t3 obj 0.07312125730452128
 x186_v3_t3 one_v3 1.0
 x186_v3_t3 teammax_t3 1.0
 x186_v3_t3 teammin_t3 -1.0
 x186_v3_t3 slots_t3 -1.0
 x186_v3_t3 window_x186 1.0
 x186_v3_t3 bottleneck_x186 0.3909788336736424
 x187_v3_t3 obj 0.07508731550825241
 x187_v3_t3 one_v3 1.0
 x187_v3_t3 teammax_t3 1.0
 x187_v3_t3 teammin_t3 -1.0
 x187_v3_t3 slots_t3 -1.0
 x187_v3_t3 window_x187 1.0
 x187_v3_t3 bottleneck_x187 0.43878807075952303
 x188_v3_t3 obj 0.080283579353577
 x188_v3_t3 one_v3 1.0
 x188_v3_t3 teammax_t3 1.0
 x188_v3_t3 teammin_t3 -1.0
 x188_v3_t3 slots_t3 -1.0
 x188_v3_t3 window_x188 1.0
 x188_v3_t3 bottleneck_x188 0.4734442498711116
 y0 obj -2.5
 y0 teammax_t0 -4.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -4.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.5
 y2 teammax_t2 -4.0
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
 z_t0_3 obj -0.3333333333333333
 z_t0_3 slots_t0 1.0
 z_t0_4 obj -0.25
 z_t0_4 slots_t0 1.0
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
 tot_t1_0 window_x30 -1.0
 tot_t1_0 window_x31 -1.0
 tot_t1_0 window_x32 -1.0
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
 tot_t1_0 window_x146 -1.0
 tot_t1_0 window_x147 -1.0
 tot_t1_0 window_x148 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t2_1 obj -1.0
 z_t2_1 slots_t2 1.0
 z_t2_2 obj -0.5
 z_t2_2 slots_t2 1.0
 z_t2_3 obj -0.3333333333333333
 z_t2_3 slots_t2 1.0
 z_t2_4 obj -0.25
 z_t2_4 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
 tot_t2_0 window_x58 -1.0
 tot_t2_0 window_x59 -1.0
 tot_t2_0 window_x60 -1.0
 tot_t2_0 window_x61 -1.0
 tot_t2_0 window_x62 -1.0
 tot_t2_0 window_x63 -1.0
 tot_t2_0 window_x64 -1.0
 tot_t2_0 window_x65 -1.0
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
 tot_t2_0 window_x166 -1.0
 tot_t2_0 window_x167 -1.0
 tot_t2_0 window_x168 -1.0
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
 tot_t3_0 window_x83 -1.0
 tot_t3_0 window_x84 -1.0
 tot_t3_0 window_x85 -1.0
 tot_t3_0 window_x86 -1.0
 tot_t3_0 window_x87 -1.0
 tot_t3_0 window_x88 -1.0
 tot_t3_0 window_x89 -1.0
 tot_t3_0 window_x90 -1.0
 tot_t3_0 window_x91 -1.0
 tot_t3_0 window_x92 -1.0
 tot_t3_0 window_x93 -1.0
 tot_t3_0 window_x94 -1.0
 tot_t3_0 window_x95 -1.0
 tot_t3_0 window_x96 -1.0
 tot_t3_0 window_x97 -1.0
 tot_t3_0 window_x98 -1.0
 tot_t3_0 window_x99 -1.0
 tot_t3_0 window_x100 -1.0
 tot_t3_0 window_x101 -1.0
 tot_t3_0 window_x102 -1.0
 tot_t3_0 window_x103 -1.0
 tot_t3_0 window_x104 -1.0
 tot_t3_0 window_x105 -1.0
 tot_t3_0 window_x106 -1.0
 tot_t3_0 window_x107 -1.0
 tot_t3_0 window_x108 -1.0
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
 tot_t3_0 window_x184 -1.0
 tot_t3_0 window_x185 -1.0
 tot_t3_0 window_x186 -1.0
 tot_t3_0 window_x187 -1.0
 tot_t3_0 window_x188 -1.0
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
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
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
 BV bnd x30_v0_t1
 BV bnd x31_v0_t1
 BV bnd x32_v0_t1
 BV bnd x33_v0_t1
 BV bnd x34_v0_t1
 BV bnd x35_v0_t1
 BV bnd x36_v0_t1
 BV bnd x37_v0_t1
 BV bnd x38_v1_t1
 BV bnd x39_v1_t1
 BV bnd x40_v1_t1
 BV bnd x41_v1_t1
 BV bnd x42_v1_t1
 BV bnd x43_v1_t1
 BV bnd x44_v2_t1
 BV bnd x45_v2_t1
 BV bnd x46_v2_t1
 BV bnd x47_v2_t1
 BV bnd x48_v2_t1
 BV bnd x49_v2_t1
 BV bnd x50_v3_t1
 BV bnd x51_v3_t1
 BV bnd x52_v3_t1
 BV bnd x53_v3_t1
 BV bnd x54_v3_t1
 BV bnd x55_v3_t1
 BV bnd x56_v3_t1
 BV bnd x57_v3_t1
 BV bnd x58_v0_t2
 BV bnd x59_v0_t2
 BV bnd x60_v0_t2
 BV bnd x61_v0_t2
 BV bnd x62_v0_t2
 BV bnd x63_v0_t2
 BV bnd x64_v0_t2
 BV bnd x65_v1_t2
 BV bnd x66_v1_t2
 BV bnd x67_v1_t2
 BV bnd x68_v1_t2
 BV bnd x69_v1_t2
 BV bnd x70_v1_t2
 BV bnd x71_v2_t2
 BV bnd x72_v2_t2
 BV bnd x73_v2_t2
 BV bnd x74_v2_t2
 BV bnd x75_v2_t2
 BV bnd x76_v2_t2
 BV bnd x77_v3_t2
 BV bnd x78_v3_t2
 BV bnd x79_v3_t2
 BV bnd x80_v3_t2
 BV bnd x81_v3_t2
 BV bnd x82_v3_t2
 BV bnd x83_v0_t3
 BV bnd x84_v0_t3
 BV bnd x85_v0_t3
 BV bnd x86_v0_t3
 BV bnd x87_v0_t3
 BV bnd x88_v0_t3
 BV bnd x89_v0_t3
 BV bnd x90_v0_t3
 BV bnd x91_v1_t3
 BV bnd x92_v1_t3
 BV bnd x93_v1_t3
 BV bnd x94_v1_t3
 BV bnd x95_v1_t3
 BV bnd x96_v1_t3
 BV bnd x97_v2_t3
 BV bnd x98_v2_t3
 BV bnd x99_v2_t3
 BV bnd x100_v2_t3
 BV bnd x101_v2_t3
 BV bnd x102_v2_t3
 BV bnd x103_v3_t3
 BV bnd x104_v3_t3
 BV bnd x105_v3_t3
 BV bnd x106_v3_t3
 BV bnd x107_v3_t3
 BV bnd x108_v3_t3
 BV bnd x109_v0_t0
 BV bnd x110_v0_t0
 BV bnd x111_v0_t0
 BV bnd x112_v0_t0
 BV bnd x113_v0_t0
 BV bnd x114_v1_t0
 BV bnd x115_v1_t0
 BV bnd x116_v1_t0
 BV bnd x117_v1_t0
 BV bnd x118_v1_t0
 BV bnd x119_v2_t0
 BV bnd x120_v2_t0
 BV bnd x121_v2_t0
 BV bnd x122_v2_t0
 BV bnd x123_v2_t0
 BV bnd x124_v3_t0
 BV bnd x125_v3_t0
 BV bnd x126_v3_t0
 BV bnd x127_v3_t0
 BV bnd x128_v3_t0
 BV bnd x129_v0_t1
 BV bnd x130_v0_t1
 BV bnd x131_v0_t1
 BV bnd x132_v0_t1
 BV bnd x133_v0_t1
 BV bnd x134_v1_t1
 BV bnd x135_v1_t1
 BV bnd x136_v1_t1
 BV bnd x137_v1_t1
 BV bnd x138_v1_t1
 BV bnd x139_v2_t1
 BV bnd x140_v2_t1
 BV bnd x141_v2_t1
 BV bnd x142_v2_t1
 BV bnd x143_v2_t1
 BV bnd x144_v3_t1
 BV bnd x145_v3_t1
 BV bnd x146_v3_t1
 BV bnd x147_v3_t1
 BV bnd x148_v3_t1
 BV bnd x149_v0_t2
 BV bnd x150_v0_t2
 BV bnd x151_v0_t2
 BV bnd x152_v0_t2
 BV bnd x153_v0_t2
 BV bnd x154_v1_t2
 BV bnd x155_v1_t2
 BV bnd x156_v1_t2
 BV bnd x157_v1_t2
 BV bnd x158_v1_t2
 BV bnd x159_v2_t2
 BV bnd x160_v2_t2
 BV bnd x161_v2_t2
 BV bnd x162_v2_t2
 BV bnd x163_v2_t2
 BV bnd x164_v3_t2
 BV bnd x165_v3_t2
 BV bnd x166_v3_t2
 BV bnd x167_v3_t2
 BV bnd x168_v3_t2
 BV bnd x169_v0_t3
 BV bnd x170_v0_t3
 BV bnd x171_v0_t3
 BV bnd x172_v0_t3
 BV bnd x173_v0_t3
 BV bnd x174_v1_t3
 BV bnd x175_v1_t3
 BV bnd x176_v1_t3
 BV bnd x177_v1_t3
 BV bnd x178_v1_t3
 BV bnd x179_v2_t3
 BV bnd x180_v2_t3
 BV bnd x181_v2_t3
 BV bnd x182_v2_t3
 BV bnd x183_v2_t3
 BV bnd x184_v3_t3
 BV bnd x185_v3_t3
 BV bnd x186_v3_t3
 BV bnd x187_v3_t3
 BV bnd x188_v3_t3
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
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 BV bnd tot_t3_0
ENDATA
