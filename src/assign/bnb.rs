//! Branch and bound around the LP relaxation: deterministic cost perturbation against the
//! centre-of-face solutions of an interior-point solver, a rounding heuristic for an early
//! incumbent, most-fractional branching, best-bound search with depth-first dives, pruning on
//! bound, node and time limits.
//!
//! Sound: a node is discarded only with a proof (an LP optimum at full accuracy above the
//! incumbent, or a full-accuracy infeasibility certificate). A node LP that fails, stops at
//! its iteration limit or is solved only to reduced accuracy is solved again at
//! [`LpAccuracy::Strict`]; if that does not settle it either, the node is kept *unresolved*
//! with its parent's bound, which then counts in the global bound, and the search can no
//! longer end `Optimal` unless the incumbent beats that bound.

use super::lp::{LpAccuracy, LpOutcome, solve_lp, solve_lp_with};
use super::milp::Milp;
use crate::progress::{Meter, Task};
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
    /// Wall-clock limit (default none: results then do not depend on the machine).
    pub time_limit: Duration,
    /// For soundness tests only: make node LPs fail, as if clarabel had, at this rate.
    pub inject_failures: Option<FailureInjection>,
}

/// Deterministic failures of node LPs, to test that the search stays sound: node `k` fails
/// (at every accuracy) when a hash of (`seed`, `k`) falls below `rate` (0–1). The root never
/// fails.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FailureInjection {
    /// Seed of the hash.
    pub seed: u64,
    /// Share of the node LPs that fail.
    pub rate: f64,
}

impl FailureInjection {
    fn fails(&self, node: usize) -> bool {
        // A hash of (seed, node): well mixed, the same on every machine.
        node > 1 && crate::rng::unit(crate::rng::mix2(self.seed, node as u64)) < self.rate
    }
}

impl Default for BnbSettings {
    fn default() -> Self {
        Self {
            integrality_tol: 1e-4,
            perturbation: 1e-6,
            node_limit: 20_000,
            time_limit: Duration::MAX,
            inject_failures: None,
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
    /// Nodes whose LP could not be settled even at strict accuracy and whose parent's bound
    /// is below the incumbent: kept in the bound, never explored.
    pub unresolved: usize,
    /// The limit that stopped the search, if one did.
    pub stopped_by: Option<BnbLimit>,
}

impl BnbResult {
    /// No point found, no node explored, no bound: the start of a search that ends `status`
    /// if nothing else is learnt.
    pub(crate) fn nothing(status: BnbStatus) -> Self {
        Self {
            status,
            x: None,
            objective: f64::INFINITY,
            bound: f64::NEG_INFINITY,
            nodes: 0,
            lp_iterations: 0,
            unresolved: 0,
            stopped_by: None,
        }
    }
}

/// A limit of the search.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum BnbLimit {
    /// [`BnbSettings::node_limit`].
    Nodes,
    /// [`BnbSettings::time_limit`].
    Time,
}

/// What a node's LP proved.
enum NodeLp {
    /// An optimum at full accuracy (perturbed costs) and its point.
    Solved { objective: f64, x: Vec<f64> },
    /// Infeasible, with a full-accuracy certificate.
    Infeasible,
    /// Neither, at either accuracy.
    Unresolved,
}

/// The node's LP at the default accuracy, again at strict accuracy when that did not settle
/// it; adds clarabel's iterations to `iters`.
fn solve_node(p: &Milp, node: &Node, iters: &mut u64, failed: bool) -> NodeLp {
    for accuracy in [LpAccuracy::Default, LpAccuracy::Strict] {
        let (lp, n) = solve_lp_with(p, &node.lower, &node.upper, accuracy);
        *iters += u64::from(n);
        match lp {
            _ if failed => {}
            LpOutcome::Optimal {
                objective,
                x,
                reduced_accuracy: false,
            } => return NodeLp::Solved { objective, x },
            LpOutcome::Infeasible {
                reduced_accuracy: false,
            } => return NodeLp::Infeasible,
            _ => {}
        }
    }
    NodeLp::Unresolved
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
    let mut out = BnbResult::nothing(BnbStatus::Infeasible);
    let mut best = f64::INFINITY; // incumbent, perturbed costs
    // Parents' bounds of the nodes whose LP could not be settled.
    let mut unresolved: Vec<f64> = Vec::new();
    let mut open = OpenNodes::new(Node {
        lower: milp.lower.clone(),
        upper: milp.upper.clone(),
        parent_bound: f64::NEG_INFINITY,
    });
    let mut root_bound = None;
    let meter = Meter::start(Task::BranchAndBound, s.node_limit as u64);
    while let Some(node) = open.next() {
        if out.nodes % 16 == 0 {
            meter.set(out.nodes as u64, || node_note(best, &open));
        }
        if pruned_by(node.parent_bound, best) {
            continue;
        }
        if out.nodes >= s.node_limit || start.elapsed() > s.time_limit {
            out.stopped_by = Some(if out.nodes >= s.node_limit {
                BnbLimit::Nodes
            } else {
                BnbLimit::Time
            });
            open.keep(node);
            break;
        }
        out.nodes += 1;
        let failed = s.inject_failures.is_some_and(|f| f.fails(out.nodes));
        let (obj, x) = match solve_node(&perturbed, &node, &mut out.lp_iterations, failed) {
            NodeLp::Solved { objective, x } => (objective, x),
            NodeLp::Infeasible => continue,
            // Every variable is bounded, so a root LP that is neither optimal nor infeasible
            // (unbounded, limit, numerical error) is a numerical failure.
            NodeLp::Unresolved if out.nodes == 1 => {
                out.status = BnbStatus::NumericalFailure;
                return out;
            }
            NodeLp::Unresolved => {
                unresolved.push(node.parent_bound);
                continue;
            }
        };
        root_bound.get_or_insert(obj);
        if pruned_by(obj, best) {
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
                // Integral: confirm with the integers fixed, continuous part re-optimised. A
                // point that cannot be confirmed leaves the node unsettled at its own bound.
                match fix_and_solve(milp, &perturbed, &x, &mut out.lp_iterations) {
                    Some((o, xr)) if o < best => {
                        best = o;
                        out.x = Some(xr);
                    }
                    Some(_) => {}
                    None => unresolved.push(obj),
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
                // Dive into the side the LP leans to; the other waits by its bound.
                if x[j] - down > 0.5 {
                    open.dive(hi_child, lo_child);
                } else {
                    open.dive(lo_child, hi_child);
                }
            }
        }
    }
    let open = open.bounds();
    finish(milp, out, &open, &unresolved, best, root_bound)
}

/// How the search stands, for a progress bar: incumbent and best open bound (perturbed costs).
fn node_note(best: f64, open: &OpenNodes) -> String {
    let bound = open.bounds().into_iter().fold(f64::INFINITY, f64::min);
    if best.is_finite() {
        format!("incumbent {best:.6}, open bound {bound:.6}")
    } else {
        "no incumbent yet".to_owned()
    }
}

/// The nodes not yet explored, in the order of best-bound search with depth-first dives: the
/// child a node's LP leans to is explored next (a dive finds incumbents early, as depth first
/// does); when a dive ends, the waiting node of least parent bound is taken (ties: the one
/// waiting longest), which raises the global bound fastest. Deterministic.
struct OpenNodes {
    diving: Option<Node>,
    waiting: std::collections::BinaryHeap<Waiting>,
    arrivals: u64,
}

/// A waiting node, ordered so that the heap's top is the least bound, then the earliest.
struct Waiting {
    node: Node,
    arrival: u64,
}

impl Ord for Waiting {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        other
            .node
            .parent_bound
            .total_cmp(&self.node.parent_bound)
            .then(other.arrival.cmp(&self.arrival))
    }
}

