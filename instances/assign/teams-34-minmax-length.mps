NAME teams-34-minmax-length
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
 L window_x40
 L window_x41
 L window_x42
 L window_x43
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x81
 L window_x82
 L window_x83
 L window_x84
 L window_x85
 L window_x86
 L window_x87
 L window_x88
 L window_x89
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
 L window_x230
 L window_x231
 L window_x232
 L window_x233
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
 L window_x179
 L window_x180
 L window_x181
 L window_x182
 L window_x183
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
 L window_x283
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.33730538330937226
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.6036347802365574
 x1_v0_t0 obj 0.3717676162828776
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5742876147960058
 x2_v0_t0 obj 0.33328500586352494
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5976312052375826
 x3_v0_t0 obj 0.33259212885678063
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.6036374302084807
 x4_v0_t0 obj 0.33517138802572416
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.6035933101499387
 x5_v0_t0 obj 0.3313624002928692
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.60377033144159
 x6_v0_t0 obj 0.33590441174945357
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.6037397624721932
 x7_v0_t0 obj 0.33061781514373473
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.6039526866726501
 x8_v0_t0 obj 0.3291841997411908
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.6040355424726267
 x9_v0_t0 obj 0.33947408783533506
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x9_v0_t0 bottleneck_x9 0.6037157345199798
 x10_v1_t0 obj 0.2892952492220815
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5334560626669933
 x11_v1_t0 obj 0.2465861277766555
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.529115241128792
 x12_v1_t0 obj 0.34255738471641595
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.5316068425985193
 x13_v1_t0 obj 0.34067808302737057
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.5316715920042638
 x14_v1_t0 obj 0.03676156281770125
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.56858524679435
 x15_v1_t0 obj 0.29300069255636346
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.5333327216854403
 x16_v1_t0 obj 0.29436301141248716
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.5333005622956765
 x17_v1_t0 obj 0.2906125302074959
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.5334702689649076
 x18_v1_t0 obj 0.11970592312048531
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x18_v1_t0 bottleneck_x18 0.5437765571471156
 x19_v2_t0 obj 0.6516201648809412
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.6407181902897792
 x20_v2_t0 obj 0.6516201648809412
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.6407181902897792
 x21_v2_t0 obj 0.6516201648809412
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.6407181902897792
 x22_v2_t0 obj 0.6516201648809412
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.6407181902897792
 x23_v2_t0 obj 0.6516201648809412
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.6407181902897792
 x24_v3_t0 obj 0.11922206963004381
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.4649363482408894
 x25_v3_t0 obj 0.11922206963004381
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.4649363482408894
 x26_v3_t0 obj 0.11922206963004381
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.4649363482408894
 x27_v3_t0 obj 0.11922206963004381
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.4649363482408894
 x28_v3_t0 obj 0.11922206963004381
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.4649363482408894
 x29_v3_t0 obj 0.11922206963004381
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.4649363482408894
 x30_v3_t0 obj 0.11922206963004381
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.4649363482408894
 x31_v3_t0 obj 0.11922206963004381
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.4649363482408894
 x32_v3_t0 obj 0.11922206963004381
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.4649363482408894
 x33_v3_t0 obj 0.11922206963004381
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.4649363482408894
 x34_v3_t0 obj 0.11922206963004381
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.4649363482408894
 x35_v4_t0 obj 0.17272414462534022
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.5928253358044853
 x36_v4_t0 obj 0.17272414462534022
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.5928253358044853
 x37_v4_t0 obj 0.17272414462534022
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.5928253358044853
 x38_v4_t0 obj 0.17272414462534022
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.5928253358044853
 x39_v4_t0 obj 0.17272414462534022
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.5928253358044853
 x40_v4_t0 obj 0.17272414462534022
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x40_v4_t0 bottleneck_x40 0.5928253358044853
 x41_v4_t0 obj 0.17272414462534022
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x41_v4_t0 bottleneck_x41 0.5928253358044853
 x42_v4_t0 obj 0.17272414462534022
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x42_v4_t0 bottleneck_x42 0.5928253358044853
 x43_v4_t0 obj 0.17272414462534022
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x43_v4_t0 bottleneck_x43 0.5928253358044853
 x44_v0_t1 obj 0.33627619831011313
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x44_v0_t1 bottleneck_x44 0.6607883296255994
 x45_v0_t1 obj 0.4017585704609279
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x45_v0_t1 bottleneck_x45 0.6008076050447742
 x46_v0_t1 obj 0.3821376195257428
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x46_v0_t1 bottleneck_x46 0.6071648608597777
 x47_v0_t1 obj 0.3498799653084018
 x47_v0_t1 one_v0 1.0
 x47_v0_t1 teammax_t1 1.0
 x47_v0_t1 teammin_t1 -1.0
 x47_v0_t1 slots_t1 -1.0
 x47_v0_t1 window_x47 1.0
 x47_v0_t1 bottleneck_x47 0.6099366170251439
 x48_v0_t1 obj 0.31955009756257974
 x48_v0_t1 one_v0 1.0
 x48_v0_t1 teammax_t1 1.0
 x48_v0_t1 teammin_t1 -1.0
 x48_v0_t1 slots_t1 -1.0
 x48_v0_t1 window_x48 1.0
 x48_v0_t1 bottleneck_x48 0.6609315911640153
 x49_v0_t1 obj 0.3463780819705946
 x49_v0_t1 one_v0 1.0
 x49_v0_t1 teammax_t1 1.0
 x49_v0_t1 teammin_t1 -1.0
 x49_v0_t1 slots_t1 -1.0
 x49_v0_t1 window_x49 1.0
 x49_v0_t1 bottleneck_x49 0.6602031663793196
 x50_v0_t1 obj 0.33046804955194836
 x50_v0_t1 one_v0 1.0
 x50_v0_t1 teammax_t1 1.0
 x50_v0_t1 teammin_t1 -1.0
 x50_v0_t1 slots_t1 -1.0
 x50_v0_t1 window_x50 1.0
 x50_v0_t1 bottleneck_x50 0.660687645122725
 x51_v0_t1 obj 0.32224765205511213
 x51_v0_t1 one_v0 1.0
 x51_v0_t1 teammax_t1 1.0
 x51_v0_t1 teammin_t1 -1.0
 x51_v0_t1 slots_t1 -1.0
 x51_v0_t1 window_x51 1.0
 x51_v0_t1 bottleneck_x51 0.6612696454171116
 x52_v0_t1 obj 0.3274749331830919
 x52_v0_t1 one_v0 1.0
 x52_v0_t1 teammax_t1 1.0
 x52_v0_t1 teammin_t1 -1.0
 x52_v0_t1 slots_t1 -1.0
 x52_v0_t1 window_x52 1.0
 x52_v0_t1 bottleneck_x52 0.6609342603288277
 x53_v0_t1 obj 0.33560976592961345
 x53_v0_t1 one_v0 1.0
 x53_v0_t1 teammax_t1 1.0
 x53_v0_t1 teammin_t1 -1.0
 x53_v0_t1 slots_t1 -1.0
 x53_v0_t1 window_x53 1.0
 x53_v0_t1 bottleneck_x53 0.6609892375745927
 x54_v0_t1 obj 0.3260885905829263
 x54_v0_t1 one_v0 1.0
 x54_v0_t1 teammax_t1 1.0
 x54_v0_t1 teammin_t1 -1.0
 x54_v0_t1 slots_t1 -1.0
 x54_v0_t1 window_x54 1.0
 x54_v0_t1 bottleneck_x54 0.6610426152950403
 x55_v1_t1 obj 0.3926401399507689
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x55_v1_t1 bottleneck_x55 0.586023913113823
 x56_v1_t1 obj 0.5879465818915675
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x56_v1_t1 bottleneck_x56 0.5741628218259563
 x57_v1_t1 obj 0.404953532263602
 x57_v1_t1 one_v1 1.0
 x57_v1_t1 teammax_t1 1.0
 x57_v1_t1 teammin_t1 -1.0
 x57_v1_t1 slots_t1 -1.0
 x57_v1_t1 window_x57 1.0
 x57_v1_t1 bottleneck_x57 0.5857383247686574
 x58_v1_t1 obj 0.4029170628979409
 x58_v1_t1 one_v1 1.0
 x58_v1_t1 teammax_t1 1.0
 x58_v1_t1 teammin_t1 -1.0
 x58_v1_t1 slots_t1 -1.0
 x58_v1_t1 window_x58 1.0
 x58_v1_t1 bottleneck_x58 0.5857836313646606
 x59_v1_t1 obj 0.039675379179546826
 x59_v1_t1 one_v1 1.0
 x59_v1_t1 teammax_t1 1.0
 x59_v1_t1 teammin_t1 -1.0
 x59_v1_t1 slots_t1 -1.0
 x59_v1_t1 window_x59 1.0
 x59_v1_t1 bottleneck_x59 0.6254153054987596
 x60_v1_t1 obj 0.36439006229372783
 x60_v1_t1 one_v1 1.0
 x60_v1_t1 teammax_t1 1.0
 x60_v1_t1 teammin_t1 -1.0
 x60_v1_t1 slots_t1 -1.0
 x60_v1_t1 window_x60 1.0
 x60_v1_t1 bottleneck_x60 0.5868789349610043
 x61_v1_t1 obj 0.3656289997437101
 x61_v1_t1 one_v1 1.0
 x61_v1_t1 teammax_t1 1.0
 x61_v1_t1 teammin_t1 -1.0
 x61_v1_t1 slots_t1 -1.0
 x61_v1_t1 window_x61 1.0
 x61_v1_t1 bottleneck_x61 0.5868889070671377
 x62_v1_t1 obj 0.5230473289661599
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x62_v1_t1 bottleneck_x62 0.5838470545163498
 x63_v1_t1 obj 0.25497353402068845
 x63_v1_t1 one_v1 1.0
 x63_v1_t1 teammax_t1 1.0
 x63_v1_t1 teammin_t1 -1.0
 x63_v1_t1 slots_t1 -1.0
 x63_v1_t1 window_x63 1.0
 x63_v1_t1 bottleneck_x63 0.6374059016483486
 x64_v2_t1 obj 0.7337450546921427
 x64_v2_t1 one_v2 1.0
 x64_v2_t1 teammax_t1 1.0
 x64_v2_t1 teammin_t1 -1.0
 x64_v2_t1 slots_t1 -1.0
 x64_v2_t1 window_x64 1.0
 x64_v2_t1 bottleneck_x64 0.6856162517001532
 x65_v2_t1 obj 1.0
 x65_v2_t1 one_v2 1.0
 x65_v2_t1 teammax_t1 1.0
 x65_v2_t1 teammin_t1 -1.0
 x65_v2_t1 slots_t1 -1.0
 x65_v2_t1 window_x65 1.0
 x65_v2_t1 bottleneck_x65 0.6652093705946164
 x66_v2_t1 obj 0.7482875019299694
 x66_v2_t1 one_v2 1.0
 x66_v2_t1 teammax_t1 1.0
 x66_v2_t1 teammin_t1 -1.0
 x66_v2_t1 slots_t1 -1.0
 x66_v2_t1 window_x66 1.0
 x66_v2_t1 bottleneck_x66 0.6849735319766967
 x67_v2_t1 obj 0.7340719251203903
 x67_v2_t1 one_v2 1.0
 x67_v2_t1 teammax_t1 1.0
 x67_v2_t1 teammin_t1 -1.0
 x67_v2_t1 slots_t1 -1.0
 x67_v2_t1 window_x67 1.0
 x67_v2_t1 bottleneck_x67 0.6856008870805179
 x68_v2_t1 obj 0.7401787819560017
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x68_v2_t1 bottleneck_x68 0.6853125641873984
 x69_v3_t1 obj 0.08744138371062528
 x69_v3_t1 one_v3 1.0
 x69_v3_t1 teammax_t1 1.0
 x69_v3_t1 teammin_t1 -1.0
 x69_v3_t1 slots_t1 -1.0
 x69_v3_t1 window_x69 1.0
 x69_v3_t1 bottleneck_x69 0.49064943845700015
 x70_v3_t1 obj 0.08744138371062528
 x70_v3_t1 one_v3 1.0
 x70_v3_t1 teammax_t1 1.0
 x70_v3_t1 teammin_t1 -1.0
 x70_v3_t1 slots_t1 -1.0
 x70_v3_t1 window_x70 1.0
 x70_v3_t1 bottleneck_x70 0.49064943845700015
 x71_v3_t1 obj 0.08744138371062528
 x71_v3_t1 one_v3 1.0
 x71_v3_t1 teammax_t1 1.0
 x71_v3_t1 teammin_t1 -1.0
 x71_v3_t1 slots_t1 -1.0
 x71_v3_t1 window_x71 1.0
 x71_v3_t1 bottleneck_x71 0.49064943845700015
 x72_v3_t1 obj 0.08744138371062528
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x72_v3_t1 bottleneck_x72 0.49064943845700015
 x73_v3_t1 obj 0.08744138371062528
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x73_v3_t1 bottleneck_x73 0.49064943845700015
 x74_v3_t1 obj 0.08744138371062528
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x74_v3_t1 bottleneck_x74 0.49064943845700015
 x75_v3_t1 obj 0.08744138371062528
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x75_v3_t1 bottleneck_x75 0.49064943845700015
 x76_v3_t1 obj 0.08744138371062528
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x76_v3_t1 bottleneck_x76 0.49064943845700015
 x77_v3_t1 obj 0.08744138371062528
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x77_v3_t1 bottleneck_x77 0.49064943845700015
 x78_v3_t1 obj 0.08744138371062528
 x78_v3_t1 one_v3 1.0
 x78_v3_t1 teammax_t1 1.0
 x78_v3_t1 teammin_t1 -1.0
 x78_v3_t1 slots_t1 -1.0
 x78_v3_t1 window_x78 1.0
 x78_v3_t1 bottleneck_x78 0.49064943845700015
 x79_v3_t1 obj 0.08744138371062528
 x79_v3_t1 one_v3 1.0
 x79_v3_t1 teammax_t1 1.0
 x79_v3_t1 teammin_t1 -1.0
 x79_v3_t1 slots_t1 -1.0
 x79_v3_t1 window_x79 1.0
 x79_v3_t1 bottleneck_x79 0.49064943845700015
 x80_v3_t1 obj 0.08744138371062528
 x80_v3_t1 one_v3 1.0
 x80_v3_t1 teammax_t1 1.0
 x80_v3_t1 teammin_t1 -1.0
 x80_v3_t1 slots_t1 -1.0
 x80_v3_t1 window_x80 1.0
 x80_v3_t1 bottleneck_x80 0.49064943845700015
 x81_v4_t1 obj 0.35816241044561997
 x81_v4_t1 one_v4 1.0
 x81_v4_t1 teammax_t1 1.0
 x81_v4_t1 teammin_t1 -1.0
 x81_v4_t1 slots_t1 -1.0
 x81_v4_t1 window_x81 1.0
 x81_v4_t1 bottleneck_x81 0.6439853453046861
 x82_v4_t1 obj 0.10823832809640041
 x82_v4_t1 one_v4 1.0
 x82_v4_t1 teammax_t1 1.0
 x82_v4_t1 teammin_t1 -1.0
 x82_v4_t1 slots_t1 -1.0
 x82_v4_t1 window_x82 1.0
 x82_v4_t1 bottleneck_x82 0.6469746540436145
 x83_v4_t1 obj 0.35455194856234695
 x83_v4_t1 one_v4 1.0
 x83_v4_t1 teammax_t1 1.0
 x83_v4_t1 teammin_t1 -1.0
 x83_v4_t1 slots_t1 -1.0
 x83_v4_t1 window_x83 1.0
 x83_v4_t1 bottleneck_x83 0.6439777969505662
 x84_v4_t1 obj 0.3626945884988951
 x84_v4_t1 one_v4 1.0
 x84_v4_t1 teammax_t1 1.0
 x84_v4_t1 teammin_t1 -1.0
 x84_v4_t1 slots_t1 -1.0
 x84_v4_t1 window_x84 1.0
 x84_v4_t1 bottleneck_x84 0.6439673337377162
 x85_v4_t1 obj 0.3503260041195167
 x85_v4_t1 one_v4 1.0
 x85_v4_t1 teammax_t1 1.0
 x85_v4_t1 teammin_t1 -1.0
 x85_v4_t1 slots_t1 -1.0
 x85_v4_t1 window_x85 1.0
 x85_v4_t1 bottleneck_x85 0.6440086826106105
 x86_v4_t1 obj 0.3705169573816359
 x86_v4_t1 one_v4 1.0
 x86_v4_t1 teammax_t1 1.0
 x86_v4_t1 teammin_t1 -1.0
 x86_v4_t1 slots_t1 -1.0
 x86_v4_t1 window_x86 1.0
 x86_v4_t1 bottleneck_x86 0.6439849278179113
 x87_v4_t1 obj 0.3679940299616173
 x87_v4_t1 one_v4 1.0
 x87_v4_t1 teammax_t1 1.0
 x87_v4_t1 teammin_t1 -1.0
 x87_v4_t1 slots_t1 -1.0
 x87_v4_t1 window_x87 1.0
 x87_v4_t1 bottleneck_x87 0.6439896930778591
 x88_v4_t1 obj 0.4353794296688003
 x88_v4_t1 one_v4 1.0
 x88_v4_t1 teammax_t1 1.0
 x88_v4_t1 teammin_t1 -1.0
 x88_v4_t1 slots_t1 -1.0
 x88_v4_t1 window_x88 1.0
 x88_v4_t1 bottleneck_x88 0.6430719558337671
 x89_v4_t1 obj 0.3541758441731977
 x89_v4_t1 one_v4 1.0
 x89_v4_t1 teammax_t1 1.0
 x89_v4_t1 teammin_t1 -1.0
 x89_v4_t1 slots_t1 -1.0
 x89_v4_t1 window_x89 1.0
 x89_v4_t1 bottleneck_x89 0.6439745208290224
 x90_v0_t2 obj 0.3254658433217477
 x90_v0_t2 one_v0 1.0
 x90_v0_t2 teammax_t2 1.0
 x90_v0_t2 teammin_t2 -1.0
 x90_v0_t2 slots_t2 -1.0
 x90_v0_t2 window_x90 1.0
 x90_v0_t2 bottleneck_x90 0.5736138891902596
 x91_v0_t2 obj 0.3260770249882222
 x91_v0_t2 one_v0 1.0
 x91_v0_t2 teammax_t2 1.0
 x91_v0_t2 teammin_t2 -1.0
 x91_v0_t2 slots_t2 -1.0
 x91_v0_t2 window_x91 1.0
 x91_v0_t2 bottleneck_x91 0.5672977474926996
 x92_v0_t2 obj 0.3192719168752392
 x92_v0_t2 one_v0 1.0
 x92_v0_t2 teammax_t2 1.0
 x92_v0_t2 teammin_t2 -1.0
 x92_v0_t2 slots_t2 -1.0
 x92_v0_t2 window_x92 1.0
 x92_v0_t2 bottleneck_x92 0.5747220142112124
 x93_v0_t2 obj 0.2988832389679566
 x93_v0_t2 one_v0 1.0
 x93_v0_t2 teammax_t2 1.0
 x93_v0_t2 teammin_t2 -1.0
 x93_v0_t2 slots_t2 -1.0
 x93_v0_t2 window_x93 1.0
 x93_v0_t2 bottleneck_x93 0.575403160924408
 x94_v0_t2 obj 0.3008910907948571
 x94_v0_t2 one_v0 1.0
 x94_v0_t2 teammax_t2 1.0
 x94_v0_t2 teammin_t2 -1.0
 x94_v0_t2 slots_t2 -1.0
 x94_v0_t2 window_x94 1.0
 x94_v0_t2 bottleneck_x94 0.5753071966806921
 x95_v0_t2 obj 0.3799212150070871
 x95_v0_t2 one_v0 1.0
 x95_v0_t2 teammax_t2 1.0
 x95_v0_t2 teammin_t2 -1.0
 x95_v0_t2 slots_t2 -1.0
 x95_v0_t2 window_x95 1.0
 x95_v0_t2 bottleneck_x95 0.6295366659560366
 x96_v0_t2 obj 0.3775177647096271
 x96_v0_t2 one_v0 1.0
 x96_v0_t2 teammax_t2 1.0
 x96_v0_t2 teammin_t2 -1.0
 x96_v0_t2 slots_t2 -1.0
 x96_v0_t2 window_x96 1.0
 x96_v0_t2 bottleneck_x96 0.6287926508952016
 x97_v0_t2 obj 0.3805728697228724
 x97_v0_t2 one_v0 1.0
 x97_v0_t2 teammax_t2 1.0
 x97_v0_t2 teammin_t2 -1.0
 x97_v0_t2 slots_t2 -1.0
 x97_v0_t2 window_x97 1.0
 x97_v0_t2 bottleneck_x97 0.6297550431371406
 x98_v0_t2 obj 0.3851293317333007
 x98_v0_t2 one_v0 1.0
 x98_v0_t2 teammax_t2 1.0
 x98_v0_t2 teammin_t2 -1.0
 x98_v0_t2 slots_t2 -1.0
 x98_v0_t2 window_x98 1.0
 x98_v0_t2 bottleneck_x98 0.6313474109006147
 x99_v0_t2 obj 0.38140672888902893
 x99_v0_t2 one_v0 1.0
 x99_v0_t2 teammax_t2 1.0
 x99_v0_t2 teammin_t2 -1.0
 x99_v0_t2 slots_t2 -1.0
 x99_v0_t2 window_x99 1.0
 x99_v0_t2 bottleneck_x99 0.6300199202664315
 x100_v0_t2 obj 0.3085408170534137
 x100_v0_t2 one_v0 1.0
 x100_v0_t2 teammax_t2 1.0
 x100_v0_t2 teammin_t2 -1.0
 x100_v0_t2 slots_t2 -1.0
 x100_v0_t2 window_x100 1.0
 x100_v0_t2 bottleneck_x100 0.5750483479635329
 x101_v0_t2 obj 0.3218473124050202
 x101_v0_t2 one_v0 1.0
 x101_v0_t2 teammax_t2 1.0
 x101_v0_t2 teammin_t2 -1.0
 x101_v0_t2 slots_t2 -1.0
 x101_v0_t2 window_x101 1.0
 x101_v0_t2 bottleneck_x101 0.5741282523505189
 x102_v1_t2 obj 0.6090521534536006
 x102_v1_t2 one_v1 1.0
 x102_v1_t2 teammax_t2 1.0
 x102_v1_t2 teammin_t2 -1.0
 x102_v1_t2 slots_t2 -1.0
 x102_v1_t2 window_x102 1.0
 x102_v1_t2 bottleneck_x102 0.6728601639143513
 x103_v1_t2 obj 0.2399717728850193
 x103_v1_t2 one_v1 1.0
 x103_v1_t2 teammax_t2 1.0
 x103_v1_t2 teammin_t2 -1.0
 x103_v1_t2 slots_t2 -1.0
 x103_v1_t2 window_x103 1.0
 x103_v1_t2 bottleneck_x103 0.5917610343488496
 x104_v1_t2 obj 0.23916525600258598
 x104_v1_t2 one_v1 1.0
 x104_v1_t2 teammax_t2 1.0
 x104_v1_t2 teammin_t2 -1.0
 x104_v1_t2 slots_t2 -1.0
 x104_v1_t2 window_x104 1.0
 x104_v1_t2 bottleneck_x104 0.6101351472767071
 x105_v1_t2 obj 0.23940907217545046
 x105_v1_t2 one_v1 1.0
 x105_v1_t2 teammax_t2 1.0
 x105_v1_t2 teammin_t2 -1.0
 x105_v1_t2 slots_t2 -1.0
 x105_v1_t2 window_x105 1.0
 x105_v1_t2 bottleneck_x105 0.6101269265461771
 x106_v1_t2 obj 0.3266803461446468
 x106_v1_t2 one_v1 1.0
 x106_v1_t2 teammax_t2 1.0
 x106_v1_t2 teammin_t2 -1.0
 x106_v1_t2 slots_t2 -1.0
 x106_v1_t2 window_x106 1.0
 x106_v1_t2 bottleneck_x106 0.6796500114638455
 x107_v1_t2 obj 0.5401631044119458
 x107_v1_t2 one_v1 1.0
 x107_v1_t2 teammax_t2 1.0
 x107_v1_t2 teammin_t2 -1.0
 x107_v1_t2 slots_t2 -1.0
 x107_v1_t2 window_x107 1.0
 x107_v1_t2 bottleneck_x107 0.6740669216894478
 x108_v1_t2 obj 0.06960222249159699
 x108_v1_t2 one_v1 1.0
 x108_v1_t2 teammax_t2 1.0
 x108_v1_t2 teammin_t2 -1.0
 x108_v1_t2 slots_t2 -1.0
 x108_v1_t2 window_x108 1.0
 x108_v1_t2 bottleneck_x108 0.716642457686934
 x109_v1_t2 obj 0.5511360724161335
 x109_v1_t2 one_v1 1.0
 x109_v1_t2 teammax_t2 1.0
 x109_v1_t2 teammin_t2 -1.0
 x109_v1_t2 slots_t2 -1.0
 x109_v1_t2 window_x109 1.0
 x109_v1_t2 bottleneck_x109 0.6735848850188881
 x110_v1_t2 obj 0.536948823442251
 x110_v1_t2 one_v1 1.0
 x110_v1_t2 teammax_t2 1.0
 x110_v1_t2 teammin_t2 -1.0
 x110_v1_t2 slots_t2 -1.0
 x110_v1_t2 window_x110 1.0
 x110_v1_t2 bottleneck_x110 0.6743728067640081
 x111_v1_t2 obj 0.5800537187402076
 x111_v1_t2 one_v1 1.0
 x111_v1_t2 teammax_t2 1.0
 x111_v1_t2 teammin_t2 -1.0
 x111_v1_t2 slots_t2 -1.0
 x111_v1_t2 window_x111 1.0
 x111_v1_t2 bottleneck_x111 0.6733666264992498
 x112_v1_t2 obj 0.23662045326229014
 x112_v1_t2 one_v1 1.0
 x112_v1_t2 teammax_t2 1.0
 x112_v1_t2 teammin_t2 -1.0
 x112_v1_t2 slots_t2 -1.0
 x112_v1_t2 window_x112 1.0
 x112_v1_t2 bottleneck_x112 0.6104459200195907
 x113_v1_t2 obj 0.23803983275307636
 x113_v1_t2 one_v1 1.0
 x113_v1_t2 teammax_t2 1.0
 x113_v1_t2 teammin_t2 -1.0
 x113_v1_t2 slots_t2 -1.0
 x113_v1_t2 window_x113 1.0
 x113_v1_t2 bottleneck_x113 0.6106325200738004
 x114_v1_t2 obj 0.23991352098269625
 x114_v1_t2 one_v1 1.0
 x114_v1_t2 teammax_t2 1.0
 x114_v1_t2 teammin_t2 -1.0
 x114_v1_t2 slots_t2 -1.0
 x114_v1_t2 window_x114 1.0
 x114_v1_t2 bottleneck_x114 0.6102248798714459
 x115_v1_t2 obj 0.23884536971596745
 x115_v1_t2 one_v1 1.0
 x115_v1_t2 teammax_t2 1.0
 x115_v1_t2 teammin_t2 -1.0
 x115_v1_t2 slots_t2 -1.0
 x115_v1_t2 window_x115 1.0
 x115_v1_t2 bottleneck_x115 0.6101415711633363
 x116_v2_t2 obj 0.3374527831915553
 x116_v2_t2 one_v2 1.0
 x116_v2_t2 teammax_t2 1.0
 x116_v2_t2 teammin_t2 -1.0
 x116_v2_t2 slots_t2 -1.0
 x116_v2_t2 window_x116 1.0
 x116_v2_t2 bottleneck_x116 0.6445757512826782
 x117_v2_t2 obj 0.5453141297756845
 x117_v2_t2 one_v2 1.0
 x117_v2_t2 teammax_t2 1.0
 x117_v2_t2 teammin_t2 -1.0
 x117_v2_t2 slots_t2 -1.0
 x117_v2_t2 window_x117 1.0
 x117_v2_t2 bottleneck_x117 0.6140265497707003
 x118_v2_t2 obj 0.40979589048245324
 x118_v2_t2 one_v2 1.0
 x118_v2_t2 teammax_t2 1.0
 x118_v2_t2 teammin_t2 -1.0
 x118_v2_t2 slots_t2 -1.0
 x118_v2_t2 window_x118 1.0
 x118_v2_t2 bottleneck_x118 0.6407409587264402
 x119_v2_t2 obj 0.3798110463809325
 x119_v2_t2 one_v2 1.0
 x119_v2_t2 teammax_t2 1.0
 x119_v2_t2 teammin_t2 -1.0
 x119_v2_t2 slots_t2 -1.0
 x119_v2_t2 window_x119 1.0
 x119_v2_t2 bottleneck_x119 0.6421654301775157
 x120_v2_t2 obj 0.30094256804165287
 x120_v2_t2 one_v2 1.0
 x120_v2_t2 teammax_t2 1.0
 x120_v2_t2 teammin_t2 -1.0
 x120_v2_t2 slots_t2 -1.0
 x120_v2_t2 window_x120 1.0
 x120_v2_t2 bottleneck_x120 0.6470313693498688
 x121_v2_t2 obj 0.27343683368761545
 x121_v2_t2 one_v2 1.0
 x121_v2_t2 teammax_t2 1.0
 x121_v2_t2 teammin_t2 -1.0
 x121_v2_t2 slots_t2 -1.0
 x121_v2_t2 window_x121 1.0
 x121_v2_t2 bottleneck_x121 0.6499383435931865
 x122_v3_t2 obj 0.3888499019340753
 x122_v3_t2 one_v3 1.0
 x122_v3_t2 teammax_t2 1.0
 x122_v3_t2 teammin_t2 -1.0
 x122_v3_t2 slots_t2 -1.0
 x122_v3_t2 window_x122 1.0
 x122_v3_t2 bottleneck_x122 0.4353393319659195
 x123_v3_t2 obj 0.22055800398521114
 x123_v3_t2 one_v3 1.0
 x123_v3_t2 teammax_t2 1.0
 x123_v3_t2 teammin_t2 -1.0
 x123_v3_t2 slots_t2 -1.0
 x123_v3_t2 window_x123 1.0
 x123_v3_t2 bottleneck_x123 0.4376449825105004
 x124_v3_t2 obj 0.4436375800690843
 x124_v3_t2 one_v3 1.0
 x124_v3_t2 teammax_t2 1.0
 x124_v3_t2 teammin_t2 -1.0
 x124_v3_t2 slots_t2 -1.0
 x124_v3_t2 window_x124 1.0
 x124_v3_t2 bottleneck_x124 0.43406082964860154
 x125_v3_t2 obj 0.4282565701517758
 x125_v3_t2 one_v3 1.0
 x125_v3_t2 teammax_t2 1.0
 x125_v3_t2 teammin_t2 -1.0
 x125_v3_t2 slots_t2 -1.0
 x125_v3_t2 window_x125 1.0
 x125_v3_t2 bottleneck_x125 0.43434766411166054
 x126_v3_t2 obj 0.39565665241752956
 x126_v3_t2 one_v3 1.0
 x126_v3_t2 teammax_t2 1.0
 x126_v3_t2 teammin_t2 -1.0
 x126_v3_t2 slots_t2 -1.0
 x126_v3_t2 window_x126 1.0
 x126_v3_t2 bottleneck_x126 0.4351330374136003
 x127_v3_t2 obj 0.19746089785564896
 x127_v3_t2 one_v3 1.0
 x127_v3_t2 teammax_t2 1.0
 x127_v3_t2 teammin_t2 -1.0
 x127_v3_t2 slots_t2 -1.0
 x127_v3_t2 window_x127 1.0
 x127_v3_t2 bottleneck_x127 0.44460967783646826
 x128_v3_t2 obj 0.27184874535614784
 x128_v3_t2 one_v3 1.0
 x128_v3_t2 teammax_t2 1.0
 x128_v3_t2 teammin_t2 -1.0
 x128_v3_t2 slots_t2 -1.0
 x128_v3_t2 window_x128 1.0
 x128_v3_t2 bottleneck_x128 0.4425391464201846
 x129_v3_t2 obj 0.40512473035029406
 x129_v3_t2 one_v3 1.0
 x129_v3_t2 teammax_t2 1.0
 x129_v3_t2 teammin_t2 -1.0
 x129_v3_t2 slots_t2 -1.0
 x129_v3_t2 window_x129 1.0
 x129_v3_t2 bottleneck_x129 0.43491738996195745
 x130_v4_t2 obj 0.3245064624253822
 x130_v4_t2 one_v4 1.0
 x130_v4_t2 teammax_t2 1.0
 x130_v4_t2 teammin_t2 -1.0
 x130_v4_t2 slots_t2 -1.0
 x130_v4_t2 window_x130 1.0
 x130_v4_t2 bottleneck_x130 0.6708357680973505
 x131_v4_t2 obj 0.3277381961436304
 x131_v4_t2 one_v4 1.0
 x131_v4_t2 teammax_t2 1.0
 x131_v4_t2 teammin_t2 -1.0
 x131_v4_t2 slots_t2 -1.0
 x131_v4_t2 window_x131 1.0
 x131_v4_t2 bottleneck_x131 0.662614423140816
 x132_v4_t2 obj 0.3275415317572672
 x132_v4_t2 one_v4 1.0
 x132_v4_t2 teammax_t2 1.0
 x132_v4_t2 teammin_t2 -1.0
 x132_v4_t2 slots_t2 -1.0
 x132_v4_t2 window_x132 1.0
 x132_v4_t2 bottleneck_x132 0.6695769610676876
 x133_v4_t2 obj 0.32754280981643297
 x133_v4_t2 one_v4 1.0
 x133_v4_t2 teammax_t2 1.0
 x133_v4_t2 teammin_t2 -1.0
 x133_v4_t2 slots_t2 -1.0
 x133_v4_t2 window_x133 1.0
 x133_v4_t2 bottleneck_x133 0.6695785684544141
 x134_v4_t2 obj 0.32679162244543397
 x134_v4_t2 one_v4 1.0
 x134_v4_t2 teammax_t2 1.0
 x134_v4_t2 teammin_t2 -1.0
 x134_v4_t2 slots_t2 -1.0
 x134_v4_t2 window_x134 1.0
 x134_v4_t2 bottleneck_x134 0.6697681421831101
 x135_v4_t2 obj 0.3233158916344073
 x135_v4_t2 one_v4 1.0
 x135_v4_t2 teammax_t2 1.0
 x135_v4_t2 teammin_t2 -1.0
 x135_v4_t2 slots_t2 -1.0
 x135_v4_t2 window_x135 1.0
 x135_v4_t2 bottleneck_x135 0.6712236952075675
 x136_v4_t2 obj 0.37239178767157927
 x136_v4_t2 one_v4 1.0
 x136_v4_t2 teammax_t2 1.0
 x136_v4_t2 teammin_t2 -1.0
 x136_v4_t2 slots_t2 -1.0
 x136_v4_t2 window_x136 1.0
 x136_v4_t2 bottleneck_x136 0.6806029930439573
 x137_v4_t2 obj 0.23916497720280672
 x137_v4_t2 one_v4 1.0
 x137_v4_t2 teammax_t2 1.0
 x137_v4_t2 teammin_t2 -1.0
 x137_v4_t2 slots_t2 -1.0
 x137_v4_t2 window_x137 1.0
 x137_v4_t2 bottleneck_x137 0.7219599258329958
 x138_v4_t2 obj 0.2520279851969135
 x138_v4_t2 one_v4 1.0
 x138_v4_t2 teammax_t2 1.0
 x138_v4_t2 teammin_t2 -1.0
 x138_v4_t2 slots_t2 -1.0
 x138_v4_t2 window_x138 1.0
 x138_v4_t2 bottleneck_x138 0.7214654099415787
 x139_v4_t2 obj 0.25632879008105414
 x139_v4_t2 one_v4 1.0
 x139_v4_t2 teammax_t2 1.0
 x139_v4_t2 teammin_t2 -1.0
 x139_v4_t2 slots_t2 -1.0
 x139_v4_t2 window_x139 1.0
 x139_v4_t2 bottleneck_x139 0.7216778286206701
 x140_v0_t3 obj 0.5073662602905217
 x140_v0_t3 one_v0 1.0
 x140_v0_t3 teammax_t3 1.0
 x140_v0_t3 teammin_t3 -1.0
 x140_v0_t3 slots_t3 -1.0
 x140_v0_t3 window_x140 1.0
 x140_v0_t3 bottleneck_x140 0.5302038480804182
 x141_v0_t3 obj 0.5073662602905217
 x141_v0_t3 one_v0 1.0
 x141_v0_t3 teammax_t3 1.0
 x141_v0_t3 teammin_t3 -1.0
 x141_v0_t3 slots_t3 -1.0
 x141_v0_t3 window_x141 1.0
 x141_v0_t3 bottleneck_x141 0.5302038480804182
 x142_v0_t3 obj 0.5073662602905217
 x142_v0_t3 one_v0 1.0
 x142_v0_t3 teammax_t3 1.0
 x142_v0_t3 teammin_t3 -1.0
 x142_v0_t3 slots_t3 -1.0
 x142_v0_t3 window_x142 1.0
 x142_v0_t3 bottleneck_x142 0.5302038480804182
 x143_v0_t3 obj 0.5073662602905217
 x143_v0_t3 one_v0 1.0
 x143_v0_t3 teammax_t3 1.0
 x143_v0_t3 teammin_t3 -1.0
 x143_v0_t3 slots_t3 -1.0
 x143_v0_t3 window_x143 1.0
 x143_v0_t3 bottleneck_x143 0.5302038480804182
 x144_v0_t3 obj 0.5073662602905217
 x144_v0_t3 one_v0 1.0
 x144_v0_t3 teammax_t3 1.0
 x144_v0_t3 teammin_t3 -1.0
 x144_v0_t3 slots_t3 -1.0
 x144_v0_t3 window_x144 1.0
 x144_v0_t3 bottleneck_x144 0.5302038480804182
 x145_v0_t3 obj 0.5073662602905217
 x145_v0_t3 one_v0 1.0
 x145_v0_t3 teammax_t3 1.0
 x145_v0_t3 teammin_t3 -1.0
 x145_v0_t3 slots_t3 -1.0
 x145_v0_t3 window_x145 1.0
 x145_v0_t3 bottleneck_x145 0.5302038480804182
 x146_v0_t3 obj 0.5073662602905217
 x146_v0_t3 one_v0 1.0
 x146_v0_t3 teammax_t3 1.0
 x146_v0_t3 teammin_t3 -1.0
 x146_v0_t3 slots_t3 -1.0
 x146_v0_t3 window_x146 1.0
 x146_v0_t3 bottleneck_x146 0.5302038480804182
 x147_v0_t3 obj 0.5073662602905217
 x147_v0_t3 one_v0 1.0
 x147_v0_t3 teammax_t3 1.0
 x147_v0_t3 teammin_t3 -1.0
 x147_v0_t3 slots_t3 -1.0
 x147_v0_t3 window_x147 1.0
 x147_v0_t3 bottleneck_x147 0.5302038480804182
 x148_v0_t3 obj 0.5073662602905217
 x148_v0_t3 one_v0 1.0
 x148_v0_t3 teammax_t3 1.0
 x148_v0_t3 teammin_t3 -1.0
 x148_v0_t3 slots_t3 -1.0
 x148_v0_t3 window_x148 1.0
 x148_v0_t3 bottleneck_x148 0.5302038480804182
 x149_v0_t3 obj 0.5073662602905217
 x149_v0_t3 one_v0 1.0
 x149_v0_t3 teammax_t3 1.0
 x149_v0_t3 teammin_t3 -1.0
 x149_v0_t3 slots_t3 -1.0
 x149_v0_t3 window_x149 1.0
 x149_v0_t3 bottleneck_x149 0.5302038480804182
 x150_v1_t3 obj 0.5639140342281999
 x150_v1_t3 one_v1 1.0
 x150_v1_t3 teammax_t3 1.0
 x150_v1_t3 teammin_t3 -1.0
 x150_v1_t3 slots_t3 -1.0
 x150_v1_t3 window_x150 1.0
 x150_v1_t3 bottleneck_x150 0.47320016060683406
 x151_v1_t3 obj 0.5639140342281999
 x151_v1_t3 one_v1 1.0
 x151_v1_t3 teammax_t3 1.0
 x151_v1_t3 teammin_t3 -1.0
 x151_v1_t3 slots_t3 -1.0
 x151_v1_t3 window_x151 1.0
 x151_v1_t3 bottleneck_x151 0.47320016060683406
 x152_v1_t3 obj 0.5639140342281999
 x152_v1_t3 one_v1 1.0
 x152_v1_t3 teammax_t3 1.0
 x152_v1_t3 teammin_t3 -1.0
 x152_v1_t3 slots_t3 -1.0
 x152_v1_t3 window_x152 1.0
 x152_v1_t3 bottleneck_x152 0.47320016060683406
 x153_v1_t3 obj 0.5639140342281999
 x153_v1_t3 one_v1 1.0
 x153_v1_t3 teammax_t3 1.0
 x153_v1_t3 teammin_t3 -1.0
 x153_v1_t3 slots_t3 -1.0
 x153_v1_t3 window_x153 1.0
 x153_v1_t3 bottleneck_x153 0.47320016060683406
 x154_v1_t3 obj 0.040289366912664694
 x154_v1_t3 one_v1 1.0
 x154_v1_t3 teammax_t3 1.0
 x154_v1_t3 teammin_t3 -1.0
 x154_v1_t3 slots_t3 -1.0
 x154_v1_t3 window_x154 1.0
 x154_v1_t3 bottleneck_x154 0.5139961177615513
 x155_v1_t3 obj 0.5639140342281999
 x155_v1_t3 one_v1 1.0
 x155_v1_t3 teammax_t3 1.0
 x155_v1_t3 teammin_t3 -1.0
 x155_v1_t3 slots_t3 -1.0
 x155_v1_t3 window_x155 1.0
 x155_v1_t3 bottleneck_x155 0.47320016060683406
 x156_v1_t3 obj 0.5639140342281999
 x156_v1_t3 one_v1 1.0
 x156_v1_t3 teammax_t3 1.0
 x156_v1_t3 teammin_t3 -1.0
 x156_v1_t3 slots_t3 -1.0
 x156_v1_t3 window_x156 1.0
 x156_v1_t3 bottleneck_x156 0.47320016060683406
 x157_v1_t3 obj 0.5639140342281999
 x157_v1_t3 one_v1 1.0
 x157_v1_t3 teammax_t3 1.0
 x157_v1_t3 teammin_t3 -1.0
 x157_v1_t3 slots_t3 -1.0
 x157_v1_t3 window_x157 1.0
 x157_v1_t3 bottleneck_x157 0.47320016060683406
 x158_v1_t3 obj 0.5639140342281999
 x158_v1_t3 one_v1 1.0
 x158_v1_t3 teammax_t3 1.0
 x158_v1_t3 teammin_t3 -1.0
 x158_v1_t3 slots_t3 -1.0
 x158_v1_t3 window_x158 1.0
 x158_v1_t3 bottleneck_x158 0.47320016060683406
 x159_v2_t3 obj 0.15871976789447093
 x159_v2_t3 one_v2 1.0
 x159_v2_t3 teammax_t3 1.0
 x159_v2_t3 teammin_t3 -1.0
 x159_v2_t3 slots_t3 -1.0
 x159_v2_t3 window_x159 1.0
 x159_v2_t3 bottleneck_x159 0.7302176956163214
 x160_v2_t3 obj 0.22165995689769624
 x160_v2_t3 one_v2 1.0
 x160_v2_t3 teammax_t3 1.0
 x160_v2_t3 teammin_t3 -1.0
 x160_v2_t3 slots_t3 -1.0
 x160_v2_t3 window_x160 1.0
 x160_v2_t3 bottleneck_x160 0.7014429521334736
 x161_v2_t3 obj 0.22139536012006328
 x161_v2_t3 one_v2 1.0
 x161_v2_t3 teammax_t3 1.0
 x161_v2_t3 teammin_t3 -1.0
 x161_v2_t3 slots_t3 -1.0
 x161_v2_t3 window_x161 1.0
 x161_v2_t3 bottleneck_x161 0.7241287243294761
 x162_v2_t3 obj 0.2302613356492742
 x162_v2_t3 one_v2 1.0
 x162_v2_t3 teammax_t3 1.0
 x162_v2_t3 teammin_t3 -1.0
 x162_v2_t3 slots_t3 -1.0
 x162_v2_t3 window_x162 1.0
 x162_v2_t3 bottleneck_x162 0.7231224332752055
 x163_v2_t3 obj 0.22024907081699846
 x163_v2_t3 one_v2 1.0
 x163_v2_t3 teammax_t3 1.0
 x163_v2_t3 teammin_t3 -1.0
 x163_v2_t3 slots_t3 -1.0
 x163_v2_t3 window_x163 1.0
 x163_v2_t3 bottleneck_x163 0.7242787721151736
 x164_v3_t3 obj 0.1813138339227002
 x164_v3_t3 one_v3 1.0
 x164_v3_t3 teammax_t3 1.0
 x164_v3_t3 teammin_t3 -1.0
 x164_v3_t3 slots_t3 -1.0
 x164_v3_t3 window_x164 1.0
 x164_v3_t3 bottleneck_x164 0.629533355478469
 x165_v3_t3 obj 0.2817019686249889
 x165_v3_t3 one_v3 1.0
 x165_v3_t3 teammax_t3 1.0
 x165_v3_t3 teammin_t3 -1.0
 x165_v3_t3 slots_t3 -1.0
 x165_v3_t3 window_x165 1.0
 x165_v3_t3 bottleneck_x165 0.5162162102815469
 x166_v3_t3 obj 0.13645883213447565
 x166_v3_t3 one_v3 1.0
 x166_v3_t3 teammax_t3 1.0
 x166_v3_t3 teammin_t3 -1.0
 x166_v3_t3 slots_t3 -1.0
 x166_v3_t3 window_x166 1.0
 x166_v3_t3 bottleneck_x166 0.5466518367203559
 x167_v3_t3 obj 0.14443873447387423
 x167_v3_t3 one_v3 1.0
 x167_v3_t3 teammax_t3 1.0
 x167_v3_t3 teammin_t3 -1.0
 x167_v3_t3 slots_t3 -1.0
 x167_v3_t3 window_x167 1.0
 x167_v3_t3 bottleneck_x167 0.544338185902158
 x168_v3_t3 obj 0.15130966788036168
 x168_v3_t3 one_v3 1.0
 x168_v3_t3 teammax_t3 1.0
 x168_v3_t3 teammin_t3 -1.0
 x168_v3_t3 slots_t3 -1.0
 x168_v3_t3 window_x168 1.0
 x168_v3_t3 bottleneck_x168 0.5423848504469482
 x169_v3_t3 obj 0.15896858865833657
 x169_v3_t3 one_v3 1.0
 x169_v3_t3 teammax_t3 1.0
 x169_v3_t3 teammin_t3 -1.0
 x169_v3_t3 slots_t3 -1.0
 x169_v3_t3 window_x169 1.0
 x169_v3_t3 bottleneck_x169 0.5405850259746497
 x170_v3_t3 obj 0.16907282537036028
 x170_v3_t3 one_v3 1.0
 x170_v3_t3 teammax_t3 1.0
 x170_v3_t3 teammin_t3 -1.0
 x170_v3_t3 slots_t3 -1.0
 x170_v3_t3 window_x170 1.0
 x170_v3_t3 bottleneck_x170 0.5384431160173199
 x171_v3_t3 obj 0.26520671519096484
 x171_v3_t3 one_v3 1.0
 x171_v3_t3 teammax_t3 1.0
 x171_v3_t3 teammin_t3 -1.0
 x171_v3_t3 slots_t3 -1.0
 x171_v3_t3 window_x171 1.0
 x171_v3_t3 bottleneck_x171 0.6174003981358297
 x172_v3_t3 obj 0.2580482908970372
 x172_v3_t3 one_v3 1.0
 x172_v3_t3 teammax_t3 1.0
 x172_v3_t3 teammin_t3 -1.0
 x172_v3_t3 slots_t3 -1.0
 x172_v3_t3 window_x172 1.0
 x172_v3_t3 bottleneck_x172 0.6187910948945554
 x173_v3_t3 obj 0.22867368615461778
 x173_v3_t3 one_v3 1.0
 x173_v3_t3 teammax_t3 1.0
 x173_v3_t3 teammin_t3 -1.0
 x173_v3_t3 slots_t3 -1.0
 x173_v3_t3 window_x173 1.0
 x173_v3_t3 bottleneck_x173 0.6250896206142157
 x174_v3_t3 obj 0.20483066597591398
 x174_v3_t3 one_v3 1.0
 x174_v3_t3 teammax_t3 1.0
 x174_v3_t3 teammin_t3 -1.0
 x174_v3_t3 slots_t3 -1.0
 x174_v3_t3 window_x174 1.0
 x174_v3_t3 bottleneck_x174 0.6298857351685524
 x175_v4_t3 obj 0.4048976552811057
 x175_v4_t3 one_v4 1.0
 x175_v4_t3 teammax_t3 1.0
 x175_v4_t3 teammin_t3 -1.0
 x175_v4_t3 slots_t3 -1.0
 x175_v4_t3 window_x175 1.0
 x175_v4_t3 bottleneck_x175 0.5258485383873226
 x176_v4_t3 obj 0.3983321823395297
 x176_v4_t3 one_v4 1.0
 x176_v4_t3 teammax_t3 1.0
 x176_v4_t3 teammin_t3 -1.0
 x176_v4_t3 slots_t3 -1.0
 x176_v4_t3 window_x176 1.0
 x176_v4_t3 bottleneck_x176 0.5191661674945439
 x177_v4_t3 obj 0.36610639548952784
 x177_v4_t3 one_v4 1.0
 x177_v4_t3 teammax_t3 1.0
 x177_v4_t3 teammin_t3 -1.0
 x177_v4_t3 slots_t3 -1.0
 x177_v4_t3 window_x177 1.0
 x177_v4_t3 bottleneck_x177 0.5261926495054905
 x178_v4_t3 obj 0.396190209020541
 x178_v4_t3 one_v4 1.0
 x178_v4_t3 teammax_t3 1.0
 x178_v4_t3 teammin_t3 -1.0
 x178_v4_t3 slots_t3 -1.0
 x178_v4_t3 window_x178 1.0
 x178_v4_t3 bottleneck_x178 0.5259221074483593
 x179_v4_t3 obj 0.40638920301045467
 x179_v4_t3 one_v4 1.0
 x179_v4_t3 teammax_t3 1.0
 x179_v4_t3 teammin_t3 -1.0
 x179_v4_t3 slots_t3 -1.0
 x179_v4_t3 window_x179 1.0
 x179_v4_t3 bottleneck_x179 0.5258113741163175
 x180_v4_t3 obj 0.3796466793058176
 x180_v4_t3 one_v4 1.0
 x180_v4_t3 teammax_t3 1.0
 x180_v4_t3 teammin_t3 -1.0
 x180_v4_t3 slots_t3 -1.0
 x180_v4_t3 window_x180 1.0
 x180_v4_t3 bottleneck_x180 0.525973354302605
 x181_v4_t3 obj 0.3967583012540425
 x181_v4_t3 one_v4 1.0
 x181_v4_t3 teammax_t3 1.0
 x181_v4_t3 teammin_t3 -1.0
 x181_v4_t3 slots_t3 -1.0
 x181_v4_t3 window_x181 1.0
 x181_v4_t3 bottleneck_x181 0.5258259278940802
 x182_v4_t3 obj 0.27324350380660656
 x182_v4_t3 one_v4 1.0
 x182_v4_t3 teammax_t3 1.0
 x182_v4_t3 teammin_t3 -1.0
 x182_v4_t3 slots_t3 -1.0
 x182_v4_t3 window_x182 1.0
 x182_v4_t3 bottleneck_x182 0.5282401925788882
 x183_v4_t3 obj 0.4505366587464568
 x183_v4_t3 one_v4 1.0
 x183_v4_t3 teammax_t3 1.0
 x183_v4_t3 teammin_t3 -1.0
 x183_v4_t3 slots_t3 -1.0
 x183_v4_t3 window_x183 1.0
 x183_v4_t3 bottleneck_x183 0.5245880625407712
 x184_v0_t0 obj 0.3047837124831854
 x184_v0_t0 one_v0 1.0
 x184_v0_t0 teammax_t0 1.0
 x184_v0_t0 teammin_t0 -1.0
 x184_v0_t0 slots_t0 -1.0
 x184_v0_t0 window_x184 1.0
 x184_v0_t0 bottleneck_x184 0.5826960854563129
 x185_v0_t0 obj 0.3047837124831854
 x185_v0_t0 one_v0 1.0
 x185_v0_t0 teammax_t0 1.0
 x185_v0_t0 teammin_t0 -1.0
 x185_v0_t0 slots_t0 -1.0
 x185_v0_t0 window_x185 1.0
 x185_v0_t0 bottleneck_x185 0.5826960854563129
 x186_v0_t0 obj 0.3047837124831854
 x186_v0_t0 one_v0 1.0
 x186_v0_t0 teammax_t0 1.0
 x186_v0_t0 teammin_t0 -1.0
 x186_v0_t0 slots_t0 -1.0
 x186_v0_t0 window_x186 1.0
 x186_v0_t0 bottleneck_x186 0.5826960854563129
 x187_v0_t0 obj 0.3047837124831854
 x187_v0_t0 one_v0 1.0
 x187_v0_t0 teammax_t0 1.0
 x187_v0_t0 teammin_t0 -1.0
 x187_v0_t0 slots_t0 -1.0
 x187_v0_t0 window_x187 1.0
 x187_v0_t0 bottleneck_x187 0.5826960854563129
 x188_v0_t0 obj 0.30496864484272956
 x188_v0_t0 one_v0 1.0
 x188_v0_t0 teammax_t0 1.0
 x188_v0_t0 teammin_t0 -1.0
 x188_v0_t0 slots_t0 -1.0
 x188_v0_t0 window_x188 1.0
 x188_v0_t0 bottleneck_x188 0.5827276954694767
 x189_v1_t0 obj 0.10572081151430053
 x189_v1_t0 one_v1 1.0
 x189_v1_t0 teammax_t0 1.0
 x189_v1_t0 teammin_t0 -1.0
 x189_v1_t0 slots_t0 -1.0
 x189_v1_t0 window_x189 1.0
 x189_v1_t0 bottleneck_x189 0.6354946826951863
 x190_v1_t0 obj 0.10563751352244921
 x190_v1_t0 one_v1 1.0
 x190_v1_t0 teammax_t0 1.0
 x190_v1_t0 teammin_t0 -1.0
 x190_v1_t0 slots_t0 -1.0
 x190_v1_t0 window_x190 1.0
 x190_v1_t0 bottleneck_x190 0.635543085398317
 x191_v1_t0 obj 0.1056467830735527
 x191_v1_t0 one_v1 1.0
 x191_v1_t0 teammax_t0 1.0
 x191_v1_t0 teammin_t0 -1.0
 x191_v1_t0 slots_t0 -1.0
 x191_v1_t0 window_x191 1.0
 x191_v1_t0 bottleneck_x191 0.6355850147307325
 x192_v1_t0 obj 0.10564880490593397
 x192_v1_t0 one_v1 1.0
 x192_v1_t0 teammax_t0 1.0
 x192_v1_t0 teammin_t0 -1.0
 x192_v1_t0 slots_t0 -1.0
 x192_v1_t0 window_x192 1.0
 x192_v1_t0 bottleneck_x192 0.6355850852822136
 x193_v1_t0 obj 0.10583987755400696
 x193_v1_t0 one_v1 1.0
 x193_v1_t0 teammax_t0 1.0
 x193_v1_t0 teammin_t0 -1.0
 x193_v1_t0 slots_t0 -1.0
 x193_v1_t0 window_x193 1.0
 x193_v1_t0 bottleneck_x193 0.63552629270835
 x194_v2_t0 obj 0.6516201648809412
 x194_v2_t0 one_v2 1.0
 x194_v2_t0 teammax_t0 1.0
 x194_v2_t0 teammin_t0 -1.0
 x194_v2_t0 slots_t0 -1.0
 x194_v2_t0 window_x194 1.0
 x194_v2_t0 bottleneck_x194 0.6407181902897792
 x195_v2_t0 obj 0.6516201648809412
 x195_v2_t0 one_v2 1.0
 x195_v2_t0 teammax_t0 1.0
 x195_v2_t0 teammin_t0 -1.0
 x195_v2_t0 slots_t0 -1.0
 x195_v2_t0 window_x195 1.0
 x195_v2_t0 bottleneck_x195 0.6407181902897792
 x196_v2_t0 obj 0.6516201648809412
 x196_v2_t0 one_v2 1.0
 x196_v2_t0 teammax_t0 1.0
 x196_v2_t0 teammin_t0 -1.0
 x196_v2_t0 slots_t0 -1.0
 x196_v2_t0 window_x196 1.0
 x196_v2_t0 bottleneck_x196 0.6407181902897792
 x197_v2_t0 obj 0.6516201648809412
 x197_v2_t0 one_v2 1.0
 x197_v2_t0 teammax_t0 1.0
 x197_v2_t0 teammin_t0 -1.0
 x197_v2_t0 slots_t0 -1.0
 x197_v2_t0 window_x197 1.0
 x197_v2_t0 bottleneck_x197 0.6407181902897792
 x198_v2_t0 obj 0.6516201648809412
 x198_v2_t0 one_v2 1.0
 x198_v2_t0 teammax_t0 1.0
 x198_v2_t0 teammin_t0 -1.0
 x198_v2_t0 slots_t0 -1.0
 x198_v2_t0 window_x198 1.0
 x198_v2_t0 bottleneck_x198 0.6407181902897792
 x199_v3_t0 obj 0.11922206963004381
 x199_v3_t0 one_v3 1.0
 x199_v3_t0 teammax_t0 1.0
 x199_v3_t0 teammin_t0 -1.0
 x199_v3_t0 slots_t0 -1.0
 x199_v3_t0 window_x199 1.0
 x199_v3_t0 bottleneck_x199 0.4649363482408894
 x200_v3_t0 obj 0.11922206963004381
 x200_v3_t0 one_v3 1.0
 x200_v3_t0 teammax_t0 1.0
 x200_v3_t0 teammin_t0 -1.0
 x200_v3_t0 slots_t0 -1.0
 x200_v3_t0 window_x200 1.0
 x200_v3_t0 bottleneck_x200 0.4649363482408894
 x201_v3_t0 obj 0.11922206963004381
 x201_v3_t0 one_v3 1.0
 x201_v3_t0 teammax_t0 1.0
 x201_v3_t0 teammin_t0 -1.0
 x201_v3_t0 slots_t0 -1.0
 x201_v3_t0 window_x201 1.0
 x201_v3_t0 bottleneck_x201 0.4649363482408894
 x202_v3_t0 obj 0.11922206963004381
 x202_v3_t0 one_v3 1.0
 x202_v3_t0 teammax_t0 1.0
 x202_v3_t0 teammin_t0 -1.0
 x202_v3_t0 slots_t0 -1.0
 x202_v3_t0 window_x202 1.0
 x202_v3_t0 bottleneck_x202 0.4649363482408894
 x203_v3_t0 obj 0.11922206963004381
 x203_v3_t0 one_v3 1.0
 x203_v3_t0 teammax_t0 1.0
 x203_v3_t0 teammin_t0 -1.0
 x203_v3_t0 slots_t0 -1.0
 x203_v3_t0 window_x203 1.0
 x203_v3_t0 bottleneck_x203 0.4649363482408894
 x204_v4_t0 obj 0.17272414462534022
 x204_v4_t0 one_v4 1.0
 x204_v4_t0 teammax_t0 1.0
 x204_v4_t0 teammin_t0 -1.0
 x204_v4_t0 slots_t0 -1.0
 x204_v4_t0 window_x204 1.0
 x204_v4_t0 bottleneck_x204 0.5928253358044853
 x205_v4_t0 obj 0.17272414462534022
 x205_v4_t0 one_v4 1.0
 x205_v4_t0 teammax_t0 1.0
 x205_v4_t0 teammin_t0 -1.0
 x205_v4_t0 slots_t0 -1.0
 x205_v4_t0 window_x205 1.0
 x205_v4_t0 bottleneck_x205 0.5928253358044853
 x206_v4_t0 obj 0.07835023959256086
 x206_v4_t0 one_v4 1.0
 x206_v4_t0 teammax_t0 1.0
 x206_v4_t0 teammin_t0 -1.0
 x206_v4_t0 slots_t0 -1.0
 x206_v4_t0 window_x206 1.0
 x206_v4_t0 bottleneck_x206 0.7939655158918515
 x207_v4_t0 obj 0.07826806724924808
 x207_v4_t0 one_v4 1.0
 x207_v4_t0 teammax_t0 1.0
 x207_v4_t0 teammin_t0 -1.0
 x207_v4_t0 slots_t0 -1.0
 x207_v4_t0 window_x207 1.0
 x207_v4_t0 bottleneck_x207 0.7940139185949823
 x208_v4_t0 obj 0.07827721153614745
 x208_v4_t0 one_v4 1.0
 x208_v4_t0 teammax_t0 1.0
 x208_v4_t0 teammin_t0 -1.0
 x208_v4_t0 slots_t0 -1.0
 x208_v4_t0 window_x208 1.0
 x208_v4_t0 bottleneck_x208 0.7940558479273977
 x209_v0_t1 obj 0.3084466771334196
 x209_v0_t1 one_v0 1.0
 x209_v0_t1 teammax_t1 1.0
 x209_v0_t1 teammin_t1 -1.0
 x209_v0_t1 slots_t1 -1.0
 x209_v0_t1 window_x209 1.0
 x209_v0_t1 bottleneck_x209 0.6191444874568317
 x210_v0_t1 obj 0.3084466771334196
 x210_v0_t1 one_v0 1.0
 x210_v0_t1 teammax_t1 1.0
 x210_v0_t1 teammin_t1 -1.0
 x210_v0_t1 slots_t1 -1.0
 x210_v0_t1 window_x210 1.0
 x210_v0_t1 bottleneck_x210 0.6191444874568317
 x211_v0_t1 obj 0.3084466771334196
 x211_v0_t1 one_v0 1.0
 x211_v0_t1 teammax_t1 1.0
 x211_v0_t1 teammin_t1 -1.0
 x211_v0_t1 slots_t1 -1.0
 x211_v0_t1 window_x211 1.0
 x211_v0_t1 bottleneck_x211 0.6191444874568317
 x212_v0_t1 obj 0.3084466771334196
 x212_v0_t1 one_v0 1.0
 x212_v0_t1 teammax_t1 1.0
 x212_v0_t1 teammin_t1 -1.0
 x212_v0_t1 slots_t1 -1.0
 x212_v0_t1 window_x212 1.0
 x212_v0_t1 bottleneck_x212 0.6191444874568317
 x213_v0_t1 obj 0.3084466771334196
 x213_v0_t1 one_v0 1.0
 x213_v0_t1 teammax_t1 1.0
 x213_v0_t1 teammin_t1 -1.0
 x213_v0_t1 slots_t1 -1.0
 x213_v0_t1 window_x213 1.0
 x213_v0_t1 bottleneck_x213 0.6191444874568317
 x214_v1_t1 obj 0.108079158617876
 x214_v1_t1 one_v1 1.0
 x214_v1_t1 teammax_t1 1.0
 x214_v1_t1 teammin_t1 -1.0
 x214_v1_t1 slots_t1 -1.0
 x214_v1_t1 window_x214 1.0
 x214_v1_t1 bottleneck_x214 0.6719430846957051
 x215_v1_t1 obj 0.10799586062602466
 x215_v1_t1 one_v1 1.0
 x215_v1_t1 teammax_t1 1.0
 x215_v1_t1 teammin_t1 -1.0
 x215_v1_t1 slots_t1 -1.0
 x215_v1_t1 window_x215 1.0
 x215_v1_t1 bottleneck_x215 0.6719914873988357
 x216_v1_t1 obj 0.10800513017712818
 x216_v1_t1 one_v1 1.0
 x216_v1_t1 teammax_t1 1.0
 x216_v1_t1 teammin_t1 -1.0
 x216_v1_t1 slots_t1 -1.0
 x216_v1_t1 window_x216 1.0
 x216_v1_t1 bottleneck_x216 0.6720334167312512
 x217_v1_t1 obj 0.10800715200950944
 x217_v1_t1 one_v1 1.0
 x217_v1_t1 teammax_t1 1.0
 x217_v1_t1 teammin_t1 -1.0
 x217_v1_t1 slots_t1 -1.0
 x217_v1_t1 window_x217 1.0
 x217_v1_t1 bottleneck_x217 0.6720334872827324
 x218_v1_t1 obj 0.10857015625331955
 x218_v1_t1 one_v1 1.0
 x218_v1_t1 teammax_t1 1.0
 x218_v1_t1 teammin_t1 -1.0
 x218_v1_t1 slots_t1 -1.0
 x218_v1_t1 window_x218 1.0
 x218_v1_t1 bottleneck_x218 0.6791181666840521
 x219_v2_t1 obj 0.7050361094973073
 x219_v2_t1 one_v2 1.0
 x219_v2_t1 teammax_t1 1.0
 x219_v2_t1 teammin_t1 -1.0
 x219_v2_t1 slots_t1 -1.0
 x219_v2_t1 window_x219 1.0
 x219_v2_t1 bottleneck_x219 0.6776431930175747
 x220_v2_t1 obj 0.7050361094973073
 x220_v2_t1 one_v2 1.0
 x220_v2_t1 teammax_t1 1.0
 x220_v2_t1 teammin_t1 -1.0
 x220_v2_t1 slots_t1 -1.0
 x220_v2_t1 window_x220 1.0
 x220_v2_t1 bottleneck_x220 0.6776431930175747
 x221_v2_t1 obj 0.7050361094973073
 x221_v2_t1 one_v2 1.0
 x221_v2_t1 teammax_t1 1.0
 x221_v2_t1 teammin_t1 -1.0
 x221_v2_t1 slots_t1 -1.0
 x221_v2_t1 window_x221 1.0
 x221_v2_t1 bottleneck_x221 0.6776431930175747
 x222_v2_t1 obj 0.7050361094973073
 x222_v2_t1 one_v2 1.0
 x222_v2_t1 teammax_t1 1.0
 x222_v2_t1 teammin_t1 -1.0
 x222_v2_t1 slots_t1 -1.0
 x222_v2_t1 window_x222 1.0
 x222_v2_t1 bottleneck_x222 0.6776431930175747
 x223_v2_t1 obj 0.7050361094973073
 x223_v2_t1 one_v2 1.0
 x223_v2_t1 teammax_t1 1.0
 x223_v2_t1 teammin_t1 -1.0
 x223_v2_t1 slots_t1 -1.0
 x223_v2_t1 window_x223 1.0
 x223_v2_t1 bottleneck_x223 0.6776431930175747
 x224_v3_t1 obj 0.08744138371062528
 x224_v3_t1 one_v3 1.0
 x224_v3_t1 teammax_t1 1.0
 x224_v3_t1 teammin_t1 -1.0
 x224_v3_t1 slots_t1 -1.0
 x224_v3_t1 window_x224 1.0
 x224_v3_t1 bottleneck_x224 0.49064943845700015
 x225_v3_t1 obj 0.08744138371062528
 x225_v3_t1 one_v3 1.0
 x225_v3_t1 teammax_t1 1.0
 x225_v3_t1 teammin_t1 -1.0
 x225_v3_t1 slots_t1 -1.0
 x225_v3_t1 window_x225 1.0
 x225_v3_t1 bottleneck_x225 0.49064943845700015
 x226_v3_t1 obj 0.08744138371062528
 x226_v3_t1 one_v3 1.0
 x226_v3_t1 teammax_t1 1.0
 x226_v3_t1 teammin_t1 -1.0
 x226_v3_t1 slots_t1 -1.0
 x226_v3_t1 window_x226 1.0
 x226_v3_t1 bottleneck_x226 0.49064943845700015
 x227_v3_t1 obj 0.08744138371062528
 x227_v3_t1 one_v3 1.0
 x227_v3_t1 teammax_t1 1.0
 x227_v3_t1 teammin_t1 -1.0
 x227_v3_t1 slots_t1 -1.0
 x227_v3_t1 window_x227 1.0
 x227_v3_t1 bottleneck_x227 0.49064943845700015
 x228_v3_t1 obj 0.08744138371062528
 x228_v3_t1 one_v3 1.0
 x228_v3_t1 teammax_t1 1.0
 x228_v3_t1 teammin_t1 -1.0
 x228_v3_t1 slots_t1 -1.0
 x228_v3_t1 window_x228 1.0
 x228_v3_t1 bottleneck_x228 0.49064943845700015
 x229_v4_t1 obj 0.44824981968672556
 x229_v4_t1 one_v4 1.0
 x229_v4_t1 teammax_t1 1.0
 x229_v4_t1 teammin_t1 -1.0
 x229_v4_t1 slots_t1 -1.0
 x229_v4_t1 window_x229 1.0
 x229_v4_t1 bottleneck_x229 0.7259536291911874
 x230_v4_t1 obj 0.08067671714068261
 x230_v4_t1 one_v4 1.0
 x230_v4_t1 teammax_t1 1.0
 x230_v4_t1 teammin_t1 -1.0
 x230_v4_t1 slots_t1 -1.0
 x230_v4_t1 window_x230 1.0
 x230_v4_t1 bottleneck_x230 0.8304139178923703
 x231_v4_t1 obj 0.08059454479736984
 x231_v4_t1 one_v4 1.0
 x231_v4_t1 teammax_t1 1.0
 x231_v4_t1 teammin_t1 -1.0
 x231_v4_t1 slots_t1 -1.0
 x231_v4_t1 window_x231 1.0
 x231_v4_t1 bottleneck_x231 0.8304623205955011
 x232_v4_t1 obj 0.08060368908426921
 x232_v4_t1 one_v4 1.0
 x232_v4_t1 teammax_t1 1.0
 x232_v4_t1 teammin_t1 -1.0
 x232_v4_t1 slots_t1 -1.0
 x232_v4_t1 window_x232 1.0
 x232_v4_t1 bottleneck_x232 0.8305042499279165
 x233_v4_t1 obj 0.08060568359459126
 x233_v4_t1 one_v4 1.0
 x233_v4_t1 teammax_t1 1.0
 x233_v4_t1 teammin_t1 -1.0
 x233_v4_t1 slots_t1 -1.0
 x233_v4_t1 window_x233 1.0
 x233_v4_t1 bottleneck_x233 0.8305043204793977
 x234_v0_t2 obj 0.23665245032557672
 x234_v0_t2 one_v0 1.0
 x234_v0_t2 teammax_t2 1.0
 x234_v0_t2 teammin_t2 -1.0
 x234_v0_t2 slots_t2 -1.0
 x234_v0_t2 window_x234 1.0
 x234_v0_t2 bottleneck_x234 0.6196884056632792
 x235_v0_t2 obj 0.23665245032557672
 x235_v0_t2 one_v0 1.0
 x235_v0_t2 teammax_t2 1.0
 x235_v0_t2 teammin_t2 -1.0
 x235_v0_t2 slots_t2 -1.0
 x235_v0_t2 window_x235 1.0
 x235_v0_t2 bottleneck_x235 0.6196884056632792
 x236_v0_t2 obj 0.23665245032557672
 x236_v0_t2 one_v0 1.0
 x236_v0_t2 teammax_t2 1.0
 x236_v0_t2 teammin_t2 -1.0
 x236_v0_t2 slots_t2 -1.0
 x236_v0_t2 window_x236 1.0
 x236_v0_t2 bottleneck_x236 0.6196884056632792
 x237_v0_t2 obj 0.23665245032557672
 x237_v0_t2 one_v0 1.0
 x237_v0_t2 teammax_t2 1.0
 x237_v0_t2 teammin_t2 -1.0
 x237_v0_t2 slots_t2 -1.0
 x237_v0_t2 window_x237 1.0
 x237_v0_t2 bottleneck_x237 0.6196884056632792
 x238_v0_t2 obj 0.23665245032557672
 x238_v0_t2 one_v0 1.0
 x238_v0_t2 teammax_t2 1.0
 x238_v0_t2 teammin_t2 -1.0
 x238_v0_t2 slots_t2 -1.0
 x238_v0_t2 window_x238 1.0
 x238_v0_t2 bottleneck_x238 0.6196884056632792
 x239_v1_t2 obj 0.21222581556721337
 x239_v1_t2 one_v1 1.0
 x239_v1_t2 teammax_t2 1.0
 x239_v1_t2 teammin_t2 -1.0
 x239_v1_t2 slots_t2 -1.0
 x239_v1_t2 window_x239 1.0
 x239_v1_t2 bottleneck_x239 0.6307070470474966
 x240_v1_t2 obj 0.21222581556721337
 x240_v1_t2 one_v1 1.0
 x240_v1_t2 teammax_t2 1.0
 x240_v1_t2 teammin_t2 -1.0
 x240_v1_t2 slots_t2 -1.0
 x240_v1_t2 window_x240 1.0
 x240_v1_t2 bottleneck_x240 0.6307070470474966
 x241_v1_t2 obj 0.21222581556721337
 x241_v1_t2 one_v1 1.0
 x241_v1_t2 teammax_t2 1.0
 x241_v1_t2 teammin_t2 -1.0
 x241_v1_t2 slots_t2 -1.0
 x241_v1_t2 window_x241 1.0
 x241_v1_t2 bottleneck_x241 0.6307070470474966
 x242_v1_t2 obj 0.21222581556721337
 x242_v1_t2 one_v1 1.0
 x242_v1_t2 teammax_t2 1.0
 x242_v1_t2 teammin_t2 -1.0
 x242_v1_t2 slots_t2 -1.0
 x242_v1_t2 window_x242 1.0
 x242_v1_t2 bottleneck_x242 0.6307070470474966
 x243_v1_t2 obj 0.21222581556721337
 x243_v1_t2 one_v1 1.0
 x243_v1_t2 teammax_t2 1.0
 x243_v1_t2 teammin_t2 -1.0
 x243_v1_t2 slots_t2 -1.0
 x243_v1_t2 window_x243 1.0
 x243_v1_t2 bottleneck_x243 0.6307070470474966
 x244_v2_t2 obj 0.11217559314006331
 x244_v2_t2 one_v2 1.0
 x244_v2_t2 teammax_t2 1.0
 x244_v2_t2 teammin_t2 -1.0
 x244_v2_t2 slots_t2 -1.0
 x244_v2_t2 window_x244 1.0
 x244_v2_t2 bottleneck_x244 0.8700333035821328
 x245_v2_t2 obj 0.11250985813970216
 x245_v2_t2 one_v2 1.0
 x245_v2_t2 teammax_t2 1.0
 x245_v2_t2 teammin_t2 -1.0
 x245_v2_t2 slots_t2 -1.0
 x245_v2_t2 window_x245 1.0
 x245_v2_t2 bottleneck_x245 0.8987015350811437
 x246_v2_t2 obj 0.11108074051333329
 x246_v2_t2 one_v2 1.0
 x246_v2_t2 teammax_t2 1.0
 x246_v2_t2 teammin_t2 -1.0
 x246_v2_t2 slots_t2 -1.0
 x246_v2_t2 window_x246 1.0
 x246_v2_t2 bottleneck_x246 0.8997310960046451
 x247_v2_t2 obj 0.1128590607270019
 x247_v2_t2 one_v2 1.0
 x247_v2_t2 teammax_t2 1.0
 x247_v2_t2 teammin_t2 -1.0
 x247_v2_t2 slots_t2 -1.0
 x247_v2_t2 window_x247 1.0
 x247_v2_t2 bottleneck_x247 0.9006601947444439
 x248_v2_t2 obj 0.33809600329193235
 x248_v2_t2 one_v2 1.0
 x248_v2_t2 teammax_t2 1.0
 x248_v2_t2 teammin_t2 -1.0
 x248_v2_t2 slots_t2 -1.0
 x248_v2_t2 window_x248 1.0
 x248_v2_t2 bottleneck_x248 0.8960904007587993
 x249_v3_t2 obj 0.1369159337959376
 x249_v3_t2 one_v3 1.0
 x249_v3_t2 teammax_t2 1.0
 x249_v3_t2 teammin_t2 -1.0
 x249_v3_t2 slots_t2 -1.0
 x249_v3_t2 window_x249 1.0
 x249_v3_t2 bottleneck_x249 0.4908405318384295
 x250_v3_t2 obj 0.1369159337959376
 x250_v3_t2 one_v3 1.0
 x250_v3_t2 teammax_t2 1.0
 x250_v3_t2 teammin_t2 -1.0
 x250_v3_t2 slots_t2 -1.0
 x250_v3_t2 window_x250 1.0
 x250_v3_t2 bottleneck_x250 0.4908405318384295
 x251_v3_t2 obj 0.1369159337959376
 x251_v3_t2 one_v3 1.0
 x251_v3_t2 teammax_t2 1.0
 x251_v3_t2 teammin_t2 -1.0
 x251_v3_t2 slots_t2 -1.0
 x251_v3_t2 window_x251 1.0
 x251_v3_t2 bottleneck_x251 0.4908405318384295
 x252_v3_t2 obj 0.1369159337959376
 x252_v3_t2 one_v3 1.0
 x252_v3_t2 teammax_t2 1.0
 x252_v3_t2 teammin_t2 -1.0
 x252_v3_t2 slots_t2 -1.0
 x252_v3_t2 window_x252 1.0
 x252_v3_t2 bottleneck_x252 0.4908405318384295
 x253_v3_t2 obj 0.1369159337959376
 x253_v3_t2 one_v3 1.0
 x253_v3_t2 teammax_t2 1.0
 x253_v3_t2 teammin_t2 -1.0
 x253_v3_t2 slots_t2 -1.0
 x253_v3_t2 window_x253 1.0
 x253_v3_t2 bottleneck_x253 0.4908405318384295
 x254_v4_t2 obj 0.08758161870624989
 x254_v4_t2 one_v4 1.0
 x254_v4_t2 teammax_t2 1.0
 x254_v4_t2 teammin_t2 -1.0
 x254_v4_t2 slots_t2 -1.0
 x254_v4_t2 window_x254 1.0
 x254_v4_t2 bottleneck_x254 0.830183776879851
 x255_v4_t2 obj 0.08788200549646588
 x255_v4_t2 one_v4 1.0
 x255_v4_t2 teammax_t2 1.0
 x255_v4_t2 teammin_t2 -1.0
 x255_v4_t2 slots_t2 -1.0
 x255_v4_t2 window_x255 1.0
 x255_v4_t2 bottleneck_x255 0.858852008378862
 x256_v4_t2 obj 0.08659773087276951
 x256_v4_t2 one_v4 1.0
 x256_v4_t2 teammax_t2 1.0
 x256_v4_t2 teammin_t2 -1.0
 x256_v4_t2 slots_t2 -1.0
 x256_v4_t2 window_x256 1.0
 x256_v4_t2 bottleneck_x256 0.8598815693023635
 x257_v4_t2 obj 0.08819581592964741
 x257_v4_t2 one_v4 1.0
 x257_v4_t2 teammax_t2 1.0
 x257_v4_t2 teammin_t2 -1.0
 x257_v4_t2 slots_t2 -1.0
 x257_v4_t2 window_x257 1.0
 x257_v4_t2 bottleneck_x257 0.8608106680421621
 x258_v4_t2 obj 0.09065527348882454
 x258_v4_t2 one_v4 1.0
 x258_v4_t2 teammax_t2 1.0
 x258_v4_t2 teammin_t2 -1.0
 x258_v4_t2 slots_t2 -1.0
 x258_v4_t2 window_x258 1.0
 x258_v4_t2 bottleneck_x258 0.8807194317289203
 x259_v0_t3 obj 0.5073662602905217
 x259_v0_t3 one_v0 1.0
 x259_v0_t3 teammax_t3 1.0
 x259_v0_t3 teammin_t3 -1.0
 x259_v0_t3 slots_t3 -1.0
 x259_v0_t3 window_x259 1.0
 x259_v0_t3 bottleneck_x259 0.5302038480804182
 x260_v0_t3 obj 0.5073662602905217
 x260_v0_t3 one_v0 1.0
 x260_v0_t3 teammax_t3 1.0
 x260_v0_t3 teammin_t3 -1.0
 x260_v0_t3 slots_t3 -1.0
 x260_v0_t3 window_x260 1.0
 x260_v0_t3 bottleneck_x260 0.5302038480804182
 x261_v0_t3 obj 0.5073662602905217
 x261_v0_t3 one_v0 1.0
 x261_v0_t3 teammax_t3 1.0
 x261_v0_t3 teammin_t3 -1.0
 x261_v0_t3 slots_t3 -1.0
 x261_v0_t3 window_x261 1.0
 x261_v0_t3 bottleneck_x261 0.5302038480804182
 x262_v0_t3 obj 0.5073662602905217
 x262_v0_t3 one_v0 1.0
 x262_v0_t3 teammax_t3 1.0
 x262_v0_t3 teammin_t3 -1.0
 x262_v0_t3 slots_t3 -1.0
 x262_v0_t3 window_x262 1.0
 x262_v0_t3 bottleneck_x262 0.5302038480804182
 x263_v0_t3 obj 0.5073662602905217
 x263_v0_t3 one_v0 1.0
 x263_v0_t3 teammax_t3 1.0
 x263_v0_t3 teammin_t3 -1.0
 x263_v0_t3 slots_t3 -1.0
 x263_v0_t3 window_x263 1.0
 x263_v0_t3 bottleneck_x263 0.5302038480804182
 x264_v1_t3 obj 0.5639140342281999
 x264_v1_t3 one_v1 1.0
 x264_v1_t3 teammax_t3 1.0
 x264_v1_t3 teammin_t3 -1.0
 x264_v1_t3 slots_t3 -1.0
 x264_v1_t3 window_x264 1.0
 x264_v1_t3 bottleneck_x264 0.47320016060683406
 x265_v1_t3 obj 0.5639140342281999
 x265_v1_t3 one_v1 1.0
 x265_v1_t3 teammax_t3 1.0
 x265_v1_t3 teammin_t3 -1.0
 x265_v1_t3 slots_t3 -1.0
 x265_v1_t3 window_x265 1.0
 x265_v1_t3 bottleneck_x265 0.47320016060683406
 x266_v1_t3 obj 0.5639140342281999
 x266_v1_t3 one_v1 1.0
 x266_v1_t3 teammax_t3 1.0
 x266_v1_t3 teammin_t3 -1.0
 x266_v1_t3 slots_t3 -1.0
 x266_v1_t3 window_x266 1.0
 x266_v1_t3 bottleneck_x266 0.47320016060683406
 x267_v1_t3 obj 0.5639140342281999
 x267_v1_t3 one_v1 1.0
 x267_v1_t3 teammax_t3 1.0
 x267_v1_t3 teammin_t3 -1.0
 x267_v1_t3 slots_t3 -1.0
 x267_v1_t3 window_x267 1.0
 x267_v1_t3 bottleneck_x267 0.47320016060683406
 x268_v1_t3 obj 0.5639140342281999
 x268_v1_t3 one_v1 1.0
 x268_v1_t3 teammax_t3 1.0
 x268_v1_t3 teammin_t3 -1.0
 x268_v1_t3 slots_t3 -1.0
 x268_v1_t3 window_x268 1.0
 x268_v1_t3 bottleneck_x268 0.47320016060683406
 x269_v2_t3 obj 0.4642182123162976
 x269_v2_t3 one_v2 1.0
 x269_v2_t3 teammax_t3 1.0
 x269_v2_t3 teammin_t3 -1.0
 x269_v2_t3 slots_t3 -1.0
 x269_v2_t3 window_x269 1.0
 x269_v2_t3 bottleneck_x269 0.6973692027328077
 x270_v2_t3 obj 0.4642182123162976
 x270_v2_t3 one_v2 1.0
 x270_v2_t3 teammax_t3 1.0
 x270_v2_t3 teammin_t3 -1.0
 x270_v2_t3 slots_t3 -1.0
 x270_v2_t3 window_x270 1.0
 x270_v2_t3 bottleneck_x270 0.6973692027328077
 x271_v2_t3 obj 0.4230450400878731
 x271_v2_t3 one_v2 1.0
 x271_v2_t3 teammax_t3 1.0
 x271_v2_t3 teammin_t3 -1.0
 x271_v2_t3 slots_t3 -1.0
 x271_v2_t3 window_x271 1.0
 x271_v2_t3 bottleneck_x271 0.7811454608250499
 x272_v2_t3 obj 0.4230450400878731
 x272_v2_t3 one_v2 1.0
 x272_v2_t3 teammax_t3 1.0
 x272_v2_t3 teammin_t3 -1.0
 x272_v2_t3 slots_t3 -1.0
 x272_v2_t3 window_x272 1.0
 x272_v2_t3 bottleneck_x272 0.7811454608250499
 x273_v2_t3 obj 0.3094914575827621
 x273_v2_t3 one_v2 1.0
 x273_v2_t3 teammax_t3 1.0
 x273_v2_t3 teammin_t3 -1.0
 x273_v2_t3 slots_t3 -1.0
 x273_v2_t3 window_x273 1.0
 x273_v2_t3 bottleneck_x273 1.0
 x274_v3_t3 obj 0.29361982602975223
 x274_v3_t3 one_v3 1.0
 x274_v3_t3 teammax_t3 1.0
 x274_v3_t3 teammin_t3 -1.0
 x274_v3_t3 slots_t3 -1.0
 x274_v3_t3 window_x274 1.0
 x274_v3_t3 bottleneck_x274 0.6394787662367724
 x275_v3_t3 obj 0.29361982602975223
 x275_v3_t3 one_v3 1.0
 x275_v3_t3 teammax_t3 1.0
 x275_v3_t3 teammin_t3 -1.0
 x275_v3_t3 slots_t3 -1.0
 x275_v3_t3 window_x275 1.0
 x275_v3_t3 bottleneck_x275 0.6394787662367724
 x276_v3_t3 obj 0.29902770695945247
 x276_v3_t3 one_v3 1.0
 x276_v3_t3 teammax_t3 1.0
 x276_v3_t3 teammin_t3 -1.0
 x276_v3_t3 slots_t3 -1.0
 x276_v3_t3 window_x276 1.0
 x276_v3_t3 bottleneck_x276 0.6652497769992773
 x277_v3_t3 obj 0.2938011122079764
 x277_v3_t3 one_v3 1.0
 x277_v3_t3 teammax_t3 1.0
 x277_v3_t3 teammin_t3 -1.0
 x277_v3_t3 slots_t3 -1.0
 x277_v3_t3 window_x277 1.0
 x277_v3_t3 bottleneck_x277 0.6640250355938305
 x278_v3_t3 obj 0.10774600836117837
 x278_v3_t3 one_v3 1.0
 x278_v3_t3 teammax_t3 1.0
 x278_v3_t3 teammin_t3 -1.0
 x278_v3_t3 slots_t3 -1.0
 x278_v3_t3 window_x278 1.0
 x278_v3_t3 bottleneck_x278 0.7732046295426129
 x279_v4_t3 obj 0.2032710451449944
 x279_v4_t3 one_v4 1.0
 x279_v4_t3 teammax_t3 1.0
 x279_v4_t3 teammin_t3 -1.0
 x279_v4_t3 slots_t3 -1.0
 x279_v4_t3 window_x279 1.0
 x279_v4_t3 bottleneck_x279 0.5257075435117374
 x280_v4_t3 obj 0.2032710451449944
 x280_v4_t3 one_v4 1.0
 x280_v4_t3 teammax_t3 1.0
 x280_v4_t3 teammin_t3 -1.0
 x280_v4_t3 slots_t3 -1.0
 x280_v4_t3 window_x280 1.0
 x280_v4_t3 bottleneck_x280 0.5257075435117374
 x281_v4_t3 obj 0.16531405022490586
 x281_v4_t3 one_v4 1.0
 x281_v4_t3 teammax_t3 1.0
 x281_v4_t3 teammin_t3 -1.0
 x281_v4_t3 slots_t3 -1.0
 x281_v4_t3 window_x281 1.0
 x281_v4_t3 bottleneck_x281 0.6143198151353275
 x282_v4_t3 obj 0.16531405022490586
 x282_v4_t3 one_v4 1.0
 x282_v4_t3 teammax_t3 1.0
 x282_v4_t3 teammin_t3 -1.0
 x282_v4_t3 slots_t3 -1.0
 x282_v4_t3 window_x282 1.0
 x282_v4_t3 bottleneck_x282 0.6143198151353275
 x283_v4_t3 obj 0.02957877593905176
 x283_v4_t3 one_v4 1.0
 x283_v4_t3 teammax_t3 1.0
 x283_v4_t3 teammin_t3 -1.0
 x283_v4_t3 slots_t3 -1.0
 x283_v4_t3 window_x283 1.0
 x283_v4_t3 bottleneck_x283 0.821590317450874
 y0 obj -2.5
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -5.0
 y1 teammin_t1 2.0
 y1 tot_t1 -1.0
 y2 obj -2.5
 y2 teammax_t2 -5.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 y3 obj -2.5
 y3 teammax_t3 -4.0
 y3 teammin_t3 1.0
 y3 tot_t3 -1.0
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
 tot_t1_0 window_x81 -1.0
 tot_t1_0 window_x82 -1.0
 tot_t1_0 window_x83 -1.0
 tot_t1_0 window_x84 -1.0
 tot_t1_0 window_x85 -1.0
 tot_t1_0 window_x86 -1.0
 tot_t1_0 window_x87 -1.0
 tot_t1_0 window_x88 -1.0
 tot_t1_0 window_x89 -1.0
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
 tot_t1_0 window_x230 -1.0
 tot_t1_0 window_x231 -1.0
 tot_t1_0 window_x232 -1.0
 tot_t1_0 window_x233 -1.0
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
 MARKER 'MARKER' 'INTEND'
 z_t3_1 obj -1.0
 z_t3_1 slots_t3 1.0
 z_t3_2 obj -0.5
 z_t3_2 slots_t3 1.0
 z_t3_3 obj -0.3333333333333333
 z_t3_3 slots_t3 1.0
 z_t3_4 obj -0.25
 z_t3_4 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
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
 tot_t3_0 window_x165 -1.0
 tot_t3_0 window_x166 -1.0
 tot_t3_0 window_x167 -1.0
 tot_t3_0 window_x168 -1.0
 tot_t3_0 window_x169 -1.0
 tot_t3_0 window_x170 -1.0
 tot_t3_0 window_x171 -1.0
 tot_t3_0 window_x172 -1.0
 tot_t3_0 window_x173 -1.0
 tot_t3_0 window_x174 -1.0
 tot_t3_0 window_x175 -1.0
 tot_t3_0 window_x176 -1.0
 tot_t3_0 window_x177 -1.0
 tot_t3_0 window_x178 -1.0
 tot_t3_0 window_x179 -1.0
 tot_t3_0 window_x180 -1.0
 tot_t3_0 window_x181 -1.0
 tot_t3_0 window_x182 -1.0
 tot_t3_0 window_x183 -1.0
 tot_t3_0 window_x259 -1.0
 tot_t3_0 window_x260 -1.0
 tot_t3_0 window_x261 -1.0
 tot_t3_0 window_x262 -1.0
 tot_t3_0 window_x263 -1.0
 tot_t3_0 window_x264 -1.0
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
 BV bnd x9_v0_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v1_t0
 BV bnd x15_v1_t0
 BV bnd x16_v1_t0
 BV bnd x17_v1_t0
 BV bnd x18_v1_t0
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
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v4_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v4_t0
 BV bnd x41_v4_t0
 BV bnd x42_v4_t0
 BV bnd x43_v4_t0
 BV bnd x44_v0_t1
 BV bnd x45_v0_t1
 BV bnd x46_v0_t1
 BV bnd x47_v0_t1
 BV bnd x48_v0_t1
 BV bnd x49_v0_t1
 BV bnd x50_v0_t1
 BV bnd x51_v0_t1
 BV bnd x52_v0_t1
 BV bnd x53_v0_t1
 BV bnd x54_v0_t1
 BV bnd x55_v1_t1
 BV bnd x56_v1_t1
 BV bnd x57_v1_t1
 BV bnd x58_v1_t1
 BV bnd x59_v1_t1
 BV bnd x60_v1_t1
 BV bnd x61_v1_t1
 BV bnd x62_v1_t1
 BV bnd x63_v1_t1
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
 BV bnd x77_v3_t1
 BV bnd x78_v3_t1
 BV bnd x79_v3_t1
 BV bnd x80_v3_t1
 BV bnd x81_v4_t1
 BV bnd x82_v4_t1
 BV bnd x83_v4_t1
 BV bnd x84_v4_t1
 BV bnd x85_v4_t1
 BV bnd x86_v4_t1
 BV bnd x87_v4_t1
 BV bnd x88_v4_t1
 BV bnd x89_v4_t1
 BV bnd x90_v0_t2
 BV bnd x91_v0_t2
 BV bnd x92_v0_t2
 BV bnd x93_v0_t2
 BV bnd x94_v0_t2
 BV bnd x95_v0_t2
 BV bnd x96_v0_t2
 BV bnd x97_v0_t2
 BV bnd x98_v0_t2
 BV bnd x99_v0_t2
 BV bnd x100_v0_t2
 BV bnd x101_v0_t2
 BV bnd x102_v1_t2
 BV bnd x103_v1_t2
 BV bnd x104_v1_t2
 BV bnd x105_v1_t2
 BV bnd x106_v1_t2
 BV bnd x107_v1_t2
 BV bnd x108_v1_t2
 BV bnd x109_v1_t2
 BV bnd x110_v1_t2
 BV bnd x111_v1_t2
 BV bnd x112_v1_t2
 BV bnd x113_v1_t2
 BV bnd x114_v1_t2
 BV bnd x115_v1_t2
 BV bnd x116_v2_t2
 BV bnd x117_v2_t2
 BV bnd x118_v2_t2
 BV bnd x119_v2_t2
 BV bnd x120_v2_t2
 BV bnd x121_v2_t2
 BV bnd x122_v3_t2
 BV bnd x123_v3_t2
 BV bnd x124_v3_t2
 BV bnd x125_v3_t2
 BV bnd x126_v3_t2
 BV bnd x127_v3_t2
 BV bnd x128_v3_t2
 BV bnd x129_v3_t2
 BV bnd x130_v4_t2
 BV bnd x131_v4_t2
 BV bnd x132_v4_t2
 BV bnd x133_v4_t2
 BV bnd x134_v4_t2
 BV bnd x135_v4_t2
 BV bnd x136_v4_t2
 BV bnd x137_v4_t2
 BV bnd x138_v4_t2
 BV bnd x139_v4_t2
 BV bnd x140_v0_t3
 BV bnd x141_v0_t3
 BV bnd x142_v0_t3
 BV bnd x143_v0_t3
 BV bnd x144_v0_t3
 BV bnd x145_v0_t3
 BV bnd x146_v0_t3
 BV bnd x147_v0_t3
 BV bnd x148_v0_t3
 BV bnd x149_v0_t3
 BV bnd x150_v1_t3
 BV bnd x151_v1_t3
 BV bnd x152_v1_t3
 BV bnd x153_v1_t3
 BV bnd x154_v1_t3
 BV bnd x155_v1_t3
 BV bnd x156_v1_t3
 BV bnd x157_v1_t3
 BV bnd x158_v1_t3
 BV bnd x159_v2_t3
 BV bnd x160_v2_t3
 BV bnd x161_v2_t3
 BV bnd x162_v2_t3
 BV bnd x163_v2_t3
 BV bnd x164_v3_t3
 BV bnd x165_v3_t3
 BV bnd x166_v3_t3
 BV bnd x167_v3_t3
 BV bnd x168_v3_t3
 BV bnd x169_v3_t3
 BV bnd x170_v3_t3
 BV bnd x171_v3_t3
 BV bnd x172_v3_t3
 BV bnd x173_v3_t3
 BV bnd x174_v3_t3
 BV bnd x175_v4_t3
 BV bnd x176_v4_t3
 BV bnd x177_v4_t3
 BV bnd x178_v4_t3
 BV bnd x179_v4_t3
 BV bnd x180_v4_t3
 BV bnd x181_v4_t3
 BV bnd x182_v4_t3
 BV bnd x183_v4_t3
 BV bnd x184_v0_t0
 BV bnd x185_v0_t0
 BV bnd x186_v0_t0
 BV bnd x187_v0_t0
 BV bnd x188_v0_t0
 BV bnd x189_v1_t0
 BV bnd x190_v1_t0
 BV bnd x191_v1_t0
 BV bnd x192_v1_t0
 BV bnd x193_v1_t0
 BV bnd x194_v2_t0
 BV bnd x195_v2_t0
 BV bnd x196_v2_t0
 BV bnd x197_v2_t0
 BV bnd x198_v2_t0
 BV bnd x199_v3_t0
 BV bnd x200_v3_t0
 BV bnd x201_v3_t0
 BV bnd x202_v3_t0
 BV bnd x203_v3_t0
 BV bnd x204_v4_t0
 BV bnd x205_v4_t0
 BV bnd x206_v4_t0
 BV bnd x207_v4_t0
 BV bnd x208_v4_t0
 BV bnd x209_v0_t1
 BV bnd x210_v0_t1
 BV bnd x211_v0_t1
 BV bnd x212_v0_t1
 BV bnd x213_v0_t1
 BV bnd x214_v1_t1
 BV bnd x215_v1_t1
 BV bnd x216_v1_t1
 BV bnd x217_v1_t1
 BV bnd x218_v1_t1
 BV bnd x219_v2_t1
 BV bnd x220_v2_t1
 BV bnd x221_v2_t1
 BV bnd x222_v2_t1
 BV bnd x223_v2_t1
 BV bnd x224_v3_t1
 BV bnd x225_v3_t1
 BV bnd x226_v3_t1
 BV bnd x227_v3_t1
 BV bnd x228_v3_t1
 BV bnd x229_v4_t1
 BV bnd x230_v4_t1
 BV bnd x231_v4_t1
 BV bnd x232_v4_t1
 BV bnd x233_v4_t1
 BV bnd x234_v0_t2
 BV bnd x235_v0_t2
 BV bnd x236_v0_t2
 BV bnd x237_v0_t2
 BV bnd x238_v0_t2
 BV bnd x239_v1_t2
 BV bnd x240_v1_t2
 BV bnd x241_v1_t2
 BV bnd x242_v1_t2
 BV bnd x243_v1_t2
 BV bnd x244_v2_t2
 BV bnd x245_v2_t2
 BV bnd x246_v2_t2
 BV bnd x247_v2_t2
 BV bnd x248_v2_t2
 BV bnd x249_v3_t2
 BV bnd x250_v3_t2
 BV bnd x251_v3_t2
 BV bnd x252_v3_t2
 BV bnd x253_v3_t2
 BV bnd x254_v4_t2
 BV bnd x255_v4_t2
 BV bnd x256_v4_t2
 BV bnd x257_v4_t2
 BV bnd x258_v4_t2
 BV bnd x259_v0_t3
 BV bnd x260_v0_t3
 BV bnd x261_v0_t3
 BV bnd x262_v0_t3
 BV bnd x263_v0_t3
 BV bnd x264_v1_t3
 BV bnd x265_v1_t3
 BV bnd x266_v1_t3
 BV bnd x267_v1_t3
 BV bnd x268_v1_t3
 BV bnd x269_v2_t3
 BV bnd x270_v2_t3
 BV bnd x271_v2_t3
 BV bnd x272_v2_t3
 BV bnd x273_v2_t3
 BV bnd x274_v3_t3
 BV bnd x275_v3_t3
 BV bnd x276_v3_t3
 BV bnd x277_v3_t3
 BV bnd x278_v3_t3
 BV bnd x279_v4_t3
 BV bnd x280_v4_t3
 BV bnd x281_v4_t3
 BV bnd x282_v4_t3
 BV bnd x283_v4_t3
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
 BV bnd tot_t3_0
ENDATA
