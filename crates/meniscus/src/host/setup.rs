//! Set-up commands: box, lattice, regions, atoms, groups, per-atom values, velocities.

use super::util::{id_range, type_range, yes_no, NumOrVar, Rng};
use super::{engine_err, need_sim, AtomStyle, Meniscus, Units};
use lmp_script::{parse_number, Command, Interpreter, Result, ScriptError};
use sph::lattice::{Lattice, LatticeStyle};
use sph::region::{Shape, ShapeKind};
use sph::{Boundary, DVec3, Domain, ParticleInit, Simulation};
use std::sync::Arc;

/// LAMMPS's stand-in for an infinite region bound.
const BIG: f64 = 1.0e20;

/// Dispatches the set-up family.
pub fn execute(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    match cmd.name() {
        "units" => units(m, cmd),
        "dimension" => {
            cmd.expect_args(1, 1)?;
            before_box(m, cmd)?;
            let d = cmd.i64_arg(0, "dimension")?;
            if d != 2 && d != 3 {
                return Err(cmd.error_at(0, format!("dimension: must be 2 or 3, found {d}")));
            }
            m.st.dim = d as usize;
            Ok(())
        }
        "boundary" => boundary(m, cmd),
        "atom_style" => {
            cmd.expect_args(1, usize::MAX)?;
            before_box(m, cmd)?;
            m.st.atom_style = Some(match cmd.words[1].text.as_str() {
                "meso" => AtomStyle::Meso,
                "meso/multiphase" => AtomStyle::Multiphase,
                "atomic" | "charge" | "full" | "molecular" | "sphere" | "bond" | "angle"
                | "ellipsoid" | "hybrid" | "dpd" | "sph" | "body" | "line" | "tri"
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
        "lattice" => lattice(m, interp, cmd),
        "region" => region(m, cmd),
        "create_box" => create_box(m, interp, cmd),
        "create_atoms" => create_atoms(m, interp, cmd),
        "mass" => mass(m, cmd),
        "set" => set(m, interp, cmd),
        "group" => group(m, interp, cmd),
        "velocity" => velocity(m, interp, cmd),
        "displace_atoms" => displace(m, cmd),
        "timestep" => {
            cmd.expect_args(1, 1)?;
            let dt = cmd.f64_arg(0, "time step")?;
            if dt < 0.0 || !dt.is_finite() {
                return Err(cmd.error_at(
                    0,
                    format!(
                        "timestep: must not be negative, found {}",
                        cmd.words[1].text
                    ),
                ));
            }
            m.st.dt = Some(dt);
            if let Some(s) = m.sim.as_mut() {
                s.dt = dt;
            }
            Ok(())
        }
        "neighbor" => {
            cmd.expect_args(2, 2)?;
            let skin = cmd.f64_arg(0, "skin")?;
            if skin < 0.0 {
                return Err(cmd.error_at(0, "neighbor: skin must not be negative"));
            }
            match cmd.words[2].text.as_str() {
                "bin" | "nsq" | "multi" => {}
                o => {
                    return Err(cmd.error_at(
                        1,
                        format!("neighbor: expected bin, nsq or multi, found '{o}'"),
                    ))
                }
            }
            m.st.skin = (skin > 0.0).then_some(skin);
            if let Some(s) = m.sim.as_mut() {
                s.neighbor.skin = m.st.skin;
            }
            Ok(())
        }
        "reset_timestep" => {
            cmd.expect_args(1, 1)?;
            let n = cmd.i64_arg(0, "step")?;
            if n < 0 {
                return Err(cmd.error_at(0, "reset_timestep: step must not be negative"));
            }
            need_sim(&mut m.sim, cmd)?.step = n as u64;
            Ok(())
        }
        "run_style" => {
            cmd.expect_args(1, usize::MAX)?;
            if cmd.words[1].text != "verlet" {
                return Err(cmd.error_at(
                    0,
                    format!(
                        "run_style '{}' is not supported (only verlet)",
                        cmd.words[1].text
                    ),
                ));
            }
            Ok(())
        }
        // accepted, no effect (see commands.rs)
        _ => Ok(()),
    }
}

fn before_box(m: &Meniscus, cmd: &Command) -> Result<()> {
    if m.sim.is_some() {
        return Err(ScriptError::at(
            cmd.loc(),
            format!("{} command after the simulation box is defined", cmd.name()),
        ));
    }
    Ok(())
}

fn units(m: &mut Meniscus, cmd: &Command) -> Result<()> {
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

fn boundary(m: &mut Meniscus, cmd: &Command) -> Result<()> {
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

fn lattice(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    let name = cmd.words[1].text.as_str();
    let scale = cmd.f64_arg(1, "scale")?;
    if scale <= 0.0 {
        return Err(cmd.error_at(1, "lattice: scale must be positive"));
    }
    if name == "none" {
        m.st.lattice = None;
        m.st.lattice_none_scale = scale;
        return Ok(());
    }
    let style = LatticeStyle::from_name(name).ok_or_else(|| {
        if matches!(name, "hcp" | "diamond" | "custom" | "sc2") {
            cmd.error_at(
                0,
                format!(
                    "lattice style '{name}' is a valid LAMMPS style that meniscus does not support"
                ),
            )
        } else {
            cmd.error_at(0, format!("unknown lattice style '{name}'"))
        }
    })?;
    if style.is_2d() != (m.st.dim == 2) {
        return Err(cmd.error_at(
            0,
            format!("lattice style '{name}' does not fit dimension {}", m.st.dim),
        ));
    }
    let mut l = Lattice::new(style, scale, m.st.units == Units::Lj, m.st.dim);
    let mut k = 3;
    while k < cmd.words.len() {
        match cmd.words[k].text.as_str() {
            "origin" => {
                for a in 0..3 {
                    let v = cmd.f64_arg(k + a, "origin")?;
                    if !(0.0..1.0).contains(&v) {
                        return Err(cmd.error_at(k + a, "lattice origin: must be in [0, 1)"));
                    }
                    l.origin[a] = v;
                }
                k += 4;
            }
            "orient" => {
                let dim = cmd.arg(k, "orient axis")?.text.clone();
                let want: [i64; 3] = match dim.as_str() {
                    "x" => [1, 0, 0],
                    "y" => [0, 1, 0],
                    _ => [0, 0, 1],
                };
                for a in 0..3 {
                    if cmd.i64_arg(k + 1 + a, "orient")? != want[a] {
                        return Err(cmd.error_at(
                            k + 1 + a,
                            "lattice orient: only the default orientation is supported",
                        ));
                    }
                }
                k += 5;
            }
            "spacing" | "a1" | "a2" | "a3" | "basis" | "triclinic/general" => {
                return Err(cmd.error_at(
                    k - 1,
                    format!("lattice keyword '{}' is not supported", cmd.words[k].text),
                ))
            }
            o => return Err(cmd.error_at(k - 1, format!("lattice: unknown keyword '{o}'"))),
        }
    }
    let sp = l.spacing();
    say(
        interp,
        format!(
            "Lattice spacing in x,y,z = {} {} {}",
            g(sp.x),
            g(sp.y),
            g(sp.z)
        ),
    );
    m.st.lattice = Some(l);
    Ok(())
}

fn g(x: f64) -> String {
    meniscus_io::fmt_g(x)
}

/// A line to screen and log.
fn say(interp: &mut Interpreter, text: String) {
    interp.output().message(&text);
}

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

fn region(m: &mut Meniscus, cmd: &Command) -> Result<()> {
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
                lattice_units = match cmd.arg(k, "box or lattice")?.text.as_str() {
                    "box" => false,
                    "lattice" => true,
                    o => {
                        return Err(cmd.error_at(
                            k,
                            format!("region units: expected box or lattice, found '{o}'"),
                        ))
                    }
                };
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

fn create_box(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    before_box(m, cmd)?;
    let n = cmd.i64_arg(0, "number of atom types")?;
    if n < 1 {
        return Err(cmd.error_at(0, "create_box: needs at least one atom type"));
    }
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
    let mut sim = Simulation::new(domain, ntypes, style == AtomStyle::Meso)
        .map_err(|e| engine_err(cmd, e))?;
    sim.dt = m.st.dt.unwrap_or(m.st.units.default_dt());
    sim.neighbor.skin = m.st.skin;
    m.sim = Some(sim);
    Ok(())
}

fn create_atoms(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    if m.sim.is_none() {
        return Err(ScriptError::at(
            cmd.loc(),
            "create_atoms command before the simulation box is defined (use create_box first)",
        ));
    }
    let ntypes = m.sim.as_ref().map_or(0, |s| s.ntypes);
    let (t, _) = type_range(cmd, 0, ntypes)?;
    let style = cmd.words[2].text.clone();
    let mut k;
    let mut region: Option<Arc<Shape>> = None;
    let mut points: Vec<DVec3> = Vec::new();
    let mut single: Option<[f64; 3]> = None;
    let mut random: Option<(u64, u64)> = None;
    match style.as_str() {
        "box" => k = 3,
        "region" => {
            let rid = cmd.arg(2, "region")?.text.clone();
            region = Some(m.st.region(cmd, 2, &rid)?);
            k = 4;
        }
        "single" => {
            single = Some([
                cmd.f64_arg(2, "x")?,
                cmd.f64_arg(3, "y")?,
                cmd.f64_arg(4, "z")?,
            ]);
            k = 6;
        }
        "random" => {
            let n = cmd.i64_arg(2, "number of atoms")?;
            let seed = cmd.i64_arg(3, "seed")?;
            if n < 0 || seed <= 0 {
                return Err(cmd.error_at(2, "create_atoms random: needs N ≥ 0 and a positive seed"));
            }
            let rid = cmd.arg(4, "region or NULL")?.text.clone();
            if rid != "NULL" {
                region = Some(m.st.region(cmd, 4, &rid)?);
            }
            random = Some((n as u64, seed as u64));
            k = 6;
        }
        o => {
            return Err(cmd.error_at(
                1,
                format!("create_atoms: expected box, region, single or random, found '{o}'"),
            ))
        }
    }
    let mut box_units = false;
    while k < cmd.words.len() {
        match cmd.words[k].text.as_str() {
            "units" => {
                box_units = match cmd.arg(k, "box or lattice")?.text.as_str() {
                    "box" => true,
                    "lattice" => false,
                    o => {
                        return Err(cmd.error_at(
                            k,
                            format!("create_atoms units: expected box or lattice, found '{o}'"),
                        ))
                    }
                };
                k += 2;
            }
            o => {
                return Err(cmd.error_at(
                    k - 1,
                    format!("create_atoms: keyword '{o}' is not supported"),
                ))
            }
        }
    }
    let sp = m.st.lattice_spacing();
    let sim = m.sim.as_mut().expect("checked");
    let dom = sim.domain.clone();
    if let Some(x) = single {
        let s = if box_units { [1.0; 3] } else { sp };
        let p = DVec3::new(x[0] * s[0], x[1] * s[1], x[2] * s[2]);
        points.push(p);
    } else if let Some((n, seed)) = random {
        let mut rng = Rng::new(seed);
        let len = dom.length();
        let mut made = 0;
        let mut tries = 0u64;
        while made < n {
            tries += 1;
            if tries > 1000 * (n + 10) {
                return Err(ScriptError::at(
                    cmd.loc(),
                    "create_atoms random: could not place the atoms inside the region",
                ));
            }
            let mut p = DVec3::ZERO;
            for a in 0..dom.dim {
                p[a] = dom.lo[a] + rng.uniform() * len[a];
            }
            if dom.dim == 2 {
                p.z = 0.0;
            }
            if region.as_ref().is_none_or(|r| r.contains(p)) {
                points.push(p);
                made += 1;
            }
        }
    } else {
        let lat = m.st.lattice.as_ref().ok_or_else(|| {
            ScriptError::at(
                cmd.loc(),
                "create_atoms: no lattice is defined (use the lattice command first)",
            )
        })?;
        // LAMMPS creates lattice points with lo ≤ x < hi on every axis (periodic axes
        // shave the upper face off; fixed and shrink-wrapped ones do not extend it), so a
        // point exactly on the upper face is not created: the reference's heatconduction
        // box 0..1 with spacing 0.01 holds 100 columns, not 101.
        points = lat.points(dom.lo, dom.hi, dom.dim, [false; 3]);
        if let Some(r) = &region {
            points.retain(|p| r.contains(*p));
        }
    }
    let n = points.len();
    for p in points {
        sim.add_particle(ParticleInit::new(p, t, 0))
            .map_err(|e| engine_err(cmd, e))?;
    }
    say(interp, format!("Created {n} atoms"));
    Ok(())
}

fn mass(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, 2)?;
    let sim = need_sim(&mut m.sim, cmd)?;
    if !sim.per_type_mass {
        return Err(cmd.error_at(
            0,
            "mass: atom_style meso/multiphase has per-atom masses (use set ... mass)",
        ));
    }
    let (lo, hi) = type_range(cmd, 0, sim.ntypes)?;
    let v = cmd.f64_arg(1, "mass")?;
    if !(v > 0.0) {
        return Err(cmd.error_at(
            1,
            format!("mass: must be positive, found {}", cmd.words[2].text),
        ));
    }
    for t in lo..=hi {
        sim.type_mass[t as usize] = Some(v);
    }
    Ok(())
}

/// Indices of owned particles selected by `set`/`velocity`-style selectors.
fn select(m: &Meniscus, cmd: &Command, style_at: usize) -> Result<Vec<bool>> {
    let sim = m.sim.as_ref().expect("caller checked");
    let p = &sim.particles;
    let n = p.n_local();
    let style = cmd.arg(style_at, "selector style")?.text.as_str();
    let id = cmd.arg(style_at + 1, "selector id")?.text.clone();
    Ok(match style {
        "atom" => {
            let maxid = p.id[..n].iter().copied().max().unwrap_or(0);
            let (lo, hi) = id_range(cmd, style_at + 1, maxid)?;
            (0..n).map(|i| p.id[i] >= lo && p.id[i] <= hi).collect()
        }
        "type" => {
            let (lo, hi) = type_range(cmd, style_at + 1, sim.ntypes)?;
            (0..n).map(|i| p.kind[i] >= lo && p.kind[i] <= hi).collect()
        }
        "group" => {
            let g = sim.groups.mask(&id).ok_or_else(|| {
                cmd.error_at(
                    style_at + 1,
                    format!("{}: group '{id}' does not exist", cmd.name()),
                )
            })?;
            (0..n).map(|i| p.mask[i] & g != 0).collect()
        }
        "region" => {
            let r = m.st.region(cmd, style_at + 1, &id)?;
            (0..n).map(|i| r.contains(p.x[i])).collect()
        }
        "mol" => return Err(cmd.error_at(style_at, "set mol: molecules are not supported")),
        o => {
            return Err(cmd.error_at(
                style_at,
                format!(
                    "{}: expected atom, type, group or region, found '{o}'",
                    cmd.name()
                ),
            ))
        }
    })
}

/// Values of a number or `v_` atom variable for every owned particle.
fn values(
    m: &mut Meniscus,
    interp: &mut Interpreter,
    cmd: &Command,
    i: usize,
    what: &str,
) -> Result<Vec<f64>> {
    let n = m.sim.as_ref().map_or(0, |s| s.particles.n_local());
    match super::util::num_or_var(cmd, i, what)? {
        NumOrVar::Num(x) => Ok(vec![x; n]),
        NumOrVar::Var(v) => {
            if interp.variable_style(&v).is_none() {
                return Err(
                    cmd.error_at(i, format!("{}: variable '{v}' does not exist", cmd.name()))
                );
            }
            interp
                .atom_variable(&v, &mut m.ctx())
                .map_err(|e| cmd.error_at(i, format!("{}: {}", cmd.name(), e.message)))
        }
    }
}

fn set(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(4, usize::MAX)?;
    need_sim(&mut m.sim, cmd)?;
    let sel = select(m, cmd, 0)?;
    let mut k = 3;
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.clone();
        let mut count = 0usize;
        match kw.as_str() {
            "type/fraction" => {
                let ntypes = m.sim.as_ref().map_or(0, |s| s.ntypes);
                let (t, _) = type_range(cmd, k, ntypes)?;
                let frac = cmd.f64_arg(k + 1, "fraction")?;
                let seed = cmd.i64_arg(k + 2, "seed")?;
                if !(0.0..=1.0).contains(&frac) || seed <= 0 {
                    return Err(cmd.error_at(
                        k + 1,
                        "set type/fraction: needs a fraction in [0, 1] and a positive seed",
                    ));
                }
                let mut rng = Rng::new(seed as u64);
                let sim = m.sim.as_mut().expect("checked");
                let p = &mut sim.particles;
                for (i, &s) in sel.iter().enumerate() {
                    if s && rng.uniform() < frac {
                        p.kind[i] = t;
                        count += 1;
                    }
                }
                k += 4;
            }
            "type" | "mass" | "meso_rho" | "meso_e" | "meso_cv" | "x" | "y" | "z" | "vx" | "vy"
            | "vz" => {
                let v = values(m, interp, cmd, k, &kw)?;
                let sim = m.sim.as_mut().expect("checked");
                if kw == "mass" && sim.per_type_mass {
                    return Err(cmd.error_at(
                        k - 1,
                        "set mass: atom_style meso has per-type masses (use the mass command)",
                    ));
                }
                let ntypes = sim.ntypes;
                let p = &mut sim.particles;
                for (i, &s) in sel.iter().enumerate() {
                    if !s {
                        continue;
                    }
                    let x = v[i];
                    match kw.as_str() {
                        "type" => {
                            let t = x as i64;
                            if t < 1 || t > ntypes as i64 || x.fract() != 0.0 {
                                return Err(cmd.error_at(
                                    k,
                                    format!("set type: type {x} is out of range 1..{ntypes}"),
                                ));
                            }
                            p.kind[i] = t as u32;
                        }
                        "mass" => {
                            if !(x > 0.0) {
                                return Err(cmd.error_at(
                                    k,
                                    format!("set mass: must be positive, found {x}"),
                                ));
                            }
                            p.mass[i] = x
                        }
                        "meso_rho" => p.rho[i] = x,
                        "meso_e" => p.e[i] = x,
                        "meso_cv" => p.cv[i] = x,
                        "x" => p.x[i].x = x,
                        "y" => p.x[i].y = x,
                        "z" => p.x[i].z = x,
                        "vx" => p.v[i].x = x,
                        "vy" => p.v[i].y = x,
                        _ => p.v[i].z = x,
                    }
                    count += 1;
                }
                k += 2;
            }
            "charge" | "dipole" | "image" | "mol" | "diameter" | "density" | "quat" | "spin"
            | "omega" | "angmom" | "theta" | "bond" | "angle" | "volume" | "meso_t" => {
                return Err(cmd.error_at(k - 1, format!("set keyword '{kw}' is not supported")))
            }
            _ => return Err(cmd.error_at(k - 1, format!("set: unknown keyword '{kw}'"))),
        }
        say(interp, format!("  {count} settings made for {kw}"));
    }
    m.sim.as_mut().expect("checked").invalidate();
    Ok(())
}

fn group(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    let _ = interp;
    cmd.expect_args(2, usize::MAX)?;
    let sim = need_sim(&mut m.sim, cmd)?;
    let name = cmd.words[1].text.clone();
    let style = cmd.words[2].text.clone();
    if name == "all" && style != "clear" {
        return Err(cmd.error_at(0, "group: cannot change group 'all'"));
    }
    if style == "delete" {
        let bit = sim.groups.delete(&name).map_err(|e| engine_err(cmd, e))?;
        let n = sim.particles.n_local();
        for i in 0..n {
            sim.particles.mask[i] &= !bit;
        }
        return Ok(());
    }
    let n = sim.particles.n_local();
    let add: Vec<bool> = match style.as_str() {
        "clear" | "empty" => vec![false; n],
        "region" => {
            cmd.expect_args(3, 3)?;
            let rid = cmd.words[3].text.clone();
            let r = m.st.region(cmd, 2, &rid)?;
            let sim = m.sim.as_ref().expect("checked");
            (0..n).map(|i| r.contains(sim.particles.x[i])).collect()
        }
        "type" | "id" => {
            cmd.expect_args(3, usize::MAX)?;
            let p = &sim.particles;
            let vals: Vec<f64> = if style == "type" {
                p.kind[..n].iter().map(|&t| t as f64).collect()
            } else {
                p.id[..n].iter().map(|&t| t as f64).collect()
            };
            let mut sel = vec![false; n];
            let a = &cmd.words[3..];
            let op = a[0].text.as_str();
            if matches!(op, "<" | ">" | "<=" | ">=" | "==" | "!=" | "<>") {
                let x = cmd.f64_arg(3, "value")?;
                let y = if op == "<>" {
                    cmd.f64_arg(4, "upper value")?
                } else {
                    0.0
                };
                for (i, &v) in vals.iter().enumerate() {
                    sel[i] = match op {
                        "<" => v < x,
                        ">" => v > x,
                        "<=" => v <= x,
                        ">=" => v >= x,
                        "==" => v == x,
                        "!=" => v != x,
                        _ => v >= x && v <= y,
                    };
                }
            } else {
                for (k, w) in a.iter().enumerate() {
                    let t = w.text.as_str();
                    let (lo, hi) = if let Some((l, h)) = t.split_once(':') {
                        (parse_number(l), parse_number(h))
                    } else {
                        (parse_number(t), parse_number(t))
                    };
                    let (Some(lo), Some(hi)) = (lo, hi) else {
                        return Err(cmd.error_at(
                            3 + k,
                            format!("group {style}: expected a number or a range a:b, found '{t}'"),
                        ));
                    };
                    if style == "type" && (lo < 1.0 || hi > sim.ntypes as f64) {
                        return Err(cmd.error_at(
                            3 + k,
                            format!("group type: type {t} is out of range 1..{}", sim.ntypes),
                        ));
                    }
                    for (i, &v) in vals.iter().enumerate() {
                        sel[i] |= v >= lo && v <= hi;
                    }
                }
            }
            sel
        }
        "subtract" | "union" | "intersect" => {
            cmd.expect_args(3, usize::MAX)?;
            let mut masks = Vec::new();
            for k in 3..cmd.words.len() {
                let g = &cmd.words[k].text;
                masks.push(sim.groups.mask(g).ok_or_else(|| {
                    cmd.error_at(k - 1, format!("group: group '{g}' does not exist"))
                })?);
            }
            let p = &sim.particles;
            (0..n)
                .map(|i| {
                    let has = |mk: u32| p.mask[i] & mk != 0;
                    match style.as_str() {
                        "subtract" => has(masks[0]) && !masks[1..].iter().any(|&mk| has(mk)),
                        "union" => masks.iter().any(|&mk| has(mk)),
                        _ => masks.iter().all(|&mk| has(mk)),
                    }
                })
                .collect()
        }
        "variable" | "molecule" | "include" | "dynamic" | "static" => {
            return Err(cmd.error_at(1, format!("group style '{style}' is not supported")))
        }
        o => return Err(cmd.error_at(1, format!("group: unknown style '{o}'"))),
    };
    let sim = m.sim.as_mut().expect("checked");
    let bit = sim
        .groups
        .find_or_create(&name)
        .map_err(|e| engine_err(cmd, e))?;
    let p = &mut sim.particles;
    if matches!(style.as_str(), "clear" | "empty") {
        for i in 0..n {
            p.mask[i] &= !bit;
        }
    }
    for (i, &a) in add.iter().enumerate() {
        if a {
            p.mask[i] |= bit;
        }
    }
    let count = (0..n).filter(|&i| p.mask[i] & bit != 0).count();
    say(interp, format!("{count} atoms in group {name}"));
    Ok(())
}

fn velocity(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    let sim = need_sim(&mut m.sim, cmd)?;
    let gname = cmd.words[1].text.clone();
    let g = sim
        .groups
        .mask(&gname)
        .ok_or_else(|| cmd.error_at(0, format!("velocity: group '{gname}' does not exist")))?;
    let style = cmd.words[2].text.clone();
    let nfixed = match style.as_str() {
        "set" => 6,
        "create" => 5,
        "zero" => 4,
        "scale" | "ramp" => {
            return Err(cmd.error_at(1, format!("velocity style '{style}' is not supported")))
        }
        o => {
            return Err(cmd.error_at(
                1,
                format!("velocity: expected set, create or zero, found '{o}'"),
            ))
        }
    };
    // keywords
    let mut units_box = false;
    let mut dist_gauss = false;
    let mut mom = true;
    let mut k = nfixed;
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.as_str();
        match kw {
            "units" => {
                units_box = match cmd.arg(k, "box or lattice")?.text.as_str() {
                    "box" => true,
                    "lattice" => false,
                    o => {
                        return Err(cmd.error_at(
                            k,
                            format!("velocity units: expected box or lattice, found '{o}'"),
                        ))
                    }
                }
            }
            "dist" => {
                dist_gauss = match cmd.arg(k, "uniform or gaussian")?.text.as_str() {
                    "gaussian" => true,
                    "uniform" => false,
                    o => {
                        return Err(cmd.error_at(
                            k,
                            format!("velocity dist: expected uniform or gaussian, found '{o}'"),
                        ))
                    }
                }
            }
            "mom" => mom = yes_no(cmd, k)?,
            "sum" | "rot" | "loop" | "temp" | "bias" => {
                let v = cmd.arg(k, "value")?.text.as_str();
                if (kw == "sum" || kw == "rot") && v == "yes" {
                    return Err(cmd.error_at(k, format!("velocity {kw} yes is not supported")));
                }
            }
            o => return Err(cmd.error_at(k - 1, format!("velocity: unknown keyword '{o}'"))),
        }
        k += 2;
    }
    let n = sim.particles.n_local();
    let sel: Vec<bool> = (0..n).map(|i| sim.particles.mask[i] & g != 0).collect();
    match style.as_str() {
        "set" => {
            let sp = if units_box {
                [1.0; 3]
            } else {
                m.st.lattice_spacing()
            };
            let mut comps: [Option<Vec<f64>>; 3] = [None, None, None];
            for a in 0..3 {
                let w = &cmd.arg(2 + a, "velocity component")?.text;
                if w == "NULL" {
                    continue;
                }
                let is_var = w.starts_with("v_");
                let mut v = values(m, interp, cmd, 2 + a, "velocity component")?;
                if !is_var {
                    v.iter_mut().for_each(|x| *x *= sp[a]);
                }
                comps[a] = Some(v);
            }
            let p = &mut m.sim.as_mut().expect("checked").particles;
            for (a, c) in comps.iter().enumerate() {
                if let Some(c) = c {
                    for i in 0..n {
                        if sel[i] {
                            p.v[i][a] = c[i];
                        }
                    }
                }
            }
        }
        "zero" => {
            let what = cmd.words[3].text.as_str();
            if what != "linear" {
                return Err(
                    cmd.error_at(2, format!("velocity zero {what}: only linear is supported"))
                );
            }
            let d = super::ctx::Data::from_sim(sim);
            let (mut mt, mut pm) = (0.0, DVec3::ZERO);
            for i in 0..n {
                if sel[i] {
                    mt += d.mass(i);
                    pm += d.mass(i) * sim.particles.v[i];
                }
            }
            if mt > 0.0 {
                let vcm = pm / mt;
                for i in 0..n {
                    if sel[i] {
                        sim.particles.v[i] -= vcm;
                    }
                }
            }
        }
        _ => {
            let t = cmd.f64_arg(2, "temperature")?;
            let seed = cmd.i64_arg(3, "seed")?;
            if t < 0.0 || seed <= 0 {
                return Err(cmd.error_at(2, "velocity create: needs T ≥ 0 and a positive seed"));
            }
            let mut rng = Rng::new(seed as u64);
            let dim = sim.domain.dim;
            for i in 0..n {
                if sel[i] {
                    let mut v = DVec3::ZERO;
                    for a in 0..dim {
                        v[a] = if dist_gauss {
                            rng.normal()
                        } else {
                            rng.uniform() - 0.5
                        };
                    }
                    sim.particles.v[i] = v;
                }
            }
            let d = super::ctx::Data::from_sim(sim);
            let masses: Vec<f64> = (0..n).map(|i| d.mass(i)).collect();
            if mom {
                let (mut mt, mut pm) = (0.0, DVec3::ZERO);
                for i in 0..n {
                    if sel[i] {
                        mt += masses[i];
                        pm += masses[i] * sim.particles.v[i];
                    }
                }
                if mt > 0.0 {
                    for i in 0..n {
                        if sel[i] {
                            sim.particles.v[i] -= pm / mt;
                        }
                    }
                }
            }
            let cur = {
                let m2 = super::ctx::Ctx {
                    data: Some(super::ctx::Data::from_sim(sim)),
                    st: &m.st,
                };
                m2.temperature(g)?
            };
            if cur > 0.0 {
                let f = (t / cur).sqrt();
                for i in 0..n {
                    if sel[i] {
                        sim.particles.v[i] *= f;
                    }
                }
            }
        }
    }
    Ok(())
}

fn displace(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(5, usize::MAX)?;
    let sp = m.st.lattice_spacing();
    let sim = need_sim(&mut m.sim, cmd)?;
    let gname = cmd.words[1].text.clone();
    let g = sim.groups.mask(&gname).ok_or_else(|| {
        cmd.error_at(0, format!("displace_atoms: group '{gname}' does not exist"))
    })?;
    if cmd.words[2].text != "move" {
        return Err(cmd.error_at(
            1,
            format!(
                "displace_atoms style '{}' is not supported (only move)",
                cmd.words[2].text
            ),
        ));
    }
    let mut s = sp;
    let mut k = 6;
    while k < cmd.words.len() {
        if cmd.words[k].text != "units" {
            return Err(cmd.error_at(
                k - 1,
                format!("displace_atoms: unknown keyword '{}'", cmd.words[k].text),
            ));
        }
        s = match cmd.arg(k, "box or lattice")?.text.as_str() {
            "box" => [1.0; 3],
            "lattice" => sp,
            o => {
                return Err(cmd.error_at(
                    k,
                    format!("displace_atoms units: expected box or lattice, found '{o}'"),
                ))
            }
        };
        k += 2;
    }
    let d = DVec3::new(
        cmd.f64_arg(2, "dx")? * s[0],
        cmd.f64_arg(3, "dy")? * s[1],
        cmd.f64_arg(4, "dz")? * s[2],
    );
    let n = sim.particles.n_local();
    for i in 0..n {
        if sim.particles.mask[i] & g != 0 {
            sim.particles.x[i] += d;
        }
    }
    sim.invalidate();
    Ok(())
}
