//! The refinement stage: every candidate, as the generators made it (and made flyable), is the
//! seed of a sequence of convex programs ([`path`]) that lowers the paper's cost. A refined
//! path replaces its seed only when it costs less on the seeds' scale and passes the exact
//! gate; near-duplicates after refinement are merged as the field generator merges them.
//!
//! The cost a candidate is refined for is the one the assignment sees, λ·L̂ + (1 − λ)·Ê with
//! L̂ and Ê normalised over its (vehicle, target, generator) set, with the normalisation of the
//! seeds held fixed: min–max spans of the seeds' lengths and spatial exposures (a span of
//! zero, a set of one, falls back to the candidate's own value). Entry point:
//! [`refine_candidates`].

mod path;

pub use path::{Flight, Limits, Outcome, Problem, Stop, refine_path};

use crate::candidates::{Candidate, near_duplicate, normalise_costs};
use crate::convex::Corridor;
use crate::cost::{ExposureRule, spatial_exposure};
use crate::flyable::{departure_from, departure_of};
use crate::gate::{Hazards, check_route, turn_ok};
use crate::geom::{Circle, KeepOut, Point, Polyline, flyable_radius_leaving, same_homotopy};
use crate::parallel::on_all_cores;
use crate::scenario::{RefineOptions, Scenario, Target, Vehicle};
use serde::Serialize;

/// A candidate's seed and what refinement made of it.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct Refinement {
    /// The seed's path, m.
    pub seed_path_m: Polyline,
    /// The seed's length, m.
    pub seed_length_m: f64,
    /// The seed's time-integrated exposure at the nominal speed, s·km⁻⁴.
    pub seed_exposure: f64,
    /// The seed's cost on the seeds' scale, λ·L̂ + (1 − λ)·Ê.
    pub seed_cost: f64,
    /// The refined path's cost on the same scale (≤ `seed_cost`).
    pub cost: f64,
    /// Convex programs solved.
    pub programs: usize,
    /// Steps accepted.
    pub accepted: usize,
    /// Why it stopped: `converged`, `trust_region`, `iteration_limit`, `solver_failed`, or
    /// `gate` (the refined path failed the exact gate and the seed was kept).
    pub stop: String,
    /// The seed was kept (no cheaper path passed the checks).
    pub seed_kept: bool,
}

/// The stop of a refined path that failed the exact gate (its seed kept).
const GATE: &str = "gate";

/// What the stage did, for its notes.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Summary {
    /// Candidates refined (a cheaper path replaced the seed).
    pub refined: usize,
    /// Candidates whose seed was kept.
    pub seeds_kept: usize,
    /// Candidates dropped as near-duplicates of another of their set (seeds before
    /// refinement, refined paths after).
    pub merged: usize,
    /// Seeds left out before refinement: a cheaper seed of their set lies in the same
    /// homotopy class (`[planner.refine] one_per_class`).
    pub same_class: usize,
    /// Convex programs solved in all.
    pub programs: usize,
    /// Candidates whose refinement stopped on the first-order criterion.
    pub converged: usize,
}

/// The cost weights of one set of seeds: per m of length and per unit of spatial exposure,
/// with the set's least values (so the cost on the seeds' scale is w·(x − least)).
#[derive(Debug, Clone, Copy)]
struct Scale {
    per_m: f64,
    per_exposure: f64,
    least_m: f64,
    least_exposure: f64,
}

impl Scale {
    fn of(set: &[Candidate], own: &Candidate, lambda: f64) -> Self {
        let span = |f: &dyn Fn(&Candidate) -> f64| {
            let (lo, hi) = set
                .iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                    (l.min(v), h.max(v))
                });
            (lo, hi - lo)
        };
        let (least_m, span_m) = span(&|c| c.length_m);
        let (least_exposure, span_e) = span(&|c| c.spatial_exposure);
        let per = |weight: f64, span: f64, own: f64| {
            let s = if span > 1e-9 * own.abs() { span } else { own };
            if weight == 0.0 || s <= 0.0 {
                0.0
            } else {
                weight / s
            }
        };
        Self {
            per_m: per(lambda, span_m, own.length_m),
            per_exposure: per(1.0 - lambda, span_e, own.spatial_exposure),
            least_m,
            least_exposure,
        }
    }

    fn cost(&self, length_m: f64, spatial_exposure: f64) -> f64 {
        self.per_m * (length_m - self.least_m)
            + self.per_exposure * (spatial_exposure - self.least_exposure)
    }
}

