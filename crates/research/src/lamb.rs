//! The small oscillations of a 2-D droplet (a liquid cylinder) in another liquid: Lamb's
//! inviscid period and the viscous normal mode, the 2-D counterpart of Miller & Scriven
//! (1968) and Prosperetti (1980).
//!
//! Linearised Navier–Stokes in both fluids about a circle of radius R, the velocity
//! `u = ∇φ + ∇×(ψ ẑ)` with the perturbations `∝ e^{st}`, φ = f(r) cos nθ, ψ = g(r) sin nθ:
//! `f = A rⁿ` inside and `B r⁻ⁿ` outside (harmonic), `g = C Iₙ(q₁r)` inside and
//! `D Kₙ(q₂r)` outside, `q = √(s/ν)` (the vorticity diffuses: `sψ = νΔψ`), the pressure
//! `p = −ρ s f cos nθ`. At r = R: the normal and tangential velocities and the shear stress
//! are continuous, and the normal stress jumps by σ times the curvature's perturbation
//! `(n² − 1)η/R²`, with the interface displacement `η = u_r/s`. These four conditions are
//! linear in A, B, C, D; the mode is the root s = −γ + iω of their determinant, found by
//! Newton's method from Lamb's `iω₀`, `ω₀² = n(n² − 1)σ/((ρ₁ + ρ₂)R³)`.

use num_complex::Complex64 as C;

/// Lamb's inviscid angular frequency of mode `n`.
pub fn lamb_omega(n: u32, r: f64, rho_in: f64, rho_out: f64, sigma: f64) -> f64 {
    let n = n as f64;
    (n * (n * n - 1.0) * sigma / ((rho_in + rho_out) * r.powi(3))).sqrt()
}

/// The two fluids and the interface of [`viscous_mode`].
#[derive(Clone, Copy, Debug)]
pub struct TwoFluids {
    /// Droplet radius.
    pub r: f64,
    /// Density and dynamic viscosity inside.
    pub rho_in: f64,
    pub mu_in: f64,
    /// Density and dynamic viscosity outside.
    pub rho_out: f64,
    pub mu_out: f64,
    /// Surface tension.
    pub sigma: f64,
}

/// The complex growth rate s = −γ + iω of mode `n` (γ the damping rate, ω the angular
/// frequency), or `None` when Newton's method does not converge (an overdamped mode).
pub fn viscous_mode(n: u32, f: &TwoFluids) -> Option<C> {
    let w0 = lamb_omega(n, f.r, f.rho_in, f.rho_out, f.sigma);
    let mut s = C::new(-1e-3 * w0, w0);
    for _ in 0..100 {
        let d = det(n, f, s);
        let h = 1e-7 * s.norm();
        let dd = (det(n, f, s + h) - det(n, f, s - h)) / (2.0 * h);
        let step = d / dd;
        s -= step;
        if !s.is_finite() || s.im <= 0.0 {
            return None;
        }
        if step.norm() < 1e-13 * s.norm() {
            return Some(s);
        }
    }
    None
}

