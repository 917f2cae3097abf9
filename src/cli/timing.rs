//! `coplan timing`: the plan up to its timing stage — each team's TOT*, members, speeds,
//! entry points and the stretching used — and the coordination-function figure.

use anyhow::Result;
use coplan::Scenario;
use coplan::plan::{Plan, plan};
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `coplan timing`.
#[derive(clap::Args)]
pub struct TimingArgs {
    /// Scenario file (.toml or .json); omitted: the built-in paper scenario.
    pub scenario: Option<PathBuf>,
    /// Candidate generator(s) (default: the scenario's `planner.method`).
    #[arg(long, value_enum)]
    pub method: Option<coplan::scenario::Method>,
    /// Output SVG: coordination functions with TOT*, and time against distance to the entry point.
    #[arg(short, long, default_value = "tot.svg")]
    pub output: PathBuf,
}

pub fn run(s: &Scenario, args: &TimingArgs) -> Result<ExitCode> {
    let method = args.method.unwrap_or(s.planner().method);
    let p = plan(s, method);
    print_teams(s, &p);
    for st in &p.stages {
        outln!(
            "  stage {:<8} {:>8.1} ms  {}",
            st.name,
            st.wall_ms,
            st.status
        );
    }
    super::write_file(&args.output, &coplan::report::tot_svg(s, &p))?;
    outln!("wrote {}", args.output.display());
    Ok(if p.ok() {
        ExitCode::SUCCESS
    } else {
        super::nothing_usable(format!("timing: {}", p.status()))
    })
}

/// One block per team: TOT*, then one line per member.
pub fn print_teams(s: &Scenario, p: &Plan) {
    for t in &p.teams {
        let target = &s.targets()[t.target];
        match t.tot_s {
            Some(tot) => outln!(
                "{}: TOT* {:.1} s ({}), critical {}",
                target.id,
                tot,
                t.status.as_str(),
                t.critical
                    .map_or("-".into(), |v| s.vehicles()[v].id.to_string())
            ),
            None => outln!("{}: no common time ({})", target.id, t.status.as_str()),
        }
        let why = t.tot.as_ref();
        for (k, m) in t.members.iter().enumerate() {
            let phi = why.map_or(String::new(), |w| {
                format!(
                    "  φ {:.4}, window {}",
                    w.phi[k] / 1000.0,
                    coplan::report::window_text(w.windows_s[k])
                )
            });
            let c = &p.candidates[m.candidate];
            let angle = (m.entry - target.position_m)
                .y
                .atan2((m.entry - target.position_m).x);
            outln!(
                "  {:<4} {:<14} {:>7.2} km to entry  {:>5.1} m/s  arrives {:>7.1} s  entry ({:.0}, {:.0}) at {:>6.1}°{}  stretch {}{phi}",
                s.vehicles()[m.vehicle].id.to_string(),
                c.source.to_string(),
                m.length_to_entry_m / 1000.0,
                m.speed_mps,
                m.arrival_s,
                m.entry.x,
                m.entry.y,
                angle.to_degrees(),
                if m.redirected { " moved" } else { "" },
                m.stretch_text(),
            );
        }
        if let Some(text) = coplan::report::tot_explained_text(s, t) {
            outln!("  {text}");
        }
    }
}
