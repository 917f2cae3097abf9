NAME cluttered-17-weighted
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
 L window_x52
 L window_x53
 L window_x54
 L window_x55
 L window_x56
 L window_x57
 L window_x58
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
 L window_x207
 L window_x208
 L window_x209
 L window_x210
 L window_x211
 L window_x212
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x240
 L window_x241
 L window_x242
 L window_x243
 L window_x244
 L window_x245
 L window_x246
 L window_x247
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x248
 L window_x249
 L window_x250
 L window_x251
 L window_x252
 L window_x253
 L window_x254
 L window_x255
 L window_x256
 L window_x257
 L window_x258
 L window_x259
 L window_x260
 L window_x261
 L window_x262
 L window_x263
 L window_x264
 L window_x265
 L window_x266
 L window_x267
 L window_x268
 L window_x269
 L window_x270
 L window_x271
 L window_x272
 L window_x273
 L window_x274
 L window_x275
 L window_x276
 L window_x277
 L window_x278
 L window_x279
 L window_x280
 L window_x281
 L window_x282
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.244853650169676
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.258531248938366
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.2242888891085646
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.404122345615936
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.4057034099572798
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.7414367661968015
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 1.4217767238177834
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v1_t0 obj 0.5887635190510868
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.5783481033035269
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.5945289782255417
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.635656925875054
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.7431302308685874
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.6661818605844336
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.6222153349127697
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v2_t0 obj 0.787487949498404
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v2_t0 obj 0.7773357418232146
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.8415189488491588
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.8024976745430799
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.7893758543229946
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.7916240995859688
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.8027544751377673
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.8277060852110172
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 0.8813745072849839
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v3_t0 obj 0.8732679829255525
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x24_v3_t0 obj 0.8327623675983674
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.8634214010948664
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.8552434355294236
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.9553315048272873
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.9275685430751366
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.9123395179275156
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 0.9250977277851666
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v4_t0 obj 0.5168271521047585
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x32_v4_t0 obj 0.5141524695602551
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x33_v4_t0 obj 0.5760491782087171
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x34_v4_t0 obj 0.5344118936644646
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x35_v4_t0 obj 0.5325083395903024
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v4_t0 obj 0.5673334161492021
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v4_t0 obj 0.6820200031093787
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x38_v5_t0 obj 0.7562828576665895
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x39_v5_t0 obj 0.76331105387702
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x40_v5_t0 obj 0.7542195646298162
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x41_v5_t0 obj 0.7549948505394173
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x42_v5_t0 obj 0.7640151093367824
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x43_v5_t0 obj 0.7614298750410102
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x44_v5_t0 obj 0.7647625173879203
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x45_v5_t0 obj 0.8473708589749157
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x46_v5_t0 obj 0.748795847766801
 x46_v5_t0 one_v5 1.0
 x46_v5_t0 teammax_t0 1.0
 x46_v5_t0 teammin_t0 -1.0
 x46_v5_t0 slots_t0 -1.0
 x46_v5_t0 window_x46 1.0
 x47_v6_t0 obj 0.8218108535886548
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x48_v6_t0 obj 0.7847615106152457
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x49_v6_t0 obj 0.8996143545597514
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x50_v6_t0 obj 0.8266860010433847
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x51_v6_t0 obj 0.8266233814046667
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x52_v6_t0 obj 0.8136100289089254
 x52_v6_t0 one_v6 1.0
 x52_v6_t0 teammax_t0 1.0
 x52_v6_t0 teammin_t0 -1.0
 x52_v6_t0 slots_t0 -1.0
 x52_v6_t0 window_x52 1.0
 x53_v6_t0 obj 0.7908189359948994
 x53_v6_t0 one_v6 1.0
 x53_v6_t0 teammax_t0 1.0
 x53_v6_t0 teammin_t0 -1.0
 x53_v6_t0 slots_t0 -1.0
 x53_v6_t0 window_x53 1.0
 x54_v6_t0 obj 0.7904727811689599
 x54_v6_t0 one_v6 1.0
 x54_v6_t0 teammax_t0 1.0
 x54_v6_t0 teammin_t0 -1.0
 x54_v6_t0 slots_t0 -1.0
 x54_v6_t0 window_x54 1.0
 x55_v6_t0 obj 0.7912169802900034
 x55_v6_t0 one_v6 1.0
 x55_v6_t0 teammax_t0 1.0
 x55_v6_t0 teammin_t0 -1.0
 x55_v6_t0 slots_t0 -1.0
 x55_v6_t0 window_x55 1.0
 x56_v6_t0 obj 0.8275677723233812
 x56_v6_t0 one_v6 1.0
 x56_v6_t0 teammax_t0 1.0
 x56_v6_t0 teammin_t0 -1.0
 x56_v6_t0 slots_t0 -1.0
 x56_v6_t0 window_x56 1.0
 x57_v6_t0 obj 0.9029265954997001
 x57_v6_t0 one_v6 1.0
 x57_v6_t0 teammax_t0 1.0
 x57_v6_t0 teammin_t0 -1.0
 x57_v6_t0 slots_t0 -1.0
 x57_v6_t0 window_x57 1.0
 x58_v6_t0 obj 0.8140691736014916
 x58_v6_t0 one_v6 1.0
 x58_v6_t0 teammax_t0 1.0
 x58_v6_t0 teammin_t0 -1.0
 x58_v6_t0 slots_t0 -1.0
 x58_v6_t0 window_x58 1.0
 x59_v0_t1 obj 1.2797213365772553
 x59_v0_t1 one_v0 1.0
 x59_v0_t1 teammax_t1 1.0
 x59_v0_t1 teammin_t1 -1.0
 x59_v0_t1 slots_t1 -1.0
 x59_v0_t1 window_x59 1.0
 x60_v0_t1 obj 1.4984597643027717
 x60_v0_t1 one_v0 1.0
 x60_v0_t1 teammax_t1 1.0
 x60_v0_t1 teammin_t1 -1.0
 x60_v0_t1 slots_t1 -1.0
 x60_v0_t1 window_x60 1.0
 x61_v0_t1 obj 1.3608012432568868
 x61_v0_t1 one_v0 1.0
 x61_v0_t1 teammax_t1 1.0
 x61_v0_t1 teammin_t1 -1.0
 x61_v0_t1 slots_t1 -1.0
 x61_v0_t1 window_x61 1.0
 x62_v0_t1 obj 1.0207125379334907
 x62_v0_t1 one_v0 1.0
 x62_v0_t1 teammax_t1 1.0
 x62_v0_t1 teammin_t1 -1.0
 x62_v0_t1 slots_t1 -1.0
 x62_v0_t1 window_x62 1.0
 x63_v0_t1 obj 1.2883290993217265
 x63_v0_t1 one_v0 1.0
 x63_v0_t1 teammax_t1 1.0
 x63_v0_t1 teammin_t1 -1.0
 x63_v0_t1 slots_t1 -1.0
 x63_v0_t1 window_x63 1.0
 x64_v0_t1 obj 1.271757076383168
 x64_v0_t1 one_v0 1.0
 x64_v0_t1 teammax_t1 1.0
 x64_v0_t1 teammin_t1 -1.0
 x64_v0_t1 slots_t1 -1.0
 x64_v0_t1 window_x64 1.0
 x65_v0_t1 obj 0.9095676099921546
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x66_v0_t1 obj 1.6793515743466434
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x67_v0_t1 obj 1.3693915767073497
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x68_v1_t1 obj 0.7326901430915045
 x68_v1_t1 one_v1 1.0
 x68_v1_t1 teammax_t1 1.0
 x68_v1_t1 teammin_t1 -1.0
 x68_v1_t1 slots_t1 -1.0
 x68_v1_t1 window_x68 1.0
 x69_v1_t1 obj 0.7387402482809267
 x69_v1_t1 one_v1 1.0
 x69_v1_t1 teammax_t1 1.0
 x69_v1_t1 teammin_t1 -1.0
 x69_v1_t1 slots_t1 -1.0
 x69_v1_t1 window_x69 1.0
 x70_v1_t1 obj 0.7454295048915021
 x70_v1_t1 one_v1 1.0
 x70_v1_t1 teammax_t1 1.0
 x70_v1_t1 teammin_t1 -1.0
 x70_v1_t1 slots_t1 -1.0
 x70_v1_t1 window_x70 1.0
 x71_v1_t1 obj 0.7374017971474022
 x71_v1_t1 one_v1 1.0
 x71_v1_t1 teammax_t1 1.0
 x71_v1_t1 teammin_t1 -1.0
 x71_v1_t1 slots_t1 -1.0
 x71_v1_t1 window_x71 1.0
 x72_v1_t1 obj 0.7812037859380796
 x72_v1_t1 one_v1 1.0
 x72_v1_t1 teammax_t1 1.0
 x72_v1_t1 teammin_t1 -1.0
 x72_v1_t1 slots_t1 -1.0
 x72_v1_t1 window_x72 1.0
 x73_v1_t1 obj 0.8102433399892424
 x73_v1_t1 one_v1 1.0
 x73_v1_t1 teammax_t1 1.0
 x73_v1_t1 teammin_t1 -1.0
 x73_v1_t1 slots_t1 -1.0
 x73_v1_t1 window_x73 1.0
 x74_v2_t1 obj 0.9120104649797136
 x74_v2_t1 one_v2 1.0
 x74_v2_t1 teammax_t1 1.0
 x74_v2_t1 teammin_t1 -1.0
 x74_v2_t1 slots_t1 -1.0
 x74_v2_t1 window_x74 1.0
 x75_v2_t1 obj 0.8915603062490449
 x75_v2_t1 one_v2 1.0
 x75_v2_t1 teammax_t1 1.0
 x75_v2_t1 teammin_t1 -1.0
 x75_v2_t1 slots_t1 -1.0
 x75_v2_t1 window_x75 1.0
 x76_v2_t1 obj 0.9655215399386252
 x76_v2_t1 one_v2 1.0
 x76_v2_t1 teammax_t1 1.0
 x76_v2_t1 teammin_t1 -1.0
 x76_v2_t1 slots_t1 -1.0
 x76_v2_t1 window_x76 1.0
 x77_v2_t1 obj 0.9269727079847809
 x77_v2_t1 one_v2 1.0
 x77_v2_t1 teammax_t1 1.0
 x77_v2_t1 teammin_t1 -1.0
 x77_v2_t1 slots_t1 -1.0
 x77_v2_t1 window_x77 1.0
 x78_v2_t1 obj 0.9139341364929289
 x78_v2_t1 one_v2 1.0
 x78_v2_t1 teammax_t1 1.0
 x78_v2_t1 teammin_t1 -1.0
 x78_v2_t1 slots_t1 -1.0
 x78_v2_t1 window_x78 1.0
 x79_v2_t1 obj 0.9160066474655012
 x79_v2_t1 one_v2 1.0
 x79_v2_t1 teammax_t1 1.0
 x79_v2_t1 teammin_t1 -1.0
 x79_v2_t1 slots_t1 -1.0
 x79_v2_t1 window_x79 1.0
 x80_v2_t1 obj 0.9272054312512502
 x80_v2_t1 one_v2 1.0
 x80_v2_t1 teammax_t1 1.0
 x80_v2_t1 teammin_t1 -1.0
 x80_v2_t1 slots_t1 -1.0
 x80_v2_t1 window_x80 1.0
 x81_v2_t1 obj 0.9521527997681283
 x81_v2_t1 one_v2 1.0
 x81_v2_t1 teammax_t1 1.0
 x81_v2_t1 teammin_t1 -1.0
 x81_v2_t1 slots_t1 -1.0
 x81_v2_t1 window_x81 1.0
 x82_v2_t1 obj 1.0052345436610235
 x82_v2_t1 one_v2 1.0
 x82_v2_t1 teammax_t1 1.0
 x82_v2_t1 teammin_t1 -1.0
 x82_v2_t1 slots_t1 -1.0
 x82_v2_t1 window_x82 1.0
 x83_v3_t1 obj 1.064799969804216
 x83_v3_t1 one_v3 1.0
 x83_v3_t1 teammax_t1 1.0
 x83_v3_t1 teammin_t1 -1.0
 x83_v3_t1 slots_t1 -1.0
 x83_v3_t1 window_x83 1.0
 x84_v3_t1 obj 1.052734852557536
 x84_v3_t1 one_v3 1.0
 x84_v3_t1 teammax_t1 1.0
 x84_v3_t1 teammin_t1 -1.0
 x84_v3_t1 slots_t1 -1.0
 x84_v3_t1 window_x84 1.0
 x85_v3_t1 obj 1.0519283255026828
 x85_v3_t1 one_v3 1.0
 x85_v3_t1 teammax_t1 1.0
 x85_v3_t1 teammin_t1 -1.0
 x85_v3_t1 slots_t1 -1.0
 x85_v3_t1 window_x85 1.0
 x86_v3_t1 obj 1.0410391605156302
 x86_v3_t1 one_v3 1.0
 x86_v3_t1 teammax_t1 1.0
 x86_v3_t1 teammin_t1 -1.0
 x86_v3_t1 slots_t1 -1.0
 x86_v3_t1 window_x86 1.0
 x87_v3_t1 obj 1.194004297277225
 x87_v3_t1 one_v3 1.0
 x87_v3_t1 teammax_t1 1.0
 x87_v3_t1 teammin_t1 -1.0
 x87_v3_t1 slots_t1 -1.0
 x87_v3_t1 window_x87 1.0
 x88_v3_t1 obj 1.0827402778382182
 x88_v3_t1 one_v3 1.0
 x88_v3_t1 teammax_t1 1.0
 x88_v3_t1 teammin_t1 -1.0
 x88_v3_t1 slots_t1 -1.0
 x88_v3_t1 window_x88 1.0
 x89_v3_t1 obj 1.0701845010908373
 x89_v3_t1 one_v3 1.0
 x89_v3_t1 teammax_t1 1.0
 x89_v3_t1 teammin_t1 -1.0
 x89_v3_t1 slots_t1 -1.0
 x89_v3_t1 window_x89 1.0
 x90_v3_t1 obj 1.0804301603513204
 x90_v3_t1 one_v3 1.0
 x90_v3_t1 teammax_t1 1.0
 x90_v3_t1 teammin_t1 -1.0
 x90_v3_t1 slots_t1 -1.0
 x90_v3_t1 window_x90 1.0
 x91_v4_t1 obj 0.6757381552725421
 x91_v4_t1 one_v4 1.0
 x91_v4_t1 teammax_t1 1.0
 x91_v4_t1 teammin_t1 -1.0
 x91_v4_t1 slots_t1 -1.0
 x91_v4_t1 window_x91 1.0
 x92_v4_t1 obj 0.7336975900497145
 x92_v4_t1 one_v4 1.0
 x92_v4_t1 teammax_t1 1.0
 x92_v4_t1 teammin_t1 -1.0
 x92_v4_t1 slots_t1 -1.0
 x92_v4_t1 window_x92 1.0
 x93_v4_t1 obj 0.6910816989876757
 x93_v4_t1 one_v4 1.0
 x93_v4_t1 teammax_t1 1.0
 x93_v4_t1 teammin_t1 -1.0
 x93_v4_t1 slots_t1 -1.0
 x93_v4_t1 window_x93 1.0
 x94_v4_t1 obj 0.6931883569733206
 x94_v4_t1 one_v4 1.0
 x94_v4_t1 teammax_t1 1.0
 x94_v4_t1 teammin_t1 -1.0
 x94_v4_t1 slots_t1 -1.0
 x94_v4_t1 window_x94 1.0
 x95_v4_t1 obj 0.728530923743994
 x95_v4_t1 one_v4 1.0
 x95_v4_t1 teammax_t1 1.0
 x95_v4_t1 teammin_t1 -1.0
 x95_v4_t1 slots_t1 -1.0
 x95_v4_t1 window_x95 1.0
 x96_v4_t1 obj 0.847220593955164
 x96_v4_t1 one_v4 1.0
 x96_v4_t1 teammax_t1 1.0
 x96_v4_t1 teammin_t1 -1.0
 x96_v4_t1 slots_t1 -1.0
 x96_v4_t1 window_x96 1.0
 x97_v5_t1 obj 0.8660204631465436
 x97_v5_t1 one_v5 1.0
 x97_v5_t1 teammax_t1 1.0
 x97_v5_t1 teammin_t1 -1.0
 x97_v5_t1 slots_t1 -1.0
 x97_v5_t1 window_x97 1.0
 x98_v5_t1 obj 0.8766555918476151
 x98_v5_t1 one_v5 1.0
 x98_v5_t1 teammax_t1 1.0
 x98_v5_t1 teammin_t1 -1.0
 x98_v5_t1 slots_t1 -1.0
 x98_v5_t1 window_x98 1.0
 x99_v5_t1 obj 0.8630628929445795
 x99_v5_t1 one_v5 1.0
 x99_v5_t1 teammax_t1 1.0
 x99_v5_t1 teammin_t1 -1.0
 x99_v5_t1 slots_t1 -1.0
 x99_v5_t1 window_x99 1.0
 x100_v5_t1 obj 0.8765710134439708
 x100_v5_t1 one_v5 1.0
 x100_v5_t1 teammax_t1 1.0
 x100_v5_t1 teammin_t1 -1.0
 x100_v5_t1 slots_t1 -1.0
 x100_v5_t1 window_x100 1.0
 x101_v5_t1 obj 0.8677960145407191
 x101_v5_t1 one_v5 1.0
 x101_v5_t1 teammax_t1 1.0
 x101_v5_t1 teammin_t1 -1.0
 x101_v5_t1 slots_t1 -1.0
 x101_v5_t1 window_x101 1.0
 x102_v5_t1 obj 0.8698080803253286
 x102_v5_t1 one_v5 1.0
 x102_v5_t1 teammax_t1 1.0
 x102_v5_t1 teammin_t1 -1.0
 x102_v5_t1 slots_t1 -1.0
 x102_v5_t1 window_x102 1.0
 x103_v5_t1 obj 0.8722002200424046
 x103_v5_t1 one_v5 1.0
 x103_v5_t1 teammax_t1 1.0
 x103_v5_t1 teammin_t1 -1.0
 x103_v5_t1 slots_t1 -1.0
 x103_v5_t1 window_x103 1.0
 x104_v5_t1 obj 0.9558770531678853
 x104_v5_t1 one_v5 1.0
 x104_v5_t1 teammax_t1 1.0
 x104_v5_t1 teammin_t1 -1.0
 x104_v5_t1 slots_t1 -1.0
 x104_v5_t1 window_x104 1.0
 x105_v5_t1 obj 0.8652720599463204
 x105_v5_t1 one_v5 1.0
 x105_v5_t1 teammax_t1 1.0
 x105_v5_t1 teammin_t1 -1.0
 x105_v5_t1 slots_t1 -1.0
 x105_v5_t1 window_x105 1.0
 x106_v6_t1 obj 0.9325128266926748
 x106_v6_t1 one_v6 1.0
 x106_v6_t1 teammax_t1 1.0
 x106_v6_t1 teammin_t1 -1.0
 x106_v6_t1 slots_t1 -1.0
 x106_v6_t1 window_x106 1.0
 x107_v6_t1 obj 0.9325128266926748
 x107_v6_t1 one_v6 1.0
 x107_v6_t1 teammax_t1 1.0
 x107_v6_t1 teammin_t1 -1.0
 x107_v6_t1 slots_t1 -1.0
 x107_v6_t1 window_x107 1.0
 x108_v6_t1 obj 0.9325128266926748
 x108_v6_t1 one_v6 1.0
 x108_v6_t1 teammax_t1 1.0
 x108_v6_t1 teammin_t1 -1.0
 x108_v6_t1 slots_t1 -1.0
 x108_v6_t1 window_x108 1.0
 x109_v6_t1 obj 0.9325128266926748
 x109_v6_t1 one_v6 1.0
 x109_v6_t1 teammax_t1 1.0
 x109_v6_t1 teammin_t1 -1.0
 x109_v6_t1 slots_t1 -1.0
 x109_v6_t1 window_x109 1.0
 x110_v6_t1 obj 0.9325128266926748
 x110_v6_t1 one_v6 1.0
 x110_v6_t1 teammax_t1 1.0
 x110_v6_t1 teammin_t1 -1.0
 x110_v6_t1 slots_t1 -1.0
 x110_v6_t1 window_x110 1.0
 x111_v6_t1 obj 0.9325128266926748
 x111_v6_t1 one_v6 1.0
 x111_v6_t1 teammax_t1 1.0
 x111_v6_t1 teammin_t1 -1.0
 x111_v6_t1 slots_t1 -1.0
 x111_v6_t1 window_x111 1.0
 x112_v6_t1 obj 0.9325128266926748
 x112_v6_t1 one_v6 1.0
 x112_v6_t1 teammax_t1 1.0
 x112_v6_t1 teammin_t1 -1.0
 x112_v6_t1 slots_t1 -1.0
 x112_v6_t1 window_x112 1.0
 x113_v6_t1 obj 0.9325128266926748
 x113_v6_t1 one_v6 1.0
 x113_v6_t1 teammax_t1 1.0
 x113_v6_t1 teammin_t1 -1.0
 x113_v6_t1 slots_t1 -1.0
 x113_v6_t1 window_x113 1.0
 x114_v6_t1 obj 0.9325128266926748
 x114_v6_t1 one_v6 1.0
 x114_v6_t1 teammax_t1 1.0
 x114_v6_t1 teammin_t1 -1.0
 x114_v6_t1 slots_t1 -1.0
 x114_v6_t1 window_x114 1.0
 x115_v6_t1 obj 0.9325128266926748
 x115_v6_t1 one_v6 1.0
 x115_v6_t1 teammax_t1 1.0
 x115_v6_t1 teammin_t1 -1.0
 x115_v6_t1 slots_t1 -1.0
 x115_v6_t1 window_x115 1.0
 x116_v6_t1 obj 0.9325128266926748
 x116_v6_t1 one_v6 1.0
 x116_v6_t1 teammax_t1 1.0
 x116_v6_t1 teammin_t1 -1.0
 x116_v6_t1 slots_t1 -1.0
 x116_v6_t1 window_x116 1.0
 x117_v6_t1 obj 0.9325128266926748
 x117_v6_t1 one_v6 1.0
 x117_v6_t1 teammax_t1 1.0
 x117_v6_t1 teammin_t1 -1.0
 x117_v6_t1 slots_t1 -1.0
 x117_v6_t1 window_x117 1.0
 x118_v0_t2 obj 1.1541308963474504
 x118_v0_t2 one_v0 1.0
 x118_v0_t2 teammax_t2 1.0
 x118_v0_t2 teammin_t2 -1.0
 x118_v0_t2 slots_t2 -1.0
 x118_v0_t2 window_x118 1.0
 x119_v0_t2 obj 1.2186484820283812
 x119_v0_t2 one_v0 1.0
 x119_v0_t2 teammax_t2 1.0
 x119_v0_t2 teammin_t2 -1.0
 x119_v0_t2 slots_t2 -1.0
 x119_v0_t2 window_x119 1.0
 x120_v0_t2 obj 1.1984762082725195
 x120_v0_t2 one_v0 1.0
 x120_v0_t2 teammax_t2 1.0
 x120_v0_t2 teammin_t2 -1.0
 x120_v0_t2 slots_t2 -1.0
 x120_v0_t2 window_x120 1.0
 x121_v0_t2 obj 1.0392021034877552
 x121_v0_t2 one_v0 1.0
 x121_v0_t2 teammax_t2 1.0
 x121_v0_t2 teammin_t2 -1.0
 x121_v0_t2 slots_t2 -1.0
 x121_v0_t2 window_x121 1.0
 x122_v0_t2 obj 1.1613681609631024
 x122_v0_t2 one_v0 1.0
 x122_v0_t2 teammax_t2 1.0
 x122_v0_t2 teammin_t2 -1.0
 x122_v0_t2 slots_t2 -1.0
 x122_v0_t2 window_x122 1.0
 x123_v0_t2 obj 1.169381187978767
 x123_v0_t2 one_v0 1.0
 x123_v0_t2 teammax_t2 1.0
 x123_v0_t2 teammin_t2 -1.0
 x123_v0_t2 slots_t2 -1.0
 x123_v0_t2 window_x123 1.0
 x124_v0_t2 obj 0.8671082631602562
 x124_v0_t2 one_v0 1.0
 x124_v0_t2 teammax_t2 1.0
 x124_v0_t2 teammin_t2 -1.0
 x124_v0_t2 slots_t2 -1.0
 x124_v0_t2 window_x124 1.0
 x125_v0_t2 obj 1.176615378461342
 x125_v0_t2 one_v0 1.0
 x125_v0_t2 teammax_t2 1.0
 x125_v0_t2 teammin_t2 -1.0
 x125_v0_t2 slots_t2 -1.0
 x125_v0_t2 window_x125 1.0
 x126_v0_t2 obj 1.1998134926723913
 x126_v0_t2 one_v0 1.0
 x126_v0_t2 teammax_t2 1.0
 x126_v0_t2 teammin_t2 -1.0
 x126_v0_t2 slots_t2 -1.0
 x126_v0_t2 window_x126 1.0
 x127_v1_t2 obj 0.691388865765621
 x127_v1_t2 one_v1 1.0
 x127_v1_t2 teammax_t2 1.0
 x127_v1_t2 teammin_t2 -1.0
 x127_v1_t2 slots_t2 -1.0
 x127_v1_t2 window_x127 1.0
 x128_v1_t2 obj 0.6893675578228504
 x128_v1_t2 one_v1 1.0
 x128_v1_t2 teammax_t2 1.0
 x128_v1_t2 teammin_t2 -1.0
 x128_v1_t2 slots_t2 -1.0
 x128_v1_t2 window_x128 1.0
 x129_v1_t2 obj 0.7042546762459959
 x129_v1_t2 one_v1 1.0
 x129_v1_t2 teammax_t2 1.0
 x129_v1_t2 teammin_t2 -1.0
 x129_v1_t2 slots_t2 -1.0
 x129_v1_t2 window_x129 1.0
 x130_v1_t2 obj 0.6979411466634655
 x130_v1_t2 one_v1 1.0
 x130_v1_t2 teammax_t2 1.0
 x130_v1_t2 teammin_t2 -1.0
 x130_v1_t2 slots_t2 -1.0
 x130_v1_t2 window_x130 1.0
 x131_v1_t2 obj 0.7393664857583206
 x131_v1_t2 one_v1 1.0
 x131_v1_t2 teammax_t2 1.0
 x131_v1_t2 teammin_t2 -1.0
 x131_v1_t2 slots_t2 -1.0
 x131_v1_t2 window_x131 1.0
 x132_v1_t2 obj 0.7693093972562955
 x132_v1_t2 one_v1 1.0
 x132_v1_t2 teammax_t2 1.0
 x132_v1_t2 teammin_t2 -1.0
 x132_v1_t2 slots_t2 -1.0
 x132_v1_t2 window_x132 1.0
 x133_v2_t2 obj 0.8671714335917413
 x133_v2_t2 one_v2 1.0
 x133_v2_t2 teammax_t2 1.0
 x133_v2_t2 teammin_t2 -1.0
 x133_v2_t2 slots_t2 -1.0
 x133_v2_t2 window_x133 1.0
 x134_v2_t2 obj 0.8382521442437465
 x134_v2_t2 one_v2 1.0
 x134_v2_t2 teammax_t2 1.0
 x134_v2_t2 teammin_t2 -1.0
 x134_v2_t2 slots_t2 -1.0
 x134_v2_t2 window_x134 1.0
 x135_v2_t2 obj 0.9192893668291969
 x135_v2_t2 one_v2 1.0
 x135_v2_t2 teammax_t2 1.0
 x135_v2_t2 teammin_t2 -1.0
 x135_v2_t2 slots_t2 -1.0
 x135_v2_t2 window_x135 1.0
 x136_v2_t2 obj 0.8821882434807873
 x136_v2_t2 one_v2 1.0
 x136_v2_t2 teammax_t2 1.0
 x136_v2_t2 teammin_t2 -1.0
 x136_v2_t2 slots_t2 -1.0
 x136_v2_t2 window_x136 1.0
 x137_v2_t2 obj 0.8693289510845279
 x137_v2_t2 one_v2 1.0
 x137_v2_t2 teammax_t2 1.0
 x137_v2_t2 teammin_t2 -1.0
 x137_v2_t2 slots_t2 -1.0
 x137_v2_t2 window_x137 1.0
 x138_v2_t2 obj 0.8709443784570966
 x138_v2_t2 one_v2 1.0
 x138_v2_t2 teammax_t2 1.0
 x138_v2_t2 teammin_t2 -1.0
 x138_v2_t2 slots_t2 -1.0
 x138_v2_t2 window_x138 1.0
 x139_v2_t2 obj 0.8821753204769649
 x139_v2_t2 one_v2 1.0
 x139_v2_t2 teammax_t2 1.0
 x139_v2_t2 teammin_t2 -1.0
 x139_v2_t2 slots_t2 -1.0
 x139_v2_t2 window_x139 1.0
 x140_v2_t2 obj 0.9072796079638515
 x140_v2_t2 one_v2 1.0
 x140_v2_t2 teammax_t2 1.0
 x140_v2_t2 teammin_t2 -1.0
 x140_v2_t2 slots_t2 -1.0
 x140_v2_t2 window_x140 1.0
 x141_v2_t2 obj 0.9597390339921511
 x141_v2_t2 one_v2 1.0
 x141_v2_t2 teammax_t2 1.0
 x141_v2_t2 teammin_t2 -1.0
 x141_v2_t2 slots_t2 -1.0
 x141_v2_t2 window_x141 1.0
 x142_v3_t2 obj 1.00866243091057
 x142_v3_t2 one_v3 1.0
 x142_v3_t2 teammax_t2 1.0
 x142_v3_t2 teammin_t2 -1.0
 x142_v3_t2 slots_t2 -1.0
 x142_v3_t2 window_x142 1.0
 x143_v3_t2 obj 0.9884437416711133
 x143_v3_t2 one_v3 1.0
 x143_v3_t2 teammax_t2 1.0
 x143_v3_t2 teammin_t2 -1.0
 x143_v3_t2 slots_t2 -1.0
 x143_v3_t2 window_x143 1.0
 x144_v3_t2 obj 1.0003331283650498
 x144_v3_t2 one_v3 1.0
 x144_v3_t2 teammax_t2 1.0
 x144_v3_t2 teammin_t2 -1.0
 x144_v3_t2 slots_t2 -1.0
 x144_v3_t2 window_x144 1.0
 x145_v3_t2 obj 0.9894589539396823
 x145_v3_t2 one_v3 1.0
 x145_v3_t2 teammax_t2 1.0
 x145_v3_t2 teammin_t2 -1.0
 x145_v3_t2 slots_t2 -1.0
 x145_v3_t2 window_x145 1.0
 x146_v3_t2 obj 1.155040675040615
 x146_v3_t2 one_v3 1.0
 x146_v3_t2 teammax_t2 1.0
 x146_v3_t2 teammin_t2 -1.0
 x146_v3_t2 slots_t2 -1.0
 x146_v3_t2 window_x146 1.0
 x147_v3_t2 obj 1.0292512805603584
 x147_v3_t2 one_v3 1.0
 x147_v3_t2 teammax_t2 1.0
 x147_v3_t2 teammin_t2 -1.0
 x147_v3_t2 slots_t2 -1.0
 x147_v3_t2 window_x147 1.0
 x148_v3_t2 obj 1.01628642516461
 x148_v3_t2 one_v3 1.0
 x148_v3_t2 teammax_t2 1.0
 x148_v3_t2 teammin_t2 -1.0
 x148_v3_t2 slots_t2 -1.0
 x148_v3_t2 window_x148 1.0
 x149_v3_t2 obj 1.0263719803329492
 x149_v3_t2 one_v3 1.0
 x149_v3_t2 teammax_t2 1.0
 x149_v3_t2 teammin_t2 -1.0
 x149_v3_t2 slots_t2 -1.0
 x149_v3_t2 window_x149 1.0
 x150_v4_t2 obj 0.6208077327180068
 x150_v4_t2 one_v4 1.0
 x150_v4_t2 teammax_t2 1.0
 x150_v4_t2 teammin_t2 -1.0
 x150_v4_t2 slots_t2 -1.0
 x150_v4_t2 window_x150 1.0
 x151_v4_t2 obj 0.6171007078112543
 x151_v4_t2 one_v4 1.0
 x151_v4_t2 teammax_t2 1.0
 x151_v4_t2 teammin_t2 -1.0
 x151_v4_t2 slots_t2 -1.0
 x151_v4_t2 window_x151 1.0
 x152_v4_t2 obj 0.6777737575035873
 x152_v4_t2 one_v4 1.0
 x152_v4_t2 teammax_t2 1.0
 x152_v4_t2 teammin_t2 -1.0
 x152_v4_t2 slots_t2 -1.0
 x152_v4_t2 window_x152 1.0
 x153_v4_t2 obj 0.6361524703792901
 x153_v4_t2 one_v4 1.0
 x153_v4_t2 teammax_t2 1.0
 x153_v4_t2 teammin_t2 -1.0
 x153_v4_t2 slots_t2 -1.0
 x153_v4_t2 window_x153 1.0
 x154_v4_t2 obj 0.6380722269639343
 x154_v4_t2 one_v4 1.0
 x154_v4_t2 teammax_t2 1.0
 x154_v4_t2 teammin_t2 -1.0
 x154_v4_t2 slots_t2 -1.0
 x154_v4_t2 window_x154 1.0
 x155_v4_t2 obj 0.6728471164766658
 x155_v4_t2 one_v4 1.0
 x155_v4_t2 teammax_t2 1.0
 x155_v4_t2 teammin_t2 -1.0
 x155_v4_t2 slots_t2 -1.0
 x155_v4_t2 window_x155 1.0
 x156_v4_t2 obj 0.779962563293172
 x156_v4_t2 one_v4 1.0
 x156_v4_t2 teammax_t2 1.0
 x156_v4_t2 teammin_t2 -1.0
 x156_v4_t2 slots_t2 -1.0
 x156_v4_t2 window_x156 1.0
 x157_v5_t2 obj 0.8136307188988006
 x157_v5_t2 one_v5 1.0
 x157_v5_t2 teammax_t2 1.0
 x157_v5_t2 teammin_t2 -1.0
 x157_v5_t2 slots_t2 -1.0
 x157_v5_t2 window_x157 1.0
 x158_v5_t2 obj 0.8072113080076516
 x158_v5_t2 one_v5 1.0
 x158_v5_t2 teammax_t2 1.0
 x158_v5_t2 teammin_t2 -1.0
 x158_v5_t2 slots_t2 -1.0
 x158_v5_t2 window_x158 1.0
 x159_v5_t2 obj 0.816508271871534
 x159_v5_t2 one_v5 1.0
 x159_v5_t2 teammax_t2 1.0
 x159_v5_t2 teammin_t2 -1.0
 x159_v5_t2 slots_t2 -1.0
 x159_v5_t2 window_x159 1.0
 x160_v5_t2 obj 0.8158784257907952
 x160_v5_t2 one_v5 1.0
 x160_v5_t2 teammax_t2 1.0
 x160_v5_t2 teammin_t2 -1.0
 x160_v5_t2 slots_t2 -1.0
 x160_v5_t2 window_x160 1.0
 x161_v5_t2 obj 0.8197458186121491
 x161_v5_t2 one_v5 1.0
 x161_v5_t2 teammax_t2 1.0
 x161_v5_t2 teammin_t2 -1.0
 x161_v5_t2 slots_t2 -1.0
 x161_v5_t2 window_x161 1.0
 x162_v5_t2 obj 0.8214677771676412
 x162_v5_t2 one_v5 1.0
 x162_v5_t2 teammax_t2 1.0
 x162_v5_t2 teammin_t2 -1.0
 x162_v5_t2 slots_t2 -1.0
 x162_v5_t2 window_x162 1.0
 x163_v5_t2 obj 0.8230069987451832
 x163_v5_t2 one_v5 1.0
 x163_v5_t2 teammax_t2 1.0
 x163_v5_t2 teammin_t2 -1.0
 x163_v5_t2 slots_t2 -1.0
 x163_v5_t2 window_x163 1.0
 x164_v5_t2 obj 0.899663877596795
 x164_v5_t2 one_v5 1.0
 x164_v5_t2 teammax_t2 1.0
 x164_v5_t2 teammin_t2 -1.0
 x164_v5_t2 slots_t2 -1.0
 x164_v5_t2 window_x164 1.0
 x165_v5_t2 obj 0.8164183938036205
 x165_v5_t2 one_v5 1.0
 x165_v5_t2 teammax_t2 1.0
 x165_v5_t2 teammin_t2 -1.0
 x165_v5_t2 slots_t2 -1.0
 x165_v5_t2 window_x165 1.0
 x166_v6_t2 obj 0.8632828343533604
 x166_v6_t2 one_v6 1.0
 x166_v6_t2 teammax_t2 1.0
 x166_v6_t2 teammin_t2 -1.0
 x166_v6_t2 slots_t2 -1.0
 x166_v6_t2 window_x166 1.0
 x167_v6_t2 obj 1.0782820619956563
 x167_v6_t2 one_v6 1.0
 x167_v6_t2 teammax_t2 1.0
 x167_v6_t2 teammin_t2 -1.0
 x167_v6_t2 slots_t2 -1.0
 x167_v6_t2 window_x167 1.0
 x168_v6_t2 obj 0.863274580014771
 x168_v6_t2 one_v6 1.0
 x168_v6_t2 teammax_t2 1.0
 x168_v6_t2 teammin_t2 -1.0
 x168_v6_t2 slots_t2 -1.0
 x168_v6_t2 window_x168 1.0
 x169_v6_t2 obj 0.8633032796270781
 x169_v6_t2 one_v6 1.0
 x169_v6_t2 teammax_t2 1.0
 x169_v6_t2 teammin_t2 -1.0
 x169_v6_t2 slots_t2 -1.0
 x169_v6_t2 window_x169 1.0
 x170_v6_t2 obj 0.8632822217675704
 x170_v6_t2 one_v6 1.0
 x170_v6_t2 teammax_t2 1.0
 x170_v6_t2 teammin_t2 -1.0
 x170_v6_t2 slots_t2 -1.0
 x170_v6_t2 window_x170 1.0
 x171_v6_t2 obj 0.8633092586609782
 x171_v6_t2 one_v6 1.0
 x171_v6_t2 teammax_t2 1.0
 x171_v6_t2 teammin_t2 -1.0
 x171_v6_t2 slots_t2 -1.0
 x171_v6_t2 window_x171 1.0
 x172_v6_t2 obj 0.8653194349538654
 x172_v6_t2 one_v6 1.0
 x172_v6_t2 teammax_t2 1.0
 x172_v6_t2 teammin_t2 -1.0
 x172_v6_t2 slots_t2 -1.0
 x172_v6_t2 window_x172 1.0
 x173_v6_t2 obj 0.8652194009757954
 x173_v6_t2 one_v6 1.0
 x173_v6_t2 teammax_t2 1.0
 x173_v6_t2 teammin_t2 -1.0
 x173_v6_t2 slots_t2 -1.0
 x173_v6_t2 window_x173 1.0
 x174_v6_t2 obj 0.8740849276887654
 x174_v6_t2 one_v6 1.0
 x174_v6_t2 teammax_t2 1.0
 x174_v6_t2 teammin_t2 -1.0
 x174_v6_t2 slots_t2 -1.0
 x174_v6_t2 window_x174 1.0
 x175_v6_t2 obj 0.8633126071780717
 x175_v6_t2 one_v6 1.0
 x175_v6_t2 teammax_t2 1.0
 x175_v6_t2 teammin_t2 -1.0
 x175_v6_t2 slots_t2 -1.0
 x175_v6_t2 window_x175 1.0
 x176_v6_t2 obj 0.8632743384166564
 x176_v6_t2 one_v6 1.0
 x176_v6_t2 teammax_t2 1.0
 x176_v6_t2 teammin_t2 -1.0
 x176_v6_t2 slots_t2 -1.0
 x176_v6_t2 window_x176 1.0
 x177_v6_t2 obj 0.8632731956739341
 x177_v6_t2 one_v6 1.0
 x177_v6_t2 teammax_t2 1.0
 x177_v6_t2 teammin_t2 -1.0
 x177_v6_t2 slots_t2 -1.0
 x177_v6_t2 window_x177 1.0
 x178_v0_t0 obj 0.8060397591825414
 x178_v0_t0 one_v0 1.0
 x178_v0_t0 teammax_t0 1.0
 x178_v0_t0 teammin_t0 -1.0
 x178_v0_t0 slots_t0 -1.0
 x178_v0_t0 window_x178 1.0
 x179_v0_t0 obj 0.8060397591825414
 x179_v0_t0 one_v0 1.0
 x179_v0_t0 teammax_t0 1.0
 x179_v0_t0 teammin_t0 -1.0
 x179_v0_t0 slots_t0 -1.0
 x179_v0_t0 window_x179 1.0
 x180_v0_t0 obj 0.8060397591825414
 x180_v0_t0 one_v0 1.0
 x180_v0_t0 teammax_t0 1.0
 x180_v0_t0 teammin_t0 -1.0
 x180_v0_t0 slots_t0 -1.0
 x180_v0_t0 window_x180 1.0
 x181_v0_t0 obj 0.9044094569922143
 x181_v0_t0 one_v0 1.0
 x181_v0_t0 teammax_t0 1.0
 x181_v0_t0 teammin_t0 -1.0
 x181_v0_t0 slots_t0 -1.0
 x181_v0_t0 window_x181 1.0
 x182_v0_t0 obj 0.9044094569922143
 x182_v0_t0 one_v0 1.0
 x182_v0_t0 teammax_t0 1.0
 x182_v0_t0 teammin_t0 -1.0
 x182_v0_t0 slots_t0 -1.0
 x182_v0_t0 window_x182 1.0
 x183_v1_t0 obj 0.6003756207262139
 x183_v1_t0 one_v1 1.0
 x183_v1_t0 teammax_t0 1.0
 x183_v1_t0 teammin_t0 -1.0
 x183_v1_t0 slots_t0 -1.0
 x183_v1_t0 window_x183 1.0
 x184_v1_t0 obj 0.6003756207262139
 x184_v1_t0 one_v1 1.0
 x184_v1_t0 teammax_t0 1.0
 x184_v1_t0 teammin_t0 -1.0
 x184_v1_t0 slots_t0 -1.0
 x184_v1_t0 window_x184 1.0
 x185_v1_t0 obj 0.6591432199576596
 x185_v1_t0 one_v1 1.0
 x185_v1_t0 teammax_t0 1.0
 x185_v1_t0 teammin_t0 -1.0
 x185_v1_t0 slots_t0 -1.0
 x185_v1_t0 window_x185 1.0
 x186_v1_t0 obj 0.6591432199576596
 x186_v1_t0 one_v1 1.0
 x186_v1_t0 teammax_t0 1.0
 x186_v1_t0 teammin_t0 -1.0
 x186_v1_t0 slots_t0 -1.0
 x186_v1_t0 window_x186 1.0
 x187_v1_t0 obj 0.7698334392742177
 x187_v1_t0 one_v1 1.0
 x187_v1_t0 teammax_t0 1.0
 x187_v1_t0 teammin_t0 -1.0
 x187_v1_t0 slots_t0 -1.0
 x187_v1_t0 window_x187 1.0
 x188_v2_t0 obj 0.883462075996982
 x188_v2_t0 one_v2 1.0
 x188_v2_t0 teammax_t0 1.0
 x188_v2_t0 teammin_t0 -1.0
 x188_v2_t0 slots_t0 -1.0
 x188_v2_t0 window_x188 1.0
 x189_v2_t0 obj 0.8903225061726032
 x189_v2_t0 one_v2 1.0
 x189_v2_t0 teammax_t0 1.0
 x189_v2_t0 teammin_t0 -1.0
 x189_v2_t0 slots_t0 -1.0
 x189_v2_t0 window_x189 1.0
 x190_v2_t0 obj 0.8903225061726032
 x190_v2_t0 one_v2 1.0
 x190_v2_t0 teammax_t0 1.0
 x190_v2_t0 teammin_t0 -1.0
 x190_v2_t0 slots_t0 -1.0
 x190_v2_t0 window_x190 1.0
 x191_v2_t0 obj 0.9559483226537642
 x191_v2_t0 one_v2 1.0
 x191_v2_t0 teammax_t0 1.0
 x191_v2_t0 teammin_t0 -1.0
 x191_v2_t0 slots_t0 -1.0
 x191_v2_t0 window_x191 1.0
 x192_v2_t0 obj 0.9559483226537642
 x192_v2_t0 one_v2 1.0
 x192_v2_t0 teammax_t0 1.0
 x192_v2_t0 teammin_t0 -1.0
 x192_v2_t0 slots_t0 -1.0
 x192_v2_t0 window_x192 1.0
 x193_v3_t0 obj 1.0357909383401234
 x193_v3_t0 one_v3 1.0
 x193_v3_t0 teammax_t0 1.0
 x193_v3_t0 teammin_t0 -1.0
 x193_v3_t0 slots_t0 -1.0
 x193_v3_t0 window_x193 1.0
 x194_v3_t0 obj 1.0407906061980903
 x194_v3_t0 one_v3 1.0
 x194_v3_t0 teammax_t0 1.0
 x194_v3_t0 teammin_t0 -1.0
 x194_v3_t0 slots_t0 -1.0
 x194_v3_t0 window_x194 1.0
 x195_v3_t0 obj 1.075050115547333
 x195_v3_t0 one_v3 1.0
 x195_v3_t0 teammax_t0 1.0
 x195_v3_t0 teammin_t0 -1.0
 x195_v3_t0 slots_t0 -1.0
 x195_v3_t0 window_x195 1.0
 x196_v3_t0 obj 1.0207882147465488
 x196_v3_t0 one_v3 1.0
 x196_v3_t0 teammax_t0 1.0
 x196_v3_t0 teammin_t0 -1.0
 x196_v3_t0 slots_t0 -1.0
 x196_v3_t0 window_x196 1.0
 x197_v3_t0 obj 1.0407906061980903
 x197_v3_t0 one_v3 1.0
 x197_v3_t0 teammax_t0 1.0
 x197_v3_t0 teammin_t0 -1.0
 x197_v3_t0 slots_t0 -1.0
 x197_v3_t0 window_x197 1.0
 x198_v4_t0 obj 0.5220954711131266
 x198_v4_t0 one_v4 1.0
 x198_v4_t0 teammax_t0 1.0
 x198_v4_t0 teammin_t0 -1.0
 x198_v4_t0 slots_t0 -1.0
 x198_v4_t0 window_x198 1.0
 x199_v4_t0 obj 0.572088965391927
 x199_v4_t0 one_v4 1.0
 x199_v4_t0 teammax_t0 1.0
 x199_v4_t0 teammin_t0 -1.0
 x199_v4_t0 slots_t0 -1.0
 x199_v4_t0 window_x199 1.0
 x200_v4_t0 obj 0.5220954711131266
 x200_v4_t0 one_v4 1.0
 x200_v4_t0 teammax_t0 1.0
 x200_v4_t0 teammin_t0 -1.0
 x200_v4_t0 slots_t0 -1.0
 x200_v4_t0 window_x200 1.0
 x201_v4_t0 obj 0.5220954711131266
 x201_v4_t0 one_v4 1.0
 x201_v4_t0 teammax_t0 1.0
 x201_v4_t0 teammin_t0 -1.0
 x201_v4_t0 slots_t0 -1.0
 x201_v4_t0 window_x201 1.0
 x202_v4_t0 obj 0.5220954711131266
 x202_v4_t0 one_v4 1.0
 x202_v4_t0 teammax_t0 1.0
 x202_v4_t0 teammin_t0 -1.0
 x202_v4_t0 slots_t0 -1.0
 x202_v4_t0 window_x202 1.0
 x203_v5_t0 obj 0.8359388443772232
 x203_v5_t0 one_v5 1.0
 x203_v5_t0 teammax_t0 1.0
 x203_v5_t0 teammin_t0 -1.0
 x203_v5_t0 slots_t0 -1.0
 x203_v5_t0 window_x203 1.0
 x204_v5_t0 obj 0.8373036401293155
 x204_v5_t0 one_v5 1.0
 x204_v5_t0 teammax_t0 1.0
 x204_v5_t0 teammin_t0 -1.0
 x204_v5_t0 slots_t0 -1.0
 x204_v5_t0 window_x204 1.0
 x205_v5_t0 obj 0.8785974378412447
 x205_v5_t0 one_v5 1.0
 x205_v5_t0 teammax_t0 1.0
 x205_v5_t0 teammin_t0 -1.0
 x205_v5_t0 slots_t0 -1.0
 x205_v5_t0 window_x205 1.0
 x206_v5_t0 obj 0.8785974378412447
 x206_v5_t0 one_v5 1.0
 x206_v5_t0 teammax_t0 1.0
 x206_v5_t0 teammin_t0 -1.0
 x206_v5_t0 slots_t0 -1.0
 x206_v5_t0 window_x206 1.0
 x207_v5_t0 obj 0.8373036401293155
 x207_v5_t0 one_v5 1.0
 x207_v5_t0 teammax_t0 1.0
 x207_v5_t0 teammin_t0 -1.0
 x207_v5_t0 slots_t0 -1.0
 x207_v5_t0 window_x207 1.0
 x208_v6_t0 obj 0.8102579942487207
 x208_v6_t0 one_v6 1.0
 x208_v6_t0 teammax_t0 1.0
 x208_v6_t0 teammin_t0 -1.0
 x208_v6_t0 slots_t0 -1.0
 x208_v6_t0 window_x208 1.0
 x209_v6_t0 obj 0.8102579942487207
 x209_v6_t0 one_v6 1.0
 x209_v6_t0 teammax_t0 1.0
 x209_v6_t0 teammin_t0 -1.0
 x209_v6_t0 slots_t0 -1.0
 x209_v6_t0 window_x209 1.0
 x210_v6_t0 obj 0.8496027893687175
 x210_v6_t0 one_v6 1.0
 x210_v6_t0 teammax_t0 1.0
 x210_v6_t0 teammin_t0 -1.0
 x210_v6_t0 slots_t0 -1.0
 x210_v6_t0 window_x210 1.0
 x211_v6_t0 obj 0.8496027893687175
 x211_v6_t0 one_v6 1.0
 x211_v6_t0 teammax_t0 1.0
 x211_v6_t0 teammin_t0 -1.0
 x211_v6_t0 slots_t0 -1.0
 x211_v6_t0 window_x211 1.0
 x212_v6_t0 obj 0.9021992496791671
 x212_v6_t0 one_v6 1.0
 x212_v6_t0 teammax_t0 1.0
 x212_v6_t0 teammin_t0 -1.0
 x212_v6_t0 slots_t0 -1.0
 x212_v6_t0 window_x212 1.0
 x213_v0_t1 obj 1.143332366589719
 x213_v0_t1 one_v0 1.0
 x213_v0_t1 teammax_t1 1.0
 x213_v0_t1 teammin_t1 -1.0
 x213_v0_t1 slots_t1 -1.0
 x213_v0_t1 window_x213 1.0
 x214_v0_t1 obj 1.6118488234945216
 x214_v0_t1 one_v0 1.0
 x214_v0_t1 teammax_t1 1.0
 x214_v0_t1 teammin_t1 -1.0
 x214_v0_t1 slots_t1 -1.0
 x214_v0_t1 window_x214 1.0
 x215_v0_t1 obj 1.143332366589719
 x215_v0_t1 one_v0 1.0
 x215_v0_t1 teammax_t1 1.0
 x215_v0_t1 teammin_t1 -1.0
 x215_v0_t1 slots_t1 -1.0
 x215_v0_t1 window_x215 1.0
 x216_v0_t1 obj 1.143332366589719
 x216_v0_t1 one_v0 1.0
 x216_v0_t1 teammax_t1 1.0
 x216_v0_t1 teammin_t1 -1.0
 x216_v0_t1 slots_t1 -1.0
 x216_v0_t1 window_x216 1.0
 x217_v0_t1 obj 1.6118488234945216
 x217_v0_t1 one_v0 1.0
 x217_v0_t1 teammax_t1 1.0
 x217_v0_t1 teammin_t1 -1.0
 x217_v0_t1 slots_t1 -1.0
 x217_v0_t1 window_x217 1.0
 x218_v1_t1 obj 0.7901935958385582
 x218_v1_t1 one_v1 1.0
 x218_v1_t1 teammax_t1 1.0
 x218_v1_t1 teammin_t1 -1.0
 x218_v1_t1 slots_t1 -1.0
 x218_v1_t1 window_x218 1.0
 x219_v1_t1 obj 0.8077559028309429
 x219_v1_t1 one_v1 1.0
 x219_v1_t1 teammax_t1 1.0
 x219_v1_t1 teammin_t1 -1.0
 x219_v1_t1 slots_t1 -1.0
 x219_v1_t1 window_x219 1.0
 x220_v1_t1 obj 0.8317439952365513
 x220_v1_t1 one_v1 1.0
 x220_v1_t1 teammax_t1 1.0
 x220_v1_t1 teammin_t1 -1.0
 x220_v1_t1 slots_t1 -1.0
 x220_v1_t1 window_x220 1.0
 x221_v1_t1 obj 0.849306302228936
 x221_v1_t1 one_v1 1.0
 x221_v1_t1 teammax_t1 1.0
 x221_v1_t1 teammin_t1 -1.0
 x221_v1_t1 slots_t1 -1.0
 x221_v1_t1 window_x221 1.0
 x222_v1_t1 obj 0.932217321251933
 x222_v1_t1 one_v1 1.0
 x222_v1_t1 teammax_t1 1.0
 x222_v1_t1 teammin_t1 -1.0
 x222_v1_t1 slots_t1 -1.0
 x222_v1_t1 window_x222 1.0
 x223_v2_t1 obj 1.0846703716022175
 x223_v2_t1 one_v2 1.0
 x223_v2_t1 teammax_t1 1.0
 x223_v2_t1 teammin_t1 -1.0
 x223_v2_t1 slots_t1 -1.0
 x223_v2_t1 window_x223 1.0
 x224_v2_t1 obj 1.0906736367829735
 x224_v2_t1 one_v2 1.0
 x224_v2_t1 teammax_t1 1.0
 x224_v2_t1 teammin_t1 -1.0
 x224_v2_t1 slots_t1 -1.0
 x224_v2_t1 window_x224 1.0
 x225_v2_t1 obj 1.091349474569044
 x225_v2_t1 one_v2 1.0
 x225_v2_t1 teammax_t1 1.0
 x225_v2_t1 teammin_t1 -1.0
 x225_v2_t1 slots_t1 -1.0
 x225_v2_t1 window_x225 1.0
 x226_v2_t1 obj 1.1225153071187484
 x226_v2_t1 one_v2 1.0
 x226_v2_t1 teammax_t1 1.0
 x226_v2_t1 teammin_t1 -1.0
 x226_v2_t1 slots_t1 -1.0
 x226_v2_t1 window_x226 1.0
 x227_v2_t1 obj 1.12463915579216
 x227_v2_t1 one_v2 1.0
 x227_v2_t1 teammax_t1 1.0
 x227_v2_t1 teammin_t1 -1.0
 x227_v2_t1 slots_t1 -1.0
 x227_v2_t1 window_x227 1.0
 x228_v3_t1 obj 1.2142238270314307
 x228_v3_t1 one_v3 1.0
 x228_v3_t1 teammax_t1 1.0
 x228_v3_t1 teammin_t1 -1.0
 x228_v3_t1 slots_t1 -1.0
 x228_v3_t1 window_x228 1.0
 x229_v3_t1 obj 1.2190011847090514
 x229_v3_t1 one_v3 1.0
 x229_v3_t1 teammax_t1 1.0
 x229_v3_t1 teammin_t1 -1.0
 x229_v3_t1 slots_t1 -1.0
 x229_v3_t1 window_x229 1.0
 x230_v3_t1 obj 1.2527162117946335
 x230_v3_t1 one_v3 1.0
 x230_v3_t1 teammax_t1 1.0
 x230_v3_t1 teammin_t1 -1.0
 x230_v3_t1 slots_t1 -1.0
 x230_v3_t1 window_x230 1.0
 x231_v3_t1 obj 1.2574935694722542
 x231_v3_t1 one_v3 1.0
 x231_v3_t1 teammax_t1 1.0
 x231_v3_t1 teammin_t1 -1.0
 x231_v3_t1 slots_t1 -1.0
 x231_v3_t1 window_x231 1.0
 x232_v3_t1 obj 1.2762918641158296
 x232_v3_t1 one_v3 1.0
 x232_v3_t1 teammax_t1 1.0
 x232_v3_t1 teammin_t1 -1.0
 x232_v3_t1 slots_t1 -1.0
 x232_v3_t1 window_x232 1.0
 x233_v4_t1 obj 0.7208619249038142
 x233_v4_t1 one_v4 1.0
 x233_v4_t1 teammax_t1 1.0
 x233_v4_t1 teammin_t1 -1.0
 x233_v4_t1 slots_t1 -1.0
 x233_v4_t1 window_x233 1.0
 x234_v4_t1 obj 0.7444276745966802
 x234_v4_t1 one_v4 1.0
 x234_v4_t1 teammax_t1 1.0
 x234_v4_t1 teammin_t1 -1.0
 x234_v4_t1 slots_t1 -1.0
 x234_v4_t1 window_x234 1.0
 x235_v4_t1 obj 0.7590745708282666
 x235_v4_t1 one_v4 1.0
 x235_v4_t1 teammax_t1 1.0
 x235_v4_t1 teammin_t1 -1.0
 x235_v4_t1 slots_t1 -1.0
 x235_v4_t1 window_x235 1.0
 x236_v4_t1 obj 0.7826403205211327
 x236_v4_t1 one_v4 1.0
 x236_v4_t1 teammax_t1 1.0
 x236_v4_t1 teammin_t1 -1.0
 x236_v4_t1 slots_t1 -1.0
 x236_v4_t1 window_x236 1.0
 x237_v4_t1 obj 0.8609873107389082
 x237_v4_t1 one_v4 1.0
 x237_v4_t1 teammax_t1 1.0
 x237_v4_t1 teammin_t1 -1.0
 x237_v4_t1 slots_t1 -1.0
 x237_v4_t1 window_x237 1.0
 x238_v5_t1 obj 1.0332061802732473
 x238_v5_t1 one_v5 1.0
 x238_v5_t1 teammax_t1 1.0
 x238_v5_t1 teammin_t1 -1.0
 x238_v5_t1 slots_t1 -1.0
 x238_v5_t1 window_x238 1.0
 x239_v5_t1 obj 1.0332061802732473
 x239_v5_t1 one_v5 1.0
 x239_v5_t1 teammax_t1 1.0
 x239_v5_t1 teammin_t1 -1.0
 x239_v5_t1 slots_t1 -1.0
 x239_v5_t1 window_x239 1.0
 x240_v5_t1 obj 1.0669739000154823
 x240_v5_t1 one_v5 1.0
 x240_v5_t1 teammax_t1 1.0
 x240_v5_t1 teammin_t1 -1.0
 x240_v5_t1 slots_t1 -1.0
 x240_v5_t1 window_x240 1.0
 x241_v5_t1 obj 1.0669739000154823
 x241_v5_t1 one_v5 1.0
 x241_v5_t1 teammax_t1 1.0
 x241_v5_t1 teammin_t1 -1.0
 x241_v5_t1 slots_t1 -1.0
 x241_v5_t1 window_x241 1.0
 x242_v5_t1 obj 1.0742286474224845
 x242_v5_t1 one_v5 1.0
 x242_v5_t1 teammax_t1 1.0
 x242_v5_t1 teammin_t1 -1.0
 x242_v5_t1 slots_t1 -1.0
 x242_v5_t1 window_x242 1.0
 x243_v6_t1 obj 0.9325128266926748
 x243_v6_t1 one_v6 1.0
 x243_v6_t1 teammax_t1 1.0
 x243_v6_t1 teammin_t1 -1.0
 x243_v6_t1 slots_t1 -1.0
 x243_v6_t1 window_x243 1.0
 x244_v6_t1 obj 0.9325128266926748
 x244_v6_t1 one_v6 1.0
 x244_v6_t1 teammax_t1 1.0
 x244_v6_t1 teammin_t1 -1.0
 x244_v6_t1 slots_t1 -1.0
 x244_v6_t1 window_x244 1.0
 x245_v6_t1 obj 0.9325128266926748
 x245_v6_t1 one_v6 1.0
 x245_v6_t1 teammax_t1 1.0
 x245_v6_t1 teammin_t1 -1.0
 x245_v6_t1 slots_t1 -1.0
 x245_v6_t1 window_x245 1.0
 x246_v6_t1 obj 0.9325128266926748
 x246_v6_t1 one_v6 1.0
 x246_v6_t1 teammax_t1 1.0
 x246_v6_t1 teammin_t1 -1.0
 x246_v6_t1 slots_t1 -1.0
 x246_v6_t1 window_x246 1.0
 x247_v6_t1 obj 0.9325128266926748
 x247_v6_t1 one_v6 1.0
 x247_v6_t1 teammax_t1 1.0
 x247_v6_t1 teammin_t1 -1.0
 x247_v6_t1 slots_t1 -1.0
 x247_v6_t1 window_x247 1.0
 x248_v0_t2 obj 1.176615378461342
 x248_v0_t2 one_v0 1.0
 x248_v0_t2 teammax_t2 1.0
 x248_v0_t2 teammin_t2 -1.0
 x248_v0_t2 slots_t2 -1.0
 x248_v0_t2 window_x248 1.0
 x249_v0_t2 obj 1.176615378461342
 x249_v0_t2 one_v0 1.0
 x249_v0_t2 teammax_t2 1.0
 x249_v0_t2 teammin_t2 -1.0
 x249_v0_t2 slots_t2 -1.0
 x249_v0_t2 window_x249 1.0
 x250_v0_t2 obj 1.176615378461342
 x250_v0_t2 one_v0 1.0
 x250_v0_t2 teammax_t2 1.0
 x250_v0_t2 teammin_t2 -1.0
 x250_v0_t2 slots_t2 -1.0
 x250_v0_t2 window_x250 1.0
 x251_v0_t2 obj 1.176615378461342
 x251_v0_t2 one_v0 1.0
 x251_v0_t2 teammax_t2 1.0
 x251_v0_t2 teammin_t2 -1.0
 x251_v0_t2 slots_t2 -1.0
 x251_v0_t2 window_x251 1.0
 x252_v0_t2 obj 1.176615378461342
 x252_v0_t2 one_v0 1.0
 x252_v0_t2 teammax_t2 1.0
 x252_v0_t2 teammin_t2 -1.0
 x252_v0_t2 slots_t2 -1.0
 x252_v0_t2 window_x252 1.0
 x253_v1_t2 obj 0.72533002765199
 x253_v1_t2 one_v1 1.0
 x253_v1_t2 teammax_t2 1.0
 x253_v1_t2 teammin_t2 -1.0
 x253_v1_t2 slots_t2 -1.0
 x253_v1_t2 window_x253 1.0
 x254_v1_t2 obj 0.7428923346443748
 x254_v1_t2 one_v1 1.0
 x254_v1_t2 teammax_t2 1.0
 x254_v1_t2 teammin_t2 -1.0
 x254_v1_t2 slots_t2 -1.0
 x254_v1_t2 window_x254 1.0
 x255_v1_t2 obj 0.764539443354068
 x255_v1_t2 one_v1 1.0
 x255_v1_t2 teammax_t2 1.0
 x255_v1_t2 teammin_t2 -1.0
 x255_v1_t2 slots_t2 -1.0
 x255_v1_t2 window_x255 1.0
 x256_v1_t2 obj 0.7821017503464527
 x256_v1_t2 one_v1 1.0
 x256_v1_t2 teammax_t2 1.0
 x256_v1_t2 teammin_t2 -1.0
 x256_v1_t2 slots_t2 -1.0
 x256_v1_t2 window_x256 1.0
 x257_v1_t2 obj 0.8746660647171355
 x257_v1_t2 one_v1 1.0
 x257_v1_t2 teammax_t2 1.0
 x257_v1_t2 teammin_t2 -1.0
 x257_v1_t2 slots_t2 -1.0
 x257_v1_t2 window_x257 1.0
 x258_v2_t2 obj 1.0146660689237996
 x258_v2_t2 one_v2 1.0
 x258_v2_t2 teammax_t2 1.0
 x258_v2_t2 teammin_t2 -1.0
 x258_v2_t2 slots_t2 -1.0
 x258_v2_t2 window_x258 1.0
 x259_v2_t2 obj 1.0206693341045556
 x259_v2_t2 one_v2 1.0
 x259_v2_t2 teammax_t2 1.0
 x259_v2_t2 teammin_t2 -1.0
 x259_v2_t2 slots_t2 -1.0
 x259_v2_t2 window_x259 1.0
 x260_v2_t2 obj 1.0213451718906261
 x260_v2_t2 one_v2 1.0
 x260_v2_t2 teammax_t2 1.0
 x260_v2_t2 teammin_t2 -1.0
 x260_v2_t2 slots_t2 -1.0
 x260_v2_t2 window_x260 1.0
 x261_v2_t2 obj 1.0525110044403305
 x261_v2_t2 one_v2 1.0
 x261_v2_t2 teammax_t2 1.0
 x261_v2_t2 teammin_t2 -1.0
 x261_v2_t2 slots_t2 -1.0
 x261_v2_t2 window_x261 1.0
 x262_v2_t2 obj 1.0543773510370134
 x262_v2_t2 one_v2 1.0
 x262_v2_t2 teammax_t2 1.0
 x262_v2_t2 teammin_t2 -1.0
 x262_v2_t2 slots_t2 -1.0
 x262_v2_t2 window_x262 1.0
 x263_v3_t2 obj 1.1394207734190585
 x263_v3_t2 one_v3 1.0
 x263_v3_t2 teammax_t2 1.0
 x263_v3_t2 teammin_t2 -1.0
 x263_v3_t2 slots_t2 -1.0
 x263_v3_t2 window_x263 1.0
 x264_v3_t2 obj 1.1441981310966791
 x264_v3_t2 one_v3 1.0
 x264_v3_t2 teammax_t2 1.0
 x264_v3_t2 teammin_t2 -1.0
 x264_v3_t2 slots_t2 -1.0
 x264_v3_t2 window_x264 1.0
 x265_v3_t2 obj 1.1796005356517918
 x265_v3_t2 one_v3 1.0
 x265_v3_t2 teammax_t2 1.0
 x265_v3_t2 teammin_t2 -1.0
 x265_v3_t2 slots_t2 -1.0
 x265_v3_t2 window_x265 1.0
 x266_v3_t2 obj 1.1843778933294122
 x266_v3_t2 one_v3 1.0
 x266_v3_t2 teammax_t2 1.0
 x266_v3_t2 teammin_t2 -1.0
 x266_v3_t2 slots_t2 -1.0
 x266_v3_t2 window_x266 1.0
 x267_v3_t2 obj 1.2014888105034576
 x267_v3_t2 one_v3 1.0
 x267_v3_t2 teammax_t2 1.0
 x267_v3_t2 teammin_t2 -1.0
 x267_v3_t2 slots_t2 -1.0
 x267_v3_t2 window_x267 1.0
 x268_v4_t2 obj 0.6380629515019499
 x268_v4_t2 one_v4 1.0
 x268_v4_t2 teammax_t2 1.0
 x268_v4_t2 teammin_t2 -1.0
 x268_v4_t2 slots_t2 -1.0
 x268_v4_t2 window_x268 1.0
 x269_v4_t2 obj 0.6451496342723771
 x269_v4_t2 one_v4 1.0
 x269_v4_t2 teammax_t2 1.0
 x269_v4_t2 teammin_t2 -1.0
 x269_v4_t2 slots_t2 -1.0
 x269_v4_t2 window_x269 1.0
 x270_v4_t2 obj 0.6687153839652431
 x270_v4_t2 one_v4 1.0
 x270_v4_t2 teammax_t2 1.0
 x270_v4_t2 teammin_t2 -1.0
 x270_v4_t2 slots_t2 -1.0
 x270_v4_t2 window_x270 1.0
 x271_v4_t2 obj 0.685418161159335
 x271_v4_t2 one_v4 1.0
 x271_v4_t2 teammax_t2 1.0
 x271_v4_t2 teammin_t2 -1.0
 x271_v4_t2 slots_t2 -1.0
 x271_v4_t2 window_x271 1.0
 x272_v4_t2 obj 0.7089839108522009
 x272_v4_t2 one_v4 1.0
 x272_v4_t2 teammax_t2 1.0
 x272_v4_t2 teammin_t2 -1.0
 x272_v4_t2 slots_t2 -1.0
 x272_v4_t2 window_x272 1.0
 x273_v5_t2 obj 0.9666266703666412
 x273_v5_t2 one_v5 1.0
 x273_v5_t2 teammax_t2 1.0
 x273_v5_t2 teammin_t2 -1.0
 x273_v5_t2 slots_t2 -1.0
 x273_v5_t2 window_x273 1.0
 x274_v5_t2 obj 0.9666266703666412
 x274_v5_t2 one_v5 1.0
 x274_v5_t2 teammax_t2 1.0
 x274_v5_t2 teammin_t2 -1.0
 x274_v5_t2 slots_t2 -1.0
 x274_v5_t2 window_x274 1.0
 x275_v5_t2 obj 1.0003943901088759
 x275_v5_t2 one_v5 1.0
 x275_v5_t2 teammax_t2 1.0
 x275_v5_t2 teammin_t2 -1.0
 x275_v5_t2 slots_t2 -1.0
 x275_v5_t2 window_x275 1.0
 x276_v5_t2 obj 1.0003943901088759
 x276_v5_t2 one_v5 1.0
 x276_v5_t2 teammax_t2 1.0
 x276_v5_t2 teammin_t2 -1.0
 x276_v5_t2 slots_t2 -1.0
 x276_v5_t2 window_x276 1.0
 x277_v5_t2 obj 1.0060036056156085
 x277_v5_t2 one_v5 1.0
 x277_v5_t2 teammax_t2 1.0
 x277_v5_t2 teammin_t2 -1.0
 x277_v5_t2 slots_t2 -1.0
 x277_v5_t2 window_x277 1.0
 x278_v6_t2 obj 1.3796077019203623
 x278_v6_t2 one_v6 1.0
 x278_v6_t2 teammax_t2 1.0
 x278_v6_t2 teammin_t2 -1.0
 x278_v6_t2 slots_t2 -1.0
 x278_v6_t2 window_x278 1.0
 x279_v6_t2 obj 1.3796077019203623
 x279_v6_t2 one_v6 1.0
 x279_v6_t2 teammax_t2 1.0
 x279_v6_t2 teammin_t2 -1.0
 x279_v6_t2 slots_t2 -1.0
 x279_v6_t2 window_x279 1.0
 x280_v6_t2 obj 1.3796077019203623
 x280_v6_t2 one_v6 1.0
 x280_v6_t2 teammax_t2 1.0
 x280_v6_t2 teammin_t2 -1.0
 x280_v6_t2 slots_t2 -1.0
 x280_v6_t2 window_x280 1.0
 x281_v6_t2 obj 1.418905544362734
 x281_v6_t2 one_v6 1.0
 x281_v6_t2 teammax_t2 1.0
 x281_v6_t2 teammin_t2 -1.0
 x281_v6_t2 slots_t2 -1.0
 x281_v6_t2 window_x281 1.0
 x282_v6_t2 obj 1.3796077019203623
 x282_v6_t2 one_v6 1.0
 x282_v6_t2 teammax_t2 1.0
 x282_v6_t2 teammin_t2 -1.0
 x282_v6_t2 slots_t2 -1.0
 x282_v6_t2 window_x282 1.0
 y0 obj -3.3333333333333335
 y0 teammax_t0 -7.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -3.3333333333333335
 y1 teammax_t1 -7.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -3.3333333333333335
 y2 teammax_t2 -7.0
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
 tot_t0_0 window_x178 -1.0
 tot_t0_0 window_x179 -1.0
 tot_t0_0 window_x180 -1.0
 tot_t0_0 window_x181 -1.0
 tot_t0_0 window_x182 -1.0
 tot_t0_0 window_x183 -1.0
 tot_t0_0 window_x184 -1.0
 tot_t0_0 window_x185 -1.0
 tot_t0_0 window_x186 -1.0
 tot_t0_0 window_x187 -1.0
 tot_t0_0 window_x188 -1.0
 tot_t0_0 window_x189 -1.0
 tot_t0_0 window_x190 -1.0
 tot_t0_0 window_x191 -1.0
 tot_t0_0 window_x192 -1.0
 tot_t0_0 window_x193 -1.0
 tot_t0_0 window_x194 -1.0
 tot_t0_0 window_x195 -1.0
 tot_t0_0 window_x196 -1.0
 tot_t0_0 window_x197 -1.0
 tot_t0_0 window_x198 -1.0
 tot_t0_0 window_x199 -1.0
 tot_t0_0 window_x200 -1.0
 tot_t0_0 window_x201 -1.0
 tot_t0_0 window_x202 -1.0
 tot_t0_0 window_x203 -1.0
 tot_t0_0 window_x204 -1.0
 tot_t0_0 window_x205 -1.0
 tot_t0_0 window_x206 -1.0
 tot_t0_0 window_x207 -1.0
 tot_t0_0 window_x208 -1.0
 tot_t0_0 window_x209 -1.0
 tot_t0_0 window_x210 -1.0
 tot_t0_0 window_x211 -1.0
 tot_t0_0 window_x212 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x226 -1.0
 tot_t1_0 window_x227 -1.0
 tot_t1_0 window_x228 -1.0
 tot_t1_0 window_x229 -1.0
 tot_t1_0 window_x230 -1.0
 tot_t1_0 window_x231 -1.0
 tot_t1_0 window_x232 -1.0
 tot_t1_0 window_x233 -1.0
 tot_t1_0 window_x234 -1.0
 tot_t1_0 window_x235 -1.0
 tot_t1_0 window_x236 -1.0
 tot_t1_0 window_x237 -1.0
 tot_t1_0 window_x238 -1.0
 tot_t1_0 window_x239 -1.0
 tot_t1_0 window_x240 -1.0
 tot_t1_0 window_x241 -1.0
 tot_t1_0 window_x242 -1.0
 tot_t1_0 window_x243 -1.0
 tot_t1_0 window_x244 -1.0
 tot_t1_0 window_x245 -1.0
 tot_t1_0 window_x246 -1.0
 tot_t1_0 window_x247 -1.0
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
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t2_0 window_x169 -1.0
 tot_t2_0 window_x170 -1.0
 tot_t2_0 window_x171 -1.0
 tot_t2_0 window_x172 -1.0
 tot_t2_0 window_x173 -1.0
 tot_t2_0 window_x174 -1.0
 tot_t2_0 window_x175 -1.0
 tot_t2_0 window_x176 -1.0
 tot_t2_0 window_x177 -1.0
 tot_t2_0 window_x248 -1.0
 tot_t2_0 window_x249 -1.0
 tot_t2_0 window_x250 -1.0
 tot_t2_0 window_x251 -1.0
 tot_t2_0 window_x252 -1.0
 tot_t2_0 window_x253 -1.0
 tot_t2_0 window_x254 -1.0
 tot_t2_0 window_x255 -1.0
 tot_t2_0 window_x256 -1.0
 tot_t2_0 window_x257 -1.0
 tot_t2_0 window_x258 -1.0
 tot_t2_0 window_x259 -1.0
 tot_t2_0 window_x260 -1.0
 tot_t2_0 window_x261 -1.0
 tot_t2_0 window_x262 -1.0
 tot_t2_0 window_x263 -1.0
 tot_t2_0 window_x264 -1.0
 tot_t2_0 window_x265 -1.0
 tot_t2_0 window_x266 -1.0
 tot_t2_0 window_x267 -1.0
 tot_t2_0 window_x268 -1.0
 tot_t2_0 window_x269 -1.0
 tot_t2_0 window_x270 -1.0
 tot_t2_0 window_x271 -1.0
 tot_t2_0 window_x272 -1.0
 tot_t2_0 window_x273 -1.0
 tot_t2_0 window_x274 -1.0
 tot_t2_0 window_x275 -1.0
 tot_t2_0 window_x276 -1.0
 tot_t2_0 window_x277 -1.0
 tot_t2_0 window_x278 -1.0
 tot_t2_0 window_x279 -1.0
 tot_t2_0 window_x280 -1.0
 tot_t2_0 window_x281 -1.0
 tot_t2_0 window_x282 -1.0
 MARKER 'MARKER' 'INTEND'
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
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v2_t0
 BV bnd x15_v2_t0
 BV bnd x16_v2_t0
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v3_t0
 BV bnd x24_v3_t0
 BV bnd x25_v3_t0
 BV bnd x26_v3_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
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
 BV bnd x45_v5_t0
 BV bnd x46_v5_t0
 BV bnd x47_v6_t0
 BV bnd x48_v6_t0
 BV bnd x49_v6_t0
 BV bnd x50_v6_t0
 BV bnd x51_v6_t0
 BV bnd x52_v6_t0
 BV bnd x53_v6_t0
 BV bnd x54_v6_t0
 BV bnd x55_v6_t0
 BV bnd x56_v6_t0
 BV bnd x57_v6_t0
 BV bnd x58_v6_t0
 BV bnd x59_v0_t1
 BV bnd x60_v0_t1
 BV bnd x61_v0_t1
 BV bnd x62_v0_t1
 BV bnd x63_v0_t1
 BV bnd x64_v0_t1
 BV bnd x65_v0_t1
 BV bnd x66_v0_t1
 BV bnd x67_v0_t1
 BV bnd x68_v1_t1
 BV bnd x69_v1_t1
 BV bnd x70_v1_t1
 BV bnd x71_v1_t1
 BV bnd x72_v1_t1
 BV bnd x73_v1_t1
 BV bnd x74_v2_t1
 BV bnd x75_v2_t1
 BV bnd x76_v2_t1
 BV bnd x77_v2_t1
 BV bnd x78_v2_t1
 BV bnd x79_v2_t1
 BV bnd x80_v2_t1
 BV bnd x81_v2_t1
 BV bnd x82_v2_t1
 BV bnd x83_v3_t1
 BV bnd x84_v3_t1
 BV bnd x85_v3_t1
 BV bnd x86_v3_t1
 BV bnd x87_v3_t1
 BV bnd x88_v3_t1
 BV bnd x89_v3_t1
 BV bnd x90_v3_t1
 BV bnd x91_v4_t1
 BV bnd x92_v4_t1
 BV bnd x93_v4_t1
 BV bnd x94_v4_t1
 BV bnd x95_v4_t1
 BV bnd x96_v4_t1
 BV bnd x97_v5_t1
 BV bnd x98_v5_t1
 BV bnd x99_v5_t1
 BV bnd x100_v5_t1
 BV bnd x101_v5_t1
 BV bnd x102_v5_t1
 BV bnd x103_v5_t1
 BV bnd x104_v5_t1
 BV bnd x105_v5_t1
 BV bnd x106_v6_t1
 BV bnd x107_v6_t1
 BV bnd x108_v6_t1
 BV bnd x109_v6_t1
 BV bnd x110_v6_t1
 BV bnd x111_v6_t1
 BV bnd x112_v6_t1
 BV bnd x113_v6_t1
 BV bnd x114_v6_t1
 BV bnd x115_v6_t1
 BV bnd x116_v6_t1
 BV bnd x117_v6_t1
 BV bnd x118_v0_t2
 BV bnd x119_v0_t2
 BV bnd x120_v0_t2
 BV bnd x121_v0_t2
 BV bnd x122_v0_t2
 BV bnd x123_v0_t2
 BV bnd x124_v0_t2
 BV bnd x125_v0_t2
 BV bnd x126_v0_t2
 BV bnd x127_v1_t2
 BV bnd x128_v1_t2
 BV bnd x129_v1_t2
 BV bnd x130_v1_t2
 BV bnd x131_v1_t2
 BV bnd x132_v1_t2
 BV bnd x133_v2_t2
 BV bnd x134_v2_t2
 BV bnd x135_v2_t2
 BV bnd x136_v2_t2
 BV bnd x137_v2_t2
 BV bnd x138_v2_t2
 BV bnd x139_v2_t2
 BV bnd x140_v2_t2
 BV bnd x141_v2_t2
 BV bnd x142_v3_t2
 BV bnd x143_v3_t2
 BV bnd x144_v3_t2
 BV bnd x145_v3_t2
 BV bnd x146_v3_t2
 BV bnd x147_v3_t2
 BV bnd x148_v3_t2
 BV bnd x149_v3_t2
 BV bnd x150_v4_t2
 BV bnd x151_v4_t2
 BV bnd x152_v4_t2
 BV bnd x153_v4_t2
 BV bnd x154_v4_t2
 BV bnd x155_v4_t2
 BV bnd x156_v4_t2
 BV bnd x157_v5_t2
 BV bnd x158_v5_t2
 BV bnd x159_v5_t2
 BV bnd x160_v5_t2
 BV bnd x161_v5_t2
 BV bnd x162_v5_t2
 BV bnd x163_v5_t2
 BV bnd x164_v5_t2
 BV bnd x165_v5_t2
 BV bnd x166_v6_t2
 BV bnd x167_v6_t2
 BV bnd x168_v6_t2
 BV bnd x169_v6_t2
 BV bnd x170_v6_t2
 BV bnd x171_v6_t2
 BV bnd x172_v6_t2
 BV bnd x173_v6_t2
 BV bnd x174_v6_t2
 BV bnd x175_v6_t2
 BV bnd x176_v6_t2
 BV bnd x177_v6_t2
 BV bnd x178_v0_t0
 BV bnd x179_v0_t0
 BV bnd x180_v0_t0
 BV bnd x181_v0_t0
 BV bnd x182_v0_t0
 BV bnd x183_v1_t0
 BV bnd x184_v1_t0
 BV bnd x185_v1_t0
 BV bnd x186_v1_t0
 BV bnd x187_v1_t0
 BV bnd x188_v2_t0
 BV bnd x189_v2_t0
 BV bnd x190_v2_t0
 BV bnd x191_v2_t0
 BV bnd x192_v2_t0
 BV bnd x193_v3_t0
 BV bnd x194_v3_t0
 BV bnd x195_v3_t0
 BV bnd x196_v3_t0
 BV bnd x197_v3_t0
 BV bnd x198_v4_t0
 BV bnd x199_v4_t0
 BV bnd x200_v4_t0
 BV bnd x201_v4_t0
 BV bnd x202_v4_t0
 BV bnd x203_v5_t0
 BV bnd x204_v5_t0
 BV bnd x205_v5_t0
 BV bnd x206_v5_t0
 BV bnd x207_v5_t0
 BV bnd x208_v6_t0
 BV bnd x209_v6_t0
 BV bnd x210_v6_t0
 BV bnd x211_v6_t0
 BV bnd x212_v6_t0
 BV bnd x213_v0_t1
 BV bnd x214_v0_t1
 BV bnd x215_v0_t1
 BV bnd x216_v0_t1
 BV bnd x217_v0_t1
 BV bnd x218_v1_t1
 BV bnd x219_v1_t1
 BV bnd x220_v1_t1
 BV bnd x221_v1_t1
 BV bnd x222_v1_t1
 BV bnd x223_v2_t1
 BV bnd x224_v2_t1
 BV bnd x225_v2_t1
 BV bnd x226_v2_t1
 BV bnd x227_v2_t1
 BV bnd x228_v3_t1
 BV bnd x229_v3_t1
 BV bnd x230_v3_t1
 BV bnd x231_v3_t1
 BV bnd x232_v3_t1
 BV bnd x233_v4_t1
 BV bnd x234_v4_t1
 BV bnd x235_v4_t1
 BV bnd x236_v4_t1
 BV bnd x237_v4_t1
 BV bnd x238_v5_t1
 BV bnd x239_v5_t1
 BV bnd x240_v5_t1
 BV bnd x241_v5_t1
 BV bnd x242_v5_t1
 BV bnd x243_v6_t1
 BV bnd x244_v6_t1
 BV bnd x245_v6_t1
 BV bnd x246_v6_t1
 BV bnd x247_v6_t1
 BV bnd x248_v0_t2
 BV bnd x249_v0_t2
 BV bnd x250_v0_t2
 BV bnd x251_v0_t2
 BV bnd x252_v0_t2
 BV bnd x253_v1_t2
 BV bnd x254_v1_t2
 BV bnd x255_v1_t2
 BV bnd x256_v1_t2
 BV bnd x257_v1_t2
 BV bnd x258_v2_t2
 BV bnd x259_v2_t2
 BV bnd x260_v2_t2
 BV bnd x261_v2_t2
 BV bnd x262_v2_t2
 BV bnd x263_v3_t2
 BV bnd x264_v3_t2
 BV bnd x265_v3_t2
 BV bnd x266_v3_t2
 BV bnd x267_v3_t2
 BV bnd x268_v4_t2
 BV bnd x269_v4_t2
 BV bnd x270_v4_t2
 BV bnd x271_v4_t2
 BV bnd x272_v4_t2
 BV bnd x273_v5_t2
 BV bnd x274_v5_t2
 BV bnd x275_v5_t2
 BV bnd x276_v5_t2
 BV bnd x277_v5_t2
 BV bnd x278_v6_t2
 BV bnd x279_v6_t2
 BV bnd x280_v6_t2
 BV bnd x281_v6_t2
 BV bnd x282_v6_t2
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
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 UP bnd z_t1_5 1.0
 UP bnd z_t1_6 1.0
 UP bnd z_t1_7 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 UP bnd z_t2_5 1.0
 UP bnd z_t2_6 1.0
 UP bnd z_t2_7 1.0
 BV bnd tot_t2_0
ENDATA
