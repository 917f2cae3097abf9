//! The simulation's files: `sim.json` per the contract (tracks, events, team arrivals),
//! `sim.md` (timeline, arrivals, clearances, replanning wall times), `sim.svg` (initial and
//! flown paths, detection points and ranges, pop-up danger areas; paper Fig. 13–14) and
//! `sim-anim.svg` (the flight animated).

use super::chart::vehicle_colour;
use super::map::{CRITICAL, DANGER, DETECTION, OBSTACLE, TARGET};
use super::plan_json::pretty_json;
use super::svg::{Canvas, Style};
use crate::geom::{Polyline, smoothness};
use crate::scenario::{Scenario, ThreatIx, VehicleIx};
use crate::sim::{EventKind, Flight, Phase, Simulation};
use serde_json::{Map, Value, json};
use std::fmt::Write;

/// `sim.json`: everything except `wall_ms` (in events and `timings_ms`) is deterministic.
pub fn sim_json(s: &Scenario, sim: &Simulation) -> String {
    let vid = |v: VehicleIx| s.vehicles()[v].id.to_string();
    let tracks: Vec<Value> = sim
        .flights
        .iter()
        .filter(|f| f.phase != Phase::Idle)
        .map(|f| {
            json!({
                "vehicle": vid(f.vehicle),
                "t_s": f.t_s,
                "xy_m": f.xy_m,
                "target": f.target.map(|t| s.targets()[t].id.to_string()),
                "arrival_s": f.arrival_s,
                "phase": phase_name(f.phase),
                "cross_track_rms_m": f.cross_track().rms_m(),
                "cross_track_max_m": f.cross_track().max_m,
                "flown_max_curvature_per_km": smoothness(&Polyline::new(f.xy_m.clone())).max_curvature_per_km,
            })
        })
        .collect();
    let events: Vec<Value> = sim
        .events
        .iter()
        .map(|e| event_json(s, e.t_s, &e.kind))
        .collect();
    let teams: Vec<Value> = sim
        .teams
        .iter()
        .map(|t| {
            let arrivals: Map<String, Value> = t
                .members
                .iter()
                .filter_map(|&m| Some((vid(m), json!(sim.flights[m].arrival_s?))))
                .collect();
            json!({
                "target": s.targets()[t.target].id.to_string(),
                "tot_s": t.tot_s,
                "arrivals_s": arrivals,
            })
        })
        .collect();
    let clearance: Map<String, Value> = s
        .threats()
        .iter()
        .zip(&sim.min_clearance_m)
        .map(|(t, c)| (t.id.to_string(), json!(c)))
        .collect();
    pretty_json(&super::plan_json::with_provenance(
        s,
        json!({
            "scenario": s.name(),
            "method": sim.method.as_str(),
            "status": sim.status.to_string(),
            "dt_s": sim.dt_s,
            "tracks": tracks,
            "events": events,
            "teams": teams,
            "min_clearance_m": clearance,
            "solver_log": sim.solver_log,
            "timings_ms": { "simulation": sim.wall_ms },
            "archive": {
                "scenario_name": s.name(),
                "scenario": s.file(),
                "simulation": sim,
            },
        }),
    ))
}

/// The scenario and the simulation archived in the text of a `sim.json`, to render its files
/// again without flying ([`crate::report::sim_files`] gives the same bytes).
pub fn read_sim(text: &str) -> Result<(Scenario, Simulation), String> {
    super::plan_json::read_archive(text, "sim.json", "simulate")
}

fn phase_name(p: Phase) -> &'static str {
    match p {
        Phase::Idle => "idle",
        Phase::Flying => "flying",
        Phase::Arrived => "arrived",
        Phase::Returned => "returned",
        Phase::DroppedOut => "dropped_out",
    }
}

