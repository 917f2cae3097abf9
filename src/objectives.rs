//! Every assignment objective on one candidate table, each timed by the same timing stage:
//! the weighted sum, min-max length, min-max arrival, and satisficing at acceptability levels
//! taken from the instance's own range (`coplan objectives`).
//!
//! Satisficing (Beard & McLain) asks acceptability A ≥ q·rejectability R on top of the
//! weighted objective R − A, with A the rewards (targets attacked by priority, the
//! diminishing vehicle slots) and R the costs (length and exposure, each over its largest
//! option). Below q_w, the ratio A/R of the weighted optimum, the row does not bind and the
//! answer is the weighted one; above q_max = max A/R over every feasible assignment, nothing
//! is feasible. q_max is found exactly by Dinkelbach's method: each step solves the weighted
//! MILP with the cost weights scaled by q.

use crate::assign::{AssignProblem, AssignStatus, Assignment, assign};
use crate::candidates::Candidate;
use crate::metrics::{PlanMetrics, plan_metrics};
use crate::plan::assigned_targets;
use crate::scenario::{AssignOptions, AssignWeights, Objective, Scenario, TargetIx};
use crate::timing::{TimedTeam, coordinate};

/// Which objective a run solved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// One of the three objective functions, without the satisficing row.
    Plain(Objective),
    /// The weighted objective with A ≥ q·R.
    Satisficing(f64),
}

impl Kind {
    /// `weighted`, `minmax-length`, `minmax-arrival`, `satisficing q=0.812`.
    pub fn label(&self) -> String {
        match self {
            Self::Plain(o) => o.as_str().to_owned(),
            Self::Satisficing(q) => format!("satisficing q={q:.4}"),
        }
    }

    /// A short name for figures: `weighted`, `mm-length`, `mm-arrival`, `sat 0.812`.
    pub fn short_label(&self) -> String {
        match self {
            Self::Plain(Objective::Weighted) => "weighted".into(),
            Self::Plain(Objective::MinmaxLength) => "mm-length".into(),
            Self::Plain(Objective::MinmaxArrival) => "mm-arrival".into(),
            Self::Satisficing(q) => format!("sat {q:.3}"),
        }
    }

    /// The scenario's assignment options with this objective.
    pub fn options(&self, base: &AssignOptions) -> AssignOptions {
        let (objective, satisficing) = match *self {
            Self::Plain(o) => (o, None),
            Self::Satisficing(q) => (Objective::Weighted, Some(q)),
        };
        AssignOptions {
            objective,
            satisficing,
            ..base.clone()
        }
    }
}

/// Acceptability and rejectability of an assignment (satisficing's two sides).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Terms {
    /// Rewards: Σ over attacked targets of w_targets·priority / Σ priority, plus
    /// w_vehicles·(1 + 1/2 + … + 1/n) for a team of n.
    pub acceptability: f64,
    /// Costs: Σ over the chosen options of w_length·L/L_max + w_exposure·E/E_max.
    pub rejectability: f64,
}

impl Terms {
    /// A / R (+∞ when R is 0).
    pub fn ratio(&self) -> f64 {
        if self.rejectability > 0.0 {
            self.acceptability / self.rejectability
        } else {
            f64::INFINITY
        }
    }
}

/// The two sides of `chosen` (an option per vehicle, None: not sent) under weights `w`, from
/// the problem's data and the model's definition.
pub fn terms(p: &AssignProblem, w: &AssignWeights, chosen: &[Option<usize>]) -> Terms {
    let sc = p.scales();
    let mut t = Terms {
        acceptability: 0.0,
        rejectability: 0.0,
    };
    for (j, target) in p.targets.iter().enumerate() {
        let n = chosen
            .iter()
            .flatten()
            .filter(|&&i| p.options[i].target == TargetIx(j))
            .count();
        if n > 0 {
            t.acceptability += w.targets * target.priority / sc.priority
                + w.vehicles * (1..=n).map(|r| 1.0 / r as f64).sum::<f64>();
        }
    }
    for &i in chosen.iter().flatten() {
        let o = &p.options[i];
        t.rejectability +=
            w.length * o.length_m / sc.length + w.exposure * o.exposure / sc.exposure;
    }
    t
}

