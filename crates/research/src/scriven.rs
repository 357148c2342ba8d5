//! Growth of a vapour bubble in superheated liquid, the 2-D (cylindrical) analogue of Scriven
//! (1959) for equal phase densities (ε = 1 − ρ_v/ρ_l = 0, Frank 1950): a vapour disc at
//! T_sat = 0 in liquid superheated to T∞ = ΔT grows as the heat conducted from the liquid
//! evaporates it at the interface. With ρ_v = ρ_l the liquid does not move, and in-place
//! changes of type (`fix phase_change ... model enthalpy`) are the whole physics.
//!
//! Exact solution (derived in [`Scriven::beta`]):
//! - R(t) = 2β√(α t);
//! - liquid T(r, t) = T∞ − ΔT·E1(r²/4αt)/E1(β²) for r ≥ R, T = T_sat inside;
//! - β² e^{β²} E1(β²) = Ja = c_p ΔT/h_lv (only for Ja < 1: with equal densities a liquid
//!   with Ja ≥ 1 holds enough heat to evaporate itself and no similarity solution exists).
//!
//! Units: ρ = c_p = k = ΔT = 1 (α = 1), both phases alike, h_lv = 1/Ja. All particles are
//! stationary in a periodic square of side 6R_end (T there stays within 0.2 % of ΔT of T∞).
//! The radius is measured from the vapour area, counting the latent heat the interface
//! holds: A = (N_v m + held/h_lv)/ρ, R = √(A/π), continuous in time.

use sph::fixes::phase_change::Model;
use sph::*;

const LIQUID: u32 = 1;
const VAPOUR: u32 = 2;

/// The case: Jakob number, resolution, the radii the run spans, the model.
#[derive(Clone, Copy, Debug)]
pub struct Scriven {
    /// Ja = c_p ΔT / h_lv (below 1).
    pub ja: f64,
    /// Particle spacing.
    pub dx: f64,
    /// Radius of the seed (the lattice disc's equal-area radius sets the start time).
    pub r0: f64,
    /// Exact radius at the end of the run.
    pub r1: f64,
    /// `Model::Enthalpy` (the interface held at T_sat) or `Model::Latent` (for comparison).
    pub model: Model,
    /// The capillary length of the interface temperature (`capillary d0`; 0: T_sat).
    pub capillary: f64,
    /// The phase-change cutoff over dx.
    pub reach: f64,
    /// The least vapour fraction of a new interface particle (`front φ`; 0: any).
    pub front: f64,
}

impl Scriven {
    /// Latent heat h_lv = 1/Ja (c_p = ΔT = 1).
    pub fn hlv(&self) -> f64 {
        1.0 / self.ja
    }

    /// β of the exact solution. With s = r²/4αt, T = T∞ − ΔT E1(s)/E1(β²) solves the radial
    /// heat equation (T depends on s alone: s T'' + (1 + s) T' = 0, T' ∝ e^{−s}/s) and is T_sat
    /// at r = R = 2β√(αt). There ∂T/∂r = 2ΔT e^{−β²}/(R E1(β²)) and dR/dt = 2β²α/R, so the
    /// interface balance ρ h_lv dR/dt = k ∂T/∂r gives β² e^{β²} E1(β²) = Ja.
    pub fn beta(&self) -> f64 {
        assert!(
            self.ja > 0.0 && self.ja < 1.0,
            "Ja = {} is not in (0, 1)",
            self.ja
        );
        let f = |b: f64| b * b * (b * b).exp() * e1(b * b) - self.ja;
        // f rises from −Ja at 0 towards 1 − Ja
        let mut b = 1.0;
        while f(b) < 0.0 {
            b *= 2.0;
        }
        crate::stefan::bisect(f, 1e-8, b)
    }

    /// Exact radius at time t (since the start of the exact solution).
    pub fn radius(&self, t: f64) -> f64 {
        2.0 * self.beta() * t.sqrt()
    }

