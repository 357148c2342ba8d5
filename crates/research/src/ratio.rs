//! Static 2-D droplets and bubbles at large density ratios: the multiphase stack with one
//! sound speed per phase.
//!
//! The set-up follows Hu & Adams (J. Comput. Phys. 213 (2006) 844) and Adami, Hu & Adams
//! (J. Comput. Phys. 229 (2010) 5011): density from the number density (`sph/rhosum/multiphase`,
//! so the density jump stays sharp), the density-weighted inter-particle pressure and the
//! harmonic-mean viscosity of the unlike pair (`sph/taitwater/multiphase`), and a sound speed
//! per phase chosen so that both phases have the same stiffness `B = ρ₀c²` (γ = 1): a pressure
//! change then compresses the light and the heavy phase by the same fraction, so the light phase
//! stays weakly compressible, and its sound speed is √ratio times the heavy one's — the time
//! step comes from the light phase. The rest pressure P₀ is the same in both phases (a per-type
//! `p_b = 1 − P₀/B`), so the interface is in mechanical equilibrium at the rest densities.

use crate::stack::{multiphase_stack_with, Phase};
use sph::lattice::{Lattice, LatticeStyle};
use sph::physics::StyleKind;
use sph::*;
use std::f64::consts::PI;

/// A static disc of phase 2 in phase 1 in a periodic unit square.
#[derive(Clone, Copy, Debug)]
pub struct RatioCase {
    /// Particles across the unit length.
    pub nx: usize,
    /// ρ_heavy/ρ_light (the heavy phase has ρ = 1).
    pub ratio: f64,
    /// Light inside (a bubble) instead of heavy inside (a droplet).
    pub bubble: bool,
    /// Radius of the disc.
    pub r0: f64,
    /// Surface tension.
    pub sigma: f64,
    /// The heavy phase's sound speed.
    pub c_heavy: f64,
    /// How the light phase's sound speed follows: `c_light = c_heavy · ratio^c_exp` (½: the same
    /// stiffness B in both phases; 0: the same c).
    pub c_exp: f64,
    /// The heavy phase's dynamic viscosity.
    pub eta_heavy: f64,
    /// The light phase's viscosity is `eta_heavy / ratio^eta_exp` (1: the same ν in both).
    pub eta_exp: f64,
    /// The rest pressure P₀ in units of the heavy phase's B = c_heavy² (p_b = 1 − P₀/B).
    pub rest: f64,
    /// Kernel support in spacings.
    pub hf: f64,
    /// The reference's surface stress instead of the corrected one.
    pub reference: bool,
}

impl RatioCase {
    /// The defaults of the study: R = 0.25, σ = 1, c_heavy = 10, the same B, the same ν
    /// (η_heavy = 0.05), P₀ = B, h = 3dx.
    pub fn new(nx: usize, ratio: f64, bubble: bool) -> Self {
        RatioCase {
            nx,
            ratio,
            bubble,
            r0: 0.25,
            sigma: 1.0,
            c_heavy: 10.0,
            c_exp: 0.5,
            eta_heavy: 0.05,
            eta_exp: 1.0,
            rest: 1.0,
            hf: 3.0,
            reference: false,
        }
    }

    /// The phases outside (type 1) and inside (type 2).
    pub fn phases(&self) -> [Phase; 2] {
        let b = self.c_heavy * self.c_heavy;
        let heavy = Phase {
            rho0: 1.0,
            c0: self.c_heavy,
            eta: self.eta_heavy,
            gamma: 1.0,
            pb: 1.0 - self.rest,
        };
        let rho = 1.0 / self.ratio;
        let c0 = self.c_heavy * self.ratio.powf(self.c_exp);
        let light = Phase {
            rho0: rho,
            c0,
            eta: self.eta_heavy / self.ratio.powf(self.eta_exp),
            gamma: 1.0,
            pb: 1.0 - self.rest * b / (rho * c0 * c0),
        };
        if self.bubble {
            [heavy, light]
        } else {
            [light, heavy]
        }
    }

    /// Particle spacing.
    pub fn dx(&self) -> f64 {
        1.0 / self.nx as f64
    }

    /// The smallest of the viscous, capillary and acoustic limits over both phases.
    pub fn dt(&self) -> f64 {
        let dx = self.dx();
        let mut limits = vec![];
        for ph in self.phases() {
            limits.push(timestep::viscous(dx, ph.rho0, ph.eta));
            limits.push(timestep::capillary(dx, ph.rho0, self.sigma));
            limits.push(timestep::acoustic(dx, ph.c0));
        }
        timestep::min_of(&limits)
    }

