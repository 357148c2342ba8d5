//! Heat conduction between two semi-infinite media, and the error function.
//!
//! Two half-spaces `x < x0` (left) and `x > x0` (right), initially at uniform temperatures
//! `T_L` and `T_R`, brought into perfect thermal contact at `t = 0`. The classical solution
//! (Carslaw & Jaeger, *Conduction of Heat in Solids*, 2nd ed. 1959, §2.15; used for SPH by
//! Cleary & Monaghan 1999, J. Comput. Phys. 148, 227) is
//!
//! * identical media (diffusivity `D`):
//!   `T = (T_L + T_R)/2 + (T_R − T_L)/2 · erf((x − x0)/(2√(D t)))`;
//! * dissimilar media (conductivity `k`, density `ρ`, heat capacity `c`, diffusivity
//!   `α = k/(ρc)`, effusivity `e = √(kρc)`): the contact stays at
//!   `T_c = (e_L T_L + e_R T_R)/(e_L + e_R)` and on side `i`
//!   `T = T_c + (T_i − T_c) · erf(|x − x0|/(2√(α_i t)))`.
//!
//! The second form is the reference's `slub` case (its maxima script writes the same solution
//! with `A = (k_L/k_R)√(α_R/α_L) = e_L/e_R`); the first is its `heatconduction` case,
//! `E = 1.5 + 0.5·erf((x − 0.495)/√(4Dt))`.

use std::f64::consts::FRAC_2_SQRT_PI;

/// Below this |x| [`erf`] sums its power series, above it [`erfc`] evaluates its continued
/// fraction.
const SERIES_LIMIT: f64 = 2.5;

/// The error function `erf(x) = (2/√π) ∫₀ˣ e^(−s²) ds`.
///
/// For |x| ≤ 2.5 the everywhere-positive series (Abramowitz & Stegun 7.1.6)
/// `erf(x) = (2/√π) e^(−x²) Σ_{n≥0} 2ⁿ x^(2n+1) / (1·3·…·(2n+1))` is summed (no cancellation,
/// at most ~45 terms); above, `erf = 1 − erfc` with [`erfc`]'s continued fraction. Accuracy
/// better than 1e−15 absolute (tested to 1e−14 against published values).
pub fn erf(x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    let a = x.abs();
    let v = if a <= SERIES_LIMIT {
        erf_series(a)
    } else {
        1.0 - erfc_continued_fraction(a)
    };
    v.copysign(x)
}

/// The complementary error function `erfc(x) = 1 − erf(x)`, accurate in relative terms for
/// large positive `x`.
///
/// For x > 2.5 the continued fraction (A&S 7.1.14)
/// `erfc(x) = e^(−x²)/√π · 1/(x + (1/2)/(x + 1/(x + (3/2)/(x + 2/(x + …)))))`
/// is evaluated with the modified Lentz method; otherwise `1 − erf(x)` (relative accuracy
/// ~1e−13 at x = 2.5, better below), and `erfc(−x) = 2 − erfc(x)`.
pub fn erfc(x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    if x > SERIES_LIMIT {
        erfc_continued_fraction(x)
    } else if x >= -SERIES_LIMIT {
        1.0 - erf(x)
    } else {
        2.0 - erfc_continued_fraction(-x)
    }
}

/// Positive-term series for 0 <= a <= ~3 (see [`erf`]).
fn erf_series(a: f64) -> f64 {
    let two_a2 = 2.0 * a * a;
    let mut term = a;
    let mut sum = a;
    let mut n = 0.0;
    while term > 1e-17 * sum {
        n += 1.0;
        term *= two_a2 / (2.0 * n + 1.0);
        sum += term;
    }
    FRAC_2_SQRT_PI * (-a * a).exp() * sum
}

