//! `fix phase_change`: the energy books of a boiling run, momentum and mass, determinism over
//! thread counts, the two-particle case of the reference's formula checks, and the edge
//! case with no heavy donor.

mod common;

use common::lattice_box;
use sph::fixes::phase_change::{Chance, NoDonor, PhaseChange, PhaseChangeState, Split, Stream};
use sph::*;

/// The fix as the reference's syntax gives it with this engine's defaults.
fn fix(
    tc: f64,
    tt: f64,
    hwv: f64,
    dr: f64,
    m_new: f64,
    cutoff: f64,
    chance: Chance,
) -> PhaseChange {
    PhaseChange {
        dr,
        m_new,
        cutoff,
        ..PhaseChange::new(tc, tt, hwv, 1, 2, chance)
    }
    .seeded(123456)
}

fn add(sim: &mut Simulation, id: &str, group: u32, f: Fix) {
    sim.add_fix(NamedFix {
        id: id.into(),
        group,
        fix: f,
    });
}

/// Density sum, colour gradient and heat conduction without a clamp (which conserves Σ m e),
/// cutoff `h` on every pair, conductivity `k`.
fn heat_field(sim: &mut Simulation, h: f64, k: f64) {
    let entry = |kind, every| StyleEntry { kind, every };
    let styles = [
        entry(StyleKind::RhoSumMultiphase, 1),
        entry(StyleKind::ColorGradient, 1),
        entry(StyleKind::HeatConductionMultiphase, 0),
    ];
    let mut ff = ForceField::new(sim.domain.dim, 2, &styles).unwrap();
    for (i, j) in [(1, 1), (1, 2), (2, 2)] {
        ff.set_coeff(
            StyleKind::RhoSumMultiphase,
            i,
            j,
            Coeff::RhoSumMultiphase { h },
        )
        .unwrap();
        let alpha = if i == j { 0.0 } else { 1.0 };
        ff.set_coeff(
            StyleKind::ColorGradient,
            i,
            j,
            Coeff::ColorGradient { h, alpha },
        )
        .unwrap();
        let c = Coeff::HeatConductionMultiphase { k, h, clamp: None };
        ff.set_coeff(StyleKind::HeatConductionMultiphase, i, j, c)
            .unwrap();
    }
    sim.forcefield = Some(ff);
}

/// A periodic 2-D box of superheated liquid (type 1, T = 1) around a disc of vapour (type 2,
/// T = 0.6), everything drifting with the same velocity: without pressure forces the motion
/// stays uniform, so the kinetic energy changes only through the phase change.
fn boiling_box(dim: usize, stream: Stream) -> Simulation {
    let dx = 0.1;
    let h = 3.0 * dx;
    let per = [Boundary::Periodic; 3];
    let mut sim = lattice_box(dim, [1.0, 1.0, 1.0], dx, 2, per);
    let (rho_l, rho_v) = (1.0, 0.1);
    let vol = dx.powi(dim as i32);
    let v0 = DVec3::new(0.3, -0.1, if dim == 3 { 0.2 } else { 0.0 });
    let p = &mut sim.particles;
    for i in 0..p.n_local() {
        let vapour = (p.x[i] - DVec3::splat(0.5)).truncate().length() < 0.2
            && (dim == 2 || (p.x[i].z - 0.5).abs() < 0.2);
        p.kind[i] = if vapour { 2 } else { 1 };
        let (rho, t) = if vapour { (rho_v, 0.6) } else { (rho_l, 1.0) };
        p.rho[i] = rho;
        p.mass[i] = rho * vol;
        p.cv[i] = if vapour { 0.5 } else { 1.0 };
        p.e[i] = p.cv[i] * t;
        p.v[i] = v0;
    }
    heat_field(&mut sim, h, 0.01);
    sim.dt = 0.01;
    add(&mut sim, "integrate", 1, Fix::Meso);
    let mut pc = fix(0.0, 0.1, 2.0, 0.5 * dx, rho_v * vol, h, Chance::Prob(0.05));
    pc.stream = stream;
    add(&mut sim, "boil", 1, Fix::PhaseChange(Box::new(pc)));
    sim
}

/// (Σ m e, Σ ½ m v², Σ m, Σ m v) of the owned particles, each summed in id order.
fn books(sim: &Simulation) -> (f64, f64, f64, DVec3) {
    let p = &sim.particles;
    let mut ix: Vec<usize> = (0..p.n_local()).collect();
    ix.sort_by_key(|&i| p.id[i]);
    let mut b = (0.0, 0.0, 0.0, DVec3::ZERO);
    for i in ix {
        b.0 += p.mass[i] * p.e[i];
        b.1 += 0.5 * p.mass[i] * p.v[i].length_squared();
        b.2 += p.mass[i];
        b.3 += p.mass[i] * p.v[i];
    }
    b
}

