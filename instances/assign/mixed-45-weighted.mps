NAME mixed-45-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.8802078613726543
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.2235531607131735
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 0.8633798145702977
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.1841161661528723
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.1811459727740847
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 0.8829319343508114
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 0.8742903897311247
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 0.8741467409033112
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v1_t0 obj 1.5961150168320417
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 1.7120234994356065
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 1.562755707637482
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 1.5668921120767167
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 1.5645137285579926
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 1.541418690380443
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v2_t0 obj 0.9294906524650516
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x15_v2_t0 obj 0.9294906524650516
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.9294906524650516
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.9294906524650516
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.9294906524650516
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.9294906524650516
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.9294906524650516
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.9294906524650516
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v3_t0 obj 0.19352453111883244
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x23_v3_t0 obj 0.19437151490799306
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x24_v3_t0 obj 0.20225688807796918
 x24_v3_t0 one_v3 1.0
 x24_v3_t0 teammax_t0 1.0
 x24_v3_t0 teammin_t0 -1.0
 x24_v3_t0 slots_t0 -1.0
 x24_v3_t0 window_x24 1.0
 x25_v3_t0 obj 0.23626966489567783
 x25_v3_t0 one_v3 1.0
 x25_v3_t0 teammax_t0 1.0
 x25_v3_t0 teammin_t0 -1.0
 x25_v3_t0 slots_t0 -1.0
 x25_v3_t0 window_x25 1.0
 x26_v3_t0 obj 0.3200399223218752
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v4_t0 obj 0.29214671730381564
 x27_v4_t0 one_v4 1.0
 x27_v4_t0 teammax_t0 1.0
 x27_v4_t0 teammin_t0 -1.0
 x27_v4_t0 slots_t0 -1.0
 x27_v4_t0 window_x27 1.0
 x28_v4_t0 obj 0.2949117733073843
 x28_v4_t0 one_v4 1.0
 x28_v4_t0 teammax_t0 1.0
 x28_v4_t0 teammin_t0 -1.0
 x28_v4_t0 slots_t0 -1.0
 x28_v4_t0 window_x28 1.0
 x29_v4_t0 obj 0.3057092310489293
 x29_v4_t0 one_v4 1.0
 x29_v4_t0 teammax_t0 1.0
 x29_v4_t0 teammin_t0 -1.0
 x29_v4_t0 slots_t0 -1.0
 x29_v4_t0 window_x29 1.0
 x30_v4_t0 obj 0.3381826449114212
 x30_v4_t0 one_v4 1.0
 x30_v4_t0 teammax_t0 1.0
 x30_v4_t0 teammin_t0 -1.0
 x30_v4_t0 slots_t0 -1.0
 x30_v4_t0 window_x30 1.0
 x31_v4_t0 obj 0.42856801428446384
 x31_v4_t0 one_v4 1.0
 x31_v4_t0 teammax_t0 1.0
 x31_v4_t0 teammin_t0 -1.0
 x31_v4_t0 slots_t0 -1.0
 x31_v4_t0 window_x31 1.0
 x32_v4_t0 obj 0.4554744855597214
 x32_v4_t0 one_v4 1.0
 x32_v4_t0 teammax_t0 1.0
 x32_v4_t0 teammin_t0 -1.0
 x32_v4_t0 slots_t0 -1.0
 x32_v4_t0 window_x32 1.0
 x33_v4_t0 obj 0.5096463467370547
 x33_v4_t0 one_v4 1.0
 x33_v4_t0 teammax_t0 1.0
 x33_v4_t0 teammin_t0 -1.0
 x33_v4_t0 slots_t0 -1.0
 x33_v4_t0 window_x33 1.0
 x34_v4_t0 obj 0.383804721771227
 x34_v4_t0 one_v4 1.0
 x34_v4_t0 teammax_t0 1.0
 x34_v4_t0 teammin_t0 -1.0
 x34_v4_t0 slots_t0 -1.0
 x34_v4_t0 window_x34 1.0
 x35_v4_t0 obj 0.33289896532102853
 x35_v4_t0 one_v4 1.0
 x35_v4_t0 teammax_t0 1.0
 x35_v4_t0 teammin_t0 -1.0
 x35_v4_t0 slots_t0 -1.0
 x35_v4_t0 window_x35 1.0
 x36_v4_t0 obj 0.3115124356824586
 x36_v4_t0 one_v4 1.0
 x36_v4_t0 teammax_t0 1.0
 x36_v4_t0 teammin_t0 -1.0
 x36_v4_t0 slots_t0 -1.0
 x36_v4_t0 window_x36 1.0
 x37_v5_t0 obj 0.40115085298858677
 x37_v5_t0 one_v5 1.0
 x37_v5_t0 teammax_t0 1.0
 x37_v5_t0 teammin_t0 -1.0
 x37_v5_t0 slots_t0 -1.0
 x37_v5_t0 window_x37 1.0
 x38_v5_t0 obj 0.5070942753605651
 x38_v5_t0 one_v5 1.0
 x38_v5_t0 teammax_t0 1.0
 x38_v5_t0 teammin_t0 -1.0
 x38_v5_t0 slots_t0 -1.0
 x38_v5_t0 window_x38 1.0
 x39_v5_t0 obj 0.43944531362104183
 x39_v5_t0 one_v5 1.0
 x39_v5_t0 teammax_t0 1.0
 x39_v5_t0 teammin_t0 -1.0
 x39_v5_t0 slots_t0 -1.0
 x39_v5_t0 window_x39 1.0
 x40_v5_t0 obj 0.437424956951287
 x40_v5_t0 one_v5 1.0
 x40_v5_t0 teammax_t0 1.0
 x40_v5_t0 teammin_t0 -1.0
 x40_v5_t0 slots_t0 -1.0
 x40_v5_t0 window_x40 1.0
 x41_v6_t0 obj 0.7631542216050335
 x41_v6_t0 one_v6 1.0
 x41_v6_t0 teammax_t0 1.0
 x41_v6_t0 teammin_t0 -1.0
 x41_v6_t0 slots_t0 -1.0
 x41_v6_t0 window_x41 1.0
 x42_v6_t0 obj 0.8852515893703856
 x42_v6_t0 one_v6 1.0
 x42_v6_t0 teammax_t0 1.0
 x42_v6_t0 teammin_t0 -1.0
 x42_v6_t0 slots_t0 -1.0
 x42_v6_t0 window_x42 1.0
 x43_v6_t0 obj 0.7828712528189522
 x43_v6_t0 one_v6 1.0
 x43_v6_t0 teammax_t0 1.0
 x43_v6_t0 teammin_t0 -1.0
 x43_v6_t0 slots_t0 -1.0
 x43_v6_t0 window_x43 1.0
 x44_v6_t0 obj 0.8232635801130251
 x44_v6_t0 one_v6 1.0
 x44_v6_t0 teammax_t0 1.0
 x44_v6_t0 teammin_t0 -1.0
 x44_v6_t0 slots_t0 -1.0
 x44_v6_t0 window_x44 1.0
 x45_v6_t0 obj 0.9504438357600038
 x45_v6_t0 one_v6 1.0
 x45_v6_t0 teammax_t0 1.0
 x45_v6_t0 teammin_t0 -1.0
 x45_v6_t0 slots_t0 -1.0
 x45_v6_t0 window_x45 1.0
 x46_v6_t0 obj 0.9378981426073567
 x46_v6_t0 one_v6 1.0
 x46_v6_t0 teammax_t0 1.0
 x46_v6_t0 teammin_t0 -1.0
 x46_v6_t0 slots_t0 -1.0
 x46_v6_t0 window_x46 1.0
 x47_v6_t0 obj 0.7873644838985571
 x47_v6_t0 one_v6 1.0
 x47_v6_t0 teammax_t0 1.0
 x47_v6_t0 teammin_t0 -1.0
 x47_v6_t0 slots_t0 -1.0
 x47_v6_t0 window_x47 1.0
 x48_v7_t0 obj 0.7757317736890748
 x48_v7_t0 one_v7 1.0
 x48_v7_t0 teammax_t0 1.0
 x48_v7_t0 teammin_t0 -1.0
 x48_v7_t0 slots_t0 -1.0
 x48_v7_t0 window_x48 1.0
 x49_v7_t0 obj 0.7889704955705757
 x49_v7_t0 one_v7 1.0
 x49_v7_t0 teammax_t0 1.0
 x49_v7_t0 teammin_t0 -1.0
 x49_v7_t0 slots_t0 -1.0
 x49_v7_t0 window_x49 1.0
 x50_v7_t0 obj 0.781143609654611
 x50_v7_t0 one_v7 1.0
 x50_v7_t0 teammax_t0 1.0
 x50_v7_t0 teammin_t0 -1.0
 x50_v7_t0 slots_t0 -1.0
 x50_v7_t0 window_x50 1.0
 x51_v7_t0 obj 0.8265537188668541
 x51_v7_t0 one_v7 1.0
 x51_v7_t0 teammax_t0 1.0
 x51_v7_t0 teammin_t0 -1.0
 x51_v7_t0 slots_t0 -1.0
 x51_v7_t0 window_x51 1.0
 x52_v0_t0 obj 1.2811598425147241
 x52_v0_t0 one_v0 1.0
 x52_v0_t0 teammax_t0 1.0
 x52_v0_t0 teammin_t0 -1.0
 x52_v0_t0 slots_t0 -1.0
 x52_v0_t0 window_x52 1.0
 x53_v0_t0 obj 1.2811598425147241
 x53_v0_t0 one_v0 1.0
 x53_v0_t0 teammax_t0 1.0
 x53_v0_t0 teammin_t0 -1.0
 x53_v0_t0 slots_t0 -1.0
 x53_v0_t0 window_x53 1.0
 x54_v0_t0 obj 1.2511632908432384
 x54_v0_t0 one_v0 1.0
 x54_v0_t0 teammax_t0 1.0
 x54_v0_t0 teammin_t0 -1.0
 x54_v0_t0 slots_t0 -1.0
 x54_v0_t0 window_x54 1.0
 x55_v0_t0 obj 1.2511632908432384
 x55_v0_t0 one_v0 1.0
 x55_v0_t0 teammax_t0 1.0
 x55_v0_t0 teammin_t0 -1.0
 x55_v0_t0 slots_t0 -1.0
 x55_v0_t0 window_x55 1.0
 x56_v0_t0 obj 1.329374521603371
 x56_v0_t0 one_v0 1.0
 x56_v0_t0 teammax_t0 1.0
 x56_v0_t0 teammin_t0 -1.0
 x56_v0_t0 slots_t0 -1.0
 x56_v0_t0 window_x56 1.0
 x57_v1_t0 obj 1.37809970351194
 x57_v1_t0 one_v1 1.0
 x57_v1_t0 teammax_t0 1.0
 x57_v1_t0 teammin_t0 -1.0
 x57_v1_t0 slots_t0 -1.0
 x57_v1_t0 window_x57 1.0
 x58_v1_t0 obj 1.3662517570372779
 x58_v1_t0 one_v1 1.0
 x58_v1_t0 teammax_t0 1.0
 x58_v1_t0 teammin_t0 -1.0
 x58_v1_t0 slots_t0 -1.0
 x58_v1_t0 window_x58 1.0
 x59_v1_t0 obj 1.6784449516163797
 x59_v1_t0 one_v1 1.0
 x59_v1_t0 teammax_t0 1.0
 x59_v1_t0 teammin_t0 -1.0
 x59_v1_t0 slots_t0 -1.0
 x59_v1_t0 window_x59 1.0
 x60_v1_t0 obj 1.376434722324472
 x60_v1_t0 one_v1 1.0
 x60_v1_t0 teammax_t0 1.0
 x60_v1_t0 teammin_t0 -1.0
 x60_v1_t0 slots_t0 -1.0
 x60_v1_t0 window_x60 1.0
 x61_v1_t0 obj 1.6886279169035734
 x61_v1_t0 one_v1 1.0
 x61_v1_t0 teammax_t0 1.0
 x61_v1_t0 teammin_t0 -1.0
 x61_v1_t0 slots_t0 -1.0
 x61_v1_t0 window_x61 1.0
 x62_v2_t0 obj 0.9294906524650516
 x62_v2_t0 one_v2 1.0
 x62_v2_t0 teammax_t0 1.0
 x62_v2_t0 teammin_t0 -1.0
 x62_v2_t0 slots_t0 -1.0
 x62_v2_t0 window_x62 1.0
 x63_v2_t0 obj 0.9294906524650516
 x63_v2_t0 one_v2 1.0
 x63_v2_t0 teammax_t0 1.0
 x63_v2_t0 teammin_t0 -1.0
 x63_v2_t0 slots_t0 -1.0
 x63_v2_t0 window_x63 1.0
 x64_v2_t0 obj 0.9294906524650516
 x64_v2_t0 one_v2 1.0
 x64_v2_t0 teammax_t0 1.0
 x64_v2_t0 teammin_t0 -1.0
 x64_v2_t0 slots_t0 -1.0
 x64_v2_t0 window_x64 1.0
 x65_v2_t0 obj 0.9294906524650516
 x65_v2_t0 one_v2 1.0
 x65_v2_t0 teammax_t0 1.0
 x65_v2_t0 teammin_t0 -1.0
 x65_v2_t0 slots_t0 -1.0
 x65_v2_t0 window_x65 1.0
 x66_v2_t0 obj 0.9294906524650516
 x66_v2_t0 one_v2 1.0
 x66_v2_t0 teammax_t0 1.0
 x66_v2_t0 teammin_t0 -1.0
 x66_v2_t0 slots_t0 -1.0
 x66_v2_t0 window_x66 1.0
 x67_v3_t0 obj 0.1917215162377139
 x67_v3_t0 one_v3 1.0
 x67_v3_t0 teammax_t0 1.0
 x67_v3_t0 teammin_t0 -1.0
 x67_v3_t0 slots_t0 -1.0
 x67_v3_t0 window_x67 1.0
 x68_v3_t0 obj 0.21168832575828656
 x68_v3_t0 one_v3 1.0
 x68_v3_t0 teammax_t0 1.0
 x68_v3_t0 teammin_t0 -1.0
 x68_v3_t0 slots_t0 -1.0
 x68_v3_t0 window_x68 1.0
 x69_v3_t0 obj 0.21361024415977875
 x69_v3_t0 one_v3 1.0
 x69_v3_t0 teammax_t0 1.0
 x69_v3_t0 teammin_t0 -1.0
 x69_v3_t0 slots_t0 -1.0
 x69_v3_t0 window_x69 1.0
 x70_v3_t0 obj 0.21802997251175324
 x70_v3_t0 one_v3 1.0
 x70_v3_t0 teammax_t0 1.0
 x70_v3_t0 teammin_t0 -1.0
 x70_v3_t0 slots_t0 -1.0
 x70_v3_t0 window_x70 1.0
 x71_v3_t0 obj 0.23959042255187124
 x71_v3_t0 one_v3 1.0
 x71_v3_t0 teammax_t0 1.0
 x71_v3_t0 teammin_t0 -1.0
 x71_v3_t0 slots_t0 -1.0
 x71_v3_t0 window_x71 1.0
 x72_v4_t0 obj 0.26874194339270724
 x72_v4_t0 one_v4 1.0
 x72_v4_t0 teammax_t0 1.0
 x72_v4_t0 teammin_t0 -1.0
 x72_v4_t0 slots_t0 -1.0
 x72_v4_t0 window_x72 1.0
 x73_v4_t0 obj 0.26882373031089346
 x73_v4_t0 one_v4 1.0
 x73_v4_t0 teammax_t0 1.0
 x73_v4_t0 teammin_t0 -1.0
 x73_v4_t0 slots_t0 -1.0
 x73_v4_t0 window_x73 1.0
 x74_v4_t0 obj 0.2768656397739391
 x74_v4_t0 one_v4 1.0
 x74_v4_t0 teammax_t0 1.0
 x74_v4_t0 teammin_t0 -1.0
 x74_v4_t0 slots_t0 -1.0
 x74_v4_t0 window_x74 1.0
 x75_v4_t0 obj 0.2768656397739391
 x75_v4_t0 one_v4 1.0
 x75_v4_t0 teammax_t0 1.0
 x75_v4_t0 teammin_t0 -1.0
 x75_v4_t0 slots_t0 -1.0
 x75_v4_t0 window_x75 1.0
 x76_v4_t0 obj 0.2905177657158377
 x76_v4_t0 one_v4 1.0
 x76_v4_t0 teammax_t0 1.0
 x76_v4_t0 teammin_t0 -1.0
 x76_v4_t0 slots_t0 -1.0
 x76_v4_t0 window_x76 1.0
 x77_v5_t0 obj 0.5599798450796615
 x77_v5_t0 one_v5 1.0
 x77_v5_t0 teammax_t0 1.0
 x77_v5_t0 teammin_t0 -1.0
 x77_v5_t0 slots_t0 -1.0
 x77_v5_t0 window_x77 1.0
 x78_v5_t0 obj 0.6262959690857525
 x78_v5_t0 one_v5 1.0
 x78_v5_t0 teammax_t0 1.0
 x78_v5_t0 teammin_t0 -1.0
 x78_v5_t0 slots_t0 -1.0
 x78_v5_t0 window_x78 1.0
 x79_v5_t0 obj 0.6560798548620292
 x79_v5_t0 one_v5 1.0
 x79_v5_t0 teammax_t0 1.0
 x79_v5_t0 teammin_t0 -1.0
 x79_v5_t0 slots_t0 -1.0
 x79_v5_t0 window_x79 1.0
 x80_v5_t0 obj 0.6564896130832133
 x80_v5_t0 one_v5 1.0
 x80_v5_t0 teammax_t0 1.0
 x80_v5_t0 teammin_t0 -1.0
 x80_v5_t0 slots_t0 -1.0
 x80_v5_t0 window_x80 1.0
 x81_v5_t0 obj 0.6664481925661558
 x81_v5_t0 one_v5 1.0
 x81_v5_t0 teammax_t0 1.0
 x81_v5_t0 teammin_t0 -1.0
 x81_v5_t0 slots_t0 -1.0
 x81_v5_t0 window_x81 1.0
 x82_v6_t0 obj 1.5910236654915022
 x82_v6_t0 one_v6 1.0
 x82_v6_t0 teammax_t0 1.0
 x82_v6_t0 teammin_t0 -1.0
 x82_v6_t0 slots_t0 -1.0
 x82_v6_t0 window_x82 1.0
 x83_v6_t0 obj 1.5712040595277725
 x83_v6_t0 one_v6 1.0
 x83_v6_t0 teammax_t0 1.0
 x83_v6_t0 teammin_t0 -1.0
 x83_v6_t0 slots_t0 -1.0
 x83_v6_t0 window_x83 1.0
 x84_v6_t0 obj 1.561166923107232
 x84_v6_t0 one_v6 1.0
 x84_v6_t0 teammax_t0 1.0
 x84_v6_t0 teammin_t0 -1.0
 x84_v6_t0 slots_t0 -1.0
 x84_v6_t0 window_x84 1.0
 x85_v6_t0 obj 1.556464164055062
 x85_v6_t0 one_v6 1.0
 x85_v6_t0 teammax_t0 1.0
 x85_v6_t0 teammin_t0 -1.0
 x85_v6_t0 slots_t0 -1.0
 x85_v6_t0 window_x85 1.0
 x86_v6_t0 obj 1.6385719394394087
 x86_v6_t0 one_v6 1.0
 x86_v6_t0 teammax_t0 1.0
 x86_v6_t0 teammin_t0 -1.0
 x86_v6_t0 slots_t0 -1.0
 x86_v6_t0 window_x86 1.0
 x87_v7_t0 obj 0.8323505263443682
 x87_v7_t0 one_v7 1.0
 x87_v7_t0 teammax_t0 1.0
 x87_v7_t0 teammin_t0 -1.0
 x87_v7_t0 slots_t0 -1.0
 x87_v7_t0 window_x87 1.0
 x88_v7_t0 obj 0.835985458265607
 x88_v7_t0 one_v7 1.0
 x88_v7_t0 teammax_t0 1.0
 x88_v7_t0 teammin_t0 -1.0
 x88_v7_t0 slots_t0 -1.0
 x88_v7_t0 window_x88 1.0
 x89_v7_t0 obj 0.8405887629148192
 x89_v7_t0 one_v7 1.0
 x89_v7_t0 teammax_t0 1.0
 x89_v7_t0 teammin_t0 -1.0
 x89_v7_t0 slots_t0 -1.0
 x89_v7_t0 window_x89 1.0
 x90_v7_t0 obj 0.8405887629148192
 x90_v7_t0 one_v7 1.0
 x90_v7_t0 teammax_t0 1.0
 x90_v7_t0 teammin_t0 -1.0
 x90_v7_t0 slots_t0 -1.0
 x90_v7_t0 window_x90 1.0
 x91_v7_t0 obj 0.8657292721166383
 x91_v7_t0 one_v7 1.0
 x91_v7_t0 teammax_t0 1.0
 x91_v7_t0 teammin_t0 -1.0
 x91_v7_t0 slots_t0 -1.0
 x91_v7_t0 window_x91 1.0
 y0 obj -10.0
 y0 teammax_t0 -8.0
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
 BV bnd x14_v2_t0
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
 BV bnd x27_v4_t0
 BV bnd x28_v4_t0
 BV bnd x29_v4_t0
 BV bnd x30_v4_t0
 BV bnd x31_v4_t0
 BV bnd x32_v4_t0
 BV bnd x33_v4_t0
 BV bnd x34_v4_t0
 BV bnd x35_v4_t0
 BV bnd x36_v4_t0
 BV bnd x37_v5_t0
 BV bnd x38_v5_t0
 BV bnd x39_v5_t0
 BV bnd x40_v5_t0
 BV bnd x41_v6_t0
 BV bnd x42_v6_t0
 BV bnd x43_v6_t0
 BV bnd x44_v6_t0
 BV bnd x45_v6_t0
 BV bnd x46_v6_t0
 BV bnd x47_v6_t0
 BV bnd x48_v7_t0
 BV bnd x49_v7_t0
 BV bnd x50_v7_t0
 BV bnd x51_v7_t0
 BV bnd x52_v0_t0
 BV bnd x53_v0_t0
 BV bnd x54_v0_t0
 BV bnd x55_v0_t0
 BV bnd x56_v0_t0
 BV bnd x57_v1_t0
 BV bnd x58_v1_t0
 BV bnd x59_v1_t0
 BV bnd x60_v1_t0
 BV bnd x61_v1_t0
 BV bnd x62_v2_t0
 BV bnd x63_v2_t0
 BV bnd x64_v2_t0
 BV bnd x65_v2_t0
 BV bnd x66_v2_t0
 BV bnd x67_v3_t0
 BV bnd x68_v3_t0
 BV bnd x69_v3_t0
 BV bnd x70_v3_t0
 BV bnd x71_v3_t0
 BV bnd x72_v4_t0
 BV bnd x73_v4_t0
 BV bnd x74_v4_t0
 BV bnd x75_v4_t0
 BV bnd x76_v4_t0
 BV bnd x77_v5_t0
 BV bnd x78_v5_t0
 BV bnd x79_v5_t0
 BV bnd x80_v5_t0
 BV bnd x81_v5_t0
 BV bnd x82_v6_t0
 BV bnd x83_v6_t0
 BV bnd x84_v6_t0
 BV bnd x85_v6_t0
 BV bnd x86_v6_t0
 BV bnd x87_v7_t0
 BV bnd x88_v7_t0
 BV bnd x89_v7_t0
 BV bnd x90_v7_t0
 BV bnd x91_v7_t0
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
 BV bnd tot_t0_0
ENDATA
