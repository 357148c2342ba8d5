//! Pass A of the fused path: the density sums and the compact `(j, F)` rows, and the whole
//! rows of the few particles that need them.

use super::kernel_block::{
    kernel_block_dispatch, uniform_block_dispatch, Block, KernelBlock, UniformBlock, BLOCK,
};
use super::schedule::{layout, run_bands, Shared};
use super::{FusedPair, FusedScratch};
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use rayon::prelude::*;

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
    let uniform_block = uniform_block_dispatch();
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
            let len = half[i] as usize;
            let r0 = offsets[i] as usize - row_base;
            let f0 = hoff[i] as usize - f_base;
            let row = Row {
                xi: xk[i],
                jrow: &mut rows[r0..r0 + len],
                frow: &mut frows[f0..f0 + len],
            };
            let ctx = RowCtx {
                xk,
                tab,
                n,
                lo,
                wide,
                uniform_block,
            };
            let wsum = 66.0 * tab[ti][1];
            let (front, wsum) = match uniform[ti] {
                true => forward_row::<true>(&ctx, row, tab[ti], wsum, rej, acc, &mut blk),
                false => forward_row::<false>(&ctx, row, tab[ti], wsum, rej, acc, &mut blk),
            };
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

/// What one row of pass A reads besides its own slots.
struct RowCtx<'a> {
    xk: &'a [[f64; 4]],
    /// The row's type against every type: `[1/h, W norm, F norm, h²]`.
    tab: &'a [[f64; 4]],
    n: usize,
    /// First particle of the band's window `acc`.
    lo: usize,
    wide: KernelBlock,
    uniform_block: UniformBlock,
}

/// The forward part of one row of pass A: its candidates and their F slots.
struct Row<'a> {
    xi: [f64; 4],
    jrow: &'a mut [u32],
    frow: &'a mut [f64],
}

/// Pass A over the forward candidates of one row, in blocks of BLOCK: gather (positions,
/// and unless `UNIFORM` the type-pair numbers), then the kernel over the block with no
/// gathers and no branches, so that it runs in SIMD lanes, then the density sums (i's in
/// `wsum`, j's in its window `acc`, both in candidate order) and the partition by the
/// accept bit. Beyond h (s ≥ 3) the quintic gives w = g = 0, and pairs that do not interact
/// have inv_h = 1e300 and h² = 0. `UNIFORM`: the row's type has the numbers `own` with
/// every type, so only r² is gathered. Returns the pairs within h (now at the front of the
/// row) and i's sum.
#[inline(always)]
fn forward_row<const UNIFORM: bool>(
    c: &RowCtx,
    row: Row,
    own: [f64; 4],
    mut wsum: f64,
    rej: &mut Vec<u32>,
    acc: &mut [f64],
    blk: &mut Block,
) -> (usize, f64) {
    let Row { xi, jrow, frow } = row;
    let [xi, yi, zi, _] = xi;
    let len = jrow.len();
    let (n, lo) = (c.n, c.lo);
    // rows of one block partition in place; longer ones through `rej`
    let single = len <= BLOCK;
    if !single {
        rej.resize(len, 0);
    }
    let (mut front, mut rejected) = (0, 0);
    let mut start = 0;
    while start < len {
        let m = (len - start).min(BLOCK);
        let src = &jrow[start..start + m];
        if UNIFORM {
            (c.uniform_block)(c.xk, [xi, yi, zi, 0.0], src, blk, own);
        } else {
            for (q, &j) in src.iter().enumerate() {
                let [xj, yj, zj, kj] = c.xk[j as usize];
                let (dx, dy, dz) = (xi - xj, yi - yj, zi - zj);
                // the type travels as the bits of the fourth number
                let [ih, wnorm, fnorm, h2] = c.tab[kj.to_bits() as usize];
                blk.j[q] = j;
                blk.r2[q] = dx * dx + dy * dy + dz * dz;
                blk.ih[q] = ih;
                blk.w[q] = wnorm;
                blk.f[q] = fnorm;
                blk.h2[q] = h2;
            }
        }
        if !UNIFORM {
            let mp = blk.pad(m);
            (c.wide)(blk, mp, None);
        }
        let (bj, bw, bf, br, bh) = (
            &blk.j[..m],
            &blk.w[..m],
            &blk.f[..m],
            &blk.r2[..m],
            &blk.h2[..m],
        );
        if single {
            // the whole row is in the block (m = len, start = 0): the accepted candidates
            // fill the row from its front, the rejected ones from its end (slots between
            // the two ends are rewritten later); branch-free, j goes to both and the accept
            // bit says which of the two advances
            for q in 0..m {
                let (j, w) = (bj[q], bw[q]);
                wsum += w;
                let accept = br[q] < if UNIFORM { own[3] } else { bh[q] };
                // SAFETY: front + rejected = q < m = len, so front < len and
                // len − 1 − rejected ≥ len − 1 − q ≥ 0
                unsafe {
                    *jrow.get_unchecked_mut(front) = j;
                    *frow.get_unchecked_mut(front) = bf[q];
                    *jrow.get_unchecked_mut(len - 1 - rejected) = j;
                }
                if (j as usize) < n {
                    // W_ji = W_ij; the band's window holds j (see `layout`)
                    acc[j as usize - lo] += w;
                }
                front += accept as usize;
                rejected += (!accept) as usize;
            }
        } else {
            // the partition writes only slots already gathered, so it works in place
            for q in 0..m {
                let (j, w) = (bj[q], bw[q]);
                wsum += w;
                let accept = br[q] < if UNIFORM { own[3] } else { bh[q] };
                // SAFETY: front + rejected = start + q < len = rej.len()
                unsafe {
                    *jrow.get_unchecked_mut(front) = j;
                    *frow.get_unchecked_mut(front) = bf[q];
                    *rej.get_unchecked_mut(rejected) = j;
                }
                if (j as usize) < n {
                    acc[j as usize - lo] += w;
                }
                front += accept as usize;
                rejected += (!accept) as usize;
            }
        }
        start += m;
    }
    if !single {
        jrow[front..].copy_from_slice(&rej[..rejected]);
    }
    (front, wsum)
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
        let ti = ki.to_bits() as usize;
        let tab = &s.small[ti * nt1..][..nt1];
        let (wide, gather) = (kernel_block_dispatch(), uniform_block_dispatch());
        let blk = &mut *self.blk;
        for cand in nl.neighbors[start + len..nl.offsets[i + 1] as usize].chunks(BLOCK) {
            let m = cand.len();
            if s.uniform[ti] {
                // the same numbers for every pair: pass A's gather and kernel of uniform rows
                let own = tab[ti];
                gather(&s.xk, s.xk[i], cand, blk, own);
                for (q, &j) in cand.iter().enumerate() {
                    if blk.r2[q] < own[3] {
                        self.pairs.push((j as usize, blk.f[q]));
                    }
                }
                continue;
            }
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
