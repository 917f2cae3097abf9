//! The whole initial plan, one stage after the other: candidate paths (field, Voronoi or
//! both) → assignment → timing. Every stage records its status and wall time; a stage that
//! is not OK stops the stages after it.

use crate::assign::{AssignProblem, AssignStatus, Assignment, assign};
use crate::candidates::Candidate;
use crate::field::{self, FieldCandidates, PairStatus};
use crate::flyable::make_flyable;
use crate::refine::refine_candidates;
use crate::roadmap::{Roadmap, RoadmapPair};
use crate::scenario::{AssignOptions, Method, RefineOptions, Scenario, TargetIx, VehicleIx};
use crate::solve_log::{self, SolveRecord};
use crate::timing::{TeamStatus, TimedTeam, coordinate};
use std::time::Instant;

/// A step of the pipeline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum StageName {
    /// Field candidates.
    Field,
    /// Voronoi roadmap candidates.
    Roadmap,
    /// Refinement of every candidate by convex programs.
    Refine,
    /// Target assignment.
    Assign,
    /// Time over target and path stretching.
    Timing,
}

impl StageName {
    /// The contract's name: `field`, `roadmap`, `refine`, `assign` or `timing`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Field => "field",
            Self::Roadmap => "roadmap",
            Self::Refine => "refine",
            Self::Assign => "assign",
            Self::Timing => "timing",
        }
    }
}

impl std::fmt::Display for StageName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.as_str())
    }
}

/// How a stage ended.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum StageStatus {
    /// Everything it should.
    Ok,
    /// Enough for the next stage, with a shortfall, in words (some pairs without a path, an
    /// assignment not proven optimal).
    Partial(String),
    /// Not enough for the next stage; why, in words.
    Failed(String),
}

impl StageStatus {
    /// The stage went well enough for the next one.
    pub fn ok(&self) -> bool {
        !matches!(self, Self::Failed(_))
    }

    /// `ok`, or the shortfall or failure in words (the contract's `status` string).
    pub fn text(&self) -> &str {
        match self {
            Self::Ok => "ok",
            Self::Partial(why) | Self::Failed(why) => why,
        }
    }
}

impl std::fmt::Display for StageStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.text())
    }
}

/// One stage's outcome.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Stage {
    /// Which stage.
    pub name: StageName,
    /// How it ended.
    pub status: StageStatus,
    /// Wall time, ms (not deterministic).
    pub wall_ms: f64,
    /// What the reader should know about how the stage ran that is not a shortfall (e.g.
    /// snapshot steps raised to Eq. 8's bound).
    pub notes: Vec<String>,
    /// Every optimiser call the stage made, aggregated ([`crate::solve_log`]).
    pub solves: Vec<SolveRecord>,
}

impl Stage {
    /// The stage went well enough for the next one.
    pub fn ok(&self) -> bool {
        self.status.ok()
    }
}

/// Everything the planner produced.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Plan {
    /// The generator(s) used.
    pub method: Method,
    /// Field results (method `field` or `both`), with the steady fields for figures.
    pub field: Option<FieldCandidates>,
    /// The roadmap and its pairs (method `voronoi` or `both`).
    pub roadmap: Option<(Roadmap, Vec<RoadmapPair>)>,
    /// The candidate table the assignment chose from.
    pub candidates: Vec<Candidate>,
    /// The assignment (None when no stage before it succeeded).
    pub assignment: Option<Assignment>,
    /// Target of each vehicle, by vehicle position (None: not sent; empty without an
    /// assignment).
    pub assigned: Vec<Option<TargetIx>>,
    /// Timed teams, in target order.
    pub teams: Vec<TimedTeam>,
    /// Stages in the order they ran.
    pub stages: Vec<Stage>,
}

impl Plan {
    /// Every stage is OK.
    pub fn ok(&self) -> bool {
        self.stages.iter().all(Stage::ok)
    }

