//! Exposure of a path over the paper scenario's known threats: closed form vs discrete rule.

use coplan::Scenario;
use coplan::cost::{ExposureRule, spatial_exposure};
use coplan::geom::{Point, Polyline};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

fn exposure(c: &mut Criterion) {
    let s = Scenario::paper().expect("built-in scenario");
    let radars = s.known_radars();
    // A 200-segment zig-zag across the field.
    let path = Polyline::new(
        (0..=200)
            .map(|i| {
                let t = f64::from(i) / 200.0;
                Point::new(
                    1500.0 + 19_000.0 * t,
                    1500.0 + 19_000.0 * t + 300.0 * (t * 60.0).sin(),
                )
            })
            .collect(),
    );
    let evaluations = (path.points.len() - 1) * radars.len();
    let mut g = c.benchmark_group("exposure");
    g.throughput(Throughput::Elements(evaluations as u64));
    for (name, rule) in [
        ("exact", ExposureRule::Exact),
        ("discrete3", ExposureRule::Discrete(3)),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| spatial_exposure(black_box(&path), &radars, rule))
        });
    }
    g.finish();
}

criterion_group!(benches, exposure);
criterion_main!(benches);
