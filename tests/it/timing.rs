//! TOT*: the reference case of algorithms.md §5, and exact enumeration against a fine grid
//! scan of the team criterion on random instances.

use crate::support::xorshift;
use coplan::timing::{Criterion, MemberOptions, PathTiming, coordination_cost, tot_star};

fn member(paths: &[(f64, f64)]) -> MemberOptions {
    MemberOptions {
        v_min: 0.15,
        v_max: 0.25,
        depart_s: 0.0,
        paths: paths
            .iter()
            .map(|&(length_m, spatial_exposure)| PathTiming {
                length_m,
                spatial_exposure,
            })
            .collect(),
        stretch: false,
    }
}

fn reference_team() -> Vec<MemberOptions> {
    vec![
        member(&[(100.0, 5.0), (110.0, 1.0), (130.0, 0.2)]),
        member(&[(80.0, 8.0), (95.0, 2.0), (120.0, 0.5)]),
        member(&[(120.0, 1.0), (125.0, 0.8), (140.0, 0.1)]),
    ]
}

#[test]
fn reference_case_length_only_and_with_exposure() {
    let team = reference_team();
    let t = tot_star(&team, 0.0, Criterion::SumCost).unwrap();
    assert_eq!(t.tot_s, 480.0);
    assert!((t.value - 300.0).abs() < 1e-9);
    let t = tot_star(&team, 10.0, Criterion::SumCost).unwrap();
    assert!((t.tot_s - 560.0).abs() < 1e-9, "{}", t.tot_s);
    assert!((t.value - 425.948_717_95).abs() < 1e-8, "{}", t.value);
    assert!(
        t.members.iter().all(|m| m.path == 2),
        "the third path for all: {:?}",
        t.members
    );
    for (m, c) in team.iter().zip(&t.members) {
        assert!(c.speed_mps >= m.v_min - 1e-12 && c.speed_mps <= m.v_max + 1e-12);
    }
}

#[test]
fn earliest_and_max_criteria() {
    let team = reference_team();
    // Vehicle 3's shortest path opens at 120/0.25 = 480 s; everyone else can make it by then.
    let t = tot_star(&team, 10.0, Criterion::Earliest).unwrap();
    assert_eq!(t.tot_s, 480.0);
    // The critical member cannot arrive earlier on its chosen path (ties: the lowest index;
    // here vehicles 2 and 3 both open at 480 s).
    let c = t.critical;
    assert_eq!(
        team[c].paths[t.members[c].path].length_m / team[c].v_max,
        480.0
    );
    assert_eq!(c, 1);
    let t = tot_star(&team, 10.0, Criterion::MaxCost).unwrap();
    let grid_best = (4800..9400)
        .map(|i| f64::from(i) / 10.0)
        .filter_map(|th| {
            team.iter()
                .map(|m| coordination_cost(m, 10.0, th).map(|c| c.1))
                .collect::<Option<Vec<_>>>()
        })
        .map(|v| v.into_iter().fold(f64::NEG_INFINITY, f64::max))
        .fold(f64::INFINITY, f64::min);
    assert!(
        t.value <= grid_best + 1e-9 && grid_best - t.value < 0.05,
        "{} vs grid {grid_best}",
        t.value
    );
}

#[test]
fn disjoint_windows_have_no_tot() {
    let team = vec![member(&[(100.0, 1.0)]), member(&[(1000.0, 1.0)])];
    assert!(tot_star(&team, 1.0, Criterion::SumCost).is_none());
}

