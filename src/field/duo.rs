//! Two threads on one steady solve: the caller and a helper, in lockstep.
//!
//! The cycle's large levels split their rows between the two ([`Duo::both`] runs one job as
//! part 0 here and part 1 on the helper and returns when both are done); everything else
//! runs on the caller while the helper waits. A job is posted every few hundred microseconds
//! at 250² (a dozen a CG iteration), so the helper waits by spinning: a parked thread takes
//! 10–50 µs to wake, a spinning one well under one. It spins only for the length of one solve
//! and only where the caller has a core to spare (see [`crate::field::SteadySolver`]).
//! Written by hand: rayon's `join` parks and wakes through its pool, and no maintained crate
//! offers a spinning fork–join of two threads.

use std::cell::UnsafeCell;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex, OnceLock};

/// A job of both threads: called with 0 on the caller and 1 on the helper.
type Job<'a> = dyn Fn(usize) + Sync + 'a;

/// The caller and the helper thread (see the module docs). There is one helper per process,
/// started on first use and parked between solves [measured: a thread started for each
/// solve cost 75 µs, and made 1000² solves 0.62–0.81 of the time alone against 0.67–0.71
/// with one parked helper]. One solve at a time has it; a solve that finds it taken runs
/// alone (the same values).
pub struct Duo {
    /// Jobs posted so far; the helper runs job number `posted` when it sees it.
    posted: AtomicUsize,
    /// Jobs the helper has finished.
    finished: AtomicUsize,
    /// The job of number `posted`, written by the caller before it bumps `posted` and read by
    /// the helper after it sees the new number (release / acquire).
    job: UnsafeCell<Option<*const Job<'static>>>,
    /// Whether a solve holds the helper (it spins for jobs) or not (it sleeps).
    active: AtomicBool,
    /// Held by the solve that has the helper.
    session: Mutex<()>,
    /// Wakes the sleeping helper.
    wake: Condvar,
    sleeping: Mutex<bool>,
    /// A panic of the helper's part, re-raised on the caller.
    panic: Mutex<Option<Box<dyn std::any::Any + Send>>>,
}

// SAFETY: `job` is written only by the caller while the helper waits for `posted` to change,
// and read only by the helper between that change and its bump of `finished`, which the
// caller waits for before it writes `job` again or returns from `both` (so the pointee
// outlives every use); the atomics order those accesses.
unsafe impl Sync for Duo {}

static HELPER: OnceLock<&'static Duo> = OnceLock::new();

/// A solve's hold on the helper: when it ends, also by a panic, the helper goes back to
/// sleep (else it would spin on, a core lost for good).
struct Session<'a> {
    duo: &'a Duo,
    _lock: std::sync::MutexGuard<'a, ()>,
}

impl Drop for Session<'_> {
    fn drop(&mut self) {
        self.duo.active.store(false, Ordering::Release);
    }
}

impl Duo {
    /// Runs `f` with the process's helper thread spinning beside it until `f` returns; `f`
    /// gets `None` (and runs alone) with `on` false, when another solve has the helper, or
    /// when no thread can be started.
    pub fn with<R>(on: bool, f: impl FnOnce(Option<&Duo>) -> R) -> R {
        let duo = if on { Self::helper() } else { None };
        let Some(duo) = duo else {
            return f(None);
        };
        let lock = match duo.session.try_lock() {
            Ok(lock) => lock,
            // A solve that panicked let the helper go on its way out (`Session`'s drop).
            Err(std::sync::TryLockError::Poisoned(lock)) => lock.into_inner(),
            Err(std::sync::TryLockError::WouldBlock) => return f(None),
        };
        duo.active.store(true, Ordering::Release);
        let _session = Session { duo, _lock: lock };
        if let Ok(mut sleeping) = duo.sleeping.lock() {
            *sleeping = false;
            duo.wake.notify_one();
        }
        f(Some(duo))
    }

