//! Progress of the long computations, for a front end to show.
//!
//! The shape of the `log` crate's facade: the library reports through [`Meter`]s, a program
//! installs one [`Observer`] for the whole process ([`set_observer`]; the `coplan` CLI draws
//! indicatif bars on a terminal and installs nothing otherwise), and with none installed a
//! meter costs one atomic load per report. Progress never changes a result and never reaches
//! a report file.
//!
//! Entry points: [`Observer`], [`set_observer`], [`Task`], [`Meter`].

use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};

/// A kind of long computation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Task {
    /// Steady and sink-at-start field solves of one scenario; units: solves.
    FieldSolves,
    /// Steps of the unsteady scheme (snapshots); units: explicit steps.
    UnsteadySteps,
    /// Branch and bound of the assignment; units: nodes (the total is the node limit).
    BranchAndBound,
    /// The flight simulation; units: simulated seconds.
    Simulation,
}

impl Task {
    /// A short label for the task, e.g. "field solves".
    pub fn label(self) -> &'static str {
        match self {
            Self::FieldSolves => "field solves",
            Self::UnsteadySteps => "unsteady steps",
            Self::BranchAndBound => "branch and bound",
            Self::Simulation => "simulation",
        }
    }
}

/// Receives progress. Calls come from any thread; `id` tells concurrent meters apart.
pub trait Observer: Send + Sync {
    /// Meter `id` of `task` starts, `total` units to do.
    fn start(&self, id: u64, task: Task, total: u64);
    /// Meter `id` has done `done` units; `note` says how it stands (may be empty).
    fn update(&self, id: u64, done: u64, note: &str);
    /// Meter `id` is done.
    fn finish(&self, id: u64);
}

static OBSERVER: OnceLock<Box<dyn Observer>> = OnceLock::new();
static NEXT_ID: AtomicU64 = AtomicU64::new(0);

/// Installs the process's observer; `Err` gives it back when one is installed already.
pub fn set_observer(observer: Box<dyn Observer>) -> Result<(), Box<dyn Observer>> {
    OBSERVER.set(observer)
}

/// One computation's progress, reported to the installed observer (if any) and finished
/// when dropped.
#[derive(Debug)]
pub struct Meter {
    id: u64,
    done: AtomicU64,
}

impl Meter {
    /// A meter of `total` units of `task`.
    pub fn start(task: Task, total: u64) -> Self {
        let id = NEXT_ID.fetch_add(1, Ordering::Relaxed);
        if let Some(o) = OBSERVER.get() {
            o.start(id, task, total);
        }
        Self {
            id,
            done: AtomicU64::new(0),
        }
    }

    /// `units` more are done.
    pub fn add(&self, units: u64) {
        let done = self.done.fetch_add(units, Ordering::Relaxed) + units;
        if let Some(o) = OBSERVER.get() {
            o.update(self.id, done, "");
        }
    }

    /// `done` units are done in all; `note` (built only when an observer listens) says how
    /// it stands.
    pub fn set(&self, done: u64, note: impl FnOnce() -> String) {
        self.done.store(done, Ordering::Relaxed);
        if let Some(o) = OBSERVER.get() {
            o.update(self.id, done, &note());
        }
    }
}

impl Drop for Meter {
    fn drop(&mut self) {
        if let Some(o) = OBSERVER.get() {
            o.finish(self.id);
        }
    }
}
