//! The fused multiphase path: when every interacting pair uses quintic-kernel multiphase
//! styles (rhosum/multiphase, colorgradient, taitwater/multiphase, surfacetension,
//! heatconduction/multiphase) with one cutoff per pair — every multiphase example of the
//! reference — the kernel is evaluated once per pair and step.
//!
//! Pass A (density) tests each candidate of the neighbour list, and for the pairs within
//! `h` computes `W` (summed into ρ) and `F = W'/r`, which it stores beside the neighbour
//! index. Passes B (colour gradient) and C (forces) then read the compact `(j, F)` rows
//! and never evaluate a square root or a kernel. The equations are those of
//! [`crate::physics`]; the results equal the general passes' to round-off.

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
}

/// Per-particle and per-pair storage of the fused passes, reused between steps.
#[derive(Clone, Debug, Default)]
pub struct FusedScratch {
    /// Pairs within h of owned particle i: the first `count[i]` entries of its neighbour-list
    /// row (pass A moves them to the front of the row).
    pub count: Vec<u32>,
    /// F = W'/r of each pair within h, aligned with the neighbour list.
    pub f: Vec<f64>,
    /// V = m/ρ.
    pub vol: Vec<f64>,
    /// Pressure from the Tait EOS.
    pub p: Vec<f64>,
    /// Surface stress.
    pub stress: Vec<Sym3>,
    /// Whether each particle's stress is non-zero (most are zero: away from interfaces).
    stressed: Vec<bool>,
    /// Whether an owned particle has a pair within h with a particle of another type
    /// (pass A); the others are inside one phase.
    pub mixed: Vec<bool>,
    /// Position and type packed per particle (pass A).
    xk: Vec<[f64; 4]>,
    /// inv_h, w_norm, f_norm, h² per type pair (pass A).
    small: Vec<[f64; 4]>,
    /// Per type: all its pairs have the same four numbers of `small` (pass A).
    uniform: Vec<bool>,
    /// Per chunk of pass A: the copy of the row being partitioned and its rejected
    /// candidates, kept between steps so that the step loop does not allocate.
    row_bufs: Vec<(Vec<u32>, Vec<u32>)>,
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

/// Pass A: ρ of owned particles (those whose self pair sums density) and the compact rows:
/// each neighbour-list row is reordered so that its pairs within h come first, with their F
/// beside them, and the other candidates follow (both in candidate order). The row still holds
/// every candidate, so the list stays valid until its next rebuild.
pub fn density_and_pairs(
    table: &[FusedPair],
    nt1: usize,
    sum_rho: bool,
    p: &mut Particles,
    nl: &mut NeighborList,
    s: &mut FusedScratch,
) {
    let n = p.n_local();
    s.count.resize(n, 0);
    s.mixed.resize(n, false);
    s.f.resize(nl.neighbors.len(), 0.0);
    let (x, mass, kind) = (&p.x, &p.mass, &p.kind);
    let offsets = &nl.offsets;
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
    // Split the aligned pair arrays into per-particle rows, in chunks of particles.
    const CHUNK: usize = 256;
    s.row_bufs.resize_with(n.div_ceil(CHUNK), Default::default);
    let (xk, small, uniform) = (&s.xk, &s.small, &s.uniform);
    let rows: Vec<(usize, usize, &mut [u32], &mut [f64])> =
        row_blocks(offsets, CHUNK, &mut nl.neighbors)
            .into_iter()
            .zip(row_blocks(offsets, CHUNK, &mut s.f))
            .map(|((i0, j), (_, f))| (i0, (i0 + CHUNK).min(n), j, f))
            .collect();
    let counts = &mut s.count[..n];
    let rho_out = &mut p.rho[..n];
    let mut count_chunks: Vec<&mut [u32]> = counts.chunks_mut(CHUNK).collect();
    let mut rho_chunks: Vec<&mut [f64]> = rho_out.chunks_mut(CHUNK).collect();
    let mut mixed_chunks: Vec<&mut [bool]> = s.mixed[..n].chunks_mut(CHUNK).collect();
    let work: Vec<_> = rows
        .into_iter()
        .zip(count_chunks.drain(..))
        .zip(rho_chunks.drain(..))
        .zip(mixed_chunks.drain(..))
        .zip(s.row_bufs.iter_mut())
        .collect();
    // Position and type packed per particle, and the four numbers pass A needs per type
    // pair, so that each candidate touches one 32-byte record and one small table entry.
    let wide = kernel_block_dispatch();
    work.into_par_iter().for_each(
        |(((((i0, i1, jrows, frows), cnt), rho), mixed), (copy, rej))| {
            let base = offsets[i0] as usize;
            let mut blk = Block::default();
            for i in i0..i1 {
                let ti = kind[i] as usize;
                let tab = &small[ti * nt1..(ti + 1) * nt1];
                let [xi, yi, zi, _] = xk[i];
                let (r0, r1) = (offsets[i] as usize - base, offsets[i + 1] as usize - base);
                let (jrow, frow) = (&mut jrows[r0..r1], &mut frows[r0..r1]);
                // the candidates are read from a copy, the row is rewritten in place
                copy.clear();
                copy.extend_from_slice(jrow);
                rej.resize(jrow.len(), 0);
                let (mut front, mut rejected) = (0, 0);
                let mut wsum = 66.0 * tab[ti][1];
                let mut mix = false;
                // The row in blocks of BLOCK candidates: gather (positions, type-pair numbers),
                // then the kernel over the block with no gathers and no branches, so that it
                // runs in SIMD lanes, then the density sum (in candidate order) and the
                // partition by the accept bit. Beyond h (s ≥ 3) the quintic gives w = g = 0,
                // and pairs that do not interact have inv_h = 1e300 and h² = 0.
                for cand in copy.chunks(BLOCK) {
                    let uniform = uniform[ti].then_some(tab[ti]);
                    if uniform.is_some() {
                        // one cutoff and normalisation for every pair: only r² per candidate
                        for (q, &j) in cand.iter().enumerate() {
                            let [xj, yj, zj, kj] = xk[j as usize];
                            let (dx, dy, dz) = (xi - xj, yi - yj, zi - zj);
                            blk.kind[q] = kj.to_bits() as u32;
                            blk.r2[q] = dx * dx + dy * dy + dz * dz;
                        }
                    } else {
                        for (q, &j) in cand.iter().enumerate() {
                            let [xj, yj, zj, kj] = xk[j as usize];
                            let (dx, dy, dz) = (xi - xj, yi - yj, zi - zj);
                            // the type travels as the bits of the fourth number
                            let kj = kj.to_bits() as usize;
                            let [ih, wnorm, fnorm, h2] = tab[kj];
                            blk.kind[q] = kj as u32;
                            blk.r2[q] = dx * dx + dy * dy + dz * dz;
                            blk.ih[q] = ih;
                            blk.w[q] = wnorm;
                            blk.f[q] = fnorm;
                            blk.h2[q] = h2;
                        }
                    }
                    wide(&mut blk, cand.len(), uniform);
                    let h2_all = uniform.map_or(0.0, |u| u[3]);
                    for (q, &j) in cand.iter().enumerate() {
                        wsum += blk.w[q];
                        // branch-free partition: j goes to the front of the row and to the
                        // rejected list, and the accept bit says which of the two advances
                        let h2 = if uniform.is_some() { h2_all } else { blk.h2[q] };
                        let accept = blk.r2[q] < h2;
                        jrow[front] = j;
                        frow[front] = blk.f[q];
                        rej[rejected] = j;
                        mix |= accept & (blk.kind[q] as usize != ti);
                        front += accept as usize;
                        rejected += (!accept) as usize;
                    }
                }
                jrow[front..].copy_from_slice(&rej[..rejected]);
                cnt[i - i0] = front as u32;
                mixed[i - i0] = mix;
                if sum_rho && table[ti * nt1 + ti].rho {
                    rho[i - i0] = mass[i] * wsum;
                }
            }
        },
    );
}

/// Candidates per kernel block of pass A.
const BLOCK: usize = 64;

/// One block of candidates of pass A: inputs r², 1/h, W and F normalisations, h²; the
/// kernel overwrites the normalisations with `norm·w(s)` and `norm·g(s)/s`.
struct Block {
    kind: [u32; BLOCK],
    r2: [f64; BLOCK],
    ih: [f64; BLOCK],
    w: [f64; BLOCK],
    f: [f64; BLOCK],
    h2: [f64; BLOCK],
}

impl Default for Block {
    fn default() -> Self {
        Block {
            kind: [0; BLOCK],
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

/// Pass B: colour gradient `c_i = Σ_j −α σ_i/σ_j² F r_ij` (σ = 1/V) from the compact rows.
pub fn colour(
    table: &[FusedPair],
    nt1: usize,
    p: &mut Particles,
    nl: &NeighborList,
    s: &FusedScratch,
) {
    let n = p.n_local();
    let (x, kind) = (&p.x, &p.kind);
    p.colour[..n].par_iter_mut().enumerate().for_each(|(i, c)| {
        let ti = kind[i] as usize;
        let row = &table[ti * nt1..(ti + 1) * nt1];
        let start = nl.offsets[i] as usize;
        let cnt = s.count[i] as usize;
        let inv_vol_i = 1.0 / s.vol[i];
        let xi = x[i];
        let mut acc = DVec3::ZERO;
        for k in start..start + cnt {
            let j = nl.neighbors[k] as usize;
            let alpha = row[kind[j] as usize].alpha;
            if alpha == 0.0 {
                continue;
            }
            // σ_i/σ_j² = V_j²/V_i
            let vj = s.vol[j];
            acc += (-alpha * vj * vj * inv_vol_i * s.f[k]) * (xi - x[j]);
        }
        *c = acc;
    });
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

/// Pass C: forces (and de for conduction) of owned particles from the compact rows.
/// Needs [`mark_stressed`] after the last change of the stresses.
pub fn forces(
    table: &[FusedPair],
    nt1: usize,
    p: &mut Particles,
    nl: &NeighborList,
    s: &FusedScratch,
) {
    let n = p.n_local();
    let (x, vest, rho, mass, e, cv, kind) = (&p.x, &p.vest, &p.rho, &p.mass, &p.e, &p.cv, &p.kind);
    let has_heat = table.iter().any(|t| t.heat.is_some());
    p.f[..n]
        .par_iter_mut()
        .zip(p.de[..n].par_iter_mut())
        .zip(p.drho[..n].par_iter_mut())
        .enumerate()
        .for_each(|(i, ((f, de), drho))| {
            let ti = kind[i];
            let row = &table[ti as usize * nt1..(ti as usize + 1) * nt1];
            let start = nl.offsets[i] as usize;
            let cnt = s.count[i] as usize;
            let (xi, vi, rho_i, p_i) = (x[i], vest[i], rho[i], s.p[i]);
            let vol_i2 = s.vol[i] * s.vol[i];
            let st_i = s.stress.get(i).copied().unwrap_or_default();
            let t_i = if has_heat { e[i] / cv[i] } else { 0.0 };
            let mut fi = DVec3::ZERO;
            // Σ_j F r_ij over the surface pairs, to which Π_i is applied once at the end
            let mut sum_fd = DVec3::ZERO;
            let mut dei = 0.0;
            for k in start..start + cnt {
                let j = nl.neighbors[k] as usize;
                let tj = kind[j];
                let pe = &row[tj as usize];
                let fk = s.f[k];
                let d = xi - x[j];
                let vol_j2 = s.vol[j] * s.vol[j];
                if let Some(eta) = pe.eta {
                    // (V_i² + V_j²)[−p̃ F r_ij + η F ṽ_ij], p̃ = (ρ_j p_i + ρ_i p_j)/(ρ_i + ρ_j)
                    let rho_j = rho[j];
                    let p_tilde = (rho_j * p_i + rho_i * s.p[j]) / (rho_i + rho_j);
                    fi += ((vol_i2 + vol_j2) * fk) * (eta * (vi - vest[j]) - p_tilde * d);
                }
                if pe.surface {
                    // (V_i² Π_i + V_j² Π_j)·∇_i W_ij: the Π_i part is V_i² Π_i·Σ_j F r_ij,
                    // and Π_j is zero for most neighbours
                    sum_fd += fk * d;
                    if s.stressed[j] {
                        fi += (fk * vol_j2) * s.stress[j].mul(d);
                    }
                }
                if let Some((kc, clamp)) = pe.heat {
                    dei += crate::physics::heat::conduction_multiphase(
                        mass[j],
                        rho_i,
                        rho[j],
                        kc,
                        t_i,
                        e[j] / cv[j],
                        ti,
                        tj,
                        clamp,
                        fk,
                    );
                }
            }
            if s.stressed.get(i).copied().unwrap_or(false) {
                fi += vol_i2 * st_i.mul(sum_fd);
            }
            *f = fi;
            *de = dei;
            *drho = 0.0;
        });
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
