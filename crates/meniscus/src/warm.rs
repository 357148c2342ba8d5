//! Keeping the thread pool's idle workers awake while a run steps.
//!
//! A step is about fifteen parallel loops and three banded passes with short serial parts in
//! between (ghost copies, the per-interface stress's few runs of particles, the last band of a
//! pass). Between two loops an idle rayon worker spins for 32 rounds and then sleeps on a
//! futex; the next loop must wake it, and on this project's KVM machine a wake-up takes about
//! 50 µs (`perf sched` at nx = 121 on 2 threads: ~5 sleeps per step and worker, 80 ms of
//! wake-up delay in 310 steps of ~1.3 s). [`WarmPool`] parks one job on each other worker
//! that keeps taking the pool's work (`rayon::yield_now`) while the run steps, so that those
//! workers do not sleep in between, as an OpenMP runtime's active wait policy does. Which
//! thread runs which piece of work changes no result (the passes' sums have a fixed order),
//! so the results stay independent of the thread count.
//!
//! It belongs with the thread set-up of the program, not with the engine: how long a wake-up
//! takes is a property of the machine, and the engine's results do not depend on it.

use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// A polling job ends after this long without work: longer than any serial part of a step
/// (they are below 0.5 ms at nx = 121), short enough that a job that ended up nested inside
/// another piece of work (another run sharing the pool) delays that work only a little.
const MAX_IDLE: Duration = Duration::from_millis(1);

thread_local! {
    /// This thread runs a polling job (one is enough per thread).
    static POLLING: Cell<bool> = const { Cell::new(false) };
}

/// While alive and armed, the current pool's other workers wait for work by polling instead
/// of sleeping. Does nothing outside a pool or in a pool of one thread.
pub struct WarmPool(Option<Warm>);

struct Warm {
    owner: usize,
    threads: usize,
    stop: Arc<AtomicBool>,
    /// Polling jobs spawned and not yet ended.
    live: Arc<AtomicUsize>,
}

impl WarmPool {
    /// A warm pool for runs on the current worker; call [`WarmPool::arm`] before each step.
    pub fn new() -> Self {
        let (Some(owner), threads) = (rayon::current_thread_index(), rayon::current_num_threads())
        else {
            return Self(None);
        };
        if threads < 2 {
            return Self(None);
        }
        Self(Some(Warm {
            owner,
            threads,
            stop: Arc::new(AtomicBool::new(false)),
            live: Arc::new(AtomicUsize::new(0)),
        }))
    }

    /// Spawns polling jobs until there is one per other worker (those that ended, idle for
    /// [`MAX_IDLE`] during output for instance, are replaced).
    pub fn arm(&self) {
        let Some(w) = &self.0 else { return };
        while w.live.load(Ordering::Acquire) < w.threads - 1 {
            w.live.fetch_add(1, Ordering::AcqRel);
            let (stop, live, owner) = (w.stop.clone(), w.live.clone(), w.owner);
            rayon::spawn(move || {
                // Not on the run's own thread (it may pop this job while it waits inside a
                // join, and must go back to the run), nor inside another polling job.
                if rayon::current_thread_index() != Some(owner) && !POLLING.get() {
                    POLLING.set(true);
                    let mut idle_since: Option<Instant> = None;
                    while !stop.load(Ordering::Relaxed) {
                        if rayon::yield_now() == Some(rayon::Yield::Executed) {
                            idle_since = None;
                        } else if idle_since.get_or_insert_with(Instant::now).elapsed() > MAX_IDLE {
                            break;
                        } else {
                            // nothing to take: let other processes of the machine run
                            std::thread::yield_now();
                        }
                    }
                    POLLING.set(false);
                }
                live.fetch_sub(1, Ordering::AcqRel);
            });
        }
    }
}

/// Hooks for [`sph::Simulation::run`] without a host, keeping the pool warm while it steps:
/// armed when the set-up is done and after each step, that is before every step.
pub struct WarmRun(WarmPool);

impl WarmRun {
    /// For runs on the current worker (see [`WarmPool::new`]).
    pub fn new() -> Self {
        Self(WarmPool::new())
    }
}

impl Default for WarmRun {
    fn default() -> Self {
        Self::new()
    }
}

impl sph::Hooks for WarmRun {
    fn eval(
        &mut self,
        field: sph::FieldId,
        view: &sph::View,
        out: &mut [f64],
    ) -> Result<(), String> {
        sph::NoHooks.eval(field, view, out)
    }
    fn setup_done(&mut self, _: &sph::Simulation) -> sph::Result<sph::Control> {
        self.0.arm();
        Ok(sph::Control::Continue)
    }
    fn end_of_step(&mut self, _: &sph::Simulation) -> sph::Result<sph::Control> {
        self.0.arm();
        Ok(sph::Control::Continue)
    }
}

impl Default for WarmPool {
    fn default() -> Self {
        Self::new()
    }
}

impl Drop for WarmPool {
    fn drop(&mut self) {
        if let Some(w) = &self.0 {
            w.stop.store(true, Ordering::Relaxed);
        }
    }
}
