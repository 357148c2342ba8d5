//! Bubble growth in superheated liquid (research::scriven), the 2-D equal-density Scriven
//! problem at a coarse resolution (R_end = 10dx, seed R₀ = 5dx: the bubble is 10 particles
//! across from the start; 3600 particles, 212 steps):
//! - `model enthalpy capillary 0.05dx front 0.17`, cutoff 1.01dx: R(t) = 2β√(αt) (β² e^{β²}
//!   E1(β²) = Ja) within 5 % at every one of 20 samples (3.24 % measured), and the liquid
//!   temperature beyond R + 2dx within 8 % of ΔT of T∞ − ΔT·E1(r²/4αt)/E1(β²) at the end
//!   (5.71 % measured; both errors fall with the spacing, docs/validation.md);
//! - the energy books, with and without the regularisation: Σ m e + latent charged + heat
//!   held at the interface is constant (stationary particles, conduction alone, no heat
//!   entering), to 1e-12 relative; without it no held interface particle is below T_sat (the
//!   fix sets them to it; conduction then only heats them); the bubble grows.

use research::scriven::Scriven;
use sph::fixes::phase_change::Model;
use sph::*;

fn case(regularised: bool) -> Scriven {
    let dx = 0.1;
    let (capillary, reach, front) = if regularised {
        (0.05 * dx, 1.01, 0.17)
    } else {
        (0.0, 1.5, 0.0)
    };
    Scriven {
        ja: 0.5,
        dx,
        r0: 0.5,
        r1: 1.0,
        model: Model::Enthalpy,
        capillary,
        reach,
        front,
    }
}

#[test]
fn regularised_bubble_follows_scriven() {
    let r = case(true).run(20);
    assert!(
        r.radius_error < 0.05,
        "max R error {} (R {} against {})",
        r.radius_error,
        r.radius,
        r.exact
    );
    assert!(r.profile_error < 0.08, "max T error {}", r.profile_error);
}

fn books_balance(case: Scriven) {
    let mut sim = case.build();
    sim.setup(&mut NoHooks).unwrap();
    let books = |sim: &Simulation| {
        let p = &sim.particles;
        let me: f64 = (0..p.n_local()).map(|i| p.mass[i] * p.e[i]).sum();
        let pc = sim
            .fixes
            .iter()
            .find_map(|f| match &f.fix {
                Fix::PhaseChange(pc) => Some(pc.state.clone()),
                _ => None,
            })
            .unwrap();
        (me + pc.latent + pc.held_total(), pc)
    };
    let (start, _) = books(&sim);
    let mut r = case.measured_radius(&sim);
    for k in 1..=100 {
        sim.step(&mut NoHooks).unwrap();
        if k % 20 == 0 {
            let (total, pc) = books(&sim);
            assert!(
                (total - start).abs() < 1e-12 * start,
                "step {k}: books {total} against {start}"
            );
            // the regularised interface takes longer over its first particles
            assert!(
                (pc.events > 0 || k < 100) && !pc.held.is_empty(),
                "step {k}: {pc:?}"
            );
            let p = &sim.particles;
            for i in 0..p.n_local() {
                if pc.held.contains_key(&p.id[i]) {
                    assert_eq!(p.kind[i], 1);
                    // set to T_sat by this step's fix, then heated by conduction (with the
                    // capillary term a notch is held below T_sat)
                    assert!(
                        case.capillary > 0.0 || p.e[i] >= -1e-12,
                        "held particle {} at T {}",
                        p.id[i],
                        p.e[i]
                    );
                }
            }
            let now = case.measured_radius(&sim);
            assert!(now > r, "step {k}: R {now} after {r}");
            r = now;
        }
    }
}

#[test]
fn enthalpy_model_keeps_the_books_and_holds_the_interface_at_saturation() {
    books_balance(case(false));
}

#[test]
fn regularised_enthalpy_model_keeps_the_books() {
    books_balance(case(true));
}
