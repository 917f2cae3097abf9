//! LP relaxations in clarabel (interior point), assembled from triplets.
//!
//! Clarabel solves min ½xᵀPx + qᵀx s.t. Ax + s = b, s ∈ K. Equalities go to the zero cone,
//! inequalities and finite bounds (rewritten as a·x ≤ b) to the non-negative cone.

use super::milp::{Milp, Sense};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

/// A row as (coefficients, right-hand side).
type SparseRow = (Vec<(usize, f64)>, f64);

/// What one LP solve found; every clarabel status is its own outcome.
#[derive(Debug, Clone, PartialEq)]
pub enum LpOutcome {
    /// Solved (or almost solved, to reduced accuracy): objective and point.
    Optimal {
        /// cost·x.
        objective: f64,
        /// The point.
        x: Vec<f64>,
        /// Only to reduced accuracy (`AlmostSolved`).
        reduced_accuracy: bool,
    },
    /// Primal infeasible (or, with `reduced_accuracy`, almost).
    Infeasible {
        /// Only to reduced accuracy (`AlmostPrimalInfeasible`): no proof.
        reduced_accuracy: bool,
    },
    /// Dual infeasible: unbounded below (or almost).
    Unbounded,
    /// Iteration or time limit.
    Limit,
    /// Numerical error, insufficient progress, or setup failure.
    Failed(String),
}

/// Writes the root LP relaxation of `milp` in clarabel's own JSON problem format (readable by
/// clarabel's `load_from_file` in Rust, Python or Julia).
pub fn save_clarabel_json(milp: &Milp, file: &mut std::fs::File) -> std::io::Result<()> {
    use clarabel::solver::SolverJSONReadWrite;
    match setup(milp, &milp.lower, &milp.upper, LpAccuracy::Default) {
        Ok(solver) => solver.save_to_file(file),
        Err(e) => Err(std::io::Error::other(e)),
    }
}

/// How hard clarabel is pushed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LpAccuracy {
    /// Clarabel's default tolerances, 200 iterations.
    #[default]
    Default,
    /// For a retry: tolerances 100× tighter, more equilibration, 1000 iterations.
    Strict,
}

/// LP relaxation of `milp` with variable bounds `lower`, `upper` at the default accuracy;
/// also returns clarabel's iteration count.
pub fn solve_lp(milp: &Milp, lower: &[f64], upper: &[f64]) -> (LpOutcome, u32) {
    solve_lp_with(milp, lower, upper, LpAccuracy::Default)
}

/// [`solve_lp`] at `accuracy`.
pub fn solve_lp_with(
    milp: &Milp,
    lower: &[f64],
    upper: &[f64],
    accuracy: LpAccuracy,
) -> (LpOutcome, u32) {
    let mut solver = match setup(milp, lower, upper, accuracy) {
        Ok(s) => s,
        Err(e) => return (LpOutcome::Failed(e), 0),
    };
    solver.solve();
    let iterations = solver.info.iterations;
    let sol = &solver.solution;
    let outcome = match sol.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => LpOutcome::Optimal {
            objective: milp.objective(&sol.x),
            x: sol.x.clone(),
            reduced_accuracy: sol.status == SolverStatus::AlmostSolved,
        },
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            LpOutcome::Infeasible {
                reduced_accuracy: sol.status == SolverStatus::AlmostPrimalInfeasible,
            }
        }
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => LpOutcome::Unbounded,
        SolverStatus::MaxIterations | SolverStatus::MaxTime => LpOutcome::Limit,
        other => LpOutcome::Failed(format!("{other:?}")),
    };
    (outcome, iterations)
}

/// The clarabel solver of the LP with these bounds.
fn setup(
    milp: &Milp,
    lower: &[f64],
    upper: &[f64],
    accuracy: LpAccuracy,
) -> Result<DefaultSolver<f64>, String> {
    let n = milp.len();
    let (mut eq, mut ineq): (Vec<SparseRow>, Vec<SparseRow>) = (Vec::new(), Vec::new());
    for r in &milp.rows {
        match r.sense {
            Sense::Eq => eq.push((r.coeffs.clone(), r.rhs)),
            Sense::Le => ineq.push((r.coeffs.clone(), r.rhs)),
            Sense::Ge => ineq.push((r.coeffs.iter().map(|&(j, a)| (j, -a)).collect(), -r.rhs)),
        }
    }
    for j in 0..n {
        // A fixed variable is an equality: as two opposite inequalities it would leave the
        // interior-point method no strictly feasible point, and it misreports infeasibility.
        if lower[j] == upper[j] {
            eq.push((vec![(j, 1.0)], lower[j]));
            continue;
        }
        if upper[j].is_finite() {
            ineq.push((vec![(j, 1.0)], upper[j]));
        }
        if lower[j].is_finite() {
            ineq.push((vec![(j, -1.0)], -lower[j]));
        }
    }
    let (n_eq, n_ineq) = (eq.len(), ineq.len());
    let (mut ri, mut ci, mut vals, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (i, (coeffs, rhs)) in eq.into_iter().chain(ineq).enumerate() {
        for (j, a) in coeffs {
            ri.push(i);
            ci.push(j);
            vals.push(a);
        }
        b.push(rhs);
    }
    let a = CscMatrix::new_from_triplets(n_eq + n_ineq, n, ri, ci, vals);
    let p = CscMatrix::zeros((n, n));
    let mut cones = Vec::new();
    if n_eq > 0 {
        cones.push(SupportedConeT::ZeroConeT(n_eq));
    }
    if n_ineq > 0 {
        cones.push(SupportedConeT::NonnegativeConeT(n_ineq));
    }
    let base = DefaultSettings::<f64>::default();
    let settings = match accuracy {
        LpAccuracy::Default => DefaultSettings {
            verbose: false,
            max_iter: 200,
            ..base
        },
        LpAccuracy::Strict => DefaultSettings {
            verbose: false,
            max_iter: 1000,
            tol_gap_abs: base.tol_gap_abs * 1e-2,
            tol_gap_rel: base.tol_gap_rel * 1e-2,
            tol_feas: base.tol_feas * 1e-2,
            equilibrate_max_iter: 50,
            ..base
        },
    };
    DefaultSolver::new(&p, &milp.cost, &a, &b, &cones, settings)
        .map_err(|e| format!("clarabel setup: {e}"))
}
