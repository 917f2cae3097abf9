//! `coplan objectives --sweep length,exposure`: the length–exposure front of the assignment
//! (`front.md`, `front.json`, `front.svg`).

use super::chart::{Chart, SERIES, document, panel_origin};
use super::plan_json::{pretty_json, with_provenance};
use super::svg::Style;
use crate::objectives::TimedPoint;
use crate::scenario::Scenario;
use serde_json::{Value, json};
use std::fmt::Write;

/// The front as a table, shortest first.
pub fn front_md(s: &Scenario, points: &[TimedPoint]) -> String {
    let mut md = format!(
        "# Length–exposure front: {}\n\nThe non-dominated assignments in (total length, total exposure, reward), each the proven optimum of a weighted sum \
         (the length and exposure weights swept, the reward weights kept) or of an ε-constraint (least exposure with total length ≤ ε, \
         which finds the points weighted sums miss where the front is not convex). Totals are over the assigned candidates at nominal speed; \
         the reward A (targets attacked, vehicles per target) is the third criterion, so sending fewer vehicles does not count as a shorter plan. \
         TOT* and the flown length are the timing stage's, for each assignment.\n\n\
         | # | found by | total length (km) | total exposure (s·km⁻⁴) | reward A | TOT* (s) | flown length (km) | flown exposure |\n\
         |---:|---|---:|---:|---:|---:|---:|---:|\n",
        s.name()
    );
    for (i, t) in points.iter().enumerate() {
        let p = &t.point;
        let _ = writeln!(
            md,
            "| {} | {} | {:.2} | {:.4} | {:.4} | {} | {:.2} | {:.4} |",
            i + 1,
            p.how,
            p.length_m / 1000.0,
            p.exposure,
            p.reward,
            t.metrics
                .latest_tot_s
                .map_or("–".into(), |v| format!("{v:.1}")),
            t.metrics.total_length_m / 1000.0,
            t.metrics.total_exposure
        );
    }
    md.push_str("\n[front.svg](front.svg) draws the front (exposure against length, and TOT* against length).\n");
    md
}

/// The front as JSON.
pub fn front_json(s: &Scenario, points: &[TimedPoint]) -> String {
    let pts: Vec<Value> = points
        .iter()
        .map(|t| {
            json!({
                "found_by": t.point.how,
                "total_length_m": t.point.length_m,
                "total_exposure": t.point.exposure,
                "reward": t.point.reward,
                "chosen": t.point.chosen,
                "metrics": t.metrics,
            })
        })
        .collect();
    let v = json!({ "scenario": s.name(), "front": pts });
    let v = with_provenance(s, v);
    pretty_json(&v)
}

/// Two panels: total exposure against total length (the front, joined in length order), and
/// the flown TOT* against total length.
pub fn front_svg(s: &Scenario, points: &[TimedPoint]) -> String {
    let km: Vec<f64> = points.iter().map(|t| t.point.length_m / 1000.0).collect();
    let range = |v: &[f64]| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let pad = 0.05 * (hi - lo).max(1e-6 * hi.abs().max(1.0));
        (lo - pad, hi + pad)
    };
    let exp: Vec<f64> = points.iter().map(|t| t.point.exposure).collect();
    let tot: Vec<f64> = points
        .iter()
        .filter_map(|t| t.metrics.latest_tot_s)
        .collect();
    let style = Style::line(SERIES[0], 1.5);
    let mut body = String::new();
    let mut a = Chart::new(range(&km), range(&exp), panel_origin(0, 0));
    a.axes(
        "front: exposure against length",
        "total length (km)",
        "total exposure (s·km⁻⁴)",
    );
    let line: Vec<Option<(f64, f64)>> = km.iter().zip(&exp).map(|(&x, &y)| Some((x, y))).collect();
    a.line(&line, style, "front");
    for (t, (&x, &y)) in points.iter().zip(km.iter().zip(&exp)) {
        a.dot(x, y, style, &format!("{}: {x:.2} km, {y:.4}", t.point.how));
    }
    body.push_str(&a.finish("front"));
    let mut b = Chart::new(range(&km), range(&tot), panel_origin(0, 1));
    b.axes("TOT* of each front point", "total length (km)", "TOT* (s)");
    for (t, &x) in points.iter().zip(&km) {
        if let Some(y) = t.metrics.latest_tot_s {
            b.dot(
                x,
                y,
                Style::line(SERIES[1], 1.5),
                &format!("{}: TOT* {y:.1} s", t.point.how),
            );
        }
    }
    body.push_str(&b.finish("front-tot"));
    document(&format!("{}: length–exposure front", s.name()), 1, 2, &body)
}
