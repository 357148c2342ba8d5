//! The general passes: every style mix, each pass a gather over full neighbour lists (every
//! particle sums over its neighbours and writes only itself, so the result does not depend
//! on the thread count). They are the oracle the fused passes are tested against.
//!
//! `hybrid/overlay` lists several styles over the same pairs; their data dependencies allow
//! three passes per step:
//!
//! 1. density (`sph/rhosum`, `sph/rhosum/multiphase`) → ghosts get the new ρ;
//! 2. colour gradient (`sph/colorgradient`) → ghosts get the new c;
//! 3. forces: every momentum, continuity and energy term of every style, fused in one loop.
//!
//! The reference runs its multiphase density and colour sums with ghost values one step old
//! (reference-physics.md §7); here ghosts are refreshed after each pass.

use crate::interactions::ForceField;
use crate::kernel::{Kernel, KernelFn};
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use crate::physics::surfacetension::{self, Sym3};
use crate::physics::{
    colorgradient, surfacetension_reference, PairState, ParticleState, StyleKind,
};
use glam::DVec3;
use rayon::prelude::*;

/// Per-particle quantities computed before the force pass (reused between steps).
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    /// Per force style of the line (`ForceField::force_styles`): each particle's state.
    states: Vec<Vec<[f64; 2]>>,
    /// Per force style: its kernel in the force field's dimension.
    kernels: Vec<KernelFn>,
    /// The surface stress of every particle.
    pub(crate) stress: Vec<Sym3>,
}

/// Particles per rayon work item in the passes.
const CHUNK: usize = 256;

/// Pass 1: density summation for owned particles whose type has a self-pair coefficient.
pub fn density_pass(ff: &ForceField, p: &mut Particles, nl: &NeighborList) {
    let Some((mode, _)) = ff.density_sum() else {
        return;
    };
    let kernel = mode.kernel().in_dim(ff.dim);
    let n = p.n_local();
    let nt1 = ff.ntypes + 1;
    let table = &ff.table;
    let (x, mass, kind) = (&p.x, &p.mass, &p.kind);
    p.rho[..n]
        .par_chunks_mut(CHUNK)
        .enumerate()
        .for_each(|(c, rho)| {
            for (k, rho_i) in rho.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let ti = kind[i] as usize;
                let h_ii = table[ti * nt1 + ti].rho_h;
                if h_ii <= 0.0 {
                    continue;
                }
                let xi = x[i];
                let mut sum = mode.term(mass[i], kernel.w0(h_ii));
                for &j in nl.of(i) {
                    let j = j as usize;
                    let h = table[ti * nt1 + kind[j] as usize].rho_h;
                    if h <= 0.0 {
                        continue;
                    }
                    let r2 = (xi - x[j]).length_squared();
                    if r2 >= h * h {
                        continue;
                    }
                    sum += mode.term(mass[j], kernel.w(r2.sqrt(), h));
                }
                *rho_i = mode.density(mass[i], sum);
            }
        });
}

/// Pass 2: colour gradient of owned particles (needs current ρ of neighbours).
pub fn colour_pass(ff: &ForceField, p: &mut Particles, nl: &NeighborList) {
    if !ff.has_style(StyleKind::ColorGradient) {
        return;
    }
    let kernel = Kernel::Quintic.in_dim(ff.dim);
    let n = p.n_local();
    let nt1 = ff.ntypes + 1;
    let table = &ff.table;
    let (x, mass, kind, rho) = (&p.x, &p.mass, &p.kind, &p.rho);
    p.colour[..n]
        .par_chunks_mut(CHUNK)
        .enumerate()
        .for_each(|(c, col)| {
            for (k, c_i) in col.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let ti = kind[i] as usize;
                let xi = x[i];
                // 1/V_i as the fused passes form it, so that both give the same bits
                let inv_vol_i = 1.0 / (mass[i] / rho[i]);
                let mut acc = DVec3::ZERO;
                for &j in nl.of(i) {
                    let j = j as usize;
                    let Some((h, alpha)) = table[ti * nt1 + kind[j] as usize].colour else {
                        continue;
                    };
                    let d = xi - x[j];
                    let r2 = d.length_squared();
                    if r2 >= h * h || alpha == 0.0 {
                        continue;
                    }
                    let f = kernel.f(r2.sqrt(), h);
                    let vol_j = mass[j] / rho[j];
                    acc += colorgradient::pair_factor(alpha, vol_j, inv_vol_i, f) * d;
                }
                *c_i = acc;
            }
        });
}

/// Per-particle states of the force styles and surface stresses of owned and ghost
/// particles, from their current ρ, e and c.
pub fn prepare(ff: &ForceField, p: &Particles, s: &mut Scratch) {
    let n = p.n_total();
    s.kernels.clear();
    s.kernels
        .extend(ff.force_styles.iter().map(|f| f.kernel.in_dim(ff.dim)));
    s.states.resize(ff.force_styles.len(), Vec::new());
    for (fs, out) in ff.force_styles.iter().zip(&mut s.states) {
        out.resize(n, [0.0; 2]);
        out.par_iter_mut().enumerate().for_each(|(i, o)| {
            let q = ParticleState {
                rho: p.rho[i],
                e: p.e[i],
                cv: p.cv[i],
                mass: p.mass[i],
            };
            *o = (fs.term.state)(fs.type_coeff[p.kind[i] as usize].as_ref(), &q);
        });
    }
    if ff.has_surface() {
        s.stress.resize(n, Sym3::default());
        let dim = ff.dim;
        s.stress
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, o)| *o = surfacetension_reference::stress(p.colour[i], dim));
    }
}

