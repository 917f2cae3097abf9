//! Plan a scenario and print each team: `cargo run --release --example plan_and_print --
//! [SCENARIO] [DIR]` (default: the built-in paper scenario; the report folder goes to DIR,
//! default `target/example-reports`).

use coplan::prelude::*;
use std::path::{Path, PathBuf};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let scenario = match args.next() {
        Some(path) => Scenario::load(Path::new(&path))?,
        None => Scenario::paper()?,
    };
    let out = args
        .next()
        .map_or_else(|| PathBuf::from("target/example-reports"), PathBuf::from);
    let p = plan(&scenario, scenario.planner().method);
    println!("{}: {}", scenario.name(), p.status());
    for team in &p.teams {
        let target = &scenario.targets()[team.target].id;
        let tot = team.tot_s.map_or("—".into(), |t| format!("{t:.1} s"));
        println!("team {target}: time over target {tot}");
        for m in &team.members {
            println!(
                "  {:<4} {:<16} {:>6.2} km at {:>5.1} m/s",
                scenario.vehicles()[m.vehicle].id,
                p.candidates[m.candidate].source.to_string(),
                m.path.length() / 1000.0,
                m.speed_mps
            );
        }
    }
    let dir = out.join(scenario.report_folder());
    let files = write_plan(&dir, &scenario, &p)?;
    println!("wrote {} ({})", dir.display(), files.join(", "));
    if !p.ok() {
        std::process::exit(2);
    }
    Ok(())
}