/// Where satisficing's q is interesting on this instance.
#[derive(Debug, Clone, PartialEq)]
pub struct SatisficingScale {
    /// A and R of the weighted optimum (None: no weighted optimum).
    pub at_weighted: Option<Terms>,
    /// q_w = A/R of the weighted optimum: at or below it satisficing gives the weighted answer.
    pub q_weighted: Option<f64>,
    /// The largest q any feasible assignment meets (None: unbounded or not found).
    pub q_max: Option<f64>,
    /// The longest option, m, and the largest option exposure, s·km⁻⁴: R's units.
    pub length_scale_m: f64,
    /// See `length_scale_m`.
    pub exposure_scale: f64,
}

/// One objective's assignment, as timed and measured.
#[derive(Debug, Clone)]
pub struct Run {
    /// Which objective.
    pub kind: Kind,
    /// The options it was solved under.
    pub options: AssignOptions,
    /// The MILP's answer and statistics.
    pub assignment: Assignment,
    /// A and R of the chosen assignment, under the scenario's weights.
    pub terms: Terms,
    /// The teams as the timing stage timed them (empty when the assignment failed).
    pub teams: Vec<TimedTeam>,
    /// The flown plan in physical units.
    pub metrics: PlanMetrics,
}

impl Run {
    /// Assigned and timed: every team has a common time.
    pub fn ok(&self) -> bool {
        matches!(self.assignment.status, AssignStatus::Optimal)
            && self
                .teams
                .iter()
                .all(|t| t.status == crate::timing::TeamStatus::Ok)
    }
}

/// Every objective on the same table.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// The runs: the three objective functions, then satisficing at each level.
    pub runs: Vec<Run>,
    /// The satisficing range of this instance.
    pub scale: SatisficingScale,
    /// The q levels asked for that no assignment meets, with q_max to name.
    pub infeasible_q: Vec<f64>,
    /// Candidates in the table.
    pub candidates: usize,
}

/// Runs every objective over `candidates` (one table, as `plan` builds it) and times each
/// answer with the scenario's timing stage. `levels`: the satisficing q values; None picks
/// three from the instance's range, q_w + (q_max − q_w)·{1/3, 2/3, 1}.
pub fn compare(s: &Scenario, candidates: &[Candidate], levels: Option<&[f64]>) -> Comparison {
    let problem = AssignProblem::from_candidates(s, candidates);
    let base = &s.planner().assign;
    let mut runs: Vec<Run> = Objective::ALL
        .iter()
        .map(|&o| run(s, candidates, &problem, Kind::Plain(o)))
        .collect();
    let at_weighted = (runs[0].assignment.status == AssignStatus::Optimal).then_some(runs[0].terms);
    let q_weighted = at_weighted.map(|t| t.ratio()).filter(|q| q.is_finite());
    let q_max = q_weighted.and_then(|q| largest_q(&problem, base, q));
    let sc = problem.scales();
    let scale = SatisficingScale {
        at_weighted,
        q_weighted,
        q_max,
        length_scale_m: sc.length,
        exposure_scale: sc.exposure,
    };
    let chosen: Vec<f64> = match levels {
        Some(l) => l.to_vec(),
        None => default_levels(q_weighted, q_max),
    };
    let mut infeasible_q = Vec::new();
    for q in chosen {
        let r = run(s, candidates, &problem, Kind::Satisficing(q));
        if r.assignment.status == AssignStatus::Infeasible {
            infeasible_q.push(q);
        }
        runs.push(r);
    }
    Comparison {
        runs,
        scale,
        infeasible_q,
        candidates: candidates.len(),
    }
}

/// q_w + (q_max − q_w)·{1/3, 2/3} and q_max less a relative 10⁻⁶ (at q_max itself the row
/// holds with equality, and rounding may call it infeasible); one level when the range is
/// empty.
fn default_levels(q_weighted: Option<f64>, q_max: Option<f64>) -> Vec<f64> {
    match (q_weighted, q_max) {
        (Some(lo), Some(hi)) if hi > lo * (1.0 + 1e-6) => vec![
            lo + (hi - lo) / 3.0,
            lo + 2.0 * (hi - lo) / 3.0,
            hi * (1.0 - 1e-6),
        ],
        (Some(lo), _) => vec![lo * (1.0 - 1e-6)],
        _ => Vec::new(),
    }
}

