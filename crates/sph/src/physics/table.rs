//! The shape of a style's line in [`super::STYLES`], and what the general force pass hands a
//! style's pair function.

use super::{Arg, ArgError, Coeff, StyleKind};
use crate::kernel::Kernel;
use glam::DVec3;

/// What the passes need of a style.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Needs {
    /// Its pair terms divide by the density, so every particle it touches needs ρ > 0.
    pub density: bool,
    /// It reads the colour gradient (`sph/colorgradient` must run before it).
    pub colour: bool,
    /// It reads or changes the internal energy e.
    pub energy: bool,
}

/// One entry of the style table.
#[derive(Clone, Copy, Debug)]
pub struct Style {
    /// Key.
    pub kind: StyleKind,
    /// The LAMMPS style name.
    pub name: &'static str,
    /// How the `pair_style` line writes it, when not by its name (a keyword after a name).
    pub script: Option<(&'static str, &'static str)>,
    /// The `pair_coeff` words after the two types (and the sub-style name under hybrid).
    pub coeffs: &'static [&'static str],
    /// Whether `pair_style NAME N` takes the "every N steps" argument.
    pub every: bool,
    /// The kernel of its pair terms (the reference fixes it per style).
    pub kernel: Option<Kernel>,
    /// What it needs.
    pub needs: Needs,
    /// One line for `--list-commands` and docs/commands.md.
    pub doc: &'static str,
    /// Parses the `pair_coeff` words of type pair (I, J) into coefficients.
    pub parse: fn(&[Arg], u32, u32) -> std::result::Result<Coeff, ArgError>,
    /// Its part of the force pass; `None` for the styles that have a pass of their own
    /// (density sum, colour gradient, surface stress, contact angle).
    pub force: Option<ForceTerm>,
    /// The equation of state its coefficients give type I, for a Tait style.
    pub eos: Option<fn(&Coeff) -> Option<TaitType>>,
}

/// A style's part of the force pass: a per-particle state computed before the pass, and
/// what each pair within the cutoff adds to particle i.
#[derive(Clone, Copy, Debug)]
pub struct ForceTerm {
    /// The state of one particle, from its fields and the coefficients of the last
    /// `pair_coeff` line naming its type as I (`None` when no line does).
    pub state: fn(Option<&Coeff>, &ParticleState) -> [f64; 2],
    /// What pair (i, j) adds to i, from the pair's coefficients.
    pub pair: fn(&Coeff, &PairState) -> PairTerm,
}

/// The fields of one particle that a [`ForceTerm::state`] may read.
#[derive(Clone, Copy, Debug)]
pub struct ParticleState {
    /// Density.
    pub rho: f64,
    /// Internal energy.
    pub e: f64,
    /// Heat capacity.
    pub cv: f64,
    /// Mass.
    pub mass: f64,
}

/// One pair (i, j) within the cutoff, seen from i: `[i, j]` in the two-element fields.
#[derive(Clone, Copy, Debug)]
pub struct PairState {
    /// r_ij = x_i − x_j.
    pub d: DVec3,
    /// ṽ_ij = ṽ_i − ṽ_j (the integrator's velocity estimate).
    pub v: DVec3,
    /// |r_ij|².
    pub r2: f64,
    /// F_ij = W'(r)/r of the style's kernel at the pair's cutoff.
    pub f: f64,
    /// Masses.
    pub m: [f64; 2],
    /// Densities.
    pub rho: [f64; 2],
    /// Internal energies.
    pub e: [f64; 2],
    /// Heat capacities.
    pub cv: [f64; 2],
    /// Types.
    pub kind: [u32; 2],
    /// The particles' [`ForceTerm::state`].
    pub state: [[f64; 2]; 2],
    /// Which side of the pair is a rigid wall that pushes with the fluid's own pressure
    /// (see [`crate::PairEntry::mirror`]): 0 none, 1 j, 2 i.
    pub mirror: u8,
}

/// What one pair adds to particle i.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairTerm {
    /// Force.
    pub f: DVec3,
    /// dρ/dt.
    pub drho: f64,
    /// de/dt.
    pub de: f64,
}

impl PairTerm {
    /// Nothing.
    pub const ZERO: PairTerm = PairTerm {
        f: DVec3::ZERO,
        drho: 0.0,
        de: 0.0,
    };
}

/// Per-type EOS parameters of a Tait style.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaitType {
    /// Reference density.
    pub rho0: f64,
    /// Sound speed.
    pub c0: f64,
    /// Exponent γ (7 for `sph/taitwater`).
    pub gamma: f64,
    /// Dimensionless background pressure.
    pub pb: f64,
}

/// The phase-change clamp of `sph/heatconduction/phasechange`: type `kind` is computed as if
/// it were at least `tc` when heat flows into it across this pair.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clamp {
    /// The clamped type.
    pub kind: u32,
    /// Saturation temperature.
    pub tc: f64,
}

/// A field of a [`Coeff`] variant as a `pair_coeff` number (the clamp is not one).
pub(super) trait Word {
    fn word(&self) -> Option<f64>;
}

impl Word for f64 {
    fn word(&self) -> Option<f64> {
        Some(*self)
    }
}

impl Word for u32 {
    fn word(&self) -> Option<f64> {
        Some(f64::from(*self))
    }
}

impl Word for Option<Clamp> {
    fn word(&self) -> Option<f64> {
        None
    }
}
