NAME cluttered-35-minmax-length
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
 L one_v8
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.9808528882852295
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.6172074155499152
 x1_v0_t0 obj 0.6930573492696765
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.618756462386122
 x2_v0_t0 obj 0.8842645145740354
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.6187030580418604
 x3_v0_t0 obj 0.9296480274188862
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.61798679232148
 x4_v0_t0 obj 0.9367376962167612
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.6178794127524125
 x5_v0_t0 obj 0.9084993585053227
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.6183129385366358
 x6_v0_t0 obj 0.9796795806547143
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.6172236627469954
 x7_v0_t0 obj 0.9789733672707353
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.6172336034315757
 x8_v1_t0 obj 0.232954761892076
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.8020777846504695
 x9_v1_t0 obj 0.357166805209934
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.7045820490269933
 x10_v1_t0 obj 0.29223919738082293
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.8596444356452976
 x11_v1_t0 obj 0.24986287519710465
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.8328361189863431
 x12_v1_t0 obj 0.23438633349491575
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.8149593833668352
 x13_v1_t0 obj 0.24947615848523416
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.7959896480425284
 x14_v1_t0 obj 0.32537278894084143
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.7955961602197227
 x15_v2_t0 obj 0.14723907784264337
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.5573976460247
 x16_v2_t0 obj 0.29152573634824963
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.5145983901413033
 x17_v2_t0 obj 0.14285134095237897
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.5893717721641453
 x18_v2_t0 obj 0.1441291360818282
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.5713736052456816
 x19_v2_t0 obj 0.1502687375796185
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.5527549898243375
 x20_v2_t0 obj 0.15718792199537848
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.5503548570262542
 x21_v2_t0 obj 0.16758566500941915
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.5531680664741102
 x22_v2_t0 obj 0.19580560048143017
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.5656402337318774
 x23_v2_t0 obj 0.14814464449113235
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.7665562726888041
 x24_v2_t0 obj 0.14351921967295242
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.6635677641280918
 x25_v2_t0 obj 0.14254863982953273
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.6157448567456181
 x26_v3_t0 obj 0.13357636655377678
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.6238737686777979
 x27_v3_t0 obj 0.17731655052741255
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.5909590506437482
 x28_v3_t0 obj 0.19686355238475994
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.7711942025623133
 x29_v3_t0 obj 0.14639682755106206
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.6784668706074445
 x30_v3_t0 obj 0.1393325847115861
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.6497570812124889
 x31_v3_t0 obj 0.1359981110853882
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.6337124186959301
 x32_v3_t0 obj 0.13443119353208363
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.6264757545982723
 x33_v3_t0 obj 0.13337417301548357
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.6258759451522127
 x34_v3_t0 obj 0.13363709659253506
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.6329124038227824
 x35_v3_t0 obj 0.1344719909821097
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x35_v3_t0 bottleneck_x35 0.6477831284564306
 x36_v3_t0 obj 0.13591049638982838
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x36_v3_t0 bottleneck_x36 0.6711244142911637
 x37_v3_t0 obj 0.13866090819927965
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x37_v3_t0 bottleneck_x37 0.7264624303009446
 x38_v4_t0 obj 0.6495926241364898
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.643605673905224
 x39_v4_t0 obj 0.48322575127546236
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.6362952538266764
 x40_v4_t0 obj 0.670417136477133
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x40_v4_t0 bottleneck_x40 0.6432512555393447
 x41_v4_t0 obj 0.6711694186956628
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x41_v4_t0 bottleneck_x41 0.6432384282528056
 x42_v4_t0 obj 0.6638594060330393
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x42_v4_t0 bottleneck_x42 0.643360642423671
 x43_v4_t0 obj 0.6563734588476021
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x43_v4_t0 bottleneck_x43 0.6434877269936301
 x44_v4_t0 obj 0.6671552815183606
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x44_v4_t0 bottleneck_x44 0.643304829779623
 x45_v4_t0 obj 0.6607277332453267
 x45_v4_t0 one_v4 1.0
 x45_v4_t0 teammax_t0 1.0
 x45_v4_t0 teammin_t0 -1.0
 x45_v4_t0 slots_t0 -1.0
 x45_v4_t0 window_x45 1.0
 x45_v4_t0 bottleneck_x45 0.6434129108600488
 x46_v5_t0 obj 0.17093525538207185
 x46_v5_t0 one_v5 1.0
 x46_v5_t0 teammax_t0 1.0
 x46_v5_t0 teammin_t0 -1.0
 x46_v5_t0 slots_t0 -1.0
 x46_v5_t0 window_x46 1.0
 x46_v5_t0 bottleneck_x46 0.5008103586762557
 x47_v5_t0 obj 0.23340496563326849
 x47_v5_t0 one_v5 1.0
 x47_v5_t0 teammax_t0 1.0
 x47_v5_t0 teammin_t0 -1.0
 x47_v5_t0 slots_t0 -1.0
 x47_v5_t0 window_x47 1.0
 x47_v5_t0 bottleneck_x47 0.46183635742943996
 x48_v5_t0 obj 0.22677162984080745
 x48_v5_t0 one_v5 1.0
 x48_v5_t0 teammax_t0 1.0
 x48_v5_t0 teammin_t0 -1.0
 x48_v5_t0 slots_t0 -1.0
 x48_v5_t0 window_x48 1.0
 x48_v5_t0 bottleneck_x48 0.5659351356555536
 x49_v5_t0 obj 0.18929511271046195
 x49_v5_t0 one_v5 1.0
 x49_v5_t0 teammax_t0 1.0
 x49_v5_t0 teammin_t0 -1.0
 x49_v5_t0 slots_t0 -1.0
 x49_v5_t0 window_x49 1.0
 x49_v5_t0 bottleneck_x49 0.502789962013465
 x50_v5_t0 obj 0.1764609525497284
 x50_v5_t0 one_v5 1.0
 x50_v5_t0 teammax_t0 1.0
 x50_v5_t0 teammin_t0 -1.0
 x50_v5_t0 slots_t0 -1.0
 x50_v5_t0 window_x50 1.0
 x50_v5_t0 bottleneck_x50 0.4964368802240107
 x51_v5_t0 obj 0.17291629357305516
 x51_v5_t0 one_v5 1.0
 x51_v5_t0 teammax_t0 1.0
 x51_v5_t0 teammin_t0 -1.0
 x51_v5_t0 slots_t0 -1.0
 x51_v5_t0 window_x51 1.0
 x51_v5_t0 bottleneck_x51 0.5133042699334541
 x52_v5_t0 obj 0.17629097569481517
 x52_v5_t0 one_v5 1.0
 x52_v5_t0 teammax_t0 1.0
 x52_v5_t0 teammin_t0 -1.0
 x52_v5_t0 slots_t0 -1.0
 x52_v5_t0 window_x52 1.0
 x52_v5_t0 bottleneck_x52 0.5265238144087389
 x53_v5_t0 obj 0.18276890270746587
 x53_v5_t0 one_v5 1.0
 x53_v5_t0 teammax_t0 1.0
 x53_v5_t0 teammin_t0 -1.0
 x53_v5_t0 slots_t0 -1.0
 x53_v5_t0 window_x53 1.0
 x53_v5_t0 bottleneck_x53 0.5484147063127217
 x54_v5_t0 obj 0.193555266733753
 x54_v5_t0 one_v5 1.0
 x54_v5_t0 teammax_t0 1.0
 x54_v5_t0 teammin_t0 -1.0
 x54_v5_t0 slots_t0 -1.0
 x54_v5_t0 window_x54 1.0
 x54_v5_t0 bottleneck_x54 0.5825978768072544
 x55_v5_t0 obj 0.225146892996519
 x55_v5_t0 one_v5 1.0
 x55_v5_t0 teammax_t0 1.0
 x55_v5_t0 teammin_t0 -1.0
 x55_v5_t0 slots_t0 -1.0
 x55_v5_t0 window_x55 1.0
 x55_v5_t0 bottleneck_x55 0.6563706360157637
 x56_v6_t0 obj 0.20109425567964126
 x56_v6_t0 one_v6 1.0
 x56_v6_t0 teammax_t0 1.0
 x56_v6_t0 teammin_t0 -1.0
 x56_v6_t0 slots_t0 -1.0
 x56_v6_t0 window_x56 1.0
 x56_v6_t0 bottleneck_x56 0.701298302862304
 x57_v6_t0 obj 0.7950871655494803
 x57_v6_t0 one_v6 1.0
 x57_v6_t0 teammax_t0 1.0
 x57_v6_t0 teammin_t0 -1.0
 x57_v6_t0 slots_t0 -1.0
 x57_v6_t0 window_x57 1.0
 x57_v6_t0 bottleneck_x57 0.5312422191907096
 x58_v6_t0 obj 0.2125945694457884
 x58_v6_t0 one_v6 1.0
 x58_v6_t0 teammax_t0 1.0
 x58_v6_t0 teammin_t0 -1.0
 x58_v6_t0 slots_t0 -1.0
 x58_v6_t0 window_x58 1.0
 x58_v6_t0 bottleneck_x58 0.6965056741516574
 x59_v6_t0 obj 0.22522226742345744
 x59_v6_t0 one_v6 1.0
 x59_v6_t0 teammax_t0 1.0
 x59_v6_t0 teammin_t0 -1.0
 x59_v6_t0 slots_t0 -1.0
 x59_v6_t0 window_x59 1.0
 x59_v6_t0 bottleneck_x59 0.6974182910167213
 x60_v6_t0 obj 0.2476855167208202
 x60_v6_t0 one_v6 1.0
 x60_v6_t0 teammax_t0 1.0
 x60_v6_t0 teammin_t0 -1.0
 x60_v6_t0 slots_t0 -1.0
 x60_v6_t0 window_x60 1.0
 x60_v6_t0 bottleneck_x60 0.7022424198311173
 x61_v6_t0 obj 0.3044571573353761
 x61_v6_t0 one_v6 1.0
 x61_v6_t0 teammax_t0 1.0
 x61_v6_t0 teammin_t0 -1.0
 x61_v6_t0 slots_t0 -1.0
 x61_v6_t0 window_x61 1.0
 x61_v6_t0 bottleneck_x61 0.7144084096705714
 x62_v6_t0 obj 1.0
 x62_v6_t0 one_v6 1.0
 x62_v6_t0 teammax_t0 1.0
 x62_v6_t0 teammin_t0 -1.0
 x62_v6_t0 slots_t0 -1.0
 x62_v6_t0 window_x62 1.0
 x62_v6_t0 bottleneck_x62 0.5394662301196208
 x63_v6_t0 obj 0.18739004668900253
 x63_v6_t0 one_v6 1.0
 x63_v6_t0 teammax_t0 1.0
 x63_v6_t0 teammin_t0 -1.0
 x63_v6_t0 slots_t0 -1.0
 x63_v6_t0 window_x63 1.0
 x63_v6_t0 bottleneck_x63 0.7666211857132627
 x64_v6_t0 obj 0.19084807850639238
 x64_v6_t0 one_v6 1.0
 x64_v6_t0 teammax_t0 1.0
 x64_v6_t0 teammin_t0 -1.0
 x64_v6_t0 slots_t0 -1.0
 x64_v6_t0 window_x64 1.0
 x64_v6_t0 bottleneck_x64 0.7286143786007644
 x65_v6_t0 obj 0.19464289629055562
 x65_v6_t0 one_v6 1.0
 x65_v6_t0 teammax_t0 1.0
 x65_v6_t0 teammin_t0 -1.0
 x65_v6_t0 slots_t0 -1.0
 x65_v6_t0 window_x65 1.0
 x65_v6_t0 bottleneck_x65 0.7127111721723856
 x66_v7_t0 obj 0.1556680927166361
 x66_v7_t0 one_v7 1.0
 x66_v7_t0 teammax_t0 1.0
 x66_v7_t0 teammin_t0 -1.0
 x66_v7_t0 slots_t0 -1.0
 x66_v7_t0 window_x66 1.0
 x66_v7_t0 bottleneck_x66 0.5364266762966028
 x67_v7_t0 obj 0.2781932447331464
 x67_v7_t0 one_v7 1.0
 x67_v7_t0 teammax_t0 1.0
 x67_v7_t0 teammin_t0 -1.0
 x67_v7_t0 slots_t0 -1.0
 x67_v7_t0 window_x67 1.0
 x67_v7_t0 bottleneck_x67 0.5004886924790567
 x68_v7_t0 obj 0.15180263694210308
 x68_v7_t0 one_v7 1.0
 x68_v7_t0 teammax_t0 1.0
 x68_v7_t0 teammin_t0 -1.0
 x68_v7_t0 slots_t0 -1.0
 x68_v7_t0 window_x68 1.0
 x68_v7_t0 bottleneck_x68 0.5698323221681236
 x69_v7_t0 obj 0.15300445672898855
 x69_v7_t0 one_v7 1.0
 x69_v7_t0 teammax_t0 1.0
 x69_v7_t0 teammin_t0 -1.0
 x69_v7_t0 slots_t0 -1.0
 x69_v7_t0 window_x69 1.0
 x69_v7_t0 bottleneck_x69 0.5458801745895885
 x70_v7_t0 obj 0.162608816517425
 x70_v7_t0 one_v7 1.0
 x70_v7_t0 teammax_t0 1.0
 x70_v7_t0 teammin_t0 -1.0
 x70_v7_t0 slots_t0 -1.0
 x70_v7_t0 window_x70 1.0
 x70_v7_t0 bottleneck_x70 0.5314882602071374
 x71_v7_t0 obj 0.1706435878356669
 x71_v7_t0 one_v7 1.0
 x71_v7_t0 teammax_t0 1.0
 x71_v7_t0 teammin_t0 -1.0
 x71_v7_t0 slots_t0 -1.0
 x71_v7_t0 window_x71 1.0
 x71_v7_t0 bottleneck_x71 0.5324773641032887
 x72_v7_t0 obj 0.1859224743799462
 x72_v7_t0 one_v7 1.0
 x72_v7_t0 teammax_t0 1.0
 x72_v7_t0 teammin_t0 -1.0
 x72_v7_t0 slots_t0 -1.0
 x72_v7_t0 window_x72 1.0
 x72_v7_t0 bottleneck_x72 0.538665835324978
 x73_v7_t0 obj 0.21655313856274852
 x73_v7_t0 one_v7 1.0
 x73_v7_t0 teammax_t0 1.0
 x73_v7_t0 teammin_t0 -1.0
 x73_v7_t0 slots_t0 -1.0
 x73_v7_t0 window_x73 1.0
 x73_v7_t0 bottleneck_x73 0.5515912806742632
 x74_v7_t0 obj 0.3861632214312674
 x74_v7_t0 one_v7 1.0
 x74_v7_t0 teammax_t0 1.0
 x74_v7_t0 teammin_t0 -1.0
 x74_v7_t0 slots_t0 -1.0
 x74_v7_t0 window_x74 1.0
 x74_v7_t0 bottleneck_x74 0.5830363542870728
 x75_v7_t0 obj 0.7447298876604442
 x75_v7_t0 one_v7 1.0
 x75_v7_t0 teammax_t0 1.0
 x75_v7_t0 teammin_t0 -1.0
 x75_v7_t0 slots_t0 -1.0
 x75_v7_t0 window_x75 1.0
 x75_v7_t0 bottleneck_x75 0.5708246863376482
 x76_v7_t0 obj 0.15370888202694885
 x76_v7_t0 one_v7 1.0
 x76_v7_t0 teammax_t0 1.0
 x76_v7_t0 teammin_t0 -1.0
 x76_v7_t0 slots_t0 -1.0
 x76_v7_t0 window_x76 1.0
 x76_v7_t0 bottleneck_x76 0.6154044226075089
 x77_v8_t0 obj 0.17800672988914212
 x77_v8_t0 one_v8 1.0
 x77_v8_t0 teammax_t0 1.0
 x77_v8_t0 teammin_t0 -1.0
 x77_v8_t0 slots_t0 -1.0
 x77_v8_t0 window_x77 1.0
 x77_v8_t0 bottleneck_x77 0.6882229933184328
 x78_v8_t0 obj 0.23886815743238646
 x78_v8_t0 one_v8 1.0
 x78_v8_t0 teammax_t0 1.0
 x78_v8_t0 teammin_t0 -1.0
 x78_v8_t0 slots_t0 -1.0
 x78_v8_t0 window_x78 1.0
 x78_v8_t0 bottleneck_x78 0.6488544356729917
 x79_v8_t0 obj 0.21616383379919535
 x79_v8_t0 one_v8 1.0
 x79_v8_t0 teammax_t0 1.0
 x79_v8_t0 teammin_t0 -1.0
 x79_v8_t0 slots_t0 -1.0
 x79_v8_t0 window_x79 1.0
 x79_v8_t0 bottleneck_x79 0.6718490831857685
 x80_v8_t0 obj 0.21102740674075343
 x80_v8_t0 one_v8 1.0
 x80_v8_t0 teammax_t0 1.0
 x80_v8_t0 teammin_t0 -1.0
 x80_v8_t0 slots_t0 -1.0
 x80_v8_t0 window_x80 1.0
 x80_v8_t0 bottleneck_x80 0.688967947246346
 x81_v8_t0 obj 0.1736521258055286
 x81_v8_t0 one_v8 1.0
 x81_v8_t0 teammax_t0 1.0
 x81_v8_t0 teammin_t0 -1.0
 x81_v8_t0 slots_t0 -1.0
 x81_v8_t0 window_x81 1.0
 x81_v8_t0 bottleneck_x81 0.6958764484984576
 x82_v8_t0 obj 0.17726203966503998
 x82_v8_t0 one_v8 1.0
 x82_v8_t0 teammax_t0 1.0
 x82_v8_t0 teammin_t0 -1.0
 x82_v8_t0 slots_t0 -1.0
 x82_v8_t0 window_x82 1.0
 x82_v8_t0 bottleneck_x82 0.7141527635103732
 x83_v0_t0 obj 0.691523866168037
 x83_v0_t0 one_v0 1.0
 x83_v0_t0 teammax_t0 1.0
 x83_v0_t0 teammin_t0 -1.0
 x83_v0_t0 slots_t0 -1.0
 x83_v0_t0 window_x83 1.0
 x83_v0_t0 bottleneck_x83 0.7017185502480531
 x84_v0_t0 obj 0.691523866168037
 x84_v0_t0 one_v0 1.0
 x84_v0_t0 teammax_t0 1.0
 x84_v0_t0 teammin_t0 -1.0
 x84_v0_t0 slots_t0 -1.0
 x84_v0_t0 window_x84 1.0
 x84_v0_t0 bottleneck_x84 0.7017185502480531
 x85_v0_t0 obj 0.691523866168037
 x85_v0_t0 one_v0 1.0
 x85_v0_t0 teammax_t0 1.0
 x85_v0_t0 teammin_t0 -1.0
 x85_v0_t0 slots_t0 -1.0
 x85_v0_t0 window_x85 1.0
 x85_v0_t0 bottleneck_x85 0.7017185502480531
 x86_v0_t0 obj 0.691523866168037
 x86_v0_t0 one_v0 1.0
 x86_v0_t0 teammax_t0 1.0
 x86_v0_t0 teammin_t0 -1.0
 x86_v0_t0 slots_t0 -1.0
 x86_v0_t0 window_x86 1.0
 x86_v0_t0 bottleneck_x86 0.7017185502480531
 x87_v0_t0 obj 0.5814081558756691
 x87_v0_t0 one_v0 1.0
 x87_v0_t0 teammax_t0 1.0
 x87_v0_t0 teammin_t0 -1.0
 x87_v0_t0 slots_t0 -1.0
 x87_v0_t0 window_x87 1.0
 x87_v0_t0 bottleneck_x87 0.8135808064813983
 x88_v1_t0 obj 0.767184021806328
 x88_v1_t0 one_v1 1.0
 x88_v1_t0 teammax_t0 1.0
 x88_v1_t0 teammin_t0 -1.0
 x88_v1_t0 slots_t0 -1.0
 x88_v1_t0 window_x88 1.0
 x88_v1_t0 bottleneck_x88 0.6918380613964019
 x89_v1_t0 obj 0.4486772554892494
 x89_v1_t0 one_v1 1.0
 x89_v1_t0 teammax_t0 1.0
 x89_v1_t0 teammin_t0 -1.0
 x89_v1_t0 slots_t0 -1.0
 x89_v1_t0 window_x89 1.0
 x89_v1_t0 bottleneck_x89 0.8303557206239034
 x90_v1_t0 obj 0.4411611763464838
 x90_v1_t0 one_v1 1.0
 x90_v1_t0 teammax_t0 1.0
 x90_v1_t0 teammin_t0 -1.0
 x90_v1_t0 slots_t0 -1.0
 x90_v1_t0 window_x90 1.0
 x90_v1_t0 bottleneck_x90 0.8541025930182352
 x91_v1_t0 obj 0.44603432634598167
 x91_v1_t0 one_v1 1.0
 x91_v1_t0 teammax_t0 1.0
 x91_v1_t0 teammin_t0 -1.0
 x91_v1_t0 slots_t0 -1.0
 x91_v1_t0 window_x91 1.0
 x91_v1_t0 bottleneck_x91 0.8828050599782347
 x92_v1_t0 obj 0.43939241350376507
 x92_v1_t0 one_v1 1.0
 x92_v1_t0 teammax_t0 1.0
 x92_v1_t0 teammin_t0 -1.0
 x92_v1_t0 slots_t0 -1.0
 x92_v1_t0 window_x92 1.0
 x92_v1_t0 bottleneck_x92 0.9066926901638174
 x93_v2_t0 obj 0.1449713199934775
 x93_v2_t0 one_v2 1.0
 x93_v2_t0 teammax_t0 1.0
 x93_v2_t0 teammin_t0 -1.0
 x93_v2_t0 slots_t0 -1.0
 x93_v2_t0 window_x93 1.0
 x93_v2_t0 bottleneck_x93 0.7284590498267467
 x94_v2_t0 obj 0.1862311036541175
 x94_v2_t0 one_v2 1.0
 x94_v2_t0 teammax_t0 1.0
 x94_v2_t0 teammin_t0 -1.0
 x94_v2_t0 slots_t0 -1.0
 x94_v2_t0 window_x94 1.0
 x94_v2_t0 bottleneck_x94 0.7765458002177057
 x95_v2_t0 obj 0.18598013120684986
 x95_v2_t0 one_v2 1.0
 x95_v2_t0 teammax_t0 1.0
 x95_v2_t0 teammin_t0 -1.0
 x95_v2_t0 slots_t0 -1.0
 x95_v2_t0 window_x95 1.0
 x95_v2_t0 bottleneck_x95 0.7786628199390058
 x96_v2_t0 obj 0.14871977336158146
 x96_v2_t0 one_v2 1.0
 x96_v2_t0 teammax_t0 1.0
 x96_v2_t0 teammin_t0 -1.0
 x96_v2_t0 slots_t0 -1.0
 x96_v2_t0 window_x96 1.0
 x96_v2_t0 bottleneck_x96 0.8133996145330663
 x97_v2_t0 obj 0.13409636164709463
 x97_v2_t0 one_v2 1.0
 x97_v2_t0 teammax_t0 1.0
 x97_v2_t0 teammin_t0 -1.0
 x97_v2_t0 slots_t0 -1.0
 x97_v2_t0 window_x97 1.0
 x97_v2_t0 bottleneck_x97 0.8464362560516743
 x98_v3_t0 obj 0.13397952293032683
 x98_v3_t0 one_v3 1.0
 x98_v3_t0 teammax_t0 1.0
 x98_v3_t0 teammin_t0 -1.0
 x98_v3_t0 slots_t0 -1.0
 x98_v3_t0 window_x98 1.0
 x98_v3_t0 bottleneck_x98 0.6972446897277577
 x99_v3_t0 obj 0.17144104196999158
 x99_v3_t0 one_v3 1.0
 x99_v3_t0 teammax_t0 1.0
 x99_v3_t0 teammin_t0 -1.0
 x99_v3_t0 slots_t0 -1.0
 x99_v3_t0 window_x99 1.0
 x99_v3_t0 bottleneck_x99 0.7062608893006744
 x100_v3_t0 obj 0.13662660470502347
 x100_v3_t0 one_v3 1.0
 x100_v3_t0 teammax_t0 1.0
 x100_v3_t0 teammin_t0 -1.0
 x100_v3_t0 slots_t0 -1.0
 x100_v3_t0 window_x100 1.0
 x100_v3_t0 bottleneck_x100 0.7431147036160349
 x101_v3_t0 obj 0.1720399882394698
 x101_v3_t0 one_v3 1.0
 x101_v3_t0 teammax_t0 1.0
 x101_v3_t0 teammin_t0 -1.0
 x101_v3_t0 slots_t0 -1.0
 x101_v3_t0 window_x101 1.0
 x101_v3_t0 bottleneck_x101 0.7474484598400168
 x102_v3_t0 obj 0.1238864243343375
 x102_v3_t0 one_v3 1.0
 x102_v3_t0 teammax_t0 1.0
 x102_v3_t0 teammin_t0 -1.0
 x102_v3_t0 slots_t0 -1.0
 x102_v3_t0 window_x102 1.0
 x102_v3_t0 bottleneck_x102 0.8152218959526852
 x103_v4_t0 obj 0.2890291445364976
 x103_v4_t0 one_v4 1.0
 x103_v4_t0 teammax_t0 1.0
 x103_v4_t0 teammin_t0 -1.0
 x103_v4_t0 slots_t0 -1.0
 x103_v4_t0 window_x103 1.0
 x103_v4_t0 bottleneck_x103 0.6673706094309758
 x104_v4_t0 obj 0.2890291445364976
 x104_v4_t0 one_v4 1.0
 x104_v4_t0 teammax_t0 1.0
 x104_v4_t0 teammin_t0 -1.0
 x104_v4_t0 slots_t0 -1.0
 x104_v4_t0 window_x104 1.0
 x104_v4_t0 bottleneck_x104 0.6673706094309758
 x105_v4_t0 obj 0.2890291445364976
 x105_v4_t0 one_v4 1.0
 x105_v4_t0 teammax_t0 1.0
 x105_v4_t0 teammin_t0 -1.0
 x105_v4_t0 slots_t0 -1.0
 x105_v4_t0 window_x105 1.0
 x105_v4_t0 bottleneck_x105 0.6673706094309758
 x106_v4_t0 obj 0.2890291445364976
 x106_v4_t0 one_v4 1.0
 x106_v4_t0 teammax_t0 1.0
 x106_v4_t0 teammin_t0 -1.0
 x106_v4_t0 slots_t0 -1.0
 x106_v4_t0 window_x106 1.0
 x106_v4_t0 bottleneck_x106 0.6673706094309758
 x107_v4_t0 obj 0.2890291445364976
 x107_v4_t0 one_v4 1.0
 x107_v4_t0 teammax_t0 1.0
 x107_v4_t0 teammin_t0 -1.0
 x107_v4_t0 slots_t0 -1.0
 x107_v4_t0 window_x107 1.0
 x107_v4_t0 bottleneck_x107 0.6673706094309758
 x108_v5_t0 obj 0.7675383001085652
 x108_v5_t0 one_v5 1.0
 x108_v5_t0 teammax_t0 1.0
 x108_v5_t0 teammin_t0 -1.0
 x108_v5_t0 slots_t0 -1.0
 x108_v5_t0 window_x108 1.0
 x108_v5_t0 bottleneck_x108 0.43845774802530396
 x109_v5_t0 obj 0.17538068342546106
 x109_v5_t0 one_v5 1.0
 x109_v5_t0 teammax_t0 1.0
 x109_v5_t0 teammin_t0 -1.0
 x109_v5_t0 slots_t0 -1.0
 x109_v5_t0 window_x109 1.0
 x109_v5_t0 bottleneck_x109 0.5719254877016526
 x110_v5_t0 obj 0.2225917205715422
 x110_v5_t0 one_v5 1.0
 x110_v5_t0 teammax_t0 1.0
 x110_v5_t0 teammin_t0 -1.0
 x110_v5_t0 slots_t0 -1.0
 x110_v5_t0 window_x110 1.0
 x110_v5_t0 bottleneck_x110 0.5878197482410736
 x111_v5_t0 obj 0.22395805798677676
 x111_v5_t0 one_v5 1.0
 x111_v5_t0 teammax_t0 1.0
 x111_v5_t0 teammin_t0 -1.0
 x111_v5_t0 slots_t0 -1.0
 x111_v5_t0 window_x111 1.0
 x111_v5_t0 bottleneck_x111 0.6548250497741644
 x112_v5_t0 obj 0.17642328782873154
 x112_v5_t0 one_v5 1.0
 x112_v5_t0 teammax_t0 1.0
 x112_v5_t0 teammin_t0 -1.0
 x112_v5_t0 slots_t0 -1.0
 x112_v5_t0 window_x112 1.0
 x112_v5_t0 bottleneck_x112 0.6707279851223381
 x113_v6_t0 obj 0.19350647785250558
 x113_v6_t0 one_v6 1.0
 x113_v6_t0 teammax_t0 1.0
 x113_v6_t0 teammin_t0 -1.0
 x113_v6_t0 slots_t0 -1.0
 x113_v6_t0 window_x113 1.0
 x113_v6_t0 bottleneck_x113 0.8892186686336901
 x114_v6_t0 obj 0.24244136182140366
 x114_v6_t0 one_v6 1.0
 x114_v6_t0 teammax_t0 1.0
 x114_v6_t0 teammin_t0 -1.0
 x114_v6_t0 slots_t0 -1.0
 x114_v6_t0 window_x114 1.0
 x114_v6_t0 bottleneck_x114 0.9394224387459494
 x115_v6_t0 obj 0.9692985226302039
 x115_v6_t0 one_v6 1.0
 x115_v6_t0 teammax_t0 1.0
 x115_v6_t0 teammin_t0 -1.0
 x115_v6_t0 slots_t0 -1.0
 x115_v6_t0 window_x115 1.0
 x115_v6_t0 bottleneck_x115 0.9178283015723188
 x116_v6_t0 obj 0.1805152811348257
 x116_v6_t0 one_v6 1.0
 x116_v6_t0 teammax_t0 1.0
 x116_v6_t0 teammin_t0 -1.0
 x116_v6_t0 slots_t0 -1.0
 x116_v6_t0 window_x116 1.0
 x116_v6_t0 bottleneck_x116 0.9934343622934281
 x117_v6_t0 obj 0.18035405748861108
 x117_v6_t0 one_v6 1.0
 x117_v6_t0 teammax_t0 1.0
 x117_v6_t0 teammin_t0 -1.0
 x117_v6_t0 slots_t0 -1.0
 x117_v6_t0 window_x117 1.0
 x117_v6_t0 bottleneck_x117 1.0
 x118_v7_t0 obj 0.1547775099512659
 x118_v7_t0 one_v7 1.0
 x118_v7_t0 teammax_t0 1.0
 x118_v7_t0 teammin_t0 -1.0
 x118_v7_t0 slots_t0 -1.0
 x118_v7_t0 window_x118 1.0
 x118_v7_t0 bottleneck_x118 0.7033976624737697
 x119_v7_t0 obj 0.19908026996716124
 x119_v7_t0 one_v7 1.0
 x119_v7_t0 teammax_t0 1.0
 x119_v7_t0 teammin_t0 -1.0
 x119_v7_t0 slots_t0 -1.0
 x119_v7_t0 window_x119 1.0
 x119_v7_t0 bottleneck_x119 0.7505290159767194
 x120_v7_t0 obj 0.19889304928686344
 x120_v7_t0 one_v7 1.0
 x120_v7_t0 teammax_t0 1.0
 x120_v7_t0 teammin_t0 -1.0
 x120_v7_t0 slots_t0 -1.0
 x120_v7_t0 window_x120 1.0
 x120_v7_t0 bottleneck_x120 0.753601432586029
 x121_v7_t0 obj 0.15872717222822097
 x121_v7_t0 one_v7 1.0
 x121_v7_t0 teammax_t0 1.0
 x121_v7_t0 teammin_t0 -1.0
 x121_v7_t0 slots_t0 -1.0
 x121_v7_t0 window_x121 1.0
 x121_v7_t0 bottleneck_x121 0.78738283029208
 x122_v7_t0 obj 0.14307869112409646
 x122_v7_t0 one_v7 1.0
 x122_v7_t0 teammax_t0 1.0
 x122_v7_t0 teammin_t0 -1.0
 x122_v7_t0 slots_t0 -1.0
 x122_v7_t0 window_x122 1.0
 x122_v7_t0 bottleneck_x122 0.8213748686986971
 x123_v8_t0 obj 0.635328164414212
 x123_v8_t0 one_v8 1.0
 x123_v8_t0 teammax_t0 1.0
 x123_v8_t0 teammin_t0 -1.0
 x123_v8_t0 slots_t0 -1.0
 x123_v8_t0 window_x123 1.0
 x123_v8_t0 bottleneck_x123 0.6246770012218977
 x124_v8_t0 obj 0.18025590004616238
 x124_v8_t0 one_v8 1.0
 x124_v8_t0 teammax_t0 1.0
 x124_v8_t0 teammin_t0 -1.0
 x124_v8_t0 slots_t0 -1.0
 x124_v8_t0 window_x124 1.0
 x124_v8_t0 bottleneck_x124 0.7658902702064413
 x125_v8_t0 obj 0.22782438554920653
 x125_v8_t0 one_v8 1.0
 x125_v8_t0 teammax_t0 1.0
 x125_v8_t0 teammin_t0 -1.0
 x125_v8_t0 slots_t0 -1.0
 x125_v8_t0 window_x125 1.0
 x125_v8_t0 bottleneck_x125 0.7624974726977681
 x126_v8_t0 obj 0.19158895084485197
 x126_v8_t0 one_v8 1.0
 x126_v8_t0 teammax_t0 1.0
 x126_v8_t0 teammin_t0 -1.0
 x126_v8_t0 slots_t0 -1.0
 x126_v8_t0 window_x126 1.0
 x126_v8_t0 bottleneck_x126 0.7993512870131286
 x127_v8_t0 obj 0.2198698537352703
 x127_v8_t0 one_v8 1.0
 x127_v8_t0 teammax_t0 1.0
 x127_v8_t0 teammin_t0 -1.0
 x127_v8_t0 slots_t0 -1.0
 x127_v8_t0 window_x127 1.0
 x127_v8_t0 bottleneck_x127 0.8160940403187004
 y0 obj -10.0
 y0 teammax_t0 -9.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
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
 z_t0_8 obj -0.125
 z_t0_8 slots_t0 1.0
 z_t0_9 obj -0.1111111111111111
 z_t0_9 slots_t0 1.0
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
 tot_t0_0 window_x63 -1.0
 tot_t0_0 window_x64 -1.0
 tot_t0_0 window_x65 -1.0
 tot_t0_0 window_x66 -1.0
 tot_t0_0 window_x67 -1.0
 tot_t0_0 window_x68 -1.0
 tot_t0_0 window_x69 -1.0
 tot_t0_0 window_x70 -1.0
 tot_t0_0 window_x71 -1.0
 tot_t0_0 window_x72 -1.0
 tot_t0_0 window_x73 -1.0
 tot_t0_0 window_x74 -1.0
 tot_t0_0 window_x75 -1.0
 tot_t0_0 window_x76 -1.0
 tot_t0_0 window_x77 -1.0
 tot_t0_0 window_x78 -1.0
 tot_t0_0 window_x79 -1.0
 tot_t0_0 window_x80 -1.0
 tot_t0_0 window_x81 -1.0
 tot_t0_0 window_x82 -1.0
 tot_t0_0 window_x83 -1.0
 tot_t0_0 window_x84 -1.0
 tot_t0_0 window_x85 -1.0
 tot_t0_0 window_x86 -1.0
 tot_t0_0 window_x87 -1.0
 tot_t0_0 window_x88 -1.0
 tot_t0_0 window_x89 -1.0
 tot_t0_0 window_x90 -1.0
 tot_t0_0 window_x91 -1.0
 tot_t0_0 window_x92 -1.0
 tot_t0_0 window_x93 -1.0
 tot_t0_0 window_x94 -1.0
 tot_t0_0 window_x95 -1.0
 tot_t0_0 window_x96 -1.0
 tot_t0_0 window_x97 -1.0
 tot_t0_0 window_x98 -1.0
 tot_t0_0 window_x99 -1.0
 tot_t0_0 window_x100 -1.0
 tot_t0_0 window_x101 -1.0
 tot_t0_0 window_x102 -1.0
 tot_t0_0 window_x103 -1.0
 tot_t0_0 window_x104 -1.0
 tot_t0_0 window_x105 -1.0
 tot_t0_0 window_x106 -1.0
 tot_t0_0 window_x107 -1.0
 tot_t0_0 window_x108 -1.0
 tot_t0_0 window_x109 -1.0
 tot_t0_0 window_x110 -1.0
 tot_t0_0 window_x111 -1.0
 tot_t0_0 window_x112 -1.0
 tot_t0_0 window_x113 -1.0
 tot_t0_0 window_x114 -1.0
 tot_t0_0 window_x115 -1.0
 tot_t0_0 window_x116 -1.0
 tot_t0_0 window_x117 -1.0
 tot_t0_0 window_x118 -1.0
 tot_t0_0 window_x119 -1.0
 tot_t0_0 window_x120 -1.0
 tot_t0_0 window_x121 -1.0
 tot_t0_0 window_x122 -1.0
 tot_t0_0 window_x123 -1.0
 tot_t0_0 window_x124 -1.0
 tot_t0_0 window_x125 -1.0
 tot_t0_0 window_x126 -1.0
 tot_t0_0 window_x127 -1.0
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
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
 rhs one_v5 1.0
 rhs one_v6 1.0
 rhs one_v7 1.0
 rhs one_v8 1.0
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
 BV bnd x15_v2_t0
 BV bnd x16_v2_t0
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
 BV bnd x46_v5_t0
 BV bnd x47_v5_t0
 BV bnd x48_v5_t0
 BV bnd x49_v5_t0
 BV bnd x50_v5_t0
 BV bnd x51_v5_t0
 BV bnd x52_v5_t0
 BV bnd x53_v5_t0
 BV bnd x54_v5_t0
 BV bnd x55_v5_t0
 BV bnd x56_v6_t0
 BV bnd x57_v6_t0
 BV bnd x58_v6_t0
 BV bnd x59_v6_t0
 BV bnd x60_v6_t0
 BV bnd x61_v6_t0
 BV bnd x62_v6_t0
 BV bnd x63_v6_t0
 BV bnd x64_v6_t0
 BV bnd x65_v6_t0
 BV bnd x66_v7_t0
 BV bnd x67_v7_t0
 BV bnd x68_v7_t0
 BV bnd x69_v7_t0
 BV bnd x70_v7_t0
 BV bnd x71_v7_t0
 BV bnd x72_v7_t0
 BV bnd x73_v7_t0
 BV bnd x74_v7_t0
 BV bnd x75_v7_t0
 BV bnd x76_v7_t0
 BV bnd x77_v8_t0
 BV bnd x78_v8_t0
 BV bnd x79_v8_t0
 BV bnd x80_v8_t0
 BV bnd x81_v8_t0
 BV bnd x82_v8_t0
 BV bnd x83_v0_t0
 BV bnd x84_v0_t0
 BV bnd x85_v0_t0
 BV bnd x86_v0_t0
 BV bnd x87_v0_t0
 BV bnd x88_v1_t0
 BV bnd x89_v1_t0
 BV bnd x90_v1_t0
 BV bnd x91_v1_t0
 BV bnd x92_v1_t0
 BV bnd x93_v2_t0
 BV bnd x94_v2_t0
 BV bnd x95_v2_t0
 BV bnd x96_v2_t0
 BV bnd x97_v2_t0
 BV bnd x98_v3_t0
 BV bnd x99_v3_t0
 BV bnd x100_v3_t0
 BV bnd x101_v3_t0
 BV bnd x102_v3_t0
 BV bnd x103_v4_t0
 BV bnd x104_v4_t0
 BV bnd x105_v4_t0
 BV bnd x106_v4_t0
 BV bnd x107_v4_t0
 BV bnd x108_v5_t0
 BV bnd x109_v5_t0
 BV bnd x110_v5_t0
 BV bnd x111_v5_t0
 BV bnd x112_v5_t0
 BV bnd x113_v6_t0
 BV bnd x114_v6_t0
 BV bnd x115_v6_t0
 BV bnd x116_v6_t0
 BV bnd x117_v6_t0
 BV bnd x118_v7_t0
 BV bnd x119_v7_t0
 BV bnd x120_v7_t0
 BV bnd x121_v7_t0
 BV bnd x122_v7_t0
 BV bnd x123_v8_t0
 BV bnd x124_v8_t0
 BV bnd x125_v8_t0
 BV bnd x126_v8_t0
 BV bnd x127_v8_t0
 LO bnd y0 1.0
 UP bnd y0 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 UP bnd z_t0_4 1.0
 UP bnd z_t0_5 1.0
 UP bnd z_t0_6 1.0
 UP bnd z_t0_7 1.0
 UP bnd z_t0_8 1.0
 UP bnd z_t0_9 1.0
 BV bnd tot_t0_0
ENDATA
