//! Fly the paper's plan with its pop-up threat and read the events: `cargo run --release
//! --example simulate_events`.

use coplan::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let s = Scenario::paper()?;
    let p = plan(&s, Method::Field);
    let sim = simulate(&s, &p);
    println!("simulation: {}", sim.status);
    for e in &sim.events {
        let what = match &e.kind {
            EventKind::PopupDetected {
                vehicle,
                threat,
                range_m,
            } => format!(
                "{} detects pop-up {} at {range_m:.0} m",
                s.vehicles()[*vehicle].id,
                s.threats()[*threat].id
            ),
            other => other.name().to_string(),
        };
        println!("{:>8.1} s  {what}", e.t_s);
    }
    for team in &sim.teams {
        println!(
            "team {}: TOT* {:.1} s",
            s.targets()[team.target].id,
            team.tot_s
        );
    }
    if !sim.status.is_ok() {
        std::process::exit(2);
    }
    Ok(())
}
