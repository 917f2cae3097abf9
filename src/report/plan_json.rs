//! `plan.json` exactly per the file contract (teams, members, unassigned vehicles,
//! candidates with their windows, assignment statistics, timings in their own section), plus
//! fields the contract allows: each team's status and critical vehicle, each member's stretch,
//! entry angle and length to the entry point, and each stage's status.

use crate::candidates::Candidate;
use crate::geom::{Point, Polyline};
use crate::plan::Plan;
use crate::scenario::ScenarioFile;
use crate::scenario::{Scenario, VehicleIx};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The whole file.
#[derive(Debug, Serialize)]
pub struct PlanFile<'a> {
    scenario: &'a str,
    method: &'static str,
    status: String,
    #[serde(flatten)]
    provenance: Provenance<'a>,
    teams: Vec<TeamJson>,
    /// Per vehicle, the assignment's candidate and the flown one, with the reason when they
    /// differ.
    choices: Vec<crate::plan::Choice>,
    /// The flown plan in physical units (lengths, exposure, times, clearances, turn radii).
    metrics: crate::metrics::PlanMetrics,
    unassigned: Vec<String>,
    candidates: Vec<CandidateJson<'a>>,
    assignment: Option<AssignmentJson>,
    stages: Vec<StageJson<'a>>,
    /// Every optimiser call, aggregated per stage, subject and solver (its `wall_ms` and
    /// `slowest_ms` are timings).
    solver_log: Vec<crate::solve_log::SolveRecord>,
    timings_ms: BTreeMap<String, f64>,
    /// The effective scenario file and the whole plan, for `coplan report` ([`read_plan`]).
    archive: Archive<&'a ScenarioFile, &'a Plan>,
}

/// What `coplan report` re-draws a report from: the effective scenario file (every default
/// filled in, after any override) and the result — the plan as the planner returned it (the
/// field of the first target only: the one `field.svg` draws), or the simulation (written
/// under the key `simulation`). Serialised by reference, read back owned.
#[derive(Debug, Serialize, Deserialize)]
pub struct Archive<F, P> {
    /// The scenario's name (its report folder's prefix).
    pub scenario_name: String,
    /// The scenario file.
    pub scenario: F,
    /// The plan (or, read from a `sim.json`, the simulation).
    #[serde(alias = "simulation")]
    pub plan: P,
}

/// The scenario and the plan archived in the text of a `plan.json`, to render its report
/// again without planning ([`crate::report::plan_files`] gives the same bytes); an error
/// names what is missing or wrong.
pub fn read_plan(text: &str) -> Result<(Scenario, Plan), String> {
    read_archive(text, "plan.json", "plan")
}

/// The scenario and the result archived in the text of a report's JSON (`file`, e.g.
/// `sim.json`; `again`: the command that writes a new one).
pub fn read_archive<P: serde::de::DeserializeOwned>(
    text: &str,
    file: &str,
    again: &str,
) -> Result<(Scenario, P), String> {
    #[derive(Deserialize)]
    struct File<P> {
        archive: Option<Archive<ScenarioFile, P>>,
    }
    let parsed: File<P> = serde_json::from_str(text).map_err(|e| format!("not a {file}: {e}"))?;
    let archive = parsed.archive.ok_or_else(|| {
        format!(
            "no `archive` key: this {file} was written by an older coplan; {again} again to \
             re-render it"
        )
    })?;
    let scenario = Scenario::new(archive.scenario, &archive.scenario_name)
        .map_err(|e| format!("the archived scenario: {e}"))?;
    Ok((scenario, archive.plan))
}

#[derive(Debug, Serialize)]
struct TeamJson {
    target: String,
    status: &'static str,
    tot_s: Option<f64>,
    critical: Option<String>,
    members: Vec<MemberJson>,
}

#[derive(Debug, Serialize)]
struct MemberJson {
    vehicle: String,
    source: String,
    path_m: Polyline,
    length_m: f64,
    length_to_entry_m: f64,
    exposure: f64,
    cost: f64,
    speed_mps: f64,
    entry_m: Point,
    entry_angle_deg: f64,
    arrival_s: f64,
    stretch: &'static str,
    /// Why a loiter orbit was flown instead of a convex stretch (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    loiter_reason: Option<String>,
    redirected: bool,
    flyable_radius_m: Option<f64>,
    /// Smallest distance from a known critical area or obstacle, m (null when there are none).
    clearance_m: Option<f64>,
}

#[derive(Debug, Serialize)]
struct CandidateJson<'a> {
    vehicle: &'a str,
    target: &'a str,
    source: String,
    length_m: f64,
    length_to_entry_m: f64,
    exposure: f64,
    cost: f64,
    tot_window_s: [f64; 2],
    path_m: &'a Polyline,
    /// The seed and the refinement (absent when refinement is off).
    #[serde(skip_serializing_if = "Option::is_none")]
    refinement: Option<&'a crate::refine::Refinement>,
}

