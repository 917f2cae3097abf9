//! LP relaxations in clarabel (interior point), assembled from triplets.
//!
//! Clarabel solves min ½xᵀPx + qᵀx s.t. Ax + s = b, s ∈ K. Equalities go to the zero cone,
//! inequalities and finite bounds (rewritten as a·x ≤ b) to the non-negative cone.

use super::milp::{Milp, Sense};
use crate::solve_log::{self, Call, Size, Solver, Verdict};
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
    let infeasible = || std::io::Error::other("the root LP is infeasible by its fixed variables");
    let reduced = Reduced::new(milp, &milp.lower, &milp.upper, false).map_err(|()| infeasible())?;
    match setup(
        milp,
        &reduced,
        &milp.lower,
        &milp.upper,
        LpAccuracy::Default,
    ) {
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
///
/// Variables fixed by their bounds (most of them deep in the search, and every option above
/// a threshold) are substituted out before clarabel sees the LP: each costs clarabel a
/// column and an equality row otherwise, and the KKT system is the time of a node. A row left
/// with no free variable is checked exactly: violated, it proves the LP infeasible.
pub fn solve_lp_with(
    milp: &Milp,
    lower: &[f64],
    upper: &[f64],
    accuracy: LpAccuracy,
) -> (LpOutcome, u32) {
    let reduced = match Reduced::new(milp, lower, upper, true) {
        Ok(r) => r,
        Err(()) => {
            return (
                LpOutcome::Infeasible {
                    reduced_accuracy: false,
                },
                0,
            );
        }
    };
    if reduced.free.is_empty() {
        let objective = milp.objective(&reduced.fixed);
        let x = reduced.fixed;
        let optimal = LpOutcome::Optimal {
            objective,
            x,
            reduced_accuracy: false,
        };
        return (optimal, 0);
    }
    solve_log::timed(|| clarabel_lp(milp, &reduced, lower, upper, accuracy))
}

/// The reduced LP solved by clarabel, with its solve record.
fn clarabel_lp(
    milp: &Milp,
    reduced: &Reduced,
    lower: &[f64],
    upper: &[f64],
    accuracy: LpAccuracy,
) -> ((LpOutcome, u32), Call) {
    let size = Size {
        variables: reduced.free.len() as u64,
        constraints: (reduced.eq.len() + reduced.ineq.len()) as u64,
        nonzeros: reduced
            .eq
            .iter()
            .chain(&reduced.ineq)
            .map(|r| r.0.len() as u64)
            .sum(),
    };
    if solve_log::forced(Solver::ClarabelLp) {
        let failed = LpOutcome::Failed(solve_log::FORCED.to_string());
        return ((failed, 0), Call::forced(Solver::ClarabelLp, size));
    }
    let mut solver = match setup(milp, reduced, lower, upper, accuracy) {
        Ok(s) => s,
        Err(e) => {
            let call = Call::new(Solver::ClarabelLp, size, "setup failed", Verdict::Failed, 0);
            return ((LpOutcome::Failed(e), 0), call);
        }
    };
    solver.solve();
    let iterations = solver.info.iterations;
    let sol = &solver.solution;
    let verdict = match sol.status {
        SolverStatus::Solved | SolverStatus::PrimalInfeasible | SolverStatus::DualInfeasible => {
            Verdict::Optimal
        }
        SolverStatus::AlmostSolved
        | SolverStatus::AlmostPrimalInfeasible
        | SolverStatus::AlmostDualInfeasible => Verdict::Inexact,
        _ => Verdict::Failed,
    };
    let mut call = Call::new(
        Solver::ClarabelLp,
        size,
        &format!("{:?}", sol.status),
        verdict,
        u64::from(iterations),
    );
    call.finals = crate::convex::clarabel_finals(&solver.info);
    call.stop = crate::convex::clarabel_stop(sol.status).to_string();
    let outcome = match sol.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let x = reduced.expand(&sol.x);
            LpOutcome::Optimal {
                objective: milp.objective(&x),
                x,
                reduced_accuracy: sol.status == SolverStatus::AlmostSolved,
            }
        }
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            LpOutcome::Infeasible {
                reduced_accuracy: sol.status == SolverStatus::AlmostPrimalInfeasible,
            }
        }
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => LpOutcome::Unbounded,
        SolverStatus::MaxIterations | SolverStatus::MaxTime => LpOutcome::Limit,
        other => LpOutcome::Failed(format!("{other:?}")),
    };
    ((outcome, iterations), call)
}

