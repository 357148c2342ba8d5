//! The neighbour passes that evaluate the interactions: schedulers only, with no physics of
//! their own (the pair terms are the styles' functions in [`crate::physics`]).
//!
//! * [`general`]: every style mix, a gather per pass; the oracle.
//! * [`fused`]: the quintic multiphase styles, each pair evaluated once, in bands whose order
//!   is fixed by the neighbour list.
//! * [`surface_stress`]: the corrected per-interface stress and the rigid-wall model of
//!   `sph/surfacetension`, for either path.
//! * [`transport`]: the transport velocity of `fix meso transport`, after the general force
//!   pass (the fused path does not run with it).

pub mod fused;
pub mod general;
pub mod ghost_stress;
pub mod surface_stress;
pub mod transport;
