NAME cluttered-38-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.797470807217007
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.8843361695983474
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.4656084807127643
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.265413047557127
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.2095949325489497
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.9343342854921756
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.7959613833369403
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v1_t0 obj 0.8494740945182975
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.8508754135297065
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.8896736311389077
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.8635993914409659
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.8628316453189194
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.8848675635946124
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.9367535203734624
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.9461614218531049
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v2_t0 obj 1.4429505870368193
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 1.0053859752330219
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 1.1192611134267954
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 1.1296959165755374
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 1.115570013903066
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 1.1207395924916388
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v0_t0 obj 0.9295282555965865
 x21_v0_t0 one_v0 1.0
 x21_v0_t0 teammax_t0 1.0
 x21_v0_t0 teammin_t0 -1.0
 x21_v0_t0 slots_t0 -1.0
 x21_v0_t0 window_x21 1.0
 x22_v0_t0 obj 0.9614234187923736
 x22_v0_t0 one_v0 1.0
 x22_v0_t0 teammax_t0 1.0
 x22_v0_t0 teammin_t0 -1.0
 x22_v0_t0 slots_t0 -1.0
 x22_v0_t0 window_x22 1.0
 x23_v0_t0 obj 1.0227541564930427
 x23_v0_t0 one_v0 1.0
 x23_v0_t0 teammax_t0 1.0
 x23_v0_t0 teammin_t0 -1.0
 x23_v0_t0 slots_t0 -1.0
 x23_v0_t0 window_x23 1.0
 x24_v0_t0 obj 1.1018836222306907
 x24_v0_t0 one_v0 1.0
 x24_v0_t0 teammax_t0 1.0
 x24_v0_t0 teammin_t0 -1.0
 x24_v0_t0 slots_t0 -1.0
 x24_v0_t0 window_x24 1.0
 x25_v0_t0 obj 1.1337787854264778
 x25_v0_t0 one_v0 1.0
 x25_v0_t0 teammax_t0 1.0
 x25_v0_t0 teammin_t0 -1.0
 x25_v0_t0 slots_t0 -1.0
 x25_v0_t0 window_x25 1.0
 x26_v1_t0 obj 0.9997911654905912
 x26_v1_t0 one_v1 1.0
 x26_v1_t0 teammax_t0 1.0
 x26_v1_t0 teammin_t0 -1.0
 x26_v1_t0 slots_t0 -1.0
 x26_v1_t0 window_x26 1.0
 x27_v1_t0 obj 1.12826035893725
 x27_v1_t0 one_v1 1.0
 x27_v1_t0 teammax_t0 1.0
 x27_v1_t0 teammin_t0 -1.0
 x27_v1_t0 slots_t0 -1.0
 x27_v1_t0 window_x27 1.0
 x28_v1_t0 obj 1.12826035893725
 x28_v1_t0 one_v1 1.0
 x28_v1_t0 teammax_t0 1.0
 x28_v1_t0 teammin_t0 -1.0
 x28_v1_t0 slots_t0 -1.0
 x28_v1_t0 window_x28 1.0
 x29_v1_t0 obj 1.1777136024537642
 x29_v1_t0 one_v1 1.0
 x29_v1_t0 teammax_t0 1.0
 x29_v1_t0 teammin_t0 -1.0
 x29_v1_t0 slots_t0 -1.0
 x29_v1_t0 window_x29 1.0
 x30_v1_t0 obj 1.1777136024537642
 x30_v1_t0 one_v1 1.0
 x30_v1_t0 teammax_t0 1.0
 x30_v1_t0 teammin_t0 -1.0
 x30_v1_t0 slots_t0 -1.0
 x30_v1_t0 window_x30 1.0
 x31_v2_t0 obj 0.9826445668862358
 x31_v2_t0 one_v2 1.0
 x31_v2_t0 teammax_t0 1.0
 x31_v2_t0 teammin_t0 -1.0
 x31_v2_t0 slots_t0 -1.0
 x31_v2_t0 window_x31 1.0
 x32_v2_t0 obj 0.9826445668862358
 x32_v2_t0 one_v2 1.0
 x32_v2_t0 teammax_t0 1.0
 x32_v2_t0 teammin_t0 -1.0
 x32_v2_t0 slots_t0 -1.0
 x32_v2_t0 window_x32 1.0
 x33_v2_t0 obj 1.0321652227406752
 x33_v2_t0 one_v2 1.0
 x33_v2_t0 teammax_t0 1.0
 x33_v2_t0 teammin_t0 -1.0
 x33_v2_t0 slots_t0 -1.0
 x33_v2_t0 window_x33 1.0
 x34_v2_t0 obj 1.0321652227406752
 x34_v2_t0 one_v2 1.0
 x34_v2_t0 teammax_t0 1.0
 x34_v2_t0 teammin_t0 -1.0
 x34_v2_t0 slots_t0 -1.0
 x34_v2_t0 window_x34 1.0
 x35_v2_t0 obj 0.9826445668862358
 x35_v2_t0 one_v2 1.0
 x35_v2_t0 teammax_t0 1.0
 x35_v2_t0 teammin_t0 -1.0
 x35_v2_t0 slots_t0 -1.0
 x35_v2_t0 window_x35 1.0
 y0 obj -10.0
 y0 teammax_t0 -3.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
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
 LO bnd y0 1.0
 UP bnd y0 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 BV bnd tot_t0_0
ENDATA
