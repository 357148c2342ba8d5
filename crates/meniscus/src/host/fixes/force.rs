//! Forces and constraints on them: `setforce`, `addforce`, `gravity`, `enforce2d`.

use super::{Args, Made};
use lmp_script::Result;
use sph::{DVec3, Fix, Value};

/// The three components at arguments 3..=5; `NULL` (a kept component) only where `null`.
fn components(a: &mut Args, null: bool) -> Result<[Option<Value>; 3]> {
    let mut comps = [None, None, None];
    for (k, c) in comps.iter_mut().enumerate() {
        let w = &a.cmd.arg(3 + k, "force component")?.text;
        if w == "NULL" && null {
            continue;
        }
        *c = Some(a.value(3 + k, "force component")?);
    }
    Ok(comps)
}

/// `fix ID group setforce fx fy fz [region R]`.
pub fn setforce(a: &mut Args) -> Result<Made> {
    let f = components(a, true)?;
    let region = a.region_keywords(7, &["region"])?;
    Ok(Made::Engine(Fix::SetForce { f, region }))
}

/// `fix ID group addforce fx fy fz [region R]`.
pub fn addforce(a: &mut Args) -> Result<Made> {
    let comps = components(a, false)?;
    let region = a.region_keywords(7, &["region"])?;
    Ok(Made::Engine(Fix::AddForce {
        f: comps.map(|c| c.unwrap_or(Value::Const(0.0))),
        region,
    }))
}

/// `fix ID group gravity magnitude vector x y z`.
pub fn gravity(a: &mut Args) -> Result<Made> {
    let cmd = a.cmd;
    let magnitude = a.value(3, "magnitude")?;
    let kind = cmd.arg(4, "vector")?.text.clone();
    if kind != "vector" {
        return Err(cmd.error_at(
            4,
            format!("fix gravity: only the 'vector' style is supported, found '{kind}'"),
        ));
    }
    cmd.expect_args(8, 8)?;
    let direction = DVec3::new(
        cmd.f64_arg(5, "x")?,
        cmd.f64_arg(6, "y")?,
        cmd.f64_arg(7, "z")?,
    );
    if direction.length() == 0.0 {
        return Err(cmd.error_at(5, "fix gravity: the direction must not be zero"));
    }
    Ok(Made::Engine(Fix::Gravity {
        magnitude,
        direction,
    }))
}

/// `fix ID group enforce2d`.
pub fn enforce2d(a: &mut Args) -> Result<Made> {
    a.cmd.expect_args(3, 3)?;
    Ok(Made::Engine(Fix::Enforce2d))
}
