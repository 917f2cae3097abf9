NAME mixed-12-minmax-length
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
 L teammax_t1
 L teammin_t1
 E slots_t1
 E tot_t1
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.10896705132572229
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.4901241940664795
 x1_v0_t0 obj 0.10990238173272694
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5182386584845217
 x2_v0_t0 obj 0.10945477289007365
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.495540365875739
 x3_v0_t0 obj 0.10998526489675027
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5058396805643135
 x4_v0_t0 obj 0.11136680876890691
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.5493324946598854
 x5_v1_t0 obj 0.10571736529791247
 x5_v1_t0 one_v1 1.0
 x5_v1_t0 teammax_t0 1.0
 x5_v1_t0 teammin_t0 -1.0
 x5_v1_t0 slots_t0 -1.0
 x5_v1_t0 window_x5 1.0
 x5_v1_t0 bottleneck_x5 0.4968815347824343
 x6_v1_t0 obj 0.10567895286727319
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.49491933058196486
 x7_v1_t0 obj 0.1057469931315799
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 0.49677132315651407
 x8_v1_t0 obj 0.10636610433523684
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.4972438795761337
 x9_v1_t0 obj 0.21850801870936704
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.6625723112419852
 x10_v1_t0 obj 0.10572536986775173
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.49671998000783163
 x11_v1_t0 obj 0.1063614357429437
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.49718265594357025
 x12_v0_t1 obj 0.09125182354224758
 x12_v0_t1 one_v0 1.0
 x12_v0_t1 teammax_t1 1.0
 x12_v0_t1 teammin_t1 -1.0
 x12_v0_t1 slots_t1 -1.0
 x12_v0_t1 window_x12 1.0
 x12_v0_t1 bottleneck_x12 0.8251341619117234
 x13_v0_t1 obj 0.19135574771751737
 x13_v0_t1 one_v0 1.0
 x13_v0_t1 teammax_t1 1.0
 x13_v0_t1 teammin_t1 -1.0
 x13_v0_t1 slots_t1 -1.0
 x13_v0_t1 window_x13 1.0
 x13_v0_t1 bottleneck_x13 0.6805694093290993
 x14_v0_t1 obj 0.10065613307373204
 x14_v0_t1 one_v0 1.0
 x14_v0_t1 teammax_t1 1.0
 x14_v0_t1 teammin_t1 -1.0
 x14_v0_t1 slots_t1 -1.0
 x14_v0_t1 window_x14 1.0
 x14_v0_t1 bottleneck_x14 0.8502924096113484
 x15_v0_t1 obj 0.10146394373104614
 x15_v0_t1 one_v0 1.0
 x15_v0_t1 teammax_t1 1.0
 x15_v0_t1 teammin_t1 -1.0
 x15_v0_t1 slots_t1 -1.0
 x15_v0_t1 window_x15 1.0
 x15_v0_t1 bottleneck_x15 1.0
 x16_v0_t1 obj 0.08703282215834561
 x16_v0_t1 one_v0 1.0
 x16_v0_t1 teammax_t1 1.0
 x16_v0_t1 teammin_t1 -1.0
 x16_v0_t1 slots_t1 -1.0
 x16_v0_t1 window_x16 1.0
 x16_v0_t1 bottleneck_x16 0.8907823284665923
 x17_v0_t1 obj 0.08781949864542332
 x17_v0_t1 one_v0 1.0
 x17_v0_t1 teammax_t1 1.0
 x17_v0_t1 teammin_t1 -1.0
 x17_v0_t1 slots_t1 -1.0
 x17_v0_t1 window_x17 1.0
 x17_v0_t1 bottleneck_x17 0.8575700650499409
 x18_v0_t1 obj 0.08900455055057352
 x18_v0_t1 one_v0 1.0
 x18_v0_t1 teammax_t1 1.0
 x18_v0_t1 teammin_t1 -1.0
 x18_v0_t1 slots_t1 -1.0
 x18_v0_t1 window_x18 1.0
 x18_v0_t1 bottleneck_x18 0.8370177891696238
 x19_v0_t1 obj 0.09636904344212992
 x19_v0_t1 one_v0 1.0
 x19_v0_t1 teammax_t1 1.0
 x19_v0_t1 teammin_t1 -1.0
 x19_v0_t1 slots_t1 -1.0
 x19_v0_t1 window_x19 1.0
 x19_v0_t1 bottleneck_x19 0.8313970131213392
 x20_v1_t1 obj 0.5231358223178337
 x20_v1_t1 one_v1 1.0
 x20_v1_t1 teammax_t1 1.0
 x20_v1_t1 teammin_t1 -1.0
 x20_v1_t1 slots_t1 -1.0
 x20_v1_t1 window_x20 1.0
 x20_v1_t1 bottleneck_x20 0.7397722359548803
 x21_v1_t1 obj 0.5118590855296343
 x21_v1_t1 one_v1 1.0
 x21_v1_t1 teammax_t1 1.0
 x21_v1_t1 teammin_t1 -1.0
 x21_v1_t1 slots_t1 -1.0
 x21_v1_t1 window_x21 1.0
 x21_v1_t1 bottleneck_x21 0.7252753371358901
 x22_v1_t1 obj 0.5596848540070037
 x22_v1_t1 one_v1 1.0
 x22_v1_t1 teammax_t1 1.0
 x22_v1_t1 teammin_t1 -1.0
 x22_v1_t1 slots_t1 -1.0
 x22_v1_t1 window_x22 1.0
 x22_v1_t1 bottleneck_x22 0.73855117283374
 x23_v1_t1 obj 0.5498090979528046
 x23_v1_t1 one_v1 1.0
 x23_v1_t1 teammax_t1 1.0
 x23_v1_t1 teammin_t1 -1.0
 x23_v1_t1 slots_t1 -1.0
 x23_v1_t1 window_x23 1.0
 x23_v1_t1 bottleneck_x23 0.7388228554421046
 x24_v1_t1 obj 0.5175071437228206
 x24_v1_t1 one_v1 1.0
 x24_v1_t1 teammax_t1 1.0
 x24_v1_t1 teammin_t1 -1.0
 x24_v1_t1 slots_t1 -1.0
 x24_v1_t1 window_x24 1.0
 x24_v1_t1 bottleneck_x24 0.7399923194624685
 x25_v1_t1 obj 1.0
 x25_v1_t1 one_v1 1.0
 x25_v1_t1 teammax_t1 1.0
 x25_v1_t1 teammin_t1 -1.0
 x25_v1_t1 slots_t1 -1.0
 x25_v1_t1 window_x25 1.0
 x25_v1_t1 bottleneck_x25 0.7370731275549925
 x26_v1_t1 obj 0.5133247517668843
 x26_v1_t1 one_v1 1.0
 x26_v1_t1 teammax_t1 1.0
 x26_v1_t1 teammin_t1 -1.0
 x26_v1_t1 slots_t1 -1.0
 x26_v1_t1 window_x26 1.0
 x26_v1_t1 bottleneck_x26 0.7402097983282556
 x27_v1_t1 obj 0.5202266156555414
 x27_v1_t1 one_v1 1.0
 x27_v1_t1 teammax_t1 1.0
 x27_v1_t1 teammin_t1 -1.0
 x27_v1_t1 slots_t1 -1.0
 x27_v1_t1 window_x27 1.0
 x27_v1_t1 bottleneck_x27 0.7398756451978724
 x28_v0_t0 obj 0.12387033542751659
 x28_v0_t0 one_v0 1.0
 x28_v0_t0 teammax_t0 1.0
 x28_v0_t0 teammin_t0 -1.0
 x28_v0_t0 slots_t0 -1.0
 x28_v0_t0 window_x28 1.0
 x28_v0_t0 bottleneck_x28 0.38910658635989864
 x29_v0_t0 obj 0.12387033542751662
 x29_v0_t0 one_v0 1.0
 x29_v0_t0 teammax_t0 1.0
 x29_v0_t0 teammin_t0 -1.0
 x29_v0_t0 slots_t0 -1.0
 x29_v0_t0 window_x29 1.0
 x29_v0_t0 bottleneck_x29 0.38910658635989864
 x30_v0_t0 obj 0.1239020499017699
 x30_v0_t0 one_v0 1.0
 x30_v0_t0 teammax_t0 1.0
 x30_v0_t0 teammin_t0 -1.0
 x30_v0_t0 slots_t0 -1.0
 x30_v0_t0 window_x30 1.0
 x30_v0_t0 bottleneck_x30 0.3917287577836988
 x31_v0_t0 obj 0.12390204990176992
 x31_v0_t0 one_v0 1.0
 x31_v0_t0 teammax_t0 1.0
 x31_v0_t0 teammin_t0 -1.0
 x31_v0_t0 slots_t0 -1.0
 x31_v0_t0 window_x31 1.0
 x31_v0_t0 bottleneck_x31 0.3917287577836988
 x32_v0_t0 obj 0.12540561590922125
 x32_v0_t0 one_v0 1.0
 x32_v0_t0 teammax_t0 1.0
 x32_v0_t0 teammin_t0 -1.0
 x32_v0_t0 slots_t0 -1.0
 x32_v0_t0 window_x32 1.0
 x32_v0_t0 bottleneck_x32 0.3921904409442597
 x33_v1_t0 obj 0.1421691250127253
 x33_v1_t0 one_v1 1.0
 x33_v1_t0 teammax_t0 1.0
 x33_v1_t0 teammin_t0 -1.0
 x33_v1_t0 slots_t0 -1.0
 x33_v1_t0 window_x33 1.0
 x33_v1_t0 bottleneck_x33 0.48433142619996633
 x34_v1_t0 obj 0.1421691250127253
 x34_v1_t0 one_v1 1.0
 x34_v1_t0 teammax_t0 1.0
 x34_v1_t0 teammin_t0 -1.0
 x34_v1_t0 slots_t0 -1.0
 x34_v1_t0 window_x34 1.0
 x34_v1_t0 bottleneck_x34 0.48433142619996633
 x35_v1_t0 obj 0.1421691250127253
 x35_v1_t0 one_v1 1.0
 x35_v1_t0 teammax_t0 1.0
 x35_v1_t0 teammin_t0 -1.0
 x35_v1_t0 slots_t0 -1.0
 x35_v1_t0 window_x35 1.0
 x35_v1_t0 bottleneck_x35 0.48433142619996633
 x36_v1_t0 obj 0.1421691250127253
 x36_v1_t0 one_v1 1.0
 x36_v1_t0 teammax_t0 1.0
 x36_v1_t0 teammin_t0 -1.0
 x36_v1_t0 slots_t0 -1.0
 x36_v1_t0 window_x36 1.0
 x36_v1_t0 bottleneck_x36 0.48433142619996633
 x37_v1_t0 obj 0.16549273855283483
 x37_v1_t0 one_v1 1.0
 x37_v1_t0 teammax_t0 1.0
 x37_v1_t0 teammin_t0 -1.0
 x37_v1_t0 slots_t0 -1.0
 x37_v1_t0 window_x37 1.0
 x37_v1_t0 bottleneck_x37 0.48588866215849563
 x38_v0_t1 obj 0.21466975586871795
 x38_v0_t1 one_v0 1.0
 x38_v0_t1 teammax_t1 1.0
 x38_v0_t1 teammin_t1 -1.0
 x38_v0_t1 slots_t1 -1.0
 x38_v0_t1 window_x38 1.0
 x38_v0_t1 bottleneck_x38 0.6425787599714401
 x39_v0_t1 obj 0.21422201741777663
 x39_v0_t1 one_v0 1.0
 x39_v0_t1 teammax_t1 1.0
 x39_v0_t1 teammin_t1 -1.0
 x39_v0_t1 slots_t1 -1.0
 x39_v0_t1 window_x39 1.0
 x39_v0_t1 bottleneck_x39 0.6579091425920025
 x40_v0_t1 obj 0.21422201741777663
 x40_v0_t1 one_v0 1.0
 x40_v0_t1 teammax_t1 1.0
 x40_v0_t1 teammin_t1 -1.0
 x40_v0_t1 slots_t1 -1.0
 x40_v0_t1 window_x40 1.0
 x40_v0_t1 bottleneck_x40 0.6579091425920025
 x41_v0_t1 obj 0.21466975586871795
 x41_v0_t1 one_v0 1.0
 x41_v0_t1 teammax_t1 1.0
 x41_v0_t1 teammin_t1 -1.0
 x41_v0_t1 slots_t1 -1.0
 x41_v0_t1 window_x41 1.0
 x41_v0_t1 bottleneck_x41 0.6425787599714401
 x42_v0_t1 obj 0.29227052394157327
 x42_v0_t1 one_v0 1.0
 x42_v0_t1 teammax_t1 1.0
 x42_v0_t1 teammin_t1 -1.0
 x42_v0_t1 slots_t1 -1.0
 x42_v0_t1 window_x42 1.0
 x42_v0_t1 bottleneck_x42 0.6208133404770191
 x43_v1_t1 obj 0.24341726274374076
 x43_v1_t1 one_v1 1.0
 x43_v1_t1 teammax_t1 1.0
 x43_v1_t1 teammin_t1 -1.0
 x43_v1_t1 slots_t1 -1.0
 x43_v1_t1 window_x43 1.0
 x43_v1_t1 bottleneck_x43 0.6973840535293052
 x44_v1_t1 obj 0.24341726274374076
 x44_v1_t1 one_v1 1.0
 x44_v1_t1 teammax_t1 1.0
 x44_v1_t1 teammin_t1 -1.0
 x44_v1_t1 slots_t1 -1.0
 x44_v1_t1 window_x44 1.0
 x44_v1_t1 bottleneck_x44 0.6973840535293052
 x45_v1_t1 obj 0.24341726274374076
 x45_v1_t1 one_v1 1.0
 x45_v1_t1 teammax_t1 1.0
 x45_v1_t1 teammin_t1 -1.0
 x45_v1_t1 slots_t1 -1.0
 x45_v1_t1 window_x45 1.0
 x45_v1_t1 bottleneck_x45 0.6973840535293052
 x46_v1_t1 obj 0.296252036133284
 x46_v1_t1 one_v1 1.0
 x46_v1_t1 teammax_t1 1.0
 x46_v1_t1 teammin_t1 -1.0
 x46_v1_t1 slots_t1 -1.0
 x46_v1_t1 window_x46 1.0
 x46_v1_t1 bottleneck_x46 0.7018716344565469
 x47_v1_t1 obj 0.24341726274374076
 x47_v1_t1 one_v1 1.0
 x47_v1_t1 teammax_t1 1.0
 x47_v1_t1 teammin_t1 -1.0
 x47_v1_t1 slots_t1 -1.0
 x47_v1_t1 window_x47 1.0
 x47_v1_t1 bottleneck_x47 0.6973840535293052
 y0 obj -6.666666666666667
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 y1 obj -3.3333333333333335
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
 MARKER 'MARKER' 'INTEND'
 z_t1_1 obj -1.0
 z_t1_1 slots_t1 1.0
 z_t1_2 obj -0.5
 z_t1_2 slots_t1 1.0
 MARKER 'MARKER' 'INTORG'
 tot_t1_0 obj 0.0
 tot_t1_0 tot_t1 1.0
 tot_t1_0 window_x12 -1.0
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
RHS
 rhs one_v0 1.0
 rhs one_v1 1.0
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v0_t0
 BV bnd x2_v0_t0
 BV bnd x3_v0_t0
 BV bnd x4_v0_t0
 BV bnd x5_v1_t0
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v0_t1
 BV bnd x13_v0_t1
 BV bnd x14_v0_t1
 BV bnd x15_v0_t1
 BV bnd x16_v0_t1
 BV bnd x17_v0_t1
 BV bnd x18_v0_t1
 BV bnd x19_v0_t1
 BV bnd x20_v1_t1
 BV bnd x21_v1_t1
 BV bnd x22_v1_t1
 BV bnd x23_v1_t1
 BV bnd x24_v1_t1
 BV bnd x25_v1_t1
 BV bnd x26_v1_t1
 BV bnd x27_v1_t1
 BV bnd x28_v0_t0
 BV bnd x29_v0_t0
 BV bnd x30_v0_t0
 BV bnd x31_v0_t0
 BV bnd x32_v0_t0
 BV bnd x33_v1_t0
 BV bnd x34_v1_t0
 BV bnd x35_v1_t0
 BV bnd x36_v1_t0
 BV bnd x37_v1_t0
 BV bnd x38_v0_t1
 BV bnd x39_v0_t1
 BV bnd x40_v0_t1
 BV bnd x41_v0_t1
 BV bnd x42_v0_t1
 BV bnd x43_v1_t1
 BV bnd x44_v1_t1
 BV bnd x45_v1_t1
 BV bnd x46_v1_t1
 BV bnd x47_v1_t1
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