    /// `ok`, or the first failing stage's name and status.
    pub fn status(&self) -> String {
        self.stages
            .iter()
            .find(|s| !s.ok())
            .map_or_else(|| "ok".to_string(), |s| format!("{}: {}", s.name, s.status))
    }

    /// Whether the candidates were refined (`[planner.refine] enabled`).
    pub fn refined(&self) -> bool {
        self.candidates.iter().any(|c| c.refinement.is_some())
    }

    /// Total length of every member's path as flown (start to target), m.
    pub fn flown_length_m(&self) -> f64 {
        // A fold from +0: `sum` of no members is −0, printed "-0.00 km".
        self.teams
            .iter()
            .flat_map(|t| &t.members)
            .fold(0.0, |total, m| total + m.path.length())
    }

    /// Every optimiser call of every stage, in stage order: the reports' `solver_log`.
    pub fn solver_log(&self) -> Vec<SolveRecord> {
        self.stages.iter().flat_map(|s| s.solves.clone()).collect()
    }

    /// Total wall time of the stages, ms.
    pub fn total_ms(&self) -> f64 {
        self.stages.iter().map(|s| s.wall_ms).sum()
    }
}

/// Plans `scenario` with `method` and the scenario's assignment options.
///
/// ```
/// use coplan::prelude::*;
/// let s = Scenario::paper()?;
/// let p = plan(&s, Method::Voronoi);
/// assert!(p.ok(), "{}", p.status());
/// // One team at T1, every member timed to the same TOT*.
/// let team = &p.teams[0];
/// let tot = team.tot_s.unwrap();
/// assert!(team.members.iter().all(|m| (m.arrival_s - tot).abs() < 1e-6));
/// # Ok::<(), coplan::Error>(())
/// ```
pub fn plan(scenario: &Scenario, method: Method) -> Plan {
    plan_with(scenario, method, &scenario.planner().assign)
}

/// Plans `scenario` with `method` and assignment options `opts`. With [`Method::Both`], when
/// the pooled candidates give no OK plan, the field's and then the roadmap's candidates are
/// tried alone, so `both` never does worse than either method.
///
/// A solve that was not optimal adds a note to its stage (see [`Stage::solves`]).
pub fn plan_with(scenario: &Scenario, method: Method, opts: &AssignOptions) -> Plan {
    let mut p = plan_or_fall_back(scenario, method, opts);
    for stage in &mut p.stages {
        let lines = solve_log::shortfalls(&stage.solves);
        stage
            .notes
            .extend(lines.into_iter().map(|l| format!("solver: {l}")));
    }
    p
}

fn plan_or_fall_back(scenario: &Scenario, method: Method, opts: &AssignOptions) -> Plan {
    let mut pooled = plan_candidates(scenario, method, opts);
    if method != Method::Both || pooled.ok() {
        return pooled;
    }
    // The assignment and timing records of the attempts not kept.
    let mut retries = Vec::new();
    for field_alone in [true, false] {
        let subset: Vec<Candidate> = pooled
            .candidates
            .iter()
            .filter(|c| c.source.is_field() == field_alone)
            .cloned()
            .collect();
        let mut retry = Plan {
            candidates: subset,
            assignment: None,
            assigned: Vec::new(),
            teams: Vec::new(),
            stages: pooled
                .stages
                .iter()
                .filter(|s| {
                    matches!(
                        s.name,
                        StageName::Field | StageName::Roadmap | StageName::Refine
                    )
                })
                .cloned()
                .collect(),
            ..pooled.clone()
        };
        assign_and_time(scenario, opts, &mut retry);
        if retry.ok() {
            retries.splice(0..0, attempt_solves(&pooled, "pooled candidates"));
            file_attempt_solves(&mut retry, retries);
            return retry;
        }
        let label = if field_alone { "field" } else { "roadmap" };
        retries.extend(attempt_solves(&retry, &format!("{label} candidates alone")));
    }
    file_attempt_solves(&mut pooled, retries);
    pooled
}

