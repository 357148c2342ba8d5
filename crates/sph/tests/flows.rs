//! Poiseuille flow, heat conduction and the shock tube against exact solutions.

mod common;
use common::*;
use meniscus_analysis::{heat, poiseuille::Poiseuille, riemann};
use sph::lattice::{Lattice, LatticeStyle};
use sph::*;

/// Hooks that give the reverse-Poiseuille body force m·F·sign(L − y) through a field.
struct ReverseForce {
    force: f64,
    half: f64,
}

impl Hooks for ReverseForce {
    fn eval(&mut self, _: FieldId, v: &View, out: &mut [f64]) -> std::result::Result<(), String> {
        let p = v.particles;
        for (i, o) in out.iter_mut().enumerate() {
            let s = if p.x[i].y < self.half { 1.0 } else { -1.0 };
            *o = p.mass[i] * self.force * s;
        }
        Ok(())
    }
}

/// Poiseuille (Morris, Fox & Zhu 1997, their parameters; the reference's poiseuille example):
/// a periodic strip 0 ≤ y < 2L driven by +F below L and −F above is two plane channels of
/// width L = 1e−3 with v = 0 at y = 0, L; ν = 1e−6, F = 1e−4, ρ = 1000, c = 1.25e−4,
/// 15 particles across each channel (dx = L/15, h = 3dx), sph/rhosum/multiphase +
/// sph/taitwater/multiphase. Law: the series solution v(y, t) of the start-up flow; at
/// t = 1 s (10 viscous times L²/(π²ν)) it equals the steady peak F L²/(8ν) = 1.25e−5 to 1e−8.
/// Tolerance 1 % on the peak (mean of the particles within dx/2 of each channel's centre):
/// the kernel sum of a parabola has relative error O((h/L)²/…) ≈ 0.3 % here, and the
/// weakly compressible density fluctuation is Ma² ≈ 1 %·… of the pressure, not of v.
#[test]
fn poiseuille_matches_series() {
    let l = 1e-3;
    let ny = 30;
    let nx = 5;
    let dx = 2.0 * l / ny as f64;
    let h = 3.0 * dx;
    let (rho, nu, force, c0) = (1000.0, 1e-6, 1e-4, 1.25e-4);
    let eta = rho * nu;
    let mut sim = lattice_box(
        2,
        [nx as f64 * dx, 2.0 * l, 0.0],
        dx,
        1,
        [Boundary::Periodic; 3],
    );
    let ph = Phase {
        rho0: rho,
        c0,
        eta,
        gamma: 1.0,
        pb: 0.0,
    };
    multiphase_stack(&mut sim, h, &[ph], &[vec![0.0; 2], vec![0.0; 2]], false);
    set_phase_density(&mut sim, 1, rho, dx);
    integrate_all(&mut sim);
    sim.add_fix(NamedFix {
        id: "body".into(),
        group: 1,
        fix: Fix::AddForce {
            f: [
                Value::Field(FieldId(0)),
                Value::Const(0.0),
                Value::Const(0.0),
            ],
            region: None,
        },
    });
    sim.add_fix(NamedFix {
        id: "2d".into(),
        group: 1,
        fix: Fix::Enforce2d,
    });
    sim.dt = timestep::min_of(&[timestep::viscous(dx, rho, eta), timestep::acoustic(dx, c0)]);
    let t_end = 1.0;
    let n = (t_end / sim.dt).round() as u64;
    sim.run(n, &mut ReverseForce { force, half: l }).unwrap();
    let exact = Poiseuille::new(l, force, nu).unwrap();
    let t = sim.time;
    let p = &sim.particles;
    let (mut s1, mut n1, mut s2, mut n2) = (0.0, 0.0, 0.0, 0.0);
    let mut err_max: f64 = 0.0;
    for i in 0..p.n_local() {
        let y = p.x[i].y;
        let want = exact.reverse_velocity(y, t);
        err_max = err_max.max((p.v[i].x - want).abs());
        if (y - 0.5 * l).abs() < 0.5 * dx {
            s1 += p.v[i].x;
            n1 += 1.0;
        }
        if (y - 1.5 * l).abs() < 0.5 * dx {
            s2 += p.v[i].x;
            n2 += 1.0;
        }
    }
    let (peak1, peak2) = (s1 / n1, -s2 / n2);
    let want = exact.velocity(0.5 * l, t);
    println!(
        "Poiseuille: t = {t:.3}, peaks {peak1:.5e} / {peak2:.5e} vs series {want:.5e} (errors {:.2} %, {:.2} %), max |v − v_exact| = {:.2} % of the peak",
        100.0 * (peak1 - want).abs() / want,
        100.0 * (peak2 - want).abs() / want,
        100.0 * err_max / want
    );
    assert!((peak1 - want).abs() < 0.01 * want);
    assert!((peak2 - want).abs() < 0.01 * want);
}

