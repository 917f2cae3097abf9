NAME mixed-36-weighted
ROWS
 N obj
 L one_v0
 L one_v1
 L one_v2
 L one_v3
 L one_v4
 L one_v5
 L one_v6
 L one_v7
 L one_v8
 L one_v9
 L one_v10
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
 L window_x103
 L window_x104
 L window_x105
 L window_x106
 L window_x107
 L window_x108
 L window_x109
 L window_x110
 L window_x111
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.9442111012175992
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 0.946796767749353
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.9560763887941904
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 0.9497430812129984
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v1_t0 obj 0.8433549112114728
 x4_v1_t0 one_v1 1.0
 x4_v1_t0 teammax_t0 1.0
 x4_v1_t0 teammin_t0 -1.0
 x4_v1_t0 slots_t0 -1.0
 x4_v1_t0 window_x4 1.0
 x5_v1_t0 obj 0.8969277809879201
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x6_v1_t0 obj 0.8453391078431903
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v2_t0 obj 1.119552409038099
 x7_v2_t0 one_v2 1.0
 x7_v2_t0 teammax_t0 1.0
 x7_v2_t0 teammin_t0 -1.0
 x7_v2_t0 slots_t0 -1.0
 x7_v2_t0 window_x7 1.0
 x8_v2_t0 obj 1.1262688809072159
 x8_v2_t0 one_v2 1.0
 x8_v2_t0 teammax_t0 1.0
 x8_v2_t0 teammin_t0 -1.0
 x8_v2_t0 slots_t0 -1.0
 x8_v2_t0 window_x8 1.0
 x9_v2_t0 obj 1.127396236136433
 x9_v2_t0 one_v2 1.0
 x9_v2_t0 teammax_t0 1.0
 x9_v2_t0 teammin_t0 -1.0
 x9_v2_t0 slots_t0 -1.0
 x9_v2_t0 window_x9 1.0
 x10_v2_t0 obj 1.1647134232662222
 x10_v2_t0 one_v2 1.0
 x10_v2_t0 teammax_t0 1.0
 x10_v2_t0 teammin_t0 -1.0
 x10_v2_t0 slots_t0 -1.0
 x10_v2_t0 window_x10 1.0
 x11_v2_t0 obj 1.2568918986028108
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x12_v2_t0 obj 1.2259252588509042
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x13_v2_t0 obj 1.1683716613701551
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x14_v2_t0 obj 1.1422583877753754
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v3_t0 obj 0.47681531781416486
 x15_v3_t0 one_v3 1.0
 x15_v3_t0 teammax_t0 1.0
 x15_v3_t0 teammin_t0 -1.0
 x15_v3_t0 slots_t0 -1.0
 x15_v3_t0 window_x15 1.0
 x16_v3_t0 obj 0.4772409521007388
 x16_v3_t0 one_v3 1.0
 x16_v3_t0 teammax_t0 1.0
 x16_v3_t0 teammin_t0 -1.0
 x16_v3_t0 slots_t0 -1.0
 x16_v3_t0 window_x16 1.0
 x17_v3_t0 obj 0.47514621382328
 x17_v3_t0 one_v3 1.0
 x17_v3_t0 teammax_t0 1.0
 x17_v3_t0 teammin_t0 -1.0
 x17_v3_t0 slots_t0 -1.0
 x17_v3_t0 window_x17 1.0
 x18_v3_t0 obj 0.5613012343523974
 x18_v3_t0 one_v3 1.0
 x18_v3_t0 teammax_t0 1.0
 x18_v3_t0 teammin_t0 -1.0
 x18_v3_t0 slots_t0 -1.0
 x18_v3_t0 window_x18 1.0
 x19_v3_t0 obj 0.5149269085482168
 x19_v3_t0 one_v3 1.0
 x19_v3_t0 teammax_t0 1.0
 x19_v3_t0 teammin_t0 -1.0
 x19_v3_t0 slots_t0 -1.0
 x19_v3_t0 window_x19 1.0
 x20_v4_t0 obj 0.48408274297761333
 x20_v4_t0 one_v4 1.0
 x20_v4_t0 teammax_t0 1.0
 x20_v4_t0 teammin_t0 -1.0
 x20_v4_t0 slots_t0 -1.0
 x20_v4_t0 window_x20 1.0
 x21_v4_t0 obj 0.5065062463270885
 x21_v4_t0 one_v4 1.0
 x21_v4_t0 teammax_t0 1.0
 x21_v4_t0 teammin_t0 -1.0
 x21_v4_t0 slots_t0 -1.0
 x21_v4_t0 window_x21 1.0
 x22_v4_t0 obj 0.48672106012708705
 x22_v4_t0 one_v4 1.0
 x22_v4_t0 teammax_t0 1.0
 x22_v4_t0 teammin_t0 -1.0
 x22_v4_t0 slots_t0 -1.0
 x22_v4_t0 window_x22 1.0
 x23_v4_t0 obj 0.49461641457273425
 x23_v4_t0 one_v4 1.0
 x23_v4_t0 teammax_t0 1.0
 x23_v4_t0 teammin_t0 -1.0
 x23_v4_t0 slots_t0 -1.0
 x23_v4_t0 window_x23 1.0
 x24_v4_t0 obj 0.5279185896754423
 x24_v4_t0 one_v4 1.0
 x24_v4_t0 teammax_t0 1.0
 x24_v4_t0 teammin_t0 -1.0
 x24_v4_t0 slots_t0 -1.0
 x24_v4_t0 window_x24 1.0
 x25_v4_t0 obj 0.580711094359293
 x25_v4_t0 one_v4 1.0
 x25_v4_t0 teammax_t0 1.0
 x25_v4_t0 teammin_t0 -1.0
 x25_v4_t0 slots_t0 -1.0
 x25_v4_t0 window_x25 1.0
 x26_v5_t0 obj 0.4196947548444339
 x26_v5_t0 one_v5 1.0
 x26_v5_t0 teammax_t0 1.0
 x26_v5_t0 teammin_t0 -1.0
 x26_v5_t0 slots_t0 -1.0
 x26_v5_t0 window_x26 1.0
 x27_v5_t0 obj 0.4252193797881527
 x27_v5_t0 one_v5 1.0
 x27_v5_t0 teammax_t0 1.0
 x27_v5_t0 teammin_t0 -1.0
 x27_v5_t0 slots_t0 -1.0
 x27_v5_t0 window_x27 1.0
 x28_v5_t0 obj 0.44621675482654305
 x28_v5_t0 one_v5 1.0
 x28_v5_t0 teammax_t0 1.0
 x28_v5_t0 teammin_t0 -1.0
 x28_v5_t0 slots_t0 -1.0
 x28_v5_t0 window_x28 1.0
 x29_v5_t0 obj 0.4733501887495295
 x29_v5_t0 one_v5 1.0
 x29_v5_t0 teammax_t0 1.0
 x29_v5_t0 teammin_t0 -1.0
 x29_v5_t0 slots_t0 -1.0
 x29_v5_t0 window_x29 1.0
 x30_v5_t0 obj 0.5764531004612978
 x30_v5_t0 one_v5 1.0
 x30_v5_t0 teammax_t0 1.0
 x30_v5_t0 teammin_t0 -1.0
 x30_v5_t0 slots_t0 -1.0
 x30_v5_t0 window_x30 1.0
 x31_v6_t0 obj 0.6388839112136839
 x31_v6_t0 one_v6 1.0
 x31_v6_t0 teammax_t0 1.0
 x31_v6_t0 teammin_t0 -1.0
 x31_v6_t0 slots_t0 -1.0
 x31_v6_t0 window_x31 1.0
 x32_v6_t0 obj 0.7192777541566127
 x32_v6_t0 one_v6 1.0
 x32_v6_t0 teammax_t0 1.0
 x32_v6_t0 teammin_t0 -1.0
 x32_v6_t0 slots_t0 -1.0
 x32_v6_t0 window_x32 1.0
 x33_v6_t0 obj 0.6665328855187194
 x33_v6_t0 one_v6 1.0
 x33_v6_t0 teammax_t0 1.0
 x33_v6_t0 teammin_t0 -1.0
 x33_v6_t0 slots_t0 -1.0
 x33_v6_t0 window_x33 1.0
 x34_v6_t0 obj 0.6517061530467135
 x34_v6_t0 one_v6 1.0
 x34_v6_t0 teammax_t0 1.0
 x34_v6_t0 teammin_t0 -1.0
 x34_v6_t0 slots_t0 -1.0
 x34_v6_t0 window_x34 1.0
 x35_v6_t0 obj 0.7219982707073891
 x35_v6_t0 one_v6 1.0
 x35_v6_t0 teammax_t0 1.0
 x35_v6_t0 teammin_t0 -1.0
 x35_v6_t0 slots_t0 -1.0
 x35_v6_t0 window_x35 1.0
 x36_v7_t0 obj 1.0016241005187252
 x36_v7_t0 one_v7 1.0
 x36_v7_t0 teammax_t0 1.0
 x36_v7_t0 teammin_t0 -1.0
 x36_v7_t0 slots_t0 -1.0
 x36_v7_t0 window_x36 1.0
 x37_v7_t0 obj 0.9963937239459658
 x37_v7_t0 one_v7 1.0
 x37_v7_t0 teammax_t0 1.0
 x37_v7_t0 teammin_t0 -1.0
 x37_v7_t0 slots_t0 -1.0
 x37_v7_t0 window_x37 1.0
 x38_v7_t0 obj 1.0710117932514391
 x38_v7_t0 one_v7 1.0
 x38_v7_t0 teammax_t0 1.0
 x38_v7_t0 teammin_t0 -1.0
 x38_v7_t0 slots_t0 -1.0
 x38_v7_t0 window_x38 1.0
 x39_v7_t0 obj 1.1600468038041774
 x39_v7_t0 one_v7 1.0
 x39_v7_t0 teammax_t0 1.0
 x39_v7_t0 teammin_t0 -1.0
 x39_v7_t0 slots_t0 -1.0
 x39_v7_t0 window_x39 1.0
 x40_v7_t0 obj 1.0936930712594335
 x40_v7_t0 one_v7 1.0
 x40_v7_t0 teammax_t0 1.0
 x40_v7_t0 teammin_t0 -1.0
 x40_v7_t0 slots_t0 -1.0
 x40_v7_t0 window_x40 1.0
 x41_v7_t0 obj 1.0560300131622966
 x41_v7_t0 one_v7 1.0
 x41_v7_t0 teammax_t0 1.0
 x41_v7_t0 teammin_t0 -1.0
 x41_v7_t0 slots_t0 -1.0
 x41_v7_t0 window_x41 1.0
 x42_v7_t0 obj 1.0274921660445906
 x42_v7_t0 one_v7 1.0
 x42_v7_t0 teammax_t0 1.0
 x42_v7_t0 teammin_t0 -1.0
 x42_v7_t0 slots_t0 -1.0
 x42_v7_t0 window_x42 1.0
 x43_v8_t0 obj 1.0642927806250226
 x43_v8_t0 one_v8 1.0
 x43_v8_t0 teammax_t0 1.0
 x43_v8_t0 teammin_t0 -1.0
 x43_v8_t0 slots_t0 -1.0
 x43_v8_t0 window_x43 1.0
 x44_v8_t0 obj 1.120223367347581
 x44_v8_t0 one_v8 1.0
 x44_v8_t0 teammax_t0 1.0
 x44_v8_t0 teammin_t0 -1.0
 x44_v8_t0 slots_t0 -1.0
 x44_v8_t0 window_x44 1.0
 x45_v8_t0 obj 1.0764280293839947
 x45_v8_t0 one_v8 1.0
 x45_v8_t0 teammax_t0 1.0
 x45_v8_t0 teammin_t0 -1.0
 x45_v8_t0 slots_t0 -1.0
 x45_v8_t0 window_x45 1.0
 x46_v8_t0 obj 1.091242200470392
 x46_v8_t0 one_v8 1.0
 x46_v8_t0 teammax_t0 1.0
 x46_v8_t0 teammin_t0 -1.0
 x46_v8_t0 slots_t0 -1.0
 x46_v8_t0 window_x46 1.0
 x47_v9_t0 obj 1.115606590821229
 x47_v9_t0 one_v9 1.0
 x47_v9_t0 teammax_t0 1.0
 x47_v9_t0 teammin_t0 -1.0
 x47_v9_t0 slots_t0 -1.0
 x47_v9_t0 window_x47 1.0
 x48_v9_t0 obj 1.115606590821229
 x48_v9_t0 one_v9 1.0
 x48_v9_t0 teammax_t0 1.0
 x48_v9_t0 teammin_t0 -1.0
 x48_v9_t0 slots_t0 -1.0
 x48_v9_t0 window_x48 1.0
 x49_v9_t0 obj 1.115606590821229
 x49_v9_t0 one_v9 1.0
 x49_v9_t0 teammax_t0 1.0
 x49_v9_t0 teammin_t0 -1.0
 x49_v9_t0 slots_t0 -1.0
 x49_v9_t0 window_x49 1.0
 x50_v9_t0 obj 1.115606590821229
 x50_v9_t0 one_v9 1.0
 x50_v9_t0 teammax_t0 1.0
 x50_v9_t0 teammin_t0 -1.0
 x50_v9_t0 slots_t0 -1.0
 x50_v9_t0 window_x50 1.0
 x51_v10_t0 obj 1.3284186154429545
 x51_v10_t0 one_v10 1.0
 x51_v10_t0 teammax_t0 1.0
 x51_v10_t0 teammin_t0 -1.0
 x51_v10_t0 slots_t0 -1.0
 x51_v10_t0 window_x51 1.0
 x52_v10_t0 obj 1.377665725878996
 x52_v10_t0 one_v10 1.0
 x52_v10_t0 teammax_t0 1.0
 x52_v10_t0 teammin_t0 -1.0
 x52_v10_t0 slots_t0 -1.0
 x52_v10_t0 window_x52 1.0
 x53_v10_t0 obj 1.4816833296401473
 x53_v10_t0 one_v10 1.0
 x53_v10_t0 teammax_t0 1.0
 x53_v10_t0 teammin_t0 -1.0
 x53_v10_t0 slots_t0 -1.0
 x53_v10_t0 window_x53 1.0
 x54_v10_t0 obj 1.4366108221052276
 x54_v10_t0 one_v10 1.0
 x54_v10_t0 teammax_t0 1.0
 x54_v10_t0 teammin_t0 -1.0
 x54_v10_t0 slots_t0 -1.0
 x54_v10_t0 window_x54 1.0
 x55_v10_t0 obj 1.4622644905205204
 x55_v10_t0 one_v10 1.0
 x55_v10_t0 teammax_t0 1.0
 x55_v10_t0 teammin_t0 -1.0
 x55_v10_t0 slots_t0 -1.0
 x55_v10_t0 window_x55 1.0
 x56_v10_t0 obj 1.371326745121313
 x56_v10_t0 one_v10 1.0
 x56_v10_t0 teammax_t0 1.0
 x56_v10_t0 teammin_t0 -1.0
 x56_v10_t0 slots_t0 -1.0
 x56_v10_t0 window_x56 1.0
 x57_v0_t0 obj 1.101546507622871
 x57_v0_t0 one_v0 1.0
 x57_v0_t0 teammax_t0 1.0
 x57_v0_t0 teammin_t0 -1.0
 x57_v0_t0 slots_t0 -1.0
 x57_v0_t0 window_x57 1.0
 x58_v0_t0 obj 0.916300342159166
 x58_v0_t0 one_v0 1.0
 x58_v0_t0 teammax_t0 1.0
 x58_v0_t0 teammin_t0 -1.0
 x58_v0_t0 slots_t0 -1.0
 x58_v0_t0 window_x58 1.0
 x59_v0_t0 obj 1.3256816113755756
 x59_v0_t0 one_v0 1.0
 x59_v0_t0 teammax_t0 1.0
 x59_v0_t0 teammin_t0 -1.0
 x59_v0_t0 slots_t0 -1.0
 x59_v0_t0 window_x59 1.0
 x60_v0_t0 obj 0.9925347576931199
 x60_v0_t0 one_v0 1.0
 x60_v0_t0 teammax_t0 1.0
 x60_v0_t0 teammin_t0 -1.0
 x60_v0_t0 slots_t0 -1.0
 x60_v0_t0 window_x60 1.0
 x61_v0_t0 obj 1.1404354459118706
 x61_v0_t0 one_v0 1.0
 x61_v0_t0 teammax_t0 1.0
 x61_v0_t0 teammin_t0 -1.0
 x61_v0_t0 slots_t0 -1.0
 x61_v0_t0 window_x61 1.0
 x62_v1_t0 obj 1.1997048617377981
 x62_v1_t0 one_v1 1.0
 x62_v1_t0 teammax_t0 1.0
 x62_v1_t0 teammin_t0 -1.0
 x62_v1_t0 slots_t0 -1.0
 x62_v1_t0 window_x62 1.0
 x63_v1_t0 obj 1.2399781198875472
 x63_v1_t0 one_v1 1.0
 x63_v1_t0 teammax_t0 1.0
 x63_v1_t0 teammin_t0 -1.0
 x63_v1_t0 slots_t0 -1.0
 x63_v1_t0 window_x63 1.0
 x64_v1_t0 obj 0.9274245764795674
 x64_v1_t0 one_v1 1.0
 x64_v1_t0 teammax_t0 1.0
 x64_v1_t0 teammin_t0 -1.0
 x64_v1_t0 slots_t0 -1.0
 x64_v1_t0 window_x64 1.0
 x65_v1_t0 obj 0.9550208313691866
 x65_v1_t0 one_v1 1.0
 x65_v1_t0 teammax_t0 1.0
 x65_v1_t0 teammin_t0 -1.0
 x65_v1_t0 slots_t0 -1.0
 x65_v1_t0 window_x65 1.0
 x66_v1_t0 obj 1.4465011734963147
 x66_v1_t0 one_v1 1.0
 x66_v1_t0 teammax_t0 1.0
 x66_v1_t0 teammin_t0 -1.0
 x66_v1_t0 slots_t0 -1.0
 x66_v1_t0 window_x66 1.0
 x67_v2_t0 obj 1.623433867580346
 x67_v2_t0 one_v2 1.0
 x67_v2_t0 teammax_t0 1.0
 x67_v2_t0 teammin_t0 -1.0
 x67_v2_t0 slots_t0 -1.0
 x67_v2_t0 window_x67 1.0
 x68_v2_t0 obj 1.623433867580346
 x68_v2_t0 one_v2 1.0
 x68_v2_t0 teammax_t0 1.0
 x68_v2_t0 teammin_t0 -1.0
 x68_v2_t0 slots_t0 -1.0
 x68_v2_t0 window_x68 1.0
 x69_v2_t0 obj 1.6297844498785496
 x69_v2_t0 one_v2 1.0
 x69_v2_t0 teammax_t0 1.0
 x69_v2_t0 teammin_t0 -1.0
 x69_v2_t0 slots_t0 -1.0
 x69_v2_t0 window_x69 1.0
 x70_v2_t0 obj 1.623433867580346
 x70_v2_t0 one_v2 1.0
 x70_v2_t0 teammax_t0 1.0
 x70_v2_t0 teammin_t0 -1.0
 x70_v2_t0 slots_t0 -1.0
 x70_v2_t0 window_x70 1.0
 x71_v2_t0 obj 1.6309132750836726
 x71_v2_t0 one_v2 1.0
 x71_v2_t0 teammax_t0 1.0
 x71_v2_t0 teammin_t0 -1.0
 x71_v2_t0 slots_t0 -1.0
 x71_v2_t0 window_x71 1.0
 x72_v3_t0 obj 1.5225264149899278
 x72_v3_t0 one_v3 1.0
 x72_v3_t0 teammax_t0 1.0
 x72_v3_t0 teammin_t0 -1.0
 x72_v3_t0 slots_t0 -1.0
 x72_v3_t0 window_x72 1.0
 x73_v3_t0 obj 1.0734340171771495
 x73_v3_t0 one_v3 1.0
 x73_v3_t0 teammax_t0 1.0
 x73_v3_t0 teammin_t0 -1.0
 x73_v3_t0 slots_t0 -1.0
 x73_v3_t0 window_x73 1.0
 x74_v3_t0 obj 1.4978045185298763
 x74_v3_t0 one_v3 1.0
 x74_v3_t0 teammax_t0 1.0
 x74_v3_t0 teammin_t0 -1.0
 x74_v3_t0 slots_t0 -1.0
 x74_v3_t0 window_x74 1.0
 x75_v3_t0 obj 1.0485975906985565
 x75_v3_t0 one_v3 1.0
 x75_v3_t0 teammax_t0 1.0
 x75_v3_t0 teammin_t0 -1.0
 x75_v3_t0 slots_t0 -1.0
 x75_v3_t0 window_x75 1.0
 x76_v3_t0 obj 1.5065880728983152
 x76_v3_t0 one_v3 1.0
 x76_v3_t0 teammax_t0 1.0
 x76_v3_t0 teammin_t0 -1.0
 x76_v3_t0 slots_t0 -1.0
 x76_v3_t0 window_x76 1.0
 x77_v4_t0 obj 1.5044153584732425
 x77_v4_t0 one_v4 1.0
 x77_v4_t0 teammax_t0 1.0
 x77_v4_t0 teammin_t0 -1.0
 x77_v4_t0 slots_t0 -1.0
 x77_v4_t0 window_x77 1.0
 x78_v4_t0 obj 1.5081705908241285
 x78_v4_t0 one_v4 1.0
 x78_v4_t0 teammax_t0 1.0
 x78_v4_t0 teammin_t0 -1.0
 x78_v4_t0 slots_t0 -1.0
 x78_v4_t0 window_x78 1.0
 x79_v4_t0 obj 1.1086501596036884
 x79_v4_t0 one_v4 1.0
 x79_v4_t0 teammax_t0 1.0
 x79_v4_t0 teammin_t0 -1.0
 x79_v4_t0 slots_t0 -1.0
 x79_v4_t0 window_x79 1.0
 x80_v4_t0 obj 1.1124053919545744
 x80_v4_t0 one_v4 1.0
 x80_v4_t0 teammax_t0 1.0
 x80_v4_t0 teammin_t0 -1.0
 x80_v4_t0 slots_t0 -1.0
 x80_v4_t0 window_x80 1.0
 x81_v4_t0 obj 1.2840169223004934
 x81_v4_t0 one_v4 1.0
 x81_v4_t0 teammax_t0 1.0
 x81_v4_t0 teammin_t0 -1.0
 x81_v4_t0 slots_t0 -1.0
 x81_v4_t0 window_x81 1.0
 x82_v5_t0 obj 0.44794158666900813
 x82_v5_t0 one_v5 1.0
 x82_v5_t0 teammax_t0 1.0
 x82_v5_t0 teammin_t0 -1.0
 x82_v5_t0 slots_t0 -1.0
 x82_v5_t0 window_x82 1.0
 x83_v5_t0 obj 0.41301743931255114
 x83_v5_t0 one_v5 1.0
 x83_v5_t0 teammax_t0 1.0
 x83_v5_t0 teammin_t0 -1.0
 x83_v5_t0 slots_t0 -1.0
 x83_v5_t0 window_x83 1.0
 x84_v5_t0 obj 1.5444671720954202
 x84_v5_t0 one_v5 1.0
 x84_v5_t0 teammax_t0 1.0
 x84_v5_t0 teammin_t0 -1.0
 x84_v5_t0 slots_t0 -1.0
 x84_v5_t0 window_x84 1.0
 x85_v5_t0 obj 1.4939044424846641
 x85_v5_t0 one_v5 1.0
 x85_v5_t0 teammax_t0 1.0
 x85_v5_t0 teammin_t0 -1.0
 x85_v5_t0 slots_t0 -1.0
 x85_v5_t0 window_x85 1.0
 x86_v5_t0 obj 1.13631124977707
 x86_v5_t0 one_v5 1.0
 x86_v5_t0 teammax_t0 1.0
 x86_v5_t0 teammin_t0 -1.0
 x86_v5_t0 slots_t0 -1.0
 x86_v5_t0 window_x86 1.0
 x87_v6_t0 obj 0.8849117450952932
 x87_v6_t0 one_v6 1.0
 x87_v6_t0 teammax_t0 1.0
 x87_v6_t0 teammin_t0 -1.0
 x87_v6_t0 slots_t0 -1.0
 x87_v6_t0 window_x87 1.0
 x88_v6_t0 obj 0.6786865458907585
 x88_v6_t0 one_v6 1.0
 x88_v6_t0 teammax_t0 1.0
 x88_v6_t0 teammin_t0 -1.0
 x88_v6_t0 slots_t0 -1.0
 x88_v6_t0 window_x88 1.0
 x89_v6_t0 obj 0.8896496189985641
 x89_v6_t0 one_v6 1.0
 x89_v6_t0 teammax_t0 1.0
 x89_v6_t0 teammin_t0 -1.0
 x89_v6_t0 slots_t0 -1.0
 x89_v6_t0 window_x89 1.0
 x90_v6_t0 obj 0.6730356490246562
 x90_v6_t0 one_v6 1.0
 x90_v6_t0 teammax_t0 1.0
 x90_v6_t0 teammin_t0 -1.0
 x90_v6_t0 slots_t0 -1.0
 x90_v6_t0 window_x90 1.0
 x91_v6_t0 obj 0.8896496189985641
 x91_v6_t0 one_v6 1.0
 x91_v6_t0 teammax_t0 1.0
 x91_v6_t0 teammin_t0 -1.0
 x91_v6_t0 slots_t0 -1.0
 x91_v6_t0 window_x91 1.0
 x92_v7_t0 obj 1.5237470879007189
 x92_v7_t0 one_v7 1.0
 x92_v7_t0 teammax_t0 1.0
 x92_v7_t0 teammin_t0 -1.0
 x92_v7_t0 slots_t0 -1.0
 x92_v7_t0 window_x92 1.0
 x93_v7_t0 obj 1.5326411135498987
 x93_v7_t0 one_v7 1.0
 x93_v7_t0 teammax_t0 1.0
 x93_v7_t0 teammin_t0 -1.0
 x93_v7_t0 slots_t0 -1.0
 x93_v7_t0 window_x93 1.0
 x94_v7_t0 obj 1.5325584591897925
 x94_v7_t0 one_v7 1.0
 x94_v7_t0 teammax_t0 1.0
 x94_v7_t0 teammin_t0 -1.0
 x94_v7_t0 slots_t0 -1.0
 x94_v7_t0 window_x94 1.0
 x95_v7_t0 obj 1.5329723030006976
 x95_v7_t0 one_v7 1.0
 x95_v7_t0 teammax_t0 1.0
 x95_v7_t0 teammin_t0 -1.0
 x95_v7_t0 slots_t0 -1.0
 x95_v7_t0 window_x95 1.0
 x96_v7_t0 obj 1.533602005309485
 x96_v7_t0 one_v7 1.0
 x96_v7_t0 teammax_t0 1.0
 x96_v7_t0 teammin_t0 -1.0
 x96_v7_t0 slots_t0 -1.0
 x96_v7_t0 window_x96 1.0
 x97_v8_t0 obj 1.2667860965207103
 x97_v8_t0 one_v8 1.0
 x97_v8_t0 teammax_t0 1.0
 x97_v8_t0 teammin_t0 -1.0
 x97_v8_t0 slots_t0 -1.0
 x97_v8_t0 window_x97 1.0
 x98_v8_t0 obj 1.2667860965207103
 x98_v8_t0 one_v8 1.0
 x98_v8_t0 teammax_t0 1.0
 x98_v8_t0 teammin_t0 -1.0
 x98_v8_t0 slots_t0 -1.0
 x98_v8_t0 window_x98 1.0
 x99_v8_t0 obj 1.6131151236023302
 x99_v8_t0 one_v8 1.0
 x99_v8_t0 teammax_t0 1.0
 x99_v8_t0 teammin_t0 -1.0
 x99_v8_t0 slots_t0 -1.0
 x99_v8_t0 window_x99 1.0
 x100_v8_t0 obj 1.6131151236023302
 x100_v8_t0 one_v8 1.0
 x100_v8_t0 teammax_t0 1.0
 x100_v8_t0 teammin_t0 -1.0
 x100_v8_t0 slots_t0 -1.0
 x100_v8_t0 window_x100 1.0
 x101_v8_t0 obj 1.6139045742378777
 x101_v8_t0 one_v8 1.0
 x101_v8_t0 teammax_t0 1.0
 x101_v8_t0 teammin_t0 -1.0
 x101_v8_t0 slots_t0 -1.0
 x101_v8_t0 window_x101 1.0
 x102_v9_t0 obj 1.115606590821229
 x102_v9_t0 one_v9 1.0
 x102_v9_t0 teammax_t0 1.0
 x102_v9_t0 teammin_t0 -1.0
 x102_v9_t0 slots_t0 -1.0
 x102_v9_t0 window_x102 1.0
 x103_v9_t0 obj 1.115606590821229
 x103_v9_t0 one_v9 1.0
 x103_v9_t0 teammax_t0 1.0
 x103_v9_t0 teammin_t0 -1.0
 x103_v9_t0 slots_t0 -1.0
 x103_v9_t0 window_x103 1.0
 x104_v9_t0 obj 1.115606590821229
 x104_v9_t0 one_v9 1.0
 x104_v9_t0 teammax_t0 1.0
 x104_v9_t0 teammin_t0 -1.0
 x104_v9_t0 slots_t0 -1.0
 x104_v9_t0 window_x104 1.0
 x105_v9_t0 obj 1.115606590821229
 x105_v9_t0 one_v9 1.0
 x105_v9_t0 teammax_t0 1.0
 x105_v9_t0 teammin_t0 -1.0
 x105_v9_t0 slots_t0 -1.0
 x105_v9_t0 window_x105 1.0
 x106_v9_t0 obj 1.115606590821229
 x106_v9_t0 one_v9 1.0
 x106_v9_t0 teammax_t0 1.0
 x106_v9_t0 teammin_t0 -1.0
 x106_v9_t0 slots_t0 -1.0
 x106_v9_t0 window_x106 1.0
 x107_v10_t0 obj 1.6641329483330236
 x107_v10_t0 one_v10 1.0
 x107_v10_t0 teammax_t0 1.0
 x107_v10_t0 teammin_t0 -1.0
 x107_v10_t0 slots_t0 -1.0
 x107_v10_t0 window_x107 1.0
 x108_v10_t0 obj 1.6653020015708133
 x108_v10_t0 one_v10 1.0
 x108_v10_t0 teammax_t0 1.0
 x108_v10_t0 teammin_t0 -1.0
 x108_v10_t0 slots_t0 -1.0
 x108_v10_t0 window_x108 1.0
 x109_v10_t0 obj 1.663784022727171
 x109_v10_t0 one_v10 1.0
 x109_v10_t0 teammax_t0 1.0
 x109_v10_t0 teammin_t0 -1.0
 x109_v10_t0 slots_t0 -1.0
 x109_v10_t0 window_x109 1.0
 x110_v10_t0 obj 1.6649530759649607
 x110_v10_t0 one_v10 1.0
 x110_v10_t0 teammax_t0 1.0
 x110_v10_t0 teammin_t0 -1.0
 x110_v10_t0 slots_t0 -1.0
 x110_v10_t0 window_x110 1.0
 x111_v10_t0 obj 1.4139422051423187
 x111_v10_t0 one_v10 1.0
 x111_v10_t0 teammax_t0 1.0
 x111_v10_t0 teammin_t0 -1.0
 x111_v10_t0 slots_t0 -1.0
 x111_v10_t0 window_x111 1.0
 y0 obj -10.0
 y0 teammax_t0 -11.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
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
 z_t0_8 obj -0.125
 z_t0_8 slots_t0 1.0
 z_t0_9 obj -0.1111111111111111
 z_t0_9 slots_t0 1.0
 z_t0_10 obj -0.1
 z_t0_10 slots_t0 1.0
 z_t0_11 obj -0.09090909090909091
 z_t0_11 slots_t0 1.0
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
 tot_t0_0 window_x52 -1.0
 tot_t0_0 window_x53 -1.0
 tot_t0_0 window_x54 -1.0
 tot_t0_0 window_x55 -1.0
 tot_t0_0 window_x56 -1.0
 tot_t0_0 window_x57 -1.0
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
 tot_t0_0 window_x73 -1.0
 tot_t0_0 window_x74 -1.0
 tot_t0_0 window_x75 -1.0
 tot_t0_0 window_x76 -1.0
 tot_t0_0 window_x77 -1.0
 tot_t0_0 window_x78 -1.0
 tot_t0_0 window_x79 -1.0
 tot_t0_0 window_x80 -1.0
 tot_t0_0 window_x81 -1.0
 tot_t0_0 window_x82 -1.0
 tot_t0_0 window_x83 -1.0
 tot_t0_0 window_x84 -1.0
 tot_t0_0 window_x85 -1.0
 tot_t0_0 window_x86 -1.0
 tot_t0_0 window_x87 -1.0
 tot_t0_0 window_x88 -1.0
 tot_t0_0 window_x89 -1.0
 tot_t0_0 window_x90 -1.0
 tot_t0_0 window_x91 -1.0
 tot_t0_0 window_x92 -1.0
 tot_t0_0 window_x93 -1.0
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
 tot_t0_0 window_x109 -1.0
 tot_t0_0 window_x110 -1.0
 tot_t0_0 window_x111 -1.0
 MARKER 'MARKER' 'INTEND'
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
 rhs one_v2 1.0
 rhs one_v3 1.0
 rhs one_v4 1.0
 rhs one_v5 1.0
 rhs one_v6 1.0
 rhs one_v7 1.0
 rhs one_v8 1.0
 rhs one_v9 1.0
 rhs one_v10 1.0
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v0_t0
 BV bnd x2_v0_t0
 BV bnd x3_v0_t0
 BV bnd x4_v1_t0
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v2_t0
 BV bnd x8_v2_t0
 BV bnd x9_v2_t0
 BV bnd x10_v2_t0
 BV bnd x11_v2_t0
 BV bnd x12_v2_t0
 BV bnd x13_v2_t0
 BV bnd x14_v2_t0
 BV bnd x15_v3_t0
 BV bnd x16_v3_t0
 BV bnd x17_v3_t0
 BV bnd x18_v3_t0
 BV bnd x19_v3_t0
 BV bnd x20_v4_t0
 BV bnd x21_v4_t0
 BV bnd x22_v4_t0
 BV bnd x23_v4_t0
 BV bnd x24_v4_t0
 BV bnd x25_v4_t0
 BV bnd x26_v5_t0
 BV bnd x27_v5_t0
 BV bnd x28_v5_t0
 BV bnd x29_v5_t0
 BV bnd x30_v5_t0
 BV bnd x31_v6_t0
 BV bnd x32_v6_t0
 BV bnd x33_v6_t0
 BV bnd x34_v6_t0
 BV bnd x35_v6_t0
 BV bnd x36_v7_t0
 BV bnd x37_v7_t0
 BV bnd x38_v7_t0
 BV bnd x39_v7_t0
 BV bnd x40_v7_t0
 BV bnd x41_v7_t0
 BV bnd x42_v7_t0
 BV bnd x43_v8_t0
 BV bnd x44_v8_t0
 BV bnd x45_v8_t0
 BV bnd x46_v8_t0
 BV bnd x47_v9_t0
 BV bnd x48_v9_t0
 BV bnd x49_v9_t0
 BV bnd x50_v9_t0
 BV bnd x51_v10_t0
 BV bnd x52_v10_t0
 BV bnd x53_v10_t0
 BV bnd x54_v10_t0
 BV bnd x55_v10_t0
 BV bnd x56_v10_t0
 BV bnd x57_v0_t0
 BV bnd x58_v0_t0
 BV bnd x59_v0_t0
 BV bnd x60_v0_t0
 BV bnd x61_v0_t0
 BV bnd x62_v1_t0
 BV bnd x63_v1_t0
 BV bnd x64_v1_t0
 BV bnd x65_v1_t0
 BV bnd x66_v1_t0
 BV bnd x67_v2_t0
 BV bnd x68_v2_t0
 BV bnd x69_v2_t0
 BV bnd x70_v2_t0
 BV bnd x71_v2_t0
 BV bnd x72_v3_t0
 BV bnd x73_v3_t0
 BV bnd x74_v3_t0
 BV bnd x75_v3_t0
 BV bnd x76_v3_t0
 BV bnd x77_v4_t0
 BV bnd x78_v4_t0
 BV bnd x79_v4_t0
 BV bnd x80_v4_t0
 BV bnd x81_v4_t0
 BV bnd x82_v5_t0
 BV bnd x83_v5_t0
 BV bnd x84_v5_t0
 BV bnd x85_v5_t0
 BV bnd x86_v5_t0
 BV bnd x87_v6_t0
 BV bnd x88_v6_t0
 BV bnd x89_v6_t0
 BV bnd x90_v6_t0
 BV bnd x91_v6_t0
 BV bnd x92_v7_t0
 BV bnd x93_v7_t0
 BV bnd x94_v7_t0
 BV bnd x95_v7_t0
 BV bnd x96_v7_t0
 BV bnd x97_v8_t0
 BV bnd x98_v8_t0
 BV bnd x99_v8_t0
 BV bnd x100_v8_t0
 BV bnd x101_v8_t0
 BV bnd x102_v9_t0
 BV bnd x103_v9_t0
 BV bnd x104_v9_t0
 BV bnd x105_v9_t0
 BV bnd x106_v9_t0
 BV bnd x107_v10_t0
 BV bnd x108_v10_t0
 BV bnd x109_v10_t0
 BV bnd x110_v10_t0
 BV bnd x111_v10_t0
 LO bnd y0 1.0
 UP bnd y0 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 UP bnd z_t0_4 1.0
 UP bnd z_t0_5 1.0
 UP bnd z_t0_6 1.0
 UP bnd z_t0_7 1.0
 UP bnd z_t0_8 1.0
 UP bnd z_t0_9 1.0
 UP bnd z_t0_10 1.0
 UP bnd z_t0_11 1.0
 BV bnd tot_t0_0
ENDATA
