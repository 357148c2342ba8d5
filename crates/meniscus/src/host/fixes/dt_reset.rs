//! `fix dt/reset`: a time step so that no particle moves more than xmax in one step.

use super::{Args, Made};
use lmp_script::Result;
use sph::Fix;

/// `fix ID group dt/reset N dtmin dtmax xmax [units box|lattice] [emax E]`.
pub fn dt_reset(a: &mut Args) -> Result<Made> {
    let cmd = a.cmd;
    let every = a.every()?;
    let opt = |i: usize| -> Result<Option<f64>> {
        if cmd.arg(i, "bound")?.text == "NULL" {
            Ok(None)
        } else {
            cmd.f64_arg(i, "bound").map(Some)
        }
    };
    let dtmin = opt(4)?;
    let dtmax = opt(5)?;
    let mut xmax = cmd.f64_arg(6, "xmax")?;
    let mut k = 8;
    let mut lattice = true;
    while k < cmd.words.len() {
        match (
            cmd.words[k].text.as_str(),
            cmd.words.get(k + 1).map(|w| w.text.as_str()),
        ) {
            ("units", Some("box")) => lattice = false,
            ("units", Some("lattice")) => lattice = true,
            ("emax", Some(_)) => {}
            _ => {
                return Err(cmd.error_at(
                    k - 1,
                    format!("fix dt/reset: unknown keyword '{}'", cmd.words[k].text),
                ))
            }
        }
        k += 2;
    }
    if lattice {
        xmax *= a.st.lattice_spacing()[0];
    }
    if !(xmax > 0.0) {
        return Err(cmd.error_at(6, "fix dt/reset: xmax must be positive"));
    }
    Ok(Made::Engine(Fix::DtReset {
        every,
        dtmin,
        dtmax,
        xmax,
        last_change: 0,
    }))
}
