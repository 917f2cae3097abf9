NAME cluttered-14-minmax-arrival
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.39029050313292196
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.6545756856636233
 x1_v0_t0 obj 0.42260075215263565
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.6372458537760106
 x2_v0_t0 obj 0.4606810401831321
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.705759929815065
 x3_v0_t0 obj 0.4158977936247521
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.6803958844087182
 x4_v0_t0 obj 0.39867375285771367
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.6632423061701831
 x5_v0_t0 obj 0.41353639478264587
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.6796812464083876
 x6_v0_t0 obj 0.4824558652312756
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.7388314795683141
 x7_v1_t0 obj 0.27331275497832475
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.38783729479399837
 x8_v1_t0 obj 0.33576630624999415
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.35730607061839065
 x9_v1_t0 obj 0.31841993891342807
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.3773999205668892
 x10_v1_t0 obj 0.48017201548569266
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.38330035678483987
 x11_v1_t0 obj 0.2891329296947524
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.4617018711107619
 x12_v1_t0 obj 0.2704372542920932
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.42585026119574276
 x13_v1_t0 obj 0.26722713498552375
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.40515965270781434
 x14_v0_t1 obj 0.23198635105976576
 x14_v0_t1 one_v0 1.0
 x14_v0_t1 teammax_t1 1.0
 x14_v0_t1 teammin_t1 -1.0
 x14_v0_t1 slots_t1 -1.0
 x14_v0_t1 window_x14 1.0
 x14_v0_t1 bottleneck_x14 0.7960300255132772
 x15_v0_t1 obj 0.24759594048881853
 x15_v0_t1 one_v0 1.0
 x15_v0_t1 teammax_t1 1.0
 x15_v0_t1 teammin_t1 -1.0
 x15_v0_t1 slots_t1 -1.0
 x15_v0_t1 window_x15 1.0
 x15_v0_t1 bottleneck_x15 0.7748628631312842
 x16_v0_t1 obj 0.29518983704310464
 x16_v0_t1 one_v0 1.0
 x16_v0_t1 teammax_t1 1.0
 x16_v0_t1 teammin_t1 -1.0
 x16_v0_t1 slots_t1 -1.0
 x16_v0_t1 window_x16 1.0
 x16_v0_t1 bottleneck_x16 0.8089425623128798
 x17_v0_t1 obj 0.25598632205665817
 x17_v0_t1 one_v0 1.0
 x17_v0_t1 teammax_t1 1.0
 x17_v0_t1 teammin_t1 -1.0
 x17_v0_t1 slots_t1 -1.0
 x17_v0_t1 window_x17 1.0
 x17_v0_t1 bottleneck_x17 0.7972622301955545
 x18_v0_t1 obj 0.23285993804503072
 x18_v0_t1 one_v0 1.0
 x18_v0_t1 teammax_t1 1.0
 x18_v0_t1 teammin_t1 -1.0
 x18_v0_t1 slots_t1 -1.0
 x18_v0_t1 window_x18 1.0
 x18_v0_t1 bottleneck_x18 0.8282148104254312
 x19_v0_t1 obj 0.24629696406968754
 x19_v0_t1 one_v0 1.0
 x19_v0_t1 teammax_t1 1.0
 x19_v0_t1 teammin_t1 -1.0
 x19_v0_t1 slots_t1 -1.0
 x19_v0_t1 window_x19 1.0
 x19_v0_t1 bottleneck_x19 0.8578378461020761
 x20_v0_t1 obj 0.35817919952081023
 x20_v0_t1 one_v0 1.0
 x20_v0_t1 teammax_t1 1.0
 x20_v0_t1 teammin_t1 -1.0
 x20_v0_t1 slots_t1 -1.0
 x20_v0_t1 window_x20 1.0
 x20_v0_t1 bottleneck_x20 0.9616730690633801
 x21_v0_t1 obj 0.38687993586859115
 x21_v0_t1 one_v0 1.0
 x21_v0_t1 teammax_t1 1.0
 x21_v0_t1 teammin_t1 -1.0
 x21_v0_t1 slots_t1 -1.0
 x21_v0_t1 window_x21 1.0
 x21_v0_t1 bottleneck_x21 0.827154647557752
 x22_v1_t1 obj 0.1705951139252915
 x22_v1_t1 one_v1 1.0
 x22_v1_t1 teammax_t1 1.0
 x22_v1_t1 teammin_t1 -1.0
 x22_v1_t1 slots_t1 -1.0
 x22_v1_t1 window_x22 1.0
 x22_v1_t1 bottleneck_x22 0.49949334279362373
 x23_v1_t1 obj 0.21564666781465236
 x23_v1_t1 one_v1 1.0
 x23_v1_t1 teammax_t1 1.0
 x23_v1_t1 teammin_t1 -1.0
 x23_v1_t1 slots_t1 -1.0
 x23_v1_t1 window_x23 1.0
 x23_v1_t1 bottleneck_x23 0.49983023181248826
 x24_v1_t1 obj 0.3722142572876581
 x24_v1_t1 one_v1 1.0
 x24_v1_t1 teammax_t1 1.0
 x24_v1_t1 teammin_t1 -1.0
 x24_v1_t1 slots_t1 -1.0
 x24_v1_t1 window_x24 1.0
 x24_v1_t1 bottleneck_x24 0.5137483993864371
 x25_v1_t1 obj 0.18637279408081808
 x25_v1_t1 one_v1 1.0
 x25_v1_t1 teammax_t1 1.0
 x25_v1_t1 teammin_t1 -1.0
 x25_v1_t1 slots_t1 -1.0
 x25_v1_t1 window_x25 1.0
 x25_v1_t1 bottleneck_x25 0.5452571709058298
 x26_v1_t1 obj 0.17113347441556284
 x26_v1_t1 one_v1 1.0
 x26_v1_t1 teammax_t1 1.0
 x26_v1_t1 teammin_t1 -1.0
 x26_v1_t1 slots_t1 -1.0
 x26_v1_t1 window_x26 1.0
 x26_v1_t1 bottleneck_x26 0.5221141067031122
 x27_v1_t1 obj 0.16702711445101243
 x27_v1_t1 one_v1 1.0
 x27_v1_t1 teammax_t1 1.0
 x27_v1_t1 teammin_t1 -1.0
 x27_v1_t1 slots_t1 -1.0
 x27_v1_t1 window_x27 1.0
 x27_v1_t1 bottleneck_x27 0.5082905127353947
 x28_v0_t0 obj 0.36161221566482854
 x28_v0_t0 one_v0 1.0
 x28_v0_t0 teammax_t0 1.0
 x28_v0_t0 teammin_t0 -1.0
 x28_v0_t0 slots_t0 -1.0
 x28_v0_t0 window_x28 1.0
 x28_v0_t0 bottleneck_x28 0.7193903184099022
 x29_v0_t0 obj 0.3617967717044607
 x29_v0_t0 one_v0 1.0
 x29_v0_t0 teammax_t0 1.0
 x29_v0_t0 teammin_t0 -1.0
 x29_v0_t0 slots_t0 -1.0
 x29_v0_t0 window_x29 1.0
 x29_v0_t0 bottleneck_x29 0.7190459352672717
 x30_v0_t0 obj 0.3555597230908406
 x30_v0_t0 one_v0 1.0
 x30_v0_t0 teammax_t0 1.0
 x30_v0_t0 teammin_t0 -1.0
 x30_v0_t0 slots_t0 -1.0
 x30_v0_t0 window_x30 1.0
 x30_v0_t0 bottleneck_x30 0.739673859164039
 x31_v0_t0 obj 0.36068613324467547
 x31_v0_t0 one_v0 1.0
 x31_v0_t0 teammax_t0 1.0
 x31_v0_t0 teammin_t0 -1.0
 x31_v0_t0 slots_t0 -1.0
 x31_v0_t0 window_x31 1.0
 x31_v0_t0 bottleneck_x31 0.7395086130980563
 x32_v0_t0 obj 0.35574427913047285
 x32_v0_t0 one_v0 1.0
 x32_v0_t0 teammax_t0 1.0
 x32_v0_t0 teammin_t0 -1.0
 x32_v0_t0 slots_t0 -1.0
 x32_v0_t0 window_x32 1.0
 x32_v0_t0 bottleneck_x32 0.7393294760214085
 x33_v1_t0 obj 1.0
 x33_v1_t0 one_v1 1.0
 x33_v1_t0 teammax_t0 1.0
 x33_v1_t0 teammin_t0 -1.0
 x33_v1_t0 slots_t0 -1.0
 x33_v1_t0 window_x33 1.0
 x33_v1_t0 bottleneck_x33 0.33666221072663327
 x34_v1_t0 obj 0.25519670891599405
 x34_v1_t0 one_v1 1.0
 x34_v1_t0 teammax_t0 1.0
 x34_v1_t0 teammin_t0 -1.0
 x34_v1_t0 slots_t0 -1.0
 x34_v1_t0 window_x34 1.0
 x34_v1_t0 bottleneck_x34 0.455544957748231
 x35_v1_t0 obj 0.2512220023753319
 x35_v1_t0 one_v1 1.0
 x35_v1_t0 teammax_t0 1.0
 x35_v1_t0 teammin_t0 -1.0
 x35_v1_t0 slots_t0 -1.0
 x35_v1_t0 window_x35 1.0
 x35_v1_t0 bottleneck_x35 0.4578954832742873
 x36_v1_t0 obj 0.2514999769246961
 x36_v1_t0 one_v1 1.0
 x36_v1_t0 teammax_t0 1.0
 x36_v1_t0 teammin_t0 -1.0
 x36_v1_t0 slots_t0 -1.0
 x36_v1_t0 window_x36 1.0
 x36_v1_t0 bottleneck_x36 0.467637068582428
 x37_v1_t0 obj 0.2475252703840339
 x37_v1_t0 one_v1 1.0
 x37_v1_t0 teammax_t0 1.0
 x37_v1_t0 teammin_t0 -1.0
 x37_v1_t0 slots_t0 -1.0
 x37_v1_t0 window_x37 1.0
 x37_v1_t0 bottleneck_x37 0.46998759410848434
 x38_v0_t1 obj 0.25322637706959944
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x38_v0_t1 bottleneck_x38 0.9313107464393026
 x39_v0_t1 obj 0.2517815114334219
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x39_v0_t1 bottleneck_x39 0.9313086436483721
 x40_v0_t1 obj 0.2523002946494465
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.9514290411274565
 x41_v0_t1 obj 0.26996677689550325
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 1.0
 x42_v0_t1 obj 0.49870567270272464
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.9313107464393026
 x43_v1_t1 obj 0.1889969751632194
 x43_v1_t1 one_v1 1.0
 x43_v1_t1 teammax_t1 1.0
 x43_v1_t1 teammin_t1 -1.0
 x43_v1_t1 slots_t1 -1.0
 x43_v1_t1 window_x43 1.0
 x43_v1_t1 bottleneck_x43 0.5818821359965275
 x44_v1_t1 obj 0.1850222686225572
 x44_v1_t1 one_v1 1.0
 x44_v1_t1 teammax_t1 1.0
 x44_v1_t1 teammin_t1 -1.0
 x44_v1_t1 slots_t1 -1.0
 x44_v1_t1 window_x44 1.0
 x44_v1_t1 bottleneck_x44 0.5842326615225838
 x45_v1_t1 obj 0.18591761134622722
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x45_v1_t1 bottleneck_x45 0.6062816026272795
 x46_v1_t1 obj 0.3197852634571559
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x46_v1_t1 bottleneck_x46 0.6863284444608023
 x47_v1_t1 obj 0.33893043716668514
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x47_v1_t1 bottleneck_x47 0.5818821359965275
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
