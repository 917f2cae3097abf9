//! `tot.svg`: per team, each member's coordination function φ_i(θ) with the team's Σφ,
//! TOT* and the two runner-up times marked (paper Fig. 11(b), 12(d), 18), and each
//! member's remaining distance to its entry point against time (Fig. 11(c), 12(e)).

use super::chart::{Chart, document, panel_origin, vehicle_colour};
use super::svg::Style;
use crate::plan::Plan;
use crate::scenario::{Scenario, TotCriterion};
use crate::timing::{TimedTeam, coordination_cost};

/// Samples of each coordination function.
const SAMPLES: usize = 400;

/// The figure of every timed team (one row per team).
pub fn tot_svg(scenario: &Scenario, plan: &Plan) -> String {
    let mut body = String::new();
    for (row, team) in plan.teams.iter().enumerate() {
        body.push_str(&coordination_panel(scenario, team, row));
        body.push_str(&distance_panel(scenario, team, row));
    }
    if plan.teams.is_empty() {
        let mut c = Chart::new((0.0, 1.0), (0.0, 1.0), panel_origin(0, 0));
        c.notice(&format!("no team to time: {}", plan.status()));
        body.push_str(&c.finish("no-teams"));
    }
    let title = format!(
        "{}: time over target ({})",
        scenario.name(),
        plan.method.as_str()
    );
    document(&title, plan.teams.len().max(1), 2, &body)
}

/// θ range covering every member's windows.
fn theta_range(team: &TimedTeam) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for m in &team.coordination {
        for p in &m.paths {
            lo = lo.min(m.depart_s + p.length_m / m.v_max);
            hi = hi.max(m.depart_s + p.length_m / m.v_min);
        }
    }
    if let Some(t) = team.tot_s {
        hi = hi.max(t * 1.05);
    }
    let pad = 0.05 * (hi - lo).max(1.0);
    (lo - pad, hi + pad)
}

fn coordination_panel(scenario: &Scenario, team: &TimedTeam, row: usize) -> String {
    let (lo, hi) = theta_range(team);
    let thetas: Vec<f64> = (0..=SAMPLES)
        .map(|i| lo + (hi - lo) * i as f64 / SAMPLES as f64)
        .collect();
    let w = team.exposure_weight;
    let curves: Vec<Vec<Option<(f64, f64)>>> = team
        .coordination
        .iter()
        .map(|m| {
            thetas
                .iter()
                .map(|&th| coordination_cost(m, w, th).map(|c| (th, c.1 / 1000.0)))
                .collect()
        })
        .collect();
    let sum: Vec<Option<(f64, f64)>> = thetas
        .iter()
        .enumerate()
        .map(|(i, &th)| {
            curves
                .iter()
                .map(|c| c[i].map(|p| p.1))
                .sum::<Option<f64>>()
                .map(|v| (th, v))
        })
        .collect();
    let ys = curves.iter().chain([&sum]).flatten().flatten().map(|p| p.1);
    let yhi = ys.fold(f64::NEG_INFINITY, f64::max);
    let target = &scenario.targets()[team.target].id;
    let mut c = Chart::new((lo, hi), (0.0, yhi * 1.08 + 1e-9), panel_origin(row, 0));
    c.axes(
        &format!("{target}: coordination functions{}", tot_note(team)),
        "time over target θ (s)",
        "cost φ (km-equivalent)",
    );
    let mut legend = Vec::new();
    for (k, curve) in curves.iter().enumerate() {
        let id = &scenario.vehicles()[team.vehicles[k]].id;
        let style = Style::line(vehicle_colour(team.vehicles[k]), 1.8);
        c.line(curve, style, &format!("φ of {id}"));
        legend.push((style, format!("φ {id}")));
    }
    let sum_style = Style::line("black", 1.2).dashed("5 3");
    c.line(&sum, sum_style, "Σφ of the team");
    legend.push((sum_style, "Σφ".to_string()));
    if let Some(t) = team.tot_s {
        c.vline(t, Style::line("#555", 1.0).dashed("2 2"), "");
    }
    if let Some(why) = team.tot.as_ref().filter(|w| !w.runners_up.is_empty()) {
        let style = Style::line("#999", 1.0).dashed("1 4");
        // Labelled on rows of their own: a runner-up is often a few seconds from TOT*.
        for (k, &(t, value)) in why.runners_up.iter().enumerate() {
            let label = format!("runner-up {}: {t:.1} s, {:.3}", k + 1, value / 1000.0);
            c.vline_at_row(t, style, &label, k + 1);
        }
        legend.push((style, "runner-ups".to_string()));
    }
    c.legend(&legend);
    c.finish(&format!("coordination-{target}"))
}

