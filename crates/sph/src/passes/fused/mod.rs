//! The fused multiphase path: when every interacting pair uses quintic-kernel multiphase
//! styles (rhosum/multiphase, colorgradient, taitwater/multiphase, surfacetension,
//! contactangle, heatconduction/multiphase|phasechange) with one cutoff per pair (every
//! multiphase example of the reference), the kernel is evaluated once per pair and step.
//!
//! This path is a scheduler with no physics of its own: the kernel is
//! [`crate::kernel::quintic`] and every pair term is the style's function in
//! [`crate::physics`], the same functions the general passes ([`super::general`]) call; the
//! parity test (tests/parity.rs) compares the two term by term.
//!
//! Each pair is evaluated once, from one of its two rows (see [`FusedScratch`] for the half
//! rows and the bands that keep the sums' order independent of the thread count). Pass A
//! (density, [`density`]) tests each forward candidate, and for the pairs within `h`
//! computes `W` (summed into both densities) and `F = W'/r`, which it stores in the row's F
//! slots. Passes B (colour gradient) and C (forces) ([`forces`]) then read the compact
//! `(j, F)` rows, add each pair's term to both particles and never evaluate a square root or
//! a kernel.

mod density;
mod forces;
mod kernel_block;
mod schedule;
mod virial;

pub use density::{density_and_pairs, RowPairs};
pub use forces::{colour, forces};
pub use virial::virial;

use crate::interactions::{ForceField, TaitType};
use crate::kernel::Kernel;
use crate::particles::Particles;
use crate::physics::surfacetension::Sym3;
use crate::physics::{surfacetension_reference, taitwater_multiphase, Clamp, Coeff, StyleKind};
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
    /// [`crate::interactions::PairEntry::mirror`]).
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
    pub(super) half: Vec<u32>,
    /// `hoff[i]..hoff[i + 1]` indexes `f` for the forward candidates of owned particle i.
    pub(super) hoff: Vec<u32>,
    /// Per owned particle: 1 + its largest forward owned neighbour (0 if none), for the bands.
    pub(super) reach: Vec<u32>,
    /// First particle of each band, and n at the end.
    pub(super) bands: Vec<usize>,
    /// The list generation the layout was derived from.
    pub(super) generation: u64,
    /// F = W'/r of each forward pair within h (the first `count[i]` of row i's slots).
    pub f: Vec<f64>,
    /// Density sums Σ_j W_ij of the owned particles while pass A adds them up.
    pub(super) acc: Vec<f64>,
    /// V = m/ρ.
    pub vol: Vec<f64>,
    /// Pressure from the Tait EOS.
    pub p: Vec<f64>,
    /// Surface stress.
    pub stress: Vec<Sym3>,
    /// Whether each particle's stress is non-zero (most are zero: away from interfaces).
    pub(super) stressed: Vec<bool>,
    /// The list generation since which `stressed` is false outside the active particles
    /// ([`mark_stressed_sparse`]).
    pub(super) stressed_gen: u64,
    /// Whether an owned particle has a particle of another type among its list candidates
    /// (within the list range, h + skin: `layout`); the others have no other type within h
    /// and are inside one phase.
    pub mixed: Vec<bool>,
    /// Position and type packed per particle (pass A).
    pub(super) xk: Vec<[f64; 4]>,
    /// inv_h, w_norm, f_norm, h² per type pair (pass A).
    pub(super) small: Vec<[f64; 4]>,
    /// Per type: all its pairs have the same four numbers of `small` (pass A).
    pub(super) uniform: Vec<bool>,
    /// Per band of pass A: the rejected candidates of the row being partitioned, kept
    /// between steps so that the step loop does not allocate.
    pub(super) row_bufs: Vec<Vec<u32>>,
}

/// The styles the fused passes run: the quintic multiphase styles of the reference's
/// multiphase examples. Any other style on the `pair_style` line sends the force field to
/// the general passes.
const FUSED_STYLES: &[StyleKind] = &[
    StyleKind::RhoSumMultiphase,
    StyleKind::ColorGradient,
    StyleKind::SurfaceTension,
    StyleKind::SurfaceTensionReference,
    StyleKind::ContactAngle,
    StyleKind::TaitWaterMultiphase,
    StyleKind::HeatConductionMultiphase,
    StyleKind::HeatConductionPhaseChange,
];

