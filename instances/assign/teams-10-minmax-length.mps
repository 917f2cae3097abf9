NAME teams-10-minmax-length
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
 L window_x124
 L window_x125
 L window_x126
 L window_x127
 L window_x128
 L window_x129
 L window_x130
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x148
 L window_x149
 L window_x150
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x151
 L window_x152
 L window_x153
 L window_x154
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
 L bottleneck_x148
 L bottleneck_x149
 L bottleneck_x150
 L bottleneck_x151
 L bottleneck_x152
 L bottleneck_x153
 L bottleneck_x154
 L bottleneck_x155
 L bottleneck_x156
 L bottleneck_x157
 L bottleneck_x158
 L bottleneck_x159
 L bottleneck_x160
 L bottleneck_x161
 L bottleneck_x162
 L bottleneck_x163
 L bottleneck_x164
 L bottleneck_x165
 L bottleneck_x166
 L bottleneck_x167
 L bottleneck_x168
 L bottleneck_x169
 L bottleneck_x170
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.01816588023562007
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.48796428410160464
 x1_v0_t0 obj 0.01816588023562007
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.48796428410160464
 x2_v0_t0 obj 0.01816588023562007
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.48796428410160464
 x3_v0_t0 obj 0.01816588023562007
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.48796428410160464
 x4_v0_t0 obj 0.01816588023562007
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.48796428410160464
 x5_v0_t0 obj 0.01816588023562007
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.48796428410160464
 x6_v0_t0 obj 0.01816588023562007
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.48796428410160464
 x7_v0_t0 obj 0.01816588023562007
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.48796428410160464
 x8_v0_t0 obj 0.01816588023562007
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.48796428410160464
 x9_v0_t0 obj 0.01816588023562007
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x9_v0_t0 bottleneck_x9 0.48796428410160464
 x10_v1_t0 obj 0.20092514133256723
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.7376869248472738
 x11_v1_t0 obj 0.16375015590845918
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.7084706434034825
 x12_v1_t0 obj 0.20213976266902062
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.7375719591391662
 x13_v1_t0 obj 0.19962367935884073
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.7376280104123258
 x14_v1_t0 obj 0.21360904464742675
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.7364810392805792
 x15_v1_t0 obj 0.2084464867019305
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.7377920404132082
 x16_v1_t0 obj 0.2039288888296302
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.7377510167142953
 x17_v1_t0 obj 0.08006539271047475
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x17_v1_t0 bottleneck_x17 0.7544196720087211
 x18_v2_t0 obj 0.25090927103107774
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.678880476686585
 x19_v2_t0 obj 0.20521186815206416
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.6579532329348481
 x20_v2_t0 obj 0.2570096872897326
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.6786614178401559
 x21_v2_t0 obj 0.048553594337882255
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.7971122587635533
 x22_v2_t0 obj 0.2468178829542663
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x22_v2_t0 bottleneck_x22 0.6798787592949002
 x23_v2_t0 obj 0.2517353248428089
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x23_v2_t0 bottleneck_x23 0.6789150531072015
 x24_v2_t0 obj 0.26383297248148874
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x24_v2_t0 bottleneck_x24 0.6823762204912969
 x25_v2_t0 obj 0.27194362078028594
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x25_v2_t0 bottleneck_x25 0.68120200162801
 x26_v2_t0 obj 0.2675067862423284
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x26_v2_t0 bottleneck_x26 0.6813361230933569
 x27_v3_t0 obj 0.9520003018466114
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x27_v3_t0 bottleneck_x27 0.7500191440964187
 x28_v3_t0 obj 0.6996054047812161
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x28_v3_t0 bottleneck_x28 0.7098324358868332
 x29_v3_t0 obj 0.30853737102626566
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x29_v3_t0 bottleneck_x29 0.7600031906238185
 x30_v3_t0 obj 0.32142655046832674
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x30_v3_t0 bottleneck_x30 0.7589894914283418
 x31_v3_t0 obj 0.31275931058048856
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x31_v3_t0 bottleneck_x31 0.7601993280835965
 x32_v3_t0 obj 0.3045447880861084
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x32_v3_t0 bottleneck_x32 0.7601178638367568
 x33_v3_t0 obj 0.915463988173
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x33_v3_t0 bottleneck_x33 0.7512330907646035
 x34_v3_t0 obj 0.7697166260056223
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x34_v3_t0 bottleneck_x34 0.7529172281967537
 x35_v0_t1 obj 0.30776566789086174
 x35_v0_t1 one_v0 1.0
 x35_v0_t1 teammax_t1 1.0
 x35_v0_t1 teammin_t1 -1.0
 x35_v0_t1 slots_t1 -1.0
 x35_v0_t1 window_x35 1.0
 x35_v0_t1 bottleneck_x35 0.7501152803935417
 x36_v0_t1 obj 0.30776566789086174
 x36_v0_t1 one_v0 1.0
 x36_v0_t1 teammax_t1 1.0
 x36_v0_t1 teammin_t1 -1.0
 x36_v0_t1 slots_t1 -1.0
 x36_v0_t1 window_x36 1.0
 x36_v0_t1 bottleneck_x36 0.7501152803935417
 x37_v0_t1 obj 0.30776566789086174
 x37_v0_t1 one_v0 1.0
 x37_v0_t1 teammax_t1 1.0
 x37_v0_t1 teammin_t1 -1.0
 x37_v0_t1 slots_t1 -1.0
 x37_v0_t1 window_x37 1.0
 x37_v0_t1 bottleneck_x37 0.7501152803935417
 x38_v0_t1 obj 0.30776566789086174
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x38_v0_t1 bottleneck_x38 0.7501152803935417
 x39_v0_t1 obj 0.30776566789086174
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x39_v0_t1 bottleneck_x39 0.7501152803935417
 x40_v0_t1 obj 0.30776566789086174
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.7501152803935417
 x41_v0_t1 obj 0.30776566789086174
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.7501152803935417
 x42_v0_t1 obj 0.30776566789086174
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.7501152803935417
 x43_v0_t1 obj 0.30776566789086174
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x43_v0_t1 bottleneck_x43 0.7501152803935417
 x44_v0_t1 obj 0.30776566789086174
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x44_v0_t1 bottleneck_x44 0.7501152803935417
 x45_v1_t1 obj 0.34679721846024203
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x45_v1_t1 bottleneck_x45 0.831578634029023
 x46_v1_t1 obj 0.12709663295090404
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x46_v1_t1 bottleneck_x46 0.8362554621218744
 x47_v1_t1 obj 0.5952505786523309
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x47_v1_t1 bottleneck_x47 0.8288254949999416
 x48_v1_t1 obj 0.616720052133816
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x48_v1_t1 bottleneck_x48 0.8287560376858983
 x49_v1_t1 obj 0.34155554083811807
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x49_v1_t1 bottleneck_x49 0.831875781381345
 x50_v1_t1 obj 0.3408042902049732
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x50_v1_t1 bottleneck_x50 0.8318618035469705
 x51_v1_t1 obj 0.3377680230608427
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x51_v1_t1 bottleneck_x51 0.8318856130230865
 x52_v1_t1 obj 0.9392497481059703
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x52_v1_t1 bottleneck_x52 0.8729472381116763
 x53_v1_t1 obj 0.9993498105635704
 x53_v1_t1 one_v1 1.0
 x53_v1_t1 teammax_t1 1.0
 x53_v1_t1 teammin_t1 -1.0
 x53_v1_t1 slots_t1 -1.0
 x53_v1_t1 window_x53 1.0
 x53_v1_t1 bottleneck_x53 0.8716184560450038
 x54_v1_t1 obj 0.9690290600228458
 x54_v1_t1 one_v1 1.0
 x54_v1_t1 teammax_t1 1.0
 x54_v1_t1 teammin_t1 -1.0
 x54_v1_t1 slots_t1 -1.0
 x54_v1_t1 window_x54 1.0
 x54_v1_t1 bottleneck_x54 0.8722458165165076
 x55_v2_t1 obj 0.8290993327480827
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x55_v2_t1 bottleneck_x55 0.7913421842468779
 x56_v2_t1 obj 0.8290993327480827
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x56_v2_t1 bottleneck_x56 0.7913421842468779
 x57_v2_t1 obj 0.8290993327480827
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x57_v2_t1 bottleneck_x57 0.7913421842468779
 x58_v2_t1 obj 0.8290993327480827
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x58_v2_t1 bottleneck_x58 0.7913421842468779
 x59_v2_t1 obj 0.10979682180519308
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x59_v2_t1 bottleneck_x59 0.8995160116732713
 x60_v2_t1 obj 0.8290993327480827
 x60_v2_t1 one_v2 1.0
 x60_v2_t1 teammax_t1 1.0
 x60_v2_t1 teammin_t1 -1.0
 x60_v2_t1 slots_t1 -1.0
 x60_v2_t1 window_x60 1.0
 x60_v2_t1 bottleneck_x60 0.7913421842468779
 x61_v2_t1 obj 0.8290993327480827
 x61_v2_t1 one_v2 1.0
 x61_v2_t1 teammax_t1 1.0
 x61_v2_t1 teammin_t1 -1.0
 x61_v2_t1 slots_t1 -1.0
 x61_v2_t1 window_x61 1.0
 x61_v2_t1 bottleneck_x61 0.7913421842468779
 x62_v2_t1 obj 0.8290993327480827
 x62_v2_t1 one_v2 1.0
 x62_v2_t1 teammax_t1 1.0
 x62_v2_t1 teammin_t1 -1.0
 x62_v2_t1 slots_t1 -1.0
 x62_v2_t1 window_x62 1.0
 x62_v2_t1 bottleneck_x62 0.7913421842468779
 x63_v2_t1 obj 0.8290993327480827
 x63_v2_t1 one_v2 1.0
 x63_v2_t1 teammax_t1 1.0
 x63_v2_t1 teammin_t1 -1.0
 x63_v2_t1 slots_t1 -1.0
 x63_v2_t1 window_x63 1.0
 x63_v2_t1 bottleneck_x63 0.7913421842468779
 x64_v2_t1 obj 0.8290993327480827
 x64_v2_t1 one_v2 1.0
 x64_v2_t1 teammax_t1 1.0
 x64_v2_t1 teammin_t1 -1.0
 x64_v2_t1 slots_t1 -1.0
 x64_v2_t1 window_x64 1.0
 x64_v2_t1 bottleneck_x64 0.7913421842468779
 x65_v2_t1 obj 0.8290993327480827
 x65_v2_t1 one_v2 1.0
 x65_v2_t1 teammax_t1 1.0
 x65_v2_t1 teammin_t1 -1.0
 x65_v2_t1 slots_t1 -1.0
 x65_v2_t1 window_x65 1.0
 x65_v2_t1 bottleneck_x65 0.7913421842468779
 x66_v3_t1 obj 1.0
 x66_v3_t1 one_v3 1.0
 x66_v3_t1 teammax_t1 1.0
 x66_v3_t1 teammin_t1 -1.0
 x66_v3_t1 slots_t1 -1.0
 x66_v3_t1 window_x66 1.0
 x66_v3_t1 bottleneck_x66 0.8787699691354199
 x67_v3_t1 obj 0.6742764850393351
 x67_v3_t1 one_v3 1.0
 x67_v3_t1 teammax_t1 1.0
 x67_v3_t1 teammin_t1 -1.0
 x67_v3_t1 slots_t1 -1.0
 x67_v3_t1 window_x67 1.0
 x67_v3_t1 bottleneck_x67 0.8751018839954388
 x68_v3_t1 obj 1.0
 x68_v3_t1 one_v3 1.0
 x68_v3_t1 teammax_t1 1.0
 x68_v3_t1 teammin_t1 -1.0
 x68_v3_t1 slots_t1 -1.0
 x68_v3_t1 window_x68 1.0
 x68_v3_t1 bottleneck_x68 0.8787699691354199
 x69_v3_t1 obj 1.0
 x69_v3_t1 one_v3 1.0
 x69_v3_t1 teammax_t1 1.0
 x69_v3_t1 teammin_t1 -1.0
 x69_v3_t1 slots_t1 -1.0
 x69_v3_t1 window_x69 1.0
 x69_v3_t1 bottleneck_x69 0.8787699691354199
 x70_v3_t1 obj 1.0
 x70_v3_t1 one_v3 1.0
 x70_v3_t1 teammax_t1 1.0
 x70_v3_t1 teammin_t1 -1.0
 x70_v3_t1 slots_t1 -1.0
 x70_v3_t1 window_x70 1.0
 x70_v3_t1 bottleneck_x70 0.8787699691354199
 x71_v3_t1 obj 1.0
 x71_v3_t1 one_v3 1.0
 x71_v3_t1 teammax_t1 1.0
 x71_v3_t1 teammin_t1 -1.0
 x71_v3_t1 slots_t1 -1.0
 x71_v3_t1 window_x71 1.0
 x71_v3_t1 bottleneck_x71 0.8787699691354199
 x72_v3_t1 obj 1.0
 x72_v3_t1 one_v3 1.0
 x72_v3_t1 teammax_t1 1.0
 x72_v3_t1 teammin_t1 -1.0
 x72_v3_t1 slots_t1 -1.0
 x72_v3_t1 window_x72 1.0
 x72_v3_t1 bottleneck_x72 0.8787699691354199
 x73_v3_t1 obj 1.0
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x73_v3_t1 bottleneck_x73 0.8787699691354199
 x74_v3_t1 obj 1.0
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x74_v3_t1 bottleneck_x74 0.8787699691354199
 x75_v3_t1 obj 1.0
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x75_v3_t1 bottleneck_x75 0.8787699691354199
 x76_v0_t2 obj 0.027115463152646496
 x76_v0_t2 one_v0 1.0
 x76_v0_t2 teammax_t2 1.0
 x76_v0_t2 teammin_t2 -1.0
 x76_v0_t2 slots_t2 -1.0
 x76_v0_t2 window_x76 1.0
 x76_v0_t2 bottleneck_x76 0.5941329964286008
 x77_v0_t2 obj 0.027115463152646496
 x77_v0_t2 one_v0 1.0
 x77_v0_t2 teammax_t2 1.0
 x77_v0_t2 teammin_t2 -1.0
 x77_v0_t2 slots_t2 -1.0
 x77_v0_t2 window_x77 1.0
 x77_v0_t2 bottleneck_x77 0.5941329964286008
 x78_v0_t2 obj 0.027115463152646496
 x78_v0_t2 one_v0 1.0
 x78_v0_t2 teammax_t2 1.0
 x78_v0_t2 teammin_t2 -1.0
 x78_v0_t2 slots_t2 -1.0
 x78_v0_t2 window_x78 1.0
 x78_v0_t2 bottleneck_x78 0.5941329964286008
 x79_v0_t2 obj 0.027115463152646496
 x79_v0_t2 one_v0 1.0
 x79_v0_t2 teammax_t2 1.0
 x79_v0_t2 teammin_t2 -1.0
 x79_v0_t2 slots_t2 -1.0
 x79_v0_t2 window_x79 1.0
 x79_v0_t2 bottleneck_x79 0.5941329964286008
 x80_v0_t2 obj 0.027115463152646496
 x80_v0_t2 one_v0 1.0
 x80_v0_t2 teammax_t2 1.0
 x80_v0_t2 teammin_t2 -1.0
 x80_v0_t2 slots_t2 -1.0
 x80_v0_t2 window_x80 1.0
 x80_v0_t2 bottleneck_x80 0.5941329964286008
 x81_v0_t2 obj 0.027115463152646496
 x81_v0_t2 one_v0 1.0
 x81_v0_t2 teammax_t2 1.0
 x81_v0_t2 teammin_t2 -1.0
 x81_v0_t2 slots_t2 -1.0
 x81_v0_t2 window_x81 1.0
 x81_v0_t2 bottleneck_x81 0.5941329964286008
 x82_v0_t2 obj 0.027115463152646496
 x82_v0_t2 one_v0 1.0
 x82_v0_t2 teammax_t2 1.0
 x82_v0_t2 teammin_t2 -1.0
 x82_v0_t2 slots_t2 -1.0
 x82_v0_t2 window_x82 1.0
 x82_v0_t2 bottleneck_x82 0.5941329964286008
 x83_v0_t2 obj 0.027115463152646496
 x83_v0_t2 one_v0 1.0
 x83_v0_t2 teammax_t2 1.0
 x83_v0_t2 teammin_t2 -1.0
 x83_v0_t2 slots_t2 -1.0
 x83_v0_t2 window_x83 1.0
 x83_v0_t2 bottleneck_x83 0.5941329964286008
 x84_v0_t2 obj 0.027115463152646496
 x84_v0_t2 one_v0 1.0
 x84_v0_t2 teammax_t2 1.0
 x84_v0_t2 teammin_t2 -1.0
 x84_v0_t2 slots_t2 -1.0
 x84_v0_t2 window_x84 1.0
 x84_v0_t2 bottleneck_x84 0.5941329964286008
 x85_v0_t2 obj 0.027115463152646496
 x85_v0_t2 one_v0 1.0
 x85_v0_t2 teammax_t2 1.0
 x85_v0_t2 teammin_t2 -1.0
 x85_v0_t2 slots_t2 -1.0
 x85_v0_t2 window_x85 1.0
 x85_v0_t2 bottleneck_x85 0.5941329964286008
 x86_v1_t2 obj 0.3023251969002501
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x86_v1_t2 bottleneck_x86 0.9009276975953564
 x87_v1_t2 obj 0.16202621471472886
 x87_v1_t2 one_v1 1.0
 x87_v1_t2 teammax_t2 1.0
 x87_v1_t2 teammin_t2 -1.0
 x87_v1_t2 slots_t2 -1.0
 x87_v1_t2 window_x87 1.0
 x87_v1_t2 bottleneck_x87 0.9030781773159056
 x88_v1_t2 obj 0.3027928669141459
 x88_v1_t2 one_v1 1.0
 x88_v1_t2 teammax_t2 1.0
 x88_v1_t2 teammin_t2 -1.0
 x88_v1_t2 slots_t2 -1.0
 x88_v1_t2 window_x88 1.0
 x88_v1_t2 bottleneck_x88 0.9009238097344406
 x89_v1_t2 obj 0.308797245454439
 x89_v1_t2 one_v1 1.0
 x89_v1_t2 teammax_t2 1.0
 x89_v1_t2 teammin_t2 -1.0
 x89_v1_t2 slots_t2 -1.0
 x89_v1_t2 window_x89 1.0
 x89_v1_t2 bottleneck_x89 0.900901427243687
 x90_v1_t2 obj 0.3046963451929254
 x90_v1_t2 one_v1 1.0
 x90_v1_t2 teammax_t2 1.0
 x90_v1_t2 teammin_t2 -1.0
 x90_v1_t2 slots_t2 -1.0
 x90_v1_t2 window_x90 1.0
 x90_v1_t2 bottleneck_x90 0.9009150736765236
 x91_v1_t2 obj 0.30838466485875754
 x91_v1_t2 one_v1 1.0
 x91_v1_t2 teammax_t2 1.0
 x91_v1_t2 teammin_t2 -1.0
 x91_v1_t2 slots_t2 -1.0
 x91_v1_t2 window_x91 1.0
 x91_v1_t2 bottleneck_x91 0.9009051230637269
 x92_v1_t2 obj 0.3025427437723114
 x92_v1_t2 one_v1 1.0
 x92_v1_t2 teammax_t2 1.0
 x92_v1_t2 teammin_t2 -1.0
 x92_v1_t2 slots_t2 -1.0
 x92_v1_t2 window_x92 1.0
 x92_v1_t2 bottleneck_x92 0.9009281828892861
 x93_v1_t2 obj 0.19830782667352512
 x93_v1_t2 one_v1 1.0
 x93_v1_t2 teammax_t2 1.0
 x93_v1_t2 teammin_t2 -1.0
 x93_v1_t2 slots_t2 -1.0
 x93_v1_t2 window_x93 1.0
 x93_v1_t2 bottleneck_x93 0.9018879155768765
 x94_v2_t2 obj 0.12771374947399863
 x94_v2_t2 one_v2 1.0
 x94_v2_t2 teammax_t2 1.0
 x94_v2_t2 teammin_t2 -1.0
 x94_v2_t2 slots_t2 -1.0
 x94_v2_t2 window_x94 1.0
 x94_v2_t2 bottleneck_x94 0.8572501042981636
 x95_v2_t2 obj 0.12771374947399863
 x95_v2_t2 one_v2 1.0
 x95_v2_t2 teammax_t2 1.0
 x95_v2_t2 teammin_t2 -1.0
 x95_v2_t2 slots_t2 -1.0
 x95_v2_t2 window_x95 1.0
 x95_v2_t2 bottleneck_x95 0.8572501042981636
 x96_v2_t2 obj 0.12771374947399863
 x96_v2_t2 one_v2 1.0
 x96_v2_t2 teammax_t2 1.0
 x96_v2_t2 teammin_t2 -1.0
 x96_v2_t2 slots_t2 -1.0
 x96_v2_t2 window_x96 1.0
 x96_v2_t2 bottleneck_x96 0.8572501042981636
 x97_v2_t2 obj 0.04591620599004479
 x97_v2_t2 one_v2 1.0
 x97_v2_t2 teammax_t2 1.0
 x97_v2_t2 teammin_t2 -1.0
 x97_v2_t2 slots_t2 -1.0
 x97_v2_t2 window_x97 1.0
 x97_v2_t2 bottleneck_x97 0.9528994142467885
 x98_v2_t2 obj 0.12771374947399863
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x98_v2_t2 bottleneck_x98 0.8572501042981636
 x99_v2_t2 obj 0.12771374947399863
 x99_v2_t2 one_v2 1.0
 x99_v2_t2 teammax_t2 1.0
 x99_v2_t2 teammin_t2 -1.0
 x99_v2_t2 slots_t2 -1.0
 x99_v2_t2 window_x99 1.0
 x99_v2_t2 bottleneck_x99 0.8572501042981636
 x100_v2_t2 obj 0.12771374947399863
 x100_v2_t2 one_v2 1.0
 x100_v2_t2 teammax_t2 1.0
 x100_v2_t2 teammin_t2 -1.0
 x100_v2_t2 slots_t2 -1.0
 x100_v2_t2 window_x100 1.0
 x100_v2_t2 bottleneck_x100 0.8572501042981636
 x101_v2_t2 obj 0.12771374947399863
 x101_v2_t2 one_v2 1.0
 x101_v2_t2 teammax_t2 1.0
 x101_v2_t2 teammin_t2 -1.0
 x101_v2_t2 slots_t2 -1.0
 x101_v2_t2 window_x101 1.0
 x101_v2_t2 bottleneck_x101 0.8572501042981636
 x102_v2_t2 obj 0.12771374947399863
 x102_v2_t2 one_v2 1.0
 x102_v2_t2 teammax_t2 1.0
 x102_v2_t2 teammin_t2 -1.0
 x102_v2_t2 slots_t2 -1.0
 x102_v2_t2 window_x102 1.0
 x102_v2_t2 bottleneck_x102 0.8572501042981636
 x103_v3_t2 obj 0.3888726888463983
 x103_v3_t2 one_v3 1.0
 x103_v3_t2 teammax_t2 1.0
 x103_v3_t2 teammin_t2 -1.0
 x103_v3_t2 slots_t2 -1.0
 x103_v3_t2 window_x103 1.0
 x103_v3_t2 bottleneck_x103 0.899153848691404
 x104_v3_t2 obj 0.5030091763040927
 x104_v3_t2 one_v3 1.0
 x104_v3_t2 teammax_t2 1.0
 x104_v3_t2 teammin_t2 -1.0
 x104_v3_t2 slots_t2 -1.0
 x104_v3_t2 window_x104 1.0
 x104_v3_t2 bottleneck_x104 0.899140135951012
 x105_v3_t2 obj 0.8134312399804804
 x105_v3_t2 one_v3 1.0
 x105_v3_t2 teammax_t2 1.0
 x105_v3_t2 teammin_t2 -1.0
 x105_v3_t2 slots_t2 -1.0
 x105_v3_t2 window_x105 1.0
 x105_v3_t2 bottleneck_x105 0.9258182144569239
 x106_v3_t2 obj 0.5101284371113959
 x106_v3_t2 one_v3 1.0
 x106_v3_t2 teammax_t2 1.0
 x106_v3_t2 teammin_t2 -1.0
 x106_v3_t2 slots_t2 -1.0
 x106_v3_t2 window_x106 1.0
 x106_v3_t2 bottleneck_x106 0.930265148038158
 x107_v3_t2 obj 0.3807138431022657
 x107_v3_t2 one_v3 1.0
 x107_v3_t2 teammax_t2 1.0
 x107_v3_t2 teammin_t2 -1.0
 x107_v3_t2 slots_t2 -1.0
 x107_v3_t2 window_x107 1.0
 x107_v3_t2 bottleneck_x107 0.9323683581702952
 x108_v3_t2 obj 0.8765434651235843
 x108_v3_t2 one_v3 1.0
 x108_v3_t2 teammax_t2 1.0
 x108_v3_t2 teammin_t2 -1.0
 x108_v3_t2 slots_t2 -1.0
 x108_v3_t2 window_x108 1.0
 x108_v3_t2 bottleneck_x108 0.9218495986397017
 x109_v3_t2 obj 0.37164978080459765
 x109_v3_t2 one_v3 1.0
 x109_v3_t2 teammax_t2 1.0
 x109_v3_t2 teammin_t2 -1.0
 x109_v3_t2 slots_t2 -1.0
 x109_v3_t2 window_x109 1.0
 x109_v3_t2 bottleneck_x109 0.8997265186036552
 x110_v3_t2 obj 0.3494352810941825
 x110_v3_t2 one_v3 1.0
 x110_v3_t2 teammax_t2 1.0
 x110_v3_t2 teammin_t2 -1.0
 x110_v3_t2 slots_t2 -1.0
 x110_v3_t2 window_x110 1.0
 x110_v3_t2 bottleneck_x110 0.9005627850467915
 x111_v0_t0 obj 0.01816588023562007
 x111_v0_t0 one_v0 1.0
 x111_v0_t0 teammax_t0 1.0
 x111_v0_t0 teammin_t0 -1.0
 x111_v0_t0 slots_t0 -1.0
 x111_v0_t0 window_x111 1.0
 x111_v0_t0 bottleneck_x111 0.48796428410160464
 x112_v0_t0 obj 0.01816588023562007
 x112_v0_t0 one_v0 1.0
 x112_v0_t0 teammax_t0 1.0
 x112_v0_t0 teammin_t0 -1.0
 x112_v0_t0 slots_t0 -1.0
 x112_v0_t0 window_x112 1.0
 x112_v0_t0 bottleneck_x112 0.48796428410160464
 x113_v0_t0 obj 0.01816588023562007
 x113_v0_t0 one_v0 1.0
 x113_v0_t0 teammax_t0 1.0
 x113_v0_t0 teammin_t0 -1.0
 x113_v0_t0 slots_t0 -1.0
 x113_v0_t0 window_x113 1.0
 x113_v0_t0 bottleneck_x113 0.48796428410160464
 x114_v0_t0 obj 0.01816588023562007
 x114_v0_t0 one_v0 1.0
 x114_v0_t0 teammax_t0 1.0
 x114_v0_t0 teammin_t0 -1.0
 x114_v0_t0 slots_t0 -1.0
 x114_v0_t0 window_x114 1.0
 x114_v0_t0 bottleneck_x114 0.48796428410160464
 x115_v0_t0 obj 0.01816588023562007
 x115_v0_t0 one_v0 1.0
 x115_v0_t0 teammax_t0 1.0
 x115_v0_t0 teammin_t0 -1.0
 x115_v0_t0 slots_t0 -1.0
 x115_v0_t0 window_x115 1.0
 x115_v0_t0 bottleneck_x115 0.48796428410160464
 x116_v1_t0 obj 0.6035765326900279
 x116_v1_t0 one_v1 1.0
 x116_v1_t0 teammax_t0 1.0
 x116_v1_t0 teammin_t0 -1.0
 x116_v1_t0 slots_t0 -1.0
 x116_v1_t0 window_x116 1.0
 x116_v1_t0 bottleneck_x116 0.8569071546951086
 x117_v1_t0 obj 0.6034582544824968
 x117_v1_t0 one_v1 1.0
 x117_v1_t0 teammax_t0 1.0
 x117_v1_t0 teammin_t0 -1.0
 x117_v1_t0 slots_t0 -1.0
 x117_v1_t0 window_x117 1.0
 x117_v1_t0 bottleneck_x117 0.8841954206927417
 x118_v1_t0 obj 0.7661259363780745
 x118_v1_t0 one_v1 1.0
 x118_v1_t0 teammax_t0 1.0
 x118_v1_t0 teammin_t0 -1.0
 x118_v1_t0 slots_t0 -1.0
 x118_v1_t0 window_x118 1.0
 x118_v1_t0 bottleneck_x118 0.8930911322249062
 x119_v1_t0 obj 0.6035765326900279
 x119_v1_t0 one_v1 1.0
 x119_v1_t0 teammax_t0 1.0
 x119_v1_t0 teammin_t0 -1.0
 x119_v1_t0 slots_t0 -1.0
 x119_v1_t0 window_x119 1.0
 x119_v1_t0 bottleneck_x119 0.8569071546951086
 x120_v1_t0 obj 0.6034582544824968
 x120_v1_t0 one_v1 1.0
 x120_v1_t0 teammax_t0 1.0
 x120_v1_t0 teammin_t0 -1.0
 x120_v1_t0 slots_t0 -1.0
 x120_v1_t0 window_x120 1.0
 x120_v1_t0 bottleneck_x120 0.8841954206927417
 x121_v2_t0 obj 0.15204677982926448
 x121_v2_t0 one_v2 1.0
 x121_v2_t0 teammax_t0 1.0
 x121_v2_t0 teammin_t0 -1.0
 x121_v2_t0 slots_t0 -1.0
 x121_v2_t0 window_x121 1.0
 x121_v2_t0 bottleneck_x121 0.71526160028459
 x122_v2_t0 obj 0.22628868608259248
 x122_v2_t0 one_v2 1.0
 x122_v2_t0 teammax_t0 1.0
 x122_v2_t0 teammin_t0 -1.0
 x122_v2_t0 slots_t0 -1.0
 x122_v2_t0 window_x122 1.0
 x122_v2_t0 bottleneck_x122 0.7376241725215169
 x123_v2_t0 obj 0.15204677982926448
 x123_v2_t0 one_v2 1.0
 x123_v2_t0 teammax_t0 1.0
 x123_v2_t0 teammin_t0 -1.0
 x123_v2_t0 slots_t0 -1.0
 x123_v2_t0 window_x123 1.0
 x123_v2_t0 bottleneck_x123 0.71526160028459
 x124_v2_t0 obj 0.22628868608259248
 x124_v2_t0 one_v2 1.0
 x124_v2_t0 teammax_t0 1.0
 x124_v2_t0 teammin_t0 -1.0
 x124_v2_t0 slots_t0 -1.0
 x124_v2_t0 window_x124 1.0
 x124_v2_t0 bottleneck_x124 0.7376241725215169
 x125_v2_t0 obj 0.21189983087609915
 x125_v2_t0 one_v2 1.0
 x125_v2_t0 teammax_t0 1.0
 x125_v2_t0 teammin_t0 -1.0
 x125_v2_t0 slots_t0 -1.0
 x125_v2_t0 window_x125 1.0
 x125_v2_t0 bottleneck_x125 0.9057205169894733
 x126_v3_t0 obj 0.20581816822934068
 x126_v3_t0 one_v3 1.0
 x126_v3_t0 teammax_t0 1.0
 x126_v3_t0 teammin_t0 -1.0
 x126_v3_t0 slots_t0 -1.0
 x126_v3_t0 window_x126 1.0
 x126_v3_t0 bottleneck_x126 0.7884860578992544
 x127_v3_t0 obj 0.20581816822934068
 x127_v3_t0 one_v3 1.0
 x127_v3_t0 teammax_t0 1.0
 x127_v3_t0 teammin_t0 -1.0
 x127_v3_t0 slots_t0 -1.0
 x127_v3_t0 window_x127 1.0
 x127_v3_t0 bottleneck_x127 0.7884860578992544
 x128_v3_t0 obj 0.20568043636925476
 x128_v3_t0 one_v3 1.0
 x128_v3_t0 teammax_t0 1.0
 x128_v3_t0 teammin_t0 -1.0
 x128_v3_t0 slots_t0 -1.0
 x128_v3_t0 window_x128 1.0
 x128_v3_t0 bottleneck_x128 0.8157743238968874
 x129_v3_t0 obj 0.20568043636925476
 x129_v3_t0 one_v3 1.0
 x129_v3_t0 teammax_t0 1.0
 x129_v3_t0 teammin_t0 -1.0
 x129_v3_t0 slots_t0 -1.0
 x129_v3_t0 window_x129 1.0
 x129_v3_t0 bottleneck_x129 0.8157743238968874
 x130_v3_t0 obj 0.20581816822934068
 x130_v3_t0 one_v3 1.0
 x130_v3_t0 teammax_t0 1.0
 x130_v3_t0 teammin_t0 -1.0
 x130_v3_t0 slots_t0 -1.0
 x130_v3_t0 window_x130 1.0
 x130_v3_t0 bottleneck_x130 0.7884860578992544
 x131_v0_t1 obj 0.30776566789086174
 x131_v0_t1 one_v0 1.0
 x131_v0_t1 teammax_t1 1.0
 x131_v0_t1 teammin_t1 -1.0
 x131_v0_t1 slots_t1 -1.0
 x131_v0_t1 window_x131 1.0
 x131_v0_t1 bottleneck_x131 0.7501152803935417
 x132_v0_t1 obj 0.30776566789086174
 x132_v0_t1 one_v0 1.0
 x132_v0_t1 teammax_t1 1.0
 x132_v0_t1 teammin_t1 -1.0
 x132_v0_t1 slots_t1 -1.0
 x132_v0_t1 window_x132 1.0
 x132_v0_t1 bottleneck_x132 0.7501152803935417
 x133_v0_t1 obj 0.30776566789086174
 x133_v0_t1 one_v0 1.0
 x133_v0_t1 teammax_t1 1.0
 x133_v0_t1 teammin_t1 -1.0
 x133_v0_t1 slots_t1 -1.0
 x133_v0_t1 window_x133 1.0
 x133_v0_t1 bottleneck_x133 0.7501152803935417
 x134_v0_t1 obj 0.30776566789086174
 x134_v0_t1 one_v0 1.0
 x134_v0_t1 teammax_t1 1.0
 x134_v0_t1 teammin_t1 -1.0
 x134_v0_t1 slots_t1 -1.0
 x134_v0_t1 window_x134 1.0
 x134_v0_t1 bottleneck_x134 0.7501152803935417
 x135_v0_t1 obj 0.30776566789086174
 x135_v0_t1 one_v0 1.0
 x135_v0_t1 teammax_t1 1.0
 x135_v0_t1 teammin_t1 -1.0
 x135_v0_t1 slots_t1 -1.0
 x135_v0_t1 window_x135 1.0
 x135_v0_t1 bottleneck_x135 0.7501152803935417
 x136_v1_t1 obj 0.3090832010295716
 x136_v1_t1 one_v1 1.0
 x136_v1_t1 teammax_t1 1.0
 x136_v1_t1 teammin_t1 -1.0
 x136_v1_t1 slots_t1 -1.0
 x136_v1_t1 window_x136 1.0
 x136_v1_t1 bottleneck_x136 0.8332526863975079
 x137_v1_t1 obj 0.2945398836488996
 x137_v1_t1 one_v1 1.0
 x137_v1_t1 teammax_t1 1.0
 x137_v1_t1 teammin_t1 -1.0
 x137_v1_t1 slots_t1 -1.0
 x137_v1_t1 window_x137 1.0
 x137_v1_t1 bottleneck_x137 0.848631020817102
 x138_v1_t1 obj 0.3090832010295716
 x138_v1_t1 one_v1 1.0
 x138_v1_t1 teammax_t1 1.0
 x138_v1_t1 teammin_t1 -1.0
 x138_v1_t1 slots_t1 -1.0
 x138_v1_t1 window_x138 1.0
 x138_v1_t1 bottleneck_x138 0.8332526863975079
 x139_v1_t1 obj 0.24116830738353245
 x139_v1_t1 one_v1 1.0
 x139_v1_t1 teammax_t1 1.0
 x139_v1_t1 teammin_t1 -1.0
 x139_v1_t1 slots_t1 -1.0
 x139_v1_t1 window_x139 1.0
 x139_v1_t1 bottleneck_x139 0.8804323915505022
 x140_v1_t1 obj 0.1209723148334195
 x140_v1_t1 one_v1 1.0
 x140_v1_t1 teammax_t1 1.0
 x140_v1_t1 teammin_t1 -1.0
 x140_v1_t1 slots_t1 -1.0
 x140_v1_t1 window_x140 1.0
 x140_v1_t1 bottleneck_x140 0.9641616638498498
 x141_v2_t1 obj 0.8290993327480827
 x141_v2_t1 one_v2 1.0
 x141_v2_t1 teammax_t1 1.0
 x141_v2_t1 teammin_t1 -1.0
 x141_v2_t1 slots_t1 -1.0
 x141_v2_t1 window_x141 1.0
 x141_v2_t1 bottleneck_x141 0.7913421842468779
 x142_v2_t1 obj 0.8290993327480827
 x142_v2_t1 one_v2 1.0
 x142_v2_t1 teammax_t1 1.0
 x142_v2_t1 teammin_t1 -1.0
 x142_v2_t1 slots_t1 -1.0
 x142_v2_t1 window_x142 1.0
 x142_v2_t1 bottleneck_x142 0.7913421842468779
 x143_v2_t1 obj 0.8290993327480827
 x143_v2_t1 one_v2 1.0
 x143_v2_t1 teammax_t1 1.0
 x143_v2_t1 teammin_t1 -1.0
 x143_v2_t1 slots_t1 -1.0
 x143_v2_t1 window_x143 1.0
 x143_v2_t1 bottleneck_x143 0.7913421842468779
 x144_v2_t1 obj 0.8290993327480827
 x144_v2_t1 one_v2 1.0
 x144_v2_t1 teammax_t1 1.0
 x144_v2_t1 teammin_t1 -1.0
 x144_v2_t1 slots_t1 -1.0
 x144_v2_t1 window_x144 1.0
 x144_v2_t1 bottleneck_x144 0.7913421842468779
 x145_v2_t1 obj 0.8290993327480827
 x145_v2_t1 one_v2 1.0
 x145_v2_t1 teammax_t1 1.0
 x145_v2_t1 teammin_t1 -1.0
 x145_v2_t1 slots_t1 -1.0
 x145_v2_t1 window_x145 1.0
 x145_v2_t1 bottleneck_x145 0.7913421842468779
 x146_v3_t1 obj 1.0
 x146_v3_t1 one_v3 1.0
 x146_v3_t1 teammax_t1 1.0
 x146_v3_t1 teammin_t1 -1.0
 x146_v3_t1 slots_t1 -1.0
 x146_v3_t1 window_x146 1.0
 x146_v3_t1 bottleneck_x146 0.8787699691354199
 x147_v3_t1 obj 1.0
 x147_v3_t1 one_v3 1.0
 x147_v3_t1 teammax_t1 1.0
 x147_v3_t1 teammin_t1 -1.0
 x147_v3_t1 slots_t1 -1.0
 x147_v3_t1 window_x147 1.0
 x147_v3_t1 bottleneck_x147 0.8787699691354199
 x148_v3_t1 obj 1.0
 x148_v3_t1 one_v3 1.0
 x148_v3_t1 teammax_t1 1.0
 x148_v3_t1 teammin_t1 -1.0
 x148_v3_t1 slots_t1 -1.0
 x148_v3_t1 window_x148 1.0
 x148_v3_t1 bottleneck_x148 0.8787699691354199
 x149_v3_t1 obj 1.0
 x149_v3_t1 one_v3 1.0
 x149_v3_t1 teammax_t1 1.0
 x149_v3_t1 teammin_t1 -1.0
 x149_v3_t1 slots_t1 -1.0
 x149_v3_t1 window_x149 1.0
 x149_v3_t1 bottleneck_x149 0.8787699691354199
 x150_v3_t1 obj 1.0
 x150_v3_t1 one_v3 1.0
 x150_v3_t1 teammax_t1 1.0
 x150_v3_t1 teammin_t1 -1.0
 x150_v3_t1 slots_t1 -1.0
 x150_v3_t1 window_x150 1.0
 x150_v3_t1 bottleneck_x150 0.8787699691354199
 x151_v0_t2 obj 0.027115463152646496
 x151_v0_t2 one_v0 1.0
 x151_v0_t2 teammax_t2 1.0
 x151_v0_t2 teammin_t2 -1.0
 x151_v0_t2 slots_t2 -1.0
 x151_v0_t2 window_x151 1.0
 x151_v0_t2 bottleneck_x151 0.5941329964286008
 x152_v0_t2 obj 0.027115463152646496
 x152_v0_t2 one_v0 1.0
 x152_v0_t2 teammax_t2 1.0
 x152_v0_t2 teammin_t2 -1.0
 x152_v0_t2 slots_t2 -1.0
 x152_v0_t2 window_x152 1.0
 x152_v0_t2 bottleneck_x152 0.5941329964286008
 x153_v0_t2 obj 0.027115463152646496
 x153_v0_t2 one_v0 1.0
 x153_v0_t2 teammax_t2 1.0
 x153_v0_t2 teammin_t2 -1.0
 x153_v0_t2 slots_t2 -1.0
 x153_v0_t2 window_x153 1.0
 x153_v0_t2 bottleneck_x153 0.5941329964286008
 x154_v0_t2 obj 0.027115463152646496
 x154_v0_t2 one_v0 1.0
 x154_v0_t2 teammax_t2 1.0
 x154_v0_t2 teammin_t2 -1.0
 x154_v0_t2 slots_t2 -1.0
 x154_v0_t2 window_x154 1.0
 x154_v0_t2 bottleneck_x154 0.5941329964286008
 x155_v0_t2 obj 0.027115463152646496
 x155_v0_t2 one_v0 1.0
 x155_v0_t2 teammax_t2 1.0
 x155_v0_t2 teammin_t2 -1.0
 x155_v0_t2 slots_t2 -1.0
 x155_v0_t2 window_x155 1.0
 x155_v0_t2 bottleneck_x155 0.5941329964286008
 x156_v1_t2 obj 0.6028280570541901
 x156_v1_t2 one_v1 1.0
 x156_v1_t2 teammax_t2 1.0
 x156_v1_t2 teammin_t2 -1.0
 x156_v1_t2 slots_t2 -1.0
 x156_v1_t2 window_x156 1.0
 x156_v1_t2 bottleneck_x156 0.999940428544085
 x157_v1_t2 obj 0.29475295257552553
 x157_v1_t2 one_v1 1.0
 x157_v1_t2 teammax_t2 1.0
 x157_v1_t2 teammin_t2 -1.0
 x157_v1_t2 slots_t2 -1.0
 x157_v1_t2 window_x157 1.0
 x157_v1_t2 bottleneck_x157 1.0
 x158_v1_t2 obj 0.29475295257552553
 x158_v1_t2 one_v1 1.0
 x158_v1_t2 teammax_t2 1.0
 x158_v1_t2 teammin_t2 -1.0
 x158_v1_t2 slots_t2 -1.0
 x158_v1_t2 window_x158 1.0
 x158_v1_t2 bottleneck_x158 1.0
 x159_v1_t2 obj 0.29475295257552553
 x159_v1_t2 one_v1 1.0
 x159_v1_t2 teammax_t2 1.0
 x159_v1_t2 teammin_t2 -1.0
 x159_v1_t2 slots_t2 -1.0
 x159_v1_t2 window_x159 1.0
 x159_v1_t2 bottleneck_x159 1.0
 x160_v1_t2 obj 0.6028280570541901
 x160_v1_t2 one_v1 1.0
 x160_v1_t2 teammax_t2 1.0
 x160_v1_t2 teammin_t2 -1.0
 x160_v1_t2 slots_t2 -1.0
 x160_v1_t2 window_x160 1.0
 x160_v1_t2 bottleneck_x160 0.999940428544085
 x161_v2_t2 obj 0.12771374947399863
 x161_v2_t2 one_v2 1.0
 x161_v2_t2 teammax_t2 1.0
 x161_v2_t2 teammin_t2 -1.0
 x161_v2_t2 slots_t2 -1.0
 x161_v2_t2 window_x161 1.0
 x161_v2_t2 bottleneck_x161 0.8572501042981636
 x162_v2_t2 obj 0.12771374947399863
 x162_v2_t2 one_v2 1.0
 x162_v2_t2 teammax_t2 1.0
 x162_v2_t2 teammin_t2 -1.0
 x162_v2_t2 slots_t2 -1.0
 x162_v2_t2 window_x162 1.0
 x162_v2_t2 bottleneck_x162 0.8572501042981636
 x163_v2_t2 obj 0.12771374947399863
 x163_v2_t2 one_v2 1.0
 x163_v2_t2 teammax_t2 1.0
 x163_v2_t2 teammin_t2 -1.0
 x163_v2_t2 slots_t2 -1.0
 x163_v2_t2 window_x163 1.0
 x163_v2_t2 bottleneck_x163 0.8572501042981636
 x164_v2_t2 obj 0.12771374947399863
 x164_v2_t2 one_v2 1.0
 x164_v2_t2 teammax_t2 1.0
 x164_v2_t2 teammin_t2 -1.0
 x164_v2_t2 slots_t2 -1.0
 x164_v2_t2 window_x164 1.0
 x164_v2_t2 bottleneck_x164 0.8572501042981636
 x165_v2_t2 obj 0.12771374947399863
 x165_v2_t2 one_v2 1.0
 x165_v2_t2 teammax_t2 1.0
 x165_v2_t2 teammin_t2 -1.0
 x165_v2_t2 slots_t2 -1.0
 x165_v2_t2 window_x165 1.0
 x165_v2_t2 bottleneck_x165 0.8572501042981636
 x166_v3_t2 obj 0.20494658804813443
 x166_v3_t2 one_v3 1.0
 x166_v3_t2 teammax_t2 1.0
 x166_v3_t2 teammin_t2 -1.0
 x166_v3_t2 slots_t2 -1.0
 x166_v3_t2 window_x166 1.0
 x166_v3_t2 bottleneck_x166 0.931519331748231
 x167_v3_t2 obj 0.221435677451291
 x167_v3_t2 one_v3 1.0
 x167_v3_t2 teammax_t2 1.0
 x167_v3_t2 teammin_t2 -1.0
 x167_v3_t2 slots_t2 -1.0
 x167_v3_t2 window_x167 1.0
 x167_v3_t2 bottleneck_x167 0.9391681861639151
 x168_v3_t2 obj 0.20494658804813443
 x168_v3_t2 one_v3 1.0
 x168_v3_t2 teammax_t2 1.0
 x168_v3_t2 teammin_t2 -1.0
 x168_v3_t2 slots_t2 -1.0
 x168_v3_t2 window_x168 1.0
 x168_v3_t2 bottleneck_x168 0.931519331748231
 x169_v3_t2 obj 0.221435677451291
 x169_v3_t2 one_v3 1.0
 x169_v3_t2 teammax_t2 1.0
 x169_v3_t2 teammin_t2 -1.0
 x169_v3_t2 slots_t2 -1.0
 x169_v3_t2 window_x169 1.0
 x169_v3_t2 bottleneck_x169 0.9391681861639151
 x170_v3_t2 obj 0.221435677451291
 x170_v3_t2 one_v3 1.0
 x170_v3_t2 teammax_t2 1.0
 x170_v3_t2 teammin_t2 -1.0
 x170_v3_t2 slots_t2 -1.0
 x170_v3_t2 window_x170 1.0
 x170_v3_t2 bottleneck_x170 0.9391681861639151
 y0 obj -4.0
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.0
 y1 teammax_t1 -3.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -4.0
 y2 teammax_t2 -2.0
 y2 teammin_t2 2.0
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
 tot_t0_0 window_x32 -1.0
 tot_t0_0 window_x33 -1.0
 tot_t0_0 window_x34 -1.0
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
 tot_t0_0 window_x123 -1.0
 tot_t0_0 window_x124 -1.0
 tot_t0_0 window_x125 -1.0
 tot_t0_0 window_x126 -1.0
 tot_t0_0 window_x127 -1.0
 tot_t0_0 window_x128 -1.0
 tot_t0_0 window_x129 -1.0
 tot_t0_0 window_x130 -1.0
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
 tot_t1_0 window_x148 -1.0
 tot_t1_0 window_x149 -1.0
 tot_t1_0 window_x150 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t2_1 obj -1.0
 z_t2_1 slots_t2 1.0
 z_t2_2 obj -0.5
 z_t2_2 slots_t2 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t2_0 obj 0.0
 tot_t2_0 tot_t2 1.0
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
 tot_t2_0 window_x151 -1.0
 tot_t2_0 window_x152 -1.0
 tot_t2_0 window_x153 -1.0
 tot_t2_0 window_x154 -1.0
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
 bottleneck bottleneck_x148 -1.0
 bottleneck bottleneck_x149 -1.0
 bottleneck bottleneck_x150 -1.0
 bottleneck bottleneck_x151 -1.0
 bottleneck bottleneck_x152 -1.0
 bottleneck bottleneck_x153 -1.0
 bottleneck bottleneck_x154 -1.0
 bottleneck bottleneck_x155 -1.0
 bottleneck bottleneck_x156 -1.0
 bottleneck bottleneck_x157 -1.0
 bottleneck bottleneck_x158 -1.0
 bottleneck bottleneck_x159 -1.0
 bottleneck bottleneck_x160 -1.0
 bottleneck bottleneck_x161 -1.0
 bottleneck bottleneck_x162 -1.0
 bottleneck bottleneck_x163 -1.0
 bottleneck bottleneck_x164 -1.0
 bottleneck bottleneck_x165 -1.0
 bottleneck bottleneck_x166 -1.0
 bottleneck bottleneck_x167 -1.0
 bottleneck bottleneck_x168 -1.0
 bottleneck bottleneck_x169 -1.0
 bottleneck bottleneck_x170 -1.0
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
 BV bnd x8_v0_t0
 BV bnd x9_v0_t0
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
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v3_t0
 BV bnd x35_v0_t1
 BV bnd x36_v0_t1
 BV bnd x37_v0_t1
 BV bnd x38_v0_t1
 BV bnd x39_v0_t1
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v0_t1
 BV bnd x45_v1_t1
 BV bnd x46_v1_t1
 BV bnd x47_v1_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 BV bnd x50_v1_t1
 BV bnd x51_v1_t1
 BV bnd x52_v1_t1
 BV bnd x53_v1_t1
 BV bnd x54_v1_t1
 BV bnd x55_v2_t1
 BV bnd x56_v2_t1
 BV bnd x57_v2_t1
 BV bnd x58_v2_t1
 BV bnd x59_v2_t1
 BV bnd x60_v2_t1
 BV bnd x61_v2_t1
 BV bnd x62_v2_t1
 BV bnd x63_v2_t1
 BV bnd x64_v2_t1
 BV bnd x65_v2_t1
 BV bnd x66_v3_t1
 BV bnd x67_v3_t1
 BV bnd x68_v3_t1
 BV bnd x69_v3_t1
 BV bnd x70_v3_t1
 BV bnd x71_v3_t1
 BV bnd x72_v3_t1
 BV bnd x73_v3_t1
 BV bnd x74_v3_t1
 BV bnd x75_v3_t1
 BV bnd x76_v0_t2
 BV bnd x77_v0_t2
 BV bnd x78_v0_t2
 BV bnd x79_v0_t2
 BV bnd x80_v0_t2
 BV bnd x81_v0_t2
 BV bnd x82_v0_t2
 BV bnd x83_v0_t2
 BV bnd x84_v0_t2
 BV bnd x85_v0_t2
 BV bnd x86_v1_t2
 BV bnd x87_v1_t2
 BV bnd x88_v1_t2
 BV bnd x89_v1_t2
 BV bnd x90_v1_t2
 BV bnd x91_v1_t2
 BV bnd x92_v1_t2
 BV bnd x93_v1_t2
 BV bnd x94_v2_t2
 BV bnd x95_v2_t2
 BV bnd x96_v2_t2
 BV bnd x97_v2_t2
 BV bnd x98_v2_t2
 BV bnd x99_v2_t2
 BV bnd x100_v2_t2
 BV bnd x101_v2_t2
 BV bnd x102_v2_t2
 BV bnd x103_v3_t2
 BV bnd x104_v3_t2
 BV bnd x105_v3_t2
 BV bnd x106_v3_t2
 BV bnd x107_v3_t2
 BV bnd x108_v3_t2
 BV bnd x109_v3_t2
 BV bnd x110_v3_t2
 BV bnd x111_v0_t0
 BV bnd x112_v0_t0
 BV bnd x113_v0_t0
 BV bnd x114_v0_t0
 BV bnd x115_v0_t0
 BV bnd x116_v1_t0
 BV bnd x117_v1_t0
 BV bnd x118_v1_t0
 BV bnd x119_v1_t0
 BV bnd x120_v1_t0
 BV bnd x121_v2_t0
 BV bnd x122_v2_t0
 BV bnd x123_v2_t0
 BV bnd x124_v2_t0
 BV bnd x125_v2_t0
 BV bnd x126_v3_t0
 BV bnd x127_v3_t0
 BV bnd x128_v3_t0
 BV bnd x129_v3_t0
 BV bnd x130_v3_t0
 BV bnd x131_v0_t1
 BV bnd x132_v0_t1
 BV bnd x133_v0_t1
 BV bnd x134_v0_t1
 BV bnd x135_v0_t1
 BV bnd x136_v1_t1
 BV bnd x137_v1_t1
 BV bnd x138_v1_t1
 BV bnd x139_v1_t1
 BV bnd x140_v1_t1
 BV bnd x141_v2_t1
 BV bnd x142_v2_t1
 BV bnd x143_v2_t1
 BV bnd x144_v2_t1
 BV bnd x145_v2_t1
 BV bnd x146_v3_t1
 BV bnd x147_v3_t1
 BV bnd x148_v3_t1
 BV bnd x149_v3_t1
 BV bnd x150_v3_t1
 BV bnd x151_v0_t2
 BV bnd x152_v0_t2
 BV bnd x153_v0_t2
 BV bnd x154_v0_t2
 BV bnd x155_v0_t2
 BV bnd x156_v1_t2
 BV bnd x157_v1_t2
 BV bnd x158_v1_t2
 BV bnd x159_v1_t2
 BV bnd x160_v1_t2
 BV bnd x161_v2_t2
 BV bnd x162_v2_t2
 BV bnd x163_v2_t2
 BV bnd x164_v2_t2
 BV bnd x165_v2_t2
 BV bnd x166_v3_t2
 BV bnd x167_v3_t2
 BV bnd x168_v3_t2
 BV bnd x169_v3_t2
 BV bnd x170_v3_t2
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
 UP bnd z_t1_3 1.0
 BV bnd tot_t1_0
 UP bnd z_t2_1 1.0
 UP bnd z_t2_2 1.0
 BV bnd tot_t2_0
ENDATA