fn distance_panel(scenario: &Scenario, team: &TimedTeam, row: usize) -> String {
    let target = &scenario.targets()[team.target].id;
    let t_hi = team.members.iter().map(|m| m.arrival_s).fold(1.0, f64::max);
    let d_hi = team
        .members
        .iter()
        .map(|m| m.length_to_entry_m / 1000.0)
        .fold(1.0, f64::max);
    let mut c = Chart::new((0.0, t_hi * 1.05), (0.0, d_hi * 1.08), panel_origin(row, 1));
    c.axes(
        &format!("{target}: distance to the entry point{}", tot_note(team)),
        "time (s)",
        "distance along the path (km)",
    );
    let mut legend = Vec::new();
    for m in &team.members {
        let v = &scenario.vehicles()[m.vehicle];
        let style = Style::line(vehicle_colour(m.vehicle), 1.8);
        let pts = [
            Some((v.start_s, m.length_to_entry_m / 1000.0)),
            Some((m.arrival_s, 0.0)),
        ];
        c.line(
            &pts,
            style,
            &format!(
                "{} at {:.1} m/s, arrives {:.1} s",
                v.id, m.speed_mps, m.arrival_s
            ),
        );
        c.dot(m.arrival_s, 0.0, style, &format!("{} arrives", v.id));
        legend.push((style, format!("{} {:.1} m/s", v.id, m.speed_mps)));
    }
    if let Some(t) = team.tot_s {
        c.vline(t, Style::line("#555", 1.0).dashed("2 2"), "");
    }
    c.legend(&legend);
    c.finish(&format!("distance-{target}"))
}

/// ", TOT* = … s (dotted)" for a timed team.
fn tot_note(team: &TimedTeam) -> String {
    team.tot_s
        .map_or(String::new(), |t| format!(", TOT* = {t:.1} s (dotted)"))
}

/// The criterion TOT* minimises, as the reports name it: `Σφ`, `max φ`, `θ`.
pub fn criterion_symbol(scenario: &Scenario) -> &'static str {
    match scenario.planner().timing.criterion {
        TotCriterion::Sum => "Σφ",
        TotCriterion::Max => "max φ",
        TotCriterion::Earliest => "θ",
    }
}

/// One sentence on why TOT* is where it is: the criterion at its minimum over the
/// candidates, the times examined and the two runner-ups with their values and the
/// difference (costs in km-equivalent, times in s), and where TOT* moved when matched again
/// on the chosen paths; `None` for a team that was not timed.
pub fn tot_explained_text(scenario: &Scenario, team: &TimedTeam) -> Option<String> {
    let (tot, why) = (team.tot_s?, team.tot.as_ref()?);
    let symbol = criterion_symbol(scenario);
    let scale = |v: f64| match scenario.planner().timing.criterion {
        TotCriterion::Earliest => v,
        _ => v / 1000.0,
    };
    let runners: Vec<String> = why
        .runners_up
        .iter()
        .map(|&(t, v)| {
            format!(
                "{t:.1} s ({symbol} {:.4}, {:+.4})",
                scale(v),
                scale(v) - scale(why.value)
            )
        })
        .collect();
    let moved = if (why.tot_s - tot).abs() > 1e-6 {
        format!(
            " Matched again on the chosen paths to their entry points, TOT* moved to {tot:.1} s."
        )
    } else {
        String::new()
    };
    Some(format!(
        "{:.1} s minimises {symbol} = {:.4} over the candidates' coordination functions ({} times examined: every path's window opening); runner-ups: {}.{moved}",
        why.tot_s,
        scale(why.value),
        why.examined,
        if runners.is_empty() {
            "none (no other time suits every member)".to_string()
        } else {
            runners.join(", ")
        }
    ))
}

/// A member's reachable arrival window, `[earliest, latest] s` (`[earliest, ∞) s` when its
/// paths may be stretched).
pub fn window_text(window: (f64, Option<f64>)) -> String {
    match window.1 {
        Some(latest) => format!("[{:.1}, {latest:.1}] s", window.0),
        None => format!("[{:.1}, ∞) s", window.0),
    }
}
