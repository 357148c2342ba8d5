//! What a restart file holds and in which sections: the session's settings, the engine's
//! whole state ([`sph::FullState`]), one section per per-particle field, the pair settings
//! and the fixes' definitions and internal state.

use super::format::{self, Out};
use crate::host::fixes::HostFix;
use crate::host::{AtomStyle, State, Units};
use sph::wall_geometry::WallPoint;
use sph::{Boundary, DVec3, Domain, Fix, FullState, NeighborSettings, ParticleInit, Particles};
use sph::{Resume, Schedule, Simulation};
use std::io::{self, Read, Write};

/// A fix as the file records it: its definition, and what it carries between steps.
#[derive(Clone, Debug, PartialEq)]
pub struct SavedFix {
    /// ID.
    pub id: String,
    /// The words of its `fix` command after substitution.
    pub words: Vec<String>,
    /// Whether the engine runs it (an integrator or constraint).
    pub engine: bool,
    /// Its internal state (empty for a fix without one).
    pub state: Vec<f64>,
}

/// Everything read from a restart file.
pub struct Saved {
    /// `units`.
    pub units: Units,
    /// `atom_style`.
    pub atom_style: AtomStyle,
    /// `neighbor` skin.
    pub skin: Option<f64>,
    /// The engine state.
    pub state: FullState,
    /// The `pair_style` line, then the `pair_coeff` lines, as words.
    pub pair: Vec<Vec<String>>,
    /// The fixes in definition order.
    pub fixes: Vec<SavedFix>,
    /// The latest values of output fixes (`f_ID`).
    pub fix_values: Vec<(String, Vec<f64>)>,
}

fn units_name(u: Units) -> &'static str {
    match u {
        Units::Lj => "lj",
        Units::Si => "si",
        Units::Cgs => "cgs",
        Units::Metal => "metal",
        Units::Real => "real",
        Units::Other => "other",
    }
}

fn units_of(s: &str) -> Option<Units> {
    Some(match s {
        "lj" => Units::Lj,
        "si" => Units::Si,
        "cgs" => Units::Cgs,
        "metal" => Units::Metal,
        "real" => Units::Real,
        "other" => Units::Other,
        _ => return None,
    })
}

/// A phase-change fix's state as numbers (every value is an integer below 2⁵³ or a float,
/// so the f64s hold it exactly): next step (−1: none), Park–Miller position, events, vapour
/// mass created, latent heat charged, then (id, heat) of each particle `model enthalpy` holds.
fn phase_change_state(s: &sph::fixes::phase_change::PhaseChangeState) -> Vec<f64> {
    let mut v = vec![
        s.next_step.map_or(-1.0, |n| n as f64),
        s.park as f64,
        s.events as f64,
        s.mass_created,
        s.latent,
    ];
    for (&id, &q) in &s.held {
        v.extend([id as f64, q]);
    }
    v
}

/// The state [`phase_change_state`] wrote.
pub fn set_phase_change_state(
    s: &mut sph::fixes::phase_change::PhaseChangeState,
    v: &[f64],
) -> bool {
    if v.len() < 5 || v.len().is_multiple_of(2) {
        return false;
    }
    let [next, park, events, mass, latent] = v[..5] else {
        return false;
    };
    s.held = v[5..].chunks(2).map(|c| (c[0] as u64, c[1])).collect();
    s.next_step = (next >= 0.0).then_some(next as u64);
    s.park = park as i64;
    s.events = events as u64;
    s.mass_created = mass;
    s.latent = latent;
    true
}

/// The fixes of the session as the file records them.
pub fn saved_fixes(sim: &Simulation, st: &State, hfixes: &[HostFix]) -> Vec<SavedFix> {
    st.fix_cmds
        .iter()
        .filter_map(|(id, words)| {
            if let Some(nf) = sim.fixes.iter().find(|f| &f.id == id) {
                let state = match &nf.fix {
                    Fix::DtReset { last_change, .. } => vec![*last_change as f64],
                    Fix::PhaseChange(pc) => phase_change_state(&pc.state),
                    _ => Vec::new(),
                };
                return Some(SavedFix {
                    id: id.clone(),
                    words: words.clone(),
                    engine: true,
                    state,
                });
            }
            let hf = hfixes.iter().find(|f| &f.id == id)?;
            Some(SavedFix {
                id: id.clone(),
                words: words.clone(),
                engine: false,
                state: hf.kind.state(),
            })
        })
        .collect()
}

