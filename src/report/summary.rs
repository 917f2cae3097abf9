//! `summary.md`: the plan for a person — the scenario in a paragraph, a table per team, the
//! assignment's objective terms, the stages with their statuses and wall times, and the
//! files of the report.

use crate::plan::Plan;
use crate::scenario::Scenario;
use std::fmt::Write;

/// The report's Markdown. `files` lists the figures and data written next to it.
pub fn summary_md(scenario: &Scenario, plan: &Plan, files: &[&str]) -> String {
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# Plan: {} ({})\n",
        scenario.name(),
        plan.method.as_str()
    );
    md.push_str(&scenario_paragraph(scenario));
    let _ = writeln!(md, "**Status: {}.**\n", plan.status());
    for t in &plan.teams {
        team_table(&mut md, scenario, plan, t);
    }
    assignment_terms(&mut md, scenario, plan);
    refinement_table(&mut md, plan);
    let _ = writeln!(
        md,
        "## Stages\n\n| stage | status | wall time (ms) |\n|---|---|---:|"
    );
    for s in &plan.stages {
        let _ = writeln!(md, "| {} | {} | {:.1} |", s.name, s.status, s.wall_ms);
    }
    let _ = writeln!(md, "| total | | {:.1} |\n", plan.total_ms());
    for s in plan.stages.iter().filter(|s| !s.notes.is_empty()) {
        for note in &s.notes {
            let _ = writeln!(md, "- {}: {note}", s.name);
        }
        md.push('\n');
    }
    super::solver_table(&mut md, &plan.solver_log());
    md.push_str(
        "Wall times vary from run to run; everything else in this folder is deterministic.\n\n",
    );
    let _ = writeln!(md, "## Files\n");
    for f in files {
        let _ = writeln!(md, "- [{f}]({f}){}", describe(f));
    }
    md
}

/// Why TOT* is where it is: the sentence of [`super::tot_explained_text`], then each
/// member's φ at TOT*, the candidate that realises it and the window it could reach.
fn tot_explained(md: &mut String, s: &Scenario, plan: &Plan, t: &crate::timing::TimedTeam) {
    let (Some(text), Some(why)) = (super::tot_explained_text(s, t), t.tot.as_ref()) else {
        return;
    };
    let _ = writeln!(
        md,
        "{text}\n\n| vehicle | φ there (km-equivalent) | realised by | reachable arrival window |\n|---|---:|---|---|"
    );
    for ((m, phi), window) in t.members.iter().zip(&why.phi).zip(&why.windows_s) {
        let _ = writeln!(
            md,
            "| {} | {:.4} | {} | {} |",
            s.vehicles()[m.vehicle].id,
            phi / 1000.0,
            plan.candidates[m.candidate].source,
            super::window_text(*window)
        );
    }
    md.push('\n');
}

/// Seed against refined, per generator and for the flown members (nothing when refinement
/// is off).
fn refinement_table(md: &mut String, plan: &Plan) {
    if plan.candidates.iter().all(|c| c.refinement.is_none()) {
        return;
    }
    let _ = writeln!(
        md,
        "## Refinement\n\nEvery candidate is the seed of a sequence of convex programs; costs on \
         the seeds' scale (λ·L̂ + (1 − λ)·Ê, normalised over each set of seeds).\n\n\
         | generator | candidates | refined | seed kept | length, seed → refined (km) | \
         exposure, seed → refined | mean cost, seed → refined | converged |\n\
         |---|---:|---:|---:|---|---|---|---:|"
    );
    for field in [true, false] {
        let rows: Vec<_> = plan
            .candidates
            .iter()
            .filter(|c| c.source.is_field() == field)
            .filter_map(|c| c.refinement.as_ref().map(|r| (c, r)))
            .collect();
        if rows.is_empty() {
            continue;
        }
        let n = rows.len() as f64;
        let sum =
            |f: &dyn Fn(&(&crate::candidates::Candidate, &crate::refine::Refinement)) -> f64| {
                rows.iter().map(f).sum::<f64>()
            };
        let kept = rows.iter().filter(|(_, r)| r.seed_kept).count();
        let converged = rows.iter().filter(|(_, r)| r.stop == "converged").count();
        let _ = writeln!(
            md,
            "| {} | {} | {} | {kept} | {:.2} → {:.2} | {:.3} → {:.3} | {:.4} → {:.4} | {converged} |",
            if field { "field" } else { "voronoi" },
            rows.len(),
            rows.len() - kept,
            sum(&|(_, r)| r.seed_length_m) / 1000.0,
            sum(&|(c, _)| c.length_m) / 1000.0,
            sum(&|(_, r)| r.seed_exposure),
            sum(&|(c, _)| c.exposure),
            sum(&|(_, r)| r.seed_cost) / n,
            sum(&|(_, r)| r.cost) / n,
        );
    }
    md.push('\n');
}