/// Heat conduction (the reference's heatconduction example, Cleary & Monaghan 1999): a 2-D
/// bar 1 m × 0.1 m, lattice 0.01, e = 1 left of x = 0.495 and 2 right, sph/heatconduction
/// D = 1e−4, h = 0.02, particles held by fix meso/stationary, t = 4 (160 steps).
/// Law: E(x, t) = 1.5 + 0.5 erf((x − 0.495)/√(4Dt)). Tolerance: L∞ error < 1 % of ΔT = 1
/// (the diffusion length √(4Dt) = 0.04 spans 4 particles; the Brookshaw Laplacian is second
/// order, error ≈ (dx/ℓ)²/12 ≈ 0.5 % of ΔT at the steepest point). Total energy Σe is
/// conserved to round-off (pairwise antisymmetric flux).
#[test]
fn heat_conduction_erf_profile() {
    let dx = 0.01;
    let domain = Domain::new(
        2,
        DVec3::new(0.0, 0.0, -0.005),
        DVec3::new(1.0, 0.1, 0.005),
        [Boundary::Fixed, Boundary::Periodic, Boundary::Periodic],
    );
    let mut sim = Simulation::new(domain.clone(), 1, true).unwrap();
    let lat = Lattice::new(LatticeStyle::Sq, dx, false, 2);
    for x in lat.points(domain.lo, domain.hi, 2, [false; 3]) {
        let mut p = ParticleInit::new(x, 1, 0);
        p.rho = 0.1;
        p.e = if x.x < 0.4999 { 1.0 } else { 2.0 };
        sim.add_particle(p).unwrap();
    }
    assert_eq!(sim.particles.n_local(), 1000);
    sim.type_mass[1] = Some(1e-5);
    let mut ff = ForceField::new(
        2,
        1,
        &[StyleEntry {
            kind: StyleKind::HeatConduction,
            every: 0,
        }],
    )
    .unwrap();
    let d = 1e-4;
    ff.set_coeff(
        StyleKind::HeatConduction,
        1,
        1,
        Coeff::HeatConduction { d, h: 0.02 },
    )
    .unwrap();
    sim.forcefield = Some(ff);
    sim.add_fix(NamedFix {
        id: "s".into(),
        group: 1,
        fix: Fix::MesoStationary,
    });
    sim.dt = 0.025;
    let e0: f64 = sim.particles.e.iter().sum();
    sim.run(160, &mut NoHooks).unwrap();
    let p = &sim.particles;
    let e1: f64 = p.e[..p.n_local()].iter().sum();
    let t = sim.time;
    let mut err: f64 = 0.0;
    for i in 0..p.n_local() {
        let want = 1.5 + 0.5 * heat::erf((p.x[i].x - 0.495) / (4.0 * d * t).sqrt());
        err = err.max((p.e[i] - want).abs());
    }
    println!(
        "heat: t = {t}, L∞ error {:.3} % of ΔT, Σe drift {:.2e}",
        100.0 * err,
        (e1 - e0) / e0
    );
    assert!(err < 0.01);
    assert!(((e1 - e0) / e0).abs() < 1e-12);
}