    /// The process's helper, started on first use.
    fn helper() -> Option<&'static Duo> {
        let duo = *HELPER.get_or_init(|| {
            let duo: &'static Duo = Box::leak(Box::new(Duo {
                posted: AtomicUsize::new(0),
                finished: AtomicUsize::new(0),
                job: UnsafeCell::new(None),
                active: AtomicBool::new(false),
                session: Mutex::new(()),
                wake: Condvar::new(),
                sleeping: Mutex::new(true),
                panic: Mutex::new(None),
            }));
            let started = std::thread::Builder::new()
                .name("coplan-field-helper".into())
                .spawn(move || duo.serve());
            if started.is_err() {
                // No helper: every solve runs alone (the session is never free).
                std::mem::forget(duo.session.lock());
            }
            duo
        });
        Some(duo)
    }

    /// Runs `job(0)` on this thread and `job(1)` on the helper; returns when both are done.
    pub fn both(&self, job: &Job<'_>) {
        // SAFETY: the helper reads the pointer only until it bumps `finished` for this job,
        // which this function waits for before `job`'s borrow ends (see `impl Sync`).
        unsafe {
            let erased: *const Job<'static> = std::mem::transmute(job as *const Job<'_>);
            *self.job.get() = Some(erased);
        }
        let number = self.posted.fetch_add(1, Ordering::Release) + 1;
        let mine = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| job(0)));
        spin_until(|| self.finished.load(Ordering::Acquire) == number);
        let theirs = self.panic.lock().ok().and_then(|mut p| p.take());
        if let Some(panic) = mine.err().or(theirs) {
            std::panic::resume_unwind(panic);
        }
    }

    /// The helper's loop: sleep until a solve takes it, then run part 1 of each job it
    /// posts, until the solve lets it go.
    fn serve(&self) {
        let mut done = self.finished.load(Ordering::Acquire);
        loop {
            self.sleep_while_idle();
            loop {
                let mut posted = done;
                spin_until(|| {
                    posted = self.posted.load(Ordering::Acquire);
                    posted != done || !self.active.load(Ordering::Acquire)
                });
                if posted == done {
                    break; // the solve let it go
                }
                // SAFETY: job `posted` was written before `posted` was released, and stays
                // valid until `finished` says it is done (see `impl Sync`).
                let job = unsafe { (*self.job.get()).expect("a posted job") };
                // A panic is handed to the caller, which would otherwise wait forever.
                let run =
                    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| unsafe { (*job)(1) }));
                if let (Err(panic), Ok(mut slot)) = (run, self.panic.lock()) {
                    *slot = Some(panic);
                }
                done = posted;
                self.finished.store(done, Ordering::Release);
            }
        }
    }

    /// Blocks until a solve sets `active`.
    fn sleep_while_idle(&self) {
        let Ok(mut sleeping) = self.sleeping.lock() else {
            return;
        };
        *sleeping = true;
        while !self.active.load(Ordering::Acquire) {
            sleeping = match self
                .wake
                .wait_timeout(sleeping, std::time::Duration::from_millis(50))
            {
                Ok((guard, _)) => guard,
                Err(_) => return,
            };
        }
        *sleeping = false;
    }
}

/// The interior rows 1..ny − 1 of a grid split in two at its middle row: half `part` (0 or
/// 1) is rows 1..ny/2 or ny/2..ny − 1.
pub fn half(ny: usize, part: usize) -> (usize, usize) {
    let mid = ny / 2;
    if part == 0 { (1, mid) } else { (mid, ny - 1) }
}

/// `f(part, j0, j1)` for both halves of an ny-row grid's interior ([`half`]): on both
/// threads with a duo, else one after the other on this one. Results in the halves' order.
pub fn on_halves<R: Send + Sync>(
    duo: Option<&Duo>,
    ny: usize,
    f: impl Fn(usize, usize, usize) -> R + Sync,
) -> [R; 2] {
    let on = |part: usize| {
        let (j0, j1) = half(ny, part);
        f(part, j0, j1)
    };
    match duo {
        None => [on(0), on(1)],
        Some(duo) => {
            let out = [OnceLock::new(), OnceLock::new()];
            duo.both(&|part| {
                let _ = out[part].set(on(part));
            });
            out.map(|v| v.into_inner().expect("both parts ran"))
        }
    }
}

/// Busy-waits until `ready()`, yielding the core now and then so that an oversubscribed
/// machine still makes progress.
pub fn spin_until(mut ready: impl FnMut() -> bool) {
    let mut spins = 0u32;
    while !ready() {
        spins = spins.wrapping_add(1);
        if spins % (1 << 16) == 0 {
            std::thread::yield_now();
        } else {
            std::hint::spin_loop();
        }
    }
}

