NAME cluttered-2-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.1314269808610062
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.1130631190775375
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.2239765691532618
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.210438868101448
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.120201499016162
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 1.1276626080422982
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 1.1592638000650353
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v1_t0 obj 0.9381466585713238
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.9517634762122149
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 1.4656646772061546
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 1.4773982161975614
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 1.3570246507543744
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 1.0641528517562726
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.9867138779919132
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.9572593769863875
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v2_t0 obj 0.8978677185701504
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.9532964559786878
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.9230245301506741
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.9055272605310591
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.9109224916355828
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.9496013418441737
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v3_t0 obj 0.9993750509146424
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x22_v3_t0 obj 1.0347462522525894
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x23_v3_t0 obj 1.1350831593571722
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x24_v3_t0 obj 1.1715508226608091
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 1.1408324009570368
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 1.0446344413430428
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v4_t0 obj 1.3645622875409993
 x27_v4_t0 one_v4 1.0
 x27_v4_t0 teammax_t0 1.0
 x27_v4_t0 teammin_t0 -1.0
 x27_v4_t0 slots_t0 -1.0
 x27_v4_t0 window_x27 1.0
 x28_v4_t0 obj 1.3635475497115386
 x28_v4_t0 one_v4 1.0
 x28_v4_t0 teammax_t0 1.0
 x28_v4_t0 teammin_t0 -1.0
 x28_v4_t0 slots_t0 -1.0
 x28_v4_t0 window_x28 1.0
 x29_v4_t0 obj 1.3674668595898325
 x29_v4_t0 one_v4 1.0
 x29_v4_t0 teammax_t0 1.0
 x29_v4_t0 teammin_t0 -1.0
 x29_v4_t0 slots_t0 -1.0
 x29_v4_t0 window_x29 1.0
 x30_v4_t0 obj 1.3607093293710313
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x31_v4_t0 obj 1.3917319909690609
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x32_v4_t0 obj 1.4043333140717786
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x33_v4_t0 obj 1.369374177900598
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x34_v5_t0 obj 1.0518407548930908
 x34_v5_t0 one_v5 1.0
 x34_v5_t0 teammax_t0 1.0
 x34_v5_t0 teammin_t0 -1.0
 x34_v5_t0 slots_t0 -1.0
 x34_v5_t0 window_x34 1.0
 x35_v5_t0 obj 1.057960485658915
 x35_v5_t0 one_v5 1.0
 x35_v5_t0 teammax_t0 1.0
 x35_v5_t0 teammin_t0 -1.0
 x35_v5_t0 slots_t0 -1.0
 x35_v5_t0 window_x35 1.0
 x36_v5_t0 obj 1.1006878655851908
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x37_v5_t0 obj 1.3062224277537569
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x38_v5_t0 obj 1.277678070573026
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x39_v5_t0 obj 1.3731223983667793
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x40_v0_t1 obj 1.0476549654368605
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x41_v0_t1 obj 1.0290125036917581
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x42_v0_t1 obj 1.1405435044195427
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x43_v0_t1 obj 1.2531920969564758
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x44_v0_t1 obj 1.037120620010067
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x45_v0_t1 obj 1.0447224089619869
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x46_v0_t1 obj 1.0762051877366028
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x47_v1_t1 obj 0.854857008509075
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x48_v1_t1 obj 0.9697687105228868
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x49_v1_t1 obj 1.3735075339901222
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x50_v1_t1 obj 1.2731765118138907
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x51_v1_t1 obj 0.975022024488305
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x52_v1_t1 obj 0.8985851333527601
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x53_v1_t1 obj 0.8739220533375354
 x53_v1_t1 one_v1 1.0
 x53_v1_t1 teammax_t1 1.0
 x53_v1_t1 teammin_t1 -1.0
 x53_v1_t1 slots_t1 -1.0
 x53_v1_t1 window_x53 1.0
 x54_v2_t1 obj 0.8178390856447314
 x54_v2_t1 one_v2 1.0
 x54_v2_t1 teammax_t1 1.0
 x54_v2_t1 teammin_t1 -1.0
 x54_v2_t1 slots_t1 -1.0
 x54_v2_t1 window_x54 1.0
 x55_v2_t1 obj 0.8732461326813844
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x56_v2_t1 obj 0.838753712855927
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x57_v2_t1 obj 0.8306143791937687
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x58_v2_t1 obj 0.8700745775594665
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x59_v3_t1 obj 0.9198285299464075
 x59_v3_t1 one_v3 1.0
 x59_v3_t1 teammax_t1 1.0
 x59_v3_t1 teammin_t1 -1.0
 x59_v3_t1 slots_t1 -1.0
 x59_v3_t1 window_x59 1.0
 x60_v3_t1 obj 0.9549975729154068
 x60_v3_t1 one_v3 1.0
 x60_v3_t1 teammax_t1 1.0
 x60_v3_t1 teammin_t1 -1.0
 x60_v3_t1 slots_t1 -1.0
 x60_v3_t1 window_x60 1.0
 x61_v3_t1 obj 1.054770016261247
 x61_v3_t1 one_v3 1.0
 x61_v3_t1 teammax_t1 1.0
 x61_v3_t1 teammin_t1 -1.0
 x61_v3_t1 slots_t1 -1.0
 x61_v3_t1 window_x61 1.0
 x62_v3_t1 obj 1.0909148542843154
 x62_v3_t1 one_v3 1.0
 x62_v3_t1 teammax_t1 1.0
 x62_v3_t1 teammin_t1 -1.0
 x62_v3_t1 slots_t1 -1.0
 x62_v3_t1 window_x62 1.0
 x63_v3_t1 obj 1.075920692357848
 x63_v3_t1 one_v3 1.0
 x63_v3_t1 teammax_t1 1.0
 x63_v3_t1 teammin_t1 -1.0
 x63_v3_t1 slots_t1 -1.0
 x63_v3_t1 window_x63 1.0
 x64_v3_t1 obj 0.9648207886168969
 x64_v3_t1 one_v3 1.0
 x64_v3_t1 teammax_t1 1.0
 x64_v3_t1 teammin_t1 -1.0
 x64_v3_t1 slots_t1 -1.0
 x64_v3_t1 window_x64 1.0
 x65_v4_t1 obj 1.3098685057331436
 x65_v4_t1 one_v4 1.0
 x65_v4_t1 teammax_t1 1.0
 x65_v4_t1 teammin_t1 -1.0
 x65_v4_t1 slots_t1 -1.0
 x65_v4_t1 window_x65 1.0
 x66_v4_t1 obj 1.2710713904662034
 x66_v4_t1 one_v4 1.0
 x66_v4_t1 teammax_t1 1.0
 x66_v4_t1 teammin_t1 -1.0
 x66_v4_t1 slots_t1 -1.0
 x66_v4_t1 window_x66 1.0
 x67_v4_t1 obj 1.2795534760455807
 x67_v4_t1 one_v4 1.0
 x67_v4_t1 teammax_t1 1.0
 x67_v4_t1 teammin_t1 -1.0
 x67_v4_t1 slots_t1 -1.0
 x67_v4_t1 window_x67 1.0
 x68_v4_t1 obj 1.2803004528228719
 x68_v4_t1 one_v4 1.0
 x68_v4_t1 teammax_t1 1.0
 x68_v4_t1 teammin_t1 -1.0
 x68_v4_t1 slots_t1 -1.0
 x68_v4_t1 window_x68 1.0
 x69_v4_t1 obj 1.305040753902643
 x69_v4_t1 one_v4 1.0
 x69_v4_t1 teammax_t1 1.0
 x69_v4_t1 teammin_t1 -1.0
 x69_v4_t1 slots_t1 -1.0
 x69_v4_t1 window_x69 1.0
 x70_v4_t1 obj 1.296121229108517
 x70_v4_t1 one_v4 1.0
 x70_v4_t1 teammax_t1 1.0
 x70_v4_t1 teammin_t1 -1.0
 x70_v4_t1 slots_t1 -1.0
 x70_v4_t1 window_x70 1.0
 x71_v4_t1 obj 1.279267503628813
 x71_v4_t1 one_v4 1.0
 x71_v4_t1 teammax_t1 1.0
 x71_v4_t1 teammin_t1 -1.0
 x71_v4_t1 slots_t1 -1.0
 x71_v4_t1 window_x71 1.0
 x72_v5_t1 obj 0.9673842825628293
 x72_v5_t1 one_v5 1.0
 x72_v5_t1 teammax_t1 1.0
 x72_v5_t1 teammin_t1 -1.0
 x72_v5_t1 slots_t1 -1.0
 x72_v5_t1 window_x72 1.0
 x73_v5_t1 obj 0.9670149006144187
 x73_v5_t1 one_v5 1.0
 x73_v5_t1 teammax_t1 1.0
 x73_v5_t1 teammin_t1 -1.0
 x73_v5_t1 slots_t1 -1.0
 x73_v5_t1 window_x73 1.0
 x74_v5_t1 obj 1.1377984595757404
 x74_v5_t1 one_v5 1.0
 x74_v5_t1 teammax_t1 1.0
 x74_v5_t1 teammin_t1 -1.0
 x74_v5_t1 slots_t1 -1.0
 x74_v5_t1 window_x74 1.0
 x75_v5_t1 obj 1.230276930393451
 x75_v5_t1 one_v5 1.0
 x75_v5_t1 teammax_t1 1.0
 x75_v5_t1 teammin_t1 -1.0
 x75_v5_t1 slots_t1 -1.0
 x75_v5_t1 window_x75 1.0
 x76_v5_t1 obj 1.1953625131398151
 x76_v5_t1 one_v5 1.0
 x76_v5_t1 teammax_t1 1.0
 x76_v5_t1 teammin_t1 -1.0
 x76_v5_t1 slots_t1 -1.0
 x76_v5_t1 window_x76 1.0
 x77_v5_t1 obj 1.2954704213889414
 x77_v5_t1 one_v5 1.0
 x77_v5_t1 teammax_t1 1.0
 x77_v5_t1 teammin_t1 -1.0
 x77_v5_t1 slots_t1 -1.0
 x77_v5_t1 window_x77 1.0
 x78_v0_t2 obj 1.1286857167136353
 x78_v0_t2 one_v0 1.0
 x78_v0_t2 teammax_t2 1.0
 x78_v0_t2 teammin_t2 -1.0
 x78_v0_t2 slots_t2 -1.0
 x78_v0_t2 window_x78 1.0
 x79_v0_t2 obj 1.1115597765300478
 x79_v0_t2 one_v0 1.0
 x79_v0_t2 teammax_t2 1.0
 x79_v0_t2 teammin_t2 -1.0
 x79_v0_t2 slots_t2 -1.0
 x79_v0_t2 window_x79 1.0
 x80_v0_t2 obj 1.2227304910740493
 x80_v0_t2 one_v0 1.0
 x80_v0_t2 teammax_t2 1.0
 x80_v0_t2 teammin_t2 -1.0
 x80_v0_t2 slots_t2 -1.0
 x80_v0_t2 window_x80 1.0
 x81_v0_t2 obj 1.207087794988131
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x82_v0_t2 obj 1.117760307136687
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x83_v0_t2 obj 1.1252977454023525
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x84_v0_t2 obj 1.1567732171655052
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x85_v1_t2 obj 0.9354785136372545
 x85_v1_t2 one_v1 1.0
 x85_v1_t2 teammax_t2 1.0
 x85_v1_t2 teammin_t2 -1.0
 x85_v1_t2 slots_t2 -1.0
 x85_v1_t2 window_x85 1.0
 x86_v1_t2 obj 0.9523912392333995
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x87_v1_t2 obj 1.456893103540114
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x88_v1_t2 obj 1.4541697929027353
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x89_v1_t2 obj 1.354058909149534
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x90_v1_t2 obj 1.0591365065150717
 x90_v1_t2 one_v1 1.0
 x90_v1_t2 teammax_t2 1.0
 x90_v1_t2 teammin_t2 -1.0
 x90_v1_t2 slots_t2 -1.0
 x90_v1_t2 window_x90 1.0
 x91_v1_t2 obj 0.9843066841680671
 x91_v1_t2 one_v1 1.0
 x91_v1_t2 teammax_t2 1.0
 x91_v1_t2 teammin_t2 -1.0
 x91_v1_t2 slots_t2 -1.0
 x91_v1_t2 window_x91 1.0
 x92_v1_t2 obj 0.9546679088350053
 x92_v1_t2 one_v1 1.0
 x92_v1_t2 teammax_t2 1.0
 x92_v1_t2 teammin_t2 -1.0
 x92_v1_t2 slots_t2 -1.0
 x92_v1_t2 window_x92 1.0
 x93_v2_t2 obj 0.8977431355513932
 x93_v2_t2 one_v2 1.0
 x93_v2_t2 teammax_t2 1.0
 x93_v2_t2 teammin_t2 -1.0
 x93_v2_t2 slots_t2 -1.0
 x93_v2_t2 window_x93 1.0
 x94_v2_t2 obj 0.9531415085712084
 x94_v2_t2 one_v2 1.0
 x94_v2_t2 teammax_t2 1.0
 x94_v2_t2 teammin_t2 -1.0
 x94_v2_t2 slots_t2 -1.0
 x94_v2_t2 window_x94 1.0
 x95_v2_t2 obj 0.922688057778007
 x95_v2_t2 one_v2 1.0
 x95_v2_t2 teammax_t2 1.0
 x95_v2_t2 teammin_t2 -1.0
 x95_v2_t2 slots_t2 -1.0
 x95_v2_t2 window_x95 1.0
 x96_v2_t2 obj 0.9053804366567546
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x97_v2_t2 obj 0.9106677557559476
 x97_v2_t2 one_v2 1.0
 x97_v2_t2 teammax_t2 1.0
 x97_v2_t2 teammin_t2 -1.0
 x97_v2_t2 slots_t2 -1.0
 x97_v2_t2 window_x97 1.0
 x98_v2_t2 obj 0.9463301327087934
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x99_v3_t2 obj 0.9991198029274239
 x99_v3_t2 one_v3 1.0
 x99_v3_t2 teammax_t2 1.0
 x99_v3_t2 teammin_t2 -1.0
 x99_v3_t2 slots_t2 -1.0
 x99_v3_t2 window_x99 1.0
 x100_v3_t2 obj 1.0342977608119013
 x100_v3_t2 one_v3 1.0
 x100_v3_t2 teammax_t2 1.0
 x100_v3_t2 teammin_t2 -1.0
 x100_v3_t2 slots_t2 -1.0
 x100_v3_t2 window_x100 1.0
 x101_v3_t2 obj 1.1346391581774296
 x101_v3_t2 one_v3 1.0
 x101_v3_t2 teammax_t2 1.0
 x101_v3_t2 teammin_t2 -1.0
 x101_v3_t2 slots_t2 -1.0
 x101_v3_t2 window_x101 1.0
 x102_v3_t2 obj 1.1709627510523137
 x102_v3_t2 one_v3 1.0
 x102_v3_t2 teammax_t2 1.0
 x102_v3_t2 teammin_t2 -1.0
 x102_v3_t2 slots_t2 -1.0
 x102_v3_t2 window_x102 1.0
 x103_v3_t2 obj 1.1400950481357748
 x103_v3_t2 one_v3 1.0
 x103_v3_t2 teammax_t2 1.0
 x103_v3_t2 teammin_t2 -1.0
 x103_v3_t2 slots_t2 -1.0
 x103_v3_t2 window_x103 1.0
 x104_v3_t2 obj 1.0439551222955483
 x104_v3_t2 one_v3 1.0
 x104_v3_t2 teammax_t2 1.0
 x104_v3_t2 teammin_t2 -1.0
 x104_v3_t2 slots_t2 -1.0
 x104_v3_t2 window_x104 1.0
 x105_v4_t2 obj 1.438701280118601
 x105_v4_t2 one_v4 1.0
 x105_v4_t2 teammax_t2 1.0
 x105_v4_t2 teammin_t2 -1.0
 x105_v4_t2 slots_t2 -1.0
 x105_v4_t2 window_x105 1.0
 x106_v4_t2 obj 1.3721658769151972
 x106_v4_t2 one_v4 1.0
 x106_v4_t2 teammax_t2 1.0
 x106_v4_t2 teammin_t2 -1.0
 x106_v4_t2 slots_t2 -1.0
 x106_v4_t2 window_x106 1.0
 x107_v4_t2 obj 1.364070434921473
 x107_v4_t2 one_v4 1.0
 x107_v4_t2 teammax_t2 1.0
 x107_v4_t2 teammin_t2 -1.0
 x107_v4_t2 slots_t2 -1.0
 x107_v4_t2 window_x107 1.0
 x108_v4_t2 obj 1.4348480338664056
 x108_v4_t2 one_v4 1.0
 x108_v4_t2 teammax_t2 1.0
 x108_v4_t2 teammin_t2 -1.0
 x108_v4_t2 slots_t2 -1.0
 x108_v4_t2 window_x108 1.0
 x109_v4_t2 obj 1.358606915494585
 x109_v4_t2 one_v4 1.0
 x109_v4_t2 teammax_t2 1.0
 x109_v4_t2 teammin_t2 -1.0
 x109_v4_t2 slots_t2 -1.0
 x109_v4_t2 window_x109 1.0
 x110_v4_t2 obj 1.3642135925418502
 x110_v4_t2 one_v4 1.0
 x110_v4_t2 teammax_t2 1.0
 x110_v4_t2 teammin_t2 -1.0
 x110_v4_t2 slots_t2 -1.0
 x110_v4_t2 window_x110 1.0
 x111_v4_t2 obj 1.3658290405408802
 x111_v4_t2 one_v4 1.0
 x111_v4_t2 teammax_t2 1.0
 x111_v4_t2 teammin_t2 -1.0
 x111_v4_t2 slots_t2 -1.0
 x111_v4_t2 window_x111 1.0
 x112_v5_t2 obj 1.2708294996548215
 x112_v5_t2 one_v5 1.0
 x112_v5_t2 teammax_t2 1.0
 x112_v5_t2 teammin_t2 -1.0
 x112_v5_t2 slots_t2 -1.0
 x112_v5_t2 window_x112 1.0
 x113_v5_t2 obj 1.3496838366479542
 x113_v5_t2 one_v5 1.0
 x113_v5_t2 teammax_t2 1.0
 x113_v5_t2 teammin_t2 -1.0
 x113_v5_t2 slots_t2 -1.0
 x113_v5_t2 window_x113 1.0
 x114_v5_t2 obj 1.2659326981560353
 x114_v5_t2 one_v5 1.0
 x114_v5_t2 teammax_t2 1.0
 x114_v5_t2 teammin_t2 -1.0
 x114_v5_t2 slots_t2 -1.0
 x114_v5_t2 window_x114 1.0
 x115_v5_t2 obj 1.3771285420212487
 x115_v5_t2 one_v5 1.0
 x115_v5_t2 teammax_t2 1.0
 x115_v5_t2 teammin_t2 -1.0
 x115_v5_t2 slots_t2 -1.0
 x115_v5_t2 window_x115 1.0
 x116_v5_t2 obj 1.4287023920479343
 x116_v5_t2 one_v5 1.0
 x116_v5_t2 teammax_t2 1.0
 x116_v5_t2 teammin_t2 -1.0
 x116_v5_t2 slots_t2 -1.0
 x116_v5_t2 window_x116 1.0
 x117_v0_t0 obj 1.3273784887480389
 x117_v0_t0 one_v0 1.0
 x117_v0_t0 teammax_t0 1.0
 x117_v0_t0 teammin_t0 -1.0
 x117_v0_t0 slots_t0 -1.0
 x117_v0_t0 window_x117 1.0
 x118_v0_t0 obj 1.3372213829653155
 x118_v0_t0 one_v0 1.0
 x118_v0_t0 teammax_t0 1.0
 x118_v0_t0 teammin_t0 -1.0
 x118_v0_t0 slots_t0 -1.0
 x118_v0_t0 window_x118 1.0
 x119_v0_t0 obj 1.3198695011709782
 x119_v0_t0 one_v0 1.0
 x119_v0_t0 teammax_t0 1.0
 x119_v0_t0 teammin_t0 -1.0
 x119_v0_t0 slots_t0 -1.0
 x119_v0_t0 window_x119 1.0
 x120_v0_t0 obj 1.3545173953613125
 x120_v0_t0 one_v0 1.0
 x120_v0_t0 teammax_t0 1.0
 x120_v0_t0 teammin_t0 -1.0
 x120_v0_t0 slots_t0 -1.0
 x120_v0_t0 window_x120 1.0
 x121_v0_t0 obj 1.3297123953882548
 x121_v0_t0 one_v0 1.0
 x121_v0_t0 teammax_t0 1.0
 x121_v0_t0 teammin_t0 -1.0
 x121_v0_t0 slots_t0 -1.0
 x121_v0_t0 window_x121 1.0
 x122_v1_t0 obj 1.1122843839358403
 x122_v1_t0 one_v1 1.0
 x122_v1_t0 teammax_t0 1.0
 x122_v1_t0 teammin_t0 -1.0
 x122_v1_t0 slots_t0 -1.0
 x122_v1_t0 window_x122 1.0
 x123_v1_t0 obj 1.1417422591220396
 x123_v1_t0 one_v1 1.0
 x123_v1_t0 teammax_t0 1.0
 x123_v1_t0 teammin_t0 -1.0
 x123_v1_t0 slots_t0 -1.0
 x123_v1_t0 window_x123 1.0
 x124_v1_t0 obj 1.0904414136137588
 x124_v1_t0 one_v1 1.0
 x124_v1_t0 teammax_t0 1.0
 x124_v1_t0 teammin_t0 -1.0
 x124_v1_t0 slots_t0 -1.0
 x124_v1_t0 window_x124 1.0
 x125_v1_t0 obj 1.151543508501481
 x125_v1_t0 one_v1 1.0
 x125_v1_t0 teammax_t0 1.0
 x125_v1_t0 teammin_t0 -1.0
 x125_v1_t0 slots_t0 -1.0
 x125_v1_t0 window_x125 1.0
 x126_v1_t0 obj 1.1077752444706754
 x126_v1_t0 one_v1 1.0
 x126_v1_t0 teammax_t0 1.0
 x126_v1_t0 teammin_t0 -1.0
 x126_v1_t0 slots_t0 -1.0
 x126_v1_t0 window_x126 1.0
 x127_v2_t0 obj 1.0256970398480634
 x127_v2_t0 one_v2 1.0
 x127_v2_t0 teammax_t0 1.0
 x127_v2_t0 teammin_t0 -1.0
 x127_v2_t0 slots_t0 -1.0
 x127_v2_t0 window_x127 1.0
 x128_v2_t0 obj 1.0085692885831765
 x128_v2_t0 one_v2 1.0
 x128_v2_t0 teammax_t0 1.0
 x128_v2_t0 teammin_t0 -1.0
 x128_v2_t0 slots_t0 -1.0
 x128_v2_t0 window_x128 1.0
 x129_v2_t0 obj 1.0255174815575785
 x129_v2_t0 one_v2 1.0
 x129_v2_t0 teammax_t0 1.0
 x129_v2_t0 teammin_t0 -1.0
 x129_v2_t0 slots_t0 -1.0
 x129_v2_t0 window_x129 1.0
 x130_v2_t0 obj 1.0494501301787775
 x130_v2_t0 one_v2 1.0
 x130_v2_t0 teammax_t0 1.0
 x130_v2_t0 teammin_t0 -1.0
 x130_v2_t0 slots_t0 -1.0
 x130_v2_t0 window_x130 1.0
 x131_v2_t0 obj 1.1025342025605238
 x131_v2_t0 one_v2 1.0
 x131_v2_t0 teammax_t0 1.0
 x131_v2_t0 teammin_t0 -1.0
 x131_v2_t0 slots_t0 -1.0
 x131_v2_t0 window_x131 1.0
 x132_v3_t0 obj 1.1886057492368312
 x132_v3_t0 one_v3 1.0
 x132_v3_t0 teammax_t0 1.0
 x132_v3_t0 teammin_t0 -1.0
 x132_v3_t0 slots_t0 -1.0
 x132_v3_t0 window_x132 1.0
 x133_v3_t0 obj 1.1987958879107623
 x133_v3_t0 one_v3 1.0
 x133_v3_t0 teammax_t0 1.0
 x133_v3_t0 teammin_t0 -1.0
 x133_v3_t0 slots_t0 -1.0
 x133_v3_t0 window_x133 1.0
 x134_v3_t0 obj 1.2157765610811513
 x134_v3_t0 one_v3 1.0
 x134_v3_t0 teammax_t0 1.0
 x134_v3_t0 teammin_t0 -1.0
 x134_v3_t0 slots_t0 -1.0
 x134_v3_t0 window_x134 1.0
 x135_v3_t0 obj 1.2397599958823537
 x135_v3_t0 one_v3 1.0
 x135_v3_t0 teammax_t0 1.0
 x135_v3_t0 teammin_t0 -1.0
 x135_v3_t0 slots_t0 -1.0
 x135_v3_t0 window_x135 1.0
 x136_v3_t0 obj 1.228046543850789
 x136_v3_t0 one_v3 1.0
 x136_v3_t0 teammax_t0 1.0
 x136_v3_t0 teammin_t0 -1.0
 x136_v3_t0 slots_t0 -1.0
 x136_v3_t0 window_x136 1.0
 x137_v4_t0 obj 1.2827831966582908
 x137_v4_t0 one_v4 1.0
 x137_v4_t0 teammax_t0 1.0
 x137_v4_t0 teammin_t0 -1.0
 x137_v4_t0 slots_t0 -1.0
 x137_v4_t0 window_x137 1.0
 x138_v4_t0 obj 1.4252050348722807
 x138_v4_t0 one_v4 1.0
 x138_v4_t0 teammax_t0 1.0
 x138_v4_t0 teammin_t0 -1.0
 x138_v4_t0 slots_t0 -1.0
 x138_v4_t0 window_x138 1.0
 x139_v4_t0 obj 1.4429083230012578
 x139_v4_t0 one_v4 1.0
 x139_v4_t0 teammax_t0 1.0
 x139_v4_t0 teammin_t0 -1.0
 x139_v4_t0 slots_t0 -1.0
 x139_v4_t0 window_x139 1.0
 x140_v4_t0 obj 1.3437339090240734
 x140_v4_t0 one_v4 1.0
 x140_v4_t0 teammax_t0 1.0
 x140_v4_t0 teammin_t0 -1.0
 x140_v4_t0 slots_t0 -1.0
 x140_v4_t0 window_x140 1.0
 x141_v4_t0 obj 1.468021641790056
 x141_v4_t0 one_v4 1.0
 x141_v4_t0 teammax_t0 1.0
 x141_v4_t0 teammin_t0 -1.0
 x141_v4_t0 slots_t0 -1.0
 x141_v4_t0 window_x141 1.0
 x142_v5_t0 obj 1.7465308458971336
 x142_v5_t0 one_v5 1.0
 x142_v5_t0 teammax_t0 1.0
 x142_v5_t0 teammin_t0 -1.0
 x142_v5_t0 slots_t0 -1.0
 x142_v5_t0 window_x142 1.0
 x143_v5_t0 obj 1.7465308458971336
 x143_v5_t0 one_v5 1.0
 x143_v5_t0 teammax_t0 1.0
 x143_v5_t0 teammin_t0 -1.0
 x143_v5_t0 slots_t0 -1.0
 x143_v5_t0 window_x143 1.0
 x144_v5_t0 obj 1.7465308458971336
 x144_v5_t0 one_v5 1.0
 x144_v5_t0 teammax_t0 1.0
 x144_v5_t0 teammin_t0 -1.0
 x144_v5_t0 slots_t0 -1.0
 x144_v5_t0 window_x144 1.0
 x145_v5_t0 obj 1.318055690425751
 x145_v5_t0 one_v5 1.0
 x145_v5_t0 teammax_t0 1.0
 x145_v5_t0 teammin_t0 -1.0
 x145_v5_t0 slots_t0 -1.0
 x145_v5_t0 window_x145 1.0
 x146_v5_t0 obj 1.317454973156516
 x146_v5_t0 one_v5 1.0
 x146_v5_t0 teammax_t0 1.0
 x146_v5_t0 teammin_t0 -1.0
 x146_v5_t0 slots_t0 -1.0
 x146_v5_t0 window_x146 1.0
 x147_v0_t1 obj 1.2337452292329927
 x147_v0_t1 one_v0 1.0
 x147_v0_t1 teammax_t1 1.0
 x147_v0_t1 teammin_t1 -1.0
 x147_v0_t1 slots_t1 -1.0
 x147_v0_t1 window_x147 1.0
 x148_v0_t1 obj 1.2559650256658763
 x148_v0_t1 one_v0 1.0
 x148_v0_t1 teammax_t1 1.0
 x148_v0_t1 teammin_t1 -1.0
 x148_v0_t1 slots_t1 -1.0
 x148_v0_t1 window_x148 1.0
 x149_v0_t1 obj 1.2262362416559318
 x149_v0_t1 one_v0 1.0
 x149_v0_t1 teammax_t1 1.0
 x149_v0_t1 teammin_t1 -1.0
 x149_v0_t1 slots_t1 -1.0
 x149_v0_t1 window_x149 1.0
 x150_v0_t1 obj 1.2484560380888154
 x150_v0_t1 one_v0 1.0
 x150_v0_t1 teammax_t1 1.0
 x150_v0_t1 teammin_t1 -1.0
 x150_v0_t1 slots_t1 -1.0
 x150_v0_t1 window_x150 1.0
 x151_v0_t1 obj 1.307458857414724
 x151_v0_t1 one_v0 1.0
 x151_v0_t1 teammax_t1 1.0
 x151_v0_t1 teammin_t1 -1.0
 x151_v0_t1 slots_t1 -1.0
 x151_v0_t1 window_x151 1.0
 x152_v1_t1 obj 0.9866154269342915
 x152_v1_t1 one_v1 1.0
 x152_v1_t1 teammax_t1 1.0
 x152_v1_t1 teammin_t1 -1.0
 x152_v1_t1 slots_t1 -1.0
 x152_v1_t1 window_x152 1.0
 x153_v1_t1 obj 1.0477175218220136
 x153_v1_t1 one_v1 1.0
 x153_v1_t1 teammax_t1 1.0
 x153_v1_t1 teammin_t1 -1.0
 x153_v1_t1 slots_t1 -1.0
 x153_v1_t1 window_x153 1.0
 x154_v1_t1 obj 1.0088825835907629
 x154_v1_t1 one_v1 1.0
 x154_v1_t1 teammax_t1 1.0
 x154_v1_t1 teammin_t1 -1.0
 x154_v1_t1 slots_t1 -1.0
 x154_v1_t1 window_x154 1.0
 x155_v1_t1 obj 1.0699846784784852
 x155_v1_t1 one_v1 1.0
 x155_v1_t1 teammax_t1 1.0
 x155_v1_t1 teammin_t1 -1.0
 x155_v1_t1 slots_t1 -1.0
 x155_v1_t1 window_x155 1.0
 x156_v1_t1 obj 1.0605080769213362
 x156_v1_t1 one_v1 1.0
 x156_v1_t1 teammax_t1 1.0
 x156_v1_t1 teammin_t1 -1.0
 x156_v1_t1 slots_t1 -1.0
 x156_v1_t1 window_x156 1.0
 x157_v2_t1 obj 0.8920388030206117
 x157_v2_t1 one_v2 1.0
 x157_v2_t1 teammax_t1 1.0
 x157_v2_t1 teammin_t1 -1.0
 x157_v2_t1 slots_t1 -1.0
 x157_v2_t1 window_x157 1.0
 x158_v2_t1 obj 0.9083105765545181
 x158_v2_t1 one_v2 1.0
 x158_v2_t1 teammax_t1 1.0
 x158_v2_t1 teammin_t1 -1.0
 x158_v2_t1 slots_t1 -1.0
 x158_v2_t1 window_x158 1.0
 x159_v2_t1 obj 0.9300947972084181
 x159_v2_t1 one_v2 1.0
 x159_v2_t1 teammax_t1 1.0
 x159_v2_t1 teammin_t1 -1.0
 x159_v2_t1 slots_t1 -1.0
 x159_v2_t1 window_x159 1.0
 x160_v2_t1 obj 0.9803777268187672
 x160_v2_t1 one_v2 1.0
 x160_v2_t1 teammax_t1 1.0
 x160_v2_t1 teammin_t1 -1.0
 x160_v2_t1 slots_t1 -1.0
 x160_v2_t1 window_x160 1.0
 x161_v2_t1 obj 0.9535636501653779
 x161_v2_t1 one_v2 1.0
 x161_v2_t1 teammax_t1 1.0
 x161_v2_t1 teammin_t1 -1.0
 x161_v2_t1 slots_t1 -1.0
 x161_v2_t1 window_x161 1.0
 x162_v3_t1 obj 1.0982367236053645
 x162_v3_t1 one_v3 1.0
 x162_v3_t1 teammax_t1 1.0
 x162_v3_t1 teammin_t1 -1.0
 x162_v3_t1 slots_t1 -1.0
 x162_v3_t1 window_x162 1.0
 x163_v3_t1 obj 1.1200616193503903
 x163_v3_t1 one_v3 1.0
 x163_v3_t1 teammax_t1 1.0
 x163_v3_t1 teammin_t1 -1.0
 x163_v3_t1 slots_t1 -1.0
 x163_v3_t1 window_x163 1.0
 x164_v3_t1 obj 1.170457625851614
 x164_v3_t1 one_v3 1.0
 x164_v3_t1 teammax_t1 1.0
 x164_v3_t1 teammin_t1 -1.0
 x164_v3_t1 slots_t1 -1.0
 x164_v3_t1 window_x164 1.0
 x165_v3_t1 obj 1.1376775182193226
 x165_v3_t1 one_v3 1.0
 x165_v3_t1 teammax_t1 1.0
 x165_v3_t1 teammin_t1 -1.0
 x165_v3_t1 slots_t1 -1.0
 x165_v3_t1 window_x165 1.0
 x166_v3_t1 obj 1.1595024139643486
 x166_v3_t1 one_v3 1.0
 x166_v3_t1 teammax_t1 1.0
 x166_v3_t1 teammin_t1 -1.0
 x166_v3_t1 slots_t1 -1.0
 x166_v3_t1 window_x166 1.0
 x167_v4_t1 obj 1.31796144940148
 x167_v4_t1 one_v4 1.0
 x167_v4_t1 teammax_t1 1.0
 x167_v4_t1 teammin_t1 -1.0
 x167_v4_t1 slots_t1 -1.0
 x167_v4_t1 window_x167 1.0
 x168_v4_t1 obj 1.3406912790114633
 x168_v4_t1 one_v4 1.0
 x168_v4_t1 teammax_t1 1.0
 x168_v4_t1 teammin_t1 -1.0
 x168_v4_t1 slots_t1 -1.0
 x168_v4_t1 window_x168 1.0
 x169_v4_t1 obj 1.31796144940148
 x169_v4_t1 one_v4 1.0
 x169_v4_t1 teammax_t1 1.0
 x169_v4_t1 teammin_t1 -1.0
 x169_v4_t1 slots_t1 -1.0
 x169_v4_t1 window_x169 1.0
 x170_v4_t1 obj 1.3936030047173564
 x170_v4_t1 one_v4 1.0
 x170_v4_t1 teammax_t1 1.0
 x170_v4_t1 teammin_t1 -1.0
 x170_v4_t1 slots_t1 -1.0
 x170_v4_t1 window_x170 1.0
 x171_v4_t1 obj 1.3406912790114633
 x171_v4_t1 one_v4 1.0
 x171_v4_t1 teammax_t1 1.0
 x171_v4_t1 teammin_t1 -1.0
 x171_v4_t1 slots_t1 -1.0
 x171_v4_t1 window_x171 1.0
 x172_v5_t1 obj 1.216249193941163
 x172_v5_t1 one_v5 1.0
 x172_v5_t1 teammax_t1 1.0
 x172_v5_t1 teammin_t1 -1.0
 x172_v5_t1 slots_t1 -1.0
 x172_v5_t1 window_x172 1.0
 x173_v5_t1 obj 1.215648476671928
 x173_v5_t1 one_v5 1.0
 x173_v5_t1 teammax_t1 1.0
 x173_v5_t1 teammin_t1 -1.0
 x173_v5_t1 slots_t1 -1.0
 x173_v5_t1 window_x173 1.0
 x174_v5_t1 obj 1.2213160151470568
 x174_v5_t1 one_v5 1.0
 x174_v5_t1 teammax_t1 1.0
 x174_v5_t1 teammin_t1 -1.0
 x174_v5_t1 slots_t1 -1.0
 x174_v5_t1 window_x174 1.0
 x175_v5_t1 obj 1.2382429529432866
 x175_v5_t1 one_v5 1.0
 x175_v5_t1 teammax_t1 1.0
 x175_v5_t1 teammin_t1 -1.0
 x175_v5_t1 slots_t1 -1.0
 x175_v5_t1 window_x175 1.0
 x176_v5_t1 obj 1.2376422356740513
 x176_v5_t1 one_v5 1.0
 x176_v5_t1 teammax_t1 1.0
 x176_v5_t1 teammin_t1 -1.0
 x176_v5_t1 slots_t1 -1.0
 x176_v5_t1 window_x176 1.0
 x177_v0_t2 obj 1.0373004957494583
 x177_v0_t2 one_v0 1.0
 x177_v0_t2 teammax_t2 1.0
 x177_v0_t2 teammin_t2 -1.0
 x177_v0_t2 slots_t2 -1.0
 x177_v0_t2 window_x177 1.0
 x178_v0_t2 obj 1.0590287117578951
 x178_v0_t2 one_v0 1.0
 x178_v0_t2 teammax_t2 1.0
 x178_v0_t2 teammin_t2 -1.0
 x178_v0_t2 slots_t2 -1.0
 x178_v0_t2 window_x178 1.0
 x179_v0_t2 obj 1.1147994597941873
 x179_v0_t2 one_v0 1.0
 x179_v0_t2 teammax_t2 1.0
 x179_v0_t2 teammin_t2 -1.0
 x179_v0_t2 slots_t2 -1.0
 x179_v0_t2 window_x179 1.0
 x180_v0_t2 obj 1.1759251932519859
 x180_v0_t2 one_v0 1.0
 x180_v0_t2 teammax_t2 1.0
 x180_v0_t2 teammin_t2 -1.0
 x180_v0_t2 slots_t2 -1.0
 x180_v0_t2 window_x180 1.0
 x181_v0_t2 obj 1.3117849214831945
 x181_v0_t2 one_v0 1.0
 x181_v0_t2 teammax_t2 1.0
 x181_v0_t2 teammin_t2 -1.0
 x181_v0_t2 slots_t2 -1.0
 x181_v0_t2 window_x181 1.0
 x182_v1_t2 obj 1.1547854803482387
 x182_v1_t2 one_v1 1.0
 x182_v1_t2 teammax_t2 1.0
 x182_v1_t2 teammin_t2 -1.0
 x182_v1_t2 slots_t2 -1.0
 x182_v1_t2 window_x182 1.0
 x183_v1_t2 obj 1.2158875752359606
 x183_v1_t2 one_v1 1.0
 x183_v1_t2 teammax_t2 1.0
 x183_v1_t2 teammin_t2 -1.0
 x183_v1_t2 slots_t2 -1.0
 x183_v1_t2 window_x183 1.0
 x184_v1_t2 obj 1.0868120538959989
 x184_v1_t2 one_v1 1.0
 x184_v1_t2 teammax_t2 1.0
 x184_v1_t2 teammin_t2 -1.0
 x184_v1_t2 slots_t2 -1.0
 x184_v1_t2 window_x184 1.0
 x185_v1_t2 obj 1.1713314938621253
 x185_v1_t2 one_v1 1.0
 x185_v1_t2 teammax_t2 1.0
 x185_v1_t2 teammin_t2 -1.0
 x185_v1_t2 slots_t2 -1.0
 x185_v1_t2 window_x185 1.0
 x186_v1_t2 obj 1.1479141487837212
 x186_v1_t2 one_v1 1.0
 x186_v1_t2 teammax_t2 1.0
 x186_v1_t2 teammin_t2 -1.0
 x186_v1_t2 slots_t2 -1.0
 x186_v1_t2 window_x186 1.0
 x187_v2_t2 obj 1.0633301765630547
 x187_v2_t2 one_v2 1.0
 x187_v2_t2 teammax_t2 1.0
 x187_v2_t2 teammin_t2 -1.0
 x187_v2_t2 slots_t2 -1.0
 x187_v2_t2 window_x187 1.0
 x188_v2_t2 obj 1.006894316007256
 x188_v2_t2 one_v2 1.0
 x188_v2_t2 teammax_t2 1.0
 x188_v2_t2 teammin_t2 -1.0
 x188_v2_t2 slots_t2 -1.0
 x188_v2_t2 window_x188 1.0
 x189_v2_t2 obj 1.0796770852722262
 x189_v2_t2 one_v2 1.0
 x189_v2_t2 teammax_t2 1.0
 x189_v2_t2 teammin_t2 -1.0
 x189_v2_t2 slots_t2 -1.0
 x189_v2_t2 window_x189 1.0
 x190_v2_t2 obj 1.0232412247164278
 x190_v2_t2 one_v2 1.0
 x190_v2_t2 teammax_t2 1.0
 x190_v2_t2 teammin_t2 -1.0
 x190_v2_t2 slots_t2 -1.0
 x190_v2_t2 window_x190 1.0
 x191_v2_t2 obj 1.1131978484118887
 x191_v2_t2 one_v2 1.0
 x191_v2_t2 teammax_t2 1.0
 x191_v2_t2 teammin_t2 -1.0
 x191_v2_t2 slots_t2 -1.0
 x191_v2_t2 window_x191 1.0
 x192_v3_t2 obj 1.1663728455369187
 x192_v3_t2 one_v3 1.0
 x192_v3_t2 teammax_t2 1.0
 x192_v3_t2 teammin_t2 -1.0
 x192_v3_t2 slots_t2 -1.0
 x192_v3_t2 window_x192 1.0
 x193_v3_t2 obj 1.1827365237684124
 x193_v3_t2 one_v3 1.0
 x193_v3_t2 teammax_t2 1.0
 x193_v3_t2 teammin_t2 -1.0
 x193_v3_t2 slots_t2 -1.0
 x193_v3_t2 window_x193 1.0
 x194_v3_t2 obj 1.1494197260320729
 x194_v3_t2 one_v3 1.0
 x194_v3_t2 teammax_t2 1.0
 x194_v3_t2 teammin_t2 -1.0
 x194_v3_t2 slots_t2 -1.0
 x194_v3_t2 window_x194 1.0
 x195_v3_t2 obj 1.1708901241469802
 x195_v3_t2 one_v3 1.0
 x195_v3_t2 teammax_t2 1.0
 x195_v3_t2 teammin_t2 -1.0
 x195_v3_t2 slots_t2 -1.0
 x195_v3_t2 window_x195 1.0
 x196_v3_t2 obj 1.2595582623186945
 x196_v3_t2 one_v3 1.0
 x196_v3_t2 teammax_t2 1.0
 x196_v3_t2 teammin_t2 -1.0
 x196_v3_t2 slots_t2 -1.0
 x196_v3_t2 window_x196 1.0
 x197_v4_t2 obj 0.8715120099189732
 x197_v4_t2 one_v4 1.0
 x197_v4_t2 teammax_t2 1.0
 x197_v4_t2 teammin_t2 -1.0
 x197_v4_t2 slots_t2 -1.0
 x197_v4_t2 window_x197 1.0
 x198_v4_t2 obj 0.8935732101013898
 x198_v4_t2 one_v4 1.0
 x198_v4_t2 teammax_t2 1.0
 x198_v4_t2 teammin_t2 -1.0
 x198_v4_t2 slots_t2 -1.0
 x198_v4_t2 window_x198 1.0
 x199_v4_t2 obj 0.8715120099189732
 x199_v4_t2 one_v4 1.0
 x199_v4_t2 teammax_t2 1.0
 x199_v4_t2 teammin_t2 -1.0
 x199_v4_t2 slots_t2 -1.0
 x199_v4_t2 window_x199 1.0
 x200_v4_t2 obj 0.8935732101013898
 x200_v4_t2 one_v4 1.0
 x200_v4_t2 teammax_t2 1.0
 x200_v4_t2 teammin_t2 -1.0
 x200_v4_t2 slots_t2 -1.0
 x200_v4_t2 window_x200 1.0
 x201_v4_t2 obj 0.9503579545667591
 x201_v4_t2 one_v4 1.0
 x201_v4_t2 teammax_t2 1.0
 x201_v4_t2 teammin_t2 -1.0
 x201_v4_t2 slots_t2 -1.0
 x201_v4_t2 window_x201 1.0
 x202_v5_t2 obj 1.3769745691875843
 x202_v5_t2 one_v5 1.0
 x202_v5_t2 teammax_t2 1.0
 x202_v5_t2 teammin_t2 -1.0
 x202_v5_t2 slots_t2 -1.0
 x202_v5_t2 window_x202 1.0
 x203_v5_t2 obj 1.3763738519183495
 x203_v5_t2 one_v5 1.0
 x203_v5_t2 teammax_t2 1.0
 x203_v5_t2 teammin_t2 -1.0
 x203_v5_t2 slots_t2 -1.0
 x203_v5_t2 window_x203 1.0
 x204_v5_t2 obj 1.3820413903934783
 x204_v5_t2 one_v5 1.0
 x204_v5_t2 teammax_t2 1.0
 x204_v5_t2 teammin_t2 -1.0
 x204_v5_t2 slots_t2 -1.0
 x204_v5_t2 window_x204 1.0
 x205_v5_t2 obj 1.3155327399577104
 x205_v5_t2 one_v5 1.0
 x205_v5_t2 teammax_t2 1.0
 x205_v5_t2 teammin_t2 -1.0
 x205_v5_t2 slots_t2 -1.0
 x205_v5_t2 window_x205 1.0
 x206_v5_t2 obj 1.314932022688475
 x206_v5_t2 one_v5 1.0
 x206_v5_t2 teammax_t2 1.0
 x206_v5_t2 teammin_t2 -1.0
 x206_v5_t2 slots_t2 -1.0
 x206_v5_t2 window_x206 1.0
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
