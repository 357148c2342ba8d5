//! A case built in code step by step: a droplet spreading on a wall, observed while it runs.
//!
//!     cargo run --release -p sph --example sessile2d [NX] [T_END]
//!
//! The lecture's contact-angle case 1, in the order a script builds it: the box, the
//! particles, a group for the wall, the pair styles and their coefficients, the fixes, the
//! time step, and a run whose hooks report the droplet's height every 200 steps. Three rows
//! of wall particles (type 3) at the bottom and the top of a periodic box hold gas (type 1)
//! and a half-disc droplet R = 0.1875 (type 2) on the bottom wall; with the tensions
//! α_gd = α_gw = 1, α_dw = 1.5, Young's angle is cos θ = (α_gw − α_dw)/α_gd: θ = 120°, and
//! the droplet rises from the half-disc towards the cap of that angle and the same area (at
//! the default, coarse NX = 40 it settles a little below the cap's height).

use sph::{
    timestep, Boundary, Coeff, Control, DVec3, Domain, FieldId, Fix, ForceField, Hooks, NamedFix,
    ParticleInit, Simulation, StyleEntry, StyleKind, Value, View,
};

/// Hooks that print the droplet's height every `every` steps; `base` is the wall's top less
/// half a spacing (a particle's own height).
struct Report {
    every: u64,
    base: f64,
}

impl Hooks for Report {
    // Fixes given a `Value::Field` ask the hooks for per-particle values; none here.
    fn eval(&mut self, f: FieldId, _: &View, _: &mut [f64]) -> Result<(), String> {
        Err(format!("no field {}", f.0))
    }
    fn end_of_step(&mut self, sim: &Simulation) -> sph::Result<Control> {
        if sim.step.is_multiple_of(self.every) {
            println!("t = {:.3}: height {:.4}", sim.time, height(sim, self.base));
        }
        Ok(Control::Continue)
    }
}

/// The height of the droplet's highest particle over `base`.
fn height(sim: &Simulation, base: f64) -> f64 {
    let p = &sim.particles;
    let ys = (0..p.n_local()).filter(|&i| p.kind[i] == 2);
    ys.map(|i| p.x[i].y).fold(f64::MIN, f64::max) - base
}

fn main() -> sph::Result<()> {
    let mut args = std::env::args().skip(1).map(|s| s.parse::<f64>().unwrap());
    let nx = args.next().unwrap_or(40.0) as usize;
    let t_end = args.next().unwrap_or(0.6);
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    let (rho0, c0, eta, radius) = (1.0, 10.0, 0.05, 0.1875);
    // 1. The box: a unit square of fluid and three wall rows below and above it.
    let side = 1.0 + 6.0 * dx;
    let (lo, hi) = (DVec3::new(0.0, 0.0, -1e-3), DVec3::new(side, side, 1e-3));
    let domain = Domain::new(2, lo, hi, [Boundary::Periodic; 3]);
    let mut sim = Simulation::new(domain, 3, false)?;
    // 2. The particles, one per lattice site, typed by where they are.
    let (wall_top, n) = (3.0 * dx, (side / dx).round() as usize);
    for k in 0..n * n {
        let x = DVec3::new((k % n) as f64 + 0.5, (k / n) as f64 + 0.5, 0.0) * dx;
        let kind = if x.y < wall_top || x.y > side - wall_top {
            3
        } else if (x - DVec3::new(0.5 * side, wall_top, 0.0)).length() <= radius {
            2
        } else {
            1
        };
        let mut p = ParticleInit::new(x, kind, 0);
        (p.rho, p.mass) = (rho0, rho0 * dx * dx);
        sim.add_particle(p)?;
    }
    // 3. A group for the wall (a bit of every particle's mask).
    let wall = sim.groups.find_or_create("wall")?;
    for i in 0..sim.particles.n_local() {
        if sim.particles.kind[i] == 3 {
            sim.particles.mask[i] |= wall;
        }
    }
    // 4. The pair styles and their coefficients; α is the tension of each pair of types.
    let kinds = [
        (StyleKind::RhoSumMultiphase, 1),
        (StyleKind::ColorGradient, 1),
        (StyleKind::TaitWaterMultiphase, 0),
        (StyleKind::SurfaceTension, 0),
    ];
    let mut ff = ForceField::new(2, 3, &kinds.map(|(kind, every)| StyleEntry { kind, every }))?;
    let tension = [[0.0, 1.0, 1.0], [1.0, 0.0, 1.5], [1.0, 1.5, 0.0]];
    let tait = [rho0, c0, eta, 1.0, h, 0.0]; // ρ₀ c η γ h p_b
    for (i, j) in [(1, 1), (1, 2), (1, 3), (2, 2), (2, 3), (3, 3)] {
        let alpha = tension[i as usize - 1][j as usize - 1];
        let numbers: [&[f64]; 4] = [&[h], &[h, alpha], &tait, &[h]];
        for ((style, _), v) in kinds.into_iter().zip(numbers) {
            ff.set_coeff(style, i, j, Coeff::from_numbers(style, v, None)?)?;
        }
    }
    sim.forcefield = Some(ff);
    // 5. The fixes: `fix setforce 0 0 0` holds the wall (and makes it a rigid wall of the
    //    model), `fix meso` integrates every particle.
    let zero = Some(Value::Const(0.0));
    let setforce = Fix::SetForce {
        f: [zero; 3],
        region: None,
    };
    sim.add_fix(NamedFix {
        id: "wall".into(),
        group: wall,
        fix: setforce,
    });
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
    // 6. The time step: the smallest of the viscous, capillary and acoustic limits.
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, rho0, eta),
        timestep::capillary(dx, rho0, 1.5),
        timestep::acoustic(dx, c0),
    ]);
    // 7. The run, observed by the hooks.
    let theta = 120f64.to_radians();
    let cap = radius * (0.5 * std::f64::consts::PI / (theta - theta.sin() * theta.cos())).sqrt();
    let base = wall_top - 0.5 * dx;
    println!(
        "{} particles, dt {:.3e}; height {:.4} at t = 0, the 120° cap's {:.4}",
        sim.particles.n_local(),
        sim.dt,
        height(&sim, base),
        cap * (1.0 - theta.cos())
    );
    let steps = (t_end / sim.dt).round() as u64;
    sim.run(steps, &mut Report { every: 200, base })?;
    Ok(())
}
