//! A 2-D droplet in a second fluid, set up in code: Laplace's law.
//!
//!     cargo run --release -p sph --example droplet2d [NX] [T_END]
//!
//! Shows the smallest multiphase case: a periodic box, particles of two types, the pair
//! styles of the reference (density summation, colour gradient, Tait equation of state,
//! surface stress) installed through `ForceField::new` and `set_coeff`, `fix meso`, a run,
//! and a measurement on the particles. A droplet of radius R = 0.25 (type 2) sits in a unit
//! square of gas (type 1) on NX × NX lattice sites (default 40); with the tension α = 1
//! between the two, its pressure exceeds the gas's by σ/R = 4. The jump is averaged over the
//! second half of the run (default to t = 0.3), where the start's sound waves have settled.

use sph::{
    timestep, Boundary, Coeff, DVec3, Domain, Fix, ForceField, NamedFix, NoHooks, ParticleInit,
    Simulation, StyleEntry, StyleKind,
};

fn main() -> sph::Result<()> {
    let arg = |k, default| {
        std::env::args()
            .nth(k)
            .and_then(|s| s.parse().ok())
            .unwrap_or(default)
    };
    let nx = arg(1, 40.0) as usize;
    let t_end = arg(2, 0.3);
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx; // the kernel's support: three lattice spacings
                      // both fluids: density, sound speed, viscosity, Tait exponent, background pressure
    let (rho0, c0, eta, gamma, pb) = (1.0, 10.0, 0.05, 1.0, 0.0);
    let (alpha, radius) = (1.0, 0.25);

    // A periodic unit square; a 2-D box is a thin slab in z.
    let lo = DVec3::new(0.0, 0.0, -1e-3);
    let hi = DVec3::new(1.0, 1.0, 1e-3);
    let domain = Domain::new(2, lo, hi, [Boundary::Periodic; 3]);
    let mut sim = Simulation::new(domain, 2, false)?;
    let centre = DVec3::new(0.5, 0.5, 0.0);
    for i in 0..nx {
        for j in 0..nx {
            let x = DVec3::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx, 0.0);
            let kind = if (x - centre).length() < radius { 2 } else { 1 };
            let mut p = ParticleInit::new(x, kind, 0); // id 0: the next free id
            p.rho = rho0;
            p.mass = rho0 * dx * dx;
            sim.add_particle(p)?;
        }
    }

    // The `pair_style` line: the density and colour sums every step, then the forces.
    let styles = [
        (StyleKind::RhoSumMultiphase, 1),
        (StyleKind::ColorGradient, 1),
        (StyleKind::TaitWaterMultiphase, 0),
        (StyleKind::SurfaceTension, 0),
    ]
    .map(|(kind, every)| StyleEntry { kind, every });
    let mut ff = ForceField::new(2, 2, &styles)?;
    // One `pair_coeff I J` per style and type pair, its numbers in the script's order.
    for i in 1..=2 {
        for j in i..=2 {
            let tension = if i == j { 0.0 } else { alpha };
            for (style, numbers) in [
                (StyleKind::RhoSumMultiphase, vec![h]),
                (StyleKind::ColorGradient, vec![h, tension]),
                (
                    StyleKind::TaitWaterMultiphase,
                    vec![rho0, c0, eta, gamma, h, pb],
                ),
                (StyleKind::SurfaceTension, vec![h]),
            ] {
                ff.set_coeff(style, i, j, Coeff::from_numbers(style, &numbers, None)?)?;
            }
        }
    }
    sim.forcefield = Some(ff);
    // `fix meso` on group 1 (all particles): the velocity Verlet integrator.
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, rho0, eta),
        timestep::capillary(dx, rho0, alpha),
        timestep::acoustic(dx, c0),
    ]);

    // The mean pressure p = B[(ρ/ρ₀)^γ − p_b], B = ρ₀c²/γ, of the particles at distance r
    // from the centre with `select(r)`.
    let mean_pressure = |sim: &Simulation, select: &dyn Fn(f64) -> bool| {
        let p = &sim.particles;
        let b = rho0 * c0 * c0 / gamma;
        let chosen: Vec<f64> = (0..p.n_local())
            .filter(|&i| select((p.x[i] - centre).length()))
            .map(|i| b * ((p.rho[i] / rho0).powf(gamma) - pb))
            .collect();
        chosen.iter().sum::<f64>() / chosen.len() as f64
    };
    let steps = (t_end / sim.dt).round() as u64;
    sim.run(steps / 2, &mut NoHooks)?;
    let (mut jump, mut samples) = (0.0, 0);
    for _ in steps / 2..steps {
        sim.step(&mut NoHooks)?;
        // the interface is about 2h thick: read the two plateaus clear of it
        let inside = mean_pressure(&sim, &|r| r < radius - 2.0 * h);
        let outside = mean_pressure(&sim, &|r| r > radius + 2.0 * h);
        jump += inside - outside;
        samples += 1;
    }
    println!(
        "{} particles, {steps} steps to t = {:.3}: pressure jump {:.3}, Laplace σ/R = {:.3}",
        sim.particles.n_local(),
        sim.time,
        jump / samples as f64,
        alpha / radius
    );
    Ok(())
}
