NAME cluttered-44-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.84343214076849
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.878960257795883
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.846674116899113
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.8654416498197443
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.912410051492437
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.9224042894046561
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v1_t0 obj 1.2034296840896581
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v1_t0 obj 1.5667621501254967
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 1.2190325183023645
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 1.2942679010131968
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v2_t0 obj 1.367221259151788
 x10_v2_t0 one_v2 1.0
 x10_v2_t0 teammax_t0 1.0
 x10_v2_t0 teammin_t0 -1.0
 x10_v2_t0 slots_t0 -1.0
 x10_v2_t0 window_x10 1.0
 x11_v2_t0 obj 1.881993144206242
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x12_v2_t0 obj 1.5063396300961323
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x13_v2_t0 obj 1.4132199453357628
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x14_v3_t0 obj 1.2946201671274218
 x14_v3_t0 one_v3 1.0
 x14_v3_t0 teammax_t0 1.0
 x14_v3_t0 teammin_t0 -1.0
 x14_v3_t0 slots_t0 -1.0
 x14_v3_t0 window_x14 1.0
 x15_v3_t0 obj 1.4266085426185868
 x15_v3_t0 one_v3 1.0
 x15_v3_t0 teammax_t0 1.0
 x15_v3_t0 teammin_t0 -1.0
 x15_v3_t0 slots_t0 -1.0
 x15_v3_t0 window_x15 1.0
 x16_v3_t0 obj 1.3159039490751723
 x16_v3_t0 one_v3 1.0
 x16_v3_t0 teammax_t0 1.0
 x16_v3_t0 teammin_t0 -1.0
 x16_v3_t0 slots_t0 -1.0
 x16_v3_t0 window_x16 1.0
 x17_v3_t0 obj 1.3459934307758412
 x17_v3_t0 one_v3 1.0
 x17_v3_t0 teammax_t0 1.0
 x17_v3_t0 teammin_t0 -1.0
 x17_v3_t0 slots_t0 -1.0
 x17_v3_t0 window_x17 1.0
 x18_v0_t0 obj 0.8810166081426618
 x18_v0_t0 one_v0 1.0
 x18_v0_t0 teammax_t0 1.0
 x18_v0_t0 teammin_t0 -1.0
 x18_v0_t0 slots_t0 -1.0
 x18_v0_t0 window_x18 1.0
 x19_v0_t0 obj 0.902187908964438
 x19_v0_t0 one_v0 1.0
 x19_v0_t0 teammax_t0 1.0
 x19_v0_t0 teammin_t0 -1.0
 x19_v0_t0 slots_t0 -1.0
 x19_v0_t0 window_x19 1.0
 x20_v0_t0 obj 0.9750397330955681
 x20_v0_t0 one_v0 1.0
 x20_v0_t0 teammax_t0 1.0
 x20_v0_t0 teammin_t0 -1.0
 x20_v0_t0 slots_t0 -1.0
 x20_v0_t0 window_x20 1.0
 x21_v0_t0 obj 0.9962110339173442
 x21_v0_t0 one_v0 1.0
 x21_v0_t0 teammax_t0 1.0
 x21_v0_t0 teammin_t0 -1.0
 x21_v0_t0 slots_t0 -1.0
 x21_v0_t0 window_x21 1.0
 x22_v0_t0 obj 1.031372261877795
 x22_v0_t0 one_v0 1.0
 x22_v0_t0 teammax_t0 1.0
 x22_v0_t0 teammin_t0 -1.0
 x22_v0_t0 slots_t0 -1.0
 x22_v0_t0 window_x22 1.0
 x23_v1_t0 obj 1.3240122913459829
 x23_v1_t0 one_v1 1.0
 x23_v1_t0 teammax_t0 1.0
 x23_v1_t0 teammin_t0 -1.0
 x23_v1_t0 slots_t0 -1.0
 x23_v1_t0 window_x23 1.0
 x24_v1_t0 obj 1.285392451683654
 x24_v1_t0 one_v1 1.0
 x24_v1_t0 teammax_t0 1.0
 x24_v1_t0 teammin_t0 -1.0
 x24_v1_t0 slots_t0 -1.0
 x24_v1_t0 window_x24 1.0
 x25_v1_t0 obj 1.3367146816230906
 x25_v1_t0 one_v1 1.0
 x25_v1_t0 teammax_t0 1.0
 x25_v1_t0 teammin_t0 -1.0
 x25_v1_t0 slots_t0 -1.0
 x25_v1_t0 window_x25 1.0
 x26_v1_t0 obj 1.4273208749345745
 x26_v1_t0 one_v1 1.0
 x26_v1_t0 teammax_t0 1.0
 x26_v1_t0 teammin_t0 -1.0
 x26_v1_t0 slots_t0 -1.0
 x26_v1_t0 window_x26 1.0
 x27_v1_t0 obj 1.3887010352722458
 x27_v1_t0 one_v1 1.0
 x27_v1_t0 teammax_t0 1.0
 x27_v1_t0 teammin_t0 -1.0
 x27_v1_t0 slots_t0 -1.0
 x27_v1_t0 window_x27 1.0
 x28_v2_t0 obj 1.4163262434714454
 x28_v2_t0 one_v2 1.0
 x28_v2_t0 teammax_t0 1.0
 x28_v2_t0 teammin_t0 -1.0
 x28_v2_t0 slots_t0 -1.0
 x28_v2_t0 window_x28 1.0
 x29_v2_t0 obj 1.4203393555385242
 x29_v2_t0 one_v2 1.0
 x29_v2_t0 teammax_t0 1.0
 x29_v2_t0 teammin_t0 -1.0
 x29_v2_t0 slots_t0 -1.0
 x29_v2_t0 window_x29 1.0
 x30_v2_t0 obj 1.5181648601738238
 x30_v2_t0 one_v2 1.0
 x30_v2_t0 teammax_t0 1.0
 x30_v2_t0 teammin_t0 -1.0
 x30_v2_t0 slots_t0 -1.0
 x30_v2_t0 window_x30 1.0
 x31_v2_t0 obj 1.5221779722409023
 x31_v2_t0 one_v2 1.0
 x31_v2_t0 teammax_t0 1.0
 x31_v2_t0 teammin_t0 -1.0
 x31_v2_t0 slots_t0 -1.0
 x31_v2_t0 window_x31 1.0
 x32_v2_t0 obj 1.924769603025807
 x32_v2_t0 one_v2 1.0
 x32_v2_t0 teammax_t0 1.0
 x32_v2_t0 teammin_t0 -1.0
 x32_v2_t0 slots_t0 -1.0
 x32_v2_t0 window_x32 1.0
 x33_v3_t0 obj 1.4334406298644558
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x34_v3_t0 obj 1.5665057183676057
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x35_v3_t0 obj 1.6517456135086583
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x36_v3_t0 obj 1.5438169330271632
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x37_v3_t0 obj 1.676882021530313
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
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
 BV bnd x3_v0_t0
 BV bnd x4_v0_t0
 BV bnd x5_v0_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v2_t0
 BV bnd x11_v2_t0
 BV bnd x12_v2_t0
 BV bnd x13_v2_t0
 BV bnd x14_v3_t0
 BV bnd x15_v3_t0
 BV bnd x16_v3_t0
 BV bnd x17_v3_t0
 BV bnd x18_v0_t0
 BV bnd x19_v0_t0
 BV bnd x20_v0_t0
 BV bnd x21_v0_t0
 BV bnd x22_v0_t0
 BV bnd x23_v1_t0
 BV bnd x24_v1_t0
 BV bnd x25_v1_t0
 BV bnd x26_v1_t0
 BV bnd x27_v1_t0
 BV bnd x28_v2_t0
 BV bnd x29_v2_t0
 BV bnd x30_v2_t0
 BV bnd x31_v2_t0
 BV bnd x32_v2_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 LO bnd y0 1.0
 UP bnd y0 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 UP bnd z_t0_4 1.0
 BV bnd tot_t0_0
ENDATA
