//! `coplan suite`: list, write and run a benchmark suite's instances (docs/suite.md).

use anyhow::{Context, Result};
use coplan::suite::exec::{self, Job};
use coplan::suite::runner::{Ended, RunOptions, run_suite};
use coplan::suite::{Shard, Suite};
#[cfg(feature = "suite-db")]
use coplan::suite::{db as suite_db, report as suite_report};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::{IsTerminal, Read as _};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// Arguments of `coplan suite`.
#[derive(clap::Args)]
pub struct SuiteArgs {
    #[command(subcommand)]
    pub command: SuiteCommand,
}

#[derive(clap::Subcommand)]
pub enum SuiteCommand {
    /// Print the suite's instances (id, family, size, seed, content hash) and its runs.
    List {
        /// Suite manifest (TOML).
        manifest: PathBuf,
    },
    /// Write every instance as a scenario file DIR/<instance id>.toml.
    Make {
        /// Suite manifest (TOML).
        manifest: PathBuf,
        /// Output folder.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Run every (instance × configuration × repeat) of a shard, each in a child process
    /// with the manifest's time limit and memory cap; one JSON line per run.
    Run {
        /// Suite manifest (TOML).
        manifest: PathBuf,
        /// Run part I of N (0 ≤ I < N), e.g. `--shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`.
        #[arg(long)]
        shard: Option<String>,
        /// Keep the runs already in the output file and run only the others.
        #[arg(long)]
        resume: bool,
        /// Results file (JSON lines).
        #[arg(short, long, default_value = "results/suite.jsonl")]
        output: PathBuf,
        /// Runs at a time.
        #[arg(short, long, default_value_t = 1)]
        jobs: usize,
    },
    /// Load results files (JSON lines) into a SQLite database; with a manifest, report which
    /// of its runs each build of coplan in the database lacks.
    Merge {
        /// Results files.
        #[arg(required = true)]
        results: Vec<PathBuf>,
        /// The database (created when missing; merges accumulate).
        #[arg(long)]
        db: PathBuf,
        /// Check the database against this manifest's runs.
        #[arg(long)]
        manifest: Option<PathBuf>,
    },
    /// Write report.md, CSV tables and performance profiles (SVG) from a results database.
    Report {
        /// The database `suite merge` wrote.
        db: PathBuf,
        /// Output folder.
        #[arg(short, long, default_value = "report")]
        output: PathBuf,
        /// Shift of the geometric mean of times, ms.
        #[arg(long, default_value_t = 10.0)]
        shift_ms: f64,
    },
    /// One run, for `suite run`'s child processes: the job as JSON on standard input.
    #[command(hide = true)]
    Exec,
}

pub fn run(args: &SuiteArgs) -> Result<ExitCode> {
    match &args.command {
        SuiteCommand::List { manifest } => list(&load(manifest)?),
        SuiteCommand::Make { manifest, output } => make(&load(manifest)?, output),
        SuiteCommand::Run {
            manifest,
            shard,
            resume,
            output,
            jobs,
        } => {
            let shard = match shard {
                Some(text) => Shard::parse(text).map_err(anyhow::Error::msg)?,
                None => Shard::ALL,
            };
            let opts = RunOptions {
                program: std::env::current_exe().context("cannot find the coplan executable")?,
                shard,
                resume: *resume,
                output: output.clone(),
                jobs: *jobs,
            };
            sweep(&load(manifest)?, &opts)
        }
        SuiteCommand::Merge {
            results,
            db,
            manifest,
        } => merge(results, db, manifest.as_deref()),
        SuiteCommand::Report {
            db,
            output,
            shift_ms,
        } => report(db, output, *shift_ms),
        SuiteCommand::Exec => exec_job(),
    }
}

fn load(path: &std::path::Path) -> Result<Suite> {
    Suite::load(path).map_err(anyhow::Error::msg)
}

fn list(suite: &Suite) -> Result<ExitCode> {
    for inst in &suite.instances {
        let size = inst.key.size.map_or("-".into(), |s| s.to_string());
        outln!(
            "{:<28} {:<14} {:>6} {:>8}  {}",
            inst.id,
            inst.key.family.as_str(),
            size,
            inst.key.seed,
            &inst.hash[..16]
        );
    }
    let m = &suite.manifest;
    outln!(
        "{}: {} instances × {} configurations × {} repeats = {} runs",
        m.name,
        suite.instances.len(),
        m.configurations.len(),
        m.repeats,
        suite.runs().len()
    );
    Ok(ExitCode::SUCCESS)
}

fn make(suite: &Suite, dir: &std::path::Path) -> Result<ExitCode> {
    for inst in &suite.instances {
        let s = inst.key.scenario().map_err(anyhow::Error::msg)?;
        let text = toml::to_string(s.file()).context("cannot write a scenario as TOML")?;
        super::write_file(&dir.join(format!("{}.toml", inst.id)), &text)?;
    }
    outln!(
        "wrote {} scenarios to {}",
        suite.instances.len(),
        dir.display()
    );
    Ok(ExitCode::SUCCESS)
}

fn sweep(suite: &Suite, opts: &RunOptions) -> Result<ExitCode> {
    let mut progress = Progress::new();
    let tally = run_suite(suite, opts, |e| progress.ended(&e)).map_err(anyhow::Error::msg)?;
    progress.finish();
    let counts: Vec<String> = tally
        .by_status
        .iter()
        .map(|(s, n)| format!("{n} {s}"))
        .collect();
    outln!(
        "{}: {} runs in shard {}/{}; {} already done; ran {} ({}); wrote {}",
        suite.manifest.name,
        tally.in_shard,
        opts.shard.index,
        opts.shard.count,
        tally.skipped,
        tally.ran(),
        if counts.is_empty() {
            "none".into()
        } else {
            counts.join(", ")
        },
        opts.output.display()
    );
    Ok(ExitCode::SUCCESS)
}

/// Without the `suite-db` feature there is no SQLite: `merge` and `report` say how to get it.
#[cfg(not(feature = "suite-db"))]
fn merge(_: &[PathBuf], _: &Path, _: Option<&Path>) -> Result<ExitCode> {
    no_database()
}

#[cfg(not(feature = "suite-db"))]
fn report(_: &Path, _: &Path, _: f64) -> Result<ExitCode> {
    no_database()
}

#[cfg(not(feature = "suite-db"))]
fn no_database() -> Result<ExitCode> {
    anyhow::bail!(
        "this coplan was built without the `suite-db` feature (SQLite); rebuild with the default features: cargo build --release"
    )
}

#[cfg(feature = "suite-db")]
fn merge(results: &[PathBuf], db: &Path, manifest: Option<&Path>) -> Result<ExitCode> {
    let mut conn = suite_db::open(db).map_err(anyhow::Error::msg)?;
    let files: Vec<&Path> = results.iter().map(PathBuf::as_path).collect();
    let tally = suite_db::merge(&mut conn, &files).map_err(anyhow::Error::msg)?;
    outln!(
        "merged {} records into {} ({} new)",
        tally.records,
        db.display(),
        tally.added
    );
    if !tally.bad_lines.is_empty() {
        eprintln!(
            "coplan: warning: {} lines are not run records (cut short?): {}",
            tally.bad_lines.len(),
            tally.bad_lines.join(", ")
        );
    }
    let Some(path) = manifest else {
        return Ok(ExitCode::SUCCESS);
    };
    let suite = load(path)?;
    let total = suite.runs().len();
    let mut complete = true;
    let builds = suite_db::runs_by_build(&conn).map_err(anyhow::Error::msg)?;
    for ((version, commit), ids) in &builds {
        let missing = suite_db::missing(&suite, ids);
        complete &= missing.is_empty();
        outln!(
            "build {version} ({}): {} of {total} runs of {}{}",
            &commit[..commit.len().min(12)],
            total - missing.len(),
            suite.manifest.name,
            if missing.is_empty() {
                " (complete)"
            } else {
                "; missing:"
            }
        );
        for r in missing.iter().take(20) {
            let (inst, conf) = (
                &suite.instances[r.instance],
                &suite.manifest.configurations[r.configuration],
            );
            outln!("  {} {} {} repeat {}", r.id, inst.id, conf.name, r.repeat);
        }
        if missing.len() > 20 {
            outln!("  … and {} more", missing.len() - 20);
        }
    }
    Ok(if complete && !builds.is_empty() {
        ExitCode::SUCCESS
    } else {
        super::nothing_usable(format!("the database lacks runs of {}", path.display()))
    })
}

#[cfg(feature = "suite-db")]
fn report(db: &Path, dir: &Path, shift_ms: f64) -> Result<ExitCode> {
    if !(shift_ms.is_finite() && shift_ms >= 0.0) {
        anyhow::bail!("--shift-ms {shift_ms}: must be a number of milliseconds ≥ 0, e.g. 10");
    }
    if !db.is_file() {
        anyhow::bail!(
            "{}: no such database; make one with `coplan suite merge RESULTS.jsonl --db {}`",
            db.display(),
            db.display()
        );
    }
    let conn = suite_db::open(db).map_err(anyhow::Error::msg)?;
    let files = suite_report::report(&conn, shift_ms).map_err(anyhow::Error::msg)?;
    let names: Vec<&str> = files.iter().map(|(n, _)| *n).collect();
    coplan::report::write_folder(dir, &files, &names)?;
    outln!("wrote {} ({})", dir.display(), names.join(", "));
    Ok(ExitCode::SUCCESS)
}

/// A bar with counts and ETA on a terminal; otherwise a plain line every 10 s and at the end.
struct Progress {
    bar: Option<ProgressBar>,
    last_line: Instant,
    not_ok: usize,
}

impl Progress {
    fn new() -> Self {
        let wanted = std::env::var("COPLAN_PROGRESS").map_or(true, |v| v != "0");
        let bar = (wanted && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::new(0);
            let style = ProgressStyle::with_template(
                "{prefix} [{elapsed_precise}] {bar:30} {pos}/{len} runs, ETA {eta} {msg}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar());
            bar.set_style(style);
            bar.set_prefix("suite");
            bar.enable_steady_tick(Duration::from_millis(200));
            bar
        });
        Self {
            bar,
            last_line: Instant::now(),
            not_ok: 0,
        }
    }

