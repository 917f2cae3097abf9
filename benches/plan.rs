//! The whole pipeline on the paper scenario (candidates → assignment → timing), both methods,
//! with and without the two unsteady snapshots; prints the per-stage split of one run.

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

fn benches(c: &mut Criterion) {
    let paper = Scenario::paper().expect("paper scenario");
    let bare = without_snapshots();
    for (name, s) in [("with snapshots", &paper), ("without snapshots", &bare)] {
        let p = plan(s, Method::Both);
        let split: Vec<String> = p
            .stages
            .iter()
            .map(|st| format!("{} {:.1} ms", st.name, st.wall_ms))
            .collect();
        println!("plan both {name}: {} ({})", p.status(), split.join(", "));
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
    g.finish();
}

criterion_group!(pipeline, benches);
criterion_main!(pipeline);
