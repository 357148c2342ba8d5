//! Static 2-D droplet and bubble at a density ratio (research::RatioCase: one sound speed per
//! phase with the same stiffness ρ₀c², the rest pressure the same in both phases, density from
//! the number density, the density-weighted inter-particle pressure, the harmonic-mean
//! viscosity).

use research::{run_static, RatioCase};

/// Laplace, Δp = σ/R (R from the inner phase's particle volumes), for a droplet (heavy inside)
/// and a bubble (light inside) at ρ ratio 10, R/dx = 10 (nx = 40), averaged over t ∈ [1, 2]:
/// within 2 %, the aim for large density ratios (measured +0.09 % and +1.22 %; at R/dx = 12,
/// −0.19 % and +0.57 %, docs/validation.md). Stable to t = 2: every sample finite, no inner
/// particle beyond R + 2h (the interface neither breaks nor mixes), and each phase's largest
/// speed below a tenth of its sound speed (Mach < 0.1, the weakly compressible premise; the
/// light phase's spurious currents are the larger, 0.41 against c = 31.6).
#[test]
fn droplet_and_bubble_at_density_ratio_10_follow_laplace() {
    for bubble in [false, true] {
        let case = RatioCase::new(40, 10.0, bubble);
        let r = run_static(&case, 2.0, 40);
        let ph = case.phases();
        let (heavy, light) = if bubble {
            (ph[0], ph[1])
        } else {
            (ph[1], ph[0])
        };
        eprintln!(
            "{} ratio 10, R/dx = 10: Δp {:.5} against σ/R {:.5} ({:+.2} %), u_max heavy {:.3} light {:.3}, strays {}",
            if bubble { "bubble" } else { "droplet" },
            r.dp,
            case.sigma / r.radius,
            100.0 * r.err,
            r.u_heavy,
            r.u_light,
            r.strays
        );
        assert!(r.finite);
        assert_eq!(r.strays, 0);
        assert!(r.err.abs() < 0.02, "Laplace error {:+.3} %", 100.0 * r.err);
        assert!(r.u_heavy < 0.1 * heavy.c0 && r.u_light < 0.1 * light.c0);
    }
}
