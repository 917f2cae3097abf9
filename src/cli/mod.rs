//! Subcommands of `coplan`. Exit codes: 0 ok, 1 error (message on stderr), 2 a stage ran but
//! is not OK.

/// `println!` that ignores a closed stdout (`coplan … | head` must not panic on the broken
/// pipe), as command-line tools usually do.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        $crate::cli::note_stdout(writeln!(std::io::stdout(), $($arg)*));
    }};
}

/// A write to standard output failed for a reason other than a closed pipe (`| head` is
/// fine; a full disk or /dev/full is an error the exit code must show).
static STDOUT_FAILED: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// Records the outcome of one write to standard output.
pub fn note_stdout(r: std::io::Result<()>) {
    if let Err(e) = r {
        if e.kind() != std::io::ErrorKind::BrokenPipe {
            if let Ok(mut slot) = STDOUT_FAILED.lock() {
                slot.get_or_insert(e.to_string());
            }
        }
    }
}

/// Flushes standard output; the first write error seen, if any.
pub fn stdout_error() -> Option<String> {
    use std::io::Write as _;
    note_stdout(std::io::stdout().flush());
    STDOUT_FAILED.lock().ok().and_then(|s| s.clone())
}

mod assign;
mod check;
mod compare;
mod field;
mod generate;
mod objectives;
mod overrides;
mod plan;
mod progress;
mod report;
mod roadmap;
mod show;
mod simulate;
mod suite;
mod timing;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use coplan::Scenario;
use coplan::solve_log;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Cooperative trajectory planning for teams of unmanned air vehicles.
#[derive(Parser)]
#[command(name = "coplan", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Print every optimiser call on standard error as it happens (solver, status,
    /// iterations, objective, wall time).
    #[arg(long, global = true)]
    verbose: bool,
    /// Test-only: make every call of this optimiser fail as if the solver had (repeatable),
    /// to see a failure reach the console, summary.md and plan.json.
    #[arg(long, global = true, value_enum, hide = true)]
    force_failure: Vec<coplan::solve_log::Solver>,
}

