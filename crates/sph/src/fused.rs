//! The fused multiphase path: when every interacting pair uses quintic-kernel multiphase
//! styles (rhosum/multiphase, colorgradient, taitwater/multiphase, surfacetension,
//! heatconduction/multiphase) with one cutoff per pair — every multiphase example of the
//! reference — the kernel is evaluated once per pair and step.
//!
//! Each pair is evaluated once, from one of its two rows (see [`FusedScratch`] for the half
//! rows and the bands that keep the sums' order independent of the thread count). Pass A
//! (density) tests each forward candidate, and for the pairs within `h` computes `W` (summed
//! into both densities) and `F = W'/r`, which it stores in the row's F slots. Passes B
//! (colour gradient) and C (forces) then read the compact `(j, F)` rows, add each pair's
//! term to both particles and never evaluate a square root or a kernel. The equations are
//! those of [`crate::physics`]; the results equal the general passes' to round-off.

use crate::forcefield::TaitType;
use crate::neighbors::{row_blocks, NeighborList};
use crate::particles::Particles;
use crate::physics::surface::{self, Sym3};
use crate::physics::{eos, Clamp};
use glam::DVec3;
use rayon::prelude::*;

/// The per-type-pair coefficients the fused passes read (one small table entry).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FusedPair {
    /// h² (0 = no interaction).
    pub h2: f64,
    /// 1/h (1e300 when the pair does not interact, so that s = 3r/h lies beyond the support).
    pub inv_h: f64,
    /// W normalisation C_d/h^d of the density sum (0 when the pair is not summed).
    pub w_norm: f64,
    /// F normalisation 9 C_d/h^(d+2) (F = norm · g(s)/s, s = 3r/h).
    pub f_norm: f64,
    /// The pair enters the density sum.
    pub rho: bool,
    /// Colour-gradient α (0 = none).
    pub alpha: f64,
    /// taitwater/multiphase viscosity, if the pair has that term.
    pub eta: Option<f64>,
    /// Surface stress term present.
    pub surface: bool,
    /// Conduction k and clamp, if present.
    pub heat: Option<(f64, Option<Clamp>)>,
    /// Which side pushes with the other's pressure in the multiphase term (see
    /// [`crate::forcefield::PairEntry::mirror`]).
    pub mirror: u8,
}

/// Per-particle and per-pair storage of the fused passes, reused between steps.
///
/// Each pair is evaluated once, from the side of its lower index (Newton's third law), and
/// its contribution is added to both particles. Pairs with a ghost are evaluated from the
/// owned side only, as before (the ghost's owner has the pair with the ghost's image in its
/// own row). For that, the rows of the neighbour list are laid out once per rebuild
/// (`layout`): each row holds first its *forward* candidates (owned j > i and every ghost),
/// then its *backward* ones (owned j < i, whose pair is evaluated in row j). The owned
/// particles are cut into consecutive *bands* such that the forward owned neighbours of a
/// band lie in that band or the next; the bands of one parity then write disjoint windows
/// (band b writes bands b and b+1), so the even bands run in parallel, and each odd band
/// as soon as its two even neighbours are done ([`run_bands`]).
/// Every particle receives its contributions in an order fixed by the list alone (band by
/// band, row by row), whatever the thread count.
#[derive(Clone, Debug, Default)]
pub struct FusedScratch {
    /// Pairs within h of the forward candidates of owned particle i: the first `count[i]`
    /// entries of its neighbour-list row (pass A moves them to the front of the row).
    pub count: Vec<u32>,
    /// Forward candidates of each owned particle (the front of its row, see [`layout`]).
    half: Vec<u32>,
    /// `hoff[i]..hoff[i + 1]` indexes `f` for the forward candidates of owned particle i.
    hoff: Vec<u32>,
    /// Per owned particle: 1 + its largest forward owned neighbour (0 if none), for the bands.
    reach: Vec<u32>,
    /// First particle of each band, and n at the end.
    bands: Vec<usize>,
    /// The list generation the layout was derived from.
    generation: u64,
    /// F = W'/r of each forward pair within h (the first `count[i]` of row i's slots).
    pub f: Vec<f64>,
    /// Density sums Σ_j W_ij of the owned particles while pass A adds them up.
    acc: Vec<f64>,
    /// V = m/ρ.
    pub vol: Vec<f64>,
    /// Pressure from the Tait EOS.
    pub p: Vec<f64>,
    /// Surface stress.
    pub stress: Vec<Sym3>,
    /// Whether each particle's stress is non-zero (most are zero: away from interfaces).
    stressed: Vec<bool>,
    /// The list generation since which `stressed` is false outside the active particles
    /// ([`mark_stressed_sparse`]).
    stressed_gen: u64,
    /// Whether an owned particle has a particle of another type among its list candidates
    /// (within the list range, h + skin: `layout`); the others have no other type within h
    /// and are inside one phase.
    pub mixed: Vec<bool>,
    /// Position and type packed per particle (pass A).
    xk: Vec<[f64; 4]>,
    /// inv_h, w_norm, f_norm, h² per type pair (pass A).
    small: Vec<[f64; 4]>,
    /// Per type: all its pairs have the same four numbers of `small` (pass A).
    uniform: Vec<bool>,
    /// Per band of pass A: the rejected candidates of the row being partitioned, kept
    /// between steps so that the step loop does not allocate.
    row_bufs: Vec<Vec<u32>>,
}