/// Refines every candidate of `candidates` (in place) with `opts`, in parallel on all cores
/// (the result does not depend on the threads), merges near-duplicates within each set and
/// normalises the costs again. Each candidate's [`Candidate::refinement`] says what happened.
pub fn refine_candidates(
    scenario: &Scenario,
    candidates: &mut Vec<Candidate>,
    opts: &RefineOptions,
) -> Summary {
    let lambda = scenario.planner().lambda;
    let keep_out = scenario.known_keep_out();
    let corridor = Corridor::in_area(&keep_out, Vec::new(), scenario.area());
    let radars = scenario.known_radars();
    let hazards = Hazards::known(scenario);
    let limits = Limits::from(opts);
    // Seeds that are near-duplicates would be refined to the same path: merged first.
    let tol_m = 2.0 * scenario.planner().grid_cell_m;
    let merged_seeds = merge_duplicates(candidates, tol_m);
    let table: &[Candidate] = candidates;
    let mut jobs: Vec<(usize, Scale)> = Vec::with_capacity(table.len());
    for range in sets(table) {
        let set = &table[range.clone()];
        jobs.extend(range.map(|k| (k, Scale::of(set, &table[k], lambda))));
    }
    let left_out = if opts.one_per_class {
        dearer_in_class(table, &jobs, &keep_out)
    } else {
        vec![false; table.len()]
    };
    jobs.retain(|&(k, _)| !left_out[k]);
    let refined = on_all_cores(&jobs, |&(k, scale)| {
        let c = &table[k];
        let v = scenario.vehicles().iter().find(|v| v.id == c.vehicle)?;
        let t = scenario.targets().iter().find(|t| t.id == c.target)?;
        let entry = t.detection_circle();
        let problem = Problem {
            corridor: &corridor,
            radars: &radars,
            per_m: scale.per_m,
            per_exposure: scale.per_exposure,
            smoothness: opts.smoothness,
        };
        let flight = Flight::new(
            &c.path,
            v.heading(),
            departure_of(v, &c.path),
            entry,
            v.min_turn_radius_m,
        );
        let outcome = refine_path(&c.path, &problem, &flight, &limits);
        let passes = |p: &Polyline| {
            check_route(&hazards, p).is_empty()
                && turn_ok(
                    flyable_radius_leaving(&p.split_at_entry(&entry).0, v.heading()),
                    v.min_turn_radius_m,
                )
        };
        let changed = outcome.path != c.path;
        let gate_ok = !changed || passes(&outcome.path);
        let path = if gate_ok {
            outcome.path
        } else {
            c.path.clone()
        };
        let mut out = Candidate::new(v, t, c.source, path, &radars);
        out.refinement = Some(Refinement {
            seed_path_m: c.path.clone(),
            seed_length_m: c.length_m,
            seed_exposure: c.exposure,
            seed_cost: scale.cost(c.length_m, c.spatial_exposure),
            cost: scale.cost(out.length_m, out.spatial_exposure),
            programs: outcome.programs,
            accepted: outcome.accepted,
            stop: if gate_ok { outcome.stop.as_str() } else { GATE }.to_string(),
            seed_kept: !changed || !gate_ok,
        });
        Some(out)
    });
    let mut summary = Summary::default();
    for (&(k, _), new) in jobs.iter().zip(refined) {
        if let Some(new) = new {
            candidates[k] = new;
        }
    }
    let mut dropped = left_out.iter();
    candidates.retain(|_| dropped.next() != Some(&true));
    summary.same_class = left_out.iter().filter(|&&l| l).count();
    for c in candidates.iter() {
        if let Some(r) = &c.refinement {
            summary.programs += r.programs;
            summary.converged += usize::from(r.stop == Stop::Converged.as_str());
            if r.seed_kept {
                summary.seeds_kept += 1;
            } else {
                summary.refined += 1;
            }
        }
    }
    summary.merged = merged_seeds + merge_duplicates(candidates, tol_m);
    for set in candidates.chunk_by_mut(|a, b| a.vehicle == b.vehicle && a.target == b.target) {
        normalise_costs(set, lambda);
    }
    summary
}

impl From<&RefineOptions> for Limits {
    fn from(opts: &RefineOptions) -> Self {
        Self {
            segments: opts.segments as usize,
            max_iterations: opts.max_iterations as usize,
            tolerance: opts.tolerance,
        }
    }
}

