NAME mixed-15-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.0080780756328696
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.0342121739106591
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.059416400493334
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.0222192946967013
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v1_t0 obj 0.35921576436525493
 x4_v1_t0 one_v1 1.0
 x4_v1_t0 teammax_t0 1.0
 x4_v1_t0 teammin_t0 -1.0
 x4_v1_t0 slots_t0 -1.0
 x4_v1_t0 window_x4 1.0
 x5_v1_t0 obj 0.3654538167466109
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x6_v1_t0 obj 0.4073200713100373
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v1_t0 obj 0.40041361732329905
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v2_t0 obj 0.9343683442900603
 x8_v2_t0 one_v2 1.0
 x8_v2_t0 teammax_t0 1.0
 x8_v2_t0 teammin_t0 -1.0
 x8_v2_t0 slots_t0 -1.0
 x8_v2_t0 window_x8 1.0
 x9_v3_t0 obj 0.7818525459362791
 x9_v3_t0 one_v3 1.0
 x9_v3_t0 teammax_t0 1.0
 x9_v3_t0 teammin_t0 -1.0
 x9_v3_t0 slots_t0 -1.0
 x9_v3_t0 window_x9 1.0
 x10_v3_t0 obj 0.8883258867307313
 x10_v3_t0 one_v3 1.0
 x10_v3_t0 teammax_t0 1.0
 x10_v3_t0 teammin_t0 -1.0
 x10_v3_t0 slots_t0 -1.0
 x10_v3_t0 window_x10 1.0
 x11_v3_t0 obj 0.520717638187519
 x11_v3_t0 one_v3 1.0
 x11_v3_t0 teammax_t0 1.0
 x11_v3_t0 teammin_t0 -1.0
 x11_v3_t0 slots_t0 -1.0
 x11_v3_t0 window_x11 1.0
 x12_v3_t0 obj 0.7717918869444722
 x12_v3_t0 one_v3 1.0
 x12_v3_t0 teammax_t0 1.0
 x12_v3_t0 teammin_t0 -1.0
 x12_v3_t0 slots_t0 -1.0
 x12_v3_t0 window_x12 1.0
 x13_v3_t0 obj 0.549156872598491
 x13_v3_t0 one_v3 1.0
 x13_v3_t0 teammax_t0 1.0
 x13_v3_t0 teammin_t0 -1.0
 x13_v3_t0 slots_t0 -1.0
 x13_v3_t0 window_x13 1.0
 x14_v4_t0 obj 1.664532147613755
 x14_v4_t0 one_v4 1.0
 x14_v4_t0 teammax_t0 1.0
 x14_v4_t0 teammin_t0 -1.0
 x14_v4_t0 slots_t0 -1.0
 x14_v4_t0 window_x14 1.0
 x15_v4_t0 obj 1.5587788438433234
 x15_v4_t0 one_v4 1.0
 x15_v4_t0 teammax_t0 1.0
 x15_v4_t0 teammin_t0 -1.0
 x15_v4_t0 slots_t0 -1.0
 x15_v4_t0 window_x15 1.0
 x16_v4_t0 obj 1.6872516152748838
 x16_v4_t0 one_v4 1.0
 x16_v4_t0 teammax_t0 1.0
 x16_v4_t0 teammin_t0 -1.0
 x16_v4_t0 slots_t0 -1.0
 x16_v4_t0 window_x16 1.0
 x17_v4_t0 obj 1.6146471993932727
 x17_v4_t0 one_v4 1.0
 x17_v4_t0 teammax_t0 1.0
 x17_v4_t0 teammin_t0 -1.0
 x17_v4_t0 slots_t0 -1.0
 x17_v4_t0 window_x17 1.0
 x18_v4_t0 obj 1.1684913174238096
 x18_v4_t0 one_v4 1.0
 x18_v4_t0 teammax_t0 1.0
 x18_v4_t0 teammin_t0 -1.0
 x18_v4_t0 slots_t0 -1.0
 x18_v4_t0 window_x18 1.0
 x19_v4_t0 obj 1.640789105785867
 x19_v4_t0 one_v4 1.0
 x19_v4_t0 teammax_t0 1.0
 x19_v4_t0 teammin_t0 -1.0
 x19_v4_t0 slots_t0 -1.0
 x19_v4_t0 window_x19 1.0
 x20_v5_t0 obj 0.5976791165636675
 x20_v5_t0 one_v5 1.0
 x20_v5_t0 teammax_t0 1.0
 x20_v5_t0 teammin_t0 -1.0
 x20_v5_t0 slots_t0 -1.0
 x20_v5_t0 window_x20 1.0
 x21_v5_t0 obj 0.6083111991383269
 x21_v5_t0 one_v5 1.0
 x21_v5_t0 teammax_t0 1.0
 x21_v5_t0 teammin_t0 -1.0
 x21_v5_t0 slots_t0 -1.0
 x21_v5_t0 window_x21 1.0
 x22_v5_t0 obj 0.62371888415276
 x22_v5_t0 one_v5 1.0
 x22_v5_t0 teammax_t0 1.0
 x22_v5_t0 teammin_t0 -1.0
 x22_v5_t0 slots_t0 -1.0
 x22_v5_t0 window_x22 1.0
 x23_v5_t0 obj 0.6296563969586426
 x23_v5_t0 one_v5 1.0
 x23_v5_t0 teammax_t0 1.0
 x23_v5_t0 teammin_t0 -1.0
 x23_v5_t0 slots_t0 -1.0
 x23_v5_t0 window_x23 1.0
 x24_v5_t0 obj 0.609874875068513
 x24_v5_t0 one_v5 1.0
 x24_v5_t0 teammax_t0 1.0
 x24_v5_t0 teammin_t0 -1.0
 x24_v5_t0 slots_t0 -1.0
 x24_v5_t0 window_x24 1.0
 x25_v6_t0 obj 0.14910731884533815
 x25_v6_t0 one_v6 1.0
 x25_v6_t0 teammax_t0 1.0
 x25_v6_t0 teammin_t0 -1.0
 x25_v6_t0 slots_t0 -1.0
 x25_v6_t0 window_x25 1.0
 x26_v6_t0 obj 0.14910731884533815
 x26_v6_t0 one_v6 1.0
 x26_v6_t0 teammax_t0 1.0
 x26_v6_t0 teammin_t0 -1.0
 x26_v6_t0 slots_t0 -1.0
 x26_v6_t0 window_x26 1.0
 x27_v6_t0 obj 0.14910731884533815
 x27_v6_t0 one_v6 1.0
 x27_v6_t0 teammax_t0 1.0
 x27_v6_t0 teammin_t0 -1.0
 x27_v6_t0 slots_t0 -1.0
 x27_v6_t0 window_x27 1.0
 x28_v6_t0 obj 0.14910731884533815
 x28_v6_t0 one_v6 1.0
 x28_v6_t0 teammax_t0 1.0
 x28_v6_t0 teammin_t0 -1.0
 x28_v6_t0 slots_t0 -1.0
 x28_v6_t0 window_x28 1.0
 x29_v7_t0 obj 0.8115728521897312
 x29_v7_t0 one_v7 1.0
 x29_v7_t0 teammax_t0 1.0
 x29_v7_t0 teammin_t0 -1.0
 x29_v7_t0 slots_t0 -1.0
 x29_v7_t0 window_x29 1.0
 x30_v7_t0 obj 0.8225899829607752
 x30_v7_t0 one_v7 1.0
 x30_v7_t0 teammax_t0 1.0
 x30_v7_t0 teammin_t0 -1.0
 x30_v7_t0 slots_t0 -1.0
 x30_v7_t0 window_x30 1.0
 x31_v7_t0 obj 0.8914968902457295
 x31_v7_t0 one_v7 1.0
 x31_v7_t0 teammax_t0 1.0
 x31_v7_t0 teammin_t0 -1.0
 x31_v7_t0 slots_t0 -1.0
 x31_v7_t0 window_x31 1.0
 x32_v7_t0 obj 0.8461706874998574
 x32_v7_t0 one_v7 1.0
 x32_v7_t0 teammax_t0 1.0
 x32_v7_t0 teammin_t0 -1.0
 x32_v7_t0 slots_t0 -1.0
 x32_v7_t0 window_x32 1.0
 x33_v0_t1 obj 0.9292613785022419
 x33_v0_t1 one_v0 1.0
 x33_v0_t1 teammax_t1 1.0
 x33_v0_t1 teammin_t1 -1.0
 x33_v0_t1 slots_t1 -1.0
 x33_v0_t1 window_x33 1.0
 x34_v0_t1 obj 0.9479154566937305
 x34_v0_t1 one_v0 1.0
 x34_v0_t1 teammax_t1 1.0
 x34_v0_t1 teammin_t1 -1.0
 x34_v0_t1 slots_t1 -1.0
 x34_v0_t1 window_x34 1.0
 x35_v0_t1 obj 0.9591352219855425
 x35_v0_t1 one_v0 1.0
 x35_v0_t1 teammax_t1 1.0
 x35_v0_t1 teammin_t1 -1.0
 x35_v0_t1 slots_t1 -1.0
 x35_v0_t1 window_x35 1.0
 x36_v0_t1 obj 0.9359468312760411
 x36_v0_t1 one_v0 1.0
 x36_v0_t1 teammax_t1 1.0
 x36_v0_t1 teammin_t1 -1.0
 x36_v0_t1 slots_t1 -1.0
 x36_v0_t1 window_x36 1.0
 x37_v1_t1 obj 0.6432406855753395
 x37_v1_t1 one_v1 1.0
 x37_v1_t1 teammax_t1 1.0
 x37_v1_t1 teammin_t1 -1.0
 x37_v1_t1 slots_t1 -1.0
 x37_v1_t1 window_x37 1.0
 x38_v1_t1 obj 0.6672105573036331
 x38_v1_t1 one_v1 1.0
 x38_v1_t1 teammax_t1 1.0
 x38_v1_t1 teammin_t1 -1.0
 x38_v1_t1 slots_t1 -1.0
 x38_v1_t1 window_x38 1.0
 x39_v1_t1 obj 0.692030053213527
 x39_v1_t1 one_v1 1.0
 x39_v1_t1 teammax_t1 1.0
 x39_v1_t1 teammin_t1 -1.0
 x39_v1_t1 slots_t1 -1.0
 x39_v1_t1 window_x39 1.0
 x40_v1_t1 obj 0.7373955983762442
 x40_v1_t1 one_v1 1.0
 x40_v1_t1 teammax_t1 1.0
 x40_v1_t1 teammin_t1 -1.0
 x40_v1_t1 slots_t1 -1.0
 x40_v1_t1 window_x40 1.0
 x41_v1_t1 obj 0.6310157638931235
 x41_v1_t1 one_v1 1.0
 x41_v1_t1 teammax_t1 1.0
 x41_v1_t1 teammin_t1 -1.0
 x41_v1_t1 slots_t1 -1.0
 x41_v1_t1 window_x41 1.0
 x42_v2_t1 obj 0.8540675152401856
 x42_v2_t1 one_v2 1.0
 x42_v2_t1 teammax_t1 1.0
 x42_v2_t1 teammin_t1 -1.0
 x42_v2_t1 slots_t1 -1.0
 x42_v2_t1 window_x42 1.0
 x43_v3_t1 obj 0.6476910901074038
 x43_v3_t1 one_v3 1.0
 x43_v3_t1 teammax_t1 1.0
 x43_v3_t1 teammin_t1 -1.0
 x43_v3_t1 slots_t1 -1.0
 x43_v3_t1 window_x43 1.0
 x44_v3_t1 obj 0.6476910901074038
 x44_v3_t1 one_v3 1.0
 x44_v3_t1 teammax_t1 1.0
 x44_v3_t1 teammin_t1 -1.0
 x44_v3_t1 slots_t1 -1.0
 x44_v3_t1 window_x44 1.0
 x45_v3_t1 obj 0.6476910901074038
 x45_v3_t1 one_v3 1.0
 x45_v3_t1 teammax_t1 1.0
 x45_v3_t1 teammin_t1 -1.0
 x45_v3_t1 slots_t1 -1.0
 x45_v3_t1 window_x45 1.0
 x46_v3_t1 obj 0.6476910901074038
 x46_v3_t1 one_v3 1.0
 x46_v3_t1 teammax_t1 1.0
 x46_v3_t1 teammin_t1 -1.0
 x46_v3_t1 slots_t1 -1.0
 x46_v3_t1 window_x46 1.0
 x47_v4_t1 obj 0.9505233239919049
 x47_v4_t1 one_v4 1.0
 x47_v4_t1 teammax_t1 1.0
 x47_v4_t1 teammin_t1 -1.0
 x47_v4_t1 slots_t1 -1.0
 x47_v4_t1 window_x47 1.0
 x48_v4_t1 obj 0.9492537291276988
 x48_v4_t1 one_v4 1.0
 x48_v4_t1 teammax_t1 1.0
 x48_v4_t1 teammin_t1 -1.0
 x48_v4_t1 slots_t1 -1.0
 x48_v4_t1 window_x48 1.0
 x49_v4_t1 obj 0.9489958769043039
 x49_v4_t1 one_v4 1.0
 x49_v4_t1 teammax_t1 1.0
 x49_v4_t1 teammin_t1 -1.0
 x49_v4_t1 slots_t1 -1.0
 x49_v4_t1 window_x49 1.0
 x50_v4_t1 obj 0.9499886547192848
 x50_v4_t1 one_v4 1.0
 x50_v4_t1 teammax_t1 1.0
 x50_v4_t1 teammin_t1 -1.0
 x50_v4_t1 slots_t1 -1.0
 x50_v4_t1 window_x50 1.0
 x51_v4_t1 obj 0.9572952765995342
 x51_v4_t1 one_v4 1.0
 x51_v4_t1 teammax_t1 1.0
 x51_v4_t1 teammin_t1 -1.0
 x51_v4_t1 slots_t1 -1.0
 x51_v4_t1 window_x51 1.0
 x52_v4_t1 obj 0.9504937845033364
 x52_v4_t1 one_v4 1.0
 x52_v4_t1 teammax_t1 1.0
 x52_v4_t1 teammin_t1 -1.0
 x52_v4_t1 slots_t1 -1.0
 x52_v4_t1 window_x52 1.0
 x53_v5_t1 obj 0.9036892793275966
 x53_v5_t1 one_v5 1.0
 x53_v5_t1 teammax_t1 1.0
 x53_v5_t1 teammin_t1 -1.0
 x53_v5_t1 slots_t1 -1.0
 x53_v5_t1 window_x53 1.0
 x54_v5_t1 obj 0.9156927020739922
 x54_v5_t1 one_v5 1.0
 x54_v5_t1 teammax_t1 1.0
 x54_v5_t1 teammin_t1 -1.0
 x54_v5_t1 slots_t1 -1.0
 x54_v5_t1 window_x54 1.0
 x55_v5_t1 obj 0.9348565270717939
 x55_v5_t1 one_v5 1.0
 x55_v5_t1 teammax_t1 1.0
 x55_v5_t1 teammin_t1 -1.0
 x55_v5_t1 slots_t1 -1.0
 x55_v5_t1 window_x55 1.0
 x56_v5_t1 obj 0.9154018722569296
 x56_v5_t1 one_v5 1.0
 x56_v5_t1 teammax_t1 1.0
 x56_v5_t1 teammin_t1 -1.0
 x56_v5_t1 slots_t1 -1.0
 x56_v5_t1 window_x56 1.0
 x57_v6_t1 obj 1.3100878569548957
 x57_v6_t1 one_v6 1.0
 x57_v6_t1 teammax_t1 1.0
 x57_v6_t1 teammin_t1 -1.0
 x57_v6_t1 slots_t1 -1.0
 x57_v6_t1 window_x57 1.0
 x58_v6_t1 obj 0.9786475082755952
 x58_v6_t1 one_v6 1.0
 x58_v6_t1 teammax_t1 1.0
 x58_v6_t1 teammin_t1 -1.0
 x58_v6_t1 slots_t1 -1.0
 x58_v6_t1 window_x58 1.0
 x59_v6_t1 obj 1.318893953283288
 x59_v6_t1 one_v6 1.0
 x59_v6_t1 teammax_t1 1.0
 x59_v6_t1 teammin_t1 -1.0
 x59_v6_t1 slots_t1 -1.0
 x59_v6_t1 window_x59 1.0
 x60_v6_t1 obj 1.2473835173923
 x60_v6_t1 one_v6 1.0
 x60_v6_t1 teammax_t1 1.0
 x60_v6_t1 teammin_t1 -1.0
 x60_v6_t1 slots_t1 -1.0
 x60_v6_t1 window_x60 1.0
 x61_v6_t1 obj 1.2511007720102205
 x61_v6_t1 one_v6 1.0
 x61_v6_t1 teammax_t1 1.0
 x61_v6_t1 teammin_t1 -1.0
 x61_v6_t1 slots_t1 -1.0
 x61_v6_t1 window_x61 1.0
 x62_v7_t1 obj 0.7279335916262625
 x62_v7_t1 one_v7 1.0
 x62_v7_t1 teammax_t1 1.0
 x62_v7_t1 teammin_t1 -1.0
 x62_v7_t1 slots_t1 -1.0
 x62_v7_t1 window_x62 1.0
 x63_v7_t1 obj 0.7335470131353616
 x63_v7_t1 one_v7 1.0
 x63_v7_t1 teammax_t1 1.0
 x63_v7_t1 teammin_t1 -1.0
 x63_v7_t1 slots_t1 -1.0
 x63_v7_t1 window_x63 1.0
 x64_v7_t1 obj 0.8026404306831433
 x64_v7_t1 one_v7 1.0
 x64_v7_t1 teammax_t1 1.0
 x64_v7_t1 teammin_t1 -1.0
 x64_v7_t1 slots_t1 -1.0
 x64_v7_t1 window_x64 1.0
 x65_v7_t1 obj 0.7621398405040568
 x65_v7_t1 one_v7 1.0
 x65_v7_t1 teammax_t1 1.0
 x65_v7_t1 teammin_t1 -1.0
 x65_v7_t1 slots_t1 -1.0
 x65_v7_t1 window_x65 1.0
 x66_v0_t2 obj 0.8107591532015307
 x66_v0_t2 one_v0 1.0
 x66_v0_t2 teammax_t2 1.0
 x66_v0_t2 teammin_t2 -1.0
 x66_v0_t2 slots_t2 -1.0
 x66_v0_t2 window_x66 1.0
 x67_v0_t2 obj 0.8310278968536949
 x67_v0_t2 one_v0 1.0
 x67_v0_t2 teammax_t2 1.0
 x67_v0_t2 teammin_t2 -1.0
 x67_v0_t2 slots_t2 -1.0
 x67_v0_t2 window_x67 1.0
 x68_v0_t2 obj 0.8474666485523576
 x68_v0_t2 one_v0 1.0
 x68_v0_t2 teammax_t2 1.0
 x68_v0_t2 teammin_t2 -1.0
 x68_v0_t2 slots_t2 -1.0
 x68_v0_t2 window_x68 1.0
 x69_v0_t2 obj 0.819630771855746
 x69_v0_t2 one_v0 1.0
 x69_v0_t2 teammax_t2 1.0
 x69_v0_t2 teammin_t2 -1.0
 x69_v0_t2 slots_t2 -1.0
 x69_v0_t2 window_x69 1.0
 x70_v1_t2 obj 0.17137689282853516
 x70_v1_t2 one_v1 1.0
 x70_v1_t2 teammax_t2 1.0
 x70_v1_t2 teammin_t2 -1.0
 x70_v1_t2 slots_t2 -1.0
 x70_v1_t2 window_x70 1.0
 x71_v1_t2 obj 0.17718476949483764
 x71_v1_t2 one_v1 1.0
 x71_v1_t2 teammax_t2 1.0
 x71_v1_t2 teammin_t2 -1.0
 x71_v1_t2 slots_t2 -1.0
 x71_v1_t2 window_x71 1.0
 x72_v1_t2 obj 0.21810770780878044
 x72_v1_t2 one_v1 1.0
 x72_v1_t2 teammax_t2 1.0
 x72_v1_t2 teammin_t2 -1.0
 x72_v1_t2 slots_t2 -1.0
 x72_v1_t2 window_x72 1.0
 x73_v1_t2 obj 0.21429560729211117
 x73_v1_t2 one_v1 1.0
 x73_v1_t2 teammax_t2 1.0
 x73_v1_t2 teammin_t2 -1.0
 x73_v1_t2 slots_t2 -1.0
 x73_v1_t2 window_x73 1.0
 x74_v2_t2 obj 0.7390017105997301
 x74_v2_t2 one_v2 1.0
 x74_v2_t2 teammax_t2 1.0
 x74_v2_t2 teammin_t2 -1.0
 x74_v2_t2 slots_t2 -1.0
 x74_v2_t2 window_x74 1.0
 x75_v3_t2 obj 0.463239158175742
 x75_v3_t2 one_v3 1.0
 x75_v3_t2 teammax_t2 1.0
 x75_v3_t2 teammin_t2 -1.0
 x75_v3_t2 slots_t2 -1.0
 x75_v3_t2 window_x75 1.0
 x76_v3_t2 obj 0.4380842597479774
 x76_v3_t2 one_v3 1.0
 x76_v3_t2 teammax_t2 1.0
 x76_v3_t2 teammin_t2 -1.0
 x76_v3_t2 slots_t2 -1.0
 x76_v3_t2 window_x76 1.0
 x77_v3_t2 obj 0.4533125926298195
 x77_v3_t2 one_v3 1.0
 x77_v3_t2 teammax_t2 1.0
 x77_v3_t2 teammin_t2 -1.0
 x77_v3_t2 slots_t2 -1.0
 x77_v3_t2 window_x77 1.0
 x78_v3_t2 obj 0.4523147448181828
 x78_v3_t2 one_v3 1.0
 x78_v3_t2 teammax_t2 1.0
 x78_v3_t2 teammin_t2 -1.0
 x78_v3_t2 slots_t2 -1.0
 x78_v3_t2 window_x78 1.0
 x79_v4_t2 obj 0.756330653943338
 x79_v4_t2 one_v4 1.0
 x79_v4_t2 teammax_t2 1.0
 x79_v4_t2 teammin_t2 -1.0
 x79_v4_t2 slots_t2 -1.0
 x79_v4_t2 window_x79 1.0
 x80_v4_t2 obj 0.7561877194465554
 x80_v4_t2 one_v4 1.0
 x80_v4_t2 teammax_t2 1.0
 x80_v4_t2 teammin_t2 -1.0
 x80_v4_t2 slots_t2 -1.0
 x80_v4_t2 window_x80 1.0
 x81_v4_t2 obj 0.7562948230954951
 x81_v4_t2 one_v4 1.0
 x81_v4_t2 teammax_t2 1.0
 x81_v4_t2 teammin_t2 -1.0
 x81_v4_t2 slots_t2 -1.0
 x81_v4_t2 window_x81 1.0
 x82_v4_t2 obj 0.7566106805317255
 x82_v4_t2 one_v4 1.0
 x82_v4_t2 teammax_t2 1.0
 x82_v4_t2 teammin_t2 -1.0
 x82_v4_t2 slots_t2 -1.0
 x82_v4_t2 window_x82 1.0
 x83_v4_t2 obj 0.7721649544617308
 x83_v4_t2 one_v4 1.0
 x83_v4_t2 teammax_t2 1.0
 x83_v4_t2 teammin_t2 -1.0
 x83_v4_t2 slots_t2 -1.0
 x83_v4_t2 window_x83 1.0
 x84_v4_t2 obj 0.7563744638724876
 x84_v4_t2 one_v4 1.0
 x84_v4_t2 teammax_t2 1.0
 x84_v4_t2 teammin_t2 -1.0
 x84_v4_t2 slots_t2 -1.0
 x84_v4_t2 window_x84 1.0
 x85_v5_t2 obj 0.4114700007579477
 x85_v5_t2 one_v5 1.0
 x85_v5_t2 teammax_t2 1.0
 x85_v5_t2 teammin_t2 -1.0
 x85_v5_t2 slots_t2 -1.0
 x85_v5_t2 window_x85 1.0
 x86_v5_t2 obj 0.42061925923432536
 x86_v5_t2 one_v5 1.0
 x86_v5_t2 teammax_t2 1.0
 x86_v5_t2 teammin_t2 -1.0
 x86_v5_t2 slots_t2 -1.0
 x86_v5_t2 window_x86 1.0
 x87_v5_t2 obj 0.4359613656773923
 x87_v5_t2 one_v5 1.0
 x87_v5_t2 teammax_t2 1.0
 x87_v5_t2 teammin_t2 -1.0
 x87_v5_t2 slots_t2 -1.0
 x87_v5_t2 window_x87 1.0
 x88_v5_t2 obj 0.44344652558654524
 x88_v5_t2 one_v5 1.0
 x88_v5_t2 teammax_t2 1.0
 x88_v5_t2 teammin_t2 -1.0
 x88_v5_t2 slots_t2 -1.0
 x88_v5_t2 window_x88 1.0
 x89_v5_t2 obj 0.4236787206842667
 x89_v5_t2 one_v5 1.0
 x89_v5_t2 teammax_t2 1.0
 x89_v5_t2 teammin_t2 -1.0
 x89_v5_t2 slots_t2 -1.0
 x89_v5_t2 window_x89 1.0
 x90_v6_t2 obj 0.37298316693734096
 x90_v6_t2 one_v6 1.0
 x90_v6_t2 teammax_t2 1.0
 x90_v6_t2 teammin_t2 -1.0
 x90_v6_t2 slots_t2 -1.0
 x90_v6_t2 window_x90 1.0
 x91_v6_t2 obj 0.3683929340470262
 x91_v6_t2 one_v6 1.0
 x91_v6_t2 teammax_t2 1.0
 x91_v6_t2 teammin_t2 -1.0
 x91_v6_t2 slots_t2 -1.0
 x91_v6_t2 window_x91 1.0
 x92_v6_t2 obj 0.33320349249615333
 x92_v6_t2 one_v6 1.0
 x92_v6_t2 teammax_t2 1.0
 x92_v6_t2 teammin_t2 -1.0
 x92_v6_t2 slots_t2 -1.0
 x92_v6_t2 window_x92 1.0
 x93_v6_t2 obj 0.3719675072675771
 x93_v6_t2 one_v6 1.0
 x93_v6_t2 teammax_t2 1.0
 x93_v6_t2 teammin_t2 -1.0
 x93_v6_t2 slots_t2 -1.0
 x93_v6_t2 window_x93 1.0
 x94_v6_t2 obj 0.37151557675987434
 x94_v6_t2 one_v6 1.0
 x94_v6_t2 teammax_t2 1.0
 x94_v6_t2 teammin_t2 -1.0
 x94_v6_t2 slots_t2 -1.0
 x94_v6_t2 window_x94 1.0
 x95_v7_t2 obj 0.6286006869321155
 x95_v7_t2 one_v7 1.0
 x95_v7_t2 teammax_t2 1.0
 x95_v7_t2 teammin_t2 -1.0
 x95_v7_t2 slots_t2 -1.0
 x95_v7_t2 window_x95 1.0
 x96_v7_t2 obj 0.6361063942916744
 x96_v7_t2 one_v7 1.0
 x96_v7_t2 teammax_t2 1.0
 x96_v7_t2 teammin_t2 -1.0
 x96_v7_t2 slots_t2 -1.0
 x96_v7_t2 window_x96 1.0
 x97_v7_t2 obj 0.7095479511426407
 x97_v7_t2 one_v7 1.0
 x97_v7_t2 teammax_t2 1.0
 x97_v7_t2 teammin_t2 -1.0
 x97_v7_t2 slots_t2 -1.0
 x97_v7_t2 window_x97 1.0
 x98_v7_t2 obj 0.6632581507191618
 x98_v7_t2 one_v7 1.0
 x98_v7_t2 teammax_t2 1.0
 x98_v7_t2 teammin_t2 -1.0
 x98_v7_t2 slots_t2 -1.0
 x98_v7_t2 window_x98 1.0
 x99_v0_t0 obj 1.1019302740724364
 x99_v0_t0 one_v0 1.0
 x99_v0_t0 teammax_t0 1.0
 x99_v0_t0 teammin_t0 -1.0
 x99_v0_t0 slots_t0 -1.0
 x99_v0_t0 window_x99 1.0
 x100_v0_t0 obj 1.111625119931741
 x100_v0_t0 one_v0 1.0
 x100_v0_t0 teammax_t0 1.0
 x100_v0_t0 teammin_t0 -1.0
 x100_v0_t0 slots_t0 -1.0
 x100_v0_t0 window_x100 1.0
 x101_v0_t0 obj 1.111625119931741
 x101_v0_t0 one_v0 1.0
 x101_v0_t0 teammax_t0 1.0
 x101_v0_t0 teammin_t0 -1.0
 x101_v0_t0 slots_t0 -1.0
 x101_v0_t0 window_x101 1.0
 x102_v0_t0 obj 1.084229280913965
 x102_v0_t0 one_v0 1.0
 x102_v0_t0 teammax_t0 1.0
 x102_v0_t0 teammin_t0 -1.0
 x102_v0_t0 slots_t0 -1.0
 x102_v0_t0 window_x102 1.0
 x103_v0_t0 obj 1.1182556908614532
 x103_v0_t0 one_v0 1.0
 x103_v0_t0 teammax_t0 1.0
 x103_v0_t0 teammin_t0 -1.0
 x103_v0_t0 slots_t0 -1.0
 x103_v0_t0 window_x103 1.0
 x104_v1_t0 obj 0.39591898303009
 x104_v1_t0 one_v1 1.0
 x104_v1_t0 teammax_t0 1.0
 x104_v1_t0 teammin_t0 -1.0
 x104_v1_t0 slots_t0 -1.0
 x104_v1_t0 window_x104 1.0
 x105_v1_t0 obj 0.40140326921262526
 x105_v1_t0 one_v1 1.0
 x105_v1_t0 teammax_t0 1.0
 x105_v1_t0 teammin_t0 -1.0
 x105_v1_t0 slots_t0 -1.0
 x105_v1_t0 window_x105 1.0
 x106_v1_t0 obj 0.4059546718150594
 x106_v1_t0 one_v1 1.0
 x106_v1_t0 teammax_t0 1.0
 x106_v1_t0 teammin_t0 -1.0
 x106_v1_t0 slots_t0 -1.0
 x106_v1_t0 window_x106 1.0
 x107_v1_t0 obj 0.38749366298292975
 x107_v1_t0 one_v1 1.0
 x107_v1_t0 teammax_t0 1.0
 x107_v1_t0 teammin_t0 -1.0
 x107_v1_t0 slots_t0 -1.0
 x107_v1_t0 window_x107 1.0
 x108_v1_t0 obj 0.40140326921262526
 x108_v1_t0 one_v1 1.0
 x108_v1_t0 teammax_t0 1.0
 x108_v1_t0 teammin_t0 -1.0
 x108_v1_t0 slots_t0 -1.0
 x108_v1_t0 window_x108 1.0
 x109_v2_t0 obj 1.0809279662759133
 x109_v2_t0 one_v2 1.0
 x109_v2_t0 teammax_t0 1.0
 x109_v2_t0 teammin_t0 -1.0
 x109_v2_t0 slots_t0 -1.0
 x109_v2_t0 window_x109 1.0
 x110_v2_t0 obj 1.0811238014121498
 x110_v2_t0 one_v2 1.0
 x110_v2_t0 teammax_t0 1.0
 x110_v2_t0 teammin_t0 -1.0
 x110_v2_t0 slots_t0 -1.0
 x110_v2_t0 window_x110 1.0
 x111_v2_t0 obj 1.0827319496254622
 x111_v2_t0 one_v2 1.0
 x111_v2_t0 teammax_t0 1.0
 x111_v2_t0 teammin_t0 -1.0
 x111_v2_t0 slots_t0 -1.0
 x111_v2_t0 window_x111 1.0
 x112_v2_t0 obj 1.090432170704196
 x112_v2_t0 one_v2 1.0
 x112_v2_t0 teammax_t0 1.0
 x112_v2_t0 teammin_t0 -1.0
 x112_v2_t0 slots_t0 -1.0
 x112_v2_t0 window_x112 1.0
 x113_v2_t0 obj 1.0906280058404325
 x113_v2_t0 one_v2 1.0
 x113_v2_t0 teammax_t0 1.0
 x113_v2_t0 teammin_t0 -1.0
 x113_v2_t0 slots_t0 -1.0
 x113_v2_t0 window_x113 1.0
 x114_v3_t0 obj 0.5594690407051524
 x114_v3_t0 one_v3 1.0
 x114_v3_t0 teammax_t0 1.0
 x114_v3_t0 teammin_t0 -1.0
 x114_v3_t0 slots_t0 -1.0
 x114_v3_t0 window_x114 1.0
 x115_v3_t0 obj 0.5594690407051524
 x115_v3_t0 one_v3 1.0
 x115_v3_t0 teammax_t0 1.0
 x115_v3_t0 teammin_t0 -1.0
 x115_v3_t0 slots_t0 -1.0
 x115_v3_t0 window_x115 1.0
 x116_v3_t0 obj 0.8610760281082775
 x116_v3_t0 one_v3 1.0
 x116_v3_t0 teammax_t0 1.0
 x116_v3_t0 teammin_t0 -1.0
 x116_v3_t0 slots_t0 -1.0
 x116_v3_t0 window_x116 1.0
 x117_v3_t0 obj 0.5594690407051524
 x117_v3_t0 one_v3 1.0
 x117_v3_t0 teammax_t0 1.0
 x117_v3_t0 teammin_t0 -1.0
 x117_v3_t0 slots_t0 -1.0
 x117_v3_t0 window_x117 1.0
 x118_v3_t0 obj 0.7282354523870395
 x118_v3_t0 one_v3 1.0
 x118_v3_t0 teammax_t0 1.0
 x118_v3_t0 teammin_t0 -1.0
 x118_v3_t0 slots_t0 -1.0
 x118_v3_t0 window_x118 1.0
 x119_v4_t0 obj 1.091515515314243
 x119_v4_t0 one_v4 1.0
 x119_v4_t0 teammax_t0 1.0
 x119_v4_t0 teammin_t0 -1.0
 x119_v4_t0 slots_t0 -1.0
 x119_v4_t0 window_x119 1.0
 x120_v4_t0 obj 1.1013748734958317
 x120_v4_t0 one_v4 1.0
 x120_v4_t0 teammax_t0 1.0
 x120_v4_t0 teammin_t0 -1.0
 x120_v4_t0 slots_t0 -1.0
 x120_v4_t0 window_x120 1.0
 x121_v4_t0 obj 1.1013748734958317
 x121_v4_t0 one_v4 1.0
 x121_v4_t0 teammax_t0 1.0
 x121_v4_t0 teammin_t0 -1.0
 x121_v4_t0 slots_t0 -1.0
 x121_v4_t0 window_x121 1.0
 x122_v4_t0 obj 1.088359216679425
 x122_v4_t0 one_v4 1.0
 x122_v4_t0 teammax_t0 1.0
 x122_v4_t0 teammin_t0 -1.0
 x122_v4_t0 slots_t0 -1.0
 x122_v4_t0 window_x122 1.0
 x123_v4_t0 obj 1.1170643184847517
 x123_v4_t0 one_v4 1.0
 x123_v4_t0 teammax_t0 1.0
 x123_v4_t0 teammin_t0 -1.0
 x123_v4_t0 slots_t0 -1.0
 x123_v4_t0 window_x123 1.0
 x124_v5_t0 obj 0.6614869116613502
 x124_v5_t0 one_v5 1.0
 x124_v5_t0 teammax_t0 1.0
 x124_v5_t0 teammin_t0 -1.0
 x124_v5_t0 slots_t0 -1.0
 x124_v5_t0 window_x124 1.0
 x125_v5_t0 obj 0.6631053140356363
 x125_v5_t0 one_v5 1.0
 x125_v5_t0 teammax_t0 1.0
 x125_v5_t0 teammin_t0 -1.0
 x125_v5_t0 slots_t0 -1.0
 x125_v5_t0 window_x125 1.0
 x126_v5_t0 obj 0.6631053140356363
 x126_v5_t0 one_v5 1.0
 x126_v5_t0 teammax_t0 1.0
 x126_v5_t0 teammin_t0 -1.0
 x126_v5_t0 slots_t0 -1.0
 x126_v5_t0 window_x126 1.0
 x127_v5_t0 obj 0.6692206364979741
 x127_v5_t0 one_v5 1.0
 x127_v5_t0 teammax_t0 1.0
 x127_v5_t0 teammin_t0 -1.0
 x127_v5_t0 slots_t0 -1.0
 x127_v5_t0 window_x127 1.0
 x128_v5_t0 obj 0.6702162244378234
 x128_v5_t0 one_v5 1.0
 x128_v5_t0 teammax_t0 1.0
 x128_v5_t0 teammin_t0 -1.0
 x128_v5_t0 slots_t0 -1.0
 x128_v5_t0 window_x128 1.0
 x129_v6_t0 obj 0.14910731884533815
 x129_v6_t0 one_v6 1.0
 x129_v6_t0 teammax_t0 1.0
 x129_v6_t0 teammin_t0 -1.0
 x129_v6_t0 slots_t0 -1.0
 x129_v6_t0 window_x129 1.0
 x130_v6_t0 obj 0.14910731884533815
 x130_v6_t0 one_v6 1.0
 x130_v6_t0 teammax_t0 1.0
 x130_v6_t0 teammin_t0 -1.0
 x130_v6_t0 slots_t0 -1.0
 x130_v6_t0 window_x130 1.0
 x131_v6_t0 obj 0.14910731884533815
 x131_v6_t0 one_v6 1.0
 x131_v6_t0 teammax_t0 1.0
 x131_v6_t0 teammin_t0 -1.0
 x131_v6_t0 slots_t0 -1.0
 x131_v6_t0 window_x131 1.0
 x132_v6_t0 obj 0.14910731884533815
 x132_v6_t0 one_v6 1.0
 x132_v6_t0 teammax_t0 1.0
 x132_v6_t0 teammin_t0 -1.0
 x132_v6_t0 slots_t0 -1.0
 x132_v6_t0 window_x132 1.0
 x133_v6_t0 obj 0.14910731884533815
 x133_v6_t0 one_v6 1.0
 x133_v6_t0 teammax_t0 1.0
 x133_v6_t0 teammin_t0 -1.0
 x133_v6_t0 slots_t0 -1.0
 x133_v6_t0 window_x133 1.0
 x134_v7_t0 obj 0.9203092418704943
 x134_v7_t0 one_v7 1.0
 x134_v7_t0 teammax_t0 1.0
 x134_v7_t0 teammin_t0 -1.0
 x134_v7_t0 slots_t0 -1.0
 x134_v7_t0 window_x134 1.0
 x135_v7_t0 obj 0.9297400698473712
 x135_v7_t0 one_v7 1.0
 x135_v7_t0 teammax_t0 1.0
 x135_v7_t0 teammin_t0 -1.0
 x135_v7_t0 slots_t0 -1.0
 x135_v7_t0 window_x135 1.0
 x136_v7_t0 obj 0.9297400698473712
 x136_v7_t0 one_v7 1.0
 x136_v7_t0 teammax_t0 1.0
 x136_v7_t0 teammin_t0 -1.0
 x136_v7_t0 slots_t0 -1.0
 x136_v7_t0 window_x136 1.0
 x137_v7_t0 obj 0.8987888539014834
 x137_v7_t0 one_v7 1.0
 x137_v7_t0 teammax_t0 1.0
 x137_v7_t0 teammin_t0 -1.0
 x137_v7_t0 slots_t0 -1.0
 x137_v7_t0 window_x137 1.0
 x138_v7_t0 obj 0.8673124488951274
 x138_v7_t0 one_v7 1.0
 x138_v7_t0 teammax_t0 1.0
 x138_v7_t0 teammin_t0 -1.0
 x138_v7_t0 slots_t0 -1.0
 x138_v7_t0 window_x138 1.0
 x139_v0_t1 obj 0.9643385980204715
 x139_v0_t1 one_v0 1.0
 x139_v0_t1 teammax_t1 1.0
 x139_v0_t1 teammin_t1 -1.0
 x139_v0_t1 slots_t1 -1.0
 x139_v0_t1 window_x139 1.0
 x140_v0_t1 obj 0.969409923447491
 x140_v0_t1 one_v0 1.0
 x140_v0_t1 teammax_t1 1.0
 x140_v0_t1 teammin_t1 -1.0
 x140_v0_t1 slots_t1 -1.0
 x140_v0_t1 window_x140 1.0
 x141_v0_t1 obj 0.969497781552823
 x141_v0_t1 one_v0 1.0
 x141_v0_t1 teammax_t1 1.0
 x141_v0_t1 teammin_t1 -1.0
 x141_v0_t1 slots_t1 -1.0
 x141_v0_t1 window_x141 1.0
 x142_v0_t1 obj 0.9806640148094883
 x142_v0_t1 one_v0 1.0
 x142_v0_t1 teammax_t1 1.0
 x142_v0_t1 teammin_t1 -1.0
 x142_v0_t1 slots_t1 -1.0
 x142_v0_t1 window_x142 1.0
 x143_v0_t1 obj 0.9857353402365079
 x143_v0_t1 one_v0 1.0
 x143_v0_t1 teammax_t1 1.0
 x143_v0_t1 teammin_t1 -1.0
 x143_v0_t1 slots_t1 -1.0
 x143_v0_t1 window_x143 1.0
 x144_v1_t1 obj 0.6856078235898072
 x144_v1_t1 one_v1 1.0
 x144_v1_t1 teammax_t1 1.0
 x144_v1_t1 teammin_t1 -1.0
 x144_v1_t1 slots_t1 -1.0
 x144_v1_t1 window_x144 1.0
 x145_v1_t1 obj 0.7346014088253104
 x145_v1_t1 one_v1 1.0
 x145_v1_t1 teammax_t1 1.0
 x145_v1_t1 teammin_t1 -1.0
 x145_v1_t1 slots_t1 -1.0
 x145_v1_t1 window_x145 1.0
 x146_v1_t1 obj 0.6923205263382357
 x146_v1_t1 one_v1 1.0
 x146_v1_t1 teammax_t1 1.0
 x146_v1_t1 teammin_t1 -1.0
 x146_v1_t1 slots_t1 -1.0
 x146_v1_t1 window_x146 1.0
 x147_v1_t1 obj 0.6924425389050077
 x147_v1_t1 one_v1 1.0
 x147_v1_t1 teammax_t1 1.0
 x147_v1_t1 teammin_t1 -1.0
 x147_v1_t1 slots_t1 -1.0
 x147_v1_t1 window_x147 1.0
 x148_v1_t1 obj 0.7388884254354332
 x148_v1_t1 one_v1 1.0
 x148_v1_t1 teammax_t1 1.0
 x148_v1_t1 teammin_t1 -1.0
 x148_v1_t1 slots_t1 -1.0
 x148_v1_t1 window_x148 1.0
 x149_v2_t1 obj 0.9406479361333984
 x149_v2_t1 one_v2 1.0
 x149_v2_t1 teammax_t1 1.0
 x149_v2_t1 teammin_t1 -1.0
 x149_v2_t1 slots_t1 -1.0
 x149_v2_t1 window_x149 1.0
 x150_v2_t1 obj 0.940843771269635
 x150_v2_t1 one_v2 1.0
 x150_v2_t1 teammax_t1 1.0
 x150_v2_t1 teammin_t1 -1.0
 x150_v2_t1 slots_t1 -1.0
 x150_v2_t1 window_x150 1.0
 x151_v2_t1 obj 0.942451919482947
 x151_v2_t1 one_v2 1.0
 x151_v2_t1 teammax_t1 1.0
 x151_v2_t1 teammin_t1 -1.0
 x151_v2_t1 slots_t1 -1.0
 x151_v2_t1 window_x151 1.0
 x152_v2_t1 obj 0.9455998266201907
 x152_v2_t1 one_v2 1.0
 x152_v2_t1 teammax_t1 1.0
 x152_v2_t1 teammin_t1 -1.0
 x152_v2_t1 slots_t1 -1.0
 x152_v2_t1 window_x152 1.0
 x153_v2_t1 obj 0.9457956617564273
 x153_v2_t1 one_v2 1.0
 x153_v2_t1 teammax_t1 1.0
 x153_v2_t1 teammin_t1 -1.0
 x153_v2_t1 slots_t1 -1.0
 x153_v2_t1 window_x153 1.0
 x154_v3_t1 obj 0.6476910901074038
 x154_v3_t1 one_v3 1.0
 x154_v3_t1 teammax_t1 1.0
 x154_v3_t1 teammin_t1 -1.0
 x154_v3_t1 slots_t1 -1.0
 x154_v3_t1 window_x154 1.0
 x155_v3_t1 obj 0.6476910901074038
 x155_v3_t1 one_v3 1.0
 x155_v3_t1 teammax_t1 1.0
 x155_v3_t1 teammin_t1 -1.0
 x155_v3_t1 slots_t1 -1.0
 x155_v3_t1 window_x155 1.0
 x156_v3_t1 obj 0.6476910901074038
 x156_v3_t1 one_v3 1.0
 x156_v3_t1 teammax_t1 1.0
 x156_v3_t1 teammin_t1 -1.0
 x156_v3_t1 slots_t1 -1.0
 x156_v3_t1 window_x156 1.0
 x157_v3_t1 obj 0.6476910901074038
 x157_v3_t1 one_v3 1.0
 x157_v3_t1 teammax_t1 1.0
 x157_v3_t1 teammin_t1 -1.0
 x157_v3_t1 slots_t1 -1.0
 x157_v3_t1 window_x157 1.0
 x158_v3_t1 obj 0.6476910901074038
 x158_v3_t1 one_v3 1.0
 x158_v3_t1 teammax_t1 1.0
 x158_v3_t1 teammin_t1 -1.0
 x158_v3_t1 slots_t1 -1.0
 x158_v3_t1 window_x158 1.0
 x159_v4_t1 obj 1.0118563927959983
 x159_v4_t1 one_v4 1.0
 x159_v4_t1 teammax_t1 1.0
 x159_v4_t1 teammin_t1 -1.0
 x159_v4_t1 slots_t1 -1.0
 x159_v4_t1 window_x159 1.0
 x160_v4_t1 obj 1.0195014755613214
 x160_v4_t1 one_v4 1.0
 x160_v4_t1 teammax_t1 1.0
 x160_v4_t1 teammin_t1 -1.0
 x160_v4_t1 slots_t1 -1.0
 x160_v4_t1 window_x160 1.0
 x161_v4_t1 obj 1.019642889478971
 x161_v4_t1 one_v4 1.0
 x161_v4_t1 teammax_t1 1.0
 x161_v4_t1 teammin_t1 -1.0
 x161_v4_t1 slots_t1 -1.0
 x161_v4_t1 window_x161 1.0
 x162_v4_t1 obj 1.0118563927959983
 x162_v4_t1 one_v4 1.0
 x162_v4_t1 teammax_t1 1.0
 x162_v4_t1 teammin_t1 -1.0
 x162_v4_t1 slots_t1 -1.0
 x162_v4_t1 window_x162 1.0
 x163_v4_t1 obj 1.0195014755613214
 x163_v4_t1 one_v4 1.0
 x163_v4_t1 teammax_t1 1.0
 x163_v4_t1 teammin_t1 -1.0
 x163_v4_t1 slots_t1 -1.0
 x163_v4_t1 window_x163 1.0
 x164_v5_t1 obj 0.27403227020252807
 x164_v5_t1 one_v5 1.0
 x164_v5_t1 teammax_t1 1.0
 x164_v5_t1 teammin_t1 -1.0
 x164_v5_t1 slots_t1 -1.0
 x164_v5_t1 window_x164 1.0
 x165_v5_t1 obj 0.27403227020252807
 x165_v5_t1 one_v5 1.0
 x165_v5_t1 teammax_t1 1.0
 x165_v5_t1 teammin_t1 -1.0
 x165_v5_t1 slots_t1 -1.0
 x165_v5_t1 window_x165 1.0
 x166_v5_t1 obj 0.5482525668532501
 x166_v5_t1 one_v5 1.0
 x166_v5_t1 teammax_t1 1.0
 x166_v5_t1 teammin_t1 -1.0
 x166_v5_t1 slots_t1 -1.0
 x166_v5_t1 window_x166 1.0
 x167_v5_t1 obj 0.5533955098023454
 x167_v5_t1 one_v5 1.0
 x167_v5_t1 teammax_t1 1.0
 x167_v5_t1 teammin_t1 -1.0
 x167_v5_t1 slots_t1 -1.0
 x167_v5_t1 window_x167 1.0
 x168_v5_t1 obj 0.6705841704672442
 x168_v5_t1 one_v5 1.0
 x168_v5_t1 teammax_t1 1.0
 x168_v5_t1 teammin_t1 -1.0
 x168_v5_t1 slots_t1 -1.0
 x168_v5_t1 window_x168 1.0
 x169_v6_t1 obj 1.238965639901491
 x169_v6_t1 one_v6 1.0
 x169_v6_t1 teammax_t1 1.0
 x169_v6_t1 teammin_t1 -1.0
 x169_v6_t1 slots_t1 -1.0
 x169_v6_t1 window_x169 1.0
 x170_v6_t1 obj 1.2441309885793284
 x170_v6_t1 one_v6 1.0
 x170_v6_t1 teammax_t1 1.0
 x170_v6_t1 teammin_t1 -1.0
 x170_v6_t1 slots_t1 -1.0
 x170_v6_t1 window_x170 1.0
 x171_v6_t1 obj 1.2442208031595376
 x171_v6_t1 one_v6 1.0
 x171_v6_t1 teammax_t1 1.0
 x171_v6_t1 teammin_t1 -1.0
 x171_v6_t1 slots_t1 -1.0
 x171_v6_t1 window_x171 1.0
 x172_v6_t1 obj 1.238965639901491
 x172_v6_t1 one_v6 1.0
 x172_v6_t1 teammax_t1 1.0
 x172_v6_t1 teammin_t1 -1.0
 x172_v6_t1 slots_t1 -1.0
 x172_v6_t1 window_x172 1.0
 x173_v6_t1 obj 1.238965639901491
 x173_v6_t1 one_v6 1.0
 x173_v6_t1 teammax_t1 1.0
 x173_v6_t1 teammin_t1 -1.0
 x173_v6_t1 slots_t1 -1.0
 x173_v6_t1 window_x173 1.0
 x174_v7_t1 obj 0.7675046444355345
 x174_v7_t1 one_v7 1.0
 x174_v7_t1 teammax_t1 1.0
 x174_v7_t1 teammin_t1 -1.0
 x174_v7_t1 slots_t1 -1.0
 x174_v7_t1 window_x174 1.0
 x175_v7_t1 obj 0.7719001086125621
 x175_v7_t1 one_v7 1.0
 x175_v7_t1 teammax_t1 1.0
 x175_v7_t1 teammin_t1 -1.0
 x175_v7_t1 slots_t1 -1.0
 x175_v7_t1 window_x175 1.0
 x176_v7_t1 obj 0.7719739031161247
 x176_v7_t1 one_v7 1.0
 x176_v7_t1 teammax_t1 1.0
 x176_v7_t1 teammin_t1 -1.0
 x176_v7_t1 slots_t1 -1.0
 x176_v7_t1 window_x176 1.0
 x177_v7_t1 obj 0.7994931016522026
 x177_v7_t1 one_v7 1.0
 x177_v7_t1 teammax_t1 1.0
 x177_v7_t1 teammin_t1 -1.0
 x177_v7_t1 slots_t1 -1.0
 x177_v7_t1 window_x177 1.0
 x178_v7_t1 obj 0.8316228036572226
 x178_v7_t1 one_v7 1.0
 x178_v7_t1 teammax_t1 1.0
 x178_v7_t1 teammin_t1 -1.0
 x178_v7_t1 slots_t1 -1.0
 x178_v7_t1 window_x178 1.0
 x179_v0_t2 obj 0.8561378195466705
 x179_v0_t2 one_v0 1.0
 x179_v0_t2 teammax_t2 1.0
 x179_v0_t2 teammin_t2 -1.0
 x179_v0_t2 slots_t2 -1.0
 x179_v0_t2 window_x179 1.0
 x180_v0_t2 obj 0.8941204771185135
 x180_v0_t2 one_v0 1.0
 x180_v0_t2 teammax_t2 1.0
 x180_v0_t2 teammin_t2 -1.0
 x180_v0_t2 slots_t2 -1.0
 x180_v0_t2 window_x180 1.0
 x181_v0_t2 obj 0.8678293748057551
 x181_v0_t2 one_v0 1.0
 x181_v0_t2 teammax_t2 1.0
 x181_v0_t2 teammin_t2 -1.0
 x181_v0_t2 slots_t2 -1.0
 x181_v0_t2 window_x181 1.0
 x182_v0_t2 obj 0.8678293748057551
 x182_v0_t2 one_v0 1.0
 x182_v0_t2 teammax_t2 1.0
 x182_v0_t2 teammin_t2 -1.0
 x182_v0_t2 slots_t2 -1.0
 x182_v0_t2 window_x182 1.0
 x183_v0_t2 obj 0.8658764603731126
 x183_v0_t2 one_v0 1.0
 x183_v0_t2 teammax_t2 1.0
 x183_v0_t2 teammin_t2 -1.0
 x183_v0_t2 slots_t2 -1.0
 x183_v0_t2 window_x183 1.0
 x184_v1_t2 obj 0.1682845610553516
 x184_v1_t2 one_v1 1.0
 x184_v1_t2 teammax_t2 1.0
 x184_v1_t2 teammin_t2 -1.0
 x184_v1_t2 slots_t2 -1.0
 x184_v1_t2 window_x184 1.0
 x185_v1_t2 obj 0.17557185428007524
 x185_v1_t2 one_v1 1.0
 x185_v1_t2 teammax_t2 1.0
 x185_v1_t2 teammin_t2 -1.0
 x185_v1_t2 slots_t2 -1.0
 x185_v1_t2 window_x185 1.0
 x186_v1_t2 obj 0.18211328484820216
 x186_v1_t2 one_v1 1.0
 x186_v1_t2 teammax_t2 1.0
 x186_v1_t2 teammin_t2 -1.0
 x186_v1_t2 slots_t2 -1.0
 x186_v1_t2 window_x186 1.0
 x187_v1_t2 obj 0.1831850644362521
 x187_v1_t2 one_v1 1.0
 x187_v1_t2 teammax_t2 1.0
 x187_v1_t2 teammin_t2 -1.0
 x187_v1_t2 slots_t2 -1.0
 x187_v1_t2 window_x187 1.0
 x188_v1_t2 obj 0.1831850644362521
 x188_v1_t2 one_v1 1.0
 x188_v1_t2 teammax_t2 1.0
 x188_v1_t2 teammin_t2 -1.0
 x188_v1_t2 slots_t2 -1.0
 x188_v1_t2 window_x188 1.0
 x189_v2_t2 obj 0.8589789354074064
 x189_v2_t2 one_v2 1.0
 x189_v2_t2 teammax_t2 1.0
 x189_v2_t2 teammin_t2 -1.0
 x189_v2_t2 slots_t2 -1.0
 x189_v2_t2 window_x189 1.0
 x190_v2_t2 obj 0.8589789354074064
 x190_v2_t2 one_v2 1.0
 x190_v2_t2 teammax_t2 1.0
 x190_v2_t2 teammin_t2 -1.0
 x190_v2_t2 slots_t2 -1.0
 x190_v2_t2 window_x190 1.0
 x191_v2_t2 obj 0.8589789354074064
 x191_v2_t2 one_v2 1.0
 x191_v2_t2 teammax_t2 1.0
 x191_v2_t2 teammin_t2 -1.0
 x191_v2_t2 slots_t2 -1.0
 x191_v2_t2 window_x191 1.0
 x192_v2_t2 obj 0.8589789354074064
 x192_v2_t2 one_v2 1.0
 x192_v2_t2 teammax_t2 1.0
 x192_v2_t2 teammin_t2 -1.0
 x192_v2_t2 slots_t2 -1.0
 x192_v2_t2 window_x192 1.0
 x193_v2_t2 obj 0.8589789354074064
 x193_v2_t2 one_v2 1.0
 x193_v2_t2 teammax_t2 1.0
 x193_v2_t2 teammin_t2 -1.0
 x193_v2_t2 slots_t2 -1.0
 x193_v2_t2 window_x193 1.0
 x194_v3_t2 obj 0.5076761722031012
 x194_v3_t2 one_v3 1.0
 x194_v3_t2 teammax_t2 1.0
 x194_v3_t2 teammin_t2 -1.0
 x194_v3_t2 slots_t2 -1.0
 x194_v3_t2 window_x194 1.0
 x195_v3_t2 obj 0.5076761722031012
 x195_v3_t2 one_v3 1.0
 x195_v3_t2 teammax_t2 1.0
 x195_v3_t2 teammin_t2 -1.0
 x195_v3_t2 slots_t2 -1.0
 x195_v3_t2 window_x195 1.0
 x196_v3_t2 obj 0.5076761722031012
 x196_v3_t2 one_v3 1.0
 x196_v3_t2 teammax_t2 1.0
 x196_v3_t2 teammin_t2 -1.0
 x196_v3_t2 slots_t2 -1.0
 x196_v3_t2 window_x196 1.0
 x197_v3_t2 obj 0.5076761722031012
 x197_v3_t2 one_v3 1.0
 x197_v3_t2 teammax_t2 1.0
 x197_v3_t2 teammin_t2 -1.0
 x197_v3_t2 slots_t2 -1.0
 x197_v3_t2 window_x197 1.0
 x198_v3_t2 obj 0.5076761722031012
 x198_v3_t2 one_v3 1.0
 x198_v3_t2 teammax_t2 1.0
 x198_v3_t2 teammin_t2 -1.0
 x198_v3_t2 slots_t2 -1.0
 x198_v3_t2 window_x198 1.0
 x199_v4_t2 obj 0.8661848028154636
 x199_v4_t2 one_v4 1.0
 x199_v4_t2 teammax_t2 1.0
 x199_v4_t2 teammin_t2 -1.0
 x199_v4_t2 slots_t2 -1.0
 x199_v4_t2 window_x199 1.0
 x200_v4_t2 obj 0.8661848028154636
 x200_v4_t2 one_v4 1.0
 x200_v4_t2 teammax_t2 1.0
 x200_v4_t2 teammin_t2 -1.0
 x200_v4_t2 slots_t2 -1.0
 x200_v4_t2 window_x200 1.0
 x201_v4_t2 obj 0.8789634493768039
 x201_v4_t2 one_v4 1.0
 x201_v4_t2 teammax_t2 1.0
 x201_v4_t2 teammin_t2 -1.0
 x201_v4_t2 slots_t2 -1.0
 x201_v4_t2 window_x201 1.0
 x202_v4_t2 obj 0.8789634493768039
 x202_v4_t2 one_v4 1.0
 x202_v4_t2 teammax_t2 1.0
 x202_v4_t2 teammin_t2 -1.0
 x202_v4_t2 slots_t2 -1.0
 x202_v4_t2 window_x202 1.0
 x203_v4_t2 obj 0.8789634493768039
 x203_v4_t2 one_v4 1.0
 x203_v4_t2 teammax_t2 1.0
 x203_v4_t2 teammin_t2 -1.0
 x203_v4_t2 slots_t2 -1.0
 x203_v4_t2 window_x203 1.0
 x204_v5_t2 obj 0.4448895667531679
 x204_v5_t2 one_v5 1.0
 x204_v5_t2 teammax_t2 1.0
 x204_v5_t2 teammin_t2 -1.0
 x204_v5_t2 slots_t2 -1.0
 x204_v5_t2 window_x204 1.0
 x205_v5_t2 obj 0.44650796912745416
 x205_v5_t2 one_v5 1.0
 x205_v5_t2 teammax_t2 1.0
 x205_v5_t2 teammin_t2 -1.0
 x205_v5_t2 slots_t2 -1.0
 x205_v5_t2 window_x205 1.0
 x206_v5_t2 obj 0.44650796912745416
 x206_v5_t2 one_v5 1.0
 x206_v5_t2 teammax_t2 1.0
 x206_v5_t2 teammin_t2 -1.0
 x206_v5_t2 slots_t2 -1.0
 x206_v5_t2 window_x206 1.0
 x207_v5_t2 obj 0.44922327946084906
 x207_v5_t2 one_v5 1.0
 x207_v5_t2 teammax_t2 1.0
 x207_v5_t2 teammin_t2 -1.0
 x207_v5_t2 slots_t2 -1.0
 x207_v5_t2 window_x207 1.0
 x208_v5_t2 obj 0.45042427705153587
 x208_v5_t2 one_v5 1.0
 x208_v5_t2 teammax_t2 1.0
 x208_v5_t2 teammin_t2 -1.0
 x208_v5_t2 slots_t2 -1.0
 x208_v5_t2 window_x208 1.0
 x209_v6_t2 obj 0.8360898184058148
 x209_v6_t2 one_v6 1.0
 x209_v6_t2 teammax_t2 1.0
 x209_v6_t2 teammin_t2 -1.0
 x209_v6_t2 slots_t2 -1.0
 x209_v6_t2 window_x209 1.0
 x210_v6_t2 obj 1.1662876910772204
 x210_v6_t2 one_v6 1.0
 x210_v6_t2 teammax_t2 1.0
 x210_v6_t2 teammin_t2 -1.0
 x210_v6_t2 slots_t2 -1.0
 x210_v6_t2 window_x210 1.0
 x211_v6_t2 obj 0.8475946978209534
 x211_v6_t2 one_v6 1.0
 x211_v6_t2 teammax_t2 1.0
 x211_v6_t2 teammin_t2 -1.0
 x211_v6_t2 slots_t2 -1.0
 x211_v6_t2 window_x211 1.0
 x212_v6_t2 obj 0.8475946978209534
 x212_v6_t2 one_v6 1.0
 x212_v6_t2 teammax_t2 1.0
 x212_v6_t2 teammin_t2 -1.0
 x212_v6_t2 slots_t2 -1.0
 x212_v6_t2 window_x212 1.0
 x213_v6_t2 obj 1.176063257356075
 x213_v6_t2 one_v6 1.0
 x213_v6_t2 teammax_t2 1.0
 x213_v6_t2 teammin_t2 -1.0
 x213_v6_t2 slots_t2 -1.0
 x213_v6_t2 window_x213 1.0
 x214_v7_t2 obj 0.6842279512304519
 x214_v7_t2 one_v7 1.0
 x214_v7_t2 teammax_t2 1.0
 x214_v7_t2 teammin_t2 -1.0
 x214_v7_t2 slots_t2 -1.0
 x214_v7_t2 window_x214 1.0
 x215_v7_t2 obj 0.6842279512304519
 x215_v7_t2 one_v7 1.0
 x215_v7_t2 teammax_t2 1.0
 x215_v7_t2 teammin_t2 -1.0
 x215_v7_t2 slots_t2 -1.0
 x215_v7_t2 window_x215 1.0
 x216_v7_t2 obj 0.7081759078914978
 x216_v7_t2 one_v7 1.0
 x216_v7_t2 teammax_t2 1.0
 x216_v7_t2 teammin_t2 -1.0
 x216_v7_t2 slots_t2 -1.0
 x216_v7_t2 window_x216 1.0
 x217_v7_t2 obj 0.7081759078914978
 x217_v7_t2 one_v7 1.0
 x217_v7_t2 teammax_t2 1.0
 x217_v7_t2 teammin_t2 -1.0
 x217_v7_t2 slots_t2 -1.0
 x217_v7_t2 window_x217 1.0
 x218_v7_t2 obj 0.7081759078914978
 x218_v7_t2 one_v7 1.0
 x218_v7_t2 teammax_t2 1.0
 x218_v7_t2 teammin_t2 -1.0
 x218_v7_t2 slots_t2 -1.0
 x218_v7_t2 window_x218 1.0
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
