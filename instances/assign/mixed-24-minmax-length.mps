NAME mixed-24-minmax-length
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.17946556285835344
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.4984384957785256
 x1_v0_t0 obj 0.32512112223804285
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.5866250904704687
 x2_v0_t0 obj 0.22385489038308673
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.5341583540076621
 x3_v0_t0 obj 0.19677403119075482
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.5110420787020561
 x4_v0_t0 obj 0.18913032161589796
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 0.5221444705908722
 x5_v0_t0 obj 0.21538283619782445
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.5636538699312524
 x6_v1_t0 obj 0.16122848411709437
 x6_v1_t0 one_v1 1.0
 x6_v1_t0 teammax_t0 1.0
 x6_v1_t0 teammin_t0 -1.0
 x6_v1_t0 slots_t0 -1.0
 x6_v1_t0 window_x6 1.0
 x6_v1_t0 bottleneck_x6 0.7795245977700705
 x7_v1_t0 obj 0.19081808955069007
 x7_v1_t0 one_v1 1.0
 x7_v1_t0 teammax_t0 1.0
 x7_v1_t0 teammin_t0 -1.0
 x7_v1_t0 slots_t0 -1.0
 x7_v1_t0 window_x7 1.0
 x7_v1_t0 bottleneck_x7 1.0
 x8_v1_t0 obj 0.17448449756950105
 x8_v1_t0 one_v1 1.0
 x8_v1_t0 teammax_t0 1.0
 x8_v1_t0 teammin_t0 -1.0
 x8_v1_t0 slots_t0 -1.0
 x8_v1_t0 window_x8 1.0
 x8_v1_t0 bottleneck_x8 0.889741299568935
 x9_v1_t0 obj 0.16743121105648542
 x9_v1_t0 one_v1 1.0
 x9_v1_t0 teammax_t0 1.0
 x9_v1_t0 teammin_t0 -1.0
 x9_v1_t0 slots_t0 -1.0
 x9_v1_t0 window_x9 1.0
 x9_v1_t0 bottleneck_x9 0.8382378629497443
 x10_v1_t0 obj 0.1638525349987287
 x10_v1_t0 one_v1 1.0
 x10_v1_t0 teammax_t0 1.0
 x10_v1_t0 teammin_t0 -1.0
 x10_v1_t0 slots_t0 -1.0
 x10_v1_t0 window_x10 1.0
 x10_v1_t0 bottleneck_x10 0.8092471394088095
 x11_v1_t0 obj 0.1647610895201965
 x11_v1_t0 one_v1 1.0
 x11_v1_t0 teammax_t0 1.0
 x11_v1_t0 teammin_t0 -1.0
 x11_v1_t0 slots_t0 -1.0
 x11_v1_t0 window_x11 1.0
 x11_v1_t0 bottleneck_x11 0.7738732184908004
 x12_v1_t0 obj 0.18143876605698725
 x12_v1_t0 one_v1 1.0
 x12_v1_t0 teammax_t0 1.0
 x12_v1_t0 teammin_t0 -1.0
 x12_v1_t0 slots_t0 -1.0
 x12_v1_t0 window_x12 1.0
 x12_v1_t0 bottleneck_x12 0.8066272659656534
 x13_v0_t0 obj 0.2454529294800505
 x13_v0_t0 one_v0 1.0
 x13_v0_t0 teammax_t0 1.0
 x13_v0_t0 teammin_t0 -1.0
 x13_v0_t0 slots_t0 -1.0
 x13_v0_t0 window_x13 1.0
 x13_v0_t0 bottleneck_x13 0.4791270914426728
 x14_v0_t0 obj 0.4422428432694289
 x14_v0_t0 one_v0 1.0
 x14_v0_t0 teammax_t0 1.0
 x14_v0_t0 teammin_t0 -1.0
 x14_v0_t0 slots_t0 -1.0
 x14_v0_t0 window_x14 1.0
 x14_v0_t0 bottleneck_x14 0.5115195903731952
 x15_v0_t0 obj 0.4400013225262267
 x15_v0_t0 one_v0 1.0
 x15_v0_t0 teammax_t0 1.0
 x15_v0_t0 teammin_t0 -1.0
 x15_v0_t0 slots_t0 -1.0
 x15_v0_t0 window_x15 1.0
 x15_v0_t0 bottleneck_x15 0.5185564284957803
 x16_v0_t0 obj 0.44724327771842975
 x16_v0_t0 one_v0 1.0
 x16_v0_t0 teammax_t0 1.0
 x16_v0_t0 teammin_t0 -1.0
 x16_v0_t0 slots_t0 -1.0
 x16_v0_t0 window_x16 1.0
 x16_v0_t0 bottleneck_x16 0.5388803959589011
 x17_v0_t0 obj 0.44326772905463996
 x17_v0_t0 one_v0 1.0
 x17_v0_t0 teammax_t0 1.0
 x17_v0_t0 teammin_t0 -1.0
 x17_v0_t0 slots_t0 -1.0
 x17_v0_t0 window_x17 1.0
 x17_v0_t0 bottleneck_x17 0.5449301781491275
 x18_v1_t0 obj 0.33865078299747875
 x18_v1_t0 one_v1 1.0
 x18_v1_t0 teammax_t0 1.0
 x18_v1_t0 teammin_t0 -1.0
 x18_v1_t0 slots_t0 -1.0
 x18_v1_t0 window_x18 1.0
 x18_v1_t0 bottleneck_x18 0.9074753658358841
 x19_v1_t0 obj 0.3393224986810292
 x19_v1_t0 one_v1 1.0
 x19_v1_t0 teammax_t0 1.0
 x19_v1_t0 teammin_t0 -1.0
 x19_v1_t0 slots_t0 -1.0
 x19_v1_t0 window_x19 1.0
 x19_v1_t0 bottleneck_x19 0.9408859536118163
 x20_v1_t0 obj 0.9959443492879253
 x20_v1_t0 one_v1 1.0
 x20_v1_t0 teammax_t0 1.0
 x20_v1_t0 teammin_t0 -1.0
 x20_v1_t0 slots_t0 -1.0
 x20_v1_t0 window_x20 1.0
 x20_v1_t0 bottleneck_x20 0.7918698368698164
 x21_v1_t0 obj 0.9963486903848425
 x21_v1_t0 one_v1 1.0
 x21_v1_t0 teammax_t0 1.0
 x21_v1_t0 teammin_t0 -1.0
 x21_v1_t0 slots_t0 -1.0
 x21_v1_t0 window_x21 1.0
 x21_v1_t0 bottleneck_x21 0.8116942247197793
 x22_v1_t0 obj 1.0
 x22_v1_t0 one_v1 1.0
 x22_v1_t0 teammax_t0 1.0
 x22_v1_t0 teammin_t0 -1.0
 x22_v1_t0 slots_t0 -1.0
 x22_v1_t0 window_x22 1.0
 x22_v1_t0 bottleneck_x22 0.8423841277168689
 y0 obj -10.0
 y0 teammax_t0 -2.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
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
 BV bnd x6_v1_t0
 BV bnd x7_v1_t0
 BV bnd x8_v1_t0
 BV bnd x9_v1_t0
 BV bnd x10_v1_t0
 BV bnd x11_v1_t0
 BV bnd x12_v1_t0
 BV bnd x13_v0_t0
 BV bnd x14_v0_t0
 BV bnd x15_v0_t0
 BV bnd x16_v0_t0
 BV bnd x17_v0_t0
 BV bnd x18_v1_t0
 BV bnd x19_v1_t0
 BV bnd x20_v1_t0
 BV bnd x21_v1_t0
 BV bnd x22_v1_t0
 LO bnd y0 1.0
 UP bnd y0 1.0
 UP bnd z_t0_1 1.0
 UP bnd z_t0_2 1.0
 BV bnd tot_t0_0
ENDATA
