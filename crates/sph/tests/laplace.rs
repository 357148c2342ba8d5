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
    let c = DVec3::new(0.5, 0.5, 0.0);
    let ph = Phase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.05,
        gamma: 1.0,
        pb: 0.0,
    };
    let mut sim = drop_in_box(2, 1.0, dx, ph, alpha, Fix::Meso, |x| (x - c).length() < r0);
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
        "Laplace 2-D: R/dx = {}, Δp = {dp:.4} vs σ/R = {exact:.4} (error {:.2} %), largest speed in \
         t ∈ [0.15, 0.3] {umax:.3e} (Ca = {:.2e}; the start's sound waves, not the steady spurious \
         flow, which is Ca = 1.4e-3 over t ∈ [1, 2]: docs/wetting.md §6.1)",
        r0 / dx,
        100.0 * (dp - exact).abs() / exact,
        0.05 * umax / alpha
    );
    assert!(
        (dp - exact).abs() < 0.03 * exact,
        "Δp = {dp}, σ/R = {exact}"
    );
}

/// Square → circle (2-D): a square of side a = 0.4 of phase 2 in phase 1 (equal ρ, η; the
/// reference's square_to_sphere parameters: c = 10, η = 0.05, γ = 7, α = 0.2), relaxed for
/// t = 1 (about one damping time R²/ν = 1.0). Law: the equilibrium shape is the circle of the
/// same area, R = √(A/π) with A = N dx². Measured R = √2·Rg (uniform disc, Rg² = R²/2).
/// Tolerance 1 %: the square itself has √2·Rg = 1.023 R, so the test fails unless the shape
/// relaxed; the lattice discretisation of the disc changes Rg by O(dx/R)² ≈ 0.1 %.
#[test]
fn square_relaxes_to_circle_2d() {
    let nx = 50;
    let dx = 1.0 / nx as f64;
    let ph = Phase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.05,
        gamma: 7.0,
        pb: 0.0,
    };
    let alpha = 0.2;
    let mut sim = drop_in_box(2, 1.0, dx, ph, alpha, Fix::Meso, |x| {
        (x.x - 0.5).abs() < 0.2 && (x.y - 0.5).abs() < 0.2
    });
    let rg = |s: &Simulation| {
        let p = &s.particles;
        let (xs, ys): (Vec<f64>, Vec<f64>) = (0..p.n_local())
            .filter(|&i| p.kind[i] == 2)
            .map(|i| (p.x[i].x, p.x[i].y))
            .unzip();
        (
            meniscus_analysis::shape::gyration(&xs, &ys, None, None)
                .unwrap()
                .rg,
            xs.len(),
        )
    };
    let (rg0, n) = rg(&sim);
    let r_exact = (n as f64 * dx * dx / std::f64::consts::PI).sqrt();
    let nsteps = (1.0 / sim.dt).round() as u64;
    sim.run(nsteps, &mut NoHooks).unwrap();
    let (rg1, _) = rg(&sim);
    let r = 2f64.sqrt() * rg1;
    println!(
        "square→circle: √2·Rg from {:.5} to {r:.5}, √(A/π) = {r_exact:.5} (error {:.2} %)",
        2f64.sqrt() * rg0,
        100.0 * (r - r_exact).abs() / r_exact
    );
    assert!((r - r_exact).abs() < 0.01 * r_exact);
}

