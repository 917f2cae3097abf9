//! `coplan objectives`: every assignment objective on one candidate table, side by side
//! (`objectives.md`, `objectives.json`, `objectives.svg`), in physical units.

use super::chart::{Chart, PANEL, SERIES, document, panel_origin, vehicle_colour};
use super::map::{CRITICAL, DETECTION, OBSTACLE};
use super::plan_json::{pretty_json, with_provenance};
use super::svg::Style;
use crate::assign::AssignStatus;
use crate::geom::Point;
use crate::objectives::{Aggregate, Comparison, MEASURES, Run};
use crate::scenario::Scenario;
use serde_json::{Value, json};
use std::fmt::Write;

/// `T1: U1 U2 U3; T2: U4` — who attacks what, from the timed teams (or the assignment when
/// timing did not run).
fn who_attacks_what(s: &Scenario, r: &Run) -> String {
    let teams: Vec<String> = r
        .metrics
        .teams
        .iter()
        .map(|t| {
            let members: Vec<&str> = t.members.iter().map(|m| m.vehicle.as_str()).collect();
            format!("{}: {}", t.target, members.join(" "))
        })
        .collect();
    if teams.is_empty() {
        let sent = r.assignment.chosen.iter().flatten().count();
        return format!("{sent} of {} sent, not timed", s.vehicles().len());
    }
    teams.join("; ")
}

/// One cell per team, `T1: …, T2: …`, or `–` without teams.
fn per_team(r: &Run, cell: impl Fn(&crate::metrics::TeamMetrics) -> String) -> String {
    let t: Vec<String> = r
        .metrics
        .teams
        .iter()
        .map(|t| format!("{}: {}", t.target, cell(t)))
        .collect();
    if t.is_empty() {
        "–".into()
    } else {
        t.join(", ")
    }
}

/// `T1: 3, T2: 2` — the team sizes.
fn team_sizes(r: &Run) -> String {
    per_team(r, |t| t.members.len().to_string())
}

/// `T1: 339.4, T2: –` — TOT* per team, s.
fn tots(r: &Run) -> String {
    per_team(r, |t| t.tot_s.map_or("–".into(), |v| format!("{v:.1}")))
}

fn status(r: &Run) -> String {
    let a = r.assignment.status.as_str();
    let timed = r
        .teams
        .iter()
        .find(|t| t.status != crate::timing::TeamStatus::Ok)
        .map(|t| format!(", timing {}", t.status.as_str()))
        .unwrap_or_default();
    format!("{a}{timed}")
}

/// `objectives.md`: one table of every objective, the satisficing scale, and what to read.
pub fn objectives_md(s: &Scenario, c: &Comparison) -> String {
    let w = &s.planner().assign.weights;
    let mut md = format!(
        "# Objectives: {}\n\nEvery assignment objective on the same candidate table ({} candidates), each answer timed by the same timing stage{}. \
         Lengths are whole paths (start to target), exposure the time integral of Eq. 1 at the flown speed (s·km⁻⁴), \
         TOT* the time over target per team, the arrival spread the latest minus the earliest member arrival in a team. \
         Weights: length {}, exposure {}, vehicles per target {}, targets attacked {}; λ = {}.\n\n",
        s.name(),
        c.candidates,
        if s.planner().timing.keep_assigned_paths {
            " on the paths the assignment chose (`keep_assigned_paths`)"
        } else {
            " (which may fly another of a member's candidates: see plan reports)"
        },
        w.length,
        w.exposure,
        w.vehicles,
        w.targets,
        s.planner().lambda
    );
    md.push_str("| objective | who attacks what | team sizes | TOT* (s) | total length (km) | worst length (km) | total exposure | worst exposure | arrival spread (s) | status | objective value | bound | gap | nodes | wall (ms) |\n|---|---|---|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|\n");
    for r in &c.runs {
        let m = &r.metrics;
        let solved = r.assignment.chosen.iter().any(Option::is_some);
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {:.2} | {:.2} | {:.4} | {:.4} | {:.2} | {} | {} | {} | {} | {} | {:.1} |",
            r.kind.label(),
            who_attacks_what(s, r),
            team_sizes(r),
            tots(r),
            m.total_length_m / 1000.0,
            m.worst_length_m / 1000.0,
            m.total_exposure,
            m.worst_exposure,
            m.arrival_spread_s,
            status(r),
            if solved {
                format!("{:.6}", r.assignment.objective)
            } else {
                "–".into()
            },
            if solved {
                format!("{:.6}", r.assignment.bound)
            } else {
                "–".into()
            },
            if solved {
                super::gap_text(r.assignment.gap)
            } else {
                "–".into()
            },
            r.assignment.nodes,
            r.assignment.wall_ms
        );
    }
    md.push_str(&satisficing_md(c));
    md.push_str(
        "\nEach objective's value is in its own units (docs/objectives.md): the weighted sum and \
         satisficing are R − A, the min-max objectives the largest normalised length or earliest \
         arrival plus their other terms; compare objectives by the physical columns. Wall times \
         vary from run to run; everything else is deterministic. [objectives.svg](objectives.svg) \
         draws the main metrics and each objective's assignment.\n",
    );
    md
}

