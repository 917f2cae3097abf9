//! The diffusion field on the paper scenario: explicit step throughput, steady solves at
//! 250², 1000² and 2000² (time per unknown), the explicit scheme run to the same residual
//! (the speed-up ratio), candidate generation, and peak memory.
//!
//! `cargo bench --bench field` prints the ratios besides criterion's own figures.

use coplan::Scenario;
use coplan::field::{
    self, Explicit, Grid, SteadySolver, componentwise_residual, relative_residual,
};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Instant;

/// The paper scenario with cells of `cell_m` metres (25 km / cell_m cells a side).
fn paper_with_cell(cell_m: f64) -> Scenario {
    let mut file = Scenario::paper().expect("built-in scenario").file().clone();
    file.planner.grid_cell_m = cell_m;
    Scenario::new(file, "bench").expect("valid")
}

fn paper_grid(cell_m: f64) -> (Scenario, Grid) {
    let s = paper_with_cell(cell_m);
    let g = field::goal_grid(&s, &s.targets()[0]);
    (s, g)
}

fn explicit_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("explicit_step");
    for (cell, steps) in [(100.0, 100), (25.0, 10)] {
        let (_, grid) = paper_grid(cell);
        let mut scheme = Explicit::new(&grid, 0.0, 1.0, &vec![0.0; grid.len()]);
        g.throughput(Throughput::Elements((steps * grid.len()) as u64));
        let name = format!("{}x{} x{steps} steps", grid.nx, grid.ny);
        g.bench_function(name, |b| b.iter(|| scheme.run(black_box(steps))));
    }
    g.finish();
}

fn steady(c: &mut Criterion) {
    let mut g = c.benchmark_group("steady_solve");
    g.sample_size(10);
    for cell in [100.0, 25.0, 12.5] {
        let (s, grid) = paper_grid(cell);
        let n = grid.nx;
        g.throughput(Throughput::Elements(grid.len() as u64));
        g.bench_with_input(
            BenchmarkId::from_parameter(format!("{n}x{n}")),
            &grid,
            |b, grid| b.iter(|| field::steady_field(grid, &s.planner().field)),
        );
        if grid.len() >= field::HELPER_MIN_CELLS {
            // The same solve (hierarchy build included) with a helper thread on the second
            // core: the same bits.
            let opts = &s.planner().field;
            let gamma = opts.gamma(grid.cell_m);
            let max_iter = 200;
            g.bench_with_input(
                BenchmarkId::from_parameter(format!("{n}x{n} with a helper thread")),
                &grid,
                |b, grid| {
                    b.iter(|| {
                        let solver = SteadySolver::new(grid, gamma).with_helper(true);
                        solver.solve(grid, None, opts.tolerance, max_iter)
                    })
                },
            );
        }
        let (f, stats) = field::steady_field(&grid, &s.planner().field);
        let check = relative_residual(&grid, &f.u, 0.0);
        println!(
            "steady {n}²: {stats:?}; independent relative residual {check:.2e}; peak RSS so far {:.0} MB",
            peak_rss_mb()
        );
    }
    g.finish();
}

/// The sink-at-start fields of one target (fleet-24x6's first target, its first eight
/// vehicles), each by the target's solver from its steady field, against the fresh steady
/// solve: what each additional vehicle costs.
fn sink_solves(c: &mut Criterion) {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/benches/scenarios/fleet-24x6.toml"
    );
    let s = Scenario::load(std::path::Path::new(path)).expect("bench scenario");
    let opts = &s.planner().field;
    let grid = field::goal_grid(&s, &s.targets()[0]);
    let solver = SteadySolver::new(&grid, opts.gamma(grid.cell_m));
    let (steady, _) = field::steady_field(&grid, opts);
    let sinks: Vec<Grid> = s
        .vehicles()
        .iter()
        .filter_map(|v| field::sink_grid(&grid, &steady.u, v.start_m, opts))
        .take(8)
        .collect();
    let (tol, max_iter) = (opts.tolerance, 400);
    let mut g = c.benchmark_group("sink_solves");
    g.sample_size(10);
    g.bench_function("fresh steady solve", |b| {
        b.iter(|| solver.solve(&grid, None, tol, max_iter))
    });
    g.throughput(Throughput::Elements(sinks.len() as u64));
    g.bench_function("8 sink fields", |b| {
        b.iter(|| {
            for sink in &sinks {
                black_box(solver.solve(sink, Some(&steady.u), tol, max_iter));
            }
        })
    });
    g.finish();
    green_sink_solves(c, &s);
}