    /// The simulation: a square lattice, each particle with its phase's ρ₀ and mass ρ₀dx²,
    /// `fix meso` on all, dt from [`RatioCase::dt`].
    pub fn build(&self) -> Simulation {
        let dx = self.dx();
        let domain = Domain::new(
            2,
            DVec3::ZERO,
            DVec3::new(1.0, 1.0, dx),
            [Boundary::Periodic; 3],
        );
        let mut sim = Simulation::new(domain, 2, false).expect("valid box");
        let mut lat = Lattice::new(LatticeStyle::Sq, dx, false, 2);
        lat.origin = [0.5; 3];
        let phases = self.phases();
        for x in lat.points(DVec3::ZERO, DVec3::new(1.0, 1.0, dx), 2, [false; 3]) {
            let kind = if (x - centre()).length() < self.r0 {
                2
            } else {
                1
            };
            let mut p = ParticleInit::new(x, kind, 0);
            p.rho = phases[kind as usize - 1].rho0;
            p.mass = p.rho * dx * dx;
            sim.add_particle(p).expect("particle in the box");
        }
        let s = self.sigma;
        let alpha = vec![vec![0.0; 3], vec![0.0, 0.0, s], vec![0.0, s, 0.0]];
        let surface = if self.reference {
            StyleKind::SurfaceTensionReference
        } else {
            StyleKind::SurfaceTension
        };
        multiphase_stack_with(&mut sim, self.hf * dx, &phases, &alpha, surface, false);
        sim.add_fix(NamedFix {
            id: "i".into(),
            group: 1,
            fix: Fix::Meso,
        });
        sim.dt = self.dt();
        sim
    }

    /// The pressure of particle `i` from its phase's equation of state.
    fn pressure(&self, sim: &Simulation, i: usize) -> f64 {
        let p = &sim.particles;
        let ph = self.phases()[p.kind[i] as usize - 1];
        sph::physics::taitwater_multiphase::pressure(p.rho[i], ph.rho0, ph.c0, ph.gamma, ph.pb)
    }

    /// One sample of the state: the pressure jump (mean inside r < R − 2h minus mean outside
    /// r > R + 2h), the disc's radius from its particles' volumes, the largest speed of each
    /// phase, and how many inner particles are farther than R + 2h from the centre (a broken
    /// or mixed interface).
    pub fn sample(&self, sim: &Simulation) -> Sample {
        let p = &sim.particles;
        let h = self.hf * self.dx();
        let (mut pin, mut nin, mut pout, mut nout) = (0.0, 0.0, 0.0, 0.0);
        let (mut area, mut u_in, mut u_out, mut strays) = (0.0, 0.0f64, 0.0f64, 0);
        for i in 0..p.n_local() {
            let r = (p.x[i] - centre()).length();
            if r < self.r0 - 2.0 * h {
                pin += self.pressure(sim, i);
                nin += 1.0;
            } else if r > self.r0 + 2.0 * h {
                pout += self.pressure(sim, i);
                nout += 1.0;
            }
            let u = p.v[i].length();
            if p.kind[i] == 2 {
                area += p.mass[i] / p.rho[i];
                u_in = u_in.max(u);
                if r > self.r0 + 2.0 * h {
                    strays += 1;
                }
            } else {
                u_out = u_out.max(u);
            }
        }
        Sample {
            dp: pin / nin - pout / nout,
            radius: (area / PI).sqrt(),
            u_in,
            u_out,
            strays,
        }
    }
}

/// See [`RatioCase::sample`].
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    /// p_inside − p_outside.
    pub dp: f64,
    /// The disc's radius from its particles' volumes.
    pub radius: f64,
    /// Largest speed of the inner phase.
    pub u_in: f64,
    /// Largest speed of the outer phase.
    pub u_out: f64,
    /// Inner particles farther than R + 2h from the centre.
    pub strays: usize,
}

fn centre() -> DVec3 {
    DVec3::new(0.5, 0.5, 0.0)
}

/// The result of [`run_static`]: means over the second half of the run.
#[derive(Clone, Copy, Debug)]
pub struct StaticResult {
    /// Mean pressure jump.
    pub dp: f64,
    /// Mean volume radius.
    pub radius: f64,
    /// (Δp − σ/R)/(σ/R) with R the mean volume radius.
    pub err: f64,
    /// Largest speed of the heavy phase over the whole run.
    pub u_heavy: f64,
    /// Largest speed of the light phase over the whole run.
    pub u_light: f64,
    /// Most stray inner particles in any sample.
    pub strays: usize,
    /// Steps run.
    pub steps: u64,
    /// Whether every sample was finite.
    pub finite: bool,
}

/// Runs `case` to time `t_end` with `samples` samples, the second half averaged.
pub fn run_static(case: &RatioCase, t_end: f64, samples: u64) -> StaticResult {
    let mut sim = case.build();
    let n = (t_end / sim.dt).round() as u64;
    let per = (n / samples).max(1);
    let (mut dp, mut rad, mut k) = (0.0, 0.0, 0.0);
    let (mut u_in, mut u_out, mut strays, mut finite) = (0.0f64, 0.0f64, 0, true);
    let mut done = 0;
    while done < n {
        let m = per.min(n - done);
        if done == 0 {
            sim.run(m, &mut NoHooks).expect("run");
        } else {
            for _ in 0..m {
                sim.step(&mut NoHooks).expect("step");
            }
        }
        done += m;
        let s = case.sample(&sim);
        finite &= s.dp.is_finite() && s.u_in.is_finite() && s.u_out.is_finite();
        if !finite {
            break;
        }
        u_in = u_in.max(s.u_in);
        u_out = u_out.max(s.u_out);
        strays = strays.max(s.strays);
        if 2 * done > n {
            dp += s.dp;
            rad += s.radius;
            k += 1.0;
        }
    }
    let (dp, radius) = (dp / k, rad / k);
    let exact = case.sigma / radius;
    let (u_heavy, u_light) = if case.bubble {
        (u_out, u_in)
    } else {
        (u_in, u_out)
    };
    StaticResult {
        dp,
        radius,
        err: (dp - exact) / exact,
        u_heavy,
        u_light,
        strays,
        steps: n,
        finite,
    }
}
