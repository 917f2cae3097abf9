NAME cluttered-26-weighted
ROWS
 N obj
 L one_v0
 L one_v1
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.8799562484674718
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.9415809468598562
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.9405117095608961
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.948529983382833
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.9462046361400867
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.8781149539557562
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.8817169259846618
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.894253047755661
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v0_t0 obj 0.8910239091054004
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x9_v0_t0 obj 1.6834077115130301
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x10_v0_t0 obj 1.011876536276354
 x10_v0_t0 one_v0 1.0
 x10_v0_t0 teammax_t0 1.0
 x10_v0_t0 teammin_t0 -1.0
 x10_v0_t0 slots_t0 -1.0
 x10_v0_t0 window_x10 1.0
 x11_v1_t0 obj 1.0614928920694757
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 1.0510161275340832
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 1.1554993223614765
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 1.0769701659119075
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 1.064111655605287
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 1.0733705540426395
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v1_t0 obj 1.0870185934672083
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x18_v1_t0 obj 1.1070319396004302
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x19_v1_t0 obj 1.1406676875206707
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x20_v0_t1 obj 0.8779494960117824
 x20_v0_t1 one_v0 1.0
 x20_v0_t1 teammax_t1 1.0
 x20_v0_t1 teammin_t1 -1.0
 x20_v0_t1 slots_t1 -1.0
 x20_v0_t1 window_x20 1.0
 x21_v0_t1 obj 0.8779494960117824
 x21_v0_t1 one_v0 1.0
 x21_v0_t1 teammax_t1 1.0
 x21_v0_t1 teammin_t1 -1.0
 x21_v0_t1 slots_t1 -1.0
 x21_v0_t1 window_x21 1.0
 x22_v0_t1 obj 0.8779494960117824
 x22_v0_t1 one_v0 1.0
 x22_v0_t1 teammax_t1 1.0
 x22_v0_t1 teammin_t1 -1.0
 x22_v0_t1 slots_t1 -1.0
 x22_v0_t1 window_x22 1.0
 x23_v0_t1 obj 0.8779494960117824
 x23_v0_t1 one_v0 1.0
 x23_v0_t1 teammax_t1 1.0
 x23_v0_t1 teammin_t1 -1.0
 x23_v0_t1 slots_t1 -1.0
 x23_v0_t1 window_x23 1.0
 x24_v0_t1 obj 0.8779494960117824
 x24_v0_t1 one_v0 1.0
 x24_v0_t1 teammax_t1 1.0
 x24_v0_t1 teammin_t1 -1.0
 x24_v0_t1 slots_t1 -1.0
 x24_v0_t1 window_x24 1.0
 x25_v0_t1 obj 0.8779494960117824
 x25_v0_t1 one_v0 1.0
 x25_v0_t1 teammax_t1 1.0
 x25_v0_t1 teammin_t1 -1.0
 x25_v0_t1 slots_t1 -1.0
 x25_v0_t1 window_x25 1.0
 x26_v0_t1 obj 0.8779494960117824
 x26_v0_t1 one_v0 1.0
 x26_v0_t1 teammax_t1 1.0
 x26_v0_t1 teammin_t1 -1.0
 x26_v0_t1 slots_t1 -1.0
 x26_v0_t1 window_x26 1.0
 x27_v0_t1 obj 0.8779494960117824
 x27_v0_t1 one_v0 1.0
 x27_v0_t1 teammax_t1 1.0
 x27_v0_t1 teammin_t1 -1.0
 x27_v0_t1 slots_t1 -1.0
 x27_v0_t1 window_x27 1.0
 x28_v0_t1 obj 0.8779494960117824
 x28_v0_t1 one_v0 1.0
 x28_v0_t1 teammax_t1 1.0
 x28_v0_t1 teammin_t1 -1.0
 x28_v0_t1 slots_t1 -1.0
 x28_v0_t1 window_x28 1.0
 x29_v0_t1 obj 0.8779494960117824
 x29_v0_t1 one_v0 1.0
 x29_v0_t1 teammax_t1 1.0
 x29_v0_t1 teammin_t1 -1.0
 x29_v0_t1 slots_t1 -1.0
 x29_v0_t1 window_x29 1.0
 x30_v1_t1 obj 0.9747892945332083
 x30_v1_t1 one_v1 1.0
 x30_v1_t1 teammax_t1 1.0
 x30_v1_t1 teammin_t1 -1.0
 x30_v1_t1 slots_t1 -1.0
 x30_v1_t1 window_x30 1.0
 x31_v1_t1 obj 0.9634568861694153
 x31_v1_t1 one_v1 1.0
 x31_v1_t1 teammax_t1 1.0
 x31_v1_t1 teammin_t1 -1.0
 x31_v1_t1 slots_t1 -1.0
 x31_v1_t1 window_x31 1.0
 x32_v1_t1 obj 1.0710687604511469
 x32_v1_t1 one_v1 1.0
 x32_v1_t1 teammax_t1 1.0
 x32_v1_t1 teammin_t1 -1.0
 x32_v1_t1 slots_t1 -1.0
 x32_v1_t1 window_x32 1.0
 x33_v1_t1 obj 0.9903377347071002
 x33_v1_t1 one_v1 1.0
 x33_v1_t1 teammax_t1 1.0
 x33_v1_t1 teammin_t1 -1.0
 x33_v1_t1 slots_t1 -1.0
 x33_v1_t1 window_x33 1.0
 x34_v1_t1 obj 0.9768300919290084
 x34_v1_t1 one_v1 1.0
 x34_v1_t1 teammax_t1 1.0
 x34_v1_t1 teammin_t1 -1.0
 x34_v1_t1 slots_t1 -1.0
 x34_v1_t1 window_x34 1.0
 x35_v1_t1 obj 0.9862940740177614
 x35_v1_t1 one_v1 1.0
 x35_v1_t1 teammax_t1 1.0
 x35_v1_t1 teammin_t1 -1.0
 x35_v1_t1 slots_t1 -1.0
 x35_v1_t1 window_x35 1.0
 x36_v1_t1 obj 1.0014912407033554
 x36_v1_t1 one_v1 1.0
 x36_v1_t1 teammax_t1 1.0
 x36_v1_t1 teammin_t1 -1.0
 x36_v1_t1 slots_t1 -1.0
 x36_v1_t1 window_x36 1.0
 x37_v1_t1 obj 1.0215634617098177
 x37_v1_t1 one_v1 1.0
 x37_v1_t1 teammax_t1 1.0
 x37_v1_t1 teammin_t1 -1.0
 x37_v1_t1 slots_t1 -1.0
 x37_v1_t1 window_x37 1.0
 x38_v1_t1 obj 1.0557184537119464
 x38_v1_t1 one_v1 1.0
 x38_v1_t1 teammax_t1 1.0
 x38_v1_t1 teammin_t1 -1.0
 x38_v1_t1 slots_t1 -1.0
 x38_v1_t1 window_x38 1.0
 x39_v0_t0 obj 0.9016672203237341
 x39_v0_t0 one_v0 1.0
 x39_v0_t0 teammax_t0 1.0
 x39_v0_t0 teammin_t0 -1.0
 x39_v0_t0 slots_t0 -1.0
 x39_v0_t0 window_x39 1.0
 x40_v0_t0 obj 0.9016672203237341
 x40_v0_t0 one_v0 1.0
 x40_v0_t0 teammax_t0 1.0
 x40_v0_t0 teammin_t0 -1.0
 x40_v0_t0 slots_t0 -1.0
 x40_v0_t0 window_x40 1.0
 x41_v0_t0 obj 0.9016672203237341
 x41_v0_t0 one_v0 1.0
 x41_v0_t0 teammax_t0 1.0
 x41_v0_t0 teammin_t0 -1.0
 x41_v0_t0 slots_t0 -1.0
 x41_v0_t0 window_x41 1.0
 x42_v0_t0 obj 0.9118118359640961
 x42_v0_t0 one_v0 1.0
 x42_v0_t0 teammax_t0 1.0
 x42_v0_t0 teammin_t0 -1.0
 x42_v0_t0 slots_t0 -1.0
 x42_v0_t0 window_x42 1.0
 x43_v0_t0 obj 0.9582813681113842
 x43_v0_t0 one_v0 1.0
 x43_v0_t0 teammax_t0 1.0
 x43_v0_t0 teammin_t0 -1.0
 x43_v0_t0 slots_t0 -1.0
 x43_v0_t0 window_x43 1.0
 x44_v1_t0 obj 1.263949333313386
 x44_v1_t0 one_v1 1.0
 x44_v1_t0 teammax_t0 1.0
 x44_v1_t0 teammin_t0 -1.0
 x44_v1_t0 slots_t0 -1.0
 x44_v1_t0 window_x44 1.0
 x45_v1_t0 obj 1.2675026146487045
 x45_v1_t0 one_v1 1.0
 x45_v1_t0 teammax_t0 1.0
 x45_v1_t0 teammin_t0 -1.0
 x45_v1_t0 slots_t0 -1.0
 x45_v1_t0 window_x45 1.0
 x46_v1_t0 obj 1.2782750716552844
 x46_v1_t0 one_v1 1.0
 x46_v1_t0 teammax_t0 1.0
 x46_v1_t0 teammin_t0 -1.0
 x46_v1_t0 slots_t0 -1.0
 x46_v1_t0 window_x46 1.0
 x47_v1_t0 obj 1.289080643406237
 x47_v1_t0 one_v1 1.0
 x47_v1_t0 teammax_t0 1.0
 x47_v1_t0 teammin_t0 -1.0
 x47_v1_t0 slots_t0 -1.0
 x47_v1_t0 window_x47 1.0
 x48_v1_t0 obj 1.2467238409800259
 x48_v1_t0 one_v1 1.0
 x48_v1_t0 teammax_t0 1.0
 x48_v1_t0 teammin_t0 -1.0
 x48_v1_t0 slots_t0 -1.0
 x48_v1_t0 window_x48 1.0
 x49_v0_t1 obj 0.8779494960117824
 x49_v0_t1 one_v0 1.0
 x49_v0_t1 teammax_t1 1.0
 x49_v0_t1 teammin_t1 -1.0
 x49_v0_t1 slots_t1 -1.0
 x49_v0_t1 window_x49 1.0
 x50_v0_t1 obj 0.8779494960117824
 x50_v0_t1 one_v0 1.0
 x50_v0_t1 teammax_t1 1.0
 x50_v0_t1 teammin_t1 -1.0
 x50_v0_t1 slots_t1 -1.0
 x50_v0_t1 window_x50 1.0
 x51_v0_t1 obj 0.8779494960117824
 x51_v0_t1 one_v0 1.0
 x51_v0_t1 teammax_t1 1.0
 x51_v0_t1 teammin_t1 -1.0
 x51_v0_t1 slots_t1 -1.0
 x51_v0_t1 window_x51 1.0
 x52_v0_t1 obj 0.8779494960117824
 x52_v0_t1 one_v0 1.0
 x52_v0_t1 teammax_t1 1.0
 x52_v0_t1 teammin_t1 -1.0
 x52_v0_t1 slots_t1 -1.0
 x52_v0_t1 window_x52 1.0
 x53_v0_t1 obj 0.8779494960117824
 x53_v0_t1 one_v0 1.0
 x53_v0_t1 teammax_t1 1.0
 x53_v0_t1 teammin_t1 -1.0
 x53_v0_t1 slots_t1 -1.0
 x53_v0_t1 window_x53 1.0
 x54_v1_t1 obj 1.1590380872415953
 x54_v1_t1 one_v1 1.0
 x54_v1_t1 teammax_t1 1.0
 x54_v1_t1 teammin_t1 -1.0
 x54_v1_t1 slots_t1 -1.0
 x54_v1_t1 window_x54 1.0
 x55_v1_t1 obj 1.2560052644764317
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x56_v1_t1 obj 1.2595585458117502
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x57_v1_t1 obj 1.3321497543022127
 x57_v1_t1 one_v1 1.0
 x57_v1_t1 teammax_t1 1.0
 x57_v1_t1 teammin_t1 -1.0
 x57_v1_t1 slots_t1 -1.0
 x57_v1_t1 window_x57 1.0
 x58_v1_t1 obj 1.3615081225144032
 x58_v1_t1 one_v1 1.0
 x58_v1_t1 teammax_t1 1.0
 x58_v1_t1 teammin_t1 -1.0
 x58_v1_t1 slots_t1 -1.0
 x58_v1_t1 window_x58 1.0
 y0 obj -6.666666666666667
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -3.3333333333333335
 y1 teammax_t1 -2.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t0_1 obj -1.0
 z_t0_1 slots_t0 1.0
 z_t0_2 obj -0.5
 z_t0_2 slots_t0 1.0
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
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x38 -1.0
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
 MARKER 'MARKER' 'INTEND'
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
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
 BV bnd x20_v0_t1
 BV bnd x21_v0_t1
 BV bnd x22_v0_t1
 BV bnd x23_v0_t1
 BV bnd x24_v0_t1
 BV bnd x25_v0_t1
 BV bnd x26_v0_t1
 BV bnd x27_v0_t1
 BV bnd x28_v0_t1
 BV bnd x29_v0_t1
 BV bnd x30_v1_t1
 BV bnd x31_v1_t1
 BV bnd x32_v1_t1
 BV bnd x33_v1_t1
 BV bnd x34_v1_t1
 BV bnd x35_v1_t1
 BV bnd x36_v1_t1
 BV bnd x37_v1_t1
 BV bnd x38_v1_t1
 BV bnd x39_v0_t0
 BV bnd x40_v0_t0
 BV bnd x41_v0_t0
 BV bnd x42_v0_t0
 BV bnd x43_v0_t0
 BV bnd x44_v1_t0
 BV bnd x45_v1_t0
 BV bnd x46_v1_t0
 BV bnd x47_v1_t0
 BV bnd x48_v1_t0
 BV bnd x49_v0_t1
 BV bnd x50_v0_t1
 BV bnd x51_v0_t1
 BV bnd x52_v0_t1
 BV bnd x53_v0_t1
 BV bnd x54_v1_t1
 BV bnd x55_v1_t1
 BV bnd x56_v1_t1
 BV bnd x57_v1_t1
 BV bnd x58_v1_t1
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 BV bnd tot_t1_0
ENDATA
