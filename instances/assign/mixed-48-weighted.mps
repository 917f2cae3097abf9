NAME mixed-48-weighted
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.46458035473745524
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.46458035473745524
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.46458035473745524
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.46458035473745524
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.46458035473745524
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.47231216372760204
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.46458035473745524
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.46458035473745524
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v1_t0 obj 0.5244447438490333
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.5112688214448738
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.5411301976875059
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.5229238167976692
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.7709488884569546
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.6398222773624521
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.6634818353955866
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 0.6088800514417734
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 0.5527996257355967
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v2_t0 obj 0.2512929259605938
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.22387290398385873
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.20522206882652286
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.37962356808848796
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.20796650164740219
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v0_t1 obj 1.4870701522624166
 x22_v0_t1 one_v0 1.0
 x22_v0_t1 teammax_t1 1.0
 x22_v0_t1 teammin_t1 -1.0
 x22_v0_t1 slots_t1 -1.0
 x22_v0_t1 window_x22 1.0
 x23_v0_t1 obj 0.8701338420664958
 x23_v0_t1 one_v0 1.0
 x23_v0_t1 teammax_t1 1.0
 x23_v0_t1 teammin_t1 -1.0
 x23_v0_t1 slots_t1 -1.0
 x23_v0_t1 window_x23 1.0
 x24_v0_t1 obj 1.2447530486758183
 x24_v0_t1 one_v0 1.0
 x24_v0_t1 teammax_t1 1.0
 x24_v0_t1 teammin_t1 -1.0
 x24_v0_t1 slots_t1 -1.0
 x24_v0_t1 window_x24 1.0
 x25_v0_t1 obj 1.412711540978316
 x25_v0_t1 one_v0 1.0
 x25_v0_t1 teammax_t1 1.0
 x25_v0_t1 teammin_t1 -1.0
 x25_v0_t1 slots_t1 -1.0
 x25_v0_t1 window_x25 1.0
 x26_v0_t1 obj 1.2736757647951427
 x26_v0_t1 one_v0 1.0
 x26_v0_t1 teammax_t1 1.0
 x26_v0_t1 teammin_t1 -1.0
 x26_v0_t1 slots_t1 -1.0
 x26_v0_t1 window_x26 1.0
 x27_v0_t1 obj 1.3737617200767558
 x27_v0_t1 one_v0 1.0
 x27_v0_t1 teammax_t1 1.0
 x27_v0_t1 teammin_t1 -1.0
 x27_v0_t1 slots_t1 -1.0
 x27_v0_t1 window_x27 1.0
 x28_v0_t1 obj 1.4519582157442703
 x28_v0_t1 one_v0 1.0
 x28_v0_t1 teammax_t1 1.0
 x28_v0_t1 teammin_t1 -1.0
 x28_v0_t1 slots_t1 -1.0
 x28_v0_t1 window_x28 1.0
 x29_v0_t1 obj 0.7713042774467685
 x29_v0_t1 one_v0 1.0
 x29_v0_t1 teammax_t1 1.0
 x29_v0_t1 teammin_t1 -1.0
 x29_v0_t1 slots_t1 -1.0
 x29_v0_t1 window_x29 1.0
 x30_v0_t1 obj 1.3084563616183422
 x30_v0_t1 one_v0 1.0
 x30_v0_t1 teammax_t1 1.0
 x30_v0_t1 teammin_t1 -1.0
 x30_v0_t1 slots_t1 -1.0
 x30_v0_t1 window_x30 1.0
 x31_v0_t1 obj 1.161654969750423
 x31_v0_t1 one_v0 1.0
 x31_v0_t1 teammax_t1 1.0
 x31_v0_t1 teammin_t1 -1.0
 x31_v0_t1 slots_t1 -1.0
 x31_v0_t1 window_x31 1.0
 x32_v0_t1 obj 1.0256153869036952
 x32_v0_t1 one_v0 1.0
 x32_v0_t1 teammax_t1 1.0
 x32_v0_t1 teammin_t1 -1.0
 x32_v0_t1 slots_t1 -1.0
 x32_v0_t1 window_x32 1.0
 x33_v0_t1 obj 0.9003708882391388
 x33_v0_t1 one_v0 1.0
 x33_v0_t1 teammax_t1 1.0
 x33_v0_t1 teammin_t1 -1.0
 x33_v0_t1 slots_t1 -1.0
 x33_v0_t1 window_x33 1.0
 x34_v1_t1 obj 0.6153253978394525
 x34_v1_t1 one_v1 1.0
 x34_v1_t1 teammax_t1 1.0
 x34_v1_t1 teammin_t1 -1.0
 x34_v1_t1 slots_t1 -1.0
 x34_v1_t1 window_x34 1.0
 x35_v1_t1 obj 0.5876913799382464
 x35_v1_t1 one_v1 1.0
 x35_v1_t1 teammax_t1 1.0
 x35_v1_t1 teammin_t1 -1.0
 x35_v1_t1 slots_t1 -1.0
 x35_v1_t1 window_x35 1.0
 x36_v1_t1 obj 0.7726867984537161
 x36_v1_t1 one_v1 1.0
 x36_v1_t1 teammax_t1 1.0
 x36_v1_t1 teammin_t1 -1.0
 x36_v1_t1 slots_t1 -1.0
 x36_v1_t1 window_x36 1.0
 x37_v1_t1 obj 0.7090025128607134
 x37_v1_t1 one_v1 1.0
 x37_v1_t1 teammax_t1 1.0
 x37_v1_t1 teammin_t1 -1.0
 x37_v1_t1 slots_t1 -1.0
 x37_v1_t1 window_x37 1.0
 x38_v1_t1 obj 0.6777267943593711
 x38_v1_t1 one_v1 1.0
 x38_v1_t1 teammax_t1 1.0
 x38_v1_t1 teammin_t1 -1.0
 x38_v1_t1 slots_t1 -1.0
 x38_v1_t1 window_x38 1.0
 x39_v1_t1 obj 0.6956404146599902
 x39_v1_t1 one_v1 1.0
 x39_v1_t1 teammax_t1 1.0
 x39_v1_t1 teammin_t1 -1.0
 x39_v1_t1 slots_t1 -1.0
 x39_v1_t1 window_x39 1.0
 x40_v1_t1 obj 0.6756388114740343
 x40_v1_t1 one_v1 1.0
 x40_v1_t1 teammax_t1 1.0
 x40_v1_t1 teammin_t1 -1.0
 x40_v1_t1 slots_t1 -1.0
 x40_v1_t1 window_x40 1.0
 x41_v1_t1 obj 0.5972782268379252
 x41_v1_t1 one_v1 1.0
 x41_v1_t1 teammax_t1 1.0
 x41_v1_t1 teammin_t1 -1.0
 x41_v1_t1 slots_t1 -1.0
 x41_v1_t1 window_x41 1.0
 x42_v2_t1 obj 0.6470314336810377
 x42_v2_t1 one_v2 1.0
 x42_v2_t1 teammax_t1 1.0
 x42_v2_t1 teammin_t1 -1.0
 x42_v2_t1 slots_t1 -1.0
 x42_v2_t1 window_x42 1.0
 x43_v2_t1 obj 0.6363072954177045
 x43_v2_t1 one_v2 1.0
 x43_v2_t1 teammax_t1 1.0
 x43_v2_t1 teammin_t1 -1.0
 x43_v2_t1 slots_t1 -1.0
 x43_v2_t1 window_x43 1.0
 x44_v2_t1 obj 0.6466970639789682
 x44_v2_t1 one_v2 1.0
 x44_v2_t1 teammax_t1 1.0
 x44_v2_t1 teammin_t1 -1.0
 x44_v2_t1 slots_t1 -1.0
 x44_v2_t1 window_x44 1.0
 x45_v2_t1 obj 0.6240259428305105
 x45_v2_t1 one_v2 1.0
 x45_v2_t1 teammax_t1 1.0
 x45_v2_t1 teammin_t1 -1.0
 x45_v2_t1 slots_t1 -1.0
 x45_v2_t1 window_x45 1.0
 x46_v2_t1 obj 0.7608412713586342
 x46_v2_t1 one_v2 1.0
 x46_v2_t1 teammax_t1 1.0
 x46_v2_t1 teammin_t1 -1.0
 x46_v2_t1 slots_t1 -1.0
 x46_v2_t1 window_x46 1.0
 x47_v2_t1 obj 0.6358579164211646
 x47_v2_t1 one_v2 1.0
 x47_v2_t1 teammax_t1 1.0
 x47_v2_t1 teammin_t1 -1.0
 x47_v2_t1 slots_t1 -1.0
 x47_v2_t1 window_x47 1.0
 x48_v0_t0 obj 0.46458035473745524
 x48_v0_t0 one_v0 1.0
 x48_v0_t0 teammax_t0 1.0
 x48_v0_t0 teammin_t0 -1.0
 x48_v0_t0 slots_t0 -1.0
 x48_v0_t0 window_x48 1.0
 x49_v0_t0 obj 0.46458035473745524
 x49_v0_t0 one_v0 1.0
 x49_v0_t0 teammax_t0 1.0
 x49_v0_t0 teammin_t0 -1.0
 x49_v0_t0 slots_t0 -1.0
 x49_v0_t0 window_x49 1.0
 x50_v0_t0 obj 0.46458035473745524
 x50_v0_t0 one_v0 1.0
 x50_v0_t0 teammax_t0 1.0
 x50_v0_t0 teammin_t0 -1.0
 x50_v0_t0 slots_t0 -1.0
 x50_v0_t0 window_x50 1.0
 x51_v0_t0 obj 0.46458035473745524
 x51_v0_t0 one_v0 1.0
 x51_v0_t0 teammax_t0 1.0
 x51_v0_t0 teammin_t0 -1.0
 x51_v0_t0 slots_t0 -1.0
 x51_v0_t0 window_x51 1.0
 x52_v0_t0 obj 0.46458035473745524
 x52_v0_t0 one_v0 1.0
 x52_v0_t0 teammax_t0 1.0
 x52_v0_t0 teammin_t0 -1.0
 x52_v0_t0 slots_t0 -1.0
 x52_v0_t0 window_x52 1.0
 x53_v1_t0 obj 0.6489675795833951
 x53_v1_t0 one_v1 1.0
 x53_v1_t0 teammax_t0 1.0
 x53_v1_t0 teammin_t0 -1.0
 x53_v1_t0 slots_t0 -1.0
 x53_v1_t0 window_x53 1.0
 x54_v1_t0 obj 0.7942758544138039
 x54_v1_t0 one_v1 1.0
 x54_v1_t0 teammax_t0 1.0
 x54_v1_t0 teammin_t0 -1.0
 x54_v1_t0 slots_t0 -1.0
 x54_v1_t0 window_x54 1.0
 x55_v1_t0 obj 0.6804264873941667
 x55_v1_t0 one_v1 1.0
 x55_v1_t0 teammax_t0 1.0
 x55_v1_t0 teammin_t0 -1.0
 x55_v1_t0 slots_t0 -1.0
 x55_v1_t0 window_x55 1.0
 x56_v1_t0 obj 0.7632756204712228
 x56_v1_t0 one_v1 1.0
 x56_v1_t0 teammax_t0 1.0
 x56_v1_t0 teammin_t0 -1.0
 x56_v1_t0 slots_t0 -1.0
 x56_v1_t0 window_x56 1.0
 x57_v1_t0 obj 0.9142990684720839
 x57_v1_t0 one_v1 1.0
 x57_v1_t0 teammax_t0 1.0
 x57_v1_t0 teammin_t0 -1.0
 x57_v1_t0 slots_t0 -1.0
 x57_v1_t0 window_x57 1.0
 x58_v2_t0 obj 0.215817752758364
 x58_v2_t0 one_v2 1.0
 x58_v2_t0 teammax_t0 1.0
 x58_v2_t0 teammin_t0 -1.0
 x58_v2_t0 slots_t0 -1.0
 x58_v2_t0 window_x58 1.0
 x59_v2_t0 obj 0.215817752758364
 x59_v2_t0 one_v2 1.0
 x59_v2_t0 teammax_t0 1.0
 x59_v2_t0 teammin_t0 -1.0
 x59_v2_t0 slots_t0 -1.0
 x59_v2_t0 window_x59 1.0
 x60_v2_t0 obj 0.3457224604414343
 x60_v2_t0 one_v2 1.0
 x60_v2_t0 teammax_t0 1.0
 x60_v2_t0 teammin_t0 -1.0
 x60_v2_t0 slots_t0 -1.0
 x60_v2_t0 window_x60 1.0
 x61_v2_t0 obj 0.3457224604414343
 x61_v2_t0 one_v2 1.0
 x61_v2_t0 teammax_t0 1.0
 x61_v2_t0 teammin_t0 -1.0
 x61_v2_t0 slots_t0 -1.0
 x61_v2_t0 window_x61 1.0
 x62_v2_t0 obj 0.3457224604414343
 x62_v2_t0 one_v2 1.0
 x62_v2_t0 teammax_t0 1.0
 x62_v2_t0 teammin_t0 -1.0
 x62_v2_t0 slots_t0 -1.0
 x62_v2_t0 window_x62 1.0
 x63_v0_t1 obj 0.8112624671350144
 x63_v0_t1 one_v0 1.0
 x63_v0_t1 teammax_t1 1.0
 x63_v0_t1 teammin_t1 -1.0
 x63_v0_t1 slots_t1 -1.0
 x63_v0_t1 window_x63 1.0
 x64_v0_t1 obj 0.8129967623287164
 x64_v0_t1 one_v0 1.0
 x64_v0_t1 teammax_t1 1.0
 x64_v0_t1 teammin_t1 -1.0
 x64_v0_t1 slots_t1 -1.0
 x64_v0_t1 window_x64 1.0
 x65_v0_t1 obj 0.8155557264840103
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x66_v0_t1 obj 0.8155557264840103
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x67_v0_t1 obj 0.8336011606241752
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x68_v1_t1 obj 1.0627302250604098
 x68_v1_t1 one_v1 1.0
 x68_v1_t1 teammax_t1 1.0
 x68_v1_t1 teammin_t1 -1.0
 x68_v1_t1 slots_t1 -1.0
 x68_v1_t1 window_x68 1.0
 x69_v1_t1 obj 1.0640911478604567
 x69_v1_t1 one_v1 1.0
 x69_v1_t1 teammax_t1 1.0
 x69_v1_t1 teammin_t1 -1.0
 x69_v1_t1 slots_t1 -1.0
 x69_v1_t1 window_x69 1.0
 x70_v1_t1 obj 0.9711922523898395
 x70_v1_t1 one_v1 1.0
 x70_v1_t1 teammax_t1 1.0
 x70_v1_t1 teammin_t1 -1.0
 x70_v1_t1 slots_t1 -1.0
 x70_v1_t1 window_x70 1.0
 x71_v1_t1 obj 0.9711922523898395
 x71_v1_t1 one_v1 1.0
 x71_v1_t1 teammax_t1 1.0
 x71_v1_t1 teammin_t1 -1.0
 x71_v1_t1 slots_t1 -1.0
 x71_v1_t1 window_x71 1.0
 x72_v1_t1 obj 1.0868338867312932
 x72_v1_t1 one_v1 1.0
 x72_v1_t1 teammax_t1 1.0
 x72_v1_t1 teammin_t1 -1.0
 x72_v1_t1 slots_t1 -1.0
 x72_v1_t1 window_x72 1.0
 x73_v2_t1 obj 0.7415279201691604
 x73_v2_t1 one_v2 1.0
 x73_v2_t1 teammax_t1 1.0
 x73_v2_t1 teammin_t1 -1.0
 x73_v2_t1 slots_t1 -1.0
 x73_v2_t1 window_x73 1.0
 x74_v2_t1 obj 0.7415279201691604
 x74_v2_t1 one_v2 1.0
 x74_v2_t1 teammax_t1 1.0
 x74_v2_t1 teammin_t1 -1.0
 x74_v2_t1 slots_t1 -1.0
 x74_v2_t1 window_x74 1.0
 x75_v2_t1 obj 0.7834479541726078
 x75_v2_t1 one_v2 1.0
 x75_v2_t1 teammax_t1 1.0
 x75_v2_t1 teammin_t1 -1.0
 x75_v2_t1 slots_t1 -1.0
 x75_v2_t1 window_x75 1.0
 x76_v2_t1 obj 0.7834479541726078
 x76_v2_t1 one_v2 1.0
 x76_v2_t1 teammax_t1 1.0
 x76_v2_t1 teammin_t1 -1.0
 x76_v2_t1 slots_t1 -1.0
 x76_v2_t1 window_x76 1.0
 x77_v2_t1 obj 0.7415279201691604
 x77_v2_t1 one_v2 1.0
 x77_v2_t1 teammax_t1 1.0
 x77_v2_t1 teammin_t1 -1.0
 x77_v2_t1 slots_t1 -1.0
 x77_v2_t1 window_x77 1.0
 y0 obj -5.0
 y0 teammax_t0 -3.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -5.0
 y1 teammax_t1 -3.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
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
 tot_t1_0 window_x38 -1.0
 tot_t1_0 window_x39 -1.0
 tot_t1_0 window_x40 -1.0
 tot_t1_0 window_x41 -1.0
 tot_t1_0 window_x42 -1.0
 tot_t1_0 window_x43 -1.0
 tot_t1_0 window_x44 -1.0
 tot_t1_0 window_x45 -1.0
 tot_t1_0 window_x46 -1.0
 tot_t1_0 window_x47 -1.0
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
 MARKER 'MARKER' 'INTEND'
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
 BV bnd x22_v0_t1
 BV bnd x23_v0_t1
 BV bnd x24_v0_t1
 BV bnd x25_v0_t1
 BV bnd x26_v0_t1
 BV bnd x27_v0_t1
 BV bnd x28_v0_t1
 BV bnd x29_v0_t1
 BV bnd x30_v0_t1
 BV bnd x31_v0_t1
 BV bnd x32_v0_t1
 BV bnd x33_v0_t1
 BV bnd x34_v1_t1
 BV bnd x35_v1_t1
 BV bnd x36_v1_t1
 BV bnd x37_v1_t1
 BV bnd x38_v1_t1
 BV bnd x39_v1_t1
 BV bnd x40_v1_t1
 BV bnd x41_v1_t1
 BV bnd x42_v2_t1
 BV bnd x43_v2_t1
 BV bnd x44_v2_t1
 BV bnd x45_v2_t1
 BV bnd x46_v2_t1
 BV bnd x47_v2_t1
 BV bnd x48_v0_t0
 BV bnd x49_v0_t0
 BV bnd x50_v0_t0
 BV bnd x51_v0_t0
 BV bnd x52_v0_t0
 BV bnd x53_v1_t0
 BV bnd x54_v1_t0
 BV bnd x55_v1_t0
 BV bnd x56_v1_t0
 BV bnd x57_v1_t0
 BV bnd x58_v2_t0
 BV bnd x59_v2_t0
 BV bnd x60_v2_t0
 BV bnd x61_v2_t0
 BV bnd x62_v2_t0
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
 BV bnd x73_v2_t1
 BV bnd x74_v2_t1
 BV bnd x75_v2_t1
 BV bnd x76_v2_t1
 BV bnd x77_v2_t1
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 BV bnd tot_t1_0
ENDATA
