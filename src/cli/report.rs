//! `coplan report`: a report folder re-drawn from its saved `plan.json` or `sim.json` alone
//! (each archives its scenario and its result), without planning or flying again.

use anyhow::{Context, Result};
use coplan::report;
use std::path::Path;
use std::process::ExitCode;

pub fn run(file: &Path, output: Option<&Path>) -> Result<ExitCode> {
    let text =
        std::fs::read_to_string(file).with_context(|| format!("cannot read {}", file.display()))?;
    let failed = |e: String| anyhow::anyhow!("{}: {e}", file.display());
    let dir = output.map_or_else(
        || file.parent().unwrap_or(Path::new(".")).to_path_buf(),
        Path::to_path_buf,
    );
    // A simulation's file names its archived result `simulation`, a plan's `plan`.
    let archived = serde_json::from_str::<serde_json::Value>(&text).ok();
    let simulation = archived.is_some_and(|v| v.pointer("/archive/simulation").is_some());
    let (what, files) = if simulation {
        let (s, sim) = report::read_sim(&text).map_err(failed)?;
        let files = report::sim_files(&s, &sim);
        report::write_folder(&dir, &files, report::SIM_FILES)?;
        (format!("simulation of {}: {}", s.name(), sim.status), files)
    } else {
        let (s, p) = report::read_plan(&text).map_err(failed)?;
        let files = report::plan_files(&s, &p);
        report::write_folder(&dir, &files, report::PLAN_FILES)?;
        let what = format!(
            "plan of {} ({}): {}",
            s.name(),
            p.method.as_str(),
            p.status()
        );
        (what, files)
    };
    let names: Vec<&str> = files.iter().map(|f| f.0).collect();
    outln!("{what}; wrote {} ({})", dir.display(), names.join(", "));
    Ok(ExitCode::SUCCESS)
}