/// One objective: assigned, timed and measured.
fn run(s: &Scenario, candidates: &[Candidate], problem: &AssignProblem, kind: Kind) -> Run {
    let options = kind.options(&s.planner().assign);
    let assignment = assign(problem, &options);
    let ok = matches!(
        assignment.status,
        AssignStatus::Optimal | AssignStatus::Feasible { .. }
    );
    let teams = if ok {
        let targets = assigned_targets(s, candidates, &assignment);
        coordinate(s, candidates, &targets, &assignment.chosen).0
    } else {
        Vec::new()
    };
    Run {
        kind,
        terms: terms(problem, &s.planner().assign.weights, &assignment.chosen),
        metrics: plan_metrics(s, &teams),
        options,
        assignment,
        teams,
    }
}

/// max A/R over the feasible assignments, from q = `start` (a feasible ratio) by Dinkelbach's
/// method: x_k minimises q_k·R − A (the weighted MILP with the cost weights scaled by q_k);
/// while that minimum is negative, q_{k+1} = A/R of x_k > q_k. Ends when the minimum is 0
/// (up to 10⁻⁹): then no assignment has a larger ratio. None when some optimum has R = 0
/// (the ratio is unbounded) or a MILP is not solved to optimality.
pub fn largest_q(p: &AssignProblem, base: &AssignOptions, start: f64) -> Option<f64> {
    let w = base.weights;
    let mut q = start;
    for _ in 0..100 {
        let scaled = AssignOptions {
            objective: Objective::Weighted,
            satisficing: None,
            weights: AssignWeights {
                length: q * w.length,
                exposure: q * w.exposure,
                ..w
            },
            ..base.clone()
        };
        let a = assign(p, &scaled);
        if a.status != AssignStatus::Optimal {
            return None;
        }
        let t = terms(p, &w, &a.chosen);
        let gain = t.acceptability - q * t.rejectability;
        if gain <= 1e-9 * t.acceptability.abs().max(1.0) {
            return Some(q);
        }
        q = t.ratio();
        if !q.is_finite() {
            return None;
        }
    }
    None
}

/// One point of a length–exposure front: an assignment optimal for its weights or its
/// ε-constraint, with its totals over the chosen options (nominal speed).
#[derive(Debug, Clone, PartialEq)]
pub struct FrontPoint {
    /// How it was found: `weights L 0.70 / E 0.30` or `ε: length ≤ 63.21 km`.
    pub how: String,
    /// The option per vehicle.
    pub chosen: Vec<Option<usize>>,
    /// Σ of the chosen options' lengths, m.
    pub length_m: f64,
    /// Σ of the chosen options' exposures at nominal speed, s·km⁻⁴.
    pub exposure: f64,
    /// The reward side A (targets attacked, vehicles per target) under the scenario's weights.
    pub reward: f64,
}

/// Tie-break weight of the other term in a weighted point with a zero weight and in an
/// ε-constraint point: small enough not to move the trade-off, large enough that no reported
/// point is weakly dominated.
const TIE_BREAK: f64 = 1e-4;