#[derive(Debug, Serialize)]
struct AssignmentJson {
    /// `coplan` or `highs`.
    solver: &'static str,
    status: &'static str,
    objective: f64,
    bound: f64,
    gap: f64,
    nodes: usize,
    lp_iterations: u64,
    unresolved_nodes: usize,
    /// `node_limit` or `time_limit_s` when that stopped the search.
    stopped_by: Option<&'static str>,
    /// The limits the search ran under (`time_limit_s` null when none: then the answer does
    /// not depend on the machine).
    node_limit: u32,
    time_limit_s: Option<f64>,
}

#[derive(Debug, Serialize)]
struct StageJson<'a> {
    name: &'static str,
    ok: bool,
    status: String,
    /// Present when the stage has notes.
    #[serde(skip_serializing_if = "<[String]>::is_empty")]
    notes: &'a [String],
}

/// What every JSON report records about how it was made: the coplan version, the SHA-256
/// of the scenario's canonical form (its file with every default filled in, after any
/// command-line override), and the effective planner options.
#[derive(Debug, Clone, Serialize)]
pub struct Provenance<'a> {
    coplan_version: &'static str,
    scenario_sha256: String,
    options: &'a crate::scenario::PlannerOptions,
}

/// The provenance of a report on `scenario`.
pub fn provenance(scenario: &Scenario) -> Provenance<'_> {
    Provenance {
        coplan_version: env!("CARGO_PKG_VERSION"),
        scenario_sha256: scenario.content_hash(),
        options: scenario.planner(),
    }
}

/// `v` (a JSON object) with the provenance of `scenario` added to its keys.
pub fn with_provenance(scenario: &Scenario, mut v: serde_json::Value) -> serde_json::Value {
    if let (serde_json::Value::Object(map), Ok(serde_json::Value::Object(p))) =
        (&mut v, serde_json::to_value(provenance(scenario)))
    {
        map.extend(p);
    }
    v
}

/// The serialisable view of `plan`.
pub fn plan_file<'a>(scenario: &'a Scenario, plan: &'a Plan) -> PlanFile<'a> {
    let vid = |v: VehicleIx| scenario.vehicles()[v].id.to_string();
    let shapes = scenario.known_keep_out_bare();
    let teams = plan
        .teams
        .iter()
        .map(|t| {
            let target = &scenario.targets()[t.target];
            TeamJson {
                target: target.id.to_string(),
                status: t.status.as_str(),
                tot_s: t.tot_s,
                critical: t.critical.map(vid),
                members: t
                    .members
                    .iter()
                    .map(|m| {
                        let c = &plan.candidates[m.candidate];
                        let d = m.entry - target.position_m;
                        MemberJson {
                            vehicle: vid(m.vehicle),
                            source: c.source.to_string(),
                            length_m: m.path.length(),
                            path_m: m.path.clone(),
                            length_to_entry_m: m.length_to_entry_m,
                            exposure: m.exposure,
                            cost: c.cost,
                            speed_mps: m.speed_mps,
                            entry_m: m.entry,
                            entry_angle_deg: d.y.atan2(d.x).to_degrees(),
                            arrival_s: m.arrival_s,
                            stretch: m.stretch.as_str(),
                            loiter_reason: m.loiter_reason.clone(),
                            redirected: m.redirected,
                            flyable_radius_m: m
                                .flyable_radius_m
                                .is_finite()
                                .then_some(m.flyable_radius_m),
                            clearance_m: finite(shapes.clearance(&m.path)),
                        }
                    })
                    .collect(),
            }
        })
        .collect();
    let in_team: Vec<VehicleIx> = plan
        .teams
        .iter()
        .flat_map(|t| t.members.iter().map(|m| m.vehicle))
        .collect();
    let unassigned = VehicleIx::all(scenario.vehicles().len())
        .filter(|v| !in_team.contains(v))
        .map(vid)
        .collect();
    // Every key of the contract, 0 for a stage that did not run.
    let mut timings_ms: BTreeMap<String, f64> = ["field", "roadmap", "refine", "assign", "timing"]
        .iter()
        .map(|k| (k.to_string(), 0.0))
        .collect();
    for s in &plan.stages {
        timings_ms.insert(s.name.to_string(), s.wall_ms);
    }
    timings_ms.insert("total".into(), plan.total_ms());
    PlanFile {
        scenario: scenario.name(),
        method: plan.method.as_str(),
        status: plan.status(),
        provenance: provenance(scenario),
        teams,
        choices: plan.choices(scenario),
        metrics: crate::metrics::plan_metrics(scenario, &plan.teams),
        unassigned,
        candidates: plan.candidates.iter().map(candidate_json).collect(),
        assignment: plan.assignment.as_ref().map(|a| AssignmentJson {
            solver: scenario.planner().assign.solver.as_str(),
            status: a.status.as_str(),
            objective: a.objective,
            bound: a.bound,
            gap: a.gap,
            nodes: a.nodes,
            lp_iterations: a.lp_iterations,
            unresolved_nodes: a.unresolved,
            stopped_by: a.stopped_by.map(|l| l.option()),
            node_limit: scenario.planner().assign.node_limit,
            time_limit_s: scenario.planner().assign.time_limit_s,
        }),
        stages: plan
            .stages
            .iter()
            .map(|s| StageJson {
                name: s.name.as_str(),
                ok: s.ok(),
                status: s.status.to_string(),
                notes: &s.notes,
            })
            .collect(),
        solver_log: plan.solver_log(),
        timings_ms,
        archive: Archive {
            scenario_name: scenario.name().to_string(),
            scenario: scenario.file(),
            plan,
        },
    }
}

