//! Branch and bound around the LP relaxation: deterministic cost perturbation against the
//! centre-of-face solutions of an interior-point solver, a rounding heuristic for an early
//! incumbent, most-fractional branching, depth first, pruning on bound, node and time limits.

use super::lp::{LpOutcome, solve_lp};
use super::milp::Milp;
use std::time::{Duration, Instant};

/// Settings of the search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BnbSettings {
    /// An integer variable within this of an integer counts as integral.
    pub integrality_tol: f64,
    /// Relative size of the deterministic tie-breaking perturbation of the costs.
    pub perturbation: f64,
    /// Most nodes explored.
    pub node_limit: usize,
    /// Wall-clock limit.
    pub time_limit: Duration,
}

impl Default for BnbSettings {
    fn default() -> Self {
        Self {
            integrality_tol: 1e-4,
            perturbation: 1e-6,
            node_limit: 20_000,
            time_limit: Duration::from_secs(30),
        }
    }
}

/// How the search ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BnbStatus {
    /// Proven optimal.
    Optimal,
    /// No integer-feasible point exists.
    Infeasible,
    /// Stopped at a limit with an incumbent (see the gap).
    FeasibleAtLimit,
    /// Stopped at a limit without an incumbent.
    LimitNoSolution,
    /// The LP failed numerically at the root.
    NumericalFailure,
}

/// The result of the search.
#[derive(Debug, Clone, PartialEq)]
pub struct BnbResult {
    /// How it ended.
    pub status: BnbStatus,
    /// Best integer point (integers exactly rounded), if any.
    pub x: Option<Vec<f64>>,
    /// Its objective (true, unperturbed costs).
    pub objective: f64,
    /// Lower bound on the optimum (true costs).
    pub bound: f64,
    /// Nodes explored.
    pub nodes: usize,
    /// Clarabel iterations over all LPs.
    pub lp_iterations: u64,
}

struct Node {
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// LP bound of the parent (perturbed costs).
    parent_bound: f64,
}

/// Minimises `milp` by branch and bound.
pub fn branch_and_bound(milp: &Milp, s: &BnbSettings) -> BnbResult {
    let start = Instant::now();
    let perturbed = perturb(milp, s.perturbation);
    let mut out = BnbResult {
        status: BnbStatus::Infeasible,
        x: None,
        objective: f64::INFINITY,
        bound: f64::NEG_INFINITY,
        nodes: 0,
        lp_iterations: 0,
    };
    let mut best = f64::INFINITY; // incumbent, perturbed costs
    let mut stack = vec![Node {
        lower: milp.lower.clone(),
        upper: milp.upper.clone(),
        parent_bound: f64::NEG_INFINITY,
    }];
    let mut root_bound = None;
    while let Some(node) = stack.pop() {
        if node.parent_bound >= best - 1e-12 * best.abs().max(1.0) {
            continue;
        }
        if out.nodes >= s.node_limit || start.elapsed() > s.time_limit {
            stack.push(node);
            break;
        }
        out.nodes += 1;
        let (lp, iters) = solve_lp(&perturbed, &node.lower, &node.upper);
        out.lp_iterations += u64::from(iters);
        let (obj, x) = match lp {
            LpOutcome::Optimal { objective, x, .. } => (objective, x),
            LpOutcome::Infeasible => continue,
            // Every variable is bounded, so a root LP that is neither optimal nor infeasible
            // (unbounded, limit, numerical error) is a numerical failure.
            _ if out.nodes == 1 => {
                out.status = BnbStatus::NumericalFailure;
                return out;
            }
            _ => continue, // a failed node LP is dropped (counted in `nodes`)
        };
        root_bound.get_or_insert(obj);
        if obj >= best - 1e-12 * best.abs().max(1.0) {
            continue;
        }
        if out.nodes == 1 {
            // Rounding heuristic: the root LP rounded is often feasible, an early incumbent.
            if let Some((o, xr)) = fix_and_solve(milp, &perturbed, &x, &mut out.lp_iterations) {
                best = o;
                out.x = Some(xr);
            }
        }
        match most_fractional(milp, &x, s.integrality_tol) {
            None => {
                // Integral: confirm with the integers fixed, continuous part re-optimised.
                if let Some((o, xr)) = fix_and_solve(milp, &perturbed, &x, &mut out.lp_iterations) {
                    if o < best {
                        best = o;
                        out.x = Some(xr);
                    }
                }
            }
            Some(j) => {
                let (down, up) = (x[j].floor(), x[j].floor() + 1.0);
                let mut lo_child = Node {
                    lower: node.lower.clone(),
                    upper: node.upper.clone(),
                    parent_bound: obj,
                };
                lo_child.upper[j] = down;
                let mut hi_child = Node {
                    lower: node.lower,
                    upper: node.upper,
                    parent_bound: obj,
                };
                hi_child.lower[j] = up;
                // Depth first into the side the LP leans to.
                if x[j] - down > 0.5 {
                    stack.push(lo_child);
                    stack.push(hi_child);
                } else {
                    stack.push(hi_child);
                    stack.push(lo_child);
                }
            }
        }
    }
    finish(milp, out, &stack, best, root_bound)
}

