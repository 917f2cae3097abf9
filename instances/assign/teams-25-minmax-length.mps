NAME teams-25-minmax-length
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
 L window_x37
 L window_x38
 L window_x39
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
 L window_x186
 L window_x187
 L window_x188
 L window_x189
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
 L window_x78
 L window_x79
 L window_x80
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
 L bottleneck_x207
 L bottleneck_x208
 L bottleneck_x209
 L bottleneck_x210
 L bottleneck_x211
 L bottleneck_x212
 L bottleneck_x213
 L bottleneck_x214
 L bottleneck_x215
 L bottleneck_x216
 L bottleneck_x217
 L bottleneck_x218
 L bottleneck_x219
 L bottleneck_x220
 L bottleneck_x221
 L bottleneck_x222
 L bottleneck_x223
 L bottleneck_x224
 L bottleneck_x225
 L bottleneck_x226
 L bottleneck_x227
 L bottleneck_x228
 L bottleneck_x229
 L bottleneck_x230
 L bottleneck_x231
 L bottleneck_x232
 L bottleneck_x233
 L bottleneck_x234
 L bottleneck_x235
 L bottleneck_x236
 L bottleneck_x237
 L bottleneck_x238
 L bottleneck_x239
 L bottleneck_x240
 L bottleneck_x241
 L bottleneck_x242
 L bottleneck_x243
 L bottleneck_x244
 L bottleneck_x245
 L bottleneck_x246
 L bottleneck_x247
 L bottleneck_x248
 L bottleneck_x249
 L bottleneck_x250
 L bottleneck_x251
 L bottleneck_x252
 L bottleneck_x253
 L bottleneck_x254
 L bottleneck_x255
 L bottleneck_x256
 L bottleneck_x257
 L bottleneck_x258
 L bottleneck_x259
 L bottleneck_x260
 L bottleneck_x261
 L bottleneck_x262
 L bottleneck_x263
 L bottleneck_x264
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.09856502401900129
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.7662167478797398
 x1_v0_t0 obj 0.09856502401900129
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.7662167478797398
 x2_v0_t0 obj 0.09856502401900129
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.7662167478797398
 x3_v0_t0 obj 0.09856502401900129
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.7662167478797398
 x4_v0_t0 obj 0.09856502401900129
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.7662167478797398
 x5_v0_t0 obj 0.09856502401900129
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.7662167478797398
 x6_v0_t0 obj 0.09856502401900129
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.7662167478797398
 x7_v0_t0 obj 0.09856502401900129
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.7662167478797398
 x8_v0_t0 obj 0.09856502401900129
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.7662167478797398
 x9_v1_t0 obj 0.864098236225567
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.4522340976806978
 x10_v1_t0 obj 1.0
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.6012765525009439
 x11_v1_t0 obj 1.0
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.6012765525009439
 x12_v1_t0 obj 0.9403708978178822
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.44934977483442895
 x13_v1_t0 obj 0.2791311457749216
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.4808470793544002
 x14_v1_t0 obj 0.8716357853744165
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.4516054907672492
 x15_v1_t0 obj 1.0
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.6012765525009439
 x16_v1_t0 obj 1.0
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.6012765525009439
 x17_v2_t0 obj 0.12999840177048633
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.5815614274265432
 x18_v2_t0 obj 0.12999840177048633
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.5815614274265432
 x19_v2_t0 obj 0.12999840177048633
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.5815614274265432
 x20_v2_t0 obj 0.12999840177048633
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.5815614274265432
 x21_v2_t0 obj 0.12999840177048633
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.5815614274265432
 x22_v2_t0 obj 0.12999840177048633
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.5815614274265432
 x23_v2_t0 obj 0.12999840177048633
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.5815614274265432
 x24_v3_t0 obj 0.0683138637052033
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.7627305803859613
 x25_v3_t0 obj 0.0683138637052033
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.7627305803859613
 x26_v3_t0 obj 0.0683138637052033
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.7627305803859613
 x27_v3_t0 obj 0.0683138637052033
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.7627305803859613
 x28_v3_t0 obj 0.0683138637052033
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.7627305803859613
 x29_v3_t0 obj 0.0683138637052033
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.7627305803859613
 x30_v3_t0 obj 0.0683138637052033
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.7627305803859613
 x31_v3_t0 obj 0.0683138637052033
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.7627305803859613
 x32_v4_t0 obj 0.07835959607069472
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.63532952249565
 x33_v4_t0 obj 0.07835959607069472
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.63532952249565
 x34_v4_t0 obj 0.07835959607069472
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.63532952249565
 x35_v4_t0 obj 0.07835959607069472
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.63532952249565
 x36_v4_t0 obj 0.07835959607069472
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.63532952249565
 x37_v4_t0 obj 0.07835959607069472
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.63532952249565
 x38_v4_t0 obj 0.07835959607069472
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.63532952249565
 x39_v4_t0 obj 0.07835959607069472
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.63532952249565
 x40_v0_t1 obj 0.047310050989691176
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.7197035945859143
 x41_v0_t1 obj 0.047310050989691176
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.7197035945859143
 x42_v0_t1 obj 0.047310050989691176
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.7197035945859143
 x43_v0_t1 obj 0.047310050989691176
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x43_v0_t1 bottleneck_x43 0.7197035945859143
 x44_v0_t1 obj 0.047310050989691176
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x44_v0_t1 bottleneck_x44 0.7197035945859143
 x45_v0_t1 obj 0.047310050989691176
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x45_v0_t1 bottleneck_x45 0.7197035945859143
 x46_v0_t1 obj 0.047310050989691176
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x46_v0_t1 bottleneck_x46 0.7197035945859143
 x47_v0_t1 obj 0.047310050989691176
 x47_v0_t1 one_v0 1.0
 x47_v0_t1 teammax_t1 1.0
 x47_v0_t1 teammin_t1 -1.0
 x47_v0_t1 slots_t1 -1.0
 x47_v0_t1 window_x47 1.0
 x47_v0_t1 bottleneck_x47 0.7197035945859143
 x48_v0_t1 obj 0.047310050989691176
 x48_v0_t1 one_v0 1.0
 x48_v0_t1 teammax_t1 1.0
 x48_v0_t1 teammin_t1 -1.0
 x48_v0_t1 slots_t1 -1.0
 x48_v0_t1 window_x48 1.0
 x48_v0_t1 bottleneck_x48 0.7197035945859143
 x49_v0_t1 obj 0.047310050989691176
 x49_v0_t1 one_v0 1.0
 x49_v0_t1 teammax_t1 1.0
 x49_v0_t1 teammin_t1 -1.0
 x49_v0_t1 slots_t1 -1.0
 x49_v0_t1 window_x49 1.0
 x49_v0_t1 bottleneck_x49 0.7197035945859143
 x50_v1_t1 obj 0.8326914967058453
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x50_v1_t1 bottleneck_x50 0.5782583138853052
 x51_v1_t1 obj 0.8897782408436015
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x51_v1_t1 bottleneck_x51 0.6827355717752522
 x52_v1_t1 obj 0.9980899854143805
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x52_v1_t1 bottleneck_x52 0.6772930783192047
 x53_v1_t1 obj 0.6793250562054604
 x53_v1_t1 one_v1 1.0
 x53_v1_t1 teammax_t1 1.0
 x53_v1_t1 teammin_t1 -1.0
 x53_v1_t1 slots_t1 -1.0
 x53_v1_t1 window_x53 1.0
 x53_v1_t1 bottleneck_x53 0.5827239003647204
 x54_v1_t1 obj 0.8653949870964031
 x54_v1_t1 one_v1 1.0
 x54_v1_t1 teammax_t1 1.0
 x54_v1_t1 teammin_t1 -1.0
 x54_v1_t1 slots_t1 -1.0
 x54_v1_t1 window_x54 1.0
 x54_v1_t1 bottleneck_x54 0.5777028926186097
 x55_v1_t1 obj 0.7503195357621925
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x55_v1_t1 bottleneck_x55 0.58258704291121
 x56_v1_t1 obj 0.984381209658135
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x56_v1_t1 bottleneck_x56 0.680989445623914
 x57_v1_t1 obj 0.8394571604733211
 x57_v1_t1 one_v1 1.0
 x57_v1_t1 teammax_t1 1.0
 x57_v1_t1 teammin_t1 -1.0
 x57_v1_t1 slots_t1 -1.0
 x57_v1_t1 window_x57 1.0
 x57_v1_t1 bottleneck_x57 0.6863753336707165
 x58_v2_t1 obj 0.053651759954702796
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x58_v2_t1 bottleneck_x58 0.5509255083726063
 x59_v2_t1 obj 0.053651759954702796
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x59_v2_t1 bottleneck_x59 0.5509255083726063
 x60_v2_t1 obj 0.053651759954702796
 x60_v2_t1 one_v2 1.0
 x60_v2_t1 teammax_t1 1.0
 x60_v2_t1 teammin_t1 -1.0
 x60_v2_t1 slots_t1 -1.0
 x60_v2_t1 window_x60 1.0
 x60_v2_t1 bottleneck_x60 0.5509255083726063
 x61_v2_t1 obj 0.053651759954702796
 x61_v2_t1 one_v2 1.0
 x61_v2_t1 teammax_t1 1.0
 x61_v2_t1 teammin_t1 -1.0
 x61_v2_t1 slots_t1 -1.0
 x61_v2_t1 window_x61 1.0
 x61_v2_t1 bottleneck_x61 0.5509255083726063
 x62_v2_t1 obj 0.053651759954702796
 x62_v2_t1 one_v2 1.0
 x62_v2_t1 teammax_t1 1.0
 x62_v2_t1 teammin_t1 -1.0
 x62_v2_t1 slots_t1 -1.0
 x62_v2_t1 window_x62 1.0
 x62_v2_t1 bottleneck_x62 0.5509255083726063
 x63_v2_t1 obj 0.053651759954702796
 x63_v2_t1 one_v2 1.0
 x63_v2_t1 teammax_t1 1.0
 x63_v2_t1 teammin_t1 -1.0
 x63_v2_t1 slots_t1 -1.0
 x63_v2_t1 window_x63 1.0
 x63_v2_t1 bottleneck_x63 0.5509255083726063
 x64_v2_t1 obj 0.053651759954702796
 x64_v2_t1 one_v2 1.0
 x64_v2_t1 teammax_t1 1.0
 x64_v2_t1 teammin_t1 -1.0
 x64_v2_t1 slots_t1 -1.0
 x64_v2_t1 window_x64 1.0
 x64_v2_t1 bottleneck_x64 0.5509255083726063
 x65_v3_t1 obj 0.03862919385147577
 x65_v3_t1 one_v3 1.0
 x65_v3_t1 teammax_t1 1.0
 x65_v3_t1 teammin_t1 -1.0
 x65_v3_t1 slots_t1 -1.0
 x65_v3_t1 window_x65 1.0
 x65_v3_t1 bottleneck_x65 0.7034680662557196
 x66_v3_t1 obj 0.03862919385147577
 x66_v3_t1 one_v3 1.0
 x66_v3_t1 teammax_t1 1.0
 x66_v3_t1 teammin_t1 -1.0
 x66_v3_t1 slots_t1 -1.0
 x66_v3_t1 window_x66 1.0
 x66_v3_t1 bottleneck_x66 0.7034680662557196
 x67_v3_t1 obj 0.03862919385147577
 x67_v3_t1 one_v3 1.0
 x67_v3_t1 teammax_t1 1.0
 x67_v3_t1 teammin_t1 -1.0
 x67_v3_t1 slots_t1 -1.0
 x67_v3_t1 window_x67 1.0
 x67_v3_t1 bottleneck_x67 0.7034680662557196
 x68_v3_t1 obj 0.03862919385147577
 x68_v3_t1 one_v3 1.0
 x68_v3_t1 teammax_t1 1.0
 x68_v3_t1 teammin_t1 -1.0
 x68_v3_t1 slots_t1 -1.0
 x68_v3_t1 window_x68 1.0
 x68_v3_t1 bottleneck_x68 0.7034680662557196
 x69_v3_t1 obj 0.03862919385147577
 x69_v3_t1 one_v3 1.0
 x69_v3_t1 teammax_t1 1.0
 x69_v3_t1 teammin_t1 -1.0
 x69_v3_t1 slots_t1 -1.0
 x69_v3_t1 window_x69 1.0
 x69_v3_t1 bottleneck_x69 0.7034680662557196
 x70_v3_t1 obj 0.03862919385147577
 x70_v3_t1 one_v3 1.0
 x70_v3_t1 teammax_t1 1.0
 x70_v3_t1 teammin_t1 -1.0
 x70_v3_t1 slots_t1 -1.0
 x70_v3_t1 window_x70 1.0
 x70_v3_t1 bottleneck_x70 0.7034680662557196
 x71_v3_t1 obj 0.03862919385147577
 x71_v3_t1 one_v3 1.0
 x71_v3_t1 teammax_t1 1.0
 x71_v3_t1 teammin_t1 -1.0
 x71_v3_t1 slots_t1 -1.0
 x71_v3_t1 window_x71 1.0
 x71_v3_t1 bottleneck_x71 0.7034680662557196
 x72_v3_t1 obj 0.03862919385147577
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x72_v3_t1 bottleneck_x72 0.7034680662557196
 x73_v4_t1 obj 0.043308466710368594
 x73_v4_t1 one_v4 1.0
 x73_v4_t1 teammax_t1 1.0
 x73_v4_t1 teammin_t1 -1.0
 x73_v4_t1 slots_t1 -1.0
 x73_v4_t1 window_x73 1.0
 x73_v4_t1 bottleneck_x73 0.5771766457266051
 x74_v4_t1 obj 0.043308466710368594
 x74_v4_t1 one_v4 1.0
 x74_v4_t1 teammax_t1 1.0
 x74_v4_t1 teammin_t1 -1.0
 x74_v4_t1 slots_t1 -1.0
 x74_v4_t1 window_x74 1.0
 x74_v4_t1 bottleneck_x74 0.5771766457266051
 x75_v4_t1 obj 0.043308466710368594
 x75_v4_t1 one_v4 1.0
 x75_v4_t1 teammax_t1 1.0
 x75_v4_t1 teammin_t1 -1.0
 x75_v4_t1 slots_t1 -1.0
 x75_v4_t1 window_x75 1.0
 x75_v4_t1 bottleneck_x75 0.5771766457266051
 x76_v4_t1 obj 0.043308466710368594
 x76_v4_t1 one_v4 1.0
 x76_v4_t1 teammax_t1 1.0
 x76_v4_t1 teammin_t1 -1.0
 x76_v4_t1 slots_t1 -1.0
 x76_v4_t1 window_x76 1.0
 x76_v4_t1 bottleneck_x76 0.5771766457266051
 x77_v4_t1 obj 0.043308466710368594
 x77_v4_t1 one_v4 1.0
 x77_v4_t1 teammax_t1 1.0
 x77_v4_t1 teammin_t1 -1.0
 x77_v4_t1 slots_t1 -1.0
 x77_v4_t1 window_x77 1.0
 x77_v4_t1 bottleneck_x77 0.5771766457266051
 x78_v4_t1 obj 0.043308466710368594
 x78_v4_t1 one_v4 1.0
 x78_v4_t1 teammax_t1 1.0
 x78_v4_t1 teammin_t1 -1.0
 x78_v4_t1 slots_t1 -1.0
 x78_v4_t1 window_x78 1.0
 x78_v4_t1 bottleneck_x78 0.5771766457266051
 x79_v4_t1 obj 0.043308466710368594
 x79_v4_t1 one_v4 1.0
 x79_v4_t1 teammax_t1 1.0
 x79_v4_t1 teammin_t1 -1.0
 x79_v4_t1 slots_t1 -1.0
 x79_v4_t1 window_x79 1.0
 x79_v4_t1 bottleneck_x79 0.5771766457266051
 x80_v4_t1 obj 0.043308466710368594
 x80_v4_t1 one_v4 1.0
 x80_v4_t1 teammax_t1 1.0
 x80_v4_t1 teammin_t1 -1.0
 x80_v4_t1 slots_t1 -1.0
 x80_v4_t1 window_x80 1.0
 x80_v4_t1 bottleneck_x80 0.5771766457266051
 x81_v0_t2 obj 0.06994980282783464
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x81_v0_t2 bottleneck_x81 0.9554027150667195
 x82_v0_t2 obj 0.06994980282783464
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x82_v0_t2 bottleneck_x82 0.9554027150667195
 x83_v0_t2 obj 0.06994980282783464
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x83_v0_t2 bottleneck_x83 0.9554027150667195
 x84_v0_t2 obj 0.06994980282783464
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x84_v0_t2 bottleneck_x84 0.9554027150667195
 x85_v0_t2 obj 0.06994980282783464
 x85_v0_t2 one_v0 1.0
 x85_v0_t2 teammax_t2 1.0
 x85_v0_t2 teammin_t2 -1.0
 x85_v0_t2 slots_t2 -1.0
 x85_v0_t2 window_x85 1.0
 x85_v0_t2 bottleneck_x85 0.9554027150667195
 x86_v0_t2 obj 0.06994980282783464
 x86_v0_t2 one_v0 1.0
 x86_v0_t2 teammax_t2 1.0
 x86_v0_t2 teammin_t2 -1.0
 x86_v0_t2 slots_t2 -1.0
 x86_v0_t2 window_x86 1.0
 x86_v0_t2 bottleneck_x86 0.9554027150667195
 x87_v0_t2 obj 0.06994980282783464
 x87_v0_t2 one_v0 1.0
 x87_v0_t2 teammax_t2 1.0
 x87_v0_t2 teammin_t2 -1.0
 x87_v0_t2 slots_t2 -1.0
 x87_v0_t2 window_x87 1.0
 x87_v0_t2 bottleneck_x87 0.9554027150667195
 x88_v0_t2 obj 0.06994980282783464
 x88_v0_t2 one_v0 1.0
 x88_v0_t2 teammax_t2 1.0
 x88_v0_t2 teammin_t2 -1.0
 x88_v0_t2 slots_t2 -1.0
 x88_v0_t2 window_x88 1.0
 x88_v0_t2 bottleneck_x88 0.9554027150667195
 x89_v0_t2 obj 0.06994980282783464
 x89_v0_t2 one_v0 1.0
 x89_v0_t2 teammax_t2 1.0
 x89_v0_t2 teammin_t2 -1.0
 x89_v0_t2 slots_t2 -1.0
 x89_v0_t2 window_x89 1.0
 x89_v0_t2 bottleneck_x89 0.9554027150667195
 x90_v0_t2 obj 0.06994980282783464
 x90_v0_t2 one_v0 1.0
 x90_v0_t2 teammax_t2 1.0
 x90_v0_t2 teammin_t2 -1.0
 x90_v0_t2 slots_t2 -1.0
 x90_v0_t2 window_x90 1.0
 x90_v0_t2 bottleneck_x90 0.9554027150667195
 x91_v1_t2 obj 0.6325969430559563
 x91_v1_t2 one_v1 1.0
 x91_v1_t2 teammax_t2 1.0
 x91_v1_t2 teammin_t2 -1.0
 x91_v1_t2 slots_t2 -1.0
 x91_v1_t2 window_x91 1.0
 x91_v1_t2 bottleneck_x91 0.6049491217441798
 x92_v1_t2 obj 0.6325969430559563
 x92_v1_t2 one_v1 1.0
 x92_v1_t2 teammax_t2 1.0
 x92_v1_t2 teammin_t2 -1.0
 x92_v1_t2 slots_t2 -1.0
 x92_v1_t2 window_x92 1.0
 x92_v1_t2 bottleneck_x92 0.6049491217441798
 x93_v1_t2 obj 0.6325969430559563
 x93_v1_t2 one_v1 1.0
 x93_v1_t2 teammax_t2 1.0
 x93_v1_t2 teammin_t2 -1.0
 x93_v1_t2 slots_t2 -1.0
 x93_v1_t2 window_x93 1.0
 x93_v1_t2 bottleneck_x93 0.6049491217441798
 x94_v1_t2 obj 0.6325969430559563
 x94_v1_t2 one_v1 1.0
 x94_v1_t2 teammax_t2 1.0
 x94_v1_t2 teammin_t2 -1.0
 x94_v1_t2 slots_t2 -1.0
 x94_v1_t2 window_x94 1.0
 x94_v1_t2 bottleneck_x94 0.6049491217441798
 x95_v1_t2 obj 0.6325969430559563
 x95_v1_t2 one_v1 1.0
 x95_v1_t2 teammax_t2 1.0
 x95_v1_t2 teammin_t2 -1.0
 x95_v1_t2 slots_t2 -1.0
 x95_v1_t2 window_x95 1.0
 x95_v1_t2 bottleneck_x95 0.6049491217441798
 x96_v1_t2 obj 0.6325969430559563
 x96_v1_t2 one_v1 1.0
 x96_v1_t2 teammax_t2 1.0
 x96_v1_t2 teammin_t2 -1.0
 x96_v1_t2 slots_t2 -1.0
 x96_v1_t2 window_x96 1.0
 x96_v1_t2 bottleneck_x96 0.6049491217441798
 x97_v1_t2 obj 0.6325969430559563
 x97_v1_t2 one_v1 1.0
 x97_v1_t2 teammax_t2 1.0
 x97_v1_t2 teammin_t2 -1.0
 x97_v1_t2 slots_t2 -1.0
 x97_v1_t2 window_x97 1.0
 x97_v1_t2 bottleneck_x97 0.6049491217441798
 x98_v1_t2 obj 0.6325969430559563
 x98_v1_t2 one_v1 1.0
 x98_v1_t2 teammax_t2 1.0
 x98_v1_t2 teammin_t2 -1.0
 x98_v1_t2 slots_t2 -1.0
 x98_v1_t2 window_x98 1.0
 x98_v1_t2 bottleneck_x98 0.6049491217441798
 x99_v2_t2 obj 0.0976441140394818
 x99_v2_t2 one_v2 1.0
 x99_v2_t2 teammax_t2 1.0
 x99_v2_t2 teammin_t2 -1.0
 x99_v2_t2 slots_t2 -1.0
 x99_v2_t2 window_x99 1.0
 x99_v2_t2 bottleneck_x99 0.7757655274165379
 x100_v2_t2 obj 0.0976441140394818
 x100_v2_t2 one_v2 1.0
 x100_v2_t2 teammax_t2 1.0
 x100_v2_t2 teammin_t2 -1.0
 x100_v2_t2 slots_t2 -1.0
 x100_v2_t2 window_x100 1.0
 x100_v2_t2 bottleneck_x100 0.7757655274165379
 x101_v2_t2 obj 0.0976441140394818
 x101_v2_t2 one_v2 1.0
 x101_v2_t2 teammax_t2 1.0
 x101_v2_t2 teammin_t2 -1.0
 x101_v2_t2 slots_t2 -1.0
 x101_v2_t2 window_x101 1.0
 x101_v2_t2 bottleneck_x101 0.7757655274165379
 x102_v2_t2 obj 0.0976441140394818
 x102_v2_t2 one_v2 1.0
 x102_v2_t2 teammax_t2 1.0
 x102_v2_t2 teammin_t2 -1.0
 x102_v2_t2 slots_t2 -1.0
 x102_v2_t2 window_x102 1.0
 x102_v2_t2 bottleneck_x102 0.7757655274165379
 x103_v2_t2 obj 0.0976441140394818
 x103_v2_t2 one_v2 1.0
 x103_v2_t2 teammax_t2 1.0
 x103_v2_t2 teammin_t2 -1.0
 x103_v2_t2 slots_t2 -1.0
 x103_v2_t2 window_x103 1.0
 x103_v2_t2 bottleneck_x103 0.7757655274165379
 x104_v2_t2 obj 0.0976441140394818
 x104_v2_t2 one_v2 1.0
 x104_v2_t2 teammax_t2 1.0
 x104_v2_t2 teammin_t2 -1.0
 x104_v2_t2 slots_t2 -1.0
 x104_v2_t2 window_x104 1.0
 x104_v2_t2 bottleneck_x104 0.7757655274165379
 x105_v2_t2 obj 0.0976441140394818
 x105_v2_t2 one_v2 1.0
 x105_v2_t2 teammax_t2 1.0
 x105_v2_t2 teammin_t2 -1.0
 x105_v2_t2 slots_t2 -1.0
 x105_v2_t2 window_x105 1.0
 x105_v2_t2 bottleneck_x105 0.7757655274165379
 x106_v2_t2 obj 0.0976441140394818
 x106_v2_t2 one_v2 1.0
 x106_v2_t2 teammax_t2 1.0
 x106_v2_t2 teammin_t2 -1.0
 x106_v2_t2 slots_t2 -1.0
 x106_v2_t2 window_x106 1.0
 x106_v2_t2 bottleneck_x106 0.7757655274165379
 x107_v3_t2 obj 0.049264254743986526
 x107_v3_t2 one_v3 1.0
 x107_v3_t2 teammax_t2 1.0
 x107_v3_t2 teammin_t2 -1.0
 x107_v3_t2 slots_t2 -1.0
 x107_v3_t2 window_x107 1.0
 x107_v3_t2 bottleneck_x107 0.9457221830793807
 x108_v3_t2 obj 0.049264254743986526
 x108_v3_t2 one_v3 1.0
 x108_v3_t2 teammax_t2 1.0
 x108_v3_t2 teammin_t2 -1.0
 x108_v3_t2 slots_t2 -1.0
 x108_v3_t2 window_x108 1.0
 x108_v3_t2 bottleneck_x108 0.9457221830793807
 x109_v3_t2 obj 0.049264254743986526
 x109_v3_t2 one_v3 1.0
 x109_v3_t2 teammax_t2 1.0
 x109_v3_t2 teammin_t2 -1.0
 x109_v3_t2 slots_t2 -1.0
 x109_v3_t2 window_x109 1.0
 x109_v3_t2 bottleneck_x109 0.9457221830793807
 x110_v3_t2 obj 0.049264254743986526
 x110_v3_t2 one_v3 1.0
 x110_v3_t2 teammax_t2 1.0
 x110_v3_t2 teammin_t2 -1.0
 x110_v3_t2 slots_t2 -1.0
 x110_v3_t2 window_x110 1.0
 x110_v3_t2 bottleneck_x110 0.9457221830793807
 x111_v3_t2 obj 0.049264254743986526
 x111_v3_t2 one_v3 1.0
 x111_v3_t2 teammax_t2 1.0
 x111_v3_t2 teammin_t2 -1.0
 x111_v3_t2 slots_t2 -1.0
 x111_v3_t2 window_x111 1.0
 x111_v3_t2 bottleneck_x111 0.9457221830793807
 x112_v3_t2 obj 0.049264254743986526
 x112_v3_t2 one_v3 1.0
 x112_v3_t2 teammax_t2 1.0
 x112_v3_t2 teammin_t2 -1.0
 x112_v3_t2 slots_t2 -1.0
 x112_v3_t2 window_x112 1.0
 x112_v3_t2 bottleneck_x112 0.9457221830793807
 x113_v3_t2 obj 0.049264254743986526
 x113_v3_t2 one_v3 1.0
 x113_v3_t2 teammax_t2 1.0
 x113_v3_t2 teammin_t2 -1.0
 x113_v3_t2 slots_t2 -1.0
 x113_v3_t2 window_x113 1.0
 x113_v3_t2 bottleneck_x113 0.9457221830793807
 x114_v3_t2 obj 0.049264254743986526
 x114_v3_t2 one_v3 1.0
 x114_v3_t2 teammax_t2 1.0
 x114_v3_t2 teammin_t2 -1.0
 x114_v3_t2 slots_t2 -1.0
 x114_v3_t2 window_x114 1.0
 x114_v3_t2 bottleneck_x114 0.9457221830793807
 x115_v4_t2 obj 0.057609346726964356
 x115_v4_t2 one_v4 1.0
 x115_v4_t2 teammax_t2 1.0
 x115_v4_t2 teammin_t2 -1.0
 x115_v4_t2 slots_t2 -1.0
 x115_v4_t2 window_x115 1.0
 x115_v4_t2 bottleneck_x115 0.818215196957166
 x116_v4_t2 obj 0.057609346726964356
 x116_v4_t2 one_v4 1.0
 x116_v4_t2 teammax_t2 1.0
 x116_v4_t2 teammin_t2 -1.0
 x116_v4_t2 slots_t2 -1.0
 x116_v4_t2 window_x116 1.0
 x116_v4_t2 bottleneck_x116 0.818215196957166
 x117_v4_t2 obj 0.057609346726964356
 x117_v4_t2 one_v4 1.0
 x117_v4_t2 teammax_t2 1.0
 x117_v4_t2 teammin_t2 -1.0
 x117_v4_t2 slots_t2 -1.0
 x117_v4_t2 window_x117 1.0
 x117_v4_t2 bottleneck_x117 0.818215196957166
 x118_v4_t2 obj 0.057609346726964356
 x118_v4_t2 one_v4 1.0
 x118_v4_t2 teammax_t2 1.0
 x118_v4_t2 teammin_t2 -1.0
 x118_v4_t2 slots_t2 -1.0
 x118_v4_t2 window_x118 1.0
 x118_v4_t2 bottleneck_x118 0.818215196957166
 x119_v4_t2 obj 0.057609346726964356
 x119_v4_t2 one_v4 1.0
 x119_v4_t2 teammax_t2 1.0
 x119_v4_t2 teammin_t2 -1.0
 x119_v4_t2 slots_t2 -1.0
 x119_v4_t2 window_x119 1.0
 x119_v4_t2 bottleneck_x119 0.818215196957166
 x120_v4_t2 obj 0.057609346726964356
 x120_v4_t2 one_v4 1.0
 x120_v4_t2 teammax_t2 1.0
 x120_v4_t2 teammin_t2 -1.0
 x120_v4_t2 slots_t2 -1.0
 x120_v4_t2 window_x120 1.0
 x120_v4_t2 bottleneck_x120 0.818215196957166
 x121_v4_t2 obj 0.057609346726964356
 x121_v4_t2 one_v4 1.0
 x121_v4_t2 teammax_t2 1.0
 x121_v4_t2 teammin_t2 -1.0
 x121_v4_t2 slots_t2 -1.0
 x121_v4_t2 window_x121 1.0
 x121_v4_t2 bottleneck_x121 0.818215196957166
 x122_v4_t2 obj 0.057609346726964356
 x122_v4_t2 one_v4 1.0
 x122_v4_t2 teammax_t2 1.0
 x122_v4_t2 teammin_t2 -1.0
 x122_v4_t2 slots_t2 -1.0
 x122_v4_t2 window_x122 1.0
 x122_v4_t2 bottleneck_x122 0.818215196957166
 x123_v0_t3 obj 0.050276641062255725
 x123_v0_t3 one_v0 1.0
 x123_v0_t3 teammax_t3 1.0
 x123_v0_t3 teammin_t3 -1.0
 x123_v0_t3 slots_t3 -1.0
 x123_v0_t3 window_x123 1.0
 x123_v0_t3 bottleneck_x123 0.723088463116561
 x124_v0_t3 obj 0.050276641062255725
 x124_v0_t3 one_v0 1.0
 x124_v0_t3 teammax_t3 1.0
 x124_v0_t3 teammin_t3 -1.0
 x124_v0_t3 slots_t3 -1.0
 x124_v0_t3 window_x124 1.0
 x124_v0_t3 bottleneck_x124 0.723088463116561
 x125_v0_t3 obj 0.050276641062255725
 x125_v0_t3 one_v0 1.0
 x125_v0_t3 teammax_t3 1.0
 x125_v0_t3 teammin_t3 -1.0
 x125_v0_t3 slots_t3 -1.0
 x125_v0_t3 window_x125 1.0
 x125_v0_t3 bottleneck_x125 0.723088463116561
 x126_v0_t3 obj 0.050276641062255725
 x126_v0_t3 one_v0 1.0
 x126_v0_t3 teammax_t3 1.0
 x126_v0_t3 teammin_t3 -1.0
 x126_v0_t3 slots_t3 -1.0
 x126_v0_t3 window_x126 1.0
 x126_v0_t3 bottleneck_x126 0.723088463116561
 x127_v0_t3 obj 0.050276641062255725
 x127_v0_t3 one_v0 1.0
 x127_v0_t3 teammax_t3 1.0
 x127_v0_t3 teammin_t3 -1.0
 x127_v0_t3 slots_t3 -1.0
 x127_v0_t3 window_x127 1.0
 x127_v0_t3 bottleneck_x127 0.723088463116561
 x128_v0_t3 obj 0.050276641062255725
 x128_v0_t3 one_v0 1.0
 x128_v0_t3 teammax_t3 1.0
 x128_v0_t3 teammin_t3 -1.0
 x128_v0_t3 slots_t3 -1.0
 x128_v0_t3 window_x128 1.0
 x128_v0_t3 bottleneck_x128 0.723088463116561
 x129_v0_t3 obj 0.050276641062255725
 x129_v0_t3 one_v0 1.0
 x129_v0_t3 teammax_t3 1.0
 x129_v0_t3 teammin_t3 -1.0
 x129_v0_t3 slots_t3 -1.0
 x129_v0_t3 window_x129 1.0
 x129_v0_t3 bottleneck_x129 0.723088463116561
 x130_v0_t3 obj 0.050276641062255725
 x130_v0_t3 one_v0 1.0
 x130_v0_t3 teammax_t3 1.0
 x130_v0_t3 teammin_t3 -1.0
 x130_v0_t3 slots_t3 -1.0
 x130_v0_t3 window_x130 1.0
 x130_v0_t3 bottleneck_x130 0.723088463116561
 x131_v0_t3 obj 0.050276641062255725
 x131_v0_t3 one_v0 1.0
 x131_v0_t3 teammax_t3 1.0
 x131_v0_t3 teammin_t3 -1.0
 x131_v0_t3 slots_t3 -1.0
 x131_v0_t3 window_x131 1.0
 x131_v0_t3 bottleneck_x131 0.723088463116561
 x132_v0_t3 obj 0.050276641062255725
 x132_v0_t3 one_v0 1.0
 x132_v0_t3 teammax_t3 1.0
 x132_v0_t3 teammin_t3 -1.0
 x132_v0_t3 slots_t3 -1.0
 x132_v0_t3 window_x132 1.0
 x132_v0_t3 bottleneck_x132 0.723088463116561
 x133_v1_t3 obj 0.8234182276887243
 x133_v1_t3 one_v1 1.0
 x133_v1_t3 teammax_t3 1.0
 x133_v1_t3 teammin_t3 -1.0
 x133_v1_t3 slots_t3 -1.0
 x133_v1_t3 window_x133 1.0
 x133_v1_t3 bottleneck_x133 0.5578377365323082
 x134_v1_t3 obj 0.9971909583813167
 x134_v1_t3 one_v1 1.0
 x134_v1_t3 teammax_t3 1.0
 x134_v1_t3 teammin_t3 -1.0
 x134_v1_t3 slots_t3 -1.0
 x134_v1_t3 window_x134 1.0
 x134_v1_t3 bottleneck_x134 0.6760815771590586
 x135_v1_t3 obj 0.4675787318048143
 x135_v1_t3 one_v1 1.0
 x135_v1_t3 teammax_t3 1.0
 x135_v1_t3 teammin_t3 -1.0
 x135_v1_t3 slots_t3 -1.0
 x135_v1_t3 window_x135 1.0
 x135_v1_t3 bottleneck_x135 0.7014008136577747
 x136_v1_t3 obj 0.6377245193634037
 x136_v1_t3 one_v1 1.0
 x136_v1_t3 teammax_t3 1.0
 x136_v1_t3 teammin_t3 -1.0
 x136_v1_t3 slots_t3 -1.0
 x136_v1_t3 window_x136 1.0
 x136_v1_t3 bottleneck_x136 0.5626266365781277
 x137_v1_t3 obj 0.8478018286623246
 x137_v1_t3 one_v1 1.0
 x137_v1_t3 teammax_t3 1.0
 x137_v1_t3 teammin_t3 -1.0
 x137_v1_t3 slots_t3 -1.0
 x137_v1_t3 window_x137 1.0
 x137_v1_t3 bottleneck_x137 0.5563252165917325
 x138_v1_t3 obj 0.7969602774484175
 x138_v1_t3 one_v1 1.0
 x138_v1_t3 teammax_t3 1.0
 x138_v1_t3 teammin_t3 -1.0
 x138_v1_t3 slots_t3 -1.0
 x138_v1_t3 window_x138 1.0
 x138_v1_t3 bottleneck_x138 0.5591050365812694
 x139_v1_t3 obj 0.5939520576687543
 x139_v1_t3 one_v1 1.0
 x139_v1_t3 teammax_t3 1.0
 x139_v1_t3 teammin_t3 -1.0
 x139_v1_t3 slots_t3 -1.0
 x139_v1_t3 window_x139 1.0
 x139_v1_t3 bottleneck_x139 0.5664698010532413
 x140_v1_t3 obj 0.863068843540092
 x140_v1_t3 one_v1 1.0
 x140_v1_t3 teammax_t3 1.0
 x140_v1_t3 teammin_t3 -1.0
 x140_v1_t3 slots_t3 -1.0
 x140_v1_t3 window_x140 1.0
 x140_v1_t3 bottleneck_x140 0.6842106370939767
 x141_v1_t3 obj 0.9080179950492164
 x141_v1_t3 one_v1 1.0
 x141_v1_t3 teammax_t3 1.0
 x141_v1_t3 teammin_t3 -1.0
 x141_v1_t3 slots_t3 -1.0
 x141_v1_t3 window_x141 1.0
 x141_v1_t3 bottleneck_x141 0.6810964005776114
 x142_v2_t3 obj 0.058656022133046465
 x142_v2_t3 one_v2 1.0
 x142_v2_t3 teammax_t3 1.0
 x142_v2_t3 teammin_t3 -1.0
 x142_v2_t3 slots_t3 -1.0
 x142_v2_t3 window_x142 1.0
 x142_v2_t3 bottleneck_x142 0.551249019947808
 x143_v2_t3 obj 0.058656022133046465
 x143_v2_t3 one_v2 1.0
 x143_v2_t3 teammax_t3 1.0
 x143_v2_t3 teammin_t3 -1.0
 x143_v2_t3 slots_t3 -1.0
 x143_v2_t3 window_x143 1.0
 x143_v2_t3 bottleneck_x143 0.551249019947808
 x144_v2_t3 obj 0.058656022133046465
 x144_v2_t3 one_v2 1.0
 x144_v2_t3 teammax_t3 1.0
 x144_v2_t3 teammin_t3 -1.0
 x144_v2_t3 slots_t3 -1.0
 x144_v2_t3 window_x144 1.0
 x144_v2_t3 bottleneck_x144 0.551249019947808
 x145_v2_t3 obj 0.058656022133046465
 x145_v2_t3 one_v2 1.0
 x145_v2_t3 teammax_t3 1.0
 x145_v2_t3 teammin_t3 -1.0
 x145_v2_t3 slots_t3 -1.0
 x145_v2_t3 window_x145 1.0
 x145_v2_t3 bottleneck_x145 0.551249019947808
 x146_v2_t3 obj 0.058656022133046465
 x146_v2_t3 one_v2 1.0
 x146_v2_t3 teammax_t3 1.0
 x146_v2_t3 teammin_t3 -1.0
 x146_v2_t3 slots_t3 -1.0
 x146_v2_t3 window_x146 1.0
 x146_v2_t3 bottleneck_x146 0.551249019947808
 x147_v2_t3 obj 0.058656022133046465
 x147_v2_t3 one_v2 1.0
 x147_v2_t3 teammax_t3 1.0
 x147_v2_t3 teammin_t3 -1.0
 x147_v2_t3 slots_t3 -1.0
 x147_v2_t3 window_x147 1.0
 x147_v2_t3 bottleneck_x147 0.551249019947808
 x148_v2_t3 obj 0.058656022133046465
 x148_v2_t3 one_v2 1.0
 x148_v2_t3 teammax_t3 1.0
 x148_v2_t3 teammin_t3 -1.0
 x148_v2_t3 slots_t3 -1.0
 x148_v2_t3 window_x148 1.0
 x148_v2_t3 bottleneck_x148 0.551249019947808
 x149_v3_t3 obj 0.03984319766105411
 x149_v3_t3 one_v3 1.0
 x149_v3_t3 teammax_t3 1.0
 x149_v3_t3 teammin_t3 -1.0
 x149_v3_t3 slots_t3 -1.0
 x149_v3_t3 window_x149 1.0
 x149_v3_t3 bottleneck_x149 0.7091009827602553
 x150_v3_t3 obj 0.03984319766105411
 x150_v3_t3 one_v3 1.0
 x150_v3_t3 teammax_t3 1.0
 x150_v3_t3 teammin_t3 -1.0
 x150_v3_t3 slots_t3 -1.0
 x150_v3_t3 window_x150 1.0
 x150_v3_t3 bottleneck_x150 0.7091009827602553
 x151_v3_t3 obj 0.03984319766105411
 x151_v3_t3 one_v3 1.0
 x151_v3_t3 teammax_t3 1.0
 x151_v3_t3 teammin_t3 -1.0
 x151_v3_t3 slots_t3 -1.0
 x151_v3_t3 window_x151 1.0
 x151_v3_t3 bottleneck_x151 0.7091009827602553
 x152_v3_t3 obj 0.03984319766105411
 x152_v3_t3 one_v3 1.0
 x152_v3_t3 teammax_t3 1.0
 x152_v3_t3 teammin_t3 -1.0
 x152_v3_t3 slots_t3 -1.0
 x152_v3_t3 window_x152 1.0
 x152_v3_t3 bottleneck_x152 0.7091009827602553
 x153_v3_t3 obj 0.03984319766105411
 x153_v3_t3 one_v3 1.0
 x153_v3_t3 teammax_t3 1.0
 x153_v3_t3 teammin_t3 -1.0
 x153_v3_t3 slots_t3 -1.0
 x153_v3_t3 window_x153 1.0
 x153_v3_t3 bottleneck_x153 0.7091009827602553
 x154_v3_t3 obj 0.03984319766105411
 x154_v3_t3 one_v3 1.0
 x154_v3_t3 teammax_t3 1.0
 x154_v3_t3 teammin_t3 -1.0
 x154_v3_t3 slots_t3 -1.0
 x154_v3_t3 window_x154 1.0
 x154_v3_t3 bottleneck_x154 0.7091009827602553
 x155_v3_t3 obj 0.03984319766105411
 x155_v3_t3 one_v3 1.0
 x155_v3_t3 teammax_t3 1.0
 x155_v3_t3 teammin_t3 -1.0
 x155_v3_t3 slots_t3 -1.0
 x155_v3_t3 window_x155 1.0
 x155_v3_t3 bottleneck_x155 0.7091009827602553
 x156_v3_t3 obj 0.03984319766105411
 x156_v3_t3 one_v3 1.0
 x156_v3_t3 teammax_t3 1.0
 x156_v3_t3 teammin_t3 -1.0
 x156_v3_t3 slots_t3 -1.0
 x156_v3_t3 window_x156 1.0
 x156_v3_t3 bottleneck_x156 0.7091009827602553
 x157_v4_t3 obj 0.045202920727656866
 x157_v4_t3 one_v4 1.0
 x157_v4_t3 teammax_t3 1.0
 x157_v4_t3 teammin_t3 -1.0
 x157_v4_t3 slots_t3 -1.0
 x157_v4_t3 window_x157 1.0
 x157_v4_t3 bottleneck_x157 0.5822017194611343
 x158_v4_t3 obj 0.045202920727656866
 x158_v4_t3 one_v4 1.0
 x158_v4_t3 teammax_t3 1.0
 x158_v4_t3 teammin_t3 -1.0
 x158_v4_t3 slots_t3 -1.0
 x158_v4_t3 window_x158 1.0
 x158_v4_t3 bottleneck_x158 0.5822017194611343
 x159_v4_t3 obj 0.045202920727656866
 x159_v4_t3 one_v4 1.0
 x159_v4_t3 teammax_t3 1.0
 x159_v4_t3 teammin_t3 -1.0
 x159_v4_t3 slots_t3 -1.0
 x159_v4_t3 window_x159 1.0
 x159_v4_t3 bottleneck_x159 0.5822017194611343
 x160_v4_t3 obj 0.045202920727656866
 x160_v4_t3 one_v4 1.0
 x160_v4_t3 teammax_t3 1.0
 x160_v4_t3 teammin_t3 -1.0
 x160_v4_t3 slots_t3 -1.0
 x160_v4_t3 window_x160 1.0
 x160_v4_t3 bottleneck_x160 0.5822017194611343
 x161_v4_t3 obj 0.045202920727656866
 x161_v4_t3 one_v4 1.0
 x161_v4_t3 teammax_t3 1.0
 x161_v4_t3 teammin_t3 -1.0
 x161_v4_t3 slots_t3 -1.0
 x161_v4_t3 window_x161 1.0
 x161_v4_t3 bottleneck_x161 0.5822017194611343
 x162_v4_t3 obj 0.045202920727656866
 x162_v4_t3 one_v4 1.0
 x162_v4_t3 teammax_t3 1.0
 x162_v4_t3 teammin_t3 -1.0
 x162_v4_t3 slots_t3 -1.0
 x162_v4_t3 window_x162 1.0
 x162_v4_t3 bottleneck_x162 0.5822017194611343
 x163_v4_t3 obj 0.045202920727656866
 x163_v4_t3 one_v4 1.0
 x163_v4_t3 teammax_t3 1.0
 x163_v4_t3 teammin_t3 -1.0
 x163_v4_t3 slots_t3 -1.0
 x163_v4_t3 window_x163 1.0
 x163_v4_t3 bottleneck_x163 0.5822017194611343
 x164_v4_t3 obj 0.045202920727656866
 x164_v4_t3 one_v4 1.0
 x164_v4_t3 teammax_t3 1.0
 x164_v4_t3 teammin_t3 -1.0
 x164_v4_t3 slots_t3 -1.0
 x164_v4_t3 window_x164 1.0
 x164_v4_t3 bottleneck_x164 0.5822017194611343
 x165_v0_t0 obj 0.09856502401900129
 x165_v0_t0 one_v0 1.0
 x165_v0_t0 teammax_t0 1.0
 x165_v0_t0 teammin_t0 -1.0
 x165_v0_t0 slots_t0 -1.0
 x165_v0_t0 window_x165 1.0
 x165_v0_t0 bottleneck_x165 0.7662167478797398
 x166_v0_t0 obj 0.09856502401900129
 x166_v0_t0 one_v0 1.0
 x166_v0_t0 teammax_t0 1.0
 x166_v0_t0 teammin_t0 -1.0
 x166_v0_t0 slots_t0 -1.0
 x166_v0_t0 window_x166 1.0
 x166_v0_t0 bottleneck_x166 0.7662167478797398
 x167_v0_t0 obj 0.09856502401900129
 x167_v0_t0 one_v0 1.0
 x167_v0_t0 teammax_t0 1.0
 x167_v0_t0 teammin_t0 -1.0
 x167_v0_t0 slots_t0 -1.0
 x167_v0_t0 window_x167 1.0
 x167_v0_t0 bottleneck_x167 0.7662167478797398
 x168_v0_t0 obj 0.09856502401900129
 x168_v0_t0 one_v0 1.0
 x168_v0_t0 teammax_t0 1.0
 x168_v0_t0 teammin_t0 -1.0
 x168_v0_t0 slots_t0 -1.0
 x168_v0_t0 window_x168 1.0
 x168_v0_t0 bottleneck_x168 0.7662167478797398
 x169_v0_t0 obj 0.09856502401900129
 x169_v0_t0 one_v0 1.0
 x169_v0_t0 teammax_t0 1.0
 x169_v0_t0 teammin_t0 -1.0
 x169_v0_t0 slots_t0 -1.0
 x169_v0_t0 window_x169 1.0
 x169_v0_t0 bottleneck_x169 0.7662167478797398
 x170_v1_t0 obj 1.0
 x170_v1_t0 one_v1 1.0
 x170_v1_t0 teammax_t0 1.0
 x170_v1_t0 teammin_t0 -1.0
 x170_v1_t0 slots_t0 -1.0
 x170_v1_t0 window_x170 1.0
 x170_v1_t0 bottleneck_x170 0.6012765525009439
 x171_v1_t0 obj 1.0
 x171_v1_t0 one_v1 1.0
 x171_v1_t0 teammax_t0 1.0
 x171_v1_t0 teammin_t0 -1.0
 x171_v1_t0 slots_t0 -1.0
 x171_v1_t0 window_x171 1.0
 x171_v1_t0 bottleneck_x171 0.6012765525009439
 x172_v1_t0 obj 1.0
 x172_v1_t0 one_v1 1.0
 x172_v1_t0 teammax_t0 1.0
 x172_v1_t0 teammin_t0 -1.0
 x172_v1_t0 slots_t0 -1.0
 x172_v1_t0 window_x172 1.0
 x172_v1_t0 bottleneck_x172 0.6012765525009439
 x173_v1_t0 obj 1.0
 x173_v1_t0 one_v1 1.0
 x173_v1_t0 teammax_t0 1.0
 x173_v1_t0 teammin_t0 -1.0
 x173_v1_t0 slots_t0 -1.0
 x173_v1_t0 window_x173 1.0
 x173_v1_t0 bottleneck_x173 0.6012765525009439
 x174_v1_t0 obj 1.0
 x174_v1_t0 one_v1 1.0
 x174_v1_t0 teammax_t0 1.0
 x174_v1_t0 teammin_t0 -1.0
 x174_v1_t0 slots_t0 -1.0
 x174_v1_t0 window_x174 1.0
 x174_v1_t0 bottleneck_x174 0.6012765525009439
 x175_v2_t0 obj 0.12999840177048633
 x175_v2_t0 one_v2 1.0
 x175_v2_t0 teammax_t0 1.0
 x175_v2_t0 teammin_t0 -1.0
 x175_v2_t0 slots_t0 -1.0
 x175_v2_t0 window_x175 1.0
 x175_v2_t0 bottleneck_x175 0.5815614274265432
 x176_v2_t0 obj 0.09149055307153549
 x176_v2_t0 one_v2 1.0
 x176_v2_t0 teammax_t0 1.0
 x176_v2_t0 teammin_t0 -1.0
 x176_v2_t0 slots_t0 -1.0
 x176_v2_t0 window_x176 1.0
 x176_v2_t0 bottleneck_x176 0.7833592460224814
 x177_v2_t0 obj 0.12999840177048633
 x177_v2_t0 one_v2 1.0
 x177_v2_t0 teammax_t0 1.0
 x177_v2_t0 teammin_t0 -1.0
 x177_v2_t0 slots_t0 -1.0
 x177_v2_t0 window_x177 1.0
 x177_v2_t0 bottleneck_x177 0.5815614274265432
 x178_v2_t0 obj 0.0960097099704916
 x178_v2_t0 one_v2 1.0
 x178_v2_t0 teammax_t0 1.0
 x178_v2_t0 teammin_t0 -1.0
 x178_v2_t0 slots_t0 -1.0
 x178_v2_t0 window_x178 1.0
 x178_v2_t0 bottleneck_x178 0.7929928450253881
 x179_v2_t0 obj 0.12999840177048633
 x179_v2_t0 one_v2 1.0
 x179_v2_t0 teammax_t0 1.0
 x179_v2_t0 teammin_t0 -1.0
 x179_v2_t0 slots_t0 -1.0
 x179_v2_t0 window_x179 1.0
 x179_v2_t0 bottleneck_x179 0.5815614274265432
 x180_v3_t0 obj 0.0683138637052033
 x180_v3_t0 one_v3 1.0
 x180_v3_t0 teammax_t0 1.0
 x180_v3_t0 teammin_t0 -1.0
 x180_v3_t0 slots_t0 -1.0
 x180_v3_t0 window_x180 1.0
 x180_v3_t0 bottleneck_x180 0.7627305803859613
 x181_v3_t0 obj 0.0683138637052033
 x181_v3_t0 one_v3 1.0
 x181_v3_t0 teammax_t0 1.0
 x181_v3_t0 teammin_t0 -1.0
 x181_v3_t0 slots_t0 -1.0
 x181_v3_t0 window_x181 1.0
 x181_v3_t0 bottleneck_x181 0.7627305803859613
 x182_v3_t0 obj 0.0683138637052033
 x182_v3_t0 one_v3 1.0
 x182_v3_t0 teammax_t0 1.0
 x182_v3_t0 teammin_t0 -1.0
 x182_v3_t0 slots_t0 -1.0
 x182_v3_t0 window_x182 1.0
 x182_v3_t0 bottleneck_x182 0.7627305803859613
 x183_v3_t0 obj 0.0683138637052033
 x183_v3_t0 one_v3 1.0
 x183_v3_t0 teammax_t0 1.0
 x183_v3_t0 teammin_t0 -1.0
 x183_v3_t0 slots_t0 -1.0
 x183_v3_t0 window_x183 1.0
 x183_v3_t0 bottleneck_x183 0.7627305803859613
 x184_v3_t0 obj 0.0683138637052033
 x184_v3_t0 one_v3 1.0
 x184_v3_t0 teammax_t0 1.0
 x184_v3_t0 teammin_t0 -1.0
 x184_v3_t0 slots_t0 -1.0
 x184_v3_t0 window_x184 1.0
 x184_v3_t0 bottleneck_x184 0.7627305803859613
 x185_v4_t0 obj 0.07835959607069472
 x185_v4_t0 one_v4 1.0
 x185_v4_t0 teammax_t0 1.0
 x185_v4_t0 teammin_t0 -1.0
 x185_v4_t0 slots_t0 -1.0
 x185_v4_t0 window_x185 1.0
 x185_v4_t0 bottleneck_x185 0.63532952249565
 x186_v4_t0 obj 0.07835959607069472
 x186_v4_t0 one_v4 1.0
 x186_v4_t0 teammax_t0 1.0
 x186_v4_t0 teammin_t0 -1.0
 x186_v4_t0 slots_t0 -1.0
 x186_v4_t0 window_x186 1.0
 x186_v4_t0 bottleneck_x186 0.63532952249565
 x187_v4_t0 obj 0.09681691224973414
 x187_v4_t0 one_v4 1.0
 x187_v4_t0 teammax_t0 1.0
 x187_v4_t0 teammin_t0 -1.0
 x187_v4_t0 slots_t0 -1.0
 x187_v4_t0 window_x187 1.0
 x187_v4_t0 bottleneck_x187 0.7808531013287127
 x188_v4_t0 obj 0.07835959607069472
 x188_v4_t0 one_v4 1.0
 x188_v4_t0 teammax_t0 1.0
 x188_v4_t0 teammin_t0 -1.0
 x188_v4_t0 slots_t0 -1.0
 x188_v4_t0 window_x188 1.0
 x188_v4_t0 bottleneck_x188 0.63532952249565
 x189_v4_t0 obj 0.07835959607069472
 x189_v4_t0 one_v4 1.0
 x189_v4_t0 teammax_t0 1.0
 x189_v4_t0 teammin_t0 -1.0
 x189_v4_t0 slots_t0 -1.0
 x189_v4_t0 window_x189 1.0
 x189_v4_t0 bottleneck_x189 0.63532952249565
 x190_v0_t1 obj 0.047310050989691176
 x190_v0_t1 one_v0 1.0
 x190_v0_t1 teammax_t1 1.0
 x190_v0_t1 teammin_t1 -1.0
 x190_v0_t1 slots_t1 -1.0
 x190_v0_t1 window_x190 1.0
 x190_v0_t1 bottleneck_x190 0.7197035945859143
 x191_v0_t1 obj 0.047310050989691176
 x191_v0_t1 one_v0 1.0
 x191_v0_t1 teammax_t1 1.0
 x191_v0_t1 teammin_t1 -1.0
 x191_v0_t1 slots_t1 -1.0
 x191_v0_t1 window_x191 1.0
 x191_v0_t1 bottleneck_x191 0.7197035945859143
 x192_v0_t1 obj 0.047310050989691176
 x192_v0_t1 one_v0 1.0
 x192_v0_t1 teammax_t1 1.0
 x192_v0_t1 teammin_t1 -1.0
 x192_v0_t1 slots_t1 -1.0
 x192_v0_t1 window_x192 1.0
 x192_v0_t1 bottleneck_x192 0.7197035945859143
 x193_v0_t1 obj 0.047310050989691176
 x193_v0_t1 one_v0 1.0
 x193_v0_t1 teammax_t1 1.0
 x193_v0_t1 teammin_t1 -1.0
 x193_v0_t1 slots_t1 -1.0
 x193_v0_t1 window_x193 1.0
 x193_v0_t1 bottleneck_x193 0.7197035945859143
 x194_v0_t1 obj 0.047310050989691176
 x194_v0_t1 one_v0 1.0
 x194_v0_t1 teammax_t1 1.0
 x194_v0_t1 teammin_t1 -1.0
 x194_v0_t1 slots_t1 -1.0
 x194_v0_t1 window_x194 1.0
 x194_v0_t1 bottleneck_x194 0.7197035945859143
 x195_v1_t1 obj 0.2912111894919883
 x195_v1_t1 one_v1 1.0
 x195_v1_t1 teammax_t1 1.0
 x195_v1_t1 teammin_t1 -1.0
 x195_v1_t1 slots_t1 -1.0
 x195_v1_t1 window_x195 1.0
 x195_v1_t1 bottleneck_x195 0.986639078778112
 x196_v1_t1 obj 0.2912111894919883
 x196_v1_t1 one_v1 1.0
 x196_v1_t1 teammax_t1 1.0
 x196_v1_t1 teammin_t1 -1.0
 x196_v1_t1 slots_t1 -1.0
 x196_v1_t1 window_x196 1.0
 x196_v1_t1 bottleneck_x196 0.986639078778112
 x197_v1_t1 obj 0.7343085854159833
 x197_v1_t1 one_v1 1.0
 x197_v1_t1 teammax_t1 1.0
 x197_v1_t1 teammin_t1 -1.0
 x197_v1_t1 slots_t1 -1.0
 x197_v1_t1 window_x197 1.0
 x197_v1_t1 bottleneck_x197 0.9567912377174139
 x198_v1_t1 obj 0.7343085854159833
 x198_v1_t1 one_v1 1.0
 x198_v1_t1 teammax_t1 1.0
 x198_v1_t1 teammin_t1 -1.0
 x198_v1_t1 slots_t1 -1.0
 x198_v1_t1 window_x198 1.0
 x198_v1_t1 bottleneck_x198 0.9567912377174139
 x199_v1_t1 obj 0.7343085854159833
 x199_v1_t1 one_v1 1.0
 x199_v1_t1 teammax_t1 1.0
 x199_v1_t1 teammin_t1 -1.0
 x199_v1_t1 slots_t1 -1.0
 x199_v1_t1 window_x199 1.0
 x199_v1_t1 bottleneck_x199 0.9567912377174139
 x200_v2_t1 obj 0.053651759954702796
 x200_v2_t1 one_v2 1.0
 x200_v2_t1 teammax_t1 1.0
 x200_v2_t1 teammin_t1 -1.0
 x200_v2_t1 slots_t1 -1.0
 x200_v2_t1 window_x200 1.0
 x200_v2_t1 bottleneck_x200 0.5509255083726063
 x201_v2_t1 obj 0.053651759954702796
 x201_v2_t1 one_v2 1.0
 x201_v2_t1 teammax_t1 1.0
 x201_v2_t1 teammin_t1 -1.0
 x201_v2_t1 slots_t1 -1.0
 x201_v2_t1 window_x201 1.0
 x201_v2_t1 bottleneck_x201 0.5509255083726063
 x202_v2_t1 obj 0.05975648574972551
 x202_v2_t1 one_v2 1.0
 x202_v2_t1 teammax_t1 1.0
 x202_v2_t1 teammin_t1 -1.0
 x202_v2_t1 slots_t1 -1.0
 x202_v2_t1 window_x202 1.0
 x202_v2_t1 bottleneck_x202 0.657486560328944
 x203_v2_t1 obj 0.0820238815208804
 x203_v2_t1 one_v2 1.0
 x203_v2_t1 teammax_t1 1.0
 x203_v2_t1 teammin_t1 -1.0
 x203_v2_t1 slots_t1 -1.0
 x203_v2_t1 window_x203 1.0
 x203_v2_t1 bottleneck_x203 0.6777747515827565
 x204_v2_t1 obj 0.053651759954702796
 x204_v2_t1 one_v2 1.0
 x204_v2_t1 teammax_t1 1.0
 x204_v2_t1 teammin_t1 -1.0
 x204_v2_t1 slots_t1 -1.0
 x204_v2_t1 window_x204 1.0
 x204_v2_t1 bottleneck_x204 0.5509255083726063
 x205_v3_t1 obj 0.03862919385147577
 x205_v3_t1 one_v3 1.0
 x205_v3_t1 teammax_t1 1.0
 x205_v3_t1 teammin_t1 -1.0
 x205_v3_t1 slots_t1 -1.0
 x205_v3_t1 window_x205 1.0
 x205_v3_t1 bottleneck_x205 0.7034680662557196
 x206_v3_t1 obj 0.03862919385147577
 x206_v3_t1 one_v3 1.0
 x206_v3_t1 teammax_t1 1.0
 x206_v3_t1 teammin_t1 -1.0
 x206_v3_t1 slots_t1 -1.0
 x206_v3_t1 window_x206 1.0
 x206_v3_t1 bottleneck_x206 0.7034680662557196
 x207_v3_t1 obj 0.03862919385147577
 x207_v3_t1 one_v3 1.0
 x207_v3_t1 teammax_t1 1.0
 x207_v3_t1 teammin_t1 -1.0
 x207_v3_t1 slots_t1 -1.0
 x207_v3_t1 window_x207 1.0
 x207_v3_t1 bottleneck_x207 0.7034680662557196
 x208_v3_t1 obj 0.03862919385147577
 x208_v3_t1 one_v3 1.0
 x208_v3_t1 teammax_t1 1.0
 x208_v3_t1 teammin_t1 -1.0
 x208_v3_t1 slots_t1 -1.0
 x208_v3_t1 window_x208 1.0
 x208_v3_t1 bottleneck_x208 0.7034680662557196
 x209_v3_t1 obj 0.03862919385147577
 x209_v3_t1 one_v3 1.0
 x209_v3_t1 teammax_t1 1.0
 x209_v3_t1 teammin_t1 -1.0
 x209_v3_t1 slots_t1 -1.0
 x209_v3_t1 window_x209 1.0
 x209_v3_t1 bottleneck_x209 0.7034680662557196
 x210_v4_t1 obj 0.043308466710368594
 x210_v4_t1 one_v4 1.0
 x210_v4_t1 teammax_t1 1.0
 x210_v4_t1 teammin_t1 -1.0
 x210_v4_t1 slots_t1 -1.0
 x210_v4_t1 window_x210 1.0
 x210_v4_t1 bottleneck_x210 0.5771766457266051
 x211_v4_t1 obj 0.05891581420075139
 x211_v4_t1 one_v4 1.0
 x211_v4_t1 teammax_t1 1.0
 x211_v4_t1 teammin_t1 -1.0
 x211_v4_t1 slots_t1 -1.0
 x211_v4_t1 window_x211 1.0
 x211_v4_t1 bottleneck_x211 0.6453468166322687
 x212_v4_t1 obj 0.043308466710368594
 x212_v4_t1 one_v4 1.0
 x212_v4_t1 teammax_t1 1.0
 x212_v4_t1 teammin_t1 -1.0
 x212_v4_t1 slots_t1 -1.0
 x212_v4_t1 window_x212 1.0
 x212_v4_t1 bottleneck_x212 0.5771766457266051
 x213_v4_t1 obj 0.043308466710368594
 x213_v4_t1 one_v4 1.0
 x213_v4_t1 teammax_t1 1.0
 x213_v4_t1 teammin_t1 -1.0
 x213_v4_t1 slots_t1 -1.0
 x213_v4_t1 window_x213 1.0
 x213_v4_t1 bottleneck_x213 0.5771766457266051
 x214_v4_t1 obj 0.08691993744677652
 x214_v4_t1 one_v4 1.0
 x214_v4_t1 teammax_t1 1.0
 x214_v4_t1 teammin_t1 -1.0
 x214_v4_t1 slots_t1 -1.0
 x214_v4_t1 window_x214 1.0
 x214_v4_t1 bottleneck_x214 0.6752686068889875
 x215_v0_t2 obj 0.06994980282783464
 x215_v0_t2 one_v0 1.0
 x215_v0_t2 teammax_t2 1.0
 x215_v0_t2 teammin_t2 -1.0
 x215_v0_t2 slots_t2 -1.0
 x215_v0_t2 window_x215 1.0
 x215_v0_t2 bottleneck_x215 0.9554027150667195
 x216_v0_t2 obj 0.06994980282783464
 x216_v0_t2 one_v0 1.0
 x216_v0_t2 teammax_t2 1.0
 x216_v0_t2 teammin_t2 -1.0
 x216_v0_t2 slots_t2 -1.0
 x216_v0_t2 window_x216 1.0
 x216_v0_t2 bottleneck_x216 0.9554027150667195
 x217_v0_t2 obj 0.06994980282783464
 x217_v0_t2 one_v0 1.0
 x217_v0_t2 teammax_t2 1.0
 x217_v0_t2 teammin_t2 -1.0
 x217_v0_t2 slots_t2 -1.0
 x217_v0_t2 window_x217 1.0
 x217_v0_t2 bottleneck_x217 0.9554027150667195
 x218_v0_t2 obj 0.06994980282783464
 x218_v0_t2 one_v0 1.0
 x218_v0_t2 teammax_t2 1.0
 x218_v0_t2 teammin_t2 -1.0
 x218_v0_t2 slots_t2 -1.0
 x218_v0_t2 window_x218 1.0
 x218_v0_t2 bottleneck_x218 0.9554027150667195
 x219_v0_t2 obj 0.06994980282783464
 x219_v0_t2 one_v0 1.0
 x219_v0_t2 teammax_t2 1.0
 x219_v0_t2 teammin_t2 -1.0
 x219_v0_t2 slots_t2 -1.0
 x219_v0_t2 window_x219 1.0
 x219_v0_t2 bottleneck_x219 0.9554027150667195
 x220_v1_t2 obj 0.6325969430559563
 x220_v1_t2 one_v1 1.0
 x220_v1_t2 teammax_t2 1.0
 x220_v1_t2 teammin_t2 -1.0
 x220_v1_t2 slots_t2 -1.0
 x220_v1_t2 window_x220 1.0
 x220_v1_t2 bottleneck_x220 0.6049491217441798
 x221_v1_t2 obj 0.6325969430559563
 x221_v1_t2 one_v1 1.0
 x221_v1_t2 teammax_t2 1.0
 x221_v1_t2 teammin_t2 -1.0
 x221_v1_t2 slots_t2 -1.0
 x221_v1_t2 window_x221 1.0
 x221_v1_t2 bottleneck_x221 0.6049491217441798
 x222_v1_t2 obj 0.6325969430559563
 x222_v1_t2 one_v1 1.0
 x222_v1_t2 teammax_t2 1.0
 x222_v1_t2 teammin_t2 -1.0
 x222_v1_t2 slots_t2 -1.0
 x222_v1_t2 window_x222 1.0
 x222_v1_t2 bottleneck_x222 0.6049491217441798
 x223_v1_t2 obj 0.6325969430559563
 x223_v1_t2 one_v1 1.0
 x223_v1_t2 teammax_t2 1.0
 x223_v1_t2 teammin_t2 -1.0
 x223_v1_t2 slots_t2 -1.0
 x223_v1_t2 window_x223 1.0
 x223_v1_t2 bottleneck_x223 0.6049491217441798
 x224_v1_t2 obj 0.6325969430559563
 x224_v1_t2 one_v1 1.0
 x224_v1_t2 teammax_t2 1.0
 x224_v1_t2 teammin_t2 -1.0
 x224_v1_t2 slots_t2 -1.0
 x224_v1_t2 window_x224 1.0
 x224_v1_t2 bottleneck_x224 0.6049491217441798
 x225_v2_t2 obj 0.0976441140394818
 x225_v2_t2 one_v2 1.0
 x225_v2_t2 teammax_t2 1.0
 x225_v2_t2 teammin_t2 -1.0
 x225_v2_t2 slots_t2 -1.0
 x225_v2_t2 window_x225 1.0
 x225_v2_t2 bottleneck_x225 0.7757655274165379
 x226_v2_t2 obj 0.08867516953713338
 x226_v2_t2 one_v2 1.0
 x226_v2_t2 teammax_t2 1.0
 x226_v2_t2 teammin_t2 -1.0
 x226_v2_t2 slots_t2 -1.0
 x226_v2_t2 window_x226 1.0
 x226_v2_t2 bottleneck_x226 0.926226061575918
 x227_v2_t2 obj 0.0976441140394818
 x227_v2_t2 one_v2 1.0
 x227_v2_t2 teammax_t2 1.0
 x227_v2_t2 teammin_t2 -1.0
 x227_v2_t2 slots_t2 -1.0
 x227_v2_t2 window_x227 1.0
 x227_v2_t2 bottleneck_x227 0.7757655274165379
 x228_v2_t2 obj 0.09319432643608946
 x228_v2_t2 one_v2 1.0
 x228_v2_t2 teammax_t2 1.0
 x228_v2_t2 teammin_t2 -1.0
 x228_v2_t2 slots_t2 -1.0
 x228_v2_t2 window_x228 1.0
 x228_v2_t2 bottleneck_x228 0.9358596605788246
 x229_v2_t2 obj 0.050627352220095366
 x229_v2_t2 one_v2 1.0
 x229_v2_t2 teammax_t2 1.0
 x229_v2_t2 teammin_t2 -1.0
 x229_v2_t2 slots_t2 -1.0
 x229_v2_t2 window_x229 1.0
 x229_v2_t2 bottleneck_x229 0.9811536717054207
 x230_v3_t2 obj 0.049264254743986526
 x230_v3_t2 one_v3 1.0
 x230_v3_t2 teammax_t2 1.0
 x230_v3_t2 teammin_t2 -1.0
 x230_v3_t2 slots_t2 -1.0
 x230_v3_t2 window_x230 1.0
 x230_v3_t2 bottleneck_x230 0.9457221830793807
 x231_v3_t2 obj 0.049264254743986526
 x231_v3_t2 one_v3 1.0
 x231_v3_t2 teammax_t2 1.0
 x231_v3_t2 teammin_t2 -1.0
 x231_v3_t2 slots_t2 -1.0
 x231_v3_t2 window_x231 1.0
 x231_v3_t2 bottleneck_x231 0.9457221830793807
 x232_v3_t2 obj 0.049264254743986526
 x232_v3_t2 one_v3 1.0
 x232_v3_t2 teammax_t2 1.0
 x232_v3_t2 teammin_t2 -1.0
 x232_v3_t2 slots_t2 -1.0
 x232_v3_t2 window_x232 1.0
 x232_v3_t2 bottleneck_x232 0.9457221830793807
 x233_v3_t2 obj 0.049264254743986526
 x233_v3_t2 one_v3 1.0
 x233_v3_t2 teammax_t2 1.0
 x233_v3_t2 teammin_t2 -1.0
 x233_v3_t2 slots_t2 -1.0
 x233_v3_t2 window_x233 1.0
 x233_v3_t2 bottleneck_x233 0.9457221830793807
 x234_v3_t2 obj 0.049264254743986526
 x234_v3_t2 one_v3 1.0
 x234_v3_t2 teammax_t2 1.0
 x234_v3_t2 teammin_t2 -1.0
 x234_v3_t2 slots_t2 -1.0
 x234_v3_t2 window_x234 1.0
 x234_v3_t2 bottleneck_x234 0.9457221830793807
 x235_v4_t2 obj 0.057609346726964356
 x235_v4_t2 one_v4 1.0
 x235_v4_t2 teammax_t2 1.0
 x235_v4_t2 teammin_t2 -1.0
 x235_v4_t2 slots_t2 -1.0
 x235_v4_t2 window_x235 1.0
 x235_v4_t2 bottleneck_x235 0.818215196957166
 x236_v4_t2 obj 0.057609346726964356
 x236_v4_t2 one_v4 1.0
 x236_v4_t2 teammax_t2 1.0
 x236_v4_t2 teammin_t2 -1.0
 x236_v4_t2 slots_t2 -1.0
 x236_v4_t2 window_x236 1.0
 x236_v4_t2 bottleneck_x236 0.818215196957166
 x237_v4_t2 obj 0.09387355673649553
 x237_v4_t2 one_v4 1.0
 x237_v4_t2 teammax_t2 1.0
 x237_v4_t2 teammin_t2 -1.0
 x237_v4_t2 slots_t2 -1.0
 x237_v4_t2 window_x237 1.0
 x237_v4_t2 bottleneck_x237 0.9237199168821492
 x238_v4_t2 obj 0.057609346726964356
 x238_v4_t2 one_v4 1.0
 x238_v4_t2 teammax_t2 1.0
 x238_v4_t2 teammin_t2 -1.0
 x238_v4_t2 slots_t2 -1.0
 x238_v4_t2 window_x238 1.0
 x238_v4_t2 bottleneck_x238 0.818215196957166
 x239_v4_t2 obj 0.057609346726964356
 x239_v4_t2 one_v4 1.0
 x239_v4_t2 teammax_t2 1.0
 x239_v4_t2 teammin_t2 -1.0
 x239_v4_t2 slots_t2 -1.0
 x239_v4_t2 window_x239 1.0
 x239_v4_t2 bottleneck_x239 0.818215196957166
 x240_v0_t3 obj 0.050276641062255725
 x240_v0_t3 one_v0 1.0
 x240_v0_t3 teammax_t3 1.0
 x240_v0_t3 teammin_t3 -1.0
 x240_v0_t3 slots_t3 -1.0
 x240_v0_t3 window_x240 1.0
 x240_v0_t3 bottleneck_x240 0.723088463116561
 x241_v0_t3 obj 0.050276641062255725
 x241_v0_t3 one_v0 1.0
 x241_v0_t3 teammax_t3 1.0
 x241_v0_t3 teammin_t3 -1.0
 x241_v0_t3 slots_t3 -1.0
 x241_v0_t3 window_x241 1.0
 x241_v0_t3 bottleneck_x241 0.723088463116561
 x242_v0_t3 obj 0.050276641062255725
 x242_v0_t3 one_v0 1.0
 x242_v0_t3 teammax_t3 1.0
 x242_v0_t3 teammin_t3 -1.0
 x242_v0_t3 slots_t3 -1.0
 x242_v0_t3 window_x242 1.0
 x242_v0_t3 bottleneck_x242 0.723088463116561
 x243_v0_t3 obj 0.050276641062255725
 x243_v0_t3 one_v0 1.0
 x243_v0_t3 teammax_t3 1.0
 x243_v0_t3 teammin_t3 -1.0
 x243_v0_t3 slots_t3 -1.0
 x243_v0_t3 window_x243 1.0
 x243_v0_t3 bottleneck_x243 0.723088463116561
 x244_v0_t3 obj 0.050276641062255725
 x244_v0_t3 one_v0 1.0
 x244_v0_t3 teammax_t3 1.0
 x244_v0_t3 teammin_t3 -1.0
 x244_v0_t3 slots_t3 -1.0
 x244_v0_t3 window_x244 1.0
 x244_v0_t3 bottleneck_x244 0.723088463116561
 x245_v1_t3 obj 0.29142025504102603
 x245_v1_t3 one_v1 1.0
 x245_v1_t3 teammax_t3 1.0
 x245_v1_t3 teammin_t3 -1.0
 x245_v1_t3 slots_t3 -1.0
 x245_v1_t3 window_x245 1.0
 x245_v1_t3 bottleneck_x245 1.0
 x246_v1_t3 obj 0.7345946142362019
 x246_v1_t3 one_v1 1.0
 x246_v1_t3 teammax_t3 1.0
 x246_v1_t3 teammin_t3 -1.0
 x246_v1_t3 slots_t3 -1.0
 x246_v1_t3 window_x246 1.0
 x246_v1_t3 bottleneck_x246 0.9667360351628422
 x247_v1_t3 obj 0.29142025504102603
 x247_v1_t3 one_v1 1.0
 x247_v1_t3 teammax_t3 1.0
 x247_v1_t3 teammin_t3 -1.0
 x247_v1_t3 slots_t3 -1.0
 x247_v1_t3 window_x247 1.0
 x247_v1_t3 bottleneck_x247 1.0
 x248_v1_t3 obj 0.7345946142362019
 x248_v1_t3 one_v1 1.0
 x248_v1_t3 teammax_t3 1.0
 x248_v1_t3 teammin_t3 -1.0
 x248_v1_t3 slots_t3 -1.0
 x248_v1_t3 window_x248 1.0
 x248_v1_t3 bottleneck_x248 0.9667360351628422
 x249_v1_t3 obj 0.7345946142362019
 x249_v1_t3 one_v1 1.0
 x249_v1_t3 teammax_t3 1.0
 x249_v1_t3 teammin_t3 -1.0
 x249_v1_t3 slots_t3 -1.0
 x249_v1_t3 window_x249 1.0
 x249_v1_t3 bottleneck_x249 0.9667360351628422
 x250_v2_t3 obj 0.058656022133046465
 x250_v2_t3 one_v2 1.0
 x250_v2_t3 teammax_t3 1.0
 x250_v2_t3 teammin_t3 -1.0
 x250_v2_t3 slots_t3 -1.0
 x250_v2_t3 window_x250 1.0
 x250_v2_t3 bottleneck_x250 0.551249019947808
 x251_v2_t3 obj 0.058656022133046465
 x251_v2_t3 one_v2 1.0
 x251_v2_t3 teammax_t3 1.0
 x251_v2_t3 teammin_t3 -1.0
 x251_v2_t3 slots_t3 -1.0
 x251_v2_t3 window_x251 1.0
 x251_v2_t3 bottleneck_x251 0.551249019947808
 x252_v2_t3 obj 0.06007982267692919
 x252_v2_t3 one_v2 1.0
 x252_v2_t3 teammax_t3 1.0
 x252_v2_t3 teammin_t3 -1.0
 x252_v2_t3 slots_t3 -1.0
 x252_v2_t3 window_x252 1.0
 x252_v2_t3 bottleneck_x252 0.6674313577743725
 x253_v2_t3 obj 0.08226021648935772
 x253_v2_t3 one_v2 1.0
 x253_v2_t3 teammax_t3 1.0
 x253_v2_t3 teammin_t3 -1.0
 x253_v2_t3 slots_t3 -1.0
 x253_v2_t3 window_x253 1.0
 x253_v2_t3 bottleneck_x253 0.6911356728046445
 x254_v2_t3 obj 0.058656022133046465
 x254_v2_t3 one_v2 1.0
 x254_v2_t3 teammax_t3 1.0
 x254_v2_t3 teammin_t3 -1.0
 x254_v2_t3 slots_t3 -1.0
 x254_v2_t3 window_x254 1.0
 x254_v2_t3 bottleneck_x254 0.551249019947808
 x255_v3_t3 obj 0.03984319766105411
 x255_v3_t3 one_v3 1.0
 x255_v3_t3 teammax_t3 1.0
 x255_v3_t3 teammin_t3 -1.0
 x255_v3_t3 slots_t3 -1.0
 x255_v3_t3 window_x255 1.0
 x255_v3_t3 bottleneck_x255 0.7091009827602553
 x256_v3_t3 obj 0.03984319766105411
 x256_v3_t3 one_v3 1.0
 x256_v3_t3 teammax_t3 1.0
 x256_v3_t3 teammin_t3 -1.0
 x256_v3_t3 slots_t3 -1.0
 x256_v3_t3 window_x256 1.0
 x256_v3_t3 bottleneck_x256 0.7091009827602553
 x257_v3_t3 obj 0.03984319766105411
 x257_v3_t3 one_v3 1.0
 x257_v3_t3 teammax_t3 1.0
 x257_v3_t3 teammin_t3 -1.0
 x257_v3_t3 slots_t3 -1.0
 x257_v3_t3 window_x257 1.0
 x257_v3_t3 bottleneck_x257 0.7091009827602553
 x258_v3_t3 obj 0.03984319766105411
 x258_v3_t3 one_v3 1.0
 x258_v3_t3 teammax_t3 1.0
 x258_v3_t3 teammin_t3 -1.0
 x258_v3_t3 slots_t3 -1.0
 x258_v3_t3 window_x258 1.0
 x258_v3_t3 bottleneck_x258 0.7091009827602553
 x259_v3_t3 obj 0.03984319766105411
 x259_v3_t3 one_v3 1.0
 x259_v3_t3 teammax_t3 1.0
 x259_v3_t3 teammin_t3 -1.0
 x259_v3_t3 slots_t3 -1.0
 x259_v3_t3 window_x259 1.0
 x259_v3_t3 bottleneck_x259 0.7091009827602553
 x260_v4_t3 obj 0.045202920727656866
 x260_v4_t3 one_v4 1.0
 x260_v4_t3 teammax_t3 1.0
 x260_v4_t3 teammin_t3 -1.0
 x260_v4_t3 slots_t3 -1.0
 x260_v4_t3 window_x260 1.0
 x260_v4_t3 bottleneck_x260 0.5822017194611343
 x261_v4_t3 obj 0.059253848261009774
 x261_v4_t3 one_v4 1.0
 x261_v4_t3 teammax_t3 1.0
 x261_v4_t3 teammin_t3 -1.0
 x261_v4_t3 slots_t3 -1.0
 x261_v4_t3 window_x261 1.0
 x261_v4_t3 bottleneck_x261 0.6552916140776969
 x262_v4_t3 obj 0.045202920727656866
 x262_v4_t3 one_v4 1.0
 x262_v4_t3 teammax_t3 1.0
 x262_v4_t3 teammin_t3 -1.0
 x262_v4_t3 slots_t3 -1.0
 x262_v4_t3 window_x262 1.0
 x262_v4_t3 bottleneck_x262 0.5822017194611343
 x263_v4_t3 obj 0.045202920727656866
 x263_v4_t3 one_v4 1.0
 x263_v4_t3 teammax_t3 1.0
 x263_v4_t3 teammin_t3 -1.0
 x263_v4_t3 slots_t3 -1.0
 x263_v4_t3 window_x263 1.0
 x263_v4_t3 bottleneck_x263 0.5822017194611343
 x264_v4_t3 obj 0.08716701491382099
 x264_v4_t3 one_v4 1.0
 x264_v4_t3 teammax_t3 1.0
 x264_v4_t3 teammin_t3 -1.0
 x264_v4_t3 slots_t3 -1.0
 x264_v4_t3 window_x264 1.0
 x264_v4_t3 bottleneck_x264 0.6886295281108756
 y0 obj -1.4285714285714286
 y0 teammax_t0 -5.0
 y0 teammin_t0 2.0
 y0 tot_t0 -1.0
 y1 obj -2.857142857142857
 y1 teammax_t1 -4.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.857142857142857
 y2 teammax_t2 -5.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.857142857142857
 y3 teammax_t3 -2.0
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
 tot_t0_0 window_x37 -1.0
 tot_t0_0 window_x38 -1.0
 tot_t0_0 window_x39 -1.0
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
 tot_t0_0 window_x186 -1.0
 tot_t0_0 window_x187 -1.0
 tot_t0_0 window_x188 -1.0
 tot_t0_0 window_x189 -1.0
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
 tot_t1_0 window_x78 -1.0
 tot_t1_0 window_x79 -1.0
 tot_t1_0 window_x80 -1.0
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
 tot_t2_0 window_x117 -1.0
 tot_t2_0 window_x118 -1.0
 tot_t2_0 window_x119 -1.0
 tot_t2_0 window_x120 -1.0
 tot_t2_0 window_x121 -1.0
 tot_t2_0 window_x122 -1.0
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
 z_t3_1 obj -1.0
 z_t3_1 slots_t3 1.0
 z_t3_2 obj -0.5
 z_t3_2 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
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
 tot_t3_0 window_x151 -1.0
 tot_t3_0 window_x152 -1.0
 tot_t3_0 window_x153 -1.0
 tot_t3_0 window_x154 -1.0
 tot_t3_0 window_x155 -1.0
 tot_t3_0 window_x156 -1.0
 tot_t3_0 window_x157 -1.0
 tot_t3_0 window_x158 -1.0
 tot_t3_0 window_x159 -1.0
 tot_t3_0 window_x160 -1.0
 tot_t3_0 window_x161 -1.0
 tot_t3_0 window_x162 -1.0
 tot_t3_0 window_x163 -1.0
 tot_t3_0 window_x164 -1.0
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
 tot_t3_0 window_x251 -1.0
 tot_t3_0 window_x252 -1.0
 tot_t3_0 window_x253 -1.0
 tot_t3_0 window_x254 -1.0
 tot_t3_0 window_x255 -1.0
 tot_t3_0 window_x256 -1.0
 tot_t3_0 window_x257 -1.0
 tot_t3_0 window_x258 -1.0
 tot_t3_0 window_x259 -1.0
 tot_t3_0 window_x260 -1.0
 tot_t3_0 window_x261 -1.0
 tot_t3_0 window_x262 -1.0
 tot_t3_0 window_x263 -1.0
 tot_t3_0 window_x264 -1.0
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
 bottleneck bottleneck_x207 -1.0
 bottleneck bottleneck_x208 -1.0
 bottleneck bottleneck_x209 -1.0
 bottleneck bottleneck_x210 -1.0
 bottleneck bottleneck_x211 -1.0
 bottleneck bottleneck_x212 -1.0
 bottleneck bottleneck_x213 -1.0
 bottleneck bottleneck_x214 -1.0
 bottleneck bottleneck_x215 -1.0
 bottleneck bottleneck_x216 -1.0
 bottleneck bottleneck_x217 -1.0
 bottleneck bottleneck_x218 -1.0
 bottleneck bottleneck_x219 -1.0
 bottleneck bottleneck_x220 -1.0
 bottleneck bottleneck_x221 -1.0
 bottleneck bottleneck_x222 -1.0
 bottleneck bottleneck_x223 -1.0
 bottleneck bottleneck_x224 -1.0
 bottleneck bottleneck_x225 -1.0
 bottleneck bottleneck_x226 -1.0
 bottleneck bottleneck_x227 -1.0
 bottleneck bottleneck_x228 -1.0
 bottleneck bottleneck_x229 -1.0
 bottleneck bottleneck_x230 -1.0
 bottleneck bottleneck_x231 -1.0
 bottleneck bottleneck_x232 -1.0
 bottleneck bottleneck_x233 -1.0
 bottleneck bottleneck_x234 -1.0
 bottleneck bottleneck_x235 -1.0
 bottleneck bottleneck_x236 -1.0
 bottleneck bottleneck_x237 -1.0
 bottleneck bottleneck_x238 -1.0
 bottleneck bottleneck_x239 -1.0
 bottleneck bottleneck_x240 -1.0
 bottleneck bottleneck_x241 -1.0
 bottleneck bottleneck_x242 -1.0
 bottleneck bottleneck_x243 -1.0
 bottleneck bottleneck_x244 -1.0
 bottleneck bottleneck_x245 -1.0
 bottleneck bottleneck_x246 -1.0
 bottleneck bottleneck_x247 -1.0
 bottleneck bottleneck_x248 -1.0
 bottleneck bottleneck_x249 -1.0
 bottleneck bottleneck_x250 -1.0
 bottleneck bottleneck_x251 -1.0
 bottleneck bottleneck_x252 -1.0
 bottleneck bottleneck_x253 -1.0
 bottleneck bottleneck_x254 -1.0
 bottleneck bottleneck_x255 -1.0
 bottleneck bottleneck_x256 -1.0
 bottleneck bottleneck_x257 -1.0
 bottleneck bottleneck_x258 -1.0
 bottleneck bottleneck_x259 -1.0
 bottleneck bottleneck_x260 -1.0
 bottleneck bottleneck_x261 -1.0
 bottleneck bottleneck_x262 -1.0
 bottleneck bottleneck_x263 -1.0
 bottleneck bottleneck_x264 -1.0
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
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v3_t0
 BV bnd x25_v3_t0
 BV bnd x26_v3_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v4_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v0_t1
 BV bnd x45_v0_t1
 BV bnd x46_v0_t1
 BV bnd x47_v0_t1
 BV bnd x48_v0_t1
 BV bnd x49_v0_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v1_t1
 BV bnd x53_v1_t1
 BV bnd x54_v1_t1
 BV bnd x55_v1_t1
 BV bnd x56_v1_t1
 BV bnd x57_v1_t1
 BV bnd x58_v2_t1
 BV bnd x59_v2_t1
 BV bnd x60_v2_t1
 BV bnd x61_v2_t1
 BV bnd x62_v2_t1
 BV bnd x63_v2_t1
 BV bnd x64_v2_t1
 BV bnd x65_v3_t1
 BV bnd x66_v3_t1
 BV bnd x67_v3_t1
 BV bnd x68_v3_t1
 BV bnd x69_v3_t1
 BV bnd x70_v3_t1
 BV bnd x71_v3_t1
 BV bnd x72_v3_t1
 BV bnd x73_v4_t1
 BV bnd x74_v4_t1
 BV bnd x75_v4_t1
 BV bnd x76_v4_t1
 BV bnd x77_v4_t1
 BV bnd x78_v4_t1
 BV bnd x79_v4_t1
 BV bnd x80_v4_t1
 BV bnd x81_v0_t2
 BV bnd x82_v0_t2
 BV bnd x83_v0_t2
 BV bnd x84_v0_t2
 BV bnd x85_v0_t2
 BV bnd x86_v0_t2
 BV bnd x87_v0_t2
 BV bnd x88_v0_t2
 BV bnd x89_v0_t2
 BV bnd x90_v0_t2
 BV bnd x91_v1_t2
 BV bnd x92_v1_t2
 BV bnd x93_v1_t2
 BV bnd x94_v1_t2
 BV bnd x95_v1_t2
 BV bnd x96_v1_t2
 BV bnd x97_v1_t2
 BV bnd x98_v1_t2
 BV bnd x99_v2_t2
 BV bnd x100_v2_t2
 BV bnd x101_v2_t2
 BV bnd x102_v2_t2
 BV bnd x103_v2_t2
 BV bnd x104_v2_t2
 BV bnd x105_v2_t2
 BV bnd x106_v2_t2
 BV bnd x107_v3_t2
 BV bnd x108_v3_t2
 BV bnd x109_v3_t2
 BV bnd x110_v3_t2
 BV bnd x111_v3_t2
 BV bnd x112_v3_t2
 BV bnd x113_v3_t2
 BV bnd x114_v3_t2
 BV bnd x115_v4_t2
 BV bnd x116_v4_t2
 BV bnd x117_v4_t2
 BV bnd x118_v4_t2
 BV bnd x119_v4_t2
 BV bnd x120_v4_t2
 BV bnd x121_v4_t2
 BV bnd x122_v4_t2
 BV bnd x123_v0_t3
 BV bnd x124_v0_t3
 BV bnd x125_v0_t3
 BV bnd x126_v0_t3
 BV bnd x127_v0_t3
 BV bnd x128_v0_t3
 BV bnd x129_v0_t3
 BV bnd x130_v0_t3
 BV bnd x131_v0_t3
 BV bnd x132_v0_t3
 BV bnd x133_v1_t3
 BV bnd x134_v1_t3
 BV bnd x135_v1_t3
 BV bnd x136_v1_t3
 BV bnd x137_v1_t3
 BV bnd x138_v1_t3
 BV bnd x139_v1_t3
 BV bnd x140_v1_t3
 BV bnd x141_v1_t3
 BV bnd x142_v2_t3
 BV bnd x143_v2_t3
 BV bnd x144_v2_t3
 BV bnd x145_v2_t3
 BV bnd x146_v2_t3
 BV bnd x147_v2_t3
 BV bnd x148_v2_t3
 BV bnd x149_v3_t3
 BV bnd x150_v3_t3
 BV bnd x151_v3_t3
 BV bnd x152_v3_t3
 BV bnd x153_v3_t3
 BV bnd x154_v3_t3
 BV bnd x155_v3_t3
 BV bnd x156_v3_t3
 BV bnd x157_v4_t3
 BV bnd x158_v4_t3
 BV bnd x159_v4_t3
 BV bnd x160_v4_t3
 BV bnd x161_v4_t3
 BV bnd x162_v4_t3
 BV bnd x163_v4_t3
 BV bnd x164_v4_t3
 BV bnd x165_v0_t0
 BV bnd x166_v0_t0
 BV bnd x167_v0_t0
 BV bnd x168_v0_t0
 BV bnd x169_v0_t0
 BV bnd x170_v1_t0
 BV bnd x171_v1_t0
 BV bnd x172_v1_t0
 BV bnd x173_v1_t0
 BV bnd x174_v1_t0
 BV bnd x175_v2_t0
 BV bnd x176_v2_t0
 BV bnd x177_v2_t0
 BV bnd x178_v2_t0
 BV bnd x179_v2_t0
 BV bnd x180_v3_t0
 BV bnd x181_v3_t0
 BV bnd x182_v3_t0
 BV bnd x183_v3_t0
 BV bnd x184_v3_t0
 BV bnd x185_v4_t0
 BV bnd x186_v4_t0
 BV bnd x187_v4_t0
 BV bnd x188_v4_t0
 BV bnd x189_v4_t0
 BV bnd x190_v0_t1
 BV bnd x191_v0_t1
 BV bnd x192_v0_t1
 BV bnd x193_v0_t1
 BV bnd x194_v0_t1
 BV bnd x195_v1_t1
 BV bnd x196_v1_t1
 BV bnd x197_v1_t1
 BV bnd x198_v1_t1
 BV bnd x199_v1_t1
 BV bnd x200_v2_t1
 BV bnd x201_v2_t1
 BV bnd x202_v2_t1
 BV bnd x203_v2_t1
 BV bnd x204_v2_t1
 BV bnd x205_v3_t1
 BV bnd x206_v3_t1
 BV bnd x207_v3_t1
 BV bnd x208_v3_t1
 BV bnd x209_v3_t1
 BV bnd x210_v4_t1
 BV bnd x211_v4_t1
 BV bnd x212_v4_t1
 BV bnd x213_v4_t1
 BV bnd x214_v4_t1
 BV bnd x215_v0_t2
 BV bnd x216_v0_t2
 BV bnd x217_v0_t2
 BV bnd x218_v0_t2
 BV bnd x219_v0_t2
 BV bnd x220_v1_t2
 BV bnd x221_v1_t2
 BV bnd x222_v1_t2
 BV bnd x223_v1_t2
 BV bnd x224_v1_t2
 BV bnd x225_v2_t2
 BV bnd x226_v2_t2
 BV bnd x227_v2_t2
 BV bnd x228_v2_t2
 BV bnd x229_v2_t2
 BV bnd x230_v3_t2
 BV bnd x231_v3_t2
 BV bnd x232_v3_t2
 BV bnd x233_v3_t2
 BV bnd x234_v3_t2
 BV bnd x235_v4_t2
 BV bnd x236_v4_t2
 BV bnd x237_v4_t2
 BV bnd x238_v4_t2
 BV bnd x239_v4_t2
 BV bnd x240_v0_t3
 BV bnd x241_v0_t3
 BV bnd x242_v0_t3
 BV bnd x243_v0_t3
 BV bnd x244_v0_t3
 BV bnd x245_v1_t3
 BV bnd x246_v1_t3
 BV bnd x247_v1_t3
 BV bnd x248_v1_t3
 BV bnd x249_v1_t3
 BV bnd x250_v2_t3
 BV bnd x251_v2_t3
 BV bnd x252_v2_t3
 BV bnd x253_v2_t3
 BV bnd x254_v2_t3
 BV bnd x255_v3_t3
 BV bnd x256_v3_t3
 BV bnd x257_v3_t3
 BV bnd x258_v3_t3
 BV bnd x259_v3_t3
 BV bnd x260_v4_t3
 BV bnd x261_v4_t3
 BV bnd x262_v4_t3
 BV bnd x263_v4_t3
 BV bnd x264_v4_t3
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
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 UP bnd z_t2_5 1.0
 BV bnd tot_t2_0
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 BV bnd tot_t3_0
ENDATA