    /// The time at which the exact radius is r.
    pub fn time_of(&self, r: f64) -> f64 {
        (r / (2.0 * self.beta())).powi(2)
    }

    /// Exact liquid temperature at r ≥ R(t).
    pub fn temperature(&self, r: f64, t: f64) -> f64 {
        let b = self.beta();
        1.0 - e1(r * r / (4.0 * t)) / e1(b * b)
    }

    /// Side of the periodic box: 6R_end, a whole number of spacings.
    fn side(&self) -> f64 {
        (6.0 * self.r1 / self.dx).ceil() * self.dx
    }

    /// The seed's lattice disc (points with r < r0), its equal-area radius and that radius's
    /// exact time.
    fn seed(&self) -> (usize, f64, f64) {
        let n = (self.side() / self.dx).round() as usize;
        let c = 0.5 * self.side();
        let mut count = 0;
        for ix in 0..n {
            for iy in 0..n {
                let x = (ix as f64 + 0.5) * self.dx - c;
                let y = (iy as f64 + 0.5) * self.dx - c;
                if x * x + y * y < self.r0 * self.r0 {
                    count += 1;
                }
            }
        }
        let r = (count as f64 / std::f64::consts::PI).sqrt() * self.dx;
        (count, r, self.time_of(r))
    }

    /// The simulation at t₀ = time_of(seed radius) (its clock reads 0): the seed at T_sat, the
    /// liquid with the exact profile; cutoff 3dx.
    pub fn build(&self) -> Simulation {
        let dx = self.dx;
        let h = 3.0 * dx;
        let side = self.side();
        let n = (side / dx).round() as usize;
        let c = 0.5 * side;
        let (_, _, t0) = self.seed();
        let lo = DVec3::new(0.0, 0.0, -1e-3);
        let hi = DVec3::new(side, side, 1e-3);
        let b = [Boundary::Periodic; 3];
        let mut sim = Simulation::new(Domain::new(2, lo, hi, b), 2, false).unwrap();
        let fluid = sim.groups.find_or_create("fluid").unwrap();
        for ix in 0..n {
            for iy in 0..n {
                let x = DVec3::new((ix as f64 + 0.5) * dx, (iy as f64 + 0.5) * dx, 0.0);
                let r = (x - DVec3::new(c, c, 0.0)).length();
                let (kind, t) = if r < self.r0 {
                    (VAPOUR, 0.0)
                } else {
                    (LIQUID, self.temperature(r, t0).max(0.0))
                };
                let mut p = ParticleInit::new(x, kind, 0);
                (p.rho, p.mass, p.cv, p.e) = (1.0, dx * dx, 1.0, t);
                sim.add_particle(p).unwrap();
                let i = sim.particles.n_local() - 1;
                sim.particles.mask[i] |= fluid;
            }
        }
        let styles = [StyleEntry {
            kind: StyleKind::HeatConductionMultiphase,
            every: 0,
        }];
        let mut ff = ForceField::new(2, 2, &styles).unwrap();
        for (i, j) in [(1, 1), (1, 2), (2, 2)] {
            let c = Coeff::HeatConductionMultiphase {
                k: 1.0,
                h,
                clamp: None,
            };
            ff.set_coeff(StyleKind::HeatConductionMultiphase, i, j, c)
                .unwrap();
        }
        sim.forcefield = Some(ff);
        crate::stefan::add_conduction_phase_change(
            &mut sim,
            fluid,
            dx,
            self.hlv(),
            self.model,
            "boil",
        );
        for f in &mut sim.fixes {
            if let Fix::PhaseChange(pc) = &mut f.fix {
                pc.capillary = self.capillary;
                pc.cutoff = self.reach * dx;
                pc.front = self.front;
            }
        }
        sim
    }

    /// The heat the phase-change fix holds at the interface.
    fn held(sim: &Simulation) -> f64 {
        sim.fixes
            .iter()
            .find_map(|f| match &f.fix {
                Fix::PhaseChange(pc) => Some(pc.state.held_total()),
                _ => None,
            })
            .unwrap_or(0.0)
    }