fn event_json(s: &Scenario, t_s: f64, e: &EventKind) -> Value {
    let vid = |v: &VehicleIx| s.vehicles()[*v].id.to_string();
    let tid = |t: &ThreatIx| s.threats()[*t].id.to_string();
    let mut v = json!({ "t_s": t_s, "kind": e.name() });
    let o = v.as_object_mut().expect("an object");
    match e {
        EventKind::PopupDetected {
            vehicle,
            threat,
            range_m,
        } => {
            o.insert("vehicle".into(), json!(vid(vehicle)));
            o.insert("threat".into(), json!(tid(threat)));
            o.insert("range_m".into(), json!(range_m));
        }
        EventKind::PopupEstimated {
            threat,
            samples,
            critical_radius_m,
            danger_radius_m,
        } => {
            o.insert("threat".into(), json!(tid(threat)));
            o.insert("samples".into(), json!(samples));
            o.insert("critical_radius_m".into(), json!(critical_radius_m));
            o.insert("danger_radius_m".into(), json!(danger_radius_m));
        }
        EventKind::DangerCheck { threat, vehicles } => {
            o.insert("threat".into(), json!(tid(threat)));
            o.insert(
                "vehicles".into(),
                json!(vehicles.iter().map(vid).collect::<Vec<_>>()),
            );
        }
        EventKind::NoReplanNeeded { threat } => {
            o.insert("threat".into(), json!(tid(threat)));
        }
        EventKind::Replanned {
            vehicles,
            strategy,
            wall_ms,
            tot_s,
        } => {
            o.insert(
                "vehicles".into(),
                json!(vehicles.iter().map(vid).collect::<Vec<_>>()),
            );
            o.insert("strategy".into(), json!(strategy.to_string()));
            o.insert("wall_ms".into(), json!(wall_ms));
            let tots: Map<String, Value> = tot_s
                .iter()
                .map(|(t, v)| (s.targets()[*t].id.to_string(), json!(v)))
                .collect();
            o.insert("tot_s".into(), Value::Object(tots));
        }
        EventKind::Arrived { vehicle, target } => {
            o.insert("vehicle".into(), json!(vid(vehicle)));
            o.insert("target".into(), json!(s.targets()[*target].id.to_string()));
        }
        EventKind::Returned { vehicle, reason } => {
            o.insert("vehicle".into(), json!(vid(vehicle)));
            o.insert("reason".into(), json!(reason));
        }
        EventKind::DroppedOut { vehicle } => {
            o.insert("vehicle".into(), json!(vid(vehicle)));
        }
    }
    v
}