fn describe(file: &str) -> &'static str {
    match file {
        "plan.json" => ": the plan for programs (file contract)",
        "map.svg" => {
            ": the battlefield with every candidate (grey) and each member's path and entry point"
        }
        "field.svg" => ": the diffusion potential field and its candidate streamlines",
        "roadmap.svg" => ": the Voronoi roadmap and its k-shortest paths",
        "tot.svg" => {
            ": coordination functions with TOT*, and distance to the entry point against time"
        }
        "candidates.csv" => {
            ": one row per candidate with its costs and window, and its seed's when refined"
        }
        _ => "",
    }
}

fn scenario_paragraph(s: &Scenario) -> String {
    let a = s.area();
    let known = s.known_threats().count();
    let popups = s.popup_threats().count();
    let targets: Vec<String> = s
        .targets()
        .iter()
        .map(|t| {
            format!(
                "{} at ({:.1}, {:.1}) km with a {:.1} km detection circle, team of {}{}",
                t.id,
                t.position_m.x / 1000.0,
                t.position_m.y / 1000.0,
                t.detection_radius_m / 1000.0,
                t.team_min,
                t.team_max.map_or("+".to_string(), |m| {
                    if m == t.team_min {
                        String::new()
                    } else {
                        format!("–{m}")
                    }
                })
            )
        })
        .collect();
    format!(
        "A {:.1} × {:.1} km battlefield with {} ({}), {} ({}), {}{} and {}. Paths avoid every critical area and obstacle; each team \
         crosses its target's detection circle at one time over target (TOT*), through distinct \
         entry points. λ = {} weighs length against exposure{}.\n\n",
        a.width() / 1000.0,
        a.height() / 1000.0,
        super::count(s.vehicles().len(), "vehicle"),
        s.vehicles()
            .iter()
            .map(|v| v.id.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        super::count(s.targets().len(), "target"),
        targets.join("; "),
        super::count(known, "known threat"),
        if popups > 0 {
            format!(
                " (plus {} hidden from this plan)",
                super::count(popups, "pop-up threat")
            )
        } else {
            String::new()
        },
        super::count(s.obstacles().len(), "obstacle"),
        s.planner().lambda,
        if s.planner().clearance_m > 0.0 {
            format!(
                "; every path keeps {} m from critical areas and obstacles",
                s.planner().clearance_m
            )
        } else {
            String::new()
        }
    )
}

fn team_table(md: &mut String, s: &Scenario, plan: &Plan, t: &crate::timing::TimedTeam) {
    let target = &s.targets()[t.target];
    match t.tot_s {
        Some(tot) => {
            let _ = writeln!(
                md,
                "## Team {}: TOT* = {:.1} s ({})\n",
                target.id,
                tot,
                t.status.as_str()
            );
        }
        None => {
            let _ = writeln!(
                md,
                "## Team {}: no common time ({})\n",
                target.id,
                t.status.as_str()
            );
        }
    }
    if let Some(c) = t.critical {
        let _ = writeln!(
            md,
            "{} sets TOT* (it cannot arrive earlier on its path); the others slow down or lengthen their paths to match.\n",
            s.vehicles()[c].id
        );
    }
    if t.members.is_empty() {
        return;
    }
    tot_explained(md, s, plan, t);
    let _ = writeln!(
        md,
        "| vehicle | path source | length (km) | to entry (km) | flight to entry (s) | exposure (s·km⁻⁴) | speed (m/s) | arrival (s) | entry (km) | stretch | clearance (m) | turn radius (m) |\n|---|---|---:|---:|---:|---:|---:|---:|---|---|---:|---:|"
    );
    let metrics = crate::metrics::team_metrics_of(s, t);
    for (m, mm) in t.members.iter().zip(&metrics.members) {
        let c = &plan.candidates[m.candidate];
        let metres = |v: Option<f64>| v.map_or("–".to_owned(), |x| format!("{x:.0}"));
        let clearance = match (mm.clearance_critical_m, mm.clearance_obstacle_m) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        let _ = writeln!(
            md,
            "| {} | {}{} | {:.2} | {:.2} | {:.1} | {:.4} | {:.1} | {:.1} | ({:.2}, {:.2}) | {} | {} | {} |",
            s.vehicles()[m.vehicle].id,
            c.source,
            if m.redirected { " (entry moved)" } else { "" },
            mm.length_m / 1000.0,
            mm.length_to_entry_m / 1000.0,
            mm.flight_time_s,
            mm.exposure,
            m.speed_mps,
            m.arrival_s,
            m.entry.x / 1000.0,
            m.entry.y / 1000.0,
            m.stretch_text(),
            metres(clearance),
            metres(mm.turn_radius_m)
        );
    }
    let total_len: f64 = metrics.members.iter().map(|m| m.length_m).sum();
    let total_exp: f64 = metrics.members.iter().map(|m| m.exposure).sum();
    let _ = writeln!(
        md,
        "| **total** | | {:.2} | | | {:.4} | | | | | | |\n",
        total_len / 1000.0,
        total_exp
    );
    let _ = writeln!(
        md,
        "Arrival spread {:.2} s. Clearance: the smallest distance up to the entry point from a known critical area or obstacle; turn radius: the tightest turn the path up to its entry point needs.\n",
        metrics.arrival_spread_s
    );
}

fn assignment_terms(md: &mut String, s: &Scenario, plan: &Plan) {
    let Some(a) = &plan.assignment else {
        return;
    };
    let o = &s.planner().assign;
    let chosen: Vec<usize> = a.chosen.iter().flatten().copied().collect();
    let length: f64 = chosen.iter().map(|&i| plan.candidates[i].length_m).sum();
    let exposure: f64 = chosen.iter().map(|&i| plan.candidates[i].exposure).sum();
    let attacked = plan.teams.len();
    let _ = writeln!(
        md,
        "## Assignment\n\nObjective `{}` with weights length {}, exposure {}, vehicles per target {}, targets attacked {}, solved by `{}`: \
         status **{}**{}, objective {:.6}, bound {:.6}, {}, {}, {} LP iterations, {}.\n",
        o.objective.as_str(),
        o.weights.length,
        o.weights.exposure,
        o.weights.vehicles,
        o.weights.targets,
        o.solver.as_str(),
        a.status.as_str(),
        a.stopped_by
            .map(|l| format!(" (stopped at the {})", l.option()))
            .unwrap_or_default(),
        a.objective,
        a.bound,
        super::gap_text(a.gap),
        super::count(a.nodes, "branch-and-bound node"),
        a.lp_iterations,
        super::count(a.unresolved, "unresolved node")
    );
    let _ = writeln!(
        md,
        "| term | value |\n|---|---:|\n| group path length of the assigned candidates (km) | {:.2} |\n| group exposure at nominal speed (s·km⁻⁴) | {:.4} |\n| vehicles sent | {} of {} |\n| targets attacked | {} of {} |\n",
        length / 1000.0,
        exposure,
        chosen.len(),
        s.vehicles().len(),
        attacked,
        s.targets().len()
    );
    assigned_vs_flown(md, s, plan);
}

/// Per vehicle, the candidate the assignment chose and the one timing flies, and why they
/// differ (timing re-picks at TOT* unless `keep_assigned_paths`).
fn assigned_vs_flown(md: &mut String, s: &Scenario, plan: &Plan) {
    let keep = s.planner().timing.keep_assigned_paths;
    let _ = writeln!(
        md,
        "### Assigned and flown

{}\n\n| vehicle | assigned | flown | why they differ |\n|---|---|---|---|",
        if keep {
            "`[planner.timing] keep_assigned_paths = true`: each member flies the candidate the assignment chose, unless its team cannot be timed on them."
        } else {
            "The timing stage may fly another of a member's candidates than the assignment chose: the one that minimises the team's coordination cost at TOT* (`[planner.timing] keep_assigned_paths = true` keeps the assignment's)."
        }
    );
    for c in plan.choices(s) {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} |",
            c.vehicle,
            c.assigned.as_deref().unwrap_or("not sent"),
            c.flown.as_deref().unwrap_or("–"),
            c.reason.as_deref().unwrap_or("")
        );
    }
    md.push('\n');
}
