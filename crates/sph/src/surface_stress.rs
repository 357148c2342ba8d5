//! The passes of the corrected surface stress ([`crate::physics::wetting`]): one gather over
//! neighbours per owned particle that sums the colour gradient of each other phase
//! separately and builds `Π_i = Σ_b α_ab |g_ib| (I − n n)` (rigid walls excluded), and the
//! contact-line force of the rigid-wall model; Π is then copied to the ghosts. One version
//! for the general passes ([`crate::forcefield`]) and one for the fused rows
//! ([`crate::fused`]); both call the same per-particle function, so they agree to round-off.
//! They replace the stress that `prepare` / `fused::stresses` computed from the single
//! colour vector when the force field's [`StressForm`] is not the reference's.

use crate::forcefield::{ForceField, Scratch};
use crate::fused::{FusedPair, FusedScratch};
use crate::kernel::Kernel;
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use crate::physics::surface::Sym3;
use crate::physics::wetting::{
    interface_stress, pair_band_normalisation, stress_of, StressForm, MAX_TYPES,
};
use crate::wall_geometry::{WallFrame, WallPoint};
use glam::DVec3;
use rayon::prelude::*;

thread_local! {
    /// Each worker's row buffer for the per-interface pass, kept between steps: a buffer per
    /// rayon job (`for_each_init`) allocated and grew its vectors again in every job, more of
    /// them the more threads split the loop.
    static ROW_PAIRS: std::cell::RefCell<crate::fused::RowPairs> = Default::default();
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

/// Read-only inputs of the per-particle function.
struct Ctx<'a> {
    x: &'a [DVec3],
    /// V = m/ρ of every particle, owned and ghost.
    vol: &'a [f64],
    kind: &'a [u32],
    /// Wall geometry of every particle, owned and ghost ([`crate::wall_geometry`]).
    wall: &'a [WallPoint],
    rigid: &'a [bool],
    form: StressForm,
    dim: usize,
    nt1: usize,
}