/// The non-dominated assignments of `p` in (Σ length, Σ exposure, −A) from `steps` weighted
/// sums (the length weight from 1 down to 0, the exposure weight up from 0, the reward weights
/// of `base` kept) and `steps` − 2 ε-constraint points (least exposure with Σ length ≤ ε, ε
/// evenly between the weighted points' shortest and longest), which reach the parts of the
/// front that weighted sums miss where it is not convex. Every point is an optimum of its
/// MILP with every weight positive, so none is dominated by any feasible assignment; points
/// dominated by another found point (or equal to one) are left out. Sorted by length.
///
/// The reward A is the third criterion so that sending fewer vehicles is not counted as a
/// shorter, less exposed plan.
pub fn front(p: &AssignProblem, base: &AssignOptions, steps: usize) -> Vec<FrontPoint> {
    let steps = steps.max(2);
    let mut found = Vec::new();
    for k in 0..steps {
        let alpha = k as f64 / (steps - 1) as f64;
        let (wl, we) = ((1.0 - alpha).max(TIE_BREAK), alpha.max(TIE_BREAK));
        let how = format!("weights L {:.2} / E {:.2}", 1.0 - alpha, alpha);
        found.extend(solve_point(p, base, wl, we, &[], how));
    }
    let lo = found
        .iter()
        .map(|f| f.length_m)
        .fold(f64::INFINITY, f64::min);
    let hi = found
        .iter()
        .map(|f| f.length_m)
        .fold(f64::NEG_INFINITY, f64::max);
    if hi > lo {
        let lengths: Vec<f64> = p.options.iter().map(|o| o.length_m).collect();
        for k in 1..steps - 1 {
            let eps = lo + (hi - lo) * k as f64 / (steps - 1) as f64;
            let cap = crate::assign::Cap::Options {
                name: "epsilon_length".into(),
                per_option: lengths.clone(),
                at_most: eps,
            };
            let how = format!("ε: length ≤ {:.2} km", eps / 1000.0);
            found.extend(solve_point(p, base, TIE_BREAK, 1.0, &[cap], how));
        }
    }
    let polished = found.into_iter().map(|f| polish(p, base, f)).collect();
    non_dominated(polished)
}

/// Benson's test: the best of L/L_max + E/E_max − A over the assignments no worse than `f` in
/// length, exposure and reward. Any optimum of it is non-dominated (an assignment dominating
/// it would be in the same region with a strictly smaller sum), which a weighted sum with a
/// near-zero weight or an ε-constraint does not guarantee once the MILP's tie-breaking
/// tolerance swallows the small term (a point with equal length and more exposure than
/// another was reported on random instances). `f` itself when nothing better is found.
fn polish(p: &AssignProblem, base: &AssignOptions, f: FrontPoint) -> FrontPoint {
    let slack = |v: f64| v + 1e-9 * v.abs().max(1.0);
    let caps = [
        crate::assign::Cap::Options {
            name: "polish_length".into(),
            per_option: p.options.iter().map(|o| o.length_m).collect(),
            at_most: slack(f.length_m),
        },
        crate::assign::Cap::Options {
            name: "polish_exposure".into(),
            per_option: p.options.iter().map(|o| o.exposure).collect(),
            at_most: slack(f.exposure),
        },
        crate::assign::Cap::RewardAtLeast(f.reward - 1e-9 * f.reward.abs().max(1.0)),
    ];
    match solve_point(p, base, 1.0, 1.0, &caps, f.how.clone()) {
        Some(better) if dominates(&better, &f) => better,
        _ => f,
    }
}

fn solve_point(
    p: &AssignProblem,
    base: &AssignOptions,
    length: f64,
    exposure: f64,
    caps: &[crate::assign::Cap],
    how: String,
) -> Option<FrontPoint> {
    let opts = AssignOptions {
        objective: Objective::Weighted,
        satisficing: None,
        weights: AssignWeights {
            length,
            exposure,
            ..base.weights
        },
        ..base.clone()
    };
    let a = crate::assign::assign_capped(p, &opts, caps);
    if a.status != AssignStatus::Optimal {
        return None;
    }
    let chosen = a.chosen;
    let pick = |f: fn(&crate::assign::AssignOption) -> f64| -> f64 {
        chosen.iter().flatten().map(|&i| f(&p.options[i])).sum()
    };
    Some(FrontPoint {
        how,
        length_m: pick(|o| o.length_m),
        exposure: pick(|o| o.exposure),
        reward: terms(p, &base.weights, &chosen).acceptability,
        chosen,
    })
}