fn state(sim: &Simulation) -> &PhaseChangeState {
    sim.fixes
        .iter()
        .find_map(|nf| match &nf.fix {
            Fix::PhaseChange(pc) => Some(&pc.state),
            _ => None,
        })
        .unwrap()
}

/// Energy books: with no heat entering (periodic box, no setmeso, conduction without a
/// clamp), Σ m e + Σ ½ m v² + Hwv·(vapour mass created) is constant to round-off over a
/// boiling run, as are the mass and the momentum (tolerance 1e-12 relative, about 50 ulp of
/// the sums); particles are created on many steps.
#[test]
fn energy_mass_and_momentum_books_balance_over_a_boiling_run() {
    for dim in [2, 3] {
        for stream in [Stream::Counter, Stream::Park] {
            let mut sim = boiling_box(dim, stream);
            let n0 = sim.particles.n_local();
            let (e0, k0, m0, p0) = books(&sim);
            let mut worst: f64 = 0.0;
            sim.setup(&mut NoHooks).unwrap();
            let mut steps_with_events = 0;
            for _ in 0..60 {
                let before = state(&sim).events;
                sim.step(&mut NoHooks).unwrap();
                steps_with_events += (state(&sim).events > before) as u32;
                let (e, k, _, _) = books(&sim);
                let total = e + k + state(&sim).latent;
                worst = worst.max((total - (e0 + k0)).abs() / (e0 + k0));
            }
            let st = state(&sim).clone();
            let n = sim.particles.n_local();
            let (_, _, m, p) = books(&sim);
            let what = format!("{dim}-D {stream:?}");
            assert!(
                steps_with_events >= 5,
                "{what}: events on {steps_with_events} steps"
            );
            assert_eq!(n as u64, n0 as u64 + st.events, "{what}: particle count");
            assert!(worst < 1e-12, "{what}: energy books off by {worst:e}");
            println!(
                "{what}: {} events on {steps_with_events} steps, books residual {worst:e}",
                st.events
            );
            assert!((m - m0).abs() < 1e-12 * m0, "{what}: mass {m} vs {m0}");
            assert!(
                (p - p0).length() < 1e-12 * p0.length(),
                "{what}: momentum {p} vs {p0}"
            );
            // the lists hold the new particles: every particle has neighbours
            let list = sim.neighbor_list();
            assert!(
                (0..n).all(|i| !list.of(i).is_empty()),
                "{what}: a particle without neighbours"
            );
            let ids: std::collections::BTreeSet<u64> =
                sim.particles.id[..n].iter().copied().collect();
            assert_eq!(ids.len(), n, "{what}: ids are unique");
        }
    }
}

/// (id, type, x, v, m, e) of one particle.
type Row = (u64, u32, [f64; 3], [f64; 3], f64, f64);

/// Every owned particle's (id, type, x, v, m, e), sorted by id, after `steps` steps on
/// `threads` threads.
fn run_on(threads: usize, steps: u64, dim: usize, stream: Stream) -> Vec<Row> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let mut sim = boiling_box(dim, stream);
        sim.run(steps, &mut NoHooks).unwrap();
        let p = &sim.particles;
        let mut v: Vec<_> = (0..p.n_local())
            .map(|i| {
                (
                    p.id[i],
                    p.kind[i],
                    p.x[i].to_array(),
                    p.v[i].to_array(),
                    p.mass[i],
                    p.e[i],
                )
            })
            .collect();
        v.sort_by_key(|t| t.0);
        v
    })
}

/// Contract: the same seed gives the same particles, bit for bit, on 1, 2 and 3 threads
/// (the counter stream is keyed by seed, step and id; events are applied in id order).
#[test]
fn the_same_seed_gives_the_same_bubble_on_1_2_3_threads() {
    for dim in [2, 3] {
        for stream in [Stream::Counter, Stream::Park] {
            let a = run_on(1, 30, dim, stream);
            assert!(
                a.len() > 10usize.pow(dim as u32),
                "{dim}-D: no particle was created"
            );
            assert_eq!(
                a,
                run_on(2, 30, dim, stream),
                "{dim}-D {stream:?}: 2 threads"
            );
            assert_eq!(
                a,
                run_on(3, 30, dim, stream),
                "{dim}-D {stream:?}: 3 threads"
            );
        }
    }
}