/// Stress, wall force and α-weighted colour vector `c_i = Σ_b α_ab g_ib` of owned particle
/// `i` (physics::wetting, "rigid walls"). `pairs()` yields `(j, F_ij)` for the neighbours
/// within the colour cutoff (all of them: the wall normal, the distance from the wall and the
/// gradient correction need every neighbour; pairs of a type with α = 0 only feed gradients
/// that are then weighted by 0); `alpha(a, b)` and `h(a, b)` are the colour-gradient tension
/// and cutoff of a type pair.
fn particle<I: Iterator<Item = (usize, f64)>>(
    c: &Ctx,
    i: usize,
    alpha: impl Fn(usize, usize) -> f64,
    h: impl Fn(usize, usize) -> f64,
    pairs: impl Fn() -> I,
) -> (Sym3, DVec3, DVec3) {
    let ti = c.kind[i] as usize;
    let walls = c.form.rigid_walls;
    if walls && c.rigid[ti] {
        return (Sym3::default(), DVec3::ZERO, DVec3::ZERO);
    }
    let xi = c.x[i];
    let vol_i = c.vol[i];
    let inv_vol_i = 1.0 / vol_i;
    let mut g = [DVec3::ZERO; MAX_TYPES];
    // The own phase is summed in a register: most neighbours of most particles are of the
    // particle's own type, and a running sum in g[t_j] would chain every pair through memory.
    let mut own = DVec3::ZERO;
    let mut mixed = false;
    for (j, f) in pairs() {
        // unit colour gradient of phase t_j seen from i (Hu & Adams 2006, eq. 23):
        // σ_i/σ_j² (−F) r_ij with σ_i/σ_j² = V_j²/V_i
        let vj = c.vol[j];
        let term = (-vj * vj * inv_vol_i * f) * (xi - c.x[j]);
        let tj = c.kind[j] as usize;
        if tj == ti {
            own += term;
        } else {
            g[tj] += term;
            mixed = true;
        }
    }
    g[ti] = own;
    let a_own = alpha(ti, ti);
    if !mixed {
        // inside one phase: no interface, no wall in reach
        let stress = if a_own == 0.0 {
            Sym3::default()
        } else {
            interface_stress(&g[..c.nt1], |b| alpha(ti, b), c.dim, c.form.full_isotropic)
        };
        // (a zero colour vector without a like-pair tension, as for the particles that the
        // fused path skips)
        let colour = if a_own == 0.0 {
            DVec3::ZERO
        } else {
            a_own * own
        };
        return (stress, DVec3::ZERO, colour);
    }
    let g = &g[..c.nt1];
    let colour = g
        .iter()
        .enumerate()
        .fold(DVec3::ZERO, |acc, (b, &gb)| acc + alpha(ti, b) * gb);
    // Π_i = Σ_b α_ab |g_b| (I − n_b n_b), rigid walls left out
    let stress = interface_stress(
        g,
        |b| {
            if walls && c.rigid[b] {
                0.0
            } else {
                alpha(ti, b)
            }
        },
        c.dim,
        c.form.full_isotropic,
    );
    if !walls {
        return (stress, DVec3::ZERO, colour);
    }
    // the wall with the strongest colour gradient, and its unit normal (into the fluid)
    let Some(w) = (0..c.nt1)
        .filter(|&b| c.rigid[b] && g[b] != DVec3::ZERO)
        .max_by(|&a, &b| g[a].length_squared().total_cmp(&g[b].length_squared()))
    else {
        return (stress, DVec3::ZERO, colour);
    };
    // (1) The wall continues the fluid's stress (pairs with wall particles j use Π_j := Π_i,
    // so the divergence next to the wall sees a full kernel), but a rigid wall pushes only
    // along its normal: the tangential part of that reaction is dropped.
    let mut mirror = DVec3::ZERO;
    // the wall normal, the distance from the wall surface and the wall spacing, from the
    // wall particles' geometry (else the nearest particle along the unit colour gradient)
    let mut frame = WallFrame::new(g[w].normalize(), c.form.wall_geometry);
    // L = Σ_{j fluid} (V_j²/V_i)(−F) r_ij⊗r_ij (= I for a full kernel; Bonet & Lok 1999)
    let mut l = glam::DMat3::ZERO;
    for (j, f) in pairs() {
        let d = xi - c.x[j];
        let vj = c.vol[j];
        let tj = c.kind[j] as usize;
        if c.rigid[tj] {
            mirror += ((vol_i * vol_i + vj * vj) * f) * stress.mul(d);
            if tj == w {
                frame.add(d, vj, f, c.wall[j], c.dim);
            }
        } else {
            let k = -vj * vj * inv_vol_i * f;
            l += glam::DMat3::from_cols(k * d.x * d, k * d.y * d, k * d.z * d);
        }
    }
    let (nw, dist, spacing) = frame.finish();
    let mirror = nw * nw.dot(mirror);
    // (2) The contact-line force: the jump of the wall tensions across the contact line,
    // spread over the fluid interfaces' layer within h of the wall:
    // F_i = −V_i Σ_b (α_bw − α_aw) (I − n_w n_w)·L⁻¹g_ib · χ/(D/2), χ = (1 − d/D)₊, ∫χ dd = D/2,
    // with the gradient corrected for the kernel the wall cuts off (each side of a fluid
    // interface holds half of ∫|∇C| = 1, so both sides together carry α_bw − α_aw).
    // band depth D = h − s: every particle closer than D sees wall particles, and on a
    // lattice the kink of χ falls between two rows, so the rows' midpoint sum of χ is D/2
    let depth = h(ti, w) - spacing;
    let chi = (1.0 - dist.max(0.0) / depth).max(0.0);
    if chi == 0.0 || depth <= 0.0 {
        return (stress, mirror, colour);
    }
    if c.dim == 2 {
        l.z_axis = DVec3::Z;
    }
    if l.determinant() <= 1e-6 {
        return (stress, mirror, colour);
    }
    let l_inv = l.inverse();
    let alpha_aw = alpha(ti, w);
    // the band-weighted gradients: χ_i g_ib, or with `pair_band` Σ_{j∈b} ½(χ_i + χ_j) (…)
    // with χ_j from j's height d_i + (x_j − x_i)·n_w over the wall's tangent plane, so that a
    // cross-phase pair weighs the same from both sides (physics::wetting, item 2)
    let mut band = [DVec3::ZERO; MAX_TYPES];
    let scale = if c.form.pair_band {
        for (j, fj) in pairs() {
            let tj = c.kind[j] as usize;
            if c.rigid[tj] || tj == ti {
                continue;
            }
            let chi_j = (1.0 - (dist + (c.x[j] - xi).dot(nw)).max(0.0) / depth).max(0.0);
            let vj = c.vol[j];
            band[tj] += (-vj * vj * inv_vol_i * fj * 0.5 * (chi + chi_j)) * (xi - c.x[j]);
        }
        vol_i / (0.5 * depth * pair_band_kappa(h(ti, w), spacing, c.dim))
    } else {
        for (b, &gb) in g.iter().enumerate() {
            band[b] = chi * gb;
        }
        vol_i / (0.5 * depth)
    };
    let mut f = DVec3::ZERO;
    for (b, &gb) in band[..c.nt1].iter().enumerate() {
        if c.rigid[b] || b == ti || gb == DVec3::ZERO || alpha(ti, b) == 0.0 {
            continue;
        }
        let gc = l_inv * gb;
        let tangential = gc - gc.dot(nw) * nw;
        f -= (alpha(b, w) - alpha_aw) * tangential;
    }
    (stress, mirror + f * scale, colour)
}

