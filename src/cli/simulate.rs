//! `coplan simulate`: plan, then fly the plan with pop-up threats and replanning; writes
//! `sim.json`, `sim.md`, `sim.svg` and `sim-anim.svg`.

use anyhow::Result;
use coplan::Scenario;
use coplan::plan::plan;
use coplan::report;
use coplan::sim::{EventKind, simulate};
use std::process::ExitCode;

pub fn run(s: &Scenario, args: &super::ReportArgs) -> Result<ExitCode> {
    super::check_json_arg(args.json.as_deref())?;
    let method = args.method.unwrap_or(s.planner().method);
    let p = plan(s, method);
    let dir = super::report_dir(&args.output, s);
    if !p.ok() {
        // No flight: an earlier run's sim files must not stay beside this scenario's report.
        report::write_folder(&dir, &[], report::SIM_FILES)?;
        return Ok(super::nothing_usable(format!(
            "no plan to fly: {}",
            p.status()
        )));
    }
    let sim = simulate(s, &p);
    let files = report::sim_files(s, &sim);
    report::write_folder(&dir, &files, report::SIM_FILES)?;
    if let Some(path) = &args.json {
        super::write_file(path, &files[0].1)?;
    }
    outln!(
        "simulation of {} ({}): {}",
        s.name(),
        method.as_str(),
        sim.status
    );
    for e in &sim.events {
        let wall = match &e.kind {
            EventKind::Replanned { wall_ms, .. } => format!(" ({wall_ms:.2} ms)"),
            _ => String::new(),
        };
        outln!(
            "  {:>7.1} s  {}{wall}",
            e.t_s,
            report::event_text(s, &e.kind)
        );
    }
    for t in &sim.teams {
        let arrivals: Vec<String> = t
            .members
            .iter()
            .filter_map(|&m| {
                let a = sim.flights[m].arrival_s?;
                Some(format!("{} {a:.2} s", s.vehicles()[m].id))
            })
            .collect();
        outln!(
            "  team {}: TOT* {:.1} s, arrivals {}",
            s.targets()[t.target].id,
            t.tot_s,
            arrivals.join(", ")
        );
    }
    outln!(
        "simulated in {:.1} ms; wrote {} (sim.json, sim.md, sim.svg, sim-anim.svg)",
        sim.wall_ms,
        dir.display()
    );
    Ok(if sim.status.is_ok() {
        ExitCode::SUCCESS
    } else {
        super::nothing_usable(format!("simulate: {}", sim.status))
    })
}
