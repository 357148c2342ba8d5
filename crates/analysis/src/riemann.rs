//! Exact Riemann solver for the one-dimensional Euler equations of an ideal gas
//! (`p = (γ − 1) ρ e`), after Toro, *Riemann Solvers and Numerical Methods for Fluid
//! Dynamics*, 3rd ed. (2009), chapter 4.
//!
//! The star-region pressure `p*` is the root of the pressure function (Toro eq. (4.5))
//! `f(p) = f_L(p) + f_R(p) + (u_R − u_L)`, with, for `K = L, R`,
//!
//! * shock (`p > p_K`, eq. (4.6)): `f_K = (p − p_K) √(A_K/(p + B_K))`,
//!   `A_K = 2/((γ+1)ρ_K)`, `B_K = (γ−1)p_K/(γ+1)`;
//! * rarefaction (`p <= p_K`, eq. (4.7)): `f_K = 2c_K/(γ−1) · ((p/p_K)^((γ−1)/(2γ)) − 1)`,
//!
//! found by Newton iteration from the two-rarefaction guess (eq. (4.46)). Then
//! `u* = (u_L + u_R)/2 + (f_R(p*) − f_L(p*))/2` (eq. (4.9)), the star densities follow from the
//! shock adiabat (eqs. (4.50), (4.57)) or the isentrope (eqs. (4.53), (4.60)), and the
//! self-similar solution is sampled at `ξ = (x − x0)/t` (Toro §4.5, eqs. (4.51)–(4.64)).

use crate::{finite, positive, AnalysisError, Result};

/// Primitive state of the gas: density, velocity, pressure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Density `ρ` (> 0 for initial data).
    pub rho: f64,
    /// Velocity `u`.
    pub u: f64,
    /// Pressure `p` (> 0 for initial data).
    pub p: f64,
}

impl State {
    /// Builds a state from density, velocity and pressure.
    pub fn new(rho: f64, u: f64, p: f64) -> Self {
        State { rho, u, p }
    }
    /// Sound speed `c = √(γ p/ρ)`.
    pub fn sound_speed(&self, gamma: f64) -> f64 {
        (gamma * self.p / self.rho).sqrt()
    }
    /// Specific internal energy `e = p/((γ − 1) ρ)` (per unit mass; the LAMMPS `meso` energy
    /// per particle is `m e`).
    pub fn specific_internal_energy(&self, gamma: f64) -> f64 {
        self.p / ((gamma - 1.0) * self.rho)
    }
}

/// One of the two non-linear waves of the solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Wave {
    /// A shock moving with `speed`.
    Shock {
        /// Shock speed (Toro eqs. (4.52), (4.59)).
        speed: f64,
    },
    /// A rarefaction fan between the characteristic speeds `head` and `tail`
    /// (head = the edge in contact with the undisturbed state).
    Rarefaction {
        /// Speed of the head (`u_L − c_L` on the left, `u_R + c_R` on the right).
        head: f64,
        /// Speed of the tail (`u* − c*_L` on the left, `u* + c*_R` on the right).
        tail: f64,
    },
}

/// The solution of one Riemann problem: star-region values and wave structure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RiemannSolution {
    /// Ratio of specific heats `γ`.
    pub gamma: f64,
    /// Left initial state (`x < x0`).
    pub left: State,
    /// Right initial state (`x > x0`).
    pub right: State,
    /// Star-region pressure `p*`.
    pub p_star: f64,
    /// Star-region velocity `u*` (= contact speed).
    pub u_star: f64,
    /// Density between the left wave and the contact.
    pub rho_star_left: f64,
    /// Density between the contact and the right wave.
    pub rho_star_right: f64,
    /// The left wave.
    pub left_wave: Wave,
    /// The right wave.
    pub right_wave: Wave,
}

/// Pressure function `f_K(p)` and its derivative for one side (Toro eqs. (4.6), (4.7), (4.37)).
fn pressure_function(p: f64, s: &State, c: f64, gamma: f64) -> (f64, f64) {
    if p > s.p {
        let a = 2.0 / ((gamma + 1.0) * s.rho);
        let b = (gamma - 1.0) / (gamma + 1.0) * s.p;
        let q = (a / (p + b)).sqrt();
        ((p - s.p) * q, q * (1.0 - 0.5 * (p - s.p) / (b + p)))
    } else {
        let z = (gamma - 1.0) / (2.0 * gamma);
        let ratio = p / s.p;
        let f = 2.0 * c / (gamma - 1.0) * (ratio.powf(z) - 1.0);
        let df = 1.0 / (s.rho * c) * ratio.powf(-(gamma + 1.0) / (2.0 * gamma));
        (f, df)
    }
}

