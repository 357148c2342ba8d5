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
    /// `Simulation::new` with no atom type.
    #[error("the box needs at least one atom type")]
    NoTypes,
    /// A box axis whose upper bound is not above its lower one.
    #[error("box axis {axis} has lo {lo} ≥ hi {hi}")]
    EmptyBoxAxis {
        /// The axis, 0-based.
        axis: usize,
        /// Its lower bound.
        lo: f64,
        /// Its upper bound.
        hi: f64,
    },
    /// A type without a mass where masses are per type (`atom_style meso`).
    #[error(
        "no mass set for type {kind} (atom_style meso takes masses per type: `mass {kind} VALUE`)"
    )]
    MissingTypeMass {
        /// The type.
        kind: u32,
    },
    /// A particle without a usable density where its pair styles divide by it.
    #[error("particle {id} (type {kind}) has density {rho}: its pair styles divide by ρ (`set ... meso_rho VALUE`)")]
    BadDensity {
        /// Particle id.
        id: u64,
        /// Its type.
        kind: u32,
        /// Its density.
        rho: f64,
    },
    /// A group beyond the 32 that the group masks hold.
    #[error("cannot create group '{name}': {max} groups exist already")]
    TooManyGroups {
        /// The group asked for.
        name: String,
        /// How many groups there can be.
        max: usize,
    },
    /// `group all delete`.
    #[error("cannot delete group 'all'")]
    DeleteGroupAll,
    /// A group name that no group has.
    #[error("group '{name}' does not exist")]
    UnknownGroup {
        /// The name.
        name: String,
    },
    /// `sph/contactangle` with a type repeated among its three.
    #[error("sph/contactangle needs three different types (phase {phase}, wall {wall}, against {against})")]
    ContactAngleTypes {
        /// The phase type.
        phase: u32,
        /// The wall type.
        wall: u32,
        /// The type the angle is measured against.
        against: u32,
    },
    // For the force field's and the styles' checks (interactions/mod.rs, physics/*.rs):
    /// A style named twice on the `pair_style` line.
    #[error("pair style {style} is listed twice on the pair_style line")]
    DuplicateStyle {
        /// Style name.
        style: &'static str,
    },
    /// Two styles that exclude each other on one `pair_style` line.
    #[error("{first} and {second} cannot be combined")]
    ExclusiveStyles {
        /// The first style's name.
        first: &'static str,
        /// The second style's name.
        second: &'static str,
    },
    /// A style that supports fewer atom types than the box has.
    #[error("{style} supports at most {max} atom types (the box has {ntypes})")]
    TooManyTypes {
        /// Style name.
        style: &'static str,
        /// Most types it supports.
        max: usize,
        /// Types of the box.
        ntypes: usize,
    },
    /// A `pair_coeff` for a style that the `pair_style` line does not list.
    #[error("pair_coeff names style {style} which is not on the pair_style line")]
    StyleNotListed {
        /// Style name.
        style: &'static str,
    },
    /// An interface clamp on a like pair.
    #[error("{style}: a clamp needs two different types (got {i} {j})")]
    ClampLikePair {
        /// Style name.
        style: &'static str,
        /// First type.
        i: u32,
        /// Second type.
        j: u32,
    },
    /// An interface clamp on a type outside its pair.
    #[error("clamped type {kind} is neither {i} nor {j}")]
    ClampTypeNotInPair {
        /// The clamped type.
        kind: u32,
        /// First type of the pair.
        i: u32,
        /// Second type of the pair.
        j: u32,
    },
    /// Coefficients given as numbers, not as many as the style takes.
    #[error("pair_coeff for {style} takes {} numbers ({}), got {got}", .names.len(), .names.join(" "))]
    CoeffCount {
        /// Style name.
        style: &'static str,
        /// The names of its coefficients, in order.
        names: &'static [&'static str],
        /// How many numbers were given.
        got: usize,
    },
    /// Typed coefficients of another style than the one named with them.
    #[error("coefficients {coeffs} do not belong to pair style {style}")]
    CoeffStyleMismatch {
        /// Style name.
        style: &'static str,
        /// The coefficients as `{:?}` prints them (this module sits below the styles).
        coeffs: String,
    },
    /// A coefficient that a style's parser rejects, in the parser's words (they name the
    /// style, the coefficient and the value).
    #[error("{message}")]
    BadCoefficient {
        /// The parser's message.
        message: String,
    },
    /// `fix phase_change` under per-type masses.
    #[error("fix {fix}: phase_change needs per-particle masses (atom_style meso/multiphase)")]
    PhaseChangeTypeMass {
        /// Fix ID.
        fix: String,
    },
    /// `fix phase_change` naming a type the box does not have.
    #[error("fix {fix}: phase_change {what} {kind} is outside the box's types 1..={ntypes}")]
    PhaseChangeType {
        /// Fix ID.
        fix: String,
        /// `from_type` or `to_type`.
        what: &'static str,
        /// The type given.
        kind: u32,
        /// Types of the box.
        ntypes: u32,
    },
    /// `fix phase_change` whose cutoff reaches beyond the pair lists.
    #[error("fix {fix}: phase_change cutoff {cutoff} exceeds the largest pair cutoff {max} (its neighbours come from the pair list)")]
    PhaseChangeCutoff {
        /// Fix ID.
        fix: String,
        /// The fix's cutoff.
        cutoff: f64,
        /// The largest pair cutoff.
        max: f64,
    },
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
    /// Another process failed at the same point; it reports the cause.
    #[error("stopped: another process failed at step {step}")]
    OtherProcess {
        /// Step of the failure.
        step: u64,
    },
    /// A feature that runs on one process only, asked of several.
    #[error("{what} is not distributed yet: run it on one process (mpirun -np 1)")]
    NotDistributed {
        /// The feature.
        what: &'static str,
    },
    /// The decomposition cannot hold the set-up (sub-domains thinner than the ghost range).
    #[error("domain decomposition: {0}")]
    Decomposition(String),
}

/// Result with [`SphError`].
pub type Result<T> = std::result::Result<T, SphError>;