/// Shock tube (the reference's shock_tube example, guide §5.2): ideal gas γ = 1.4,
/// left ρ = 1, p = 1 (m = 1), right ρ = 0.25, p = 0.25 (m = 0.25), lattice 1, h = 4,
/// sph/rhosum + sph/idealgas (α = 0.75), quasi-1-D (fy = 0), t = 20. Law: the exact Riemann
/// solution (Toro): ρ*_L = 0.5939, ρ*_R = 0.3964, u* = 0.5856, p* = 0.4821. Measured as means
/// over the plateaus, 2h away from each wave (the waves are smeared over ≈ 2h by the kernel
/// and the artificial viscosity). Tolerance 3 %: Monaghan's viscosity overshoots behind the
/// shock and leaves the known "wall heating" bump at the contact; plateau means away from
/// both are within ≈ 1–2 % in published SPH shock tubes at this resolution.
#[test]
fn shock_tube_plateaus() {
    let lo = DVec3::new(-100.0, -4.0, -0.1);
    let hi = DVec3::new(150.0, 4.0, 0.1);
    let domain = Domain::new(
        2,
        lo,
        hi,
        [Boundary::Shrink, Boundary::Periodic, Boundary::Periodic],
    );
    let mut sim = Simulation::new(domain.clone(), 2, true).unwrap();
    let lat = Lattice::new(LatticeStyle::Sq, 1.0, true, 2);
    for x in lat.points(lo, hi, 2, [false; 3]) {
        let left = x.x <= 0.0;
        let mut p = ParticleInit::new(x, if left { 1 } else { 2 }, 0);
        p.rho = if left { 1.0 } else { 0.25 };
        p.e = if left { 2.5 } else { 0.625 };
        sim.add_particle(p).unwrap();
    }
    sim.type_mass[1] = Some(1.0);
    sim.type_mass[2] = Some(0.25);
    let styles = [
        StyleEntry {
            kind: StyleKind::RhoSum,
            every: 1,
        },
        StyleEntry {
            kind: StyleKind::IdealGas,
            every: 0,
        },
    ];
    let mut ff = ForceField::new(2, 2, &styles).unwrap();
    for (i, j) in [(1, 1), (1, 2), (2, 2)] {
        ff.set_coeff(StyleKind::RhoSum, i, j, Coeff::RhoSum { h: 4.0 })
            .unwrap();
        ff.set_coeff(
            StyleKind::IdealGas,
            i,
            j,
            Coeff::IdealGas {
                alpha: 0.75,
                h: 4.0,
            },
        )
        .unwrap();
    }
    sim.forcefield = Some(ff);
    sim.add_fix(NamedFix {
        id: "i".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim.add_fix(NamedFix {
        id: "y".into(),
        group: 1,
        fix: Fix::SetForce {
            f: [None, Some(Value::Const(0.0)), Some(Value::Const(0.0))],
            region: None,
        },
    });
    sim.dt = 0.05;
    let e0: f64 = (0..sim.particles.n_local())
        .map(|i| sim.particles.e[i])
        .sum();
    sim.run(400, &mut NoHooks).unwrap();
    let exact = riemann::solve(
        riemann::State::new(1.0, 0.0, 1.0),
        riemann::State::new(0.25, 0.0, 0.25),
        1.4,
    )
    .unwrap();
    let t = sim.time;
    let p = &sim.particles;
    let contact = exact.u_star * t;
    let shock = match exact.right_wave {
        riemann::Wave::Shock { speed } => speed * t,
        _ => panic!("expected a right shock"),
    };
    let tail = match exact.left_wave {
        riemann::Wave::Rarefaction { tail, .. } => tail * t,
        _ => panic!("expected a left rarefaction"),
    };
    let h = 4.0;
    let mean = |a: f64, b: f64, f: &dyn Fn(usize) -> f64| {
        let v: Vec<f64> = (0..p.n_local())
            .filter(|&i| p.x[i].x > a && p.x[i].x < b)
            .map(f)
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    let pressure = |i: usize| 0.4 * p.rho[i] * p.e[i] / p.mass[i];
    let rho_l = mean(tail + 2.0 * h, contact - 2.0 * h, &|i| p.rho[i]);
    let rho_r = mean(contact + 2.0 * h, shock - 2.0 * h, &|i| p.rho[i]);
    let u = mean(tail + 2.0 * h, shock - 2.0 * h, &|i| p.v[i].x);
    let pr = mean(tail + 2.0 * h, shock - 2.0 * h, &pressure);
    let ke: f64 = (0..p.n_local())
        .map(|i| 0.5 * p.mass[i] * p.v[i].length_squared())
        .sum();
    let e1: f64 = p.e[..p.n_local()].iter().sum();
    println!(
        "shock tube t = {t}: ρ*L {rho_l:.4} ({:.4}), ρ*R {rho_r:.4} ({:.4}), u* {u:.4} ({:.4}), p* {pr:.4} ({:.4}); energy drift {:.2e}",
        exact.rho_star_left, exact.rho_star_right, exact.u_star, exact.p_star, (e1 + ke - e0) / e0
    );
    let rel = |a: f64, b: f64| (a - b).abs() / b;
    assert!(rel(rho_l, exact.rho_star_left) < 0.03);
    assert!(rel(rho_r, exact.rho_star_right) < 0.03);
    assert!(rel(u, exact.u_star) < 0.03);
    assert!(rel(pr, exact.p_star) < 0.03);
}