/// Solves the Riemann problem with initial states `left` (x < x0) and `right` (x > x0).
///
/// # Errors
/// [`AnalysisError::BadParameter`] for γ <= 1, non-positive density or pressure, non-finite
/// values; [`AnalysisError::VacuumGenerated`] when the data create vacuum (Toro eq. (4.40));
/// [`AnalysisError::NoConvergence`] if Newton's iteration fails (not seen in practice).
pub fn solve(left: State, right: State, gamma: f64) -> Result<RiemannSolution> {
    if !(gamma.is_finite() && gamma > 1.0) {
        return Err(AnalysisError::BadParameter {
            name: "gamma",
            value: gamma,
            reason: "must be finite and > 1",
        });
    }
    positive("left.rho", left.rho)?;
    positive("left.p", left.p)?;
    positive("right.rho", right.rho)?;
    positive("right.p", right.p)?;
    finite("left.u", left.u)?;
    finite("right.u", right.u)?;
    let (cl, cr) = (left.sound_speed(gamma), right.sound_speed(gamma));
    let du = right.u - left.u;
    let critical = 2.0 * (cl + cr) / (gamma - 1.0);
    if critical <= du {
        return Err(AnalysisError::VacuumGenerated { critical, du });
    }
    // two-rarefaction guess (Toro eq. (4.46)): exact when both waves are rarefactions
    let z = (gamma - 1.0) / (2.0 * gamma);
    let mut p = ((cl + cr - 0.5 * (gamma - 1.0) * du)
        / (cl / left.p.powf(z) + cr / right.p.powf(z)))
    .powf(1.0 / z);
    const MAX_ITER: usize = 100;
    let mut converged = false;
    for _ in 0..MAX_ITER {
        let (fl, dfl) = pressure_function(p, &left, cl, gamma);
        let (fr, dfr) = pressure_function(p, &right, cr, gamma);
        let mut next = p - (fl + fr + du) / (dfl + dfr);
        if next <= 0.0 {
            next = 0.1 * p; // stay positive; Newton then approaches from below
        }
        let change = 2.0 * (next - p).abs() / (next + p);
        p = next;
        if change < 1e-15 {
            converged = true;
            break;
        }
    }
    if !converged {
        return Err(AnalysisError::NoConvergence {
            what: "Newton iteration for p*",
            iterations: MAX_ITER,
        });
    }
    let (fl, _) = pressure_function(p, &left, cl, gamma);
    let (fr, _) = pressure_function(p, &right, cr, gamma);
    let u = 0.5 * (left.u + right.u) + 0.5 * (fr - fl);
    let g1 = (gamma - 1.0) / (gamma + 1.0);
    let shock_factor = |ratio: f64| ((gamma + 1.0) / (2.0 * gamma) * ratio + z).sqrt();
    let (rho_star_left, left_wave) = if p > left.p {
        let ratio = p / left.p;
        (
            left.rho * (ratio + g1) / (g1 * ratio + 1.0), // eq. (4.50)
            Wave::Shock {
                speed: left.u - cl * shock_factor(ratio), // eq. (4.52)
            },
        )
    } else {
        let ratio = p / left.p;
        let c_star = cl * ratio.powf(z); // eq. (4.54)
        (
            left.rho * ratio.powf(1.0 / gamma), // eq. (4.53)
            Wave::Rarefaction {
                head: left.u - cl,
                tail: u - c_star,
            },
        )
    };
    let (rho_star_right, right_wave) = if p > right.p {
        let ratio = p / right.p;
        (
            right.rho * (ratio + g1) / (g1 * ratio + 1.0), // eq. (4.57)
            Wave::Shock {
                speed: right.u + cr * shock_factor(ratio), // eq. (4.59)
            },
        )
    } else {
        let ratio = p / right.p;
        let c_star = cr * ratio.powf(z); // eq. (4.61)
        (
            right.rho * ratio.powf(1.0 / gamma), // eq. (4.60)
            Wave::Rarefaction {
                head: right.u + cr,
                tail: u + c_star,
            },
        )
    };
    Ok(RiemannSolution {
        gamma,
        left,
        right,
        p_star: p,
        u_star: u,
        rho_star_left,
        rho_star_right,
        left_wave,
        right_wave,
    })
}

