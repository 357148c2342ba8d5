//! # sph — the engine of meniscus
//!
//! Multiphase smoothed particle hydrodynamics in 2-D and 3-D, f64: the equations of the
//! lecture "Two Phase Flow and Heat Transfer — SPH" and of the LAMMPS fork
//! lammps-sph-multiphase (density summation, colour gradient, surface stress, Tait and
//! ideal-gas pressure, Morris and artificial viscosity, heat conduction), with a velocity
//! Verlet integrator and the fixes of the reference.
//!
//! The engine knows nothing of scripts, files or terminals: a caller builds a
//! [`Simulation`], gives it particles, a [`ForceField`] and fixes, and drives it with
//! [`Simulation::run`], observing it through [`Hooks`].

pub mod comm;
pub mod compression;
pub mod domain;
pub mod error;
pub mod fixes;
pub mod groups;
pub mod halo;
mod interactions;
pub mod kernel;
pub mod lattice;
pub mod neighbors;
pub mod particles;
mod passes;
pub mod physics;
pub mod region;
mod simulation;
pub mod timestep;
pub mod wall_geometry;

pub use domain::{Boundary, Domain};
pub use error::{Result, SphError};
pub use fixes::transport::Transport;
pub use fixes::{FieldId, Fix, FixOutput, MesoQuantity, NamedFix, RegionSel, Value};
pub use glam::DVec3;
pub use interactions::{ForceField, PairEntry, StyleEntry, TaitType};
pub use kernel::{Kernel, KernelFn};
pub use particles::{ParticleInit, Particles};
pub use physics::wetting::StressForm;
pub use physics::{Clamp, Coeff, StyleKind};
pub use simulation::{
    Control, FullState, Hooks, NeighborSettings, NoHooks, Resume, Schedule, Simulation, Snapshot,
    Timings, View,
};
