NAME mixed-0-minmax-arrival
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
 L window_x195
 L window_x196
 L window_x197
 L window_x198
 L window_x199
 L window_x200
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
 L window_x230
 L window_x231
 L window_x232
 L window_x233
 L window_x234
 L window_x235
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x265
 L window_x266
 L window_x267
 L window_x268
 L window_x269
 L window_x270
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.29646541019143985
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.4833223412268958
 x1_v0_t0 obj 0.32534359066403795
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.4806250972478628
 x2_v0_t0 obj 0.6594976848122984
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.42883021354151557
 x3_v0_t0 obj 0.3563158282149761
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5563723708977845
 x4_v0_t0 obj 0.3194280716970938
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.512729743675716
 x5_v0_t0 obj 0.30676413833593624
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.49344597122151795
 x6_v0_t0 obj 0.3052214940336791
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.4831709291214773
 x7_v0_t0 obj 0.29376920378616334
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.48519121776638846
 x8_v0_t0 obj 0.29594076240926576
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.49066535855262494
 x9_v0_t0 obj 0.2915661221360608
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x9_v0_t0 bottleneck_x9 0.5120905376555377
 x10_v0_t0 obj 0.29657828025265975
 x10_v0_t0 one_v0 1.0
 x10_v0_t0 teammax_t0 1.0
 x10_v0_t0 teammin_t0 -1.0
 x10_v0_t0 slots_t0 -1.0
 x10_v0_t0 window_x10 1.0
 x10_v0_t0 bottleneck_x10 0.577866273763863
 x11_v1_t0 obj 0.4455500261518768
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.6260933369111549
 x12_v1_t0 obj 0.44152096084053694
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.6375346715585379
 x13_v1_t0 obj 0.8832854815995864
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.5073586005861034
 x14_v1_t0 obj 0.4517083994050006
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.6348239946489871
 x15_v1_t0 obj 0.44466544032726796
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.6258183394732795
 x16_v1_t0 obj 0.44845328353589
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.6293110607875276
 x17_v1_t0 obj 0.45439949073974906
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.6386044274293475
 x18_v1_t0 obj 0.4646182785007801
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x18_v1_t0 bottleneck_x18 0.65497200787055
 x19_v1_t0 obj 0.49830234169485416
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x19_v1_t0 bottleneck_x19 0.6990239864722826
 x20_v1_t0 obj 0.4655762101703478
 x20_v1_t0 one_v1 1.0
 x20_v1_t0 teammax_t0 1.0
 x20_v1_t0 teammin_t0 -1.0
 x20_v1_t0 slots_t0 -1.0
 x20_v1_t0 window_x20 1.0
 x20_v1_t0 bottleneck_x20 0.9567859927759206
 x21_v1_t0 obj 0.4548404519975006
 x21_v1_t0 one_v1 1.0
 x21_v1_t0 teammax_t0 1.0
 x21_v1_t0 teammin_t0 -1.0
 x21_v1_t0 slots_t0 -1.0
 x21_v1_t0 window_x21 1.0
 x21_v1_t0 bottleneck_x21 0.9540076373505821
 x22_v1_t0 obj 0.4670096819224957
 x22_v1_t0 one_v1 1.0
 x22_v1_t0 teammax_t0 1.0
 x22_v1_t0 teammin_t0 -1.0
 x22_v1_t0 slots_t0 -1.0
 x22_v1_t0 window_x22 1.0
 x22_v1_t0 bottleneck_x22 0.9902762956693617
 x23_v2_t0 obj 0.2340586065832454
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.2657586534211804
 x24_v2_t0 obj 0.2219916449732719
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.265858140732997
 x25_v2_t0 obj 0.23601310992761862
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.2657198096308907
 x26_v2_t0 obj 0.22422906777735796
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x26_v2_t0 bottleneck_x26 0.26499883953462333
 x27_v3_t0 obj 0.47038578434630257
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.9307221554454269
 x28_v3_t0 obj 0.49453796007546735
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.9329349978595239
 x29_v3_t0 obj 1.0
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.6933355350200515
 x30_v3_t0 obj 0.5149854676665812
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.9029905826518212
 x31_v3_t0 obj 0.500153041413012
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 1.0
 x32_v3_t0 obj 0.4880737417593092
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.9610550407634096
 x33_v3_t0 obj 0.47869133498458094
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.94478274404093
 x34_v3_t0 obj 0.4756101697858515
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.9368962280821235
 x35_v3_t0 obj 0.4583348408470085
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x35_v3_t0 bottleneck_x35 0.9382212330408292
 x36_v3_t0 obj 0.4630630907791314
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x36_v3_t0 bottleneck_x36 0.9416241498358383
 x37_v3_t0 obj 0.4652734051323459
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x37_v3_t0 bottleneck_x37 0.961511936393906
 x38_v4_t0 obj 0.3135465750985258
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.5235633556765951
 x39_v4_t0 obj 0.33790395465182166
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.5223017305776649
 x40_v4_t0 obj 0.7807811681256382
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x40_v4_t0 bottleneck_x40 0.4494638597568194
 x41_v4_t0 obj 0.3928969707252424
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x41_v4_t0 bottleneck_x41 0.5335334861138575
 x42_v4_t0 obj 0.3451421508504645
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x42_v4_t0 bottleneck_x42 0.5263723549911311
 x43_v4_t0 obj 0.33023128280049063
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x43_v4_t0 bottleneck_x43 0.5224745961549644
 x44_v4_t0 obj 0.31993694878116563
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x44_v4_t0 bottleneck_x44 0.5213673822658835
 x45_v4_t0 obj 0.30899812594120896
 x45_v4_t0 one_v4 1.0
 x45_v4_t0 teammax_t0 1.0
 x45_v4_t0 teammin_t0 -1.0
 x45_v4_t0 slots_t0 -1.0
 x45_v4_t0 window_x45 1.0
 x45_v4_t0 bottleneck_x45 0.5293239383244958
 x46_v4_t0 obj 0.30634600085221847
 x46_v4_t0 one_v4 1.0
 x46_v4_t0 teammax_t0 1.0
 x46_v4_t0 teammin_t0 -1.0
 x46_v4_t0 slots_t0 -1.0
 x46_v4_t0 window_x46 1.0
 x46_v4_t0 bottleneck_x46 0.5378969352735583
 x47_v4_t0 obj 0.30401968868726537
 x47_v4_t0 one_v4 1.0
 x47_v4_t0 teammax_t0 1.0
 x47_v4_t0 teammin_t0 -1.0
 x47_v4_t0 slots_t0 -1.0
 x47_v4_t0 window_x47 1.0
 x47_v4_t0 bottleneck_x47 0.5584539037787651
 x48_v5_t0 obj 0.032771002251489115
 x48_v5_t0 one_v5 1.0
 x48_v5_t0 teammax_t0 1.0
 x48_v5_t0 teammin_t0 -1.0
 x48_v5_t0 slots_t0 -1.0
 x48_v5_t0 window_x48 1.0
 x48_v5_t0 bottleneck_x48 0.01467088285910633
 x49_v5_t0 obj 0.03062599597112056
 x49_v5_t0 one_v5 1.0
 x49_v5_t0 teammax_t0 1.0
 x49_v5_t0 teammin_t0 -1.0
 x49_v5_t0 slots_t0 -1.0
 x49_v5_t0 window_x49 1.0
 x49_v5_t0 bottleneck_x49 0.018302920984001474
 x50_v5_t0 obj 0.03109335486412591
 x50_v5_t0 one_v5 1.0
 x50_v5_t0 teammax_t0 1.0
 x50_v5_t0 teammin_t0 -1.0
 x50_v5_t0 slots_t0 -1.0
 x50_v5_t0 window_x50 1.0
 x50_v5_t0 bottleneck_x50 0.025113345904391002
 x51_v5_t0 obj 0.09846204196857257
 x51_v5_t0 one_v5 1.0
 x51_v5_t0 teammax_t0 1.0
 x51_v5_t0 teammin_t0 -1.0
 x51_v5_t0 slots_t0 -1.0
 x51_v5_t0 window_x51 1.0
 x51_v5_t0 bottleneck_x51 0.05748897537861911
 x52_v5_t0 obj 0.035615668612377756
 x52_v5_t0 one_v5 1.0
 x52_v5_t0 teammax_t0 1.0
 x52_v5_t0 teammin_t0 -1.0
 x52_v5_t0 slots_t0 -1.0
 x52_v5_t0 window_x52 1.0
 x52_v5_t0 bottleneck_x52 0.014653037153650433
 x53_v5_t0 obj 0.04311813425973471
 x53_v5_t0 one_v5 1.0
 x53_v5_t0 teammax_t0 1.0
 x53_v5_t0 teammin_t0 -1.0
 x53_v5_t0 slots_t0 -1.0
 x53_v5_t0 window_x53 1.0
 x53_v5_t0 bottleneck_x53 0.021889696122923852
 x54_v6_t0 obj 0.03794880118675879
 x54_v6_t0 one_v6 1.0
 x54_v6_t0 teammax_t0 1.0
 x54_v6_t0 teammin_t0 -1.0
 x54_v6_t0 slots_t0 -1.0
 x54_v6_t0 window_x54 1.0
 x54_v6_t0 bottleneck_x54 0.021687880043666546
 x55_v6_t0 obj 0.03508550440336112
 x55_v6_t0 one_v6 1.0
 x55_v6_t0 teammax_t0 1.0
 x55_v6_t0 teammin_t0 -1.0
 x55_v6_t0 slots_t0 -1.0
 x55_v6_t0 window_x55 1.0
 x55_v6_t0 bottleneck_x55 0.022211694430022574
 x56_v6_t0 obj 0.03865630321360394
 x56_v6_t0 one_v6 1.0
 x56_v6_t0 teammax_t0 1.0
 x56_v6_t0 teammin_t0 -1.0
 x56_v6_t0 slots_t0 -1.0
 x56_v6_t0 window_x56 1.0
 x56_v6_t0 bottleneck_x56 0.021244946975256286
 x57_v6_t0 obj 0.05753552330681184
 x57_v6_t0 one_v6 1.0
 x57_v6_t0 teammax_t0 1.0
 x57_v6_t0 teammin_t0 -1.0
 x57_v6_t0 slots_t0 -1.0
 x57_v6_t0 window_x57 1.0
 x57_v6_t0 bottleneck_x57 0.04337068449588628
 x58_v6_t0 obj 0.04480433454930839
 x58_v6_t0 one_v6 1.0
 x58_v6_t0 teammax_t0 1.0
 x58_v6_t0 teammin_t0 -1.0
 x58_v6_t0 slots_t0 -1.0
 x58_v6_t0 window_x58 1.0
 x58_v6_t0 bottleneck_x58 0.02838954524945497
 x59_v0_t1 obj 0.16733763237055177
 x59_v0_t1 one_v0 1.0
 x59_v0_t1 teammax_t1 1.0
 x59_v0_t1 teammin_t1 -1.0
 x59_v0_t1 slots_t1 -1.0
 x59_v0_t1 window_x59 1.0
 x59_v0_t1 bottleneck_x59 0.5669292502861776
 x60_v0_t1 obj 0.27371971608053325
 x60_v0_t1 one_v0 1.0
 x60_v0_t1 teammax_t1 1.0
 x60_v0_t1 teammin_t1 -1.0
 x60_v0_t1 slots_t1 -1.0
 x60_v0_t1 window_x60 1.0
 x60_v0_t1 bottleneck_x60 0.5292484245084297
 x61_v0_t1 obj 0.16496927875690778
 x61_v0_t1 one_v0 1.0
 x61_v0_t1 teammax_t1 1.0
 x61_v0_t1 teammin_t1 -1.0
 x61_v0_t1 slots_t1 -1.0
 x61_v0_t1 window_x61 1.0
 x61_v0_t1 bottleneck_x61 0.5655081263845116
 x62_v0_t1 obj 0.16996268703342154
 x62_v0_t1 one_v0 1.0
 x62_v0_t1 teammax_t1 1.0
 x62_v0_t1 teammin_t1 -1.0
 x62_v0_t1 slots_t1 -1.0
 x62_v0_t1 window_x62 1.0
 x62_v0_t1 bottleneck_x62 0.5709459388976864
 x63_v0_t1 obj 0.17578803368810106
 x63_v0_t1 one_v0 1.0
 x63_v0_t1 teammax_t1 1.0
 x63_v0_t1 teammin_t1 -1.0
 x63_v0_t1 slots_t1 -1.0
 x63_v0_t1 window_x63 1.0
 x63_v0_t1 bottleneck_x63 0.5811795932414471
 x64_v0_t1 obj 0.18690855426242806
 x64_v0_t1 one_v0 1.0
 x64_v0_t1 teammax_t1 1.0
 x64_v0_t1 teammin_t1 -1.0
 x64_v0_t1 slots_t1 -1.0
 x64_v0_t1 window_x64 1.0
 x64_v0_t1 bottleneck_x64 0.6018455933854694
 x65_v0_t1 obj 0.22770161940923
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x65_v0_t1 bottleneck_x65 0.6561243636709747
 x66_v0_t1 obj 0.16144159843740377
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x66_v0_t1 bottleneck_x66 0.5825643966171055
 x67_v0_t1 obj 0.16216680101806785
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x67_v0_t1 bottleneck_x67 0.5716988336559831
 x68_v0_t1 obj 0.16327011818472648
 x68_v0_t1 one_v0 1.0
 x68_v0_t1 teammax_t1 1.0
 x68_v0_t1 teammin_t1 -1.0
 x68_v0_t1 slots_t1 -1.0
 x68_v0_t1 window_x68 1.0
 x68_v0_t1 bottleneck_x68 0.5671177449565526
 x69_v1_t1 obj 0.12512982255244404
 x69_v1_t1 one_v1 1.0
 x69_v1_t1 teammax_t1 1.0
 x69_v1_t1 teammin_t1 -1.0
 x69_v1_t1 slots_t1 -1.0
 x69_v1_t1 window_x69 1.0
 x69_v1_t1 bottleneck_x69 0.30681342218935853
 x70_v1_t1 obj 0.18885186927804182
 x70_v1_t1 one_v1 1.0
 x70_v1_t1 teammax_t1 1.0
 x70_v1_t1 teammin_t1 -1.0
 x70_v1_t1 slots_t1 -1.0
 x70_v1_t1 window_x70 1.0
 x70_v1_t1 bottleneck_x70 0.2896893155443886
 x71_v1_t1 obj 0.13057257813216303
 x71_v1_t1 one_v1 1.0
 x71_v1_t1 teammax_t1 1.0
 x71_v1_t1 teammin_t1 -1.0
 x71_v1_t1 slots_t1 -1.0
 x71_v1_t1 window_x71 1.0
 x71_v1_t1 bottleneck_x71 0.3150322444603268
 x72_v1_t1 obj 0.12435629631331067
 x72_v1_t1 one_v1 1.0
 x72_v1_t1 teammax_t1 1.0
 x72_v1_t1 teammin_t1 -1.0
 x72_v1_t1 slots_t1 -1.0
 x72_v1_t1 window_x72 1.0
 x72_v1_t1 bottleneck_x72 0.30662857580182945
 x73_v1_t1 obj 0.12785409392022254
 x73_v1_t1 one_v1 1.0
 x73_v1_t1 teammax_t1 1.0
 x73_v1_t1 teammin_t1 -1.0
 x73_v1_t1 slots_t1 -1.0
 x73_v1_t1 window_x73 1.0
 x73_v1_t1 bottleneck_x73 0.3100463125835321
 x74_v1_t1 obj 0.13331649476216464
 x74_v1_t1 one_v1 1.0
 x74_v1_t1 teammax_t1 1.0
 x74_v1_t1 teammin_t1 -1.0
 x74_v1_t1 slots_t1 -1.0
 x74_v1_t1 window_x74 1.0
 x74_v1_t1 bottleneck_x74 0.31868150274169466
 x75_v1_t1 obj 0.14198345404117857
 x75_v1_t1 one_v1 1.0
 x75_v1_t1 teammax_t1 1.0
 x75_v1_t1 teammin_t1 -1.0
 x75_v1_t1 slots_t1 -1.0
 x75_v1_t1 window_x75 1.0
 x75_v1_t1 bottleneck_x75 0.33341484614433026
 x76_v1_t1 obj 0.16408392456910553
 x76_v1_t1 one_v1 1.0
 x76_v1_t1 teammax_t1 1.0
 x76_v1_t1 teammin_t1 -1.0
 x76_v1_t1 slots_t1 -1.0
 x76_v1_t1 window_x76 1.0
 x76_v1_t1 bottleneck_x76 0.36614107872743806
 x77_v2_t1 obj 0.1926362474790712
 x77_v2_t1 one_v2 1.0
 x77_v2_t1 teammax_t1 1.0
 x77_v2_t1 teammin_t1 -1.0
 x77_v2_t1 slots_t1 -1.0
 x77_v2_t1 window_x77 1.0
 x77_v2_t1 bottleneck_x77 0.12516230381130117
 x78_v2_t1 obj 0.17296693821981438
 x78_v2_t1 one_v2 1.0
 x78_v2_t1 teammax_t1 1.0
 x78_v2_t1 teammin_t1 -1.0
 x78_v2_t1 slots_t1 -1.0
 x78_v2_t1 window_x78 1.0
 x78_v2_t1 bottleneck_x78 0.12884237354060546
 x79_v2_t1 obj 0.18638127879985233
 x79_v2_t1 one_v2 1.0
 x79_v2_t1 teammax_t1 1.0
 x79_v2_t1 teammin_t1 -1.0
 x79_v2_t1 slots_t1 -1.0
 x79_v2_t1 window_x79 1.0
 x79_v2_t1 bottleneck_x79 0.1262800555506927
 x80_v2_t1 obj 0.18165448607531123
 x80_v2_t1 one_v2 1.0
 x80_v2_t1 teammax_t1 1.0
 x80_v2_t1 teammin_t1 -1.0
 x80_v2_t1 slots_t1 -1.0
 x80_v2_t1 window_x80 1.0
 x80_v2_t1 bottleneck_x80 0.12818807896727158
 x81_v3_t1 obj 0.16333762923141898
 x81_v3_t1 one_v3 1.0
 x81_v3_t1 teammax_t1 1.0
 x81_v3_t1 teammin_t1 -1.0
 x81_v3_t1 slots_t1 -1.0
 x81_v3_t1 window_x81 1.0
 x81_v3_t1 bottleneck_x81 0.5282478190907602
 x82_v3_t1 obj 0.23452558534812673
 x82_v3_t1 one_v3 1.0
 x82_v3_t1 teammax_t1 1.0
 x82_v3_t1 teammin_t1 -1.0
 x82_v3_t1 slots_t1 -1.0
 x82_v3_t1 window_x82 1.0
 x82_v3_t1 bottleneck_x82 0.5036789082540195
 x83_v3_t1 obj 0.16434895441878186
 x83_v3_t1 one_v3 1.0
 x83_v3_t1 teammax_t1 1.0
 x83_v3_t1 teammin_t1 -1.0
 x83_v3_t1 slots_t1 -1.0
 x83_v3_t1 window_x83 1.0
 x83_v3_t1 bottleneck_x83 0.5511897130104021
 x84_v3_t1 obj 0.16268585641622305
 x84_v3_t1 one_v3 1.0
 x84_v3_t1 teammax_t1 1.0
 x84_v3_t1 teammin_t1 -1.0
 x84_v3_t1 slots_t1 -1.0
 x84_v3_t1 window_x84 1.0
 x84_v3_t1 bottleneck_x84 0.5351967419357283
 x85_v3_t1 obj 0.16515116304873387
 x85_v3_t1 one_v3 1.0
 x85_v3_t1 teammax_t1 1.0
 x85_v3_t1 teammin_t1 -1.0
 x85_v3_t1 slots_t1 -1.0
 x85_v3_t1 window_x85 1.0
 x85_v3_t1 bottleneck_x85 0.5299881741739401
 x86_v3_t1 obj 0.1678268735993028
 x86_v3_t1 one_v3 1.0
 x86_v3_t1 teammax_t1 1.0
 x86_v3_t1 teammin_t1 -1.0
 x86_v3_t1 slots_t1 -1.0
 x86_v3_t1 window_x86 1.0
 x86_v3_t1 bottleneck_x86 0.5349182132282895
 x87_v3_t1 obj 0.17217035623207133
 x87_v3_t1 one_v3 1.0
 x87_v3_t1 teammax_t1 1.0
 x87_v3_t1 teammin_t1 -1.0
 x87_v3_t1 slots_t1 -1.0
 x87_v3_t1 window_x87 1.0
 x87_v3_t1 bottleneck_x87 0.5434383435967447
 x88_v3_t1 obj 0.1806202365732113
 x88_v3_t1 one_v3 1.0
 x88_v3_t1 teammax_t1 1.0
 x88_v3_t1 teammin_t1 -1.0
 x88_v3_t1 slots_t1 -1.0
 x88_v3_t1 window_x88 1.0
 x88_v3_t1 bottleneck_x88 0.5582368990889263
 x89_v3_t1 obj 0.23167320444537354
 x89_v3_t1 one_v3 1.0
 x89_v3_t1 teammax_t1 1.0
 x89_v3_t1 teammin_t1 -1.0
 x89_v3_t1 slots_t1 -1.0
 x89_v3_t1 window_x89 1.0
 x89_v3_t1 bottleneck_x89 0.5993307402115378
 x90_v3_t1 obj 0.16857456867937734
 x90_v3_t1 one_v3 1.0
 x90_v3_t1 teammax_t1 1.0
 x90_v3_t1 teammin_t1 -1.0
 x90_v3_t1 slots_t1 -1.0
 x90_v3_t1 window_x90 1.0
 x90_v3_t1 bottleneck_x90 0.5831918804902348
 x91_v4_t1 obj 0.1527881946694192
 x91_v4_t1 one_v4 1.0
 x91_v4_t1 teammax_t1 1.0
 x91_v4_t1 teammin_t1 -1.0
 x91_v4_t1 slots_t1 -1.0
 x91_v4_t1 window_x91 1.0
 x91_v4_t1 bottleneck_x91 0.4806252990469992
 x92_v4_t1 obj 0.2703948237959954
 x92_v4_t1 one_v4 1.0
 x92_v4_t1 teammax_t1 1.0
 x92_v4_t1 teammin_t1 -1.0
 x92_v4_t1 slots_t1 -1.0
 x92_v4_t1 window_x92 1.0
 x92_v4_t1 bottleneck_x92 0.4438575042687929
 x93_v4_t1 obj 0.15768704056208183
 x93_v4_t1 one_v4 1.0
 x93_v4_t1 teammax_t1 1.0
 x93_v4_t1 teammin_t1 -1.0
 x93_v4_t1 slots_t1 -1.0
 x93_v4_t1 window_x93 1.0
 x93_v4_t1 bottleneck_x93 0.4813568654193524
 x94_v4_t1 obj 0.17331711255566093
 x94_v4_t1 one_v4 1.0
 x94_v4_t1 teammax_t1 1.0
 x94_v4_t1 teammin_t1 -1.0
 x94_v4_t1 slots_t1 -1.0
 x94_v4_t1 window_x94 1.0
 x94_v4_t1 bottleneck_x94 0.48705287238665707
 x95_v4_t1 obj 0.20028761828584665
 x95_v4_t1 one_v4 1.0
 x95_v4_t1 teammax_t1 1.0
 x95_v4_t1 teammin_t1 -1.0
 x95_v4_t1 slots_t1 -1.0
 x95_v4_t1 window_x95 1.0
 x95_v4_t1 bottleneck_x95 0.49563661028039974
 x96_v4_t1 obj 0.15232590905068472
 x96_v4_t1 one_v4 1.0
 x96_v4_t1 teammax_t1 1.0
 x96_v4_t1 teammin_t1 -1.0
 x96_v4_t1 slots_t1 -1.0
 x96_v4_t1 window_x96 1.0
 x96_v4_t1 bottleneck_x96 0.5084783488574668
 x97_v4_t1 obj 0.1520167189889408
 x97_v4_t1 one_v4 1.0
 x97_v4_t1 teammax_t1 1.0
 x97_v4_t1 teammin_t1 -1.0
 x97_v4_t1 slots_t1 -1.0
 x97_v4_t1 window_x97 1.0
 x97_v4_t1 bottleneck_x97 0.4930803215572572
 x98_v4_t1 obj 0.15351839369302459
 x98_v4_t1 one_v4 1.0
 x98_v4_t1 teammax_t1 1.0
 x98_v4_t1 teammin_t1 -1.0
 x98_v4_t1 slots_t1 -1.0
 x98_v4_t1 window_x98 1.0
 x98_v4_t1 bottleneck_x98 0.4846698676516565
 x99_v5_t1 obj 0.30025762365316205
 x99_v5_t1 one_v5 1.0
 x99_v5_t1 teammax_t1 1.0
 x99_v5_t1 teammin_t1 -1.0
 x99_v5_t1 slots_t1 -1.0
 x99_v5_t1 window_x99 1.0
 x99_v5_t1 bottleneck_x99 0.36173251499278747
 x100_v5_t1 obj 0.29438336629795925
 x100_v5_t1 one_v5 1.0
 x100_v5_t1 teammax_t1 1.0
 x100_v5_t1 teammin_t1 -1.0
 x100_v5_t1 slots_t1 -1.0
 x100_v5_t1 window_x100 1.0
 x100_v5_t1 bottleneck_x100 0.36870626622391256
 x101_v5_t1 obj 0.30590369216107066
 x101_v5_t1 one_v5 1.0
 x101_v5_t1 teammax_t1 1.0
 x101_v5_t1 teammin_t1 -1.0
 x101_v5_t1 slots_t1 -1.0
 x101_v5_t1 window_x101 1.0
 x101_v5_t1 bottleneck_x101 0.3525137236086022
 x102_v5_t1 obj 0.29773632728989247
 x102_v5_t1 one_v5 1.0
 x102_v5_t1 teammax_t1 1.0
 x102_v5_t1 teammin_t1 -1.0
 x102_v5_t1 slots_t1 -1.0
 x102_v5_t1 window_x102 1.0
 x102_v5_t1 bottleneck_x102 0.3644421162018322
 x103_v5_t1 obj 0.29808719931287614
 x103_v5_t1 one_v5 1.0
 x103_v5_t1 teammax_t1 1.0
 x103_v5_t1 teammin_t1 -1.0
 x103_v5_t1 slots_t1 -1.0
 x103_v5_t1 window_x103 1.0
 x103_v5_t1 bottleneck_x103 0.3699203560872015
 x104_v5_t1 obj 0.3238076121635048
 x104_v5_t1 one_v5 1.0
 x104_v5_t1 teammax_t1 1.0
 x104_v5_t1 teammin_t1 -1.0
 x104_v5_t1 slots_t1 -1.0
 x104_v5_t1 window_x104 1.0
 x104_v5_t1 bottleneck_x104 0.38389358178355604
 x105_v5_t1 obj 0.3112671676028608
 x105_v5_t1 one_v5 1.0
 x105_v5_t1 teammax_t1 1.0
 x105_v5_t1 teammin_t1 -1.0
 x105_v5_t1 slots_t1 -1.0
 x105_v5_t1 window_x105 1.0
 x105_v5_t1 bottleneck_x105 0.3717260412485791
 x106_v5_t1 obj 0.3055590055200245
 x106_v5_t1 one_v5 1.0
 x106_v5_t1 teammax_t1 1.0
 x106_v5_t1 teammin_t1 -1.0
 x106_v5_t1 slots_t1 -1.0
 x106_v5_t1 window_x106 1.0
 x106_v5_t1 bottleneck_x106 0.36593520599856955
 x107_v6_t1 obj 0.35302922406999326
 x107_v6_t1 one_v6 1.0
 x107_v6_t1 teammax_t1 1.0
 x107_v6_t1 teammin_t1 -1.0
 x107_v6_t1 slots_t1 -1.0
 x107_v6_t1 window_x107 1.0
 x107_v6_t1 bottleneck_x107 0.46578063347885384
 x108_v6_t1 obj 0.3460005073885747
 x108_v6_t1 one_v6 1.0
 x108_v6_t1 teammax_t1 1.0
 x108_v6_t1 teammin_t1 -1.0
 x108_v6_t1 slots_t1 -1.0
 x108_v6_t1 window_x108 1.0
 x108_v6_t1 bottleneck_x108 0.4707820244868097
 x109_v6_t1 obj 0.3565302540630206
 x109_v6_t1 one_v6 1.0
 x109_v6_t1 teammax_t1 1.0
 x109_v6_t1 teammin_t1 -1.0
 x109_v6_t1 slots_t1 -1.0
 x109_v6_t1 window_x109 1.0
 x109_v6_t1 bottleneck_x109 0.4539699840204435
 x110_v6_t1 obj 0.34968573332733843
 x110_v6_t1 one_v6 1.0
 x110_v6_t1 teammax_t1 1.0
 x110_v6_t1 teammin_t1 -1.0
 x110_v6_t1 slots_t1 -1.0
 x110_v6_t1 window_x110 1.0
 x110_v6_t1 bottleneck_x110 0.46500280588133647
 x111_v6_t1 obj 0.34897198224691184
 x111_v6_t1 one_v6 1.0
 x111_v6_t1 teammax_t1 1.0
 x111_v6_t1 teammin_t1 -1.0
 x111_v6_t1 slots_t1 -1.0
 x111_v6_t1 window_x111 1.0
 x111_v6_t1 bottleneck_x111 0.4711135181678116
 x112_v6_t1 obj 0.37366423281199657
 x112_v6_t1 one_v6 1.0
 x112_v6_t1 teammax_t1 1.0
 x112_v6_t1 teammin_t1 -1.0
 x112_v6_t1 slots_t1 -1.0
 x112_v6_t1 window_x112 1.0
 x112_v6_t1 bottleneck_x112 0.4918298733559243
 x113_v6_t1 obj 0.36046640148556985
 x113_v6_t1 one_v6 1.0
 x113_v6_t1 teammax_t1 1.0
 x113_v6_t1 teammin_t1 -1.0
 x113_v6_t1 slots_t1 -1.0
 x113_v6_t1 window_x113 1.0
 x113_v6_t1 bottleneck_x113 0.47455815357214
 x114_v0_t2 obj 0.020701074049724908
 x114_v0_t2 one_v0 1.0
 x114_v0_t2 teammax_t2 1.0
 x114_v0_t2 teammin_t2 -1.0
 x114_v0_t2 slots_t2 -1.0
 x114_v0_t2 window_x114 1.0
 x114_v0_t2 bottleneck_x114 0.06187981261739744
 x115_v0_t2 obj 0.027019094239001295
 x115_v0_t2 one_v0 1.0
 x115_v0_t2 teammax_t2 1.0
 x115_v0_t2 teammin_t2 -1.0
 x115_v0_t2 slots_t2 -1.0
 x115_v0_t2 window_x115 1.0
 x115_v0_t2 bottleneck_x115 0.10875065790163695
 x116_v0_t2 obj 0.022283109498227177
 x116_v0_t2 one_v0 1.0
 x116_v0_t2 teammax_t2 1.0
 x116_v0_t2 teammin_t2 -1.0
 x116_v0_t2 slots_t2 -1.0
 x116_v0_t2 window_x116 1.0
 x116_v0_t2 bottleneck_x116 0.08071151316500273
 x117_v0_t2 obj 0.02098411765330364
 x117_v0_t2 one_v0 1.0
 x117_v0_t2 teammax_t2 1.0
 x117_v0_t2 teammin_t2 -1.0
 x117_v0_t2 slots_t2 -1.0
 x117_v0_t2 window_x117 1.0
 x117_v0_t2 bottleneck_x117 0.06848871300830346
 x118_v0_t2 obj 0.02149159761108605
 x118_v0_t2 one_v0 1.0
 x118_v0_t2 teammax_t2 1.0
 x118_v0_t2 teammin_t2 -1.0
 x118_v0_t2 slots_t2 -1.0
 x118_v0_t2 window_x118 1.0
 x118_v0_t2 bottleneck_x118 0.06336978650759859
 x119_v0_t2 obj 0.022407683218608865
 x119_v0_t2 one_v0 1.0
 x119_v0_t2 teammax_t2 1.0
 x119_v0_t2 teammin_t2 -1.0
 x119_v0_t2 slots_t2 -1.0
 x119_v0_t2 window_x119 1.0
 x119_v0_t2 bottleneck_x119 0.06849956160021729
 x120_v0_t2 obj 0.02358703127097578
 x120_v0_t2 one_v0 1.0
 x120_v0_t2 teammax_t2 1.0
 x120_v0_t2 teammin_t2 -1.0
 x120_v0_t2 slots_t2 -1.0
 x120_v0_t2 window_x120 1.0
 x120_v0_t2 bottleneck_x120 0.07769168289826513
 x121_v0_t2 obj 0.026380716947835243
 x121_v0_t2 one_v0 1.0
 x121_v0_t2 teammax_t2 1.0
 x121_v0_t2 teammin_t2 -1.0
 x121_v0_t2 slots_t2 -1.0
 x121_v0_t2 window_x121 1.0
 x121_v0_t2 bottleneck_x121 0.10365444981001515
 x122_v1_t2 obj 0.10767236237286808
 x122_v1_t2 one_v1 1.0
 x122_v1_t2 teammax_t2 1.0
 x122_v1_t2 teammin_t2 -1.0
 x122_v1_t2 slots_t2 -1.0
 x122_v1_t2 window_x122 1.0
 x122_v1_t2 bottleneck_x122 0.4810227426225406
 x123_v1_t2 obj 0.14811357014482537
 x123_v1_t2 one_v1 1.0
 x123_v1_t2 teammax_t2 1.0
 x123_v1_t2 teammin_t2 -1.0
 x123_v1_t2 slots_t2 -1.0
 x123_v1_t2 window_x123 1.0
 x123_v1_t2 bottleneck_x123 0.45861601983704475
 x124_v1_t2 obj 0.1719529271910397
 x124_v1_t2 one_v1 1.0
 x124_v1_t2 teammax_t2 1.0
 x124_v1_t2 teammin_t2 -1.0
 x124_v1_t2 slots_t2 -1.0
 x124_v1_t2 window_x124 1.0
 x124_v1_t2 bottleneck_x124 0.577617477545488
 x125_v1_t2 obj 0.125540853770412
 x125_v1_t2 one_v1 1.0
 x125_v1_t2 teammax_t2 1.0
 x125_v1_t2 teammin_t2 -1.0
 x125_v1_t2 slots_t2 -1.0
 x125_v1_t2 window_x125 1.0
 x125_v1_t2 bottleneck_x125 0.5149336124186541
 x126_v1_t2 obj 0.11564381874183528
 x126_v1_t2 one_v1 1.0
 x126_v1_t2 teammax_t2 1.0
 x126_v1_t2 teammin_t2 -1.0
 x126_v1_t2 slots_t2 -1.0
 x126_v1_t2 window_x126 1.0
 x126_v1_t2 bottleneck_x126 0.5006141320416702
 x127_v1_t2 obj 0.11167824482043923
 x127_v1_t2 one_v1 1.0
 x127_v1_t2 teammax_t2 1.0
 x127_v1_t2 teammin_t2 -1.0
 x127_v1_t2 slots_t2 -1.0
 x127_v1_t2 window_x127 1.0
 x127_v1_t2 bottleneck_x127 0.4912067000460022
 x128_v1_t2 obj 0.11137742003891488
 x128_v1_t2 one_v1 1.0
 x128_v1_t2 teammax_t2 1.0
 x128_v1_t2 teammin_t2 -1.0
 x128_v1_t2 slots_t2 -1.0
 x128_v1_t2 window_x128 1.0
 x128_v1_t2 bottleneck_x128 0.4839798871928625
 x129_v1_t2 obj 0.10747319435683271
 x129_v1_t2 one_v1 1.0
 x129_v1_t2 teammax_t2 1.0
 x129_v1_t2 teammin_t2 -1.0
 x129_v1_t2 slots_t2 -1.0
 x129_v1_t2 window_x129 1.0
 x129_v1_t2 bottleneck_x129 0.480074049528343
 x130_v1_t2 obj 0.11217516249467972
 x130_v1_t2 one_v1 1.0
 x130_v1_t2 teammax_t2 1.0
 x130_v1_t2 teammin_t2 -1.0
 x130_v1_t2 slots_t2 -1.0
 x130_v1_t2 window_x130 1.0
 x130_v1_t2 bottleneck_x130 0.48606663431504743
 x131_v1_t2 obj 0.12027282542152919
 x131_v1_t2 one_v1 1.0
 x131_v1_t2 teammax_t2 1.0
 x131_v1_t2 teammin_t2 -1.0
 x131_v1_t2 slots_t2 -1.0
 x131_v1_t2 window_x131 1.0
 x131_v1_t2 bottleneck_x131 0.4939411730038887
 x132_v2_t2 obj 0.3695255850291322
 x132_v2_t2 one_v2 1.0
 x132_v2_t2 teammax_t2 1.0
 x132_v2_t2 teammin_t2 -1.0
 x132_v2_t2 slots_t2 -1.0
 x132_v2_t2 window_x132 1.0
 x132_v2_t2 bottleneck_x132 0.8179371288967094
 x133_v2_t2 obj 0.801965595911069
 x133_v2_t2 one_v2 1.0
 x133_v2_t2 teammax_t2 1.0
 x133_v2_t2 teammin_t2 -1.0
 x133_v2_t2 slots_t2 -1.0
 x133_v2_t2 window_x133 1.0
 x133_v2_t2 bottleneck_x133 0.6651301509062103
 x134_v2_t2 obj 0.37583668022443334
 x134_v2_t2 one_v2 1.0
 x134_v2_t2 teammax_t2 1.0
 x134_v2_t2 teammin_t2 -1.0
 x134_v2_t2 slots_t2 -1.0
 x134_v2_t2 window_x134 1.0
 x134_v2_t2 bottleneck_x134 0.8156698007301818
 x135_v2_t2 obj 0.37680380538452857
 x135_v2_t2 one_v2 1.0
 x135_v2_t2 teammax_t2 1.0
 x135_v2_t2 teammin_t2 -1.0
 x135_v2_t2 slots_t2 -1.0
 x135_v2_t2 window_x135 1.0
 x135_v2_t2 bottleneck_x135 0.8154986096513787
 x136_v2_t2 obj 0.3767937586321156
 x136_v2_t2 one_v2 1.0
 x136_v2_t2 teammax_t2 1.0
 x136_v2_t2 teammin_t2 -1.0
 x136_v2_t2 slots_t2 -1.0
 x136_v2_t2 window_x136 1.0
 x136_v2_t2 bottleneck_x136 0.815476748235223
 x137_v3_t2 obj 0.08469712423612763
 x137_v3_t2 one_v3 1.0
 x137_v3_t2 teammax_t2 1.0
 x137_v3_t2 teammin_t2 -1.0
 x137_v3_t2 slots_t2 -1.0
 x137_v3_t2 window_x137 1.0
 x137_v3_t2 bottleneck_x137 0.397214082479096
 x138_v3_t2 obj 0.12063898091386306
 x138_v3_t2 one_v3 1.0
 x138_v3_t2 teammax_t2 1.0
 x138_v3_t2 teammin_t2 -1.0
 x138_v3_t2 slots_t2 -1.0
 x138_v3_t2 window_x138 1.0
 x138_v3_t2 bottleneck_x138 0.4599648166259842
 x139_v3_t2 obj 0.10252816026408862
 x139_v3_t2 one_v3 1.0
 x139_v3_t2 teammax_t2 1.0
 x139_v3_t2 teammin_t2 -1.0
 x139_v3_t2 slots_t2 -1.0
 x139_v3_t2 window_x139 1.0
 x139_v3_t2 bottleneck_x139 0.4282713386901215
 x140_v3_t2 obj 0.09444599189340507
 x140_v3_t2 one_v3 1.0
 x140_v3_t2 teammax_t2 1.0
 x140_v3_t2 teammin_t2 -1.0
 x140_v3_t2 slots_t2 -1.0
 x140_v3_t2 window_x140 1.0
 x140_v3_t2 bottleneck_x140 0.41190360528068143
 x141_v3_t2 obj 0.09009617210035287
 x141_v3_t2 one_v3 1.0
 x141_v3_t2 teammax_t2 1.0
 x141_v3_t2 teammin_t2 -1.0
 x141_v3_t2 slots_t2 -1.0
 x141_v3_t2 window_x141 1.0
 x141_v3_t2 bottleneck_x141 0.40362228680221107
 x142_v3_t2 obj 0.08149507959759757
 x142_v3_t2 one_v3 1.0
 x142_v3_t2 teammax_t2 1.0
 x142_v3_t2 teammin_t2 -1.0
 x142_v3_t2 slots_t2 -1.0
 x142_v3_t2 window_x142 1.0
 x142_v3_t2 bottleneck_x142 0.40069546019542207
 x143_v3_t2 obj 0.08081080991717207
 x143_v3_t2 one_v3 1.0
 x143_v3_t2 teammax_t2 1.0
 x143_v3_t2 teammin_t2 -1.0
 x143_v3_t2 slots_t2 -1.0
 x143_v3_t2 window_x143 1.0
 x143_v3_t2 bottleneck_x143 0.4064691932341505
 x144_v3_t2 obj 0.08037853025411858
 x144_v3_t2 one_v3 1.0
 x144_v3_t2 teammax_t2 1.0
 x144_v3_t2 teammin_t2 -1.0
 x144_v3_t2 slots_t2 -1.0
 x144_v3_t2 window_x144 1.0
 x144_v3_t2 bottleneck_x144 0.42649014694650683
 x145_v4_t2 obj 0.0338443881922732
 x145_v4_t2 one_v4 1.0
 x145_v4_t2 teammax_t2 1.0
 x145_v4_t2 teammin_t2 -1.0
 x145_v4_t2 slots_t2 -1.0
 x145_v4_t2 window_x145 1.0
 x145_v4_t2 bottleneck_x145 0.14625133465019358
 x146_v4_t2 obj 0.0317211945832807
 x146_v4_t2 one_v4 1.0
 x146_v4_t2 teammax_t2 1.0
 x146_v4_t2 teammin_t2 -1.0
 x146_v4_t2 slots_t2 -1.0
 x146_v4_t2 window_x146 1.0
 x146_v4_t2 bottleneck_x146 0.14530846718200885
 x147_v4_t2 obj 0.06847493638372018
 x147_v4_t2 one_v4 1.0
 x147_v4_t2 teammax_t2 1.0
 x147_v4_t2 teammin_t2 -1.0
 x147_v4_t2 slots_t2 -1.0
 x147_v4_t2 window_x147 1.0
 x147_v4_t2 bottleneck_x147 0.17024031525726677
 x148_v4_t2 obj 0.049930567793517136
 x148_v4_t2 one_v4 1.0
 x148_v4_t2 teammax_t2 1.0
 x148_v4_t2 teammin_t2 -1.0
 x148_v4_t2 slots_t2 -1.0
 x148_v4_t2 window_x148 1.0
 x148_v4_t2 bottleneck_x148 0.1594670117820311
 x149_v4_t2 obj 0.040068023440576674
 x149_v4_t2 one_v4 1.0
 x149_v4_t2 teammax_t2 1.0
 x149_v4_t2 teammin_t2 -1.0
 x149_v4_t2 slots_t2 -1.0
 x149_v4_t2 window_x149 1.0
 x149_v4_t2 bottleneck_x149 0.1513563728114983
 x150_v4_t2 obj 0.03060478649913163
 x150_v4_t2 one_v4 1.0
 x150_v4_t2 teammax_t2 1.0
 x150_v4_t2 teammin_t2 -1.0
 x150_v4_t2 slots_t2 -1.0
 x150_v4_t2 window_x150 1.0
 x150_v4_t2 bottleneck_x150 0.14780619490701297
 x151_v4_t2 obj 0.029539042845796993
 x151_v4_t2 one_v4 1.0
 x151_v4_t2 teammax_t2 1.0
 x151_v4_t2 teammin_t2 -1.0
 x151_v4_t2 slots_t2 -1.0
 x151_v4_t2 window_x151 1.0
 x151_v4_t2 bottleneck_x151 0.15586315529578945
 x152_v5_t2 obj 0.29986061614249604
 x152_v5_t2 one_v5 1.0
 x152_v5_t2 teammax_t2 1.0
 x152_v5_t2 teammin_t2 -1.0
 x152_v5_t2 slots_t2 -1.0
 x152_v5_t2 window_x152 1.0
 x152_v5_t2 bottleneck_x152 0.5500889288770671
 x153_v5_t2 obj 0.3280890016618861
 x153_v5_t2 one_v5 1.0
 x153_v5_t2 teammax_t2 1.0
 x153_v5_t2 teammin_t2 -1.0
 x153_v5_t2 slots_t2 -1.0
 x153_v5_t2 window_x153 1.0
 x153_v5_t2 bottleneck_x153 0.5528246030961002
 x154_v5_t2 obj 0.30080041630146986
 x154_v5_t2 one_v5 1.0
 x154_v5_t2 teammax_t2 1.0
 x154_v5_t2 teammin_t2 -1.0
 x154_v5_t2 slots_t2 -1.0
 x154_v5_t2 window_x154 1.0
 x154_v5_t2 bottleneck_x154 0.5108717735159509
 x155_v5_t2 obj 0.3327795803821949
 x155_v5_t2 one_v5 1.0
 x155_v5_t2 teammax_t2 1.0
 x155_v5_t2 teammin_t2 -1.0
 x155_v5_t2 slots_t2 -1.0
 x155_v5_t2 window_x155 1.0
 x155_v5_t2 bottleneck_x155 0.5929126816291487
 x156_v5_t2 obj 0.3137511336954194
 x156_v5_t2 one_v5 1.0
 x156_v5_t2 teammax_t2 1.0
 x156_v5_t2 teammin_t2 -1.0
 x156_v5_t2 slots_t2 -1.0
 x156_v5_t2 window_x156 1.0
 x156_v5_t2 bottleneck_x156 0.5570303711520973
 x157_v5_t2 obj 0.3024754486474152
 x157_v5_t2 one_v5 1.0
 x157_v5_t2 teammax_t2 1.0
 x157_v5_t2 teammin_t2 -1.0
 x157_v5_t2 slots_t2 -1.0
 x157_v5_t2 window_x157 1.0
 x157_v5_t2 bottleneck_x157 0.551686423504503
 x158_v5_t2 obj 0.3055975366897398
 x158_v5_t2 one_v5 1.0
 x158_v5_t2 teammax_t2 1.0
 x158_v5_t2 teammin_t2 -1.0
 x158_v5_t2 slots_t2 -1.0
 x158_v5_t2 window_x158 1.0
 x158_v5_t2 bottleneck_x158 0.5586542511553695
 x159_v5_t2 obj 0.3145532854746275
 x159_v5_t2 one_v5 1.0
 x159_v5_t2 teammax_t2 1.0
 x159_v5_t2 teammin_t2 -1.0
 x159_v5_t2 slots_t2 -1.0
 x159_v5_t2 window_x159 1.0
 x159_v5_t2 bottleneck_x159 0.5660581201207054
 x160_v6_t2 obj 0.357693242873454
 x160_v6_t2 one_v6 1.0
 x160_v6_t2 teammax_t2 1.0
 x160_v6_t2 teammin_t2 -1.0
 x160_v6_t2 slots_t2 -1.0
 x160_v6_t2 window_x160 1.0
 x160_v6_t2 bottleneck_x160 0.7165994273076873
 x161_v6_t2 obj 0.3912599091763332
 x161_v6_t2 one_v6 1.0
 x161_v6_t2 teammax_t2 1.0
 x161_v6_t2 teammin_t2 -1.0
 x161_v6_t2 slots_t2 -1.0
 x161_v6_t2 window_x161 1.0
 x161_v6_t2 bottleneck_x161 0.7216466116808953
 x162_v6_t2 obj 0.35867813205590116
 x162_v6_t2 one_v6 1.0
 x162_v6_t2 teammax_t2 1.0
 x162_v6_t2 teammin_t2 -1.0
 x162_v6_t2 slots_t2 -1.0
 x162_v6_t2 window_x162 1.0
 x162_v6_t2 bottleneck_x162 0.6652174044912105
 x163_v6_t2 obj 0.3652654054881556
 x163_v6_t2 one_v6 1.0
 x163_v6_t2 teammax_t2 1.0
 x163_v6_t2 teammin_t2 -1.0
 x163_v6_t2 slots_t2 -1.0
 x163_v6_t2 window_x163 1.0
 x163_v6_t2 bottleneck_x163 0.7143881584791009
 x164_v6_t2 obj 0.3655903457500629
 x164_v6_t2 one_v6 1.0
 x164_v6_t2 teammax_t2 1.0
 x164_v6_t2 teammin_t2 -1.0
 x164_v6_t2 slots_t2 -1.0
 x164_v6_t2 window_x164 1.0
 x164_v6_t2 bottleneck_x164 0.7339370568938614
 x165_v6_t2 obj 0.38061158070871376
 x165_v6_t2 one_v6 1.0
 x165_v6_t2 teammax_t2 1.0
 x165_v6_t2 teammin_t2 -1.0
 x165_v6_t2 slots_t2 -1.0
 x165_v6_t2 window_x165 1.0
 x165_v6_t2 bottleneck_x165 0.7452521089834069
 x166_v0_t0 obj 0.2890148545175116
 x166_v0_t0 one_v0 1.0
 x166_v0_t0 teammax_t0 1.0
 x166_v0_t0 teammin_t0 -1.0
 x166_v0_t0 slots_t0 -1.0
 x166_v0_t0 window_x166 1.0
 x166_v0_t0 bottleneck_x166 0.5453462254567741
 x167_v0_t0 obj 0.288903682781229
 x167_v0_t0 one_v0 1.0
 x167_v0_t0 teammax_t0 1.0
 x167_v0_t0 teammin_t0 -1.0
 x167_v0_t0 slots_t0 -1.0
 x167_v0_t0 window_x167 1.0
 x167_v0_t0 bottleneck_x167 0.5468911053965224
 x168_v0_t0 obj 0.3189450180741014
 x168_v0_t0 one_v0 1.0
 x168_v0_t0 teammax_t0 1.0
 x168_v0_t0 teammin_t0 -1.0
 x168_v0_t0 slots_t0 -1.0
 x168_v0_t0 window_x168 1.0
 x168_v0_t0 bottleneck_x168 0.5294322201395792
 x169_v0_t0 obj 0.31883384633781886
 x169_v0_t0 one_v0 1.0
 x169_v0_t0 teammax_t0 1.0
 x169_v0_t0 teammin_t0 -1.0
 x169_v0_t0 slots_t0 -1.0
 x169_v0_t0 window_x169 1.0
 x169_v0_t0 bottleneck_x169 0.5309771000793274
 x170_v0_t0 obj 0.29107005907707806
 x170_v0_t0 one_v0 1.0
 x170_v0_t0 teammax_t0 1.0
 x170_v0_t0 teammin_t0 -1.0
 x170_v0_t0 slots_t0 -1.0
 x170_v0_t0 window_x170 1.0
 x170_v0_t0 bottleneck_x170 0.5487145273898844
 x171_v1_t0 obj 0.7261410452935346
 x171_v1_t0 one_v1 1.0
 x171_v1_t0 teammax_t0 1.0
 x171_v1_t0 teammin_t0 -1.0
 x171_v1_t0 slots_t0 -1.0
 x171_v1_t0 window_x171 1.0
 x171_v1_t0 bottleneck_x171 0.5100956855812202
 x172_v1_t0 obj 0.7256386553446098
 x172_v1_t0 one_v1 1.0
 x172_v1_t0 teammax_t0 1.0
 x172_v1_t0 teammin_t0 -1.0
 x172_v1_t0 slots_t0 -1.0
 x172_v1_t0 window_x172 1.0
 x172_v1_t0 bottleneck_x172 0.510675871628582
 x173_v1_t0 obj 0.7286318187042413
 x173_v1_t0 one_v1 1.0
 x173_v1_t0 teammax_t0 1.0
 x173_v1_t0 teammin_t0 -1.0
 x173_v1_t0 slots_t0 -1.0
 x173_v1_t0 window_x173 1.0
 x173_v1_t0 bottleneck_x173 0.510365609197151
 x174_v1_t0 obj 0.728999652061557
 x174_v1_t0 one_v1 1.0
 x174_v1_t0 teammax_t0 1.0
 x174_v1_t0 teammin_t0 -1.0
 x174_v1_t0 slots_t0 -1.0
 x174_v1_t0 window_x174 1.0
 x174_v1_t0 bottleneck_x174 0.510334890355747
 x175_v1_t0 obj 0.7286318187042413
 x175_v1_t0 one_v1 1.0
 x175_v1_t0 teammax_t0 1.0
 x175_v1_t0 teammin_t0 -1.0
 x175_v1_t0 slots_t0 -1.0
 x175_v1_t0 window_x175 1.0
 x175_v1_t0 bottleneck_x175 0.510365609197151
 x176_v2_t0 obj 0.20605837222655227
 x176_v2_t0 one_v2 1.0
 x176_v2_t0 teammax_t0 1.0
 x176_v2_t0 teammin_t0 -1.0
 x176_v2_t0 slots_t0 -1.0
 x176_v2_t0 window_x176 1.0
 x176_v2_t0 bottleneck_x176 0.2719437166157979
 x177_v2_t0 obj 0.20605837222655227
 x177_v2_t0 one_v2 1.0
 x177_v2_t0 teammax_t0 1.0
 x177_v2_t0 teammin_t0 -1.0
 x177_v2_t0 slots_t0 -1.0
 x177_v2_t0 window_x177 1.0
 x177_v2_t0 bottleneck_x177 0.2719437166157979
 x178_v2_t0 obj 0.20605837222655227
 x178_v2_t0 one_v2 1.0
 x178_v2_t0 teammax_t0 1.0
 x178_v2_t0 teammin_t0 -1.0
 x178_v2_t0 slots_t0 -1.0
 x178_v2_t0 window_x178 1.0
 x178_v2_t0 bottleneck_x178 0.2719437166157979
 x179_v2_t0 obj 0.20605837222655227
 x179_v2_t0 one_v2 1.0
 x179_v2_t0 teammax_t0 1.0
 x179_v2_t0 teammin_t0 -1.0
 x179_v2_t0 slots_t0 -1.0
 x179_v2_t0 window_x179 1.0
 x179_v2_t0 bottleneck_x179 0.2719437166157979
 x180_v2_t0 obj 0.20605837222655227
 x180_v2_t0 one_v2 1.0
 x180_v2_t0 teammax_t0 1.0
 x180_v2_t0 teammin_t0 -1.0
 x180_v2_t0 slots_t0 -1.0
 x180_v2_t0 window_x180 1.0
 x180_v2_t0 bottleneck_x180 0.2719437166157979
 x181_v3_t0 obj 0.8053599496788414
 x181_v3_t0 one_v3 1.0
 x181_v3_t0 teammax_t0 1.0
 x181_v3_t0 teammin_t0 -1.0
 x181_v3_t0 slots_t0 -1.0
 x181_v3_t0 window_x181 1.0
 x181_v3_t0 bottleneck_x181 0.7262352831716877
 x182_v3_t0 obj 0.8080532249928576
 x182_v3_t0 one_v3 1.0
 x182_v3_t0 teammax_t0 1.0
 x182_v3_t0 teammin_t0 -1.0
 x182_v3_t0 slots_t0 -1.0
 x182_v3_t0 window_x182 1.0
 x182_v3_t0 bottleneck_x182 0.72654269617872
 x183_v3_t0 obj 0.8084509635011746
 x183_v3_t0 one_v3 1.0
 x183_v3_t0 teammax_t0 1.0
 x183_v3_t0 teammin_t0 -1.0
 x183_v3_t0 slots_t0 -1.0
 x183_v3_t0 window_x183 1.0
 x183_v3_t0 bottleneck_x183 0.7265077108315654
 x184_v3_t0 obj 0.8080532249928576
 x184_v3_t0 one_v3 1.0
 x184_v3_t0 teammax_t0 1.0
 x184_v3_t0 teammin_t0 -1.0
 x184_v3_t0 slots_t0 -1.0
 x184_v3_t0 window_x184 1.0
 x184_v3_t0 bottleneck_x184 0.72654269617872
 x185_v3_t0 obj 0.8080532249928576
 x185_v3_t0 one_v3 1.0
 x185_v3_t0 teammax_t0 1.0
 x185_v3_t0 teammin_t0 -1.0
 x185_v3_t0 slots_t0 -1.0
 x185_v3_t0 window_x185 1.0
 x185_v3_t0 bottleneck_x185 0.72654269617872
 x186_v4_t0 obj 0.30061122191982903
 x186_v4_t0 one_v4 1.0
 x186_v4_t0 teammax_t0 1.0
 x186_v4_t0 teammin_t0 -1.0
 x186_v4_t0 slots_t0 -1.0
 x186_v4_t0 window_x186 1.0
 x186_v4_t0 bottleneck_x186 0.6171180679187821
 x187_v4_t0 obj 0.304802325260715
 x187_v4_t0 one_v4 1.0
 x187_v4_t0 teammax_t0 1.0
 x187_v4_t0 teammin_t0 -1.0
 x187_v4_t0 slots_t0 -1.0
 x187_v4_t0 window_x187 1.0
 x187_v4_t0 bottleneck_x187 0.6166312645588546
 x188_v4_t0 obj 0.3301785956151268
 x188_v4_t0 one_v4 1.0
 x188_v4_t0 teammax_t0 1.0
 x188_v4_t0 teammin_t0 -1.0
 x188_v4_t0 slots_t0 -1.0
 x188_v4_t0 window_x188 1.0
 x188_v4_t0 bottleneck_x188 0.6012040626015872
 x189_v4_t0 obj 0.3024946210395053
 x189_v4_t0 one_v4 1.0
 x189_v4_t0 teammax_t0 1.0
 x189_v4_t0 teammin_t0 -1.0
 x189_v4_t0 slots_t0 -1.0
 x189_v4_t0 window_x189 1.0
 x189_v4_t0 bottleneck_x189 0.6215263222239705
 x190_v4_t0 obj 0.3343696989560128
 x190_v4_t0 one_v4 1.0
 x190_v4_t0 teammax_t0 1.0
 x190_v4_t0 teammin_t0 -1.0
 x190_v4_t0 slots_t0 -1.0
 x190_v4_t0 window_x190 1.0
 x190_v4_t0 bottleneck_x190 0.6007172592416596
 x191_v5_t0 obj 0.035615668612377756
 x191_v5_t0 one_v5 1.0
 x191_v5_t0 teammax_t0 1.0
 x191_v5_t0 teammin_t0 -1.0
 x191_v5_t0 slots_t0 -1.0
 x191_v5_t0 window_x191 1.0
 x191_v5_t0 bottleneck_x191 0.014653037153650433
 x192_v5_t0 obj 0.031238700933737228
 x192_v5_t0 one_v5 1.0
 x192_v5_t0 teammax_t0 1.0
 x192_v5_t0 teammin_t0 -1.0
 x192_v5_t0 slots_t0 -1.0
 x192_v5_t0 window_x192 1.0
 x192_v5_t0 bottleneck_x192 0.019527662258817705
 x193_v5_t0 obj 0.030512935072482344
 x193_v5_t0 one_v5 1.0
 x193_v5_t0 teammax_t0 1.0
 x193_v5_t0 teammin_t0 -1.0
 x193_v5_t0 slots_t0 -1.0
 x193_v5_t0 window_x193 1.0
 x193_v5_t0 bottleneck_x193 0.030236801823003943
 x194_v5_t0 obj 0.030990359498284527
 x194_v5_t0 one_v5 1.0
 x194_v5_t0 teammax_t0 1.0
 x194_v5_t0 teammin_t0 -1.0
 x194_v5_t0 slots_t0 -1.0
 x194_v5_t0 window_x194 1.0
 x194_v5_t0 bottleneck_x194 0.019527662258817705
 x195_v5_t0 obj 0.03737079413910508
 x195_v5_t0 one_v5 1.0
 x195_v5_t0 teammax_t0 1.0
 x195_v5_t0 teammin_t0 -1.0
 x195_v5_t0 slots_t0 -1.0
 x195_v5_t0 window_x195 1.0
 x195_v5_t0 bottleneck_x195 0.030236801823003943
 x196_v6_t0 obj 0.03865630321360394
 x196_v6_t0 one_v6 1.0
 x196_v6_t0 teammax_t0 1.0
 x196_v6_t0 teammin_t0 -1.0
 x196_v6_t0 slots_t0 -1.0
 x196_v6_t0 window_x196 1.0
 x196_v6_t0 bottleneck_x196 0.021244946975256286
 x197_v6_t0 obj 0.035336438442774835
 x197_v6_t0 one_v6 1.0
 x197_v6_t0 teammax_t0 1.0
 x197_v6_t0 teammin_t0 -1.0
 x197_v6_t0 slots_t0 -1.0
 x197_v6_t0 window_x197 1.0
 x197_v6_t0 bottleneck_x197 0.02366576830801539
 x198_v6_t0 obj 0.03362424438433734
 x198_v6_t0 one_v6 1.0
 x198_v6_t0 teammax_t0 1.0
 x198_v6_t0 teammin_t0 -1.0
 x198_v6_t0 slots_t0 -1.0
 x198_v6_t0 window_x198 1.0
 x198_v6_t0 bottleneck_x198 0.03742491198154998
 x199_v6_t0 obj 0.0350438190769701
 x199_v6_t0 one_v6 1.0
 x199_v6_t0 teammax_t0 1.0
 x199_v6_t0 teammin_t0 -1.0
 x199_v6_t0 slots_t0 -1.0
 x199_v6_t0 window_x199 1.0
 x199_v6_t0 bottleneck_x199 0.02366576830801539
 x200_v6_t0 obj 0.041704822509350176
 x200_v6_t0 one_v6 1.0
 x200_v6_t0 teammax_t0 1.0
 x200_v6_t0 teammin_t0 -1.0
 x200_v6_t0 slots_t0 -1.0
 x200_v6_t0 window_x200 1.0
 x200_v6_t0 bottleneck_x200 0.03742491198154998
 x201_v0_t1 obj 0.4028303520874246
 x201_v0_t1 one_v0 1.0
 x201_v0_t1 teammax_t1 1.0
 x201_v0_t1 teammin_t1 -1.0
 x201_v0_t1 slots_t1 -1.0
 x201_v0_t1 window_x201 1.0
 x201_v0_t1 bottleneck_x201 0.5749832576032093
 x202_v0_t1 obj 0.4028303520874246
 x202_v0_t1 one_v0 1.0
 x202_v0_t1 teammax_t1 1.0
 x202_v0_t1 teammin_t1 -1.0
 x202_v0_t1 slots_t1 -1.0
 x202_v0_t1 window_x202 1.0
 x202_v0_t1 bottleneck_x202 0.5749832576032093
 x203_v0_t1 obj 0.4028303520874246
 x203_v0_t1 one_v0 1.0
 x203_v0_t1 teammax_t1 1.0
 x203_v0_t1 teammin_t1 -1.0
 x203_v0_t1 slots_t1 -1.0
 x203_v0_t1 window_x203 1.0
 x203_v0_t1 bottleneck_x203 0.5749832576032093
 x204_v0_t1 obj 0.40271918035114207
 x204_v0_t1 one_v0 1.0
 x204_v0_t1 teammax_t1 1.0
 x204_v0_t1 teammin_t1 -1.0
 x204_v0_t1 slots_t1 -1.0
 x204_v0_t1 window_x204 1.0
 x204_v0_t1 bottleneck_x204 0.5765281375429576
 x205_v0_t1 obj 0.40271918035114207
 x205_v0_t1 one_v0 1.0
 x205_v0_t1 teammax_t1 1.0
 x205_v0_t1 teammin_t1 -1.0
 x205_v0_t1 slots_t1 -1.0
 x205_v0_t1 window_x205 1.0
 x205_v0_t1 bottleneck_x205 0.5765281375429576
 x206_v1_t1 obj 0.6199150954753023
 x206_v1_t1 one_v1 1.0
 x206_v1_t1 teammax_t1 1.0
 x206_v1_t1 teammin_t1 -1.0
 x206_v1_t1 slots_t1 -1.0
 x206_v1_t1 window_x206 1.0
 x206_v1_t1 bottleneck_x206 0.4876203074446265
 x207_v1_t1 obj 0.6194127055263772
 x207_v1_t1 one_v1 1.0
 x207_v1_t1 teammax_t1 1.0
 x207_v1_t1 teammin_t1 -1.0
 x207_v1_t1 slots_t1 -1.0
 x207_v1_t1 window_x207 1.0
 x207_v1_t1 bottleneck_x207 0.4882004934919881
 x208_v1_t1 obj 0.6199150954753023
 x208_v1_t1 one_v1 1.0
 x208_v1_t1 teammax_t1 1.0
 x208_v1_t1 teammin_t1 -1.0
 x208_v1_t1 slots_t1 -1.0
 x208_v1_t1 window_x208 1.0
 x208_v1_t1 bottleneck_x208 0.4876203074446265
 x209_v1_t1 obj 0.6194127055263772
 x209_v1_t1 one_v1 1.0
 x209_v1_t1 teammax_t1 1.0
 x209_v1_t1 teammin_t1 -1.0
 x209_v1_t1 slots_t1 -1.0
 x209_v1_t1 window_x209 1.0
 x209_v1_t1 bottleneck_x209 0.4882004934919881
 x210_v1_t1 obj 0.6199150954753023
 x210_v1_t1 one_v1 1.0
 x210_v1_t1 teammax_t1 1.0
 x210_v1_t1 teammin_t1 -1.0
 x210_v1_t1 slots_t1 -1.0
 x210_v1_t1 window_x210 1.0
 x210_v1_t1 bottleneck_x210 0.4876203074446265
 x211_v2_t1 obj 0.21297998410037755
 x211_v2_t1 one_v2 1.0
 x211_v2_t1 teammax_t1 1.0
 x211_v2_t1 teammin_t1 -1.0
 x211_v2_t1 slots_t1 -1.0
 x211_v2_t1 window_x211 1.0
 x211_v2_t1 bottleneck_x211 0.12487667154764749
 x212_v2_t1 obj 0.21297919462339043
 x212_v2_t1 one_v2 1.0
 x212_v2_t1 teammax_t1 1.0
 x212_v2_t1 teammin_t1 -1.0
 x212_v2_t1 slots_t1 -1.0
 x212_v2_t1 window_x212 1.0
 x212_v2_t1 bottleneck_x212 0.12487667105634193
 x213_v2_t1 obj 0.21802356323455507
 x213_v2_t1 one_v2 1.0
 x213_v2_t1 teammax_t1 1.0
 x213_v2_t1 teammin_t1 -1.0
 x213_v2_t1 slots_t1 -1.0
 x213_v2_t1 window_x213 1.0
 x213_v2_t1 bottleneck_x213 0.12487667154764749
 x214_v2_t1 obj 0.21802277375756796
 x214_v2_t1 one_v2 1.0
 x214_v2_t1 teammax_t1 1.0
 x214_v2_t1 teammin_t1 -1.0
 x214_v2_t1 slots_t1 -1.0
 x214_v2_t1 window_x214 1.0
 x214_v2_t1 bottleneck_x214 0.12487667105634193
 x215_v2_t1 obj 0.24237565157812338
 x215_v2_t1 one_v2 1.0
 x215_v2_t1 teammax_t1 1.0
 x215_v2_t1 teammin_t1 -1.0
 x215_v2_t1 slots_t1 -1.0
 x215_v2_t1 window_x215 1.0
 x215_v2_t1 bottleneck_x215 0.12487667154764749
 x216_v3_t1 obj 0.6904977437778259
 x216_v3_t1 one_v3 1.0
 x216_v3_t1 teammax_t1 1.0
 x216_v3_t1 teammin_t1 -1.0
 x216_v3_t1 slots_t1 -1.0
 x216_v3_t1 window_x216 1.0
 x216_v3_t1 bottleneck_x216 0.7006383247383448
 x217_v3_t1 obj 0.6904977437778259
 x217_v3_t1 one_v3 1.0
 x217_v3_t1 teammax_t1 1.0
 x217_v3_t1 teammin_t1 -1.0
 x217_v3_t1 slots_t1 -1.0
 x217_v3_t1 window_x217 1.0
 x217_v3_t1 bottleneck_x217 0.7006383247383448
 x218_v3_t1 obj 0.6904977437778259
 x218_v3_t1 one_v3 1.0
 x218_v3_t1 teammax_t1 1.0
 x218_v3_t1 teammin_t1 -1.0
 x218_v3_t1 slots_t1 -1.0
 x218_v3_t1 window_x218 1.0
 x218_v3_t1 bottleneck_x218 0.7006383247383448
 x219_v3_t1 obj 0.6920343681203319
 x219_v3_t1 one_v3 1.0
 x219_v3_t1 teammax_t1 1.0
 x219_v3_t1 teammin_t1 -1.0
 x219_v3_t1 slots_t1 -1.0
 x219_v3_t1 window_x219 1.0
 x219_v3_t1 bottleneck_x219 0.7014336388864036
 x220_v3_t1 obj 0.6920343681203319
 x220_v3_t1 one_v3 1.0
 x220_v3_t1 teammax_t1 1.0
 x220_v3_t1 teammin_t1 -1.0
 x220_v3_t1 slots_t1 -1.0
 x220_v3_t1 window_x220 1.0
 x220_v3_t1 bottleneck_x220 0.7014336388864036
 x221_v4_t1 obj 0.4129163393396868
 x221_v4_t1 one_v4 1.0
 x221_v4_t1 teammax_t1 1.0
 x221_v4_t1 teammin_t1 -1.0
 x221_v4_t1 slots_t1 -1.0
 x221_v4_t1 window_x221 1.0
 x221_v4_t1 bottleneck_x221 0.648731579767979
 x222_v4_t1 obj 0.4129163393396868
 x222_v4_t1 one_v4 1.0
 x222_v4_t1 teammax_t1 1.0
 x222_v4_t1 teammin_t1 -1.0
 x222_v4_t1 slots_t1 -1.0
 x222_v4_t1 window_x222 1.0
 x222_v4_t1 bottleneck_x222 0.648731579767979
 x223_v4_t1 obj 0.4129163393396868
 x223_v4_t1 one_v4 1.0
 x223_v4_t1 teammax_t1 1.0
 x223_v4_t1 teammin_t1 -1.0
 x223_v4_t1 slots_t1 -1.0
 x223_v4_t1 window_x223 1.0
 x223_v4_t1 bottleneck_x223 0.648731579767979
 x224_v4_t1 obj 0.4171074426805728
 x224_v4_t1 one_v4 1.0
 x224_v4_t1 teammax_t1 1.0
 x224_v4_t1 teammin_t1 -1.0
 x224_v4_t1 slots_t1 -1.0
 x224_v4_t1 window_x224 1.0
 x224_v4_t1 bottleneck_x224 0.6482447764080516
 x225_v4_t1 obj 0.41180078773888723
 x225_v4_t1 one_v4 1.0
 x225_v4_t1 teammax_t1 1.0
 x225_v4_t1 teammin_t1 -1.0
 x225_v4_t1 slots_t1 -1.0
 x225_v4_t1 window_x225 1.0
 x225_v4_t1 bottleneck_x225 0.647993093763124
 x226_v5_t1 obj 0.29319001095795505
 x226_v5_t1 one_v5 1.0
 x226_v5_t1 teammax_t1 1.0
 x226_v5_t1 teammin_t1 -1.0
 x226_v5_t1 slots_t1 -1.0
 x226_v5_t1 window_x226 1.0
 x226_v5_t1 bottleneck_x226 0.411378596090134
 x227_v5_t1 obj 0.2929820743294602
 x227_v5_t1 one_v5 1.0
 x227_v5_t1 teammax_t1 1.0
 x227_v5_t1 teammin_t1 -1.0
 x227_v5_t1 slots_t1 -1.0
 x227_v5_t1 window_x227 1.0
 x227_v5_t1 bottleneck_x227 0.4112913695784359
 x228_v5_t1 obj 0.29303224494591257
 x228_v5_t1 one_v5 1.0
 x228_v5_t1 teammax_t1 1.0
 x228_v5_t1 teammin_t1 -1.0
 x228_v5_t1 slots_t1 -1.0
 x228_v5_t1 window_x228 1.0
 x228_v5_t1 bottleneck_x228 0.4112913695784359
 x229_v5_t1 obj 0.2934136715651891
 x229_v5_t1 one_v5 1.0
 x229_v5_t1 teammax_t1 1.0
 x229_v5_t1 teammin_t1 -1.0
 x229_v5_t1 slots_t1 -1.0
 x229_v5_t1 window_x229 1.0
 x229_v5_t1 bottleneck_x229 0.411378596090134
 x230_v5_t1 obj 0.29346384218164145
 x230_v5_t1 one_v5 1.0
 x230_v5_t1 teammax_t1 1.0
 x230_v5_t1 teammin_t1 -1.0
 x230_v5_t1 slots_t1 -1.0
 x230_v5_t1 window_x230 1.0
 x230_v5_t1 bottleneck_x230 0.411378596090134
 x231_v6_t1 obj 0.3416320775224652
 x231_v6_t1 one_v6 1.0
 x231_v6_t1 teammax_t1 1.0
 x231_v6_t1 teammin_t1 -1.0
 x231_v6_t1 slots_t1 -1.0
 x231_v6_t1 window_x231 1.0
 x231_v6_t1 bottleneck_x231 0.5257641122483264
 x232_v6_t1 obj 0.34138706692144805
 x232_v6_t1 one_v6 1.0
 x232_v6_t1 teammax_t1 1.0
 x232_v6_t1 teammin_t1 -1.0
 x232_v6_t1 slots_t1 -1.0
 x232_v6_t1 window_x232 1.0
 x232_v6_t1 bottleneck_x232 0.5256523148882625
 x233_v6_t1 obj 0.34144618268657023
 x233_v6_t1 one_v6 1.0
 x233_v6_t1 teammax_t1 1.0
 x233_v6_t1 teammin_t1 -1.0
 x233_v6_t1 slots_t1 -1.0
 x233_v6_t1 window_x233 1.0
 x233_v6_t1 bottleneck_x233 0.5256523148882625
 x234_v6_t1 obj 0.34189561560230686
 x234_v6_t1 one_v6 1.0
 x234_v6_t1 teammax_t1 1.0
 x234_v6_t1 teammin_t1 -1.0
 x234_v6_t1 slots_t1 -1.0
 x234_v6_t1 window_x234 1.0
 x234_v6_t1 bottleneck_x234 0.5257641122483264
 x235_v6_t1 obj 0.341954731367429
 x235_v6_t1 one_v6 1.0
 x235_v6_t1 teammax_t1 1.0
 x235_v6_t1 teammin_t1 -1.0
 x235_v6_t1 slots_t1 -1.0
 x235_v6_t1 window_x235 1.0
 x235_v6_t1 bottleneck_x235 0.5257641122483264
 x236_v0_t2 obj 0.021770148600834816
 x236_v0_t2 one_v0 1.0
 x236_v0_t2 teammax_t2 1.0
 x236_v0_t2 teammin_t2 -1.0
 x236_v0_t2 slots_t2 -1.0
 x236_v0_t2 window_x236 1.0
 x236_v0_t2 bottleneck_x236 0.06207996954219696
 x237_v0_t2 obj 0.02236493855149192
 x237_v0_t2 one_v0 1.0
 x237_v0_t2 teammax_t2 1.0
 x237_v0_t2 teammin_t2 -1.0
 x237_v0_t2 slots_t2 -1.0
 x237_v0_t2 window_x237 1.0
 x237_v0_t2 bottleneck_x237 0.061639522458137225
 x238_v0_t2 obj 0.018979471549574942
 x238_v0_t2 one_v0 1.0
 x238_v0_t2 teammax_t2 1.0
 x238_v0_t2 teammin_t2 -1.0
 x238_v0_t2 slots_t2 -1.0
 x238_v0_t2 window_x238 1.0
 x238_v0_t2 bottleneck_x238 0.07805636622320423
 x239_v0_t2 obj 0.018868299813292386
 x239_v0_t2 one_v0 1.0
 x239_v0_t2 teammax_t2 1.0
 x239_v0_t2 teammin_t2 -1.0
 x239_v0_t2 slots_t2 -1.0
 x239_v0_t2 window_x239 1.0
 x239_v0_t2 bottleneck_x239 0.07960124616295247
 x240_v0_t2 obj 0.016588792787598214
 x240_v0_t2 one_v0 1.0
 x240_v0_t2 teammax_t2 1.0
 x240_v0_t2 teammin_t2 -1.0
 x240_v0_t2 slots_t2 -1.0
 x240_v0_t2 window_x240 1.0
 x240_v0_t2 bottleneck_x240 0.06357741430633222
 x241_v1_t2 obj 0.8502352820825535
 x241_v1_t2 one_v1 1.0
 x241_v1_t2 teammax_t2 1.0
 x241_v1_t2 teammin_t2 -1.0
 x241_v1_t2 slots_t2 -1.0
 x241_v1_t2 window_x241 1.0
 x241_v1_t2 bottleneck_x241 0.4681617001474714
 x242_v1_t2 obj 0.8466788809369188
 x242_v1_t2 one_v1 1.0
 x242_v1_t2 teammax_t2 1.0
 x242_v1_t2 teammin_t2 -1.0
 x242_v1_t2 slots_t2 -1.0
 x242_v1_t2 window_x242 1.0
 x242_v1_t2 bottleneck_x242 0.49017013297598133
 x243_v1_t2 obj 0.8438851993941507
 x243_v1_t2 one_v1 1.0
 x243_v1_t2 teammax_t2 1.0
 x243_v1_t2 teammin_t2 -1.0
 x243_v1_t2 slots_t2 -1.0
 x243_v1_t2 window_x243 1.0
 x243_v1_t2 bottleneck_x243 0.4700426368633974
 x244_v1_t2 obj 0.8475187668377772
 x244_v1_t2 one_v1 1.0
 x244_v1_t2 teammax_t2 1.0
 x244_v1_t2 teammin_t2 -1.0
 x244_v1_t2 slots_t2 -1.0
 x244_v1_t2 window_x244 1.0
 x244_v1_t2 bottleneck_x244 0.5057578800398843
 x245_v1_t2 obj 0.8447901449899864
 x245_v1_t2 one_v1 1.0
 x245_v1_t2 teammax_t2 1.0
 x245_v1_t2 teammin_t2 -1.0
 x245_v1_t2 slots_t2 -1.0
 x245_v1_t2 window_x245 1.0
 x245_v1_t2 bottleneck_x245 0.4908933031378126
 x246_v2_t2 obj 0.5473304528842685
 x246_v2_t2 one_v2 1.0
 x246_v2_t2 teammax_t2 1.0
 x246_v2_t2 teammin_t2 -1.0
 x246_v2_t2 slots_t2 -1.0
 x246_v2_t2 window_x246 1.0
 x246_v2_t2 bottleneck_x246 0.7307523110742887
 x247_v2_t2 obj 0.547665816952309
 x247_v2_t2 one_v2 1.0
 x247_v2_t2 teammax_t2 1.0
 x247_v2_t2 teammin_t2 -1.0
 x247_v2_t2 slots_t2 -1.0
 x247_v2_t2 window_x247 1.0
 x247_v2_t2 bottleneck_x247 0.7336795760606593
 x248_v2_t2 obj 0.5482804609888502
 x248_v2_t2 one_v2 1.0
 x248_v2_t2 teammax_t2 1.0
 x248_v2_t2 teammin_t2 -1.0
 x248_v2_t2 slots_t2 -1.0
 x248_v2_t2 window_x248 1.0
 x248_v2_t2 bottleneck_x248 0.734390797654638
 x249_v2_t2 obj 0.5493765948145407
 x249_v2_t2 one_v2 1.0
 x249_v2_t2 teammax_t2 1.0
 x249_v2_t2 teammin_t2 -1.0
 x249_v2_t2 slots_t2 -1.0
 x249_v2_t2 window_x249 1.0
 x249_v2_t2 bottleneck_x249 0.7363163427658538
 x250_v2_t2 obj 0.5465748399167525
 x250_v2_t2 one_v2 1.0
 x250_v2_t2 teammax_t2 1.0
 x250_v2_t2 teammin_t2 -1.0
 x250_v2_t2 slots_t2 -1.0
 x250_v2_t2 window_x250 1.0
 x250_v2_t2 bottleneck_x250 0.7311631431242249
 x251_v3_t2 obj 0.13240826974570996
 x251_v3_t2 one_v3 1.0
 x251_v3_t2 teammax_t2 1.0
 x251_v3_t2 teammin_t2 -1.0
 x251_v3_t2 slots_t2 -1.0
 x251_v3_t2 window_x251 1.0
 x251_v3_t2 bottleneck_x251 0.39254234136978744
 x252_v3_t2 obj 0.9214844961523978
 x252_v3_t2 one_v3 1.0
 x252_v3_t2 teammax_t2 1.0
 x252_v3_t2 teammin_t2 -1.0
 x252_v3_t2 slots_t2 -1.0
 x252_v3_t2 window_x252 1.0
 x252_v3_t2 bottleneck_x252 0.5851158395168148
 x253_v3_t2 obj 0.9176389567022398
 x253_v3_t2 one_v3 1.0
 x253_v3_t2 teammax_t2 1.0
 x253_v3_t2 teammin_t2 -1.0
 x253_v3_t2 slots_t2 -1.0
 x253_v3_t2 window_x253 1.0
 x253_v3_t2 bottleneck_x253 0.6101809991270623
 x254_v3_t2 obj 0.914618146578759
 x254_v3_t2 one_v3 1.0
 x254_v3_t2 teammax_t2 1.0
 x254_v3_t2 teammin_t2 -1.0
 x254_v3_t2 slots_t2 -1.0
 x254_v3_t2 window_x254 1.0
 x254_v3_t2 bottleneck_x254 0.5872580174432861
 x255_v3_t2 obj 0.918547126009672
 x255_v3_t2 one_v3 1.0
 x255_v3_t2 teammax_t2 1.0
 x255_v3_t2 teammin_t2 -1.0
 x255_v3_t2 slots_t2 -1.0
 x255_v3_t2 window_x255 1.0
 x255_v3_t2 bottleneck_x255 0.6279337110609517
 x256_v4_t2 obj 0.03222511254688403
 x256_v4_t2 one_v4 1.0
 x256_v4_t2 teammax_t2 1.0
 x256_v4_t2 teammin_t2 -1.0
 x256_v4_t2 slots_t2 -1.0
 x256_v4_t2 window_x256 1.0
 x256_v4_t2 bottleneck_x256 0.14527754013956468
 x257_v4_t2 obj 0.03238380845816315
 x257_v4_t2 one_v4 1.0
 x257_v4_t2 teammax_t2 1.0
 x257_v4_t2 teammin_t2 -1.0
 x257_v4_t2 slots_t2 -1.0
 x257_v4_t2 window_x257 1.0
 x257_v4_t2 bottleneck_x257 0.14563586723367974
 x258_v4_t2 obj 0.033718196747750256
 x258_v4_t2 one_v4 1.0
 x258_v4_t2 teammax_t2 1.0
 x258_v4_t2 teammin_t2 -1.0
 x258_v4_t2 slots_t2 -1.0
 x258_v4_t2 window_x258 1.0
 x258_v4_t2 bottleneck_x258 0.151804688387974
 x259_v4_t2 obj 0.029517133595318202
 x259_v4_t2 one_v4 1.0
 x259_v4_t2 teammax_t2 1.0
 x259_v4_t2 teammin_t2 -1.0
 x259_v4_t2 slots_t2 -1.0
 x259_v4_t2 window_x259 1.0
 x259_v4_t2 bottleneck_x259 0.16315714385443528
 x260_v4_t2 obj 0.036638754615793016
 x260_v4_t2 one_v4 1.0
 x260_v4_t2 teammax_t2 1.0
 x260_v4_t2 teammin_t2 -1.0
 x260_v4_t2 slots_t2 -1.0
 x260_v4_t2 window_x260 1.0
 x260_v4_t2 bottleneck_x260 0.15977941907440943
 x261_v5_t2 obj 0.29082781587537204
 x261_v5_t2 one_v5 1.0
 x261_v5_t2 teammax_t2 1.0
 x261_v5_t2 teammin_t2 -1.0
 x261_v5_t2 slots_t2 -1.0
 x261_v5_t2 window_x261 1.0
 x261_v5_t2 bottleneck_x261 0.5324443863285704
 x262_v5_t2 obj 0.2899827224248604
 x262_v5_t2 one_v5 1.0
 x262_v5_t2 teammax_t2 1.0
 x262_v5_t2 teammin_t2 -1.0
 x262_v5_t2 slots_t2 -1.0
 x262_v5_t2 window_x262 1.0
 x262_v5_t2 bottleneck_x262 0.5329274525850887
 x263_v5_t2 obj 0.2913104695631446
 x263_v5_t2 one_v5 1.0
 x263_v5_t2 teammax_t2 1.0
 x263_v5_t2 teammin_t2 -1.0
 x263_v5_t2 slots_t2 -1.0
 x263_v5_t2 window_x263 1.0
 x263_v5_t2 bottleneck_x263 0.5470875158162499
 x264_v5_t2 obj 0.29335494887068786
 x264_v5_t2 one_v5 1.0
 x264_v5_t2 teammax_t2 1.0
 x264_v5_t2 teammin_t2 -1.0
 x264_v5_t2 slots_t2 -1.0
 x264_v5_t2 window_x264 1.0
 x264_v5_t2 bottleneck_x264 0.5520770783814634
 x265_v5_t2 obj 0.2896578256095787
 x265_v5_t2 one_v5 1.0
 x265_v5_t2 teammax_t2 1.0
 x265_v5_t2 teammin_t2 -1.0
 x265_v5_t2 slots_t2 -1.0
 x265_v5_t2 window_x265 1.0
 x265_v5_t2 bottleneck_x265 0.5477391636543836
 x266_v6_t2 obj 0.34927724729241005
 x266_v6_t2 one_v6 1.0
 x266_v6_t2 teammax_t2 1.0
 x266_v6_t2 teammin_t2 -1.0
 x266_v6_t2 slots_t2 -1.0
 x266_v6_t2 window_x266 1.0
 x266_v6_t2 bottleneck_x266 0.6915313294520516
 x267_v6_t2 obj 0.3482814782654506
 x267_v6_t2 one_v6 1.0
 x267_v6_t2 teammax_t2 1.0
 x267_v6_t2 teammin_t2 -1.0
 x267_v6_t2 slots_t2 -1.0
 x267_v6_t2 window_x267 1.0
 x267_v6_t2 bottleneck_x267 0.692150470710406
 x268_v6_t2 obj 0.3498459555136615
 x268_v6_t2 one_v6 1.0
 x268_v6_t2 teammax_t2 1.0
 x268_v6_t2 teammin_t2 -1.0
 x268_v6_t2 slots_t2 -1.0
 x268_v6_t2 window_x268 1.0
 x268_v6_t2 bottleneck_x268 0.7102992841475284
 x269_v6_t2 obj 0.348967562847966
 x269_v6_t2 one_v6 1.0
 x269_v6_t2 teammax_t2 1.0
 x269_v6_t2 teammin_t2 -1.0
 x269_v6_t2 slots_t2 -1.0
 x269_v6_t2 window_x269 1.0
 x269_v6_t2 bottleneck_x269 0.7058742343068201
 x270_v6_t2 obj 0.3478986541110102
 x270_v6_t2 one_v6 1.0
 x270_v6_t2 teammax_t2 1.0
 x270_v6_t2 teammin_t2 -1.0
 x270_v6_t2 slots_t2 -1.0
 x270_v6_t2 window_x270 1.0
 x270_v6_t2 bottleneck_x270 0.7111344947569672
 y0 obj -5.0
 y0 teammax_t0 -7.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -7.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.5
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
 tot_t0_0 window_x195 -1.0
 tot_t0_0 window_x196 -1.0
 tot_t0_0 window_x197 -1.0
 tot_t0_0 window_x198 -1.0
 tot_t0_0 window_x199 -1.0
 tot_t0_0 window_x200 -1.0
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
 tot_t1_0 window_x230 -1.0
 tot_t1_0 window_x231 -1.0
 tot_t1_0 window_x232 -1.0
 tot_t1_0 window_x233 -1.0
 tot_t1_0 window_x234 -1.0
 tot_t1_0 window_x235 -1.0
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
 tot_t2_0 window_x265 -1.0
 tot_t2_0 window_x266 -1.0
 tot_t2_0 window_x267 -1.0
 tot_t2_0 window_x268 -1.0
 tot_t2_0 window_x269 -1.0
 tot_t2_0 window_x270 -1.0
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
 BV bnd x7_v0_t0
 BV bnd x8_v0_t0
 BV bnd x9_v0_t0
 BV bnd x10_v0_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v1_t0
 BV bnd x15_v1_t0
 BV bnd x16_v1_t0
 BV bnd x17_v1_t0
 BV bnd x18_v1_t0
 BV bnd x19_v1_t0
 BV bnd x20_v1_t0
 BV bnd x21_v1_t0
 BV bnd x22_v1_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v2_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v4_t0
 BV bnd x41_v4_t0
 BV bnd x42_v4_t0
 BV bnd x43_v4_t0
 BV bnd x44_v4_t0
 BV bnd x45_v4_t0
 BV bnd x46_v4_t0
 BV bnd x47_v4_t0
 BV bnd x48_v5_t0
 BV bnd x49_v5_t0
 BV bnd x50_v5_t0
 BV bnd x51_v5_t0
 BV bnd x52_v5_t0
 BV bnd x53_v5_t0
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
 BV bnd x68_v0_t1
 BV bnd x69_v1_t1
 BV bnd x70_v1_t1
 BV bnd x71_v1_t1
 BV bnd x72_v1_t1
 BV bnd x73_v1_t1
 BV bnd x74_v1_t1
 BV bnd x75_v1_t1
 BV bnd x76_v1_t1
 BV bnd x77_v2_t1
 BV bnd x78_v2_t1
 BV bnd x79_v2_t1
 BV bnd x80_v2_t1
 BV bnd x81_v3_t1
 BV bnd x82_v3_t1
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
 BV bnd x97_v4_t1
 BV bnd x98_v4_t1
 BV bnd x99_v5_t1
 BV bnd x100_v5_t1
 BV bnd x101_v5_t1
 BV bnd x102_v5_t1
 BV bnd x103_v5_t1
 BV bnd x104_v5_t1
 BV bnd x105_v5_t1
 BV bnd x106_v5_t1
 BV bnd x107_v6_t1
 BV bnd x108_v6_t1
 BV bnd x109_v6_t1
 BV bnd x110_v6_t1
 BV bnd x111_v6_t1
 BV bnd x112_v6_t1
 BV bnd x113_v6_t1
 BV bnd x114_v0_t2
 BV bnd x115_v0_t2
 BV bnd x116_v0_t2
 BV bnd x117_v0_t2
 BV bnd x118_v0_t2
 BV bnd x119_v0_t2
 BV bnd x120_v0_t2
 BV bnd x121_v0_t2
 BV bnd x122_v1_t2
 BV bnd x123_v1_t2
 BV bnd x124_v1_t2
 BV bnd x125_v1_t2
 BV bnd x126_v1_t2
 BV bnd x127_v1_t2
 BV bnd x128_v1_t2
 BV bnd x129_v1_t2
 BV bnd x130_v1_t2
 BV bnd x131_v1_t2
 BV bnd x132_v2_t2
 BV bnd x133_v2_t2
 BV bnd x134_v2_t2
 BV bnd x135_v2_t2
 BV bnd x136_v2_t2
 BV bnd x137_v3_t2
 BV bnd x138_v3_t2
 BV bnd x139_v3_t2
 BV bnd x140_v3_t2
 BV bnd x141_v3_t2
 BV bnd x142_v3_t2
 BV bnd x143_v3_t2
 BV bnd x144_v3_t2
 BV bnd x145_v4_t2
 BV bnd x146_v4_t2
 BV bnd x147_v4_t2
 BV bnd x148_v4_t2
 BV bnd x149_v4_t2
 BV bnd x150_v4_t2
 BV bnd x151_v4_t2
 BV bnd x152_v5_t2
 BV bnd x153_v5_t2
 BV bnd x154_v5_t2
 BV bnd x155_v5_t2
 BV bnd x156_v5_t2
 BV bnd x157_v5_t2
 BV bnd x158_v5_t2
 BV bnd x159_v5_t2
 BV bnd x160_v6_t2
 BV bnd x161_v6_t2
 BV bnd x162_v6_t2
 BV bnd x163_v6_t2
 BV bnd x164_v6_t2
 BV bnd x165_v6_t2
 BV bnd x166_v0_t0
 BV bnd x167_v0_t0
 BV bnd x168_v0_t0
 BV bnd x169_v0_t0
 BV bnd x170_v0_t0
 BV bnd x171_v1_t0
 BV bnd x172_v1_t0
 BV bnd x173_v1_t0
 BV bnd x174_v1_t0
 BV bnd x175_v1_t0
 BV bnd x176_v2_t0
 BV bnd x177_v2_t0
 BV bnd x178_v2_t0
 BV bnd x179_v2_t0
 BV bnd x180_v2_t0
 BV bnd x181_v3_t0
 BV bnd x182_v3_t0
 BV bnd x183_v3_t0
 BV bnd x184_v3_t0
 BV bnd x185_v3_t0
 BV bnd x186_v4_t0
 BV bnd x187_v4_t0
 BV bnd x188_v4_t0
 BV bnd x189_v4_t0
 BV bnd x190_v4_t0
 BV bnd x191_v5_t0
 BV bnd x192_v5_t0
 BV bnd x193_v5_t0
 BV bnd x194_v5_t0
 BV bnd x195_v5_t0
 BV bnd x196_v6_t0
 BV bnd x197_v6_t0
 BV bnd x198_v6_t0
 BV bnd x199_v6_t0
 BV bnd x200_v6_t0
 BV bnd x201_v0_t1
 BV bnd x202_v0_t1
 BV bnd x203_v0_t1
 BV bnd x204_v0_t1
 BV bnd x205_v0_t1
 BV bnd x206_v1_t1
 BV bnd x207_v1_t1
 BV bnd x208_v1_t1
 BV bnd x209_v1_t1
 BV bnd x210_v1_t1
 BV bnd x211_v2_t1
 BV bnd x212_v2_t1
 BV bnd x213_v2_t1
 BV bnd x214_v2_t1
 BV bnd x215_v2_t1
 BV bnd x216_v3_t1
 BV bnd x217_v3_t1
 BV bnd x218_v3_t1
 BV bnd x219_v3_t1
 BV bnd x220_v3_t1
 BV bnd x221_v4_t1
 BV bnd x222_v4_t1
 BV bnd x223_v4_t1
 BV bnd x224_v4_t1
 BV bnd x225_v4_t1
 BV bnd x226_v5_t1
 BV bnd x227_v5_t1
 BV bnd x228_v5_t1
 BV bnd x229_v5_t1
 BV bnd x230_v5_t1
 BV bnd x231_v6_t1
 BV bnd x232_v6_t1
 BV bnd x233_v6_t1
 BV bnd x234_v6_t1
 BV bnd x235_v6_t1
 BV bnd x236_v0_t2
 BV bnd x237_v0_t2
 BV bnd x238_v0_t2
 BV bnd x239_v0_t2
 BV bnd x240_v0_t2
 BV bnd x241_v1_t2
 BV bnd x242_v1_t2
 BV bnd x243_v1_t2
 BV bnd x244_v1_t2
 BV bnd x245_v1_t2
 BV bnd x246_v2_t2
 BV bnd x247_v2_t2
 BV bnd x248_v2_t2
 BV bnd x249_v2_t2
 BV bnd x250_v2_t2
 BV bnd x251_v3_t2
 BV bnd x252_v3_t2
 BV bnd x253_v3_t2
 BV bnd x254_v3_t2
 BV bnd x255_v3_t2
 BV bnd x256_v4_t2
 BV bnd x257_v4_t2
 BV bnd x258_v4_t2
 BV bnd x259_v4_t2
 BV bnd x260_v4_t2
 BV bnd x261_v5_t2
 BV bnd x262_v5_t2
 BV bnd x263_v5_t2
 BV bnd x264_v5_t2
 BV bnd x265_v5_t2
 BV bnd x266_v6_t2
 BV bnd x267_v6_t2
 BV bnd x268_v6_t2
 BV bnd x269_v6_t2
 BV bnd x270_v6_t2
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
