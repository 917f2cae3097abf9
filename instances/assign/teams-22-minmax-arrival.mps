NAME teams-22-minmax-arrival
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
 L window_x19
 L window_x20
 L window_x21
 L window_x22
 L window_x23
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.25759202318809993
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.37526939920325064
 x1_v0_t0 obj 0.6561232099191644
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5242674203632964
 x2_v0_t0 obj 0.8010396877003771
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5230793065148152
 x3_v0_t0 obj 0.2693795394027709
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.3747148261970555
 x4_v0_t0 obj 0.2901917837104623
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.37393228662002637
 x5_v0_t0 obj 0.2508292098313046
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.3756552507831158
 x6_v0_t0 obj 0.26419690556142217
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.37515461170921366
 x7_v0_t0 obj 0.6812442229731812
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.5244386332046029
 x8_v0_t0 obj 1.0
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.5222280856198724
 x9_v0_t0 obj 0.36738835906377726
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x9_v0_t0 bottleneck_x9 0.5280304413765056
 x10_v1_t0 obj 0.11120800136737119
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.46901192264637853
 x11_v1_t0 obj 0.1098235533142596
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.4691521064404411
 x12_v1_t0 obj 0.11040827987495484
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.46907919900290357
 x13_v1_t0 obj 0.08797197874728724
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.4920263254946764
 x14_v1_t0 obj 0.1094268889662923
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.46918801256913567
 x15_v1_t0 obj 0.11039459923906092
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.4691139015303347
 x16_v1_t0 obj 0.0859550175514648
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.5010872259996833
 x17_v2_t0 obj 0.11653027385514042
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.6521012732420463
 x18_v2_t0 obj 0.07582661937157299
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.6595054379267563
 x19_v2_t0 obj 0.11255293895001493
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.652748840041557
 x20_v2_t0 obj 0.06578907344430411
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.6872551341876915
 x21_v2_t0 obj 0.1128286435349928
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.6526889322958526
 x22_v2_t0 obj 0.11605410226305425
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.6521731228204524
 x23_v2_t0 obj 0.3962468386450381
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.7342985962588253
 x24_v0_t1 obj 0.21699922933592072
 x24_v0_t1 one_v0 1.0
 x24_v0_t1 teammax_t1 1.0
 x24_v0_t1 teammin_t1 -1.0
 x24_v0_t1 slots_t1 -1.0
 x24_v0_t1 window_x24 1.0
 x24_v0_t1 bottleneck_x24 0.39933214221607555
 x25_v0_t1 obj 0.552999876954663
 x25_v0_t1 one_v0 1.0
 x25_v0_t1 teammax_t1 1.0
 x25_v0_t1 teammin_t1 -1.0
 x25_v0_t1 slots_t1 -1.0
 x25_v0_t1 window_x25 1.0
 x25_v0_t1 bottleneck_x25 0.46279182666448065
 x26_v0_t1 obj 0.7118796350214867
 x26_v0_t1 one_v0 1.0
 x26_v0_t1 teammax_t1 1.0
 x26_v0_t1 teammin_t1 -1.0
 x26_v0_t1 slots_t1 -1.0
 x26_v0_t1 window_x26 1.0
 x26_v0_t1 bottleneck_x26 0.4612227336887714
 x27_v0_t1 obj 0.26636501862633394
 x27_v0_t1 one_v0 1.0
 x27_v0_t1 teammax_t1 1.0
 x27_v0_t1 teammin_t1 -1.0
 x27_v0_t1 slots_t1 -1.0
 x27_v0_t1 window_x27 1.0
 x27_v0_t1 bottleneck_x27 0.39691270599742995
 x28_v0_t1 obj 0.27287766311861017
 x28_v0_t1 one_v0 1.0
 x28_v0_t1 teammax_t1 1.0
 x28_v0_t1 teammin_t1 -1.0
 x28_v0_t1 slots_t1 -1.0
 x28_v0_t1 window_x28 1.0
 x28_v0_t1 bottleneck_x28 0.39673089416596724
 x29_v0_t1 obj 0.25298790585883163
 x29_v0_t1 one_v0 1.0
 x29_v0_t1 teammax_t1 1.0
 x29_v0_t1 teammin_t1 -1.0
 x29_v0_t1 slots_t1 -1.0
 x29_v0_t1 window_x29 1.0
 x29_v0_t1 bottleneck_x29 0.3977112830137392
 x30_v0_t1 obj 0.2715080470588393
 x30_v0_t1 one_v0 1.0
 x30_v0_t1 teammax_t1 1.0
 x30_v0_t1 teammin_t1 -1.0
 x30_v0_t1 slots_t1 -1.0
 x30_v0_t1 window_x30 1.0
 x30_v0_t1 bottleneck_x30 0.39703404519894475
 x31_v0_t1 obj 0.3387796452277658
 x31_v0_t1 one_v0 1.0
 x31_v0_t1 teammax_t1 1.0
 x31_v0_t1 teammin_t1 -1.0
 x31_v0_t1 slots_t1 -1.0
 x31_v0_t1 window_x31 1.0
 x31_v0_t1 bottleneck_x31 0.4662706072348567
 x32_v0_t1 obj 0.40743805006680434
 x32_v0_t1 one_v0 1.0
 x32_v0_t1 teammax_t1 1.0
 x32_v0_t1 teammin_t1 -1.0
 x32_v0_t1 slots_t1 -1.0
 x32_v0_t1 window_x32 1.0
 x32_v0_t1 bottleneck_x32 0.46486651750521835
 x33_v1_t1 obj 0.11047957218684507
 x33_v1_t1 one_v1 1.0
 x33_v1_t1 teammax_t1 1.0
 x33_v1_t1 teammin_t1 -1.0
 x33_v1_t1 slots_t1 -1.0
 x33_v1_t1 window_x33 1.0
 x33_v1_t1 bottleneck_x33 0.49315426867628276
 x34_v1_t1 obj 0.10956776413938885
 x34_v1_t1 one_v1 1.0
 x34_v1_t1 teammax_t1 1.0
 x34_v1_t1 teammin_t1 -1.0
 x34_v1_t1 slots_t1 -1.0
 x34_v1_t1 window_x34 1.0
 x34_v1_t1 bottleneck_x34 0.4932616474400315
 x35_v1_t1 obj 0.11066297916692674
 x35_v1_t1 one_v1 1.0
 x35_v1_t1 teammax_t1 1.0
 x35_v1_t1 teammin_t1 -1.0
 x35_v1_t1 slots_t1 -1.0
 x35_v1_t1 window_x35 1.0
 x35_v1_t1 bottleneck_x35 0.4931325857151618
 x36_v1_t1 obj 0.11030613436093124
 x36_v1_t1 one_v1 1.0
 x36_v1_t1 teammax_t1 1.0
 x36_v1_t1 teammin_t1 -1.0
 x36_v1_t1 slots_t1 -1.0
 x36_v1_t1 window_x36 1.0
 x36_v1_t1 bottleneck_x36 0.49317482872013113
 x37_v1_t1 obj 0.10994640429076906
 x37_v1_t1 one_v1 1.0
 x37_v1_t1 teammax_t1 1.0
 x37_v1_t1 teammin_t1 -1.0
 x37_v1_t1 slots_t1 -1.0
 x37_v1_t1 window_x37 1.0
 x37_v1_t1 bottleneck_x37 0.49321615733739116
 x38_v1_t1 obj 0.08586085342544982
 x38_v1_t1 one_v1 1.0
 x38_v1_t1 teammax_t1 1.0
 x38_v1_t1 teammin_t1 -1.0
 x38_v1_t1 slots_t1 -1.0
 x38_v1_t1 window_x38 1.0
 x38_v1_t1 bottleneck_x38 0.5252809521095239
 x39_v2_t1 obj 0.12046514381176812
 x39_v2_t1 one_v2 1.0
 x39_v2_t1 teammax_t1 1.0
 x39_v2_t1 teammin_t1 -1.0
 x39_v2_t1 slots_t1 -1.0
 x39_v2_t1 window_x39 1.0
 x39_v2_t1 bottleneck_x39 0.5748839568619222
 x40_v2_t1 obj 0.1222566227987671
 x40_v2_t1 one_v2 1.0
 x40_v2_t1 teammax_t1 1.0
 x40_v2_t1 teammin_t1 -1.0
 x40_v2_t1 slots_t1 -1.0
 x40_v2_t1 window_x40 1.0
 x40_v2_t1 bottleneck_x40 0.5746093696403187
 x41_v2_t1 obj 0.12316579879172569
 x41_v2_t1 one_v2 1.0
 x41_v2_t1 teammax_t1 1.0
 x41_v2_t1 teammin_t1 -1.0
 x41_v2_t1 slots_t1 -1.0
 x41_v2_t1 window_x41 1.0
 x41_v2_t1 bottleneck_x41 0.5744718368515521
 x42_v2_t1 obj 0.06377945691877429
 x42_v2_t1 one_v2 1.0
 x42_v2_t1 teammax_t1 1.0
 x42_v2_t1 teammin_t1 -1.0
 x42_v2_t1 slots_t1 -1.0
 x42_v2_t1 window_x42 1.0
 x42_v2_t1 bottleneck_x42 0.6100614647829449
 x43_v2_t1 obj 0.12578780854714208
 x43_v2_t1 one_v2 1.0
 x43_v2_t1 teammax_t1 1.0
 x43_v2_t1 teammin_t1 -1.0
 x43_v2_t1 slots_t1 -1.0
 x43_v2_t1 window_x43 1.0
 x43_v2_t1 bottleneck_x43 0.5740859714389784
 x44_v2_t1 obj 0.12157383467685613
 x44_v2_t1 one_v2 1.0
 x44_v2_t1 teammax_t1 1.0
 x44_v2_t1 teammin_t1 -1.0
 x44_v2_t1 slots_t1 -1.0
 x44_v2_t1 window_x44 1.0
 x44_v2_t1 bottleneck_x44 0.5747090479968926
 x45_v2_t1 obj 0.39521085979641024
 x45_v2_t1 one_v2 1.0
 x45_v2_t1 teammax_t1 1.0
 x45_v2_t1 teammin_t1 -1.0
 x45_v2_t1 slots_t1 -1.0
 x45_v2_t1 window_x45 1.0
 x45_v2_t1 bottleneck_x45 0.7615197211346918
 x46_v0_t2 obj 0.09215783269627355
 x46_v0_t2 one_v0 1.0
 x46_v0_t2 teammax_t2 1.0
 x46_v0_t2 teammin_t2 -1.0
 x46_v0_t2 slots_t2 -1.0
 x46_v0_t2 window_x46 1.0
 x46_v0_t2 bottleneck_x46 0.5066474220248777
 x47_v0_t2 obj 0.09240274237659599
 x47_v0_t2 one_v0 1.0
 x47_v0_t2 teammax_t2 1.0
 x47_v0_t2 teammin_t2 -1.0
 x47_v0_t2 slots_t2 -1.0
 x47_v0_t2 window_x47 1.0
 x47_v0_t2 bottleneck_x47 0.5065363792024754
 x48_v0_t2 obj 0.09318950414520542
 x48_v0_t2 one_v0 1.0
 x48_v0_t2 teammax_t2 1.0
 x48_v0_t2 teammin_t2 -1.0
 x48_v0_t2 slots_t2 -1.0
 x48_v0_t2 window_x48 1.0
 x48_v0_t2 bottleneck_x48 0.5062686659045044
 x49_v0_t2 obj 0.0951410225841975
 x49_v0_t2 one_v0 1.0
 x49_v0_t2 teammax_t2 1.0
 x49_v0_t2 teammin_t2 -1.0
 x49_v0_t2 slots_t2 -1.0
 x49_v0_t2 window_x49 1.0
 x49_v0_t2 bottleneck_x49 0.5056199006694179
 x50_v0_t2 obj 0.0914985103616605
 x50_v0_t2 one_v0 1.0
 x50_v0_t2 teammax_t2 1.0
 x50_v0_t2 teammin_t2 -1.0
 x50_v0_t2 slots_t2 -1.0
 x50_v0_t2 window_x50 1.0
 x50_v0_t2 bottleneck_x50 0.5069129016819739
 x51_v0_t2 obj 0.08810160550453396
 x51_v0_t2 one_v0 1.0
 x51_v0_t2 teammax_t2 1.0
 x51_v0_t2 teammin_t2 -1.0
 x51_v0_t2 slots_t2 -1.0
 x51_v0_t2 window_x51 1.0
 x51_v0_t2 bottleneck_x51 0.5079351990369976
 x52_v0_t2 obj 0.2037519748834737
 x52_v0_t2 one_v0 1.0
 x52_v0_t2 teammax_t2 1.0
 x52_v0_t2 teammin_t2 -1.0
 x52_v0_t2 slots_t2 -1.0
 x52_v0_t2 window_x52 1.0
 x52_v0_t2 bottleneck_x52 0.7843951542388762
 x53_v1_t2 obj 0.06246760765449763
 x53_v1_t2 one_v1 1.0
 x53_v1_t2 teammax_t2 1.0
 x53_v1_t2 teammin_t2 -1.0
 x53_v1_t2 slots_t2 -1.0
 x53_v1_t2 window_x53 1.0
 x53_v1_t2 bottleneck_x53 0.36533770325056913
 x54_v1_t2 obj 0.062413704246902575
 x54_v1_t2 one_v1 1.0
 x54_v1_t2 teammax_t2 1.0
 x54_v1_t2 teammin_t2 -1.0
 x54_v1_t2 slots_t2 -1.0
 x54_v1_t2 window_x54 1.0
 x54_v1_t2 bottleneck_x54 0.36535318867678124
 x55_v1_t2 obj 0.06477908151531658
 x55_v1_t2 one_v1 1.0
 x55_v1_t2 teammax_t2 1.0
 x55_v1_t2 teammin_t2 -1.0
 x55_v1_t2 slots_t2 -1.0
 x55_v1_t2 window_x55 1.0
 x55_v1_t2 bottleneck_x55 0.3646737289684786
 x56_v1_t2 obj 0.06042745317678841
 x56_v1_t2 one_v1 1.0
 x56_v1_t2 teammax_t2 1.0
 x56_v1_t2 teammin_t2 -1.0
 x56_v1_t2 slots_t2 -1.0
 x56_v1_t2 window_x56 1.0
 x56_v1_t2 bottleneck_x56 0.3659836201686934
 x57_v1_t2 obj 0.0643725654982961
 x57_v1_t2 one_v1 1.0
 x57_v1_t2 teammax_t2 1.0
 x57_v1_t2 teammin_t2 -1.0
 x57_v1_t2 slots_t2 -1.0
 x57_v1_t2 window_x57 1.0
 x57_v1_t2 bottleneck_x57 0.3647803888345567
 x58_v1_t2 obj 0.05188594309671626
 x58_v1_t2 one_v1 1.0
 x58_v1_t2 teammax_t2 1.0
 x58_v1_t2 teammin_t2 -1.0
 x58_v1_t2 slots_t2 -1.0
 x58_v1_t2 window_x58 1.0
 x58_v1_t2 bottleneck_x58 0.4369369224065077
 x59_v2_t2 obj 0.1739243431563196
 x59_v2_t2 one_v2 1.0
 x59_v2_t2 teammax_t2 1.0
 x59_v2_t2 teammin_t2 -1.0
 x59_v2_t2 slots_t2 -1.0
 x59_v2_t2 window_x59 1.0
 x59_v2_t2 bottleneck_x59 0.8908105939200666
 x60_v2_t2 obj 0.1472801748036503
 x60_v2_t2 one_v2 1.0
 x60_v2_t2 teammax_t2 1.0
 x60_v2_t2 teammin_t2 -1.0
 x60_v2_t2 slots_t2 -1.0
 x60_v2_t2 window_x60 1.0
 x60_v2_t2 bottleneck_x60 0.895285815042374
 x61_v2_t2 obj 0.1365974785187545
 x61_v2_t2 one_v2 1.0
 x61_v2_t2 teammax_t2 1.0
 x61_v2_t2 teammin_t2 -1.0
 x61_v2_t2 slots_t2 -1.0
 x61_v2_t2 window_x61 1.0
 x61_v2_t2 bottleneck_x61 0.9538260072970077
 x62_v2_t2 obj 0.13632409055712857
 x62_v2_t2 one_v2 1.0
 x62_v2_t2 teammax_t2 1.0
 x62_v2_t2 teammin_t2 -1.0
 x62_v2_t2 slots_t2 -1.0
 x62_v2_t2 window_x62 1.0
 x62_v2_t2 bottleneck_x62 0.9538615116770527
 x63_v2_t2 obj 0.13174011671152153
 x63_v2_t2 one_v2 1.0
 x63_v2_t2 teammax_t2 1.0
 x63_v2_t2 teammin_t2 -1.0
 x63_v2_t2 slots_t2 -1.0
 x63_v2_t2 window_x63 1.0
 x63_v2_t2 bottleneck_x63 0.9002493565252269
 x64_v2_t2 obj 0.174276296125763
 x64_v2_t2 one_v2 1.0
 x64_v2_t2 teammax_t2 1.0
 x64_v2_t2 teammin_t2 -1.0
 x64_v2_t2 slots_t2 -1.0
 x64_v2_t2 window_x64 1.0
 x64_v2_t2 bottleneck_x64 0.890785208150253
 x65_v2_t2 obj 0.12965651040273474
 x65_v2_t2 one_v2 1.0
 x65_v2_t2 teammax_t2 1.0
 x65_v2_t2 teammin_t2 -1.0
 x65_v2_t2 slots_t2 -1.0
 x65_v2_t2 window_x65 1.0
 x65_v2_t2 bottleneck_x65 0.9010610043869809
 x66_v2_t2 obj 0.13091064549336784
 x66_v2_t2 one_v2 1.0
 x66_v2_t2 teammax_t2 1.0
 x66_v2_t2 teammin_t2 -1.0
 x66_v2_t2 slots_t2 -1.0
 x66_v2_t2 window_x66 1.0
 x66_v2_t2 bottleneck_x66 0.9006283497721582
 x67_v0_t0 obj 0.09130575937829266
 x67_v0_t0 one_v0 1.0
 x67_v0_t0 teammax_t0 1.0
 x67_v0_t0 teammin_t0 -1.0
 x67_v0_t0 slots_t0 -1.0
 x67_v0_t0 window_x67 1.0
 x67_v0_t0 bottleneck_x67 0.39700259271334415
 x68_v0_t0 obj 0.24702346193450195
 x68_v0_t0 one_v0 1.0
 x68_v0_t0 teammax_t0 1.0
 x68_v0_t0 teammin_t0 -1.0
 x68_v0_t0 slots_t0 -1.0
 x68_v0_t0 window_x68 1.0
 x68_v0_t0 bottleneck_x68 0.4152677735632661
 x69_v0_t0 obj 0.09240525234793859
 x69_v0_t0 one_v0 1.0
 x69_v0_t0 teammax_t0 1.0
 x69_v0_t0 teammin_t0 -1.0
 x69_v0_t0 slots_t0 -1.0
 x69_v0_t0 window_x69 1.0
 x69_v0_t0 bottleneck_x69 0.3986493649649561
 x70_v0_t0 obj 0.09242677507874321
 x70_v0_t0 one_v0 1.0
 x70_v0_t0 teammax_t0 1.0
 x70_v0_t0 teammin_t0 -1.0
 x70_v0_t0 slots_t0 -1.0
 x70_v0_t0 window_x70 1.0
 x70_v0_t0 bottleneck_x70 0.39892986517668394
 x71_v0_t0 obj 0.09127198981820187
 x71_v0_t0 one_v0 1.0
 x71_v0_t0 teammax_t0 1.0
 x71_v0_t0 teammin_t0 -1.0
 x71_v0_t0 slots_t0 -1.0
 x71_v0_t0 window_x71 1.0
 x71_v0_t0 bottleneck_x71 0.3970005250497254
 x72_v1_t0 obj 0.07228472178201717
 x72_v1_t0 one_v1 1.0
 x72_v1_t0 teammax_t0 1.0
 x72_v1_t0 teammin_t0 -1.0
 x72_v1_t0 slots_t0 -1.0
 x72_v1_t0 window_x72 1.0
 x72_v1_t0 bottleneck_x72 0.4615547766746431
 x73_v1_t0 obj 0.07112007115970423
 x73_v1_t0 one_v1 1.0
 x73_v1_t0 teammax_t0 1.0
 x73_v1_t0 teammin_t0 -1.0
 x73_v1_t0 slots_t0 -1.0
 x73_v1_t0 window_x73 1.0
 x73_v1_t0 bottleneck_x73 0.4848051314543725
 x74_v1_t0 obj 0.07344108507767932
 x74_v1_t0 one_v1 1.0
 x74_v1_t0 teammax_t0 1.0
 x74_v1_t0 teammin_t0 -1.0
 x74_v1_t0 slots_t0 -1.0
 x74_v1_t0 window_x74 1.0
 x74_v1_t0 bottleneck_x74 0.46334270083353607
 x75_v1_t0 obj 0.07346372105318069
 x75_v1_t0 one_v1 1.0
 x75_v1_t0 teammax_t0 1.0
 x75_v1_t0 teammin_t0 -1.0
 x75_v1_t0 slots_t0 -1.0
 x75_v1_t0 window_x75 1.0
 x75_v1_t0 bottleneck_x75 0.4636472439205549
 x76_v1_t0 obj 0.07228472178201717
 x76_v1_t0 one_v1 1.0
 x76_v1_t0 teammax_t0 1.0
 x76_v1_t0 teammin_t0 -1.0
 x76_v1_t0 slots_t0 -1.0
 x76_v1_t0 window_x76 1.0
 x76_v1_t0 bottleneck_x76 0.4615547766746431
 x77_v2_t0 obj 0.04062719322394029
 x77_v2_t0 one_v2 1.0
 x77_v2_t0 teammax_t0 1.0
 x77_v2_t0 teammin_t0 -1.0
 x77_v2_t0 slots_t0 -1.0
 x77_v2_t0 window_x77 1.0
 x77_v2_t0 bottleneck_x77 0.7186513696898931
 x78_v2_t0 obj 0.18426590307242519
 x78_v2_t0 one_v2 1.0
 x78_v2_t0 teammax_t0 1.0
 x78_v2_t0 teammin_t0 -1.0
 x78_v2_t0 slots_t0 -1.0
 x78_v2_t0 window_x78 1.0
 x78_v2_t0 bottleneck_x78 0.7565740380328997
 x79_v2_t0 obj 0.10752027396314012
 x79_v2_t0 one_v2 1.0
 x79_v2_t0 teammax_t0 1.0
 x79_v2_t0 teammin_t0 -1.0
 x79_v2_t0 slots_t0 -1.0
 x79_v2_t0 window_x79 1.0
 x79_v2_t0 bottleneck_x79 0.8123823690923099
 x80_v2_t0 obj 0.18565353902721962
 x80_v2_t0 one_v2 1.0
 x80_v2_t0 teammax_t0 1.0
 x80_v2_t0 teammin_t0 -1.0
 x80_v2_t0 slots_t0 -1.0
 x80_v2_t0 window_x80 1.0
 x80_v2_t0 bottleneck_x80 0.7585926620832628
 x81_v2_t0 obj 0.18568070219782135
 x81_v2_t0 one_v2 1.0
 x81_v2_t0 teammax_t0 1.0
 x81_v2_t0 teammin_t0 -1.0
 x81_v2_t0 slots_t0 -1.0
 x81_v2_t0 window_x81 1.0
 x81_v2_t0 bottleneck_x81 0.7589365010524776
 x82_v0_t1 obj 0.08967639186902457
 x82_v0_t1 one_v0 1.0
 x82_v0_t1 teammax_t1 1.0
 x82_v0_t1 teammin_t1 -1.0
 x82_v0_t1 slots_t1 -1.0
 x82_v0_t1 window_x82 1.0
 x82_v0_t1 bottleneck_x82 0.4351536220042556
 x83_v0_t1 obj 0.24496073649262362
 x83_v0_t1 one_v0 1.0
 x83_v0_t1 teammax_t1 1.0
 x83_v0_t1 teammin_t1 -1.0
 x83_v0_t1 slots_t1 -1.0
 x83_v0_t1 window_x83 1.0
 x83_v0_t1 bottleneck_x83 0.4516833803229282
 x84_v0_t1 obj 0.09034252690606034
 x84_v0_t1 one_v0 1.0
 x84_v0_t1 teammax_t1 1.0
 x84_v0_t1 teammin_t1 -1.0
 x84_v0_t1 slots_t1 -1.0
 x84_v0_t1 window_x84 1.0
 x84_v0_t1 bottleneck_x84 0.43506497172461817
 x85_v0_t1 obj 0.24539409442523383
 x85_v0_t1 one_v0 1.0
 x85_v0_t1 teammax_t1 1.0
 x85_v0_t1 teammin_t1 -1.0
 x85_v0_t1 slots_t1 -1.0
 x85_v0_t1 window_x85 1.0
 x85_v0_t1 bottleneck_x85 0.4534188028541776
 x86_v0_t1 obj 0.0907758848386705
 x86_v0_t1 one_v0 1.0
 x86_v0_t1 teammax_t1 1.0
 x86_v0_t1 teammin_t1 -1.0
 x86_v0_t1 slots_t1 -1.0
 x86_v0_t1 window_x86 1.0
 x86_v0_t1 bottleneck_x86 0.4368003942558676
 x87_v1_t1 obj 0.07057107664295927
 x87_v1_t1 one_v1 1.0
 x87_v1_t1 teammax_t1 1.0
 x87_v1_t1 teammin_t1 -1.0
 x87_v1_t1 slots_t1 -1.0
 x87_v1_t1 window_x87 1.0
 x87_v1_t1 bottleneck_x87 0.5029758941904898
 x88_v1_t1 obj 0.06895065302255633
 x88_v1_t1 one_v1 1.0
 x88_v1_t1 teammax_t1 1.0
 x88_v1_t1 teammin_t1 -1.0
 x88_v1_t1 slots_t1 -1.0
 x88_v1_t1 window_x88 1.0
 x88_v1_t1 bottleneck_x88 0.5243420759362913
 x89_v1_t1 obj 0.07127166694053141
 x89_v1_t1 one_v1 1.0
 x89_v1_t1 teammax_t1 1.0
 x89_v1_t1 teammin_t1 -1.0
 x89_v1_t1 slots_t1 -1.0
 x89_v1_t1 window_x89 1.0
 x89_v1_t1 bottleneck_x89 0.5028796453154549
 x90_v1_t1 obj 0.06940642602064634
 x90_v1_t1 one_v1 1.0
 x90_v1_t1 teammax_t1 1.0
 x90_v1_t1 teammin_t1 -1.0
 x90_v1_t1 slots_t1 -1.0
 x90_v1_t1 window_x90 1.0
 x90_v1_t1 bottleneck_x90 0.5262262489702192
 x91_v1_t1 obj 0.07172743993862142
 x91_v1_t1 one_v1 1.0
 x91_v1_t1 teammax_t1 1.0
 x91_v1_t1 teammin_t1 -1.0
 x91_v1_t1 slots_t1 -1.0
 x91_v1_t1 window_x91 1.0
 x91_v1_t1 bottleneck_x91 0.5047638183493828
 x92_v2_t1 obj 0.04040064828200541
 x92_v2_t1 one_v2 1.0
 x92_v2_t1 teammax_t1 1.0
 x92_v2_t1 teammin_t1 -1.0
 x92_v2_t1 slots_t1 -1.0
 x92_v2_t1 window_x92 1.0
 x92_v2_t1 bottleneck_x92 0.6427547746094214
 x93_v2_t1 obj 0.03979660390793329
 x93_v2_t1 one_v2 1.0
 x93_v2_t1 teammax_t1 1.0
 x93_v2_t1 teammin_t1 -1.0
 x93_v2_t1 slots_t1 -1.0
 x93_v2_t1 window_x93 1.0
 x93_v2_t1 bottleneck_x93 0.6609753956666459
 x94_v2_t1 obj 0.04081166387230961
 x94_v2_t1 one_v2 1.0
 x94_v2_t1 teammax_t1 1.0
 x94_v2_t1 teammin_t1 -1.0
 x94_v2_t1 slots_t1 -1.0
 x94_v2_t1 window_x94 1.0
 x94_v2_t1 bottleneck_x94 0.6609753956666459
 x95_v2_t1 obj 0.18220952890555583
 x95_v2_t1 one_v2 1.0
 x95_v2_t1 teammax_t1 1.0
 x95_v2_t1 teammin_t1 -1.0
 x95_v2_t1 slots_t1 -1.0
 x95_v2_t1 window_x95 1.0
 x95_v2_t1 bottleneck_x95 0.8033398158733719
 x96_v2_t1 obj 0.10491697219856272
 x96_v2_t1 one_v2 1.0
 x96_v2_t1 teammax_t1 1.0
 x96_v2_t1 teammin_t1 -1.0
 x96_v2_t1 slots_t1 -1.0
 x96_v2_t1 window_x96 1.0
 x96_v2_t1 bottleneck_x96 0.8570208547977021
 x97_v0_t2 obj 0.1640929055632457
 x97_v0_t2 one_v0 1.0
 x97_v0_t2 teammax_t2 1.0
 x97_v0_t2 teammin_t2 -1.0
 x97_v0_t2 slots_t2 -1.0
 x97_v0_t2 window_x97 1.0
 x97_v0_t2 bottleneck_x97 0.4977534131132698
 x98_v0_t2 obj 0.13097658522838249
 x98_v0_t2 one_v0 1.0
 x98_v0_t2 teammax_t2 1.0
 x98_v0_t2 teammin_t2 -1.0
 x98_v0_t2 slots_t2 -1.0
 x98_v0_t2 window_x98 1.0
 x98_v0_t2 bottleneck_x98 0.49050045090309025
 x99_v0_t2 obj 0.1640929055632457
 x99_v0_t2 one_v0 1.0
 x99_v0_t2 teammax_t2 1.0
 x99_v0_t2 teammin_t2 -1.0
 x99_v0_t2 slots_t2 -1.0
 x99_v0_t2 window_x99 1.0
 x99_v0_t2 bottleneck_x99 0.4977534131132698
 x100_v0_t2 obj 0.1640929055632457
 x100_v0_t2 one_v0 1.0
 x100_v0_t2 teammax_t2 1.0
 x100_v0_t2 teammin_t2 -1.0
 x100_v0_t2 slots_t2 -1.0
 x100_v0_t2 window_x100 1.0
 x100_v0_t2 bottleneck_x100 0.4977534131132698
 x101_v0_t2 obj 0.08815643404424903
 x101_v0_t2 one_v0 1.0
 x101_v0_t2 teammax_t2 1.0
 x101_v0_t2 teammin_t2 -1.0
 x101_v0_t2 slots_t2 -1.0
 x101_v0_t2 window_x101 1.0
 x101_v0_t2 bottleneck_x101 0.5883166580496724
 x102_v1_t2 obj 0.05467008312228012
 x102_v1_t2 one_v1 1.0
 x102_v1_t2 teammax_t2 1.0
 x102_v1_t2 teammin_t2 -1.0
 x102_v1_t2 slots_t2 -1.0
 x102_v1_t2 window_x102 1.0
 x102_v1_t2 bottleneck_x102 0.3699902193478718
 x103_v1_t2 obj 0.05467008312228012
 x103_v1_t2 one_v1 1.0
 x103_v1_t2 teammax_t2 1.0
 x103_v1_t2 teammin_t2 -1.0
 x103_v1_t2 slots_t2 -1.0
 x103_v1_t2 window_x103 1.0
 x103_v1_t2 bottleneck_x103 0.3699902193478718
 x104_v1_t2 obj 0.05456095806879403
 x104_v1_t2 one_v1 1.0
 x104_v1_t2 teammax_t2 1.0
 x104_v1_t2 teammin_t2 -1.0
 x104_v1_t2 slots_t2 -1.0
 x104_v1_t2 window_x104 1.0
 x104_v1_t2 bottleneck_x104 0.3699902193478718
 x105_v1_t2 obj 0.05456095806879403
 x105_v1_t2 one_v1 1.0
 x105_v1_t2 teammax_t2 1.0
 x105_v1_t2 teammin_t2 -1.0
 x105_v1_t2 slots_t2 -1.0
 x105_v1_t2 window_x105 1.0
 x105_v1_t2 bottleneck_x105 0.3699902193478718
 x106_v1_t2 obj 0.06450575473412754
 x106_v1_t2 one_v1 1.0
 x106_v1_t2 teammax_t2 1.0
 x106_v1_t2 teammin_t2 -1.0
 x106_v1_t2 slots_t2 -1.0
 x106_v1_t2 window_x106 1.0
 x106_v1_t2 bottleneck_x106 0.3723765574211062
 x107_v2_t2 obj 0.1561999561501831
 x107_v2_t2 one_v2 1.0
 x107_v2_t2 teammax_t2 1.0
 x107_v2_t2 teammin_t2 -1.0
 x107_v2_t2 slots_t2 -1.0
 x107_v2_t2 window_x107 1.0
 x107_v2_t2 bottleneck_x107 0.924974022822926
 x108_v2_t2 obj 0.23433322121426256
 x108_v2_t2 one_v2 1.0
 x108_v2_t2 teammax_t2 1.0
 x108_v2_t2 teammin_t2 -1.0
 x108_v2_t2 slots_t2 -1.0
 x108_v2_t2 window_x108 1.0
 x108_v2_t2 bottleneck_x108 0.8711843158138789
 x109_v2_t2 obj 0.09470713040984625
 x109_v2_t2 one_v2 1.0
 x109_v2_t2 teammax_t2 1.0
 x109_v2_t2 teammin_t2 -1.0
 x109_v2_t2 slots_t2 -1.0
 x109_v2_t2 window_x109 1.0
 x109_v2_t2 bottleneck_x109 1.0
 x110_v2_t2 obj 0.09457618034566291
 x110_v2_t2 one_v2 1.0
 x110_v2_t2 teammax_t2 1.0
 x110_v2_t2 teammin_t2 -1.0
 x110_v2_t2 slots_t2 -1.0
 x110_v2_t2 window_x110 1.0
 x110_v2_t2 bottleneck_x110 1.0
 x111_v2_t2 obj 0.15732519797183384
 x111_v2_t2 one_v2 1.0
 x111_v2_t2 teammax_t2 1.0
 x111_v2_t2 teammin_t2 -1.0
 x111_v2_t2 slots_t2 -1.0
 x111_v2_t2 window_x111 1.0
 x111_v2_t2 bottleneck_x111 0.9358368002269963
 y0 obj -4.0
 y0 teammax_t0 -4.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.0
 y1 teammax_t1 -3.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -4.0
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
 tot_t0_0 window_x19 -1.0
 tot_t0_0 window_x20 -1.0
 tot_t0_0 window_x21 -1.0
 tot_t0_0 window_x22 -1.0
 tot_t0_0 window_x23 -1.0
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
 tot_t1_0 window_x38 -1.0
 tot_t1_0 window_x39 -1.0
 tot_t1_0 window_x40 -1.0
 tot_t1_0 window_x41 -1.0
 tot_t1_0 window_x42 -1.0
 tot_t1_0 window_x43 -1.0
 tot_t1_0 window_x44 -1.0
 tot_t1_0 window_x45 -1.0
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
 tot_t2_0 window_x58 -1.0
 tot_t2_0 window_x59 -1.0
 tot_t2_0 window_x60 -1.0
 tot_t2_0 window_x61 -1.0
 tot_t2_0 window_x62 -1.0
 tot_t2_0 window_x63 -1.0
 tot_t2_0 window_x64 -1.0
 tot_t2_0 window_x65 -1.0
 tot_t2_0 window_x66 -1.0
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
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v0_t1
 BV bnd x25_v0_t1
 BV bnd x26_v0_t1
 BV bnd x27_v0_t1
 BV bnd x28_v0_t1
 BV bnd x29_v0_t1
 BV bnd x30_v0_t1
 BV bnd x31_v0_t1
 BV bnd x32_v0_t1
 BV bnd x33_v1_t1
 BV bnd x34_v1_t1
 BV bnd x35_v1_t1
 BV bnd x36_v1_t1
 BV bnd x37_v1_t1
 BV bnd x38_v1_t1
 BV bnd x39_v2_t1
 BV bnd x40_v2_t1
 BV bnd x41_v2_t1
 BV bnd x42_v2_t1
 BV bnd x43_v2_t1
 BV bnd x44_v2_t1
 BV bnd x45_v2_t1
 BV bnd x46_v0_t2
 BV bnd x47_v0_t2
 BV bnd x48_v0_t2
 BV bnd x49_v0_t2
 BV bnd x50_v0_t2
 BV bnd x51_v0_t2
 BV bnd x52_v0_t2
 BV bnd x53_v1_t2
 BV bnd x54_v1_t2
 BV bnd x55_v1_t2
 BV bnd x56_v1_t2
 BV bnd x57_v1_t2
 BV bnd x58_v1_t2
 BV bnd x59_v2_t2
 BV bnd x60_v2_t2
 BV bnd x61_v2_t2
 BV bnd x62_v2_t2
 BV bnd x63_v2_t2
 BV bnd x64_v2_t2
 BV bnd x65_v2_t2
 BV bnd x66_v2_t2
 BV bnd x67_v0_t0
 BV bnd x68_v0_t0
 BV bnd x69_v0_t0
 BV bnd x70_v0_t0
 BV bnd x71_v0_t0
 BV bnd x72_v1_t0
 BV bnd x73_v1_t0
 BV bnd x74_v1_t0
 BV bnd x75_v1_t0
 BV bnd x76_v1_t0
 BV bnd x77_v2_t0
 BV bnd x78_v2_t0
 BV bnd x79_v2_t0
 BV bnd x80_v2_t0
 BV bnd x81_v2_t0
 BV bnd x82_v0_t1
 BV bnd x83_v0_t1
 BV bnd x84_v0_t1
 BV bnd x85_v0_t1
 BV bnd x86_v0_t1
 BV bnd x87_v1_t1
 BV bnd x88_v1_t1
 BV bnd x89_v1_t1
 BV bnd x90_v1_t1
 BV bnd x91_v1_t1
 BV bnd x92_v2_t1
 BV bnd x93_v2_t1
 BV bnd x94_v2_t1
 BV bnd x95_v2_t1
 BV bnd x96_v2_t1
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
 BV bnd x107_v2_t2
 BV bnd x108_v2_t2
 BV bnd x109_v2_t2
 BV bnd x110_v2_t2
 BV bnd x111_v2_t2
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
