//! Candidate paths from the field for every (vehicle, target) pair (paper §III.B): the steady
//! streamline, the same with repulsion, one per unsteady snapshot, and the surviving
//! streamlines of the sink-at-start field.

use super::sink::{SinkRoute, SinkSolver, TargetField};
use super::{
    Field, FieldKind, Grid, Repulsor, SolveStats, SteadySolver, TraceEnd, TraceParams, Tracer,
    goal_grid, sink_starts, snapshot_fields, steady_field_with,
};
use crate::candidates::{Candidate, Source, near_duplicate, normalise_costs};
use crate::cost::Radar;
use crate::geom::{KeepOut, Point, Polyline};
use crate::parallel::{core_to_spare, cores, join, on_all_cores};
use crate::progress::{Meter, Task};
use crate::scenario::{Scenario, Target, TargetId, Vehicle, VehicleId};
use crate::solve_log;
use std::time::Instant;

/// Whether a pair got any candidate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum PairStatus {
    /// At least one candidate reaches the target.
    Ok,
    /// No streamline reaches the target (e.g. it is walled in by critical areas).
    NoPath,
}

/// The candidates of one (vehicle, target) pair and what happened to the rest.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct PairResult {
    /// The vehicle.
    pub vehicle: VehicleId,
    /// The target.
    pub target: TargetId,
    /// Distinct candidates, costed and normalised within the pair.
    pub candidates: Vec<Candidate>,
    /// `NoPath` when `candidates` is empty.
    pub status: PairStatus,
    /// Sink-field directions that reached the target (before removing duplicates).
    pub sink_reached: usize,
    /// Sink-field directions that stopped at a local maximum or were blocked (Fig. 8).
    pub sink_stopped: usize,
    /// Streamlines dropped as near-duplicates of an earlier candidate.
    pub duplicates: usize,
}

/// Time of each part, ms (summed over threads for the per-pair parts).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FieldTimings {
    /// Steady solves (one per target).
    pub steady_ms: f64,
    /// Unsteady snapshots (one run per target).
    pub snapshots_ms: f64,
    /// Sink-at-start solves (see `sink_solves`).
    pub sink_solve_ms: f64,
    /// Streamline tracing, simplification and costing.
    pub trace_ms: f64,
    /// Solves run for the sink-at-start fields, and their CG iterations in all: on the
    /// warm-start route one per pair; on the Green route one per target goal and one per
    /// vehicle start (from 0), and one check per pair (from the superposition).
    pub sink_solves: usize,
    /// See `sink_solves`.
    pub sink_iterations: usize,
    /// How the sink fields were solved.
    pub sink_route: SinkRoute,
}

/// The solve-log subject of every sink-at-start solve (and the Green's functions they use).
const SINK_SUBJECT: &str = "sink fields";

/// Every pair's result, in scenario order (targets outer, vehicles inner).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct FieldCandidates {
    /// One entry per (vehicle, target).
    pub pairs: Vec<PairResult>,
    /// Where the time went (not archived: no report draws it, and a plan's archive keeps
    /// wall times only under `wall_ms` keys).
    #[serde(skip)]
    pub timings: FieldTimings,
    /// CG iterations of each target's steady solve.
    pub steady_iterations: Vec<usize>,
    /// Each target's steady solve: iterations, rounds, residuals, convergence factor.
    pub steady_stats: Vec<SolveStats>,
    /// Each target's steady field (scenario order), for figures and exports.
    #[serde(serialize_with = "first_only")]
    pub steady: Vec<Field>,
    /// Each target's snapshot steps as run: `snapshot_steps` with those below the target's
    /// Eq. 8 bound raised to it.
    pub snapshot_steps: Vec<Vec<u32>>,
    /// What the reader should know about how the fields were made (raised snapshot steps).
    pub notes: Vec<String>,
}

