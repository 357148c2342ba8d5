//! `sph/taitwater/multiphase` (reference-physics.md §3.3): the Hu & Adams (2006) momentum
//! equation with the density-weighted inter-particle pressure of Adami, Hu & Adams (2012)
//! and the Tait equation of state with a background pressure (quintic kernel):
//!
//! `p = B[(ρ/ρ₀)^γ − p_b]`, `B = c₀²ρ₀/γ` (p_b is dimensionless, inside the bracket),
//! `p̃_ij = (ρ_j p_i + ρ_i p_j)/(ρ_i + ρ_j)`,
//! `f_i = Σ_j (V_i² + V_j²) [−p̃_ij F_ij r_ij + η_ij F_ij ṽ_ij]`, `F = (∂W/∂r)/r`, `V = m/ρ`.
//!
//! No dρ/dt and no de/dt: density comes from `sph/rhosum/multiphase`. ρ₀, c₀, γ and p_b
//! belong to type I of the `pair_coeff` line, η and h to the pair.

use super::{non_negative, numbers, positive, Arg, ArgError, Coeff, Needs, Style, StyleKind, ForceTerm, PairState, PairTerm, ParticleState, TaitType};
use crate::kernel::Kernel;
use glam::DVec3;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::TaitWaterMultiphase,
    name: "sph/taitwater/multiphase",
    script: None,
    coeffs: &["rho0", "c0", "eta", "gamma", "h", "pb"],
    every: false,
    kernel: Some(Kernel::Quintic),
    needs: Needs {
        density: true,
        colour: false,
        energy: false,
    },
    doc: "Tait equation of state with background pressure, Adami inter-particle pressure, Hu–Adams viscosity (quintic)",
    parse,
    force: Some(ForceTerm {
        state: particle_state,
        pair,
    }),
    eos: Some(eos),
};

fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    positive(&STYLE, 0, v[0])?;
    non_negative(&STYLE, 1, v[1])?;
    non_negative(&STYLE, 2, v[2])?;
    positive(&STYLE, 3, v[3])?;
    positive(&STYLE, 4, v[4])?;
    // p_b may be any finite number
    if !v[5].is_finite() {
        return Err(ArgError {
            arg: 5,
            message: format!("pair_coeff {}: pb = {} must be finite", STYLE.name, v[5]),
            invalid: Some(("pb", v[5], "must be finite")),
        });
    }
    Ok(Coeff::TaitWaterMultiphase {
        rho0: v[0],
        c0: v[1],
        eta: v[2],
        gamma: v[3],
        h: v[4],
        pb: v[5],
    })
}

/// `p = B[(ρ/ρ₀)^γ − p_b]`, `B = c₀²ρ₀/γ`.
#[inline]
pub fn pressure(rho: f64, rho0: f64, c0: f64, gamma: f64, pb: f64) -> f64 {
    let b = c0 * c0 * rho0 / gamma;
    let ratio = rho / rho0;
    let pow = if gamma == 1.0 {
        ratio
    } else if gamma.fract() == 0.0 && gamma.abs() < 64.0 {
        ratio.powi(gamma as i32)
    } else {
        ratio.powf(gamma)
    };
    b * (pow - pb)
}

/// The density-weighted inter-particle pressure `p̃_ij = (ρ_j p_i + ρ_i p_j)/(ρ_i + ρ_j)`.
#[inline(always)]
pub fn pair_pressure(rho_i: f64, rho_j: f64, p_i: f64, p_j: f64) -> f64 {
    (rho_j * p_i + rho_i * p_j) / (rho_i + rho_j)
}

/// Force on i from j: `(V_i² + V_j²) F [η ṽ_ij − p̃_ij r_ij]`.
#[inline(always)]
pub fn pair_force(
    vol2_sum: f64,
    p_tilde: f64,
    eta: f64,
    f: f64,
    r_ij: DVec3,
    v_ij: DVec3,
) -> DVec3 {
    (vol2_sum * f) * (eta * v_ij - p_tilde * r_ij)
}

fn particle_state(c: Option<&Coeff>, p: &ParticleState) -> [f64; 2] {
    match c.and_then(eos) {
        Some(t) => [pressure(p.rho, t.rho0, t.c0, t.gamma, t.pb), 0.0],
        None => [0.0, 0.0],
    }
}

fn eos(c: &Coeff) -> Option<TaitType> {
    match *c {
        Coeff::TaitWaterMultiphase {
            rho0, c0, gamma, pb, ..
        } => Some(TaitType {
            rho0,
            c0,
            gamma,
            pb,
        }),
        _ => None,
    }
}

/// `(V_i² + V_j²) F (η ṽ_ij − p̃ r_ij)`; a mirroring rigid wall pushes with the fluid
/// particle's own pressure instead of p̃.
fn pair(c: &Coeff, q: &PairState) -> PairTerm {
    let Coeff::TaitWaterMultiphase { eta, .. } = *c else {
        return PairTerm::ZERO;
    };
    let [p_i, p_j] = [q.state[0][0], q.state[1][0]];
    let p_tilde = match q.mirror {
        1 => p_i,
        2 => p_j,
        _ => pair_pressure(q.rho[0], q.rho[1], p_i, p_j),
    };
    let (vol_i, vol_j) = (q.m[0] / q.rho[0], q.m[1] / q.rho[1]);
    let vol2_sum = vol_i * vol_i + vol_j * vol_j;
    PairTerm {
        f: pair_force(vol2_sum, p_tilde, eta, q.f, q.d, q.v),
        ..PairTerm::ZERO
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tait_forms_agree_at_gamma_seven_and_pb_one() {
        for rho in [0.9, 1.0, 1.1] {
            let a = super::super::taitwater::pressure(rho, 1.0, 10.0);
            let b = pressure(rho, 1.0, 10.0, 7.0, 1.0);
            assert!((a - b).abs() < 1e-12);
        }
        // p_b = 0 gives p ≥ 0; linear for γ = 1: p = c²(ρ − p_b ρ₀)
        assert!((pressure(1.2, 1.0, 10.0, 1.0, 0.0) - 120.0).abs() < 1e-12);
    }
}
