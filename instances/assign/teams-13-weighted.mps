NAME teams-13-weighted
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
 L window_x45
 L window_x46
 L window_x47
 L window_x48
 L window_x49
 L window_x50
 L window_x51
 L window_x52
 L window_x53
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
 L window_x104
 L window_x105
 L window_x106
 L window_x107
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.152749439728095
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.1334495108819995
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.2009629458551419
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.156328703302488
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.165057882520021
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 1.5825512412232348
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 1.1981825542128162
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v1_t0 obj 0.9921723332092441
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.9921723332092441
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.9921723332092441
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.9921723332092441
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.9921723332092441
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.9921723332092441
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.9921723332092441
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.9921723332092441
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 0.9921723332092441
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 0.9921723332092441
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v2_t0 obj 1.2520215443410263
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 1.2520215443410263
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 1.2520215443410263
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 1.2520215443410263
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 1.2520215443410263
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 1.2520215443410263
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 1.2520215443410263
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v2_t0 obj 1.2520215443410263
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x25_v2_t0 obj 1.2520215443410263
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x26_v3_t0 obj 1.1779712364376538
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 1.1779712364376538
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 1.1779712364376538
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 1.1779712364376538
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 1.1779712364376538
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v3_t0 obj 1.1779712364376538
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v3_t0 obj 1.1779712364376538
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x33_v3_t0 obj 1.1779712364376538
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x34_v3_t0 obj 1.1779712364376538
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x35_v3_t0 obj 1.1779712364376538
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x36_v4_t0 obj 1.8898298625451377
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v4_t0 obj 1.8898298625451377
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x38_v4_t0 obj 1.8898298625451377
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x39_v4_t0 obj 1.8898298625451377
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x40_v4_t0 obj 1.8898298625451377
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x41_v4_t0 obj 1.8898298625451377
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x42_v4_t0 obj 1.8898298625451377
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x43_v4_t0 obj 1.8898298625451377
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x44_v5_t0 obj 1.0799850293144835
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x45_v5_t0 obj 1.0799850293144835
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x46_v5_t0 obj 1.0799850293144835
 x46_v5_t0 one_v5 1.0
 x46_v5_t0 teammax_t0 1.0
 x46_v5_t0 teammin_t0 -1.0
 x46_v5_t0 slots_t0 -1.0
 x46_v5_t0 window_x46 1.0
 x47_v5_t0 obj 1.0799850293144835
 x47_v5_t0 one_v5 1.0
 x47_v5_t0 teammax_t0 1.0
 x47_v5_t0 teammin_t0 -1.0
 x47_v5_t0 slots_t0 -1.0
 x47_v5_t0 window_x47 1.0
 x48_v5_t0 obj 1.0799850293144835
 x48_v5_t0 one_v5 1.0
 x48_v5_t0 teammax_t0 1.0
 x48_v5_t0 teammin_t0 -1.0
 x48_v5_t0 slots_t0 -1.0
 x48_v5_t0 window_x48 1.0
 x49_v5_t0 obj 1.0799850293144835
 x49_v5_t0 one_v5 1.0
 x49_v5_t0 teammax_t0 1.0
 x49_v5_t0 teammin_t0 -1.0
 x49_v5_t0 slots_t0 -1.0
 x49_v5_t0 window_x49 1.0
 x50_v5_t0 obj 1.0799850293144835
 x50_v5_t0 one_v5 1.0
 x50_v5_t0 teammax_t0 1.0
 x50_v5_t0 teammin_t0 -1.0
 x50_v5_t0 slots_t0 -1.0
 x50_v5_t0 window_x50 1.0
 x51_v5_t0 obj 1.0742637440581915
 x51_v5_t0 one_v5 1.0
 x51_v5_t0 teammax_t0 1.0
 x51_v5_t0 teammin_t0 -1.0
 x51_v5_t0 slots_t0 -1.0
 x51_v5_t0 window_x51 1.0
 x52_v5_t0 obj 1.0799850293144835
 x52_v5_t0 one_v5 1.0
 x52_v5_t0 teammax_t0 1.0
 x52_v5_t0 teammin_t0 -1.0
 x52_v5_t0 slots_t0 -1.0
 x52_v5_t0 window_x52 1.0
 x53_v5_t0 obj 1.0799850293144835
 x53_v5_t0 one_v5 1.0
 x53_v5_t0 teammax_t0 1.0
 x53_v5_t0 teammin_t0 -1.0
 x53_v5_t0 slots_t0 -1.0
 x53_v5_t0 window_x53 1.0
 x54_v0_t1 obj 1.1067894154029942
 x54_v0_t1 one_v0 1.0
 x54_v0_t1 teammax_t1 1.0
 x54_v0_t1 teammin_t1 -1.0
 x54_v0_t1 slots_t1 -1.0
 x54_v0_t1 window_x54 1.0
 x55_v0_t1 obj 1.1103619936570053
 x55_v0_t1 one_v0 1.0
 x55_v0_t1 teammax_t1 1.0
 x55_v0_t1 teammin_t1 -1.0
 x55_v0_t1 slots_t1 -1.0
 x55_v0_t1 window_x55 1.0
 x56_v0_t1 obj 1.1016012582604962
 x56_v0_t1 one_v0 1.0
 x56_v0_t1 teammax_t1 1.0
 x56_v0_t1 teammin_t1 -1.0
 x56_v0_t1 slots_t1 -1.0
 x56_v0_t1 window_x56 1.0
 x57_v0_t1 obj 1.1078314655724815
 x57_v0_t1 one_v0 1.0
 x57_v0_t1 teammax_t1 1.0
 x57_v0_t1 teammin_t1 -1.0
 x57_v0_t1 slots_t1 -1.0
 x57_v0_t1 window_x57 1.0
 x58_v0_t1 obj 1.1112742733984582
 x58_v0_t1 one_v0 1.0
 x58_v0_t1 teammax_t1 1.0
 x58_v0_t1 teammin_t1 -1.0
 x58_v0_t1 slots_t1 -1.0
 x58_v0_t1 window_x58 1.0
 x59_v0_t1 obj 1.4282007906113026
 x59_v0_t1 one_v0 1.0
 x59_v0_t1 teammax_t1 1.0
 x59_v0_t1 teammin_t1 -1.0
 x59_v0_t1 slots_t1 -1.0
 x59_v0_t1 window_x59 1.0
 x60_v0_t1 obj 1.1121185628370382
 x60_v0_t1 one_v0 1.0
 x60_v0_t1 teammax_t1 1.0
 x60_v0_t1 teammin_t1 -1.0
 x60_v0_t1 slots_t1 -1.0
 x60_v0_t1 window_x60 1.0
 x61_v1_t1 obj 0.9992093910418197
 x61_v1_t1 one_v1 1.0
 x61_v1_t1 teammax_t1 1.0
 x61_v1_t1 teammin_t1 -1.0
 x61_v1_t1 slots_t1 -1.0
 x61_v1_t1 window_x61 1.0
 x62_v1_t1 obj 0.9992093910418197
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x63_v1_t1 obj 0.9992093910418197
 x63_v1_t1 one_v1 1.0
 x63_v1_t1 teammax_t1 1.0
 x63_v1_t1 teammin_t1 -1.0
 x63_v1_t1 slots_t1 -1.0
 x63_v1_t1 window_x63 1.0
 x64_v1_t1 obj 0.9992093910418197
 x64_v1_t1 one_v1 1.0
 x64_v1_t1 teammax_t1 1.0
 x64_v1_t1 teammin_t1 -1.0
 x64_v1_t1 slots_t1 -1.0
 x64_v1_t1 window_x64 1.0
 x65_v1_t1 obj 0.9992093910418197
 x65_v1_t1 one_v1 1.0
 x65_v1_t1 teammax_t1 1.0
 x65_v1_t1 teammin_t1 -1.0
 x65_v1_t1 slots_t1 -1.0
 x65_v1_t1 window_x65 1.0
 x66_v1_t1 obj 0.9992093910418197
 x66_v1_t1 one_v1 1.0
 x66_v1_t1 teammax_t1 1.0
 x66_v1_t1 teammin_t1 -1.0
 x66_v1_t1 slots_t1 -1.0
 x66_v1_t1 window_x66 1.0
 x67_v1_t1 obj 0.9992093910418197
 x67_v1_t1 one_v1 1.0
 x67_v1_t1 teammax_t1 1.0
 x67_v1_t1 teammin_t1 -1.0
 x67_v1_t1 slots_t1 -1.0
 x67_v1_t1 window_x67 1.0
 x68_v1_t1 obj 0.9992093910418197
 x68_v1_t1 one_v1 1.0
 x68_v1_t1 teammax_t1 1.0
 x68_v1_t1 teammin_t1 -1.0
 x68_v1_t1 slots_t1 -1.0
 x68_v1_t1 window_x68 1.0
 x69_v1_t1 obj 0.9992093910418197
 x69_v1_t1 one_v1 1.0
 x69_v1_t1 teammax_t1 1.0
 x69_v1_t1 teammin_t1 -1.0
 x69_v1_t1 slots_t1 -1.0
 x69_v1_t1 window_x69 1.0
 x70_v1_t1 obj 0.9992093910418197
 x70_v1_t1 one_v1 1.0
 x70_v1_t1 teammax_t1 1.0
 x70_v1_t1 teammin_t1 -1.0
 x70_v1_t1 slots_t1 -1.0
 x70_v1_t1 window_x70 1.0
 x71_v2_t1 obj 1.6431527987352128
 x71_v2_t1 one_v2 1.0
 x71_v2_t1 teammax_t1 1.0
 x71_v2_t1 teammin_t1 -1.0
 x71_v2_t1 slots_t1 -1.0
 x71_v2_t1 window_x71 1.0
 x72_v2_t1 obj 1.6431527987352128
 x72_v2_t1 one_v2 1.0
 x72_v2_t1 teammax_t1 1.0
 x72_v2_t1 teammin_t1 -1.0
 x72_v2_t1 slots_t1 -1.0
 x72_v2_t1 window_x72 1.0
 x73_v2_t1 obj 1.6431527987352128
 x73_v2_t1 one_v2 1.0
 x73_v2_t1 teammax_t1 1.0
 x73_v2_t1 teammin_t1 -1.0
 x73_v2_t1 slots_t1 -1.0
 x73_v2_t1 window_x73 1.0
 x74_v2_t1 obj 1.6431527987352128
 x74_v2_t1 one_v2 1.0
 x74_v2_t1 teammax_t1 1.0
 x74_v2_t1 teammin_t1 -1.0
 x74_v2_t1 slots_t1 -1.0
 x74_v2_t1 window_x74 1.0
 x75_v2_t1 obj 1.6431527987352128
 x75_v2_t1 one_v2 1.0
 x75_v2_t1 teammax_t1 1.0
 x75_v2_t1 teammin_t1 -1.0
 x75_v2_t1 slots_t1 -1.0
 x75_v2_t1 window_x75 1.0
 x76_v2_t1 obj 1.6431527987352128
 x76_v2_t1 one_v2 1.0
 x76_v2_t1 teammax_t1 1.0
 x76_v2_t1 teammin_t1 -1.0
 x76_v2_t1 slots_t1 -1.0
 x76_v2_t1 window_x76 1.0
 x77_v2_t1 obj 1.6431527987352128
 x77_v2_t1 one_v2 1.0
 x77_v2_t1 teammax_t1 1.0
 x77_v2_t1 teammin_t1 -1.0
 x77_v2_t1 slots_t1 -1.0
 x77_v2_t1 window_x77 1.0
 x78_v2_t1 obj 1.6431527987352128
 x78_v2_t1 one_v2 1.0
 x78_v2_t1 teammax_t1 1.0
 x78_v2_t1 teammin_t1 -1.0
 x78_v2_t1 slots_t1 -1.0
 x78_v2_t1 window_x78 1.0
 x79_v2_t1 obj 1.6431527987352128
 x79_v2_t1 one_v2 1.0
 x79_v2_t1 teammax_t1 1.0
 x79_v2_t1 teammin_t1 -1.0
 x79_v2_t1 slots_t1 -1.0
 x79_v2_t1 window_x79 1.0
 x80_v3_t1 obj 1.353138734838133
 x80_v3_t1 one_v3 1.0
 x80_v3_t1 teammax_t1 1.0
 x80_v3_t1 teammin_t1 -1.0
 x80_v3_t1 slots_t1 -1.0
 x80_v3_t1 window_x80 1.0
 x81_v3_t1 obj 1.353138734838133
 x81_v3_t1 one_v3 1.0
 x81_v3_t1 teammax_t1 1.0
 x81_v3_t1 teammin_t1 -1.0
 x81_v3_t1 slots_t1 -1.0
 x81_v3_t1 window_x81 1.0
 x82_v3_t1 obj 1.353138734838133
 x82_v3_t1 one_v3 1.0
 x82_v3_t1 teammax_t1 1.0
 x82_v3_t1 teammin_t1 -1.0
 x82_v3_t1 slots_t1 -1.0
 x82_v3_t1 window_x82 1.0
 x83_v3_t1 obj 1.353138734838133
 x83_v3_t1 one_v3 1.0
 x83_v3_t1 teammax_t1 1.0
 x83_v3_t1 teammin_t1 -1.0
 x83_v3_t1 slots_t1 -1.0
 x83_v3_t1 window_x83 1.0
 x84_v3_t1 obj 1.353138734838133
 x84_v3_t1 one_v3 1.0
 x84_v3_t1 teammax_t1 1.0
 x84_v3_t1 teammin_t1 -1.0
 x84_v3_t1 slots_t1 -1.0
 x84_v3_t1 window_x84 1.0
 x85_v3_t1 obj 1.353138734838133
 x85_v3_t1 one_v3 1.0
 x85_v3_t1 teammax_t1 1.0
 x85_v3_t1 teammin_t1 -1.0
 x85_v3_t1 slots_t1 -1.0
 x85_v3_t1 window_x85 1.0
 x86_v3_t1 obj 1.353138734838133
 x86_v3_t1 one_v3 1.0
 x86_v3_t1 teammax_t1 1.0
 x86_v3_t1 teammin_t1 -1.0
 x86_v3_t1 slots_t1 -1.0
 x86_v3_t1 window_x86 1.0
 x87_v3_t1 obj 1.353138734838133
 x87_v3_t1 one_v3 1.0
 x87_v3_t1 teammax_t1 1.0
 x87_v3_t1 teammin_t1 -1.0
 x87_v3_t1 slots_t1 -1.0
 x87_v3_t1 window_x87 1.0
 x88_v3_t1 obj 1.353138734838133
 x88_v3_t1 one_v3 1.0
 x88_v3_t1 teammax_t1 1.0
 x88_v3_t1 teammin_t1 -1.0
 x88_v3_t1 slots_t1 -1.0
 x88_v3_t1 window_x88 1.0
 x89_v3_t1 obj 1.353138734838133
 x89_v3_t1 one_v3 1.0
 x89_v3_t1 teammax_t1 1.0
 x89_v3_t1 teammin_t1 -1.0
 x89_v3_t1 slots_t1 -1.0
 x89_v3_t1 window_x89 1.0
 x90_v4_t1 obj 1.5795722505766845
 x90_v4_t1 one_v4 1.0
 x90_v4_t1 teammax_t1 1.0
 x90_v4_t1 teammin_t1 -1.0
 x90_v4_t1 slots_t1 -1.0
 x90_v4_t1 window_x90 1.0
 x91_v4_t1 obj 1.5795722505766845
 x91_v4_t1 one_v4 1.0
 x91_v4_t1 teammax_t1 1.0
 x91_v4_t1 teammin_t1 -1.0
 x91_v4_t1 slots_t1 -1.0
 x91_v4_t1 window_x91 1.0
 x92_v4_t1 obj 1.5795722505766845
 x92_v4_t1 one_v4 1.0
 x92_v4_t1 teammax_t1 1.0
 x92_v4_t1 teammin_t1 -1.0
 x92_v4_t1 slots_t1 -1.0
 x92_v4_t1 window_x92 1.0
 x93_v4_t1 obj 1.5795722505766845
 x93_v4_t1 one_v4 1.0
 x93_v4_t1 teammax_t1 1.0
 x93_v4_t1 teammin_t1 -1.0
 x93_v4_t1 slots_t1 -1.0
 x93_v4_t1 window_x93 1.0
 x94_v4_t1 obj 1.5795722505766845
 x94_v4_t1 one_v4 1.0
 x94_v4_t1 teammax_t1 1.0
 x94_v4_t1 teammin_t1 -1.0
 x94_v4_t1 slots_t1 -1.0
 x94_v4_t1 window_x94 1.0
 x95_v4_t1 obj 1.5795722505766845
 x95_v4_t1 one_v4 1.0
 x95_v4_t1 teammax_t1 1.0
 x95_v4_t1 teammin_t1 -1.0
 x95_v4_t1 slots_t1 -1.0
 x95_v4_t1 window_x95 1.0
 x96_v4_t1 obj 1.5795722505766845
 x96_v4_t1 one_v4 1.0
 x96_v4_t1 teammax_t1 1.0
 x96_v4_t1 teammin_t1 -1.0
 x96_v4_t1 slots_t1 -1.0
 x96_v4_t1 window_x96 1.0
 x97_v4_t1 obj 1.5795722505766845
 x97_v4_t1 one_v4 1.0
 x97_v4_t1 teammax_t1 1.0
 x97_v4_t1 teammin_t1 -1.0
 x97_v4_t1 slots_t1 -1.0
 x97_v4_t1 window_x97 1.0
 x98_v5_t1 obj 1.1457139228281306
 x98_v5_t1 one_v5 1.0
 x98_v5_t1 teammax_t1 1.0
 x98_v5_t1 teammin_t1 -1.0
 x98_v5_t1 slots_t1 -1.0
 x98_v5_t1 window_x98 1.0
 x99_v5_t1 obj 1.1457139228281306
 x99_v5_t1 one_v5 1.0
 x99_v5_t1 teammax_t1 1.0
 x99_v5_t1 teammin_t1 -1.0
 x99_v5_t1 slots_t1 -1.0
 x99_v5_t1 window_x99 1.0
 x100_v5_t1 obj 1.1457139228281306
 x100_v5_t1 one_v5 1.0
 x100_v5_t1 teammax_t1 1.0
 x100_v5_t1 teammin_t1 -1.0
 x100_v5_t1 slots_t1 -1.0
 x100_v5_t1 window_x100 1.0
 x101_v5_t1 obj 1.1457139228281306
 x101_v5_t1 one_v5 1.0
 x101_v5_t1 teammax_t1 1.0
 x101_v5_t1 teammin_t1 -1.0
 x101_v5_t1 slots_t1 -1.0
 x101_v5_t1 window_x101 1.0
 x102_v5_t1 obj 1.1457139228281306
 x102_v5_t1 one_v5 1.0
 x102_v5_t1 teammax_t1 1.0
 x102_v5_t1 teammin_t1 -1.0
 x102_v5_t1 slots_t1 -1.0
 x102_v5_t1 window_x102 1.0
 x103_v5_t1 obj 1.1457139228281306
 x103_v5_t1 one_v5 1.0
 x103_v5_t1 teammax_t1 1.0
 x103_v5_t1 teammin_t1 -1.0
 x103_v5_t1 slots_t1 -1.0
 x103_v5_t1 window_x103 1.0
 x104_v5_t1 obj 1.1457139228281306
 x104_v5_t1 one_v5 1.0
 x104_v5_t1 teammax_t1 1.0
 x104_v5_t1 teammin_t1 -1.0
 x104_v5_t1 slots_t1 -1.0
 x104_v5_t1 window_x104 1.0
 x105_v5_t1 obj 0.9923906160138705
 x105_v5_t1 one_v5 1.0
 x105_v5_t1 teammax_t1 1.0
 x105_v5_t1 teammin_t1 -1.0
 x105_v5_t1 slots_t1 -1.0
 x105_v5_t1 window_x105 1.0
 x106_v5_t1 obj 1.1457139228281306
 x106_v5_t1 one_v5 1.0
 x106_v5_t1 teammax_t1 1.0
 x106_v5_t1 teammin_t1 -1.0
 x106_v5_t1 slots_t1 -1.0
 x106_v5_t1 window_x106 1.0
 x107_v5_t1 obj 1.1457139228281306
 x107_v5_t1 one_v5 1.0
 x107_v5_t1 teammax_t1 1.0
 x107_v5_t1 teammin_t1 -1.0
 x107_v5_t1 slots_t1 -1.0
 x107_v5_t1 window_x107 1.0
 x108_v0_t0 obj 1.1710779490501024
 x108_v0_t0 one_v0 1.0
 x108_v0_t0 teammax_t0 1.0
 x108_v0_t0 teammin_t0 -1.0
 x108_v0_t0 slots_t0 -1.0
 x108_v0_t0 window_x108 1.0
 x109_v0_t0 obj 1.1710779490501024
 x109_v0_t0 one_v0 1.0
 x109_v0_t0 teammax_t0 1.0
 x109_v0_t0 teammin_t0 -1.0
 x109_v0_t0 slots_t0 -1.0
 x109_v0_t0 window_x109 1.0
 x110_v0_t0 obj 1.1710779490501024
 x110_v0_t0 one_v0 1.0
 x110_v0_t0 teammax_t0 1.0
 x110_v0_t0 teammin_t0 -1.0
 x110_v0_t0 slots_t0 -1.0
 x110_v0_t0 window_x110 1.0
 x111_v0_t0 obj 1.1710779490501024
 x111_v0_t0 one_v0 1.0
 x111_v0_t0 teammax_t0 1.0
 x111_v0_t0 teammin_t0 -1.0
 x111_v0_t0 slots_t0 -1.0
 x111_v0_t0 window_x111 1.0
 x112_v0_t0 obj 1.1722490148427356
 x112_v0_t0 one_v0 1.0
 x112_v0_t0 teammax_t0 1.0
 x112_v0_t0 teammin_t0 -1.0
 x112_v0_t0 slots_t0 -1.0
 x112_v0_t0 window_x112 1.0
 x113_v1_t0 obj 0.9921723332092441
 x113_v1_t0 one_v1 1.0
 x113_v1_t0 teammax_t0 1.0
 x113_v1_t0 teammin_t0 -1.0
 x113_v1_t0 slots_t0 -1.0
 x113_v1_t0 window_x113 1.0
 x114_v1_t0 obj 0.9921723332092441
 x114_v1_t0 one_v1 1.0
 x114_v1_t0 teammax_t0 1.0
 x114_v1_t0 teammin_t0 -1.0
 x114_v1_t0 slots_t0 -1.0
 x114_v1_t0 window_x114 1.0
 x115_v1_t0 obj 0.9921723332092441
 x115_v1_t0 one_v1 1.0
 x115_v1_t0 teammax_t0 1.0
 x115_v1_t0 teammin_t0 -1.0
 x115_v1_t0 slots_t0 -1.0
 x115_v1_t0 window_x115 1.0
 x116_v1_t0 obj 0.9921723332092441
 x116_v1_t0 one_v1 1.0
 x116_v1_t0 teammax_t0 1.0
 x116_v1_t0 teammin_t0 -1.0
 x116_v1_t0 slots_t0 -1.0
 x116_v1_t0 window_x116 1.0
 x117_v1_t0 obj 0.9921723332092441
 x117_v1_t0 one_v1 1.0
 x117_v1_t0 teammax_t0 1.0
 x117_v1_t0 teammin_t0 -1.0
 x117_v1_t0 slots_t0 -1.0
 x117_v1_t0 window_x117 1.0
 x118_v2_t0 obj 1.2520215443410263
 x118_v2_t0 one_v2 1.0
 x118_v2_t0 teammax_t0 1.0
 x118_v2_t0 teammin_t0 -1.0
 x118_v2_t0 slots_t0 -1.0
 x118_v2_t0 window_x118 1.0
 x119_v2_t0 obj 1.2520215443410263
 x119_v2_t0 one_v2 1.0
 x119_v2_t0 teammax_t0 1.0
 x119_v2_t0 teammin_t0 -1.0
 x119_v2_t0 slots_t0 -1.0
 x119_v2_t0 window_x119 1.0
 x120_v2_t0 obj 1.2520215443410263
 x120_v2_t0 one_v2 1.0
 x120_v2_t0 teammax_t0 1.0
 x120_v2_t0 teammin_t0 -1.0
 x120_v2_t0 slots_t0 -1.0
 x120_v2_t0 window_x120 1.0
 x121_v2_t0 obj 1.2520215443410263
 x121_v2_t0 one_v2 1.0
 x121_v2_t0 teammax_t0 1.0
 x121_v2_t0 teammin_t0 -1.0
 x121_v2_t0 slots_t0 -1.0
 x121_v2_t0 window_x121 1.0
 x122_v2_t0 obj 1.2520215443410263
 x122_v2_t0 one_v2 1.0
 x122_v2_t0 teammax_t0 1.0
 x122_v2_t0 teammin_t0 -1.0
 x122_v2_t0 slots_t0 -1.0
 x122_v2_t0 window_x122 1.0
 x123_v3_t0 obj 1.1779712364376538
 x123_v3_t0 one_v3 1.0
 x123_v3_t0 teammax_t0 1.0
 x123_v3_t0 teammin_t0 -1.0
 x123_v3_t0 slots_t0 -1.0
 x123_v3_t0 window_x123 1.0
 x124_v3_t0 obj 1.1779712364376538
 x124_v3_t0 one_v3 1.0
 x124_v3_t0 teammax_t0 1.0
 x124_v3_t0 teammin_t0 -1.0
 x124_v3_t0 slots_t0 -1.0
 x124_v3_t0 window_x124 1.0
 x125_v3_t0 obj 1.1779712364376538
 x125_v3_t0 one_v3 1.0
 x125_v3_t0 teammax_t0 1.0
 x125_v3_t0 teammin_t0 -1.0
 x125_v3_t0 slots_t0 -1.0
 x125_v3_t0 window_x125 1.0
 x126_v3_t0 obj 1.1779712364376538
 x126_v3_t0 one_v3 1.0
 x126_v3_t0 teammax_t0 1.0
 x126_v3_t0 teammin_t0 -1.0
 x126_v3_t0 slots_t0 -1.0
 x126_v3_t0 window_x126 1.0
 x127_v3_t0 obj 1.1779712364376538
 x127_v3_t0 one_v3 1.0
 x127_v3_t0 teammax_t0 1.0
 x127_v3_t0 teammin_t0 -1.0
 x127_v3_t0 slots_t0 -1.0
 x127_v3_t0 window_x127 1.0
 x128_v4_t0 obj 1.8898298625451377
 x128_v4_t0 one_v4 1.0
 x128_v4_t0 teammax_t0 1.0
 x128_v4_t0 teammin_t0 -1.0
 x128_v4_t0 slots_t0 -1.0
 x128_v4_t0 window_x128 1.0
 x129_v4_t0 obj 1.8898298625451377
 x129_v4_t0 one_v4 1.0
 x129_v4_t0 teammax_t0 1.0
 x129_v4_t0 teammin_t0 -1.0
 x129_v4_t0 slots_t0 -1.0
 x129_v4_t0 window_x129 1.0
 x130_v4_t0 obj 1.8898298625451377
 x130_v4_t0 one_v4 1.0
 x130_v4_t0 teammax_t0 1.0
 x130_v4_t0 teammin_t0 -1.0
 x130_v4_t0 slots_t0 -1.0
 x130_v4_t0 window_x130 1.0
 x131_v4_t0 obj 1.8898298625451377
 x131_v4_t0 one_v4 1.0
 x131_v4_t0 teammax_t0 1.0
 x131_v4_t0 teammin_t0 -1.0
 x131_v4_t0 slots_t0 -1.0
 x131_v4_t0 window_x131 1.0
 x132_v4_t0 obj 1.8898298625451377
 x132_v4_t0 one_v4 1.0
 x132_v4_t0 teammax_t0 1.0
 x132_v4_t0 teammin_t0 -1.0
 x132_v4_t0 slots_t0 -1.0
 x132_v4_t0 window_x132 1.0
 x133_v5_t0 obj 1.0799850293144835
 x133_v5_t0 one_v5 1.0
 x133_v5_t0 teammax_t0 1.0
 x133_v5_t0 teammin_t0 -1.0
 x133_v5_t0 slots_t0 -1.0
 x133_v5_t0 window_x133 1.0
 x134_v5_t0 obj 1.0799850293144835
 x134_v5_t0 one_v5 1.0
 x134_v5_t0 teammax_t0 1.0
 x134_v5_t0 teammin_t0 -1.0
 x134_v5_t0 slots_t0 -1.0
 x134_v5_t0 window_x134 1.0
 x135_v5_t0 obj 1.0799850293144835
 x135_v5_t0 one_v5 1.0
 x135_v5_t0 teammax_t0 1.0
 x135_v5_t0 teammin_t0 -1.0
 x135_v5_t0 slots_t0 -1.0
 x135_v5_t0 window_x135 1.0
 x136_v5_t0 obj 1.0799850293144835
 x136_v5_t0 one_v5 1.0
 x136_v5_t0 teammax_t0 1.0
 x136_v5_t0 teammin_t0 -1.0
 x136_v5_t0 slots_t0 -1.0
 x136_v5_t0 window_x136 1.0
 x137_v5_t0 obj 1.0799850293144835
 x137_v5_t0 one_v5 1.0
 x137_v5_t0 teammax_t0 1.0
 x137_v5_t0 teammin_t0 -1.0
 x137_v5_t0 slots_t0 -1.0
 x137_v5_t0 window_x137 1.0
 x138_v0_t1 obj 1.4282007906113026
 x138_v0_t1 one_v0 1.0
 x138_v0_t1 teammax_t1 1.0
 x138_v0_t1 teammin_t1 -1.0
 x138_v0_t1 slots_t1 -1.0
 x138_v0_t1 window_x138 1.0
 x139_v0_t1 obj 1.1131994635960434
 x139_v0_t1 one_v0 1.0
 x139_v0_t1 teammax_t1 1.0
 x139_v0_t1 teammin_t1 -1.0
 x139_v0_t1 slots_t1 -1.0
 x139_v0_t1 window_x139 1.0
 x140_v0_t1 obj 1.1131994635960434
 x140_v0_t1 one_v0 1.0
 x140_v0_t1 teammax_t1 1.0
 x140_v0_t1 teammin_t1 -1.0
 x140_v0_t1 slots_t1 -1.0
 x140_v0_t1 window_x140 1.0
 x141_v0_t1 obj 1.1131994635960434
 x141_v0_t1 one_v0 1.0
 x141_v0_t1 teammax_t1 1.0
 x141_v0_t1 teammin_t1 -1.0
 x141_v0_t1 slots_t1 -1.0
 x141_v0_t1 window_x141 1.0
 x142_v0_t1 obj 1.1131994635960434
 x142_v0_t1 one_v0 1.0
 x142_v0_t1 teammax_t1 1.0
 x142_v0_t1 teammin_t1 -1.0
 x142_v0_t1 slots_t1 -1.0
 x142_v0_t1 window_x142 1.0
 x143_v1_t1 obj 0.9992093910418197
 x143_v1_t1 one_v1 1.0
 x143_v1_t1 teammax_t1 1.0
 x143_v1_t1 teammin_t1 -1.0
 x143_v1_t1 slots_t1 -1.0
 x143_v1_t1 window_x143 1.0
 x144_v1_t1 obj 0.9992093910418197
 x144_v1_t1 one_v1 1.0
 x144_v1_t1 teammax_t1 1.0
 x144_v1_t1 teammin_t1 -1.0
 x144_v1_t1 slots_t1 -1.0
 x144_v1_t1 window_x144 1.0
 x145_v1_t1 obj 0.9992093910418197
 x145_v1_t1 one_v1 1.0
 x145_v1_t1 teammax_t1 1.0
 x145_v1_t1 teammin_t1 -1.0
 x145_v1_t1 slots_t1 -1.0
 x145_v1_t1 window_x145 1.0
 x146_v1_t1 obj 0.9992093910418197
 x146_v1_t1 one_v1 1.0
 x146_v1_t1 teammax_t1 1.0
 x146_v1_t1 teammin_t1 -1.0
 x146_v1_t1 slots_t1 -1.0
 x146_v1_t1 window_x146 1.0
 x147_v1_t1 obj 0.9992093910418197
 x147_v1_t1 one_v1 1.0
 x147_v1_t1 teammax_t1 1.0
 x147_v1_t1 teammin_t1 -1.0
 x147_v1_t1 slots_t1 -1.0
 x147_v1_t1 window_x147 1.0
 x148_v2_t1 obj 1.6431527987352128
 x148_v2_t1 one_v2 1.0
 x148_v2_t1 teammax_t1 1.0
 x148_v2_t1 teammin_t1 -1.0
 x148_v2_t1 slots_t1 -1.0
 x148_v2_t1 window_x148 1.0
 x149_v2_t1 obj 1.6431527987352128
 x149_v2_t1 one_v2 1.0
 x149_v2_t1 teammax_t1 1.0
 x149_v2_t1 teammin_t1 -1.0
 x149_v2_t1 slots_t1 -1.0
 x149_v2_t1 window_x149 1.0
 x150_v2_t1 obj 1.6431527987352128
 x150_v2_t1 one_v2 1.0
 x150_v2_t1 teammax_t1 1.0
 x150_v2_t1 teammin_t1 -1.0
 x150_v2_t1 slots_t1 -1.0
 x150_v2_t1 window_x150 1.0
 x151_v2_t1 obj 1.6431527987352128
 x151_v2_t1 one_v2 1.0
 x151_v2_t1 teammax_t1 1.0
 x151_v2_t1 teammin_t1 -1.0
 x151_v2_t1 slots_t1 -1.0
 x151_v2_t1 window_x151 1.0
 x152_v2_t1 obj 1.6431527987352128
 x152_v2_t1 one_v2 1.0
 x152_v2_t1 teammax_t1 1.0
 x152_v2_t1 teammin_t1 -1.0
 x152_v2_t1 slots_t1 -1.0
 x152_v2_t1 window_x152 1.0
 x153_v3_t1 obj 1.353138734838133
 x153_v3_t1 one_v3 1.0
 x153_v3_t1 teammax_t1 1.0
 x153_v3_t1 teammin_t1 -1.0
 x153_v3_t1 slots_t1 -1.0
 x153_v3_t1 window_x153 1.0
 x154_v3_t1 obj 1.353138734838133
 x154_v3_t1 one_v3 1.0
 x154_v3_t1 teammax_t1 1.0
 x154_v3_t1 teammin_t1 -1.0
 x154_v3_t1 slots_t1 -1.0
 x154_v3_t1 window_x154 1.0
 x155_v3_t1 obj 1.353138734838133
 x155_v3_t1 one_v3 1.0
 x155_v3_t1 teammax_t1 1.0
 x155_v3_t1 teammin_t1 -1.0
 x155_v3_t1 slots_t1 -1.0
 x155_v3_t1 window_x155 1.0
 x156_v3_t1 obj 1.353138734838133
 x156_v3_t1 one_v3 1.0
 x156_v3_t1 teammax_t1 1.0
 x156_v3_t1 teammin_t1 -1.0
 x156_v3_t1 slots_t1 -1.0
 x156_v3_t1 window_x156 1.0
 x157_v3_t1 obj 1.353138734838133
 x157_v3_t1 one_v3 1.0
 x157_v3_t1 teammax_t1 1.0
 x157_v3_t1 teammin_t1 -1.0
 x157_v3_t1 slots_t1 -1.0
 x157_v3_t1 window_x157 1.0
 x158_v4_t1 obj 1.5795722505766845
 x158_v4_t1 one_v4 1.0
 x158_v4_t1 teammax_t1 1.0
 x158_v4_t1 teammin_t1 -1.0
 x158_v4_t1 slots_t1 -1.0
 x158_v4_t1 window_x158 1.0
 x159_v4_t1 obj 1.5795722505766845
 x159_v4_t1 one_v4 1.0
 x159_v4_t1 teammax_t1 1.0
 x159_v4_t1 teammin_t1 -1.0
 x159_v4_t1 slots_t1 -1.0
 x159_v4_t1 window_x159 1.0
 x160_v4_t1 obj 1.5795722505766845
 x160_v4_t1 one_v4 1.0
 x160_v4_t1 teammax_t1 1.0
 x160_v4_t1 teammin_t1 -1.0
 x160_v4_t1 slots_t1 -1.0
 x160_v4_t1 window_x160 1.0
 x161_v4_t1 obj 1.5795722505766845
 x161_v4_t1 one_v4 1.0
 x161_v4_t1 teammax_t1 1.0
 x161_v4_t1 teammin_t1 -1.0
 x161_v4_t1 slots_t1 -1.0
 x161_v4_t1 window_x161 1.0
 x162_v4_t1 obj 1.5795722505766845
 x162_v4_t1 one_v4 1.0
 x162_v4_t1 teammax_t1 1.0
 x162_v4_t1 teammin_t1 -1.0
 x162_v4_t1 slots_t1 -1.0
 x162_v4_t1 window_x162 1.0
 x163_v5_t1 obj 1.1457139228281306
 x163_v5_t1 one_v5 1.0
 x163_v5_t1 teammax_t1 1.0
 x163_v5_t1 teammin_t1 -1.0
 x163_v5_t1 slots_t1 -1.0
 x163_v5_t1 window_x163 1.0
 x164_v5_t1 obj 1.1457139228281306
 x164_v5_t1 one_v5 1.0
 x164_v5_t1 teammax_t1 1.0
 x164_v5_t1 teammin_t1 -1.0
 x164_v5_t1 slots_t1 -1.0
 x164_v5_t1 window_x164 1.0
 x165_v5_t1 obj 1.1457139228281306
 x165_v5_t1 one_v5 1.0
 x165_v5_t1 teammax_t1 1.0
 x165_v5_t1 teammin_t1 -1.0
 x165_v5_t1 slots_t1 -1.0
 x165_v5_t1 window_x165 1.0
 x166_v5_t1 obj 1.1457139228281306
 x166_v5_t1 one_v5 1.0
 x166_v5_t1 teammax_t1 1.0
 x166_v5_t1 teammin_t1 -1.0
 x166_v5_t1 slots_t1 -1.0
 x166_v5_t1 window_x166 1.0
 x167_v5_t1 obj 1.1457139228281306
 x167_v5_t1 one_v5 1.0
 x167_v5_t1 teammax_t1 1.0
 x167_v5_t1 teammin_t1 -1.0
 x167_v5_t1 slots_t1 -1.0
 x167_v5_t1 window_x167 1.0
 y0 obj -5.0
 y0 teammax_t0 -2.0
 y0 teammin_t0 2.0
 y0 tot_t0 -1.0
 y1 obj -5.0
 y1 teammax_t1 -3.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t0_1 obj -1.0
 z_t0_1 slots_t0 1.0
 z_t0_2 obj -0.5
 z_t0_2 slots_t0 1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x104 -1.0
 tot_t1_0 window_x105 -1.0
 tot_t1_0 window_x106 -1.0
 tot_t1_0 window_x107 -1.0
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
 BV bnd x15_v1_t0
 BV bnd x16_v1_t0
 BV bnd x17_v2_t0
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
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v4_t0
 BV bnd x37_v4_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v4_t0
 BV bnd x41_v4_t0
 BV bnd x42_v4_t0
 BV bnd x43_v4_t0
 BV bnd x44_v5_t0
 BV bnd x45_v5_t0
 BV bnd x46_v5_t0
 BV bnd x47_v5_t0
 BV bnd x48_v5_t0
 BV bnd x49_v5_t0
 BV bnd x50_v5_t0
 BV bnd x51_v5_t0
 BV bnd x52_v5_t0
 BV bnd x53_v5_t0
 BV bnd x54_v0_t1
 BV bnd x55_v0_t1
 BV bnd x56_v0_t1
 BV bnd x57_v0_t1
 BV bnd x58_v0_t1
 BV bnd x59_v0_t1
 BV bnd x60_v0_t1
 BV bnd x61_v1_t1
 BV bnd x62_v1_t1
 BV bnd x63_v1_t1
 BV bnd x64_v1_t1
 BV bnd x65_v1_t1
 BV bnd x66_v1_t1
 BV bnd x67_v1_t1
 BV bnd x68_v1_t1
 BV bnd x69_v1_t1
 BV bnd x70_v1_t1
 BV bnd x71_v2_t1
 BV bnd x72_v2_t1
 BV bnd x73_v2_t1
 BV bnd x74_v2_t1
 BV bnd x75_v2_t1
 BV bnd x76_v2_t1
 BV bnd x77_v2_t1
 BV bnd x78_v2_t1
 BV bnd x79_v2_t1
 BV bnd x80_v3_t1
 BV bnd x81_v3_t1
 BV bnd x82_v3_t1
 BV bnd x83_v3_t1
 BV bnd x84_v3_t1
 BV bnd x85_v3_t1
 BV bnd x86_v3_t1
 BV bnd x87_v3_t1
 BV bnd x88_v3_t1
 BV bnd x89_v3_t1
 BV bnd x90_v4_t1
 BV bnd x91_v4_t1
 BV bnd x92_v4_t1
 BV bnd x93_v4_t1
 BV bnd x94_v4_t1
 BV bnd x95_v4_t1
 BV bnd x96_v4_t1
 BV bnd x97_v4_t1
 BV bnd x98_v5_t1
 BV bnd x99_v5_t1
 BV bnd x100_v5_t1
 BV bnd x101_v5_t1
 BV bnd x102_v5_t1
 BV bnd x103_v5_t1
 BV bnd x104_v5_t1
 BV bnd x105_v5_t1
 BV bnd x106_v5_t1
 BV bnd x107_v5_t1
 BV bnd x108_v0_t0
 BV bnd x109_v0_t0
 BV bnd x110_v0_t0
 BV bnd x111_v0_t0
 BV bnd x112_v0_t0
 BV bnd x113_v1_t0
 BV bnd x114_v1_t0
 BV bnd x115_v1_t0
 BV bnd x116_v1_t0
 BV bnd x117_v1_t0
 BV bnd x118_v2_t0
 BV bnd x119_v2_t0
 BV bnd x120_v2_t0
 BV bnd x121_v2_t0
 BV bnd x122_v2_t0
 BV bnd x123_v3_t0
 BV bnd x124_v3_t0
 BV bnd x125_v3_t0
 BV bnd x126_v3_t0
 BV bnd x127_v3_t0
 BV bnd x128_v4_t0
 BV bnd x129_v4_t0
 BV bnd x130_v4_t0
 BV bnd x131_v4_t0
 BV bnd x132_v4_t0
 BV bnd x133_v5_t0
 BV bnd x134_v5_t0
 BV bnd x135_v5_t0
 BV bnd x136_v5_t0
 BV bnd x137_v5_t0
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
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 BV bnd tot_t1_0
ENDATA
