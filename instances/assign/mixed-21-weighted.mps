NAME mixed-21-weighted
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
 L window_x115
 L window_x116
 L window_x117
 L window_x118
 L window_x119
 L window_x120
 L window_x121
 L window_x122
 L window_x123
 L window_x124
 L window_x125
 L window_x126
 L window_x127
 L window_x128
 L window_x129
 L window_x130
 L window_x131
 L window_x132
 L window_x133
 L window_x134
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x135
 L window_x136
 L window_x137
 L window_x138
 L window_x139
 L window_x140
 L window_x141
 L window_x142
 L window_x143
 L window_x144
 L window_x145
 L window_x146
 L window_x147
 L window_x148
 L window_x149
 L window_x150
 L window_x151
 L window_x152
 L window_x153
 L window_x154
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
 L window_x77
 L window_x78
 L window_x79
 L window_x80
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
 L window_x111
 L window_x112
 L window_x113
 L window_x114
 L window_x155
 L window_x156
 L window_x157
 L window_x158
 L window_x159
 L window_x160
 L window_x161
 L window_x162
 L window_x163
 L window_x164
 L window_x165
 L window_x166
 L window_x167
 L window_x168
 L window_x169
 L window_x170
 L window_x171
 L window_x172
 L window_x173
 L window_x174
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.4169849547443788
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.4055202226463607
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.43142841576932184
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.4167787136422551
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.43128348968876695
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.4465010395166676
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.47424711778912787
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.5956323210905289
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v1_t0 obj 0.4250109702819983
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.40067800414495536
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.41830023092636054
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.41957028166795596
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.42656472864575
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.4426497143676679
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.6490631251445327
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 0.5186928913145497
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 0.46452221168912033
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v1_t0 obj 0.4423695906852801
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x18_v2_t0 obj 0.3885831309271857
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.3610668405824748
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.746599388223689
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.4634727131610835
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 0.4099696662542682
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 0.39238527052363315
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v2_t0 obj 0.38597315981742786
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x25_v2_t0 obj 0.4092124867564447
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x26_v2_t0 obj 0.4385343846789022
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x27_v2_t0 obj 0.4914436112764716
 x27_v2_t0 one_v2 1.0
 x27_v2_t0 teammax_t0 1.0
 x27_v2_t0 teammin_t0 -1.0
 x27_v2_t0 slots_t0 -1.0
 x27_v2_t0 window_x27 1.0
 x28_v3_t0 obj 0.3892212195914764
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.3681608238395292
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 0.41742837715344216
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v3_t0 obj 0.39800856652355004
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v3_t0 obj 0.3916995054929766
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x33_v3_t0 obj 0.398187626856357
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x34_v3_t0 obj 0.40928358425860223
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x35_v3_t0 obj 0.42858751711526116
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x36_v3_t0 obj 0.46858300478389364
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x37_v3_t0 obj 0.45906180112011946
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x38_v0_t1 obj 1.0423129687203032
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x39_v0_t1 obj 0.9242167032401809
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x40_v0_t1 obj 1.0495445982545284
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x41_v0_t1 obj 1.0370280020507374
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x42_v0_t1 obj 1.0636897776039367
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x43_v0_t1 obj 1.0839840851831446
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x44_v0_t1 obj 1.1223073936809058
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x45_v0_t1 obj 0.9396760434757712
 x45_v0_t1 one_v0 1.0
 x45_v0_t1 teammax_t1 1.0
 x45_v0_t1 teammin_t1 -1.0
 x45_v0_t1 slots_t1 -1.0
 x45_v0_t1 window_x45 1.0
 x46_v0_t1 obj 0.9179733349342833
 x46_v0_t1 one_v0 1.0
 x46_v0_t1 teammax_t1 1.0
 x46_v0_t1 teammin_t1 -1.0
 x46_v0_t1 slots_t1 -1.0
 x46_v0_t1 window_x46 1.0
 x47_v0_t1 obj 0.9424874123905916
 x47_v0_t1 one_v0 1.0
 x47_v0_t1 teammax_t1 1.0
 x47_v0_t1 teammin_t1 -1.0
 x47_v0_t1 slots_t1 -1.0
 x47_v0_t1 window_x47 1.0
 x48_v1_t1 obj 0.6477578412281271
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x49_v1_t1 obj 0.6405546474451901
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x50_v1_t1 obj 0.6855948189844611
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x51_v1_t1 obj 0.7236829066839878
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x52_v1_t1 obj 0.7995979927108757
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x53_v1_t1 obj 0.668440993788616
 x53_v1_t1 one_v1 1.0
 x53_v1_t1 teammax_t1 1.0
 x53_v1_t1 teammin_t1 -1.0
 x53_v1_t1 slots_t1 -1.0
 x53_v1_t1 window_x53 1.0
 x54_v1_t1 obj 0.6491623119796034
 x54_v1_t1 one_v1 1.0
 x54_v1_t1 teammax_t1 1.0
 x54_v1_t1 teammin_t1 -1.0
 x54_v1_t1 slots_t1 -1.0
 x54_v1_t1 window_x54 1.0
 x55_v1_t1 obj 0.6447970060316857
 x55_v1_t1 one_v1 1.0
 x55_v1_t1 teammax_t1 1.0
 x55_v1_t1 teammin_t1 -1.0
 x55_v1_t1 slots_t1 -1.0
 x55_v1_t1 window_x55 1.0
 x56_v1_t1 obj 0.665633868508153
 x56_v1_t1 one_v1 1.0
 x56_v1_t1 teammax_t1 1.0
 x56_v1_t1 teammin_t1 -1.0
 x56_v1_t1 slots_t1 -1.0
 x56_v1_t1 window_x56 1.0
 x57_v2_t1 obj 0.6418138883281999
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x58_v2_t1 obj 0.6400114158668153
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x59_v2_t1 obj 0.7982652572752655
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x60_v2_t1 obj 0.8466617343439995
 x60_v2_t1 one_v2 1.0
 x60_v2_t1 teammax_t1 1.0
 x60_v2_t1 teammin_t1 -1.0
 x60_v2_t1 slots_t1 -1.0
 x60_v2_t1 window_x60 1.0
 x61_v2_t1 obj 0.715164097423493
 x61_v2_t1 one_v2 1.0
 x61_v2_t1 teammax_t1 1.0
 x61_v2_t1 teammin_t1 -1.0
 x61_v2_t1 slots_t1 -1.0
 x61_v2_t1 window_x61 1.0
 x62_v2_t1 obj 0.6735946303929733
 x62_v2_t1 one_v2 1.0
 x62_v2_t1 teammax_t1 1.0
 x62_v2_t1 teammin_t1 -1.0
 x62_v2_t1 slots_t1 -1.0
 x62_v2_t1 window_x62 1.0
 x63_v2_t1 obj 0.6521909300040396
 x63_v2_t1 one_v2 1.0
 x63_v2_t1 teammax_t1 1.0
 x63_v2_t1 teammin_t1 -1.0
 x63_v2_t1 slots_t1 -1.0
 x63_v2_t1 window_x63 1.0
 x64_v2_t1 obj 0.6430702401754292
 x64_v2_t1 one_v2 1.0
 x64_v2_t1 teammax_t1 1.0
 x64_v2_t1 teammin_t1 -1.0
 x64_v2_t1 slots_t1 -1.0
 x64_v2_t1 window_x64 1.0
 x65_v2_t1 obj 0.6557463106651663
 x65_v2_t1 one_v2 1.0
 x65_v2_t1 teammax_t1 1.0
 x65_v2_t1 teammin_t1 -1.0
 x65_v2_t1 slots_t1 -1.0
 x65_v2_t1 window_x65 1.0
 x66_v2_t1 obj 0.6979126168968299
 x66_v2_t1 one_v2 1.0
 x66_v2_t1 teammax_t1 1.0
 x66_v2_t1 teammin_t1 -1.0
 x66_v2_t1 slots_t1 -1.0
 x66_v2_t1 window_x66 1.0
 x67_v2_t1 obj 1.088460110377274
 x67_v2_t1 one_v2 1.0
 x67_v2_t1 teammax_t1 1.0
 x67_v2_t1 teammin_t1 -1.0
 x67_v2_t1 slots_t1 -1.0
 x67_v2_t1 window_x67 1.0
 x68_v2_t1 obj 0.7475440540596977
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x69_v3_t1 obj 0.5975629230210711
 x69_v3_t1 one_v3 1.0
 x69_v3_t1 teammax_t1 1.0
 x69_v3_t1 teammin_t1 -1.0
 x69_v3_t1 slots_t1 -1.0
 x69_v3_t1 window_x69 1.0
 x70_v3_t1 obj 0.5926873312059945
 x70_v3_t1 one_v3 1.0
 x70_v3_t1 teammax_t1 1.0
 x70_v3_t1 teammin_t1 -1.0
 x70_v3_t1 slots_t1 -1.0
 x70_v3_t1 window_x70 1.0
 x71_v3_t1 obj 0.7975335046050546
 x71_v3_t1 one_v3 1.0
 x71_v3_t1 teammax_t1 1.0
 x71_v3_t1 teammin_t1 -1.0
 x71_v3_t1 slots_t1 -1.0
 x71_v3_t1 window_x71 1.0
 x72_v3_t1 obj 0.6845135920271396
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x73_v3_t1 obj 0.6316759525247692
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x74_v3_t1 obj 0.6091147003160455
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x75_v3_t1 obj 0.613824894966877
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x76_v3_t1 obj 0.668921050804662
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x77_v0_t2 obj 0.7124091932717643
 x77_v0_t2 one_v0 1.0
 x77_v0_t2 teammax_t2 1.0
 x77_v0_t2 teammin_t2 -1.0
 x77_v0_t2 slots_t2 -1.0
 x77_v0_t2 window_x77 1.0
 x78_v0_t2 obj 0.6781292025067656
 x78_v0_t2 one_v0 1.0
 x78_v0_t2 teammax_t2 1.0
 x78_v0_t2 teammin_t2 -1.0
 x78_v0_t2 slots_t2 -1.0
 x78_v0_t2 window_x78 1.0
 x79_v0_t2 obj 0.720171881963058
 x79_v0_t2 one_v0 1.0
 x79_v0_t2 teammax_t2 1.0
 x79_v0_t2 teammin_t2 -1.0
 x79_v0_t2 slots_t2 -1.0
 x79_v0_t2 window_x79 1.0
 x80_v0_t2 obj 0.7075222944325421
 x80_v0_t2 one_v0 1.0
 x80_v0_t2 teammax_t2 1.0
 x80_v0_t2 teammin_t2 -1.0
 x80_v0_t2 slots_t2 -1.0
 x80_v0_t2 window_x80 1.0
 x81_v0_t2 obj 0.7324012755893844
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x82_v0_t2 obj 0.7513977035626853
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x83_v0_t2 obj 0.7860093618873021
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x84_v0_t2 obj 0.6682875325542005
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x85_v1_t2 obj 0.4392122948168107
 x85_v1_t2 one_v1 1.0
 x85_v1_t2 teammax_t2 1.0
 x85_v1_t2 teammin_t2 -1.0
 x85_v1_t2 slots_t2 -1.0
 x85_v1_t2 window_x85 1.0
 x86_v1_t2 obj 0.4687042879957515
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x87_v1_t2 obj 0.44325307424798144
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x88_v1_t2 obj 0.45464962392925357
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x89_v1_t2 obj 0.4738751944606465
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x90_v1_t2 obj 0.5082964160468253
 x90_v1_t2 one_v1 1.0
 x90_v1_t2 teammax_t2 1.0
 x90_v1_t2 teammin_t2 -1.0
 x90_v1_t2 slots_t2 -1.0
 x90_v1_t2 window_x90 1.0
 x91_v1_t2 obj 0.6164956297789539
 x91_v1_t2 one_v1 1.0
 x91_v1_t2 teammax_t2 1.0
 x91_v1_t2 teammin_t2 -1.0
 x91_v1_t2 slots_t2 -1.0
 x91_v1_t2 window_x91 1.0
 x92_v1_t2 obj 0.5023216657628053
 x92_v1_t2 one_v1 1.0
 x92_v1_t2 teammax_t2 1.0
 x92_v1_t2 teammin_t2 -1.0
 x92_v1_t2 slots_t2 -1.0
 x92_v1_t2 window_x92 1.0
 x93_v1_t2 obj 0.4719657283816135
 x93_v1_t2 one_v1 1.0
 x93_v1_t2 teammax_t2 1.0
 x93_v1_t2 teammin_t2 -1.0
 x93_v1_t2 slots_t2 -1.0
 x93_v1_t2 window_x93 1.0
 x94_v1_t2 obj 0.460369157331662
 x94_v1_t2 one_v1 1.0
 x94_v1_t2 teammax_t2 1.0
 x94_v1_t2 teammin_t2 -1.0
 x94_v1_t2 slots_t2 -1.0
 x94_v1_t2 window_x94 1.0
 x95_v1_t2 obj 0.44234588566069555
 x95_v1_t2 one_v1 1.0
 x95_v1_t2 teammax_t2 1.0
 x95_v1_t2 teammin_t2 -1.0
 x95_v1_t2 slots_t2 -1.0
 x95_v1_t2 window_x95 1.0
 x96_v2_t2 obj 0.2917504580008474
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x97_v2_t2 obj 0.30055549778557406
 x97_v2_t2 one_v2 1.0
 x97_v2_t2 teammax_t2 1.0
 x97_v2_t2 teammin_t2 -1.0
 x97_v2_t2 slots_t2 -1.0
 x97_v2_t2 window_x97 1.0
 x98_v2_t2 obj 0.315218120898014
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x99_v2_t2 obj 0.3443586550384595
 x99_v2_t2 one_v2 1.0
 x99_v2_t2 teammax_t2 1.0
 x99_v2_t2 teammin_t2 -1.0
 x99_v2_t2 slots_t2 -1.0
 x99_v2_t2 window_x99 1.0
 x100_v2_t2 obj 0.4254111719665188
 x100_v2_t2 one_v2 1.0
 x100_v2_t2 teammax_t2 1.0
 x100_v2_t2 teammin_t2 -1.0
 x100_v2_t2 slots_t2 -1.0
 x100_v2_t2 window_x100 1.0
 x101_v2_t2 obj 0.4630466329739932
 x101_v2_t2 one_v2 1.0
 x101_v2_t2 teammax_t2 1.0
 x101_v2_t2 teammin_t2 -1.0
 x101_v2_t2 slots_t2 -1.0
 x101_v2_t2 window_x101 1.0
 x102_v2_t2 obj 0.501755154187088
 x102_v2_t2 one_v2 1.0
 x102_v2_t2 teammax_t2 1.0
 x102_v2_t2 teammin_t2 -1.0
 x102_v2_t2 slots_t2 -1.0
 x102_v2_t2 window_x102 1.0
 x103_v2_t2 obj 0.3696132109382974
 x103_v2_t2 one_v2 1.0
 x103_v2_t2 teammax_t2 1.0
 x103_v2_t2 teammin_t2 -1.0
 x103_v2_t2 slots_t2 -1.0
 x103_v2_t2 window_x103 1.0
 x104_v2_t2 obj 0.32077606244345186
 x104_v2_t2 one_v2 1.0
 x104_v2_t2 teammax_t2 1.0
 x104_v2_t2 teammin_t2 -1.0
 x104_v2_t2 slots_t2 -1.0
 x104_v2_t2 window_x104 1.0
 x105_v2_t2 obj 0.2990234043436962
 x105_v2_t2 one_v2 1.0
 x105_v2_t2 teammax_t2 1.0
 x105_v2_t2 teammin_t2 -1.0
 x105_v2_t2 slots_t2 -1.0
 x105_v2_t2 window_x105 1.0
 x106_v3_t2 obj 0.3524358215184567
 x106_v3_t2 one_v3 1.0
 x106_v3_t2 teammax_t2 1.0
 x106_v3_t2 teammin_t2 -1.0
 x106_v3_t2 slots_t2 -1.0
 x106_v3_t2 window_x106 1.0
 x107_v3_t2 obj 0.3557687161667848
 x107_v3_t2 one_v3 1.0
 x107_v3_t2 teammax_t2 1.0
 x107_v3_t2 teammin_t2 -1.0
 x107_v3_t2 slots_t2 -1.0
 x107_v3_t2 window_x107 1.0
 x108_v3_t2 obj 0.3600374761744474
 x108_v3_t2 one_v3 1.0
 x108_v3_t2 teammax_t2 1.0
 x108_v3_t2 teammin_t2 -1.0
 x108_v3_t2 slots_t2 -1.0
 x108_v3_t2 window_x108 1.0
 x109_v3_t2 obj 0.3813655599469713
 x109_v3_t2 one_v3 1.0
 x109_v3_t2 teammax_t2 1.0
 x109_v3_t2 teammin_t2 -1.0
 x109_v3_t2 slots_t2 -1.0
 x109_v3_t2 window_x109 1.0
 x110_v3_t2 obj 0.41582883293579165
 x110_v3_t2 one_v3 1.0
 x110_v3_t2 teammax_t2 1.0
 x110_v3_t2 teammin_t2 -1.0
 x110_v3_t2 slots_t2 -1.0
 x110_v3_t2 window_x110 1.0
 x111_v3_t2 obj 0.4855343372303493
 x111_v3_t2 one_v3 1.0
 x111_v3_t2 teammax_t2 1.0
 x111_v3_t2 teammin_t2 -1.0
 x111_v3_t2 slots_t2 -1.0
 x111_v3_t2 window_x111 1.0
 x112_v3_t2 obj 0.4596648328719015
 x112_v3_t2 one_v3 1.0
 x112_v3_t2 teammax_t2 1.0
 x112_v3_t2 teammin_t2 -1.0
 x112_v3_t2 slots_t2 -1.0
 x112_v3_t2 window_x112 1.0
 x113_v3_t2 obj 0.4003499991551692
 x113_v3_t2 one_v3 1.0
 x113_v3_t2 teammax_t2 1.0
 x113_v3_t2 teammin_t2 -1.0
 x113_v3_t2 slots_t2 -1.0
 x113_v3_t2 window_x113 1.0
 x114_v3_t2 obj 0.4273510602963991
 x114_v3_t2 one_v3 1.0
 x114_v3_t2 teammax_t2 1.0
 x114_v3_t2 teammin_t2 -1.0
 x114_v3_t2 slots_t2 -1.0
 x114_v3_t2 window_x114 1.0
 x115_v0_t0 obj 0.5025031367887756
 x115_v0_t0 one_v0 1.0
 x115_v0_t0 teammax_t0 1.0
 x115_v0_t0 teammin_t0 -1.0
 x115_v0_t0 slots_t0 -1.0
 x115_v0_t0 window_x115 1.0
 x116_v0_t0 obj 0.545251216903728
 x116_v0_t0 one_v0 1.0
 x116_v0_t0 teammax_t0 1.0
 x116_v0_t0 teammin_t0 -1.0
 x116_v0_t0 slots_t0 -1.0
 x116_v0_t0 window_x116 1.0
 x117_v0_t0 obj 0.5443995744309669
 x117_v0_t0 one_v0 1.0
 x117_v0_t0 teammax_t0 1.0
 x117_v0_t0 teammin_t0 -1.0
 x117_v0_t0 slots_t0 -1.0
 x117_v0_t0 window_x117 1.0
 x118_v0_t0 obj 0.7049082787926354
 x118_v0_t0 one_v0 1.0
 x118_v0_t0 teammax_t0 1.0
 x118_v0_t0 teammin_t0 -1.0
 x118_v0_t0 slots_t0 -1.0
 x118_v0_t0 window_x118 1.0
 x119_v0_t0 obj 0.7040566363198745
 x119_v0_t0 one_v0 1.0
 x119_v0_t0 teammax_t0 1.0
 x119_v0_t0 teammin_t0 -1.0
 x119_v0_t0 slots_t0 -1.0
 x119_v0_t0 window_x119 1.0
 x120_v1_t0 obj 0.5859452937489044
 x120_v1_t0 one_v1 1.0
 x120_v1_t0 teammax_t0 1.0
 x120_v1_t0 teammin_t0 -1.0
 x120_v1_t0 slots_t0 -1.0
 x120_v1_t0 window_x120 1.0
 x121_v1_t0 obj 0.5859452937489044
 x121_v1_t0 one_v1 1.0
 x121_v1_t0 teammax_t0 1.0
 x121_v1_t0 teammin_t0 -1.0
 x121_v1_t0 slots_t0 -1.0
 x121_v1_t0 window_x121 1.0
 x122_v1_t0 obj 0.5859452937489044
 x122_v1_t0 one_v1 1.0
 x122_v1_t0 teammax_t0 1.0
 x122_v1_t0 teammin_t0 -1.0
 x122_v1_t0 slots_t0 -1.0
 x122_v1_t0 window_x122 1.0
 x123_v1_t0 obj 0.5861100283015735
 x123_v1_t0 one_v1 1.0
 x123_v1_t0 teammax_t0 1.0
 x123_v1_t0 teammin_t0 -1.0
 x123_v1_t0 slots_t0 -1.0
 x123_v1_t0 window_x123 1.0
 x124_v1_t0 obj 0.5809226657794022
 x124_v1_t0 one_v1 1.0
 x124_v1_t0 teammax_t0 1.0
 x124_v1_t0 teammin_t0 -1.0
 x124_v1_t0 slots_t0 -1.0
 x124_v1_t0 window_x124 1.0
 x125_v2_t0 obj 0.43466118723728187
 x125_v2_t0 one_v2 1.0
 x125_v2_t0 teammax_t0 1.0
 x125_v2_t0 teammin_t0 -1.0
 x125_v2_t0 slots_t0 -1.0
 x125_v2_t0 window_x125 1.0
 x126_v2_t0 obj 0.4346611872372818
 x126_v2_t0 one_v2 1.0
 x126_v2_t0 teammax_t0 1.0
 x126_v2_t0 teammin_t0 -1.0
 x126_v2_t0 slots_t0 -1.0
 x126_v2_t0 window_x126 1.0
 x127_v2_t0 obj 0.4508921906615774
 x127_v2_t0 one_v2 1.0
 x127_v2_t0 teammax_t0 1.0
 x127_v2_t0 teammin_t0 -1.0
 x127_v2_t0 slots_t0 -1.0
 x127_v2_t0 window_x127 1.0
 x128_v2_t0 obj 0.45100518227518727
 x128_v2_t0 one_v2 1.0
 x128_v2_t0 teammax_t0 1.0
 x128_v2_t0 teammin_t0 -1.0
 x128_v2_t0 slots_t0 -1.0
 x128_v2_t0 window_x128 1.0
 x129_v2_t0 obj 0.45509964883761556
 x129_v2_t0 one_v2 1.0
 x129_v2_t0 teammax_t0 1.0
 x129_v2_t0 teammin_t0 -1.0
 x129_v2_t0 slots_t0 -1.0
 x129_v2_t0 window_x129 1.0
 x130_v3_t0 obj 0.49272910937415576
 x130_v3_t0 one_v3 1.0
 x130_v3_t0 teammax_t0 1.0
 x130_v3_t0 teammin_t0 -1.0
 x130_v3_t0 slots_t0 -1.0
 x130_v3_t0 window_x130 1.0
 x131_v3_t0 obj 0.4927291093741557
 x131_v3_t0 one_v3 1.0
 x131_v3_t0 teammax_t0 1.0
 x131_v3_t0 teammin_t0 -1.0
 x131_v3_t0 slots_t0 -1.0
 x131_v3_t0 window_x131 1.0
 x132_v3_t0 obj 0.48914635286598473
 x132_v3_t0 one_v3 1.0
 x132_v3_t0 teammax_t0 1.0
 x132_v3_t0 teammin_t0 -1.0
 x132_v3_t0 slots_t0 -1.0
 x132_v3_t0 window_x132 1.0
 x133_v3_t0 obj 0.4891463528659847
 x133_v3_t0 one_v3 1.0
 x133_v3_t0 teammax_t0 1.0
 x133_v3_t0 teammin_t0 -1.0
 x133_v3_t0 slots_t0 -1.0
 x133_v3_t0 window_x133 1.0
 x134_v3_t0 obj 0.5036583341563131
 x134_v3_t0 one_v3 1.0
 x134_v3_t0 teammax_t0 1.0
 x134_v3_t0 teammin_t0 -1.0
 x134_v3_t0 slots_t0 -1.0
 x134_v3_t0 window_x134 1.0
 x135_v0_t1 obj 0.912901476363821
 x135_v0_t1 one_v0 1.0
 x135_v0_t1 teammax_t1 1.0
 x135_v0_t1 teammin_t1 -1.0
 x135_v0_t1 slots_t1 -1.0
 x135_v0_t1 window_x135 1.0
 x136_v0_t1 obj 0.9130888305766872
 x136_v0_t1 one_v0 1.0
 x136_v0_t1 teammax_t1 1.0
 x136_v0_t1 teammin_t1 -1.0
 x136_v0_t1 slots_t1 -1.0
 x136_v0_t1 window_x136 1.0
 x137_v0_t1 obj 0.9127587944989194
 x137_v0_t1 one_v0 1.0
 x137_v0_t1 teammax_t1 1.0
 x137_v0_t1 teammin_t1 -1.0
 x137_v0_t1 slots_t1 -1.0
 x137_v0_t1 window_x137 1.0
 x138_v0_t1 obj 0.914232386803918
 x138_v0_t1 one_v0 1.0
 x138_v0_t1 teammax_t1 1.0
 x138_v0_t1 teammin_t1 -1.0
 x138_v0_t1 slots_t1 -1.0
 x138_v0_t1 window_x138 1.0
 x139_v0_t1 obj 0.9622710954596703
 x139_v0_t1 one_v0 1.0
 x139_v0_t1 teammax_t1 1.0
 x139_v0_t1 teammin_t1 -1.0
 x139_v0_t1 slots_t1 -1.0
 x139_v0_t1 window_x139 1.0
 x140_v1_t1 obj 0.6428194285330687
 x140_v1_t1 one_v1 1.0
 x140_v1_t1 teammax_t1 1.0
 x140_v1_t1 teammin_t1 -1.0
 x140_v1_t1 slots_t1 -1.0
 x140_v1_t1 window_x140 1.0
 x141_v1_t1 obj 0.6429527614481424
 x141_v1_t1 one_v1 1.0
 x141_v1_t1 teammax_t1 1.0
 x141_v1_t1 teammin_t1 -1.0
 x141_v1_t1 slots_t1 -1.0
 x141_v1_t1 window_x141 1.0
 x142_v1_t1 obj 0.6429841630857381
 x142_v1_t1 one_v1 1.0
 x142_v1_t1 teammax_t1 1.0
 x142_v1_t1 teammin_t1 -1.0
 x142_v1_t1 slots_t1 -1.0
 x142_v1_t1 window_x142 1.0
 x143_v1_t1 obj 0.6431174960008118
 x143_v1_t1 one_v1 1.0
 x143_v1_t1 teammax_t1 1.0
 x143_v1_t1 teammin_t1 -1.0
 x143_v1_t1 slots_t1 -1.0
 x143_v1_t1 window_x143 1.0
 x144_v1_t1 obj 0.6429889411311995
 x144_v1_t1 one_v1 1.0
 x144_v1_t1 teammax_t1 1.0
 x144_v1_t1 teammin_t1 -1.0
 x144_v1_t1 slots_t1 -1.0
 x144_v1_t1 window_x144 1.0
 x145_v2_t1 obj 0.6714707410400992
 x145_v2_t1 one_v2 1.0
 x145_v2_t1 teammax_t1 1.0
 x145_v2_t1 teammin_t1 -1.0
 x145_v2_t1 slots_t1 -1.0
 x145_v2_t1 window_x145 1.0
 x146_v2_t1 obj 0.6716218206211833
 x146_v2_t1 one_v2 1.0
 x146_v2_t1 teammax_t1 1.0
 x146_v2_t1 teammin_t1 -1.0
 x146_v2_t1 slots_t1 -1.0
 x146_v2_t1 window_x146 1.0
 x147_v2_t1 obj 0.6715376938869446
 x147_v2_t1 one_v2 1.0
 x147_v2_t1 teammax_t1 1.0
 x147_v2_t1 teammin_t1 -1.0
 x147_v2_t1 slots_t1 -1.0
 x147_v2_t1 window_x147 1.0
 x148_v2_t1 obj 0.6727624996582188
 x148_v2_t1 one_v2 1.0
 x148_v2_t1 teammax_t1 1.0
 x148_v2_t1 teammin_t1 -1.0
 x148_v2_t1 slots_t1 -1.0
 x148_v2_t1 window_x148 1.0
 x149_v2_t1 obj 0.6986137216109929
 x149_v2_t1 one_v2 1.0
 x149_v2_t1 teammax_t1 1.0
 x149_v2_t1 teammin_t1 -1.0
 x149_v2_t1 slots_t1 -1.0
 x149_v2_t1 window_x149 1.0
 x150_v3_t1 obj 0.5579863675914994
 x150_v3_t1 one_v3 1.0
 x150_v3_t1 teammax_t1 1.0
 x150_v3_t1 teammin_t1 -1.0
 x150_v3_t1 slots_t1 -1.0
 x150_v3_t1 window_x150 1.0
 x151_v3_t1 obj 0.5579863675914994
 x151_v3_t1 one_v3 1.0
 x151_v3_t1 teammax_t1 1.0
 x151_v3_t1 teammin_t1 -1.0
 x151_v3_t1 slots_t1 -1.0
 x151_v3_t1 window_x151 1.0
 x152_v3_t1 obj 0.5579863675914994
 x152_v3_t1 one_v3 1.0
 x152_v3_t1 teammax_t1 1.0
 x152_v3_t1 teammin_t1 -1.0
 x152_v3_t1 slots_t1 -1.0
 x152_v3_t1 window_x152 1.0
 x153_v3_t1 obj 0.5579863675914994
 x153_v3_t1 one_v3 1.0
 x153_v3_t1 teammax_t1 1.0
 x153_v3_t1 teammin_t1 -1.0
 x153_v3_t1 slots_t1 -1.0
 x153_v3_t1 window_x153 1.0
 x154_v3_t1 obj 0.5934596202772244
 x154_v3_t1 one_v3 1.0
 x154_v3_t1 teammax_t1 1.0
 x154_v3_t1 teammin_t1 -1.0
 x154_v3_t1 slots_t1 -1.0
 x154_v3_t1 window_x154 1.0
 x155_v0_t2 obj 0.7369464837125037
 x155_v0_t2 one_v0 1.0
 x155_v0_t2 teammax_t2 1.0
 x155_v0_t2 teammin_t2 -1.0
 x155_v0_t2 slots_t2 -1.0
 x155_v0_t2 window_x155 1.0
 x156_v0_t2 obj 0.7518905696539219
 x156_v0_t2 one_v0 1.0
 x156_v0_t2 teammax_t2 1.0
 x156_v0_t2 teammin_t2 -1.0
 x156_v0_t2 slots_t2 -1.0
 x156_v0_t2 window_x156 1.0
 x157_v0_t2 obj 0.8048372647891936
 x157_v0_t2 one_v0 1.0
 x157_v0_t2 teammax_t2 1.0
 x157_v0_t2 teammin_t2 -1.0
 x157_v0_t2 slots_t2 -1.0
 x157_v0_t2 window_x157 1.0
 x158_v0_t2 obj 1.525569089372175
 x158_v0_t2 one_v0 1.0
 x158_v0_t2 teammax_t2 1.0
 x158_v0_t2 teammin_t2 -1.0
 x158_v0_t2 slots_t2 -1.0
 x158_v0_t2 window_x158 1.0
 x159_v0_t2 obj 0.8513679206959532
 x159_v0_t2 one_v0 1.0
 x159_v0_t2 teammax_t2 1.0
 x159_v0_t2 teammin_t2 -1.0
 x159_v0_t2 slots_t2 -1.0
 x159_v0_t2 window_x159 1.0
 x160_v1_t2 obj 0.49448775889127516
 x160_v1_t2 one_v1 1.0
 x160_v1_t2 teammax_t2 1.0
 x160_v1_t2 teammin_t2 -1.0
 x160_v1_t2 slots_t2 -1.0
 x160_v1_t2 window_x160 1.0
 x161_v1_t2 obj 0.49465249344394446
 x161_v1_t2 one_v1 1.0
 x161_v1_t2 teammax_t2 1.0
 x161_v1_t2 teammin_t2 -1.0
 x161_v1_t2 slots_t2 -1.0
 x161_v1_t2 window_x161 1.0
 x162_v1_t2 obj 0.5091768927265626
 x162_v1_t2 one_v1 1.0
 x162_v1_t2 teammax_t2 1.0
 x162_v1_t2 teammin_t2 -1.0
 x162_v1_t2 slots_t2 -1.0
 x162_v1_t2 window_x162 1.0
 x163_v1_t2 obj 0.509341627279232
 x163_v1_t2 one_v1 1.0
 x163_v1_t2 teammax_t2 1.0
 x163_v1_t2 teammin_t2 -1.0
 x163_v1_t2 slots_t2 -1.0
 x163_v1_t2 window_x163 1.0
 x164_v1_t2 obj 0.5453484036647411
 x164_v1_t2 one_v1 1.0
 x164_v1_t2 teammax_t2 1.0
 x164_v1_t2 teammin_t2 -1.0
 x164_v1_t2 slots_t2 -1.0
 x164_v1_t2 window_x164 1.0
 x165_v2_t2 obj 0.31685127563364435
 x165_v2_t2 one_v2 1.0
 x165_v2_t2 teammax_t2 1.0
 x165_v2_t2 teammin_t2 -1.0
 x165_v2_t2 slots_t2 -1.0
 x165_v2_t2 window_x165 1.0
 x166_v2_t2 obj 0.3351252257592545
 x166_v2_t2 one_v2 1.0
 x166_v2_t2 teammax_t2 1.0
 x166_v2_t2 teammin_t2 -1.0
 x166_v2_t2 slots_t2 -1.0
 x166_v2_t2 window_x166 1.0
 x167_v2_t2 obj 0.3498981145219693
 x167_v2_t2 one_v2 1.0
 x167_v2_t2 teammax_t2 1.0
 x167_v2_t2 teammin_t2 -1.0
 x167_v2_t2 slots_t2 -1.0
 x167_v2_t2 window_x167 1.0
 x168_v2_t2 obj 0.4107618553009734
 x168_v2_t2 one_v2 1.0
 x168_v2_t2 teammax_t2 1.0
 x168_v2_t2 teammin_t2 -1.0
 x168_v2_t2 slots_t2 -1.0
 x168_v2_t2 window_x168 1.0
 x169_v2_t2 obj 0.42553474406368824
 x169_v2_t2 one_v2 1.0
 x169_v2_t2 teammax_t2 1.0
 x169_v2_t2 teammin_t2 -1.0
 x169_v2_t2 slots_t2 -1.0
 x169_v2_t2 window_x169 1.0
 x170_v3_t2 obj 0.4135127099198265
 x170_v3_t2 one_v3 1.0
 x170_v3_t2 teammax_t2 1.0
 x170_v3_t2 teammin_t2 -1.0
 x170_v3_t2 slots_t2 -1.0
 x170_v3_t2 window_x170 1.0
 x171_v3_t2 obj 0.4281327913691879
 x171_v3_t2 one_v3 1.0
 x171_v3_t2 teammax_t2 1.0
 x171_v3_t2 teammin_t2 -1.0
 x171_v3_t2 slots_t2 -1.0
 x171_v3_t2 window_x171 1.0
 x172_v3_t2 obj 0.4135127099198265
 x172_v3_t2 one_v3 1.0
 x172_v3_t2 teammax_t2 1.0
 x172_v3_t2 teammin_t2 -1.0
 x172_v3_t2 slots_t2 -1.0
 x172_v3_t2 window_x172 1.0
 x173_v3_t2 obj 0.4281327913691879
 x173_v3_t2 one_v3 1.0
 x173_v3_t2 teammax_t2 1.0
 x173_v3_t2 teammin_t2 -1.0
 x173_v3_t2 slots_t2 -1.0
 x173_v3_t2 window_x173 1.0
 x174_v3_t2 obj 0.3961086077537551
 x174_v3_t2 one_v3 1.0
 x174_v3_t2 teammax_t2 1.0
 x174_v3_t2 teammin_t2 -1.0
 x174_v3_t2 slots_t2 -1.0
 x174_v3_t2 window_x174 1.0
 y0 obj -5.0
 y0 teammax_t0 -4.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -4.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.5
 y2 teammax_t2 -4.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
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
 tot_t0_0 window_x115 -1.0
 tot_t0_0 window_x116 -1.0
 tot_t0_0 window_x117 -1.0
 tot_t0_0 window_x118 -1.0
 tot_t0_0 window_x119 -1.0
 tot_t0_0 window_x120 -1.0
 tot_t0_0 window_x121 -1.0
 tot_t0_0 window_x122 -1.0
 tot_t0_0 window_x123 -1.0
 tot_t0_0 window_x124 -1.0
 tot_t0_0 window_x125 -1.0
 tot_t0_0 window_x126 -1.0
 tot_t0_0 window_x127 -1.0
 tot_t0_0 window_x128 -1.0
 tot_t0_0 window_x129 -1.0
 tot_t0_0 window_x130 -1.0
 tot_t0_0 window_x131 -1.0
 tot_t0_0 window_x132 -1.0
 tot_t0_0 window_x133 -1.0
 tot_t0_0 window_x134 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 z_t1_3 obj -0.3333333333333333
 z_t1_3 slots_t1 1.0
 z_t1_4 obj -0.25
 z_t1_4 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x48 -1.0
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
 tot_t1_0 window_x59 -1.0
 tot_t1_0 window_x60 -1.0
 tot_t1_0 window_x61 -1.0
 tot_t1_0 window_x62 -1.0
 tot_t1_0 window_x63 -1.0
 tot_t1_0 window_x64 -1.0
 tot_t1_0 window_x65 -1.0
 tot_t1_0 window_x66 -1.0
 tot_t1_0 window_x67 -1.0
 tot_t1_0 window_x68 -1.0
 tot_t1_0 window_x69 -1.0
 tot_t1_0 window_x70 -1.0
 tot_t1_0 window_x71 -1.0
 tot_t1_0 window_x72 -1.0
 tot_t1_0 window_x73 -1.0
 tot_t1_0 window_x74 -1.0
 tot_t1_0 window_x75 -1.0
 tot_t1_0 window_x76 -1.0
 tot_t1_0 window_x135 -1.0
 tot_t1_0 window_x136 -1.0
 tot_t1_0 window_x137 -1.0
 tot_t1_0 window_x138 -1.0
 tot_t1_0 window_x139 -1.0
 tot_t1_0 window_x140 -1.0
 tot_t1_0 window_x141 -1.0
 tot_t1_0 window_x142 -1.0
 tot_t1_0 window_x143 -1.0
 tot_t1_0 window_x144 -1.0
 tot_t1_0 window_x145 -1.0
 tot_t1_0 window_x146 -1.0
 tot_t1_0 window_x147 -1.0
 tot_t1_0 window_x148 -1.0
 tot_t1_0 window_x149 -1.0
 tot_t1_0 window_x150 -1.0
 tot_t1_0 window_x151 -1.0
 tot_t1_0 window_x152 -1.0
 tot_t1_0 window_x153 -1.0
 tot_t1_0 window_x154 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t2_1 obj -1.0
 z_t2_1 slots_t2 1.0
 z_t2_2 obj -0.5
 z_t2_2 slots_t2 1.0
 z_t2_3 obj -0.3333333333333333
 z_t2_3 slots_t2 1.0
 z_t2_4 obj -0.25
 z_t2_4 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
 tot_t2_0 window_x77 -1.0
 tot_t2_0 window_x78 -1.0
 tot_t2_0 window_x79 -1.0
 tot_t2_0 window_x80 -1.0
 tot_t2_0 window_x81 -1.0
 tot_t2_0 window_x82 -1.0
 tot_t2_0 window_x83 -1.0
 tot_t2_0 window_x84 -1.0
 tot_t2_0 window_x85 -1.0
 tot_t2_0 window_x86 -1.0
 tot_t2_0 window_x87 -1.0
 tot_t2_0 window_x88 -1.0
 tot_t2_0 window_x89 -1.0
 tot_t2_0 window_x90 -1.0
 tot_t2_0 window_x91 -1.0
 tot_t2_0 window_x92 -1.0
 tot_t2_0 window_x93 -1.0
 tot_t2_0 window_x94 -1.0
 tot_t2_0 window_x95 -1.0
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
 tot_t2_0 window_x111 -1.0
 tot_t2_0 window_x112 -1.0
 tot_t2_0 window_x113 -1.0
 tot_t2_0 window_x114 -1.0
 tot_t2_0 window_x155 -1.0
 tot_t2_0 window_x156 -1.0
 tot_t2_0 window_x157 -1.0
 tot_t2_0 window_x158 -1.0
 tot_t2_0 window_x159 -1.0
 tot_t2_0 window_x160 -1.0
 tot_t2_0 window_x161 -1.0
 tot_t2_0 window_x162 -1.0
 tot_t2_0 window_x163 -1.0
 tot_t2_0 window_x164 -1.0
 tot_t2_0 window_x165 -1.0
 tot_t2_0 window_x166 -1.0
 tot_t2_0 window_x167 -1.0
 tot_t2_0 window_x168 -1.0
 tot_t2_0 window_x169 -1.0
 tot_t2_0 window_x170 -1.0
 tot_t2_0 window_x171 -1.0
 tot_t2_0 window_x172 -1.0
 tot_t2_0 window_x173 -1.0
 tot_t2_0 window_x174 -1.0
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
 BV bnd x6_v0_t0
 BV bnd x7_v0_t0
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
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v2_t0
 BV bnd x27_v2_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 BV bnd x38_v0_t1
 BV bnd x39_v0_t1
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v0_t1
 BV bnd x45_v0_t1
 BV bnd x46_v0_t1
 BV bnd x47_v0_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v1_t1
 BV bnd x53_v1_t1
 BV bnd x54_v1_t1
 BV bnd x55_v1_t1
 BV bnd x56_v1_t1
 BV bnd x57_v2_t1
 BV bnd x58_v2_t1
 BV bnd x59_v2_t1
 BV bnd x60_v2_t1
 BV bnd x61_v2_t1
 BV bnd x62_v2_t1
 BV bnd x63_v2_t1
 BV bnd x64_v2_t1
 BV bnd x65_v2_t1
 BV bnd x66_v2_t1
 BV bnd x67_v2_t1
 BV bnd x68_v2_t1
 BV bnd x69_v3_t1
 BV bnd x70_v3_t1
 BV bnd x71_v3_t1
 BV bnd x72_v3_t1
 BV bnd x73_v3_t1
 BV bnd x74_v3_t1
 BV bnd x75_v3_t1
 BV bnd x76_v3_t1
 BV bnd x77_v0_t2
 BV bnd x78_v0_t2
 BV bnd x79_v0_t2
 BV bnd x80_v0_t2
 BV bnd x81_v0_t2
 BV bnd x82_v0_t2
 BV bnd x83_v0_t2
 BV bnd x84_v0_t2
 BV bnd x85_v1_t2
 BV bnd x86_v1_t2
 BV bnd x87_v1_t2
 BV bnd x88_v1_t2
 BV bnd x89_v1_t2
 BV bnd x90_v1_t2
 BV bnd x91_v1_t2
 BV bnd x92_v1_t2
 BV bnd x93_v1_t2
 BV bnd x94_v1_t2
 BV bnd x95_v1_t2
 BV bnd x96_v2_t2
 BV bnd x97_v2_t2
 BV bnd x98_v2_t2
 BV bnd x99_v2_t2
 BV bnd x100_v2_t2
 BV bnd x101_v2_t2
 BV bnd x102_v2_t2
 BV bnd x103_v2_t2
 BV bnd x104_v2_t2
 BV bnd x105_v2_t2
 BV bnd x106_v3_t2
 BV bnd x107_v3_t2
 BV bnd x108_v3_t2
 BV bnd x109_v3_t2
 BV bnd x110_v3_t2
 BV bnd x111_v3_t2
 BV bnd x112_v3_t2
 BV bnd x113_v3_t2
 BV bnd x114_v3_t2
 BV bnd x115_v0_t0
 BV bnd x116_v0_t0
 BV bnd x117_v0_t0
 BV bnd x118_v0_t0
 BV bnd x119_v0_t0
 BV bnd x120_v1_t0
 BV bnd x121_v1_t0
 BV bnd x122_v1_t0
 BV bnd x123_v1_t0
 BV bnd x124_v1_t0
 BV bnd x125_v2_t0
 BV bnd x126_v2_t0
 BV bnd x127_v2_t0
 BV bnd x128_v2_t0
 BV bnd x129_v2_t0
 BV bnd x130_v3_t0
 BV bnd x131_v3_t0
 BV bnd x132_v3_t0
 BV bnd x133_v3_t0
 BV bnd x134_v3_t0
 BV bnd x135_v0_t1
 BV bnd x136_v0_t1
 BV bnd x137_v0_t1
 BV bnd x138_v0_t1
 BV bnd x139_v0_t1
 BV bnd x140_v1_t1
 BV bnd x141_v1_t1
 BV bnd x142_v1_t1
 BV bnd x143_v1_t1
 BV bnd x144_v1_t1
 BV bnd x145_v2_t1
 BV bnd x146_v2_t1
 BV bnd x147_v2_t1
 BV bnd x148_v2_t1
 BV bnd x149_v2_t1
 BV bnd x150_v3_t1
 BV bnd x151_v3_t1
 BV bnd x152_v3_t1
 BV bnd x153_v3_t1
 BV bnd x154_v3_t1
 BV bnd x155_v0_t2
 BV bnd x156_v0_t2
 BV bnd x157_v0_t2
 BV bnd x158_v0_t2
 BV bnd x159_v0_t2
 BV bnd x160_v1_t2
 BV bnd x161_v1_t2
 BV bnd x162_v1_t2
 BV bnd x163_v1_t2
 BV bnd x164_v1_t2
 BV bnd x165_v2_t2
 BV bnd x166_v2_t2
 BV bnd x167_v2_t2
 BV bnd x168_v2_t2
 BV bnd x169_v2_t2
 BV bnd x170_v3_t2
 BV bnd x171_v3_t2
 BV bnd x172_v3_t2
 BV bnd x173_v3_t2
 BV bnd x174_v3_t2
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 LO bnd y2 1.0
 UP bnd y2 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 UP bnd z_t0_4 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 UP bnd z_t2_4 1.0
 BV bnd tot_t2_0
ENDATA