/// The assignment and timing records of a `both` attempt that was not kept, filed under
/// `label` (so the kept plan's log still counts every call made for it).
fn attempt_solves(p: &Plan, label: &str) -> Vec<SolveRecord> {
    p.stages
        .iter()
        .filter(|st| matches!(st.name, StageName::Assign | StageName::Timing))
        .flat_map(|st| st.solves.iter().cloned())
        .map(|mut r| {
            r.subject = if r.subject.is_empty() {
                label.to_string()
            } else {
                format!("{label} · {}", r.subject)
            };
            r
        })
        .collect()
}

/// Adds `records` to the stages of `p` they were made in (the assign and timing stages).
fn file_attempt_solves(p: &mut Plan, records: Vec<SolveRecord>) {
    for r in records {
        if let Some(st) = p.stages.iter_mut().find(|st| st.name.as_str() == r.stage) {
            st.solves.push(r);
        }
    }
}

fn plan_candidates(scenario: &Scenario, method: Method, opts: &AssignOptions) -> Plan {
    let set = generate_candidates(scenario, method);
    let mut out = Plan {
        method,
        field: set.field,
        roadmap: set.roadmap,
        candidates: set.candidates,
        assignment: None,
        assigned: Vec::new(),
        teams: Vec::new(),
        stages: set.stages,
    };
    assign_and_time(scenario, opts, &mut out);
    out
}

/// The candidate table of one method and what made it.
#[derive(Debug, Clone)]
pub struct CandidateSet {
    /// Field results (method `field` or `both`), with the steady fields for figures.
    pub field: Option<FieldCandidates>,
    /// The roadmap and its pairs (method `voronoi` or `both`).
    pub roadmap: Option<(Roadmap, Vec<RoadmapPair>)>,
    /// Every candidate of every pair, flyable at each vehicle's turn radius (field ones
    /// first), in the order the assignment numbers its options.
    pub candidates: Vec<Candidate>,
    /// The generators' stages (`field`, `roadmap`): status and wall time.
    pub stages: Vec<Stage>,
}

/// The candidate paths of every (vehicle, target) pair from `method`'s generator(s), made
/// flyable: the one entry point for both generators, which [`plan`] assigns and times.
///
/// ```
/// use coplan::{Scenario, plan::generate_candidates, scenario::Method};
/// let s = Scenario::paper().unwrap();
/// let set = generate_candidates(&s, Method::Field);
/// assert!(set.stages.iter().all(|st| st.ok()));
/// assert!(set.candidates.iter().all(|c| c.source.is_field()));
/// ```
pub fn generate_candidates(scenario: &Scenario, method: Method) -> CandidateSet {
    let mut out = CandidateSet {
        field: None,
        roadmap: None,
        candidates: Vec::new(),
        stages: Vec::new(),
    };
    if matches!(method, Method::Field | Method::Both) {
        let t0 = Instant::now();
        let ((f, refined_m), solves) =
            solve_log::in_stage(StageName::Field.as_str(), || field_candidates(scenario));
        let missing: Vec<String> = f
            .pairs
            .iter()
            .filter(|p| p.status == PairStatus::NoPath)
            .map(|p| format!("{}→{}", p.vehicle, p.target))
            .collect();
        out.candidates
            .extend(f.pairs.iter().flat_map(|p| p.candidates.clone()));
        let mut stage = candidate_stage(StageName::Field, &missing, t0);
        stage.notes.clone_from(&f.notes);
        stage.solves = solves;
        if let Some(cell) = refined_m {
            // Every pair reached on the finer grid still says which grid it took.
            stage.status =
                StageStatus::Partial(format!("{} (grid refined to {cell} m)", stage.status));
        }
        out.stages.push(stage);
        out.field = Some(f);
    }
    if matches!(method, Method::Voronoi | Method::Both) {
        let t0 = Instant::now();
        let r = Roadmap::build(scenario);
        let pairs = r.candidates(scenario);
        let missing: Vec<String> = pairs
            .iter()
            .filter(|p| p.candidates.is_empty())
            .map(|p| format!("{}→{}", p.vehicle, p.target))
            .collect();
        out.candidates
            .extend(pairs.iter().flat_map(|p| p.candidates.clone()));
        out.stages
            .push(candidate_stage(StageName::Roadmap, &missing, t0));
        out.roadmap = Some((r, pairs));
    }
    let unflyable = make_flyable(scenario, &mut out.candidates);
    report_unflyable(&mut out.stages, &unflyable);
    let refine = &scenario.planner().refine;
    if refine.enabled && !out.candidates.is_empty() {
        out.stages
            .push(refine_stage(scenario, &mut out.candidates, refine));
    }
    if out.candidates.is_empty() {
        // Nothing to assign: the generators failed, and the stages after them do not run.
        for stage in &mut out.stages {
            let why = match &stage.status {
                StageStatus::Ok => "no candidate path".to_owned(),
                other => other.text().to_owned(),
            };
            stage.status = StageStatus::Failed(why);
        }
    }
    out
}