/// A vector that both threads of a [`Duo`] write, each in rows the other does not touch at
/// that moment (the job's synchronisation says which): the raw pointer of a `&mut [T]`.
#[derive(Clone, Copy)]
pub struct Shared<'a, T> {
    ptr: *mut T,
    len: usize,
    _borrow: std::marker::PhantomData<&'a mut [T]>,
}

// SAFETY: a `Shared` hands out slices only through the unsafe methods below, whose callers
// guarantee that no two threads touch one element at once unless both only read it.
unsafe impl<T: Send> Send for Shared<'_, T> {}
unsafe impl<T: Send> Sync for Shared<'_, T> {}

impl<'a, T> Shared<'a, T> {
    pub fn new(v: &'a mut [T]) -> Self {
        Self {
            ptr: v.as_mut_ptr(),
            len: v.len(),
            _borrow: std::marker::PhantomData,
        }
    }

    /// Elements `range`, to read.
    ///
    /// # Safety
    /// No other thread writes them while the slice lives.
    #[inline(always)]
    pub unsafe fn read(&self, range: std::ops::Range<usize>) -> &'a [T] {
        assert!(range.start <= range.end && range.end <= self.len);
        // SAFETY: in bounds (checked); the caller rules out concurrent writes.
        unsafe { std::slice::from_raw_parts(self.ptr.add(range.start), range.len()) }
    }

    /// Elements `range`, to write.
    ///
    /// # Safety
    /// No other thread reads or writes them while the slice lives.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    pub unsafe fn write(&self, range: std::ops::Range<usize>) -> &'a mut [T] {
        assert!(range.start <= range.end && range.end <= self.len);
        // SAFETY: in bounds (checked); the caller rules out any concurrent access.
        unsafe { std::slice::from_raw_parts_mut(self.ptr.add(range.start), range.len()) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `f` with the process's helper, waiting while another test holds it.
    fn with_helper<R>(f: impl Fn(&Duo) -> R) -> R {
        for _ in 0..1000 {
            if let Some(out) = Duo::with(true, |duo| duo.map(&f)) {
                return out;
            }
            std::thread::sleep(std::time::Duration::from_millis(10));
        }
        panic!("the helper thread was never free");
    }

    #[test]
    fn a_panic_on_the_helper_reaches_the_caller_and_the_helper_serves_on() {
        with_helper(|duo| {
            let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                duo.both(&|part| assert!(part == 0, "the helper's part fails"));
            }));
            assert!(caught.is_err(), "the helper's panic was lost");
            let ran = [AtomicBool::new(false), AtomicBool::new(false)];
            duo.both(&|part| ran[part].store(true, Ordering::Relaxed));
            assert!(
                ran.iter().all(|r| r.load(Ordering::Relaxed)),
                "the helper stopped"
            );
        });
        // The session ended with the panic behind it: the next one gets the helper.
        with_helper(|_| ());
        // A panic out of a whole session lets the helper go too, and the next one has it.
        let escaped = std::panic::catch_unwind(|| with_helper(|_| panic!("a solve fails")));
        assert!(escaped.is_err());
        with_helper(|duo| {
            let ran = [AtomicBool::new(false), AtomicBool::new(false)];
            duo.both(&|part| ran[part].store(true, Ordering::Relaxed));
            assert!(
                ran.iter().all(|r| r.load(Ordering::Relaxed)),
                "the helper stopped"
            );
            assert!(duo.active.load(Ordering::Acquire));
        });
    }

    #[test]
    fn both_parts_run_every_time_and_the_caller_sees_their_writes() {
        let mut v = vec![0usize; 2000];
        let v = std::sync::Mutex::new(&mut v);
        with_helper(|duo| {
            let mut v = v.lock().expect("one user");
            v.fill(0);
            for round in 1..=500 {
                let shared = Shared::new(&mut v[..]);
                duo.both(&|part| {
                    // SAFETY: the parts write disjoint halves.
                    let mine = unsafe { shared.write(part * 1000..(part + 1) * 1000) };
                    mine.iter_mut().for_each(|x| *x += round);
                });
                assert!(
                    v.iter().all(|&x| x == round * (round + 1) / 2),
                    "round {round}"
                );
            }
        });
    }
}
