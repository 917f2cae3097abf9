//! `coplan compare --lambda-sweep`: field against Voronoi over λ (`lambda-sweep.md`,
//! `lambda-sweep.json`, `lambda-sweep.svg`).

use super::chart::{Chart, SERIES, document, panel_origin};
use super::plan_json::{pretty_json, with_provenance};
use super::svg::Style;
use crate::scenario::Scenario;
use crate::sweep::{LambdaPoint, MethodAt};
use serde_json::json;
use std::fmt::Write;

/// The latest TOT* of a method's teams (the mission's last strike), s.
fn latest(v: &[Option<f64>]) -> Option<f64> {
    v.iter().flatten().copied().reduce(f64::max)
}

fn seconds(v: Option<f64>) -> String {
    v.map_or("–".into(), |t| format!("{t:.1}"))
}

/// The table: per λ, each method's TOT*, earliest possible TOT, length and exposure, and
/// which method arrives first.
pub fn lambda_md(s: &Scenario, points: &[LambdaPoint]) -> String {
    let mut md = format!(
        "# λ sweep: {}\n\nBoth generators planned again at each λ (the weight of length against exposure in the path cost, paper Eq. 3; \
         the assignment weights unchanged). TOT* is the latest time over target of the plan's teams, \
         the earliest TOT the earliest time the team could make on its candidates; lengths and exposures are the flown plan's (km, s·km⁻⁴).\n\n\
         | λ | field TOT* (s) | Voronoi TOT* (s) | field earliest (s) | Voronoi earliest (s) | field length (km) | Voronoi length (km) | field exposure | Voronoi exposure | earlier TOT* |\n\
         |---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n",
        s.name()
    );
    let mut field_first = 0;
    for p in points {
        let (f, v) = (&p.methods[0], &p.methods[1]);
        let (ft, vt) = (latest(&f.tot_s), latest(&v.tot_s));
        let first = match (ft, vt) {
            (Some(a), Some(b)) if a < b => {
                field_first += 1;
                "field"
            }
            (Some(a), Some(b)) if b < a => "Voronoi",
            (Some(_), Some(_)) => "tie",
            _ => "–",
        };
        let _ = writeln!(
            md,
            "| {:.2} | {} | {} | {} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {first} |",
            p.lambda,
            seconds(ft),
            seconds(vt),
            seconds(latest(&f.earliest_tot_s)),
            seconds(latest(&v.earliest_tot_s)),
            f.total_length_m / 1000.0,
            v.total_length_m / 1000.0,
            f.total_exposure,
            v.total_exposure
        );
    }
    let _ = writeln!(
        md,
        "\nThe field's TOT* is earlier than the Voronoi plan's at {field_first} of {} values of λ \
         (the paper reports the field earlier at its one λ). [lambda-sweep.svg](lambda-sweep.svg) draws the columns against λ.",
        points.len()
    );
    md
}

/// The sweep as JSON, with the provenance of the base scenario.
pub fn lambda_json(s: &Scenario, points: &[LambdaPoint]) -> String {
    let v = json!({ "scenario": s.name(), "points": points });
    let v = with_provenance(s, v);
    pretty_json(&v)
}

/// Three panels against λ: TOT* (earliest possible dashed), total length, total exposure.
pub fn lambda_svg(s: &Scenario, points: &[LambdaPoint]) -> String {
    type Pick = fn(&MethodAt) -> Option<f64>;
    let panels: [(&str, &str, Pick, Option<Pick>); 3] = [
        (
            "TOT* (latest team)",
            "s",
            |m| latest(&m.tot_s),
            Some(|m| latest(&m.earliest_tot_s)),
        ),
        (
            "total length",
            "km",
            |m| Some(m.total_length_m / 1000.0),
            None,
        ),
        ("total exposure", "s·km⁻⁴", |m| Some(m.total_exposure), None),
    ];
    let mut body = String::new();
    for (k, (title, unit, pick, dashed)) in panels.iter().enumerate() {
        let values: Vec<f64> = points
            .iter()
            .flat_map(|p| &p.methods)
            .flat_map(|m| [Some(pick(m)), dashed.map(|d| d(m))])
            .flatten()
            .flatten()
            .collect();
        let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let pad = 0.05 * (hi - lo).max(1e-9);
        let mut chart = Chart::new((0.0, 1.0), (lo - pad, hi + pad), panel_origin(0, k));
        chart.axes(title, "λ (weight of length)", unit);
        let mut legend = Vec::new();
        for (mi, name) in ["field", "Voronoi"].iter().enumerate() {
            let style = Style::line(SERIES[mi], 2.0);
            let pts: Vec<Option<(f64, f64)>> = points
                .iter()
                .map(|p| pick(&p.methods[mi]).map(|v| (p.lambda, v)))
                .collect();
            chart.line(&pts, style, name);
            for p in points {
                if let Some(v) = pick(&p.methods[mi]) {
                    chart.dot(
                        p.lambda,
                        v,
                        style,
                        &format!("{name} λ = {:.2}: {v:.2} {unit}", p.lambda),
                    );
                }
            }
            legend.push((style, (*name).to_owned()));
            if let Some(d) = dashed {
                let style = Style::line(SERIES[mi], 1.2).dashed("5 3");
                let pts: Vec<Option<(f64, f64)>> = points
                    .iter()
                    .map(|p| d(&p.methods[mi]).map(|v| (p.lambda, v)))
                    .collect();
                chart.line(&pts, style, &format!("{name} earliest possible"));
                legend.push((style, format!("{name} earliest")));
            }
        }
        chart.legend(&legend);
        body.push_str(&chart.finish(&format!("lambda-{k}")));
    }
    document(
        &format!("{}: field vs Voronoi over λ", s.name()),
        1,
        3,
        &body,
    )
}