fn candidate_json(c: &Candidate) -> CandidateJson<'_> {
    CandidateJson {
        vehicle: &c.vehicle.0,
        target: &c.target.0,
        source: c.source.to_string(),
        length_m: c.length_m,
        length_to_entry_m: c.length_to_entry_m,
        exposure: c.exposure,
        cost: c.cost,
        tot_window_s: [c.window.earliest_s, c.window.latest_s],
        path_m: &c.path,
        refinement: c.refinement.as_ref(),
    }
}

/// `plan.json` as indented text with every array of numbers (a point, a window) on one line
/// and every path's points one per line; numbers in serde_json's shortest round-trip form.
pub fn plan_json(scenario: &Scenario, plan: &Plan) -> String {
    match serde_json::to_value(plan_file(scenario, plan)) {
        Ok(v) => pretty_json(&v),
        Err(e) => format!("{{\"error\": {:?}}}\n", e.to_string()),
    }
}

/// Indented JSON that keeps arrays of scalars on one line (serde_json's pretty printer puts
/// every coordinate of every path point on its own line: 3× the size, unreadable).
pub fn pretty_json(v: &serde_json::Value) -> String {
    let mut out = String::new();
    write_value(v, 0, &mut out);
    out.push('\n');
    out
}

fn write_value(v: &serde_json::Value, depth: usize, out: &mut String) {
    use serde_json::Value;
    let pad = |d: usize| "  ".repeat(d);
    match v {
        Value::Array(items) if items.iter().all(|i| !i.is_array() && !i.is_object()) => {
            out.push_str(&serde_json::to_string(v).unwrap_or_default());
        }
        Value::Array(items) if items.is_empty() => out.push_str("[]"),
        Value::Array(items) => {
            out.push_str("[\n");
            for (k, item) in items.iter().enumerate() {
                out.push_str(&pad(depth + 1));
                write_value(item, depth + 1, out);
                out.push_str(if k + 1 < items.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(depth));
            out.push(']');
        }
        Value::Object(map) if map.is_empty() => out.push_str("{}"),
        Value::Object(map) => {
            out.push_str("{\n");
            for (k, (key, item)) in map.iter().enumerate() {
                out.push_str(&pad(depth + 1));
                out.push_str(&serde_json::to_string(key).unwrap_or_default());
                out.push_str(": ");
                write_value(item, depth + 1, out);
                out.push_str(if k + 1 < map.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(depth));
            out.push('}');
        }
        scalar => out.push_str(&serde_json::to_string(scalar).unwrap_or_default()),
    }
}

/// `candidates.csv`: one row per candidate with its costs and window, and its seed's length,
/// exposure and cost with the refined cost on the seeds' scale and why refinement stopped
/// (empty when refinement is off), for R and pandas.
pub fn candidates_csv(plan: &Plan) -> String {
    let mut out = String::from(
        "vehicle,target,source,length_m,length_to_entry_m,spatial_exposure,exposure,cost,window_earliest_s,window_latest_s,chosen,seed_length_m,seed_exposure,seed_cost,refined_cost,refine_stop\n",
    );
    let chosen: Vec<usize> = plan
        .teams
        .iter()
        .flat_map(|t| t.members.iter().map(|m| m.candidate))
        .collect();
    for (i, c) in plan.candidates.iter().enumerate() {
        let seed = c.refinement.as_ref().map_or_else(
            || ",,,,".to_string(),
            |r| {
                format!(
                    "{},{},{},{},{}",
                    r.seed_length_m, r.seed_exposure, r.seed_cost, r.cost, r.stop
                )
            },
        );
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{}\n",
            csv_field(&c.vehicle.0),
            csv_field(&c.target.0),
            c.source,
            c.length_m,
            c.length_to_entry_m,
            c.spatial_exposure,
            c.exposure,
            c.cost,
            c.window.earliest_s,
            c.window.latest_s,
            chosen.contains(&i),
            seed
        ));
    }
    out
}

/// An id quoted when it holds a comma, quote or newline (RFC 4180).
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}