/// Continued fraction for erfc(a), a > ~2 (see [`erfc`]); partial numerators k/2, denominators a.
fn erfc_continued_fraction(a: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let mut f = a;
    let mut c = a;
    let mut d = 0.0;
    for k in 1..500 {
        let num = 0.5 * k as f64;
        d = a + num * d;
        if d.abs() < TINY {
            d = TINY;
        }
        d = 1.0 / d;
        c = a + num / c;
        if c.abs() < TINY {
            c = TINY;
        }
        let delta = c * d;
        f *= delta;
        if (delta - 1.0).abs() < 1e-16 {
            break;
        }
    }
    0.5 * FRAC_2_SQRT_PI * (-a * a).exp() / f
}

/// Temperature between two identical half-spaces (Carslaw & Jaeger §2.15):
/// `T(x,t) = (T_L + T_R)/2 + (T_R − T_L)/2 · erf((x − x0)/(2√(D t)))`.
///
/// # Arguments
/// * `x`, `t`: position and time since contact; for `t <= 0` the initial step is returned
///   (`T_L` left of `x0`, `T_R` right of it, the mean at `x0`).
/// * `x0`: initial position of the contact.
/// * `t_left`, `t_right`: initial temperatures (or energies, as in the reference's
///   `heatconduction`, where `E = 1.5 + 0.5 erf((x − 0.495)/√(4Dt))` is this with 1, 2, 0.495).
/// * `diffusivity`: `D` (> 0).
pub fn identical_media_temperature(
    x: f64,
    t: f64,
    x0: f64,
    t_left: f64,
    t_right: f64,
    diffusivity: f64,
) -> f64 {
    let mean = 0.5 * (t_left + t_right);
    let half = 0.5 * (t_right - t_left);
    if t <= 0.0 {
        return mean + half * sign_or_zero(x - x0);
    }
    mean + half * erf((x - x0) / (2.0 * (diffusivity * t).sqrt()))
}

fn sign_or_zero(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// One semi-infinite medium: initial temperature and thermal properties.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Medium {
    /// Initial uniform temperature `T_i`.
    pub temperature: f64,
    /// Thermal conductivity `k` (> 0).
    pub conductivity: f64,
    /// Density `ρ` (> 0).
    pub density: f64,
    /// Specific heat capacity `c` (the reference's `cv`, > 0).
    pub heat_capacity: f64,
}

impl Medium {
    /// Thermal diffusivity `α = k/(ρ c)`.
    pub fn diffusivity(&self) -> f64 {
        self.conductivity / (self.density * self.heat_capacity)
    }
    /// Thermal effusivity `e = √(k ρ c)`.
    pub fn effusivity(&self) -> f64 {
        (self.conductivity * self.density * self.heat_capacity).sqrt()
    }
}

/// Contact temperature of two semi-infinite media (Carslaw & Jaeger §2.15; anchors.md §5):
/// `T_c = (e_L T_L + e_R T_R)/(e_L + e_R)`, with effusivities `e = √(kρc)`. It holds for all
/// `t > 0`.
pub fn contact_temperature(left: &Medium, right: &Medium) -> f64 {
    let (el, er) = (left.effusivity(), right.effusivity());
    (el * left.temperature + er * right.temperature) / (el + er)
}

