//! Helpers shared by the validation tests: the wetting case of given pair tensions, the
//! largest speed, and sampling the second half of a run.
#![allow(dead_code)]

use research::{WallModel, WettingCase};
use sph::{NoHooks, Simulation};

/// The lecture's wetting case with the pair tensions α_gd, α_gw, α_dw.
pub fn tensions(gd: f64, gw: f64, dw: f64) -> WettingCase {
    WettingCase {
        wall: WallModel::Tensions { gd, gw, dw },
        ..WettingCase::default()
    }
}

/// Largest speed.
pub fn max_speed(sim: &Simulation) -> f64 {
    let p = &sim.particles;
    (0..p.n_local())
        .map(|i| p.v[i].length())
        .fold(0.0, f64::max)
}

/// Runs `sim` to `t_end` in `samples` equal chunks and calls `f` after each chunk of the
/// second half (the window over which the wetting tests average).
pub fn each_late_sample(
    sim: &mut Simulation,
    t_end: f64,
    samples: u64,
    mut f: impl FnMut(&Simulation),
) {
    let per = (t_end / sim.dt).round() as u64 / samples;
    sim.run(per, &mut NoHooks).unwrap();
    for k in 1..samples {
        for _ in 0..per {
            sim.step(&mut NoHooks).unwrap();
        }
        if k >= samples / 2 {
            f(sim);
        }
    }
}
