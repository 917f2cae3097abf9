//! Simulation on the paper scenario: the whole mission with its pop-up (both methods), the
//! wall time of each replanning strategy as the event log reports it, and the chain of
//! masses alone on U1's remaining path at the moment of detection.

use coplan::Scenario;
use coplan::geom::Polyline;
use coplan::plan::plan;
use coplan::scenario::{Method, ReplanStrategy};
use coplan::sim::replan::chain_of_masses;
use coplan::sim::{EventKind, simulate};
use criterion::{Criterion, criterion_group, criterion_main};
use std::time::Duration;

fn with_strategy(s: &Scenario, strategy: ReplanStrategy) -> Scenario {
    let mut file = s.file().clone();
    file.sim.replan = strategy;
    Scenario::new(file, "bench").expect("valid")
}

fn benches(c: &mut Criterion) {
    let s = Scenario::paper().expect("paper scenario");
    let plans = [plan(&s, Method::Field), plan(&s, Method::Voronoi)];
    for p in &plans {
        for strategy in [
            ReplanStrategy::ChainOfMasses,
            ReplanStrategy::Scanning,
            ReplanStrategy::Rediffusion,
            ReplanStrategy::Voronoi,
        ] {
            let sim = simulate(&with_strategy(&s, strategy), p);
            for e in &sim.events {
                if let EventKind::Replanned {
                    strategy, wall_ms, ..
                } = &e.kind
                {
                    println!(
                        "{} plan, {strategy}: replanning {wall_ms:.2} ms at t = {:.1} s; mission {:.1} ms ({})",
                        p.method.as_str(),
                        e.t_s,
                        sim.wall_ms,
                        sim.status
                    );
                }
            }
        }
    }
    let mut g = c.benchmark_group("sim");
    g.sample_size(20).measurement_time(Duration::from_secs(5));
    for p in &plans {
        g.bench_function(format!("paper mission, {} plan", p.method.as_str()), |b| {
            b.iter(|| simulate(&s, p))
        });
    }
    // U1's remaining path from the first point within sensor range of P1.
    let popup = s
        .threats()
        .iter()
        .find(|t| !t.known)
        .expect("a pop-up")
        .clone();
    let u1 = &plans[1].teams[0].members[0].path;
    let steps = 2000;
    let detect = (0..steps)
        .map(|k| u1.length() * k as f64 / steps as f64)
        .find(|&d| u1.point_at(d).distance(popup.center_m) <= 1500.0)
        .expect("U1 passes P1");
    let rest: Polyline = u1.slice(detect, f64::INFINITY);
    let mut threats: Vec<_> = s.known_threats().cloned().collect();
    threats.push(popup.clone());
    let keep_out = s.known_keep_out().with_circles([popup.critical_circle()]);
    g.bench_function("chain of masses, U1 at detection (voronoi plan)", |b| {
        b.iter(|| chain_of_masses(&rest, &popup, &threats, &keep_out, 24, 800.0).expect("clears"))
    });
    g.finish();
}

criterion_group!(sim, benches);
criterion_main!(sim);