/// The first of `fields` only: a plan's archive keeps the field its figure draws.
fn first_only<S: serde::Serializer>(fields: &[Field], s: S) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&fields[..fields.len().min(1)], s)
}

/// Generates the field candidates of every (vehicle, target) pair.
pub fn generate(scenario: &Scenario) -> FieldCandidates {
    let ctx = Context::new(scenario);
    let (targets, vehicles) = (scenario.targets(), scenario.vehicles());
    let meter = Meter::start(
        Task::FieldSolves,
        (targets.len() * (1 + vehicles.len())) as u64,
    );
    let grids: Vec<Grid> = targets.iter().map(|t| goal_grid(scenario, t)).collect();
    let (snapshot_steps, notes) = snapshot_plan(scenario, &grids);
    let sinks = SinkJobs::new(vehicles);
    let mut timings = FieldTimings::default();
    // The unsteady snapshots do not depend on the steady solves: they run beside them, and
    // the sink fields (which need only the steady fields) run beside the snapshots.
    // The solve records of the sink fields, made on every thread, come back to this one.
    let log = solve_log::Scope::current();
    let (snaps, mut sink_results) = std::thread::scope(|scope| {
        let snapshots = scope.spawn(|| {
            let t = Instant::now();
            let snaps: Vec<Vec<Field>> = grids
                .iter()
                .zip(&snapshot_steps)
                .map(|(g, steps)| snapshot_fields(g, ctx.opts(), steps))
                .collect();
            let elapsed = ms(t.elapsed());
            (
                snaps,
                elapsed,
                sinks.drain_logged(&ctx, &meter, log.clone()),
            )
        });
        let t = Instant::now();
        // Without snapshots the other core has nothing to do until the steady fields are
        // ready: their solves may take it.
        let core_idle = snapshot_steps.iter().all(Vec::is_empty) && core_to_spare();
        // One hierarchy per target: its steady field and every vehicle's sink field.
        let solved: Vec<TargetSolve> = grids
            .iter()
            .zip(targets)
            .map(|(grid, target)| {
                let solver =
                    SteadySolver::new(grid, ctx.opts().gamma(grid.cell_m)).with_helper(core_idle);
                let (steady, stats) = solve_log::about(&target.id.0, || {
                    steady_field_with(&solver, grid, None, ctx.opts())
                })
                .expect("the solver of the grid itself");
                meter.add(1);
                TargetSolve {
                    // The sink fields run on every core at once: no helper for them.
                    solver: solver.with_helper(false),
                    steady,
                    stats,
                }
            })
            .collect();
        timings.steady_ms = ms(t.elapsed());
        let t = Instant::now();
        let route = SinkRoute::for_pairs(targets.len(), vehicles.len());
        let goals: Vec<Point> = targets.iter().map(|t| t.position_m).collect();
        let grid_refs: Vec<&Grid> = grids.iter().collect();
        let sink_solver = solve_log::about(SINK_SUBJECT, || {
            SinkSolver::new(route, &grid_refs, &goals, ctx.opts())
        });
        timings.sink_route = route;
        timings.sink_solve_ms = ms(t.elapsed());
        timings.sink_solves = sink_solver.cost.solves;
        timings.sink_iterations = sink_solver.cost.iterations;
        let _ = sinks.state.set((solved, sink_solver));
        // Every core takes sink fields; the snapshot thread joins in when it is done.
        let busy = if snapshots.is_finished() { 1 } else { 2 };
        let helpers: Vec<_> = (0..cores().saturating_sub(busy))
            .map(|_| scope.spawn(|| sinks.drain_logged(&ctx, &meter, log.clone())))
            .collect();
        let mut done = sinks.drain_logged(&ctx, &meter, log.clone());
        for (theirs, calls) in helpers.into_iter().map(join) {
            done.0.extend(theirs);
            solve_log::absorb(calls);
        }
        let (snaps, snapshots_ms, (theirs, calls)) = join(snapshots);
        timings.snapshots_ms = snapshots_ms;
        done.0.extend(theirs);
        solve_log::absorb(calls);
        solve_log::absorb(done.1);
        (snaps, done.0)
    });
    let (solved, _) = sinks
        .state
        .into_inner()
        .expect("set once the steady solves return");
    sink_results.sort_by_key(|(k, _, _)| *k);
    let mut per_target: Vec<Vec<SinkOutcome>> = targets.iter().map(|_| Vec::new()).collect();
    for (_, outcomes, t) in sink_results {
        timings.sink_solve_ms += t.sink_solve_ms;
        timings.sink_solves += t.sink_solves;
        timings.sink_iterations += t.sink_iterations;
        timings.trace_ms += t.trace_ms;
        for (mine, outcome) in per_target.iter_mut().zip(outcomes) {
            mine.push(outcome);
        }
    }
    let mut out = FieldCandidates {
        pairs: Vec::new(),
        timings,
        steady_iterations: solved.iter().map(|s| s.stats.iterations).collect(),
        steady_stats: solved.iter().map(|s| s.stats).collect(),
        steady: Vec::new(),
        snapshot_steps,
        notes,
    };
    for ((target, solve), (snaps, sinks)) in
        targets.iter().zip(solved).zip(snaps.iter().zip(per_target))
    {
        // One tracer (one gradient) per field, shared by every vehicle; the repulsion gain in
        // the trace parameters decides whether the repulsors act.
        let steady_tracer = ctx.tracer(&solve.steady);
        let snap_tracers: Vec<(u32, Tracer)> = snaps
            .iter()
            .filter_map(|f| match f.kind {
                FieldKind::Snapshot { step, .. } => Some((step, ctx.tracer(f))),
                _ => None,
            })
            .collect();
        let fields = TargetFields {
            steady_tracer: &steady_tracer,
            snaps: &snap_tracers,
        };
        let jobs: Vec<(&Vehicle, SinkOutcome)> = vehicles.iter().zip(sinks).collect();
        let results = on_all_cores(&jobs, |(v, sink)| {
            let t0 = Instant::now();
            (ctx.pair(v, target, &fields, sink), ms(t0.elapsed()))
        });
        for (pair, trace_ms) in results {
            out.pairs.push(pair);
            out.timings.trace_ms += trace_ms;
        }
        out.steady.push(solve.steady);
    }
    out
}

