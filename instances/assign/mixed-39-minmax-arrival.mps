NAME mixed-39-minmax-arrival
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.7310948559657494
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.7514439423509308
 x1_v0_t0 obj 0.8749296014125078
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.731332710045948
 x2_v0_t0 obj 1.0
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.7720291493163205
 x3_v0_t0 obj 0.8463899438216816
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.7542848666288594
 x4_v0_t0 obj 0.6976897877325698
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.762779266925413
 x5_v0_t0 obj 0.7555540397030513
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.7744630019499493
 x6_v1_t0 obj 0.46314162472249176
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.4025284539570134
 x7_v1_t0 obj 0.48982782163276556
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.3889882035333611
 x8_v1_t0 obj 0.48856917045727605
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.5054462176301889
 x9_v1_t0 obj 0.463762929231426
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.45703765795541135
 x10_v1_t0 obj 0.4588962710003063
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.4312122691514286
 x11_v1_t0 obj 0.4588971043699425
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.4165962512014677
 x12_v1_t0 obj 0.47518631327081934
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.3980500939627442
 x13_v1_t0 obj 0.5134546867123468
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.4025620782879465
 x14_v1_t0 obj 0.8817673960513983
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.4532751713547712
 x15_v2_t0 obj 0.05646810969323482
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.07161532204196396
 x16_v2_t0 obj 0.13043664783696263
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.08254159671529605
 x17_v2_t0 obj 0.08422447371234458
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.07318585917724019
 x18_v2_t0 obj 0.05567900961931077
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.08147786783055413
 x19_v2_t0 obj 0.07375833453072718
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.1039150333993043
 x20_v2_t0 obj 0.13811649848291382
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.13303088459344695
 x21_v3_t0 obj 0.328327292668553
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x21_v3_t0 bottleneck_x21 0.07568520935941368
 x22_v3_t0 obj 0.33006703015469047
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.08112611813153843
 x23_v3_t0 obj 0.36351424135169746
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.08701422850848316
 x24_v4_t0 obj 0.5636069243451282
 x24_v4_t0 one_v4 1.0
 x24_v4_t0 teammax_t0 1.0
 x24_v4_t0 teammin_t0 -1.0
 x24_v4_t0 slots_t0 -1.0
 x24_v4_t0 window_x24 1.0
 x24_v4_t0 bottleneck_x24 0.3189121384150728
 x25_v4_t0 obj 0.6416142712939328
 x25_v4_t0 one_v4 1.0
 x25_v4_t0 teammax_t0 1.0
 x25_v4_t0 teammin_t0 -1.0
 x25_v4_t0 slots_t0 -1.0
 x25_v4_t0 window_x25 1.0
 x25_v4_t0 bottleneck_x25 0.34378075876432157
 x26_v4_t0 obj 0.5889680757813883
 x26_v4_t0 one_v4 1.0
 x26_v4_t0 teammax_t0 1.0
 x26_v4_t0 teammin_t0 -1.0
 x26_v4_t0 slots_t0 -1.0
 x26_v4_t0 window_x26 1.0
 x26_v4_t0 bottleneck_x26 0.32976036575349466
 x27_v4_t0 obj 0.5558341851974555
 x27_v4_t0 one_v4 1.0
 x27_v4_t0 teammax_t0 1.0
 x27_v4_t0 teammin_t0 -1.0
 x27_v4_t0 slots_t0 -1.0
 x27_v4_t0 window_x27 1.0
 x27_v4_t0 bottleneck_x27 0.32102411502775907
 x28_v4_t0 obj 0.5540258080241098
 x28_v4_t0 one_v4 1.0
 x28_v4_t0 teammax_t0 1.0
 x28_v4_t0 teammin_t0 -1.0
 x28_v4_t0 slots_t0 -1.0
 x28_v4_t0 window_x28 1.0
 x28_v4_t0 bottleneck_x28 0.32820711839747785
 x29_v5_t0 obj 0.4672184930295
 x29_v5_t0 one_v5 1.0
 x29_v5_t0 teammax_t0 1.0
 x29_v5_t0 teammin_t0 -1.0
 x29_v5_t0 slots_t0 -1.0
 x29_v5_t0 window_x29 1.0
 x29_v5_t0 bottleneck_x29 0.2188714425137376
 x30_v5_t0 obj 0.4772070050304899
 x30_v5_t0 one_v5 1.0
 x30_v5_t0 teammax_t0 1.0
 x30_v5_t0 teammin_t0 -1.0
 x30_v5_t0 slots_t0 -1.0
 x30_v5_t0 window_x30 1.0
 x30_v5_t0 bottleneck_x30 0.23270218356471334
 x31_v5_t0 obj 0.46884161956994885
 x31_v5_t0 one_v5 1.0
 x31_v5_t0 teammax_t0 1.0
 x31_v5_t0 teammin_t0 -1.0
 x31_v5_t0 slots_t0 -1.0
 x31_v5_t0 window_x31 1.0
 x31_v5_t0 bottleneck_x31 0.21234613873970087
 x32_v5_t0 obj 0.5082441207010288
 x32_v5_t0 one_v5 1.0
 x32_v5_t0 teammax_t0 1.0
 x32_v5_t0 teammin_t0 -1.0
 x32_v5_t0 slots_t0 -1.0
 x32_v5_t0 window_x32 1.0
 x32_v5_t0 bottleneck_x32 0.22432167325418703
 x33_v5_t0 obj 0.7798177096523992
 x33_v5_t0 one_v5 1.0
 x33_v5_t0 teammax_t0 1.0
 x33_v5_t0 teammin_t0 -1.0
 x33_v5_t0 slots_t0 -1.0
 x33_v5_t0 window_x33 1.0
 x33_v5_t0 bottleneck_x33 0.3120945357374288
 x34_v5_t0 obj 0.9274901258253383
 x34_v5_t0 one_v5 1.0
 x34_v5_t0 teammax_t0 1.0
 x34_v5_t0 teammin_t0 -1.0
 x34_v5_t0 slots_t0 -1.0
 x34_v5_t0 window_x34 1.0
 x34_v5_t0 bottleneck_x34 0.33757591392859404
 x35_v5_t0 obj 0.5224889254264786
 x35_v5_t0 one_v5 1.0
 x35_v5_t0 teammax_t0 1.0
 x35_v5_t0 teammin_t0 -1.0
 x35_v5_t0 slots_t0 -1.0
 x35_v5_t0 window_x35 1.0
 x35_v5_t0 bottleneck_x35 0.2804612062036554
 x36_v5_t0 obj 0.49209052400112335
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x36_v5_t0 bottleneck_x36 0.2564438700199406
 x37_v6_t0 obj 0.03449549287951115
 x37_v6_t0 one_v6 1.0
 x37_v6_t0 teammax_t0 1.0
 x37_v6_t0 teammin_t0 -1.0
 x37_v6_t0 slots_t0 -1.0
 x37_v6_t0 window_x37 1.0
 x37_v6_t0 bottleneck_x37 0.04423582067749429
 x38_v6_t0 obj 0.03449549287951115
 x38_v6_t0 one_v6 1.0
 x38_v6_t0 teammax_t0 1.0
 x38_v6_t0 teammin_t0 -1.0
 x38_v6_t0 slots_t0 -1.0
 x38_v6_t0 window_x38 1.0
 x38_v6_t0 bottleneck_x38 0.04423582067749429
 x39_v6_t0 obj 0.03449549287951115
 x39_v6_t0 one_v6 1.0
 x39_v6_t0 teammax_t0 1.0
 x39_v6_t0 teammin_t0 -1.0
 x39_v6_t0 slots_t0 -1.0
 x39_v6_t0 window_x39 1.0
 x39_v6_t0 bottleneck_x39 0.04423582067749429
 x40_v6_t0 obj 0.03449549287951115
 x40_v6_t0 one_v6 1.0
 x40_v6_t0 teammax_t0 1.0
 x40_v6_t0 teammin_t0 -1.0
 x40_v6_t0 slots_t0 -1.0
 x40_v6_t0 window_x40 1.0
 x40_v6_t0 bottleneck_x40 0.04423582067749429
 x41_v6_t0 obj 0.03449549287951115
 x41_v6_t0 one_v6 1.0
 x41_v6_t0 teammax_t0 1.0
 x41_v6_t0 teammin_t0 -1.0
 x41_v6_t0 slots_t0 -1.0
 x41_v6_t0 window_x41 1.0
 x41_v6_t0 bottleneck_x41 0.04423582067749429
 x42_v7_t0 obj 0.4590508881767347
 x42_v7_t0 one_v7 1.0
 x42_v7_t0 teammax_t0 1.0
 x42_v7_t0 teammin_t0 -1.0
 x42_v7_t0 slots_t0 -1.0
 x42_v7_t0 window_x42 1.0
 x42_v7_t0 bottleneck_x42 0.2373757538678677
 x43_v7_t0 obj 0.6668492301028518
 x43_v7_t0 one_v7 1.0
 x43_v7_t0 teammax_t0 1.0
 x43_v7_t0 teammin_t0 -1.0
 x43_v7_t0 slots_t0 -1.0
 x43_v7_t0 window_x43 1.0
 x43_v7_t0 bottleneck_x43 0.28087005430991346
 x44_v7_t0 obj 0.5030549936793449
 x44_v7_t0 one_v7 1.0
 x44_v7_t0 teammax_t0 1.0
 x44_v7_t0 teammin_t0 -1.0
 x44_v7_t0 slots_t0 -1.0
 x44_v7_t0 window_x44 1.0
 x44_v7_t0 bottleneck_x44 0.25583948463245876
 x45_v7_t0 obj 0.45694837743146094
 x45_v7_t0 one_v7 1.0
 x45_v7_t0 teammax_t0 1.0
 x45_v7_t0 teammin_t0 -1.0
 x45_v7_t0 slots_t0 -1.0
 x45_v7_t0 window_x45 1.0
 x45_v7_t0 bottleneck_x45 0.2402597383644554
 x46_v7_t0 obj 0.46485416964694576
 x46_v7_t0 one_v7 1.0
 x46_v7_t0 teammax_t0 1.0
 x46_v7_t0 teammin_t0 -1.0
 x46_v7_t0 slots_t0 -1.0
 x46_v7_t0 window_x46 1.0
 x46_v7_t0 bottleneck_x46 0.2586951624909992
 x47_v7_t0 obj 0.4851778588271229
 x47_v7_t0 one_v7 1.0
 x47_v7_t0 teammax_t0 1.0
 x47_v7_t0 teammin_t0 -1.0
 x47_v7_t0 slots_t0 -1.0
 x47_v7_t0 window_x47 1.0
 x47_v7_t0 bottleneck_x47 0.2812008915455233
 x48_v7_t0 obj 0.8064950818026574
 x48_v7_t0 one_v7 1.0
 x48_v7_t0 teammax_t0 1.0
 x48_v7_t0 teammin_t0 -1.0
 x48_v7_t0 slots_t0 -1.0
 x48_v7_t0 window_x48 1.0
 x48_v7_t0 bottleneck_x48 0.35296534565517546
 x49_v8_t0 obj 0.6759717417476445
 x49_v8_t0 one_v8 1.0
 x49_v8_t0 teammax_t0 1.0
 x49_v8_t0 teammin_t0 -1.0
 x49_v8_t0 slots_t0 -1.0
 x49_v8_t0 window_x49 1.0
 x49_v8_t0 bottleneck_x49 0.651407342464374
 x50_v8_t0 obj 0.9522674367445878
 x50_v8_t0 one_v8 1.0
 x50_v8_t0 teammax_t0 1.0
 x50_v8_t0 teammin_t0 -1.0
 x50_v8_t0 slots_t0 -1.0
 x50_v8_t0 window_x50 1.0
 x50_v8_t0 bottleneck_x50 0.483461139834105
 x51_v8_t0 obj 0.7216289657449521
 x51_v8_t0 one_v8 1.0
 x51_v8_t0 teammax_t0 1.0
 x51_v8_t0 teammin_t0 -1.0
 x51_v8_t0 slots_t0 -1.0
 x51_v8_t0 window_x51 1.0
 x51_v8_t0 bottleneck_x51 0.6471281172156933
 x52_v8_t0 obj 0.8683558432523258
 x52_v8_t0 one_v8 1.0
 x52_v8_t0 teammax_t0 1.0
 x52_v8_t0 teammin_t0 -1.0
 x52_v8_t0 slots_t0 -1.0
 x52_v8_t0 window_x52 1.0
 x52_v8_t0 bottleneck_x52 0.43027432003122357
 x53_v8_t0 obj 0.6800847119767128
 x53_v8_t0 one_v8 1.0
 x53_v8_t0 teammax_t0 1.0
 x53_v8_t0 teammin_t0 -1.0
 x53_v8_t0 slots_t0 -1.0
 x53_v8_t0 window_x53 1.0
 x53_v8_t0 bottleneck_x53 0.6919960691701966
 x54_v8_t0 obj 0.6717965384626914
 x54_v8_t0 one_v8 1.0
 x54_v8_t0 teammax_t0 1.0
 x54_v8_t0 teammin_t0 -1.0
 x54_v8_t0 slots_t0 -1.0
 x54_v8_t0 window_x54 1.0
 x54_v8_t0 bottleneck_x54 0.6697468322115439
 x55_v0_t0 obj 0.6592359955810361
 x55_v0_t0 one_v0 1.0
 x55_v0_t0 teammax_t0 1.0
 x55_v0_t0 teammin_t0 -1.0
 x55_v0_t0 slots_t0 -1.0
 x55_v0_t0 window_x55 1.0
 x55_v0_t0 bottleneck_x55 0.9340806727009039
 x56_v0_t0 obj 0.5916321591821032
 x56_v0_t0 one_v0 1.0
 x56_v0_t0 teammax_t0 1.0
 x56_v0_t0 teammin_t0 -1.0
 x56_v0_t0 slots_t0 -1.0
 x56_v0_t0 window_x56 1.0
 x56_v0_t0 bottleneck_x56 0.9996911539022383
 x57_v0_t0 obj 0.5910669815052984
 x57_v0_t0 one_v0 1.0
 x57_v0_t0 teammax_t0 1.0
 x57_v0_t0 teammin_t0 -1.0
 x57_v0_t0 slots_t0 -1.0
 x57_v0_t0 window_x57 1.0
 x57_v0_t0 bottleneck_x57 1.0
 x58_v0_t0 obj 0.6757345238704324
 x58_v0_t0 one_v0 1.0
 x58_v0_t0 teammax_t0 1.0
 x58_v0_t0 teammin_t0 -1.0
 x58_v0_t0 slots_t0 -1.0
 x58_v0_t0 window_x58 1.0
 x58_v0_t0 bottleneck_x58 0.9340806727009039
 x59_v0_t0 obj 0.6075655097946946
 x59_v0_t0 one_v0 1.0
 x59_v0_t0 teammax_t0 1.0
 x59_v0_t0 teammin_t0 -1.0
 x59_v0_t0 slots_t0 -1.0
 x59_v0_t0 window_x59 1.0
 x59_v0_t0 bottleneck_x59 1.0
 x60_v1_t0 obj 0.64275290612543
 x60_v1_t0 one_v1 1.0
 x60_v1_t0 teammax_t0 1.0
 x60_v1_t0 teammin_t0 -1.0
 x60_v1_t0 slots_t0 -1.0
 x60_v1_t0 window_x60 1.0
 x60_v1_t0 bottleneck_x60 0.37860282418408653
 x61_v1_t0 obj 0.4623586759142875
 x61_v1_t0 one_v1 1.0
 x61_v1_t0 teammax_t0 1.0
 x61_v1_t0 teammin_t0 -1.0
 x61_v1_t0 slots_t0 -1.0
 x61_v1_t0 window_x61 1.0
 x61_v1_t0 bottleneck_x61 0.4676964983914818
 x62_v1_t0 obj 0.4108630928090765
 x62_v1_t0 one_v1 1.0
 x62_v1_t0 teammax_t0 1.0
 x62_v1_t0 teammin_t0 -1.0
 x62_v1_t0 slots_t0 -1.0
 x62_v1_t0 window_x62 1.0
 x62_v1_t0 bottleneck_x62 0.5163273644019599
 x63_v1_t0 obj 0.4104310891825531
 x63_v1_t0 one_v1 1.0
 x63_v1_t0 teammax_t0 1.0
 x63_v1_t0 teammin_t0 -1.0
 x63_v1_t0 slots_t0 -1.0
 x63_v1_t0 window_x63 1.0
 x63_v1_t0 bottleneck_x63 0.5165538515403185
 x64_v1_t0 obj 0.4627153195848895
 x64_v1_t0 one_v1 1.0
 x64_v1_t0 teammax_t0 1.0
 x64_v1_t0 teammin_t0 -1.0
 x64_v1_t0 slots_t0 -1.0
 x64_v1_t0 window_x64 1.0
 x64_v1_t0 bottleneck_x64 0.48108694551112224
 x65_v2_t0 obj 0.07846679560448358
 x65_v2_t0 one_v2 1.0
 x65_v2_t0 teammax_t0 1.0
 x65_v2_t0 teammin_t0 -1.0
 x65_v2_t0 slots_t0 -1.0
 x65_v2_t0 window_x65 1.0
 x65_v2_t0 bottleneck_x65 0.06785134229801695
 x66_v2_t0 obj 0.055097551274923065
 x66_v2_t0 one_v2 1.0
 x66_v2_t0 teammax_t0 1.0
 x66_v2_t0 teammin_t0 -1.0
 x66_v2_t0 slots_t0 -1.0
 x66_v2_t0 window_x66 1.0
 x66_v2_t0 bottleneck_x66 0.09989650089403078
 x67_v2_t0 obj 0.054641983814225706
 x67_v2_t0 one_v2 1.0
 x67_v2_t0 teammax_t0 1.0
 x67_v2_t0 teammin_t0 -1.0
 x67_v2_t0 slots_t0 -1.0
 x67_v2_t0 window_x67 1.0
 x67_v2_t0 bottleneck_x67 0.10014422120161048
 x68_v2_t0 obj 0.054036403944422474
 x68_v2_t0 one_v2 1.0
 x68_v2_t0 teammax_t0 1.0
 x68_v2_t0 teammin_t0 -1.0
 x68_v2_t0 slots_t0 -1.0
 x68_v2_t0 window_x68 1.0
 x68_v2_t0 bottleneck_x68 0.09823683395911531
 x69_v2_t0 obj 0.054036403944422474
 x69_v2_t0 one_v2 1.0
 x69_v2_t0 teammax_t0 1.0
 x69_v2_t0 teammin_t0 -1.0
 x69_v2_t0 slots_t0 -1.0
 x69_v2_t0 window_x69 1.0
 x69_v2_t0 bottleneck_x69 0.09823683395911531
 x70_v3_t0 obj 0.363674943240947
 x70_v3_t0 one_v3 1.0
 x70_v3_t0 teammax_t0 1.0
 x70_v3_t0 teammin_t0 -1.0
 x70_v3_t0 slots_t0 -1.0
 x70_v3_t0 window_x70 1.0
 x70_v3_t0 bottleneck_x70 0.07461335422707599
 x71_v3_t0 obj 0.3353342969033066
 x71_v3_t0 one_v3 1.0
 x71_v3_t0 teammax_t0 1.0
 x71_v3_t0 teammin_t0 -1.0
 x71_v3_t0 slots_t0 -1.0
 x71_v3_t0 window_x71 1.0
 x71_v3_t0 bottleneck_x71 0.09883115530108054
 x72_v3_t0 obj 0.3353342969033066
 x72_v3_t0 one_v3 1.0
 x72_v3_t0 teammax_t0 1.0
 x72_v3_t0 teammin_t0 -1.0
 x72_v3_t0 slots_t0 -1.0
 x72_v3_t0 window_x72 1.0
 x72_v3_t0 bottleneck_x72 0.09883115530108054
 x73_v3_t0 obj 0.363674943240947
 x73_v3_t0 one_v3 1.0
 x73_v3_t0 teammax_t0 1.0
 x73_v3_t0 teammin_t0 -1.0
 x73_v3_t0 slots_t0 -1.0
 x73_v3_t0 window_x73 1.0
 x73_v3_t0 bottleneck_x73 0.07461335422707599
 x74_v3_t0 obj 0.3479452409406039
 x74_v3_t0 one_v3 1.0
 x74_v3_t0 teammax_t0 1.0
 x74_v3_t0 teammin_t0 -1.0
 x74_v3_t0 slots_t0 -1.0
 x74_v3_t0 window_x74 1.0
 x74_v3_t0 bottleneck_x74 0.09883115530108054
 x75_v4_t0 obj 0.8927721413458687
 x75_v4_t0 one_v4 1.0
 x75_v4_t0 teammax_t0 1.0
 x75_v4_t0 teammin_t0 -1.0
 x75_v4_t0 slots_t0 -1.0
 x75_v4_t0 window_x75 1.0
 x75_v4_t0 bottleneck_x75 0.40420079565653283
 x76_v4_t0 obj 0.8927721413458687
 x76_v4_t0 one_v4 1.0
 x76_v4_t0 teammax_t0 1.0
 x76_v4_t0 teammin_t0 -1.0
 x76_v4_t0 slots_t0 -1.0
 x76_v4_t0 window_x76 1.0
 x76_v4_t0 bottleneck_x76 0.40420079565653283
 x77_v4_t0 obj 0.892313796034801
 x77_v4_t0 one_v4 1.0
 x77_v4_t0 teammax_t0 1.0
 x77_v4_t0 teammin_t0 -1.0
 x77_v4_t0 slots_t0 -1.0
 x77_v4_t0 window_x77 1.0
 x77_v4_t0 bottleneck_x77 0.4044272827948914
 x78_v4_t0 obj 0.892313796034801
 x78_v4_t0 one_v4 1.0
 x78_v4_t0 teammax_t0 1.0
 x78_v4_t0 teammin_t0 -1.0
 x78_v4_t0 slots_t0 -1.0
 x78_v4_t0 window_x78 1.0
 x78_v4_t0 bottleneck_x78 0.4044272827948914
 x79_v4_t0 obj 0.8923597265233117
 x79_v4_t0 one_v4 1.0
 x79_v4_t0 teammax_t0 1.0
 x79_v4_t0 teammin_t0 -1.0
 x79_v4_t0 slots_t0 -1.0
 x79_v4_t0 window_x79 1.0
 x79_v4_t0 bottleneck_x79 0.4176355643602097
 x80_v5_t0 obj 0.46522365892807904
 x80_v5_t0 one_v5 1.0
 x80_v5_t0 teammax_t0 1.0
 x80_v5_t0 teammin_t0 -1.0
 x80_v5_t0 slots_t0 -1.0
 x80_v5_t0 window_x80 1.0
 x80_v5_t0 bottleneck_x80 0.2319854374237635
 x81_v5_t0 obj 0.4152880262489097
 x81_v5_t0 one_v5 1.0
 x81_v5_t0 teammax_t0 1.0
 x81_v5_t0 teammin_t0 -1.0
 x81_v5_t0 slots_t0 -1.0
 x81_v5_t0 window_x81 1.0
 x81_v5_t0 bottleneck_x81 0.3369678149250333
 x82_v5_t0 obj 0.4147393501101137
 x82_v5_t0 one_v5 1.0
 x82_v5_t0 teammax_t0 1.0
 x82_v5_t0 teammin_t0 -1.0
 x82_v5_t0 slots_t0 -1.0
 x82_v5_t0 window_x82 1.0
 x82_v5_t0 bottleneck_x82 0.3372688421342441
 x83_v5_t0 obj 0.4812404783623105
 x83_v5_t0 one_v5 1.0
 x83_v5_t0 teammax_t0 1.0
 x83_v5_t0 teammin_t0 -1.0
 x83_v5_t0 slots_t0 -1.0
 x83_v5_t0 window_x83 1.0
 x83_v5_t0 bottleneck_x83 0.2319854374237635
 x84_v5_t0 obj 0.46822830341809435
 x84_v5_t0 one_v5 1.0
 x84_v5_t0 teammax_t0 1.0
 x84_v5_t0 teammin_t0 -1.0
 x84_v5_t0 slots_t0 -1.0
 x84_v5_t0 window_x84 1.0
 x84_v5_t0 bottleneck_x84 0.22845300047876183
 x85_v6_t0 obj 0.03449549287951115
 x85_v6_t0 one_v6 1.0
 x85_v6_t0 teammax_t0 1.0
 x85_v6_t0 teammin_t0 -1.0
 x85_v6_t0 slots_t0 -1.0
 x85_v6_t0 window_x85 1.0
 x85_v6_t0 bottleneck_x85 0.04423582067749429
 x86_v6_t0 obj 0.03449549287951115
 x86_v6_t0 one_v6 1.0
 x86_v6_t0 teammax_t0 1.0
 x86_v6_t0 teammin_t0 -1.0
 x86_v6_t0 slots_t0 -1.0
 x86_v6_t0 window_x86 1.0
 x86_v6_t0 bottleneck_x86 0.04423582067749429
 x87_v6_t0 obj 0.03449549287951115
 x87_v6_t0 one_v6 1.0
 x87_v6_t0 teammax_t0 1.0
 x87_v6_t0 teammin_t0 -1.0
 x87_v6_t0 slots_t0 -1.0
 x87_v6_t0 window_x87 1.0
 x87_v6_t0 bottleneck_x87 0.04423582067749429
 x88_v6_t0 obj 0.03449549287951115
 x88_v6_t0 one_v6 1.0
 x88_v6_t0 teammax_t0 1.0
 x88_v6_t0 teammin_t0 -1.0
 x88_v6_t0 slots_t0 -1.0
 x88_v6_t0 window_x88 1.0
 x88_v6_t0 bottleneck_x88 0.04423582067749429
 x89_v6_t0 obj 0.03449549287951115
 x89_v6_t0 one_v6 1.0
 x89_v6_t0 teammax_t0 1.0
 x89_v6_t0 teammin_t0 -1.0
 x89_v6_t0 slots_t0 -1.0
 x89_v6_t0 window_x89 1.0
 x89_v6_t0 bottleneck_x89 0.04423582067749429
 x90_v7_t0 obj 0.9024324337130747
 x90_v7_t0 one_v7 1.0
 x90_v7_t0 teammax_t0 1.0
 x90_v7_t0 teammin_t0 -1.0
 x90_v7_t0 slots_t0 -1.0
 x90_v7_t0 window_x90 1.0
 x90_v7_t0 bottleneck_x90 0.22555836922308692
 x91_v7_t0 obj 0.455780428868808
 x91_v7_t0 one_v7 1.0
 x91_v7_t0 teammax_t0 1.0
 x91_v7_t0 teammin_t0 -1.0
 x91_v7_t0 slots_t0 -1.0
 x91_v7_t0 window_x91 1.0
 x91_v7_t0 bottleneck_x91 0.25177881909256533
 x92_v7_t0 obj 0.47123327578774954
 x92_v7_t0 one_v7 1.0
 x92_v7_t0 teammax_t0 1.0
 x92_v7_t0 teammin_t0 -1.0
 x92_v7_t0 slots_t0 -1.0
 x92_v7_t0 window_x92 1.0
 x92_v7_t0 bottleneck_x92 0.25177881909256533
 x93_v7_t0 obj 0.4697077503228217
 x93_v7_t0 one_v7 1.0
 x93_v7_t0 teammax_t0 1.0
 x93_v7_t0 teammin_t0 -1.0
 x93_v7_t0 slots_t0 -1.0
 x93_v7_t0 window_x93 1.0
 x93_v7_t0 bottleneck_x93 0.31041346318347995
 x94_v7_t0 obj 0.4063886641181871
 x94_v7_t0 one_v7 1.0
 x94_v7_t0 teammax_t0 1.0
 x94_v7_t0 teammin_t0 -1.0
 x94_v7_t0 slots_t0 -1.0
 x94_v7_t0 window_x94 1.0
 x94_v7_t0 bottleneck_x94 0.37518278436941266
 x95_v8_t0 obj 0.7965060803776324
 x95_v8_t0 one_v8 1.0
 x95_v8_t0 teammax_t0 1.0
 x95_v8_t0 teammin_t0 -1.0
 x95_v8_t0 slots_t0 -1.0
 x95_v8_t0 window_x95 1.0
 x95_v8_t0 bottleneck_x95 0.45880337959647144
 x96_v8_t0 obj 0.7379424760619031
 x96_v8_t0 one_v8 1.0
 x96_v8_t0 teammax_t0 1.0
 x96_v8_t0 teammin_t0 -1.0
 x96_v8_t0 slots_t0 -1.0
 x96_v8_t0 window_x96 1.0
 x96_v8_t0 bottleneck_x96 0.51682884472261
 x97_v8_t0 obj 0.7374511778199745
 x97_v8_t0 one_v8 1.0
 x97_v8_t0 teammax_t0 1.0
 x97_v8_t0 teammin_t0 -1.0
 x97_v8_t0 slots_t0 -1.0
 x97_v8_t0 window_x97 1.0
 x97_v8_t0 bottleneck_x97 0.5170990850581515
 x98_v8_t0 obj 0.8108479383024023
 x98_v8_t0 one_v8 1.0
 x98_v8_t0 teammax_t0 1.0
 x98_v8_t0 teammin_t0 -1.0
 x98_v8_t0 slots_t0 -1.0
 x98_v8_t0 window_x98 1.0
 x98_v8_t0 bottleneck_x98 0.45880337959647144
 x99_v8_t0 obj 0.751793035744744
 x99_v8_t0 one_v8 1.0
 x99_v8_t0 teammax_t0 1.0
 x99_v8_t0 teammin_t0 -1.0
 x99_v8_t0 slots_t0 -1.0
 x99_v8_t0 window_x99 1.0
 x99_v8_t0 bottleneck_x99 0.5170990850581515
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
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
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
 BV bnd x21_v3_t0
 BV bnd x22_v3_t0
 BV bnd x23_v3_t0
 BV bnd x24_v4_t0
 BV bnd x25_v4_t0
 BV bnd x26_v4_t0
 BV bnd x27_v4_t0
 BV bnd x28_v4_t0
 BV bnd x29_v5_t0
 BV bnd x30_v5_t0
 BV bnd x31_v5_t0
 BV bnd x32_v5_t0
 BV bnd x33_v5_t0
 BV bnd x34_v5_t0
 BV bnd x35_v5_t0
 BV bnd x36_v5_t0
 BV bnd x37_v6_t0
 BV bnd x38_v6_t0
 BV bnd x39_v6_t0
 BV bnd x40_v6_t0
 BV bnd x41_v6_t0
 BV bnd x42_v7_t0
 BV bnd x43_v7_t0
 BV bnd x44_v7_t0
 BV bnd x45_v7_t0
 BV bnd x46_v7_t0
 BV bnd x47_v7_t0
 BV bnd x48_v7_t0
 BV bnd x49_v8_t0
 BV bnd x50_v8_t0
 BV bnd x51_v8_t0
 BV bnd x52_v8_t0
 BV bnd x53_v8_t0
 BV bnd x54_v8_t0
 BV bnd x55_v0_t0
 BV bnd x56_v0_t0
 BV bnd x57_v0_t0
 BV bnd x58_v0_t0
 BV bnd x59_v0_t0
 BV bnd x60_v1_t0
 BV bnd x61_v1_t0
 BV bnd x62_v1_t0
 BV bnd x63_v1_t0
 BV bnd x64_v1_t0
 BV bnd x65_v2_t0
 BV bnd x66_v2_t0
 BV bnd x67_v2_t0
 BV bnd x68_v2_t0
 BV bnd x69_v2_t0
 BV bnd x70_v3_t0
 BV bnd x71_v3_t0
 BV bnd x72_v3_t0
 BV bnd x73_v3_t0
 BV bnd x74_v3_t0
 BV bnd x75_v4_t0
 BV bnd x76_v4_t0
 BV bnd x77_v4_t0
 BV bnd x78_v4_t0
 BV bnd x79_v4_t0
 BV bnd x80_v5_t0
 BV bnd x81_v5_t0
 BV bnd x82_v5_t0
 BV bnd x83_v5_t0
 BV bnd x84_v5_t0
 BV bnd x85_v6_t0
 BV bnd x86_v6_t0
 BV bnd x87_v6_t0
 BV bnd x88_v6_t0
 BV bnd x89_v6_t0
 BV bnd x90_v7_t0
 BV bnd x91_v7_t0
 BV bnd x92_v7_t0
 BV bnd x93_v7_t0
 BV bnd x94_v7_t0
 BV bnd x95_v8_t0
 BV bnd x96_v8_t0
 BV bnd x97_v8_t0
 BV bnd x98_v8_t0
 BV bnd x99_v8_t0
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
