//! Wetting: the surface stress of the pair-tension model, corrected so that a droplet on a
//! wall of particles meets it at Young's angle, and the contact angle as an input.
//! Diagnosis, experiments and script syntax: docs/wetting.md.
//!
//! # The reference's stress (Hu & Adams 2006, eqs. 25–27, `sph/surfacetension/reference`)
//!
//! One α-weighted colour gradient per particle, `c_i = Σ_b α_ab g_ib` (a = type of i, b every
//! other type), and `Π_i = |c_i| (I/d − n n)`, `n = c/|c|`. Two defects (docs/wetting.md):
//!
//! 1. **The isotropic part I/d.** Across a flat interface the normal stress of `|g|(I/d − nn)`
//!    is `−(1 − 1/d)|g|`, which the fluid balances by a pressure dip of `α (1 − 1/d)|g|` inside
//!    every interface layer (`|g| ~ 1/h`: the dip grows as the resolution is refined, and at a
//!    fixed sound speed it is a density dip `α(1−1/d)|g|/c²`, 0.24 near the contact line at
//!    nx = 121). Between two fluids the dip does not change the tension (the pressure carries
//!    the missing tangential stress), but half of a wall–fluid layer lies in the rigid wall,
//!    whose particles do not build that pressure: there only `α/d` of the tension is carried
//!    tangentially, so the wall pulls the contact line with a fraction of `α_gw − α_dw`.
//! 2. **One vector for several interfaces.** Near the contact line a particle sees two other
//!    phases; `|α_1 g_1 + α_2 g_2| < α_1|g_1| + α_2|g_2|` and the stress of the sum is not the
//!    sum of the interfaces' stresses, so the triple region carries a tension that belongs to
//!    no interface.
//!
//! # The corrected model (`sph/surfacetension`, the default)
//!
//! **Stress.** Each fluid interface on its own, with the tangential projector (Lafaurie et
//! al. 1994; the continuum surface stress whose divergence is the CSF force `−α κ n |∇C|`,
//! Brackbill et al. 1992):
//!
//! `Π_i = Σ_{b ≠ a, b fluid} α_ab |g_ib| (I − n_ib n_ib)`,  `g_ib = Σ_{j ∈ b} (σ_i/σ_j²) (−∂W/∂r) e_ij`,
//!
//! `g_ib` the Hu & Adams (2006, eq. 23) gradient of the colour of phase b seen from i. A flat
//! interface then has no normal stress (no pressure dip) and the interfaces add like the
//! surface energies of Young's balance. The force is unchanged between fluid particles:
//! `f_i = Σ_j (V_i² Π_i + V_j² Π_j)·∇_i W_ij` (pairwise antisymmetric).
//!
//! **Rigid walls** (types all of whose particles are held by `fix setforce 0 0 0`, as the
//! reference's scripts build them) are not a phase of the stress, because a rigid body cannot
//! carry its half of an interface layer nor exert a force along itself at rest:
//!
//! 1. *Normal reaction.* For a fluid particle next to a wall, pairs with wall particles use
//!    `Π_j := Π_i` (the stress continues into the wall, so the discrete divergence sees a
//!    full kernel), and of that reaction only the part along the wall normal `n_w` is kept.
//! 2. *Contact-line force.* The wall–fluid tensions matter only where they jump, at the
//!    contact line, where they pull with `α_gw − α_dw` along the wall (Young's balance):
//!    `F_i = −V_i Σ_b (α_bw − α_aw) (I − n_w n_w)·L_i⁻¹ g_ib · χ_i/(D/2)`,
//!    `χ = (1 − d/D)₊` with d the distance from the wall surface, `D = h − s` (s the wall
//!    spacing: closer particles all see wall particles; `∫χ dd = D/2`), and
//!    `L_i = Σ_{j fluid} (σ_i/σ_j²)(−F_ij) r_ij⊗r_ij` the gradient correction of Bonet & Lok
//!    (1999) for the kernel the wall cuts off. Each side of a fluid interface holds half of
//!    `∫|∇C| = 1`, so both sides together carry the full jump, spread over the interface
//!    layer within h of the wall (not concentrated in the first particle row).
//!
//!    With `StressForm::pair_band` (the default) the band weight belongs to the pair, not
//!    to the particle: `χ_i g_ib` becomes `Σ_{j ∈ b} ½(χ_i + χ_j)(σ_i/σ_j²)(−F_ij) r_ij`,
//!    divided by the lattice normalisation κ of [`pair_band_normalisation`]. A cross-phase
//!    pair then weighs the same from both of its particles, so the two sides of the interface
//!    carry equal halves of the force, as in the continuum. With the particle's own weight
//!    the side whose cross-phase neighbours sit higher above the wall (the phase that meets
//!    the wall in the acute wedge) carries 60 % of it: that uneven split pushes the angles
//!    away from 90° near 20° and 160° and feeds the spurious flow (docs/wetting.md §5.5).
//! 3. *Density.* Wall particles keep their type's ρ₀ instead of the kernel sum (through which
//!    every disturbance of the fluid next to the wall became a wall pressure gradient, i.e.
//!    a force along the wall).
//! 4. *Pressure* (optional, `StressForm::mirror_wall_pressure`): in the pressure term of
//!    a fluid–wall pair the wall pushes with the fluid particle's own pressure, `p̃_ij := p_i`
//!    (a mirror image of the fluid), instead of the density-weighted mean with its own, the
//!    ambient p(ρ₀) when ρ₀ is held. It removes the 3-D bias towards wetting at the lecture's
//!    sound speed; it is off by default (docs/wetting.md §5.4).
//!
//! The wall normal `n_w` and the distance d come from the wall's geometry, computed once per
//! run from its particles ([`crate::wall_geometry`]: the level ½ of the wall's volume
//! fraction, smoothed over 2h), so that they are right for walls of any particle arrangement
//! (walls cut from a lattice at an angle, curved walls); `StressForm::wall_geometry` false
//! takes them from the nearest wall particles instead (right for rows parallel to the surface).
//!
//! The first three are switched together by `StressForm::rigid_walls` / `hold_wall_density`;
//! the fourth by `mirror_wall_pressure`. These switches are research-only: public with the
//! crate feature `ablation` (which the research crate enables for its scans), private in the
//! engine's own build, whose users choose between [`StressForm::CORRECTED`] and
//! [`StressForm::REFERENCE`] by the style's name.
//!
//! # The contact angle as an input (`sph/contactangle`)
//!
//! For a rigid wall only `α_gw − α_dw` enters Young's balance (the wall–fluid tensions do
//! work only when the contact line moves). Given θ (through phase d, against phase g, on wall
//! w) and `α_gd`, the wall tensions are set to `α_dw = α_gd (1 − cos θ)/2`,
//! `α_gw = α_gd (1 + cos θ)/2`: non-negative for every θ, difference `α_gd cos θ`.

