//! Timing: TOT* of 20 vehicles × 10 candidates by exact enumeration, and one stretch of a
//! 50-segment path by 30 % past 5 critical areas by convex programs in clarabel.

mod common;

use coplan::geom::{Circle, KeepOut, Point, Polyline};
use coplan::timing::{
    Corridor, Criterion, MemberOptions, PathTiming, StretchSettings, stretch, tot_star,
};
use criterion::{Criterion as Bench, criterion_group, criterion_main};
use std::hint::black_box;

fn team(vehicles: usize, k: usize) -> Vec<MemberOptions> {
    let mut rnd = common::uniform(0x9e37_79b9u64);
    (0..vehicles)
        .map(|_| MemberOptions {
            v_min: 50.0,
            v_max: 80.0,
            depart_s: 20.0 * rnd(),
            paths: (0..k)
                .map(|_| PathTiming {
                    length_m: 20_000.0 + 8000.0 * rnd(),
                    spatial_exposure: 1000.0 * rnd(),
                })
                .collect(),
            stretch: false,
        })
        .collect()
}

/// A 20 km straight path past five critical areas on alternating sides.
fn stretch_case() -> (Polyline, KeepOut) {
    let (a, b) = (Point::new(0.0, 0.0), Point::new(20_000.0, 0.0));
    let circles = (0..5)
        .map(|i| {
            let side = if i % 2 == 0 { 1.0 } else { -1.0 };
            Circle::new(
                Point::new(3000.0 + 3500.0 * i as f64, side * 1400.0),
                1000.0,
            )
        })
        .collect();
    (Polyline::new(vec![a, b]), KeepOut::new(circles, Vec::new()))
}

fn benches(c: &mut Bench) {
    let t = team(20, 10);
    c.bench_function("tot_star 20 vehicles x 10 candidates", |b| {
        b.iter(|| tot_star(black_box(&t), 0.01, Criterion::SumCost))
    });
    let (path, keep_out) = stretch_case();
    let corridor = Corridor {
        keep_out: &keep_out,
        avoid: Vec::new(),
        area_min: Point::new(-5000.0, -15_000.0),
        area_max: Point::new(25_000.0, 15_000.0),
    };
    let settings = StretchSettings::default();
    let out = stretch(&path, 26_000.0, &corridor, &settings).expect("stretch succeeds");
    println!(
        "stretch 20 km -> 26 km: {} subproblems, length {:.1} m, {} waypoints, clearance {:.1} m",
        out.solves,
        out.path.length(),
        out.path.points.len(),
        keep_out.circle_clearance(&out.path)
    );
    c.bench_function("stretch 50 segments by 30% past 5 critical areas", |b| {
        b.iter(|| stretch(black_box(&path), 26_000.0, &corridor, &settings))
    });
}

criterion_group!(timing, benches);
criterion_main!(timing);