/// Quintic spline with support 1 in s = 3q ∈ [0, 3): returns (w(s), g(s)/s) without
/// branches, where g = dw/ds: `w = a⁵ − 6b⁵ + 15c⁵`, `g = −5a⁴ + 30b⁴ − 75c⁴`,
/// a = (3−s)₊, b = (2−s)₊, c = (1−s)₊.
#[inline(always)]
fn quintic(s: f64) -> (f64, f64) {
    let a = (3.0 - s).max(0.0);
    let b = (2.0 - s).max(0.0);
    let c = (1.0 - s).max(0.0);
    let (a2, b2, c2) = (a * a, b * b, c * c);
    let (a4, b4, c4) = (a2 * a2, b2 * b2, c2 * c2);
    let w = a4 * a - 6.0 * (b4 * b) + 15.0 * (c4 * c);
    // g/s: the s < 1 branch is written as its exact polynomial −50s³ + 120s² − 120 so that
    // coincident particles (s → 0) get the finite limit −120.
    let inner = (-50.0 * s + 120.0) * s * s - 120.0;
    let g = -5.0 * a4 + 30.0 * b4 - 75.0 * c4;
    let outer = g / s.max(1.0);
    (w, if s < 1.0 { inner } else { outer })
}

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
fn layout(n: usize, kind: &[u32], nl: &mut NeighborList, s: &mut FusedScratch) {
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
struct Shared<T>(*mut T, usize);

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
    fn new(data: &mut [T]) -> Self {
        Self(data.as_mut_ptr(), data.len())
    }

    /// `data[a..b]`.
    ///
    /// # Safety
    /// No other reference to `data[a..b]` may be alive while the slice is.
    #[allow(clippy::mut_from_ref)]
    unsafe fn slice<'a>(&self, a: usize, b: usize) -> &'a mut [T] {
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
fn run_bands(nb: usize, band: &(impl Fn(usize) + Sync)) {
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

/// Pass A: ρ of owned particles (those whose self pair sums density) and the compact rows.
/// Each pair of a forward candidate is evaluated once: `W_ij` goes to both density sums
/// (`ρ_i = m_i Σ_j W_ij`, the self pair included), and for the pairs within h `F = W'/r` is
/// stored in the row's F slots; the forward part of each row is reordered so that its pairs
/// within h come first (in candidate order), the other forward candidates after them (in
/// reverse order for rows of one kernel block), and the backward part is left as it is. The row still holds every candidate, so the list
/// stays valid until its next rebuild.
pub fn density_and_pairs(
    table: &[FusedPair],
    nt1: usize,
    sum_rho: bool,
    p: &mut Particles,
    nl: &mut NeighborList,
    s: &mut FusedScratch,
) {
    let n = p.n_local();
    if s.generation != nl.generation || s.half.len() != n || s.hoff.len() != n + 1 {
        layout(n, &p.kind, nl, s);
        s.generation = nl.generation;
    }
    s.count.resize(n, 0);
    s.acc.resize(n, 0.0);
    let (x, mass, kind) = (&p.x, &p.mass, &p.kind);
    s.xk.resize(x.len(), [0.0; 4]);
    s.xk.par_iter_mut()
        .zip(x.par_iter().zip(kind.par_iter()))
        .for_each(|(o, (p, &k))| *o = [p.x, p.y, p.z, f64::from_bits(k as u64)]);
    s.small.clear();
    s.small
        .extend(table.iter().map(|e| [e.inv_h, e.w_norm, e.f_norm, e.h2]));
    // Types whose pairs with every type (1..) have the same four numbers (one cutoff, all
    // summed: the reference's multiphase examples) need no table lookup per candidate.
    s.uniform.clear();
    s.uniform.extend((0..nt1).map(|ti| {
        let row = &s.small[ti * nt1..(ti + 1) * nt1];
        row.iter().skip(1).all(|e| *e == row[ti])
    }));
    let FusedScratch {
        count,
        half,
        hoff,
        bands,
        f,
        acc,
        xk,
        small,
        uniform,
        row_bufs,
        ..
    } = s;
    let nb = bands.len() - 1;
    row_bufs.resize_with(nb, Default::default);
    let offsets = &nl.offsets;
    let wide = kernel_block_dispatch();
    let (xk, small, uniform, half, hoff, bands) =
        (&*xk, &*small, &*uniform, &*half, &*hoff, &*bands);
    let (rows_s, f_s, cnt_s) = (
        Shared::new(&mut nl.neighbors),
        Shared::new(&mut f[..]),
        Shared::new(&mut count[..]),
    );
    let (acc_s, rho_s, rej_s) = (
        Shared::new(&mut acc[..]),
        Shared::new(&mut p.rho[..n]),
        Shared::new(&mut row_bufs[..]),
    );
    run_bands(nb, &|b| {
        let parity = b % 2;
        let (lo, mid, hi) = (bands[b], bands[b + 1], bands[(b + 2).min(nb)]);
        // SAFETY: band b alone holds its rows, F slots, counts and row buffer, and while
        // it runs no other band holds its window [lo, hi) (`run_bands`)
        let (rows, frows, cnt, rej, acc, rho) = unsafe {
            (
                rows_s.slice(offsets[lo] as usize, offsets[mid] as usize),
                f_s.slice(hoff[lo] as usize, hoff[mid] as usize),
                cnt_s.slice(lo, mid),
                &mut rej_s.slice(b, b + 1)[0],
                acc_s.slice(lo, hi),
                rho_s.slice(lo, hi),
            )
        };
        if parity == 0 {
            // the even bands' windows cover every particle: the sums start here
            acc.fill(0.0);
        }
        let (row_base, f_base) = (offsets[lo] as usize, hoff[lo] as usize);
        let mut blk = Block::default();
        for i in lo..mid {
            let ti = kind[i] as usize;
            let tab = &small[ti * nt1..(ti + 1) * nt1];
            let [xi, yi, zi, _] = xk[i];
            let len = half[i] as usize;
            let r0 = offsets[i] as usize - row_base;
            let f0 = hoff[i] as usize - f_base;
            let (jrow, frow) = (&mut rows[r0..r0 + len], &mut frows[f0..f0 + len]);
            // rows of one block partition in place; longer ones through `rej`
            let single = len <= BLOCK;
            if !single {
                rej.resize(len, 0);
            }
            let (mut front, mut rejected) = (0, 0);
            let mut wsum = 66.0 * tab[ti][1];
            let uniform = uniform[ti].then_some(tab[ti]);
            let h2_all = uniform.map_or(0.0, |u| u[3]);
            // The forward candidates in blocks of BLOCK: gather (positions, type-pair
            // numbers), then the kernel over the block with no gathers and no branches,
            // so that it runs in SIMD lanes, then the density sums (i's in a register,
            // j's in its window, both in candidate order) and the partition by the
            // accept bit. Beyond h (s ≥ 3) the quintic gives w = g = 0, and pairs that
            // do not interact have inv_h = 1e300 and h² = 0. The partition writes only
            // slots already gathered, so it works in place.
            let mut start = 0;
            while start < len {
                let m = (len - start).min(BLOCK);
                if uniform.is_some() {
                    // one cutoff and normalisation for every pair: only r² per candidate
                    for q in 0..m {
                        let j = jrow[start + q];
                        let [xj, yj, zj, _] = xk[j as usize];
                        let (dx, dy, dz) = (xi - xj, yi - yj, zi - zj);
                        blk.j[q] = j;
                        blk.r2[q] = dx * dx + dy * dy + dz * dz;
                    }
                } else {
                    for q in 0..m {
                        let j = jrow[start + q];
                        let [xj, yj, zj, kj] = xk[j as usize];
                        let (dx, dy, dz) = (xi - xj, yi - yj, zi - zj);
                        // the type travels as the bits of the fourth number
                        let kj = kj.to_bits() as usize;
                        let [ih, wnorm, fnorm, h2] = tab[kj];
                        blk.j[q] = j;
                        blk.r2[q] = dx * dx + dy * dy + dz * dz;
                        blk.ih[q] = ih;
                        blk.w[q] = wnorm;
                        blk.f[q] = fnorm;
                        blk.h2[q] = h2;
                    }
                }
                let mp = blk.pad(m);
                wide(&mut blk, mp, uniform);
                for q in 0..m {
                    let (j, w) = (blk.j[q], blk.w[q]);
                    wsum += w;
                    // branch-free partition: j goes to the front of the row and to the
                    // rejected list, and the accept bit says which of the two advances
                    let h2 = if uniform.is_some() { h2_all } else { blk.h2[q] };
                    let accept = blk.r2[q] < h2;
                    jrow[front] = j;
                    frow[front] = blk.f[q];
                    if single {
                        // the whole row is in the block: rejected candidates fill the row
                        // from its end (slots between the two ends are rewritten later)
                        jrow[len - 1 - rejected] = j;
                    } else {
                        rej[rejected] = j;
                    }
                    if (j as usize) < n {
                        // W_ji = W_ij; the band's window holds j (see `layout`)
                        acc[j as usize - lo] += w;
                    }
                    front += accept as usize;
                    rejected += (!accept) as usize;
                }
                start += m;
            }
            if !single {
                jrow[front..].copy_from_slice(&rej[..rejected]);
            }
            cnt[i - lo] = front as u32;
            acc[i - lo] += wsum;
        }
        // Sums that are complete: band 0 after itself; after odd band b, bands b and b+1
        // (b+1's own rows ran in the even phase).
        let done = match (parity, b) {
            (0, 0) => mid,
            (0, _) => lo,
            _ => hi,
        };
        if sum_rho {
            for i in lo..done {
                if table[kind[i] as usize * (nt1 + 1)].rho {
                    rho[i - lo] = mass[i] * acc[i - lo];
                }
            }
        }
    });
}

/// The pairs within h of one owned particle with their F, after pass A, for the few
/// particles that need their whole row (the per-interface stress at interfaces and walls);
/// reused from particle to particle.
#[derive(Default)]
pub struct RowPairs {
    /// `(j, F_ij)`: the forward pairs (F from the slots), then the backward ones.
    pub pairs: Vec<(usize, f64)>,
    blk: Box<Block>,
}

impl RowPairs {
    /// Fills `pairs` for owned particle `i`. The backward candidates (owned j < i, whose F
    /// sits in row j) are evaluated again, in one SIMD kernel block as in pass A, which gives
    /// the bits pass A gave (the same operations on the same numbers: r² of −d is r² of d).
    pub fn fill(&mut self, nt1: usize, nl: &NeighborList, s: &FusedScratch, i: usize) {
        self.pairs.clear();
        let start = nl.offsets[i] as usize;
        let (cnt, len) = (s.count[i] as usize, s.half[i] as usize);
        let f0 = s.hoff[i] as usize;
        self.pairs
            .extend((0..cnt).map(|k| (nl.neighbors[start + k] as usize, s.f[f0 + k])));
        let [xi, yi, zi, ki] = s.xk[i];
        let tab = &s.small[ki.to_bits() as usize * nt1..][..nt1];
        let wide = kernel_block_dispatch();
        let blk = &mut *self.blk;
        for cand in nl.neighbors[start + len..nl.offsets[i + 1] as usize].chunks(BLOCK) {
            let m = cand.len();
            for (q, &j) in cand.iter().enumerate() {
                let [xj, yj, zj, kj] = s.xk[j as usize];
                let (dx, dy, dz) = (xi - xj, yi - yj, zi - zj);
                let [ih, _, fnorm, h2] = tab[kj.to_bits() as usize];
                blk.r2[q] = dx * dx + dy * dy + dz * dz;
                blk.ih[q] = ih;
                blk.w[q] = 0.0;
                blk.f[q] = fnorm;
                blk.h2[q] = h2;
            }
            let mp = blk.pad(m);
            wide(blk, mp, None);
            for (q, &j) in cand.iter().enumerate() {
                if blk.r2[q] < blk.h2[q] {
                    self.pairs.push((j as usize, blk.f[q]));
                }
            }
        }
    }
}

/// Candidates per kernel block of pass A.
const BLOCK: usize = 64;

/// Lanes of the widest kernel block (AVX2: four f64), to which blocks are padded.
const LANES: usize = 4;

/// One block of candidates of pass A: inputs r², 1/h, W and F normalisations, h²; the
/// kernel overwrites the normalisations with `norm·w(s)` and `norm·g(s)/s`.
struct Block {
    j: [u32; BLOCK],
    r2: [f64; BLOCK],
    ih: [f64; BLOCK],
    w: [f64; BLOCK],
    f: [f64; BLOCK],
    h2: [f64; BLOCK],
}

impl Block {
    /// Pads the first `m` candidates to whole SIMD vectors and returns the padded count: a
    /// row has 18 forward candidates on average, and the scalar remainder (sqrt, division)
    /// would cost as much as the vectors. The padding lanes (s = 0, norms 0) give w = f = 0
    /// and are never read.
    fn pad(&mut self, m: usize) -> usize {
        let mp = m.next_multiple_of(LANES).min(BLOCK);
        for q in m..mp {
            self.r2[q] = 0.0;
            self.ih[q] = 0.0;
            self.w[q] = 0.0;
            self.f[q] = 0.0;
        }
        mp
    }
}

impl Default for Block {
    fn default() -> Self {
        Block {
            j: [0; BLOCK],
            r2: [0.0; BLOCK],
            ih: [0.0; BLOCK],
            w: [0.0; BLOCK],
            f: [0.0; BLOCK],
            h2: [0.0; BLOCK],
        }
    }
}

/// `w ← w·w(s)`, `f ← f·g(s)/s` with `s = 3√r²/h` for the first `m` candidates, with the
/// numbers of each candidate or, for `uniform = Some([1/h, w norm, F norm, h²])`, the same for
/// all; the loop has no branch and no gather, so that the compiler vectorises it (sqrt and
/// division are correctly rounded in every lane width, and no operation is fused, so every
/// version gives the same bits).
#[inline(always)]
fn kernel_block(b: &mut Block, m: usize, uniform: Option<[f64; 4]>) {
    let m = m.min(BLOCK);
    match uniform {
        Some([ih, wnorm, fnorm, _]) => {
            for q in 0..m {
                let (w, gs) = quintic(3.0 * b.r2[q].sqrt() * ih);
                b.w[q] = wnorm * w;
                b.f[q] = fnorm * gs;
            }
        }
        None => {
            for q in 0..m {
                let (w, gs) = quintic(3.0 * b.r2[q].sqrt() * b.ih[q]);
                b.w[q] *= w;
                b.f[q] *= gs;
            }
        }
    }
}

/// The kernel block compiled for AVX2 (4 lanes instead of SSE2's 2).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn kernel_block_avx2(b: &mut Block, m: usize, uniform: Option<[f64; 4]>) {
    kernel_block(b, m, uniform)
}

/// The kernel block's signature.
type KernelBlock = fn(&mut Block, usize, Option<[f64; 4]>);

/// The widest kernel block this CPU runs (AVX-512 was measured slower than AVX2 here:
/// 1.94–2.01 s against 1.69–1.77 s for the same 200 steps).
fn kernel_block_dispatch() -> KernelBlock {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return |b, m, u| unsafe { kernel_block_avx2(b, m, u) };
    }
    kernel_block
}

/// Per-particle V, p and (after pass B) the surface stress, for owned and ghost particles.
pub fn prepare(types: &[Option<TaitType>], p: &Particles, s: &mut FusedScratch) {
    let n = p.n_total();
    s.vol.resize(n, 0.0);
    s.p.resize(n, 0.0);
    s.vol
        .par_iter_mut()
        .zip(s.p.par_iter_mut())
        .enumerate()
        .for_each(|(i, (v, pr))| {
            let rho = p.rho[i];
            *v = p.mass[i] / rho;
            *pr = match types[p.kind[i] as usize] {
                Some(t) => eos::tait_multiphase(rho, t.rho0, t.c0, t.gamma, t.pb),
                None => 0.0,
            };
        });
}

/// The surface stress of every particle (after the colour gradient reached the ghosts).
pub fn stresses(dim: usize, p: &Particles, s: &mut FusedScratch) {
    let n = p.n_total();
    s.stress.resize(n, Sym3::default());
    s.stress
        .par_iter_mut()
        .enumerate()
        .for_each(|(i, o)| *o = surface::stress(p.colour[i], dim));
}

/// Pass B: colour gradient `c_i = Σ_j −α σ_i/σ_j² F r_ij` (σ = 1/V) from the compact rows,
/// each pair evaluated once (in its forward row) for both particles.
pub fn colour(
    table: &[FusedPair],
    nt1: usize,
    p: &mut Particles,
    nl: &mut NeighborList,
    s: &mut FusedScratch,
) {
    let n = p.n_local();
    let (x, kind) = (&p.x, &p.kind);
    let FusedScratch {
        count,
        hoff,
        bands,
        f,
        vol,
        ..
    } = s;
    let offsets = &nl.offsets;
    let nb = bands.len() - 1;
    let (rows_s, f_s) = (Shared::new(&mut nl.neighbors), Shared::new(&mut f[..]));
    let col_s = Shared::new(&mut p.colour[..n]);
    run_bands(nb, &|b| {
        let parity = b % 2;
        let (lo, mid, hi) = (bands[b], bands[b + 1], bands[(b + 2).min(nb)]);
        // SAFETY: band b alone holds its rows and F slots, and while it runs no other
        // band holds its window [lo, hi) (`run_bands`)
        let (rows, frows, col) = unsafe {
            (
                rows_s.slice(offsets[lo] as usize, offsets[mid] as usize),
                f_s.slice(hoff[lo] as usize, hoff[mid] as usize),
                col_s.slice(lo, hi),
            )
        };
        if parity == 0 {
            col.fill(DVec3::ZERO);
        }
        let (row_base, f_base) = (offsets[lo] as usize, hoff[lo] as usize);
        for i in lo..mid {
            let ti = kind[i] as usize;
            let row = &table[ti * nt1..(ti + 1) * nt1];
            let r0 = offsets[i] as usize - row_base;
            let f0 = hoff[i] as usize - f_base;
            let vi = vol[i];
            let inv_vol_i = 1.0 / vi;
            let xi = x[i];
            let mut acc = DVec3::ZERO;
            for k in 0..count[i] as usize {
                let j = rows[r0 + k] as usize;
                let alpha = row[kind[j] as usize].alpha;
                if alpha == 0.0 {
                    continue;
                }
                // σ_i/σ_j² = V_j²/V_i, and for j: σ_j/σ_i² = V_i²/V_j with r_ji = −r_ij
                let (vj, fk, d) = (vol[j], frows[f0 + k], xi - x[j]);
                acc += (-alpha * vj * vj * inv_vol_i * fk) * d;
                if j < n {
                    col[j - lo] -= (-alpha * vi * vi / vj * fk) * d;
                }
            }
            col[i - lo] += acc;
        }
    });
}

/// [`mark_stressed`] when only the owned particles `active` can have a non-zero stress (the
/// others' stresses are zero since list generation `gen`), and ghost `n + k` has the stress
/// of `src[k]`: marks those and leaves the other marks false, without reading every stress.
pub fn mark_stressed_sparse(s: &mut FusedScratch, n: usize, active: &[u32], src: &[u32], gen: u64) {
    let FusedScratch {
        stress,
        stressed,
        stressed_gen,
        ..
    } = s;
    if stressed.len() != stress.len() || *stressed_gen != gen {
        stressed.clear();
        stressed.resize(stress.len(), false);
        *stressed_gen = gen;
    }
    for &i in active {
        stressed[i as usize] = stress[i as usize].0.iter().any(|&c| c != 0.0);
    }
    for (k, &j) in src.iter().enumerate() {
        stressed[n + k] = stressed[j as usize];
    }
}

/// Marks the particles whose surface stress is non-zero (after the stresses reached the
/// ghosts), so that pass C skips the zero ones.
pub fn mark_stressed(s: &mut FusedScratch) {
    let FusedScratch {
        stress, stressed, ..
    } = s;
    stressed.resize(stress.len(), false);
    stressed
        .par_iter_mut()
        .zip(stress.par_iter())
        .for_each(|(m, t)| *m = t.0.iter().any(|&c| c != 0.0));
}

/// What pass C reads of every particle (owned and ghost), each slice cut to the same
/// length, so that one bounds check on a neighbour index covers every load.
struct ForceInputs<'a> {
    x: &'a [DVec3],
    vest: &'a [DVec3],
    rho: &'a [f64],
    mass: &'a [f64],
    e: &'a [f64],
    cv: &'a [f64],
    kind: &'a [u32],
    vol: &'a [f64],
    press: &'a [f64],
    stress: &'a [Sym3],
    stressed: &'a [bool],
}