/// The refinement stage over `candidates` ([`refine_candidates`]): always OK (a candidate
/// whose refinement fails keeps its seed); the notes count what happened.
fn refine_stage(
    scenario: &Scenario,
    candidates: &mut Vec<Candidate>,
    opts: &RefineOptions,
) -> Stage {
    let t0 = Instant::now();
    let (s, solves) = solve_log::in_stage(StageName::Refine.as_str(), || {
        refine_candidates(scenario, candidates, opts)
    });
    let mut notes = vec![format!(
        "{} refined, {} kept as seeded; {} convex programs, {} stopped on the first-order criterion",
        s.refined, s.seeds_kept, s.programs, s.converged
    )];
    if s.same_class > 0 {
        notes.push(format!(
            "{} left out: a cheaper seed of the set passes every keep-out shape on the same side",
            crate::report::count(s.same_class, "seed")
        ));
    }
    if s.merged > 0 {
        notes.push(format!(
            "{} merged as near-duplicates after refinement",
            crate::report::count(s.merged, "candidate")
        ));
    }
    Stage {
        name: StageName::Refine,
        status: StageStatus::Ok,
        wall_ms: t0.elapsed().as_secs_f64() * 1e3,
        notes,
        solves,
    }
}

/// Each generator's stage names the candidates of its own that were dropped because no
/// easing makes them flyable at the turn radius (a shortfall, not a failure).
fn report_unflyable(stages: &mut [Stage], unflyable: &[Candidate]) {
    for stage in stages.iter_mut() {
        let mine: Vec<String> = unflyable
            .iter()
            .filter(|c| c.source.is_field() == (stage.name == StageName::Field))
            .map(|c| format!("{}→{} {}", c.vehicle, c.target, c.source))
            .collect();
        if mine.is_empty() {
            continue;
        }
        let note = format!(
            "{} dropped, too sharp for the turn radius: {}",
            crate::report::count(mine.len(), "candidate"),
            mine.join(", ")
        );
        stage.status = StageStatus::Partial(match &stage.status {
            StageStatus::Ok => note,
            other => format!("{}; {note}", other.text()),
        });
    }
}

/// Most times the assignment is solved again with smaller teams for targets whose entry
/// points could not be spread.
const TEAM_CAPS: usize = 4;

