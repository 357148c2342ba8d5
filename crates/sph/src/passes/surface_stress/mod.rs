//! The passes of the corrected surface stress ([`crate::physics::wetting`]): one gather over
//! neighbours per owned particle that sums the colour gradient of each other phase
//! separately and builds `Π_i = Σ_b α_ab |g_ib| (I − n n)` (rigid walls excluded), and the
//! contact-line force of the rigid-wall model; Π is then copied to the ghosts. One version
//! for the general passes ([`super::general`]) and one for the fused rows
//! ([`super::fused`]); both call the same per-particle function, so they agree to round-off.
//! They replace the stress that `prepare` / `fused::stresses` computed from the single
//! colour vector when the force field's [`StressForm`] is not the reference's.
//! The per-particle physics is [`particle`].

mod particle;

use super::fused::{FusedPair, FusedScratch};
use crate::interactions::ForceField;
use crate::kernel::Kernel;
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use crate::physics::surfacetension::Sym3;
use crate::physics::wetting::{stress_of, StressForm, MAX_TYPES};
use crate::wall_geometry::WallPoint;
use glam::DVec3;
use particle::{particle, Ctx};
use rayon::prelude::*;

thread_local! {
    /// Each worker's row buffer for the per-interface pass, kept between steps: a buffer per
    /// rayon job (`for_each_init`) allocated and grew its vectors again in every job, more of
    /// them the more threads split the loop.
    static ROW_PAIRS: std::cell::RefCell<super::fused::RowPairs> = Default::default();
}

/// Active particles per piece of the per-interface pass's parallel loop (some 60 pieces at
/// nx = 121, so that the threads share them evenly).
const ACTIVE_PIECE: usize = 32;

