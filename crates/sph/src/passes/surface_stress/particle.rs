//! The corrected surface stress of one particle: its per-interface stress, the rigid walls'
//! normal reaction and the contact-line force (physics::wetting, "rigid walls").

use crate::kernel::Kernel;
use crate::physics::colorgradient;
use crate::physics::surfacetension::Sym3;
use crate::physics::wetting::{interface_stress, pair_band_normalisation, StressForm, MAX_TYPES};
use crate::wall_geometry::{WallFrame, WallPoint};
use glam::DVec3;

/// Read-only inputs of the per-particle function.
pub(super) struct Ctx<'a> {
    pub(super) x: &'a [DVec3],
    /// V = m/ρ of every particle, owned and ghost.
    pub(super) vol: &'a [f64],
    pub(super) kind: &'a [u32],
    /// Wall geometry of every particle, owned and ghost ([`crate::wall_geometry`]).
    pub(super) wall: &'a [WallPoint],
    pub(super) rigid: &'a [bool],
    pub(super) form: StressForm,
    pub(super) dim: usize,
    pub(super) nt1: usize,
}

/// Stress, wall force and α-weighted colour vector `c_i = Σ_b α_ab g_ib` of owned particle
/// `i` (physics::wetting, "rigid walls"). `pairs()` yields `(j, F_ij)` for the neighbours
/// within the colour cutoff (all of them: the wall normal, the distance from the wall and the
/// gradient correction need every neighbour; pairs of a type with α = 0 only feed gradients
/// that are then weighted by 0); `alpha(a, b)` and `h(a, b)` are the colour-gradient tension
/// and cutoff of a type pair.
pub(super) fn particle<I: Iterator<Item = (usize, f64)>>(
    c: &Ctx,
    i: usize,
    alpha: impl Fn(usize, usize) -> f64,
    h: impl Fn(usize, usize) -> f64,
    pairs: impl Fn() -> I,
) -> (Sym3, DVec3, DVec3) {
    let ti = c.kind[i] as usize;
    let walls = c.form.rigid_walls;
    let xi = c.x[i];
    if walls && c.rigid[ti] {
        // a rigid wall has no stress and no wall force, but its colour vector is the colour
        // pass's, as on the general path (it is an output: `dump ... c_colour`)
        let inv_vol_i = 1.0 / c.vol[i];
        let colour = pairs().fold(DVec3::ZERO, |acc, (j, f)| {
            let a = alpha(ti, c.kind[j] as usize);
            acc + colorgradient::pair_factor(a, c.vol[j], inv_vol_i, f) * (xi - c.x[j])
        });
        return (Sym3::default(), DVec3::ZERO, colour);
    }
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
