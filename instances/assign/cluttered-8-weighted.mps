NAME cluttered-8-weighted
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
 L one_v4
 L one_v5
 L one_v6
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x98
 L window_x99
 L window_x100
 L window_x101
 L window_x102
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.5929554791738711
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.5705089869078287
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.6430404282576909
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.6099203568692949
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.5979499113453441
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.6019472306213843
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.6221890348599681
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.673325138245547
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v1_t0 obj 0.6259355260948826
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.4847806983173931
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.6530934065139258
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.6239311447307386
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.6489170230389174
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.6709684112264873
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.7164865455104543
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v2_t0 obj 0.6498567522029971
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.6460669910753931
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.672404998535838
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.6594172134256249
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.6804336072302475
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.8039171196324201
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.7207690855529136
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v3_t0 obj 0.517390052291528
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x23_v3_t0 obj 0.5074675452128121
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x24_v3_t0 obj 0.53456182301604
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.5201440682032702
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.545184935574855
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.6741478118044469
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 1.507708429013158
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.5646695983807515
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v4_t0 obj 0.5175570525865716
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x31_v4_t0 obj 0.5175570525865716
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x32_v4_t0 obj 0.5175570525865716
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x33_v4_t0 obj 0.5175570525865716
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x34_v4_t0 obj 0.6312860661913003
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x35_v4_t0 obj 0.5175570525865716
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v4_t0 obj 0.5175570525865716
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v4_t0 obj 0.5175570525865716
 x37_v4_t0 one_v4 1.0
 x37_v4_t0 teammax_t0 1.0
 x37_v4_t0 teammin_t0 -1.0
 x37_v4_t0 slots_t0 -1.0
 x37_v4_t0 window_x37 1.0
 x38_v5_t0 obj 0.4855903781258483
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x39_v5_t0 obj 0.590237626658048
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x40_v5_t0 obj 0.5244300208465976
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x41_v5_t0 obj 0.498757044357747
 x41_v5_t0 one_v5 1.0
 x41_v5_t0 teammax_t0 1.0
 x41_v5_t0 teammin_t0 -1.0
 x41_v5_t0 slots_t0 -1.0
 x41_v5_t0 window_x41 1.0
 x42_v5_t0 obj 0.49428070196199386
 x42_v5_t0 one_v5 1.0
 x42_v5_t0 teammax_t0 1.0
 x42_v5_t0 teammin_t0 -1.0
 x42_v5_t0 slots_t0 -1.0
 x42_v5_t0 window_x42 1.0
 x43_v5_t0 obj 0.5259737005403389
 x43_v5_t0 one_v5 1.0
 x43_v5_t0 teammax_t0 1.0
 x43_v5_t0 teammin_t0 -1.0
 x43_v5_t0 slots_t0 -1.0
 x43_v5_t0 window_x43 1.0
 x44_v6_t0 obj 0.7006291992738589
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x45_v6_t0 obj 0.711189716359478
 x45_v6_t0 one_v6 1.0
 x45_v6_t0 teammax_t0 1.0
 x45_v6_t0 teammin_t0 -1.0
 x45_v6_t0 slots_t0 -1.0
 x45_v6_t0 window_x45 1.0
 x46_v6_t0 obj 0.7708125712275055
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x47_v6_t0 obj 0.8982691372549009
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x48_v6_t0 obj 0.7754459996246084
 x48_v6_t0 one_v6 1.0
 x48_v6_t0 teammax_t0 1.0
 x48_v6_t0 teammin_t0 -1.0
 x48_v6_t0 slots_t0 -1.0
 x48_v6_t0 window_x48 1.0
 x49_v6_t0 obj 0.7705959435484251
 x49_v6_t0 one_v6 1.0
 x49_v6_t0 teammax_t0 1.0
 x49_v6_t0 teammin_t0 -1.0
 x49_v6_t0 slots_t0 -1.0
 x49_v6_t0 window_x49 1.0
 x50_v6_t0 obj 0.703385203680513
 x50_v6_t0 one_v6 1.0
 x50_v6_t0 teammax_t0 1.0
 x50_v6_t0 teammin_t0 -1.0
 x50_v6_t0 slots_t0 -1.0
 x50_v6_t0 window_x50 1.0
 x51_v6_t0 obj 0.6911268196458482
 x51_v6_t0 one_v6 1.0
 x51_v6_t0 teammax_t0 1.0
 x51_v6_t0 teammin_t0 -1.0
 x51_v6_t0 slots_t0 -1.0
 x51_v6_t0 window_x51 1.0
 x52_v0_t1 obj 0.489707096577507
 x52_v0_t1 one_v0 1.0
 x52_v0_t1 teammax_t1 1.0
 x52_v0_t1 teammin_t1 -1.0
 x52_v0_t1 slots_t1 -1.0
 x52_v0_t1 window_x52 1.0
 x53_v0_t1 obj 0.46707426161395627
 x53_v0_t1 one_v0 1.0
 x53_v0_t1 teammax_t1 1.0
 x53_v0_t1 teammin_t1 -1.0
 x53_v0_t1 slots_t1 -1.0
 x53_v0_t1 window_x53 1.0
 x54_v0_t1 obj 0.5396678089712238
 x54_v0_t1 one_v0 1.0
 x54_v0_t1 teammax_t1 1.0
 x54_v0_t1 teammin_t1 -1.0
 x54_v0_t1 slots_t1 -1.0
 x54_v0_t1 window_x54 1.0
 x55_v0_t1 obj 0.5073833904454964
 x55_v0_t1 one_v0 1.0
 x55_v0_t1 teammax_t1 1.0
 x55_v0_t1 teammin_t1 -1.0
 x55_v0_t1 slots_t1 -1.0
 x55_v0_t1 window_x55 1.0
 x56_v0_t1 obj 0.49465417158632563
 x56_v0_t1 one_v0 1.0
 x56_v0_t1 teammax_t1 1.0
 x56_v0_t1 teammin_t1 -1.0
 x56_v0_t1 slots_t1 -1.0
 x56_v0_t1 window_x56 1.0
 x57_v0_t1 obj 0.49877794609925646
 x57_v0_t1 one_v0 1.0
 x57_v0_t1 teammax_t1 1.0
 x57_v0_t1 teammin_t1 -1.0
 x57_v0_t1 slots_t1 -1.0
 x57_v0_t1 window_x57 1.0
 x58_v0_t1 obj 0.5190980907374076
 x58_v0_t1 one_v0 1.0
 x58_v0_t1 teammax_t1 1.0
 x58_v0_t1 teammin_t1 -1.0
 x58_v0_t1 slots_t1 -1.0
 x58_v0_t1 window_x58 1.0
 x59_v0_t1 obj 0.5729332735156453
 x59_v0_t1 one_v0 1.0
 x59_v0_t1 teammax_t1 1.0
 x59_v0_t1 teammin_t1 -1.0
 x59_v0_t1 slots_t1 -1.0
 x59_v0_t1 window_x59 1.0
 x60_v1_t1 obj 0.5197182917045976
 x60_v1_t1 one_v1 1.0
 x60_v1_t1 teammax_t1 1.0
 x60_v1_t1 teammin_t1 -1.0
 x60_v1_t1 slots_t1 -1.0
 x60_v1_t1 window_x60 1.0
 x61_v1_t1 obj 0.37465999582921417
 x61_v1_t1 one_v1 1.0
 x61_v1_t1 teammax_t1 1.0
 x61_v1_t1 teammin_t1 -1.0
 x61_v1_t1 slots_t1 -1.0
 x61_v1_t1 window_x61 1.0
 x62_v1_t1 obj 0.5559369943806178
 x62_v1_t1 one_v1 1.0
 x62_v1_t1 teammax_t1 1.0
 x62_v1_t1 teammin_t1 -1.0
 x62_v1_t1 slots_t1 -1.0
 x62_v1_t1 window_x62 1.0
 x63_v1_t1 obj 0.5177639748009255
 x63_v1_t1 one_v1 1.0
 x63_v1_t1 teammax_t1 1.0
 x63_v1_t1 teammin_t1 -1.0
 x63_v1_t1 slots_t1 -1.0
 x63_v1_t1 window_x63 1.0
 x64_v1_t1 obj 0.5430410745118441
 x64_v1_t1 one_v1 1.0
 x64_v1_t1 teammax_t1 1.0
 x64_v1_t1 teammin_t1 -1.0
 x64_v1_t1 slots_t1 -1.0
 x64_v1_t1 window_x64 1.0
 x65_v1_t1 obj 0.565454295920192
 x65_v1_t1 one_v1 1.0
 x65_v1_t1 teammax_t1 1.0
 x65_v1_t1 teammin_t1 -1.0
 x65_v1_t1 slots_t1 -1.0
 x65_v1_t1 window_x65 1.0
 x66_v1_t1 obj 0.6123833322388013
 x66_v1_t1 one_v1 1.0
 x66_v1_t1 teammax_t1 1.0
 x66_v1_t1 teammin_t1 -1.0
 x66_v1_t1 slots_t1 -1.0
 x66_v1_t1 window_x66 1.0
 x67_v2_t1 obj 0.5418392427510349
 x67_v2_t1 one_v2 1.0
 x67_v2_t1 teammax_t1 1.0
 x67_v2_t1 teammin_t1 -1.0
 x67_v2_t1 slots_t1 -1.0
 x67_v2_t1 window_x67 1.0
 x68_v2_t1 obj 0.5643323813992287
 x68_v2_t1 one_v2 1.0
 x68_v2_t1 teammax_t1 1.0
 x68_v2_t1 teammin_t1 -1.0
 x68_v2_t1 slots_t1 -1.0
 x68_v2_t1 window_x68 1.0
 x69_v2_t1 obj 0.5515822308232301
 x69_v2_t1 one_v2 1.0
 x69_v2_t1 teammax_t1 1.0
 x69_v2_t1 teammin_t1 -1.0
 x69_v2_t1 slots_t1 -1.0
 x69_v2_t1 window_x69 1.0
 x70_v2_t1 obj 0.5726631893191514
 x70_v2_t1 one_v2 1.0
 x70_v2_t1 teammax_t1 1.0
 x70_v2_t1 teammin_t1 -1.0
 x70_v2_t1 slots_t1 -1.0
 x70_v2_t1 window_x70 1.0
 x71_v2_t1 obj 0.6957144625287613
 x71_v2_t1 one_v2 1.0
 x71_v2_t1 teammax_t1 1.0
 x71_v2_t1 teammin_t1 -1.0
 x71_v2_t1 slots_t1 -1.0
 x71_v2_t1 window_x71 1.0
 x72_v2_t1 obj 0.6123370181560374
 x72_v2_t1 one_v2 1.0
 x72_v2_t1 teammax_t1 1.0
 x72_v2_t1 teammin_t1 -1.0
 x72_v2_t1 slots_t1 -1.0
 x72_v2_t1 window_x72 1.0
 x73_v3_t1 obj 0.41555946740451366
 x73_v3_t1 one_v3 1.0
 x73_v3_t1 teammax_t1 1.0
 x73_v3_t1 teammin_t1 -1.0
 x73_v3_t1 slots_t1 -1.0
 x73_v3_t1 window_x73 1.0
 x74_v3_t1 obj 0.40376843942970686
 x74_v3_t1 one_v3 1.0
 x74_v3_t1 teammax_t1 1.0
 x74_v3_t1 teammin_t1 -1.0
 x74_v3_t1 slots_t1 -1.0
 x74_v3_t1 window_x74 1.0
 x75_v3_t1 obj 0.4320745198519905
 x75_v3_t1 one_v3 1.0
 x75_v3_t1 teammax_t1 1.0
 x75_v3_t1 teammin_t1 -1.0
 x75_v3_t1 slots_t1 -1.0
 x75_v3_t1 window_x75 1.0
 x76_v3_t1 obj 0.41892673682146586
 x76_v3_t1 one_v3 1.0
 x76_v3_t1 teammax_t1 1.0
 x76_v3_t1 teammin_t1 -1.0
 x76_v3_t1 slots_t1 -1.0
 x76_v3_t1 window_x76 1.0
 x77_v3_t1 obj 0.4439555224938873
 x77_v3_t1 one_v3 1.0
 x77_v3_t1 teammax_t1 1.0
 x77_v3_t1 teammin_t1 -1.0
 x77_v3_t1 slots_t1 -1.0
 x77_v3_t1 window_x77 1.0
 x78_v3_t1 obj 0.5780842042285239
 x78_v3_t1 one_v3 1.0
 x78_v3_t1 teammax_t1 1.0
 x78_v3_t1 teammin_t1 -1.0
 x78_v3_t1 slots_t1 -1.0
 x78_v3_t1 window_x78 1.0
 x79_v3_t1 obj 1.3995238284755502
 x79_v3_t1 one_v3 1.0
 x79_v3_t1 teammax_t1 1.0
 x79_v3_t1 teammin_t1 -1.0
 x79_v3_t1 slots_t1 -1.0
 x79_v3_t1 window_x79 1.0
 x80_v3_t1 obj 0.461835963845916
 x80_v3_t1 one_v3 1.0
 x80_v3_t1 teammax_t1 1.0
 x80_v3_t1 teammin_t1 -1.0
 x80_v3_t1 slots_t1 -1.0
 x80_v3_t1 window_x80 1.0
 x81_v4_t1 obj 0.41316372084186603
 x81_v4_t1 one_v4 1.0
 x81_v4_t1 teammax_t1 1.0
 x81_v4_t1 teammin_t1 -1.0
 x81_v4_t1 slots_t1 -1.0
 x81_v4_t1 window_x81 1.0
 x82_v4_t1 obj 0.41316372084186603
 x82_v4_t1 one_v4 1.0
 x82_v4_t1 teammax_t1 1.0
 x82_v4_t1 teammin_t1 -1.0
 x82_v4_t1 slots_t1 -1.0
 x82_v4_t1 window_x82 1.0
 x83_v4_t1 obj 0.41316372084186603
 x83_v4_t1 one_v4 1.0
 x83_v4_t1 teammax_t1 1.0
 x83_v4_t1 teammin_t1 -1.0
 x83_v4_t1 slots_t1 -1.0
 x83_v4_t1 window_x83 1.0
 x84_v4_t1 obj 0.5292266476622937
 x84_v4_t1 one_v4 1.0
 x84_v4_t1 teammax_t1 1.0
 x84_v4_t1 teammin_t1 -1.0
 x84_v4_t1 slots_t1 -1.0
 x84_v4_t1 window_x84 1.0
 x85_v4_t1 obj 0.41316372084186603
 x85_v4_t1 one_v4 1.0
 x85_v4_t1 teammax_t1 1.0
 x85_v4_t1 teammin_t1 -1.0
 x85_v4_t1 slots_t1 -1.0
 x85_v4_t1 window_x85 1.0
 x86_v4_t1 obj 0.41316372084186603
 x86_v4_t1 one_v4 1.0
 x86_v4_t1 teammax_t1 1.0
 x86_v4_t1 teammin_t1 -1.0
 x86_v4_t1 slots_t1 -1.0
 x86_v4_t1 window_x86 1.0
 x87_v4_t1 obj 0.41316372084186603
 x87_v4_t1 one_v4 1.0
 x87_v4_t1 teammax_t1 1.0
 x87_v4_t1 teammin_t1 -1.0
 x87_v4_t1 slots_t1 -1.0
 x87_v4_t1 window_x87 1.0
 x88_v5_t1 obj 0.38634761266849915
 x88_v5_t1 one_v5 1.0
 x88_v5_t1 teammax_t1 1.0
 x88_v5_t1 teammin_t1 -1.0
 x88_v5_t1 slots_t1 -1.0
 x88_v5_t1 window_x88 1.0
 x89_v5_t1 obj 0.38427697550016665
 x89_v5_t1 one_v5 1.0
 x89_v5_t1 teammax_t1 1.0
 x89_v5_t1 teammin_t1 -1.0
 x89_v5_t1 slots_t1 -1.0
 x89_v5_t1 window_x89 1.0
 x90_v5_t1 obj 0.4875876644690694
 x90_v5_t1 one_v5 1.0
 x90_v5_t1 teammax_t1 1.0
 x90_v5_t1 teammin_t1 -1.0
 x90_v5_t1 slots_t1 -1.0
 x90_v5_t1 window_x90 1.0
 x91_v5_t1 obj 0.4232962158935643
 x91_v5_t1 one_v5 1.0
 x91_v5_t1 teammax_t1 1.0
 x91_v5_t1 teammin_t1 -1.0
 x91_v5_t1 slots_t1 -1.0
 x91_v5_t1 window_x91 1.0
 x92_v5_t1 obj 0.3982966956464945
 x92_v5_t1 one_v5 1.0
 x92_v5_t1 teammax_t1 1.0
 x92_v5_t1 teammin_t1 -1.0
 x92_v5_t1 slots_t1 -1.0
 x92_v5_t1 window_x92 1.0
 x93_v5_t1 obj 0.39597629167278947
 x93_v5_t1 one_v5 1.0
 x93_v5_t1 teammax_t1 1.0
 x93_v5_t1 teammin_t1 -1.0
 x93_v5_t1 slots_t1 -1.0
 x93_v5_t1 window_x93 1.0
 x94_v5_t1 obj 0.42894395912527516
 x94_v5_t1 one_v5 1.0
 x94_v5_t1 teammax_t1 1.0
 x94_v5_t1 teammin_t1 -1.0
 x94_v5_t1 slots_t1 -1.0
 x94_v5_t1 window_x94 1.0
 x95_v6_t1 obj 0.6002563893420625
 x95_v6_t1 one_v6 1.0
 x95_v6_t1 teammax_t1 1.0
 x95_v6_t1 teammin_t1 -1.0
 x95_v6_t1 slots_t1 -1.0
 x95_v6_t1 window_x95 1.0
 x96_v6_t1 obj 0.6015495600008183
 x96_v6_t1 one_v6 1.0
 x96_v6_t1 teammax_t1 1.0
 x96_v6_t1 teammin_t1 -1.0
 x96_v6_t1 slots_t1 -1.0
 x96_v6_t1 window_x96 1.0
 x97_v6_t1 obj 0.6703144686233087
 x97_v6_t1 one_v6 1.0
 x97_v6_t1 teammax_t1 1.0
 x97_v6_t1 teammin_t1 -1.0
 x97_v6_t1 slots_t1 -1.0
 x97_v6_t1 window_x97 1.0
 x98_v6_t1 obj 0.8069061375432833
 x98_v6_t1 one_v6 1.0
 x98_v6_t1 teammax_t1 1.0
 x98_v6_t1 teammin_t1 -1.0
 x98_v6_t1 slots_t1 -1.0
 x98_v6_t1 window_x98 1.0
 x99_v6_t1 obj 0.6783217958773679
 x99_v6_t1 one_v6 1.0
 x99_v6_t1 teammax_t1 1.0
 x99_v6_t1 teammin_t1 -1.0
 x99_v6_t1 slots_t1 -1.0
 x99_v6_t1 window_x99 1.0
 x100_v6_t1 obj 0.6735635222664138
 x100_v6_t1 one_v6 1.0
 x100_v6_t1 teammax_t1 1.0
 x100_v6_t1 teammin_t1 -1.0
 x100_v6_t1 slots_t1 -1.0
 x100_v6_t1 window_x100 1.0
 x101_v6_t1 obj 0.602835075709854
 x101_v6_t1 one_v6 1.0
 x101_v6_t1 teammax_t1 1.0
 x101_v6_t1 teammin_t1 -1.0
 x101_v6_t1 slots_t1 -1.0
 x101_v6_t1 window_x101 1.0
 x102_v6_t1 obj 0.5907589496133079
 x102_v6_t1 one_v6 1.0
 x102_v6_t1 teammax_t1 1.0
 x102_v6_t1 teammin_t1 -1.0
 x102_v6_t1 slots_t1 -1.0
 x102_v6_t1 window_x102 1.0
 x103_v0_t0 obj 0.6778006132670565
 x103_v0_t0 one_v0 1.0
 x103_v0_t0 teammax_t0 1.0
 x103_v0_t0 teammin_t0 -1.0
 x103_v0_t0 slots_t0 -1.0
 x103_v0_t0 window_x103 1.0
 x104_v0_t0 obj 0.6786190465860089
 x104_v0_t0 one_v0 1.0
 x104_v0_t0 teammax_t0 1.0
 x104_v0_t0 teammin_t0 -1.0
 x104_v0_t0 slots_t0 -1.0
 x104_v0_t0 window_x104 1.0
 x105_v0_t0 obj 0.8964375358223586
 x105_v0_t0 one_v0 1.0
 x105_v0_t0 teammax_t0 1.0
 x105_v0_t0 teammin_t0 -1.0
 x105_v0_t0 slots_t0 -1.0
 x105_v0_t0 window_x105 1.0
 x106_v0_t0 obj 0.897255969141311
 x106_v0_t0 one_v0 1.0
 x106_v0_t0 teammax_t0 1.0
 x106_v0_t0 teammin_t0 -1.0
 x106_v0_t0 slots_t0 -1.0
 x106_v0_t0 window_x106 1.0
 x107_v0_t0 obj 0.8129597214003773
 x107_v0_t0 one_v0 1.0
 x107_v0_t0 teammax_t0 1.0
 x107_v0_t0 teammin_t0 -1.0
 x107_v0_t0 slots_t0 -1.0
 x107_v0_t0 window_x107 1.0
 x108_v1_t0 obj 0.4995533999643627
 x108_v1_t0 one_v1 1.0
 x108_v1_t0 teammax_t0 1.0
 x108_v1_t0 teammin_t0 -1.0
 x108_v1_t0 slots_t0 -1.0
 x108_v1_t0 window_x108 1.0
 x109_v1_t0 obj 0.48780291442566603
 x109_v1_t0 one_v1 1.0
 x109_v1_t0 teammax_t0 1.0
 x109_v1_t0 teammin_t0 -1.0
 x109_v1_t0 slots_t0 -1.0
 x109_v1_t0 window_x109 1.0
 x110_v1_t0 obj 0.7196054523195947
 x110_v1_t0 one_v1 1.0
 x110_v1_t0 teammax_t0 1.0
 x110_v1_t0 teammin_t0 -1.0
 x110_v1_t0 slots_t0 -1.0
 x110_v1_t0 window_x110 1.0
 x111_v1_t0 obj 0.7205587119625907
 x111_v1_t0 one_v1 1.0
 x111_v1_t0 teammax_t0 1.0
 x111_v1_t0 teammin_t0 -1.0
 x111_v1_t0 slots_t0 -1.0
 x111_v1_t0 window_x111 1.0
 x112_v1_t0 obj 0.8231783398475098
 x112_v1_t0 one_v1 1.0
 x112_v1_t0 teammax_t0 1.0
 x112_v1_t0 teammin_t0 -1.0
 x112_v1_t0 slots_t0 -1.0
 x112_v1_t0 window_x112 1.0
 x113_v2_t0 obj 0.7731143846942534
 x113_v2_t0 one_v2 1.0
 x113_v2_t0 teammax_t0 1.0
 x113_v2_t0 teammin_t0 -1.0
 x113_v2_t0 slots_t0 -1.0
 x113_v2_t0 window_x113 1.0
 x114_v2_t0 obj 0.7280493767361296
 x114_v2_t0 one_v2 1.0
 x114_v2_t0 teammax_t0 1.0
 x114_v2_t0 teammin_t0 -1.0
 x114_v2_t0 slots_t0 -1.0
 x114_v2_t0 window_x114 1.0
 x115_v2_t0 obj 0.7292692247925753
 x115_v2_t0 one_v2 1.0
 x115_v2_t0 teammax_t0 1.0
 x115_v2_t0 teammin_t0 -1.0
 x115_v2_t0 slots_t0 -1.0
 x115_v2_t0 window_x115 1.0
 x116_v2_t0 obj 0.7321215340695828
 x116_v2_t0 one_v2 1.0
 x116_v2_t0 teammax_t0 1.0
 x116_v2_t0 teammin_t0 -1.0
 x116_v2_t0 slots_t0 -1.0
 x116_v2_t0 window_x116 1.0
 x117_v2_t0 obj 0.7333413821260286
 x117_v2_t0 one_v2 1.0
 x117_v2_t0 teammax_t0 1.0
 x117_v2_t0 teammin_t0 -1.0
 x117_v2_t0 slots_t0 -1.0
 x117_v2_t0 window_x117 1.0
 x118_v3_t0 obj 0.5152464076172584
 x118_v3_t0 one_v3 1.0
 x118_v3_t0 teammax_t0 1.0
 x118_v3_t0 teammin_t0 -1.0
 x118_v3_t0 slots_t0 -1.0
 x118_v3_t0 window_x118 1.0
 x119_v3_t0 obj 0.5838562402818974
 x119_v3_t0 one_v3 1.0
 x119_v3_t0 teammax_t0 1.0
 x119_v3_t0 teammin_t0 -1.0
 x119_v3_t0 slots_t0 -1.0
 x119_v3_t0 window_x119 1.0
 x120_v3_t0 obj 0.584639549811319
 x120_v3_t0 one_v3 1.0
 x120_v3_t0 teammax_t0 1.0
 x120_v3_t0 teammin_t0 -1.0
 x120_v3_t0 slots_t0 -1.0
 x120_v3_t0 window_x120 1.0
 x121_v3_t0 obj 0.6862561711938684
 x121_v3_t0 one_v3 1.0
 x121_v3_t0 teammax_t0 1.0
 x121_v3_t0 teammin_t0 -1.0
 x121_v3_t0 slots_t0 -1.0
 x121_v3_t0 window_x121 1.0
 x122_v3_t0 obj 0.6870394807232901
 x122_v3_t0 one_v3 1.0
 x122_v3_t0 teammax_t0 1.0
 x122_v3_t0 teammin_t0 -1.0
 x122_v3_t0 slots_t0 -1.0
 x122_v3_t0 window_x122 1.0
 x123_v4_t0 obj 0.5175570525865716
 x123_v4_t0 one_v4 1.0
 x123_v4_t0 teammax_t0 1.0
 x123_v4_t0 teammin_t0 -1.0
 x123_v4_t0 slots_t0 -1.0
 x123_v4_t0 window_x123 1.0
 x124_v4_t0 obj 0.5175570525865716
 x124_v4_t0 one_v4 1.0
 x124_v4_t0 teammax_t0 1.0
 x124_v4_t0 teammin_t0 -1.0
 x124_v4_t0 slots_t0 -1.0
 x124_v4_t0 window_x124 1.0
 x125_v4_t0 obj 0.5175570525865716
 x125_v4_t0 one_v4 1.0
 x125_v4_t0 teammax_t0 1.0
 x125_v4_t0 teammin_t0 -1.0
 x125_v4_t0 slots_t0 -1.0
 x125_v4_t0 window_x125 1.0
 x126_v4_t0 obj 0.5175570525865716
 x126_v4_t0 one_v4 1.0
 x126_v4_t0 teammax_t0 1.0
 x126_v4_t0 teammin_t0 -1.0
 x126_v4_t0 slots_t0 -1.0
 x126_v4_t0 window_x126 1.0
 x127_v4_t0 obj 0.5175570525865716
 x127_v4_t0 one_v4 1.0
 x127_v4_t0 teammax_t0 1.0
 x127_v4_t0 teammin_t0 -1.0
 x127_v4_t0 slots_t0 -1.0
 x127_v4_t0 window_x127 1.0
 x128_v5_t0 obj 0.5059008080193063
 x128_v5_t0 one_v5 1.0
 x128_v5_t0 teammax_t0 1.0
 x128_v5_t0 teammin_t0 -1.0
 x128_v5_t0 slots_t0 -1.0
 x128_v5_t0 window_x128 1.0
 x129_v5_t0 obj 0.5278202376814651
 x129_v5_t0 one_v5 1.0
 x129_v5_t0 teammax_t0 1.0
 x129_v5_t0 teammin_t0 -1.0
 x129_v5_t0 slots_t0 -1.0
 x129_v5_t0 window_x129 1.0
 x130_v5_t0 obj 0.5285669897972937
 x130_v5_t0 one_v5 1.0
 x130_v5_t0 teammax_t0 1.0
 x130_v5_t0 teammin_t0 -1.0
 x130_v5_t0 slots_t0 -1.0
 x130_v5_t0 window_x130 1.0
 x131_v5_t0 obj 0.5445642919333362
 x131_v5_t0 one_v5 1.0
 x131_v5_t0 teammax_t0 1.0
 x131_v5_t0 teammin_t0 -1.0
 x131_v5_t0 slots_t0 -1.0
 x131_v5_t0 window_x131 1.0
 x132_v5_t0 obj 0.5453110440491648
 x132_v5_t0 one_v5 1.0
 x132_v5_t0 teammax_t0 1.0
 x132_v5_t0 teammin_t0 -1.0
 x132_v5_t0 slots_t0 -1.0
 x132_v5_t0 window_x132 1.0
 x133_v6_t0 obj 0.9401931841644371
 x133_v6_t0 one_v6 1.0
 x133_v6_t0 teammax_t0 1.0
 x133_v6_t0 teammin_t0 -1.0
 x133_v6_t0 slots_t0 -1.0
 x133_v6_t0 window_x133 1.0
 x134_v6_t0 obj 0.9408763581696689
 x134_v6_t0 one_v6 1.0
 x134_v6_t0 teammax_t0 1.0
 x134_v6_t0 teammin_t0 -1.0
 x134_v6_t0 slots_t0 -1.0
 x134_v6_t0 window_x134 1.0
 x135_v6_t0 obj 1.035628916468796
 x135_v6_t0 one_v6 1.0
 x135_v6_t0 teammax_t0 1.0
 x135_v6_t0 teammin_t0 -1.0
 x135_v6_t0 slots_t0 -1.0
 x135_v6_t0 window_x135 1.0
 x136_v6_t0 obj 1.0363120904740277
 x136_v6_t0 one_v6 1.0
 x136_v6_t0 teammax_t0 1.0
 x136_v6_t0 teammin_t0 -1.0
 x136_v6_t0 slots_t0 -1.0
 x136_v6_t0 window_x136 1.0
 x137_v6_t0 obj 1.0528256771701061
 x137_v6_t0 one_v6 1.0
 x137_v6_t0 teammax_t0 1.0
 x137_v6_t0 teammin_t0 -1.0
 x137_v6_t0 slots_t0 -1.0
 x137_v6_t0 window_x137 1.0
 x138_v0_t1 obj 0.5435641725717506
 x138_v0_t1 one_v0 1.0
 x138_v0_t1 teammax_t1 1.0
 x138_v0_t1 teammin_t1 -1.0
 x138_v0_t1 slots_t1 -1.0
 x138_v0_t1 window_x138 1.0
 x139_v0_t1 obj 0.5450726494558462
 x139_v0_t1 one_v0 1.0
 x139_v0_t1 teammax_t1 1.0
 x139_v0_t1 teammin_t1 -1.0
 x139_v0_t1 slots_t1 -1.0
 x139_v0_t1 window_x139 1.0
 x140_v0_t1 obj 0.7622010951270527
 x140_v0_t1 one_v0 1.0
 x140_v0_t1 teammax_t1 1.0
 x140_v0_t1 teammin_t1 -1.0
 x140_v0_t1 slots_t1 -1.0
 x140_v0_t1 window_x140 1.0
 x141_v0_t1 obj 0.7637095720111484
 x141_v0_t1 one_v0 1.0
 x141_v0_t1 teammax_t1 1.0
 x141_v0_t1 teammin_t1 -1.0
 x141_v0_t1 slots_t1 -1.0
 x141_v0_t1 window_x141 1.0
 x142_v0_t1 obj 0.6787232807050714
 x142_v0_t1 one_v0 1.0
 x142_v0_t1 teammax_t1 1.0
 x142_v0_t1 teammin_t1 -1.0
 x142_v0_t1 slots_t1 -1.0
 x142_v0_t1 window_x142 1.0
 x143_v1_t1 obj 0.39308639570226445
 x143_v1_t1 one_v1 1.0
 x143_v1_t1 teammax_t1 1.0
 x143_v1_t1 teammin_t1 -1.0
 x143_v1_t1 slots_t1 -1.0
 x143_v1_t1 window_x143 1.0
 x144_v1_t1 obj 0.40459831199019064
 x144_v1_t1 one_v1 1.0
 x144_v1_t1 teammax_t1 1.0
 x144_v1_t1 teammin_t1 -1.0
 x144_v1_t1 slots_t1 -1.0
 x144_v1_t1 window_x144 1.0
 x145_v1_t1 obj 0.5740909661314837
 x145_v1_t1 one_v1 1.0
 x145_v1_t1 teammax_t1 1.0
 x145_v1_t1 teammin_t1 -1.0
 x145_v1_t1 slots_t1 -1.0
 x145_v1_t1 window_x145 1.0
 x146_v1_t1 obj 0.575647952887453
 x146_v1_t1 one_v1 1.0
 x146_v1_t1 teammax_t1 1.0
 x146_v1_t1 teammin_t1 -1.0
 x146_v1_t1 slots_t1 -1.0
 x146_v1_t1 window_x146 1.0
 x147_v1_t1 obj 0.6776638536593987
 x147_v1_t1 one_v1 1.0
 x147_v1_t1 teammax_t1 1.0
 x147_v1_t1 teammin_t1 -1.0
 x147_v1_t1 slots_t1 -1.0
 x147_v1_t1 window_x147 1.0
 x148_v2_t1 obj 0.5375560238687571
 x148_v2_t1 one_v2 1.0
 x148_v2_t1 teammax_t1 1.0
 x148_v2_t1 teammin_t1 -1.0
 x148_v2_t1 slots_t1 -1.0
 x148_v2_t1 window_x148 1.0
 x149_v2_t1 obj 0.5602351187781541
 x149_v2_t1 one_v2 1.0
 x149_v2_t1 teammax_t1 1.0
 x149_v2_t1 teammin_t1 -1.0
 x149_v2_t1 slots_t1 -1.0
 x149_v2_t1 window_x149 1.0
 x150_v2_t1 obj 0.5618880227807824
 x150_v2_t1 one_v2 1.0
 x150_v2_t1 teammax_t1 1.0
 x150_v2_t1 teammin_t1 -1.0
 x150_v2_t1 slots_t1 -1.0
 x150_v2_t1 window_x150 1.0
 x151_v2_t1 obj 0.5643072761116075
 x151_v2_t1 one_v2 1.0
 x151_v2_t1 teammax_t1 1.0
 x151_v2_t1 teammin_t1 -1.0
 x151_v2_t1 slots_t1 -1.0
 x151_v2_t1 window_x151 1.0
 x152_v2_t1 obj 0.5659601801142359
 x152_v2_t1 one_v2 1.0
 x152_v2_t1 teammax_t1 1.0
 x152_v2_t1 teammin_t1 -1.0
 x152_v2_t1 slots_t1 -1.0
 x152_v2_t1 window_x152 1.0
 x153_v3_t1 obj 0.40179897420782945
 x153_v3_t1 one_v3 1.0
 x153_v3_t1 teammax_t1 1.0
 x153_v3_t1 teammin_t1 -1.0
 x153_v3_t1 slots_t1 -1.0
 x153_v3_t1 window_x153 1.0
 x154_v3_t1 obj 0.45255785859707504
 x154_v3_t1 one_v3 1.0
 x154_v3_t1 teammax_t1 1.0
 x154_v3_t1 teammin_t1 -1.0
 x154_v3_t1 slots_t1 -1.0
 x154_v3_t1 window_x154 1.0
 x155_v3_t1 obj 0.454053698108299
 x155_v3_t1 one_v3 1.0
 x155_v3_t1 teammax_t1 1.0
 x155_v3_t1 teammin_t1 -1.0
 x155_v3_t1 slots_t1 -1.0
 x155_v3_t1 window_x155 1.0
 x156_v3_t1 obj 0.5549577895090462
 x156_v3_t1 one_v3 1.0
 x156_v3_t1 teammax_t1 1.0
 x156_v3_t1 teammin_t1 -1.0
 x156_v3_t1 slots_t1 -1.0
 x156_v3_t1 window_x156 1.0
 x157_v3_t1 obj 0.5564536290202701
 x157_v3_t1 one_v3 1.0
 x157_v3_t1 teammax_t1 1.0
 x157_v3_t1 teammin_t1 -1.0
 x157_v3_t1 slots_t1 -1.0
 x157_v3_t1 window_x157 1.0
 x158_v4_t1 obj 0.41316372084186603
 x158_v4_t1 one_v4 1.0
 x158_v4_t1 teammax_t1 1.0
 x158_v4_t1 teammin_t1 -1.0
 x158_v4_t1 slots_t1 -1.0
 x158_v4_t1 window_x158 1.0
 x159_v4_t1 obj 0.41316372084186603
 x159_v4_t1 one_v4 1.0
 x159_v4_t1 teammax_t1 1.0
 x159_v4_t1 teammin_t1 -1.0
 x159_v4_t1 slots_t1 -1.0
 x159_v4_t1 window_x159 1.0
 x160_v4_t1 obj 0.41316372084186603
 x160_v4_t1 one_v4 1.0
 x160_v4_t1 teammax_t1 1.0
 x160_v4_t1 teammin_t1 -1.0
 x160_v4_t1 slots_t1 -1.0
 x160_v4_t1 window_x160 1.0
 x161_v4_t1 obj 0.41316372084186603
 x161_v4_t1 one_v4 1.0
 x161_v4_t1 teammax_t1 1.0
 x161_v4_t1 teammin_t1 -1.0
 x161_v4_t1 slots_t1 -1.0
 x161_v4_t1 window_x161 1.0
 x162_v4_t1 obj 0.41316372084186603
 x162_v4_t1 one_v4 1.0
 x162_v4_t1 teammax_t1 1.0
 x162_v4_t1 teammin_t1 -1.0
 x162_v4_t1 slots_t1 -1.0
 x162_v4_t1 window_x162 1.0
 x163_v5_t1 obj 0.3848269879728257
 x163_v5_t1 one_v5 1.0
 x163_v5_t1 teammax_t1 1.0
 x163_v5_t1 teammin_t1 -1.0
 x163_v5_t1 slots_t1 -1.0
 x163_v5_t1 window_x163 1.0
 x164_v5_t1 obj 0.39957983578306433
 x164_v5_t1 one_v5 1.0
 x164_v5_t1 teammax_t1 1.0
 x164_v5_t1 teammin_t1 -1.0
 x164_v5_t1 slots_t1 -1.0
 x164_v5_t1 window_x164 1.0
 x165_v5_t1 obj 0.40106252211027915
 x165_v5_t1 one_v5 1.0
 x165_v5_t1 teammax_t1 1.0
 x165_v5_t1 teammin_t1 -1.0
 x165_v5_t1 slots_t1 -1.0
 x165_v5_t1 window_x165 1.0
 x166_v5_t1 obj 0.4163238900349356
 x166_v5_t1 one_v5 1.0
 x166_v5_t1 teammax_t1 1.0
 x166_v5_t1 teammin_t1 -1.0
 x166_v5_t1 slots_t1 -1.0
 x166_v5_t1 window_x166 1.0
 x167_v5_t1 obj 0.4178065763621503
 x167_v5_t1 one_v5 1.0
 x167_v5_t1 teammax_t1 1.0
 x167_v5_t1 teammin_t1 -1.0
 x167_v5_t1 slots_t1 -1.0
 x167_v5_t1 window_x167 1.0
 x168_v6_t1 obj 0.8172710079815524
 x168_v6_t1 one_v6 1.0
 x168_v6_t1 teammax_t1 1.0
 x168_v6_t1 teammin_t1 -1.0
 x168_v6_t1 slots_t1 -1.0
 x168_v6_t1 window_x168 1.0
 x169_v6_t1 obj 0.8187308192061423
 x169_v6_t1 one_v6 1.0
 x169_v6_t1 teammax_t1 1.0
 x169_v6_t1 teammin_t1 -1.0
 x169_v6_t1 slots_t1 -1.0
 x169_v6_t1 window_x169 1.0
 x170_v6_t1 obj 0.9127067402859113
 x170_v6_t1 one_v6 1.0
 x170_v6_t1 teammax_t1 1.0
 x170_v6_t1 teammin_t1 -1.0
 x170_v6_t1 slots_t1 -1.0
 x170_v6_t1 window_x170 1.0
 x171_v6_t1 obj 0.9141665515105012
 x171_v6_t1 one_v6 1.0
 x171_v6_t1 teammax_t1 1.0
 x171_v6_t1 teammin_t1 -1.0
 x171_v6_t1 slots_t1 -1.0
 x171_v6_t1 window_x171 1.0
 x172_v6_t1 obj 0.9719382266694846
 x172_v6_t1 one_v6 1.0
 x172_v6_t1 teammax_t1 1.0
 x172_v6_t1 teammin_t1 -1.0
 x172_v6_t1 slots_t1 -1.0
 x172_v6_t1 window_x172 1.0
 y0 obj -3.3333333333333335
 y0 teammax_t0 -7.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -6.666666666666667
 y1 teammax_t1 -7.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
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
 tot_t0_0 window_x135 -1.0
 tot_t0_0 window_x136 -1.0
 tot_t0_0 window_x137 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 z_t1_3 obj -0.3333333333333333
 z_t1_3 slots_t1 1.0
 z_t1_4 obj -0.25
 z_t1_4 slots_t1 1.0
 z_t1_5 obj -0.2
 z_t1_5 slots_t1 1.0
 z_t1_6 obj -0.16666666666666666
 z_t1_6 slots_t1 1.0
 z_t1_7 obj -0.14285714285714285
 z_t1_7 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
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
 tot_t1_0 window_x98 -1.0
 tot_t1_0 window_x99 -1.0
 tot_t1_0 window_x100 -1.0
 tot_t1_0 window_x101 -1.0
 tot_t1_0 window_x102 -1.0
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
 tot_t1_0 window_x155 -1.0
 tot_t1_0 window_x156 -1.0
 tot_t1_0 window_x157 -1.0
 tot_t1_0 window_x158 -1.0
 tot_t1_0 window_x159 -1.0
 tot_t1_0 window_x160 -1.0
 tot_t1_0 window_x161 -1.0
 tot_t1_0 window_x162 -1.0
 tot_t1_0 window_x163 -1.0
 tot_t1_0 window_x164 -1.0
 tot_t1_0 window_x165 -1.0
 tot_t1_0 window_x166 -1.0
 tot_t1_0 window_x167 -1.0
 tot_t1_0 window_x168 -1.0
 tot_t1_0 window_x169 -1.0
 tot_t1_0 window_x170 -1.0
 tot_t1_0 window_x171 -1.0
 tot_t1_0 window_x172 -1.0
 MARKER 'MARKER' 'INTEND'
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
 rhs one_v5 1.0
 rhs one_v6 1.0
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
 BV bnd x15_v2_t0
 BV bnd x16_v2_t0
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v3_t0
 BV bnd x23_v3_t0
 BV bnd x24_v3_t0
 BV bnd x25_v3_t0
 BV bnd x26_v3_t0
 BV bnd x27_v3_t0
 BV bnd x28_v3_t0
 BV bnd x29_v3_t0
 BV bnd x30_v4_t0
 BV bnd x31_v4_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v4_t0
 BV bnd x38_v5_t0
 BV bnd x39_v5_t0
 BV bnd x40_v5_t0
 BV bnd x41_v5_t0
 BV bnd x42_v5_t0
 BV bnd x43_v5_t0
 BV bnd x44_v6_t0
 BV bnd x45_v6_t0
 BV bnd x46_v6_t0
 BV bnd x47_v6_t0
 BV bnd x48_v6_t0
 BV bnd x49_v6_t0
 BV bnd x50_v6_t0
 BV bnd x51_v6_t0
 BV bnd x52_v0_t1
 BV bnd x53_v0_t1
 BV bnd x54_v0_t1
 BV bnd x55_v0_t1
 BV bnd x56_v0_t1
 BV bnd x57_v0_t1
 BV bnd x58_v0_t1
 BV bnd x59_v0_t1
 BV bnd x60_v1_t1
 BV bnd x61_v1_t1
 BV bnd x62_v1_t1
 BV bnd x63_v1_t1
 BV bnd x64_v1_t1
 BV bnd x65_v1_t1
 BV bnd x66_v1_t1
 BV bnd x67_v2_t1
 BV bnd x68_v2_t1
 BV bnd x69_v2_t1
 BV bnd x70_v2_t1
 BV bnd x71_v2_t1
 BV bnd x72_v2_t1
 BV bnd x73_v3_t1
 BV bnd x74_v3_t1
 BV bnd x75_v3_t1
 BV bnd x76_v3_t1
 BV bnd x77_v3_t1
 BV bnd x78_v3_t1
 BV bnd x79_v3_t1
 BV bnd x80_v3_t1
 BV bnd x81_v4_t1
 BV bnd x82_v4_t1
 BV bnd x83_v4_t1
 BV bnd x84_v4_t1
 BV bnd x85_v4_t1
 BV bnd x86_v4_t1
 BV bnd x87_v4_t1
 BV bnd x88_v5_t1
 BV bnd x89_v5_t1
 BV bnd x90_v5_t1
 BV bnd x91_v5_t1
 BV bnd x92_v5_t1
 BV bnd x93_v5_t1
 BV bnd x94_v5_t1
 BV bnd x95_v6_t1
 BV bnd x96_v6_t1
 BV bnd x97_v6_t1
 BV bnd x98_v6_t1
 BV bnd x99_v6_t1
 BV bnd x100_v6_t1
 BV bnd x101_v6_t1
 BV bnd x102_v6_t1
 BV bnd x103_v0_t0
 BV bnd x104_v0_t0
 BV bnd x105_v0_t0
 BV bnd x106_v0_t0
 BV bnd x107_v0_t0
 BV bnd x108_v1_t0
 BV bnd x109_v1_t0
 BV bnd x110_v1_t0
 BV bnd x111_v1_t0
 BV bnd x112_v1_t0
 BV bnd x113_v2_t0
 BV bnd x114_v2_t0
 BV bnd x115_v2_t0
 BV bnd x116_v2_t0
 BV bnd x117_v2_t0
 BV bnd x118_v3_t0
 BV bnd x119_v3_t0
 BV bnd x120_v3_t0
 BV bnd x121_v3_t0
 BV bnd x122_v3_t0
 BV bnd x123_v4_t0
 BV bnd x124_v4_t0
 BV bnd x125_v4_t0
 BV bnd x126_v4_t0
 BV bnd x127_v4_t0
 BV bnd x128_v5_t0
 BV bnd x129_v5_t0
 BV bnd x130_v5_t0
 BV bnd x131_v5_t0
 BV bnd x132_v5_t0
 BV bnd x133_v6_t0
 BV bnd x134_v6_t0
 BV bnd x135_v6_t0
 BV bnd x136_v6_t0
 BV bnd x137_v6_t0
 BV bnd x138_v0_t1
 BV bnd x139_v0_t1
 BV bnd x140_v0_t1
 BV bnd x141_v0_t1
 BV bnd x142_v0_t1
 BV bnd x143_v1_t1
 BV bnd x144_v1_t1
 BV bnd x145_v1_t1
 BV bnd x146_v1_t1
 BV bnd x147_v1_t1
 BV bnd x148_v2_t1
 BV bnd x149_v2_t1
 BV bnd x150_v2_t1
 BV bnd x151_v2_t1
 BV bnd x152_v2_t1
 BV bnd x153_v3_t1
 BV bnd x154_v3_t1
 BV bnd x155_v3_t1
 BV bnd x156_v3_t1
 BV bnd x157_v3_t1
 BV bnd x158_v4_t1
 BV bnd x159_v4_t1
 BV bnd x160_v4_t1
 BV bnd x161_v4_t1
 BV bnd x162_v4_t1
 BV bnd x163_v5_t1
 BV bnd x164_v5_t1
 BV bnd x165_v5_t1
 BV bnd x166_v5_t1
 BV bnd x167_v5_t1
 BV bnd x168_v6_t1
 BV bnd x169_v6_t1
 BV bnd x170_v6_t1
 BV bnd x171_v6_t1
 BV bnd x172_v6_t1
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 UP bnd z_t0_4 1.0
 UP bnd z_t0_5 1.0
 UP bnd z_t0_6 1.0
 UP bnd z_t0_7 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 UP bnd z_t1_4 1.0
 UP bnd z_t1_5 1.0
 UP bnd z_t1_6 1.0
 UP bnd z_t1_7 1.0
 BV bnd tot_t1_0
ENDATA