#[derive(Subcommand)]
enum Command {
    /// Validate a scenario and print a short summary.
    Check {
        /// Scenario file (.toml or .json); omitted: the built-in paper scenario.
        scenario: Option<PathBuf>,
    },
    /// Draw the battlefield as SVG.
    Show {
        /// Scenario file (.toml or .json); omitted: the built-in paper scenario.
        scenario: Option<PathBuf>,
        /// Output SVG file.
        #[arg(short, long, default_value = "map.svg")]
        output: PathBuf,
    },
    /// Compute the diffusion potential field and its candidate streamlines; draw and export them.
    Field(field::FieldArgs),
    /// Assign vehicles to targets (MILP, branch and bound over clarabel LPs); export the model.
    Assign(assign::AssignArgs),
    /// The whole initial plan: candidates, assignment, timing; a report folder for people and programs.
    Plan(ReportArgs),
    /// Both generators side by side on one scenario (paper §IV.A): TOT*, lengths, exposure, time.
    Compare(compare::CompareArgs),
    /// Every assignment objective on one candidate table, timed alike, side by side.
    Objectives(objectives::ObjectivesArgs),
    /// Fly the plan: pop-up threat detection, replanning, simultaneous arrival; sim.json and figures.
    Simulate(ReportArgs),
    /// Time each team: TOT*, distinct entry points, path stretching; draw the coordination functions.
    Timing(timing::TimingArgs),
    /// Write a random valid scenario of a family from a seed (the campaigns' and suites' instances).
    Generate(generate::GenerateArgs),
    /// Benchmark suites: list, write and run a manifest's instances under its configurations.
    Suite(suite::SuiteArgs),
    /// Re-draw a plan's report (summary.md and the figures) from its saved plan.json alone.
    Report {
        /// A plan.json written by `coplan plan` (it archives the scenario and the plan).
        file: PathBuf,
        /// Folder to write the report into (default: the file's own folder).
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
    /// Build the Voronoi roadmap and its k-shortest paths; draw them.
    Roadmap {
        /// Scenario file (.toml or .json); omitted: the built-in paper scenario.
        scenario: Option<PathBuf>,
        /// Output SVG.
        #[arg(short, long, default_value = "roadmap.svg")]
        output: PathBuf,
        /// Refine the k paths by convex programs and draw their seeds too (also on with
        /// `[planner.refine] enabled`).
        #[arg(long)]
        refine: bool,
    },
}

/// Arguments of the commands that write a report folder (`plan`, `simulate`).
#[derive(clap::Args)]
pub struct ReportArgs {
    /// Scenario file (.toml or .json); omitted: the built-in paper scenario.
    pub scenario: Option<PathBuf>,
    /// Report folder; the files go to DIR/<scenario name>-<hash>/ (see docs/cli.md).
    #[arg(short, long, default_value = "out")]
    pub output: PathBuf,
    /// Also write the report's JSON (plan.json, sim.json) here.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Candidate generator(s) (default: the scenario's `planner.method`).
    #[arg(long, value_enum)]
    pub method: Option<coplan::scenario::Method>,
    /// The assignment's MILP solver (default: the scenario's `planner.assign.solver`);
    /// `highs` needs a build with `--features highs`.
    #[arg(long, value_enum)]
    pub solver: Option<coplan::scenario::MilpSolver>,
    #[command(flatten)]
    pub overrides: overrides::Overrides,
}

/// Refines `candidates` (one or more vehicle–target sets) for a figure and prints one line
/// per candidate: seed and refined cost, and why the refinement stopped.
fn refine_drawn(s: &Scenario, candidates: &mut Vec<coplan::candidates::Candidate>) {
    let summary = coplan::refine::refine_candidates(s, candidates, &s.planner().refine);
    for c in candidates.iter() {
        if let Some(r) = &c.refinement {
            outln!(
                "  refined {} {} → {}: {:.2} → {:.2} km, cost {:.4} → {:.4} ({}, {} programs)",
                c.source,
                c.vehicle,
                c.target,
                r.seed_length_m / 1000.0,
                c.length_m / 1000.0,
                r.seed_cost,
                r.cost,
                r.stop,
                r.programs
            );
        }
    }
    outln!(
        "refinement: {} refined, {} kept as seeded, {} left out (same class as a cheaper seed), {} merged, {} convex programs",
        summary.refined,
        summary.seeds_kept,
        summary.same_class,
        summary.merged,
        summary.programs
    );
}

/// Exit code 2, "ran, nothing usable", with the reason on standard error.
pub fn nothing_usable(reason: impl std::fmt::Display) -> ExitCode {
    eprintln!("coplan: nothing usable: {reason}");
    ExitCode::from(2)
}

/// Parses the command line and runs the subcommand. A command line clap rejects exits 1 with
/// clap's message (2 is reserved for "ran, nothing usable"); `--help` and `--version` exit 0.
pub fn run() -> Result<ExitCode> {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let usage_error = e.use_stderr();
            // Printing help or a usage error fails only on a closed terminal; nothing to add.
            let _ = e.print();
            return Ok(ExitCode::from(u8::from(usage_error)));
        }
    };
    progress::install();
    let (verbose, forced) = (cli.verbose, cli.force_failure.clone());
    let (code, log) = solve_log::collecting(|| {
        solve_log::forcing(&forced, || {
            if verbose {
                solve_log::verbosely(|| dispatch(cli))
            } else {
                dispatch(cli)
            }
        })
    });
    // Whatever the command, a solve that was not optimal is one line on stderr.
    for line in solve_log::shortfalls(&log) {
        eprintln!("coplan: warning: solver: {line}");
    }
    let code = code?;
    if let Some(e) = stdout_error() {
        anyhow::bail!("cannot write to standard output: {e}");
    }
    Ok(code)
}

