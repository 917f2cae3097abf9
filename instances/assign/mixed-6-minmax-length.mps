NAME mixed-6-minmax-length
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x81
 L window_x82
 L window_x83
 L window_x84
 L window_x85
 L window_x86
 L window_x87
 L window_x88
 L window_x89
 L window_x90
 L window_x91
 L window_x92
 L window_x93
 L window_x94
 L window_x95
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x96
 L window_x97
 L window_x98
 L window_x99
 L window_x100
 L window_x101
 L window_x102
 L window_x103
 L window_x104
 L window_x105
 L window_x106
 L window_x107
 L window_x108
 L window_x109
 L window_x110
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
 L bottleneck_x82
 L bottleneck_x83
 L bottleneck_x84
 L bottleneck_x85
 L bottleneck_x86
 L bottleneck_x87
 L bottleneck_x88
 L bottleneck_x89
 L bottleneck_x90
 L bottleneck_x91
 L bottleneck_x92
 L bottleneck_x93
 L bottleneck_x94
 L bottleneck_x95
 L bottleneck_x96
 L bottleneck_x97
 L bottleneck_x98
 L bottleneck_x99
 L bottleneck_x100
 L bottleneck_x101
 L bottleneck_x102
 L bottleneck_x103
 L bottleneck_x104
 L bottleneck_x105
 L bottleneck_x106
 L bottleneck_x107
 L bottleneck_x108
 L bottleneck_x109
 L bottleneck_x110
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.16800437501715318
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.9255412955613656
 x1_v0_t0 obj 0.3896885514891969
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.7241444255967159
 x2_v0_t0 obj 0.1720162295939964
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 1.0
 x3_v0_t0 obj 0.16710606210811788
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.9620361182743362
 x4_v0_t0 obj 0.16571257828417524
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.9427159481325549
 x5_v0_t0 obj 0.17931369084036936
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.9208939941878462
 x6_v0_t0 obj 0.21656537462926947
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.9349100137804337
 x7_v1_t0 obj 0.18764983524284057
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.7985436931627241
 x8_v1_t0 obj 0.3754884465012664
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.5542532426815838
 x9_v1_t0 obj 0.31731561733406355
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.5700875260210504
 x10_v1_t0 obj 0.5843446372943565
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5651955287910234
 x11_v1_t0 obj 0.31397539088276005
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.792236340757243
 x12_v1_t0 obj 0.2313830138658066
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.7879550875714938
 x13_v1_t0 obj 0.2037823843099923
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.7896788473756781
 x14_v1_t0 obj 0.18218136032296783
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.8144102998934882
 x15_v1_t0 obj 0.18158477032841994
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.8313575263243995
 x16_v1_t0 obj 0.1864468657541834
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.860012258796884
 x17_v1_t0 obj 0.20894840320448832
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.9042478926267553
 x18_v2_t0 obj 0.2700860979275756
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.6107285646210167
 x19_v2_t0 obj 0.2965075907229881
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.5901769330008659
 x20_v2_t0 obj 0.2657054945588698
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.6185817911062484
 x21_v2_t0 obj 0.28173968720718295
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.6155527827771214
 x22_v2_t0 obj 0.29834788180772703
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.6267322958139658
 x23_v0_t1 obj 0.07699308969361868
 x23_v0_t1 one_v0 1.0
 x23_v0_t1 teammax_t1 1.0
 x23_v0_t1 teammin_t1 -1.0
 x23_v0_t1 slots_t1 -1.0
 x23_v0_t1 window_x23 1.0
 x23_v0_t1 bottleneck_x23 0.37338734060385587
 x24_v0_t1 obj 0.07526972660695155
 x24_v0_t1 one_v0 1.0
 x24_v0_t1 teammax_t1 1.0
 x24_v0_t1 teammin_t1 -1.0
 x24_v0_t1 slots_t1 -1.0
 x24_v0_t1 window_x24 1.0
 x24_v0_t1 bottleneck_x24 0.3669444022268451
 x25_v0_t1 obj 0.08217286215427559
 x25_v0_t1 one_v0 1.0
 x25_v0_t1 teammax_t1 1.0
 x25_v0_t1 teammin_t1 -1.0
 x25_v0_t1 slots_t1 -1.0
 x25_v0_t1 window_x25 1.0
 x25_v0_t1 bottleneck_x25 0.4152623599321132
 x26_v0_t1 obj 0.07814398552163931
 x26_v0_t1 one_v0 1.0
 x26_v0_t1 teammax_t1 1.0
 x26_v0_t1 teammin_t1 -1.0
 x26_v0_t1 slots_t1 -1.0
 x26_v0_t1 window_x26 1.0
 x26_v0_t1 bottleneck_x26 0.3909958931484908
 x27_v0_t1 obj 0.07639880148483959
 x27_v0_t1 one_v0 1.0
 x27_v0_t1 teammax_t1 1.0
 x27_v0_t1 teammin_t1 -1.0
 x27_v0_t1 slots_t1 -1.0
 x27_v0_t1 window_x27 1.0
 x27_v0_t1 bottleneck_x27 0.37969815398487483
 x28_v0_t1 obj 0.08734307684750837
 x28_v0_t1 one_v0 1.0
 x28_v0_t1 teammax_t1 1.0
 x28_v0_t1 teammin_t1 -1.0
 x28_v0_t1 slots_t1 -1.0
 x28_v0_t1 window_x28 1.0
 x28_v0_t1 bottleneck_x28 0.38104794601621234
 x29_v0_t1 obj 0.13211503485512868
 x29_v0_t1 one_v0 1.0
 x29_v0_t1 teammax_t1 1.0
 x29_v0_t1 teammin_t1 -1.0
 x29_v0_t1 slots_t1 -1.0
 x29_v0_t1 window_x29 1.0
 x29_v0_t1 bottleneck_x29 0.4067197975491902
 x30_v1_t1 obj 0.06937708347619287
 x30_v1_t1 one_v1 1.0
 x30_v1_t1 teammax_t1 1.0
 x30_v1_t1 teammin_t1 -1.0
 x30_v1_t1 slots_t1 -1.0
 x30_v1_t1 window_x30 1.0
 x30_v1_t1 bottleneck_x30 0.20027500429251102
 x31_v1_t1 obj 0.07907849733672506
 x31_v1_t1 one_v1 1.0
 x31_v1_t1 teammax_t1 1.0
 x31_v1_t1 teammin_t1 -1.0
 x31_v1_t1 slots_t1 -1.0
 x31_v1_t1 window_x31 1.0
 x31_v1_t1 bottleneck_x31 0.22729253960790066
 x32_v1_t1 obj 0.0660803058383037
 x32_v1_t1 one_v1 1.0
 x32_v1_t1 teammax_t1 1.0
 x32_v1_t1 teammin_t1 -1.0
 x32_v1_t1 slots_t1 -1.0
 x32_v1_t1 window_x32 1.0
 x32_v1_t1 bottleneck_x32 0.20898995615339766
 x33_v1_t1 obj 0.08662307222870237
 x33_v1_t1 one_v1 1.0
 x33_v1_t1 teammax_t1 1.0
 x33_v1_t1 teammin_t1 -1.0
 x33_v1_t1 slots_t1 -1.0
 x33_v1_t1 window_x33 1.0
 x33_v1_t1 bottleneck_x33 0.20439608979020946
 x34_v1_t1 obj 0.18918388167575445
 x34_v1_t1 one_v1 1.0
 x34_v1_t1 teammax_t1 1.0
 x34_v1_t1 teammin_t1 -1.0
 x34_v1_t1 slots_t1 -1.0
 x34_v1_t1 window_x34 1.0
 x34_v1_t1 bottleneck_x34 0.2238432525397365
 x35_v1_t1 obj 1.0
 x35_v1_t1 one_v1 1.0
 x35_v1_t1 teammax_t1 1.0
 x35_v1_t1 teammin_t1 -1.0
 x35_v1_t1 slots_t1 -1.0
 x35_v1_t1 window_x35 1.0
 x35_v1_t1 bottleneck_x35 0.2540640520518884
 x36_v1_t1 obj 0.13857078894043293
 x36_v1_t1 one_v1 1.0
 x36_v1_t1 teammax_t1 1.0
 x36_v1_t1 teammin_t1 -1.0
 x36_v1_t1 slots_t1 -1.0
 x36_v1_t1 window_x36 1.0
 x36_v1_t1 bottleneck_x36 0.41624169026224045
 x37_v1_t1 obj 0.16603073435733515
 x37_v1_t1 one_v1 1.0
 x37_v1_t1 teammax_t1 1.0
 x37_v1_t1 teammin_t1 -1.0
 x37_v1_t1 slots_t1 -1.0
 x37_v1_t1 window_x37 1.0
 x37_v1_t1 bottleneck_x37 0.3357322583288253
 x38_v2_t1 obj 0.02455392577893327
 x38_v2_t1 one_v2 1.0
 x38_v2_t1 teammax_t1 1.0
 x38_v2_t1 teammin_t1 -1.0
 x38_v2_t1 slots_t1 -1.0
 x38_v2_t1 window_x38 1.0
 x38_v2_t1 bottleneck_x38 0.11633244771740033
 x39_v2_t1 obj 0.020009594860607
 x39_v2_t1 one_v2 1.0
 x39_v2_t1 teammax_t1 1.0
 x39_v2_t1 teammin_t1 -1.0
 x39_v2_t1 slots_t1 -1.0
 x39_v2_t1 window_x39 1.0
 x39_v2_t1 bottleneck_x39 0.12446572222821721
 x40_v2_t1 obj 0.03575574812730302
 x40_v2_t1 one_v2 1.0
 x40_v2_t1 teammax_t1 1.0
 x40_v2_t1 teammin_t1 -1.0
 x40_v2_t1 slots_t1 -1.0
 x40_v2_t1 window_x40 1.0
 x40_v2_t1 bottleneck_x40 0.12090011862255443
 x41_v2_t1 obj 0.052076973056768915
 x41_v2_t1 one_v2 1.0
 x41_v2_t1 teammax_t1 1.0
 x41_v2_t1 teammin_t1 -1.0
 x41_v2_t1 slots_t1 -1.0
 x41_v2_t1 window_x41 1.0
 x41_v2_t1 bottleneck_x41 0.13207021667406346
 x42_v0_t2 obj 0.04491601688089942
 x42_v0_t2 one_v0 1.0
 x42_v0_t2 teammax_t2 1.0
 x42_v0_t2 teammin_t2 -1.0
 x42_v0_t2 slots_t2 -1.0
 x42_v0_t2 window_x42 1.0
 x42_v0_t2 bottleneck_x42 0.4248231406414212
 x43_v0_t2 obj 0.06577412756925206
 x43_v0_t2 one_v0 1.0
 x43_v0_t2 teammax_t2 1.0
 x43_v0_t2 teammin_t2 -1.0
 x43_v0_t2 slots_t2 -1.0
 x43_v0_t2 window_x43 1.0
 x43_v0_t2 bottleneck_x43 0.40290922337128093
 x44_v0_t2 obj 0.048710928976249936
 x44_v0_t2 one_v0 1.0
 x44_v0_t2 teammax_t2 1.0
 x44_v0_t2 teammin_t2 -1.0
 x44_v0_t2 slots_t2 -1.0
 x44_v0_t2 window_x44 1.0
 x44_v0_t2 bottleneck_x44 0.4997175254076142
 x45_v0_t2 obj 0.0438387183885676
 x45_v0_t2 one_v0 1.0
 x45_v0_t2 teammax_t2 1.0
 x45_v0_t2 teammin_t2 -1.0
 x45_v0_t2 slots_t2 -1.0
 x45_v0_t2 window_x45 1.0
 x45_v0_t2 bottleneck_x45 0.4609481985724494
 x46_v0_t2 obj 0.04255044060931614
 x46_v0_t2 one_v0 1.0
 x46_v0_t2 teammax_t2 1.0
 x46_v0_t2 teammin_t2 -1.0
 x46_v0_t2 slots_t2 -1.0
 x46_v0_t2 window_x46 1.0
 x46_v0_t2 bottleneck_x46 0.4416970804349525
 x47_v0_t2 obj 0.05651501223496009
 x47_v0_t2 one_v0 1.0
 x47_v0_t2 teammax_t2 1.0
 x47_v0_t2 teammin_t2 -1.0
 x47_v0_t2 slots_t2 -1.0
 x47_v0_t2 window_x47 1.0
 x47_v0_t2 bottleneck_x47 0.42116864923100167
 x48_v0_t2 obj 0.09304679632802301
 x48_v0_t2 one_v0 1.0
 x48_v0_t2 teammax_t2 1.0
 x48_v0_t2 teammin_t2 -1.0
 x48_v0_t2 slots_t2 -1.0
 x48_v0_t2 window_x48 1.0
 x48_v0_t2 bottleneck_x48 0.4356909901454268
 x49_v1_t2 obj 0.040633412153803776
 x49_v1_t2 one_v1 1.0
 x49_v1_t2 teammax_t2 1.0
 x49_v1_t2 teammin_t2 -1.0
 x49_v1_t2 slots_t2 -1.0
 x49_v1_t2 window_x49 1.0
 x49_v1_t2 bottleneck_x49 0.2954938208542921
 x50_v1_t2 obj 0.0833740693343191
 x50_v1_t2 one_v1 1.0
 x50_v1_t2 teammax_t2 1.0
 x50_v1_t2 teammin_t2 -1.0
 x50_v1_t2 slots_t2 -1.0
 x50_v1_t2 window_x50 1.0
 x50_v1_t2 bottleneck_x50 0.2637552237600242
 x51_v1_t2 obj 0.12536570249759685
 x51_v1_t2 one_v1 1.0
 x51_v1_t2 teammax_t2 1.0
 x51_v1_t2 teammin_t2 -1.0
 x51_v1_t2 slots_t2 -1.0
 x51_v1_t2 window_x51 1.0
 x51_v1_t2 bottleneck_x51 0.37293039551612694
 x52_v1_t2 obj 0.2976513587830912
 x52_v1_t2 one_v1 1.0
 x52_v1_t2 teammax_t2 1.0
 x52_v1_t2 teammin_t2 -1.0
 x52_v1_t2 slots_t2 -1.0
 x52_v1_t2 window_x52 1.0
 x52_v1_t2 bottleneck_x52 0.2917333340567523
 x53_v1_t2 obj 0.10979296745400736
 x53_v1_t2 one_v1 1.0
 x53_v1_t2 teammax_t2 1.0
 x53_v1_t2 teammin_t2 -1.0
 x53_v1_t2 slots_t2 -1.0
 x53_v1_t2 window_x53 1.0
 x53_v1_t2 bottleneck_x53 0.28219376115052014
 x54_v1_t2 obj 0.07206370653629408
 x54_v1_t2 one_v1 1.0
 x54_v1_t2 teammax_t2 1.0
 x54_v1_t2 teammin_t2 -1.0
 x54_v1_t2 slots_t2 -1.0
 x54_v1_t2 window_x54 1.0
 x54_v1_t2 bottleneck_x54 0.2813828410118361
 x55_v1_t2 obj 0.035832437330246325
 x55_v1_t2 one_v1 1.0
 x55_v1_t2 teammax_t2 1.0
 x55_v1_t2 teammin_t2 -1.0
 x55_v1_t2 slots_t2 -1.0
 x55_v1_t2 window_x55 1.0
 x55_v1_t2 bottleneck_x55 0.31163115420358534
 x56_v1_t2 obj 0.03496966835804518
 x56_v1_t2 one_v1 1.0
 x56_v1_t2 teammax_t2 1.0
 x56_v1_t2 teammin_t2 -1.0
 x56_v1_t2 slots_t2 -1.0
 x56_v1_t2 window_x56 1.0
 x56_v1_t2 bottleneck_x56 0.32850874591217644
 x57_v1_t2 obj 0.03740093566448919
 x57_v1_t2 one_v1 1.0
 x57_v1_t2 teammax_t2 1.0
 x57_v1_t2 teammin_t2 -1.0
 x57_v1_t2 slots_t2 -1.0
 x57_v1_t2 window_x57 1.0
 x57_v1_t2 bottleneck_x57 0.3549273737380312
 x58_v1_t2 obj 0.04847596100966514
 x58_v1_t2 one_v1 1.0
 x58_v1_t2 teammax_t2 1.0
 x58_v1_t2 teammin_t2 -1.0
 x58_v1_t2 slots_t2 -1.0
 x58_v1_t2 window_x58 1.0
 x58_v1_t2 bottleneck_x58 0.3931566859324043
 x59_v2_t2 obj 0.10396939009175765
 x59_v2_t2 one_v2 1.0
 x59_v2_t2 teammax_t2 1.0
 x59_v2_t2 teammin_t2 -1.0
 x59_v2_t2 slots_t2 -1.0
 x59_v2_t2 window_x59 1.0
 x59_v2_t2 bottleneck_x59 0.43568410546963365
 x60_v2_t2 obj 0.11369087024515497
 x60_v2_t2 one_v2 1.0
 x60_v2_t2 teammax_t2 1.0
 x60_v2_t2 teammin_t2 -1.0
 x60_v2_t2 slots_t2 -1.0
 x60_v2_t2 window_x60 1.0
 x60_v2_t2 bottleneck_x60 0.4151045666111828
 x61_v2_t2 obj 0.09874393729306706
 x61_v2_t2 one_v2 1.0
 x61_v2_t2 teammax_t2 1.0
 x61_v2_t2 teammin_t2 -1.0
 x61_v2_t2 slots_t2 -1.0
 x61_v2_t2 window_x61 1.0
 x61_v2_t2 bottleneck_x61 0.44465518420840305
 x62_v2_t2 obj 0.11625990326621277
 x62_v2_t2 one_v2 1.0
 x62_v2_t2 teammax_t2 1.0
 x62_v2_t2 teammin_t2 -1.0
 x62_v2_t2 slots_t2 -1.0
 x62_v2_t2 window_x62 1.0
 x62_v2_t2 bottleneck_x62 0.43996555474903365
 x63_v2_t2 obj 0.13993711075505633
 x63_v2_t2 one_v2 1.0
 x63_v2_t2 teammax_t2 1.0
 x63_v2_t2 teammin_t2 -1.0
 x63_v2_t2 slots_t2 -1.0
 x63_v2_t2 window_x63 1.0
 x63_v2_t2 bottleneck_x63 0.4486366442334923
 x64_v2_t2 obj 0.1465062977777711
 x64_v2_t2 one_v2 1.0
 x64_v2_t2 teammax_t2 1.0
 x64_v2_t2 teammin_t2 -1.0
 x64_v2_t2 slots_t2 -1.0
 x64_v2_t2 window_x64 1.0
 x64_v2_t2 bottleneck_x64 0.5299493418089994
 x65_v2_t2 obj 0.13985793969357374
 x65_v2_t2 one_v2 1.0
 x65_v2_t2 teammax_t2 1.0
 x65_v2_t2 teammin_t2 -1.0
 x65_v2_t2 slots_t2 -1.0
 x65_v2_t2 window_x65 1.0
 x65_v2_t2 bottleneck_x65 0.5397620705525232
 x66_v0_t0 obj 0.30267044108156904
 x66_v0_t0 one_v0 1.0
 x66_v0_t0 teammax_t0 1.0
 x66_v0_t0 teammin_t0 -1.0
 x66_v0_t0 slots_t0 -1.0
 x66_v0_t0 window_x66 1.0
 x66_v0_t0 bottleneck_x66 0.7892304174306192
 x67_v0_t0 obj 0.30646683861808893
 x67_v0_t0 one_v0 1.0
 x67_v0_t0 teammax_t0 1.0
 x67_v0_t0 teammin_t0 -1.0
 x67_v0_t0 slots_t0 -1.0
 x67_v0_t0 window_x67 1.0
 x67_v0_t0 bottleneck_x67 0.7929911876161501
 x68_v0_t0 obj 0.30642465450655215
 x68_v0_t0 one_v0 1.0
 x68_v0_t0 teammax_t0 1.0
 x68_v0_t0 teammin_t0 -1.0
 x68_v0_t0 slots_t0 -1.0
 x68_v0_t0 window_x68 1.0
 x68_v0_t0 bottleneck_x68 0.7954131961559323
 x69_v0_t0 obj 0.30766372148687465
 x69_v0_t0 one_v0 1.0
 x69_v0_t0 teammax_t0 1.0
 x69_v0_t0 teammin_t0 -1.0
 x69_v0_t0 slots_t0 -1.0
 x69_v0_t0 window_x69 1.0
 x69_v0_t0 bottleneck_x69 0.7978848658470826
 x70_v0_t0 obj 0.29628809391019384
 x70_v0_t0 one_v0 1.0
 x70_v0_t0 teammax_t0 1.0
 x70_v0_t0 teammin_t0 -1.0
 x70_v0_t0 slots_t0 -1.0
 x70_v0_t0 window_x70 1.0
 x70_v0_t0 bottleneck_x70 0.8068075489289297
 x71_v1_t0 obj 0.3438379391405498
 x71_v1_t0 one_v1 1.0
 x71_v1_t0 teammax_t0 1.0
 x71_v1_t0 teammin_t0 -1.0
 x71_v1_t0 slots_t0 -1.0
 x71_v1_t0 window_x71 1.0
 x71_v1_t0 bottleneck_x71 0.6182970874099014
 x72_v1_t0 obj 0.34835176613278995
 x72_v1_t0 one_v1 1.0
 x72_v1_t0 teammax_t0 1.0
 x72_v1_t0 teammin_t0 -1.0
 x72_v1_t0 slots_t0 -1.0
 x72_v1_t0 window_x72 1.0
 x72_v1_t0 bottleneck_x72 0.6220578575954322
 x73_v1_t0 obj 0.34830161022064776
 x73_v1_t0 one_v1 1.0
 x73_v1_t0 teammax_t0 1.0
 x73_v1_t0 teammin_t0 -1.0
 x73_v1_t0 slots_t0 -1.0
 x73_v1_t0 window_x73 1.0
 x73_v1_t0 bottleneck_x73 0.6244798661352144
 x74_v1_t0 obj 0.3491152181688668
 x74_v1_t0 one_v1 1.0
 x74_v1_t0 teammax_t0 1.0
 x74_v1_t0 teammin_t0 -1.0
 x74_v1_t0 slots_t0 -1.0
 x74_v1_t0 window_x74 1.0
 x74_v1_t0 bottleneck_x74 0.6275953110340131
 x75_v1_t0 obj 0.33624947911789105
 x75_v1_t0 one_v1 1.0
 x75_v1_t0 teammax_t0 1.0
 x75_v1_t0 teammin_t0 -1.0
 x75_v1_t0 slots_t0 -1.0
 x75_v1_t0 window_x75 1.0
 x75_v1_t0 bottleneck_x75 0.6358742189082118
 x76_v2_t0 obj 0.354450436427702
 x76_v2_t0 one_v2 1.0
 x76_v2_t0 teammax_t0 1.0
 x76_v2_t0 teammin_t0 -1.0
 x76_v2_t0 slots_t0 -1.0
 x76_v2_t0 window_x76 1.0
 x76_v2_t0 bottleneck_x76 0.6331857082064437
 x77_v2_t0 obj 0.358350137298549
 x77_v2_t0 one_v2 1.0
 x77_v2_t0 teammax_t0 1.0
 x77_v2_t0 teammin_t0 -1.0
 x77_v2_t0 slots_t0 -1.0
 x77_v2_t0 window_x77 1.0
 x77_v2_t0 bottleneck_x77 0.6369464783919745
 x78_v2_t0 obj 0.35830680532003156
 x78_v2_t0 one_v2 1.0
 x78_v2_t0 teammax_t0 1.0
 x78_v2_t0 teammin_t0 -1.0
 x78_v2_t0 slots_t0 -1.0
 x78_v2_t0 window_x78 1.0
 x78_v2_t0 bottleneck_x78 0.6393684869317567
 x79_v2_t0 obj 0.3533747330434887
 x79_v2_t0 one_v2 1.0
 x79_v2_t0 teammax_t0 1.0
 x79_v2_t0 teammin_t0 -1.0
 x79_v2_t0 slots_t0 -1.0
 x79_v2_t0 window_x79 1.0
 x79_v2_t0 bottleneck_x79 0.6418448510154663
 x80_v2_t0 obj 0.34789441994554104
 x80_v2_t0 one_v2 1.0
 x80_v2_t0 teammax_t0 1.0
 x80_v2_t0 teammin_t0 -1.0
 x80_v2_t0 slots_t0 -1.0
 x80_v2_t0 window_x80 1.0
 x80_v2_t0 bottleneck_x80 0.6507628397047541
 x81_v0_t1 obj 0.07848905547928044
 x81_v0_t1 one_v0 1.0
 x81_v0_t1 teammax_t1 1.0
 x81_v0_t1 teammin_t1 -1.0
 x81_v0_t1 slots_t1 -1.0
 x81_v0_t1 window_x81 1.0
 x81_v0_t1 bottleneck_x81 0.3905959930203216
 x82_v0_t1 obj 0.08569402048919428
 x82_v0_t1 one_v0 1.0
 x82_v0_t1 teammax_t1 1.0
 x82_v0_t1 teammin_t1 -1.0
 x82_v0_t1 slots_t1 -1.0
 x82_v0_t1 window_x82 1.0
 x82_v0_t1 bottleneck_x82 0.39671281245684137
 x83_v0_t1 obj 0.08561239149775711
 x83_v0_t1 one_v0 1.0
 x83_v0_t1 teammax_t1 1.0
 x83_v0_t1 teammin_t1 -1.0
 x83_v0_t1 slots_t1 -1.0
 x83_v0_t1 window_x83 1.0
 x83_v0_t1 bottleneck_x83 0.48630446072910366
 x84_v0_t1 obj 0.11780157520718208
 x84_v0_t1 one_v0 1.0
 x84_v0_t1 teammax_t1 1.0
 x84_v0_t1 teammin_t1 -1.0
 x84_v0_t1 slots_t1 -1.0
 x84_v0_t1 window_x84 1.0
 x84_v0_t1 bottleneck_x84 0.5459011687835565
 x85_v0_t1 obj 0.11780157520718208
 x85_v0_t1 one_v0 1.0
 x85_v0_t1 teammax_t1 1.0
 x85_v0_t1 teammin_t1 -1.0
 x85_v0_t1 slots_t1 -1.0
 x85_v0_t1 window_x85 1.0
 x85_v0_t1 bottleneck_x85 0.5459011687835565
 x86_v1_t1 obj 0.10628904682548884
 x86_v1_t1 one_v1 1.0
 x86_v1_t1 teammax_t1 1.0
 x86_v1_t1 teammin_t1 -1.0
 x86_v1_t1 slots_t1 -1.0
 x86_v1_t1 window_x86 1.0
 x86_v1_t1 bottleneck_x86 0.1831782173779589
 x87_v1_t1 obj 0.07729156728271053
 x87_v1_t1 one_v1 1.0
 x87_v1_t1 teammax_t1 1.0
 x87_v1_t1 teammin_t1 -1.0
 x87_v1_t1 slots_t1 -1.0
 x87_v1_t1 window_x87 1.0
 x87_v1_t1 bottleneck_x87 0.2196626629996038
 x88_v1_t1 obj 0.07088444242435502
 x88_v1_t1 one_v1 1.0
 x88_v1_t1 teammax_t1 1.0
 x88_v1_t1 teammin_t1 -1.0
 x88_v1_t1 slots_t1 -1.0
 x88_v1_t1 window_x88 1.0
 x88_v1_t1 bottleneck_x88 0.2400984967414419
 x89_v1_t1 obj 0.07876367978889766
 x89_v1_t1 one_v1 1.0
 x89_v1_t1 teammax_t1 1.0
 x89_v1_t1 teammin_t1 -1.0
 x89_v1_t1 slots_t1 -1.0
 x89_v1_t1 window_x89 1.0
 x89_v1_t1 bottleneck_x89 0.2990905402920871
 x90_v1_t1 obj 0.12326809401644541
 x90_v1_t1 one_v1 1.0
 x90_v1_t1 teammax_t1 1.0
 x90_v1_t1 teammin_t1 -1.0
 x90_v1_t1 slots_t1 -1.0
 x90_v1_t1 window_x90 1.0
 x90_v1_t1 bottleneck_x90 0.3750140421866275
 x91_v2_t1 obj 0.03575524696644229
 x91_v2_t1 one_v2 1.0
 x91_v2_t1 teammax_t1 1.0
 x91_v2_t1 teammin_t1 -1.0
 x91_v2_t1 slots_t1 -1.0
 x91_v2_t1 window_x91 1.0
 x91_v2_t1 bottleneck_x91 0.11115863977944146
 x92_v2_t1 obj 0.020658570688280066
 x92_v2_t1 one_v2 1.0
 x92_v2_t1 teammax_t1 1.0
 x92_v2_t1 teammin_t1 -1.0
 x92_v2_t1 slots_t1 -1.0
 x92_v2_t1 window_x92 1.0
 x92_v2_t1 bottleneck_x92 0.2150500884095671
 x93_v2_t1 obj 0.01982452159436512
 x93_v2_t1 one_v2 1.0
 x93_v2_t1 teammax_t1 1.0
 x93_v2_t1 teammin_t1 -1.0
 x93_v2_t1 slots_t1 -1.0
 x93_v2_t1 window_x93 1.0
 x93_v2_t1 bottleneck_x93 0.22681365685364438
 x94_v2_t1 obj 0.0201648803576899
 x94_v2_t1 one_v2 1.0
 x94_v2_t1 teammax_t1 1.0
 x94_v2_t1 teammin_t1 -1.0
 x94_v2_t1 slots_t1 -1.0
 x94_v2_t1 window_x94 1.0
 x94_v2_t1 bottleneck_x94 0.2298623717080953
 x95_v2_t1 obj 0.019824521594365124
 x95_v2_t1 one_v2 1.0
 x95_v2_t1 teammax_t1 1.0
 x95_v2_t1 teammin_t1 -1.0
 x95_v2_t1 slots_t1 -1.0
 x95_v2_t1 window_x95 1.0
 x95_v2_t1 bottleneck_x95 0.22681365685364438
 x96_v0_t2 obj 0.08556458309745386
 x96_v0_t2 one_v0 1.0
 x96_v0_t2 teammax_t2 1.0
 x96_v0_t2 teammin_t2 -1.0
 x96_v0_t2 slots_t2 -1.0
 x96_v0_t2 window_x96 1.0
 x96_v0_t2 bottleneck_x96 0.400401644487865
 x97_v0_t2 obj 0.04482351109989391
 x97_v0_t2 one_v0 1.0
 x97_v0_t2 teammax_t2 1.0
 x97_v0_t2 teammin_t2 -1.0
 x97_v0_t2 slots_t2 -1.0
 x97_v0_t2 window_x97 1.0
 x97_v0_t2 bottleneck_x97 0.5072454780485809
 x98_v0_t2 obj 0.04474188210845675
 x98_v0_t2 one_v0 1.0
 x98_v0_t2 teammax_t2 1.0
 x98_v0_t2 teammin_t2 -1.0
 x98_v0_t2 slots_t2 -1.0
 x98_v0_t2 window_x98 1.0
 x98_v0_t2 bottleneck_x98 0.5968371263208431
 x99_v0_t2 obj 0.04924257647582384
 x99_v0_t2 one_v0 1.0
 x99_v0_t2 teammax_t2 1.0
 x99_v0_t2 teammin_t2 -1.0
 x99_v0_t2 slots_t2 -1.0
 x99_v0_t2 window_x99 1.0
 x99_v0_t2 bottleneck_x99 0.5875551618917016
 x100_v0_t2 obj 0.05553636829484339
 x100_v0_t2 one_v0 1.0
 x100_v0_t2 teammax_t2 1.0
 x100_v0_t2 teammin_t2 -1.0
 x100_v0_t2 slots_t2 -1.0
 x100_v0_t2 window_x100 1.0
 x100_v0_t2 bottleneck_x100 0.5912420550884492
 x101_v1_t2 obj 0.0365429497617552
 x101_v1_t2 one_v1 1.0
 x101_v1_t2 teammax_t2 1.0
 x101_v1_t2 teammin_t2 -1.0
 x101_v1_t2 slots_t2 -1.0
 x101_v1_t2 window_x101 1.0
 x101_v1_t2 bottleneck_x101 0.4028523988158363
 x102_v1_t2 obj 0.04359423955152044
 x102_v1_t2 one_v1 1.0
 x102_v1_t2 teammax_t2 1.0
 x102_v1_t2 teammin_t2 -1.0
 x102_v1_t2 slots_t2 -1.0
 x102_v1_t2 window_x102 1.0
 x102_v1_t2 bottleneck_x102 0.4407445588095695
 x103_v1_t2 obj 0.041797114106364816
 x103_v1_t2 one_v1 1.0
 x103_v1_t2 teammax_t2 1.0
 x103_v1_t2 teammin_t2 -1.0
 x103_v1_t2 slots_t2 -1.0
 x103_v1_t2 window_x103 1.0
 x103_v1_t2 bottleneck_x103 0.48316208265895716
 x104_v1_t2 obj 0.49298221863986946
 x104_v1_t2 one_v1 1.0
 x104_v1_t2 teammax_t2 1.0
 x104_v1_t2 teammin_t2 -1.0
 x104_v1_t2 slots_t2 -1.0
 x104_v1_t2 window_x104 1.0
 x104_v1_t2 bottleneck_x104 0.25328805913112357
 x105_v1_t2 obj 0.041797114106364816
 x105_v1_t2 one_v1 1.0
 x105_v1_t2 teammax_t2 1.0
 x105_v1_t2 teammin_t2 -1.0
 x105_v1_t2 slots_t2 -1.0
 x105_v1_t2 window_x105 1.0
 x105_v1_t2 bottleneck_x105 0.48316208265895716
 x106_v2_t2 obj 0.17346832702075118
 x106_v2_t2 one_v2 1.0
 x106_v2_t2 teammax_t2 1.0
 x106_v2_t2 teammin_t2 -1.0
 x106_v2_t2 slots_t2 -1.0
 x106_v2_t2 window_x106 1.0
 x106_v2_t2 bottleneck_x106 0.5441926440957662
 x107_v2_t2 obj 0.09828096403036564
 x107_v2_t2 one_v2 1.0
 x107_v2_t2 teammax_t2 1.0
 x107_v2_t2 teammin_t2 -1.0
 x107_v2_t2 slots_t2 -1.0
 x107_v2_t2 window_x107 1.0
 x107_v2_t2 bottleneck_x107 0.6548493419631175
 x108_v2_t2 obj 0.09778727369977547
 x108_v2_t2 one_v2 1.0
 x108_v2_t2 teammax_t2 1.0
 x108_v2_t2 teammin_t2 -1.0
 x108_v2_t2 slots_t2 -1.0
 x108_v2_t2 window_x108 1.0
 x108_v2_t2 bottleneck_x108 0.6696616252616457
 x109_v2_t2 obj 0.12921643672066072
 x109_v2_t2 one_v2 1.0
 x109_v2_t2 teammax_t2 1.0
 x109_v2_t2 teammin_t2 -1.0
 x109_v2_t2 slots_t2 -1.0
 x109_v2_t2 window_x109 1.0
 x109_v2_t2 bottleneck_x109 0.6592166716821979
 x110_v2_t2 obj 0.17807841297908242
 x110_v2_t2 one_v2 1.0
 x110_v2_t2 teammax_t2 1.0
 x110_v2_t2 teammin_t2 -1.0
 x110_v2_t2 slots_t2 -1.0
 x110_v2_t2 window_x110 1.0
 x110_v2_t2 bottleneck_x110 0.6313611618150102
 y0 obj -5.0
 y0 teammax_t0 -3.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -3.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.5
 y2 teammax_t2 -3.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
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
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 z_t1_3 obj -0.3333333333333333
 z_t1_3 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x39 -1.0
 tot_t1_0 window_x40 -1.0
 tot_t1_0 window_x41 -1.0
 tot_t1_0 window_x81 -1.0
 tot_t1_0 window_x82 -1.0
 tot_t1_0 window_x83 -1.0
 tot_t1_0 window_x84 -1.0
 tot_t1_0 window_x85 -1.0
 tot_t1_0 window_x86 -1.0
 tot_t1_0 window_x87 -1.0
 tot_t1_0 window_x88 -1.0
 tot_t1_0 window_x89 -1.0
 tot_t1_0 window_x90 -1.0
 tot_t1_0 window_x91 -1.0
 tot_t1_0 window_x92 -1.0
 tot_t1_0 window_x93 -1.0
 tot_t1_0 window_x94 -1.0
 tot_t1_0 window_x95 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t2_1 obj -1.0
 z_t2_1 slots_t2 1.0
 z_t2_2 obj -0.5
 z_t2_2 slots_t2 1.0
 z_t2_3 obj -0.3333333333333333
 z_t2_3 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
 tot_t2_0 window_x42 -1.0
 tot_t2_0 window_x43 -1.0
 tot_t2_0 window_x44 -1.0
 tot_t2_0 window_x45 -1.0
 tot_t2_0 window_x46 -1.0
 tot_t2_0 window_x47 -1.0
 tot_t2_0 window_x48 -1.0
 tot_t2_0 window_x49 -1.0
 tot_t2_0 window_x50 -1.0
 tot_t2_0 window_x51 -1.0
 tot_t2_0 window_x52 -1.0
 tot_t2_0 window_x53 -1.0
 tot_t2_0 window_x54 -1.0
 tot_t2_0 window_x55 -1.0
 tot_t2_0 window_x56 -1.0
 tot_t2_0 window_x57 -1.0
 tot_t2_0 window_x58 -1.0
 tot_t2_0 window_x59 -1.0
 tot_t2_0 window_x60 -1.0
 tot_t2_0 window_x61 -1.0
 tot_t2_0 window_x62 -1.0
 tot_t2_0 window_x63 -1.0
 tot_t2_0 window_x64 -1.0
 tot_t2_0 window_x65 -1.0
 tot_t2_0 window_x96 -1.0
 tot_t2_0 window_x97 -1.0
 tot_t2_0 window_x98 -1.0
 tot_t2_0 window_x99 -1.0
 tot_t2_0 window_x100 -1.0
 tot_t2_0 window_x101 -1.0
 tot_t2_0 window_x102 -1.0
 tot_t2_0 window_x103 -1.0
 tot_t2_0 window_x104 -1.0
 tot_t2_0 window_x105 -1.0
 tot_t2_0 window_x106 -1.0
 tot_t2_0 window_x107 -1.0
 tot_t2_0 window_x108 -1.0
 tot_t2_0 window_x109 -1.0
 tot_t2_0 window_x110 -1.0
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
 bottleneck bottleneck_x82 -1.0
 bottleneck bottleneck_x83 -1.0
 bottleneck bottleneck_x84 -1.0
 bottleneck bottleneck_x85 -1.0
 bottleneck bottleneck_x86 -1.0
 bottleneck bottleneck_x87 -1.0
 bottleneck bottleneck_x88 -1.0
 bottleneck bottleneck_x89 -1.0
 bottleneck bottleneck_x90 -1.0
 bottleneck bottleneck_x91 -1.0
 bottleneck bottleneck_x92 -1.0
 bottleneck bottleneck_x93 -1.0
 bottleneck bottleneck_x94 -1.0
 bottleneck bottleneck_x95 -1.0
 bottleneck bottleneck_x96 -1.0
 bottleneck bottleneck_x97 -1.0
 bottleneck bottleneck_x98 -1.0
 bottleneck bottleneck_x99 -1.0
 bottleneck bottleneck_x100 -1.0
 bottleneck bottleneck_x101 -1.0
 bottleneck bottleneck_x102 -1.0
 bottleneck bottleneck_x103 -1.0
 bottleneck bottleneck_x104 -1.0
 bottleneck bottleneck_x105 -1.0
 bottleneck bottleneck_x106 -1.0
 bottleneck bottleneck_x107 -1.0
 bottleneck bottleneck_x108 -1.0
 bottleneck bottleneck_x109 -1.0
 bottleneck bottleneck_x110 -1.0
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
 BV bnd x15_v1_t0
 BV bnd x16_v1_t0
 BV bnd x17_v1_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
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
 BV bnd x38_v2_t1
 BV bnd x39_v2_t1
 BV bnd x40_v2_t1
 BV bnd x41_v2_t1
 BV bnd x42_v0_t2
 BV bnd x43_v0_t2
 BV bnd x44_v0_t2
 BV bnd x45_v0_t2
 BV bnd x46_v0_t2
 BV bnd x47_v0_t2
 BV bnd x48_v0_t2
 BV bnd x49_v1_t2
 BV bnd x50_v1_t2
 BV bnd x51_v1_t2
 BV bnd x52_v1_t2
 BV bnd x53_v1_t2
 BV bnd x54_v1_t2
 BV bnd x55_v1_t2
 BV bnd x56_v1_t2
 BV bnd x57_v1_t2
 BV bnd x58_v1_t2
 BV bnd x59_v2_t2
 BV bnd x60_v2_t2
 BV bnd x61_v2_t2
 BV bnd x62_v2_t2
 BV bnd x63_v2_t2
 BV bnd x64_v2_t2
 BV bnd x65_v2_t2
 BV bnd x66_v0_t0
 BV bnd x67_v0_t0
 BV bnd x68_v0_t0
 BV bnd x69_v0_t0
 BV bnd x70_v0_t0
 BV bnd x71_v1_t0
 BV bnd x72_v1_t0
 BV bnd x73_v1_t0
 BV bnd x74_v1_t0
 BV bnd x75_v1_t0
 BV bnd x76_v2_t0
 BV bnd x77_v2_t0
 BV bnd x78_v2_t0
 BV bnd x79_v2_t0
 BV bnd x80_v2_t0
 BV bnd x81_v0_t1
 BV bnd x82_v0_t1
 BV bnd x83_v0_t1
 BV bnd x84_v0_t1
 BV bnd x85_v0_t1
 BV bnd x86_v1_t1
 BV bnd x87_v1_t1
 BV bnd x88_v1_t1
 BV bnd x89_v1_t1
 BV bnd x90_v1_t1
 BV bnd x91_v2_t1
 BV bnd x92_v2_t1
 BV bnd x93_v2_t1
 BV bnd x94_v2_t1
 BV bnd x95_v2_t1
 BV bnd x96_v0_t2
 BV bnd x97_v0_t2
 BV bnd x98_v0_t2
 BV bnd x99_v0_t2
 BV bnd x100_v0_t2
 BV bnd x101_v1_t2
 BV bnd x102_v1_t2
 BV bnd x103_v1_t2
 BV bnd x104_v1_t2
 BV bnd x105_v1_t2
 BV bnd x106_v2_t2
 BV bnd x107_v2_t2
 BV bnd x108_v2_t2
 BV bnd x109_v2_t2
 BV bnd x110_v2_t2
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 LO bnd y2 1.0
 UP bnd y2 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 BV bnd tot_t2_0
ENDATA