#[test]
fn exact_enumeration_equals_a_fine_grid_scan_on_200_random_instances() {
    let mut next = xorshift(0x7070_0001);
    let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
    for case in 0..200 {
        // Every other case lets paths stretch (windows open to the right).
        let stretch = case % 2 == 1;
        let team: Vec<MemberOptions> = (0..2 + (unit() * 4.0) as usize)
            .map(|_| MemberOptions {
                v_min: 40.0 + 20.0 * unit(),
                v_max: 70.0 + 20.0 * unit(),
                depart_s: 30.0 * unit(),
                paths: (0..1 + (unit() * 4.0) as usize)
                    .map(|_| PathTiming {
                        length_m: 15_000.0 + 10_000.0 * unit(),
                        spatial_exposure: 5000.0 * unit(),
                    })
                    .collect(),
                stretch,
            })
            .collect();
        let w = 0.5 * unit();
        let exact = tot_star(&team, w, Criterion::SumCost);
        let (lo, hi) = (0.0, 700.0);
        let n = 200_000;
        let step = (hi - lo) / n as f64;
        let scan = (0..=n)
            .map(|i| lo + step * i as f64)
            .filter_map(|th| {
                team.iter()
                    .map(|m| coordination_cost(m, w, th).map(|c| c.1))
                    .collect::<Option<Vec<_>>>()
                    .map(|v| (th, v.iter().sum::<f64>()))
            })
            .fold(None, |b: Option<(f64, f64)>, x| {
                if b.is_none_or(|b| x.1 < b.1) {
                    Some(x)
                } else {
                    b
                }
            });
        match (exact, scan) {
            (None, None) => {}
            (Some(e), Some((_, g))) => {
                let slope: f64 = team
                    .iter()
                    .map(|m| {
                        m.paths
                            .iter()
                            .map(|p| w * p.spatial_exposure / p.length_m)
                            .fold(0.0, f64::max)
                            + if stretch { m.v_min } else { 0.0 }
                    })
                    .sum();
                assert!(
                    e.value <= g + 1e-9,
                    "case {case}: exact {} above the grid {g}",
                    e.value
                );
                assert!(
                    g - e.value <= slope * step + 1e-9,
                    "case {case}: exact {} vs grid {g}",
                    e.value
                );
            }
            (e, g) => panic!("case {case}: exact {e:?} vs grid {g:?}"),
        }
    }
}

mod entry {
    use crate::support::xorshift;
    use coplan::geom::{Circle, KeepOut, Point, Polyline};
    use coplan::timing::{
        angle_on, redirect, redirect_along_ring, spread_angles, spread_angles_weighted,
    };
    use std::f64::consts::{PI, TAU};

    fn gap(a: f64, b: f64) -> f64 {
        let d = (a - b).rem_euclid(TAU);
        d.min(TAU - d)
    }

    #[test]
    fn two_close_entries_open_symmetrically() {
        let s = 0.5;
        let out = spread_angles(&[1.0, 1.2], s).unwrap();
        assert!(
            (out[0] - 0.85).abs() < 1e-12 && (out[1] - 1.35).abs() < 1e-12,
            "{out:?}"
        );
        // Across the 0/2π seam.
        let out = spread_angles(&[0.1, TAU - 0.1], s).unwrap();
        assert!((gap(out[0], out[1]) - s).abs() < 1e-12);
        assert!((gap(out[0], 0.1) - 0.15).abs() < 1e-12);
    }

    #[test]
    fn a_heavy_member_stays_and_the_other_makes_room() {
        // Two members 0.2 rad apart, 0.5 rad wanted. Closed form of the weighted fit: the
        // shifted angles (1.0, 1.2 − 0.5) pool at their weighted mean m, then θ = (m, m + s).
        let (s, w) = (0.5, 1e6);
        let out = spread_angles_weighted(&[1.0, 1.2], &[w, 1.0], s).unwrap();
        let m = (w * 1.0 + 0.7) / (w + 1.0);
        assert!((out[0] - m).abs() < 1e-12, "{out:?}");
        assert!((out[1] - (m + s)).abs() < 1e-12, "{out:?}");
        // Equal weights are the unweighted spread.
        let even = spread_angles_weighted(&[1.0, 1.2], &[1.0, 1.0], s).unwrap();
        assert_eq!(even, spread_angles(&[1.0, 1.2], s).unwrap());
    }