/// Pass C: forces (and de for conduction) of owned particles from the compact rows, each
/// pair evaluated once (in its forward row) and added to i and, with the opposite sign
/// (the pair forces are antisymmetric), to j. Needs [`mark_stressed`] after the last change
/// of the stresses.
pub fn forces(
    table: &[FusedPair],
    nt1: usize,
    p: &mut Particles,
    nl: &mut NeighborList,
    s: &mut FusedScratch,
) {
    let n = p.n_local();
    let m = p.x.len();
    let has_heat = table.iter().any(|t| t.heat.is_some());
    let FusedScratch {
        count,
        hoff,
        bands,
        f,
        vol,
        p: press,
        stress,
        stressed,
        ..
    } = s;
    // without surface terms no stress was computed: zero stresses, none marked
    if stress.len() < m {
        stress.resize(m, Sym3::default());
    }
    if stressed.len() < m {
        stressed.resize(m, false);
    }
    let inp = ForceInputs {
        x: &p.x[..m],
        vest: &p.vest[..m],
        rho: &p.rho[..m],
        mass: &p.mass[..m],
        e: &p.e[..m],
        cv: &p.cv[..m],
        kind: &p.kind[..m],
        vol: &vol[..m],
        press: &press[..m],
        stress: &stress[..m],
        stressed: &stressed[..m],
    };
    let inp = &inp;
    let (count, hoff, bands) = (&*count, &*hoff, &*bands);
    let offsets = &nl.offsets;
    let nb = bands.len() - 1;
    let (rows_s, f_s) = (Shared::new(&mut nl.neighbors), Shared::new(&mut f[..]));
    let (fw_s, de_s, drho_s) = (
        Shared::new(&mut p.f[..n]),
        Shared::new(&mut p.de[..n]),
        Shared::new(&mut p.drho[..n]),
    );
    run_bands(nb, &|b| {
        let parity = b % 2;
        let (lo, mid, hi) = (bands[b], bands[b + 1], bands[(b + 2).min(nb)]);
        // SAFETY: band b alone holds its rows and F slots, and while it runs no other
        // band holds its window [lo, hi) (`run_bands`)
        let (rows, frows, fw, dew, drho) = unsafe {
            (
                rows_s.slice(offsets[lo] as usize, offsets[mid] as usize),
                f_s.slice(hoff[lo] as usize, hoff[mid] as usize),
                fw_s.slice(lo, hi),
                de_s.slice(lo, hi),
                drho_s.slice(lo, hi),
            )
        };
        if parity == 0 {
            // the even bands' windows cover every particle: the sums start here
            fw.fill(DVec3::ZERO);
            dew.fill(0.0);
            drho.fill(0.0);
        }
        let band = BandRows {
            lo,
            mid,
            n,
            offsets,
            hoff,
            count,
            rows,
            frows,
        };
        // the loop without the conduction branches when no pair conducts (no other
        // difference: the same operations in the same order)
        if has_heat {
            force_band::<true>(table, nt1, inp, &band, fw, dew);
        } else {
            force_band::<false>(table, nt1, inp, &band, fw, dew);
        }
    });
}

