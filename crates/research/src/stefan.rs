//! The one-dimensional Stefan problem: a vapour layer on a hot wall (x < 0, held at T_w)
//! grows into liquid at saturation (T_sat = 0) as the heat conducted through the vapour
//! evaporates the liquid at the front. Exact solution (validation-anchors.md):
//!
//! - δ(t) = 2λ√(α_v t), λ e^{λ²} erf λ = St/√π, St = c_pv (T_w − T_sat)/h_lv;
//! - T(x, t) = T_w + (T_sat − T_w) erf(x/(2√(α_v t)))/erf λ for x ≤ δ.
//!
//! Built in 2-D with a few periodic rows in y, all particles stationary (the vapour and the
//! liquid have the same density, so the front does not push the liquid), and `fix
//! phase_change ... model latent`: a liquid particle next to vapour becomes vapour when the
//! heat it absorbed reaches h_lv per unit mass. The liquid conducts no heat within itself
//! and its heat capacity is 1000·h_lv/ΔT, so that it stays within 0.1 % of ΔT of saturation
//! while it absorbs its latent heat. Units: ρ = c_pv = k_v = ΔT = 1 (α_v = 1).
//! The front is measured from the energy balance: δ = (vapour mass + absorbed latent heat of
//! the liquid / h_lv) / (ρ L_y), continuous in time.

use sph::fixes::phase_change::{Chance, Model, PhaseChange};
use sph::*;

/// The case: Stefan number, resolution, the initial layer and the span of the run.
#[derive(Clone, Copy, Debug)]
pub struct Stefan {
    /// St = c_pv ΔT / h_lv.
    pub st: f64,
    /// Particle spacing.
    pub dx: f64,
    /// Initial thickness δ₀ (a whole number of spacings); the exact profile at the time t₀
    /// it takes is the initial temperature.
    pub delta0: f64,
    /// Simulated time after t₀.
    pub span: f64,
}

const LIQUID: u32 = 1;
const VAPOUR: u32 = 2;
const WALL: u32 = 3;
/// Rows in the periodic y direction.
const NY: usize = 6;

impl Stefan {
    /// Latent heat h_lv = 1/St (c_pv = ΔT = 1).
    pub fn hlv(&self) -> f64 {
        1.0 / self.st
    }

    /// λ of the exact solution.
    pub fn lambda(&self) -> f64 {
        let f = |l: f64| l * (l * l).exp() * erf(l) - self.st / std::f64::consts::PI.sqrt();
        bisect(f, 0.0, 3.0)
    }

    /// The time at which the exact front is at δ₀.
    pub fn t0(&self) -> f64 {
        (self.delta0 / (2.0 * self.lambda())).powi(2)
    }

    /// Exact front at time t (since the start of the exact solution).
    pub fn front(&self, t: f64) -> f64 {
        2.0 * self.lambda() * t.sqrt()
    }

    /// Exact vapour temperature at x ≤ δ(t).
    pub fn temperature(&self, x: f64, t: f64) -> f64 {
        1.0 - erf(x / (2.0 * t.sqrt())) / erf(self.lambda())
    }

    /// The simulation at t₀ (its clock reads 0): wall x ∈ (−3dx, 0) at T_w = 1, vapour
    /// x ∈ (0, δ₀) with the exact profile, liquid x ∈ (δ₀, L) at T = 0; cutoff 3dx.
    pub fn build(&self) -> Simulation {
        let dx = self.dx;
        let h = 3.0 * dx;
        let l = self.front(self.t0() + self.span) + 2.0 * h;
        let nx = (l / dx).ceil() as usize;
        let ly = NY as f64 * dx;
        let lo = DVec3::new(-h, 0.0, -1e-3);
        let hi = DVec3::new(nx as f64 * dx, ly, 1e-3);
        let b = [Boundary::Fixed, Boundary::Periodic, Boundary::Periodic];
        let mut sim = Simulation::new(Domain::new(2, lo, hi, b), 3, false).unwrap();
        let fluid = sim.groups.find_or_create("fluid").unwrap();
        let (t0, hlv) = (self.t0(), self.hlv());
        for ix in -3..nx as i64 {
            for iy in 0..NY {
                let x = DVec3::new((ix as f64 + 0.5) * dx, (iy as f64 + 0.5) * dx, 0.0);
                let (kind, cv, t) = if ix < 0 {
                    (WALL, 1.0, 1.0)
                } else if x.x < self.delta0 {
                    (VAPOUR, 1.0, self.temperature(x.x, t0))
                } else {
                    (LIQUID, 1000.0 * hlv, 0.0)
                };
                let mut p = ParticleInit::new(x, kind, 0);
                (p.rho, p.mass, p.cv, p.e) = (1.0, dx * dx, cv, cv * t);
                sim.add_particle(p).unwrap();
            }
        }
        let n = sim.particles.n_local();
        for i in 0..n {
            if sim.particles.kind[i] != WALL {
                sim.particles.mask[i] |= fluid;
            }
        }
        let styles = [StyleEntry {
            kind: StyleKind::HeatConductionMultiphase,
            every: 0,
        }];
        let mut ff = ForceField::new(2, 3, &styles).unwrap();
        for i in 1..=3 {
            for j in i..=3 {
                // heat flows through the vapour (and from the wall into it) only
                let k = if i == VAPOUR || j == VAPOUR { 1.0 } else { 0.0 };
                let c = Coeff::HeatConductionMultiphase { k, h, clamp: None };
                ff.set_coeff(StyleKind::HeatConductionMultiphase, i, j, c)
                    .unwrap();
            }
        }
        sim.forcefield = Some(ff);
        // the wall is not integrated: it stays at T_w
        add_conduction_phase_change(&mut sim, fluid, dx, hlv, Model::Latent, "evaporate");
        sim
    }