/// Every sink-at-start field of fleet-24x6 (6 targets × 24 vehicles) by the Green's-function
/// route the planner takes there (`field::SinkRoute::for_pairs`): the goals' and starts'
/// Green's functions of the base operator (built inside the timed loop), each pair's
/// superposition and its check against the pair's own grid. Printed per pair against a fresh
/// steady solve of the first target, from the same run.
fn green_sink_solves(c: &mut Criterion, s: &Scenario) {
    let opts = &s.planner().field;
    let grids: Vec<Grid> = s.targets().iter().map(|t| field::goal_grid(s, t)).collect();
    let solvers: Vec<SteadySolver> = grids
        .iter()
        .map(|g| SteadySolver::new(g, opts.gamma(g.cell_m)))
        .collect();
    let steadies: Vec<field::Field> = grids
        .iter()
        .map(|g| field::steady_field(g, opts).0)
        .collect();
    let goals: Vec<coplan::geom::Point> = s.targets().iter().map(|t| t.position_m).collect();
    let grid_refs: Vec<&Grid> = grids.iter().collect();
    let targets: Vec<field::TargetField> = solvers
        .iter()
        .zip(&steadies)
        .map(|(solver, steady)| field::TargetField { solver, steady })
        .collect();
    let pairs = s.targets().len() * s.vehicles().len();
    let route = field::SinkRoute::for_pairs(s.targets().len(), s.vehicles().len());
    let all_sinks = || {
        let sinks = field::SinkSolver::new(route, &grid_refs, &goals, opts);
        let mut n = 0;
        for v in s.vehicles() {
            let (fields, _) = sinks.fields(&targets, v.start_m, opts);
            n += fields.iter().flatten().count();
        }
        n
    };
    let (tol, max_iter) = (opts.tolerance, 400);
    let time = |f: &dyn Fn()| {
        let t0 = Instant::now();
        f();
        t0.elapsed().as_secs_f64()
    };
    let fresh = (0..5)
        .map(|_| time(&|| drop(black_box(solvers[0].solve(&grids[0], None, tol, max_iter)))))
        .fold(f64::INFINITY, f64::min);
    let every = (0..3)
        .map(|_| {
            time(&|| {
                black_box(all_sinks());
            })
        })
        .fold(f64::INFINITY, f64::min);
    println!(
        "sink fields of fleet-24x6 by route {}: {} of {pairs} pairs in {:.1} ms, {:.2} ms a pair \
         against {:.2} ms for a fresh steady solve ({:.2} of a fresh solve each; best of 3 and 5)",
        route.label(),
        all_sinks(),
        every * 1e3,
        every * 1e3 / pairs as f64,
        fresh * 1e3,
        every / pairs as f64 / fresh
    );
    let mut g = c.benchmark_group("sink_solves");
    g.sample_size(10);
    g.throughput(Throughput::Elements(pairs as u64));
    g.bench_function(format!("all {pairs} sink fields, {}", route.label()), |b| {
        b.iter(|| black_box(all_sinks()))
    });
    g.finish();
}

fn candidates(c: &mut Criterion) {
    let mut s = paper_with_cell(100.0).file().clone();
    s.planner.field.snapshot_steps.clear();
    let s = Scenario::new(s, "bench").expect("valid");
    let mut g = c.benchmark_group("field_candidates");
    g.sample_size(10);
    g.bench_function("paper, all vehicles, snapshots aside", |b| {
        b.iter(|| field::generate(black_box(&s)))
    });
    g.finish();
    let full = paper_with_cell(100.0);
    g = c.benchmark_group("field_candidates_with_snapshots");
    g.sample_size(10);
    g.bench_function("paper, all vehicles, 2 snapshots", |b| {
        b.iter(|| field::generate(black_box(&full)))
    });
    g.finish();
}

