//! `coplan compare`: the two path generators side by side on one scenario with the same λ and
//! weights (paper §IV.A): per method TOT*, total and per-vehicle length, exposure, cost and
//! planning time (`compare.md`, `compare.json`), and each vehicle's candidate arrival windows
//! with TOT* marked (`compare.svg`, paper Fig. 18).

use super::chart::{Chart, document, panel_origin, vehicle_colour};
use super::plan_json::{pretty_json, with_provenance};
use super::svg::Style;
use crate::geom::{Smoothness, smoothness};
use crate::metrics::{MemberMetrics, PlanMetrics, plan_metrics};
use crate::plan::Plan;
use crate::scenario::{Scenario, VehicleIx};
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::fmt::Write;

/// A plan's column name: its method, with ` refined` when its candidates were refined (the
/// raw columns are the generators' paths as the paper compares them).
pub fn plan_label(plan: &Plan) -> String {
    format!(
        "{}{}",
        plan.method.as_str(),
        if plan.refined() { " refined" } else { "" }
    )
}

/// One method's figures.
struct Row<'a> {
    plan: &'a Plan,
    /// (target id, TOT*) per team.
    tots: Vec<(String, Option<f64>)>,
    /// The earliest time each team could arrive on its candidates (criterion `earliest`).
    earliest: Vec<Option<f64>>,
    /// The flown plan in physical units.
    metrics: PlanMetrics,
    /// Each member's cost on the shared scale, in the order of `metrics`' members.
    shared_cost: Vec<f64>,
    /// The members' paths taken together: total turning, the largest curvature and the
    /// smallest fillet radius.
    smooth: Smoothness,
}

/// The cost scale every method's members are normalised on: per (vehicle, target) pair, the
/// shortest and longest, least and most exposed candidate over *every* method's table, so a
/// member's cost λ·L̂ + (1 − λ)·Ê means the same in each column. (Each method's own costs are
/// normalised within its own candidates, where a method's best member costs 0 whatever its
/// length.)
struct SharedScale {
    /// (vehicle id, target id) → (length min, max, m; exposure min, max).
    pairs: BTreeMap<(String, String), [f64; 4]>,
    lambda: f64,
}

impl SharedScale {
    fn new(s: &Scenario, plans: &[Plan]) -> Self {
        let mut pairs: BTreeMap<(String, String), [f64; 4]> = BTreeMap::new();
        for c in plans.iter().flat_map(|p| &p.candidates) {
            let e = pairs
                .entry((c.vehicle.to_string(), c.target.to_string()))
                .or_insert([
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                ]);
            *e = [
                e[0].min(c.length_m),
                e[1].max(c.length_m),
                e[2].min(c.exposure),
                e[3].max(c.exposure),
            ];
        }
        Self {
            pairs,
            lambda: s.planner().lambda,
        }
    }

    /// λ·L̂ + (1 − λ)·Ê of a candidate of `vehicle` → `target` on this scale.
    fn cost(&self, vehicle: &str, target: &str, length_m: f64, exposure: f64) -> f64 {
        let Some(&[l0, l1, e0, e1]) = self.pairs.get(&(vehicle.to_owned(), target.to_owned()))
        else {
            return f64::NAN;
        };
        let hat = |v: f64, lo: f64, hi: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.0 };
        crate::cost::weighted_total(hat(length_m, l0, l1), hat(exposure, e0, e1), self.lambda)
    }

    fn json(&self) -> Value {
        json!({
            "normalised": "per (vehicle, target) pair, min–max over the candidates of every method compared",
            "lambda": self.lambda,
            "pairs": self.pairs.iter().map(|((v, t), [l0, l1, e0, e1])| json!({
                "vehicle": v, "target": t,
                "length_min_m": l0, "length_max_m": l1,
                "exposure_min": e0, "exposure_max": e1,
            })).collect::<Vec<_>>(),
        })
    }
}

fn row<'a>(s: &Scenario, plan: &'a Plan, scale: &SharedScale) -> Row<'a> {
    let tots = plan
        .teams
        .iter()
        .map(|t| (s.targets()[t.target].id.to_string(), t.tot_s))
        .collect();
    let earliest = plan.teams.iter().map(|t| t.earliest_tot_s()).collect();
    let shared_cost = flown_candidates(plan)
        .map(|c| scale.cost(&c.vehicle.0, &c.target.0, c.length_m, c.exposure))
        .collect();
    // Each path up to its entry point, the part flown before the time over target.
    let each: Vec<Smoothness> = plan
        .teams
        .iter()
        .flat_map(|t| {
            let circle = s.targets()[t.target].detection_circle();
            t.members
                .iter()
                .map(move |m| smoothness(&m.path.split_at_entry(&circle).0))
        })
        .collect();
    let smooth = Smoothness {
        total_turning_deg: each.iter().map(|x| x.total_turning_deg).sum(),
        max_curvature_per_km: each
            .iter()
            .map(|x| x.max_curvature_per_km)
            .fold(0.0, f64::max),
        flyable_radius_m: each
            .iter()
            .map(|x| x.flyable_radius_m)
            .fold(f64::INFINITY, f64::min),
    };
    Row {
        plan,
        tots,
        earliest,
        metrics: plan_metrics(s, &plan.teams),
        shared_cost,
        smooth,
    }
}

