//! The battlefield map (`coplan show`): area with km axes, threats with critical and danger
//! rings (pop-ups dashed), targets with detection circles, vehicles with headings, obstacles,
//! and a legend. Every item is a `<g>` whose id is `<kind>-<id>`.

use super::chart::vehicle_colour;
use super::svg::{Canvas, Style};
use crate::scenario::{Scenario, Threat, Vehicle};

pub(super) const CRITICAL: Style = Style::line("#b00020", 1.0).filled("#d32f2f", 0.45);
pub(super) const DANGER: Style = Style::line("#ef6c00", 1.2).filled("#ffb74d", 0.15);
const POPUP_CRITICAL: Style = CRITICAL.dashed("6 4");
const POPUP_DANGER: Style = DANGER.dashed("6 4");
pub(super) const DETECTION: Style = Style::line("#1565c0", 1.5).dashed("3 3");
pub(super) const TARGET: Style = Style::line("#0d47a1", 1.5).filled("#1e88e5", 1.0);
const VEHICLE: Style = Style::line("#1b5e20", 1.0).filled("#43a047", 1.0);
pub(super) const OBSTACLE: Style = Style::line("#424242", 1.0).filled("#9e9e9e", 0.7);

/// Draws the scenario's battlefield as a standalone SVG document.
pub fn map_svg(scenario: &Scenario) -> String {
    let mut c = battlefield(scenario);
    c.legend(&LEGEND);
    c.finish(&format!("coplan: scenario {}", scenario.name()))
}

/// The legend rows of the battlefield.
const LEGEND: [(Style, bool, &str); 7] = [
    (CRITICAL, true, "critical area (keep out)"),
    (DANGER, true, "danger area"),
    (POPUP_DANGER, true, "pop-up threat (unknown)"),
    (DETECTION, false, "target detection circle"),
    (TARGET, true, "target"),
    (VEHICLE, true, "vehicle start, heading"),
    (OBSTACLE, true, "obstacle"),
];

/// The plan map: the battlefield, every candidate faint, each member's timed path bold in its
/// vehicle's colour, and the entry points on the detection circles.
pub fn plan_map_svg(scenario: &Scenario, plan: &crate::plan::Plan) -> String {
    let mut c = battlefield(scenario);
    c.open_group("candidates", "candidates", "every candidate path");
    for cand in &plan.candidates {
        candidate_path(&mut c, cand, FAINT);
    }
    c.close_group();
    for team in &plan.teams {
        for m in &team.members {
            let v = &scenario.vehicles()[m.vehicle];
            let colour = vehicle_colour(m.vehicle);
            let title = format!(
                "{} → {}: {} ({}), {:.2} km to entry at {:.1} m/s, arrives {:.1} s",
                v.id,
                scenario.targets()[team.target].id,
                plan.candidates[m.candidate].source,
                m.stretch.as_str(),
                m.length_to_entry_m / 1000.0,
                m.speed_mps,
                m.arrival_s
            );
            c.open_group(&format!("plan-{}", v.id), "plan", &title);
            c.polyline(&m.path.points, Style::line(colour, 3.0));
            c.dot(
                m.entry,
                5.0,
                Style::line("#000000", 1.0).filled(colour, 1.0),
            );
            c.close_group();
        }
    }
    let mut rows: Vec<(Style, bool, String)> = LEGEND
        .iter()
        .map(|(s, m, t)| (*s, *m, t.to_string()))
        .collect();
    rows.push((FAINT, false, "candidate path".into()));
    for team in &plan.teams {
        for m in &team.members {
            let colour = vehicle_colour(m.vehicle);
            rows.push((
                Style::line(colour, 3.0),
                false,
                format!("{} plan, entry ●", scenario.vehicles()[m.vehicle].id),
            ));
        }
    }
    c.legend(&rows);
    if !plan.ok() {
        c.notice(&format!("no plan: {}", plan.status()));
    }
    c.finish(&format!(
        "coplan: plan of {} ({}), {}",
        scenario.name(),
        plan.method.as_str(),
        plan.status()
    ))
}

/// Faint style of the candidates under a plan.
const FAINT: Style = Style::line("#9e9e9e", 0.8);

/// Area, obstacles, threats, targets and vehicles, without a legend.
fn battlefield(scenario: &Scenario) -> Canvas {
    let mut c = Canvas::new(*scenario.area(), 230.0);
    c.axes();
    for o in scenario.obstacles() {
        c.open_group(
            &format!("obstacle-{}", o.id),
            "obstacle",
            &format!("obstacle {}", o.id),
        );
        c.polygon(o.polygon.vertices(), OBSTACLE);
        c.close_group();
    }
    scenario
        .threats()
        .iter()
        .for_each(|t| draw_threat(&mut c, t));
    for t in scenario.targets() {
        c.open_group(
            &format!("target-{}", t.id),
            "target",
            &format!(
                "target {} (detection radius {} m)",
                t.id, t.detection_radius_m
            ),
        );
        c.circle(t.position_m, t.detection_radius_m, DETECTION);
        c.dot(t.position_m, 6.0, TARGET);
        c.label(t.position_m, 9.0, -9.0, &t.id.0);
        c.close_group();
    }
    for v in scenario.vehicles() {
        draw_vehicle(&mut c, v, initial_heading_rad(scenario, v));
    }
    c
}