/// A path replanned in flight, refined before it is flown: vehicle `v`, now heading
/// `heading_rad` with its departure turn at the start of `path`, bound for `target`, in
/// `world` (every detected pop-up known), kept out of `avoid` (the pop-up's danger disc, which
/// the replanners go round) as well. The cost is λ·L/L₀ + (1 − λ)·E/E₀ with the seed's own
/// length L₀ and spatial exposure E₀ (a set of one). The outcome's path is `path` itself when
/// nothing cheaper was admitted; the caller gates it as it gates the seed.
pub fn refine_replanned(
    world: &Scenario,
    v: &Vehicle,
    target: &Target,
    path: &Polyline,
    heading_rad: f64,
    avoid: Circle,
    opts: &RefineOptions,
) -> Outcome {
    let keep_out = world.known_keep_out();
    let corridor = Corridor::in_area(&keep_out, vec![avoid], world.area());
    let radars = world.known_radars();
    let lambda = world.planner().lambda;
    let length_m = path.length();
    let exposure = spatial_exposure(path, &radars, ExposureRule::Exact);
    let per = |weight: f64, own: f64| if own > 0.0 { weight / own } else { 0.0 };
    let problem = Problem {
        corridor: &corridor,
        radars: &radars,
        per_m: per(lambda, length_m),
        per_exposure: per(1.0 - lambda, exposure),
        smoothness: opts.smoothness,
    };
    let entry = target.detection_circle();
    let flight = Flight::new(
        path,
        Some(Point::from_angle(heading_rad)),
        departure_from(path, heading_rad, v.min_turn_radius_m),
        entry,
        v.min_turn_radius_m,
    );
    refine_path(path, &problem, &flight, &Limits::from(opts))
}

/// For each candidate of `table`: whether a cheaper seed of its set (on the set's scale,
/// `jobs` giving each candidate's; the earlier one on a tie) passes every shape of `keep_out`
/// on the same side. The shortest path of a homotopy class is unique, and with the exposure
/// the refined seeds of one class mostly meet as near-duplicates; the cheapest seed's refined
/// path costs no more than it, so no more than any seed it stands for. Not always the best
/// of its class: the programs find local optima (docs/algorithms.md measures what is given up).
fn dearer_in_class(table: &[Candidate], jobs: &[(usize, Scale)], keep_out: &KeepOut) -> Vec<bool> {
    let mut left_out = vec![false; table.len()];
    for range in sets(table) {
        let cost = |k: usize| {
            let scale = jobs[k].1;
            scale.cost(table[k].length_m, table[k].spatial_exposure)
        };
        let mut order: Vec<usize> = range.collect();
        order.sort_by(|&a, &b| cost(a).total_cmp(&cost(b)).then(a.cmp(&b)));
        let mut kept: Vec<usize> = Vec::new();
        for k in order {
            if kept
                .iter()
                .any(|&r| same_homotopy(&table[r].path, &table[k].path, keep_out))
            {
                left_out[k] = true;
            } else {
                kept.push(k);
            }
        }
    }
    left_out
}

/// The index ranges of the candidate sets: one generator's candidates of one (vehicle,
/// target) pair, which stand together in the table.
fn sets(candidates: &[Candidate]) -> impl Iterator<Item = std::ops::Range<usize>> + '_ {
    let mut start = 0;
    candidates
        .chunk_by(|a, b| {
            a.vehicle == b.vehicle
                && a.target == b.target
                && a.source.is_field() == b.source.is_field()
        })
        .map(move |chunk| {
            let r = start..start + chunk.len();
            start = r.end;
            r
        })
}

/// Drops every candidate that is a near-duplicate (within `tol_m`) of an earlier one of its
/// set; how many were dropped.
fn merge_duplicates(candidates: &mut Vec<Candidate>, tol_m: f64) -> usize {
    let before = candidates.len();
    let ranges: Vec<_> = sets(candidates).collect();
    let mut all = std::mem::take(candidates).into_iter();
    for range in ranges {
        let first = candidates.len();
        for c in all.by_ref().take(range.len()) {
            if !candidates[first..]
                .iter()
                .any(|k| near_duplicate(&k.path, &c.path, tol_m))
            {
                candidates.push(c);
            }
        }
    }
    before - candidates.len()
}