/// Temperature in two dissimilar semi-infinite media in contact at `x0` since `t = 0`
/// (Carslaw & Jaeger §2.15; Cleary & Monaghan 1999; reference-physics.md `slub`):
/// `T = T_c + (T_i − T_c)·erf(|x − x0|/(2√(α_i t)))` on side `i` (left for `x < x0`), with
/// [`contact_temperature`] `T_c` and `α_i = k_i/(ρ_i c_i)`. For `t <= 0` the initial step is
/// returned (`T_c` at `x0`).
pub fn two_media_temperature(x: f64, t: f64, x0: f64, left: &Medium, right: &Medium) -> f64 {
    let tc = contact_temperature(left, right);
    let side = if x < x0 {
        left
    } else if x > x0 {
        right
    } else {
        return tc;
    };
    if t <= 0.0 {
        return side.temperature;
    }
    let eta = (x - x0).abs() / (2.0 * (side.diffusivity() * t).sqrt());
    tc + (side.temperature - tc) * erf(eta)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Published values (Abramowitz & Stegun table 7.1; the same digits as C99 `erf`/`erfc`).
    const ERF: [(f64, f64); 8] = [
        (0.1, 0.1124629160182849),
        (0.5, 0.5204998778130465),
        (1.0, 0.8427007929497149),
        (1.5, 0.9661051464753108),
        (2.0, 0.9953222650189527),
        (2.5, 0.999593047982555),
        (3.0, 0.9999779095030014),
        (4.0, 0.9999999845827421),
    ];
    const ERFC: [(f64, f64); 6] = [
        (0.5, 0.4795001221869535),
        (2.0, 0.004677734981047265),
        (3.0, 2.2090496998585438e-05),
        (4.0, 1.541725790028002e-08),
        (5.0, 1.5374597944280351e-12),
        (6.0, 2.1519736712498916e-17),
    ];

    #[test]
    fn erf_matches_published_values() {
        for (x, v) in ERF {
            assert!((erf(x) - v).abs() < 1e-14, "erf({x}) = {} vs {v}", erf(x));
            assert!((erf(-x) + v).abs() < 1e-14);
        }
        assert_eq!(erf(0.0), 0.0);
        assert_eq!(erf(30.0), 1.0);
        assert_eq!(erf(-30.0), -1.0);
        assert!(erf(f64::NAN).is_nan());
    }

    #[test]
    fn erfc_matches_published_values_relatively() {
        for (x, v) in ERFC {
            let rel = (erfc(x) - v).abs() / v;
            assert!(rel < 1e-12, "erfc({x}) = {} vs {v}", erfc(x));
            assert!((erfc(-x) - (2.0 - v)).abs() < 1e-14);
        }
    }

    #[test]
    fn erf_is_continuous_at_the_method_switch() {
        let below = erf(SERIES_LIMIT * (1.0 - 1e-15));
        let above = erf(SERIES_LIMIT * (1.0 + 1e-15));
        assert!((below - above).abs() < 1e-15);
        let below = erfc(SERIES_LIMIT * (1.0 - 1e-15));
        let above = erfc(SERIES_LIMIT * (1.0 + 1e-15));
        assert!((below - above).abs() / above < 1e-12);
    }

    #[test]
    fn erf_derivative_is_the_gaussian() {
        // d erf/dx = 2/sqrt(pi) exp(-x^2), central difference, independent of the series.
        for i in 0..40 {
            let x = -3.9 + 0.2 * i as f64;
            let h = 1e-5;
            let d = (erf(x + h) - erf(x - h)) / (2.0 * h);
            let exact = FRAC_2_SQRT_PI * (-x * x).exp();
            assert!((d - exact).abs() < 1e-9, "x = {x}: {d} vs {exact}");
        }
    }

    #[test]
    fn identical_media_solves_the_diffusion_equation() {
        // dT/dt = D d2T/dx2 by finite differences, and the reference's heatconduction values.
        let d = 1e-4;
        let f = |x: f64, t: f64| identical_media_temperature(x, t, 0.495, 1.0, 2.0, d);
        for &x in &[0.45, 0.48, 0.495, 0.51, 0.53] {
            let t = 4.0;
            let (hx, ht) = (1e-4, 1e-3);
            let dt = (f(x, t + ht) - f(x, t - ht)) / (2.0 * ht);
            let dxx = (f(x + hx, t) - 2.0 * f(x, t) + f(x - hx, t)) / (hx * hx);
            assert!((dt - d * dxx).abs() < 1e-5 * dt.abs().max(1e-3), "x = {x}");
        }
        assert_eq!(f(0.495, 4.0), 1.5);
        // one diffusion length 2 sqrt(Dt) = 0.04 to the right: 1.5 + 0.5 erf(1)
        assert!((f(0.535, 4.0) - (1.5 + 0.5 * 0.8427007929497149)).abs() < 1e-12);
        assert_eq!(f(0.3, 0.0), 1.0);
        assert_eq!(f(0.7, 0.0), 2.0);
    }

    fn slub_media() -> (Medium, Medium) {
        // reference-physics.md "slub": air (left) and water (right)
        let air = Medium {
            temperature: 1.0,
            conductivity: 0.0254,
            density: 1.226,
            heat_capacity: 1.0,
        };
        let water = Medium {
            temperature: 2.0,
            conductivity: 5.0,
            density: 1000.0,
            heat_capacity: 4.179,
        };
        (air, water)
    }

    #[test]
    fn dissimilar_media_match_the_reference_maxima_form() {
        // infslab.mac form, written independently: A = (k_l/k_r) sqrt(a_r/a_l),
        // x > xm: T = tl + (tr-tl)/(1+A) (1 + A erf((x-xm)/(2 sqrt(a_r tau)))),
        // x < xm: T = tl + (tr-tl)/(1+A) erfc(|x-xm|/(2 sqrt(a_l tau))).
        let (l, r) = slub_media();
        let (xm, tau) = (0.5, 0.5);
        let al = l.conductivity / (l.density * l.heat_capacity);
        let ar = r.conductivity / (r.density * r.heat_capacity);
        let a = (l.conductivity / r.conductivity) * (ar / al).sqrt();
        assert!((a - 1.2e-3).abs() < 0.1e-3, "A = {a}");
        for i in 0..=100 {
            let x = i as f64 / 100.0;
            let want = if x > xm {
                1.0 + 1.0 / (1.0 + a) * (1.0 + a * erf((x - xm) / (2.0 * (ar * tau).sqrt())))
            } else {
                1.0 + 1.0 / (1.0 + a) * erfc((x - xm).abs() / (2.0 * (al * tau).sqrt()))
            };
            let got = two_media_temperature(x, tau, xm, &l, &r);
            assert!((got - want).abs() < 1e-13, "x = {x}: {got} vs {want}");
        }
    }

    #[test]
    fn dissimilar_media_conserve_flux_at_the_contact() {
        // k_L dT/dx(x0-) = k_R dT/dx(x0+): the condition that fixes T_c (independent check).
        let l = Medium {
            temperature: 3.0,
            conductivity: 2.0,
            density: 1.5,
            heat_capacity: 0.7,
        };
        let r = Medium {
            temperature: -1.0,
            conductivity: 0.3,
            density: 4.0,
            heat_capacity: 2.0,
        };
        let (x0, t, h) = (0.2, 0.8, 1e-6);
        let tc = two_media_temperature(x0, t, x0, &l, &r);
        let gl = (tc - two_media_temperature(x0 - h, t, x0, &l, &r)) / h;
        let gr = (two_media_temperature(x0 + h, t, x0, &l, &r) - tc) / h;
        let (fl, fr) = (l.conductivity * gl, r.conductivity * gr);
        assert!((fl - fr).abs() < 1e-4 * fl.abs(), "{fl} vs {fr}");
        // far field keeps the initial temperatures; identical media reduce to the erf form
        assert!((two_media_temperature(x0 - 50.0, t, x0, &l, &r) - 3.0).abs() < 1e-12);
        assert!((two_media_temperature(x0 + 50.0, t, x0, &l, &r) + 1.0).abs() < 1e-12);
        let same = Medium {
            temperature: 2.0,
            ..l
        };
        let first = Medium {
            temperature: 1.0,
            ..l
        };
        for &x in &[-0.5, 0.0, 0.1, 0.3, 0.9] {
            let a = two_media_temperature(x, t, x0, &first, &same);
            let b = identical_media_temperature(x, t, x0, 1.0, 2.0, l.diffusivity());
            assert!((a - b).abs() < 1e-14);
        }
    }
}
