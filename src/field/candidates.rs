//! Candidate paths from the field for every (vehicle, target) pair (paper §III.B): the steady
//! streamline, the same with repulsion, one per unsteady snapshot, and the surviving
//! streamlines of the sink-at-start field.

use super::{
    Field, Repulsor, SolveStats, SteadySolver, TraceEnd, TraceParams, Tracer, goal_grid, sink_grid,
    sink_starts, snapshot_fields, steady_field_with,
};
use crate::candidates::{Candidate, Source, near_duplicate, normalise_costs};
use crate::cost::Radar;
use crate::geom::{KeepOut, Polyline};
use crate::progress::{Meter, Task};
use crate::scenario::{Scenario, Target, TargetId, Vehicle, VehicleId};
use std::time::Instant;

/// Whether a pair got any candidate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PairStatus {
    /// At least one candidate reaches the target.
    Ok,
    /// No streamline reaches the target (e.g. it is walled in by critical areas).
    NoPath,
}

/// The candidates of one (vehicle, target) pair and what happened to the rest.
#[derive(Debug, Clone)]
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
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FieldTimings {
    /// Steady solves (one per target).
    pub steady_ms: f64,
    /// Unsteady snapshots (one run per target).
    pub snapshots_ms: f64,
    /// Sink-at-start solves (one per pair).
    pub sink_solve_ms: f64,
    /// Streamline tracing, simplification and costing.
    pub trace_ms: f64,
    /// Sink-at-start solves run, and their CG iterations in all (each starts from its
    /// target's steady field with the target's hierarchy).
    pub sink_solves: usize,
    /// See `sink_solves`.
    pub sink_iterations: usize,
}

/// Every pair's result, in scenario order (targets outer, vehicles inner).
#[derive(Debug, Clone)]
pub struct FieldCandidates {
    /// One entry per (vehicle, target).
    pub pairs: Vec<PairResult>,
    /// Where the time went.
    pub timings: FieldTimings,
    /// CG iterations of each target's steady solve.
    pub steady_iterations: Vec<usize>,
    /// Each target's steady solve: iterations, rounds, residuals, convergence factor.
    pub steady_stats: Vec<SolveStats>,
    /// Each target's steady field (scenario order), for figures and exports.
    pub steady: Vec<Field>,
}

/// Generates the field candidates of every (vehicle, target) pair.
pub fn generate(scenario: &Scenario) -> FieldCandidates {
    let mut out = FieldCandidates {
        pairs: Vec::new(),
        timings: FieldTimings::default(),
        steady_iterations: Vec::new(),
        steady_stats: Vec::new(),
        steady: Vec::new(),
    };
    let ctx = Context::new(scenario);
    let solves = scenario.targets().len() * (1 + scenario.vehicles().len());
    let meter = Meter::start(Task::FieldSolves, solves as u64);
    for target in scenario.targets() {
        let grid = goal_grid(scenario, target);
        let sinks = SinkJobs::new(scenario.vehicles());
        // The unsteady snapshots do not depend on the steady solve: they run beside it, and
        // the sink fields (which need only the steady field) run beside the snapshots.
        let (stats, steady_ms, snaps, snapshots_ms, mut sink_results) =
            std::thread::scope(|scope| {
                let snapshots = scope.spawn(|| {
                    let t = Instant::now();
                    let snaps = snapshot_fields(&grid, ctx.opts(), &ctx.opts().snapshot_steps);
                    let elapsed = ms(t.elapsed());
                    (snaps, elapsed, sinks.drain(&ctx, target, &meter))
                });
                let t = Instant::now();
                // One hierarchy per target: the steady field and every vehicle's sink field.
                let solver = SteadySolver::new(&grid, ctx.opts().gamma(grid.cell_m));
                let (steady, stats) = steady_field_with(&solver, &grid, None, ctx.opts())
                    .expect("the solver of the grid itself");
                let steady_ms = ms(t.elapsed());
                meter.add(1);
                let _ = sinks.steady.set((solver, steady));
                // Every core takes sink fields; the snapshot thread joins in when it is done.
                let busy = if snapshots.is_finished() { 1 } else { 2 };
                let helpers: Vec<_> = (0..cores().saturating_sub(busy))
                    .map(|_| scope.spawn(|| sinks.drain(&ctx, target, &meter)))
                    .collect();
                let mut done = sinks.drain(&ctx, target, &meter);
                done.extend(helpers.into_iter().flat_map(join));
                let (snaps, snapshots_ms, theirs) = join(snapshots);
                done.extend(theirs);
                (stats, steady_ms, snaps, snapshots_ms, done)
            });
        let (_solver, steady) = sinks
            .steady
            .into_inner()
            .expect("set once the steady solve returns");
        sink_results.sort_by_key(|(k, _)| *k);
        out.steady_iterations.push(stats.iterations);
        out.steady_stats.push(stats);
        out.timings.steady_ms += steady_ms;
        out.timings.snapshots_ms += snapshots_ms;
        // One tracer (one gradient) per field, shared by every vehicle; the repulsion gain in
        // the trace parameters decides whether the repulsors act.
        let steady_tracer = ctx.tracer(&steady);
        let snap_tracers: Vec<(u32, Tracer)> = snaps
            .iter()
            .filter_map(|f| match f.kind {
                super::FieldKind::Snapshot { step, .. } => Some((step, ctx.tracer(f))),
                _ => None,
            })
            .collect();
        let fields = TargetFields {
            steady_tracer: &steady_tracer,
            snaps: &snap_tracers,
        };
        let jobs: Vec<(&Vehicle, SinkOutcome)> = scenario
            .vehicles()
            .iter()
            .zip(sink_results.into_iter().map(|(_, r)| r))
            .collect();
        let results = on_all_cores(&jobs, |(v, sink)| {
            let mut t = sink.timings;
            (ctx.pair(v, target, &fields, sink, &mut t), t)
        });
        for (pair, t) in results {
            out.pairs.push(pair);
            out.timings.sink_solve_ms += t.sink_solve_ms;
            out.timings.sink_solves += t.sink_solves;
            out.timings.sink_iterations += t.sink_iterations;
            out.timings.trace_ms += t.trace_ms;
        }
        out.steady.push(steady);
    }
    out
}

