//! A 3-D case: a cube of one fluid in another relaxes to a sphere under surface tension.
//!
//!     cargo run --release -p sph --example cube_to_sphere3d [NX] [T_END]
//!
//! Shows a 3-D box and the typed coefficients (`Coeff::TaitWaterMultiphase { .. }` and so on,
//! the same numbers `Coeff::from_numbers` takes in a script's order), and a run in pieces
//! that reads the particles between them. The reference's square_to_sphere case: a cube of
//! side 0.4 (type 2) in a periodic unit box of type 1 on NX³ lattice sites (default 20),
//! ρ = 1, c = 10, η = 0.05, γ = 7, α = 0.2. The radius of gyration of the cube, a/2 = 0.2,
//! falls within t ≈ 0.2 to about that of the sphere of the same volume, √(3/5)·R (the
//! points of a lattice have a little less than the solid they fill: 0.198 for the cube).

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
    let nx = arg(1, 20.0) as usize;
    let t_end = arg(2, 0.3);
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    let (rho0, c0, eta, gamma, alpha) = (1.0, 10.0, 0.05, 7.0, 0.2);

    let domain = Domain::new(3, DVec3::ZERO, DVec3::ONE, [Boundary::Periodic; 3]);
    let mut sim = Simulation::new(domain, 2, false)?;
    for i in 0..nx * nx * nx {
        let site = [i % nx, (i / nx) % nx, i / (nx * nx)].map(|k| (k as f64 + 0.5) * dx);
        let x = DVec3::from_array(site);
        let inside = (x - DVec3::splat(0.5)).abs().max_element() <= 0.2;
        let mut p = ParticleInit::new(x, if inside { 2 } else { 1 }, 0);
        p.rho = rho0;
        p.mass = rho0 * dx.powi(3);
        sim.add_particle(p)?;
    }

    let styles = [
        (StyleKind::RhoSumMultiphase, 1),
        (StyleKind::ColorGradient, 1),
        (StyleKind::TaitWaterMultiphase, 0),
        (StyleKind::SurfaceTension, 0),
    ]
    .map(|(kind, every)| StyleEntry { kind, every });
    let mut ff = ForceField::new(3, 2, &styles)?;
    for (i, j) in [(1, 1), (1, 2), (2, 2)] {
        let tension = if i == j { 0.0 } else { alpha };
        let tait = Coeff::TaitWaterMultiphase {
            rho0,
            c0,
            eta,
            gamma,
            h,
            pb: 0.0,
        };
        let colour = Coeff::ColorGradient { h, alpha: tension };
        ff.set_coeff(
            StyleKind::RhoSumMultiphase,
            i,
            j,
            Coeff::RhoSumMultiphase { h },
        )?;
        ff.set_coeff(StyleKind::ColorGradient, i, j, colour)?;
        ff.set_coeff(StyleKind::TaitWaterMultiphase, i, j, tait)?;
        ff.set_coeff(StyleKind::SurfaceTension, i, j, Coeff::SurfaceTension { h })?;
    }
    sim.forcefield = Some(ff);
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

    // The radius of gyration of the type-2 particles, and how many there are (the droplet
    // stays in the middle of the box, so no periodic image is needed).
    let gyration = |sim: &Simulation| {
        let p = &sim.particles;
        let xs: Vec<DVec3> = (0..p.n_local())
            .filter(|&i| p.kind[i] == 2)
            .map(|i| p.x[i])
            .collect();
        let mean = xs.iter().sum::<DVec3>() / xs.len() as f64;
        let rg2 = xs.iter().map(|x| (*x - mean).length_squared()).sum::<f64>() / xs.len() as f64;
        (rg2.sqrt(), xs.len())
    };
    let (rg0, n) = gyration(&sim);
    let sphere = (3.0 * n as f64 * dx.powi(3) / (4.0 * std::f64::consts::PI)).cbrt();
    println!(
        "{} particles, {n} in the cube: Rg {rg0:.4} at t = 0; the sphere's √(3/5)·R = {:.4}",
        sim.particles.n_local(),
        (0.6f64).sqrt() * sphere
    );
    let pieces = 6;
    let per_piece = (t_end / sim.dt / pieces as f64).round() as u64;
    for _ in 0..pieces {
        sim.run(per_piece, &mut NoHooks)?;
        println!("t = {:.3}: Rg {:.4}", sim.time, gyration(&sim).0);
    }
    Ok(())
}
