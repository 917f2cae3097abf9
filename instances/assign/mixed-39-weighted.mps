NAME mixed-39-weighted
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 1.463212936347678
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x1_v0_t0 obj 1.5890024963439497
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x2_v0_t0 obj 1.749703744004242
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x3_v0_t0 obj 1.5805960866347968
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x4_v0_t0 obj 1.4398162376481394
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x5_v0_t0 obj 1.5069841374913606
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x6_v1_t0 obj 1.0134214315464876
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x7_v1_t0 obj 1.0237560417021232
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x8_v1_t0 obj 1.1647228361863364
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x9_v1_t0 obj 1.081057454674678
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x10_v1_t0 obj 1.0443528467111824
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x11_v1_t0 obj 1.0264883686549773
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x12_v1_t0 obj 1.019927790701711
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x13_v1_t0 obj 1.0637631707036646
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x14_v1_t0 obj 1.4942200007215531
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x15_v2_t0 obj 0.1935869234813861
 x15_v2_t0 one_v2 1.0
 x15_v2_t0 teammax_t0 1.0
 x15_v2_t0 teammin_t0 -1.0
 x15_v2_t0 slots_t0 -1.0
 x15_v2_t0 window_x15 1.0
 x16_v2_t0 obj 0.27997816142822834
 x16_v2_t0 one_v2 1.0
 x16_v2_t0 teammax_t0 1.0
 x16_v2_t0 teammin_t0 -1.0
 x16_v2_t0 slots_t0 -1.0
 x16_v2_t0 window_x16 1.0
 x17_v2_t0 obj 0.22323766730873384
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x18_v2_t0 obj 0.20374322467877892
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x19_v2_t0 obj 0.2466439365651329
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x20_v2_t0 obj 0.343567015279477
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x21_v3_t0 obj 0.4824191926000354
 x21_v3_t0 one_v3 1.0
 x21_v3_t0 teammax_t0 1.0
 x21_v3_t0 teammin_t0 -1.0
 x21_v3_t0 slots_t0 -1.0
 x21_v3_t0 window_x21 1.0
 x22_v3_t0 obj 0.49030258962917495
 x22_v3_t0 one_v3 1.0
 x22_v3_t0 teammax_t0 1.0
 x22_v3_t0 teammin_t0 -1.0
 x22_v3_t0 slots_t0 -1.0
 x22_v3_t0 window_x22 1.0
 x23_v3_t0 obj 0.531377203810795
 x23_v3_t0 one_v3 1.0
 x23_v3_t0 teammax_t0 1.0
 x23_v3_t0 teammin_t0 -1.0
 x23_v3_t0 slots_t0 -1.0
 x23_v3_t0 window_x23 1.0
 x24_v4_t0 obj 1.010735642104653
 x24_v4_t0 one_v4 1.0
 x24_v4_t0 teammax_t0 1.0
 x24_v4_t0 teammin_t0 -1.0
 x24_v4_t0 slots_t0 -1.0
 x24_v4_t0 window_x24 1.0
 x25_v4_t0 obj 1.1191292329263516
 x25_v4_t0 one_v4 1.0
 x25_v4_t0 teammax_t0 1.0
 x25_v4_t0 teammin_t0 -1.0
 x25_v4_t0 slots_t0 -1.0
 x25_v4_t0 window_x25 1.0
 x26_v4_t0 obj 1.0493688651195232
 x26_v4_t0 one_v4 1.0
 x26_v4_t0 teammax_t0 1.0
 x26_v4_t0 teammin_t0 -1.0
 x26_v4_t0 slots_t0 -1.0
 x26_v4_t0 window_x26 1.0
 x27_v4_t0 obj 1.0055472159497845
 x27_v4_t0 one_v4 1.0
 x27_v4_t0 teammax_t0 1.0
 x27_v4_t0 teammin_t0 -1.0
 x27_v4_t0 slots_t0 -1.0
 x27_v4_t0 window_x27 1.0
 x28_v4_t0 obj 1.012525957037903
 x28_v4_t0 one_v4 1.0
 x28_v4_t0 teammax_t0 1.0
 x28_v4_t0 teammin_t0 -1.0
 x28_v4_t0 slots_t0 -1.0
 x28_v4_t0 window_x28 1.0
 x29_v5_t0 obj 0.7265749579812115
 x29_v5_t0 one_v5 1.0
 x29_v5_t0 teammax_t0 1.0
 x29_v5_t0 teammin_t0 -1.0
 x29_v5_t0 slots_t0 -1.0
 x29_v5_t0 window_x29 1.0
 x30_v5_t0 obj 0.7490555212418556
 x30_v5_t0 one_v5 1.0
 x30_v5_t0 teammax_t0 1.0
 x30_v5_t0 teammin_t0 -1.0
 x30_v5_t0 slots_t0 -1.0
 x30_v5_t0 window_x30 1.0
 x31_v5_t0 obj 0.7222009483125083
 x31_v5_t0 one_v5 1.0
 x31_v5_t0 teammax_t0 1.0
 x31_v5_t0 teammin_t0 -1.0
 x31_v5_t0 slots_t0 -1.0
 x31_v5_t0 window_x31 1.0
 x32_v5_t0 obj 0.7722264827196217
 x32_v5_t0 one_v5 1.0
 x32_v5_t0 teammax_t0 1.0
 x32_v5_t0 teammin_t0 -1.0
 x32_v5_t0 slots_t0 -1.0
 x32_v5_t0 window_x32 1.0
 x33_v5_t0 obj 1.1240679422576112
 x33_v5_t0 one_v5 1.0
 x33_v5_t0 teammax_t0 1.0
 x33_v5_t0 teammin_t0 -1.0
 x33_v5_t0 slots_t0 -1.0
 x33_v5_t0 window_x33 1.0
 x34_v5_t0 obj 1.2956539246424148
 x34_v5_t0 one_v5 1.0
 x34_v5_t0 teammax_t0 1.0
 x34_v5_t0 teammin_t0 -1.0
 x34_v5_t0 slots_t0 -1.0
 x34_v5_t0 window_x34 1.0
 x35_v5_t0 obj 0.838569027506272
 x35_v5_t0 one_v5 1.0
 x35_v5_t0 teammax_t0 1.0
 x35_v5_t0 teammin_t0 -1.0
 x35_v5_t0 slots_t0 -1.0
 x35_v5_t0 window_x35 1.0
 x36_v5_t0 obj 0.7862403742588432
 x36_v5_t0 one_v5 1.0
 x36_v5_t0 teammax_t0 1.0
 x36_v5_t0 teammin_t0 -1.0
 x36_v5_t0 slots_t0 -1.0
 x36_v5_t0 window_x36 1.0
 x37_v6_t0 obj 0.13496315847768275
 x37_v6_t0 one_v6 1.0
 x37_v6_t0 teammax_t0 1.0
 x37_v6_t0 teammin_t0 -1.0
 x37_v6_t0 slots_t0 -1.0
 x37_v6_t0 window_x37 1.0
 x38_v6_t0 obj 0.13496315847768275
 x38_v6_t0 one_v6 1.0
 x38_v6_t0 teammax_t0 1.0
 x38_v6_t0 teammin_t0 -1.0
 x38_v6_t0 slots_t0 -1.0
 x38_v6_t0 window_x38 1.0
 x39_v6_t0 obj 0.13496315847768275
 x39_v6_t0 one_v6 1.0
 x39_v6_t0 teammax_t0 1.0
 x39_v6_t0 teammin_t0 -1.0
 x39_v6_t0 slots_t0 -1.0
 x39_v6_t0 window_x39 1.0
 x40_v6_t0 obj 0.13496315847768275
 x40_v6_t0 one_v6 1.0
 x40_v6_t0 teammax_t0 1.0
 x40_v6_t0 teammin_t0 -1.0
 x40_v6_t0 slots_t0 -1.0
 x40_v6_t0 window_x40 1.0
 x41_v6_t0 obj 0.13496315847768275
 x41_v6_t0 one_v6 1.0
 x41_v6_t0 teammax_t0 1.0
 x41_v6_t0 teammin_t0 -1.0
 x41_v6_t0 slots_t0 -1.0
 x41_v6_t0 window_x41 1.0
 x42_v7_t0 obj 0.732781763404279
 x42_v7_t0 one_v7 1.0
 x42_v7_t0 teammax_t0 1.0
 x42_v7_t0 teammin_t0 -1.0
 x42_v7_t0 slots_t0 -1.0
 x42_v7_t0 window_x42 1.0
 x43_v7_t0 obj 0.9795503009718628
 x43_v7_t0 one_v7 1.0
 x43_v7_t0 teammax_t0 1.0
 x43_v7_t0 teammin_t0 -1.0
 x43_v7_t0 slots_t0 -1.0
 x43_v7_t0 window_x43 1.0
 x44_v7_t0 obj 0.7933386529246182
 x44_v7_t0 one_v7 1.0
 x44_v7_t0 teammax_t0 1.0
 x44_v7_t0 teammin_t0 -1.0
 x44_v7_t0 slots_t0 -1.0
 x44_v7_t0 window_x44 1.0
 x45_v7_t0 obj 0.7333593592722581
 x45_v7_t0 one_v7 1.0
 x45_v7_t0 teammax_t0 1.0
 x45_v7_t0 teammin_t0 -1.0
 x45_v7_t0 slots_t0 -1.0
 x45_v7_t0 window_x45 1.0
 x46_v7_t0 obj 0.7577626256409782
 x46_v7_t0 one_v7 1.0
 x46_v7_t0 teammax_t0 1.0
 x46_v7_t0 teammin_t0 -1.0
 x46_v7_t0 slots_t0 -1.0
 x46_v7_t0 window_x46 1.0
 x47_v7_t0 obj 0.7982263632716147
 x47_v7_t0 one_v7 1.0
 x47_v7_t0 teammax_t0 1.0
 x47_v7_t0 teammin_t0 -1.0
 x47_v7_t0 slots_t0 -1.0
 x47_v7_t0 window_x47 1.0
 x48_v7_t0 obj 1.184329788079142
 x48_v7_t0 one_v7 1.0
 x48_v7_t0 teammax_t0 1.0
 x48_v7_t0 teammin_t0 -1.0
 x48_v7_t0 slots_t0 -1.0
 x48_v7_t0 window_x48 1.0
 x49_v8_t0 obj 1.4018450986262945
 x49_v8_t0 one_v8 1.0
 x49_v8_t0 teammax_t0 1.0
 x49_v8_t0 teammin_t0 -1.0
 x49_v8_t0 slots_t0 -1.0
 x49_v8_t0 window_x49 1.0
 x50_v8_t0 obj 1.5057163439140382
 x50_v8_t0 one_v8 1.0
 x50_v8_t0 teammax_t0 1.0
 x50_v8_t0 teammin_t0 -1.0
 x50_v8_t0 slots_t0 -1.0
 x50_v8_t0 window_x50 1.0
 x51_v8_t0 obj 1.4429109994123224
 x51_v8_t0 one_v8 1.0
 x51_v8_t0 teammax_t0 1.0
 x51_v8_t0 teammin_t0 -1.0
 x51_v8_t0 slots_t0 -1.0
 x51_v8_t0 window_x51 1.0
 x52_v8_t0 obj 1.3676475769320677
 x52_v8_t0 one_v8 1.0
 x52_v8_t0 teammax_t0 1.0
 x52_v8_t0 teammin_t0 -1.0
 x52_v8_t0 slots_t0 -1.0
 x52_v8_t0 window_x52 1.0
 x53_v8_t0 obj 1.4476154349367558
 x53_v8_t0 one_v8 1.0
 x53_v8_t0 teammax_t0 1.0
 x53_v8_t0 teammin_t0 -1.0
 x53_v8_t0 slots_t0 -1.0
 x53_v8_t0 window_x53 1.0
 x54_v8_t0 obj 1.4163575849166108
 x54_v8_t0 one_v8 1.0
 x54_v8_t0 teammax_t0 1.0
 x54_v8_t0 teammin_t0 -1.0
 x54_v8_t0 slots_t0 -1.0
 x54_v8_t0 window_x54 1.0
 x55_v0_t0 obj 1.6043343097335112
 x55_v0_t0 one_v0 1.0
 x55_v0_t0 teammax_t0 1.0
 x55_v0_t0 teammin_t0 -1.0
 x55_v0_t0 slots_t0 -1.0
 x55_v0_t0 window_x55 1.0
 x56_v0_t0 obj 1.5451140087637234
 x56_v0_t0 one_v0 1.0
 x56_v0_t0 teammax_t0 1.0
 x56_v0_t0 teammin_t0 -1.0
 x56_v0_t0 slots_t0 -1.0
 x56_v0_t0 window_x56 1.0
 x57_v0_t0 obj 1.5463024672189842
 x57_v0_t0 one_v0 1.0
 x57_v0_t0 teammax_t0 1.0
 x57_v0_t0 teammin_t0 -1.0
 x57_v0_t0 slots_t0 -1.0
 x57_v0_t0 window_x57 1.0
 x58_v0_t0 obj 1.6655973523092218
 x58_v0_t0 one_v0 1.0
 x58_v0_t0 teammax_t0 1.0
 x58_v0_t0 teammin_t0 -1.0
 x58_v0_t0 slots_t0 -1.0
 x58_v0_t0 window_x58 1.0
 x59_v0_t0 obj 1.6075655097946946
 x59_v0_t0 one_v0 1.0
 x59_v0_t0 teammax_t0 1.0
 x59_v0_t0 teammin_t0 -1.0
 x59_v0_t0 slots_t0 -1.0
 x59_v0_t0 window_x59 1.0
 x60_v1_t0 obj 1.1625644486456954
 x60_v1_t0 one_v1 1.0
 x60_v1_t0 teammax_t0 1.0
 x60_v1_t0 teammin_t0 -1.0
 x60_v1_t0 slots_t0 -1.0
 x60_v1_t0 window_x60 1.0
 x61_v1_t0 obj 1.1416354055704518
 x61_v1_t0 one_v1 1.0
 x61_v1_t0 teammax_t0 1.0
 x61_v1_t0 teammin_t0 -1.0
 x61_v1_t0 slots_t0 -1.0
 x61_v1_t0 window_x61 1.0
 x62_v1_t0 obj 1.0991552164730296
 x62_v1_t0 one_v1 1.0
 x62_v1_t0 teammax_t0 1.0
 x62_v1_t0 teammin_t0 -1.0
 x62_v1_t0 slots_t0 -1.0
 x62_v1_t0 window_x62 1.0
 x63_v1_t0 obj 1.100476848978572
 x63_v1_t0 one_v1 1.0
 x63_v1_t0 teammax_t0 1.0
 x63_v1_t0 teammin_t0 -1.0
 x63_v1_t0 slots_t0 -1.0
 x63_v1_t0 window_x63 1.0
 x64_v1_t0 obj 1.1583727923455283
 x64_v1_t0 one_v1 1.0
 x64_v1_t0 teammax_t0 1.0
 x64_v1_t0 teammin_t0 -1.0
 x64_v1_t0 slots_t0 -1.0
 x64_v1_t0 window_x64 1.0
 x65_v2_t0 obj 0.21101660189342752
 x65_v2_t0 one_v2 1.0
 x65_v2_t0 teammax_t0 1.0
 x65_v2_t0 teammin_t0 -1.0
 x65_v2_t0 slots_t0 -1.0
 x65_v2_t0 window_x65 1.0
 x66_v2_t0 obj 0.22348858546617684
 x66_v2_t0 one_v2 1.0
 x66_v2_t0 teammax_t0 1.0
 x66_v2_t0 teammin_t0 -1.0
 x66_v2_t0 slots_t0 -1.0
 x66_v2_t0 window_x66 1.0
 x67_v2_t0 obj 0.22478665413754517
 x67_v2_t0 one_v2 1.0
 x67_v2_t0 teammax_t0 1.0
 x67_v2_t0 teammin_t0 -1.0
 x67_v2_t0 slots_t0 -1.0
 x67_v2_t0 window_x67 1.0
 x68_v2_t0 obj 0.2205711670650243
 x68_v2_t0 one_v2 1.0
 x68_v2_t0 teammax_t0 1.0
 x68_v2_t0 teammin_t0 -1.0
 x68_v2_t0 slots_t0 -1.0
 x68_v2_t0 window_x68 1.0
 x69_v2_t0 obj 0.2205711670650243
 x69_v2_t0 one_v2 1.0
 x69_v2_t0 teammax_t0 1.0
 x69_v2_t0 teammin_t0 -1.0
 x69_v2_t0 slots_t0 -1.0
 x69_v2_t0 window_x69 1.0
 x70_v3_t0 obj 0.5150885880280032
 x70_v3_t0 one_v3 1.0
 x70_v3_t0 teammax_t0 1.0
 x70_v3_t0 teammin_t0 -1.0
 x70_v3_t0 slots_t0 -1.0
 x70_v3_t0 window_x70 1.0
 x71_v3_t0 obj 0.5679780700062825
 x71_v3_t0 one_v3 1.0
 x71_v3_t0 teammax_t0 1.0
 x71_v3_t0 teammin_t0 -1.0
 x71_v3_t0 slots_t0 -1.0
 x71_v3_t0 window_x71 1.0
 x72_v3_t0 obj 0.5679780700062825
 x72_v3_t0 one_v3 1.0
 x72_v3_t0 teammax_t0 1.0
 x72_v3_t0 teammin_t0 -1.0
 x72_v3_t0 slots_t0 -1.0
 x72_v3_t0 window_x72 1.0
 x73_v3_t0 obj 0.5150885880280032
 x73_v3_t0 one_v3 1.0
 x73_v3_t0 teammax_t0 1.0
 x73_v3_t0 teammin_t0 -1.0
 x73_v3_t0 slots_t0 -1.0
 x73_v3_t0 window_x73 1.0
 x74_v3_t0 obj 0.6253535283298941
 x74_v3_t0 one_v3 1.0
 x74_v3_t0 teammax_t0 1.0
 x74_v3_t0 teammin_t0 -1.0
 x74_v3_t0 slots_t0 -1.0
 x74_v3_t0 window_x74 1.0
 x75_v4_t0 obj 1.4438980821785536
 x75_v4_t0 one_v4 1.0
 x75_v4_t0 teammax_t0 1.0
 x75_v4_t0 teammin_t0 -1.0
 x75_v4_t0 slots_t0 -1.0
 x75_v4_t0 window_x75 1.0
 x76_v4_t0 obj 1.4438980821785536
 x76_v4_t0 one_v4 1.0
 x76_v4_t0 teammax_t0 1.0
 x76_v4_t0 teammin_t0 -1.0
 x76_v4_t0 slots_t0 -1.0
 x76_v4_t0 window_x76 1.0
 x77_v4_t0 obj 1.4451933729995514
 x77_v4_t0 one_v4 1.0
 x77_v4_t0 teammax_t0 1.0
 x77_v4_t0 teammin_t0 -1.0
 x77_v4_t0 slots_t0 -1.0
 x77_v4_t0 window_x77 1.0
 x78_v4_t0 obj 1.4451933729995514
 x78_v4_t0 one_v4 1.0
 x78_v4_t0 teammax_t0 1.0
 x78_v4_t0 teammin_t0 -1.0
 x78_v4_t0 slots_t0 -1.0
 x78_v4_t0 window_x78 1.0
 x79_v4_t0 obj 1.4599206297464737
 x79_v4_t0 one_v4 1.0
 x79_v4_t0 teammax_t0 1.0
 x79_v4_t0 teammin_t0 -1.0
 x79_v4_t0 slots_t0 -1.0
 x79_v4_t0 window_x79 1.0
 x80_v5_t0 obj 0.7858792077690226
 x80_v5_t0 one_v5 1.0
 x80_v5_t0 teammax_t0 1.0
 x80_v5_t0 teammin_t0 -1.0
 x80_v5_t0 slots_t0 -1.0
 x80_v5_t0 window_x80 1.0
 x81_v5_t0 obj 0.7820937853004055
 x81_v5_t0 one_v5 1.0
 x81_v5_t0 teammax_t0 1.0
 x81_v5_t0 teammin_t0 -1.0
 x81_v5_t0 slots_t0 -1.0
 x81_v5_t0 window_x81 1.0
 x82_v5_t0 obj 0.783298745293675
 x82_v5_t0 one_v5 1.0
 x82_v5_t0 teammax_t0 1.0
 x82_v5_t0 teammin_t0 -1.0
 x82_v5_t0 slots_t0 -1.0
 x82_v5_t0 window_x82 1.0
 x83_v5_t0 obj 0.8466605414895683
 x83_v5_t0 one_v5 1.0
 x83_v5_t0 teammax_t0 1.0
 x83_v5_t0 teammin_t0 -1.0
 x83_v5_t0 slots_t0 -1.0
 x83_v5_t0 window_x83 1.0
 x84_v5_t0 obj 0.7856325995190494
 x84_v5_t0 one_v5 1.0
 x84_v5_t0 teammax_t0 1.0
 x84_v5_t0 teammin_t0 -1.0
 x84_v5_t0 slots_t0 -1.0
 x84_v5_t0 window_x84 1.0
 x85_v6_t0 obj 0.13496315847768275
 x85_v6_t0 one_v6 1.0
 x85_v6_t0 teammax_t0 1.0
 x85_v6_t0 teammin_t0 -1.0
 x85_v6_t0 slots_t0 -1.0
 x85_v6_t0 window_x85 1.0
 x86_v6_t0 obj 0.13496315847768275
 x86_v6_t0 one_v6 1.0
 x86_v6_t0 teammax_t0 1.0
 x86_v6_t0 teammin_t0 -1.0
 x86_v6_t0 slots_t0 -1.0
 x86_v6_t0 window_x86 1.0
 x87_v6_t0 obj 0.13496315847768275
 x87_v6_t0 one_v6 1.0
 x87_v6_t0 teammax_t0 1.0
 x87_v6_t0 teammin_t0 -1.0
 x87_v6_t0 slots_t0 -1.0
 x87_v6_t0 window_x87 1.0
 x88_v6_t0 obj 0.13496315847768275
 x88_v6_t0 one_v6 1.0
 x88_v6_t0 teammax_t0 1.0
 x88_v6_t0 teammin_t0 -1.0
 x88_v6_t0 slots_t0 -1.0
 x88_v6_t0 window_x88 1.0
 x89_v6_t0 obj 0.13496315847768275
 x89_v6_t0 one_v6 1.0
 x89_v6_t0 teammax_t0 1.0
 x89_v6_t0 teammin_t0 -1.0
 x89_v6_t0 slots_t0 -1.0
 x89_v6_t0 window_x89 1.0
 x90_v7_t0 obj 1.164069113127046
 x90_v7_t0 one_v7 1.0
 x90_v7_t0 teammax_t0 1.0
 x90_v7_t0 teammin_t0 -1.0
 x90_v7_t0 slots_t0 -1.0
 x90_v7_t0 window_x90 1.0
 x91_v7_t0 obj 0.7917204131454809
 x91_v7_t0 one_v7 1.0
 x91_v7_t0 teammax_t0 1.0
 x91_v7_t0 teammin_t0 -1.0
 x91_v7_t0 slots_t0 -1.0
 x91_v7_t0 window_x91 1.0
 x92_v7_t0 obj 0.8519377743507368
 x92_v7_t0 one_v7 1.0
 x92_v7_t0 teammax_t0 1.0
 x92_v7_t0 teammin_t0 -1.0
 x92_v7_t0 slots_t0 -1.0
 x92_v7_t0 window_x92 1.0
 x93_v7_t0 obj 0.8589318938547387
 x93_v7_t0 one_v7 1.0
 x93_v7_t0 teammax_t0 1.0
 x93_v7_t0 teammin_t0 -1.0
 x93_v7_t0 slots_t0 -1.0
 x93_v7_t0 window_x93 1.0
 x94_v7_t0 obj 0.8039963430792489
 x94_v7_t0 one_v7 1.0
 x94_v7_t0 teammax_t0 1.0
 x94_v7_t0 teammin_t0 -1.0
 x94_v7_t0 slots_t0 -1.0
 x94_v7_t0 window_x94 1.0
 x95_v8_t0 obj 1.3740328352556976
 x95_v8_t0 one_v8 1.0
 x95_v8_t0 teammax_t0 1.0
 x95_v8_t0 teammin_t0 -1.0
 x95_v8_t0 slots_t0 -1.0
 x95_v8_t0 window_x95 1.0
 x96_v8_t0 obj 1.324484624947757
 x96_v8_t0 one_v8 1.0
 x96_v8_t0 teammax_t0 1.0
 x96_v8_t0 teammin_t0 -1.0
 x96_v8_t0 slots_t0 -1.0
 x96_v8_t0 window_x96 1.0
 x97_v8_t0 obj 1.3257469628378944
 x97_v8_t0 one_v8 1.0
 x97_v8_t0 teammax_t0 1.0
 x97_v8_t0 teammin_t0 -1.0
 x97_v8_t0 slots_t0 -1.0
 x97_v8_t0 window_x97 1.0
 x98_v8_t0 obj 1.4331392074667817
 x98_v8_t0 one_v8 1.0
 x98_v8_t0 teammax_t0 1.0
 x98_v8_t0 teammin_t0 -1.0
 x98_v8_t0 slots_t0 -1.0
 x98_v8_t0 window_x98 1.0
 x99_v8_t0 obj 1.384853335048978
 x99_v8_t0 one_v8 1.0
 x99_v8_t0 teammax_t0 1.0
 x99_v8_t0 teammin_t0 -1.0
 x99_v8_t0 slots_t0 -1.0
 x99_v8_t0 window_x99 1.0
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
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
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
 BV bnd x21_v3_t0
 BV bnd x22_v3_t0
 BV bnd x23_v3_t0
 BV bnd x24_v4_t0
 BV bnd x25_v4_t0
 BV bnd x26_v4_t0
 BV bnd x27_v4_t0
 BV bnd x28_v4_t0
 BV bnd x29_v5_t0
 BV bnd x30_v5_t0
 BV bnd x31_v5_t0
 BV bnd x32_v5_t0
 BV bnd x33_v5_t0
 BV bnd x34_v5_t0
 BV bnd x35_v5_t0
 BV bnd x36_v5_t0
 BV bnd x37_v6_t0
 BV bnd x38_v6_t0
 BV bnd x39_v6_t0
 BV bnd x40_v6_t0
 BV bnd x41_v6_t0
 BV bnd x42_v7_t0
 BV bnd x43_v7_t0
 BV bnd x44_v7_t0
 BV bnd x45_v7_t0
 BV bnd x46_v7_t0
 BV bnd x47_v7_t0
 BV bnd x48_v7_t0
 BV bnd x49_v8_t0
 BV bnd x50_v8_t0
 BV bnd x51_v8_t0
 BV bnd x52_v8_t0
 BV bnd x53_v8_t0
 BV bnd x54_v8_t0
 BV bnd x55_v0_t0
 BV bnd x56_v0_t0
 BV bnd x57_v0_t0
 BV bnd x58_v0_t0
 BV bnd x59_v0_t0
 BV bnd x60_v1_t0
 BV bnd x61_v1_t0
 BV bnd x62_v1_t0
 BV bnd x63_v1_t0
 BV bnd x64_v1_t0
 BV bnd x65_v2_t0
 BV bnd x66_v2_t0
 BV bnd x67_v2_t0
 BV bnd x68_v2_t0
 BV bnd x69_v2_t0
 BV bnd x70_v3_t0
 BV bnd x71_v3_t0
 BV bnd x72_v3_t0
 BV bnd x73_v3_t0
 BV bnd x74_v3_t0
 BV bnd x75_v4_t0
 BV bnd x76_v4_t0
 BV bnd x77_v4_t0
 BV bnd x78_v4_t0
 BV bnd x79_v4_t0
 BV bnd x80_v5_t0
 BV bnd x81_v5_t0
 BV bnd x82_v5_t0
 BV bnd x83_v5_t0
 BV bnd x84_v5_t0
 BV bnd x85_v6_t0
 BV bnd x86_v6_t0
 BV bnd x87_v6_t0
 BV bnd x88_v6_t0
 BV bnd x89_v6_t0
 BV bnd x90_v7_t0
 BV bnd x91_v7_t0
 BV bnd x92_v7_t0
 BV bnd x93_v7_t0
 BV bnd x94_v7_t0
 BV bnd x95_v8_t0
 BV bnd x96_v8_t0
 BV bnd x97_v8_t0
 BV bnd x98_v8_t0
 BV bnd x99_v8_t0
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
