NAME cluttered-35-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.5980603038351449
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.3118138116557985
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.502967572615896
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.5476348197403662
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.5546171089691736
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 1.5268122970419586
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v0_t0 obj 1.5969032434017096
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x7_v0_t0 obj 1.596206970702311
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x8_v1_t0 obj 1.0350325465425456
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 1.0617488542369273
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 1.1518836330261206
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 1.0826989941834477
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 1.0493457168617508
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 1.0454658065277624
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 1.120968949160564
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v2_t0 obj 0.7046367238673433
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.8061241264895529
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.7322231131165242
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.7155027413275098
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.7030237274039559
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.7075427790216327
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v2_t0 obj 0.7207537314835294
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x22_v2_t0 obj 0.7614458342133076
 x22_v2_t0 one_v2 1.0
 x22_v2_t0 teammax_t0 1.0
 x22_v2_t0 teammin_t0 -1.0
 x22_v2_t0 slots_t0 -1.0
 x22_v2_t0 window_x22 1.0
 x23_v2_t0 obj 0.9147009171799365
 x23_v2_t0 one_v2 1.0
 x23_v2_t0 teammax_t0 1.0
 x23_v2_t0 teammin_t0 -1.0
 x23_v2_t0 slots_t0 -1.0
 x23_v2_t0 window_x23 1.0
 x24_v2_t0 obj 0.8070869838010443
 x24_v2_t0 one_v2 1.0
 x24_v2_t0 teammax_t0 1.0
 x24_v2_t0 teammin_t0 -1.0
 x24_v2_t0 slots_t0 -1.0
 x24_v2_t0 window_x24 1.0
 x25_v2_t0 obj 0.7582934965751508
 x25_v2_t0 one_v2 1.0
 x25_v2_t0 teammax_t0 1.0
 x25_v2_t0 teammin_t0 -1.0
 x25_v2_t0 slots_t0 -1.0
 x25_v2_t0 window_x25 1.0
 x26_v3_t0 obj 0.7574501352315747
 x26_v3_t0 one_v3 1.0
 x26_v3_t0 teammax_t0 1.0
 x26_v3_t0 teammin_t0 -1.0
 x26_v3_t0 slots_t0 -1.0
 x26_v3_t0 window_x26 1.0
 x27_v3_t0 obj 0.7682756011711608
 x27_v3_t0 one_v3 1.0
 x27_v3_t0 teammax_t0 1.0
 x27_v3_t0 teammin_t0 -1.0
 x27_v3_t0 slots_t0 -1.0
 x27_v3_t0 window_x27 1.0
 x28_v3_t0 obj 0.9680577549470732
 x28_v3_t0 one_v3 1.0
 x28_v3_t0 teammax_t0 1.0
 x28_v3_t0 teammin_t0 -1.0
 x28_v3_t0 slots_t0 -1.0
 x28_v3_t0 window_x28 1.0
 x29_v3_t0 obj 0.8248636981585066
 x29_v3_t0 one_v3 1.0
 x29_v3_t0 teammax_t0 1.0
 x29_v3_t0 teammin_t0 -1.0
 x29_v3_t0 slots_t0 -1.0
 x29_v3_t0 window_x29 1.0
 x30_v3_t0 obj 0.7890896659240749
 x30_v3_t0 one_v3 1.0
 x30_v3_t0 teammax_t0 1.0
 x30_v3_t0 teammin_t0 -1.0
 x30_v3_t0 slots_t0 -1.0
 x30_v3_t0 window_x30 1.0
 x31_v3_t0 obj 0.7697105297813183
 x31_v3_t0 one_v3 1.0
 x31_v3_t0 teammax_t0 1.0
 x31_v3_t0 teammin_t0 -1.0
 x31_v3_t0 slots_t0 -1.0
 x31_v3_t0 window_x31 1.0
 x32_v3_t0 obj 0.760906948130356
 x32_v3_t0 one_v3 1.0
 x32_v3_t0 teammax_t0 1.0
 x32_v3_t0 teammin_t0 -1.0
 x32_v3_t0 slots_t0 -1.0
 x32_v3_t0 window_x32 1.0
 x33_v3_t0 obj 0.7592501181676963
 x33_v3_t0 one_v3 1.0
 x33_v3_t0 teammax_t0 1.0
 x33_v3_t0 teammin_t0 -1.0
 x33_v3_t0 slots_t0 -1.0
 x33_v3_t0 window_x33 1.0
 x34_v3_t0 obj 0.7665495004153174
 x34_v3_t0 one_v3 1.0
 x34_v3_t0 teammax_t0 1.0
 x34_v3_t0 teammin_t0 -1.0
 x34_v3_t0 slots_t0 -1.0
 x34_v3_t0 window_x34 1.0
 x35_v3_t0 obj 0.7822551194385403
 x35_v3_t0 one_v3 1.0
 x35_v3_t0 teammax_t0 1.0
 x35_v3_t0 teammin_t0 -1.0
 x35_v3_t0 slots_t0 -1.0
 x35_v3_t0 window_x35 1.0
 x36_v3_t0 obj 0.807034910680992
 x36_v3_t0 one_v3 1.0
 x36_v3_t0 teammax_t0 1.0
 x36_v3_t0 teammin_t0 -1.0
 x36_v3_t0 slots_t0 -1.0
 x36_v3_t0 window_x36 1.0
 x37_v3_t0 obj 0.8651233385002243
 x37_v3_t0 one_v3 1.0
 x37_v3_t0 teammax_t0 1.0
 x37_v3_t0 teammin_t0 -1.0
 x37_v3_t0 slots_t0 -1.0
 x37_v3_t0 window_x37 1.0
 x38_v4_t0 obj 1.2931982980417138
 x38_v4_t0 one_v4 1.0
 x38_v4_t0 teammax_t0 1.0
 x38_v4_t0 teammin_t0 -1.0
 x38_v4_t0 slots_t0 -1.0
 x38_v4_t0 window_x38 1.0
 x39_v4_t0 obj 1.1195210051021387
 x39_v4_t0 one_v4 1.0
 x39_v4_t0 teammax_t0 1.0
 x39_v4_t0 teammin_t0 -1.0
 x39_v4_t0 slots_t0 -1.0
 x39_v4_t0 window_x39 1.0
 x40_v4_t0 obj 1.3136683920164778
 x40_v4_t0 one_v4 1.0
 x40_v4_t0 teammax_t0 1.0
 x40_v4_t0 teammin_t0 -1.0
 x40_v4_t0 slots_t0 -1.0
 x40_v4_t0 window_x40 1.0
 x41_v4_t0 obj 1.3144078469484684
 x41_v4_t0 one_v4 1.0
 x41_v4_t0 teammax_t0 1.0
 x41_v4_t0 teammin_t0 -1.0
 x41_v4_t0 slots_t0 -1.0
 x41_v4_t0 window_x41 1.0
 x42_v4_t0 obj 1.3072200484567102
 x42_v4_t0 one_v4 1.0
 x42_v4_t0 teammax_t0 1.0
 x42_v4_t0 teammin_t0 -1.0
 x42_v4_t0 slots_t0 -1.0
 x42_v4_t0 window_x42 1.0
 x43_v4_t0 obj 1.2998611858412321
 x43_v4_t0 one_v4 1.0
 x43_v4_t0 teammax_t0 1.0
 x43_v4_t0 teammin_t0 -1.0
 x43_v4_t0 slots_t0 -1.0
 x43_v4_t0 window_x43 1.0
 x44_v4_t0 obj 1.3104601112979837
 x44_v4_t0 one_v4 1.0
 x44_v4_t0 teammax_t0 1.0
 x44_v4_t0 teammin_t0 -1.0
 x44_v4_t0 slots_t0 -1.0
 x44_v4_t0 window_x44 1.0
 x45_v4_t0 obj 1.3041406441053756
 x45_v4_t0 one_v4 1.0
 x45_v4_t0 teammax_t0 1.0
 x45_v4_t0 teammin_t0 -1.0
 x45_v4_t0 slots_t0 -1.0
 x45_v4_t0 window_x45 1.0
 x46_v5_t0 obj 0.6717456140583276
 x46_v5_t0 one_v5 1.0
 x46_v5_t0 teammax_t0 1.0
 x46_v5_t0 teammin_t0 -1.0
 x46_v5_t0 slots_t0 -1.0
 x46_v5_t0 window_x46 1.0
 x47_v5_t0 obj 0.6952413230627085
 x47_v5_t0 one_v5 1.0
 x47_v5_t0 teammax_t0 1.0
 x47_v5_t0 teammin_t0 -1.0
 x47_v5_t0 slots_t0 -1.0
 x47_v5_t0 window_x47 1.0
 x48_v5_t0 obj 0.7927067654963611
 x48_v5_t0 one_v5 1.0
 x48_v5_t0 teammax_t0 1.0
 x48_v5_t0 teammin_t0 -1.0
 x48_v5_t0 slots_t0 -1.0
 x48_v5_t0 window_x48 1.0
 x49_v5_t0 obj 0.692085074723927
 x49_v5_t0 one_v5 1.0
 x49_v5_t0 teammax_t0 1.0
 x49_v5_t0 teammin_t0 -1.0
 x49_v5_t0 slots_t0 -1.0
 x49_v5_t0 window_x49 1.0
 x50_v5_t0 obj 0.6728978327737392
 x50_v5_t0 one_v5 1.0
 x50_v5_t0 teammax_t0 1.0
 x50_v5_t0 teammin_t0 -1.0
 x50_v5_t0 slots_t0 -1.0
 x50_v5_t0 window_x50 1.0
 x51_v5_t0 obj 0.6862205635065093
 x51_v5_t0 one_v5 1.0
 x51_v5_t0 teammax_t0 1.0
 x51_v5_t0 teammin_t0 -1.0
 x51_v5_t0 slots_t0 -1.0
 x51_v5_t0 window_x51 1.0
 x52_v5_t0 obj 0.702814790103554
 x52_v5_t0 one_v5 1.0
 x52_v5_t0 teammax_t0 1.0
 x52_v5_t0 teammin_t0 -1.0
 x52_v5_t0 slots_t0 -1.0
 x52_v5_t0 window_x52 1.0
 x53_v5_t0 obj 0.7311836090201875
 x53_v5_t0 one_v5 1.0
 x53_v5_t0 teammax_t0 1.0
 x53_v5_t0 teammin_t0 -1.0
 x53_v5_t0 slots_t0 -1.0
 x53_v5_t0 window_x53 1.0
 x54_v5_t0 obj 0.7761531435410074
 x54_v5_t0 one_v5 1.0
 x54_v5_t0 teammax_t0 1.0
 x54_v5_t0 teammin_t0 -1.0
 x54_v5_t0 slots_t0 -1.0
 x54_v5_t0 window_x54 1.0
 x55_v5_t0 obj 0.8815175290122828
 x55_v5_t0 one_v5 1.0
 x55_v5_t0 teammax_t0 1.0
 x55_v5_t0 teammin_t0 -1.0
 x55_v5_t0 slots_t0 -1.0
 x55_v5_t0 window_x55 1.0
 x56_v6_t0 obj 0.9023925585419452
 x56_v6_t0 one_v6 1.0
 x56_v6_t0 teammax_t0 1.0
 x56_v6_t0 teammin_t0 -1.0
 x56_v6_t0 slots_t0 -1.0
 x56_v6_t0 window_x56 1.0
 x57_v6_t0 obj 1.3263293847401898
 x57_v6_t0 one_v6 1.0
 x57_v6_t0 teammax_t0 1.0
 x57_v6_t0 teammin_t0 -1.0
 x57_v6_t0 slots_t0 -1.0
 x57_v6_t0 window_x57 1.0
 x58_v6_t0 obj 0.9091002435974458
 x58_v6_t0 one_v6 1.0
 x58_v6_t0 teammax_t0 1.0
 x58_v6_t0 teammin_t0 -1.0
 x58_v6_t0 slots_t0 -1.0
 x58_v6_t0 window_x58 1.0
 x59_v6_t0 obj 0.9226405584401787
 x59_v6_t0 one_v6 1.0
 x59_v6_t0 teammax_t0 1.0
 x59_v6_t0 teammin_t0 -1.0
 x59_v6_t0 slots_t0 -1.0
 x59_v6_t0 window_x59 1.0
 x60_v6_t0 obj 0.9499279365519375
 x60_v6_t0 one_v6 1.0
 x60_v6_t0 teammax_t0 1.0
 x60_v6_t0 teammin_t0 -1.0
 x60_v6_t0 slots_t0 -1.0
 x60_v6_t0 window_x60 1.0
 x61_v6_t0 obj 1.0188655670059474
 x61_v6_t0 one_v6 1.0
 x61_v6_t0 teammax_t0 1.0
 x61_v6_t0 teammin_t0 -1.0
 x61_v6_t0 slots_t0 -1.0
 x61_v6_t0 window_x61 1.0
 x62_v6_t0 obj 1.5394662301196207
 x62_v6_t0 one_v6 1.0
 x62_v6_t0 teammax_t0 1.0
 x62_v6_t0 teammin_t0 -1.0
 x62_v6_t0 slots_t0 -1.0
 x62_v6_t0 window_x62 1.0
 x63_v6_t0 obj 0.9540112324022652
 x63_v6_t0 one_v6 1.0
 x63_v6_t0 teammax_t0 1.0
 x63_v6_t0 teammin_t0 -1.0
 x63_v6_t0 slots_t0 -1.0
 x63_v6_t0 window_x63 1.0
 x64_v6_t0 obj 0.9194624571071568
 x64_v6_t0 one_v6 1.0
 x64_v6_t0 teammax_t0 1.0
 x64_v6_t0 teammin_t0 -1.0
 x64_v6_t0 slots_t0 -1.0
 x64_v6_t0 window_x64 1.0
 x65_v6_t0 obj 0.9073540684629412
 x65_v6_t0 one_v6 1.0
 x65_v6_t0 teammax_t0 1.0
 x65_v6_t0 teammin_t0 -1.0
 x65_v6_t0 slots_t0 -1.0
 x65_v6_t0 window_x65 1.0
 x66_v7_t0 obj 0.6920947690132389
 x66_v7_t0 one_v7 1.0
 x66_v7_t0 teammax_t0 1.0
 x66_v7_t0 teammin_t0 -1.0
 x66_v7_t0 slots_t0 -1.0
 x66_v7_t0 window_x66 1.0
 x67_v7_t0 obj 0.7786819372122031
 x67_v7_t0 one_v7 1.0
 x67_v7_t0 teammax_t0 1.0
 x67_v7_t0 teammin_t0 -1.0
 x67_v7_t0 slots_t0 -1.0
 x67_v7_t0 window_x67 1.0
 x68_v7_t0 obj 0.7216349591102267
 x68_v7_t0 one_v7 1.0
 x68_v7_t0 teammax_t0 1.0
 x68_v7_t0 teammin_t0 -1.0
 x68_v7_t0 slots_t0 -1.0
 x68_v7_t0 window_x68 1.0
 x69_v7_t0 obj 0.698884631318577
 x69_v7_t0 one_v7 1.0
 x69_v7_t0 teammax_t0 1.0
 x69_v7_t0 teammin_t0 -1.0
 x69_v7_t0 slots_t0 -1.0
 x69_v7_t0 window_x69 1.0
 x70_v7_t0 obj 0.6940970767245623
 x70_v7_t0 one_v7 1.0
 x70_v7_t0 teammax_t0 1.0
 x70_v7_t0 teammin_t0 -1.0
 x70_v7_t0 slots_t0 -1.0
 x70_v7_t0 window_x70 1.0
 x71_v7_t0 obj 0.7031209519389556
 x71_v7_t0 one_v7 1.0
 x71_v7_t0 teammax_t0 1.0
 x71_v7_t0 teammin_t0 -1.0
 x71_v7_t0 slots_t0 -1.0
 x71_v7_t0 window_x71 1.0
 x72_v7_t0 obj 0.7245883097049242
 x72_v7_t0 one_v7 1.0
 x72_v7_t0 teammax_t0 1.0
 x72_v7_t0 teammin_t0 -1.0
 x72_v7_t0 slots_t0 -1.0
 x72_v7_t0 window_x72 1.0
 x73_v7_t0 obj 0.7681444192370117
 x73_v7_t0 one_v7 1.0
 x73_v7_t0 teammax_t0 1.0
 x73_v7_t0 teammin_t0 -1.0
 x73_v7_t0 slots_t0 -1.0
 x73_v7_t0 window_x73 1.0
 x74_v7_t0 obj 0.9691995757183403
 x74_v7_t0 one_v7 1.0
 x74_v7_t0 teammax_t0 1.0
 x74_v7_t0 teammin_t0 -1.0
 x74_v7_t0 slots_t0 -1.0
 x74_v7_t0 window_x74 1.0
 x75_v7_t0 obj 1.3155545739980923
 x75_v7_t0 one_v7 1.0
 x75_v7_t0 teammax_t0 1.0
 x75_v7_t0 teammin_t0 -1.0
 x75_v7_t0 slots_t0 -1.0
 x75_v7_t0 window_x75 1.0
 x76_v7_t0 obj 0.7691133046344578
 x76_v7_t0 one_v7 1.0
 x76_v7_t0 teammax_t0 1.0
 x76_v7_t0 teammin_t0 -1.0
 x76_v7_t0 slots_t0 -1.0
 x76_v7_t0 window_x76 1.0
 x77_v8_t0 obj 0.866229723207575
 x77_v8_t0 one_v8 1.0
 x77_v8_t0 teammax_t0 1.0
 x77_v8_t0 teammin_t0 -1.0
 x77_v8_t0 slots_t0 -1.0
 x77_v8_t0 window_x77 1.0
 x78_v8_t0 obj 0.8877225931053782
 x78_v8_t0 one_v8 1.0
 x78_v8_t0 teammax_t0 1.0
 x78_v8_t0 teammin_t0 -1.0
 x78_v8_t0 slots_t0 -1.0
 x78_v8_t0 window_x78 1.0
 x79_v8_t0 obj 0.8880129169849639
 x79_v8_t0 one_v8 1.0
 x79_v8_t0 teammax_t0 1.0
 x79_v8_t0 teammin_t0 -1.0
 x79_v8_t0 slots_t0 -1.0
 x79_v8_t0 window_x79 1.0
 x80_v8_t0 obj 0.8999953539870995
 x80_v8_t0 one_v8 1.0
 x80_v8_t0 teammax_t0 1.0
 x80_v8_t0 teammin_t0 -1.0
 x80_v8_t0 slots_t0 -1.0
 x80_v8_t0 window_x80 1.0
 x81_v8_t0 obj 0.8695285743039862
 x81_v8_t0 one_v8 1.0
 x81_v8_t0 teammax_t0 1.0
 x81_v8_t0 teammin_t0 -1.0
 x81_v8_t0 slots_t0 -1.0
 x81_v8_t0 window_x81 1.0
 x82_v8_t0 obj 0.8914148031754131
 x82_v8_t0 one_v8 1.0
 x82_v8_t0 teammax_t0 1.0
 x82_v8_t0 teammin_t0 -1.0
 x82_v8_t0 slots_t0 -1.0
 x82_v8_t0 window_x82 1.0
 x83_v0_t0 obj 1.39324241641609
 x83_v0_t0 one_v0 1.0
 x83_v0_t0 teammax_t0 1.0
 x83_v0_t0 teammin_t0 -1.0
 x83_v0_t0 slots_t0 -1.0
 x83_v0_t0 window_x83 1.0
 x84_v0_t0 obj 1.39324241641609
 x84_v0_t0 one_v0 1.0
 x84_v0_t0 teammax_t0 1.0
 x84_v0_t0 teammin_t0 -1.0
 x84_v0_t0 slots_t0 -1.0
 x84_v0_t0 window_x84 1.0
 x85_v0_t0 obj 1.39324241641609
 x85_v0_t0 one_v0 1.0
 x85_v0_t0 teammax_t0 1.0
 x85_v0_t0 teammin_t0 -1.0
 x85_v0_t0 slots_t0 -1.0
 x85_v0_t0 window_x85 1.0
 x86_v0_t0 obj 1.39324241641609
 x86_v0_t0 one_v0 1.0
 x86_v0_t0 teammax_t0 1.0
 x86_v0_t0 teammin_t0 -1.0
 x86_v0_t0 slots_t0 -1.0
 x86_v0_t0 window_x86 1.0
 x87_v0_t0 obj 1.3949889623570675
 x87_v0_t0 one_v0 1.0
 x87_v0_t0 teammax_t0 1.0
 x87_v0_t0 teammin_t0 -1.0
 x87_v0_t0 slots_t0 -1.0
 x87_v0_t0 window_x87 1.0
 x88_v1_t0 obj 1.45902208320273
 x88_v1_t0 one_v1 1.0
 x88_v1_t0 teammax_t0 1.0
 x88_v1_t0 teammin_t0 -1.0
 x88_v1_t0 slots_t0 -1.0
 x88_v1_t0 window_x88 1.0
 x89_v1_t0 obj 1.279032976113153
 x89_v1_t0 one_v1 1.0
 x89_v1_t0 teammax_t0 1.0
 x89_v1_t0 teammin_t0 -1.0
 x89_v1_t0 slots_t0 -1.0
 x89_v1_t0 window_x89 1.0
 x90_v1_t0 obj 1.2952637693647189
 x90_v1_t0 one_v1 1.0
 x90_v1_t0 teammax_t0 1.0
 x90_v1_t0 teammin_t0 -1.0
 x90_v1_t0 slots_t0 -1.0
 x90_v1_t0 window_x90 1.0
 x91_v1_t0 obj 1.3288393863242163
 x91_v1_t0 one_v1 1.0
 x91_v1_t0 teammax_t0 1.0
 x91_v1_t0 teammin_t0 -1.0
 x91_v1_t0 slots_t0 -1.0
 x91_v1_t0 window_x91 1.0
 x92_v1_t0 obj 1.3460851036675825
 x92_v1_t0 one_v1 1.0
 x92_v1_t0 teammax_t0 1.0
 x92_v1_t0 teammin_t0 -1.0
 x92_v1_t0 slots_t0 -1.0
 x92_v1_t0 window_x92 1.0
 x93_v2_t0 obj 0.8734303698202242
 x93_v2_t0 one_v2 1.0
 x93_v2_t0 teammax_t0 1.0
 x93_v2_t0 teammin_t0 -1.0
 x93_v2_t0 slots_t0 -1.0
 x93_v2_t0 window_x93 1.0
 x94_v2_t0 obj 0.9627769038718232
 x94_v2_t0 one_v2 1.0
 x94_v2_t0 teammax_t0 1.0
 x94_v2_t0 teammin_t0 -1.0
 x94_v2_t0 slots_t0 -1.0
 x94_v2_t0 window_x94 1.0
 x95_v2_t0 obj 0.9646429511458556
 x95_v2_t0 one_v2 1.0
 x95_v2_t0 teammax_t0 1.0
 x95_v2_t0 teammin_t0 -1.0
 x95_v2_t0 slots_t0 -1.0
 x95_v2_t0 window_x95 1.0
 x96_v2_t0 obj 0.9621193878946478
 x96_v2_t0 one_v2 1.0
 x96_v2_t0 teammax_t0 1.0
 x96_v2_t0 teammin_t0 -1.0
 x96_v2_t0 slots_t0 -1.0
 x96_v2_t0 window_x96 1.0
 x97_v2_t0 obj 0.9805326176987689
 x97_v2_t0 one_v2 1.0
 x97_v2_t0 teammax_t0 1.0
 x97_v2_t0 teammin_t0 -1.0
 x97_v2_t0 slots_t0 -1.0
 x97_v2_t0 window_x97 1.0
 x98_v3_t0 obj 0.8312242126580844
 x98_v3_t0 one_v3 1.0
 x98_v3_t0 teammax_t0 1.0
 x98_v3_t0 teammin_t0 -1.0
 x98_v3_t0 slots_t0 -1.0
 x98_v3_t0 window_x98 1.0
 x99_v3_t0 obj 0.877701931270666
 x99_v3_t0 one_v3 1.0
 x99_v3_t0 teammax_t0 1.0
 x99_v3_t0 teammin_t0 -1.0
 x99_v3_t0 slots_t0 -1.0
 x99_v3_t0 window_x99 1.0
 x100_v3_t0 obj 0.8797413083210583
 x100_v3_t0 one_v3 1.0
 x100_v3_t0 teammax_t0 1.0
 x100_v3_t0 teammin_t0 -1.0
 x100_v3_t0 slots_t0 -1.0
 x100_v3_t0 window_x100 1.0
 x101_v3_t0 obj 0.9194884480794867
 x101_v3_t0 one_v3 1.0
 x101_v3_t0 teammax_t0 1.0
 x101_v3_t0 teammin_t0 -1.0
 x101_v3_t0 slots_t0 -1.0
 x101_v3_t0 window_x101 1.0
 x102_v3_t0 obj 0.9391083202870227
 x102_v3_t0 one_v3 1.0
 x102_v3_t0 teammax_t0 1.0
 x102_v3_t0 teammin_t0 -1.0
 x102_v3_t0 slots_t0 -1.0
 x102_v3_t0 window_x102 1.0
 x103_v4_t0 obj 0.9563997539674733
 x103_v4_t0 one_v4 1.0
 x103_v4_t0 teammax_t0 1.0
 x103_v4_t0 teammin_t0 -1.0
 x103_v4_t0 slots_t0 -1.0
 x103_v4_t0 window_x103 1.0
 x104_v4_t0 obj 0.9563997539674733
 x104_v4_t0 one_v4 1.0
 x104_v4_t0 teammax_t0 1.0
 x104_v4_t0 teammin_t0 -1.0
 x104_v4_t0 slots_t0 -1.0
 x104_v4_t0 window_x104 1.0
 x105_v4_t0 obj 0.9563997539674733
 x105_v4_t0 one_v4 1.0
 x105_v4_t0 teammax_t0 1.0
 x105_v4_t0 teammin_t0 -1.0
 x105_v4_t0 slots_t0 -1.0
 x105_v4_t0 window_x105 1.0
 x106_v4_t0 obj 0.9563997539674733
 x106_v4_t0 one_v4 1.0
 x106_v4_t0 teammax_t0 1.0
 x106_v4_t0 teammin_t0 -1.0
 x106_v4_t0 slots_t0 -1.0
 x106_v4_t0 window_x106 1.0
 x107_v4_t0 obj 0.9563997539674733
 x107_v4_t0 one_v4 1.0
 x107_v4_t0 teammax_t0 1.0
 x107_v4_t0 teammin_t0 -1.0
 x107_v4_t0 slots_t0 -1.0
 x107_v4_t0 window_x107 1.0
 x108_v5_t0 obj 1.2059960481338692
 x108_v5_t0 one_v5 1.0
 x108_v5_t0 teammax_t0 1.0
 x108_v5_t0 teammin_t0 -1.0
 x108_v5_t0 slots_t0 -1.0
 x108_v5_t0 window_x108 1.0
 x109_v5_t0 obj 0.7473061711271137
 x109_v5_t0 one_v5 1.0
 x109_v5_t0 teammax_t0 1.0
 x109_v5_t0 teammin_t0 -1.0
 x109_v5_t0 slots_t0 -1.0
 x109_v5_t0 window_x109 1.0
 x110_v5_t0 obj 0.8104114688126158
 x110_v5_t0 one_v5 1.0
 x110_v5_t0 teammax_t0 1.0
 x110_v5_t0 teammin_t0 -1.0
 x110_v5_t0 slots_t0 -1.0
 x110_v5_t0 window_x110 1.0
 x111_v5_t0 obj 0.8787831077609412
 x111_v5_t0 one_v5 1.0
 x111_v5_t0 teammax_t0 1.0
 x111_v5_t0 teammin_t0 -1.0
 x111_v5_t0 slots_t0 -1.0
 x111_v5_t0 window_x111 1.0
 x112_v5_t0 obj 0.8471512729510696
 x112_v5_t0 one_v5 1.0
 x112_v5_t0 teammax_t0 1.0
 x112_v5_t0 teammin_t0 -1.0
 x112_v5_t0 slots_t0 -1.0
 x112_v5_t0 window_x112 1.0
 x113_v6_t0 obj 1.0827251464861958
 x113_v6_t0 one_v6 1.0
 x113_v6_t0 teammax_t0 1.0
 x113_v6_t0 teammin_t0 -1.0
 x113_v6_t0 slots_t0 -1.0
 x113_v6_t0 window_x113 1.0
 x114_v6_t0 obj 1.1818638005673532
 x114_v6_t0 one_v6 1.0
 x114_v6_t0 teammax_t0 1.0
 x114_v6_t0 teammin_t0 -1.0
 x114_v6_t0 slots_t0 -1.0
 x114_v6_t0 window_x114 1.0
 x115_v6_t0 obj 1.8871268242025225
 x115_v6_t0 one_v6 1.0
 x115_v6_t0 teammax_t0 1.0
 x115_v6_t0 teammin_t0 -1.0
 x115_v6_t0 slots_t0 -1.0
 x115_v6_t0 window_x115 1.0
 x116_v6_t0 obj 1.1739496434282537
 x116_v6_t0 one_v6 1.0
 x116_v6_t0 teammax_t0 1.0
 x116_v6_t0 teammin_t0 -1.0
 x116_v6_t0 slots_t0 -1.0
 x116_v6_t0 window_x116 1.0
 x117_v6_t0 obj 1.180354057488611
 x117_v6_t0 one_v6 1.0
 x117_v6_t0 teammax_t0 1.0
 x117_v6_t0 teammin_t0 -1.0
 x117_v6_t0 slots_t0 -1.0
 x117_v6_t0 window_x117 1.0
 x118_v7_t0 obj 0.8581751724250356
 x118_v7_t0 one_v7 1.0
 x118_v7_t0 teammax_t0 1.0
 x118_v7_t0 teammin_t0 -1.0
 x118_v7_t0 slots_t0 -1.0
 x118_v7_t0 window_x118 1.0
 x119_v7_t0 obj 0.9496092859438806
 x119_v7_t0 one_v7 1.0
 x119_v7_t0 teammax_t0 1.0
 x119_v7_t0 teammin_t0 -1.0
 x119_v7_t0 slots_t0 -1.0
 x119_v7_t0 window_x119 1.0
 x120_v7_t0 obj 0.9524944818728924
 x120_v7_t0 one_v7 1.0
 x120_v7_t0 teammax_t0 1.0
 x120_v7_t0 teammin_t0 -1.0
 x120_v7_t0 slots_t0 -1.0
 x120_v7_t0 window_x120 1.0
 x121_v7_t0 obj 0.946110002520301
 x121_v7_t0 one_v7 1.0
 x121_v7_t0 teammax_t0 1.0
 x121_v7_t0 teammin_t0 -1.0
 x121_v7_t0 slots_t0 -1.0
 x121_v7_t0 window_x121 1.0
 x122_v7_t0 obj 0.9644535598227936
 x122_v7_t0 one_v7 1.0
 x122_v7_t0 teammax_t0 1.0
 x122_v7_t0 teammin_t0 -1.0
 x122_v7_t0 slots_t0 -1.0
 x122_v7_t0 window_x122 1.0
 x123_v8_t0 obj 1.2600051656361098
 x123_v8_t0 one_v8 1.0
 x123_v8_t0 teammax_t0 1.0
 x123_v8_t0 teammin_t0 -1.0
 x123_v8_t0 slots_t0 -1.0
 x123_v8_t0 window_x123 1.0
 x124_v8_t0 obj 0.9461461702526037
 x124_v8_t0 one_v8 1.0
 x124_v8_t0 teammax_t0 1.0
 x124_v8_t0 teammin_t0 -1.0
 x124_v8_t0 slots_t0 -1.0
 x124_v8_t0 window_x124 1.0
 x125_v8_t0 obj 0.9903218582469746
 x125_v8_t0 one_v8 1.0
 x125_v8_t0 teammax_t0 1.0
 x125_v8_t0 teammin_t0 -1.0
 x125_v8_t0 slots_t0 -1.0
 x125_v8_t0 window_x125 1.0
 x126_v8_t0 obj 0.9909402378579806
 x126_v8_t0 one_v8 1.0
 x126_v8_t0 teammax_t0 1.0
 x126_v8_t0 teammin_t0 -1.0
 x126_v8_t0 slots_t0 -1.0
 x126_v8_t0 window_x126 1.0
 x127_v8_t0 obj 1.0359638940539706
 x127_v8_t0 one_v8 1.0
 x127_v8_t0 teammax_t0 1.0
 x127_v8_t0 teammin_t0 -1.0
 x127_v8_t0 slots_t0 -1.0
 x127_v8_t0 window_x127 1.0
 y0 obj -10.0
 y0 teammax_t0 -9.0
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
 BV bnd x34_v3_t0
 BV bnd x35_v3_t0
 BV bnd x36_v3_t0
 BV bnd x37_v3_t0
 BV bnd x38_v4_t0
 BV bnd x39_v4_t0
 BV bnd x40_v4_t0
 BV bnd x41_v4_t0
 BV bnd x42_v4_t0
 BV bnd x43_v4_t0
 BV bnd x44_v4_t0
 BV bnd x45_v4_t0
 BV bnd x46_v5_t0
 BV bnd x47_v5_t0
 BV bnd x48_v5_t0
 BV bnd x49_v5_t0
 BV bnd x50_v5_t0
 BV bnd x51_v5_t0
 BV bnd x52_v5_t0
 BV bnd x53_v5_t0
 BV bnd x54_v5_t0
 BV bnd x55_v5_t0
 BV bnd x56_v6_t0
 BV bnd x57_v6_t0
 BV bnd x58_v6_t0
 BV bnd x59_v6_t0
 BV bnd x60_v6_t0
 BV bnd x61_v6_t0
 BV bnd x62_v6_t0
 BV bnd x63_v6_t0
 BV bnd x64_v6_t0
 BV bnd x65_v6_t0
 BV bnd x66_v7_t0
 BV bnd x67_v7_t0
 BV bnd x68_v7_t0
 BV bnd x69_v7_t0
 BV bnd x70_v7_t0
 BV bnd x71_v7_t0
 BV bnd x72_v7_t0
 BV bnd x73_v7_t0
 BV bnd x74_v7_t0
 BV bnd x75_v7_t0
 BV bnd x76_v7_t0
 BV bnd x77_v8_t0
 BV bnd x78_v8_t0
 BV bnd x79_v8_t0
 BV bnd x80_v8_t0
 BV bnd x81_v8_t0
 BV bnd x82_v8_t0
 BV bnd x83_v0_t0
 BV bnd x84_v0_t0
 BV bnd x85_v0_t0
 BV bnd x86_v0_t0
 BV bnd x87_v0_t0
 BV bnd x88_v1_t0
 BV bnd x89_v1_t0
 BV bnd x90_v1_t0
 BV bnd x91_v1_t0
 BV bnd x92_v1_t0
 BV bnd x93_v2_t0
 BV bnd x94_v2_t0
 BV bnd x95_v2_t0
 BV bnd x96_v2_t0
 BV bnd x97_v2_t0
 BV bnd x98_v3_t0
 BV bnd x99_v3_t0
 BV bnd x100_v3_t0
 BV bnd x101_v3_t0
 BV bnd x102_v3_t0
 BV bnd x103_v4_t0
 BV bnd x104_v4_t0
 BV bnd x105_v4_t0
 BV bnd x106_v4_t0
 BV bnd x107_v4_t0
 BV bnd x108_v5_t0
 BV bnd x109_v5_t0
 BV bnd x110_v5_t0
 BV bnd x111_v5_t0
 BV bnd x112_v5_t0
 BV bnd x113_v6_t0
 BV bnd x114_v6_t0
 BV bnd x115_v6_t0
 BV bnd x116_v6_t0
 BV bnd x117_v6_t0
 BV bnd x118_v7_t0
 BV bnd x119_v7_t0
 BV bnd x120_v7_t0
 BV bnd x121_v7_t0
 BV bnd x122_v7_t0
 BV bnd x123_v8_t0
 BV bnd x124_v8_t0
 BV bnd x125_v8_t0
 BV bnd x126_v8_t0
 BV bnd x127_v8_t0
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
 BV bnd tot_t0_0
ENDATA
