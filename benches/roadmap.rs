//! The Voronoi roadmap: the paper scenario (20 threats, 3 vehicles, k = 5) and a scale run
//! (200 threats, 20 vehicles, 5 targets, k = 10), with the growth in the number of threats.

use coplan::Scenario;
use coplan::roadmap::Roadmap;
use coplan::scenario::Format;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::fmt::Write;
use std::hint::black_box;

fn paper(c: &mut Criterion) {
    let s = Scenario::paper().expect("built-in scenario");
    c.bench_function("roadmap/paper k=5", |b| {
        b.iter(|| {
            let r = Roadmap::build(black_box(&s));
            r.candidates(&s)
        })
    });
}

/// A 100 km field with `threats` radars on a jittered lattice, 20 vehicles along the south edge
/// and 5 targets along the north edge.
fn scaled(threats: usize) -> Scenario {
    let mut t = String::from(
        "name = \"scale\"\n[area]\nmin_m = [0.0, 0.0]\nmax_m = [100000.0, 100000.0]\n[planner]\nk_paths = 10\n",
    );
    let side = (threats as f64).sqrt().ceil() as usize;
    let step = 80_000.0 / side as f64;
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for k in 0..threats {
        let (i, j) = (k % side, k / side);
        let x = 10_000.0 + step * (i as f64 + 0.2 + 0.6 * rnd());
        let y = 10_000.0 + step * (j as f64 + 0.2 + 0.6 * rnd());
        let _ = write!(
            t,
            "[[threat]]\nid = \"R{k}\"\ncenter_m = [{x}, {y}]\ncritical_radius_m = {}\ndanger_radius_m = {}\n",
            0.2 * step,
            0.35 * step
        );
    }
    for v in 0..20 {
        let _ = write!(
            t,
            "[[vehicle]]\nid = \"U{v}\"\nstart_m = [{}, 3000.0]\nspeed_mps = {{ min = 50.0, max = 80.0 }}\nmin_turn_radius_m = 400.0\nsensor_range_m = 1500.0\n",
            2500.0 + 4750.0 * v as f64
        );
    }
    for g in 0..5 {
        let _ = write!(
            t,
            "[[target]]\nid = \"T{g}\"\nposition_m = [{}, 97000.0]\ndetection_radius_m = 2000.0\n",
            10_000.0 + 20_000.0 * g as f64
        );
    }
    Scenario::from_str_as(&t, Format::Toml, "scale").expect("valid scale scenario")
}

fn scale(c: &mut Criterion) {
    let mut g = c.benchmark_group("roadmap/scale 20 vehicles 5 targets k=10");
    g.sample_size(10);
    for threats in [25, 50, 100, 200] {
        let s = scaled(threats);
        g.bench_with_input(
            BenchmarkId::from_parameter(format!("{threats} threats")),
            &s,
            |b, s| {
                b.iter(|| {
                    let r = Roadmap::build(black_box(s));
                    r.candidates(s)
                })
            },
        );
    }
    g.finish();
}

criterion_group!(benches, paper, scale);
criterion_main!(benches);
