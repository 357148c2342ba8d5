//! The box and what must precede it: units, dimension, boundary, atom_style, create_box.

use super::region::BIG;
use super::{before_box, g, say};
use crate::host::{engine_err, AtomStyle, Meniscus, Units};
use lmp_script::{Command, Interpreter, Result, ScriptError};
use sph::region::ShapeKind;
use sph::{Boundary, DVec3, Domain, Simulation};

pub(super) fn units(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(1, 1)?;
    before_box(m, cmd)?;
    m.st.units = match cmd.words[1].text.as_str() {
        "lj" => Units::Lj,
        "si" => Units::Si,
        "cgs" => Units::Cgs,
        "metal" => Units::Metal,
        "real" => Units::Real,
        "electron" | "micro" | "nano" => Units::Other,
        o => return Err(cmd.error_at(0, format!("unknown units style '{o}'"))),
    };
    Ok(())
}

pub(super) fn dimension(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(1, 1)?;
    before_box(m, cmd)?;
    let d = cmd.i64_arg(0, "dimension")?;
    if d != 2 && d != 3 {
        return Err(cmd.error_at(0, format!("dimension: must be 2 or 3, found {d}")));
    }
    m.st.dim = d as usize;
    Ok(())
}

pub(super) fn boundary(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(3, 3)?;
    before_box(m, cmd)?;
    for a in 0..3 {
        let t = cmd.words[a + 1].text.as_str();
        let one = |c: char| match c {
            'p' => Some(Boundary::Periodic),
            'f' => Some(Boundary::Fixed),
            's' | 'm' => Some(Boundary::Shrink),
            _ => None,
        };
        let ch: Vec<char> = t.chars().collect();
        let b = match ch.as_slice() {
            [c] => one(*c),
            [c, d] if c == d => one(*c),
            [c, d] if one(*c).is_some() && one(*d).is_some() => {
                return Err(cmd.error_at(
                    a,
                    format!("boundary '{t}': different styles on the two faces are not supported"),
                ))
            }
            _ => None,
        };
        m.st.boundary[a] = b.ok_or_else(|| {
            cmd.error_at(a, format!("boundary: expected p, f, s or m, found '{t}'"))
        })?;
    }
    Ok(())
}

pub(super) fn atom_style(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(1, usize::MAX)?;
    before_box(m, cmd)?;
    m.st.atom_style = Some(match cmd.words[1].text.as_str() {
        "meso" => AtomStyle::Meso,
        "meso/multiphase" => AtomStyle::Multiphase,
        "sph" => AtomStyle::Sph,
        "atomic" | "charge" | "full" | "molecular" | "sphere" | "bond" | "angle"
        | "ellipsoid" | "hybrid" | "dpd" | "body" | "line" | "tri"
        | "peri" | "electron" | "dipole" | "template" | "wavepacket" => {
            return Err(cmd.error_at(0, format!(
                "atom_style '{}' is a valid LAMMPS style that meniscus does not support (use meso or meso/multiphase)",
                cmd.words[1].text
            )))
        }
        other => return Err(cmd.error_at(0, format!("unknown atom_style '{other}'"))),
    });
    Ok(())
}

pub(super) fn create_box(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    before_box(m, cmd)?;
    let n = cmd.i64_arg(0, "number of atom types")?;
    if n < 1 {
        return Err(cmd.error_at(0, "create_box: needs at least one atom type"));
    }
    crate::host::guard::check_types(cmd, n as f64)?;
    let rid = cmd.words[2].text.clone();
    let r = m.st.region(cmd, 1, &rid)?;
    let ShapeKind::Block { lo, hi } = r.kind else {
        return Err(cmd.error_at(1, format!("create_box: region '{rid}' must be a block")));
    };
    if r.outside {
        return Err(cmd.error_at(1, "create_box: the region must not be side out"));
    }
    if lo.max_element() <= -BIG || hi.min_element() >= BIG {
        return Err(cmd.error_at(1, "create_box: the box region must be finite"));
    }
    let style = m.st.atom_style.ok_or_else(|| {
        cmd.error_at(
            0,
            "create_box: set atom_style meso or meso/multiphase first",
        )
    })?;
    make_sim(m, cmd, lo, hi, n as u32, style)?;
    let sim = m.sim.as_ref().expect("just made");
    let (l, h) = (sim.domain.lo, sim.domain.hi);
    say(
        interp,
        format!(
            "Created orthogonal box = ({} {} {}) to ({} {} {})",
            g(l.x),
            g(l.y),
            g(l.z),
            g(h.x),
            g(h.y),
            g(h.z)
        ),
    );
    Ok(())
}

/// Creates the engine simulation for a box.
pub fn make_sim(
    m: &mut Meniscus,
    cmd: &Command,
    lo: DVec3,
    hi: DVec3,
    ntypes: u32,
    style: AtomStyle,
) -> Result<()> {
    if m.st.dim == 2 && m.st.boundary[2] != Boundary::Periodic {
        return Err(ScriptError::at(
            cmd.loc(),
            "a 2-D simulation needs a periodic z boundary (boundary x y p)",
        ));
    }
    let domain = Domain::new(m.st.dim, lo, hi, m.st.boundary);
    let mut sim =
        Simulation::new(domain, ntypes, style.per_type_mass()).map_err(|e| engine_err(cmd, e))?;
    sim.dt = m.st.dt.unwrap_or(m.st.units.default_dt());
    sim.neighbor.skin = m.st.skin;
    m.sim = Some(sim);
    Ok(())
}