/// The two particles of the reference's formula check (multiphase_two_atoms/phase_change):
/// liquid (5,5,5) m 10 e 10 cv 3, vapour (5.6,5,5) m 2 e 2 cv 1; Tc = Tt = Hwv = dr = m_new =
/// cutoff = 1, prob 1, colour gradient only. One particle appears with m = 1; the liquid
/// keeps m·e = 100, so m = 9, e = 100/9. The reference splits e = ½(e − Hwv) = 0.5; the
/// conserving split gives (2·2 − 1·1)/3 = 1. Tolerance: 4 ulp.
#[test]
fn two_particles_give_the_derived_values() {
    for (split, e_v) in [(Split::Half, 0.5), (Split::Conserving, 1.0)] {
        let domain = Domain::new(
            3,
            DVec3::new(0.0, 0.0, -10.0),
            DVec3::splat(10.0),
            [Boundary::Periodic; 3],
        );
        let mut sim = Simulation::new(domain, 2, false).unwrap();
        for (x, kind, m, e, cv) in [(5.0, 1, 10.0, 10.0, 3.0), (5.6, 2, 2.0, 2.0, 1.0)] {
            let mut p = ParticleInit::new(DVec3::new(x, 5.0, 5.0), kind, 0);
            (p.mass, p.rho, p.e, p.cv) = (m, 1.0, e, cv);
            sim.add_particle(p).unwrap();
        }
        let styles = [StyleEntry {
            kind: StyleKind::ColorGradient,
            every: 1,
        }];
        let mut ff = ForceField::new(3, 2, &styles).unwrap();
        for (i, j, alpha) in [(1, 1, 0.0), (2, 2, 0.0), (1, 2, 1.0)] {
            ff.set_coeff(
                StyleKind::ColorGradient,
                i,
                j,
                Coeff::ColorGradient { h: 1.0, alpha },
            )
            .unwrap();
        }
        sim.forcefield = Some(ff);
        sim.dt = 0.0;
        let mut pc = fix(1.0, 1.0, 1.0, 1.0, 1.0, 1.0, Chance::Prob(1.0));
        pc.split = split;
        add(&mut sim, "fdep", 1, Fix::PhaseChange(Box::new(pc)));
        add(&mut sim, "integrate", 1, Fix::Meso);
        sim.run(1, &mut NoHooks).unwrap();
        let p = &sim.particles;
        assert_eq!(p.n_local(), 3, "{split:?}");
        let at = |id| p.index_of_id(id).unwrap();
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs();
        let (l, v, new) = (at(1), at(2), at(3));
        assert!(
            close(p.mass[l], 9.0) && close(p.e[l], 100.0 / 9.0),
            "{split:?}: liquid {} {}",
            p.mass[l],
            p.e[l]
        );
        assert_eq!((p.mass[v], p.mass[new], p.kind[new]), (2.0, 1.0, 2));
        assert!(
            close(p.e[v], e_v) && close(p.e[new], e_v),
            "{split:?}: {} {}",
            p.e[v],
            p.e[new]
        );
        // c ∥ x̂: the 3-D tangent is 0/0 and the random offsets place it, within dr/2 per axis
        let d = p.x[new] - p.x[v];
        assert!(d.abs().max_element() <= 0.5, "{split:?}: offset {d}");
    }
}

/// With no liquid neighbour heavier than m_new/2 the reference divides by zero; here the
/// event is skipped, or (`nodonor error`) the run stops with an error naming the particle.
#[test]
fn no_heavy_donor_skips_the_event_or_stops() {
    for nodonor in [NoDonor::Skip, NoDonor::Error] {
        let per = [Boundary::Periodic; 3];
        let mut sim = lattice_box(2, [1.0, 1.0, 1.0], 0.1, 2, per);
        let p = &mut sim.particles;
        for i in 0..p.n_local() {
            p.kind[i] = if i == 0 { 2 } else { 1 };
            (p.rho[i], p.mass[i], p.e[i], p.cv[i]) = (1.0, 0.01, 1.0, 1.0);
        }
        heat_field(&mut sim, 0.3, 0.0);
        add(&mut sim, "integrate", 1, Fix::Meso);
        let mut pc = fix(0.0, 0.0, 0.1, 0.05, 0.05, 0.3, Chance::Prob(1.0));
        pc.nodonor = nodonor;
        add(&mut sim, "boil", 1, Fix::PhaseChange(Box::new(pc)));
        let r = sim.run(1, &mut NoHooks);
        match nodonor {
            NoDonor::Skip => {
                r.unwrap();
                assert_eq!(sim.particles.n_local(), 100);
                assert_eq!(state(&sim).events, 0);
            }
            NoDonor::Error => {
                let e = r.unwrap_err().to_string();
                assert!(
                    e.contains("particle 1 (type 2)") && e.contains("m_new/2"),
                    "{e}"
                );
            }
        }
    }
}
