//! λ sensitivity (`coplan compare --lambda-sweep`): both generators planned again at each λ of
//! the path cost (paper Eq. 3), with the time over target, the earliest time the team could
//! make, and the flown length and exposure of each.

use crate::metrics::plan_metrics;
use crate::plan::{Plan, plan};
use crate::scenario::{Method, Scenario};

/// One method at one λ.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MethodAt {
    /// `field` or `voronoi`.
    pub method: &'static str,
    /// The plan is OK.
    pub ok: bool,
    /// TOT* per team, s (target order of the plan's teams).
    pub tot_s: Vec<Option<f64>>,
    /// The earliest time each team could arrive on its candidates, s.
    pub earliest_tot_s: Vec<Option<f64>>,
    /// Σ of the flown whole path lengths, m.
    pub total_length_m: f64,
    /// Σ of the flown exposures, s·km⁻⁴.
    pub total_exposure: f64,
}

/// Both methods at one λ.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LambdaPoint {
    /// λ, the weight of length in the path cost.
    pub lambda: f64,
    /// Field, then Voronoi.
    pub methods: Vec<MethodAt>,
}

/// λ from 0 to 1 in steps of 0.1.
pub fn default_lambdas() -> Vec<f64> {
    (0..=10).map(|k| f64::from(k) / 10.0).collect()
}

/// Plans `s` with both generators at each λ of `lambdas` (each in [0, 1]; the scenario is
/// validated again at each).
pub fn lambda_sweep(s: &Scenario, lambdas: &[f64]) -> crate::Result<Vec<LambdaPoint>> {
    lambdas
        .iter()
        .map(|&lambda| {
            let mut file = s.file().clone();
            file.planner.lambda = lambda;
            let at = Scenario::new(file, s.name())?;
            let methods = [Method::Field, Method::Voronoi]
                .iter()
                .map(|&m| method_at(&at, &plan(&at, m)))
                .collect();
            Ok(LambdaPoint { lambda, methods })
        })
        .collect()
}

fn method_at(s: &Scenario, p: &Plan) -> MethodAt {
    let metrics = plan_metrics(s, &p.teams);
    MethodAt {
        method: p.method.as_str(),
        ok: p.ok(),
        tot_s: p.teams.iter().map(|t| t.tot_s).collect(),
        earliest_tot_s: p.teams.iter().map(|t| t.earliest_tot_s()).collect(),
        total_length_m: metrics.total_length_m,
        total_exposure: metrics.total_exposure,
    }
}
