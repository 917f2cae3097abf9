//! Solve records: what every optimiser call did — the solver, the problem's size, the status
//! as the solver gave it and as coplan read it, iterations, objective, residuals or gradient
//! norm, why it stopped, wall time — gathered per stage into the reports' `solver_log`.
//!
//! A call records itself into the *current scope*, a thread-local collector that a stage
//! opens with [`in_stage`] (and narrows with [`about`]: the target, the vehicle).
//! [`crate::parallel::on_all_cores`] and the field's own threads carry the scope to their
//! workers with [`Scope::current`] / [`Scope::run`] and hand the calls back, so a call made
//! on any core lands in its stage. Why a scope rather than a log passed down: the optimiser
//! calls sit four to six frames below the stage (plan → refine → path → program → clarabel)
//! in functions the CLI's figures call too; threading a `&mut` log through every one of them
//! would add a parameter to ~30 signatures for no reader's benefit. Calls made outside any
//! scope are not kept (a library user who never asks pays nothing but the record's build).
//!
//! The scope also carries the test-only forced failures ([`forcing`]: each optimiser asks
//! [`forced`] before it runs and, when told to, fails as if the solver had) and the verbose
//! flag ([`verbose`]: every call printed on standard error as it happens).
//!
//! Records are aggregated per (stage, subject, solver): a refinement's hundreds of clarabel
//! programs are one record with counts by status, total iterations and the slowest call.
//! Aggregates are sums, maxima and counts, so the log is the same whatever order the threads
//! finished in; records are sorted by stage order of opening, then subject, then solver.

use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::sync::Arc;

/// An optimiser coplan calls.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    PartialOrd,
    Ord,
    Hash,
    Serialize,
    Deserialize,
    clap::ValueEnum,
)]
#[serde(rename_all = "kebab-case")]
pub enum Solver {
    /// The steady field: conjugate gradients preconditioned by aggregation multigrid.
    PcgMultigrid,
    /// A linear program in clarabel (the assignment's relaxations).
    ClarabelLp,
    /// coplan's branch and bound over those LPs.
    Bnb,
    /// HiGHS's MILP solver (feature `highs`).
    Highs,
    /// A second-order-cone program in clarabel (path stretching, refinement).
    ClarabelSocp,
    /// The time-over-target search over the coordination functions' breakpoints.
    TotEnumeration,
    /// argmin's L-BFGS (the chain of masses).
    Lbfgs,
    /// The chain of masses' bisection on the threat strength.
    Bisection,
}

impl Solver {
    /// The name in reports, e.g. `clarabel-socp`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::PcgMultigrid => "pcg-multigrid",
            Self::ClarabelLp => "clarabel-lp",
            Self::Bnb => "bnb",
            Self::Highs => "highs",
            Self::ClarabelSocp => "clarabel-socp",
            Self::TotEnumeration => "tot-enumeration",
            Self::Lbfgs => "lbfgs",
            Self::Bisection => "bisection",
        }
    }
}

impl std::fmt::Display for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// How coplan read a solver's status. Ordered from best to worst.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Solved to the solver's tolerance: an optimum (proven where the solver proves
    /// optimality), or a proof that there is none (an infeasible node LP).
    Optimal,
    /// An answer was used that is not proven to the tolerance (reduced accuracy, a limit).
    Inexact,
    /// No usable answer.
    Failed,
}

impl Verdict {
    /// `optimal`, `inexact`, `failed`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Optimal => "optimal",
            Self::Inexact => "inexact",
            Self::Failed => "failed",
        }
    }
}

/// A problem's size; for the field, variables and constraints are the free cells and
/// nonzeros the stencil's.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Size {
    /// Unknowns.
    pub variables: u64,
    /// Constraint rows (equations for the field).
    pub constraints: u64,
    /// Nonzeros of the constraint matrix (the stencil for the field).
    pub nonzeros: u64,
}