/// The satisficing scale in the instance's units.
fn satisficing_md(c: &Comparison) -> String {
    let sc = &c.scale;
    let mut md = String::from("\n## Satisficing\n\n");
    let Some(t) = sc.at_weighted else {
        md.push_str(
            "The weighted objective has no optimum here, so there is no satisficing scale.\n",
        );
        return md;
    };
    let _ = writeln!(
        md,
        "Acceptability A is the reward side of the weighted objective (targets attacked by priority, and the diminishing vehicle slots 1 + 1/2 + … + 1/n per team); \
         rejectability R the cost side: Σ over the chosen paths of w_length·L / {:.2} km + w_exposure·E / {:.4} s·km⁻⁴ \
         (each over the largest option of this table). Satisficing asks A ≥ q·R: every unit of normalised cost must buy q units of reward.\n",
        sc.length_scale_m / 1000.0,
        sc.exposure_scale
    );
    let _ = writeln!(
        md,
        "- at the weighted optimum: A = {:.6}, R = {:.6}, so q_w = A/R = {}; at or below q_w satisficing gives the weighted answer.",
        t.acceptability,
        t.rejectability,
        sc.q_weighted.map_or("∞".into(), |q| format!("{q:.6}"))
    );
    let _ = writeln!(
        md,
        "- the largest q any assignment meets: q_max = {} (Dinkelbach's method, each step a weighted MILP solved to optimality); above it no assignment is acceptable.",
        sc.q_max
            .map_or("unbounded or not found".into(), |q| format!("{q:.6}"))
    );
    for q in &c.infeasible_q {
        let _ = writeln!(
            md,
            "- q = {q:.6} is infeasible: no assignment has A ≥ q·R{}.",
            sc.q_max.map_or(String::new(), |m| format!(
                "; the largest feasible q is {m:.6}"
            ))
        );
    }
    md
}

fn run_json(s: &Scenario, r: &Run) -> Value {
    let a = &r.assignment;
    let chosen: Vec<Value> = a
        .chosen
        .iter()
        .enumerate()
        .map(|(v, c)| {
            json!({
                "vehicle": s.vehicles()[v].id.to_string(),
                "option": c,
            })
        })
        .collect();
    json!({
        "objective": r.kind.label(),
        "assign_options": r.options,
        "status": a.status.as_str(),
        "timed": r.ok(),
        "value": finite(a.objective),
        "bound": finite(a.bound),
        "gap": finite(a.gap),
        "nodes": a.nodes,
        "lp_iterations": a.lp_iterations,
        "unresolved_nodes": a.unresolved,
        "acceptability": r.terms.acceptability,
        "rejectability": r.terms.rejectability,
        "chosen": chosen,
        "metrics": r.metrics,
    })
}