/// The table of the fused passes, when every style is one of [`FUSED_STYLES`] and every
/// pair uses one cutoff for all its terms; `None` sends the force field to the general
/// passes.
pub fn table(ff: &ForceField) -> Option<Vec<FusedPair>> {
    if !ff.styles().iter().all(|s| FUSED_STYLES.contains(&s.kind)) {
        return None;
    }
    let kernel = Kernel::Quintic.in_dim(ff.dim);
    let nt1 = ff.ntypes + 1;
    let mut out = Vec::with_capacity(ff.table.len());
    for (k, e) in ff.table.iter().enumerate() {
        let (a, b) = ((k / nt1) as u32, (k % nt1) as u32);
        let multiphase = match ff.force_coeff(StyleKind::TaitWaterMultiphase, a, b) {
            Some(Coeff::TaitWaterMultiphase { eta, h, .. }) => Some((eta, h)),
            _ => None,
        };
        let heat = [
            StyleKind::HeatConductionMultiphase,
            StyleKind::HeatConductionPhaseChange,
        ]
        .into_iter()
        .find_map(|s| match ff.force_coeff(s, a, b) {
            Some(Coeff::HeatConductionMultiphase { k, h, clamp }) => Some((k, h, clamp)),
            _ => None,
        });
        let mut hs: Vec<f64> = Vec::new();
        if e.rho_h > 0.0 {
            hs.push(e.rho_h);
        }
        if let Some((h, _)) = e.colour {
            hs.push(h);
        }
        if e.surface_h > 0.0 {
            hs.push(e.surface_h);
        }
        if let Some((_, h)) = multiphase {
            hs.push(h);
        }
        if let Some((_, h, _)) = heat {
            hs.push(h);
        }
        if hs.is_empty() {
            out.push(FusedPair {
                inv_h: 1e300,
                ..FusedPair::default()
            });
            continue;
        }
        let h = hs[0];
        if hs.iter().any(|&x| x != h) {
            return None;
        }
        out.push(FusedPair {
            h2: h * h,
            inv_h: 1.0 / h,
            w_norm: if e.rho_h > 0.0 { kernel.w_norm(h) } else { 0.0 },
            f_norm: kernel.f_norm(h),
            rho: e.rho_h > 0.0,
            alpha: e.colour.map(|c| c.1).unwrap_or(0.0),
            eta: multiphase.map(|m| m.0),
            surface: e.surface_h > 0.0,
            heat: heat.map(|(k, _, c)| (k, c)),
            mirror: e.mirror,
        });
    }
    Some(out)
}

/// One particle of a pair, as [`pair_force`] reads it.
pub(super) struct Side<'a> {
    pub rho: f64,
    pub press: f64,
    /// V².
    pub vol2: f64,
    pub vest: glam::DVec3,
    pub stress: &'a Sym3,
    /// Whether `stress` is non-zero ([`mark_stressed`]).
    pub stressed: bool,
}

/// The force on i from j of the fused styles: `sph/taitwater/multiphase` (pressure and
/// viscosity; a mirroring wall pushes with the fluid particle's pressure) and the surface
/// stress (only where one of the two has one), through the styles' functions; `fk` is the
/// pair's F, `d = r_ij`. Pass C and the virial call it.
#[inline(always)]
pub(super) fn pair_force(
    pe: &FusedPair,
    i: &Side,
    j: &Side,
    fk: f64,
    d: glam::DVec3,
) -> glam::DVec3 {
    let mut f = glam::DVec3::ZERO;
    if let Some(eta) = pe.eta {
        let p_tilde = match pe.mirror {
            0 => taitwater_multiphase::pair_pressure(i.rho, j.rho, i.press, j.press),
            // wetting: a mirroring wall pushes with the fluid particle's pressure
            1 => i.press,
            _ => j.press,
        };
        f = taitwater_multiphase::pair_force(i.vol2 + j.vol2, p_tilde, eta, fk, d, i.vest - j.vest);
    }
    // Π is zero for most particles: the term only where one of the two has a stress
    if pe.surface && (i.stressed || j.stressed) {
        f += crate::physics::surfacetension::pair_force(
            i.vol2, i.stress, i.stressed, j.vol2, j.stress, j.stressed, fk, d,
        );
    }
    f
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
                Some(t) => taitwater_multiphase::pressure(rho, t.rho0, t.c0, t.gamma, t.pb),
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
        .for_each(|(i, o)| *o = surfacetension_reference::stress(p.colour[i], dim));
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
        stressed[i as usize] = stress[i as usize].is_nonzero();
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
        .for_each(|(m, t)| *m = t.is_nonzero());
}
