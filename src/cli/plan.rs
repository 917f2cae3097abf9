//! `coplan plan`: the whole initial plan, written as a report folder (`plan.json`,
//! `summary.md`, `map.svg`, `field.svg`, `roadmap.svg`, `tot.svg`, `candidates.csv`).

use anyhow::Result;
use coplan::Scenario;
use coplan::plan::{StageName, StageStatus, plan};
use coplan::report;
use std::process::ExitCode;

pub fn run(s: &Scenario, args: &super::ReportArgs) -> Result<ExitCode> {
    super::check_json_arg(args.json.as_deref())?;
    let method = args.method.unwrap_or(s.planner().method);
    let p = plan(s, method);
    let dir = super::report_dir(&args.output, s);
    let files = report::write_plan(&dir, s, &p)?;
    if let Some(json) = &args.json {
        super::write_file(json, &report::plan_json(s, &p))?;
    }
    outln!("plan of {} ({}): {}", s.name(), method.as_str(), p.status());
    super::timing::print_teams(s, &p);
    if let Some(a) = &p.assignment {
        outln!(
            "assignment ({}): {}, objective {:.6}, bound {:.6}, {}, {}, {} LP iterations, {} unresolved{}",
            s.planner().assign.solver.as_str(),
            a.status.as_str(),
            a.objective,
            a.bound,
            report::gap_text(a.gap),
            report::count(a.nodes, "node"),
            a.lp_iterations,
            a.unresolved,
            a.stopped_by
                .map(|l| format!(", stopped at the {}", l.option()))
                .unwrap_or_default()
        );
    }
    outln!(
        "total path length {:.2} km; stages:",
        p.flown_length_m() / 1000.0
    );
    for st in &p.stages {
        outln!("  {:<8} {:>8.1} ms  {}", st.name, st.wall_ms, st.status);
        // A solver's shortfall is a warning line of its own (see `cli::run`).
        for note in st.notes.iter().filter(|n| !n.starts_with("solver: ")) {
            outln!("           note: {note}");
        }
    }
    outln!("  {:<8} {:>8.1} ms", "total", p.total_ms());
    outln!("wrote {} ({})", dir.display(), files.join(", "));
    if let Some(st) = p
        .stages
        .iter()
        .find(|st| st.name == StageName::Assign && matches!(st.status, StageStatus::Partial(_)))
    {
        eprintln!("coplan: warning: {}: {}", st.name, st.status);
    }
    Ok(if p.ok() {
        ExitCode::SUCCESS
    } else {
        super::nothing_usable(format!("plan not OK: {}", p.status()))
    })
}
