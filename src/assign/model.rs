//! The assignment MILP over a candidate table (any generator), after Beard & McLain's four
//! objectives (docs/algorithms.md §4).
//!
//! Variables: x_o ∈ {0,1} (vehicle flies option o), y_m ∈ {0,1} (target m attacked), slot
//! variables z_{m,r} ∈ [0,1] with diminishing rewards 1/r, time-over-target breakpoints
//! W_{m,k} ∈ {0,1} and, for bottleneck objectives, B.

use super::milp::{Milp, Sense};
use super::threshold::Bottleneck;
use crate::scenario::{AssignOptions, Objective, TargetIx, VehicleIx};
use serde::{Deserialize, Serialize};

/// One option: a candidate path of a vehicle to a target, with what the model needs of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AssignOption {
    /// The vehicle.
    pub vehicle: VehicleIx,
    /// The target.
    pub target: TargetIx,
    /// Path length, m.
    pub length_m: f64,
    /// Exposure at nominal speed, s·km⁻⁴.
    pub exposure: f64,
    /// Arrival window at the detection circle from the common epoch, s: [earliest, latest]
    /// (latest +∞ when paths may be stretched; `null` in JSON, which has no infinity).
    #[serde(with = "open_ended")]
    pub window_s: [f64; 2],
}

/// A window `[a, b]` in JSON with an infinite end as `null`.
mod open_ended {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(w: &[f64; 2], s: S) -> Result<S::Ok, S::Error> {
        w.map(|v| v.is_finite().then_some(v)).serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 2], D::Error> {
        let [a, b] = <[Option<f64>; 2]>::deserialize(d)?;
        Ok([a.unwrap_or(f64::NEG_INFINITY), b.unwrap_or(f64::INFINITY)])
    }
}

/// A target as the model needs it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AssignTarget {
    /// Priority (≥ 0).
    pub priority: f64,
    /// Smallest team.
    pub team_min: u32,
    /// Largest team.
    pub team_max: u32,
    /// Member sets the team may not contain together (each: Σ of their options at this
    /// target ≤ its size − 1). The plan adds one for a team at its `team_min` whose entry
    /// points timing could not spread (see `plan::cap_crowded_teams`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub excluded: Vec<Vec<VehicleIx>>,
}

/// The assignment problem in plain data (tests and other tools build it directly).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AssignProblem {
    /// Number of vehicles.
    pub vehicles: usize,
    /// The targets.
    pub targets: Vec<AssignTarget>,
    /// Every option.
    pub options: Vec<AssignOption>,
}

/// Reference scales of the normalised objective terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// Longest option, m.
    pub length: f64,
    /// Largest option exposure.
    pub exposure: f64,
    /// Latest earliest-arrival, s.
    pub arrival: f64,
    /// Sum of target priorities.
    pub priority: f64,
}

impl AssignProblem {
    /// The scales: maxima over the options (1 where the maximum is 0).
    pub fn scales(&self) -> Scales {
        let max = |f: &dyn Fn(&AssignOption) -> f64| {
            let m = self.options.iter().map(f).fold(0.0, f64::max);
            if m > 0.0 { m } else { 1.0 }
        };
        let p: f64 = self.targets.iter().map(|t| t.priority).sum();
        Scales {
            length: max(&|o| o.length_m),
            exposure: max(&|o| o.exposure),
            arrival: max(&|o| o.window_s[0]),
            priority: if p > 0.0 { p } else { 1.0 },
        }
    }
}

/// The MILP and where each variable of interest sits in it.
#[derive(Debug, Clone)]
pub struct AssignModel {
    /// The program.
    pub milp: Milp,
    /// Variable of each option (same order as the problem's options).
    pub x: Vec<usize>,
    /// Variable y of each target.
    pub y: Vec<usize>,
    /// Per target (when timing is on): the breakpoint variables W_k ("TOT ≥ θ_k") and θ_k, s;
    /// the first W_k at 1 is a time over target every member's window holds (the dominated
    /// breakpoints are left out, see `breakpoints`).
    pub tot: Vec<Vec<(usize, f64)>>,
    /// The bottleneck variable and rows, for the min-max objectives.
    pub bottleneck: Option<Bottleneck>,
}

