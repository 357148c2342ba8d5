//! The mode-2 oscillation of a 2-D droplet (research::oscillation) against the viscous normal
//! mode of two equal fluids (research::lamb: the linearised Navier–Stokes equations on both
//! sides of a circle with surface tension, the 2-D counterpart of Prosperetti 1980).
//!
//! R/dx = 12, ρ 1:1, η = 0.02 (the vorticity layer √(2ν/ω) ≈ 0.045 is about h, so SPH
//! resolves it; at η = 10⁻³ it is thinner than a particle spacing and the period cannot
//! converge to either theory), c = 20, p_b = 0.75, the corrected stress, started round with
//! the mode's own velocity field, 2 Lamb periods. Measured: the period from the crossings
//! −0.47 % of the viscous mode's (Lamb's inviscid one is 12 % shorter), the damping rate 1.18×
//! the mode's (docs/validation.md). Tolerances: the period within 2 % (the crossings' estimate
//! is within 1 % at R/dx 12–24; the fit's moves by a few per cent, so it is not tested); the
//! damping rate between 1× and 2× (SPH adds dissipation at the interface; the inviscid
//! answer, γ = 0, and a droplet that stops within a period both fail).

use research::oscillation::Oscillation;

#[test]
fn mode_two_period_follows_the_viscous_theory() {
    let case = Oscillation {
        pb: 0.75,
        mode: true,
        ..Oscillation::default()
    };
    let m = case.run(2.0);
    let err = m.period_crossings / m.viscous - 1.0;
    let ratio = m.gamma / m.viscous_gamma;
    println!(
        "period {:.5} (fit {:.5}) against the viscous mode's {:.5} ({:+.2} %), Lamb {:.5}; γ {:.3} against {:.3} (×{ratio:.2}); misfit {:.3}",
        m.period_crossings,
        m.period,
        m.viscous,
        100.0 * err,
        m.lamb,
        m.gamma,
        m.viscous_gamma,
        m.misfit
    );
    assert!(
        err.abs() < 0.02,
        "period {:+.2} % off the viscous mode",
        100.0 * err
    );
    assert!(
        (1.0..2.0).contains(&ratio),
        "damping ×{ratio:.2} of the viscous mode's"
    );
    assert!(
        m.misfit < 0.1,
        "a damped sine does not describe D(t): misfit {}",
        m.misfit
    );
}
