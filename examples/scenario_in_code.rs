//! Build a scenario in code — a 20 km square, a team of three, one target behind two radars —
//! validate it, and plan it with both generators: `cargo run --release --example
//! scenario_in_code`.

use coplan::prelude::*;
use coplan::scenario::{Area, SpeedRange};

fn vehicle(id: &str, x: f64, y: f64) -> Vehicle {
    Vehicle {
        id: id.into(),
        start_m: Point::new(x, y),
        heading_deg: None,
        start_s: 0.0,
        speed_mps: SpeedRange {
            min: 50.0,
            max: 80.0,
        },
        min_turn_radius_m: 300.0,
        sensor_range_m: 3000.0,
    }
}

fn threat(id: &str, x: f64, y: f64, critical_m: f64) -> Threat {
    Threat {
        id: id.into(),
        center_m: Point::new(x, y),
        critical_radius_m: critical_m,
        danger_radius_m: 2.0 * critical_m,
        power: 1.0,
        known: true,
        appears_s: 0.0,
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // Start from the built-in scenario's options and limits; replace the battlefield.
    let mut file: ScenarioFile = Scenario::paper()?.file().clone();
    file.name = "in-code".into();
    file.area = Area {
        min_m: Point::new(0.0, 0.0),
        max_m: Point::new(20_000.0, 20_000.0),
    };
    file.vehicles = vec![
        vehicle("A", 1500.0, 2000.0),
        vehicle("B", 2500.0, 1500.0),
        vehicle("C", 2000.0, 3500.0),
    ];
    file.targets = vec![Target {
        id: "HQ".into(),
        position_m: Point::new(16_000.0, 15_000.0),
        detection_radius_m: 1500.0,
        priority: 1.0,
        // All three strike together (the default objective alone would send one).
        team_min: 3,
        team_max: None,
    }];
    file.threats = vec![
        threat("R1", 9000.0, 9000.0, 1800.0),
        threat("R2", 12_500.0, 12_000.0, 1200.0),
    ];
    file.obstacles.clear();
    // Validation names the item, field, value and fix of every broken rule.
    let scenario = Scenario::new(file, "scenario_in_code")?;
    for method in [Method::Field, Method::Voronoi] {
        let p = plan(&scenario, method);
        let tot: Vec<String> = p
            .teams
            .iter()
            .filter_map(|t| t.tot_s)
            .map(|t| format!("{t:.1} s"))
            .collect();
        let sent: usize = p.teams.iter().map(|t| t.members.len()).sum();
        println!(
            "{:<8} {}: TOT* {}, {sent} of {} vehicles sent, {:.2} km flown",
            method.as_str(),
            p.status(),
            tot.join(", "),
            scenario.vehicles().len(),
            p.flown_length_m() / 1000.0
        );
        if !p.ok() {
            std::process::exit(2);
        }
    }
    Ok(())
}
