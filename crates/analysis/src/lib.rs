//! # meniscus-analysis: exact solutions and measurements
//!
//! Pure functions on slices that the validation tests of the meniscus engine compare
//! simulations against. The crate knows nothing of the engine, of files or of scripts.
//!
//! | module | what | source |
//! |---|---|---|
//! | [`contact_angle`] | contact angle of a 2-D sessile droplet from particle data (circle fit and cap height/width) | reference-physics.md `contact_angle`; Kasa 1976, Pratt 1987 |
//! | [`contact_angle_3d`] | contact angle of a 3-D sessile droplet on a flat wall (sphere fit and cap height/base diameter) | Kasa 1976 in 3-D, Chernov 2010 |
//! | [`contact_angle_curved`] | contact angle of a 2-D droplet on a circular wall (a cylinder): circle fit intersected with the wall circle | law of cosines; Kasa 1976, Chernov 2010 |
//! | [`riemann`] | exact Riemann solver for the ideal-gas Euler equations | Toro, *Riemann Solvers and Numerical Methods for Fluid Dynamics*, 3rd ed., ch. 4 |
//! | [`poiseuille`] | start-up plane Poiseuille flow, series solution | Morris, Fox & Zhu 1997, J. Comput. Phys. 136, eq. (21) |
//! | [`heat`] | `erf`/`erfc`, conduction between two semi-infinite media | Carslaw & Jaeger 1959 §2.15; Cleary & Monaghan 1999 |
//! | [`shape`] | gyration tensor (as LAMMPS `compute gyration`), shape anisotropy, equivalent radii | LAMMPS docs; reference-physics.md `droplet_grid` |
//! | [`capillary`] | capillary oscillation frequencies, Laplace pressure, Young's law | Rayleigh 1879, Lamb 1932 §275, Young 1805 |
//! | [`stats`] | tail mean/standard deviation, oscillation period by zero crossings | — |
//!
//! Conventions: SI-agnostic (any consistent units), `f64` everywhere, angles in degrees where a
//! field or function name ends in `_deg`, radians otherwise. Invalid input gives an
//! [`AnalysisError`], never a panic.

#![warn(missing_docs)]

pub mod capillary;
pub mod contact_angle;
pub mod contact_angle_3d;
pub mod contact_angle_curved;
mod fit;
pub mod heat;
pub mod poiseuille;
pub mod riemann;
pub mod sessile;
pub mod shape;
pub mod stats;

use std::fmt;

/// Errors of the measurement and exact-solution functions. Each variant carries the data that
/// explains it.
#[derive(Debug, Clone, PartialEq)]
pub enum AnalysisError {
    /// Slices that must have equal lengths do not.
    LengthMismatch {
        /// Name of the slice that differs.
        what: &'static str,
        /// Its length.
        len: usize,
        /// The length expected (that of the first slice).
        expected: usize,
    },
    /// Fewer points than the method needs.
    TooFewPoints {
        /// What was being counted (e.g. "interface particles above the offset").
        what: &'static str,
        /// How many were found.
        found: usize,
        /// How many are needed.
        needed: usize,
    },
    /// A parameter is out of its valid range (non-positive length, NaN, ...).
    BadParameter {
        /// Parameter name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The condition it violates.
        reason: &'static str,
    },
    /// Young's law has no solution: |cos θ| = |(α_gw − α_dw)/α_gd| > 1 (complete wetting or
    /// complete drying).
    YoungOutOfRange {
        /// The value of cos θ that the tensions give.
        cos_theta: f64,
    },
    /// The initial states of a Riemann problem generate vacuum (Toro §4.6, eq. (4.40)):
    /// `2(c_L + c_R)/(γ − 1) <= u_R − u_L`.
    VacuumGenerated {
        /// The critical velocity difference 2(c_L + c_R)/(γ − 1).
        critical: f64,
        /// The actual u_R − u_L.
        du: f64,
    },
    /// An iteration did not converge.
    NoConvergence {
        /// Which iteration.
        what: &'static str,
        /// Iterations done.
        iterations: usize,
    },
    /// A geometric construction failed (e.g. the fitted circle does not reach the wall line).
    Geometry(&'static str),
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::LengthMismatch { what, len, expected } => {
                write!(f, "slice `{what}` has length {len}, expected {expected}")
            }
            AnalysisError::TooFewPoints { what, found, needed } => {
                write!(f, "too few {what}: found {found}, need at least {needed}")
            }
            AnalysisError::BadParameter { name, value, reason } => {
                write!(f, "parameter `{name}` = {value}: {reason}")
            }
            AnalysisError::YoungOutOfRange { cos_theta } => write!(
                f,
                "Young's law has no angle: cos(theta) = (alpha_gw - alpha_dw)/alpha_gd = {cos_theta} \
                 lies outside [-1, 1] (complete wetting or drying)"
            ),
            AnalysisError::VacuumGenerated { critical, du } => write!(
                f,
                "Riemann data generate vacuum: u_R - u_L = {du} >= 2(c_L + c_R)/(gamma - 1) = {critical}"
            ),
            AnalysisError::NoConvergence { what, iterations } => {
                write!(f, "{what} did not converge in {iterations} iterations")
            }
            AnalysisError::Geometry(msg) => write!(f, "geometry: {msg}"),
        }
    }
}

impl std::error::Error for AnalysisError {}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, AnalysisError>;

/// Check that a parameter is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(AnalysisError::BadParameter {
            name,
            value,
            reason: "must be finite and > 0",
        })
    }
}

/// Check that a parameter is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(AnalysisError::BadParameter {
            name,
            value,
            reason: "must be finite",
        })
    }
}

/// Check that a slice has the expected length.
pub(crate) fn same_len(what: &'static str, len: usize, expected: usize) -> Result<()> {
    if len == expected {
        Ok(())
    } else {
        Err(AnalysisError::LengthMismatch {
            what,
            len,
            expected,
        })
    }
}

/// A tiny deterministic pseudo-random generator (SplitMix64, Steele, Lea & Flood 2014) for the
/// synthetic test data of this crate; not part of the public API.
#[cfg(test)]
pub(crate) struct SplitMix64(pub u64);

#[cfg(test)]
impl SplitMix64 {
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1) with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}
