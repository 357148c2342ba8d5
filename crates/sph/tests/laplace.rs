//! Static droplet (Laplace's law) and square → circle / cube → sphere relaxation.

mod common;
use common::*;
use sph::*;

/// Mean pressure p = B[(ρ/ρ₀)^γ − p_b] of owned particles selected by `sel`.
fn mean_pressure(sim: &Simulation, ph: Phase, sel: impl Fn(usize) -> bool) -> f64 {
    let p = &sim.particles;
    let b = ph.c0 * ph.c0 * ph.rho0 / ph.gamma;
    let (mut s, mut n) = (0.0, 0.0);
    for i in 0..p.n_local() {
        if sel(i) {
            s += b * ((p.rho[i] / ph.rho0).powf(ph.gamma) - ph.pb);
            n += 1.0;
        }
    }
    s / n
}

/// Laplace: a 2-D circular droplet of radius R in a second phase of equal density and
/// viscosity has an inner pressure higher by Δp = σ/R, with σ = α (the pair tension).
/// R/dx = 15 (R = 0.25, dx = 1/60), time-averaged over the second half of t ∈ [0, 0.3].
/// Tolerance 3 %: the interface is 2h = 6dx thick, so the pressure plateaus are read
/// inside r < R − 2h and outside r > R + 2h; the discrete curvature error of the colour
/// gradient is O((dx/R)²) ≈ 0.4 % and the remaining acoustic oscillation is averaged out.
#[test]
fn static_droplet_laplace_2d() {
    let nx = 60;
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    let r0 = 0.25;
    let alpha = 1.0;
    let mut sim = lattice_box(2, [1.0, 1.0, 0.0], dx, 2, [Boundary::Periodic; 3]);
    let c = DVec3::new(0.5, 0.5, 0.0);
    for i in 0..sim.particles.n_local() {
        if (sim.particles.x[i] - c).length() < r0 {
            sim.particles.kind[i] = 2;
        }
    }
    let ph = Phase { rho0: 1.0, c0: 10.0, eta: 0.05, gamma: 1.0, pb: 0.0 };
    let a = vec![vec![0.0; 3], vec![0.0, 0.0, alpha], vec![0.0, alpha, 0.0]];
    multiphase_stack(&mut sim, h, &[ph, ph], &a, true);
    set_phase_density(&mut sim, 1, 1.0, dx);
    set_phase_density(&mut sim, 2, 1.0, dx);
    integrate_all(&mut sim);
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1.0, 0.05),
        timestep::capillary(dx, 1.0, alpha),
        timestep::acoustic(dx, 10.0),
    ]);
    let nsteps = (0.3 / sim.dt).round() as u64;
    let half = nsteps / 2;
    let mut dp_sum = 0.0;
    let mut samples = 0.0;
    let mut umax: f64 = 0.0;
    let mut hooks = EachStep(|s: &Simulation| {
        if s.step > half {
            let inside = mean_pressure(s, ph, |i| (s.particles.x[i] - c).length() < r0 - 2.0 * h);
            let outside = mean_pressure(s, ph, |i| (s.particles.x[i] - c).length() > r0 + 2.0 * h);
            dp_sum += inside - outside;
            samples += 1.0;
            umax = umax.max(max_speed(s));
        }
    });
    sim.run(nsteps, &mut hooks).unwrap();
    let dp = dp_sum / samples;
    let exact = alpha / r0;
    println!(
        "Laplace 2-D: R/dx = {}, Δp = {dp:.4} vs σ/R = {exact:.4} (error {:.2} %), max spurious speed {umax:.3e} (Ca = {:.2e})",
        r0 / dx,
        100.0 * (dp - exact).abs() / exact,
        0.05 * umax / alpha
    );
    assert!((dp - exact).abs() < 0.03 * exact, "Δp = {dp}, σ/R = {exact}");
}