    #[test]
    fn separated_layouts_are_left_alone_and_crowded_ones_are_spread() {
        let mut next = xorshift(0xe17e_0001);
        let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
        for case in 0..300 {
            let n = 2 + (unit() * 5.0) as usize;
            let s = 0.3 + 0.6 * unit();
            let natural: Vec<f64> = (0..n).map(|_| unit() * TAU).collect();
            let Some(out) = spread_angles(&natural, s) else {
                assert!(n as f64 * s > TAU, "case {case}");
                continue;
            };
            for i in 0..n {
                for j in i + 1..n {
                    assert!(gap(out[i], out[j]) >= s - 1e-9, "case {case}: {out:?}");
                }
            }
            let feasible = (0..n).all(|i| (i + 1..n).all(|j| gap(natural[i], natural[j]) >= s));
            if feasible {
                assert!(
                    natural.iter().zip(&out).all(|(a, b)| gap(*a, *b) < 1e-9),
                    "case {case}: moved a feasible layout"
                );
            }
            // No worse than the evenly spaced layouts rotated to each member's angle.
            let cost = |t: &[f64]| {
                natural
                    .iter()
                    .zip(t)
                    .map(|(a, b)| gap(*a, *b).powi(2))
                    .sum::<f64>()
            };
            let mut order: Vec<usize> = (0..n).collect();
            order.sort_by(|&a, &b| natural[a].total_cmp(&natural[b]));
            for &anchor in &order {
                let pos = order.iter().position(|&i| i == anchor).unwrap();
                let mut even = vec![0.0; n];
                for (k, &i) in order.iter().enumerate() {
                    even[i] = natural[anchor] + (k as f64 - pos as f64) * (TAU / n as f64).max(s);
                }
                if (0..n).all(|i| (i + 1..n).all(|j| gap(even[i], even[j]) >= s - 1e-9)) {
                    assert!(
                        cost(&out) <= cost(&even) + 1e-9,
                        "case {case}: {} vs even {}",
                        cost(&out),
                        cost(&even)
                    );
                }
            }
        }
    }

    #[test]
    fn redirected_paths_enter_where_asked_and_stay_clear() {
        let circle = Circle::new(Point::new(10_000.0, 0.0), 2000.0);
        let path = Polyline::new(vec![
            Point::new(0.0, 0.0),
            Point::new(4000.0, 0.0),
            Point::new(10_000.0, 0.0),
        ]);
        let keep_out = KeepOut::new(vec![Circle::new(Point::new(5000.0, 3000.0), 500.0)], vec![]);
        for theta in [PI - 0.6, PI - 0.2, PI + 0.4] {
            let new = redirect(&path, &circle, theta, 1000.0, &keep_out).expect("reachable entry");
            let (first, _) = new.first_entry(&circle).unwrap();
            assert!(
                (angle_on(&circle, first).rem_euclid(TAU) - theta.rem_euclid(TAU)).abs() < 1e-9
            );
            assert_eq!(new.points[0], path.points[0]);
            assert_eq!(*new.points.last().unwrap(), circle.center);
            assert!(keep_out.path_is_clear(&new));
        }
        // An entry on the far side cannot be reached without crossing the circle first.
        assert!(redirect(&path, &circle, 0.0, 1000.0, &keep_out).is_none());
    }

