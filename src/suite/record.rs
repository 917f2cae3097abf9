//! One JSON line per run (`coplan suite run`'s output; docs/suite.md lists every field).

use serde::{Deserialize, Serialize};

/// What became of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RunStatus {
    /// The plan (and the flight, when simulated) is OK.
    Ok,
    /// It ran to the end; the plan or the flight is not OK (see `metrics`).
    Failed,
    /// coplan refused the run with an error (e.g. an override the scenario rejects).
    Error,
    /// Killed at the manifest's `timeout_s`.
    Timeout,
    /// The process died (a panic, an abort, a signal).
    Crash,
    /// It ran out of memory (the manifest's `memory_mb`, or the system's).
    Oom,
}

impl RunStatus {
    /// The name used in the JSON lines and reports.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Ok => "ok",
            Self::Failed => "failed",
            Self::Error => "error",
            Self::Timeout => "timeout",
            Self::Crash => "crash",
            Self::Oom => "oom",
        }
    }
}

/// One line of a results file.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct RunRecord {
    /// Stable id (instance hash, configuration, repeat).
    pub run_id: String,
    /// The manifest's name.
    pub suite: String,
    /// coplan's version and the git commit it was built from (`unknown` outside git).
    pub coplan_version: String,
    pub git_commit: String,
    /// The instance: id, family, size, seed and content hash.
    pub instance: String,
    pub family: String,
    pub size: Option<u32>,
    pub seed: u64,
    pub instance_hash: String,
    /// The configuration's name and its overrides.
    pub configuration: String,
    pub overrides: serde_json::Value,
    pub simulate: bool,
    /// 0-based.
    pub repeat: u32,
    /// The manifest's limits of the run: wall time, s, and memory, MiB.
    pub timeout_s: f64,
    pub memory_mb: u64,
    pub status: RunStatus,
    /// Why, for every status but `ok` (the error, the signal, the plan's status).
    pub message: Option<String>,
    /// Wall time of the whole child process, ms.
    pub wall_ms: f64,
    /// What the run measured (absent when it did not finish).
    pub metrics: Option<Metrics>,
}

/// What one finished run measured.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Metrics {
    /// Candidate generator(s).
    pub method: String,
    /// The plan's status line.
    pub plan_status: String,
    pub plan_ok: bool,
    /// Every stage in order.
    pub stages: Vec<StageRecord>,
    pub assignment: Option<AssignmentRecord>,
    /// The steady field solves (one per target), when the field ran.
    pub field: Option<FieldRecord>,
    pub teams: Vec<TeamRecord>,
    /// Sum over every flown path, m; sum of their exposures (Eq. 1's integral).
    pub total_length_m: f64,
    pub total_exposure: f64,
    /// Smallest distance of a flown path from a known critical area or obstacle, m (null
    /// without any).
    pub min_clearance_m: Option<f64>,
    /// The flight, when the configuration simulates.
    pub sim: Option<SimRecord>,
    /// Planning (and flying) inside the child, ms.
    pub work_ms: f64,
    /// The child's peak resident memory, MiB (null where the system does not say).
    pub peak_rss_mb: Option<f64>,
}

/// A stage of the plan.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct StageRecord {
    pub name: String,
    pub status: String,
    pub ok: bool,
    pub wall_ms: f64,
}

/// The assignment's solve.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct AssignmentRecord {
    pub solver: String,
    pub objective_kind: String,
    pub status: String,
    /// Objective, bound and relative gap; null where the solve has none (infeasible, no
    /// incumbent).
    pub objective: Option<f64>,
    pub bound: Option<f64>,
    pub gap: Option<f64>,
    pub nodes: usize,
    pub lp_iterations: u64,
}

/// The steady field solves.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct FieldRecord {
    pub solves: usize,
    /// PCG iterations, summed and the most in one solve.
    pub iterations: usize,
    pub iterations_max: usize,
    /// The most correction rounds of one solve (each reaches ~8 more orders of magnitude of
    /// a field that spans many).
    pub rounds_max: usize,
    /// The largest componentwise backward error left, and the worst convergence factor.
    pub componentwise_residual_max: f64,
    pub convergence_factor_max: f64,
}

/// A team of the plan.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct TeamRecord {
    pub target: String,
    pub status: String,
    pub members: usize,
    /// Time over target, s (null when the team could not be timed).
    pub tot_s: Option<f64>,
    /// Latest minus earliest planned arrival, s.
    pub arrival_spread_s: Option<f64>,
}

/// The simulated flight.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct SimRecord {
    pub status: String,
    pub ok: bool,
    pub popups_detected: usize,
    pub replans: usize,
    /// Smallest clearance of any flown track, m.
    pub min_clearance_m: Option<f64>,
    pub wall_ms: f64,
}
