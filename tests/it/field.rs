//! The diffusion field against independent checks: the maximum principle, the discrete
//! equation, the explicit scheme run to convergence, second-order convergence on a closed-form
//! annulus, and every candidate verified with exact geometry.

use crate::support::{all_problems, problem};
use coplan::Scenario;
use coplan::candidates::Source;
use coplan::field::{
    self, Explicit, Grid, PairStatus, TraceEnd, TraceParams, Tracer, relative_residual,
    solve_steady,
};
use coplan::geom::{KeepOut, Point};
use coplan::scenario::Format;

#[test]
fn steady_field_obeys_the_maximum_principle_and_the_discrete_equation() {
    let s = Scenario::paper().unwrap();
    let opts = &s.planner().field;
    let grid = field::goal_grid(&s, &s.targets()[0]);
    let (f, stats) = field::steady_field(&grid, opts);
    assert!(
        relative_residual(&grid, &f.u, opts.gamma(grid.cell_m)) <= 1e-8,
        "{stats:?}"
    );
    let goal = opts.goal_value;
    assert!(
        f.u.iter().all(|&u| (0.0..=goal).contains(&u)),
        "values outside [0, {goal}]"
    );
    // No interior maximum: every free cell is at most its largest neighbour.
    let nx = grid.nx;
    for j in 1..grid.ny - 1 {
        for i in 1..nx - 1 {
            let k = j * nx + i;
            if !grid.fixed[k] {
                let top = [k - 1, k + 1, k - nx, k + nx]
                    .iter()
                    .map(|&m| f.u[m])
                    .fold(f64::MIN, f64::max);
                assert!(
                    f.u[k] <= top * (1.0 + 1e-12),
                    "interior maximum at ({i}, {j})"
                );
            }
        }
    }
}

/// A small grid with one absorbing disc and a goal cell.
fn small_grid(n: usize) -> Grid {
    let mut g = Grid::with_border(n, n, 1.0, Point::new(0.0, 0.0));
    let c = Point::new(n as f64 * 0.45, n as f64 * 0.5);
    for j in 0..n {
        for i in 0..n {
            if g.center(i, j).distance(c) < n as f64 * 0.15 {
                g.set(i, j, 0.0);
            }
        }
    }
    g.set(n * 3 / 4, n / 2, 1000.0);
    g
}

#[test]
fn explicit_scheme_run_long_converges_to_the_steady_field() {
    for gamma in [0.0, 0.3] {
        let g = small_grid(24);
        let (steady, _) = solve_steady(&g, gamma, 1e-12, 500);
        let mut scheme = Explicit::new(&g, gamma, 1.0, &vec![0.0; g.len()]);
        scheme.run(20_000);
        let worst = steady
            .iter()
            .zip(scheme.field())
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-6, "γ = {gamma}: max difference {worst}");
    }
}

#[test]
fn explicit_step_fraction_below_one_converges_too_and_g_does_not_diverge() {
    // f = 0.5 and γ = 2 (g > 0, where the paper's step diverges): every step stays a convex
    // combination, and the run converges to the steady field of the same γ.
    let g = small_grid(16);
    let (steady, _) = solve_steady(&g, 2.0, 1e-12, 500);
    let mut scheme = Explicit::new(&g, 2.0, 0.5, &vec![0.0; g.len()]);
    for _ in 0..50 {
        scheme.run(100);
        assert!(scheme.field().iter().all(|u| (0.0..=1000.0).contains(u)));
    }
    let worst = steady
        .iter()
        .zip(scheme.field())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-6, "max difference {worst}");
}

#[test]
fn second_order_convergence_on_the_annulus() {
    // u = 1000·ln(r/r2)/ln(r1/r2) between r1 = 0.2 and r2 = 0.9, harmonic, Dirichlet data
    // taken from the closed form at the held cells.
    let (r1, r2) = (0.2f64, 0.9f64);
    let exact = |p: Point| 1000.0 * (p.norm() / r2).ln() / (r1 / r2).ln();
    let error = |n: usize| {
        let h = 2.0 / n as f64;
        let mut g = Grid::with_border(n, n, h, Point::new(-1.0, -1.0));
        for j in 0..n {
            for i in 0..n {
                let p = g.center(i, j);
                if p.norm() < r1 || p.norm() > r2 {
                    g.set(i, j, exact(p));
                }
            }
        }
        let (u, _) = solve_steady(&g, 0.0, 1e-13, 2000);
        (0..g.len())
            .filter(|&k| !g.fixed[k])
            .map(|k| (u[k] - exact(g.center(k % n, k / n))).abs())
            .fold(0.0, f64::max)
    };
    let (e1, e2, e3) = (error(40), error(80), error(160));
    let (p1, p2) = ((e1 / e2).log2(), (e2 / e3).log2());
    assert!(
        (1.7..2.4).contains(&p1) && (1.7..2.4).contains(&p2),
        "orders {p1:.2}, {p2:.2} (errors {e1:.3e} {e2:.3e} {e3:.3e})"
    );
}

