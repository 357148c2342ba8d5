//! `sph/contactangle θ g` on the pair (d, w) of a fluid phase and a rigid wall: the wall
//! tensions from a prescribed contact angle (see [`super::wetting`]).
//!
//! For a rigid wall only `α_gw − α_dw` enters Young's balance. Given θ (through phase d,
//! against phase g, on wall w) and `α_gd` (the colour-gradient α of the pair (g, d)), the
//! wall tensions are `α_dw = α_gd (1 − cos θ)/2`, `α_gw = α_gd (1 + cos θ)/2`: non-negative
//! for every θ, difference `α_gd cos θ`. They become the colour-gradient α of the pairs (d, w)
//! and (g, w) once α_gd is known (the order of the `pair_coeff` lines does not matter).

use super::{numbers, Arg, ArgError, Coeff, Needs, Style, StyleKind};

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::ContactAngle,
    name: "sph/contactangle",
    script: None,
    coeffs: &["theta", "against"],
    every: false,
    kernel: None,
    needs: Needs {
        density: true,
        colour: false,
        energy: false,
    },
    doc: "wall tensions from a prescribed contact angle: `pair_coeff d w sph/contactangle θ g`",
    parse,
    force: None,
    eos: None,
};

fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    let (theta, against) = (v[0], v[1]);
    if !(theta > 0.0 && theta < 180.0) {
        return Err(ArgError {
            arg: 0,
            message: format!(
                "pair_coeff sph/contactangle: theta = {theta} must lie strictly between 0 and 180 degrees"
            ),
            invalid: Some((
                "theta",
                theta,
                "must lie strictly between 0 and 180 degrees",
            )),
        });
    }
    if against.fract() != 0.0 || !(1.0..=f64::from(u32::MAX)).contains(&against) {
        return Err(ArgError {
            arg: 1,
            message: format!(
                "pair_coeff sph/contactangle: against = {against} must be a type number"
            ),
            invalid: Some(("against", against, "must be a type number")),
        });
    }
    Ok(Coeff::ContactAngle {
        theta,
        against: against as u32,
    })
}

/// The wall tensions `(α_dw, α_gw)` that make phase d meet the wall at `theta_deg` (through d)
/// against phase g with interface tension `alpha_gd`: Young's `cos θ = (α_gw − α_dw)/α_gd`,
/// split symmetrically so that both are non-negative.
pub fn wall_tensions(theta_deg: f64, alpha_gd: f64) -> (f64, f64) {
    let c = theta_deg.to_radians().cos();
    (0.5 * alpha_gd * (1.0 - c), 0.5 * alpha_gd * (1.0 + c))
}

/// Young's angle in degrees (through phase d): `acos((α_gw − α_dw)/α_gd)`, clamped to
/// [0°, 180°] (complete wetting or drying outside).
pub fn young_angle_deg(alpha_gd: f64, alpha_gw: f64, alpha_dw: f64) -> f64 {
    ((alpha_gw - alpha_dw) / alpha_gd)
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wall_tensions_reproduce_young() {
        for theta in [20.0, 60.0, 90.0, 120.0, 160.0] {
            let (dw, gw) = wall_tensions(theta, 2.0);
            assert!(dw >= 0.0 && gw >= 0.0);
            assert!((young_angle_deg(2.0, gw, dw) - theta).abs() < 1e-9);
        }
        assert!((young_angle_deg(1.0, 1.0, 0.5) - 60.0).abs() < 1e-12);
        assert!((young_angle_deg(1.0, 1.0, 1.5) - 120.0).abs() < 1e-12);
    }
}
