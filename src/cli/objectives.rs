//! `coplan objectives`: every assignment objective on one candidate table, timed by the same
//! timing stage (`objectives.md`, `objectives.json`, `objectives.svg`).

use anyhow::{Context, Result, bail};
use coplan::Scenario;
use coplan::objectives::compare;
use coplan::plan::generate_candidates;
use coplan::report;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Arguments of `coplan objectives`.
#[derive(clap::Args)]
pub struct ObjectivesArgs {
    /// Scenario file (.toml or .json), or a folder of them (every objective on each, then
    /// aggregated: objectives-summary.{md,json,svg}); omitted: the built-in paper scenario.
    pub scenario: Option<PathBuf>,
    /// Report folder; the files go to DIR/<scenario name>-<hash>/ (see docs/cli.md).
    #[arg(short, long, default_value = "out")]
    pub output: PathBuf,
    /// Candidate generator(s) (default: the scenario's `planner.method`).
    #[arg(long, value_enum)]
    pub method: Option<coplan::scenario::Method>,
    /// Satisficing levels q, comma-separated (default: three from the instance's own range,
    /// between the weighted optimum's A/R and the largest feasible q).
    #[arg(long, value_name = "Q,…", allow_hyphen_values = true)]
    pub q: Option<String>,
    /// Sweep the weights of two terms and write the non-dominated front
    /// (front.{md,json,svg}); only `length,exposure`.
    #[arg(long, value_name = "length,exposure")]
    pub sweep: Option<String>,
    /// Weighted points of the sweep (ε-constraint points: two fewer).
    #[arg(long, default_value_t = 11)]
    pub steps: usize,
    #[command(flatten)]
    pub overrides: super::overrides::Overrides,
}

pub fn run(s: &Scenario, args: &ObjectivesArgs) -> Result<ExitCode> {
    let method = args.method.unwrap_or(s.planner().method);
    let levels = args.q.as_deref().map(parse_levels).transpose()?;
    if let Some(sweep) = &args.sweep {
        let terms: Vec<&str> = sweep.split(',').map(str::trim).collect();
        if terms != ["length", "exposure"] && terms != ["exposure", "length"] {
            bail!(
                "--sweep {sweep:?}: only `length,exposure` is swept (the weights of those two terms)"
            );
        }
        if !(2..=200).contains(&args.steps) {
            bail!("--steps {}: give 2 to 200 weighted points", args.steps);
        }
    }
    let set = generate_candidates(s, method);
    if let Some(st) = set.stages.iter().find(|st| !st.ok()) {
        return Ok(super::nothing_usable(format!(
            "objectives: {}: {}",
            st.name, st.status
        )));
    }
    let c = compare(s, &set.candidates, levels.as_deref());
    let dir = super::report_dir(&args.output, s);
    let mut files = vec![
        ("objectives.md", report::objectives_md(s, &c)),
        ("objectives.json", report::objectives_json(s, &c)),
        ("objectives.svg", report::objectives_svg(s, &c)),
    ];
    if args.sweep.is_some() {
        let front = coplan::objectives::timed_front(s, &set.candidates, args.steps);
        outln!(
            "length–exposure front: {} non-dominated points",
            front.len()
        );
        for (i, t) in front.iter().enumerate() {
            outln!(
                "  {:>2} {:<28} {:>7.2} km  exposure {:>9.4}  reward {:.4}  TOT* {}",
                i + 1,
                t.point.how,
                t.point.length_m / 1000.0,
                t.point.exposure,
                t.point.reward,
                t.metrics
                    .latest_tot_s
                    .map_or("–".into(), |v| format!("{v:.1} s"))
            );
        }
        files.push(("front.md", report::front_md(s, &front)));
        files.push(("front.json", report::front_json(s, &front)));
        files.push(("front.svg", report::front_svg(s, &front)));
    }
    report::write_folder(&dir, &files, &[])?;
    outln!(
        "objectives of {} ({}, {} candidates):",
        s.name(),
        method.as_str(),
        set.candidates.len()
    );
    for r in &c.runs {
        let m = &r.metrics;
        outln!(
            "  {:<24} {:<10} TOT* {:>8}  total {:>7.2} km  worst {:>6.2} km  exposure {:>9.4}  spread {:.2} s  {} nodes",
            r.kind.label(),
            r.assignment.status.as_str(),
            m.latest_tot_s.map_or("–".into(), |t| format!("{t:.1} s")),
            m.total_length_m / 1000.0,
            m.worst_length_m / 1000.0,
            m.total_exposure,
            m.arrival_spread_s,
            r.assignment.nodes
        );
    }
    let sc = &c.scale;
    if let (Some(qw), Some(qm)) = (sc.q_weighted, sc.q_max) {
        outln!("satisficing: q_w = {qw:.6} (the weighted optimum's A/R), q_max = {qm:.6}");
    }
    for q in &c.infeasible_q {
        eprintln!(
            "coplan: warning: satisficing q = {q}: infeasible{}",
            sc.q_max.map_or(String::new(), |m| format!(
                "; the largest feasible q is {m:.6}"
            ))
        );
    }
    let names: Vec<&str> = files.iter().map(|f| f.0).collect();
    outln!("wrote {} ({})", dir.display(), names.join(", "));
    Ok(ExitCode::SUCCESS)
}

/// `--q 0.5,1,2`: satisficing levels, each ≥ 0.
fn parse_levels(text: &str) -> Result<Vec<f64>> {
    super::overrides::parse_numbers("--q", text, |q| q >= 0.0, "≥ 0")
}

/// Every scenario file of `dir` (`.toml`, `.json`, by name), each compared as one file would
/// be, then aggregated into `OUTPUT/<folder>-objectives/objectives-summary.{md,json,svg}`.
pub fn run_folder(dir: &Path, args: &ObjectivesArgs) -> Result<ExitCode> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("cannot read folder {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml" || x == "json"))
        .collect();
    files.sort();
    if files.is_empty() {
        bail!(
            "{}: no .toml or .json scenario files in this folder",
            dir.display()
        );
    }
    let levels = args.q.as_deref().map(parse_levels).transpose()?;
    let mut items = Vec::new();
    let mut unreadable = Vec::new();
    for f in &files {
        let name = f
            .file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned());
        let s = match Scenario::load(f)
            .map_err(anyhow::Error::from)
            .and_then(|s| args.overrides.apply(s))
        {
            Ok(s) => s,
            Err(e) => {
                unreadable.push((name, format!("{e:#}")));
                continue;
            }
        };
        let method = args.method.unwrap_or(s.planner().method);
        let set = generate_candidates(&s, method);
        let c = compare(&s, &set.candidates, levels.as_deref());
        outln!(
            "  {name}: {} candidates, {} runs",
            set.candidates.len(),
            c.runs.len()
        );
        items.push((name, c));
    }
    let mut a = coplan::objectives::aggregate(&items);
    a.skipped.extend(unreadable);
    let title = dir
        .file_name()
        .map_or("scenarios".into(), |n| n.to_string_lossy().into_owned());
    let out = args.output.join(format!("{title}-objectives"));
    let files = [
        ("objectives-summary.md", report::aggregate_md(&title, &a)),
        ("objectives-summary.json", report::aggregate_json(&a)),
        ("objectives-summary.svg", report::aggregate_svg(&title, &a)),
    ];
    report::write_folder(&out, &files, &[])?;
    outln!(
        "objectives over {} instances ({} left out): wrote {} (objectives-summary.md, objectives-summary.json, objectives-summary.svg)",
        a.instances.len(),
        a.skipped.len(),
        out.display()
    );
    Ok(ExitCode::SUCCESS)
}