/// [`pair_band_normalisation`] of the quintic colour kernel for cutoff `h`, wall spacing `s`
/// and dimension `dim`, kept per thread for the last ratio h/s (a wall's particles share it;
/// the lattice sum costs some hundred kernel evaluations). κ depends on h/s only, which is
/// rounded to 10⁻⁶ for the key: the frame's spacing is a weighted mean whose last bits
/// differ from particle to particle.
fn pair_band_kappa(h: f64, s: f64, dim: usize) -> f64 {
    thread_local! {
        static LAST: std::cell::Cell<(i64, usize, f64)> =
            const { std::cell::Cell::new((0, 0, 1.0)) };
    }
    let key = (h / s * 1e6).round() as i64;
    LAST.with(|last| {
        let (k, d, kappa) = last.get();
        if (k, d) == (key, dim) {
            return kappa;
        }
        let kappa = pair_band_normalisation(Kernel::Quintic.in_dim(dim), key as f64 * 1e-6, 1.0);
        last.set((key, dim, kappa));
        kappa
    })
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
    assert!(
        ff.ntypes() < MAX_TYPES,
        "per-interface stress: too many types"
    );
    true
}

/// General passes: overwrite the stress of `prepare` according to the force field's form
/// (the colour vector stays the one of the colour pass).
pub fn general(ff: &ForceField, p: &Particles, nl: &NeighborList, s: &mut Scratch, src: &[u32]) {
    let dim = ff.dim();
    if !needs_per_interface(ff, p, &mut s.stress) {
        return;
    }
    let form = ff.stress_form();
    let n = p.n_local();
    let kernel = Kernel::Quintic.in_dim(dim);
    // every entry of the wall force is written here: `wall_force` must not take the fused
    // path's active list for it
    (s.wall.active_gen, s.wall.zeroed_gen) = (u64::MAX, u64::MAX);
    s.wall.vol.resize(p.n_total(), 0.0);
    s.wall
        .vol
        .par_iter_mut()
        .enumerate()
        .for_each(|(i, v)| *v = p.mass[i] / p.rho[i]);
    let ctx = Ctx {
        x: &p.x,
        vol: &s.wall.vol,
        kind: &p.kind,
        wall: &p.wall,
        rigid: ff.rigid_types(),
        form,
        dim,
        nt1: ff.ntypes() + 1,
    };
    let colour = |a: usize, b: usize| ff.pair(a as u32, b as u32).colour;

    s.stress.resize(p.n_total(), Sym3::default());
    s.wall.force.resize(n, DVec3::ZERO);
    s.stress[..n]
        .par_iter_mut()
        .zip(s.wall.force[..n].par_iter_mut())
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
    to_ghosts(&mut s.stress, n, src);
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
    crate::fused::mark_stressed_sparse(s, n, &ws.active, src, gen);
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
