NAME teams-4-minmax-arrival
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.0382277545356203
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.5402038753255939
 x1_v0_t0 obj 0.07820451825459614
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.4885245481378728
 x2_v0_t0 obj 0.08633184693045219
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.49521445900585215
 x3_v0_t0 obj 0.08909347409822305
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.4948660820513884
 x4_v0_t0 obj 0.09258839950265296
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.4944682907742026
 x5_v0_t0 obj 0.09491838830633609
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.49422562601062026
 x6_v0_t0 obj 0.07882651406574871
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.49631510032516446
 x7_v0_t0 obj 0.08442214534534571
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.4954324005354861
 x8_v1_t0 obj 0.1508559278224307
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.5193487090669638
 x9_v1_t0 obj 0.17125421786581402
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.5156067261433673
 x10_v1_t0 obj 0.17397540410986573
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.527320091428664
 x11_v1_t0 obj 0.18339628020866644
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.5269322036568771
 x12_v1_t0 obj 0.16087970963074405
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.5173098439966899
 x13_v1_t0 obj 0.1462092247361537
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.5204696721423242
 x14_v1_t0 obj 0.15511301951983303
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.5184264599520553
 x15_v1_t0 obj 0.17155257175918312
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.5155556225859556
 x16_v1_t0 obj 0.147057715942156
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.5202544294404692
 x17_v1_t0 obj 0.16367781928162756
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.5168147600049869
 x18_v2_t0 obj 0.6016232604746401
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.555086056592039
 x19_v2_t0 obj 0.4869754600649831
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.40445632820069416
 x20_v2_t0 obj 0.508801312510187
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.40674562331243386
 x21_v2_t0 obj 0.49844877014593353
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.40568492828484165
 x22_v2_t0 obj 0.6288803256806517
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.5544579830038844
 x23_v2_t0 obj 0.6117705487160354
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.5548512562792067
 x24_v2_t0 obj 0.6125403970489827
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.5548335052521015
 x25_v2_t0 obj 0.5065835945007496
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.40652180469779436
 x26_v2_t0 obj 0.4946850783872907
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x26_v2_t0 bottleneck_x26 0.558855371684046
 x27_v2_t0 obj 0.49736705264920367
 x27_v2_t0 one_v2 1.0
 x27_v2_t0 teammax_t0 1.0
 x27_v2_t0 teammin_t0 -1.0
 x27_v2_t0 slots_t0 -1.0
 x27_v2_t0 window_x27 1.0
 x27_v2_t0 bottleneck_x27 0.5587712910619532
 x28_v2_t0 obj 0.5478095301382951
 x28_v2_t0 one_v2 1.0
 x28_v2_t0 teammax_t0 1.0
 x28_v2_t0 teammin_t0 -1.0
 x28_v2_t0 slots_t0 -1.0
 x28_v2_t0 window_x28 1.0
 x28_v2_t0 bottleneck_x28 0.5572830388439035
 x29_v2_t0 obj 0.5338735549123157
 x29_v2_t0 one_v2 1.0
 x29_v2_t0 teammax_t0 1.0
 x29_v2_t0 teammin_t0 -1.0
 x29_v2_t0 slots_t0 -1.0
 x29_v2_t0 window_x29 1.0
 x29_v2_t0 bottleneck_x29 0.5576687608650278
 x30_v3_t0 obj 0.2768542229501777
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.6695616607365489
 x31_v3_t0 obj 0.15321799674387046
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.8734536101624985
 x32_v3_t0 obj 0.2770892450343699
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.6695895685702908
 x33_v3_t0 obj 0.29002365492164117
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.6596988106887667
 x34_v3_t0 obj 0.25873805666660965
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.6619306218903467
 x35_v3_t0 obj 1.0
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x35_v3_t0 bottleneck_x35 0.999954969955123
 x36_v3_t0 obj 0.2598891072482636
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x36_v3_t0 bottleneck_x36 0.6617695084259559
 x37_v3_t0 obj 0.2596347955633867
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x37_v3_t0 bottleneck_x37 0.6618027931518883
 x38_v3_t0 obj 0.2941797274444888
 x38_v3_t0 one_v3 1.0
 x38_v3_t0 teammax_t0 1.0
 x38_v3_t0 teammin_t0 -1.0
 x38_v3_t0 slots_t0 -1.0
 x38_v3_t0 window_x38 1.0
 x38_v3_t0 bottleneck_x38 0.6595352903954841
 x39_v3_t0 obj 0.25555192514223063
 x39_v3_t0 one_v3 1.0
 x39_v3_t0 teammax_t0 1.0
 x39_v3_t0 teammin_t0 -1.0
 x39_v3_t0 slots_t0 -1.0
 x39_v3_t0 window_x39 1.0
 x39_v3_t0 bottleneck_x39 0.662466828889518
 x40_v0_t1 obj 0.02515014993623737
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.3845608384715514
 x41_v0_t1 obj 0.08206288640695883
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.33616158316856326
 x42_v0_t1 obj 0.08206288640695883
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.33616158316856326
 x43_v0_t1 obj 0.08206288640695883
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x43_v0_t1 bottleneck_x43 0.33616158316856326
 x44_v0_t1 obj 0.08206288640695883
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x44_v0_t1 bottleneck_x44 0.33616158316856326
 x45_v0_t1 obj 0.08206288640695883
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x45_v0_t1 bottleneck_x45 0.33616158316856326
 x46_v0_t1 obj 0.08206288640695883
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x46_v0_t1 bottleneck_x46 0.33616158316856326
 x47_v0_t1 obj 0.08206288640695883
 x47_v0_t1 one_v0 1.0
 x47_v0_t1 teammax_t1 1.0
 x47_v0_t1 teammin_t1 -1.0
 x47_v0_t1 slots_t1 -1.0
 x47_v0_t1 window_x47 1.0
 x47_v0_t1 bottleneck_x47 0.33616158316856326
 x48_v1_t1 obj 0.1066180332044257
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x48_v1_t1 bottleneck_x48 0.3632005087826513
 x49_v1_t1 obj 0.1066180332044257
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x49_v1_t1 bottleneck_x49 0.3632005087826513
 x50_v1_t1 obj 0.1066180332044257
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x50_v1_t1 bottleneck_x50 0.3632005087826513
 x51_v1_t1 obj 0.15785671463949388
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x51_v1_t1 bottleneck_x51 0.35772830189728855
 x52_v1_t1 obj 0.1066180332044257
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x52_v1_t1 bottleneck_x52 0.3632005087826513
 x53_v1_t1 obj 0.1066180332044257
 x53_v1_t1 one_v1 1.0
 x53_v1_t1 teammax_t1 1.0
 x53_v1_t1 teammin_t1 -1.0
 x53_v1_t1 slots_t1 -1.0
 x53_v1_t1 window_x53 1.0
 x53_v1_t1 bottleneck_x53 0.3632005087826513
 x54_v1_t1 obj 0.1066180332044257
 x54_v1_t1 one_v1 1.0
 x54_v1_t1 teammax_t1 1.0
 x54_v1_t1 teammin_t1 -1.0
 x54_v1_t1 slots_t1 -1.0
 x54_v1_t1 window_x54 1.0
 x54_v1_t1 bottleneck_x54 0.3632005087826513
 x55_v1_t1 obj 0.1066180332044257
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x55_v1_t1 bottleneck_x55 0.3632005087826513
 x56_v1_t1 obj 0.14342124695112932
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x56_v1_t1 bottleneck_x56 0.3579038731908402
 x57_v1_t1 obj 0.1066180332044257
 x57_v1_t1 one_v1 1.0
 x57_v1_t1 teammax_t1 1.0
 x57_v1_t1 teammin_t1 -1.0
 x57_v1_t1 slots_t1 -1.0
 x57_v1_t1 window_x57 1.0
 x57_v1_t1 bottleneck_x57 0.3632005087826513
 x58_v2_t1 obj 0.12129784758581355
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x58_v2_t1 bottleneck_x58 0.4047885317348824
 x59_v2_t1 obj 0.12129784758581355
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x59_v2_t1 bottleneck_x59 0.4047885317348824
 x60_v2_t1 obj 0.12129784758581355
 x60_v2_t1 one_v2 1.0
 x60_v2_t1 teammax_t1 1.0
 x60_v2_t1 teammin_t1 -1.0
 x60_v2_t1 slots_t1 -1.0
 x60_v2_t1 window_x60 1.0
 x60_v2_t1 bottleneck_x60 0.4047885317348824
 x61_v2_t1 obj 0.12129784758581355
 x61_v2_t1 one_v2 1.0
 x61_v2_t1 teammax_t1 1.0
 x61_v2_t1 teammin_t1 -1.0
 x61_v2_t1 slots_t1 -1.0
 x61_v2_t1 window_x61 1.0
 x61_v2_t1 bottleneck_x61 0.4047885317348824
 x62_v2_t1 obj 0.12129784758581355
 x62_v2_t1 one_v2 1.0
 x62_v2_t1 teammax_t1 1.0
 x62_v2_t1 teammin_t1 -1.0
 x62_v2_t1 slots_t1 -1.0
 x62_v2_t1 window_x62 1.0
 x62_v2_t1 bottleneck_x62 0.4047885317348824
 x63_v2_t1 obj 0.12129784758581355
 x63_v2_t1 one_v2 1.0
 x63_v2_t1 teammax_t1 1.0
 x63_v2_t1 teammin_t1 -1.0
 x63_v2_t1 slots_t1 -1.0
 x63_v2_t1 window_x63 1.0
 x63_v2_t1 bottleneck_x63 0.4047885317348824
 x64_v2_t1 obj 0.12129784758581355
 x64_v2_t1 one_v2 1.0
 x64_v2_t1 teammax_t1 1.0
 x64_v2_t1 teammin_t1 -1.0
 x64_v2_t1 slots_t1 -1.0
 x64_v2_t1 window_x64 1.0
 x64_v2_t1 bottleneck_x64 0.4047885317348824
 x65_v2_t1 obj 0.12129784758581355
 x65_v2_t1 one_v2 1.0
 x65_v2_t1 teammax_t1 1.0
 x65_v2_t1 teammin_t1 -1.0
 x65_v2_t1 slots_t1 -1.0
 x65_v2_t1 window_x65 1.0
 x65_v2_t1 bottleneck_x65 0.4047885317348824
 x66_v2_t1 obj 0.12129784758581355
 x66_v2_t1 one_v2 1.0
 x66_v2_t1 teammax_t1 1.0
 x66_v2_t1 teammin_t1 -1.0
 x66_v2_t1 slots_t1 -1.0
 x66_v2_t1 window_x66 1.0
 x66_v2_t1 bottleneck_x66 0.4047885317348824
 x67_v2_t1 obj 0.12129784758581355
 x67_v2_t1 one_v2 1.0
 x67_v2_t1 teammax_t1 1.0
 x67_v2_t1 teammin_t1 -1.0
 x67_v2_t1 slots_t1 -1.0
 x67_v2_t1 window_x67 1.0
 x67_v2_t1 bottleneck_x67 0.4047885317348824
 x68_v3_t1 obj 0.4547273770625325
 x68_v3_t1 one_v3 1.0
 x68_v3_t1 teammax_t1 1.0
 x68_v3_t1 teammin_t1 -1.0
 x68_v3_t1 slots_t1 -1.0
 x68_v3_t1 window_x68 1.0
 x68_v3_t1 bottleneck_x68 0.7638090068691326
 x69_v3_t1 obj 0.14460410999579235
 x69_v3_t1 one_v3 1.0
 x69_v3_t1 teammax_t1 1.0
 x69_v3_t1 teammin_t1 -1.0
 x69_v3_t1 slots_t1 -1.0
 x69_v3_t1 window_x69 1.0
 x69_v3_t1 bottleneck_x69 0.6411025113745538
 x70_v3_t1 obj 0.5269812787331137
 x70_v3_t1 one_v3 1.0
 x70_v3_t1 teammax_t1 1.0
 x70_v3_t1 teammin_t1 -1.0
 x70_v3_t1 slots_t1 -1.0
 x70_v3_t1 window_x70 1.0
 x70_v3_t1 bottleneck_x70 0.7595326897019282
 x71_v3_t1 obj 0.373513645335477
 x71_v3_t1 one_v3 1.0
 x71_v3_t1 teammax_t1 1.0
 x71_v3_t1 teammin_t1 -1.0
 x71_v3_t1 slots_t1 -1.0
 x71_v3_t1 window_x71 1.0
 x71_v3_t1 bottleneck_x71 0.7663791645436073
 x72_v3_t1 obj 0.11938353787081199
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x72_v3_t1 bottleneck_x72 0.6481032792028656
 x73_v3_t1 obj 0.12283666866494942
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x73_v3_t1 bottleneck_x73 0.6766863584500058
 x74_v3_t1 obj 0.8964305104040364
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x74_v3_t1 bottleneck_x74 0.7673023160478781
 x75_v3_t1 obj 0.12234103230596231
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x75_v3_t1 bottleneck_x75 0.6764052698128068
 x76_v3_t1 obj 0.4565970796971531
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x76_v3_t1 bottleneck_x76 0.7660853063786012
 x77_v3_t1 obj 0.36198874823180427
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x77_v3_t1 bottleneck_x77 0.7709799842958106
 x78_v0_t2 obj 0.04069821771225687
 x78_v0_t2 one_v0 1.0
 x78_v0_t2 teammax_t2 1.0
 x78_v0_t2 teammin_t2 -1.0
 x78_v0_t2 slots_t2 -1.0
 x78_v0_t2 window_x78 1.0
 x78_v0_t2 bottleneck_x78 0.6034877055807736
 x79_v0_t2 obj 0.09807196011945998
 x79_v0_t2 one_v0 1.0
 x79_v0_t2 teammax_t2 1.0
 x79_v0_t2 teammin_t2 -1.0
 x79_v0_t2 slots_t2 -1.0
 x79_v0_t2 window_x79 1.0
 x79_v0_t2 bottleneck_x79 0.5466460865103769
 x80_v0_t2 obj 0.08863725441231411
 x80_v0_t2 one_v0 1.0
 x80_v0_t2 teammax_t2 1.0
 x80_v0_t2 teammin_t2 -1.0
 x80_v0_t2 slots_t2 -1.0
 x80_v0_t2 window_x80 1.0
 x80_v0_t2 bottleneck_x80 0.5584775624585668
 x81_v0_t2 obj 0.09138482155289687
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x81_v0_t2 bottleneck_x81 0.5581236231852019
 x82_v0_t2 obj 0.08912245172158785
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x82_v0_t2 bottleneck_x82 0.5584064844741136
 x83_v0_t2 obj 0.08588460133708235
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x83_v0_t2 bottleneck_x83 0.5588437451755286
 x84_v0_t2 obj 0.08598413232573886
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x84_v0_t2 bottleneck_x84 0.5588232399795648
 x85_v0_t2 obj 0.08673132004145682
 x85_v0_t2 one_v0 1.0
 x85_v0_t2 teammax_t2 1.0
 x85_v0_t2 teammin_t2 -1.0
 x85_v0_t2 slots_t2 -1.0
 x85_v0_t2 window_x85 1.0
 x85_v0_t2 bottleneck_x85 0.5586994596325149
 x86_v1_t2 obj 0.1802721565349103
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x86_v1_t2 bottleneck_x86 0.548409032477022
 x87_v1_t2 obj 0.17492160369545304
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x87_v1_t2 bottleneck_x87 0.5457825201150155
 x88_v1_t2 obj 0.14740811138535834
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x88_v1_t2 bottleneck_x88 0.6037136267275055
 x89_v1_t2 obj 0.17958708037908827
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x89_v1_t2 bottleneck_x89 0.5481812580599658
 x90_v1_t2 obj 0.17803110978925638
 x90_v1_t2 one_v1 1.0
 x90_v1_t2 teammax_t2 1.0
 x90_v1_t2 teammin_t2 -1.0
 x90_v1_t2 slots_t2 -1.0
 x90_v1_t2 window_x90 1.0
 x90_v1_t2 bottleneck_x90 0.5476053901945291
 x91_v1_t2 obj 0.1818356757718721
 x91_v1_t2 one_v1 1.0
 x91_v1_t2 teammax_t2 1.0
 x91_v1_t2 teammin_t2 -1.0
 x91_v1_t2 slots_t2 -1.0
 x91_v1_t2 window_x91 1.0
 x91_v1_t2 bottleneck_x91 0.5488876073794111
 x92_v1_t2 obj 0.17918712068967563
 x92_v1_t2 one_v1 1.0
 x92_v1_t2 teammax_t2 1.0
 x92_v1_t2 teammin_t2 -1.0
 x92_v1_t2 slots_t2 -1.0
 x92_v1_t2 window_x92 1.0
 x92_v1_t2 bottleneck_x92 0.5480418873063251
 x93_v1_t2 obj 0.18248875131343054
 x93_v1_t2 one_v1 1.0
 x93_v1_t2 teammax_t2 1.0
 x93_v1_t2 teammin_t2 -1.0
 x93_v1_t2 slots_t2 -1.0
 x93_v1_t2 window_x93 1.0
 x93_v1_t2 bottleneck_x93 0.549073901563359
 x94_v1_t2 obj 0.18135508867385186
 x94_v1_t2 one_v1 1.0
 x94_v1_t2 teammax_t2 1.0
 x94_v1_t2 teammin_t2 -1.0
 x94_v1_t2 slots_t2 -1.0
 x94_v1_t2 window_x94 1.0
 x94_v1_t2 bottleneck_x94 0.548745792526508
 x95_v1_t2 obj 0.1774654967874583
 x95_v1_t2 one_v1 1.0
 x95_v1_t2 teammax_t2 1.0
 x95_v1_t2 teammin_t2 -1.0
 x95_v1_t2 slots_t2 -1.0
 x95_v1_t2 window_x95 1.0
 x95_v1_t2 bottleneck_x95 0.5473680294306694
 x96_v2_t2 obj 0.684977637932381
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x96_v2_t2 bottleneck_x96 0.6278969058174735
 x97_v2_t2 obj 0.2223937142479891
 x97_v2_t2 one_v2 1.0
 x97_v2_t2 teammax_t2 1.0
 x97_v2_t2 teammin_t2 -1.0
 x97_v2_t2 slots_t2 -1.0
 x97_v2_t2 window_x97 1.0
 x97_v2_t2 bottleneck_x97 0.39764418963771486
 x98_v2_t2 obj 0.5182936294820638
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x98_v2_t2 bottleneck_x98 0.5539609197235498
 x99_v2_t2 obj 0.5072431504934551
 x99_v2_t2 one_v2 1.0
 x99_v2_t2 teammax_t2 1.0
 x99_v2_t2 teammin_t2 -1.0
 x99_v2_t2 slots_t2 -1.0
 x99_v2_t2 window_x99 1.0
 x99_v2_t2 bottleneck_x99 0.553158141388446
 x100_v2_t2 obj 0.7186307767756336
 x100_v2_t2 one_v2 1.0
 x100_v2_t2 teammax_t2 1.0
 x100_v2_t2 teammin_t2 -1.0
 x100_v2_t2 slots_t2 -1.0
 x100_v2_t2 window_x100 1.0
 x100_v2_t2 bottleneck_x100 0.6272470364700469
 x101_v2_t2 obj 0.6974214757243935
 x101_v2_t2 one_v2 1.0
 x101_v2_t2 teammax_t2 1.0
 x101_v2_t2 teammin_t2 -1.0
 x101_v2_t2 slots_t2 -1.0
 x101_v2_t2 window_x101 1.0
 x101_v2_t2 bottleneck_x101 0.6276533639292409
 x102_v2_t2 obj 0.6985189241943157
 x102_v2_t2 one_v2 1.0
 x102_v2_t2 teammax_t2 1.0
 x102_v2_t2 teammin_t2 -1.0
 x102_v2_t2 slots_t2 -1.0
 x102_v2_t2 window_x102 1.0
 x102_v2_t2 bottleneck_x102 0.6276320865456778
 x103_v2_t2 obj 0.5161559887165253
 x103_v2_t2 one_v2 1.0
 x103_v2_t2 teammax_t2 1.0
 x103_v2_t2 teammin_t2 -1.0
 x103_v2_t2 slots_t2 -1.0
 x103_v2_t2 window_x103 1.0
 x103_v2_t2 bottleneck_x103 0.5538023385723074
 x104_v2_t2 obj 0.4740175285136308
 x104_v2_t2 one_v2 1.0
 x104_v2_t2 teammax_t2 1.0
 x104_v2_t2 teammin_t2 -1.0
 x104_v2_t2 slots_t2 -1.0
 x104_v2_t2 window_x104 1.0
 x104_v2_t2 bottleneck_x104 0.550278928538585
 x105_v2_t2 obj 0.4719415368851978
 x105_v2_t2 one_v2 1.0
 x105_v2_t2 teammax_t2 1.0
 x105_v2_t2 teammin_t2 -1.0
 x105_v2_t2 slots_t2 -1.0
 x105_v2_t2 window_x105 1.0
 x105_v2_t2 bottleneck_x105 0.5500376579232706
 x106_v2_t2 obj 0.4807469544406049
 x106_v2_t2 one_v2 1.0
 x106_v2_t2 teammax_t2 1.0
 x106_v2_t2 teammin_t2 -1.0
 x106_v2_t2 slots_t2 -1.0
 x106_v2_t2 window_x106 1.0
 x106_v2_t2 bottleneck_x106 0.5510058415598987
 x107_v2_t2 obj 0.48884053704461466
 x107_v2_t2 one_v2 1.0
 x107_v2_t2 teammax_t2 1.0
 x107_v2_t2 teammin_t2 -1.0
 x107_v2_t2 slots_t2 -1.0
 x107_v2_t2 window_x107 1.0
 x107_v2_t2 bottleneck_x107 0.5517919758247692
 x108_v3_t2 obj 0.2890689904859958
 x108_v3_t2 one_v3 1.0
 x108_v3_t2 teammax_t2 1.0
 x108_v3_t2 teammin_t2 -1.0
 x108_v3_t2 slots_t2 -1.0
 x108_v3_t2 window_x108 1.0
 x108_v3_t2 bottleneck_x108 0.8380850962716753
 x109_v3_t2 obj 0.8519859946626229
 x109_v3_t2 one_v3 1.0
 x109_v3_t2 teammax_t2 1.0
 x109_v3_t2 teammin_t2 -1.0
 x109_v3_t2 slots_t2 -1.0
 x109_v3_t2 window_x109 1.0
 x109_v3_t2 bottleneck_x109 0.6889280531533769
 x110_v3_t2 obj 0.2893308882777793
 x110_v3_t2 one_v3 1.0
 x110_v3_t2 teammax_t2 1.0
 x110_v3_t2 teammin_t2 -1.0
 x110_v3_t2 slots_t2 -1.0
 x110_v3_t2 window_x110 1.0
 x110_v3_t2 bottleneck_x110 0.8381349674329194
 x111_v3_t2 obj 0.27714245898946666
 x111_v3_t2 one_v3 1.0
 x111_v3_t2 teammax_t2 1.0
 x111_v3_t2 teammin_t2 -1.0
 x111_v3_t2 slots_t2 -1.0
 x111_v3_t2 window_x111 1.0
 x111_v3_t2 bottleneck_x111 0.8354936449048356
 x112_v3_t2 obj 0.14284306183039538
 x112_v3_t2 one_v3 1.0
 x112_v3_t2 teammax_t2 1.0
 x112_v3_t2 teammin_t2 -1.0
 x112_v3_t2 slots_t2 -1.0
 x112_v3_t2 window_x112 1.0
 x112_v3_t2 bottleneck_x112 0.9878981640142548
 x113_v3_t2 obj 0.1618158847181026
 x113_v3_t2 one_v3 1.0
 x113_v3_t2 teammax_t2 1.0
 x113_v3_t2 teammin_t2 -1.0
 x113_v3_t2 slots_t2 -1.0
 x113_v3_t2 window_x113 1.0
 x113_v3_t2 bottleneck_x113 1.0
 x114_v3_t2 obj 0.2581393849425493
 x114_v3_t2 one_v3 1.0
 x114_v3_t2 teammax_t2 1.0
 x114_v3_t2 teammin_t2 -1.0
 x114_v3_t2 slots_t2 -1.0
 x114_v3_t2 window_x114 1.0
 x114_v3_t2 bottleneck_x114 0.8227126968774774
 x115_v3_t2 obj 0.2574540546114574
 x115_v3_t2 one_v3 1.0
 x115_v3_t2 teammax_t2 1.0
 x115_v3_t2 teammin_t2 -1.0
 x115_v3_t2 slots_t2 -1.0
 x115_v3_t2 window_x115 1.0
 x115_v3_t2 bottleneck_x115 0.82394925021369
 x116_v3_t2 obj 0.2574249527650298
 x116_v3_t2 one_v3 1.0
 x116_v3_t2 teammax_t2 1.0
 x116_v3_t2 teammin_t2 -1.0
 x116_v3_t2 slots_t2 -1.0
 x116_v3_t2 window_x116 1.0
 x116_v3_t2 bottleneck_x116 0.8240378000260997
 x117_v3_t2 obj 0.27441041369237623
 x117_v3_t2 one_v3 1.0
 x117_v3_t2 teammax_t2 1.0
 x117_v3_t2 teammin_t2 -1.0
 x117_v3_t2 slots_t2 -1.0
 x117_v3_t2 window_x117 1.0
 x117_v3_t2 bottleneck_x117 0.8347800364150657
 x118_v3_t2 obj 0.27826269824726335
 x118_v3_t2 one_v3 1.0
 x118_v3_t2 teammax_t2 1.0
 x118_v3_t2 teammin_t2 -1.0
 x118_v3_t2 slots_t2 -1.0
 x118_v3_t2 window_x118 1.0
 x118_v3_t2 bottleneck_x118 0.8357709073527966
 x119_v0_t0 obj 0.10240892924088818
 x119_v0_t0 one_v0 1.0
 x119_v0_t0 teammax_t0 1.0
 x119_v0_t0 teammin_t0 -1.0
 x119_v0_t0 slots_t0 -1.0
 x119_v0_t0 window_x119 1.0
 x119_v0_t0 bottleneck_x119 0.5948551559999102
 x120_v0_t0 obj 0.09594312287367919
 x120_v0_t0 one_v0 1.0
 x120_v0_t0 teammax_t0 1.0
 x120_v0_t0 teammin_t0 -1.0
 x120_v0_t0 slots_t0 -1.0
 x120_v0_t0 window_x120 1.0
 x120_v0_t0 bottleneck_x120 0.5589261962885073
 x121_v0_t0 obj 0.10240892924088818
 x121_v0_t0 one_v0 1.0
 x121_v0_t0 teammax_t0 1.0
 x121_v0_t0 teammin_t0 -1.0
 x121_v0_t0 slots_t0 -1.0
 x121_v0_t0 window_x121 1.0
 x121_v0_t0 bottleneck_x121 0.5948551559999102
 x122_v0_t0 obj 0.09594312287367919
 x122_v0_t0 one_v0 1.0
 x122_v0_t0 teammax_t0 1.0
 x122_v0_t0 teammin_t0 -1.0
 x122_v0_t0 slots_t0 -1.0
 x122_v0_t0 window_x122 1.0
 x122_v0_t0 bottleneck_x122 0.5589261962885073
 x123_v0_t0 obj 0.10240892924088818
 x123_v0_t0 one_v0 1.0
 x123_v0_t0 teammax_t0 1.0
 x123_v0_t0 teammin_t0 -1.0
 x123_v0_t0 slots_t0 -1.0
 x123_v0_t0 window_x123 1.0
 x123_v0_t0 bottleneck_x123 0.5948551559999102
 x124_v1_t0 obj 0.04071622661373461
 x124_v1_t0 one_v1 1.0
 x124_v1_t0 teammax_t0 1.0
 x124_v1_t0 teammin_t0 -1.0
 x124_v1_t0 slots_t0 -1.0
 x124_v1_t0 window_x124 1.0
 x124_v1_t0 bottleneck_x124 0.724596902509604
 x125_v1_t0 obj 0.04071622661373461
 x125_v1_t0 one_v1 1.0
 x125_v1_t0 teammax_t0 1.0
 x125_v1_t0 teammin_t0 -1.0
 x125_v1_t0 slots_t0 -1.0
 x125_v1_t0 window_x125 1.0
 x125_v1_t0 bottleneck_x125 0.724596902509604
 x126_v1_t0 obj 0.16484974098253252
 x126_v1_t0 one_v1 1.0
 x126_v1_t0 teammax_t0 1.0
 x126_v1_t0 teammin_t0 -1.0
 x126_v1_t0 slots_t0 -1.0
 x126_v1_t0 window_x126 1.0
 x126_v1_t0 bottleneck_x126 0.49960684934673033
 x127_v1_t0 obj 0.16484974098253252
 x127_v1_t0 one_v1 1.0
 x127_v1_t0 teammax_t0 1.0
 x127_v1_t0 teammin_t0 -1.0
 x127_v1_t0 slots_t0 -1.0
 x127_v1_t0 window_x127 1.0
 x127_v1_t0 bottleneck_x127 0.49960684934673033
 x128_v1_t0 obj 0.04071622661373461
 x128_v1_t0 one_v1 1.0
 x128_v1_t0 teammax_t0 1.0
 x128_v1_t0 teammin_t0 -1.0
 x128_v1_t0 slots_t0 -1.0
 x128_v1_t0 window_x128 1.0
 x128_v1_t0 bottleneck_x128 0.724596902509604
 x129_v2_t0 obj 0.20201917926640756
 x129_v2_t0 one_v2 1.0
 x129_v2_t0 teammax_t0 1.0
 x129_v2_t0 teammin_t0 -1.0
 x129_v2_t0 slots_t0 -1.0
 x129_v2_t0 window_x129 1.0
 x129_v2_t0 bottleneck_x129 0.5574066777426854
 x130_v2_t0 obj 0.2864550869009793
 x130_v2_t0 one_v2 1.0
 x130_v2_t0 teammax_t0 1.0
 x130_v2_t0 teammin_t0 -1.0
 x130_v2_t0 slots_t0 -1.0
 x130_v2_t0 window_x130 1.0
 x130_v2_t0 bottleneck_x130 0.4389175369373992
 x131_v2_t0 obj 0.2001454262502938
 x131_v2_t0 one_v2 1.0
 x131_v2_t0 teammax_t0 1.0
 x131_v2_t0 teammin_t0 -1.0
 x131_v2_t0 slots_t0 -1.0
 x131_v2_t0 window_x131 1.0
 x131_v2_t0 bottleneck_x131 0.5658825151283674
 x132_v2_t0 obj 0.7868663768327057
 x132_v2_t0 one_v2 1.0
 x132_v2_t0 teammax_t0 1.0
 x132_v2_t0 teammin_t0 -1.0
 x132_v2_t0 slots_t0 -1.0
 x132_v2_t0 window_x132 1.0
 x132_v2_t0 bottleneck_x132 0.47577096964717747
 x133_v2_t0 obj 0.2870941513477332
 x133_v2_t0 one_v2 1.0
 x133_v2_t0 teammax_t0 1.0
 x133_v2_t0 teammin_t0 -1.0
 x133_v2_t0 slots_t0 -1.0
 x133_v2_t0 window_x133 1.0
 x133_v2_t0 bottleneck_x133 0.4389175369373992
 x134_v3_t0 obj 0.32426779742352607
 x134_v3_t0 one_v3 1.0
 x134_v3_t0 teammax_t0 1.0
 x134_v3_t0 teammin_t0 -1.0
 x134_v3_t0 slots_t0 -1.0
 x134_v3_t0 window_x134 1.0
 x134_v3_t0 bottleneck_x134 0.7333426134747711
 x135_v3_t0 obj 0.3417045136417993
 x135_v3_t0 one_v3 1.0
 x135_v3_t0 teammax_t0 1.0
 x135_v3_t0 teammin_t0 -1.0
 x135_v3_t0 slots_t0 -1.0
 x135_v3_t0 window_x135 1.0
 x135_v3_t0 bottleneck_x135 0.7425596937751429
 x136_v3_t0 obj 0.23665191980570427
 x136_v3_t0 one_v3 1.0
 x136_v3_t0 teammax_t0 1.0
 x136_v3_t0 teammin_t0 -1.0
 x136_v3_t0 slots_t0 -1.0
 x136_v3_t0 window_x136 1.0
 x136_v3_t0 bottleneck_x136 0.6984162945549596
 x137_v3_t0 obj 0.22426691255668435
 x137_v3_t0 one_v3 1.0
 x137_v3_t0 teammax_t0 1.0
 x137_v3_t0 teammin_t0 -1.0
 x137_v3_t0 slots_t0 -1.0
 x137_v3_t0 window_x137 1.0
 x137_v3_t0 bottleneck_x137 0.7105843891446011
 x138_v3_t0 obj 0.3219299037520448
 x138_v3_t0 one_v3 1.0
 x138_v3_t0 teammax_t0 1.0
 x138_v3_t0 teammin_t0 -1.0
 x138_v3_t0 slots_t0 -1.0
 x138_v3_t0 window_x138 1.0
 x138_v3_t0 bottleneck_x138 0.7451532065531804
 x139_v0_t1 obj 0.08206288640695883
 x139_v0_t1 one_v0 1.0
 x139_v0_t1 teammax_t1 1.0
 x139_v0_t1 teammin_t1 -1.0
 x139_v0_t1 slots_t1 -1.0
 x139_v0_t1 window_x139 1.0
 x139_v0_t1 bottleneck_x139 0.33616158316856326
 x140_v0_t1 obj 0.08206288640695883
 x140_v0_t1 one_v0 1.0
 x140_v0_t1 teammax_t1 1.0
 x140_v0_t1 teammin_t1 -1.0
 x140_v0_t1 slots_t1 -1.0
 x140_v0_t1 window_x140 1.0
 x140_v0_t1 bottleneck_x140 0.33616158316856326
 x141_v0_t1 obj 0.08206288640695883
 x141_v0_t1 one_v0 1.0
 x141_v0_t1 teammax_t1 1.0
 x141_v0_t1 teammin_t1 -1.0
 x141_v0_t1 slots_t1 -1.0
 x141_v0_t1 window_x141 1.0
 x141_v0_t1 bottleneck_x141 0.33616158316856326
 x142_v0_t1 obj 0.08206288640695883
 x142_v0_t1 one_v0 1.0
 x142_v0_t1 teammax_t1 1.0
 x142_v0_t1 teammin_t1 -1.0
 x142_v0_t1 slots_t1 -1.0
 x142_v0_t1 window_x142 1.0
 x142_v0_t1 bottleneck_x142 0.33616158316856326
 x143_v0_t1 obj 0.08206288640695883
 x143_v0_t1 one_v0 1.0
 x143_v0_t1 teammax_t1 1.0
 x143_v0_t1 teammin_t1 -1.0
 x143_v0_t1 slots_t1 -1.0
 x143_v0_t1 window_x143 1.0
 x143_v0_t1 bottleneck_x143 0.33616158316856326
 x144_v1_t1 obj 0.1066180332044257
 x144_v1_t1 one_v1 1.0
 x144_v1_t1 teammax_t1 1.0
 x144_v1_t1 teammin_t1 -1.0
 x144_v1_t1 slots_t1 -1.0
 x144_v1_t1 window_x144 1.0
 x144_v1_t1 bottleneck_x144 0.3632005087826513
 x145_v1_t1 obj 0.1066180332044257
 x145_v1_t1 one_v1 1.0
 x145_v1_t1 teammax_t1 1.0
 x145_v1_t1 teammin_t1 -1.0
 x145_v1_t1 slots_t1 -1.0
 x145_v1_t1 window_x145 1.0
 x145_v1_t1 bottleneck_x145 0.3632005087826513
 x146_v1_t1 obj 0.1066180332044257
 x146_v1_t1 one_v1 1.0
 x146_v1_t1 teammax_t1 1.0
 x146_v1_t1 teammin_t1 -1.0
 x146_v1_t1 slots_t1 -1.0
 x146_v1_t1 window_x146 1.0
 x146_v1_t1 bottleneck_x146 0.3632005087826513
 x147_v1_t1 obj 0.1066180332044257
 x147_v1_t1 one_v1 1.0
 x147_v1_t1 teammax_t1 1.0
 x147_v1_t1 teammin_t1 -1.0
 x147_v1_t1 slots_t1 -1.0
 x147_v1_t1 window_x147 1.0
 x147_v1_t1 bottleneck_x147 0.3632005087826513
 x148_v1_t1 obj 0.1066180332044257
 x148_v1_t1 one_v1 1.0
 x148_v1_t1 teammax_t1 1.0
 x148_v1_t1 teammin_t1 -1.0
 x148_v1_t1 slots_t1 -1.0
 x148_v1_t1 window_x148 1.0
 x148_v1_t1 bottleneck_x148 0.3632005087826513
 x149_v2_t1 obj 0.12129784758581355
 x149_v2_t1 one_v2 1.0
 x149_v2_t1 teammax_t1 1.0
 x149_v2_t1 teammin_t1 -1.0
 x149_v2_t1 slots_t1 -1.0
 x149_v2_t1 window_x149 1.0
 x149_v2_t1 bottleneck_x149 0.4047885317348824
 x150_v2_t1 obj 0.8829710912532572
 x150_v2_t1 one_v2 1.0
 x150_v2_t1 teammax_t1 1.0
 x150_v2_t1 teammin_t1 -1.0
 x150_v2_t1 slots_t1 -1.0
 x150_v2_t1 window_x150 1.0
 x150_v2_t1 bottleneck_x150 0.4012373189397619
 x151_v2_t1 obj 0.12129784758581355
 x151_v2_t1 one_v2 1.0
 x151_v2_t1 teammax_t1 1.0
 x151_v2_t1 teammin_t1 -1.0
 x151_v2_t1 slots_t1 -1.0
 x151_v2_t1 window_x151 1.0
 x151_v2_t1 bottleneck_x151 0.4047885317348824
 x152_v2_t1 obj 0.12129784758581355
 x152_v2_t1 one_v2 1.0
 x152_v2_t1 teammax_t1 1.0
 x152_v2_t1 teammin_t1 -1.0
 x152_v2_t1 slots_t1 -1.0
 x152_v2_t1 window_x152 1.0
 x152_v2_t1 bottleneck_x152 0.4047885317348824
 x153_v2_t1 obj 0.8829710912532572
 x153_v2_t1 one_v2 1.0
 x153_v2_t1 teammax_t1 1.0
 x153_v2_t1 teammin_t1 -1.0
 x153_v2_t1 slots_t1 -1.0
 x153_v2_t1 window_x153 1.0
 x153_v2_t1 bottleneck_x153 0.4012373189397619
 x154_v3_t1 obj 0.13311325562930929
 x154_v3_t1 one_v3 1.0
 x154_v3_t1 teammax_t1 1.0
 x154_v3_t1 teammin_t1 -1.0
 x154_v3_t1 slots_t1 -1.0
 x154_v3_t1 window_x154 1.0
 x154_v3_t1 bottleneck_x154 0.6535598649023585
 x155_v3_t1 obj 0.12072824838028934
 x155_v3_t1 one_v3 1.0
 x155_v3_t1 teammax_t1 1.0
 x155_v3_t1 teammin_t1 -1.0
 x155_v3_t1 slots_t1 -1.0
 x155_v3_t1 window_x155 1.0
 x155_v3_t1 bottleneck_x155 0.6657279594919999
 x156_v3_t1 obj 0.13399480535803676
 x156_v3_t1 one_v3 1.0
 x156_v3_t1 teammax_t1 1.0
 x156_v3_t1 teammin_t1 -1.0
 x156_v3_t1 slots_t1 -1.0
 x156_v3_t1 window_x156 1.0
 x156_v3_t1 bottleneck_x156 0.6725266242991921
 x157_v3_t1 obj 0.12152177331555611
 x157_v3_t1 one_v3 1.0
 x157_v3_t1 teammax_t1 1.0
 x157_v3_t1 teammin_t1 -1.0
 x157_v3_t1 slots_t1 -1.0
 x157_v3_t1 window_x157 1.0
 x157_v3_t1 bottleneck_x157 0.6836549471975869
 x158_v3_t1 obj 0.1447402508575564
 x158_v3_t1 one_v3 1.0
 x158_v3_t1 teammax_t1 1.0
 x158_v3_t1 teammin_t1 -1.0
 x158_v3_t1 slots_t1 -1.0
 x158_v3_t1 window_x158 1.0
 x158_v3_t1 bottleneck_x158 0.6726989563927678
 x159_v0_t2 obj 0.09591014093833926
 x159_v0_t2 one_v0 1.0
 x159_v0_t2 teammax_t2 1.0
 x159_v0_t2 teammin_t2 -1.0
 x159_v0_t2 slots_t2 -1.0
 x159_v0_t2 window_x159 1.0
 x159_v0_t2 bottleneck_x159 0.6347294870068807
 x160_v0_t2 obj 0.09591014093833926
 x160_v0_t2 one_v0 1.0
 x160_v0_t2 teammax_t2 1.0
 x160_v0_t2 teammin_t2 -1.0
 x160_v0_t2 slots_t2 -1.0
 x160_v0_t2 window_x160 1.0
 x160_v0_t2 bottleneck_x160 0.6347294870068807
 x161_v0_t2 obj 0.17017900923907195
 x161_v0_t2 one_v0 1.0
 x161_v0_t2 teammax_t2 1.0
 x161_v0_t2 teammin_t2 -1.0
 x161_v0_t2 slots_t2 -1.0
 x161_v0_t2 window_x161 1.0
 x161_v0_t2 bottleneck_x161 0.6519093863789451
 x162_v0_t2 obj 0.17017900923907195
 x162_v0_t2 one_v0 1.0
 x162_v0_t2 teammax_t2 1.0
 x162_v0_t2 teammin_t2 -1.0
 x162_v0_t2 slots_t2 -1.0
 x162_v0_t2 window_x162 1.0
 x162_v0_t2 bottleneck_x162 0.6519093863789451
 x163_v0_t2 obj 0.21072341581318757
 x163_v0_t2 one_v0 1.0
 x163_v0_t2 teammax_t2 1.0
 x163_v0_t2 teammin_t2 -1.0
 x163_v0_t2 slots_t2 -1.0
 x163_v0_t2 window_x163 1.0
 x163_v0_t2 bottleneck_x163 0.6647636766253162
 x164_v1_t2 obj 0.16480969148961977
 x164_v1_t2 one_v1 1.0
 x164_v1_t2 teammax_t2 1.0
 x164_v1_t2 teammin_t2 -1.0
 x164_v1_t2 slots_t2 -1.0
 x164_v1_t2 window_x164 1.0
 x164_v1_t2 bottleneck_x164 0.5887871913683462
 x165_v1_t2 obj 0.16480969148961977
 x165_v1_t2 one_v1 1.0
 x165_v1_t2 teammax_t2 1.0
 x165_v1_t2 teammin_t2 -1.0
 x165_v1_t2 slots_t2 -1.0
 x165_v1_t2 window_x165 1.0
 x165_v1_t2 bottleneck_x165 0.5887871913683462
 x166_v1_t2 obj 0.16480969148961977
 x166_v1_t2 one_v1 1.0
 x166_v1_t2 teammax_t2 1.0
 x166_v1_t2 teammin_t2 -1.0
 x166_v1_t2 slots_t2 -1.0
 x166_v1_t2 window_x166 1.0
 x166_v1_t2 bottleneck_x166 0.5887871913683462
 x167_v1_t2 obj 0.2549933172833666
 x167_v1_t2 one_v1 1.0
 x167_v1_t2 teammax_t2 1.0
 x167_v1_t2 teammin_t2 -1.0
 x167_v1_t2 slots_t2 -1.0
 x167_v1_t2 window_x167 1.0
 x167_v1_t2 bottleneck_x167 0.608998837688422
 x168_v1_t2 obj 0.2549933172833666
 x168_v1_t2 one_v1 1.0
 x168_v1_t2 teammax_t2 1.0
 x168_v1_t2 teammin_t2 -1.0
 x168_v1_t2 slots_t2 -1.0
 x168_v1_t2 window_x168 1.0
 x168_v1_t2 bottleneck_x168 0.608998837688422
 x169_v2_t2 obj 0.20789871431512363
 x169_v2_t2 one_v2 1.0
 x169_v2_t2 teammax_t2 1.0
 x169_v2_t2 teammin_t2 -1.0
 x169_v2_t2 slots_t2 -1.0
 x169_v2_t2 window_x169 1.0
 x169_v2_t2 bottleneck_x169 0.5468833845902193
 x170_v2_t2 obj 0.28641385948180453
 x170_v2_t2 one_v2 1.0
 x170_v2_t2 teammax_t2 1.0
 x170_v2_t2 teammin_t2 -1.0
 x170_v2_t2 slots_t2 -1.0
 x170_v2_t2 window_x170 1.0
 x170_v2_t2 bottleneck_x170 0.528097878959015
 x171_v2_t2 obj 0.2001041988311189
 x171_v2_t2 one_v2 1.0
 x171_v2_t2 teammax_t2 1.0
 x171_v2_t2 teammin_t2 -1.0
 x171_v2_t2 slots_t2 -1.0
 x171_v2_t2 window_x171 1.0
 x171_v2_t2 bottleneck_x171 0.5501629970345467
 x172_v2_t2 obj 0.7927459118814215
 x172_v2_t2 one_v2 1.0
 x172_v2_t2 teammax_t2 1.0
 x172_v2_t2 teammin_t2 -1.0
 x172_v2_t2 slots_t2 -1.0
 x172_v2_t2 window_x172 1.0
 x172_v2_t2 bottleneck_x172 0.4652476764947113
 x173_v2_t2 obj 0.28691461624787007
 x173_v2_t2 one_v2 1.0
 x173_v2_t2 teammax_t2 1.0
 x173_v2_t2 teammin_t2 -1.0
 x173_v2_t2 slots_t2 -1.0
 x173_v2_t2 window_x173 1.0
 x173_v2_t2 bottleneck_x173 0.528097878959015
 x174_v3_t2 obj 0.3316037310622912
 x174_v3_t2 one_v3 1.0
 x174_v3_t2 teammax_t2 1.0
 x174_v3_t2 teammin_t2 -1.0
 x174_v3_t2 slots_t2 -1.0
 x174_v3_t2 window_x174 1.0
 x174_v3_t2 bottleneck_x174 0.7186790082623182
 x175_v3_t2 obj 0.34904044728056444
 x175_v3_t2 one_v3 1.0
 x175_v3_t2 teammax_t2 1.0
 x175_v3_t2 teammin_t2 -1.0
 x175_v3_t2 slots_t2 -1.0
 x175_v3_t2 window_x175 1.0
 x175_v3_t2 bottleneck_x175 0.72789608856269
 x176_v3_t2 obj 0.23660048009003654
 x176_v3_t2 one_v3 1.0
 x176_v3_t2 teammax_t2 1.0
 x176_v3_t2 teammin_t2 -1.0
 x176_v3_t2 slots_t2 -1.0
 x176_v3_t2 window_x176 1.0
 x176_v3_t2 bottleneck_x176 0.8226839842572113
 x177_v3_t2 obj 0.22421547284101662
 x177_v3_t2 one_v3 1.0
 x177_v3_t2 teammax_t2 1.0
 x177_v3_t2 teammin_t2 -1.0
 x177_v3_t2 slots_t2 -1.0
 x177_v3_t2 window_x177 1.0
 x177_v3_t2 bottleneck_x177 0.8348520788468526
 x178_v3_t2 obj 0.321878464036377
 x178_v3_t2 one_v3 1.0
 x178_v3_t2 teammax_t2 1.0
 x178_v3_t2 teammin_t2 -1.0
 x178_v3_t2 slots_t2 -1.0
 x178_v3_t2 window_x178 1.0
 x178_v3_t2 bottleneck_x178 0.7232489600290041
 y0 obj -3.3333333333333335
 y0 teammax_t0 -4.0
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
 z_t0_4 obj -0.25
 z_t0_4 slots_t0 1.0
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
 tot_t0_0 window_x119 -1.0
 tot_t0_0 window_x120 -1.0
 tot_t0_0 window_x121 -1.0
 tot_t0_0 window_x122 -1.0
 tot_t0_0 window_x123 -1.0
 tot_t0_0 window_x124 -1.0
 tot_t0_0 window_x125 -1.0
 tot_t0_0 window_x126 -1.0
 tot_t0_0 window_x127 -1.0
 tot_t0_0 window_x128 -1.0
 tot_t0_0 window_x129 -1.0
 tot_t0_0 window_x130 -1.0
 tot_t0_0 window_x131 -1.0
 tot_t0_0 window_x132 -1.0
 tot_t0_0 window_x133 -1.0
 tot_t0_0 window_x134 -1.0
 tot_t0_0 window_x135 -1.0
 tot_t0_0 window_x136 -1.0
 tot_t0_0 window_x137 -1.0
 tot_t0_0 window_x138 -1.0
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
 tot_t1_0 window_x139 -1.0
 tot_t1_0 window_x140 -1.0
 tot_t1_0 window_x141 -1.0
 tot_t1_0 window_x142 -1.0
 tot_t1_0 window_x143 -1.0
 tot_t1_0 window_x144 -1.0
 tot_t1_0 window_x145 -1.0
 tot_t1_0 window_x146 -1.0
 tot_t1_0 window_x147 -1.0
 tot_t1_0 window_x148 -1.0
 tot_t1_0 window_x149 -1.0
 tot_t1_0 window_x150 -1.0
 tot_t1_0 window_x151 -1.0
 tot_t1_0 window_x152 -1.0
 tot_t1_0 window_x153 -1.0
 tot_t1_0 window_x154 -1.0
 tot_t1_0 window_x155 -1.0
 tot_t1_0 window_x156 -1.0
 tot_t1_0 window_x157 -1.0
 tot_t1_0 window_x158 -1.0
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
 tot_t2_0 window_x113 -1.0
 tot_t2_0 window_x114 -1.0
 tot_t2_0 window_x115 -1.0
 tot_t2_0 window_x116 -1.0
 tot_t2_0 window_x117 -1.0
 tot_t2_0 window_x118 -1.0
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
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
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
 BV bnd x17_v1_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v2_t0
 BV bnd x27_v2_t0
 BV bnd x28_v2_t0
 BV bnd x29_v2_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 BV bnd x38_v3_t0
 BV bnd x39_v3_t0
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v0_t1
 BV bnd x45_v0_t1
 BV bnd x46_v0_t1
 BV bnd x47_v0_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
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
 BV bnd x65_v2_t1
 BV bnd x66_v2_t1
 BV bnd x67_v2_t1
 BV bnd x68_v3_t1
 BV bnd x69_v3_t1
 BV bnd x70_v3_t1
 BV bnd x71_v3_t1
 BV bnd x72_v3_t1
 BV bnd x73_v3_t1
 BV bnd x74_v3_t1
 BV bnd x75_v3_t1
 BV bnd x76_v3_t1
 BV bnd x77_v3_t1
 BV bnd x78_v0_t2
 BV bnd x79_v0_t2
 BV bnd x80_v0_t2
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
 BV bnd x93_v1_t2
 BV bnd x94_v1_t2
 BV bnd x95_v1_t2
 BV bnd x96_v2_t2
 BV bnd x97_v2_t2
 BV bnd x98_v2_t2
 BV bnd x99_v2_t2
 BV bnd x100_v2_t2
 BV bnd x101_v2_t2
 BV bnd x102_v2_t2
 BV bnd x103_v2_t2
 BV bnd x104_v2_t2
 BV bnd x105_v2_t2
 BV bnd x106_v2_t2
 BV bnd x107_v2_t2
 BV bnd x108_v3_t2
 BV bnd x109_v3_t2
 BV bnd x110_v3_t2
 BV bnd x111_v3_t2
 BV bnd x112_v3_t2
 BV bnd x113_v3_t2
 BV bnd x114_v3_t2
 BV bnd x115_v3_t2
 BV bnd x116_v3_t2
 BV bnd x117_v3_t2
 BV bnd x118_v3_t2
 BV bnd x119_v0_t0
 BV bnd x120_v0_t0
 BV bnd x121_v0_t0
 BV bnd x122_v0_t0
 BV bnd x123_v0_t0
 BV bnd x124_v1_t0
 BV bnd x125_v1_t0
 BV bnd x126_v1_t0
 BV bnd x127_v1_t0
 BV bnd x128_v1_t0
 BV bnd x129_v2_t0
 BV bnd x130_v2_t0
 BV bnd x131_v2_t0
 BV bnd x132_v2_t0
 BV bnd x133_v2_t0
 BV bnd x134_v3_t0
 BV bnd x135_v3_t0
 BV bnd x136_v3_t0
 BV bnd x137_v3_t0
 BV bnd x138_v3_t0
 BV bnd x139_v0_t1
 BV bnd x140_v0_t1
 BV bnd x141_v0_t1
 BV bnd x142_v0_t1
 BV bnd x143_v0_t1
 BV bnd x144_v1_t1
 BV bnd x145_v1_t1
 BV bnd x146_v1_t1
 BV bnd x147_v1_t1
 BV bnd x148_v1_t1
 BV bnd x149_v2_t1
 BV bnd x150_v2_t1
 BV bnd x151_v2_t1
 BV bnd x152_v2_t1
 BV bnd x153_v2_t1
 BV bnd x154_v3_t1
 BV bnd x155_v3_t1
 BV bnd x156_v3_t1
 BV bnd x157_v3_t1
 BV bnd x158_v3_t1
 BV bnd x159_v0_t2
 BV bnd x160_v0_t2
 BV bnd x161_v0_t2
 BV bnd x162_v0_t2
 BV bnd x163_v0_t2
 BV bnd x164_v1_t2
 BV bnd x165_v1_t2
 BV bnd x166_v1_t2
 BV bnd x167_v1_t2
 BV bnd x168_v1_t2
 BV bnd x169_v2_t2
 BV bnd x170_v2_t2
 BV bnd x171_v2_t2
 BV bnd x172_v2_t2
 BV bnd x173_v2_t2
 BV bnd x174_v3_t2
 BV bnd x175_v3_t2
 BV bnd x176_v3_t2
 BV bnd x177_v3_t2
 BV bnd x178_v3_t2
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
