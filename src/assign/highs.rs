//! The reference solver: the same [`Milp`] solved by HiGHS (cargo feature `highs`), so that
//! coplan's own search can be checked against, and timed beside, a state-of-the-art MILP
//! solver in one process. HiGHS runs on one thread with a zero relative gap (its default stops
//! at 1e-4), so an `Optimal` from either solver means the same thing, and with one thread its
//! search is deterministic.

use super::bnb::{BnbLimit, BnbResult, BnbSettings, BnbStatus};
use super::milp::{Milp, Sense};
use highs::{HighsModelStatus, HighsSolutionStatus, RowProblem};

/// Largest violation (relative to the row's scale, see [`Milp::violation`]) of a point HiGHS
/// calls feasible that coplan accepts.
const POINT_TOL: f64 = 1e-6;

/// Minimises `milp` with HiGHS under the node and time limits of `s` (the other settings are
/// coplan's own search's).
pub fn solve_highs(milp: &Milp, s: &BnbSettings) -> BnbResult {
    let mut out = BnbResult::nothing(BnbStatus::NumericalFailure);
    let mut model = to_highs(milp).optimise(highs::Sense::Minimise);
    model.make_quiet();
    model.set_option("threads", 1);
    model.set_option("mip_rel_gap", 0.0);
    model.set_option("mip_abs_gap", 0.0);
    model.set_option(
        "mip_max_nodes",
        i32::try_from(s.node_limit).unwrap_or(i32::MAX),
    );
    if s.time_limit != std::time::Duration::MAX {
        model.set_option("time_limit", s.time_limit.as_secs_f64());
    }
    let Ok(solved) = model.try_solve() else {
        return out;
    };
    out.nodes = node_count(&solved);
    out.lp_iterations = u64::try_from(solved.simplex_iteration_count()).unwrap_or(0);
    let has_point = solved.primal_solution_status() == HighsSolutionStatus::Feasible;
    let x = has_point
        .then(|| integral(milp, solved.get_solution().columns()))
        .filter(|x| milp.violation(x) <= POINT_TOL);
    let bound = solved
        .double_info_value(c"mip_dual_bound")
        .unwrap_or(f64::NEG_INFINITY);
    match solved.status() {
        HighsModelStatus::Optimal | HighsModelStatus::ModelEmpty => {
            out.status = BnbStatus::Optimal;
            if milp.is_empty() {
                out.x = Some(Vec::new());
            } else if x.is_none() {
                out.status = BnbStatus::NumericalFailure;
                return out;
            } else {
                out.x = x;
            }
        }
        HighsModelStatus::Infeasible => out.status = BnbStatus::Infeasible,
        limit @ (HighsModelStatus::ReachedTimeLimit
        | HighsModelStatus::ReachedIterationLimit
        | HighsModelStatus::ReachedSolutionLimit) => {
            out.stopped_by = Some(if limit == HighsModelStatus::ReachedTimeLimit {
                BnbLimit::Time
            } else {
                BnbLimit::Nodes
            });
            out.status = if x.is_some() {
                BnbStatus::FeasibleAtLimit
            } else {
                BnbStatus::LimitNoSolution
            };
            out.x = x;
            out.bound = bound;
        }
        _ => return out,
    }
    if let Some(x) = &out.x {
        out.objective = milp.objective(x);
        if out.status == BnbStatus::Optimal {
            out.bound = out.objective;
        }
    }
    out
}

/// `milp` as HiGHS's row-wise problem (HiGHS reads ±∞ bounds as free).
fn to_highs(milp: &Milp) -> RowProblem {
    let mut p = RowProblem::default();
    let cols: Vec<highs::Col> = (0..milp.len())
        .map(|j| {
            p.add_column_with_integrality(
                milp.cost[j],
                milp.lower[j]..=milp.upper[j],
                milp.integer[j],
            )
        })
        .collect();
    for r in &milp.rows {
        let coeffs: Vec<(highs::Col, f64)> = r.coeffs.iter().map(|&(j, a)| (cols[j], a)).collect();
        match r.sense {
            Sense::Le => p.add_row(..=r.rhs, &coeffs),
            Sense::Ge => p.add_row(r.rhs.., &coeffs),
            Sense::Eq => p.add_row(r.rhs..=r.rhs, &coeffs),
        }
    }
    p
}

/// HiGHS's point with every integer variable rounded to its integer.
fn integral(milp: &Milp, x: &[f64]) -> Vec<f64> {
    x.iter()
        .zip(&milp.integer)
        .map(|(&v, &int)| if int { v.round() } else { v })
        .collect()
}

/// Branch-and-bound nodes HiGHS explored (an int64 info value, which the `highs` crate does
/// not read, so through its C API).
fn node_count(solved: &highs::SolvedModel) -> usize {
    let mut n: i64 = 0;
    // SAFETY: the pointer is the live HiGHS instance `solved` owns; the name is a
    // NUL-terminated info key of type int64, and `n` outlives the call.
    let status = unsafe {
        highs_sys::Highs_getInt64InfoValue(solved.as_ptr(), c"mip_node_count".as_ptr(), &mut n)
    };
    if status == 0 {
        usize::try_from(n).unwrap_or(0)
    } else {
        0
    }
}
