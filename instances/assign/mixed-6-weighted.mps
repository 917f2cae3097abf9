NAME mixed-6-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.0935456705785187
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.1138329770859128
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.1720162295939964
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.1291421803824542
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.1084285264167302
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 1.1002076850282156
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 1.151475388409703
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v1_t0 obj 0.9861935284055647
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.9297416891828503
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.8874031433551139
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 1.14954016608538
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 1.106211731640003
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 1.0193381014373004
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 0.9934612316856704
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 0.9965916602164561
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v1_t0 obj 1.0129422966528194
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x16_v1_t0 obj 1.0464591245510675
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x17_v1_t0 obj 1.1131962958312436
 x17_v1_t0 one_v1 1.0
 x17_v1_t0 teammax_t0 1.0
 x17_v1_t0 teammin_t0 -1.0
 x17_v1_t0 slots_t0 -1.0
 x17_v1_t0 window_x17 1.0
 x18_v2_t0 obj 0.8808146625485922
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.8866845237238541
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.8842872856651183
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.8972924699843043
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 0.9250801776216928
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v0_t1 obj 0.45038043029747454
 x23_v0_t1 one_v0 1.0
 x23_v0_t1 teammax_t1 1.0
 x23_v0_t1 teammin_t1 -1.0
 x23_v0_t1 slots_t1 -1.0
 x23_v0_t1 window_x23 1.0
 x24_v0_t1 obj 0.4422141288337966
 x24_v0_t1 one_v0 1.0
 x24_v0_t1 teammax_t1 1.0
 x24_v0_t1 teammin_t1 -1.0
 x24_v0_t1 slots_t1 -1.0
 x24_v0_t1 window_x24 1.0
 x25_v0_t1 obj 0.4974352220863888
 x25_v0_t1 one_v0 1.0
 x25_v0_t1 teammax_t1 1.0
 x25_v0_t1 teammin_t1 -1.0
 x25_v0_t1 slots_t1 -1.0
 x25_v0_t1 window_x25 1.0
 x26_v0_t1 obj 0.46913987867013013
 x26_v0_t1 one_v0 1.0
 x26_v0_t1 teammax_t1 1.0
 x26_v0_t1 teammin_t1 -1.0
 x26_v0_t1 slots_t1 -1.0
 x26_v0_t1 window_x26 1.0
 x27_v0_t1 obj 0.4560969554697144
 x27_v0_t1 one_v0 1.0
 x27_v0_t1 teammax_t1 1.0
 x27_v0_t1 teammin_t1 -1.0
 x27_v0_t1 slots_t1 -1.0
 x27_v0_t1 window_x27 1.0
 x28_v0_t1 obj 0.4683910228637207
 x28_v0_t1 one_v0 1.0
 x28_v0_t1 teammax_t1 1.0
 x28_v0_t1 teammin_t1 -1.0
 x28_v0_t1 slots_t1 -1.0
 x28_v0_t1 window_x28 1.0
 x29_v0_t1 obj 0.5388348324043188
 x29_v0_t1 one_v0 1.0
 x29_v0_t1 teammax_t1 1.0
 x29_v0_t1 teammin_t1 -1.0
 x29_v0_t1 slots_t1 -1.0
 x29_v0_t1 window_x29 1.0
 x30_v1_t1 obj 0.26965208776870386
 x30_v1_t1 one_v1 1.0
 x30_v1_t1 teammax_t1 1.0
 x30_v1_t1 teammin_t1 -1.0
 x30_v1_t1 slots_t1 -1.0
 x30_v1_t1 window_x30 1.0
 x31_v1_t1 obj 0.30637103694462575
 x31_v1_t1 one_v1 1.0
 x31_v1_t1 teammax_t1 1.0
 x31_v1_t1 teammin_t1 -1.0
 x31_v1_t1 slots_t1 -1.0
 x31_v1_t1 window_x31 1.0
 x32_v1_t1 obj 0.27507026199170137
 x32_v1_t1 one_v1 1.0
 x32_v1_t1 teammax_t1 1.0
 x32_v1_t1 teammin_t1 -1.0
 x32_v1_t1 slots_t1 -1.0
 x32_v1_t1 window_x32 1.0
 x33_v1_t1 obj 0.2910191620189118
 x33_v1_t1 one_v1 1.0
 x33_v1_t1 teammax_t1 1.0
 x33_v1_t1 teammin_t1 -1.0
 x33_v1_t1 slots_t1 -1.0
 x33_v1_t1 window_x33 1.0
 x34_v1_t1 obj 0.413027134215491
 x34_v1_t1 one_v1 1.0
 x34_v1_t1 teammax_t1 1.0
 x34_v1_t1 teammin_t1 -1.0
 x34_v1_t1 slots_t1 -1.0
 x34_v1_t1 window_x34 1.0
 x35_v1_t1 obj 1.2540640520518884
 x35_v1_t1 one_v1 1.0
 x35_v1_t1 teammax_t1 1.0
 x35_v1_t1 teammin_t1 -1.0
 x35_v1_t1 slots_t1 -1.0
 x35_v1_t1 window_x35 1.0
 x36_v1_t1 obj 0.5548124792026734
 x36_v1_t1 one_v1 1.0
 x36_v1_t1 teammax_t1 1.0
 x36_v1_t1 teammin_t1 -1.0
 x36_v1_t1 slots_t1 -1.0
 x36_v1_t1 window_x36 1.0
 x37_v1_t1 obj 0.5017629926861604
 x37_v1_t1 one_v1 1.0
 x37_v1_t1 teammax_t1 1.0
 x37_v1_t1 teammin_t1 -1.0
 x37_v1_t1 slots_t1 -1.0
 x37_v1_t1 window_x37 1.0
 x38_v2_t1 obj 0.1408863734963336
 x38_v2_t1 one_v2 1.0
 x38_v2_t1 teammax_t1 1.0
 x38_v2_t1 teammin_t1 -1.0
 x38_v2_t1 slots_t1 -1.0
 x38_v2_t1 window_x38 1.0
 x39_v2_t1 obj 0.14447531708882422
 x39_v2_t1 one_v2 1.0
 x39_v2_t1 teammax_t1 1.0
 x39_v2_t1 teammin_t1 -1.0
 x39_v2_t1 slots_t1 -1.0
 x39_v2_t1 window_x39 1.0
 x40_v2_t1 obj 0.15665586674985743
 x40_v2_t1 one_v2 1.0
 x40_v2_t1 teammax_t1 1.0
 x40_v2_t1 teammin_t1 -1.0
 x40_v2_t1 slots_t1 -1.0
 x40_v2_t1 window_x40 1.0
 x41_v2_t1 obj 0.18414718973083238
 x41_v2_t1 one_v2 1.0
 x41_v2_t1 teammax_t1 1.0
 x41_v2_t1 teammin_t1 -1.0
 x41_v2_t1 slots_t1 -1.0
 x41_v2_t1 window_x41 1.0
 x42_v0_t2 obj 0.4697391575223206
 x42_v0_t2 one_v0 1.0
 x42_v0_t2 teammax_t2 1.0
 x42_v0_t2 teammin_t2 -1.0
 x42_v0_t2 slots_t2 -1.0
 x42_v0_t2 window_x42 1.0
 x43_v0_t2 obj 0.468683350940533
 x43_v0_t2 one_v0 1.0
 x43_v0_t2 teammax_t2 1.0
 x43_v0_t2 teammin_t2 -1.0
 x43_v0_t2 slots_t2 -1.0
 x43_v0_t2 window_x43 1.0
 x44_v0_t2 obj 0.5484284543838641
 x44_v0_t2 one_v0 1.0
 x44_v0_t2 teammax_t2 1.0
 x44_v0_t2 teammin_t2 -1.0
 x44_v0_t2 slots_t2 -1.0
 x44_v0_t2 window_x44 1.0
 x45_v0_t2 obj 0.504786916961017
 x45_v0_t2 one_v0 1.0
 x45_v0_t2 teammax_t2 1.0
 x45_v0_t2 teammin_t2 -1.0
 x45_v0_t2 slots_t2 -1.0
 x45_v0_t2 window_x45 1.0
 x46_v0_t2 obj 0.4842475210442686
 x46_v0_t2 one_v0 1.0
 x46_v0_t2 teammax_t2 1.0
 x46_v0_t2 teammin_t2 -1.0
 x46_v0_t2 slots_t2 -1.0
 x46_v0_t2 window_x46 1.0
 x47_v0_t2 obj 0.47768366146596175
 x47_v0_t2 one_v0 1.0
 x47_v0_t2 teammax_t2 1.0
 x47_v0_t2 teammin_t2 -1.0
 x47_v0_t2 slots_t2 -1.0
 x47_v0_t2 window_x47 1.0
 x48_v0_t2 obj 0.5287377864734498
 x48_v0_t2 one_v0 1.0
 x48_v0_t2 teammax_t2 1.0
 x48_v0_t2 teammin_t2 -1.0
 x48_v0_t2 slots_t2 -1.0
 x48_v0_t2 window_x48 1.0
 x49_v1_t2 obj 0.3361272330080959
 x49_v1_t2 one_v1 1.0
 x49_v1_t2 teammax_t2 1.0
 x49_v1_t2 teammin_t2 -1.0
 x49_v1_t2 slots_t2 -1.0
 x49_v1_t2 window_x49 1.0
 x50_v1_t2 obj 0.34712929309434326
 x50_v1_t2 one_v1 1.0
 x50_v1_t2 teammax_t2 1.0
 x50_v1_t2 teammin_t2 -1.0
 x50_v1_t2 slots_t2 -1.0
 x50_v1_t2 window_x50 1.0
 x51_v1_t2 obj 0.49829609801372376
 x51_v1_t2 one_v1 1.0
 x51_v1_t2 teammax_t2 1.0
 x51_v1_t2 teammin_t2 -1.0
 x51_v1_t2 slots_t2 -1.0
 x51_v1_t2 window_x51 1.0
 x52_v1_t2 obj 0.5893846928398434
 x52_v1_t2 one_v1 1.0
 x52_v1_t2 teammax_t2 1.0
 x52_v1_t2 teammin_t2 -1.0
 x52_v1_t2 slots_t2 -1.0
 x52_v1_t2 window_x52 1.0
 x53_v1_t2 obj 0.3919867286045275
 x53_v1_t2 one_v1 1.0
 x53_v1_t2 teammax_t2 1.0
 x53_v1_t2 teammin_t2 -1.0
 x53_v1_t2 slots_t2 -1.0
 x53_v1_t2 window_x53 1.0
 x54_v1_t2 obj 0.35344654754813015
 x54_v1_t2 one_v1 1.0
 x54_v1_t2 teammax_t2 1.0
 x54_v1_t2 teammin_t2 -1.0
 x54_v1_t2 slots_t2 -1.0
 x54_v1_t2 window_x54 1.0
 x55_v1_t2 obj 0.34746359153383166
 x55_v1_t2 one_v1 1.0
 x55_v1_t2 teammax_t2 1.0
 x55_v1_t2 teammin_t2 -1.0
 x55_v1_t2 slots_t2 -1.0
 x55_v1_t2 window_x55 1.0
 x56_v1_t2 obj 0.3634784142702216
 x56_v1_t2 one_v1 1.0
 x56_v1_t2 teammax_t2 1.0
 x56_v1_t2 teammin_t2 -1.0
 x56_v1_t2 slots_t2 -1.0
 x56_v1_t2 window_x56 1.0
 x57_v1_t2 obj 0.3923283094025204
 x57_v1_t2 one_v1 1.0
 x57_v1_t2 teammax_t2 1.0
 x57_v1_t2 teammin_t2 -1.0
 x57_v1_t2 slots_t2 -1.0
 x57_v1_t2 window_x57 1.0
 x58_v1_t2 obj 0.4416326469420695
 x58_v1_t2 one_v1 1.0
 x58_v1_t2 teammax_t2 1.0
 x58_v1_t2 teammin_t2 -1.0
 x58_v1_t2 slots_t2 -1.0
 x58_v1_t2 window_x58 1.0
 x59_v2_t2 obj 0.5396534955613913
 x59_v2_t2 one_v2 1.0
 x59_v2_t2 teammax_t2 1.0
 x59_v2_t2 teammin_t2 -1.0
 x59_v2_t2 slots_t2 -1.0
 x59_v2_t2 window_x59 1.0
 x60_v2_t2 obj 0.5287954368563378
 x60_v2_t2 one_v2 1.0
 x60_v2_t2 teammax_t2 1.0
 x60_v2_t2 teammin_t2 -1.0
 x60_v2_t2 slots_t2 -1.0
 x60_v2_t2 window_x60 1.0
 x61_v2_t2 obj 0.5433991215014701
 x61_v2_t2 one_v2 1.0
 x61_v2_t2 teammax_t2 1.0
 x61_v2_t2 teammin_t2 -1.0
 x61_v2_t2 slots_t2 -1.0
 x61_v2_t2 window_x61 1.0
 x62_v2_t2 obj 0.5562254580152464
 x62_v2_t2 one_v2 1.0
 x62_v2_t2 teammax_t2 1.0
 x62_v2_t2 teammin_t2 -1.0
 x62_v2_t2 slots_t2 -1.0
 x62_v2_t2 window_x62 1.0
 x63_v2_t2 obj 0.5885737549885486
 x63_v2_t2 one_v2 1.0
 x63_v2_t2 teammax_t2 1.0
 x63_v2_t2 teammin_t2 -1.0
 x63_v2_t2 slots_t2 -1.0
 x63_v2_t2 window_x63 1.0
 x64_v2_t2 obj 0.6764556395867706
 x64_v2_t2 one_v2 1.0
 x64_v2_t2 teammax_t2 1.0
 x64_v2_t2 teammin_t2 -1.0
 x64_v2_t2 slots_t2 -1.0
 x64_v2_t2 window_x64 1.0
 x65_v2_t2 obj 0.679620010246097
 x65_v2_t2 one_v2 1.0
 x65_v2_t2 teammax_t2 1.0
 x65_v2_t2 teammin_t2 -1.0
 x65_v2_t2 slots_t2 -1.0
 x65_v2_t2 window_x65 1.0
 x66_v0_t0 obj 1.0919008585121883
 x66_v0_t0 one_v0 1.0
 x66_v0_t0 teammax_t0 1.0
 x66_v0_t0 teammin_t0 -1.0
 x66_v0_t0 slots_t0 -1.0
 x66_v0_t0 window_x66 1.0
 x67_v0_t0 obj 1.099458026234239
 x67_v0_t0 one_v0 1.0
 x67_v0_t0 teammax_t0 1.0
 x67_v0_t0 teammin_t0 -1.0
 x67_v0_t0 slots_t0 -1.0
 x67_v0_t0 window_x67 1.0
 x68_v0_t0 obj 1.1018378506624844
 x68_v0_t0 one_v0 1.0
 x68_v0_t0 teammax_t0 1.0
 x68_v0_t0 teammin_t0 -1.0
 x68_v0_t0 slots_t0 -1.0
 x68_v0_t0 window_x68 1.0
 x69_v0_t0 obj 1.1055485873339572
 x69_v0_t0 one_v0 1.0
 x69_v0_t0 teammax_t0 1.0
 x69_v0_t0 teammin_t0 -1.0
 x69_v0_t0 slots_t0 -1.0
 x69_v0_t0 window_x69 1.0
 x70_v0_t0 obj 1.1030956428391234
 x70_v0_t0 one_v0 1.0
 x70_v0_t0 teammax_t0 1.0
 x70_v0_t0 teammin_t0 -1.0
 x70_v0_t0 slots_t0 -1.0
 x70_v0_t0 window_x70 1.0
 x71_v1_t0 obj 0.9621350265504511
 x71_v1_t0 one_v1 1.0
 x71_v1_t0 teammax_t0 1.0
 x71_v1_t0 teammin_t0 -1.0
 x71_v1_t0 slots_t0 -1.0
 x71_v1_t0 window_x71 1.0
 x72_v1_t0 obj 0.9704096237282221
 x72_v1_t0 one_v1 1.0
 x72_v1_t0 teammax_t0 1.0
 x72_v1_t0 teammin_t0 -1.0
 x72_v1_t0 slots_t0 -1.0
 x72_v1_t0 window_x72 1.0
 x73_v1_t0 obj 0.9727814763558622
 x73_v1_t0 one_v1 1.0
 x73_v1_t0 teammax_t0 1.0
 x73_v1_t0 teammin_t0 -1.0
 x73_v1_t0 slots_t0 -1.0
 x73_v1_t0 window_x73 1.0
 x74_v1_t0 obj 0.9767105292028799
 x74_v1_t0 one_v1 1.0
 x74_v1_t0 teammax_t0 1.0
 x74_v1_t0 teammin_t0 -1.0
 x74_v1_t0 slots_t0 -1.0
 x74_v1_t0 window_x74 1.0
 x75_v1_t0 obj 0.9721236980261029
 x75_v1_t0 one_v1 1.0
 x75_v1_t0 teammax_t0 1.0
 x75_v1_t0 teammin_t0 -1.0
 x75_v1_t0 slots_t0 -1.0
 x75_v1_t0 window_x75 1.0
 x76_v2_t0 obj 0.9876361446341457
 x76_v2_t0 one_v2 1.0
 x76_v2_t0 teammax_t0 1.0
 x76_v2_t0 teammin_t0 -1.0
 x76_v2_t0 slots_t0 -1.0
 x76_v2_t0 window_x76 1.0
 x77_v2_t0 obj 0.9952966156905234
 x77_v2_t0 one_v2 1.0
 x77_v2_t0 teammax_t0 1.0
 x77_v2_t0 teammin_t0 -1.0
 x77_v2_t0 slots_t0 -1.0
 x77_v2_t0 window_x77 1.0
 x78_v2_t0 obj 0.9976752922517883
 x78_v2_t0 one_v2 1.0
 x78_v2_t0 teammax_t0 1.0
 x78_v2_t0 teammin_t0 -1.0
 x78_v2_t0 slots_t0 -1.0
 x78_v2_t0 window_x78 1.0
 x79_v2_t0 obj 0.995219584058955
 x79_v2_t0 one_v2 1.0
 x79_v2_t0 teammax_t0 1.0
 x79_v2_t0 teammin_t0 -1.0
 x79_v2_t0 slots_t0 -1.0
 x79_v2_t0 window_x79 1.0
 x80_v2_t0 obj 0.9986572596502952
 x80_v2_t0 one_v2 1.0
 x80_v2_t0 teammax_t0 1.0
 x80_v2_t0 teammin_t0 -1.0
 x80_v2_t0 slots_t0 -1.0
 x80_v2_t0 window_x80 1.0
 x81_v0_t1 obj 0.46908504849960203
 x81_v0_t1 one_v0 1.0
 x81_v0_t1 teammax_t1 1.0
 x81_v0_t1 teammin_t1 -1.0
 x81_v0_t1 slots_t1 -1.0
 x81_v0_t1 window_x81 1.0
 x82_v0_t1 obj 0.48240683294603565
 x82_v0_t1 one_v0 1.0
 x82_v0_t1 teammax_t1 1.0
 x82_v0_t1 teammin_t1 -1.0
 x82_v0_t1 slots_t1 -1.0
 x82_v0_t1 window_x82 1.0
 x83_v0_t1 obj 0.5719168522268607
 x83_v0_t1 one_v0 1.0
 x83_v0_t1 teammax_t1 1.0
 x83_v0_t1 teammin_t1 -1.0
 x83_v0_t1 slots_t1 -1.0
 x83_v0_t1 window_x83 1.0
 x84_v0_t1 obj 0.6637027439907386
 x84_v0_t1 one_v0 1.0
 x84_v0_t1 teammax_t1 1.0
 x84_v0_t1 teammin_t1 -1.0
 x84_v0_t1 slots_t1 -1.0
 x84_v0_t1 window_x84 1.0
 x85_v0_t1 obj 0.6637027439907386
 x85_v0_t1 one_v0 1.0
 x85_v0_t1 teammax_t1 1.0
 x85_v0_t1 teammin_t1 -1.0
 x85_v0_t1 slots_t1 -1.0
 x85_v0_t1 window_x85 1.0
 x86_v1_t1 obj 0.2894672642034477
 x86_v1_t1 one_v1 1.0
 x86_v1_t1 teammax_t1 1.0
 x86_v1_t1 teammin_t1 -1.0
 x86_v1_t1 slots_t1 -1.0
 x86_v1_t1 window_x86 1.0
 x87_v1_t1 obj 0.2969542302823143
 x87_v1_t1 one_v1 1.0
 x87_v1_t1 teammax_t1 1.0
 x87_v1_t1 teammin_t1 -1.0
 x87_v1_t1 slots_t1 -1.0
 x87_v1_t1 window_x87 1.0
 x88_v1_t1 obj 0.3109829391657969
 x88_v1_t1 one_v1 1.0
 x88_v1_t1 teammax_t1 1.0
 x88_v1_t1 teammin_t1 -1.0
 x88_v1_t1 slots_t1 -1.0
 x88_v1_t1 window_x88 1.0
 x89_v1_t1 obj 0.37785422008098474
 x89_v1_t1 one_v1 1.0
 x89_v1_t1 teammax_t1 1.0
 x89_v1_t1 teammin_t1 -1.0
 x89_v1_t1 slots_t1 -1.0
 x89_v1_t1 window_x89 1.0
 x90_v1_t1 obj 0.4982821362030729
 x90_v1_t1 one_v1 1.0
 x90_v1_t1 teammax_t1 1.0
 x90_v1_t1 teammin_t1 -1.0
 x90_v1_t1 slots_t1 -1.0
 x90_v1_t1 window_x90 1.0
 x91_v2_t1 obj 0.14691388674588374
 x91_v2_t1 one_v2 1.0
 x91_v2_t1 teammax_t1 1.0
 x91_v2_t1 teammin_t1 -1.0
 x91_v2_t1 slots_t1 -1.0
 x91_v2_t1 window_x91 1.0
 x92_v2_t1 obj 0.23570865909784716
 x92_v2_t1 one_v2 1.0
 x92_v2_t1 teammax_t1 1.0
 x92_v2_t1 teammin_t1 -1.0
 x92_v2_t1 slots_t1 -1.0
 x92_v2_t1 window_x92 1.0
 x93_v2_t1 obj 0.2466381784480095
 x93_v2_t1 one_v2 1.0
 x93_v2_t1 teammax_t1 1.0
 x93_v2_t1 teammin_t1 -1.0
 x93_v2_t1 slots_t1 -1.0
 x93_v2_t1 window_x93 1.0
 x94_v2_t1 obj 0.2500272520657852
 x94_v2_t1 one_v2 1.0
 x94_v2_t1 teammax_t1 1.0
 x94_v2_t1 teammin_t1 -1.0
 x94_v2_t1 slots_t1 -1.0
 x94_v2_t1 window_x94 1.0
 x95_v2_t1 obj 0.2466381784480095
 x95_v2_t1 one_v2 1.0
 x95_v2_t1 teammax_t1 1.0
 x95_v2_t1 teammin_t1 -1.0
 x95_v2_t1 slots_t1 -1.0
 x95_v2_t1 window_x95 1.0
 x96_v0_t2 obj 0.4859662275853189
 x96_v0_t2 one_v0 1.0
 x96_v0_t2 teammax_t2 1.0
 x96_v0_t2 teammin_t2 -1.0
 x96_v0_t2 slots_t2 -1.0
 x96_v0_t2 window_x96 1.0
 x97_v0_t2 obj 0.5520689891484748
 x97_v0_t2 one_v0 1.0
 x97_v0_t2 teammax_t2 1.0
 x97_v0_t2 teammin_t2 -1.0
 x97_v0_t2 slots_t2 -1.0
 x97_v0_t2 window_x97 1.0
 x98_v0_t2 obj 0.6415790084292998
 x98_v0_t2 one_v0 1.0
 x98_v0_t2 teammax_t2 1.0
 x98_v0_t2 teammin_t2 -1.0
 x98_v0_t2 slots_t2 -1.0
 x98_v0_t2 window_x98 1.0
 x99_v0_t2 obj 0.6367977383675255
 x99_v0_t2 one_v0 1.0
 x99_v0_t2 teammax_t2 1.0
 x99_v0_t2 teammin_t2 -1.0
 x99_v0_t2 slots_t2 -1.0
 x99_v0_t2 window_x99 1.0
 x100_v0_t2 obj 0.6467784233832926
 x100_v0_t2 one_v0 1.0
 x100_v0_t2 teammax_t2 1.0
 x100_v0_t2 teammin_t2 -1.0
 x100_v0_t2 slots_t2 -1.0
 x100_v0_t2 window_x100 1.0
 x101_v1_t2 obj 0.4393953485775915
 x101_v1_t2 one_v1 1.0
 x101_v1_t2 teammax_t2 1.0
 x101_v1_t2 teammin_t2 -1.0
 x101_v1_t2 slots_t2 -1.0
 x101_v1_t2 window_x101 1.0
 x102_v1_t2 obj 0.4843387983610899
 x102_v1_t2 one_v1 1.0
 x102_v1_t2 teammax_t2 1.0
 x102_v1_t2 teammin_t2 -1.0
 x102_v1_t2 slots_t2 -1.0
 x102_v1_t2 window_x102 1.0
 x103_v1_t2 obj 0.524959196765322
 x103_v1_t2 one_v1 1.0
 x103_v1_t2 teammax_t2 1.0
 x103_v1_t2 teammin_t2 -1.0
 x103_v1_t2 slots_t2 -1.0
 x103_v1_t2 window_x103 1.0
 x104_v1_t2 obj 0.7462702777709931
 x104_v1_t2 one_v1 1.0
 x104_v1_t2 teammax_t2 1.0
 x104_v1_t2 teammin_t2 -1.0
 x104_v1_t2 slots_t2 -1.0
 x104_v1_t2 window_x104 1.0
 x105_v1_t2 obj 0.524959196765322
 x105_v1_t2 one_v1 1.0
 x105_v1_t2 teammax_t2 1.0
 x105_v1_t2 teammin_t2 -1.0
 x105_v1_t2 slots_t2 -1.0
 x105_v1_t2 window_x105 1.0
 x106_v2_t2 obj 0.7176609711165174
 x106_v2_t2 one_v2 1.0
 x106_v2_t2 teammax_t2 1.0
 x106_v2_t2 teammin_t2 -1.0
 x106_v2_t2 slots_t2 -1.0
 x106_v2_t2 window_x106 1.0
 x107_v2_t2 obj 0.7531303059934832
 x107_v2_t2 one_v2 1.0
 x107_v2_t2 teammax_t2 1.0
 x107_v2_t2 teammin_t2 -1.0
 x107_v2_t2 slots_t2 -1.0
 x107_v2_t2 window_x107 1.0
 x108_v2_t2 obj 0.7674488989614212
 x108_v2_t2 one_v2 1.0
 x108_v2_t2 teammax_t2 1.0
 x108_v2_t2 teammin_t2 -1.0
 x108_v2_t2 slots_t2 -1.0
 x108_v2_t2 window_x108 1.0
 x109_v2_t2 obj 0.7884331084028586
 x109_v2_t2 one_v2 1.0
 x109_v2_t2 teammax_t2 1.0
 x109_v2_t2 teammin_t2 -1.0
 x109_v2_t2 slots_t2 -1.0
 x109_v2_t2 window_x109 1.0
 x110_v2_t2 obj 0.8094395747940927
 x110_v2_t2 one_v2 1.0
 x110_v2_t2 teammax_t2 1.0
 x110_v2_t2 teammin_t2 -1.0
 x110_v2_t2 slots_t2 -1.0
 x110_v2_t2 window_x110 1.0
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