fn finite(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

/// `objectives.json`: every run with its options, status, statistics, the chosen option per
/// vehicle (the index in `plan.json`'s candidate table of the same method) and its metrics;
/// the satisficing scale; wall times under `timings_ms` (the only part that varies).
pub fn objectives_json(s: &Scenario, c: &Comparison) -> String {
    let sc = &c.scale;
    let timings: serde_json::Map<String, Value> = c
        .runs
        .iter()
        .map(|r| (r.kind.label(), json!(r.assignment.wall_ms)))
        .collect();
    let v = json!({
        "scenario": s.name(),
        "candidates": c.candidates,
        "runs": c.runs.iter().map(|r| run_json(s, r)).collect::<Vec<_>>(),
        "satisficing": {
            "acceptability_at_weighted": sc.at_weighted.map(|t| t.acceptability),
            "rejectability_at_weighted": sc.at_weighted.map(|t| t.rejectability),
            "q_weighted": sc.q_weighted,
            "q_max": sc.q_max,
            "length_scale_m": sc.length_scale_m,
            "exposure_scale": sc.exposure_scale,
            "infeasible_q": c.infeasible_q,
        },
        "timings_ms": timings,
    });
    let v = with_provenance(s, v);
    pretty_json(&v)
}

/// The main metrics of each run, one horizontal-bar panel per metric.
const BARS: [(&str, &str); 4] = [
    ("total length", "km"),
    ("worst length", "km"),
    ("total exposure", "s·km⁻⁴"),
    ("latest TOT*", "s"),
];

fn bar_value(r: &Run, metric: usize) -> Option<f64> {
    let m = &r.metrics;
    if m.teams.is_empty() {
        return None;
    }
    match metric {
        0 => Some(m.total_length_m / 1000.0),
        1 => Some(m.worst_length_m / 1000.0),
        2 => Some(m.total_exposure),
        _ => m.latest_tot_s,
    }
}

/// Maps of the assignments per row of the figure.
const MAPS_PER_ROW: usize = 4;

/// `objectives.svg`: a bar panel per main metric (a bar per objective), then each
/// objective's flown assignment drawn small on the battlefield.
pub fn objectives_svg(s: &Scenario, c: &Comparison) -> String {
    let mut body = String::new();
    let names: Vec<(f64, String)> = c
        .runs
        .iter()
        .enumerate()
        .map(|(i, r)| (i as f64, r.kind.short_label()))
        .collect();
    for (k, (title, unit)) in BARS.iter().enumerate() {
        let values: Vec<Option<f64>> = c.runs.iter().map(|r| bar_value(r, k)).collect();
        let top = values.iter().flatten().fold(0.0, |m: f64, &v| m.max(v));
        let rows = c.runs.len().max(1) as f64;
        let mut chart = Chart::new((0.0, top * 1.05), (-0.7, rows - 0.3), panel_origin(0, k));
        chart.axes_with_rows(title, unit, "", &names);
        for (i, v) in values.iter().enumerate() {
            let colour = SERIES[i % SERIES.len()];
            match v {
                Some(v) => {
                    let pts = [Some((0.0, i as f64)), Some((*v, i as f64))];
                    chart.line(
                        &pts,
                        Style::line(colour, 14.0),
                        &format!("{}: {v:.4} {unit}", c.runs[i].kind.label()),
                    );
                }
                None => chart.dot(0.0, i as f64, Style::line(colour, 1.0), "not timed"),
            }
        }
        body.push_str(&chart.finish(&format!("bars-{k}")));
    }
    for (i, r) in c.runs.iter().enumerate() {
        let (row, col) = (1 + i / MAPS_PER_ROW, i % MAPS_PER_ROW);
        body.push_str(&small_map(s, r, panel_origin(row, col), i));
    }
    let map_rows = c.runs.len().div_ceil(MAPS_PER_ROW);
    document(
        &format!("coplan objectives: {}", s.name()),
        1 + map_rows,
        MAPS_PER_ROW.max(BARS.len()),
        &body,
    )
}

/// One objective's flown paths on the battlefield, at the panel's scale (the area widened to
/// the panel's aspect so that circles stay round).
fn small_map(s: &Scenario, r: &Run, origin: (f64, f64), i: usize) -> String {
    let area = s.area();
    let (w, h) = (area.width(), area.max_m.y - area.min_m.y);
    let aspect = PANEL.0 / PANEL.1;
    let (half_w, half_h) = if w / h > aspect {
        (w / 2.0, w / aspect / 2.0)
    } else {
        (h * aspect / 2.0, h / 2.0)
    };
    let mid = Point::new(
        (area.min_m.x + area.max_m.x) / 2.0,
        (area.min_m.y + area.max_m.y) / 2.0,
    );
    let km = |v: f64| v / 1000.0;
    let mut chart = Chart::new(
        (km(mid.x - half_w), km(mid.x + half_w)),
        (km(mid.y - half_h), km(mid.y + half_h)),
        origin,
    );
    chart.axes(&r.kind.label(), "x (km)", "y (km)");
    let ring = |c: Point, radius: f64| -> Vec<Option<(f64, f64)>> {
        (0..=48)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 48.0;
                Some((km(c.x + radius * a.cos()), km(c.y + radius * a.sin())))
            })
            .collect()
    };
    for t in s.known_threats() {
        chart.line(
            &ring(t.center_m, t.critical_radius_m),
            CRITICAL,
            &t.id.to_string(),
        );
    }
    for o in s.obstacles() {
        let mut pts: Vec<Option<(f64, f64)>> = o
            .polygon
            .vertices()
            .iter()
            .map(|p| Some((km(p.x), km(p.y))))
            .collect();
        pts.push(pts.first().copied().flatten());
        chart.line(&pts, OBSTACLE, "obstacle");
    }
    for t in s.targets() {
        let c = t.detection_circle();
        chart.line(&ring(c.center, c.radius), DETECTION, &t.id.to_string());
    }
    for team in &r.teams {
        for m in &team.members {
            let pts: Vec<Option<(f64, f64)>> = m
                .path
                .points
                .iter()
                .map(|p| Some((km(p.x), km(p.y))))
                .collect();
            let id = &s.vehicles()[m.vehicle].id;
            chart.line(
                &pts,
                Style::line(vehicle_colour(m.vehicle), 2.0),
                &format!("{id} → {}", s.targets()[team.target].id),
            );
        }
    }
    if r.teams.is_empty() {
        chart.notice(if r.assignment.status == AssignStatus::Infeasible {
            "infeasible: no assignment meets this objective's rows"
        } else {
            "not assigned or not timed"
        });
    }
    chart.finish(&format!("map-{i}"))
}