impl Size {
    fn max(self, o: Size) -> Size {
        Size {
            variables: self.variables.max(o.variables),
            constraints: self.constraints.max(o.constraints),
            nonzeros: self.nonzeros.max(o.nonzeros),
        }
    }
}

/// What a solve ended with, each where the solver has it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Finals {
    /// The final objective.
    pub objective: Option<f64>,
    /// The proven bound on the objective (a MILP's).
    pub bound: Option<f64>,
    /// The final primal residual (relative, the solver's measure; the field's componentwise
    /// backward error).
    pub primal_residual: Option<f64>,
    /// The final dual residual.
    pub dual_residual: Option<f64>,
    /// The final gradient norm (L-BFGS).
    pub gradient_norm: Option<f64>,
}

impl Finals {
    /// Several calls' together: no one objective or bound, the largest residuals.
    fn joined(self, o: Finals) -> Finals {
        let largest = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(x), Some(y)) => Some(x.max(y)),
            (x, y) => x.or(y),
        };
        Finals {
            objective: None,
            bound: None,
            primal_residual: largest(self.primal_residual, o.primal_residual),
            dual_residual: largest(self.dual_residual, o.dual_residual),
            gradient_norm: largest(self.gradient_norm, o.gradient_norm),
        }
    }
}

/// One optimiser call.
#[derive(Debug, Clone, PartialEq)]
pub struct Call {
    /// Which optimiser.
    pub solver: Solver,
    /// Its problem's size.
    pub size: Size,
    /// The status in the solver's own words (`Solved`, `AlmostSolved`, `converged`, …).
    pub status: String,
    /// How coplan read it.
    pub verdict: Verdict,
    /// The solver's iterations (IPM iterations, CG iterations, nodes, L-BFGS steps,
    /// breakpoints examined, bisection steps).
    pub iterations: u64,
    /// The final objective, bound, residuals and gradient norm, where there are.
    pub finals: Finals,
    /// Why it stopped, in coplan's words (`tolerance`, `iteration limit`, `forced failure`).
    pub stop: String,
    /// Wall time, ms (not deterministic).
    pub wall_ms: f64,
}

impl Call {
    /// A call of `solver` on a problem of `size` that ended with `status`, read as `verdict`,
    /// after `iterations`; the optional figures are empty and the stop is the status.
    pub fn new(
        solver: Solver,
        size: Size,
        status: &str,
        verdict: Verdict,
        iterations: u64,
    ) -> Self {
        Call {
            solver,
            size,
            status: status.to_string(),
            verdict,
            iterations,
            finals: Finals::default(),
            stop: status.to_string(),
            wall_ms: 0.0,
        }
    }

    /// The call a forced failure stands for: nothing solved.
    pub fn forced(solver: Solver, size: Size) -> Self {
        Call::new(solver, size, FORCED, Verdict::Failed, 0)
    }
}

/// The status and stop of a call that [`forced`] made fail.
pub const FORCED: &str = "forced failure";

/// Every call of one solver on one subject in one stage, aggregated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolveRecord {
    /// The stage that made the calls (`field`, `refine`, `assignment`, `timing`, `replan`).
    pub stage: String,
    /// What was solved within the stage (`T1`, `U2 → T1`, `U1 replan`, empty for the whole
    /// stage).
    pub subject: String,
    /// The optimiser.
    pub solver: Solver,
    /// Calls aggregated here.
    pub calls: u64,
    /// The largest problem among them (each component's maximum).
    pub size: Size,
    /// The solver's status: the one status, or each with its count (`Solved ×94,
    /// AlmostSolved ×2`).
    pub status: String,
    /// Calls by the solver's status.
    pub statuses: BTreeMap<String, u64>,
    /// The worst of coplan's readings.
    pub verdict: Verdict,
    /// Calls not read as optimal.
    pub not_optimal: u64,
    /// Iterations over all calls.
    pub iterations: u64,
    /// The one call's objective and bound (null when several are aggregated), the largest
    /// final residuals and gradient norm.
    #[serde(flatten)]
    pub finals: Finals,
    /// Calls by why they stopped.
    pub stops: BTreeMap<String, u64>,
    /// Wall time of every call together, ms (not deterministic).
    pub wall_ms: f64,
    /// The slowest call, ms (not deterministic).
    pub slowest_ms: f64,
}

