//! Bubble growth in superheated liquid (research::scriven), `fix phase_change ... model
//! enthalpy`, at a coarse resolution (seed R₀ = 5dx, 3600 particles, 100 steps). What holds:
//! - the energy books: Σ m e + latent charged + heat held at the interface is constant
//!   (stationary particles, conduction alone, no heat entering), to 1e-12 relative;
//! - no held interface particle is below T_sat (the fix sets them to it; conduction then only
//!   heats them);
//! - the bubble grows (R rises monotonically in the samples).
//!
//! R(t) = 2β√(αt) itself is not met: without surface tension the growth into superheated
//! liquid is unstable and the vapour fingers along the lattice (docs/validation.md#boiling).

use research::scriven::Scriven;
use sph::fixes::phase_change::Model;
use sph::*;

#[test]
fn enthalpy_model_keeps_the_books_and_holds_the_interface_at_saturation() {
    let case = Scriven {
        ja: 0.5,
        dx: 0.1,
        r0: 0.5,
        r1: 1.0,
        model: Model::Enthalpy,
        capillary: 0.0,
        reach: 1.5,
    };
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
            assert!(pc.events > 0 && !pc.held.is_empty(), "step {k}: {pc:?}");
            let p = &sim.particles;
            for i in 0..p.n_local() {
                if pc.held.contains_key(&p.id[i]) {
                    assert_eq!(p.kind[i], 1);
                    // set to T_sat by this step's fix, then heated by conduction
                    assert!(
                        p.e[i] >= -1e-12,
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
