//! The mode-2 oscillation of a 2-D droplet in a periodic box, measured against Lamb's period
//! and the viscous normal mode of [`crate::lamb`].
//!
//! A disc of phase 2 (ρ = `ratio`) of radius `r0` in phase 1 (ρ = 1) in a periodic square of
//! side `l` (dx = l/nx), η in both, p = c²(ρ/ρ₀ − p_b) (one stiffness, the sound speed
//! c/√ρ₀ in each phase), σ = 1, h = hf·dx, the multiphase
//! stack of [`crate::multiphase_stack_with`]. The droplet starts round with the potential flow
//! of its second mode, φ = a r² cos 2θ inside and φ = −a R⁴ r⁻² cos 2θ outside (the normal
//! speed is continuous at R), scaled so that the largest speed is `u`; or, with `eps` > 0, at
//! rest with the shape r = R(1 + ε cos 2θ); or, with `mode`, round with the velocity field of
//! the viscous normal mode itself (its vorticity layers included), scaled so that the radial
//! speed at R is `u`. Its deformation D(t) = Σ m (x² − y²) over the
//! droplet's particles about their centre of mass is fitted, over t ≥ T/2, by a damped sine
//! `e^{−γt}(a cos ωt + b sin ωt) + c`; the period is 2π/ω. R is the radius of the
//! droplet's particle volumes (it is compressed by the Laplace pressure).

use crate::lamb::{lamb_omega, viscous_mode, Mode, TwoFluids};
use crate::{multiphase_stack_with, Phase};
use sph::lattice::{Lattice, LatticeStyle};
use sph::*;
use std::f64::consts::PI;

/// The case; [`Oscillation::default`] is R/dx = 12, ρ 1:1, c = 20, η = 0.02, the corrected
/// stress.
#[derive(Clone, Copy, Debug)]
pub struct Oscillation {
    pub nx: usize,
    pub l: f64,
    pub r0: f64,
    pub ratio: f64,
    pub u: f64,
    pub eps: f64,
    /// Start round with the velocity field of the viscous normal mode (instead of the
    /// potential flow), so that no other mode is excited.
    pub mode: bool,
    pub hf: f64,
    pub c0: f64,
    pub eta: f64,
    pub pb: f64,
    pub reference: bool,
    pub transport: Option<Transport>,
}

impl Default for Oscillation {
    fn default() -> Self {
        Self {
            nx: 60,
            l: 1.0,
            r0: 0.2,
            ratio: 1.0,
            u: 0.4,
            eps: 0.0,
            mode: false,
            hf: 3.0,
            c0: 20.0,
            eta: 0.02,
            pb: 0.0,
            reference: false,
            transport: None,
        }
    }
}

/// What a run measured, and the theories at its radius.
#[derive(Clone, Debug)]
pub struct Measured {
    /// The droplet's mean volume radius.
    pub r: f64,
    /// The fit's period and damping rate, and its rms residual over the rms signal.
    pub period: f64,
    pub gamma: f64,
    pub misfit: f64,
    /// Twice the mean spacing of the crossings of D (smoothed over a tenth of a period)
    /// with its running mean, after the first half period; NaN with fewer than 3.
    pub period_crossings: f64,
    /// Lamb's inviscid period, and the viscous mode's period and damping rate.
    pub lamb: f64,
    pub viscous: f64,
    pub viscous_gamma: f64,
    /// (t, D) at every step.
    pub trace: Vec<(f64, f64)>,
}

impl Oscillation {
    /// Phase of reference density ρ₀: the sound speed c/√ρ₀ gives both phases the same
    /// stiffness B = c²ρ₀ (that of the outer ρ₀ = 1), so that their rest pressures B(1 − p_b)
    /// are equal at any density ratio.
    fn phase(&self, rho0: f64) -> Phase {
        Phase {
            rho0,
            c0: self.c0 / rho0.sqrt(),
            eta: self.eta,
            gamma: 1.0,
            pb: self.pb,
        }
    }

