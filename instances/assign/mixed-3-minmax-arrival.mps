NAME mixed-3-minmax-arrival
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.26285579924716324
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.1779412822494935
 x1_v0_t0 obj 0.28055009880026455
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.1816984817045166
 x2_v0_t0 obj 0.3686474488230995
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.19700833259688758
 x3_v1_t0 obj 0.608673810594075
 x3_v1_t0 one_v1 1.0
 x3_v1_t0 teammax_t0 1.0
 x3_v1_t0 teammin_t0 -1.0
 x3_v1_t0 slots_t0 -1.0
 x3_v1_t0 window_x3 1.0
 x3_v1_t0 bottleneck_x3 0.55328020867019
 x4_v1_t0 obj 0.7376795345324447
 x4_v1_t0 one_v1 1.0
 x4_v1_t0 teammax_t0 1.0
 x4_v1_t0 teammin_t0 -1.0
 x4_v1_t0 slots_t0 -1.0
 x4_v1_t0 window_x4 1.0
 x4_v1_t0 bottleneck_x4 0.5856694270624213
 x5_v1_t0 obj 0.6443547957303662
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x5_v1_t0 bottleneck_x5 0.5580633625612186
 x6_v1_t0 obj 0.6240340253587824
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.5488634132582703
 x7_v1_t0 obj 0.5968400692380373
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.6152082185770917
 x8_v1_t0 obj 0.5585090212489119
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.6620564941253841
 x9_v2_t0 obj 0.9957161544035599
 x9_v2_t0 one_v2 1.0
 x9_v2_t0 teammax_t0 1.0
 x9_v2_t0 teammin_t0 -1.0
 x9_v2_t0 slots_t0 -1.0
 x9_v2_t0 window_x9 1.0
 x9_v2_t0 bottleneck_x9 0.5479992510742888
 x10_v2_t0 obj 0.9428745976367352
 x10_v2_t0 one_v2 1.0
 x10_v2_t0 teammax_t0 1.0
 x10_v2_t0 teammin_t0 -1.0
 x10_v2_t0 slots_t0 -1.0
 x10_v2_t0 window_x10 1.0
 x10_v2_t0 bottleneck_x10 0.5487406824855986
 x11_v2_t0 obj 1.0
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x11_v2_t0 bottleneck_x11 0.5479461402015735
 x12_v2_t0 obj 0.8996020206741467
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x12_v2_t0 bottleneck_x12 0.5494886874903915
 x13_v2_t0 obj 0.9915441693179514
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x13_v2_t0 bottleneck_x13 0.5480519197822743
 x14_v2_t0 obj 0.986507787812724
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.5481168179764007
 x15_v3_t0 obj 0.03712084249304451
 x15_v3_t0 one_v3 1.0
 x15_v3_t0 teammax_t0 1.0
 x15_v3_t0 teammin_t0 -1.0
 x15_v3_t0 slots_t0 -1.0
 x15_v3_t0 window_x15 1.0
 x15_v3_t0 bottleneck_x15 0.10972189172896563
 x16_v3_t0 obj 0.0556276010496095
 x16_v3_t0 one_v3 1.0
 x16_v3_t0 teammax_t0 1.0
 x16_v3_t0 teammin_t0 -1.0
 x16_v3_t0 slots_t0 -1.0
 x16_v3_t0 window_x16 1.0
 x16_v3_t0 bottleneck_x16 0.1340652946728602
 x17_v3_t0 obj 0.04384918743665328
 x17_v3_t0 one_v3 1.0
 x17_v3_t0 teammax_t0 1.0
 x17_v3_t0 teammin_t0 -1.0
 x17_v3_t0 slots_t0 -1.0
 x17_v3_t0 window_x17 1.0
 x17_v3_t0 bottleneck_x17 0.11544296365610163
 x18_v3_t0 obj 0.03731852989158895
 x18_v3_t0 one_v3 1.0
 x18_v3_t0 teammax_t0 1.0
 x18_v3_t0 teammin_t0 -1.0
 x18_v3_t0 slots_t0 -1.0
 x18_v3_t0 window_x18 1.0
 x18_v3_t0 bottleneck_x18 0.12794104317537303
 x19_v3_t0 obj 0.044008182342464085
 x19_v3_t0 one_v3 1.0
 x19_v3_t0 teammax_t0 1.0
 x19_v3_t0 teammin_t0 -1.0
 x19_v3_t0 slots_t0 -1.0
 x19_v3_t0 window_x19 1.0
 x19_v3_t0 bottleneck_x19 0.1843054334705741
 x20_v3_t0 obj 0.057712104581943556
 x20_v3_t0 one_v3 1.0
 x20_v3_t0 teammax_t0 1.0
 x20_v3_t0 teammin_t0 -1.0
 x20_v3_t0 slots_t0 -1.0
 x20_v3_t0 window_x20 1.0
 x20_v3_t0 bottleneck_x20 0.27155992432166093
 x21_v0_t0 obj 0.28759278627467144
 x21_v0_t0 one_v0 1.0
 x21_v0_t0 teammax_t0 1.0
 x21_v0_t0 teammin_t0 -1.0
 x21_v0_t0 slots_t0 -1.0
 x21_v0_t0 window_x21 1.0
 x21_v0_t0 bottleneck_x21 0.16518292333833776
 x22_v0_t0 obj 0.2939274106016483
 x22_v0_t0 one_v0 1.0
 x22_v0_t0 teammax_t0 1.0
 x22_v0_t0 teammin_t0 -1.0
 x22_v0_t0 slots_t0 -1.0
 x22_v0_t0 window_x22 1.0
 x22_v0_t0 bottleneck_x22 0.16944771042903778
 x23_v0_t0 obj 0.2647931453141012
 x23_v0_t0 one_v0 1.0
 x23_v0_t0 teammax_t0 1.0
 x23_v0_t0 teammin_t0 -1.0
 x23_v0_t0 slots_t0 -1.0
 x23_v0_t0 window_x23 1.0
 x23_v0_t0 bottleneck_x23 0.36253859212391687
 x24_v0_t0 obj 0.26827232789223177
 x24_v0_t0 one_v0 1.0
 x24_v0_t0 teammax_t0 1.0
 x24_v0_t0 teammin_t0 -1.0
 x24_v0_t0 slots_t0 -1.0
 x24_v0_t0 window_x24 1.0
 x24_v0_t0 bottleneck_x24 0.19417599507878158
 x25_v0_t0 obj 0.26529502127114657
 x25_v0_t0 one_v0 1.0
 x25_v0_t0 teammax_t0 1.0
 x25_v0_t0 teammin_t0 -1.0
 x25_v0_t0 slots_t0 -1.0
 x25_v0_t0 window_x25 1.0
 x25_v0_t0 bottleneck_x25 0.36770985785950694
 x26_v1_t0 obj 0.6021307773782325
 x26_v1_t0 one_v1 1.0
 x26_v1_t0 teammax_t0 1.0
 x26_v1_t0 teammin_t0 -1.0
 x26_v1_t0 slots_t0 -1.0
 x26_v1_t0 window_x26 1.0
 x26_v1_t0 bottleneck_x26 0.70470356602305
 x27_v1_t0 obj 0.6028156657136062
 x27_v1_t0 one_v1 1.0
 x27_v1_t0 teammax_t0 1.0
 x27_v1_t0 teammin_t0 -1.0
 x27_v1_t0 slots_t0 -1.0
 x27_v1_t0 window_x27 1.0
 x27_v1_t0 bottleneck_x27 0.7115636065284882
 x28_v1_t0 obj 0.8657473337019161
 x28_v1_t0 one_v1 1.0
 x28_v1_t0 teammax_t0 1.0
 x28_v1_t0 teammin_t0 -1.0
 x28_v1_t0 slots_t0 -1.0
 x28_v1_t0 window_x28 1.0
 x28_v1_t0 bottleneck_x28 0.598089909978972
 x29_v1_t0 obj 0.7348958973639785
 x29_v1_t0 one_v1 1.0
 x29_v1_t0 teammax_t0 1.0
 x29_v1_t0 teammin_t0 -1.0
 x29_v1_t0 slots_t0 -1.0
 x29_v1_t0 window_x29 1.0
 x29_v1_t0 bottleneck_x29 0.7298515952498579
 x30_v1_t0 obj 0.7353513126779309
 x30_v1_t0 one_v1 1.0
 x30_v1_t0 teammax_t0 1.0
 x30_v1_t0 teammin_t0 -1.0
 x30_v1_t0 slots_t0 -1.0
 x30_v1_t0 window_x30 1.0
 x30_v1_t0 bottleneck_x30 0.7340596216110696
 x31_v2_t0 obj 0.322979256099757
 x31_v2_t0 one_v2 1.0
 x31_v2_t0 teammax_t0 1.0
 x31_v2_t0 teammin_t0 -1.0
 x31_v2_t0 slots_t0 -1.0
 x31_v2_t0 window_x31 1.0
 x31_v2_t0 bottleneck_x31 0.9939922059836527
 x32_v2_t0 obj 0.3234852123491361
 x32_v2_t0 one_v2 1.0
 x32_v2_t0 teammax_t0 1.0
 x32_v2_t0 teammin_t0 -1.0
 x32_v2_t0 slots_t0 -1.0
 x32_v2_t0 window_x32 1.0
 x32_v2_t0 bottleneck_x32 1.0
 x33_v2_t0 obj 0.322979256099757
 x33_v2_t0 one_v2 1.0
 x33_v2_t0 teammax_t0 1.0
 x33_v2_t0 teammin_t0 -1.0
 x33_v2_t0 slots_t0 -1.0
 x33_v2_t0 window_x33 1.0
 x33_v2_t0 bottleneck_x33 0.9939922059836527
 x34_v2_t0 obj 0.32343632030011193
 x34_v2_t0 one_v2 1.0
 x34_v2_t0 teammax_t0 1.0
 x34_v2_t0 teammin_t0 -1.0
 x34_v2_t0 slots_t0 -1.0
 x34_v2_t0 window_x34 1.0
 x34_v2_t0 bottleneck_x34 0.9966436641683145
 x35_v2_t0 obj 0.9803758368076761
 x35_v2_t0 one_v2 1.0
 x35_v2_t0 teammax_t0 1.0
 x35_v2_t0 teammin_t0 -1.0
 x35_v2_t0 slots_t0 -1.0
 x35_v2_t0 window_x35 1.0
 x35_v2_t0 bottleneck_x35 0.6544717002555931
 x36_v3_t0 obj 0.038225338477338736
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x36_v3_t0 bottleneck_x36 0.1085936178838775
 x37_v3_t0 obj 0.03702530547295446
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x37_v3_t0 bottleneck_x37 0.11359615225458917
 x38_v3_t0 obj 0.0380111602262993
 x38_v3_t0 one_v3 1.0
 x38_v3_t0 teammax_t0 1.0
 x38_v3_t0 teammin_t0 -1.0
 x38_v3_t0 slots_t0 -1.0
 x38_v3_t0 window_x38 1.0
 x38_v3_t0 bottleneck_x38 0.13118020493087842
 x39_v3_t0 obj 0.038489872677634915
 x39_v3_t0 one_v3 1.0
 x39_v3_t0 teammax_t0 1.0
 x39_v3_t0 teammin_t0 -1.0
 x39_v3_t0 slots_t0 -1.0
 x39_v3_t0 window_x39 1.0
 x39_v3_t0 bottleneck_x39 0.13616227801760541
 x40_v3_t0 obj 0.042139030574480256
 x40_v3_t0 one_v3 1.0
 x40_v3_t0 teammax_t0 1.0
 x40_v3_t0 teammin_t0 -1.0
 x40_v3_t0 slots_t0 -1.0
 x40_v3_t0 window_x40 1.0
 x40_v3_t0 bottleneck_x40 0.11359615225458917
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