    #[test]
    fn a_grazing_approach_follows_the_ring_to_an_entry_no_straight_leg_reaches() {
        // Found by the campaign (paper-like-20-9, Voronoi): every path came in nearly along
        // the detection circle, so the straight leg to a spread entry point either crossed the
        // circle early or grazed it, and timing gave up. Here the path crosses the circle at
        // 18° from its tangent; the entry asked for is 48° round the circle from its own.
        let circle = Circle::new(Point::new(10_000.0, 0.0), 2000.0);
        let path = Polyline::new(vec![
            Point::new(0.0, 1900.0),
            Point::new(10_000.0, 1900.0),
            circle.center,
        ]);
        let (approach, theta) = (2000.0, 60f64.to_radians());
        let none = KeepOut::new(vec![], vec![]);
        assert!(redirect(&path, &circle, theta, approach, &none).is_none());
        let new =
            redirect_along_ring(&path, &circle, theta, approach, &none).expect("via the ring");
        let (first, _) = new.first_entry(&circle).unwrap();
        assert!((angle_on(&circle, first) - theta).abs() < 1e-9, "{first:?}");
        assert_eq!(new.points[0], path.points[0]);
        assert_eq!(*new.points.last().unwrap(), circle.center);
        // Up to the entry point every vertex lies between the circle and the ring, and the
        // last leg crosses the circle at 15° or more from its tangent.
        let k = new.points.len() - 2;
        let ring = circle.radius + approach;
        for p in &new.points[1..k] {
            let r = p.distance(circle.center);
            assert!(r > circle.radius && r <= ring + 1e-6, "{p:?} at {r} m");
        }
        let (a, e) = (new.points[k - 1], new.points[k]);
        let inward = (circle.center - e) * (1.0 / circle.radius);
        assert!((e - a).dot(inward) >= 15f64.to_radians().sin() * a.distance(e));
        // A threat on the ring blocks that way round.
        let on_ring = circle.center + Point::from_angle(120f64.to_radians()) * ring;
        let blocked = KeepOut::new(vec![Circle::new(on_ring, 300.0)], vec![]);
        assert!(redirect_along_ring(&path, &circle, theta, approach, &blocked).is_none());
    }
}

mod stretching {
    use crate::support::xorshift;
    use coplan::geom::{Circle, KeepOut, Point, Polyline};
    use coplan::timing::{Corridor, StretchSettings, flyable_radius, insert_loiter, stretch};