/// Builds the MILP of `p` under `opts`.
pub fn build(p: &AssignProblem, opts: &AssignOptions) -> AssignModel {
    let (sc, w) = (p.scales(), &opts.weights);
    let bottleneck = !matches!(opts.objective, Objective::Weighted);
    let mut m = Milp::default();
    let x: Vec<usize> = p
        .options
        .iter()
        .enumerate()
        .map(|(i, o)| {
            let length = if bottleneck {
                0.0
            } else {
                w.length * o.length_m / sc.length
            };
            m.var(
                format!("x{i}_v{}_t{}", o.vehicle, o.target),
                length + w.exposure * o.exposure / sc.exposure,
                0.0,
                1.0,
                true,
            )
        })
        .collect();
    let y: Vec<usize> = p
        .targets
        .iter()
        .enumerate()
        .map(|(j, t)| {
            let reachable = p.options.iter().any(|o| o.target == TargetIx(j));
            let lower = if opts.attack_all { 1.0 } else { 0.0 };
            m.var(
                format!("y{j}"),
                -w.targets * t.priority / sc.priority,
                lower,
                if reachable { 1.0 } else { 0.0 },
                true,
            )
        })
        .collect();
    for v in 0..p.vehicles {
        let row: Vec<(usize, f64)> = options_of(p, |o| o.vehicle == VehicleIx(v))
            .map(|i| (x[i], 1.0))
            .collect();
        if !row.is_empty() {
            m.row(format!("one_v{v}"), row, Sense::Le, 1.0);
        }
    }
    let mut tot = Vec::new();
    for (j, target) in p.targets.iter().enumerate() {
        team_rows(&mut m, p, &x, y[j], j, target, w.vehicles);
        tot.push(if opts.timing {
            timing_rows(&mut m, p, &x, y[j], j)
        } else {
            Vec::new()
        });
    }
    let bottleneck = bottleneck.then(|| bottleneck_rows(&mut m, p, &x, opts, &sc));
    if let Some(q) = opts.satisficing {
        satisficing_row(&mut m, q, &x, &y);
    }
    AssignModel {
        milp: m,
        x,
        y,
        tot,
        bottleneck,
    }
}

fn options_of<'a>(
    p: &'a AssignProblem,
    f: impl Fn(&AssignOption) -> bool + 'a,
) -> impl Iterator<Item = usize> + 'a {
    p.options
        .iter()
        .enumerate()
        .filter(move |(_, o)| f(o))
        .map(|(i, _)| i)
}

/// team_min·y ≤ n ≤ team_max·y and the diminishing-reward slots Σ_r z_r = n.
fn team_rows(
    m: &mut Milp,
    p: &AssignProblem,
    x: &[usize],
    y: usize,
    j: usize,
    target: &AssignTarget,
    w_vehicles: f64,
) {
    let members: Vec<usize> = options_of(p, |o| o.target == TargetIx(j)).collect();
    let mut distinct: Vec<VehicleIx> = members.iter().map(|&i| p.options[i].vehicle).collect();
    distinct.sort_unstable();
    distinct.dedup();
    let n: Vec<(usize, f64)> = members.iter().map(|&i| (x[i], 1.0)).collect();
    let team_max = target.team_max.min(distinct.len() as u32);
    let mut up = n.clone();
    up.push((y, -f64::from(target.team_max)));
    m.row(format!("teammax_t{j}"), up, Sense::Le, 0.0);
    let mut low: Vec<(usize, f64)> = n.iter().map(|&(v, a)| (v, -a)).collect();
    low.push((y, f64::from(target.team_min)));
    m.row(format!("teammin_t{j}"), low, Sense::Le, 0.0);
    let mut slots: Vec<(usize, f64)> = n.iter().map(|&(v, a)| (v, -a)).collect();
    for r in 1..=team_max {
        let z = m.var(
            format!("z_t{j}_{r}"),
            -w_vehicles / f64::from(r),
            0.0,
            1.0,
            false,
        );
        slots.push((z, 1.0));
    }
    m.row(format!("slots_t{j}"), slots, Sense::Eq, 0.0);
    for (k, set) in target.excluded.iter().enumerate() {
        let row: Vec<(usize, f64)> = members
            .iter()
            .filter(|&&i| set.contains(&p.options[i].vehicle))
            .map(|&i| (x[i], 1.0))
            .collect();
        if !row.is_empty() {
            let rhs = set.len().saturating_sub(1) as f64;
            m.row(format!("excluded_t{j}_{k}"), row, Sense::Le, rhs);
        }
    }
}