/// Each target's snapshot steps (paper Eq. 8: raised to the fewest steps that reach every
/// start, within the explicit-update limit), and the notes saying which were raised.
fn snapshot_plan(scenario: &Scenario, grids: &[Grid]) -> (Vec<Vec<u32>>, Vec<String>) {
    let steps = &scenario.planner().field.snapshot_steps;
    let starts: Vec<Point> = scenario.vehicles().iter().map(|v| v.start_m).collect();
    let mut notes = Vec::new();
    let per_target = scenario
        .targets()
        .iter()
        .zip(grids)
        .map(|(target, grid)| {
            if steps.is_empty() {
                return Vec::new();
            }
            let cells = grid.len() as f64 * scenario.targets().len() as f64;
            let max_step = (scenario.file().limits.max_explicit_updates / cells).min(1e7) as u32;
            let bound = super::snapshot_bound(grid, &starts);
            let (raised, mine) =
                super::raise_snapshot_steps(steps, bound, max_step, &target.id.to_string());
            notes.extend(mine);
            raised
        })
        .collect();
    (per_target, notes)
}

/// One target's grid solver, steady field and how its solve went.
struct TargetSolve {
    solver: SteadySolver,
    steady: Field,
    stats: SolveStats,
}

/// Every vehicle's sink fields, taken a vehicle at a time by whichever thread is free once the
/// steady fields are set: its sink field for every target, and their streamlines traced.
struct SinkJobs<'a> {
    vehicles: &'a [Vehicle],
    next: std::sync::atomic::AtomicUsize,
    /// Each target's solver and steady field, and the sink fields' solver.
    state: std::sync::OnceLock<(Vec<TargetSolve>, SinkSolver)>,
}