/// Runs the explicit scheme (Jacobi at f = 1) toward the steady solver's accuracy and
/// compares times. Two yardsticks: the normwise residual ‖b − Au‖/‖b‖, dominated by the cells
/// near the goal, and the componentwise one the steady solver guarantees, which also asks for
/// accuracy where the field is 10⁻⁹ (the vehicle starts). The explicit run is capped.
fn speedup_ratio(_: &mut Criterion) {
    let (s, grid) = paper_grid(100.0);
    let tol = s.planner().field.tolerance;
    let t0 = Instant::now();
    let _ = field::steady_field(&grid, &s.planner().field);
    let steady_s = t0.elapsed().as_secs_f64();
    let mut scheme = Explicit::new(&grid, 0.0, 1.0, &vec![0.0; grid.len()]);
    let t1 = Instant::now();
    let (chunk, cap) = (10_000, 600_000);
    let mut normwise_at = None;
    while scheme.steps() < cap {
        scheme.run(chunk);
        if normwise_at.is_none() && relative_residual(&grid, scheme.field(), 0.0) <= tol {
            normwise_at = Some((scheme.steps(), t1.elapsed().as_secs_f64()));
        }
        if componentwise_residual(&grid, scheme.field(), 0.0) <= tol {
            break;
        }
    }
    let explicit_s = t1.elapsed().as_secs_f64();
    let cw = componentwise_residual(&grid, scheme.field(), 0.0);
    println!(
        "steady solve: {:.2} ms to componentwise {tol:e}",
        steady_s * 1e3
    );
    if let Some((steps, secs)) = normwise_at {
        println!(
            "explicit, normwise {tol:e}: {steps} steps, {secs:.2} s ({:.0}x the steady solve)",
            secs / steady_s
        );
    }
    println!(
        "explicit, componentwise: {} steps, {explicit_s:.2} s, reached {cw:.2e} ({}; {:.0}x the steady solve)",
        scheme.steps(),
        if cw <= tol {
            "converged"
        } else {
            "capped, not converged"
        },
        explicit_s / steady_s
    );
    error_at_starts(&s, &grid, steady_s);
}

/// A residual hides smooth error: so also run the explicit scheme until u at every vehicle
/// start (where the field is ~10⁻⁹) is within 1e-6 of the steady value, capped at 10⁶ steps.
fn error_at_starts(s: &Scenario, grid: &Grid, steady_s: f64) {
    let (steady, _) = field::steady_field(grid, &s.planner().field);
    let starts: Vec<usize> = s
        .vehicles()
        .iter()
        .filter_map(|v| grid.cell_of(v.start_m))
        .map(|(i, j)| grid.index(i, j))
        .collect();
    let mut scheme = Explicit::new(grid, 0.0, 1.0, &vec![0.0; grid.len()]);
    let t = Instant::now();
    let worst = |u: &[f64]| {
        starts
            .iter()
            .map(|&k| ((u[k] - steady.u[k]) / steady.u[k]).abs())
            .fold(0.0, f64::max)
    };
    while worst(scheme.field()) > 1e-6 && scheme.steps() < 1_000_000 {
        scheme.run(20_000);
    }
    let secs = t.elapsed().as_secs_f64();
    println!(
        "explicit, u at the starts within 1e-6 of steady: {} steps, {secs:.1} s, error {:.2e} ({:.0}x the steady solve{})",
        scheme.steps(),
        worst(scheme.field()),
        secs / steady_s,
        if scheme.steps() >= 1_000_000 {
            ", capped"
        } else {
            ""
        }
    );
}

/// Peak resident memory of this process so far, MiB (0 where the system does not say).
fn peak_rss_mb() -> f64 {
    coplan::suite::exec::peak_rss_mb().unwrap_or(0.0)
}

criterion_group!(
    benches,
    explicit_step,
    steady,
    sink_solves,
    candidates,
    speedup_ratio
);
criterion_main!(benches);
