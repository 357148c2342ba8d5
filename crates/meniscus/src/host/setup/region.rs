//! `region`: block, sphere, cylinder, intersect, union.

use crate::host::Meniscus;
use lmp_script::{Command, Result};
use sph::region::{Shape, ShapeKind};
use sph::DVec3;
use std::sync::Arc;

/// LAMMPS's stand-in for an infinite region bound.
pub(super) const BIG: f64 = 1.0e20;

/// One region coordinate: number, INF/-INF or EDGE (the box face).
fn coord(
    m: &Meniscus,
    cmd: &Command,
    i: usize,
    axis: usize,
    upper: bool,
    scale: f64,
) -> Result<f64> {
    let t = cmd.arg(i, "coordinate")?.text.as_str();
    match t {
        "INF" | "-INF" | "EDGE" => {
            let sim = m.sim.as_ref().ok_or_else(|| {
                cmd.error_at(
                    i,
                    format!("region: {t} needs the simulation box (create it first)"),
                )
            })?;
            Ok(match t {
                "EDGE" if upper => sim.domain.hi[axis],
                "EDGE" => sim.domain.lo[axis],
                "-INF" => -BIG,
                _ if upper => BIG,
                _ => -BIG,
            })
        }
        _ => Ok(cmd.f64_arg(i, "coordinate")? * scale),
    }
}

pub(super) fn region(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    let id = cmd.words[1].text.clone();
    let style = cmd.words[2].text.clone();
    let nargs = match style.as_str() {
        "block" => 6,
        "sphere" => 4,
        "cylinder" => 6,
        "intersect" | "union" => {
            let n = cmd.i64_arg(2, "number of regions")?;
            if n < 1 {
                return Err(cmd.error_at(2, format!("region {style}: needs at least one region")));
            }
            n as usize + 1
        }
        "prism" | "plane" | "cone" | "ellipsoid" => {
            return Err(cmd.error_at(
                1,
                format!(
                    "region style '{style}' is a valid LAMMPS style that meniscus does not support"
                ),
            ))
        }
        o => return Err(cmd.error_at(1, format!("unknown region style '{o}'"))),
    };
    let first_kw = 3 + nargs;
    if cmd.words.len() < first_kw {
        cmd.arg(first_kw - 2, "region arguments")?;
    }
    let mut outside = false;
    let mut lattice_units = true;
    let mut k = first_kw;
    while k < cmd.words.len() {
        match cmd.words[k].text.as_str() {
            "side" => {
                outside = match cmd.arg(k, "in or out")?.text.as_str() {
                    "in" => false,
                    "out" => true,
                    o => {
                        return Err(cmd
                            .error_at(k, format!("region side: expected in or out, found '{o}'")))
                    }
                };
                k += 2;
            }
            "units" => {
                lattice_units = !crate::host::util::box_units(cmd, k)?;
                k += 2;
            }
            "move" | "rotate" | "open" => {
                return Err(cmd.error_at(
                    k - 1,
                    format!("region keyword '{}' is not supported", cmd.words[k].text),
                ))
            }
            o => return Err(cmd.error_at(k - 1, format!("region: unknown keyword '{o}'"))),
        }
    }
    let s = if lattice_units && !matches!(style.as_str(), "intersect" | "union") {
        m.st.lattice_spacing()
    } else {
        [1.0; 3]
    };
    let kind = match style.as_str() {
        "block" => {
            let mut lo = DVec3::ZERO;
            let mut hi = DVec3::ZERO;
            for a in 0..3 {
                lo[a] = coord(m, cmd, 2 + 2 * a, a, false, s[a])?;
                hi[a] = coord(m, cmd, 3 + 2 * a, a, true, s[a])?;
                if lo[a] > hi[a] {
                    return Err(
                        cmd.error_at(2 + 2 * a, "region block: lower bound above upper bound")
                    );
                }
            }
            ShapeKind::Block { lo, hi }
        }
        "sphere" => {
            let c = DVec3::new(
                cmd.f64_arg(2, "x")? * s[0],
                cmd.f64_arg(3, "y")? * s[1],
                cmd.f64_arg(4, "z")? * s[2],
            );
            let r = cmd.f64_arg(5, "radius")? * s[0];
            if r < 0.0 {
                return Err(cmd.error_at(5, "region sphere: radius must not be negative"));
            }
            ShapeKind::Sphere { c, r }
        }
        "cylinder" => {
            let axis = match cmd.words[3].text.as_str() {
                "x" => 0,
                "y" => 1,
                "z" => 2,
                o => {
                    return Err(cmd.error_at(
                        2,
                        format!("region cylinder: axis must be x, y or z, found '{o}'"),
                    ))
                }
            };
            let (a1, a2) = match axis {
                0 => (1, 2),
                1 => (0, 2),
                _ => (0, 1),
            };
            let c1 = cmd.f64_arg(3, "first centre coordinate")? * s[a1];
            let c2 = cmd.f64_arg(4, "second centre coordinate")? * s[a2];
            let r = cmd.f64_arg(5, "radius")? * s[a1];
            if r < 0.0 {
                return Err(cmd.error_at(5, "region cylinder: radius must not be negative"));
            }
            let lo = coord(m, cmd, 6, axis, false, s[axis])?;
            let hi = coord(m, cmd, 7, axis, true, s[axis])?;
            ShapeKind::Cylinder {
                axis,
                c1,
                c2,
                r,
                lo,
                hi,
            }
        }
        _ => {
            let mut v = Vec::new();
            for k in 0..nargs - 1 {
                let rid = &cmd.words[4 + k].text;
                v.push(m.st.region(cmd, 3 + k, rid)?);
            }
            if style == "intersect" {
                ShapeKind::Intersect(v)
            } else {
                ShapeKind::Union(v)
            }
        }
    };
    m.st.regions.insert(id, Arc::new(Shape { kind, outside }));
    Ok(())
}
