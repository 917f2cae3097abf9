NAME mixed-3-weighted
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
 L window_x40
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.6041585812302255
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.6247892861478906
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.7270948976353415
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v1_t0 obj 1.3324329870902343
 x3_v1_t0 one_v1 1.0
 x3_v1_t0 teammax_t0 1.0
 x3_v1_t0 teammin_t0 -1.0
 x3_v1_t0 slots_t0 -1.0
 x3_v1_t0 window_x3 1.0
 x4_v1_t0 obj 1.4953149222506936
 x4_v1_t0 one_v1 1.0
 x4_v1_t0 teammax_t0 1.0
 x4_v1_t0 teammin_t0 -1.0
 x4_v1_t0 slots_t0 -1.0
 x4_v1_t0 window_x4 1.0
 x5_v1_t0 obj 1.3730441265388267
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x6_v1_t0 obj 1.3439378927483747
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v1_t0 obj 1.4040734090050655
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 1.4151410045828796
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v2_t0 obj 1.616010674696954
 x9_v2_t0 one_v2 1.0
 x9_v2_t0 teammax_t0 1.0
 x9_v2_t0 teammin_t0 -1.0
 x9_v2_t0 slots_t0 -1.0
 x9_v2_t0 window_x9 1.0
 x10_v2_t0 obj 1.562500482020928
 x10_v2_t0 one_v2 1.0
 x10_v2_t0 teammax_t0 1.0
 x10_v2_t0 teammin_t0 -1.0
 x10_v2_t0 slots_t0 -1.0
 x10_v2_t0 window_x10 1.0
 x11_v2_t0 obj 1.620211275169729
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x12_v2_t0 obj 1.5220405143389377
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x13_v2_t0 obj 1.611911479897378
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x14_v2_t0 obj 1.606986042449436
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v3_t0 obj 0.29419545411572956
 x15_v3_t0 one_v3 1.0
 x15_v3_t0 teammax_t0 1.0
 x15_v3_t0 teammin_t0 -1.0
 x15_v3_t0 slots_t0 -1.0
 x15_v3_t0 window_x15 1.0
 x16_v3_t0 obj 0.33797480062321905
 x16_v3_t0 one_v3 1.0
 x16_v3_t0 teammax_t0 1.0
 x16_v3_t0 teammin_t0 -1.0
 x16_v3_t0 slots_t0 -1.0
 x16_v3_t0 window_x16 1.0
 x17_v3_t0 obj 0.30682732735284723
 x17_v3_t0 one_v3 1.0
 x17_v3_t0 teammax_t0 1.0
 x17_v3_t0 teammin_t0 -1.0
 x17_v3_t0 slots_t0 -1.0
 x17_v3_t0 window_x17 1.0
 x18_v3_t0 obj 0.3134598131882157
 x18_v3_t0 one_v3 1.0
 x18_v3_t0 teammax_t0 1.0
 x18_v3_t0 teammin_t0 -1.0
 x18_v3_t0 slots_t0 -1.0
 x18_v3_t0 window_x18 1.0
 x19_v3_t0 obj 0.37866251478004415
 x19_v3_t0 one_v3 1.0
 x19_v3_t0 teammax_t0 1.0
 x19_v3_t0 teammin_t0 -1.0
 x19_v3_t0 slots_t0 -1.0
 x19_v3_t0 window_x19 1.0
 x20_v3_t0 obj 0.4826054454263078
 x20_v3_t0 one_v3 1.0
 x20_v3_t0 teammax_t0 1.0
 x20_v3_t0 teammin_t0 -1.0
 x20_v3_t0 slots_t0 -1.0
 x20_v3_t0 window_x20 1.0
 x21_v0_t0 obj 0.5953316446598408
 x21_v0_t0 one_v0 1.0
 x21_v0_t0 teammax_t0 1.0
 x21_v0_t0 teammin_t0 -1.0
 x21_v0_t0 slots_t0 -1.0
 x21_v0_t0 window_x21 1.0
 x22_v0_t0 obj 0.6058862897450846
 x22_v0_t0 one_v0 1.0
 x22_v0_t0 teammax_t0 1.0
 x22_v0_t0 teammin_t0 -1.0
 x22_v0_t0 slots_t0 -1.0
 x22_v0_t0 window_x22 1.0
 x23_v0_t0 obj 0.7678160826754419
 x23_v0_t0 one_v0 1.0
 x23_v0_t0 teammax_t0 1.0
 x23_v0_t0 teammin_t0 -1.0
 x23_v0_t0 slots_t0 -1.0
 x23_v0_t0 window_x23 1.0
 x24_v0_t0 obj 0.7726064205907249
 x24_v0_t0 one_v0 1.0
 x24_v0_t0 teammax_t0 1.0
 x24_v0_t0 teammin_t0 -1.0
 x24_v0_t0 slots_t0 -1.0
 x24_v0_t0 window_x24 1.0
 x25_v0_t0 obj 0.7774207959628668
 x25_v0_t0 one_v0 1.0
 x25_v0_t0 teammax_t0 1.0
 x25_v0_t0 teammin_t0 -1.0
 x25_v0_t0 slots_t0 -1.0
 x25_v0_t0 window_x25 1.0
 x26_v1_t0 obj 1.4790337314316333
 x26_v1_t0 one_v1 1.0
 x26_v1_t0 teammax_t0 1.0
 x26_v1_t0 teammin_t0 -1.0
 x26_v1_t0 slots_t0 -1.0
 x26_v1_t0 window_x26 1.0
 x27_v1_t0 obj 1.4908362030965723
 x27_v1_t0 one_v1 1.0
 x27_v1_t0 teammax_t0 1.0
 x27_v1_t0 teammin_t0 -1.0
 x27_v1_t0 slots_t0 -1.0
 x27_v1_t0 window_x27 1.0
 x28_v1_t0 obj 1.6318142300626124
 x28_v1_t0 one_v1 1.0
 x28_v1_t0 teammax_t0 1.0
 x28_v1_t0 teammin_t0 -1.0
 x28_v1_t0 slots_t0 -1.0
 x28_v1_t0 window_x28 1.0
 x29_v1_t0 obj 1.6379428607466149
 x29_v1_t0 one_v1 1.0
 x29_v1_t0 teammax_t0 1.0
 x29_v1_t0 teammin_t0 -1.0
 x29_v1_t0 slots_t0 -1.0
 x29_v1_t0 window_x29 1.0
 x30_v1_t0 obj 1.6525037542954726
 x30_v1_t0 one_v1 1.0
 x30_v1_t0 teammax_t0 1.0
 x30_v1_t0 teammin_t0 -1.0
 x30_v1_t0 slots_t0 -1.0
 x30_v1_t0 window_x30 1.0
 x31_v2_t0 obj 1.3138764187693774
 x31_v2_t0 one_v2 1.0
 x31_v2_t0 teammax_t0 1.0
 x31_v2_t0 teammin_t0 -1.0
 x31_v2_t0 slots_t0 -1.0
 x31_v2_t0 window_x31 1.0
 x32_v2_t0 obj 1.323485212349136
 x32_v2_t0 one_v2 1.0
 x32_v2_t0 teammax_t0 1.0
 x32_v2_t0 teammin_t0 -1.0
 x32_v2_t0 slots_t0 -1.0
 x32_v2_t0 window_x32 1.0
 x33_v2_t0 obj 1.3138764187693774
 x33_v2_t0 one_v2 1.0
 x33_v2_t0 teammax_t0 1.0
 x33_v2_t0 teammin_t0 -1.0
 x33_v2_t0 slots_t0 -1.0
 x33_v2_t0 window_x33 1.0
 x34_v2_t0 obj 1.322765778337477
 x34_v2_t0 one_v2 1.0
 x34_v2_t0 teammax_t0 1.0
 x34_v2_t0 teammin_t0 -1.0
 x34_v2_t0 slots_t0 -1.0
 x34_v2_t0 window_x34 1.0
 x35_v2_t0 obj 1.6820951239164692
 x35_v2_t0 one_v2 1.0
 x35_v2_t0 teammax_t0 1.0
 x35_v2_t0 teammin_t0 -1.0
 x35_v2_t0 slots_t0 -1.0
 x35_v2_t0 window_x35 1.0
 x36_v3_t0 obj 0.29404941601052864
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x37_v3_t0 obj 0.2987554080722482
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x38_v3_t0 obj 0.31703345468057886
 x38_v3_t0 one_v3 1.0
 x38_v3_t0 teammax_t0 1.0
 x38_v3_t0 teammin_t0 -1.0
 x38_v3_t0 slots_t0 -1.0
 x38_v3_t0 window_x38 1.0
 x39_v3_t0 obj 0.32661500446229413
 x39_v3_t0 one_v3 1.0
 x39_v3_t0 teammax_t0 1.0
 x39_v3_t0 teammin_t0 -1.0
 x39_v3_t0 slots_t0 -1.0
 x39_v3_t0 window_x39 1.0
 x40_v3_t0 obj 0.3576158527230474
 x40_v3_t0 one_v3 1.0
 x40_v3_t0 teammax_t0 1.0
 x40_v3_t0 teammin_t0 -1.0
 x40_v3_t0 slots_t0 -1.0
 x40_v3_t0 window_x40 1.0
 y0 obj -10.0
 y0 teammax_t0 -4.0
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
 MARKER 'MARKER' 'INTEND'
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v0_t0
 BV bnd x2_v0_t0
 BV bnd x3_v1_t0
 BV bnd x4_v1_t0
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v2_t0
 BV bnd x10_v2_t0
 BV bnd x11_v2_t0
 BV bnd x12_v2_t0
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
 BV bnd x15_v3_t0
 BV bnd x16_v3_t0
 BV bnd x17_v3_t0
 BV bnd x18_v3_t0
 BV bnd x19_v3_t0
 BV bnd x20_v3_t0
 BV bnd x21_v0_t0
 BV bnd x22_v0_t0
 BV bnd x23_v0_t0
 BV bnd x24_v0_t0
 BV bnd x25_v0_t0
 BV bnd x26_v1_t0
 BV bnd x27_v1_t0
 BV bnd x28_v1_t0
 BV bnd x29_v1_t0
 BV bnd x30_v1_t0
 BV bnd x31_v2_t0
 BV bnd x32_v2_t0
 BV bnd x33_v2_t0
 BV bnd x34_v2_t0
 BV bnd x35_v2_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 BV bnd x38_v3_t0
 BV bnd x39_v3_t0
 BV bnd x40_v3_t0
 LO bnd y0 1.0
 UP bnd y0 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 UP bnd z_t0_4 1.0
 BV bnd tot_t0_0
ENDATA