/// The candidate each member of `plan` flies, team by team (the order of its metrics'
/// members).
fn flown_candidates(plan: &Plan) -> impl Iterator<Item = &crate::candidates::Candidate> {
    plan.teams
        .iter()
        .flat_map(|t| &t.members)
        .map(|m| &plan.candidates[m.candidate])
}

impl Row<'_> {
    fn members(&self) -> impl Iterator<Item = &MemberMetrics> {
        self.metrics.teams.iter().flat_map(|t| &t.members)
    }

    fn total_shared_cost(&self) -> f64 {
        self.shared_cost.iter().sum()
    }
}

/// `compare.json`: per method status, TOT* per team, the metrics of the flown plan in
/// physical units (lengths m, exposure s·km⁻⁴, times s, clearances and turn radii m), each
/// member's cost on the shared scale (stated under `cost_scale`), smoothness; planning times
/// under `timings_ms` (the only part that is not deterministic).
pub fn compare_json(s: &Scenario, plans: &[Plan]) -> String {
    let scale = SharedScale::new(s, plans);
    let methods: Vec<Value> = plans
        .iter()
        .map(|p| {
            let r = row(s, p, &scale);
            json!({
                "method": p.method.as_str(),
                "refined": p.refined(),
                "status": p.status(),
                "teams": r.tots.iter().zip(&r.earliest).map(|((t, tot), e)| json!({"target": t, "tot_s": tot, "earliest_tot_s": e})).collect::<Vec<_>>(),
                "vehicles": r.members().zip(&r.shared_cost).zip(flown_candidates(p)).map(|((m, c), cand)| json!({
                    "vehicle": m.vehicle, "target": m.target, "length_m": m.length_m,
                    "exposure": m.exposure, "flight_time_s": m.flight_time_s,
                    "candidate": cand.source.to_string(),
                    "candidate_length_m": cand.length_m, "candidate_exposure": cand.exposure,
                    "cost_shared": finite(*c)
                })).collect::<Vec<_>>(),
                "metrics": r.metrics,
                "total_cost_shared": finite(r.total_shared_cost()),
                "candidates": p.candidates.len(),
                "total_turning_deg": r.smooth.total_turning_deg,
                "max_curvature_per_km": r.smooth.max_curvature_per_km,
                "min_flyable_radius_m": finite(r.smooth.flyable_radius_m),
            })
        })
        .collect();
    let timings: serde_json::Map<String, Value> = plans
        .iter()
        .map(|p| (plan_label(p), json!(p.total_ms())))
        .collect();
    let v = json!({
        "scenario": s.name(),
        "lambda": s.planner().lambda,
        "cost_scale": scale.json(),
        "methods": methods,
        "timings_ms": timings,
    });
    let v = with_provenance(s, v);
    pretty_json(&v)
}

