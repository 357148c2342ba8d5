//! Typed errors for invalid set-ups and the blow-up diagnosis.

mod common;
use common::*;
use sph::*;

#[test]
fn invalid_parameters_are_typed_errors() {
    let styles = [StyleEntry {
        kind: StyleKind::TaitWaterMultiphase,
        every: 0,
    }];
    let mut ff = ForceField::new(2, 2, &styles).unwrap();
    let good = Coeff::TaitWaterMultiphase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.1,
        gamma: 1.0,
        h: 0.1,
        pb: 0.0,
    };
    // h ≤ 0
    let bad_h = Coeff::TaitWaterMultiphase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.1,
        gamma: 1.0,
        h: 0.0,
        pb: 0.0,
    };
    assert!(matches!(
        ff.set_coeff(StyleKind::TaitWaterMultiphase, 1, 1, bad_h),
        Err(SphError::InvalidParameter { name: "h", .. })
    ));
    // negative viscosity
    let bad_eta = Coeff::TaitWaterMultiphase {
        rho0: 1.0,
        c0: 10.0,
        eta: -1.0,
        gamma: 1.0,
        h: 0.1,
        pb: 0.0,
    };
    assert!(matches!(
        ff.set_coeff(StyleKind::TaitWaterMultiphase, 1, 1, bad_eta),
        Err(SphError::InvalidParameter { name: "eta", .. })
    ));
    // type out of range
    assert!(matches!(
        ff.set_coeff(StyleKind::TaitWaterMultiphase, 1, 3, good),
        Err(SphError::UnknownType { kind: 3, ntypes: 2 })
    ));
    // a style that is not on the pair_style line
    assert!(matches!(
        ff.set_coeff(
            StyleKind::SurfaceTension,
            1,
            1,
            Coeff::SurfaceTension { h: 0.1 }
        ),
        Err(SphError::StyleNotListed { .. })
    ));
    // a missing pair for a plain pair_style
    ff.set_coeff(StyleKind::TaitWaterMultiphase, 1, 1, good)
        .unwrap();
    assert_eq!(
        ff.check_complete(),
        Err(SphError::MissingPair {
            style: "sph/taitwater/multiphase",
            i: 1,
            j: 2
        })
    );
    // duplicate style
    assert!(ForceField::new(2, 2, &[styles[0], styles[0]]).is_err());
}

#[test]
fn bad_mass_and_density_are_reported_with_the_particle() {
    let dx = 0.1;
    let mut sim = lattice_box(2, [1.0, 1.0, 0.0], dx, 1, [Boundary::Periodic; 3]);
    let ph = Phase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.1,
        gamma: 1.0,
        pb: 0.0,
    };
    multiphase_stack(
        &mut sim,
        3.0 * dx,
        &[ph],
        &[vec![0.0; 2], vec![0.0; 2]],
        false,
    );
    integrate_all(&mut sim);
    sim.dt = 1e-4;
    // masses were never set
    match sim.run(1, &mut NoHooks) {
        Err(SphError::BadMass {
            id: 1,
            kind: 1,
            mass,
        }) => assert_eq!(mass, 0.0),
        other => panic!("expected BadMass, got {other:?}"),
    }
    set_phase_density(&mut sim, 1, 1.0, dx);
    sim.particles.rho[4] = 0.0;
    let id = sim.particles.id[4];
    match sim.run(1, &mut NoHooks) {
        Err(e @ SphError::BadDensity { id: i, rho, .. }) => {
            assert_eq!((i, rho), (id, 0.0));
            assert!(e.to_string().contains(&format!("particle {id} ")), "{e}");
        }
        other => panic!("expected a density error, got {other:?}"),
    }
    assert!(matches!(
        Simulation::new(
            Domain::new(4, DVec3::ZERO, DVec3::ONE, [Boundary::Periodic; 3]),
            1,
            false
        ),
        Err(SphError::InvalidParameter {
            name: "dimension",
            ..
        })
    ));
}

/// A time step 1000 times the acoustic limit makes the weakly compressible fluid explode;
/// the run must stop with a BlowUp that names a particle and the step, and keep a
/// snapshot of an earlier good state.
#[test]
fn blow_up_stops_the_run_with_a_diagnosis() {
    let dx = 0.05;
    let mut sim = lattice_box(2, [1.0, 1.0, 0.0], dx, 1, [Boundary::Periodic; 3]);
    let ph = Phase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.01,
        gamma: 7.0,
        pb: 1.0,
    };
    multiphase_stack(
        &mut sim,
        3.0 * dx,
        &[ph],
        &[vec![0.0; 2], vec![0.0; 2]],
        false,
    );
    set_phase_density(&mut sim, 1, 1.0, dx);
    // a compressed corner drives a strong pressure wave
    for i in 0..sim.particles.n_local() {
        if sim.particles.x[i].x < 0.3 {
            sim.particles.x[i].x *= 0.5;
        }
    }
    integrate_all(&mut sim);
    sim.snapshot_every = 1;
    sim.dt = 1000.0 * timestep::acoustic(dx, 10.0);
    let err = sim.run(1000, &mut NoHooks).unwrap_err();
    match &err {
        SphError::BlowUp { step, id, what, .. } => {
            assert!(*step >= 1 && *id >= 1, "{err}");
            assert!(
                what.contains("non-finite") || what.contains("outside"),
                "{what}"
            );
            let good = sim.last_good().expect("a snapshot is kept");
            assert!(good.step < *step);
            assert!(good.particles.x.iter().all(|x| x.is_finite()));
        }
        other => panic!("expected BlowUp, got {other:?}"),
    }
    println!("{err}");
}