impl RiemannSolution {
    /// The self-similar solution at `ξ = (x − x0)/t` (Toro §4.5). A point exactly on the
    /// contact is given the left star state.
    pub fn sample(&self, xi: f64) -> State {
        let g = self.gamma;
        let star_left = State::new(self.rho_star_left, self.u_star, self.p_star);
        let star_right = State::new(self.rho_star_right, self.u_star, self.p_star);
        if xi <= self.u_star {
            let s = self.left;
            match self.left_wave {
                Wave::Shock { speed } => {
                    if xi < speed {
                        s
                    } else {
                        star_left
                    }
                }
                Wave::Rarefaction { head, tail } => {
                    if xi < head {
                        s
                    } else if xi > tail {
                        star_left
                    } else {
                        // inside the left fan, eq. (4.56)
                        let c = s.sound_speed(g);
                        let base = 2.0 / (g + 1.0) + (g - 1.0) / ((g + 1.0) * c) * (s.u - xi);
                        State::new(
                            s.rho * base.powf(2.0 / (g - 1.0)),
                            2.0 / (g + 1.0) * (c + 0.5 * (g - 1.0) * s.u + xi),
                            s.p * base.powf(2.0 * g / (g - 1.0)),
                        )
                    }
                }
            }
        } else {
            let s = self.right;
            match self.right_wave {
                Wave::Shock { speed } => {
                    if xi > speed {
                        s
                    } else {
                        star_right
                    }
                }
                Wave::Rarefaction { head, tail } => {
                    if xi > head {
                        s
                    } else if xi < tail {
                        star_right
                    } else {
                        // inside the right fan, eq. (4.63)
                        let c = s.sound_speed(g);
                        let base = 2.0 / (g + 1.0) - (g - 1.0) / ((g + 1.0) * c) * (s.u - xi);
                        State::new(
                            s.rho * base.powf(2.0 / (g - 1.0)),
                            2.0 / (g + 1.0) * (-c + 0.5 * (g - 1.0) * s.u + xi),
                            s.p * base.powf(2.0 * g / (g - 1.0)),
                        )
                    }
                }
            }
        }
    }

    /// The state at position `x` and time `t` for a discontinuity initially at `x0`; for
    /// `t <= 0` the initial data (left state at `x <= x0`).
    pub fn at(&self, x: f64, x0: f64, t: f64) -> State {
        if t <= 0.0 {
            return if x <= x0 { self.left } else { self.right };
        }
        self.sample((x - x0) / t)
    }

