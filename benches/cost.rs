//! Exposure of a path over the paper scenario's known threats: closed form vs discrete rule;
//! and the keep-out query (every generator's and the gate's inner test) with 400 threats,
//! parry's bounding-volume hierarchy against the linear scan over every shape.

use coplan::Scenario;
use coplan::cost::{ExposureRule, spatial_exposure};
use coplan::geom::{Circle, KeepOut, Point, Polyline};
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

/// 400 critical discs (radius 300–1300 m) on a 60 km square and 1000 segments of 0.5–3 km,
/// from a fixed linear congruential sequence (the same layout every run).
fn keep_out_layout() -> (KeepOut, Vec<(Point, Point)>) {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut unit = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let point = |unit: &mut dyn FnMut() -> f64| Point::new(60_000.0 * unit(), 60_000.0 * unit());
    let circles = (0..400)
        .map(|_| {
            let c = point(&mut unit);
            Circle::new(c, 300.0 + 1000.0 * unit())
        })
        .collect();
    let segments = (0..1000)
        .map(|_| {
            let a = point(&mut unit);
            let heading = Point::from_angle(std::f64::consts::TAU * unit());
            (a, a + heading * (500.0 + 2500.0 * unit()))
        })
        .collect();
    (KeepOut::new(circles, Vec::new()), segments)
}

fn keep_out(c: &mut Criterion) {
    let (keep_out, segments) = keep_out_layout();
    let mut g = c.benchmark_group("keep-out, 400 threats");
    g.throughput(Throughput::Elements(segments.len() as u64));
    g.bench_function("segment queries, bvh", |b| {
        b.iter(|| {
            segments
                .iter()
                .filter(|&&(a, e)| keep_out.segment_hits(a, e))
                .count()
        })
    });
    g.bench_function("segment queries, linear scan", |b| {
        b.iter(|| {
            segments
                .iter()
                .filter(|&&(a, e)| keep_out.scan_segment_hits(a, e))
                .count()
        })
    });
    g.finish();
}

criterion_group!(benches, exposure, keep_out);
criterion_main!(benches);
