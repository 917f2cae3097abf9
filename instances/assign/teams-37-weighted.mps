NAME teams-37-weighted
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
 L window_x123
 L window_x124
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L window_x98
 L window_x99
 L window_x100
 L window_x101
 L window_x102
 L window_x103
 L window_x104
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.1175757381011882
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.1175757381011882
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.1175757381011882
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.1175757381011882
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.1175757381011882
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 1.1175757381011882
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 1.1175757381011882
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v1_t0 obj 0.668718850381588
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.6657636159798641
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.6682722011385566
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.6685775014722275
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.668693197702257
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.668511743635555
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.6684857933811189
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.6677133918987801
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 0.9881583499994419
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 0.667963562863219
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v2_t0 obj 0.7971282109273176
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.7946048889556363
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.7968884990718803
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.7965237066076163
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.797130560577742
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 0.797132200428471
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 0.7969620431711495
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v2_t0 obj 0.7961763711982085
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x25_v2_t0 obj 0.7962486565800048
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x26_v3_t0 obj 0.8553422982112139
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.8524277530017361
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.8550196469734003
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.8553248407141617
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 0.8553265182613768
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v3_t0 obj 0.8554137698405697
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v3_t0 obj 0.8547878673272334
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x33_v3_t0 obj 0.8549688206117324
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x34_v0_t1 obj 0.8455539870186967
 x34_v0_t1 one_v0 1.0
 x34_v0_t1 teammax_t1 1.0
 x34_v0_t1 teammin_t1 -1.0
 x34_v0_t1 slots_t1 -1.0
 x34_v0_t1 window_x34 1.0
 x35_v0_t1 obj 0.94016630666325
 x35_v0_t1 one_v0 1.0
 x35_v0_t1 teammax_t1 1.0
 x35_v0_t1 teammin_t1 -1.0
 x35_v0_t1 slots_t1 -1.0
 x35_v0_t1 window_x35 1.0
 x36_v0_t1 obj 0.8430146424590439
 x36_v0_t1 one_v0 1.0
 x36_v0_t1 teammax_t1 1.0
 x36_v0_t1 teammin_t1 -1.0
 x36_v0_t1 slots_t1 -1.0
 x36_v0_t1 window_x36 1.0
 x37_v0_t1 obj 0.8436430103485769
 x37_v0_t1 one_v0 1.0
 x37_v0_t1 teammax_t1 1.0
 x37_v0_t1 teammin_t1 -1.0
 x37_v0_t1 slots_t1 -1.0
 x37_v0_t1 window_x37 1.0
 x38_v0_t1 obj 0.846676009855771
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x39_v0_t1 obj 0.845478909759626
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x40_v0_t1 obj 0.8456851229235989
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x41_v1_t1 obj 0.5588653108819371
 x41_v1_t1 one_v1 1.0
 x41_v1_t1 teammax_t1 1.0
 x41_v1_t1 teammin_t1 -1.0
 x41_v1_t1 slots_t1 -1.0
 x41_v1_t1 window_x41 1.0
 x42_v1_t1 obj 0.5588653108819371
 x42_v1_t1 one_v1 1.0
 x42_v1_t1 teammax_t1 1.0
 x42_v1_t1 teammin_t1 -1.0
 x42_v1_t1 slots_t1 -1.0
 x42_v1_t1 window_x42 1.0
 x43_v1_t1 obj 0.5588653108819371
 x43_v1_t1 one_v1 1.0
 x43_v1_t1 teammax_t1 1.0
 x43_v1_t1 teammin_t1 -1.0
 x43_v1_t1 slots_t1 -1.0
 x43_v1_t1 window_x43 1.0
 x44_v1_t1 obj 0.5588653108819371
 x44_v1_t1 one_v1 1.0
 x44_v1_t1 teammax_t1 1.0
 x44_v1_t1 teammin_t1 -1.0
 x44_v1_t1 slots_t1 -1.0
 x44_v1_t1 window_x44 1.0
 x45_v1_t1 obj 0.5588653108819371
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x46_v1_t1 obj 0.5588653108819371
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x47_v1_t1 obj 0.5588653108819371
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x48_v1_t1 obj 0.5588653108819371
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x49_v1_t1 obj 0.6194239918893379
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x50_v1_t1 obj 0.5588653108819371
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x51_v2_t1 obj 0.68917175278639
 x51_v2_t1 one_v2 1.0
 x51_v2_t1 teammax_t1 1.0
 x51_v2_t1 teammin_t1 -1.0
 x51_v2_t1 slots_t1 -1.0
 x51_v2_t1 window_x51 1.0
 x52_v2_t1 obj 0.6799610357373694
 x52_v2_t1 one_v2 1.0
 x52_v2_t1 teammax_t1 1.0
 x52_v2_t1 teammin_t1 -1.0
 x52_v2_t1 slots_t1 -1.0
 x52_v2_t1 window_x52 1.0
 x53_v2_t1 obj 0.6799610357373694
 x53_v2_t1 one_v2 1.0
 x53_v2_t1 teammax_t1 1.0
 x53_v2_t1 teammin_t1 -1.0
 x53_v2_t1 slots_t1 -1.0
 x53_v2_t1 window_x53 1.0
 x54_v2_t1 obj 0.6799610357373694
 x54_v2_t1 one_v2 1.0
 x54_v2_t1 teammax_t1 1.0
 x54_v2_t1 teammin_t1 -1.0
 x54_v2_t1 slots_t1 -1.0
 x54_v2_t1 window_x54 1.0
 x55_v2_t1 obj 0.6799610357373694
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x56_v2_t1 obj 0.6799610357373694
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x57_v2_t1 obj 0.6799610357373694
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x58_v2_t1 obj 0.6799610357373694
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x59_v2_t1 obj 0.6799610357373694
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x60_v3_t1 obj 0.7273925963030639
 x60_v3_t1 one_v3 1.0
 x60_v3_t1 teammax_t1 1.0
 x60_v3_t1 teammin_t1 -1.0
 x60_v3_t1 slots_t1 -1.0
 x60_v3_t1 window_x60 1.0
 x61_v3_t1 obj 0.7273925963030639
 x61_v3_t1 one_v3 1.0
 x61_v3_t1 teammax_t1 1.0
 x61_v3_t1 teammin_t1 -1.0
 x61_v3_t1 slots_t1 -1.0
 x61_v3_t1 window_x61 1.0
 x62_v3_t1 obj 0.7273925963030639
 x62_v3_t1 one_v3 1.0
 x62_v3_t1 teammax_t1 1.0
 x62_v3_t1 teammin_t1 -1.0
 x62_v3_t1 slots_t1 -1.0
 x62_v3_t1 window_x62 1.0
 x63_v3_t1 obj 0.7273925963030639
 x63_v3_t1 one_v3 1.0
 x63_v3_t1 teammax_t1 1.0
 x63_v3_t1 teammin_t1 -1.0
 x63_v3_t1 slots_t1 -1.0
 x63_v3_t1 window_x63 1.0
 x64_v3_t1 obj 0.7425451032222372
 x64_v3_t1 one_v3 1.0
 x64_v3_t1 teammax_t1 1.0
 x64_v3_t1 teammin_t1 -1.0
 x64_v3_t1 slots_t1 -1.0
 x64_v3_t1 window_x64 1.0
 x65_v3_t1 obj 0.7273925963030639
 x65_v3_t1 one_v3 1.0
 x65_v3_t1 teammax_t1 1.0
 x65_v3_t1 teammin_t1 -1.0
 x65_v3_t1 slots_t1 -1.0
 x65_v3_t1 window_x65 1.0
 x66_v3_t1 obj 0.7273925963030639
 x66_v3_t1 one_v3 1.0
 x66_v3_t1 teammax_t1 1.0
 x66_v3_t1 teammin_t1 -1.0
 x66_v3_t1 slots_t1 -1.0
 x66_v3_t1 window_x66 1.0
 x67_v3_t1 obj 0.7273925963030639
 x67_v3_t1 one_v3 1.0
 x67_v3_t1 teammax_t1 1.0
 x67_v3_t1 teammin_t1 -1.0
 x67_v3_t1 slots_t1 -1.0
 x67_v3_t1 window_x67 1.0
 x68_v3_t1 obj 0.7273925963030639
 x68_v3_t1 one_v3 1.0
 x68_v3_t1 teammax_t1 1.0
 x68_v3_t1 teammin_t1 -1.0
 x68_v3_t1 slots_t1 -1.0
 x68_v3_t1 window_x68 1.0
 x69_v0_t2 obj 1.0036282804975496
 x69_v0_t2 one_v0 1.0
 x69_v0_t2 teammax_t2 1.0
 x69_v0_t2 teammin_t2 -1.0
 x69_v0_t2 slots_t2 -1.0
 x69_v0_t2 window_x69 1.0
 x70_v0_t2 obj 0.9466176975419762
 x70_v0_t2 one_v0 1.0
 x70_v0_t2 teammax_t2 1.0
 x70_v0_t2 teammin_t2 -1.0
 x70_v0_t2 slots_t2 -1.0
 x70_v0_t2 window_x70 1.0
 x71_v0_t2 obj 0.9840956967573182
 x71_v0_t2 one_v0 1.0
 x71_v0_t2 teammax_t2 1.0
 x71_v0_t2 teammin_t2 -1.0
 x71_v0_t2 slots_t2 -1.0
 x71_v0_t2 window_x71 1.0
 x72_v0_t2 obj 0.9881578058542801
 x72_v0_t2 one_v0 1.0
 x72_v0_t2 teammax_t2 1.0
 x72_v0_t2 teammin_t2 -1.0
 x72_v0_t2 slots_t2 -1.0
 x72_v0_t2 window_x72 1.0
 x73_v0_t2 obj 1.010987648632535
 x73_v0_t2 one_v0 1.0
 x73_v0_t2 teammax_t2 1.0
 x73_v0_t2 teammin_t2 -1.0
 x73_v0_t2 slots_t2 -1.0
 x73_v0_t2 window_x73 1.0
 x74_v0_t2 obj 1.0051226981953043
 x74_v0_t2 one_v0 1.0
 x74_v0_t2 teammax_t2 1.0
 x74_v0_t2 teammin_t2 -1.0
 x74_v0_t2 slots_t2 -1.0
 x74_v0_t2 window_x74 1.0
 x75_v0_t2 obj 1.0072209450183012
 x75_v0_t2 one_v0 1.0
 x75_v0_t2 teammax_t2 1.0
 x75_v0_t2 teammin_t2 -1.0
 x75_v0_t2 slots_t2 -1.0
 x75_v0_t2 window_x75 1.0
 x76_v1_t2 obj 0.618200071309096
 x76_v1_t2 one_v1 1.0
 x76_v1_t2 teammax_t2 1.0
 x76_v1_t2 teammin_t2 -1.0
 x76_v1_t2 slots_t2 -1.0
 x76_v1_t2 window_x76 1.0
 x77_v1_t2 obj 0.618200071309096
 x77_v1_t2 one_v1 1.0
 x77_v1_t2 teammax_t2 1.0
 x77_v1_t2 teammin_t2 -1.0
 x77_v1_t2 slots_t2 -1.0
 x77_v1_t2 window_x77 1.0
 x78_v1_t2 obj 0.618200071309096
 x78_v1_t2 one_v1 1.0
 x78_v1_t2 teammax_t2 1.0
 x78_v1_t2 teammin_t2 -1.0
 x78_v1_t2 slots_t2 -1.0
 x78_v1_t2 window_x78 1.0
 x79_v1_t2 obj 0.618200071309096
 x79_v1_t2 one_v1 1.0
 x79_v1_t2 teammax_t2 1.0
 x79_v1_t2 teammin_t2 -1.0
 x79_v1_t2 slots_t2 -1.0
 x79_v1_t2 window_x79 1.0
 x80_v1_t2 obj 0.618200071309096
 x80_v1_t2 one_v1 1.0
 x80_v1_t2 teammax_t2 1.0
 x80_v1_t2 teammin_t2 -1.0
 x80_v1_t2 slots_t2 -1.0
 x80_v1_t2 window_x80 1.0
 x81_v1_t2 obj 0.618200071309096
 x81_v1_t2 one_v1 1.0
 x81_v1_t2 teammax_t2 1.0
 x81_v1_t2 teammin_t2 -1.0
 x81_v1_t2 slots_t2 -1.0
 x81_v1_t2 window_x81 1.0
 x82_v1_t2 obj 0.618200071309096
 x82_v1_t2 one_v1 1.0
 x82_v1_t2 teammax_t2 1.0
 x82_v1_t2 teammin_t2 -1.0
 x82_v1_t2 slots_t2 -1.0
 x82_v1_t2 window_x82 1.0
 x83_v1_t2 obj 0.618200071309096
 x83_v1_t2 one_v1 1.0
 x83_v1_t2 teammax_t2 1.0
 x83_v1_t2 teammin_t2 -1.0
 x83_v1_t2 slots_t2 -1.0
 x83_v1_t2 window_x83 1.0
 x84_v1_t2 obj 0.618200071309096
 x84_v1_t2 one_v1 1.0
 x84_v1_t2 teammax_t2 1.0
 x84_v1_t2 teammin_t2 -1.0
 x84_v1_t2 slots_t2 -1.0
 x84_v1_t2 window_x84 1.0
 x85_v1_t2 obj 0.6529391840838419
 x85_v1_t2 one_v1 1.0
 x85_v1_t2 teammax_t2 1.0
 x85_v1_t2 teammin_t2 -1.0
 x85_v1_t2 slots_t2 -1.0
 x85_v1_t2 window_x85 1.0
 x86_v1_t2 obj 0.618200071309096
 x86_v1_t2 one_v1 1.0
 x86_v1_t2 teammax_t2 1.0
 x86_v1_t2 teammin_t2 -1.0
 x86_v1_t2 slots_t2 -1.0
 x86_v1_t2 window_x86 1.0
 x87_v2_t2 obj 0.7293109592956648
 x87_v2_t2 one_v2 1.0
 x87_v2_t2 teammax_t2 1.0
 x87_v2_t2 teammin_t2 -1.0
 x87_v2_t2 slots_t2 -1.0
 x87_v2_t2 window_x87 1.0
 x88_v2_t2 obj 0.7973268966387217
 x88_v2_t2 one_v2 1.0
 x88_v2_t2 teammax_t2 1.0
 x88_v2_t2 teammin_t2 -1.0
 x88_v2_t2 slots_t2 -1.0
 x88_v2_t2 window_x88 1.0
 x89_v2_t2 obj 0.8313822487846259
 x89_v2_t2 one_v2 1.0
 x89_v2_t2 teammax_t2 1.0
 x89_v2_t2 teammin_t2 -1.0
 x89_v2_t2 slots_t2 -1.0
 x89_v2_t2 window_x89 1.0
 x90_v2_t2 obj 0.7500823815064752
 x90_v2_t2 one_v2 1.0
 x90_v2_t2 teammax_t2 1.0
 x90_v2_t2 teammin_t2 -1.0
 x90_v2_t2 slots_t2 -1.0
 x90_v2_t2 window_x90 1.0
 x91_v2_t2 obj 0.7622562290895591
 x91_v2_t2 one_v2 1.0
 x91_v2_t2 teammax_t2 1.0
 x91_v2_t2 teammin_t2 -1.0
 x91_v2_t2 slots_t2 -1.0
 x91_v2_t2 window_x91 1.0
 x92_v2_t2 obj 0.7815996230876006
 x92_v2_t2 one_v2 1.0
 x92_v2_t2 teammax_t2 1.0
 x92_v2_t2 teammin_t2 -1.0
 x92_v2_t2 slots_t2 -1.0
 x92_v2_t2 window_x92 1.0
 x93_v2_t2 obj 0.7893735645127473
 x93_v2_t2 one_v2 1.0
 x93_v2_t2 teammax_t2 1.0
 x93_v2_t2 teammin_t2 -1.0
 x93_v2_t2 slots_t2 -1.0
 x93_v2_t2 window_x93 1.0
 x94_v2_t2 obj 0.7984953854206995
 x94_v2_t2 one_v2 1.0
 x94_v2_t2 teammax_t2 1.0
 x94_v2_t2 teammin_t2 -1.0
 x94_v2_t2 slots_t2 -1.0
 x94_v2_t2 window_x94 1.0
 x95_v2_t2 obj 0.823782246237582
 x95_v2_t2 one_v2 1.0
 x95_v2_t2 teammax_t2 1.0
 x95_v2_t2 teammin_t2 -1.0
 x95_v2_t2 slots_t2 -1.0
 x95_v2_t2 window_x95 1.0
 x96_v3_t2 obj 0.9067675694469196
 x96_v3_t2 one_v3 1.0
 x96_v3_t2 teammax_t2 1.0
 x96_v3_t2 teammin_t2 -1.0
 x96_v3_t2 slots_t2 -1.0
 x96_v3_t2 window_x96 1.0
 x97_v3_t2 obj 0.8106291933857881
 x97_v3_t2 one_v3 1.0
 x97_v3_t2 teammax_t2 1.0
 x97_v3_t2 teammin_t2 -1.0
 x97_v3_t2 slots_t2 -1.0
 x97_v3_t2 window_x97 1.0
 x98_v3_t2 obj 0.9005297641591543
 x98_v3_t2 one_v3 1.0
 x98_v3_t2 teammax_t2 1.0
 x98_v3_t2 teammin_t2 -1.0
 x98_v3_t2 slots_t2 -1.0
 x98_v3_t2 window_x98 1.0
 x99_v3_t2 obj 0.8548721780587698
 x99_v3_t2 one_v3 1.0
 x99_v3_t2 teammax_t2 1.0
 x99_v3_t2 teammin_t2 -1.0
 x99_v3_t2 slots_t2 -1.0
 x99_v3_t2 window_x99 1.0
 x100_v3_t2 obj 0.7814474825798107
 x100_v3_t2 one_v3 1.0
 x100_v3_t2 teammax_t2 1.0
 x100_v3_t2 teammin_t2 -1.0
 x100_v3_t2 slots_t2 -1.0
 x100_v3_t2 window_x100 1.0
 x101_v3_t2 obj 0.9065627486226364
 x101_v3_t2 one_v3 1.0
 x101_v3_t2 teammax_t2 1.0
 x101_v3_t2 teammin_t2 -1.0
 x101_v3_t2 slots_t2 -1.0
 x101_v3_t2 window_x101 1.0
 x102_v3_t2 obj 0.9189000937784184
 x102_v3_t2 one_v3 1.0
 x102_v3_t2 teammax_t2 1.0
 x102_v3_t2 teammin_t2 -1.0
 x102_v3_t2 slots_t2 -1.0
 x102_v3_t2 window_x102 1.0
 x103_v3_t2 obj 0.8309897652052182
 x103_v3_t2 one_v3 1.0
 x103_v3_t2 teammax_t2 1.0
 x103_v3_t2 teammin_t2 -1.0
 x103_v3_t2 slots_t2 -1.0
 x103_v3_t2 window_x103 1.0
 x104_v3_t2 obj 0.9304909206773228
 x104_v3_t2 one_v3 1.0
 x104_v3_t2 teammax_t2 1.0
 x104_v3_t2 teammin_t2 -1.0
 x104_v3_t2 slots_t2 -1.0
 x104_v3_t2 window_x104 1.0
 x105_v0_t0 obj 1.1175757381011882
 x105_v0_t0 one_v0 1.0
 x105_v0_t0 teammax_t0 1.0
 x105_v0_t0 teammin_t0 -1.0
 x105_v0_t0 slots_t0 -1.0
 x105_v0_t0 window_x105 1.0
 x106_v0_t0 obj 1.1175757381011882
 x106_v0_t0 one_v0 1.0
 x106_v0_t0 teammax_t0 1.0
 x106_v0_t0 teammin_t0 -1.0
 x106_v0_t0 slots_t0 -1.0
 x106_v0_t0 window_x106 1.0
 x107_v0_t0 obj 1.1175757381011882
 x107_v0_t0 one_v0 1.0
 x107_v0_t0 teammax_t0 1.0
 x107_v0_t0 teammin_t0 -1.0
 x107_v0_t0 slots_t0 -1.0
 x107_v0_t0 window_x107 1.0
 x108_v0_t0 obj 1.1175757381011882
 x108_v0_t0 one_v0 1.0
 x108_v0_t0 teammax_t0 1.0
 x108_v0_t0 teammin_t0 -1.0
 x108_v0_t0 slots_t0 -1.0
 x108_v0_t0 window_x108 1.0
 x109_v0_t0 obj 1.1175757381011882
 x109_v0_t0 one_v0 1.0
 x109_v0_t0 teammax_t0 1.0
 x109_v0_t0 teammin_t0 -1.0
 x109_v0_t0 slots_t0 -1.0
 x109_v0_t0 window_x109 1.0
 x110_v1_t0 obj 0.6618738837650986
 x110_v1_t0 one_v1 1.0
 x110_v1_t0 teammax_t0 1.0
 x110_v1_t0 teammin_t0 -1.0
 x110_v1_t0 slots_t0 -1.0
 x110_v1_t0 window_x110 1.0
 x111_v1_t0 obj 0.6955913492940203
 x111_v1_t0 one_v1 1.0
 x111_v1_t0 teammax_t0 1.0
 x111_v1_t0 teammin_t0 -1.0
 x111_v1_t0 slots_t0 -1.0
 x111_v1_t0 window_x111 1.0
 x112_v1_t0 obj 0.6618738837650986
 x112_v1_t0 one_v1 1.0
 x112_v1_t0 teammax_t0 1.0
 x112_v1_t0 teammin_t0 -1.0
 x112_v1_t0 slots_t0 -1.0
 x112_v1_t0 window_x112 1.0
 x113_v1_t0 obj 0.6618738837650986
 x113_v1_t0 one_v1 1.0
 x113_v1_t0 teammax_t0 1.0
 x113_v1_t0 teammin_t0 -1.0
 x113_v1_t0 slots_t0 -1.0
 x113_v1_t0 window_x113 1.0
 x114_v1_t0 obj 0.6955913492940203
 x114_v1_t0 one_v1 1.0
 x114_v1_t0 teammax_t0 1.0
 x114_v1_t0 teammin_t0 -1.0
 x114_v1_t0 slots_t0 -1.0
 x114_v1_t0 window_x114 1.0
 x115_v2_t0 obj 0.7912926195452121
 x115_v2_t0 one_v2 1.0
 x115_v2_t0 teammax_t0 1.0
 x115_v2_t0 teammin_t0 -1.0
 x115_v2_t0 slots_t0 -1.0
 x115_v2_t0 window_x115 1.0
 x116_v2_t0 obj 0.8120963058478178
 x116_v2_t0 one_v2 1.0
 x116_v2_t0 teammax_t0 1.0
 x116_v2_t0 teammin_t0 -1.0
 x116_v2_t0 slots_t0 -1.0
 x116_v2_t0 window_x116 1.0
 x117_v2_t0 obj 0.7912926195452121
 x117_v2_t0 one_v2 1.0
 x117_v2_t0 teammax_t0 1.0
 x117_v2_t0 teammin_t0 -1.0
 x117_v2_t0 slots_t0 -1.0
 x117_v2_t0 window_x117 1.0
 x118_v2_t0 obj 0.816717935194881
 x118_v2_t0 one_v2 1.0
 x118_v2_t0 teammax_t0 1.0
 x118_v2_t0 teammin_t0 -1.0
 x118_v2_t0 slots_t0 -1.0
 x118_v2_t0 window_x118 1.0
 x119_v2_t0 obj 0.7912926195452121
 x119_v2_t0 one_v2 1.0
 x119_v2_t0 teammax_t0 1.0
 x119_v2_t0 teammin_t0 -1.0
 x119_v2_t0 slots_t0 -1.0
 x119_v2_t0 window_x119 1.0
 x120_v3_t0 obj 0.8494509367271759
 x120_v3_t0 one_v3 1.0
 x120_v3_t0 teammax_t0 1.0
 x120_v3_t0 teammin_t0 -1.0
 x120_v3_t0 slots_t0 -1.0
 x120_v3_t0 window_x120 1.0
 x121_v3_t0 obj 0.8494509367271759
 x121_v3_t0 one_v3 1.0
 x121_v3_t0 teammax_t0 1.0
 x121_v3_t0 teammin_t0 -1.0
 x121_v3_t0 slots_t0 -1.0
 x121_v3_t0 window_x121 1.0
 x122_v3_t0 obj 0.8494509367271759
 x122_v3_t0 one_v3 1.0
 x122_v3_t0 teammax_t0 1.0
 x122_v3_t0 teammin_t0 -1.0
 x122_v3_t0 slots_t0 -1.0
 x122_v3_t0 window_x122 1.0
 x123_v3_t0 obj 0.8794502250103271
 x123_v3_t0 one_v3 1.0
 x123_v3_t0 teammax_t0 1.0
 x123_v3_t0 teammin_t0 -1.0
 x123_v3_t0 slots_t0 -1.0
 x123_v3_t0 window_x123 1.0
 x124_v3_t0 obj 0.8494509367271759
 x124_v3_t0 one_v3 1.0
 x124_v3_t0 teammax_t0 1.0
 x124_v3_t0 teammin_t0 -1.0
 x124_v3_t0 slots_t0 -1.0
 x124_v3_t0 window_x124 1.0
 x125_v0_t1 obj 0.9260009004432687
 x125_v0_t1 one_v0 1.0
 x125_v0_t1 teammax_t1 1.0
 x125_v0_t1 teammin_t1 -1.0
 x125_v0_t1 slots_t1 -1.0
 x125_v0_t1 window_x125 1.0
 x126_v0_t1 obj 0.9260009004432687
 x126_v0_t1 one_v0 1.0
 x126_v0_t1 teammax_t1 1.0
 x126_v0_t1 teammin_t1 -1.0
 x126_v0_t1 slots_t1 -1.0
 x126_v0_t1 window_x126 1.0
 x127_v0_t1 obj 1.0743484085095798
 x127_v0_t1 one_v0 1.0
 x127_v0_t1 teammax_t1 1.0
 x127_v0_t1 teammin_t1 -1.0
 x127_v0_t1 slots_t1 -1.0
 x127_v0_t1 window_x127 1.0
 x128_v0_t1 obj 0.9260009004432687
 x128_v0_t1 one_v0 1.0
 x128_v0_t1 teammax_t1 1.0
 x128_v0_t1 teammin_t1 -1.0
 x128_v0_t1 slots_t1 -1.0
 x128_v0_t1 window_x128 1.0
 x129_v0_t1 obj 1.9178536738608363
 x129_v0_t1 one_v0 1.0
 x129_v0_t1 teammax_t1 1.0
 x129_v0_t1 teammin_t1 -1.0
 x129_v0_t1 slots_t1 -1.0
 x129_v0_t1 window_x129 1.0
 x130_v1_t1 obj 0.5588653108819371
 x130_v1_t1 one_v1 1.0
 x130_v1_t1 teammax_t1 1.0
 x130_v1_t1 teammin_t1 -1.0
 x130_v1_t1 slots_t1 -1.0
 x130_v1_t1 window_x130 1.0
 x131_v1_t1 obj 0.5588653108819371
 x131_v1_t1 one_v1 1.0
 x131_v1_t1 teammax_t1 1.0
 x131_v1_t1 teammin_t1 -1.0
 x131_v1_t1 slots_t1 -1.0
 x131_v1_t1 window_x131 1.0
 x132_v1_t1 obj 0.6573369361176095
 x132_v1_t1 one_v1 1.0
 x132_v1_t1 teammax_t1 1.0
 x132_v1_t1 teammin_t1 -1.0
 x132_v1_t1 slots_t1 -1.0
 x132_v1_t1 window_x132 1.0
 x133_v1_t1 obj 0.5588653108819371
 x133_v1_t1 one_v1 1.0
 x133_v1_t1 teammax_t1 1.0
 x133_v1_t1 teammin_t1 -1.0
 x133_v1_t1 slots_t1 -1.0
 x133_v1_t1 window_x133 1.0
 x134_v1_t1 obj 0.5588653108819371
 x134_v1_t1 one_v1 1.0
 x134_v1_t1 teammax_t1 1.0
 x134_v1_t1 teammin_t1 -1.0
 x134_v1_t1 slots_t1 -1.0
 x134_v1_t1 window_x134 1.0
 x135_v2_t1 obj 0.6799610357373694
 x135_v2_t1 one_v2 1.0
 x135_v2_t1 teammax_t1 1.0
 x135_v2_t1 teammin_t1 -1.0
 x135_v2_t1 slots_t1 -1.0
 x135_v2_t1 window_x135 1.0
 x136_v2_t1 obj 0.6799610357373694
 x136_v2_t1 one_v2 1.0
 x136_v2_t1 teammax_t1 1.0
 x136_v2_t1 teammin_t1 -1.0
 x136_v2_t1 slots_t1 -1.0
 x136_v2_t1 window_x136 1.0
 x137_v2_t1 obj 0.7352907745676396
 x137_v2_t1 one_v2 1.0
 x137_v2_t1 teammax_t1 1.0
 x137_v2_t1 teammin_t1 -1.0
 x137_v2_t1 slots_t1 -1.0
 x137_v2_t1 window_x137 1.0
 x138_v2_t1 obj 0.6799610357373694
 x138_v2_t1 one_v2 1.0
 x138_v2_t1 teammax_t1 1.0
 x138_v2_t1 teammin_t1 -1.0
 x138_v2_t1 slots_t1 -1.0
 x138_v2_t1 window_x138 1.0
 x139_v2_t1 obj 0.6799610357373694
 x139_v2_t1 one_v2 1.0
 x139_v2_t1 teammax_t1 1.0
 x139_v2_t1 teammin_t1 -1.0
 x139_v2_t1 slots_t1 -1.0
 x139_v2_t1 window_x139 1.0
 x140_v3_t1 obj 0.7273925963030639
 x140_v3_t1 one_v3 1.0
 x140_v3_t1 teammax_t1 1.0
 x140_v3_t1 teammin_t1 -1.0
 x140_v3_t1 slots_t1 -1.0
 x140_v3_t1 window_x140 1.0
 x141_v3_t1 obj 0.7273925963030639
 x141_v3_t1 one_v3 1.0
 x141_v3_t1 teammax_t1 1.0
 x141_v3_t1 teammin_t1 -1.0
 x141_v3_t1 slots_t1 -1.0
 x141_v3_t1 window_x141 1.0
 x142_v3_t1 obj 0.7273925963030639
 x142_v3_t1 one_v3 1.0
 x142_v3_t1 teammax_t1 1.0
 x142_v3_t1 teammin_t1 -1.0
 x142_v3_t1 slots_t1 -1.0
 x142_v3_t1 window_x142 1.0
 x143_v3_t1 obj 0.7273925963030639
 x143_v3_t1 one_v3 1.0
 x143_v3_t1 teammax_t1 1.0
 x143_v3_t1 teammin_t1 -1.0
 x143_v3_t1 slots_t1 -1.0
 x143_v3_t1 window_x143 1.0
 x144_v3_t1 obj 0.7273925963030639
 x144_v3_t1 one_v3 1.0
 x144_v3_t1 teammax_t1 1.0
 x144_v3_t1 teammin_t1 -1.0
 x144_v3_t1 slots_t1 -1.0
 x144_v3_t1 window_x144 1.0
 x145_v0_t2 obj 0.9671182454039364
 x145_v0_t2 one_v0 1.0
 x145_v0_t2 teammax_t2 1.0
 x145_v0_t2 teammin_t2 -1.0
 x145_v0_t2 slots_t2 -1.0
 x145_v0_t2 window_x145 1.0
 x146_v0_t2 obj 0.9820494824352106
 x146_v0_t2 one_v0 1.0
 x146_v0_t2 teammax_t2 1.0
 x146_v0_t2 teammin_t2 -1.0
 x146_v0_t2 slots_t2 -1.0
 x146_v0_t2 window_x146 1.0
 x147_v0_t2 obj 0.9820494824352106
 x147_v0_t2 one_v0 1.0
 x147_v0_t2 teammax_t2 1.0
 x147_v0_t2 teammin_t2 -1.0
 x147_v0_t2 slots_t2 -1.0
 x147_v0_t2 window_x147 1.0
 x148_v0_t2 obj 0.9820494824352106
 x148_v0_t2 one_v0 1.0
 x148_v0_t2 teammax_t2 1.0
 x148_v0_t2 teammin_t2 -1.0
 x148_v0_t2 slots_t2 -1.0
 x148_v0_t2 window_x148 1.0
 x149_v0_t2 obj 1.8134290558321342
 x149_v0_t2 one_v0 1.0
 x149_v0_t2 teammax_t2 1.0
 x149_v0_t2 teammin_t2 -1.0
 x149_v0_t2 slots_t2 -1.0
 x149_v0_t2 window_x149 1.0
 x150_v1_t2 obj 0.618200071309096
 x150_v1_t2 one_v1 1.0
 x150_v1_t2 teammax_t2 1.0
 x150_v1_t2 teammin_t2 -1.0
 x150_v1_t2 slots_t2 -1.0
 x150_v1_t2 window_x150 1.0
 x151_v1_t2 obj 0.618200071309096
 x151_v1_t2 one_v1 1.0
 x151_v1_t2 teammax_t2 1.0
 x151_v1_t2 teammin_t2 -1.0
 x151_v1_t2 slots_t2 -1.0
 x151_v1_t2 window_x151 1.0
 x152_v1_t2 obj 0.7133984413708694
 x152_v1_t2 one_v1 1.0
 x152_v1_t2 teammax_t2 1.0
 x152_v1_t2 teammin_t2 -1.0
 x152_v1_t2 slots_t2 -1.0
 x152_v1_t2 window_x152 1.0
 x153_v1_t2 obj 0.618200071309096
 x153_v1_t2 one_v1 1.0
 x153_v1_t2 teammax_t2 1.0
 x153_v1_t2 teammin_t2 -1.0
 x153_v1_t2 slots_t2 -1.0
 x153_v1_t2 window_x153 1.0
 x154_v1_t2 obj 0.9411703534080185
 x154_v1_t2 one_v1 1.0
 x154_v1_t2 teammax_t2 1.0
 x154_v1_t2 teammin_t2 -1.0
 x154_v1_t2 slots_t2 -1.0
 x154_v1_t2 window_x154 1.0
 x155_v2_t2 obj 0.7353591428142554
 x155_v2_t2 one_v2 1.0
 x155_v2_t2 teammax_t2 1.0
 x155_v2_t2 teammin_t2 -1.0
 x155_v2_t2 slots_t2 -1.0
 x155_v2_t2 window_x155 1.0
 x156_v2_t2 obj 0.7913842078782727
 x156_v2_t2 one_v2 1.0
 x156_v2_t2 teammax_t2 1.0
 x156_v2_t2 teammin_t2 -1.0
 x156_v2_t2 slots_t2 -1.0
 x156_v2_t2 window_x156 1.0
 x157_v2_t2 obj 0.7353591428142554
 x157_v2_t2 one_v2 1.0
 x157_v2_t2 teammax_t2 1.0
 x157_v2_t2 teammin_t2 -1.0
 x157_v2_t2 slots_t2 -1.0
 x157_v2_t2 window_x157 1.0
 x158_v2_t2 obj 0.9625790268429695
 x158_v2_t2 one_v2 1.0
 x158_v2_t2 teammax_t2 1.0
 x158_v2_t2 teammin_t2 -1.0
 x158_v2_t2 slots_t2 -1.0
 x158_v2_t2 window_x158 1.0
 x159_v2_t2 obj 1.0186040919069868
 x159_v2_t2 one_v2 1.0
 x159_v2_t2 teammax_t2 1.0
 x159_v2_t2 teammin_t2 -1.0
 x159_v2_t2 slots_t2 -1.0
 x159_v2_t2 window_x159 1.0
 x160_v3_t2 obj 0.7774070244450135
 x160_v3_t2 one_v3 1.0
 x160_v3_t2 teammax_t2 1.0
 x160_v3_t2 teammin_t2 -1.0
 x160_v3_t2 slots_t2 -1.0
 x160_v3_t2 window_x160 1.0
 x161_v3_t2 obj 0.7774070244450135
 x161_v3_t2 one_v3 1.0
 x161_v3_t2 teammax_t2 1.0
 x161_v3_t2 teammin_t2 -1.0
 x161_v3_t2 slots_t2 -1.0
 x161_v3_t2 window_x161 1.0
 x162_v3_t2 obj 0.7774070244450135
 x162_v3_t2 one_v3 1.0
 x162_v3_t2 teammax_t2 1.0
 x162_v3_t2 teammin_t2 -1.0
 x162_v3_t2 slots_t2 -1.0
 x162_v3_t2 window_x162 1.0
 x163_v3_t2 obj 1.0055037837332803
 x163_v3_t2 one_v3 1.0
 x163_v3_t2 teammax_t2 1.0
 x163_v3_t2 teammin_t2 -1.0
 x163_v3_t2 slots_t2 -1.0
 x163_v3_t2 window_x163 1.0
 x164_v3_t2 obj 1.0055037837332803
 x164_v3_t2 one_v3 1.0
 x164_v3_t2 teammax_t2 1.0
 x164_v3_t2 teammin_t2 -1.0
 x164_v3_t2 slots_t2 -1.0
 x164_v3_t2 window_x164 1.0
 y0 obj -2.5
 y0 teammax_t0 -4.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -4.0
 y1 teammin_t1 2.0
 y1 tot_t1 -1.0
 y2 obj -5.0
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
 tot_t0_0 window_x123 -1.0
 tot_t0_0 window_x124 -1.0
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
 tot_t1_0 window_x64 -1.0
 tot_t1_0 window_x65 -1.0
 tot_t1_0 window_x66 -1.0
 tot_t1_0 window_x67 -1.0
 tot_t1_0 window_x68 -1.0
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
 tot_t2_0 window_x145 -1.0
 tot_t2_0 window_x146 -1.0
 tot_t2_0 window_x147 -1.0
 tot_t2_0 window_x148 -1.0
 tot_t2_0 window_x149 -1.0
 tot_t2_0 window_x150 -1.0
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
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v2_t0
 BV bnd x23_v2_t0
 BV bnd x24_v2_t0
 BV bnd x25_v2_t0
 BV bnd x26_v3_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v3_t0
 BV bnd x31_v3_t0
 BV bnd x32_v3_t0
 BV bnd x33_v3_t0
 BV bnd x34_v0_t1
 BV bnd x35_v0_t1
 BV bnd x36_v0_t1
 BV bnd x37_v0_t1
 BV bnd x38_v0_t1
 BV bnd x39_v0_t1
 BV bnd x40_v0_t1
 BV bnd x41_v1_t1
 BV bnd x42_v1_t1
 BV bnd x43_v1_t1
 BV bnd x44_v1_t1
 BV bnd x45_v1_t1
 BV bnd x46_v1_t1
 BV bnd x47_v1_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 BV bnd x50_v1_t1
 BV bnd x51_v2_t1
 BV bnd x52_v2_t1
 BV bnd x53_v2_t1
 BV bnd x54_v2_t1
 BV bnd x55_v2_t1
 BV bnd x56_v2_t1
 BV bnd x57_v2_t1
 BV bnd x58_v2_t1
 BV bnd x59_v2_t1
 BV bnd x60_v3_t1
 BV bnd x61_v3_t1
 BV bnd x62_v3_t1
 BV bnd x63_v3_t1
 BV bnd x64_v3_t1
 BV bnd x65_v3_t1
 BV bnd x66_v3_t1
 BV bnd x67_v3_t1
 BV bnd x68_v3_t1
 BV bnd x69_v0_t2
 BV bnd x70_v0_t2
 BV bnd x71_v0_t2
 BV bnd x72_v0_t2
 BV bnd x73_v0_t2
 BV bnd x74_v0_t2
 BV bnd x75_v0_t2
 BV bnd x76_v1_t2
 BV bnd x77_v1_t2
 BV bnd x78_v1_t2
 BV bnd x79_v1_t2
 BV bnd x80_v1_t2
 BV bnd x81_v1_t2
 BV bnd x82_v1_t2
 BV bnd x83_v1_t2
 BV bnd x84_v1_t2
 BV bnd x85_v1_t2
 BV bnd x86_v1_t2
 BV bnd x87_v2_t2
 BV bnd x88_v2_t2
 BV bnd x89_v2_t2
 BV bnd x90_v2_t2
 BV bnd x91_v2_t2
 BV bnd x92_v2_t2
 BV bnd x93_v2_t2
 BV bnd x94_v2_t2
 BV bnd x95_v2_t2
 BV bnd x96_v3_t2
 BV bnd x97_v3_t2
 BV bnd x98_v3_t2
 BV bnd x99_v3_t2
 BV bnd x100_v3_t2
 BV bnd x101_v3_t2
 BV bnd x102_v3_t2
 BV bnd x103_v3_t2
 BV bnd x104_v3_t2
 BV bnd x105_v0_t0
 BV bnd x106_v0_t0
 BV bnd x107_v0_t0
 BV bnd x108_v0_t0
 BV bnd x109_v0_t0
 BV bnd x110_v1_t0
 BV bnd x111_v1_t0
 BV bnd x112_v1_t0
 BV bnd x113_v1_t0
 BV bnd x114_v1_t0
 BV bnd x115_v2_t0
 BV bnd x116_v2_t0
 BV bnd x117_v2_t0
 BV bnd x118_v2_t0
 BV bnd x119_v2_t0
 BV bnd x120_v3_t0
 BV bnd x121_v3_t0
 BV bnd x122_v3_t0
 BV bnd x123_v3_t0
 BV bnd x124_v3_t0
 BV bnd x125_v0_t1
 BV bnd x126_v0_t1
 BV bnd x127_v0_t1
 BV bnd x128_v0_t1
 BV bnd x129_v0_t1
 BV bnd x130_v1_t1
 BV bnd x131_v1_t1
 BV bnd x132_v1_t1
 BV bnd x133_v1_t1
 BV bnd x134_v1_t1
 BV bnd x135_v2_t1
 BV bnd x136_v2_t1
 BV bnd x137_v2_t1
 BV bnd x138_v2_t1
 BV bnd x139_v2_t1
 BV bnd x140_v3_t1
 BV bnd x141_v3_t1
 BV bnd x142_v3_t1
 BV bnd x143_v3_t1
 BV bnd x144_v3_t1
 BV bnd x145_v0_t2
 BV bnd x146_v0_t2
 BV bnd x147_v0_t2
 BV bnd x148_v0_t2
 BV bnd x149_v0_t2
 BV bnd x150_v1_t2
 BV bnd x151_v1_t2
 BV bnd x152_v1_t2
 BV bnd x153_v1_t2
 BV bnd x154_v1_t2
 BV bnd x155_v2_t2
 BV bnd x156_v2_t2
 BV bnd x157_v2_t2
 BV bnd x158_v2_t2
 BV bnd x159_v2_t2
 BV bnd x160_v3_t2
 BV bnd x161_v3_t2
 BV bnd x162_v3_t2
 BV bnd x163_v3_t2
 BV bnd x164_v3_t2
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