/// One (vehicle, target) pair's sink-field streamlines: those that reached the target and how
/// many stopped.
struct SinkOutcome {
    reached: Vec<(Source, Polyline)>,
    stopped: usize,
}

impl<'a> SinkJobs<'a> {
    fn new(vehicles: &'a [Vehicle]) -> Self {
        Self {
            vehicles,
            next: std::sync::atomic::AtomicUsize::new(0),
            state: std::sync::OnceLock::new(),
        }
    }

    /// Takes vehicles until none is left (none before the steady fields are set); returns
    /// their outcomes (one per target) and timings by vehicle index. Which thread takes which
    /// vehicle does not change any outcome.
    /// [`Self::drain`] in the solve-log scope `log`, under the sink fields' subject; the
    /// results and the calls made.
    fn drain_logged(
        &self,
        ctx: &Context,
        meter: &Meter,
        log: Option<solve_log::Scope>,
    ) -> (
        Vec<(usize, Vec<SinkOutcome>, FieldTimings)>,
        solve_log::Calls,
    ) {
        solve_log::run_in(log, || {
            solve_log::about(SINK_SUBJECT, || self.drain(ctx, meter))
        })
    }

    fn drain(&self, ctx: &Context, meter: &Meter) -> Vec<(usize, Vec<SinkOutcome>, FieldTimings)> {
        let Some((solved, sink_solver)) = self.state.get() else {
            return Vec::new();
        };
        let mut mine = Vec::new();
        loop {
            let k = self.next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let Some(v) = self.vehicles.get(k) else {
                return mine;
            };
            let mut timings = FieldTimings::default();
            let outcomes = ctx.sink_paths(v, solved, sink_solver, &mut timings);
            meter.add(solved.len() as u64);
            mine.push((k, outcomes, timings));
        }
    }
}

/// One target's fields, shared by every vehicle's pair.
struct TargetFields<'a> {
    steady_tracer: &'a Tracer<'a>,
    snaps: &'a [(u32, Tracer<'a>)],
}

/// What every trace of one scenario shares.
struct Context<'a> {
    scenario: &'a Scenario,
    keep_out: KeepOut,
    repulsors: Vec<Repulsor>,
    radars: Vec<Radar>,
    params: TraceParams,
}

impl<'a> Context<'a> {
    fn new(scenario: &'a Scenario) -> Self {
        let h = scenario.planner().grid_cell_m;
        let opts = &scenario.planner().field;
        let repulsors = scenario
            .known_threats()
            .map(|t| Repulsor {
                center: t.center_m,
                danger_radius_m: t.danger_radius_m,
                power: t.power,
            })
            .collect();
        let params = TraceParams::plain(opts, h);
        Self {
            scenario,
            keep_out: scenario.known_keep_out(),
            repulsors,
            radars: scenario.known_radars(),
            params,
        }
    }

    /// A tracer of `field` with this scenario's keep-out and repulsors.
    fn tracer<'f>(&'f self, field: &'f Field) -> Tracer<'f> {
        Tracer::new(&field.grid, &field.u, &self.keep_out, &self.repulsors)
    }

    fn opts(&self) -> &crate::scenario::FieldOptions {
        &self.scenario.planner().field
    }

