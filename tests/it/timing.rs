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
    use coplan::timing::{angle_on, redirect, spread_angles};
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
        let keep_out = KeepOut {
            circles: vec![Circle::new(Point::new(5000.0, 3000.0), 500.0)],
            polygons: vec![],
        };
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
}
