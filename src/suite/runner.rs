//! Runs a suite's runs, each in a child process (`<program> suite exec`), with the
//! manifest's wall-time limit and memory cap, and appends one JSON line per run to the
//! results file as each ends. A hang, a crash or running out of memory becomes the run's
//! status and the sweep goes on (as OMPL's benchmarking records them).

use super::exec::Job;
use super::record::{Metrics, RunRecord, RunStatus};
use super::{Run, Shard, Suite};
use std::collections::BTreeSet;
use std::io::{BufRead as _, Read, Write as _};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// How a sweep runs.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// The coplan executable the children run.
    pub program: PathBuf,
    /// Which part of the suite.
    pub shard: Shard,
    /// Keep the results file's runs and skip their ids; otherwise the file is started anew.
    pub resume: bool,
    /// The results file (JSON lines).
    pub output: PathBuf,
    /// Runs at a time (child processes).
    pub jobs: usize,
}

/// What a sweep did.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Tally {
    /// Runs of the shard.
    pub in_shard: usize,
    /// Of those, found in the results file already (`--resume`).
    pub skipped: usize,
    /// Run now, by status name.
    pub by_status: std::collections::BTreeMap<&'static str, usize>,
}

impl Tally {
    /// Runs run now.
    pub fn ran(&self) -> usize {
        self.by_status.values().sum()
    }
}

/// A run that ended, for the caller's progress display.
pub struct Ended<'a> {
    pub record: &'a RunRecord,
    /// Runs ended so far and runs to do in this sweep.
    pub done: usize,
    pub total: usize,
}

/// The run ids already in a results file (lines that do not parse, such as one cut short
/// by a kill, are not counted: that run is run again).
pub fn completed_ids(path: &Path) -> Result<BTreeSet<String>, String> {
    let file = match std::fs::File::open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(BTreeSet::new()),
        Err(e) => return Err(format!("cannot read {}: {e}", path.display())),
    };
    let mut ids = BTreeSet::new();
    for line in std::io::BufReader::new(file).lines() {
        let line = line.map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        if let Ok(r) = serde_json::from_str::<RunRecord>(&line) {
            ids.insert(r.run_id);
        }
    }
    Ok(ids)
}

/// Runs the shard's runs (those not yet in the results file with `resume`), `jobs` at a
/// time; `ended` is called as each one ends, after its line is written.
pub fn run_suite(
    suite: &Suite,
    opts: &RunOptions,
    mut ended: impl FnMut(Ended<'_>),
) -> Result<Tally, String> {
    let done = if opts.resume {
        completed_ids(&opts.output)?
    } else {
        BTreeSet::new()
    };
    let shard_runs: Vec<Run> = suite
        .runs()
        .into_iter()
        .filter(|r| opts.shard.holds(&r.id))
        .collect();
    let mut tally = Tally {
        in_shard: shard_runs.len(),
        ..Tally::default()
    };
    let todo: Vec<Run> = shard_runs
        .into_iter()
        .filter(|r| !done.contains(&r.id))
        .collect();
    tally.skipped = tally.in_shard - todo.len();
    let mut out = open_results(&opts.output, opts.resume)?;
    let next = AtomicUsize::new(0);
    let (tx, rx) = mpsc::channel::<RunRecord>();
    std::thread::scope(|scope| -> Result<(), String> {
        for _ in 0..opts.jobs.clamp(1, todo.len().max(1)) {
            let tx = tx.clone();
            let (todo, next) = (&todo, &next);
            scope.spawn(move || {
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(run) = todo.get(k) else { break };
                    if tx
                        .send(execute(suite, run, &opts.program, opts.jobs))
                        .is_err()
                    {
                        break;
                    }
                }
            });
        }
        drop(tx);
        for (k, record) in rx.iter().enumerate() {
            let line = serde_json::to_string(&record).expect("a run record serialises");
            writeln!(out, "{line}")
                .and_then(|()| out.flush())
                .map_err(|e| format!("cannot write {}: {e}", opts.output.display()))?;
            *tally.by_status.entry(record.status.as_str()).or_default() += 1;
            ended(Ended {
                record: &record,
                done: k + 1,
                total: todo.len(),
            });
        }
        Ok(())
    })?;
    Ok(tally)
}

/// The results file, appended to (`resume`, after ending a line a kill cut short) or new.
fn open_results(path: &Path, resume: bool) -> Result<std::fs::File, String> {
    let err = |e: std::io::Error| format!("cannot write {}: {e}", path.display());
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(err)?;
    }
    if !resume {
        return std::fs::File::create(path).map_err(err);
    }
    let cut_short = std::fs::read(path)
        .map(|b| b.last().is_some_and(|&c| c != b'\n'))
        .unwrap_or(false);
    let mut f = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(err)?;
    if cut_short {
        writeln!(f).map_err(err)?;
    }
    Ok(f)
}

/// Runs one run in a child process (one of `jobs` at a time) and reads what became of it.
pub fn execute(suite: &Suite, run: &Run, program: &Path, jobs: usize) -> RunRecord {
    let m = &suite.manifest;
    let (inst, conf) = (
        &suite.instances[run.instance],
        &m.configurations[run.configuration],
    );
    let job = Job {
        instance: inst.key,
        configuration: conf.clone(),
        memory_mb: m.memory_mb,
    };
    let start = Instant::now();
    let (status, message, metrics) = match child(program, &job, m.timeout_s, jobs) {
        Ok(ended) => classify(ended, m.timeout_s),
        Err(e) => (RunStatus::Error, Some(e), None),
    };
    RunRecord {
        run_id: run.id.clone(),
        suite: m.name.clone(),
        coplan_version: env!("CARGO_PKG_VERSION").into(),
        git_commit: env!("COPLAN_GIT_COMMIT").into(),
        instance: inst.id.clone(),
        family: inst.key.family.as_str().into(),
        size: inst.key.size,
        seed: inst.key.seed,
        instance_hash: inst.hash.clone(),
        configuration: conf.name.clone(),
        overrides: serde_json::to_value(&conf.set).expect("a TOML table is JSON"),
        simulate: conf.simulate,
        repeat: run.repeat,
        timeout_s: m.timeout_s,
        memory_mb: m.memory_mb,
        status,
        message,
        wall_ms: start.elapsed().as_secs_f64() * 1e3,
        metrics,
    }
}