fn draw_threat(c: &mut Canvas, t: &Threat) {
    let title = if t.known {
        format!(
            "threat {} (critical {} m, danger {} m)",
            t.id, t.critical_radius_m, t.danger_radius_m
        )
    } else {
        format!(
            "pop-up threat {} (critical {} m, danger {} m, appears at {} s)",
            t.id, t.critical_radius_m, t.danger_radius_m, t.appears_s
        )
    };
    let (danger, critical) = if t.known {
        (DANGER, CRITICAL)
    } else {
        (POPUP_DANGER, POPUP_CRITICAL)
    };
    labelled_threat(c, t, danger, critical, &title);
}

/// [`threat_rings`] with the threat's id at its centre.
pub(super) fn labelled_threat(
    c: &mut Canvas,
    t: &Threat,
    danger: Style,
    critical: Style,
    title: &str,
) {
    threat_rings(c, t, danger, critical, title);
    c.label(t.center_m, -8.0, 4.0, &t.id.0);
}

/// A dot and the id at every target (the overlays of the field and roadmap figures).
pub(super) fn target_markers(c: &mut Canvas, scenario: &Scenario) {
    for t in scenario.targets() {
        c.dot(t.position_m, 6.0, TARGET);
        c.label(t.position_m, 8.0, -8.0, &t.id.0);
    }
}

/// A candidate path in a `<g id="candidate-VEHICLE-TARGET-SOURCE">` with its length and
/// exposure as the hover title (shared by the field and roadmap figures).
pub(super) fn candidate_path(c: &mut Canvas, cand: &crate::candidates::Candidate, style: Style) {
    let id = format!("candidate-{}-{}-{}", cand.vehicle, cand.target, cand.source);
    let title = format!(
        "{} {} → {}: {:.2} km, exposure {:.4}",
        cand.source,
        cand.vehicle,
        cand.target,
        cand.length_m / 1000.0,
        cand.exposure
    );
    if let Some(r) = cand.refinement.as_ref().filter(|r| !r.seed_kept) {
        let seed_title = format!(
            "seed of {}: {:.2} km, exposure {:.4}",
            cand.source,
            r.seed_length_m / 1000.0,
            r.seed_exposure
        );
        c.open_group(&format!("seed-{id}"), "seed", &seed_title);
        c.polyline(&r.seed_path_m.points, seed_style(style));
        c.close_group();
    }
    c.open_group(&id, "candidate", &title);
    c.polyline(&cand.path.points, style);
    c.close_group();
}

/// Whether any of `candidates` was refined away from its seed (its seed is drawn).
pub(super) fn any_refined(candidates: &[crate::candidates::Candidate]) -> bool {
    candidates
        .iter()
        .any(|c| c.refinement.as_ref().is_some_and(|r| !r.seed_kept))
}

/// The style a refined candidate's seed is drawn in: its candidate's colour, thin and dotted.
pub(super) const fn seed_style(candidate: Style) -> Style {
    Style::line(candidate.stroke, 0.8).dashed("2 3")
}

/// A threat's danger and critical rings in a `<g id="threat-ID">` (shared by every figure).
pub(super) fn threat_rings(
    c: &mut Canvas,
    t: &Threat,
    danger: Style,
    critical: Style,
    title: &str,
) {
    let class = if t.known { "threat" } else { "threat popup" };
    c.open_group(&format!("threat-{}", t.id), class, title);
    c.circle(t.center_m, t.danger_radius_m, danger);
    c.circle(t.center_m, t.critical_radius_m, critical);
    c.close_group();
}

fn draw_vehicle(c: &mut Canvas, v: &Vehicle, heading_rad: f64) {
    c.open_group(
        &format!("vehicle-{}", v.id),
        "vehicle",
        &format!(
            "vehicle {} ({}–{} m/s)",
            v.id, v.speed_mps.min, v.speed_mps.max
        ),
    );
    c.arrow(v.start_m, heading_rad, 16.0, VEHICLE);
    c.label(v.start_m, 10.0, 14.0, &v.id.0);
    c.close_group();
}

/// The vehicle's heading, or (when the file gives none) the bearing of the nearest target.
fn initial_heading_rad(scenario: &Scenario, v: &Vehicle) -> f64 {
    if let Some(deg) = v.heading_deg {
        return deg.to_radians();
    }
    let nearest = scenario.targets().iter().min_by(|a, b| {
        a.position_m
            .distance(v.start_m)
            .total_cmp(&b.position_m.distance(v.start_m))
    });
    nearest.map_or(0.0, |t| {
        let d = t.position_m - v.start_m;
        d.y.atan2(d.x)
    })
}
