//! One run, inside the child process the runner starts (`coplan suite exec`): the job comes
//! as JSON on standard input, the [`Metrics`] go out as JSON on standard output.

use super::record::{AssignmentRecord, FieldRecord, Metrics, SimRecord, StageRecord, TeamRecord};
use super::{Configuration, Fault, InstanceKey, with_overrides};
use crate::Scenario;
use crate::plan::{Plan, plan};
use crate::sim::{EventKind, simulate};
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// What the runner hands a child.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Job {
    pub instance: InstanceKey,
    pub configuration: Configuration,
    /// The memory cap (data segment), MiB.
    pub memory_mb: u64,
}

/// The instance under `c`'s overrides (validated as a scenario file is).
pub fn configured(s: &Scenario, c: &Configuration) -> crate::Result<Scenario> {
    if c.set.is_empty() {
        return Ok(s.clone());
    }
    with_overrides(s, &c.set)
}

/// Runs `job`: generates the instance, applies the configuration, plans (and flies).
/// A configured fault happens first.
pub fn run(job: &Job) -> Result<Metrics, String> {
    if let Some(fault) = job.configuration.fault {
        inject(fault);
    }
    let base = job.instance.scenario()?;
    let s = configured(&base, &job.configuration).map_err(|e| e.to_string())?;
    let start = Instant::now();
    let p = plan(&s, s.planner().method);
    let sim = (job.configuration.simulate && p.ok()).then(|| sim_record(&s, &p));
    let mut metrics = plan_metrics(&s, &p);
    metrics.sim = sim;
    metrics.work_ms = start.elapsed().as_secs_f64() * 1e3;
    metrics.peak_rss_mb = peak_rss_mb();
    Ok(metrics)
}

/// Caps this process's data (heap and private writable mappings: RLIMIT_DATA) at `mb` MiB,
/// so that running out of memory ends the run (an allocation failure aborts it) instead of
/// the machine's other work. The data limit rather than the address space: glibc reserves
/// 64 MiB of address space per malloc arena and thread, which would count against a cap of
/// the address space on a machine of many cores without being used.
#[cfg(unix)]
pub fn cap_memory(mb: u64) -> Result<(), String> {
    let bytes = mb.saturating_mul(1 << 20);
    let limit = libc::rlimit {
        rlim_cur: bytes as libc::rlim_t,
        rlim_max: bytes as libc::rlim_t,
    };
    // SAFETY: setrlimit reads the struct it is given and changes only this process's limit.
    let rc = unsafe { libc::setrlimit(libc::RLIMIT_DATA, &limit) };
    if rc == 0 {
        Ok(())
    } else {
        Err(format!(
            "cannot cap memory at {mb} MiB: {}",
            std::io::Error::last_os_error()
        ))
    }
}

/// Makes the system end this process when the runner that started it dies (Linux), so that a
/// killed sweep leaves no hanging run behind.
#[cfg(target_os = "linux")]
pub fn die_with_parent() {
    // SAFETY: PR_SET_PDEATHSIG takes a signal number and changes only this process.
    unsafe {
        libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL);
    }
}

/// Nothing to do where the system has no parent-death signal.
#[cfg(not(target_os = "linux"))]
pub fn die_with_parent() {}

/// No cap where there is no setrlimit.
#[cfg(not(unix))]
pub fn cap_memory(_mb: u64) -> Result<(), String> {
    Ok(())
}

/// The failure a test configuration asks for.
fn inject(fault: Fault) {
    match fault {
        Fault::Hang => loop {
            std::thread::sleep(std::time::Duration::from_secs(3600));
        },
        Fault::Crash => std::process::abort(),
        Fault::Oom => {
            let mut hoard: Vec<Vec<u8>> = Vec::new();
            loop {
                // Touched, so that the pages are real without a cap too.
                hoard.push(vec![1; 64 << 20]);
            }
        }
    }
}

fn plan_metrics(s: &Scenario, p: &Plan) -> Metrics {
    let stages = p
        .stages
        .iter()
        .map(|st| StageRecord {
            name: st.name.to_string(),
            status: st.status.to_string(),
            ok: st.ok(),
            wall_ms: st.wall_ms,
        })
        .collect();
    let assign = &s.planner().assign;
    let assignment = p.assignment.as_ref().map(|a| AssignmentRecord {
        solver: assign.solver.as_str().into(),
        objective_kind: assign.objective.as_str().into(),
        status: a.status.as_str().into(),
        objective: finite(a.objective),
        bound: finite(a.bound),
        gap: finite(a.gap),
        nodes: a.nodes,
        lp_iterations: a.lp_iterations,
    });
    let field = p.field.as_ref().map(|f| {
        let stats = &f.steady_stats;
        FieldRecord {
            solves: stats.len(),
            iterations: stats.iter().map(|st| st.iterations).sum(),
            iterations_max: stats.iter().map(|st| st.iterations).max().unwrap_or(0),
            rounds_max: stats.iter().map(|st| st.rounds).max().unwrap_or(0),
            componentwise_residual_max: stats
                .iter()
                .map(|st| st.componentwise_residual)
                .fold(0.0, f64::max),
            convergence_factor_max: stats
                .iter()
                .map(|st| st.convergence_factor)
                .fold(0.0, f64::max),
        }
    });
    let teams = p
        .teams
        .iter()
        .map(|t| {
            let arrivals = t.members.iter().map(|m| m.arrival_s);
            let spread = arrivals
                .clone()
                .fold(None, |acc: Option<(f64, f64)>, a| {
                    Some(acc.map_or((a, a), |(lo, hi)| (lo.min(a), hi.max(a))))
                })
                .map(|(lo, hi)| hi - lo);
            TeamRecord {
                target: s.targets()[t.target].id.to_string(),
                status: t.status.as_str().into(),
                members: t.members.len(),
                tot_s: t.tot_s,
                arrival_spread_s: spread,
            }
        })
        .collect();
    let members = || p.teams.iter().flat_map(|t| &t.members);
    let shapes = s.known_keep_out_bare();
    let clearance = members()
        .map(|m| shapes.clearance(&m.path))
        .filter(|c| c.is_finite())
        .fold(None, |acc: Option<f64>, c| {
            Some(acc.map_or(c, |a| a.min(c)))
        });
    Metrics {
        method: p.method.as_str().into(),
        plan_status: p.status(),
        plan_ok: p.ok(),
        stages,
        assignment,
        field,
        teams,
        total_length_m: members().fold(0.0, |sum, m| sum + m.path.length()),
        total_exposure: members().fold(0.0, |sum, m| sum + m.exposure),
        min_clearance_m: clearance,
        sim: None,
        work_ms: 0.0,
        peak_rss_mb: None,
    }
}

fn sim_record(s: &Scenario, p: &Plan) -> SimRecord {
    let sim = simulate(s, p);
    let count = |f: fn(&EventKind) -> bool| sim.events.iter().filter(|e| f(&e.kind)).count();
    SimRecord {
        status: sim.status.to_string(),
        ok: sim.status.is_ok(),
        popups_detected: count(|k| matches!(k, EventKind::PopupDetected { .. })),
        replans: count(|k| matches!(k, EventKind::Replanned { .. })),
        min_clearance_m: sim
            .min_clearance_m
            .iter()
            .copied()
            .filter(|c| c.is_finite())
            .reduce(f64::min),
        wall_ms: sim.wall_ms,
    }
}

/// `v` when it is a number (JSON has no NaN or infinity).
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// This process's peak resident memory, MiB (Linux: VmHWM).
pub fn peak_rss_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}
