//! Work spread over the cores, with results in the items' order whatever the threads did
//! (so every output stays deterministic).

use crate::solve_log;

/// The cores to work on: `COPLAN_THREADS` when it is a positive number (the suite runner
/// sets it to share the cores between runs), else all the system gives this process.
pub fn cores() -> usize {
    std::env::var("COPLAN_THREADS")
        .ok()
        .and_then(|v| v.trim().parse::<usize>().ok())
        .filter(|&n| n > 0)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

thread_local! {
    /// Whether this thread is one of [`on_all_cores`]' workers.
    static IN_WORKER: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Whether work on this thread may take a second core for itself: there are at least two,
/// and this thread is not one of [`on_all_cores`]' workers (which already keep every core
/// busy: a campaign plans many scenarios at once).
pub fn core_to_spare() -> bool {
    cores() >= 2 && !IN_WORKER.with(|w| w.get())
}

/// A scoped thread's result; a worker panic is a bug, re-raised rather than lost.
pub fn join<T>(handle: std::thread::ScopedJoinHandle<'_, T>) -> T {
    handle
        .join()
        .unwrap_or_else(|e| std::panic::resume_unwind(e))
}

/// `f` of every item, computed on all cores (each thread takes the next item when it is free,
/// so uneven items balance), returned in the items' order whatever the threads did.
///
/// The optimiser calls each item makes are filed in the caller's solve-log scope, in the
/// items' order ([`crate::solve_log`]).
pub fn on_all_cores<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = cores().min(items.len().max(1));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let log = solve_log::Scope::current();
    let mut done: Vec<(usize, (R, solve_log::Calls))> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| {
                    IN_WORKER.with(|w| w.set(true));
                    let mut mine = Vec::new();
                    loop {
                        let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(item) = items.get(k) else {
                            return mine;
                        };
                        mine.push((k, solve_log::run_in(log.clone(), || f(item))));
                    }
                })
            })
            .collect();
        handles.into_iter().flat_map(join).collect()
    });
    done.sort_by_key(|(k, _)| *k);
    done.into_iter()
        .map(|(_, (r, calls))| {
            solve_log::absorb(calls);
            r
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_worker_of_on_all_cores_has_a_core_to_spare() {
        let spare = on_all_cores(&[0; 8], |_| core_to_spare());
        assert!(spare.iter().all(|&s| !s), "{spare:?}");
    }
}