/// The assignment and timing stages over `out.candidates`; skipped when a stage before them
/// failed. When teams' entry points cannot be spread the configured angle apart
/// (`entry_crowded`: too many members for the clear approaches to a detection circle), the
/// assignment is solved again with each such target's team capped a quarter smaller (at
/// least one member, never below its `team_min`), at most [`TEAM_CAPS`] times; the assign
/// stage's notes say so, and its optimum is then that of the capped model. A timing failure
/// proves nothing about smaller teams, so this is a fallback, not an exact cut: without it
/// the plan failed (the min-max objectives, which send every vehicle a slot reward pays for,
/// on fleets of 25 and 50).
fn assign_and_time(scenario: &Scenario, opts: &AssignOptions, out: &mut Plan) {
    if !out.ok() {
        return;
    }
    let t0 = Instant::now();
    let before = out.stages.len();
    let mut problem = AssignProblem::from_candidates(scenario, &out.candidates);
    let mut notes = Vec::new();
    let mut timing_ms = 0.0;
    // Every round's calls (the assignment is solved again when teams are capped).
    let (mut assign_solves, mut timing_solves) = (Vec::new(), Vec::new());
    // The first attempt that failed before late windows were closed: reported if no later
    // attempt does better.
    let mut first_failure: Option<Attempted> = None;
    loop {
        out.stages.truncate(before);
        let (a, solves) =
            solve_log::in_stage(StageName::Assign.as_str(), || assign(&problem, opts));
        assign_solves.extend(solves);
        let ok = matches!(
            a.status,
            AssignStatus::Optimal | AssignStatus::Feasible { .. }
        );
        let assign_stage = Stage {
            name: StageName::Assign,
            status: match a.status {
                AssignStatus::Optimal => StageStatus::Ok,
                AssignStatus::Feasible { .. } => {
                    StageStatus::Partial(a.unproven().unwrap_or_default())
                }
                _ => StageStatus::Failed(assign_reason(a.status, &out.candidates)),
            },
            wall_ms: t0.elapsed().as_secs_f64() * 1e3 - timing_ms,
            notes: notes.clone(),
            solves: solve_log::merge(&assign_solves),
        };
        out.assigned = assigned_targets(scenario, &out.candidates, &a);
        let chosen = a.chosen.clone();
        out.assignment = Some(a);
        if !ok {
            out.stages.push(assign_stage);
            out.teams = Vec::new();
            break;
        }
        let ((teams, wall_ms), solves) = solve_log::in_stage(StageName::Timing.as_str(), || {
            coordinate(scenario, &out.candidates, &out.assigned, &chosen)
        });
        timing_solves.extend(solves);
        timing_ms += wall_ms;
        if notes.len() < TEAM_CAPS {
            if let Some(note) = cap_crowded_teams(scenario, &mut problem, &teams) {
                notes.push(note);
                continue;
            }
        }
        let failed: Vec<String> = teams
            .iter()
            .filter(|t| t.status != TeamStatus::Ok)
            .map(|t| team_reason(scenario, t))
            .collect();
        out.stages.push(assign_stage);
        out.stages.push(Stage {
            name: StageName::Timing,
            status: if failed.is_empty() {
                StageStatus::Ok
            } else {
                StageStatus::Failed(failed.join("; "))
            },
            wall_ms: timing_ms,
            notes: Vec::new(),
            solves: solve_log::merge(&timing_solves),
        });
        let late = (!failed.is_empty() && notes.len() < TEAM_CAPS)
            .then(|| close_late_windows(scenario, &mut problem, &out.candidates, &teams))
            .flatten();
        out.teams = teams;
        if let Some(note) = late {
            first_failure.get_or_insert_with(|| Attempted::of(out, before));
            notes.push(note);
            continue;
        }
        break;
    }
    if let Some(first) = first_failure.filter(|_| !out.ok()) {
        // The attempts after it did no better: its failure is the one to report, with
        // every call made since filed beside it.
        let later = attempt_solves(out, "after closing late windows");
        first.restore(out, before);
        file_attempt_solves(out, later);
    }
}

/// What one assignment-and-timing attempt left in a plan.
struct Attempted {
    assigned: Vec<Option<TargetIx>>,
    assignment: Option<Assignment>,
    teams: Vec<TimedTeam>,
    stages: Vec<Stage>,
}

impl Attempted {
    /// The attempt in `p`, whose stages from `before` on are its own.
    fn of(p: &Plan, before: usize) -> Self {
        Self {
            assigned: p.assigned.clone(),
            assignment: p.assignment.clone(),
            teams: p.teams.clone(),
            stages: p.stages[before..].to_vec(),
        }
    }