pub use super::contactangle::{wall_tensions, young_angle_deg};
use super::surfacetension::Sym3;
use glam::DVec3;

/// Declares [`StressForm`] with its switches' visibility: public only for the research
/// crate's ablation studies (feature `ablation`), so that the engine's own API offers just
/// the two named forms.
macro_rules! stress_form {
    ($vis:vis) => {
        /// How `sph/surfacetension` builds the stress of a particle from its neighbours' colours:
        /// [`StressForm::CORRECTED`] (`sph/surfacetension`, the default) or
        /// [`StressForm::REFERENCE`] (`sph/surfacetension/reference`). Its switches, which take the
        /// corrected model apart one defect at a time, are research-only: they are public with the
        /// crate feature `ablation` (docs/wetting.md), private otherwise.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub struct StressForm {
            /// One stress per interface, summed (true), or the stress of the single α-weighted
            /// colour gradient (false, the reference).
            $vis per_interface: bool,
            /// Isotropic part `|g| I` (true: `|g|(I − nn)`, purely tangential) or `|g| I/d` (false,
            /// the reference).
            $vis full_isotropic: bool,
            /// Rigid walls (types held by `fix setforce 0 0 0`) are not a phase of the stress:
            /// normal reaction of the continued fluid stress and the contact-line force of the
            /// wall-tension jump (module doc) (true), or walls are an ordinary phase (false, the
            /// reference). Needs `per_interface`.
            $vis rigid_walls: bool,
            /// Rigid walls keep the reference density ρ₀ of their type instead of the kernel sum
            /// (which picks up every disturbance of the fluid next to them and turns it, through
            /// the wall's pressure, into a force along the wall) (true), or are summed like a fluid
            /// (false, the reference).
            $vis hold_wall_density: bool,
            /// With `rigid_walls`: the wall normal and the distance from the wall surface come from
            /// the wall's geometry, computed from its particles at set-up
            /// ([`crate::wall_geometry`]; right for any arrangement of the wall particles) (true),
            /// or from the nearest wall particles (the unit wall colour gradient, the nearest
            /// particle along it less half a spacing; right for particle rows parallel to the
            /// surface) (false).
            $vis wall_geometry: bool,
            /// With `rigid_walls`: in the pressure term of a fluid–wall pair the inter-particle
            /// pressure is the fluid particle's own, `p̃ = p_i`, as if the wall were the fluid's
            /// mirror image, so that the wall holds up whatever pressure the fluid has next to it
            /// (true); or the density-weighted mean `(ρ_w p_i + ρ_i p_w)/(ρ_i + ρ_w)` with the
            /// wall's own pressure, the ambient p(ρ₀) when ρ₀ is held (false, the default and the
            /// reference). With the wall's own pressure a droplet's base, at p(ρ₀) plus the Laplace
            /// pressure, is held up by about half of the latter; in 3-D (twice the 2-D Laplace
            /// pressure) that sets every angle 2–5° below Young at c = 10, which the mirror
            /// removes; in 2-D the two agree within about 1° at nx ≥ 60, but the mirror misses a
            /// Bond-number-1 drop by 6° at nx = 40, c = 25, so it is not the default
            /// (docs/wetting.md §5.4).
            $vis mirror_wall_pressure: bool,
            /// With `rigid_walls`: the contact-line force's band weight χ of a cross-phase pair is
            /// the mean of its two particles' weights, `½(χ_i + χ_j)` (module doc), so that both
            /// sides of a fluid interface carry half of the force (true, the default); or each
            /// particle's own `χ_i` (false, the earlier model), with which the phase in the acute
            /// wedge carries 60 % of it.
            $vis pair_band: bool,
        }
    };
}

