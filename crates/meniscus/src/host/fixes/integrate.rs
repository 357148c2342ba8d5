//! The integrators: `fix meso` (velocity Verlet of x, v, ρ and e, optionally with the
//! transport velocity of a background pressure) and `fix meso/stationary` (ρ and e only).

use super::{Args, Made};
use lmp_script::Result;
use sph::{Fix, Transport};

/// `fix ID group meso [transport P_BG [stress yes|no]]`.
pub fn meso(a: &mut Args) -> Result<Made> {
    let cmd = a.cmd;
    if cmd.args().len() == 3 {
        return Ok(Made::Engine(Fix::Meso));
    }
    if cmd.words[4].text != "transport" {
        return Err(cmd.error_at(
            3,
            format!(
                "fix meso: unknown keyword '{}' (expected transport)",
                cmd.words[4].text
            ),
        ));
    }
    let p_bg = cmd.f64_arg(4, "P_BG")?;
    if !(p_bg > 0.0 && p_bg.is_finite()) {
        return Err(cmd.error_at(
            4,
            format!("fix meso: transport background pressure {p_bg} must be positive"),
        ));
    }
    let mut stress = true;
    let mut k = 6;
    while k < cmd.words.len() {
        match (
            cmd.words[k].text.as_str(),
            cmd.words.get(k + 1).map(|w| w.text.as_str()),
        ) {
            ("stress", Some("yes")) => stress = true,
            ("stress", Some("no")) => stress = false,
            ("stress", _) => {
                cmd.arg(k, "yes or no")?;
                return Err(cmd.error_at(k, "fix meso: stress must be yes or no"));
            }
            (kw, _) => return Err(cmd.error_at(k - 1, format!("fix meso: unknown keyword '{kw}'"))),
        }
        k += 2;
    }
    Ok(Made::Engine(Fix::MesoTransport(Transport { p_bg, stress })))
}

/// `fix ID group meso/stationary`.
pub fn stationary(a: &mut Args) -> Result<Made> {
    a.cmd.expect_args(3, 3)?;
    Ok(Made::Engine(Fix::MesoStationary))
}
