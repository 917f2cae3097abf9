NAME cluttered-23-minmax-length
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
 L one_v4
 L one_v5
 L one_v6
 L one_v7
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
 L window_x41
 L window_x42
 L window_x43
 L window_x44
 L window_x45
 L window_x46
 L window_x47
 L window_x48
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
 L window_x59
 L window_x60
 L window_x61
 L window_x62
 L window_x63
 L window_x64
 L window_x65
 L window_x66
 L window_x67
 L window_x68
 L window_x69
 L window_x70
 L window_x71
 L window_x72
 L window_x73
 L window_x74
 L window_x75
 L window_x76
 L window_x77
 L window_x78
 L window_x79
 L window_x80
 L window_x81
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
 L bottleneck_x59
 L bottleneck_x60
 L bottleneck_x61
 L bottleneck_x62
 L bottleneck_x63
 L bottleneck_x64
 L bottleneck_x65
 L bottleneck_x66
 L bottleneck_x67
 L bottleneck_x68
 L bottleneck_x69
 L bottleneck_x70
 L bottleneck_x71
 L bottleneck_x72
 L bottleneck_x73
 L bottleneck_x74
 L bottleneck_x75
 L bottleneck_x76
 L bottleneck_x77
 L bottleneck_x78
 L bottleneck_x79
 L bottleneck_x80
 L bottleneck_x81
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.1901177356247828
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.9801777081012075
 x1_v0_t0 obj 0.1965640246765488
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.9379931739118178
 x2_v0_t0 obj 0.20885312353508836
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.9951699177107695
 x3_v0_t0 obj 0.19694801536234227
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.98352109271137
 x4_v0_t0 obj 0.19677516662010433
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 1.0
 x5_v1_t0 obj 0.038948412797637624
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x5_v1_t0 bottleneck_x5 0.5231673014536404
 x6_v1_t0 obj 0.07965219909095848
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.5041552122422742
 x7_v1_t0 obj 0.07944640806224479
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.47332099532502475
 x8_v1_t0 obj 0.06795933759568144
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.546895918697046
 x9_v1_t0 obj 0.044364058787405396
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.5265616631354912
 x10_v1_t0 obj 0.036779420664461104
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5326699996969319
 x11_v1_t0 obj 0.03529353304785552
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.5671723293405092
 x12_v2_t0 obj 0.04608423939475617
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x12_v2_t0 bottleneck_x12 0.6809899335167534
 x13_v2_t0 obj 0.08079480681253333
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x13_v2_t0 bottleneck_x13 0.5355896348426892
 x14_v2_t0 obj 0.09899373865909897
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.579355262750921
 x15_v2_t0 obj 0.08688245745337149
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.5548402768918245
 x16_v2_t0 obj 0.08205148674659385
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.5465262790721739
 x17_v2_t0 obj 0.08472132067021113
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.5555568736391915
 x18_v2_t0 obj 0.042985643800849106
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.6767432397571723
 x19_v2_t0 obj 0.04168654219019402
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.6946018660360038
 x20_v2_t0 obj 0.04105765064522225
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.7361039691780196
 x21_v3_t0 obj 0.1331711672894112
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x21_v3_t0 bottleneck_x21 0.9192048710143723
 x22_v3_t0 obj 0.13398457227338517
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.8813650233039034
 x23_v3_t0 obj 0.19324356706861293
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.940465059265591
 x24_v3_t0 obj 0.14556072334960168
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.9289279466069519
 x25_v3_t0 obj 0.12941460818909423
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.9472786998283789
 x26_v3_t0 obj 0.14858584893851676
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.980810071502178
 x27_v4_t0 obj 0.06218444774614041
 x27_v4_t0 one_v4 1.0
 x27_v4_t0 teammax_t0 1.0
 x27_v4_t0 teammin_t0 -1.0
 x27_v4_t0 slots_t0 -1.0
 x27_v4_t0 window_x27 1.0
 x27_v4_t0 bottleneck_x27 0.5002712245722192
 x28_v4_t0 obj 0.06271112473745945
 x28_v4_t0 one_v4 1.0
 x28_v4_t0 teammax_t0 1.0
 x28_v4_t0 teammin_t0 -1.0
 x28_v4_t0 slots_t0 -1.0
 x28_v4_t0 window_x28 1.0
 x28_v4_t0 bottleneck_x28 0.483440869055184
 x29_v4_t0 obj 0.09156766890080273
 x29_v4_t0 one_v4 1.0
 x29_v4_t0 teammax_t0 1.0
 x29_v4_t0 teammin_t0 -1.0
 x29_v4_t0 slots_t0 -1.0
 x29_v4_t0 window_x29 1.0
 x29_v4_t0 bottleneck_x29 0.557373625525483
 x30_v4_t0 obj 0.06810032486321699
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.5018067686263432
 x31_v4_t0 obj 0.06463424766317764
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.49322328359674616
 x32_v4_t0 obj 0.062439888292326697
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.5189397130962115
 x33_v4_t0 obj 0.06362389687028482
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.545648713561827
 x34_v4_t0 obj 0.03941548603849303
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.7021433737461291
 x35_v4_t0 obj 0.042446886541412536
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.7444271743284319
 x36_v5_t0 obj 0.13693454970157234
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x36_v5_t0 bottleneck_x36 0.9133315533901745
 x37_v5_t0 obj 0.1389627009832947
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x37_v5_t0 bottleneck_x37 0.8747921041253389
 x38_v5_t0 obj 0.16103459554180302
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x38_v5_t0 bottleneck_x38 0.9453569617286529
 x39_v5_t0 obj 0.14466415896492332
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x39_v5_t0 bottleneck_x39 0.9208225887036257
 x40_v5_t0 obj 0.13379256974240222
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.9195302717140317
 x41_v5_t0 obj 0.13367448656461756
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x41_v5_t0 bottleneck_x41 0.9346875268518191
 x42_v6_t0 obj 0.031066254595544268
 x42_v6_t0 one_v6 1.0
 x42_v6_t0 teammax_t0 1.0
 x42_v6_t0 teammin_t0 -1.0
 x42_v6_t0 slots_t0 -1.0
 x42_v6_t0 window_x42 1.0
 x42_v6_t0 bottleneck_x42 0.5321875691218971
 x43_v6_t0 obj 0.04230855537457381
 x43_v6_t0 one_v6 1.0
 x43_v6_t0 teammax_t0 1.0
 x43_v6_t0 teammin_t0 -1.0
 x43_v6_t0 slots_t0 -1.0
 x43_v6_t0 window_x43 1.0
 x43_v6_t0 bottleneck_x43 0.5985155236448296
 x44_v6_t0 obj 0.03408872025974999
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x44_v6_t0 bottleneck_x44 0.5527599480952373
 x45_v6_t0 obj 0.029633557143561414
 x45_v6_t0 one_v6 1.0
 x45_v6_t0 teammax_t0 1.0
 x45_v6_t0 teammin_t0 -1.0
 x45_v6_t0 slots_t0 -1.0
 x45_v6_t0 window_x45 1.0
 x45_v6_t0 bottleneck_x45 0.5304378553233554
 x46_v6_t0 obj 0.029448482790915078
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x46_v6_t0 bottleneck_x46 0.5496793320967028
 x47_v6_t0 obj 0.0661722235625849
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x47_v6_t0 bottleneck_x47 0.569691845888525
 x48_v7_t0 obj 0.13453890401235813
 x48_v7_t0 one_v7 1.0
 x48_v7_t0 teammax_t0 1.0
 x48_v7_t0 teammin_t0 -1.0
 x48_v7_t0 slots_t0 -1.0
 x48_v7_t0 window_x48 1.0
 x48_v7_t0 bottleneck_x48 0.5266284549120118
 x49_v7_t0 obj 0.1413276205888774
 x49_v7_t0 one_v7 1.0
 x49_v7_t0 teammax_t0 1.0
 x49_v7_t0 teammin_t0 -1.0
 x49_v7_t0 slots_t0 -1.0
 x49_v7_t0 window_x49 1.0
 x49_v7_t0 bottleneck_x49 0.4560902093228884
 x50_v7_t0 obj 0.11120397825589444
 x50_v7_t0 one_v7 1.0
 x50_v7_t0 teammax_t0 1.0
 x50_v7_t0 teammin_t0 -1.0
 x50_v7_t0 slots_t0 -1.0
 x50_v7_t0 window_x50 1.0
 x50_v7_t0 bottleneck_x50 0.4572271292711048
 x51_v7_t0 obj 0.06020410631579493
 x51_v7_t0 one_v7 1.0
 x51_v7_t0 teammax_t0 1.0
 x51_v7_t0 teammin_t0 -1.0
 x51_v7_t0 slots_t0 -1.0
 x51_v7_t0 window_x51 1.0
 x51_v7_t0 bottleneck_x51 0.5315705602354794
 x52_v7_t0 obj 0.05791609547513619
 x52_v7_t0 one_v7 1.0
 x52_v7_t0 teammax_t0 1.0
 x52_v7_t0 teammin_t0 -1.0
 x52_v7_t0 slots_t0 -1.0
 x52_v7_t0 window_x52 1.0
 x52_v7_t0 bottleneck_x52 0.5359609048948234
 x53_v7_t0 obj 0.12433563244740466
 x53_v7_t0 one_v7 1.0
 x53_v7_t0 teammax_t0 1.0
 x53_v7_t0 teammin_t0 -1.0
 x53_v7_t0 slots_t0 -1.0
 x53_v7_t0 window_x53 1.0
 x53_v7_t0 bottleneck_x53 0.5276251595211469
 x54_v7_t0 obj 0.15590576265424136
 x54_v7_t0 one_v7 1.0
 x54_v7_t0 teammax_t0 1.0
 x54_v7_t0 teammin_t0 -1.0
 x54_v7_t0 slots_t0 -1.0
 x54_v7_t0 window_x54 1.0
 x54_v7_t0 bottleneck_x54 0.5258137408294422
 x55_v7_t0 obj 0.1430329456551242
 x55_v7_t0 one_v7 1.0
 x55_v7_t0 teammax_t0 1.0
 x55_v7_t0 teammin_t0 -1.0
 x55_v7_t0 slots_t0 -1.0
 x55_v7_t0 window_x55 1.0
 x55_v7_t0 bottleneck_x55 0.45580944215137537
 x56_v1_t0 obj 0.08390574726789389
 x56_v1_t0 one_v1 1.0
 x56_v1_t0 teammax_t0 1.0
 x56_v1_t0 teammin_t0 -1.0
 x56_v1_t0 slots_t0 -1.0
 x56_v1_t0 window_x56 1.0
 x56_v1_t0 bottleneck_x56 0.577690582442967
 x57_v1_t0 obj 0.09254161832010019
 x57_v1_t0 one_v1 1.0
 x57_v1_t0 teammax_t0 1.0
 x57_v1_t0 teammin_t0 -1.0
 x57_v1_t0 slots_t0 -1.0
 x57_v1_t0 window_x57 1.0
 x57_v1_t0 bottleneck_x57 0.6557499034998568
 x58_v1_t0 obj 0.08478856709602056
 x58_v1_t0 one_v1 1.0
 x58_v1_t0 teammax_t0 1.0
 x58_v1_t0 teammin_t0 -1.0
 x58_v1_t0 slots_t0 -1.0
 x58_v1_t0 window_x58 1.0
 x58_v1_t0 bottleneck_x58 0.6754464166849025
 x59_v1_t0 obj 0.1602480489929063
 x59_v1_t0 one_v1 1.0
 x59_v1_t0 teammax_t0 1.0
 x59_v1_t0 teammin_t0 -1.0
 x59_v1_t0 slots_t0 -1.0
 x59_v1_t0 window_x59 1.0
 x59_v1_t0 bottleneck_x59 0.6870822890636923
 x60_v1_t0 obj 0.16011850686290743
 x60_v1_t0 one_v1 1.0
 x60_v1_t0 teammax_t0 1.0
 x60_v1_t0 teammin_t0 -1.0
 x60_v1_t0 slots_t0 -1.0
 x60_v1_t0 window_x60 1.0
 x60_v1_t0 bottleneck_x60 0.6881996704607154
 x61_v2_t0 obj 0.09638446300966093
 x61_v2_t0 one_v2 1.0
 x61_v2_t0 teammax_t0 1.0
 x61_v2_t0 teammin_t0 -1.0
 x61_v2_t0 slots_t0 -1.0
 x61_v2_t0 window_x61 1.0
 x61_v2_t0 bottleneck_x61 0.526975045737476
 x62_v2_t0 obj 0.08583246809243603
 x62_v2_t0 one_v2 1.0
 x62_v2_t0 teammax_t0 1.0
 x62_v2_t0 teammin_t0 -1.0
 x62_v2_t0 slots_t0 -1.0
 x62_v2_t0 window_x62 1.0
 x62_v2_t0 bottleneck_x62 0.5811664751620911
 x63_v2_t0 obj 0.09446833914464234
 x63_v2_t0 one_v2 1.0
 x63_v2_t0 teammax_t0 1.0
 x63_v2_t0 teammin_t0 -1.0
 x63_v2_t0 slots_t0 -1.0
 x63_v2_t0 window_x63 1.0
 x63_v2_t0 bottleneck_x63 0.6592257962189809
 x64_v2_t0 obj 0.0854171278136114
 x64_v2_t0 one_v2 1.0
 x64_v2_t0 teammax_t0 1.0
 x64_v2_t0 teammin_t0 -1.0
 x64_v2_t0 slots_t0 -1.0
 x64_v2_t0 window_x64 1.0
 x64_v2_t0 bottleneck_x64 0.6754930395198223
 x65_v2_t0 obj 0.17224126421532077
 x65_v2_t0 one_v2 1.0
 x65_v2_t0 teammax_t0 1.0
 x65_v2_t0 teammin_t0 -1.0
 x65_v2_t0 slots_t0 -1.0
 x65_v2_t0 window_x65 1.0
 x65_v2_t0 bottleneck_x65 0.6491962305511622
 x66_v3_t0 obj 1.0
 x66_v3_t0 one_v3 1.0
 x66_v3_t0 teammax_t0 1.0
 x66_v3_t0 teammin_t0 -1.0
 x66_v3_t0 slots_t0 -1.0
 x66_v3_t0 window_x66 1.0
 x66_v3_t0 bottleneck_x66 0.5545687126226587
 x67_v4_t0 obj 0.06447038312931974
 x67_v4_t0 one_v4 1.0
 x67_v4_t0 teammax_t0 1.0
 x67_v4_t0 teammin_t0 -1.0
 x67_v4_t0 slots_t0 -1.0
 x67_v4_t0 window_x67 1.0
 x67_v4_t0 bottleneck_x67 0.544322084967194
 x68_v4_t0 obj 0.12025404023389401
 x68_v4_t0 one_v4 1.0
 x68_v4_t0 teammax_t0 1.0
 x68_v4_t0 teammin_t0 -1.0
 x68_v4_t0 slots_t0 -1.0
 x68_v4_t0 window_x68 1.0
 x68_v4_t0 bottleneck_x68 0.5596926191175509
 x69_v4_t0 obj 0.1192931669885198
 x69_v4_t0 one_v4 1.0
 x69_v4_t0 teammax_t0 1.0
 x69_v4_t0 teammin_t0 -1.0
 x69_v4_t0 slots_t0 -1.0
 x69_v4_t0 window_x69 1.0
 x69_v4_t0 bottleneck_x69 0.5603587031462856
 x70_v4_t0 obj 0.11780012316607952
 x70_v4_t0 one_v4 1.0
 x70_v4_t0 teammax_t0 1.0
 x70_v4_t0 teammin_t0 -1.0
 x70_v4_t0 slots_t0 -1.0
 x70_v4_t0 window_x70 1.0
 x70_v4_t0 bottleneck_x70 0.564634602222091
 x71_v4_t0 obj 0.07328222079023605
 x71_v4_t0 one_v4 1.0
 x71_v4_t0 teammax_t0 1.0
 x71_v4_t0 teammin_t0 -1.0
 x71_v4_t0 slots_t0 -1.0
 x71_v4_t0 window_x71 1.0
 x71_v4_t0 bottleneck_x71 0.6139348862851679
 x72_v6_t0 obj 0.0700449371767208
 x72_v6_t0 one_v6 1.0
 x72_v6_t0 teammax_t0 1.0
 x72_v6_t0 teammin_t0 -1.0
 x72_v6_t0 slots_t0 -1.0
 x72_v6_t0 window_x72 1.0
 x72_v6_t0 bottleneck_x72 0.6267849767742218
 x73_v6_t0 obj 0.07026305451918513
 x73_v6_t0 one_v6 1.0
 x73_v6_t0 teammax_t0 1.0
 x73_v6_t0 teammin_t0 -1.0
 x73_v6_t0 slots_t0 -1.0
 x73_v6_t0 window_x73 1.0
 x73_v6_t0 bottleneck_x73 0.685496841972553
 x74_v6_t0 obj 0.0772212243891176
 x74_v6_t0 one_v6 1.0
 x74_v6_t0 teammax_t0 1.0
 x74_v6_t0 teammin_t0 -1.0
 x74_v6_t0 slots_t0 -1.0
 x74_v6_t0 window_x74 1.0
 x74_v6_t0 bottleneck_x74 0.7048442978311118
 x75_v6_t0 obj 0.13344275782517015
 x75_v6_t0 one_v6 1.0
 x75_v6_t0 teammax_t0 1.0
 x75_v6_t0 teammin_t0 -1.0
 x75_v6_t0 slots_t0 -1.0
 x75_v6_t0 window_x75 1.0
 x75_v6_t0 bottleneck_x75 0.7369612332108262
 x76_v6_t0 obj 0.1333766669810278
 x76_v6_t0 one_v6 1.0
 x76_v6_t0 teammax_t0 1.0
 x76_v6_t0 teammin_t0 -1.0
 x76_v6_t0 slots_t0 -1.0
 x76_v6_t0 window_x76 1.0
 x76_v6_t0 bottleneck_x76 0.7372940647919702
 x77_v7_t0 obj 0.10568760258235865
 x77_v7_t0 one_v7 1.0
 x77_v7_t0 teammax_t0 1.0
 x77_v7_t0 teammin_t0 -1.0
 x77_v7_t0 slots_t0 -1.0
 x77_v7_t0 window_x77 1.0
 x77_v7_t0 bottleneck_x77 0.4825218073274485
 x78_v7_t0 obj 0.11296640818350409
 x78_v7_t0 one_v7 1.0
 x78_v7_t0 teammax_t0 1.0
 x78_v7_t0 teammin_t0 -1.0
 x78_v7_t0 slots_t0 -1.0
 x78_v7_t0 window_x78 1.0
 x78_v7_t0 bottleneck_x78 0.5605811283843384
 x79_v7_t0 obj 0.10568760258235865
 x79_v7_t0 one_v7 1.0
 x79_v7_t0 teammax_t0 1.0
 x79_v7_t0 teammin_t0 -1.0
 x79_v7_t0 slots_t0 -1.0
 x79_v7_t0 window_x79 1.0
 x79_v7_t0 bottleneck_x79 0.4825218073274485
 x80_v7_t0 obj 0.10581994467558778
 x80_v7_t0 one_v7 1.0
 x80_v7_t0 teammax_t0 1.0
 x80_v7_t0 teammin_t0 -1.0
 x80_v7_t0 slots_t0 -1.0
 x80_v7_t0 window_x80 1.0
 x80_v7_t0 bottleneck_x80 0.4825211126355571
 x81_v7_t0 obj 0.10581994467558778
 x81_v7_t0 one_v7 1.0
 x81_v7_t0 teammax_t0 1.0
 x81_v7_t0 teammin_t0 -1.0
 x81_v7_t0 slots_t0 -1.0
 x81_v7_t0 window_x81 1.0
 x81_v7_t0 bottleneck_x81 0.4825211126355571
 y0 obj -10.0
 y0 teammax_t0 -8.0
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
 z_t0_5 obj -0.2
 z_t0_5 slots_t0 1.0
 z_t0_6 obj -0.16666666666666666
 z_t0_6 slots_t0 1.0
 z_t0_7 obj -0.14285714285714285
 z_t0_7 slots_t0 1.0
 z_t0_8 obj -0.125
 z_t0_8 slots_t0 1.0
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
 tot_t0_0 window_x41 -1.0
 tot_t0_0 window_x42 -1.0
 tot_t0_0 window_x43 -1.0
 tot_t0_0 window_x44 -1.0
 tot_t0_0 window_x45 -1.0
 tot_t0_0 window_x46 -1.0
 tot_t0_0 window_x47 -1.0
 tot_t0_0 window_x48 -1.0
 tot_t0_0 window_x49 -1.0
 tot_t0_0 window_x50 -1.0
 tot_t0_0 window_x51 -1.0
 tot_t0_0 window_x52 -1.0
 tot_t0_0 window_x53 -1.0
 tot_t0_0 window_x54 -1.0
 tot_t0_0 window_x55 -1.0
 tot_t0_0 window_x56 -1.0
 tot_t0_0 window_x57 -1.0
 tot_t0_0 window_x58 -1.0
 tot_t0_0 window_x59 -1.0
 tot_t0_0 window_x60 -1.0
 tot_t0_0 window_x61 -1.0
 tot_t0_0 window_x62 -1.0
 tot_t0_0 window_x63 -1.0
 tot_t0_0 window_x64 -1.0
 tot_t0_0 window_x65 -1.0
 tot_t0_0 window_x66 -1.0
 tot_t0_0 window_x67 -1.0
 tot_t0_0 window_x68 -1.0
 tot_t0_0 window_x69 -1.0
 tot_t0_0 window_x70 -1.0
 tot_t0_0 window_x71 -1.0
 tot_t0_0 window_x72 -1.0
 tot_t0_0 window_x73 -1.0
 tot_t0_0 window_x74 -1.0
 tot_t0_0 window_x75 -1.0
 tot_t0_0 window_x76 -1.0
 tot_t0_0 window_x77 -1.0
 tot_t0_0 window_x78 -1.0
 tot_t0_0 window_x79 -1.0
 tot_t0_0 window_x80 -1.0
 tot_t0_0 window_x81 -1.0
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
 bottleneck bottleneck_x59 -1.0
 bottleneck bottleneck_x60 -1.0
 bottleneck bottleneck_x61 -1.0
 bottleneck bottleneck_x62 -1.0
 bottleneck bottleneck_x63 -1.0
 bottleneck bottleneck_x64 -1.0
 bottleneck bottleneck_x65 -1.0
 bottleneck bottleneck_x66 -1.0
 bottleneck bottleneck_x67 -1.0
 bottleneck bottleneck_x68 -1.0
 bottleneck bottleneck_x69 -1.0
 bottleneck bottleneck_x70 -1.0
 bottleneck bottleneck_x71 -1.0
 bottleneck bottleneck_x72 -1.0
 bottleneck bottleneck_x73 -1.0
 bottleneck bottleneck_x74 -1.0
 bottleneck bottleneck_x75 -1.0
 bottleneck bottleneck_x76 -1.0
 bottleneck bottleneck_x77 -1.0
 bottleneck bottleneck_x78 -1.0
 bottleneck bottleneck_x79 -1.0
 bottleneck bottleneck_x80 -1.0
 bottleneck bottleneck_x81 -1.0
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
 rhs one_v5 1.0
 rhs one_v6 1.0
 rhs one_v7 1.0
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
 BV bnd x12_v2_t0
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
 BV bnd x15_v2_t0
 BV bnd x16_v2_t0
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v3_t0
 BV bnd x22_v3_t0
 BV bnd x23_v3_t0
 BV bnd x24_v3_t0
 BV bnd x25_v3_t0
 BV bnd x26_v3_t0
 BV bnd x27_v4_t0
 BV bnd x28_v4_t0
 BV bnd x29_v4_t0
 BV bnd x30_v4_t0
 BV bnd x31_v4_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v5_t0
 BV bnd x37_v5_t0
 BV bnd x38_v5_t0
 BV bnd x39_v5_t0
 BV bnd x40_v5_t0
 BV bnd x41_v5_t0
 BV bnd x42_v6_t0
 BV bnd x43_v6_t0
 BV bnd x44_v6_t0
 BV bnd x45_v6_t0
 BV bnd x46_v6_t0
 BV bnd x47_v6_t0
 BV bnd x48_v7_t0
 BV bnd x49_v7_t0
 BV bnd x50_v7_t0
 BV bnd x51_v7_t0
 BV bnd x52_v7_t0
 BV bnd x53_v7_t0
 BV bnd x54_v7_t0
 BV bnd x55_v7_t0
 BV bnd x56_v1_t0
 BV bnd x57_v1_t0
 BV bnd x58_v1_t0
 BV bnd x59_v1_t0
 BV bnd x60_v1_t0
 BV bnd x61_v2_t0
 BV bnd x62_v2_t0
 BV bnd x63_v2_t0
 BV bnd x64_v2_t0
 BV bnd x65_v2_t0
 BV bnd x66_v3_t0
 BV bnd x67_v4_t0
 BV bnd x68_v4_t0
 BV bnd x69_v4_t0
 BV bnd x70_v4_t0
 BV bnd x71_v4_t0
 BV bnd x72_v6_t0
 BV bnd x73_v6_t0
 BV bnd x74_v6_t0
 BV bnd x75_v6_t0
 BV bnd x76_v6_t0
 BV bnd x77_v7_t0
 BV bnd x78_v7_t0
 BV bnd x79_v7_t0
 BV bnd x80_v7_t0
 BV bnd x81_v7_t0
 LO bnd y0 1.0
 UP bnd y0 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 UP bnd z_t0_4 1.0
 UP bnd z_t0_5 1.0
 UP bnd z_t0_6 1.0
 UP bnd z_t0_7 1.0
 UP bnd z_t0_8 1.0
 BV bnd tot_t0_0
ENDATA