/// The rows of one band of pass C: owned particles `lo..mid`, their compact rows and F.
struct BandRows<'a> {
    lo: usize,
    mid: usize,
    n: usize,
    offsets: &'a [u32],
    hoff: &'a [u32],
    count: &'a [u32],
    rows: &'a [u32],
    frows: &'a [f64],
}

/// Pass C over one band, writing the window `fw`, `dew` that starts at particle `lo`.
#[inline(always)]
fn force_band<const HEAT: bool>(
    table: &[FusedPair],
    nt1: usize,
    c: &ForceInputs,
    band: &BandRows,
    fw: &mut [DVec3],
    dew: &mut [f64],
) {
    let BandRows {
        lo,
        mid,
        n,
        offsets,
        hoff,
        count,
        rows,
        frows,
    } = *band;
    // every slice re-cut to one local length, so that the compiler sees that one test of a
    // neighbour index covers all its loads
    let m = c.x.len();
    let c = &ForceInputs {
        x: &c.x[..m],
        vest: &c.vest[..m],
        rho: &c.rho[..m],
        mass: &c.mass[..m],
        e: &c.e[..m],
        cv: &c.cv[..m],
        kind: &c.kind[..m],
        vol: &c.vol[..m],
        press: &c.press[..m],
        stress: &c.stress[..m],
        stressed: &c.stressed[..m],
    };
    let (row_base, f_base) = (offsets[lo] as usize, hoff[lo] as usize);
    for i in lo..mid {
        let ti = c.kind[i];
        let row = &table[ti as usize * nt1..(ti as usize + 1) * nt1];
        let r0 = offsets[i] as usize - row_base;
        let f0 = hoff[i] as usize - f_base;
        let cnt = count[i] as usize;
        let (jrow, frow) = (&rows[r0..r0 + cnt], &frows[f0..f0 + cnt]);
        let (xi, vi, rho_i, p_i) = (c.x[i], c.vest[i], c.rho[i], c.press[i]);
        let vol_i2 = c.vol[i] * c.vol[i];
        let st_i = c.stressed[i];
        let pi_i = if st_i { c.stress[i] } else { Sym3::default() };
        let t_i = if HEAT { c.e[i] / c.cv[i] } else { 0.0 };
        let mut fi = DVec3::ZERO;
        let mut dei = 0.0;
        for (&j, &fk) in jrow.iter().zip(frow) {
            let j = j as usize;
            let tj = c.kind[j];
            let pe = &row[tj as usize];
            let d = xi - c.x[j];
            let vol_j2 = c.vol[j] * c.vol[j];
            let owned = j < n;
            let mut f = DVec3::ZERO;
            if let Some(eta) = pe.eta {
                // (V_i² + V_j²)[−p̃ F r_ij + η F ṽ_ij], p̃ = (ρ_j p_i + ρ_i p_j)/(ρ_i + ρ_j)
                let rho_j = c.rho[j];
                let p_tilde = match pe.mirror {
                    0 => (rho_j * p_i + rho_i * c.press[j]) / (rho_i + rho_j),
                    // wetting: a mirroring wall pushes with the fluid particle's pressure
                    1 => p_i,
                    _ => c.press[j],
                };
                f = ((vol_i2 + vol_j2) * fk) * (eta * (vi - c.vest[j]) - p_tilde * d);
            }
            if pe.surface {
                // (V_i² Π_i + V_j² Π_j)·∇_i W_ij, ∇_i W_ij = F r_ij; Π is zero for
                // most particles
                let st_j = c.stressed[j];
                if st_i || st_j {
                    let mut t = DVec3::ZERO;
                    if st_i {
                        t += vol_i2 * pi_i.mul(d);
                    }
                    if st_j {
                        t += vol_j2 * c.stress[j].mul(d);
                    }
                    f += fk * t;
                }
            }
            fi += f;
            if owned {
                fw[j - lo] -= f;
            }
            if HEAT {
                if let Some((kc, clamp)) = pe.heat {
                    // not antisymmetric (clamp, m_j): both sides evaluated
                    let t_j = c.e[j] / c.cv[j];
                    dei += crate::physics::heat::conduction_multiphase(
                        c.mass[j], rho_i, c.rho[j], kc, t_i, t_j, ti, tj, clamp, fk,
                    );
                    if owned {
                        dew[j - lo] += crate::physics::heat::conduction_multiphase(
                            c.mass[i], c.rho[j], rho_i, kc, t_j, t_i, tj, ti, clamp, fk,
                        );
                    }
                }
            }
        }
        fw[i - lo] += fi;
        dew[i - lo] += dei;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AVX2 kernel block gives the same bits as the portable one, with per-candidate
    /// numbers and with the uniform ones, for distances inside and beyond the support and
    /// coincident particles.
    #[test]
    fn simd_kernel_block_matches_portable_bit_for_bit() {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let h = 0.03_f64;
            let fill = |b: &mut Block| {
                for q in 0..BLOCK {
                    let r = h * (q as f64 / 40.0) * (1.0 + 1e-3 * (q as f64 * 1.7).sin());
                    b.r2[q] = r * r;
                    b.ih[q] = if q % 7 == 3 { 1e300 } else { 1.0 / h };
                    b.w[q] = 1.0 + q as f64;
                    b.f[q] = 2.0 - q as f64;
                }
            };
            for uniform in [None, Some([1.0 / h, 3.0, -5.0, h * h])] {
                for m in [1, 5, 37, BLOCK] {
                    let (mut a, mut b) = (Block::default(), Block::default());
                    fill(&mut a);
                    fill(&mut b);
                    kernel_block(&mut a, m, uniform);
                    // SAFETY: AVX2 checked above.
                    unsafe { kernel_block_avx2(&mut b, m, uniform) };
                    for q in 0..BLOCK {
                        assert_eq!(a.w[q].to_bits(), b.w[q].to_bits(), "w[{q}], m = {m}");
                        assert_eq!(a.f[q].to_bits(), b.f[q].to_bits(), "f[{q}], m = {m}");
                    }
                }
            }
        }
    }
}