/// `a` dominates `b` in (length, exposure, −reward): no worse in all three, better in one
/// (beyond a relative 10⁻⁹).
pub fn dominates(a: &FrontPoint, b: &FrontPoint) -> bool {
    let tol = |x: f64, y: f64| 1e-9 * x.abs().max(y.abs()).max(1.0);
    let le = |x: f64, y: f64| x <= y + tol(x, y);
    let lt = |x: f64, y: f64| x < y - tol(x, y);
    le(a.length_m, b.length_m)
        && le(a.exposure, b.exposure)
        && le(-a.reward, -b.reward)
        && (lt(a.length_m, b.length_m) || lt(a.exposure, b.exposure) || lt(-a.reward, -b.reward))
}

fn non_dominated(mut found: Vec<FrontPoint>) -> Vec<FrontPoint> {
    found.sort_by(|a, b| a.length_m.total_cmp(&b.length_m));
    let mut kept: Vec<FrontPoint> = Vec::new();
    for (i, f) in found.iter().enumerate() {
        let dominated = found.iter().any(|g| dominates(g, f));
        let repeat = kept.iter().any(|k| k.chosen == f.chosen)
            || found[..i].iter().any(|g| {
                !dominates(g, f)
                    && !dominates(f, g)
                    && g.length_m == f.length_m
                    && g.exposure == f.exposure
                    && g.reward == f.reward
            });
        if !dominated && !repeat {
            kept.push(f.clone());
        }
    }
    kept
}

/// A front point as the timing stage flies it.
#[derive(Debug, Clone)]
pub struct TimedPoint {
    /// The assignment and its totals.
    pub point: FrontPoint,
    /// The flown plan in physical units (TOT* per team among them).
    pub metrics: PlanMetrics,
}

/// [`front`] over the scenario's candidate table, each point timed by the timing stage.
pub fn timed_front(s: &Scenario, candidates: &[Candidate], steps: usize) -> Vec<TimedPoint> {
    let p = AssignProblem::from_candidates(s, candidates);
    front(&p, &s.planner().assign, steps)
        .into_iter()
        .map(|point| {
            let targets: Vec<Option<TargetIx>> = point
                .chosen
                .iter()
                .map(|c| c.map(|i| p.options[i].target))
                .collect();
            let teams = coordinate(s, candidates, &targets, &point.chosen).0;
            TimedPoint {
                metrics: plan_metrics(s, &teams),
                point,
            }
        })
        .collect()
}

/// The measures aggregated over instances, in this order.
pub const MEASURES: [(&str, &str); 5] = [
    ("total length", "km"),
    ("worst length", "km"),
    ("total exposure", "s·km⁻⁴"),
    ("latest TOT*", "s"),
    ("arrival spread", "s"),
];

/// The value of measure `k` of [`MEASURES`] for a run (None when not timed).
pub fn measure(r: &Run, k: usize) -> Option<f64> {
    let m = &r.metrics;
    if !r.ok() || m.teams.is_empty() {
        return None;
    }
    match k {
        0 => Some(m.total_length_m / 1000.0),
        1 => Some(m.worst_length_m / 1000.0),
        2 => Some(m.total_exposure),
        3 => m.latest_tot_s,
        _ => Some(m.arrival_spread_s),
    }
}

/// A mean with its 95 % confidence interval (Student's t).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Interval {
    /// The mean.
    pub mean: f64,
    /// Half the width of the 95 % interval (0 for one sample).
    pub half_width: f64,
    /// Samples.
    pub n: usize,
}

impl Interval {
    /// The mean and 95 % interval of `v`.
    pub fn of(v: &[f64]) -> Self {
        let n = v.len();
        let mean = v.iter().sum::<f64>() / n.max(1) as f64;
        if n < 2 {
            return Self {
                mean,
                half_width: 0.0,
                n,
            };
        }
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        Self {
            mean,
            half_width: t_975(n - 1) * (var / n as f64).sqrt(),
            n,
        }
    }
}

/// The 97.5 % quantile of Student's t with `dof` degrees of freedom (tabulated to 30, then
/// the normal 1.96 with the first-order correction, within 0.2 % beyond).
fn t_975(dof: usize) -> f64 {
    const T: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    match dof {
        0 => f64::INFINITY,
        1..=30 => T[dof - 1],
        _ => 1.959964 * (1.0 + 2.5 / (4.0 * dof as f64)),
    }
}

