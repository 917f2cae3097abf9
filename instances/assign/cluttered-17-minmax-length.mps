NAME cluttered-17-minmax-length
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.7593583340736934
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.4854953160959828
 x1_v0_t0 obj 0.7952714383464686
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.4632598105918974
 x2_v0_t0 obj 0.7390473482657268
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.48524154084283777
 x3_v0_t0 obj 0.9202140663899768
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.48390827922595925
 x4_v0_t0 obj 0.9217829772321458
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.4839204327251341
 x5_v0_t0 obj 0.2113677039785788
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.5300690622182228
 x6_v0_t0 obj 0.8962395276461059
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.5255371961716776
 x7_v1_t0 obj 0.08015095276621863
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.5086125662848682
 x8_v1_t0 obj 0.10043205660727812
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.47791604669624876
 x9_v1_t0 obj 0.0826008705295108
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.5119281076960309
 x10_v1_t0 obj 0.10063404232000278
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5350228835550512
 x11_v1_t0 obj 0.23411726102679878
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.5090129698417887
 x12_v1_t0 obj 0.13126222105083055
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.5349196395336031
 x13_v1_t0 obj 0.09940329389032704
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.5228120410224426
 x14_v2_t0 obj 0.07302566511674449
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.7144622843816595
 x15_v2_t0 obj 0.09097369271980911
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.6863620491034055
 x16_v2_t0 obj 0.07036467059552319
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.7711542782536356
 x17_v2_t0 obj 0.07071608457091019
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.7317815899721697
 x18_v2_t0 obj 0.07171196647925208
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.7176638878437426
 x19_v2_t0 obj 0.074712442848792
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.7169116567371768
 x20_v2_t0 obj 0.07707974364577755
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.7256747314919898
 x21_v2_t0 obj 0.08148582299760758
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.7462202622134096
 x22_v2_t0 obj 0.09208954166475958
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.7892849656202243
 x23_v3_t0 obj 0.28341421024419505
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.5898537726813574
 x24_v3_t0 obj 0.322805200892165
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.5099571667062024
 x25_v3_t0 obj 0.3178231516314162
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.5455982494634503
 x26_v3_t0 obj 0.2861422436140154
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.5691011919154082
 x27_v3_t0 obj 0.28711081951773654
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.6682206853095508
 x28_v3_t0 obj 0.21316907737290608
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.7143994657022306
 x29_v3_t0 obj 0.2154179118472192
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.6969216060802963
 x30_v3_t0 obj 0.2441458328782034
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.6809518949069633
 x31_v4_t0 obj 0.0816104845921386
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.4352166675126199
 x32_v4_t0 obj 0.09336180072355887
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.4207906688366962
 x33_v4_t0 obj 0.11191729787973542
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.4641318803289817
 x34_v4_t0 obj 0.0885099806761267
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.4459019129883379
 x35_v4_t0 obj 0.09087442631602217
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.44163391327428025
 x36_v4_t0 obj 0.10985272496558635
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.4574806911836158
 x37_v4_t0 obj 0.1867756642200386
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.4952443388893401
 x38_v5_t0 obj 0.11809255514244418
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x38_v5_t0 bottleneck_x38 0.6381903025241453
 x39_v5_t0 obj 0.13873683534005793
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x39_v5_t0 bottleneck_x39 0.624574218536962
 x40_v5_t0 obj 0.11402863658683152
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.6401909280429847
 x41_v5_t0 obj 0.11510505626500073
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x41_v5_t0 bottleneck_x41 0.6398897942744165
 x42_v5_t0 obj 0.12762946827089353
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x42_v5_t0 bottleneck_x42 0.6363856410658889
 x43_v5_t0 obj 0.12515194216738265
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x43_v5_t0 bottleneck_x43 0.6362779328736275
 x44_v5_t0 obj 0.12879584790035473
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x44_v5_t0 bottleneck_x44 0.6359666694875656
 x45_v5_t0 obj 0.2021307757367055
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x45_v5_t0 bottleneck_x45 0.6452400832382102
 x46_v5_t0 obj 0.10678138599843538
 x46_v5_t0 one_v5 1.0
 x46_v5_t0 teammax_t0 1.0
 x46_v5_t0 teammin_t0 -1.0
 x46_v5_t0 slots_t0 -1.0
 x46_v5_t0 window_x46 1.0
 x46_v5_t0 bottleneck_x46 0.6420144617683656
 x47_v6_t0 obj 0.20005825833896
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x47_v6_t0 bottleneck_x47 0.6217525952496948
 x48_v6_t0 obj 0.1641149905203569
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x48_v6_t0 bottleneck_x48 0.6206465200948887
 x49_v6_t0 obj 0.28179879251020945
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x49_v6_t0 bottleneck_x49 0.6178155620495419
 x50_v6_t0 obj 0.20556137495916668
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x50_v6_t0 bottleneck_x50 0.621124626084218
 x51_v6_t0 obj 0.20550641152483407
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x51_v6_t0 bottleneck_x51 0.6211169698798327
 x52_v6_t0 obj 0.1916764917204105
 x52_v6_t0 one_v6 1.0
 x52_v6_t0 teammax_t0 1.0
 x52_v6_t0 teammin_t0 -1.0
 x52_v6_t0 slots_t0 -1.0
 x52_v6_t0 window_x52 1.0
 x52_v6_t0 bottleneck_x52 0.621933537188515
 x53_v6_t0 obj 0.16730794461157897
 x53_v6_t0 one_v6 1.0
 x53_v6_t0 teammax_t0 1.0
 x53_v6_t0 teammin_t0 -1.0
 x53_v6_t0 slots_t0 -1.0
 x53_v6_t0 window_x53 1.0
 x53_v6_t0 bottleneck_x53 0.6235109913833204
 x54_v6_t0 obj 0.16705524941006591
 x54_v6_t0 one_v6 1.0
 x54_v6_t0 teammax_t0 1.0
 x54_v6_t0 teammin_t0 -1.0
 x54_v6_t0 slots_t0 -1.0
 x54_v6_t0 window_x54 1.0
 x54_v6_t0 bottleneck_x54 0.623417531758894
 x55_v6_t0 obj 0.1685475776544372
 x55_v6_t0 one_v6 1.0
 x55_v6_t0 teammax_t0 1.0
 x55_v6_t0 teammin_t0 -1.0
 x55_v6_t0 slots_t0 -1.0
 x55_v6_t0 window_x55 1.0
 x55_v6_t0 bottleneck_x55 0.6226694026355662
 x56_v6_t0 obj 0.20634419971800785
 x56_v6_t0 one_v6 1.0
 x56_v6_t0 teammax_t0 1.0
 x56_v6_t0 teammin_t0 -1.0
 x56_v6_t0 slots_t0 -1.0
 x56_v6_t0 window_x56 1.0
 x56_v6_t0 bottleneck_x56 0.6212235726053733
 x57_v6_t0 obj 0.28501497987505936
 x57_v6_t0 one_v6 1.0
 x57_v6_t0 teammax_t0 1.0
 x57_v6_t0 teammin_t0 -1.0
 x57_v6_t0 slots_t0 -1.0
 x57_v6_t0 window_x57 1.0
 x57_v6_t0 bottleneck_x57 0.6179116156246408
 x58_v6_t0 obj 0.19207709556368016
 x58_v6_t0 one_v6 1.0
 x58_v6_t0 teammax_t0 1.0
 x58_v6_t0 teammin_t0 -1.0
 x58_v6_t0 slots_t0 -1.0
 x58_v6_t0 window_x58 1.0
 x58_v6_t0 bottleneck_x58 0.6219920780378114
 x59_v0_t1 obj 0.653985463904923
 x59_v0_t1 one_v0 1.0
 x59_v0_t1 teammax_t1 1.0
 x59_v0_t1 teammin_t1 -1.0
 x59_v0_t1 slots_t1 -1.0
 x59_v0_t1 window_x59 1.0
 x59_v0_t1 bottleneck_x59 0.6257358726723324
 x60_v0_t1 obj 0.8908860357455035
 x60_v0_t1 one_v0 1.0
 x60_v0_t1 teammax_t1 1.0
 x60_v0_t1 teammin_t1 -1.0
 x60_v0_t1 slots_t1 -1.0
 x60_v0_t1 window_x60 1.0
 x60_v0_t1 bottleneck_x60 0.6075737285572681
 x61_v0_t1 obj 0.6753443468542596
 x61_v0_t1 one_v0 1.0
 x61_v0_t1 teammax_t1 1.0
 x61_v0_t1 teammin_t1 -1.0
 x61_v0_t1 slots_t1 -1.0
 x61_v0_t1 window_x61 1.0
 x61_v0_t1 bottleneck_x61 0.6854568964026272
 x62_v0_t1 obj 0.39168939186999496
 x62_v0_t1 one_v0 1.0
 x62_v0_t1 teammax_t1 1.0
 x62_v0_t1 teammin_t1 -1.0
 x62_v0_t1 slots_t1 -1.0
 x62_v0_t1 window_x62 1.0
 x62_v0_t1 bottleneck_x62 0.6290231460634959
 x63_v0_t1 obj 0.6631726573332367
 x63_v0_t1 one_v0 1.0
 x63_v0_t1 teammax_t1 1.0
 x63_v0_t1 teammin_t1 -1.0
 x63_v0_t1 slots_t1 -1.0
 x63_v0_t1 window_x63 1.0
 x63_v0_t1 bottleneck_x63 0.6251564419884897
 x64_v0_t1 obj 0.6461363909279013
 x64_v0_t1 one_v0 1.0
 x64_v0_t1 teammax_t1 1.0
 x64_v0_t1 teammin_t1 -1.0
 x64_v0_t1 slots_t1 -1.0
 x64_v0_t1 window_x64 1.0
 x64_v0_t1 bottleneck_x64 0.6256206854552667
 x65_v0_t1 obj 0.2463970056827075
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x65_v0_t1 bottleneck_x65 0.6631706043094471
 x66_v0_t1 obj 1.0
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x66_v0_t1 bottleneck_x66 0.6793515743466434
 x67_v0_t1 obj 0.6840816996523363
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x67_v0_t1 bottleneck_x67 0.6853098770550133
 x68_v1_t1 obj 0.11250416771278732
 x68_v1_t1 one_v1 1.0
 x68_v1_t1 teammax_t1 1.0
 x68_v1_t1 teammin_t1 -1.0
 x68_v1_t1 slots_t1 -1.0
 x68_v1_t1 window_x68 1.0
 x68_v1_t1 bottleneck_x68 0.6201859753787171
 x69_v1_t1 obj 0.13874302525773102
 x69_v1_t1 one_v1 1.0
 x69_v1_t1 teammax_t1 1.0
 x69_v1_t1 teammin_t1 -1.0
 x69_v1_t1 slots_t1 -1.0
 x69_v1_t1 window_x69 1.0
 x69_v1_t1 bottleneck_x69 0.5999972230231956
 x70_v1_t1 obj 0.11932356878450627
 x70_v1_t1 one_v1 1.0
 x70_v1_t1 teammax_t1 1.0
 x70_v1_t1 teammin_t1 -1.0
 x70_v1_t1 slots_t1 -1.0
 x70_v1_t1 window_x70 1.0
 x70_v1_t1 bottleneck_x70 0.6261059361069958
 x71_v1_t1 obj 0.11566515524828612
 x71_v1_t1 one_v1 1.0
 x71_v1_t1 teammax_t1 1.0
 x71_v1_t1 teammin_t1 -1.0
 x71_v1_t1 slots_t1 -1.0
 x71_v1_t1 window_x71 1.0
 x71_v1_t1 bottleneck_x71 0.621736641899116
 x72_v1_t1 obj 0.13339234201236
 x72_v1_t1 one_v1 1.0
 x72_v1_t1 teammax_t1 1.0
 x72_v1_t1 teammin_t1 -1.0
 x72_v1_t1 slots_t1 -1.0
 x72_v1_t1 window_x72 1.0
 x72_v1_t1 bottleneck_x72 0.6478114439257195
 x73_v1_t1 obj 0.16366669723271185
 x73_v1_t1 one_v1 1.0
 x73_v1_t1 teammax_t1 1.0
 x73_v1_t1 teammin_t1 -1.0
 x73_v1_t1 slots_t1 -1.0
 x73_v1_t1 window_x73 1.0
 x73_v1_t1 bottleneck_x73 0.6465766427565305
 x74_v2_t1 obj 0.11170524421298728
 x74_v2_t1 one_v2 1.0
 x74_v2_t1 teammax_t1 1.0
 x74_v2_t1 teammin_t1 -1.0
 x74_v2_t1 slots_t1 -1.0
 x74_v2_t1 window_x74 1.0
 x74_v2_t1 bottleneck_x74 0.8003052207667264
 x75_v2_t1 obj 0.14850019031749787
 x75_v2_t1 one_v2 1.0
 x75_v2_t1 teammax_t1 1.0
 x75_v2_t1 teammin_t1 -1.0
 x75_v2_t1 slots_t1 -1.0
 x75_v2_t1 window_x75 1.0
 x75_v2_t1 bottleneck_x75 0.7430601159315471
 x76_v2_t1 obj 0.10929102600595696
 x76_v2_t1 one_v2 1.0
 x76_v2_t1 teammax_t1 1.0
 x76_v2_t1 teammin_t1 -1.0
 x76_v2_t1 slots_t1 -1.0
 x76_v2_t1 window_x76 1.0
 x76_v2_t1 bottleneck_x76 0.8562305139326682
 x77_v2_t1 obj 0.10945056933435551
 x77_v2_t1 one_v2 1.0
 x77_v2_t1 teammax_t1 1.0
 x77_v2_t1 teammin_t1 -1.0
 x77_v2_t1 slots_t1 -1.0
 x77_v2_t1 window_x77 1.0
 x77_v2_t1 bottleneck_x77 0.8175221386504254
 x78_v2_t1 obj 0.11039140190197352
 x78_v2_t1 one_v2 1.0
 x78_v2_t1 teammax_t1 1.0
 x78_v2_t1 teammin_t1 -1.0
 x78_v2_t1 slots_t1 -1.0
 x78_v2_t1 window_x78 1.0
 x78_v2_t1 bottleneck_x78 0.8035427345909554
 x79_v2_t1 obj 0.11335607813792982
 x79_v2_t1 one_v2 1.0
 x79_v2_t1 teammax_t1 1.0
 x79_v2_t1 teammin_t1 -1.0
 x79_v2_t1 slots_t1 -1.0
 x79_v2_t1 window_x79 1.0
 x79_v2_t1 bottleneck_x79 0.8026505693275714
 x80_v2_t1 obj 0.11572228581072683
 x80_v2_t1 one_v2 1.0
 x80_v2_t1 teammax_t1 1.0
 x80_v2_t1 teammin_t1 -1.0
 x80_v2_t1 slots_t1 -1.0
 x80_v2_t1 window_x80 1.0
 x80_v2_t1 bottleneck_x80 0.8114831454405234
 x81_v2_t1 obj 0.12006670383705334
 x81_v2_t1 one_v2 1.0
 x81_v2_t1 teammax_t1 1.0
 x81_v2_t1 teammin_t1 -1.0
 x81_v2_t1 slots_t1 -1.0
 x81_v2_t1 window_x81 1.0
 x81_v2_t1 bottleneck_x81 0.832086095931075
 x82_v2_t1 obj 0.13046327843548988
 x82_v2_t1 one_v2 1.0
 x82_v2_t1 teammax_t1 1.0
 x82_v2_t1 teammin_t1 -1.0
 x82_v2_t1 slots_t1 -1.0
 x82_v2_t1 window_x82 1.0
 x82_v2_t1 bottleneck_x82 0.8747712652255336
 x83_v3_t1 obj 0.3342078892446296
 x83_v3_t1 one_v3 1.0
 x83_v3_t1 teammax_t1 1.0
 x83_v3_t1 teammin_t1 -1.0
 x83_v3_t1 slots_t1 -1.0
 x83_v3_t1 window_x83 1.0
 x83_v3_t1 bottleneck_x83 0.7305920805595865
 x84_v3_t1 obj 0.401462781359952
 x84_v3_t1 one_v3 1.0
 x84_v3_t1 teammax_t1 1.0
 x84_v3_t1 teammin_t1 -1.0
 x84_v3_t1 slots_t1 -1.0
 x84_v3_t1 window_x84 1.0
 x84_v3_t1 bottleneck_x84 0.6512720711975839
 x85_v3_t1 obj 0.3690813284948025
 x85_v3_t1 one_v3 1.0
 x85_v3_t1 teammax_t1 1.0
 x85_v3_t1 teammin_t1 -1.0
 x85_v3_t1 slots_t1 -1.0
 x85_v3_t1 window_x85 1.0
 x85_v3_t1 bottleneck_x85 0.6828469970078802
 x86_v3_t1 obj 0.3351287467995967
 x86_v3_t1 one_v3 1.0
 x86_v3_t1 teammax_t1 1.0
 x86_v3_t1 teammin_t1 -1.0
 x86_v3_t1 slots_t1 -1.0
 x86_v3_t1 window_x86 1.0
 x86_v3_t1 bottleneck_x86 0.7059104137160336
 x87_v3_t1 obj 0.3400876243242096
 x87_v3_t1 one_v3 1.0
 x87_v3_t1 teammax_t1 1.0
 x87_v3_t1 teammin_t1 -1.0
 x87_v3_t1 slots_t1 -1.0
 x87_v3_t1 window_x87 1.0
 x87_v3_t1 bottleneck_x87 0.8539166729530153
 x88_v3_t1 obj 0.2590897360768564
 x88_v3_t1 one_v3 1.0
 x88_v3_t1 teammax_t1 1.0
 x88_v3_t1 teammin_t1 -1.0
 x88_v3_t1 slots_t1 -1.0
 x88_v3_t1 window_x88 1.0
 x88_v3_t1 bottleneck_x88 0.8236505417613619
 x89_v3_t1 obj 0.26179261495663003
 x89_v3_t1 one_v3 1.0
 x89_v3_t1 teammax_t1 1.0
 x89_v3_t1 teammin_t1 -1.0
 x89_v3_t1 slots_t1 -1.0
 x89_v3_t1 window_x89 1.0
 x89_v3_t1 bottleneck_x89 0.8083918861342073
 x90_v3_t1 obj 0.2864906529835158
 x90_v3_t1 one_v3 1.0
 x90_v3_t1 teammax_t1 1.0
 x90_v3_t1 teammin_t1 -1.0
 x90_v3_t1 slots_t1 -1.0
 x90_v3_t1 window_x90 1.0
 x90_v3_t1 bottleneck_x90 0.7939395073678046
 x91_v4_t1 obj 0.1291188711781543
 x91_v4_t1 one_v4 1.0
 x91_v4_t1 teammax_t1 1.0
 x91_v4_t1 teammin_t1 -1.0
 x91_v4_t1 slots_t1 -1.0
 x91_v4_t1 window_x91 1.0
 x91_v4_t1 bottleneck_x91 0.5466192840943878
 x92_v4_t1 obj 0.15988783293993278
 x92_v4_t1 one_v4 1.0
 x92_v4_t1 teammax_t1 1.0
 x92_v4_t1 teammin_t1 -1.0
 x92_v4_t1 slots_t1 -1.0
 x92_v4_t1 window_x92 1.0
 x92_v4_t1 bottleneck_x92 0.5738097571097817
 x93_v4_t1 obj 0.13578631134631536
 x93_v4_t1 one_v4 1.0
 x93_v4_t1 teammax_t1 1.0
 x93_v4_t1 teammin_t1 -1.0
 x93_v4_t1 slots_t1 -1.0
 x93_v4_t1 window_x93 1.0
 x93_v4_t1 bottleneck_x93 0.5552953876413603
 x94_v4_t1 obj 0.1385906547090106
 x94_v4_t1 one_v4 1.0
 x94_v4_t1 teammax_t1 1.0
 x94_v4_t1 teammin_t1 -1.0
 x94_v4_t1 slots_t1 -1.0
 x94_v4_t1 window_x94 1.0
 x94_v4_t1 bottleneck_x94 0.5545977022643099
 x95_v4_t1 obj 0.15768081393987413
 x95_v4_t1 one_v4 1.0
 x95_v4_t1 teammax_t1 1.0
 x95_v4_t1 teammin_t1 -1.0
 x95_v4_t1 slots_t1 -1.0
 x95_v4_t1 window_x95 1.0
 x95_v4_t1 bottleneck_x95 0.5708501098041199
 x96_v4_t1 obj 0.23864205183385398
 x96_v4_t1 one_v4 1.0
 x96_v4_t1 teammax_t1 1.0
 x96_v4_t1 teammin_t1 -1.0
 x96_v4_t1 slots_t1 -1.0
 x96_v4_t1 window_x96 1.0
 x96_v4_t1 bottleneck_x96 0.60857854212131
 x97_v5_t1 obj 0.14030583989538706
 x97_v5_t1 one_v5 1.0
 x97_v5_t1 teammax_t1 1.0
 x97_v5_t1 teammin_t1 -1.0
 x97_v5_t1 slots_t1 -1.0
 x97_v5_t1 window_x97 1.0
 x97_v5_t1 bottleneck_x97 0.7257146232511565
 x98_v5_t1 obj 0.1952931102926339
 x98_v5_t1 one_v5 1.0
 x98_v5_t1 teammax_t1 1.0
 x98_v5_t1 teammin_t1 -1.0
 x98_v5_t1 slots_t1 -1.0
 x98_v5_t1 window_x98 1.0
 x98_v5_t1 bottleneck_x98 0.6813624815549812
 x99_v5_t1 obj 0.13376981267665003
 x99_v5_t1 one_v5 1.0
 x99_v5_t1 teammax_t1 1.0
 x99_v5_t1 teammin_t1 -1.0
 x99_v5_t1 slots_t1 -1.0
 x99_v5_t1 window_x99 1.0
 x99_v5_t1 bottleneck_x99 0.7292930802679295
 x100_v5_t1 obj 0.15386646889486869
 x100_v5_t1 one_v5 1.0
 x100_v5_t1 teammax_t1 1.0
 x100_v5_t1 teammin_t1 -1.0
 x100_v5_t1 slots_t1 -1.0
 x100_v5_t1 window_x100 1.0
 x100_v5_t1 bottleneck_x100 0.7227045445491022
 x101_v5_t1 obj 0.14301891189813082
 x101_v5_t1 one_v5 1.0
 x101_v5_t1 teammax_t1 1.0
 x101_v5_t1 teammin_t1 -1.0
 x101_v5_t1 slots_t1 -1.0
 x101_v5_t1 window_x101 1.0
 x101_v5_t1 bottleneck_x101 0.7247771026425883
 x102_v5_t1 obj 0.14646070121299512
 x102_v5_t1 one_v5 1.0
 x102_v5_t1 teammax_t1 1.0
 x102_v5_t1 teammin_t1 -1.0
 x102_v5_t1 slots_t1 -1.0
 x102_v5_t1 window_x102 1.0
 x102_v5_t1 bottleneck_x102 0.7233473791123335
 x103_v5_t1 obj 0.14951672703165989
 x103_v5_t1 one_v5 1.0
 x103_v5_t1 teammax_t1 1.0
 x103_v5_t1 teammin_t1 -1.0
 x103_v5_t1 slots_t1 -1.0
 x103_v5_t1 window_x103 1.0
 x103_v5_t1 bottleneck_x103 0.7226834930107447
 x104_v5_t1 obj 0.22366274373458303
 x104_v5_t1 one_v5 1.0
 x104_v5_t1 teammax_t1 1.0
 x104_v5_t1 teammin_t1 -1.0
 x104_v5_t1 slots_t1 -1.0
 x104_v5_t1 window_x104 1.0
 x104_v5_t1 bottleneck_x104 0.7322143094333022
 x105_v5_t1 obj 0.1370931309394206
 x105_v5_t1 one_v5 1.0
 x105_v5_t1 teammax_t1 1.0
 x105_v5_t1 teammin_t1 -1.0
 x105_v5_t1 slots_t1 -1.0
 x105_v5_t1 window_x105 1.0
 x105_v5_t1 bottleneck_x105 0.7281789290068997
 x106_v6_t1 obj 0.24761712550578974
 x106_v6_t1 one_v6 1.0
 x106_v6_t1 teammax_t1 1.0
 x106_v6_t1 teammin_t1 -1.0
 x106_v6_t1 slots_t1 -1.0
 x106_v6_t1 window_x106 1.0
 x106_v6_t1 bottleneck_x106 0.684895701186885
 x107_v6_t1 obj 0.24761712550578974
 x107_v6_t1 one_v6 1.0
 x107_v6_t1 teammax_t1 1.0
 x107_v6_t1 teammin_t1 -1.0
 x107_v6_t1 slots_t1 -1.0
 x107_v6_t1 window_x107 1.0
 x107_v6_t1 bottleneck_x107 0.684895701186885
 x108_v6_t1 obj 0.24761712550578974
 x108_v6_t1 one_v6 1.0
 x108_v6_t1 teammax_t1 1.0
 x108_v6_t1 teammin_t1 -1.0
 x108_v6_t1 slots_t1 -1.0
 x108_v6_t1 window_x108 1.0
 x108_v6_t1 bottleneck_x108 0.684895701186885
 x109_v6_t1 obj 0.24761712550578974
 x109_v6_t1 one_v6 1.0
 x109_v6_t1 teammax_t1 1.0
 x109_v6_t1 teammin_t1 -1.0
 x109_v6_t1 slots_t1 -1.0
 x109_v6_t1 window_x109 1.0
 x109_v6_t1 bottleneck_x109 0.684895701186885
 x110_v6_t1 obj 0.24761712550578974
 x110_v6_t1 one_v6 1.0
 x110_v6_t1 teammax_t1 1.0
 x110_v6_t1 teammin_t1 -1.0
 x110_v6_t1 slots_t1 -1.0
 x110_v6_t1 window_x110 1.0
 x110_v6_t1 bottleneck_x110 0.684895701186885
 x111_v6_t1 obj 0.24761712550578974
 x111_v6_t1 one_v6 1.0
 x111_v6_t1 teammax_t1 1.0
 x111_v6_t1 teammin_t1 -1.0
 x111_v6_t1 slots_t1 -1.0
 x111_v6_t1 window_x111 1.0
 x111_v6_t1 bottleneck_x111 0.684895701186885
 x112_v6_t1 obj 0.24761712550578974
 x112_v6_t1 one_v6 1.0
 x112_v6_t1 teammax_t1 1.0
 x112_v6_t1 teammin_t1 -1.0
 x112_v6_t1 slots_t1 -1.0
 x112_v6_t1 window_x112 1.0
 x112_v6_t1 bottleneck_x112 0.684895701186885
 x113_v6_t1 obj 0.24761712550578974
 x113_v6_t1 one_v6 1.0
 x113_v6_t1 teammax_t1 1.0
 x113_v6_t1 teammin_t1 -1.0
 x113_v6_t1 slots_t1 -1.0
 x113_v6_t1 window_x113 1.0
 x113_v6_t1 bottleneck_x113 0.684895701186885
 x114_v6_t1 obj 0.24761712550578974
 x114_v6_t1 one_v6 1.0
 x114_v6_t1 teammax_t1 1.0
 x114_v6_t1 teammin_t1 -1.0
 x114_v6_t1 slots_t1 -1.0
 x114_v6_t1 window_x114 1.0
 x114_v6_t1 bottleneck_x114 0.684895701186885
 x115_v6_t1 obj 0.24761712550578974
 x115_v6_t1 one_v6 1.0
 x115_v6_t1 teammax_t1 1.0
 x115_v6_t1 teammin_t1 -1.0
 x115_v6_t1 slots_t1 -1.0
 x115_v6_t1 window_x115 1.0
 x115_v6_t1 bottleneck_x115 0.684895701186885
 x116_v6_t1 obj 0.24761712550578974
 x116_v6_t1 one_v6 1.0
 x116_v6_t1 teammax_t1 1.0
 x116_v6_t1 teammin_t1 -1.0
 x116_v6_t1 slots_t1 -1.0
 x116_v6_t1 window_x116 1.0
 x116_v6_t1 bottleneck_x116 0.684895701186885
 x117_v6_t1 obj 0.24761712550578974
 x117_v6_t1 one_v6 1.0
 x117_v6_t1 teammax_t1 1.0
 x117_v6_t1 teammin_t1 -1.0
 x117_v6_t1 slots_t1 -1.0
 x117_v6_t1 window_x117 1.0
 x117_v6_t1 bottleneck_x117 0.684895701186885
 x118_v0_t2 obj 0.5356366841903263
 x118_v0_t2 one_v0 1.0
 x118_v0_t2 teammax_t2 1.0
 x118_v0_t2 teammin_t2 -1.0
 x118_v0_t2 slots_t2 -1.0
 x118_v0_t2 window_x118 1.0
 x118_v0_t2 bottleneck_x118 0.6184942121571241
 x119_v0_t2 obj 0.6052806877315025
 x119_v0_t2 one_v0 1.0
 x119_v0_t2 teammax_t2 1.0
 x119_v0_t2 teammin_t2 -1.0
 x119_v0_t2 slots_t2 -1.0
 x119_v0_t2 window_x119 1.0
 x119_v0_t2 bottleneck_x119 0.6133677942968788
 x120_v0_t2 obj 0.5780173781655089
 x120_v0_t2 one_v0 1.0
 x120_v0_t2 teammax_t2 1.0
 x120_v0_t2 teammin_t2 -1.0
 x120_v0_t2 slots_t2 -1.0
 x120_v0_t2 window_x120 1.0
 x120_v0_t2 bottleneck_x120 0.6204588301070108
 x121_v0_t2 obj 0.4189477773289809
 x121_v0_t2 one_v0 1.0
 x121_v0_t2 teammax_t2 1.0
 x121_v0_t2 teammin_t2 -1.0
 x121_v0_t2 slots_t2 -1.0
 x121_v0_t2 window_x121 1.0
 x121_v0_t2 bottleneck_x121 0.6202543261587743
 x122_v0_t2 obj 0.543047402624382
 x122_v0_t2 one_v0 1.0
 x122_v0_t2 teammax_t2 1.0
 x122_v0_t2 teammin_t2 -1.0
 x122_v0_t2 slots_t2 -1.0
 x122_v0_t2 window_x122 1.0
 x122_v0_t2 bottleneck_x122 0.6183207583387202
 x123_v0_t2 obj 0.5511592070963409
 x123_v0_t2 one_v0 1.0
 x123_v0_t2 teammax_t2 1.0
 x123_v0_t2 teammin_t2 -1.0
 x123_v0_t2 slots_t2 -1.0
 x123_v0_t2 window_x123 1.0
 x123_v0_t2 bottleneck_x123 0.6182219808824261
 x124_v0_t2 obj 0.21100498274781038
 x124_v0_t2 one_v0 1.0
 x124_v0_t2 teammax_t2 1.0
 x124_v0_t2 teammin_t2 -1.0
 x124_v0_t2 slots_t2 -1.0
 x124_v0_t2 window_x124 1.0
 x124_v0_t2 bottleneck_x124 0.6561032804124459
 x125_v0_t2 obj 0.49483706866754623
 x125_v0_t2 one_v0 1.0
 x125_v0_t2 teammax_t2 1.0
 x125_v0_t2 teammin_t2 -1.0
 x125_v0_t2 slots_t2 -1.0
 x125_v0_t2 window_x125 1.0
 x125_v0_t2 bottleneck_x125 0.6817783097937957
 x126_v0_t2 obj 0.5793882402149764
 x126_v0_t2 one_v0 1.0
 x126_v0_t2 teammax_t2 1.0
 x126_v0_t2 teammin_t2 -1.0
 x126_v0_t2 slots_t2 -1.0
 x126_v0_t2 window_x126 1.0
 x126_v0_t2 bottleneck_x126 0.620425252457415
 x127_v1_t2 obj 0.08261249107569983
 x127_v1_t2 one_v1 1.0
 x127_v1_t2 teammax_t2 1.0
 x127_v1_t2 teammin_t2 -1.0
 x127_v1_t2 slots_t2 -1.0
 x127_v1_t2 window_x127 1.0
 x127_v1_t2 bottleneck_x127 0.6087763746899212
 x128_v1_t2 obj 0.09699803959905996
 x128_v1_t2 one_v1 1.0
 x128_v1_t2 teammax_t2 1.0
 x128_v1_t2 teammin_t2 -1.0
 x128_v1_t2 slots_t2 -1.0
 x128_v1_t2 window_x128 1.0
 x128_v1_t2 bottleneck_x128 0.5923695182237905
 x129_v1_t2 obj 0.08952469759080861
 x129_v1_t2 one_v1 1.0
 x129_v1_t2 teammax_t2 1.0
 x129_v1_t2 teammin_t2 -1.0
 x129_v1_t2 slots_t2 -1.0
 x129_v1_t2 window_x129 1.0
 x129_v1_t2 bottleneck_x129 0.6147299786551873
 x130_v1_t2 obj 0.08520402261409679
 x130_v1_t2 one_v1 1.0
 x130_v1_t2 teammax_t2 1.0
 x130_v1_t2 teammin_t2 -1.0
 x130_v1_t2 slots_t2 -1.0
 x130_v1_t2 window_x130 1.0
 x130_v1_t2 bottleneck_x130 0.6127371240493688
 x131_v1_t2 obj 0.10323988977046183
 x131_v1_t2 one_v1 1.0
 x131_v1_t2 teammax_t2 1.0
 x131_v1_t2 teammin_t2 -1.0
 x131_v1_t2 slots_t2 -1.0
 x131_v1_t2 window_x131 1.0
 x131_v1_t2 bottleneck_x131 0.6361265959878588
 x132_v1_t2 obj 0.13399940387576784
 x132_v1_t2 one_v1 1.0
 x132_v1_t2 teammax_t2 1.0
 x132_v1_t2 teammin_t2 -1.0
 x132_v1_t2 slots_t2 -1.0
 x132_v1_t2 window_x132 1.0
 x132_v1_t2 bottleneck_x132 0.6353099933805277
 x133_v2_t2 obj 0.07587653485448174
 x133_v2_t2 one_v2 1.0
 x133_v2_t2 teammax_t2 1.0
 x133_v2_t2 teammin_t2 -1.0
 x133_v2_t2 slots_t2 -1.0
 x133_v2_t2 window_x133 1.0
 x133_v2_t2 bottleneck_x133 0.7912948987372596
 x134_v2_t2 obj 0.10724194598511774
 x134_v2_t2 one_v2 1.0
 x134_v2_t2 teammax_t2 1.0
 x134_v2_t2 teammin_t2 -1.0
 x134_v2_t2 slots_t2 -1.0
 x134_v2_t2 window_x134 1.0
 x134_v2_t2 bottleneck_x134 0.7310101982586288
 x135_v2_t2 obj 0.07335793344043255
 x135_v2_t2 one_v2 1.0
 x135_v2_t2 teammax_t2 1.0
 x135_v2_t2 teammin_t2 -1.0
 x135_v2_t2 slots_t2 -1.0
 x135_v2_t2 window_x135 1.0
 x135_v2_t2 bottleneck_x135 0.8459314333887644
 x136_v2_t2 obj 0.07378261081956812
 x136_v2_t2 one_v2 1.0
 x136_v2_t2 teammax_t2 1.0
 x136_v2_t2 teammin_t2 -1.0
 x136_v2_t2 slots_t2 -1.0
 x136_v2_t2 window_x136 1.0
 x136_v2_t2 bottleneck_x136 0.8084056326612191
 x137_v2_t2 obj 0.07472333377324286
 x137_v2_t2 one_v2 1.0
 x137_v2_t2 teammax_t2 1.0
 x137_v2_t2 teammin_t2 -1.0
 x137_v2_t2 slots_t2 -1.0
 x137_v2_t2 window_x137 1.0
 x137_v2_t2 bottleneck_x137 0.7946056173112851
 x138_v2_t2 obj 0.07741019477206904
 x138_v2_t2 one_v2 1.0
 x138_v2_t2 teammax_t2 1.0
 x138_v2_t2 teammin_t2 -1.0
 x138_v2_t2 slots_t2 -1.0
 x138_v2_t2 window_x138 1.0
 x138_v2_t2 bottleneck_x138 0.7935341836850276
 x139_v2_t2 obj 0.07978025391896465
 x139_v2_t2 one_v2 1.0
 x139_v2_t2 teammax_t2 1.0
 x139_v2_t2 teammin_t2 -1.0
 x139_v2_t2 slots_t2 -1.0
 x139_v2_t2 window_x139 1.0
 x139_v2_t2 bottleneck_x139 0.8023950665580002
 x140_v2_t2 obj 0.08422967296243049
 x140_v2_t2 one_v2 1.0
 x140_v2_t2 teammax_t2 1.0
 x140_v2_t2 teammin_t2 -1.0
 x140_v2_t2 slots_t2 -1.0
 x140_v2_t2 window_x140 1.0
 x140_v2_t2 bottleneck_x140 0.8230499350014211
 x141_v2_t2 obj 0.09443129390647517
 x141_v2_t2 one_v2 1.0
 x141_v2_t2 teammax_t2 1.0
 x141_v2_t2 teammin_t2 -1.0
 x141_v2_t2 slots_t2 -1.0
 x141_v2_t2 window_x141 1.0
 x141_v2_t2 bottleneck_x141 0.8653077400856759
 x142_v3_t2 obj 0.29194660657147975
 x142_v3_t2 one_v3 1.0
 x142_v3_t2 teammax_t2 1.0
 x142_v3_t2 teammin_t2 -1.0
 x142_v3_t2 slots_t2 -1.0
 x142_v3_t2 window_x142 1.0
 x142_v3_t2 bottleneck_x142 0.7167158243390903
 x143_v3_t2 obj 0.3337653950955447
 x143_v3_t2 one_v3 1.0
 x143_v3_t2 teammax_t2 1.0
 x143_v3_t2 teammin_t2 -1.0
 x143_v3_t2 slots_t2 -1.0
 x143_v3_t2 window_x143 1.0
 x143_v3_t2 bottleneck_x143 0.6546783465755686
 x144_v3_t2 obj 0.3256922393285588
 x144_v3_t2 one_v3 1.0
 x144_v3_t2 teammax_t2 1.0
 x144_v3_t2 teammin_t2 -1.0
 x144_v3_t2 slots_t2 -1.0
 x144_v3_t2 window_x144 1.0
 x144_v3_t2 bottleneck_x144 0.674640889036491
 x145_v3_t2 obj 0.29169740025537494
 x145_v3_t2 one_v3 1.0
 x145_v3_t2 teammax_t2 1.0
 x145_v3_t2 teammin_t2 -1.0
 x145_v3_t2 slots_t2 -1.0
 x145_v3_t2 window_x145 1.0
 x145_v3_t2 bottleneck_x145 0.6977615536843074
 x146_v3_t2 obj 0.2957518002440763
 x146_v3_t2 one_v3 1.0
 x146_v3_t2 teammax_t2 1.0
 x146_v3_t2 teammin_t2 -1.0
 x146_v3_t2 slots_t2 -1.0
 x146_v3_t2 window_x146 1.0
 x146_v3_t2 bottleneck_x146 0.8592888747965386
 x147_v3_t2 obj 0.21682003108483128
 x147_v3_t2 one_v3 1.0
 x147_v3_t2 teammax_t2 1.0
 x147_v3_t2 teammin_t2 -1.0
 x147_v3_t2 slots_t2 -1.0
 x147_v3_t2 window_x147 1.0
 x147_v3_t2 bottleneck_x147 0.8124312494755271
 x148_v3_t2 obj 0.21921909764766223
 x148_v3_t2 one_v3 1.0
 x148_v3_t2 teammax_t2 1.0
 x148_v3_t2 teammin_t2 -1.0
 x148_v3_t2 slots_t2 -1.0
 x148_v3_t2 window_x148 1.0
 x148_v3_t2 bottleneck_x148 0.7970673275169478
 x149_v3_t2 obj 0.243808007415359
 x149_v3_t2 one_v3 1.0
 x149_v3_t2 teammax_t2 1.0
 x149_v3_t2 teammin_t2 -1.0
 x149_v3_t2 slots_t2 -1.0
 x149_v3_t2 window_x149 1.0
 x149_v3_t2 bottleneck_x149 0.7825639729175903
 x150_v4_t2 obj 0.08552940128987456
 x150_v4_t2 one_v4 1.0
 x150_v4_t2 teammax_t2 1.0
 x150_v4_t2 teammin_t2 -1.0
 x150_v4_t2 slots_t2 -1.0
 x150_v4_t2 window_x150 1.0
 x150_v4_t2 bottleneck_x150 0.5352783314281323
 x151_v4_t2 obj 0.08736612656851256
 x151_v4_t2 one_v4 1.0
 x151_v4_t2 teammax_t2 1.0
 x151_v4_t2 teammin_t2 -1.0
 x151_v4_t2 slots_t2 -1.0
 x151_v4_t2 window_x151 1.0
 x151_v4_t2 bottleneck_x151 0.5297345812427416
 x152_v4_t2 obj 0.11589432859222645
 x152_v4_t2 one_v4 1.0
 x152_v4_t2 teammax_t2 1.0
 x152_v4_t2 teammin_t2 -1.0
 x152_v4_t2 slots_t2 -1.0
 x152_v4_t2 window_x152 1.0
 x152_v4_t2 bottleneck_x152 0.5618794289113608
 x153_v4_t2 obj 0.09230319208679101
 x153_v4_t2 one_v4 1.0
 x153_v4_t2 teammax_t2 1.0
 x153_v4_t2 teammin_t2 -1.0
 x153_v4_t2 slots_t2 -1.0
 x153_v4_t2 window_x153 1.0
 x153_v4_t2 bottleneck_x153 0.5438492782924991
 x154_v4_t2 obj 0.09481437493777832
 x154_v4_t2 one_v4 1.0
 x154_v4_t2 teammax_t2 1.0
 x154_v4_t2 teammin_t2 -1.0
 x154_v4_t2 slots_t2 -1.0
 x154_v4_t2 window_x154 1.0
 x154_v4_t2 bottleneck_x154 0.543257852026156
 x155_v4_t2 obj 0.11354854820342813
 x155_v4_t2 one_v4 1.0
 x155_v4_t2 teammax_t2 1.0
 x155_v4_t2 teammin_t2 -1.0
 x155_v4_t2 slots_t2 -1.0
 x155_v4_t2 window_x155 1.0
 x155_v4_t2 bottleneck_x155 0.5592985682732378
 x156_v4_t2 obj 0.18507398723826698
 x156_v4_t2 one_v4 1.0
 x156_v4_t2 teammax_t2 1.0
 x156_v4_t2 teammin_t2 -1.0
 x156_v4_t2 slots_t2 -1.0
 x156_v4_t2 window_x156 1.0
 x156_v4_t2 bottleneck_x156 0.5948885760549051
 x157_v5_t2 obj 0.06707740391305553
 x157_v5_t2 one_v5 1.0
 x157_v5_t2 teammax_t2 1.0
 x157_v5_t2 teammin_t2 -1.0
 x157_v5_t2 slots_t2 -1.0
 x157_v5_t2 window_x157 1.0
 x157_v5_t2 bottleneck_x157 0.7465533149857451
 x158_v5_t2 obj 0.14452332331886864
 x158_v5_t2 one_v5 1.0
 x158_v5_t2 teammax_t2 1.0
 x158_v5_t2 teammin_t2 -1.0
 x158_v5_t2 slots_t2 -1.0
 x158_v5_t2 window_x158 1.0
 x158_v5_t2 bottleneck_x158 0.662687984688783
 x159_v5_t2 obj 0.09400537894252359
 x159_v5_t2 one_v5 1.0
 x159_v5_t2 teammax_t2 1.0
 x159_v5_t2 teammin_t2 -1.0
 x159_v5_t2 slots_t2 -1.0
 x159_v5_t2 window_x159 1.0
 x159_v5_t2 bottleneck_x159 0.7225028929290104
 x160_v5_t2 obj 0.09412949095104499
 x160_v5_t2 one_v5 1.0
 x160_v5_t2 teammax_t2 1.0
 x160_v5_t2 teammin_t2 -1.0
 x160_v5_t2 slots_t2 -1.0
 x160_v5_t2 window_x160 1.0
 x160_v5_t2 bottleneck_x160 0.7217489348397502
 x161_v5_t2 obj 0.10511735947371542
 x161_v5_t2 one_v5 1.0
 x161_v5_t2 teammax_t2 1.0
 x161_v5_t2 teammin_t2 -1.0
 x161_v5_t2 slots_t2 -1.0
 x161_v5_t2 window_x161 1.0
 x161_v5_t2 bottleneck_x161 0.7146284591384336
 x162_v5_t2 obj 0.10851391400255285
 x162_v5_t2 one_v5 1.0
 x162_v5_t2 teammax_t2 1.0
 x162_v5_t2 teammin_t2 -1.0
 x162_v5_t2 slots_t2 -1.0
 x162_v5_t2 window_x162 1.0
 x162_v5_t2 bottleneck_x162 0.7129538631650884
 x163_v5_t2 obj 0.11127014387213532
 x163_v5_t2 one_v5 1.0
 x163_v5_t2 teammax_t2 1.0
 x163_v5_t2 teammin_t2 -1.0
 x163_v5_t2 slots_t2 -1.0
 x163_v5_t2 window_x163 1.0
 x163_v5_t2 bottleneck_x163 0.7117368548730479
 x164_v5_t2 obj 0.18006375109892328
 x164_v5_t2 one_v5 1.0
 x164_v5_t2 teammax_t2 1.0
 x164_v5_t2 teammin_t2 -1.0
 x164_v5_t2 slots_t2 -1.0
 x164_v5_t2 window_x164 1.0
 x164_v5_t2 bottleneck_x164 0.7196001264978718
 x165_v5_t2 obj 0.09167907409162175
 x165_v5_t2 one_v5 1.0
 x165_v5_t2 teammax_t2 1.0
 x165_v5_t2 teammin_t2 -1.0
 x165_v5_t2 slots_t2 -1.0
 x165_v5_t2 window_x165 1.0
 x165_v5_t2 bottleneck_x165 0.7247393197119987
 x166_v6_t2 obj 0.1861883500893603
 x166_v6_t2 one_v6 1.0
 x166_v6_t2 teammax_t2 1.0
 x166_v6_t2 teammin_t2 -1.0
 x166_v6_t2 slots_t2 -1.0
 x166_v6_t2 window_x166 1.0
 x166_v6_t2 bottleneck_x166 0.6770944842640001
 x167_v6_t2 obj 0.4178285016131326
 x167_v6_t2 one_v6 1.0
 x167_v6_t2 teammax_t2 1.0
 x167_v6_t2 teammin_t2 -1.0
 x167_v6_t2 slots_t2 -1.0
 x167_v6_t2 window_x167 1.0
 x167_v6_t2 bottleneck_x167 0.6604535603825238
 x168_v6_t2 obj 0.1863840287776057
 x168_v6_t2 one_v6 1.0
 x168_v6_t2 teammax_t2 1.0
 x168_v6_t2 teammin_t2 -1.0
 x168_v6_t2 slots_t2 -1.0
 x168_v6_t2 window_x168 1.0
 x168_v6_t2 bottleneck_x168 0.6768905512371652
 x169_v6_t2 obj 0.1861225478681657
 x169_v6_t2 one_v6 1.0
 x169_v6_t2 teammax_t2 1.0
 x169_v6_t2 teammin_t2 -1.0
 x169_v6_t2 slots_t2 -1.0
 x169_v6_t2 window_x169 1.0
 x169_v6_t2 bottleneck_x169 0.6771807317589124
 x170_v6_t2 obj 0.18619199211839343
 x170_v6_t2 one_v6 1.0
 x170_v6_t2 teammax_t2 1.0
 x170_v6_t2 teammin_t2 -1.0
 x170_v6_t2 slots_t2 -1.0
 x170_v6_t2 window_x170 1.0
 x170_v6_t2 bottleneck_x170 0.677090229649177
 x171_v6_t2 obj 0.18609618955205345
 x171_v6_t2 one_v6 1.0
 x171_v6_t2 teammax_t2 1.0
 x171_v6_t2 teammin_t2 -1.0
 x171_v6_t2 slots_t2 -1.0
 x171_v6_t2 window_x171 1.0
 x171_v6_t2 bottleneck_x171 0.6772130691089248
 x172_v6_t2 obj 0.19030072503034948
 x172_v6_t2 one_v6 1.0
 x172_v6_t2 teammax_t2 1.0
 x172_v6_t2 teammin_t2 -1.0
 x172_v6_t2 slots_t2 -1.0
 x172_v6_t2 window_x172 1.0
 x172_v6_t2 bottleneck_x172 0.675018709923516
 x173_v6_t2 obj 0.19014995079622782
 x173_v6_t2 one_v6 1.0
 x173_v6_t2 teammax_t2 1.0
 x173_v6_t2 teammin_t2 -1.0
 x173_v6_t2 slots_t2 -1.0
 x173_v6_t2 window_x173 1.0
 x173_v6_t2 bottleneck_x173 0.6750694501795677
 x174_v6_t2 obj 0.19294482714609035
 x174_v6_t2 one_v6 1.0
 x174_v6_t2 teammax_t2 1.0
 x174_v6_t2 teammin_t2 -1.0
 x174_v6_t2 slots_t2 -1.0
 x174_v6_t2 window_x174 1.0
 x174_v6_t2 bottleneck_x174 0.681140100542675
 x175_v6_t2 obj 0.186084298472666
 x175_v6_t2 one_v6 1.0
 x175_v6_t2 teammax_t2 1.0
 x175_v6_t2 teammin_t2 -1.0
 x175_v6_t2 slots_t2 -1.0
 x175_v6_t2 window_x175 1.0
 x175_v6_t2 bottleneck_x175 0.6772283087054057
 x176_v6_t2 obj 0.18637488953896972
 x176_v6_t2 one_v6 1.0
 x176_v6_t2 teammax_t2 1.0
 x176_v6_t2 teammin_t2 -1.0
 x176_v6_t2 slots_t2 -1.0
 x176_v6_t2 window_x176 1.0
 x176_v6_t2 bottleneck_x176 0.6768994488776866
 x177_v6_t2 obj 0.1862891323483809
 x177_v6_t2 one_v6 1.0
 x177_v6_t2 teammax_t2 1.0
 x177_v6_t2 teammin_t2 -1.0
 x177_v6_t2 slots_t2 -1.0
 x177_v6_t2 window_x177 1.0
 x177_v6_t2 bottleneck_x177 0.6769840633255532
 x178_v0_t0 obj 0.23829325134327542
 x178_v0_t0 one_v0 1.0
 x178_v0_t0 teammax_t0 1.0
 x178_v0_t0 teammin_t0 -1.0
 x178_v0_t0 slots_t0 -1.0
 x178_v0_t0 window_x178 1.0
 x178_v0_t0 bottleneck_x178 0.5677465078392661
 x179_v0_t0 obj 0.23829325134327542
 x179_v0_t0 one_v0 1.0
 x179_v0_t0 teammax_t0 1.0
 x179_v0_t0 teammin_t0 -1.0
 x179_v0_t0 slots_t0 -1.0
 x179_v0_t0 window_x179 1.0
 x179_v0_t0 bottleneck_x179 0.5677465078392661
 x180_v0_t0 obj 0.23829325134327542
 x180_v0_t0 one_v0 1.0
 x180_v0_t0 teammax_t0 1.0
 x180_v0_t0 teammin_t0 -1.0
 x180_v0_t0 slots_t0 -1.0
 x180_v0_t0 window_x180 1.0
 x180_v0_t0 bottleneck_x180 0.5677465078392661
 x181_v0_t0 obj 0.2763040513615051
 x181_v0_t0 one_v0 1.0
 x181_v0_t0 teammax_t0 1.0
 x181_v0_t0 teammin_t0 -1.0
 x181_v0_t0 slots_t0 -1.0
 x181_v0_t0 window_x181 1.0
 x181_v0_t0 bottleneck_x181 0.6281054056307093
 x182_v0_t0 obj 0.2763040513615051
 x182_v0_t0 one_v0 1.0
 x182_v0_t0 teammax_t0 1.0
 x182_v0_t0 teammin_t0 -1.0
 x182_v0_t0 slots_t0 -1.0
 x182_v0_t0 window_x182 1.0
 x182_v0_t0 bottleneck_x182 0.6281054056307093
 x183_v1_t0 obj 0.078970048950492
 x183_v1_t0 one_v1 1.0
 x183_v1_t0 teammax_t0 1.0
 x183_v1_t0 teammin_t0 -1.0
 x183_v1_t0 slots_t0 -1.0
 x183_v1_t0 window_x183 1.0
 x183_v1_t0 bottleneck_x183 0.5214055717757219
 x184_v1_t0 obj 0.078970048950492
 x184_v1_t0 one_v1 1.0
 x184_v1_t0 teammax_t0 1.0
 x184_v1_t0 teammin_t0 -1.0
 x184_v1_t0 slots_t0 -1.0
 x184_v1_t0 window_x184 1.0
 x184_v1_t0 bottleneck_x184 0.5214055717757219
 x185_v1_t0 obj 0.08737542451274592
 x185_v1_t0 one_v1 1.0
 x185_v1_t0 teammax_t0 1.0
 x185_v1_t0 teammin_t0 -1.0
 x185_v1_t0 slots_t0 -1.0
 x185_v1_t0 window_x185 1.0
 x185_v1_t0 bottleneck_x185 0.5717677954449136
 x186_v1_t0 obj 0.08737542451274592
 x186_v1_t0 one_v1 1.0
 x186_v1_t0 teammax_t0 1.0
 x186_v1_t0 teammin_t0 -1.0
 x186_v1_t0 slots_t0 -1.0
 x186_v1_t0 window_x186 1.0
 x186_v1_t0 bottleneck_x186 0.5717677954449136
 x187_v1_t0 obj 0.1241742969358445
 x187_v1_t0 one_v1 1.0
 x187_v1_t0 teammax_t0 1.0
 x187_v1_t0 teammin_t0 -1.0
 x187_v1_t0 slots_t0 -1.0
 x187_v1_t0 window_x187 1.0
 x187_v1_t0 bottleneck_x187 0.6456591423383732
 x188_v2_t0 obj 0.1426868596043493
 x188_v2_t0 one_v2 1.0
 x188_v2_t0 teammax_t0 1.0
 x188_v2_t0 teammin_t0 -1.0
 x188_v2_t0 slots_t0 -1.0
 x188_v2_t0 window_x188 1.0
 x188_v2_t0 bottleneck_x188 0.7407752163926328
 x189_v2_t0 obj 0.14871983091530044
 x189_v2_t0 one_v2 1.0
 x189_v2_t0 teammax_t0 1.0
 x189_v2_t0 teammin_t0 -1.0
 x189_v2_t0 slots_t0 -1.0
 x189_v2_t0 window_x189 1.0
 x189_v2_t0 bottleneck_x189 0.7416026752573027
 x190_v2_t0 obj 0.14871983091530044
 x190_v2_t0 one_v2 1.0
 x190_v2_t0 teammax_t0 1.0
 x190_v2_t0 teammin_t0 -1.0
 x190_v2_t0 slots_t0 -1.0
 x190_v2_t0 window_x190 1.0
 x190_v2_t0 bottleneck_x190 0.7416026752573027
 x191_v2_t0 obj 0.21980903908580035
 x191_v2_t0 one_v2 1.0
 x191_v2_t0 teammax_t0 1.0
 x191_v2_t0 teammin_t0 -1.0
 x191_v2_t0 slots_t0 -1.0
 x191_v2_t0 window_x191 1.0
 x191_v2_t0 bottleneck_x191 0.7361392835679639
 x192_v2_t0 obj 0.21980903908580035
 x192_v2_t0 one_v2 1.0
 x192_v2_t0 teammax_t0 1.0
 x192_v2_t0 teammin_t0 -1.0
 x192_v2_t0 slots_t0 -1.0
 x192_v2_t0 window_x192 1.0
 x192_v2_t0 bottleneck_x192 0.7361392835679639
 x193_v3_t0 obj 0.3560880202406616
 x193_v3_t0 one_v3 1.0
 x193_v3_t0 teammax_t0 1.0
 x193_v3_t0 teammin_t0 -1.0
 x193_v3_t0 slots_t0 -1.0
 x193_v3_t0 window_x193 1.0
 x193_v3_t0 bottleneck_x193 0.6797029180994617
 x194_v3_t0 obj 0.33123110364518515
 x194_v3_t0 one_v3 1.0
 x194_v3_t0 teammax_t0 1.0
 x194_v3_t0 teammin_t0 -1.0
 x194_v3_t0 slots_t0 -1.0
 x194_v3_t0 window_x194 1.0
 x194_v3_t0 bottleneck_x194 0.709559502552905
 x195_v3_t0 obj 0.4116897322187729
 x195_v3_t0 one_v3 1.0
 x195_v3_t0 teammax_t0 1.0
 x195_v3_t0 teammin_t0 -1.0
 x195_v3_t0 slots_t0 -1.0
 x195_v3_t0 window_x195 1.0
 x195_v3_t0 bottleneck_x195 0.6633603833285601
 x196_v3_t0 obj 0.24580276509159957
 x196_v3_t0 one_v3 1.0
 x196_v3_t0 teammax_t0 1.0
 x196_v3_t0 teammin_t0 -1.0
 x196_v3_t0 slots_t0 -1.0
 x196_v3_t0 window_x196 1.0
 x196_v3_t0 bottleneck_x196 0.7749854496549493
 x197_v3_t0 obj 0.33123110364518515
 x197_v3_t0 one_v3 1.0
 x197_v3_t0 teammax_t0 1.0
 x197_v3_t0 teammin_t0 -1.0
 x197_v3_t0 slots_t0 -1.0
 x197_v3_t0 window_x197 1.0
 x197_v3_t0 bottleneck_x197 0.709559502552905
 x198_v4_t0 obj 0.08125775621702938
 x198_v4_t0 one_v4 1.0
 x198_v4_t0 teammax_t0 1.0
 x198_v4_t0 teammin_t0 -1.0
 x198_v4_t0 slots_t0 -1.0
 x198_v4_t0 window_x198 1.0
 x198_v4_t0 bottleneck_x198 0.44083771489609724
 x199_v4_t0 obj 0.15826517273519905
 x199_v4_t0 one_v4 1.0
 x199_v4_t0 teammax_t0 1.0
 x199_v4_t0 teammin_t0 -1.0
 x199_v4_t0 slots_t0 -1.0
 x199_v4_t0 window_x199 1.0
 x199_v4_t0 bottleneck_x199 0.4138237926567279
 x200_v4_t0 obj 0.08125775621702938
 x200_v4_t0 one_v4 1.0
 x200_v4_t0 teammax_t0 1.0
 x200_v4_t0 teammin_t0 -1.0
 x200_v4_t0 slots_t0 -1.0
 x200_v4_t0 window_x200 1.0
 x200_v4_t0 bottleneck_x200 0.44083771489609724
 x201_v4_t0 obj 0.08125775621702938
 x201_v4_t0 one_v4 1.0
 x201_v4_t0 teammax_t0 1.0
 x201_v4_t0 teammin_t0 -1.0
 x201_v4_t0 slots_t0 -1.0
 x201_v4_t0 window_x201 1.0
 x201_v4_t0 bottleneck_x201 0.44083771489609724
 x202_v4_t0 obj 0.08125775621702938
 x202_v4_t0 one_v4 1.0
 x202_v4_t0 teammax_t0 1.0
 x202_v4_t0 teammin_t0 -1.0
 x202_v4_t0 slots_t0 -1.0
 x202_v4_t0 window_x202 1.0
 x202_v4_t0 bottleneck_x202 0.44083771489609724
 x203_v5_t0 obj 0.13837251177568455
 x203_v5_t0 one_v5 1.0
 x203_v5_t0 teammax_t0 1.0
 x203_v5_t0 teammin_t0 -1.0
 x203_v5_t0 slots_t0 -1.0
 x203_v5_t0 window_x203 1.0
 x203_v5_t0 bottleneck_x203 0.6975663326015387
 x204_v5_t0 obj 0.13319301576613937
 x204_v5_t0 one_v5 1.0
 x204_v5_t0 teammax_t0 1.0
 x204_v5_t0 teammin_t0 -1.0
 x204_v5_t0 slots_t0 -1.0
 x204_v5_t0 window_x204 1.0
 x204_v5_t0 bottleneck_x204 0.7041106243631761
 x205_v5_t0 obj 0.1837087474959624
 x205_v5_t0 one_v5 1.0
 x205_v5_t0 teammax_t0 1.0
 x205_v5_t0 teammin_t0 -1.0
 x205_v5_t0 slots_t0 -1.0
 x205_v5_t0 window_x205 1.0
 x205_v5_t0 bottleneck_x205 0.6948886903452822
 x206_v5_t0 obj 0.1837087474959624
 x206_v5_t0 one_v5 1.0
 x206_v5_t0 teammax_t0 1.0
 x206_v5_t0 teammin_t0 -1.0
 x206_v5_t0 slots_t0 -1.0
 x206_v5_t0 window_x206 1.0
 x206_v5_t0 bottleneck_x206 0.6948886903452822
 x207_v5_t0 obj 0.13319301576613937
 x207_v5_t0 one_v5 1.0
 x207_v5_t0 teammax_t0 1.0
 x207_v5_t0 teammin_t0 -1.0
 x207_v5_t0 slots_t0 -1.0
 x207_v5_t0 window_x207 1.0
 x207_v5_t0 bottleneck_x207 0.7041106243631761
 x208_v6_t0 obj 0.13483331598624898
 x208_v6_t0 one_v6 1.0
 x208_v6_t0 teammax_t0 1.0
 x208_v6_t0 teammin_t0 -1.0
 x208_v6_t0 slots_t0 -1.0
 x208_v6_t0 window_x208 1.0
 x208_v6_t0 bottleneck_x208 0.6754246782624717
 x209_v6_t0 obj 0.13483331598624898
 x209_v6_t0 one_v6 1.0
 x209_v6_t0 teammax_t0 1.0
 x209_v6_t0 teammin_t0 -1.0
 x209_v6_t0 slots_t0 -1.0
 x209_v6_t0 window_x209 1.0
 x209_v6_t0 bottleneck_x209 0.6754246782624717
 x210_v6_t0 obj 0.1768380790050212
 x210_v6_t0 one_v6 1.0
 x210_v6_t0 teammax_t0 1.0
 x210_v6_t0 teammin_t0 -1.0
 x210_v6_t0 slots_t0 -1.0
 x210_v6_t0 window_x210 1.0
 x210_v6_t0 bottleneck_x210 0.6727647103636962
 x211_v6_t0 obj 0.1768380790050212
 x211_v6_t0 one_v6 1.0
 x211_v6_t0 teammax_t0 1.0
 x211_v6_t0 teammin_t0 -1.0
 x211_v6_t0 slots_t0 -1.0
 x211_v6_t0 window_x211 1.0
 x211_v6_t0 bottleneck_x211 0.6727647103636962
 x212_v6_t0 obj 0.21230677371770296
 x212_v6_t0 one_v6 1.0
 x212_v6_t0 teammax_t0 1.0
 x212_v6_t0 teammin_t0 -1.0
 x212_v6_t0 slots_t0 -1.0
 x212_v6_t0 window_x212 1.0
 x212_v6_t0 bottleneck_x212 0.6898924759614642
 x213_v0_t1 obj 0.41774870693100163
 x213_v0_t1 one_v0 1.0
 x213_v0_t1 teammax_t1 1.0
 x213_v0_t1 teammin_t1 -1.0
 x213_v0_t1 slots_t1 -1.0
 x213_v0_t1 window_x213 1.0
 x213_v0_t1 bottleneck_x213 0.7255836596587175
 x214_v0_t1 obj 0.8498413914092166
 x214_v0_t1 one_v0 1.0
 x214_v0_t1 teammax_t1 1.0
 x214_v0_t1 teammin_t1 -1.0
 x214_v0_t1 slots_t1 -1.0
 x214_v0_t1 window_x214 1.0
 x214_v0_t1 bottleneck_x214 0.7620074320853051
 x215_v0_t1 obj 0.41774870693100163
 x215_v0_t1 one_v0 1.0
 x215_v0_t1 teammax_t1 1.0
 x215_v0_t1 teammin_t1 -1.0
 x215_v0_t1 slots_t1 -1.0
 x215_v0_t1 window_x215 1.0
 x215_v0_t1 bottleneck_x215 0.7255836596587175
 x216_v0_t1 obj 0.41774870693100163
 x216_v0_t1 one_v0 1.0
 x216_v0_t1 teammax_t1 1.0
 x216_v0_t1 teammin_t1 -1.0
 x216_v0_t1 slots_t1 -1.0
 x216_v0_t1 window_x216 1.0
 x216_v0_t1 bottleneck_x216 0.7255836596587175
 x217_v0_t1 obj 0.8498413914092166
 x217_v0_t1 one_v0 1.0
 x217_v0_t1 teammax_t1 1.0
 x217_v0_t1 teammin_t1 -1.0
 x217_v0_t1 slots_t1 -1.0
 x217_v0_t1 window_x217 1.0
 x217_v0_t1 bottleneck_x217 0.7620074320853051
 x218_v1_t1 obj 0.10779086398463636
 x218_v1_t1 one_v1 1.0
 x218_v1_t1 teammax_t1 1.0
 x218_v1_t1 teammin_t1 -1.0
 x218_v1_t1 slots_t1 -1.0
 x218_v1_t1 window_x218 1.0
 x218_v1_t1 bottleneck_x218 0.6824027318539219
 x219_v1_t1 obj 0.10858154143483979
 x219_v1_t1 one_v1 1.0
 x219_v1_t1 teammax_t1 1.0
 x219_v1_t1 teammin_t1 -1.0
 x219_v1_t1 slots_t1 -1.0
 x219_v1_t1 window_x219 1.0
 x219_v1_t1 bottleneck_x219 0.6991743613961031
 x220_v1_t1 obj 0.10059178786523536
 x220_v1_t1 one_v1 1.0
 x220_v1_t1 teammax_t1 1.0
 x220_v1_t1 teammin_t1 -1.0
 x220_v1_t1 slots_t1 -1.0
 x220_v1_t1 window_x220 1.0
 x220_v1_t1 bottleneck_x220 0.7311522073713159
 x221_v1_t1 obj 0.1013824653154388
 x221_v1_t1 one_v1 1.0
 x221_v1_t1 teammax_t1 1.0
 x221_v1_t1 teammin_t1 -1.0
 x221_v1_t1 slots_t1 -1.0
 x221_v1_t1 window_x221 1.0
 x221_v1_t1 bottleneck_x221 0.7479238369134972
 x222_v1_t1 obj 0.10369640607069756
 x222_v1_t1 one_v1 1.0
 x222_v1_t1 teammax_t1 1.0
 x222_v1_t1 teammin_t1 -1.0
 x222_v1_t1 slots_t1 -1.0
 x222_v1_t1 window_x222 1.0
 x222_v1_t1 bottleneck_x222 0.8285209151812355
 x223_v2_t1 obj 0.17552819051443896
 x223_v2_t1 one_v2 1.0
 x223_v2_t1 teammax_t1 1.0
 x223_v2_t1 teammin_t1 -1.0
 x223_v2_t1 slots_t1 -1.0
 x223_v2_t1 window_x223 1.0
 x223_v2_t1 bottleneck_x223 0.9091421810877784
 x224_v2_t1 obj 0.17531583951602145
 x224_v2_t1 one_v2 1.0
 x224_v2_t1 teammax_t1 1.0
 x224_v2_t1 teammin_t1 -1.0
 x224_v2_t1 slots_t1 -1.0
 x224_v2_t1 window_x224 1.0
 x224_v2_t1 bottleneck_x224 0.915357797266952
 x225_v2_t1 obj 0.17486286117131505
 x225_v2_t1 one_v2 1.0
 x225_v2_t1 teammax_t1 1.0
 x225_v2_t1 teammin_t1 -1.0
 x225_v2_t1 slots_t1 -1.0
 x225_v2_t1 window_x225 1.0
 x225_v2_t1 bottleneck_x225 0.9164866133977289
 x226_v2_t1 obj 0.22545198510634473
 x226_v2_t1 one_v2 1.0
 x226_v2_t1 teammax_t1 1.0
 x226_v2_t1 teammin_t1 -1.0
 x226_v2_t1 slots_t1 -1.0
 x226_v2_t1 window_x226 1.0
 x226_v2_t1 bottleneck_x226 0.8970633220124037
 x227_v2_t1 obj 0.16674749918698759
 x227_v2_t1 one_v2 1.0
 x227_v2_t1 teammax_t1 1.0
 x227_v2_t1 teammin_t1 -1.0
 x227_v2_t1 slots_t1 -1.0
 x227_v2_t1 window_x227 1.0
 x227_v2_t1 bottleneck_x227 0.9578916566051725
 x228_v3_t1 obj 0.343863750004831
 x228_v3_t1 one_v3 1.0
 x228_v3_t1 teammax_t1 1.0
 x228_v3_t1 teammin_t1 -1.0
 x228_v3_t1 slots_t1 -1.0
 x228_v3_t1 window_x228 1.0
 x228_v3_t1 bottleneck_x228 0.8703600770265997
 x229_v3_t1 obj 0.2677506602264454
 x229_v3_t1 one_v3 1.0
 x229_v3_t1 teammax_t1 1.0
 x229_v3_t1 teammin_t1 -1.0
 x229_v3_t1 slots_t1 -1.0
 x229_v3_t1 window_x229 1.0
 x229_v3_t1 bottleneck_x229 0.9512505244826059
 x230_v3_t1 obj 0.33360665925063987
 x230_v3_t1 one_v3 1.0
 x230_v3_t1 teammax_t1 1.0
 x230_v3_t1 teammin_t1 -1.0
 x230_v3_t1 slots_t1 -1.0
 x230_v3_t1 window_x230 1.0
 x230_v3_t1 bottleneck_x230 0.9191095525439937
 x231_v3_t1 obj 0.25749356947225427
 x231_v3_t1 one_v3 1.0
 x231_v3_t1 teammax_t1 1.0
 x231_v3_t1 teammin_t1 -1.0
 x231_v3_t1 slots_t1 -1.0
 x231_v3_t1 window_x231 1.0
 x231_v3_t1 bottleneck_x231 1.0
 x232_v3_t1 obj 0.2804400765550506
 x232_v3_t1 one_v3 1.0
 x232_v3_t1 teammax_t1 1.0
 x232_v3_t1 teammin_t1 -1.0
 x232_v3_t1 slots_t1 -1.0
 x232_v3_t1 window_x232 1.0
 x232_v3_t1 bottleneck_x232 0.9958517875607791
 x233_v4_t1 obj 0.12095167879344304
 x233_v4_t1 one_v4 1.0
 x233_v4_t1 teammax_t1 1.0
 x233_v4_t1 teammin_t1 -1.0
 x233_v4_t1 slots_t1 -1.0
 x233_v4_t1 window_x233 1.0
 x233_v4_t1 bottleneck_x233 0.5999102461103711
 x234_v4_t1 obj 0.1270072131793198
 x234_v4_t1 one_v4 1.0
 x234_v4_t1 teammax_t1 1.0
 x234_v4_t1 teammin_t1 -1.0
 x234_v4_t1 slots_t1 -1.0
 x234_v4_t1 window_x234 1.0
 x234_v4_t1 bottleneck_x234 0.6174204614173605
 x235_v4_t1 obj 0.11041484920050137
 x235_v4_t1 one_v4 1.0
 x235_v4_t1 teammax_t1 1.0
 x235_v4_t1 teammin_t1 -1.0
 x235_v4_t1 slots_t1 -1.0
 x235_v4_t1 window_x235 1.0
 x235_v4_t1 bottleneck_x235 0.6486597216277652
 x236_v4_t1 obj 0.11647038358637819
 x236_v4_t1 one_v4 1.0
 x236_v4_t1 teammax_t1 1.0
 x236_v4_t1 teammin_t1 -1.0
 x236_v4_t1 slots_t1 -1.0
 x236_v4_t1 window_x236 1.0
 x236_v4_t1 bottleneck_x236 0.6661699369347546
 x237_v4_t1 obj 0.11495888130122342
 x237_v4_t1 one_v4 1.0
 x237_v4_t1 teammax_t1 1.0
 x237_v4_t1 teammin_t1 -1.0
 x237_v4_t1 slots_t1 -1.0
 x237_v4_t1 window_x237 1.0
 x237_v4_t1 bottleneck_x237 0.7460284294376848
 x238_v5_t1 obj 0.16727288297656337
 x238_v5_t1 one_v5 1.0
 x238_v5_t1 teammax_t1 1.0
 x238_v5_t1 teammin_t1 -1.0
 x238_v5_t1 slots_t1 -1.0
 x238_v5_t1 window_x238 1.0
 x238_v5_t1 bottleneck_x238 0.865933297296684
 x239_v5_t1 obj 0.16727288297656337
 x239_v5_t1 one_v5 1.0
 x239_v5_t1 teammax_t1 1.0
 x239_v5_t1 teammin_t1 -1.0
 x239_v5_t1 slots_t1 -1.0
 x239_v5_t1 window_x239 1.0
 x239_v5_t1 bottleneck_x239 0.865933297296684
 x240_v5_t1 obj 0.2131371361516538
 x240_v5_t1 one_v5 1.0
 x240_v5_t1 teammax_t1 1.0
 x240_v5_t1 teammin_t1 -1.0
 x240_v5_t1 slots_t1 -1.0
 x240_v5_t1 window_x240 1.0
 x240_v5_t1 bottleneck_x240 0.8538367638638285
 x241_v5_t1 obj 0.2131371361516538
 x241_v5_t1 one_v5 1.0
 x241_v5_t1 teammax_t1 1.0
 x241_v5_t1 teammin_t1 -1.0
 x241_v5_t1 slots_t1 -1.0
 x241_v5_t1 window_x241 1.0
 x241_v5_t1 bottleneck_x241 0.8538367638638285
 x242_v5_t1 obj 0.15954587460840633
 x242_v5_t1 one_v5 1.0
 x242_v5_t1 teammax_t1 1.0
 x242_v5_t1 teammin_t1 -1.0
 x242_v5_t1 slots_t1 -1.0
 x242_v5_t1 window_x242 1.0
 x242_v5_t1 bottleneck_x242 0.9146827728140781
 x243_v6_t1 obj 0.24761712550578974
 x243_v6_t1 one_v6 1.0
 x243_v6_t1 teammax_t1 1.0
 x243_v6_t1 teammin_t1 -1.0
 x243_v6_t1 slots_t1 -1.0
 x243_v6_t1 window_x243 1.0
 x243_v6_t1 bottleneck_x243 0.684895701186885
 x244_v6_t1 obj 0.24761712550578974
 x244_v6_t1 one_v6 1.0
 x244_v6_t1 teammax_t1 1.0
 x244_v6_t1 teammin_t1 -1.0
 x244_v6_t1 slots_t1 -1.0
 x244_v6_t1 window_x244 1.0
 x244_v6_t1 bottleneck_x244 0.684895701186885
 x245_v6_t1 obj 0.24761712550578974
 x245_v6_t1 one_v6 1.0
 x245_v6_t1 teammax_t1 1.0
 x245_v6_t1 teammin_t1 -1.0
 x245_v6_t1 slots_t1 -1.0
 x245_v6_t1 window_x245 1.0
 x245_v6_t1 bottleneck_x245 0.684895701186885
 x246_v6_t1 obj 0.24761712550578974
 x246_v6_t1 one_v6 1.0
 x246_v6_t1 teammax_t1 1.0
 x246_v6_t1 teammin_t1 -1.0
 x246_v6_t1 slots_t1 -1.0
 x246_v6_t1 window_x246 1.0
 x246_v6_t1 bottleneck_x246 0.684895701186885
 x247_v6_t1 obj 0.24761712550578974
 x247_v6_t1 one_v6 1.0
 x247_v6_t1 teammax_t1 1.0
 x247_v6_t1 teammin_t1 -1.0
 x247_v6_t1 slots_t1 -1.0
 x247_v6_t1 window_x247 1.0
 x247_v6_t1 bottleneck_x247 0.684895701186885
 x248_v0_t2 obj 0.49483706866754623
 x248_v0_t2 one_v0 1.0
 x248_v0_t2 teammax_t2 1.0
 x248_v0_t2 teammin_t2 -1.0
 x248_v0_t2 slots_t2 -1.0
 x248_v0_t2 window_x248 1.0
 x248_v0_t2 bottleneck_x248 0.6817783097937957
 x249_v0_t2 obj 0.49483706866754623
 x249_v0_t2 one_v0 1.0
 x249_v0_t2 teammax_t2 1.0
 x249_v0_t2 teammin_t2 -1.0
 x249_v0_t2 slots_t2 -1.0
 x249_v0_t2 window_x249 1.0
 x249_v0_t2 bottleneck_x249 0.6817783097937957
 x250_v0_t2 obj 0.49483706866754623
 x250_v0_t2 one_v0 1.0
 x250_v0_t2 teammax_t2 1.0
 x250_v0_t2 teammin_t2 -1.0
 x250_v0_t2 slots_t2 -1.0
 x250_v0_t2 window_x250 1.0
 x250_v0_t2 bottleneck_x250 0.6817783097937957
 x251_v0_t2 obj 0.49483706866754623
 x251_v0_t2 one_v0 1.0
 x251_v0_t2 teammax_t2 1.0
 x251_v0_t2 teammin_t2 -1.0
 x251_v0_t2 slots_t2 -1.0
 x251_v0_t2 window_x251 1.0
 x251_v0_t2 bottleneck_x251 0.6817783097937957
 x252_v0_t2 obj 0.49483706866754623
 x252_v0_t2 one_v0 1.0
 x252_v0_t2 teammax_t2 1.0
 x252_v0_t2 teammin_t2 -1.0
 x252_v0_t2 slots_t2 -1.0
 x252_v0_t2 window_x252 1.0
 x252_v0_t2 bottleneck_x252 0.6817783097937957
 x253_v1_t2 obj 0.08439165871138966
 x253_v1_t2 one_v1 1.0
 x253_v1_t2 teammax_t2 1.0
 x253_v1_t2 teammin_t2 -1.0
 x253_v1_t2 slots_t2 -1.0
 x253_v1_t2 window_x253 1.0
 x253_v1_t2 bottleneck_x253 0.6409383689406003
 x254_v1_t2 obj 0.08518233616159311
 x254_v1_t2 one_v1 1.0
 x254_v1_t2 teammax_t2 1.0
 x254_v1_t2 teammin_t2 -1.0
 x254_v1_t2 slots_t2 -1.0
 x254_v1_t2 window_x254 1.0
 x254_v1_t2 bottleneck_x254 0.6577099984827817
 x255_v1_t2 obj 0.08667601616897397
 x255_v1_t2 one_v1 1.0
 x255_v1_t2 teammax_t2 1.0
 x255_v1_t2 teammin_t2 -1.0
 x255_v1_t2 slots_t2 -1.0
 x255_v1_t2 window_x255 1.0
 x255_v1_t2 bottleneck_x255 0.677863427185094
 x256_v1_t2 obj 0.08746669361917742
 x256_v1_t2 one_v1 1.0
 x256_v1_t2 teammax_t2 1.0
 x256_v1_t2 teammin_t2 -1.0
 x256_v1_t2 slots_t2 -1.0
 x256_v1_t2 window_x256 1.0
 x256_v1_t2 bottleneck_x256 0.6946350567272753
 x257_v1_t2 obj 0.09019412875764728
 x257_v1_t2 one_v1 1.0
 x257_v1_t2 teammax_t2 1.0
 x257_v1_t2 teammin_t2 -1.0
 x257_v1_t2 slots_t2 -1.0
 x257_v1_t2 window_x257 1.0
 x257_v1_t2 bottleneck_x257 0.7844719359594882
 x258_v2_t2 obj 0.14698825074934263
 x258_v2_t2 one_v2 1.0
 x258_v2_t2 teammax_t2 1.0
 x258_v2_t2 teammin_t2 -1.0
 x258_v2_t2 slots_t2 -1.0
 x258_v2_t2 window_x258 1.0
 x258_v2_t2 bottleneck_x258 0.867677818174457
 x259_v2_t2 obj 0.14677589975092514
 x259_v2_t2 one_v2 1.0
 x259_v2_t2 teammax_t2 1.0
 x259_v2_t2 teammin_t2 -1.0
 x259_v2_t2 slots_t2 -1.0
 x259_v2_t2 window_x259 1.0
 x259_v2_t2 bottleneck_x259 0.8738934343536305
 x260_v2_t2 obj 0.1463229214062187
 x260_v2_t2 one_v2 1.0
 x260_v2_t2 teammax_t2 1.0
 x260_v2_t2 teammin_t2 -1.0
 x260_v2_t2 slots_t2 -1.0
 x260_v2_t2 window_x260 1.0
 x260_v2_t2 bottleneck_x260 0.8750222504844074
 x261_v2_t2 obj 0.19691204534124832
 x261_v2_t2 one_v2 1.0
 x261_v2_t2 teammax_t2 1.0
 x261_v2_t2 teammin_t2 -1.0
 x261_v2_t2 slots_t2 -1.0
 x261_v2_t2 window_x261 1.0
 x261_v2_t2 bottleneck_x261 0.8555989590990821
 x262_v2_t2 obj 0.14977447461806276
 x262_v2_t2 one_v2 1.0
 x262_v2_t2 teammax_t2 1.0
 x262_v2_t2 teammin_t2 -1.0
 x262_v2_t2 slots_t2 -1.0
 x262_v2_t2 window_x262 1.0
 x262_v2_t2 bottleneck_x262 0.9046028764189507
 x263_v3_t2 obj 0.31052505930578034
 x263_v3_t2 one_v3 1.0
 x263_v3_t2 teammax_t2 1.0
 x263_v3_t2 teammin_t2 -1.0
 x263_v3_t2 slots_t2 -1.0
 x263_v3_t2 window_x263 1.0
 x263_v3_t2 bottleneck_x263 0.8288957141132782
 x264_v3_t2 obj 0.2344119695273947
 x264_v3_t2 one_v3 1.0
 x264_v3_t2 teammax_t2 1.0
 x264_v3_t2 teammin_t2 -1.0
 x264_v3_t2 slots_t2 -1.0
 x264_v3_t2 window_x264 1.0
 x264_v3_t2 bottleneck_x264 0.9097861615692845
 x265_v3_t2 obj 0.31377976329401985
 x265_v3_t2 one_v3 1.0
 x265_v3_t2 teammax_t2 1.0
 x265_v3_t2 teammin_t2 -1.0
 x265_v3_t2 slots_t2 -1.0
 x265_v3_t2 window_x265 1.0
 x265_v3_t2 bottleneck_x265 0.8658207723577719
 x266_v3_t2 obj 0.2376666735156342
 x266_v3_t2 one_v3 1.0
 x266_v3_t2 teammax_t2 1.0
 x266_v3_t2 teammin_t2 -1.0
 x266_v3_t2 slots_t2 -1.0
 x266_v3_t2 window_x266 1.0
 x266_v3_t2 bottleneck_x266 0.946711219813778
 x267_v3_t2 obj 0.24710138585599992
 x267_v3_t2 one_v3 1.0
 x267_v3_t2 teammax_t2 1.0
 x267_v3_t2 teammin_t2 -1.0
 x267_v3_t2 slots_t2 -1.0
 x267_v3_t2 window_x267 1.0
 x267_v3_t2 bottleneck_x267 0.9543874246474576
 x268_v4_t2 obj 0.11174947832384063
 x268_v4_t2 one_v4 1.0
 x268_v4_t2 teammax_t2 1.0
 x268_v4_t2 teammin_t2 -1.0
 x268_v4_t2 slots_t2 -1.0
 x268_v4_t2 window_x268 1.0
 x268_v4_t2 bottleneck_x268 0.5263134731781093
 x269_v4_t2 obj 0.08670375107532743
 x269_v4_t2 one_v4 1.0
 x269_v4_t2 teammax_t2 1.0
 x269_v4_t2 teammin_t2 -1.0
 x269_v4_t2 slots_t2 -1.0
 x269_v4_t2 window_x269 1.0
 x269_v4_t2 bottleneck_x269 0.5584458831970497
 x270_v4_t2 obj 0.09275928546120418
 x270_v4_t2 one_v4 1.0
 x270_v4_t2 teammax_t2 1.0
 x270_v4_t2 teammin_t2 -1.0
 x270_v4_t2 slots_t2 -1.0
 x270_v4_t2 window_x270 1.0
 x270_v4_t2 bottleneck_x270 0.575956098504039
 x271_v4_t2 obj 0.0900472197177916
 x271_v4_t2 one_v4 1.0
 x271_v4_t2 teammax_t2 1.0
 x271_v4_t2 teammin_t2 -1.0
 x271_v4_t2 slots_t2 -1.0
 x271_v4_t2 window_x271 1.0
 x271_v4_t2 bottleneck_x271 0.5953709414415433
 x272_v4_t2 obj 0.09610275410366834
 x272_v4_t2 one_v4 1.0
 x272_v4_t2 teammax_t2 1.0
 x272_v4_t2 teammin_t2 -1.0
 x272_v4_t2 slots_t2 -1.0
 x272_v4_t2 window_x272 1.0
 x272_v4_t2 bottleneck_x272 0.6128811567485326
 x273_v5_t2 obj 0.1421577359832786
 x273_v5_t2 one_v5 1.0
 x273_v5_t2 teammax_t2 1.0
 x273_v5_t2 teammin_t2 -1.0
 x273_v5_t2 slots_t2 -1.0
 x273_v5_t2 window_x273 1.0
 x273_v5_t2 bottleneck_x273 0.8244689343833626
 x274_v5_t2 obj 0.1421577359832786
 x274_v5_t2 one_v5 1.0
 x274_v5_t2 teammax_t2 1.0
 x274_v5_t2 teammin_t2 -1.0
 x274_v5_t2 slots_t2 -1.0
 x274_v5_t2 window_x274 1.0
 x274_v5_t2 bottleneck_x274 0.8244689343833626
 x275_v5_t2 obj 0.18802198915836896
 x275_v5_t2 one_v5 1.0
 x275_v5_t2 teammax_t2 1.0
 x275_v5_t2 teammin_t2 -1.0
 x275_v5_t2 slots_t2 -1.0
 x275_v5_t2 window_x275 1.0
 x275_v5_t2 bottleneck_x275 0.8123724009505069
 x276_v5_t2 obj 0.18802198915836896
 x276_v5_t2 one_v5 1.0
 x276_v5_t2 teammax_t2 1.0
 x276_v5_t2 teammin_t2 -1.0
 x276_v5_t2 slots_t2 -1.0
 x276_v5_t2 window_x276 1.0
 x276_v5_t2 bottleneck_x276 0.8123724009505069
 x277_v5_t2 obj 0.14460961298775243
 x277_v5_t2 one_v5 1.0
 x277_v5_t2 teammax_t2 1.0
 x277_v5_t2 teammin_t2 -1.0
 x277_v5_t2 slots_t2 -1.0
 x277_v5_t2 window_x277 1.0
 x277_v5_t2 bottleneck_x277 0.8613939926278562
 x278_v6_t2 obj 0.7219690348481751
 x278_v6_t2 one_v6 1.0
 x278_v6_t2 teammax_t2 1.0
 x278_v6_t2 teammin_t2 -1.0
 x278_v6_t2 slots_t2 -1.0
 x278_v6_t2 window_x278 1.0
 x278_v6_t2 bottleneck_x278 0.6576386670721873
 x279_v6_t2 obj 0.7219690348481751
 x279_v6_t2 one_v6 1.0
 x279_v6_t2 teammax_t2 1.0
 x279_v6_t2 teammin_t2 -1.0
 x279_v6_t2 slots_t2 -1.0
 x279_v6_t2 window_x279 1.0
 x279_v6_t2 bottleneck_x279 0.6576386670721873
 x280_v6_t2 obj 0.7219690348481751
 x280_v6_t2 one_v6 1.0
 x280_v6_t2 teammax_t2 1.0
 x280_v6_t2 teammin_t2 -1.0
 x280_v6_t2 slots_t2 -1.0
 x280_v6_t2 window_x280 1.0
 x280_v6_t2 bottleneck_x280 0.6576386670721873
 x281_v6_t2 obj 0.724341819046053
 x281_v6_t2 one_v6 1.0
 x281_v6_t2 teammax_t2 1.0
 x281_v6_t2 teammin_t2 -1.0
 x281_v6_t2 slots_t2 -1.0
 x281_v6_t2 window_x281 1.0
 x281_v6_t2 bottleneck_x281 0.694563725316681
 x282_v6_t2 obj 0.7219690348481751
 x282_v6_t2 one_v6 1.0
 x282_v6_t2 teammax_t2 1.0
 x282_v6_t2 teammin_t2 -1.0
 x282_v6_t2 slots_t2 -1.0
 x282_v6_t2 window_x282 1.0
 x282_v6_t2 bottleneck_x282 0.6576386670721873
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