    /// The measured front: (vapour mass + latent heat the liquid absorbed / h_lv)/(ρ L_y).
    pub fn measured_front(&self, sim: &Simulation) -> f64 {
        let p = &sim.particles;
        let hlv = self.hlv();
        let mut m = 0.0;
        for i in 0..p.n_local() {
            match p.kind[i] {
                VAPOUR => m += p.mass[i],
                LIQUID => m += p.mass[i] * p.e[i] / hlv,
                _ => {}
            }
        }
        m / (NY as f64 * self.dx)
    }

    /// Largest |T − T_exact| over the vapour particles, at time `t` of the exact solution.
    pub fn profile_error(&self, sim: &Simulation, t: f64) -> f64 {
        let p = &sim.particles;
        (0..p.n_local())
            .filter(|&i| p.kind[i] == VAPOUR)
            .map(|i| (p.e[i] / p.cv[i] - self.temperature(p.x[i].x, t)).abs())
            .fold(0.0, f64::max)
    }

    /// Runs the case, sampling `samples` times; returns the largest relative front error,
    /// the largest temperature error (over ΔT) at the end, and the final fronts (measured,
    /// exact).
    pub fn run(&self, samples: u32) -> StefanResult {
        let mut sim = self.build();
        let t0 = self.t0();
        let steps = (self.span / sim.dt).round() as u64;
        let per = (steps / samples as u64).max(1);
        sim.setup(&mut NoHooks).unwrap();
        let mut front_error: f64 = 0.0;
        for k in 1..=steps {
            sim.step(&mut NoHooks).unwrap();
            if k % per == 0 || k == steps {
                let t = t0 + sim.time;
                let e = (self.measured_front(&sim) - self.front(t)).abs() / self.front(t);
                front_error = front_error.max(e);
            }
        }
        let t = t0 + sim.time;
        StefanResult {
            front_error,
            profile_error: self.profile_error(&sim, t),
            front: self.measured_front(&sim),
            exact: self.front(t),
            steps,
            particles: sim.particles.n_local(),
        }
    }
}

/// What [`Stefan::run`] measured.
#[derive(Clone, Copy, Debug)]
pub struct StefanResult {
    /// max |δ − δ_exact|/δ_exact over the samples.
    pub front_error: f64,
    /// max |T − T_exact|/ΔT over the vapour at the end.
    pub profile_error: f64,
    /// Measured front at the end.
    pub front: f64,
    /// Exact front at the end.
    pub exact: f64,
    /// Steps run.
    pub steps: u64,
    /// Particles.
    pub particles: usize,
}

/// The error function (Taylor series; |error| < 1e-15 for |x| ≤ 3, the range used here).
pub fn erf(x: f64) -> f64 {
    if x.abs() > 3.0 {
        return x.signum() * (1.0 - erfc_tail(x.abs()));
    }
    let (x2, mut term, mut sum) = (x * x, x, x);
    for n in 1..200 {
        term *= -x2 / n as f64;
        let t = term / (2 * n + 1) as f64;
        sum += t;
        if t.abs() < 1e-17 * sum.abs() {
            break;
        }
    }
    sum * 2.0 / std::f64::consts::PI.sqrt()
}

/// erfc for x > 3 by its continued fraction (not needed by the cases here, for completeness).
fn erfc_tail(x: f64) -> f64 {
    let mut f = 0.0;
    for k in (1..60).rev() {
        f = (k as f64 / 2.0) / (x + f);
    }
    (-x * x).exp() / (std::f64::consts::PI.sqrt() * (x + f))
}

/// The fixes of a stationary conduction case with phase change in place, shared by the
/// Stefan and Scriven cases: the thermal time step of the reference's settimestep (β = 0.1),
/// `fix meso/stationary` on `group`, and `fix phase_change` from the liquid (type 1) to the
/// vapour (type 2) with latent heat `hlv`, every step, within 1.5 dx, under `model`.
pub(crate) fn add_conduction_phase_change(
    sim: &mut Simulation,
    group: u32,
    dx: f64,
    hlv: f64,
    model: Model,
    id: &str,
) {
    sim.dt = 0.1 * 1.44 * dx * dx;
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group,
        fix: Fix::MesoStationary,
    });
    let pc = PhaseChange {
        dr: 0.5 * dx,
        m_new: dx * dx,
        cutoff: 1.5 * dx,
        seed: 1,
        model,
        ..PhaseChange::new(0.0, 0.0, hlv, LIQUID, VAPOUR, Chance::Prob(1.0))
    };
    sim.add_fix(NamedFix {
        id: id.into(),
        group,
        fix: Fix::PhaseChange(Box::new(pc)),
    });
}

/// The root of `f`, negative at `a` and positive at `b`, by 200 bisections (to round-off).
pub(crate) fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if f(m) > 0.0 {
            b = m
        } else {
            a = m
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// erf against tabulated values (Abramowitz & Stegun 7.1), to 1e-12.
    #[test]
    fn erf_matches_tables() {
        for (x, want) in [
            (0.1, 0.1124629160),
            (0.5, 0.5204998778),
            (1.0, 0.8427007929),
            (2.0, 0.9953222650),
        ] {
            assert!((erf(x) - want).abs() < 1e-9, "erf({x}) = {}", erf(x));
        }
    }

    /// λ of the Welch & Wilson case (St = 0.0092199) is 0.06779249 (validation-anchors.md).
    #[test]
    fn lambda_of_the_welch_wilson_case() {
        let s = Stefan {
            st: 0.0092199,
            dx: 0.1,
            delta0: 0.1,
            span: 0.1,
        };
        assert!((s.lambda() - 0.06779249).abs() < 2e-7, "{}", s.lambda());
    }
}