/// How a child ended.
struct ChildEnd {
    /// Killed at the time limit.
    timed_out: bool,
    code: Option<i32>,
    signal: Option<i32>,
    stdout: String,
    stderr: String,
}

/// Starts `program suite exec`, hands it the job, and waits at most `timeout_s`. Each child
/// gets its share of the cores (`COPLAN_THREADS` = cores / `jobs`, unless set), so that
/// runs side by side do not time each other's threads.
fn child(program: &Path, job: &Job, timeout_s: f64, jobs: usize) -> Result<ChildEnd, String> {
    let mut cmd = Command::new(program);
    if std::env::var_os("COPLAN_THREADS").is_none() {
        let cores = std::thread::available_parallelism().map_or(1, usize::from);
        cmd.env("COPLAN_THREADS", (cores / jobs.max(1)).max(1).to_string());
    }
    let mut proc = cmd
        .args(["suite", "exec"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start {}: {e}", program.display()))?;
    let text = serde_json::to_string(job).expect("a job serialises");
    if let Some(mut stdin) = proc.stdin.take() {
        // A child that dies at once closes the pipe: its exit status says why.
        let _ = stdin.write_all(text.as_bytes());
    }
    let drain = |pipe: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut s = String::new();
            if let Some(mut p) = pipe {
                let _ = p.read_to_string(&mut s);
            }
            s
        })
    };
    let out = drain(
        proc.stdout
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let err = drain(
        proc.stderr
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let deadline = Instant::now() + Duration::from_secs_f64(timeout_s);
    let mut timed_out = false;
    let status = loop {
        match proc.try_wait() {
            Ok(Some(status)) => break status,
            Ok(None) if Instant::now() >= deadline => {
                timed_out = true;
                let _ = proc.kill();
                break proc.wait().map_err(|e| e.to_string())?;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => return Err(format!("cannot wait for the run: {e}")),
        }
    };
    Ok(ChildEnd {
        timed_out,
        code: status.code(),
        signal: signal_of(&status),
        stdout: out.join().unwrap_or_default(),
        stderr: err.join().unwrap_or_default(),
    })
}

#[cfg(unix)]
fn signal_of(status: &std::process::ExitStatus) -> Option<i32> {
    use std::os::unix::process::ExitStatusExt as _;
    status.signal()
}

#[cfg(not(unix))]
fn signal_of(_: &std::process::ExitStatus) -> Option<i32> {
    None
}

/// The Rust runtime's message when an allocation fails (it then aborts).
const ALLOCATION_FAILED: &str = "memory allocation of";
const SIGKILL: i32 = 9;

fn classify(end: ChildEnd, timeout_s: f64) -> (RunStatus, Option<String>, Option<Metrics>) {
    let tail = last_line(&end.stderr);
    if end.timed_out {
        return (
            RunStatus::Timeout,
            Some(format!("killed at the time limit of {timeout_s} s")),
            None,
        );
    }
    if let Some(line) = end.stderr.lines().find(|l| l.contains(ALLOCATION_FAILED)) {
        return (RunStatus::Oom, Some(line.trim().to_owned()), None);
    }
    if let Some(sig) = end.signal {
        // SIGKILL that we did not send: the system's out-of-memory killer, as a rule.
        let status = if sig == SIGKILL {
            RunStatus::Oom
        } else {
            RunStatus::Crash
        };
        return (
            status,
            Some(format!("killed by signal {sig}; {tail}")),
            None,
        );
    }
    match (end.code, serde_json::from_str::<Metrics>(end.stdout.trim())) {
        (Some(0), Ok(m)) => {
            let ok = m.plan_ok && m.sim.as_ref().is_none_or(|s| s.ok);
            let why = (!ok).then(|| match &m.sim {
                Some(s) if m.plan_ok => format!("flight: {}", s.status),
                _ => format!("plan: {}", m.plan_status),
            });
            let status = if ok { RunStatus::Ok } else { RunStatus::Failed };
            (status, why, Some(m))
        }
        (Some(0), Err(e)) => (
            RunStatus::Error,
            Some(format!("the run's metrics do not parse: {e}")),
            None,
        ),
        (Some(1), _) => (RunStatus::Error, Some(tail), None),
        (code, _) => (
            RunStatus::Crash,
            Some(format!(
                "exit code {}; {tail}",
                code.map_or("none".into(), |c| c.to_string())
            )),
            None,
        ),
    }
}

/// A child's message from its standard error: a panic's location and message, else the
/// last line that is not a `note:`, or a placeholder.
fn last_line(stderr: &str) -> String {
    let lines: Vec<&str> = stderr.lines().map(str::trim).collect();
    if let Some(k) = lines.iter().position(|l| l.contains("panicked at")) {
        return lines[k..lines.len().min(k + 2)].join(" ");
    }
    lines
        .iter()
        .rev()
        .find(|l| !l.is_empty() && !l.starts_with("note:"))
        .map_or_else(|| "no message".into(), |l| (*l).to_owned())
}
