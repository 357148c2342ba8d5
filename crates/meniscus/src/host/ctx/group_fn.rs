//! The group functions of formulas: count mass ke xcm vcm fcm bound, with an optional
//! region.

use super::Ctx;
use lmp_script::{Result, ScriptError};

impl Ctx<'_> {
    /// `name(group[, ...][, region])`.
    pub(super) fn group_value(&self, name: &str, args: &[&str]) -> Result<f64> {
        let d = self.d()?;
        let g = args
            .first()
            .ok_or_else(|| ScriptError::new(format!("{name}(): needs a group")))?;
        let mask = d.group_mask(g).map_err(ScriptError::new)?;
        let region = match (name, args.len()) {
            ("count" | "mass" | "ke", 2) => Some(args[1]),
            ("xcm" | "vcm" | "fcm" | "bound", 3) => Some(args[2]),
            _ => None,
        };
        let region = match region {
            Some(r) => Some(
                self.st
                    .regions
                    .get(r)
                    .cloned()
                    .ok_or_else(|| ScriptError::new(format!("region '{r}' does not exist")))?,
            ),
            None => None,
        };
        let sel: Vec<usize> = (0..d.n())
            .filter(|&i| {
                d.p.mask[i] & mask != 0 && region.as_ref().is_none_or(|r| r.contains(d.p.x[i]))
            })
            .collect();
        let dim_arg = |k: usize| -> Result<usize> {
            match args.get(k).copied() {
                Some("x") => Ok(0),
                Some("y") => Ok(1),
                Some("z") => Ok(2),
                other => Err(ScriptError::new(format!(
                    "{name}(): expected x, y or z, found '{}'",
                    other.unwrap_or("")
                ))),
            }
        };
        let mtot: f64 = sel.iter().map(|&i| d.mass(i)).sum();
        Ok(match name {
            "count" => sel.len() as f64,
            "mass" => mtot,
            "ke" => sel
                .iter()
                .map(|&i| 0.5 * d.mass(i) * d.p.v[i].length_squared())
                .sum(),
            "xcm" | "vcm" | "fcm" => {
                let a = dim_arg(1)?;
                let s: f64 = sel
                    .iter()
                    .map(|&i| {
                        let q = match name {
                            "xcm" => d.unwrapped(i)[a],
                            "vcm" => d.p.v[i][a],
                            _ => d.p.f[i][a],
                        };
                        if name == "fcm" {
                            q
                        } else {
                            d.mass(i) * q
                        }
                    })
                    .sum();
                if name == "fcm" {
                    s
                } else if mtot > 0.0 {
                    s / mtot
                } else {
                    0.0
                }
            }
            "bound" => {
                let which = args.get(1).copied().unwrap_or("");
                let (a, lo) = match which {
                    "xmin" => (0, true),
                    "xmax" => (0, false),
                    "ymin" => (1, true),
                    "ymax" => (1, false),
                    "zmin" => (2, true),
                    "zmax" => (2, false),
                    _ => {
                        return Err(ScriptError::new(format!(
                            "bound(): expected xmin xmax ymin ymax zmin zmax, found '{which}'"
                        )))
                    }
                };
                let it = sel.iter().map(|&i| d.p.x[i][a]);
                if lo {
                    it.fold(f64::INFINITY, f64::min)
                } else {
                    it.fold(f64::NEG_INFINITY, f64::max)
                }
            }
            _ => {
                return Err(ScriptError::new(format!(
                    "group function {name}() is not supported by meniscus"
                )))
            }
        })
    }
}
