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
    /// Pairs within h of owned particle i: `start = nl.offsets[i]`, `count[i]` entries.
    pub count: Vec<u32>,
    /// Neighbour index of each stored pair (aligned with the neighbour list).
    pub j: Vec<u32>,
    /// F = W'/r of each stored pair.
    pub f: Vec<f64>,
    /// V = m/ρ.
    pub vol: Vec<f64>,
    /// Pressure from the Tait EOS.
    pub p: Vec<f64>,
    /// Surface stress.
    pub stress: Vec<Sym3>,
    /// Position and type packed per particle (pass A).
    xk: Vec<[f64; 4]>,
    /// inv_h, w_norm, f_norm, h² per type pair (pass A).
    small: Vec<[f64; 4]>,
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

/// Pass A: ρ of owned particles (those whose self pair sums density) and the compact rows.
pub fn density_and_pairs(
    table: &[FusedPair],
    nt1: usize,
    sum_rho: bool,
    p: &mut Particles,
    nl: &NeighborList,
    s: &mut FusedScratch,
) {
    let n = p.n_local();
    s.count.resize(n, 0);
    s.j.resize(nl.neighbors.len(), 0);
    s.f.resize(nl.neighbors.len(), 0.0);
    let (x, mass, kind) = (&p.x, &p.mass, &p.kind);
    let offsets = &nl.offsets;
    s.xk.resize(x.len(), [0.0; 4]);
    s.xk.par_iter_mut()
        .zip(x.par_iter().zip(kind.par_iter()))
        .for_each(|(o, (p, &k))| *o = [p.x, p.y, p.z, k as f64]);
    s.small.clear();
    s.small
        .extend(table.iter().map(|e| [e.inv_h, e.w_norm, e.f_norm, e.h2]));
    // Split the aligned pair arrays into per-particle rows, in chunks of particles.
    const CHUNK: usize = 256;
    let (xk, small) = (&s.xk, &s.small);
    let rows: Vec<(usize, usize, &mut [u32], &mut [f64])> = row_blocks(offsets, CHUNK, &mut s.j)
        .into_iter()
        .zip(row_blocks(offsets, CHUNK, &mut s.f))
        .map(|((i0, j), (_, f))| (i0, (i0 + CHUNK).min(n), j, f))
        .collect();
    let counts = &mut s.count[..n];
    let rho_out = &mut p.rho[..n];
    let mut count_chunks: Vec<&mut [u32]> = counts.chunks_mut(CHUNK).collect();
    let mut rho_chunks: Vec<&mut [f64]> = rho_out.chunks_mut(CHUNK).collect();
    let work: Vec<_> = rows
        .into_iter()
        .zip(count_chunks.drain(..))
        .zip(rho_chunks.drain(..))
        .collect();
    // Position and type packed per particle, and the four numbers pass A needs per type
    // pair, so that each candidate touches one 32-byte record and one small table entry.
    work.into_par_iter()
        .for_each(|(((i0, i1, jrow, frow), cnt), rho)| {
            let base = offsets[i0] as usize;
            for i in i0..i1 {
                let ti = kind[i] as usize;
                let row = &small[ti * nt1..(ti + 1) * nt1];
                let [xi, yi, zi, _] = xk[i];
                let start = offsets[i] as usize - base;
                let mut k = start;
                let mut wsum = 66.0 * row[ti][1];
                // Branch-free: beyond h (s ≥ 3) the quintic gives w = g = 0, and pairs that do
                // not interact have inv_h = 1e300, so every candidate is evaluated and the
                // compaction advances by the accept bit instead of a mispredicted branch.
                for &j in nl.of(i) {
                    let [xj, yj, zj, kj] = xk[j as usize];
                    let [ih, wnorm, fnorm, h2] = row[kj as usize];
                    let (dx, dy, dz) = (xi - xj, yi - yj, zi - zj);
                    let r2 = dx * dx + dy * dy + dz * dz;
                    let (w, gs) = quintic(3.0 * r2.sqrt() * ih);
                    wsum += wnorm * w;
                    jrow[k] = j;
                    frow[k] = fnorm * gs;
                    k += (r2 < h2) as usize;
                }
                cnt[i - i0] = (k - start) as u32;
                if sum_rho && table[ti * nt1 + ti].rho {
                    rho[i - i0] = mass[i] * wsum;
                }
            }
        });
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
            let j = s.j[k] as usize;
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

/// Pass C: forces (and de for conduction) of owned particles from the compact rows.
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
            let mut dei = 0.0;
            for k in start..start + cnt {
                let j = s.j[k] as usize;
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
                    // (V_i² Π_i + V_j² Π_j)·∇_i W_ij
                    let t = Sym3::combine(vol_i2, &st_i, vol_j2, &s.stress[j]);
                    fi += fk * t.mul(d);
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
            *f = fi;
            *de = dei;
            *drho = 0.0;
        });
}