    /// The simulation, ready to run.
    pub fn build(&self) -> Simulation {
        let s = self;
        let dx = s.l / s.nx as f64;
        let domain = Domain::new(
            2,
            DVec3::ZERO,
            DVec3::new(s.l, s.l, dx),
            [Boundary::Periodic; 3],
        );
        let mut sim = Simulation::new(domain, 2, false).unwrap();
        let mut lat = Lattice::new(LatticeStyle::Sq, dx, false, 2);
        lat.origin = [0.5; 3];
        let c = DVec3::new(0.5 * s.l, 0.5 * s.l, 0.0);
        let r4 = s.r0.powi(4);
        // φ = a(x² − y²) inside: |∇φ| = 2a r, largest at R
        let a = s.u / (2.0 * s.r0);
        // the viscous mode, in the phase where the droplet is round (Re(kη) = 0), scaled so
        // that its radial speed at R is `u`
        let mode = s.mode.then(|| {
            let mode = Mode::new(2, &s.fluids(s.r0)).expect("an oscillating mode");
            let eta = mode.displacement();
            let k0 = num_complex::Complex64::new(0.0, 1.0) * eta.conj() / eta.norm();
            let ur = (k0 * mode.velocity(s.r0 * (1.0 - 1e-12)).0).re.abs();
            (mode, k0 * (s.u / ur))
        });
        for x in lat.points(DVec3::ZERO, DVec3::new(s.l, s.l, dx), 2, [false; 3]) {
            let d = x - c;
            let r2 = d.length_squared();
            let inside = if s.eps > 0.0 {
                // r = R(1 + ε cos 2θ) at rest, R scaled to keep the disc's area
                let th = d.y.atan2(d.x);
                r2.sqrt()
                    < s.r0 * (1.0 + s.eps * (2.0 * th).cos()) / (1.0 + 0.5 * s.eps * s.eps).sqrt()
            } else {
                r2 < s.r0 * s.r0
            };
            let kind = if inside { 2 } else { 1 };
            let mut p = ParticleInit::new(x, kind, 0);
            let rho = if inside { s.ratio } else { 1.0 };
            p.rho = rho;
            p.mass = rho * dx * dx;
            p.v = if s.eps > 0.0 {
                DVec3::ZERO
            } else if let Some((mode, k)) = &mode {
                // Re(k U(r)) cos 2θ radially, Re(k V(r)) sin 2θ around
                let r = r2.sqrt();
                let th = d.y.atan2(d.x);
                let (u, v) = mode.velocity(r);
                let (ur, ut) = ((k * u).re * (2.0 * th).cos(), (k * v).re * (2.0 * th).sin());
                DVec3::new(
                    ur * th.cos() - ut * th.sin(),
                    ur * th.sin() + ut * th.cos(),
                    0.0,
                )
            } else if inside {
                DVec3::new(2.0 * a * d.x, -2.0 * a * d.y, 0.0)
            } else {
                // ∇(−a R⁴ (x² − y²)/r⁴)
                let (x, y) = (d.x, d.y);
                let r6 = r2 * r2 * r2;
                let gx = -a * r4 * (2.0 * x * r2 - 4.0 * x * (x * x - y * y)) / r6;
                let gy = -a * r4 * (-2.0 * y * r2 - 4.0 * y * (x * x - y * y)) / r6;
                DVec3::new(gx, gy, 0.0)
            };
            sim.add_particle(p).unwrap();
        }
        let alpha = vec![vec![0.0; 3], vec![0.0, 0.0, 1.0], vec![0.0, 1.0, 0.0]];
        let surface = if s.reference {
            StyleKind::SurfaceTensionReference
        } else {
            StyleKind::SurfaceTension
        };
        multiphase_stack_with(
            &mut sim,
            s.hf * dx,
            &[s.phase(1.0), s.phase(s.ratio)],
            &alpha,
            surface,
            false,
        );
        sim.add_fix(NamedFix {
            id: "i".into(),
            group: 1,
            fix: s.transport.map_or(Fix::Meso, Fix::MesoTransport),
        });
        let rho_min = s.ratio.min(1.0);
        sim.dt = timestep::min_of(&[
            timestep::viscous(dx, rho_min, s.eta),
            timestep::capillary(dx, rho_min, 1.0),
            timestep::acoustic(dx, s.c0 * (1.0 / s.ratio).sqrt().max(1.0)),
        ]);
        sim
    }

    /// The two fluids of the theories for a droplet of radius `r`.
    fn fluids(&self, r: f64) -> TwoFluids {
        TwoFluids {
            r,
            rho_in: self.ratio,
            mu_in: self.eta,
            rho_out: 1.0,
            mu_out: self.eta,
            sigma: 1.0,
        }
    }

    /// Lamb's period at the drawn radius, the time unit of the run's length.
    pub fn lamb_period(&self) -> f64 {
        2.0 * PI / lamb_omega(2, self.r0, self.ratio, 1.0, 1.0)
    }

    /// Runs `periods` of Lamb's period and measures.
    pub fn run(&self, periods: f64) -> Measured {
        let mut sim = self.build();
        let t0 = self.lamb_period();
        let dt = sim.dt;
        let n = (periods * t0 / dt).round() as u64;
        let (mut t, mut d, mut rs) = (Vec::new(), Vec::new(), Vec::new());
        sim.run(0, &mut NoHooks).unwrap();
        for _ in 0..n {
            sim.step(&mut NoHooks).unwrap();
            let (di, ri) = deformation(&sim);
            t.push(sim.step as f64 * dt);
            d.push(di);
            rs.push(ri);
        }
        let r = rs.iter().sum::<f64>() / rs.len() as f64;
        let (tf, df): (Vec<f64>, Vec<f64>) = t
            .iter()
            .zip(&d)
            .step_by(10)
            .filter(|(&ti, _)| ti >= 0.5 * t0)
            .map(|(&a, &b)| (a, b))
            .unzip();
        let (w, gamma, misfit) = fit_damped(&tf, &df, 2.0 * PI / t0);
        let theory = viscous_mode(2, &self.fluids(r));
        let (viscous, viscous_gamma) =
            theory.map_or((f64::NAN, f64::NAN), |s| (2.0 * PI / s.im, -s.re));
        Measured {
            r,
            period: 2.0 * PI / w,
            gamma,
            misfit,
            period_crossings: crossings_period(&t, &d, t0, dt),
            lamb: 2.0 * PI / lamb_omega(2, r, self.ratio, 1.0, 1.0),
            viscous,
            viscous_gamma,
            trace: t.into_iter().zip(d).collect(),
        }
    }
}

