NAME cluttered-2-minmax-arrival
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x201
 L window_x202
 L window_x203
 L window_x204
 L window_x205
 L window_x206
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.43277446273912773
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.684627042973629
 x1_v0_t0 obj 0.4519580692742064
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.6423478650726314
 x2_v0_t0 obj 0.5684153013503103
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.6364162095798694
 x3_v0_t0 obj 0.5240367431203916
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.6700156125597447
 x4_v0_t0 obj 0.4172918053930617
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.6891348653417558
 x5_v0_t0 obj 0.4004017042612187
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.716051247043397
 x6_v0_t0 obj 0.39404420180044064
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.7580600631165252
 x7_v1_t0 obj 0.335799435626313
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.5138139763218184
 x8_v1_t0 obj 0.36719353023885687
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.49619227708550356
 x9_v1_t0 obj 0.8848196306986598
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.49117846104131824
 x10_v1_t0 obj 0.8400821147703394
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5482285186098377
 x11_v1_t0 obj 0.5659856600776557
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.6991364018245867
 x12_v1_t0 obj 0.32456256947816026
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.6489426564357808
 x13_v1_t0 obj 0.3151488594486912
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.5817955967639266
 x14_v1_t0 obj 0.3171713581198336
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.5507758543058952
 x15_v2_t0 obj 0.27420943554542043
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.4978729326928029
 x16_v2_t0 obj 0.2716005996787611
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.5508820281568239
 x17_v2_t0 obj 0.26859207752904934
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.5259295279693218
 x18_v2_t0 obj 0.2690557620900538
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.5095886798897967
 x19_v2_t0 obj 0.29088292671956373
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.4945327386613994
 x20_v2_t0 obj 0.3232568562652439
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.5002158476670018
 x21_v3_t0 obj 0.3651642303265134
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x21_v3_t0 bottleneck_x21 0.5518692348660728
 x22_v3_t0 obj 0.4047381734997008
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.5476894516556128
 x23_v3_t0 obj 0.3743903210870728
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.6777326409681876
 x24_v3_t0 obj 0.35568938017062973
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.7328849083760081
 x25_v3_t0 obj 0.4120799353401597
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.6458941908155438
 x26_v3_t0 obj 0.3766740513641478
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.5855256117207734
 x27_v4_t0 obj 0.6846093213426585
 x27_v4_t0 one_v4 1.0
 x27_v4_t0 teammax_t0 1.0
 x27_v4_t0 teammin_t0 -1.0
 x27_v4_t0 slots_t0 -1.0
 x27_v4_t0 window_x27 1.0
 x27_v4_t0 bottleneck_x27 0.7468860122339405
 x28_v4_t0 obj 0.6834614263512571
 x28_v4_t0 one_v4 1.0
 x28_v4_t0 teammax_t0 1.0
 x28_v4_t0 teammin_t0 -1.0
 x28_v4_t0 slots_t0 -1.0
 x28_v4_t0 window_x28 1.0
 x28_v4_t0 bottleneck_x28 0.7471334299801757
 x29_v4_t0 obj 0.6879278629941932
 x29_v4_t0 one_v4 1.0
 x29_v4_t0 teammax_t0 1.0
 x29_v4_t0 teammin_t0 -1.0
 x29_v4_t0 slots_t0 -1.0
 x29_v4_t0 window_x29 1.0
 x29_v4_t0 bottleneck_x29 0.7462629806234954
 x30_v4_t0 obj 0.6805020212709169
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.7475862639752052
 x31_v4_t0 obj 0.7142846764365142
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.7438705885074631
 x32_v4_t0 obj 0.7276995890360907
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.7429054080319131
 x33_v4_t0 obj 0.6900383238796278
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.7462939785862135
 x34_v5_t0 obj 0.4246762279427853
 x34_v5_t0 one_v5 1.0
 x34_v5_t0 teammax_t0 1.0
 x34_v5_t0 teammin_t0 -1.0
 x34_v5_t0 slots_t0 -1.0
 x34_v5_t0 window_x34 1.0
 x34_v5_t0 bottleneck_x34 0.5972822333492666
 x35_v5_t0 obj 0.4378910044342993
 x35_v5_t0 one_v5 1.0
 x35_v5_t0 teammax_t0 1.0
 x35_v5_t0 teammin_t0 -1.0
 x35_v5_t0 slots_t0 -1.0
 x35_v5_t0 window_x35 1.0
 x35_v5_t0 bottleneck_x35 0.5899864597144238
 x36_v5_t0 obj 0.4556409620758263
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x36_v5_t0 bottleneck_x36 0.6169389010048613
 x37_v5_t0 obj 0.5686958227478842
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x37_v5_t0 bottleneck_x37 0.7084242204419907
 x38_v5_t0 obj 0.5318472414872494
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x38_v5_t0 bottleneck_x38 0.7173902512718088
 x39_v5_t0 obj 0.42795920085883543
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x39_v5_t0 bottleneck_x39 0.9311710135504055
 x40_v0_t1 obj 0.39014076358705185
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.5897174216291252
 x41_v0_t1 obj 0.40805041653164503
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.5498779748940704
 x42_v0_t1 obj 0.5268621528334022
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.5418174026633628
 x43_v0_t1 obj 0.6360578769735481
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x43_v0_t1 bottleneck_x43 0.5531611382938576
 x44_v0_t1 obj 0.3760141073809399
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x44_v0_t1 bottleneck_x44 0.593242117690639
 x45_v0_t1 obj 0.3590672591729049
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x45_v0_t1 bottleneck_x45 0.6201930204839045
 x46_v0_t1 obj 0.3527856259142847
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x46_v0_t1 bottleneck_x46 0.6621403983947725
 x47_v1_t1 obj 0.2941172837706439
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x47_v1_t1 bottleneck_x47 0.4284396470872749
 x48_v1_t1 obj 0.42974850761436034
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x48_v1_t1 bottleneck_x48 0.4080966158233632
 x49_v1_t1 obj 0.7831235704315084
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x49_v1_t1 bottleneck_x49 0.45881301840428534
 x50_v1_t1 obj 0.5241556458580493
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x50_v1_t1 bottleneck_x50 0.6139045515161549
 x51_v1_t1 obj 0.2765015271251934
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x51_v1_t1 bottleneck_x51 0.5658474604154312
 x52_v1_t1 obj 0.273519411888117
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x52_v1_t1 bottleneck_x52 0.49359759807025383
 x53_v1_t1 obj 0.275530452339074
 x53_v1_t1 one_v1 1.0
 x53_v1_t1 teammax_t1 1.0
 x53_v1_t1 teammin_t1 -1.0
 x53_v1_t1 slots_t1 -1.0
 x53_v1_t1 window_x53 1.0
 x53_v1_t1 bottleneck_x53 0.46554566953384036
 x54_v2_t1 obj 0.23592488094769934
 x54_v2_t1 one_v2 1.0
 x54_v2_t1 teammax_t1 1.0
 x54_v2_t1 teammin_t1 -1.0
 x54_v2_t1 slots_t1 -1.0
 x54_v2_t1 window_x54 1.0
 x54_v2_t1 bottleneck_x54 0.4183625865763201
 x55_v2_t1 obj 0.23327203962655582
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x55_v2_t1 bottleneck_x55 0.47149407934266696
 x56_v2_t1 obj 0.23019568757176065
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x56_v2_t1 bottleneck_x56 0.44391866849869477
 x57_v2_t1 obj 0.25244887770531355
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x57_v2_t1 bottleneck_x57 0.41507224672856297
 x58_v2_t1 obj 0.2851394288238253
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x58_v2_t1 bottleneck_x58 0.4208426697076875
 x59_v3_t1 obj 0.3268737775154383
 x59_v3_t1 one_v3 1.0
 x59_v3_t1 teammax_t1 1.0
 x59_v3_t1 teammin_t1 -1.0
 x59_v3_t1 slots_t1 -1.0
 x59_v3_t1 window_x59 1.0
 x59_v3_t1 bottleneck_x59 0.46548602979482623
 x60_v3_t1 obj 0.36621417660265715
 x60_v3_t1 one_v3 1.0
 x60_v3_t1 teammax_t1 1.0
 x60_v3_t1 teammin_t1 -1.0
 x60_v3_t1 slots_t1 -1.0
 x60_v3_t1 window_x60 1.0
 x60_v3_t1 bottleneck_x60 0.4613460548391939
 x61_v3_t1 obj 0.3357646376588198
 x61_v3_t1 one_v3 1.0
 x61_v3_t1 teammax_t1 1.0
 x61_v3_t1 teammin_t1 -1.0
 x61_v3_t1 slots_t1 -1.0
 x61_v3_t1 window_x61 1.0
 x61_v3_t1 bottleneck_x61 0.5914101304590639
 x62_v3_t1 obj 0.31711242230754133
 x62_v3_t1 one_v3 1.0
 x62_v3_t1 teammax_t1 1.0
 x62_v3_t1 teammin_t1 -1.0
 x62_v3_t1 slots_t1 -1.0
 x62_v3_t1 window_x62 1.0
 x62_v3_t1 bottleneck_x62 0.6462228058989131
 x63_v3_t1 obj 0.4097782475843026
 x63_v3_t1 one_v3 1.0
 x63_v3_t1 teammax_t1 1.0
 x63_v3_t1 teammin_t1 -1.0
 x63_v3_t1 slots_t1 -1.0
 x63_v3_t1 window_x63 1.0
 x63_v3_t1 bottleneck_x63 0.5466386054127516
 x64_v3_t1 obj 0.33825758221386926
 x64_v3_t1 one_v3 1.0
 x64_v3_t1 teammax_t1 1.0
 x64_v3_t1 teammin_t1 -1.0
 x64_v3_t1 slots_t1 -1.0
 x64_v3_t1 window_x64 1.0
 x64_v3_t1 bottleneck_x64 0.49911290234556205
 x65_v4_t1 obj 0.6743227471418065
 x65_v4_t1 one_v4 1.0
 x65_v4_t1 teammax_t1 1.0
 x65_v4_t1 teammin_t1 -1.0
 x65_v4_t1 slots_t1 -1.0
 x65_v4_t1 window_x65 1.0
 x65_v4_t1 bottleneck_x65 0.6352634818803601
 x66_v4_t1 obj 0.6314013118923067
 x66_v4_t1 one_v4 1.0
 x66_v4_t1 teammax_t1 1.0
 x66_v4_t1 teammin_t1 -1.0
 x66_v4_t1 slots_t1 -1.0
 x66_v4_t1 window_x66 1.0
 x66_v4_t1 bottleneck_x66 0.6405571187495909
 x67_v4_t1 obj 0.6383584189716677
 x67_v4_t1 one_v4 1.0
 x67_v4_t1 teammax_t1 1.0
 x67_v4_t1 teammin_t1 -1.0
 x67_v4_t1 slots_t1 -1.0
 x67_v4_t1 window_x67 1.0
 x67_v4_t1 bottleneck_x67 0.644786954195305
 x68_v4_t1 obj 0.6390684596541747
 x68_v4_t1 one_v4 1.0
 x68_v4_t1 teammax_t1 1.0
 x68_v4_t1 teammin_t1 -1.0
 x68_v4_t1 slots_t1 -1.0
 x68_v4_t1 window_x68 1.0
 x68_v4_t1 bottleneck_x68 0.6449023130616609
 x69_v4_t1 obj 0.6694062710546009
 x69_v4_t1 one_v4 1.0
 x69_v4_t1 teammax_t1 1.0
 x69_v4_t1 teammin_t1 -1.0
 x69_v4_t1 slots_t1 -1.0
 x69_v4_t1 window_x69 1.0
 x69_v4_t1 bottleneck_x69 0.6356652652542231
 x70_v4_t1 obj 0.659243112254916
 x70_v4_t1 one_v4 1.0
 x70_v4_t1 teammax_t1 1.0
 x70_v4_t1 teammin_t1 -1.0
 x70_v4_t1 slots_t1 -1.0
 x70_v4_t1 window_x70 1.0
 x70_v4_t1 bottleneck_x70 0.6365346665244316
 x71_v4_t1 obj 0.6376238578131381
 x71_v4_t1 one_v4 1.0
 x71_v4_t1 teammax_t1 1.0
 x71_v4_t1 teammin_t1 -1.0
 x71_v4_t1 slots_t1 -1.0
 x71_v4_t1 window_x71 1.0
 x71_v4_t1 bottleneck_x71 0.6445976716478782
 x72_v5_t1 obj 0.38699685310671794
 x72_v5_t1 one_v5 1.0
 x72_v5_t1 teammax_t1 1.0
 x72_v5_t1 teammin_t1 -1.0
 x72_v5_t1 slots_t1 -1.0
 x72_v5_t1 window_x72 1.0
 x72_v5_t1 bottleneck_x72 0.4975076854605704
 x73_v5_t1 obj 0.39374616139910157
 x73_v5_t1 one_v5 1.0
 x73_v5_t1 teammax_t1 1.0
 x73_v5_t1 teammin_t1 -1.0
 x73_v5_t1 slots_t1 -1.0
 x73_v5_t1 window_x73 1.0
 x73_v5_t1 bottleneck_x73 0.4909963930797176
 x74_v5_t1 obj 0.5802868769579684
 x74_v5_t1 one_v5 1.0
 x74_v5_t1 teammax_t1 1.0
 x74_v5_t1 teammin_t1 -1.0
 x74_v5_t1 slots_t1 -1.0
 x74_v5_t1 window_x74 1.0
 x74_v5_t1 bottleneck_x74 0.47403623722188915
 x75_v5_t1 obj 0.5337103637341425
 x75_v5_t1 one_v5 1.0
 x75_v5_t1 teammax_t1 1.0
 x75_v5_t1 teammin_t1 -1.0
 x75_v5_t1 slots_t1 -1.0
 x75_v5_t1 window_x75 1.0
 x75_v5_t1 bottleneck_x75 0.6171163936677281
 x76_v5_t1 obj 0.4907983904909359
 x76_v5_t1 one_v5 1.0
 x76_v5_t1 teammax_t1 1.0
 x76_v5_t1 teammin_t1 -1.0
 x76_v5_t1 slots_t1 -1.0
 x76_v5_t1 window_x76 1.0
 x76_v5_t1 bottleneck_x76 0.6257092867132419
 x77_v5_t1 obj 0.3955525897326026
 x77_v5_t1 one_v5 1.0
 x77_v5_t1 teammax_t1 1.0
 x77_v5_t1 teammin_t1 -1.0
 x77_v5_t1 slots_t1 -1.0
 x77_v5_t1 window_x77 1.0
 x77_v5_t1 bottleneck_x77 0.8354322891345757
 x78_v0_t2 obj 0.4028200600332638
 x78_v0_t2 one_v0 1.0
 x78_v0_t2 teammax_t2 1.0
 x78_v0_t2 teammin_t2 -1.0
 x78_v0_t2 slots_t2 -1.0
 x78_v0_t2 window_x78 1.0
 x78_v0_t2 bottleneck_x78 0.7245022103654685
 x79_v0_t2 obj 0.42544293613044765
 x79_v0_t2 one_v0 1.0
 x79_v0_t2 teammax_t2 1.0
 x79_v0_t2 teammin_t2 -1.0
 x79_v0_t2 slots_t2 -1.0
 x79_v0_t2 window_x79 1.0
 x79_v0_t2 bottleneck_x79 0.6805502531903216
 x80_v0_t2 obj 0.5401647847001632
 x80_v0_t2 one_v0 1.0
 x80_v0_t2 teammax_t2 1.0
 x80_v0_t2 teammin_t2 -1.0
 x80_v0_t2 slots_t2 -1.0
 x80_v0_t2 window_x80 1.0
 x80_v0_t2 bottleneck_x80 0.6765957949729272
 x81_v0_t2 obj 0.49290231563957587
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x81_v0_t2 bottleneck_x81 0.7115814413114925
 x82_v0_t2 obj 0.3870787797196622
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x82_v0_t2 bottleneck_x82 0.7292010524162565
 x83_v0_t2 obj 0.37022150466824877
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x83_v0_t2 bottleneck_x83 0.7561015318280807
 x84_v0_t2 obj 0.3638010048110713
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x84_v0_t2 bottleneck_x84 0.7980991962674758
 x85_v1_t2 obj 0.30529410444495786
 x85_v1_t2 one_v1 1.0
 x85_v1_t2 teammax_t2 1.0
 x85_v1_t2 teammin_t2 -1.0
 x85_v1_t2 slots_t2 -1.0
 x85_v1_t2 window_x85 1.0
 x85_v1_t2 bottleneck_x85 0.54930259521883
 x86_v1_t2 obj 0.34230010299556723
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x86_v1_t2 bottleneck_x86 0.5296367941888485
 x87_v1_t2 obj 0.8484760336247036
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x87_v1_t2 bottleneck_x87 0.5288663541695491
 x88_v1_t2 obj 0.7951723896571465
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x88_v1_t2 bottleneck_x88 0.5786034445826107
 x89_v1_t2 obj 0.5353600818595943
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x89_v1_t2 bottleneck_x89 0.7347705365401488
 x90_v1_t2 obj 0.29197742082760214
 x90_v1_t2 one_v1 1.0
 x90_v1_t2 teammax_t2 1.0
 x90_v1_t2 teammin_t2 -1.0
 x90_v1_t2 slots_t2 -1.0
 x90_v1_t2 window_x90 1.0
 x90_v1_t2 bottleneck_x90 0.6849619247397777
 x91_v1_t2 obj 0.2847440657865612
 x91_v1_t2 one_v1 1.0
 x91_v1_t2 teammax_t2 1.0
 x91_v1_t2 teammin_t2 -1.0
 x91_v1_t2 slots_t2 -1.0
 x91_v1_t2 window_x91 1.0
 x91_v1_t2 bottleneck_x91 0.6174340892396734
 x92_v1_t2 obj 0.2867471982126101
 x92_v1_t2 one_v1 1.0
 x92_v1_t2 teammax_t2 1.0
 x92_v1_t2 teammin_t2 -1.0
 x92_v1_t2 slots_t2 -1.0
 x92_v1_t2 window_x92 1.0
 x92_v1_t2 bottleneck_x92 0.5864334007157765
 x93_v2_t2 obj 0.24630772513229215
 x93_v2_t2 one_v2 1.0
 x93_v2_t2 teammax_t2 1.0
 x93_v2_t2 teammin_t2 -1.0
 x93_v2_t2 slots_t2 -1.0
 x93_v2_t2 window_x93 1.0
 x93_v2_t2 bottleneck_x93 0.5308924444290765
 x94_v2_t2 obj 0.24358974923430665
 x94_v2_t2 one_v2 1.0
 x94_v2_t2 teammax_t2 1.0
 x94_v2_t2 teammin_t2 -1.0
 x94_v2_t2 slots_t2 -1.0
 x94_v2_t2 window_x94 1.0
 x94_v2_t2 bottleneck_x94 0.584102812495703
 x95_v2_t2 obj 0.2405630542580205
 x95_v2_t2 one_v2 1.0
 x95_v2_t2 teammax_t2 1.0
 x95_v2_t2 teammin_t2 -1.0
 x95_v2_t2 slots_t2 -1.0
 x95_v2_t2 window_x95 1.0
 x95_v2_t2 bottleneck_x95 0.5591175523626445
 x96_v2_t2 obj 0.2411207027890792
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x96_v2_t2 bottleneck_x96 0.5426739558899699
 x97_v2_t2 obj 0.2628926357904694
 x97_v2_t2 one_v2 1.0
 x97_v2_t2 teammax_t2 1.0
 x97_v2_t2 teammin_t2 -1.0
 x97_v2_t2 slots_t2 -1.0
 x97_v2_t2 window_x97 1.0
 x97_v2_t2 bottleneck_x97 0.5276028583383233
 x98_v2_t2 obj 0.2971532660848318
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x98_v2_t2 bottleneck_x98 0.5297089310597921
 x99_v3_t2 obj 0.3370698822402802
 x99_v3_t2 one_v3 1.0
 x99_v3_t2 teammax_t2 1.0
 x99_v3_t2 teammin_t2 -1.0
 x99_v3_t2 slots_t2 -1.0
 x99_v3_t2 window_x99 1.0
 x99_v3_t2 bottleneck_x99 0.5878092287745769
 x100_v3_t2 obj 0.3763737785612625
 x100_v3_t2 one_v3 1.0
 x100_v3_t2 teammax_t2 1.0
 x100_v3_t2 teammin_t2 -1.0
 x100_v3_t2 slots_t2 -1.0
 x100_v3_t2 window_x100 1.0
 x100_v3_t2 bottleneck_x100 0.5836981514443713
 x101_v3_t2 obj 0.3461810352399682
 x101_v3_t2 one_v3 1.0
 x101_v3_t2 teammax_t2 1.0
 x101_v3_t2 teammin_t2 -1.0
 x101_v3_t2 slots_t2 -1.0
 x101_v3_t2 window_x101 1.0
 x101_v3_t2 bottleneck_x101 0.7137636747300681
 x102_v3_t2 obj 0.32752611504091306
 x102_v3_t2 one_v3 1.0
 x102_v3_t2 teammax_t2 1.0
 x102_v3_t2 teammin_t2 -1.0
 x102_v3_t2 slots_t2 -1.0
 x102_v3_t2 window_x102 1.0
 x102_v3_t2 bottleneck_x102 0.7685756789297036
 x103_v3_t2 obj 0.38372338489746616
 x103_v3_t2 one_v3 1.0
 x103_v3_t2 teammax_t2 1.0
 x103_v3_t2 teammin_t2 -1.0
 x103_v3_t2 slots_t2 -1.0
 x103_v3_t2 window_x103 1.0
 x103_v3_t2 bottleneck_x103 0.6819205449007718
 x104_v3_t2 obj 0.35179485428611595
 x104_v3_t2 one_v3 1.0
 x104_v3_t2 teammax_t2 1.0
 x104_v3_t2 teammin_t2 -1.0
 x104_v3_t2 slots_t2 -1.0
 x104_v3_t2 window_x104 1.0
 x104_v3_t2 bottleneck_x104 0.6184974584789347
 x105_v4_t2 obj 0.7238492790995241
 x105_v4_t2 one_v4 1.0
 x105_v4_t2 teammax_t2 1.0
 x105_v4_t2 teammin_t2 -1.0
 x105_v4_t2 slots_t2 -1.0
 x105_v4_t2 window_x105 1.0
 x105_v4_t2 bottleneck_x105 0.8013576633262784
 x106_v4_t2 obj 0.6660983693660429
 x106_v4_t2 one_v4 1.0
 x106_v4_t2 teammax_t2 1.0
 x106_v4_t2 teammin_t2 -1.0
 x106_v4_t2 slots_t2 -1.0
 x106_v4_t2 window_x106 1.0
 x106_v4_t2 bottleneck_x106 0.7896728017337121
 x107_v4_t2 obj 0.6570193575660258
 x107_v4_t2 one_v4 1.0
 x107_v4_t2 teammax_t2 1.0
 x107_v4_t2 teammin_t2 -1.0
 x107_v4_t2 slots_t2 -1.0
 x107_v4_t2 window_x107 1.0
 x107_v4_t2 bottleneck_x107 0.7907593816529823
 x108_v4_t2 obj 0.720183742588182
 x108_v4_t2 one_v4 1.0
 x108_v4_t2 teammax_t2 1.0
 x108_v4_t2 teammin_t2 -1.0
 x108_v4_t2 slots_t2 -1.0
 x108_v4_t2 window_x108 1.0
 x108_v4_t2 bottleneck_x108 0.8011291554527341
 x109_v4_t2 obj 0.6509530961140447
 x109_v4_t2 one_v4 1.0
 x109_v4_t2 teammax_t2 1.0
 x109_v4_t2 teammin_t2 -1.0
 x109_v4_t2 slots_t2 -1.0
 x109_v4_t2 window_x109 1.0
 x109_v4_t2 bottleneck_x109 0.7916827641308557
 x110_v4_t2 obj 0.6571578113135653
 x110_v4_t2 one_v4 1.0
 x110_v4_t2 teammax_t2 1.0
 x110_v4_t2 teammin_t2 -1.0
 x110_v4_t2 slots_t2 -1.0
 x110_v4_t2 window_x110 1.0
 x110_v4_t2 bottleneck_x110 0.7907691183194968
 x111_v4_t2 obj 0.6592599157248815
 x111_v4_t2 one_v4 1.0
 x111_v4_t2 teammax_t2 1.0
 x111_v4_t2 teammin_t2 -1.0
 x111_v4_t2 slots_t2 -1.0
 x111_v4_t2 window_x111 1.0
 x111_v4_t2 bottleneck_x111 0.7904529490637081
 x112_v5_t2 obj 0.5060182691419369
 x112_v5_t2 one_v5 1.0
 x112_v5_t2 teammax_t2 1.0
 x112_v5_t2 teammin_t2 -1.0
 x112_v5_t2 slots_t2 -1.0
 x112_v5_t2 window_x112 1.0
 x112_v5_t2 bottleneck_x112 0.746302047892802
 x113_v5_t2 obj 0.5660040142742294
 x113_v5_t2 one_v5 1.0
 x113_v5_t2 teammax_t2 1.0
 x113_v5_t2 teammin_t2 -1.0
 x113_v5_t2 slots_t2 -1.0
 x113_v5_t2 window_x113 1.0
 x113_v5_t2 bottleneck_x113 0.767537652719184
 x114_v5_t2 obj 0.4973061673673534
 x114_v5_t2 one_v5 1.0
 x114_v5_t2 teammax_t2 1.0
 x114_v5_t2 teammin_t2 -1.0
 x114_v5_t2 slots_t2 -1.0
 x114_v5_t2 window_x114 1.0
 x114_v5_t2 bottleneck_x114 0.7509543786513599
 x115_v5_t2 obj 0.41674911368086615
 x115_v5_t2 one_v5 1.0
 x115_v5_t2 teammax_t2 1.0
 x115_v5_t2 teammin_t2 -1.0
 x115_v5_t2 slots_t2 -1.0
 x115_v5_t2 window_x115 1.0
 x115_v5_t2 bottleneck_x115 0.9568036542205779
 x116_v5_t2 obj 0.4287023920479342
 x116_v5_t2 one_v5 1.0
 x116_v5_t2 teammax_t2 1.0
 x116_v5_t2 teammin_t2 -1.0
 x116_v5_t2 slots_t2 -1.0
 x116_v5_t2 window_x116 1.0
 x116_v5_t2 bottleneck_x116 1.0
 x117_v0_t0 obj 0.5128297424578906
 x117_v0_t0 one_v0 1.0
 x117_v0_t0 teammax_t0 1.0
 x117_v0_t0 teammin_t0 -1.0
 x117_v0_t0 slots_t0 -1.0
 x117_v0_t0 window_x117 1.0
 x117_v0_t0 bottleneck_x117 0.8223617895329354
 x118_v0_t0 obj 0.5075824928906616
 x118_v0_t0 one_v0 1.0
 x118_v0_t0 teammax_t0 1.0
 x118_v0_t0 teammin_t0 -1.0
 x118_v0_t0 slots_t0 -1.0
 x118_v0_t0 window_x118 1.0
 x118_v0_t0 bottleneck_x118 0.8331626206032203
 x119_v0_t0 obj 0.4550527421315914
 x119_v0_t0 one_v0 1.0
 x119_v0_t0 teammax_t0 1.0
 x119_v0_t0 teammin_t0 -1.0
 x119_v0_t0 slots_t0 -1.0
 x119_v0_t0 window_x119 1.0
 x119_v0_t0 bottleneck_x119 0.8779705132538178
 x120_v0_t0 obj 0.5123476189665187
 x120_v0_t0 one_v0 1.0
 x120_v0_t0 teammax_t0 1.0
 x120_v0_t0 teammin_t0 -1.0
 x120_v0_t0 slots_t0 -1.0
 x120_v0_t0 window_x120 1.0
 x120_v0_t0 bottleneck_x120 0.8331626206032203
 x121_v0_t0 obj 0.4498054925643624
 x121_v0_t0 one_v0 1.0
 x121_v0_t0 teammax_t0 1.0
 x121_v0_t0 teammin_t0 -1.0
 x121_v0_t0 slots_t0 -1.0
 x121_v0_t0 window_x121 1.0
 x121_v0_t0 bottleneck_x121 0.8887713443241028
 x122_v1_t0 obj 0.43971884304532555
 x122_v1_t0 one_v1 1.0
 x122_v1_t0 teammax_t0 1.0
 x122_v1_t0 teammin_t0 -1.0
 x122_v1_t0 slots_t0 -1.0
 x122_v1_t0 window_x122 1.0
 x122_v1_t0 bottleneck_x122 0.5913721050134415
 x123_v1_t0 obj 0.4881491348074639
 x123_v1_t0 one_v1 1.0
 x123_v1_t0 teammax_t0 1.0
 x123_v1_t0 teammin_t0 -1.0
 x123_v1_t0 slots_t0 -1.0
 x123_v1_t0 window_x123 1.0
 x123_v1_t0 bottleneck_x123 0.5727159844135259
 x124_v1_t0 obj 0.38099293296935516
 x124_v1_t0 one_v1 1.0
 x124_v1_t0 teammax_t0 1.0
 x124_v1_t0 teammin_t0 -1.0
 x124_v1_t0 slots_t0 -1.0
 x124_v1_t0 window_x124 1.0
 x124_v1_t0 bottleneck_x124 0.6224023241773424
 x125_v1_t0 obj 0.48286024040239983
 x125_v1_t0 one_v1 1.0
 x125_v1_t0 teammax_t0 1.0
 x125_v1_t0 teammin_t0 -1.0
 x125_v1_t0 slots_t0 -1.0
 x125_v1_t0 window_x125 1.0
 x125_v1_t0 bottleneck_x125 0.582316723142668
 x126_v1_t0 obj 0.38579587750613165
 x126_v1_t0 one_v1 1.0
 x126_v1_t0 teammax_t0 1.0
 x126_v1_t0 teammin_t0 -1.0
 x126_v1_t0 slots_t0 -1.0
 x126_v1_t0 window_x126 1.0
 x126_v1_t0 bottleneck_x126 0.6224023241773424
 x127_v2_t0 obj 0.3399348479816812
 x127_v2_t0 one_v2 1.0
 x127_v2_t0 teammax_t0 1.0
 x127_v2_t0 teammin_t0 -1.0
 x127_v2_t0 slots_t0 -1.0
 x127_v2_t0 window_x127 1.0
 x127_v2_t0 bottleneck_x127 0.5626695257481077
 x128_v2_t0 obj 0.28592415696290535
 x128_v2_t0 one_v2 1.0
 x128_v2_t0 teammax_t0 1.0
 x128_v2_t0 teammin_t0 -1.0
 x128_v2_t0 slots_t0 -1.0
 x128_v2_t0 window_x128 1.0
 x128_v2_t0 bottleneck_x128 0.5915597297972568
 x129_v2_t0 obj 0.290341463617167
 x129_v2_t0 one_v2 1.0
 x129_v2_t0 teammax_t0 1.0
 x129_v2_t0 teammin_t0 -1.0
 x129_v2_t0 slots_t0 -1.0
 x129_v2_t0 window_x129 1.0
 x129_v2_t0 bottleneck_x129 0.5915597297972568
 x130_v2_t0 obj 0.2972483840976243
 x130_v2_t0 one_v2 1.0
 x130_v2_t0 teammax_t0 1.0
 x130_v2_t0 teammin_t0 -1.0
 x130_v2_t0 slots_t0 -1.0
 x130_v2_t0 window_x130 1.0
 x130_v2_t0 bottleneck_x130 0.5915597297972568
 x131_v2_t0 obj 0.35835046866427156
 x131_v2_t0 one_v2 1.0
 x131_v2_t0 teammax_t0 1.0
 x131_v2_t0 teammin_t0 -1.0
 x131_v2_t0 slots_t0 -1.0
 x131_v2_t0 window_x131 1.0
 x131_v2_t0 bottleneck_x131 0.6161551994933439
 x132_v3_t0 obj 0.5146858630021518
 x132_v3_t0 one_v3 1.0
 x132_v3_t0 teammax_t0 1.0
 x132_v3_t0 teammin_t0 -1.0
 x132_v3_t0 slots_t0 -1.0
 x132_v3_t0 window_x132 1.0
 x132_v3_t0 bottleneck_x132 0.6001126699743237
 x133_v3_t0 obj 0.5097858578915777
 x133_v3_t0 one_v3 1.0
 x133_v3_t0 teammax_t0 1.0
 x133_v3_t0 teammin_t0 -1.0
 x133_v3_t0 slots_t0 -1.0
 x133_v3_t0 window_x133 1.0
 x133_v3_t0 bottleneck_x133 0.6098334179375802
 x134_v3_t0 obj 0.5142356447418266
 x134_v3_t0 one_v3 1.0
 x134_v3_t0 teammax_t0 1.0
 x134_v3_t0 teammin_t0 -1.0
 x134_v3_t0 slots_t0 -1.0
 x134_v3_t0 window_x134 1.0
 x134_v3_t0 bottleneck_x134 0.6098334179375802
 x135_v3_t0 obj 0.5211933514022873
 x135_v3_t0 one_v3 1.0
 x135_v3_t0 teammax_t0 1.0
 x135_v3_t0 teammin_t0 -1.0
 x135_v3_t0 slots_t0 -1.0
 x135_v3_t0 window_x135 1.0
 x135_v3_t0 bottleneck_x135 0.6098334179375802
 x136_v3_t0 obj 0.3946296426635946
 x136_v3_t0 one_v3 1.0
 x136_v3_t0 teammax_t0 1.0
 x136_v3_t0 teammin_t0 -1.0
 x136_v3_t0 slots_t0 -1.0
 x136_v3_t0 window_x136 1.0
 x136_v3_t0 bottleneck_x136 0.7589111276484003
 x137_v4_t0 obj 0.4815903249606547
 x137_v4_t0 one_v4 1.0
 x137_v4_t0 teammax_t0 1.0
 x137_v4_t0 teammin_t0 -1.0
 x137_v4_t0 slots_t0 -1.0
 x137_v4_t0 window_x137 1.0
 x137_v4_t0 bottleneck_x137 0.9085352892473766
 x138_v4_t0 obj 0.6911423182737865
 x138_v4_t0 one_v4 1.0
 x138_v4_t0 teammax_t0 1.0
 x138_v4_t0 teammin_t0 -1.0
 x138_v4_t0 slots_t0 -1.0
 x138_v4_t0 window_x138 1.0
 x138_v4_t0 bottleneck_x138 0.8183609811858343
 x139_v4_t0 obj 0.6963147200826233
 x139_v4_t0 one_v4 1.0
 x139_v4_t0 teammax_t0 1.0
 x139_v4_t0 teammin_t0 -1.0
 x139_v4_t0 slots_t0 -1.0
 x139_v4_t0 window_x139 1.0
 x139_v4_t0 bottleneck_x139 0.8183609811858343
 x140_v4_t0 obj 0.47512485297804724
 x140_v4_t0 one_v4 1.0
 x140_v4_t0 teammax_t0 1.0
 x140_v4_t0 teammin_t0 -1.0
 x140_v4_t0 slots_t0 -1.0
 x140_v4_t0 window_x140 1.0
 x140_v4_t0 bottleneck_x140 0.9924364370210731
 x141_v4_t0 obj 0.7044023107306797
 x141_v4_t0 one_v4 1.0
 x141_v4_t0 teammax_t0 1.0
 x141_v4_t0 teammin_t0 -1.0
 x141_v4_t0 slots_t0 -1.0
 x141_v4_t0 window_x141 1.0
 x141_v4_t0 bottleneck_x141 0.8183609811858343
 x142_v5_t0 obj 1.0
 x142_v5_t0 one_v5 1.0
 x142_v5_t0 teammax_t0 1.0
 x142_v5_t0 teammin_t0 -1.0
 x142_v5_t0 slots_t0 -1.0
 x142_v5_t0 window_x142 1.0
 x142_v5_t0 bottleneck_x142 0.7269249856029876
 x143_v5_t0 obj 1.0
 x143_v5_t0 one_v5 1.0
 x143_v5_t0 teammax_t0 1.0
 x143_v5_t0 teammin_t0 -1.0
 x143_v5_t0 slots_t0 -1.0
 x143_v5_t0 window_x143 1.0
 x143_v5_t0 bottleneck_x143 0.7269249856029876
 x144_v5_t0 obj 1.0
 x144_v5_t0 one_v5 1.0
 x144_v5_t0 teammax_t0 1.0
 x144_v5_t0 teammin_t0 -1.0
 x144_v5_t0 slots_t0 -1.0
 x144_v5_t0 window_x144 1.0
 x144_v5_t0 bottleneck_x144 0.7269249856029876
 x145_v5_t0 obj 0.5127056769829924
 x145_v5_t0 one_v5 1.0
 x145_v5_t0 teammax_t0 1.0
 x145_v5_t0 teammin_t0 -1.0
 x145_v5_t0 slots_t0 -1.0
 x145_v5_t0 window_x145 1.0
 x145_v5_t0 bottleneck_x145 0.78450147151679
 x146_v5_t0 obj 0.5103651181080033
 x146_v5_t0 one_v5 1.0
 x146_v5_t0 teammax_t0 1.0
 x146_v5_t0 teammin_t0 -1.0
 x146_v5_t0 slots_t0 -1.0
 x146_v5_t0 window_x146 1.0
 x146_v5_t0 bottleneck_x146 0.7863741434432794
 x147_v0_t1 obj 0.46350354155045975
 x147_v0_t1 one_v0 1.0
 x147_v0_t1 teammax_t1 1.0
 x147_v0_t1 teammin_t1 -1.0
 x147_v0_t1 slots_t1 -1.0
 x147_v0_t1 window_x147 1.0
 x147_v0_t1 bottleneck_x147 0.6940138529006186
 x148_v0_t1 obj 0.4694709297225349
 x148_v0_t1 one_v0 1.0
 x148_v0_t1 teammax_t1 1.0
 x148_v0_t1 teammin_t1 -1.0
 x148_v0_t1 slots_t1 -1.0
 x148_v0_t1 window_x148 1.0
 x148_v0_t1 bottleneck_x148 0.6940138529006186
 x149_v0_t1 obj 0.4057265412241606
 x149_v0_t1 one_v0 1.0
 x149_v0_t1 teammax_t1 1.0
 x149_v0_t1 teammin_t1 -1.0
 x149_v0_t1 slots_t1 -1.0
 x149_v0_t1 window_x149 1.0
 x149_v0_t1 bottleneck_x149 0.7496225766215009
 x150_v0_t1 obj 0.41169392939623567
 x150_v0_t1 one_v0 1.0
 x150_v0_t1 teammax_t1 1.0
 x150_v0_t1 teammin_t1 -1.0
 x150_v0_t1 slots_t1 -1.0
 x150_v0_t1 window_x150 1.0
 x150_v0_t1 bottleneck_x150 0.7496225766215009
 x151_v0_t1 obj 0.4860602890199655
 x151_v0_t1 one_v0 1.0
 x151_v0_t1 teammax_t1 1.0
 x151_v0_t1 teammin_t1 -1.0
 x151_v0_t1 slots_t1 -1.0
 x151_v0_t1 window_x151 1.0
 x151_v0_t1 bottleneck_x151 0.6940138529006186
 x152_v1_t1 obj 0.3365641486820088
 x152_v1_t1 one_v1 1.0
 x152_v1_t1 teammax_t1 1.0
 x152_v1_t1 teammin_t1 -1.0
 x152_v1_t1 slots_t1 -1.0
 x152_v1_t1 window_x152 1.0
 x152_v1_t1 bottleneck_x152 0.49871453066391846
 x153_v1_t1 obj 0.4384314561150535
 x153_v1_t1 one_v1 1.0
 x153_v1_t1 teammax_t1 1.0
 x153_v1_t1 teammin_t1 -1.0
 x153_v1_t1 slots_t1 -1.0
 x153_v1_t1 window_x153 1.0
 x153_v1_t1 bottleneck_x153 0.4586289296292441
 x154_v1_t1 obj 0.3425788970776718
 x154_v1_t1 one_v1 1.0
 x154_v1_t1 teammax_t1 1.0
 x154_v1_t1 teammin_t1 -1.0
 x154_v1_t1 slots_t1 -1.0
 x154_v1_t1 window_x154 1.0
 x154_v1_t1 bottleneck_x154 0.49871453066391846
 x155_v1_t1 obj 0.44444620451071654
 x155_v1_t1 one_v1 1.0
 x155_v1_t1 teammax_t1 1.0
 x155_v1_t1 teammin_t1 -1.0
 x155_v1_t1 slots_t1 -1.0
 x155_v1_t1 window_x155 1.0
 x155_v1_t1 bottleneck_x155 0.4586289296292441
 x156_v1_t1 obj 0.3592999179568281
 x156_v1_t1 one_v1 1.0
 x156_v1_t1 teammax_t1 1.0
 x156_v1_t1 teammin_t1 -1.0
 x156_v1_t1 slots_t1 -1.0
 x156_v1_t1 window_x156 1.0
 x156_v1_t1 bottleneck_x156 0.49871453066391846
 x157_v2_t1 obj 0.3436337770442149
 x157_v2_t1 one_v2 1.0
 x157_v2_t1 teammax_t1 1.0
 x157_v2_t1 teammin_t1 -1.0
 x157_v2_t1 slots_t1 -1.0
 x157_v2_t1 window_x157 1.0
 x157_v2_t1 bottleneck_x157 0.3948660664306156
 x158_v2_t1 obj 0.24506264732636787
 x158_v2_t1 one_v2 1.0
 x158_v2_t1 teammax_t1 1.0
 x158_v2_t1 teammin_t1 -1.0
 x158_v2_t1 slots_t1 -1.0
 x158_v2_t1 window_x158 1.0
 x158_v2_t1 bottleneck_x158 0.4764021289399312
 x159_v2_t1 obj 0.25059445971945943
 x159_v2_t1 one_v2 1.0
 x159_v2_t1 teammax_t1 1.0
 x159_v2_t1 teammin_t1 -1.0
 x159_v2_t1 slots_t1 -1.0
 x159_v2_t1 window_x159 1.0
 x159_v2_t1 bottleneck_x159 0.4764021289399312
 x160_v2_t1 obj 0.26597291687839153
 x160_v2_t1 one_v2 1.0
 x160_v2_t1 teammax_t1 1.0
 x160_v2_t1 teammin_t1 -1.0
 x160_v2_t1 slots_t1 -1.0
 x160_v2_t1 window_x160 1.0
 x160_v2_t1 bottleneck_x160 0.4764021289399312
 x161_v2_t1 obj 0.2725922637952638
 x161_v2_t1 one_v2 1.0
 x161_v2_t1 teammax_t1 1.0
 x161_v2_t1 teammin_t1 -1.0
 x161_v2_t1 slots_t1 -1.0
 x161_v2_t1 window_x161 1.0
 x161_v2_t1 bottleneck_x161 0.5162322757988407
 x162_v3_t1 obj 0.468623895978301
 x162_v3_t1 one_v3 1.0
 x162_v3_t1 teammax_t1 1.0
 x162_v3_t1 teammin_t1 -1.0
 x162_v3_t1 slots_t1 -1.0
 x162_v3_t1 window_x162 1.0
 x162_v3_t1 bottleneck_x162 0.48459952700523845
 x163_v3_t1 obj 0.47419638346251825
 x163_v3_t1 one_v3 1.0
 x163_v3_t1 teammax_t1 1.0
 x163_v3_t1 teammin_t1 -1.0
 x163_v3_t1 slots_t1 -1.0
 x163_v3_t1 window_x163 1.0
 x163_v3_t1 bottleneck_x163 0.48459952700523845
 x164_v3_t1 obj 0.4896879175123247
 x164_v3_t1 one_v3 1.0
 x164_v3_t1 teammax_t1 1.0
 x164_v3_t1 teammin_t1 -1.0
 x164_v3_t1 slots_t1 -1.0
 x164_v3_t1 window_x164 1.0
 x164_v3_t1 bottleneck_x164 0.48459952700523845
 x165_v3_t1 obj 0.3485676756397438
 x165_v3_t1 one_v3 1.0
 x165_v3_t1 teammax_t1 1.0
 x165_v3_t1 teammin_t1 -1.0
 x165_v3_t1 slots_t1 -1.0
 x165_v3_t1 window_x165 1.0
 x165_v3_t1 bottleneck_x165 0.6433979846793152
 x166_v3_t1 obj 0.35414016312396107
 x166_v3_t1 one_v3 1.0
 x166_v3_t1 teammax_t1 1.0
 x166_v3_t1 teammin_t1 -1.0
 x166_v3_t1 slots_t1 -1.0
 x166_v3_t1 window_x166 1.0
 x166_v3_t1 bottleneck_x166 0.6433979846793152
 x167_v4_t1 obj 0.6432959351951066
 x167_v4_t1 one_v4 1.0
 x167_v4_t1 teammax_t1 1.0
 x167_v4_t1 teammin_t1 -1.0
 x167_v4_t1 slots_t1 -1.0
 x167_v4_t1 window_x167 1.0
 x167_v4_t1 bottleneck_x167 0.6618186175204072
 x168_v4_t1 obj 0.6497733565442816
 x168_v4_t1 one_v4 1.0
 x168_v4_t1 teammax_t1 1.0
 x168_v4_t1 teammin_t1 -1.0
 x168_v4_t1 slots_t1 -1.0
 x168_v4_t1 window_x168 1.0
 x168_v4_t1 bottleneck_x168 0.6618186175204072
 x169_v4_t1 obj 0.6432959351951066
 x169_v4_t1 one_v4 1.0
 x169_v4_t1 teammax_t1 1.0
 x169_v4_t1 teammin_t1 -1.0
 x169_v4_t1 slots_t1 -1.0
 x169_v4_t1 window_x169 1.0
 x169_v4_t1 bottleneck_x169 0.6618186175204072
 x170_v4_t1 obj 0.6677806097987578
 x170_v4_t1 one_v4 1.0
 x170_v4_t1 teammax_t1 1.0
 x170_v4_t1 teammin_t1 -1.0
 x170_v4_t1 slots_t1 -1.0
 x170_v4_t1 window_x170 1.0
 x170_v4_t1 bottleneck_x170 0.6618186175204072
 x171_v4_t1 obj 0.6497733565442816
 x171_v4_t1 one_v4 1.0
 x171_v4_t1 teammax_t1 1.0
 x171_v4_t1 teammin_t1 -1.0
 x171_v4_t1 slots_t1 -1.0
 x171_v4_t1 window_x171 1.0
 x171_v4_t1 bottleneck_x171 0.6618186175204072
 x172_v5_t1 obj 0.4702963828905255
 x172_v5_t1 one_v5 1.0
 x172_v5_t1 teammax_t1 1.0
 x172_v5_t1 teammin_t1 -1.0
 x172_v5_t1 slots_t1 -1.0
 x172_v5_t1 window_x172 1.0
 x172_v5_t1 bottleneck_x172 0.6491134813196638
 x173_v5_t1 obj 0.4679558240155364
 x173_v5_t1 one_v5 1.0
 x173_v5_t1 teammax_t1 1.0
 x173_v5_t1 teammin_t1 -1.0
 x173_v5_t1 slots_t1 -1.0
 x173_v5_t1 window_x173 1.0
 x173_v5_t1 bottleneck_x173 0.6509861532461534
 x174_v5_t1 obj 0.47487217700668805
 x174_v5_t1 one_v5 1.0
 x174_v5_t1 teammax_t1 1.0
 x174_v5_t1 teammin_t1 -1.0
 x174_v5_t1 slots_t1 -1.0
 x174_v5_t1 window_x174 1.0
 x174_v5_t1 bottleneck_x174 0.6496419964689996
 x175_v5_t1 obj 0.47603773363184027
 x175_v5_t1 one_v5 1.0
 x175_v5_t1 teammax_t1 1.0
 x175_v5_t1 teammin_t1 -1.0
 x175_v5_t1 slots_t1 -1.0
 x175_v5_t1 window_x175 1.0
 x175_v5_t1 bottleneck_x175 0.6491134813196638
 x176_v5_t1 obj 0.4736971747568512
 x176_v5_t1 one_v5 1.0
 x176_v5_t1 teammax_t1 1.0
 x176_v5_t1 teammin_t1 -1.0
 x176_v5_t1 slots_t1 -1.0
 x176_v5_t1 window_x176 1.0
 x176_v5_t1 bottleneck_x176 0.6509861532461534
 x177_v0_t2 obj 0.4395337405655927
 x177_v0_t2 one_v0 1.0
 x177_v0_t2 teammax_t2 1.0
 x177_v0_t2 teammin_t2 -1.0
 x177_v0_t2 slots_t2 -1.0
 x177_v0_t2 window_x177 1.0
 x177_v0_t2 bottleneck_x177 0.5830297732929187
 x178_v0_t2 obj 0.44342965540115475
 x178_v0_t2 one_v0 1.0
 x178_v0_t2 teammax_t2 1.0
 x178_v0_t2 teammin_t2 -1.0
 x178_v0_t2 slots_t2 -1.0
 x178_v0_t2 window_x178 1.0
 x178_v0_t2 bottleneck_x178 0.5830297732929187
 x179_v0_t2 obj 0.45529341362135844
 x179_v0_t2 one_v0 1.0
 x179_v0_t2 teammax_t2 1.0
 x179_v0_t2 teammin_t2 -1.0
 x179_v0_t2 slots_t2 -1.0
 x179_v0_t2 window_x179 1.0
 x179_v0_t2 bottleneck_x179 0.5830297732929187
 x180_v0_t2 obj 0.48593990278645444
 x180_v0_t2 one_v0 1.0
 x180_v0_t2 teammax_t2 1.0
 x180_v0_t2 teammin_t2 -1.0
 x180_v0_t2 slots_t2 -1.0
 x180_v0_t2 window_x180 1.0
 x180_v0_t2 bottleneck_x180 0.5830297732929187
 x181_v0_t2 obj 0.6131574930322489
 x181_v0_t2 one_v0 1.0
 x181_v0_t2 teammax_t2 1.0
 x181_v0_t2 teammin_t2 -1.0
 x181_v0_t2 slots_t2 -1.0
 x181_v0_t2 window_x181 1.0
 x181_v0_t2 bottleneck_x181 0.6928822333399893
 x182_v1_t2 obj 0.5003470683675764
 x182_v1_t2 one_v1 1.0
 x182_v1_t2 teammax_t2 1.0
 x182_v1_t2 teammin_t2 -1.0
 x182_v1_t2 slots_t2 -1.0
 x182_v1_t2 window_x182 1.0
 x182_v1_t2 bottleneck_x182 0.5724429930306562
 x183_v1_t2 obj 0.6022143758006209
 x183_v1_t2 one_v1 1.0
 x183_v1_t2 teammax_t2 1.0
 x183_v1_t2 teammin_t2 -1.0
 x183_v1_t2 slots_t2 -1.0
 x183_v1_t2 window_x183 1.0
 x183_v1_t2 bottleneck_x183 0.5323573919959815
 x184_v1_t2 obj 0.3566519294755396
 x184_v1_t2 one_v1 1.0
 x184_v1_t2 teammax_t2 1.0
 x184_v1_t2 teammin_t2 -1.0
 x184_v1_t2 slots_t2 -1.0
 x184_v1_t2 window_x184 1.0
 x184_v1_t2 bottleneck_x184 0.6469023215855941
 x185_v1_t2 obj 0.5028268282081204
 x185_v1_t2 one_v1 1.0
 x185_v1_t2 teammax_t2 1.0
 x185_v1_t2 teammin_t2 -1.0
 x185_v1_t2 slots_t2 -1.0
 x185_v1_t2 window_x185 1.0
 x185_v1_t2 bottleneck_x185 0.5724429930306562
 x186_v1_t2 obj 0.4585192369085843
 x186_v1_t2 one_v1 1.0
 x186_v1_t2 teammax_t2 1.0
 x186_v1_t2 teammin_t2 -1.0
 x186_v1_t2 slots_t2 -1.0
 x186_v1_t2 window_x186 1.0
 x186_v1_t2 bottleneck_x186 0.6068167205509197
 x187_v2_t2 obj 0.3956951136065248
 x187_v2_t2 one_v2 1.0
 x187_v2_t2 teammax_t2 1.0
 x187_v2_t2 teammin_t2 -1.0
 x187_v2_t2 slots_t2 -1.0
 x187_v2_t2 window_x187 1.0
 x187_v2_t2 bottleneck_x187 0.5450458697641352
 x188_v2_t2 obj 0.2635375406109291
 x188_v2_t2 one_v2 1.0
 x188_v2_t2 teammax_t2 1.0
 x188_v2_t2 teammin_t2 -1.0
 x188_v2_t2 slots_t2 -1.0
 x188_v2_t2 window_x188 1.0
 x188_v2_t2 bottleneck_x188 0.6143700722118361
 x189_v2_t2 obj 0.3979757686423538
 x189_v2_t2 one_v2 1.0
 x189_v2_t2 teammax_t2 1.0
 x189_v2_t2 teammin_t2 -1.0
 x189_v2_t2 slots_t2 -1.0
 x189_v2_t2 window_x189 1.0
 x189_v2_t2 bottleneck_x189 0.5450458697641352
 x190_v2_t2 obj 0.265818195646758
 x190_v2_t2 one_v2 1.0
 x190_v2_t2 teammax_t2 1.0
 x190_v2_t2 teammin_t2 -1.0
 x190_v2_t2 slots_t2 -1.0
 x190_v2_t2 window_x190 1.0
 x190_v2_t2 bottleneck_x190 0.6143700722118361
 x191_v2_t2 obj 0.3992708847959314
 x191_v2_t2 one_v2 1.0
 x191_v2_t2 teammax_t2 1.0
 x191_v2_t2 teammin_t2 -1.0
 x191_v2_t2 slots_t2 -1.0
 x191_v2_t2 window_x191 1.0
 x191_v2_t2 bottleneck_x191 0.5889884783356168
 x192_v3_t2 obj 0.6083742771414423
 x192_v3_t2 one_v3 1.0
 x192_v3_t2 teammax_t2 1.0
 x192_v3_t2 teammin_t2 -1.0
 x192_v3_t2 slots_t2 -1.0
 x192_v3_t2 window_x192 1.0
 x192_v3_t2 bottleneck_x192 0.48358106940067214
 x193_v3_t2 obj 0.6106717016995935
 x193_v3_t2 one_v3 1.0
 x193_v3_t2 teammax_t2 1.0
 x193_v3_t2 teammin_t2 -1.0
 x193_v3_t2 slots_t2 -1.0
 x193_v3_t2 window_x193 1.0
 x193_v3_t2 bottleneck_x193 0.48358106940067214
 x194_v3_t2 obj 0.5135031356797224
 x194_v3_t2 one_v3 1.0
 x194_v3_t2 teammax_t2 1.0
 x194_v3_t2 teammin_t2 -1.0
 x194_v3_t2 slots_t2 -1.0
 x194_v3_t2 window_x194 1.0
 x194_v3_t2 bottleneck_x194 0.5627095443371888
 x195_v3_t2 obj 0.5171412326217548
 x195_v3_t2 one_v3 1.0
 x195_v3_t2 teammax_t2 1.0
 x195_v3_t2 teammin_t2 -1.0
 x195_v3_t2 slots_t2 -1.0
 x195_v3_t2 window_x195 1.0
 x195_v3_t2 bottleneck_x195 0.5627095443371888
 x196_v3_t2 obj 0.6230307713134561
 x196_v3_t2 one_v3 1.0
 x196_v3_t2 teammax_t2 1.0
 x196_v3_t2 teammin_t2 -1.0
 x196_v3_t2 slots_t2 -1.0
 x196_v3_t2 window_x196 1.0
 x196_v3_t2 bottleneck_x196 0.48358106940067214
 x197_v4_t2 obj 0.3275372722110288
 x197_v4_t2 one_v4 1.0
 x197_v4_t2 teammax_t2 1.0
 x197_v4_t2 teammin_t2 -1.0
 x197_v4_t2 slots_t2 -1.0
 x197_v4_t2 window_x197 1.0
 x197_v4_t2 bottleneck_x197 0.5889629676910892
 x198_v4_t2 obj 0.33176617122057056
 x198_v4_t2 one_v4 1.0
 x198_v4_t2 teammax_t2 1.0
 x198_v4_t2 teammin_t2 -1.0
 x198_v4_t2 slots_t2 -1.0
 x198_v4_t2 window_x198 1.0
 x198_v4_t2 bottleneck_x198 0.5889629676910892
 x199_v4_t2 obj 0.3275372722110288
 x199_v4_t2 one_v4 1.0
 x199_v4_t2 teammax_t2 1.0
 x199_v4_t2 teammin_t2 -1.0
 x199_v4_t2 slots_t2 -1.0
 x199_v4_t2 window_x199 1.0
 x199_v4_t2 bottleneck_x199 0.5889629676910892
 x200_v4_t2 obj 0.33176617122057056
 x200_v4_t2 one_v4 1.0
 x200_v4_t2 teammax_t2 1.0
 x200_v4_t2 teammin_t2 -1.0
 x200_v4_t2 slots_t2 -1.0
 x200_v4_t2 window_x200 1.0
 x200_v4_t2 bottleneck_x200 0.5889629676910892
 x201_v4_t2 obj 0.34464392586985143
 x201_v4_t2 one_v4 1.0
 x201_v4_t2 teammax_t2 1.0
 x201_v4_t2 teammin_t2 -1.0
 x201_v4_t2 slots_t2 -1.0
 x201_v4_t2 window_x201 1.0
 x201_v4_t2 bottleneck_x201 0.5889629676910892
 x202_v5_t2 obj 0.6266346244085671
 x202_v5_t2 one_v5 1.0
 x202_v5_t2 teammax_t2 1.0
 x202_v5_t2 teammin_t2 -1.0
 x202_v5_t2 slots_t2 -1.0
 x202_v5_t2 window_x202 1.0
 x202_v5_t2 bottleneck_x202 0.7298162576940658
 x203_v5_t2 obj 0.6242940655335782
 x203_v5_t2 one_v5 1.0
 x203_v5_t2 teammax_t2 1.0
 x203_v5_t2 teammin_t2 -1.0
 x203_v5_t2 slots_t2 -1.0
 x203_v5_t2 window_x203 1.0
 x203_v5_t2 bottleneck_x203 0.7316889296205553
 x204_v5_t2 obj 0.6312104185247297
 x204_v5_t2 one_v5 1.0
 x204_v5_t2 teammax_t2 1.0
 x204_v5_t2 teammin_t2 -1.0
 x204_v5_t2 slots_t2 -1.0
 x204_v5_t2 window_x204 1.0
 x204_v5_t2 bottleneck_x204 0.7303447728434015
 x205_v5_t2 obj 0.48947108273889584
 x205_v5_t2 one_v5 1.0
 x205_v5_t2 teammax_t2 1.0
 x205_v5_t2 teammin_t2 -1.0
 x205_v5_t2 slots_t2 -1.0
 x205_v5_t2 window_x205 1.0
 x205_v5_t2 bottleneck_x205 0.811319036247444
 x206_v5_t2 obj 0.4871305238639068
 x206_v5_t2 one_v5 1.0
 x206_v5_t2 teammax_t2 1.0
 x206_v5_t2 teammin_t2 -1.0
 x206_v5_t2 slots_t2 -1.0
 x206_v5_t2 window_x206 1.0
 x206_v5_t2 bottleneck_x206 0.8131917081739334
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
 tot_t0_0 window_x139 -1.0
 tot_t0_0 window_x140 -1.0
 tot_t0_0 window_x141 -1.0
 tot_t0_0 window_x142 -1.0
 tot_t0_0 window_x143 -1.0
 tot_t0_0 window_x144 -1.0
 tot_t0_0 window_x145 -1.0
 tot_t0_0 window_x146 -1.0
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
 tot_t2_0 window_x113 -1.0
 tot_t2_0 window_x114 -1.0
 tot_t2_0 window_x115 -1.0
 tot_t2_0 window_x116 -1.0
 tot_t2_0 window_x177 -1.0
 tot_t2_0 window_x178 -1.0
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
 BV bnd x21_v3_t0
 BV bnd x22_v3_t0
 BV bnd x23_v3_t0
 BV bnd x24_v3_t0
 BV bnd x25_v3_t0
 BV bnd x26_v3_t0
 BV bnd x27_v4_t0
 BV bnd x28_v4_t0
 BV bnd x29_v4_t0
 BV bnd x30_v4_t0
 BV bnd x31_v4_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v5_t0
 BV bnd x35_v5_t0
 BV bnd x36_v5_t0
 BV bnd x37_v5_t0
 BV bnd x38_v5_t0
 BV bnd x39_v5_t0
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v0_t1
 BV bnd x45_v0_t1
 BV bnd x46_v0_t1
 BV bnd x47_v1_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v1_t1
 BV bnd x53_v1_t1
 BV bnd x54_v2_t1
 BV bnd x55_v2_t1
 BV bnd x56_v2_t1
 BV bnd x57_v2_t1
 BV bnd x58_v2_t1
 BV bnd x59_v3_t1
 BV bnd x60_v3_t1
 BV bnd x61_v3_t1
 BV bnd x62_v3_t1
 BV bnd x63_v3_t1
 BV bnd x64_v3_t1
 BV bnd x65_v4_t1
 BV bnd x66_v4_t1
 BV bnd x67_v4_t1
 BV bnd x68_v4_t1
 BV bnd x69_v4_t1
 BV bnd x70_v4_t1
 BV bnd x71_v4_t1
 BV bnd x72_v5_t1
 BV bnd x73_v5_t1
 BV bnd x74_v5_t1
 BV bnd x75_v5_t1
 BV bnd x76_v5_t1
 BV bnd x77_v5_t1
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
 BV bnd x90_v1_t2
 BV bnd x91_v1_t2
 BV bnd x92_v1_t2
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
 BV bnd x105_v4_t2
 BV bnd x106_v4_t2
 BV bnd x107_v4_t2
 BV bnd x108_v4_t2
 BV bnd x109_v4_t2
 BV bnd x110_v4_t2
 BV bnd x111_v4_t2
 BV bnd x112_v5_t2
 BV bnd x113_v5_t2
 BV bnd x114_v5_t2
 BV bnd x115_v5_t2
 BV bnd x116_v5_t2
 BV bnd x117_v0_t0
 BV bnd x118_v0_t0
 BV bnd x119_v0_t0
 BV bnd x120_v0_t0
 BV bnd x121_v0_t0
 BV bnd x122_v1_t0
 BV bnd x123_v1_t0
 BV bnd x124_v1_t0
 BV bnd x125_v1_t0
 BV bnd x126_v1_t0
 BV bnd x127_v2_t0
 BV bnd x128_v2_t0
 BV bnd x129_v2_t0
 BV bnd x130_v2_t0
 BV bnd x131_v2_t0
 BV bnd x132_v3_t0
 BV bnd x133_v3_t0
 BV bnd x134_v3_t0
 BV bnd x135_v3_t0
 BV bnd x136_v3_t0
 BV bnd x137_v4_t0
 BV bnd x138_v4_t0
 BV bnd x139_v4_t0
 BV bnd x140_v4_t0
 BV bnd x141_v4_t0
 BV bnd x142_v5_t0
 BV bnd x143_v5_t0
 BV bnd x144_v5_t0
 BV bnd x145_v5_t0
 BV bnd x146_v5_t0
 BV bnd x147_v0_t1
 BV bnd x148_v0_t1
 BV bnd x149_v0_t1
 BV bnd x150_v0_t1
 BV bnd x151_v0_t1
 BV bnd x152_v1_t1
 BV bnd x153_v1_t1
 BV bnd x154_v1_t1
 BV bnd x155_v1_t1
 BV bnd x156_v1_t1
 BV bnd x157_v2_t1
 BV bnd x158_v2_t1
 BV bnd x159_v2_t1
 BV bnd x160_v2_t1
 BV bnd x161_v2_t1
 BV bnd x162_v3_t1
 BV bnd x163_v3_t1
 BV bnd x164_v3_t1
 BV bnd x165_v3_t1
 BV bnd x166_v3_t1
 BV bnd x167_v4_t1
 BV bnd x168_v4_t1
 BV bnd x169_v4_t1
 BV bnd x170_v4_t1
 BV bnd x171_v4_t1
 BV bnd x172_v5_t1
 BV bnd x173_v5_t1
 BV bnd x174_v5_t1
 BV bnd x175_v5_t1
 BV bnd x176_v5_t1
 BV bnd x177_v0_t2
 BV bnd x178_v0_t2
 BV bnd x179_v0_t2
 BV bnd x180_v0_t2
 BV bnd x181_v0_t2
 BV bnd x182_v1_t2
 BV bnd x183_v1_t2
 BV bnd x184_v1_t2
 BV bnd x185_v1_t2
 BV bnd x186_v1_t2
 BV bnd x187_v2_t2
 BV bnd x188_v2_t2
 BV bnd x189_v2_t2
 BV bnd x190_v2_t2
 BV bnd x191_v2_t2
 BV bnd x192_v3_t2
 BV bnd x193_v3_t2
 BV bnd x194_v3_t2
 BV bnd x195_v3_t2
 BV bnd x196_v3_t2
 BV bnd x197_v4_t2
 BV bnd x198_v4_t2
 BV bnd x199_v4_t2
 BV bnd x200_v4_t2
 BV bnd x201_v4_t2
 BV bnd x202_v5_t2
 BV bnd x203_v5_t2
 BV bnd x204_v5_t2
 BV bnd x205_v5_t2
 BV bnd x206_v5_t2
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
