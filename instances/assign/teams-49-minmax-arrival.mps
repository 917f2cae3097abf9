NAME teams-49-minmax-arrival
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
 L one_v4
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
 L window_x115
 L window_x116
 L window_x117
 L window_x118
 L window_x119
 L window_x120
 L window_x121
 L window_x122
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L bottleneck_x139
 L bottleneck_x140
 L bottleneck_x141
 L bottleneck_x142
 L bottleneck_x143
 L bottleneck_x144
 L bottleneck_x145
 L bottleneck_x146
 L bottleneck_x147
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.0980492306771384
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.3148087009672436
 x1_v0_t0 obj 0.0980492306771384
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.3148087009672436
 x2_v0_t0 obj 0.0980492306771384
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.3148087009672436
 x3_v0_t0 obj 0.0980492306771384
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.3148087009672436
 x4_v0_t0 obj 0.0980492306771384
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.3148087009672436
 x5_v0_t0 obj 0.0980492306771384
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.3148087009672436
 x6_v0_t0 obj 0.0980492306771384
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.3148087009672436
 x7_v0_t0 obj 0.0980492306771384
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.3148087009672436
 x8_v0_t0 obj 0.0901775958454102
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.5110352102128005
 x9_v1_t0 obj 0.08174966139957189
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.4785638603076218
 x10_v1_t0 obj 0.08174966139957189
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.4785638603076218
 x11_v1_t0 obj 0.08174966139957189
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.4785638603076218
 x12_v1_t0 obj 0.08174966139957189
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.4785638603076218
 x13_v1_t0 obj 0.08174966139957189
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.4785638603076218
 x14_v1_t0 obj 0.08174966139957189
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.4785638603076218
 x15_v1_t0 obj 0.08174966139957189
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.4785638603076218
 x16_v1_t0 obj 0.08174966139957189
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.4785638603076218
 x17_v1_t0 obj 0.08174966139957189
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.4785638603076218
 x18_v1_t0 obj 0.08174966139957189
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x18_v1_t0 bottleneck_x18 0.4785638603076218
 x19_v2_t0 obj 0.07992859324096002
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.6059326848930049
 x20_v2_t0 obj 0.07992859324096002
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.6059326848930049
 x21_v2_t0 obj 0.07992859324096002
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.6059326848930049
 x22_v2_t0 obj 0.07992859324096002
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.6059326848930049
 x23_v2_t0 obj 0.07992859324096002
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.6059326848930049
 x24_v2_t0 obj 0.07992859324096002
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.6059326848930049
 x25_v2_t0 obj 0.07992859324096002
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.6059326848930049
 x26_v2_t0 obj 0.07992859324096002
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x26_v2_t0 bottleneck_x26 0.6059326848930049
 x27_v3_t0 obj 0.09480146592641649
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.37379334810833764
 x28_v3_t0 obj 0.09480146592641649
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.37379334810833764
 x29_v3_t0 obj 0.09480146592641649
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.37379334810833764
 x30_v3_t0 obj 0.09480146592641649
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.37379334810833764
 x31_v3_t0 obj 0.09480146592641649
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.37379334810833764
 x32_v3_t0 obj 0.09480146592641649
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.37379334810833764
 x33_v3_t0 obj 0.09480146592641649
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.37379334810833764
 x34_v3_t0 obj 0.09480146592641649
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.37379334810833764
 x35_v3_t0 obj 0.09480146592641649
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x35_v3_t0 bottleneck_x35 0.37379334810833764
 x36_v3_t0 obj 0.09480146592641649
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x36_v3_t0 bottleneck_x36 0.37379334810833764
 x37_v4_t0 obj 0.0858234062388449
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x37_v4_t0 bottleneck_x37 0.5325224515535748
 x38_v4_t0 obj 0.07234320485939681
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x38_v4_t0 bottleneck_x38 0.5346645446644748
 x39_v4_t0 obj 0.0858234062388449
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x39_v4_t0 bottleneck_x39 0.5325224515535748
 x40_v4_t0 obj 0.0858234062388449
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x40_v4_t0 bottleneck_x40 0.5325224515535748
 x41_v4_t0 obj 0.0858234062388449
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x41_v4_t0 bottleneck_x41 0.5325224515535748
 x42_v4_t0 obj 0.0858234062388449
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x42_v4_t0 bottleneck_x42 0.5325224515535748
 x43_v4_t0 obj 0.0858234062388449
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x43_v4_t0 bottleneck_x43 0.5325224515535748
 x44_v4_t0 obj 0.0858234062388449
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x44_v4_t0 bottleneck_x44 0.5325224515535748
 x45_v4_t0 obj 0.0858234062388449
 x45_v4_t0 one_v4 1.0
 x45_v4_t0 teammax_t0 1.0
 x45_v4_t0 teammin_t0 -1.0
 x45_v4_t0 slots_t0 -1.0
 x45_v4_t0 window_x45 1.0
 x45_v4_t0 bottleneck_x45 0.5325224515535748
 x46_v4_t0 obj 0.0858234062388449
 x46_v4_t0 one_v4 1.0
 x46_v4_t0 teammax_t0 1.0
 x46_v4_t0 teammin_t0 -1.0
 x46_v4_t0 slots_t0 -1.0
 x46_v4_t0 window_x46 1.0
 x46_v4_t0 bottleneck_x46 0.5325224515535748
 x47_v4_t0 obj 0.0858234062388449
 x47_v4_t0 one_v4 1.0
 x47_v4_t0 teammax_t0 1.0
 x47_v4_t0 teammin_t0 -1.0
 x47_v4_t0 slots_t0 -1.0
 x47_v4_t0 window_x47 1.0
 x47_v4_t0 bottleneck_x47 0.5325224515535748
 x48_v4_t0 obj 0.0858234062388449
 x48_v4_t0 one_v4 1.0
 x48_v4_t0 teammax_t0 1.0
 x48_v4_t0 teammin_t0 -1.0
 x48_v4_t0 slots_t0 -1.0
 x48_v4_t0 window_x48 1.0
 x48_v4_t0 bottleneck_x48 0.5325224515535748
 x49_v0_t1 obj 0.7707534761584173
 x49_v0_t1 one_v0 1.0
 x49_v0_t1 teammax_t1 1.0
 x49_v0_t1 teammin_t1 -1.0
 x49_v0_t1 slots_t1 -1.0
 x49_v0_t1 window_x49 1.0
 x49_v0_t1 bottleneck_x49 0.37310055932555913
 x50_v0_t1 obj 0.45258620184808057
 x50_v0_t1 one_v0 1.0
 x50_v0_t1 teammax_t1 1.0
 x50_v0_t1 teammin_t1 -1.0
 x50_v0_t1 slots_t1 -1.0
 x50_v0_t1 window_x50 1.0
 x50_v0_t1 bottleneck_x50 0.37563964690074503
 x51_v0_t1 obj 0.7227289311890362
 x51_v0_t1 one_v0 1.0
 x51_v0_t1 teammax_t1 1.0
 x51_v0_t1 teammin_t1 -1.0
 x51_v0_t1 slots_t1 -1.0
 x51_v0_t1 window_x51 1.0
 x51_v0_t1 bottleneck_x51 0.37326102353753154
 x52_v0_t1 obj 0.720714730719791
 x52_v0_t1 one_v0 1.0
 x52_v0_t1 teammax_t1 1.0
 x52_v0_t1 teammin_t1 -1.0
 x52_v0_t1 slots_t1 -1.0
 x52_v0_t1 window_x52 1.0
 x52_v0_t1 bottleneck_x52 0.37326870822577146
 x53_v0_t1 obj 0.779675949087496
 x53_v0_t1 one_v0 1.0
 x53_v0_t1 teammax_t1 1.0
 x53_v0_t1 teammin_t1 -1.0
 x53_v0_t1 slots_t1 -1.0
 x53_v0_t1 window_x53 1.0
 x53_v0_t1 bottleneck_x53 0.37307521119018605
 x54_v0_t1 obj 0.7621285609655472
 x54_v0_t1 one_v0 1.0
 x54_v0_t1 teammax_t1 1.0
 x54_v0_t1 teammin_t1 -1.0
 x54_v0_t1 slots_t1 -1.0
 x54_v0_t1 window_x54 1.0
 x54_v0_t1 bottleneck_x54 0.37312633446826426
 x55_v0_t1 obj 0.7485080217370843
 x55_v0_t1 one_v0 1.0
 x55_v0_t1 teammax_t1 1.0
 x55_v0_t1 teammin_t1 -1.0
 x55_v0_t1 slots_t1 -1.0
 x55_v0_t1 window_x55 1.0
 x55_v0_t1 bottleneck_x55 0.37316956596840967
 x56_v0_t1 obj 0.758386146008045
 x56_v0_t1 one_v0 1.0
 x56_v0_t1 teammax_t1 1.0
 x56_v0_t1 teammin_t1 -1.0
 x56_v0_t1 slots_t1 -1.0
 x56_v0_t1 window_x56 1.0
 x56_v0_t1 bottleneck_x56 0.373137854692266
 x57_v0_t1 obj 0.7851538089616849
 x57_v0_t1 one_v0 1.0
 x57_v0_t1 teammax_t1 1.0
 x57_v0_t1 teammin_t1 -1.0
 x57_v0_t1 slots_t1 -1.0
 x57_v0_t1 window_x57 1.0
 x57_v0_t1 bottleneck_x57 0.37306020176878446
 x58_v1_t1 obj 0.5663279026003573
 x58_v1_t1 one_v1 1.0
 x58_v1_t1 teammax_t1 1.0
 x58_v1_t1 teammin_t1 -1.0
 x58_v1_t1 slots_t1 -1.0
 x58_v1_t1 window_x58 1.0
 x58_v1_t1 bottleneck_x58 0.5225074401234479
 x59_v1_t1 obj 0.5142075646488751
 x59_v1_t1 one_v1 1.0
 x59_v1_t1 teammax_t1 1.0
 x59_v1_t1 teammin_t1 -1.0
 x59_v1_t1 slots_t1 -1.0
 x59_v1_t1 window_x59 1.0
 x59_v1_t1 bottleneck_x59 0.5249686946466129
 x60_v1_t1 obj 0.5093743059086723
 x60_v1_t1 one_v1 1.0
 x60_v1_t1 teammax_t1 1.0
 x60_v1_t1 teammin_t1 -1.0
 x60_v1_t1 slots_t1 -1.0
 x60_v1_t1 window_x60 1.0
 x60_v1_t1 bottleneck_x60 0.5250221027951646
 x61_v1_t1 obj 0.5141337339553353
 x61_v1_t1 one_v1 1.0
 x61_v1_t1 teammax_t1 1.0
 x61_v1_t1 teammin_t1 -1.0
 x61_v1_t1 slots_t1 -1.0
 x61_v1_t1 window_x61 1.0
 x61_v1_t1 bottleneck_x61 0.524787107117346
 x62_v1_t1 obj 0.570038818016774
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x62_v1_t1 bottleneck_x62 0.5223749011488749
 x63_v1_t1 obj 0.5937602385948401
 x63_v1_t1 one_v1 1.0
 x63_v1_t1 teammax_t1 1.0
 x63_v1_t1 teammin_t1 -1.0
 x63_v1_t1 slots_t1 -1.0
 x63_v1_t1 window_x63 1.0
 x63_v1_t1 bottleneck_x63 0.5214916657215419
 x64_v1_t1 obj 0.5677533387842962
 x64_v1_t1 one_v1 1.0
 x64_v1_t1 teammax_t1 1.0
 x64_v1_t1 teammin_t1 -1.0
 x64_v1_t1 slots_t1 -1.0
 x64_v1_t1 window_x64 1.0
 x64_v1_t1 bottleneck_x64 0.5224521194702291
 x65_v1_t1 obj 0.5703061919971244
 x65_v1_t1 one_v1 1.0
 x65_v1_t1 teammax_t1 1.0
 x65_v1_t1 teammin_t1 -1.0
 x65_v1_t1 slots_t1 -1.0
 x65_v1_t1 window_x65 1.0
 x65_v1_t1 bottleneck_x65 0.5223534717847625
 x66_v1_t1 obj 0.5966800942655069
 x66_v1_t1 one_v1 1.0
 x66_v1_t1 teammax_t1 1.0
 x66_v1_t1 teammin_t1 -1.0
 x66_v1_t1 slots_t1 -1.0
 x66_v1_t1 window_x66 1.0
 x66_v1_t1 bottleneck_x66 0.5213899436109057
 x67_v1_t1 obj 0.39345619212961735
 x67_v1_t1 one_v1 1.0
 x67_v1_t1 teammax_t1 1.0
 x67_v1_t1 teammin_t1 -1.0
 x67_v1_t1 slots_t1 -1.0
 x67_v1_t1 window_x67 1.0
 x67_v1_t1 bottleneck_x67 0.5329755975795427
 x68_v2_t1 obj 0.6817922657775578
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x68_v2_t1 bottleneck_x68 0.6421471442121524
 x69_v2_t1 obj 0.7136482977120868
 x69_v2_t1 one_v2 1.0
 x69_v2_t1 teammax_t1 1.0
 x69_v2_t1 teammin_t1 -1.0
 x69_v2_t1 slots_t1 -1.0
 x69_v2_t1 window_x69 1.0
 x69_v2_t1 bottleneck_x69 0.6068636824616368
 x70_v2_t1 obj 0.6511170939477816
 x70_v2_t1 one_v2 1.0
 x70_v2_t1 teammax_t1 1.0
 x70_v2_t1 teammin_t1 -1.0
 x70_v2_t1 slots_t1 -1.0
 x70_v2_t1 window_x70 1.0
 x70_v2_t1 bottleneck_x70 0.6433825175073714
 x71_v2_t1 obj 0.6993690740889064
 x71_v2_t1 one_v2 1.0
 x71_v2_t1 teammax_t1 1.0
 x71_v2_t1 teammin_t1 -1.0
 x71_v2_t1 slots_t1 -1.0
 x71_v2_t1 window_x71 1.0
 x71_v2_t1 bottleneck_x71 0.6409726545421938
 x72_v2_t1 obj 0.7960953355096572
 x72_v2_t1 one_v2 1.0
 x72_v2_t1 teammax_t1 1.0
 x72_v2_t1 teammin_t1 -1.0
 x72_v2_t1 slots_t1 -1.0
 x72_v2_t1 window_x72 1.0
 x72_v2_t1 bottleneck_x72 0.6380398128933679
 x73_v2_t1 obj 0.8582602856562098
 x73_v2_t1 one_v2 1.0
 x73_v2_t1 teammax_t1 1.0
 x73_v2_t1 teammin_t1 -1.0
 x73_v2_t1 slots_t1 -1.0
 x73_v2_t1 window_x73 1.0
 x73_v2_t1 bottleneck_x73 0.6363487660255243
 x74_v2_t1 obj 0.7940794880858891
 x74_v2_t1 one_v2 1.0
 x74_v2_t1 teammax_t1 1.0
 x74_v2_t1 teammin_t1 -1.0
 x74_v2_t1 slots_t1 -1.0
 x74_v2_t1 window_x74 1.0
 x74_v2_t1 bottleneck_x74 0.6401085661513035
 x75_v2_t1 obj 0.586904371635613
 x75_v2_t1 one_v2 1.0
 x75_v2_t1 teammax_t1 1.0
 x75_v2_t1 teammin_t1 -1.0
 x75_v2_t1 slots_t1 -1.0
 x75_v2_t1 window_x75 1.0
 x75_v2_t1 bottleneck_x75 0.6460362505739995
 x76_v3_t1 obj 0.26874833485229704
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x76_v3_t1 bottleneck_x76 0.4276512890905418
 x77_v3_t1 obj 0.49463685518901984
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x77_v3_t1 bottleneck_x77 0.4197209735321781
 x78_v3_t1 obj 0.668435314171878
 x78_v3_t1 one_v3 1.0
 x78_v3_t1 teammax_t1 1.0
 x78_v3_t1 teammin_t1 -1.0
 x78_v3_t1 slots_t1 -1.0
 x78_v3_t1 window_x78 1.0
 x78_v3_t1 bottleneck_x78 0.417677627158163
 x79_v3_t1 obj 0.4262316473147184
 x79_v3_t1 one_v3 1.0
 x79_v3_t1 teammax_t1 1.0
 x79_v3_t1 teammin_t1 -1.0
 x79_v3_t1 slots_t1 -1.0
 x79_v3_t1 window_x79 1.0
 x79_v3_t1 bottleneck_x79 0.4210684615832617
 x80_v3_t1 obj 0.4367690989300784
 x80_v3_t1 one_v3 1.0
 x80_v3_t1 teammax_t1 1.0
 x80_v3_t1 teammin_t1 -1.0
 x80_v3_t1 slots_t1 -1.0
 x80_v3_t1 window_x80 1.0
 x80_v3_t1 bottleneck_x80 0.4208262431410176
 x81_v3_t1 obj 0.6979149041101401
 x81_v3_t1 one_v3 1.0
 x81_v3_t1 teammax_t1 1.0
 x81_v3_t1 teammin_t1 -1.0
 x81_v3_t1 slots_t1 -1.0
 x81_v3_t1 window_x81 1.0
 x81_v3_t1 bottleneck_x81 0.4174490585354097
 x82_v3_t1 obj 0.6950922368494751
 x82_v3_t1 one_v3 1.0
 x82_v3_t1 teammax_t1 1.0
 x82_v3_t1 teammin_t1 -1.0
 x82_v3_t1 slots_t1 -1.0
 x82_v3_t1 window_x82 1.0
 x82_v3_t1 bottleneck_x82 0.41746993260713217
 x83_v3_t1 obj 0.4620733351298866
 x83_v3_t1 one_v3 1.0
 x83_v3_t1 teammax_t1 1.0
 x83_v3_t1 teammin_t1 -1.0
 x83_v3_t1 slots_t1 -1.0
 x83_v3_t1 window_x83 1.0
 x83_v3_t1 bottleneck_x83 0.42029784200333875
 x84_v3_t1 obj 0.4448184625022754
 x84_v3_t1 one_v3 1.0
 x84_v3_t1 teammax_t1 1.0
 x84_v3_t1 teammin_t1 -1.0
 x84_v3_t1 slots_t1 -1.0
 x84_v3_t1 window_x84 1.0
 x84_v3_t1 bottleneck_x84 0.4206504500408533
 x85_v3_t1 obj 0.6872086826507877
 x85_v3_t1 one_v3 1.0
 x85_v3_t1 teammax_t1 1.0
 x85_v3_t1 teammin_t1 -1.0
 x85_v3_t1 slots_t1 -1.0
 x85_v3_t1 window_x85 1.0
 x85_v3_t1 bottleneck_x85 0.41752941322494846
 x86_v4_t1 obj 0.669007185947381
 x86_v4_t1 one_v4 1.0
 x86_v4_t1 teammax_t1 1.0
 x86_v4_t1 teammin_t1 -1.0
 x86_v4_t1 slots_t1 -1.0
 x86_v4_t1 window_x86 1.0
 x86_v4_t1 bottleneck_x86 0.5810792543157401
 x87_v4_t1 obj 0.9582233394344057
 x87_v4_t1 one_v4 1.0
 x87_v4_t1 teammax_t1 1.0
 x87_v4_t1 teammin_t1 -1.0
 x87_v4_t1 slots_t1 -1.0
 x87_v4_t1 window_x87 1.0
 x87_v4_t1 bottleneck_x87 0.5648147538409086
 x88_v4_t1 obj 1.0
 x88_v4_t1 one_v4 1.0
 x88_v4_t1 teammax_t1 1.0
 x88_v4_t1 teammin_t1 -1.0
 x88_v4_t1 slots_t1 -1.0
 x88_v4_t1 window_x88 1.0
 x88_v4_t1 bottleneck_x88 0.564168718102781
 x89_v4_t1 obj 0.6439762027675947
 x89_v4_t1 one_v4 1.0
 x89_v4_t1 teammax_t1 1.0
 x89_v4_t1 teammin_t1 -1.0
 x89_v4_t1 slots_t1 -1.0
 x89_v4_t1 window_x89 1.0
 x89_v4_t1 bottleneck_x89 0.583337413088282
 x90_v4_t1 obj 0.6795439767710366
 x90_v4_t1 one_v4 1.0
 x90_v4_t1 teammax_t1 1.0
 x90_v4_t1 teammin_t1 -1.0
 x90_v4_t1 slots_t1 -1.0
 x90_v4_t1 window_x90 1.0
 x90_v4_t1 bottleneck_x90 0.5801994331162179
 x91_v4_t1 obj 0.7098267364002784
 x91_v4_t1 one_v4 1.0
 x91_v4_t1 teammax_t1 1.0
 x91_v4_t1 teammin_t1 -1.0
 x91_v4_t1 slots_t1 -1.0
 x91_v4_t1 window_x91 1.0
 x91_v4_t1 bottleneck_x91 0.5778716912377873
 x92_v4_t1 obj 0.6991947594659087
 x92_v4_t1 one_v4 1.0
 x92_v4_t1 teammax_t1 1.0
 x92_v4_t1 teammin_t1 -1.0
 x92_v4_t1 slots_t1 -1.0
 x92_v4_t1 window_x92 1.0
 x92_v4_t1 bottleneck_x92 0.578658393034432
 x93_v4_t1 obj 0.7339155885322031
 x93_v4_t1 one_v4 1.0
 x93_v4_t1 teammax_t1 1.0
 x93_v4_t1 teammin_t1 -1.0
 x93_v4_t1 slots_t1 -1.0
 x93_v4_t1 window_x93 1.0
 x93_v4_t1 bottleneck_x93 0.5762048847602801
 x94_v4_t1 obj 0.7185153832602765
 x94_v4_t1 one_v4 1.0
 x94_v4_t1 teammax_t1 1.0
 x94_v4_t1 teammin_t1 -1.0
 x94_v4_t1 slots_t1 -1.0
 x94_v4_t1 window_x94 1.0
 x94_v4_t1 bottleneck_x94 0.5772547139284087
 x95_v4_t1 obj 0.8045496907385773
 x95_v4_t1 one_v4 1.0
 x95_v4_t1 teammax_t1 1.0
 x95_v4_t1 teammin_t1 -1.0
 x95_v4_t1 slots_t1 -1.0
 x95_v4_t1 window_x95 1.0
 x95_v4_t1 bottleneck_x95 0.5720482878916578
 x96_v4_t1 obj 0.9055518610648814
 x96_v4_t1 one_v4 1.0
 x96_v4_t1 teammax_t1 1.0
 x96_v4_t1 teammin_t1 -1.0
 x96_v4_t1 slots_t1 -1.0
 x96_v4_t1 window_x96 1.0
 x96_v4_t1 bottleneck_x96 0.5674741839818158
 x97_v4_t1 obj 0.9385449436777249
 x97_v4_t1 one_v4 1.0
 x97_v4_t1 teammax_t1 1.0
 x97_v4_t1 teammin_t1 -1.0
 x97_v4_t1 slots_t1 -1.0
 x97_v4_t1 window_x97 1.0
 x97_v4_t1 bottleneck_x97 0.5662319743523458
 x98_v0_t0 obj 0.0980492306771384
 x98_v0_t0 one_v0 1.0
 x98_v0_t0 teammax_t0 1.0
 x98_v0_t0 teammin_t0 -1.0
 x98_v0_t0 slots_t0 -1.0
 x98_v0_t0 window_x98 1.0
 x98_v0_t0 bottleneck_x98 0.3148087009672436
 x99_v0_t0 obj 0.0980492306771384
 x99_v0_t0 one_v0 1.0
 x99_v0_t0 teammax_t0 1.0
 x99_v0_t0 teammin_t0 -1.0
 x99_v0_t0 slots_t0 -1.0
 x99_v0_t0 window_x99 1.0
 x99_v0_t0 bottleneck_x99 0.3148087009672436
 x100_v0_t0 obj 0.0980492306771384
 x100_v0_t0 one_v0 1.0
 x100_v0_t0 teammax_t0 1.0
 x100_v0_t0 teammin_t0 -1.0
 x100_v0_t0 slots_t0 -1.0
 x100_v0_t0 window_x100 1.0
 x100_v0_t0 bottleneck_x100 0.3148087009672436
 x101_v0_t0 obj 0.0980492306771384
 x101_v0_t0 one_v0 1.0
 x101_v0_t0 teammax_t0 1.0
 x101_v0_t0 teammin_t0 -1.0
 x101_v0_t0 slots_t0 -1.0
 x101_v0_t0 window_x101 1.0
 x101_v0_t0 bottleneck_x101 0.3148087009672436
 x102_v0_t0 obj 0.0980492306771384
 x102_v0_t0 one_v0 1.0
 x102_v0_t0 teammax_t0 1.0
 x102_v0_t0 teammin_t0 -1.0
 x102_v0_t0 slots_t0 -1.0
 x102_v0_t0 window_x102 1.0
 x102_v0_t0 bottleneck_x102 0.3148087009672436
 x103_v1_t0 obj 0.08174966139957189
 x103_v1_t0 one_v1 1.0
 x103_v1_t0 teammax_t0 1.0
 x103_v1_t0 teammin_t0 -1.0
 x103_v1_t0 slots_t0 -1.0
 x103_v1_t0 window_x103 1.0
 x103_v1_t0 bottleneck_x103 0.4785638603076218
 x104_v1_t0 obj 0.08174966139957189
 x104_v1_t0 one_v1 1.0
 x104_v1_t0 teammax_t0 1.0
 x104_v1_t0 teammin_t0 -1.0
 x104_v1_t0 slots_t0 -1.0
 x104_v1_t0 window_x104 1.0
 x104_v1_t0 bottleneck_x104 0.4785638603076218
 x105_v1_t0 obj 0.08174966139957189
 x105_v1_t0 one_v1 1.0
 x105_v1_t0 teammax_t0 1.0
 x105_v1_t0 teammin_t0 -1.0
 x105_v1_t0 slots_t0 -1.0
 x105_v1_t0 window_x105 1.0
 x105_v1_t0 bottleneck_x105 0.4785638603076218
 x106_v1_t0 obj 0.08174966139957189
 x106_v1_t0 one_v1 1.0
 x106_v1_t0 teammax_t0 1.0
 x106_v1_t0 teammin_t0 -1.0
 x106_v1_t0 slots_t0 -1.0
 x106_v1_t0 window_x106 1.0
 x106_v1_t0 bottleneck_x106 0.4785638603076218
 x107_v1_t0 obj 0.08174966139957189
 x107_v1_t0 one_v1 1.0
 x107_v1_t0 teammax_t0 1.0
 x107_v1_t0 teammin_t0 -1.0
 x107_v1_t0 slots_t0 -1.0
 x107_v1_t0 window_x107 1.0
 x107_v1_t0 bottleneck_x107 0.4785638603076218
 x108_v2_t0 obj 0.07992859324096002
 x108_v2_t0 one_v2 1.0
 x108_v2_t0 teammax_t0 1.0
 x108_v2_t0 teammin_t0 -1.0
 x108_v2_t0 slots_t0 -1.0
 x108_v2_t0 window_x108 1.0
 x108_v2_t0 bottleneck_x108 0.6059326848930049
 x109_v2_t0 obj 0.07992859324096002
 x109_v2_t0 one_v2 1.0
 x109_v2_t0 teammax_t0 1.0
 x109_v2_t0 teammin_t0 -1.0
 x109_v2_t0 slots_t0 -1.0
 x109_v2_t0 window_x109 1.0
 x109_v2_t0 bottleneck_x109 0.6059326848930049
 x110_v2_t0 obj 0.07992859324096002
 x110_v2_t0 one_v2 1.0
 x110_v2_t0 teammax_t0 1.0
 x110_v2_t0 teammin_t0 -1.0
 x110_v2_t0 slots_t0 -1.0
 x110_v2_t0 window_x110 1.0
 x110_v2_t0 bottleneck_x110 0.6059326848930049
 x111_v2_t0 obj 0.07992859324096002
 x111_v2_t0 one_v2 1.0
 x111_v2_t0 teammax_t0 1.0
 x111_v2_t0 teammin_t0 -1.0
 x111_v2_t0 slots_t0 -1.0
 x111_v2_t0 window_x111 1.0
 x111_v2_t0 bottleneck_x111 0.6059326848930049
 x112_v2_t0 obj 0.07992859324096002
 x112_v2_t0 one_v2 1.0
 x112_v2_t0 teammax_t0 1.0
 x112_v2_t0 teammin_t0 -1.0
 x112_v2_t0 slots_t0 -1.0
 x112_v2_t0 window_x112 1.0
 x112_v2_t0 bottleneck_x112 0.6059326848930049
 x113_v3_t0 obj 0.09480146592641649
 x113_v3_t0 one_v3 1.0
 x113_v3_t0 teammax_t0 1.0
 x113_v3_t0 teammin_t0 -1.0
 x113_v3_t0 slots_t0 -1.0
 x113_v3_t0 window_x113 1.0
 x113_v3_t0 bottleneck_x113 0.37379334810833764
 x114_v3_t0 obj 0.09480146592641649
 x114_v3_t0 one_v3 1.0
 x114_v3_t0 teammax_t0 1.0
 x114_v3_t0 teammin_t0 -1.0
 x114_v3_t0 slots_t0 -1.0
 x114_v3_t0 window_x114 1.0
 x114_v3_t0 bottleneck_x114 0.37379334810833764
 x115_v3_t0 obj 0.09480146592641649
 x115_v3_t0 one_v3 1.0
 x115_v3_t0 teammax_t0 1.0
 x115_v3_t0 teammin_t0 -1.0
 x115_v3_t0 slots_t0 -1.0
 x115_v3_t0 window_x115 1.0
 x115_v3_t0 bottleneck_x115 0.37379334810833764
 x116_v3_t0 obj 0.09480146592641649
 x116_v3_t0 one_v3 1.0
 x116_v3_t0 teammax_t0 1.0
 x116_v3_t0 teammin_t0 -1.0
 x116_v3_t0 slots_t0 -1.0
 x116_v3_t0 window_x116 1.0
 x116_v3_t0 bottleneck_x116 0.37379334810833764
 x117_v3_t0 obj 0.09480146592641649
 x117_v3_t0 one_v3 1.0
 x117_v3_t0 teammax_t0 1.0
 x117_v3_t0 teammin_t0 -1.0
 x117_v3_t0 slots_t0 -1.0
 x117_v3_t0 window_x117 1.0
 x117_v3_t0 bottleneck_x117 0.37379334810833764
 x118_v4_t0 obj 0.08582340488907851
 x118_v4_t0 one_v4 1.0
 x118_v4_t0 teammax_t0 1.0
 x118_v4_t0 teammin_t0 -1.0
 x118_v4_t0 slots_t0 -1.0
 x118_v4_t0 window_x118 1.0
 x118_v4_t0 bottleneck_x118 0.5325224515520192
 x119_v4_t0 obj 0.0858234062388449
 x119_v4_t0 one_v4 1.0
 x119_v4_t0 teammax_t0 1.0
 x119_v4_t0 teammin_t0 -1.0
 x119_v4_t0 slots_t0 -1.0
 x119_v4_t0 window_x119 1.0
 x119_v4_t0 bottleneck_x119 0.5325224515535748
 x120_v4_t0 obj 0.0858234062388449
 x120_v4_t0 one_v4 1.0
 x120_v4_t0 teammax_t0 1.0
 x120_v4_t0 teammin_t0 -1.0
 x120_v4_t0 slots_t0 -1.0
 x120_v4_t0 window_x120 1.0
 x120_v4_t0 bottleneck_x120 0.5325224515535748
 x121_v4_t0 obj 0.0858234062388449
 x121_v4_t0 one_v4 1.0
 x121_v4_t0 teammax_t0 1.0
 x121_v4_t0 teammin_t0 -1.0
 x121_v4_t0 slots_t0 -1.0
 x121_v4_t0 window_x121 1.0
 x121_v4_t0 bottleneck_x121 0.5325224515535748
 x122_v4_t0 obj 0.0858234062388449
 x122_v4_t0 one_v4 1.0
 x122_v4_t0 teammax_t0 1.0
 x122_v4_t0 teammin_t0 -1.0
 x122_v4_t0 slots_t0 -1.0
 x122_v4_t0 window_x122 1.0
 x122_v4_t0 bottleneck_x122 0.5325224515535748
 x123_v0_t1 obj 0.7989633818890683
 x123_v0_t1 one_v0 1.0
 x123_v0_t1 teammax_t1 1.0
 x123_v0_t1 teammin_t1 -1.0
 x123_v0_t1 slots_t1 -1.0
 x123_v0_t1 window_x123 1.0
 x123_v0_t1 bottleneck_x123 0.42301337142109474
 x124_v0_t1 obj 0.7989633818890683
 x124_v0_t1 one_v0 1.0
 x124_v0_t1 teammax_t1 1.0
 x124_v0_t1 teammin_t1 -1.0
 x124_v0_t1 slots_t1 -1.0
 x124_v0_t1 window_x124 1.0
 x124_v0_t1 bottleneck_x124 0.42301337142109474
 x125_v0_t1 obj 0.7989633818890683
 x125_v0_t1 one_v0 1.0
 x125_v0_t1 teammax_t1 1.0
 x125_v0_t1 teammin_t1 -1.0
 x125_v0_t1 slots_t1 -1.0
 x125_v0_t1 window_x125 1.0
 x125_v0_t1 bottleneck_x125 0.42301337142109474
 x126_v0_t1 obj 0.7989633818890683
 x126_v0_t1 one_v0 1.0
 x126_v0_t1 teammax_t1 1.0
 x126_v0_t1 teammin_t1 -1.0
 x126_v0_t1 slots_t1 -1.0
 x126_v0_t1 window_x126 1.0
 x126_v0_t1 bottleneck_x126 0.42301337142109474
 x127_v0_t1 obj 0.7989633818890683
 x127_v0_t1 one_v0 1.0
 x127_v0_t1 teammax_t1 1.0
 x127_v0_t1 teammin_t1 -1.0
 x127_v0_t1 slots_t1 -1.0
 x127_v0_t1 window_x127 1.0
 x127_v0_t1 bottleneck_x127 0.42301337142109474
 x128_v1_t1 obj 0.20633646719919102
 x128_v1_t1 one_v1 1.0
 x128_v1_t1 teammax_t1 1.0
 x128_v1_t1 teammin_t1 -1.0
 x128_v1_t1 slots_t1 -1.0
 x128_v1_t1 window_x128 1.0
 x128_v1_t1 bottleneck_x128 0.7003226461666547
 x129_v1_t1 obj 0.20633646719919102
 x129_v1_t1 one_v1 1.0
 x129_v1_t1 teammax_t1 1.0
 x129_v1_t1 teammin_t1 -1.0
 x129_v1_t1 slots_t1 -1.0
 x129_v1_t1 window_x129 1.0
 x129_v1_t1 bottleneck_x129 0.7003226461666547
 x130_v1_t1 obj 0.19595425538050923
 x130_v1_t1 one_v1 1.0
 x130_v1_t1 teammax_t1 1.0
 x130_v1_t1 teammin_t1 -1.0
 x130_v1_t1 slots_t1 -1.0
 x130_v1_t1 window_x130 1.0
 x130_v1_t1 bottleneck_x130 0.7305856038749313
 x131_v1_t1 obj 0.20633646719919102
 x131_v1_t1 one_v1 1.0
 x131_v1_t1 teammax_t1 1.0
 x131_v1_t1 teammin_t1 -1.0
 x131_v1_t1 slots_t1 -1.0
 x131_v1_t1 window_x131 1.0
 x131_v1_t1 bottleneck_x131 0.7003226461666547
 x132_v1_t1 obj 0.20633646719919102
 x132_v1_t1 one_v1 1.0
 x132_v1_t1 teammax_t1 1.0
 x132_v1_t1 teammin_t1 -1.0
 x132_v1_t1 slots_t1 -1.0
 x132_v1_t1 window_x132 1.0
 x132_v1_t1 bottleneck_x132 0.7003226461666547
 x133_v2_t1 obj 0.2339568543018796
 x133_v2_t1 one_v2 1.0
 x133_v2_t1 teammax_t1 1.0
 x133_v2_t1 teammin_t1 -1.0
 x133_v2_t1 slots_t1 -1.0
 x133_v2_t1 window_x133 1.0
 x133_v2_t1 bottleneck_x133 0.9611603924167904
 x134_v2_t1 obj 0.2339568543018796
 x134_v2_t1 one_v2 1.0
 x134_v2_t1 teammax_t1 1.0
 x134_v2_t1 teammin_t1 -1.0
 x134_v2_t1 slots_t1 -1.0
 x134_v2_t1 window_x134 1.0
 x134_v2_t1 bottleneck_x134 0.9611603924167904
 x135_v2_t1 obj 0.22264294963584053
 x135_v2_t1 one_v2 1.0
 x135_v2_t1 teammax_t1 1.0
 x135_v2_t1 teammin_t1 -1.0
 x135_v2_t1 slots_t1 -1.0
 x135_v2_t1 window_x135 1.0
 x135_v2_t1 bottleneck_x135 1.0
 x136_v2_t1 obj 0.22264294963584053
 x136_v2_t1 one_v2 1.0
 x136_v2_t1 teammax_t1 1.0
 x136_v2_t1 teammin_t1 -1.0
 x136_v2_t1 slots_t1 -1.0
 x136_v2_t1 window_x136 1.0
 x136_v2_t1 bottleneck_x136 1.0
 x137_v2_t1 obj 0.2339568543018796
 x137_v2_t1 one_v2 1.0
 x137_v2_t1 teammax_t1 1.0
 x137_v2_t1 teammin_t1 -1.0
 x137_v2_t1 slots_t1 -1.0
 x137_v2_t1 window_x137 1.0
 x137_v2_t1 bottleneck_x137 0.9611603924167904
 x138_v3_t1 obj 0.17664157280625542
 x138_v3_t1 one_v3 1.0
 x138_v3_t1 teammax_t1 1.0
 x138_v3_t1 teammin_t1 -1.0
 x138_v3_t1 slots_t1 -1.0
 x138_v3_t1 window_x138 1.0
 x138_v3_t1 bottleneck_x138 0.519417049499448
 x139_v3_t1 obj 0.17664157280625542
 x139_v3_t1 one_v3 1.0
 x139_v3_t1 teammax_t1 1.0
 x139_v3_t1 teammin_t1 -1.0
 x139_v3_t1 slots_t1 -1.0
 x139_v3_t1 window_x139 1.0
 x139_v3_t1 bottleneck_x139 0.519417049499448
 x140_v3_t1 obj 0.1676932670003717
 x140_v3_t1 one_v3 1.0
 x140_v3_t1 teammax_t1 1.0
 x140_v3_t1 teammin_t1 -1.0
 x140_v3_t1 slots_t1 -1.0
 x140_v3_t1 window_x140 1.0
 x140_v3_t1 bottleneck_x140 0.5394869174274598
 x141_v3_t1 obj 0.17664157280625542
 x141_v3_t1 one_v3 1.0
 x141_v3_t1 teammax_t1 1.0
 x141_v3_t1 teammin_t1 -1.0
 x141_v3_t1 slots_t1 -1.0
 x141_v3_t1 window_x141 1.0
 x141_v3_t1 bottleneck_x141 0.519417049499448
 x142_v3_t1 obj 0.17664157280625542
 x142_v3_t1 one_v3 1.0
 x142_v3_t1 teammax_t1 1.0
 x142_v3_t1 teammin_t1 -1.0
 x142_v3_t1 slots_t1 -1.0
 x142_v3_t1 window_x142 1.0
 x142_v3_t1 bottleneck_x142 0.519417049499448
 x143_v4_t1 obj 0.2606674601194865
 x143_v4_t1 one_v4 1.0
 x143_v4_t1 teammax_t1 1.0
 x143_v4_t1 teammin_t1 -1.0
 x143_v4_t1 slots_t1 -1.0
 x143_v4_t1 window_x143 1.0
 x143_v4_t1 bottleneck_x143 0.8449402157353179
 x144_v4_t1 obj 0.2606674601194865
 x144_v4_t1 one_v4 1.0
 x144_v4_t1 teammax_t1 1.0
 x144_v4_t1 teammin_t1 -1.0
 x144_v4_t1 slots_t1 -1.0
 x144_v4_t1 window_x144 1.0
 x144_v4_t1 bottleneck_x144 0.8449402157353179
 x145_v4_t1 obj 0.24765349718662724
 x145_v4_t1 one_v4 1.0
 x145_v4_t1 teammax_t1 1.0
 x145_v4_t1 teammin_t1 -1.0
 x145_v4_t1 slots_t1 -1.0
 x145_v4_t1 window_x145 1.0
 x145_v4_t1 bottleneck_x145 0.8853430528805859
 x146_v4_t1 obj 0.2606674601194865
 x146_v4_t1 one_v4 1.0
 x146_v4_t1 teammax_t1 1.0
 x146_v4_t1 teammin_t1 -1.0
 x146_v4_t1 slots_t1 -1.0
 x146_v4_t1 window_x146 1.0
 x146_v4_t1 bottleneck_x146 0.8449402157353179
 x147_v4_t1 obj 0.2606674601194865
 x147_v4_t1 one_v4 1.0
 x147_v4_t1 teammax_t1 1.0
 x147_v4_t1 teammin_t1 -1.0
 x147_v4_t1 slots_t1 -1.0
 x147_v4_t1 window_x147 1.0
 x147_v4_t1 bottleneck_x147 0.8449402157353179
 y0 obj -6.666666666666667
 y0 teammax_t0 -2.0
 y0 teammin_t0 2.0
 y0 tot_t0 -1.0
 y1 obj -3.3333333333333335
 y1 teammax_t1 -4.0
 y1 teammin_t1 2.0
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
 tot_t0_0 window_x109 -1.0
 tot_t0_0 window_x110 -1.0
 tot_t0_0 window_x111 -1.0
 tot_t0_0 window_x112 -1.0
 tot_t0_0 window_x113 -1.0
 tot_t0_0 window_x114 -1.0
 tot_t0_0 window_x115 -1.0
 tot_t0_0 window_x116 -1.0
 tot_t0_0 window_x117 -1.0
 tot_t0_0 window_x118 -1.0
 tot_t0_0 window_x119 -1.0
 tot_t0_0 window_x120 -1.0
 tot_t0_0 window_x121 -1.0
 tot_t0_0 window_x122 -1.0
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
 tot_t1_0 window_x77 -1.0
 tot_t1_0 window_x78 -1.0
 tot_t1_0 window_x79 -1.0
 tot_t1_0 window_x80 -1.0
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
 tot_t1_0 window_x96 -1.0
 tot_t1_0 window_x97 -1.0
 tot_t1_0 window_x123 -1.0
 tot_t1_0 window_x124 -1.0
 tot_t1_0 window_x125 -1.0
 tot_t1_0 window_x126 -1.0
 tot_t1_0 window_x127 -1.0
 tot_t1_0 window_x128 -1.0
 tot_t1_0 window_x129 -1.0
 tot_t1_0 window_x130 -1.0
 tot_t1_0 window_x131 -1.0
 tot_t1_0 window_x132 -1.0
 tot_t1_0 window_x133 -1.0
 tot_t1_0 window_x134 -1.0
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
 bottleneck bottleneck_x139 -1.0
 bottleneck bottleneck_x140 -1.0
 bottleneck bottleneck_x141 -1.0
 bottleneck bottleneck_x142 -1.0
 bottleneck bottleneck_x143 -1.0
 bottleneck bottleneck_x144 -1.0
 bottleneck bottleneck_x145 -1.0
 bottleneck bottleneck_x146 -1.0
 bottleneck bottleneck_x147 -1.0
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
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
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v1_t0
 BV bnd x15_v1_t0
 BV bnd x16_v1_t0
 BV bnd x17_v1_t0
 BV bnd x18_v1_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v2_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v4_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v4_t0
 BV bnd x41_v4_t0
 BV bnd x42_v4_t0
 BV bnd x43_v4_t0
 BV bnd x44_v4_t0
 BV bnd x45_v4_t0
 BV bnd x46_v4_t0
 BV bnd x47_v4_t0
 BV bnd x48_v4_t0
 BV bnd x49_v0_t1
 BV bnd x50_v0_t1
 BV bnd x51_v0_t1
 BV bnd x52_v0_t1
 BV bnd x53_v0_t1
 BV bnd x54_v0_t1
 BV bnd x55_v0_t1
 BV bnd x56_v0_t1
 BV bnd x57_v0_t1
 BV bnd x58_v1_t1
 BV bnd x59_v1_t1
 BV bnd x60_v1_t1
 BV bnd x61_v1_t1
 BV bnd x62_v1_t1
 BV bnd x63_v1_t1
 BV bnd x64_v1_t1
 BV bnd x65_v1_t1
 BV bnd x66_v1_t1
 BV bnd x67_v1_t1
 BV bnd x68_v2_t1
 BV bnd x69_v2_t1
 BV bnd x70_v2_t1
 BV bnd x71_v2_t1
 BV bnd x72_v2_t1
 BV bnd x73_v2_t1
 BV bnd x74_v2_t1
 BV bnd x75_v2_t1
 BV bnd x76_v3_t1
 BV bnd x77_v3_t1
 BV bnd x78_v3_t1
 BV bnd x79_v3_t1
 BV bnd x80_v3_t1
 BV bnd x81_v3_t1
 BV bnd x82_v3_t1
 BV bnd x83_v3_t1
 BV bnd x84_v3_t1
 BV bnd x85_v3_t1
 BV bnd x86_v4_t1
 BV bnd x87_v4_t1
 BV bnd x88_v4_t1
 BV bnd x89_v4_t1
 BV bnd x90_v4_t1
 BV bnd x91_v4_t1
 BV bnd x92_v4_t1
 BV bnd x93_v4_t1
 BV bnd x94_v4_t1
 BV bnd x95_v4_t1
 BV bnd x96_v4_t1
 BV bnd x97_v4_t1
 BV bnd x98_v0_t0
 BV bnd x99_v0_t0
 BV bnd x100_v0_t0
 BV bnd x101_v0_t0
 BV bnd x102_v0_t0
 BV bnd x103_v1_t0
 BV bnd x104_v1_t0
 BV bnd x105_v1_t0
 BV bnd x106_v1_t0
 BV bnd x107_v1_t0
 BV bnd x108_v2_t0
 BV bnd x109_v2_t0
 BV bnd x110_v2_t0
 BV bnd x111_v2_t0
 BV bnd x112_v2_t0
 BV bnd x113_v3_t0
 BV bnd x114_v3_t0
 BV bnd x115_v3_t0
 BV bnd x116_v3_t0
 BV bnd x117_v3_t0
 BV bnd x118_v4_t0
 BV bnd x119_v4_t0
 BV bnd x120_v4_t0
 BV bnd x121_v4_t0
 BV bnd x122_v4_t0
 BV bnd x123_v0_t1
 BV bnd x124_v0_t1
 BV bnd x125_v0_t1
 BV bnd x126_v0_t1
 BV bnd x127_v0_t1
 BV bnd x128_v1_t1
 BV bnd x129_v1_t1
 BV bnd x130_v1_t1
 BV bnd x131_v1_t1
 BV bnd x132_v1_t1
 BV bnd x133_v2_t1
 BV bnd x134_v2_t1
 BV bnd x135_v2_t1
 BV bnd x136_v2_t1
 BV bnd x137_v2_t1
 BV bnd x138_v3_t1
 BV bnd x139_v3_t1
 BV bnd x140_v3_t1
 BV bnd x141_v3_t1
 BV bnd x142_v3_t1
 BV bnd x143_v4_t1
 BV bnd x144_v4_t1
 BV bnd x145_v4_t1
 BV bnd x146_v4_t1
 BV bnd x147_v4_t1
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 BV bnd tot_t1_0
ENDATA
