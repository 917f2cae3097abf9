NAME cluttered-32-minmax-arrival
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
 L window_x186
 L window_x187
 L window_x188
 L window_x189
 L window_x190
 L window_x191
 L window_x192
 L window_x193
 L window_x194
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x226
 L window_x227
 L window_x228
 L window_x229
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
 L window_x283
 L window_x284
 L window_x285
 L window_x286
 L window_x287
 L window_x288
 L window_x289
 L window_x290
 L window_x291
 L window_x292
 L window_x293
 L window_x294
 L window_x295
 L window_x296
 L window_x297
 L window_x298
 L window_x299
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
 L bottleneck_x265
 L bottleneck_x266
 L bottleneck_x267
 L bottleneck_x268
 L bottleneck_x269
 L bottleneck_x270
 L bottleneck_x271
 L bottleneck_x272
 L bottleneck_x273
 L bottleneck_x274
 L bottleneck_x275
 L bottleneck_x276
 L bottleneck_x277
 L bottleneck_x278
 L bottleneck_x279
 L bottleneck_x280
 L bottleneck_x281
 L bottleneck_x282
 L bottleneck_x283
 L bottleneck_x284
 L bottleneck_x285
 L bottleneck_x286
 L bottleneck_x287
 L bottleneck_x288
 L bottleneck_x289
 L bottleneck_x290
 L bottleneck_x291
 L bottleneck_x292
 L bottleneck_x293
 L bottleneck_x294
 L bottleneck_x295
 L bottleneck_x296
 L bottleneck_x297
 L bottleneck_x298
 L bottleneck_x299
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.5623057596910649
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.7572238028865115
 x1_v0_t0 obj 0.7111582549797343
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.6089754549938511
 x2_v0_t0 obj 0.5505911062395528
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.7674273264147405
 x3_v0_t0 obj 0.9381078018500342
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.7585591254442922
 x4_v0_t0 obj 0.5644963661316883
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.7867339898572681
 x5_v1_t0 obj 0.1748341012979544
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x5_v1_t0 bottleneck_x5 0.6272152505754346
 x6_v1_t0 obj 0.1801633270231462
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.6395559988423699
 x7_v1_t0 obj 0.1722981046044295
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.630510594444313
 x8_v1_t0 obj 0.17185925261393917
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.6505617215110382
 x9_v1_t0 obj 0.20911726671528208
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.7024825514780207
 x10_v1_t0 obj 0.18554102786714885
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.6538469147661553
 x11_v2_t0 obj 0.3505152233852608
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x11_v2_t0 bottleneck_x11 0.7407003598525874
 x12_v2_t0 obj 0.3933542665154334
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x12_v2_t0 bottleneck_x12 0.5670074248333055
 x13_v2_t0 obj 0.35073563732052815
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x13_v2_t0 bottleneck_x13 0.7537346753794807
 x14_v2_t0 obj 0.5607804411495448
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.7559620627861946
 x15_v3_t0 obj 0.30660087861432606
 x15_v3_t0 one_v3 1.0
 x15_v3_t0 teammax_t0 1.0
 x15_v3_t0 teammin_t0 -1.0
 x15_v3_t0 slots_t0 -1.0
 x15_v3_t0 window_x15 1.0
 x15_v3_t0 bottleneck_x15 0.5408240108313153
 x16_v3_t0 obj 0.338661690524651
 x16_v3_t0 one_v3 1.0
 x16_v3_t0 teammax_t0 1.0
 x16_v3_t0 teammin_t0 -1.0
 x16_v3_t0 slots_t0 -1.0
 x16_v3_t0 window_x16 1.0
 x16_v3_t0 bottleneck_x16 0.4180024198695667
 x17_v3_t0 obj 0.6416143085171319
 x17_v3_t0 one_v3 1.0
 x17_v3_t0 teammax_t0 1.0
 x17_v3_t0 teammin_t0 -1.0
 x17_v3_t0 slots_t0 -1.0
 x17_v3_t0 window_x17 1.0
 x17_v3_t0 bottleneck_x17 0.5006356316137275
 x18_v4_t0 obj 0.17228535383663035
 x18_v4_t0 one_v4 1.0
 x18_v4_t0 teammax_t0 1.0
 x18_v4_t0 teammin_t0 -1.0
 x18_v4_t0 slots_t0 -1.0
 x18_v4_t0 window_x18 1.0
 x18_v4_t0 bottleneck_x18 0.6028200261485502
 x19_v4_t0 obj 0.18948561501644476
 x19_v4_t0 one_v4 1.0
 x19_v4_t0 teammax_t0 1.0
 x19_v4_t0 teammin_t0 -1.0
 x19_v4_t0 slots_t0 -1.0
 x19_v4_t0 window_x19 1.0
 x19_v4_t0 bottleneck_x19 0.5873901984837071
 x20_v4_t0 obj 0.20394351135742195
 x20_v4_t0 one_v4 1.0
 x20_v4_t0 teammax_t0 1.0
 x20_v4_t0 teammin_t0 -1.0
 x20_v4_t0 slots_t0 -1.0
 x20_v4_t0 window_x20 1.0
 x20_v4_t0 bottleneck_x20 0.6152618643985329
 x21_v4_t0 obj 0.18782127561059053
 x21_v4_t0 one_v4 1.0
 x21_v4_t0 teammax_t0 1.0
 x21_v4_t0 teammin_t0 -1.0
 x21_v4_t0 slots_t0 -1.0
 x21_v4_t0 window_x21 1.0
 x21_v4_t0 bottleneck_x21 0.6030325006567754
 x22_v4_t0 obj 0.168626336209312
 x22_v4_t0 one_v4 1.0
 x22_v4_t0 teammax_t0 1.0
 x22_v4_t0 teammin_t0 -1.0
 x22_v4_t0 slots_t0 -1.0
 x22_v4_t0 window_x22 1.0
 x22_v4_t0 bottleneck_x22 0.6259823155235398
 x23_v4_t0 obj 0.1678671941642712
 x23_v4_t0 one_v4 1.0
 x23_v4_t0 teammax_t0 1.0
 x23_v4_t0 teammin_t0 -1.0
 x23_v4_t0 slots_t0 -1.0
 x23_v4_t0 window_x23 1.0
 x23_v4_t0 bottleneck_x23 0.6584007167742694
 x24_v5_t0 obj 0.1974707729452418
 x24_v5_t0 one_v5 1.0
 x24_v5_t0 teammax_t0 1.0
 x24_v5_t0 teammin_t0 -1.0
 x24_v5_t0 slots_t0 -1.0
 x24_v5_t0 window_x24 1.0
 x24_v5_t0 bottleneck_x24 0.6505577424548972
 x25_v5_t0 obj 0.21961147149175447
 x25_v5_t0 one_v5 1.0
 x25_v5_t0 teammax_t0 1.0
 x25_v5_t0 teammin_t0 -1.0
 x25_v5_t0 slots_t0 -1.0
 x25_v5_t0 window_x25 1.0
 x25_v5_t0 bottleneck_x25 0.6314159171507878
 x26_v5_t0 obj 0.21909227022637004
 x26_v5_t0 one_v5 1.0
 x26_v5_t0 teammax_t0 1.0
 x26_v5_t0 teammin_t0 -1.0
 x26_v5_t0 slots_t0 -1.0
 x26_v5_t0 window_x26 1.0
 x26_v5_t0 bottleneck_x26 0.6535159060452588
 x27_v5_t0 obj 0.20288559977898413
 x27_v5_t0 one_v5 1.0
 x27_v5_t0 teammax_t0 1.0
 x27_v5_t0 teammin_t0 -1.0
 x27_v5_t0 slots_t0 -1.0
 x27_v5_t0 window_x27 1.0
 x27_v5_t0 bottleneck_x27 0.6467452926691114
 x28_v5_t0 obj 0.19420481842653342
 x28_v5_t0 one_v5 1.0
 x28_v5_t0 teammax_t0 1.0
 x28_v5_t0 teammin_t0 -1.0
 x28_v5_t0 slots_t0 -1.0
 x28_v5_t0 window_x28 1.0
 x28_v5_t0 bottleneck_x28 0.6678281678037797
 x29_v5_t0 obj 0.1933623038214481
 x29_v5_t0 one_v5 1.0
 x29_v5_t0 teammax_t0 1.0
 x29_v5_t0 teammin_t0 -1.0
 x29_v5_t0 slots_t0 -1.0
 x29_v5_t0 window_x29 1.0
 x29_v5_t0 bottleneck_x29 0.6820593693685789
 x30_v5_t0 obj 0.19402996807738226
 x30_v5_t0 one_v5 1.0
 x30_v5_t0 teammax_t0 1.0
 x30_v5_t0 teammin_t0 -1.0
 x30_v5_t0 slots_t0 -1.0
 x30_v5_t0 window_x30 1.0
 x30_v5_t0 bottleneck_x30 0.70089850820714
 x31_v5_t0 obj 0.1934164143278552
 x31_v5_t0 one_v5 1.0
 x31_v5_t0 teammax_t0 1.0
 x31_v5_t0 teammin_t0 -1.0
 x31_v5_t0 slots_t0 -1.0
 x31_v5_t0 window_x31 1.0
 x31_v5_t0 bottleneck_x31 0.7405190047616154
 x32_v6_t0 obj 0.3403334528068793
 x32_v6_t0 one_v6 1.0
 x32_v6_t0 teammax_t0 1.0
 x32_v6_t0 teammin_t0 -1.0
 x32_v6_t0 slots_t0 -1.0
 x32_v6_t0 window_x32 1.0
 x32_v6_t0 bottleneck_x32 0.6226162034280222
 x33_v6_t0 obj 0.9709982879418604
 x33_v6_t0 one_v6 1.0
 x33_v6_t0 teammax_t0 1.0
 x33_v6_t0 teammin_t0 -1.0
 x33_v6_t0 slots_t0 -1.0
 x33_v6_t0 window_x33 1.0
 x33_v6_t0 bottleneck_x33 0.5090510065276559
 x34_v6_t0 obj 0.3347815589585832
 x34_v6_t0 one_v6 1.0
 x34_v6_t0 teammax_t0 1.0
 x34_v6_t0 teammin_t0 -1.0
 x34_v6_t0 slots_t0 -1.0
 x34_v6_t0 window_x34 1.0
 x34_v6_t0 bottleneck_x34 0.6650619619378583
 x35_v6_t0 obj 0.3355617699191695
 x35_v6_t0 one_v6 1.0
 x35_v6_t0 teammax_t0 1.0
 x35_v6_t0 teammin_t0 -1.0
 x35_v6_t0 slots_t0 -1.0
 x35_v6_t0 window_x35 1.0
 x35_v6_t0 bottleneck_x35 0.6403765834811331
 x36_v6_t0 obj 0.3362894706532242
 x36_v6_t0 one_v6 1.0
 x36_v6_t0 teammax_t0 1.0
 x36_v6_t0 teammin_t0 -1.0
 x36_v6_t0 slots_t0 -1.0
 x36_v6_t0 window_x36 1.0
 x36_v6_t0 bottleneck_x36 0.6297188280011515
 x37_v6_t0 obj 0.34510409979301093
 x37_v6_t0 one_v6 1.0
 x37_v6_t0 teammax_t0 1.0
 x37_v6_t0 teammin_t0 -1.0
 x37_v6_t0 slots_t0 -1.0
 x37_v6_t0 window_x37 1.0
 x37_v6_t0 bottleneck_x37 0.6203339331214563
 x38_v6_t0 obj 0.3547592592593297
 x38_v6_t0 one_v6 1.0
 x38_v6_t0 teammax_t0 1.0
 x38_v6_t0 teammin_t0 -1.0
 x38_v6_t0 slots_t0 -1.0
 x38_v6_t0 window_x38 1.0
 x38_v6_t0 bottleneck_x38 0.6222147377176368
 x39_v6_t0 obj 0.3706853675095101
 x39_v6_t0 one_v6 1.0
 x39_v6_t0 teammax_t0 1.0
 x39_v6_t0 teammin_t0 -1.0
 x39_v6_t0 slots_t0 -1.0
 x39_v6_t0 window_x39 1.0
 x39_v6_t0 bottleneck_x39 0.628087842135344
 x40_v6_t0 obj 0.42148148106149447
 x40_v6_t0 one_v6 1.0
 x40_v6_t0 teammax_t0 1.0
 x40_v6_t0 teammin_t0 -1.0
 x40_v6_t0 slots_t0 -1.0
 x40_v6_t0 window_x40 1.0
 x40_v6_t0 bottleneck_x40 0.6418967914046725
 x41_v0_t1 obj 0.6033622849849573
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.5621012204305713
 x42_v0_t1 obj 0.5242890891303527
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.5736110169940584
 x43_v0_t1 obj 0.5833780789954321
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x43_v0_t1 bottleneck_x43 0.5763734176603785
 x44_v0_t1 obj 0.9835084553653409
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x44_v0_t1 bottleneck_x44 0.567667623382263
 x45_v0_t1 obj 0.4781279912798531
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x45_v0_t1 bottleneck_x45 0.7299751713458457
 x46_v1_t1 obj 0.1446160634175585
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x46_v1_t1 bottleneck_x46 0.582106471587954
 x47_v1_t1 obj 0.15864647026079406
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x47_v1_t1 bottleneck_x47 0.5641281336225915
 x48_v1_t1 obj 0.15053178057998046
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x48_v1_t1 bottleneck_x48 0.591042460588079
 x49_v1_t1 obj 0.14236945233232234
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x49_v1_t1 bottleneck_x49 0.5921499861055532
 x50_v1_t1 obj 0.1412838599505976
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x50_v1_t1 bottleneck_x50 0.6200767310641904
 x51_v1_t1 obj 0.17762123769560603
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x51_v1_t1 bottleneck_x51 0.6463761915607292
 x52_v1_t1 obj 0.15597819489649425
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x52_v1_t1 bottleneck_x52 0.602874914570388
 x53_v2_t1 obj 0.2770120958072508
 x53_v2_t1 one_v2 1.0
 x53_v2_t1 teammax_t1 1.0
 x53_v2_t1 teammin_t1 -1.0
 x53_v2_t1 slots_t1 -1.0
 x53_v2_t1 window_x53 1.0
 x53_v2_t1 bottleneck_x53 0.49552470946058325
 x54_v2_t1 obj 0.2687435085035094
 x54_v2_t1 one_v2 1.0
 x54_v2_t1 teammax_t1 1.0
 x54_v2_t1 teammin_t1 -1.0
 x54_v2_t1 slots_t1 -1.0
 x54_v2_t1 window_x54 1.0
 x54_v2_t1 bottleneck_x54 0.47591335602771606
 x55_v2_t1 obj 0.27823300592607253
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x55_v2_t1 bottleneck_x55 0.4987219963147367
 x56_v2_t1 obj 0.49197124077050286
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x56_v2_t1 bottleneck_x56 0.5220475906182029
 x57_v3_t1 obj 0.2517769862316342
 x57_v3_t1 one_v3 1.0
 x57_v3_t1 teammax_t1 1.0
 x57_v3_t1 teammin_t1 -1.0
 x57_v3_t1 slots_t1 -1.0
 x57_v3_t1 window_x57 1.0
 x57_v3_t1 bottleneck_x57 0.3712132587187106
 x58_v3_t1 obj 0.24589869172727444
 x58_v3_t1 one_v3 1.0
 x58_v3_t1 teammax_t1 1.0
 x58_v3_t1 teammin_t1 -1.0
 x58_v3_t1 slots_t1 -1.0
 x58_v3_t1 window_x58 1.0
 x58_v3_t1 bottleneck_x58 0.35595827175511285
 x59_v3_t1 obj 0.48007094867854705
 x59_v3_t1 one_v3 1.0
 x59_v3_t1 teammax_t1 1.0
 x59_v3_t1 teammin_t1 -1.0
 x59_v3_t1 slots_t1 -1.0
 x59_v3_t1 window_x59 1.0
 x59_v3_t1 bottleneck_x59 0.4231384996691042
 x60_v4_t1 obj 0.14407126864058942
 x60_v4_t1 one_v4 1.0
 x60_v4_t1 teammax_t1 1.0
 x60_v4_t1 teammin_t1 -1.0
 x60_v4_t1 slots_t1 -1.0
 x60_v4_t1 window_x60 1.0
 x60_v4_t1 bottleneck_x60 0.5578349391225296
 x61_v4_t1 obj 0.16851113009269877
 x61_v4_t1 one_v4 1.0
 x61_v4_t1 teammax_t1 1.0
 x61_v4_t1 teammin_t1 -1.0
 x61_v4_t1 slots_t1 -1.0
 x61_v4_t1 window_x61 1.0
 x61_v4_t1 bottleneck_x61 0.5244480891475625
 x62_v4_t1 obj 0.17436493107534698
 x62_v4_t1 one_v4 1.0
 x62_v4_t1 teammax_t1 1.0
 x62_v4_t1 teammin_t1 -1.0
 x62_v4_t1 slots_t1 -1.0
 x62_v4_t1 window_x62 1.0
 x62_v4_t1 bottleneck_x62 0.5623647379370289
 x63_v4_t1 obj 0.15868514721618449
 x63_v4_t1 one_v4 1.0
 x63_v4_t1 teammax_t1 1.0
 x63_v4_t1 teammin_t1 -1.0
 x63_v4_t1 slots_t1 -1.0
 x63_v4_t1 window_x63 1.0
 x63_v4_t1 bottleneck_x63 0.55367346097179
 x64_v4_t1 obj 0.140247624233849
 x64_v4_t1 one_v4 1.0
 x64_v4_t1 teammax_t1 1.0
 x64_v4_t1 teammin_t1 -1.0
 x64_v4_t1 slots_t1 -1.0
 x64_v4_t1 window_x64 1.0
 x64_v4_t1 bottleneck_x64 0.5868728237916097
 x65_v4_t1 obj 0.13934980122657095
 x65_v4_t1 one_v4 1.0
 x65_v4_t1 teammax_t1 1.0
 x65_v4_t1 teammin_t1 -1.0
 x65_v4_t1 slots_t1 -1.0
 x65_v4_t1 window_x65 1.0
 x65_v4_t1 bottleneck_x65 0.6234066889357067
 x66_v5_t1 obj 0.16524291635745214
 x66_v5_t1 one_v5 1.0
 x66_v5_t1 teammax_t1 1.0
 x66_v5_t1 teammin_t1 -1.0
 x66_v5_t1 slots_t1 -1.0
 x66_v5_t1 window_x66 1.0
 x66_v5_t1 bottleneck_x66 0.6013567192315815
 x67_v5_t1 obj 0.1942431395355757
 x67_v5_t1 one_v5 1.0
 x67_v5_t1 teammax_t1 1.0
 x67_v5_t1 teammin_t1 -1.0
 x67_v5_t1 slots_t1 -1.0
 x67_v5_t1 window_x67 1.0
 x67_v5_t1 bottleneck_x67 0.5626167044221463
 x68_v5_t1 obj 0.1865879094231906
 x68_v5_t1 one_v5 1.0
 x68_v5_t1 teammax_t1 1.0
 x68_v5_t1 teammin_t1 -1.0
 x68_v5_t1 slots_t1 -1.0
 x68_v5_t1 window_x68 1.0
 x68_v5_t1 bottleneck_x68 0.597766793857001
 x69_v5_t1 obj 0.16185171353194577
 x69_v5_t1 one_v5 1.0
 x69_v5_t1 teammax_t1 1.0
 x69_v5_t1 teammin_t1 -1.0
 x69_v5_t1 slots_t1 -1.0
 x69_v5_t1 window_x69 1.0
 x69_v5_t1 bottleneck_x69 0.6229573251500402
 x70_v5_t1 obj 0.16109117396636047
 x70_v5_t1 one_v5 1.0
 x70_v5_t1 teammax_t1 1.0
 x70_v5_t1 teammin_t1 -1.0
 x70_v5_t1 slots_t1 -1.0
 x70_v5_t1 window_x70 1.0
 x70_v5_t1 bottleneck_x70 0.639169786933308
 x71_v5_t1 obj 0.1607555485385059
 x71_v5_t1 one_v5 1.0
 x71_v5_t1 teammax_t1 1.0
 x71_v5_t1 teammin_t1 -1.0
 x71_v5_t1 slots_t1 -1.0
 x71_v5_t1 window_x71 1.0
 x71_v5_t1 bottleneck_x71 0.6620372157434384
 x72_v5_t1 obj 0.16124672543589608
 x72_v5_t1 one_v5 1.0
 x72_v5_t1 teammax_t1 1.0
 x72_v5_t1 teammin_t1 -1.0
 x72_v5_t1 slots_t1 -1.0
 x72_v5_t1 window_x72 1.0
 x72_v5_t1 bottleneck_x72 0.7032258911224679
 x73_v6_t1 obj 0.2540622460348836
 x73_v6_t1 one_v6 1.0
 x73_v6_t1 teammax_t1 1.0
 x73_v6_t1 teammin_t1 -1.0
 x73_v6_t1 slots_t1 -1.0
 x73_v6_t1 window_x73 1.0
 x73_v6_t1 bottleneck_x73 0.5541266017345243
 x74_v6_t1 obj 0.847367399724155
 x74_v6_t1 one_v6 1.0
 x74_v6_t1 teammax_t1 1.0
 x74_v6_t1 teammin_t1 -1.0
 x74_v6_t1 slots_t1 -1.0
 x74_v6_t1 window_x74 1.0
 x74_v6_t1 bottleneck_x74 0.44087039494518465
 x75_v6_t1 obj 0.24856651935590615
 x75_v6_t1 one_v6 1.0
 x75_v6_t1 teammax_t1 1.0
 x75_v6_t1 teammin_t1 -1.0
 x75_v6_t1 slots_t1 -1.0
 x75_v6_t1 window_x75 1.0
 x75_v6_t1 bottleneck_x75 0.5966799468545495
 x76_v6_t1 obj 0.249072821095419
 x76_v6_t1 one_v6 1.0
 x76_v6_t1 teammax_t1 1.0
 x76_v6_t1 teammin_t1 -1.0
 x76_v6_t1 slots_t1 -1.0
 x76_v6_t1 window_x76 1.0
 x76_v6_t1 bottleneck_x76 0.5718495416915342
 x77_v6_t1 obj 0.2506065355892777
 x77_v6_t1 one_v6 1.0
 x77_v6_t1 teammax_t1 1.0
 x77_v6_t1 teammin_t1 -1.0
 x77_v6_t1 slots_t1 -1.0
 x77_v6_t1 window_x77 1.0
 x77_v6_t1 bottleneck_x77 0.561203605155824
 x78_v6_t1 obj 0.26838871244681567
 x78_v6_t1 one_v6 1.0
 x78_v6_t1 teammax_t1 1.0
 x78_v6_t1 teammin_t1 -1.0
 x78_v6_t1 slots_t1 -1.0
 x78_v6_t1 window_x78 1.0
 x78_v6_t1 bottleneck_x78 0.5538278519475871
 x79_v6_t1 obj 0.28441148543676525
 x79_v6_t1 one_v6 1.0
 x79_v6_t1 teammax_t1 1.0
 x79_v6_t1 teammin_t1 -1.0
 x79_v6_t1 slots_t1 -1.0
 x79_v6_t1 window_x79 1.0
 x79_v6_t1 bottleneck_x79 0.55969659073725
 x80_v6_t1 obj 0.33468440271167443
 x80_v6_t1 one_v6 1.0
 x80_v6_t1 teammax_t1 1.0
 x80_v6_t1 teammin_t1 -1.0
 x80_v6_t1 slots_t1 -1.0
 x80_v6_t1 window_x80 1.0
 x80_v6_t1 bottleneck_x80 0.5734015598034446
 x81_v0_t2 obj 0.6195179912936694
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x81_v0_t2 bottleneck_x81 0.6940340115527113
 x82_v0_t2 obj 0.6183393567112375
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x82_v0_t2 bottleneck_x82 0.669604956374126
 x83_v0_t2 obj 0.5969259422176129
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x83_v0_t2 bottleneck_x83 0.7054277605811392
 x84_v0_t2 obj 1.0
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x84_v0_t2 bottleneck_x84 0.6965490111416777
 x85_v0_t2 obj 0.6079256620857006
 x85_v0_t2 one_v0 1.0
 x85_v0_t2 teammax_t2 1.0
 x85_v0_t2 teammin_t2 -1.0
 x85_v0_t2 slots_t2 -1.0
 x85_v0_t2 window_x85 1.0
 x85_v0_t2 bottleneck_x85 0.7233994817719966
 x86_v1_t2 obj 0.23867322903378108
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x86_v1_t2 bottleneck_x86 0.5483107016523151
 x87_v1_t2 obj 0.243819922621645
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x87_v1_t2 bottleneck_x87 0.5401717627456254
 x88_v1_t2 obj 0.24400635201312557
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x88_v1_t2 bottleneck_x88 0.561240296413383
 x89_v1_t2 obj 0.2361849348940847
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x89_v1_t2 bottleneck_x89 0.5510827818470383
 x90_v1_t2 obj 0.2351745370896918
 x90_v1_t2 one_v1 1.0
 x90_v1_t2 teammax_t2 1.0
 x90_v1_t2 teammin_t2 -1.0
 x90_v1_t2 slots_t2 -1.0
 x90_v1_t2 window_x90 1.0
 x90_v1_t2 bottleneck_x90 0.5725488400710405
 x91_v1_t2 obj 0.27307615681373193
 x91_v1_t2 one_v1 1.0
 x91_v1_t2 teammax_t2 1.0
 x91_v1_t2 teammin_t2 -1.0
 x91_v1_t2 slots_t2 -1.0
 x91_v1_t2 window_x91 1.0
 x91_v1_t2 bottleneck_x91 0.6252258346127485
 x92_v1_t2 obj 0.24933985445163762
 x92_v1_t2 one_v1 1.0
 x92_v1_t2 teammax_t2 1.0
 x92_v1_t2 teammin_t2 -1.0
 x92_v1_t2 slots_t2 -1.0
 x92_v1_t2 window_x92 1.0
 x92_v1_t2 bottleneck_x92 0.5758982864053172
 x93_v2_t2 obj 0.4314949202996544
 x93_v2_t2 one_v2 1.0
 x93_v2_t2 teammax_t2 1.0
 x93_v2_t2 teammin_t2 -1.0
 x93_v2_t2 slots_t2 -1.0
 x93_v2_t2 window_x93 1.0
 x93_v2_t2 bottleneck_x93 0.6585182844949302
 x94_v2_t2 obj 0.4331837890017869
 x94_v2_t2 one_v2 1.0
 x94_v2_t2 teammax_t2 1.0
 x94_v2_t2 teammin_t2 -1.0
 x94_v2_t2 slots_t2 -1.0
 x94_v2_t2 window_x94 1.0
 x94_v2_t2 bottleneck_x94 0.6393467715757865
 x95_v2_t2 obj 0.42822563311991485
 x95_v2_t2 one_v2 1.0
 x95_v2_t2 teammax_t2 1.0
 x95_v2_t2 teammin_t2 -1.0
 x95_v2_t2 slots_t2 -1.0
 x95_v2_t2 window_x95 1.0
 x95_v2_t2 bottleneck_x95 0.6732562014293587
 x96_v2_t2 obj 0.639284418852459
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x96_v2_t2 bottleneck_x96 0.6719712408051906
 x97_v3_t2 obj 0.36620268722346333
 x97_v3_t2 one_v3 1.0
 x97_v3_t2 teammax_t2 1.0
 x97_v3_t2 teammin_t2 -1.0
 x97_v3_t2 slots_t2 -1.0
 x97_v3_t2 window_x97 1.0
 x97_v3_t2 bottleneck_x97 0.4846590002529718
 x98_v3_t2 obj 0.3646427391224454
 x98_v3_t2 one_v3 1.0
 x98_v3_t2 teammax_t2 1.0
 x98_v3_t2 teammin_t2 -1.0
 x98_v3_t2 slots_t2 -1.0
 x98_v3_t2 window_x98 1.0
 x98_v3_t2 bottleneck_x98 0.47015782302926407
 x99_v4_t2 obj 0.23316876446317303
 x99_v4_t2 one_v4 1.0
 x99_v4_t2 teammax_t2 1.0
 x99_v4_t2 teammin_t2 -1.0
 x99_v4_t2 slots_t2 -1.0
 x99_v4_t2 window_x99 1.0
 x99_v4_t2 bottleneck_x99 0.5284457772523631
 x100_v4_t2 obj 0.2429060535535719
 x100_v4_t2 one_v4 1.0
 x100_v4_t2 teammax_t2 1.0
 x100_v4_t2 teammin_t2 -1.0
 x100_v4_t2 slots_t2 -1.0
 x100_v4_t2 window_x100 1.0
 x100_v4_t2 bottleneck_x100 0.5188373208885263
 x101_v4_t2 obj 0.2660258087261342
 x101_v4_t2 one_v4 1.0
 x101_v4_t2 teammax_t2 1.0
 x101_v4_t2 teammin_t2 -1.0
 x101_v4_t2 slots_t2 -1.0
 x101_v4_t2 window_x101 1.0
 x101_v4_t2 bottleneck_x101 0.5402088561930369
 x102_v4_t2 obj 0.24824193067890887
 x102_v4_t2 one_v4 1.0
 x102_v4_t2 teammax_t2 1.0
 x102_v4_t2 teammin_t2 -1.0
 x102_v4_t2 slots_t2 -1.0
 x102_v4_t2 window_x102 1.0
 x102_v4_t2 bottleneck_x102 0.5308763893428909
 x103_v4_t2 obj 0.229564379979112
 x103_v4_t2 one_v4 1.0
 x103_v4_t2 teammax_t2 1.0
 x103_v4_t2 teammin_t2 -1.0
 x103_v4_t2 slots_t2 -1.0
 x103_v4_t2 window_x103 1.0
 x103_v4_t2 bottleneck_x103 0.5509132104296872
 x104_v4_t2 obj 0.22879172893193475
 x104_v4_t2 one_v4 1.0
 x104_v4_t2 teammax_t2 1.0
 x104_v4_t2 teammin_t2 -1.0
 x104_v4_t2 slots_t2 -1.0
 x104_v4_t2 window_x104 1.0
 x104_v4_t2 bottleneck_x104 0.5828225572388736
 x105_v5_t2 obj 0.2668718920519513
 x105_v5_t2 one_v5 1.0
 x105_v5_t2 teammax_t2 1.0
 x105_v5_t2 teammin_t2 -1.0
 x105_v5_t2 slots_t2 -1.0
 x105_v5_t2 window_x105 1.0
 x105_v5_t2 bottleneck_x105 0.5700652655763301
 x106_v5_t2 obj 0.2794259758958327
 x106_v5_t2 one_v5 1.0
 x106_v5_t2 teammax_t2 1.0
 x106_v5_t2 teammin_t2 -1.0
 x106_v5_t2 slots_t2 -1.0
 x106_v5_t2 window_x106 1.0
 x106_v5_t2 bottleneck_x106 0.5579334284652968
 x107_v5_t2 obj 0.28854997896630036
 x107_v5_t2 one_v5 1.0
 x107_v5_t2 teammax_t2 1.0
 x107_v5_t2 teammin_t2 -1.0
 x107_v5_t2 slots_t2 -1.0
 x107_v5_t2 window_x107 1.0
 x107_v5_t2 bottleneck_x107 0.5737639733937604
 x108_v5_t2 obj 0.26364661673852197
 x108_v5_t2 one_v5 1.0
 x108_v5_t2 teammax_t2 1.0
 x108_v5_t2 teammin_t2 -1.0
 x108_v5_t2 slots_t2 -1.0
 x108_v5_t2 window_x108 1.0
 x108_v5_t2 bottleneck_x108 0.5868135777062582
 x109_v5_t2 obj 0.26295453129406166
 x109_v5_t2 one_v5 1.0
 x109_v5_t2 teammax_t2 1.0
 x109_v5_t2 teammin_t2 -1.0
 x109_v5_t2 slots_t2 -1.0
 x109_v5_t2 window_x109 1.0
 x109_v5_t2 bottleneck_x109 0.6008321029626053
 x110_v5_t2 obj 0.2626545163956962
 x110_v5_t2 one_v5 1.0
 x110_v5_t2 teammax_t2 1.0
 x110_v5_t2 teammin_t2 -1.0
 x110_v5_t2 slots_t2 -1.0
 x110_v5_t2 window_x110 1.0
 x110_v5_t2 bottleneck_x110 0.6212953522090325
 x111_v5_t2 obj 0.2630479168931426
 x111_v5_t2 one_v5 1.0
 x111_v5_t2 teammax_t2 1.0
 x111_v5_t2 teammin_t2 -1.0
 x111_v5_t2 slots_t2 -1.0
 x111_v5_t2 window_x111 1.0
 x111_v5_t2 bottleneck_x111 0.6586053596331113
 x112_v6_t2 obj 0.37040098342975397
 x112_v6_t2 one_v6 1.0
 x112_v6_t2 teammax_t2 1.0
 x112_v6_t2 teammin_t2 -1.0
 x112_v6_t2 slots_t2 -1.0
 x112_v6_t2 window_x112 1.0
 x112_v6_t2 bottleneck_x112 0.7338255707470251
 x113_v6_t2 obj 0.44778525003407643
 x113_v6_t2 one_v6 1.0
 x113_v6_t2 teammax_t2 1.0
 x113_v6_t2 teammin_t2 -1.0
 x113_v6_t2 slots_t2 -1.0
 x113_v6_t2 window_x113 1.0
 x113_v6_t2 bottleneck_x113 0.6983039349986842
 x114_v6_t2 obj 0.36507588586355605
 x114_v6_t2 one_v6 1.0
 x114_v6_t2 teammax_t2 1.0
 x114_v6_t2 teammin_t2 -1.0
 x114_v6_t2 slots_t2 -1.0
 x114_v6_t2 window_x114 1.0
 x114_v6_t2 bottleneck_x114 0.7766390586347351
 x115_v6_t2 obj 0.3655362416398736
 x115_v6_t2 one_v6 1.0
 x115_v6_t2 teammax_t2 1.0
 x115_v6_t2 teammin_t2 -1.0
 x115_v6_t2 slots_t2 -1.0
 x115_v6_t2 window_x115 1.0
 x115_v6_t2 bottleneck_x115 0.7515527014800387
 x116_v6_t2 obj 0.36668258097957046
 x116_v6_t2 one_v6 1.0
 x116_v6_t2 teammax_t2 1.0
 x116_v6_t2 teammin_t2 -1.0
 x116_v6_t2 slots_t2 -1.0
 x116_v6_t2 window_x116 1.0
 x116_v6_t2 bottleneck_x116 0.7409593548547689
 x117_v6_t2 obj 0.3847483486252811
 x117_v6_t2 one_v6 1.0
 x117_v6_t2 teammax_t2 1.0
 x117_v6_t2 teammin_t2 -1.0
 x117_v6_t2 slots_t2 -1.0
 x117_v6_t2 window_x117 1.0
 x117_v6_t2 bottleneck_x117 0.7337081581323901
 x118_v6_t2 obj 0.40076351111353126
 x118_v6_t2 one_v6 1.0
 x118_v6_t2 teammax_t2 1.0
 x118_v6_t2 teammin_t2 -1.0
 x118_v6_t2 slots_t2 -1.0
 x118_v6_t2 window_x118 1.0
 x118_v6_t2 bottleneck_x118 0.7395302456687495
 x119_v6_t2 obj 0.4503262902857296
 x119_v6_t2 one_v6 1.0
 x119_v6_t2 teammax_t2 1.0
 x119_v6_t2 teammin_t2 -1.0
 x119_v6_t2 slots_t2 -1.0
 x119_v6_t2 window_x119 1.0
 x119_v6_t2 bottleneck_x119 0.7530960043899874
 x120_v0_t3 obj 0.5247765453690834
 x120_v0_t3 one_v0 1.0
 x120_v0_t3 teammax_t3 1.0
 x120_v0_t3 teammin_t3 -1.0
 x120_v0_t3 slots_t3 -1.0
 x120_v0_t3 window_x120 1.0
 x120_v0_t3 bottleneck_x120 0.6808349908362342
 x121_v0_t3 obj 0.6457222222264035
 x121_v0_t3 one_v0 1.0
 x121_v0_t3 teammax_t3 1.0
 x121_v0_t3 teammin_t3 -1.0
 x121_v0_t3 slots_t3 -1.0
 x121_v0_t3 window_x121 1.0
 x121_v0_t3 bottleneck_x121 0.613603126911624
 x122_v0_t3 obj 0.5055635151474678
 x122_v0_t3 one_v0 1.0
 x122_v0_t3 teammax_t3 1.0
 x122_v0_t3 teammin_t3 -1.0
 x122_v0_t3 slots_t3 -1.0
 x122_v0_t3 window_x122 1.0
 x122_v0_t3 bottleneck_x122 0.6920308002825558
 x123_v0_t3 obj 0.901477707251128
 x123_v0_t3 one_v0 1.0
 x123_v0_t3 teammax_t3 1.0
 x123_v0_t3 teammin_t3 -1.0
 x123_v0_t3 slots_t3 -1.0
 x123_v0_t3 window_x123 1.0
 x123_v0_t3 bottleneck_x123 0.6831310032389265
 x124_v0_t3 obj 0.5138477010689094
 x124_v0_t3 one_v0 1.0
 x124_v0_t3 teammax_t3 1.0
 x124_v0_t3 teammin_t3 -1.0
 x124_v0_t3 slots_t3 -1.0
 x124_v0_t3 window_x124 1.0
 x124_v0_t3 bottleneck_x124 0.7096645260674589
 x125_v1_t3 obj 0.13339879430302742
 x125_v1_t3 one_v1 1.0
 x125_v1_t3 teammax_t3 1.0
 x125_v1_t3 teammin_t3 -1.0
 x125_v1_t3 slots_t3 -1.0
 x125_v1_t3 window_x125 1.0
 x125_v1_t3 bottleneck_x125 0.5470097404125688
 x126_v1_t3 obj 0.13880336790818837
 x126_v1_t3 one_v1 1.0
 x126_v1_t3 teammax_t3 1.0
 x126_v1_t3 teammin_t3 -1.0
 x126_v1_t3 slots_t3 -1.0
 x126_v1_t3 window_x126 1.0
 x126_v1_t3 bottleneck_x126 0.5594145953588395
 x127_v1_t3 obj 0.1308844614349207
 x127_v1_t3 one_v1 1.0
 x127_v1_t3 teammax_t3 1.0
 x127_v1_t3 teammin_t3 -1.0
 x127_v1_t3 slots_t3 -1.0
 x127_v1_t3 window_x127 1.0
 x127_v1_t3 bottleneck_x127 0.550232521340209
 x128_v1_t3 obj 0.12978734196779132
 x128_v1_t3 one_v1 1.0
 x128_v1_t3 teammax_t3 1.0
 x128_v1_t3 teammin_t3 -1.0
 x128_v1_t3 slots_t3 -1.0
 x128_v1_t3 window_x128 1.0
 x128_v1_t3 bottleneck_x128 0.5722628358891393
 x129_v1_t3 obj 0.16769573810061156
 x129_v1_t3 one_v1 1.0
 x129_v1_t3 teammax_t3 1.0
 x129_v1_t3 teammin_t3 -1.0
 x129_v1_t3 slots_t3 -1.0
 x129_v1_t3 window_x129 1.0
 x129_v1_t3 bottleneck_x129 0.6225162970542961
 x130_v1_t3 obj 0.14414672434646733
 x130_v1_t3 one_v1 1.0
 x130_v1_t3 teammax_t3 1.0
 x130_v1_t3 teammin_t3 -1.0
 x130_v1_t3 slots_t3 -1.0
 x130_v1_t3 window_x130 1.0
 x130_v1_t3 bottleneck_x130 0.5737705471217157
 x131_v2_t3 obj 0.2996256049122301
 x131_v2_t3 one_v2 1.0
 x131_v2_t3 teammax_t3 1.0
 x131_v2_t3 teammin_t3 -1.0
 x131_v2_t3 slots_t3 -1.0
 x131_v2_t3 window_x131 1.0
 x131_v2_t3 bottleneck_x131 0.6394555752096811
 x132_v2_t3 obj 0.31415124449994086
 x132_v2_t3 one_v2 1.0
 x132_v2_t3 teammax_t3 1.0
 x132_v2_t3 teammin_t3 -1.0
 x132_v2_t3 slots_t3 -1.0
 x132_v2_t3 window_x132 1.0
 x132_v2_t3 bottleneck_x132 0.579629789573732
 x133_v2_t3 obj 0.2978884522917984
 x133_v2_t3 one_v2 1.0
 x133_v2_t3 teammax_t3 1.0
 x133_v2_t3 teammin_t3 -1.0
 x133_v2_t3 slots_t3 -1.0
 x133_v2_t3 window_x133 1.0
 x133_v2_t3 bottleneck_x133 0.6526484206288355
 x134_v2_t3 obj 0.5082860622667205
 x134_v2_t3 one_v2 1.0
 x134_v2_t3 teammax_t3 1.0
 x134_v2_t3 teammin_t3 -1.0
 x134_v2_t3 slots_t3 -1.0
 x134_v2_t3 window_x134 1.0
 x134_v2_t3 bottleneck_x134 0.6541804957942455
 x135_v3_t3 obj 0.2682320793137666
 x135_v3_t3 one_v3 1.0
 x135_v3_t3 teammax_t3 1.0
 x135_v3_t3 teammin_t3 -1.0
 x135_v3_t3 slots_t3 -1.0
 x135_v3_t3 window_x135 1.0
 x135_v3_t3 bottleneck_x135 0.4713661854371473
 x136_v3_t3 obj 0.2794329511084442
 x136_v3_t3 one_v3 1.0
 x136_v3_t3 teammax_t3 1.0
 x136_v3_t3 teammin_t3 -1.0
 x136_v3_t3 slots_t3 -1.0
 x136_v3_t3 window_x136 1.0
 x136_v3_t3 bottleneck_x136 0.4265566451535324
 x137_v3_t3 obj 0.6735444952389539
 x137_v3_t3 one_v3 1.0
 x137_v3_t3 teammax_t3 1.0
 x137_v3_t3 teammin_t3 -1.0
 x137_v3_t3 slots_t3 -1.0
 x137_v3_t3 window_x137 1.0
 x137_v3_t3 bottleneck_x137 0.5169238083656106
 x138_v4_t3 obj 0.1328464067682012
 x138_v4_t3 one_v4 1.0
 x138_v4_t3 teammax_t3 1.0
 x138_v4_t3 teammin_t3 -1.0
 x138_v4_t3 slots_t3 -1.0
 x138_v4_t3 window_x138 1.0
 x138_v4_t3 bottleneck_x138 0.5268322387376916
 x139_v4_t3 obj 0.14341397794004948
 x139_v4_t3 one_v4 1.0
 x139_v4_t3 teammax_t3 1.0
 x139_v4_t3 teammin_t3 -1.0
 x139_v4_t3 slots_t3 -1.0
 x139_v4_t3 window_x139 1.0
 x139_v4_t3 bottleneck_x139 0.5154308893188962
 x140_v4_t3 obj 0.164494358398082
 x140_v4_t3 one_v4 1.0
 x140_v4_t3 teammax_t3 1.0
 x140_v4_t3 teammin_t3 -1.0
 x140_v4_t3 slots_t3 -1.0
 x140_v4_t3 window_x140 1.0
 x140_v4_t3 bottleneck_x140 0.5394078218128151
 x141_v4_t3 obj 0.14785801851361802
 x141_v4_t3 one_v4 1.0
 x141_v4_t3 teammax_t3 1.0
 x141_v4_t3 teammin_t3 -1.0
 x141_v4_t3 slots_t3 -1.0
 x141_v4_t3 window_x141 1.0
 x141_v4_t3 bottleneck_x141 0.5286363518230749
 x142_v4_t3 obj 0.12904262117535678
 x142_v4_t3 one_v4 1.0
 x142_v4_t3 teammax_t3 1.0
 x142_v4_t3 teammin_t3 -1.0
 x142_v4_t3 slots_t3 -1.0
 x142_v4_t3 window_x142 1.0
 x142_v4_t3 bottleneck_x142 0.5498689802690523
 x143_v4_t3 obj 0.1283107855325866
 x143_v4_t3 one_v4 1.0
 x143_v4_t3 teammax_t3 1.0
 x143_v4_t3 teammin_t3 -1.0
 x143_v4_t3 slots_t3 -1.0
 x143_v4_t3 window_x143 1.0
 x143_v4_t3 bottleneck_x143 0.582210928590691
 x144_v5_t3 obj 0.15246910788973192
 x144_v5_t3 one_v5 1.0
 x144_v5_t3 teammax_t3 1.0
 x144_v5_t3 teammin_t3 -1.0
 x144_v5_t3 slots_t3 -1.0
 x144_v5_t3 window_x144 1.0
 x144_v5_t3 bottleneck_x144 0.5682537134651154
 x145_v5_t3 obj 0.1664967402199671
 x145_v5_t3 one_v5 1.0
 x145_v5_t3 teammax_t3 1.0
 x145_v5_t3 teammin_t3 -1.0
 x145_v5_t3 slots_t3 -1.0
 x145_v5_t3 window_x145 1.0
 x145_v5_t3 bottleneck_x145 0.5536021167085261
 x146_v5_t3 obj 0.1741050242978756
 x146_v5_t3 one_v5 1.0
 x146_v5_t3 teammax_t3 1.0
 x146_v5_t3 teammin_t3 -1.0
 x146_v5_t3 slots_t3 -1.0
 x146_v5_t3 window_x146 1.0
 x146_v5_t3 bottleneck_x146 0.5712945609218092
 x147_v5_t3 obj 0.15789265792802823
 x147_v5_t3 one_v5 1.0
 x147_v5_t3 teammax_t3 1.0
 x147_v5_t3 teammin_t3 -1.0
 x147_v5_t3 slots_t3 -1.0
 x147_v5_t3 window_x147 1.0
 x147_v5_t3 bottleneck_x147 0.5644697479376121
 x148_v5_t3 obj 0.1490574629546098
 x148_v5_t3 one_v5 1.0
 x148_v5_t3 teammax_t3 1.0
 x148_v5_t3 teammin_t3 -1.0
 x148_v5_t3 slots_t3 -1.0
 x148_v5_t3 window_x148 1.0
 x148_v5_t3 bottleneck_x148 0.5854246950868308
 x149_v5_t3 obj 0.14831923060480143
 x149_v5_t3 one_v5 1.0
 x149_v5_t3 teammax_t3 1.0
 x149_v5_t3 teammin_t3 -1.0
 x149_v5_t3 slots_t3 -1.0
 x149_v5_t3 window_x149 1.0
 x149_v5_t3 bottleneck_x149 0.5996339586864078
 x150_v5_t3 obj 0.1480900821888661
 x150_v5_t3 one_v5 1.0
 x150_v5_t3 teammax_t3 1.0
 x150_v5_t3 teammin_t3 -1.0
 x150_v5_t3 slots_t3 -1.0
 x150_v5_t3 window_x150 1.0
 x150_v5_t3 bottleneck_x150 0.6203376567105914
 x151_v5_t3 obj 0.14846258234983753
 x151_v5_t3 one_v5 1.0
 x151_v5_t3 teammax_t3 1.0
 x151_v5_t3 teammin_t3 -1.0
 x151_v5_t3 slots_t3 -1.0
 x151_v5_t3 window_x151 1.0
 x151_v5_t3 bottleneck_x151 0.6579538843637528
 x152_v6_t3 obj 0.28926453263335034
 x152_v6_t3 one_v6 1.0
 x152_v6_t3 teammax_t3 1.0
 x152_v6_t3 teammin_t3 -1.0
 x152_v6_t3 slots_t3 -1.0
 x152_v6_t3 window_x152 1.0
 x152_v6_t3 bottleneck_x152 0.633840383898198
 x153_v6_t3 obj 0.886569237430273
 x153_v6_t3 one_v6 1.0
 x153_v6_t3 teammax_t3 1.0
 x153_v6_t3 teammin_t3 -1.0
 x153_v6_t3 slots_t3 -1.0
 x153_v6_t3 window_x153 1.0
 x153_v6_t3 bottleneck_x153 0.5134166698904582
 x154_v6_t3 obj 0.2838199881920669
 x154_v6_t3 one_v6 1.0
 x154_v6_t3 teammax_t3 1.0
 x154_v6_t3 teammin_t3 -1.0
 x154_v6_t3 slots_t3 -1.0
 x154_v6_t3 window_x154 1.0
 x154_v6_t3 bottleneck_x154 0.6765629878216812
 x155_v6_t3 obj 0.2842287582275635
 x155_v6_t3 one_v6 1.0
 x155_v6_t3 teammax_t3 1.0
 x155_v6_t3 teammin_t3 -1.0
 x155_v6_t3 slots_t3 -1.0
 x155_v6_t3 window_x155 1.0
 x155_v6_t3 bottleneck_x155 0.6515380009607358
 x156_v6_t3 obj 0.2857373738720931
 x156_v6_t3 one_v6 1.0
 x156_v6_t3 teammax_t3 1.0
 x156_v6_t3 teammin_t3 -1.0
 x156_v6_t3 slots_t3 -1.0
 x156_v6_t3 window_x156 1.0
 x156_v6_t3 bottleneck_x156 0.6409202523724601
 x157_v6_t3 obj 0.303605264895804
 x157_v6_t3 one_v6 1.0
 x157_v6_t3 teammax_t3 1.0
 x157_v6_t3 teammin_t3 -1.0
 x157_v6_t3 slots_t3 -1.0
 x157_v6_t3 window_x157 1.0
 x157_v6_t3 bottleneck_x157 0.6336530760897282
 x158_v6_t3 obj 0.3197205553720445
 x158_v6_t3 one_v6 1.0
 x158_v6_t3 teammax_t3 1.0
 x158_v6_t3 teammin_t3 -1.0
 x158_v6_t3 slots_t3 -1.0
 x158_v6_t3 window_x158 1.0
 x158_v6_t3 bottleneck_x158 0.6394936282549842
 x159_v6_t3 obj 0.36944272931513406
 x159_v6_t3 one_v6 1.0
 x159_v6_t3 teammax_t3 1.0
 x159_v6_t3 teammin_t3 -1.0
 x159_v6_t3 slots_t3 -1.0
 x159_v6_t3 window_x159 1.0
 x159_v6_t3 bottleneck_x159 0.6531020411918141
 x160_v0_t0 obj 0.7276441644756285
 x160_v0_t0 one_v0 1.0
 x160_v0_t0 teammax_t0 1.0
 x160_v0_t0 teammin_t0 -1.0
 x160_v0_t0 slots_t0 -1.0
 x160_v0_t0 window_x160 1.0
 x160_v0_t0 bottleneck_x160 0.7257315589305866
 x161_v0_t0 obj 0.7276441644756285
 x161_v0_t0 one_v0 1.0
 x161_v0_t0 teammax_t0 1.0
 x161_v0_t0 teammin_t0 -1.0
 x161_v0_t0 slots_t0 -1.0
 x161_v0_t0 window_x161 1.0
 x161_v0_t0 bottleneck_x161 0.7257315589305866
 x162_v0_t0 obj 0.8282829501949285
 x162_v0_t0 one_v0 1.0
 x162_v0_t0 teammax_t0 1.0
 x162_v0_t0 teammin_t0 -1.0
 x162_v0_t0 slots_t0 -1.0
 x162_v0_t0 window_x162 1.0
 x162_v0_t0 bottleneck_x162 0.6879430797398485
 x163_v0_t0 obj 0.5950057050847147
 x163_v0_t0 one_v0 1.0
 x163_v0_t0 teammax_t0 1.0
 x163_v0_t0 teammin_t0 -1.0
 x163_v0_t0 slots_t0 -1.0
 x163_v0_t0 window_x163 1.0
 x163_v0_t0 bottleneck_x163 0.7054245197569827
 x164_v0_t0 obj 0.8616574128529461
 x164_v0_t0 one_v0 1.0
 x164_v0_t0 teammax_t0 1.0
 x164_v0_t0 teammin_t0 -1.0
 x164_v0_t0 slots_t0 -1.0
 x164_v0_t0 window_x164 1.0
 x164_v0_t0 bottleneck_x164 0.6908237225729084
 x165_v1_t0 obj 0.1926678732411654
 x165_v1_t0 one_v1 1.0
 x165_v1_t0 teammax_t0 1.0
 x165_v1_t0 teammin_t0 -1.0
 x165_v1_t0 slots_t0 -1.0
 x165_v1_t0 window_x165 1.0
 x165_v1_t0 bottleneck_x165 0.6246733534392052
 x166_v1_t0 obj 0.18923552353385614
 x166_v1_t0 one_v1 1.0
 x166_v1_t0 teammax_t0 1.0
 x166_v1_t0 teammin_t0 -1.0
 x166_v1_t0 slots_t0 -1.0
 x166_v1_t0 window_x166 1.0
 x166_v1_t0 bottleneck_x166 0.6964179354097518
 x167_v1_t0 obj 0.2633136381562357
 x167_v1_t0 one_v1 1.0
 x167_v1_t0 teammax_t0 1.0
 x167_v1_t0 teammin_t0 -1.0
 x167_v1_t0 slots_t0 -1.0
 x167_v1_t0 window_x167 1.0
 x167_v1_t0 bottleneck_x167 0.7727479217053763
 x168_v1_t0 obj 0.4954475622102153
 x168_v1_t0 one_v1 1.0
 x168_v1_t0 teammax_t0 1.0
 x168_v1_t0 teammin_t0 -1.0
 x168_v1_t0 slots_t0 -1.0
 x168_v1_t0 window_x168 1.0
 x168_v1_t0 bottleneck_x168 0.7254029239120482
 x169_v1_t0 obj 0.23207002740836086
 x169_v1_t0 one_v1 1.0
 x169_v1_t0 teammax_t0 1.0
 x169_v1_t0 teammin_t0 -1.0
 x169_v1_t0 slots_t0 -1.0
 x169_v1_t0 window_x169 1.0
 x169_v1_t0 bottleneck_x169 0.7435930709569041
 x170_v2_t0 obj 0.7848726776170315
 x170_v2_t0 one_v2 1.0
 x170_v2_t0 teammax_t0 1.0
 x170_v2_t0 teammin_t0 -1.0
 x170_v2_t0 slots_t0 -1.0
 x170_v2_t0 window_x170 1.0
 x170_v2_t0 bottleneck_x170 0.5160586637157004
 x171_v2_t0 obj 0.3720501044156458
 x171_v2_t0 one_v2 1.0
 x171_v2_t0 teammax_t0 1.0
 x171_v2_t0 teammin_t0 -1.0
 x171_v2_t0 slots_t0 -1.0
 x171_v2_t0 window_x171 1.0
 x171_v2_t0 bottleneck_x171 0.7456517413777761
 x172_v2_t0 obj 0.7022515405651188
 x172_v2_t0 one_v2 1.0
 x172_v2_t0 teammax_t0 1.0
 x172_v2_t0 teammin_t0 -1.0
 x172_v2_t0 slots_t0 -1.0
 x172_v2_t0 window_x172 1.0
 x172_v2_t0 bottleneck_x172 0.6511353694083988
 x173_v2_t0 obj 0.37566339741081933
 x173_v2_t0 one_v2 1.0
 x173_v2_t0 teammax_t0 1.0
 x173_v2_t0 teammin_t0 -1.0
 x173_v2_t0 slots_t0 -1.0
 x173_v2_t0 window_x173 1.0
 x173_v2_t0 bottleneck_x173 0.6747506480280363
 x174_v2_t0 obj 0.33299143633325606
 x174_v2_t0 one_v2 1.0
 x174_v2_t0 teammax_t0 1.0
 x174_v2_t0 teammin_t0 -1.0
 x174_v2_t0 slots_t0 -1.0
 x174_v2_t0 window_x174 1.0
 x174_v2_t0 bottleneck_x174 0.9037420147863982
 x175_v3_t0 obj 0.3307850783401907
 x175_v3_t0 one_v3 1.0
 x175_v3_t0 teammax_t0 1.0
 x175_v3_t0 teammin_t0 -1.0
 x175_v3_t0 slots_t0 -1.0
 x175_v3_t0 window_x175 1.0
 x175_v3_t0 bottleneck_x175 0.5438571849858451
 x176_v3_t0 obj 0.57720406054129
 x176_v3_t0 one_v3 1.0
 x176_v3_t0 teammax_t0 1.0
 x176_v3_t0 teammin_t0 -1.0
 x176_v3_t0 slots_t0 -1.0
 x176_v3_t0 window_x176 1.0
 x176_v3_t0 bottleneck_x176 0.4789483512237427
 x177_v3_t0 obj 0.3334815656500217
 x177_v3_t0 one_v3 1.0
 x177_v3_t0 teammax_t0 1.0
 x177_v3_t0 teammin_t0 -1.0
 x177_v3_t0 slots_t0 -1.0
 x177_v3_t0 window_x177 1.0
 x177_v3_t0 bottleneck_x177 0.49516607268542145
 x178_v3_t0 obj 0.506644007173833
 x178_v3_t0 one_v3 1.0
 x178_v3_t0 teammax_t0 1.0
 x178_v3_t0 teammin_t0 -1.0
 x178_v3_t0 slots_t0 -1.0
 x178_v3_t0 window_x178 1.0
 x178_v3_t0 bottleneck_x178 0.5921348546495521
 x179_v3_t0 obj 0.34590892511421517
 x179_v3_t0 one_v3 1.0
 x179_v3_t0 teammax_t0 1.0
 x179_v3_t0 teammin_t0 -1.0
 x179_v3_t0 slots_t0 -1.0
 x179_v3_t0 window_x179 1.0
 x179_v3_t0 bottleneck_x179 0.6225339282994937
 x180_v4_t0 obj 0.18512273803513457
 x180_v4_t0 one_v4 1.0
 x180_v4_t0 teammax_t0 1.0
 x180_v4_t0 teammin_t0 -1.0
 x180_v4_t0 slots_t0 -1.0
 x180_v4_t0 window_x180 1.0
 x180_v4_t0 bottleneck_x180 0.699694899706222
 x181_v4_t0 obj 0.25375219237536356
 x181_v4_t0 one_v4 1.0
 x181_v4_t0 teammax_t0 1.0
 x181_v4_t0 teammin_t0 -1.0
 x181_v4_t0 slots_t0 -1.0
 x181_v4_t0 window_x181 1.0
 x181_v4_t0 bottleneck_x181 0.830757409390674
 x182_v4_t0 obj 0.4728390902364397
 x182_v4_t0 one_v4 1.0
 x182_v4_t0 teammax_t0 1.0
 x182_v4_t0 teammin_t0 -1.0
 x182_v4_t0 slots_t0 -1.0
 x182_v4_t0 window_x182 1.0
 x182_v4_t0 bottleneck_x182 0.7950440615009978
 x183_v4_t0 obj 0.2216174416562094
 x183_v4_t0 one_v4 1.0
 x183_v4_t0 teammax_t0 1.0
 x183_v4_t0 teammin_t0 -1.0
 x183_v4_t0 slots_t0 -1.0
 x183_v4_t0 window_x183 1.0
 x183_v4_t0 bottleneck_x183 0.8123013804922714
 x184_v4_t0 obj 0.5331083000053477
 x184_v4_t0 one_v4 1.0
 x184_v4_t0 teammax_t0 1.0
 x184_v4_t0 teammin_t0 -1.0
 x184_v4_t0 slots_t0 -1.0
 x184_v4_t0 window_x184 1.0
 x184_v4_t0 bottleneck_x184 0.8882598028666481
 x185_v5_t0 obj 0.21236697080030717
 x185_v5_t0 one_v5 1.0
 x185_v5_t0 teammax_t0 1.0
 x185_v5_t0 teammin_t0 -1.0
 x185_v5_t0 slots_t0 -1.0
 x185_v5_t0 window_x185 1.0
 x185_v5_t0 bottleneck_x185 0.7601011428073942
 x186_v5_t0 obj 0.2879680164448354
 x186_v5_t0 one_v5 1.0
 x186_v5_t0 teammax_t0 1.0
 x186_v5_t0 teammin_t0 -1.0
 x186_v5_t0 slots_t0 -1.0
 x186_v5_t0 window_x186 1.0
 x186_v5_t0 bottleneck_x186 0.9120562047059887
 x187_v5_t0 obj 0.5404645654158308
 x187_v5_t0 one_v5 1.0
 x187_v5_t0 teammax_t0 1.0
 x187_v5_t0 teammin_t0 -1.0
 x187_v5_t0 slots_t0 -1.0
 x187_v5_t0 window_x187 1.0
 x187_v5_t0 bottleneck_x187 0.8633960680850679
 x188_v5_t0 obj 0.25398373808749775
 x188_v5_t0 one_v5 1.0
 x188_v5_t0 teammax_t0 1.0
 x188_v5_t0 teammin_t0 -1.0
 x188_v5_t0 slots_t0 -1.0
 x188_v5_t0 window_x188 1.0
 x188_v5_t0 bottleneck_x188 0.8820914969922808
 x189_v5_t0 obj 0.6095536164094982
 x189_v5_t0 one_v5 1.0
 x189_v5_t0 teammax_t0 1.0
 x189_v5_t0 teammin_t0 -1.0
 x189_v5_t0 slots_t0 -1.0
 x189_v5_t0 window_x189 1.0
 x189_v5_t0 bottleneck_x189 0.9647370005305578
 x190_v6_t0 obj 0.35276358783930917
 x190_v6_t0 one_v6 1.0
 x190_v6_t0 teammax_t0 1.0
 x190_v6_t0 teammin_t0 -1.0
 x190_v6_t0 slots_t0 -1.0
 x190_v6_t0 window_x190 1.0
 x190_v6_t0 bottleneck_x190 0.7467848881248363
 x191_v6_t0 obj 0.3522714258451568
 x191_v6_t0 one_v6 1.0
 x191_v6_t0 teammax_t0 1.0
 x191_v6_t0 teammin_t0 -1.0
 x191_v6_t0 slots_t0 -1.0
 x191_v6_t0 window_x191 1.0
 x191_v6_t0 bottleneck_x191 0.7539242936092433
 x192_v6_t0 obj 0.5470757733238987
 x192_v6_t0 one_v6 1.0
 x192_v6_t0 teammax_t0 1.0
 x192_v6_t0 teammin_t0 -1.0
 x192_v6_t0 slots_t0 -1.0
 x192_v6_t0 window_x192 1.0
 x192_v6_t0 bottleneck_x192 0.7152996587098744
 x193_v6_t0 obj 0.5472516857120147
 x193_v6_t0 one_v6 1.0
 x193_v6_t0 teammax_t0 1.0
 x193_v6_t0 teammin_t0 -1.0
 x193_v6_t0 slots_t0 -1.0
 x193_v6_t0 window_x193 1.0
 x193_v6_t0 bottleneck_x193 0.7224592181557198
 x194_v6_t0 obj 0.31869245643278016
 x194_v6_t0 one_v6 1.0
 x194_v6_t0 teammax_t0 1.0
 x194_v6_t0 teammin_t0 -1.0
 x194_v6_t0 slots_t0 -1.0
 x194_v6_t0 window_x194 1.0
 x194_v6_t0 bottleneck_x194 0.7304240506348109
 x195_v0_t1 obj 0.521981589412492
 x195_v0_t1 one_v0 1.0
 x195_v0_t1 teammax_t1 1.0
 x195_v0_t1 teammin_t1 -1.0
 x195_v0_t1 slots_t1 -1.0
 x195_v0_t1 window_x195 1.0
 x195_v0_t1 bottleneck_x195 0.6131052393237467
 x196_v0_t1 obj 0.5242113662293302
 x196_v0_t1 one_v0 1.0
 x196_v0_t1 teammax_t1 1.0
 x196_v0_t1 teammin_t1 -1.0
 x196_v0_t1 slots_t1 -1.0
 x196_v0_t1 window_x196 1.0
 x196_v0_t1 bottleneck_x196 0.6138060314237553
 x197_v0_t1 obj 0.5553560520705095
 x197_v0_t1 one_v0 1.0
 x197_v0_t1 teammax_t1 1.0
 x197_v0_t1 teammin_t1 -1.0
 x197_v0_t1 slots_t1 -1.0
 x197_v0_t1 window_x197 1.0
 x197_v0_t1 bottleneck_x197 0.6159858821568065
 x198_v0_t1 obj 0.5575858288873479
 x198_v0_t1 one_v0 1.0
 x198_v0_t1 teammax_t1 1.0
 x198_v0_t1 teammin_t1 -1.0
 x198_v0_t1 slots_t1 -1.0
 x198_v0_t1 window_x198 1.0
 x198_v0_t1 bottleneck_x198 0.6166866742568151
 x199_v0_t1 obj 0.5905551030638215
 x199_v0_t1 one_v0 1.0
 x199_v0_t1 teammax_t1 1.0
 x199_v0_t1 teammin_t1 -1.0
 x199_v0_t1 slots_t1 -1.0
 x199_v0_t1 window_x199 1.0
 x199_v0_t1 bottleneck_x199 0.6213557235624834
 x200_v1_t1 obj 0.14962344519778678
 x200_v1_t1 one_v1 1.0
 x200_v1_t1 teammax_t1 1.0
 x200_v1_t1 teammin_t1 -1.0
 x200_v1_t1 slots_t1 -1.0
 x200_v1_t1 window_x200 1.0
 x200_v1_t1 bottleneck_x200 0.647531116992591
 x201_v1_t1 obj 0.1521409351522817
 x201_v1_t1 one_v1 1.0
 x201_v1_t1 teammax_t1 1.0
 x201_v1_t1 teammin_t1 -1.0
 x201_v1_t1 slots_t1 -1.0
 x201_v1_t1 window_x201 1.0
 x201_v1_t1 bottleneck_x201 0.6482603195831405
 x202_v1_t1 obj 0.1980110659158198
 x202_v1_t1 one_v1 1.0
 x202_v1_t1 teammax_t1 1.0
 x202_v1_t1 teammin_t1 -1.0
 x202_v1_t1 slots_t1 -1.0
 x202_v1_t1 window_x202 1.0
 x202_v1_t1 bottleneck_x202 0.6993038473576514
 x203_v1_t1 obj 0.14504951770021532
 x203_v1_t1 one_v1 1.0
 x203_v1_t1 teammax_t1 1.0
 x203_v1_t1 teammin_t1 -1.0
 x203_v1_t1 slots_t1 -1.0
 x203_v1_t1 window_x203 1.0
 x203_v1_t1 bottleneck_x203 0.7190492990307339
 x204_v1_t1 obj 0.14756700765471023
 x204_v1_t1 one_v1 1.0
 x204_v1_t1 teammax_t1 1.0
 x204_v1_t1 teammin_t1 -1.0
 x204_v1_t1 slots_t1 -1.0
 x204_v1_t1 window_x204 1.0
 x204_v1_t1 bottleneck_x204 0.7197785016212833
 x205_v2_t1 obj 0.27342963546970744
 x205_v2_t1 one_v2 1.0
 x205_v2_t1 teammax_t1 1.0
 x205_v2_t1 teammin_t1 -1.0
 x205_v2_t1 slots_t1 -1.0
 x205_v2_t1 window_x205 1.0
 x205_v2_t1 bottleneck_x205 0.5500386376182261
 x206_v2_t1 obj 0.27655132301328117
 x206_v2_t1 one_v2 1.0
 x206_v2_t1 teammax_t1 1.0
 x206_v2_t1 teammin_t1 -1.0
 x206_v2_t1 slots_t1 -1.0
 x206_v2_t1 window_x206 1.0
 x206_v2_t1 bottleneck_x206 0.5509853216831502
 x207_v2_t1 obj 0.3735673501906014
 x207_v2_t1 one_v2 1.0
 x207_v2_t1 teammax_t1 1.0
 x207_v2_t1 teammin_t1 -1.0
 x207_v2_t1 slots_t1 -1.0
 x207_v2_t1 window_x207 1.0
 x207_v2_t1 bottleneck_x207 0.5509853216831502
 x208_v2_t1 obj 0.531885334990883
 x208_v2_t1 one_v2 1.0
 x208_v2_t1 teammax_t1 1.0
 x208_v2_t1 teammin_t1 -1.0
 x208_v2_t1 slots_t1 -1.0
 x208_v2_t1 window_x208 1.0
 x208_v2_t1 bottleneck_x208 0.7395913741455257
 x209_v2_t1 obj 0.5350070225344566
 x209_v2_t1 one_v2 1.0
 x209_v2_t1 teammax_t1 1.0
 x209_v2_t1 teammin_t1 -1.0
 x209_v2_t1 slots_t1 -1.0
 x209_v2_t1 window_x209 1.0
 x209_v2_t1 bottleneck_x209 0.7405380582104496
 x210_v3_t1 obj 0.2571877134551621
 x210_v3_t1 one_v3 1.0
 x210_v3_t1 teammax_t1 1.0
 x210_v3_t1 teammin_t1 -1.0
 x210_v3_t1 slots_t1 -1.0
 x210_v3_t1 window_x210 1.0
 x210_v3_t1 bottleneck_x210 0.40952047517506995
 x211_v3_t1 obj 0.2595173310249932
 x211_v3_t1 one_v3 1.0
 x211_v3_t1 teammax_t1 1.0
 x211_v3_t1 teammin_t1 -1.0
 x211_v3_t1 slots_t1 -1.0
 x211_v3_t1 window_x211 1.0
 x211_v3_t1 bottleneck_x211 0.4101706076051984
 x212_v3_t1 obj 0.43304664228880463
 x212_v3_t1 one_v3 1.0
 x212_v3_t1 teammax_t1 1.0
 x212_v3_t1 teammin_t1 -1.0
 x212_v3_t1 slots_t1 -1.0
 x212_v3_t1 window_x212 1.0
 x212_v3_t1 bottleneck_x212 0.45779814483877673
 x213_v3_t1 obj 0.43304664228880463
 x213_v3_t1 one_v3 1.0
 x213_v3_t1 teammax_t1 1.0
 x213_v3_t1 teammin_t1 -1.0
 x213_v3_t1 slots_t1 -1.0
 x213_v3_t1 window_x213 1.0
 x213_v3_t1 bottleneck_x213 0.45779814483877673
 x214_v3_t1 obj 0.4025153026620414
 x214_v3_t1 one_v3 1.0
 x214_v3_t1 teammax_t1 1.0
 x214_v3_t1 teammin_t1 -1.0
 x214_v3_t1 slots_t1 -1.0
 x214_v3_t1 window_x214 1.0
 x214_v3_t1 bottleneck_x214 0.47996182869607146
 x215_v4_t1 obj 0.34746349907162566
 x215_v4_t1 one_v4 1.0
 x215_v4_t1 teammax_t1 1.0
 x215_v4_t1 teammin_t1 -1.0
 x215_v4_t1 slots_t1 -1.0
 x215_v4_t1 window_x215 1.0
 x215_v4_t1 bottleneck_x215 0.501702232202228
 x216_v4_t1 obj 0.14297608631689254
 x216_v4_t1 one_v4 1.0
 x216_v4_t1 teammax_t1 1.0
 x216_v4_t1 teammin_t1 -1.0
 x216_v4_t1 slots_t1 -1.0
 x216_v4_t1 window_x216 1.0
 x216_v4_t1 bottleneck_x216 0.7211656805774103
 x217_v4_t1 obj 0.14537738442733386
 x217_v4_t1 one_v4 1.0
 x217_v4_t1 teammax_t1 1.0
 x217_v4_t1 teammin_t1 -1.0
 x217_v4_t1 slots_t1 -1.0
 x217_v4_t1 window_x217 1.0
 x217_v4_t1 bottleneck_x217 0.7218574881633161
 x218_v4_t1 obj 0.1891304322325548
 x218_v4_t1 one_v4 1.0
 x218_v4_t1 teammax_t1 1.0
 x218_v4_t1 teammin_t1 -1.0
 x218_v4_t1 slots_t1 -1.0
 x218_v4_t1 window_x218 1.0
 x218_v4_t1 bottleneck_x218 0.7702833991288779
 x219_v4_t1 obj 0.20324529608580066
 x219_v4_t1 one_v4 1.0
 x219_v4_t1 teammax_t1 1.0
 x219_v4_t1 teammin_t1 -1.0
 x219_v4_t1 slots_t1 -1.0
 x219_v4_t1 window_x219 1.0
 x219_v4_t1 bottleneck_x219 0.8143814219430605
 x220_v5_t1 obj 0.16430499954266278
 x220_v5_t1 one_v5 1.0
 x220_v5_t1 teammax_t1 1.0
 x220_v5_t1 teammin_t1 -1.0
 x220_v5_t1 slots_t1 -1.0
 x220_v5_t1 window_x220 1.0
 x220_v5_t1 bottleneck_x220 0.783361155417848
 x221_v5_t1 obj 0.16704332194930638
 x221_v5_t1 one_v5 1.0
 x221_v5_t1 teammax_t1 1.0
 x221_v5_t1 teammin_t1 -1.0
 x221_v5_t1 slots_t1 -1.0
 x221_v5_t1 window_x221 1.0
 x221_v5_t1 bottleneck_x221 0.7841106136359127
 x222_v5_t1 obj 0.21729815315982184
 x222_v5_t1 one_v5 1.0
 x222_v5_t1 teammax_t1 1.0
 x222_v5_t1 teammin_t1 -1.0
 x222_v5_t1 slots_t1 -1.0
 x222_v5_t1 window_x222 1.0
 x222_v5_t1 bottleneck_x222 0.83692922981464
 x223_v5_t1 obj 0.2333940505363303
 x223_v5_t1 one_v5 1.0
 x223_v5_t1 teammax_t1 1.0
 x223_v5_t1 teammin_t1 -1.0
 x223_v5_t1 slots_t1 -1.0
 x223_v5_t1 window_x223 1.0
 x223_v5_t1 bottleneck_x223 0.8847020878633379
 x224_v5_t1 obj 0.2361323729429739
 x224_v5_t1 one_v5 1.0
 x224_v5_t1 teammax_t1 1.0
 x224_v5_t1 teammin_t1 -1.0
 x224_v5_t1 slots_t1 -1.0
 x224_v5_t1 window_x224 1.0
 x224_v5_t1 bottleneck_x224 0.8854515460814025
 x225_v6_t1 obj 0.2472003152152194
 x225_v6_t1 one_v6 1.0
 x225_v6_t1 teammax_t1 1.0
 x225_v6_t1 teammin_t1 -1.0
 x225_v6_t1 slots_t1 -1.0
 x225_v6_t1 window_x225 1.0
 x225_v6_t1 bottleneck_x225 0.6505523136307753
 x226_v6_t1 obj 0.24938331349743875
 x226_v6_t1 one_v6 1.0
 x226_v6_t1 teammax_t1 1.0
 x226_v6_t1 teammin_t1 -1.0
 x226_v6_t1 slots_t1 -1.0
 x226_v6_t1 window_x226 1.0
 x226_v6_t1 bottleneck_x226 0.6511586169083107
 x227_v6_t1 obj 0.24737622760333547
 x227_v6_t1 one_v6 1.0
 x227_v6_t1 teammax_t1 1.0
 x227_v6_t1 teammin_t1 -1.0
 x227_v6_t1 slots_t1 -1.0
 x227_v6_t1 window_x227 1.0
 x227_v6_t1 bottleneck_x227 0.6577118730766204
 x228_v6_t1 obj 0.24955922588555488
 x228_v6_t1 one_v6 1.0
 x228_v6_t1 teammax_t1 1.0
 x228_v6_t1 teammin_t1 -1.0
 x228_v6_t1 slots_t1 -1.0
 x228_v6_t1 window_x228 1.0
 x228_v6_t1 bottleneck_x228 0.6583181763541559
 x229_v6_t1 obj 0.8165527893161116
 x229_v6_t1 one_v6 1.0
 x229_v6_t1 teammax_t1 1.0
 x229_v6_t1 teammin_t1 -1.0
 x229_v6_t1 slots_t1 -1.0
 x229_v6_t1 window_x229 1.0
 x229_v6_t1 bottleneck_x229 0.5161537353800804
 x230_v0_t2 obj 0.6615174273460573
 x230_v0_t2 one_v0 1.0
 x230_v0_t2 teammax_t2 1.0
 x230_v0_t2 teammin_t2 -1.0
 x230_v0_t2 slots_t2 -1.0
 x230_v0_t2 window_x230 1.0
 x230_v0_t2 bottleneck_x230 0.8108486521477237
 x231_v0_t2 obj 0.6948918900040748
 x231_v0_t2 one_v0 1.0
 x231_v0_t2 teammax_t2 1.0
 x231_v0_t2 teammin_t2 -1.0
 x231_v0_t2 slots_t2 -1.0
 x231_v0_t2 window_x231 1.0
 x231_v0_t2 bottleneck_x231 0.8137292949807836
 x232_v0_t2 obj 0.6875165362376352
 x232_v0_t2 one_v0 1.0
 x232_v0_t2 teammax_t2 1.0
 x232_v0_t2 teammin_t2 -1.0
 x232_v0_t2 slots_t2 -1.0
 x232_v0_t2 window_x232 1.0
 x232_v0_t2 bottleneck_x232 0.8168823517084567
 x233_v0_t2 obj 0.7269253332983535
 x233_v0_t2 one_v0 1.0
 x233_v0_t2 teammax_t2 1.0
 x233_v0_t2 teammin_t2 -1.0
 x233_v0_t2 slots_t2 -1.0
 x233_v0_t2 window_x233 1.0
 x233_v0_t2 bottleneck_x233 0.8156766264654993
 x234_v0_t2 obj 0.7208909988956532
 x234_v0_t2 one_v0 1.0
 x234_v0_t2 teammax_t2 1.0
 x234_v0_t2 teammin_t2 -1.0
 x234_v0_t2 slots_t2 -1.0
 x234_v0_t2 window_x234 1.0
 x234_v0_t2 bottleneck_x234 0.8197629945415165
 x235_v1_t2 obj 0.28256296129830943
 x235_v1_t2 one_v1 1.0
 x235_v1_t2 teammax_t2 1.0
 x235_v1_t2 teammin_t2 -1.0
 x235_v1_t2 slots_t2 -1.0
 x235_v1_t2 window_x235 1.0
 x235_v1_t2 bottleneck_x235 0.5847783381883798
 x236_v1_t2 obj 0.31191679391783306
 x236_v1_t2 one_v1 1.0
 x236_v1_t2 teammax_t2 1.0
 x236_v1_t2 teammin_t2 -1.0
 x236_v1_t2 slots_t2 -1.0
 x236_v1_t2 window_x236 1.0
 x236_v1_t2 bottleneck_x236 0.5910566471907642
 x237_v1_t2 obj 0.27798903380073803
 x237_v1_t2 one_v1 1.0
 x237_v1_t2 teammax_t2 1.0
 x237_v1_t2 teammin_t2 -1.0
 x237_v1_t2 slots_t2 -1.0
 x237_v1_t2 window_x237 1.0
 x237_v1_t2 bottleneck_x237 0.6562965202265229
 x238_v1_t2 obj 0.30734286642026154
 x238_v1_t2 one_v1 1.0
 x238_v1_t2 teammax_t2 1.0
 x238_v1_t2 teammin_t2 -1.0
 x238_v1_t2 slots_t2 -1.0
 x238_v1_t2 window_x238 1.0
 x238_v1_t2 bottleneck_x238 0.6625748292289072
 x239_v1_t2 obj 0.25544821968876336
 x239_v1_t2 one_v1 1.0
 x239_v1_t2 teammax_t2 1.0
 x239_v1_t2 teammin_t2 -1.0
 x239_v1_t2 slots_t2 -1.0
 x239_v1_t2 window_x239 1.0
 x239_v1_t2 bottleneck_x239 0.5859779969209282
 x240_v2_t2 obj 0.4687798085766989
 x240_v2_t2 one_v2 1.0
 x240_v2_t2 teammax_t2 1.0
 x240_v2_t2 teammin_t2 -1.0
 x240_v2_t2 slots_t2 -1.0
 x240_v2_t2 window_x240 1.0
 x240_v2_t2 bottleneck_x240 0.8171657040646515
 x241_v2_t2 obj 0.5051785610249082
 x241_v2_t2 one_v2 1.0
 x241_v2_t2 teammax_t2 1.0
 x241_v2_t2 teammin_t2 -1.0
 x241_v2_t2 slots_t2 -1.0
 x241_v2_t2 window_x241 1.0
 x241_v2_t2 bottleneck_x241 0.825316491190554
 x242_v2_t2 obj 0.5603508769099145
 x242_v2_t2 one_v2 1.0
 x242_v2_t2 teammax_t2 1.0
 x242_v2_t2 teammin_t2 -1.0
 x242_v2_t2 slots_t2 -1.0
 x242_v2_t2 window_x242 1.0
 x242_v2_t2 bottleneck_x242 0.8236877044588394
 x243_v2_t2 obj 0.593492091005177
 x243_v2_t2 one_v2 1.0
 x243_v2_t2 teammax_t2 1.0
 x243_v2_t2 teammin_t2 -1.0
 x243_v2_t2 slots_t2 -1.0
 x243_v2_t2 window_x243 1.0
 x243_v2_t2 bottleneck_x243 0.8199904936163556
 x244_v2_t2 obj 0.43515752898086174
 x244_v2_t2 one_v2 1.0
 x244_v2_t2 teammax_t2 1.0
 x244_v2_t2 teammin_t2 -1.0
 x244_v2_t2 slots_t2 -1.0
 x244_v2_t2 window_x244 1.0
 x244_v2_t2 bottleneck_x244 0.8187231557525212
 x245_v3_t2 obj 0.7798981530978863
 x245_v3_t2 one_v3 1.0
 x245_v3_t2 teammax_t2 1.0
 x245_v3_t2 teammin_t2 -1.0
 x245_v3_t2 slots_t2 -1.0
 x245_v3_t2 window_x245 1.0
 x245_v3_t2 bottleneck_x245 0.4519283815260157
 x246_v3_t2 obj 0.4029714247290363
 x246_v3_t2 one_v3 1.0
 x246_v3_t2 teammax_t2 1.0
 x246_v3_t2 teammin_t2 -1.0
 x246_v3_t2 slots_t2 -1.0
 x246_v3_t2 window_x246 1.0
 x246_v3_t2 bottleneck_x246 0.5929691834575547
 x247_v3_t2 obj 0.43013467282471474
 x247_v3_t2 one_v3 1.0
 x247_v3_t2 teammax_t2 1.0
 x247_v3_t2 teammin_t2 -1.0
 x247_v3_t2 slots_t2 -1.0
 x247_v3_t2 window_x247 1.0
 x247_v3_t2 bottleneck_x247 0.5985667119657045
 x248_v3_t2 obj 0.4713080428881526
 x248_v3_t2 one_v3 1.0
 x248_v3_t2 teammax_t2 1.0
 x248_v3_t2 teammin_t2 -1.0
 x248_v3_t2 slots_t2 -1.0
 x248_v3_t2 window_x248 1.0
 x248_v3_t2 bottleneck_x248 0.5974481475836837
 x249_v3_t2 obj 0.49604029221297513
 x249_v3_t2 one_v3 1.0
 x249_v3_t2 teammax_t2 1.0
 x249_v3_t2 teammin_t2 -1.0
 x249_v3_t2 slots_t2 -1.0
 x249_v3_t2 window_x249 1.0
 x249_v3_t2 bottleneck_x249 0.5949090991737852
 x250_v4_t2 obj 0.2697799324435449
 x250_v4_t2 one_v4 1.0
 x250_v4_t2 teammax_t2 1.0
 x250_v4_t2 teammin_t2 -1.0
 x250_v4_t2 slots_t2 -1.0
 x250_v4_t2 window_x250 1.0
 x250_v4_t2 bottleneck_x250 0.6616309929939279
 x251_v4_t2 obj 0.2977789727883213
 x251_v4_t2 one_v4 1.0
 x251_v4_t2 teammax_t2 1.0
 x251_v4_t2 teammin_t2 -1.0
 x251_v4_t2 slots_t2 -1.0
 x251_v4_t2 window_x251 1.0
 x251_v4_t2 bottleneck_x251 0.6675873374320873
 x252_v4_t2 obj 0.2439166404467471
 x252_v4_t2 one_v4 1.0
 x252_v4_t2 teammax_t2 1.0
 x252_v4_t2 teammin_t2 -1.0
 x252_v4_t2 slots_t2 -1.0
 x252_v4_t2 window_x252 1.0
 x252_v4_t2 bottleneck_x252 0.6627691307658327
 x253_v4_t2 obj 0.36368473357859005
 x253_v4_t2 one_v4 1.0
 x253_v4_t2 teammax_t2 1.0
 x253_v4_t2 teammin_t2 -1.0
 x253_v4_t2 slots_t2 -1.0
 x253_v4_t2 window_x253 1.0
 x253_v4_t2 bottleneck_x253 0.9211399986532428
 x254_v4_t2 obj 0.38917797519033065
 x254_v4_t2 one_v4 1.0
 x254_v4_t2 teammax_t2 1.0
 x254_v4_t2 teammin_t2 -1.0
 x254_v4_t2 slots_t2 -1.0
 x254_v4_t2 window_x254 1.0
 x254_v4_t2 bottleneck_x254 0.9184381907298892
 x255_v5_t2 obj 0.3089058767046348
 x255_v5_t2 one_v5 1.0
 x255_v5_t2 teammax_t2 1.0
 x255_v5_t2 teammin_t2 -1.0
 x255_v5_t2 slots_t2 -1.0
 x255_v5_t2 window_x255 1.0
 x255_v5_t2 bottleneck_x255 0.7188652438690756
 x256_v5_t2 obj 0.34083460692236217
 x256_v5_t2 one_v5 1.0
 x256_v5_t2 teammax_t2 1.0
 x256_v5_t2 teammin_t2 -1.0
 x256_v5_t2 slots_t2 -1.0
 x256_v5_t2 window_x256 1.0
 x256_v5_t2 bottleneck_x256 0.7253179503437484
 x257_v5_t2 obj 0.2794126489889882
 x257_v5_t2 one_v5 1.0
 x257_v5_t2 teammax_t2 1.0
 x257_v5_t2 teammin_t2 -1.0
 x257_v5_t2 slots_t2 -1.0
 x257_v5_t2 window_x257 1.0
 x257_v5_t2 bottleneck_x257 0.7200982264553057
 x258_v5_t2 obj 0.4159902990516161
 x258_v5_t2 one_v5 1.0
 x258_v5_t2 teammax_t2 1.0
 x258_v5_t2 teammin_t2 -1.0
 x258_v5_t2 slots_t2 -1.0
 x258_v5_t2 window_x258 1.0
 x258_v5_t2 bottleneck_x258 1.0
 x259_v5_t2 obj 0.4450615394860571
 x259_v5_t2 one_v5 1.0
 x259_v5_t2 teammax_t2 1.0
 x259_v5_t2 teammin_t2 -1.0
 x259_v5_t2 slots_t2 -1.0
 x259_v5_t2 window_x259 1.0
 x259_v5_t2 bottleneck_x259 0.997073041416367
 x260_v6_t2 obj 0.44784453999858115
 x260_v6_t2 one_v6 1.0
 x260_v6_t2 teammax_t2 1.0
 x260_v6_t2 teammin_t2 -1.0
 x260_v6_t2 slots_t2 -1.0
 x260_v6_t2 window_x260 1.0
 x260_v6_t2 bottleneck_x260 0.8258107047534151
 x261_v6_t2 obj 0.4710202141910722
 x261_v6_t2 one_v6 1.0
 x261_v6_t2 teammax_t2 1.0
 x261_v6_t2 teammin_t2 -1.0
 x261_v6_t2 slots_t2 -1.0
 x261_v6_t2 window_x261 1.0
 x261_v6_t2 bottleneck_x261 0.8234428281464311
 x262_v6_t2 obj 0.44802045238669724
 x262_v6_t2 one_v6 1.0
 x262_v6_t2 teammax_t2 1.0
 x262_v6_t2 teammin_t2 -1.0
 x262_v6_t2 slots_t2 -1.0
 x262_v6_t2 window_x262 1.0
 x262_v6_t2 bottleneck_x262 0.8329702641992603
 x263_v6_t2 obj 0.4711961265791884
 x263_v6_t2 one_v6 1.0
 x263_v6_t2 teammax_t2 1.0
 x263_v6_t2 teammin_t2 -1.0
 x263_v6_t2 slots_t2 -1.0
 x263_v6_t2 window_x263 1.0
 x263_v6_t2 bottleneck_x263 0.8306023875922763
 x264_v6_t2 obj 0.6405965525173254
 x264_v6_t2 one_v6 1.0
 x264_v6_t2 teammax_t2 1.0
 x264_v6_t2 teammin_t2 -1.0
 x264_v6_t2 slots_t2 -1.0
 x264_v6_t2 window_x264 1.0
 x264_v6_t2 bottleneck_x264 0.8526803959397479
 x265_v0_t3 obj 0.5541747929422676
 x265_v0_t3 one_v0 1.0
 x265_v0_t3 teammax_t3 1.0
 x265_v0_t3 teammin_t3 -1.0
 x265_v0_t3 slots_t3 -1.0
 x265_v0_t3 window_x265 1.0
 x265_v0_t3 bottleneck_x265 0.6770649490593553
 x266_v0_t3 obj 0.557665190891196
 x266_v0_t3 one_v0 1.0
 x266_v0_t3 teammax_t3 1.0
 x266_v0_t3 teammin_t3 -1.0
 x266_v0_t3 slots_t3 -1.0
 x266_v0_t3 window_x266 1.0
 x266_v0_t3 bottleneck_x266 0.6929823533305506
 x267_v0_t3 obj 0.5875492556002851
 x267_v0_t3 one_v0 1.0
 x267_v0_t3 teammax_t3 1.0
 x267_v0_t3 teammin_t3 -1.0
 x267_v0_t3 slots_t3 -1.0
 x267_v0_t3 window_x267 1.0
 x267_v0_t3 bottleneck_x267 0.6799455918924151
 x268_v0_t3 obj 0.5567557165102486
 x268_v0_t3 one_v0 1.0
 x268_v0_t3 teammax_t3 1.0
 x268_v0_t3 teammin_t3 -1.0
 x268_v0_t3 slots_t3 -1.0
 x268_v0_t3 window_x268 1.0
 x268_v0_t3 bottleneck_x268 0.693139470097749
 x269_v0_t3 obj 0.5910396535492136
 x269_v0_t3 one_v0 1.0
 x269_v0_t3 teammax_t3 1.0
 x269_v0_t3 teammin_t3 -1.0
 x269_v0_t3 slots_t3 -1.0
 x269_v0_t3 window_x269 1.0
 x269_v0_t3 bottleneck_x269 0.6958629961636105
 x270_v1_t3 obj 0.1295388470395225
 x270_v1_t3 one_v1 1.0
 x270_v1_t3 teammax_t3 1.0
 x270_v1_t3 teammin_t3 -1.0
 x270_v1_t3 slots_t3 -1.0
 x270_v1_t3 window_x270 1.0
 x270_v1_t3 bottleneck_x270 0.5669956508496303
 x271_v1_t3 obj 0.12496491954195109
 x271_v1_t3 one_v1 1.0
 x271_v1_t3 teammax_t3 1.0
 x271_v1_t3 teammin_t3 -1.0
 x271_v1_t3 slots_t3 -1.0
 x271_v1_t3 window_x271 1.0
 x271_v1_t3 bottleneck_x271 0.6385138328877734
 x272_v1_t3 obj 0.18597061047333988
 x272_v1_t3 one_v1 1.0
 x272_v1_t3 teammax_t3 1.0
 x272_v1_t3 teammin_t3 -1.0
 x272_v1_t3 slots_t3 -1.0
 x272_v1_t3 window_x272 1.0
 x272_v1_t3 bottleneck_x272 0.7140837879336971
 x273_v1_t3 obj 0.18991138235116242
 x273_v1_t3 one_v1 1.0
 x273_v1_t3 teammax_t3 1.0
 x273_v1_t3 teammin_t3 -1.0
 x273_v1_t3 slots_t3 -1.0
 x273_v1_t3 window_x273 1.0
 x273_v1_t3 bottleneck_x273 0.7306464923780491
 x274_v1_t3 obj 0.18888455643718946
 x274_v1_t3 one_v1 1.0
 x274_v1_t3 teammax_t3 1.0
 x274_v1_t3 teammin_t3 -1.0
 x274_v1_t3 slots_t3 -1.0
 x274_v1_t3 window_x274 1.0
 x274_v1_t3 bottleneck_x274 0.7308099787439177
 x275_v2_t3 obj 0.3185001204113933
 x275_v2_t3 one_v2 1.0
 x275_v2_t3 teammax_t3 1.0
 x275_v2_t3 teammin_t3 -1.0
 x275_v2_t3 slots_t3 -1.0
 x275_v2_t3 window_x275 1.0
 x275_v2_t3 bottleneck_x275 0.636440350769838
 x276_v2_t3 obj 0.3233866775398933
 x276_v2_t3 one_v2 1.0
 x276_v2_t3 teammax_t3 1.0
 x276_v2_t3 teammin_t3 -1.0
 x276_v2_t3 slots_t3 -1.0
 x276_v2_t3 window_x276 1.0
 x276_v2_t3 bottleneck_x276 0.6579428091712772
 x277_v2_t3 obj 0.3221134134065668
 x277_v2_t3 one_v2 1.0
 x277_v2_t3 teammax_t3 1.0
 x277_v2_t3 teammin_t3 -1.0
 x277_v2_t3 slots_t3 -1.0
 x277_v2_t3 window_x277 1.0
 x277_v2_t3 bottleneck_x277 0.6581550546287207
 x278_v2_t3 obj 0.2794414523290035
 x278_v2_t3 one_v2 1.0
 x278_v2_t3 teammax_t3 1.0
 x278_v2_t3 teammin_t3 -1.0
 x278_v2_t3 slots_t3 -1.0
 x278_v2_t3 window_x278 1.0
 x278_v2_t3 bottleneck_x278 0.7945306241784599
 x279_v2_t3 obj 0.576955819932569
 x279_v2_t3 one_v2 1.0
 x279_v2_t3 teammax_t3 1.0
 x279_v2_t3 teammin_t3 -1.0
 x279_v2_t3 slots_t3 -1.0
 x279_v2_t3 window_x279 1.0
 x279_v2_t3 bottleneck_x279 0.8259930872971373
 x280_v3_t3 obj 0.2908224037101515
 x280_v3_t3 one_v3 1.0
 x280_v3_t3 teammax_t3 1.0
 x280_v3_t3 teammin_t3 -1.0
 x280_v3_t3 slots_t3 -1.0
 x280_v3_t3 window_x280 1.0
 x280_v3_t3 bottleneck_x280 0.46885659143581526
 x281_v3_t3 obj 0.29446908813440525
 x281_v3_t3 one_v3 1.0
 x281_v3_t3 teammax_t3 1.0
 x281_v3_t3 teammin_t3 -1.0
 x281_v3_t3 slots_t3 -1.0
 x281_v3_t3 window_x281 1.0
 x281_v3_t3 bottleneck_x281 0.48362333997656276
 x282_v3_t3 obj 0.2935188910199825
 x282_v3_t3 one_v3 1.0
 x282_v3_t3 teammax_t3 1.0
 x282_v3_t3 teammin_t3 -1.0
 x282_v3_t3 slots_t3 -1.0
 x282_v3_t3 window_x282 1.0
 x282_v3_t3 bottleneck_x282 0.4837690989051685
 x283_v3_t3 obj 0.46685036119680795
 x283_v3_t3 one_v3 1.0
 x283_v3_t3 teammax_t3 1.0
 x283_v3_t3 teammin_t3 -1.0
 x283_v3_t3 slots_t3 -1.0
 x283_v3_t3 window_x283 1.0
 x283_v3_t3 bottleneck_x283 0.5170452477240415
 x284_v3_t3 obj 0.26167414394717403
 x284_v3_t3 one_v3 1.0
 x284_v3_t3 teammax_t3 1.0
 x284_v3_t3 teammin_t3 -1.0
 x284_v3_t3 slots_t3 -1.0
 x284_v3_t3 window_x284 1.0
 x284_v3_t3 bottleneck_x284 0.5774246105236641
 x285_v4_t3 obj 0.12381846961208666
 x285_v4_t3 one_v4 1.0
 x285_v4_t3 teammax_t3 1.0
 x285_v4_t3 teammin_t3 -1.0
 x285_v4_t3 slots_t3 -1.0
 x285_v4_t3 window_x285 1.0
 x285_v4_t3 bottleneck_x285 0.6447602383392168
 x286_v4_t3 obj 0.17764569011818931
 x286_v4_t3 one_v4 1.0
 x286_v4_t3 teammax_t3 1.0
 x286_v4_t3 teammin_t3 -1.0
 x286_v4_t3 slots_t3 -1.0
 x286_v4_t3 window_x286 1.0
 x286_v4_t3 bottleneck_x286 0.7843053940343571
 x287_v4_t3 obj 0.18140458021703543
 x287_v4_t3 one_v4 1.0
 x287_v4_t3 teammax_t3 1.0
 x287_v4_t3 teammin_t3 -1.0
 x287_v4_t3 slots_t3 -1.0
 x287_v4_t3 window_x287 1.0
 x287_v4_t3 bottleneck_x287 0.8000187290200242
 x288_v4_t3 obj 0.18042514626832282
 x288_v4_t3 one_v4 1.0
 x288_v4_t3 teammax_t3 1.0
 x288_v4_t3 teammin_t3 -1.0
 x288_v4_t3 slots_t3 -1.0
 x288_v4_t3 window_x288 1.0
 x288_v4_t3 bottleneck_x288 0.8001738314696946
 x289_v4_t3 obj 0.1410884959232079
 x289_v4_t3 one_v4 1.0
 x289_v4_t3 teammax_t3 1.0
 x289_v4_t3 teammin_t3 -1.0
 x289_v4_t3 slots_t3 -1.0
 x289_v4_t3 window_x289 1.0
 x289_v4_t3 bottleneck_x289 0.6447602383392168
 x290_v5_t3 obj 0.1428195992943757
 x290_v5_t3 one_v5 1.0
 x290_v5_t3 teammax_t3 1.0
 x290_v5_t3 teammin_t3 -1.0
 x290_v5_t3 slots_t3 -1.0
 x290_v5_t3 window_x290 1.0
 x290_v5_t3 bottleneck_x290 0.7009458056258405
 x291_v5_t3 obj 0.20384051264940478
 x291_v5_t3 one_v5 1.0
 x291_v5_t3 teammax_t3 1.0
 x291_v5_t3 teammin_t3 -1.0
 x291_v5_t3 slots_t3 -1.0
 x291_v5_t3 window_x291 1.0
 x291_v5_t3 bottleneck_x291 0.8517625116628738
 x292_v5_t3 obj 0.20812696627089597
 x292_v5_t3 one_v5 1.0
 x292_v5_t3 teammax_t3 1.0
 x292_v5_t3 teammin_t3 -1.0
 x292_v5_t3 slots_t3 -1.0
 x292_v5_t3 window_x292 1.0
 x292_v5_t3 bottleneck_x292 0.8687852912306799
 x293_v5_t3 obj 0.20701006790832888
 x293_v5_t3 one_v5 1.0
 x293_v5_t3 teammax_t3 1.0
 x293_v5_t3 teammin_t3 -1.0
 x293_v5_t3 slots_t3 -1.0
 x293_v5_t3 window_x293 1.0
 x293_v5_t3 bottleneck_x293 0.8689533188844893
 x294_v5_t3 obj 0.16251348894740872
 x294_v5_t3 one_v5 1.0
 x294_v5_t3 teammax_t3 1.0
 x294_v5_t3 teammin_t3 -1.0
 x294_v5_t3 slots_t3 -1.0
 x294_v5_t3 window_x294 1.0
 x294_v5_t3 bottleneck_x294 0.7009458056258405
 x295_v6_t3 obj 0.278718136852762
 x295_v6_t3 one_v6 1.0
 x295_v6_t3 teammax_t3 1.0
 x295_v6_t3 teammin_t3 -1.0
 x295_v6_t3 slots_t3 -1.0
 x295_v6_t3 window_x295 1.0
 x295_v6_t3 bottleneck_x295 0.7058882422784366
 x296_v6_t3 obj 0.27889404924087824
 x296_v6_t3 one_v6 1.0
 x296_v6_t3 teammax_t3 1.0
 x296_v6_t3 teammin_t3 -1.0
 x296_v6_t3 slots_t3 -1.0
 x296_v6_t3 window_x296 1.0
 x296_v6_t3 bottleneck_x296 0.7130478017242818
 x297_v6_t3 obj 0.2821353096698948
 x297_v6_t3 one_v6 1.0
 x297_v6_t3 teammax_t3 1.0
 x297_v6_t3 teammin_t3 -1.0
 x297_v6_t3 slots_t3 -1.0
 x297_v6_t3 window_x297 1.0
 x297_v6_t3 bottleneck_x297 0.7196594796816056
 x298_v6_t3 obj 0.28231122205801096
 x298_v6_t3 one_v6 1.0
 x298_v6_t3 teammax_t3 1.0
 x298_v6_t3 teammin_t3 -1.0
 x298_v6_t3 slots_t3 -1.0
 x298_v6_t3 window_x298 1.0
 x298_v6_t3 bottleneck_x298 0.7268190391274508
 x299_v6_t3 obj 0.2812449151710651
 x299_v6_t3 one_v6 1.0
 x299_v6_t3 teammax_t3 1.0
 x299_v6_t3 teammin_t3 -1.0
 x299_v6_t3 slots_t3 -1.0
 x299_v6_t3 window_x299 1.0
 x299_v6_t3 bottleneck_x299 0.7197954121655862
 y0 obj -2.0
 y0 teammax_t0 -7.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.0
 y1 teammax_t1 -7.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.0
 y2 teammax_t2 -7.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -4.0
 y3 teammax_t3 -7.0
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
 tot_t0_0 window_x186 -1.0
 tot_t0_0 window_x187 -1.0
 tot_t0_0 window_x188 -1.0
 tot_t0_0 window_x189 -1.0
 tot_t0_0 window_x190 -1.0
 tot_t0_0 window_x191 -1.0
 tot_t0_0 window_x192 -1.0
 tot_t0_0 window_x193 -1.0
 tot_t0_0 window_x194 -1.0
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
 tot_t1_0 window_x226 -1.0
 tot_t1_0 window_x227 -1.0
 tot_t1_0 window_x228 -1.0
 tot_t1_0 window_x229 -1.0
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
 tot_t2_0 window_x240 -1.0
 tot_t2_0 window_x241 -1.0
 tot_t2_0 window_x242 -1.0
 tot_t2_0 window_x243 -1.0
 tot_t2_0 window_x244 -1.0
 tot_t2_0 window_x245 -1.0
 tot_t2_0 window_x246 -1.0
 tot_t2_0 window_x247 -1.0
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
 z_t3_6 obj -0.16666666666666666
 z_t3_6 slots_t3 1.0
 z_t3_7 obj -0.14285714285714285
 z_t3_7 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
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
 tot_t3_0 window_x151 -1.0
 tot_t3_0 window_x152 -1.0
 tot_t3_0 window_x153 -1.0
 tot_t3_0 window_x154 -1.0
 tot_t3_0 window_x155 -1.0
 tot_t3_0 window_x156 -1.0
 tot_t3_0 window_x157 -1.0
 tot_t3_0 window_x158 -1.0
 tot_t3_0 window_x159 -1.0
 tot_t3_0 window_x265 -1.0
 tot_t3_0 window_x266 -1.0
 tot_t3_0 window_x267 -1.0
 tot_t3_0 window_x268 -1.0
 tot_t3_0 window_x269 -1.0
 tot_t3_0 window_x270 -1.0
 tot_t3_0 window_x271 -1.0
 tot_t3_0 window_x272 -1.0
 tot_t3_0 window_x273 -1.0
 tot_t3_0 window_x274 -1.0
 tot_t3_0 window_x275 -1.0
 tot_t3_0 window_x276 -1.0
 tot_t3_0 window_x277 -1.0
 tot_t3_0 window_x278 -1.0
 tot_t3_0 window_x279 -1.0
 tot_t3_0 window_x280 -1.0
 tot_t3_0 window_x281 -1.0
 tot_t3_0 window_x282 -1.0
 tot_t3_0 window_x283 -1.0
 tot_t3_0 window_x284 -1.0
 tot_t3_0 window_x285 -1.0
 tot_t3_0 window_x286 -1.0
 tot_t3_0 window_x287 -1.0
 tot_t3_0 window_x288 -1.0
 tot_t3_0 window_x289 -1.0
 tot_t3_0 window_x290 -1.0
 tot_t3_0 window_x291 -1.0
 tot_t3_0 window_x292 -1.0
 tot_t3_0 window_x293 -1.0
 tot_t3_0 window_x294 -1.0
 tot_t3_0 window_x295 -1.0
 tot_t3_0 window_x296 -1.0
 tot_t3_0 window_x297 -1.0
 tot_t3_0 window_x298 -1.0
 tot_t3_0 window_x299 -1.0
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
 bottleneck bottleneck_x265 -1.0
 bottleneck bottleneck_x266 -1.0
 bottleneck bottleneck_x267 -1.0
 bottleneck bottleneck_x268 -1.0
 bottleneck bottleneck_x269 -1.0
 bottleneck bottleneck_x270 -1.0
 bottleneck bottleneck_x271 -1.0
 bottleneck bottleneck_x272 -1.0
 bottleneck bottleneck_x273 -1.0
 bottleneck bottleneck_x274 -1.0
 bottleneck bottleneck_x275 -1.0
 bottleneck bottleneck_x276 -1.0
 bottleneck bottleneck_x277 -1.0
 bottleneck bottleneck_x278 -1.0
 bottleneck bottleneck_x279 -1.0
 bottleneck bottleneck_x280 -1.0
 bottleneck bottleneck_x281 -1.0
 bottleneck bottleneck_x282 -1.0
 bottleneck bottleneck_x283 -1.0
 bottleneck bottleneck_x284 -1.0
 bottleneck bottleneck_x285 -1.0
 bottleneck bottleneck_x286 -1.0
 bottleneck bottleneck_x287 -1.0
 bottleneck bottleneck_x288 -1.0
 bottleneck bottleneck_x289 -1.0
 bottleneck bottleneck_x290 -1.0
 bottleneck bottleneck_x291 -1.0
 bottleneck bottleneck_x292 -1.0
 bottleneck bottleneck_x293 -1.0
 bottleneck bottleneck_x294 -1.0
 bottleneck bottleneck_x295 -1.0
 bottleneck bottleneck_x296 -1.0
 bottleneck bottleneck_x297 -1.0
 bottleneck bottleneck_x298 -1.0
 bottleneck bottleneck_x299 -1.0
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
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v2_t0
 BV bnd x12_v2_t0
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
 BV bnd x15_v3_t0
 BV bnd x16_v3_t0
 BV bnd x17_v3_t0
 BV bnd x18_v4_t0
 BV bnd x19_v4_t0
 BV bnd x20_v4_t0
 BV bnd x21_v4_t0
 BV bnd x22_v4_t0
 BV bnd x23_v4_t0
 BV bnd x24_v5_t0
 BV bnd x25_v5_t0
 BV bnd x26_v5_t0
 BV bnd x27_v5_t0
 BV bnd x28_v5_t0
 BV bnd x29_v5_t0
 BV bnd x30_v5_t0
 BV bnd x31_v5_t0
 BV bnd x32_v6_t0
 BV bnd x33_v6_t0
 BV bnd x34_v6_t0
 BV bnd x35_v6_t0
 BV bnd x36_v6_t0
 BV bnd x37_v6_t0
 BV bnd x38_v6_t0
 BV bnd x39_v6_t0
 BV bnd x40_v6_t0
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v0_t1
 BV bnd x45_v0_t1
 BV bnd x46_v1_t1
 BV bnd x47_v1_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v1_t1
 BV bnd x53_v2_t1
 BV bnd x54_v2_t1
 BV bnd x55_v2_t1
 BV bnd x56_v2_t1
 BV bnd x57_v3_t1
 BV bnd x58_v3_t1
 BV bnd x59_v3_t1
 BV bnd x60_v4_t1
 BV bnd x61_v4_t1
 BV bnd x62_v4_t1
 BV bnd x63_v4_t1
 BV bnd x64_v4_t1
 BV bnd x65_v4_t1
 BV bnd x66_v5_t1
 BV bnd x67_v5_t1
 BV bnd x68_v5_t1
 BV bnd x69_v5_t1
 BV bnd x70_v5_t1
 BV bnd x71_v5_t1
 BV bnd x72_v5_t1
 BV bnd x73_v6_t1
 BV bnd x74_v6_t1
 BV bnd x75_v6_t1
 BV bnd x76_v6_t1
 BV bnd x77_v6_t1
 BV bnd x78_v6_t1
 BV bnd x79_v6_t1
 BV bnd x80_v6_t1
 BV bnd x81_v0_t2
 BV bnd x82_v0_t2
 BV bnd x83_v0_t2
 BV bnd x84_v0_t2
 BV bnd x85_v0_t2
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
 BV bnd x97_v3_t2
 BV bnd x98_v3_t2
 BV bnd x99_v4_t2
 BV bnd x100_v4_t2
 BV bnd x101_v4_t2
 BV bnd x102_v4_t2
 BV bnd x103_v4_t2
 BV bnd x104_v4_t2
 BV bnd x105_v5_t2
 BV bnd x106_v5_t2
 BV bnd x107_v5_t2
 BV bnd x108_v5_t2
 BV bnd x109_v5_t2
 BV bnd x110_v5_t2
 BV bnd x111_v5_t2
 BV bnd x112_v6_t2
 BV bnd x113_v6_t2
 BV bnd x114_v6_t2
 BV bnd x115_v6_t2
 BV bnd x116_v6_t2
 BV bnd x117_v6_t2
 BV bnd x118_v6_t2
 BV bnd x119_v6_t2
 BV bnd x120_v0_t3
 BV bnd x121_v0_t3
 BV bnd x122_v0_t3
 BV bnd x123_v0_t3
 BV bnd x124_v0_t3
 BV bnd x125_v1_t3
 BV bnd x126_v1_t3
 BV bnd x127_v1_t3
 BV bnd x128_v1_t3
 BV bnd x129_v1_t3
 BV bnd x130_v1_t3
 BV bnd x131_v2_t3
 BV bnd x132_v2_t3
 BV bnd x133_v2_t3
 BV bnd x134_v2_t3
 BV bnd x135_v3_t3
 BV bnd x136_v3_t3
 BV bnd x137_v3_t3
 BV bnd x138_v4_t3
 BV bnd x139_v4_t3
 BV bnd x140_v4_t3
 BV bnd x141_v4_t3
 BV bnd x142_v4_t3
 BV bnd x143_v4_t3
 BV bnd x144_v5_t3
 BV bnd x145_v5_t3
 BV bnd x146_v5_t3
 BV bnd x147_v5_t3
 BV bnd x148_v5_t3
 BV bnd x149_v5_t3
 BV bnd x150_v5_t3
 BV bnd x151_v5_t3
 BV bnd x152_v6_t3
 BV bnd x153_v6_t3
 BV bnd x154_v6_t3
 BV bnd x155_v6_t3
 BV bnd x156_v6_t3
 BV bnd x157_v6_t3
 BV bnd x158_v6_t3
 BV bnd x159_v6_t3
 BV bnd x160_v0_t0
 BV bnd x161_v0_t0
 BV bnd x162_v0_t0
 BV bnd x163_v0_t0
 BV bnd x164_v0_t0
 BV bnd x165_v1_t0
 BV bnd x166_v1_t0
 BV bnd x167_v1_t0
 BV bnd x168_v1_t0
 BV bnd x169_v1_t0
 BV bnd x170_v2_t0
 BV bnd x171_v2_t0
 BV bnd x172_v2_t0
 BV bnd x173_v2_t0
 BV bnd x174_v2_t0
 BV bnd x175_v3_t0
 BV bnd x176_v3_t0
 BV bnd x177_v3_t0
 BV bnd x178_v3_t0
 BV bnd x179_v3_t0
 BV bnd x180_v4_t0
 BV bnd x181_v4_t0
 BV bnd x182_v4_t0
 BV bnd x183_v4_t0
 BV bnd x184_v4_t0
 BV bnd x185_v5_t0
 BV bnd x186_v5_t0
 BV bnd x187_v5_t0
 BV bnd x188_v5_t0
 BV bnd x189_v5_t0
 BV bnd x190_v6_t0
 BV bnd x191_v6_t0
 BV bnd x192_v6_t0
 BV bnd x193_v6_t0
 BV bnd x194_v6_t0
 BV bnd x195_v0_t1
 BV bnd x196_v0_t1
 BV bnd x197_v0_t1
 BV bnd x198_v0_t1
 BV bnd x199_v0_t1
 BV bnd x200_v1_t1
 BV bnd x201_v1_t1
 BV bnd x202_v1_t1
 BV bnd x203_v1_t1
 BV bnd x204_v1_t1
 BV bnd x205_v2_t1
 BV bnd x206_v2_t1
 BV bnd x207_v2_t1
 BV bnd x208_v2_t1
 BV bnd x209_v2_t1
 BV bnd x210_v3_t1
 BV bnd x211_v3_t1
 BV bnd x212_v3_t1
 BV bnd x213_v3_t1
 BV bnd x214_v3_t1
 BV bnd x215_v4_t1
 BV bnd x216_v4_t1
 BV bnd x217_v4_t1
 BV bnd x218_v4_t1
 BV bnd x219_v4_t1
 BV bnd x220_v5_t1
 BV bnd x221_v5_t1
 BV bnd x222_v5_t1
 BV bnd x223_v5_t1
 BV bnd x224_v5_t1
 BV bnd x225_v6_t1
 BV bnd x226_v6_t1
 BV bnd x227_v6_t1
 BV bnd x228_v6_t1
 BV bnd x229_v6_t1
 BV bnd x230_v0_t2
 BV bnd x231_v0_t2
 BV bnd x232_v0_t2
 BV bnd x233_v0_t2
 BV bnd x234_v0_t2
 BV bnd x235_v1_t2
 BV bnd x236_v1_t2
 BV bnd x237_v1_t2
 BV bnd x238_v1_t2
 BV bnd x239_v1_t2
 BV bnd x240_v2_t2
 BV bnd x241_v2_t2
 BV bnd x242_v2_t2
 BV bnd x243_v2_t2
 BV bnd x244_v2_t2
 BV bnd x245_v3_t2
 BV bnd x246_v3_t2
 BV bnd x247_v3_t2
 BV bnd x248_v3_t2
 BV bnd x249_v3_t2
 BV bnd x250_v4_t2
 BV bnd x251_v4_t2
 BV bnd x252_v4_t2
 BV bnd x253_v4_t2
 BV bnd x254_v4_t2
 BV bnd x255_v5_t2
 BV bnd x256_v5_t2
 BV bnd x257_v5_t2
 BV bnd x258_v5_t2
 BV bnd x259_v5_t2
 BV bnd x260_v6_t2
 BV bnd x261_v6_t2
 BV bnd x262_v6_t2
 BV bnd x263_v6_t2
 BV bnd x264_v6_t2
 BV bnd x265_v0_t3
 BV bnd x266_v0_t3
 BV bnd x267_v0_t3
 BV bnd x268_v0_t3
 BV bnd x269_v0_t3
 BV bnd x270_v1_t3
 BV bnd x271_v1_t3
 BV bnd x272_v1_t3
 BV bnd x273_v1_t3
 BV bnd x274_v1_t3
 BV bnd x275_v2_t3
 BV bnd x276_v2_t3
 BV bnd x277_v2_t3
 BV bnd x278_v2_t3
 BV bnd x279_v2_t3
 BV bnd x280_v3_t3
 BV bnd x281_v3_t3
 BV bnd x282_v3_t3
 BV bnd x283_v3_t3
 BV bnd x284_v3_t3
 BV bnd x285_v4_t3
 BV bnd x286_v4_t3
 BV bnd x287_v4_t3
 BV bnd x288_v4_t3
 BV bnd x289_v4_t3
 BV bnd x290_v5_t3
 BV bnd x291_v5_t3
 BV bnd x292_v5_t3
 BV bnd x293_v5_t3
 BV bnd x294_v5_t3
 BV bnd x295_v6_t3
 BV bnd x296_v6_t3
 BV bnd x297_v6_t3
 BV bnd x298_v6_t3
 BV bnd x299_v6_t3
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
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 UP bnd z_t3_5 1.0
 UP bnd z_t3_6 1.0
 UP bnd z_t3_7 1.0
 BV bnd tot_t3_0
ENDATA
