//! The fixes against exact results on particles without pair forces.

use sph::*;

fn lone_particles(n: usize) -> Simulation {
    let domain = Domain::new(
        3,
        DVec3::splat(-100.0),
        DVec3::splat(100.0),
        [Boundary::Periodic; 3],
    );
    let mut sim = Simulation::new(domain, 1, false).unwrap();
    for k in 0..n {
        let mut p = ParticleInit::new(DVec3::new(k as f64, 0.0, 0.0), 1, 0);
        p.mass = 2.0;
        p.rho = 1.0;
        p.cv = 3.0;
        sim.add_particle(p).unwrap();
    }
    sim
}

fn fix(sim: &mut Simulation, id: &str, f: Fix) {
    sim.add_fix(NamedFix {
        id: id.into(),
        group: 1,
        fix: f,
    });
}

/// Velocity Verlet is exact for a constant force: v = g t, y = y₀ − ½ g t² to round-off.
#[test]
fn gravity_free_fall_is_exact() {
    let mut sim = lone_particles(1);
    fix(&mut sim, "i", Fix::Meso);
    fix(
        &mut sim,
        "g",
        Fix::Gravity {
            magnitude: Value::Const(9.81),
            direction: DVec3::new(0.0, -2.0, 0.0),
        },
    );
    sim.dt = 0.01;
    sim.run(100, &mut NoHooks).unwrap();
    let t = sim.time;
    let p = &sim.particles;
    assert!((p.v[0].y + 9.81 * t).abs() < 1e-12);
    assert!((p.x[0].y + 0.5 * 9.81 * t * t).abs() < 1e-11);
    assert_eq!(p.v[0].x, 0.0);
    // ṽ = v(t) + dt·f/m extrapolates over the last step; under a constant force it equals
    // the velocity at its end
    assert!((p.vest[0].y - p.v[0].y).abs() < 1e-12);
}

/// setforce with NULL components keeps those; enforce2d zeroes z of v and f.
#[test]
fn setforce_null_and_enforce2d() {
    let mut sim = lone_particles(2);
    sim.particles.v[0] = DVec3::new(0.0, 0.0, 1.0);
    fix(&mut sim, "i", Fix::Meso);
    fix(
        &mut sim,
        "a",
        Fix::AddForce {
            f: [Value::Const(1.0), Value::Const(2.0), Value::Const(3.0)],
            region: None,
        },
    );
    fix(
        &mut sim,
        "s",
        Fix::SetForce {
            f: [None, Some(Value::Const(0.0)), None],
            region: None,
        },
    );
    fix(&mut sim, "2d", Fix::Enforce2d);
    sim.dt = 0.1;
    sim.run(10, &mut NoHooks).unwrap();
    let p = &sim.particles;
    let t = sim.time;
    assert!(
        (p.v[0].x - 1.0 / 2.0 * t).abs() < 1e-12,
        "addforce x kept by NULL"
    );
    assert_eq!(p.v[0].y, 0.0);
    assert_eq!(p.v[0].z, 0.0);
    assert_eq!(p.f[0].z, 0.0);
}

/// setmeso meso_t sets e = cv·T after the forces; with no conduction de = 0, so e stays.
/// meso/stationary particles never move.
#[test]
fn setmeso_and_stationary() {
    let mut sim = lone_particles(1);
    sim.particles.v[0] = DVec3::new(1.0, 0.0, 0.0);
    fix(&mut sim, "st", Fix::MesoStationary);
    fix(
        &mut sim,
        "t",
        Fix::SetMeso {
            quantity: MesoQuantity::T,
            value: Value::Const(2.5),
            region: None,
        },
    );
    sim.dt = 0.1;
    sim.run(5, &mut NoHooks).unwrap();
    let p = &sim.particles;
    assert_eq!(p.e[0], 3.0 * 2.5);
    assert_eq!(p.x[0], DVec3::ZERO);
}

/// fix dt/reset: dt = xmax/|v| for a particle moving without force; dtmax when nothing moves.
#[test]
fn dt_reset_limits_the_displacement() {
    let mut sim = lone_particles(1);
    sim.particles.v[0] = DVec3::new(4.0, 0.0, 0.0);
    fix(&mut sim, "i", Fix::Meso);
    fix(
        &mut sim,
        "dt",
        Fix::DtReset {
            every: 1,
            dtmin: None,
            dtmax: Some(1.0),
            xmax: 0.02,
            last_change: 0,
        },
    );
    sim.dt = 0.1;
    sim.run(3, &mut NoHooks).unwrap();
    assert!((sim.dt - 0.005).abs() < 1e-15, "dt = {}", sim.dt);
    sim.particles.v[0] = DVec3::ZERO;
    sim.run(1, &mut NoHooks).unwrap();
    assert_eq!(
        sim.dt, 1.0,
        "no motion: the displacement limit is infinite, so dt = dtmax (as LAMMPS)"
    );
}
