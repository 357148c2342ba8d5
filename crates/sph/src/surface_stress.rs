//! The passes of the corrected surface stress ([`crate::physics::wetting`]): one gather over
//! neighbours per owned particle that sums the colour gradient of each other phase
//! separately and builds `Π_i = Σ_b α_ab |g_ib| (I − n n)`, then copies Π to the ghosts.
//! One version for the general passes ([`crate::forcefield`]) and one for the fused rows
//! ([`crate::fused`]); they agree to round-off. They replace the stress that `prepare` /
//! `fused::stresses` computed from the single colour vector when the force field's
//! [`StressForm`] is not the reference's.

use crate::forcefield::{ForceField, Scratch};
use crate::fused::{FusedPair, FusedScratch};
use crate::kernel::Kernel;
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use crate::physics::colour;
use crate::physics::surface::Sym3;
use crate::physics::wetting::{interface_stress, stress_of, StressForm, MAX_TYPES, WALL_WEIGHT};
use glam::DVec3;
use rayon::prelude::*;

const CHUNK: usize = 256;

/// Per particle: the wall-layer tension density `φ = w Σ_{walls} α_aw |g_w|` and the unit
/// wall normal `n_w` (from the wall colour gradient), for the wall-tension force.
#[derive(Clone, Debug, Default)]
pub struct WallScratch {
    /// φ (0 away from walls).
    pub phi: Vec<f64>,
    /// Unit wall normal (0 away from walls).
    pub normal: Vec<DVec3>,
}

impl WallScratch {
    fn resize(&mut self, n: usize) {
        self.phi.resize(n, 0.0);
        self.normal.resize(n, DVec3::ZERO);
    }

    fn copy_to_ghosts(&mut self, n: usize, src: &[u32]) {
        for (k, &s) in src.iter().enumerate() {
            self.phi[n + k] = self.phi[s as usize];
            self.normal[n + k] = self.normal[s as usize];
        }
    }
}

/// φ and n_w of a particle from its per-type colour gradients (rigid types only).
#[inline]
fn wall_layer(
    g: &[DVec3],
    alpha: impl Fn(usize) -> f64,
    rigid: &[bool],
    walls: bool,
) -> (f64, DVec3) {
    if !walls {
        return (0.0, DVec3::ZERO);
    }
    let mut phi = 0.0;
    let mut gw = DVec3::ZERO;
    for (b, &gb) in g.iter().enumerate() {
        if rigid[b] {
            phi += WALL_WEIGHT * alpha(b) * gb.length();
            gw += gb;
        }
    }
    (phi, gw.normalize_or_zero())
}

/// The wall-tension force on owned fluid particles next to a rigid wall, added to f:
/// `f_i += V_i (I − n_w n_w)·L_i⁻¹ Σ_j V_j (φ_j − φ_i) ∇_i W_ij` over fluid neighbours j, with
/// the gradient correction `L_i = −Σ_j V_j F_ij r_ij⊗r_ij` (the kernel is cut by the wall) — the
/// tangential divergence of the wall layers' tension `φ (I − n_w n_w)`, which is zero along
/// a uniform wall and integrates to `α_gw − α_dw` across a contact line.
pub fn wall_force(ff: &ForceField, p: &mut Particles, nl: &NeighborList, ws: &WallScratch) {
    let form = ff.stress_form();
    if !form.rigid_walls || !form.per_interface || !ff.has_surface() {
        return;
    }
    let rigid = ff.rigid_types();
    if !rigid.iter().any(|&r| r) {
        return;
    }
    let n = p.n_local();
    let dim = ff.dim();
    let kernel = Kernel::Quintic.in_dim(dim);
    let (x, mass, kind, rho) = (&p.x, &p.mass, &p.kind, &p.rho);
    p.f[..n].par_iter_mut().enumerate().for_each(|(i, f)| {
        let nw = ws.normal[i];
        let ti = kind[i];
        if nw == DVec3::ZERO || rigid[ti as usize] {
            return;
        }
        let (xi, phi_i) = (x[i], ws.phi[i]);
        let mut b = DVec3::ZERO;
        // L = −Σ_j V_j F d⊗d: the truncated kernel's moment next to the wall
        let mut l = glam::DMat3::ZERO;
        for &j in nl.of(i) {
            let j = j as usize;
            let tj = kind[j];
            if rigid[tj as usize] {
                continue;
            }
            let Some((h, _)) = ff.pair(ti, tj).colour else {
                continue;
            };
            let d = xi - x[j];
            let r2 = d.length_squared();
            if r2 >= h * h {
                continue;
            }
            let fk = kernel.f(r2.sqrt(), h);
            let vj = mass[j] / rho[j];
            b += (vj * (ws.phi[j] - phi_i) * fk) * d;
            let w = -vj * fk;
            l += glam::DMat3::from_cols(w * d.x * d, w * d.y * d, w * d.z * d);
        }
        if dim == 2 {
            l.z_axis = DVec3::Z;
        }
        if l.determinant().abs() < 1e-12 {
            return;
        }
        // ∇φ corrected for the missing support (Bonet & Lok 1999): exact for linear φ
        let grad = l.inverse() * b;
        let tangential = grad - grad.dot(nw) * nw;
        *f += (mass[i] / rho[i]) * tangential;
    });
}

