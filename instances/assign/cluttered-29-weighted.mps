NAME cluttered-29-weighted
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
 L teammax_t2
 L teammin_t2
 E slots_t2
 E tot_t2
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.7812281653193658
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.7977423231116261
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.8279008684538143
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.8275280978026535
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 0.8271450605650108
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 1.916045862494565
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v1_t0 obj 0.6837185910077451
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v1_t0 obj 0.6598036170419617
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 0.7061018763239225
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 0.6893068663137909
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 0.6968907330205014
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 0.7342766536208637
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 0.8207227304447048
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v2_t0 obj 0.6607363635294454
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x14_v2_t0 obj 0.6474273906197049
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v2_t0 obj 0.6599336867493548
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.6605755255147285
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.6586047578611184
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.6600707738365899
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v0_t1 obj 1.3099631956930944
 x19_v0_t1 one_v0 1.0
 x19_v0_t1 teammax_t1 1.0
 x19_v0_t1 teammin_t1 -1.0
 x19_v0_t1 slots_t1 -1.0
 x19_v0_t1 window_x19 1.0
 x20_v0_t1 obj 1.3377971914324254
 x20_v0_t1 one_v0 1.0
 x20_v0_t1 teammax_t1 1.0
 x20_v0_t1 teammin_t1 -1.0
 x20_v0_t1 slots_t1 -1.0
 x20_v0_t1 window_x20 1.0
 x21_v0_t1 obj 0.8410614780627697
 x21_v0_t1 one_v0 1.0
 x21_v0_t1 teammax_t1 1.0
 x21_v0_t1 teammin_t1 -1.0
 x21_v0_t1 slots_t1 -1.0
 x21_v0_t1 window_x21 1.0
 x22_v0_t1 obj 1.3352498920327256
 x22_v0_t1 one_v0 1.0
 x22_v0_t1 teammax_t1 1.0
 x22_v0_t1 teammin_t1 -1.0
 x22_v0_t1 slots_t1 -1.0
 x22_v0_t1 window_x22 1.0
 x23_v0_t1 obj 1.3905947251587842
 x23_v0_t1 one_v0 1.0
 x23_v0_t1 teammax_t1 1.0
 x23_v0_t1 teammin_t1 -1.0
 x23_v0_t1 slots_t1 -1.0
 x23_v0_t1 window_x23 1.0
 x24_v1_t1 obj 0.7160219660176541
 x24_v1_t1 one_v1 1.0
 x24_v1_t1 teammax_t1 1.0
 x24_v1_t1 teammin_t1 -1.0
 x24_v1_t1 slots_t1 -1.0
 x24_v1_t1 window_x24 1.0
 x25_v1_t1 obj 0.6760245884395999
 x25_v1_t1 one_v1 1.0
 x25_v1_t1 teammax_t1 1.0
 x25_v1_t1 teammin_t1 -1.0
 x25_v1_t1 slots_t1 -1.0
 x25_v1_t1 window_x25 1.0
 x26_v1_t1 obj 0.7187361127395602
 x26_v1_t1 one_v1 1.0
 x26_v1_t1 teammax_t1 1.0
 x26_v1_t1 teammin_t1 -1.0
 x26_v1_t1 slots_t1 -1.0
 x26_v1_t1 window_x26 1.0
 x27_v1_t1 obj 0.7018078622962884
 x27_v1_t1 one_v1 1.0
 x27_v1_t1 teammax_t1 1.0
 x27_v1_t1 teammin_t1 -1.0
 x27_v1_t1 slots_t1 -1.0
 x27_v1_t1 window_x27 1.0
 x28_v1_t1 obj 0.7092531121575922
 x28_v1_t1 one_v1 1.0
 x28_v1_t1 teammax_t1 1.0
 x28_v1_t1 teammin_t1 -1.0
 x28_v1_t1 slots_t1 -1.0
 x28_v1_t1 window_x28 1.0
 x29_v1_t1 obj 0.7468873017303166
 x29_v1_t1 one_v1 1.0
 x29_v1_t1 teammax_t1 1.0
 x29_v1_t1 teammin_t1 -1.0
 x29_v1_t1 slots_t1 -1.0
 x29_v1_t1 window_x29 1.0
 x30_v1_t1 obj 0.8358605198481814
 x30_v1_t1 one_v1 1.0
 x30_v1_t1 teammax_t1 1.0
 x30_v1_t1 teammin_t1 -1.0
 x30_v1_t1 slots_t1 -1.0
 x30_v1_t1 window_x30 1.0
 x31_v2_t1 obj 0.669635774583267
 x31_v2_t1 one_v2 1.0
 x31_v2_t1 teammax_t1 1.0
 x31_v2_t1 teammin_t1 -1.0
 x31_v2_t1 slots_t1 -1.0
 x31_v2_t1 window_x31 1.0
 x32_v2_t1 obj 0.6568120479285462
 x32_v2_t1 one_v2 1.0
 x32_v2_t1 teammax_t1 1.0
 x32_v2_t1 teammin_t1 -1.0
 x32_v2_t1 slots_t1 -1.0
 x32_v2_t1 window_x32 1.0
 x33_v2_t1 obj 0.6792178916004274
 x33_v2_t1 one_v2 1.0
 x33_v2_t1 teammax_t1 1.0
 x33_v2_t1 teammin_t1 -1.0
 x33_v2_t1 slots_t1 -1.0
 x33_v2_t1 window_x33 1.0
 x34_v2_t1 obj 0.6797026705132195
 x34_v2_t1 one_v2 1.0
 x34_v2_t1 teammax_t1 1.0
 x34_v2_t1 teammin_t1 -1.0
 x34_v2_t1 slots_t1 -1.0
 x34_v2_t1 window_x34 1.0
 x35_v2_t1 obj 0.6692502159798306
 x35_v2_t1 one_v2 1.0
 x35_v2_t1 teammax_t1 1.0
 x35_v2_t1 teammin_t1 -1.0
 x35_v2_t1 slots_t1 -1.0
 x35_v2_t1 window_x35 1.0
 x36_v2_t1 obj 0.6799023641510067
 x36_v2_t1 one_v2 1.0
 x36_v2_t1 teammax_t1 1.0
 x36_v2_t1 teammin_t1 -1.0
 x36_v2_t1 slots_t1 -1.0
 x36_v2_t1 window_x36 1.0
 x37_v2_t1 obj 1.0459551814933814
 x37_v2_t1 one_v2 1.0
 x37_v2_t1 teammax_t1 1.0
 x37_v2_t1 teammin_t1 -1.0
 x37_v2_t1 slots_t1 -1.0
 x37_v2_t1 window_x37 1.0
 x38_v0_t2 obj 1.27338470238861
 x38_v0_t2 one_v0 1.0
 x38_v0_t2 teammax_t2 1.0
 x38_v0_t2 teammin_t2 -1.0
 x38_v0_t2 slots_t2 -1.0
 x38_v0_t2 window_x38 1.0
 x39_v0_t2 obj 1.4302575265279867
 x39_v0_t2 one_v0 1.0
 x39_v0_t2 teammax_t2 1.0
 x39_v0_t2 teammin_t2 -1.0
 x39_v0_t2 slots_t2 -1.0
 x39_v0_t2 window_x39 1.0
 x40_v0_t2 obj 1.738460633514146
 x40_v0_t2 one_v0 1.0
 x40_v0_t2 teammax_t2 1.0
 x40_v0_t2 teammin_t2 -1.0
 x40_v0_t2 slots_t2 -1.0
 x40_v0_t2 window_x40 1.0
 x41_v0_t2 obj 1.260512016007747
 x41_v0_t2 one_v0 1.0
 x41_v0_t2 teammax_t2 1.0
 x41_v0_t2 teammin_t2 -1.0
 x41_v0_t2 slots_t2 -1.0
 x41_v0_t2 window_x41 1.0
 x42_v1_t2 obj 0.7724455108665724
 x42_v1_t2 one_v1 1.0
 x42_v1_t2 teammax_t2 1.0
 x42_v1_t2 teammin_t2 -1.0
 x42_v1_t2 slots_t2 -1.0
 x42_v1_t2 window_x42 1.0
 x43_v1_t2 obj 0.7573764609678943
 x43_v1_t2 one_v1 1.0
 x43_v1_t2 teammax_t2 1.0
 x43_v1_t2 teammin_t2 -1.0
 x43_v1_t2 slots_t2 -1.0
 x43_v1_t2 window_x43 1.0
 x44_v1_t2 obj 0.9586217677031202
 x44_v1_t2 one_v1 1.0
 x44_v1_t2 teammax_t2 1.0
 x44_v1_t2 teammin_t2 -1.0
 x44_v1_t2 slots_t2 -1.0
 x44_v1_t2 window_x44 1.0
 x45_v1_t2 obj 0.9690077300892723
 x45_v1_t2 one_v1 1.0
 x45_v1_t2 teammax_t2 1.0
 x45_v1_t2 teammin_t2 -1.0
 x45_v1_t2 slots_t2 -1.0
 x45_v1_t2 window_x45 1.0
 x46_v1_t2 obj 0.7987828859224227
 x46_v1_t2 one_v1 1.0
 x46_v1_t2 teammax_t2 1.0
 x46_v1_t2 teammin_t2 -1.0
 x46_v1_t2 slots_t2 -1.0
 x46_v1_t2 window_x46 1.0
 x47_v1_t2 obj 0.780535838385936
 x47_v1_t2 one_v1 1.0
 x47_v1_t2 teammax_t2 1.0
 x47_v1_t2 teammin_t2 -1.0
 x47_v1_t2 slots_t2 -1.0
 x47_v1_t2 window_x47 1.0
 x48_v1_t2 obj 0.7876479933030172
 x48_v1_t2 one_v1 1.0
 x48_v1_t2 teammax_t2 1.0
 x48_v1_t2 teammin_t2 -1.0
 x48_v1_t2 slots_t2 -1.0
 x48_v1_t2 window_x48 1.0
 x49_v1_t2 obj 0.7993679561091592
 x49_v1_t2 one_v1 1.0
 x49_v1_t2 teammax_t2 1.0
 x49_v1_t2 teammin_t2 -1.0
 x49_v1_t2 slots_t2 -1.0
 x49_v1_t2 window_x49 1.0
 x50_v1_t2 obj 0.8282896807359956
 x50_v1_t2 one_v1 1.0
 x50_v1_t2 teammax_t2 1.0
 x50_v1_t2 teammin_t2 -1.0
 x50_v1_t2 slots_t2 -1.0
 x50_v1_t2 window_x50 1.0
 x51_v2_t2 obj 0.7456832739573087
 x51_v2_t2 one_v2 1.0
 x51_v2_t2 teammax_t2 1.0
 x51_v2_t2 teammin_t2 -1.0
 x51_v2_t2 slots_t2 -1.0
 x51_v2_t2 window_x51 1.0
 x52_v2_t2 obj 0.7314393499125859
 x52_v2_t2 one_v2 1.0
 x52_v2_t2 teammax_t2 1.0
 x52_v2_t2 teammin_t2 -1.0
 x52_v2_t2 slots_t2 -1.0
 x52_v2_t2 window_x52 1.0
 x53_v2_t2 obj 0.7446001537032273
 x53_v2_t2 one_v2 1.0
 x53_v2_t2 teammax_t2 1.0
 x53_v2_t2 teammin_t2 -1.0
 x53_v2_t2 slots_t2 -1.0
 x53_v2_t2 window_x53 1.0
 x54_v2_t2 obj 0.7458402104677665
 x54_v2_t2 one_v2 1.0
 x54_v2_t2 teammax_t2 1.0
 x54_v2_t2 teammin_t2 -1.0
 x54_v2_t2 slots_t2 -1.0
 x54_v2_t2 window_x54 1.0
 x55_v2_t2 obj 0.745695380252019
 x55_v2_t2 one_v2 1.0
 x55_v2_t2 teammax_t2 1.0
 x55_v2_t2 teammin_t2 -1.0
 x55_v2_t2 slots_t2 -1.0
 x55_v2_t2 window_x55 1.0
 x56_v2_t2 obj 0.7446393941545446
 x56_v2_t2 one_v2 1.0
 x56_v2_t2 teammax_t2 1.0
 x56_v2_t2 teammin_t2 -1.0
 x56_v2_t2 slots_t2 -1.0
 x56_v2_t2 window_x56 1.0
 x57_v2_t2 obj 0.9468718418508578
 x57_v2_t2 one_v2 1.0
 x57_v2_t2 teammax_t2 1.0
 x57_v2_t2 teammin_t2 -1.0
 x57_v2_t2 slots_t2 -1.0
 x57_v2_t2 window_x57 1.0
 x58_v0_t0 obj 0.8645878358520627
 x58_v0_t0 one_v0 1.0
 x58_v0_t0 teammax_t0 1.0
 x58_v0_t0 teammin_t0 -1.0
 x58_v0_t0 slots_t0 -1.0
 x58_v0_t0 window_x58 1.0
 x59_v0_t0 obj 0.9780795756778178
 x59_v0_t0 one_v0 1.0
 x59_v0_t0 teammax_t0 1.0
 x59_v0_t0 teammin_t0 -1.0
 x59_v0_t0 slots_t0 -1.0
 x59_v0_t0 window_x59 1.0
 x60_v0_t0 obj 0.8645878358520627
 x60_v0_t0 one_v0 1.0
 x60_v0_t0 teammax_t0 1.0
 x60_v0_t0 teammin_t0 -1.0
 x60_v0_t0 slots_t0 -1.0
 x60_v0_t0 window_x60 1.0
 x61_v0_t0 obj 0.8645878358520627
 x61_v0_t0 one_v0 1.0
 x61_v0_t0 teammax_t0 1.0
 x61_v0_t0 teammin_t0 -1.0
 x61_v0_t0 slots_t0 -1.0
 x61_v0_t0 window_x61 1.0
 x62_v0_t0 obj 0.8999994011461866
 x62_v0_t0 one_v0 1.0
 x62_v0_t0 teammax_t0 1.0
 x62_v0_t0 teammin_t0 -1.0
 x62_v0_t0 slots_t0 -1.0
 x62_v0_t0 window_x62 1.0
 x63_v1_t0 obj 0.722162764677834
 x63_v1_t0 one_v1 1.0
 x63_v1_t0 teammax_t0 1.0
 x63_v1_t0 teammin_t0 -1.0
 x63_v1_t0 slots_t0 -1.0
 x63_v1_t0 window_x63 1.0
 x64_v1_t0 obj 0.7249680191529366
 x64_v1_t0 one_v1 1.0
 x64_v1_t0 teammax_t0 1.0
 x64_v1_t0 teammin_t0 -1.0
 x64_v1_t0 slots_t0 -1.0
 x64_v1_t0 window_x64 1.0
 x65_v1_t0 obj 0.8374506127858192
 x65_v1_t0 one_v1 1.0
 x65_v1_t0 teammax_t0 1.0
 x65_v1_t0 teammin_t0 -1.0
 x65_v1_t0 slots_t0 -1.0
 x65_v1_t0 window_x65 1.0
 x66_v1_t0 obj 0.8402558672609219
 x66_v1_t0 one_v1 1.0
 x66_v1_t0 teammax_t0 1.0
 x66_v1_t0 teammin_t0 -1.0
 x66_v1_t0 slots_t0 -1.0
 x66_v1_t0 window_x66 1.0
 x67_v1_t0 obj 0.9583342811104765
 x67_v1_t0 one_v1 1.0
 x67_v1_t0 teammax_t0 1.0
 x67_v1_t0 teammin_t0 -1.0
 x67_v1_t0 slots_t0 -1.0
 x67_v1_t0 window_x67 1.0
 x68_v2_t0 obj 0.7103140560973963
 x68_v2_t0 one_v2 1.0
 x68_v2_t0 teammax_t0 1.0
 x68_v2_t0 teammin_t0 -1.0
 x68_v2_t0 slots_t0 -1.0
 x68_v2_t0 window_x68 1.0
 x69_v2_t0 obj 0.7103140560973963
 x69_v2_t0 one_v2 1.0
 x69_v2_t0 teammax_t0 1.0
 x69_v2_t0 teammin_t0 -1.0
 x69_v2_t0 slots_t0 -1.0
 x69_v2_t0 window_x69 1.0
 x70_v2_t0 obj 0.7100757068882443
 x70_v2_t0 one_v2 1.0
 x70_v2_t0 teammax_t0 1.0
 x70_v2_t0 teammin_t0 -1.0
 x70_v2_t0 slots_t0 -1.0
 x70_v2_t0 window_x70 1.0
 x71_v2_t0 obj 0.8274961413303481
 x71_v2_t0 one_v2 1.0
 x71_v2_t0 teammax_t0 1.0
 x71_v2_t0 teammin_t0 -1.0
 x71_v2_t0 slots_t0 -1.0
 x71_v2_t0 window_x71 1.0
 x72_v2_t0 obj 0.8274961413303481
 x72_v2_t0 one_v2 1.0
 x72_v2_t0 teammax_t0 1.0
 x72_v2_t0 teammin_t0 -1.0
 x72_v2_t0 slots_t0 -1.0
 x72_v2_t0 window_x72 1.0
 x73_v0_t1 obj 0.8592731183048568
 x73_v0_t1 one_v0 1.0
 x73_v0_t1 teammax_t1 1.0
 x73_v0_t1 teammin_t1 -1.0
 x73_v0_t1 slots_t1 -1.0
 x73_v0_t1 window_x73 1.0
 x74_v0_t1 obj 0.8625651409547991
 x74_v0_t1 one_v0 1.0
 x74_v0_t1 teammax_t1 1.0
 x74_v0_t1 teammin_t1 -1.0
 x74_v0_t1 slots_t1 -1.0
 x74_v0_t1 window_x74 1.0
 x75_v0_t1 obj 0.8920696774804934
 x75_v0_t1 one_v0 1.0
 x75_v0_t1 teammax_t1 1.0
 x75_v0_t1 teammin_t1 -1.0
 x75_v0_t1 slots_t1 -1.0
 x75_v0_t1 window_x75 1.0
 x76_v0_t1 obj 0.8952522780836332
 x76_v0_t1 one_v0 1.0
 x76_v0_t1 teammax_t1 1.0
 x76_v0_t1 teammin_t1 -1.0
 x76_v0_t1 slots_t1 -1.0
 x76_v0_t1 window_x76 1.0
 x77_v0_t1 obj 0.8592731183048568
 x77_v0_t1 one_v0 1.0
 x77_v0_t1 teammax_t1 1.0
 x77_v0_t1 teammin_t1 -1.0
 x77_v0_t1 slots_t1 -1.0
 x77_v0_t1 window_x77 1.0
 x78_v1_t1 obj 0.8680246678275256
 x78_v1_t1 one_v1 1.0
 x78_v1_t1 teammax_t1 1.0
 x78_v1_t1 teammin_t1 -1.0
 x78_v1_t1 slots_t1 -1.0
 x78_v1_t1 window_x78 1.0
 x79_v1_t1 obj 0.8708299223026281
 x79_v1_t1 one_v1 1.0
 x79_v1_t1 teammax_t1 1.0
 x79_v1_t1 teammin_t1 -1.0
 x79_v1_t1 slots_t1 -1.0
 x79_v1_t1 window_x79 1.0
 x80_v1_t1 obj 0.8712861846957844
 x80_v1_t1 one_v1 1.0
 x80_v1_t1 teammax_t1 1.0
 x80_v1_t1 teammin_t1 -1.0
 x80_v1_t1 slots_t1 -1.0
 x80_v1_t1 window_x80 1.0
 x81_v1_t1 obj 0.8740914391708872
 x81_v1_t1 one_v1 1.0
 x81_v1_t1 teammax_t1 1.0
 x81_v1_t1 teammin_t1 -1.0
 x81_v1_t1 slots_t1 -1.0
 x81_v1_t1 window_x81 1.0
 x82_v1_t1 obj 0.9005596249164632
 x82_v1_t1 one_v1 1.0
 x82_v1_t1 teammax_t1 1.0
 x82_v1_t1 teammin_t1 -1.0
 x82_v1_t1 slots_t1 -1.0
 x82_v1_t1 window_x82 1.0
 x83_v2_t1 obj 0.8466552858164834
 x83_v2_t1 one_v2 1.0
 x83_v2_t1 teammax_t1 1.0
 x83_v2_t1 teammin_t1 -1.0
 x83_v2_t1 slots_t1 -1.0
 x83_v2_t1 window_x83 1.0
 x84_v2_t1 obj 0.8498846302457186
 x84_v2_t1 one_v2 1.0
 x84_v2_t1 teammax_t1 1.0
 x84_v2_t1 teammin_t1 -1.0
 x84_v2_t1 slots_t1 -1.0
 x84_v2_t1 window_x84 1.0
 x85_v2_t1 obj 0.8466552858164834
 x85_v2_t1 one_v2 1.0
 x85_v2_t1 teammax_t1 1.0
 x85_v2_t1 teammin_t1 -1.0
 x85_v2_t1 slots_t1 -1.0
 x85_v2_t1 window_x85 1.0
 x86_v2_t1 obj 0.8498846302457186
 x86_v2_t1 one_v2 1.0
 x86_v2_t1 teammax_t1 1.0
 x86_v2_t1 teammin_t1 -1.0
 x86_v2_t1 slots_t1 -1.0
 x86_v2_t1 window_x86 1.0
 x87_v2_t1 obj 0.8789143484120345
 x87_v2_t1 one_v2 1.0
 x87_v2_t1 teammax_t1 1.0
 x87_v2_t1 teammin_t1 -1.0
 x87_v2_t1 slots_t1 -1.0
 x87_v2_t1 window_x87 1.0
 x88_v0_t2 obj 0.8601074540214358
 x88_v0_t2 one_v0 1.0
 x88_v0_t2 teammax_t2 1.0
 x88_v0_t2 teammin_t2 -1.0
 x88_v0_t2 slots_t2 -1.0
 x88_v0_t2 window_x88 1.0
 x89_v0_t2 obj 0.8648473631698854
 x89_v0_t2 one_v0 1.0
 x89_v0_t2 teammax_t2 1.0
 x89_v0_t2 teammin_t2 -1.0
 x89_v0_t2 slots_t2 -1.0
 x89_v0_t2 window_x89 1.0
 x90_v0_t2 obj 0.8858921634257528
 x90_v0_t2 one_v0 1.0
 x90_v0_t2 teammax_t2 1.0
 x90_v0_t2 teammin_t2 -1.0
 x90_v0_t2 slots_t2 -1.0
 x90_v0_t2 window_x90 1.0
 x91_v0_t2 obj 0.8601074540214358
 x91_v0_t2 one_v0 1.0
 x91_v0_t2 teammax_t2 1.0
 x91_v0_t2 teammin_t2 -1.0
 x91_v0_t2 slots_t2 -1.0
 x91_v0_t2 window_x91 1.0
 x92_v0_t2 obj 1.270436361863931
 x92_v0_t2 one_v0 1.0
 x92_v0_t2 teammax_t2 1.0
 x92_v0_t2 teammin_t2 -1.0
 x92_v0_t2 slots_t2 -1.0
 x92_v0_t2 window_x92 1.0
 x93_v1_t2 obj 0.868393269131797
 x93_v1_t2 one_v1 1.0
 x93_v1_t2 teammax_t2 1.0
 x93_v1_t2 teammin_t2 -1.0
 x93_v1_t2 slots_t2 -1.0
 x93_v1_t2 window_x93 1.0
 x94_v1_t2 obj 0.8711985236068996
 x94_v1_t2 one_v1 1.0
 x94_v1_t2 teammax_t2 1.0
 x94_v1_t2 teammin_t2 -1.0
 x94_v1_t2 slots_t2 -1.0
 x94_v1_t2 window_x94 1.0
 x95_v1_t2 obj 0.8730645185996829
 x95_v1_t2 one_v1 1.0
 x95_v1_t2 teammax_t2 1.0
 x95_v1_t2 teammin_t2 -1.0
 x95_v1_t2 slots_t2 -1.0
 x95_v1_t2 window_x95 1.0
 x96_v1_t2 obj 0.8758697730747855
 x96_v1_t2 one_v1 1.0
 x96_v1_t2 teammax_t2 1.0
 x96_v1_t2 teammin_t2 -1.0
 x96_v1_t2 slots_t2 -1.0
 x96_v1_t2 window_x96 1.0
 x97_v1_t2 obj 0.8937268135256675
 x97_v1_t2 one_v1 1.0
 x97_v1_t2 teammax_t2 1.0
 x97_v1_t2 teammin_t2 -1.0
 x97_v1_t2 slots_t2 -1.0
 x97_v1_t2 window_x97 1.0
 x98_v2_t2 obj 0.8465327077064092
 x98_v2_t2 one_v2 1.0
 x98_v2_t2 teammax_t2 1.0
 x98_v2_t2 teammin_t2 -1.0
 x98_v2_t2 slots_t2 -1.0
 x98_v2_t2 window_x98 1.0
 x99_v2_t2 obj 0.8465327077064092
 x99_v2_t2 one_v2 1.0
 x99_v2_t2 teammax_t2 1.0
 x99_v2_t2 teammin_t2 -1.0
 x99_v2_t2 slots_t2 -1.0
 x99_v2_t2 window_x99 1.0
 x100_v2_t2 obj 0.8511315463306958
 x100_v2_t2 one_v2 1.0
 x100_v2_t2 teammax_t2 1.0
 x100_v2_t2 teammin_t2 -1.0
 x100_v2_t2 slots_t2 -1.0
 x100_v2_t2 window_x100 1.0
 x101_v2_t2 obj 0.8511315463306958
 x101_v2_t2 one_v2 1.0
 x101_v2_t2 teammax_t2 1.0
 x101_v2_t2 teammin_t2 -1.0
 x101_v2_t2 slots_t2 -1.0
 x101_v2_t2 window_x101 1.0
 x102_v2_t2 obj 0.8713904380746286
 x102_v2_t2 one_v2 1.0
 x102_v2_t2 teammax_t2 1.0
 x102_v2_t2 teammin_t2 -1.0
 x102_v2_t2 slots_t2 -1.0
 x102_v2_t2 window_x102 1.0
 y0 obj -2.5
 y0 teammax_t0 -3.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -2.5
 y1 teammax_t1 -3.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 y2 obj -5.0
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
 tot_t0_0 window_x58 -1.0
 tot_t0_0 window_x59 -1.0
 tot_t0_0 window_x60 -1.0
 tot_t0_0 window_x61 -1.0
 tot_t0_0 window_x62 -1.0
 tot_t0_0 window_x63 -1.0
 tot_t0_0 window_x64 -1.0
 tot_t0_0 window_x65 -1.0
 tot_t0_0 window_x66 -1.0
 tot_t0_0 window_x67 -1.0
 tot_t0_0 window_x68 -1.0
 tot_t0_0 window_x69 -1.0
 tot_t0_0 window_x70 -1.0
 tot_t0_0 window_x71 -1.0
 tot_t0_0 window_x72 -1.0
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
 tot_t1_0 window_x19 -1.0
 tot_t1_0 window_x20 -1.0
 tot_t1_0 window_x21 -1.0
 tot_t1_0 window_x22 -1.0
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
 tot_t2_0 window_x38 -1.0
 tot_t2_0 window_x39 -1.0
 tot_t2_0 window_x40 -1.0
 tot_t2_0 window_x41 -1.0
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
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
 BV bnd x15_v2_t0
 BV bnd x16_v2_t0
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v0_t1
 BV bnd x20_v0_t1
 BV bnd x21_v0_t1
 BV bnd x22_v0_t1
 BV bnd x23_v0_t1
 BV bnd x24_v1_t1
 BV bnd x25_v1_t1
 BV bnd x26_v1_t1
 BV bnd x27_v1_t1
 BV bnd x28_v1_t1
 BV bnd x29_v1_t1
 BV bnd x30_v1_t1
 BV bnd x31_v2_t1
 BV bnd x32_v2_t1
 BV bnd x33_v2_t1
 BV bnd x34_v2_t1
 BV bnd x35_v2_t1
 BV bnd x36_v2_t1
 BV bnd x37_v2_t1
 BV bnd x38_v0_t2
 BV bnd x39_v0_t2
 BV bnd x40_v0_t2
 BV bnd x41_v0_t2
 BV bnd x42_v1_t2
 BV bnd x43_v1_t2
 BV bnd x44_v1_t2
 BV bnd x45_v1_t2
 BV bnd x46_v1_t2
 BV bnd x47_v1_t2
 BV bnd x48_v1_t2
 BV bnd x49_v1_t2
 BV bnd x50_v1_t2
 BV bnd x51_v2_t2
 BV bnd x52_v2_t2
 BV bnd x53_v2_t2
 BV bnd x54_v2_t2
 BV bnd x55_v2_t2
 BV bnd x56_v2_t2
 BV bnd x57_v2_t2
 BV bnd x58_v0_t0
 BV bnd x59_v0_t0
 BV bnd x60_v0_t0
 BV bnd x61_v0_t0
 BV bnd x62_v0_t0
 BV bnd x63_v1_t0
 BV bnd x64_v1_t0
 BV bnd x65_v1_t0
 BV bnd x66_v1_t0
 BV bnd x67_v1_t0
 BV bnd x68_v2_t0
 BV bnd x69_v2_t0
 BV bnd x70_v2_t0
 BV bnd x71_v2_t0
 BV bnd x72_v2_t0
 BV bnd x73_v0_t1
 BV bnd x74_v0_t1
 BV bnd x75_v0_t1
 BV bnd x76_v0_t1
 BV bnd x77_v0_t1
 BV bnd x78_v1_t1
 BV bnd x79_v1_t1
 BV bnd x80_v1_t1
 BV bnd x81_v1_t1
 BV bnd x82_v1_t1
 BV bnd x83_v2_t1
 BV bnd x84_v2_t1
 BV bnd x85_v2_t1
 BV bnd x86_v2_t1
 BV bnd x87_v2_t1
 BV bnd x88_v0_t2
 BV bnd x89_v0_t2
 BV bnd x90_v0_t2
 BV bnd x91_v0_t2
 BV bnd x92_v0_t2
 BV bnd x93_v1_t2
 BV bnd x94_v1_t2
 BV bnd x95_v1_t2
 BV bnd x96_v1_t2
 BV bnd x97_v1_t2
 BV bnd x98_v2_t2
 BV bnd x99_v2_t2
 BV bnd x100_v2_t2
 BV bnd x101_v2_t2
 BV bnd x102_v2_t2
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
