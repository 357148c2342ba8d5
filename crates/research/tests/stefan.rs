//! The 1-D Stefan problem (research::stefan) at a coarse resolution: a vapour layer on a hot
//! wall, liquid at saturation, `fix phase_change ... model latent`. Law: δ(t) = 2λ√(α_v t),
//! λ e^{λ²} erf λ = St/√π, and the erf profile in the vapour. At dx = 1/20 (138 particles,
//! 1389 steps; the front moves from 4 to 13 spacings) the front is within 3.3 % at 50 sampled
//! times and the vapour temperature within 4.2 % of ΔT at the end (measured 3.24 %, 4.14 %);
//! tolerance 5 % on both. The resolution study (examples/stefan.rs) shows both errors falling.

use research::stefan::Stefan;

#[test]
fn stefan_front_and_profile_at_coarse_resolution() {
    let case = Stefan {
        st: 0.5,
        dx: 1.0 / 20.0,
        delta0: 0.2,
        span: 0.5,
    };
    let r = case.run(50);
    assert!(
        r.front_error < 0.05,
        "front error {:.2} %",
        100.0 * r.front_error
    );
    assert!(
        r.profile_error < 0.05,
        "profile error {:.2} % of ΔT",
        100.0 * r.profile_error
    );
    // the front did move: from 0.2 to about 0.69
    assert!(r.front > 0.6 && r.exact > 0.68, "{r:?}");
}