impl SolveRecord {
    fn first(stage: &str, subject: &str, c: &Call) -> Self {
        SolveRecord {
            stage: stage.to_string(),
            subject: subject.to_string(),
            solver: c.solver,
            calls: 0,
            size: Size::default(),
            status: String::new(),
            statuses: BTreeMap::new(),
            verdict: Verdict::Optimal,
            not_optimal: 0,
            iterations: 0,
            finals: Finals::default(),
            stops: BTreeMap::new(),
            wall_ms: 0.0,
            slowest_ms: 0.0,
        }
    }

    fn add(&mut self, c: &Call) {
        self.finals = if self.calls == 0 {
            c.finals
        } else {
            self.finals.joined(c.finals)
        };
        self.calls += 1;
        self.size = self.size.max(c.size);
        *self.statuses.entry(c.status.clone()).or_default() += 1;
        *self.stops.entry(c.stop.clone()).or_default() += 1;
        self.verdict = self.verdict.max(c.verdict);
        self.not_optimal += u64::from(c.verdict != Verdict::Optimal);
        self.iterations += c.iterations;
        self.wall_ms += c.wall_ms;
        self.slowest_ms = self.slowest_ms.max(c.wall_ms);
        self.status = status_text(&self.statuses);
    }

    /// Adds `o`'s calls (the same stage, subject and solver) to this record.
    fn merge(&mut self, o: &SolveRecord) {
        self.finals = self.finals.joined(o.finals);
        self.calls += o.calls;
        self.size = self.size.max(o.size);
        for (k, n) in &o.statuses {
            *self.statuses.entry(k.clone()).or_default() += n;
        }
        for (k, n) in &o.stops {
            *self.stops.entry(k.clone()).or_default() += n;
        }
        self.verdict = self.verdict.max(o.verdict);
        self.not_optimal += o.not_optimal;
        self.iterations += o.iterations;
        self.wall_ms += o.wall_ms;
        self.slowest_ms = self.slowest_ms.max(o.slowest_ms);
        self.status = status_text(&self.statuses);
    }

    /// The record's one console line when a call was not optimal, e.g. `refine:
    /// clarabel-socp inexact in 2 of 96 calls (AlmostSolved ×2, Solved ×94)`.
    pub fn shortfall(&self) -> Option<String> {
        if self.verdict == Verdict::Optimal {
            return None;
        }
        let place = match within(&self.stage, &self.subject) {
            p if p.is_empty() => "outside the planner's stages".to_string(),
            p => p,
        };
        Some(format!(
            "{place}: {} {} in {} of {} calls ({})",
            self.solver,
            self.verdict.as_str(),
            self.not_optimal,
            self.calls,
            self.status
        ))
    }
}

/// The one status, or each with its count (`AlmostSolved ×2, Solved ×94`).
fn status_text(statuses: &BTreeMap<String, u64>) -> String {
    if let [(one, _)] = statuses.iter().collect::<Vec<_>>().as_slice() {
        return (*one).clone();
    }
    let each: Vec<String> = statuses.iter().map(|(s, n)| format!("{s} ×{n}")).collect();
    each.join(", ")
}

/// `records` with those of the same stage, subject and solver made one (in first-seen
/// order): a stage run several times (the assignment solved again with capped teams).
pub fn merge(records: &[SolveRecord]) -> Vec<SolveRecord> {
    let mut out: Vec<SolveRecord> = Vec::new();
    for r in records {
        match out
            .iter_mut()
            .find(|o| (&o.stage, &o.subject, o.solver) == (&r.stage, &r.subject, r.solver))
        {
            Some(o) => o.merge(r),
            None => out.push(r.clone()),
        }
    }
    out
}