/// One objective over many instances.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ObjectiveSummary {
    /// The objective (satisficing at its instance's top level, `satisficing q_max`).
    pub objective: String,
    /// Per measure of [`MEASURES`]: the mean and its 95 % interval over the instances.
    pub mean: Vec<Interval>,
    /// Per measure: the share of instances where this objective is best (ties count for
    /// every objective tied).
    pub best_share: Vec<f64>,
    /// Per measure: the mean paired difference against the weighted objective, with its
    /// 95 % interval.
    pub vs_weighted: Vec<Interval>,
}

/// Every objective over many instances: only instances where every objective was assigned
/// and timed count.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Aggregate {
    /// Instances that counted.
    pub instances: Vec<String>,
    /// Instances left out, with why.
    pub skipped: Vec<(String, String)>,
    /// One summary per objective.
    pub objectives: Vec<ObjectiveSummary>,
}

/// The runs of a comparison aggregated: the three objective functions and satisficing at
/// its last level (the instance's q_max with the default levels).
fn aggregated_runs(c: &Comparison) -> Vec<&Run> {
    let mut runs: Vec<&Run> = c
        .runs
        .iter()
        .filter(|r| matches!(r.kind, Kind::Plain(_)))
        .collect();
    runs.extend(
        c.runs
            .iter()
            .rfind(|r| matches!(r.kind, Kind::Satisficing(_))),
    );
    runs
}

/// An aggregated run's objective: satisficing under one name whatever its level.
fn aggregated_name(kind: Kind) -> String {
    match kind {
        Kind::Satisficing(_) => "satisficing q_max".to_owned(),
        k => k.label(),
    }
}

/// Aggregates the comparisons of many instances (name, comparison).
pub fn aggregate(items: &[(String, Comparison)]) -> Aggregate {
    let mut instances = Vec::new();
    let mut skipped = Vec::new();
    let mut table: Vec<Vec<Vec<f64>>> = Vec::new(); // instance → objective → measure
    let mut names: Vec<String> = Vec::new();
    for (name, c) in items {
        let runs = aggregated_runs(c);
        let values: Vec<Option<Vec<f64>>> = runs
            .iter()
            .map(|r| (0..MEASURES.len()).map(|k| measure(r, k)).collect())
            .collect();
        if let Some(bad) = runs.iter().zip(&values).find(|(_, v)| v.is_none()) {
            skipped.push((
                name.clone(),
                format!("{} not assigned and timed", bad.0.kind.label()),
            ));
            continue;
        }
        let kinds: Vec<String> = runs.iter().map(|r| aggregated_name(r.kind)).collect();
        if !names.is_empty() && kinds != names {
            skipped.push((
                name.clone(),
                format!("other objectives ({})", kinds.join(", ")),
            ));
            continue;
        }
        if names.is_empty() {
            names = kinds;
        }
        instances.push(name.clone());
        table.push(values.into_iter().flatten().collect());
    }
    let objectives = names
        .iter()
        .enumerate()
        .map(|(o, name)| {
            let column = |f: &dyn Fn(&[Vec<f64>]) -> f64| -> Vec<f64> {
                table.iter().map(|inst| f(inst)).collect()
            };
            let mean = (0..MEASURES.len())
                .map(|k| Interval::of(&column(&|inst| inst[o][k])))
                .collect();
            let vs_weighted = (0..MEASURES.len())
                .map(|k| Interval::of(&column(&|inst| inst[o][k] - inst[0][k])))
                .collect();
            let best_share = (0..MEASURES.len())
                .map(|k| {
                    let best = table
                        .iter()
                        .filter(|inst| {
                            let lo = inst.iter().map(|r| r[k]).fold(f64::INFINITY, f64::min);
                            inst[o][k] <= lo + 1e-9 * lo.abs().max(1.0)
                        })
                        .count();
                    best as f64 / table.len().max(1) as f64
                })
                .collect();
            ObjectiveSummary {
                objective: name.clone(),
                mean,
                best_share,
                vs_weighted,
            }
        })
        .collect();
    Aggregate {
        instances,
        skipped,
        objectives,
    }
}
