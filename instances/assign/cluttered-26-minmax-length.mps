NAME cluttered-26-minmax-length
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
 L bottleneck_x48
 L bottleneck_x49
 L bottleneck_x50
 L bottleneck_x51
 L bottleneck_x52
 L bottleneck_x53
 L bottleneck_x54
 L bottleneck_x55
 L bottleneck_x56
 L bottleneck_x57
 L bottleneck_x58
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.27847533538552804
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.6014809130819437
 x1_v0_t0 obj 0.3433232095827514
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5982577372771047
 x2_v0_t0 obj 0.3416461118110435
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5988655977498527
 x3_v0_t0 obj 0.3503374045911207
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5981925787917123
 x4_v0_t0 obj 0.34798381440334
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.5982208217367466
 x5_v0_t0 obj 0.27596575881944646
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.6021491951363097
 x6_v0_t0 obj 0.2803207556484344
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.6013961703362274
 x7_v0_t0 obj 0.29370843419042625
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.6005446135652347
 x8_v0_t0 obj 0.29041939900157837
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.600604510103822
 x9_v0_t0 obj 1.0
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x9_v0_t0 bottleneck_x9 0.6834077115130303
 x10_v0_t0 obj 0.2377337679704929
 x10_v0_t0 one_v0 1.0
 x10_v0_t0 teammax_t0 1.0
 x10_v0_t0 teammin_t0 -1.0
 x10_v0_t0 slots_t0 -1.0
 x10_v0_t0 window_x10 1.0
 x10_v0_t0 bottleneck_x10 0.774142768305861
 x11_v1_t0 obj 0.26328337007515806
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.7982095219943176
 x12_v1_t0 obj 0.30030327546177554
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.7507128520723076
 x13_v1_t0 obj 0.29058291694534305
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.8649164054161333
 x14_v1_t0 obj 0.2702342398856847
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.8067359260262228
 x15_v1_t0 obj 0.26631038625484416
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.7978012693504427
 x16_v1_t0 obj 0.2620091248089651
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.8113614292336744
 x17_v1_t0 obj 0.26133286274715706
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.8256857307200512
 x18_v1_t0 obj 0.2613674688735784
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x18_v1_t0 bottleneck_x18 0.8456644707268518
 x19_v1_t0 obj 0.261804377979195
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x19_v1_t0 bottleneck_x19 0.8788633095414758
 x20_v0_t1 obj 0.3541737292014996
 x20_v0_t1 one_v0 1.0
 x20_v0_t1 teammax_t1 1.0
 x20_v0_t1 teammin_t1 -1.0
 x20_v0_t1 slots_t1 -1.0
 x20_v0_t1 window_x20 1.0
 x20_v0_t1 bottleneck_x20 0.5237757668102828
 x21_v0_t1 obj 0.3541737292014996
 x21_v0_t1 one_v0 1.0
 x21_v0_t1 teammax_t1 1.0
 x21_v0_t1 teammin_t1 -1.0
 x21_v0_t1 slots_t1 -1.0
 x21_v0_t1 window_x21 1.0
 x21_v0_t1 bottleneck_x21 0.5237757668102828
 x22_v0_t1 obj 0.3541737292014996
 x22_v0_t1 one_v0 1.0
 x22_v0_t1 teammax_t1 1.0
 x22_v0_t1 teammin_t1 -1.0
 x22_v0_t1 slots_t1 -1.0
 x22_v0_t1 window_x22 1.0
 x22_v0_t1 bottleneck_x22 0.5237757668102828
 x23_v0_t1 obj 0.3541737292014996
 x23_v0_t1 one_v0 1.0
 x23_v0_t1 teammax_t1 1.0
 x23_v0_t1 teammin_t1 -1.0
 x23_v0_t1 slots_t1 -1.0
 x23_v0_t1 window_x23 1.0
 x23_v0_t1 bottleneck_x23 0.5237757668102828
 x24_v0_t1 obj 0.3541737292014996
 x24_v0_t1 one_v0 1.0
 x24_v0_t1 teammax_t1 1.0
 x24_v0_t1 teammin_t1 -1.0
 x24_v0_t1 slots_t1 -1.0
 x24_v0_t1 window_x24 1.0
 x24_v0_t1 bottleneck_x24 0.5237757668102828
 x25_v0_t1 obj 0.3541737292014996
 x25_v0_t1 one_v0 1.0
 x25_v0_t1 teammax_t1 1.0
 x25_v0_t1 teammin_t1 -1.0
 x25_v0_t1 slots_t1 -1.0
 x25_v0_t1 window_x25 1.0
 x25_v0_t1 bottleneck_x25 0.5237757668102828
 x26_v0_t1 obj 0.3541737292014996
 x26_v0_t1 one_v0 1.0
 x26_v0_t1 teammax_t1 1.0
 x26_v0_t1 teammin_t1 -1.0
 x26_v0_t1 slots_t1 -1.0
 x26_v0_t1 window_x26 1.0
 x26_v0_t1 bottleneck_x26 0.5237757668102828
 x27_v0_t1 obj 0.3541737292014996
 x27_v0_t1 one_v0 1.0
 x27_v0_t1 teammax_t1 1.0
 x27_v0_t1 teammin_t1 -1.0
 x27_v0_t1 slots_t1 -1.0
 x27_v0_t1 window_x27 1.0
 x27_v0_t1 bottleneck_x27 0.5237757668102828
 x28_v0_t1 obj 0.3541737292014996
 x28_v0_t1 one_v0 1.0
 x28_v0_t1 teammax_t1 1.0
 x28_v0_t1 teammin_t1 -1.0
 x28_v0_t1 slots_t1 -1.0
 x28_v0_t1 window_x28 1.0
 x28_v0_t1 bottleneck_x28 0.5237757668102828
 x29_v0_t1 obj 0.3541737292014996
 x29_v0_t1 one_v0 1.0
 x29_v0_t1 teammax_t1 1.0
 x29_v0_t1 teammin_t1 -1.0
 x29_v0_t1 slots_t1 -1.0
 x29_v0_t1 window_x29 1.0
 x29_v0_t1 bottleneck_x29 0.5237757668102828
 x30_v1_t1 obj 0.24462537800105633
 x30_v1_t1 one_v1 1.0
 x30_v1_t1 teammax_t1 1.0
 x30_v1_t1 teammin_t1 -1.0
 x30_v1_t1 slots_t1 -1.0
 x30_v1_t1 window_x30 1.0
 x30_v1_t1 bottleneck_x30 0.730163916532152
 x31_v1_t1 obj 0.2743386719765552
 x31_v1_t1 one_v1 1.0
 x31_v1_t1 teammax_t1 1.0
 x31_v1_t1 teammin_t1 -1.0
 x31_v1_t1 slots_t1 -1.0
 x31_v1_t1 window_x31 1.0
 x31_v1_t1 bottleneck_x31 0.6891182141928601
 x32_v1_t1 obj 0.2707755548157557
 x32_v1_t1 one_v1 1.0
 x32_v1_t1 teammax_t1 1.0
 x32_v1_t1 teammin_t1 -1.0
 x32_v1_t1 slots_t1 -1.0
 x32_v1_t1 window_x32 1.0
 x32_v1_t1 bottleneck_x32 0.8002932056353912
 x33_v1_t1 obj 0.252059984770052
 x33_v1_t1 one_v1 1.0
 x33_v1_t1 teammax_t1 1.0
 x33_v1_t1 teammin_t1 -1.0
 x33_v1_t1 slots_t1 -1.0
 x33_v1_t1 window_x33 1.0
 x33_v1_t1 bottleneck_x33 0.7382777499370482
 x34_v1_t1 obj 0.24749488789776916
 x34_v1_t1 one_v1 1.0
 x34_v1_t1 teammax_t1 1.0
 x34_v1_t1 teammin_t1 -1.0
 x34_v1_t1 slots_t1 -1.0
 x34_v1_t1 window_x34 1.0
 x34_v1_t1 bottleneck_x34 0.7293352040312392
 x35_v1_t1 obj 0.24313022679655813
 x35_v1_t1 one_v1 1.0
 x35_v1_t1 teammax_t1 1.0
 x35_v1_t1 teammin_t1 -1.0
 x35_v1_t1 slots_t1 -1.0
 x35_v1_t1 window_x35 1.0
 x35_v1_t1 bottleneck_x35 0.7431638472212032
 x36_v1_t1 obj 0.24097672911285975
 x36_v1_t1 one_v1 1.0
 x36_v1_t1 teammax_t1 1.0
 x36_v1_t1 teammin_t1 -1.0
 x36_v1_t1 slots_t1 -1.0
 x36_v1_t1 window_x36 1.0
 x36_v1_t1 bottleneck_x36 0.7605145115904957
 x37_v1_t1 obj 0.24084237586253152
 x37_v1_t1 one_v1 1.0
 x37_v1_t1 teammax_t1 1.0
 x37_v1_t1 teammin_t1 -1.0
 x37_v1_t1 slots_t1 -1.0
 x37_v1_t1 window_x37 1.0
 x37_v1_t1 bottleneck_x37 0.7807210858472863
 x38_v1_t1 obj 0.24103960453617976
 x38_v1_t1 one_v1 1.0
 x38_v1_t1 teammax_t1 1.0
 x38_v1_t1 teammin_t1 -1.0
 x38_v1_t1 slots_t1 -1.0
 x38_v1_t1 window_x38 1.0
 x38_v1_t1 bottleneck_x38 0.8146788491757666
 x39_v0_t0 obj 0.20602400282318437
 x39_v0_t0 one_v0 1.0
 x39_v0_t0 teammax_t0 1.0
 x39_v0_t0 teammin_t0 -1.0
 x39_v0_t0 slots_t0 -1.0
 x39_v0_t0 window_x39 1.0
 x39_v0_t0 bottleneck_x39 0.6956432175005498
 x40_v0_t0 obj 0.20602400282318437
 x40_v0_t0 one_v0 1.0
 x40_v0_t0 teammax_t0 1.0
 x40_v0_t0 teammin_t0 -1.0
 x40_v0_t0 slots_t0 -1.0
 x40_v0_t0 window_x40 1.0
 x40_v0_t0 bottleneck_x40 0.6956432175005498
 x41_v0_t0 obj 0.20602400282318437
 x41_v0_t0 one_v0 1.0
 x41_v0_t0 teammax_t0 1.0
 x41_v0_t0 teammin_t0 -1.0
 x41_v0_t0 slots_t0 -1.0
 x41_v0_t0 window_x41 1.0
 x41_v0_t0 bottleneck_x41 0.6956432175005498
 x42_v0_t0 obj 0.21657044121257682
 x42_v0_t0 one_v0 1.0
 x42_v0_t0 teammax_t0 1.0
 x42_v0_t0 teammin_t0 -1.0
 x42_v0_t0 slots_t0 -1.0
 x42_v0_t0 window_x42 1.0
 x42_v0_t0 bottleneck_x42 0.6952413947515192
 x43_v0_t0 obj 0.24398322048317606
 x43_v0_t0 one_v0 1.0
 x43_v0_t0 teammax_t0 1.0
 x43_v0_t0 teammin_t0 -1.0
 x43_v0_t0 slots_t0 -1.0
 x43_v0_t0 window_x43 1.0
 x43_v0_t0 bottleneck_x43 0.7142981476282081
 x44_v1_t0 obj 0.344492870048646
 x44_v1_t0 one_v1 1.0
 x44_v1_t0 teammax_t0 1.0
 x44_v1_t0 teammin_t0 -1.0
 x44_v1_t0 slots_t0 -1.0
 x44_v1_t0 window_x44 1.0
 x44_v1_t0 bottleneck_x44 0.91945646326474
 x45_v1_t0 obj 0.2675026146487045
 x45_v1_t0 one_v1 1.0
 x45_v1_t0 teammax_t0 1.0
 x45_v1_t0 teammin_t0 -1.0
 x45_v1_t0 slots_t0 -1.0
 x45_v1_t0 window_x45 1.0
 x45_v1_t0 bottleneck_x45 1.0
 x46_v1_t0 obj 0.35693051501772505
 x46_v1_t0 one_v1 1.0
 x46_v1_t0 teammax_t0 1.0
 x46_v1_t0 teammin_t0 -1.0
 x46_v1_t0 slots_t0 -1.0
 x46_v1_t0 window_x46 1.0
 x46_v1_t0 bottleneck_x46 0.9213445566375593
 x47_v1_t0 obj 0.3630132068279024
 x47_v1_t0 one_v1 1.0
 x47_v1_t0 teammax_t0 1.0
 x47_v1_t0 teammin_t0 -1.0
 x47_v1_t0 slots_t0 -1.0
 x47_v1_t0 window_x47 1.0
 x47_v1_t0 bottleneck_x47 0.9260674365783346
 x48_v1_t0 obj 0.351294804228481
 x48_v1_t0 one_v1 1.0
 x48_v1_t0 teammax_t0 1.0
 x48_v1_t0 teammin_t0 -1.0
 x48_v1_t0 slots_t0 -1.0
 x48_v1_t0 window_x48 1.0
 x48_v1_t0 bottleneck_x48 0.8954290367515448
 x49_v0_t1 obj 0.3541737292014996
 x49_v0_t1 one_v0 1.0
 x49_v0_t1 teammax_t1 1.0
 x49_v0_t1 teammin_t1 -1.0
 x49_v0_t1 slots_t1 -1.0
 x49_v0_t1 window_x49 1.0
 x49_v0_t1 bottleneck_x49 0.5237757668102828
 x50_v0_t1 obj 0.3541737292014996
 x50_v0_t1 one_v0 1.0
 x50_v0_t1 teammax_t1 1.0
 x50_v0_t1 teammin_t1 -1.0
 x50_v0_t1 slots_t1 -1.0
 x50_v0_t1 window_x50 1.0
 x50_v0_t1 bottleneck_x50 0.5237757668102828
 x51_v0_t1 obj 0.3541737292014996
 x51_v0_t1 one_v0 1.0
 x51_v0_t1 teammax_t1 1.0
 x51_v0_t1 teammin_t1 -1.0
 x51_v0_t1 slots_t1 -1.0
 x51_v0_t1 window_x51 1.0
 x51_v0_t1 bottleneck_x51 0.5237757668102828
 x52_v0_t1 obj 0.3541737292014996
 x52_v0_t1 one_v0 1.0
 x52_v0_t1 teammax_t1 1.0
 x52_v0_t1 teammin_t1 -1.0
 x52_v0_t1 slots_t1 -1.0
 x52_v0_t1 window_x52 1.0
 x52_v0_t1 bottleneck_x52 0.5237757668102828
 x53_v0_t1 obj 0.3541737292014996
 x53_v0_t1 one_v0 1.0
 x53_v0_t1 teammax_t1 1.0
 x53_v0_t1 teammin_t1 -1.0
 x53_v0_t1 slots_t1 -1.0
 x53_v0_t1 window_x53 1.0
 x53_v0_t1 bottleneck_x53 0.5237757668102828
 x54_v1_t1 obj 0.49252964989647763
 x54_v1_t1 one_v1 1.0
 x54_v1_t1 teammax_t1 1.0
 x54_v1_t1 teammin_t1 -1.0
 x54_v1_t1 slots_t1 -1.0
 x54_v1_t1 window_x54 1.0
 x54_v1_t1 bottleneck_x54 0.6665084373451177
 x55_v1_t1 obj 0.34455388950601534
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x55_v1_t1 bottleneck_x55 0.9114513749704164
 x56_v1_t1 obj 0.26756363410607387
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x56_v1_t1 bottleneck_x56 0.9919949117056764
 x57_v1_t1 obj 0.34258419763449927
 x57_v1_t1 one_v1 1.0
 x57_v1_t1 teammax_t1 1.0
 x57_v1_t1 teammin_t1 -1.0
 x57_v1_t1 slots_t1 -1.0
 x57_v1_t1 window_x57 1.0
 x57_v1_t1 bottleneck_x57 0.9895655566677134
 x58_v1_t1 obj 0.37852170954231185
 x58_v1_t1 one_v1 1.0
 x58_v1_t1 teammax_t1 1.0
 x58_v1_t1 teammin_t1 -1.0
 x58_v1_t1 slots_t1 -1.0
 x58_v1_t1 window_x58 1.0
 x58_v1_t1 bottleneck_x58 0.9829864129720914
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
 bottleneck bottleneck_x48 -1.0
 bottleneck bottleneck_x49 -1.0
 bottleneck bottleneck_x50 -1.0
 bottleneck bottleneck_x51 -1.0
 bottleneck bottleneck_x52 -1.0
 bottleneck bottleneck_x53 -1.0
 bottleneck bottleneck_x54 -1.0
 bottleneck bottleneck_x55 -1.0
 bottleneck bottleneck_x56 -1.0
 bottleneck bottleneck_x57 -1.0
 bottleneck bottleneck_x58 -1.0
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
