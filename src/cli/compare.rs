//! `coplan compare`: both generators on one scenario, side by side (`compare.md`,
//! `compare.json`, `compare.svg`).

use anyhow::Result;
use coplan::Scenario;
use coplan::plan::plan;
use coplan::report;
use coplan::scenario::Method;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `coplan compare`.
#[derive(clap::Args)]
pub struct CompareArgs {
    /// Scenario file (.toml or .json); omitted: the built-in paper scenario.
    pub scenario: Option<PathBuf>,
    /// Report folder; the files go to DIR/<scenario name>-<hash>/ (see docs/cli.md).
    #[arg(short, long, default_value = "out")]
    pub output: PathBuf,
    #[command(flatten)]
    pub overrides: super::overrides::Overrides,
}

pub fn run(s: &Scenario, args: &CompareArgs) -> Result<ExitCode> {
    let plans = vec![plan(s, Method::Field), plan(s, Method::Voronoi)];
    let dir = super::report_dir(&args.output, s);
    let files = [
        ("compare.md", report::compare_md(s, &plans)),
        ("compare.json", report::compare_json(s, &plans)),
        ("compare.svg", report::compare_svg(s, &plans)),
    ];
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
            "{:<8} {:<4}  TOT* {}  total length {:.2} km  {:.1} ms",
            p.method.as_str(),
            if p.ok() { "ok" } else { "not ok" },
            tots.join(", "),
            length,
            p.total_ms()
        );
    }
    outln!(
        "wrote {} (compare.md, compare.json, compare.svg)",
        dir.display()
    );
    let failed: Vec<String> = plans
        .iter()
        .filter(|p| !p.ok())
        .map(|p| format!("{}: {}", p.method.as_str(), p.status()))
        .collect();
    Ok(if failed.is_empty() {
        ExitCode::SUCCESS
    } else {
        super::nothing_usable(format!("compare: plan not OK ({})", failed.join("; ")))
    })
}
