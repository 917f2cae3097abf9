NAME mixed-45-minmax-arrival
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.22147027913462333
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.5664254938168104
 x1_v0_t0 obj 0.6536574388064988
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.47681045241056136
 x2_v0_t0 obj 0.20283891260624842
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5682217644498128
 x3_v0_t0 obj 0.6164486521056389
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.4736872186272049
 x4_v0_t0 obj 0.6136075879786314
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.47337213196983374
 x5_v0_t0 obj 0.22441841041602403
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.5661720633472096
 x6_v0_t0 obj 0.21491849002486915
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.5670034763790497
 x7_v0_t0 obj 0.21474905797779723
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.5670305993052158
 x8_v1_t0 obj 0.731607542716439
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.8510290374949061
 x9_v1_t0 obj 0.8828361499571382
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.8116264831824802
 x10_v1_t0 obj 0.5686288615026518
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.9932150041167831
 x11_v1_t0 obj 0.5668921120767167
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 1.0
 x12_v1_t0 obj 0.7087863324229997
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.8416076001322511
 x13_v1_t0 obj 0.6864737381941283
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.8396852269177387
 x14_v2_t0 obj 0.609944047533131
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.2608748664581659
 x15_v2_t0 obj 0.609944047533131
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.2608748664581659
 x16_v2_t0 obj 0.609944047533131
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.2608748664581659
 x17_v2_t0 obj 0.609944047533131
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.2608748664581659
 x18_v2_t0 obj 0.609944047533131
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.2608748664581659
 x19_v2_t0 obj 0.609944047533131
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.2608748664581659
 x20_v2_t0 obj 0.609944047533131
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.2608748664581659
 x21_v2_t0 obj 0.609944047533131
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.2608748664581659
 x22_v3_t0 obj 0.0069351542156588395
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.11312334390438461
 x23_v3_t0 obj 0.006697335860550424
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.11453425069014277
 x24_v3_t0 obj 0.007340482135094642
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.12267767644802222
 x25_v3_t0 obj 0.008494598587403842
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.16141943257105232
 x26_v3_t0 obj 0.011777009958037316
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.2564782496477858
 x27_v4_t0 obj 0.009953269367932397
 x27_v4_t0 one_v4 1.0
 x27_v4_t0 teammax_t0 1.0
 x27_v4_t0 teammin_t0 -1.0
 x27_v4_t0 slots_t0 -1.0
 x27_v4_t0 window_x27 1.0
 x27_v4_t0 bottleneck_x27 0.18870672786141987
 x28_v4_t0 obj 0.010470713385190622
 x28_v4_t0 one_v4 1.0
 x28_v4_t0 teammax_t0 1.0
 x28_v4_t0 teammin_t0 -1.0
 x28_v4_t0 slots_t0 -1.0
 x28_v4_t0 window_x28 1.0
 x28_v4_t0 bottleneck_x28 0.19088071273228158
 x29_v4_t0 obj 0.011283900327493396
 x29_v4_t0 one_v4 1.0
 x29_v4_t0 teammax_t0 1.0
 x29_v4_t0 teammin_t0 -1.0
 x29_v4_t0 slots_t0 -1.0
 x29_v4_t0 window_x29 1.0
 x29_v4_t0 bottleneck_x29 0.2007028118269787
 x30_v4_t0 obj 0.013282866777994154
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.2307736798454319
 x31_v4_t0 obj 0.04656324191639287
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.28647253564180697
 x32_v4_t0 obj 0.05335389075229454
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.30634552924115643
 x33_v4_t0 obj 0.06717694283764088
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.3461889740490948
 x34_v4_t0 obj 0.013275570696512386
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.27591209690241947
 x35_v4_t0 obj 0.011257407465258712
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.22768751712094454
 x36_v4_t0 obj 0.010446088787777722
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x36_v4_t0 bottleneck_x36 0.20736678485940363
 x37_v5_t0 obj 0.1283709132746391
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x37_v5_t0 bottleneck_x37 0.21915124719485402
 x38_v5_t0 obj 0.16565660207033459
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x38_v5_t0 bottleneck_x38 0.30266331381218203
 x39_v5_t0 obj 0.13145514678522263
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x39_v5_t0 bottleneck_x39 0.2622223613409732
 x40_v5_t0 obj 0.17783575513211314
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.20332001031546257
 x41_v6_t0 obj 0.2332459991051908
 x41_v6_t0 one_v6 1.0
 x41_v6_t0 teammax_t0 1.0
 x41_v6_t0 teammin_t0 -1.0
 x41_v6_t0 slots_t0 -1.0
 x41_v6_t0 window_x41 1.0
 x41_v6_t0 bottleneck_x41 0.6093428614159534
 x42_v6_t0 obj 0.3891885761847145
 x42_v6_t0 one_v6 1.0
 x42_v6_t0 teammax_t0 1.0
 x42_v6_t0 teammin_t0 -1.0
 x42_v6_t0 slots_t0 -1.0
 x42_v6_t0 window_x42 1.0
 x42_v6_t0 bottleneck_x42 0.5623212577915855
 x43_v6_t0 obj 0.22881290529558962
 x43_v6_t0 one_v6 1.0
 x43_v6_t0 teammax_t0 1.0
 x43_v6_t0 teammin_t0 -1.0
 x43_v6_t0 slots_t0 -1.0
 x43_v6_t0 window_x43 1.0
 x43_v6_t0 bottleneck_x43 0.6428628647373424
 x44_v6_t0 obj 0.22953687738851167
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x44_v6_t0 bottleneck_x44 0.6978805373652991
 x45_v6_t0 obj 0.23683856775594014
 x45_v6_t0 one_v6 1.0
 x45_v6_t0 teammax_t0 1.0
 x45_v6_t0 teammin_t0 -1.0
 x45_v6_t0 slots_t0 -1.0
 x45_v6_t0 window_x45 1.0
 x45_v6_t0 bottleneck_x45 0.8641539753429371
 x46_v6_t0 obj 0.33215763540105864
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x46_v6_t0 bottleneck_x46 0.7129862342814342
 x47_v6_t0 obj 0.27396066419239873
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x47_v6_t0 bottleneck_x47 0.5865065127753958
 x48_v7_t0 obj 0.2696010421449388
 x48_v7_t0 one_v7 1.0
 x48_v7_t0 teammax_t0 1.0
 x48_v7_t0 teammin_t0 -1.0
 x48_v7_t0 slots_t0 -1.0
 x48_v7_t0 window_x48 1.0
 x48_v7_t0 bottleneck_x48 0.3777928711255493
 x49_v7_t0 obj 0.27453868596961795
 x49_v7_t0 one_v7 1.0
 x49_v7_t0 teammax_t0 1.0
 x49_v7_t0 teammin_t0 -1.0
 x49_v7_t0 slots_t0 -1.0
 x49_v7_t0 window_x49 1.0
 x49_v7_t0 bottleneck_x49 0.3863699617536467
 x50_v7_t0 obj 0.2872432906946849
 x50_v7_t0 one_v7 1.0
 x50_v7_t0 teammax_t0 1.0
 x50_v7_t0 teammin_t0 -1.0
 x50_v7_t0 slots_t0 -1.0
 x50_v7_t0 window_x50 1.0
 x50_v7_t0 bottleneck_x50 0.3676521152317278
 x51_v7_t0 obj 0.3351857672857321
 x51_v7_t0 one_v7 1.0
 x51_v7_t0 teammax_t0 1.0
 x51_v7_t0 teammin_t0 -1.0
 x51_v7_t0 slots_t0 -1.0
 x51_v7_t0 window_x51 1.0
 x51_v7_t0 bottleneck_x51 0.3653434438954714
 x52_v0_t0 obj 0.6317481086308446
 x52_v0_t0 one_v0 1.0
 x52_v0_t0 teammax_t0 1.0
 x52_v0_t0 teammin_t0 -1.0
 x52_v0_t0 slots_t0 -1.0
 x52_v0_t0 window_x52 1.0
 x52_v0_t0 bottleneck_x52 0.5571851993724909
 x53_v0_t0 obj 0.6317481086308446
 x53_v0_t0 one_v0 1.0
 x53_v0_t0 teammax_t0 1.0
 x53_v0_t0 teammin_t0 -1.0
 x53_v0_t0 slots_t0 -1.0
 x53_v0_t0 window_x53 1.0
 x53_v0_t0 bottleneck_x53 0.5571851993724909
 x54_v0_t0 obj 0.5899883904285729
 x54_v0_t0 one_v0 1.0
 x54_v0_t0 teammax_t0 1.0
 x54_v0_t0 teammin_t0 -1.0
 x54_v0_t0 slots_t0 -1.0
 x54_v0_t0 window_x54 1.0
 x54_v0_t0 bottleneck_x54 0.5689146510892796
 x55_v0_t0 obj 0.5899883904285729
 x55_v0_t0 one_v0 1.0
 x55_v0_t0 teammax_t0 1.0
 x55_v0_t0 teammin_t0 -1.0
 x55_v0_t0 slots_t0 -1.0
 x55_v0_t0 window_x55 1.0
 x55_v0_t0 bottleneck_x55 0.5689146510892796
 x56_v0_t0 obj 0.6301704964609282
 x56_v0_t0 one_v0 1.0
 x56_v0_t0 teammax_t0 1.0
 x56_v0_t0 teammin_t0 -1.0
 x56_v0_t0 slots_t0 -1.0
 x56_v0_t0 window_x56 1.0
 x56_v0_t0 bottleneck_x56 0.6068347792417459
 x57_v1_t0 obj 0.606098130553824
 x57_v1_t0 one_v1 1.0
 x57_v1_t0 teammax_t0 1.0
 x57_v1_t0 teammin_t0 -1.0
 x57_v1_t0 slots_t0 -1.0
 x57_v1_t0 window_x57 1.0
 x57_v1_t0 bottleneck_x57 0.7497088877410334
 x58_v1_t0 obj 0.5885222942756114
 x58_v1_t0 one_v1 1.0
 x58_v1_t0 teammax_t0 1.0
 x58_v1_t0 teammin_t0 -1.0
 x58_v1_t0 slots_t0 -1.0
 x58_v1_t0 window_x58 1.0
 x58_v1_t0 bottleneck_x58 0.756011202668085
 x59_v1_t0 obj 0.9260096568152364
 x59_v1_t0 one_v1 1.0
 x59_v1_t0 teammax_t0 1.0
 x59_v1_t0 teammin_t0 -1.0
 x59_v1_t0 slots_t0 -1.0
 x59_v1_t0 window_x59 1.0
 x59_v1_t0 bottleneck_x59 0.7281803927586232
 x60_v1_t0 obj 0.5814431496078792
 x60_v1_t0 one_v1 1.0
 x60_v1_t0 teammax_t0 1.0
 x60_v1_t0 teammin_t0 -1.0
 x60_v1_t0 slots_t0 -1.0
 x60_v1_t0 window_x60 1.0
 x60_v1_t0 bottleneck_x60 0.7750044544540923
 x61_v1_t0 obj 0.9189305121475041
 x61_v1_t0 one_v1 1.0
 x61_v1_t0 teammax_t0 1.0
 x61_v1_t0 teammin_t0 -1.0
 x61_v1_t0 slots_t0 -1.0
 x61_v1_t0 window_x61 1.0
 x61_v1_t0 bottleneck_x61 0.7471736445446305
 x62_v2_t0 obj 0.609944047533131
 x62_v2_t0 one_v2 1.0
 x62_v2_t0 teammax_t0 1.0
 x62_v2_t0 teammin_t0 -1.0
 x62_v2_t0 slots_t0 -1.0
 x62_v2_t0 window_x62 1.0
 x62_v2_t0 bottleneck_x62 0.2608748664581659
 x63_v2_t0 obj 0.609944047533131
 x63_v2_t0 one_v2 1.0
 x63_v2_t0 teammax_t0 1.0
 x63_v2_t0 teammin_t0 -1.0
 x63_v2_t0 slots_t0 -1.0
 x63_v2_t0 window_x63 1.0
 x63_v2_t0 bottleneck_x63 0.2608748664581659
 x64_v2_t0 obj 0.609944047533131
 x64_v2_t0 one_v2 1.0
 x64_v2_t0 teammax_t0 1.0
 x64_v2_t0 teammin_t0 -1.0
 x64_v2_t0 slots_t0 -1.0
 x64_v2_t0 window_x64 1.0
 x64_v2_t0 bottleneck_x64 0.2608748664581659
 x65_v2_t0 obj 0.609944047533131
 x65_v2_t0 one_v2 1.0
 x65_v2_t0 teammax_t0 1.0
 x65_v2_t0 teammin_t0 -1.0
 x65_v2_t0 slots_t0 -1.0
 x65_v2_t0 window_x65 1.0
 x65_v2_t0 bottleneck_x65 0.2608748664581659
 x66_v2_t0 obj 0.609944047533131
 x66_v2_t0 one_v2 1.0
 x66_v2_t0 teammax_t0 1.0
 x66_v2_t0 teammin_t0 -1.0
 x66_v2_t0 slots_t0 -1.0
 x66_v2_t0 window_x66 1.0
 x66_v2_t0 bottleneck_x66 0.2608748664581659
 x67_v3_t0 obj 0.006935993212376394
 x67_v3_t0 one_v3 1.0
 x67_v3_t0 teammax_t0 1.0
 x67_v3_t0 teammin_t0 -1.0
 x67_v3_t0 slots_t0 -1.0
 x67_v3_t0 window_x67 1.0
 x67_v3_t0 bottleneck_x67 0.11127783062657524
 x68_v3_t0 obj 0.008397469504416683
 x68_v3_t0 one_v3 1.0
 x68_v3_t0 teammax_t0 1.0
 x68_v3_t0 teammin_t0 -1.0
 x68_v3_t0 slots_t0 -1.0
 x68_v3_t0 window_x68 1.0
 x68_v3_t0 bottleneck_x68 0.1331472166531491
 x69_v3_t0 obj 0.009036617155130662
 x69_v3_t0 one_v3 1.0
 x69_v3_t0 teammax_t0 1.0
 x69_v3_t0 teammin_t0 -1.0
 x69_v3_t0 slots_t0 -1.0
 x69_v3_t0 window_x69 1.0
 x69_v3_t0 bottleneck_x69 0.13466318009924982
 x70_v3_t0 obj 0.009269756260443861
 x70_v3_t0 one_v3 1.0
 x70_v3_t0 teammax_t0 1.0
 x70_v3_t0 teammin_t0 -1.0
 x70_v3_t0 slots_t0 -1.0
 x70_v3_t0 window_x70 1.0
 x70_v3_t0 bottleneck_x70 0.13961084222666129
 x71_v3_t0 obj 0.010114772839694482
 x71_v3_t0 one_v3 1.0
 x71_v3_t0 teammax_t0 1.0
 x71_v3_t0 teammin_t0 -1.0
 x71_v3_t0 slots_t0 -1.0
 x71_v3_t0 window_x71 1.0
 x71_v3_t0 bottleneck_x71 0.16409209881732922
 x72_v4_t0 obj 0.01122822448529067
 x72_v4_t0 one_v4 1.0
 x72_v4_t0 teammax_t0 1.0
 x72_v4_t0 teammin_t0 -1.0
 x72_v4_t0 slots_t0 -1.0
 x72_v4_t0 window_x72 1.0
 x72_v4_t0 bottleneck_x72 0.1646948453968761
 x73_v4_t0 obj 0.011277139113681608
 x73_v4_t0 one_v4 1.0
 x73_v4_t0 teammax_t0 1.0
 x73_v4_t0 teammin_t0 -1.0
 x73_v4_t0 slots_t0 -1.0
 x73_v4_t0 window_x73 1.0
 x73_v4_t0 bottleneck_x73 0.16472728555199456
 x74_v4_t0 obj 0.010498530186075297
 x74_v4_t0 one_v4 1.0
 x74_v4_t0 teammax_t0 1.0
 x74_v4_t0 teammin_t0 -1.0
 x74_v4_t0 slots_t0 -1.0
 x74_v4_t0 window_x74 1.0
 x74_v4_t0 bottleneck_x74 0.17343185060055893
 x75_v4_t0 obj 0.010498530186075298
 x75_v4_t0 one_v4 1.0
 x75_v4_t0 teammax_t0 1.0
 x75_v4_t0 teammin_t0 -1.0
 x75_v4_t0 slots_t0 -1.0
 x75_v4_t0 window_x75 1.0
 x75_v4_t0 bottleneck_x75 0.17343185060055893
 x76_v4_t0 obj 0.011143648156056112
 x76_v4_t0 one_v4 1.0
 x76_v4_t0 teammax_t0 1.0
 x76_v4_t0 teammin_t0 -1.0
 x76_v4_t0 slots_t0 -1.0
 x76_v4_t0 window_x76 1.0
 x76_v4_t0 bottleneck_x76 0.18626787020443455
 x77_v5_t0 obj 0.3107980964926481
 x77_v5_t0 one_v5 1.0
 x77_v5_t0 teammax_t0 1.0
 x77_v5_t0 teammin_t0 -1.0
 x77_v5_t0 slots_t0 -1.0
 x77_v5_t0 window_x77 1.0
 x77_v5_t0 bottleneck_x77 0.19212434664650357
 x78_v5_t0 obj 0.20507016550732596
 x78_v5_t0 one_v5 1.0
 x78_v5_t0 teammax_t0 1.0
 x78_v5_t0 teammin_t0 -1.0
 x78_v5_t0 slots_t0 -1.0
 x78_v5_t0 window_x78 1.0
 x78_v5_t0 bottleneck_x78 0.4005913282849725
 x79_v5_t0 obj 0.19947757166041258
 x79_v5_t0 one_v5 1.0
 x79_v5_t0 teammax_t0 1.0
 x79_v5_t0 teammin_t0 -1.0
 x79_v5_t0 slots_t0 -1.0
 x79_v5_t0 window_x79 1.0
 x79_v5_t0 bottleneck_x79 0.4434572554360696
 x80_v5_t0 obj 0.19879834890889672
 x80_v5_t0 one_v5 1.0
 x80_v5_t0 teammax_t0 1.0
 x80_v5_t0 teammin_t0 -1.0
 x80_v5_t0 slots_t0 -1.0
 x80_v5_t0 window_x80 1.0
 x80_v5_t0 bottleneck_x80 0.4447767812775862
 x81_v5_t0 obj 0.1986657898788462
 x81_v5_t0 one_v5 1.0
 x81_v5_t0 teammax_t0 1.0
 x81_v5_t0 teammin_t0 -1.0
 x81_v5_t0 slots_t0 -1.0
 x81_v5_t0 window_x81 1.0
 x81_v5_t0 bottleneck_x81 0.4570042842110898
 x82_v6_t0 obj 1.0
 x82_v6_t0 one_v6 1.0
 x82_v6_t0 teammax_t0 1.0
 x82_v6_t0 teammin_t0 -1.0
 x82_v6_t0 slots_t0 -1.0
 x82_v6_t0 window_x82 1.0
 x82_v6_t0 bottleneck_x82 0.694211449071744
 x83_v6_t0 obj 0.9773798752856715
 x83_v6_t0 one_v6 1.0
 x83_v6_t0 teammax_t0 1.0
 x83_v6_t0 teammin_t0 -1.0
 x83_v6_t0 slots_t0 -1.0
 x83_v6_t0 window_x83 1.0
 x83_v6_t0 bottleneck_x83 0.6980966554550558
 x84_v6_t0 obj 0.9437184794296948
 x84_v6_t0 one_v6 1.0
 x84_v6_t0 teammax_t0 1.0
 x84_v6_t0 teammin_t0 -1.0
 x84_v6_t0 slots_t0 -1.0
 x84_v6_t0 window_x84 1.0
 x84_v6_t0 bottleneck_x84 0.7308709846895767
 x85_v6_t0 obj 0.9115515333921733
 x85_v6_t0 one_v6 1.0
 x85_v6_t0 teammax_t0 1.0
 x85_v6_t0 teammin_t0 -1.0
 x85_v6_t0 slots_t0 -1.0
 x85_v6_t0 window_x85 1.0
 x85_v6_t0 bottleneck_x85 0.7689725094749918
 x86_v6_t0 obj 0.9977559826893431
 x86_v6_t0 one_v6 1.0
 x86_v6_t0 teammax_t0 1.0
 x86_v6_t0 teammin_t0 -1.0
 x86_v6_t0 slots_t0 -1.0
 x86_v6_t0 window_x86 1.0
 x86_v6_t0 bottleneck_x86 0.7632891254115772
 x87_v7_t0 obj 0.27039222306175753
 x87_v7_t0 one_v7 1.0
 x87_v7_t0 teammax_t0 1.0
 x87_v7_t0 teammin_t0 -1.0
 x87_v7_t0 slots_t0 -1.0
 x87_v7_t0 window_x87 1.0
 x87_v7_t0 bottleneck_x87 0.42969821443688333
 x88_v7_t0 obj 0.2702475041904287
 x88_v7_t0 one_v7 1.0
 x88_v7_t0 teammax_t0 1.0
 x88_v7_t0 teammin_t0 -1.0
 x88_v7_t0 slots_t0 -1.0
 x88_v7_t0 window_x88 1.0
 x88_v7_t0 bottleneck_x88 0.43314399071677717
 x89_v7_t0 obj 0.27768011016133787
 x89_v7_t0 one_v7 1.0
 x89_v7_t0 teammax_t0 1.0
 x89_v7_t0 teammin_t0 -1.0
 x89_v7_t0 slots_t0 -1.0
 x89_v7_t0 window_x89 1.0
 x89_v7_t0 bottleneck_x89 0.4305646150236187
 x90_v7_t0 obj 0.27768011016133787
 x90_v7_t0 one_v7 1.0
 x90_v7_t0 teammax_t0 1.0
 x90_v7_t0 teammin_t0 -1.0
 x90_v7_t0 slots_t0 -1.0
 x90_v7_t0 window_x90 1.0
 x90_v7_t0 bottleneck_x90 0.4305646150236187
 x91_v7_t0 obj 0.2648252266387943
 x91_v7_t0 one_v7 1.0
 x91_v7_t0 teammax_t0 1.0
 x91_v7_t0 teammin_t0 -1.0
 x91_v7_t0 slots_t0 -1.0
 x91_v7_t0 window_x91 1.0
 x91_v7_t0 bottleneck_x91 0.4652036941820191
 y0 obj -10.0
 y0 teammax_t0 -8.0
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
 BV bnd x14_v2_t0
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
 BV bnd x27_v4_t0
 BV bnd x28_v4_t0
 BV bnd x29_v4_t0
 BV bnd x30_v4_t0
 BV bnd x31_v4_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v5_t0
 BV bnd x38_v5_t0
 BV bnd x39_v5_t0
 BV bnd x40_v5_t0
 BV bnd x41_v6_t0
 BV bnd x42_v6_t0
 BV bnd x43_v6_t0
 BV bnd x44_v6_t0
 BV bnd x45_v6_t0
 BV bnd x46_v6_t0
 BV bnd x47_v6_t0
 BV bnd x48_v7_t0
 BV bnd x49_v7_t0
 BV bnd x50_v7_t0
 BV bnd x51_v7_t0
 BV bnd x52_v0_t0
 BV bnd x53_v0_t0
 BV bnd x54_v0_t0
 BV bnd x55_v0_t0
 BV bnd x56_v0_t0
 BV bnd x57_v1_t0
 BV bnd x58_v1_t0
 BV bnd x59_v1_t0
 BV bnd x60_v1_t0
 BV bnd x61_v1_t0
 BV bnd x62_v2_t0
 BV bnd x63_v2_t0
 BV bnd x64_v2_t0
 BV bnd x65_v2_t0
 BV bnd x66_v2_t0
 BV bnd x67_v3_t0
 BV bnd x68_v3_t0
 BV bnd x69_v3_t0
 BV bnd x70_v3_t0
 BV bnd x71_v3_t0
 BV bnd x72_v4_t0
 BV bnd x73_v4_t0
 BV bnd x74_v4_t0
 BV bnd x75_v4_t0
 BV bnd x76_v4_t0
 BV bnd x77_v5_t0
 BV bnd x78_v5_t0
 BV bnd x79_v5_t0
 BV bnd x80_v5_t0
 BV bnd x81_v5_t0
 BV bnd x82_v6_t0
 BV bnd x83_v6_t0
 BV bnd x84_v6_t0
 BV bnd x85_v6_t0
 BV bnd x86_v6_t0
 BV bnd x87_v7_t0
 BV bnd x88_v7_t0
 BV bnd x89_v7_t0
 BV bnd x90_v7_t0
 BV bnd x91_v7_t0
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
 BV bnd tot_t0_0
ENDATA
