NAME teams-7-minmax-arrival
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x109
 L window_x110
 L window_x111
 L window_x112
 L window_x113
 L window_x114
 L window_x115
 L window_x116
 L window_x117
 L window_x118
 L window_x119
 L window_x120
 L window_x121
 L window_x122
 L window_x123
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x135
 L window_x136
 L window_x137
 L window_x138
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
 L bottleneck_x111
 L bottleneck_x112
 L bottleneck_x113
 L bottleneck_x114
 L bottleneck_x115
 L bottleneck_x116
 L bottleneck_x117
 L bottleneck_x118
 L bottleneck_x119
 L bottleneck_x120
 L bottleneck_x121
 L bottleneck_x122
 L bottleneck_x123
 L bottleneck_x124
 L bottleneck_x125
 L bottleneck_x126
 L bottleneck_x127
 L bottleneck_x128
 L bottleneck_x129
 L bottleneck_x130
 L bottleneck_x131
 L bottleneck_x132
 L bottleneck_x133
 L bottleneck_x134
 L bottleneck_x135
 L bottleneck_x136
 L bottleneck_x137
 L bottleneck_x138
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.005748427127034688
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.5573353759538537
 x1_v0_t0 obj 0.005748427127034688
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5573353759538537
 x2_v0_t0 obj 0.00857683024016406
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5943459246316736
 x3_v0_t0 obj 0.005748427127034688
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5573353759538537
 x4_v0_t0 obj 0.005748427127034688
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.5573353759538537
 x5_v0_t0 obj 0.005748427127034688
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.5573353759538537
 x6_v0_t0 obj 0.005748427127034688
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.5573353759538537
 x7_v0_t0 obj 0.005748427127034688
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.5573353759538537
 x8_v0_t0 obj 0.005748427127034688
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.5573353759538537
 x9_v0_t0 obj 0.005748427127034688
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x9_v0_t0 bottleneck_x9 0.5573353759538537
 x10_v0_t0 obj 0.005748427127034688
 x10_v0_t0 one_v0 1.0
 x10_v0_t0 teammax_t0 1.0
 x10_v0_t0 teammin_t0 -1.0
 x10_v0_t0 slots_t0 -1.0
 x10_v0_t0 window_x10 1.0
 x10_v0_t0 bottleneck_x10 0.5573353759538537
 x11_v1_t0 obj 0.006371936737367966
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.8248149412087927
 x12_v1_t0 obj 0.006371936737367966
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.8248149412087927
 x13_v1_t0 obj 0.006371936737367966
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.8248149412087927
 x14_v1_t0 obj 0.006371936737367966
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.8248149412087927
 x15_v1_t0 obj 0.006371936737367966
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.8248149412087927
 x16_v1_t0 obj 0.006371936737367966
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.8248149412087927
 x17_v1_t0 obj 0.006371936737367966
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.8248149412087927
 x18_v1_t0 obj 0.006371936737367966
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x18_v1_t0 bottleneck_x18 0.8248149412087927
 x19_v1_t0 obj 0.006371936737367966
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x19_v1_t0 bottleneck_x19 0.8248149412087927
 x20_v1_t0 obj 0.006371936737367966
 x20_v1_t0 one_v1 1.0
 x20_v1_t0 teammax_t0 1.0
 x20_v1_t0 teammin_t0 -1.0
 x20_v1_t0 slots_t0 -1.0
 x20_v1_t0 window_x20 1.0
 x20_v1_t0 bottleneck_x20 0.8248149412087927
 x21_v2_t0 obj 1.0
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.7562016392963223
 x22_v2_t0 obj 0.44801875509896183
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.7534968419573647
 x23_v2_t0 obj 0.9855353515199297
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.7562966207470138
 x24_v2_t0 obj 0.9778210801307861
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.7563483874470932
 x25_v2_t0 obj 0.8689061666811286
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.7571700459601468
 x26_v2_t0 obj 0.8838234940283264
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x26_v2_t0 bottleneck_x26 0.7570463765542919
 x27_v2_t0 obj 0.9835338756537053
 x27_v2_t0 one_v2 1.0
 x27_v2_t0 teammax_t0 1.0
 x27_v2_t0 teammin_t0 -1.0
 x27_v2_t0 slots_t0 -1.0
 x27_v2_t0 window_x27 1.0
 x27_v2_t0 bottleneck_x27 0.7618433574760453
 x28_v2_t0 obj 0.6974440951158878
 x28_v2_t0 one_v2 1.0
 x28_v2_t0 teammax_t0 1.0
 x28_v2_t0 teammin_t0 -1.0
 x28_v2_t0 slots_t0 -1.0
 x28_v2_t0 window_x28 1.0
 x28_v2_t0 bottleneck_x28 0.7634798639404188
 x29_v2_t0 obj 0.5412861037287006
 x29_v2_t0 one_v2 1.0
 x29_v2_t0 teammax_t0 1.0
 x29_v2_t0 teammin_t0 -1.0
 x29_v2_t0 slots_t0 -1.0
 x29_v2_t0 window_x29 1.0
 x29_v2_t0 bottleneck_x29 0.7648748542455309
 x30_v2_t0 obj 0.0783191755217449
 x30_v2_t0 one_v2 1.0
 x30_v2_t0 teammax_t0 1.0
 x30_v2_t0 teammin_t0 -1.0
 x30_v2_t0 slots_t0 -1.0
 x30_v2_t0 window_x30 1.0
 x30_v2_t0 bottleneck_x30 0.7731468993219186
 x31_v2_t0 obj 0.08633287472775082
 x31_v2_t0 one_v2 1.0
 x31_v2_t0 teammax_t0 1.0
 x31_v2_t0 teammin_t0 -1.0
 x31_v2_t0 slots_t0 -1.0
 x31_v2_t0 window_x31 1.0
 x31_v2_t0 bottleneck_x31 0.7716308383362633
 x32_v0_t1 obj 0.003911133375949215
 x32_v0_t1 one_v0 1.0
 x32_v0_t1 teammax_t1 1.0
 x32_v0_t1 teammin_t1 -1.0
 x32_v0_t1 slots_t1 -1.0
 x32_v0_t1 window_x32 1.0
 x32_v0_t1 bottleneck_x32 0.46973845459058683
 x33_v0_t1 obj 0.003911133375949215
 x33_v0_t1 one_v0 1.0
 x33_v0_t1 teammax_t1 1.0
 x33_v0_t1 teammin_t1 -1.0
 x33_v0_t1 slots_t1 -1.0
 x33_v0_t1 window_x33 1.0
 x33_v0_t1 bottleneck_x33 0.46973845459058683
 x34_v0_t1 obj 0.0067676172260478775
 x34_v0_t1 one_v0 1.0
 x34_v0_t1 teammax_t1 1.0
 x34_v0_t1 teammin_t1 -1.0
 x34_v0_t1 slots_t1 -1.0
 x34_v0_t1 window_x34 1.0
 x34_v0_t1 bottleneck_x34 0.5082776998095796
 x35_v0_t1 obj 0.003911133375949215
 x35_v0_t1 one_v0 1.0
 x35_v0_t1 teammax_t1 1.0
 x35_v0_t1 teammin_t1 -1.0
 x35_v0_t1 slots_t1 -1.0
 x35_v0_t1 window_x35 1.0
 x35_v0_t1 bottleneck_x35 0.46973845459058683
 x36_v0_t1 obj 0.003911133375949215
 x36_v0_t1 one_v0 1.0
 x36_v0_t1 teammax_t1 1.0
 x36_v0_t1 teammin_t1 -1.0
 x36_v0_t1 slots_t1 -1.0
 x36_v0_t1 window_x36 1.0
 x36_v0_t1 bottleneck_x36 0.46973845459058683
 x37_v0_t1 obj 0.003911133375949215
 x37_v0_t1 one_v0 1.0
 x37_v0_t1 teammax_t1 1.0
 x37_v0_t1 teammin_t1 -1.0
 x37_v0_t1 slots_t1 -1.0
 x37_v0_t1 window_x37 1.0
 x37_v0_t1 bottleneck_x37 0.46973845459058683
 x38_v0_t1 obj 0.003911133375949215
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x38_v0_t1 bottleneck_x38 0.46973845459058683
 x39_v0_t1 obj 0.003911133375949215
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x39_v0_t1 bottleneck_x39 0.46973845459058683
 x40_v0_t1 obj 0.003911133375949215
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.46973845459058683
 x41_v0_t1 obj 0.003911133375949215
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.46973845459058683
 x42_v0_t1 obj 0.003911133375949215
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.46973845459058683
 x43_v1_t1 obj 0.004374991082568953
 x43_v1_t1 one_v1 1.0
 x43_v1_t1 teammax_t1 1.0
 x43_v1_t1 teammin_t1 -1.0
 x43_v1_t1 slots_t1 -1.0
 x43_v1_t1 window_x43 1.0
 x43_v1_t1 bottleneck_x43 0.740150960630825
 x44_v1_t1 obj 0.004374991082568953
 x44_v1_t1 one_v1 1.0
 x44_v1_t1 teammax_t1 1.0
 x44_v1_t1 teammin_t1 -1.0
 x44_v1_t1 slots_t1 -1.0
 x44_v1_t1 window_x44 1.0
 x44_v1_t1 bottleneck_x44 0.740150960630825
 x45_v1_t1 obj 0.004374991082568953
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x45_v1_t1 bottleneck_x45 0.740150960630825
 x46_v1_t1 obj 0.004374991082568953
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x46_v1_t1 bottleneck_x46 0.740150960630825
 x47_v1_t1 obj 0.004374991082568953
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x47_v1_t1 bottleneck_x47 0.740150960630825
 x48_v1_t1 obj 0.004374991082568953
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x48_v1_t1 bottleneck_x48 0.740150960630825
 x49_v1_t1 obj 0.004374991082568953
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x49_v1_t1 bottleneck_x49 0.740150960630825
 x50_v1_t1 obj 0.004374991082568953
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x50_v1_t1 bottleneck_x50 0.740150960630825
 x51_v1_t1 obj 0.004374991082568953
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x51_v1_t1 bottleneck_x51 0.740150960630825
 x52_v1_t1 obj 0.004374991082568953
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x52_v1_t1 bottleneck_x52 0.740150960630825
 x53_v2_t1 obj 0.2882176060624221
 x53_v2_t1 one_v2 1.0
 x53_v2_t1 teammax_t1 1.0
 x53_v2_t1 teammin_t1 -1.0
 x53_v2_t1 slots_t1 -1.0
 x53_v2_t1 window_x53 1.0
 x53_v2_t1 bottleneck_x53 0.6722611321695766
 x54_v2_t1 obj 0.2882176060624221
 x54_v2_t1 one_v2 1.0
 x54_v2_t1 teammax_t1 1.0
 x54_v2_t1 teammin_t1 -1.0
 x54_v2_t1 slots_t1 -1.0
 x54_v2_t1 window_x54 1.0
 x54_v2_t1 bottleneck_x54 0.6722611321695766
 x55_v2_t1 obj 0.2882176060624221
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x55_v2_t1 bottleneck_x55 0.6722611321695766
 x56_v2_t1 obj 0.2882176060624221
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x56_v2_t1 bottleneck_x56 0.6722611321695766
 x57_v2_t1 obj 0.2882176060624221
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x57_v2_t1 bottleneck_x57 0.6722611321695766
 x58_v2_t1 obj 0.2882176060624221
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x58_v2_t1 bottleneck_x58 0.6722611321695766
 x59_v2_t1 obj 0.2882176060624221
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x59_v2_t1 bottleneck_x59 0.6722611321695766
 x60_v2_t1 obj 0.2882176060624221
 x60_v2_t1 one_v2 1.0
 x60_v2_t1 teammax_t1 1.0
 x60_v2_t1 teammin_t1 -1.0
 x60_v2_t1 slots_t1 -1.0
 x60_v2_t1 window_x60 1.0
 x60_v2_t1 bottleneck_x60 0.6722611321695766
 x61_v2_t1 obj 0.2882176060624221
 x61_v2_t1 one_v2 1.0
 x61_v2_t1 teammax_t1 1.0
 x61_v2_t1 teammin_t1 -1.0
 x61_v2_t1 slots_t1 -1.0
 x61_v2_t1 window_x61 1.0
 x61_v2_t1 bottleneck_x61 0.6722611321695766
 x62_v2_t1 obj 0.2882176060624221
 x62_v2_t1 one_v2 1.0
 x62_v2_t1 teammax_t1 1.0
 x62_v2_t1 teammin_t1 -1.0
 x62_v2_t1 slots_t1 -1.0
 x62_v2_t1 window_x62 1.0
 x62_v2_t1 bottleneck_x62 0.6722611321695766
 x63_v2_t1 obj 0.2882176060624221
 x63_v2_t1 one_v2 1.0
 x63_v2_t1 teammax_t1 1.0
 x63_v2_t1 teammin_t1 -1.0
 x63_v2_t1 slots_t1 -1.0
 x63_v2_t1 window_x63 1.0
 x63_v2_t1 bottleneck_x63 0.6722611321695766
 x64_v0_t2 obj 0.012757158345223741
 x64_v0_t2 one_v0 1.0
 x64_v0_t2 teammax_t2 1.0
 x64_v0_t2 teammin_t2 -1.0
 x64_v0_t2 slots_t2 -1.0
 x64_v0_t2 window_x64 1.0
 x64_v0_t2 bottleneck_x64 0.5210478799616438
 x65_v0_t2 obj 0.012757158345223741
 x65_v0_t2 one_v0 1.0
 x65_v0_t2 teammax_t2 1.0
 x65_v0_t2 teammin_t2 -1.0
 x65_v0_t2 slots_t2 -1.0
 x65_v0_t2 window_x65 1.0
 x65_v0_t2 bottleneck_x65 0.5210478799616438
 x66_v0_t2 obj 0.012757158345223741
 x66_v0_t2 one_v0 1.0
 x66_v0_t2 teammax_t2 1.0
 x66_v0_t2 teammin_t2 -1.0
 x66_v0_t2 slots_t2 -1.0
 x66_v0_t2 window_x66 1.0
 x66_v0_t2 bottleneck_x66 0.5210478799616438
 x67_v0_t2 obj 0.012757158345223741
 x67_v0_t2 one_v0 1.0
 x67_v0_t2 teammax_t2 1.0
 x67_v0_t2 teammin_t2 -1.0
 x67_v0_t2 slots_t2 -1.0
 x67_v0_t2 window_x67 1.0
 x67_v0_t2 bottleneck_x67 0.5210478799616438
 x68_v0_t2 obj 0.012757158345223741
 x68_v0_t2 one_v0 1.0
 x68_v0_t2 teammax_t2 1.0
 x68_v0_t2 teammin_t2 -1.0
 x68_v0_t2 slots_t2 -1.0
 x68_v0_t2 window_x68 1.0
 x68_v0_t2 bottleneck_x68 0.5210478799616438
 x69_v0_t2 obj 0.012757158345223741
 x69_v0_t2 one_v0 1.0
 x69_v0_t2 teammax_t2 1.0
 x69_v0_t2 teammin_t2 -1.0
 x69_v0_t2 slots_t2 -1.0
 x69_v0_t2 window_x69 1.0
 x69_v0_t2 bottleneck_x69 0.5210478799616438
 x70_v0_t2 obj 0.012757158345223741
 x70_v0_t2 one_v0 1.0
 x70_v0_t2 teammax_t2 1.0
 x70_v0_t2 teammin_t2 -1.0
 x70_v0_t2 slots_t2 -1.0
 x70_v0_t2 window_x70 1.0
 x70_v0_t2 bottleneck_x70 0.5210478799616438
 x71_v0_t2 obj 0.012757158345223741
 x71_v0_t2 one_v0 1.0
 x71_v0_t2 teammax_t2 1.0
 x71_v0_t2 teammin_t2 -1.0
 x71_v0_t2 slots_t2 -1.0
 x71_v0_t2 window_x71 1.0
 x71_v0_t2 bottleneck_x71 0.5210478799616438
 x72_v0_t2 obj 0.012757158345223741
 x72_v0_t2 one_v0 1.0
 x72_v0_t2 teammax_t2 1.0
 x72_v0_t2 teammin_t2 -1.0
 x72_v0_t2 slots_t2 -1.0
 x72_v0_t2 window_x72 1.0
 x72_v0_t2 bottleneck_x72 0.5210478799616438
 x73_v0_t2 obj 0.012757158345223741
 x73_v0_t2 one_v0 1.0
 x73_v0_t2 teammax_t2 1.0
 x73_v0_t2 teammin_t2 -1.0
 x73_v0_t2 slots_t2 -1.0
 x73_v0_t2 window_x73 1.0
 x73_v0_t2 bottleneck_x73 0.5210478799616438
 x74_v1_t2 obj 0.0036613390246099534
 x74_v1_t2 one_v1 1.0
 x74_v1_t2 teammax_t2 1.0
 x74_v1_t2 teammin_t2 -1.0
 x74_v1_t2 slots_t2 -1.0
 x74_v1_t2 window_x74 1.0
 x74_v1_t2 bottleneck_x74 0.6733713344210955
 x75_v1_t2 obj 0.0036613390246099534
 x75_v1_t2 one_v1 1.0
 x75_v1_t2 teammax_t2 1.0
 x75_v1_t2 teammin_t2 -1.0
 x75_v1_t2 slots_t2 -1.0
 x75_v1_t2 window_x75 1.0
 x75_v1_t2 bottleneck_x75 0.6733713344210955
 x76_v1_t2 obj 0.0036613390246099534
 x76_v1_t2 one_v1 1.0
 x76_v1_t2 teammax_t2 1.0
 x76_v1_t2 teammin_t2 -1.0
 x76_v1_t2 slots_t2 -1.0
 x76_v1_t2 window_x76 1.0
 x76_v1_t2 bottleneck_x76 0.6733713344210955
 x77_v1_t2 obj 0.0036613390246099534
 x77_v1_t2 one_v1 1.0
 x77_v1_t2 teammax_t2 1.0
 x77_v1_t2 teammin_t2 -1.0
 x77_v1_t2 slots_t2 -1.0
 x77_v1_t2 window_x77 1.0
 x77_v1_t2 bottleneck_x77 0.6733713344210955
 x78_v1_t2 obj 0.0036613390246099534
 x78_v1_t2 one_v1 1.0
 x78_v1_t2 teammax_t2 1.0
 x78_v1_t2 teammin_t2 -1.0
 x78_v1_t2 slots_t2 -1.0
 x78_v1_t2 window_x78 1.0
 x78_v1_t2 bottleneck_x78 0.6733713344210955
 x79_v1_t2 obj 0.0036613390246099534
 x79_v1_t2 one_v1 1.0
 x79_v1_t2 teammax_t2 1.0
 x79_v1_t2 teammin_t2 -1.0
 x79_v1_t2 slots_t2 -1.0
 x79_v1_t2 window_x79 1.0
 x79_v1_t2 bottleneck_x79 0.6733713344210955
 x80_v1_t2 obj 0.0036613390246099534
 x80_v1_t2 one_v1 1.0
 x80_v1_t2 teammax_t2 1.0
 x80_v1_t2 teammin_t2 -1.0
 x80_v1_t2 slots_t2 -1.0
 x80_v1_t2 window_x80 1.0
 x80_v1_t2 bottleneck_x80 0.6733713344210955
 x81_v1_t2 obj 0.0036613390246099534
 x81_v1_t2 one_v1 1.0
 x81_v1_t2 teammax_t2 1.0
 x81_v1_t2 teammin_t2 -1.0
 x81_v1_t2 slots_t2 -1.0
 x81_v1_t2 window_x81 1.0
 x81_v1_t2 bottleneck_x81 0.6733713344210955
 x82_v1_t2 obj 0.0036613390246099534
 x82_v1_t2 one_v1 1.0
 x82_v1_t2 teammax_t2 1.0
 x82_v1_t2 teammin_t2 -1.0
 x82_v1_t2 slots_t2 -1.0
 x82_v1_t2 window_x82 1.0
 x82_v1_t2 bottleneck_x82 0.6733713344210955
 x83_v1_t2 obj 0.0036613390246099534
 x83_v1_t2 one_v1 1.0
 x83_v1_t2 teammax_t2 1.0
 x83_v1_t2 teammin_t2 -1.0
 x83_v1_t2 slots_t2 -1.0
 x83_v1_t2 window_x83 1.0
 x83_v1_t2 bottleneck_x83 0.6733713344210955
 x84_v1_t2 obj 0.0036613390246099534
 x84_v1_t2 one_v1 1.0
 x84_v1_t2 teammax_t2 1.0
 x84_v1_t2 teammin_t2 -1.0
 x84_v1_t2 slots_t2 -1.0
 x84_v1_t2 window_x84 1.0
 x84_v1_t2 bottleneck_x84 0.6733713344210955
 x85_v2_t2 obj 0.00538355592599964
 x85_v2_t2 one_v2 1.0
 x85_v2_t2 teammax_t2 1.0
 x85_v2_t2 teammin_t2 -1.0
 x85_v2_t2 slots_t2 -1.0
 x85_v2_t2 window_x85 1.0
 x85_v2_t2 bottleneck_x85 0.4275434997082761
 x86_v2_t2 obj 0.00538355592599964
 x86_v2_t2 one_v2 1.0
 x86_v2_t2 teammax_t2 1.0
 x86_v2_t2 teammin_t2 -1.0
 x86_v2_t2 slots_t2 -1.0
 x86_v2_t2 window_x86 1.0
 x86_v2_t2 bottleneck_x86 0.4275434997082761
 x87_v2_t2 obj 0.00538355592599964
 x87_v2_t2 one_v2 1.0
 x87_v2_t2 teammax_t2 1.0
 x87_v2_t2 teammin_t2 -1.0
 x87_v2_t2 slots_t2 -1.0
 x87_v2_t2 window_x87 1.0
 x87_v2_t2 bottleneck_x87 0.4275434997082761
 x88_v2_t2 obj 0.00538355592599964
 x88_v2_t2 one_v2 1.0
 x88_v2_t2 teammax_t2 1.0
 x88_v2_t2 teammin_t2 -1.0
 x88_v2_t2 slots_t2 -1.0
 x88_v2_t2 window_x88 1.0
 x88_v2_t2 bottleneck_x88 0.4275434997082761
 x89_v2_t2 obj 0.00538355592599964
 x89_v2_t2 one_v2 1.0
 x89_v2_t2 teammax_t2 1.0
 x89_v2_t2 teammin_t2 -1.0
 x89_v2_t2 slots_t2 -1.0
 x89_v2_t2 window_x89 1.0
 x89_v2_t2 bottleneck_x89 0.4275434997082761
 x90_v2_t2 obj 0.00538355592599964
 x90_v2_t2 one_v2 1.0
 x90_v2_t2 teammax_t2 1.0
 x90_v2_t2 teammin_t2 -1.0
 x90_v2_t2 slots_t2 -1.0
 x90_v2_t2 window_x90 1.0
 x90_v2_t2 bottleneck_x90 0.4275434997082761
 x91_v2_t2 obj 0.00538355592599964
 x91_v2_t2 one_v2 1.0
 x91_v2_t2 teammax_t2 1.0
 x91_v2_t2 teammin_t2 -1.0
 x91_v2_t2 slots_t2 -1.0
 x91_v2_t2 window_x91 1.0
 x91_v2_t2 bottleneck_x91 0.4275434997082761
 x92_v2_t2 obj 0.00538355592599964
 x92_v2_t2 one_v2 1.0
 x92_v2_t2 teammax_t2 1.0
 x92_v2_t2 teammin_t2 -1.0
 x92_v2_t2 slots_t2 -1.0
 x92_v2_t2 window_x92 1.0
 x92_v2_t2 bottleneck_x92 0.4275434997082761
 x93_v2_t2 obj 0.00538355592599964
 x93_v2_t2 one_v2 1.0
 x93_v2_t2 teammax_t2 1.0
 x93_v2_t2 teammin_t2 -1.0
 x93_v2_t2 slots_t2 -1.0
 x93_v2_t2 window_x93 1.0
 x93_v2_t2 bottleneck_x93 0.4275434997082761
 x94_v0_t0 obj 0.005748427127034688
 x94_v0_t0 one_v0 1.0
 x94_v0_t0 teammax_t0 1.0
 x94_v0_t0 teammin_t0 -1.0
 x94_v0_t0 slots_t0 -1.0
 x94_v0_t0 window_x94 1.0
 x94_v0_t0 bottleneck_x94 0.5573353759538537
 x95_v0_t0 obj 0.005748427127034688
 x95_v0_t0 one_v0 1.0
 x95_v0_t0 teammax_t0 1.0
 x95_v0_t0 teammin_t0 -1.0
 x95_v0_t0 slots_t0 -1.0
 x95_v0_t0 window_x95 1.0
 x95_v0_t0 bottleneck_x95 0.5573353759538537
 x96_v0_t0 obj 0.005748427127034688
 x96_v0_t0 one_v0 1.0
 x96_v0_t0 teammax_t0 1.0
 x96_v0_t0 teammin_t0 -1.0
 x96_v0_t0 slots_t0 -1.0
 x96_v0_t0 window_x96 1.0
 x96_v0_t0 bottleneck_x96 0.5573353759538537
 x97_v0_t0 obj 0.005748427127034688
 x97_v0_t0 one_v0 1.0
 x97_v0_t0 teammax_t0 1.0
 x97_v0_t0 teammin_t0 -1.0
 x97_v0_t0 slots_t0 -1.0
 x97_v0_t0 window_x97 1.0
 x97_v0_t0 bottleneck_x97 0.5573353759538537
 x98_v0_t0 obj 0.005748427127034688
 x98_v0_t0 one_v0 1.0
 x98_v0_t0 teammax_t0 1.0
 x98_v0_t0 teammin_t0 -1.0
 x98_v0_t0 slots_t0 -1.0
 x98_v0_t0 window_x98 1.0
 x98_v0_t0 bottleneck_x98 0.5573353759538537
 x99_v1_t0 obj 0.006371936737367966
 x99_v1_t0 one_v1 1.0
 x99_v1_t0 teammax_t0 1.0
 x99_v1_t0 teammin_t0 -1.0
 x99_v1_t0 slots_t0 -1.0
 x99_v1_t0 window_x99 1.0
 x99_v1_t0 bottleneck_x99 0.8248149412087927
 x100_v1_t0 obj 0.006371936737367966
 x100_v1_t0 one_v1 1.0
 x100_v1_t0 teammax_t0 1.0
 x100_v1_t0 teammin_t0 -1.0
 x100_v1_t0 slots_t0 -1.0
 x100_v1_t0 window_x100 1.0
 x100_v1_t0 bottleneck_x100 0.8248149412087927
 x101_v1_t0 obj 0.006371936737367966
 x101_v1_t0 one_v1 1.0
 x101_v1_t0 teammax_t0 1.0
 x101_v1_t0 teammin_t0 -1.0
 x101_v1_t0 slots_t0 -1.0
 x101_v1_t0 window_x101 1.0
 x101_v1_t0 bottleneck_x101 0.8248149412087927
 x102_v1_t0 obj 0.006371936737367966
 x102_v1_t0 one_v1 1.0
 x102_v1_t0 teammax_t0 1.0
 x102_v1_t0 teammin_t0 -1.0
 x102_v1_t0 slots_t0 -1.0
 x102_v1_t0 window_x102 1.0
 x102_v1_t0 bottleneck_x102 0.8248149412087927
 x103_v1_t0 obj 0.006371936737367966
 x103_v1_t0 one_v1 1.0
 x103_v1_t0 teammax_t0 1.0
 x103_v1_t0 teammin_t0 -1.0
 x103_v1_t0 slots_t0 -1.0
 x103_v1_t0 window_x103 1.0
 x103_v1_t0 bottleneck_x103 0.8248149412087927
 x104_v2_t0 obj 0.010105265788050783
 x104_v2_t0 one_v2 1.0
 x104_v2_t0 teammax_t0 1.0
 x104_v2_t0 teammin_t0 -1.0
 x104_v2_t0 slots_t0 -1.0
 x104_v2_t0 window_x104 1.0
 x104_v2_t0 bottleneck_x104 0.9040847078650427
 x105_v2_t0 obj 0.010105265788050783
 x105_v2_t0 one_v2 1.0
 x105_v2_t0 teammax_t0 1.0
 x105_v2_t0 teammin_t0 -1.0
 x105_v2_t0 slots_t0 -1.0
 x105_v2_t0 window_x105 1.0
 x105_v2_t0 bottleneck_x105 0.9040847078650427
 x106_v2_t0 obj 0.00883687830376528
 x106_v2_t0 one_v2 1.0
 x106_v2_t0 teammax_t0 1.0
 x106_v2_t0 teammin_t0 -1.0
 x106_v2_t0 slots_t0 -1.0
 x106_v2_t0 window_x106 1.0
 x106_v2_t0 bottleneck_x106 1.0
 x107_v2_t0 obj 0.01905317912578729
 x107_v2_t0 one_v2 1.0
 x107_v2_t0 teammax_t0 1.0
 x107_v2_t0 teammin_t0 -1.0
 x107_v2_t0 slots_t0 -1.0
 x107_v2_t0 window_x107 1.0
 x107_v2_t0 bottleneck_x107 0.8673106746624616
 x108_v2_t0 obj 0.00883687830376528
 x108_v2_t0 one_v2 1.0
 x108_v2_t0 teammax_t0 1.0
 x108_v2_t0 teammin_t0 -1.0
 x108_v2_t0 slots_t0 -1.0
 x108_v2_t0 window_x108 1.0
 x108_v2_t0 bottleneck_x108 1.0
 x109_v0_t1 obj 0.003911133375949215
 x109_v0_t1 one_v0 1.0
 x109_v0_t1 teammax_t1 1.0
 x109_v0_t1 teammin_t1 -1.0
 x109_v0_t1 slots_t1 -1.0
 x109_v0_t1 window_x109 1.0
 x109_v0_t1 bottleneck_x109 0.46973845459058683
 x110_v0_t1 obj 0.003911133375949215
 x110_v0_t1 one_v0 1.0
 x110_v0_t1 teammax_t1 1.0
 x110_v0_t1 teammin_t1 -1.0
 x110_v0_t1 slots_t1 -1.0
 x110_v0_t1 window_x110 1.0
 x110_v0_t1 bottleneck_x110 0.46973845459058683
 x111_v0_t1 obj 0.003911133375949215
 x111_v0_t1 one_v0 1.0
 x111_v0_t1 teammax_t1 1.0
 x111_v0_t1 teammin_t1 -1.0
 x111_v0_t1 slots_t1 -1.0
 x111_v0_t1 window_x111 1.0
 x111_v0_t1 bottleneck_x111 0.46973845459058683
 x112_v0_t1 obj 0.003911133375949215
 x112_v0_t1 one_v0 1.0
 x112_v0_t1 teammax_t1 1.0
 x112_v0_t1 teammin_t1 -1.0
 x112_v0_t1 slots_t1 -1.0
 x112_v0_t1 window_x112 1.0
 x112_v0_t1 bottleneck_x112 0.46973845459058683
 x113_v0_t1 obj 0.003911133375949215
 x113_v0_t1 one_v0 1.0
 x113_v0_t1 teammax_t1 1.0
 x113_v0_t1 teammin_t1 -1.0
 x113_v0_t1 slots_t1 -1.0
 x113_v0_t1 window_x113 1.0
 x113_v0_t1 bottleneck_x113 0.46973845459058683
 x114_v1_t1 obj 0.004374991082568953
 x114_v1_t1 one_v1 1.0
 x114_v1_t1 teammax_t1 1.0
 x114_v1_t1 teammin_t1 -1.0
 x114_v1_t1 slots_t1 -1.0
 x114_v1_t1 window_x114 1.0
 x114_v1_t1 bottleneck_x114 0.740150960630825
 x115_v1_t1 obj 0.004374991082568953
 x115_v1_t1 one_v1 1.0
 x115_v1_t1 teammax_t1 1.0
 x115_v1_t1 teammin_t1 -1.0
 x115_v1_t1 slots_t1 -1.0
 x115_v1_t1 window_x115 1.0
 x115_v1_t1 bottleneck_x115 0.740150960630825
 x116_v1_t1 obj 0.004374991082568953
 x116_v1_t1 one_v1 1.0
 x116_v1_t1 teammax_t1 1.0
 x116_v1_t1 teammin_t1 -1.0
 x116_v1_t1 slots_t1 -1.0
 x116_v1_t1 window_x116 1.0
 x116_v1_t1 bottleneck_x116 0.740150960630825
 x117_v1_t1 obj 0.004374991082568953
 x117_v1_t1 one_v1 1.0
 x117_v1_t1 teammax_t1 1.0
 x117_v1_t1 teammin_t1 -1.0
 x117_v1_t1 slots_t1 -1.0
 x117_v1_t1 window_x117 1.0
 x117_v1_t1 bottleneck_x117 0.740150960630825
 x118_v1_t1 obj 0.004374991082568953
 x118_v1_t1 one_v1 1.0
 x118_v1_t1 teammax_t1 1.0
 x118_v1_t1 teammin_t1 -1.0
 x118_v1_t1 slots_t1 -1.0
 x118_v1_t1 window_x118 1.0
 x118_v1_t1 bottleneck_x118 0.740150960630825
 x119_v2_t1 obj 0.2882176060624221
 x119_v2_t1 one_v2 1.0
 x119_v2_t1 teammax_t1 1.0
 x119_v2_t1 teammin_t1 -1.0
 x119_v2_t1 slots_t1 -1.0
 x119_v2_t1 window_x119 1.0
 x119_v2_t1 bottleneck_x119 0.6722611321695766
 x120_v2_t1 obj 0.2882176060624221
 x120_v2_t1 one_v2 1.0
 x120_v2_t1 teammax_t1 1.0
 x120_v2_t1 teammin_t1 -1.0
 x120_v2_t1 slots_t1 -1.0
 x120_v2_t1 window_x120 1.0
 x120_v2_t1 bottleneck_x120 0.6722611321695766
 x121_v2_t1 obj 0.2882176060624221
 x121_v2_t1 one_v2 1.0
 x121_v2_t1 teammax_t1 1.0
 x121_v2_t1 teammin_t1 -1.0
 x121_v2_t1 slots_t1 -1.0
 x121_v2_t1 window_x121 1.0
 x121_v2_t1 bottleneck_x121 0.6722611321695766
 x122_v2_t1 obj 0.2882176060624221
 x122_v2_t1 one_v2 1.0
 x122_v2_t1 teammax_t1 1.0
 x122_v2_t1 teammin_t1 -1.0
 x122_v2_t1 slots_t1 -1.0
 x122_v2_t1 window_x122 1.0
 x122_v2_t1 bottleneck_x122 0.6722611321695766
 x123_v2_t1 obj 0.2882176060624221
 x123_v2_t1 one_v2 1.0
 x123_v2_t1 teammax_t1 1.0
 x123_v2_t1 teammin_t1 -1.0
 x123_v2_t1 slots_t1 -1.0
 x123_v2_t1 window_x123 1.0
 x123_v2_t1 bottleneck_x123 0.6722611321695766
 x124_v0_t2 obj 0.012757158345223741
 x124_v0_t2 one_v0 1.0
 x124_v0_t2 teammax_t2 1.0
 x124_v0_t2 teammin_t2 -1.0
 x124_v0_t2 slots_t2 -1.0
 x124_v0_t2 window_x124 1.0
 x124_v0_t2 bottleneck_x124 0.5210478799616438
 x125_v0_t2 obj 0.012757158345223741
 x125_v0_t2 one_v0 1.0
 x125_v0_t2 teammax_t2 1.0
 x125_v0_t2 teammin_t2 -1.0
 x125_v0_t2 slots_t2 -1.0
 x125_v0_t2 window_x125 1.0
 x125_v0_t2 bottleneck_x125 0.5210478799616438
 x126_v0_t2 obj 0.012757158345223741
 x126_v0_t2 one_v0 1.0
 x126_v0_t2 teammax_t2 1.0
 x126_v0_t2 teammin_t2 -1.0
 x126_v0_t2 slots_t2 -1.0
 x126_v0_t2 window_x126 1.0
 x126_v0_t2 bottleneck_x126 0.5210478799616438
 x127_v0_t2 obj 0.012757158345223741
 x127_v0_t2 one_v0 1.0
 x127_v0_t2 teammax_t2 1.0
 x127_v0_t2 teammin_t2 -1.0
 x127_v0_t2 slots_t2 -1.0
 x127_v0_t2 window_x127 1.0
 x127_v0_t2 bottleneck_x127 0.5210478799616438
 x128_v0_t2 obj 0.012757158345223741
 x128_v0_t2 one_v0 1.0
 x128_v0_t2 teammax_t2 1.0
 x128_v0_t2 teammin_t2 -1.0
 x128_v0_t2 slots_t2 -1.0
 x128_v0_t2 window_x128 1.0
 x128_v0_t2 bottleneck_x128 0.5210478799616438
 x129_v1_t2 obj 0.0036613390246099534
 x129_v1_t2 one_v1 1.0
 x129_v1_t2 teammax_t2 1.0
 x129_v1_t2 teammin_t2 -1.0
 x129_v1_t2 slots_t2 -1.0
 x129_v1_t2 window_x129 1.0
 x129_v1_t2 bottleneck_x129 0.6733713344210955
 x130_v1_t2 obj 0.0036613390246099534
 x130_v1_t2 one_v1 1.0
 x130_v1_t2 teammax_t2 1.0
 x130_v1_t2 teammin_t2 -1.0
 x130_v1_t2 slots_t2 -1.0
 x130_v1_t2 window_x130 1.0
 x130_v1_t2 bottleneck_x130 0.6733713344210955
 x131_v1_t2 obj 0.0036613390246099534
 x131_v1_t2 one_v1 1.0
 x131_v1_t2 teammax_t2 1.0
 x131_v1_t2 teammin_t2 -1.0
 x131_v1_t2 slots_t2 -1.0
 x131_v1_t2 window_x131 1.0
 x131_v1_t2 bottleneck_x131 0.6733713344210955
 x132_v1_t2 obj 0.0036613390246099534
 x132_v1_t2 one_v1 1.0
 x132_v1_t2 teammax_t2 1.0
 x132_v1_t2 teammin_t2 -1.0
 x132_v1_t2 slots_t2 -1.0
 x132_v1_t2 window_x132 1.0
 x132_v1_t2 bottleneck_x132 0.6733713344210955
 x133_v1_t2 obj 0.0036613390246099534
 x133_v1_t2 one_v1 1.0
 x133_v1_t2 teammax_t2 1.0
 x133_v1_t2 teammin_t2 -1.0
 x133_v1_t2 slots_t2 -1.0
 x133_v1_t2 window_x133 1.0
 x133_v1_t2 bottleneck_x133 0.6733713344210955
 x134_v2_t2 obj 0.00538355592599964
 x134_v2_t2 one_v2 1.0
 x134_v2_t2 teammax_t2 1.0
 x134_v2_t2 teammin_t2 -1.0
 x134_v2_t2 slots_t2 -1.0
 x134_v2_t2 window_x134 1.0
 x134_v2_t2 bottleneck_x134 0.4275434997082761
 x135_v2_t2 obj 0.00538355592599964
 x135_v2_t2 one_v2 1.0
 x135_v2_t2 teammax_t2 1.0
 x135_v2_t2 teammin_t2 -1.0
 x135_v2_t2 slots_t2 -1.0
 x135_v2_t2 window_x135 1.0
 x135_v2_t2 bottleneck_x135 0.4275434997082761
 x136_v2_t2 obj 0.00538355592599964
 x136_v2_t2 one_v2 1.0
 x136_v2_t2 teammax_t2 1.0
 x136_v2_t2 teammin_t2 -1.0
 x136_v2_t2 slots_t2 -1.0
 x136_v2_t2 window_x136 1.0
 x136_v2_t2 bottleneck_x136 0.4275434997082761
 x137_v2_t2 obj 0.00538355592599964
 x137_v2_t2 one_v2 1.0
 x137_v2_t2 teammax_t2 1.0
 x137_v2_t2 teammin_t2 -1.0
 x137_v2_t2 slots_t2 -1.0
 x137_v2_t2 window_x137 1.0
 x137_v2_t2 bottleneck_x137 0.4275434997082761
 x138_v2_t2 obj 0.00538355592599964
 x138_v2_t2 one_v2 1.0
 x138_v2_t2 teammax_t2 1.0
 x138_v2_t2 teammin_t2 -1.0
 x138_v2_t2 slots_t2 -1.0
 x138_v2_t2 window_x138 1.0
 x138_v2_t2 bottleneck_x138 0.4275434997082761
 y0 obj -4.0
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -4.0
 y1 teammax_t1 -2.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -2.0
 y2 teammax_t2 -3.0
 y2 teammin_t2 1.0
 y2 tot_t2 -1.0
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
 tot_t0_0 window_x94 -1.0
 tot_t0_0 window_x95 -1.0
 tot_t0_0 window_x96 -1.0
 tot_t0_0 window_x97 -1.0
 tot_t0_0 window_x98 -1.0
 tot_t0_0 window_x99 -1.0
 tot_t0_0 window_x100 -1.0
 tot_t0_0 window_x101 -1.0
 tot_t0_0 window_x102 -1.0
 tot_t0_0 window_x103 -1.0
 tot_t0_0 window_x104 -1.0
 tot_t0_0 window_x105 -1.0
 tot_t0_0 window_x106 -1.0
 tot_t0_0 window_x107 -1.0
 tot_t0_0 window_x108 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x109 -1.0
 tot_t1_0 window_x110 -1.0
 tot_t1_0 window_x111 -1.0
 tot_t1_0 window_x112 -1.0
 tot_t1_0 window_x113 -1.0
 tot_t1_0 window_x114 -1.0
 tot_t1_0 window_x115 -1.0
 tot_t1_0 window_x116 -1.0
 tot_t1_0 window_x117 -1.0
 tot_t1_0 window_x118 -1.0
 tot_t1_0 window_x119 -1.0
 tot_t1_0 window_x120 -1.0
 tot_t1_0 window_x121 -1.0
 tot_t1_0 window_x122 -1.0
 tot_t1_0 window_x123 -1.0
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
 tot_t2_0 window_x64 -1.0
 tot_t2_0 window_x65 -1.0
 tot_t2_0 window_x66 -1.0
 tot_t2_0 window_x67 -1.0
 tot_t2_0 window_x68 -1.0
 tot_t2_0 window_x69 -1.0
 tot_t2_0 window_x70 -1.0
 tot_t2_0 window_x71 -1.0
 tot_t2_0 window_x72 -1.0
 tot_t2_0 window_x73 -1.0
 tot_t2_0 window_x74 -1.0
 tot_t2_0 window_x75 -1.0
 tot_t2_0 window_x76 -1.0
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
 tot_t2_0 window_x124 -1.0
 tot_t2_0 window_x125 -1.0
 tot_t2_0 window_x126 -1.0
 tot_t2_0 window_x127 -1.0
 tot_t2_0 window_x128 -1.0
 tot_t2_0 window_x129 -1.0
 tot_t2_0 window_x130 -1.0
 tot_t2_0 window_x131 -1.0
 tot_t2_0 window_x132 -1.0
 tot_t2_0 window_x133 -1.0
 tot_t2_0 window_x134 -1.0
 tot_t2_0 window_x135 -1.0
 tot_t2_0 window_x136 -1.0
 tot_t2_0 window_x137 -1.0
 tot_t2_0 window_x138 -1.0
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
 bottleneck bottleneck_x111 -1.0
 bottleneck bottleneck_x112 -1.0
 bottleneck bottleneck_x113 -1.0
 bottleneck bottleneck_x114 -1.0
 bottleneck bottleneck_x115 -1.0
 bottleneck bottleneck_x116 -1.0
 bottleneck bottleneck_x117 -1.0
 bottleneck bottleneck_x118 -1.0
 bottleneck bottleneck_x119 -1.0
 bottleneck bottleneck_x120 -1.0
 bottleneck bottleneck_x121 -1.0
 bottleneck bottleneck_x122 -1.0
 bottleneck bottleneck_x123 -1.0
 bottleneck bottleneck_x124 -1.0
 bottleneck bottleneck_x125 -1.0
 bottleneck bottleneck_x126 -1.0
 bottleneck bottleneck_x127 -1.0
 bottleneck bottleneck_x128 -1.0
 bottleneck bottleneck_x129 -1.0
 bottleneck bottleneck_x130 -1.0
 bottleneck bottleneck_x131 -1.0
 bottleneck bottleneck_x132 -1.0
 bottleneck bottleneck_x133 -1.0
 bottleneck bottleneck_x134 -1.0
 bottleneck bottleneck_x135 -1.0
 bottleneck bottleneck_x136 -1.0
 bottleneck bottleneck_x137 -1.0
 bottleneck bottleneck_x138 -1.0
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
 BV bnd x20_v1_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v2_t0
 BV bnd x27_v2_t0
 BV bnd x28_v2_t0
 BV bnd x29_v2_t0
 BV bnd x30_v2_t0
 BV bnd x31_v2_t0
 BV bnd x32_v0_t1
 BV bnd x33_v0_t1
 BV bnd x34_v0_t1
 BV bnd x35_v0_t1
 BV bnd x36_v0_t1
 BV bnd x37_v0_t1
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
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v1_t1
 BV bnd x53_v2_t1
 BV bnd x54_v2_t1
 BV bnd x55_v2_t1
 BV bnd x56_v2_t1
 BV bnd x57_v2_t1
 BV bnd x58_v2_t1
 BV bnd x59_v2_t1
 BV bnd x60_v2_t1
 BV bnd x61_v2_t1
 BV bnd x62_v2_t1
 BV bnd x63_v2_t1
 BV bnd x64_v0_t2
 BV bnd x65_v0_t2
 BV bnd x66_v0_t2
 BV bnd x67_v0_t2
 BV bnd x68_v0_t2
 BV bnd x69_v0_t2
 BV bnd x70_v0_t2
 BV bnd x71_v0_t2
 BV bnd x72_v0_t2
 BV bnd x73_v0_t2
 BV bnd x74_v1_t2
 BV bnd x75_v1_t2
 BV bnd x76_v1_t2
 BV bnd x77_v1_t2
 BV bnd x78_v1_t2
 BV bnd x79_v1_t2
 BV bnd x80_v1_t2
 BV bnd x81_v1_t2
 BV bnd x82_v1_t2
 BV bnd x83_v1_t2
 BV bnd x84_v1_t2
 BV bnd x85_v2_t2
 BV bnd x86_v2_t2
 BV bnd x87_v2_t2
 BV bnd x88_v2_t2
 BV bnd x89_v2_t2
 BV bnd x90_v2_t2
 BV bnd x91_v2_t2
 BV bnd x92_v2_t2
 BV bnd x93_v2_t2
 BV bnd x94_v0_t0
 BV bnd x95_v0_t0
 BV bnd x96_v0_t0
 BV bnd x97_v0_t0
 BV bnd x98_v0_t0
 BV bnd x99_v1_t0
 BV bnd x100_v1_t0
 BV bnd x101_v1_t0
 BV bnd x102_v1_t0
 BV bnd x103_v1_t0
 BV bnd x104_v2_t0
 BV bnd x105_v2_t0
 BV bnd x106_v2_t0
 BV bnd x107_v2_t0
 BV bnd x108_v2_t0
 BV bnd x109_v0_t1
 BV bnd x110_v0_t1
 BV bnd x111_v0_t1
 BV bnd x112_v0_t1
 BV bnd x113_v0_t1
 BV bnd x114_v1_t1
 BV bnd x115_v1_t1
 BV bnd x116_v1_t1
 BV bnd x117_v1_t1
 BV bnd x118_v1_t1
 BV bnd x119_v2_t1
 BV bnd x120_v2_t1
 BV bnd x121_v2_t1
 BV bnd x122_v2_t1
 BV bnd x123_v2_t1
 BV bnd x124_v0_t2
 BV bnd x125_v0_t2
 BV bnd x126_v0_t2
 BV bnd x127_v0_t2
 BV bnd x128_v0_t2
 BV bnd x129_v1_t2
 BV bnd x130_v1_t2
 BV bnd x131_v1_t2
 BV bnd x132_v1_t2
 BV bnd x133_v1_t2
 BV bnd x134_v2_t2
 BV bnd x135_v2_t2
 BV bnd x136_v2_t2
 BV bnd x137_v2_t2
 BV bnd x138_v2_t2
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 LO bnd y2 1.0
 UP bnd y2 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 UP bnd z_t2_3 1.0
 BV bnd tot_t2_0
ENDATA