/// Writes the whole session. `resumable`: the lists and forces are those of the last step.
pub fn write(
    w: &mut dyn Write,
    sim: &Simulation,
    st: &State,
    hfixes: &[HostFix],
    resumable: bool,
) -> io::Result<()> {
    let mut s = sim.full_state();
    if !resumable {
        s.resume = None;
    }
    let p = &s.particles;
    let n = p.n_local();
    format::write_header(w)?;
    let mut o = Out::default();
    o.u64(n as u64);
    o.u64(s.step);
    o.f64(s.time);
    o.f64(s.dt);
    o.str(units_name(st.units));
    o.str(match st.atom_style {
        Some(a) if a.per_type_mass() == s.per_type_mass => a.name(),
        _ if s.per_type_mass => AtomStyle::Meso.name(),
        _ => AtomStyle::Multiphase.name(),
    });
    o.u64(s.next_id);
    o.u64(s.rebuilds);
    o.opt_f64(st.skin);
    o.opt_f64(s.neighbor.skin);
    o.u32(s.neighbor.sort_every);
    let sched = s.neighbor.schedule;
    o.u8(sched.is_some() as u8);
    let sc = sched.unwrap_or(Schedule {
        every: 0,
        delay: 0,
        check: false,
    });
    o.u64(sc.every);
    o.u64(sc.delay);
    o.u8(sc.check as u8);
    o.u64(s.built_ago);
    o.u64(s.snapshot_every);
    o.u8(s.fused_enabled as u8);
    format::write_section(w, "header", &o)?;

    let mut o = Out::default();
    let d = &s.domain;
    o.u32(d.dim as u32);
    for a in 0..3 {
        o.f64(d.lo[a]);
        o.f64(d.hi[a]);
        o.u8(d.boundary[a].letter() as u8);
        o.f64(d.shrink_margin[a]);
    }
    o.u32(s.ntypes);
    for m in &s.type_mass[1..] {
        o.opt_f64(*m);
    }
    format::write_section(w, "box", &o)?;

    let mut o = Out::default();
    o.strs(&s.groups);
    format::write_section(w, "groups", &o)?;

    let vec3 = |v: &[DVec3]| {
        let mut o = Out::with_capacity(24 * v.len());
        v.iter().for_each(|x| (0..3).for_each(|a| o.f64(x[a])));
        o
    };
    let scalar = |v: &[f64]| {
        let mut o = Out::with_capacity(8 * v.len());
        v.iter().for_each(|&x| o.f64(x));
        o
    };
    for (tag, v) in [
        ("x", &p.x),
        ("v", &p.v),
        ("vest", &p.vest),
        ("f", &p.f),
        ("colour", &p.colour),
    ] {
        format::write_section(w, tag, &vec3(v))?;
    }
    for (tag, v) in [
        ("rho", &p.rho),
        ("drho", &p.drho),
        ("e", &p.e),
        ("de", &p.de),
        ("cv", &p.cv),
        ("mass", &p.mass),
    ] {
        format::write_section(w, tag, &scalar(v))?;
    }
    let mut o = Out::with_capacity(4 * n);
    p.kind.iter().for_each(|&k| o.u32(k));
    format::write_section(w, "type", &o)?;
    let mut o = Out::with_capacity(8 * n);
    p.id.iter().for_each(|&k| o.u64(k));
    format::write_section(w, "id", &o)?;
    let mut o = Out::with_capacity(4 * n);
    p.mask.iter().for_each(|&k| o.u32(k));
    format::write_section(w, "mask", &o)?;
    let mut o = Out::with_capacity(12 * n);
    p.image
        .iter()
        .for_each(|i| i.iter().for_each(|&k| o.i32(k)));
    format::write_section(w, "image", &o)?;
    let mut o = Out::with_capacity(40 * n);
    for wp in &p.wall {
        (0..3).for_each(|a| o.f64(wp.normal[a]));
        o.f64(wp.depth);
        o.f64(wp.curvature);
    }
    format::write_section(w, "wall", &o)?;

    let rows = s.resume.as_ref().map_or(0, |r| r.rows.len());
    let mut o = Out::with_capacity(28 * n + 4 * rows + 32);
    match &s.resume {
        Some(r) => {
            o.u8(1);
            o.u8(r.zero_drho as u8);
            o.u8(r.zero_de as u8);
            o.u8(r.virial.is_some() as u8);
            (0..3).for_each(|a| o.f64(r.virial.unwrap_or_default()[a]));
            r.x_built
                .iter()
                .for_each(|x| (0..3).for_each(|a| o.f64(x[a])));
            o.u64(r.offsets.len() as u64);
            r.offsets.iter().for_each(|&k| o.u32(k));
            o.u64(r.rows.len() as u64);
            r.rows.iter().for_each(|&k| o.u32(k));
        }
        None => o.u8(0),
    }
    format::write_section(w, "lists", &o)?;

    let mut o = Out::default();
    o.u64(st.pair_cmds.len() as u64);
    st.pair_cmds.iter().for_each(|c| o.strs(c));
    format::write_section(w, "pair", &o)?;

    let mut o = Out::default();
    let fixes = saved_fixes(sim, st, hfixes);
    o.u64(fixes.len() as u64);
    for f in &fixes {
        o.str(&f.id);
        o.strs(&f.words);
        o.u8(f.engine as u8);
        o.f64s(&f.state);
    }
    let values = st.fix_values.borrow();
    let mut keys: Vec<&String> = values.keys().collect();
    keys.sort();
    o.u64(keys.len() as u64);
    for k in keys {
        o.str(k);
        o.f64s(&values[k]);
    }
    format::write_section(w, "fixes", &o)?;
    format::write_section(w, "end", &Out::default())
}