    fn pair(
        &self,
        v: &Vehicle,
        target: &Target,
        fields: &TargetFields,
        sink: &SinkOutcome,
    ) -> PairResult {
        let (steady_tracer, snaps) = (fields.steady_tracer, fields.snaps);
        let (start, goal) = (v.start_m, target.position_m);
        let mut paths: Vec<(Source, Polyline)> = Vec::new();
        paths.extend(
            self.reached(steady_tracer.trace(start, start, goal, &self.params))
                .map(|p| (Source::FieldSteady, p)),
        );
        if self.opts().repulsion_gain > 0.0 {
            let params = TraceParams {
                repulsion_gain: self.opts().repulsion_gain,
                ..self.params
            };
            paths.extend(
                self.reached(steady_tracer.trace(start, start, goal, &params))
                    .map(|p| (Source::FieldRepulse, p)),
            );
        }
        for (step, tracer) in snaps {
            let step = *step;
            paths.extend(
                self.reached(tracer.trace(start, start, goal, &self.params))
                    .map(|p| (Source::FieldSnapshot(step), p)),
            );
        }
        paths.extend(sink.reached.iter().cloned());
        self.finish(v, target, paths, sink.reached.len(), sink.stopped)
    }

    /// The streamlines of `v`'s sink-at-start field of every target along `sink_directions`
    /// initial directions (see [`SinkSolver`] for how the fields are solved).
    fn sink_paths(
        &self,
        v: &Vehicle,
        solved: &[TargetSolve],
        sink_solver: &SinkSolver,
        timings: &mut FieldTimings,
    ) -> Vec<SinkOutcome> {
        let n = self.opts().sink_directions;
        let targets = self.scenario.targets();
        if n == 0 {
            return targets
                .iter()
                .map(|_| SinkOutcome {
                    reached: Vec::new(),
                    stopped: 0,
                })
                .collect();
        }
        let t0 = Instant::now();
        let target_fields: Vec<TargetField> = solved
            .iter()
            .map(|s| TargetField {
                solver: &s.solver,
                steady: &s.steady,
            })
            .collect();
        let (fields, cost) = sink_solver.fields(&target_fields, v.start_m, self.opts());
        let t1 = Instant::now();
        timings.sink_solve_ms += ms(t1 - t0);
        timings.sink_solves += cost.solves;
        timings.sink_iterations += cost.iterations;
        let outcomes = fields
            .iter()
            .zip(targets)
            .map(|(field, target)| {
                let Some(sink) = field else {
                    return SinkOutcome {
                        reached: Vec::new(),
                        stopped: n as usize,
                    };
                };
                let tracer = self.tracer(sink);
                let mut reached = Vec::new();
                for (d, first) in (0..n).zip(sink_starts(v.start_m, n, sink.grid.cell_m)) {
                    let end = tracer.trace(v.start_m, first, target.position_m, &self.params);
                    if let Some(p) = self.reached(end) {
                        reached.push((Source::FieldSink(d), p));
                    }
                }
                let stopped = n as usize - reached.len();
                SinkOutcome { reached, stopped }
            })
            .collect();
        timings.trace_ms += ms(t1.elapsed());
        outcomes
    }

    /// A reached streamline, simplified within tolerance and verified clear.
    fn reached(&self, end: TraceEnd) -> Option<Polyline> {
        end.into_path(self.opts().simplify_m, &self.keep_out)
    }

    fn finish(
        &self,
        v: &Vehicle,
        target: &Target,
        paths: Vec<(Source, Polyline)>,
        sink_reached: usize,
        sink_stopped: usize,
    ) -> PairResult {
        let tol = 2.0 * self.scenario.planner().grid_cell_m;
        let mut kept: Vec<Candidate> = Vec::new();
        let mut duplicates = 0;
        for (source, path) in paths {
            if kept.iter().any(|c| near_duplicate(&c.path, &path, tol)) {
                duplicates += 1;
                continue;
            }
            kept.push(Candidate::new(v, target, source, path, &self.radars));
        }
        normalise_costs(&mut kept, self.scenario.planner().lambda);
        let status = if kept.is_empty() {
            PairStatus::NoPath
        } else {
            PairStatus::Ok
        };
        PairResult {
            vehicle: v.id.clone(),
            target: target.id.clone(),
            candidates: kept,
            status,
            sink_reached,
            sink_stopped,
            duplicates,
        }
    }
}

fn ms(d: std::time::Duration) -> f64 {
    d.as_secs_f64() * 1e3
}
