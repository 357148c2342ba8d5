//! Density by kernel summation.
//!
//! * `sph/rhosum` (quadric kernel): `ρ_i = m_i W(0, h_ii) + Σ_{j≠i} m_j W(r_ij, h_ij)`.
//! * `sph/rhosum/multiphase` (quintic, Hu & Adams 2006 eq. 4): `ρ_i = m_i [W(0, h_ii) + Σ_{j≠i} W(r_ij, h_ij)]`,
//!   i.e. the particle's own mass times its number density σ_i = Σ_j W_ij, which keeps density
//!   jumps sharp at interfaces between phases of different density.

/// Which density summation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DensitySum {
    /// Neighbours' masses (single phase).
    MassWeighted,
    /// Own mass times number density (multiphase).
    NumberDensity,
}