fn dispatch(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        Command::Check { scenario } => check::run(&load(scenario.as_deref())?),
        Command::Show { scenario, output } => show::run(&load(scenario.as_deref())?, &output),
        Command::Field(args) => field::run(&load(args.scenario.as_deref())?, &args),
        Command::Assign(args) => {
            let s = with_solver(load(args.scenario.as_deref())?, args.solver)?;
            assign::run(&args.overrides.apply(s)?, &args)
        }
        Command::Roadmap {
            scenario,
            output,
            refine,
        } => roadmap::run(&load(scenario.as_deref())?, &output, refine),
        Command::Plan(args) => {
            let s = with_solver(load(args.scenario.as_deref())?, args.solver)?;
            plan::run(&args.overrides.apply(s)?, &args)
        }
        Command::Compare(args) => {
            let s = args.overrides.apply(load(args.scenario.as_deref())?)?;
            compare::run(&s, &args)
        }
        Command::Objectives(args) => match args.scenario.as_deref().filter(|p| p.is_dir()) {
            Some(dir) => objectives::run_folder(dir, &args),
            None => {
                let s = args.overrides.apply(load(args.scenario.as_deref())?)?;
                objectives::run(&s, &args)
            }
        },
        Command::Simulate(args) => {
            let s = with_solver(load(args.scenario.as_deref())?, args.solver)?;
            simulate::run(&args.overrides.apply(s)?, &args)
        }
        Command::Timing(args) => timing::run(&load(args.scenario.as_deref())?, &args),
        Command::Generate(args) => generate::run(&args),
        Command::Suite(args) => suite::run(&args),
        Command::Report { file, output } => report::run(&file, output.as_deref()),
    }
}

/// Loads the scenario at `path`, or the built-in paper scenario.
fn load(path: Option<&Path>) -> Result<Scenario> {
    Ok(match path {
        Some(p) => Scenario::load(p)?,
        None => Scenario::paper()?,
    })
}

/// `s` with `planner.assign.solver` set by `--solver NAME` (unchanged without it).
fn with_solver(s: Scenario, solver: Option<coplan::scenario::MilpSolver>) -> Result<Scenario> {
    let Some(solver) = solver else {
        return Ok(s);
    };
    if !solver.available() {
        anyhow::bail!(
            "--solver {}: this coplan was built without the `highs` feature; rebuild with \
             `cargo build --release --features highs` (needs cmake, a C++ compiler and libclang), \
             or use --solver coplan",
            solver.as_str()
        );
    }
    let mut file = s.file().clone();
    file.planner.assign.solver = solver;
    Ok(Scenario::new(file, s.name())?)
}

/// One line per candidate: source, length, exposure, cost, arrival window.
fn print_candidates(candidates: &[coplan::candidates::Candidate]) {
    for c in candidates {
        outln!(
            "    {:<16} {:>7.2} km  exposure {:>10.4}  cost {:.3}  window [{:.1}, {:.1}] s",
            c.source.to_string(),
            c.length_m / 1000.0,
            c.exposure,
            c.cost,
            c.window.earliest_s,
            c.window.latest_s
        );
    }
}

/// The report folder of `s` under `output`: `output/<Scenario::report_folder>`.
fn report_dir(output: &Path, s: &Scenario) -> PathBuf {
    output.join(s.report_folder())
}

/// Refuses a `--json` path that is a folder, before any work is done.
fn check_json_arg(json: Option<&Path>) -> Result<()> {
    match json {
        Some(p) if p.is_dir() => anyhow::bail!(
            "--json {}: is a folder; give a file path such as {}",
            p.display(),
            p.join("plan.json").display()
        ),
        _ => Ok(()),
    }
}

/// Writes `text` to `path`, creating parent folders.
fn write_file(path: &Path, text: &str) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create folder {}", dir.display()))?;
    }
    std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}