#[cfg(feature = "ablation")]
stress_form!(pub);
#[cfg(not(feature = "ablation"))]
stress_form!(pub(crate));

impl StressForm {
    /// The reference's stress `|c|(I/d − nn)` of the summed colour gradient, walls as a phase.
    pub const REFERENCE: StressForm = StressForm {
        per_interface: false,
        full_isotropic: false,
        rigid_walls: false,
        hold_wall_density: false,
        wall_geometry: false,
        mirror_wall_pressure: false,
        pair_band: false,
    };
    /// The corrected model (module doc; default).
    pub const CORRECTED: StressForm = StressForm {
        per_interface: true,
        full_isotropic: true,
        rigid_walls: true,
        hold_wall_density: true,
        wall_geometry: true,
        mirror_wall_pressure: false,
        pair_band: true,
    };
}

/// The normalisation κ of the pair-averaged band weight (`StressForm::pair_band`) for the
/// colour kernel `kernel` of cutoff `h` and a wall of spacing `s`: the ratio of the
/// contact-line force with the weight `½(χ_i + χ_j)` per cross-phase pair to the force with
/// each particle's own `χ_i`, which integrates to the wall-tension jump exactly (`∫χ dd = D/2`).
///
/// Evaluated on the simple cubic (square) lattice of spacing s filling the half-space above a
/// flat wall, split by a plane interface normal to the wall: a particle in row k at height
/// `(k + ½)s` has `χ_k = (1 − (k + ½)s/D)₊`, `D = h − s`, and its tangential corrected
/// gradient is `(L⁻¹g)_x = g_x / L_xx(k)` (L is diagonal there by symmetry). The two weights
/// differ only in how rows of unequal χ share a pair: `½(χ_k + χ_k')` against `χ_k`, and the
/// rows nearest the wall, with the smallest L_xx, have the largest χ, so κ < 1 (0.954 for the
/// quintic kernel with h = 3s in 2-D). It depends only on the kernel, h/s and the dimension
/// (the ratio is the same for every angle of the interface: docs/wetting.md §5.5).
pub fn pair_band_normalisation(kernel: crate::kernel::KernelFn, h: f64, s: f64) -> f64 {
    let dim = kernel.dim;
    let depth = h - s;
    if depth <= 0.0 {
        return 1.0;
    }
    let chi = |k: i64| (1.0 - (k as f64 + 0.5) * s / depth).max(0.0);
    let reach = (h / s).ceil() as i64 + 1;
    let lateral: Vec<i64> = if dim == 3 {
        (-reach..=reach).collect()
    } else {
        vec![0]
    };
    // L_xx of a particle in row k: every fluid site of the half-space within h
    let l_xx = |k: i64| {
        let mut l = 0.0;
        for dk in -k..=reach {
            for dm in -reach..=reach {
                for &dl in &lateral {
                    let (rx, ry, rz) = (dm as f64 * s, dk as f64 * s, dl as f64 * s);
                    let r = (rx * rx + ry * ry + rz * rz).sqrt();
                    if r > 0.0 {
                        l += -kernel.f(r, h) * rx * rx;
                    }
                }
            }
        }
        l * s.powi(dim as i32)
    };
    let (mut own, mut pair) = (0.0, 0.0);
    // particles of phase a at x = −(m + ½)s in the band rows, partners of phase b at
    // x = (m' + ½)s in every row within reach
    let mut k = 0;
    while chi(k) > 0.0 {
        let lk = l_xx(k);
        for m in 0..reach {
            for mb in 0..reach {
                for kb in (k - reach).max(0)..=k + reach {
                    for &dl in &lateral {
                        let rx = -(m as f64 + 0.5) * s - (mb as f64 + 0.5) * s;
                        let (ry, rz) = ((k - kb) as f64 * s, dl as f64 * s);
                        let r = (rx * rx + ry * ry + rz * rz).sqrt();
                        let q = -kernel.f(r, h) * rx / lk;
                        own += chi(k) * q;
                        pair += 0.5 * (chi(k) + chi(kb)) * q;
                    }
                }
            }
        }
        k += 1;
    }
    if own == 0.0 {
        1.0
    } else {
        pair / own
    }
}

