NAME cluttered-5-minmax-length
ROWS
 N obj
 L one_v0
 L one_v1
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.24939316915079318
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.5597011609805626
 x1_v0_t0 obj 0.3401809808866777
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.39543513072391534
 x2_v0_t0 obj 0.24946198188034038
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.6013580100671477
 x3_v0_t0 obj 0.24325892178259179
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5804868389183653
 x4_v0_t0 obj 0.27146521722306743
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.5558187760464086
 x5_v0_t0 obj 0.38813470022865354
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.5652760126815228
 x6_v0_t0 obj 0.5270496415649937
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.5886858052332591
 x7_v0_t0 obj 0.2676254752784566
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.6324840806255156
 x8_v1_t0 obj 0.7948739316953104
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.5586826449010523
 x9_v1_t0 obj 0.8069120173290705
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.58475215834966
 x10_v1_t0 obj 0.8015911166832136
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.5713794004452
 x11_v1_t0 obj 0.8098950024672374
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.5774673361412277
 x12_v1_t0 obj 0.8437231263264899
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.6099800822889104
 x13_v0_t1 obj 0.18649577528941536
 x13_v0_t1 one_v0 1.0
 x13_v0_t1 teammax_t1 1.0
 x13_v0_t1 teammin_t1 -1.0
 x13_v0_t1 slots_t1 -1.0
 x13_v0_t1 window_x13 1.0
 x13_v0_t1 bottleneck_x13 0.5229461700984285
 x14_v0_t1 obj 0.24111854148082915
 x14_v0_t1 one_v0 1.0
 x14_v0_t1 teammax_t1 1.0
 x14_v0_t1 teammin_t1 -1.0
 x14_v0_t1 slots_t1 -1.0
 x14_v0_t1 window_x14 1.0
 x14_v0_t1 bottleneck_x14 0.4861327993417298
 x15_v0_t1 obj 0.18275738351844895
 x15_v0_t1 one_v0 1.0
 x15_v0_t1 teammax_t1 1.0
 x15_v0_t1 teammin_t1 -1.0
 x15_v0_t1 slots_t1 -1.0
 x15_v0_t1 window_x15 1.0
 x15_v0_t1 bottleneck_x15 0.5665987311924487
 x16_v0_t1 obj 0.1776519816088414
 x16_v0_t1 one_v0 1.0
 x16_v0_t1 teammax_t1 1.0
 x16_v0_t1 teammin_t1 -1.0
 x16_v0_t1 slots_t1 -1.0
 x16_v0_t1 window_x16 1.0
 x16_v0_t1 bottleneck_x16 0.5449766471729324
 x17_v0_t1 obj 0.20998526982445023
 x17_v0_t1 one_v0 1.0
 x17_v0_t1 teammax_t1 1.0
 x17_v0_t1 teammin_t1 -1.0
 x17_v0_t1 slots_t1 -1.0
 x17_v0_t1 window_x17 1.0
 x17_v0_t1 bottleneck_x17 0.5192694369251724
 x18_v0_t1 obj 0.3672870096320562
 x18_v0_t1 one_v0 1.0
 x18_v0_t1 teammax_t1 1.0
 x18_v0_t1 teammin_t1 -1.0
 x18_v0_t1 slots_t1 -1.0
 x18_v0_t1 window_x18 1.0
 x18_v0_t1 bottleneck_x18 0.5323102698087218
 x19_v0_t1 obj 0.454095298816117
 x19_v0_t1 one_v0 1.0
 x19_v0_t1 teammax_t1 1.0
 x19_v0_t1 teammin_t1 -1.0
 x19_v0_t1 slots_t1 -1.0
 x19_v0_t1 window_x19 1.0
 x19_v0_t1 bottleneck_x19 0.5487020013546494
 x20_v0_t1 obj 0.7986417950620667
 x20_v0_t1 one_v0 1.0
 x20_v0_t1 teammax_t1 1.0
 x20_v0_t1 teammin_t1 -1.0
 x20_v0_t1 slots_t1 -1.0
 x20_v0_t1 window_x20 1.0
 x20_v0_t1 bottleneck_x20 0.5603303325306763
 x21_v0_t1 obj 0.20182655882429057
 x21_v0_t1 one_v0 1.0
 x21_v0_t1 teammax_t1 1.0
 x21_v0_t1 teammin_t1 -1.0
 x21_v0_t1 slots_t1 -1.0
 x21_v0_t1 window_x21 1.0
 x21_v0_t1 bottleneck_x21 0.6009315996848822
 x22_v1_t1 obj 0.5102704889034103
 x22_v1_t1 one_v1 1.0
 x22_v1_t1 teammax_t1 1.0
 x22_v1_t1 teammin_t1 -1.0
 x22_v1_t1 slots_t1 -1.0
 x22_v1_t1 window_x22 1.0
 x22_v1_t1 bottleneck_x22 0.8447484232143783
 x23_v1_t1 obj 1.0
 x23_v1_t1 one_v1 1.0
 x23_v1_t1 teammax_t1 1.0
 x23_v1_t1 teammin_t1 -1.0
 x23_v1_t1 slots_t1 -1.0
 x23_v1_t1 window_x23 1.0
 x23_v1_t1 bottleneck_x23 0.6791668096067097
 x24_v1_t1 obj 0.9125296428316229
 x24_v1_t1 one_v1 1.0
 x24_v1_t1 teammax_t1 1.0
 x24_v1_t1 teammin_t1 -1.0
 x24_v1_t1 slots_t1 -1.0
 x24_v1_t1 window_x24 1.0
 x24_v1_t1 bottleneck_x24 0.7163554349795398
 x25_v1_t1 obj 0.8899262143030433
 x25_v1_t1 one_v1 1.0
 x25_v1_t1 teammax_t1 1.0
 x25_v1_t1 teammin_t1 -1.0
 x25_v1_t1 slots_t1 -1.0
 x25_v1_t1 window_x25 1.0
 x25_v1_t1 bottleneck_x25 0.7028464552937866
 x26_v1_t1 obj 0.5927824973016173
 x26_v1_t1 one_v1 1.0
 x26_v1_t1 teammax_t1 1.0
 x26_v1_t1 teammin_t1 -1.0
 x26_v1_t1 slots_t1 -1.0
 x26_v1_t1 window_x26 1.0
 x26_v1_t1 bottleneck_x26 0.87060538541239
 x27_v1_t1 obj 0.5325623377642387
 x27_v1_t1 one_v1 1.0
 x27_v1_t1 teammax_t1 1.0
 x27_v1_t1 teammin_t1 -1.0
 x27_v1_t1 slots_t1 -1.0
 x27_v1_t1 window_x27 1.0
 x27_v1_t1 bottleneck_x27 0.8540363164118129
 x28_v1_t1 obj 0.5106132254042272
 x28_v1_t1 one_v1 1.0
 x28_v1_t1 teammax_t1 1.0
 x28_v1_t1 teammin_t1 -1.0
 x28_v1_t1 slots_t1 -1.0
 x28_v1_t1 window_x28 1.0
 x28_v1_t1 bottleneck_x28 0.8483802878490948
 x29_v1_t1 obj 0.4921927981931769
 x29_v1_t1 one_v1 1.0
 x29_v1_t1 teammax_t1 1.0
 x29_v1_t1 teammin_t1 -1.0
 x29_v1_t1 slots_t1 -1.0
 x29_v1_t1 window_x29 1.0
 x29_v1_t1 bottleneck_x29 0.8851709496540149
 x30_v0_t0 obj 0.3601461737602336
 x30_v0_t0 one_v0 1.0
 x30_v0_t0 teammax_t0 1.0
 x30_v0_t0 teammin_t0 -1.0
 x30_v0_t0 slots_t0 -1.0
 x30_v0_t0 window_x30 1.0
 x30_v0_t0 bottleneck_x30 0.45578734632374424
 x31_v0_t0 obj 0.36136732374731706
 x31_v0_t0 one_v0 1.0
 x31_v0_t0 teammax_t0 1.0
 x31_v0_t0 teammin_t0 -1.0
 x31_v0_t0 slots_t0 -1.0
 x31_v0_t0 window_x31 1.0
 x31_v0_t0 bottleneck_x31 0.46106115841950357
 x32_v0_t0 obj 0.3623163052013941
 x32_v0_t0 one_v0 1.0
 x32_v0_t0 teammax_t0 1.0
 x32_v0_t0 teammin_t0 -1.0
 x32_v0_t0 slots_t0 -1.0
 x32_v0_t0 window_x32 1.0
 x32_v0_t0 bottleneck_x32 0.4642898279930909
 x33_v0_t0 obj 0.3616024494232643
 x33_v0_t0 one_v0 1.0
 x33_v0_t0 teammax_t0 1.0
 x33_v0_t0 teammin_t0 -1.0
 x33_v0_t0 slots_t0 -1.0
 x33_v0_t0 window_x33 1.0
 x33_v0_t0 bottleneck_x33 0.46495431732013937
 x34_v0_t0 obj 0.3640567850370841
 x34_v0_t0 one_v0 1.0
 x34_v0_t0 teammax_t0 1.0
 x34_v0_t0 teammin_t0 -1.0
 x34_v0_t0 slots_t0 -1.0
 x34_v0_t0 window_x34 1.0
 x34_v0_t0 bottleneck_x34 0.4673112817583303
 x35_v1_t0 obj 0.798603318962124
 x35_v1_t0 one_v1 1.0
 x35_v1_t0 teammax_t0 1.0
 x35_v1_t0 teammin_t0 -1.0
 x35_v1_t0 slots_t0 -1.0
 x35_v1_t0 window_x35 1.0
 x35_v1_t0 bottleneck_x35 0.6365533093917376
 x36_v1_t0 obj 0.7973805758966145
 x36_v1_t0 one_v1 1.0
 x36_v1_t0 teammax_t0 1.0
 x36_v1_t0 teammin_t0 -1.0
 x36_v1_t0 slots_t0 -1.0
 x36_v1_t0 window_x36 1.0
 x36_v1_t0 bottleneck_x36 0.637217798718786
 x37_v1_t0 obj 0.8015845368985038
 x37_v1_t0 one_v1 1.0
 x37_v1_t0 teammax_t0 1.0
 x37_v1_t0 teammin_t0 -1.0
 x37_v1_t0 slots_t0 -1.0
 x37_v1_t0 window_x37 1.0
 x37_v1_t0 bottleneck_x37 0.6395747631569769
 x38_v1_t0 obj 0.9241376808141458
 x38_v1_t0 one_v1 1.0
 x38_v1_t0 teammax_t0 1.0
 x38_v1_t0 teammin_t0 -1.0
 x38_v1_t0 slots_t0 -1.0
 x38_v1_t0 window_x38 1.0
 x38_v1_t0 bottleneck_x38 0.6551809043804437
 x39_v1_t0 obj 0.9229149377486364
 x39_v1_t0 one_v1 1.0
 x39_v1_t0 teammax_t0 1.0
 x39_v1_t0 teammin_t0 -1.0
 x39_v1_t0 slots_t0 -1.0
 x39_v1_t0 window_x39 1.0
 x39_v1_t0 bottleneck_x39 0.6558453937074922
 x40_v0_t1 obj 0.17984265471122401
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.6259100992553969
 x41_v0_t1 obj 0.17966171514108625
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.6283994238333718
 x42_v0_t1 obj 0.17951990073277863
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.6283762536246593
 x43_v0_t1 obj 0.18106380469830746
 x43_v0_t1 one_v0 1.0
 x43_v0_t1 teammax_t1 1.0
 x43_v0_t1 teammin_t1 -1.0
 x43_v0_t1 slots_t1 -1.0
 x43_v0_t1 window_x43 1.0
 x43_v0_t1 bottleneck_x43 0.6311839113511563
 x44_v0_t1 obj 0.18088286512816967
 x44_v0_t1 one_v0 1.0
 x44_v0_t1 teammax_t1 1.0
 x44_v0_t1 teammin_t1 -1.0
 x44_v0_t1 slots_t1 -1.0
 x44_v0_t1 window_x44 1.0
 x44_v0_t1 bottleneck_x44 0.6336732359291312
 x45_v1_t1 obj 0.4543544567963731
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x45_v1_t1 bottleneck_x45 0.9975106754220251
 x46_v1_t1 obj 0.4540445306019787
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x46_v1_t1 bottleneck_x46 1.0
 x47_v1_t1 obj 0.4538016207738875
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x47_v1_t1 bottleneck_x47 0.9999768297912875
 x48_v1_t1 obj 0.7852901276906158
 x48_v1_t1 one_v1 1.0
 x48_v1_t1 teammax_t1 1.0
 x48_v1_t1 teammin_t1 -1.0
 x48_v1_t1 slots_t1 -1.0
 x48_v1_t1 window_x48 1.0
 x48_v1_t1 bottleneck_x48 0.8784411459489591
 x49_v1_t1 obj 0.78473729166813
 x49_v1_t1 one_v1 1.0
 x49_v1_t1 teammax_t1 1.0
 x49_v1_t1 teammin_t1 -1.0
 x49_v1_t1 slots_t1 -1.0
 x49_v1_t1 window_x49 1.0
 x49_v1_t1 bottleneck_x49 0.8809073003182215
 y0 obj -5.0
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -5.0
 y1 teammax_t1 -2.0
 y1 teammin_t1 1.0
 y1 tot_t1 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t0_1 obj -1.0
 z_t0_1 slots_t0 1.0
 z_t0_2 obj -0.5
 z_t0_2 slots_t0 1.0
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
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
 tot_t1_0 window_x13 -1.0
 tot_t1_0 window_x14 -1.0
 tot_t1_0 window_x15 -1.0
 tot_t1_0 window_x16 -1.0
 tot_t1_0 window_x17 -1.0
 tot_t1_0 window_x18 -1.0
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
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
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
 BV bnd x13_v0_t1
 BV bnd x14_v0_t1
 BV bnd x15_v0_t1
 BV bnd x16_v0_t1
 BV bnd x17_v0_t1
 BV bnd x18_v0_t1
 BV bnd x19_v0_t1
 BV bnd x20_v0_t1
 BV bnd x21_v0_t1
 BV bnd x22_v1_t1
 BV bnd x23_v1_t1
 BV bnd x24_v1_t1
 BV bnd x25_v1_t1
 BV bnd x26_v1_t1
 BV bnd x27_v1_t1
 BV bnd x28_v1_t1
 BV bnd x29_v1_t1
 BV bnd x30_v0_t0
 BV bnd x31_v0_t0
 BV bnd x32_v0_t0
 BV bnd x33_v0_t0
 BV bnd x34_v0_t0
 BV bnd x35_v1_t0
 BV bnd x36_v1_t0
 BV bnd x37_v1_t0
 BV bnd x38_v1_t0
 BV bnd x39_v1_t0
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v0_t1
 BV bnd x44_v0_t1
 BV bnd x45_v1_t1
 BV bnd x46_v1_t1
 BV bnd x47_v1_t1
 BV bnd x48_v1_t1
 BV bnd x49_v1_t1
 LO bnd y0 1.0
 UP bnd y0 1.0
 LO bnd y1 1.0
 UP bnd y1 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 BV bnd tot_t0_0
 UP bnd z_t1_1 1.0
 UP bnd z_t1_2 1.0
 BV bnd tot_t1_0
ENDATA