/// Static sphere (3-D Laplace): a spherical droplet R = 0.25 of phase 2 in phase 1 (equal
/// ρ, η) in a periodic box 0.8³ at dx = 0.05 (R/dx = 5, 4096 particles), α = 0.2. Law:
/// Δp = 2σ/R between inside (r < R − h) and outside (r > R + h), time-averaged over
/// t ∈ [0.3, 0.6]. Tolerance 5 %: measured −3.3 % here and −0.3 % at R/dx = 7.5
/// (`cargo run --release -p research --example laplace3d -- 24 0.6`), the error of a kernel 3dx
/// wide on a radius of 5dx, converging with resolution.
#[test]
fn static_sphere_laplace_3d() {
    let nx = 16;
    let l = 0.8;
    let dx = l / nx as f64;
    let h = 3.0 * dx;
    let r0 = 0.25;
    let alpha = 0.2;
    let c = DVec3::splat(l / 2.0);
    let ph = Phase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.05,
        gamma: 1.0,
        pb: 0.0,
    };
    let mut sim = drop_in_box(3, l, dx, ph, alpha, Fix::Meso, |x| (x - c).length() < r0);
    let nsteps = (0.6 / sim.dt).round() as u64;
    let start = nsteps / 2;
    let (mut sum, mut cnt) = (0.0, 0.0);
    let mut hooks = EachStep(|s: &Simulation| {
        if s.step > start {
            let p = &s.particles;
            let inside = mean_pressure(s, ph, |i| (p.x[i] - c).length() < r0 - h);
            let outside = mean_pressure(s, ph, |i| (p.x[i] - c).length() > r0 + h);
            sum += inside - outside;
            cnt += 1.0;
        }
    });
    sim.run(nsteps, &mut hooks).unwrap();
    let dp = sum / cnt;
    let exact = 2.0 * alpha / r0;
    println!(
        "sphere 3-D: R/dx = {:.1}, Δp = {dp:.4} vs 2σ/R = {exact:.4} (error {:.2} %)",
        r0 / dx,
        100.0 * (dp - exact) / exact
    );
    assert!(
        (dp - exact).abs() < 0.05 * exact,
        "Δp = {dp}, 2σ/R = {exact}"
    );
}

/// Cube → sphere (3-D): a cube of side 0.4 (phase 2) in a periodic box 0.8³ at dx = 0.05
/// relaxes to the sphere of equal volume. Law: Rg → √(3/5)·R, R = (3V/4π)^{1/3}, V = N dx³,
/// from the cube's a/2 (4 % larger). Tolerance 1 % at t = 1 (four damping times of the
/// n = 2 mode, 5ν/R² = 4 s⁻¹); the lattice discretisation changes Rg by < 0.5 % at R/dx = 5.
/// The pressure jump at t = 1 is printed: a single snapshot of an oscillating drop (±15 %);
/// its time average is within 3 % of 2σ/R at R/dx = 7.4 (docs/physics.md).
#[test]
fn cube_relaxes_to_sphere_3d() {
    let nx = 16;
    let l = 0.8;
    let dx = l / nx as f64;
    let h = 3.0 * dx;
    let c = DVec3::splat(l / 2.0);
    let ph = Phase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.05,
        gamma: 1.0,
        pb: 0.0,
    };
    let alpha = 0.2;
    let mut sim = drop_in_box(3, l, dx, ph, alpha, Fix::Meso, |x| {
        let d = x - c;
        d.x.abs() < 0.2 && d.y.abs() < 0.2 && d.z.abs() < 0.2
    });
    let n2 = sim.particles.kind.iter().filter(|&&k| k == 2).count();
    let r0 = (3.0 * n2 as f64 * dx.powi(3) / (4.0 * std::f64::consts::PI)).cbrt();
    let rg = |s: &Simulation| {
        let p = &s.particles;
        let sel: Vec<usize> = (0..p.n_local()).filter(|&i| p.kind[i] == 2).collect();
        let xs: Vec<f64> = sel.iter().map(|&i| p.x[i].x).collect();
        let ys: Vec<f64> = sel.iter().map(|&i| p.x[i].y).collect();
        let zs: Vec<f64> = sel.iter().map(|&i| p.x[i].z).collect();
        meniscus_analysis::shape::gyration(&xs, &ys, Some(&zs), None).unwrap()
    };
    let rg0 = rg(&sim).rg;
    let nsteps = (1.0 / sim.dt).round() as u64;
    sim.run(nsteps, &mut NoHooks).unwrap();
    let g = rg(&sim);
    let want = (0.6f64).sqrt() * r0;
    let cm = DVec3::from_array(g.center);
    let inside = mean_pressure(&sim, ph, |i| (sim.particles.x[i] - cm).length() < r0 - h);
    let outside = mean_pressure(&sim, ph, |i| (sim.particles.x[i] - cm).length() > r0 + h);
    println!(
        "cube→sphere: Rg {rg0:.4} → {:.4}, sphere {want:.4} (error {:.2} %); Δp = {:.4} vs 2σ/R = {:.4}",
        g.rg,
        100.0 * (g.rg - want) / want,
        inside - outside,
        2.0 * alpha / r0
    );
    assert!((g.rg - want).abs() < 0.01 * want);
}
