NAME cluttered-44-minmax-length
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.2101620557100913
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.6332700850583988
 x1_v0_t0 obj 0.21829561000396863
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.6606646477919144
 x2_v0_t0 obj 0.21073671926538323
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.6359373976337298
 x3_v0_t0 obj 0.2141041298215601
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.6513375199981841
 x4_v0_t0 obj 0.2225230734667564
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.6898869780256807
 x5_v0_t0 obj 0.23151182058894115
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.690892468815715
 x6_v1_t0 obj 0.5004867024166789
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.7029429816729791
 x7_v1_t0 obj 0.8636870337274414
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.7030751163980554
 x8_v1_t0 obj 0.4858245928807458
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.7332079254216186
 x9_v1_t0 obj 0.5222181206593368
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.77204978035386
 x10_v2_t0 obj 0.5796048893301355
 x10_v2_t0 one_v2 1.0
 x10_v2_t0 teammax_t0 1.0
 x10_v2_t0 teammin_t0 -1.0
 x10_v2_t0 slots_t0 -1.0
 x10_v2_t0 window_x10 1.0
 x10_v2_t0 bottleneck_x10 0.7876163698216525
 x11_v2_t0 obj 1.0
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x11_v2_t0 bottleneck_x11 0.8819931442062422
 x12_v2_t0 obj 0.6887787430465069
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x12_v2_t0 bottleneck_x12 0.8175608870496255
 x13_v2_t0 obj 0.6215767190215569
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x13_v2_t0 bottleneck_x13 0.791643226314206
 x14_v3_t0 obj 0.4304428209383469
 x14_v3_t0 one_v3 1.0
 x14_v3_t0 teammax_t0 1.0
 x14_v3_t0 teammin_t0 -1.0
 x14_v3_t0 slots_t0 -1.0
 x14_v3_t0 window_x14 1.0
 x14_v3_t0 bottleneck_x14 0.8641773461890749
 x15_v3_t0 obj 0.5582239402842781
 x15_v3_t0 one_v3 1.0
 x15_v3_t0 teammax_t0 1.0
 x15_v3_t0 teammin_t0 -1.0
 x15_v3_t0 slots_t0 -1.0
 x15_v3_t0 window_x15 1.0
 x15_v3_t0 bottleneck_x15 0.8683846023343087
 x16_v3_t0 obj 0.42755013061659386
 x16_v3_t0 one_v3 1.0
 x16_v3_t0 teammax_t0 1.0
 x16_v3_t0 teammin_t0 -1.0
 x16_v3_t0 slots_t0 -1.0
 x16_v3_t0 window_x16 1.0
 x16_v3_t0 bottleneck_x16 0.8883538184585784
 x17_v3_t0 obj 0.4339652994224618
 x17_v3_t0 one_v3 1.0
 x17_v3_t0 teammax_t0 1.0
 x17_v3_t0 teammin_t0 -1.0
 x17_v3_t0 slots_t0 -1.0
 x17_v3_t0 window_x17 1.0
 x17_v3_t0 bottleneck_x17 0.9120281313533795
 x18_v0_t0 obj 0.21343557142659436
 x18_v0_t0 one_v0 1.0
 x18_v0_t0 teammax_t0 1.0
 x18_v0_t0 teammin_t0 -1.0
 x18_v0_t0 slots_t0 -1.0
 x18_v0_t0 window_x18 1.0
 x18_v0_t0 bottleneck_x18 0.6675810367160675
 x19_v0_t0 obj 0.2135768163070443
 x19_v0_t0 one_v0 1.0
 x19_v0_t0 teammax_t0 1.0
 x19_v0_t0 teammin_t0 -1.0
 x19_v0_t0 slots_t0 -1.0
 x19_v0_t0 window_x19 1.0
 x19_v0_t0 bottleneck_x19 0.6886110926573937
 x20_v0_t0 obj 0.2478816276557496
 x20_v0_t0 one_v0 1.0
 x20_v0_t0 teammax_t0 1.0
 x20_v0_t0 teammin_t0 -1.0
 x20_v0_t0 slots_t0 -1.0
 x20_v0_t0 window_x20 1.0
 x20_v0_t0 bottleneck_x20 0.7271581054398185
 x21_v0_t0 obj 0.24802287253619953
 x21_v0_t0 one_v0 1.0
 x21_v0_t0 teammax_t0 1.0
 x21_v0_t0 teammin_t0 -1.0
 x21_v0_t0 slots_t0 -1.0
 x21_v0_t0 window_x21 1.0
 x21_v0_t0 bottleneck_x21 0.7481881613811447
 x22_v0_t0 obj 0.22589159124117714
 x22_v0_t0 one_v0 1.0
 x22_v0_t0 teammax_t0 1.0
 x22_v0_t0 teammin_t0 -1.0
 x22_v0_t0 slots_t0 -1.0
 x22_v0_t0 window_x22 1.0
 x22_v0_t0 bottleneck_x22 0.8054806706366178
 x23_v1_t0 obj 0.5780851583699933
 x23_v1_t0 one_v1 1.0
 x23_v1_t0 teammax_t0 1.0
 x23_v1_t0 teammin_t0 -1.0
 x23_v1_t0 slots_t0 -1.0
 x23_v1_t0 window_x23 1.0
 x23_v1_t0 bottleneck_x23 0.7459271329759896
 x24_v1_t0 obj 0.49146851315112217
 x24_v1_t0 one_v1 1.0
 x24_v1_t0 teammax_t0 1.0
 x24_v1_t0 teammin_t0 -1.0
 x24_v1_t0 slots_t0 -1.0
 x24_v1_t0 window_x24 1.0
 x24_v1_t0 bottleneck_x24 0.7939239385325318
 x25_v1_t0 obj 0.5918091816956468
 x25_v1_t0 one_v1 1.0
 x25_v1_t0 teammax_t0 1.0
 x25_v1_t0 teammin_t0 -1.0
 x25_v1_t0 slots_t0 -1.0
 x25_v1_t0 window_x25 1.0
 x25_v1_t0 bottleneck_x25 0.7449054999274438
 x26_v1_t0 obj 0.6218166732348339
 x26_v1_t0 one_v1 1.0
 x26_v1_t0 teammax_t0 1.0
 x26_v1_t0 teammin_t0 -1.0
 x26_v1_t0 slots_t0 -1.0
 x26_v1_t0 window_x26 1.0
 x26_v1_t0 bottleneck_x26 0.8055042016997406
 x27_v1_t0 obj 0.5352000280159628
 x27_v1_t0 one_v1 1.0
 x27_v1_t0 teammax_t0 1.0
 x27_v1_t0 teammin_t0 -1.0
 x27_v1_t0 slots_t0 -1.0
 x27_v1_t0 window_x27 1.0
 x27_v1_t0 bottleneck_x27 0.853501007256283
 x28_v2_t0 obj 0.5586904668266305
 x28_v2_t0 one_v2 1.0
 x28_v2_t0 teammax_t0 1.0
 x28_v2_t0 teammin_t0 -1.0
 x28_v2_t0 slots_t0 -1.0
 x28_v2_t0 window_x28 1.0
 x28_v2_t0 bottleneck_x28 0.857635776644815
 x29_v2_t0 obj 0.5639581371336574
 x29_v2_t0 one_v2 1.0
 x29_v2_t0 teammax_t0 1.0
 x29_v2_t0 teammin_t0 -1.0
 x29_v2_t0 slots_t0 -1.0
 x29_v2_t0 window_x29 1.0
 x29_v2_t0 bottleneck_x29 0.8563812184048667
 x30_v2_t0 obj 0.6009520148052578
 x30_v2_t0 one_v2 1.0
 x30_v2_t0 teammax_t0 1.0
 x30_v2_t0 teammin_t0 -1.0
 x30_v2_t0 slots_t0 -1.0
 x30_v2_t0 window_x30 1.0
 x30_v2_t0 bottleneck_x30 0.9172128453685661
 x31_v2_t0 obj 0.6062196851122847
 x31_v2_t0 one_v2 1.0
 x31_v2_t0 teammax_t0 1.0
 x31_v2_t0 teammin_t0 -1.0
 x31_v2_t0 slots_t0 -1.0
 x31_v2_t0 window_x31 1.0
 x31_v2_t0 bottleneck_x31 0.9159582871286176
 x32_v2_t0 obj 0.9703661638344585
 x32_v2_t0 one_v2 1.0
 x32_v2_t0 teammax_t0 1.0
 x32_v2_t0 teammin_t0 -1.0
 x32_v2_t0 slots_t0 -1.0
 x32_v2_t0 window_x32 1.0
 x32_v2_t0 bottleneck_x32 0.9544034391913484
 x33_v3_t0 obj 0.49301769858820693
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.9404229312762489
 x34_v3_t0 obj 0.6694978515912178
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.897007866776388
 x35_v3_t0 obj 0.7558924367799796
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x35_v3_t0 bottleneck_x35 0.8958531767286787
 x36_v3_t0 obj 0.5438169330271632
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x36_v3_t0 bottleneck_x36 1.0
 x37_v3_t0 obj 0.720297086030174
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x37_v3_t0 bottleneck_x37 0.9565849355001391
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