/// What a thread's calls go into: the stage and subject they belong to, the forced failures,
/// the verbose flag, and the calls so far.
#[derive(Debug, Clone, Default)]
pub struct Scope {
    stage: &'static str,
    subject: String,
    forced: Arc<Vec<Solver>>,
    verbose: bool,
    calls: Vec<(String, Call)>,
}

thread_local! {
    static SCOPE: RefCell<Option<Scope>> = const { RefCell::new(None) };
}

/// Calls made on another thread by [`Scope::run`], each with its subject.
pub type Calls = Vec<(String, Call)>;

impl Scope {
    /// The current thread's scope without its calls, to run work on another thread.
    pub fn current() -> Option<Scope> {
        SCOPE.with(|s| {
            s.borrow().as_ref().map(|sc| Scope {
                stage: sc.stage,
                subject: sc.subject.clone(),
                forced: Arc::clone(&sc.forced),
                verbose: sc.verbose,
                calls: Vec::new(),
            })
        })
    }

    /// Runs `f` in this scope on the current thread; returns its result and its calls (to
    /// hand to [`absorb`] on the thread the scope came from).
    pub fn run<R>(self, f: impl FnOnce() -> R) -> (R, Calls) {
        let (r, scope) = with_scope(self, f);
        (r, scope.calls)
    }
}

/// `f` run in `scope` when there is one (on a worker thread), its calls returned for
/// [`absorb`]; without a scope, just `f`.
pub fn run_in<R>(scope: Option<Scope>, f: impl FnOnce() -> R) -> (R, Calls) {
    match scope {
        Some(sc) => sc.run(f),
        None => (f(), Vec::new()),
    }
}

/// Calls made by [`Scope::run`] on another thread, added to the current scope.
pub fn absorb(calls: Calls) {
    if calls.is_empty() {
        return;
    }
    SCOPE.with(|s| {
        if let Some(sc) = s.borrow_mut().as_mut() {
            sc.calls.extend(calls);
        }
    });
}

/// Runs `f` with `scope` installed on this thread, then restores the one before (on unwind
/// too); returns `f`'s result and the scope with the calls `f` made.
fn with_scope<R>(scope: Scope, f: impl FnOnce() -> R) -> (R, Scope) {
    struct Restore(Option<Option<Scope>>);
    impl Drop for Restore {
        fn drop(&mut self) {
            if let Some(before) = self.0.take() {
                SCOPE.with(|s| *s.borrow_mut() = before);
            }
        }
    }
    let before = SCOPE.with(|s| s.borrow_mut().replace(scope));
    let mut guard = Restore(Some(before));
    let r = f();
    let before = guard.0.take().expect("set above");
    let ours = SCOPE.with(|s| std::mem::replace(&mut *s.borrow_mut(), before));
    (r, ours.expect("installed above"))
}

/// A new scope with the current one's settings (forced failures, verbose) and no calls.
fn child(stage: &'static str, subject: String) -> Scope {
    let base = Scope::current().unwrap_or_default();
    Scope {
        stage,
        subject,
        ..base
    }
}

/// Runs `f` as the stage `stage`; returns its result and the log of every optimiser call
/// made in it, aggregated per subject and solver.
///
/// Inside another scope (the whole planner run again while a simulation replans, or the
/// command line's) the calls are filed in that scope too, under its subject and this stage's
/// name (`U1 dropout at 300 s · assign`).
pub fn in_stage<R>(stage: &'static str, f: impl FnOnce() -> R) -> (R, Vec<SolveRecord>) {
    let outer = Scope::current();
    let (r, scope) = with_scope(child(stage, String::new()), f);
    let records = aggregate(stage, &scope.calls);
    if let Some(outer) = outer {
        let calls = scope.calls.into_iter();
        let subject = |s: &str| within(&outer.subject, &within(stage, s));
        absorb(calls.map(|(s, c)| (subject(&s), c)).collect());
    }
    (r, records)
}

