//! The transport velocity of `fix meso transport` (sph::fixes::transport).

mod common;
use common::*;
use sph::*;

/// A periodic 2-D unit square of nx × nx particles of one phase (ρ₀ = 1, sound speed `c`,
/// η = 0.05, no background pressure in the momentum equation), every particle displaced by
/// up to `jitter`·dx in each direction (a fixed pseudo-random sequence), integrated by `fix`;
/// dt from the viscous limit and the acoustic one of a sound speed 10.
fn disordered_box(nx: usize, jitter: f64, c: f64, fix: Fix) -> Simulation {
    let dx = 1.0 / nx as f64;
    let mut sim = lattice_box(2, [1.0, 1.0, 1.0], dx, 1, [Boundary::Periodic; 3]);
    let mut seed: u64 = 12345;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for i in 0..sim.particles.n_local() {
        let d = DVec3::new(next(), next(), 0.0) * (2.0 * jitter * dx);
        sim.particles.x[i] += d;
    }
    let ph = Phase {
        rho0: 1.0,
        c0: c,
        eta: 0.05,
        gamma: 1.0,
        pb: 1.0,
    };
    multiphase_stack(&mut sim, 3.0 * dx, &[ph], &[], false);
    set_phase_density(&mut sim, 1, 1.0, dx);
    sim.add_fix(NamedFix {
        id: "i".into(),
        group: 1,
        fix,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1.0, ph.eta),
        timestep::acoustic(dx, 10.0),
    ]);
    sim
}

/// The relative spread of the summed densities, std(ρ)/mean(ρ): zero on a regular lattice.
fn density_spread(sim: &Simulation) -> f64 {
    let p = &sim.particles;
    let n = p.n_local() as f64;
    let mean = p.rho[..p.n_local()].iter().sum::<f64>() / n;
    let var = p.rho[..p.n_local()]
        .iter()
        .map(|r| (r - mean) * (r - mean))
        .sum::<f64>()
        / n;
    var.sqrt() / mean
}

/// Law: the background pressure of the transport velocity moves the particles, not the
/// fluid: its force is p_bg times the zeroth-order error Σ_j (V_i² + V_j²)∇W_ij of a uniform
/// pressure, which pushes particles from where they crowd to where they are sparse and
/// vanishes on a regular arrangement, and it enters the drift only. With no pressure in the
/// momentum equation (c = 0) and the fluid at rest, 24 × 24 particles displaced by up to
/// 0.15dx, p_bg = 100 (ρ₀c² of c = 10) and t = 0.1 (about 100 steps): the spread of the summed
/// densities falls by more than 3× while every material velocity stays exactly zero (the
/// extra stress ρv ⊗ (ṽ − v) is zero at v = 0); without the option nothing moves.
#[test]
fn transport_velocity_regularises_a_disordered_arrangement() {
    let run = |fix: Fix| {
        let mut sim = disordered_box(24, 0.15, 0.0, fix);
        sim.setup(&mut NoHooks).unwrap();
        let start = density_spread(&sim);
        let n = (0.1 / sim.dt).round() as u64;
        for _ in 0..n {
            sim.step(&mut NoHooks).unwrap();
        }
        (start, density_spread(&sim), max_speed(&sim))
    };
    let transport = Fix::MesoTransport(Transport {
        p_bg: 100.0,
        stress: true,
    });
    let (s0, with, umax) = run(transport);
    let (_, without, _) = run(Fix::Meso);
    assert!(s0 > 1e-2, "the start is disordered: spread {s0:.3e}");
    assert!(
        with < s0 / 3.0,
        "with the transport velocity the spread {s0:.3e} → {with:.3e} falls by more than 3×"
    );
    assert_eq!(umax, 0.0, "the material velocity stays zero");
    // (the particles are only re-sorted: the sums change in their last bits)
    assert!(
        (without - s0).abs() < 1e-12 * s0,
        "without the option nothing moves: {s0:.15e} → {without:.15e}"
    );
    eprintln!("density spread {s0:.4e} → {with:.4e} with the transport velocity");
}