/// Copies the owned stresses to the ghosts (`src[k]` is the source of ghost `n + k`).
fn to_ghosts(stress: &mut [Sym3], n: usize, src: &[u32]) {
    for (k, &s) in src.iter().enumerate() {
        stress[n + k] = stress[s as usize];
    }
}

/// The combined-gradient stress with the given isotropic part, for every particle.
fn combined(p: &Particles, dim: usize, full: bool, out: &mut Vec<Sym3>) {
    out.resize(p.n_total(), Sym3::default());
    out.par_iter_mut()
        .enumerate()
        .for_each(|(i, o)| *o = stress_of(p.colour[i], dim, full));
}

/// General passes: overwrite the stress of `prepare` according to the force field's form.
pub fn general(ff: &ForceField, p: &Particles, nl: &NeighborList, s: &mut Scratch, src: &[u32]) {
    let form = ff.stress_form();
    let dim = ff.dim();
    if form == StressForm::REFERENCE || !ff.has_surface() {
        return;
    }
    if !form.per_interface {
        combined(p, dim, form.full_isotropic, &mut s.stress);
        return;
    }
    assert!(
        ff.ntypes() < MAX_TYPES,
        "per-interface stress: too many types"
    );
    let n = p.n_local();
    let nt = ff.ntypes();
    let kernel = Kernel::Quintic.in_dim(dim);
    let (x, mass, kind, rho) = (&p.x, &p.mass, &p.kind, &p.rho);
    let (walls, rigid) = (form.rigid_walls, ff.rigid_types());
    let weight = |b: usize| if walls && rigid[b] { 0.0 } else { 1.0 };
    let alpha_of = |ti: u32, b: usize| ff.pair(ti, b as u32).colour.map_or(0.0, |c| c.1);
    s.stress.resize(p.n_total(), Sym3::default());
    s.wall.resize(p.n_total());
    s.stress[..n]
        .par_chunks_mut(CHUNK)
        .zip(s.wall.phi[..n].par_chunks_mut(CHUNK))
        .zip(s.wall.normal[..n].par_chunks_mut(CHUNK))
        .enumerate()
        .for_each(|(c, ((out, phi), normal))| {
            for (k, o) in out.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let ti = kind[i];
                let xi = x[i];
                let sigma_i = rho[i] / mass[i];
                let mut g = [DVec3::ZERO; MAX_TYPES];
                for &j in nl.of(i) {
                    let j = j as usize;
                    let tj = kind[j];
                    let Some((h, alpha)) = ff.pair(ti, tj).colour else {
                        continue;
                    };
                    let d = xi - x[j];
                    let r2 = d.length_squared();
                    if r2 >= h * h || alpha == 0.0 {
                        continue;
                    }
                    let f = kernel.f(r2.sqrt(), h);
                    let sigma_j = rho[j] / mass[j];
                    // unit colour gradient of phase tj seen from i (Hu & Adams 2006, eq. 23)
                    g[tj as usize] += colour::pair_factor(1.0, sigma_i, sigma_j, f) * d;
                }
                (phi[k], normal[k]) = wall_layer(&g[..=nt], |b| alpha_of(ti, b), rigid, walls);
                if walls && rigid[ti as usize] {
                    *o = Sym3::default();
                    continue;
                }
                *o = interface_stress(
                    &g[..=nt],
                    |b| weight(b) * alpha_of(ti, b),
                    dim,
                    form.full_isotropic,
                );
            }
        });
    to_ghosts(&mut s.stress, n, src);
    s.wall.copy_to_ghosts(n, src);
}

