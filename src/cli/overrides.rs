//! Command-line overrides of the planner options shared by `plan`, `compare`, `simulate`,
//! `assign` and `objectives`: `--objective`, `--weights`, `--satisficing`, `--lambda`,
//! `--keep-assigned-paths`, `--refine`. They change the scenario's options before anything runs, and the
//! changed scenario is validated like a file (so a bad value is named as its key).

use anyhow::{Context, Result, bail};
use coplan::Scenario;
use coplan::scenario::{AssignWeights, Objective};

/// The override flags.
#[derive(clap::Args, Debug, Default, Clone)]
pub struct Overrides {
    /// Assignment objective (default: the scenario's `planner.assign.objective`).
    #[arg(long, value_enum)]
    pub objective: Option<Objective>,
    /// Weights of length, exposure, vehicles per target, targets attacked: "1,1,1,10".
    #[arg(long, value_name = "L,E,V,T")]
    pub weights: Option<String>,
    /// Satisficing: acceptability ≥ Q·rejectability (`planner.assign.satisficing`).
    #[arg(long, value_name = "Q", allow_negative_numbers = true)]
    pub satisficing: Option<f64>,
    /// λ of the path cost, length against exposure, in [0, 1] (`planner.lambda`).
    #[arg(long, allow_negative_numbers = true)]
    pub lambda: Option<f64>,
    /// Fly the candidates the assignment chose (`planner.timing.keep_assigned_paths`).
    #[arg(long)]
    pub keep_assigned_paths: bool,
    /// Refine every candidate by convex programs (`planner.refine.enabled`).
    #[arg(long)]
    pub refine: bool,
}

impl Overrides {
    /// `s` with the flags given applied (unchanged without any).
    pub fn apply(&self, s: Scenario) -> Result<Scenario> {
        if self.objective.is_none()
            && self.weights.is_none()
            && self.satisficing.is_none()
            && self.lambda.is_none()
            && !self.keep_assigned_paths
            && !self.refine
        {
            return Ok(s);
        }
        let mut file = s.file().clone();
        let p = &mut file.planner;
        if let Some(o) = self.objective {
            p.assign.objective = o;
        }
        if let Some(w) = &self.weights {
            p.assign.weights = parse_weights(w)?;
        }
        if let Some(q) = self.satisficing {
            if !q.is_finite() || q < 0.0 {
                bail!("--satisficing {q}: give a finite q ≥ 0");
            }
            p.assign.satisficing = Some(q);
        }
        if let Some(l) = self.lambda {
            if !(0.0..=1.0).contains(&l) {
                bail!("--lambda {l}: give λ in [0, 1] (0: exposure only, 1: length only)");
            }
            p.lambda = l;
        }
        p.timing.keep_assigned_paths |= self.keep_assigned_paths;
        p.refine.enabled |= self.refine;
        Ok(Scenario::new(file, s.name())?)
    }
}

/// "L,E,V,T" as weights.
pub fn parse_weights(w: &str) -> Result<AssignWeights> {
    let v: Vec<f64> = w
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .with_context(|| format!("--weights {w:?}: give four numbers, e.g. 1,1,1,10"))?;
    if v.len() != 4 || v.iter().any(|x| !x.is_finite() || *x < 0.0) {
        bail!(
            "--weights {w:?}: give four finite weights ≥ 0 (length, exposure, vehicles, targets), e.g. 1,1,1,10"
        );
    }
    Ok(AssignWeights {
        length: v[0],
        exposure: v[1],
        vehicles: v[2],
        targets: v[3],
    })
}

/// A comma-separated list of numbers for `flag`, each meeting `valid` (described by `rule`,
/// e.g. "in [0, 1]"), as in `--lambdas 0,0.5,1`.
pub fn parse_numbers(
    flag: &str,
    text: &str,
    valid: impl Fn(f64) -> bool,
    rule: &str,
) -> Result<Vec<f64>> {
    let v: Vec<f64> = text
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .with_context(|| format!("{flag} {text:?}: give comma-separated numbers {rule}"))?;
    if v.is_empty() || v.iter().any(|&x| !x.is_finite() || !valid(x)) {
        bail!("{flag} {text:?}: every value must be finite and {rule}");
    }
    Ok(v)
}
