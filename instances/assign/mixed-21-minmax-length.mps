NAME mixed-21-minmax-length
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
 L window_x30
 L window_x31
 L window_x32
 L window_x33
 L window_x34
 L window_x35
 L window_x36
 L window_x37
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x75
 L window_x76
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.032078801859129924
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.3849061528852489
 x1_v0_t0 obj 0.0430195798228678
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.36250064282349287
 x2_v0_t0 obj 0.05102212399899465
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.3804062917703272
 x3_v0_t0 obj 0.03928481093490242
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.37749390270735267
 x4_v0_t0 obj 0.03131602110732959
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.39996746858143734
 x5_v0_t0 obj 0.03222828570497941
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.41427275381168815
 x6_v0_t0 obj 0.03514976802587218
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.4390973497632557
 x7_v0_t0 obj 0.10815411831788589
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.48747820277264303
 x8_v1_t0 obj 0.023821281632588634
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.4011896886494097
 x9_v1_t0 obj 0.030126789970338363
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.370551214174617
 x10_v1_t0 obj 0.024678437213786483
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.39362179371257405
 x11_v1_t0 obj 0.026051561802589274
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.3935187198653667
 x12_v1_t0 obj 0.02879063037897536
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.3977740982667747
 x13_v1_t0 obj 0.03448807204694868
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.4081616423207192
 x14_v1_t0 obj 0.10014828389767944
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.5489148412468533
 x15_v1_t0 obj 0.027533540791911396
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.49115935052263826
 x16_v1_t0 obj 0.024777618679038174
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.4397445930100822
 x17_v1_t0 obj 0.02400495431005468
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.4183646363752254
 x18_v2_t0 obj 0.025192852601515235
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.3633902783256705
 x19_v2_t0 obj 0.036498699782647206
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.3245681407998276
 x20_v2_t0 obj 0.22361043473853
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.522988953485159
 x21_v2_t0 obj 0.046890881971897655
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.41658183118918585
 x22_v2_t0 obj 0.0336852734888759
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.3762843927653923
 x23_v2_t0 obj 0.029390500570530585
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.36299476995310254
 x24_v2_t0 obj 0.026985927760992335
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.3589872320564355
 x25_v2_t0 obj 0.024651775941604184
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.38456071081484056
 x26_v2_t0 obj 0.025602352656706694
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x26_v2_t0 bottleneck_x26 0.4129320320221955
 x27_v2_t0 obj 0.028868146148695085
 x27_v2_t0 one_v2 1.0
 x27_v2_t0 teammax_t0 1.0
 x27_v2_t0 teammin_t0 -1.0
 x27_v2_t0 slots_t0 -1.0
 x27_v2_t0 window_x27 1.0
 x27_v2_t0 bottleneck_x27 0.46257546512777653
 x28_v3_t0 obj 0.019008738422605816
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.37021248116887057
 x29_v3_t0 obj 0.024895699391617683
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.3432651244479115
 x30_v3_t0 obj 0.021539828662862665
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.39588854849057953
 x31_v3_t0 obj 0.0199040819748502
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.3781044845486998
 x32_v3_t0 obj 0.018932994662446297
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.3727665108305303
 x33_v3_t0 obj 0.019316308022877447
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.3788713188334796
 x34_v3_t0 obj 0.020208740315006614
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.3890748439435956
 x35_v3_t0 obj 0.022248325668277894
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x35_v3_t0 bottleneck_x35 0.40633919144698327
 x36_v3_t0 obj 0.029705345500184922
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x36_v3_t0 bottleneck_x36 0.4388776592837087
 x37_v3_t0 obj 0.024897745053849667
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x37_v3_t0 bottleneck_x37 0.4341640560662698
 x38_v0_t1 obj 0.11891262952591243
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x38_v0_t1 bottleneck_x38 0.9234003391943908
 x39_v0_t1 obj 0.2118443211483979
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x39_v0_t1 bottleneck_x39 0.712372382091783
 x40_v0_t1 obj 0.14159000509208952
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.9079545931624389
 x41_v0_t1 obj 0.12698661971889286
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.9100413823318445
 x42_v0_t1 obj 0.11769369159754207
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.9459960860063946
 x43_v0_t1 obj 0.11865157307130754
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x43_v0_t1 bottleneck_x43 0.965332512111837
 x44_v0_t1 obj 0.12230739368090579
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x44_v0_t1 bottleneck_x44 1.0
 x45_v0_t1 obj 0.18022439776228696
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x45_v0_t1 bottleneck_x45 0.7594516457134842
 x46_v0_t1 obj 0.16854476836302199
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x46_v0_t1 bottleneck_x46 0.7494285665712613
 x47_v0_t1 obj 0.19068657685902532
 x47_v0_t1 one_v0 1.0
 x47_v0_t1 teammax_t1 1.0
 x47_v0_t1 teammin_t1 -1.0
 x47_v0_t1 slots_t1 -1.0
 x47_v0_t1 window_x47 1.0
 x47_v0_t1 bottleneck_x47 0.7518008355315663
 x48_v1_t1 obj 0.06528170333951831
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x48_v1_t1 bottleneck_x48 0.5824761378886087
 x49_v1_t1 obj 0.093068004227734
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x49_v1_t1 bottleneck_x49 0.5474866432174561
 x50_v1_t1 obj 0.06728470398635777
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x50_v1_t1 bottleneck_x50 0.6183101149981033
 x51_v1_t1 obj 0.07012637856483411
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x51_v1_t1 bottleneck_x51 0.6535565281191537
 x52_v1_t1 obj 0.07570670986094565
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x52_v1_t1 bottleneck_x52 0.7238912828499301
 x53_v1_t1 obj 0.07545278054739259
 x53_v1_t1 one_v1 1.0
 x53_v1_t1 teammax_t1 1.0
 x53_v1_t1 teammin_t1 -1.0
 x53_v1_t1 slots_t1 -1.0
 x53_v1_t1 window_x53 1.0
 x53_v1_t1 bottleneck_x53 0.5929882132412234
 x54_v1_t1 obj 0.06876349213628542
 x54_v1_t1 one_v1 1.0
 x54_v1_t1 teammax_t1 1.0
 x54_v1_t1 teammin_t1 -1.0
 x54_v1_t1 slots_t1 -1.0
 x54_v1_t1 window_x54 1.0
 x54_v1_t1 bottleneck_x54 0.580398819843318
 x55_v1_t1 obj 0.06586298517980844
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x55_v1_t1 bottleneck_x55 0.5789340208518772
 x56_v1_t1 obj 0.06593033369492615
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x56_v1_t1 bottleneck_x56 0.5997035348132268
 x57_v2_t1 obj 0.07699941944758651
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x57_v2_t1 bottleneck_x57 0.5648144688806134
 x58_v2_t1 obj 0.09615524505183186
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x58_v2_t1 bottleneck_x58 0.5438561708149835
 x59_v2_t1 obj 0.09937775717389477
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x59_v2_t1 bottleneck_x59 0.6988875001013708
 x60_v2_t1 obj 0.08617298514765892
 x60_v2_t1 one_v2 1.0
 x60_v2_t1 teammax_t1 1.0
 x60_v2_t1 teammin_t1 -1.0
 x60_v2_t1 slots_t1 -1.0
 x60_v2_t1 window_x60 1.0
 x60_v2_t1 bottleneck_x60 0.7604887491963406
 x61_v2_t1 obj 0.07473054466835659
 x61_v2_t1 one_v2 1.0
 x61_v2_t1 teammax_t1 1.0
 x61_v2_t1 teammin_t1 -1.0
 x61_v2_t1 slots_t1 -1.0
 x61_v2_t1 window_x61 1.0
 x61_v2_t1 bottleneck_x61 0.6404335527551364
 x62_v2_t1 obj 0.07331816992799627
 x62_v2_t1 one_v2 1.0
 x62_v2_t1 teammax_t1 1.0
 x62_v2_t1 teammin_t1 -1.0
 x62_v2_t1 slots_t1 -1.0
 x62_v2_t1 window_x62 1.0
 x62_v2_t1 bottleneck_x62 0.6002764604649771
 x63_v2_t1 obj 0.0740630048097361
 x63_v2_t1 one_v2 1.0
 x63_v2_t1 teammax_t1 1.0
 x63_v2_t1 teammin_t1 -1.0
 x63_v2_t1 slots_t1 -1.0
 x63_v2_t1 window_x63 1.0
 x63_v2_t1 bottleneck_x63 0.5781279251943036
 x64_v2_t1 obj 0.08430815361339258
 x64_v2_t1 one_v2 1.0
 x64_v2_t1 teammax_t1 1.0
 x64_v2_t1 teammin_t1 -1.0
 x64_v2_t1 slots_t1 -1.0
 x64_v2_t1 window_x64 1.0
 x64_v2_t1 bottleneck_x64 0.5587620865620366
 x65_v2_t1 obj 0.09613520813145456
 x65_v2_t1 one_v2 1.0
 x65_v2_t1 teammax_t1 1.0
 x65_v2_t1 teammin_t1 -1.0
 x65_v2_t1 slots_t1 -1.0
 x65_v2_t1 window_x65 1.0
 x65_v2_t1 bottleneck_x65 0.5596111025337117
 x66_v2_t1 obj 0.12940963820543733
 x66_v2_t1 one_v2 1.0
 x66_v2_t1 teammax_t1 1.0
 x66_v2_t1 teammin_t1 -1.0
 x66_v2_t1 slots_t1 -1.0
 x66_v2_t1 window_x66 1.0
 x66_v2_t1 bottleneck_x66 0.5685029786913925
 x67_v2_t1 obj 0.4742679329551235
 x67_v2_t1 one_v2 1.0
 x67_v2_t1 teammax_t1 1.0
 x67_v2_t1 teammin_t1 -1.0
 x67_v2_t1 slots_t1 -1.0
 x67_v2_t1 window_x67 1.0
 x67_v2_t1 bottleneck_x67 0.6141921774221505
 x68_v2_t1 obj 0.10870513940626404
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x68_v2_t1 bottleneck_x68 0.6388389146534337
 x69_v3_t1 obj 0.055974615410281155
 x69_v3_t1 one_v3 1.0
 x69_v3_t1 teammax_t1 1.0
 x69_v3_t1 teammin_t1 -1.0
 x69_v3_t1 slots_t1 -1.0
 x69_v3_t1 window_x69 1.0
 x69_v3_t1 bottleneck_x69 0.5415883076107899
 x70_v3_t1 obj 0.06742489647932629
 x70_v3_t1 one_v3 1.0
 x70_v3_t1 teammax_t1 1.0
 x70_v3_t1 teammin_t1 -1.0
 x70_v3_t1 slots_t1 -1.0
 x70_v3_t1 window_x70 1.0
 x70_v3_t1 bottleneck_x70 0.5252624347266682
 x71_v3_t1 obj 0.109689753924152
 x71_v3_t1 one_v3 1.0
 x71_v3_t1 teammax_t1 1.0
 x71_v3_t1 teammin_t1 -1.0
 x71_v3_t1 slots_t1 -1.0
 x71_v3_t1 window_x71 1.0
 x71_v3_t1 bottleneck_x71 0.6878437506809025
 x72_v3_t1 obj 0.07235284278328095
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x72_v3_t1 bottleneck_x72 0.6121607492438587
 x73_v3_t1 obj 0.06213572122385577
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x73_v3_t1 bottleneck_x73 0.5695402313009134
 x74_v3_t1 obj 0.058066857692831104
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x74_v3_t1 bottleneck_x74 0.5510478426232144
 x75_v3_t1 obj 0.06234909702692146
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x75_v3_t1 bottleneck_x75 0.5514757979399555
 x76_v3_t1 obj 0.08596234646406223
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x76_v3_t1 bottleneck_x76 0.5829587043405998
 x77_v0_t2 obj 0.06118954574169337
 x77_v0_t2 one_v0 1.0
 x77_v0_t2 teammax_t2 1.0
 x77_v0_t2 teammin_t2 -1.0
 x77_v0_t2 slots_t2 -1.0
 x77_v0_t2 window_x77 1.0
 x77_v0_t2 bottleneck_x77 0.651219647530071
 x78_v0_t2 obj 0.1394573896206807
 x78_v0_t2 one_v0 1.0
 x78_v0_t2 teammax_t2 1.0
 x78_v0_t2 teammin_t2 -1.0
 x78_v0_t2 slots_t2 -1.0
 x78_v0_t2 window_x78 1.0
 x78_v0_t2 bottleneck_x78 0.5386718128860849
 x79_v0_t2 obj 0.0812022151248724
 x79_v0_t2 one_v0 1.0
 x79_v0_t2 teammax_t2 1.0
 x79_v0_t2 teammin_t2 -1.0
 x79_v0_t2 slots_t2 -1.0
 x79_v0_t2 window_x79 1.0
 x79_v0_t2 bottleneck_x79 0.6389696668381857
 x80_v0_t2 obj 0.0688402496070025
 x80_v0_t2 one_v0 1.0
 x80_v0_t2 teammax_t2 1.0
 x80_v0_t2 teammin_t2 -1.0
 x80_v0_t2 slots_t2 -1.0
 x80_v0_t2 window_x80 1.0
 x80_v0_t2 bottleneck_x80 0.6386820448255396
 x81_v0_t2 obj 0.06003166645672161
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x81_v0_t2 bottleneck_x81 0.6723696091326627
 x82_v0_t2 obj 0.06092878016616519
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x82_v0_t2 bottleneck_x82 0.6904689233965201
 x83_v0_t2 obj 0.06419401597762954
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x83_v0_t2 bottleneck_x83 0.7218153459096726
 x84_v0_t2 obj 0.11877012023615334
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x84_v0_t2 bottleneck_x84 0.5495174123180472
 x85_v1_t2 obj 0.03286874009041815
 x85_v1_t2 one_v1 1.0
 x85_v1_t2 teammax_t2 1.0
 x85_v1_t2 teammin_t2 -1.0
 x85_v1_t2 slots_t2 -1.0
 x85_v1_t2 window_x85 1.0
 x85_v1_t2 bottleneck_x85 0.40634355472639255
 x86_v1_t2 obj 0.07442285712949404
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x86_v1_t2 bottleneck_x86 0.39428143086625744
 x87_v1_t2 obj 0.0308343658019274
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x87_v1_t2 bottleneck_x87 0.41241870844605405
 x88_v1_t2 obj 0.030060686308469413
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x88_v1_t2 bottleneck_x88 0.42458893762078415
 x89_v1_t2 obj 0.03028749360763129
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x89_v1_t2 bottleneck_x89 0.44358770085301524
 x90_v1_t2 obj 0.03249357025765147
 x90_v1_t2 one_v1 1.0
 x90_v1_t2 teammax_t2 1.0
 x90_v1_t2 teammin_t2 -1.0
 x90_v1_t2 slots_t2 -1.0
 x90_v1_t2 window_x90 1.0
 x90_v1_t2 bottleneck_x90 0.4758028457891738
 x91_v1_t2 obj 0.06347115451910992
 x91_v1_t2 one_v1 1.0
 x91_v1_t2 teammax_t2 1.0
 x91_v1_t2 teammin_t2 -1.0
 x91_v1_t2 slots_t2 -1.0
 x91_v1_t2 window_x91 1.0
 x91_v1_t2 bottleneck_x91 0.553024475259844
 x92_v1_t2 obj 0.06573879798341047
 x92_v1_t2 one_v1 1.0
 x92_v1_t2 teammax_t2 1.0
 x92_v1_t2 teammin_t2 -1.0
 x92_v1_t2 slots_t2 -1.0
 x92_v1_t2 window_x92 1.0
 x92_v1_t2 bottleneck_x92 0.43658286777939487
 x93_v1_t2 obj 0.05640383708697645
 x93_v1_t2 one_v1 1.0
 x93_v1_t2 teammax_t2 1.0
 x93_v1_t2 teammin_t2 -1.0
 x93_v1_t2 slots_t2 -1.0
 x93_v1_t2 window_x93 1.0
 x93_v1_t2 bottleneck_x93 0.41556189129463705
 x94_v1_t2 obj 0.04208299221013171
 x94_v1_t2 one_v1 1.0
 x94_v1_t2 teammax_t2 1.0
 x94_v1_t2 teammin_t2 -1.0
 x94_v1_t2 slots_t2 -1.0
 x94_v1_t2 window_x94 1.0
 x94_v1_t2 bottleneck_x94 0.4182861651215303
 x95_v1_t2 obj 0.035257283893377754
 x95_v1_t2 one_v1 1.0
 x95_v1_t2 teammax_t2 1.0
 x95_v1_t2 teammin_t2 -1.0
 x95_v1_t2 slots_t2 -1.0
 x95_v1_t2 window_x95 1.0
 x95_v1_t2 bottleneck_x95 0.4070886017673178
 x96_v2_t2 obj 0.0269700372376928
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x96_v2_t2 bottleneck_x96 0.2647804207631546
 x97_v2_t2 obj 0.024420732224027412
 x97_v2_t2 one_v2 1.0
 x97_v2_t2 teammax_t2 1.0
 x97_v2_t2 teammin_t2 -1.0
 x97_v2_t2 slots_t2 -1.0
 x97_v2_t2 window_x97 1.0
 x97_v2_t2 bottleneck_x97 0.27613476556154665
 x98_v2_t2 obj 0.025242680633406032
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x98_v2_t2 bottleneck_x98 0.289975440264608
 x99_v2_t2 obj 0.029418210353301243
 x99_v2_t2 one_v2 1.0
 x99_v2_t2 teammax_t2 1.0
 x99_v2_t2 teammin_t2 -1.0
 x99_v2_t2 slots_t2 -1.0
 x99_v2_t2 window_x99 1.0
 x99_v2_t2 bottleneck_x99 0.3149404446851583
 x100_v2_t2 obj 0.050224301598938904
 x100_v2_t2 one_v2 1.0
 x100_v2_t2 teammax_t2 1.0
 x100_v2_t2 teammin_t2 -1.0
 x100_v2_t2 slots_t2 -1.0
 x100_v2_t2 window_x100 1.0
 x100_v2_t2 bottleneck_x100 0.37518687036757986
 x101_v2_t2 obj 0.04710495097956605
 x101_v2_t2 one_v2 1.0
 x101_v2_t2 teammax_t2 1.0
 x101_v2_t2 teammin_t2 -1.0
 x101_v2_t2 slots_t2 -1.0
 x101_v2_t2 window_x101 1.0
 x101_v2_t2 bottleneck_x101 0.4159416819944271
 x102_v2_t2 obj 0.15777152791663973
 x102_v2_t2 one_v2 1.0
 x102_v2_t2 teammax_t2 1.0
 x102_v2_t2 teammin_t2 -1.0
 x102_v2_t2 slots_t2 -1.0
 x102_v2_t2 window_x102 1.0
 x102_v2_t2 bottleneck_x102 0.3439836262704483
 x103_v2_t2 obj 0.08699506166226639
 x103_v2_t2 one_v2 1.0
 x103_v2_t2 teammax_t2 1.0
 x103_v2_t2 teammin_t2 -1.0
 x103_v2_t2 slots_t2 -1.0
 x103_v2_t2 window_x103 1.0
 x103_v2_t2 bottleneck_x103 0.282618149276031
 x104_v2_t2 obj 0.051396440816219524
 x104_v2_t2 one_v2 1.0
 x104_v2_t2 teammax_t2 1.0
 x104_v2_t2 teammin_t2 -1.0
 x104_v2_t2 slots_t2 -1.0
 x104_v2_t2 window_x104 1.0
 x104_v2_t2 bottleneck_x104 0.26937962162723234
 x105_v2_t2 obj 0.0355949302138996
 x105_v2_t2 one_v2 1.0
 x105_v2_t2 teammax_t2 1.0
 x105_v2_t2 teammin_t2 -1.0
 x105_v2_t2 slots_t2 -1.0
 x105_v2_t2 window_x105 1.0
 x105_v2_t2 bottleneck_x105 0.2634284741297966
 x106_v3_t2 obj 0.025501730571605527
 x106_v3_t2 one_v3 1.0
 x106_v3_t2 teammax_t2 1.0
 x106_v3_t2 teammin_t2 -1.0
 x106_v3_t2 slots_t2 -1.0
 x106_v3_t2 window_x106 1.0
 x106_v3_t2 bottleneck_x106 0.32693409094685116
 x107_v3_t2 obj 0.0409980397140615
 x107_v3_t2 one_v3 1.0
 x107_v3_t2 teammax_t2 1.0
 x107_v3_t2 teammin_t2 -1.0
 x107_v3_t2 slots_t2 -1.0
 x107_v3_t2 window_x107 1.0
 x107_v3_t2 bottleneck_x107 0.3147706764527233
 x108_v3_t2 obj 0.022918262520238257
 x108_v3_t2 one_v3 1.0
 x108_v3_t2 teammax_t2 1.0
 x108_v3_t2 teammin_t2 -1.0
 x108_v3_t2 slots_t2 -1.0
 x108_v3_t2 window_x108 1.0
 x108_v3_t2 bottleneck_x108 0.33711921365420916
 x109_v3_t2 obj 0.021681694750971755
 x109_v3_t2 one_v3 1.0
 x109_v3_t2 teammax_t2 1.0
 x109_v3_t2 teammin_t2 -1.0
 x109_v3_t2 slots_t2 -1.0
 x109_v3_t2 window_x109 1.0
 x109_v3_t2 bottleneck_x109 0.35968386519599954
 x110_v3_t2 obj 0.022211293400704754
 x110_v3_t2 one_v3 1.0
 x110_v3_t2 teammax_t2 1.0
 x110_v3_t2 teammin_t2 -1.0
 x110_v3_t2 slots_t2 -1.0
 x110_v3_t2 window_x110 1.0
 x110_v3_t2 bottleneck_x110 0.3936175395350869
 x111_v3_t2 obj 0.026327959409492088
 x111_v3_t2 one_v3 1.0
 x111_v3_t2 teammax_t2 1.0
 x111_v3_t2 teammin_t2 -1.0
 x111_v3_t2 slots_t2 -1.0
 x111_v3_t2 window_x111 1.0
 x111_v3_t2 bottleneck_x111 0.4592063778208572
 x112_v3_t2 obj 0.04219239736595494
 x112_v3_t2 one_v3 1.0
 x112_v3_t2 teammax_t2 1.0
 x112_v3_t2 teammin_t2 -1.0
 x112_v3_t2 slots_t2 -1.0
 x112_v3_t2 window_x112 1.0
 x112_v3_t2 bottleneck_x112 0.4174724355059466
 x113_v3_t2 obj 0.03978416807300387
 x113_v3_t2 one_v3 1.0
 x113_v3_t2 teammax_t2 1.0
 x113_v3_t2 teammin_t2 -1.0
 x113_v3_t2 slots_t2 -1.0
 x113_v3_t2 window_x113 1.0
 x113_v3_t2 bottleneck_x113 0.36056583108216533
 x114_v3_t2 obj 0.07752446069432557
 x114_v3_t2 one_v3 1.0
 x114_v3_t2 teammax_t2 1.0
 x114_v3_t2 teammin_t2 -1.0
 x114_v3_t2 slots_t2 -1.0
 x114_v3_t2 window_x114 1.0
 x114_v3_t2 bottleneck_x114 0.3498265996020735
 x115_v0_t0 obj 0.15828621774234322
 x115_v0_t0 one_v0 1.0
 x115_v0_t0 teammax_t0 1.0
 x115_v0_t0 teammin_t0 -1.0
 x115_v0_t0 slots_t0 -1.0
 x115_v0_t0 window_x115 1.0
 x115_v0_t0 bottleneck_x115 0.3442169190464323
 x116_v0_t0 obj 0.07577433608109999
 x116_v0_t0 one_v0 1.0
 x116_v0_t0 teammax_t0 1.0
 x116_v0_t0 teammin_t0 -1.0
 x116_v0_t0 slots_t0 -1.0
 x116_v0_t0 window_x116 1.0
 x116_v0_t0 bottleneck_x116 0.46947688082262806
 x117_v0_t0 obj 0.07576594359926402
 x117_v0_t0 one_v0 1.0
 x117_v0_t0 teammax_t0 1.0
 x117_v0_t0 teammin_t0 -1.0
 x117_v0_t0 slots_t0 -1.0
 x117_v0_t0 window_x117 1.0
 x117_v0_t0 bottleneck_x117 0.46863363083170284
 x118_v0_t0 obj 0.17486453540269864
 x118_v0_t0 one_v0 1.0
 x118_v0_t0 teammax_t0 1.0
 x118_v0_t0 teammin_t0 -1.0
 x118_v0_t0 slots_t0 -1.0
 x118_v0_t0 window_x118 1.0
 x118_v0_t0 bottleneck_x118 0.5300437433899368
 x119_v0_t0 obj 0.1748561429208628
 x119_v0_t0 one_v0 1.0
 x119_v0_t0 teammax_t0 1.0
 x119_v0_t0 teammin_t0 -1.0
 x119_v0_t0 slots_t0 -1.0
 x119_v0_t0 window_x119 1.0
 x119_v0_t0 bottleneck_x119 0.5292004933990117
 x120_v1_t0 obj 0.13650793513082424
 x120_v1_t0 one_v1 1.0
 x120_v1_t0 teammax_t0 1.0
 x120_v1_t0 teammin_t0 -1.0
 x120_v1_t0 slots_t0 -1.0
 x120_v1_t0 window_x120 1.0
 x120_v1_t0 bottleneck_x120 0.4494373586180801
 x121_v1_t0 obj 0.13650793513082424
 x121_v1_t0 one_v1 1.0
 x121_v1_t0 teammax_t0 1.0
 x121_v1_t0 teammin_t0 -1.0
 x121_v1_t0 slots_t0 -1.0
 x121_v1_t0 window_x121 1.0
 x121_v1_t0 bottleneck_x121 0.4494373586180801
 x122_v1_t0 obj 0.13650793513082424
 x122_v1_t0 one_v1 1.0
 x122_v1_t0 teammax_t0 1.0
 x122_v1_t0 teammin_t0 -1.0
 x122_v1_t0 slots_t0 -1.0
 x122_v1_t0 window_x122 1.0
 x122_v1_t0 bottleneck_x122 0.4494373586180801
 x123_v1_t0 obj 0.13651936632916256
 x123_v1_t0 one_v1 1.0
 x123_v1_t0 teammax_t0 1.0
 x123_v1_t0 teammin_t0 -1.0
 x123_v1_t0 slots_t0 -1.0
 x123_v1_t0 window_x123 1.0
 x123_v1_t0 bottleneck_x123 0.449590661972411
 x124_v1_t0 obj 0.12370065739582813
 x124_v1_t0 one_v1 1.0
 x124_v1_t0 teammax_t0 1.0
 x124_v1_t0 teammin_t0 -1.0
 x124_v1_t0 slots_t0 -1.0
 x124_v1_t0 window_x124 1.0
 x124_v1_t0 bottleneck_x124 0.45722200838357413
 x125_v2_t0 obj 0.13446468611146786
 x125_v2_t0 one_v2 1.0
 x125_v2_t0 teammax_t0 1.0
 x125_v2_t0 teammin_t0 -1.0
 x125_v2_t0 slots_t0 -1.0
 x125_v2_t0 window_x125 1.0
 x125_v2_t0 bottleneck_x125 0.30019650112581403
 x126_v2_t0 obj 0.13446468611146778
 x126_v2_t0 one_v2 1.0
 x126_v2_t0 teammax_t0 1.0
 x126_v2_t0 teammin_t0 -1.0
 x126_v2_t0 slots_t0 -1.0
 x126_v2_t0 window_x126 1.0
 x126_v2_t0 bottleneck_x126 0.30019650112581403
 x127_v2_t0 obj 0.14274116403914608
 x127_v2_t0 one_v2 1.0
 x127_v2_t0 teammax_t0 1.0
 x127_v2_t0 teammin_t0 -1.0
 x127_v2_t0 slots_t0 -1.0
 x127_v2_t0 window_x127 1.0
 x127_v2_t0 bottleneck_x127 0.30815102662243127
 x128_v2_t0 obj 0.14283253268823856
 x128_v2_t0 one_v2 1.0
 x128_v2_t0 teammax_t0 1.0
 x128_v2_t0 teammin_t0 -1.0
 x128_v2_t0 slots_t0 -1.0
 x128_v2_t0 window_x128 1.0
 x128_v2_t0 bottleneck_x128 0.30817264958694873
 x129_v2_t0 obj 0.1411199742219864
 x129_v2_t0 one_v2 1.0
 x129_v2_t0 teammax_t0 1.0
 x129_v2_t0 teammin_t0 -1.0
 x129_v2_t0 slots_t0 -1.0
 x129_v2_t0 window_x129 1.0
 x129_v2_t0 bottleneck_x129 0.31397967461562915
 x130_v3_t0 obj 0.11825194634018543
 x130_v3_t0 one_v3 1.0
 x130_v3_t0 teammax_t0 1.0
 x130_v3_t0 teammin_t0 -1.0
 x130_v3_t0 slots_t0 -1.0
 x130_v3_t0 window_x130 1.0
 x130_v3_t0 bottleneck_x130 0.37447716303397033
 x131_v3_t0 obj 0.11825194634018539
 x131_v3_t0 one_v3 1.0
 x131_v3_t0 teammax_t0 1.0
 x131_v3_t0 teammin_t0 -1.0
 x131_v3_t0 slots_t0 -1.0
 x131_v3_t0 window_x131 1.0
 x131_v3_t0 bottleneck_x131 0.37447716303397033
 x132_v3_t0 obj 0.10688454006652025
 x132_v3_t0 one_v3 1.0
 x132_v3_t0 teammax_t0 1.0
 x132_v3_t0 teammin_t0 -1.0
 x132_v3_t0 slots_t0 -1.0
 x132_v3_t0 window_x132 1.0
 x132_v3_t0 bottleneck_x132 0.3822618127994645
 x133_v3_t0 obj 0.10688454006652019
 x133_v3_t0 one_v3 1.0
 x133_v3_t0 teammax_t0 1.0
 x133_v3_t0 teammin_t0 -1.0
 x133_v3_t0 slots_t0 -1.0
 x133_v3_t0 window_x133 1.0
 x133_v3_t0 bottleneck_x133 0.3822618127994645
 x134_v3_t0 obj 0.11342037289571398
 x134_v3_t0 one_v3 1.0
 x134_v3_t0 teammax_t0 1.0
 x134_v3_t0 teammin_t0 -1.0
 x134_v3_t0 slots_t0 -1.0
 x134_v3_t0 window_x134 1.0
 x134_v3_t0 bottleneck_x134 0.3902379612605991
 x135_v0_t1 obj 0.2104290895922608
 x135_v0_t1 one_v0 1.0
 x135_v0_t1 teammax_t1 1.0
 x135_v0_t1 teammin_t1 -1.0
 x135_v0_t1 slots_t1 -1.0
 x135_v0_t1 window_x135 1.0
 x135_v0_t1 bottleneck_x135 0.7024723867715602
 x136_v0_t1 obj 0.21061325310746304
 x136_v0_t1 one_v0 1.0
 x136_v0_t1 teammax_t1 1.0
 x136_v0_t1 teammin_t1 -1.0
 x136_v0_t1 slots_t1 -1.0
 x136_v0_t1 window_x136 1.0
 x136_v0_t1 bottleneck_x136 0.7024755774692242
 x137_v0_t1 obj 0.20936479028646818
 x137_v0_t1 one_v0 1.0
 x137_v0_t1 teammax_t1 1.0
 x137_v0_t1 teammin_t1 -1.0
 x137_v0_t1 slots_t1 -1.0
 x137_v0_t1 window_x137 1.0
 x137_v0_t1 bottleneck_x137 0.7033940042124512
 x138_v0_t1 obj 0.21062786038076176
 x138_v0_t1 one_v0 1.0
 x138_v0_t1 teammax_t1 1.0
 x138_v0_t1 teammin_t1 -1.0
 x138_v0_t1 slots_t1 -1.0
 x138_v0_t1 window_x138 1.0
 x138_v0_t1 bottleneck_x138 0.7036045264231563
 x139_v0_t1 obj 0.2104009941573935
 x139_v0_t1 one_v0 1.0
 x139_v0_t1 teammax_t1 1.0
 x139_v0_t1 teammin_t1 -1.0
 x139_v0_t1 slots_t1 -1.0
 x139_v0_t1 window_x139 1.0
 x139_v0_t1 bottleneck_x139 0.7518701013022767
 x140_v1_t1 obj 0.09417335341101817
 x140_v1_t1 one_v1 1.0
 x140_v1_t1 teammax_t1 1.0
 x140_v1_t1 teammin_t1 -1.0
 x140_v1_t1 slots_t1 -1.0
 x140_v1_t1 window_x140 1.0
 x140_v1_t1 bottleneck_x140 0.5486460751220505
 x141_v1_t1 obj 0.09430349562842778
 x141_v1_t1 one_v1 1.0
 x141_v1_t1 teammax_t1 1.0
 x141_v1_t1 teammin_t1 -1.0
 x141_v1_t1 slots_t1 -1.0
 x141_v1_t1 window_x141 1.0
 x141_v1_t1 bottleneck_x141 0.5486492658197146
 x142_v1_t1 obj 0.09418478460935654
 x142_v1_t1 one_v1 1.0
 x142_v1_t1 teammax_t1 1.0
 x142_v1_t1 teammin_t1 -1.0
 x142_v1_t1 slots_t1 -1.0
 x142_v1_t1 window_x142 1.0
 x142_v1_t1 bottleneck_x142 0.5487993784763816
 x143_v1_t1 obj 0.09431492682676612
 x143_v1_t1 one_v1 1.0
 x143_v1_t1 teammax_t1 1.0
 x143_v1_t1 teammin_t1 -1.0
 x143_v1_t1 slots_t1 -1.0
 x143_v1_t1 window_x143 1.0
 x143_v1_t1 bottleneck_x143 0.5488025691740457
 x144_v1_t1 obj 0.09342124856825806
 x144_v1_t1 one_v1 1.0
 x144_v1_t1 teammax_t1 1.0
 x144_v1_t1 teammin_t1 -1.0
 x144_v1_t1 slots_t1 -1.0
 x144_v1_t1 window_x144 1.0
 x144_v1_t1 bottleneck_x144 0.5495676925629415
 x145_v2_t1 obj 0.10661297625875088
 x145_v2_t1 one_v2 1.0
 x145_v2_t1 teammax_t1 1.0
 x145_v2_t1 teammin_t1 -1.0
 x145_v2_t1 slots_t1 -1.0
 x145_v2_t1 window_x145 1.0
 x145_v2_t1 bottleneck_x145 0.5648577647813483
 x146_v2_t1 obj 0.10676086514217087
 x146_v2_t1 one_v2 1.0
 x146_v2_t1 teammax_t1 1.0
 x146_v2_t1 teammin_t1 -1.0
 x146_v2_t1 slots_t1 -1.0
 x146_v2_t1 window_x146 1.0
 x146_v2_t1 bottleneck_x146 0.5648609554790124
 x147_v2_t1 obj 0.10575831166470531
 x147_v2_t1 one_v2 1.0
 x147_v2_t1 teammax_t1 1.0
 x147_v2_t1 teammin_t1 -1.0
 x147_v2_t1 slots_t1 -1.0
 x147_v2_t1 window_x147 1.0
 x147_v2_t1 bottleneck_x147 0.5657793822222393
 x148_v2_t1 obj 0.10677259522527438
 x148_v2_t1 one_v2 1.0
 x148_v2_t1 teammax_t1 1.0
 x148_v2_t1 teammin_t1 -1.0
 x148_v2_t1 slots_t1 -1.0
 x148_v2_t1 window_x148 1.0
 x148_v2_t1 bottleneck_x148 0.5659899044329444
 x149_v2_t1 obj 0.10711720238445721
 x149_v2_t1 one_v2 1.0
 x149_v2_t1 teammax_t1 1.0
 x149_v2_t1 teammin_t1 -1.0
 x149_v2_t1 slots_t1 -1.0
 x149_v2_t1 window_x149 1.0
 x149_v2_t1 bottleneck_x149 0.5914965192265357
 x150_v3_t1 obj 0.0830870416123978
 x150_v3_t1 one_v3 1.0
 x150_v3_t1 teammax_t1 1.0
 x150_v3_t1 teammin_t1 -1.0
 x150_v3_t1 slots_t1 -1.0
 x150_v3_t1 window_x150 1.0
 x150_v3_t1 bottleneck_x150 0.47489932597910167
 x151_v3_t1 obj 0.0830870416123978
 x151_v3_t1 one_v3 1.0
 x151_v3_t1 teammax_t1 1.0
 x151_v3_t1 teammin_t1 -1.0
 x151_v3_t1 slots_t1 -1.0
 x151_v3_t1 window_x151 1.0
 x151_v3_t1 bottleneck_x151 0.47489932597910167
 x152_v3_t1 obj 0.0830870416123978
 x152_v3_t1 one_v3 1.0
 x152_v3_t1 teammax_t1 1.0
 x152_v3_t1 teammin_t1 -1.0
 x152_v3_t1 slots_t1 -1.0
 x152_v3_t1 window_x152 1.0
 x152_v3_t1 bottleneck_x152 0.47489932597910167
 x153_v3_t1 obj 0.0830870416123978
 x153_v3_t1 one_v3 1.0
 x153_v3_t1 teammax_t1 1.0
 x153_v3_t1 teammin_t1 -1.0
 x153_v3_t1 slots_t1 -1.0
 x153_v3_t1 window_x153 1.0
 x153_v3_t1 bottleneck_x153 0.47489932597910167
 x154_v3_t1 obj 0.08424938407750136
 x154_v3_t1 one_v3 1.0
 x154_v3_t1 teammax_t1 1.0
 x154_v3_t1 teammin_t1 -1.0
 x154_v3_t1 slots_t1 -1.0
 x154_v3_t1 window_x154 1.0
 x154_v3_t1 bottleneck_x154 0.509210236199723
 x155_v0_t2 obj 0.11625867024161206
 x155_v0_t2 one_v0 1.0
 x155_v0_t2 teammax_t2 1.0
 x155_v0_t2 teammin_t2 -1.0
 x155_v0_t2 slots_t2 -1.0
 x155_v0_t2 window_x155 1.0
 x155_v0_t2 bottleneck_x155 0.6206878134708916
 x156_v0_t2 obj 0.11712782514887575
 x156_v0_t2 one_v0 1.0
 x156_v0_t2 teammax_t2 1.0
 x156_v0_t2 teammin_t2 -1.0
 x156_v0_t2 slots_t2 -1.0
 x156_v0_t2 window_x156 1.0
 x156_v0_t2 bottleneck_x156 0.6347627445050461
 x157_v0_t2 obj 0.13155397655259915
 x157_v0_t2 one_v0 1.0
 x157_v0_t2 teammax_t2 1.0
 x157_v0_t2 teammin_t2 -1.0
 x157_v0_t2 slots_t2 -1.0
 x157_v0_t2 window_x157 1.0
 x157_v0_t2 bottleneck_x157 0.6732832882365944
 x158_v0_t2 obj 1.0
 x158_v0_t2 one_v0 1.0
 x158_v0_t2 teammax_t2 1.0
 x158_v0_t2 teammin_t2 -1.0
 x158_v0_t2 slots_t2 -1.0
 x158_v0_t2 window_x158 1.0
 x158_v0_t2 bottleneck_x158 0.5255690893721751
 x159_v0_t2 obj 0.1301379053113646
 x159_v0_t2 one_v0 1.0
 x159_v0_t2 teammax_t2 1.0
 x159_v0_t2 teammin_t2 -1.0
 x159_v0_t2 slots_t2 -1.0
 x159_v0_t2 window_x159 1.0
 x159_v0_t2 bottleneck_x159 0.7212300153845886
 x160_v1_t2 obj 0.027626257069893086
 x160_v1_t2 one_v1 1.0
 x160_v1_t2 teammax_t2 1.0
 x160_v1_t2 teammin_t2 -1.0
 x160_v1_t2 slots_t2 -1.0
 x160_v1_t2 window_x160 1.0
 x160_v1_t2 bottleneck_x160 0.4668615018213821
 x161_v1_t2 obj 0.027637688268231445
 x161_v1_t2 one_v1 1.0
 x161_v1_t2 teammax_t2 1.0
 x161_v1_t2 teammin_t2 -1.0
 x161_v1_t2 slots_t2 -1.0
 x161_v1_t2 window_x161 1.0
 x161_v1_t2 bottleneck_x161 0.46701480517571303
 x162_v1_t2 obj 0.028240459871026084
 x162_v1_t2 one_v1 1.0
 x162_v1_t2 teammax_t2 1.0
 x162_v1_t2 teammin_t2 -1.0
 x162_v1_t2 slots_t2 -1.0
 x162_v1_t2 window_x162 1.0
 x162_v1_t2 bottleneck_x162 0.48093643285553656
 x163_v1_t2 obj 0.02825189106936445
 x163_v1_t2 one_v1 1.0
 x163_v1_t2 teammax_t2 1.0
 x163_v1_t2 teammin_t2 -1.0
 x163_v1_t2 slots_t2 -1.0
 x163_v1_t2 window_x163 1.0
 x163_v1_t2 bottleneck_x163 0.48108973620986756
 x164_v1_t2 obj 0.03127344246499218
 x164_v1_t2 one_v1 1.0
 x164_v1_t2 teammax_t2 1.0
 x164_v1_t2 teammin_t2 -1.0
 x164_v1_t2 slots_t2 -1.0
 x164_v1_t2 window_x164 1.0
 x164_v1_t2 bottleneck_x164 0.5140749611997489
 x165_v2_t2 obj 0.058464959294596615
 x165_v2_t2 one_v2 1.0
 x165_v2_t2 teammax_t2 1.0
 x165_v2_t2 teammin_t2 -1.0
 x165_v2_t2 slots_t2 -1.0
 x165_v2_t2 window_x165 1.0
 x165_v2_t2 bottleneck_x165 0.25838631633904774
 x166_v2_t2 obj 0.02528923119563258
 x166_v2_t2 one_v2 1.0
 x166_v2_t2 teammax_t2 1.0
 x166_v2_t2 teammin_t2 -1.0
 x166_v2_t2 slots_t2 -1.0
 x166_v2_t2 window_x166 1.0
 x166_v2_t2 bottleneck_x166 0.30983599456362193
 x167_v2_t2 obj 0.025987188924192803
 x167_v2_t2 one_v2 1.0
 x167_v2_t2 teammax_t2 1.0
 x167_v2_t2 teammin_t2 -1.0
 x167_v2_t2 slots_t2 -1.0
 x167_v2_t2 window_x167 1.0
 x167_v2_t2 bottleneck_x167 0.32391092559777646
 x168_v2_t2 obj 0.027563681749176363
 x168_v2_t2 one_v2 1.0
 x168_v2_t2 teammax_t2 1.0
 x168_v2_t2 teammin_t2 -1.0
 x168_v2_t2 slots_t2 -1.0
 x168_v2_t2 window_x168 1.0
 x168_v2_t2 bottleneck_x168 0.3831981735517971
 x169_v2_t2 obj 0.028261639477736588
 x169_v2_t2 one_v2 1.0
 x169_v2_t2 teammax_t2 1.0
 x169_v2_t2 teammin_t2 -1.0
 x169_v2_t2 slots_t2 -1.0
 x169_v2_t2 window_x169 1.0
 x169_v2_t2 bottleneck_x169 0.39727310458595166
 x170_v3_t2 obj 0.021611403682554216
 x170_v3_t2 one_v3 1.0
 x170_v3_t2 teammax_t2 1.0
 x170_v3_t2 teammin_t2 -1.0
 x170_v3_t2 slots_t2 -1.0
 x170_v3_t2 window_x170 1.0
 x170_v3_t2 bottleneck_x170 0.3919013062372723
 x171_v3_t2 obj 0.02215655409776102
 x171_v3_t2 one_v3 1.0
 x171_v3_t2 teammax_t2 1.0
 x171_v3_t2 teammin_t2 -1.0
 x171_v3_t2 slots_t2 -1.0
 x171_v3_t2 window_x171 1.0
 x171_v3_t2 bottleneck_x171 0.4059762372714269
 x172_v3_t2 obj 0.02161140368255422
 x172_v3_t2 one_v3 1.0
 x172_v3_t2 teammax_t2 1.0
 x172_v3_t2 teammin_t2 -1.0
 x172_v3_t2 slots_t2 -1.0
 x172_v3_t2 window_x172 1.0
 x172_v3_t2 bottleneck_x172 0.3919013062372723
 x173_v3_t2 obj 0.022156554097761016
 x173_v3_t2 one_v3 1.0
 x173_v3_t2 teammax_t2 1.0
 x173_v3_t2 teammin_t2 -1.0
 x173_v3_t2 slots_t2 -1.0
 x173_v3_t2 window_x173 1.0
 x173_v3_t2 bottleneck_x173 0.4059762372714269
 x174_v3_t2 obj 0.025222096812470875
 x174_v3_t2 one_v3 1.0
 x174_v3_t2 teammax_t2 1.0
 x174_v3_t2 teammin_t2 -1.0
 x174_v3_t2 slots_t2 -1.0
 x174_v3_t2 window_x174 1.0
 x174_v3_t2 bottleneck_x174 0.3708865109412842
 y0 obj -5.0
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
 tot_t0_0 window_x30 -1.0
 tot_t0_0 window_x31 -1.0
 tot_t0_0 window_x32 -1.0
 tot_t0_0 window_x33 -1.0
 tot_t0_0 window_x34 -1.0
 tot_t0_0 window_x35 -1.0
 tot_t0_0 window_x36 -1.0
 tot_t0_0 window_x37 -1.0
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
 tot_t1_0 window_x75 -1.0
 tot_t1_0 window_x76 -1.0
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
 tot_t1_0 window_x149 -1.0
 tot_t1_0 window_x150 -1.0
 tot_t1_0 window_x151 -1.0
 tot_t1_0 window_x152 -1.0
 tot_t1_0 window_x153 -1.0
 tot_t1_0 window_x154 -1.0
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
 tot_t2_0 window_x113 -1.0
 tot_t2_0 window_x114 -1.0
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
 tot_t2_0 window_x169 -1.0
 tot_t2_0 window_x170 -1.0
 tot_t2_0 window_x171 -1.0
 tot_t2_0 window_x172 -1.0
 tot_t2_0 window_x173 -1.0
 tot_t2_0 window_x174 -1.0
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
 BV bnd x8_v1_t0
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
 BV bnd x26_v2_t0
 BV bnd x27_v2_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 BV bnd x38_v0_t1
 BV bnd x39_v0_t1
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v0_t1
 BV bnd x45_v0_t1
 BV bnd x46_v0_t1
 BV bnd x47_v0_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v1_t1
 BV bnd x53_v1_t1
 BV bnd x54_v1_t1
 BV bnd x55_v1_t1
 BV bnd x56_v1_t1
 BV bnd x57_v2_t1
 BV bnd x58_v2_t1
 BV bnd x59_v2_t1
 BV bnd x60_v2_t1
 BV bnd x61_v2_t1
 BV bnd x62_v2_t1
 BV bnd x63_v2_t1
 BV bnd x64_v2_t1
 BV bnd x65_v2_t1
 BV bnd x66_v2_t1
 BV bnd x67_v2_t1
 BV bnd x68_v2_t1
 BV bnd x69_v3_t1
 BV bnd x70_v3_t1
 BV bnd x71_v3_t1
 BV bnd x72_v3_t1
 BV bnd x73_v3_t1
 BV bnd x74_v3_t1
 BV bnd x75_v3_t1
 BV bnd x76_v3_t1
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
 BV bnd x90_v1_t2
 BV bnd x91_v1_t2
 BV bnd x92_v1_t2
 BV bnd x93_v1_t2
 BV bnd x94_v1_t2
 BV bnd x95_v1_t2
 BV bnd x96_v2_t2
 BV bnd x97_v2_t2
 BV bnd x98_v2_t2
 BV bnd x99_v2_t2
 BV bnd x100_v2_t2
 BV bnd x101_v2_t2
 BV bnd x102_v2_t2
 BV bnd x103_v2_t2
 BV bnd x104_v2_t2
 BV bnd x105_v2_t2
 BV bnd x106_v3_t2
 BV bnd x107_v3_t2
 BV bnd x108_v3_t2
 BV bnd x109_v3_t2
 BV bnd x110_v3_t2
 BV bnd x111_v3_t2
 BV bnd x112_v3_t2
 BV bnd x113_v3_t2
 BV bnd x114_v3_t2
 BV bnd x115_v0_t0
 BV bnd x116_v0_t0
 BV bnd x117_v0_t0
 BV bnd x118_v0_t0
 BV bnd x119_v0_t0
 BV bnd x120_v1_t0
 BV bnd x121_v1_t0
 BV bnd x122_v1_t0
 BV bnd x123_v1_t0
 BV bnd x124_v1_t0
 BV bnd x125_v2_t0
 BV bnd x126_v2_t0
 BV bnd x127_v2_t0
 BV bnd x128_v2_t0
 BV bnd x129_v2_t0
 BV bnd x130_v3_t0
 BV bnd x131_v3_t0
 BV bnd x132_v3_t0
 BV bnd x133_v3_t0
 BV bnd x134_v3_t0
 BV bnd x135_v0_t1
 BV bnd x136_v0_t1
 BV bnd x137_v0_t1
 BV bnd x138_v0_t1
 BV bnd x139_v0_t1
 BV bnd x140_v1_t1
 BV bnd x141_v1_t1
 BV bnd x142_v1_t1
 BV bnd x143_v1_t1
 BV bnd x144_v1_t1
 BV bnd x145_v2_t1
 BV bnd x146_v2_t1
 BV bnd x147_v2_t1
 BV bnd x148_v2_t1
 BV bnd x149_v2_t1
 BV bnd x150_v3_t1
 BV bnd x151_v3_t1
 BV bnd x152_v3_t1
 BV bnd x153_v3_t1
 BV bnd x154_v3_t1
 BV bnd x155_v0_t2
 BV bnd x156_v0_t2
 BV bnd x157_v0_t2
 BV bnd x158_v0_t2
 BV bnd x159_v0_t2
 BV bnd x160_v1_t2
 BV bnd x161_v1_t2
 BV bnd x162_v1_t2
 BV bnd x163_v1_t2
 BV bnd x164_v1_t2
 BV bnd x165_v2_t2
 BV bnd x166_v2_t2
 BV bnd x167_v2_t2
 BV bnd x168_v2_t2
 BV bnd x169_v2_t2
 BV bnd x170_v3_t2
 BV bnd x171_v3_t2
 BV bnd x172_v3_t2
 BV bnd x173_v3_t2
 BV bnd x174_v3_t2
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
ENDATA