/// Reads a whole restart file of `size` bytes; the error names the section at fault.
pub fn read(r: &mut dyn Read, size: u64) -> Result<Saved, String> {
    format::read_header(r)?;
    let mut left = size.saturating_sub(24);
    let left = &mut left;
    let mut h = format::read_section(r, "header", left)?;
    let n = h.u64()?;
    let step = h.u64()?;
    let time = h.f64()?;
    let dt = h.f64()?;
    let units_s = h.str()?;
    let units = units_of(&units_s).ok_or_else(|| h.bad(format!("unknown units '{units_s}'")))?;
    let style_s = h.str()?;
    let atom_style = match style_s.as_str() {
        "meso" => AtomStyle::Meso,
        "meso/multiphase" => AtomStyle::Multiphase,
        "sph" => AtomStyle::Sph,
        o => return Err(h.bad(format!("unknown atom style '{o}'"))),
    };
    let next_id = h.u64()?;
    let rebuilds = h.u64()?;
    let skin = h.opt_f64()?;
    let engine_skin = h.opt_f64()?;
    let sort_every = h.u32()?;
    let has_schedule = h.bool()?;
    let schedule = Schedule {
        every: h.u64()?,
        delay: h.u64()?,
        check: h.bool()?,
    };
    let schedule = has_schedule.then_some(schedule);
    let built_ago = h.u64()?;
    let snapshot_every = h.u64()?;
    let fused_enabled = h.bool()?;
    h.done()?;
    // every per-particle section must hold n values: n itself is bounded by the file size
    if n.saturating_mul(8) > *left {
        return Err(h.bad(format!(
            "{n} particles cannot fit in the {left} bytes that follow"
        )));
    }
    let n = n as usize;

    let mut b = format::read_section(r, "box", left)?;
    let dim = b.u32()? as usize;
    if !(2..=3).contains(&dim) {
        return Err(b.bad(format!("dimension {dim}")));
    }
    let (mut lo, mut hi) = (DVec3::ZERO, DVec3::ZERO);
    let mut boundary = [Boundary::Periodic; 3];
    let mut margin = DVec3::ZERO;
    for a in 0..3 {
        lo[a] = b.f64()?;
        hi[a] = b.f64()?;
        boundary[a] = match b.u8()? {
            b'p' => Boundary::Periodic,
            b'f' => Boundary::Fixed,
            b's' => Boundary::Shrink,
            c => return Err(b.bad(format!("unknown boundary letter {c}"))),
        };
        margin[a] = b.f64()?;
    }
    let ntypes = b.u32()?;
    if ntypes as u64 > n as u64 + 1_000_000 {
        return Err(b.bad(format!("{ntypes} atom types")));
    }
    let mut type_mass = vec![None];
    for _ in 0..ntypes {
        type_mass.push(b.opt_f64()?);
    }
    b.done()?;

    let mut g = format::read_section(r, "groups", left)?;
    let groups = g.strs()?;
    if groups.first().map(|s| s.as_str()) != Some("all") || groups.len() > 32 {
        return Err(g.bad("the groups do not start with 'all' or are more than 32"));
    }
    g.done()?;

    let mut vec3 = |tag: &str, left: &mut u64| -> Result<Vec<DVec3>, String> {
        let mut s = format::read_section(r, tag, left)?;
        let v = (0..n)
            .map(|_| Ok(DVec3::new(s.f64()?, s.f64()?, s.f64()?)))
            .collect::<Result<Vec<_>, String>>()?;
        s.done()?;
        Ok(v)
    };
    let x = vec3("x", left)?;
    let v = vec3("v", left)?;
    let vest = vec3("vest", left)?;
    let f = vec3("f", left)?;
    let colour = vec3("colour", left)?;
    let mut scalar = |tag: &str, left: &mut u64| -> Result<Vec<f64>, String> {
        let mut s = format::read_section(r, tag, left)?;
        let v = (0..n)
            .map(|_| s.f64())
            .collect::<Result<Vec<_>, String>>()?;
        s.done()?;
        Ok(v)
    };
    let rho = scalar("rho", left)?;
    let drho = scalar("drho", left)?;
    let e = scalar("e", left)?;
    let de = scalar("de", left)?;
    let cv = scalar("cv", left)?;
    let mass = scalar("mass", left)?;
    let mut s = format::read_section(r, "type", left)?;
    let kind = (0..n)
        .map(|_| s.u32())
        .collect::<Result<Vec<_>, String>>()?;
    s.done()?;
    if let Some(k) = kind.iter().find(|&&k| k == 0 || k > ntypes) {
        return Err(s.bad(format!("type {k} outside 1..{ntypes}")));
    }
    let mut s = format::read_section(r, "id", left)?;
    let id = (0..n)
        .map(|_| s.u64())
        .collect::<Result<Vec<_>, String>>()?;
    s.done()?;
    let mut s = format::read_section(r, "mask", left)?;
    let mask = (0..n)
        .map(|_| s.u32())
        .collect::<Result<Vec<_>, String>>()?;
    s.done()?;
    let mut s = format::read_section(r, "image", left)?;
    let image = (0..n)
        .map(|_| Ok([s.i32()?, s.i32()?, s.i32()?]))
        .collect::<Result<Vec<_>, String>>()?;
    s.done()?;
    let mut s = format::read_section(r, "wall", left)?;
    let wall = (0..n)
        .map(|_| {
            Ok(WallPoint {
                normal: DVec3::new(s.f64()?, s.f64()?, s.f64()?),
                depth: s.f64()?,
                curvature: s.f64()?,
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    s.done()?;

    let mut l = format::read_section(r, "lists", left)?;
    let resume = if l.bool()? {
        let zero_drho = l.bool()?;
        let zero_de = l.bool()?;
        let has_virial = l.bool()?;
        let w = DVec3::new(l.f64()?, l.f64()?, l.f64()?);
        let virial = has_virial.then_some(w);
        let x_built = (0..n)
            .map(|_| Ok(DVec3::new(l.f64()?, l.f64()?, l.f64()?)))
            .collect::<Result<Vec<_>, String>>()?;
        let k = l.count(4)?;
        if k != n + 1 {
            return Err(l.bad(format!("{k} row starts for {n} particles")));
        }
        let offsets = (0..k)
            .map(|_| l.u32())
            .collect::<Result<Vec<_>, String>>()?;
        let k = l.count(4)?;
        let rows = (0..k)
            .map(|_| l.u32())
            .collect::<Result<Vec<_>, String>>()?;
        Some(Resume {
            x_built,
            offsets,
            rows,
            zero_drho,
            zero_de,
            virial,
        })
    } else {
        None
    };
    l.done()?;

    let mut s = format::read_section(r, "pair", left)?;
    let np = s.count(8)?;
    let pair = (0..np)
        .map(|_| s.strs())
        .collect::<Result<Vec<_>, String>>()?;
    s.done()?;
    let mut s = format::read_section(r, "fixes", left)?;
    let nf = s.count(8)?;
    let mut fixes = Vec::new();
    for _ in 0..nf {
        fixes.push(SavedFix {
            id: s.str()?,
            words: s.strs()?,
            engine: s.bool()?,
            state: s.f64s()?,
        });
    }
    if fixes.iter().any(|f| f.words.len() < 4) {
        return Err(s.bad("a fix definition has fewer than 4 words"));
    }
    let nv = s.count(8)?;
    let fix_values = (0..nv)
        .map(|_| Ok((s.str()?, s.f64s()?)))
        .collect::<Result<Vec<_>, String>>()?;
    s.done()?;
    format::read_section(r, "end", left)?.done()?;
    if *left != 0 {
        return Err(format!("end: {left} bytes after the end section"));
    }

    let mut particles = Particles::new();
    for i in 0..n {
        particles.push(ParticleInit::new(x[i], kind[i], id[i]));
    }
    particles.x = x;
    particles.v = v;
    particles.vest = vest;
    particles.f = f;
    particles.colour = colour;
    particles.rho = rho;
    particles.drho = drho;
    particles.e = e;
    particles.de = de;
    particles.cv = cv;
    particles.mass = mass;
    particles.id = id;
    particles.mask = mask;
    particles.image = image;
    particles.wall = wall;
    Ok(Saved {
        units,
        atom_style,
        skin,
        state: FullState {
            domain: Domain {
                shrink_margin: margin,
                ..Domain::new(dim, lo, hi, boundary)
            },
            ntypes,
            per_type_mass: atom_style == AtomStyle::Meso,
            type_mass,
            groups,
            particles,
            dt,
            step,
            time,
            next_id,
            rebuilds,
            neighbor: NeighborSettings {
                skin: engine_skin,
                sort_every,
                schedule,
            },
            built_ago,
            snapshot_every,
            fused_enabled,
            resume,
        },
        pair,
        fixes,
        fix_values,
    })
}