    /// Puts it back in `p` in place of the stages from `before` on.
    fn restore(self, p: &mut Plan, before: usize) {
        p.assigned = self.assigned;
        p.assignment = self.assignment;
        p.teams = self.teams;
        p.stages.truncate(before);
        p.stages.extend(self.stages);
    }
}

/// Closes in `problem` the arrival windows of every vehicle that timing could not make late
/// enough for its team (its paths could be neither stretched nor loitered to TOT*, or only
/// into turns it cannot fly) at the ends its candidates reach unstretched, at minimum speed;
/// the note saying so, None when no window changed. Like the team caps a fallback, not an
/// exact cut (one TOT* failing proves nothing about a later one): without it the plan failed
/// where another assignment times every team (mixed-3790, field: U4 starts 203 m from T3's
/// detection circle, and no turn keeps it out for the 63 s its team mate needs; the Voronoi
/// plan sends U4 alone).
fn close_late_windows(
    scenario: &Scenario,
    problem: &mut AssignProblem,
    candidates: &[Candidate],
    teams: &[TimedTeam],
) -> Option<String> {
    let mut closed = Vec::new();
    for t in teams {
        let (TeamStatus::StretchFailed(v) | TeamStatus::TurnRadius(v)) = t.status else {
            continue;
        };
        let vehicle = &scenario.vehicles()[v];
        let target = &scenario.targets()[t.target];
        let mut changed = false;
        for (o, c) in problem.options.iter_mut().zip(candidates) {
            let unstretched = vehicle.start_s + c.window.latest_s;
            if o.vehicle == v && o.target == t.target && o.window_s[1] > unstretched {
                o.window_s[1] = unstretched;
                changed = true;
            }
        }
        if changed {
            closed.push(format!("{} at {}", vehicle.id, target.id));
        }
    }
    (!closed.is_empty()).then(|| {
        format!(
            "no path could be made late enough for its team; the assignment was solved again \
             with these arrival windows closed at their unstretched ends: {}",
            closed.join(", ")
        )
    })
}

/// Caps in `problem` the team of every target whose entry points could not be spread and that
/// can lose a member, a quarter smaller (rounded up, at least one member); a team that cannot
/// (at its `team_min`) is excluded as a set, so that the assignment must change at least one
/// of its members: timing spreads a team's entries over its own members' candidates alone, so
/// that set fails again as a team of its own (larger teams containing it are excluded too,
/// though they spread to other angles: a fallback, like the caps) [teams-4432, field: T2's
/// two members come in the same way, and the Voronoi plan sends another vehicle with one of
/// them]. The note saying so, None when no team changed.
fn cap_crowded_teams(
    scenario: &Scenario,
    problem: &mut AssignProblem,
    teams: &[TimedTeam],
) -> Option<String> {
    let mut capped = Vec::new();
    let mut excluded = Vec::new();
    for t in teams
        .iter()
        .filter(|t| t.status == TeamStatus::EntryCrowded)
    {
        let target = &mut problem.targets[t.target.0];
        let id = &scenario.targets()[t.target].id;
        let n = t.vehicles.len() as u32;
        let cap = n.saturating_sub(n.div_ceil(4)).max(target.team_min).max(1);
        if cap < n {
            target.team_max = cap;
            capped.push(format!("{id} from {n} to {cap}"));
        } else if n > 1 && !target.excluded.contains(&t.vehicles) {
            target.excluded.push(t.vehicles.clone());
            let members: Vec<&str> = t
                .vehicles
                .iter()
                .map(|&v| scenario.vehicles()[v].id.0.as_str())
                .collect();
            excluded.push(format!("{} at {id}", members.join(" and ")));
        }
    }
    let mut changes = Vec::new();
    if !capped.is_empty() {
        changes.push(format!("the teams capped: {}", capped.join(", ")));
    }
    if !excluded.is_empty() {
        changes.push(format!(
            "these members kept from being teamed again: {}",
            excluded.join(", ")
        ));
    }
    (!changes.is_empty()).then(|| {
        format!(
            "entry points could not be spread {}° apart; the assignment was solved again with \
             {}",
            scenario.planner().timing.entry_separation_deg,
            changes.join("; ")
        )
    })
}