    /// [`RiemannSolution::at`] for every position in `x`.
    pub fn profile(&self, x: &[f64], x0: f64, t: f64) -> Vec<State> {
        x.iter().map(|&xi| self.at(xi, x0, t)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn sod_matches_published_values() {
        // Toro Table 4.3 test 1 / anchors.md §5: values to 5 decimals.
        let s = solve(State::new(1.0, 0.0, 1.0), State::new(0.125, 0.0, 0.1), 1.4).unwrap();
        assert!(close(s.p_star, 0.30313, 5e-6), "{}", s.p_star);
        assert!(close(s.u_star, 0.92745, 5e-6), "{}", s.u_star);
        assert!(close(s.rho_star_left, 0.42632, 5e-6));
        assert!(close(s.rho_star_right, 0.26557, 5e-6));
        let Wave::Shock { speed } = s.right_wave else {
            panic!("right wave must be a shock")
        };
        assert!(close(speed, 1.75216, 5e-6), "{speed}");
        // shock at x = 0.8504 at t = 0.2 from x0 = 0.5 (anchors.md)
        assert!(close(0.5 + speed * 0.2, 0.8504, 5e-5));
        assert!(matches!(s.left_wave, Wave::Rarefaction { .. }));
        // SWIFT's gamma = 5/3 variant (anchors.md, computed there with an exact solver)
        let s = solve(
            State::new(1.0, 0.0, 1.0),
            State::new(0.125, 0.0, 0.1),
            5.0 / 3.0,
        )
        .unwrap();
        assert!(close(s.p_star, 0.29395, 5e-6) && close(s.u_star, 0.84119, 5e-6));
        let Wave::Shock { speed } = s.right_wave else {
            panic!()
        };
        assert!(close(0.5 + 0.2 * speed, 0.8689, 5e-5));
    }

    #[test]
    fn toro_table_4_3_tests_2_to_5() {
        // (left, right, p*, u*, rho*L, rho*R), Toro 3rd ed. Table 4.3, gamma = 1.4
        let cases = [
            (
                (1.0, -2.0, 0.4),
                (1.0, 2.0, 0.4),
                0.00189,
                0.0,
                0.02185,
                0.02185,
            ),
            (
                (1.0, 0.0, 1000.0),
                (1.0, 0.0, 0.01),
                460.894,
                19.5975,
                0.57506,
                5.99924,
            ),
            (
                (1.0, 0.0, 0.01),
                (1.0, 0.0, 100.0),
                46.0950,
                -6.19633,
                5.99242,
                0.57511,
            ),
            (
                (5.99924, 19.5975, 460.894),
                (5.99242, -6.19633, 46.0950),
                1691.64,
                8.68975,
                14.2823,
                31.0426,
            ),
        ];
        for (l, r, p, u, rl, rr) in cases {
            let s = solve(State::new(l.0, l.1, l.2), State::new(r.0, r.1, r.2), 1.4).unwrap();
            // published to 6 significant figures (5 decimals for test 2)
            let rel = |a: f64, b: f64| (a - b).abs() <= 6e-6 * b.abs().max(1.0);
            assert!(rel(s.p_star, p), "p* {} vs {p}", s.p_star);
            assert!(rel(s.u_star, u), "u* {} vs {u}", s.u_star);
            assert!(
                rel(s.rho_star_left, rl),
                "rho*L {} vs {rl}",
                s.rho_star_left
            );
            assert!(
                rel(s.rho_star_right, rr),
                "rho*R {} vs {rr}",
                s.rho_star_right
            );
        }
    }

    #[test]
    fn reference_shock_tube_at_t20() {
        // reference-physics.md shock_tube: exact_solution.dat plateau values at t = 20, x0 = 0
        let s = solve(State::new(1.0, 0.0, 1.0), State::new(0.25, 0.0, 0.25), 1.4).unwrap();
        assert!(close(s.rho_star_left, 0.5939, 5e-5), "{}", s.rho_star_left);
        assert!(
            close(s.rho_star_right, 0.3964, 5e-5),
            "{}",
            s.rho_star_right
        );
        assert!(close(s.u_star, 0.5856, 5e-5), "{}", s.u_star);
        assert!(close(s.p_star, 0.4821, 5e-5), "{}", s.p_star);
        let t = 20.0;
        assert!(close(s.u_star * t, 11.7, 0.05));
        let Wave::Shock { speed } = s.right_wave else {
            panic!()
        };
        assert!(close(speed * t, 31.7, 0.05), "{}", speed * t);
        let Wave::Rarefaction { head, .. } = s.left_wave else {
            panic!()
        };
        assert!(close(head * t, -23.7, 0.05));
        // sampled profile on the reference grid x = -50..50 step 0.2
        let x: Vec<f64> = (0..501).map(|i| -50.0 + 0.2 * i as f64).collect();
        let prof = s.profile(&x, 0.0, t);
        assert_eq!(prof[0], s.left);
        assert!(close(prof[250 + 25].rho, 0.5939, 5e-5)); // x = 5, left star
        assert!(close(prof[250 + 100].rho, 0.3964, 5e-5)); // x = 20, right star
        assert_eq!(prof[500], s.right);
    }

    /// Independent physics: Rankine–Hugoniot across shocks, constant entropy and Riemann
    /// invariant through fans, continuity of p and u at the contact.
    fn check_jump_conditions(s: &RiemannSolution) {
        let g = s.gamma;
        let e_tot = |w: &State| 0.5 * w.rho * w.u * w.u + w.p / (g - 1.0);
        let flux = |w: &State, v: f64| {
            let m = w.rho * (w.u - v);
            [
                m,
                m * (w.u - v) + w.p,
                (e_tot(w) + w.p) * w.u - v * e_tot(w),
            ]
        };
        let sides = [
            (s.left, s.left_wave, s.rho_star_left, -1.0),
            (s.right, s.right_wave, s.rho_star_right, 1.0),
        ];
        for (k, wave, rho_star, sign) in sides {
            let star = State::new(rho_star, s.u_star, s.p_star);
            match wave {
                Wave::Shock { speed } => {
                    // in the shock frame the three fluxes F - S U are equal on both sides
                    let (a, b) = (flux(&k, speed), flux(&star, speed));
                    let scale = k.p.max(s.p_star) + k.rho * (k.u - speed).powi(2);
                    for i in 0..3 {
                        let sc = if i == 2 {
                            scale * (k.u.abs() + speed.abs() + 1.0)
                        } else {
                            scale
                        };
                        assert!((a[i] - b[i]).abs() < 1e-10 * sc, "flux {i}: {a:?} vs {b:?}");
                    }
                }
                Wave::Rarefaction { head, tail } => {
                    let entropy = k.p / k.rho.powf(g);
                    let inv = k.u - sign * 2.0 * k.sound_speed(g) / (g - 1.0);
                    for j in 0..=10 {
                        let xi = head + (tail - head) * j as f64 / 10.0;
                        let w = s.sample(xi);
                        assert!((w.p / w.rho.powf(g) - entropy).abs() < 1e-10 * entropy);
                        let iw = w.u - sign * 2.0 * w.sound_speed(g) / (g - 1.0);
                        assert!((iw - inv).abs() < 1e-10 * (1.0 + inv.abs()));
                        // a fan is a characteristic: xi = u -+ c inside it
                        assert!(
                            (w.u + sign * w.sound_speed(g) - xi).abs() < 1e-9 * (1.0 + xi.abs())
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn jump_conditions_hold_for_all_wave_patterns() {
        let cases = [
            ((1.0, 0.0, 1.0), (0.125, 0.0, 0.1)),   // rarefaction + shock
            ((1.0, 0.0, 1.0), (0.25, 0.0, 0.25)),   // reference shock tube
            ((1.0, -2.0, 0.4), (1.0, 2.0, 0.4)),    // two rarefactions
            ((1.0, 3.0, 1.0), (1.0, -3.0, 1.0)),    // two shocks
            ((0.3, 0.5, 0.02), (2.0, -1.0, 40.0)),  // shock + rarefaction
            ((1.0, 0.0, 1000.0), (1.0, 0.0, 0.01)), // strong shock
        ];
        for gamma in [1.4, 5.0 / 3.0, 1.1] {
            for (l, r) in cases {
                let s = solve(State::new(l.0, l.1, l.2), State::new(r.0, r.1, r.2), gamma).unwrap();
                check_jump_conditions(&s);
                // the pressure function vanishes at p*
                let (fl, _) =
                    pressure_function(s.p_star, &s.left, s.left.sound_speed(gamma), gamma);
                let (fr, _) =
                    pressure_function(s.p_star, &s.right, s.right.sound_speed(gamma), gamma);
                let res = fl + fr + s.right.u - s.left.u;
                assert!(res.abs() < 1e-12 * (1.0 + s.left.u.abs() + s.right.u.abs()));
            }
        }
    }

    #[test]
    fn mirror_problem_gives_mirrored_solution() {
        let a = solve(State::new(1.0, 0.2, 1.0), State::new(0.125, -0.1, 0.1), 1.4).unwrap();
        let b = solve(State::new(0.125, 0.1, 0.1), State::new(1.0, -0.2, 1.0), 1.4).unwrap();
        for i in -20..=20 {
            let xi = 0.1 * i as f64 + 0.013;
            let (wa, wb) = (a.sample(xi), b.sample(-xi));
            assert!((wa.rho - wb.rho).abs() < 1e-12);
            assert!((wa.u + wb.u).abs() < 1e-12);
            assert!((wa.p - wb.p).abs() < 1e-12);
        }
    }

    #[test]
    fn errors_instead_of_panics() {
        let l = State::new(1.0, -10.0, 0.1);
        let r = State::new(1.0, 10.0, 0.1);
        assert!(matches!(
            solve(l, r, 1.4),
            Err(AnalysisError::VacuumGenerated { .. })
        ));
        let ok = State::new(1.0, 0.0, 1.0);
        assert!(matches!(
            solve(State::new(-1.0, 0.0, 1.0), ok, 1.4),
            Err(AnalysisError::BadParameter {
                name: "left.rho",
                ..
            })
        ));
        assert!(solve(ok, ok, 1.0).is_err());
        assert!(solve(ok, State::new(1.0, f64::NAN, 1.0), 1.4).is_err());
        // at t = 0 the initial data; uniform data stay uniform
        let s = solve(ok, ok, 1.4).unwrap();
        assert_eq!(s.at(-1.0, 0.0, 0.0), ok);
        assert!((s.sample(0.3).p - 1.0).abs() < 1e-14);
    }
}