/// `v`, or null when it is not finite (a straight path's fillet radius).
fn finite(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

fn metres(v: Option<f64>) -> String {
    v.map_or("–".into(), |m| format!("{m:.0}"))
}

/// `compare.md`: a table of the methods, one of the vehicles, and what the comparison shows.
pub fn compare_md(s: &Scenario, plans: &[Plan]) -> String {
    let scale = SharedScale::new(s, plans);
    let rows: Vec<Row> = plans.iter().map(|p| row(s, p, &scale)).collect();
    let mut md = format!(
        "# Compare: {} (λ = {})\n\nBoth generators on the same scenario, the same λ and assignment weights, in physical units: \
         lengths of the whole paths (start to target), exposure the time integral of Eq. 1 at the flown speed (s·km⁻⁴), \
         TOT* the team's time over target (crossing of the detection circle), the arrival spread the latest minus the earliest member arrival, \
         clearance the smallest distance of a path (up to its entry point) from a known critical area, \
         the turn radius the tightest the paths need. \
         The cost λ·L̂ + (1 − λ)·Ê is on one **shared scale**: each member's length and exposure normalised min–max over the candidates of *both* methods for its (vehicle, target) pair (compare.json, `cost_scale`), so the two columns are comparable; it is summed within a method, never across.\n\n",
        s.name(),
        s.planner().lambda
    );
    md.push_str("| method | status | TOT* (s) | earliest possible TOT (s) | total length (km) | worst length (km) | total exposure (s·km⁻⁴) | worst exposure | arrival spread (s) | clearance (m) | turn radius (m) | Σ cost, shared scale | candidates | planning time (ms) |\n|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for r in &rows {
        let tots: Vec<String> = r
            .tots
            .iter()
            .map(|(t, tot)| tot.map_or(format!("{t}: –"), |v| format!("{t}: {v:.1}")))
            .collect();
        let earliest: Vec<String> = r
            .earliest
            .iter()
            .map(|e| e.map_or("–".into(), |v| format!("{v:.1}")))
            .collect();
        let m = &r.metrics;
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {:.2} | {:.2} | {:.4} | {:.4} | {:.2} | {} | {} | {:.3} | {} | {:.1} |",
            plan_label(r.plan),
            r.plan.status(),
            tots.join(", "),
            earliest.join(", "),
            m.total_length_m / 1000.0,
            m.worst_length_m / 1000.0,
            m.total_exposure,
            m.worst_exposure,
            m.arrival_spread_s,
            metres(m.clearance_critical_m),
            metres(m.turn_radius_m),
            r.total_shared_cost(),
            r.plan.candidates.len(),
            r.plan.total_ms()
        );
    }
    md.push_str("\n## Smoothness\n\nOver the members' paths up to their entry points (paper §IV.C-2): the total turning, the largest discrete curvature (the turn at a vertex over the mean of its two segments) and the smallest of the largest fillet radii each path can be flown with.\n\n| method | total turning (°) | max curvature (1/km) | smallest flyable radius (m) |\n|---|---:|---:|---:|\n");
    for r in &rows {
        let radius = super::whole_metres_or(r.smooth.flyable_radius_m, "∞");
        let _ = writeln!(
            md,
            "| {} | {:.1} | {:.2} | {radius} |",
            plan_label(r.plan),
            r.smooth.total_turning_deg,
            r.smooth.max_curvature_per_km
        );
    }
    md.push_str("\n## Per vehicle\n\n| vehicle |");
    for r in &rows {
        let name = plan_label(r.plan);
        let _ = write!(
            md,
            " {name} length (km) | {name} flight to entry (s) | {name} exposure | {name} clearance (m) | {name} cost (shared) |"
        );
    }
    md.push_str("\n|---|");
    md.push_str(&"---:|---:|---:|---:|---:|".repeat(rows.len()));
    md.push('\n');
    for v in s.vehicles() {
        let _ = write!(md, "| {} |", v.id);
        for r in &rows {
            match r
                .members()
                .zip(&r.shared_cost)
                .find(|(m, _)| m.vehicle == v.id.0)
            {
                Some((m, c)) => {
                    let _ = write!(
                        md,
                        " {:.2} | {:.1} | {:.4} | {} | {c:.3} |",
                        m.length_m / 1000.0,
                        m.flight_time_s,
                        m.exposure,
                        metres(m.clearance_critical_m)
                    );
                }
                None => md.push_str(" – | – | – | – | – |"),
            }
        }
        md.push('\n');
    }
    md.push_str(&verdict(&rows));
    md.push_str("\nPlanning times vary from run to run; everything else is deterministic. \
                 [compare.svg](compare.svg) shows every candidate's arrival window per vehicle and method, TOT* dashed.\n");
    md
}

/// The paper's direction (field TOT* below Voronoi TOT*, shorter paths), as observed.
fn verdict(rows: &[Row]) -> String {
    let by = |name: &str| rows.iter().find(|r| plan_label(r.plan) == name);
    let (Some(f), Some(v)) = (by("field"), by("voronoi")) else {
        return String::new();
    };
    let mut out = String::from(
        "\n## What this shows\n\nTOT* minimises the team's coordination cost (length and exposure, `[planner.timing] criterion`), so it can lie after the earliest time the team could make; both are listed above.\n\n",
    );
    for ((t, ft), (_, vt)) in f.tots.iter().zip(&v.tots) {
        if let (Some(ft), Some(vt)) = (ft, vt) {
            let _ = writeln!(
                out,
                "- {t}: field TOT* {ft:.1} s vs Voronoi {vt:.1} s — {} (the paper reports the field earlier: 379 s vs 408 s).",
                if ft < vt {
                    "the field is earlier, as in the paper"
                } else {
                    "the Voronoi plan is earlier here, unlike the paper"
                }
            );
        }
    }
    for ((t, fe), ve) in f
        .tots
        .iter()
        .map(|x| &x.0)
        .zip(&f.earliest)
        .zip(&v.earliest)
    {
        if let (Some(fe), Some(ve)) = (fe, ve) {
            let _ = writeln!(
                out,
                "- {t}: earliest possible arrival, field {fe:.1} s vs Voronoi {ve:.1} s — {}.",
                if fe < ve {
                    "the field can arrive earlier"
                } else {
                    "the Voronoi roadmap can arrive earlier"
                }
            );
        }
    }
    let (fl, vl) = (f.metrics.total_length_m, v.metrics.total_length_m);
    let _ = writeln!(
        out,
        "- Total path length: field {:.2} km vs Voronoi {:.2} km — {}.",
        fl / 1000.0,
        vl / 1000.0,
        if fl < vl {
            "field paths are shorter, as in the paper"
        } else {
            "Voronoi paths are shorter here"
        }
    );
    for (raw, name) in [(f, "field"), (v, "voronoi")] {
        let Some(refined) = by(&format!("{name} refined")) else {
            continue;
        };
        let (a, b) = (&raw.metrics, &refined.metrics);
        let _ = writeln!(
            out,
            "- Refined, {name}: total length {:.2} → {:.2} km ({:+.1} %), exposure {:.4} → {:.4}.",
            a.total_length_m / 1000.0,
            b.total_length_m / 1000.0,
            100.0 * (b.total_length_m / a.total_length_m - 1.0),
            a.total_exposure,
            b.total_exposure
        );
    }
    out
}

