NAME mixed-27-weighted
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L window_x148
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
 L teammax_t3
 L teammin_t3
 E slots_t3
 E tot_t3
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
 L window_x169
 L window_x170
 L window_x171
 L window_x172
 L window_x173
 L window_x174
 L window_x175
 L window_x176
 L window_x177
 L window_x178
 L window_x179
 L window_x180
 L window_x181
 L window_x182
 L window_x183
 L window_x184
 L window_x185
 L window_x186
 L window_x187
 L window_x188
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.7585175038675598
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.752226200723071
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.7718443003750569
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.7908197020244485
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.8271700813319834
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.9625752262135256
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.8192146289523358
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.7780117721766633
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v0_t0 obj 0.763054859626245
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x9_v1_t0 obj 0.8543851748684121
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.8362494803121521
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.8497658250048995
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.8566855490496484
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.9052538735271148
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.8778037977319345
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v2_t0 obj 0.8139940287767657
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.8026433588666426
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.8121905636953332
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.9150932460728257
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.8500645841964511
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.8281795576835261
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.8072379624257295
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v3_t0 obj 0.6533683914717814
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x23_v3_t0 obj 0.648537969875087
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x24_v3_t0 obj 0.8944494052081096
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.7129503462834974
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.6645459866481207
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.657126629427406
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.6853079103711394
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.7646514384072927
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v0_t1 obj 0.9801592429797847
 x30_v0_t1 one_v0 1.0
 x30_v0_t1 teammax_t1 1.0
 x30_v0_t1 teammin_t1 -1.0
 x30_v0_t1 slots_t1 -1.0
 x30_v0_t1 window_x30 1.0
 x31_v0_t1 obj 0.9912009458309347
 x31_v0_t1 one_v0 1.0
 x31_v0_t1 teammax_t1 1.0
 x31_v0_t1 teammin_t1 -1.0
 x31_v0_t1 slots_t1 -1.0
 x31_v0_t1 window_x31 1.0
 x32_v0_t1 obj 1.0386129024741093
 x32_v0_t1 one_v0 1.0
 x32_v0_t1 teammax_t1 1.0
 x32_v0_t1 teammin_t1 -1.0
 x32_v0_t1 slots_t1 -1.0
 x32_v0_t1 window_x32 1.0
 x33_v0_t1 obj 1.0039212900897587
 x33_v0_t1 one_v0 1.0
 x33_v0_t1 teammax_t1 1.0
 x33_v0_t1 teammin_t1 -1.0
 x33_v0_t1 slots_t1 -1.0
 x33_v0_t1 window_x33 1.0
 x34_v0_t1 obj 0.9860561710682828
 x34_v0_t1 one_v0 1.0
 x34_v0_t1 teammax_t1 1.0
 x34_v0_t1 teammin_t1 -1.0
 x34_v0_t1 slots_t1 -1.0
 x34_v0_t1 window_x34 1.0
 x35_v0_t1 obj 0.9994794912857938
 x35_v0_t1 one_v0 1.0
 x35_v0_t1 teammax_t1 1.0
 x35_v0_t1 teammin_t1 -1.0
 x35_v0_t1 slots_t1 -1.0
 x35_v0_t1 window_x35 1.0
 x36_v0_t1 obj 1.0376691820052915
 x36_v0_t1 one_v0 1.0
 x36_v0_t1 teammax_t1 1.0
 x36_v0_t1 teammin_t1 -1.0
 x36_v0_t1 slots_t1 -1.0
 x36_v0_t1 window_x36 1.0
 x37_v0_t1 obj 1.168776910693107
 x37_v0_t1 one_v0 1.0
 x37_v0_t1 teammax_t1 1.0
 x37_v0_t1 teammin_t1 -1.0
 x37_v0_t1 slots_t1 -1.0
 x37_v0_t1 window_x37 1.0
 x38_v1_t1 obj 0.9373889968384346
 x38_v1_t1 one_v1 1.0
 x38_v1_t1 teammax_t1 1.0
 x38_v1_t1 teammin_t1 -1.0
 x38_v1_t1 slots_t1 -1.0
 x38_v1_t1 window_x38 1.0
 x39_v1_t1 obj 1.0470055501509947
 x39_v1_t1 one_v1 1.0
 x39_v1_t1 teammax_t1 1.0
 x39_v1_t1 teammin_t1 -1.0
 x39_v1_t1 slots_t1 -1.0
 x39_v1_t1 window_x39 1.0
 x40_v1_t1 obj 1.0027218954787949
 x40_v1_t1 one_v1 1.0
 x40_v1_t1 teammax_t1 1.0
 x40_v1_t1 teammin_t1 -1.0
 x40_v1_t1 slots_t1 -1.0
 x40_v1_t1 window_x40 1.0
 x41_v1_t1 obj 0.9438635468615668
 x41_v1_t1 one_v1 1.0
 x41_v1_t1 teammax_t1 1.0
 x41_v1_t1 teammin_t1 -1.0
 x41_v1_t1 slots_t1 -1.0
 x41_v1_t1 window_x41 1.0
 x42_v1_t1 obj 0.9485939102012725
 x42_v1_t1 one_v1 1.0
 x42_v1_t1 teammax_t1 1.0
 x42_v1_t1 teammin_t1 -1.0
 x42_v1_t1 slots_t1 -1.0
 x42_v1_t1 window_x42 1.0
 x43_v1_t1 obj 0.9895868242533219
 x43_v1_t1 one_v1 1.0
 x43_v1_t1 teammax_t1 1.0
 x43_v1_t1 teammin_t1 -1.0
 x43_v1_t1 slots_t1 -1.0
 x43_v1_t1 window_x43 1.0
 x44_v2_t1 obj 1.1015921647030593
 x44_v2_t1 one_v2 1.0
 x44_v2_t1 teammax_t1 1.0
 x44_v2_t1 teammin_t1 -1.0
 x44_v2_t1 slots_t1 -1.0
 x44_v2_t1 window_x44 1.0
 x45_v2_t1 obj 1.1278900952595485
 x45_v2_t1 one_v2 1.0
 x45_v2_t1 teammax_t1 1.0
 x45_v2_t1 teammin_t1 -1.0
 x45_v2_t1 slots_t1 -1.0
 x45_v2_t1 window_x45 1.0
 x46_v2_t1 obj 1.100589963102091
 x46_v2_t1 one_v2 1.0
 x46_v2_t1 teammax_t1 1.0
 x46_v2_t1 teammin_t1 -1.0
 x46_v2_t1 slots_t1 -1.0
 x46_v2_t1 window_x46 1.0
 x47_v2_t1 obj 1.1250754444101696
 x47_v2_t1 one_v2 1.0
 x47_v2_t1 teammax_t1 1.0
 x47_v2_t1 teammin_t1 -1.0
 x47_v2_t1 slots_t1 -1.0
 x47_v2_t1 window_x47 1.0
 x48_v2_t1 obj 1.147659903827123
 x48_v2_t1 one_v2 1.0
 x48_v2_t1 teammax_t1 1.0
 x48_v2_t1 teammin_t1 -1.0
 x48_v2_t1 slots_t1 -1.0
 x48_v2_t1 window_x48 1.0
 x49_v2_t1 obj 1.1972506909099725
 x49_v2_t1 one_v2 1.0
 x49_v2_t1 teammax_t1 1.0
 x49_v2_t1 teammin_t1 -1.0
 x49_v2_t1 slots_t1 -1.0
 x49_v2_t1 window_x49 1.0
 x50_v3_t1 obj 1.25415358881255
 x50_v3_t1 one_v3 1.0
 x50_v3_t1 teammax_t1 1.0
 x50_v3_t1 teammin_t1 -1.0
 x50_v3_t1 slots_t1 -1.0
 x50_v3_t1 window_x50 1.0
 x51_v3_t1 obj 1.282872728883305
 x51_v3_t1 one_v3 1.0
 x51_v3_t1 teammax_t1 1.0
 x51_v3_t1 teammin_t1 -1.0
 x51_v3_t1 slots_t1 -1.0
 x51_v3_t1 window_x51 1.0
 x52_v3_t1 obj 1.2986615226166993
 x52_v3_t1 one_v3 1.0
 x52_v3_t1 teammax_t1 1.0
 x52_v3_t1 teammin_t1 -1.0
 x52_v3_t1 slots_t1 -1.0
 x52_v3_t1 window_x52 1.0
 x53_v3_t1 obj 1.2680107022531764
 x53_v3_t1 one_v3 1.0
 x53_v3_t1 teammax_t1 1.0
 x53_v3_t1 teammin_t1 -1.0
 x53_v3_t1 slots_t1 -1.0
 x53_v3_t1 window_x53 1.0
 x54_v3_t1 obj 1.2542063350146042
 x54_v3_t1 one_v3 1.0
 x54_v3_t1 teammax_t1 1.0
 x54_v3_t1 teammin_t1 -1.0
 x54_v3_t1 slots_t1 -1.0
 x54_v3_t1 window_x54 1.0
 x55_v3_t1 obj 1.284468864744169
 x55_v3_t1 one_v3 1.0
 x55_v3_t1 teammax_t1 1.0
 x55_v3_t1 teammin_t1 -1.0
 x55_v3_t1 slots_t1 -1.0
 x55_v3_t1 window_x55 1.0
 x56_v3_t1 obj 1.3412902159865965
 x56_v3_t1 one_v3 1.0
 x56_v3_t1 teammax_t1 1.0
 x56_v3_t1 teammin_t1 -1.0
 x56_v3_t1 slots_t1 -1.0
 x56_v3_t1 window_x56 1.0
 x57_v3_t1 obj 1.4477020120240442
 x57_v3_t1 one_v3 1.0
 x57_v3_t1 teammax_t1 1.0
 x57_v3_t1 teammin_t1 -1.0
 x57_v3_t1 slots_t1 -1.0
 x57_v3_t1 window_x57 1.0
 x58_v0_t2 obj 0.2969265558647602
 x58_v0_t2 one_v0 1.0
 x58_v0_t2 teammax_t2 1.0
 x58_v0_t2 teammin_t2 -1.0
 x58_v0_t2 slots_t2 -1.0
 x58_v0_t2 window_x58 1.0
 x59_v0_t2 obj 0.35341655453303944
 x59_v0_t2 one_v0 1.0
 x59_v0_t2 teammax_t2 1.0
 x59_v0_t2 teammin_t2 -1.0
 x59_v0_t2 slots_t2 -1.0
 x59_v0_t2 window_x59 1.0
 x60_v0_t2 obj 0.31930405028927056
 x60_v0_t2 one_v0 1.0
 x60_v0_t2 teammax_t2 1.0
 x60_v0_t2 teammin_t2 -1.0
 x60_v0_t2 slots_t2 -1.0
 x60_v0_t2 window_x60 1.0
 x61_v0_t2 obj 0.3027127064188599
 x61_v0_t2 one_v0 1.0
 x61_v0_t2 teammax_t2 1.0
 x61_v0_t2 teammin_t2 -1.0
 x61_v0_t2 slots_t2 -1.0
 x61_v0_t2 window_x61 1.0
 x62_v0_t2 obj 0.31774640176363445
 x62_v0_t2 one_v0 1.0
 x62_v0_t2 teammax_t2 1.0
 x62_v0_t2 teammin_t2 -1.0
 x62_v0_t2 slots_t2 -1.0
 x62_v0_t2 window_x62 1.0
 x63_v0_t2 obj 0.3562689612313364
 x63_v0_t2 one_v0 1.0
 x63_v0_t2 teammax_t2 1.0
 x63_v0_t2 teammin_t2 -1.0
 x63_v0_t2 slots_t2 -1.0
 x63_v0_t2 window_x63 1.0
 x64_v0_t2 obj 0.49449998857394295
 x64_v0_t2 one_v0 1.0
 x64_v0_t2 teammax_t2 1.0
 x64_v0_t2 teammin_t2 -1.0
 x64_v0_t2 slots_t2 -1.0
 x64_v0_t2 window_x64 1.0
 x65_v1_t2 obj 0.3008395116995198
 x65_v1_t2 one_v1 1.0
 x65_v1_t2 teammax_t2 1.0
 x65_v1_t2 teammin_t2 -1.0
 x65_v1_t2 slots_t2 -1.0
 x65_v1_t2 window_x65 1.0
 x66_v1_t2 obj 0.39955434110137344
 x66_v1_t2 one_v1 1.0
 x66_v1_t2 teammax_t2 1.0
 x66_v1_t2 teammin_t2 -1.0
 x66_v1_t2 slots_t2 -1.0
 x66_v1_t2 window_x66 1.0
 x67_v1_t2 obj 0.35376135586206253
 x67_v1_t2 one_v1 1.0
 x67_v1_t2 teammax_t2 1.0
 x67_v1_t2 teammin_t2 -1.0
 x67_v1_t2 slots_t2 -1.0
 x67_v1_t2 window_x67 1.0
 x68_v1_t2 obj 0.30653154694555274
 x68_v1_t2 one_v1 1.0
 x68_v1_t2 teammax_t2 1.0
 x68_v1_t2 teammin_t2 -1.0
 x68_v1_t2 slots_t2 -1.0
 x68_v1_t2 window_x68 1.0
 x69_v1_t2 obj 0.31173872631489774
 x69_v1_t2 one_v1 1.0
 x69_v1_t2 teammax_t2 1.0
 x69_v1_t2 teammin_t2 -1.0
 x69_v1_t2 slots_t2 -1.0
 x69_v1_t2 window_x69 1.0
 x70_v1_t2 obj 0.35411421135721116
 x70_v1_t2 one_v1 1.0
 x70_v1_t2 teammax_t2 1.0
 x70_v1_t2 teammin_t2 -1.0
 x70_v1_t2 slots_t2 -1.0
 x70_v1_t2 window_x70 1.0
 x71_v2_t2 obj 0.37085522646477886
 x71_v2_t2 one_v2 1.0
 x71_v2_t2 teammax_t2 1.0
 x71_v2_t2 teammin_t2 -1.0
 x71_v2_t2 slots_t2 -1.0
 x71_v2_t2 window_x71 1.0
 x72_v2_t2 obj 0.3805560817046807
 x72_v2_t2 one_v2 1.0
 x72_v2_t2 teammax_t2 1.0
 x72_v2_t2 teammin_t2 -1.0
 x72_v2_t2 slots_t2 -1.0
 x72_v2_t2 window_x72 1.0
 x73_v2_t2 obj 0.36989122583935113
 x73_v2_t2 one_v2 1.0
 x73_v2_t2 teammax_t2 1.0
 x73_v2_t2 teammin_t2 -1.0
 x73_v2_t2 slots_t2 -1.0
 x73_v2_t2 window_x73 1.0
 x74_v2_t2 obj 0.39460741123265364
 x74_v2_t2 one_v2 1.0
 x74_v2_t2 teammax_t2 1.0
 x74_v2_t2 teammin_t2 -1.0
 x74_v2_t2 slots_t2 -1.0
 x74_v2_t2 window_x74 1.0
 x75_v2_t2 obj 0.4175049703977861
 x75_v2_t2 one_v2 1.0
 x75_v2_t2 teammax_t2 1.0
 x75_v2_t2 teammin_t2 -1.0
 x75_v2_t2 slots_t2 -1.0
 x75_v2_t2 window_x75 1.0
 x76_v2_t2 obj 0.46733507998425056
 x76_v2_t2 one_v2 1.0
 x76_v2_t2 teammax_t2 1.0
 x76_v2_t2 teammin_t2 -1.0
 x76_v2_t2 slots_t2 -1.0
 x76_v2_t2 window_x76 1.0
 x77_v3_t2 obj 0.5208327947383308
 x77_v3_t2 one_v3 1.0
 x77_v3_t2 teammax_t2 1.0
 x77_v3_t2 teammin_t2 -1.0
 x77_v3_t2 slots_t2 -1.0
 x77_v3_t2 window_x77 1.0
 x78_v3_t2 obj 0.5630784437088471
 x78_v3_t2 one_v3 1.0
 x78_v3_t2 teammax_t2 1.0
 x78_v3_t2 teammin_t2 -1.0
 x78_v3_t2 slots_t2 -1.0
 x78_v3_t2 window_x78 1.0
 x79_v3_t2 obj 0.5347743314391082
 x79_v3_t2 one_v3 1.0
 x79_v3_t2 teammax_t2 1.0
 x79_v3_t2 teammin_t2 -1.0
 x79_v3_t2 slots_t2 -1.0
 x79_v3_t2 window_x79 1.0
 x80_v3_t2 obj 0.5213135525325381
 x80_v3_t2 one_v3 1.0
 x80_v3_t2 teammax_t2 1.0
 x80_v3_t2 teammin_t2 -1.0
 x80_v3_t2 slots_t2 -1.0
 x80_v3_t2 window_x80 1.0
 x81_v3_t2 obj 0.5494503696585727
 x81_v3_t2 one_v3 1.0
 x81_v3_t2 teammax_t2 1.0
 x81_v3_t2 teammin_t2 -1.0
 x81_v3_t2 slots_t2 -1.0
 x81_v3_t2 window_x81 1.0
 x82_v3_t2 obj 0.599441642423082
 x82_v3_t2 one_v3 1.0
 x82_v3_t2 teammax_t2 1.0
 x82_v3_t2 teammin_t2 -1.0
 x82_v3_t2 slots_t2 -1.0
 x82_v3_t2 window_x82 1.0
 x83_v0_t3 obj 0.563018988533637
 x83_v0_t3 one_v0 1.0
 x83_v0_t3 teammax_t3 1.0
 x83_v0_t3 teammin_t3 -1.0
 x83_v0_t3 slots_t3 -1.0
 x83_v0_t3 window_x83 1.0
 x84_v0_t3 obj 0.5755654554193687
 x84_v0_t3 one_v0 1.0
 x84_v0_t3 teammax_t3 1.0
 x84_v0_t3 teammin_t3 -1.0
 x84_v0_t3 slots_t3 -1.0
 x84_v0_t3 window_x84 1.0
 x85_v0_t3 obj 0.5938959858045245
 x85_v0_t3 one_v0 1.0
 x85_v0_t3 teammax_t3 1.0
 x85_v0_t3 teammin_t3 -1.0
 x85_v0_t3 slots_t3 -1.0
 x85_v0_t3 window_x85 1.0
 x86_v0_t3 obj 0.629470333982554
 x86_v0_t3 one_v0 1.0
 x86_v0_t3 teammax_t3 1.0
 x86_v0_t3 teammin_t3 -1.0
 x86_v0_t3 slots_t3 -1.0
 x86_v0_t3 window_x86 1.0
 x87_v0_t3 obj 0.7737394303970396
 x87_v0_t3 one_v0 1.0
 x87_v0_t3 teammax_t3 1.0
 x87_v0_t3 teammin_t3 -1.0
 x87_v0_t3 slots_t3 -1.0
 x87_v0_t3 window_x87 1.0
 x88_v0_t3 obj 0.6260994407338294
 x88_v0_t3 one_v0 1.0
 x88_v0_t3 teammax_t3 1.0
 x88_v0_t3 teammin_t3 -1.0
 x88_v0_t3 slots_t3 -1.0
 x88_v0_t3 window_x88 1.0
 x89_v0_t3 obj 0.5841196051555319
 x89_v0_t3 one_v0 1.0
 x89_v0_t3 teammax_t3 1.0
 x89_v0_t3 teammin_t3 -1.0
 x89_v0_t3 slots_t3 -1.0
 x89_v0_t3 window_x89 1.0
 x90_v0_t3 obj 0.5680066965572382
 x90_v0_t3 one_v0 1.0
 x90_v0_t3 teammax_t3 1.0
 x90_v0_t3 teammin_t3 -1.0
 x90_v0_t3 slots_t3 -1.0
 x90_v0_t3 window_x90 1.0
 x91_v1_t3 obj 0.6668555566649659
 x91_v1_t3 one_v1 1.0
 x91_v1_t3 teammax_t3 1.0
 x91_v1_t3 teammin_t3 -1.0
 x91_v1_t3 slots_t3 -1.0
 x91_v1_t3 window_x91 1.0
 x92_v1_t3 obj 0.6569483037038544
 x92_v1_t3 one_v1 1.0
 x92_v1_t3 teammax_t3 1.0
 x92_v1_t3 teammin_t3 -1.0
 x92_v1_t3 slots_t3 -1.0
 x92_v1_t3 window_x92 1.0
 x93_v1_t3 obj 0.6619924559480701
 x93_v1_t3 one_v1 1.0
 x93_v1_t3 teammax_t3 1.0
 x93_v1_t3 teammin_t3 -1.0
 x93_v1_t3 slots_t3 -1.0
 x93_v1_t3 window_x93 1.0
 x94_v1_t3 obj 0.6699557558383418
 x94_v1_t3 one_v1 1.0
 x94_v1_t3 teammax_t3 1.0
 x94_v1_t3 teammin_t3 -1.0
 x94_v1_t3 slots_t3 -1.0
 x94_v1_t3 window_x94 1.0
 x95_v1_t3 obj 0.7179412739654171
 x95_v1_t3 one_v1 1.0
 x95_v1_t3 teammax_t3 1.0
 x95_v1_t3 teammin_t3 -1.0
 x95_v1_t3 slots_t3 -1.0
 x95_v1_t3 window_x95 1.0
 x96_v1_t3 obj 0.6900328688981959
 x96_v1_t3 one_v1 1.0
 x96_v1_t3 teammax_t3 1.0
 x96_v1_t3 teammin_t3 -1.0
 x96_v1_t3 slots_t3 -1.0
 x96_v1_t3 window_x96 1.0
 x97_v2_t3 obj 0.6097880853978865
 x97_v2_t3 one_v2 1.0
 x97_v2_t3 teammax_t3 1.0
 x97_v2_t3 teammin_t3 -1.0
 x97_v2_t3 slots_t3 -1.0
 x97_v2_t3 window_x97 1.0
 x98_v2_t3 obj 0.600479729253376
 x98_v2_t3 one_v2 1.0
 x98_v2_t3 teammax_t3 1.0
 x98_v2_t3 teammin_t3 -1.0
 x98_v2_t3 slots_t3 -1.0
 x98_v2_t3 window_x98 1.0
 x99_v2_t3 obj 0.6078939903614765
 x99_v2_t3 one_v2 1.0
 x99_v2_t3 teammax_t3 1.0
 x99_v2_t3 teammin_t3 -1.0
 x99_v2_t3 slots_t3 -1.0
 x99_v2_t3 window_x99 1.0
 x100_v2_t3 obj 0.7092751323456757
 x100_v2_t3 one_v2 1.0
 x100_v2_t3 teammax_t3 1.0
 x100_v2_t3 teammin_t3 -1.0
 x100_v2_t3 slots_t3 -1.0
 x100_v2_t3 window_x100 1.0
 x101_v2_t3 obj 0.6466101714955655
 x101_v2_t3 one_v2 1.0
 x101_v2_t3 teammax_t3 1.0
 x101_v2_t3 teammin_t3 -1.0
 x101_v2_t3 slots_t3 -1.0
 x101_v2_t3 window_x101 1.0
 x102_v2_t3 obj 0.6229895393967052
 x102_v2_t3 one_v2 1.0
 x102_v2_t3 teammax_t3 1.0
 x102_v2_t3 teammin_t3 -1.0
 x102_v2_t3 slots_t3 -1.0
 x102_v2_t3 window_x102 1.0
 x103_v3_t3 obj 0.4443439495677951
 x103_v3_t3 one_v3 1.0
 x103_v3_t3 teammax_t3 1.0
 x103_v3_t3 teammin_t3 -1.0
 x103_v3_t3 slots_t3 -1.0
 x103_v3_t3 window_x103 1.0
 x104_v3_t3 obj 0.7297457656174232
 x104_v3_t3 one_v3 1.0
 x104_v3_t3 teammax_t3 1.0
 x104_v3_t3 teammin_t3 -1.0
 x104_v3_t3 slots_t3 -1.0
 x104_v3_t3 window_x104 1.0
 x105_v3_t3 obj 0.5133851237582483
 x105_v3_t3 one_v3 1.0
 x105_v3_t3 teammax_t3 1.0
 x105_v3_t3 teammin_t3 -1.0
 x105_v3_t3 slots_t3 -1.0
 x105_v3_t3 window_x105 1.0
 x106_v3_t3 obj 0.4596845522369308
 x106_v3_t3 one_v3 1.0
 x106_v3_t3 teammax_t3 1.0
 x106_v3_t3 teammin_t3 -1.0
 x106_v3_t3 slots_t3 -1.0
 x106_v3_t3 window_x106 1.0
 x107_v3_t3 obj 0.47091419726824135
 x107_v3_t3 one_v3 1.0
 x107_v3_t3 teammax_t3 1.0
 x107_v3_t3 teammin_t3 -1.0
 x107_v3_t3 slots_t3 -1.0
 x107_v3_t3 window_x107 1.0
 x108_v3_t3 obj 0.5439112271966895
 x108_v3_t3 one_v3 1.0
 x108_v3_t3 teammax_t3 1.0
 x108_v3_t3 teammin_t3 -1.0
 x108_v3_t3 slots_t3 -1.0
 x108_v3_t3 window_x108 1.0
 x109_v0_t0 obj 0.8098802653835581
 x109_v0_t0 one_v0 1.0
 x109_v0_t0 teammax_t0 1.0
 x109_v0_t0 teammin_t0 -1.0
 x109_v0_t0 slots_t0 -1.0
 x109_v0_t0 window_x109 1.0
 x110_v0_t0 obj 0.8334075999650162
 x110_v0_t0 one_v0 1.0
 x110_v0_t0 teammax_t0 1.0
 x110_v0_t0 teammin_t0 -1.0
 x110_v0_t0 slots_t0 -1.0
 x110_v0_t0 window_x110 1.0
 x111_v0_t0 obj 0.8602321914209826
 x111_v0_t0 one_v0 1.0
 x111_v0_t0 teammax_t0 1.0
 x111_v0_t0 teammin_t0 -1.0
 x111_v0_t0 slots_t0 -1.0
 x111_v0_t0 window_x111 1.0
 x112_v0_t0 obj 0.8611795385358059
 x112_v0_t0 one_v0 1.0
 x112_v0_t0 teammax_t0 1.0
 x112_v0_t0 teammin_t0 -1.0
 x112_v0_t0 slots_t0 -1.0
 x112_v0_t0 window_x112 1.0
 x113_v0_t0 obj 0.8980844495015334
 x113_v0_t0 one_v0 1.0
 x113_v0_t0 teammax_t0 1.0
 x113_v0_t0 teammin_t0 -1.0
 x113_v0_t0 slots_t0 -1.0
 x113_v0_t0 window_x113 1.0
 x114_v1_t0 obj 0.8959778385713416
 x114_v1_t0 one_v1 1.0
 x114_v1_t0 teammax_t0 1.0
 x114_v1_t0 teammin_t0 -1.0
 x114_v1_t0 slots_t0 -1.0
 x114_v1_t0 window_x114 1.0
 x115_v1_t0 obj 0.9076659341423579
 x115_v1_t0 one_v1 1.0
 x115_v1_t0 teammax_t0 1.0
 x115_v1_t0 teammin_t0 -1.0
 x115_v1_t0 slots_t0 -1.0
 x115_v1_t0 window_x115 1.0
 x116_v1_t0 obj 0.9183644380028
 x116_v1_t0 one_v1 1.0
 x116_v1_t0 teammax_t0 1.0
 x116_v1_t0 teammin_t0 -1.0
 x116_v1_t0 slots_t0 -1.0
 x116_v1_t0 window_x116 1.0
 x117_v1_t0 obj 0.9300525335738163
 x117_v1_t0 one_v1 1.0
 x117_v1_t0 teammax_t0 1.0
 x117_v1_t0 teammin_t0 -1.0
 x117_v1_t0 slots_t0 -1.0
 x117_v1_t0 window_x117 1.0
 x118_v1_t0 obj 0.9403241473763575
 x118_v1_t0 one_v1 1.0
 x118_v1_t0 teammax_t0 1.0
 x118_v1_t0 teammin_t0 -1.0
 x118_v1_t0 slots_t0 -1.0
 x118_v1_t0 window_x118 1.0
 x119_v2_t0 obj 0.8608929426963493
 x119_v2_t0 one_v2 1.0
 x119_v2_t0 teammax_t0 1.0
 x119_v2_t0 teammin_t0 -1.0
 x119_v2_t0 slots_t0 -1.0
 x119_v2_t0 window_x119 1.0
 x120_v2_t0 obj 0.860900073053718
 x120_v2_t0 one_v2 1.0
 x120_v2_t0 teammax_t0 1.0
 x120_v2_t0 teammin_t0 -1.0
 x120_v2_t0 slots_t0 -1.0
 x120_v2_t0 window_x120 1.0
 x121_v2_t0 obj 0.8855393099754886
 x121_v2_t0 one_v2 1.0
 x121_v2_t0 teammax_t0 1.0
 x121_v2_t0 teammin_t0 -1.0
 x121_v2_t0 slots_t0 -1.0
 x121_v2_t0 window_x121 1.0
 x122_v2_t0 obj 0.8855464403328572
 x122_v2_t0 one_v2 1.0
 x122_v2_t0 teammax_t0 1.0
 x122_v2_t0 teammin_t0 -1.0
 x122_v2_t0 slots_t0 -1.0
 x122_v2_t0 window_x122 1.0
 x123_v2_t0 obj 0.8488141538240168
 x123_v2_t0 one_v2 1.0
 x123_v2_t0 teammax_t0 1.0
 x123_v2_t0 teammin_t0 -1.0
 x123_v2_t0 slots_t0 -1.0
 x123_v2_t0 window_x123 1.0
 x124_v3_t0 obj 0.7049052138789148
 x124_v3_t0 one_v3 1.0
 x124_v3_t0 teammax_t0 1.0
 x124_v3_t0 teammin_t0 -1.0
 x124_v3_t0 slots_t0 -1.0
 x124_v3_t0 window_x124 1.0
 x125_v3_t0 obj 0.729617750048004
 x125_v3_t0 one_v3 1.0
 x125_v3_t0 teammax_t0 1.0
 x125_v3_t0 teammin_t0 -1.0
 x125_v3_t0 slots_t0 -1.0
 x125_v3_t0 window_x125 1.0
 x126_v3_t0 obj 0.7572254186363476
 x126_v3_t0 one_v3 1.0
 x126_v3_t0 teammax_t0 1.0
 x126_v3_t0 teammin_t0 -1.0
 x126_v3_t0 slots_t0 -1.0
 x126_v3_t0 window_x126 1.0
 x127_v3_t0 obj 0.757247080299328
 x127_v3_t0 one_v3 1.0
 x127_v3_t0 teammax_t0 1.0
 x127_v3_t0 teammin_t0 -1.0
 x127_v3_t0 slots_t0 -1.0
 x127_v3_t0 window_x127 1.0
 x128_v3_t0 obj 0.8009223904376404
 x128_v3_t0 one_v3 1.0
 x128_v3_t0 teammax_t0 1.0
 x128_v3_t0 teammin_t0 -1.0
 x128_v3_t0 slots_t0 -1.0
 x128_v3_t0 window_x128 1.0
 x129_v0_t1 obj 1.588563717031051
 x129_v0_t1 one_v0 1.0
 x129_v0_t1 teammax_t1 1.0
 x129_v0_t1 teammin_t1 -1.0
 x129_v0_t1 slots_t1 -1.0
 x129_v0_t1 window_x129 1.0
 x130_v0_t1 obj 1.6091731864655805
 x130_v0_t1 one_v0 1.0
 x130_v0_t1 teammax_t1 1.0
 x130_v0_t1 teammin_t1 -1.0
 x130_v0_t1 slots_t1 -1.0
 x130_v0_t1 window_x130 1.0
 x131_v0_t1 obj 1.5789984355223947
 x131_v0_t1 one_v0 1.0
 x131_v0_t1 teammax_t1 1.0
 x131_v0_t1 teammin_t1 -1.0
 x131_v0_t1 slots_t1 -1.0
 x131_v0_t1 window_x131 1.0
 x132_v0_t1 obj 1.5996079049569243
 x132_v0_t1 one_v0 1.0
 x132_v0_t1 teammax_t1 1.0
 x132_v0_t1 teammin_t1 -1.0
 x132_v0_t1 slots_t1 -1.0
 x132_v0_t1 window_x132 1.0
 x133_v0_t1 obj 1.664300052916476
 x133_v0_t1 one_v0 1.0
 x133_v0_t1 teammax_t1 1.0
 x133_v0_t1 teammin_t1 -1.0
 x133_v0_t1 slots_t1 -1.0
 x133_v0_t1 window_x133 1.0
 x134_v1_t1 obj 1.5537198876997949
 x134_v1_t1 one_v1 1.0
 x134_v1_t1 teammax_t1 1.0
 x134_v1_t1 teammin_t1 -1.0
 x134_v1_t1 slots_t1 -1.0
 x134_v1_t1 window_x134 1.0
 x135_v1_t1 obj 1.5659506852326914
 x135_v1_t1 one_v1 1.0
 x135_v1_t1 teammax_t1 1.0
 x135_v1_t1 teammin_t1 -1.0
 x135_v1_t1 slots_t1 -1.0
 x135_v1_t1 window_x135 1.0
 x136_v1_t1 obj 1.565407983270811
 x136_v1_t1 one_v1 1.0
 x136_v1_t1 teammax_t1 1.0
 x136_v1_t1 teammin_t1 -1.0
 x136_v1_t1 slots_t1 -1.0
 x136_v1_t1 window_x136 1.0
 x137_v1_t1 obj 1.5776387808037078
 x137_v1_t1 one_v1 1.0
 x137_v1_t1 teammax_t1 1.0
 x137_v1_t1 teammin_t1 -1.0
 x137_v1_t1 slots_t1 -1.0
 x137_v1_t1 window_x137 1.0
 x138_v1_t1 obj 1.564435759812873
 x138_v1_t1 one_v1 1.0
 x138_v1_t1 teammax_t1 1.0
 x138_v1_t1 teammin_t1 -1.0
 x138_v1_t1 slots_t1 -1.0
 x138_v1_t1 window_x138 1.0
 x139_v2_t1 obj 1.7582168902751234
 x139_v2_t1 one_v2 1.0
 x139_v2_t1 teammax_t1 1.0
 x139_v2_t1 teammin_t1 -1.0
 x139_v2_t1 slots_t1 -1.0
 x139_v2_t1 window_x139 1.0
 x140_v2_t1 obj 1.758224020632492
 x140_v2_t1 one_v2 1.0
 x140_v2_t1 teammax_t1 1.0
 x140_v2_t1 teammin_t1 -1.0
 x140_v2_t1 slots_t1 -1.0
 x140_v2_t1 window_x140 1.0
 x141_v2_t1 obj 1.7870456276274265
 x141_v2_t1 one_v2 1.0
 x141_v2_t1 teammax_t1 1.0
 x141_v2_t1 teammin_t1 -1.0
 x141_v2_t1 slots_t1 -1.0
 x141_v2_t1 window_x141 1.0
 x142_v2_t1 obj 1.7870527579847948
 x142_v2_t1 one_v2 1.0
 x142_v2_t1 teammax_t1 1.0
 x142_v2_t1 teammin_t1 -1.0
 x142_v2_t1 slots_t1 -1.0
 x142_v2_t1 window_x142 1.0
 x143_v2_t1 obj 1.725048439115819
 x143_v2_t1 one_v2 1.0
 x143_v2_t1 teammax_t1 1.0
 x143_v2_t1 teammin_t1 -1.0
 x143_v2_t1 slots_t1 -1.0
 x143_v2_t1 window_x143 1.0
 x144_v3_t1 obj 1.578607420728145
 x144_v3_t1 one_v3 1.0
 x144_v3_t1 teammax_t1 1.0
 x144_v3_t1 teammin_t1 -1.0
 x144_v3_t1 slots_t1 -1.0
 x144_v3_t1 window_x144 1.0
 x145_v3_t1 obj 1.6079221669660202
 x145_v3_t1 one_v3 1.0
 x145_v3_t1 teammax_t1 1.0
 x145_v3_t1 teammin_t1 -1.0
 x145_v3_t1 slots_t1 -1.0
 x145_v3_t1 window_x145 1.0
 x146_v3_t1 obj 1.7054170058177953
 x146_v3_t1 one_v3 1.0
 x146_v3_t1 teammax_t1 1.0
 x146_v3_t1 teammin_t1 -1.0
 x146_v3_t1 slots_t1 -1.0
 x146_v3_t1 window_x146 1.0
 x147_v3_t1 obj 1.7347317520556707
 x147_v3_t1 one_v3 1.0
 x147_v3_t1 teammax_t1 1.0
 x147_v3_t1 teammin_t1 -1.0
 x147_v3_t1 slots_t1 -1.0
 x147_v3_t1 window_x147 1.0
 x148_v3_t1 obj 1.6747800009810105
 x148_v3_t1 one_v3 1.0
 x148_v3_t1 teammax_t1 1.0
 x148_v3_t1 teammin_t1 -1.0
 x148_v3_t1 slots_t1 -1.0
 x148_v3_t1 window_x148 1.0
 x149_v0_t2 obj 0.3224659136002024
 x149_v0_t2 one_v0 1.0
 x149_v0_t2 teammax_t2 1.0
 x149_v0_t2 teammin_t2 -1.0
 x149_v0_t2 slots_t2 -1.0
 x149_v0_t2 window_x149 1.0
 x150_v0_t2 obj 0.4068332874846856
 x150_v0_t2 one_v0 1.0
 x150_v0_t2 teammax_t2 1.0
 x150_v0_t2 teammin_t2 -1.0
 x150_v0_t2 slots_t2 -1.0
 x150_v0_t2 window_x150 1.0
 x151_v0_t2 obj 0.5283353162916463
 x151_v0_t2 one_v0 1.0
 x151_v0_t2 teammax_t2 1.0
 x151_v0_t2 teammin_t2 -1.0
 x151_v0_t2 slots_t2 -1.0
 x151_v0_t2 window_x151 1.0
 x152_v0_t2 obj 0.582573806580212
 x152_v0_t2 one_v0 1.0
 x152_v0_t2 teammax_t2 1.0
 x152_v0_t2 teammin_t2 -1.0
 x152_v0_t2 slots_t2 -1.0
 x152_v0_t2 window_x152 1.0
 x153_v0_t2 obj 0.7233131763304256
 x153_v0_t2 one_v0 1.0
 x153_v0_t2 teammax_t2 1.0
 x153_v0_t2 teammin_t2 -1.0
 x153_v0_t2 slots_t2 -1.0
 x153_v0_t2 window_x153 1.0
 x154_v1_t2 obj 0.31184599337087426
 x154_v1_t2 one_v1 1.0
 x154_v1_t2 teammax_t2 1.0
 x154_v1_t2 teammin_t2 -1.0
 x154_v1_t2 slots_t2 -1.0
 x154_v1_t2 window_x154 1.0
 x155_v1_t2 obj 0.4605819808998301
 x155_v1_t2 one_v1 1.0
 x155_v1_t2 teammax_t2 1.0
 x155_v1_t2 teammin_t2 -1.0
 x155_v1_t2 slots_t2 -1.0
 x155_v1_t2 window_x155 1.0
 x156_v1_t2 obj 0.5592218076234688
 x156_v1_t2 one_v1 1.0
 x156_v1_t2 teammax_t2 1.0
 x156_v1_t2 teammin_t2 -1.0
 x156_v1_t2 slots_t2 -1.0
 x156_v1_t2 window_x156 1.0
 x157_v1_t2 obj 0.5918800208574684
 x157_v1_t2 one_v1 1.0
 x157_v1_t2 teammax_t2 1.0
 x157_v1_t2 teammin_t2 -1.0
 x157_v1_t2 slots_t2 -1.0
 x157_v1_t2 window_x157 1.0
 x158_v1_t2 obj 0.810597723653052
 x158_v1_t2 one_v1 1.0
 x158_v1_t2 teammax_t2 1.0
 x158_v1_t2 teammin_t2 -1.0
 x158_v1_t2 slots_t2 -1.0
 x158_v1_t2 window_x158 1.0
 x159_v2_t2 obj 0.3695566928131454
 x159_v2_t2 one_v2 1.0
 x159_v2_t2 teammax_t2 1.0
 x159_v2_t2 teammin_t2 -1.0
 x159_v2_t2 slots_t2 -1.0
 x159_v2_t2 window_x159 1.0
 x160_v2_t2 obj 0.48097753541334576
 x160_v2_t2 one_v2 1.0
 x160_v2_t2 teammax_t2 1.0
 x160_v2_t2 teammin_t2 -1.0
 x160_v2_t2 slots_t2 -1.0
 x160_v2_t2 window_x160 1.0
 x161_v2_t2 obj 0.5024911934405304
 x161_v2_t2 one_v2 1.0
 x161_v2_t2 teammax_t2 1.0
 x161_v2_t2 teammin_t2 -1.0
 x161_v2_t2 slots_t2 -1.0
 x161_v2_t2 window_x161 1.0
 x162_v2_t2 obj 0.46962284761898
 x162_v2_t2 one_v2 1.0
 x162_v2_t2 teammax_t2 1.0
 x162_v2_t2 teammin_t2 -1.0
 x162_v2_t2 slots_t2 -1.0
 x162_v2_t2 window_x162 1.0
 x163_v2_t2 obj 0.7688028436543264
 x163_v2_t2 one_v2 1.0
 x163_v2_t2 teammax_t2 1.0
 x163_v2_t2 teammin_t2 -1.0
 x163_v2_t2 slots_t2 -1.0
 x163_v2_t2 window_x163 1.0
 x164_v3_t2 obj 0.6592283843445313
 x164_v3_t2 one_v3 1.0
 x164_v3_t2 teammax_t2 1.0
 x164_v3_t2 teammin_t2 -1.0
 x164_v3_t2 slots_t2 -1.0
 x164_v3_t2 window_x164 1.0
 x165_v3_t2 obj 0.8080050127037728
 x165_v3_t2 one_v3 1.0
 x165_v3_t2 teammax_t2 1.0
 x165_v3_t2 teammin_t2 -1.0
 x165_v3_t2 slots_t2 -1.0
 x165_v3_t2 window_x165 1.0
 x166_v3_t2 obj 0.7132774620869741
 x166_v3_t2 one_v3 1.0
 x166_v3_t2 teammax_t2 1.0
 x166_v3_t2 teammin_t2 -1.0
 x166_v3_t2 slots_t2 -1.0
 x166_v3_t2 window_x166 1.0
 x167_v3_t2 obj 0.8624330069831968
 x167_v3_t2 one_v3 1.0
 x167_v3_t2 teammax_t2 1.0
 x167_v3_t2 teammin_t2 -1.0
 x167_v3_t2 slots_t2 -1.0
 x167_v3_t2 window_x167 1.0
 x168_v3_t2 obj 1.0662770205431589
 x168_v3_t2 one_v3 1.0
 x168_v3_t2 teammax_t2 1.0
 x168_v3_t2 teammin_t2 -1.0
 x168_v3_t2 slots_t2 -1.0
 x168_v3_t2 window_x168 1.0
 x169_v0_t3 obj 0.5630590910274271
 x169_v0_t3 one_v0 1.0
 x169_v0_t3 teammax_t3 1.0
 x169_v0_t3 teammin_t3 -1.0
 x169_v0_t3 slots_t3 -1.0
 x169_v0_t3 window_x169 1.0
 x170_v0_t3 obj 0.5701842991755902
 x170_v0_t3 one_v0 1.0
 x170_v0_t3 teammax_t3 1.0
 x170_v0_t3 teammin_t3 -1.0
 x170_v0_t3 slots_t3 -1.0
 x170_v0_t3 window_x170 1.0
 x171_v0_t3 obj 0.5764724373862294
 x171_v0_t3 one_v0 1.0
 x171_v0_t3 teammax_t3 1.0
 x171_v0_t3 teammin_t3 -1.0
 x171_v0_t3 slots_t3 -1.0
 x171_v0_t3 window_x171 1.0
 x172_v0_t3 obj 0.6259441501590887
 x172_v0_t3 one_v0 1.0
 x172_v0_t3 teammax_t3 1.0
 x172_v0_t3 teammin_t3 -1.0
 x172_v0_t3 slots_t3 -1.0
 x172_v0_t3 window_x172 1.0
 x173_v0_t3 obj 0.6459206350610153
 x173_v0_t3 one_v0 1.0
 x173_v0_t3 teammax_t3 1.0
 x173_v0_t3 teammin_t3 -1.0
 x173_v0_t3 slots_t3 -1.0
 x173_v0_t3 window_x173 1.0
 x174_v1_t3 obj 0.6529622326413141
 x174_v1_t3 one_v1 1.0
 x174_v1_t3 teammax_t3 1.0
 x174_v1_t3 teammin_t3 -1.0
 x174_v1_t3 slots_t3 -1.0
 x174_v1_t3 window_x174 1.0
 x175_v1_t3 obj 0.6636487080521407
 x175_v1_t3 one_v1 1.0
 x175_v1_t3 teammax_t3 1.0
 x175_v1_t3 teammin_t3 -1.0
 x175_v1_t3 slots_t3 -1.0
 x175_v1_t3 window_x175 1.0
 x176_v1_t3 obj 0.6696897734897166
 x176_v1_t3 one_v1 1.0
 x176_v1_t3 teammax_t3 1.0
 x176_v1_t3 teammin_t3 -1.0
 x176_v1_t3 slots_t3 -1.0
 x176_v1_t3 window_x176 1.0
 x177_v1_t3 obj 0.675336803623157
 x177_v1_t3 one_v1 1.0
 x177_v1_t3 teammax_t3 1.0
 x177_v1_t3 teammin_t3 -1.0
 x177_v1_t3 slots_t3 -1.0
 x177_v1_t3 window_x177 1.0
 x178_v1_t3 obj 0.681377869060733
 x178_v1_t3 one_v1 1.0
 x178_v1_t3 teammax_t3 1.0
 x178_v1_t3 teammin_t3 -1.0
 x178_v1_t3 slots_t3 -1.0
 x178_v1_t3 window_x178 1.0
 x179_v2_t3 obj 0.6033249784796724
 x179_v2_t3 one_v2 1.0
 x179_v2_t3 teammax_t3 1.0
 x179_v2_t3 teammin_t3 -1.0
 x179_v2_t3 slots_t3 -1.0
 x179_v2_t3 window_x179 1.0
 x180_v2_t3 obj 0.6139702946296027
 x180_v2_t3 one_v2 1.0
 x180_v2_t3 teammax_t3 1.0
 x180_v2_t3 teammin_t3 -1.0
 x180_v2_t3 slots_t3 -1.0
 x180_v2_t3 window_x180 1.0
 x181_v2_t3 obj 0.6139774249869714
 x181_v2_t3 one_v2 1.0
 x181_v2_t3 teammax_t3 1.0
 x181_v2_t3 teammin_t3 -1.0
 x181_v2_t3 slots_t3 -1.0
 x181_v2_t3 window_x181 1.0
 x182_v2_t3 obj 0.6205008050611422
 x182_v2_t3 one_v2 1.0
 x182_v2_t3 teammax_t3 1.0
 x182_v2_t3 teammin_t3 -1.0
 x182_v2_t3 slots_t3 -1.0
 x182_v2_t3 window_x182 1.0
 x183_v2_t3 obj 0.6205079354185109
 x183_v2_t3 one_v2 1.0
 x183_v2_t3 teammax_t3 1.0
 x183_v2_t3 teammin_t3 -1.0
 x183_v2_t3 slots_t3 -1.0
 x183_v2_t3 window_x183 1.0
 x184_v3_t3 obj 0.4734507820167224
 x184_v3_t3 one_v3 1.0
 x184_v3_t3 teammax_t3 1.0
 x184_v3_t3 teammin_t3 -1.0
 x184_v3_t3 slots_t3 -1.0
 x184_v3_t3 window_x184 1.0
 x185_v3_t3 obj 0.4575552489718231
 x185_v3_t3 one_v3 1.0
 x185_v3_t3 teammax_t3 1.0
 x185_v3_t3 teammin_t3 -1.0
 x185_v3_t3 slots_t3 -1.0
 x185_v3_t3 window_x185 1.0
 x186_v3_t3 obj 0.4641000909781637
 x186_v3_t3 one_v3 1.0
 x186_v3_t3 teammax_t3 1.0
 x186_v3_t3 teammin_t3 -1.0
 x186_v3_t3 slots_t3 -1.0
 x186_v3_t3 window_x186 1.0
 x187_v3_t3 obj 0.5138753862677754
 x187_v3_t3 one_v3 1.0
 x187_v3_t3 teammax_t3 1.0
 x187_v3_t3 teammin_t3 -1.0
 x187_v3_t3 slots_t3 -1.0
 x187_v3_t3 window_x187 1.0
 x188_v3_t3 obj 0.5537278292246886
 x188_v3_t3 one_v3 1.0
 x188_v3_t3 teammax_t3 1.0
 x188_v3_t3 teammin_t3 -1.0
 x188_v3_t3 slots_t3 -1.0
 x188_v3_t3 window_x188 1.0
 y0 obj -2.5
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
 y3 obj -2.5
 y3 teammax_t3 -4.0
 y3 teammin_t3 1.0
 y3 tot_t3 -1.0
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
 tot_t1_0 window_x148 -1.0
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
 tot_t2_0 window_x58 -1.0
 tot_t2_0 window_x59 -1.0
 tot_t2_0 window_x60 -1.0
 tot_t2_0 window_x61 -1.0
 tot_t2_0 window_x62 -1.0
 tot_t2_0 window_x63 -1.0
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
 tot_t2_0 window_x165 -1.0
 tot_t2_0 window_x166 -1.0
 tot_t2_0 window_x167 -1.0
 tot_t2_0 window_x168 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t3_1 obj -1.0
 z_t3_1 slots_t3 1.0
 z_t3_2 obj -0.5
 z_t3_2 slots_t3 1.0
 z_t3_3 obj -0.3333333333333333
 z_t3_3 slots_t3 1.0
 z_t3_4 obj -0.25
 z_t3_4 slots_t3 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t3_0 obj 0.0
 tot_t3_0 tot_t3 1.0
 tot_t3_0 window_x83 -1.0
 tot_t3_0 window_x84 -1.0
 tot_t3_0 window_x85 -1.0
 tot_t3_0 window_x86 -1.0
 tot_t3_0 window_x87 -1.0
 tot_t3_0 window_x88 -1.0
 tot_t3_0 window_x89 -1.0
 tot_t3_0 window_x90 -1.0
 tot_t3_0 window_x91 -1.0
 tot_t3_0 window_x92 -1.0
 tot_t3_0 window_x93 -1.0
 tot_t3_0 window_x94 -1.0
 tot_t3_0 window_x95 -1.0
 tot_t3_0 window_x96 -1.0
 tot_t3_0 window_x97 -1.0
 tot_t3_0 window_x98 -1.0
 tot_t3_0 window_x99 -1.0
 tot_t3_0 window_x100 -1.0
 tot_t3_0 window_x101 -1.0
 tot_t3_0 window_x102 -1.0
 tot_t3_0 window_x103 -1.0
 tot_t3_0 window_x104 -1.0
 tot_t3_0 window_x105 -1.0
 tot_t3_0 window_x106 -1.0
 tot_t3_0 window_x107 -1.0
 tot_t3_0 window_x108 -1.0
 tot_t3_0 window_x169 -1.0
 tot_t3_0 window_x170 -1.0
 tot_t3_0 window_x171 -1.0
 tot_t3_0 window_x172 -1.0
 tot_t3_0 window_x173 -1.0
 tot_t3_0 window_x174 -1.0
 tot_t3_0 window_x175 -1.0
 tot_t3_0 window_x176 -1.0
 tot_t3_0 window_x177 -1.0
 tot_t3_0 window_x178 -1.0
 tot_t3_0 window_x179 -1.0
 tot_t3_0 window_x180 -1.0
 tot_t3_0 window_x181 -1.0
 tot_t3_0 window_x182 -1.0
 tot_t3_0 window_x183 -1.0
 tot_t3_0 window_x184 -1.0
 tot_t3_0 window_x185 -1.0
 tot_t3_0 window_x186 -1.0
 tot_t3_0 window_x187 -1.0
 tot_t3_0 window_x188 -1.0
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
 BV bnd x8_v0_t0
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
 BV bnd x30_v0_t1
 BV bnd x31_v0_t1
 BV bnd x32_v0_t1
 BV bnd x33_v0_t1
 BV bnd x34_v0_t1
 BV bnd x35_v0_t1
 BV bnd x36_v0_t1
 BV bnd x37_v0_t1
 BV bnd x38_v1_t1
 BV bnd x39_v1_t1
 BV bnd x40_v1_t1
 BV bnd x41_v1_t1
 BV bnd x42_v1_t1
 BV bnd x43_v1_t1
 BV bnd x44_v2_t1
 BV bnd x45_v2_t1
 BV bnd x46_v2_t1
 BV bnd x47_v2_t1
 BV bnd x48_v2_t1
 BV bnd x49_v2_t1
 BV bnd x50_v3_t1
 BV bnd x51_v3_t1
 BV bnd x52_v3_t1
 BV bnd x53_v3_t1
 BV bnd x54_v3_t1
 BV bnd x55_v3_t1
 BV bnd x56_v3_t1
 BV bnd x57_v3_t1
 BV bnd x58_v0_t2
 BV bnd x59_v0_t2
 BV bnd x60_v0_t2
 BV bnd x61_v0_t2
 BV bnd x62_v0_t2
 BV bnd x63_v0_t2
 BV bnd x64_v0_t2
 BV bnd x65_v1_t2
 BV bnd x66_v1_t2
 BV bnd x67_v1_t2
 BV bnd x68_v1_t2
 BV bnd x69_v1_t2
 BV bnd x70_v1_t2
 BV bnd x71_v2_t2
 BV bnd x72_v2_t2
 BV bnd x73_v2_t2
 BV bnd x74_v2_t2
 BV bnd x75_v2_t2
 BV bnd x76_v2_t2
 BV bnd x77_v3_t2
 BV bnd x78_v3_t2
 BV bnd x79_v3_t2
 BV bnd x80_v3_t2
 BV bnd x81_v3_t2
 BV bnd x82_v3_t2
 BV bnd x83_v0_t3
 BV bnd x84_v0_t3
 BV bnd x85_v0_t3
 BV bnd x86_v0_t3
 BV bnd x87_v0_t3
 BV bnd x88_v0_t3
 BV bnd x89_v0_t3
 BV bnd x90_v0_t3
 BV bnd x91_v1_t3
 BV bnd x92_v1_t3
 BV bnd x93_v1_t3
 BV bnd x94_v1_t3
 BV bnd x95_v1_t3
 BV bnd x96_v1_t3
 BV bnd x97_v2_t3
 BV bnd x98_v2_t3
 BV bnd x99_v2_t3
 BV bnd x100_v2_t3
 BV bnd x101_v2_t3
 BV bnd x102_v2_t3
 BV bnd x103_v3_t3
 BV bnd x104_v3_t3
 BV bnd x105_v3_t3
 BV bnd x106_v3_t3
 BV bnd x107_v3_t3
 BV bnd x108_v3_t3
 BV bnd x109_v0_t0
 BV bnd x110_v0_t0
 BV bnd x111_v0_t0
 BV bnd x112_v0_t0
 BV bnd x113_v0_t0
 BV bnd x114_v1_t0
 BV bnd x115_v1_t0
 BV bnd x116_v1_t0
 BV bnd x117_v1_t0
 BV bnd x118_v1_t0
 BV bnd x119_v2_t0
 BV bnd x120_v2_t0
 BV bnd x121_v2_t0
 BV bnd x122_v2_t0
 BV bnd x123_v2_t0
 BV bnd x124_v3_t0
 BV bnd x125_v3_t0
 BV bnd x126_v3_t0
 BV bnd x127_v3_t0
 BV bnd x128_v3_t0
 BV bnd x129_v0_t1
 BV bnd x130_v0_t1
 BV bnd x131_v0_t1
 BV bnd x132_v0_t1
 BV bnd x133_v0_t1
 BV bnd x134_v1_t1
 BV bnd x135_v1_t1
 BV bnd x136_v1_t1
 BV bnd x137_v1_t1
 BV bnd x138_v1_t1
 BV bnd x139_v2_t1
 BV bnd x140_v2_t1
 BV bnd x141_v2_t1
 BV bnd x142_v2_t1
 BV bnd x143_v2_t1
 BV bnd x144_v3_t1
 BV bnd x145_v3_t1
 BV bnd x146_v3_t1
 BV bnd x147_v3_t1
 BV bnd x148_v3_t1
 BV bnd x149_v0_t2
 BV bnd x150_v0_t2
 BV bnd x151_v0_t2
 BV bnd x152_v0_t2
 BV bnd x153_v0_t2
 BV bnd x154_v1_t2
 BV bnd x155_v1_t2
 BV bnd x156_v1_t2
 BV bnd x157_v1_t2
 BV bnd x158_v1_t2
 BV bnd x159_v2_t2
 BV bnd x160_v2_t2
 BV bnd x161_v2_t2
 BV bnd x162_v2_t2
 BV bnd x163_v2_t2
 BV bnd x164_v3_t2
 BV bnd x165_v3_t2
 BV bnd x166_v3_t2
 BV bnd x167_v3_t2
 BV bnd x168_v3_t2
 BV bnd x169_v0_t3
 BV bnd x170_v0_t3
 BV bnd x171_v0_t3
 BV bnd x172_v0_t3
 BV bnd x173_v0_t3
 BV bnd x174_v1_t3
 BV bnd x175_v1_t3
 BV bnd x176_v1_t3
 BV bnd x177_v1_t3
 BV bnd x178_v1_t3
 BV bnd x179_v2_t3
 BV bnd x180_v2_t3
 BV bnd x181_v2_t3
 BV bnd x182_v2_t3
 BV bnd x183_v2_t3
 BV bnd x184_v3_t3
 BV bnd x185_v3_t3
 BV bnd x186_v3_t3
 BV bnd x187_v3_t3
 BV bnd x188_v3_t3
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 LO bnd y2 1.0
 UP bnd y2 1.0
 LO bnd y3 1.0
 UP bnd y3 1.0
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
 UP bnd z_t3_1 1.0
 UP bnd z_t3_2 1.0
 UP bnd z_t3_3 1.0
 UP bnd z_t3_4 1.0
 BV bnd tot_t3_0
ENDATA
