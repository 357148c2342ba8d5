//! Holding per-particle SPH values: `setmeso` (ρ, e or T) and `setmesode` (dE/dt).

use super::{Args, Made};
use lmp_script::Result;
use sph::{Fix, MesoQuantity, Value};

/// `fix ID group setmeso meso_rho|meso_e|meso_t value [region|noregion R]`.
pub fn setmeso(a: &mut Args) -> Result<Made> {
    let quantity = match a.cmd.arg(3, "meso_rho, meso_e or meso_t")?.text.as_str() {
        "meso_rho" => MesoQuantity::Rho,
        "meso_e" => MesoQuantity::E,
        "meso_t" => MesoQuantity::T,
        o => {
            return Err(a.cmd.error_at(
                3,
                format!("fix setmeso: expected meso_rho, meso_e or meso_t, found '{o}'"),
            ))
        }
    };
    let value = a.value(4, "value")?;
    let mut region = a.region_keywords(6, &["region", "noregion"])?;
    // the reference honours `noregion` only for a constant: with a variable it acts as `region`
    if a.st.reference && matches!(value, Value::Field(_)) {
        if let Some(r) = region.as_mut() {
            r.inside = true;
        }
    }
    Ok(Made::Engine(Fix::SetMeso {
        quantity,
        value,
        region,
    }))
}

/// `fix ID group setmesode value|NULL [region R]`.
pub fn setmesode(a: &mut Args) -> Result<Made> {
    let w = &a.cmd.arg(3, "value")?.text;
    let value = if w == "NULL" {
        None
    } else {
        Some(a.value(3, "value")?)
    };
    let region = a.region_keywords(5, &["region"])?;
    Ok(Made::Engine(Fix::SetMesoDe { value, region }))
}