/// Pass 3: forces, dρ/dt and de/dt of owned particles from every term (overwrites f, drho,
/// de of owned particles; constraints come after). With `virial`, also the pair virial
/// `W = Σ_pairs r_ij ⊗ f_ij` (diagonal) of the whole pair force, as LAMMPS sums it (Σ f·r
/// over owned and ghost particles after the pair styles, newton on), summed per
/// chunk and then over the chunks in order, so that it does not depend on the thread count.
pub fn force_pass(
    ff: &ForceField,
    p: &mut Particles,
    nl: &NeighborList,
    s: &Scratch,
    virial: bool,
) -> Option<DVec3> {
    let n = p.n_local();
    let kernels = &s.kernels[..];
    let quintic = Kernel::Quintic.in_dim(ff.dim);
    let ctx = PassInputs {
        x: &p.x,
        vest: &p.vest,
        rho: &p.rho,
        mass: &p.mass,
        e: &p.e,
        cv: &p.cv,
        kind: &p.kind,
    };
    let (f, drho, de) = (&mut p.f[..n], &mut p.drho[..n], &mut p.de[..n]);
    let chunks = f
        .par_chunks_mut(CHUNK)
        .zip(drho.par_chunks_mut(CHUNK))
        .zip(de.par_chunks_mut(CHUNK))
        .enumerate();
    if !virial {
        chunks.for_each(|(c, ((fc, drc), dec))| {
            for k in 0..fc.len() {
                let i = c * CHUNK + k;
                let (fi, dri, dei, _) = force_on::<false>(ff, i, &ctx, nl, s, kernels, &quintic);
                (fc[k], drc[k], dec[k]) = (fi, dri, dei);
            }
        });
        return None;
    }
    let per_chunk: Vec<DVec3> = chunks
        .map(|(c, ((fc, drc), dec))| {
            let mut w = DVec3::ZERO;
            for k in 0..fc.len() {
                let i = c * CHUNK + k;
                let (fi, dri, dei, wi) = force_on::<true>(ff, i, &ctx, nl, s, kernels, &quintic);
                (fc[k], drc[k], dec[k]) = (fi, dri, dei);
                w += wi;
            }
            w
        })
        .collect();
    Some(per_chunk.iter().fold(DVec3::ZERO, |a, &w| a + w))
}

/// The sum over neighbours of particle `i` (one row of pass 3): the force term of every
/// force style of the pair, each through its style's pair function, then the surface
/// stress.
#[inline]
fn force_on<const VIRIAL: bool>(
    ff: &ForceField,
    i: usize,
    p: &PassInputs,
    nl: &NeighborList,
    s: &Scratch,
    kernels: &[KernelFn],
    quintic: &KernelFn,
) -> (DVec3, f64, f64, DVec3) {
    let nt1 = ff.ntypes + 1;
    let ti = p.kind[i];
    let row = ti as usize * nt1..(ti as usize + 1) * nt1;
    let (entries, terms) = (&ff.table[row.clone()], &ff.pair_forces[row]);
    let (xi, vi, rho_i, m_i) = (p.x[i], p.vest[i], p.rho[i], p.mass[i]);
    let vol_i = m_i / rho_i;
    let mut fi = DVec3::ZERO;
    let mut drho = 0.0;
    let mut de = 0.0;
    // each pair is in the rows of both its particles: half of its virial here
    let mut vir = DVec3::ZERO;
    for &j in nl.of(i) {
        let j = j as usize;
        let tj = p.kind[j];
        let e = &entries[tj as usize];
        let d = xi - p.x[j];
        let r2 = d.length_squared();
        if r2 >= e.cut2 {
            continue;
        }
        let r = r2.sqrt();
        let mut q = PairState {
            d,
            v: vi - p.vest[j],
            r2,
            f: 0.0,
            m: [m_i, p.mass[j]],
            rho: [rho_i, p.rho[j]],
            e: [p.e[i], p.e[j]],
            cv: [p.cv[i], p.cv[j]],
            kind: [ti, tj],
            state: [[0.0; 2]; 2],
            mirror: e.mirror,
        };
        // F of the last kernel and cutoff, shared by terms that agree on both
        let mut last: Option<(Kernel, f64, f64)> = None;
        for t in &terms[tj as usize] {
            if r >= t.h {
                continue;
            }
            let kind = ff.force_styles[t.term].kernel;
            q.f = match last {
                Some((k, h, f)) if k == kind && h == t.h => f,
                _ => {
                    let f = kernels[t.term].f(r, t.h);
                    last = Some((kind, t.h, f));
                    f
                }
            };
            let st = &s.states[t.term];
            q.state = [st[i], st[j]];
            let out = (ff.force_styles[t.term].term.pair)(&t.coeff, &q);
            fi += out.f;
            drho += out.drho;
            de += out.de;
            if VIRIAL {
                vir += 0.5 * d * out.f;
            }
        }
        if e.surface_h > r {
            let fk = match last {
                Some((Kernel::Quintic, h, f)) if h == e.surface_h => f,
                _ => quintic.f(r, e.surface_h),
            };
            let vol_j = p.mass[j] / p.rho[j];
            // a zero stress adds zero: no need to test each pair for it
            let f = surfacetension::pair_force(
                vol_i * vol_i,
                &s.stress[i],
                true,
                vol_j * vol_j,
                &s.stress[j],
                true,
                fk,
                d,
            );
            fi += f;
            if VIRIAL {
                vir += 0.5 * d * f;
            }
        }
    }
    (fi, drho, de, vir)
}

/// Read-only per-particle arrays of pass 3.
struct PassInputs<'a> {
    x: &'a [DVec3],
    vest: &'a [DVec3],
    rho: &'a [f64],
    mass: &'a [f64],
    e: &'a [f64],
    cv: &'a [f64],
    kind: &'a [u32],
}
