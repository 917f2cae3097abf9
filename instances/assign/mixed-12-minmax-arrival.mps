NAME mixed-12-minmax-arrival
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
 x0_v0_t0 obj 0.10896705132572229
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.4684360539236088
 x1_v0_t0 obj 0.10990238173272694
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5000072791529796
 x2_v0_t0 obj 0.10945477289007365
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.4744273856091203
 x3_v0_t0 obj 0.10998526489675027
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.4860839504721203
 x4_v0_t0 obj 0.11136680876890691
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.5349681836205176
 x5_v1_t0 obj 0.10571736529791247
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x5_v1_t0 bottleneck_x5 0.5011109653369445
 x6_v1_t0 obj 0.10567895286727319
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.49870060852185666
 x7_v1_t0 obj 0.1057469931315799
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.5009623490949627
 x8_v1_t0 obj 0.10636610433523684
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.5013194948817711
 x9_v1_t0 obj 0.21850801870936704
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.7027562375688202
 x10_v1_t0 obj 0.10572536986775173
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5009011647455969
 x11_v1_t0 obj 0.1063614357429437
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.5012221646343655
 x12_v0_t1 obj 0.09125182354224758
 x12_v0_t1 one_v0 1.0
 x12_v0_t1 teammax_t1 1.0
 x12_v0_t1 teammin_t1 -1.0
 x12_v0_t1 slots_t1 -1.0
 x12_v0_t1 window_x12 1.0
 x12_v0_t1 bottleneck_x12 0.8028067314246621
 x13_v0_t1 obj 0.19135574771751737
 x13_v0_t1 one_v0 1.0
 x13_v0_t1 teammax_t1 1.0
 x13_v0_t1 teammin_t1 -1.0
 x13_v0_t1 slots_t1 -1.0
 x13_v0_t1 window_x13 1.0
 x13_v0_t1 bottleneck_x13 0.6398718295851599
 x14_v0_t1 obj 0.10065613307373204
 x14_v0_t1 one_v0 1.0
 x14_v0_t1 teammax_t1 1.0
 x14_v0_t1 teammin_t1 -1.0
 x14_v0_t1 slots_t1 -1.0
 x14_v0_t1 window_x14 1.0
 x14_v0_t1 bottleneck_x14 0.8310829185224384
 x15_v0_t1 obj 0.10146394373104614
 x15_v0_t1 one_v0 1.0
 x15_v0_t1 teammax_t1 1.0
 x15_v0_t1 teammin_t1 -1.0
 x15_v0_t1 slots_t1 -1.0
 x15_v0_t1 window_x15 1.0
 x15_v0_t1 bottleneck_x15 1.0
 x16_v0_t1 obj 0.08703282215834561
 x16_v0_t1 one_v0 1.0
 x16_v0_t1 teammax_t1 1.0
 x16_v0_t1 teammin_t1 -1.0
 x16_v0_t1 slots_t1 -1.0
 x16_v0_t1 window_x16 1.0
 x16_v0_t1 bottleneck_x16 0.8765513789504322
 x17_v0_t1 obj 0.08781949864542332
 x17_v0_t1 one_v0 1.0
 x17_v0_t1 teammax_t1 1.0
 x17_v0_t1 teammin_t1 -1.0
 x17_v0_t1 slots_t1 -1.0
 x17_v0_t1 window_x17 1.0
 x17_v0_t1 bottleneck_x17 0.8392413774956977
 x18_v0_t1 obj 0.08900455055057352
 x18_v0_t1 one_v0 1.0
 x18_v0_t1 teammax_t1 1.0
 x18_v0_t1 teammin_t1 -1.0
 x18_v0_t1 slots_t1 -1.0
 x18_v0_t1 window_x18 1.0
 x18_v0_t1 bottleneck_x18 0.8161667439201306
 x19_v0_t1 obj 0.09636904344212992
 x19_v0_t1 one_v0 1.0
 x19_v0_t1 teammax_t1 1.0
 x19_v0_t1 teammin_t1 -1.0
 x19_v0_t1 slots_t1 -1.0
 x19_v0_t1 window_x19 1.0
 x19_v0_t1 bottleneck_x19 0.8098293413835682
 x20_v1_t1 obj 0.5231358223178337
 x20_v1_t1 one_v1 1.0
 x20_v1_t1 teammax_t1 1.0
 x20_v1_t1 teammin_t1 -1.0
 x20_v1_t1 slots_t1 -1.0
 x20_v1_t1 window_x20 1.0
 x20_v1_t1 bottleneck_x20 0.7440863608721217
 x21_v1_t1 obj 0.5118590855296343
 x21_v1_t1 one_v1 1.0
 x21_v1_t1 teammax_t1 1.0
 x21_v1_t1 teammin_t1 -1.0
 x21_v1_t1 slots_t1 -1.0
 x21_v1_t1 window_x21 1.0
 x21_v1_t1 bottleneck_x21 0.7264164079904889
 x22_v1_t1 obj 0.5596848540070037
 x22_v1_t1 one_v1 1.0
 x22_v1_t1 teammax_t1 1.0
 x22_v1_t1 teammin_t1 -1.0
 x22_v1_t1 slots_t1 -1.0
 x22_v1_t1 window_x22 1.0
 x22_v1_t1 bottleneck_x22 0.742629262872558
 x23_v1_t1 obj 0.5498090979528046
 x23_v1_t1 one_v1 1.0
 x23_v1_t1 teammax_t1 1.0
 x23_v1_t1 teammin_t1 -1.0
 x23_v1_t1 slots_t1 -1.0
 x23_v1_t1 window_x23 1.0
 x23_v1_t1 bottleneck_x23 0.7430093006960466
 x24_v1_t1 obj 0.5175071437228206
 x24_v1_t1 one_v1 1.0
 x24_v1_t1 teammax_t1 1.0
 x24_v1_t1 teammin_t1 -1.0
 x24_v1_t1 slots_t1 -1.0
 x24_v1_t1 window_x24 1.0
 x24_v1_t1 bottleneck_x24 0.7443230255264354
 x25_v1_t1 obj 1.0
 x25_v1_t1 one_v1 1.0
 x25_v1_t1 teammax_t1 1.0
 x25_v1_t1 teammin_t1 -1.0
 x25_v1_t1 slots_t1 -1.0
 x25_v1_t1 window_x25 1.0
 x25_v1_t1 bottleneck_x25 0.6739027765495657
 x26_v1_t1 obj 0.5133247517668843
 x26_v1_t1 one_v1 1.0
 x26_v1_t1 teammax_t1 1.0
 x26_v1_t1 teammin_t1 -1.0
 x26_v1_t1 slots_t1 -1.0
 x26_v1_t1 window_x26 1.0
 x26_v1_t1 bottleneck_x26 0.7445025908043802
 x27_v1_t1 obj 0.5202266156555414
 x27_v1_t1 one_v1 1.0
 x27_v1_t1 teammax_t1 1.0
 x27_v1_t1 teammin_t1 -1.0
 x27_v1_t1 slots_t1 -1.0
 x27_v1_t1 window_x27 1.0
 x27_v1_t1 bottleneck_x27 0.7442081580090368
 x28_v0_t0 obj 0.12387033542751659
 x28_v0_t0 one_v0 1.0
 x28_v0_t0 teammax_t0 1.0
 x28_v0_t0 teammin_t0 -1.0
 x28_v0_t0 slots_t0 -1.0
 x28_v0_t0 window_x28 1.0
 x28_v0_t0 bottleneck_x28 0.3603202767281105
 x29_v0_t0 obj 0.12387033542751662
 x29_v0_t0 one_v0 1.0
 x29_v0_t0 teammax_t0 1.0
 x29_v0_t0 teammin_t0 -1.0
 x29_v0_t0 slots_t0 -1.0
 x29_v0_t0 window_x29 1.0
 x29_v0_t0 bottleneck_x29 0.3603202767281105
 x30_v0_t0 obj 0.1239020499017699
 x30_v0_t0 one_v0 1.0
 x30_v0_t0 teammax_t0 1.0
 x30_v0_t0 teammin_t0 -1.0
 x30_v0_t0 slots_t0 -1.0
 x30_v0_t0 window_x30 1.0
 x30_v0_t0 bottleneck_x30 0.3632668559571638
 x31_v0_t0 obj 0.12390204990176992
 x31_v0_t0 one_v0 1.0
 x31_v0_t0 teammax_t0 1.0
 x31_v0_t0 teammin_t0 -1.0
 x31_v0_t0 slots_t0 -1.0
 x31_v0_t0 window_x31 1.0
 x31_v0_t0 bottleneck_x31 0.3632668559571638
 x32_v0_t0 obj 0.12540561590922125
 x32_v0_t0 one_v0 1.0
 x32_v0_t0 teammax_t0 1.0
 x32_v0_t0 teammin_t0 -1.0
 x32_v0_t0 slots_t0 -1.0
 x32_v0_t0 window_x32 1.0
 x32_v0_t0 bottleneck_x32 0.3637856572830286
 x33_v1_t0 obj 0.1421691250127253
 x33_v1_t0 one_v1 1.0
 x33_v1_t0 teammax_t0 1.0
 x33_v1_t0 teammin_t0 -1.0
 x33_v1_t0 slots_t0 -1.0
 x33_v1_t0 window_x33 1.0
 x33_v1_t0 bottleneck_x33 0.49192217969566326
 x34_v1_t0 obj 0.1421691250127253
 x34_v1_t0 one_v1 1.0
 x34_v1_t0 teammax_t0 1.0
 x34_v1_t0 teammin_t0 -1.0
 x34_v1_t0 slots_t0 -1.0
 x34_v1_t0 window_x34 1.0
 x34_v1_t0 bottleneck_x34 0.49192217969566326
 x35_v1_t0 obj 0.1421691250127253
 x35_v1_t0 one_v1 1.0
 x35_v1_t0 teammax_t0 1.0
 x35_v1_t0 teammin_t0 -1.0
 x35_v1_t0 slots_t0 -1.0
 x35_v1_t0 window_x35 1.0
 x35_v1_t0 bottleneck_x35 0.49192217969566326
 x36_v1_t0 obj 0.1421691250127253
 x36_v1_t0 one_v1 1.0
 x36_v1_t0 teammax_t0 1.0
 x36_v1_t0 teammin_t0 -1.0
 x36_v1_t0 slots_t0 -1.0
 x36_v1_t0 window_x36 1.0
 x36_v1_t0 bottleneck_x36 0.49192217969566326
 x37_v1_t0 obj 0.16549273855283483
 x37_v1_t0 one_v1 1.0
 x37_v1_t0 teammax_t0 1.0
 x37_v1_t0 teammin_t0 -1.0
 x37_v1_t0 slots_t0 -1.0
 x37_v1_t0 window_x37 1.0
 x37_v1_t0 bottleneck_x37 0.493764172211159
 x38_v0_t1 obj 0.21466975586871795
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x38_v0_t1 bottleneck_x38 0.5986865838704761
 x39_v0_t1 obj 0.21422201741777663
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x39_v0_t1 bottleneck_x39 0.615913599081298
 x40_v0_t1 obj 0.21422201741777663
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.615913599081298
 x41_v0_t1 obj 0.21466975586871795
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.5986865838704761
 x42_v0_t1 obj 0.29227052394157327
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.574228406799449
 x43_v1_t1 obj 0.24341726274374076
 x43_v1_t1 one_v1 1.0
 x43_v1_t1 teammax_t1 1.0
 x43_v1_t1 teammin_t1 -1.0
 x43_v1_t1 slots_t1 -1.0
 x43_v1_t1 window_x43 1.0
 x43_v1_t1 bottleneck_x43 0.6950234073232454
 x44_v1_t1 obj 0.24341726274374076
 x44_v1_t1 one_v1 1.0
 x44_v1_t1 teammax_t1 1.0
 x44_v1_t1 teammin_t1 -1.0
 x44_v1_t1 slots_t1 -1.0
 x44_v1_t1 window_x44 1.0
 x44_v1_t1 bottleneck_x44 0.6950234073232454
 x45_v1_t1 obj 0.24341726274374076
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x45_v1_t1 bottleneck_x45 0.6950234073232454
 x46_v1_t1 obj 0.296252036133284
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x46_v1_t1 bottleneck_x46 0.7003315884215466
 x47_v1_t1 obj 0.24341726274374076
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x47_v1_t1 bottleneck_x47 0.6950234073232454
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
 tot_t1_0 window_x12 -1.0
 tot_t1_0 window_x13 -1.0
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
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v0_t1
 BV bnd x13_v0_t1
 BV bnd x14_v0_t1
 BV bnd x15_v0_t1
 BV bnd x16_v0_t1
 BV bnd x17_v0_t1
 BV bnd x18_v0_t1
 BV bnd x19_v0_t1
 BV bnd x20_v1_t1
 BV bnd x21_v1_t1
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
