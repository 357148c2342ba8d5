//! # research — the cases and scans behind the engine's validation
//!
//! Ready-made cases built through the public API of [`sph`]: the same set-ups the
//! reference examples build with scripts (the lecture's contact-angle case and its wetting
//! variants, a droplet on a cylinder or a tilted wall, square_to_sphere), and the sizes
//! that follow from their physics. The validation tests, the scan examples and the
//! benchmarks of this crate build on them; the engine itself does not.

pub mod bubble;
pub mod cylinder;
pub mod lamb;
pub mod oscillation;
mod ratio;
pub mod scriven;
mod sizing;
mod square_to_sphere;
mod stack;
pub mod stefan;
mod wetting;

pub use ratio::{run_static, RatioCase, Sample, StaticResult};
pub use sizing::{
    cap_of_half_ball, cap_of_half_disc_area, cap_of_hemisphere_volume, interface_sound_speed,
    laplace_sound_speed, stable_background_pressure,
};
pub use square_to_sphere::square_to_sphere;
pub use stack::{multiphase_stack, multiphase_stack_with, Phase};
pub use wetting::{contact_angle, wetting, WallModel, WettingCase};
