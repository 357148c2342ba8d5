//! Shared by the wetting examples: `key=value` arguments, a run looked at in equal chunks, and the fluid speeds of a sample.
#![allow(dead_code)]

use sph::{NoHooks, Simulation};
use std::collections::HashMap;

/// The `key=value` arguments of the command line.
pub struct Args(HashMap<String, String>);

impl Args {
    /// Reads `key=value` arguments (others are ignored).
    pub fn from_env() -> Self {
        Args(
            std::env::args()
                .skip(1)
                .filter_map(|a| {
                    a.split_once('=')
                        .map(|(k, v)| (k.to_string(), v.to_string()))
                })
                .collect(),
        )
    }

    /// The value of `key`, if given.
    pub fn get(&self, key: &str) -> Option<&String> {
        self.0.get(key)
    }

    /// Whether `key` is given.
    pub fn has(&self, key: &str) -> bool {
        self.0.contains_key(key)
    }

    /// The number `key`, or `default`; panics with the key's name on a malformed number.
    pub fn num(&self, key: &str, default: f64) -> f64 {
        self.0.get(key).map_or(default, |v| {
            v.parse()
                .unwrap_or_else(|_| panic!("{key}={v}: not a number"))
        })
    }
}

/// The wall model of the arguments and its Young angle: `theta=` (the angle input, with
/// `gd=`) or the pair tensions `gd= gw= dw=` (default 1, 1, 0.5: the lecture's case 2).
pub fn wall_model(kv: &Args) -> (research::WallModel, f64) {
    use research::WallModel;
    let gd = kv.num("gd", 1.0);
    if kv.has("theta") {
        let theta = kv.num("theta", 90.0);
        (WallModel::Angle { theta, gd }, theta)
    } else {
        let (gw, dw) = (kv.num("gw", 1.0), kv.num("dw", 0.5));
        let young = sph::physics::wetting::young_angle_deg(gd, gw, dw);
        (WallModel::Tensions { gd, gw, dw }, young)
    }
}

/// The initial shape of the wetting examples' droplet: `start=disc` (the lecture's half-disc,
/// `None`), `cap` (a cap at Young's angle) or an angle in degrees; `default` when not given.
pub fn start_angle(kv: &Args, young: f64, default: &str) -> Option<f64> {
    match kv.get("start").map_or(default, String::as_str) {
        "disc" => None,
        "cap" => Some(young),
        a => Some(a.parse::<f64>().expect("start=disc|cap|ANGLE")),
    }
}

/// The sound speed of the wetting examples: `c=C`, or `c=auto`, Morris's condition on the
/// Laplace pressure of the equilibrium cap (density within `delta`, default 1 %) and the
/// interface-stress condition at this spacing for the largest tension, never below the
/// lecture's 10; default 10.
pub fn sound_speed(kv: &Args, nx: usize, wall: research::WallModel, young: f64) -> f64 {
    use research::WallModel;
    if kv.get("c").map(String::as_str) != Some("auto") {
        return kv.num("c", 10.0);
    }
    let r_eq = research::cap_of_half_disc_area(kv.num("r", 0.1875), young).0;
    let (gd, amax) = match wall {
        WallModel::Tensions { gd, gw, dw } => (gd, gd.max(gw).max(dw)),
        WallModel::Angle { gd, .. } => (gd, gd),
    };
    research::laplace_sound_speed(gd, r_eq, 1.0, kv.num("delta", 0.01), 2)
        .max(research::interface_sound_speed(amax, 1.0 / nx as f64, 1.0))
        .max(10.0)
}

