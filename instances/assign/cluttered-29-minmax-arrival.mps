NAME cluttered-29-minmax-arrival
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.7812281653193657
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 1.0
 x1_v0_t0 obj 0.09692537547554901
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.6853570128738371
 x2_v0_t0 obj 0.10329359138515402
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.7103693096823261
 x3_v0_t0 obj 0.10238834591432203
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.7109233750963249
 x4_v0_t0 obj 0.10151619875384826
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.7114440729277317
 x5_v0_t0 obj 0.916739271987508
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.9992921112493093
 x6_v1_t0 obj 0.05337466369787031
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.44759211165514534
 x7_v1_t0 obj 0.05237416350556874
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.42994644856875813
 x8_v1_t0 obj 0.05763503421623461
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.46156721976169324
 x9_v1_t0 obj 0.05418405100845204
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.4512825154344988
 x10_v1_t0 obj 0.05526127523420231
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.45629226438276216
 x11_v1_t0 obj 0.0589629726836344
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.4822670231545525
 x12_v1_t0 obj 0.0634918272560336
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.5454225971838197
 x13_v2_t0 obj 0.04714732630572588
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x13_v2_t0 bottleneck_x13 0.29675240550388304
 x14_v2_t0 obj 0.04902278997320538
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.28877167920677616
 x15_v2_t0 obj 0.04082117737344825
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.2996970159251148
 x16_v2_t0 obj 0.04620930134051319
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.29715878663240675
 x17_v2_t0 obj 0.04063433161967844
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.2990959027233885
 x18_v2_t0 obj 0.04067188506009258
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.2998477461418586
 x19_v0_t1 obj 0.5266768300430927
 x19_v0_t1 one_v0 1.0
 x19_v0_t1 teammax_t1 1.0
 x19_v0_t1 teammin_t1 -1.0
 x19_v0_t1 slots_t1 -1.0
 x19_v0_t1 window_x19 1.0
 x19_v0_t1 bottleneck_x19 0.7650424210755334
 x20_v0_t1 obj 0.7102950811475647
 x20_v0_t1 one_v0 1.0
 x20_v0_t1 teammax_t1 1.0
 x20_v0_t1 teammin_t1 -1.0
 x20_v0_t1 slots_t1 -1.0
 x20_v0_t1 window_x20 1.0
 x20_v0_t1 bottleneck_x20 0.6023063173284364
 x21_v0_t1 obj 0.11355073339906409
 x21_v0_t1 one_v0 1.0
 x21_v0_t1 teammax_t1 1.0
 x21_v0_t1 teammin_t1 -1.0
 x21_v0_t1 slots_t1 -1.0
 x21_v0_t1 window_x21 1.0
 x21_v0_t1 bottleneck_x21 0.7066407541008041
 x22_v0_t1 obj 0.5526823179946831
 x22_v0_t1 one_v0 1.0
 x22_v0_t1 teammax_t1 1.0
 x22_v0_t1 teammin_t1 -1.0
 x22_v0_t1 slots_t1 -1.0
 x22_v0_t1 window_x22 1.0
 x22_v0_t1 bottleneck_x22 0.7648056264183482
 x23_v0_t1 obj 0.6081604342007383
 x23_v0_t1 one_v0 1.0
 x23_v0_t1 teammax_t1 1.0
 x23_v0_t1 teammin_t1 -1.0
 x23_v0_t1 slots_t1 -1.0
 x23_v0_t1 window_x23 1.0
 x23_v0_t1 bottleneck_x23 0.7642978998491561
 x24_v1_t1 obj 0.11976006574168772
 x24_v1_t1 one_v1 1.0
 x24_v1_t1 teammax_t1 1.0
 x24_v1_t1 teammin_t1 -1.0
 x24_v1_t1 slots_t1 -1.0
 x24_v1_t1 window_x24 1.0
 x24_v1_t1 bottleneck_x24 0.4176088601893332
 x25_v1_t1 obj 0.07165223215352028
 x25_v1_t1 one_v1 1.0
 x25_v1_t1 teammax_t1 1.0
 x25_v1_t1 teammin_t1 -1.0
 x25_v1_t1 slots_t1 -1.0
 x25_v1_t1 window_x25 1.0
 x25_v1_t1 bottleneck_x25 0.42255863373372454
 x26_v1_t1 obj 0.07149900367408174
 x26_v1_t1 one_v1 1.0
 x26_v1_t1 teammax_t1 1.0
 x26_v1_t1 teammin_t1 -1.0
 x26_v1_t1 slots_t1 -1.0
 x26_v1_t1 window_x26 1.0
 x26_v1_t1 bottleneck_x26 0.4556652321097272
 x27_v1_t1 obj 0.06804220792006371
 x27_v1_t1 one_v1 1.0
 x27_v1_t1 teammax_t1 1.0
 x27_v1_t1 teammin_t1 -1.0
 x27_v1_t1 slots_t1 -1.0
 x27_v1_t1 window_x27 1.0
 x27_v1_t1 bottleneck_x27 0.4452784222683599
 x28_v1_t1 obj 0.06903686543742232
 x28_v1_t1 one_v1 1.0
 x28_v1_t1 teammax_t1 1.0
 x28_v1_t1 teammin_t1 -1.0
 x28_v1_t1 slots_t1 -1.0
 x28_v1_t1 window_x28 1.0
 x28_v1_t1 bottleneck_x28 0.4502622939885018
 x29_v1_t1 obj 0.07276283129337685
 x29_v1_t1 one_v1 1.0
 x29_v1_t1 teammax_t1 1.0
 x29_v1_t1 teammin_t1 -1.0
 x29_v1_t1 slots_t1 -1.0
 x29_v1_t1 window_x29 1.0
 x29_v1_t1 bottleneck_x29 0.47637871806177046
 x30_v1_t1 obj 0.07737084704159804
 x30_v1_t1 one_v1 1.0
 x30_v1_t1 teammax_t1 1.0
 x30_v1_t1 teammin_t1 -1.0
 x30_v1_t1 slots_t1 -1.0
 x30_v1_t1 window_x30 1.0
 x30_v1_t1 bottleneck_x30 0.5414427353676362
 x31_v2_t1 obj 0.05874787228266707
 x31_v2_t1 one_v2 1.0
 x31_v2_t1 teammax_t1 1.0
 x31_v2_t1 teammin_t1 -1.0
 x31_v2_t1 slots_t1 -1.0
 x31_v2_t1 window_x31 1.0
 x31_v2_t1 bottleneck_x31 0.29193959578442047
 x32_v2_t1 obj 0.06077391071414777
 x32_v2_t1 one_v2 1.0
 x32_v2_t1 teammax_t1 1.0
 x32_v2_t1 teammin_t1 -1.0
 x32_v2_t1 slots_t1 -1.0
 x32_v2_t1 window_x32 1.0
 x32_v2_t1 bottleneck_x32 0.284092139136662
 x33_v2_t1 obj 0.07149763057359075
 x33_v2_t1 one_v2 1.0
 x33_v2_t1 teammax_t1 1.0
 x33_v2_t1 teammin_t1 -1.0
 x33_v2_t1 slots_t1 -1.0
 x33_v2_t1 window_x33 1.0
 x33_v2_t1 bottleneck_x33 0.2911292413642826
 x34_v2_t1 obj 0.07127671130594129
 x34_v2_t1 one_v2 1.0
 x34_v2_t1 teammax_t1 1.0
 x34_v2_t1 teammin_t1 -1.0
 x34_v2_t1 slots_t1 -1.0
 x34_v2_t1 window_x34 1.0
 x34_v2_t1 bottleneck_x34 0.2915006718494161
 x35_v2_t1 obj 0.05728647656112645
 x35_v2_t1 one_v2 1.0
 x35_v2_t1 teammax_t1 1.0
 x35_v2_t1 teammin_t1 -1.0
 x35_v2_t1 slots_t1 -1.0
 x35_v2_t1 window_x35 1.0
 x35_v2_t1 bottleneck_x35 0.29251333200196233
 x36_v2_t1 obj 0.07198381006962185
 x36_v2_t1 one_v2 1.0
 x36_v2_t1 teammax_t1 1.0
 x36_v2_t1 teammin_t1 -1.0
 x36_v2_t1 slots_t1 -1.0
 x36_v2_t1 window_x36 1.0
 x36_v2_t1 bottleneck_x36 0.2912336090493506
 x37_v2_t1 obj 0.14639554310279299
 x37_v2_t1 one_v2 1.0
 x37_v2_t1 teammax_t1 1.0
 x37_v2_t1 teammin_t1 -1.0
 x37_v2_t1 slots_t1 -1.0
 x37_v2_t1 window_x37 1.0
 x37_v2_t1 bottleneck_x37 0.44399587448113054
 x38_v0_t2 obj 0.5322201244011966
 x38_v0_t2 one_v0 1.0
 x38_v0_t2 teammax_t2 1.0
 x38_v0_t2 teammin_t2 -1.0
 x38_v0_t2 slots_t2 -1.0
 x38_v0_t2 window_x38 1.0
 x38_v0_t2 bottleneck_x38 0.7186045528345207
 x39_v0_t2 obj 0.732571823085366
 x39_v0_t2 one_v0 1.0
 x39_v0_t2 teammax_t2 1.0
 x39_v0_t2 teammin_t2 -1.0
 x39_v0_t2 slots_t2 -1.0
 x39_v0_t2 window_x39 1.0
 x39_v0_t2 bottleneck_x39 0.6724110389360767
 x40_v0_t2 obj 1.0
 x40_v0_t2 one_v0 1.0
 x40_v0_t2 teammax_t2 1.0
 x40_v0_t2 teammin_t2 -1.0
 x40_v0_t2 slots_t2 -1.0
 x40_v0_t2 window_x40 1.0
 x40_v0_t2 bottleneck_x40 0.715751596035884
 x41_v0_t2 obj 0.5191337474297428
 x41_v0_t2 one_v0 1.0
 x41_v0_t2 teammax_t2 1.0
 x41_v0_t2 teammin_t2 -1.0
 x41_v0_t2 slots_t2 -1.0
 x41_v0_t2 window_x41 1.0
 x41_v0_t2 bottleneck_x41 0.718721670596335
 x42_v1_t2 obj 0.07285598014419115
 x42_v1_t2 one_v1 1.0
 x42_v1_t2 teammax_t2 1.0
 x42_v1_t2 teammin_t2 -1.0
 x42_v1_t2 slots_t2 -1.0
 x42_v1_t2 window_x42 1.0
 x42_v1_t2 bottleneck_x42 0.4940834588242571
 x43_v1_t2 obj 0.08993174715024567
 x43_v1_t2 one_v1 1.0
 x43_v1_t2 teammax_t2 1.0
 x43_v1_t2 teammin_t2 -1.0
 x43_v1_t2 slots_t2 -1.0
 x43_v1_t2 window_x43 1.0
 x43_v1_t2 bottleneck_x43 0.4688526802118308
 x44_v1_t2 obj 0.09330296869599629
 x44_v1_t2 one_v1 1.0
 x44_v1_t2 teammax_t2 1.0
 x44_v1_t2 teammin_t2 -1.0
 x44_v1_t2 slots_t2 -1.0
 x44_v1_t2 window_x44 1.0
 x44_v1_t2 bottleneck_x44 0.6220556349637716
 x45_v1_t2 obj 0.0951619540393822
 x45_v1_t2 one_v1 1.0
 x45_v1_t2 teammax_t2 1.0
 x45_v1_t2 teammin_t2 -1.0
 x45_v1_t2 slots_t2 -1.0
 x45_v1_t2 window_x45 1.0
 x45_v1_t2 bottleneck_x45 0.6286426075960586
 x46_v1_t2 obj 0.07797350196219015
 x46_v1_t2 one_v1 1.0
 x46_v1_t2 teammax_t2 1.0
 x46_v1_t2 teammin_t2 -1.0
 x46_v1_t2 slots_t2 -1.0
 x46_v1_t2 window_x46 1.0
 x46_v1_t2 bottleneck_x46 0.5104384987503298
 x47_v1_t2 obj 0.07360285701856818
 x47_v1_t2 one_v1 1.0
 x47_v1_t2 teammax_t2 1.0
 x47_v1_t2 teammin_t2 -1.0
 x47_v1_t2 slots_t2 -1.0
 x47_v1_t2 window_x47 1.0
 x47_v1_t2 bottleneck_x47 0.4995774956116294
 x48_v1_t2 obj 0.07696640380539557
 x48_v1_t2 one_v1 1.0
 x48_v1_t2 teammax_t2 1.0
 x48_v1_t2 teammin_t2 -1.0
 x48_v1_t2 slots_t2 -1.0
 x48_v1_t2 window_x48 1.0
 x48_v1_t2 bottleneck_x48 0.5026372495100173
 x49_v1_t2 obj 0.07669497441112665
 x49_v1_t2 one_v1 1.0
 x49_v1_t2 teammax_t2 1.0
 x49_v1_t2 teammin_t2 -1.0
 x49_v1_t2 slots_t2 -1.0
 x49_v1_t2 window_x49 1.0
 x49_v1_t2 bottleneck_x49 0.5118821766628568
 x50_v1_t2 obj 0.07868224151228397
 x50_v1_t2 one_v1 1.0
 x50_v1_t2 teammax_t2 1.0
 x50_v1_t2 teammin_t2 -1.0
 x50_v1_t2 slots_t2 -1.0
 x50_v1_t2 window_x50 1.0
 x50_v1_t2 bottleneck_x50 0.5325974720399274
 x51_v2_t2 obj 0.06086132413935921
 x51_v2_t2 one_v2 1.0
 x51_v2_t2 teammax_t2 1.0
 x51_v2_t2 teammin_t2 -1.0
 x51_v2_t2 slots_t2 -1.0
 x51_v2_t2 window_x51 1.0
 x51_v2_t2 bottleneck_x51 0.329499740316353
 x52_v2_t2 obj 0.0700536113858052
 x52_v2_t2 one_v2 1.0
 x52_v2_t2 teammax_t2 1.0
 x52_v2_t2 teammin_t2 -1.0
 x52_v2_t2 slots_t2 -1.0
 x52_v2_t2 window_x52 1.0
 x52_v2_t2 bottleneck_x52 0.31690169911487603
 x53_v2_t2 obj 0.054821906616779145
 x53_v2_t2 one_v2 1.0
 x53_v2_t2 teammax_t2 1.0
 x53_v2_t2 teammin_t2 -1.0
 x53_v2_t2 slots_t2 -1.0
 x53_v2_t2 window_x53 1.0
 x53_v2_t2 bottleneck_x53 0.3321445840505242
 x54_v2_t2 obj 0.06145236688108281
 x54_v2_t2 one_v2 1.0
 x54_v2_t2 teammax_t2 1.0
 x54_v2_t2 teammin_t2 -1.0
 x54_v2_t2 slots_t2 -1.0
 x54_v2_t2 window_x54 1.0
 x54_v2_t2 bottleneck_x54 0.3292491096803024
 x55_v2_t2 obj 0.06084963959834061
 x55_v2_t2 one_v2 1.0
 x55_v2_t2 teammax_t2 1.0
 x55_v2_t2 teammin_t2 -1.0
 x55_v2_t2 slots_t2 -1.0
 x55_v2_t2 window_x55 1.0
 x55_v2_t2 bottleneck_x55 0.32951226703072073
 x56_v2_t2 obj 0.054916317055604805
 x56_v2_t2 one_v2 1.0
 x56_v2_t2 teammax_t2 1.0
 x56_v2_t2 teammin_t2 -1.0
 x56_v2_t2 slots_t2 -1.0
 x56_v2_t2 window_x56 1.0
 x56_v2_t2 bottleneck_x56 0.332113479967713
 x57_v2_t2 obj 0.06931570714840671
 x57_v2_t2 one_v2 1.0
 x57_v2_t2 teammax_t2 1.0
 x57_v2_t2 teammin_t2 -1.0
 x57_v2_t2 slots_t2 -1.0
 x57_v2_t2 window_x57 1.0
 x57_v2_t2 bottleneck_x57 0.4311084723430823
 x58_v0_t0 obj 0.0944810614679878
 x58_v0_t0 one_v0 1.0
 x58_v0_t0 teammax_t0 1.0
 x58_v0_t0 teammin_t0 -1.0
 x58_v0_t0 slots_t0 -1.0
 x58_v0_t0 window_x58 1.0
 x58_v0_t0 bottleneck_x58 0.7583398096876036
 x59_v0_t0 obj 0.0860752747071511
 x59_v0_t0 one_v0 1.0
 x59_v0_t0 teammax_t0 1.0
 x59_v0_t0 teammin_t0 -1.0
 x59_v0_t0 slots_t0 -1.0
 x59_v0_t0 window_x59 1.0
 x59_v0_t0 bottleneck_x59 0.8866565850214858
 x60_v0_t0 obj 0.0944810614679878
 x60_v0_t0 one_v0 1.0
 x60_v0_t0 teammax_t0 1.0
 x60_v0_t0 teammin_t0 -1.0
 x60_v0_t0 slots_t0 -1.0
 x60_v0_t0 window_x60 1.0
 x60_v0_t0 bottleneck_x60 0.7583398096876036
 x61_v0_t0 obj 0.0944810614679878
 x61_v0_t0 one_v0 1.0
 x61_v0_t0 teammax_t0 1.0
 x61_v0_t0 teammin_t0 -1.0
 x61_v0_t0 slots_t0 -1.0
 x61_v0_t0 window_x61 1.0
 x61_v0_t0 bottleneck_x61 0.7583398096876036
 x62_v0_t0 obj 0.1940275524827404
 x62_v0_t0 one_v0 1.0
 x62_v0_t0 teammax_t0 1.0
 x62_v0_t0 teammin_t0 -1.0
 x62_v0_t0 slots_t0 -1.0
 x62_v0_t0 window_x62 1.0
 x62_v0_t0 bottleneck_x62 0.6908274730127235
 x63_v1_t0 obj 0.05954547777506181
 x63_v1_t0 one_v1 1.0
 x63_v1_t0 teammax_t0 1.0
 x63_v1_t0 teammin_t0 -1.0
 x63_v1_t0 slots_t0 -1.0
 x63_v1_t0 window_x63 1.0
 x63_v1_t0 bottleneck_x63 0.47253338605325523
 x64_v1_t0 obj 0.059604522336196245
 x64_v1_t0 one_v1 1.0
 x64_v1_t0 teammax_t0 1.0
 x64_v1_t0 teammin_t0 -1.0
 x64_v1_t0 slots_t0 -1.0
 x64_v1_t0 window_x64 1.0
 x64_v1_t0 bottleneck_x64 0.47465061229962424
 x65_v1_t0 obj 0.052935799296455206
 x65_v1_t0 one_v1 1.0
 x65_v1_t0 teammax_t0 1.0
 x65_v1_t0 teammin_t0 -1.0
 x65_v1_t0 slots_t0 -1.0
 x65_v1_t0 window_x65 1.0
 x65_v1_t0 bottleneck_x65 0.5665118693963804
 x66_v1_t0 obj 0.05299484385758964
 x66_v1_t0 one_v1 1.0
 x66_v1_t0 teammax_t0 1.0
 x66_v1_t0 teammin_t0 -1.0
 x66_v1_t0 slots_t0 -1.0
 x66_v1_t0 window_x66 1.0
 x66_v1_t0 bottleneck_x66 0.5686290956427493
 x67_v1_t0 obj 0.06426684439238016
 x67_v1_t0 one_v1 1.0
 x67_v1_t0 teammax_t0 1.0
 x67_v1_t0 teammin_t0 -1.0
 x67_v1_t0 slots_t0 -1.0
 x67_v1_t0 window_x67 1.0
 x67_v1_t0 bottleneck_x67 0.650972888955981
 x68_v2_t0 obj 0.04379957633645262
 x68_v2_t0 one_v2 1.0
 x68_v2_t0 teammax_t0 1.0
 x68_v2_t0 teammin_t0 -1.0
 x68_v2_t0 slots_t0 -1.0
 x68_v2_t0 window_x68 1.0
 x68_v2_t0 bottleneck_x68 0.32464611930154536
 x69_v2_t0 obj 0.04379957633645262
 x69_v2_t0 one_v2 1.0
 x69_v2_t0 teammax_t0 1.0
 x69_v2_t0 teammin_t0 -1.0
 x69_v2_t0 slots_t0 -1.0
 x69_v2_t0 window_x69 1.0
 x69_v2_t0 bottleneck_x69 0.32464611930154536
 x70_v2_t0 obj 0.043714182433147536
 x70_v2_t0 one_v2 1.0
 x70_v2_t0 teammax_t0 1.0
 x70_v2_t0 teammin_t0 -1.0
 x70_v2_t0 slots_t0 -1.0
 x70_v2_t0 window_x70 1.0
 x70_v2_t0 bottleneck_x70 0.3245656142569966
 x71_v2_t0 obj 0.039084134982812546
 x71_v2_t0 one_v2 1.0
 x71_v2_t0 teammax_t0 1.0
 x71_v2_t0 teammin_t0 -1.0
 x71_v2_t0 slots_t0 -1.0
 x71_v2_t0 window_x71 1.0
 x71_v2_t0 bottleneck_x71 0.3888045069684865
 x72_v2_t0 obj 0.039084134982812546
 x72_v2_t0 one_v2 1.0
 x72_v2_t0 teammax_t0 1.0
 x72_v2_t0 teammin_t0 -1.0
 x72_v2_t0 slots_t0 -1.0
 x72_v2_t0 window_x72 1.0
 x72_v2_t0 bottleneck_x72 0.3888045069684865
 x73_v0_t1 obj 0.21059862126005752
 x73_v0_t1 one_v0 1.0
 x73_v0_t1 teammax_t1 1.0
 x73_v0_t1 teammin_t1 -1.0
 x73_v0_t1 slots_t1 -1.0
 x73_v0_t1 window_x73 1.0
 x73_v0_t1 bottleneck_x73 0.554538654393059
 x74_v0_t1 obj 0.2107413883183349
 x74_v0_t1 one_v0 1.0
 x74_v0_t1 teammax_t1 1.0
 x74_v0_t1 teammin_t1 -1.0
 x74_v0_t1 slots_t1 -1.0
 x74_v0_t1 window_x74 1.0
 x74_v0_t1 bottleneck_x74 0.554538654393059
 x75_v0_t1 obj 0.2118229190258076
 x75_v0_t1 one_v0 1.0
 x75_v0_t1 teammax_t1 1.0
 x75_v0_t1 teammin_t1 -1.0
 x75_v0_t1 slots_t1 -1.0
 x75_v0_t1 window_x75 1.0
 x75_v0_t1 bottleneck_x75 0.554538654393059
 x76_v0_t1 obj 0.21297086432565024
 x76_v0_t1 one_v0 1.0
 x76_v0_t1 teammax_t1 1.0
 x76_v0_t1 teammin_t1 -1.0
 x76_v0_t1 slots_t1 -1.0
 x76_v0_t1 window_x76 1.0
 x76_v0_t1 bottleneck_x76 0.554538654393059
 x77_v0_t1 obj 0.21059862126005752
 x77_v0_t1 one_v0 1.0
 x77_v0_t1 teammax_t1 1.0
 x77_v0_t1 teammin_t1 -1.0
 x77_v0_t1 slots_t1 -1.0
 x77_v0_t1 window_x77 1.0
 x77_v0_t1 bottleneck_x77 0.554538654393059
 x78_v1_t1 obj 0.0927665510222771
 x78_v1_t1 one_v1 1.0
 x78_v1_t1 teammax_t1 1.0
 x78_v1_t1 teammin_t1 -1.0
 x78_v1_t1 slots_t1 -1.0
 x78_v1_t1 window_x78 1.0
 x78_v1_t1 bottleneck_x78 0.5037322741320371
 x79_v1_t1 obj 0.09282559558341154
 x79_v1_t1 one_v1 1.0
 x79_v1_t1 teammax_t1 1.0
 x79_v1_t1 teammin_t1 -1.0
 x79_v1_t1 slots_t1 -1.0
 x79_v1_t1 window_x79 1.0
 x79_v1_t1 bottleneck_x79 0.505849500378406
 x80_v1_t1 obj 0.09287881229887121
 x80_v1_t1 one_v1 1.0
 x80_v1_t1 teammax_t1 1.0
 x80_v1_t1 teammin_t1 -1.0
 x80_v1_t1 slots_t1 -1.0
 x80_v1_t1 window_x80 1.0
 x80_v1_t1 bottleneck_x80 0.5037322741320371
 x81_v1_t1 obj 0.09293785686000565
 x81_v1_t1 one_v1 1.0
 x81_v1_t1 teammax_t1 1.0
 x81_v1_t1 teammin_t1 -1.0
 x81_v1_t1 slots_t1 -1.0
 x81_v1_t1 window_x81 1.0
 x81_v1_t1 bottleneck_x81 0.505849500378406
 x82_v1_t1 obj 0.0937292467013284
 x82_v1_t1 one_v1 1.0
 x82_v1_t1 teammax_t1 1.0
 x82_v1_t1 teammin_t1 -1.0
 x82_v1_t1 slots_t1 -1.0
 x82_v1_t1 window_x82 1.0
 x82_v1_t1 bottleneck_x82 0.5037322741320371
 x83_v2_t1 obj 0.0674999761530635
 x83_v2_t1 one_v2 1.0
 x83_v2_t1 teammax_t1 1.0
 x83_v2_t1 teammin_t1 -1.0
 x83_v2_t1 slots_t1 -1.0
 x83_v2_t1 window_x83 1.0
 x83_v2_t1 bottleneck_x83 0.345945360201483
 x84_v2_t1 obj 0.06758006499063375
 x84_v2_t1 one_v2 1.0
 x84_v2_t1 teammax_t1 1.0
 x84_v2_t1 teammin_t1 -1.0
 x84_v2_t1 slots_t1 -1.0
 x84_v2_t1 window_x84 1.0
 x84_v2_t1 bottleneck_x84 0.345945360201483
 x85_v2_t1 obj 0.0674999761530635
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x85_v2_t1 bottleneck_x85 0.345945360201483
 x86_v2_t1 obj 0.06758006499063375
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x86_v2_t1 bottleneck_x86 0.345945360201483
 x87_v2_t1 obj 0.06818677733872815
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x87_v2_t1 bottleneck_x87 0.345945360201483
 x88_v0_t2 obj 0.21277825830965633
 x88_v0_t2 one_v0 1.0
 x88_v0_t2 teammax_t2 1.0
 x88_v0_t2 teammin_t2 -1.0
 x88_v0_t2 slots_t2 -1.0
 x88_v0_t2 window_x88 1.0
 x88_v0_t2 bottleneck_x88 0.5356962645436756
 x89_v0_t2 obj 0.21309958561469475
 x89_v0_t2 one_v0 1.0
 x89_v0_t2 teammax_t2 1.0
 x89_v0_t2 teammin_t2 -1.0
 x89_v0_t2 slots_t2 -1.0
 x89_v0_t2 window_x89 1.0
 x89_v0_t2 bottleneck_x89 0.5356962645436756
 x90_v0_t2 obj 0.21488971055854567
 x90_v0_t2 one_v0 1.0
 x90_v0_t2 teammax_t2 1.0
 x90_v0_t2 teammin_t2 -1.0
 x90_v0_t2 slots_t2 -1.0
 x90_v0_t2 window_x90 1.0
 x90_v0_t2 bottleneck_x90 0.5356962645436756
 x91_v0_t2 obj 0.21277825830965633
 x91_v0_t2 one_v0 1.0
 x91_v0_t2 teammax_t2 1.0
 x91_v0_t2 teammin_t2 -1.0
 x91_v0_t2 slots_t2 -1.0
 x91_v0_t2 window_x91 1.0
 x91_v0_t2 bottleneck_x91 0.5356962645436756
 x92_v0_t2 obj 0.4930605329720283
 x92_v0_t2 one_v0 1.0
 x92_v0_t2 teammax_t2 1.0
 x92_v0_t2 teammin_t2 -1.0
 x92_v0_t2 slots_t2 -1.0
 x92_v0_t2 window_x92 1.0
 x92_v0_t2 bottleneck_x92 0.6725912867806336
 x93_v1_t2 obj 0.09448045365956842
 x93_v1_t2 one_v1 1.0
 x93_v1_t2 teammax_t2 1.0
 x93_v1_t2 teammin_t2 -1.0
 x93_v1_t2 slots_t2 -1.0
 x93_v1_t2 window_x93 1.0
 x93_v1_t2 bottleneck_x93 0.4899322139606575
 x94_v1_t2 obj 0.09453949822070287
 x94_v1_t2 one_v1 1.0
 x94_v1_t2 teammax_t2 1.0
 x94_v1_t2 teammin_t2 -1.0
 x94_v1_t2 slots_t2 -1.0
 x94_v1_t2 window_x94 1.0
 x94_v1_t2 bottleneck_x94 0.4920494402070265
 x95_v1_t2 obj 0.09473312128404314
 x95_v1_t2 one_v1 1.0
 x95_v1_t2 teammax_t2 1.0
 x95_v1_t2 teammin_t2 -1.0
 x95_v1_t2 slots_t2 -1.0
 x95_v1_t2 window_x95 1.0
 x95_v1_t2 bottleneck_x95 0.4899322139606575
 x96_v1_t2 obj 0.09479216584517758
 x96_v1_t2 one_v1 1.0
 x96_v1_t2 teammax_t2 1.0
 x96_v1_t2 teammin_t2 -1.0
 x96_v1_t2 slots_t2 -1.0
 x96_v1_t2 window_x96 1.0
 x96_v1_t2 bottleneck_x96 0.4920494402070265
 x97_v1_t2 obj 0.09614074089801124
 x97_v1_t2 one_v1 1.0
 x97_v1_t2 teammax_t2 1.0
 x97_v1_t2 teammin_t2 -1.0
 x97_v1_t2 slots_t2 -1.0
 x97_v1_t2 window_x97 1.0
 x97_v1_t2 bottleneck_x97 0.4899322139606575
 x98_v2_t2 obj 0.06872269937600915
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x98_v2_t2 bottleneck_x98 0.33652416527679113
 x99_v2_t2 obj 0.06872269937600915
 x99_v2_t2 one_v2 1.0
 x99_v2_t2 teammax_t2 1.0
 x99_v2_t2 teammin_t2 -1.0
 x99_v2_t2 slots_t2 -1.0
 x99_v2_t2 window_x99 1.0
 x99_v2_t2 bottleneck_x99 0.33652416527679113
 x100_v2_t2 obj 0.06890295615688444
 x100_v2_t2 one_v2 1.0
 x100_v2_t2 teammax_t2 1.0
 x100_v2_t2 teammin_t2 -1.0
 x100_v2_t2 slots_t2 -1.0
 x100_v2_t2 window_x100 1.0
 x100_v2_t2 bottleneck_x100 0.33652416527679113
 x101_v2_t2 obj 0.06890295615688444
 x101_v2_t2 one_v2 1.0
 x101_v2_t2 teammax_t2 1.0
 x101_v2_t2 teammin_t2 -1.0
 x101_v2_t2 slots_t2 -1.0
 x101_v2_t2 window_x101 1.0
 x101_v2_t2 bottleneck_x101 0.33652416527679113
 x102_v2_t2 obj 0.06990717258880072
 x102_v2_t2 one_v2 1.0
 x102_v2_t2 teammax_t2 1.0
 x102_v2_t2 teammin_t2 -1.0
 x102_v2_t2 slots_t2 -1.0
 x102_v2_t2 window_x102 1.0
 x102_v2_t2 bottleneck_x102 0.33652416527679113
 y0 obj -2.5
 y0 teammax_t0 -3.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -3.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -5.0
 y2 teammax_t2 -3.0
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
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 z_t1_3 obj -0.3333333333333333
 z_t1_3 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
 tot_t1_0 window_x19 -1.0
 tot_t1_0 window_x20 -1.0
 tot_t1_0 window_x21 -1.0
 tot_t1_0 window_x22 -1.0
 tot_t1_0 window_x23 -1.0
 tot_t1_0 window_x24 -1.0
 tot_t1_0 window_x25 -1.0
 tot_t1_0 window_x26 -1.0
 tot_t1_0 window_x27 -1.0
 tot_t1_0 window_x28 -1.0
 tot_t1_0 window_x29 -1.0
 tot_t1_0 window_x30 -1.0
 tot_t1_0 window_x31 -1.0
 tot_t1_0 window_x32 -1.0
 tot_t1_0 window_x33 -1.0
 tot_t1_0 window_x34 -1.0
 tot_t1_0 window_x35 -1.0
 tot_t1_0 window_x36 -1.0
 tot_t1_0 window_x37 -1.0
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
 MARKER 'MARKER' 'INTEND'
 z_t2_1 obj -1.0
 z_t2_1 slots_t2 1.0
 z_t2_2 obj -0.5
 z_t2_2 slots_t2 1.0
 z_t2_3 obj -0.3333333333333333
 z_t2_3 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
 tot_t2_0 window_x38 -1.0
 tot_t2_0 window_x39 -1.0
 tot_t2_0 window_x40 -1.0
 tot_t2_0 window_x41 -1.0
 tot_t2_0 window_x42 -1.0
 tot_t2_0 window_x43 -1.0
 tot_t2_0 window_x44 -1.0
 tot_t2_0 window_x45 -1.0
 tot_t2_0 window_x46 -1.0
 tot_t2_0 window_x47 -1.0
 tot_t2_0 window_x48 -1.0
 tot_t2_0 window_x49 -1.0
 tot_t2_0 window_x50 -1.0
 tot_t2_0 window_x51 -1.0
 tot_t2_0 window_x52 -1.0
 tot_t2_0 window_x53 -1.0
 tot_t2_0 window_x54 -1.0
 tot_t2_0 window_x55 -1.0
 tot_t2_0 window_x56 -1.0
 tot_t2_0 window_x57 -1.0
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
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v0_t0
 BV bnd x2_v0_t0
 BV bnd x3_v0_t0
 BV bnd x4_v0_t0
 BV bnd x5_v0_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
 BV bnd x15_v2_t0
 BV bnd x16_v2_t0
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v0_t1
 BV bnd x20_v0_t1
 BV bnd x21_v0_t1
 BV bnd x22_v0_t1
 BV bnd x23_v0_t1
 BV bnd x24_v1_t1
 BV bnd x25_v1_t1
 BV bnd x26_v1_t1
 BV bnd x27_v1_t1
 BV bnd x28_v1_t1
 BV bnd x29_v1_t1
 BV bnd x30_v1_t1
 BV bnd x31_v2_t1
 BV bnd x32_v2_t1
 BV bnd x33_v2_t1
 BV bnd x34_v2_t1
 BV bnd x35_v2_t1
 BV bnd x36_v2_t1
 BV bnd x37_v2_t1
 BV bnd x38_v0_t2
 BV bnd x39_v0_t2
 BV bnd x40_v0_t2
 BV bnd x41_v0_t2
 BV bnd x42_v1_t2
 BV bnd x43_v1_t2
 BV bnd x44_v1_t2
 BV bnd x45_v1_t2
 BV bnd x46_v1_t2
 BV bnd x47_v1_t2
 BV bnd x48_v1_t2
 BV bnd x49_v1_t2
 BV bnd x50_v1_t2
 BV bnd x51_v2_t2
 BV bnd x52_v2_t2
 BV bnd x53_v2_t2
 BV bnd x54_v2_t2
 BV bnd x55_v2_t2
 BV bnd x56_v2_t2
 BV bnd x57_v2_t2
 BV bnd x58_v0_t0
 BV bnd x59_v0_t0
 BV bnd x60_v0_t0
 BV bnd x61_v0_t0
 BV bnd x62_v0_t0
 BV bnd x63_v1_t0
 BV bnd x64_v1_t0
 BV bnd x65_v1_t0
 BV bnd x66_v1_t0
 BV bnd x67_v1_t0
 BV bnd x68_v2_t0
 BV bnd x69_v2_t0
 BV bnd x70_v2_t0
 BV bnd x71_v2_t0
 BV bnd x72_v2_t0
 BV bnd x73_v0_t1
 BV bnd x74_v0_t1
 BV bnd x75_v0_t1
 BV bnd x76_v0_t1
 BV bnd x77_v0_t1
 BV bnd x78_v1_t1
 BV bnd x79_v1_t1
 BV bnd x80_v1_t1
 BV bnd x81_v1_t1
 BV bnd x82_v1_t1
 BV bnd x83_v2_t1
 BV bnd x84_v2_t1
 BV bnd x85_v2_t1
 BV bnd x86_v2_t1
 BV bnd x87_v2_t1
 BV bnd x88_v0_t2
 BV bnd x89_v0_t2
 BV bnd x90_v0_t2
 BV bnd x91_v0_t2
 BV bnd x92_v0_t2
 BV bnd x93_v1_t2
 BV bnd x94_v1_t2
 BV bnd x95_v1_t2
 BV bnd x96_v1_t2
 BV bnd x97_v1_t2
 BV bnd x98_v2_t2
 BV bnd x99_v2_t2
 BV bnd x100_v2_t2
 BV bnd x101_v2_t2
 BV bnd x102_v2_t2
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
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 BV bnd tot_t2_0
ENDATA
