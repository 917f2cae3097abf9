NAME mixed-18-weighted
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x146
 L window_x147
 L window_x148
 L window_x149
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
 L window_x226
 L window_x227
 L window_x228
 L window_x229
 L window_x230
 L window_x231
 L window_x232
 L window_x233
 L window_x234
 L window_x235
 L window_x236
 L window_x237
 L window_x238
 L window_x239
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.47335924659768114
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.5300195249152201
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.6258499960517179
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.1309918490612203
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.5125088133175268
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v1_t0 obj 0.19719532857641484
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x6_v1_t0 obj 0.19719532857641484
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v1_t0 obj 0.19719532857641484
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.19719532857641484
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.19719532857641484
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.19719532857641484
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.19719532857641484
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v2_t0 obj 0.5097623215453195
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x13_v2_t0 obj 0.6093812943765082
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x14_v2_t0 obj 0.6162078374849629
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v2_t0 obj 0.6369582847124633
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.613918317654136
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.5326920836471413
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.5136297242173351
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.5205679905840762
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.5333062652557053
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.5568959501139539
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v3_t0 obj 0.3824827712674215
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x23_v3_t0 obj 0.5179479537643861
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x24_v3_t0 obj 0.42930972919904387
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.40249290767067797
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.38650874153401205
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.39131474997948545
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.4113679043846297
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.47979500974754985
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v4_t0 obj 1.1902938670375396
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x31_v4_t0 obj 1.1902938670375396
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x32_v4_t0 obj 1.1902938670375396
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x33_v4_t0 obj 1.1902938670375396
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x34_v4_t0 obj 1.1902938670375396
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x35_v4_t0 obj 1.1902938670375396
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v4_t0 obj 1.1902938670375396
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v4_t0 obj 1.1902938670375396
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x38_v5_t0 obj 0.4937719167017286
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x39_v5_t0 obj 0.4961641526769225
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x40_v5_t0 obj 0.5752448040771085
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x41_v5_t0 obj 0.5389915538707473
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x42_v5_t0 obj 0.5172462396603713
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x43_v5_t0 obj 0.50283187828566
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x44_v5_t0 obj 0.6147860630752859
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x45_v0_t1 obj 0.8550415257201521
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x46_v0_t1 obj 0.8117936725927071
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x47_v0_t1 obj 0.838278242586484
 x47_v0_t1 one_v0 1.0
 x47_v0_t1 teammax_t1 1.0
 x47_v0_t1 teammin_t1 -1.0
 x47_v0_t1 slots_t1 -1.0
 x47_v0_t1 window_x47 1.0
 x48_v0_t1 obj 0.8939130106344448
 x48_v0_t1 one_v0 1.0
 x48_v0_t1 teammax_t1 1.0
 x48_v0_t1 teammin_t1 -1.0
 x48_v0_t1 slots_t1 -1.0
 x48_v0_t1 window_x48 1.0
 x49_v0_t1 obj 1.2669874391370302
 x49_v0_t1 one_v0 1.0
 x49_v0_t1 teammax_t1 1.0
 x49_v0_t1 teammin_t1 -1.0
 x49_v0_t1 slots_t1 -1.0
 x49_v0_t1 window_x49 1.0
 x50_v0_t1 obj 1.050455094931332
 x50_v0_t1 one_v0 1.0
 x50_v0_t1 teammax_t1 1.0
 x50_v0_t1 teammin_t1 -1.0
 x50_v0_t1 slots_t1 -1.0
 x50_v0_t1 window_x50 1.0
 x51_v0_t1 obj 0.8510702404441615
 x51_v0_t1 one_v0 1.0
 x51_v0_t1 teammax_t1 1.0
 x51_v0_t1 teammin_t1 -1.0
 x51_v0_t1 slots_t1 -1.0
 x51_v0_t1 window_x51 1.0
 x52_v0_t1 obj 0.8417038725933592
 x52_v0_t1 one_v0 1.0
 x52_v0_t1 teammax_t1 1.0
 x52_v0_t1 teammin_t1 -1.0
 x52_v0_t1 slots_t1 -1.0
 x52_v0_t1 window_x52 1.0
 x53_v1_t1 obj 0.5198248763888353
 x53_v1_t1 one_v1 1.0
 x53_v1_t1 teammax_t1 1.0
 x53_v1_t1 teammin_t1 -1.0
 x53_v1_t1 slots_t1 -1.0
 x53_v1_t1 window_x53 1.0
 x54_v1_t1 obj 0.5198248763888353
 x54_v1_t1 one_v1 1.0
 x54_v1_t1 teammax_t1 1.0
 x54_v1_t1 teammin_t1 -1.0
 x54_v1_t1 slots_t1 -1.0
 x54_v1_t1 window_x54 1.0
 x55_v1_t1 obj 0.5198248763888353
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x56_v1_t1 obj 0.5198248763888353
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x57_v1_t1 obj 0.5198248763888353
 x57_v1_t1 one_v1 1.0
 x57_v1_t1 teammax_t1 1.0
 x57_v1_t1 teammin_t1 -1.0
 x57_v1_t1 slots_t1 -1.0
 x57_v1_t1 window_x57 1.0
 x58_v1_t1 obj 0.5198248763888353
 x58_v1_t1 one_v1 1.0
 x58_v1_t1 teammax_t1 1.0
 x58_v1_t1 teammin_t1 -1.0
 x58_v1_t1 slots_t1 -1.0
 x58_v1_t1 window_x58 1.0
 x59_v1_t1 obj 0.5198248763888353
 x59_v1_t1 one_v1 1.0
 x59_v1_t1 teammax_t1 1.0
 x59_v1_t1 teammin_t1 -1.0
 x59_v1_t1 slots_t1 -1.0
 x59_v1_t1 window_x59 1.0
 x60_v1_t1 obj 0.5198248763888353
 x60_v1_t1 one_v1 1.0
 x60_v1_t1 teammax_t1 1.0
 x60_v1_t1 teammin_t1 -1.0
 x60_v1_t1 slots_t1 -1.0
 x60_v1_t1 window_x60 1.0
 x61_v1_t1 obj 0.5198248763888353
 x61_v1_t1 one_v1 1.0
 x61_v1_t1 teammax_t1 1.0
 x61_v1_t1 teammin_t1 -1.0
 x61_v1_t1 slots_t1 -1.0
 x61_v1_t1 window_x61 1.0
 x62_v1_t1 obj 0.5198248763888353
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x63_v2_t1 obj 0.6960398983902991
 x63_v2_t1 one_v2 1.0
 x63_v2_t1 teammax_t1 1.0
 x63_v2_t1 teammin_t1 -1.0
 x63_v2_t1 slots_t1 -1.0
 x63_v2_t1 window_x63 1.0
 x64_v2_t1 obj 0.7141724204016756
 x64_v2_t1 one_v2 1.0
 x64_v2_t1 teammax_t1 1.0
 x64_v2_t1 teammin_t1 -1.0
 x64_v2_t1 slots_t1 -1.0
 x64_v2_t1 window_x64 1.0
 x65_v2_t1 obj 0.7764851640818953
 x65_v2_t1 one_v2 1.0
 x65_v2_t1 teammax_t1 1.0
 x65_v2_t1 teammin_t1 -1.0
 x65_v2_t1 slots_t1 -1.0
 x65_v2_t1 window_x65 1.0
 x66_v2_t1 obj 0.7197517412732928
 x66_v2_t1 one_v2 1.0
 x66_v2_t1 teammax_t1 1.0
 x66_v2_t1 teammin_t1 -1.0
 x66_v2_t1 slots_t1 -1.0
 x66_v2_t1 window_x66 1.0
 x67_v2_t1 obj 0.7014860368591485
 x67_v2_t1 one_v2 1.0
 x67_v2_t1 teammax_t1 1.0
 x67_v2_t1 teammin_t1 -1.0
 x67_v2_t1 slots_t1 -1.0
 x67_v2_t1 window_x67 1.0
 x68_v2_t1 obj 0.7029521810273041
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x69_v2_t1 obj 0.7129580155111263
 x69_v2_t1 one_v2 1.0
 x69_v2_t1 teammax_t1 1.0
 x69_v2_t1 teammin_t1 -1.0
 x69_v2_t1 slots_t1 -1.0
 x69_v2_t1 window_x69 1.0
 x70_v2_t1 obj 0.7313284780008339
 x70_v2_t1 one_v2 1.0
 x70_v2_t1 teammax_t1 1.0
 x70_v2_t1 teammin_t1 -1.0
 x70_v2_t1 slots_t1 -1.0
 x70_v2_t1 window_x70 1.0
 x71_v3_t1 obj 0.49667353675718573
 x71_v3_t1 one_v3 1.0
 x71_v3_t1 teammax_t1 1.0
 x71_v3_t1 teammin_t1 -1.0
 x71_v3_t1 slots_t1 -1.0
 x71_v3_t1 window_x71 1.0
 x72_v3_t1 obj 0.48519065790743965
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x73_v3_t1 obj 0.6819737095869534
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x74_v3_t1 obj 0.5843844387927917
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x75_v3_t1 obj 0.5343864039910503
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x76_v3_t1 obj 0.5058453922211227
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x77_v3_t1 obj 0.49310823190534225
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x78_v3_t1 obj 0.5064183531574702
 x78_v3_t1 one_v3 1.0
 x78_v3_t1 teammax_t1 1.0
 x78_v3_t1 teammin_t1 -1.0
 x78_v3_t1 slots_t1 -1.0
 x78_v3_t1 window_x78 1.0
 x79_v3_t1 obj 0.5709085804084245
 x79_v3_t1 one_v3 1.0
 x79_v3_t1 teammax_t1 1.0
 x79_v3_t1 teammin_t1 -1.0
 x79_v3_t1 slots_t1 -1.0
 x79_v3_t1 window_x79 1.0
 x80_v4_t1 obj 0.9085629851046069
 x80_v4_t1 one_v4 1.0
 x80_v4_t1 teammax_t1 1.0
 x80_v4_t1 teammin_t1 -1.0
 x80_v4_t1 slots_t1 -1.0
 x80_v4_t1 window_x80 1.0
 x81_v4_t1 obj 0.9085629851046069
 x81_v4_t1 one_v4 1.0
 x81_v4_t1 teammax_t1 1.0
 x81_v4_t1 teammin_t1 -1.0
 x81_v4_t1 slots_t1 -1.0
 x81_v4_t1 window_x81 1.0
 x82_v4_t1 obj 0.9085629851046069
 x82_v4_t1 one_v4 1.0
 x82_v4_t1 teammax_t1 1.0
 x82_v4_t1 teammin_t1 -1.0
 x82_v4_t1 slots_t1 -1.0
 x82_v4_t1 window_x82 1.0
 x83_v4_t1 obj 0.9085629851046069
 x83_v4_t1 one_v4 1.0
 x83_v4_t1 teammax_t1 1.0
 x83_v4_t1 teammin_t1 -1.0
 x83_v4_t1 slots_t1 -1.0
 x83_v4_t1 window_x83 1.0
 x84_v4_t1 obj 0.9085629851046069
 x84_v4_t1 one_v4 1.0
 x84_v4_t1 teammax_t1 1.0
 x84_v4_t1 teammin_t1 -1.0
 x84_v4_t1 slots_t1 -1.0
 x84_v4_t1 window_x84 1.0
 x85_v4_t1 obj 0.9085629851046069
 x85_v4_t1 one_v4 1.0
 x85_v4_t1 teammax_t1 1.0
 x85_v4_t1 teammin_t1 -1.0
 x85_v4_t1 slots_t1 -1.0
 x85_v4_t1 window_x85 1.0
 x86_v4_t1 obj 0.9085629851046069
 x86_v4_t1 one_v4 1.0
 x86_v4_t1 teammax_t1 1.0
 x86_v4_t1 teammin_t1 -1.0
 x86_v4_t1 slots_t1 -1.0
 x86_v4_t1 window_x86 1.0
 x87_v4_t1 obj 0.9085629851046069
 x87_v4_t1 one_v4 1.0
 x87_v4_t1 teammax_t1 1.0
 x87_v4_t1 teammin_t1 -1.0
 x87_v4_t1 slots_t1 -1.0
 x87_v4_t1 window_x87 1.0
 x88_v5_t1 obj 0.58303608570238
 x88_v5_t1 one_v5 1.0
 x88_v5_t1 teammax_t1 1.0
 x88_v5_t1 teammin_t1 -1.0
 x88_v5_t1 slots_t1 -1.0
 x88_v5_t1 window_x88 1.0
 x89_v5_t1 obj 0.5692177968086662
 x89_v5_t1 one_v5 1.0
 x89_v5_t1 teammax_t1 1.0
 x89_v5_t1 teammin_t1 -1.0
 x89_v5_t1 slots_t1 -1.0
 x89_v5_t1 window_x89 1.0
 x90_v5_t1 obj 0.6973474340296557
 x90_v5_t1 one_v5 1.0
 x90_v5_t1 teammax_t1 1.0
 x90_v5_t1 teammin_t1 -1.0
 x90_v5_t1 slots_t1 -1.0
 x90_v5_t1 window_x90 1.0
 x91_v5_t1 obj 0.6471173462219932
 x91_v5_t1 one_v5 1.0
 x91_v5_t1 teammax_t1 1.0
 x91_v5_t1 teammin_t1 -1.0
 x91_v5_t1 slots_t1 -1.0
 x91_v5_t1 window_x91 1.0
 x92_v5_t1 obj 0.6186347200777087
 x92_v5_t1 one_v5 1.0
 x92_v5_t1 teammax_t1 1.0
 x92_v5_t1 teammin_t1 -1.0
 x92_v5_t1 slots_t1 -1.0
 x92_v5_t1 window_x92 1.0
 x93_v5_t1 obj 0.5996381149802382
 x93_v5_t1 one_v5 1.0
 x93_v5_t1 teammax_t1 1.0
 x93_v5_t1 teammin_t1 -1.0
 x93_v5_t1 slots_t1 -1.0
 x93_v5_t1 window_x93 1.0
 x94_v5_t1 obj 0.5877854735533659
 x94_v5_t1 one_v5 1.0
 x94_v5_t1 teammax_t1 1.0
 x94_v5_t1 teammin_t1 -1.0
 x94_v5_t1 slots_t1 -1.0
 x94_v5_t1 window_x94 1.0
 x95_v5_t1 obj 0.6756436180832773
 x95_v5_t1 one_v5 1.0
 x95_v5_t1 teammax_t1 1.0
 x95_v5_t1 teammin_t1 -1.0
 x95_v5_t1 slots_t1 -1.0
 x95_v5_t1 window_x95 1.0
 x96_v5_t1 obj 0.6323268688483364
 x96_v5_t1 one_v5 1.0
 x96_v5_t1 teammax_t1 1.0
 x96_v5_t1 teammin_t1 -1.0
 x96_v5_t1 slots_t1 -1.0
 x96_v5_t1 window_x96 1.0
 x97_v0_t2 obj 0.9963000907300454
 x97_v0_t2 one_v0 1.0
 x97_v0_t2 teammax_t2 1.0
 x97_v0_t2 teammin_t2 -1.0
 x97_v0_t2 slots_t2 -1.0
 x97_v0_t2 window_x97 1.0
 x98_v0_t2 obj 0.9446278604435995
 x98_v0_t2 one_v0 1.0
 x98_v0_t2 teammax_t2 1.0
 x98_v0_t2 teammin_t2 -1.0
 x98_v0_t2 slots_t2 -1.0
 x98_v0_t2 window_x98 1.0
 x99_v0_t2 obj 0.9398442317284149
 x99_v0_t2 one_v0 1.0
 x99_v0_t2 teammax_t2 1.0
 x99_v0_t2 teammin_t2 -1.0
 x99_v0_t2 slots_t2 -1.0
 x99_v0_t2 window_x99 1.0
 x100_v0_t2 obj 0.9691610880645982
 x100_v0_t2 one_v0 1.0
 x100_v0_t2 teammax_t2 1.0
 x100_v0_t2 teammin_t2 -1.0
 x100_v0_t2 slots_t2 -1.0
 x100_v0_t2 window_x100 1.0
 x101_v0_t2 obj 1.0716686560957966
 x101_v0_t2 one_v0 1.0
 x101_v0_t2 teammax_t2 1.0
 x101_v0_t2 teammin_t2 -1.0
 x101_v0_t2 slots_t2 -1.0
 x101_v0_t2 window_x101 1.0
 x102_v0_t2 obj 1.3034265351984402
 x102_v0_t2 one_v0 1.0
 x102_v0_t2 teammax_t2 1.0
 x102_v0_t2 teammin_t2 -1.0
 x102_v0_t2 slots_t2 -1.0
 x102_v0_t2 window_x102 1.0
 x103_v0_t2 obj 1.3857056664121976
 x103_v0_t2 one_v0 1.0
 x103_v0_t2 teammax_t2 1.0
 x103_v0_t2 teammin_t2 -1.0
 x103_v0_t2 slots_t2 -1.0
 x103_v0_t2 window_x103 1.0
 x104_v0_t2 obj 1.0722827950045373
 x104_v0_t2 one_v0 1.0
 x104_v0_t2 teammax_t2 1.0
 x104_v0_t2 teammin_t2 -1.0
 x104_v0_t2 slots_t2 -1.0
 x104_v0_t2 window_x104 1.0
 x105_v0_t2 obj 0.9768566417544149
 x105_v0_t2 one_v0 1.0
 x105_v0_t2 teammax_t2 1.0
 x105_v0_t2 teammin_t2 -1.0
 x105_v0_t2 slots_t2 -1.0
 x105_v0_t2 window_x105 1.0
 x106_v0_t2 obj 0.9689000791369677
 x106_v0_t2 one_v0 1.0
 x106_v0_t2 teammax_t2 1.0
 x106_v0_t2 teammin_t2 -1.0
 x106_v0_t2 slots_t2 -1.0
 x106_v0_t2 window_x106 1.0
 x107_v1_t2 obj 0.2916385785756944
 x107_v1_t2 one_v1 1.0
 x107_v1_t2 teammax_t2 1.0
 x107_v1_t2 teammin_t2 -1.0
 x107_v1_t2 slots_t2 -1.0
 x107_v1_t2 window_x107 1.0
 x108_v1_t2 obj 0.2916385785756944
 x108_v1_t2 one_v1 1.0
 x108_v1_t2 teammax_t2 1.0
 x108_v1_t2 teammin_t2 -1.0
 x108_v1_t2 slots_t2 -1.0
 x108_v1_t2 window_x108 1.0
 x109_v1_t2 obj 0.2916385785756944
 x109_v1_t2 one_v1 1.0
 x109_v1_t2 teammax_t2 1.0
 x109_v1_t2 teammin_t2 -1.0
 x109_v1_t2 slots_t2 -1.0
 x109_v1_t2 window_x109 1.0
 x110_v1_t2 obj 0.2916385785756944
 x110_v1_t2 one_v1 1.0
 x110_v1_t2 teammax_t2 1.0
 x110_v1_t2 teammin_t2 -1.0
 x110_v1_t2 slots_t2 -1.0
 x110_v1_t2 window_x110 1.0
 x111_v1_t2 obj 0.2916385785756944
 x111_v1_t2 one_v1 1.0
 x111_v1_t2 teammax_t2 1.0
 x111_v1_t2 teammin_t2 -1.0
 x111_v1_t2 slots_t2 -1.0
 x111_v1_t2 window_x111 1.0
 x112_v1_t2 obj 0.2916385785756944
 x112_v1_t2 one_v1 1.0
 x112_v1_t2 teammax_t2 1.0
 x112_v1_t2 teammin_t2 -1.0
 x112_v1_t2 slots_t2 -1.0
 x112_v1_t2 window_x112 1.0
 x113_v1_t2 obj 0.2916385785756944
 x113_v1_t2 one_v1 1.0
 x113_v1_t2 teammax_t2 1.0
 x113_v1_t2 teammin_t2 -1.0
 x113_v1_t2 slots_t2 -1.0
 x113_v1_t2 window_x113 1.0
 x114_v1_t2 obj 0.2916385785756944
 x114_v1_t2 one_v1 1.0
 x114_v1_t2 teammax_t2 1.0
 x114_v1_t2 teammin_t2 -1.0
 x114_v1_t2 slots_t2 -1.0
 x114_v1_t2 window_x114 1.0
 x115_v2_t2 obj 0.538683843321063
 x115_v2_t2 one_v2 1.0
 x115_v2_t2 teammax_t2 1.0
 x115_v2_t2 teammin_t2 -1.0
 x115_v2_t2 slots_t2 -1.0
 x115_v2_t2 window_x115 1.0
 x116_v2_t2 obj 0.5352429667353498
 x116_v2_t2 one_v2 1.0
 x116_v2_t2 teammax_t2 1.0
 x116_v2_t2 teammin_t2 -1.0
 x116_v2_t2 slots_t2 -1.0
 x116_v2_t2 window_x116 1.0
 x117_v2_t2 obj 0.6197270564265948
 x117_v2_t2 one_v2 1.0
 x117_v2_t2 teammax_t2 1.0
 x117_v2_t2 teammin_t2 -1.0
 x117_v2_t2 slots_t2 -1.0
 x117_v2_t2 window_x117 1.0
 x118_v2_t2 obj 0.5601105486615099
 x118_v2_t2 one_v2 1.0
 x118_v2_t2 teammax_t2 1.0
 x118_v2_t2 teammin_t2 -1.0
 x118_v2_t2 slots_t2 -1.0
 x118_v2_t2 window_x118 1.0
 x119_v2_t2 obj 0.5442783266478014
 x119_v2_t2 one_v2 1.0
 x119_v2_t2 teammax_t2 1.0
 x119_v2_t2 teammin_t2 -1.0
 x119_v2_t2 slots_t2 -1.0
 x119_v2_t2 window_x119 1.0
 x120_v2_t2 obj 0.5453902445402388
 x120_v2_t2 one_v2 1.0
 x120_v2_t2 teammax_t2 1.0
 x120_v2_t2 teammin_t2 -1.0
 x120_v2_t2 slots_t2 -1.0
 x120_v2_t2 window_x120 1.0
 x121_v2_t2 obj 0.5552932198037273
 x121_v2_t2 one_v2 1.0
 x121_v2_t2 teammax_t2 1.0
 x121_v2_t2 teammin_t2 -1.0
 x121_v2_t2 slots_t2 -1.0
 x121_v2_t2 window_x121 1.0
 x122_v2_t2 obj 0.5734931670768924
 x122_v2_t2 one_v2 1.0
 x122_v2_t2 teammax_t2 1.0
 x122_v2_t2 teammin_t2 -1.0
 x122_v2_t2 slots_t2 -1.0
 x122_v2_t2 window_x122 1.0
 x123_v3_t2 obj 0.3345439000719836
 x123_v3_t2 one_v3 1.0
 x123_v3_t2 teammax_t2 1.0
 x123_v3_t2 teammin_t2 -1.0
 x123_v3_t2 slots_t2 -1.0
 x123_v3_t2 window_x123 1.0
 x124_v3_t2 obj 0.3151698814809136
 x124_v3_t2 one_v3 1.0
 x124_v3_t2 teammax_t2 1.0
 x124_v3_t2 teammin_t2 -1.0
 x124_v3_t2 slots_t2 -1.0
 x124_v3_t2 window_x124 1.0
 x125_v3_t2 obj 0.5443099925137539
 x125_v3_t2 one_v3 1.0
 x125_v3_t2 teammax_t2 1.0
 x125_v3_t2 teammin_t2 -1.0
 x125_v3_t2 slots_t2 -1.0
 x125_v3_t2 window_x125 1.0
 x126_v3_t2 obj 0.43159056052652645
 x126_v3_t2 one_v3 1.0
 x126_v3_t2 teammax_t2 1.0
 x126_v3_t2 teammin_t2 -1.0
 x126_v3_t2 slots_t2 -1.0
 x126_v3_t2 window_x126 1.0
 x127_v3_t2 obj 0.377492878320762
 x127_v3_t2 one_v3 1.0
 x127_v3_t2 teammax_t2 1.0
 x127_v3_t2 teammin_t2 -1.0
 x127_v3_t2 slots_t2 -1.0
 x127_v3_t2 window_x127 1.0
 x128_v3_t2 obj 0.34555589686410954
 x128_v3_t2 one_v3 1.0
 x128_v3_t2 teammax_t2 1.0
 x128_v3_t2 teammin_t2 -1.0
 x128_v3_t2 slots_t2 -1.0
 x128_v3_t2 window_x128 1.0
 x129_v3_t2 obj 0.3288123500363011
 x129_v3_t2 one_v3 1.0
 x129_v3_t2 teammax_t2 1.0
 x129_v3_t2 teammin_t2 -1.0
 x129_v3_t2 slots_t2 -1.0
 x129_v3_t2 window_x129 1.0
 x130_v3_t2 obj 0.33970444949440715
 x130_v3_t2 one_v3 1.0
 x130_v3_t2 teammax_t2 1.0
 x130_v3_t2 teammin_t2 -1.0
 x130_v3_t2 slots_t2 -1.0
 x130_v3_t2 window_x130 1.0
 x131_v3_t2 obj 0.3965680235454212
 x131_v3_t2 one_v3 1.0
 x131_v3_t2 teammax_t2 1.0
 x131_v3_t2 teammin_t2 -1.0
 x131_v3_t2 slots_t2 -1.0
 x131_v3_t2 window_x131 1.0
 x132_v4_t2 obj 1.113327826567683
 x132_v4_t2 one_v4 1.0
 x132_v4_t2 teammax_t2 1.0
 x132_v4_t2 teammin_t2 -1.0
 x132_v4_t2 slots_t2 -1.0
 x132_v4_t2 window_x132 1.0
 x133_v4_t2 obj 1.120363931582265
 x133_v4_t2 one_v4 1.0
 x133_v4_t2 teammax_t2 1.0
 x133_v4_t2 teammin_t2 -1.0
 x133_v4_t2 slots_t2 -1.0
 x133_v4_t2 window_x133 1.0
 x134_v4_t2 obj 1.1134818079033069
 x134_v4_t2 one_v4 1.0
 x134_v4_t2 teammax_t2 1.0
 x134_v4_t2 teammin_t2 -1.0
 x134_v4_t2 slots_t2 -1.0
 x134_v4_t2 window_x134 1.0
 x135_v4_t2 obj 1.1097094744189973
 x135_v4_t2 one_v4 1.0
 x135_v4_t2 teammax_t2 1.0
 x135_v4_t2 teammin_t2 -1.0
 x135_v4_t2 slots_t2 -1.0
 x135_v4_t2 window_x135 1.0
 x136_v4_t2 obj 1.1111094513027406
 x136_v4_t2 one_v4 1.0
 x136_v4_t2 teammax_t2 1.0
 x136_v4_t2 teammin_t2 -1.0
 x136_v4_t2 slots_t2 -1.0
 x136_v4_t2 window_x136 1.0
 x137_v4_t2 obj 1.1105868464009383
 x137_v4_t2 one_v4 1.0
 x137_v4_t2 teammax_t2 1.0
 x137_v4_t2 teammin_t2 -1.0
 x137_v4_t2 slots_t2 -1.0
 x137_v4_t2 window_x137 1.0
 x138_v4_t2 obj 1.1899597041445134
 x138_v4_t2 one_v4 1.0
 x138_v4_t2 teammax_t2 1.0
 x138_v4_t2 teammin_t2 -1.0
 x138_v4_t2 slots_t2 -1.0
 x138_v4_t2 window_x138 1.0
 x139_v4_t2 obj 1.1144546533669084
 x139_v4_t2 one_v4 1.0
 x139_v4_t2 teammax_t2 1.0
 x139_v4_t2 teammin_t2 -1.0
 x139_v4_t2 slots_t2 -1.0
 x139_v4_t2 window_x139 1.0
 x140_v4_t2 obj 1.114945033756281
 x140_v4_t2 one_v4 1.0
 x140_v4_t2 teammax_t2 1.0
 x140_v4_t2 teammin_t2 -1.0
 x140_v4_t2 slots_t2 -1.0
 x140_v4_t2 window_x140 1.0
 x141_v5_t2 obj 0.4187531011539799
 x141_v5_t2 one_v5 1.0
 x141_v5_t2 teammax_t2 1.0
 x141_v5_t2 teammin_t2 -1.0
 x141_v5_t2 slots_t2 -1.0
 x141_v5_t2 window_x141 1.0
 x142_v5_t2 obj 0.38862390112449763
 x142_v5_t2 one_v5 1.0
 x142_v5_t2 teammax_t2 1.0
 x142_v5_t2 teammin_t2 -1.0
 x142_v5_t2 slots_t2 -1.0
 x142_v5_t2 window_x142 1.0
 x143_v5_t2 obj 0.5508238494389631
 x143_v5_t2 one_v5 1.0
 x143_v5_t2 teammax_t2 1.0
 x143_v5_t2 teammin_t2 -1.0
 x143_v5_t2 slots_t2 -1.0
 x143_v5_t2 window_x143 1.0
 x144_v5_t2 obj 0.4864522288994507
 x144_v5_t2 one_v5 1.0
 x144_v5_t2 teammax_t2 1.0
 x144_v5_t2 teammin_t2 -1.0
 x144_v5_t2 slots_t2 -1.0
 x144_v5_t2 window_x144 1.0
 x145_v5_t2 obj 0.4559346675617697
 x145_v5_t2 one_v5 1.0
 x145_v5_t2 teammax_t2 1.0
 x145_v5_t2 teammin_t2 -1.0
 x145_v5_t2 slots_t2 -1.0
 x145_v5_t2 window_x145 1.0
 x146_v5_t2 obj 0.4359433148858742
 x146_v5_t2 one_v5 1.0
 x146_v5_t2 teammax_t2 1.0
 x146_v5_t2 teammin_t2 -1.0
 x146_v5_t2 slots_t2 -1.0
 x146_v5_t2 window_x146 1.0
 x147_v5_t2 obj 0.4224095939447756
 x147_v5_t2 one_v5 1.0
 x147_v5_t2 teammax_t2 1.0
 x147_v5_t2 teammin_t2 -1.0
 x147_v5_t2 slots_t2 -1.0
 x147_v5_t2 window_x147 1.0
 x148_v5_t2 obj 0.5060379292450013
 x148_v5_t2 one_v5 1.0
 x148_v5_t2 teammax_t2 1.0
 x148_v5_t2 teammin_t2 -1.0
 x148_v5_t2 slots_t2 -1.0
 x148_v5_t2 window_x148 1.0
 x149_v5_t2 obj 0.4341075233948569
 x149_v5_t2 one_v5 1.0
 x149_v5_t2 teammax_t2 1.0
 x149_v5_t2 teammin_t2 -1.0
 x149_v5_t2 slots_t2 -1.0
 x149_v5_t2 window_x149 1.0
 x150_v0_t0 obj 0.5934741490675726
 x150_v0_t0 one_v0 1.0
 x150_v0_t0 teammax_t0 1.0
 x150_v0_t0 teammin_t0 -1.0
 x150_v0_t0 slots_t0 -1.0
 x150_v0_t0 window_x150 1.0
 x151_v0_t0 obj 0.6340270765375503
 x151_v0_t0 one_v0 1.0
 x151_v0_t0 teammax_t0 1.0
 x151_v0_t0 teammin_t0 -1.0
 x151_v0_t0 slots_t0 -1.0
 x151_v0_t0 window_x151 1.0
 x152_v0_t0 obj 0.7130382937298083
 x152_v0_t0 one_v0 1.0
 x152_v0_t0 teammax_t0 1.0
 x152_v0_t0 teammin_t0 -1.0
 x152_v0_t0 slots_t0 -1.0
 x152_v0_t0 window_x152 1.0
 x153_v0_t0 obj 0.7174097648389547
 x153_v0_t0 one_v0 1.0
 x153_v0_t0 teammax_t0 1.0
 x153_v0_t0 teammin_t0 -1.0
 x153_v0_t0 slots_t0 -1.0
 x153_v0_t0 window_x153 1.0
 x154_v0_t0 obj 0.753924670185272
 x154_v0_t0 one_v0 1.0
 x154_v0_t0 teammax_t0 1.0
 x154_v0_t0 teammin_t0 -1.0
 x154_v0_t0 slots_t0 -1.0
 x154_v0_t0 window_x154 1.0
 x155_v1_t0 obj 0.19719532857641484
 x155_v1_t0 one_v1 1.0
 x155_v1_t0 teammax_t0 1.0
 x155_v1_t0 teammin_t0 -1.0
 x155_v1_t0 slots_t0 -1.0
 x155_v1_t0 window_x155 1.0
 x156_v1_t0 obj 0.19719532857641484
 x156_v1_t0 one_v1 1.0
 x156_v1_t0 teammax_t0 1.0
 x156_v1_t0 teammin_t0 -1.0
 x156_v1_t0 slots_t0 -1.0
 x156_v1_t0 window_x156 1.0
 x157_v1_t0 obj 0.19719532857641484
 x157_v1_t0 one_v1 1.0
 x157_v1_t0 teammax_t0 1.0
 x157_v1_t0 teammin_t0 -1.0
 x157_v1_t0 slots_t0 -1.0
 x157_v1_t0 window_x157 1.0
 x158_v1_t0 obj 0.19719532857641484
 x158_v1_t0 one_v1 1.0
 x158_v1_t0 teammax_t0 1.0
 x158_v1_t0 teammin_t0 -1.0
 x158_v1_t0 slots_t0 -1.0
 x158_v1_t0 window_x158 1.0
 x159_v1_t0 obj 0.19719532857641484
 x159_v1_t0 one_v1 1.0
 x159_v1_t0 teammax_t0 1.0
 x159_v1_t0 teammin_t0 -1.0
 x159_v1_t0 slots_t0 -1.0
 x159_v1_t0 window_x159 1.0
 x160_v2_t0 obj 0.6752902019565198
 x160_v2_t0 one_v2 1.0
 x160_v2_t0 teammax_t0 1.0
 x160_v2_t0 teammin_t0 -1.0
 x160_v2_t0 slots_t0 -1.0
 x160_v2_t0 window_x160 1.0
 x161_v2_t0 obj 0.6753036754574094
 x161_v2_t0 one_v2 1.0
 x161_v2_t0 teammax_t0 1.0
 x161_v2_t0 teammin_t0 -1.0
 x161_v2_t0 slots_t0 -1.0
 x161_v2_t0 window_x161 1.0
 x162_v2_t0 obj 0.7009872654719004
 x162_v2_t0 one_v2 1.0
 x162_v2_t0 teammax_t0 1.0
 x162_v2_t0 teammin_t0 -1.0
 x162_v2_t0 slots_t0 -1.0
 x162_v2_t0 window_x162 1.0
 x163_v2_t0 obj 0.7009872654719004
 x163_v2_t0 one_v2 1.0
 x163_v2_t0 teammax_t0 1.0
 x163_v2_t0 teammin_t0 -1.0
 x163_v2_t0 slots_t0 -1.0
 x163_v2_t0 window_x163 1.0
 x164_v2_t0 obj 0.9017913193981475
 x164_v2_t0 one_v2 1.0
 x164_v2_t0 teammax_t0 1.0
 x164_v2_t0 teammin_t0 -1.0
 x164_v2_t0 slots_t0 -1.0
 x164_v2_t0 window_x164 1.0
 x165_v3_t0 obj 0.38221665763153395
 x165_v3_t0 one_v3 1.0
 x165_v3_t0 teammax_t0 1.0
 x165_v3_t0 teammin_t0 -1.0
 x165_v3_t0 slots_t0 -1.0
 x165_v3_t0 window_x165 1.0
 x166_v3_t0 obj 0.3961864640178176
 x166_v3_t0 one_v3 1.0
 x166_v3_t0 teammax_t0 1.0
 x166_v3_t0 teammin_t0 -1.0
 x166_v3_t0 slots_t0 -1.0
 x166_v3_t0 window_x166 1.0
 x167_v3_t0 obj 0.3961864640178176
 x167_v3_t0 one_v3 1.0
 x167_v3_t0 teammax_t0 1.0
 x167_v3_t0 teammin_t0 -1.0
 x167_v3_t0 slots_t0 -1.0
 x167_v3_t0 window_x167 1.0
 x168_v3_t0 obj 0.3961864640178176
 x168_v3_t0 one_v3 1.0
 x168_v3_t0 teammax_t0 1.0
 x168_v3_t0 teammin_t0 -1.0
 x168_v3_t0 slots_t0 -1.0
 x168_v3_t0 window_x168 1.0
 x169_v3_t0 obj 0.3961864640178176
 x169_v3_t0 one_v3 1.0
 x169_v3_t0 teammax_t0 1.0
 x169_v3_t0 teammin_t0 -1.0
 x169_v3_t0 slots_t0 -1.0
 x169_v3_t0 window_x169 1.0
 x170_v4_t0 obj 1.1902938670375396
 x170_v4_t0 one_v4 1.0
 x170_v4_t0 teammax_t0 1.0
 x170_v4_t0 teammin_t0 -1.0
 x170_v4_t0 slots_t0 -1.0
 x170_v4_t0 window_x170 1.0
 x171_v4_t0 obj 1.1902938670375396
 x171_v4_t0 one_v4 1.0
 x171_v4_t0 teammax_t0 1.0
 x171_v4_t0 teammin_t0 -1.0
 x171_v4_t0 slots_t0 -1.0
 x171_v4_t0 window_x171 1.0
 x172_v4_t0 obj 1.1902938670375396
 x172_v4_t0 one_v4 1.0
 x172_v4_t0 teammax_t0 1.0
 x172_v4_t0 teammin_t0 -1.0
 x172_v4_t0 slots_t0 -1.0
 x172_v4_t0 window_x172 1.0
 x173_v4_t0 obj 1.1902938670375396
 x173_v4_t0 one_v4 1.0
 x173_v4_t0 teammax_t0 1.0
 x173_v4_t0 teammin_t0 -1.0
 x173_v4_t0 slots_t0 -1.0
 x173_v4_t0 window_x173 1.0
 x174_v4_t0 obj 1.1902938670375396
 x174_v4_t0 one_v4 1.0
 x174_v4_t0 teammax_t0 1.0
 x174_v4_t0 teammin_t0 -1.0
 x174_v4_t0 slots_t0 -1.0
 x174_v4_t0 window_x174 1.0
 x175_v5_t0 obj 0.5168521208209174
 x175_v5_t0 one_v5 1.0
 x175_v5_t0 teammax_t0 1.0
 x175_v5_t0 teammin_t0 -1.0
 x175_v5_t0 slots_t0 -1.0
 x175_v5_t0 window_x175 1.0
 x176_v5_t0 obj 0.5078225171718702
 x176_v5_t0 one_v5 1.0
 x176_v5_t0 teammax_t0 1.0
 x176_v5_t0 teammin_t0 -1.0
 x176_v5_t0 slots_t0 -1.0
 x176_v5_t0 window_x176 1.0
 x177_v5_t0 obj 0.5268311101032757
 x177_v5_t0 one_v5 1.0
 x177_v5_t0 teammax_t0 1.0
 x177_v5_t0 teammin_t0 -1.0
 x177_v5_t0 slots_t0 -1.0
 x177_v5_t0 window_x177 1.0
 x178_v5_t0 obj 0.5163400490247275
 x178_v5_t0 one_v5 1.0
 x178_v5_t0 teammax_t0 1.0
 x178_v5_t0 teammin_t0 -1.0
 x178_v5_t0 slots_t0 -1.0
 x178_v5_t0 window_x178 1.0
 x179_v5_t0 obj 0.5141019515516749
 x179_v5_t0 one_v5 1.0
 x179_v5_t0 teammax_t0 1.0
 x179_v5_t0 teammin_t0 -1.0
 x179_v5_t0 slots_t0 -1.0
 x179_v5_t0 window_x179 1.0
 x180_v0_t1 obj 0.8932935018984539
 x180_v0_t1 one_v0 1.0
 x180_v0_t1 teammax_t1 1.0
 x180_v0_t1 teammin_t1 -1.0
 x180_v0_t1 slots_t1 -1.0
 x180_v0_t1 window_x180 1.0
 x181_v0_t1 obj 0.9354741504360788
 x181_v0_t1 one_v0 1.0
 x181_v0_t1 teammax_t1 1.0
 x181_v0_t1 teammin_t1 -1.0
 x181_v0_t1 slots_t1 -1.0
 x181_v0_t1 window_x181 1.0
 x182_v0_t1 obj 1.0030951673765602
 x182_v0_t1 one_v0 1.0
 x182_v0_t1 teammax_t1 1.0
 x182_v0_t1 teammin_t1 -1.0
 x182_v0_t1 slots_t1 -1.0
 x182_v0_t1 window_x182 1.0
 x183_v0_t1 obj 1.045275815914185
 x183_v0_t1 one_v0 1.0
 x183_v0_t1 teammax_t1 1.0
 x183_v0_t1 teammin_t1 -1.0
 x183_v0_t1 slots_t1 -1.0
 x183_v0_t1 window_x183 1.0
 x184_v0_t1 obj 1.1176886233087209
 x184_v0_t1 one_v0 1.0
 x184_v0_t1 teammax_t1 1.0
 x184_v0_t1 teammin_t1 -1.0
 x184_v0_t1 slots_t1 -1.0
 x184_v0_t1 window_x184 1.0
 x185_v1_t1 obj 0.5198248763888353
 x185_v1_t1 one_v1 1.0
 x185_v1_t1 teammax_t1 1.0
 x185_v1_t1 teammin_t1 -1.0
 x185_v1_t1 slots_t1 -1.0
 x185_v1_t1 window_x185 1.0
 x186_v1_t1 obj 0.5198248763888353
 x186_v1_t1 one_v1 1.0
 x186_v1_t1 teammax_t1 1.0
 x186_v1_t1 teammin_t1 -1.0
 x186_v1_t1 slots_t1 -1.0
 x186_v1_t1 window_x186 1.0
 x187_v1_t1 obj 0.5198248763888353
 x187_v1_t1 one_v1 1.0
 x187_v1_t1 teammax_t1 1.0
 x187_v1_t1 teammin_t1 -1.0
 x187_v1_t1 slots_t1 -1.0
 x187_v1_t1 window_x187 1.0
 x188_v1_t1 obj 0.5198248763888353
 x188_v1_t1 one_v1 1.0
 x188_v1_t1 teammax_t1 1.0
 x188_v1_t1 teammin_t1 -1.0
 x188_v1_t1 slots_t1 -1.0
 x188_v1_t1 window_x188 1.0
 x189_v1_t1 obj 0.5198248763888353
 x189_v1_t1 one_v1 1.0
 x189_v1_t1 teammax_t1 1.0
 x189_v1_t1 teammin_t1 -1.0
 x189_v1_t1 slots_t1 -1.0
 x189_v1_t1 window_x189 1.0
 x190_v2_t1 obj 0.8236251958419242
 x190_v2_t1 one_v2 1.0
 x190_v2_t1 teammax_t1 1.0
 x190_v2_t1 teammin_t1 -1.0
 x190_v2_t1 slots_t1 -1.0
 x190_v2_t1 window_x190 1.0
 x191_v2_t1 obj 0.8409770045618027
 x191_v2_t1 one_v2 1.0
 x191_v2_t1 teammax_t1 1.0
 x191_v2_t1 teammin_t1 -1.0
 x191_v2_t1 slots_t1 -1.0
 x191_v2_t1 window_x191 1.0
 x192_v2_t1 obj 0.9122636665204227
 x192_v2_t1 one_v2 1.0
 x192_v2_t1 teammax_t1 1.0
 x192_v2_t1 teammin_t1 -1.0
 x192_v2_t1 slots_t1 -1.0
 x192_v2_t1 window_x192 1.0
 x193_v2_t1 obj 1.1438703399062076
 x193_v2_t1 one_v2 1.0
 x193_v2_t1 teammax_t1 1.0
 x193_v2_t1 teammin_t1 -1.0
 x193_v2_t1 slots_t1 -1.0
 x193_v2_t1 window_x193 1.0
 x194_v2_t1 obj 1.2166121946347044
 x194_v2_t1 one_v2 1.0
 x194_v2_t1 teammax_t1 1.0
 x194_v2_t1 teammin_t1 -1.0
 x194_v2_t1 slots_t1 -1.0
 x194_v2_t1 window_x194 1.0
 x195_v3_t1 obj 0.5350524002705804
 x195_v3_t1 one_v3 1.0
 x195_v3_t1 teammax_t1 1.0
 x195_v3_t1 teammin_t1 -1.0
 x195_v3_t1 slots_t1 -1.0
 x195_v3_t1 window_x195 1.0
 x196_v3_t1 obj 0.5160997070447249
 x196_v3_t1 one_v3 1.0
 x196_v3_t1 teammax_t1 1.0
 x196_v3_t1 teammin_t1 -1.0
 x196_v3_t1 slots_t1 -1.0
 x196_v3_t1 window_x196 1.0
 x197_v3_t1 obj 0.5168614086222337
 x197_v3_t1 one_v3 1.0
 x197_v3_t1 teammax_t1 1.0
 x197_v3_t1 teammin_t1 -1.0
 x197_v3_t1 slots_t1 -1.0
 x197_v3_t1 window_x197 1.0
 x198_v3_t1 obj 0.5333961199201118
 x198_v3_t1 one_v3 1.0
 x198_v3_t1 teammax_t1 1.0
 x198_v3_t1 teammin_t1 -1.0
 x198_v3_t1 slots_t1 -1.0
 x198_v3_t1 window_x198 1.0
 x199_v3_t1 obj 0.5341578214976206
 x199_v3_t1 one_v3 1.0
 x199_v3_t1 teammax_t1 1.0
 x199_v3_t1 teammin_t1 -1.0
 x199_v3_t1 slots_t1 -1.0
 x199_v3_t1 window_x199 1.0
 x200_v4_t1 obj 0.9085629851046069
 x200_v4_t1 one_v4 1.0
 x200_v4_t1 teammax_t1 1.0
 x200_v4_t1 teammin_t1 -1.0
 x200_v4_t1 slots_t1 -1.0
 x200_v4_t1 window_x200 1.0
 x201_v4_t1 obj 0.9085629851046069
 x201_v4_t1 one_v4 1.0
 x201_v4_t1 teammax_t1 1.0
 x201_v4_t1 teammin_t1 -1.0
 x201_v4_t1 slots_t1 -1.0
 x201_v4_t1 window_x201 1.0
 x202_v4_t1 obj 0.9085629851046069
 x202_v4_t1 one_v4 1.0
 x202_v4_t1 teammax_t1 1.0
 x202_v4_t1 teammin_t1 -1.0
 x202_v4_t1 slots_t1 -1.0
 x202_v4_t1 window_x202 1.0
 x203_v4_t1 obj 0.9085629851046069
 x203_v4_t1 one_v4 1.0
 x203_v4_t1 teammax_t1 1.0
 x203_v4_t1 teammin_t1 -1.0
 x203_v4_t1 slots_t1 -1.0
 x203_v4_t1 window_x203 1.0
 x204_v4_t1 obj 0.9085629851046069
 x204_v4_t1 one_v4 1.0
 x204_v4_t1 teammax_t1 1.0
 x204_v4_t1 teammin_t1 -1.0
 x204_v4_t1 slots_t1 -1.0
 x204_v4_t1 window_x204 1.0
 x205_v5_t1 obj 0.6336839038857331
 x205_v5_t1 one_v5 1.0
 x205_v5_t1 teammax_t1 1.0
 x205_v5_t1 teammin_t1 -1.0
 x205_v5_t1 slots_t1 -1.0
 x205_v5_t1 window_x205 1.0
 x206_v5_t1 obj 0.6331718320895435
 x206_v5_t1 one_v5 1.0
 x206_v5_t1 teammax_t1 1.0
 x206_v5_t1 teammin_t1 -1.0
 x206_v5_t1 slots_t1 -1.0
 x206_v5_t1 window_x206 1.0
 x207_v5_t1 obj 0.6509454077643244
 x207_v5_t1 one_v5 1.0
 x207_v5_t1 teammax_t1 1.0
 x207_v5_t1 teammin_t1 -1.0
 x207_v5_t1 slots_t1 -1.0
 x207_v5_t1 window_x207 1.0
 x208_v5_t1 obj 0.6504333359681347
 x208_v5_t1 one_v5 1.0
 x208_v5_t1 teammax_t1 1.0
 x208_v5_t1 teammin_t1 -1.0
 x208_v5_t1 slots_t1 -1.0
 x208_v5_t1 window_x208 1.0
 x209_v5_t1 obj 0.7223204272712027
 x209_v5_t1 one_v5 1.0
 x209_v5_t1 teammax_t1 1.0
 x209_v5_t1 teammin_t1 -1.0
 x209_v5_t1 slots_t1 -1.0
 x209_v5_t1 window_x209 1.0
 x210_v0_t2 obj 1.0781566148672241
 x210_v0_t2 one_v0 1.0
 x210_v0_t2 teammax_t2 1.0
 x210_v0_t2 teammin_t2 -1.0
 x210_v0_t2 slots_t2 -1.0
 x210_v0_t2 window_x210 1.0
 x211_v0_t2 obj 1.120337263404849
 x211_v0_t2 one_v0 1.0
 x211_v0_t2 teammax_t2 1.0
 x211_v0_t2 teammin_t2 -1.0
 x211_v0_t2 slots_t2 -1.0
 x211_v0_t2 window_x211 1.0
 x212_v0_t2 obj 1.1300011630100282
 x212_v0_t2 one_v0 1.0
 x212_v0_t2 teammax_t2 1.0
 x212_v0_t2 teammin_t2 -1.0
 x212_v0_t2 slots_t2 -1.0
 x212_v0_t2 window_x212 1.0
 x213_v0_t2 obj 1.1708846995932651
 x213_v0_t2 one_v0 1.0
 x213_v0_t2 teammax_t2 1.0
 x213_v0_t2 teammin_t2 -1.0
 x213_v0_t2 slots_t2 -1.0
 x213_v0_t2 window_x213 1.0
 x214_v0_t2 obj 1.52756476580623
 x214_v0_t2 one_v0 1.0
 x214_v0_t2 teammax_t2 1.0
 x214_v0_t2 teammin_t2 -1.0
 x214_v0_t2 slots_t2 -1.0
 x214_v0_t2 window_x214 1.0
 x215_v1_t2 obj 0.2916385785756944
 x215_v1_t2 one_v1 1.0
 x215_v1_t2 teammax_t2 1.0
 x215_v1_t2 teammin_t2 -1.0
 x215_v1_t2 slots_t2 -1.0
 x215_v1_t2 window_x215 1.0
 x216_v1_t2 obj 0.2916385785756944
 x216_v1_t2 one_v1 1.0
 x216_v1_t2 teammax_t2 1.0
 x216_v1_t2 teammin_t2 -1.0
 x216_v1_t2 slots_t2 -1.0
 x216_v1_t2 window_x216 1.0
 x217_v1_t2 obj 0.2916385785756944
 x217_v1_t2 one_v1 1.0
 x217_v1_t2 teammax_t2 1.0
 x217_v1_t2 teammin_t2 -1.0
 x217_v1_t2 slots_t2 -1.0
 x217_v1_t2 window_x217 1.0
 x218_v1_t2 obj 0.2916385785756944
 x218_v1_t2 one_v1 1.0
 x218_v1_t2 teammax_t2 1.0
 x218_v1_t2 teammin_t2 -1.0
 x218_v1_t2 slots_t2 -1.0
 x218_v1_t2 window_x218 1.0
 x219_v1_t2 obj 0.2916385785756944
 x219_v1_t2 one_v1 1.0
 x219_v1_t2 teammax_t2 1.0
 x219_v1_t2 teammin_t2 -1.0
 x219_v1_t2 slots_t2 -1.0
 x219_v1_t2 window_x219 1.0
 x220_v2_t2 obj 0.6049345475771042
 x220_v2_t2 one_v2 1.0
 x220_v2_t2 teammax_t2 1.0
 x220_v2_t2 teammin_t2 -1.0
 x220_v2_t2 slots_t2 -1.0
 x220_v2_t2 window_x220 1.0
 x221_v2_t2 obj 0.7039919900563316
 x221_v2_t2 one_v2 1.0
 x221_v2_t2 teammax_t2 1.0
 x221_v2_t2 teammin_t2 -1.0
 x221_v2_t2 slots_t2 -1.0
 x221_v2_t2 window_x221 1.0
 x222_v2_t2 obj 0.9146490469209447
 x222_v2_t2 one_v2 1.0
 x222_v2_t2 teammax_t2 1.0
 x222_v2_t2 teammin_t2 -1.0
 x222_v2_t2 slots_t2 -1.0
 x222_v2_t2 window_x222 1.0
 x223_v2_t2 obj 1.0794189262029916
 x223_v2_t2 one_v2 1.0
 x223_v2_t2 teammax_t2 1.0
 x223_v2_t2 teammin_t2 -1.0
 x223_v2_t2 slots_t2 -1.0
 x223_v2_t2 window_x223 1.0
 x224_v2_t2 obj 1.1412432263371348
 x224_v2_t2 one_v2 1.0
 x224_v2_t2 teammax_t2 1.0
 x224_v2_t2 teammin_t2 -1.0
 x224_v2_t2 slots_t2 -1.0
 x224_v2_t2 window_x224 1.0
 x225_v3_t2 obj 0.3966828296565663
 x225_v3_t2 one_v3 1.0
 x225_v3_t2 teammax_t2 1.0
 x225_v3_t2 teammin_t2 -1.0
 x225_v3_t2 slots_t2 -1.0
 x225_v3_t2 window_x225 1.0
 x226_v3_t2 obj 0.39744453123407514
 x226_v3_t2 one_v3 1.0
 x226_v3_t2 teammax_t2 1.0
 x226_v3_t2 teammin_t2 -1.0
 x226_v3_t2 slots_t2 -1.0
 x226_v3_t2 window_x226 1.0
 x227_v3_t2 obj 0.6011593570713487
 x227_v3_t2 one_v3 1.0
 x227_v3_t2 teammax_t2 1.0
 x227_v3_t2 teammin_t2 -1.0
 x227_v3_t2 slots_t2 -1.0
 x227_v3_t2 window_x227 1.0
 x228_v3_t2 obj 0.5968609067544981
 x228_v3_t2 one_v3 1.0
 x228_v3_t2 teammax_t2 1.0
 x228_v3_t2 teammin_t2 -1.0
 x228_v3_t2 slots_t2 -1.0
 x228_v3_t2 window_x228 1.0
 x229_v3_t2 obj 0.6074728838941417
 x229_v3_t2 one_v3 1.0
 x229_v3_t2 teammax_t2 1.0
 x229_v3_t2 teammin_t2 -1.0
 x229_v3_t2 slots_t2 -1.0
 x229_v3_t2 window_x229 1.0
 x230_v4_t2 obj 1.0587124373731966
 x230_v4_t2 one_v4 1.0
 x230_v4_t2 teammax_t2 1.0
 x230_v4_t2 teammin_t2 -1.0
 x230_v4_t2 slots_t2 -1.0
 x230_v4_t2 window_x230 1.0
 x231_v4_t2 obj 1.0587124373731966
 x231_v4_t2 one_v4 1.0
 x231_v4_t2 teammax_t2 1.0
 x231_v4_t2 teammin_t2 -1.0
 x231_v4_t2 slots_t2 -1.0
 x231_v4_t2 window_x231 1.0
 x232_v4_t2 obj 1.7504731801127098
 x232_v4_t2 one_v4 1.0
 x232_v4_t2 teammax_t2 1.0
 x232_v4_t2 teammin_t2 -1.0
 x232_v4_t2 slots_t2 -1.0
 x232_v4_t2 window_x232 1.0
 x233_v4_t2 obj 1.7504731801127098
 x233_v4_t2 one_v4 1.0
 x233_v4_t2 teammax_t2 1.0
 x233_v4_t2 teammin_t2 -1.0
 x233_v4_t2 slots_t2 -1.0
 x233_v4_t2 window_x233 1.0
 x234_v4_t2 obj 1.3544873229983312
 x234_v4_t2 one_v4 1.0
 x234_v4_t2 teammax_t2 1.0
 x234_v4_t2 teammin_t2 -1.0
 x234_v4_t2 slots_t2 -1.0
 x234_v4_t2 window_x234 1.0
 x235_v5_t2 obj 0.5144033509349429
 x235_v5_t2 one_v5 1.0
 x235_v5_t2 teammax_t2 1.0
 x235_v5_t2 teammin_t2 -1.0
 x235_v5_t2 slots_t2 -1.0
 x235_v5_t2 window_x235 1.0
 x236_v5_t2 obj 0.5138912791387532
 x236_v5_t2 one_v5 1.0
 x236_v5_t2 teammax_t2 1.0
 x236_v5_t2 teammin_t2 -1.0
 x236_v5_t2 slots_t2 -1.0
 x236_v5_t2 window_x236 1.0
 x237_v5_t2 obj 0.5397395995429544
 x237_v5_t2 one_v5 1.0
 x237_v5_t2 teammax_t2 1.0
 x237_v5_t2 teammin_t2 -1.0
 x237_v5_t2 slots_t2 -1.0
 x237_v5_t2 window_x237 1.0
 x238_v5_t2 obj 0.6753449650087855
 x238_v5_t2 one_v5 1.0
 x238_v5_t2 teammax_t2 1.0
 x238_v5_t2 teammin_t2 -1.0
 x238_v5_t2 slots_t2 -1.0
 x238_v5_t2 window_x238 1.0
 x239_v5_t2 obj 0.7252772166011408
 x239_v5_t2 one_v5 1.0
 x239_v5_t2 teammax_t2 1.0
 x239_v5_t2 teammin_t2 -1.0
 x239_v5_t2 slots_t2 -1.0
 x239_v5_t2 window_x239 1.0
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
 tot_t0_0 window_x40 -1.0
 tot_t0_0 window_x41 -1.0
 tot_t0_0 window_x42 -1.0
 tot_t0_0 window_x43 -1.0
 tot_t0_0 window_x44 -1.0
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
 tot_t1_0 window_x180 -1.0
 tot_t1_0 window_x181 -1.0
 tot_t1_0 window_x182 -1.0
 tot_t1_0 window_x183 -1.0
 tot_t1_0 window_x184 -1.0
 tot_t1_0 window_x185 -1.0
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
 tot_t2_0 window_x117 -1.0
 tot_t2_0 window_x118 -1.0
 tot_t2_0 window_x119 -1.0
 tot_t2_0 window_x120 -1.0
 tot_t2_0 window_x121 -1.0
 tot_t2_0 window_x122 -1.0
 tot_t2_0 window_x123 -1.0
 tot_t2_0 window_x124 -1.0
 tot_t2_0 window_x125 -1.0
 tot_t2_0 window_x126 -1.0
 tot_t2_0 window_x127 -1.0
 tot_t2_0 window_x128 -1.0
 tot_t2_0 window_x129 -1.0
 tot_t2_0 window_x130 -1.0
 tot_t2_0 window_x131 -1.0
 tot_t2_0 window_x132 -1.0
 tot_t2_0 window_x133 -1.0
 tot_t2_0 window_x134 -1.0
 tot_t2_0 window_x135 -1.0
 tot_t2_0 window_x136 -1.0
 tot_t2_0 window_x137 -1.0
 tot_t2_0 window_x138 -1.0
 tot_t2_0 window_x139 -1.0
 tot_t2_0 window_x140 -1.0
 tot_t2_0 window_x141 -1.0
 tot_t2_0 window_x142 -1.0
 tot_t2_0 window_x143 -1.0
 tot_t2_0 window_x144 -1.0
 tot_t2_0 window_x145 -1.0
 tot_t2_0 window_x146 -1.0
 tot_t2_0 window_x147 -1.0
 tot_t2_0 window_x148 -1.0
 tot_t2_0 window_x149 -1.0
 tot_t2_0 window_x210 -1.0
 tot_t2_0 window_x211 -1.0
 tot_t2_0 window_x212 -1.0
 tot_t2_0 window_x213 -1.0
 tot_t2_0 window_x214 -1.0
 tot_t2_0 window_x215 -1.0
 tot_t2_0 window_x216 -1.0
 tot_t2_0 window_x217 -1.0
 tot_t2_0 window_x218 -1.0
 tot_t2_0 window_x219 -1.0
 tot_t2_0 window_x220 -1.0
 tot_t2_0 window_x221 -1.0
 tot_t2_0 window_x222 -1.0
 tot_t2_0 window_x223 -1.0
 tot_t2_0 window_x224 -1.0
 tot_t2_0 window_x225 -1.0
 tot_t2_0 window_x226 -1.0
 tot_t2_0 window_x227 -1.0
 tot_t2_0 window_x228 -1.0
 tot_t2_0 window_x229 -1.0
 tot_t2_0 window_x230 -1.0
 tot_t2_0 window_x231 -1.0
 tot_t2_0 window_x232 -1.0
 tot_t2_0 window_x233 -1.0
 tot_t2_0 window_x234 -1.0
 tot_t2_0 window_x235 -1.0
 tot_t2_0 window_x236 -1.0
 tot_t2_0 window_x237 -1.0
 tot_t2_0 window_x238 -1.0
 tot_t2_0 window_x239 -1.0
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
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v2_t0
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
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
 BV bnd x44_v5_t0
 BV bnd x45_v0_t1
 BV bnd x46_v0_t1
 BV bnd x47_v0_t1
 BV bnd x48_v0_t1
 BV bnd x49_v0_t1
 BV bnd x50_v0_t1
 BV bnd x51_v0_t1
 BV bnd x52_v0_t1
 BV bnd x53_v1_t1
 BV bnd x54_v1_t1
 BV bnd x55_v1_t1
 BV bnd x56_v1_t1
 BV bnd x57_v1_t1
 BV bnd x58_v1_t1
 BV bnd x59_v1_t1
 BV bnd x60_v1_t1
 BV bnd x61_v1_t1
 BV bnd x62_v1_t1
 BV bnd x63_v2_t1
 BV bnd x64_v2_t1
 BV bnd x65_v2_t1
 BV bnd x66_v2_t1
 BV bnd x67_v2_t1
 BV bnd x68_v2_t1
 BV bnd x69_v2_t1
 BV bnd x70_v2_t1
 BV bnd x71_v3_t1
 BV bnd x72_v3_t1
 BV bnd x73_v3_t1
 BV bnd x74_v3_t1
 BV bnd x75_v3_t1
 BV bnd x76_v3_t1
 BV bnd x77_v3_t1
 BV bnd x78_v3_t1
 BV bnd x79_v3_t1
 BV bnd x80_v4_t1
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
 BV bnd x96_v5_t1
 BV bnd x97_v0_t2
 BV bnd x98_v0_t2
 BV bnd x99_v0_t2
 BV bnd x100_v0_t2
 BV bnd x101_v0_t2
 BV bnd x102_v0_t2
 BV bnd x103_v0_t2
 BV bnd x104_v0_t2
 BV bnd x105_v0_t2
 BV bnd x106_v0_t2
 BV bnd x107_v1_t2
 BV bnd x108_v1_t2
 BV bnd x109_v1_t2
 BV bnd x110_v1_t2
 BV bnd x111_v1_t2
 BV bnd x112_v1_t2
 BV bnd x113_v1_t2
 BV bnd x114_v1_t2
 BV bnd x115_v2_t2
 BV bnd x116_v2_t2
 BV bnd x117_v2_t2
 BV bnd x118_v2_t2
 BV bnd x119_v2_t2
 BV bnd x120_v2_t2
 BV bnd x121_v2_t2
 BV bnd x122_v2_t2
 BV bnd x123_v3_t2
 BV bnd x124_v3_t2
 BV bnd x125_v3_t2
 BV bnd x126_v3_t2
 BV bnd x127_v3_t2
 BV bnd x128_v3_t2
 BV bnd x129_v3_t2
 BV bnd x130_v3_t2
 BV bnd x131_v3_t2
 BV bnd x132_v4_t2
 BV bnd x133_v4_t2
 BV bnd x134_v4_t2
 BV bnd x135_v4_t2
 BV bnd x136_v4_t2
 BV bnd x137_v4_t2
 BV bnd x138_v4_t2
 BV bnd x139_v4_t2
 BV bnd x140_v4_t2
 BV bnd x141_v5_t2
 BV bnd x142_v5_t2
 BV bnd x143_v5_t2
 BV bnd x144_v5_t2
 BV bnd x145_v5_t2
 BV bnd x146_v5_t2
 BV bnd x147_v5_t2
 BV bnd x148_v5_t2
 BV bnd x149_v5_t2
 BV bnd x150_v0_t0
 BV bnd x151_v0_t0
 BV bnd x152_v0_t0
 BV bnd x153_v0_t0
 BV bnd x154_v0_t0
 BV bnd x155_v1_t0
 BV bnd x156_v1_t0
 BV bnd x157_v1_t0
 BV bnd x158_v1_t0
 BV bnd x159_v1_t0
 BV bnd x160_v2_t0
 BV bnd x161_v2_t0
 BV bnd x162_v2_t0
 BV bnd x163_v2_t0
 BV bnd x164_v2_t0
 BV bnd x165_v3_t0
 BV bnd x166_v3_t0
 BV bnd x167_v3_t0
 BV bnd x168_v3_t0
 BV bnd x169_v3_t0
 BV bnd x170_v4_t0
 BV bnd x171_v4_t0
 BV bnd x172_v4_t0
 BV bnd x173_v4_t0
 BV bnd x174_v4_t0
 BV bnd x175_v5_t0
 BV bnd x176_v5_t0
 BV bnd x177_v5_t0
 BV bnd x178_v5_t0
 BV bnd x179_v5_t0
 BV bnd x180_v0_t1
 BV bnd x181_v0_t1
 BV bnd x182_v0_t1
 BV bnd x183_v0_t1
 BV bnd x184_v0_t1
 BV bnd x185_v1_t1
 BV bnd x186_v1_t1
 BV bnd x187_v1_t1
 BV bnd x188_v1_t1
 BV bnd x189_v1_t1
 BV bnd x190_v2_t1
 BV bnd x191_v2_t1
 BV bnd x192_v2_t1
 BV bnd x193_v2_t1
 BV bnd x194_v2_t1
 BV bnd x195_v3_t1
 BV bnd x196_v3_t1
 BV bnd x197_v3_t1
 BV bnd x198_v3_t1
 BV bnd x199_v3_t1
 BV bnd x200_v4_t1
 BV bnd x201_v4_t1
 BV bnd x202_v4_t1
 BV bnd x203_v4_t1
 BV bnd x204_v4_t1
 BV bnd x205_v5_t1
 BV bnd x206_v5_t1
 BV bnd x207_v5_t1
 BV bnd x208_v5_t1
 BV bnd x209_v5_t1
 BV bnd x210_v0_t2
 BV bnd x211_v0_t2
 BV bnd x212_v0_t2
 BV bnd x213_v0_t2
 BV bnd x214_v0_t2
 BV bnd x215_v1_t2
 BV bnd x216_v1_t2
 BV bnd x217_v1_t2
 BV bnd x218_v1_t2
 BV bnd x219_v1_t2
 BV bnd x220_v2_t2
 BV bnd x221_v2_t2
 BV bnd x222_v2_t2
 BV bnd x223_v2_t2
 BV bnd x224_v2_t2
 BV bnd x225_v3_t2
 BV bnd x226_v3_t2
 BV bnd x227_v3_t2
 BV bnd x228_v3_t2
 BV bnd x229_v3_t2
 BV bnd x230_v4_t2
 BV bnd x231_v4_t2
 BV bnd x232_v4_t2
 BV bnd x233_v4_t2
 BV bnd x234_v4_t2
 BV bnd x235_v5_t2
 BV bnd x236_v5_t2
 BV bnd x237_v5_t2
 BV bnd x238_v5_t2
 BV bnd x239_v5_t2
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