/// Target index of each vehicle from the assignment's chosen options (one option per
/// candidate, in table order).
pub fn assigned_targets(
    scenario: &Scenario,
    candidates: &[Candidate],
    assignment: &Assignment,
) -> Vec<Option<TargetIx>> {
    assignment
        .chosen
        .iter()
        .map(|c| {
            let target = &candidates.get((*c)?)?.target;
            scenario
                .targets()
                .iter()
                .position(|t| &t.id == target)
                .map(TargetIx)
        })
        .collect()
}

/// Finer grids tried when some pair has no field path at the configured cell: each halves
/// the cell (4× the cells), within the scenario's `[limits]`.
const FIELD_REFINEMENTS: usize = 2;

/// The field candidates; when a pair has no path (a gap narrower than the rasterised margin
/// of a cell), again on a grid of half the cell, up to [`FIELD_REFINEMENTS`] times; the grid
/// that leaves the fewest pairs without a path is kept (the coarsest of equals). A halving
/// that gains nothing does not stop the next (mixed-3543: gaps of 100–150 m around T1 stay
/// shut at 100 m cells and open at 50 m). Also the refined cell, m, when one was used.
fn field_candidates(scenario: &Scenario) -> (FieldCandidates, Option<f64>) {
    let no_path = |f: &FieldCandidates| {
        f.pairs
            .iter()
            .filter(|p| p.status == PairStatus::NoPath)
            .count()
    };
    let mut best = field::generate(scenario);
    let mut refined = None;
    let mut cell = scenario.planner().grid_cell_m;
    for _ in 0..FIELD_REFINEMENTS {
        if no_path(&best) == 0 {
            break;
        }
        cell *= 0.5;
        let mut file = scenario.file().clone();
        file.planner.grid_cell_m = cell;
        // The finer grid must pass the same rules, the work limits among them.
        let Ok(finer) = Scenario::new(file, "refined grid") else {
            break;
        };
        let f = field::generate(&finer);
        if no_path(&f) < no_path(&best) {
            best = f;
            refined = Some(cell);
        }
    }
    (best, refined)
}

fn candidate_stage(name: StageName, missing: &[String], t0: Instant) -> Stage {
    Stage {
        name,
        status: if missing.is_empty() {
            StageStatus::Ok
        } else {
            StageStatus::Partial(format!("no path for {}", missing.join(", ")))
        },
        wall_ms: t0.elapsed().as_secs_f64() * 1e3,
        notes: Vec::new(),
        solves: Vec::new(),
    }
}

fn assign_reason(status: AssignStatus, candidates: &[Candidate]) -> String {
    match status {
        AssignStatus::Infeasible if candidates.is_empty() => {
            "infeasible: no candidate path for any vehicle".into()
        }
        AssignStatus::Infeasible => {
            "infeasible: no assignment meets the team sizes, arrival windows and attack-all".into()
        }
        AssignStatus::Limit => "stopped at the node or time limit without an assignment".into(),
        AssignStatus::NumericalFailure => "the LP relaxation failed numerically".into(),
        AssignStatus::Unavailable => {
            "planner.assign.solver names a solver this build leaves out (cargo feature)".into()
        }
        AssignStatus::Optimal | AssignStatus::Feasible { .. } => "ok".into(),
    }
}

fn team_reason(scenario: &Scenario, t: &TimedTeam) -> String {
    let why = team_status_words(scenario, t);
    match t.rejected.last() {
        Some(last) if !matches!(t.status, TeamStatus::Ok) => format!(
            "{why} ({} candidate{} rejected; last: {last})",
            t.rejected.len(),
            if t.rejected.len() == 1 { "" } else { "s" }
        ),
        _ => why,
    }
}