/// `compare.svg`: one panel per method, one row of candidate windows per vehicle (each
/// candidate a horizontal bar from its earliest to its latest arrival at the detection
/// circle, the chosen one thick), TOT* dashed.
pub fn compare_svg(s: &Scenario, plans: &[Plan]) -> String {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for p in plans {
        for c in &p.candidates {
            let d = s
                .vehicles()
                .iter()
                .find(|v| v.id == c.vehicle)
                .map_or(0.0, |v| v.start_s);
            lo = lo.min(d + c.window.earliest_s);
            hi = hi.max(d + c.window.latest_s);
        }
    }
    let n = s.vehicles().len();
    let mut body = String::new();
    for (col, p) in plans.iter().enumerate() {
        let mut c = Chart::new(
            (lo * 0.95, hi * 1.02),
            (-0.5, n as f64 - 0.5),
            panel_origin(0, col),
        );
        let rows: Vec<(f64, String)> = s
            .vehicles()
            .iter()
            .enumerate()
            .map(|(vi, v)| ((n - 1 - vi) as f64, v.id.to_string()))
            .collect();
        c.axes_with_rows(
            &format!("{}: candidate arrival windows", plan_label(p)),
            "arrival at the detection circle (s)",
            "vehicle (row) · candidates",
            &rows,
        );
        let chosen: Vec<usize> = p
            .teams
            .iter()
            .flat_map(|t| t.members.iter().map(|m| m.candidate))
            .collect();
        for (vi, v) in s.vehicles().iter().enumerate() {
            let own: Vec<(usize, &crate::candidates::Candidate)> = p
                .candidates
                .iter()
                .enumerate()
                .filter(|(_, c)| c.vehicle == v.id)
                .collect();
            let colour = vehicle_colour(VehicleIx(vi));
            for (k, (i, cand)) in own.iter().enumerate() {
                let y =
                    (n - 1 - vi) as f64 - 0.35 + 0.7 * (k as f64 + 0.5) / own.len().max(1) as f64;
                let width = if chosen.contains(i) { 4.0 } else { 1.5 };
                let pts = [
                    Some((v.start_s + cand.window.earliest_s, y)),
                    Some((v.start_s + cand.window.latest_s, y)),
                ];
                c.line(
                    &pts,
                    Style::line(colour, width),
                    &format!(
                        "{} {} {}: [{:.1}, {:.1}] s{}",
                        v.id,
                        cand.target,
                        cand.source,
                        v.start_s + cand.window.earliest_s,
                        v.start_s + cand.window.latest_s,
                        if chosen.contains(i) { " (flown)" } else { "" }
                    ),
                );
            }
        }
        for (row, t) in p.teams.iter().enumerate() {
            if let Some(tot) = t.tot_s {
                c.vline_at_row(
                    tot,
                    Style::line("#000", 1.2).dashed("5 3"),
                    &format!("TOT* {} {tot:.1} s", s.targets()[t.target].id),
                    row,
                );
            }
        }
        let legend: Vec<(Style, String)> = s
            .vehicles()
            .iter()
            .enumerate()
            .map(|(vi, v)| {
                (
                    Style::line(vehicle_colour(VehicleIx(vi)), 3.0),
                    v.id.to_string(),
                )
            })
            .collect();
        c.legend(&legend);
        if !p.ok() {
            c.notice(&format!("no plan: {}", p.status()));
        }
        body.push_str(&c.finish(&format!("windows-{}", plan_label(p).replace(' ', "-"))));
    }
    document(
        &format!("{}: field vs Voronoi", s.name()),
        1,
        plans.len().max(1),
        &body,
    )
}