/// Sets up `probe` (a fresh build of the same particles, same ids) with the positions,
/// densities and velocities of `state` (velocities zero when `at_rest`: no viscous force),
/// so that its forces are those of `state` under the probe's physics. Returns, for each of
/// the probe's particles, its index in `state` (the probe sorts its particles by cell).
pub fn set_up_probe(probe: &mut Simulation, state: &Simulation, at_rest: bool) -> Vec<usize> {
    let p = &state.particles;
    let index: HashMap<_, _> = (0..p.n_local()).map(|i| (p.id[i], i)).collect();
    let q = &mut probe.particles;
    let order: Vec<usize> = (0..q.n_local()).map(|k| index[&q.id[k]]).collect();
    for (k, &i) in order.iter().enumerate() {
        q.x[k] = p.x[i];
        q.v[k] = if at_rest { sph::DVec3::ZERO } else { p.v[i] };
        q.rho[k] = p.rho[i];
    }
    probe.invalidate();
    // set-up takes ṽ = v (fix meso), which the viscous term reads
    probe.setup(&mut NoHooks).unwrap();
    // set-up may have sorted the particles again
    let q = &probe.particles;
    (0..q.n_local()).map(|k| index[&q.id[k]]).collect()
}

/// Advances `sim` by `n_steps` steps in chunks of `per` (the first chunk through `run`, which
/// sets up; the others step by step, as one run) and calls `sample` after each chunk.
pub fn in_chunks(
    sim: &mut Simulation,
    n_steps: u64,
    per: u64,
    mut sample: impl FnMut(&Simulation),
) {
    let mut done = 0;
    while done < n_steps {
        let k = per.min(n_steps - done);
        if done == 0 {
            sim.run(k, &mut NoHooks).unwrap();
        } else {
            for _ in 0..k {
                sim.step(&mut NoHooks).unwrap();
            }
        }
        done += k;
        sample(sim);
    }
}

/// The samples of the second half of a run: columns of numbers, with their means, standard
/// deviations, largest values and the least-squares slope of one column against another.
#[derive(Default)]
pub struct Window(Vec<Vec<f64>>);

impl Window {
    /// Adds one sample (all samples have the same columns).
    pub fn push(&mut self, row: Vec<f64>) {
        self.0.push(row);
    }

    /// Mean of column `k`.
    pub fn mean(&self, k: usize) -> f64 {
        self.0.iter().map(|r| r[k]).sum::<f64>() / self.0.len() as f64
    }

    /// Standard deviation of column `k` over the samples.
    pub fn sd(&self, k: usize) -> f64 {
        let m = self.mean(k);
        (self.0.iter().map(|r| (r[k] - m).powi(2)).sum::<f64>() / self.0.len() as f64).sqrt()
    }

    /// Largest value of column `k`.
    pub fn max(&self, k: usize) -> f64 {
        self.0
            .iter()
            .map(|r| r[k])
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Least-squares slope of column `k` against column `t`: the drift of a window mean.
    pub fn slope(&self, k: usize, t: usize) -> f64 {
        let (mt, mk) = (self.mean(t), self.mean(k));
        let sxy: f64 = self.0.iter().map(|r| (r[t] - mt) * (r[k] - mk)).sum();
        let sxx: f64 = self.0.iter().map(|r| (r[t] - mt).powi(2)).sum();
        sxy / sxx
    }
}

/// The speeds and the lowest density of the particles `ids` (the fluid of a sample).
pub struct FluidSpeeds {
    /// The fastest particle.
    pub imax: usize,
    /// Its speed.
    pub umax: f64,
    /// RMS speed.
    pub urms: f64,
    /// Lowest density.
    pub rho_min: f64,
}

/// [`FluidSpeeds`] of `ids` (not empty).
pub fn fluid_speeds(p: &sph::Particles, ids: &[usize]) -> FluidSpeeds {
    let imax = ids
        .iter()
        .copied()
        .max_by(|&a, &b| p.v[a].length().total_cmp(&p.v[b].length()))
        .expect("fluid particles");
    let urms =
        (ids.iter().map(|&i| p.v[i].length_squared()).sum::<f64>() / ids.len() as f64).sqrt();
    let rho_min = ids.iter().map(|&i| p.rho[i]).fold(f64::INFINITY, f64::min);
    FluidSpeeds {
        imax,
        umax: p.v[imax].length(),
        urms,
        rho_min,
    }
}
