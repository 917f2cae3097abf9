NAME mixed-48-minmax-arrival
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.0500066670548739
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.49641892848892555
 x1_v0_t0 obj 0.0500066670548739
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.49641892848892555
 x2_v0_t0 obj 0.0500066670548739
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.49641892848892555
 x3_v0_t0 obj 0.0500066670548739
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.49641892848892555
 x4_v0_t0 obj 0.0500066670548739
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.49641892848892555
 x5_v0_t0 obj 0.05379384104989254
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.501403629766052
 x6_v0_t0 obj 0.0500066670548739
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.49641892848892555
 x7_v0_t0 obj 0.0500066670548739
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.49641892848892555
 x8_v1_t0 obj 0.04921293631074155
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.44322326004792395
 x9_v1_t0 obj 0.07106611129145823
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.40590132635797105
 x10_v1_t0 obj 0.04626757550535466
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.4647970346655345
 x11_v1_t0 obj 0.0727360235071089
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.416345129181882
 x12_v1_t0 obj 0.27537660521718027
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.4656279325249833
 x13_v1_t0 obj 0.12631287833210103
 x13_v1_t0 one_v1 1.0
 x13_v1_t0 teammax_t0 1.0
 x13_v1_t0 teammin_t0 -1.0
 x13_v1_t0 slots_t0 -1.0
 x13_v1_t0 window_x13 1.0
 x13_v1_t0 bottleneck_x13 0.48475732936525767
 x14_v1_t0 obj 0.08320481979611974
 x14_v1_t0 one_v1 1.0
 x14_v1_t0 teammax_t0 1.0
 x14_v1_t0 teammin_t0 -1.0
 x14_v1_t0 slots_t0 -1.0
 x14_v1_t0 window_x14 1.0
 x14_v1_t0 bottleneck_x14 0.5565455085884043
 x15_v1_t0 obj 0.046624459177481335
 x15_v1_t0 one_v1 1.0
 x15_v1_t0 teammax_t0 1.0
 x15_v1_t0 teammin_t0 -1.0
 x15_v1_t0 slots_t0 -1.0
 x15_v1_t0 window_x15 1.0
 x15_v1_t0 bottleneck_x15 0.536860034383567
 x16_v1_t0 obj 0.04780140185285803
 x16_v1_t0 one_v1 1.0
 x16_v1_t0 teammax_t0 1.0
 x16_v1_t0 teammin_t0 -1.0
 x16_v1_t0 slots_t0 -1.0
 x16_v1_t0 window_x16 1.0
 x16_v1_t0 bottleneck_x16 0.4757648928096436
 x17_v2_t0 obj 0.12040138091250871
 x17_v2_t0 one_v2 1.0
 x17_v2_t0 teammax_t0 1.0
 x17_v2_t0 teammin_t0 -1.0
 x17_v2_t0 slots_t0 -1.0
 x17_v2_t0 window_x17 1.0
 x17_v2_t0 bottleneck_x17 0.04756797567757672
 x18_v2_t0 obj 0.08420855932078727
 x18_v2_t0 one_v2 1.0
 x18_v2_t0 teammax_t0 1.0
 x18_v2_t0 teammin_t0 -1.0
 x18_v2_t0 slots_t0 -1.0
 x18_v2_t0 window_x18 1.0
 x18_v2_t0 bottleneck_x18 0.04871218149264885
 x19_v2_t0 obj 0.05697987792586298
 x19_v2_t0 one_v2 1.0
 x19_v2_t0 teammax_t0 1.0
 x19_v2_t0 teammin_t0 -1.0
 x19_v2_t0 slots_t0 -1.0
 x19_v2_t0 window_x19 1.0
 x19_v2_t0 bottleneck_x19 0.05178503801111756
 x20_v2_t0 obj 0.10535362548913205
 x20_v2_t0 one_v2 1.0
 x20_v2_t0 teammax_t0 1.0
 x20_v2_t0 teammin_t0 -1.0
 x20_v2_t0 slots_t0 -1.0
 x20_v2_t0 window_x20 1.0
 x20_v2_t0 bottleneck_x20 0.18438779413048778
 x21_v2_t0 obj 0.06238747136631012
 x21_v2_t0 one_v2 1.0
 x21_v2_t0 teammax_t0 1.0
 x21_v2_t0 teammin_t0 -1.0
 x21_v2_t0 slots_t0 -1.0
 x21_v2_t0 window_x21 1.0
 x21_v2_t0 bottleneck_x21 0.05071102539565119
 x22_v0_t1 obj 1.0
 x22_v0_t1 one_v0 1.0
 x22_v0_t1 teammax_t1 1.0
 x22_v0_t1 teammin_t1 -1.0
 x22_v0_t1 slots_t1 -1.0
 x22_v0_t1 window_x22 1.0
 x22_v0_t1 bottleneck_x22 0.5787424870611453
 x23_v0_t1 obj 0.37893914303266485
 x23_v0_t1 one_v0 1.0
 x23_v0_t1 teammax_t1 1.0
 x23_v0_t1 teammin_t1 -1.0
 x23_v0_t1 slots_t1 -1.0
 x23_v0_t1 window_x23 1.0
 x23_v0_t1 bottleneck_x23 0.5841057922874825
 x24_v0_t1 obj 0.7538309328579033
 x24_v0_t1 one_v0 1.0
 x24_v0_t1 teammax_t1 1.0
 x24_v0_t1 teammin_t1 -1.0
 x24_v0_t1 slots_t1 -1.0
 x24_v0_t1 window_x24 1.0
 x24_v0_t1 bottleneck_x24 0.5835694789208746
 x25_v0_t1 obj 0.9237035182308018
 x25_v0_t1 one_v0 1.0
 x25_v0_t1 teammax_t1 1.0
 x25_v0_t1 teammin_t1 -1.0
 x25_v0_t1 slots_t1 -1.0
 x25_v0_t1 window_x25 1.0
 x25_v0_t1 bottleneck_x25 0.5802068475273835
 x26_v0_t1 obj 0.7838808418449236
 x26_v0_t1 one_v0 1.0
 x26_v0_t1 teammax_t1 1.0
 x26_v0_t1 teammin_t1 -1.0
 x26_v0_t1 slots_t1 -1.0
 x26_v0_t1 window_x26 1.0
 x26_v0_t1 bottleneck_x26 0.582599982048272
 x27_v0_t1 obj 0.8855984891238557
 x27_v0_t1 one_v0 1.0
 x27_v0_t1 teammax_t1 1.0
 x27_v0_t1 teammin_t1 -1.0
 x27_v0_t1 slots_t1 -1.0
 x27_v0_t1 window_x27 1.0
 x27_v0_t1 bottleneck_x27 0.5804888046825337
 x28_v0_t1 obj 0.9648309010597291
 x28_v0_t1 one_v0 1.0
 x28_v0_t1 teammax_t1 1.0
 x28_v0_t1 teammin_t1 -1.0
 x28_v0_t1 slots_t1 -1.0
 x28_v0_t1 window_x28 1.0
 x28_v0_t1 bottleneck_x28 0.5788379368078445
 x29_v0_t1 obj 0.27399515138106284
 x29_v0_t1 one_v0 1.0
 x29_v0_t1 teammax_t1 1.0
 x29_v0_t1 teammin_t1 -1.0
 x29_v0_t1 slots_t1 -1.0
 x29_v0_t1 window_x29 1.0
 x29_v0_t1 bottleneck_x29 0.5945870733689922
 x30_v0_t1 obj 0.7948490980967342
 x30_v0_t1 one_v0 1.0
 x30_v0_t1 teammax_t1 1.0
 x30_v0_t1 teammin_t1 -1.0
 x30_v0_t1 slots_t1 -1.0
 x30_v0_t1 window_x30 1.0
 x30_v0_t1 bottleneck_x30 0.6164775852274353
 x31_v0_t1 obj 0.6403244561178107
 x31_v0_t1 one_v0 1.0
 x31_v0_t1 teammax_t1 1.0
 x31_v0_t1 teammin_t1 -1.0
 x31_v0_t1 slots_t1 -1.0
 x31_v0_t1 window_x31 1.0
 x31_v0_t1 bottleneck_x31 0.6275813167291983
 x32_v0_t1 obj 0.490966294851449
 x32_v0_t1 one_v0 1.0
 x32_v0_t1 teammax_t1 1.0
 x32_v0_t1 teammin_t1 -1.0
 x32_v0_t1 slots_t1 -1.0
 x32_v0_t1 window_x32 1.0
 x32_v0_t1 bottleneck_x32 0.6455508419041285
 x33_v0_t1 obj 0.33918208858851306
 x33_v0_t1 one_v0 1.0
 x33_v0_t1 teammax_t1 1.0
 x33_v0_t1 teammin_t1 -1.0
 x33_v0_t1 slots_t1 -1.0
 x33_v0_t1 window_x33 1.0
 x33_v0_t1 bottleneck_x33 0.6831471460940356
 x34_v1_t1 obj 0.08872549152834228
 x34_v1_t1 one_v1 1.0
 x34_v1_t1 teammax_t1 1.0
 x34_v1_t1 teammin_t1 -1.0
 x34_v1_t1 slots_t1 -1.0
 x34_v1_t1 window_x34 1.0
 x34_v1_t1 bottleneck_x34 0.4882533641803923
 x35_v1_t1 obj 0.10627512428145963
 x35_v1_t1 one_v1 1.0
 x35_v1_t1 teammax_t1 1.0
 x35_v1_t1 teammin_t1 -1.0
 x35_v1_t1 slots_t1 -1.0
 x35_v1_t1 window_x35 1.0
 x35_v1_t1 bottleneck_x35 0.43637620331372295
 x36_v1_t1 obj 0.07809717815414348
 x36_v1_t1 one_v1 1.0
 x36_v1_t1 teammax_t1 1.0
 x36_v1_t1 teammin_t1 -1.0
 x36_v1_t1 slots_t1 -1.0
 x36_v1_t1 window_x36 1.0
 x36_v1_t1 bottleneck_x36 0.6657935503219647
 x37_v1_t1 obj 0.08007684634193539
 x37_v1_t1 one_v1 1.0
 x37_v1_t1 teammax_t1 1.0
 x37_v1_t1 teammin_t1 -1.0
 x37_v1_t1 slots_t1 -1.0
 x37_v1_t1 window_x37 1.0
 x37_v1_t1 bottleneck_x37 0.594002398066943
 x38_v1_t1 obj 0.09095157105983041
 x38_v1_t1 one_v1 1.0
 x38_v1_t1 teammax_t1 1.0
 x38_v1_t1 teammin_t1 -1.0
 x38_v1_t1 slots_t1 -1.0
 x38_v1_t1 window_x38 1.0
 x38_v1_t1 bottleneck_x38 0.5484534491557804
 x39_v1_t1 obj 0.14512357614716911
 x39_v1_t1 one_v1 1.0
 x39_v1_t1 teammax_t1 1.0
 x39_v1_t1 teammin_t1 -1.0
 x39_v1_t1 slots_t1 -1.0
 x39_v1_t1 window_x39 1.0
 x39_v1_t1 bottleneck_x39 0.509656687069242
 x40_v1_t1 obj 0.2044283958582416
 x40_v1_t1 one_v1 1.0
 x40_v1_t1 teammax_t1 1.0
 x40_v1_t1 teammin_t1 -1.0
 x40_v1_t1 slots_t1 -1.0
 x40_v1_t1 window_x40 1.0
 x40_v1_t1 bottleneck_x40 0.4248799331774492
 x41_v1_t1 obj 0.08571008369340412
 x41_v1_t1 one_v1 1.0
 x41_v1_t1 teammax_t1 1.0
 x41_v1_t1 teammin_t1 -1.0
 x41_v1_t1 slots_t1 -1.0
 x41_v1_t1 window_x41 1.0
 x41_v1_t1 bottleneck_x41 0.46706099329105316
 x42_v2_t1 obj 0.10452149989302423
 x42_v2_t1 one_v2 1.0
 x42_v2_t1 teammax_t1 1.0
 x42_v2_t1 teammin_t1 -1.0
 x42_v2_t1 slots_t1 -1.0
 x42_v2_t1 window_x42 1.0
 x42_v2_t1 bottleneck_x42 0.4298525403664865
 x43_v2_t1 obj 0.10096097096582969
 x43_v2_t1 one_v2 1.0
 x43_v2_t1 teammax_t1 1.0
 x43_v2_t1 teammin_t1 -1.0
 x43_v2_t1 slots_t1 -1.0
 x43_v2_t1 window_x43 1.0
 x43_v2_t1 bottleneck_x43 0.42263741762165774
 x44_v2_t1 obj 0.10377131550278364
 x44_v2_t1 one_v2 1.0
 x44_v2_t1 teammax_t1 1.0
 x44_v2_t1 teammin_t1 -1.0
 x44_v2_t1 slots_t1 -1.0
 x44_v2_t1 window_x44 1.0
 x44_v2_t1 bottleneck_x44 0.430234888473676
 x45_v2_t1 obj 0.07227041007318735
 x45_v2_t1 one_v2 1.0
 x45_v2_t1 teammax_t1 1.0
 x45_v2_t1 teammin_t1 -1.0
 x45_v2_t1 slots_t1 -1.0
 x45_v2_t1 window_x45 1.0
 x45_v2_t1 bottleneck_x45 0.43873423443129
 x46_v2_t1 obj 0.15482406299303852
 x46_v2_t1 one_v2 1.0
 x46_v2_t1 teammax_t1 1.0
 x46_v2_t1 teammin_t1 -1.0
 x46_v2_t1 slots_t1 -1.0
 x46_v2_t1 window_x46 1.0
 x46_v2_t1 bottleneck_x46 0.4889477709468273
 x47_v2_t1 obj 0.0918974107602881
 x47_v2_t1 one_v2 1.0
 x47_v2_t1 teammax_t1 1.0
 x47_v2_t1 teammin_t1 -1.0
 x47_v2_t1 slots_t1 -1.0
 x47_v2_t1 window_x47 1.0
 x47_v2_t1 bottleneck_x47 0.4317729072024398
 x48_v0_t0 obj 0.0500066670548739
 x48_v0_t0 one_v0 1.0
 x48_v0_t0 teammax_t0 1.0
 x48_v0_t0 teammin_t0 -1.0
 x48_v0_t0 slots_t0 -1.0
 x48_v0_t0 window_x48 1.0
 x48_v0_t0 bottleneck_x48 0.49641892848892555
 x49_v0_t0 obj 0.0500066670548739
 x49_v0_t0 one_v0 1.0
 x49_v0_t0 teammax_t0 1.0
 x49_v0_t0 teammin_t0 -1.0
 x49_v0_t0 slots_t0 -1.0
 x49_v0_t0 window_x49 1.0
 x49_v0_t0 bottleneck_x49 0.49641892848892555
 x50_v0_t0 obj 0.0500066670548739
 x50_v0_t0 one_v0 1.0
 x50_v0_t0 teammax_t0 1.0
 x50_v0_t0 teammin_t0 -1.0
 x50_v0_t0 slots_t0 -1.0
 x50_v0_t0 window_x50 1.0
 x50_v0_t0 bottleneck_x50 0.49641892848892555
 x51_v0_t0 obj 0.0500066670548739
 x51_v0_t0 one_v0 1.0
 x51_v0_t0 teammax_t0 1.0
 x51_v0_t0 teammin_t0 -1.0
 x51_v0_t0 slots_t0 -1.0
 x51_v0_t0 window_x51 1.0
 x51_v0_t0 bottleneck_x51 0.49641892848892555
 x52_v0_t0 obj 0.0500066670548739
 x52_v0_t0 one_v0 1.0
 x52_v0_t0 teammax_t0 1.0
 x52_v0_t0 teammin_t0 -1.0
 x52_v0_t0 slots_t0 -1.0
 x52_v0_t0 window_x52 1.0
 x52_v0_t0 bottleneck_x52 0.49641892848892555
 x53_v1_t0 obj 0.19025425604918794
 x53_v1_t0 one_v1 1.0
 x53_v1_t0 teammax_t0 1.0
 x53_v1_t0 teammin_t0 -1.0
 x53_v1_t0 slots_t0 -1.0
 x53_v1_t0 window_x53 1.0
 x53_v1_t0 bottleneck_x53 0.42598861960950146
 x54_v1_t0 obj 0.04513469798098813
 x54_v1_t0 one_v1 1.0
 x54_v1_t0 teammax_t0 1.0
 x54_v1_t0 teammin_t0 -1.0
 x54_v1_t0 slots_t0 -1.0
 x54_v1_t0 window_x54 1.0
 x54_v1_t0 bottleneck_x54 0.738324069106585
 x55_v1_t0 obj 0.2367898595616562
 x55_v1_t0 one_v1 1.0
 x55_v1_t0 teammax_t0 1.0
 x55_v1_t0 teammin_t0 -1.0
 x55_v1_t0 slots_t0 -1.0
 x55_v1_t0 window_x55 1.0
 x55_v1_t0 bottleneck_x55 0.40977465525931417
 x56_v1_t0 obj 0.19386378980380042
 x56_v1_t0 one_v1 1.0
 x56_v1_t0 teammax_t0 1.0
 x56_v1_t0 teammin_t0 -1.0
 x56_v1_t0 slots_t0 -1.0
 x56_v1_t0 window_x56 1.0
 x56_v1_t0 bottleneck_x56 0.5450373610439334
 x57_v1_t0 obj 0.04833956443296981
 x57_v1_t0 one_v1 1.0
 x57_v1_t0 teammax_t0 1.0
 x57_v1_t0 teammin_t0 -1.0
 x57_v1_t0 slots_t0 -1.0
 x57_v1_t0 window_x57 1.0
 x57_v1_t0 bottleneck_x57 0.863954284175736
 x58_v2_t0 obj 0.051424930136183586
 x58_v2_t0 one_v2 1.0
 x58_v2_t0 teammax_t0 1.0
 x58_v2_t0 teammin_t0 -1.0
 x58_v2_t0 slots_t0 -1.0
 x58_v2_t0 window_x58 1.0
 x58_v2_t0 bottleneck_x58 0.09518858217694545
 x59_v2_t0 obj 0.051424930136183586
 x59_v2_t0 one_v2 1.0
 x59_v2_t0 teammax_t0 1.0
 x59_v2_t0 teammin_t0 -1.0
 x59_v2_t0 slots_t0 -1.0
 x59_v2_t0 window_x59 1.0
 x59_v2_t0 bottleneck_x59 0.09518858217694545
 x60_v2_t0 obj 0.03466569978163155
 x60_v2_t0 one_v2 1.0
 x60_v2_t0 teammax_t0 1.0
 x60_v2_t0 teammin_t0 -1.0
 x60_v2_t0 slots_t0 -1.0
 x60_v2_t0 window_x60 1.0
 x60_v2_t0 bottleneck_x60 0.2323426036433604
 x61_v2_t0 obj 0.03466569978163155
 x61_v2_t0 one_v2 1.0
 x61_v2_t0 teammax_t0 1.0
 x61_v2_t0 teammin_t0 -1.0
 x61_v2_t0 slots_t0 -1.0
 x61_v2_t0 window_x61 1.0
 x61_v2_t0 bottleneck_x61 0.2323426036433604
 x62_v2_t0 obj 0.03466569978163155
 x62_v2_t0 one_v2 1.0
 x62_v2_t0 teammax_t0 1.0
 x62_v2_t0 teammin_t0 -1.0
 x62_v2_t0 slots_t0 -1.0
 x62_v2_t0 window_x62 1.0
 x62_v2_t0 bottleneck_x62 0.2323426036433604
 x63_v0_t1 obj 0.09156916973587398
 x63_v0_t1 one_v0 1.0
 x63_v0_t1 teammax_t1 1.0
 x63_v0_t1 teammin_t1 -1.0
 x63_v0_t1 slots_t1 -1.0
 x63_v0_t1 window_x63 1.0
 x63_v0_t1 bottleneck_x63 0.9161300198587955
 x64_v0_t1 obj 0.09311923088529049
 x64_v0_t1 one_v0 1.0
 x64_v0_t1 teammax_t1 1.0
 x64_v0_t1 teammin_t1 -1.0
 x64_v0_t1 slots_t1 -1.0
 x64_v0_t1 window_x64 1.0
 x64_v0_t1 bottleneck_x64 0.9163898640915924
 x65_v0_t1 obj 0.08926332099092256
 x65_v0_t1 one_v0 1.0
 x65_v0_t1 teammax_t1 1.0
 x65_v0_t1 teammin_t1 -1.0
 x65_v0_t1 slots_t1 -1.0
 x65_v0_t1 window_x65 1.0
 x65_v0_t1 bottleneck_x65 0.9254374211399511
 x66_v0_t1 obj 0.08926332099092256
 x66_v0_t1 one_v0 1.0
 x66_v0_t1 teammax_t1 1.0
 x66_v0_t1 teammin_t1 -1.0
 x66_v0_t1 slots_t1 -1.0
 x66_v0_t1 window_x66 1.0
 x66_v0_t1 bottleneck_x66 0.9254374211399511
 x67_v0_t1 obj 0.08424187758751116
 x67_v0_t1 one_v0 1.0
 x67_v0_t1 teammax_t1 1.0
 x67_v0_t1 teammin_t1 -1.0
 x67_v0_t1 slots_t1 -1.0
 x67_v0_t1 window_x67 1.0
 x67_v0_t1 bottleneck_x67 0.9579710124290922
 x68_v1_t1 obj 0.09239621069793354
 x68_v1_t1 one_v1 1.0
 x68_v1_t1 teammax_t1 1.0
 x68_v1_t1 teammin_t1 -1.0
 x68_v1_t1 slots_t1 -1.0
 x68_v1_t1 window_x68 1.0
 x68_v1_t1 bottleneck_x68 0.9680962431651488
 x69_v1_t1 obj 0.093572899453695
 x69_v1_t1 one_v1 1.0
 x69_v1_t1 teammax_t1 1.0
 x69_v1_t1 teammin_t1 -1.0
 x69_v1_t1 slots_t1 -1.0
 x69_v1_t1 window_x69 1.0
 x69_v1_t1 bottleneck_x69 0.9682943743926563
 x70_v1_t1 obj 0.23149506013559723
 x70_v1_t1 one_v1 1.0
 x70_v1_t1 teammax_t1 1.0
 x70_v1_t1 teammin_t1 -1.0
 x70_v1_t1 slots_t1 -1.0
 x70_v1_t1 window_x70 1.0
 x70_v1_t1 bottleneck_x70 0.7200619732234564
 x71_v1_t1 obj 0.23149506013559723
 x71_v1_t1 one_v1 1.0
 x71_v1_t1 teammax_t1 1.0
 x71_v1_t1 teammin_t1 -1.0
 x71_v1_t1 slots_t1 -1.0
 x71_v1_t1 window_x71 1.0
 x71_v1_t1 bottleneck_x71 0.7200619732234564
 x72_v1_t1 obj 0.08683388673129322
 x72_v1_t1 one_v1 1.0
 x72_v1_t1 teammax_t1 1.0
 x72_v1_t1 teammin_t1 -1.0
 x72_v1_t1 slots_t1 -1.0
 x72_v1_t1 window_x72 1.0
 x72_v1_t1 bottleneck_x72 1.0
 x73_v2_t1 obj 0.18505216691766313
 x73_v2_t1 one_v2 1.0
 x73_v2_t1 teammax_t1 1.0
 x73_v2_t1 teammin_t1 -1.0
 x73_v2_t1 slots_t1 -1.0
 x73_v2_t1 window_x73 1.0
 x73_v2_t1 bottleneck_x73 0.45479976875173994
 x74_v2_t1 obj 0.18505216691766313
 x74_v2_t1 one_v2 1.0
 x74_v2_t1 teammax_t1 1.0
 x74_v2_t1 teammin_t1 -1.0
 x74_v2_t1 slots_t1 -1.0
 x74_v2_t1 window_x74 1.0
 x74_v2_t1 bottleneck_x74 0.45479976875173994
 x75_v2_t1 obj 0.17708548511011973
 x75_v2_t1 one_v2 1.0
 x75_v2_t1 teammax_t1 1.0
 x75_v2_t1 teammin_t1 -1.0
 x75_v2_t1 slots_t1 -1.0
 x75_v2_t1 window_x75 1.0
 x75_v2_t1 bottleneck_x75 0.5014517527552953
 x76_v2_t1 obj 0.17708548511011973
 x76_v2_t1 one_v2 1.0
 x76_v2_t1 teammax_t1 1.0
 x76_v2_t1 teammin_t1 -1.0
 x76_v2_t1 slots_t1 -1.0
 x76_v2_t1 window_x76 1.0
 x76_v2_t1 bottleneck_x76 0.5014517527552953
 x77_v2_t1 obj 0.18505216691766313
 x77_v2_t1 one_v2 1.0
 x77_v2_t1 teammax_t1 1.0
 x77_v2_t1 teammin_t1 -1.0
 x77_v2_t1 slots_t1 -1.0
 x77_v2_t1 window_x77 1.0
 x77_v2_t1 bottleneck_x77 0.45479976875173994
 y0 obj -5.0
 y0 teammax_t0 -3.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -5.0
 y1 teammax_t1 -3.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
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
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v1_t0
 BV bnd x14_v1_t0
 BV bnd x15_v1_t0
 BV bnd x16_v1_t0
 BV bnd x17_v2_t0
 BV bnd x18_v2_t0
 BV bnd x19_v2_t0
 BV bnd x20_v2_t0
 BV bnd x21_v2_t0
 BV bnd x22_v0_t1
 BV bnd x23_v0_t1
 BV bnd x24_v0_t1
 BV bnd x25_v0_t1
 BV bnd x26_v0_t1
 BV bnd x27_v0_t1
 BV bnd x28_v0_t1
 BV bnd x29_v0_t1
 BV bnd x30_v0_t1
 BV bnd x31_v0_t1
 BV bnd x32_v0_t1
 BV bnd x33_v0_t1
 BV bnd x34_v1_t1
 BV bnd x35_v1_t1
 BV bnd x36_v1_t1
 BV bnd x37_v1_t1
 BV bnd x38_v1_t1
 BV bnd x39_v1_t1
 BV bnd x40_v1_t1
 BV bnd x41_v1_t1
 BV bnd x42_v2_t1
 BV bnd x43_v2_t1
 BV bnd x44_v2_t1
 BV bnd x45_v2_t1
 BV bnd x46_v2_t1
 BV bnd x47_v2_t1
 BV bnd x48_v0_t0
 BV bnd x49_v0_t0
 BV bnd x50_v0_t0
 BV bnd x51_v0_t0
 BV bnd x52_v0_t0
 BV bnd x53_v1_t0
 BV bnd x54_v1_t0
 BV bnd x55_v1_t0
 BV bnd x56_v1_t0
 BV bnd x57_v1_t0
 BV bnd x58_v2_t0
 BV bnd x59_v2_t0
 BV bnd x60_v2_t0
 BV bnd x61_v2_t0
 BV bnd x62_v2_t0
 BV bnd x63_v0_t1
 BV bnd x64_v0_t1
 BV bnd x65_v0_t1
 BV bnd x66_v0_t1
 BV bnd x67_v0_t1
 BV bnd x68_v1_t1
 BV bnd x69_v1_t1
 BV bnd x70_v1_t1
 BV bnd x71_v1_t1
 BV bnd x72_v1_t1
 BV bnd x73_v2_t1
 BV bnd x74_v2_t1
 BV bnd x75_v2_t1
 BV bnd x76_v2_t1
 BV bnd x77_v2_t1
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 UP bnd z_t0_3 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 UP bnd z_t1_3 1.0
 BV bnd tot_t1_0
ENDATA