/// The determinant of the interface conditions at s, scaled by the inviscid one's size.
fn det(n: u32, f: &TwoFluids, s: C) -> C {
    let nf = n as f64;
    let r = f.r;
    let q1 = (s * f.rho_in / f.mu_in).sqrt();
    let q2 = (s * f.rho_out / f.mu_out).sqrt();
    // Each column: (f, f', f'', g, g', g'') at R for one of A, B, C, D.
    let pot_in = [
        r.powf(nf),
        nf * r.powf(nf - 1.0),
        nf * (nf - 1.0) * r.powf(nf - 2.0),
    ]
    .map(|x| C::new(x, 0.0));
    let pot_out = [
        r.powf(-nf),
        -nf * r.powf(-nf - 1.0),
        nf * (nf + 1.0) * r.powf(-nf - 2.0),
    ]
    .map(|x| C::new(x, 0.0));
    let z1 = q1 * r;
    let z2 = q2 * r;
    // scaled by e^{−z₁} and e^{z₂}, analytic non-zero factors of the determinant, which
    // keep its roots and keep it finite at large |z|
    let (i0, i1) = (bessel_i(n, z1), bessel_i_prime(n, z1));
    let (k0, k1) = (bessel_k(n, z2), bessel_k_prime(n, z2));
    // modified Bessel equation: y'' = (1 + n²/z²) y − y'/z
    let i2 = i0 * (1.0 + nf * nf / (z1 * z1)) - i1 / z1;
    let k2 = k0 * (1.0 + nf * nf / (z2 * z2)) - k1 / z2;
    let zero = C::new(0.0, 0.0);
    // per column: (f, f', f''), (g, g', g''), ρ and μ of its side, its sign in the jumps
    type Column = ([C; 3], [C; 3], f64, f64, f64);
    let cols: [Column; 4] = [
        (pot_in, [zero; 3], f.rho_in, f.mu_in, 1.0),
        (pot_out, [zero; 3], f.rho_out, f.mu_out, -1.0),
        (
            [zero; 3],
            [i0, q1 * i1, q1 * q1 * i2],
            f.rho_in,
            f.mu_in,
            1.0,
        ),
        (
            [zero; 3],
            [k0, q2 * k1, q2 * q2 * k2],
            f.rho_out,
            f.mu_out,
            -1.0,
        ),
    ];
    let mut m = [[zero; 4]; 4];
    for (c, &(pf, pg, rho, mu, sign)) in cols.iter().enumerate() {
        let (fv, f1, f2) = (pf[0], pf[1], pf[2]);
        let (g, g1, g2) = (pg[0], pg[1], pg[2]);
        // u_r = U cos nθ, u_θ = V sin nθ
        let u = f1 + g * nf / r;
        let u1 = f2 + g1 * nf / r - g * nf / (r * r);
        let v = -fv * nf / r - g1;
        let v1 = -f1 * nf / r + fv * nf / (r * r) - g2;
        let shear = (v1 - v / r - u * nf / r) * mu;
        let normal = fv * s * rho + u1 * 2.0 * mu;
        m[0][c] = u * sign;
        m[1][c] = v * sign;
        m[2][c] = shear * sign;
        m[3][c] = normal * sign;
        if sign > 0.0 {
            // the curvature's pressure, σ(n² − 1)η/R² with η = u_r(R)/s, on the inside
            m[3][c] += u * f.sigma * (nf * nf - 1.0) / (r * r) / s;
        }
    }
    det4(m)
}

fn det4(mut a: [[C; 4]; 4]) -> C {
    let mut d = C::new(1.0, 0.0);
    for k in 0..4 {
        let p = (k..4)
            .max_by(|&i, &j| a[i][k].norm().total_cmp(&a[j][k].norm()))
            .unwrap();
        if p != k {
            a.swap(k, p);
            d = -d;
        }
        let piv = a[k][k];
        d *= piv;
        if piv.norm() == 0.0 {
            return d;
        }
        let pivot_row = a[k];
        for row in a.iter_mut().skip(k + 1) {
            let f = row[k] / piv;
            for (x, &y) in row.iter_mut().zip(&pivot_row).skip(k) {
                *x -= f * y;
            }
        }
    }
    d
}

/// `e^{−z} Iₙ(z)`, `Iₙ(z) = (1/π) ∫₀^π e^{z cos θ} cos nθ dθ` (integer n), by the
/// trapezoidal rule, which converges geometrically for this periodic integrand.
pub fn bessel_i(n: u32, z: C) -> C {
    let m = 64 + 4 * z.norm().ceil() as usize;
    let h = std::f64::consts::PI / m as f64;
    let mut sum = C::new(0.0, 0.0);
    for k in 0..=m {
        let t = k as f64 * h;
        let w = if k == 0 || k == m { 0.5 } else { 1.0 };
        sum += (z * (t.cos() - 1.0)).exp() * (n as f64 * t).cos() * w;
    }
    sum * h / std::f64::consts::PI
}

/// `e^{z} Kₙ(z)`, `Kₙ(z) = ∫₀^∞ e^{−z cosh t} cosh nt dt` (Re z > 0), by the trapezoidal
/// rule, which converges geometrically for this analytic, fast-decaying integrand.
pub fn bessel_k(n: u32, z: C) -> C {
    assert!(z.re > 0.0, "K_n needs Re z > 0");
    let h = 0.01;
    let mut sum = C::new(0.5, 0.0);
    let mut k = 1;
    loop {
        let t = k as f64 * h;
        let term = (-z * (t.cosh() - 1.0)).exp() * (n as f64 * t).cosh();
        sum += term;
        if z.re * (t.cosh() - 1.0) > 745.0 || (term.norm() < 1e-18 * sum.norm() && k > 100) {
            break;
        }
        k += 1;
    }
    sum * h
}

