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

use crate::interactions::{ForceField, TaitType};
use crate::kernel::{Kernel, KernelFn};
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use crate::physics::meso::{self, Viscosity};
use crate::physics::surfacetension::{self, Sym3};
use crate::physics::{
    colorgradient, heatconduction, heatconduction_multiphase, idealgas, lj,
    surfacetension_reference, taitwater, taitwater_multiphase, StyleKind,
};
use glam::DVec3;
use rayon::prelude::*;

/// Per-particle quantities computed before the force pass (reused between steps).
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    tait: Vec<[f64; 2]>,
    morris: Vec<[f64; 2]>,
    mp: Vec<f64>,
    ideal: Vec<[f64; 2]>,
    lj: Vec<[f64; 2]>,
    pub(crate) stress: Vec<Sym3>,
    /// The rigid-wall state of the corrected stress ([`super::surface_stress`]).
    pub(crate) wall: super::surface_stress::WallScratch,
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

/// Per-particle pressures, sound speeds and surface stresses of owned and ghost particles,
/// from their current ρ, e and c.
pub fn prepare(ff: &ForceField, p: &Particles, s: &mut Scratch) {
    let n = p.n_total();
    let has = |k| ff.has_style(k);
    let kinds = &p.kind;
    let fill2 = |out: &mut Vec<[f64; 2]>, f: &(dyn Fn(usize) -> [f64; 2] + Sync)| {
        out.resize(n, [0.0; 2]);
        out.par_iter_mut().enumerate().for_each(|(i, o)| *o = f(i));
    };
    let tait_state = |types: &[Option<TaitType>], i: usize| match types[kinds[i] as usize] {
        Some(t) => taitwater::state(p.rho[i], t.rho0, t.c0),
        None => [0.0, 0.0],
    };
    if has(StyleKind::TaitWater) {
        fill2(&mut s.tait, &|i| tait_state(&ff.tait_types, i));
    }
    if has(StyleKind::TaitWaterMorris) {
        fill2(&mut s.morris, &|i| tait_state(&ff.morris_types, i));
    }
    if has(StyleKind::IdealGas) {
        fill2(&mut s.ideal, &|i| {
            idealgas::state(p.rho[i], p.e[i], p.mass[i])
        });
    }
    if has(StyleKind::Lj) {
        fill2(&mut s.lj, &|i| {
            lj::state(p.rho[i], p.e[i] / p.cv[i], ff.lj_lrc[kinds[i] as usize])
        });
    }
    if has(StyleKind::TaitWaterMultiphase) {
        s.mp.resize(n, 0.0);
        s.mp.par_iter_mut().enumerate().for_each(|(i, o)| {
            *o = match ff.mp_types[kinds[i] as usize] {
                Some(t) => taitwater_multiphase::pressure(p.rho[i], t.rho0, t.c0, t.gamma, t.pb),
                None => 0.0,
            }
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
/// de of owned particles; constraints come after).
pub fn force_pass(ff: &ForceField, p: &mut Particles, nl: &NeighborList, s: &Scratch) {
    let n = p.n_local();
    let lucy = Kernel::Lucy.in_dim(ff.dim);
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
    f.par_chunks_mut(CHUNK)
        .zip(drho.par_chunks_mut(CHUNK))
        .zip(de.par_chunks_mut(CHUNK))
        .enumerate()
        .for_each(|(c, ((fc, drc), dec))| {
            for k in 0..fc.len() {
                let i = c * CHUNK + k;
                let (fi, dri, dei) = force_on(ff, i, &ctx, nl, s, &lucy, &quintic);
                fc[k] = fi;
                drc[k] = dri;
                dec[k] = dei;
            }
        });
}

/// The sum over neighbours of particle `i` (one row of pass 3): every term of every style,
/// each through its style's pair function.
#[inline]
fn force_on(
    ff: &ForceField,
    i: usize,
    p: &PassInputs,
    nl: &NeighborList,
    s: &Scratch,
    lucy: &KernelFn,
    quintic: &KernelFn,
) -> (DVec3, f64, f64) {
    let nt1 = ff.ntypes + 1;
    let ti = p.kind[i];
    let row = &ff.table[ti as usize * nt1..(ti as usize + 1) * nt1];
    let (xi, vi, rho_i, m_i) = (p.x[i], p.vest[i], p.rho[i], p.mass[i]);
    let vol_i = m_i / rho_i;
    let mut fi = DVec3::ZERO;
    let mut drho = 0.0;
    let mut de = 0.0;
    for &j in nl.of(i) {
        let j = j as usize;
        let tj = p.kind[j];
        let e = &row[tj as usize];
        let d = xi - p.x[j];
        let r2 = d.length_squared();
        if r2 >= e.cut2 {
            continue;
        }
        let r = r2.sqrt();
        let v = vi - p.vest[j];
        let (rho_j, m_j) = (p.rho[j], p.mass[j]);
        let vol_j = m_j / rho_j;
        // quintic F shared by the multiphase terms when their cutoffs agree
        let mut qh = -1.0;
        let mut qf = 0.0;
        let mut quintic_f = |h: f64| {
            if h != qh {
                qh = h;
                qf = quintic.f(r, h);
            }
            qf
        };
        if let Some((eta, h)) = e.multiphase {
            if r < h {
                // wetting: a mirroring wall pushes with the fluid particle's pressure
                let p_tilde = match e.mirror {
                    1 => s.mp[i],
                    2 => s.mp[j],
                    _ => taitwater_multiphase::pair_pressure(rho_i, rho_j, s.mp[i], s.mp[j]),
                };
                let fk = quintic_f(h);
                fi += taitwater_multiphase::pair_force(
                    vol_i * vol_i + vol_j * vol_j,
                    p_tilde,
                    eta,
                    fk,
                    d,
                    v,
                );
            }
        }
        if e.surface_h > r {
            let fk = quintic_f(e.surface_h);
            // a zero stress adds zero: no need to test each pair for it
            fi += surfacetension::pair_force(
                vol_i * vol_i,
                &s.stress[i],
                true,
                vol_j * vol_j,
                &s.stress[j],
                true,
                fk,
                d,
            );
        }
        if let Some((k, h, clamp)) = e.heat_mp {
            if r < h {
                let fk = quintic_f(h);
                de += heatconduction_multiphase::pair_de(
                    m_j,
                    rho_i,
                    rho_j,
                    k,
                    p.e[i] / p.cv[i],
                    p.e[j] / p.cv[j],
                    ti,
                    tj,
                    clamp,
                    fk,
                );
            }
        }
        // the Lucy-kernel styles of the original package
        for (coeff, state, visc) in [
            (e.tait, &s.tait, Viscosity::Artificial),
            (e.morris, &s.morris, Viscosity::Laminar),
            (e.ideal, &s.ideal, Viscosity::Artificial),
            (e.lj, &s.lj, Viscosity::Artificial),
        ] {
            let Some((a, h)) = coeff else { continue };
            if r >= h {
                continue;
            }
            let fk = lucy.f(r, h);
            let (df, dr, dh) = meso::pair_terms(
                visc, a, h, m_i, m_j, rho_i, rho_j, state[i], state[j], fk, d, v, r2,
            );
            fi += df;
            drho += dr;
            de += dh;
        }
        if let Some((dcoef, h)) = e.heat {
            if r < h {
                let fk = lucy.f(r, h);
                de += heatconduction::pair_de(m_i, m_j, rho_i, rho_j, dcoef, p.e[i], p.e[j], fk);
            }
        }
    }
    (fi, drho, de)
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
