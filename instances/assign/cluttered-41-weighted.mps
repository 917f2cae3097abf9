NAME cluttered-41-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.769320623529506
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.6998335492551662
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.8644588969465106
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.8153534843576873
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.7857618728815728
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.768248900392813
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.7766056642389794
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.7937345258576187
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v0_t0 obj 0.8543972262163931
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x9_v1_t0 obj 0.783148789427047
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.7800984952430483
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.7440586210880374
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.7440759219143743
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.7440275084840733
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.786367327163664
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 0.7866469405587737
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 0.7860058148192155
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v1_t0 obj 0.7886305502719645
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x18_v2_t0 obj 0.9579328652689233
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 1.037597064666729
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 1.0198199684163336
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 1.613025393112609
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 0.9647313936480071
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 1.0375891728010385
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v2_t0 obj 0.9815385147191633
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x25_v2_t0 obj 0.9542545539933514
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x26_v3_t0 obj 0.8866346539802358
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.8866346539802358
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.8866346539802358
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.8866346539802358
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 0.8866346539802358
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v3_t0 obj 0.8866346539802358
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v3_t0 obj 0.8866346539802358
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x33_v3_t0 obj 0.9395947697705274
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x34_v4_t0 obj 0.5893081482971401
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x35_v4_t0 obj 0.5354020782672654
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v4_t0 obj 0.7077541140618677
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v4_t0 obj 0.6406099443243556
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x38_v4_t0 obj 0.6229937375979326
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x39_v4_t0 obj 0.624117309935615
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x40_v4_t0 obj 0.5772257002638876
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x41_v4_t0 obj 0.5747014776724926
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x42_v4_t0 obj 0.5816505231954363
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x43_v4_t0 obj 0.6031794865073735
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x44_v4_t0 obj 0.6533173942056267
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x45_v5_t0 obj 1.0681880102820351
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x46_v5_t0 obj 1.0817733275732213
 x46_v5_t0 one_v5 1.0
 x46_v5_t0 teammax_t0 1.0
 x46_v5_t0 teammin_t0 -1.0
 x46_v5_t0 slots_t0 -1.0
 x46_v5_t0 window_x46 1.0
 x47_v5_t0 obj 1.1356672459715584
 x47_v5_t0 one_v5 1.0
 x47_v5_t0 teammax_t0 1.0
 x47_v5_t0 teammin_t0 -1.0
 x47_v5_t0 slots_t0 -1.0
 x47_v5_t0 window_x47 1.0
 x48_v5_t0 obj 1.2543873821754061
 x48_v5_t0 one_v5 1.0
 x48_v5_t0 teammax_t0 1.0
 x48_v5_t0 teammin_t0 -1.0
 x48_v5_t0 slots_t0 -1.0
 x48_v5_t0 window_x48 1.0
 x49_v5_t0 obj 1.1531921312515094
 x49_v5_t0 one_v5 1.0
 x49_v5_t0 teammax_t0 1.0
 x49_v5_t0 teammin_t0 -1.0
 x49_v5_t0 slots_t0 -1.0
 x49_v5_t0 window_x49 1.0
 x50_v5_t0 obj 1.1045133742895383
 x50_v5_t0 one_v5 1.0
 x50_v5_t0 teammax_t0 1.0
 x50_v5_t0 teammin_t0 -1.0
 x50_v5_t0 slots_t0 -1.0
 x50_v5_t0 window_x50 1.0
 x51_v5_t0 obj 1.0820646251447559
 x51_v5_t0 one_v5 1.0
 x51_v5_t0 teammax_t0 1.0
 x51_v5_t0 teammin_t0 -1.0
 x51_v5_t0 slots_t0 -1.0
 x51_v5_t0 window_x51 1.0
 x52_v5_t0 obj 1.06431850986597
 x52_v5_t0 one_v5 1.0
 x52_v5_t0 teammax_t0 1.0
 x52_v5_t0 teammin_t0 -1.0
 x52_v5_t0 slots_t0 -1.0
 x52_v5_t0 window_x52 1.0
 x53_v5_t0 obj 1.0722504633356555
 x53_v5_t0 one_v5 1.0
 x53_v5_t0 teammax_t0 1.0
 x53_v5_t0 teammin_t0 -1.0
 x53_v5_t0 slots_t0 -1.0
 x53_v5_t0 window_x53 1.0
 x54_v5_t0 obj 1.0983124168625067
 x54_v5_t0 one_v5 1.0
 x54_v5_t0 teammax_t0 1.0
 x54_v5_t0 teammin_t0 -1.0
 x54_v5_t0 slots_t0 -1.0
 x54_v5_t0 window_x54 1.0
 x55_v6_t0 obj 1.0688792902638318
 x55_v6_t0 one_v6 1.0
 x55_v6_t0 teammax_t0 1.0
 x55_v6_t0 teammin_t0 -1.0
 x55_v6_t0 slots_t0 -1.0
 x55_v6_t0 window_x55 1.0
 x56_v6_t0 obj 1.0595385916016506
 x56_v6_t0 one_v6 1.0
 x56_v6_t0 teammax_t0 1.0
 x56_v6_t0 teammin_t0 -1.0
 x56_v6_t0 slots_t0 -1.0
 x56_v6_t0 window_x56 1.0
 x57_v6_t0 obj 0.9857087289236375
 x57_v6_t0 one_v6 1.0
 x57_v6_t0 teammax_t0 1.0
 x57_v6_t0 teammin_t0 -1.0
 x57_v6_t0 slots_t0 -1.0
 x57_v6_t0 window_x57 1.0
 x58_v6_t0 obj 0.9625754527545084
 x58_v6_t0 one_v6 1.0
 x58_v6_t0 teammax_t0 1.0
 x58_v6_t0 teammin_t0 -1.0
 x58_v6_t0 slots_t0 -1.0
 x58_v6_t0 window_x58 1.0
 x59_v6_t0 obj 0.9687546643576155
 x59_v6_t0 one_v6 1.0
 x59_v6_t0 teammax_t0 1.0
 x59_v6_t0 teammin_t0 -1.0
 x59_v6_t0 slots_t0 -1.0
 x59_v6_t0 window_x59 1.0
 x60_v6_t0 obj 1.1223686189927276
 x60_v6_t0 one_v6 1.0
 x60_v6_t0 teammax_t0 1.0
 x60_v6_t0 teammin_t0 -1.0
 x60_v6_t0 slots_t0 -1.0
 x60_v6_t0 window_x60 1.0
 x61_v6_t0 obj 1.0624311509003925
 x61_v6_t0 one_v6 1.0
 x61_v6_t0 teammax_t0 1.0
 x61_v6_t0 teammin_t0 -1.0
 x61_v6_t0 slots_t0 -1.0
 x61_v6_t0 window_x61 1.0
 x62_v6_t0 obj 1.0649110458085518
 x62_v6_t0 one_v6 1.0
 x62_v6_t0 teammax_t0 1.0
 x62_v6_t0 teammin_t0 -1.0
 x62_v6_t0 slots_t0 -1.0
 x62_v6_t0 window_x62 1.0
 x63_v6_t0 obj 1.0825148348671028
 x63_v6_t0 one_v6 1.0
 x63_v6_t0 teammax_t0 1.0
 x63_v6_t0 teammin_t0 -1.0
 x63_v6_t0 slots_t0 -1.0
 x63_v6_t0 window_x63 1.0
 x64_v6_t0 obj 1.1298256012669228
 x64_v6_t0 one_v6 1.0
 x64_v6_t0 teammax_t0 1.0
 x64_v6_t0 teammin_t0 -1.0
 x64_v6_t0 slots_t0 -1.0
 x64_v6_t0 window_x64 1.0
 x65_v7_t0 obj 0.8044979262788835
 x65_v7_t0 one_v7 1.0
 x65_v7_t0 teammax_t0 1.0
 x65_v7_t0 teammin_t0 -1.0
 x65_v7_t0 slots_t0 -1.0
 x65_v7_t0 window_x65 1.0
 x66_v7_t0 obj 0.7337683684469544
 x66_v7_t0 one_v7 1.0
 x66_v7_t0 teammax_t0 1.0
 x66_v7_t0 teammin_t0 -1.0
 x66_v7_t0 slots_t0 -1.0
 x66_v7_t0 window_x66 1.0
 x67_v7_t0 obj 0.9974759912543111
 x67_v7_t0 one_v7 1.0
 x67_v7_t0 teammax_t0 1.0
 x67_v7_t0 teammin_t0 -1.0
 x67_v7_t0 slots_t0 -1.0
 x67_v7_t0 window_x67 1.0
 x68_v7_t0 obj 0.8745904127935201
 x68_v7_t0 one_v7 1.0
 x68_v7_t0 teammax_t0 1.0
 x68_v7_t0 teammin_t0 -1.0
 x68_v7_t0 slots_t0 -1.0
 x68_v7_t0 window_x68 1.0
 x69_v7_t0 obj 0.8160693209782537
 x69_v7_t0 one_v7 1.0
 x69_v7_t0 teammax_t0 1.0
 x69_v7_t0 teammin_t0 -1.0
 x69_v7_t0 slots_t0 -1.0
 x69_v7_t0 window_x69 1.0
 x70_v7_t0 obj 0.803815074988233
 x70_v7_t0 one_v7 1.0
 x70_v7_t0 teammax_t0 1.0
 x70_v7_t0 teammin_t0 -1.0
 x70_v7_t0 slots_t0 -1.0
 x70_v7_t0 window_x70 1.0
 x71_v7_t0 obj 0.8144575692913836
 x71_v7_t0 one_v7 1.0
 x71_v7_t0 teammax_t0 1.0
 x71_v7_t0 teammin_t0 -1.0
 x71_v7_t0 slots_t0 -1.0
 x71_v7_t0 window_x71 1.0
 x72_v7_t0 obj 0.8370791988395685
 x72_v7_t0 one_v7 1.0
 x72_v7_t0 teammax_t0 1.0
 x72_v7_t0 teammin_t0 -1.0
 x72_v7_t0 slots_t0 -1.0
 x72_v7_t0 window_x72 1.0
 x73_v7_t0 obj 0.8829811977625597
 x73_v7_t0 one_v7 1.0
 x73_v7_t0 teammax_t0 1.0
 x73_v7_t0 teammin_t0 -1.0
 x73_v7_t0 slots_t0 -1.0
 x73_v7_t0 window_x73 1.0
 x74_v0_t1 obj 0.8219688309431755
 x74_v0_t1 one_v0 1.0
 x74_v0_t1 teammax_t1 1.0
 x74_v0_t1 teammin_t1 -1.0
 x74_v0_t1 slots_t1 -1.0
 x74_v0_t1 window_x74 1.0
 x75_v0_t1 obj 0.8300270403461936
 x75_v0_t1 one_v0 1.0
 x75_v0_t1 teammax_t1 1.0
 x75_v0_t1 teammin_t1 -1.0
 x75_v0_t1 slots_t1 -1.0
 x75_v0_t1 window_x75 1.0
 x76_v0_t1 obj 0.8952749848800381
 x76_v0_t1 one_v0 1.0
 x76_v0_t1 teammax_t1 1.0
 x76_v0_t1 teammin_t1 -1.0
 x76_v0_t1 slots_t1 -1.0
 x76_v0_t1 window_x76 1.0
 x77_v0_t1 obj 0.8563865681528228
 x77_v0_t1 one_v0 1.0
 x77_v0_t1 teammax_t1 1.0
 x77_v0_t1 teammin_t1 -1.0
 x77_v0_t1 slots_t1 -1.0
 x77_v0_t1 window_x77 1.0
 x78_v0_t1 obj 0.8333045389991032
 x78_v0_t1 one_v0 1.0
 x78_v0_t1 teammax_t1 1.0
 x78_v0_t1 teammin_t1 -1.0
 x78_v0_t1 slots_t1 -1.0
 x78_v0_t1 window_x78 1.0
 x79_v0_t1 obj 0.8263342613311169
 x79_v0_t1 one_v0 1.0
 x79_v0_t1 teammax_t1 1.0
 x79_v0_t1 teammin_t1 -1.0
 x79_v0_t1 slots_t1 -1.0
 x79_v0_t1 window_x79 1.0
 x80_v0_t1 obj 0.8387248344826057
 x80_v0_t1 one_v0 1.0
 x80_v0_t1 teammax_t1 1.0
 x80_v0_t1 teammin_t1 -1.0
 x80_v0_t1 slots_t1 -1.0
 x80_v0_t1 window_x80 1.0
 x81_v0_t1 obj 0.8672550133433161
 x81_v0_t1 one_v0 1.0
 x81_v0_t1 teammax_t1 1.0
 x81_v0_t1 teammin_t1 -1.0
 x81_v0_t1 slots_t1 -1.0
 x81_v0_t1 window_x81 1.0
 x82_v1_t1 obj 0.8668257604508207
 x82_v1_t1 one_v1 1.0
 x82_v1_t1 teammax_t1 1.0
 x82_v1_t1 teammin_t1 -1.0
 x82_v1_t1 slots_t1 -1.0
 x82_v1_t1 window_x82 1.0
 x83_v1_t1 obj 1.2805427250957035
 x83_v1_t1 one_v1 1.0
 x83_v1_t1 teammax_t1 1.0
 x83_v1_t1 teammin_t1 -1.0
 x83_v1_t1 slots_t1 -1.0
 x83_v1_t1 window_x83 1.0
 x84_v1_t1 obj 1.0613376976445266
 x84_v1_t1 one_v1 1.0
 x84_v1_t1 teammax_t1 1.0
 x84_v1_t1 teammin_t1 -1.0
 x84_v1_t1 slots_t1 -1.0
 x84_v1_t1 window_x84 1.0
 x85_v1_t1 obj 1.0590094891747501
 x85_v1_t1 one_v1 1.0
 x85_v1_t1 teammax_t1 1.0
 x85_v1_t1 teammin_t1 -1.0
 x85_v1_t1 slots_t1 -1.0
 x85_v1_t1 window_x85 1.0
 x86_v1_t1 obj 1.0716223064108146
 x86_v1_t1 one_v1 1.0
 x86_v1_t1 teammax_t1 1.0
 x86_v1_t1 teammin_t1 -1.0
 x86_v1_t1 slots_t1 -1.0
 x86_v1_t1 window_x86 1.0
 x87_v1_t1 obj 1.0531728061534924
 x87_v1_t1 one_v1 1.0
 x87_v1_t1 teammax_t1 1.0
 x87_v1_t1 teammin_t1 -1.0
 x87_v1_t1 slots_t1 -1.0
 x87_v1_t1 window_x87 1.0
 x88_v1_t1 obj 0.8665902259003735
 x88_v1_t1 one_v1 1.0
 x88_v1_t1 teammax_t1 1.0
 x88_v1_t1 teammin_t1 -1.0
 x88_v1_t1 slots_t1 -1.0
 x88_v1_t1 window_x88 1.0
 x89_v1_t1 obj 1.0362828608008314
 x89_v1_t1 one_v1 1.0
 x89_v1_t1 teammax_t1 1.0
 x89_v1_t1 teammin_t1 -1.0
 x89_v1_t1 slots_t1 -1.0
 x89_v1_t1 window_x89 1.0
 x90_v1_t1 obj 1.0536419849392693
 x90_v1_t1 one_v1 1.0
 x90_v1_t1 teammax_t1 1.0
 x90_v1_t1 teammin_t1 -1.0
 x90_v1_t1 slots_t1 -1.0
 x90_v1_t1 window_x90 1.0
 x91_v2_t1 obj 1.029023840912567
 x91_v2_t1 one_v2 1.0
 x91_v2_t1 teammax_t1 1.0
 x91_v2_t1 teammin_t1 -1.0
 x91_v2_t1 slots_t1 -1.0
 x91_v2_t1 window_x91 1.0
 x92_v2_t1 obj 1.146025627276288
 x92_v2_t1 one_v2 1.0
 x92_v2_t1 teammax_t1 1.0
 x92_v2_t1 teammin_t1 -1.0
 x92_v2_t1 slots_t1 -1.0
 x92_v2_t1 window_x92 1.0
 x93_v2_t1 obj 1.0928921159219485
 x93_v2_t1 one_v2 1.0
 x93_v2_t1 teammax_t1 1.0
 x93_v2_t1 teammin_t1 -1.0
 x93_v2_t1 slots_t1 -1.0
 x93_v2_t1 window_x93 1.0
 x94_v2_t1 obj 1.6841913815531657
 x94_v2_t1 one_v2 1.0
 x94_v2_t1 teammax_t1 1.0
 x94_v2_t1 teammin_t1 -1.0
 x94_v2_t1 slots_t1 -1.0
 x94_v2_t1 window_x94 1.0
 x95_v2_t1 obj 1.093857764840509
 x95_v2_t1 one_v2 1.0
 x95_v2_t1 teammax_t1 1.0
 x95_v2_t1 teammin_t1 -1.0
 x95_v2_t1 slots_t1 -1.0
 x95_v2_t1 window_x95 1.0
 x96_v2_t1 obj 1.0474953335421582
 x96_v2_t1 one_v2 1.0
 x96_v2_t1 teammax_t1 1.0
 x96_v2_t1 teammin_t1 -1.0
 x96_v2_t1 slots_t1 -1.0
 x96_v2_t1 window_x96 1.0
 x97_v2_t1 obj 1.0296555615231962
 x97_v2_t1 one_v2 1.0
 x97_v2_t1 teammax_t1 1.0
 x97_v2_t1 teammin_t1 -1.0
 x97_v2_t1 slots_t1 -1.0
 x97_v2_t1 window_x97 1.0
 x98_v3_t1 obj 0.9974581715492914
 x98_v3_t1 one_v3 1.0
 x98_v3_t1 teammax_t1 1.0
 x98_v3_t1 teammin_t1 -1.0
 x98_v3_t1 slots_t1 -1.0
 x98_v3_t1 window_x98 1.0
 x99_v3_t1 obj 0.9974581715492914
 x99_v3_t1 one_v3 1.0
 x99_v3_t1 teammax_t1 1.0
 x99_v3_t1 teammin_t1 -1.0
 x99_v3_t1 slots_t1 -1.0
 x99_v3_t1 window_x99 1.0
 x100_v3_t1 obj 0.9974581715492914
 x100_v3_t1 one_v3 1.0
 x100_v3_t1 teammax_t1 1.0
 x100_v3_t1 teammin_t1 -1.0
 x100_v3_t1 slots_t1 -1.0
 x100_v3_t1 window_x100 1.0
 x101_v3_t1 obj 0.9974581715492914
 x101_v3_t1 one_v3 1.0
 x101_v3_t1 teammax_t1 1.0
 x101_v3_t1 teammin_t1 -1.0
 x101_v3_t1 slots_t1 -1.0
 x101_v3_t1 window_x101 1.0
 x102_v3_t1 obj 0.9974581715492914
 x102_v3_t1 one_v3 1.0
 x102_v3_t1 teammax_t1 1.0
 x102_v3_t1 teammin_t1 -1.0
 x102_v3_t1 slots_t1 -1.0
 x102_v3_t1 window_x102 1.0
 x103_v3_t1 obj 0.9974581715492914
 x103_v3_t1 one_v3 1.0
 x103_v3_t1 teammax_t1 1.0
 x103_v3_t1 teammin_t1 -1.0
 x103_v3_t1 slots_t1 -1.0
 x103_v3_t1 window_x103 1.0
 x104_v3_t1 obj 0.9974581715492914
 x104_v3_t1 one_v3 1.0
 x104_v3_t1 teammax_t1 1.0
 x104_v3_t1 teammin_t1 -1.0
 x104_v3_t1 slots_t1 -1.0
 x104_v3_t1 window_x104 1.0
 x105_v3_t1 obj 0.9974581715492914
 x105_v3_t1 one_v3 1.0
 x105_v3_t1 teammax_t1 1.0
 x105_v3_t1 teammin_t1 -1.0
 x105_v3_t1 slots_t1 -1.0
 x105_v3_t1 window_x105 1.0
 x106_v3_t1 obj 1.0119486165218337
 x106_v3_t1 one_v3 1.0
 x106_v3_t1 teammax_t1 1.0
 x106_v3_t1 teammin_t1 -1.0
 x106_v3_t1 slots_t1 -1.0
 x106_v3_t1 window_x106 1.0
 x107_v3_t1 obj 0.9974581715492914
 x107_v3_t1 one_v3 1.0
 x107_v3_t1 teammax_t1 1.0
 x107_v3_t1 teammin_t1 -1.0
 x107_v3_t1 slots_t1 -1.0
 x107_v3_t1 window_x107 1.0
 x108_v3_t1 obj 0.9974581715492914
 x108_v3_t1 one_v3 1.0
 x108_v3_t1 teammax_t1 1.0
 x108_v3_t1 teammin_t1 -1.0
 x108_v3_t1 slots_t1 -1.0
 x108_v3_t1 window_x108 1.0
 x109_v4_t1 obj 0.6464423888272561
 x109_v4_t1 one_v4 1.0
 x109_v4_t1 teammax_t1 1.0
 x109_v4_t1 teammin_t1 -1.0
 x109_v4_t1 slots_t1 -1.0
 x109_v4_t1 window_x109 1.0
 x110_v4_t1 obj 0.6381400342412937
 x110_v4_t1 one_v4 1.0
 x110_v4_t1 teammax_t1 1.0
 x110_v4_t1 teammin_t1 -1.0
 x110_v4_t1 slots_t1 -1.0
 x110_v4_t1 window_x110 1.0
 x111_v4_t1 obj 0.6755446575654673
 x111_v4_t1 one_v4 1.0
 x111_v4_t1 teammax_t1 1.0
 x111_v4_t1 teammin_t1 -1.0
 x111_v4_t1 slots_t1 -1.0
 x111_v4_t1 window_x111 1.0
 x112_v4_t1 obj 0.6846107804047579
 x112_v4_t1 one_v4 1.0
 x112_v4_t1 teammax_t1 1.0
 x112_v4_t1 teammin_t1 -1.0
 x112_v4_t1 slots_t1 -1.0
 x112_v4_t1 window_x112 1.0
 x113_v4_t1 obj 0.6568726747899392
 x113_v4_t1 one_v4 1.0
 x113_v4_t1 teammax_t1 1.0
 x113_v4_t1 teammin_t1 -1.0
 x113_v4_t1 slots_t1 -1.0
 x113_v4_t1 window_x113 1.0
 x114_v4_t1 obj 0.6472528860742085
 x114_v4_t1 one_v4 1.0
 x114_v4_t1 teammax_t1 1.0
 x114_v4_t1 teammin_t1 -1.0
 x114_v4_t1 slots_t1 -1.0
 x114_v4_t1 window_x114 1.0
 x115_v4_t1 obj 0.653391115496947
 x115_v4_t1 one_v4 1.0
 x115_v4_t1 teammax_t1 1.0
 x115_v4_t1 teammin_t1 -1.0
 x115_v4_t1 slots_t1 -1.0
 x115_v4_t1 window_x115 1.0
 x116_v4_t1 obj 0.6701474700570876
 x116_v4_t1 one_v4 1.0
 x116_v4_t1 teammax_t1 1.0
 x116_v4_t1 teammin_t1 -1.0
 x116_v4_t1 slots_t1 -1.0
 x116_v4_t1 window_x116 1.0
 x117_v4_t1 obj 0.7003675431039971
 x117_v4_t1 one_v4 1.0
 x117_v4_t1 teammax_t1 1.0
 x117_v4_t1 teammin_t1 -1.0
 x117_v4_t1 slots_t1 -1.0
 x117_v4_t1 window_x117 1.0
 x118_v4_t1 obj 0.7695653187812682
 x118_v4_t1 one_v4 1.0
 x118_v4_t1 teammax_t1 1.0
 x118_v4_t1 teammin_t1 -1.0
 x118_v4_t1 slots_t1 -1.0
 x118_v4_t1 window_x118 1.0
 x119_v4_t1 obj 0.6965980089710203
 x119_v4_t1 one_v4 1.0
 x119_v4_t1 teammax_t1 1.0
 x119_v4_t1 teammin_t1 -1.0
 x119_v4_t1 slots_t1 -1.0
 x119_v4_t1 window_x119 1.0
 x120_v5_t1 obj 0.7955253665075507
 x120_v5_t1 one_v5 1.0
 x120_v5_t1 teammax_t1 1.0
 x120_v5_t1 teammin_t1 -1.0
 x120_v5_t1 slots_t1 -1.0
 x120_v5_t1 window_x120 1.0
 x121_v5_t1 obj 0.8311954953840918
 x121_v5_t1 one_v5 1.0
 x121_v5_t1 teammax_t1 1.0
 x121_v5_t1 teammin_t1 -1.0
 x121_v5_t1 slots_t1 -1.0
 x121_v5_t1 window_x121 1.0
 x122_v5_t1 obj 0.8222851772230626
 x122_v5_t1 one_v5 1.0
 x122_v5_t1 teammax_t1 1.0
 x122_v5_t1 teammin_t1 -1.0
 x122_v5_t1 slots_t1 -1.0
 x122_v5_t1 window_x122 1.0
 x123_v5_t1 obj 0.7985121999737272
 x123_v5_t1 one_v5 1.0
 x123_v5_t1 teammax_t1 1.0
 x123_v5_t1 teammin_t1 -1.0
 x123_v5_t1 slots_t1 -1.0
 x123_v5_t1 window_x123 1.0
 x124_v5_t1 obj 0.7891173147709847
 x124_v5_t1 one_v5 1.0
 x124_v5_t1 teammax_t1 1.0
 x124_v5_t1 teammin_t1 -1.0
 x124_v5_t1 slots_t1 -1.0
 x124_v5_t1 window_x124 1.0
 x125_v5_t1 obj 0.7887003671423454
 x125_v5_t1 one_v5 1.0
 x125_v5_t1 teammax_t1 1.0
 x125_v5_t1 teammin_t1 -1.0
 x125_v5_t1 slots_t1 -1.0
 x125_v5_t1 window_x125 1.0
 x126_v5_t1 obj 0.809070733309679
 x126_v5_t1 one_v5 1.0
 x126_v5_t1 teammax_t1 1.0
 x126_v5_t1 teammin_t1 -1.0
 x126_v5_t1 slots_t1 -1.0
 x126_v5_t1 window_x126 1.0
 x127_v5_t1 obj 0.8526116486272266
 x127_v5_t1 one_v5 1.0
 x127_v5_t1 teammax_t1 1.0
 x127_v5_t1 teammin_t1 -1.0
 x127_v5_t1 slots_t1 -1.0
 x127_v5_t1 window_x127 1.0
 x128_v5_t1 obj 1.0259747165170352
 x128_v5_t1 one_v5 1.0
 x128_v5_t1 teammax_t1 1.0
 x128_v5_t1 teammin_t1 -1.0
 x128_v5_t1 slots_t1 -1.0
 x128_v5_t1 window_x128 1.0
 x129_v5_t1 obj 1.0140107906126992
 x129_v5_t1 one_v5 1.0
 x129_v5_t1 teammax_t1 1.0
 x129_v5_t1 teammin_t1 -1.0
 x129_v5_t1 slots_t1 -1.0
 x129_v5_t1 window_x129 1.0
 x130_v6_t1 obj 0.6822995691761037
 x130_v6_t1 one_v6 1.0
 x130_v6_t1 teammax_t1 1.0
 x130_v6_t1 teammin_t1 -1.0
 x130_v6_t1 slots_t1 -1.0
 x130_v6_t1 window_x130 1.0
 x131_v6_t1 obj 0.6803520155157661
 x131_v6_t1 one_v6 1.0
 x131_v6_t1 teammax_t1 1.0
 x131_v6_t1 teammin_t1 -1.0
 x131_v6_t1 slots_t1 -1.0
 x131_v6_t1 window_x131 1.0
 x132_v6_t1 obj 0.6986795519946183
 x132_v6_t1 one_v6 1.0
 x132_v6_t1 teammax_t1 1.0
 x132_v6_t1 teammin_t1 -1.0
 x132_v6_t1 slots_t1 -1.0
 x132_v6_t1 window_x132 1.0
 x133_v6_t1 obj 0.6810133155403548
 x133_v6_t1 one_v6 1.0
 x133_v6_t1 teammax_t1 1.0
 x133_v6_t1 teammin_t1 -1.0
 x133_v6_t1 slots_t1 -1.0
 x133_v6_t1 window_x133 1.0
 x134_v6_t1 obj 0.6762272913980507
 x134_v6_t1 one_v6 1.0
 x134_v6_t1 teammax_t1 1.0
 x134_v6_t1 teammin_t1 -1.0
 x134_v6_t1 slots_t1 -1.0
 x134_v6_t1 window_x134 1.0
 x135_v6_t1 obj 0.7229658604751955
 x135_v6_t1 one_v6 1.0
 x135_v6_t1 teammax_t1 1.0
 x135_v6_t1 teammin_t1 -1.0
 x135_v6_t1 slots_t1 -1.0
 x135_v6_t1 window_x135 1.0
 x136_v6_t1 obj 0.7885211277221287
 x136_v6_t1 one_v6 1.0
 x136_v6_t1 teammax_t1 1.0
 x136_v6_t1 teammin_t1 -1.0
 x136_v6_t1 slots_t1 -1.0
 x136_v6_t1 window_x136 1.0
 x137_v6_t1 obj 1.019803376010275
 x137_v6_t1 one_v6 1.0
 x137_v6_t1 teammax_t1 1.0
 x137_v6_t1 teammin_t1 -1.0
 x137_v6_t1 slots_t1 -1.0
 x137_v6_t1 window_x137 1.0
 x138_v7_t1 obj 0.8407429548629837
 x138_v7_t1 one_v7 1.0
 x138_v7_t1 teammax_t1 1.0
 x138_v7_t1 teammin_t1 -1.0
 x138_v7_t1 slots_t1 -1.0
 x138_v7_t1 window_x138 1.0
 x139_v7_t1 obj 0.8126638695720468
 x139_v7_t1 one_v7 1.0
 x139_v7_t1 teammax_t1 1.0
 x139_v7_t1 teammin_t1 -1.0
 x139_v7_t1 slots_t1 -1.0
 x139_v7_t1 window_x139 1.0
 x140_v7_t1 obj 0.8837614736290385
 x140_v7_t1 one_v7 1.0
 x140_v7_t1 teammax_t1 1.0
 x140_v7_t1 teammin_t1 -1.0
 x140_v7_t1 slots_t1 -1.0
 x140_v7_t1 window_x140 1.0
 x141_v7_t1 obj 0.8320558413278043
 x141_v7_t1 one_v7 1.0
 x141_v7_t1 teammax_t1 1.0
 x141_v7_t1 teammin_t1 -1.0
 x141_v7_t1 slots_t1 -1.0
 x141_v7_t1 window_x141 1.0
 x142_v7_t1 obj 0.8523424813871665
 x142_v7_t1 one_v7 1.0
 x142_v7_t1 teammax_t1 1.0
 x142_v7_t1 teammin_t1 -1.0
 x142_v7_t1 slots_t1 -1.0
 x142_v7_t1 window_x142 1.0
 x143_v7_t1 obj 0.8433390660637048
 x143_v7_t1 one_v7 1.0
 x143_v7_t1 teammax_t1 1.0
 x143_v7_t1 teammin_t1 -1.0
 x143_v7_t1 slots_t1 -1.0
 x143_v7_t1 window_x143 1.0
 x144_v7_t1 obj 0.8614465567919678
 x144_v7_t1 one_v7 1.0
 x144_v7_t1 teammax_t1 1.0
 x144_v7_t1 teammin_t1 -1.0
 x144_v7_t1 slots_t1 -1.0
 x144_v7_t1 window_x144 1.0
 x145_v7_t1 obj 0.8968492555721648
 x145_v7_t1 one_v7 1.0
 x145_v7_t1 teammax_t1 1.0
 x145_v7_t1 teammin_t1 -1.0
 x145_v7_t1 slots_t1 -1.0
 x145_v7_t1 window_x145 1.0
 x146_v0_t0 obj 0.7154767529004447
 x146_v0_t0 one_v0 1.0
 x146_v0_t0 teammax_t0 1.0
 x146_v0_t0 teammin_t0 -1.0
 x146_v0_t0 slots_t0 -1.0
 x146_v0_t0 window_x146 1.0
 x147_v0_t0 obj 0.7211329566472776
 x147_v0_t0 one_v0 1.0
 x147_v0_t0 teammax_t0 1.0
 x147_v0_t0 teammin_t0 -1.0
 x147_v0_t0 slots_t0 -1.0
 x147_v0_t0 window_x147 1.0
 x148_v0_t0 obj 0.730720780771976
 x148_v0_t0 one_v0 1.0
 x148_v0_t0 teammax_t0 1.0
 x148_v0_t0 teammin_t0 -1.0
 x148_v0_t0 slots_t0 -1.0
 x148_v0_t0 window_x148 1.0
 x149_v0_t0 obj 0.7363769845188088
 x149_v0_t0 one_v0 1.0
 x149_v0_t0 teammax_t0 1.0
 x149_v0_t0 teammin_t0 -1.0
 x149_v0_t0 slots_t0 -1.0
 x149_v0_t0 window_x149 1.0
 x150_v0_t0 obj 0.7547105487232358
 x150_v0_t0 one_v0 1.0
 x150_v0_t0 teammax_t0 1.0
 x150_v0_t0 teammin_t0 -1.0
 x150_v0_t0 slots_t0 -1.0
 x150_v0_t0 window_x150 1.0
 x151_v1_t0 obj 0.7346837579532954
 x151_v1_t0 one_v1 1.0
 x151_v1_t0 teammax_t0 1.0
 x151_v1_t0 teammin_t0 -1.0
 x151_v1_t0 slots_t0 -1.0
 x151_v1_t0 window_x151 1.0
 x152_v1_t0 obj 0.7346837579532954
 x152_v1_t0 one_v1 1.0
 x152_v1_t0 teammax_t0 1.0
 x152_v1_t0 teammin_t0 -1.0
 x152_v1_t0 slots_t0 -1.0
 x152_v1_t0 window_x152 1.0
 x153_v1_t0 obj 0.7503659628296179
 x153_v1_t0 one_v1 1.0
 x153_v1_t0 teammax_t0 1.0
 x153_v1_t0 teammin_t0 -1.0
 x153_v1_t0 slots_t0 -1.0
 x153_v1_t0 window_x153 1.0
 x154_v1_t0 obj 0.7503659628296179
 x154_v1_t0 one_v1 1.0
 x154_v1_t0 teammax_t0 1.0
 x154_v1_t0 teammin_t0 -1.0
 x154_v1_t0 slots_t0 -1.0
 x154_v1_t0 window_x154 1.0
 x155_v1_t0 obj 0.8024012950563486
 x155_v1_t0 one_v1 1.0
 x155_v1_t0 teammax_t0 1.0
 x155_v1_t0 teammin_t0 -1.0
 x155_v1_t0 slots_t0 -1.0
 x155_v1_t0 window_x155 1.0
 x156_v2_t0 obj 1.0323346670884486
 x156_v2_t0 one_v2 1.0
 x156_v2_t0 teammax_t0 1.0
 x156_v2_t0 teammin_t0 -1.0
 x156_v2_t0 slots_t0 -1.0
 x156_v2_t0 window_x156 1.0
 x157_v2_t0 obj 1.0095051273671716
 x157_v2_t0 one_v2 1.0
 x157_v2_t0 teammax_t0 1.0
 x157_v2_t0 teammin_t0 -1.0
 x157_v2_t0 slots_t0 -1.0
 x157_v2_t0 window_x157 1.0
 x158_v2_t0 obj 1.0478840387782793
 x158_v2_t0 one_v2 1.0
 x158_v2_t0 teammax_t0 1.0
 x158_v2_t0 teammin_t0 -1.0
 x158_v2_t0 slots_t0 -1.0
 x158_v2_t0 window_x158 1.0
 x159_v2_t0 obj 1.0250544990570023
 x159_v2_t0 one_v2 1.0
 x159_v2_t0 teammax_t0 1.0
 x159_v2_t0 teammin_t0 -1.0
 x159_v2_t0 slots_t0 -1.0
 x159_v2_t0 window_x159 1.0
 x160_v2_t0 obj 1.072435100092168
 x160_v2_t0 one_v2 1.0
 x160_v2_t0 teammax_t0 1.0
 x160_v2_t0 teammin_t0 -1.0
 x160_v2_t0 slots_t0 -1.0
 x160_v2_t0 window_x160 1.0
 x161_v3_t0 obj 0.8866346539802358
 x161_v3_t0 one_v3 1.0
 x161_v3_t0 teammax_t0 1.0
 x161_v3_t0 teammin_t0 -1.0
 x161_v3_t0 slots_t0 -1.0
 x161_v3_t0 window_x161 1.0
 x162_v3_t0 obj 0.8866346539802358
 x162_v3_t0 one_v3 1.0
 x162_v3_t0 teammax_t0 1.0
 x162_v3_t0 teammin_t0 -1.0
 x162_v3_t0 slots_t0 -1.0
 x162_v3_t0 window_x162 1.0
 x163_v3_t0 obj 0.8866346539802358
 x163_v3_t0 one_v3 1.0
 x163_v3_t0 teammax_t0 1.0
 x163_v3_t0 teammin_t0 -1.0
 x163_v3_t0 slots_t0 -1.0
 x163_v3_t0 window_x163 1.0
 x164_v3_t0 obj 0.8866346539802358
 x164_v3_t0 one_v3 1.0
 x164_v3_t0 teammax_t0 1.0
 x164_v3_t0 teammin_t0 -1.0
 x164_v3_t0 slots_t0 -1.0
 x164_v3_t0 window_x164 1.0
 x165_v3_t0 obj 0.8866346539802358
 x165_v3_t0 one_v3 1.0
 x165_v3_t0 teammax_t0 1.0
 x165_v3_t0 teammin_t0 -1.0
 x165_v3_t0 slots_t0 -1.0
 x165_v3_t0 window_x165 1.0
 x166_v4_t0 obj 0.5177706603535528
 x166_v4_t0 one_v4 1.0
 x166_v4_t0 teammax_t0 1.0
 x166_v4_t0 teammin_t0 -1.0
 x166_v4_t0 slots_t0 -1.0
 x166_v4_t0 window_x166 1.0
 x167_v4_t0 obj 0.5432275371070687
 x167_v4_t0 one_v4 1.0
 x167_v4_t0 teammax_t0 1.0
 x167_v4_t0 teammin_t0 -1.0
 x167_v4_t0 slots_t0 -1.0
 x167_v4_t0 window_x167 1.0
 x168_v4_t0 obj 0.5582992153567153
 x168_v4_t0 one_v4 1.0
 x168_v4_t0 teammax_t0 1.0
 x168_v4_t0 teammin_t0 -1.0
 x168_v4_t0 slots_t0 -1.0
 x168_v4_t0 window_x168 1.0
 x169_v4_t0 obj 0.5412474977765904
 x169_v4_t0 one_v4 1.0
 x169_v4_t0 teammax_t0 1.0
 x169_v4_t0 teammin_t0 -1.0
 x169_v4_t0 slots_t0 -1.0
 x169_v4_t0 window_x169 1.0
 x170_v4_t0 obj 0.5563191760262373
 x170_v4_t0 one_v4 1.0
 x170_v4_t0 teammax_t0 1.0
 x170_v4_t0 teammin_t0 -1.0
 x170_v4_t0 slots_t0 -1.0
 x170_v4_t0 window_x170 1.0
 x171_v5_t0 obj 1.0817597091480147
 x171_v5_t0 one_v5 1.0
 x171_v5_t0 teammax_t0 1.0
 x171_v5_t0 teammin_t0 -1.0
 x171_v5_t0 slots_t0 -1.0
 x171_v5_t0 window_x171 1.0
 x172_v5_t0 obj 1.0974419140243372
 x172_v5_t0 one_v5 1.0
 x172_v5_t0 teammax_t0 1.0
 x172_v5_t0 teammin_t0 -1.0
 x172_v5_t0 slots_t0 -1.0
 x172_v5_t0 window_x172 1.0
 x173_v5_t0 obj 1.1631659469096864
 x173_v5_t0 one_v5 1.0
 x173_v5_t0 teammax_t0 1.0
 x173_v5_t0 teammin_t0 -1.0
 x173_v5_t0 slots_t0 -1.0
 x173_v5_t0 window_x173 1.0
 x174_v5_t0 obj 1.1222371538067142
 x174_v5_t0 one_v5 1.0
 x174_v5_t0 teammax_t0 1.0
 x174_v5_t0 teammin_t0 -1.0
 x174_v5_t0 slots_t0 -1.0
 x174_v5_t0 window_x174 1.0
 x175_v5_t0 obj 1.1683894036681894
 x175_v5_t0 one_v5 1.0
 x175_v5_t0 teammax_t0 1.0
 x175_v5_t0 teammin_t0 -1.0
 x175_v5_t0 slots_t0 -1.0
 x175_v5_t0 window_x175 1.0
 x176_v6_t0 obj 1.0588448729983995
 x176_v6_t0 one_v6 1.0
 x176_v6_t0 teammax_t0 1.0
 x176_v6_t0 teammin_t0 -1.0
 x176_v6_t0 slots_t0 -1.0
 x176_v6_t0 window_x176 1.0
 x177_v6_t0 obj 1.0740796347612274
 x177_v6_t0 one_v6 1.0
 x177_v6_t0 teammax_t0 1.0
 x177_v6_t0 teammin_t0 -1.0
 x177_v6_t0 slots_t0 -1.0
 x177_v6_t0 window_x177 1.0
 x178_v6_t0 obj 1.093302897636745
 x178_v6_t0 one_v6 1.0
 x178_v6_t0 teammax_t0 1.0
 x178_v6_t0 teammin_t0 -1.0
 x178_v6_t0 slots_t0 -1.0
 x178_v6_t0 window_x178 1.0
 x179_v6_t0 obj 1.0980523694372055
 x179_v6_t0 one_v6 1.0
 x179_v6_t0 teammax_t0 1.0
 x179_v6_t0 teammin_t0 -1.0
 x179_v6_t0 slots_t0 -1.0
 x179_v6_t0 window_x179 1.0
 x180_v6_t0 obj 1.1085376593995728
 x180_v6_t0 one_v6 1.0
 x180_v6_t0 teammax_t0 1.0
 x180_v6_t0 teammin_t0 -1.0
 x180_v6_t0 slots_t0 -1.0
 x180_v6_t0 window_x180 1.0
 x181_v7_t0 obj 0.7360012753050202
 x181_v7_t0 one_v7 1.0
 x181_v7_t0 teammax_t0 1.0
 x181_v7_t0 teammin_t0 -1.0
 x181_v7_t0 slots_t0 -1.0
 x181_v7_t0 window_x181 1.0
 x182_v7_t0 obj 0.7267398665234018
 x182_v7_t0 one_v7 1.0
 x182_v7_t0 teammax_t0 1.0
 x182_v7_t0 teammin_t0 -1.0
 x182_v7_t0 slots_t0 -1.0
 x182_v7_t0 window_x182 1.0
 x183_v7_t0 obj 0.7341083812592574
 x183_v7_t0 one_v7 1.0
 x183_v7_t0 teammax_t0 1.0
 x183_v7_t0 teammin_t0 -1.0
 x183_v7_t0 slots_t0 -1.0
 x183_v7_t0 window_x183 1.0
 x184_v7_t0 obj 0.7415075780402485
 x184_v7_t0 one_v7 1.0
 x184_v7_t0 teammax_t0 1.0
 x184_v7_t0 teammin_t0 -1.0
 x184_v7_t0 slots_t0 -1.0
 x184_v7_t0 window_x184 1.0
 x185_v7_t0 obj 0.7424709694133024
 x185_v7_t0 one_v7 1.0
 x185_v7_t0 teammax_t0 1.0
 x185_v7_t0 teammin_t0 -1.0
 x185_v7_t0 slots_t0 -1.0
 x185_v7_t0 window_x185 1.0
 x186_v0_t1 obj 0.9867213335136497
 x186_v0_t1 one_v0 1.0
 x186_v0_t1 teammax_t1 1.0
 x186_v0_t1 teammin_t1 -1.0
 x186_v0_t1 slots_t1 -1.0
 x186_v0_t1 window_x186 1.0
 x187_v0_t1 obj 0.9876559850267975
 x187_v0_t1 one_v0 1.0
 x187_v0_t1 teammax_t1 1.0
 x187_v0_t1 teammin_t1 -1.0
 x187_v0_t1 slots_t1 -1.0
 x187_v0_t1 window_x187 1.0
 x188_v0_t1 obj 0.9923775372604824
 x188_v0_t1 one_v0 1.0
 x188_v0_t1 teammax_t1 1.0
 x188_v0_t1 teammin_t1 -1.0
 x188_v0_t1 slots_t1 -1.0
 x188_v0_t1 window_x188 1.0
 x189_v0_t1 obj 0.9933121887736304
 x189_v0_t1 one_v0 1.0
 x189_v0_t1 teammax_t1 1.0
 x189_v0_t1 teammin_t1 -1.0
 x189_v0_t1 slots_t1 -1.0
 x189_v0_t1 window_x189 1.0
 x190_v0_t1 obj 1.0191007299563677
 x190_v0_t1 one_v0 1.0
 x190_v0_t1 teammax_t1 1.0
 x190_v0_t1 teammin_t1 -1.0
 x190_v0_t1 slots_t1 -1.0
 x190_v0_t1 window_x190 1.0
 x191_v1_t1 obj 1.015556426517835
 x191_v1_t1 one_v1 1.0
 x191_v1_t1 teammax_t1 1.0
 x191_v1_t1 teammin_t1 -1.0
 x191_v1_t1 slots_t1 -1.0
 x191_v1_t1 window_x191 1.0
 x192_v1_t1 obj 0.9756511723179344
 x192_v1_t1 one_v1 1.0
 x192_v1_t1 teammax_t1 1.0
 x192_v1_t1 teammin_t1 -1.0
 x192_v1_t1 slots_t1 -1.0
 x192_v1_t1 window_x192 1.0
 x193_v1_t1 obj 1.015556426517835
 x193_v1_t1 one_v1 1.0
 x193_v1_t1 teammax_t1 1.0
 x193_v1_t1 teammin_t1 -1.0
 x193_v1_t1 slots_t1 -1.0
 x193_v1_t1 window_x193 1.0
 x194_v1_t1 obj 0.9756511723179344
 x194_v1_t1 one_v1 1.0
 x194_v1_t1 teammax_t1 1.0
 x194_v1_t1 teammin_t1 -1.0
 x194_v1_t1 slots_t1 -1.0
 x194_v1_t1 window_x194 1.0
 x195_v1_t1 obj 1.052957942771456
 x195_v1_t1 one_v1 1.0
 x195_v1_t1 teammax_t1 1.0
 x195_v1_t1 teammin_t1 -1.0
 x195_v1_t1 slots_t1 -1.0
 x195_v1_t1 window_x195 1.0
 x196_v2_t1 obj 1.3073719649682132
 x196_v2_t1 one_v2 1.0
 x196_v2_t1 teammax_t1 1.0
 x196_v2_t1 teammin_t1 -1.0
 x196_v2_t1 slots_t1 -1.0
 x196_v2_t1 window_x196 1.0
 x197_v2_t1 obj 1.3095224808726964
 x197_v2_t1 one_v2 1.0
 x197_v2_t1 teammax_t1 1.0
 x197_v2_t1 teammin_t1 -1.0
 x197_v2_t1 slots_t1 -1.0
 x197_v2_t1 window_x197 1.0
 x198_v2_t1 obj 1.2845424252469364
 x198_v2_t1 one_v2 1.0
 x198_v2_t1 teammax_t1 1.0
 x198_v2_t1 teammin_t1 -1.0
 x198_v2_t1 slots_t1 -1.0
 x198_v2_t1 window_x198 1.0
 x199_v2_t1 obj 1.2866929411514196
 x199_v2_t1 one_v2 1.0
 x199_v2_t1 teammax_t1 1.0
 x199_v2_t1 teammin_t1 -1.0
 x199_v2_t1 slots_t1 -1.0
 x199_v2_t1 window_x199 1.0
 x200_v2_t1 obj 1.345588365646215
 x200_v2_t1 one_v2 1.0
 x200_v2_t1 teammax_t1 1.0
 x200_v2_t1 teammin_t1 -1.0
 x200_v2_t1 slots_t1 -1.0
 x200_v2_t1 window_x200 1.0
 x201_v3_t1 obj 0.9974581715492914
 x201_v3_t1 one_v3 1.0
 x201_v3_t1 teammax_t1 1.0
 x201_v3_t1 teammin_t1 -1.0
 x201_v3_t1 slots_t1 -1.0
 x201_v3_t1 window_x201 1.0
 x202_v3_t1 obj 0.9974581715492914
 x202_v3_t1 one_v3 1.0
 x202_v3_t1 teammax_t1 1.0
 x202_v3_t1 teammin_t1 -1.0
 x202_v3_t1 slots_t1 -1.0
 x202_v3_t1 window_x202 1.0
 x203_v3_t1 obj 0.9974581715492914
 x203_v3_t1 one_v3 1.0
 x203_v3_t1 teammax_t1 1.0
 x203_v3_t1 teammin_t1 -1.0
 x203_v3_t1 slots_t1 -1.0
 x203_v3_t1 window_x203 1.0
 x204_v3_t1 obj 0.9974581715492914
 x204_v3_t1 one_v3 1.0
 x204_v3_t1 teammax_t1 1.0
 x204_v3_t1 teammin_t1 -1.0
 x204_v3_t1 slots_t1 -1.0
 x204_v3_t1 window_x204 1.0
 x205_v3_t1 obj 0.9974581715492914
 x205_v3_t1 one_v3 1.0
 x205_v3_t1 teammax_t1 1.0
 x205_v3_t1 teammin_t1 -1.0
 x205_v3_t1 slots_t1 -1.0
 x205_v3_t1 window_x205 1.0
 x206_v4_t1 obj 0.8123313395298153
 x206_v4_t1 one_v4 1.0
 x206_v4_t1 teammax_t1 1.0
 x206_v4_t1 teammin_t1 -1.0
 x206_v4_t1 slots_t1 -1.0
 x206_v4_t1 window_x206 1.0
 x207_v4_t1 obj 0.8125797031420761
 x207_v4_t1 one_v4 1.0
 x207_v4_t1 teammax_t1 1.0
 x207_v4_t1 teammin_t1 -1.0
 x207_v4_t1 slots_t1 -1.0
 x207_v4_t1 window_x207 1.0
 x208_v4_t1 obj 0.8095235706677618
 x208_v4_t1 one_v4 1.0
 x208_v4_t1 teammax_t1 1.0
 x208_v4_t1 teammin_t1 -1.0
 x208_v4_t1 slots_t1 -1.0
 x208_v4_t1 window_x208 1.0
 x209_v4_t1 obj 0.812402796049309
 x209_v4_t1 one_v4 1.0
 x209_v4_t1 teammax_t1 1.0
 x209_v4_t1 teammin_t1 -1.0
 x209_v4_t1 slots_t1 -1.0
 x209_v4_t1 window_x209 1.0
 x210_v4_t1 obj 0.8437422641923639
 x210_v4_t1 one_v4 1.0
 x210_v4_t1 teammax_t1 1.0
 x210_v4_t1 teammin_t1 -1.0
 x210_v4_t1 slots_t1 -1.0
 x210_v4_t1 window_x210 1.0
 x211_v5_t1 obj 1.1324926674963456
 x211_v5_t1 one_v5 1.0
 x211_v5_t1 teammax_t1 1.0
 x211_v5_t1 teammin_t1 -1.0
 x211_v5_t1 slots_t1 -1.0
 x211_v5_t1 window_x211 1.0
 x212_v5_t1 obj 1.1377161242548484
 x212_v5_t1 one_v5 1.0
 x212_v5_t1 teammax_t1 1.0
 x212_v5_t1 teammin_t1 -1.0
 x212_v5_t1 slots_t1 -1.0
 x212_v5_t1 window_x212 1.0
 x213_v5_t1 obj 1.1698588390251958
 x213_v5_t1 one_v5 1.0
 x213_v5_t1 teammax_t1 1.0
 x213_v5_t1 teammin_t1 -1.0
 x213_v5_t1 slots_t1 -1.0
 x213_v5_t1 window_x213 1.0
 x214_v5_t1 obj 1.1750822957836988
 x214_v5_t1 one_v5 1.0
 x214_v5_t1 teammax_t1 1.0
 x214_v5_t1 teammin_t1 -1.0
 x214_v5_t1 slots_t1 -1.0
 x214_v5_t1 window_x214 1.0
 x215_v5_t1 obj 1.293928604601236
 x215_v5_t1 one_v5 1.0
 x215_v5_t1 teammax_t1 1.0
 x215_v5_t1 teammin_t1 -1.0
 x215_v5_t1 slots_t1 -1.0
 x215_v5_t1 window_x215 1.0
 x216_v6_t1 obj 0.7994761918686455
 x216_v6_t1 one_v6 1.0
 x216_v6_t1 teammax_t1 1.0
 x216_v6_t1 teammin_t1 -1.0
 x216_v6_t1 slots_t1 -1.0
 x216_v6_t1 window_x216 1.0
 x217_v6_t1 obj 1.0607880426299399
 x217_v6_t1 one_v6 1.0
 x217_v6_t1 teammax_t1 1.0
 x217_v6_t1 teammin_t1 -1.0
 x217_v6_t1 slots_t1 -1.0
 x217_v6_t1 window_x217 1.0
 x218_v6_t1 obj 1.0793379870959674
 x218_v6_t1 one_v6 1.0
 x218_v6_t1 teammax_t1 1.0
 x218_v6_t1 teammin_t1 -1.0
 x218_v6_t1 slots_t1 -1.0
 x218_v6_t1 window_x218 1.0
 x219_v6_t1 obj 1.0973778643824368
 x219_v6_t1 one_v6 1.0
 x219_v6_t1 teammax_t1 1.0
 x219_v6_t1 teammin_t1 -1.0
 x219_v6_t1 slots_t1 -1.0
 x219_v6_t1 window_x219 1.0
 x220_v6_t1 obj 1.1159278088484643
 x220_v6_t1 one_v6 1.0
 x220_v6_t1 teammax_t1 1.0
 x220_v6_t1 teammin_t1 -1.0
 x220_v6_t1 slots_t1 -1.0
 x220_v6_t1 window_x220 1.0
 x221_v7_t1 obj 1.0040344724574672
 x221_v7_t1 one_v7 1.0
 x221_v7_t1 teammax_t1 1.0
 x221_v7_t1 teammin_t1 -1.0
 x221_v7_t1 slots_t1 -1.0
 x221_v7_t1 window_x221 1.0
 x222_v7_t1 obj 1.0069086332557307
 x222_v7_t1 one_v7 1.0
 x222_v7_t1 teammax_t1 1.0
 x222_v7_t1 teammin_t1 -1.0
 x222_v7_t1 slots_t1 -1.0
 x222_v7_t1 window_x222 1.0
 x223_v7_t1 obj 1.0114029871933226
 x223_v7_t1 one_v7 1.0
 x223_v7_t1 teammax_t1 1.0
 x223_v7_t1 teammin_t1 -1.0
 x223_v7_t1 slots_t1 -1.0
 x223_v7_t1 window_x223 1.0
 x224_v7_t1 obj 1.014277147991586
 x224_v7_t1 one_v7 1.0
 x224_v7_t1 teammax_t1 1.0
 x224_v7_t1 teammin_t1 -1.0
 x224_v7_t1 slots_t1 -1.0
 x224_v7_t1 window_x224 1.0
 x225_v7_t1 obj 1.0188021839743138
 x225_v7_t1 one_v7 1.0
 x225_v7_t1 teammax_t1 1.0
 x225_v7_t1 teammin_t1 -1.0
 x225_v7_t1 slots_t1 -1.0
 x225_v7_t1 window_x225 1.0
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
