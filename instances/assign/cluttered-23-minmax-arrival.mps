NAME cluttered-23-minmax-arrival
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
 x0_v0_t0 bottleneck_x0 0.9786691927838416
 x1_v0_t0 obj 0.1965640246765488
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.9316373571189126
 x2_v0_t0 obj 0.20885312353508836
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.9948421991918719
 x3_v0_t0 obj 0.19694801536234227
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.9822703404329403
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
 x5_v1_t0 bottleneck_x5 0.5937671253212815
 x6_v1_t0 obj 0.07965219909095848
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.564002737622247
 x7_v1_t0 obj 0.07944640806224479
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.5238693665612695
 x8_v1_t0 obj 0.06795933759568144
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.6253325274065619
 x9_v1_t0 obj 0.044364058787405396
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.5982723659889546
 x10_v1_t0 obj 0.036779420664461104
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.6061448941052652
 x11_v1_t0 obj 0.03529353304785552
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.651115943182252
 x12_v2_t0 obj 0.04608423939475617
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x12_v2_t0 bottleneck_x12 0.7990991807472192
 x13_v2_t0 obj 0.08079480681253333
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x13_v2_t0 bottleneck_x13 0.6047627801577503
 x14_v2_t0 obj 0.09899373865909897
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.6618984814618966
 x15_v2_t0 obj 0.08688245745337149
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x15_v2_t0 bottleneck_x15 0.6299808971026253
 x16_v2_t0 obj 0.08205148674659385
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x16_v2_t0 bottleneck_x16 0.6191310422887584
 x17_v2_t0 obj 0.08472132067021113
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.6328857219211018
 x18_v2_t0 obj 0.042985643800849106
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.7935571472948609
 x19_v2_t0 obj 0.04168654219019402
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.8168386152435295
 x20_v2_t0 obj 0.04105765064522225
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.8708593231172872
 x21_v3_t0 obj 0.1331711672894112
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x21_v3_t0 bottleneck_x21 0.7077920749150908
 x22_v3_t0 obj 0.13398457227338517
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x22_v3_t0 bottleneck_x22 0.6746752615202872
 x23_v3_t0 obj 0.19324356706861293
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x23_v3_t0 bottleneck_x23 0.7254617526654245
 x24_v3_t0 obj 0.14556072334960168
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x24_v3_t0 bottleneck_x24 0.7142948945589617
 x25_v3_t0 obj 0.12941460818909423
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x25_v3_t0 bottleneck_x25 0.7295795359848122
 x26_v3_t0 obj 0.14858584893851676
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x26_v3_t0 bottleneck_x26 0.7574683071715091
 x27_v4_t0 obj 0.06218444774614041
 x27_v4_t0 one_v4 1.0
 x27_v4_t0 teammax_t0 1.0
 x27_v4_t0 teammin_t0 -1.0
 x27_v4_t0 slots_t0 -1.0
 x27_v4_t0 window_x27 1.0
 x27_v4_t0 bottleneck_x27 0.39294394257682297
 x28_v4_t0 obj 0.06271112473745945
 x28_v4_t0 one_v4 1.0
 x28_v4_t0 teammax_t0 1.0
 x28_v4_t0 teammin_t0 -1.0
 x28_v4_t0 slots_t0 -1.0
 x28_v4_t0 window_x28 1.0
 x28_v4_t0 bottleneck_x28 0.37743705647419395
 x29_v4_t0 obj 0.09156766890080273
 x29_v4_t0 one_v4 1.0
 x29_v4_t0 teammax_t0 1.0
 x29_v4_t0 teammin_t0 -1.0
 x29_v4_t0 slots_t0 -1.0
 x29_v4_t0 window_x29 1.0
 x29_v4_t0 bottleneck_x29 0.44691468628705655
 x30_v4_t0 obj 0.06810032486321699
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x30_v4_t0 bottleneck_x30 0.3943390348634929
 x31_v4_t0 obj 0.06463424766317764
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x31_v4_t0 bottleneck_x31 0.38646614075641017
 x32_v4_t0 obj 0.062439888292326697
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x32_v4_t0 bottleneck_x32 0.40998445716850784
 x33_v4_t0 obj 0.06362389687028482
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x33_v4_t0 bottleneck_x33 0.4344169750947659
 x34_v4_t0 obj 0.03941548603849303
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x34_v4_t0 bottleneck_x34 0.5811137761769403
 x35_v4_t0 obj 0.042446886541412536
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x35_v4_t0 bottleneck_x35 0.6198040728139314
 x36_v5_t0 obj 0.13693454970157234
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x36_v5_t0 bottleneck_x36 0.8281743136244073
 x37_v5_t0 obj 0.1389627009832947
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x37_v5_t0 bottleneck_x37 0.7902265960304025
 x38_v5_t0 obj 0.16103459554180302
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x38_v5_t0 bottleneck_x38 0.8596446908709112
 x39_v5_t0 obj 0.14466415896492332
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x39_v5_t0 bottleneck_x39 0.8355065225582387
 x40_v5_t0 obj 0.13379256974240222
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x40_v5_t0 bottleneck_x40 0.8342824104630553
 x41_v5_t0 obj 0.13367448656461756
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x41_v5_t0 bottleneck_x41 0.84912941110937
 x42_v6_t0 obj 0.031066254595544268
 x42_v6_t0 one_v6 1.0
 x42_v6_t0 teammax_t0 1.0
 x42_v6_t0 teammin_t0 -1.0
 x42_v6_t0 slots_t0 -1.0
 x42_v6_t0 window_x42 1.0
 x42_v6_t0 bottleneck_x42 0.48309860807129695
 x43_v6_t0 obj 0.04230855537457381
 x43_v6_t0 one_v6 1.0
 x43_v6_t0 teammax_t0 1.0
 x43_v6_t0 teammin_t0 -1.0
 x43_v6_t0 slots_t0 -1.0
 x43_v6_t0 window_x43 1.0
 x43_v6_t0 bottleneck_x43 0.5518202447552331
 x44_v6_t0 obj 0.03408872025974999
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x44_v6_t0 bottleneck_x44 0.5044684763790814
 x45_v6_t0 obj 0.029633557143561414
 x45_v6_t0 one_v6 1.0
 x45_v6_t0 teammax_t0 1.0
 x45_v6_t0 teammin_t0 -1.0
 x45_v6_t0 slots_t0 -1.0
 x45_v6_t0 window_x45 1.0
 x45_v6_t0 bottleneck_x45 0.48128582967786476
 x46_v6_t0 obj 0.029448482790915078
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x46_v6_t0 bottleneck_x46 0.5011147710245547
 x47_v6_t0 obj 0.0661722235625849
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x47_v6_t0 bottleneck_x47 0.517938695366886
 x48_v7_t0 obj 0.13453890401235813
 x48_v7_t0 one_v7 1.0
 x48_v7_t0 teammax_t0 1.0
 x48_v7_t0 teammin_t0 -1.0
 x48_v7_t0 slots_t0 -1.0
 x48_v7_t0 window_x48 1.0
 x48_v7_t0 bottleneck_x48 0.5310353010337848
 x49_v7_t0 obj 0.1413276205888774
 x49_v7_t0 one_v7 1.0
 x49_v7_t0 teammax_t0 1.0
 x49_v7_t0 teammin_t0 -1.0
 x49_v7_t0 slots_t0 -1.0
 x49_v7_t0 window_x49 1.0
 x49_v7_t0 bottleneck_x49 0.4450432534891079
 x50_v7_t0 obj 0.11120397825589444
 x50_v7_t0 one_v7 1.0
 x50_v7_t0 teammax_t0 1.0
 x50_v7_t0 teammin_t0 -1.0
 x50_v7_t0 slots_t0 -1.0
 x50_v7_t0 window_x50 1.0
 x50_v7_t0 bottleneck_x50 0.44757698524336353
 x51_v7_t0 obj 0.06020410631579493
 x51_v7_t0 one_v7 1.0
 x51_v7_t0 teammax_t0 1.0
 x51_v7_t0 teammin_t0 -1.0
 x51_v7_t0 slots_t0 -1.0
 x51_v7_t0 window_x51 1.0
 x51_v7_t0 bottleneck_x51 0.537284408518578
 x52_v7_t0 obj 0.05791609547513619
 x52_v7_t0 one_v7 1.0
 x52_v7_t0 teammax_t0 1.0
 x52_v7_t0 teammin_t0 -1.0
 x52_v7_t0 slots_t0 -1.0
 x52_v7_t0 window_x52 1.0
 x52_v7_t0 bottleneck_x52 0.5417189138052844
 x53_v7_t0 obj 0.12433563244740466
 x53_v7_t0 one_v7 1.0
 x53_v7_t0 teammax_t0 1.0
 x53_v7_t0 teammin_t0 -1.0
 x53_v7_t0 slots_t0 -1.0
 x53_v7_t0 window_x53 1.0
 x53_v7_t0 bottleneck_x53 0.5321428696987476
 x54_v7_t0 obj 0.15590576265424136
 x54_v7_t0 one_v7 1.0
 x54_v7_t0 teammax_t0 1.0
 x54_v7_t0 teammin_t0 -1.0
 x54_v7_t0 slots_t0 -1.0
 x54_v7_t0 window_x54 1.0
 x54_v7_t0 bottleneck_x54 0.5300389987231894
 x55_v7_t0 obj 0.1430329456551242
 x55_v7_t0 one_v7 1.0
 x55_v7_t0 teammax_t0 1.0
 x55_v7_t0 teammin_t0 -1.0
 x55_v7_t0 slots_t0 -1.0
 x55_v7_t0 window_x55 1.0
 x55_v7_t0 bottleneck_x55 0.4446439817726538
 x56_v1_t0 obj 0.08390574726789389
 x56_v1_t0 one_v1 1.0
 x56_v1_t0 teammax_t0 1.0
 x56_v1_t0 teammin_t0 -1.0
 x56_v1_t0 slots_t0 -1.0
 x56_v1_t0 window_x56 1.0
 x56_v1_t0 bottleneck_x56 0.6654031228562339
 x57_v1_t0 obj 0.09254161832010019
 x57_v1_t0 one_v1 1.0
 x57_v1_t0 teammax_t0 1.0
 x57_v1_t0 teammin_t0 -1.0
 x57_v1_t0 slots_t0 -1.0
 x57_v1_t0 window_x57 1.0
 x57_v1_t0 bottleneck_x57 0.6655994404458647
 x58_v1_t0 obj 0.08478856709602056
 x58_v1_t0 one_v1 1.0
 x58_v1_t0 teammax_t0 1.0
 x58_v1_t0 teammin_t0 -1.0
 x58_v1_t0 slots_t0 -1.0
 x58_v1_t0 window_x58 1.0
 x58_v1_t0 bottleneck_x58 0.7926048523205687
 x59_v1_t0 obj 0.1602480489929063
 x59_v1_t0 one_v1 1.0
 x59_v1_t0 teammax_t0 1.0
 x59_v1_t0 teammin_t0 -1.0
 x59_v1_t0 slots_t0 -1.0
 x59_v1_t0 window_x59 1.0
 x59_v1_t0 bottleneck_x59 0.8077456682308012
 x60_v1_t0 obj 0.16011850686290743
 x60_v1_t0 one_v1 1.0
 x60_v1_t0 teammax_t0 1.0
 x60_v1_t0 teammin_t0 -1.0
 x60_v1_t0 slots_t0 -1.0
 x60_v1_t0 window_x60 1.0
 x60_v1_t0 bottleneck_x60 0.809199625912967
 x61_v2_t0 obj 0.09638446300966093
 x61_v2_t0 one_v2 1.0
 x61_v2_t0 teammax_t0 1.0
 x61_v2_t0 teammin_t0 -1.0
 x61_v2_t0 slots_t0 -1.0
 x61_v2_t0 window_x61 1.0
 x61_v2_t0 bottleneck_x61 0.5994111129708231
 x62_v2_t0 obj 0.08583246809243603
 x62_v2_t0 one_v2 1.0
 x62_v2_t0 teammax_t0 1.0
 x62_v2_t0 teammin_t0 -1.0
 x62_v2_t0 slots_t0 -1.0
 x62_v2_t0 window_x62 1.0
 x62_v2_t0 bottleneck_x62 0.6699260198140853
 x63_v2_t0 obj 0.09446833914464234
 x63_v2_t0 one_v2 1.0
 x63_v2_t0 teammax_t0 1.0
 x63_v2_t0 teammin_t0 -1.0
 x63_v2_t0 slots_t0 -1.0
 x63_v2_t0 window_x63 1.0
 x63_v2_t0 bottleneck_x63 0.6701223374037162
 x64_v2_t0 obj 0.0854171278136114
 x64_v2_t0 one_v2 1.0
 x64_v2_t0 teammax_t0 1.0
 x64_v2_t0 teammin_t0 -1.0
 x64_v2_t0 slots_t0 -1.0
 x64_v2_t0 window_x64 1.0
 x64_v2_t0 bottleneck_x64 0.7926655188299419
 x65_v2_t0 obj 0.17224126421532077
 x65_v2_t0 one_v2 1.0
 x65_v2_t0 teammax_t0 1.0
 x65_v2_t0 teammin_t0 -1.0
 x65_v2_t0 slots_t0 -1.0
 x65_v2_t0 window_x65 1.0
 x65_v2_t0 bottleneck_x65 0.758447616582509
 x66_v3_t0 obj 1.0
 x66_v3_t0 one_v3 1.0
 x66_v3_t0 teammax_t0 1.0
 x66_v3_t0 teammin_t0 -1.0
 x66_v3_t0 slots_t0 -1.0
 x66_v3_t0 window_x66 1.0
 x66_v3_t0 bottleneck_x66 0.40637362423119466
 x67_v4_t0 obj 0.06447038312931974
 x67_v4_t0 one_v4 1.0
 x67_v4_t0 teammax_t0 1.0
 x67_v4_t0 teammin_t0 -1.0
 x67_v4_t0 slots_t0 -1.0
 x67_v4_t0 window_x67 1.0
 x67_v4_t0 bottleneck_x67 0.4372358600609266
 x68_v4_t0 obj 0.12025404023389401
 x68_v4_t0 one_v4 1.0
 x68_v4_t0 teammax_t0 1.0
 x68_v4_t0 teammin_t0 -1.0
 x68_v4_t0 slots_t0 -1.0
 x68_v4_t0 window_x68 1.0
 x68_v4_t0 bottleneck_x68 0.45129556688992434
 x69_v4_t0 obj 0.1192931669885198
 x69_v4_t0 one_v4 1.0
 x69_v4_t0 teammax_t0 1.0
 x69_v4_t0 teammin_t0 -1.0
 x69_v4_t0 slots_t0 -1.0
 x69_v4_t0 window_x69 1.0
 x69_v4_t0 bottleneck_x69 0.4519048460519806
 x70_v4_t0 obj 0.11780012316607952
 x70_v4_t0 one_v4 1.0
 x70_v4_t0 teammax_t0 1.0
 x70_v4_t0 teammin_t0 -1.0
 x70_v4_t0 slots_t0 -1.0
 x70_v4_t0 window_x70 1.0
 x70_v4_t0 bottleneck_x70 0.4558160886183173
 x71_v4_t0 obj 0.07328222079023605
 x71_v4_t0 one_v4 1.0
 x71_v4_t0 teammax_t0 1.0
 x71_v4_t0 teammin_t0 -1.0
 x71_v4_t0 slots_t0 -1.0
 x71_v4_t0 window_x71 1.0
 x71_v4_t0 bottleneck_x71 0.5009119541056645
 x72_v6_t0 obj 0.0700449371767208
 x72_v6_t0 one_v6 1.0
 x72_v6_t0 teammax_t0 1.0
 x72_v6_t0 teammin_t0 -1.0
 x72_v6_t0 slots_t0 -1.0
 x72_v6_t0 window_x72 1.0
 x72_v6_t0 bottleneck_x72 0.5817896932373029
 x73_v6_t0 obj 0.07026305451918513
 x73_v6_t0 one_v6 1.0
 x73_v6_t0 teammax_t0 1.0
 x73_v6_t0 teammin_t0 -1.0
 x73_v6_t0 slots_t0 -1.0
 x73_v6_t0 window_x73 1.0
 x73_v6_t0 bottleneck_x73 0.6427356009142435
 x74_v6_t0 obj 0.0772212243891176
 x74_v6_t0 one_v6 1.0
 x74_v6_t0 teammax_t0 1.0
 x74_v6_t0 teammin_t0 -1.0
 x74_v6_t0 slots_t0 -1.0
 x74_v6_t0 window_x74 1.0
 x74_v6_t0 bottleneck_x74 0.5819463061458847
 x75_v6_t0 obj 0.13344275782517015
 x75_v6_t0 one_v6 1.0
 x75_v6_t0 teammax_t0 1.0
 x75_v6_t0 teammin_t0 -1.0
 x75_v6_t0 slots_t0 -1.0
 x75_v6_t0 window_x75 1.0
 x75_v6_t0 bottleneck_x75 0.696158261333264
 x76_v6_t0 obj 0.1333766669810278
 x76_v6_t0 one_v6 1.0
 x76_v6_t0 teammax_t0 1.0
 x76_v6_t0 teammin_t0 -1.0
 x76_v6_t0 slots_t0 -1.0
 x76_v6_t0 window_x76 1.0
 x76_v6_t0 bottleneck_x76 0.6965037574735731
 x77_v7_t0 obj 0.10568760258235865
 x77_v7_t0 one_v7 1.0
 x77_v7_t0 teammax_t0 1.0
 x77_v7_t0 teammin_t0 -1.0
 x77_v7_t0 slots_t0 -1.0
 x77_v7_t0 window_x77 1.0
 x77_v7_t0 bottleneck_x77 0.48064135448873113
 x78_v7_t0 obj 0.11296640818350409
 x78_v7_t0 one_v7 1.0
 x78_v7_t0 teammax_t0 1.0
 x78_v7_t0 teammin_t0 -1.0
 x78_v7_t0 slots_t0 -1.0
 x78_v7_t0 window_x78 1.0
 x78_v7_t0 bottleneck_x78 0.4808155863495284
 x79_v7_t0 obj 0.10568760258235865
 x79_v7_t0 one_v7 1.0
 x79_v7_t0 teammax_t0 1.0
 x79_v7_t0 teammin_t0 -1.0
 x79_v7_t0 slots_t0 -1.0
 x79_v7_t0 window_x79 1.0
 x79_v7_t0 bottleneck_x79 0.48064135448873113
 x80_v7_t0 obj 0.10581994467558778
 x80_v7_t0 one_v7 1.0
 x80_v7_t0 teammax_t0 1.0
 x80_v7_t0 teammin_t0 -1.0
 x80_v7_t0 slots_t0 -1.0
 x80_v7_t0 window_x80 1.0
 x80_v7_t0 bottleneck_x80 0.48064055223652274
 x81_v7_t0 obj 0.10581994467558778
 x81_v7_t0 one_v7 1.0
 x81_v7_t0 teammax_t0 1.0
 x81_v7_t0 teammin_t0 -1.0
 x81_v7_t0 slots_t0 -1.0
 x81_v7_t0 window_x81 1.0
 x81_v7_t0 bottleneck_x81 0.48064055223652274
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
