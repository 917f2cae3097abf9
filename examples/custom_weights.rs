//! The assignment under other objectives and weights, on one candidate table: `cargo run
//! --release --example custom_weights`. Candidates are generated once; each assignment is
//! a MILP solved to a proven optimum (or its status says why not).

use coplan::assign::{AssignProblem, AssignStatus, assign};
use coplan::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let s = Scenario::paper()?;
    let set = generate_candidates(&s, Method::Both);
    let problem = AssignProblem::from_candidates(&s, &set.candidates);
    let base = s.planner().assign.clone();
    let exposure_averse = AssignOptions {
        weights: AssignWeights {
            exposure: 5.0,
            ..base.weights
        },
        ..base.clone()
    };
    let bottleneck = AssignOptions {
        objective: Objective::MinmaxLength,
        ..base.clone()
    };
    for (name, opts) in [
        ("default weights", base),
        ("exposure × 5", exposure_averse),
        ("min-max length", bottleneck),
    ] {
        let a = assign(&problem, &opts);
        let proven = matches!(a.status, AssignStatus::Optimal);
        let chosen: Vec<String> = a
            .chosen
            .iter()
            .zip(s.vehicles())
            .map(|(c, v)| match c {
                Some(k) => format!(
                    "{}→{} {}",
                    v.id, set.candidates[*k].target, set.candidates[*k].source
                ),
                None => format!("{} stays", v.id),
            })
            .collect();
        println!(
            "{name:<16} {} objective {:.4} (bound {:.4}): {}",
            if proven { "optimal" } else { a.status.as_str() },
            a.objective,
            a.bound,
            chosen.join(", ")
        );
        if !proven {
            std::process::exit(2);
        }
    }
    Ok(())
}