/// `e^{−z} Iₙ'(z)`, from `Iₙ' = Iₙ₋₁ − (n/z) Iₙ` (n ≥ 1; `I₀' = I₁`).
fn bessel_i_prime(n: u32, z: C) -> C {
    if n == 0 {
        return bessel_i(1, z);
    }
    bessel_i(n - 1, z) - bessel_i(n, z) * (n as f64) / z
}

/// `e^{z} Kₙ'(z)`, from `Kₙ' = −Kₙ₋₁ − (n/z) Kₙ` (n ≥ 1; `K₀' = −K₁`).
fn bessel_k_prime(n: u32, z: C) -> C {
    if n == 0 {
        return -bessel_k(1, z);
    }
    -bessel_k(n - 1, z) - bessel_k(n, z) * (n as f64) / z
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bessel_values_match_tables() {
        // Abramowitz & Stegun, Table 9.8 / 9.9 (real arguments)
        let e = std::f64::consts::E;
        let i2 = bessel_i(2, C::new(1.0, 0.0)) * e;
        assert!((i2.re - 0.135_747_669_8).abs() < 1e-9, "{i2}");
        let k2 = bessel_k(2, C::new(1.0, 0.0)) / e;
        assert!((k2.re - 1.624_838_899).abs() < 1e-8, "{k2}");
        let k1 = bessel_k(1, C::new(2.0, 0.0)) / (e * e);
        assert!((k1.re - 0.139_865_882).abs() < 1e-8, "{k1}");
        // I_n(ix) = iⁿ J_n(x): J_2(1) = 0.114903485
        let j = bessel_i(2, C::new(0.0, 1.0)) * C::new(0.0, 1.0).exp();
        assert!((j.re + 0.114_903_485).abs() < 1e-8, "{j}");
    }

    #[test]
    fn tends_to_lamb_at_low_viscosity() {
        let f = TwoFluids {
            r: 0.2,
            rho_in: 1.0,
            mu_in: 1e-6,
            rho_out: 1.0,
            mu_out: 1e-6,
            sigma: 1.0,
        };
        let w0 = lamb_omega(2, 0.2, 1.0, 1.0, 1.0);
        let s = viscous_mode(2, &f).unwrap();
        let s4 = viscous_mode(
            2,
            &TwoFluids {
                mu_in: 1e-8,
                mu_out: 1e-8,
                ..f
            },
        )
        .unwrap();
        // the boundary-layer correction falls as √ν: 10× closer at 100× less viscosity
        let (e, e4) = (1.0 - s.im / w0, 1.0 - s4.im / w0);
        assert!(e > 0.0 && e < 3e-3, "{s} against {w0}");
        assert!((e / e4 - 10.0).abs() < 1.0, "{e} {e4}");
        assert!(
            s.re < 0.0 && (s.re / s.im + e).abs() < 0.2 * e,
            "γ ≈ ω₀ − ω at leading order: {s}"
        );
    }

    #[test]
    fn free_drop_decays_at_the_rate_of_the_irrotational_theory() {
        // a drop in a nearly empty outside: at small ν the damping is 2n(n − 1)ν/R²
        // (Lamb's dissipation method for a 2-D drop), as for a 3-D drop's (n−1)(2n+1)ν/R²
        let (r, nu) = (1.0, 1e-4);
        let f = TwoFluids {
            r,
            rho_in: 1.0,
            mu_in: nu,
            rho_out: 1e-9,
            mu_out: 1e-9 * nu,
            sigma: 1.0,
        };
        let s = viscous_mode(2, &f).unwrap();
        let gamma = 2.0 * 2.0 * 1.0 * nu / (r * r);
        assert!(
            (-s.re / gamma - 1.0).abs() < 0.05,
            "{} against {gamma}",
            -s.re
        );
    }
}
