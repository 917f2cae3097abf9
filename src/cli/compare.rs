//! `coplan compare`: both generators on one scenario, side by side (`compare.md`,
//! `compare.json`, `compare.svg`).

use anyhow::Result;
use coplan::Scenario;
use coplan::plan::plan;
use coplan::report;
use coplan::scenario::Method;
use std::path::PathBuf;
use std::process::ExitCode;

/// Both generators' plans: with refinement on (`[planner.refine] enabled` or `--refine`),
/// first on the generators' paths as they are (the paper's comparison of the seeds), then
/// refined.
fn plans_compared(s: &Scenario) -> Result<Vec<coplan::plan::Plan>> {
    let methods = [Method::Field, Method::Voronoi];
    let mut plans = Vec::new();
    if s.planner().refine.enabled {
        let raw = s.with_refinement(false)?;
        plans.extend(methods.iter().map(|&m| plan(&raw, m)));
    }
    plans.extend(methods.iter().map(|&m| plan(s, m)));
    Ok(plans)
}

/// Arguments of `coplan compare`.
#[derive(clap::Args)]
pub struct CompareArgs {
    /// Scenario file (.toml or .json); omitted: the built-in paper scenario.
    pub scenario: Option<PathBuf>,
    /// Report folder; the files go to DIR/<scenario name>-<hash>/ (see docs/cli.md).
    #[arg(short, long, default_value = "out")]
    pub output: PathBuf,
    /// Also plan both methods at each λ from 0 to 1 in steps of 0.1 (or `--lambdas`), and
    /// write lambda-sweep.{md,json,svg}.
    #[arg(long)]
    pub lambda_sweep: bool,
    /// The λ values of the sweep, comma-separated, each in [0, 1] (implies --lambda-sweep).
    #[arg(long, value_name = "L,…")]
    pub lambdas: Option<String>,
    #[command(flatten)]
    pub overrides: super::overrides::Overrides,
}

pub fn run(s: &Scenario, args: &CompareArgs) -> Result<ExitCode> {
    let plans = plans_compared(s)?;
    let dir = super::report_dir(&args.output, s);
    let mut files = vec![
        ("compare.md", report::compare_md(s, &plans)),
        ("compare.json", report::compare_json(s, &plans)),
        ("compare.svg", report::compare_svg(s, &plans)),
    ];
    let lambdas = match &args.lambdas {
        Some(text) => Some(super::overrides::parse_numbers(
            "--lambdas",
            text,
            |l| (0.0..=1.0).contains(&l),
            "in [0, 1]",
        )?),
        None => args.lambda_sweep.then(coplan::sweep::default_lambdas),
    };
    if let Some(lambdas) = &lambdas {
        let points = coplan::sweep::lambda_sweep(s, lambdas)?;
        files.push(("lambda-sweep.md", report::lambda_md(s, &points)));
        files.push(("lambda-sweep.json", report::lambda_json(s, &points)));
        files.push(("lambda-sweep.svg", report::lambda_svg(s, &points)));
        for p in &points {
            let cells: Vec<String> = p
                .methods
                .iter()
                .map(|m| {
                    let tot = m.tot_s.iter().flatten().copied().reduce(f64::max);
                    format!(
                        "{} TOT* {} {:.2} km",
                        m.method,
                        tot.map_or("–".into(), |t| format!("{t:.1} s")),
                        m.total_length_m / 1000.0
                    )
                })
                .collect();
            outln!("λ {:.2}: {}", p.lambda, cells.join("  "));
        }
    }
    coplan::report::write_folder(&dir, &files, &[])?;
    for p in &plans {
        let tots: Vec<String> = p
            .teams
            .iter()
            .map(|t| {
                let id = &s.targets()[t.target].id;
                t.tot_s
                    .map_or(format!("{id} –"), |v| format!("{id} {v:.1} s"))
            })
            .collect();
        let length = p.flown_length_m() / 1000.0;
        outln!(
            "{:<16} {:<4}  TOT* {}  total length {:.2} km  {:.1} ms",
            report::plan_label(p),
            if p.ok() { "ok" } else { "not ok" },
            tots.join(", "),
            length,
            p.total_ms()
        );
    }
    let names: Vec<&str> = files.iter().map(|f| f.0).collect();
    outln!("wrote {} ({})", dir.display(), names.join(", "));
    let failed: Vec<String> = plans
        .iter()
        .filter(|p| !p.ok())
        .map(|p| format!("{}: {}", report::plan_label(p), p.status()))
        .collect();
    Ok(if failed.is_empty() {
        ExitCode::SUCCESS
    } else {
        super::nothing_usable(format!("compare: plan not OK ({})", failed.join("; ")))
    })
}