/// The LP over its free variables: the fixed ones substituted into the rows.
struct Reduced {
    /// Original index of each free variable.
    free: Vec<usize>,
    /// Every variable at its fixed value (0 for the free ones).
    fixed: Vec<f64>,
    /// Equalities and ≤ rows over compact indices.
    eq: Vec<SparseRow>,
    ineq: Vec<SparseRow>,
}

impl Reduced {
    /// `Err` when a row with no free variable left is violated (beyond 1e-9 of its scale).
    /// With `substitute` false every variable stays a column and a fixed one gets the row
    /// x = value instead (the LP as written, for export).
    fn new(milp: &Milp, lower: &[f64], upper: &[f64], substitute: bool) -> Result<Self, ()> {
        let n = milp.len();
        let mut index = vec![None; n];
        let mut free = Vec::new();
        let mut fixed = vec![0.0; n];
        let (mut eq, mut ineq) = (Vec::new(), Vec::new());
        for j in 0..n {
            if lower[j] == upper[j] && substitute {
                fixed[j] = lower[j];
            } else {
                if lower[j] == upper[j] {
                    // As two opposite inequalities a fixed variable would leave the
                    // interior-point method no strictly feasible point.
                    eq.push((vec![(free.len(), 1.0)], lower[j]));
                }
                index[j] = Some(free.len());
                free.push(j);
            }
        }
        for r in &milp.rows {
            let sign = if r.sense == Sense::Ge { -1.0 } else { 1.0 };
            let mut rhs = sign * r.rhs;
            let mut coeffs = Vec::new();
            let mut scale = r.rhs.abs().max(1.0);
            for &(j, a) in &r.coeffs {
                match index[j] {
                    Some(k) => coeffs.push((k, sign * a)),
                    None => {
                        rhs -= sign * a * fixed[j];
                        scale = scale.max((a * fixed[j]).abs());
                    }
                }
            }
            let tol = 1e-9 * scale;
            match (coeffs.is_empty(), r.sense) {
                (true, Sense::Eq) if rhs.abs() > tol => return Err(()),
                (true, Sense::Le | Sense::Ge) if rhs < -tol => return Err(()),
                (true, _) => {}
                (false, Sense::Eq) => eq.push((coeffs, rhs)),
                (false, _) => ineq.push((coeffs, rhs)),
            }
        }
        Ok(Self {
            free,
            fixed,
            eq,
            ineq,
        })
    }

    /// The full point from the free variables' values.
    fn expand(&self, free_x: &[f64]) -> Vec<f64> {
        let mut x = self.fixed.clone();
        for (k, &j) in self.free.iter().enumerate() {
            x[j] = free_x[k];
        }
        x
    }
}

/// The clarabel solver of the reduced LP (the free variables' bounds as rows).
fn setup(
    milp: &Milp,
    reduced: &Reduced,
    lower: &[f64],
    upper: &[f64],
    accuracy: LpAccuracy,
) -> Result<DefaultSolver<f64>, String> {
    let n = reduced.free.len();
    let (eq, mut ineq) = (reduced.eq.clone(), reduced.ineq.clone());
    for (k, &j) in reduced.free.iter().enumerate() {
        if lower[j] == upper[j] {
            continue;
        }
        if upper[j].is_finite() {
            ineq.push((vec![(k, 1.0)], upper[j]));
        }
        if lower[j].is_finite() {
            ineq.push((vec![(k, -1.0)], -lower[j]));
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
    let cost: Vec<f64> = reduced.free.iter().map(|&j| milp.cost[j]).collect();
    DefaultSolver::new(&p, &cost, &a, &b, &cones, settings)
        .map_err(|e| format!("clarabel setup: {e}"))
}