/// Timing compatibility without big-M: the team's time over target is one of the members'
/// earliest arrivals. A set of windows has a common point iff the latest earliest-arrival lies
/// in all of them, so the model picks a breakpoint θ_k and allows option o only when θ_k is in
/// its window. The choice is written with monotone binaries W_k ("TOT ≥ θ_k", W_{k−1} ≤ W_k,
/// W_last = y): the breakpoints inside a window are a contiguous range lo..=hi, so the row is
/// x_o ≤ W_hi − W_{lo−1}, two nonzeros however many breakpoints there are. Exact, and far
/// tighter than t ≥ a·x, t ≤ b + M(1 − x), under which a two-target instance ran 16 000 nodes
/// without an incumbent. Only the breakpoints `breakpoints` keeps are written. Returns the
/// (W_k, θ_k) pairs.
fn timing_rows(
    m: &mut Milp,
    p: &AssignProblem,
    x: &[usize],
    y: usize,
    j: usize,
) -> Vec<(usize, f64)> {
    let members: Vec<usize> = options_of(p, |o| o.target == TargetIx(j)).collect();
    let thetas = breakpoints(members.iter().map(|&i| p.options[i].window_s));
    let w: Vec<usize> = (0..thetas.len())
        .map(|k| m.var(format!("tot_t{j}_{k}"), 0.0, 0.0, 1.0, true))
        .collect();
    for k in 1..w.len() {
        m.row(
            format!("tot_t{j}_mono{k}"),
            vec![(w[k - 1], 1.0), (w[k], -1.0)],
            Sense::Le,
            0.0,
        );
    }
    if let Some(&last) = w.last() {
        m.row(
            format!("tot_t{j}"),
            vec![(last, 1.0), (y, -1.0)],
            Sense::Eq,
            0.0,
        );
    }
    for &i in &members {
        let [a, b] = p.options[i].window_s;
        let lo = thetas.partition_point(|&th| th < a);
        let hi = thetas.partition_point(|&th| th <= b); // one past the last θ ≤ b
        let mut row = vec![(x[i], 1.0)];
        if hi > lo {
            row.push((w[hi - 1], -1.0));
            if lo > 0 {
                row.push((w[lo - 1], 1.0));
            }
        }
        m.row(format!("window_x{i}"), row, Sense::Le, 0.0);
    }
    w.into_iter().zip(thetas).collect()
}

/// The breakpoints a team's time over target needs, of the members' `windows`: the distinct
/// earliest arrivals θ_0 < θ_1 < …, less every θ_k at which no window closes before θ_{k+1}.
/// Such a θ_k is dominated: a window that holds θ_k (a ≤ θ_k ≤ b) has b ≥ θ_{k+1}, so it holds
/// θ_{k+1} too, and a team with a common point at θ_k has one at θ_{k+1}; by induction at a
/// breakpoint kept (the last always is). Exact, and with open-ended windows (stretching on)
/// one breakpoint is left of hundreds.
fn breakpoints(windows: impl Iterator<Item = [f64; 2]> + Clone) -> Vec<f64> {
    let mut thetas: Vec<f64> = windows.clone().map(|w| w[0]).collect();
    thetas.sort_by(f64::total_cmp);
    thetas.dedup();
    let mut closes: Vec<f64> = windows.map(|w| w[1]).collect();
    closes.sort_by(f64::total_cmp);
    let kept: Vec<f64> = thetas
        .iter()
        .enumerate()
        .filter(|&(k, &theta)| {
            let Some(&next) = thetas.get(k + 1) else {
                return true;
            };
            // Some window's end b in [θ_k, θ_{k+1}).
            let first = closes.partition_point(|&b| b < theta);
            closes.get(first).is_some_and(|&b| b < next)
        })
        .map(|(_, &theta)| theta)
        .collect();
    kept
}

/// B ≥ (normalised length or earliest arrival)·x for every option; B costs w_length.
fn bottleneck_rows(
    m: &mut Milp,
    p: &AssignProblem,
    x: &[usize],
    opts: &AssignOptions,
    sc: &super::model::Scales,
) -> Bottleneck {
    let b = m.var(
        "bottleneck".into(),
        opts.weights.length,
        0.0,
        f64::INFINITY,
        false,
    );
    let mut options = Vec::new();
    for (i, o) in p.options.iter().enumerate() {
        let value = match opts.objective {
            Objective::MinmaxArrival => o.window_s[0] / sc.arrival,
            _ => o.length_m / sc.length,
        };
        m.row(
            format!("bottleneck_x{i}"),
            vec![(x[i], value), (b, -1.0)],
            Sense::Le,
            0.0,
        );
        options.push((x[i], value));
    }
    Bottleneck { var: b, options }
}

/// Satisficing (Beard & McLain): acceptability ≥ q·rejectability, with acceptability the
/// reward terms (−cost of y and z) and rejectability the cost terms (cost of x).
fn satisficing_row(m: &mut Milp, q: f64, x: &[usize], y: &[usize]) {
    let mut row: Vec<(usize, f64)> = x.iter().map(|&v| (v, q * m.cost[v])).collect();
    row.extend(reward_terms(m, x, y));
    m.row("satisficing".into(), row, Sense::Le, 0.0);
}

/// The reward variables (y and the team slots z) with their costs: Σ cost·v = −acceptability.
fn reward_terms(m: &Milp, x: &[usize], y: &[usize]) -> Vec<(usize, f64)> {
    (0..m.len())
        .filter(|v| !x.contains(v) && (y.contains(v) || m.names[*v].starts_with("z_")))
        .map(|v| (v, m.cost[v]))
        .collect()
}

/// Acceptability ≥ `floor`: Σ cost·v ≤ −`floor` over the reward variables.
pub(super) fn reward_floor_row(model: &mut AssignModel, floor: f64) {
    let row = reward_terms(&model.milp, &model.x, &model.y);
    model
        .milp
        .row("reward_floor".into(), row, Sense::Le, -floor);
}
