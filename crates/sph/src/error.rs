//! Typed errors of the engine. The script layer adds file, line and column.

use thiserror::Error;

/// What can go wrong inside the engine.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SphError {
    /// A parameter out of its valid range.
    #[error("invalid parameter {name} = {value}: {why}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The rule it breaks.
        why: &'static str,
    },
    /// A type outside `1..=ntypes`.
    #[error("particle type {kind} is outside 1..={ntypes}")]
    UnknownType {
        /// The type.
        kind: u32,
        /// Number of types of the box.
        ntypes: u32,
    },
    /// A pair of types that a style needs but no `pair_coeff` gave.
    #[error("pair style {style}: no coefficients for types {i} {j}")]
    MissingPair {
        /// Style name.
        style: &'static str,
        /// First type.
        i: u32,
        /// Second type.
        j: u32,
    },
    /// A particle without a usable mass.
    #[error("particle {id} (type {kind}) has mass {mass}: every particle needs a positive mass (`mass` or `set ... mass`)")]
    BadMass {
        /// Particle id.
        id: u64,
        /// Its type.
        kind: u32,
        /// Its mass.
        mass: f64,
    },
    /// Something else that makes the set-up unusable.
    #[error("{0}")]
    Setup(String),
    /// The state stopped being finite or a particle left the box.
    #[error("blow-up at step {step}: particle {id} (type {kind}) {what}")]
    BlowUp {
        /// Step at which it was detected.
        step: u64,
        /// Particle id.
        id: u64,
        /// Its type.
        kind: u32,
        /// What is wrong, with the values.
        what: String,
    },
    /// A callback of the host (script-defined values, output) failed.
    #[error("{0}")]
    Host(String),
}

/// Result with [`SphError`].
pub type Result<T> = std::result::Result<T, SphError>;
