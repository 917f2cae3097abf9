NAME teams-7-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.6099500838080113
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.6099500838080113
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.6478793805950849
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.6099500838080113
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.6099500838080113
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.6099500838080113
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.6099500838080113
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.6099500838080113
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v0_t0 obj 0.6099500838080113
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x9_v0_t0 obj 0.6099500838080113
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x10_v0_t0 obj 0.6099500838080113
 x10_v0_t0 one_v0 1.0
 x10_v0_t0 teammax_t0 1.0
 x10_v0_t0 teammin_t0 -1.0
 x10_v0_t0 slots_t0 -1.0
 x10_v0_t0 window_x10 1.0
 x11_v1_t0 obj 0.8724846953433957
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.8724846953433957
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.8724846953433957
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.8724846953433957
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 0.8724846953433957
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 0.8724846953433957
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v1_t0 obj 0.8724846953433957
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x18_v1_t0 obj 0.8724846953433957
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x19_v1_t0 obj 0.8724846953433957
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x20_v1_t0 obj 0.8724846953433957
 x20_v1_t0 one_v1 1.0
 x20_v1_t0 teammax_t0 1.0
 x20_v1_t0 teammin_t0 -1.0
 x20_v1_t0 slots_t0 -1.0
 x20_v1_t0 window_x20 1.0
 x21_v2_t0 obj 1.7766257721108576
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 1.220645963421283
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 1.7623632093883095
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v2_t0 obj 1.7545225496639327
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x25_v2_t0 obj 1.6458411162885924
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x26_v2_t0 obj 1.6605763467015544
 x26_v2_t0 one_v2 1.0
 x26_v2_t0 teammax_t0 1.0
 x26_v2_t0 teammin_t0 -1.0
 x26_v2_t0 slots_t0 -1.0
 x26_v2_t0 window_x26 1.0
 x27_v2_t0 obj 1.7644678968685126
 x27_v2_t0 one_v2 1.0
 x27_v2_t0 teammax_t0 1.0
 x27_v2_t0 teammin_t0 -1.0
 x27_v2_t0 slots_t0 -1.0
 x27_v2_t0 window_x27 1.0
 x28_v2_t0 obj 1.4799033404619373
 x28_v2_t0 one_v2 1.0
 x28_v2_t0 teammax_t0 1.0
 x28_v2_t0 teammin_t0 -1.0
 x28_v2_t0 slots_t0 -1.0
 x28_v2_t0 window_x28 1.0
 x29_v2_t0 obj 1.3250581480669827
 x29_v2_t0 one_v2 1.0
 x29_v2_t0 teammax_t0 1.0
 x29_v2_t0 teammin_t0 -1.0
 x29_v2_t0 slots_t0 -1.0
 x29_v2_t0 window_x29 1.0
 x30_v2_t0 obj 0.8691122155733388
 x30_v2_t0 one_v2 1.0
 x30_v2_t0 teammax_t0 1.0
 x30_v2_t0 teammin_t0 -1.0
 x30_v2_t0 slots_t0 -1.0
 x30_v2_t0 window_x30 1.0
 x31_v2_t0 obj 0.8757089265405081
 x31_v2_t0 one_v2 1.0
 x31_v2_t0 teammax_t0 1.0
 x31_v2_t0 teammin_t0 -1.0
 x31_v2_t0 slots_t0 -1.0
 x31_v2_t0 window_x31 1.0
 x32_v0_t1 obj 0.4966278661422757
 x32_v0_t1 one_v0 1.0
 x32_v0_t1 teammax_t1 1.0
 x32_v0_t1 teammin_t1 -1.0
 x32_v0_t1 slots_t1 -1.0
 x32_v0_t1 window_x32 1.0
 x33_v0_t1 obj 0.4966278661422757
 x33_v0_t1 one_v0 1.0
 x33_v0_t1 teammax_t1 1.0
 x33_v0_t1 teammin_t1 -1.0
 x33_v0_t1 slots_t1 -1.0
 x33_v0_t1 window_x33 1.0
 x34_v0_t1 obj 0.5361467899182398
 x34_v0_t1 one_v0 1.0
 x34_v0_t1 teammax_t1 1.0
 x34_v0_t1 teammin_t1 -1.0
 x34_v0_t1 slots_t1 -1.0
 x34_v0_t1 window_x34 1.0
 x35_v0_t1 obj 0.4966278661422757
 x35_v0_t1 one_v0 1.0
 x35_v0_t1 teammax_t1 1.0
 x35_v0_t1 teammin_t1 -1.0
 x35_v0_t1 slots_t1 -1.0
 x35_v0_t1 window_x35 1.0
 x36_v0_t1 obj 0.4966278661422757
 x36_v0_t1 one_v0 1.0
 x36_v0_t1 teammax_t1 1.0
 x36_v0_t1 teammin_t1 -1.0
 x36_v0_t1 slots_t1 -1.0
 x36_v0_t1 window_x36 1.0
 x37_v0_t1 obj 0.4966278661422757
 x37_v0_t1 one_v0 1.0
 x37_v0_t1 teammax_t1 1.0
 x37_v0_t1 teammin_t1 -1.0
 x37_v0_t1 slots_t1 -1.0
 x37_v0_t1 window_x37 1.0
 x38_v0_t1 obj 0.4966278661422757
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x39_v0_t1 obj 0.4966278661422757
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x40_v0_t1 obj 0.4966278661422757
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x41_v0_t1 obj 0.4966278661422757
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x42_v0_t1 obj 0.4966278661422757
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x43_v1_t1 obj 0.7588825424651414
 x43_v1_t1 one_v1 1.0
 x43_v1_t1 teammax_t1 1.0
 x43_v1_t1 teammin_t1 -1.0
 x43_v1_t1 slots_t1 -1.0
 x43_v1_t1 window_x43 1.0
 x44_v1_t1 obj 0.7588825424651414
 x44_v1_t1 one_v1 1.0
 x44_v1_t1 teammax_t1 1.0
 x44_v1_t1 teammin_t1 -1.0
 x44_v1_t1 slots_t1 -1.0
 x44_v1_t1 window_x44 1.0
 x45_v1_t1 obj 0.7588825424651414
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x46_v1_t1 obj 0.7588825424651414
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x47_v1_t1 obj 0.7588825424651414
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x48_v1_t1 obj 0.7588825424651414
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x49_v1_t1 obj 0.7588825424651414
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x50_v1_t1 obj 0.7588825424651414
 x50_v1_t1 one_v1 1.0
 x50_v1_t1 teammax_t1 1.0
 x50_v1_t1 teammin_t1 -1.0
 x50_v1_t1 slots_t1 -1.0
 x50_v1_t1 window_x50 1.0
 x51_v1_t1 obj 0.7588825424651414
 x51_v1_t1 one_v1 1.0
 x51_v1_t1 teammax_t1 1.0
 x51_v1_t1 teammin_t1 -1.0
 x51_v1_t1 slots_t1 -1.0
 x51_v1_t1 window_x51 1.0
 x52_v1_t1 obj 0.7588825424651414
 x52_v1_t1 one_v1 1.0
 x52_v1_t1 teammax_t1 1.0
 x52_v1_t1 teammin_t1 -1.0
 x52_v1_t1 slots_t1 -1.0
 x52_v1_t1 window_x52 1.0
 x53_v2_t1 obj 0.9571220449639228
 x53_v2_t1 one_v2 1.0
 x53_v2_t1 teammax_t1 1.0
 x53_v2_t1 teammin_t1 -1.0
 x53_v2_t1 slots_t1 -1.0
 x53_v2_t1 window_x53 1.0
 x54_v2_t1 obj 0.9571220449639228
 x54_v2_t1 one_v2 1.0
 x54_v2_t1 teammax_t1 1.0
 x54_v2_t1 teammin_t1 -1.0
 x54_v2_t1 slots_t1 -1.0
 x54_v2_t1 window_x54 1.0
 x55_v2_t1 obj 0.9571220449639228
 x55_v2_t1 one_v2 1.0
 x55_v2_t1 teammax_t1 1.0
 x55_v2_t1 teammin_t1 -1.0
 x55_v2_t1 slots_t1 -1.0
 x55_v2_t1 window_x55 1.0
 x56_v2_t1 obj 0.9571220449639228
 x56_v2_t1 one_v2 1.0
 x56_v2_t1 teammax_t1 1.0
 x56_v2_t1 teammin_t1 -1.0
 x56_v2_t1 slots_t1 -1.0
 x56_v2_t1 window_x56 1.0
 x57_v2_t1 obj 0.9571220449639228
 x57_v2_t1 one_v2 1.0
 x57_v2_t1 teammax_t1 1.0
 x57_v2_t1 teammin_t1 -1.0
 x57_v2_t1 slots_t1 -1.0
 x57_v2_t1 window_x57 1.0
 x58_v2_t1 obj 0.9571220449639228
 x58_v2_t1 one_v2 1.0
 x58_v2_t1 teammax_t1 1.0
 x58_v2_t1 teammin_t1 -1.0
 x58_v2_t1 slots_t1 -1.0
 x58_v2_t1 window_x58 1.0
 x59_v2_t1 obj 0.9571220449639228
 x59_v2_t1 one_v2 1.0
 x59_v2_t1 teammax_t1 1.0
 x59_v2_t1 teammin_t1 -1.0
 x59_v2_t1 slots_t1 -1.0
 x59_v2_t1 window_x59 1.0
 x60_v2_t1 obj 0.9571220449639228
 x60_v2_t1 one_v2 1.0
 x60_v2_t1 teammax_t1 1.0
 x60_v2_t1 teammin_t1 -1.0
 x60_v2_t1 slots_t1 -1.0
 x60_v2_t1 window_x60 1.0
 x61_v2_t1 obj 0.9571220449639228
 x61_v2_t1 one_v2 1.0
 x61_v2_t1 teammax_t1 1.0
 x61_v2_t1 teammin_t1 -1.0
 x61_v2_t1 slots_t1 -1.0
 x61_v2_t1 window_x61 1.0
 x62_v2_t1 obj 0.9571220449639228
 x62_v2_t1 one_v2 1.0
 x62_v2_t1 teammax_t1 1.0
 x62_v2_t1 teammin_t1 -1.0
 x62_v2_t1 slots_t1 -1.0
 x62_v2_t1 window_x62 1.0
 x63_v2_t1 obj 0.9571220449639228
 x63_v2_t1 one_v2 1.0
 x63_v2_t1 teammax_t1 1.0
 x63_v2_t1 teammin_t1 -1.0
 x63_v2_t1 slots_t1 -1.0
 x63_v2_t1 window_x63 1.0
 x64_v0_t2 obj 0.5653512971566773
 x64_v0_t2 one_v0 1.0
 x64_v0_t2 teammax_t2 1.0
 x64_v0_t2 teammin_t2 -1.0
 x64_v0_t2 slots_t2 -1.0
 x64_v0_t2 window_x64 1.0
 x65_v0_t2 obj 0.5653512971566773
 x65_v0_t2 one_v0 1.0
 x65_v0_t2 teammax_t2 1.0
 x65_v0_t2 teammin_t2 -1.0
 x65_v0_t2 slots_t2 -1.0
 x65_v0_t2 window_x65 1.0
 x66_v0_t2 obj 0.5653512971566773
 x66_v0_t2 one_v0 1.0
 x66_v0_t2 teammax_t2 1.0
 x66_v0_t2 teammin_t2 -1.0
 x66_v0_t2 slots_t2 -1.0
 x66_v0_t2 window_x66 1.0
 x67_v0_t2 obj 0.5653512971566773
 x67_v0_t2 one_v0 1.0
 x67_v0_t2 teammax_t2 1.0
 x67_v0_t2 teammin_t2 -1.0
 x67_v0_t2 slots_t2 -1.0
 x67_v0_t2 window_x67 1.0
 x68_v0_t2 obj 0.5653512971566773
 x68_v0_t2 one_v0 1.0
 x68_v0_t2 teammax_t2 1.0
 x68_v0_t2 teammin_t2 -1.0
 x68_v0_t2 slots_t2 -1.0
 x68_v0_t2 window_x68 1.0
 x69_v0_t2 obj 0.5653512971566773
 x69_v0_t2 one_v0 1.0
 x69_v0_t2 teammax_t2 1.0
 x69_v0_t2 teammin_t2 -1.0
 x69_v0_t2 slots_t2 -1.0
 x69_v0_t2 window_x69 1.0
 x70_v0_t2 obj 0.5653512971566773
 x70_v0_t2 one_v0 1.0
 x70_v0_t2 teammax_t2 1.0
 x70_v0_t2 teammin_t2 -1.0
 x70_v0_t2 slots_t2 -1.0
 x70_v0_t2 window_x70 1.0
 x71_v0_t2 obj 0.5653512971566773
 x71_v0_t2 one_v0 1.0
 x71_v0_t2 teammax_t2 1.0
 x71_v0_t2 teammin_t2 -1.0
 x71_v0_t2 slots_t2 -1.0
 x71_v0_t2 window_x71 1.0
 x72_v0_t2 obj 0.5653512971566773
 x72_v0_t2 one_v0 1.0
 x72_v0_t2 teammax_t2 1.0
 x72_v0_t2 teammin_t2 -1.0
 x72_v0_t2 slots_t2 -1.0
 x72_v0_t2 window_x72 1.0
 x73_v0_t2 obj 0.5653512971566773
 x73_v0_t2 one_v0 1.0
 x73_v0_t2 teammax_t2 1.0
 x73_v0_t2 teammin_t2 -1.0
 x73_v0_t2 slots_t2 -1.0
 x73_v0_t2 window_x73 1.0
 x74_v1_t2 obj 0.7040988118242457
 x74_v1_t2 one_v1 1.0
 x74_v1_t2 teammax_t2 1.0
 x74_v1_t2 teammin_t2 -1.0
 x74_v1_t2 slots_t2 -1.0
 x74_v1_t2 window_x74 1.0
 x75_v1_t2 obj 0.7040988118242457
 x75_v1_t2 one_v1 1.0
 x75_v1_t2 teammax_t2 1.0
 x75_v1_t2 teammin_t2 -1.0
 x75_v1_t2 slots_t2 -1.0
 x75_v1_t2 window_x75 1.0
 x76_v1_t2 obj 0.7040988118242457
 x76_v1_t2 one_v1 1.0
 x76_v1_t2 teammax_t2 1.0
 x76_v1_t2 teammin_t2 -1.0
 x76_v1_t2 slots_t2 -1.0
 x76_v1_t2 window_x76 1.0
 x77_v1_t2 obj 0.7040988118242457
 x77_v1_t2 one_v1 1.0
 x77_v1_t2 teammax_t2 1.0
 x77_v1_t2 teammin_t2 -1.0
 x77_v1_t2 slots_t2 -1.0
 x77_v1_t2 window_x77 1.0
 x78_v1_t2 obj 0.7040988118242457
 x78_v1_t2 one_v1 1.0
 x78_v1_t2 teammax_t2 1.0
 x78_v1_t2 teammin_t2 -1.0
 x78_v1_t2 slots_t2 -1.0
 x78_v1_t2 window_x78 1.0
 x79_v1_t2 obj 0.7040988118242457
 x79_v1_t2 one_v1 1.0
 x79_v1_t2 teammax_t2 1.0
 x79_v1_t2 teammin_t2 -1.0
 x79_v1_t2 slots_t2 -1.0
 x79_v1_t2 window_x79 1.0
 x80_v1_t2 obj 0.7040988118242457
 x80_v1_t2 one_v1 1.0
 x80_v1_t2 teammax_t2 1.0
 x80_v1_t2 teammin_t2 -1.0
 x80_v1_t2 slots_t2 -1.0
 x80_v1_t2 window_x80 1.0
 x81_v1_t2 obj 0.7040988118242457
 x81_v1_t2 one_v1 1.0
 x81_v1_t2 teammax_t2 1.0
 x81_v1_t2 teammin_t2 -1.0
 x81_v1_t2 slots_t2 -1.0
 x81_v1_t2 window_x81 1.0
 x82_v1_t2 obj 0.7040988118242457
 x82_v1_t2 one_v1 1.0
 x82_v1_t2 teammax_t2 1.0
 x82_v1_t2 teammin_t2 -1.0
 x82_v1_t2 slots_t2 -1.0
 x82_v1_t2 window_x82 1.0
 x83_v1_t2 obj 0.7040988118242457
 x83_v1_t2 one_v1 1.0
 x83_v1_t2 teammax_t2 1.0
 x83_v1_t2 teammin_t2 -1.0
 x83_v1_t2 slots_t2 -1.0
 x83_v1_t2 window_x83 1.0
 x84_v1_t2 obj 0.7040988118242457
 x84_v1_t2 one_v1 1.0
 x84_v1_t2 teammax_t2 1.0
 x84_v1_t2 teammin_t2 -1.0
 x84_v1_t2 slots_t2 -1.0
 x84_v1_t2 window_x84 1.0
 x85_v2_t2 obj 0.4598180885139999
 x85_v2_t2 one_v2 1.0
 x85_v2_t2 teammax_t2 1.0
 x85_v2_t2 teammin_t2 -1.0
 x85_v2_t2 slots_t2 -1.0
 x85_v2_t2 window_x85 1.0
 x86_v2_t2 obj 0.4598180885139999
 x86_v2_t2 one_v2 1.0
 x86_v2_t2 teammax_t2 1.0
 x86_v2_t2 teammin_t2 -1.0
 x86_v2_t2 slots_t2 -1.0
 x86_v2_t2 window_x86 1.0
 x87_v2_t2 obj 0.4598180885139999
 x87_v2_t2 one_v2 1.0
 x87_v2_t2 teammax_t2 1.0
 x87_v2_t2 teammin_t2 -1.0
 x87_v2_t2 slots_t2 -1.0
 x87_v2_t2 window_x87 1.0
 x88_v2_t2 obj 0.4598180885139999
 x88_v2_t2 one_v2 1.0
 x88_v2_t2 teammax_t2 1.0
 x88_v2_t2 teammin_t2 -1.0
 x88_v2_t2 slots_t2 -1.0
 x88_v2_t2 window_x88 1.0
 x89_v2_t2 obj 0.4598180885139999
 x89_v2_t2 one_v2 1.0
 x89_v2_t2 teammax_t2 1.0
 x89_v2_t2 teammin_t2 -1.0
 x89_v2_t2 slots_t2 -1.0
 x89_v2_t2 window_x89 1.0
 x90_v2_t2 obj 0.4598180885139999
 x90_v2_t2 one_v2 1.0
 x90_v2_t2 teammax_t2 1.0
 x90_v2_t2 teammin_t2 -1.0
 x90_v2_t2 slots_t2 -1.0
 x90_v2_t2 window_x90 1.0
 x91_v2_t2 obj 0.4598180885139999
 x91_v2_t2 one_v2 1.0
 x91_v2_t2 teammax_t2 1.0
 x91_v2_t2 teammin_t2 -1.0
 x91_v2_t2 slots_t2 -1.0
 x91_v2_t2 window_x91 1.0
 x92_v2_t2 obj 0.4598180885139999
 x92_v2_t2 one_v2 1.0
 x92_v2_t2 teammax_t2 1.0
 x92_v2_t2 teammin_t2 -1.0
 x92_v2_t2 slots_t2 -1.0
 x92_v2_t2 window_x92 1.0
 x93_v2_t2 obj 0.4598180885139999
 x93_v2_t2 one_v2 1.0
 x93_v2_t2 teammax_t2 1.0
 x93_v2_t2 teammin_t2 -1.0
 x93_v2_t2 slots_t2 -1.0
 x93_v2_t2 window_x93 1.0
 x94_v0_t0 obj 0.6099500838080113
 x94_v0_t0 one_v0 1.0
 x94_v0_t0 teammax_t0 1.0
 x94_v0_t0 teammin_t0 -1.0
 x94_v0_t0 slots_t0 -1.0
 x94_v0_t0 window_x94 1.0
 x95_v0_t0 obj 0.6099500838080113
 x95_v0_t0 one_v0 1.0
 x95_v0_t0 teammax_t0 1.0
 x95_v0_t0 teammin_t0 -1.0
 x95_v0_t0 slots_t0 -1.0
 x95_v0_t0 window_x95 1.0
 x96_v0_t0 obj 0.6099500838080113
 x96_v0_t0 one_v0 1.0
 x96_v0_t0 teammax_t0 1.0
 x96_v0_t0 teammin_t0 -1.0
 x96_v0_t0 slots_t0 -1.0
 x96_v0_t0 window_x96 1.0
 x97_v0_t0 obj 0.6099500838080113
 x97_v0_t0 one_v0 1.0
 x97_v0_t0 teammax_t0 1.0
 x97_v0_t0 teammin_t0 -1.0
 x97_v0_t0 slots_t0 -1.0
 x97_v0_t0 window_x97 1.0
 x98_v0_t0 obj 0.6099500838080113
 x98_v0_t0 one_v0 1.0
 x98_v0_t0 teammax_t0 1.0
 x98_v0_t0 teammin_t0 -1.0
 x98_v0_t0 slots_t0 -1.0
 x98_v0_t0 window_x98 1.0
 x99_v1_t0 obj 0.8724846953433957
 x99_v1_t0 one_v1 1.0
 x99_v1_t0 teammax_t0 1.0
 x99_v1_t0 teammin_t0 -1.0
 x99_v1_t0 slots_t0 -1.0
 x99_v1_t0 window_x99 1.0
 x100_v1_t0 obj 0.8724846953433957
 x100_v1_t0 one_v1 1.0
 x100_v1_t0 teammax_t0 1.0
 x100_v1_t0 teammin_t0 -1.0
 x100_v1_t0 slots_t0 -1.0
 x100_v1_t0 window_x100 1.0
 x101_v1_t0 obj 0.8724846953433957
 x101_v1_t0 one_v1 1.0
 x101_v1_t0 teammax_t0 1.0
 x101_v1_t0 teammin_t0 -1.0
 x101_v1_t0 slots_t0 -1.0
 x101_v1_t0 window_x101 1.0
 x102_v1_t0 obj 0.8724846953433957
 x102_v1_t0 one_v1 1.0
 x102_v1_t0 teammax_t0 1.0
 x102_v1_t0 teammin_t0 -1.0
 x102_v1_t0 slots_t0 -1.0
 x102_v1_t0 window_x102 1.0
 x103_v1_t0 obj 0.8724846953433957
 x103_v1_t0 one_v1 1.0
 x103_v1_t0 teammax_t0 1.0
 x103_v1_t0 teammin_t0 -1.0
 x103_v1_t0 slots_t0 -1.0
 x103_v1_t0 window_x103 1.0
 x104_v2_t0 obj 0.9215931989535726
 x104_v2_t0 one_v2 1.0
 x104_v2_t0 teammax_t0 1.0
 x104_v2_t0 teammin_t0 -1.0
 x104_v2_t0 slots_t0 -1.0
 x104_v2_t0 window_x104 1.0
 x105_v2_t0 obj 0.9215931989535726
 x105_v2_t0 one_v2 1.0
 x105_v2_t0 teammax_t0 1.0
 x105_v2_t0 teammin_t0 -1.0
 x105_v2_t0 slots_t0 -1.0
 x105_v2_t0 window_x105 1.0
 x106_v2_t0 obj 1.0088368783037653
 x106_v2_t0 one_v2 1.0
 x106_v2_t0 teammax_t0 1.0
 x106_v2_t0 teammin_t0 -1.0
 x106_v2_t0 slots_t0 -1.0
 x106_v2_t0 window_x106 1.0
 x107_v2_t0 obj 0.8966054841745713
 x107_v2_t0 one_v2 1.0
 x107_v2_t0 teammax_t0 1.0
 x107_v2_t0 teammin_t0 -1.0
 x107_v2_t0 slots_t0 -1.0
 x107_v2_t0 window_x107 1.0
 x108_v2_t0 obj 1.0088368783037653
 x108_v2_t0 one_v2 1.0
 x108_v2_t0 teammax_t0 1.0
 x108_v2_t0 teammin_t0 -1.0
 x108_v2_t0 slots_t0 -1.0
 x108_v2_t0 window_x108 1.0
 x109_v0_t1 obj 0.4966278661422757
 x109_v0_t1 one_v0 1.0
 x109_v0_t1 teammax_t1 1.0
 x109_v0_t1 teammin_t1 -1.0
 x109_v0_t1 slots_t1 -1.0
 x109_v0_t1 window_x109 1.0
 x110_v0_t1 obj 0.4966278661422757
 x110_v0_t1 one_v0 1.0
 x110_v0_t1 teammax_t1 1.0
 x110_v0_t1 teammin_t1 -1.0
 x110_v0_t1 slots_t1 -1.0
 x110_v0_t1 window_x110 1.0
 x111_v0_t1 obj 0.4966278661422757
 x111_v0_t1 one_v0 1.0
 x111_v0_t1 teammax_t1 1.0
 x111_v0_t1 teammin_t1 -1.0
 x111_v0_t1 slots_t1 -1.0
 x111_v0_t1 window_x111 1.0
 x112_v0_t1 obj 0.4966278661422757
 x112_v0_t1 one_v0 1.0
 x112_v0_t1 teammax_t1 1.0
 x112_v0_t1 teammin_t1 -1.0
 x112_v0_t1 slots_t1 -1.0
 x112_v0_t1 window_x112 1.0
 x113_v0_t1 obj 0.4966278661422757
 x113_v0_t1 one_v0 1.0
 x113_v0_t1 teammax_t1 1.0
 x113_v0_t1 teammin_t1 -1.0
 x113_v0_t1 slots_t1 -1.0
 x113_v0_t1 window_x113 1.0
 x114_v1_t1 obj 0.7588825424651414
 x114_v1_t1 one_v1 1.0
 x114_v1_t1 teammax_t1 1.0
 x114_v1_t1 teammin_t1 -1.0
 x114_v1_t1 slots_t1 -1.0
 x114_v1_t1 window_x114 1.0
 x115_v1_t1 obj 0.7588825424651414
 x115_v1_t1 one_v1 1.0
 x115_v1_t1 teammax_t1 1.0
 x115_v1_t1 teammin_t1 -1.0
 x115_v1_t1 slots_t1 -1.0
 x115_v1_t1 window_x115 1.0
 x116_v1_t1 obj 0.7588825424651414
 x116_v1_t1 one_v1 1.0
 x116_v1_t1 teammax_t1 1.0
 x116_v1_t1 teammin_t1 -1.0
 x116_v1_t1 slots_t1 -1.0
 x116_v1_t1 window_x116 1.0
 x117_v1_t1 obj 0.7588825424651414
 x117_v1_t1 one_v1 1.0
 x117_v1_t1 teammax_t1 1.0
 x117_v1_t1 teammin_t1 -1.0
 x117_v1_t1 slots_t1 -1.0
 x117_v1_t1 window_x117 1.0
 x118_v1_t1 obj 0.7588825424651414
 x118_v1_t1 one_v1 1.0
 x118_v1_t1 teammax_t1 1.0
 x118_v1_t1 teammin_t1 -1.0
 x118_v1_t1 slots_t1 -1.0
 x118_v1_t1 window_x118 1.0
 x119_v2_t1 obj 0.9571220449639228
 x119_v2_t1 one_v2 1.0
 x119_v2_t1 teammax_t1 1.0
 x119_v2_t1 teammin_t1 -1.0
 x119_v2_t1 slots_t1 -1.0
 x119_v2_t1 window_x119 1.0
 x120_v2_t1 obj 0.9571220449639228
 x120_v2_t1 one_v2 1.0
 x120_v2_t1 teammax_t1 1.0
 x120_v2_t1 teammin_t1 -1.0
 x120_v2_t1 slots_t1 -1.0
 x120_v2_t1 window_x120 1.0
 x121_v2_t1 obj 0.9571220449639228
 x121_v2_t1 one_v2 1.0
 x121_v2_t1 teammax_t1 1.0
 x121_v2_t1 teammin_t1 -1.0
 x121_v2_t1 slots_t1 -1.0
 x121_v2_t1 window_x121 1.0
 x122_v2_t1 obj 0.9571220449639228
 x122_v2_t1 one_v2 1.0
 x122_v2_t1 teammax_t1 1.0
 x122_v2_t1 teammin_t1 -1.0
 x122_v2_t1 slots_t1 -1.0
 x122_v2_t1 window_x122 1.0
 x123_v2_t1 obj 0.9571220449639228
 x123_v2_t1 one_v2 1.0
 x123_v2_t1 teammax_t1 1.0
 x123_v2_t1 teammin_t1 -1.0
 x123_v2_t1 slots_t1 -1.0
 x123_v2_t1 window_x123 1.0
 x124_v0_t2 obj 0.5653512971566773
 x124_v0_t2 one_v0 1.0
 x124_v0_t2 teammax_t2 1.0
 x124_v0_t2 teammin_t2 -1.0
 x124_v0_t2 slots_t2 -1.0
 x124_v0_t2 window_x124 1.0
 x125_v0_t2 obj 0.5653512971566773
 x125_v0_t2 one_v0 1.0
 x125_v0_t2 teammax_t2 1.0
 x125_v0_t2 teammin_t2 -1.0
 x125_v0_t2 slots_t2 -1.0
 x125_v0_t2 window_x125 1.0
 x126_v0_t2 obj 0.5653512971566773
 x126_v0_t2 one_v0 1.0
 x126_v0_t2 teammax_t2 1.0
 x126_v0_t2 teammin_t2 -1.0
 x126_v0_t2 slots_t2 -1.0
 x126_v0_t2 window_x126 1.0
 x127_v0_t2 obj 0.5653512971566773
 x127_v0_t2 one_v0 1.0
 x127_v0_t2 teammax_t2 1.0
 x127_v0_t2 teammin_t2 -1.0
 x127_v0_t2 slots_t2 -1.0
 x127_v0_t2 window_x127 1.0
 x128_v0_t2 obj 0.5653512971566773
 x128_v0_t2 one_v0 1.0
 x128_v0_t2 teammax_t2 1.0
 x128_v0_t2 teammin_t2 -1.0
 x128_v0_t2 slots_t2 -1.0
 x128_v0_t2 window_x128 1.0
 x129_v1_t2 obj 0.7040988118242457
 x129_v1_t2 one_v1 1.0
 x129_v1_t2 teammax_t2 1.0
 x129_v1_t2 teammin_t2 -1.0
 x129_v1_t2 slots_t2 -1.0
 x129_v1_t2 window_x129 1.0
 x130_v1_t2 obj 0.7040988118242457
 x130_v1_t2 one_v1 1.0
 x130_v1_t2 teammax_t2 1.0
 x130_v1_t2 teammin_t2 -1.0
 x130_v1_t2 slots_t2 -1.0
 x130_v1_t2 window_x130 1.0
 x131_v1_t2 obj 0.7040988118242457
 x131_v1_t2 one_v1 1.0
 x131_v1_t2 teammax_t2 1.0
 x131_v1_t2 teammin_t2 -1.0
 x131_v1_t2 slots_t2 -1.0
 x131_v1_t2 window_x131 1.0
 x132_v1_t2 obj 0.7040988118242457
 x132_v1_t2 one_v1 1.0
 x132_v1_t2 teammax_t2 1.0
 x132_v1_t2 teammin_t2 -1.0
 x132_v1_t2 slots_t2 -1.0
 x132_v1_t2 window_x132 1.0
 x133_v1_t2 obj 0.7040988118242457
 x133_v1_t2 one_v1 1.0
 x133_v1_t2 teammax_t2 1.0
 x133_v1_t2 teammin_t2 -1.0
 x133_v1_t2 slots_t2 -1.0
 x133_v1_t2 window_x133 1.0
 x134_v2_t2 obj 0.4598180885139999
 x134_v2_t2 one_v2 1.0
 x134_v2_t2 teammax_t2 1.0
 x134_v2_t2 teammin_t2 -1.0
 x134_v2_t2 slots_t2 -1.0
 x134_v2_t2 window_x134 1.0
 x135_v2_t2 obj 0.4598180885139999
 x135_v2_t2 one_v2 1.0
 x135_v2_t2 teammax_t2 1.0
 x135_v2_t2 teammin_t2 -1.0
 x135_v2_t2 slots_t2 -1.0
 x135_v2_t2 window_x135 1.0
 x136_v2_t2 obj 0.4598180885139999
 x136_v2_t2 one_v2 1.0
 x136_v2_t2 teammax_t2 1.0
 x136_v2_t2 teammin_t2 -1.0
 x136_v2_t2 slots_t2 -1.0
 x136_v2_t2 window_x136 1.0
 x137_v2_t2 obj 0.4598180885139999
 x137_v2_t2 one_v2 1.0
 x137_v2_t2 teammax_t2 1.0
 x137_v2_t2 teammin_t2 -1.0
 x137_v2_t2 slots_t2 -1.0
 x137_v2_t2 window_x137 1.0
 x138_v2_t2 obj 0.4598180885139999
 x138_v2_t2 one_v2 1.0
 x138_v2_t2 teammax_t2 1.0
 x138_v2_t2 teammin_t2 -1.0
 x138_v2_t2 slots_t2 -1.0
 x138_v2_t2 window_x138 1.0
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