    fn corridor(keep_out: &KeepOut, size: f64) -> Corridor<'_> {
        Corridor {
            keep_out,
            avoid: Vec::new(),
            area_min: Point::new(-size, -size),
            area_max: Point::new(size, size),
        }
    }

    fn line(a: Point, b: Point) -> Polyline {
        Polyline::new(vec![a, b])
    }

    /// Every accepted length lies in [L*, L*(1 + 5e-4)], inside 0.1 %.
    fn assert_length(p: &Polyline, target: f64) {
        let l = p.length();
        assert!(
            l >= target * (1.0 - 1e-9) && l <= target * 1.001,
            "length {l} vs {target}"
        );
    }

    #[test]
    fn reference_segment_reaches_130_past_two_circles() {
        let keep_out = KeepOut::new(
            vec![
                Circle::new(Point::new(35.0, 12.0), 8.0),
                Circle::new(Point::new(65.0, -12.0), 8.0),
            ],
            Vec::new(),
        );
        let c = corridor(&keep_out, 200.0);
        let seed = line(Point::new(0.0, 0.0), Point::new(100.0, 0.0));
        let out = stretch(&seed, 130.0, &c, &StretchSettings::default()).unwrap();
        assert_length(&out.path, 130.0);
        assert!(keep_out.circle_clearance(&out.path) >= 0.0);
        assert_eq!(out.path.points[0], Point::new(0.0, 0.0));
        assert_eq!(*out.path.points.last().unwrap(), Point::new(100.0, 0.0));
        // The smoothness term leaves no corner sharper than a 2 m turn radius can fly (the
        // 50 segments are 2.6 m long).
        assert!(
            flyable_radius(&out.path) > 2.0,
            "{}",
            flyable_radius(&out.path)
        );
    }

    #[test]
    fn a_length_no_curve_of_that_curvature_reaches_fails_at_once_by_schurs_bound() {
        // Found by AFL: R = 30 km on a 10 km area made timing run convex programs for seconds.
        // A curve of length L ≤ 2πR at curvature ≤ 1/R spans a chord ≥ 2R·sin(L/2R), so a
        // 10.4 km chord cannot be stretched to 136 km at R = 30 km; at R = 3 km it can (the
        // bound needs nothing there: 136 km > 2πR). An arc of radius R asked for its own
        // length meets the bound exactly and is not refused by it.
        use coplan::timing::StretchFailure;
        let ko = KeepOut::default();
        let c = corridor(&ko, 200_000.0);
        let seed = line(Point::new(0.0, 0.0), Point::new(10_370.0, 0.0));
        let at = |r: f64| StretchSettings {
            useless_below_radius_m: r,
            ..StretchSettings::default()
        };
        assert_eq!(
            stretch(&seed, 136_261.0, &c, &at(30_060.0)).err(),
            Some(StretchFailure::CurvatureBound)
        );
        assert_ne!(
            stretch(&seed, 136_261.0, &c, &at(3_000.0)).err(),
            Some(StretchFailure::CurvatureBound)
        );
        let (r, l) = (5_000.0, 12_000.0);
        let arc = Polyline::new(
            (0..=200)
                .map(|k| {
                    let t = l / r * f64::from(k) / 200.0;
                    Point::new(r * t.sin(), r * (1.0 - t.cos()))
                })
                .collect(),
        );
        assert_ne!(
            stretch(&arc, arc.length(), &c, &at(r)).err(),
            Some(StretchFailure::CurvatureBound)
        );
        // Slightly longer than the arc cannot be flown at R between the same ends (L < πR).
        assert_eq!(
            stretch(&arc, arc.length() * 1.01, &c, &at(r)).err(),
            Some(StretchFailure::CurvatureBound)
        );
    }

    #[test]
    fn a_straight_seed_does_not_stall() {
        let keep_out = KeepOut::default();
        let c = corridor(&keep_out, 1e4);
        let seed = line(Point::new(0.0, 0.0), Point::new(1000.0, 0.0));
        let out = stretch(&seed, 1400.0, &c, &StretchSettings::default()).unwrap();
        assert_length(&out.path, 1400.0);
    }

    #[test]
    fn random_layouts_stretch_clear_and_smooth() {
        let mut next = xorshift(0x5e7c_0001);
        let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
        let mut solved = 0;
        for case in 0..60 {
            let (a, b) = (Point::new(0.0, 0.0), Point::new(10_000.0, 0.0));
            let mut circles = Vec::new();
            while circles.len() < 5 {
                let c = Circle::new(
                    Point::new(1000.0 + 8000.0 * unit(), -4000.0 + 8000.0 * unit()),
                    300.0 + 700.0 * unit(),
                );
                if c.segment_clearance(a, b) > 50.0 {
                    circles.push(c);
                }
            }
            // Every other layout adds two rectangular obstacles clear of the line.
            let mut polygons = Vec::new();
            while case % 2 == 1 && polygons.len() < 2 {
                let (x, y) = (1000.0 + 7000.0 * unit(), -4000.0 + 8000.0 * unit());
                let (w, h) = (300.0 + 1200.0 * unit(), 300.0 + 1200.0 * unit());
                if y.abs() < 100.0 || (y < 0.0 && y + h > -100.0) {
                    continue;
                }
                let pts = vec![
                    Point::new(x, y),
                    Point::new(x + w, y),
                    Point::new(x + w, y + h),
                    Point::new(x, y + h),
                ];
                polygons.push(coplan::geom::Polygon::new(pts).unwrap());
            }
            let keep_out = KeepOut::new(circles, polygons);
            let c = corridor(&keep_out, 20_000.0);
            let target = 10_000.0 * (1.1 + 0.4 * unit());
            let settings = StretchSettings {
                min_turn_radius_m: 200.0,
                ..StretchSettings::default()
            };
            let Ok(out) = stretch(&line(a, b), target, &c, &settings) else {
                continue;
            };
            solved += 1;
            assert_length(&out.path, target);
            assert!(
                keep_out.path_is_clear(&out.path),
                "case {case}: enters a critical area or obstacle"
            );
            assert!(
                flyable_radius(&out.path) >= 200.0,
                "case {case}: flyable radius {}",
                flyable_radius(&out.path)
            );
        }
        assert!(solved >= 55, "only {solved} of 60 layouts stretched");
    }

    #[test]
    fn loiter_adds_the_exact_extra_length_clear_of_keep_out() {
        let keep_out = KeepOut::new(
            vec![Circle::new(Point::new(5000.0, 1500.0), 1000.0)],
            Vec::new(),
        );
        let c = corridor(&keep_out, 20_000.0);
        let seed = Polyline::new(vec![
            Point::new(0.0, 0.0),
            Point::new(5000.0, 0.0),
            Point::new(10_000.0, 0.0),
        ]);
        let extra = 7000.0;
        let out = insert_loiter(&seed, extra..=extra, 400.0, None, &c).unwrap();
        assert!((out.length() - seed.length() - extra).abs() < 1e-6);
        assert!(keep_out.path_is_clear(&out));
        assert!(flyable_radius(&out) >= 400.0, "{}", flyable_radius(&out));
        // Less than one orbit at the minimum radius cannot be loitered on the path; a vehicle
        // with a heading cannot begin on an arc either.
        let east = Some(Point::new(1.0, 0.0));
        assert!(insert_loiter(&seed, 1000.0..=1000.0, 400.0, east, &c).is_none());
    }

    /// Distance from `c` to the segment a–b, m (closed form, independent of the library).
    fn segment_distance(c: Point, a: Point, b: Point) -> f64 {
        let ab = b - a;
        let t = ((c - a).dot(ab) / ab.dot(ab)).clamp(0.0, 1.0);
        c.distance(a + ab * t)
    }

    /// The smallest radius at which every corner of `p` (no heading at its start) can be
    /// rounded inside the legs: each leg shared by its two corners' tangent lengths R·tan(θ/2).
    fn corner_radius(p: &Polyline) -> f64 {
        let pts = &p.points;
        let turn = |j: usize| {
            let (u, w) = (pts[j] - pts[j - 1], pts[j + 1] - pts[j]);
            (u.cross(w).atan2(u.dot(w)).abs() / 2.0).tan()
        };
        (1..pts.len() - 1)
            .flat_map(|j| {
                let before = if j > 1 { turn(j - 1) } else { 0.0 };
                let after = if j + 2 < pts.len() { turn(j + 1) } else { 0.0 };
                let t = turn(j);
                [
                    pts[j - 1].distance(pts[j]) / (t + before),
                    pts[j].distance(pts[j + 1]) / (t + after),
                ]
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn a_start_near_its_detection_circle_waits_on_an_orbit_behind_it() {
        // Found by the campaign (mixed-1385, mixed-1029...): a vehicle with no heading 145 m
        // from the detection circle it must not enter before the entry point. An orbit
        // tangent to the path ahead of the start would cross the circle; one through the
        // start and behind it does not.
        let detection = Circle::new(Point::new(0.0, 1645.0), 1500.0);
        let keep_out = KeepOut::default();
        let mut c = corridor(&keep_out, 1e5);
        c.avoid = vec![detection];
        let seed = line(Point::new(0.0, 0.0), Point::new(0.0, 145.0));
        let r = 391.0;
        for extra in [3000.0, 2600.0, 9000.0] {
            let out = insert_loiter(&seed, extra..=extra, r, None, &c)
                .expect("an orbit behind the start");
            assert!((out.length() - seed.length() - extra).abs() < 1e-6 * extra);
            assert_eq!(out.points[0], seed.points[0]);
            assert_eq!(out.points.last(), seed.points.last());
            let nearest = out
                .segments()
                .map(|(a, b)| segment_distance(detection.center, a, b))
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest >= 1500.0 - 1e-6,
                "extra {extra}: {nearest} m from the centre"
            );
            assert!(
                corner_radius(&out) >= r,
                "extra {extra}: {}",
                corner_radius(&out)
            );
        }
        // Schur's comparison theorem: a curve of length L ≤ 2πR whose curvature is at most
        // 1/R has a chord of at least 2R·sin(L/2R) (763 m for L = 1400 m), so a flyable path
        // of 1400 m cannot end 145 m from its start: no loiter, whatever the placement.
        assert!(insert_loiter(&seed, 1255.0..=1255.0, r, None, &c).is_none());
    }

    #[test]
    fn flyable_radius_closed_forms() {
        // A right-angle corner between two 100 m legs: R·tan 45° ≤ 100.
        let p = Polyline::new(vec![
            Point::new(0.0, 0.0),
            Point::new(100.0, 0.0),
            Point::new(100.0, 100.0),
        ]);
        assert!((flyable_radius(&p) - 100.0).abs() < 1e-9);
        // Two 60° turns share a 50 m leg: 2·R·tan 30° ≤ 50.
        let q = Polyline::new(vec![
            Point::new(-100.0, 0.0),
            Point::new(0.0, 0.0),
            Point::new(25.0, 25.0 * 3f64.sqrt()),
            Point::new(125.0, 25.0 * 3f64.sqrt()),
        ]);
        let want = 50.0 / (2.0 * (30f64).to_radians().tan());
        assert!(
            (flyable_radius(&q) - want).abs() < 1e-9,
            "{}",
            flyable_radius(&q)
        );
        assert!(
            flyable_radius(&Polyline::new(vec![
                Point::new(0.0, 0.0),
                Point::new(1.0, 0.0)
            ]))
            .is_infinite()
        );
    }
}

mod teams {
    use crate::support::{all_problems, problem};
    use coplan::Scenario;
    use coplan::plan::{Plan, plan};
    use coplan::scenario::{Format, Method};
    use coplan::timing::{StretchUsed, TeamStatus, angle_on, flyable_radius};

    /// The acceptance invariants of every OK team of `p`.
    pub fn check_teams(s: &Scenario, p: &Plan) {
        let keep_out = s.known_keep_out();
        let sep = s.planner().timing.entry_separation_deg.to_radians();
        for t in p.teams.iter().filter(|t| t.status == TeamStatus::Ok) {
            let tot = t.tot_s.unwrap();
            let target = &s.targets()[t.target];
            let circle = target.detection_circle();
            let mut angles = Vec::new();
            for m in &t.members {
                let v = &s.vehicles()[m.vehicle];
                let name = format!("{} {}", s.name(), v.id);
                assert!(
                    (m.arrival_s - tot).abs() <= 0.5,
                    "{name}: {} vs {tot}",
                    m.arrival_s
                );
                let (entry, flown) = m.path.first_entry(&circle).unwrap();
                assert!(entry.distance(m.entry) < 1e-6, "{name}: entry");
                assert!(
                    (flown - m.length_to_entry_m).abs() < 1e-6 * flown,
                    "{name}: length"
                );
                // The arrival follows from the path and the speed, not from TOT*.
                let arrival = v.start_s + flown / m.speed_mps;
                assert!(
                    (arrival - tot).abs() <= 0.5,
                    "{name}: flown arrival {arrival}"
                );
                assert!(
                    m.speed_mps >= v.speed_mps.min * (1.0 - 1e-9)
                        && m.speed_mps <= v.speed_mps.max * (1.0 + 1e-9),
                    "{name}: speed {}",
                    m.speed_mps
                );
                assert!(keep_out.path_is_clear(&m.path), "{name}: enters keep-out");
                assert_eq!(m.path.points[0], v.start_m, "{name}: start");
                assert_eq!(
                    *m.path.points.last().unwrap(),
                    target.position_m,
                    "{name}: end"
                );
                let (section, _) = m.path.split_at_entry(&circle);
                assert!(
                    flyable_radius(&section) >= v.min_turn_radius_m,
                    "{name}: turn radius {}",
                    flyable_radius(&section)
                );
                angles.push(angle_on(&circle, m.entry));
            }
            for i in 0..angles.len() {
                for j in 0..i {
                    let d = (angles[i] - angles[j]).rem_euclid(std::f64::consts::TAU);
                    let d = d.min(std::f64::consts::TAU - d);
                    assert!(d >= sep - 1e-9, "{}: entries {d} rad apart", s.name());
                }
            }
        }
    }

    #[test]
    fn every_problem_times_its_teams_with_the_roadmap() {
        for path in all_problems() {
            let s = Scenario::load(&path).unwrap();
            let p = plan(&s, Method::Voronoi);
            let walled = s.name() == "walled";
            assert_eq!(p.ok(), !walled, "{}: {}", s.name(), p.status());
            check_teams(&s, &p);
        }
    }

    #[test]
    fn the_paper_times_its_team_with_the_field() {
        let s = Scenario::load(&problem("paper.toml")).unwrap();
        let p = plan(&s, Method::Field);
        assert!(p.ok(), "{}", p.status());
        assert_eq!(p.teams.len(), 1);
        assert_eq!(p.teams[0].members.len(), 3);
        check_teams(&s, &p);
    }

    /// U1 starts next to the target, U2 far away: the team (both needed) can only meet if
    /// U1's path is lengthened.
    fn near_and_far(stretch: &str) -> Scenario {
        let text = format!(
            r#"
name = "near-far"
[area]
min_m = [0.0, 0.0]
max_m = [30000.0, 30000.0]
[[vehicle]]
id = "U1"
start_m = [12000.0, 15000.0]
speed_mps = {{ min = 50.0, max = 70.0 }}
min_turn_radius_m = 300.0
sensor_range_m = 1500.0
[[vehicle]]
id = "U2"
start_m = [1000.0, 2000.0]
speed_mps = {{ min = 50.0, max = 70.0 }}
min_turn_radius_m = 300.0
sensor_range_m = 1500.0
[[target]]
id = "T1"
position_m = [20000.0, 20000.0]
detection_radius_m = 2000.0
team_min = 2
[[threat]]
id = "R1"
center_m = [11000.0, 19000.0]
critical_radius_m = 1200.0
danger_radius_m = 2500.0
[[threat]]
id = "R2"
center_m = [16000.0, 12000.0]
critical_radius_m = 1000.0
danger_radius_m = 2000.0
[planner]
method = "voronoi"
[planner.timing]
stretch = "{stretch}"
"#
        );
        Scenario::from_str_as(&text, Format::Toml, "near-far").unwrap()
    }

    #[test]
    fn a_short_path_is_stretched_by_convex_programs_or_loitered() {
        for (method, want) in [("convex", "convex"), ("loiter", "loiter")] {
            let s = near_and_far(method);
            let p = plan(&s, Method::Voronoi);
            assert!(p.ok(), "{method}: {}", p.status());
            check_teams(&s, &p);
            let t = &p.teams[0];
            let u1 = t
                .members
                .iter()
                .find(|m| m.vehicle == coplan::scenario::VehicleIx(0))
                .unwrap();
            assert_eq!(u1.stretch.as_str(), want);
            // L* = v·(TOT − departure) with v just above v_min: within 0.1 %.
            let l_star = 50.0 * (1.0 + 1e-3) * t.tot_s.unwrap();
            assert!(
                (u1.length_to_entry_m - l_star).abs() <= 1e-3 * l_star,
                "{method}: {} vs L* {l_star}",
                u1.length_to_entry_m
            );
            if let StretchUsed::Convex { solves } = u1.stretch {
                assert!(solves >= 1);
            }
        }
    }

    #[test]
    fn windows_that_cannot_meet_are_a_status_not_an_error() {
        let s = near_and_far("none");
        // With stretching off the assignment itself sees the windows do not meet.
        let p = plan(&s, Method::Voronoi);
        assert!(!p.ok());
        assert_eq!(
            p.stages.last().unwrap().name,
            coplan::plan::StageName::Assign
        );
        // Without the assignment's timing rows, the timing stage reports it.
        let mut opts = s.planner().assign.clone();
        opts.timing = false;
        let p = coplan::plan::plan_with(&s, Method::Voronoi, &opts);
        let timing = p.stages.last().unwrap();
        assert_eq!(timing.name, coplan::plan::StageName::Timing);
        assert!(!timing.ok());
        assert_eq!(p.teams[0].status, TeamStatus::NoCommonTime);
        assert!(p.teams[0].members.is_empty());
    }
}
