//! The assignment MILP: 3 vehicles × 1 target × 10 candidates, 20 × 5 × 10 with team sizes and
//! timing (1000 binaries), and the growth to 50 × 10 × 10, weighted; 20 × 5 × 10 with the two
//! min-max objectives (threshold search); problems/two_targets.toml's candidate table (both
//! generators) under every objective. Prints nodes and LP iterations. Built with
//! `--features highs`, every instance is also solved by HiGHS, side by side
//! (`assign/coplan/…` beside `assign/highs/…`).

mod common;

use coplan::Scenario;
use coplan::assign::{AssignOption, AssignProblem, AssignStatus, AssignTarget, assign};
use coplan::scenario::{AssignOptions, Method, MilpSolver, Objective, TargetIx, VehicleIx};
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;

/// `vehicles` along the south edge of a 100 km field, `targets` along the north edge, `k`
/// candidates per pair 0–30 % longer than the straight line, with exposure growing with the
/// detour, and teams of 2–4 per target.
fn instance(vehicles: usize, targets: usize, k: usize) -> AssignProblem {
    let mut rnd = common::uniform(0x1234_5678u64);
    let mut options = Vec::new();
    for v in 0..vehicles {
        let start = 100_000.0 * (v as f64 + 0.5) / vehicles as f64;
        for t in 0..targets {
            let goal = 100_000.0 * (t as f64 + 0.5) / targets as f64;
            let straight = (start - goal).hypot(90_000.0);
            for _ in 0..k {
                let stretch = 1.0 + 0.3 * rnd();
                let length_m = straight * stretch;
                options.push(AssignOption {
                    vehicle: VehicleIx(v),
                    target: TargetIx(t),
                    length_m,
                    exposure: 10.0 * (1.4 - stretch) + rnd(),
                    window_s: [length_m / 80.0, length_m / 50.0],
                });
            }
        }
    }
    let targets = (0..targets)
        .map(|_| AssignTarget {
            priority: 1.0,
            team_min: 2,
            team_max: 4,
            excluded: Vec::new(),
        })
        .collect();
    AssignProblem {
        vehicles,
        targets,
        options,
    }
}

/// The solvers of this build.
fn solvers() -> Vec<MilpSolver> {
    [MilpSolver::Coplan, MilpSolver::Highs]
        .into_iter()
        .filter(MilpSolver::available)
        .collect()
}

/// problems/two_targets.toml's candidate table, both generators, as the plan builds it.
fn two_targets() -> AssignProblem {
    let s = Scenario::load(std::path::Path::new("problems/two_targets.toml"))
        .expect("problems/two_targets.toml");
    let plan = coplan::plan::plan(&s, Method::Both);
    AssignProblem::from_candidates(&s, &plan.candidates)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("assign");
    g.sample_size(10);
    let weighted = Objective::Weighted;
    let mut cases: Vec<(String, AssignProblem, Objective)> = [
        (3, 1, 10, weighted),
        (20, 5, 10, weighted),
        (30, 6, 10, weighted),
        (40, 8, 10, weighted),
        (50, 10, 10, weighted),
        (20, 5, 10, Objective::MinmaxLength),
        (20, 5, 10, Objective::MinmaxArrival),
    ]
    .into_iter()
    .map(|(v, t, k, o)| (format!("{v}x{t}x{k}"), instance(v, t, k), o))
    .collect();
    let table = two_targets();
    cases.extend(Objective::ALL.map(|o| ("two_targets-both".to_owned(), table.clone(), o)));
    for (name, p, objective) in &cases {
        for solver in solvers() {
            let opts = AssignOptions {
                objective: *objective,
                solver,
                ..AssignOptions::default()
            };
            let a = assign(p, &opts);
            println!(
                "{name} ({} options), {}, {}: {}, objective {:.9}, {} nodes, {} LP iterations, {:.1} ms",
                p.options.len(),
                objective.as_str(),
                solver.as_str(),
                a.status.as_str(),
                a.objective,
                a.nodes,
                a.lp_iterations,
                a.wall_ms
            );
            assert!(matches!(
                a.status,
                AssignStatus::Optimal | AssignStatus::Feasible { .. }
            ));
            g.bench_with_input(
                BenchmarkId::new(solver.as_str(), format!("{name}-{}", objective.as_str())),
                p,
                |b, p| b.iter(|| assign(black_box(p), &opts)),
            );
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
