//! Colour gradient of `sph/colorgradient` (Hu & Adams 2006, eq. 23, scaled by α):
//!
//! `c_i = Σ_{j≠i} α_{t_i t_j} (σ_i/σ_j²) (−∂W/∂r) e_ij`, `σ = ρ/m`, `e_ij = (x_i − x_j)/r`.
//!
//! With C = 1 for the neighbour's phase and 0 for one's own, this is σ_i Σ_j (C_j/σ_j²) ∇W_ij
//! with the opposite sign; the surface stress is quadratic in c, so the sign never matters.

/// Contribution of one neighbour, as a factor of `r_ij = x_i − x_j`:
/// `α σ_i/σ_j² · (−F)`, `F = (∂W/∂r)/r`.
#[inline(always)]
pub fn pair_factor(alpha: f64, sigma_i: f64, sigma_j: f64, f: f64) -> f64 {
    -alpha * sigma_i / (sigma_j * sigma_j) * f
}