    fn ended(&mut self, e: &Ended<'_>) {
        if e.record.status != coplan::suite::record::RunStatus::Ok {
            self.not_ok += 1;
        }
        if let Some(bar) = &self.bar {
            bar.set_length(e.total as u64);
            bar.set_position(e.done as u64);
            bar.set_message(format!("({} not ok)", self.not_ok));
            return;
        }
        if self.last_line.elapsed() >= Duration::from_secs(10) || e.done == e.total {
            self.last_line = Instant::now();
            eprintln!(
                "suite: {}/{} runs ({} not ok); last {} {} {}",
                e.done,
                e.total,
                self.not_ok,
                e.record.instance,
                e.record.configuration,
                e.record.status.as_str()
            );
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// The child's side: the job from standard input, the metrics to standard output.
fn exec_job() -> Result<ExitCode> {
    let mut text = String::new();
    std::io::stdin()
        .read_to_string(&mut text)
        .context("cannot read the job from standard input")?;
    let job: Job = serde_json::from_str(&text).context("the job is not valid JSON")?;
    exec::die_with_parent();
    exec::cap_memory(job.memory_mb).map_err(anyhow::Error::msg)?;
    let metrics = exec::run(&job).map_err(anyhow::Error::msg)?;
    outln!(
        "{}",
        serde_json::to_string(&metrics).context("cannot write the metrics")?
    );
    Ok(ExitCode::SUCCESS)
}