    /// The measured radius: √(A/π), A = (vapour mass + held heat/h_lv)/ρ.
    pub fn measured_radius(&self, sim: &Simulation) -> f64 {
        let p = &sim.particles;
        let mv: f64 = (0..p.n_local())
            .filter(|&i| p.kind[i] == VAPOUR)
            .map(|i| p.mass[i])
            .sum();
        ((mv + Self::held(sim) / self.hlv()) / std::f64::consts::PI).sqrt()
    }

    /// Largest |T − T_exact|/ΔT over the liquid particles beyond R(t) + 2dx (nearer, the
    /// interface's own discretisation dominates), at time t of the exact solution.
    pub fn profile_error(&self, sim: &Simulation, t: f64) -> f64 {
        let p = &sim.particles;
        let c = 0.5 * self.side();
        let rmin = self.radius(t) + 2.0 * self.dx;
        (0..p.n_local())
            .filter(|&i| p.kind[i] == LIQUID)
            .filter_map(|i| {
                let r = (p.x[i] - DVec3::new(c, c, 0.0)).length();
                (r > rmin).then(|| (p.e[i] / p.cv[i] - self.temperature(r, t)).abs())
            })
            .fold(0.0, f64::max)
    }

    /// Largest |⟨T⟩ − T_exact|/ΔT over rings of width dx beyond R(t) + 2dx, ⟨T⟩ the mean of
    /// the liquid particles in the ring and T_exact taken at their mean radius: the profile
    /// itself, without the interface's lattice-scale roughness that the largest single
    /// particle's error includes.
    pub fn ring_error(&self, sim: &Simulation, t: f64) -> f64 {
        let p = &sim.particles;
        let c = 0.5 * self.side();
        let rmin = self.radius(t) + 2.0 * self.dx;
        let rings = ((0.5 * self.side() - rmin) / self.dx).floor().max(0.0) as usize;
        let mut acc = vec![(0.0, 0.0, 0usize); rings];
        for i in (0..p.n_local()).filter(|&i| p.kind[i] == LIQUID) {
            let r = (p.x[i] - DVec3::new(c, c, 0.0)).length();
            let k = ((r - rmin) / self.dx).floor();
            if k >= 0.0 && (k as usize) < rings {
                let a = &mut acc[k as usize];
                (a.0, a.1, a.2) = (a.0 + p.e[i] / p.cv[i], a.1 + r, a.2 + 1);
            }
        }
        acc.iter()
            .filter(|a| a.2 > 0)
            .map(|&(t_sum, r_sum, n)| {
                let n = n as f64;
                (t_sum / n - self.temperature(r_sum / n, t)).abs()
            })
            .fold(0.0, f64::max)
    }

    /// Runs the case until the exact radius is r1, sampling `samples` times: the largest
    /// relative radius error, the profile error at the end, the final radii and the R(t)
    /// samples (t of the exact solution, measured, exact).
    pub fn run(&self, samples: u32) -> ScrivenResult {
        let mut sim = self.build();
        let (seed, r_seed, t0) = self.seed();
        let span = self.time_of(self.r1) - t0;
        let steps = (span / sim.dt).round() as u64;
        let per = (steps / samples as u64).max(1);
        sim.setup(&mut NoHooks).unwrap();
        let mut radius_error: f64 = 0.0;
        let mut series = vec![(t0, self.measured_radius(&sim), r_seed)];
        for k in 1..=steps {
            sim.step(&mut NoHooks).unwrap();
            if k % per == 0 || k == steps {
                let t = t0 + sim.time;
                let (r, exact) = (self.measured_radius(&sim), self.radius(t));
                radius_error = radius_error.max((r - exact).abs() / exact);
                series.push((t, r, exact));
            }
        }
        let t = t0 + sim.time;
        ScrivenResult {
            radius_error,
            profile_error: self.profile_error(&sim, t),
            ring_error: self.ring_error(&sim, t),
            radius: self.measured_radius(&sim),
            exact: self.radius(t),
            seed_radius: r_seed,
            seed_particles: seed,
            steps,
            particles: sim.particles.n_local(),
            series,
        }
    }
}