impl PartialOrd for Waiting {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl PartialEq for Waiting {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other).is_eq()
    }
}

impl Eq for Waiting {}

impl OpenNodes {
    fn new(root: Node) -> Self {
        Self {
            diving: Some(root),
            waiting: std::collections::BinaryHeap::new(),
            arrivals: 0,
        }
    }

    /// The next node to explore.
    fn next(&mut self) -> Option<Node> {
        self.diving
            .take()
            .or_else(|| self.waiting.pop().map(|w| w.node))
    }

    /// Explore `first` next; `other` waits.
    fn dive(&mut self, first: Node, other: Node) {
        self.keep(other);
        self.diving = Some(first);
    }

    /// `node` waits (a sibling, or a node taken when a limit stopped the search).
    fn keep(&mut self, node: Node) {
        self.arrivals += 1;
        self.waiting.push(Waiting {
            node,
            arrival: self.arrivals,
        });
    }

    /// The parent bounds of every node left.
    fn bounds(&self) -> Vec<f64> {
        let waiting = self.waiting.iter().map(|w| w.node.parent_bound);
        self.diving
            .iter()
            .map(|n| n.parent_bound)
            .chain(waiting)
            .collect()
    }
}

/// A node with this LP bound cannot beat the incumbent `best` (perturbed costs; never
/// without an incumbent).
fn pruned_by(bound: f64, best: f64) -> bool {
    best.is_finite() && bound >= best - 1e-12 * best.abs().max(1.0)
}

/// Status and bound from the nodes left: `open` (not explored, at a limit) and `unresolved`
/// (explored, LP unsettled), each by its bound; those at or above the incumbent `best` are
/// pruned by it, so they prove nothing is missing.
fn finish(
    milp: &Milp,
    mut out: BnbResult,
    open: &[f64],
    unresolved: &[f64],
    best: f64,
    root: Option<f64>,
) -> BnbResult {
    if let Some(x) = &out.x {
        out.objective = milp.objective(x);
    }
    let below = |b: &&f64| !pruned_by(**b, best);
    let open: Vec<f64> = open.iter().filter(below).copied().collect();
    let unresolved: Vec<f64> = unresolved.iter().filter(below).copied().collect();
    out.unresolved = unresolved.len();
    let left_bound = open
        .iter()
        .chain(&unresolved)
        .fold(f64::INFINITY, |m, &b| m.min(b));
    out.status = match (&out.x, open.is_empty(), unresolved.is_empty()) {
        (Some(_), true, true) => BnbStatus::Optimal,
        (None, true, true) => BnbStatus::Infeasible,
        (Some(_), _, _) => BnbStatus::FeasibleAtLimit,
        (None, false, _) => BnbStatus::LimitNoSolution,
        (None, true, false) => BnbStatus::NumericalFailure,
    };
    // The bound is on the perturbed problem; the perturbation is below 1e-6 relative.
    out.bound = if open.is_empty() && unresolved.is_empty() {
        out.objective
    } else {
        left_bound.min(best).max(root.unwrap_or(f64::NEG_INFINITY))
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