/// `objectives-summary.md`: each objective over the instances of a folder — the mean and
/// 95 % interval of each measure, the share of instances where it is best, and the paired
/// difference against the weighted objective.
pub fn aggregate_md(title: &str, a: &Aggregate) -> String {
    let mut md = format!(
        "# Objectives over {} instances: {title}\n\nEach instance: every objective on its own candidate table, timed by the same timing stage \
         (as `coplan objectives` on one file); satisficing at the instance's largest feasible level q_max. \
         Only instances where every objective was assigned and timed count ({} left out). \
         Means with their 95 % intervals (Student's t); \"best\" is the share of instances where the objective has the smallest value of the measure \
         (ties count for each objective tied); \"vs weighted\" the mean paired difference against the weighted objective, instance by instance.\n\n",
        a.instances.len(),
        a.skipped.len()
    );
    md.push_str("| objective |");
    for (name, unit) in MEASURES {
        let _ = write!(md, " {name} ({unit}) | best | vs weighted |");
    }
    md.push_str("\n|---|");
    md.push_str(&"---:|---:|---:|".repeat(MEASURES.len()));
    md.push('\n');
    for o in &a.objectives {
        let _ = write!(md, "| {} |", o.objective);
        for k in 0..MEASURES.len() {
            let (m, d) = (o.mean[k], o.vs_weighted[k]);
            let _ = write!(
                md,
                " {:.2} ± {:.2} | {:.0} % | {:+.2} ± {:.2} |",
                m.mean,
                m.half_width,
                100.0 * o.best_share[k],
                d.mean,
                d.half_width
            );
        }
        md.push('\n');
    }
    if !a.skipped.is_empty() {
        md.push_str("\nLeft out:\n\n");
        for (name, why) in &a.skipped {
            let _ = writeln!(md, "- {name}: {why}");
        }
    }
    md
}

/// `objectives-summary.json`.
pub fn aggregate_json(a: &Aggregate) -> String {
    let v = json!({
        "coplan_version": env!("CARGO_PKG_VERSION"),
        "measures": MEASURES.iter().map(|(n, u)| json!({"name": n, "unit": u})).collect::<Vec<_>>(),
        "aggregate": a,
    });
    pretty_json(&v)
}

/// `objectives-summary.svg`: a panel per measure, each objective's mean as a bar with its
/// 95 % interval as a whisker.
pub fn aggregate_svg(title: &str, a: &Aggregate) -> String {
    let names: Vec<(f64, String)> = a
        .objectives
        .iter()
        .enumerate()
        .map(|(i, o)| {
            (
                i as f64,
                o.objective
                    .replace("minmax-", "mm-")
                    .replace("satisficing", "sat"),
            )
        })
        .collect();
    let mut body = String::new();
    for (k, (name, unit)) in MEASURES.iter().enumerate() {
        let top = a
            .objectives
            .iter()
            .map(|o| o.mean[k].mean + o.mean[k].half_width)
            .fold(0.0, f64::max);
        let bottom = a
            .objectives
            .iter()
            .map(|o| o.mean[k].mean - o.mean[k].half_width)
            .fold(0.0, f64::min);
        let top = if top > 0.0 { top * 1.05 } else { 1.0 };
        let rows = a.objectives.len().max(1) as f64;
        let mut chart = Chart::new(
            (bottom * 1.05, top),
            (-0.7, rows - 0.3),
            panel_origin(k / 3, k % 3),
        );
        chart.axes_with_rows(name, unit, "", &names);
        for (i, o) in a.objectives.iter().enumerate() {
            let (m, y) = (o.mean[k], i as f64);
            let colour = SERIES[i % SERIES.len()];
            chart.line(
                &[Some((0.0, y)), Some((m.mean, y))],
                Style::line(colour, 14.0),
                &format!(
                    "{}: {:.3} ± {:.3} {unit}",
                    o.objective, m.mean, m.half_width
                ),
            );
            chart.line(
                &[
                    Some((m.mean - m.half_width, y)),
                    Some((m.mean + m.half_width, y)),
                ],
                Style::line("#000", 1.5),
                "95 % interval",
            );
        }
        body.push_str(&chart.finish(&format!("measure-{k}")));
    }
    document(&format!("objectives over instances: {title}"), 2, 3, &body)
}