/// Law: momentum conservation. With a sound speed c = 10 and the extra stress on, every
/// momentum term is pair-antisymmetric, so Σ m v stays zero to round-off (10⁻¹² of the
/// mass times the largest speed) while the disordered particles relax acoustically.
#[test]
fn transport_velocity_conserves_momentum() {
    let transport = Fix::MesoTransport(Transport {
        p_bg: 100.0,
        stress: true,
    });
    let mut sim = disordered_box(16, 0.15, 10.0, transport);
    sim.setup(&mut NoHooks).unwrap();
    for _ in 0..50 {
        sim.step(&mut NoHooks).unwrap();
    }
    let (mom, umax) = (momentum(&sim), max_speed(&sim));
    assert!(umax > 1e-3, "the particles move: {umax:.3e}");
    assert!(
        mom.length() < 1e-12 * umax,
        "momentum {mom:?} (largest speed {umax:.3e}, mass 1)"
    );
}

/// The fused passes do not sum the transport velocity: a run that asks for it gives the same
/// bits with the fused passes enabled as with them off (it must run the general passes).
#[test]
fn transport_velocity_runs_in_the_general_passes() {
    let run = |fused: bool| {
        let transport = Fix::MesoTransport(Transport {
            p_bg: 100.0,
            stress: true,
        });
        let mut sim = disordered_box(16, 0.15, 10.0, transport);
        sim.fused_enabled = fused;
        sim.setup(&mut NoHooks).unwrap();
        for _ in 0..20 {
            sim.step(&mut NoHooks).unwrap();
        }
        let p = &sim.particles;
        let mut out: Vec<(u64, [u64; 4])> = (0..p.n_local())
            .map(|i| {
                let (x, v) = (p.x[i], p.v[i]);
                (
                    p.id[i],
                    [x.x.to_bits(), x.y.to_bits(), v.x.to_bits(), v.y.to_bits()],
                )
            })
            .collect();
        out.sort();
        out
    };
    assert!(
        run(true) == run(false),
        "the fused set-up must hand the run to the general passes"
    );
}

/// Without its extra stress the formulation still regularises, and with a vanishing
/// background pressure it is `fix meso` to round-off (the transport shift is p_bg·Δt²-small).
#[test]
fn transport_velocity_with_a_tiny_background_is_fix_meso() {
    let run = |fix: Fix| {
        let mut sim = disordered_box(16, 0.15, 10.0, fix);
        sim.fused_enabled = false;
        sim.setup(&mut NoHooks).unwrap();
        for _ in 0..20 {
            sim.step(&mut NoHooks).unwrap();
        }
        let p = &sim.particles;
        let mut out: Vec<(u64, DVec3)> = (0..p.n_local()).map(|i| (p.id[i], p.x[i])).collect();
        out.sort_by_key(|e| e.0);
        out
    };
    let a = run(Fix::Meso);
    let b = run(Fix::MesoTransport(Transport {
        p_bg: 1e-12,
        stress: false,
    }));
    let dx = 1.0 / 16.0;
    let worst = a
        .iter()
        .zip(&b)
        .map(|(p, q)| (p.1 - q.1).length())
        .fold(0.0, f64::max);
    assert!(worst < 1e-12 * dx, "largest difference {worst:.3e}");
}