#[test]
fn every_candidate_reaches_its_goal_and_never_enters_a_keep_out() {
    for path in all_problems() {
        let s = Scenario::load(&path).unwrap();
        let keep_out = s.known_keep_out();
        let result = field::generate(&s);
        assert_eq!(result.pairs.len(), s.vehicles().len() * s.targets().len());
        for pair in &result.pairs {
            let v = s.vehicles().iter().find(|v| v.id == pair.vehicle).unwrap();
            let t = s.targets().iter().find(|t| t.id == pair.target).unwrap();
            let walled = path.ends_with("walled.toml");
            assert_eq!(
                pair.status == PairStatus::NoPath,
                walled,
                "{}: {} → {}",
                path.display(),
                v.id,
                t.id
            );
            for c in &pair.candidates {
                let pts = &c.path.points;
                assert_eq!(pts[0], v.start_m);
                assert_eq!(*pts.last().unwrap(), t.position_m);
                for circle in keep_out.circles() {
                    assert!(
                        c.path.clearance(circle) >= 0.0,
                        "{} {}: enters a critical area",
                        path.display(),
                        c.source
                    );
                }
                for o in keep_out.polygons() {
                    assert!(
                        !c.path.hits_polygon(o),
                        "{} {}: enters an obstacle",
                        path.display(),
                        c.source
                    );
                }
            }
        }
    }
}

#[test]
fn snapshots_give_paths_different_from_the_steady_one() {
    let s = Scenario::paper().unwrap();
    let result = field::generate(&s);
    let with_snapshot = result.pairs.iter().filter(|p| {
        p.candidates.iter().any(|c| c.source == Source::FieldSteady)
            && p.candidates
                .iter()
                .any(|c| matches!(c.source, Source::FieldSnapshot(_)))
    });
    // Candidates are already de-duplicated, so a snapshot candidate beside the steady one is
    // a different path.
    assert!(
        with_snapshot.count() >= 1,
        "no vehicle has a distinct snapshot path"
    );
}

#[test]
fn a_far_start_with_decay_still_gets_a_path() {
    // 50 km field, 250 m cells, start 30 km from the goal, γ = g·h²/a = 0.5: u(start) ≈ 1e-30.
    let text = r#"
name = "far"
[area]
min_m = [0.0, 0.0]
max_m = [50000.0, 50000.0]
[[vehicle]]
id = "U1"
start_m = [10000.0, 25000.0]
speed_mps = { min = 50.0, max = 80.0 }
min_turn_radius_m = 400.0
sensor_range_m = 1500.0
[[target]]
id = "T1"
position_m = [40000.0, 25000.0]
detection_radius_m = 2000.0
[[threat]]
id = "R1"
center_m = [25000.0, 26000.0]
critical_radius_m = 2000.0
danger_radius_m = 3000.0
[planner]
grid_cell_m = 250.0
[planner.field]
decay_per_s = 8e-6
"#;
    let s = Scenario::from_str_as(text, Format::Toml, "far").unwrap();
    let grid = field::goal_grid(&s, &s.targets()[0]);
    let (f, _) = field::steady_field(&grid, &s.planner().field);
    let (i, j) = grid.cell_of(s.vehicles()[0].start_m).unwrap();
    let u_start = f.u[grid.index(i, j)];
    assert!(u_start > 0.0 && u_start < 1e-20, "u(start) = {u_start:e}");
    let keep_out = s.known_keep_out();
    let tracer = Tracer::new(&grid, &f.u, &keep_out, &[]);
    let params = TraceParams {
        step_m: 125.0,
        repulsion_gain: 0.0,
        arrive_m: 250.0,
    };
    let start = s.vehicles()[0].start_m;
    match tracer.trace(start, start, s.targets()[0].position_m, &params) {
        TraceEnd::Reached(p) => assert!(keep_out.path_is_clear(&p)),
        other => panic!("no path: {other:?}"),
    }
}

#[test]
fn walled_target_is_a_status_not_an_error() {
    let s = Scenario::load(&problem("walled.toml")).unwrap();
    let r = field::generate(&s);
    assert!(
        r.pairs
            .iter()
            .all(|p| p.status == PairStatus::NoPath && p.candidates.is_empty())
    );
}

#[test]
fn simplified_streamlines_stay_within_tolerance_and_clear() {
    let s = Scenario::paper().unwrap();
    let grid = field::goal_grid(&s, &s.targets()[0]);
    let (f, _) = field::steady_field(&grid, &s.planner().field);
    let keep_out: KeepOut = s.known_keep_out();
    let tracer = Tracer::new(&grid, &f.u, &keep_out, &[]);
    let params = TraceParams {
        step_m: 50.0,
        repulsion_gain: 0.0,
        arrive_m: 100.0,
    };
    let v = &s.vehicles()[0];
    let TraceEnd::Reached(raw) =
        tracer.trace(v.start_m, v.start_m, s.targets()[0].position_m, &params)
    else {
        panic!()
    };
    let tol = 10.0;
    let simple = field::simplify(&raw, tol, &keep_out);
    assert!(simple.points.len() < raw.points.len() / 4);
    for p in &raw.points {
        let d = simple
            .segments()
            .map(|(a, b)| coplan::geom::point_segment_distance(*p, a, b))
            .fold(f64::INFINITY, f64::min);
        assert!(d <= tol + 1e-9);
    }
    assert!(keep_out.path_is_clear(&simple));
}