/// The contact-line force of the rigid-wall model on each owned particle (0 away from walls).
#[derive(Clone, Debug, Default)]
pub struct WallScratch {
    /// Force to add after the force pass.
    pub force: Vec<DVec3>,
    /// V = m/ρ of every particle (general passes only; the fused path has its own).
    pub vol: Vec<f64>,
    /// Fused path: the owned particles that may have a stress, a wall force or a colour
    /// vector (another type among their list candidates, or a like-pair tension), for the
    /// list generation `active_gen`; the others get zeros, written once per generation.
    active: Vec<u32>,
    active_gen: u64,
    /// The list generation whose stresses and wall forces of inactive particles are zero,
    /// and the same for the colour vectors (they are not computed every step).
    zeroed_gen: u64,
    colour_zeroed_gen: u64,
    /// Owned rigid-wall particles whose density is held at ρ₀, and that ρ₀, for the list
    /// generation and particle count `held_for` ([`hold_wall_density`]).
    held: Vec<(u32, f64)>,
    held_for: Option<(u64, usize)>,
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

/// Whether the per-interface passes must run: false when the stress is the reference's
/// (left as `prepare` made it) or there is no surface tension, and false after writing the
/// combined-vector stress of the partial forms; asserts the type limit otherwise.
fn needs_per_interface(ff: &ForceField, p: &Particles, stress: &mut Vec<Sym3>) -> bool {
    let form = ff.stress_form();
    if form == StressForm::REFERENCE || !ff.has_surface() {
        return false;
    }
    if !form.per_interface {
        combined(p, ff.dim(), form.full_isotropic, stress);
        return false;
    }
    // ForceField::new refuses more types with a surface-tension style
    debug_assert!(ff.ntypes() < MAX_TYPES);
    true
}

/// General passes: overwrite the stress of `prepare` according to the force field's form
/// (the colour vector stays the one of the colour pass).
pub fn general(
    ff: &ForceField,
    p: &Particles,
    nl: &NeighborList,
    stress: &mut Vec<Sym3>,
    ws: &mut WallScratch,
    src: &[u32],
) {
    let dim = ff.dim();
    if !needs_per_interface(ff, p, stress) {
        return;
    }
    let form = ff.stress_form();
    let n = p.n_local();
    let kernel = Kernel::Quintic.in_dim(dim);
    // every entry of the wall force is written here: `wall_force` must not take the fused
    // path's active list for it
    (ws.active_gen, ws.zeroed_gen) = (u64::MAX, u64::MAX);
    ws.vol.resize(p.n_total(), 0.0);
    ws.vol
        .par_iter_mut()
        .enumerate()
        .for_each(|(i, v)| *v = p.mass[i] / p.rho[i]);
    let ctx = Ctx {
        x: &p.x,
        vol: &ws.vol,
        kind: &p.kind,
        wall: &p.wall,
        rigid: ff.rigid_types(),
        form,
        dim,
        nt1: ff.ntypes() + 1,
    };
    let colour = |a: usize, b: usize| ff.pair(a as u32, b as u32).colour;

    stress.resize(p.n_total(), Sym3::default());
    ws.force.resize(n, DVec3::ZERO);
    stress[..n]
        .par_iter_mut()
        .zip(ws.force[..n].par_iter_mut())
        .enumerate()
        .for_each(|(i, (o, wf))| {
            let ti = p.kind[i] as usize;
            let xi = p.x[i];
            let pairs = || {
                nl.of(i).iter().filter_map(move |&j| {
                    let j = j as usize;
                    let tj = p.kind[j] as usize;
                    let (h, alpha) = colour(ti, tj)?;
                    let r2 = (xi - p.x[j]).length_squared();
                    let wanted = alpha != 0.0 || form.rigid_walls;
                    (r2 < h * h && wanted).then(|| (j, kernel.f(r2.sqrt(), h)))
                })
            };
            (*o, *wf, _) = particle(
                &ctx,
                i,
                |a, b| colour(a, b).map_or(0.0, |c| c.1),
                |a, b| colour(a, b).map_or(0.0, |c| c.0),
                pairs,
            );
        });
    to_ghosts(stress, n, src);
}

/// Whether [`fused`] computes the stress itself (the per-interface forms), so that the fused
/// path skips the single-vector stress and, with `colour`, the colour pass too.
pub fn fused_replaces_colour_pass(ff: &ForceField) -> bool {
    let form = ff.stress_form();
    form.per_interface && ff.has_surface() && ff.ntypes() < MAX_TYPES
}

/// Fused passes: the per-interface stress of every owned particle (copied to the ghosts),
/// the contact-line force, and with `colour` the α-weighted colour vector of the owned
/// particles (what the colour pass gives, summed per phase). For the forms that are not
/// per-interface, overwrites the stress of `fused::stresses` as [`general`] does. Returns
/// whether it marked the stressed particles for pass C itself (`fused::mark_stressed` is
/// then not needed).
#[allow(clippy::too_many_arguments)]
pub fn fused(
    ff: &ForceField,
    table: &[FusedPair],
    p: &mut Particles,
    nl: &NeighborList,
    s: &mut FusedScratch,
    ws: &mut WallScratch,
    src: &[u32],
    colour: bool,
) -> bool {
    let dim = ff.dim();
    if !needs_per_interface(ff, p, &mut s.stress) {
        return false;
    }
    let form = ff.stress_form();
    let n = p.n_local();
    let nt1 = ff.ntypes() + 1;
    let ctx = Ctx {
        x: &p.x,
        vol: &s.vol,
        kind: &p.kind,
        wall: &p.wall,
        rigid: ff.rigid_types(),
        form,
        dim,
        nt1,
    };
    // the stress is written while the rows (in the same scratch) are read
    let mut stress = std::mem::take(&mut s.stress);
    stress.resize(p.n_total(), Sym3::default());
    ws.force.resize(n, DVec3::ZERO);
    // Particles inside one phase (no other type within h + skin, so no wall either) without
    // a like-pair tension have no stress, no wall force and colour vector 0. Which they are
    // changes only with the list, so the pass visits only the others (about 1,900 of 16,129
    // at nx = 121, in a few runs of the particle order: as a list of their own they are
    // shared evenly between the threads) and the zeros are written once per list.
    let gen = nl.generation;
    if ws.active_gen != gen {
        ws.active.clear();
        ws.active.extend((0..n as u32).filter(|&i| {
            let ti = p.kind[i as usize] as usize;
            s.mixed[i as usize] || table[ti * nt1 + ti].alpha != 0.0
        }));
        ws.active_gen = gen;
    }
    if ws.zeroed_gen != gen {
        stress[..n]
            .par_iter_mut()
            .for_each(|o| *o = Sym3::default());
        ws.force.par_iter_mut().for_each(|f| *f = DVec3::ZERO);
        ws.zeroed_gen = gen;
    }
    if colour && ws.colour_zeroed_gen != gen {
        p.colour[..n].par_iter_mut().for_each(|c| *c = DVec3::ZERO);
        ws.colour_zeroed_gen = gen;
    }
    // The results go straight to their particles, in parallel: the active list ascends, so
    // each piece of it owns the slots from its first particle to the next piece's first, and
    // the outputs split into disjoint slices (a serial scatter of the ~1,900 results after a
    // collect was a tenth of the phase on 2 threads).
    let s_ro = &*s;
    let mut pieces = Vec::with_capacity(ws.active.len().div_ceil(ACTIVE_PIECE));
    let (mut st_rest, mut wf_rest, mut c_rest) =
        (&mut stress[..n], &mut ws.force[..n], &mut p.colour[..n]);
    let mut base = 0;
    for ids in ws.active.chunks(ACTIVE_PIECE) {
        let end = ids[ids.len() - 1] as usize + 1;
        let (st, r) = std::mem::take(&mut st_rest).split_at_mut(end - base);
        st_rest = r;
        let (wf, r) = std::mem::take(&mut wf_rest).split_at_mut(end - base);
        wf_rest = r;
        let (c, r) = std::mem::take(&mut c_rest).split_at_mut(end - base);
        c_rest = r;
        pieces.push((base, ids, st, wf, c));
        base = end;
    }
    pieces.into_par_iter().for_each(|(base, ids, st, wf, c)| {
        ROW_PAIRS.with_borrow_mut(|rp| {
            for &i in ids {
                let i = i as usize;
                rp.fill(nt1, nl, s_ro, i);
                let pairs = &rp.pairs;
                let (si, fi, ci) = particle(
                    &ctx,
                    i,
                    |a, b| table[a * nt1 + b].alpha,
                    |a, b| 1.0 / table[a * nt1 + b].inv_h,
                    || pairs.iter().copied(),
                );
                (st[i - base], wf[i - base]) = (si, fi);
                if colour {
                    c[i - base] = ci;
                }
            }
        })
    });
    to_ghosts(&mut stress, n, src);
    s.stress = stress;
    super::fused::mark_stressed_sparse(s, n, &ws.active, src, gen);
    true
}

/// Adds the contact-line force of the rigid-wall model (computed with the stress) to f.
pub fn wall_force(ff: &ForceField, p: &mut Particles, nl: &NeighborList, ws: &WallScratch) {
    let form = ff.stress_form();
    if !(form.rigid_walls && form.per_interface && ff.has_surface()) {
        return;
    }
    // Only the active particles of the fused path have a wall force (the others hold zeros):
    // a short serial loop instead of a sweep over every particle. The general path fills
    // every entry.
    let n = p.n_local().min(ws.force.len());
    if ws.active_gen == nl.generation && ws.zeroed_gen == nl.generation {
        for &i in &ws.active {
            p.f[i as usize] += ws.force[i as usize];
        }
        return;
    }
    p.f[..n]
        .par_iter_mut()
        .zip(ws.force[..n].par_iter())
        .for_each(|(f, w)| *f += *w);
}

/// Computes the geometry of the rigid walls' particles ([`crate::wall_geometry`]) when the
/// model uses it (the corrected stress with `wall_geometry`, a surface-tension style, some
/// rigid type) for the owned particles (the halo then copies it to the ghosts, `Field::Wall`);
/// otherwise marks every particle as having none. Called at each run's set-up, after the walls
/// are detected. A wall
/// type's geometry uses its largest colour cutoff against a fluid type, and the volumes
/// m/ρ₀ (m/ρ when the wall density is not held).
pub fn set_up_wall_geometry(ff: &ForceField, domain: &crate::Domain, p: &mut Particles) {
    let n = p.n_local();
    let form = ff.stress_form();
    let rigid = ff.rigid_types();
    let wanted = form.rigid_walls
        && form.per_interface
        && form.wall_geometry
        && ff.has_surface()
        && rigid.iter().any(|&r| r);
    if !wanted {
        if p.wall.iter().any(|w| w.is_surface()) {
            p.wall.iter_mut().for_each(|w| *w = WallPoint::NONE);
        }
        return;
    }
    let nt1 = ff.ntypes() + 1;
    let h: Vec<f64> = (0..nt1)
        .map(|t| {
            if !rigid[t] {
                return 0.0;
            }
            (1..nt1)
                .filter(|&b| !rigid[b])
                .filter_map(|b| ff.pair(t as u32, b as u32).colour.map(|c| c.0))
                .fold(0.0, f64::max)
        })
        .collect();
    let types = ff.multiphase_types();
    let held = form.hold_wall_density;
    let label: Vec<u32> = p.kind[..n]
        .iter()
        .map(|&t| if h[t as usize] > 0.0 { t } else { 0 })
        .collect();
    let vol: Vec<f64> = (0..n)
        .map(|i| {
            let t = p.kind[i] as usize;
            let rho = match types[t] {
                Some(tt) if held && label[i] > 0 => tt.rho0,
                _ => p.rho[i],
            };
            p.mass[i] / rho
        })
        .collect();
    let geo = crate::wall_geometry::surface_geometry(domain, &p.x[..n], &vol, &label, &h);
    p.wall[..n].copy_from_slice(&geo);
}

/// Sets the density of owned rigid-wall particles to their type's ρ₀ (of
/// `sph/taitwater/multiphase`) when the stress form holds wall densities and there is a
/// surface-tension style (without one, walls are summed as in the reference); called right after
/// the density sum, before ρ reaches the ghosts.
pub fn hold_wall_density(ff: &ForceField, p: &mut Particles, ws: &mut WallScratch, gen: u64) {
    if !ff.stress_form().hold_wall_density || !ff.has_surface() {
        return;
    }
    let rigid = ff.rigid_types();
    if !rigid.iter().any(|&r| r) {
        return;
    }
    let types = ff.multiphase_types();
    let n = p.n_local();
    // the held particles change only with the list (a rebuild sorts them): a list of them
    // per generation instead of a sweep over every particle each step
    if ws.held_for != Some((gen, n)) {
        ws.held.clear();
        ws.held.extend((0..n as u32).filter_map(|i| {
            let t = p.kind[i as usize] as usize;
            rigid[t]
                .then_some(types[t].map(|tt| (i, tt.rho0)))
                .flatten()
        }));
        ws.held_for = Some((gen, n));
    }
    for &(i, rho0) in &ws.held {
        p.rho[i as usize] = rho0;
    }
}