/// Largest number of types the per-interface stress supports (one accumulator per type).
pub const MAX_TYPES: usize = 16;

/// `|g| (β I − n n)`, `n = g/|g|`, β = 1 (`full`) or 1/d, in dimension `dim` (zz = 0 in 2-D);
/// 0 when `|g| ≤ 1e−12`.
#[inline]
pub fn stress_of(g: DVec3, dim: usize, full: bool) -> Sym3 {
    let n2 = g.length_squared();
    let n = n2.sqrt();
    if n <= 1e-12 {
        return Sym3::default();
    }
    let iso = if full { n2 } else { n2 / dim as f64 };
    let inv = 1.0 / n;
    let zz = if dim == 3 { iso - g.z * g.z } else { 0.0 };
    Sym3([
        inv * (iso - g.x * g.x),
        inv * (iso - g.y * g.y),
        inv * zz,
        -inv * g.x * g.y,
        -inv * g.x * g.z,
        -inv * g.y * g.z,
    ])
}

/// The per-interface stress `Σ_b α_b stress_of(g_b)` from the per-type colour gradients `g`
/// (indexed by type) and the (weighted) tensions `alpha` of the particle's type against each type.
#[inline]
pub fn interface_stress(g: &[DVec3], alpha: impl Fn(usize) -> f64, dim: usize, full: bool) -> Sym3 {
    let mut t = Sym3::default();
    for (b, &gb) in g.iter().enumerate() {
        let a = alpha(b);
        if a != 0.0 && gb != DVec3::ZERO {
            t = Sym3::combine(1.0, &t, a, &stress_of(gb, dim, full));
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    /// κ of the pair-averaged band weight on the lattice: the static cap of
    /// `tests/wetting.rs::contact_line_force_integrates_to_young` measures, with the pair
    /// weight and no κ, a contact-line force 4.597 % below α cos θ at every angle (30°–160°,
    /// nx = 40, quintic, h = 3s), so κ must be 0.95403 to 10⁻⁴ (the lattice sum and the cap's
    /// particle sum are the same sum when the kink of χ falls between rows). Independent of
    /// the spacing's scale; below 1 in 3-D too.
    #[test]
    fn pair_band_normalisation_is_the_lattice_ratio() {
        use crate::kernel::Kernel;
        let k2 = Kernel::Quintic.in_dim(2);
        let kappa = pair_band_normalisation(k2, 3.0, 1.0);
        assert!((kappa - 0.95403).abs() < 1e-4, "{kappa}");
        let scaled = pair_band_normalisation(k2, 3.0 / 121.0, 1.0 / 121.0);
        assert!((scaled - kappa).abs() < 1e-12);
        let k3 = pair_band_normalisation(Kernel::Quintic.in_dim(3), 3.0, 1.0);
        assert!(k3 > 0.8 && k3 < 1.0, "{k3}");
        // no band (h ≤ s): nothing to normalise
        assert_eq!(pair_band_normalisation(k2, 1.0, 1.0), 1.0);
    }

    /// The corrected stress of a flat interface is purely tangential with trace (d−1)|g|:
    /// no normal stress, so no pressure dip.
    #[test]
    fn full_form_is_tangential() {
        let g = DVec3::new(0.0, 2.0, 0.0);
        let t = stress_of(g, 2, true);
        assert_eq!(t.mul(DVec3::Y), DVec3::ZERO);
        assert!((t.mul(DVec3::X).x - 2.0).abs() < 1e-15);
        let t3 = stress_of(g, 3, true);
        assert!((t3.0[0] + t3.0[1] + t3.0[2] - 4.0).abs() < 1e-15);
    }
}
