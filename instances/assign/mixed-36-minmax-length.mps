NAME mixed-36-minmax-length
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
 L bottleneck_x0
 L bottleneck_x1
 L bottleneck_x2
 L bottleneck_x3
 L bottleneck_x4
 L bottleneck_x5
 L bottleneck_x6
 L bottleneck_x7
 L bottleneck_x8
 L bottleneck_x9
 L bottleneck_x10
 L bottleneck_x11
 L bottleneck_x12
 L bottleneck_x13
 L bottleneck_x14
 L bottleneck_x15
 L bottleneck_x16
 L bottleneck_x17
 L bottleneck_x18
 L bottleneck_x19
 L bottleneck_x20
 L bottleneck_x21
 L bottleneck_x22
 L bottleneck_x23
 L bottleneck_x24
 L bottleneck_x25
 L bottleneck_x26
 L bottleneck_x27
 L bottleneck_x28
 L bottleneck_x29
 L bottleneck_x30
 L bottleneck_x31
 L bottleneck_x32
 L bottleneck_x33
 L bottleneck_x34
 L bottleneck_x35
 L bottleneck_x36
 L bottleneck_x37
 L bottleneck_x38
 L bottleneck_x39
 L bottleneck_x40
 L bottleneck_x41
 L bottleneck_x42
 L bottleneck_x43
 L bottleneck_x44
 L bottleneck_x45
 L bottleneck_x46
 L bottleneck_x47
 L bottleneck_x48
 L bottleneck_x49
 L bottleneck_x50
 L bottleneck_x51
 L bottleneck_x52
 L bottleneck_x53
 L bottleneck_x54
 L bottleneck_x55
 L bottleneck_x56
 L bottleneck_x57
 L bottleneck_x58
 L bottleneck_x59
 L bottleneck_x60
 L bottleneck_x61
 L bottleneck_x62
 L bottleneck_x63
 L bottleneck_x64
 L bottleneck_x65
 L bottleneck_x66
 L bottleneck_x67
 L bottleneck_x68
 L bottleneck_x69
 L bottleneck_x70
 L bottleneck_x71
 L bottleneck_x72
 L bottleneck_x73
 L bottleneck_x74
 L bottleneck_x75
 L bottleneck_x76
 L bottleneck_x77
 L bottleneck_x78
 L bottleneck_x79
 L bottleneck_x80
 L bottleneck_x81
 L bottleneck_x82
 L bottleneck_x83
 L bottleneck_x84
 L bottleneck_x85
 L bottleneck_x86
 L bottleneck_x87
 L bottleneck_x88
 L bottleneck_x89
 L bottleneck_x90
 L bottleneck_x91
 L bottleneck_x92
 L bottleneck_x93
 L bottleneck_x94
 L bottleneck_x95
 L bottleneck_x96
 L bottleneck_x97
 L bottleneck_x98
 L bottleneck_x99
 L bottleneck_x100
 L bottleneck_x101
 L bottleneck_x102
 L bottleneck_x103
 L bottleneck_x104
 L bottleneck_x105
 L bottleneck_x106
 L bottleneck_x107
 L bottleneck_x108
 L bottleneck_x109
 L bottleneck_x110
 L bottleneck_x111
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.3942459953342561
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.5499651058833431
 x1_v0_t0 obj 0.39669836212664583
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5500984056227071
 x2_v0_t0 obj 0.40539979828077577
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5506765905134147
 x3_v0_t0 obj 0.39945481784157444
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.550288263371424
 x4_v1_t0 obj 0.3563600277031311
 x4_v1_t0 one_v1 1.0
 x4_v1_t0 teammax_t0 1.0
 x4_v1_t0 teammin_t0 -1.0
 x4_v1_t0 slots_t0 -1.0
 x4_v1_t0 window_x4 1.0
 x4_v1_t0 bottleneck_x4 0.4869948835083417
 x5_v1_t0 obj 0.3924144008116101
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x5_v1_t0 bottleneck_x5 0.5045133801763101
 x6_v1_t0 obj 0.3536094816313665
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.4917296262118238
 x7_v2_t0 obj 0.3978033200647757
 x7_v2_t0 one_v2 1.0
 x7_v2_t0 teammax_t0 1.0
 x7_v2_t0 teammin_t0 -1.0
 x7_v2_t0 slots_t0 -1.0
 x7_v2_t0 window_x7 1.0
 x7_v2_t0 bottleneck_x7 0.7217490889733233
 x8_v2_t0 obj 0.39085758653565084
 x8_v2_t0 one_v2 1.0
 x8_v2_t0 teammax_t0 1.0
 x8_v2_t0 teammin_t0 -1.0
 x8_v2_t0 slots_t0 -1.0
 x8_v2_t0 window_x8 1.0
 x8_v2_t0 bottleneck_x8 0.735411294371565
 x9_v2_t0 obj 0.4030569938251558
 x9_v2_t0 one_v2 1.0
 x9_v2_t0 teammax_t0 1.0
 x9_v2_t0 teammin_t0 -1.0
 x9_v2_t0 slots_t0 -1.0
 x9_v2_t0 window_x9 1.0
 x9_v2_t0 bottleneck_x9 0.7243392423112771
 x10_v2_t0 obj 0.41964404504582004
 x10_v2_t0 one_v2 1.0
 x10_v2_t0 teammax_t0 1.0
 x10_v2_t0 teammin_t0 -1.0
 x10_v2_t0 slots_t0 -1.0
 x10_v2_t0 window_x10 1.0
 x10_v2_t0 bottleneck_x10 0.7450693782204022
 x11_v2_t0 obj 0.4513560848367725
 x11_v2_t0 one_v2 1.0
 x11_v2_t0 teammax_t0 1.0
 x11_v2_t0 teammin_t0 -1.0
 x11_v2_t0 slots_t0 -1.0
 x11_v2_t0 window_x11 1.0
 x11_v2_t0 bottleneck_x11 0.8055358137660382
 x12_v2_t0 obj 0.39517434233542353
 x12_v2_t0 one_v2 1.0
 x12_v2_t0 teammax_t0 1.0
 x12_v2_t0 teammin_t0 -1.0
 x12_v2_t0 slots_t0 -1.0
 x12_v2_t0 window_x12 1.0
 x12_v2_t0 bottleneck_x12 0.8307509165154806
 x13_v2_t0 obj 0.39381945548797337
 x13_v2_t0 one_v2 1.0
 x13_v2_t0 teammax_t0 1.0
 x13_v2_t0 teammin_t0 -1.0
 x13_v2_t0 slots_t0 -1.0
 x13_v2_t0 window_x13 1.0
 x13_v2_t0 bottleneck_x13 0.7745522058821817
 x14_v2_t0 obj 0.39001961091795706
 x14_v2_t0 one_v2 1.0
 x14_v2_t0 teammax_t0 1.0
 x14_v2_t0 teammin_t0 -1.0
 x14_v2_t0 slots_t0 -1.0
 x14_v2_t0 window_x14 1.0
 x14_v2_t0 bottleneck_x14 0.7522387768574184
 x15_v3_t0 obj 0.11871240342853082
 x15_v3_t0 one_v3 1.0
 x15_v3_t0 teammax_t0 1.0
 x15_v3_t0 teammin_t0 -1.0
 x15_v3_t0 slots_t0 -1.0
 x15_v3_t0 window_x15 1.0
 x15_v3_t0 bottleneck_x15 0.3581029143856341
 x16_v3_t0 obj 0.10390120685285385
 x16_v3_t0 one_v3 1.0
 x16_v3_t0 teammax_t0 1.0
 x16_v3_t0 teammin_t0 -1.0
 x16_v3_t0 slots_t0 -1.0
 x16_v3_t0 window_x16 1.0
 x16_v3_t0 bottleneck_x16 0.37333974524788494
 x17_v3_t0 obj 0.12474340766364665
 x17_v3_t0 one_v3 1.0
 x17_v3_t0 teammax_t0 1.0
 x17_v3_t0 teammin_t0 -1.0
 x17_v3_t0 slots_t0 -1.0
 x17_v3_t0 window_x17 1.0
 x17_v3_t0 bottleneck_x17 0.3504028061596333
 x18_v3_t0 obj 0.1155502069384063
 x18_v3_t0 one_v3 1.0
 x18_v3_t0 teammax_t0 1.0
 x18_v3_t0 teammin_t0 -1.0
 x18_v3_t0 slots_t0 -1.0
 x18_v3_t0 window_x18 1.0
 x18_v3_t0 bottleneck_x18 0.4457510274139911
 x19_v3_t0 obj 0.11465776936536091
 x19_v3_t0 one_v3 1.0
 x19_v3_t0 teammax_t0 1.0
 x19_v3_t0 teammin_t0 -1.0
 x19_v3_t0 slots_t0 -1.0
 x19_v3_t0 window_x19 1.0
 x19_v3_t0 bottleneck_x19 0.40026913918285584
 x20_v4_t0 obj 0.10078598294407401
 x20_v4_t0 one_v4 1.0
 x20_v4_t0 teammax_t0 1.0
 x20_v4_t0 teammin_t0 -1.0
 x20_v4_t0 slots_t0 -1.0
 x20_v4_t0 window_x20 1.0
 x20_v4_t0 bottleneck_x20 0.3832967600335393
 x21_v4_t0 obj 0.0968862533382136
 x21_v4_t0 one_v4 1.0
 x21_v4_t0 teammax_t0 1.0
 x21_v4_t0 teammin_t0 -1.0
 x21_v4_t0 slots_t0 -1.0
 x21_v4_t0 window_x21 1.0
 x21_v4_t0 bottleneck_x21 0.4096199929888749
 x22_v4_t0 obj 0.09732289128972026
 x22_v4_t0 one_v4 1.0
 x22_v4_t0 teammax_t0 1.0
 x22_v4_t0 teammin_t0 -1.0
 x22_v4_t0 slots_t0 -1.0
 x22_v4_t0 window_x22 1.0
 x22_v4_t0 bottleneck_x22 0.3893981688373668
 x23_v4_t0 obj 0.10316052354810906
 x23_v4_t0 one_v4 1.0
 x23_v4_t0 teammax_t0 1.0
 x23_v4_t0 teammin_t0 -1.0
 x23_v4_t0 slots_t0 -1.0
 x23_v4_t0 window_x23 1.0
 x23_v4_t0 bottleneck_x23 0.3914558910246252
 x24_v4_t0 obj 0.10742483861798988
 x24_v4_t0 one_v4 1.0
 x24_v4_t0 teammax_t0 1.0
 x24_v4_t0 teammin_t0 -1.0
 x24_v4_t0 slots_t0 -1.0
 x24_v4_t0 window_x24 1.0
 x24_v4_t0 bottleneck_x24 0.4204937510574524
 x25_v4_t0 obj 0.1140418527504656
 x25_v4_t0 one_v4 1.0
 x25_v4_t0 teammax_t0 1.0
 x25_v4_t0 teammin_t0 -1.0
 x25_v4_t0 slots_t0 -1.0
 x25_v4_t0 window_x25 1.0
 x25_v4_t0 bottleneck_x25 0.46666924160882745
 x26_v5_t0 obj 0.09774227624621667
 x26_v5_t0 one_v5 1.0
 x26_v5_t0 teammax_t0 1.0
 x26_v5_t0 teammin_t0 -1.0
 x26_v5_t0 slots_t0 -1.0
 x26_v5_t0 window_x26 1.0
 x26_v5_t0 bottleneck_x26 0.32195247859821724
 x27_v5_t0 obj 0.09614462934393445
 x27_v5_t0 one_v5 1.0
 x27_v5_t0 teammax_t0 1.0
 x27_v5_t0 teammin_t0 -1.0
 x27_v5_t0 slots_t0 -1.0
 x27_v5_t0 window_x27 1.0
 x27_v5_t0 bottleneck_x27 0.32907475044421824
 x28_v5_t0 obj 0.10367167872460929
 x28_v5_t0 one_v5 1.0
 x28_v5_t0 teammax_t0 1.0
 x28_v5_t0 teammin_t0 -1.0
 x28_v5_t0 slots_t0 -1.0
 x28_v5_t0 window_x28 1.0
 x28_v5_t0 bottleneck_x28 0.34254507610193374
 x29_v5_t0 obj 0.10967670309021117
 x29_v5_t0 one_v5 1.0
 x29_v5_t0 teammax_t0 1.0
 x29_v5_t0 teammin_t0 -1.0
 x29_v5_t0 slots_t0 -1.0
 x29_v5_t0 window_x29 1.0
 x29_v5_t0 bottleneck_x29 0.36367348565931834
 x30_v5_t0 obj 0.1325237276046953
 x30_v5_t0 one_v5 1.0
 x30_v5_t0 teammax_t0 1.0
 x30_v5_t0 teammin_t0 -1.0
 x30_v5_t0 slots_t0 -1.0
 x30_v5_t0 window_x30 1.0
 x30_v5_t0 bottleneck_x30 0.44392937285660256
 x31_v6_t0 obj 0.2664859129777119
 x31_v6_t0 one_v6 1.0
 x31_v6_t0 teammax_t0 1.0
 x31_v6_t0 teammin_t0 -1.0
 x31_v6_t0 slots_t0 -1.0
 x31_v6_t0 window_x31 1.0
 x31_v6_t0 bottleneck_x31 0.3723979982359721
 x32_v6_t0 obj 0.27275731204182324
 x32_v6_t0 one_v6 1.0
 x32_v6_t0 teammax_t0 1.0
 x32_v6_t0 teammin_t0 -1.0
 x32_v6_t0 slots_t0 -1.0
 x32_v6_t0 window_x32 1.0
 x32_v6_t0 bottleneck_x32 0.44652044211478936
 x33_v6_t0 obj 0.26624020219326133
 x33_v6_t0 one_v6 1.0
 x33_v6_t0 teammax_t0 1.0
 x33_v6_t0 teammin_t0 -1.0
 x33_v6_t0 slots_t0 -1.0
 x33_v6_t0 window_x33 1.0
 x33_v6_t0 bottleneck_x33 0.4002926833254581
 x34_v6_t0 obj 0.2769118849499852
 x34_v6_t0 one_v6 1.0
 x34_v6_t0 teammax_t0 1.0
 x34_v6_t0 teammin_t0 -1.0
 x34_v6_t0 slots_t0 -1.0
 x34_v6_t0 window_x34 1.0
 x34_v6_t0 bottleneck_x34 0.37479426809672833
 x35_v6_t0 obj 0.32236123722053917
 x35_v6_t0 one_v6 1.0
 x35_v6_t0 teammax_t0 1.0
 x35_v6_t0 teammin_t0 -1.0
 x35_v6_t0 slots_t0 -1.0
 x35_v6_t0 window_x35 1.0
 x35_v6_t0 bottleneck_x35 0.39963703348685
 x36_v7_t0 obj 0.32464219859538274
 x36_v7_t0 one_v7 1.0
 x36_v7_t0 teammax_t0 1.0
 x36_v7_t0 teammin_t0 -1.0
 x36_v7_t0 slots_t0 -1.0
 x36_v7_t0 window_x36 1.0
 x36_v7_t0 bottleneck_x36 0.6769819019233424
 x37_v7_t0 obj 0.34778088151253017
 x37_v7_t0 one_v7 1.0
 x37_v7_t0 teammax_t0 1.0
 x37_v7_t0 teammin_t0 -1.0
 x37_v7_t0 slots_t0 -1.0
 x37_v7_t0 window_x37 1.0
 x37_v7_t0 bottleneck_x37 0.6486128424334356
 x38_v7_t0 obj 0.41773521852635376
 x38_v7_t0 one_v7 1.0
 x38_v7_t0 teammax_t0 1.0
 x38_v7_t0 teammin_t0 -1.0
 x38_v7_t0 slots_t0 -1.0
 x38_v7_t0 window_x38 1.0
 x38_v7_t0 bottleneck_x38 0.6532765747250853
 x39_v7_t0 obj 0.3199282312686637
 x39_v7_t0 one_v7 1.0
 x39_v7_t0 teammax_t0 1.0
 x39_v7_t0 teammin_t0 -1.0
 x39_v7_t0 slots_t0 -1.0
 x39_v7_t0 window_x39 1.0
 x39_v7_t0 bottleneck_x39 0.8401185725355136
 x40_v7_t0 obj 0.31688025061091885
 x40_v7_t0 one_v7 1.0
 x40_v7_t0 teammax_t0 1.0
 x40_v7_t0 teammin_t0 -1.0
 x40_v7_t0 slots_t0 -1.0
 x40_v7_t0 window_x40 1.0
 x40_v7_t0 bottleneck_x40 0.7768128206485145
 x41_v7_t0 obj 0.316914601894647
 x41_v7_t0 one_v7 1.0
 x41_v7_t0 teammax_t0 1.0
 x41_v7_t0 teammin_t0 -1.0
 x41_v7_t0 slots_t0 -1.0
 x41_v7_t0 window_x41 1.0
 x41_v7_t0 bottleneck_x41 0.7391154112676496
 x42_v7_t0 obj 0.3166266971612661
 x42_v7_t0 one_v7 1.0
 x42_v7_t0 teammax_t0 1.0
 x42_v7_t0 teammin_t0 -1.0
 x42_v7_t0 slots_t0 -1.0
 x42_v7_t0 window_x42 1.0
 x42_v7_t0 bottleneck_x42 0.7108654688833244
 x43_v8_t0 obj 0.2903512968879865
 x43_v8_t0 one_v8 1.0
 x43_v8_t0 teammax_t0 1.0
 x43_v8_t0 teammin_t0 -1.0
 x43_v8_t0 slots_t0 -1.0
 x43_v8_t0 window_x43 1.0
 x43_v8_t0 bottleneck_x43 0.7739414837370362
 x44_v8_t0 obj 0.44629320035926906
 x44_v8_t0 one_v8 1.0
 x44_v8_t0 teammax_t0 1.0
 x44_v8_t0 teammin_t0 -1.0
 x44_v8_t0 slots_t0 -1.0
 x44_v8_t0 window_x44 1.0
 x44_v8_t0 bottleneck_x44 0.673930166988312
 x45_v8_t0 obj 0.2995013741936872
 x45_v8_t0 one_v8 1.0
 x45_v8_t0 teammax_t0 1.0
 x45_v8_t0 teammin_t0 -1.0
 x45_v8_t0 slots_t0 -1.0
 x45_v8_t0 window_x45 1.0
 x45_v8_t0 bottleneck_x45 0.7769266551903076
 x46_v8_t0 obj 0.3109796979532198
 x46_v8_t0 one_v8 1.0
 x46_v8_t0 teammax_t0 1.0
 x46_v8_t0 teammin_t0 -1.0
 x46_v8_t0 slots_t0 -1.0
 x46_v8_t0 window_x46 1.0
 x46_v8_t0 bottleneck_x46 0.7802625025171724
 x47_v9_t0 obj 0.9130319510187134
 x47_v9_t0 one_v9 1.0
 x47_v9_t0 teammax_t0 1.0
 x47_v9_t0 teammin_t0 -1.0
 x47_v9_t0 slots_t0 -1.0
 x47_v9_t0 window_x47 1.0
 x47_v9_t0 bottleneck_x47 0.2025746398025156
 x48_v9_t0 obj 0.9130319510187134
 x48_v9_t0 one_v9 1.0
 x48_v9_t0 teammax_t0 1.0
 x48_v9_t0 teammin_t0 -1.0
 x48_v9_t0 slots_t0 -1.0
 x48_v9_t0 window_x48 1.0
 x48_v9_t0 bottleneck_x48 0.2025746398025156
 x49_v9_t0 obj 0.9130319510187134
 x49_v9_t0 one_v9 1.0
 x49_v9_t0 teammax_t0 1.0
 x49_v9_t0 teammin_t0 -1.0
 x49_v9_t0 slots_t0 -1.0
 x49_v9_t0 window_x49 1.0
 x49_v9_t0 bottleneck_x49 0.2025746398025156
 x50_v9_t0 obj 0.9130319510187134
 x50_v9_t0 one_v9 1.0
 x50_v9_t0 teammax_t0 1.0
 x50_v9_t0 teammin_t0 -1.0
 x50_v9_t0 slots_t0 -1.0
 x50_v9_t0 window_x50 1.0
 x50_v9_t0 bottleneck_x50 0.2025746398025156
 x51_v10_t0 obj 0.4598321125210613
 x51_v10_t0 one_v10 1.0
 x51_v10_t0 teammax_t0 1.0
 x51_v10_t0 teammin_t0 -1.0
 x51_v10_t0 slots_t0 -1.0
 x51_v10_t0 window_x51 1.0
 x51_v10_t0 bottleneck_x51 0.8685865029218931
 x52_v10_t0 obj 0.5015838722615715
 x52_v10_t0 one_v10 1.0
 x52_v10_t0 teammax_t0 1.0
 x52_v10_t0 teammin_t0 -1.0
 x52_v10_t0 slots_t0 -1.0
 x52_v10_t0 window_x52 1.0
 x52_v10_t0 bottleneck_x52 0.8760818536174243
 x53_v10_t0 obj 0.4816833296401472
 x53_v10_t0 one_v10 1.0
 x53_v10_t0 teammax_t0 1.0
 x53_v10_t0 teammin_t0 -1.0
 x53_v10_t0 slots_t0 -1.0
 x53_v10_t0 window_x53 1.0
 x53_v10_t0 bottleneck_x53 1.0
 x54_v10_t0 obj 0.4760751675661011
 x54_v10_t0 one_v10 1.0
 x54_v10_t0 teammax_t0 1.0
 x54_v10_t0 teammin_t0 -1.0
 x54_v10_t0 slots_t0 -1.0
 x54_v10_t0 window_x54 1.0
 x54_v10_t0 bottleneck_x54 0.9605356545391266
 x55_v10_t0 obj 0.5083130810770367
 x55_v10_t0 one_v10 1.0
 x55_v10_t0 teammax_t0 1.0
 x55_v10_t0 teammin_t0 -1.0
 x55_v10_t0 slots_t0 -1.0
 x55_v10_t0 window_x55 1.0
 x55_v10_t0 bottleneck_x55 0.9539514094434838
 x56_v10_t0 obj 0.49026027326775956
 x56_v10_t0 one_v10 1.0
 x56_v10_t0 teammax_t0 1.0
 x56_v10_t0 teammin_t0 -1.0
 x56_v10_t0 slots_t0 -1.0
 x56_v10_t0 window_x56 1.0
 x56_v10_t0 bottleneck_x56 0.8810664718535535
 x57_v0_t0 obj 0.5929668299467069
 x57_v0_t0 one_v0 1.0
 x57_v0_t0 teammax_t0 1.0
 x57_v0_t0 teammin_t0 -1.0
 x57_v0_t0 slots_t0 -1.0
 x57_v0_t0 window_x57 1.0
 x57_v0_t0 bottleneck_x57 0.5085796776761641
 x58_v0_t0 obj 0.31394568119366795
 x58_v0_t0 one_v0 1.0
 x58_v0_t0 teammax_t0 1.0
 x58_v0_t0 teammin_t0 -1.0
 x58_v0_t0 slots_t0 -1.0
 x58_v0_t0 window_x58 1.0
 x58_v0_t0 bottleneck_x58 0.6023546609654981
 x59_v0_t0 obj 0.7155967654065709
 x59_v0_t0 one_v0 1.0
 x59_v0_t0 teammax_t0 1.0
 x59_v0_t0 teammin_t0 -1.0
 x59_v0_t0 slots_t0 -1.0
 x59_v0_t0 window_x59 1.0
 x59_v0_t0 bottleneck_x59 0.6100848459690047
 x60_v0_t0 obj 0.26194933602131343
 x60_v0_t0 one_v0 1.0
 x60_v0_t0 teammax_t0 1.0
 x60_v0_t0 teammin_t0 -1.0
 x60_v0_t0 slots_t0 -1.0
 x60_v0_t0 window_x60 1.0
 x60_v0_t0 bottleneck_x60 0.7305854216718065
 x61_v0_t0 obj 0.43657561665353195
 x61_v0_t0 one_v0 1.0
 x61_v0_t0 teammax_t0 1.0
 x61_v0_t0 teammin_t0 -1.0
 x61_v0_t0 slots_t0 -1.0
 x61_v0_t0 window_x61 1.0
 x61_v0_t0 bottleneck_x61 0.7038598292583388
 x62_v1_t0 obj 0.7218732986668014
 x62_v1_t0 one_v1 1.0
 x62_v1_t0 teammax_t0 1.0
 x62_v1_t0 teammin_t0 -1.0
 x62_v1_t0 slots_t0 -1.0
 x62_v1_t0 window_x62 1.0
 x62_v1_t0 bottleneck_x62 0.4778315630709968
 x63_v1_t0 obj 0.7381491304415538
 x63_v1_t0 one_v1 1.0
 x63_v1_t0 teammax_t0 1.0
 x63_v1_t0 teammin_t0 -1.0
 x63_v1_t0 slots_t0 -1.0
 x63_v1_t0 window_x63 1.0
 x63_v1_t0 bottleneck_x63 0.5018289894459935
 x64_v1_t0 obj 0.35581803011923663
 x64_v1_t0 one_v1 1.0
 x64_v1_t0 teammax_t0 1.0
 x64_v1_t0 teammin_t0 -1.0
 x64_v1_t0 slots_t0 -1.0
 x64_v1_t0 window_x64 1.0
 x64_v1_t0 bottleneck_x64 0.5716065463603308
 x65_v1_t0 obj 0.3594132401743782
 x65_v1_t0 one_v1 1.0
 x65_v1_t0 teammax_t0 1.0
 x65_v1_t0 teammin_t0 -1.0
 x65_v1_t0 slots_t0 -1.0
 x65_v1_t0 window_x65 1.0
 x65_v1_t0 bottleneck_x65 0.5956075911948083
 x66_v1_t0 obj 0.9032598610784212
 x66_v1_t0 one_v1 1.0
 x66_v1_t0 teammax_t0 1.0
 x66_v1_t0 teammin_t0 -1.0
 x66_v1_t0 slots_t0 -1.0
 x66_v1_t0 window_x66 1.0
 x66_v1_t0 bottleneck_x66 0.5432413124178935
 x67_v2_t0 obj 0.8705040633276947
 x67_v2_t0 one_v2 1.0
 x67_v2_t0 teammax_t0 1.0
 x67_v2_t0 teammin_t0 -1.0
 x67_v2_t0 slots_t0 -1.0
 x67_v2_t0 window_x67 1.0
 x67_v2_t0 bottleneck_x67 0.7529298042526512
 x68_v2_t0 obj 0.8705040633276947
 x68_v2_t0 one_v2 1.0
 x68_v2_t0 teammax_t0 1.0
 x68_v2_t0 teammin_t0 -1.0
 x68_v2_t0 slots_t0 -1.0
 x68_v2_t0 window_x68 1.0
 x68_v2_t0 bottleneck_x68 0.7529298042526512
 x69_v2_t0 obj 0.8667272773484468
 x69_v2_t0 one_v2 1.0
 x69_v2_t0 teammax_t0 1.0
 x69_v2_t0 teammin_t0 -1.0
 x69_v2_t0 slots_t0 -1.0
 x69_v2_t0 window_x69 1.0
 x69_v2_t0 bottleneck_x69 0.7630571725301029
 x70_v2_t0 obj 0.8705040633276947
 x70_v2_t0 one_v2 1.0
 x70_v2_t0 teammax_t0 1.0
 x70_v2_t0 teammin_t0 -1.0
 x70_v2_t0 slots_t0 -1.0
 x70_v2_t0 window_x70 1.0
 x70_v2_t0 bottleneck_x70 0.7529298042526512
 x71_v2_t0 obj 0.8671160496496734
 x71_v2_t0 one_v2 1.0
 x71_v2_t0 teammax_t0 1.0
 x71_v2_t0 teammin_t0 -1.0
 x71_v2_t0 slots_t0 -1.0
 x71_v2_t0 window_x71 1.0
 x71_v2_t0 bottleneck_x71 0.7637972254339992
 x72_v3_t0 obj 1.0
 x72_v3_t0 one_v3 1.0
 x72_v3_t0 teammax_t0 1.0
 x72_v3_t0 teammin_t0 -1.0
 x72_v3_t0 slots_t0 -1.0
 x72_v3_t0 window_x72 1.0
 x72_v3_t0 bottleneck_x72 0.5225264149899279
 x73_v3_t0 obj 0.4345228730969018
 x73_v3_t0 one_v3 1.0
 x73_v3_t0 teammax_t0 1.0
 x73_v3_t0 teammin_t0 -1.0
 x73_v3_t0 slots_t0 -1.0
 x73_v3_t0 window_x73 1.0
 x73_v3_t0 bottleneck_x73 0.6389111440802477
 x74_v3_t0 obj 0.9552890591423919
 x74_v3_t0 one_v3 1.0
 x74_v3_t0 teammax_t0 1.0
 x74_v3_t0 teammin_t0 -1.0
 x74_v3_t0 slots_t0 -1.0
 x74_v3_t0 window_x74 1.0
 x74_v3_t0 bottleneck_x74 0.5425154593874845
 x75_v3_t0 obj 0.3896974276303697
 x75_v3_t0 one_v3 1.0
 x75_v3_t0 teammax_t0 1.0
 x75_v3_t0 teammin_t0 -1.0
 x75_v3_t0 slots_t0 -1.0
 x75_v3_t0 window_x75 1.0
 x75_v3_t0 bottleneck_x75 0.6589001630681869
 x76_v3_t0 obj 0.9527970524579136
 x76_v3_t0 one_v3 1.0
 x76_v3_t0 teammax_t0 1.0
 x76_v3_t0 teammin_t0 -1.0
 x76_v3_t0 slots_t0 -1.0
 x76_v3_t0 window_x76 1.0
 x76_v3_t0 bottleneck_x76 0.5537910204404017
 x77_v4_t0 obj 0.8687041618200131
 x77_v4_t0 one_v4 1.0
 x77_v4_t0 teammax_t0 1.0
 x77_v4_t0 teammin_t0 -1.0
 x77_v4_t0 slots_t0 -1.0
 x77_v4_t0 window_x77 1.0
 x77_v4_t0 bottleneck_x77 0.6357111966532295
 x78_v4_t0 obj 0.8676659852402618
 x78_v4_t0 one_v4 1.0
 x78_v4_t0 teammax_t0 1.0
 x78_v4_t0 teammin_t0 -1.0
 x78_v4_t0 slots_t0 -1.0
 x78_v4_t0 window_x78 1.0
 x78_v4_t0 bottleneck_x78 0.6405046055838668
 x79_v4_t0 obj 0.3565542592697567
 x79_v4_t0 one_v4 1.0
 x79_v4_t0 teammax_t0 1.0
 x79_v4_t0 teammin_t0 -1.0
 x79_v4_t0 slots_t0 -1.0
 x79_v4_t0 window_x79 1.0
 x79_v4_t0 bottleneck_x79 0.7520959003339318
 x80_v4_t0 obj 0.35551608269000523
 x80_v4_t0 one_v4 1.0
 x80_v4_t0 teammax_t0 1.0
 x80_v4_t0 teammin_t0 -1.0
 x80_v4_t0 slots_t0 -1.0
 x80_v4_t0 window_x80 1.0
 x80_v4_t0 bottleneck_x80 0.7568893092645692
 x81_v4_t0 obj 0.5545307423579297
 x81_v4_t0 one_v4 1.0
 x81_v4_t0 teammax_t0 1.0
 x81_v4_t0 teammin_t0 -1.0
 x81_v4_t0 slots_t0 -1.0
 x81_v4_t0 window_x81 1.0
 x81_v4_t0 bottleneck_x81 0.7294861799425637
 x82_v5_t0 obj 0.13390240713225682
 x82_v5_t0 one_v5 1.0
 x82_v5_t0 teammax_t0 1.0
 x82_v5_t0 teammin_t0 -1.0
 x82_v5_t0 slots_t0 -1.0
 x82_v5_t0 window_x82 1.0
 x82_v5_t0 bottleneck_x82 0.3140391795367513
 x83_v5_t0 obj 0.07673851797406223
 x83_v5_t0 one_v5 1.0
 x83_v5_t0 teammax_t0 1.0
 x83_v5_t0 teammin_t0 -1.0
 x83_v5_t0 slots_t0 -1.0
 x83_v5_t0 window_x83 1.0
 x83_v5_t0 bottleneck_x83 0.3362789213384889
 x84_v5_t0 obj 0.9082733926028883
 x84_v5_t0 one_v5 1.0
 x84_v5_t0 teammax_t0 1.0
 x84_v5_t0 teammin_t0 -1.0
 x84_v5_t0 slots_t0 -1.0
 x84_v5_t0 window_x84 1.0
 x84_v5_t0 bottleneck_x84 0.636193779492532
 x85_v5_t0 obj 0.8434831795507076
 x85_v5_t0 one_v5 1.0
 x85_v5_t0 teammax_t0 1.0
 x85_v5_t0 teammin_t0 -1.0
 x85_v5_t0 slots_t0 -1.0
 x85_v5_t0 window_x85 1.0
 x85_v5_t0 bottleneck_x85 0.6504212629339566
 x86_v5_t0 obj 0.38373276660383543
 x86_v5_t0 one_v5 1.0
 x86_v5_t0 teammax_t0 1.0
 x86_v5_t0 teammin_t0 -1.0
 x86_v5_t0 slots_t0 -1.0
 x86_v5_t0 window_x86 1.0
 x86_v5_t0 bottleneck_x86 0.7525784831732345
 x87_v6_t0 obj 0.5647643323441989
 x87_v6_t0 one_v6 1.0
 x87_v6_t0 teammax_t0 1.0
 x87_v6_t0 teammin_t0 -1.0
 x87_v6_t0 slots_t0 -1.0
 x87_v6_t0 window_x87 1.0
 x87_v6_t0 bottleneck_x87 0.3201474127510943
 x88_v6_t0 obj 0.26476414985033014
 x88_v6_t0 one_v6 1.0
 x88_v6_t0 teammax_t0 1.0
 x88_v6_t0 teammin_t0 -1.0
 x88_v6_t0 slots_t0 -1.0
 x88_v6_t0 window_x88 1.0
 x88_v6_t0 bottleneck_x88 0.41392239604042835
 x89_v6_t0 obj 0.5750696492873212
 x89_v6_t0 one_v6 1.0
 x89_v6_t0 teammax_t0 1.0
 x89_v6_t0 teammin_t0 -1.0
 x89_v6_t0 slots_t0 -1.0
 x89_v6_t0 window_x89 1.0
 x89_v6_t0 bottleneck_x89 0.31457996971124286
 x90_v6_t0 obj 0.2646770775645984
 x90_v6_t0 one_v6 1.0
 x90_v6_t0 teammax_t0 1.0
 x90_v6_t0 teammin_t0 -1.0
 x90_v6_t0 slots_t0 -1.0
 x90_v6_t0 window_x90 1.0
 x90_v6_t0 bottleneck_x90 0.4083585714600578
 x91_v6_t0 obj 0.5750696492873212
 x91_v6_t0 one_v6 1.0
 x91_v6_t0 teammax_t0 1.0
 x91_v6_t0 teammin_t0 -1.0
 x91_v6_t0 slots_t0 -1.0
 x91_v6_t0 window_x91 1.0
 x91_v6_t0 bottleneck_x91 0.31457996971124286
 x92_v7_t0 obj 0.6895613605767068
 x92_v7_t0 one_v7 1.0
 x92_v7_t0 teammax_t0 1.0
 x92_v7_t0 teammin_t0 -1.0
 x92_v7_t0 slots_t0 -1.0
 x92_v7_t0 window_x92 1.0
 x92_v7_t0 bottleneck_x92 0.834185727324012
 x93_v7_t0 obj 0.6900619008932275
 x93_v7_t0 one_v7 1.0
 x93_v7_t0 teammax_t0 1.0
 x93_v7_t0 teammin_t0 -1.0
 x93_v7_t0 slots_t0 -1.0
 x93_v7_t0 window_x93 1.0
 x93_v7_t0 bottleneck_x93 0.8425792126566712
 x94_v7_t0 obj 0.6898847705774059
 x94_v7_t0 one_v7 1.0
 x94_v7_t0 teammax_t0 1.0
 x94_v7_t0 teammin_t0 -1.0
 x94_v7_t0 slots_t0 -1.0
 x94_v7_t0 window_x94 1.0
 x94_v7_t0 bottleneck_x94 0.8426736886123866
 x95_v7_t0 obj 0.6904295636973942
 x95_v7_t0 one_v7 1.0
 x95_v7_t0 teammax_t0 1.0
 x95_v7_t0 teammin_t0 -1.0
 x95_v7_t0 slots_t0 -1.0
 x95_v7_t0 window_x95 1.0
 x95_v7_t0 bottleneck_x95 0.8425427393033035
 x96_v7_t0 obj 0.6901882637932022
 x96_v7_t0 one_v7 1.0
 x96_v7_t0 teammax_t0 1.0
 x96_v7_t0 teammin_t0 -1.0
 x96_v7_t0 slots_t0 -1.0
 x96_v7_t0 window_x96 1.0
 x96_v7_t0 bottleneck_x96 0.8434137415162828
 x97_v8_t0 obj 0.4889391397709997
 x97_v8_t0 one_v8 1.0
 x97_v8_t0 teammax_t0 1.0
 x97_v8_t0 teammin_t0 -1.0
 x97_v8_t0 slots_t0 -1.0
 x97_v8_t0 window_x97 1.0
 x97_v8_t0 bottleneck_x97 0.7778469567497106
 x98_v8_t0 obj 0.4889391397709997
 x98_v8_t0 one_v8 1.0
 x98_v8_t0 teammax_t0 1.0
 x98_v8_t0 teammin_t0 -1.0
 x98_v8_t0 slots_t0 -1.0
 x98_v8_t0 window_x98 1.0
 x98_v8_t0 bottleneck_x98 0.7778469567497106
 x99_v8_t0 obj 0.8233977678864305
 x99_v8_t0 one_v8 1.0
 x99_v8_t0 teammax_t0 1.0
 x99_v8_t0 teammin_t0 -1.0
 x99_v8_t0 slots_t0 -1.0
 x99_v8_t0 window_x99 1.0
 x99_v8_t0 bottleneck_x99 0.7897173557158996
 x100_v8_t0 obj 0.8233977678864305
 x100_v8_t0 one_v8 1.0
 x100_v8_t0 teammax_t0 1.0
 x100_v8_t0 teammin_t0 -1.0
 x100_v8_t0 slots_t0 -1.0
 x100_v8_t0 window_x100 1.0
 x100_v8_t0 bottleneck_x100 0.7897173557158996
 x101_v8_t0 obj 0.8233192552968983
 x101_v8_t0 one_v8 1.0
 x101_v8_t0 teammax_t0 1.0
 x101_v8_t0 teammin_t0 -1.0
 x101_v8_t0 slots_t0 -1.0
 x101_v8_t0 window_x101 1.0
 x101_v8_t0 bottleneck_x101 0.7905853189409794
 x102_v9_t0 obj 0.9130319510187134
 x102_v9_t0 one_v9 1.0
 x102_v9_t0 teammax_t0 1.0
 x102_v9_t0 teammin_t0 -1.0
 x102_v9_t0 slots_t0 -1.0
 x102_v9_t0 window_x102 1.0
 x102_v9_t0 bottleneck_x102 0.2025746398025156
 x103_v9_t0 obj 0.9130319510187134
 x103_v9_t0 one_v9 1.0
 x103_v9_t0 teammax_t0 1.0
 x103_v9_t0 teammin_t0 -1.0
 x103_v9_t0 slots_t0 -1.0
 x103_v9_t0 window_x103 1.0
 x103_v9_t0 bottleneck_x103 0.2025746398025156
 x104_v9_t0 obj 0.9130319510187134
 x104_v9_t0 one_v9 1.0
 x104_v9_t0 teammax_t0 1.0
 x104_v9_t0 teammin_t0 -1.0
 x104_v9_t0 slots_t0 -1.0
 x104_v9_t0 window_x104 1.0
 x104_v9_t0 bottleneck_x104 0.2025746398025156
 x105_v9_t0 obj 0.9130319510187134
 x105_v9_t0 one_v9 1.0
 x105_v9_t0 teammax_t0 1.0
 x105_v9_t0 teammin_t0 -1.0
 x105_v9_t0 slots_t0 -1.0
 x105_v9_t0 window_x105 1.0
 x105_v9_t0 bottleneck_x105 0.2025746398025156
 x106_v9_t0 obj 0.9130319510187134
 x106_v9_t0 one_v9 1.0
 x106_v9_t0 teammax_t0 1.0
 x106_v9_t0 teammin_t0 -1.0
 x106_v9_t0 slots_t0 -1.0
 x106_v9_t0 window_x106 1.0
 x106_v9_t0 bottleneck_x106 0.2025746398025156
 x107_v10_t0 obj 0.8171626369237383
 x107_v10_t0 one_v10 1.0
 x107_v10_t0 teammax_t0 1.0
 x107_v10_t0 teammin_t0 -1.0
 x107_v10_t0 slots_t0 -1.0
 x107_v10_t0 window_x107 1.0
 x107_v10_t0 bottleneck_x107 0.8469703114092855
 x108_v10_t0 obj 0.8183422289913529
 x108_v10_t0 one_v10 1.0
 x108_v10_t0 teammax_t0 1.0
 x108_v10_t0 teammin_t0 -1.0
 x108_v10_t0 slots_t0 -1.0
 x108_v10_t0 window_x108 1.0
 x108_v10_t0 bottleneck_x108 0.8469597725794604
 x109_v10_t0 obj 0.8162731636334581
 x109_v10_t0 one_v10 1.0
 x109_v10_t0 teammax_t0 1.0
 x109_v10_t0 teammin_t0 -1.0
 x109_v10_t0 slots_t0 -1.0
 x109_v10_t0 window_x109 1.0
 x109_v10_t0 bottleneck_x109 0.8475108590937129
 x110_v10_t0 obj 0.8174527557010727
 x110_v10_t0 one_v10 1.0
 x110_v10_t0 teammax_t0 1.0
 x110_v10_t0 teammin_t0 -1.0
 x110_v10_t0 slots_t0 -1.0
 x110_v10_t0 window_x110 1.0
 x110_v10_t0 bottleneck_x110 0.847500320263888
 x111_v10_t0 obj 0.47319691044369905
 x111_v10_t0 one_v10 1.0
 x111_v10_t0 teammax_t0 1.0
 x111_v10_t0 teammin_t0 -1.0
 x111_v10_t0 slots_t0 -1.0
 x111_v10_t0 window_x111 1.0
 x111_v10_t0 bottleneck_x111 0.9407452946986197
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
 bottleneck obj 1.0
 bottleneck bottleneck_x0 -1.0
 bottleneck bottleneck_x1 -1.0
 bottleneck bottleneck_x2 -1.0
 bottleneck bottleneck_x3 -1.0
 bottleneck bottleneck_x4 -1.0
 bottleneck bottleneck_x5 -1.0
 bottleneck bottleneck_x6 -1.0
 bottleneck bottleneck_x7 -1.0
 bottleneck bottleneck_x8 -1.0
 bottleneck bottleneck_x9 -1.0
 bottleneck bottleneck_x10 -1.0
 bottleneck bottleneck_x11 -1.0
 bottleneck bottleneck_x12 -1.0
 bottleneck bottleneck_x13 -1.0
 bottleneck bottleneck_x14 -1.0
 bottleneck bottleneck_x15 -1.0
 bottleneck bottleneck_x16 -1.0
 bottleneck bottleneck_x17 -1.0
 bottleneck bottleneck_x18 -1.0
 bottleneck bottleneck_x19 -1.0
 bottleneck bottleneck_x20 -1.0
 bottleneck bottleneck_x21 -1.0
 bottleneck bottleneck_x22 -1.0
 bottleneck bottleneck_x23 -1.0
 bottleneck bottleneck_x24 -1.0
 bottleneck bottleneck_x25 -1.0
 bottleneck bottleneck_x26 -1.0
 bottleneck bottleneck_x27 -1.0
 bottleneck bottleneck_x28 -1.0
 bottleneck bottleneck_x29 -1.0
 bottleneck bottleneck_x30 -1.0
 bottleneck bottleneck_x31 -1.0
 bottleneck bottleneck_x32 -1.0
 bottleneck bottleneck_x33 -1.0
 bottleneck bottleneck_x34 -1.0
 bottleneck bottleneck_x35 -1.0
 bottleneck bottleneck_x36 -1.0
 bottleneck bottleneck_x37 -1.0
 bottleneck bottleneck_x38 -1.0
 bottleneck bottleneck_x39 -1.0
 bottleneck bottleneck_x40 -1.0
 bottleneck bottleneck_x41 -1.0
 bottleneck bottleneck_x42 -1.0
 bottleneck bottleneck_x43 -1.0
 bottleneck bottleneck_x44 -1.0
 bottleneck bottleneck_x45 -1.0
 bottleneck bottleneck_x46 -1.0
 bottleneck bottleneck_x47 -1.0
 bottleneck bottleneck_x48 -1.0
 bottleneck bottleneck_x49 -1.0
 bottleneck bottleneck_x50 -1.0
 bottleneck bottleneck_x51 -1.0
 bottleneck bottleneck_x52 -1.0
 bottleneck bottleneck_x53 -1.0
 bottleneck bottleneck_x54 -1.0
 bottleneck bottleneck_x55 -1.0
 bottleneck bottleneck_x56 -1.0
 bottleneck bottleneck_x57 -1.0
 bottleneck bottleneck_x58 -1.0
 bottleneck bottleneck_x59 -1.0
 bottleneck bottleneck_x60 -1.0
 bottleneck bottleneck_x61 -1.0
 bottleneck bottleneck_x62 -1.0
 bottleneck bottleneck_x63 -1.0
 bottleneck bottleneck_x64 -1.0
 bottleneck bottleneck_x65 -1.0
 bottleneck bottleneck_x66 -1.0
 bottleneck bottleneck_x67 -1.0
 bottleneck bottleneck_x68 -1.0
 bottleneck bottleneck_x69 -1.0
 bottleneck bottleneck_x70 -1.0
 bottleneck bottleneck_x71 -1.0
 bottleneck bottleneck_x72 -1.0
 bottleneck bottleneck_x73 -1.0
 bottleneck bottleneck_x74 -1.0
 bottleneck bottleneck_x75 -1.0
 bottleneck bottleneck_x76 -1.0
 bottleneck bottleneck_x77 -1.0
 bottleneck bottleneck_x78 -1.0
 bottleneck bottleneck_x79 -1.0
 bottleneck bottleneck_x80 -1.0
 bottleneck bottleneck_x81 -1.0
 bottleneck bottleneck_x82 -1.0
 bottleneck bottleneck_x83 -1.0
 bottleneck bottleneck_x84 -1.0
 bottleneck bottleneck_x85 -1.0
 bottleneck bottleneck_x86 -1.0
 bottleneck bottleneck_x87 -1.0
 bottleneck bottleneck_x88 -1.0
 bottleneck bottleneck_x89 -1.0
 bottleneck bottleneck_x90 -1.0
 bottleneck bottleneck_x91 -1.0
 bottleneck bottleneck_x92 -1.0
 bottleneck bottleneck_x93 -1.0
 bottleneck bottleneck_x94 -1.0
 bottleneck bottleneck_x95 -1.0
 bottleneck bottleneck_x96 -1.0
 bottleneck bottleneck_x97 -1.0
 bottleneck bottleneck_x98 -1.0
 bottleneck bottleneck_x99 -1.0
 bottleneck bottleneck_x100 -1.0
 bottleneck bottleneck_x101 -1.0
 bottleneck bottleneck_x102 -1.0
 bottleneck bottleneck_x103 -1.0
 bottleneck bottleneck_x104 -1.0
 bottleneck bottleneck_x105 -1.0
 bottleneck bottleneck_x106 -1.0
 bottleneck bottleneck_x107 -1.0
 bottleneck bottleneck_x108 -1.0
 bottleneck bottleneck_x109 -1.0
 bottleneck bottleneck_x110 -1.0
 bottleneck bottleneck_x111 -1.0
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