/// One event in words, with the vehicles', threats' and targets' ids (the timeline of
/// `sim.md` and of `coplan simulate`'s console).
pub fn event_text(s: &Scenario, kind: &EventKind) -> String {
    let vid = |v: VehicleIx| s.vehicles()[v].id.to_string();
    let vids = |vs: &[VehicleIx]| vs.iter().map(|&v| vid(v)).collect::<Vec<_>>().join(", ");
    match kind {
        EventKind::PopupDetected {
            vehicle,
            threat,
            range_m,
        } => format!(
            "{} detects pop-up threat {} at {:.0} m",
            vid(*vehicle),
            s.threats()[*threat].id,
            range_m
        ),
        EventKind::PopupEstimated {
            threat,
            samples,
            critical_radius_m,
            danger_radius_m,
        } => format!(
            "estimate for {} from {samples} power samples: critical radius {critical_radius_m:.0} m, danger radius {danger_radius_m:.0} m",
            s.threats()[*threat].id
        ),
        EventKind::DangerCheck { threat, vehicles } => format!(
            "danger check for {}: {}",
            s.threats()[*threat].id,
            if vehicles.is_empty() {
                "no path enters its danger area".to_string()
            } else {
                format!("{} enter(s) its danger area", vids(vehicles))
            }
        ),
        EventKind::NoReplanNeeded { threat } => format!(
            "no path enters the danger area of {}: no replanning",
            s.threats()[*threat].id
        ),
        EventKind::Replanned {
            vehicles,
            strategy,
            tot_s,
            ..
        } => format!(
            "replanned {} by {}; TOT* {}",
            vids(vehicles),
            strategy,
            tot_s
                .iter()
                .map(|(t, v)| format!("{} {v:.1} s", s.targets()[*t].id))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        EventKind::Arrived { vehicle, target } => format!(
            "{} reaches the detection circle of {}",
            vid(*vehicle),
            s.targets()[*target].id
        ),
        EventKind::Returned { vehicle, reason } => {
            format!("{} returns: {reason}", vid(*vehicle))
        }
        EventKind::DroppedOut { vehicle } => format!("{} drops out", vid(*vehicle)),
    }
}

/// `sim.md`: the timeline, each vehicle's arrival, the smallest clearance from every
/// critical area (pop-ups included), and the replanning wall times.
pub fn sim_md(s: &Scenario, sim: &Simulation) -> String {
    let vid = |v: VehicleIx| s.vehicles()[v].id.to_string();
    let mut md = format!(
        "# Simulation: {} ({})\n\n**Status: {}.** Fixed-step unicycle flight ({} s samples), pop-up threats sensed within each vehicle's sensor range and shared at once.\n\n## Timeline\n\n| t (s) | event |\n|---:|---|\n",
        s.name(),
        sim.method.as_str(),
        sim.status,
        sim.dt_s
    );
    for e in &sim.events {
        let text = event_text(s, &e.kind);
        let _ = writeln!(md, "| {:.1} | {text} |", e.t_s);
    }
    md.push_str("\n## Arrivals\n\n| team | TOT* (s) | vehicle | arrival (s) | phase |\n|---|---:|---|---:|---|\n");
    for t in &sim.teams {
        for &m in &t.members {
            let f = &sim.flights[m];
            let _ = writeln!(
                md,
                "| {} | {:.1} | {} | {} | {} |",
                s.targets()[t.target].id,
                t.tot_s,
                vid(m),
                f.arrival_s.map_or("–".into(), |a| format!("{a:.2}")),
                phase_name(f.phase)
            );
        }
    }
    md.push_str("\n## Clearance from every critical area\n\nSmallest distance of any vehicle from the critical circle (negative would be a breach).\n\n| threat | kind | min clearance (m) |\n|---|---|---:|\n");
    for (t, c) in s.threats().iter().zip(&sim.min_clearance_m) {
        let _ = writeln!(
            md,
            "| {} | {} | {:.1} |",
            t.id,
            if t.known { "known" } else { "pop-up" },
            c
        );
    }
    tracking_table(&mut md, s, sim);
    md.push_str(
        "\n## Replanning wall time\n\n| t (s) | strategy | wall time (ms) |\n|---:|---|---:|\n",
    );
    for e in &sim.events {
        if let EventKind::Replanned {
            strategy, wall_ms, ..
        } = &e.kind
        {
            let _ = writeln!(md, "| {:.1} | {strategy} | {wall_ms:.2} |", e.t_s);
        }
    }
    let _ = writeln!(md, "\nWhole simulation: {:.1} ms wall time.\n", sim.wall_ms);
    super::solver_table(&mut md, &sim.solver_log);
    md
}

/// How smooth each plan was and how closely it was flown (paper §IV.C-2): the initial plan's
/// total turning, largest discrete curvature and fillet radius, the flown track's largest
/// curvature against 1/R_min, and the cross-track distance from the plan being followed.
fn tracking_table(md: &mut String, s: &Scenario, sim: &Simulation) {
    md.push_str("\n## Smoothness and tracking\n\nPlanned: the initial path's (up to its entry point) total turning, largest discrete curvature (turn over the mean of the two adjacent segments) and the largest fillet radius it can be flown with; flown: the track's largest discrete curvature (samples `dt_s` apart) against 1/R_min; cross-track: each flown sample's distance from the path it was following.\n\n| vehicle | planned turning (°) | planned max curvature (1/km) | planned flyable radius (m) | flown max curvature (1/km) | 1/R_min (1/km) | cross-track RMS (m) | cross-track max (m) |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for f in sim.flights.iter().filter(|f| f.phase != Phase::Idle) {
        let planned = smoothness(&to_entry(s, f, &f.initial_path));
        let flown = smoothness(&Polyline::new(f.xy_m.clone()));
        let ct = f.cross_track();
        let radius = super::whole_metres_or(planned.flyable_radius_m, "∞");
        let _ = writeln!(
            md,
            "| {} | {:.1} | {:.2} | {radius} | {:.2} | {:.2} | {:.1} | {:.1} |",
            s.vehicles()[f.vehicle].id,
            planned.total_turning_deg,
            planned.max_curvature_per_km,
            flown.max_curvature_per_km,
            1000.0 / s.vehicles()[f.vehicle].min_turn_radius_m,
            ct.rms_m(),
            ct.max_m,
        );
    }
}

/// `path` up to the entry point on the detection circle of `f`'s target (all of it without a
/// target): the part the flight follows.
fn to_entry(s: &Scenario, f: &Flight, path: &Polyline) -> Polyline {
    match f.target {
        Some(t) => path.split_at_entry(&s.targets()[t].detection_circle()).0,
        None => path.clone(),
    }
}

/// The battlefield with the pop-ups, the initial (dashed) and flown paths, each detection
/// with the sensor range, and the legend.
/// A pop-up threat's danger and critical areas in the flight figures (purple: it was not
/// in the plan).
const POPUP_DANGER: Style = Style::line("#6a1b9a", 1.5)
    .filled("#ce93d8", 0.25)
    .dashed("6 4");
const POPUP_CRITICAL: Style = Style::line("#4a148c", 1.5)
    .filled("#8e24aa", 0.5)
    .dashed("6 4");
/// The detecting vehicle's sensor range and position at a detection.
const SENSOR: Style = Style::line("#000000", 1.0).dashed("2 3");
const DETECTED: Style = Style::line("#000000", 1.0).filled("#ffeb3b", 1.0);

fn sim_canvas(s: &Scenario, sim: &Simulation) -> Canvas {
    let mut c = Canvas::new(*s.area(), 230.0);
    c.axes();
    for t in s.threats() {
        let (danger, critical) = if t.known {
            (DANGER, CRITICAL)
        } else {
            (POPUP_DANGER, POPUP_CRITICAL)
        };
        super::map::labelled_threat(&mut c, t, danger, critical, &format!("threat {}", t.id));
    }
    for o in s.obstacles() {
        c.polygon(o.polygon.vertices(), OBSTACLE);
    }
    super::map::target_markers(&mut c, s);
    for t in s.targets() {
        c.circle(t.position_m, t.detection_radius_m, DETECTION);
    }
    for f in sim.flights.iter().filter(|f| f.phase != Phase::Idle) {
        let colour = vehicle_colour(f.vehicle);
        let id = &s.vehicles()[f.vehicle].id;
        c.open_group(
            &format!("initial-{id}"),
            "initial",
            &format!("{id}: initial plan"),
        );
        c.polyline(
            &f.initial_path.points,
            Style::line(colour, 1.2).dashed("4 4"),
        );
        c.close_group();
        c.open_group(
            &format!("flown-{id}"),
            "flown",
            &format!("{id}: flown track"),
        );
        c.polyline(&f.xy_m, Style::line(colour, 2.6));
        c.close_group();
    }
    for e in &sim.events {
        if let EventKind::PopupDetected {
            vehicle, range_m, ..
        } = e.kind
        {
            let f = &sim.flights[vehicle];
            let k = f
                .t_s
                .partition_point(|&t| t < e.t_s)
                .min(f.xy_m.len().saturating_sub(1));
            if let Some(&at) = f.xy_m.get(k) {
                c.open_group(
                    &format!("detection-{}", s.vehicles()[vehicle].id),
                    "detection",
                    &format!("detection at t = {:.1} s, {:.0} m", e.t_s, range_m),
                );
                c.circle(at, s.vehicles()[vehicle].sensor_range_m, SENSOR);
                c.dot(at, 5.0, DETECTED);
                c.close_group();
            }
        }
    }
    c.legend(&legend_rows(s, sim));
    c
}

fn legend_rows(s: &Scenario, sim: &Simulation) -> Vec<(Style, bool, String)> {
    // Only what the figure draws.
    let popups = s.threats().iter().any(|t| !t.known);
    let detected = sim
        .events
        .iter()
        .any(|e| matches!(e.kind, EventKind::PopupDetected { .. }));
    let mut rows: Vec<(Style, bool, String)> = [
        (CRITICAL, true, "critical area", true),
        (DANGER, true, "danger area", true),
        (POPUP_DANGER, true, "pop-up threat", popups),
        (SENSOR, false, "sensor range at detection", detected),
        (DETECTED, true, "detection point", detected),
        (TARGET, true, "target", true),
        (DETECTION, false, "target detection circle", true),
        (OBSTACLE, true, "obstacle", !s.obstacles().is_empty()),
    ]
    .into_iter()
    .filter(|row| row.3)
    .map(|(style, marker, text, _)| (style, marker, text.to_string()))
    .collect();
    for f in sim.flights.iter().filter(|f| f.phase != Phase::Idle) {
        let colour = vehicle_colour(f.vehicle);
        rows.push((
            Style::line(colour, 2.6),
            false,
            format!("{} flown (plan dashed)", s.vehicles()[f.vehicle].id),
        ));
    }
    rows
}

/// `sim.svg`.
pub fn sim_svg(s: &Scenario, sim: &Simulation) -> String {
    let c = sim_canvas(s, sim);
    c.finish(&format!(
        "coplan: simulation of {} ({}), {}",
        s.name(),
        sim.method.as_str(),
        sim.status
    ))
}

/// `sim-anim.svg`: the same map with a marker per vehicle moving along its track (SMIL
/// `animateMotion`, 20× real time, looping), which browsers play without scripts.
pub fn sim_animation_svg(s: &Scenario, sim: &Simulation) -> String {
    let c = sim_canvas(s, sim);
    let end = sim
        .flights
        .iter()
        .filter_map(|f| f.t_s.last())
        .fold(1.0, |a: f64, &b| a.max(b));
    let speedup = 20.0;
    let mut anim = String::new();
    for f in sim.flights.iter().filter(|f| f.xy_m.len() > 1) {
        let colour = vehicle_colour(f.vehicle);
        // The marker stands at the start, and the motion path is relative to it, so that a
        // viewer without SMIL shows it there and not at the figure's corner.
        let (x0, y0) = c.px(f.xy_m[0]);
        let path: Vec<String> = f
            .xy_m
            .iter()
            .map(|&p| {
                let (x, y) = c.px(p);
                format!("{:.1},{:.1}", x - x0, y - y0)
            })
            .collect();
        // keyTimes spread the samples over the mission's duration (all tracks share it).
        let last = f.t_s.last().copied().unwrap_or(0.0);
        let _ = write!(
            anim,
            r#"<circle cx="{x0:.1}" cy="{y0:.1}" r="6" fill="{colour}" stroke="black"><animateMotion dur="{:.1}s" repeatCount="indefinite" path="M{}" keyPoints="0;1;1" keyTimes="0;{:.4};1" calcMode="linear"/></circle>"#,
            end / speedup,
            path.join(" L"),
            (last / end).clamp(0.0, 1.0)
        );
    }
    let doc = c.finish(&format!(
        "coplan: simulation of {} (animated, 20× real time)",
        s.name()
    ));
    doc.replacen("</svg>\n", &format!("{anim}\n</svg>\n"), 1)
}