/// Fused passes: overwrite the stress of `fused::stresses` according to the form.
pub fn fused(
    ff: &ForceField,
    table: &[FusedPair],
    p: &Particles,
    nl: &NeighborList,
    s: &mut FusedScratch,
    ws: &mut WallScratch,
    src: &[u32],
) {
    let form = ff.stress_form();
    let dim = ff.dim();
    if form == StressForm::REFERENCE || !ff.has_surface() {
        return;
    }
    if !form.per_interface {
        combined(p, dim, form.full_isotropic, &mut s.stress);
        return;
    }
    assert!(
        ff.ntypes() < MAX_TYPES,
        "per-interface stress: too many types"
    );
    let n = p.n_local();
    let nt1 = ff.ntypes() + 1;
    let (x, kind) = (&p.x, &p.kind);
    let (rows_j, rows_f, vol, count) = (&s.j, &s.f, &s.vol, &s.count);
    let (walls, rigid) = (form.rigid_walls, ff.rigid_types());
    let weight = |b: usize| if walls && rigid[b] { 0.0 } else { 1.0 };
    s.stress.resize(p.n_total(), Sym3::default());
    ws.resize(p.n_total());
    s.stress[..n]
        .par_iter_mut()
        .zip(ws.phi[..n].par_iter_mut())
        .zip(ws.normal[..n].par_iter_mut())
        .enumerate()
        .for_each(|(i, ((o, phi), normal))| {
            let ti = kind[i] as usize;
            let row = &table[ti * nt1..(ti + 1) * nt1];
            let start = nl.offsets[i] as usize;
            let inv_vol_i = 1.0 / vol[i];
            let xi = x[i];
            let mut g = [DVec3::ZERO; MAX_TYPES];
            for k in start..start + count[i] as usize {
                let j = rows_j[k] as usize;
                let tj = kind[j] as usize;
                if row[tj].alpha == 0.0 {
                    continue;
                }
                // σ_i/σ_j² = V_j²/V_i
                let vj = vol[j];
                g[tj] += (-vj * vj * inv_vol_i * rows_f[k]) * (xi - x[j]);
            }
            (*phi, *normal) = wall_layer(&g[..nt1], |b| row[b].alpha, rigid, walls);
            if walls && rigid[ti] {
                *o = Sym3::default();
                return;
            }
            *o = interface_stress(
                &g[..nt1],
                |b| weight(b) * row[b].alpha,
                dim,
                form.full_isotropic,
            );
        });
    to_ghosts(&mut s.stress, n, src);
    ws.copy_to_ghosts(n, src);
}

/// Marks as rigid walls the types all of whose particles are held by `fix setforce 0 0 0`
/// (constant zeros, no region) — how the reference's scripts build walls — and hands the list
/// to the force field (called at each run's set-up, before the fused table is built).
pub fn detect_walls(sim: &mut crate::Simulation) {
    use crate::fixes::{Fix, Value};
    let Some(ff) = sim.forcefield.as_mut() else {
        return;
    };
    let mut held = 0u32;
    for nf in &sim.fixes {
        if let Fix::SetForce { f, region: None } = &nf.fix {
            if f.iter()
                .all(|c| matches!(c, Some(Value::Const(v)) if *v == 0.0))
            {
                held |= nf.group;
            }
        }
    }
    let p = &sim.particles;
    let nt1 = ff.ntypes() + 1;
    let mut any = vec![false; nt1];
    let mut all = vec![true; nt1];
    for i in 0..p.n_local() {
        let t = p.kind[i] as usize;
        any[t] = true;
        all[t] &= p.mask[i] & held != 0;
    }
    let rigid: Vec<bool> = (0..nt1).map(|t| t > 0 && any[t] && all[t]).collect();
    ff.set_rigid_types(&rigid);
}

/// Sets the density of owned rigid-wall particles to their type's ρ₀ (of
/// `sph/taitwater/multiphase`) when the stress form holds wall densities; called right after
/// the density sum, before ρ reaches the ghosts.
pub fn hold_wall_density(ff: &ForceField, p: &mut Particles) {
    if !ff.stress_form().hold_wall_density {
        return;
    }
    let rigid = ff.rigid_types();
    if !rigid.iter().any(|&r| r) {
        return;
    }
    let types = ff.multiphase_types();
    let n = p.n_local();
    for i in 0..n {
        let t = p.kind[i] as usize;
        if rigid[t] {
            if let Some(tt) = types[t] {
                p.rho[i] = tt.rho0;
            }
        }
    }
}
