NAME mixed-42-minmax-arrival
ROWS
 N obj
 L one_v0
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
COLUMNS
 MARKER 'MARKER' 'INTORG'
 x0_v0_t0 obj 0.7047907067187695
 x0_v0_t0 one_v0 1.0
 x0_v0_t0 teammax_t0 1.0
 x0_v0_t0 teammin_t0 -1.0
 x0_v0_t0 slots_t0 -1.0
 x0_v0_t0 window_x0 1.0
 x0_v0_t0 bottleneck_x0 0.7174696932744677
 x1_v0_t0 obj 0.9964575336715781
 x1_v0_t0 one_v0 1.0
 x1_v0_t0 teammax_t0 1.0
 x1_v0_t0 teammin_t0 -1.0
 x1_v0_t0 slots_t0 -1.0
 x1_v0_t0 window_x1 1.0
 x1_v0_t0 bottleneck_x1 0.7344937234768792
 x2_v0_t0 obj 0.6834290324181441
 x2_v0_t0 one_v0 1.0
 x2_v0_t0 teammax_t0 1.0
 x2_v0_t0 teammin_t0 -1.0
 x2_v0_t0 slots_t0 -1.0
 x2_v0_t0 window_x2 1.0
 x2_v0_t0 bottleneck_x2 0.7756975679253781
 x3_v0_t0 obj 0.6915260788363615
 x3_v0_t0 one_v0 1.0
 x3_v0_t0 teammax_t0 1.0
 x3_v0_t0 teammin_t0 -1.0
 x3_v0_t0 slots_t0 -1.0
 x3_v0_t0 window_x3 1.0
 x3_v0_t0 bottleneck_x3 0.8414043339548956
 x4_v0_t0 obj 0.733095704517399
 x4_v0_t0 one_v0 1.0
 x4_v0_t0 teammax_t0 1.0
 x4_v0_t0 teammin_t0 -1.0
 x4_v0_t0 slots_t0 -1.0
 x4_v0_t0 window_x4 1.0
 x4_v0_t0 bottleneck_x4 1.0
 x5_v0_t0 obj 0.8299123700327864
 x5_v0_t0 one_v0 1.0
 x5_v0_t0 teammax_t0 1.0
 x5_v0_t0 teammin_t0 -1.0
 x5_v0_t0 slots_t0 -1.0
 x5_v0_t0 window_x5 1.0
 x5_v0_t0 bottleneck_x5 0.6954778687898305
 x6_v0_t0 obj 0.9864572759915329
 x6_v0_t0 one_v0 1.0
 x6_v0_t0 teammax_t0 1.0
 x6_v0_t0 teammin_t0 -1.0
 x6_v0_t0 slots_t0 -1.0
 x6_v0_t0 window_x6 1.0
 x6_v0_t0 bottleneck_x6 0.7087568623359416
 x7_v0_t0 obj 0.9937095935808328
 x7_v0_t0 one_v0 1.0
 x7_v0_t0 teammax_t0 1.0
 x7_v0_t0 teammin_t0 -1.0
 x7_v0_t0 slots_t0 -1.0
 x7_v0_t0 window_x7 1.0
 x7_v0_t0 bottleneck_x7 0.7110701169785162
 x8_v0_t0 obj 1.0
 x8_v0_t0 one_v0 1.0
 x8_v0_t0 teammax_t0 1.0
 x8_v0_t0 teammin_t0 -1.0
 x8_v0_t0 slots_t0 -1.0
 x8_v0_t0 window_x8 1.0
 x8_v0_t0 bottleneck_x8 0.7116311205631933
 x9_v0_t0 obj 0.6927575465488932
 x9_v0_t0 one_v0 1.0
 x9_v0_t0 teammax_t0 1.0
 x9_v0_t0 teammin_t0 -1.0
 x9_v0_t0 slots_t0 -1.0
 x9_v0_t0 window_x9 1.0
 x9_v0_t0 bottleneck_x9 0.8336268862366719
 y0 obj -10.0
 y0 teammax_t0 -1.0
 y0 teammin_t0 1.0
 y0 tot_t0 -1.0
 MARKER 'MARKER' 'INTEND'
 z_t0_1 obj -1.0
 z_t0_1 slots_t0 1.0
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
RHS
 rhs one_v0 1.0
BOUNDS
 BV bnd x0_v0_t0
 BV bnd x1_v0_t0
 BV bnd x2_v0_t0
 BV bnd x3_v0_t0
 BV bnd x4_v0_t0
 BV bnd x5_v0_t0
 BV bnd x6_v0_t0
 BV bnd x7_v0_t0
 BV bnd x8_v0_t0
 BV bnd x9_v0_t0
 LO bnd y0 1.0
 UP bnd y0 1.0
 UP bnd z_t0_1 1.0
 BV bnd tot_t0_0
ENDATA
