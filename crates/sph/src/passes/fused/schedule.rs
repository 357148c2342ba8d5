//! The schedule of the fused passes: the half rows of the neighbour list, the bands of
//! owned particles, and the data-flow order in which the bands run (see
//! [`super::FusedScratch`]).

use super::FusedScratch;
use crate::neighbors::{row_blocks, NeighborList};
use rayon::prelude::*;

/// Smallest band of [`layout`] (bands are otherwise as long as the forward reach of a row).
const MIN_BAND: usize = 32;

/// Rows laid out per chunk of this many particles in [`layout`].
const LAYOUT_CHUNK: usize = 512;

/// Derives the half rows from a freshly built list: every row is reordered, stably, into
/// its forward candidates (owned j > i, and all ghosts) followed by its backward ones; `hoff`
/// gives the forward candidates their F slots; and the owned particles are cut into bands
/// `[s_b, s_{b+1})` with `s_{b+2} ≥ 1 +` the largest forward owned neighbour of band b, so
/// that band b writes only to bands b and b+1. With particles sorted by cell (the default)
/// a band is about one row (2-D) or slab (3-D) of cells. It also marks the particles with
/// another type among their candidates (`mixed`), once per rebuild instead of per step.
pub(super) fn layout(n: usize, kind: &[u32], nl: &mut NeighborList, s: &mut FusedScratch) {
    s.half.resize(n, 0);
    s.reach.resize(n, 0);
    s.mixed.resize(n, false);
    let offsets = &nl.offsets;
    row_blocks(offsets, LAYOUT_CHUNK, &mut nl.neighbors)
        .into_par_iter()
        .zip(s.half.par_chunks_mut(LAYOUT_CHUNK))
        .zip(s.reach.par_chunks_mut(LAYOUT_CHUNK))
        .zip(s.mixed.par_chunks_mut(LAYOUT_CHUNK))
        .for_each(|((((i0, rows), half), reach), mixed)| {
            let base = offsets[i0] as usize;
            let mut back = Vec::new();
            for i in i0..(i0 + LAYOUT_CHUNK).min(n) {
                let row = &mut rows[offsets[i] as usize - base..offsets[i + 1] as usize - base];
                back.clear();
                let (mut front, mut far) = (0, 0);
                let mut mix = false;
                for k in 0..row.len() {
                    let j = row[k];
                    mix |= kind[j as usize] != kind[i];
                    if j as usize > i {
                        row[front] = j;
                        front += 1;
                        if (j as usize) < n {
                            far = far.max(j + 1);
                        }
                    } else {
                        back.push(j);
                    }
                }
                row[front..].copy_from_slice(&back);
                half[i - i0] = front as u32;
                reach[i - i0] = far;
                mixed[i - i0] = mix;
            }
        });
    s.hoff.clear();
    s.hoff.push(0);
    let mut acc = 0u32;
    for &h in &s.half {
        acc += h;
        s.hoff.push(acc);
    }
    s.f.resize(acc as usize, 0.0);
    s.bands.clear();
    s.bands.push(0);
    if n > 0 {
        let mut cur = MIN_BAND.min(n);
        s.bands.push(cur);
        let mut prev = 0;
        while cur < n {
            let far = s.reach[prev..cur].iter().copied().max().unwrap_or(0) as usize;
            let next = far.max(cur + MIN_BAND).min(n);
            s.bands.push(next);
            (prev, cur) = (cur, next);
        }
    }
}

/// An array the bands of [`run_bands`] write: each band takes, through [`Shared::slice`],
/// the parts that the schedule gives it alone (its rows, its F slots, its window).
pub(super) struct Shared<T>(*mut T, usize);

impl<T> Clone for Shared<T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T> Copy for Shared<T> {}

// SAFETY: the bands touch disjoint parts at any one time (see `run_bands`); the pointer is
// only a way to hand those parts to whichever thread runs the band.
unsafe impl<T: Send> Send for Shared<T> {}
unsafe impl<T: Send> Sync for Shared<T> {}

impl<T> Shared<T> {
    pub(super) fn new(data: &mut [T]) -> Self {
        Self(data.as_mut_ptr(), data.len())
    }

    /// `data[a..b]`.
    ///
    /// # Safety
    /// No other reference to `data[a..b]` may be alive while the slice is.
    #[allow(clippy::mut_from_ref)]
    pub(super) unsafe fn slice<'a>(&self, a: usize, b: usize) -> &'a mut [T] {
        assert!(a <= b && b <= self.1);
        // SAFETY: in bounds (asserted); exclusive by the caller's contract.
        unsafe { std::slice::from_raw_parts_mut(self.0.add(a), b - a) }
    }
}

/// Runs `band(b)` for the `nb` bands in a data-flow order: the even bands in parallel, and
/// each odd band b as soon as the even bands b−1 and b+1 (those that exist) are done, on the
/// thread that finished the second of them. Band b writes the window of bands b and b+1, so
/// the bands running at any one time write disjoint windows, and every particle receives
/// its contributions in the order of the two-phase schedule (its even band, then its odd
/// band), whatever the thread count and the timing: the results do not depend on either.
/// Without the barrier between the phases, no thread waits for the slowest even band.
pub(super) fn run_bands(nb: usize, band: &(impl Fn(usize) + Sync)) {
    use std::sync::atomic::{AtomicU8, AtomicUsize, Ordering};
    // odd band b waits for 1 or 2 even neighbours
    let pending: Vec<AtomicU8> = (0..nb)
        .map(|b| {
            AtomicU8::new(if b % 2 == 1 {
                1 + u8::from(b + 1 < nb)
            } else {
                0
            })
        })
        .collect();
    let pending = &pending;
    let done = &AtomicUsize::new(0);
    rayon::scope(|sc| {
        for b in (0..nb).step_by(2) {
            sc.spawn(move |sc| {
                band(b);
                // AcqRel: the odd band sees both even bands' writes
                let ready = |o: usize| o < nb && pending[o].fetch_sub(1, Ordering::AcqRel) == 1;
                let (lo, hi) = (b.wrapping_sub(1), b + 1);
                let (lo_ready, hi_ready) = (ready(lo), ready(hi));
                if lo_ready && hi_ready {
                    // Where the threads meet, the one that ends the even band between them
                    // would run both odd neighbours in a row while the others wait: offer
                    // one to them (band-end idle on 2 threads at nx = 121: −40 %).
                    sc.spawn(move |_| {
                        band(hi);
                        done.fetch_add(1, Ordering::Release);
                    });
                    band(lo);
                    done.fetch_add(2, Ordering::Release);
                } else {
                    let mut ran = 1;
                    for (o, r) in [(lo, lo_ready), (hi, hi_ready)] {
                        if r {
                            band(o);
                            ran += 1;
                        }
                    }
                    done.fetch_add(ran, Ordering::Release);
                }
            });
        }
        // The scope's own wait would put this thread to sleep while the other threads run
        // the last bands, and waking it costs about 50 µs on this project's VM (see
        // `crate::warm`): take the bands left, then poll until every band is done.
        let mut idle = 0u32;
        while done.load(Ordering::Acquire) < nb {
            if rayon::yield_now() != Some(rayon::Yield::Executed) {
                idle += 1;
                if idle.is_multiple_of(64) {
                    // on a machine with more runnable threads than cores, the thread running
                    // the last band may be waiting for this core
                    std::thread::yield_now();
                } else {
                    std::hint::spin_loop();
                }
            }
        }
    });
}