/// Runs `f` with the calls it makes filed under `subject` (e.g. `T1 U2`) within the current
/// stage, after the current subject when there is one (`P1 at 412 s · T1 U2`); the calls
/// join the current scope.
pub fn about<R>(subject: &str, f: impl FnOnce() -> R) -> R {
    let Some(base) = Scope::current() else {
        return f();
    };
    let subject = within(&base.subject, subject);
    let (r, calls) = child(base.stage, subject).run(f);
    absorb(calls);
    r
}

/// `subject` within `outer` (`P1 at 412 s · T1 U2`).
fn within(outer: &str, subject: &str) -> String {
    match (outer.is_empty(), subject.is_empty()) {
        (true, _) => subject.to_string(),
        (false, true) => outer.to_string(),
        (false, false) => format!("{outer} · {subject}"),
    }
}

/// The records of `calls` made in `stage`, one per (subject, solver), in that order.
pub fn aggregate(stage: &str, calls: &[(String, Call)]) -> Vec<SolveRecord> {
    let mut by_key: BTreeMap<(&str, Solver), SolveRecord> = BTreeMap::new();
    for (subject, call) in calls {
        by_key
            .entry((subject.as_str(), call.solver))
            .or_insert_with(|| SolveRecord::first(stage, subject, call))
            .add(call);
    }
    by_key.into_values().collect()
}

/// Files `call` in the current scope (and prints it when verbose); nothing without a scope.
pub fn record(call: Call) {
    SCOPE.with(|s| {
        if let Some(sc) = s.borrow_mut().as_mut() {
            if sc.verbose {
                eprintln!("{}", call_line(sc.stage, &sc.subject, &call));
            }
            sc.calls.push((sc.subject.clone(), call));
        }
    });
}

/// One call as `--verbose` prints it.
fn call_line(stage: &str, subject: &str, c: &Call) -> String {
    let objective = c
        .finals
        .objective
        .map_or(String::new(), |o| format!(", objective {o:.6e}"));
    format!(
        "solve {stage}{}{}: {} {} ({}), {} iterations{objective}, {:.2} ms",
        if subject.is_empty() { "" } else { " " },
        subject,
        c.solver,
        c.status,
        c.verdict.as_str(),
        c.iterations,
        c.wall_ms
    )
}

/// Whether the current scope forces `solver` to fail (test-only, see [`forcing`]).
pub fn forced(solver: Solver) -> bool {
    SCOPE.with(|s| {
        s.borrow()
            .as_ref()
            .is_some_and(|sc| sc.forced.contains(&solver))
    })
}

/// Runs `f` with every call of the `solvers` failing as if the solver had (the call sites
/// check [`forced`]): a test-only switch, to see a failure reach every report.
pub fn forcing<R>(solvers: &[Solver], f: impl FnOnce() -> R) -> R {
    let mut scope = child("", String::new());
    scope.forced = Arc::new(solvers.to_vec());
    let (r, calls) = scope.run(f);
    absorb(calls);
    r
}

/// Runs `f` printing every optimiser call on standard error as it happens.
pub fn verbosely<R>(f: impl FnOnce() -> R) -> R {
    let mut scope = child("", String::new());
    scope.verbose = true;
    let (r, calls) = scope.run(f);
    absorb(calls);
    r
}

/// Runs `f` and returns, with its result, the records of every optimiser call it made
/// (subjects prefixed with their stage): what a command line reports at its end.
pub fn collecting<R>(f: impl FnOnce() -> R) -> (R, Vec<SolveRecord>) {
    let (r, calls) = child("", String::new()).run(f);
    (r, aggregate("", &calls))
}

/// Times `solve`, then files the call it returns with its wall time; returns its result.
pub fn timed<R>(solve: impl FnOnce() -> (R, Call)) -> R {
    let t = std::time::Instant::now();
    let (r, mut call) = solve();
    call.wall_ms = t.elapsed().as_secs_f64() * 1e3;
    record(call);
    r
}

/// The console lines of the records that were not optimal (empty when all were).
pub fn shortfalls(log: &[SolveRecord]) -> Vec<String> {
    log.iter().filter_map(SolveRecord::shortfall).collect()
}
