NAME teams-46-minmax-arrival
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
 L window_x236
 L window_x237
 L window_x238
 L window_x239
 L window_x240
 L window_x241
 L window_x242
 L window_x243
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x300
 L window_x301
 L window_x302
 L window_x303
 L window_x304
 L window_x305
 L window_x306
 L window_x307
 L window_x308
 L window_x309
 L window_x310
 L window_x311
 L window_x312
 L window_x313
 L window_x314
 L window_x315
 L window_x316
 L window_x317
 L window_x318
 L window_x319
 L window_x320
 L window_x321
 L window_x322
 L window_x323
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
 L bottleneck_x300
 L bottleneck_x301
 L bottleneck_x302
 L bottleneck_x303
 L bottleneck_x304
 L bottleneck_x305
 L bottleneck_x306
 L bottleneck_x307
 L bottleneck_x308
 L bottleneck_x309
 L bottleneck_x310
 L bottleneck_x311
 L bottleneck_x312
 L bottleneck_x313
 L bottleneck_x314
 L bottleneck_x315
 L bottleneck_x316
 L bottleneck_x317
 L bottleneck_x318
 L bottleneck_x319
 L bottleneck_x320
 L bottleneck_x321
 L bottleneck_x322
 L bottleneck_x323
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.20966215116902426
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.5889783761010814
 x1_v0_t0 obj 0.20966215116902426
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5889783761010814
 x2_v0_t0 obj 0.20966215116902426
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5889783761010814
 x3_v0_t0 obj 0.20966215116902426
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5889783761010814
 x4_v0_t0 obj 0.20966215116902426
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.5889783761010814
 x5_v0_t0 obj 0.20966215116902426
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.5889783761010814
 x6_v0_t0 obj 0.20966215116902426
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.5889783761010814
 x7_v0_t0 obj 0.24176321287448133
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.6663749288380397
 x8_v1_t0 obj 0.6159740862445321
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.5100330679845024
 x9_v1_t0 obj 0.6186000986895919
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.5100070750154432
 x10_v1_t0 obj 0.6043801085576964
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5101344118240783
 x11_v1_t0 obj 0.617572842436587
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.5100120263040694
 x12_v1_t0 obj 0.6130517669444309
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.5100508899005533
 x13_v1_t0 obj 0.6050201679344055
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.5099062047056812
 x14_v1_t0 obj 0.6856744732398874
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.509450691823409
 x15_v1_t0 obj 0.614526862053654
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.5100524384912787
 x16_v1_t0 obj 0.6066748042601455
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.5101231886821839
 x17_v2_t0 obj 0.2946376768915344
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.7013595863521122
 x18_v2_t0 obj 0.574387987023198
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.6967657764181518
 x19_v2_t0 obj 0.2946376768915344
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.7013595863521122
 x20_v2_t0 obj 0.2946376768915344
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.7013595863521122
 x21_v2_t0 obj 0.2946376768915344
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.7013595863521122
 x22_v2_t0 obj 0.7020311996292145
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.6975726934054872
 x23_v2_t0 obj 0.2946376768915344
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.7013595863521122
 x24_v2_t0 obj 0.2946376768915344
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.7013595863521122
 x25_v2_t0 obj 0.2946376768915344
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.7013595863521122
 x26_v3_t0 obj 0.9870770515757858
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.6742880533558592
 x27_v3_t0 obj 0.9829416299084376
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.674322586535535
 x28_v3_t0 obj 0.1984241447797623
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.7029630412259413
 x29_v3_t0 obj 0.9508435459978841
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.6745701552506627
 x30_v3_t0 obj 0.9508404749710422
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.6745674126445855
 x31_v3_t0 obj 0.9561087714183892
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.6745264000987061
 x32_v3_t0 obj 0.954013357239476
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.6745411015558823
 x33_v3_t0 obj 0.7910837659477156
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.675998677563216
 x34_v4_t0 obj 0.2558671815017773
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.6449710513441471
 x35_v4_t0 obj 0.25833236774983837
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.6448741228833237
 x36_v4_t0 obj 0.25734593167611636
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.6449084063257569
 x37_v4_t0 obj 0.25772964286727584
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.644899140737479
 x38_v4_t0 obj 0.2526265764694355
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.6451133472498276
 x39_v4_t0 obj 0.2606419365763413
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.6447867610807748
 x40_v5_t0 obj 0.3336184927141742
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.8361786875810643
 x41_v5_t0 obj 0.3336184927141742
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x41_v5_t0 bottleneck_x41 0.8361786875810643
 x42_v5_t0 obj 0.3336184927141742
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x42_v5_t0 bottleneck_x42 0.8361786875810643
 x43_v5_t0 obj 0.3336184927141742
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x43_v5_t0 bottleneck_x43 0.8361786875810643
 x44_v5_t0 obj 0.3336184927141742
 x44_v5_t0 one_v5 1.0
 x44_v5_t0 teammax_t0 1.0
 x44_v5_t0 teammin_t0 -1.0
 x44_v5_t0 slots_t0 -1.0
 x44_v5_t0 window_x44 1.0
 x44_v5_t0 bottleneck_x44 0.8361786875810643
 x45_v5_t0 obj 0.3336184927141742
 x45_v5_t0 one_v5 1.0
 x45_v5_t0 teammax_t0 1.0
 x45_v5_t0 teammin_t0 -1.0
 x45_v5_t0 slots_t0 -1.0
 x45_v5_t0 window_x45 1.0
 x45_v5_t0 bottleneck_x45 0.8361786875810643
 x46_v5_t0 obj 0.3336184927141742
 x46_v5_t0 one_v5 1.0
 x46_v5_t0 teammax_t0 1.0
 x46_v5_t0 teammin_t0 -1.0
 x46_v5_t0 slots_t0 -1.0
 x46_v5_t0 window_x46 1.0
 x46_v5_t0 bottleneck_x46 0.8361786875810643
 x47_v6_t0 obj 0.29173836282400833
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x47_v6_t0 bottleneck_x47 0.6046590260548006
 x48_v6_t0 obj 0.29173836282400833
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x48_v6_t0 bottleneck_x48 0.6046590260548006
 x49_v6_t0 obj 0.29173836282400833
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x49_v6_t0 bottleneck_x49 0.6046590260548006
 x50_v6_t0 obj 0.29173836282400833
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x50_v6_t0 bottleneck_x50 0.6046590260548006
 x51_v6_t0 obj 0.29173836282400833
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x51_v6_t0 bottleneck_x51 0.6046590260548006
 x52_v6_t0 obj 0.29173836282400833
 x52_v6_t0 one_v6 1.0
 x52_v6_t0 teammax_t0 1.0
 x52_v6_t0 teammin_t0 -1.0
 x52_v6_t0 slots_t0 -1.0
 x52_v6_t0 window_x52 1.0
 x52_v6_t0 bottleneck_x52 0.6046590260548006
 x53_v6_t0 obj 0.29173836282400833
 x53_v6_t0 one_v6 1.0
 x53_v6_t0 teammax_t0 1.0
 x53_v6_t0 teammin_t0 -1.0
 x53_v6_t0 slots_t0 -1.0
 x53_v6_t0 window_x53 1.0
 x53_v6_t0 bottleneck_x53 0.6046590260548006
 x54_v6_t0 obj 0.29173836282400833
 x54_v6_t0 one_v6 1.0
 x54_v6_t0 teammax_t0 1.0
 x54_v6_t0 teammin_t0 -1.0
 x54_v6_t0 slots_t0 -1.0
 x54_v6_t0 window_x54 1.0
 x54_v6_t0 bottleneck_x54 0.6046590260548006
 x55_v7_t0 obj 0.157169867738652
 x55_v7_t0 one_v7 1.0
 x55_v7_t0 teammax_t0 1.0
 x55_v7_t0 teammin_t0 -1.0
 x55_v7_t0 slots_t0 -1.0
 x55_v7_t0 window_x55 1.0
 x55_v7_t0 bottleneck_x55 0.301521390313959
 x56_v7_t0 obj 0.157169867738652
 x56_v7_t0 one_v7 1.0
 x56_v7_t0 teammax_t0 1.0
 x56_v7_t0 teammin_t0 -1.0
 x56_v7_t0 slots_t0 -1.0
 x56_v7_t0 window_x56 1.0
 x56_v7_t0 bottleneck_x56 0.301521390313959
 x57_v7_t0 obj 0.157169867738652
 x57_v7_t0 one_v7 1.0
 x57_v7_t0 teammax_t0 1.0
 x57_v7_t0 teammin_t0 -1.0
 x57_v7_t0 slots_t0 -1.0
 x57_v7_t0 window_x57 1.0
 x57_v7_t0 bottleneck_x57 0.301521390313959
 x58_v7_t0 obj 0.157169867738652
 x58_v7_t0 one_v7 1.0
 x58_v7_t0 teammax_t0 1.0
 x58_v7_t0 teammin_t0 -1.0
 x58_v7_t0 slots_t0 -1.0
 x58_v7_t0 window_x58 1.0
 x58_v7_t0 bottleneck_x58 0.301521390313959
 x59_v7_t0 obj 0.157169867738652
 x59_v7_t0 one_v7 1.0
 x59_v7_t0 teammax_t0 1.0
 x59_v7_t0 teammin_t0 -1.0
 x59_v7_t0 slots_t0 -1.0
 x59_v7_t0 window_x59 1.0
 x59_v7_t0 bottleneck_x59 0.301521390313959
 x60_v7_t0 obj 0.157169867738652
 x60_v7_t0 one_v7 1.0
 x60_v7_t0 teammax_t0 1.0
 x60_v7_t0 teammin_t0 -1.0
 x60_v7_t0 slots_t0 -1.0
 x60_v7_t0 window_x60 1.0
 x60_v7_t0 bottleneck_x60 0.301521390313959
 x61_v7_t0 obj 0.157169867738652
 x61_v7_t0 one_v7 1.0
 x61_v7_t0 teammax_t0 1.0
 x61_v7_t0 teammin_t0 -1.0
 x61_v7_t0 slots_t0 -1.0
 x61_v7_t0 window_x61 1.0
 x61_v7_t0 bottleneck_x61 0.301521390313959
 x62_v7_t0 obj 0.157169867738652
 x62_v7_t0 one_v7 1.0
 x62_v7_t0 teammax_t0 1.0
 x62_v7_t0 teammin_t0 -1.0
 x62_v7_t0 slots_t0 -1.0
 x62_v7_t0 window_x62 1.0
 x62_v7_t0 bottleneck_x62 0.301521390313959
 x63_v0_t1 obj 0.4115793422086987
 x63_v0_t1 one_v0 1.0
 x63_v0_t1 teammax_t1 1.0
 x63_v0_t1 teammin_t1 -1.0
 x63_v0_t1 slots_t1 -1.0
 x63_v0_t1 window_x63 1.0
 x63_v0_t1 bottleneck_x63 0.5141234054971754
 x64_v0_t1 obj 0.44568962303632736
 x64_v0_t1 one_v0 1.0
 x64_v0_t1 teammax_t1 1.0
 x64_v0_t1 teammin_t1 -1.0
 x64_v0_t1 slots_t1 -1.0
 x64_v0_t1 window_x64 1.0
 x64_v0_t1 bottleneck_x64 0.5109601146310079
 x65_v0_t1 obj 0.40932413243088217
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x65_v0_t1 bottleneck_x65 0.5143710425409946
 x66_v0_t1 obj 0.41676298696982617
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x66_v0_t1 bottleneck_x66 0.5135719330991504
 x67_v0_t1 obj 0.400217075121945
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x67_v0_t1 bottleneck_x67 0.5154085125485768
 x68_v0_t1 obj 0.5041707006947541
 x68_v0_t1 one_v0 1.0
 x68_v0_t1 teammax_t1 1.0
 x68_v0_t1 teammin_t1 -1.0
 x68_v0_t1 slots_t1 -1.0
 x68_v0_t1 window_x68 1.0
 x68_v0_t1 bottleneck_x68 0.506693175428948
 x69_v0_t1 obj 0.4188612050583329
 x69_v0_t1 one_v0 1.0
 x69_v0_t1 teammax_t1 1.0
 x69_v0_t1 teammin_t1 -1.0
 x69_v0_t1 slots_t1 -1.0
 x69_v0_t1 window_x69 1.0
 x69_v0_t1 bottleneck_x69 0.5133553694880487
 x70_v0_t1 obj 0.4188738110595977
 x70_v0_t1 one_v0 1.0
 x70_v0_t1 teammax_t1 1.0
 x70_v0_t1 teammin_t1 -1.0
 x70_v0_t1 slots_t1 -1.0
 x70_v0_t1 window_x70 1.0
 x70_v0_t1 bottleneck_x70 0.5133540653371631
 x71_v0_t1 obj 0.25688917147474116
 x71_v0_t1 one_v0 1.0
 x71_v0_t1 teammax_t1 1.0
 x71_v0_t1 teammin_t1 -1.0
 x71_v0_t1 slots_t1 -1.0
 x71_v0_t1 window_x71 1.0
 x71_v0_t1 bottleneck_x71 0.6251418189728364
 x72_v1_t1 obj 0.2357602110352109
 x72_v1_t1 one_v1 1.0
 x72_v1_t1 teammax_t1 1.0
 x72_v1_t1 teammin_t1 -1.0
 x72_v1_t1 slots_t1 -1.0
 x72_v1_t1 window_x72 1.0
 x72_v1_t1 bottleneck_x72 0.5231813178059596
 x73_v1_t1 obj 0.2357602110352109
 x73_v1_t1 one_v1 1.0
 x73_v1_t1 teammax_t1 1.0
 x73_v1_t1 teammin_t1 -1.0
 x73_v1_t1 slots_t1 -1.0
 x73_v1_t1 window_x73 1.0
 x73_v1_t1 bottleneck_x73 0.5231813178059596
 x74_v1_t1 obj 0.2357602110352109
 x74_v1_t1 one_v1 1.0
 x74_v1_t1 teammax_t1 1.0
 x74_v1_t1 teammin_t1 -1.0
 x74_v1_t1 slots_t1 -1.0
 x74_v1_t1 window_x74 1.0
 x74_v1_t1 bottleneck_x74 0.5231813178059596
 x75_v1_t1 obj 0.2357602110352109
 x75_v1_t1 one_v1 1.0
 x75_v1_t1 teammax_t1 1.0
 x75_v1_t1 teammin_t1 -1.0
 x75_v1_t1 slots_t1 -1.0
 x75_v1_t1 window_x75 1.0
 x75_v1_t1 bottleneck_x75 0.5231813178059596
 x76_v1_t1 obj 0.2357602110352109
 x76_v1_t1 one_v1 1.0
 x76_v1_t1 teammax_t1 1.0
 x76_v1_t1 teammin_t1 -1.0
 x76_v1_t1 slots_t1 -1.0
 x76_v1_t1 window_x76 1.0
 x76_v1_t1 bottleneck_x76 0.5231813178059596
 x77_v1_t1 obj 0.2357602110352109
 x77_v1_t1 one_v1 1.0
 x77_v1_t1 teammax_t1 1.0
 x77_v1_t1 teammin_t1 -1.0
 x77_v1_t1 slots_t1 -1.0
 x77_v1_t1 window_x77 1.0
 x77_v1_t1 bottleneck_x77 0.5231813178059596
 x78_v1_t1 obj 0.2357602110352109
 x78_v1_t1 one_v1 1.0
 x78_v1_t1 teammax_t1 1.0
 x78_v1_t1 teammin_t1 -1.0
 x78_v1_t1 slots_t1 -1.0
 x78_v1_t1 window_x78 1.0
 x78_v1_t1 bottleneck_x78 0.5231813178059596
 x79_v1_t1 obj 0.2357602110352109
 x79_v1_t1 one_v1 1.0
 x79_v1_t1 teammax_t1 1.0
 x79_v1_t1 teammin_t1 -1.0
 x79_v1_t1 slots_t1 -1.0
 x79_v1_t1 window_x79 1.0
 x79_v1_t1 bottleneck_x79 0.5231813178059596
 x80_v1_t1 obj 0.2357602110352109
 x80_v1_t1 one_v1 1.0
 x80_v1_t1 teammax_t1 1.0
 x80_v1_t1 teammin_t1 -1.0
 x80_v1_t1 slots_t1 -1.0
 x80_v1_t1 window_x80 1.0
 x80_v1_t1 bottleneck_x80 0.5231813178059596
 x81_v1_t1 obj 0.2357602110352109
 x81_v1_t1 one_v1 1.0
 x81_v1_t1 teammax_t1 1.0
 x81_v1_t1 teammin_t1 -1.0
 x81_v1_t1 slots_t1 -1.0
 x81_v1_t1 window_x81 1.0
 x81_v1_t1 bottleneck_x81 0.5231813178059596
 x82_v2_t1 obj 0.5929162500876558
 x82_v2_t1 one_v2 1.0
 x82_v2_t1 teammax_t1 1.0
 x82_v2_t1 teammin_t1 -1.0
 x82_v2_t1 slots_t1 -1.0
 x82_v2_t1 window_x82 1.0
 x82_v2_t1 bottleneck_x82 0.7055951114939369
 x83_v2_t1 obj 0.8985391080022882
 x83_v2_t1 one_v2 1.0
 x83_v2_t1 teammax_t1 1.0
 x83_v2_t1 teammin_t1 -1.0
 x83_v2_t1 slots_t1 -1.0
 x83_v2_t1 window_x83 1.0
 x83_v2_t1 bottleneck_x83 0.6961035033767259
 x84_v2_t1 obj 0.6893122184341263
 x84_v2_t1 one_v2 1.0
 x84_v2_t1 teammax_t1 1.0
 x84_v2_t1 teammin_t1 -1.0
 x84_v2_t1 slots_t1 -1.0
 x84_v2_t1 window_x84 1.0
 x84_v2_t1 bottleneck_x84 0.7009500755364917
 x85_v2_t1 obj 0.8029642387715283
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x85_v2_t1 bottleneck_x85 0.6977640178203972
 x86_v2_t1 obj 1.0
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x86_v2_t1 bottleneck_x86 0.6949213278426757
 x87_v2_t1 obj 0.946792704188855
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x87_v2_t1 bottleneck_x87 0.6954816240435071
 x88_v2_t1 obj 0.9979271227864888
 x88_v2_t1 one_v2 1.0
 x88_v2_t1 teammax_t1 1.0
 x88_v2_t1 teammin_t1 -1.0
 x88_v2_t1 slots_t1 -1.0
 x88_v2_t1 window_x88 1.0
 x88_v2_t1 bottleneck_x88 0.694941064298574
 x89_v2_t1 obj 0.948227549552956
 x89_v2_t1 one_v2 1.0
 x89_v2_t1 teammax_t1 1.0
 x89_v2_t1 teammin_t1 -1.0
 x89_v2_t1 slots_t1 -1.0
 x89_v2_t1 window_x89 1.0
 x89_v2_t1 bottleneck_x89 0.6954649369679416
 x90_v2_t1 obj 0.9794286052222042
 x90_v2_t1 one_v2 1.0
 x90_v2_t1 teammax_t1 1.0
 x90_v2_t1 teammin_t1 -1.0
 x90_v2_t1 slots_t1 -1.0
 x90_v2_t1 window_x90 1.0
 x90_v2_t1 bottleneck_x90 0.6951244201228743
 x91_v2_t1 obj 0.9810908947911986
 x91_v2_t1 one_v2 1.0
 x91_v2_t1 teammax_t1 1.0
 x91_v2_t1 teammin_t1 -1.0
 x91_v2_t1 slots_t1 -1.0
 x91_v2_t1 window_x91 1.0
 x91_v2_t1 bottleneck_x91 0.6951064822351214
 x92_v3_t1 obj 0.25447752513707067
 x92_v3_t1 one_v3 1.0
 x92_v3_t1 teammax_t1 1.0
 x92_v3_t1 teammin_t1 -1.0
 x92_v3_t1 slots_t1 -1.0
 x92_v3_t1 window_x92 1.0
 x92_v3_t1 bottleneck_x92 0.6933916972620587
 x93_v3_t1 obj 0.25447752513707067
 x93_v3_t1 one_v3 1.0
 x93_v3_t1 teammax_t1 1.0
 x93_v3_t1 teammin_t1 -1.0
 x93_v3_t1 slots_t1 -1.0
 x93_v3_t1 window_x93 1.0
 x93_v3_t1 bottleneck_x93 0.6933916972620587
 x94_v3_t1 obj 0.25447752513707067
 x94_v3_t1 one_v3 1.0
 x94_v3_t1 teammax_t1 1.0
 x94_v3_t1 teammin_t1 -1.0
 x94_v3_t1 slots_t1 -1.0
 x94_v3_t1 window_x94 1.0
 x94_v3_t1 bottleneck_x94 0.6933916972620587
 x95_v3_t1 obj 0.21359250415678774
 x95_v3_t1 one_v3 1.0
 x95_v3_t1 teammax_t1 1.0
 x95_v3_t1 teammin_t1 -1.0
 x95_v3_t1 slots_t1 -1.0
 x95_v3_t1 window_x95 1.0
 x95_v3_t1 bottleneck_x95 0.7246042474532505
 x96_v3_t1 obj 0.25447752513707067
 x96_v3_t1 one_v3 1.0
 x96_v3_t1 teammax_t1 1.0
 x96_v3_t1 teammin_t1 -1.0
 x96_v3_t1 slots_t1 -1.0
 x96_v3_t1 window_x96 1.0
 x96_v3_t1 bottleneck_x96 0.6933916972620587
 x97_v3_t1 obj 0.25447752513707067
 x97_v3_t1 one_v3 1.0
 x97_v3_t1 teammax_t1 1.0
 x97_v3_t1 teammin_t1 -1.0
 x97_v3_t1 slots_t1 -1.0
 x97_v3_t1 window_x97 1.0
 x97_v3_t1 bottleneck_x97 0.6933916972620587
 x98_v3_t1 obj 0.25447752513707067
 x98_v3_t1 one_v3 1.0
 x98_v3_t1 teammax_t1 1.0
 x98_v3_t1 teammin_t1 -1.0
 x98_v3_t1 slots_t1 -1.0
 x98_v3_t1 window_x98 1.0
 x98_v3_t1 bottleneck_x98 0.6933916972620587
 x99_v3_t1 obj 0.25447752513707067
 x99_v3_t1 one_v3 1.0
 x99_v3_t1 teammax_t1 1.0
 x99_v3_t1 teammin_t1 -1.0
 x99_v3_t1 slots_t1 -1.0
 x99_v3_t1 window_x99 1.0
 x99_v3_t1 bottleneck_x99 0.6933916972620587
 x100_v3_t1 obj 0.25447752513707067
 x100_v3_t1 one_v3 1.0
 x100_v3_t1 teammax_t1 1.0
 x100_v3_t1 teammin_t1 -1.0
 x100_v3_t1 slots_t1 -1.0
 x100_v3_t1 window_x100 1.0
 x100_v3_t1 bottleneck_x100 0.6933916972620587
 x101_v4_t1 obj 0.4687760701231225
 x101_v4_t1 one_v4 1.0
 x101_v4_t1 teammax_t1 1.0
 x101_v4_t1 teammin_t1 -1.0
 x101_v4_t1 slots_t1 -1.0
 x101_v4_t1 window_x101 1.0
 x101_v4_t1 bottleneck_x101 0.5941016686710933
 x102_v4_t1 obj 0.461871129132238
 x102_v4_t1 one_v4 1.0
 x102_v4_t1 teammax_t1 1.0
 x102_v4_t1 teammin_t1 -1.0
 x102_v4_t1 slots_t1 -1.0
 x102_v4_t1 window_x102 1.0
 x102_v4_t1 bottleneck_x102 0.5785301388325979
 x103_v4_t1 obj 0.4882773368464693
 x103_v4_t1 one_v4 1.0
 x103_v4_t1 teammax_t1 1.0
 x103_v4_t1 teammin_t1 -1.0
 x103_v4_t1 slots_t1 -1.0
 x103_v4_t1 window_x103 1.0
 x103_v4_t1 bottleneck_x103 0.5935284725030504
 x104_v4_t1 obj 0.4803662360928498
 x104_v4_t1 one_v4 1.0
 x104_v4_t1 teammax_t1 1.0
 x104_v4_t1 teammin_t1 -1.0
 x104_v4_t1 slots_t1 -1.0
 x104_v4_t1 window_x104 1.0
 x104_v4_t1 bottleneck_x104 0.5937613211376292
 x105_v4_t1 obj 0.48347316802348833
 x105_v4_t1 one_v4 1.0
 x105_v4_t1 teammax_t1 1.0
 x105_v4_t1 teammin_t1 -1.0
 x105_v4_t1 slots_t1 -1.0
 x105_v4_t1 window_x105 1.0
 x105_v4_t1 bottleneck_x105 0.593687531554203
 x106_v4_t1 obj 0.4844326431519605
 x106_v4_t1 one_v4 1.0
 x106_v4_t1 teammax_t1 1.0
 x106_v4_t1 teammin_t1 -1.0
 x106_v4_t1 slots_t1 -1.0
 x106_v4_t1 window_x106 1.0
 x106_v4_t1 bottleneck_x106 0.5936633837778447
 x107_v4_t1 obj 0.46414462269658996
 x107_v4_t1 one_v4 1.0
 x107_v4_t1 teammax_t1 1.0
 x107_v4_t1 teammin_t1 -1.0
 x107_v4_t1 slots_t1 -1.0
 x107_v4_t1 window_x107 1.0
 x107_v4_t1 bottleneck_x107 0.5942579817433546
 x108_v5_t1 obj 0.6742019378923362
 x108_v5_t1 one_v5 1.0
 x108_v5_t1 teammax_t1 1.0
 x108_v5_t1 teammin_t1 -1.0
 x108_v5_t1 slots_t1 -1.0
 x108_v5_t1 window_x108 1.0
 x108_v5_t1 bottleneck_x108 0.8561932441759418
 x109_v5_t1 obj 0.814758233058026
 x109_v5_t1 one_v5 1.0
 x109_v5_t1 teammax_t1 1.0
 x109_v5_t1 teammin_t1 -1.0
 x109_v5_t1 slots_t1 -1.0
 x109_v5_t1 window_x109 1.0
 x109_v5_t1 bottleneck_x109 0.8411452338642758
 x110_v5_t1 obj 0.6782284596918052
 x110_v5_t1 one_v5 1.0
 x110_v5_t1 teammax_t1 1.0
 x110_v5_t1 teammin_t1 -1.0
 x110_v5_t1 slots_t1 -1.0
 x110_v5_t1 window_x110 1.0
 x110_v5_t1 bottleneck_x110 0.8560838401592777
 x111_v5_t1 obj 0.676791500768467
 x111_v5_t1 one_v5 1.0
 x111_v5_t1 teammax_t1 1.0
 x111_v5_t1 teammin_t1 -1.0
 x111_v5_t1 slots_t1 -1.0
 x111_v5_t1 window_x111 1.0
 x111_v5_t1 bottleneck_x111 0.8561250139362355
 x112_v5_t1 obj 0.7494746817500918
 x112_v5_t1 one_v5 1.0
 x112_v5_t1 teammax_t1 1.0
 x112_v5_t1 teammin_t1 -1.0
 x112_v5_t1 slots_t1 -1.0
 x112_v5_t1 window_x112 1.0
 x112_v5_t1 bottleneck_x112 0.8545200476864071
 x113_v5_t1 obj 0.7659927172614239
 x113_v5_t1 one_v5 1.0
 x113_v5_t1 teammax_t1 1.0
 x113_v5_t1 teammin_t1 -1.0
 x113_v5_t1 slots_t1 -1.0
 x113_v5_t1 window_x113 1.0
 x113_v5_t1 bottleneck_x113 0.8541455214212843
 x114_v5_t1 obj 0.8161626241885719
 x114_v5_t1 one_v5 1.0
 x114_v5_t1 teammax_t1 1.0
 x114_v5_t1 teammin_t1 -1.0
 x114_v5_t1 slots_t1 -1.0
 x114_v5_t1 window_x114 1.0
 x114_v5_t1 bottleneck_x114 0.8530534749871638
 x115_v5_t1 obj 0.7333470125595333
 x115_v5_t1 one_v5 1.0
 x115_v5_t1 teammax_t1 1.0
 x115_v5_t1 teammin_t1 -1.0
 x115_v5_t1 slots_t1 -1.0
 x115_v5_t1 window_x115 1.0
 x115_v5_t1 bottleneck_x115 0.8548742568056198
 x116_v6_t1 obj 0.3516658377889758
 x116_v6_t1 one_v6 1.0
 x116_v6_t1 teammax_t1 1.0
 x116_v6_t1 teammin_t1 -1.0
 x116_v6_t1 slots_t1 -1.0
 x116_v6_t1 window_x116 1.0
 x116_v6_t1 bottleneck_x116 0.621889474801574
 x117_v6_t1 obj 0.4208795217734537
 x117_v6_t1 one_v6 1.0
 x117_v6_t1 teammax_t1 1.0
 x117_v6_t1 teammin_t1 -1.0
 x117_v6_t1 slots_t1 -1.0
 x117_v6_t1 window_x117 1.0
 x117_v6_t1 bottleneck_x117 0.6122435402632
 x118_v6_t1 obj 0.18543077158677052
 x118_v6_t1 one_v6 1.0
 x118_v6_t1 teammax_t1 1.0
 x118_v6_t1 teammin_t1 -1.0
 x118_v6_t1 slots_t1 -1.0
 x118_v6_t1 window_x118 1.0
 x118_v6_t1 bottleneck_x118 0.6342022251443276
 x119_v6_t1 obj 0.338744357543811
 x119_v6_t1 one_v6 1.0
 x119_v6_t1 teammax_t1 1.0
 x119_v6_t1 teammin_t1 -1.0
 x119_v6_t1 slots_t1 -1.0
 x119_v6_t1 window_x119 1.0
 x119_v6_t1 bottleneck_x119 0.621226282101364
 x120_v6_t1 obj 0.40645032215521903
 x120_v6_t1 one_v6 1.0
 x120_v6_t1 teammax_t1 1.0
 x120_v6_t1 teammin_t1 -1.0
 x120_v6_t1 slots_t1 -1.0
 x120_v6_t1 window_x120 1.0
 x120_v6_t1 bottleneck_x120 0.6206334902351955
 x121_v6_t1 obj 0.3910328697313583
 x121_v6_t1 one_v6 1.0
 x121_v6_t1 teammax_t1 1.0
 x121_v6_t1 teammin_t1 -1.0
 x121_v6_t1 slots_t1 -1.0
 x121_v6_t1 window_x121 1.0
 x121_v6_t1 bottleneck_x121 0.620965017047185
 x122_v6_t1 obj 0.4044656623335183
 x122_v6_t1 one_v6 1.0
 x122_v6_t1 teammax_t1 1.0
 x122_v6_t1 teammin_t1 -1.0
 x122_v6_t1 slots_t1 -1.0
 x122_v6_t1 window_x122 1.0
 x122_v6_t1 bottleneck_x122 0.6207052737680965
 x123_v6_t1 obj 0.3924679270735054
 x123_v6_t1 one_v6 1.0
 x123_v6_t1 teammax_t1 1.0
 x123_v6_t1 teammin_t1 -1.0
 x123_v6_t1 slots_t1 -1.0
 x123_v6_t1 window_x123 1.0
 x123_v6_t1 bottleneck_x123 0.6209452203440909
 x124_v7_t1 obj 0.33151461814585326
 x124_v7_t1 one_v7 1.0
 x124_v7_t1 teammax_t1 1.0
 x124_v7_t1 teammin_t1 -1.0
 x124_v7_t1 slots_t1 -1.0
 x124_v7_t1 window_x124 1.0
 x124_v7_t1 bottleneck_x124 0.23919890563194043
 x125_v7_t1 obj 0.3195842050815078
 x125_v7_t1 one_v7 1.0
 x125_v7_t1 teammax_t1 1.0
 x125_v7_t1 teammin_t1 -1.0
 x125_v7_t1 slots_t1 -1.0
 x125_v7_t1 window_x125 1.0
 x125_v7_t1 bottleneck_x125 0.24008981792222145
 x126_v7_t1 obj 0.398624441769947
 x126_v7_t1 one_v7 1.0
 x126_v7_t1 teammax_t1 1.0
 x126_v7_t1 teammin_t1 -1.0
 x126_v7_t1 slots_t1 -1.0
 x126_v7_t1 window_x126 1.0
 x126_v7_t1 bottleneck_x126 0.2357803256974844
 x127_v7_t1 obj 0.3978462064250888
 x127_v7_t1 one_v7 1.0
 x127_v7_t1 teammax_t1 1.0
 x127_v7_t1 teammin_t1 -1.0
 x127_v7_t1 slots_t1 -1.0
 x127_v7_t1 window_x127 1.0
 x127_v7_t1 bottleneck_x127 0.23581139514214777
 x128_v7_t1 obj 0.39141310401834095
 x128_v7_t1 one_v7 1.0
 x128_v7_t1 teammax_t1 1.0
 x128_v7_t1 teammin_t1 -1.0
 x128_v7_t1 slots_t1 -1.0
 x128_v7_t1 window_x128 1.0
 x128_v7_t1 bottleneck_x128 0.23606508404480514
 x129_v7_t1 obj 0.403858546888064
 x129_v7_t1 one_v7 1.0
 x129_v7_t1 teammax_t1 1.0
 x129_v7_t1 teammin_t1 -1.0
 x129_v7_t1 slots_t1 -1.0
 x129_v7_t1 window_x129 1.0
 x129_v7_t1 bottleneck_x129 0.23557822687230248
 x130_v7_t1 obj 0.4048514158427371
 x130_v7_t1 one_v7 1.0
 x130_v7_t1 teammax_t1 1.0
 x130_v7_t1 teammin_t1 -1.0
 x130_v7_t1 slots_t1 -1.0
 x130_v7_t1 window_x130 1.0
 x130_v7_t1 bottleneck_x130 0.23554069080396445
 x131_v7_t1 obj 0.41436080081946536
 x131_v7_t1 one_v7 1.0
 x131_v7_t1 teammax_t1 1.0
 x131_v7_t1 teammin_t1 -1.0
 x131_v7_t1 slots_t1 -1.0
 x131_v7_t1 window_x131 1.0
 x131_v7_t1 bottleneck_x131 0.23519359230321754
 x132_v7_t1 obj 0.31819618152679113
 x132_v7_t1 one_v7 1.0
 x132_v7_t1 teammax_t1 1.0
 x132_v7_t1 teammin_t1 -1.0
 x132_v7_t1 slots_t1 -1.0
 x132_v7_t1 window_x132 1.0
 x132_v7_t1 bottleneck_x132 0.24014488537303624
 x133_v0_t2 obj 0.5146139588023227
 x133_v0_t2 one_v0 1.0
 x133_v0_t2 teammax_t2 1.0
 x133_v0_t2 teammin_t2 -1.0
 x133_v0_t2 slots_t2 -1.0
 x133_v0_t2 window_x133 1.0
 x133_v0_t2 bottleneck_x133 0.8848746217702826
 x134_v0_t2 obj 0.2947192785392395
 x134_v0_t2 one_v0 1.0
 x134_v0_t2 teammax_t2 1.0
 x134_v0_t2 teammin_t2 -1.0
 x134_v0_t2 slots_t2 -1.0
 x134_v0_t2 window_x134 1.0
 x134_v0_t2 bottleneck_x134 0.8631122075770546
 x135_v0_t2 obj 0.5104194512725239
 x135_v0_t2 one_v0 1.0
 x135_v0_t2 teammax_t2 1.0
 x135_v0_t2 teammin_t2 -1.0
 x135_v0_t2 slots_t2 -1.0
 x135_v0_t2 window_x135 1.0
 x135_v0_t2 bottleneck_x135 0.8849710660953969
 x136_v0_t2 obj 0.5173640550492701
 x136_v0_t2 one_v0 1.0
 x136_v0_t2 teammax_t2 1.0
 x136_v0_t2 teammin_t2 -1.0
 x136_v0_t2 slots_t2 -1.0
 x136_v0_t2 window_x136 1.0
 x136_v0_t2 bottleneck_x136 0.8848187083350558
 x137_v0_t2 obj 0.44565001746172306
 x137_v0_t2 one_v0 1.0
 x137_v0_t2 teammax_t2 1.0
 x137_v0_t2 teammin_t2 -1.0
 x137_v0_t2 slots_t2 -1.0
 x137_v0_t2 window_x137 1.0
 x137_v0_t2 bottleneck_x137 0.8864922454490228
 x138_v0_t2 obj 0.44302433916295947
 x138_v0_t2 one_v0 1.0
 x138_v0_t2 teammax_t2 1.0
 x138_v0_t2 teammin_t2 -1.0
 x138_v0_t2 slots_t2 -1.0
 x138_v0_t2 window_x138 1.0
 x138_v0_t2 bottleneck_x138 0.886554759441666
 x139_v0_t2 obj 0.43988778143582974
 x139_v0_t2 one_v0 1.0
 x139_v0_t2 teammax_t2 1.0
 x139_v0_t2 teammin_t2 -1.0
 x139_v0_t2 slots_t2 -1.0
 x139_v0_t2 window_x139 1.0
 x139_v0_t2 bottleneck_x139 0.8866263483262437
 x140_v0_t2 obj 0.4399265456269121
 x140_v0_t2 one_v0 1.0
 x140_v0_t2 teammax_t2 1.0
 x140_v0_t2 teammin_t2 -1.0
 x140_v0_t2 slots_t2 -1.0
 x140_v0_t2 window_x140 1.0
 x140_v0_t2 bottleneck_x140 0.8866229579241642
 x141_v0_t2 obj 0.2649374609892616
 x141_v0_t2 one_v0 1.0
 x141_v0_t2 teammax_t2 1.0
 x141_v0_t2 teammin_t2 -1.0
 x141_v0_t2 slots_t2 -1.0
 x141_v0_t2 window_x141 1.0
 x141_v0_t2 bottleneck_x141 0.9674148699258185
 x142_v1_t2 obj 0.5207042541663051
 x142_v1_t2 one_v1 1.0
 x142_v1_t2 teammax_t2 1.0
 x142_v1_t2 teammin_t2 -1.0
 x142_v1_t2 slots_t2 -1.0
 x142_v1_t2 window_x142 1.0
 x142_v1_t2 bottleneck_x142 0.4160802224475843
 x143_v1_t2 obj 0.3988743570862984
 x143_v1_t2 one_v1 1.0
 x143_v1_t2 teammax_t2 1.0
 x143_v1_t2 teammin_t2 -1.0
 x143_v1_t2 slots_t2 -1.0
 x143_v1_t2 window_x143 1.0
 x143_v1_t2 bottleneck_x143 0.41986288264359245
 x144_v1_t2 obj 0.5278958924826305
 x144_v1_t2 one_v1 1.0
 x144_v1_t2 teammax_t2 1.0
 x144_v1_t2 teammin_t2 -1.0
 x144_v1_t2 slots_t2 -1.0
 x144_v1_t2 window_x144 1.0
 x144_v1_t2 bottleneck_x144 0.41559642357092064
 x145_v1_t2 obj 0.5310244863739677
 x145_v1_t2 one_v1 1.0
 x145_v1_t2 teammax_t2 1.0
 x145_v1_t2 teammin_t2 -1.0
 x145_v1_t2 slots_t2 -1.0
 x145_v1_t2 window_x145 1.0
 x145_v1_t2 bottleneck_x145 0.41594801312950735
 x146_v1_t2 obj 0.5519744166326878
 x146_v1_t2 one_v1 1.0
 x146_v1_t2 teammax_t2 1.0
 x146_v1_t2 teammin_t2 -1.0
 x146_v1_t2 slots_t2 -1.0
 x146_v1_t2 window_x146 1.0
 x146_v1_t2 bottleneck_x146 0.4156744064554416
 x147_v1_t2 obj 0.5409788584027981
 x147_v1_t2 one_v1 1.0
 x147_v1_t2 teammax_t2 1.0
 x147_v1_t2 teammin_t2 -1.0
 x147_v1_t2 slots_t2 -1.0
 x147_v1_t2 window_x147 1.0
 x147_v1_t2 bottleneck_x147 0.41580732294785616
 x148_v1_t2 obj 0.542617744340943
 x148_v1_t2 one_v1 1.0
 x148_v1_t2 teammax_t2 1.0
 x148_v1_t2 teammin_t2 -1.0
 x148_v1_t2 slots_t2 -1.0
 x148_v1_t2 window_x148 1.0
 x148_v1_t2 bottleneck_x148 0.4157859295322891
 x149_v1_t2 obj 0.5420417064758365
 x149_v1_t2 one_v1 1.0
 x149_v1_t2 teammax_t2 1.0
 x149_v1_t2 teammin_t2 -1.0
 x149_v1_t2 slots_t2 -1.0
 x149_v1_t2 window_x149 1.0
 x149_v1_t2 bottleneck_x149 0.4158141933840635
 x150_v1_t2 obj 0.5313547458728985
 x150_v1_t2 one_v1 1.0
 x150_v1_t2 teammax_t2 1.0
 x150_v1_t2 teammin_t2 -1.0
 x150_v1_t2 slots_t2 -1.0
 x150_v1_t2 window_x150 1.0
 x150_v1_t2 bottleneck_x150 0.4159406639000683
 x151_v1_t2 obj 0.5527535672491142
 x151_v1_t2 one_v1 1.0
 x151_v1_t2 teammax_t2 1.0
 x151_v1_t2 teammin_t2 -1.0
 x151_v1_t2 slots_t2 -1.0
 x151_v1_t2 window_x151 1.0
 x151_v1_t2 bottleneck_x151 0.4156587753552847
 x152_v2_t2 obj 0.5261443470174557
 x152_v2_t2 one_v2 1.0
 x152_v2_t2 teammax_t2 1.0
 x152_v2_t2 teammin_t2 -1.0
 x152_v2_t2 slots_t2 -1.0
 x152_v2_t2 window_x152 1.0
 x152_v2_t2 bottleneck_x152 0.7106005605709272
 x153_v2_t2 obj 0.5261443470174557
 x153_v2_t2 one_v2 1.0
 x153_v2_t2 teammax_t2 1.0
 x153_v2_t2 teammin_t2 -1.0
 x153_v2_t2 slots_t2 -1.0
 x153_v2_t2 window_x153 1.0
 x153_v2_t2 bottleneck_x153 0.7106005605709272
 x154_v2_t2 obj 0.5261443470174557
 x154_v2_t2 one_v2 1.0
 x154_v2_t2 teammax_t2 1.0
 x154_v2_t2 teammin_t2 -1.0
 x154_v2_t2 slots_t2 -1.0
 x154_v2_t2 window_x154 1.0
 x154_v2_t2 bottleneck_x154 0.7106005605709272
 x155_v2_t2 obj 0.5261443470174557
 x155_v2_t2 one_v2 1.0
 x155_v2_t2 teammax_t2 1.0
 x155_v2_t2 teammin_t2 -1.0
 x155_v2_t2 slots_t2 -1.0
 x155_v2_t2 window_x155 1.0
 x155_v2_t2 bottleneck_x155 0.7106005605709272
 x156_v2_t2 obj 0.5261443470174557
 x156_v2_t2 one_v2 1.0
 x156_v2_t2 teammax_t2 1.0
 x156_v2_t2 teammin_t2 -1.0
 x156_v2_t2 slots_t2 -1.0
 x156_v2_t2 window_x156 1.0
 x156_v2_t2 bottleneck_x156 0.7106005605709272
 x157_v2_t2 obj 0.5261443470174557
 x157_v2_t2 one_v2 1.0
 x157_v2_t2 teammax_t2 1.0
 x157_v2_t2 teammin_t2 -1.0
 x157_v2_t2 slots_t2 -1.0
 x157_v2_t2 window_x157 1.0
 x157_v2_t2 bottleneck_x157 0.7106005605709272
 x158_v2_t2 obj 0.5261443470174557
 x158_v2_t2 one_v2 1.0
 x158_v2_t2 teammax_t2 1.0
 x158_v2_t2 teammin_t2 -1.0
 x158_v2_t2 slots_t2 -1.0
 x158_v2_t2 window_x158 1.0
 x158_v2_t2 bottleneck_x158 0.7106005605709272
 x159_v2_t2 obj 0.5261443470174557
 x159_v2_t2 one_v2 1.0
 x159_v2_t2 teammax_t2 1.0
 x159_v2_t2 teammin_t2 -1.0
 x159_v2_t2 slots_t2 -1.0
 x159_v2_t2 window_x159 1.0
 x159_v2_t2 bottleneck_x159 0.7106005605709272
 x160_v2_t2 obj 0.5261443470174557
 x160_v2_t2 one_v2 1.0
 x160_v2_t2 teammax_t2 1.0
 x160_v2_t2 teammin_t2 -1.0
 x160_v2_t2 slots_t2 -1.0
 x160_v2_t2 window_x160 1.0
 x160_v2_t2 bottleneck_x160 0.7106005605709272
 x161_v3_t2 obj 0.6225378909297176
 x161_v3_t2 one_v3 1.0
 x161_v3_t2 teammax_t2 1.0
 x161_v3_t2 teammin_t2 -1.0
 x161_v3_t2 slots_t2 -1.0
 x161_v3_t2 window_x161 1.0
 x161_v3_t2 bottleneck_x161 0.5715584173663527
 x162_v3_t2 obj 0.498815097363972
 x162_v3_t2 one_v3 1.0
 x162_v3_t2 teammax_t2 1.0
 x162_v3_t2 teammin_t2 -1.0
 x162_v3_t2 slots_t2 -1.0
 x162_v3_t2 window_x162 1.0
 x162_v3_t2 bottleneck_x162 0.5763573971531111
 x163_v3_t2 obj 0.6221832866223883
 x163_v3_t2 one_v3 1.0
 x163_v3_t2 teammax_t2 1.0
 x163_v3_t2 teammin_t2 -1.0
 x163_v3_t2 slots_t2 -1.0
 x163_v3_t2 window_x163 1.0
 x163_v3_t2 bottleneck_x163 0.5710518038947379
 x164_v3_t2 obj 0.6403790891453994
 x164_v3_t2 one_v3 1.0
 x164_v3_t2 teammax_t2 1.0
 x164_v3_t2 teammin_t2 -1.0
 x164_v3_t2 slots_t2 -1.0
 x164_v3_t2 window_x164 1.0
 x164_v3_t2 bottleneck_x164 0.571304270916906
 x165_v3_t2 obj 0.3858838388317576
 x165_v3_t2 one_v3 1.0
 x165_v3_t2 teammax_t2 1.0
 x165_v3_t2 teammin_t2 -1.0
 x165_v3_t2 slots_t2 -1.0
 x165_v3_t2 window_x165 1.0
 x165_v3_t2 bottleneck_x165 0.6412999195770241
 x166_v3_t2 obj 0.6305097618529811
 x166_v3_t2 one_v3 1.0
 x166_v3_t2 teammax_t2 1.0
 x166_v3_t2 teammin_t2 -1.0
 x166_v3_t2 slots_t2 -1.0
 x166_v3_t2 window_x166 1.0
 x166_v3_t2 bottleneck_x166 0.571439535769395
 x167_v3_t2 obj 0.6443033139763568
 x167_v3_t2 one_v3 1.0
 x167_v3_t2 teammax_t2 1.0
 x167_v3_t2 teammin_t2 -1.0
 x167_v3_t2 slots_t2 -1.0
 x167_v3_t2 window_x167 1.0
 x167_v3_t2 bottleneck_x167 0.571246902863446
 x168_v3_t2 obj 0.6398308290575985
 x168_v3_t2 one_v3 1.0
 x168_v3_t2 teammax_t2 1.0
 x168_v3_t2 teammin_t2 -1.0
 x168_v3_t2 slots_t2 -1.0
 x168_v3_t2 window_x168 1.0
 x168_v3_t2 bottleneck_x168 0.5713050184008658
 x169_v3_t2 obj 0.6371072886745502
 x169_v3_t2 one_v3 1.0
 x169_v3_t2 teammax_t2 1.0
 x169_v3_t2 teammin_t2 -1.0
 x169_v3_t2 slots_t2 -1.0
 x169_v3_t2 window_x169 1.0
 x169_v3_t2 bottleneck_x169 0.5713531445861202
 x170_v4_t2 obj 0.40736760107027303
 x170_v4_t2 one_v4 1.0
 x170_v4_t2 teammax_t2 1.0
 x170_v4_t2 teammin_t2 -1.0
 x170_v4_t2 slots_t2 -1.0
 x170_v4_t2 window_x170 1.0
 x170_v4_t2 bottleneck_x170 0.9262089706050418
 x171_v4_t2 obj 0.4816942449148902
 x171_v4_t2 one_v4 1.0
 x171_v4_t2 teammax_t2 1.0
 x171_v4_t2 teammin_t2 -1.0
 x171_v4_t2 slots_t2 -1.0
 x171_v4_t2 window_x171 1.0
 x171_v4_t2 bottleneck_x171 0.9119639063103729
 x172_v4_t2 obj 0.5636591597906312
 x172_v4_t2 one_v4 1.0
 x172_v4_t2 teammax_t2 1.0
 x172_v4_t2 teammin_t2 -1.0
 x172_v4_t2 slots_t2 -1.0
 x172_v4_t2 window_x172 1.0
 x172_v4_t2 bottleneck_x172 0.9200950863051497
 x173_v4_t2 obj 0.5569967933384634
 x173_v4_t2 one_v4 1.0
 x173_v4_t2 teammax_t2 1.0
 x173_v4_t2 teammin_t2 -1.0
 x173_v4_t2 slots_t2 -1.0
 x173_v4_t2 window_x173 1.0
 x173_v4_t2 bottleneck_x173 0.9203029643020789
 x174_v4_t2 obj 0.5604167194046721
 x174_v4_t2 one_v4 1.0
 x174_v4_t2 teammax_t2 1.0
 x174_v4_t2 teammin_t2 -1.0
 x174_v4_t2 slots_t2 -1.0
 x174_v4_t2 window_x174 1.0
 x174_v4_t2 bottleneck_x174 0.9201951788766568
 x175_v4_t2 obj 0.5614257750024731
 x175_v4_t2 one_v4 1.0
 x175_v4_t2 teammax_t2 1.0
 x175_v4_t2 teammin_t2 -1.0
 x175_v4_t2 slots_t2 -1.0
 x175_v4_t2 window_x175 1.0
 x175_v4_t2 bottleneck_x175 0.9201636434155052
 x176_v4_t2 obj 0.4054328498063686
 x176_v4_t2 one_v4 1.0
 x176_v4_t2 teammax_t2 1.0
 x176_v4_t2 teammin_t2 -1.0
 x176_v4_t2 slots_t2 -1.0
 x176_v4_t2 window_x176 1.0
 x176_v4_t2 bottleneck_x176 0.926296702018809
 x177_v5_t2 obj 0.5627876997155943
 x177_v5_t2 one_v5 1.0
 x177_v5_t2 teammax_t2 1.0
 x177_v5_t2 teammin_t2 -1.0
 x177_v5_t2 slots_t2 -1.0
 x177_v5_t2 window_x177 1.0
 x177_v5_t2 bottleneck_x177 0.8608251841514878
 x178_v5_t2 obj 0.5627876997155943
 x178_v5_t2 one_v5 1.0
 x178_v5_t2 teammax_t2 1.0
 x178_v5_t2 teammin_t2 -1.0
 x178_v5_t2 slots_t2 -1.0
 x178_v5_t2 window_x178 1.0
 x178_v5_t2 bottleneck_x178 0.8608251841514878
 x179_v5_t2 obj 0.5627876997155943
 x179_v5_t2 one_v5 1.0
 x179_v5_t2 teammax_t2 1.0
 x179_v5_t2 teammin_t2 -1.0
 x179_v5_t2 slots_t2 -1.0
 x179_v5_t2 window_x179 1.0
 x179_v5_t2 bottleneck_x179 0.8608251841514878
 x180_v5_t2 obj 0.5627876997155943
 x180_v5_t2 one_v5 1.0
 x180_v5_t2 teammax_t2 1.0
 x180_v5_t2 teammin_t2 -1.0
 x180_v5_t2 slots_t2 -1.0
 x180_v5_t2 window_x180 1.0
 x180_v5_t2 bottleneck_x180 0.8608251841514878
 x181_v5_t2 obj 0.5627876997155943
 x181_v5_t2 one_v5 1.0
 x181_v5_t2 teammax_t2 1.0
 x181_v5_t2 teammin_t2 -1.0
 x181_v5_t2 slots_t2 -1.0
 x181_v5_t2 window_x181 1.0
 x181_v5_t2 bottleneck_x181 0.8608251841514878
 x182_v5_t2 obj 0.5627876997155943
 x182_v5_t2 one_v5 1.0
 x182_v5_t2 teammax_t2 1.0
 x182_v5_t2 teammin_t2 -1.0
 x182_v5_t2 slots_t2 -1.0
 x182_v5_t2 window_x182 1.0
 x182_v5_t2 bottleneck_x182 0.8608251841514878
 x183_v5_t2 obj 0.5627876997155943
 x183_v5_t2 one_v5 1.0
 x183_v5_t2 teammax_t2 1.0
 x183_v5_t2 teammin_t2 -1.0
 x183_v5_t2 slots_t2 -1.0
 x183_v5_t2 window_x183 1.0
 x183_v5_t2 bottleneck_x183 0.8608251841514878
 x184_v5_t2 obj 0.5627876997155943
 x184_v5_t2 one_v5 1.0
 x184_v5_t2 teammax_t2 1.0
 x184_v5_t2 teammin_t2 -1.0
 x184_v5_t2 slots_t2 -1.0
 x184_v5_t2 window_x184 1.0
 x184_v5_t2 bottleneck_x184 0.8608251841514878
 x185_v5_t2 obj 0.5627876997155943
 x185_v5_t2 one_v5 1.0
 x185_v5_t2 teammax_t2 1.0
 x185_v5_t2 teammin_t2 -1.0
 x185_v5_t2 slots_t2 -1.0
 x185_v5_t2 window_x185 1.0
 x185_v5_t2 bottleneck_x185 0.8608251841514878
 x186_v5_t2 obj 0.5627876997155943
 x186_v5_t2 one_v5 1.0
 x186_v5_t2 teammax_t2 1.0
 x186_v5_t2 teammin_t2 -1.0
 x186_v5_t2 slots_t2 -1.0
 x186_v5_t2 window_x186 1.0
 x186_v5_t2 bottleneck_x186 0.8608251841514878
 x187_v6_t2 obj 0.36859148307855355
 x187_v6_t2 one_v6 1.0
 x187_v6_t2 teammax_t2 1.0
 x187_v6_t2 teammin_t2 -1.0
 x187_v6_t2 slots_t2 -1.0
 x187_v6_t2 window_x187 1.0
 x187_v6_t2 bottleneck_x187 0.6246814752530054
 x188_v6_t2 obj 0.36859148307855355
 x188_v6_t2 one_v6 1.0
 x188_v6_t2 teammax_t2 1.0
 x188_v6_t2 teammin_t2 -1.0
 x188_v6_t2 slots_t2 -1.0
 x188_v6_t2 window_x188 1.0
 x188_v6_t2 bottleneck_x188 0.6246814752530054
 x189_v6_t2 obj 0.36859148307855355
 x189_v6_t2 one_v6 1.0
 x189_v6_t2 teammax_t2 1.0
 x189_v6_t2 teammin_t2 -1.0
 x189_v6_t2 slots_t2 -1.0
 x189_v6_t2 window_x189 1.0
 x189_v6_t2 bottleneck_x189 0.6246814752530054
 x190_v6_t2 obj 0.36859148307855355
 x190_v6_t2 one_v6 1.0
 x190_v6_t2 teammax_t2 1.0
 x190_v6_t2 teammin_t2 -1.0
 x190_v6_t2 slots_t2 -1.0
 x190_v6_t2 window_x190 1.0
 x190_v6_t2 bottleneck_x190 0.6246814752530054
 x191_v6_t2 obj 0.2988260654732136
 x191_v6_t2 one_v6 1.0
 x191_v6_t2 teammax_t2 1.0
 x191_v6_t2 teammin_t2 -1.0
 x191_v6_t2 slots_t2 -1.0
 x191_v6_t2 window_x191 1.0
 x191_v6_t2 bottleneck_x191 0.6448714394992557
 x192_v6_t2 obj 0.36859148307855355
 x192_v6_t2 one_v6 1.0
 x192_v6_t2 teammax_t2 1.0
 x192_v6_t2 teammin_t2 -1.0
 x192_v6_t2 slots_t2 -1.0
 x192_v6_t2 window_x192 1.0
 x192_v6_t2 bottleneck_x192 0.6246814752530054
 x193_v6_t2 obj 0.36859148307855355
 x193_v6_t2 one_v6 1.0
 x193_v6_t2 teammax_t2 1.0
 x193_v6_t2 teammin_t2 -1.0
 x193_v6_t2 slots_t2 -1.0
 x193_v6_t2 window_x193 1.0
 x193_v6_t2 bottleneck_x193 0.6246814752530054
 x194_v6_t2 obj 0.36859148307855355
 x194_v6_t2 one_v6 1.0
 x194_v6_t2 teammax_t2 1.0
 x194_v6_t2 teammin_t2 -1.0
 x194_v6_t2 slots_t2 -1.0
 x194_v6_t2 window_x194 1.0
 x194_v6_t2 bottleneck_x194 0.6246814752530054
 x195_v7_t2 obj 0.36886120871146494
 x195_v7_t2 one_v7 1.0
 x195_v7_t2 teammax_t2 1.0
 x195_v7_t2 teammin_t2 -1.0
 x195_v7_t2 slots_t2 -1.0
 x195_v7_t2 window_x195 1.0
 x195_v7_t2 bottleneck_x195 0.5273287989911565
 x196_v7_t2 obj 0.2678944540288858
 x196_v7_t2 one_v7 1.0
 x196_v7_t2 teammax_t2 1.0
 x196_v7_t2 teammin_t2 -1.0
 x196_v7_t2 slots_t2 -1.0
 x196_v7_t2 window_x196 1.0
 x196_v7_t2 bottleneck_x196 0.5088886269326792
 x197_v7_t2 obj 0.3707760023930206
 x197_v7_t2 one_v7 1.0
 x197_v7_t2 teammax_t2 1.0
 x197_v7_t2 teammin_t2 -1.0
 x197_v7_t2 slots_t2 -1.0
 x197_v7_t2 window_x197 1.0
 x197_v7_t2 bottleneck_x197 0.5272917968673023
 x198_v7_t2 obj 0.37259430647444103
 x198_v7_t2 one_v7 1.0
 x198_v7_t2 teammax_t2 1.0
 x198_v7_t2 teammin_t2 -1.0
 x198_v7_t2 slots_t2 -1.0
 x198_v7_t2 window_x198 1.0
 x198_v7_t2 bottleneck_x198 0.5272419067067968
 x199_v7_t2 obj 0.37054208071067896
 x199_v7_t2 one_v7 1.0
 x199_v7_t2 teammax_t2 1.0
 x199_v7_t2 teammin_t2 -1.0
 x199_v7_t2 slots_t2 -1.0
 x199_v7_t2 window_x199 1.0
 x199_v7_t2 bottleneck_x199 0.5272930357259072
 x200_v7_t2 obj 0.3896967926662056
 x200_v7_t2 one_v7 1.0
 x200_v7_t2 teammax_t2 1.0
 x200_v7_t2 teammin_t2 -1.0
 x200_v7_t2 slots_t2 -1.0
 x200_v7_t2 window_x200 1.0
 x200_v7_t2 bottleneck_x200 0.5267995106292213
 x201_v7_t2 obj 0.39123695526422947
 x201_v7_t2 one_v7 1.0
 x201_v7_t2 teammax_t2 1.0
 x201_v7_t2 teammin_t2 -1.0
 x201_v7_t2 slots_t2 -1.0
 x201_v7_t2 window_x201 1.0
 x201_v7_t2 bottleneck_x201 0.5267509274993712
 x202_v7_t2 obj 0.3956898270391082
 x202_v7_t2 one_v7 1.0
 x202_v7_t2 teammax_t2 1.0
 x202_v7_t2 teammin_t2 -1.0
 x202_v7_t2 slots_t2 -1.0
 x202_v7_t2 window_x202 1.0
 x202_v7_t2 bottleneck_x202 0.5266354188208349
 x203_v7_t2 obj 0.4525096359015332
 x203_v7_t2 one_v7 1.0
 x203_v7_t2 teammax_t2 1.0
 x203_v7_t2 teammin_t2 -1.0
 x203_v7_t2 slots_t2 -1.0
 x203_v7_t2 window_x203 1.0
 x203_v7_t2 bottleneck_x203 0.5766447377281707
 x204_v0_t0 obj 0.20966215116902426
 x204_v0_t0 one_v0 1.0
 x204_v0_t0 teammax_t0 1.0
 x204_v0_t0 teammin_t0 -1.0
 x204_v0_t0 slots_t0 -1.0
 x204_v0_t0 window_x204 1.0
 x204_v0_t0 bottleneck_x204 0.5889783761010814
 x205_v0_t0 obj 0.20966215116902426
 x205_v0_t0 one_v0 1.0
 x205_v0_t0 teammax_t0 1.0
 x205_v0_t0 teammin_t0 -1.0
 x205_v0_t0 slots_t0 -1.0
 x205_v0_t0 window_x205 1.0
 x205_v0_t0 bottleneck_x205 0.5889783761010814
 x206_v0_t0 obj 0.20966215116902426
 x206_v0_t0 one_v0 1.0
 x206_v0_t0 teammax_t0 1.0
 x206_v0_t0 teammin_t0 -1.0
 x206_v0_t0 slots_t0 -1.0
 x206_v0_t0 window_x206 1.0
 x206_v0_t0 bottleneck_x206 0.5889783761010814
 x207_v0_t0 obj 0.20966215116902426
 x207_v0_t0 one_v0 1.0
 x207_v0_t0 teammax_t0 1.0
 x207_v0_t0 teammin_t0 -1.0
 x207_v0_t0 slots_t0 -1.0
 x207_v0_t0 window_x207 1.0
 x207_v0_t0 bottleneck_x207 0.5889783761010814
 x208_v0_t0 obj 0.20966215116902426
 x208_v0_t0 one_v0 1.0
 x208_v0_t0 teammax_t0 1.0
 x208_v0_t0 teammin_t0 -1.0
 x208_v0_t0 slots_t0 -1.0
 x208_v0_t0 window_x208 1.0
 x208_v0_t0 bottleneck_x208 0.5889783761010814
 x209_v1_t0 obj 0.5687236947689468
 x209_v1_t0 one_v1 1.0
 x209_v1_t0 teammax_t0 1.0
 x209_v1_t0 teammin_t0 -1.0
 x209_v1_t0 slots_t0 -1.0
 x209_v1_t0 window_x209 1.0
 x209_v1_t0 bottleneck_x209 0.5178161343843455
 x210_v1_t0 obj 0.5689749085587974
 x210_v1_t0 one_v1 1.0
 x210_v1_t0 teammax_t0 1.0
 x210_v1_t0 teammin_t0 -1.0
 x210_v1_t0 slots_t0 -1.0
 x210_v1_t0 window_x210 1.0
 x210_v1_t0 bottleneck_x210 0.5185820735436057
 x211_v1_t0 obj 0.5712009337209526
 x211_v1_t0 one_v1 1.0
 x211_v1_t0 teammax_t0 1.0
 x211_v1_t0 teammin_t0 -1.0
 x211_v1_t0 slots_t0 -1.0
 x211_v1_t0 window_x211 1.0
 x211_v1_t0 bottleneck_x211 0.5185820735436057
 x212_v1_t0 obj 0.5687236947689468
 x212_v1_t0 one_v1 1.0
 x212_v1_t0 teammax_t0 1.0
 x212_v1_t0 teammin_t0 -1.0
 x212_v1_t0 slots_t0 -1.0
 x212_v1_t0 window_x212 1.0
 x212_v1_t0 bottleneck_x212 0.5178161343843455
 x213_v1_t0 obj 0.5689749085587974
 x213_v1_t0 one_v1 1.0
 x213_v1_t0 teammax_t0 1.0
 x213_v1_t0 teammin_t0 -1.0
 x213_v1_t0 slots_t0 -1.0
 x213_v1_t0 window_x213 1.0
 x213_v1_t0 bottleneck_x213 0.5185820735436057
 x214_v2_t0 obj 0.2946376768915344
 x214_v2_t0 one_v2 1.0
 x214_v2_t0 teammax_t0 1.0
 x214_v2_t0 teammin_t0 -1.0
 x214_v2_t0 slots_t0 -1.0
 x214_v2_t0 window_x214 1.0
 x214_v2_t0 bottleneck_x214 0.7013595863521122
 x215_v2_t0 obj 0.2946376768915344
 x215_v2_t0 one_v2 1.0
 x215_v2_t0 teammax_t0 1.0
 x215_v2_t0 teammin_t0 -1.0
 x215_v2_t0 slots_t0 -1.0
 x215_v2_t0 window_x215 1.0
 x215_v2_t0 bottleneck_x215 0.7013595863521122
 x216_v2_t0 obj 0.2946376768915344
 x216_v2_t0 one_v2 1.0
 x216_v2_t0 teammax_t0 1.0
 x216_v2_t0 teammin_t0 -1.0
 x216_v2_t0 slots_t0 -1.0
 x216_v2_t0 window_x216 1.0
 x216_v2_t0 bottleneck_x216 0.7013595863521122
 x217_v2_t0 obj 0.2946376768915344
 x217_v2_t0 one_v2 1.0
 x217_v2_t0 teammax_t0 1.0
 x217_v2_t0 teammin_t0 -1.0
 x217_v2_t0 slots_t0 -1.0
 x217_v2_t0 window_x217 1.0
 x217_v2_t0 bottleneck_x217 0.7013595863521122
 x218_v2_t0 obj 0.2946376768915344
 x218_v2_t0 one_v2 1.0
 x218_v2_t0 teammax_t0 1.0
 x218_v2_t0 teammin_t0 -1.0
 x218_v2_t0 slots_t0 -1.0
 x218_v2_t0 window_x218 1.0
 x218_v2_t0 bottleneck_x218 0.7013595863521122
 x219_v3_t0 obj 0.3926597489817297
 x219_v3_t0 one_v3 1.0
 x219_v3_t0 teammax_t0 1.0
 x219_v3_t0 teammin_t0 -1.0
 x219_v3_t0 slots_t0 -1.0
 x219_v3_t0 window_x219 1.0
 x219_v3_t0 bottleneck_x219 0.6906612038948934
 x220_v3_t0 obj 0.3926597489817297
 x220_v3_t0 one_v3 1.0
 x220_v3_t0 teammax_t0 1.0
 x220_v3_t0 teammin_t0 -1.0
 x220_v3_t0 slots_t0 -1.0
 x220_v3_t0 window_x220 1.0
 x220_v3_t0 bottleneck_x220 0.6906612038948934
 x221_v3_t0 obj 0.3929895869348163
 x221_v3_t0 one_v3 1.0
 x221_v3_t0 teammax_t0 1.0
 x221_v3_t0 teammin_t0 -1.0
 x221_v3_t0 slots_t0 -1.0
 x221_v3_t0 window_x221 1.0
 x221_v3_t0 bottleneck_x221 0.6916700018119678
 x222_v3_t0 obj 0.3929895869348163
 x222_v3_t0 one_v3 1.0
 x222_v3_t0 teammax_t0 1.0
 x222_v3_t0 teammin_t0 -1.0
 x222_v3_t0 slots_t0 -1.0
 x222_v3_t0 window_x222 1.0
 x222_v3_t0 bottleneck_x222 0.6916700018119678
 x223_v3_t0 obj 0.3926597489817297
 x223_v3_t0 one_v3 1.0
 x223_v3_t0 teammax_t0 1.0
 x223_v3_t0 teammin_t0 -1.0
 x223_v3_t0 slots_t0 -1.0
 x223_v3_t0 window_x223 1.0
 x223_v3_t0 bottleneck_x223 0.6906612038948934
 x224_v4_t0 obj 0.20651413173053468
 x224_v4_t0 one_v4 1.0
 x224_v4_t0 teammax_t0 1.0
 x224_v4_t0 teammin_t0 -1.0
 x224_v4_t0 slots_t0 -1.0
 x224_v4_t0 window_x224 1.0
 x224_v4_t0 bottleneck_x224 0.6554317132624322
 x225_v4_t0 obj 0.20681008222268785
 x225_v4_t0 one_v4 1.0
 x225_v4_t0 teammax_t0 1.0
 x225_v4_t0 teammin_t0 -1.0
 x225_v4_t0 slots_t0 -1.0
 x225_v4_t0 window_x225 1.0
 x225_v4_t0 bottleneck_x225 0.6563407399569389
 x226_v4_t0 obj 0.20651413173053468
 x226_v4_t0 one_v4 1.0
 x226_v4_t0 teammax_t0 1.0
 x226_v4_t0 teammin_t0 -1.0
 x226_v4_t0 slots_t0 -1.0
 x226_v4_t0 window_x226 1.0
 x226_v4_t0 bottleneck_x226 0.6554317132624322
 x227_v4_t0 obj 0.20681008222268785
 x227_v4_t0 one_v4 1.0
 x227_v4_t0 teammax_t0 1.0
 x227_v4_t0 teammin_t0 -1.0
 x227_v4_t0 slots_t0 -1.0
 x227_v4_t0 window_x227 1.0
 x227_v4_t0 bottleneck_x227 0.6563407399569389
 x228_v4_t0 obj 0.20651413173053468
 x228_v4_t0 one_v4 1.0
 x228_v4_t0 teammax_t0 1.0
 x228_v4_t0 teammin_t0 -1.0
 x228_v4_t0 slots_t0 -1.0
 x228_v4_t0 window_x228 1.0
 x228_v4_t0 bottleneck_x228 0.6554317132624322
 x229_v5_t0 obj 0.3336184927141742
 x229_v5_t0 one_v5 1.0
 x229_v5_t0 teammax_t0 1.0
 x229_v5_t0 teammin_t0 -1.0
 x229_v5_t0 slots_t0 -1.0
 x229_v5_t0 window_x229 1.0
 x229_v5_t0 bottleneck_x229 0.8361786875810643
 x230_v5_t0 obj 0.3336184927141742
 x230_v5_t0 one_v5 1.0
 x230_v5_t0 teammax_t0 1.0
 x230_v5_t0 teammin_t0 -1.0
 x230_v5_t0 slots_t0 -1.0
 x230_v5_t0 window_x230 1.0
 x230_v5_t0 bottleneck_x230 0.8361786875810643
 x231_v5_t0 obj 0.3336184927141742
 x231_v5_t0 one_v5 1.0
 x231_v5_t0 teammax_t0 1.0
 x231_v5_t0 teammin_t0 -1.0
 x231_v5_t0 slots_t0 -1.0
 x231_v5_t0 window_x231 1.0
 x231_v5_t0 bottleneck_x231 0.8361786875810643
 x232_v5_t0 obj 0.3336184927141742
 x232_v5_t0 one_v5 1.0
 x232_v5_t0 teammax_t0 1.0
 x232_v5_t0 teammin_t0 -1.0
 x232_v5_t0 slots_t0 -1.0
 x232_v5_t0 window_x232 1.0
 x232_v5_t0 bottleneck_x232 0.8361786875810643
 x233_v5_t0 obj 0.3336184927141742
 x233_v5_t0 one_v5 1.0
 x233_v5_t0 teammax_t0 1.0
 x233_v5_t0 teammin_t0 -1.0
 x233_v5_t0 slots_t0 -1.0
 x233_v5_t0 window_x233 1.0
 x233_v5_t0 bottleneck_x233 0.8361786875810643
 x234_v6_t0 obj 0.29173836282400833
 x234_v6_t0 one_v6 1.0
 x234_v6_t0 teammax_t0 1.0
 x234_v6_t0 teammin_t0 -1.0
 x234_v6_t0 slots_t0 -1.0
 x234_v6_t0 window_x234 1.0
 x234_v6_t0 bottleneck_x234 0.6046590260548006
 x235_v6_t0 obj 0.29173836282400833
 x235_v6_t0 one_v6 1.0
 x235_v6_t0 teammax_t0 1.0
 x235_v6_t0 teammin_t0 -1.0
 x235_v6_t0 slots_t0 -1.0
 x235_v6_t0 window_x235 1.0
 x235_v6_t0 bottleneck_x235 0.6046590260548006
 x236_v6_t0 obj 0.29173836282400833
 x236_v6_t0 one_v6 1.0
 x236_v6_t0 teammax_t0 1.0
 x236_v6_t0 teammin_t0 -1.0
 x236_v6_t0 slots_t0 -1.0
 x236_v6_t0 window_x236 1.0
 x236_v6_t0 bottleneck_x236 0.6046590260548006
 x237_v6_t0 obj 0.29173836282400833
 x237_v6_t0 one_v6 1.0
 x237_v6_t0 teammax_t0 1.0
 x237_v6_t0 teammin_t0 -1.0
 x237_v6_t0 slots_t0 -1.0
 x237_v6_t0 window_x237 1.0
 x237_v6_t0 bottleneck_x237 0.6046590260548006
 x238_v6_t0 obj 0.29173836282400833
 x238_v6_t0 one_v6 1.0
 x238_v6_t0 teammax_t0 1.0
 x238_v6_t0 teammin_t0 -1.0
 x238_v6_t0 slots_t0 -1.0
 x238_v6_t0 window_x238 1.0
 x238_v6_t0 bottleneck_x238 0.6046590260548006
 x239_v7_t0 obj 0.157169867738652
 x239_v7_t0 one_v7 1.0
 x239_v7_t0 teammax_t0 1.0
 x239_v7_t0 teammin_t0 -1.0
 x239_v7_t0 slots_t0 -1.0
 x239_v7_t0 window_x239 1.0
 x239_v7_t0 bottleneck_x239 0.301521390313959
 x240_v7_t0 obj 0.157169867738652
 x240_v7_t0 one_v7 1.0
 x240_v7_t0 teammax_t0 1.0
 x240_v7_t0 teammin_t0 -1.0
 x240_v7_t0 slots_t0 -1.0
 x240_v7_t0 window_x240 1.0
 x240_v7_t0 bottleneck_x240 0.301521390313959
 x241_v7_t0 obj 0.157169867738652
 x241_v7_t0 one_v7 1.0
 x241_v7_t0 teammax_t0 1.0
 x241_v7_t0 teammin_t0 -1.0
 x241_v7_t0 slots_t0 -1.0
 x241_v7_t0 window_x241 1.0
 x241_v7_t0 bottleneck_x241 0.301521390313959
 x242_v7_t0 obj 0.157169867738652
 x242_v7_t0 one_v7 1.0
 x242_v7_t0 teammax_t0 1.0
 x242_v7_t0 teammin_t0 -1.0
 x242_v7_t0 slots_t0 -1.0
 x242_v7_t0 window_x242 1.0
 x242_v7_t0 bottleneck_x242 0.301521390313959
 x243_v7_t0 obj 0.157169867738652
 x243_v7_t0 one_v7 1.0
 x243_v7_t0 teammax_t0 1.0
 x243_v7_t0 teammin_t0 -1.0
 x243_v7_t0 slots_t0 -1.0
 x243_v7_t0 window_x243 1.0
 x243_v7_t0 bottleneck_x243 0.301521390313959
 x244_v0_t1 obj 0.2648437586300301
 x244_v0_t1 one_v0 1.0
 x244_v0_t1 teammax_t1 1.0
 x244_v0_t1 teammin_t1 -1.0
 x244_v0_t1 slots_t1 -1.0
 x244_v0_t1 window_x244 1.0
 x244_v0_t1 bottleneck_x244 0.6142445109325525
 x245_v0_t1 obj 0.23237821782159357
 x245_v0_t1 one_v0 1.0
 x245_v0_t1 teammax_t1 1.0
 x245_v0_t1 teammin_t1 -1.0
 x245_v0_t1 slots_t1 -1.0
 x245_v0_t1 window_x245 1.0
 x245_v0_t1 bottleneck_x245 0.7000849912067042
 x246_v0_t1 obj 0.2648437586300301
 x246_v0_t1 one_v0 1.0
 x246_v0_t1 teammax_t1 1.0
 x246_v0_t1 teammin_t1 -1.0
 x246_v0_t1 slots_t1 -1.0
 x246_v0_t1 window_x246 1.0
 x246_v0_t1 bottleneck_x246 0.6142445109325525
 x247_v0_t1 obj 0.23632989558804846
 x247_v0_t1 one_v0 1.0
 x247_v0_t1 teammax_t1 1.0
 x247_v0_t1 teammin_t1 -1.0
 x247_v0_t1 slots_t1 -1.0
 x247_v0_t1 window_x247 1.0
 x247_v0_t1 bottleneck_x247 0.7032407655550438
 x248_v0_t1 obj 0.2648437586300301
 x248_v0_t1 one_v0 1.0
 x248_v0_t1 teammax_t1 1.0
 x248_v0_t1 teammin_t1 -1.0
 x248_v0_t1 slots_t1 -1.0
 x248_v0_t1 window_x248 1.0
 x248_v0_t1 bottleneck_x248 0.6142445109325525
 x249_v1_t1 obj 0.2357602110352109
 x249_v1_t1 one_v1 1.0
 x249_v1_t1 teammax_t1 1.0
 x249_v1_t1 teammin_t1 -1.0
 x249_v1_t1 slots_t1 -1.0
 x249_v1_t1 window_x249 1.0
 x249_v1_t1 bottleneck_x249 0.5231813178059596
 x250_v1_t1 obj 0.2357602110352109
 x250_v1_t1 one_v1 1.0
 x250_v1_t1 teammax_t1 1.0
 x250_v1_t1 teammin_t1 -1.0
 x250_v1_t1 slots_t1 -1.0
 x250_v1_t1 window_x250 1.0
 x250_v1_t1 bottleneck_x250 0.5231813178059596
 x251_v1_t1 obj 0.2357602110352109
 x251_v1_t1 one_v1 1.0
 x251_v1_t1 teammax_t1 1.0
 x251_v1_t1 teammin_t1 -1.0
 x251_v1_t1 slots_t1 -1.0
 x251_v1_t1 window_x251 1.0
 x251_v1_t1 bottleneck_x251 0.5231813178059596
 x252_v1_t1 obj 0.2357602110352109
 x252_v1_t1 one_v1 1.0
 x252_v1_t1 teammax_t1 1.0
 x252_v1_t1 teammin_t1 -1.0
 x252_v1_t1 slots_t1 -1.0
 x252_v1_t1 window_x252 1.0
 x252_v1_t1 bottleneck_x252 0.5231813178059596
 x253_v1_t1 obj 0.2357602110352109
 x253_v1_t1 one_v1 1.0
 x253_v1_t1 teammax_t1 1.0
 x253_v1_t1 teammin_t1 -1.0
 x253_v1_t1 slots_t1 -1.0
 x253_v1_t1 window_x253 1.0
 x253_v1_t1 bottleneck_x253 0.5231813178059596
 x254_v2_t1 obj 0.3282464388229577
 x254_v2_t1 one_v2 1.0
 x254_v2_t1 teammax_t1 1.0
 x254_v2_t1 teammin_t1 -1.0
 x254_v2_t1 slots_t1 -1.0
 x254_v2_t1 window_x254 1.0
 x254_v2_t1 bottleneck_x254 0.7335867166947657
 x255_v2_t1 obj 0.3282464388229577
 x255_v2_t1 one_v2 1.0
 x255_v2_t1 teammax_t1 1.0
 x255_v2_t1 teammin_t1 -1.0
 x255_v2_t1 slots_t1 -1.0
 x255_v2_t1 window_x255 1.0
 x255_v2_t1 bottleneck_x255 0.7335867166947657
 x256_v2_t1 obj 0.2966157073983994
 x256_v2_t1 one_v2 1.0
 x256_v2_t1 teammax_t1 1.0
 x256_v2_t1 teammin_t1 -1.0
 x256_v2_t1 slots_t1 -1.0
 x256_v2_t1 window_x256 1.0
 x256_v2_t1 bottleneck_x256 0.8574038433654098
 x257_v2_t1 obj 0.6297257366514082
 x257_v2_t1 one_v2 1.0
 x257_v2_t1 teammax_t1 1.0
 x257_v2_t1 teammin_t1 -1.0
 x257_v2_t1 slots_t1 -1.0
 x257_v2_t1 window_x257 1.0
 x257_v2_t1 bottleneck_x257 0.7035042211666741
 x258_v2_t1 obj 0.2966157073983994
 x258_v2_t1 one_v2 1.0
 x258_v2_t1 teammax_t1 1.0
 x258_v2_t1 teammin_t1 -1.0
 x258_v2_t1 slots_t1 -1.0
 x258_v2_t1 window_x258 1.0
 x258_v2_t1 bottleneck_x258 0.8574038433654098
 x259_v3_t1 obj 0.25447752513707067
 x259_v3_t1 one_v3 1.0
 x259_v3_t1 teammax_t1 1.0
 x259_v3_t1 teammin_t1 -1.0
 x259_v3_t1 slots_t1 -1.0
 x259_v3_t1 window_x259 1.0
 x259_v3_t1 bottleneck_x259 0.6933916972620587
 x260_v3_t1 obj 0.25447752513707067
 x260_v3_t1 one_v3 1.0
 x260_v3_t1 teammax_t1 1.0
 x260_v3_t1 teammin_t1 -1.0
 x260_v3_t1 slots_t1 -1.0
 x260_v3_t1 window_x260 1.0
 x260_v3_t1 bottleneck_x260 0.6933916972620587
 x261_v3_t1 obj 0.25447752513707067
 x261_v3_t1 one_v3 1.0
 x261_v3_t1 teammax_t1 1.0
 x261_v3_t1 teammin_t1 -1.0
 x261_v3_t1 slots_t1 -1.0
 x261_v3_t1 window_x261 1.0
 x261_v3_t1 bottleneck_x261 0.6933916972620587
 x262_v3_t1 obj 0.25447752513707067
 x262_v3_t1 one_v3 1.0
 x262_v3_t1 teammax_t1 1.0
 x262_v3_t1 teammin_t1 -1.0
 x262_v3_t1 slots_t1 -1.0
 x262_v3_t1 window_x262 1.0
 x262_v3_t1 bottleneck_x262 0.6933916972620587
 x263_v3_t1 obj 0.25447752513707067
 x263_v3_t1 one_v3 1.0
 x263_v3_t1 teammax_t1 1.0
 x263_v3_t1 teammin_t1 -1.0
 x263_v3_t1 slots_t1 -1.0
 x263_v3_t1 window_x263 1.0
 x263_v3_t1 bottleneck_x263 0.6933916972620587
 x264_v4_t1 obj 0.2233070992503834
 x264_v4_t1 one_v4 1.0
 x264_v4_t1 teammax_t1 1.0
 x264_v4_t1 teammin_t1 -1.0
 x264_v4_t1 slots_t1 -1.0
 x264_v4_t1 window_x264 1.0
 x264_v4_t1 bottleneck_x264 0.671515219744196
 x265_v4_t1 obj 0.21829896160475737
 x265_v4_t1 one_v4 1.0
 x265_v4_t1 teammax_t1 1.0
 x265_v4_t1 teammin_t1 -1.0
 x265_v4_t1 slots_t1 -1.0
 x265_v4_t1 window_x265 1.0
 x265_v4_t1 bottleneck_x265 0.7709819376047815
 x266_v4_t1 obj 0.2233070992503834
 x266_v4_t1 one_v4 1.0
 x266_v4_t1 teammax_t1 1.0
 x266_v4_t1 teammin_t1 -1.0
 x266_v4_t1 slots_t1 -1.0
 x266_v4_t1 window_x266 1.0
 x266_v4_t1 bottleneck_x266 0.671515219744196
 x267_v4_t1 obj 0.22254836851799997
 x267_v4_t1 one_v4 1.0
 x267_v4_t1 teammax_t1 1.0
 x267_v4_t1 teammin_t1 -1.0
 x267_v4_t1 slots_t1 -1.0
 x267_v4_t1 window_x267 1.0
 x267_v4_t1 bottleneck_x267 0.7741030331141282
 x268_v4_t1 obj 0.2233070992503834
 x268_v4_t1 one_v4 1.0
 x268_v4_t1 teammax_t1 1.0
 x268_v4_t1 teammin_t1 -1.0
 x268_v4_t1 slots_t1 -1.0
 x268_v4_t1 window_x268 1.0
 x268_v4_t1 bottleneck_x268 0.671515219744196
 x269_v5_t1 obj 0.48491838481623756
 x269_v5_t1 one_v5 1.0
 x269_v5_t1 teammax_t1 1.0
 x269_v5_t1 teammin_t1 -1.0
 x269_v5_t1 slots_t1 -1.0
 x269_v5_t1 window_x269 1.0
 x269_v5_t1 bottleneck_x269 0.8672226636200414
 x270_v5_t1 obj 0.48491838481623756
 x270_v5_t1 one_v5 1.0
 x270_v5_t1 teammax_t1 1.0
 x270_v5_t1 teammin_t1 -1.0
 x270_v5_t1 slots_t1 -1.0
 x270_v5_t1 window_x270 1.0
 x270_v5_t1 bottleneck_x270 0.8672226636200414
 x271_v5_t1 obj 0.39380021697569145
 x271_v5_t1 one_v5 1.0
 x271_v5_t1 teammax_t1 1.0
 x271_v5_t1 teammin_t1 -1.0
 x271_v5_t1 slots_t1 -1.0
 x271_v5_t1 window_x271 1.0
 x271_v5_t1 bottleneck_x271 1.0
 x272_v5_t1 obj 0.6396378919892417
 x272_v5_t1 one_v5 1.0
 x272_v5_t1 teammax_t1 1.0
 x272_v5_t1 teammin_t1 -1.0
 x272_v5_t1 slots_t1 -1.0
 x272_v5_t1 window_x272 1.0
 x272_v5_t1 bottleneck_x272 0.9180860607590705
 x273_v5_t1 obj 0.39380021697569145
 x273_v5_t1 one_v5 1.0
 x273_v5_t1 teammax_t1 1.0
 x273_v5_t1 teammin_t1 -1.0
 x273_v5_t1 slots_t1 -1.0
 x273_v5_t1 window_x273 1.0
 x273_v5_t1 bottleneck_x273 1.0
 x274_v6_t1 obj 0.28169209786908933
 x274_v6_t1 one_v6 1.0
 x274_v6_t1 teammax_t1 1.0
 x274_v6_t1 teammin_t1 -1.0
 x274_v6_t1 slots_t1 -1.0
 x274_v6_t1 window_x274 1.0
 x274_v6_t1 bottleneck_x274 0.6301083768453347
 x275_v6_t1 obj 0.38033634145073053
 x275_v6_t1 one_v6 1.0
 x275_v6_t1 teammax_t1 1.0
 x275_v6_t1 teammin_t1 -1.0
 x275_v6_t1 slots_t1 -1.0
 x275_v6_t1 window_x275 1.0
 x275_v6_t1 bottleneck_x275 0.7086103277144395
 x276_v6_t1 obj 0.38390193575724446
 x276_v6_t1 one_v6 1.0
 x276_v6_t1 teammax_t1 1.0
 x276_v6_t1 teammin_t1 -1.0
 x276_v6_t1 slots_t1 -1.0
 x276_v6_t1 window_x276 1.0
 x276_v6_t1 bottleneck_x276 0.7113152771558735
 x277_v6_t1 obj 0.28169209786908933
 x277_v6_t1 one_v6 1.0
 x277_v6_t1 teammax_t1 1.0
 x277_v6_t1 teammin_t1 -1.0
 x277_v6_t1 slots_t1 -1.0
 x277_v6_t1 window_x277 1.0
 x277_v6_t1 bottleneck_x277 0.6301083768453347
 x278_v6_t1 obj 0.351607530952099
 x278_v6_t1 one_v6 1.0
 x278_v6_t1 teammax_t1 1.0
 x278_v6_t1 teammin_t1 -1.0
 x278_v6_t1 slots_t1 -1.0
 x278_v6_t1 window_x278 1.0
 x278_v6_t1 bottleneck_x278 0.8213494070797804
 x279_v7_t1 obj 0.22138022865709836
 x279_v7_t1 one_v7 1.0
 x279_v7_t1 teammax_t1 1.0
 x279_v7_t1 teammin_t1 -1.0
 x279_v7_t1 slots_t1 -1.0
 x279_v7_t1 window_x279 1.0
 x279_v7_t1 bottleneck_x279 0.31992230745259126
 x280_v7_t1 obj 0.22138022865709836
 x280_v7_t1 one_v7 1.0
 x280_v7_t1 teammax_t1 1.0
 x280_v7_t1 teammin_t1 -1.0
 x280_v7_t1 slots_t1 -1.0
 x280_v7_t1 window_x280 1.0
 x280_v7_t1 bottleneck_x280 0.31992230745259126
 x281_v7_t1 obj 0.16884562086433513
 x281_v7_t1 one_v7 1.0
 x281_v7_t1 teammax_t1 1.0
 x281_v7_t1 teammin_t1 -1.0
 x281_v7_t1 slots_t1 -1.0
 x281_v7_t1 window_x281 1.0
 x281_v7_t1 bottleneck_x281 0.38649916108732224
 x282_v7_t1 obj 0.3669919806249958
 x282_v7_t1 one_v7 1.0
 x282_v7_t1 teammax_t1 1.0
 x282_v7_t1 teammin_t1 -1.0
 x282_v7_t1 slots_t1 -1.0
 x282_v7_t1 window_x282 1.0
 x282_v7_t1 bottleneck_x282 0.23718651421920448
 x283_v7_t1 obj 0.16884562086433513
 x283_v7_t1 one_v7 1.0
 x283_v7_t1 teammax_t1 1.0
 x283_v7_t1 teammin_t1 -1.0
 x283_v7_t1 slots_t1 -1.0
 x283_v7_t1 window_x283 1.0
 x283_v7_t1 bottleneck_x283 0.38649916108732224
 x284_v0_t2 obj 0.31976622531868376
 x284_v0_t2 one_v0 1.0
 x284_v0_t2 teammax_t2 1.0
 x284_v0_t2 teammin_t2 -1.0
 x284_v0_t2 slots_t2 -1.0
 x284_v0_t2 window_x284 1.0
 x284_v0_t2 bottleneck_x284 0.869616550457257
 x285_v0_t2 obj 0.31976622531868376
 x285_v0_t2 one_v0 1.0
 x285_v0_t2 teammax_t2 1.0
 x285_v0_t2 teammin_t2 -1.0
 x285_v0_t2 slots_t2 -1.0
 x285_v0_t2 window_x285 1.0
 x285_v0_t2 bottleneck_x285 0.869616550457257
 x286_v0_t2 obj 0.31976622531868376
 x286_v0_t2 one_v0 1.0
 x286_v0_t2 teammax_t2 1.0
 x286_v0_t2 teammin_t2 -1.0
 x286_v0_t2 slots_t2 -1.0
 x286_v0_t2 window_x286 1.0
 x286_v0_t2 bottleneck_x286 0.869616550457257
 x287_v0_t2 obj 0.31976622531868376
 x287_v0_t2 one_v0 1.0
 x287_v0_t2 teammax_t2 1.0
 x287_v0_t2 teammin_t2 -1.0
 x287_v0_t2 slots_t2 -1.0
 x287_v0_t2 window_x287 1.0
 x287_v0_t2 bottleneck_x287 0.869616550457257
 x288_v0_t2 obj 0.31976622531868376
 x288_v0_t2 one_v0 1.0
 x288_v0_t2 teammax_t2 1.0
 x288_v0_t2 teammin_t2 -1.0
 x288_v0_t2 slots_t2 -1.0
 x288_v0_t2 window_x288 1.0
 x288_v0_t2 bottleneck_x288 0.869616550457257
 x289_v1_t2 obj 0.3637691279482175
 x289_v1_t2 one_v1 1.0
 x289_v1_t2 teammax_t2 1.0
 x289_v1_t2 teammin_t2 -1.0
 x289_v1_t2 slots_t2 -1.0
 x289_v1_t2 window_x289 1.0
 x289_v1_t2 bottleneck_x289 0.4206143706780584
 x290_v1_t2 obj 0.36369442988052736
 x290_v1_t2 one_v1 1.0
 x290_v1_t2 teammax_t2 1.0
 x290_v1_t2 teammin_t2 -1.0
 x290_v1_t2 slots_t2 -1.0
 x290_v1_t2 window_x290 1.0
 x290_v1_t2 bottleneck_x290 0.42063254085521157
 x291_v1_t2 obj 0.3637691279482175
 x291_v1_t2 one_v1 1.0
 x291_v1_t2 teammax_t2 1.0
 x291_v1_t2 teammin_t2 -1.0
 x291_v1_t2 slots_t2 -1.0
 x291_v1_t2 window_x291 1.0
 x291_v1_t2 bottleneck_x291 0.4206143706780584
 x292_v1_t2 obj 0.36369442988052736
 x292_v1_t2 one_v1 1.0
 x292_v1_t2 teammax_t2 1.0
 x292_v1_t2 teammin_t2 -1.0
 x292_v1_t2 slots_t2 -1.0
 x292_v1_t2 window_x292 1.0
 x292_v1_t2 bottleneck_x292 0.42063254085521157
 x293_v1_t2 obj 0.3637691279482175
 x293_v1_t2 one_v1 1.0
 x293_v1_t2 teammax_t2 1.0
 x293_v1_t2 teammin_t2 -1.0
 x293_v1_t2 slots_t2 -1.0
 x293_v1_t2 window_x293 1.0
 x293_v1_t2 bottleneck_x293 0.4206143706780584
 x294_v2_t2 obj 0.5261443470174557
 x294_v2_t2 one_v2 1.0
 x294_v2_t2 teammax_t2 1.0
 x294_v2_t2 teammin_t2 -1.0
 x294_v2_t2 slots_t2 -1.0
 x294_v2_t2 window_x294 1.0
 x294_v2_t2 bottleneck_x294 0.7106005605709272
 x295_v2_t2 obj 0.5261443470174557
 x295_v2_t2 one_v2 1.0
 x295_v2_t2 teammax_t2 1.0
 x295_v2_t2 teammin_t2 -1.0
 x295_v2_t2 slots_t2 -1.0
 x295_v2_t2 window_x295 1.0
 x295_v2_t2 bottleneck_x295 0.7106005605709272
 x296_v2_t2 obj 0.5261443470174557
 x296_v2_t2 one_v2 1.0
 x296_v2_t2 teammax_t2 1.0
 x296_v2_t2 teammin_t2 -1.0
 x296_v2_t2 slots_t2 -1.0
 x296_v2_t2 window_x296 1.0
 x296_v2_t2 bottleneck_x296 0.7106005605709272
 x297_v2_t2 obj 0.5261443470174557
 x297_v2_t2 one_v2 1.0
 x297_v2_t2 teammax_t2 1.0
 x297_v2_t2 teammin_t2 -1.0
 x297_v2_t2 slots_t2 -1.0
 x297_v2_t2 window_x297 1.0
 x297_v2_t2 bottleneck_x297 0.7106005605709272
 x298_v2_t2 obj 0.5261443470174557
 x298_v2_t2 one_v2 1.0
 x298_v2_t2 teammax_t2 1.0
 x298_v2_t2 teammin_t2 -1.0
 x298_v2_t2 slots_t2 -1.0
 x298_v2_t2 window_x298 1.0
 x298_v2_t2 bottleneck_x298 0.7106005605709272
 x299_v3_t2 obj 0.4472107803165668
 x299_v3_t2 one_v3 1.0
 x299_v3_t2 teammax_t2 1.0
 x299_v3_t2 teammin_t2 -1.0
 x299_v3_t2 slots_t2 -1.0
 x299_v3_t2 window_x299 1.0
 x299_v3_t2 bottleneck_x299 0.5769496151173514
 x300_v3_t2 obj 0.44710584599865094
 x300_v3_t2 one_v3 1.0
 x300_v3_t2 teammax_t2 1.0
 x300_v3_t2 teammin_t2 -1.0
 x300_v3_t2 slots_t2 -1.0
 x300_v3_t2 window_x300 1.0
 x300_v3_t2 bottleneck_x300 0.5769729373202513
 x301_v3_t2 obj 0.4472107803165668
 x301_v3_t2 one_v3 1.0
 x301_v3_t2 teammax_t2 1.0
 x301_v3_t2 teammin_t2 -1.0
 x301_v3_t2 slots_t2 -1.0
 x301_v3_t2 window_x301 1.0
 x301_v3_t2 bottleneck_x301 0.5769496151173514
 x302_v3_t2 obj 0.6699466028050988
 x302_v3_t2 one_v3 1.0
 x302_v3_t2 teammax_t2 1.0
 x302_v3_t2 teammin_t2 -1.0
 x302_v3_t2 slots_t2 -1.0
 x302_v3_t2 window_x302 1.0
 x302_v3_t2 bottleneck_x302 0.5984372844456594
 x303_v3_t2 obj 0.4472107803165668
 x303_v3_t2 one_v3 1.0
 x303_v3_t2 teammax_t2 1.0
 x303_v3_t2 teammin_t2 -1.0
 x303_v3_t2 slots_t2 -1.0
 x303_v3_t2 window_x303 1.0
 x303_v3_t2 bottleneck_x303 0.5769496151173514
 x304_v4_t2 obj 0.2823675600046206
 x304_v4_t2 one_v4 1.0
 x304_v4_t2 teammax_t2 1.0
 x304_v4_t2 teammin_t2 -1.0
 x304_v4_t2 slots_t2 -1.0
 x304_v4_t2 window_x304 1.0
 x304_v4_t2 bottleneck_x304 0.9240809731202774
 x305_v4_t2 obj 0.2823675600046206
 x305_v4_t2 one_v4 1.0
 x305_v4_t2 teammax_t2 1.0
 x305_v4_t2 teammin_t2 -1.0
 x305_v4_t2 slots_t2 -1.0
 x305_v4_t2 window_x305 1.0
 x305_v4_t2 bottleneck_x305 0.9240809731202774
 x306_v4_t2 obj 0.2823675600046206
 x306_v4_t2 one_v4 1.0
 x306_v4_t2 teammax_t2 1.0
 x306_v4_t2 teammin_t2 -1.0
 x306_v4_t2 slots_t2 -1.0
 x306_v4_t2 window_x306 1.0
 x306_v4_t2 bottleneck_x306 0.9240809731202774
 x307_v4_t2 obj 0.2823675600046206
 x307_v4_t2 one_v4 1.0
 x307_v4_t2 teammax_t2 1.0
 x307_v4_t2 teammin_t2 -1.0
 x307_v4_t2 slots_t2 -1.0
 x307_v4_t2 window_x307 1.0
 x307_v4_t2 bottleneck_x307 0.9240809731202774
 x308_v4_t2 obj 0.2823675600046206
 x308_v4_t2 one_v4 1.0
 x308_v4_t2 teammax_t2 1.0
 x308_v4_t2 teammin_t2 -1.0
 x308_v4_t2 slots_t2 -1.0
 x308_v4_t2 window_x308 1.0
 x308_v4_t2 bottleneck_x308 0.9240809731202774
 x309_v5_t2 obj 0.5627876997155943
 x309_v5_t2 one_v5 1.0
 x309_v5_t2 teammax_t2 1.0
 x309_v5_t2 teammin_t2 -1.0
 x309_v5_t2 slots_t2 -1.0
 x309_v5_t2 window_x309 1.0
 x309_v5_t2 bottleneck_x309 0.8608251841514878
 x310_v5_t2 obj 0.5627876997155943
 x310_v5_t2 one_v5 1.0
 x310_v5_t2 teammax_t2 1.0
 x310_v5_t2 teammin_t2 -1.0
 x310_v5_t2 slots_t2 -1.0
 x310_v5_t2 window_x310 1.0
 x310_v5_t2 bottleneck_x310 0.8608251841514878
 x311_v5_t2 obj 0.5627876997155943
 x311_v5_t2 one_v5 1.0
 x311_v5_t2 teammax_t2 1.0
 x311_v5_t2 teammin_t2 -1.0
 x311_v5_t2 slots_t2 -1.0
 x311_v5_t2 window_x311 1.0
 x311_v5_t2 bottleneck_x311 0.8608251841514878
 x312_v5_t2 obj 0.5627876997155943
 x312_v5_t2 one_v5 1.0
 x312_v5_t2 teammax_t2 1.0
 x312_v5_t2 teammin_t2 -1.0
 x312_v5_t2 slots_t2 -1.0
 x312_v5_t2 window_x312 1.0
 x312_v5_t2 bottleneck_x312 0.8608251841514878
 x313_v5_t2 obj 0.5627876997155943
 x313_v5_t2 one_v5 1.0
 x313_v5_t2 teammax_t2 1.0
 x313_v5_t2 teammin_t2 -1.0
 x313_v5_t2 slots_t2 -1.0
 x313_v5_t2 window_x313 1.0
 x313_v5_t2 bottleneck_x313 0.8608251841514878
 x314_v6_t2 obj 0.36859148307855355
 x314_v6_t2 one_v6 1.0
 x314_v6_t2 teammax_t2 1.0
 x314_v6_t2 teammin_t2 -1.0
 x314_v6_t2 slots_t2 -1.0
 x314_v6_t2 window_x314 1.0
 x314_v6_t2 bottleneck_x314 0.6246814752530054
 x315_v6_t2 obj 0.36859148307855355
 x315_v6_t2 one_v6 1.0
 x315_v6_t2 teammax_t2 1.0
 x315_v6_t2 teammin_t2 -1.0
 x315_v6_t2 slots_t2 -1.0
 x315_v6_t2 window_x315 1.0
 x315_v6_t2 bottleneck_x315 0.6246814752530054
 x316_v6_t2 obj 0.36859148307855355
 x316_v6_t2 one_v6 1.0
 x316_v6_t2 teammax_t2 1.0
 x316_v6_t2 teammin_t2 -1.0
 x316_v6_t2 slots_t2 -1.0
 x316_v6_t2 window_x316 1.0
 x316_v6_t2 bottleneck_x316 0.6246814752530054
 x317_v6_t2 obj 0.36859148307855355
 x317_v6_t2 one_v6 1.0
 x317_v6_t2 teammax_t2 1.0
 x317_v6_t2 teammin_t2 -1.0
 x317_v6_t2 slots_t2 -1.0
 x317_v6_t2 window_x317 1.0
 x317_v6_t2 bottleneck_x317 0.6246814752530054
 x318_v6_t2 obj 0.36859148307855355
 x318_v6_t2 one_v6 1.0
 x318_v6_t2 teammax_t2 1.0
 x318_v6_t2 teammin_t2 -1.0
 x318_v6_t2 slots_t2 -1.0
 x318_v6_t2 window_x318 1.0
 x318_v6_t2 bottleneck_x318 0.6246814752530054
 x319_v7_t2 obj 0.26749160443313375
 x319_v7_t2 one_v7 1.0
 x319_v7_t2 teammax_t2 1.0
 x319_v7_t2 teammin_t2 -1.0
 x319_v7_t2 slots_t2 -1.0
 x319_v7_t2 window_x319 1.0
 x319_v7_t2 bottleneck_x319 0.5146975918358404
 x320_v7_t2 obj 0.26749160443313375
 x320_v7_t2 one_v7 1.0
 x320_v7_t2 teammax_t2 1.0
 x320_v7_t2 teammin_t2 -1.0
 x320_v7_t2 slots_t2 -1.0
 x320_v7_t2 window_x320 1.0
 x320_v7_t2 bottleneck_x320 0.5146975918358404
 x321_v7_t2 obj 0.26749160443313375
 x321_v7_t2 one_v7 1.0
 x321_v7_t2 teammax_t2 1.0
 x321_v7_t2 teammin_t2 -1.0
 x321_v7_t2 slots_t2 -1.0
 x321_v7_t2 window_x321 1.0
 x321_v7_t2 bottleneck_x321 0.5146975918358404
 x322_v7_t2 obj 0.26749160443313375
 x322_v7_t2 one_v7 1.0
 x322_v7_t2 teammax_t2 1.0
 x322_v7_t2 teammin_t2 -1.0
 x322_v7_t2 slots_t2 -1.0
 x322_v7_t2 window_x322 1.0
 x322_v7_t2 bottleneck_x322 0.5146975918358404
 x323_v7_t2 obj 0.26749160443313375
 x323_v7_t2 one_v7 1.0
 x323_v7_t2 teammax_t2 1.0
 x323_v7_t2 teammin_t2 -1.0
 x323_v7_t2 slots_t2 -1.0
 x323_v7_t2 window_x323 1.0
 x323_v7_t2 bottleneck_x323 0.5146975918358404
 y0 obj -3.3333333333333335
 y0 teammax_t0 -3.0
 y0 teammin_t0 2.0
 y0 tot_t0 -1.0
 y1 obj -3.3333333333333335
 y1 teammax_t1 -4.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -3.3333333333333335
 y2 teammax_t2 -4.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t0_1 obj -1.0
 z_t0_1 slots_t0 1.0
 z_t0_2 obj -0.5
 z_t0_2 slots_t0 1.0
 z_t0_3 obj -0.3333333333333333
 z_t0_3 slots_t0 1.0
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
 tot_t0_0 window_x204 -1.0
 tot_t0_0 window_x205 -1.0
 tot_t0_0 window_x206 -1.0
 tot_t0_0 window_x207 -1.0
 tot_t0_0 window_x208 -1.0
 tot_t0_0 window_x209 -1.0
 tot_t0_0 window_x210 -1.0
 tot_t0_0 window_x211 -1.0
 tot_t0_0 window_x212 -1.0
 tot_t0_0 window_x213 -1.0
 tot_t0_0 window_x214 -1.0
 tot_t0_0 window_x215 -1.0
 tot_t0_0 window_x216 -1.0
 tot_t0_0 window_x217 -1.0
 tot_t0_0 window_x218 -1.0
 tot_t0_0 window_x219 -1.0
 tot_t0_0 window_x220 -1.0
 tot_t0_0 window_x221 -1.0
 tot_t0_0 window_x222 -1.0
 tot_t0_0 window_x223 -1.0
 tot_t0_0 window_x224 -1.0
 tot_t0_0 window_x225 -1.0
 tot_t0_0 window_x226 -1.0
 tot_t0_0 window_x227 -1.0
 tot_t0_0 window_x228 -1.0
 tot_t0_0 window_x229 -1.0
 tot_t0_0 window_x230 -1.0
 tot_t0_0 window_x231 -1.0
 tot_t0_0 window_x232 -1.0
 tot_t0_0 window_x233 -1.0
 tot_t0_0 window_x234 -1.0
 tot_t0_0 window_x235 -1.0
 tot_t0_0 window_x236 -1.0
 tot_t0_0 window_x237 -1.0
 tot_t0_0 window_x238 -1.0
 tot_t0_0 window_x239 -1.0
 tot_t0_0 window_x240 -1.0
 tot_t0_0 window_x241 -1.0
 tot_t0_0 window_x242 -1.0
 tot_t0_0 window_x243 -1.0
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
 tot_t1_0 window_x244 -1.0
 tot_t1_0 window_x245 -1.0
 tot_t1_0 window_x246 -1.0
 tot_t1_0 window_x247 -1.0
 tot_t1_0 window_x248 -1.0
 tot_t1_0 window_x249 -1.0
 tot_t1_0 window_x250 -1.0
 tot_t1_0 window_x251 -1.0
 tot_t1_0 window_x252 -1.0
 tot_t1_0 window_x253 -1.0
 tot_t1_0 window_x254 -1.0
 tot_t1_0 window_x255 -1.0
 tot_t1_0 window_x256 -1.0
 tot_t1_0 window_x257 -1.0
 tot_t1_0 window_x258 -1.0
 tot_t1_0 window_x259 -1.0
 tot_t1_0 window_x260 -1.0
 tot_t1_0 window_x261 -1.0
 tot_t1_0 window_x262 -1.0
 tot_t1_0 window_x263 -1.0
 tot_t1_0 window_x264 -1.0
 tot_t1_0 window_x265 -1.0
 tot_t1_0 window_x266 -1.0
 tot_t1_0 window_x267 -1.0
 tot_t1_0 window_x268 -1.0
 tot_t1_0 window_x269 -1.0
 tot_t1_0 window_x270 -1.0
 tot_t1_0 window_x271 -1.0
 tot_t1_0 window_x272 -1.0
 tot_t1_0 window_x273 -1.0
 tot_t1_0 window_x274 -1.0
 tot_t1_0 window_x275 -1.0
 tot_t1_0 window_x276 -1.0
 tot_t1_0 window_x277 -1.0
 tot_t1_0 window_x278 -1.0
 tot_t1_0 window_x279 -1.0
 tot_t1_0 window_x280 -1.0
 tot_t1_0 window_x281 -1.0
 tot_t1_0 window_x282 -1.0
 tot_t1_0 window_x283 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t2_1 obj -1.0
 z_t2_1 slots_t2 1.0
 z_t2_2 obj -0.5
 z_t2_2 slots_t2 1.0
 z_t2_3 obj -0.3333333333333333
 z_t2_3 slots_t2 1.0
 z_t2_4 obj -0.25
 z_t2_4 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t2_0 window_x178 -1.0
 tot_t2_0 window_x179 -1.0
 tot_t2_0 window_x180 -1.0
 tot_t2_0 window_x181 -1.0
 tot_t2_0 window_x182 -1.0
 tot_t2_0 window_x183 -1.0
 tot_t2_0 window_x184 -1.0
 tot_t2_0 window_x185 -1.0
 tot_t2_0 window_x186 -1.0
 tot_t2_0 window_x187 -1.0
 tot_t2_0 window_x188 -1.0
 tot_t2_0 window_x189 -1.0
 tot_t2_0 window_x190 -1.0
 tot_t2_0 window_x191 -1.0
 tot_t2_0 window_x192 -1.0
 tot_t2_0 window_x193 -1.0
 tot_t2_0 window_x194 -1.0
 tot_t2_0 window_x195 -1.0
 tot_t2_0 window_x196 -1.0
 tot_t2_0 window_x197 -1.0
 tot_t2_0 window_x198 -1.0
 tot_t2_0 window_x199 -1.0
 tot_t2_0 window_x200 -1.0
 tot_t2_0 window_x201 -1.0
 tot_t2_0 window_x202 -1.0
 tot_t2_0 window_x203 -1.0
 tot_t2_0 window_x284 -1.0
 tot_t2_0 window_x285 -1.0
 tot_t2_0 window_x286 -1.0
 tot_t2_0 window_x287 -1.0
 tot_t2_0 window_x288 -1.0
 tot_t2_0 window_x289 -1.0
 tot_t2_0 window_x290 -1.0
 tot_t2_0 window_x291 -1.0
 tot_t2_0 window_x292 -1.0
 tot_t2_0 window_x293 -1.0
 tot_t2_0 window_x294 -1.0
 tot_t2_0 window_x295 -1.0
 tot_t2_0 window_x296 -1.0
 tot_t2_0 window_x297 -1.0
 tot_t2_0 window_x298 -1.0
 tot_t2_0 window_x299 -1.0
 tot_t2_0 window_x300 -1.0
 tot_t2_0 window_x301 -1.0
 tot_t2_0 window_x302 -1.0
 tot_t2_0 window_x303 -1.0
 tot_t2_0 window_x304 -1.0
 tot_t2_0 window_x305 -1.0
 tot_t2_0 window_x306 -1.0
 tot_t2_0 window_x307 -1.0
 tot_t2_0 window_x308 -1.0
 tot_t2_0 window_x309 -1.0
 tot_t2_0 window_x310 -1.0
 tot_t2_0 window_x311 -1.0
 tot_t2_0 window_x312 -1.0
 tot_t2_0 window_x313 -1.0
 tot_t2_0 window_x314 -1.0
 tot_t2_0 window_x315 -1.0
 tot_t2_0 window_x316 -1.0
 tot_t2_0 window_x317 -1.0
 tot_t2_0 window_x318 -1.0
 tot_t2_0 window_x319 -1.0
 tot_t2_0 window_x320 -1.0
 tot_t2_0 window_x321 -1.0
 tot_t2_0 window_x322 -1.0
 tot_t2_0 window_x323 -1.0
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
 bottleneck bottleneck_x300 -1.0
 bottleneck bottleneck_x301 -1.0
 bottleneck bottleneck_x302 -1.0
 bottleneck bottleneck_x303 -1.0
 bottleneck bottleneck_x304 -1.0
 bottleneck bottleneck_x305 -1.0
 bottleneck bottleneck_x306 -1.0
 bottleneck bottleneck_x307 -1.0
 bottleneck bottleneck_x308 -1.0
 bottleneck bottleneck_x309 -1.0
 bottleneck bottleneck_x310 -1.0
 bottleneck bottleneck_x311 -1.0
 bottleneck bottleneck_x312 -1.0
 bottleneck bottleneck_x313 -1.0
 bottleneck bottleneck_x314 -1.0
 bottleneck bottleneck_x315 -1.0
 bottleneck bottleneck_x316 -1.0
 bottleneck bottleneck_x317 -1.0
 bottleneck bottleneck_x318 -1.0
 bottleneck bottleneck_x319 -1.0
 bottleneck bottleneck_x320 -1.0
 bottleneck bottleneck_x321 -1.0
 bottleneck bottleneck_x322 -1.0
 bottleneck bottleneck_x323 -1.0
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
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v4_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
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
 BV bnd x55_v7_t0
 BV bnd x56_v7_t0
 BV bnd x57_v7_t0
 BV bnd x58_v7_t0
 BV bnd x59_v7_t0
 BV bnd x60_v7_t0
 BV bnd x61_v7_t0
 BV bnd x62_v7_t0
 BV bnd x63_v0_t1
 BV bnd x64_v0_t1
 BV bnd x65_v0_t1
 BV bnd x66_v0_t1
 BV bnd x67_v0_t1
 BV bnd x68_v0_t1
 BV bnd x69_v0_t1
 BV bnd x70_v0_t1
 BV bnd x71_v0_t1
 BV bnd x72_v1_t1
 BV bnd x73_v1_t1
 BV bnd x74_v1_t1
 BV bnd x75_v1_t1
 BV bnd x76_v1_t1
 BV bnd x77_v1_t1
 BV bnd x78_v1_t1
 BV bnd x79_v1_t1
 BV bnd x80_v1_t1
 BV bnd x81_v1_t1
 BV bnd x82_v2_t1
 BV bnd x83_v2_t1
 BV bnd x84_v2_t1
 BV bnd x85_v2_t1
 BV bnd x86_v2_t1
 BV bnd x87_v2_t1
 BV bnd x88_v2_t1
 BV bnd x89_v2_t1
 BV bnd x90_v2_t1
 BV bnd x91_v2_t1
 BV bnd x92_v3_t1
 BV bnd x93_v3_t1
 BV bnd x94_v3_t1
 BV bnd x95_v3_t1
 BV bnd x96_v3_t1
 BV bnd x97_v3_t1
 BV bnd x98_v3_t1
 BV bnd x99_v3_t1
 BV bnd x100_v3_t1
 BV bnd x101_v4_t1
 BV bnd x102_v4_t1
 BV bnd x103_v4_t1
 BV bnd x104_v4_t1
 BV bnd x105_v4_t1
 BV bnd x106_v4_t1
 BV bnd x107_v4_t1
 BV bnd x108_v5_t1
 BV bnd x109_v5_t1
 BV bnd x110_v5_t1
 BV bnd x111_v5_t1
 BV bnd x112_v5_t1
 BV bnd x113_v5_t1
 BV bnd x114_v5_t1
 BV bnd x115_v5_t1
 BV bnd x116_v6_t1
 BV bnd x117_v6_t1
 BV bnd x118_v6_t1
 BV bnd x119_v6_t1
 BV bnd x120_v6_t1
 BV bnd x121_v6_t1
 BV bnd x122_v6_t1
 BV bnd x123_v6_t1
 BV bnd x124_v7_t1
 BV bnd x125_v7_t1
 BV bnd x126_v7_t1
 BV bnd x127_v7_t1
 BV bnd x128_v7_t1
 BV bnd x129_v7_t1
 BV bnd x130_v7_t1
 BV bnd x131_v7_t1
 BV bnd x132_v7_t1
 BV bnd x133_v0_t2
 BV bnd x134_v0_t2
 BV bnd x135_v0_t2
 BV bnd x136_v0_t2
 BV bnd x137_v0_t2
 BV bnd x138_v0_t2
 BV bnd x139_v0_t2
 BV bnd x140_v0_t2
 BV bnd x141_v0_t2
 BV bnd x142_v1_t2
 BV bnd x143_v1_t2
 BV bnd x144_v1_t2
 BV bnd x145_v1_t2
 BV bnd x146_v1_t2
 BV bnd x147_v1_t2
 BV bnd x148_v1_t2
 BV bnd x149_v1_t2
 BV bnd x150_v1_t2
 BV bnd x151_v1_t2
 BV bnd x152_v2_t2
 BV bnd x153_v2_t2
 BV bnd x154_v2_t2
 BV bnd x155_v2_t2
 BV bnd x156_v2_t2
 BV bnd x157_v2_t2
 BV bnd x158_v2_t2
 BV bnd x159_v2_t2
 BV bnd x160_v2_t2
 BV bnd x161_v3_t2
 BV bnd x162_v3_t2
 BV bnd x163_v3_t2
 BV bnd x164_v3_t2
 BV bnd x165_v3_t2
 BV bnd x166_v3_t2
 BV bnd x167_v3_t2
 BV bnd x168_v3_t2
 BV bnd x169_v3_t2
 BV bnd x170_v4_t2
 BV bnd x171_v4_t2
 BV bnd x172_v4_t2
 BV bnd x173_v4_t2
 BV bnd x174_v4_t2
 BV bnd x175_v4_t2
 BV bnd x176_v4_t2
 BV bnd x177_v5_t2
 BV bnd x178_v5_t2
 BV bnd x179_v5_t2
 BV bnd x180_v5_t2
 BV bnd x181_v5_t2
 BV bnd x182_v5_t2
 BV bnd x183_v5_t2
 BV bnd x184_v5_t2
 BV bnd x185_v5_t2
 BV bnd x186_v5_t2
 BV bnd x187_v6_t2
 BV bnd x188_v6_t2
 BV bnd x189_v6_t2
 BV bnd x190_v6_t2
 BV bnd x191_v6_t2
 BV bnd x192_v6_t2
 BV bnd x193_v6_t2
 BV bnd x194_v6_t2
 BV bnd x195_v7_t2
 BV bnd x196_v7_t2
 BV bnd x197_v7_t2
 BV bnd x198_v7_t2
 BV bnd x199_v7_t2
 BV bnd x200_v7_t2
 BV bnd x201_v7_t2
 BV bnd x202_v7_t2
 BV bnd x203_v7_t2
 BV bnd x204_v0_t0
 BV bnd x205_v0_t0
 BV bnd x206_v0_t0
 BV bnd x207_v0_t0
 BV bnd x208_v0_t0
 BV bnd x209_v1_t0
 BV bnd x210_v1_t0
 BV bnd x211_v1_t0
 BV bnd x212_v1_t0
 BV bnd x213_v1_t0
 BV bnd x214_v2_t0
 BV bnd x215_v2_t0
 BV bnd x216_v2_t0
 BV bnd x217_v2_t0
 BV bnd x218_v2_t0
 BV bnd x219_v3_t0
 BV bnd x220_v3_t0
 BV bnd x221_v3_t0
 BV bnd x222_v3_t0
 BV bnd x223_v3_t0
 BV bnd x224_v4_t0
 BV bnd x225_v4_t0
 BV bnd x226_v4_t0
 BV bnd x227_v4_t0
 BV bnd x228_v4_t0
 BV bnd x229_v5_t0
 BV bnd x230_v5_t0
 BV bnd x231_v5_t0
 BV bnd x232_v5_t0
 BV bnd x233_v5_t0
 BV bnd x234_v6_t0
 BV bnd x235_v6_t0
 BV bnd x236_v6_t0
 BV bnd x237_v6_t0
 BV bnd x238_v6_t0
 BV bnd x239_v7_t0
 BV bnd x240_v7_t0
 BV bnd x241_v7_t0
 BV bnd x242_v7_t0
 BV bnd x243_v7_t0
 BV bnd x244_v0_t1
 BV bnd x245_v0_t1
 BV bnd x246_v0_t1
 BV bnd x247_v0_t1
 BV bnd x248_v0_t1
 BV bnd x249_v1_t1
 BV bnd x250_v1_t1
 BV bnd x251_v1_t1
 BV bnd x252_v1_t1
 BV bnd x253_v1_t1
 BV bnd x254_v2_t1
 BV bnd x255_v2_t1
 BV bnd x256_v2_t1
 BV bnd x257_v2_t1
 BV bnd x258_v2_t1
 BV bnd x259_v3_t1
 BV bnd x260_v3_t1
 BV bnd x261_v3_t1
 BV bnd x262_v3_t1
 BV bnd x263_v3_t1
 BV bnd x264_v4_t1
 BV bnd x265_v4_t1
 BV bnd x266_v4_t1
 BV bnd x267_v4_t1
 BV bnd x268_v4_t1
 BV bnd x269_v5_t1
 BV bnd x270_v5_t1
 BV bnd x271_v5_t1
 BV bnd x272_v5_t1
 BV bnd x273_v5_t1
 BV bnd x274_v6_t1
 BV bnd x275_v6_t1
 BV bnd x276_v6_t1
 BV bnd x277_v6_t1
 BV bnd x278_v6_t1
 BV bnd x279_v7_t1
 BV bnd x280_v7_t1
 BV bnd x281_v7_t1
 BV bnd x282_v7_t1
 BV bnd x283_v7_t1
 BV bnd x284_v0_t2
 BV bnd x285_v0_t2
 BV bnd x286_v0_t2
 BV bnd x287_v0_t2
 BV bnd x288_v0_t2
 BV bnd x289_v1_t2
 BV bnd x290_v1_t2
 BV bnd x291_v1_t2
 BV bnd x292_v1_t2
 BV bnd x293_v1_t2
 BV bnd x294_v2_t2
 BV bnd x295_v2_t2
 BV bnd x296_v2_t2
 BV bnd x297_v2_t2
 BV bnd x298_v2_t2
 BV bnd x299_v3_t2
 BV bnd x300_v3_t2
 BV bnd x301_v3_t2
 BV bnd x302_v3_t2
 BV bnd x303_v3_t2
 BV bnd x304_v4_t2
 BV bnd x305_v4_t2
 BV bnd x306_v4_t2
 BV bnd x307_v4_t2
 BV bnd x308_v4_t2
 BV bnd x309_v5_t2
 BV bnd x310_v5_t2
 BV bnd x311_v5_t2
 BV bnd x312_v5_t2
 BV bnd x313_v5_t2
 BV bnd x314_v6_t2
 BV bnd x315_v6_t2
 BV bnd x316_v6_t2
 BV bnd x317_v6_t2
 BV bnd x318_v6_t2
 BV bnd x319_v7_t2
 BV bnd x320_v7_t2
 BV bnd x321_v7_t2
 BV bnd x322_v7_t2
 BV bnd x323_v7_t2
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 LO bnd y2 1.0
 UP bnd y2 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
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
 BV bnd tot_t2_0
ENDATA