/// What [`Scriven::run`] measured.
#[derive(Clone, Debug)]
pub struct ScrivenResult {
    /// max |R − R_exact|/R_exact over the samples.
    pub radius_error: f64,
    /// max |T − T_exact|/ΔT over the liquid beyond R + 2dx at the end.
    pub profile_error: f64,
    /// max |⟨T⟩ − T_exact|/ΔT over rings of width dx beyond R + 2dx at the end.
    pub ring_error: f64,
    /// Measured radius at the end.
    pub radius: f64,
    /// Exact radius at the end.
    pub exact: f64,
    /// The seed's equal-area radius.
    pub seed_radius: f64,
    /// Particles in the seed.
    pub seed_particles: usize,
    /// Steps run.
    pub steps: u64,
    /// Particles.
    pub particles: usize,
    /// (t, measured R, exact R) at the start and at each sample.
    pub series: Vec<(f64, f64, f64)>,
}

/// The exponential integral E1(x) = ∫ₓ^∞ e^{−u}/u du, x > 0: its power series below 1, its
/// continued fraction (evaluated by Lentz's method) above; relative error below 1e-13.
pub fn e1(x: f64) -> f64 {
    const EULER: f64 = 0.577_215_664_901_532_9;
    if x <= 1.0 {
        // −γ − ln x + Σ_{k≥1} (−1)^{k+1} x^k/(k·k!)
        let (mut term, mut sum) = (1.0, 0.0);
        for k in 1..100 {
            term *= -x / k as f64;
            let t = -term / k as f64;
            sum += t;
            if t.abs() < 1e-17 * sum.abs() {
                break;
            }
        }
        return -EULER - x.ln() + sum;
    }
    // e^{−x}/(x + 1 − 1²/(x + 3 − 2²/(x + 5 − ...)))
    let tiny = 1e-300;
    let mut b = x + 1.0;
    let mut c = 1.0 / tiny;
    let mut d = 1.0 / b;
    let mut f = d;
    for i in 1..200 {
        let a = -((i * i) as f64);
        b += 2.0;
        d = 1.0 / (a * d + b);
        c = b + a / c;
        let delta = c * d;
        f *= delta;
        if (delta - 1.0).abs() < 1e-16 {
            break;
        }
    }
    f * (-x).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// E1 against tabulated values (Abramowitz & Stegun table 5.1, nine decimals), to 1e-9, and
    /// continuous where the method changes.
    #[test]
    fn e1_matches_tables() {
        for (x, want) in [
            (0.1, 1.822_923_958),
            (0.5, 0.559_773_595),
            (1.0, 0.219_383_934),
            (2.0, 0.048_900_511),
            (5.0, 0.001_148_296),
        ] {
            assert!((e1(x) - want).abs() < 1e-9, "E1({x}) = {}", e1(x));
        }
        assert!((e1(1.0 - 1e-12) / e1(1.0 + 1e-12) - 1.0).abs() < 1e-11);
    }

    /// β satisfies its equation (Ja = 0.5: β² e^{β²} E1(β²) = 0.5 to 1e-12), and the profile
    /// is T_sat at the interface and T∞ far away.
    #[test]
    fn beta_solves_the_interface_balance() {
        let s = Scriven {
            ja: 0.5,
            dx: 0.1,
            r0: 0.5,
            r1: 1.0,
            model: Model::Enthalpy,
            capillary: 0.0,
            reach: 1.5,
            front: 0.0,
        };
        let b2 = s.beta().powi(2);
        assert!((b2 * b2.exp() * e1(b2) - 0.5).abs() < 1e-12, "β² = {b2}");
        let t = 0.3;
        assert!(s.temperature(s.radius(t), t).abs() < 1e-12);
        assert!((s.temperature(50.0, t) - 1.0).abs() < 1e-12);
    }
}