fn team_status_words(scenario: &Scenario, t: &TimedTeam) -> String {
    let target = &scenario.targets()[t.target].id;
    let vehicle = |v: VehicleIx| scenario.vehicles()[v].id.to_string();
    match t.status {
        TeamStatus::Ok => format!("{target}: ok"),
        TeamStatus::NoCommonTime => {
            format!("{target}: the members' arrival windows do not meet (stretching is off)")
        }
        TeamStatus::EntryCrowded => {
            format!("{target}: the entry points cannot be spread the configured angle apart")
        }
        TeamStatus::StretchFailed(v) => format!(
            "{target}: {}'s path could be neither stretched nor given a loiter orbit",
            vehicle(v)
        ),
        TeamStatus::TurnRadius(v) => format!(
            "{target}: {}'s path cannot be flown at its minimum turn radius",
            vehicle(v)
        ),
        TeamStatus::Unsafe(v) => format!(
            "{target}: every candidate of {} breaks a hard constraint once timed",
            vehicle(v)
        ),
    }
}

/// What the assignment chose for one vehicle and what timing flies, with the reason when
/// they differ.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Choice {
    /// The vehicle's id.
    pub vehicle: String,
    /// The candidate the assignment chose (its source, e.g. `field:steady`), if sent.
    pub assigned: Option<String>,
    /// The candidate timing flies, if timed.
    pub flown: Option<String>,
    /// Why they differ (None when they do not).
    pub reason: Option<String>,
}

impl Plan {
    /// For every vehicle: the assignment's candidate, the flown one, and why they differ.
    /// Timing re-picks among a member's candidates for its target at TOT* unless
    /// `[planner.timing] keep_assigned_paths` is set, and drops a candidate that a hard
    /// constraint blocks once timed.
    pub fn choices(&self, scenario: &Scenario) -> Vec<Choice> {
        let chosen = self.assignment.as_ref().map(|a| a.chosen.as_slice());
        let criterion = scenario.planner().timing.criterion;
        VehicleIx::all(scenario.vehicles().len())
            .map(|v| {
                let id = scenario.vehicles()[v].id.to_string();
                let assigned = chosen.and_then(|c| c.get(v.0).copied().flatten());
                let team = self.teams.iter().find(|t| t.vehicles.contains(&v));
                let flown = team.and_then(|t| t.members.iter().find(|m| m.vehicle == v));
                let source = |i: usize| self.candidates[i].source.to_string();
                let reason = match (assigned, flown) {
                    (Some(a), Some(f)) if a == f.candidate => None,
                    (Some(a), _) => Some(team.map_or_else(
                        || "not timed".to_owned(),
                        |t| departure_reason(t, &id, &source(a), criterion, flown.is_some()),
                    )),
                    (None, _) => None,
                };
                Choice {
                    vehicle: id,
                    assigned: assigned.map(source),
                    flown: flown.map(|m| source(m.candidate)),
                    reason,
                }
            })
            .collect()
    }
}

/// Why timing did not fly the assigned candidate `source` of vehicle `id` in `team`.
fn departure_reason(
    team: &TimedTeam,
    id: &str,
    source: &str,
    criterion: crate::scenario::TotCriterion,
    timed: bool,
) -> String {
    let prefix = format!("{id} {source}: ");
    if let Some(why) = team.rejected.iter().find_map(|r| r.strip_prefix(&prefix)) {
        return format!("the assigned candidate was dropped: {why}");
    }
    if let Some(kept) = team
        .rejected
        .iter()
        .find(|r| r.contains("keep_assigned_paths"))
    {
        return kept.clone();
    }
    if !timed {
        return format!("the team was not timed ({})", team.status.as_str());
    }
    let name = match criterion {
        crate::scenario::TotCriterion::Sum => "sum",
        crate::scenario::TotCriterion::Max => "max",
        crate::scenario::TotCriterion::Earliest => "earliest",
    };
    format!(
        "timing re-picked at TOT*: a lower coordination cost on this candidate (criterion {name}; \
         [planner.timing] keep_assigned_paths = true keeps the assignment's)"
    )
}