fn finish(
    milp: &Milp,
    mut out: BnbResult,
    open: &[Node],
    best: f64,
    root: Option<f64>,
) -> BnbResult {
    if let Some(x) = &out.x {
        out.objective = milp.objective(x);
    }
    let open_bound = open
        .iter()
        .map(|n| n.parent_bound)
        .fold(f64::INFINITY, f64::min);
    out.status = match (&out.x, open.is_empty()) {
        (Some(_), true) => BnbStatus::Optimal,
        (None, true) => BnbStatus::Infeasible,
        (Some(_), false) => BnbStatus::FeasibleAtLimit,
        (None, false) => BnbStatus::LimitNoSolution,
    };
    // The bound is on the perturbed problem; the perturbation is below 1e-6 relative.
    out.bound = if open.is_empty() {
        out.objective
    } else {
        open_bound.min(best).max(root.unwrap_or(f64::NEG_INFINITY))
    };
    out
}

/// Costs plus a deterministic perturbation of relative size `eps`, different for every
/// variable, so that tied options have a unique LP optimum (an interior-point solver returns
/// the centre of a tied face: a symmetric fleet gives 1/3 everywhere).
fn perturb(milp: &Milp, eps: f64) -> Milp {
    let scale = milp
        .cost
        .iter()
        .fold(0.0f64, |m, c| m.max(c.abs()))
        .max(1.0);
    let mut p = milp.clone();
    for (j, c) in p.cost.iter_mut().enumerate() {
        if milp.integer[j] {
            *c += eps * scale * (1.0 + ((j * 7919) % 1000) as f64 / 1000.0);
        }
    }
    p
}

/// The integer variable farthest from an integer, if any is beyond `tol` (ties: lowest index).
fn most_fractional(milp: &Milp, x: &[f64], tol: f64) -> Option<usize> {
    (0..milp.len())
        .filter(|&j| milp.integer[j])
        .map(|j| (j, (x[j] - x[j].round()).abs()))
        .filter(|&(_, f)| f > tol)
        .fold(None, |best: Option<(usize, f64)>, (j, f)| match best {
            Some((_, bf)) if bf >= f => best,
            _ => Some((j, f)),
        })
        .map(|(j, _)| j)
}

/// Fixes every integer variable at its rounded value and re-solves for the rest; returns the
/// perturbed objective and the point when feasible.
fn fix_and_solve(
    milp: &Milp,
    perturbed: &Milp,
    x: &[f64],
    iters: &mut u64,
) -> Option<(f64, Vec<f64>)> {
    let (mut lo, mut up) = (milp.lower.clone(), milp.upper.clone());
    for j in (0..milp.len()).filter(|&j| milp.integer[j]) {
        let v = x[j].round().clamp(milp.lower[j], milp.upper[j]);
        lo[j] = v;
        up[j] = v;
    }
    let (lp, n) = solve_lp(perturbed, &lo, &up);
    *iters += u64::from(n);
    let LpOutcome::Optimal {
        objective, mut x, ..
    } = lp
    else {
        return None;
    };
    for j in (0..milp.len()).filter(|&j| milp.integer[j]) {
        x[j] = lo[j];
    }
    (milp.violation(&x) <= 1e-6).then_some((objective, x))
}
