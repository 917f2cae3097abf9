NAME cluttered-47-weighted
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
 L one_v4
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x74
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
 L window_x150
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
 L window_x240
 L window_x241
 L window_x242
 L window_x243
 L window_x244
 L window_x245
 L window_x246
 L window_x247
 L window_x248
 L window_x249
 L window_x250
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.4526810877092084
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.4466706255521812
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.4648100004870053
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.4963486806623364
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.6623994526336221
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.5209356444521902
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.4800133633249396
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v1_t0 obj 0.6640494077095698
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.6473714119205783
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.6689831721833069
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.6855935830902319
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.7190474861089932
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.8133284963394128
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.7223471806341176
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.6941095796275001
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v2_t0 obj 0.5081505645631964
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.5992626967158174
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.5426913344219402
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.5205590040788249
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.5224930901546601
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.5534936328704674
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.6520783119273514
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v3_t0 obj 0.528540291318168
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x23_v3_t0 obj 0.5691182737994951
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x24_v3_t0 obj 0.5413218338812449
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.5304343929706073
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.5420149963884011
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.5742412405870594
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.6556334482383219
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.6303472568444197
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v4_t0 obj 1.2817248868631441
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x31_v4_t0 obj 1.247638789939109
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x32_v4_t0 obj 1.5422592709214045
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x33_v4_t0 obj 1.463349828072317
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x34_v4_t0 obj 1.275852551034859
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x35_v4_t0 obj 1.5823618708450646
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v4_t0 obj 1.321687942143095
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v0_t1 obj 0.5358234719188998
 x37_v0_t1 one_v0 1.0
 x37_v0_t1 teammax_t1 1.0
 x37_v0_t1 teammin_t1 -1.0
 x37_v0_t1 slots_t1 -1.0
 x37_v0_t1 window_x37 1.0
 x38_v0_t1 obj 0.5349435429749958
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x39_v0_t1 obj 0.5387235304662507
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x40_v0_t1 obj 0.5859576703164708
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x41_v0_t1 obj 0.771552220287387
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x42_v0_t1 obj 0.6070381087215618
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x43_v0_t1 obj 0.5643547067828649
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x44_v1_t1 obj 0.7468738582028897
 x44_v1_t1 one_v1 1.0
 x44_v1_t1 teammax_t1 1.0
 x44_v1_t1 teammin_t1 -1.0
 x44_v1_t1 slots_t1 -1.0
 x44_v1_t1 window_x44 1.0
 x45_v1_t1 obj 0.7354218442913868
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x46_v1_t1 obj 0.7580063847379204
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x47_v1_t1 obj 0.7675990367211416
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x48_v1_t1 obj 0.8048772679138059
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x49_v1_t1 obj 0.9098067037013425
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x50_v1_t1 obj 0.8129187126731936
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x51_v1_t1 obj 0.7776916096181402
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x52_v2_t1 obj 0.6076612183096454
 x52_v2_t1 one_v2 1.0
 x52_v2_t1 teammax_t1 1.0
 x52_v2_t1 teammin_t1 -1.0
 x52_v2_t1 slots_t1 -1.0
 x52_v2_t1 window_x52 1.0
 x53_v2_t1 obj 0.6972522106025614
 x53_v2_t1 one_v2 1.0
 x53_v2_t1 teammax_t1 1.0
 x53_v2_t1 teammin_t1 -1.0
 x53_v2_t1 slots_t1 -1.0
 x53_v2_t1 window_x53 1.0
 x54_v2_t1 obj 0.6351794239508936
 x54_v2_t1 one_v2 1.0
 x54_v2_t1 teammax_t1 1.0
 x54_v2_t1 teammin_t1 -1.0
 x54_v2_t1 slots_t1 -1.0
 x54_v2_t1 window_x54 1.0
 x55_v2_t1 obj 0.6117340844239041
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x56_v2_t1 obj 0.6008431286928876
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x57_v2_t1 obj 0.6136048659528088
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x58_v2_t1 obj 0.6439936138455425
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x59_v2_t1 obj 0.7360805941791148
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x60_v3_t1 obj 0.6193306978660384
 x60_v3_t1 one_v3 1.0
 x60_v3_t1 teammax_t1 1.0
 x60_v3_t1 teammin_t1 -1.0
 x60_v3_t1 slots_t1 -1.0
 x60_v3_t1 window_x60 1.0
 x61_v3_t1 obj 0.668279765910197
 x61_v3_t1 one_v3 1.0
 x61_v3_t1 teammax_t1 1.0
 x61_v3_t1 teammin_t1 -1.0
 x61_v3_t1 slots_t1 -1.0
 x61_v3_t1 window_x61 1.0
 x62_v3_t1 obj 0.6327438762500692
 x62_v3_t1 one_v3 1.0
 x62_v3_t1 teammax_t1 1.0
 x62_v3_t1 teammin_t1 -1.0
 x62_v3_t1 slots_t1 -1.0
 x62_v3_t1 window_x62 1.0
 x63_v3_t1 obj 0.6215701513112608
 x63_v3_t1 one_v3 1.0
 x63_v3_t1 teammax_t1 1.0
 x63_v3_t1 teammin_t1 -1.0
 x63_v3_t1 slots_t1 -1.0
 x63_v3_t1 window_x63 1.0
 x64_v3_t1 obj 0.6327946764798739
 x64_v3_t1 one_v3 1.0
 x64_v3_t1 teammax_t1 1.0
 x64_v3_t1 teammin_t1 -1.0
 x64_v3_t1 slots_t1 -1.0
 x64_v3_t1 window_x64 1.0
 x65_v3_t1 obj 0.6879007960512127
 x65_v3_t1 one_v3 1.0
 x65_v3_t1 teammax_t1 1.0
 x65_v3_t1 teammin_t1 -1.0
 x65_v3_t1 slots_t1 -1.0
 x65_v3_t1 window_x65 1.0
 x66_v3_t1 obj 0.7360431925571875
 x66_v3_t1 one_v3 1.0
 x66_v3_t1 teammax_t1 1.0
 x66_v3_t1 teammin_t1 -1.0
 x66_v3_t1 slots_t1 -1.0
 x66_v3_t1 window_x66 1.0
 x67_v3_t1 obj 0.7266016411069947
 x67_v3_t1 one_v3 1.0
 x67_v3_t1 teammax_t1 1.0
 x67_v3_t1 teammin_t1 -1.0
 x67_v3_t1 slots_t1 -1.0
 x67_v3_t1 window_x67 1.0
 x68_v4_t1 obj 1.0446812003433732
 x68_v4_t1 one_v4 1.0
 x68_v4_t1 teammax_t1 1.0
 x68_v4_t1 teammin_t1 -1.0
 x68_v4_t1 slots_t1 -1.0
 x68_v4_t1 window_x68 1.0
 x69_v4_t1 obj 1.0446812003433732
 x69_v4_t1 one_v4 1.0
 x69_v4_t1 teammax_t1 1.0
 x69_v4_t1 teammin_t1 -1.0
 x69_v4_t1 slots_t1 -1.0
 x69_v4_t1 window_x69 1.0
 x70_v4_t1 obj 1.0446812003433732
 x70_v4_t1 one_v4 1.0
 x70_v4_t1 teammax_t1 1.0
 x70_v4_t1 teammin_t1 -1.0
 x70_v4_t1 slots_t1 -1.0
 x70_v4_t1 window_x70 1.0
 x71_v4_t1 obj 1.0446812003433732
 x71_v4_t1 one_v4 1.0
 x71_v4_t1 teammax_t1 1.0
 x71_v4_t1 teammin_t1 -1.0
 x71_v4_t1 slots_t1 -1.0
 x71_v4_t1 window_x71 1.0
 x72_v4_t1 obj 1.0446812003433732
 x72_v4_t1 one_v4 1.0
 x72_v4_t1 teammax_t1 1.0
 x72_v4_t1 teammin_t1 -1.0
 x72_v4_t1 slots_t1 -1.0
 x72_v4_t1 window_x72 1.0
 x73_v4_t1 obj 1.0446812003433732
 x73_v4_t1 one_v4 1.0
 x73_v4_t1 teammax_t1 1.0
 x73_v4_t1 teammin_t1 -1.0
 x73_v4_t1 slots_t1 -1.0
 x73_v4_t1 window_x73 1.0
 x74_v4_t1 obj 1.0446812003433732
 x74_v4_t1 one_v4 1.0
 x74_v4_t1 teammax_t1 1.0
 x74_v4_t1 teammin_t1 -1.0
 x74_v4_t1 slots_t1 -1.0
 x74_v4_t1 window_x74 1.0
 x75_v0_t2 obj 0.7350598102879993
 x75_v0_t2 one_v0 1.0
 x75_v0_t2 teammax_t2 1.0
 x75_v0_t2 teammin_t2 -1.0
 x75_v0_t2 slots_t2 -1.0
 x75_v0_t2 window_x75 1.0
 x76_v0_t2 obj 0.9248526557565179
 x76_v0_t2 one_v0 1.0
 x76_v0_t2 teammax_t2 1.0
 x76_v0_t2 teammin_t2 -1.0
 x76_v0_t2 slots_t2 -1.0
 x76_v0_t2 window_x76 1.0
 x77_v0_t2 obj 0.8181977225671693
 x77_v0_t2 one_v0 1.0
 x77_v0_t2 teammax_t2 1.0
 x77_v0_t2 teammin_t2 -1.0
 x77_v0_t2 slots_t2 -1.0
 x77_v0_t2 window_x77 1.0
 x78_v0_t2 obj 0.806054723968297
 x78_v0_t2 one_v0 1.0
 x78_v0_t2 teammax_t2 1.0
 x78_v0_t2 teammin_t2 -1.0
 x78_v0_t2 slots_t2 -1.0
 x78_v0_t2 window_x78 1.0
 x79_v0_t2 obj 0.8140778724348712
 x79_v0_t2 one_v0 1.0
 x79_v0_t2 teammax_t2 1.0
 x79_v0_t2 teammin_t2 -1.0
 x79_v0_t2 slots_t2 -1.0
 x79_v0_t2 window_x79 1.0
 x80_v0_t2 obj 0.7545557752149982
 x80_v0_t2 one_v0 1.0
 x80_v0_t2 teammax_t2 1.0
 x80_v0_t2 teammin_t2 -1.0
 x80_v0_t2 slots_t2 -1.0
 x80_v0_t2 window_x80 1.0
 x81_v0_t2 obj 0.7348632661009616
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x82_v0_t2 obj 0.7511296233988973
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x83_v0_t2 obj 0.7904106499682195
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x84_v0_t2 obj 0.8590741006481614
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x85_v1_t2 obj 0.5671825366439618
 x85_v1_t2 one_v1 1.0
 x85_v1_t2 teammax_t2 1.0
 x85_v1_t2 teammin_t2 -1.0
 x85_v1_t2 slots_t2 -1.0
 x85_v1_t2 window_x85 1.0
 x86_v1_t2 obj 0.7001660948720004
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x87_v1_t2 obj 0.6071877891741132
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x88_v1_t2 obj 0.5882075151194386
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x89_v1_t2 obj 0.5969697196796186
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x90_v2_t2 obj 0.8518633435535052
 x90_v2_t2 one_v2 1.0
 x90_v2_t2 teammax_t2 1.0
 x90_v2_t2 teammin_t2 -1.0
 x90_v2_t2 slots_t2 -1.0
 x90_v2_t2 window_x90 1.0
 x91_v2_t2 obj 1.0159443409245081
 x91_v2_t2 one_v2 1.0
 x91_v2_t2 teammax_t2 1.0
 x91_v2_t2 teammin_t2 -1.0
 x91_v2_t2 slots_t2 -1.0
 x91_v2_t2 window_x91 1.0
 x92_v2_t2 obj 0.9298304556918124
 x92_v2_t2 one_v2 1.0
 x92_v2_t2 teammax_t2 1.0
 x92_v2_t2 teammin_t2 -1.0
 x92_v2_t2 slots_t2 -1.0
 x92_v2_t2 window_x92 1.0
 x93_v2_t2 obj 1.011727671845334
 x93_v2_t2 one_v2 1.0
 x93_v2_t2 teammax_t2 1.0
 x93_v2_t2 teammin_t2 -1.0
 x93_v2_t2 slots_t2 -1.0
 x93_v2_t2 window_x93 1.0
 x94_v2_t2 obj 0.9167273690139026
 x94_v2_t2 one_v2 1.0
 x94_v2_t2 teammax_t2 1.0
 x94_v2_t2 teammin_t2 -1.0
 x94_v2_t2 slots_t2 -1.0
 x94_v2_t2 window_x94 1.0
 x95_v2_t2 obj 0.8748248966124705
 x95_v2_t2 one_v2 1.0
 x95_v2_t2 teammax_t2 1.0
 x95_v2_t2 teammin_t2 -1.0
 x95_v2_t2 slots_t2 -1.0
 x95_v2_t2 window_x95 1.0
 x96_v2_t2 obj 0.8491022153756679
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x97_v2_t2 obj 0.8600885296647074
 x97_v2_t2 one_v2 1.0
 x97_v2_t2 teammax_t2 1.0
 x97_v2_t2 teammin_t2 -1.0
 x97_v2_t2 slots_t2 -1.0
 x97_v2_t2 window_x97 1.0
 x98_v2_t2 obj 0.9228899969421749
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x99_v3_t2 obj 0.7466153749675675
 x99_v3_t2 one_v3 1.0
 x99_v3_t2 teammax_t2 1.0
 x99_v3_t2 teammin_t2 -1.0
 x99_v3_t2 slots_t2 -1.0
 x99_v3_t2 window_x99 1.0
 x100_v3_t2 obj 1.1001934693779873
 x100_v3_t2 one_v3 1.0
 x100_v3_t2 teammax_t2 1.0
 x100_v3_t2 teammin_t2 -1.0
 x100_v3_t2 slots_t2 -1.0
 x100_v3_t2 window_x100 1.0
 x101_v3_t2 obj 0.9096879060348847
 x101_v3_t2 one_v3 1.0
 x101_v3_t2 teammax_t2 1.0
 x101_v3_t2 teammin_t2 -1.0
 x101_v3_t2 slots_t2 -1.0
 x101_v3_t2 window_x101 1.0
 x102_v3_t2 obj 0.8748711070628484
 x102_v3_t2 one_v3 1.0
 x102_v3_t2 teammax_t2 1.0
 x102_v3_t2 teammin_t2 -1.0
 x102_v3_t2 slots_t2 -1.0
 x102_v3_t2 window_x102 1.0
 x103_v3_t2 obj 0.7998674042705037
 x103_v3_t2 one_v3 1.0
 x103_v3_t2 teammax_t2 1.0
 x103_v3_t2 teammin_t2 -1.0
 x103_v3_t2 slots_t2 -1.0
 x103_v3_t2 window_x103 1.0
 x104_v3_t2 obj 0.7652129681380921
 x104_v3_t2 one_v3 1.0
 x104_v3_t2 teammax_t2 1.0
 x104_v3_t2 teammin_t2 -1.0
 x104_v3_t2 slots_t2 -1.0
 x104_v3_t2 window_x104 1.0
 x105_v3_t2 obj 0.7577362935685076
 x105_v3_t2 one_v3 1.0
 x105_v3_t2 teammax_t2 1.0
 x105_v3_t2 teammin_t2 -1.0
 x105_v3_t2 slots_t2 -1.0
 x105_v3_t2 window_x105 1.0
 x106_v3_t2 obj 0.7762978994249753
 x106_v3_t2 one_v3 1.0
 x106_v3_t2 teammax_t2 1.0
 x106_v3_t2 teammin_t2 -1.0
 x106_v3_t2 slots_t2 -1.0
 x106_v3_t2 window_x106 1.0
 x107_v3_t2 obj 0.8108068775217179
 x107_v3_t2 one_v3 1.0
 x107_v3_t2 teammax_t2 1.0
 x107_v3_t2 teammin_t2 -1.0
 x107_v3_t2 slots_t2 -1.0
 x107_v3_t2 window_x107 1.0
 x108_v4_t2 obj 0.7810161971357483
 x108_v4_t2 one_v4 1.0
 x108_v4_t2 teammax_t2 1.0
 x108_v4_t2 teammin_t2 -1.0
 x108_v4_t2 slots_t2 -1.0
 x108_v4_t2 window_x108 1.0
 x109_v4_t2 obj 0.7728598805161847
 x109_v4_t2 one_v4 1.0
 x109_v4_t2 teammax_t2 1.0
 x109_v4_t2 teammin_t2 -1.0
 x109_v4_t2 slots_t2 -1.0
 x109_v4_t2 window_x109 1.0
 x110_v4_t2 obj 0.7827479872475562
 x110_v4_t2 one_v4 1.0
 x110_v4_t2 teammax_t2 1.0
 x110_v4_t2 teammin_t2 -1.0
 x110_v4_t2 slots_t2 -1.0
 x110_v4_t2 window_x110 1.0
 x111_v4_t2 obj 0.7647934898646
 x111_v4_t2 one_v4 1.0
 x111_v4_t2 teammax_t2 1.0
 x111_v4_t2 teammin_t2 -1.0
 x111_v4_t2 slots_t2 -1.0
 x111_v4_t2 window_x111 1.0
 x112_v4_t2 obj 0.8249260322537164
 x112_v4_t2 one_v4 1.0
 x112_v4_t2 teammax_t2 1.0
 x112_v4_t2 teammin_t2 -1.0
 x112_v4_t2 slots_t2 -1.0
 x112_v4_t2 window_x112 1.0
 x113_v0_t3 obj 0.5334433250950048
 x113_v0_t3 one_v0 1.0
 x113_v0_t3 teammax_t3 1.0
 x113_v0_t3 teammin_t3 -1.0
 x113_v0_t3 slots_t3 -1.0
 x113_v0_t3 window_x113 1.0
 x114_v0_t3 obj 0.5141268532658055
 x114_v0_t3 one_v0 1.0
 x114_v0_t3 teammax_t3 1.0
 x114_v0_t3 teammin_t3 -1.0
 x114_v0_t3 slots_t3 -1.0
 x114_v0_t3 window_x114 1.0
 x115_v0_t3 obj 0.5231803171791274
 x115_v0_t3 one_v0 1.0
 x115_v0_t3 teammax_t3 1.0
 x115_v0_t3 teammin_t3 -1.0
 x115_v0_t3 slots_t3 -1.0
 x115_v0_t3 window_x115 1.0
 x116_v0_t3 obj 0.5397566245589175
 x116_v0_t3 one_v0 1.0
 x116_v0_t3 teammax_t3 1.0
 x116_v0_t3 teammin_t3 -1.0
 x116_v0_t3 slots_t3 -1.0
 x116_v0_t3 window_x116 1.0
 x117_v0_t3 obj 0.9670591900016366
 x117_v0_t3 one_v0 1.0
 x117_v0_t3 teammax_t3 1.0
 x117_v0_t3 teammin_t3 -1.0
 x117_v0_t3 slots_t3 -1.0
 x117_v0_t3 window_x117 1.0
 x118_v0_t3 obj 0.6419074074680966
 x118_v0_t3 one_v0 1.0
 x118_v0_t3 teammax_t3 1.0
 x118_v0_t3 teammin_t3 -1.0
 x118_v0_t3 slots_t3 -1.0
 x118_v0_t3 window_x118 1.0
 x119_v0_t3 obj 0.582576492510394
 x119_v0_t3 one_v0 1.0
 x119_v0_t3 teammax_t3 1.0
 x119_v0_t3 teammin_t3 -1.0
 x119_v0_t3 slots_t3 -1.0
 x119_v0_t3 window_x119 1.0
 x120_v1_t3 obj 0.745646438343777
 x120_v1_t3 one_v1 1.0
 x120_v1_t3 teammax_t3 1.0
 x120_v1_t3 teammin_t3 -1.0
 x120_v1_t3 slots_t3 -1.0
 x120_v1_t3 window_x120 1.0
 x121_v1_t3 obj 0.6074054711234852
 x121_v1_t3 one_v1 1.0
 x121_v1_t3 teammax_t3 1.0
 x121_v1_t3 teammin_t3 -1.0
 x121_v1_t3 slots_t3 -1.0
 x121_v1_t3 window_x121 1.0
 x122_v1_t3 obj 0.7485346777438545
 x122_v1_t3 one_v1 1.0
 x122_v1_t3 teammax_t3 1.0
 x122_v1_t3 teammin_t3 -1.0
 x122_v1_t3 slots_t3 -1.0
 x122_v1_t3 window_x122 1.0
 x123_v1_t3 obj 0.7673746227622222
 x123_v1_t3 one_v1 1.0
 x123_v1_t3 teammax_t3 1.0
 x123_v1_t3 teammin_t3 -1.0
 x123_v1_t3 slots_t3 -1.0
 x123_v1_t3 window_x123 1.0
 x124_v1_t3 obj 0.8200537035015264
 x124_v1_t3 one_v1 1.0
 x124_v1_t3 teammax_t3 1.0
 x124_v1_t3 teammin_t3 -1.0
 x124_v1_t3 slots_t3 -1.0
 x124_v1_t3 window_x124 1.0
 x125_v1_t3 obj 0.8148545774929647
 x125_v1_t3 one_v1 1.0
 x125_v1_t3 teammax_t3 1.0
 x125_v1_t3 teammin_t3 -1.0
 x125_v1_t3 slots_t3 -1.0
 x125_v1_t3 window_x125 1.0
 x126_v1_t3 obj 0.7817187134503035
 x126_v1_t3 one_v1 1.0
 x126_v1_t3 teammax_t3 1.0
 x126_v1_t3 teammin_t3 -1.0
 x126_v1_t3 slots_t3 -1.0
 x126_v1_t3 window_x126 1.0
 x127_v2_t3 obj 0.6194832199048776
 x127_v2_t3 one_v2 1.0
 x127_v2_t3 teammax_t3 1.0
 x127_v2_t3 teammin_t3 -1.0
 x127_v2_t3 slots_t3 -1.0
 x127_v2_t3 window_x127 1.0
 x128_v2_t3 obj 0.7732120774700877
 x128_v2_t3 one_v2 1.0
 x128_v2_t3 teammax_t3 1.0
 x128_v2_t3 teammin_t3 -1.0
 x128_v2_t3 slots_t3 -1.0
 x128_v2_t3 window_x128 1.0
 x129_v2_t3 obj 0.6843341870763782
 x129_v2_t3 one_v2 1.0
 x129_v2_t3 teammax_t3 1.0
 x129_v2_t3 teammin_t3 -1.0
 x129_v2_t3 slots_t3 -1.0
 x129_v2_t3 window_x129 1.0
 x130_v2_t3 obj 0.6515570983084126
 x130_v2_t3 one_v2 1.0
 x130_v2_t3 teammax_t3 1.0
 x130_v2_t3 teammin_t3 -1.0
 x130_v2_t3 slots_t3 -1.0
 x130_v2_t3 window_x130 1.0
 x131_v2_t3 obj 0.6332544824417946
 x131_v2_t3 one_v2 1.0
 x131_v2_t3 teammax_t3 1.0
 x131_v2_t3 teammin_t3 -1.0
 x131_v2_t3 slots_t3 -1.0
 x131_v2_t3 window_x131 1.0
 x132_v2_t3 obj 0.6255889278042586
 x132_v2_t3 one_v2 1.0
 x132_v2_t3 teammax_t3 1.0
 x132_v2_t3 teammin_t3 -1.0
 x132_v2_t3 slots_t3 -1.0
 x132_v2_t3 window_x132 1.0
 x133_v2_t3 obj 0.6462298993105863
 x133_v2_t3 one_v2 1.0
 x133_v2_t3 teammax_t3 1.0
 x133_v2_t3 teammin_t3 -1.0
 x133_v2_t3 slots_t3 -1.0
 x133_v2_t3 window_x133 1.0
 x134_v2_t3 obj 0.7199581268986891
 x134_v2_t3 one_v2 1.0
 x134_v2_t3 teammax_t3 1.0
 x134_v2_t3 teammin_t3 -1.0
 x134_v2_t3 slots_t3 -1.0
 x134_v2_t3 window_x134 1.0
 x135_v3_t3 obj 0.6216281882250294
 x135_v3_t3 one_v3 1.0
 x135_v3_t3 teammax_t3 1.0
 x135_v3_t3 teammin_t3 -1.0
 x135_v3_t3 slots_t3 -1.0
 x135_v3_t3 window_x135 1.0
 x136_v3_t3 obj 0.606190239017367
 x136_v3_t3 one_v3 1.0
 x136_v3_t3 teammax_t3 1.0
 x136_v3_t3 teammin_t3 -1.0
 x136_v3_t3 slots_t3 -1.0
 x136_v3_t3 window_x136 1.0
 x137_v3_t3 obj 0.6861282009511531
 x137_v3_t3 one_v3 1.0
 x137_v3_t3 teammax_t3 1.0
 x137_v3_t3 teammin_t3 -1.0
 x137_v3_t3 slots_t3 -1.0
 x137_v3_t3 window_x137 1.0
 x138_v3_t3 obj 0.6464727682606403
 x138_v3_t3 one_v3 1.0
 x138_v3_t3 teammax_t3 1.0
 x138_v3_t3 teammin_t3 -1.0
 x138_v3_t3 slots_t3 -1.0
 x138_v3_t3 window_x138 1.0
 x139_v3_t3 obj 0.6169890615999923
 x139_v3_t3 one_v3 1.0
 x139_v3_t3 teammax_t3 1.0
 x139_v3_t3 teammin_t3 -1.0
 x139_v3_t3 slots_t3 -1.0
 x139_v3_t3 window_x139 1.0
 x140_v3_t3 obj 0.6435107166809022
 x140_v3_t3 one_v3 1.0
 x140_v3_t3 teammax_t3 1.0
 x140_v3_t3 teammin_t3 -1.0
 x140_v3_t3 slots_t3 -1.0
 x140_v3_t3 window_x140 1.0
 x141_v3_t3 obj 0.6933871220179944
 x141_v3_t3 one_v3 1.0
 x141_v3_t3 teammax_t3 1.0
 x141_v3_t3 teammin_t3 -1.0
 x141_v3_t3 slots_t3 -1.0
 x141_v3_t3 window_x141 1.0
 x142_v3_t3 obj 0.8521711720784864
 x142_v3_t3 one_v3 1.0
 x142_v3_t3 teammax_t3 1.0
 x142_v3_t3 teammin_t3 -1.0
 x142_v3_t3 slots_t3 -1.0
 x142_v3_t3 window_x142 1.0
 x143_v3_t3 obj 0.7703819920486851
 x143_v3_t3 one_v3 1.0
 x143_v3_t3 teammax_t3 1.0
 x143_v3_t3 teammin_t3 -1.0
 x143_v3_t3 slots_t3 -1.0
 x143_v3_t3 window_x143 1.0
 x144_v4_t3 obj 0.7686602981029641
 x144_v4_t3 one_v4 1.0
 x144_v4_t3 teammax_t3 1.0
 x144_v4_t3 teammin_t3 -1.0
 x144_v4_t3 slots_t3 -1.0
 x144_v4_t3 window_x144 1.0
 x145_v4_t3 obj 0.8923293507682547
 x145_v4_t3 one_v4 1.0
 x145_v4_t3 teammax_t3 1.0
 x145_v4_t3 teammin_t3 -1.0
 x145_v4_t3 slots_t3 -1.0
 x145_v4_t3 window_x145 1.0
 x146_v4_t3 obj 0.7685389516852779
 x146_v4_t3 one_v4 1.0
 x146_v4_t3 teammax_t3 1.0
 x146_v4_t3 teammin_t3 -1.0
 x146_v4_t3 slots_t3 -1.0
 x146_v4_t3 window_x146 1.0
 x147_v4_t3 obj 0.7685764250366703
 x147_v4_t3 one_v4 1.0
 x147_v4_t3 teammax_t3 1.0
 x147_v4_t3 teammin_t3 -1.0
 x147_v4_t3 slots_t3 -1.0
 x147_v4_t3 window_x147 1.0
 x148_v4_t3 obj 0.7700001728911987
 x148_v4_t3 one_v4 1.0
 x148_v4_t3 teammax_t3 1.0
 x148_v4_t3 teammin_t3 -1.0
 x148_v4_t3 slots_t3 -1.0
 x148_v4_t3 window_x148 1.0
 x149_v4_t3 obj 0.7692731680472016
 x149_v4_t3 one_v4 1.0
 x149_v4_t3 teammax_t3 1.0
 x149_v4_t3 teammin_t3 -1.0
 x149_v4_t3 slots_t3 -1.0
 x149_v4_t3 window_x149 1.0
 x150_v4_t3 obj 0.7690233148365341
 x150_v4_t3 one_v4 1.0
 x150_v4_t3 teammax_t3 1.0
 x150_v4_t3 teammin_t3 -1.0
 x150_v4_t3 slots_t3 -1.0
 x150_v4_t3 window_x150 1.0
 x151_v0_t0 obj 0.7946787215272585
 x151_v0_t0 one_v0 1.0
 x151_v0_t0 teammax_t0 1.0
 x151_v0_t0 teammin_t0 -1.0
 x151_v0_t0 slots_t0 -1.0
 x151_v0_t0 window_x151 1.0
 x152_v0_t0 obj 0.8104785737403819
 x152_v0_t0 one_v0 1.0
 x152_v0_t0 teammax_t0 1.0
 x152_v0_t0 teammin_t0 -1.0
 x152_v0_t0 slots_t0 -1.0
 x152_v0_t0 window_x152 1.0
 x153_v0_t0 obj 0.8793783765922818
 x153_v0_t0 one_v0 1.0
 x153_v0_t0 teammax_t0 1.0
 x153_v0_t0 teammin_t0 -1.0
 x153_v0_t0 slots_t0 -1.0
 x153_v0_t0 window_x153 1.0
 x154_v0_t0 obj 0.8876395309924939
 x154_v0_t0 one_v0 1.0
 x154_v0_t0 teammax_t0 1.0
 x154_v0_t0 teammin_t0 -1.0
 x154_v0_t0 slots_t0 -1.0
 x154_v0_t0 window_x154 1.0
 x155_v0_t0 obj 0.8951782288054052
 x155_v0_t0 one_v0 1.0
 x155_v0_t0 teammax_t0 1.0
 x155_v0_t0 teammin_t0 -1.0
 x155_v0_t0 slots_t0 -1.0
 x155_v0_t0 window_x155 1.0
 x156_v1_t0 obj 0.9934000752546961
 x156_v1_t0 one_v1 1.0
 x156_v1_t0 teammax_t0 1.0
 x156_v1_t0 teammin_t0 -1.0
 x156_v1_t0 slots_t0 -1.0
 x156_v1_t0 window_x156 1.0
 x157_v1_t0 obj 0.9976475658422154
 x157_v1_t0 one_v1 1.0
 x157_v1_t0 teammax_t0 1.0
 x157_v1_t0 teammin_t0 -1.0
 x157_v1_t0 slots_t0 -1.0
 x157_v1_t0 window_x157 1.0
 x158_v1_t0 obj 1.0069511682350554
 x158_v1_t0 one_v1 1.0
 x158_v1_t0 teammax_t0 1.0
 x158_v1_t0 teammin_t0 -1.0
 x158_v1_t0 slots_t0 -1.0
 x158_v1_t0 window_x158 1.0
 x159_v1_t0 obj 1.0000054306545025
 x159_v1_t0 one_v1 1.0
 x159_v1_t0 teammax_t0 1.0
 x159_v1_t0 teammin_t0 -1.0
 x159_v1_t0 slots_t0 -1.0
 x159_v1_t0 window_x159 1.0
 x160_v1_t0 obj 1.0620904213715856
 x160_v1_t0 one_v1 1.0
 x160_v1_t0 teammax_t0 1.0
 x160_v1_t0 teammin_t0 -1.0
 x160_v1_t0 slots_t0 -1.0
 x160_v1_t0 window_x160 1.0
 x161_v2_t0 obj 0.593952346350093
 x161_v2_t0 one_v2 1.0
 x161_v2_t0 teammax_t0 1.0
 x161_v2_t0 teammin_t0 -1.0
 x161_v2_t0 slots_t0 -1.0
 x161_v2_t0 window_x161 1.0
 x162_v2_t0 obj 0.9181147523354815
 x162_v2_t0 one_v2 1.0
 x162_v2_t0 teammax_t0 1.0
 x162_v2_t0 teammin_t0 -1.0
 x162_v2_t0 slots_t0 -1.0
 x162_v2_t0 window_x162 1.0
 x163_v2_t0 obj 0.9314216149148065
 x163_v2_t0 one_v2 1.0
 x163_v2_t0 teammax_t0 1.0
 x163_v2_t0 teammin_t0 -1.0
 x163_v2_t0 slots_t0 -1.0
 x163_v2_t0 window_x163 1.0
 x164_v2_t0 obj 0.9277889035854164
 x164_v2_t0 one_v2 1.0
 x164_v2_t0 teammax_t0 1.0
 x164_v2_t0 teammin_t0 -1.0
 x164_v2_t0 slots_t0 -1.0
 x164_v2_t0 window_x164 1.0
 x165_v2_t0 obj 0.9410957661647414
 x165_v2_t0 one_v2 1.0
 x165_v2_t0 teammax_t0 1.0
 x165_v2_t0 teammin_t0 -1.0
 x165_v2_t0 slots_t0 -1.0
 x165_v2_t0 window_x165 1.0
 x166_v3_t0 obj 0.9383517827711719
 x166_v3_t0 one_v3 1.0
 x166_v3_t0 teammax_t0 1.0
 x166_v3_t0 teammin_t0 -1.0
 x166_v3_t0 slots_t0 -1.0
 x166_v3_t0 window_x166 1.0
 x167_v3_t0 obj 0.8768975665339512
 x167_v3_t0 one_v3 1.0
 x167_v3_t0 teammax_t0 1.0
 x167_v3_t0 teammin_t0 -1.0
 x167_v3_t0 slots_t0 -1.0
 x167_v3_t0 window_x167 1.0
 x168_v3_t0 obj 0.8768975665339512
 x168_v3_t0 one_v3 1.0
 x168_v3_t0 teammax_t0 1.0
 x168_v3_t0 teammin_t0 -1.0
 x168_v3_t0 slots_t0 -1.0
 x168_v3_t0 window_x168 1.0
 x169_v3_t0 obj 0.8870007277341647
 x169_v3_t0 one_v3 1.0
 x169_v3_t0 teammax_t0 1.0
 x169_v3_t0 teammin_t0 -1.0
 x169_v3_t0 slots_t0 -1.0
 x169_v3_t0 window_x169 1.0
 x170_v3_t0 obj 0.888982732300674
 x170_v3_t0 one_v3 1.0
 x170_v3_t0 teammax_t0 1.0
 x170_v3_t0 teammin_t0 -1.0
 x170_v3_t0 slots_t0 -1.0
 x170_v3_t0 window_x170 1.0
 x171_v4_t0 obj 1.0331068737695681
 x171_v4_t0 one_v4 1.0
 x171_v4_t0 teammax_t0 1.0
 x171_v4_t0 teammin_t0 -1.0
 x171_v4_t0 slots_t0 -1.0
 x171_v4_t0 window_x171 1.0
 x172_v4_t0 obj 0.9567995692894484
 x172_v4_t0 one_v4 1.0
 x172_v4_t0 teammax_t0 1.0
 x172_v4_t0 teammin_t0 -1.0
 x172_v4_t0 slots_t0 -1.0
 x172_v4_t0 window_x172 1.0
 x173_v4_t0 obj 1.133620278226672
 x173_v4_t0 one_v4 1.0
 x173_v4_t0 teammax_t0 1.0
 x173_v4_t0 teammin_t0 -1.0
 x173_v4_t0 slots_t0 -1.0
 x173_v4_t0 window_x173 1.0
 x174_v4_t0 obj 1.4820972234112095
 x174_v4_t0 one_v4 1.0
 x174_v4_t0 teammax_t0 1.0
 x174_v4_t0 teammin_t0 -1.0
 x174_v4_t0 slots_t0 -1.0
 x174_v4_t0 window_x174 1.0
 x175_v4_t0 obj 1.1432944294766065
 x175_v4_t0 one_v4 1.0
 x175_v4_t0 teammax_t0 1.0
 x175_v4_t0 teammin_t0 -1.0
 x175_v4_t0 slots_t0 -1.0
 x175_v4_t0 window_x175 1.0
 x176_v0_t1 obj 0.7063839181464482
 x176_v0_t1 one_v0 1.0
 x176_v0_t1 teammax_t1 1.0
 x176_v0_t1 teammin_t1 -1.0
 x176_v0_t1 slots_t1 -1.0
 x176_v0_t1 window_x176 1.0
 x177_v0_t1 obj 0.7295237418277378
 x177_v0_t1 one_v0 1.0
 x177_v0_t1 teammax_t1 1.0
 x177_v0_t1 teammin_t1 -1.0
 x177_v0_t1 slots_t1 -1.0
 x177_v0_t1 window_x177 1.0
 x178_v0_t1 obj 0.7910835732114716
 x178_v0_t1 one_v0 1.0
 x178_v0_t1 teammax_t1 1.0
 x178_v0_t1 teammin_t1 -1.0
 x178_v0_t1 slots_t1 -1.0
 x178_v0_t1 window_x178 1.0
 x179_v0_t1 obj 0.8008125107686987
 x179_v0_t1 one_v0 1.0
 x179_v0_t1 teammax_t1 1.0
 x179_v0_t1 teammin_t1 -1.0
 x179_v0_t1 slots_t1 -1.0
 x179_v0_t1 window_x179 1.0
 x180_v0_t1 obj 0.812523779084509
 x180_v0_t1 one_v0 1.0
 x180_v0_t1 teammax_t1 1.0
 x180_v0_t1 teammin_t1 -1.0
 x180_v0_t1 slots_t1 -1.0
 x180_v0_t1 window_x180 1.0
 x181_v1_t1 obj 0.9033830723083751
 x181_v1_t1 one_v1 1.0
 x181_v1_t1 teammax_t1 1.0
 x181_v1_t1 teammin_t1 -1.0
 x181_v1_t1 slots_t1 -1.0
 x181_v1_t1 window_x181 1.0
 x182_v1_t1 obj 0.9076305628958946
 x182_v1_t1 one_v1 1.0
 x182_v1_t1 teammax_t1 1.0
 x182_v1_t1 teammin_t1 -1.0
 x182_v1_t1 slots_t1 -1.0
 x182_v1_t1 window_x182 1.0
 x183_v1_t1 obj 0.9265383472389859
 x183_v1_t1 one_v1 1.0
 x183_v1_t1 teammax_t1 1.0
 x183_v1_t1 teammin_t1 -1.0
 x183_v1_t1 slots_t1 -1.0
 x183_v1_t1 window_x183 1.0
 x184_v1_t1 obj 0.9307858378265053
 x184_v1_t1 one_v1 1.0
 x184_v1_t1 teammax_t1 1.0
 x184_v1_t1 teammin_t1 -1.0
 x184_v1_t1 slots_t1 -1.0
 x184_v1_t1 window_x184 1.0
 x185_v1_t1 obj 0.9773937655832805
 x185_v1_t1 one_v1 1.0
 x185_v1_t1 teammax_t1 1.0
 x185_v1_t1 teammin_t1 -1.0
 x185_v1_t1 slots_t1 -1.0
 x185_v1_t1 window_x185 1.0
 x186_v2_t1 obj 0.8181846358633902
 x186_v2_t1 one_v2 1.0
 x186_v2_t1 teammax_t1 1.0
 x186_v2_t1 teammin_t1 -1.0
 x186_v2_t1 slots_t1 -1.0
 x186_v2_t1 window_x186 1.0
 x187_v2_t1 obj 0.8314914984427153
 x187_v2_t1 one_v2 1.0
 x187_v2_t1 teammax_t1 1.0
 x187_v2_t1 teammin_t1 -1.0
 x187_v2_t1 slots_t1 -1.0
 x187_v2_t1 window_x187 1.0
 x188_v2_t1 obj 0.8411627867164174
 x188_v2_t1 one_v2 1.0
 x188_v2_t1 teammax_t1 1.0
 x188_v2_t1 teammin_t1 -1.0
 x188_v2_t1 slots_t1 -1.0
 x188_v2_t1 window_x188 1.0
 x189_v2_t1 obj 0.8544696492957425
 x189_v2_t1 one_v2 1.0
 x189_v2_t1 teammax_t1 1.0
 x189_v2_t1 teammin_t1 -1.0
 x189_v2_t1 slots_t1 -1.0
 x189_v2_t1 window_x189 1.0
 x190_v2_t1 obj 0.8949464680472424
 x190_v2_t1 one_v2 1.0
 x190_v2_t1 teammax_t1 1.0
 x190_v2_t1 teammin_t1 -1.0
 x190_v2_t1 slots_t1 -1.0
 x190_v2_t1 window_x190 1.0
 x191_v3_t1 obj 0.7722958948450712
 x191_v3_t1 one_v3 1.0
 x191_v3_t1 teammax_t1 1.0
 x191_v3_t1 teammin_t1 -1.0
 x191_v3_t1 slots_t1 -1.0
 x191_v3_t1 window_x191 1.0
 x192_v3_t1 obj 0.7742778994115805
 x192_v3_t1 one_v3 1.0
 x192_v3_t1 teammax_t1 1.0
 x192_v3_t1 teammin_t1 -1.0
 x192_v3_t1 slots_t1 -1.0
 x192_v3_t1 window_x192 1.0
 x193_v3_t1 obj 0.7951243758525404
 x193_v3_t1 one_v3 1.0
 x193_v3_t1 teammax_t1 1.0
 x193_v3_t1 teammin_t1 -1.0
 x193_v3_t1 slots_t1 -1.0
 x193_v3_t1 window_x193 1.0
 x194_v3_t1 obj 0.7971063804190496
 x194_v3_t1 one_v3 1.0
 x194_v3_t1 teammax_t1 1.0
 x194_v3_t1 teammin_t1 -1.0
 x194_v3_t1 slots_t1 -1.0
 x194_v3_t1 window_x194 1.0
 x195_v3_t1 obj 0.768590869132584
 x195_v3_t1 one_v3 1.0
 x195_v3_t1 teammax_t1 1.0
 x195_v3_t1 teammin_t1 -1.0
 x195_v3_t1 slots_t1 -1.0
 x195_v3_t1 window_x195 1.0
 x196_v4_t1 obj 1.0446812003433732
 x196_v4_t1 one_v4 1.0
 x196_v4_t1 teammax_t1 1.0
 x196_v4_t1 teammin_t1 -1.0
 x196_v4_t1 slots_t1 -1.0
 x196_v4_t1 window_x196 1.0
 x197_v4_t1 obj 1.0446812003433732
 x197_v4_t1 one_v4 1.0
 x197_v4_t1 teammax_t1 1.0
 x197_v4_t1 teammin_t1 -1.0
 x197_v4_t1 slots_t1 -1.0
 x197_v4_t1 window_x197 1.0
 x198_v4_t1 obj 1.0446812003433732
 x198_v4_t1 one_v4 1.0
 x198_v4_t1 teammax_t1 1.0
 x198_v4_t1 teammin_t1 -1.0
 x198_v4_t1 slots_t1 -1.0
 x198_v4_t1 window_x198 1.0
 x199_v4_t1 obj 1.0446812003433732
 x199_v4_t1 one_v4 1.0
 x199_v4_t1 teammax_t1 1.0
 x199_v4_t1 teammin_t1 -1.0
 x199_v4_t1 slots_t1 -1.0
 x199_v4_t1 window_x199 1.0
 x200_v4_t1 obj 1.0446812003433732
 x200_v4_t1 one_v4 1.0
 x200_v4_t1 teammax_t1 1.0
 x200_v4_t1 teammin_t1 -1.0
 x200_v4_t1 slots_t1 -1.0
 x200_v4_t1 window_x200 1.0
 x201_v0_t2 obj 0.9238573101435555
 x201_v0_t2 one_v0 1.0
 x201_v0_t2 teammax_t2 1.0
 x201_v0_t2 teammin_t2 -1.0
 x201_v0_t2 slots_t2 -1.0
 x201_v0_t2 window_x201 1.0
 x202_v0_t2 obj 0.9306031537296631
 x202_v0_t2 one_v0 1.0
 x202_v0_t2 teammax_t2 1.0
 x202_v0_t2 teammin_t2 -1.0
 x202_v0_t2 slots_t2 -1.0
 x202_v0_t2 window_x202 1.0
 x203_v0_t2 obj 0.9355991207752015
 x203_v0_t2 one_v0 1.0
 x203_v0_t2 teammax_t2 1.0
 x203_v0_t2 teammin_t2 -1.0
 x203_v0_t2 slots_t2 -1.0
 x203_v0_t2 window_x203 1.0
 x204_v0_t2 obj 0.9385014108880677
 x204_v0_t2 one_v0 1.0
 x204_v0_t2 teammax_t2 1.0
 x204_v0_t2 teammin_t2 -1.0
 x204_v0_t2 slots_t2 -1.0
 x204_v0_t2 window_x204 1.0
 x205_v0_t2 obj 0.945247254474175
 x205_v0_t2 one_v0 1.0
 x205_v0_t2 teammax_t2 1.0
 x205_v0_t2 teammin_t2 -1.0
 x205_v0_t2 slots_t2 -1.0
 x205_v0_t2 window_x205 1.0
 x206_v1_t2 obj 0.6188624030793729
 x206_v1_t2 one_v1 1.0
 x206_v1_t2 teammax_t2 1.0
 x206_v1_t2 teammin_t2 -1.0
 x206_v1_t2 slots_t2 -1.0
 x206_v1_t2 window_x206 1.0
 x207_v1_t2 obj 0.6231098936668922
 x207_v1_t2 one_v1 1.0
 x207_v1_t2 teammax_t2 1.0
 x207_v1_t2 teammin_t2 -1.0
 x207_v1_t2 slots_t2 -1.0
 x207_v1_t2 window_x207 1.0
 x208_v1_t2 obj 0.6334932754190791
 x208_v1_t2 one_v1 1.0
 x208_v1_t2 teammax_t2 1.0
 x208_v1_t2 teammin_t2 -1.0
 x208_v1_t2 slots_t2 -1.0
 x208_v1_t2 window_x208 1.0
 x209_v1_t2 obj 0.6377407660065983
 x209_v1_t2 one_v1 1.0
 x209_v1_t2 teammax_t2 1.0
 x209_v1_t2 teammin_t2 -1.0
 x209_v1_t2 slots_t2 -1.0
 x209_v1_t2 window_x209 1.0
 x210_v1_t2 obj 0.6807335667085194
 x210_v1_t2 one_v1 1.0
 x210_v1_t2 teammax_t2 1.0
 x210_v1_t2 teammin_t2 -1.0
 x210_v1_t2 slots_t2 -1.0
 x210_v1_t2 window_x210 1.0
 x211_v2_t2 obj 0.9120531961735858
 x211_v2_t2 one_v2 1.0
 x211_v2_t2 teammax_t2 1.0
 x211_v2_t2 teammin_t2 -1.0
 x211_v2_t2 slots_t2 -1.0
 x211_v2_t2 window_x211 1.0
 x212_v2_t2 obj 0.9268357112025291
 x212_v2_t2 one_v2 1.0
 x212_v2_t2 teammax_t2 1.0
 x212_v2_t2 teammin_t2 -1.0
 x212_v2_t2 slots_t2 -1.0
 x212_v2_t2 window_x212 1.0
 x213_v2_t2 obj 0.9542404394625085
 x213_v2_t2 one_v2 1.0
 x213_v2_t2 teammax_t2 1.0
 x213_v2_t2 teammin_t2 -1.0
 x213_v2_t2 slots_t2 -1.0
 x213_v2_t2 window_x213 1.0
 x214_v2_t2 obj 0.9667649387606365
 x214_v2_t2 one_v2 1.0
 x214_v2_t2 teammax_t2 1.0
 x214_v2_t2 teammin_t2 -1.0
 x214_v2_t2 slots_t2 -1.0
 x214_v2_t2 window_x214 1.0
 x215_v2_t2 obj 0.9690229544914517
 x215_v2_t2 one_v2 1.0
 x215_v2_t2 teammax_t2 1.0
 x215_v2_t2 teammin_t2 -1.0
 x215_v2_t2 slots_t2 -1.0
 x215_v2_t2 window_x215 1.0
 x216_v3_t2 obj 0.8015158199839907
 x216_v3_t2 one_v3 1.0
 x216_v3_t2 teammax_t2 1.0
 x216_v3_t2 teammin_t2 -1.0
 x216_v3_t2 slots_t2 -1.0
 x216_v3_t2 window_x216 1.0
 x217_v3_t2 obj 0.8015158199839907
 x217_v3_t2 one_v3 1.0
 x217_v3_t2 teammax_t2 1.0
 x217_v3_t2 teammin_t2 -1.0
 x217_v3_t2 slots_t2 -1.0
 x217_v3_t2 window_x217 1.0
 x218_v3_t2 obj 0.8015158199839907
 x218_v3_t2 one_v3 1.0
 x218_v3_t2 teammax_t2 1.0
 x218_v3_t2 teammin_t2 -1.0
 x218_v3_t2 slots_t2 -1.0
 x218_v3_t2 window_x218 1.0
 x219_v3_t2 obj 0.8015158199839907
 x219_v3_t2 one_v3 1.0
 x219_v3_t2 teammax_t2 1.0
 x219_v3_t2 teammin_t2 -1.0
 x219_v3_t2 slots_t2 -1.0
 x219_v3_t2 window_x219 1.0
 x220_v3_t2 obj 0.8015158199839907
 x220_v3_t2 one_v3 1.0
 x220_v3_t2 teammax_t2 1.0
 x220_v3_t2 teammin_t2 -1.0
 x220_v3_t2 slots_t2 -1.0
 x220_v3_t2 window_x220 1.0
 x221_v4_t2 obj 0.9470586440940801
 x221_v4_t2 one_v4 1.0
 x221_v4_t2 teammax_t2 1.0
 x221_v4_t2 teammin_t2 -1.0
 x221_v4_t2 slots_t2 -1.0
 x221_v4_t2 window_x221 1.0
 x222_v4_t2 obj 0.9470586440940801
 x222_v4_t2 one_v4 1.0
 x222_v4_t2 teammax_t2 1.0
 x222_v4_t2 teammin_t2 -1.0
 x222_v4_t2 slots_t2 -1.0
 x222_v4_t2 window_x222 1.0
 x223_v4_t2 obj 0.9470586440940801
 x223_v4_t2 one_v4 1.0
 x223_v4_t2 teammax_t2 1.0
 x223_v4_t2 teammin_t2 -1.0
 x223_v4_t2 slots_t2 -1.0
 x223_v4_t2 window_x223 1.0
 x224_v4_t2 obj 0.9470586440940801
 x224_v4_t2 one_v4 1.0
 x224_v4_t2 teammax_t2 1.0
 x224_v4_t2 teammin_t2 -1.0
 x224_v4_t2 slots_t2 -1.0
 x224_v4_t2 window_x224 1.0
 x225_v4_t2 obj 0.9470586440940801
 x225_v4_t2 one_v4 1.0
 x225_v4_t2 teammax_t2 1.0
 x225_v4_t2 teammin_t2 -1.0
 x225_v4_t2 slots_t2 -1.0
 x225_v4_t2 window_x225 1.0
 x226_v0_t3 obj 0.6146219252411248
 x226_v0_t3 one_v0 1.0
 x226_v0_t3 teammax_t3 1.0
 x226_v0_t3 teammin_t3 -1.0
 x226_v0_t3 slots_t3 -1.0
 x226_v0_t3 window_x226 1.0
 x227_v0_t3 obj 0.6772028139333142
 x227_v0_t3 one_v0 1.0
 x227_v0_t3 teammax_t3 1.0
 x227_v0_t3 teammin_t3 -1.0
 x227_v0_t3 slots_t3 -1.0
 x227_v0_t3 window_x227 1.0
 x228_v0_t3 obj 0.6993215803061481
 x228_v0_t3 one_v0 1.0
 x228_v0_t3 teammax_t3 1.0
 x228_v0_t3 teammin_t3 -1.0
 x228_v0_t3 slots_t3 -1.0
 x228_v0_t3 window_x228 1.0
 x229_v0_t3 obj 0.7207617861791855
 x229_v0_t3 one_v0 1.0
 x229_v0_t3 teammax_t3 1.0
 x229_v0_t3 teammin_t3 -1.0
 x229_v0_t3 slots_t3 -1.0
 x229_v0_t3 window_x229 1.0
 x230_v0_t3 obj 0.7619024689983374
 x230_v0_t3 one_v0 1.0
 x230_v0_t3 teammax_t3 1.0
 x230_v0_t3 teammin_t3 -1.0
 x230_v0_t3 slots_t3 -1.0
 x230_v0_t3 window_x230 1.0
 x231_v1_t3 obj 0.6773709462361422
 x231_v1_t3 one_v1 1.0
 x231_v1_t3 teammax_t3 1.0
 x231_v1_t3 teammin_t3 -1.0
 x231_v1_t3 slots_t3 -1.0
 x231_v1_t3 window_x231 1.0
 x232_v1_t3 obj 0.6816184368236615
 x232_v1_t3 one_v1 1.0
 x232_v1_t3 teammax_t3 1.0
 x232_v1_t3 teammin_t3 -1.0
 x232_v1_t3 slots_t3 -1.0
 x232_v1_t3 window_x232 1.0
 x233_v1_t3 obj 0.7737563863010058
 x233_v1_t3 one_v1 1.0
 x233_v1_t3 teammax_t3 1.0
 x233_v1_t3 teammin_t3 -1.0
 x233_v1_t3 slots_t3 -1.0
 x233_v1_t3 window_x233 1.0
 x234_v1_t3 obj 0.8019911631508415
 x234_v1_t3 one_v1 1.0
 x234_v1_t3 teammax_t3 1.0
 x234_v1_t3 teammin_t3 -1.0
 x234_v1_t3 slots_t3 -1.0
 x234_v1_t3 window_x234 1.0
 x235_v1_t3 obj 0.8062386537383608
 x235_v1_t3 one_v1 1.0
 x235_v1_t3 teammax_t3 1.0
 x235_v1_t3 teammin_t3 -1.0
 x235_v1_t3 slots_t3 -1.0
 x235_v1_t3 window_x235 1.0
 x236_v2_t3 obj 0.7256046991536854
 x236_v2_t3 one_v2 1.0
 x236_v2_t3 teammax_t3 1.0
 x236_v2_t3 teammin_t3 -1.0
 x236_v2_t3 slots_t3 -1.0
 x236_v2_t3 window_x236 1.0
 x237_v2_t3 obj 0.7389115617330105
 x237_v2_t3 one_v2 1.0
 x237_v2_t3 teammax_t3 1.0
 x237_v2_t3 teammin_t3 -1.0
 x237_v2_t3 slots_t3 -1.0
 x237_v2_t3 window_x237 1.0
 x238_v2_t3 obj 0.7885131574992618
 x238_v2_t3 one_v2 1.0
 x238_v2_t3 teammax_t3 1.0
 x238_v2_t3 teammin_t3 -1.0
 x238_v2_t3 slots_t3 -1.0
 x238_v2_t3 window_x238 1.0
 x239_v2_t3 obj 0.8018200200785869
 x239_v2_t3 one_v2 1.0
 x239_v2_t3 teammax_t3 1.0
 x239_v2_t3 teammin_t3 -1.0
 x239_v2_t3 slots_t3 -1.0
 x239_v2_t3 window_x239 1.0
 x240_v2_t3 obj 0.8023665313375378
 x240_v2_t3 one_v2 1.0
 x240_v2_t3 teammax_t3 1.0
 x240_v2_t3 teammin_t3 -1.0
 x240_v2_t3 slots_t3 -1.0
 x240_v2_t3 window_x240 1.0
 x241_v3_t3 obj 0.6789587404619165
 x241_v3_t3 one_v3 1.0
 x241_v3_t3 teammax_t3 1.0
 x241_v3_t3 teammin_t3 -1.0
 x241_v3_t3 slots_t3 -1.0
 x241_v3_t3 window_x241 1.0
 x242_v3_t3 obj 0.6809407450284259
 x242_v3_t3 one_v3 1.0
 x242_v3_t3 teammax_t3 1.0
 x242_v3_t3 teammin_t3 -1.0
 x242_v3_t3 slots_t3 -1.0
 x242_v3_t3 window_x242 1.0
 x243_v3_t3 obj 0.7421704488957042
 x243_v3_t3 one_v3 1.0
 x243_v3_t3 teammax_t3 1.0
 x243_v3_t3 teammin_t3 -1.0
 x243_v3_t3 slots_t3 -1.0
 x243_v3_t3 window_x243 1.0
 x244_v3_t3 obj 0.7441524534622135
 x244_v3_t3 one_v3 1.0
 x244_v3_t3 teammax_t3 1.0
 x244_v3_t3 teammin_t3 -1.0
 x244_v3_t3 slots_t3 -1.0
 x244_v3_t3 window_x244 1.0
 x245_v3_t3 obj 0.6752537147494294
 x245_v3_t3 one_v3 1.0
 x245_v3_t3 teammax_t3 1.0
 x245_v3_t3 teammin_t3 -1.0
 x245_v3_t3 slots_t3 -1.0
 x245_v3_t3 window_x245 1.0
 x246_v4_t3 obj 0.8058666685159006
 x246_v4_t3 one_v4 1.0
 x246_v4_t3 teammax_t3 1.0
 x246_v4_t3 teammin_t3 -1.0
 x246_v4_t3 slots_t3 -1.0
 x246_v4_t3 window_x246 1.0
 x247_v4_t3 obj 1.1543436137004381
 x247_v4_t3 one_v4 1.0
 x247_v4_t3 teammax_t3 1.0
 x247_v4_t3 teammin_t3 -1.0
 x247_v4_t3 slots_t3 -1.0
 x247_v4_t3 window_x247 1.0
 x248_v4_t3 obj 0.7546153648577177
 x248_v4_t3 one_v4 1.0
 x248_v4_t3 teammax_t3 1.0
 x248_v4_t3 teammin_t3 -1.0
 x248_v4_t3 slots_t3 -1.0
 x248_v4_t3 window_x248 1.0
 x249_v4_t3 obj 0.9370217855474346
 x249_v4_t3 one_v4 1.0
 x249_v4_t3 teammax_t3 1.0
 x249_v4_t3 teammin_t3 -1.0
 x249_v4_t3 slots_t3 -1.0
 x249_v4_t3 window_x249 1.0
 x250_v4_t3 obj 1.285498730731972
 x250_v4_t3 one_v4 1.0
 x250_v4_t3 teammax_t3 1.0
 x250_v4_t3 teammin_t3 -1.0
 x250_v4_t3 slots_t3 -1.0
 x250_v4_t3 window_x250 1.0
 y0 obj -4.0
 y0 teammax_t0 -5.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.0
 y1 teammax_t1 -5.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.0
 y2 teammax_t2 -5.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.0
 y3 teammax_t3 -5.0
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
 z_t0_5 obj -0.2
 z_t0_5 slots_t0 1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x66 -1.0
 tot_t1_0 window_x67 -1.0
 tot_t1_0 window_x68 -1.0
 tot_t1_0 window_x69 -1.0
 tot_t1_0 window_x70 -1.0
 tot_t1_0 window_x71 -1.0
 tot_t1_0 window_x72 -1.0
 tot_t1_0 window_x73 -1.0
 tot_t1_0 window_x74 -1.0
 tot_t1_0 window_x176 -1.0
 tot_t1_0 window_x177 -1.0
 tot_t1_0 window_x178 -1.0
 tot_t1_0 window_x179 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t2_0 window_x219 -1.0
 tot_t2_0 window_x220 -1.0
 tot_t2_0 window_x221 -1.0
 tot_t2_0 window_x222 -1.0
 tot_t2_0 window_x223 -1.0
 tot_t2_0 window_x224 -1.0
 tot_t2_0 window_x225 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t3_1 obj -1.0
 z_t3_1 slots_t3 1.0
 z_t3_2 obj -0.5
 z_t3_2 slots_t3 1.0
 z_t3_3 obj -0.3333333333333333
 z_t3_3 slots_t3 1.0
 z_t3_4 obj -0.25
 z_t3_4 slots_t3 1.0
 z_t3_5 obj -0.2
 z_t3_5 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
 tot_t3_0 window_x113 -1.0
 tot_t3_0 window_x114 -1.0
 tot_t3_0 window_x115 -1.0
 tot_t3_0 window_x116 -1.0
 tot_t3_0 window_x117 -1.0
 tot_t3_0 window_x118 -1.0
 tot_t3_0 window_x119 -1.0
 tot_t3_0 window_x120 -1.0
 tot_t3_0 window_x121 -1.0
 tot_t3_0 window_x122 -1.0
 tot_t3_0 window_x123 -1.0
 tot_t3_0 window_x124 -1.0
 tot_t3_0 window_x125 -1.0
 tot_t3_0 window_x126 -1.0
 tot_t3_0 window_x127 -1.0
 tot_t3_0 window_x128 -1.0
 tot_t3_0 window_x129 -1.0
 tot_t3_0 window_x130 -1.0
 tot_t3_0 window_x131 -1.0
 tot_t3_0 window_x132 -1.0
 tot_t3_0 window_x133 -1.0
 tot_t3_0 window_x134 -1.0
 tot_t3_0 window_x135 -1.0
 tot_t3_0 window_x136 -1.0
 tot_t3_0 window_x137 -1.0
 tot_t3_0 window_x138 -1.0
 tot_t3_0 window_x139 -1.0
 tot_t3_0 window_x140 -1.0
 tot_t3_0 window_x141 -1.0
 tot_t3_0 window_x142 -1.0
 tot_t3_0 window_x143 -1.0
 tot_t3_0 window_x144 -1.0
 tot_t3_0 window_x145 -1.0
 tot_t3_0 window_x146 -1.0
 tot_t3_0 window_x147 -1.0
 tot_t3_0 window_x148 -1.0
 tot_t3_0 window_x149 -1.0
 tot_t3_0 window_x150 -1.0
 tot_t3_0 window_x226 -1.0
 tot_t3_0 window_x227 -1.0
 tot_t3_0 window_x228 -1.0
 tot_t3_0 window_x229 -1.0
 tot_t3_0 window_x230 -1.0
 tot_t3_0 window_x231 -1.0
 tot_t3_0 window_x232 -1.0
 tot_t3_0 window_x233 -1.0
 tot_t3_0 window_x234 -1.0
 tot_t3_0 window_x235 -1.0
 tot_t3_0 window_x236 -1.0
 tot_t3_0 window_x237 -1.0
 tot_t3_0 window_x238 -1.0
 tot_t3_0 window_x239 -1.0
 tot_t3_0 window_x240 -1.0
 tot_t3_0 window_x241 -1.0
 tot_t3_0 window_x242 -1.0
 tot_t3_0 window_x243 -1.0
 tot_t3_0 window_x244 -1.0
 tot_t3_0 window_x245 -1.0
 tot_t3_0 window_x246 -1.0
 tot_t3_0 window_x247 -1.0
 tot_t3_0 window_x248 -1.0
 tot_t3_0 window_x249 -1.0
 tot_t3_0 window_x250 -1.0
 MARKER 'MARKER' 'INTEND'
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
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
 BV bnd x37_v0_t1
 BV bnd x38_v0_t1
 BV bnd x39_v0_t1
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v1_t1
 BV bnd x45_v1_t1
 BV bnd x46_v1_t1
 BV bnd x47_v1_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v2_t1
 BV bnd x53_v2_t1
 BV bnd x54_v2_t1
 BV bnd x55_v2_t1
 BV bnd x56_v2_t1
 BV bnd x57_v2_t1
 BV bnd x58_v2_t1
 BV bnd x59_v2_t1
 BV bnd x60_v3_t1
 BV bnd x61_v3_t1
 BV bnd x62_v3_t1
 BV bnd x63_v3_t1
 BV bnd x64_v3_t1
 BV bnd x65_v3_t1
 BV bnd x66_v3_t1
 BV bnd x67_v3_t1
 BV bnd x68_v4_t1
 BV bnd x69_v4_t1
 BV bnd x70_v4_t1
 BV bnd x71_v4_t1
 BV bnd x72_v4_t1
 BV bnd x73_v4_t1
 BV bnd x74_v4_t1
 BV bnd x75_v0_t2
 BV bnd x76_v0_t2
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
 BV bnd x90_v2_t2
 BV bnd x91_v2_t2
 BV bnd x92_v2_t2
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
 BV bnd x105_v3_t2
 BV bnd x106_v3_t2
 BV bnd x107_v3_t2
 BV bnd x108_v4_t2
 BV bnd x109_v4_t2
 BV bnd x110_v4_t2
 BV bnd x111_v4_t2
 BV bnd x112_v4_t2
 BV bnd x113_v0_t3
 BV bnd x114_v0_t3
 BV bnd x115_v0_t3
 BV bnd x116_v0_t3
 BV bnd x117_v0_t3
 BV bnd x118_v0_t3
 BV bnd x119_v0_t3
 BV bnd x120_v1_t3
 BV bnd x121_v1_t3
 BV bnd x122_v1_t3
 BV bnd x123_v1_t3
 BV bnd x124_v1_t3
 BV bnd x125_v1_t3
 BV bnd x126_v1_t3
 BV bnd x127_v2_t3
 BV bnd x128_v2_t3
 BV bnd x129_v2_t3
 BV bnd x130_v2_t3
 BV bnd x131_v2_t3
 BV bnd x132_v2_t3
 BV bnd x133_v2_t3
 BV bnd x134_v2_t3
 BV bnd x135_v3_t3
 BV bnd x136_v3_t3
 BV bnd x137_v3_t3
 BV bnd x138_v3_t3
 BV bnd x139_v3_t3
 BV bnd x140_v3_t3
 BV bnd x141_v3_t3
 BV bnd x142_v3_t3
 BV bnd x143_v3_t3
 BV bnd x144_v4_t3
 BV bnd x145_v4_t3
 BV bnd x146_v4_t3
 BV bnd x147_v4_t3
 BV bnd x148_v4_t3
 BV bnd x149_v4_t3
 BV bnd x150_v4_t3
 BV bnd x151_v0_t0
 BV bnd x152_v0_t0
 BV bnd x153_v0_t0
 BV bnd x154_v0_t0
 BV bnd x155_v0_t0
 BV bnd x156_v1_t0
 BV bnd x157_v1_t0
 BV bnd x158_v1_t0
 BV bnd x159_v1_t0
 BV bnd x160_v1_t0
 BV bnd x161_v2_t0
 BV bnd x162_v2_t0
 BV bnd x163_v2_t0
 BV bnd x164_v2_t0
 BV bnd x165_v2_t0
 BV bnd x166_v3_t0
 BV bnd x167_v3_t0
 BV bnd x168_v3_t0
 BV bnd x169_v3_t0
 BV bnd x170_v3_t0
 BV bnd x171_v4_t0
 BV bnd x172_v4_t0
 BV bnd x173_v4_t0
 BV bnd x174_v4_t0
 BV bnd x175_v4_t0
 BV bnd x176_v0_t1
 BV bnd x177_v0_t1
 BV bnd x178_v0_t1
 BV bnd x179_v0_t1
 BV bnd x180_v0_t1
 BV bnd x181_v1_t1
 BV bnd x182_v1_t1
 BV bnd x183_v1_t1
 BV bnd x184_v1_t1
 BV bnd x185_v1_t1
 BV bnd x186_v2_t1
 BV bnd x187_v2_t1
 BV bnd x188_v2_t1
 BV bnd x189_v2_t1
 BV bnd x190_v2_t1
 BV bnd x191_v3_t1
 BV bnd x192_v3_t1
 BV bnd x193_v3_t1
 BV bnd x194_v3_t1
 BV bnd x195_v3_t1
 BV bnd x196_v4_t1
 BV bnd x197_v4_t1
 BV bnd x198_v4_t1
 BV bnd x199_v4_t1
 BV bnd x200_v4_t1
 BV bnd x201_v0_t2
 BV bnd x202_v0_t2
 BV bnd x203_v0_t2
 BV bnd x204_v0_t2
 BV bnd x205_v0_t2
 BV bnd x206_v1_t2
 BV bnd x207_v1_t2
 BV bnd x208_v1_t2
 BV bnd x209_v1_t2
 BV bnd x210_v1_t2
 BV bnd x211_v2_t2
 BV bnd x212_v2_t2
 BV bnd x213_v2_t2
 BV bnd x214_v2_t2
 BV bnd x215_v2_t2
 BV bnd x216_v3_t2
 BV bnd x217_v3_t2
 BV bnd x218_v3_t2
 BV bnd x219_v3_t2
 BV bnd x220_v3_t2
 BV bnd x221_v4_t2
 BV bnd x222_v4_t2
 BV bnd x223_v4_t2
 BV bnd x224_v4_t2
 BV bnd x225_v4_t2
 BV bnd x226_v0_t3
 BV bnd x227_v0_t3
 BV bnd x228_v0_t3
 BV bnd x229_v0_t3
 BV bnd x230_v0_t3
 BV bnd x231_v1_t3
 BV bnd x232_v1_t3
 BV bnd x233_v1_t3
 BV bnd x234_v1_t3
 BV bnd x235_v1_t3
 BV bnd x236_v2_t3
 BV bnd x237_v2_t3
 BV bnd x238_v2_t3
 BV bnd x239_v2_t3
 BV bnd x240_v2_t3
 BV bnd x241_v3_t3
 BV bnd x242_v3_t3
 BV bnd x243_v3_t3
 BV bnd x244_v3_t3
 BV bnd x245_v3_t3
 BV bnd x246_v4_t3
 BV bnd x247_v4_t3
 BV bnd x248_v4_t3
 BV bnd x249_v4_t3
 BV bnd x250_v4_t3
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
 UP bnd z_t0_5 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 UP bnd z_t1_5 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 UP bnd z_t2_5 1.0
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 UP bnd z_t3_5 1.0
 BV bnd tot_t3_0
ENDATA