/// The mean of `x` over the window of `w + 1` samples centred on each sample (cut at the
/// ends), from prefix sums.
fn box_means(x: &[f64], w: usize) -> Vec<f64> {
    let mut prefix = Vec::with_capacity(x.len() + 1);
    prefix.push(0.0);
    for &v in x {
        prefix.push(prefix.last().unwrap() + v);
    }
    (0..x.len())
        .map(|k| {
            let lo = k.saturating_sub(w / 2);
            let hi = (k + w / 2 + 1).min(x.len());
            (prefix[hi] - prefix[lo]) / (hi - lo) as f64
        })
        .collect()
}

fn crossings_period(t: &[f64], d: &[f64], t0: f64, dt: f64) -> f64 {
    let w = ((t0 / dt).round() as usize).max(2);
    let smooth = box_means(d, w / 10);
    let mean = box_means(&smooth, w);
    let dev: Vec<f64> = smooth.iter().zip(&mean).map(|(s, m)| s - m).collect();
    let mut cross: Vec<f64> = Vec::new();
    for k in 1..d.len() {
        if t[k] < 0.5 * t0 || cross.last().is_some_and(|&c| t[k] - c < 0.25 * t0) {
            continue;
        }
        let (a, b) = (dev[k - 1], dev[k]);
        if a.signum() != b.signum() && a != 0.0 {
            cross.push(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b));
        }
    }
    if cross.len() < 3 {
        return f64::NAN;
    }
    2.0 * (cross[cross.len() - 1] - cross[0]) / (cross.len() - 1) as f64
}

/// The droplet's deformation Σ m (x² − y²) about its centre of mass, and its volume radius.
fn deformation(sim: &Simulation) -> (f64, f64) {
    let p = &sim.particles;
    let drop = || (0..p.n_local()).filter(|&i| p.kind[i] == 2);
    let m: f64 = drop().map(|i| p.mass[i]).sum();
    let xc = drop().map(|i| p.mass[i] * p.x[i]).sum::<DVec3>() / m;
    let d: f64 = drop()
        .map(|i| {
            let r = p.x[i] - xc;
            p.mass[i] * (r.x * r.x - r.y * r.y)
        })
        .sum();
    let area: f64 = drop().map(|i| p.mass[i] / p.rho[i]).sum();
    (d, (area / PI).sqrt())
}

/// The least-squares fit of `e^{−γt}(a cos ωt + b sin ωt) + c` to `(t, d)`: a search over ω
/// (±40 % of `omega0`, refined) and γ ≥ 0, each with the linear least squares of a, b, c.
/// Returns (ω, γ, rms residual / rms signal).
fn fit_damped(t: &[f64], d: &[f64], omega0: f64) -> (f64, f64, f64) {
    let residual = |w: f64, g: f64| -> f64 {
        let mut ata = [[0.0; 3]; 3];
        let mut atb = [0.0; 3];
        for (&ti, &di) in t.iter().zip(d) {
            let e = (-g * ti).exp();
            let row = [e * (w * ti).cos(), e * (w * ti).sin(), 1.0];
            for r in 0..3 {
                atb[r] += row[r] * di;
                for c in 0..3 {
                    ata[r][c] += row[r] * row[c];
                }
            }
        }
        let x = crate::lamb::solve(ata, atb, f64::abs);
        t.iter()
            .zip(d)
            .map(|(&ti, &di)| {
                let e = (-g * ti).exp();
                let f = e * (x[0] * (w * ti).cos() + x[1] * (w * ti).sin()) + x[2];
                (f - di).powi(2)
            })
            .sum()
    };
    let (mut best_w, mut best_g, mut best) = (omega0, 0.0, f64::INFINITY);
    let (mut w_step, mut g_step) = (0.01 * omega0, 0.25);
    let (mut w_lo, mut w_hi, mut g_lo, mut g_hi) = (0.6 * omega0, 1.4 * omega0, 0.0, 8.0);
    for _ in 0..4 {
        let mut w = w_lo;
        while w <= w_hi {
            let mut g = g_lo;
            while g <= g_hi {
                let r = residual(w, g);
                if r < best {
                    (best_w, best_g, best) = (w, g, r);
                }
                g += g_step;
            }
            w += w_step;
        }
        (w_lo, w_hi) = (best_w - 2.0 * w_step, best_w + 2.0 * w_step);
        (g_lo, g_hi) = ((best_g - 2.0 * g_step).max(0.0), best_g + 2.0 * g_step);
        w_step /= 8.0;
        g_step /= 8.0;
    }
    let rms_d = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
    (best_w, best_g, (best / d.len() as f64).sqrt() / rms_d)
}