/// The cores to work on.
fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// A scoped thread's result; a worker panic is a bug, re-raised rather than lost.
fn join<T>(handle: std::thread::ScopedJoinHandle<'_, T>) -> T {
    handle
        .join()
        .unwrap_or_else(|e| std::panic::resume_unwind(e))
}

/// One target's sink fields, taken by whichever thread is free: each vehicle's sink field
/// solved from the steady field once it is set, and its streamlines traced.
struct SinkJobs<'a> {
    vehicles: &'a [Vehicle],
    next: std::sync::atomic::AtomicUsize,
    /// The target's solver and steady field.
    steady: std::sync::OnceLock<(SteadySolver, Field)>,
}

/// One vehicle's sink-field streamlines: those that reached the target, how many stopped, and
/// the time spent.
struct SinkOutcome {
    reached: Vec<(Source, Polyline)>,
    stopped: usize,
    timings: FieldTimings,
}

impl<'a> SinkJobs<'a> {
    fn new(vehicles: &'a [Vehicle]) -> Self {
        Self {
            vehicles,
            next: std::sync::atomic::AtomicUsize::new(0),
            steady: std::sync::OnceLock::new(),
        }
    }

    /// Takes vehicles until none is left (none before the steady field is set); returns
    /// their outcomes by vehicle index. Which thread takes which vehicle does not change any
    /// outcome.
    fn drain(&self, ctx: &Context, target: &Target, meter: &Meter) -> Vec<(usize, SinkOutcome)> {
        let Some((solver, steady)) = self.steady.get() else {
            return Vec::new();
        };
        let mut mine = Vec::new();
        loop {
            let k = self.next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let Some(v) = self.vehicles.get(k) else {
                return mine;
            };
            let mut timings = FieldTimings::default();
            let (reached, stopped) = ctx.sink_paths(v, target, solver, steady, &mut timings);
            meter.add(1);
            mine.push((
                k,
                SinkOutcome {
                    reached,
                    stopped,
                    timings,
                },
            ));
        }
    }
}

/// `f` of every item, computed on all cores (each thread takes the next item when it is free,
/// so uneven items balance), returned in the items' order whatever the threads did.
fn on_all_cores<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = cores().min(items.len().max(1));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let mut done: Vec<(usize, R)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(item) = items.get(k) else {
                            return mine;
                        };
                        mine.push((k, f(item)));
                    }
                })
            })
            .collect();
        handles.into_iter().flat_map(join).collect()
    });
    done.sort_by_key(|(k, _)| *k);
    done.into_iter().map(|(_, r)| r).collect()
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
        timings: &mut FieldTimings,
    ) -> PairResult {
        let (steady_tracer, snaps) = (fields.steady_tracer, fields.snaps);
        let t0 = Instant::now();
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
        let result = self.finish(v, target, paths, sink.reached.len(), sink.stopped);
        timings.trace_ms += ms(t0.elapsed());
        result
    }

    /// Streamlines of the sink-at-start field along `sink_directions` initial directions.
    /// The sink field is solved by the target's solver from its steady field: the two differ
    /// by the sink cell alone, so the first residual is nonzero only beside it.
    fn sink_paths(
        &self,
        v: &Vehicle,
        target: &Target,
        solver: &SteadySolver,
        steady: &Field,
        timings: &mut FieldTimings,
    ) -> (Vec<(Source, Polyline)>, usize) {
        let n = self.opts().sink_directions;
        let grid = &steady.grid;
        let Some(sink_grid) = sink_grid(grid, &steady.u, v.start_m, self.opts()).filter(|_| n > 0)
        else {
            return (Vec::new(), n as usize);
        };
        let t0 = Instant::now();
        let (sink, stats) = steady_field_with(solver, &sink_grid, Some(&steady.u), self.opts())
            .expect("a sink grid holds one cell more than its target's");
        let t1 = Instant::now();
        timings.sink_solve_ms += ms(t1 - t0);
        timings.sink_solves += 1;
        timings.sink_iterations += stats.iterations;
        let tracer = self.tracer(&sink);
        let mut reached = Vec::new();
        for (d, first) in (0..n).zip(sink_starts(v.start_m, n, grid.cell_m)) {
            if let Some(p) =
                self.reached(tracer.trace(v.start_m, first, target.position_m, &self.params))
            {
                reached.push((Source::FieldSink(d), p));
            }
        }
        timings.trace_ms += ms(t1.elapsed());
        let stopped = n as usize - reached.len();
        (reached, stopped)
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