/// Laplace's law Δp = σ/R for a 2-D droplet (R = 0.25 drawn, R/dx = 9, σ = α = 1, ρ = 1 and
/// η = 0.05 in both phases, c = 10, h = 3dx, R from the droplet's particle volumes, Δp the
/// mean pressure inside r < R − 2h minus outside r > R + 2h over t ∈ [0.3, 0.6]), once with
/// the transport velocity (no background in the momentum equation, p_bg = 30ρ₀c²) and once
/// with `fix meso` and the background ρ₀c² in the equation of state. Tolerance 2.5 % with the
/// option (measured +1.62 %), and closer to σ/R than without it (+2.62 %): at this
/// resolution the error is the interface's discretisation (docs/notes/wall-free-journal.md
/// §4 has R/dx = 12–24).
#[test]
fn transport_velocity_static_droplet_laplace_2d() {
    let run = |transport: bool| {
        let nx = 36;
        let dx = 1.0 / nx as f64;
        let h = 3.0 * dx;
        let (r0, centre) = (0.25, DVec3::new(0.5, 0.5, 0.0));
        let ph = Phase {
            rho0: 1.0,
            c0: 10.0,
            eta: 0.05,
            gamma: 1.0,
            pb: if transport { 1.0 } else { 0.0 },
        };
        let fix = if transport {
            Fix::MesoTransport(Transport {
                p_bg: 3000.0,
                stress: true,
            })
        } else {
            Fix::Meso
        };
        let mut sim = drop_in_box(2, 1.0, dx, ph, 1.0, fix, |x| (x - centre).length() < r0);
        let n = (0.6 / sim.dt).round() as u64;
        let (mut dp, mut rad, mut k) = (0.0, 0.0, 0.0);
        let mut hooks = EachStep(|s: &Simulation| {
            if s.step <= n / 2 {
                return;
            }
            let p = &s.particles;
            let mean = |sel: &dyn Fn(f64) -> bool| {
                let (mut sum, mut m) = (0.0, 0.0);
                for i in 0..p.n_local() {
                    if sel((p.x[i] - centre).length()) {
                        sum += 100.0 * (p.rho[i] - ph.pb);
                        m += 1.0;
                    }
                }
                sum / m
            };
            dp += mean(&|r| r < r0 - 2.0 * h) - mean(&|r| r > r0 + 2.0 * h);
            let area: f64 = (0..p.n_local())
                .filter(|&i| p.kind[i] == 2)
                .map(|i| p.mass[i] / p.rho[i])
                .sum();
            rad += (area / std::f64::consts::PI).sqrt();
            k += 1.0;
        });
        sim.run(n, &mut hooks).unwrap();
        let (dp, r) = (dp / k, rad / k);
        dp * r - 1.0
    };
    let (with, without) = (run(true), run(false));
    eprintln!("Δp·R/σ − 1: {with:+.4} with the transport velocity, {without:+.4} without");
    assert!(
        with.abs() < 0.025,
        "with the transport velocity: {:+.3} %",
        100.0 * with
    );
    assert!(
        with.abs() < without.abs(),
        "closer to σ/R with it ({:+.3} %) than without ({:+.3} %)",
        100.0 * with,
        100.0 * without
    );
}

/// A restored state with the transport velocity, whose last acceleration a restart does not
/// store, is set up afresh: its continuation equals the same state set up afresh bit for bit
/// (resuming from the stored forces with no acceleration would drift the first step
/// differently).
#[test]
fn transport_velocity_restored_state_is_set_up_afresh() {
    let transport = Fix::MesoTransport(Transport {
        p_bg: 100.0,
        stress: true,
    });
    let mut sim = disordered_box(12, 0.15, 10.0, transport);
    sim.run(10, &mut NoHooks).unwrap();
    let state = sim.full_state();
    let continue_from = |resume: bool| {
        let mut b = Simulation::from_full_state(state.clone()).unwrap();
        b.forcefield = sim.forcefield.clone();
        for f in &sim.fixes {
            b.add_fix(f.clone());
        }
        assert!(b.will_resume(), "the state offers a continuation");
        if !resume {
            b.discard_resume();
        }
        b.run(5, &mut NoHooks).unwrap();
        b.particles.x[..b.particles.n_local()].to_vec()
    };
    assert_eq!(continue_from(true), continue_from(false));
}
