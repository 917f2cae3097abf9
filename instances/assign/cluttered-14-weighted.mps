NAME cluttered-14-weighted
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.984987609979719
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.0040541024200116
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.0943430813620143
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.0302158526907887
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.9999617698694262
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 1.0273308803971575
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 1.1413022963943522
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v1_t0 obj 0.8649376783277308
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.8883715990820286
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.8966952435630997
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 1.0659654949999111
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.975081545939781
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.9105611898938764
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.8809636386728537
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v0_t1 obj 0.9176015693959534
 x14_v0_t1 one_v0 1.0
 x14_v0_t1 teammax_t1 1.0
 x14_v0_t1 teammin_t1 -1.0
 x14_v0_t1 slots_t1 -1.0
 x14_v0_t1 window_x14 1.0
 x15_v0_t1 obj 0.9172006167812199
 x15_v0_t1 one_v0 1.0
 x15_v0_t1 teammax_t1 1.0
 x15_v0_t1 teammin_t1 -1.0
 x15_v0_t1 slots_t1 -1.0
 x15_v0_t1 window_x15 1.0
 x16_v0_t1 obj 0.9908691968651323
 x16_v0_t1 one_v0 1.0
 x16_v0_t1 teammax_t1 1.0
 x16_v0_t1 teammin_t1 -1.0
 x16_v0_t1 slots_t1 -1.0
 x16_v0_t1 window_x16 1.0
 x17_v0_t1 obj 0.9427297720739906
 x17_v0_t1 one_v0 1.0
 x17_v0_t1 teammax_t1 1.0
 x17_v0_t1 teammin_t1 -1.0
 x17_v0_t1 slots_t1 -1.0
 x17_v0_t1 window_x17 1.0
 x18_v0_t1 obj 0.94321000116792
 x18_v0_t1 one_v0 1.0
 x18_v0_t1 teammax_t1 1.0
 x18_v0_t1 teammin_t1 -1.0
 x18_v0_t1 slots_t1 -1.0
 x18_v0_t1 window_x18 1.0
 x19_v0_t1 obj 0.9791821279987811
 x19_v0_t1 one_v0 1.0
 x19_v0_t1 teammax_t1 1.0
 x19_v0_t1 teammin_t1 -1.0
 x19_v0_t1 slots_t1 -1.0
 x19_v0_t1 window_x19 1.0
 x20_v0_t1 obj 1.169804868912693
 x20_v0_t1 one_v0 1.0
 x20_v0_t1 teammax_t1 1.0
 x20_v0_t1 teammin_t1 -1.0
 x20_v0_t1 slots_t1 -1.0
 x20_v0_t1 window_x20 1.0
 x21_v0_t1 obj 1.0950414966483182
 x21_v0_t1 one_v0 1.0
 x21_v0_t1 teammax_t1 1.0
 x21_v0_t1 teammin_t1 -1.0
 x21_v0_t1 slots_t1 -1.0
 x21_v0_t1 window_x21 1.0
 x22_v1_t1 obj 0.8882954682956493
 x22_v1_t1 one_v1 1.0
 x22_v1_t1 teammax_t1 1.0
 x22_v1_t1 teammin_t1 -1.0
 x22_v1_t1 slots_t1 -1.0
 x22_v1_t1 window_x22 1.0
 x23_v1_t1 obj 0.9337741998423786
 x23_v1_t1 one_v1 1.0
 x23_v1_t1 teammax_t1 1.0
 x23_v1_t1 teammin_t1 -1.0
 x23_v1_t1 slots_t1 -1.0
 x23_v1_t1 window_x23 1.0
 x24_v1_t1 obj 1.1067274466778787
 x24_v1_t1 one_v1 1.0
 x24_v1_t1 teammax_t1 1.0
 x24_v1_t1 teammin_t1 -1.0
 x24_v1_t1 slots_t1 -1.0
 x24_v1_t1 window_x24 1.0
 x25_v1_t1 obj 0.9621874319530038
 x25_v1_t1 one_v1 1.0
 x25_v1_t1 teammax_t1 1.0
 x25_v1_t1 teammin_t1 -1.0
 x25_v1_t1 slots_t1 -1.0
 x25_v1_t1 window_x25 1.0
 x26_v1_t1 obj 0.9177248861591232
 x26_v1_t1 one_v1 1.0
 x26_v1_t1 teammax_t1 1.0
 x26_v1_t1 teammin_t1 -1.0
 x26_v1_t1 slots_t1 -1.0
 x26_v1_t1 window_x26 1.0
 x27_v1_t1 obj 0.89595842857378
 x27_v1_t1 one_v1 1.0
 x27_v1_t1 teammax_t1 1.0
 x27_v1_t1 teammin_t1 -1.0
 x27_v1_t1 slots_t1 -1.0
 x27_v1_t1 window_x27 1.0
 x28_v0_t0 obj 1.0053541072860717
 x28_v0_t0 one_v0 1.0
 x28_v0_t0 teammax_t0 1.0
 x28_v0_t0 teammin_t0 -1.0
 x28_v0_t0 slots_t0 -1.0
 x28_v0_t0 window_x28 1.0
 x29_v0_t0 obj 1.005276506203757
 x29_v0_t0 one_v0 1.0
 x29_v0_t0 teammax_t0 1.0
 x29_v0_t0 teammin_t0 -1.0
 x29_v0_t0 slots_t0 -1.0
 x29_v0_t0 window_x29 1.0
 x30_v0_t0 obj 1.014742192396525
 x30_v0_t0 one_v0 1.0
 x30_v0_t0 teammax_t0 1.0
 x30_v0_t0 teammin_t0 -1.0
 x30_v0_t0 slots_t0 -1.0
 x30_v0_t0 window_x30 1.0
 x31_v0_t0 obj 1.0197428111636495
 x31_v0_t0 one_v0 1.0
 x31_v0_t0 teammax_t0 1.0
 x31_v0_t0 teammin_t0 -1.0
 x31_v0_t0 slots_t0 -1.0
 x31_v0_t0 window_x31 1.0
 x32_v0_t0 obj 1.01466459131421
 x32_v0_t0 one_v0 1.0
 x32_v0_t0 teammax_t0 1.0
 x32_v0_t0 teammin_t0 -1.0
 x32_v0_t0 slots_t0 -1.0
 x32_v0_t0 window_x32 1.0
 x33_v1_t0 obj 1.5260039760720316
 x33_v1_t0 one_v1 1.0
 x33_v1_t0 teammax_t0 1.0
 x33_v1_t0 teammin_t0 -1.0
 x33_v1_t0 slots_t0 -1.0
 x33_v1_t0 window_x33 1.0
 x34_v1_t0 obj 0.9330036510620319
 x34_v1_t0 one_v1 1.0
 x34_v1_t0 teammax_t0 1.0
 x34_v1_t0 teammin_t0 -1.0
 x34_v1_t0 slots_t0 -1.0
 x34_v1_t0 window_x34 1.0
 x35_v1_t0 obj 0.9320303619316116
 x35_v1_t0 one_v1 1.0
 x35_v1_t0 teammax_t0 1.0
 x35_v1_t0 teammin_t0 -1.0
 x35_v1_t0 slots_t0 -1.0
 x35_v1_t0 window_x35 1.0
 x36_v1_t0 obj 0.9447474967551748
 x36_v1_t0 one_v1 1.0
 x36_v1_t0 teammax_t0 1.0
 x36_v1_t0 teammin_t0 -1.0
 x36_v1_t0 slots_t0 -1.0
 x36_v1_t0 window_x36 1.0
 x37_v1_t0 obj 0.9437742076247547
 x37_v1_t0 one_v1 1.0
 x37_v1_t0 teammax_t0 1.0
 x37_v1_t0 teammin_t0 -1.0
 x37_v1_t0 slots_t0 -1.0
 x37_v1_t0 window_x37 1.0
 x38_v0_t1 obj 1.0505852463524308
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x39_v0_t1 obj 1.0491387799944114
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x40_v0_t1 obj 1.0649739502300086
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x41_v0_t1 obj 1.1196144338484018
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x42_v0_t1 obj 1.46464062217793
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x43_v1_t1 obj 1.0204208949708455
 x43_v1_t1 one_v1 1.0
 x43_v1_t1 teammax_t1 1.0
 x43_v1_t1 teammin_t1 -1.0
 x43_v1_t1 slots_t1 -1.0
 x43_v1_t1 window_x43 1.0
 x44_v1_t1 obj 1.0194476058404254
 x44_v1_t1 one_v1 1.0
 x44_v1_t1 teammax_t1 1.0
 x44_v1_t1 teammin_t1 -1.0
 x44_v1_t1 slots_t1 -1.0
 x44_v1_t1 window_x44 1.0
 x45_v1_t1 obj 1.0484975356874549
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x46_v1_t1 obj 1.2845780683013721
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x47_v1_t1 obj 1.338930437166685
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 y0 obj -5.0
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -5.0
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
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
 tot_t1_0 window_x14 -1.0
 tot_t1_0 window_x15 -1.0
 tot_t1_0 window_x16 -1.0
 tot_t1_0 window_x17 -1.0
 tot_t1_0 window_x18 -1.0
 tot_t1_0 window_x19 -1.0
 tot_t1_0 window_x20 -1.0
 tot_t1_0 window_x21 -1.0
 tot_t1_0 window_x22 -1.0
 tot_t1_0 window_x23 -1.0
 tot_t1_0 window_x24 -1.0
 tot_t1_0 window_x25 -1.0
 tot_t1_0 window_x26 -1.0
 tot_t1_0 window_x27 -1.0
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
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v0_t1
 BV bnd x15_v0_t1
 BV bnd x16_v0_t1
 BV bnd x17_v0_t1
 BV bnd x18_v0_t1
 BV bnd x19_v0_t1
 BV bnd x20_v0_t1
 BV bnd x21_v0_t1
 BV bnd x22_v1_t1
 BV bnd x23_v1_t1
 BV bnd x24_v1_t1
 BV bnd x25_v1_t1
 BV bnd x26_v1_t1
 BV bnd x27_v1_t1
 BV bnd x28_v0_t0
 BV bnd x29_v0_t0
 BV bnd x30_v0_t0
 BV bnd x31_v0_t0
 BV bnd x32_v0_t0
 BV bnd x33_v1_t0
 BV bnd x34_v1_t0
 BV bnd x35_v1_t0
 BV bnd x36_v1_t0
 BV bnd x37_v1_t0
 BV bnd x38_v0_t1
 BV bnd x39_v0_t1
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v1_t1
 BV bnd x44_v1_t1
 BV bnd x45_v1_t1
 BV bnd x46_v1_t1
 BV bnd x47_v1_t1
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
