//! The whole pipeline on the paper scenario (candidates → refinement → assignment → timing),
//! each method and both, with and without the two unsteady snapshots, and with and without the
//! refinement on the paper and on a 24-vehicle, 6-target fleet; prints the per-stage split of
//! one run.

use coplan::Scenario;
use coplan::plan::plan;
use coplan::scenario::{Format, Method};
use criterion::{Criterion, criterion_group, criterion_main};
use std::time::Duration;

fn without_snapshots() -> Scenario {
    let mut file = Scenario::paper().expect("paper scenario").file().clone();
    file.planner.field.snapshot_steps.clear();
    let text = toml::to_string(&file).expect("serialise");
    Scenario::from_str_as(&text, Format::Toml, "paper-no-snapshots").expect("valid")
}

/// `s` with `[planner.refine] enabled = on`.
fn refinement(s: &Scenario, on: bool) -> Scenario {
    s.with_refinement(on).expect("valid")
}

/// Plans `s` once with `method` and prints the per-stage split under `name`.
fn print_split(name: &str, s: &Scenario, method: Method) {
    let p = plan(s, method);
    let split: Vec<String> = p
        .stages
        .iter()
        .map(|st| format!("{} {:.1} ms", st.name, st.wall_ms))
        .collect();
    println!("plan {name}: {} ({})", p.status(), split.join(", "));
}

fn benches(c: &mut Criterion) {
    let paper = Scenario::paper().expect("paper scenario");
    let bare = without_snapshots();
    for (name, s) in [("with snapshots", &paper), ("without snapshots", &bare)] {
        print_split(&format!("both {name}"), s, Method::Both);
    }
    let mut g = c.benchmark_group("plan");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    g.bench_function("paper both methods, with snapshots", |b| {
        b.iter(|| plan(&paper, Method::Both))
    });
    g.bench_function("paper both methods, without snapshots", |b| {
        b.iter(|| plan(&bare, Method::Both))
    });
    g.bench_function("paper voronoi", |b| {
        b.iter(|| plan(&paper, Method::Voronoi))
    });
    // The paper scenario's own method (`planner.method = "field"`), what `coplan plan` runs.
    g.bench_function("paper field", |b| b.iter(|| plan(&paper, Method::Field)));
    let paper_refined = refinement(&paper, true);
    print_split("paper both, refinement on", &paper_refined, Method::Both);
    g.bench_function("paper both methods, with snapshots, refinement on", |b| {
        b.iter(|| plan(&paper_refined, Method::Both))
    });
    g.bench_function("paper voronoi, refinement on", |b| {
        b.iter(|| plan(&paper_refined, Method::Voronoi))
    });
    g.bench_function("paper field, refinement on", |b| {
        b.iter(|| plan(&paper_refined, Method::Field))
    });
    let fleet_path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/benches/scenarios/fleet-24x6.toml"
    );
    let fleet = Scenario::load(std::path::Path::new(fleet_path)).expect("fleet-24x6");
    for on in [false, true] {
        let s = refinement(&fleet, on);
        let state = if on { "on" } else { "off" };
        // The field plan of this fleet takes ~15 s: its split is printed once, not sampled.
        print_split(
            &format!("fleet-24x6 field, refinement {state}"),
            &s,
            Method::Field,
        );
        print_split(
            &format!("fleet-24x6 voronoi, refinement {state}"),
            &s,
            Method::Voronoi,
        );
        g.bench_function(format!("fleet-24x6 voronoi, refinement {state}"), |b| {
            b.iter(|| plan(&s, Method::Voronoi))
        });
    }
    g.finish();
}

criterion_group!(pipeline, benches);
criterion_main!(pipeline);
