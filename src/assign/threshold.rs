//! Bottleneck (min-max) objectives by threshold search.
//!
//! The objective is w·B + (the other terms), with B ≥ value_o·x_o for every option. At an
//! optimum B is the largest value of a chosen option (or 0), so it is one of finitely many
//! values τ_0 < τ_1 < … . With B fixed at τ and every option of larger value fixed out, the
//! rest is a weighted assignment, which the LP relaxation nearly always settles at the root;
//! call its optimum g(τ) (+∞ when infeasible). Allowing more options can only help, so g is
//! non-increasing, and the optimum is min_k w·τ_k + g(τ_k).
//!
//! The search evaluates g at both ends and splits intervals: on (τ_a, τ_b] every f is at least
//! w·τ_{a+1} + g(τ_b), and when g(τ_a) = g(τ_b) g is constant there and f is least at τ_a,
//! already evaluated. An interval is dropped only on one of those proofs, so the result is
//! exact; each g comes from the proven branch and bound, and a sub-search that is not proven
//! optimal (or infeasible) abandons the threshold search for the plain one.

use super::bnb::{BnbResult, BnbSettings, BnbStatus, branch_and_bound};
use super::milp::Milp;

/// Where the bottleneck sits in a model: its variable and each option's (variable, value).
#[derive(Debug, Clone, PartialEq)]
pub struct Bottleneck {
    /// The variable B.
    pub var: usize,
    /// Each option's x variable and its normalised value in B ≥ value·x.
    pub options: Vec<(usize, f64)>,
}

/// Minimises `milp` (whose bottleneck is `b`) exactly by threshold search; `None` when a
/// sub-search could not be proven (the caller then runs the plain branch and bound).
pub fn threshold_search(milp: &Milp, b: &Bottleneck, s: &BnbSettings) -> Option<BnbResult> {
    let mut taus: Vec<f64> = b.options.iter().map(|o| o.1).chain([0.0]).collect();
    taus.sort_by(f64::total_cmp);
    taus.dedup();
    let w = milp.cost[b.var];
    let mut out = BnbResult {
        bound: f64::INFINITY,
        ..BnbResult::nothing(BnbStatus::Infeasible)
    };
    // g(τ_k) (+∞ when infeasible), keeping the best point in `out`; `None` when unproven.
    let evaluate = |k: usize, out: &mut BnbResult| -> Option<f64> {
        let r = branch_and_bound(&fixed_at(milp, b, taus[k]), &remaining(s, out.nodes)?);
        out.nodes += r.nodes;
        out.lp_iterations += r.lp_iterations;
        match (r.status, r.x) {
            (BnbStatus::Optimal, Some(x)) => {
                let f = milp.objective(&x);
                if f < out.objective {
                    out.objective = f;
                    out.x = Some(x);
                }
                Some(f - w * taus[k])
            }
            (BnbStatus::Infeasible, _) => Some(f64::INFINITY),
            _ => None,
        }
    };
    let last = taus.len() - 1;
    let g_last = evaluate(last, &mut out)?;
    if g_last == f64::INFINITY {
        // Everything allowed and still infeasible: so is the whole problem.
        return Some(out);
    }
    let g_first = evaluate(0, &mut out)?;
    let mut intervals = vec![(0, g_first, last, g_last)];
    while let Some((a, g_a, z, g_z)) = intervals.pop() {
        let same = g_a - g_z <= 1e-9 * g_z.abs().max(1.0);
        if z <= a + 1 || same || w * taus[a + 1] + g_z >= out.objective {
            continue;
        }
        let mid = (a + z) / 2;
        let g_mid = evaluate(mid, &mut out)?;
        intervals.push((mid, g_mid, z, g_z));
        intervals.push((a, g_a, mid, g_mid));
    }
    out.status = BnbStatus::Optimal;
    out.bound = out.objective;
    Some(out)
}

/// `milp` with B fixed at `tau` and every option of larger value fixed out.
fn fixed_at(milp: &Milp, b: &Bottleneck, tau: f64) -> Milp {
    let mut m = milp.clone();
    m.lower[b.var] = tau;
    m.upper[b.var] = tau;
    for &(x, value) in &b.options {
        if value > tau {
            m.upper[x] = 0.0;
        }
    }
    m
}

/// `s` with the nodes still allowed after `used`; `None` when none are left.
fn remaining(s: &BnbSettings, used: usize) -> Option<BnbSettings> {
    (used < s.node_limit).then(|| BnbSettings {
        node_limit: s.node_limit - used,
        ..*s
    })
}