#[test]
fn candidates_are_deterministic_across_runs_and_threads() {
    let s = Scenario::load(&problem("two_targets.toml")).unwrap();
    let (a, b) = (field::generate(&s), field::generate(&s));
    let key = |r: &field::FieldCandidates| {
        r.pairs
            .iter()
            .flat_map(|p| {
                p.candidates
                    .iter()
                    .map(|c| (c.source, c.path.clone(), c.cost.to_bits()))
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(key(&a), key(&b));
}

#[test]
fn a_sink_field_from_its_targets_solver_and_steady_field_equals_a_fresh_solve() {
    // The sink grid holds one cell more than the target's; solved by the target's hierarchy
    // from the steady field, every cell's equation of the sink grid must hold to the
    // tolerance (checked by the independent residual), the field must match a fresh solve
    // of the sink grid, and it must take no more iterations. A grid that frees a held cell is refused. Both solves run at a
    // backward error of 1e-11, so that agreeing to 1e-6 relative is a test of the warm start
    // and not of the conditioning (at the default 1e-8 the two differ by up to 2.3e-6).
    use coplan::field::{SteadySolver, componentwise_residual, sink_grid, steady_field_with};
    let (mut warm_total, mut fresh_total) = (0, 0);
    for name in ["paper.toml", "two_targets.toml", "corridor.toml"] {
        let s = Scenario::load(&problem(name)).unwrap();
        let mut opts = s.planner().field.clone();
        opts.tolerance = 1e-11;
        let opts = &opts;
        let grid = field::goal_grid(&s, &s.targets()[0]);
        let gamma = opts.gamma(grid.cell_m);
        let solver = SteadySolver::new(&grid, gamma);
        let (steady, _) = steady_field_with(&solver, &grid, None, opts).unwrap();
        for v in s.vehicles() {
            let Some(sink) = sink_grid(&grid, &steady.u, v.start_m, opts) else {
                continue;
            };
            let (warm, warm_stats) =
                steady_field_with(&solver, &sink, Some(&steady.u), opts).unwrap();
            let (fresh, fresh_stats) = field::steady_field(&sink, opts);
            let what = format!("{name} {}", v.id);
            let backward = componentwise_residual(&sink, &warm.u, gamma);
            assert!(backward <= opts.tolerance, "{what}: {backward:e}");
            let nx = sink.nx;
            for (k, (a, b)) in warm.u.iter().zip(&fresh.u).enumerate() {
                // The cell's own magnitude, or its neighbours' where the field crosses zero
                // between the goal and the (negative) sink.
                let nbrs = [k.wrapping_sub(1), k + 1, k.wrapping_sub(nx), k + nx];
                let scale = nbrs
                    .iter()
                    .filter_map(|&m| fresh.u.get(m))
                    .fold(a.abs().max(b.abs()), |s, v| s.max(v.abs()));
                assert!(
                    (a - b).abs() <= 1e-6 * scale,
                    "{what}: cell {k}: {a:e} vs {b:e}"
                );
            }
            assert!(
                warm_stats.iterations <= fresh_stats.iterations + 2,
                "{what}: {warm_stats:?} vs {fresh_stats:?}"
            );
            (warm_total, fresh_total) = (
                warm_total + warm_stats.iterations,
                fresh_total + fresh_stats.iterations,
            );
            // The sink grid's solver cannot solve the target's grid (it holds the sink).
            assert!(
                SteadySolver::new(&sink, gamma)
                    .solve(&grid, None, 1e-8, 100)
                    .is_none()
            );
        }
    }
    // With the V-cycle the warm start saved a third of the iterations (25 against 38 per
    // paper sink field); the W-cycle converges so fast that the global change a sink makes
    // costs as much as a fresh solve (191 against 189 here): what is shared is the hierarchy.
    assert!(
        warm_total <= fresh_total + fresh_total / 20,
        "{warm_total} iterations against {fresh_total} fresh"
    );
}

#[test]
fn eq8_bound_is_the_first_step_at_which_the_unsteady_field_reaches_the_start() {
    // Independent oracle: the explicit scheme itself. After L − 1 steps from u = 0 the
    // field is exactly 0 at the start, after L steps positive (grids small enough that
    // 4^−L stays in range), for every start of every shipped problem but the built-in
    // paper one (the same as paper.toml) and the walled target.
    let mut checked = 0;
    for name in [
        "open.toml",
        "obstacle.toml",
        "corridor.toml",
        "two_targets.toml",
    ] {
        let mut file = Scenario::load(&problem(name)).unwrap().file().clone();
        file.planner.grid_cell_m = 250.0;
        let s = Scenario::new(file, name).unwrap();
        let opts = &s.planner().field;
        for target in s.targets() {
            let grid = field::goal_grid(&s, target);
            for v in s.vehicles() {
                let l = field::snapshot_bound(&grid, &[v.start_m]).unwrap();
                let (i, j) = grid.cell_of(v.start_m).unwrap();
                let k = grid.index(i, j);
                let zeros = vec![0.0; grid.len()];
                let gamma = opts.gamma(grid.cell_m);
                let mut scheme = Explicit::new(&grid, gamma, opts.time_step_fraction, &zeros);
                scheme.run(l as usize - 1);
                assert_eq!(scheme.field()[k], 0.0, "{name} {} L = {l}", v.id);
                scheme.run(1);
                assert!(scheme.field()[k] > 0.0, "{name} {} L = {l}", v.id);
                checked += 1;
            }
            // The bound of several starts is the farthest one's.
            let all: Vec<Point> = s.vehicles().iter().map(|v| v.start_m).collect();
            let each = all
                .iter()
                .map(|&p| field::snapshot_bound(&grid, &[p]).unwrap());
            assert_eq!(field::snapshot_bound(&grid, &all), each.max());
        }
    }
    assert!(checked >= 10);
    // Steps below the bound are raised to it and merged; past the run limit they stay.
    let (steps, notes) = field::raise_snapshot_steps(&[10, 300, 500], Some(300), 1000, "T1");
    assert_eq!(steps, vec![300, 500]);
    assert_eq!(notes.len(), 1);
    assert!(notes[0].contains("10 raised to 300") && notes[0].contains("T1"));
    let (steps, notes) = field::raise_snapshot_steps(&[10], Some(300), 200, "T1");
    assert_eq!((steps, notes.len()), (vec![10], 1));
    assert_eq!(
        field::raise_snapshot_steps(&[10], None, 200, "T1").1.len(),
        0
    );
}

#[test]
fn a_raised_snapshot_step_is_run_and_noted_in_the_field_stage() {
    use coplan::plan::plan;
    use coplan::scenario::Method;
    let mut file = Scenario::load(&problem("open.toml"))
        .unwrap()
        .file()
        .clone();
    file.planner.field.snapshot_steps = vec![5];
    let s = Scenario::new(file, "early snapshot").unwrap();
    let grid = field::goal_grid(&s, &s.targets()[0]);
    let starts: Vec<Point> = s.vehicles().iter().map(|v| v.start_m).collect();
    let l = field::snapshot_bound(&grid, &starts).unwrap();
    assert!(l > 5);
    let f = field::generate(&s);
    assert_eq!(f.snapshot_steps, vec![vec![l]]);
    let raised = coplan::candidates::Source::FieldSnapshot(l);
    assert!(
        f.pairs
            .iter()
            .any(|p| p.candidates.iter().any(|c| c.source == raised))
    );
    let p = plan(&s, Method::Field);
    let note = format!("snapshot step 5 raised to {l}");
    assert!(
        p.stages[0].notes.iter().any(|n| n.contains(&note)),
        "{:?}",
        p.stages
    );
    let json = coplan::report::plan_json(&s, &p);
    assert!(json.contains(&note));
    // No note when nothing is raised.
    let p = plan(
        &Scenario::load(&problem("open.toml")).unwrap(),
        Method::Field,
    );
    assert!(p.stages.iter().all(|st| st.notes.is_empty()));
    let json: serde_json::Value = serde_json::from_str(&coplan::report::plan_json(&s, &p)).unwrap();
    let stages = json["stages"].as_array().unwrap();
    assert!(
        stages.iter().all(|st| st.get("notes").is_none()),
        "{stages:?}"
    );
}

#[test]
fn the_repulsive_term_gives_a_distinct_less_exposed_candidate_on_the_fig6_scenario() {
    // Paper Fig. 6: the steady streamline runs inside a danger area; the repulsion candidate
    // must survive the near-duplicate filter, keep farther from the radar and collect less
    // exposure. With the gain at 0 it must not exist (Eq. 7 is what makes it).
    let s = Scenario::load(&problem("repulsion.toml")).unwrap();
    let radar = s.known_threats().next().unwrap().center_m;
    let closest = |c: &coplan::candidates::Candidate| {
        let pts = &c.path.points;
        pts.windows(2)
            .map(|w| coplan::geom::point_segment_distance(radar, w[0], w[1]))
            .fold(f64::INFINITY, f64::min)
    };
    let pair = &field::generate(&s).pairs[0];
    let of = |source: Source| pair.candidates.iter().find(|c| c.source == source);
    let steady = of(Source::FieldSteady).expect("a steady candidate");
    let repulse = of(Source::FieldRepulse).expect("a distinct repulsion candidate");
    assert!(
        repulse.exposure < 0.8 * steady.exposure,
        "exposure {} against {}",
        repulse.exposure,
        steady.exposure
    );
    assert!(closest(repulse) > closest(steady) + 300.0);
    assert!(closest(steady) < s.known_threats().next().unwrap().danger_radius_m);
    let mut off = s.file().clone();
    off.planner.field.repulsion_gain = 0.0;
    let off = Scenario::new(off, "no repulsion").unwrap();
    let pair = &field::generate(&off).pairs[0];
    assert!(
        pair.candidates
            .iter()
            .all(|c| c.source != Source::FieldRepulse)
    );
}

#[test]
fn green_function_sink_fields_hold_every_equation_and_agree_with_the_warm_start() {
    // The superposition route (one Green's function per goal and per start on the shared
    // base operator, then a check by the target's solver) against the warm start, pair by
    // pair: both must hold every equation of the pair's own sink grid to the tolerance
    // (independent residual) and agree cell by cell. Also with a goal cell held by a
    // critical area's margin, which the base operator holds already (then G_ts = G_s). Tolerance 1e-11, as in
    // the test above, so that agreement tests the formulation, not the conditioning.
    use coplan::field::{
        SinkRoute, SinkSolver, SteadySolver, TargetField, componentwise_residual, steady_field_with,
    };
    use coplan::scenario::{Threat, ThreatId};
    let two = Scenario::load(&problem("two_targets.toml")).unwrap();
    let mut defended = two.file().clone();
    // 50 m outside the critical circle, so inside the √2·h margin the grid holds.
    defended.threats.push(Threat {
        id: ThreatId("beside-T2".into()),
        center_m: defended.targets[1].position_m - Point::new(350.0, 0.0),
        critical_radius_m: 300.0,
        danger_radius_m: 600.0,
        power: 1.0,
        known: true,
        appears_s: 0.0,
    });
    let defended = Scenario::new(defended, "defended").unwrap();
    for (s, held_goals) in [(two, 0), (defended, 1)] {
        let mut opts = s.planner().field.clone();
        opts.tolerance = 1e-11;
        let grids: Vec<_> = s
            .targets()
            .iter()
            .map(|t| field::goal_grid(&s, t))
            .collect();
        let gamma = opts.gamma(grids[0].cell_m);
        let solved: Vec<_> = grids
            .iter()
            .map(|g| {
                let solver = SteadySolver::new(g, gamma);
                let (steady, _) = steady_field_with(&solver, g, None, &opts).unwrap();
                (solver, steady)
            })
            .collect();
        let targets: Vec<TargetField> = solved
            .iter()
            .map(|(solver, steady)| TargetField { solver, steady })
            .collect();
        let grid_refs: Vec<_> = grids.iter().collect();
        let goals: Vec<Point> = s.targets().iter().map(|t| t.position_m).collect();
        let green = SinkSolver::new(SinkRoute::Green, &grid_refs, &goals, &opts);
        let warm = SinkSolver::new(SinkRoute::WarmStart, &grid_refs, &goals, &opts);
        assert_eq!(green.route(), SinkRoute::Green);
        let held = goals.iter().zip(&grids).filter(|(g, grid)| {
            let (i, j) = grid.cell_of(**g).unwrap();
            s.known_keep_out().circles().iter().any(|c| {
                c.center.distance(grid.center(i, j)) < c.radius + 2f64.sqrt() * grid.cell_m
            })
        });
        assert_eq!(held.count(), held_goals, "{}", s.name());
        // One Green's function per goal that the base leaves free.
        assert_eq!(green.cost.solves, goals.len() - held_goals, "{}", s.name());
        let mut pairs = 0;
        for v in s.vehicles() {
            let (a, cost) = green.fields(&targets, v.start_m, &opts);
            let (b, warm_cost) = warm.fields(&targets, v.start_m, &opts);
            // The start's Green's function and one check per target, against one solve each.
            assert_eq!(cost.solves, 1 + s.targets().len(), "{} {}", s.name(), v.id);
            assert_eq!(warm_cost.solves, s.targets().len());
            // The superposition is already accurate: its checks correct little.
            assert!(
                cost.check_iterations <= 2 * s.targets().len(),
                "{} {}: {cost:?}",
                s.name(),
                v.id
            );
            for (t, (a, b)) in a.iter().zip(&b).enumerate() {
                let (Some(a), Some(b)) = (a, b) else {
                    assert!(a.is_none() && b.is_none());
                    continue;
                };
                let what = format!("{} {} T{}", s.name(), v.id, t + 1);
                for f in [a, b] {
                    let backward = componentwise_residual(&f.grid, &f.u, gamma);
                    assert!(backward <= opts.tolerance, "{what}: {backward:e}");
                }
                let nx = a.grid.nx;
                for (k, (x, y)) in a.u.iter().zip(&b.u).enumerate() {
                    let nbrs = [k.wrapping_sub(1), k + 1, k.wrapping_sub(nx), k + nx];
                    let scale = nbrs
                        .iter()
                        .filter_map(|&m| b.u.get(m))
                        .fold(x.abs().max(y.abs()), |s, v| s.max(v.abs()));
                    assert!(
                        (x - y).abs() <= 1e-6 * scale,
                        "{what}: cell {k}: {x:e} vs {y:e}"
                    );
                }
                pairs += 1;
            }
        }
        assert!(pairs >= 8, "{}: {pairs} pairs", s.name());
    }
    assert_eq!(SinkRoute::for_pairs(1, 1000), SinkRoute::WarmStart);
    assert_eq!(SinkRoute::for_pairs(2, 6), SinkRoute::WarmStart);
    assert_eq!(SinkRoute::for_pairs(6, 24), SinkRoute::Green);
}

/// The paper scenario on a `side_km` square (vehicles and targets scaled with it) with `n`
/// random critical discs of radius 600–2000 m that keep clear of every start and target
/// (a deterministic generator, so the layout is the same on every machine).
fn random_discs(side_km: f64, n: usize, seed: u64, cell_m: f64) -> Scenario {
    use coplan::scenario::{Threat, ThreatId};
    let mut f = Scenario::paper().unwrap().file().clone();
    let k = side_km / 25.0;
    let scale = |p: Point| Point::new(p.x * k, p.y * k);
    (f.area.min_m, f.area.max_m) = (scale(f.area.min_m), scale(f.area.max_m));
    f.vehicles
        .iter_mut()
        .for_each(|v| v.start_m = scale(v.start_m));
    f.targets
        .iter_mut()
        .for_each(|t| t.position_m = scale(t.position_m));
    f.planner.grid_cell_m = cell_m;
    let mut next = crate::support::xorshift(seed);
    let mut uniform = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
    let (lo, hi) = (f.area.min_m, f.area.max_m);
    f.threats.clear();
    while f.threats.len() < n {
        let c = Point::new(
            lo.x + uniform() * (hi.x - lo.x),
            lo.y + uniform() * (hi.y - lo.y),
        );
        let r = 600.0 + uniform() * 1400.0;
        let clear = f
            .vehicles
            .iter()
            .all(|v| v.start_m.distance(c) > 2.0 * r + 500.0)
            && f.targets
                .iter()
                .all(|t| t.position_m.distance(c) > 2.0 * r + t.detection_radius_m + 500.0);
        if clear {
            f.threats.push(Threat {
                id: ThreatId(format!("R{}", f.threats.len())),
                center_m: c,
                critical_radius_m: r,
                danger_radius_m: 2.0 * r,
                power: 1.0,
                known: true,
                appears_s: 0.0,
            });
        }
    }
    Scenario::new(f, "random discs").unwrap()
}

#[test]
fn steady_solves_take_a_grid_independent_number_of_iterations_on_every_layout() {
    // The W-cycle's promise: CG iterations to the componentwise tolerance do not grow with
    // the grid, on open, cluttered, walled-in and large layouts. Before it, one V-cycle per
    // iteration took 39 (250²) to 54 (2000²) on the paper scenario; walled-in targets and a
    // 60 km layout with 100 threats ran all 16 correction rounds without reaching the
    // tolerance (rounding noise in cells the goal cannot reach; the far field ignored once
    // the near field sat at its rounding floor).
    let mut layouts: Vec<(String, Scenario, f64)> = Vec::new();
    for name in [
        "paper.toml",
        "walled.toml",
        "two_targets.toml",
        "corridor.toml",
    ] {
        let s = Scenario::load(&problem(name)).unwrap();
        let cell = s.planner().grid_cell_m;
        layouts.push((name.into(), s, cell));
    }
    for seed in 0..4 {
        let s = coplan::generator::generate(coplan::generator::Family::Cluttered, seed);
        let cell = s.planner().grid_cell_m;
        layouts.push((format!("cluttered {seed}"), s, cell));
    }
    layouts.push((
        "60 km, 100 discs".into(),
        random_discs(60.0, 100, 7, 200.0),
        200.0,
    ));
    for (name, s, cell) in layouts {
        let mut factors = Vec::new();
        for refine in [1.0, 2.0] {
            let mut f = s.file().clone();
            f.planner.grid_cell_m = cell / refine;
            let s = Scenario::new(f, "refined").unwrap();
            let opts = &s.planner().field;
            let grid = field::goal_grid(&s, &s.targets()[0]);
            let (field, stats) = field::steady_field(&grid, opts);
            let what = format!("{name} at {} m: {stats:?}", cell / refine);
            let backward = field::componentwise_residual(&grid, &field.u, opts.gamma(grid.cell_m));
            assert!(
                backward <= opts.tolerance,
                "{what}: backward error {backward:e}"
            );
            assert!(stats.rounds <= 3 && stats.iterations <= 20, "{what}");
            assert!(stats.convergence_factor <= 0.15, "{what}");
            factors.push(stats.convergence_factor);
        }
        assert!(
            factors[1] <= factors[0] + 0.03,
            "{name}: convergence factors {factors:?} at h and h/2"
        );
    }
}

#[test]
fn cells_the_goal_cannot_reach_are_exactly_zero() {
    // walled.toml rings its target with critical areas: outside the ring the field is 0, and
    // the solver holds those cells there instead of filling them with rounding noise.
    let s = Scenario::load(&problem("walled.toml")).unwrap();
    let opts = &s.planner().field;
    let grid = field::goal_grid(&s, &s.targets()[0]);
    let (f, stats) = field::steady_field(&grid, opts);
    assert!(stats.componentwise_residual <= opts.tolerance, "{stats:?}");
    let (i, j) = grid.cell_of(s.vehicles()[0].start_m).unwrap();
    assert_eq!(f.u[grid.index(i, j)], 0.0, "the start is outside the ring");
    let positive = f.u.iter().filter(|&&u| u > 0.0).count();
    let free = grid.fixed.iter().filter(|&&h| !h).count();
    assert!(
        positive < free / 2,
        "{positive} of {free} free cells positive"
    );
}

#[test]
fn candidates_at_the_default_tolerance_match_a_far_tighter_solve() {
    // The accuracy the streamlines need, measured on the shipped problems and generated
    // scenarios: at the default componentwise tolerance (1e-8) every candidate lies within
    // 0.01 m of the candidate traced on a 1e-13 solve; at 1e-6 they move by up to 9.6 m, at
    // 1e-4 by up to 61 m, at 1e-3 candidates appear and vanish. Asserted here with margin:
    // the same candidates, every vertex of each within 0.5 m of the other's path.
    for name in ["paper.toml", "obstacle.toml", "two_targets.toml"] {
        let s = Scenario::load(&problem(name)).unwrap();
        let mut tight = s.file().clone();
        tight.planner.field.tolerance = 1e-13;
        let tight = Scenario::new(tight, "tight").unwrap();
        let key =
            |c: &coplan::candidates::Candidate| format!("{}/{}/{}", c.vehicle, c.target, c.source);
        let collect = |s: &Scenario| {
            field::generate(s)
                .pairs
                .into_iter()
                .flat_map(|p| p.candidates)
                .map(|c| (key(&c), c.path))
                .collect::<std::collections::BTreeMap<_, _>>()
        };
        let (default, reference) = (collect(&s), collect(&tight));
        assert_eq!(
            default.keys().collect::<Vec<_>>(),
            reference.keys().collect::<Vec<_>>(),
            "{name}"
        );
        for (k, path) in &default {
            let other = &reference[k];
            for (a, b) in [(path, other), (other, path)] {
                for p in &a.points {
                    let d = b
                        .segments()
                        .map(|(s, e)| coplan::geom::point_segment_distance(*p, s, e))
                        .fold(f64::INFINITY, f64::min);
                    assert!(d <= 0.5, "{name} {k}: a vertex {d:.3} m off");
                }
            }
        }
    }
}

#[test]
fn explicit_steps_fused_in_one_pass_equal_single_steps_bit_for_bit() {
    // run() fuses up to 8 steps into one pass over the rows; step() takes one. Same
    // arithmetic, so the same bits, with held cells (discs, the goal, a negative sink): fewer
    // steps than a pass holds, one even pass, and several passes with an odd rest.
    let s = Scenario::paper().unwrap();
    let opts = &s.planner().field;
    let grid = field::goal_grid(&s, &s.targets()[0]);
    let (steady, _) = field::steady_field(&grid, opts);
    let sink = field::sink_grid(&grid, &steady.u, s.vehicles()[0].start_m, opts).unwrap();
    let start: Vec<f64> = (0..sink.len()).map(|k| (k % 7) as f64).collect();
    let bits = |e: &Explicit| e.field().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    for n in [7, 8, 19] {
        let mut fused = Explicit::new(&sink, 0.01, 0.9, &start);
        let mut single = fused.clone();
        fused.run(n);
        (0..n).for_each(|_| single.step());
        assert_eq!(fused.steps(), n);
        assert!(
            bits(&fused) == bits(&single),
            "{n} fused steps differ from single steps"
        );
        assert!(fused.field().iter().any(|&v| v < 0.0), "the sink is held");
    }
}

#[test]
fn the_steady_solve_matches_a_dense_direct_solve_on_grids_of_every_shape() {
    // The cycle stores each level in skewed red-black order, rows padded to even widths:
    // odd and even sides, thin strips and grids too small for a coarse level all exercise
    // other index arithmetic. Each is checked against nalgebra's LU of the same equations
    // assembled here from the grid alone, and by the independent backward error.
    use nalgebra::{DMatrix, DVector};
    let shapes = [
        (5, 5),
        (6, 7),
        (7, 12),
        (12, 7),
        (13, 13),
        (16, 9),
        (25, 22),
        (9, 40),
    ];
    let mut next = crate::support::xorshift(14);
    for (nx, ny) in shapes {
        let mut g = Grid::with_border(nx, ny, 1.0, Point::new(0.0, 0.0));
        let mut pick = |n: usize| 1 + (next() % (n as u64 - 2)) as usize;
        for _ in 0..(nx * ny) / 12 {
            let (i, j) = (pick(nx), pick(ny));
            g.set(i, j, 0.0);
        }
        let (gi, gj) = (pick(nx), pick(ny));
        g.set(gi, gj, 1000.0);
        let gamma = 0.01;
        let (u, stats) = solve_steady(&g, gamma, 1e-8, 400);
        let what = format!("{nx} × {ny}: {stats:?}");
        assert!(
            field::componentwise_residual(&g, &u, gamma) <= 1e-8,
            "{what}"
        );
        assert!(stats.iterations <= 25, "{what}");
        // The same equations, dense: (4 + γ)·u_k − Σ free u_m = Σ held u_m.
        let free: Vec<usize> = (0..g.len()).filter(|&k| !g.fixed[k]).collect();
        let index = |k: usize| free.binary_search(&k).ok();
        let (mut a, mut b) = (
            DMatrix::zeros(free.len(), free.len()),
            DVector::zeros(free.len()),
        );
        for (row, &k) in free.iter().enumerate() {
            a[(row, row)] = 4.0 + gamma;
            for m in g.neighbours(k) {
                match index(m) {
                    Some(col) => a[(row, col)] = -1.0,
                    None => b[row] += g.value(m),
                }
            }
        }
        let exact = a.lu().solve(&b).expect("the operator is SPD");
        let top = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (row, &k) in free.iter().enumerate() {
            assert!(
                (u[k] - exact[row]).abs() <= 1e-7 * top,
                "{what}: cell {k}: {} against {}",
                u[k],
                exact[row]
            );
        }
    }
}

#[test]
fn a_solve_with_a_helper_thread_gives_the_same_bits_as_one_alone() {
    // The helper takes half the rows of every large level's sweeps, residuals and transfers
    // and half of CG's passes; each cell's arithmetic and every sum's order are those of a
    // solve alone, so the field must be the same bit for bit: a steady solve, a warm-started
    // sink solve and a Green's function, on odd and even sides, open and cluttered layouts.
    use coplan::field::{HELPER_MIN_CELLS, SteadySolver, sink_grid};
    let layouts = [
        ("paper at 50 m", {
            let mut f = Scenario::paper().unwrap().file().clone();
            f.planner.grid_cell_m = 50.0;
            Scenario::new(f, "paper 50 m").unwrap()
        }),
        (
            "random discs, 401 cells a side",
            random_discs(20.05, 30, 7, 50.0),
        ),
    ];
    for (what, s) in layouts {
        let opts = &s.planner().field;
        let grid = field::goal_grid(&s, &s.targets()[0]);
        assert!(grid.len() >= HELPER_MIN_CELLS, "{what}: {}²", grid.nx);
        let gamma = opts.gamma(grid.cell_m);
        let alone = SteadySolver::new(&grid, gamma);
        let helped = SteadySolver::new(&grid, gamma).with_helper(true);
        // The helper serves one solve at a time: another test may have it, so try again.
        let with_helper = |solve: &dyn Fn(&SteadySolver) -> Vec<f64>| {
            for _ in 0..200 {
                let before = helped.helped();
                let u = solve(&helped);
                if helped.helped() > before {
                    return u;
                }
                std::thread::sleep(std::time::Duration::from_millis(20));
            }
            panic!("{what}: the helper thread was never free");
        };
        let same = |a: &[f64], b: &[f64], which: &str| {
            let differ = a
                .iter()
                .zip(b)
                .filter(|(x, y)| x.to_bits() != y.to_bits())
                .count();
            assert_eq!(differ, 0, "{what}, {which}: {differ} cells differ");
        };
        let steady = |s: &SteadySolver| s.solve(&grid, None, opts.tolerance, 200).unwrap().0;
        let u = steady(&alone);
        same(&u, &with_helper(&steady), "steady");
        let v = s.vehicles()[0].start_m;
        let sink = sink_grid(&grid, &u, v, opts).expect("a sink cell");
        let warm = |s: &SteadySolver| s.solve(&sink, Some(&u), opts.tolerance, 200).unwrap().0;
        same(&warm(&alone), &with_helper(&warm), "sink");
        let (i, j) = grid.cell_of(v).expect("the start is on the grid");
        let k = grid.index(i, j);
        let green = |s: &SteadySolver| s.solve_point(&grid, k, opts.tolerance, 200).unwrap().0;
        same(&green(&alone), &with_helper(&green), "green");
    }
}
