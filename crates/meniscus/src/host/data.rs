//! `read_data` and `write_data` in the meniscus data format (documented in
//! docs/commands.md): what is written can be read back, for both atom styles.

use super::{AtomStyle, Meniscus};
use lmp_script::{Command, Result, ScriptError};
use sph::{DVec3, Domain, ParticleInit, Particles};
use std::fmt::Write as _;

/// Dispatches read_data and write_data.
pub fn execute(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(1, usize::MAX)?;
    let path = cmd.words[1].text.clone();
    if cmd.name() == "write_data" {
        for (k, w) in cmd.words.iter().enumerate().skip(2) {
            if !matches!(w.text.as_str(), "nocoeff" | "nofix" | "nolabelmap") {
                return Err(cmd.error_at(
                    k - 1,
                    format!("write_data: keyword '{}' is not supported", w.text),
                ));
            }
        }
        super::util::check_write(m.st.safe, cmd, 0, &path)?;
        let sim = super::need_sim(&mut m.sim, cmd)?;
        let style = match m.st.atom_style {
            Some(s) if s.per_type_mass() == sim.per_type_mass => s,
            _ if sim.per_type_mass => AtomStyle::Meso,
            _ => AtomStyle::Multiphase,
        };
        let text = format_data(
            &sim.particles,
            &sim.domain,
            sim.ntypes,
            style,
            &sim.type_mass,
            sim.step,
        );
        // one process writes (between runs every process holds the whole system)
        if super::parallel::rank() == 0 {
            std::fs::write(&path, text)
                .map_err(|e| cmd.error_at(0, format!("write_data: cannot write '{path}': {e}")))?;
        }
        return Ok(());
    }
    if cmd.words.len() > 2 {
        return Err(cmd.error_at(
            1,
            format!(
                "read_data: keyword '{}' is not supported",
                cmd.words[2].text
            ),
        ));
    }
    if m.sim.is_some() {
        return Err(ScriptError::at(
            cmd.loc(),
            "read_data command after the simulation box is defined",
        ));
    }
    let text = std::fs::read_to_string(&path)
        .map_err(|e| cmd.error_at(0, format!("read_data: cannot open '{path}': {e}")))?;
    let style = m.st.atom_style.ok_or_else(|| {
        cmd.error_at(0, "read_data: set atom_style meso or meso/multiphase first")
    })?;
    let (natoms, ntypes) = header_counts(&text);
    if let Some(n) = ntypes {
        super::guard::check_types(cmd, n)?;
    }
    if let Some(n) = natoms {
        super::guard::check_particles(cmd, n, 0, m.st.dim)?;
    }
    let parsed = parse_data(&text, style)
        .map_err(|e| cmd.error_at(0, format!("read_data '{path}': {e}")))?;
    super::setup::make_sim(m, cmd, parsed.lo, parsed.hi, parsed.ntypes, style)?;
    let sim = m.sim.as_mut().expect("made");
    for (t, mass) in parsed.masses {
        if t >= 1 && t <= sim.ntypes {
            sim.type_mass[t as usize] = Some(mass);
        }
    }
    let n = parsed.atoms.len();
    for (p, img) in parsed.atoms {
        sim.add_particle(p).map_err(|e| super::engine_err(cmd, e))?;
        let k = sim.particles.n_local() - 1;
        sim.particles.image[k] = img;
    }
    for (id, v) in parsed.velocities {
        if let Some(i) = sim.particles.index_of_id(id) {
            sim.particles.v[i] = v;
        }
    }
    interp_note(n);
    Ok(())
}

fn interp_note(_n: usize) {}

/// The data-file text of a state.
pub fn format_data(
    p: &Particles,
    d: &Domain,
    ntypes: u32,
    style: AtomStyle,
    type_mass: &[Option<f64>],
    step: u64,
) -> String {
    let n = p.n_local();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "meniscus data file (atom_style {}), step {step}\n",
        style.name()
    );
    let _ = writeln!(s, "{n} atoms\n{ntypes} atom types\n");
    for (a, name) in ["x", "y", "z"].iter().enumerate() {
        let _ = writeln!(s, "{:e} {:e} {name}lo {name}hi", d.lo[a], d.hi[a]);
    }
    if style.per_type_mass() && type_mass.iter().any(|m| m.is_some()) {
        s.push_str("\nMasses\n\n");
        for (t, m) in type_mass.iter().enumerate() {
            if let Some(m) = m {
                let _ = writeln!(s, "{t} {m:.17e}");
            }
        }
    }
    let _ = writeln!(s, "\nAtoms # {}\n", style.name());
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| p.id[i]);
    for &i in &order {
        let x = p.x[i];
        let im = p.image[i];
        let _ = match style {
            AtomStyle::Meso | AtomStyle::Sph => writeln!(
                s,
                "{} {} {:e} {:e} {:e} {:e} {:e} {:e} {} {} {}",
                p.id[i], p.kind[i], p.rho[i], p.e[i], p.cv[i], x.x, x.y, x.z, im[0], im[1], im[2]
            ),
            AtomStyle::Multiphase => writeln!(
                s,
                "{} {} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {} {} {}",
                p.id[i],
                p.kind[i],
                p.rho[i],
                p.mass[i],
                p.e[i],
                p.cv[i],
                x.x,
                x.y,
                x.z,
                im[0],
                im[1],
                im[2]
            ),
        };
    }
    s.push_str("\nVelocities\n\n");
    for &i in &order {
        let v = p.v[i];
        let _ = writeln!(s, "{} {:e} {:e} {:e}", p.id[i], v.x, v.y, v.z);
    }
    s
}

/// The header's `N atoms` and `N atom types`, read before the sections so that a file
/// asking for more than fits is refused before anything is allocated.
fn header_counts(text: &str) -> (Option<f64>, Option<f64>) {
    let (mut atoms, mut types) = (None, None);
    for line in text.lines().skip(1) {
        let line = line.split('#').next().unwrap_or("").trim();
        let w: Vec<&str> = line.split_whitespace().collect();
        match w.as_slice() {
            [n, "atoms"] => atoms = n.parse().ok(),
            [n, "atom", "types"] => types = n.parse().ok(),
            [name] if name.chars().next().is_some_and(|c| c.is_ascii_uppercase()) => break,
            _ => {}
        }
    }
    (atoms, types)
}

/// A parsed data file.
pub struct DataFile {
    /// Box.
    pub lo: DVec3,
    /// Box.
    pub hi: DVec3,
    /// Number of types.
    pub ntypes: u32,
    /// Masses section.
    pub masses: Vec<(u32, f64)>,
    /// Atoms with image flags.
    pub atoms: Vec<(ParticleInit, [i32; 3])>,
    /// Velocities by id.
    pub velocities: Vec<(u64, DVec3)>,
}

/// Parses a data file for `style`.
pub fn parse_data(text: &str, style: AtomStyle) -> std::result::Result<DataFile, String> {
    let mut lines = text.lines().enumerate().skip(1).peekable();
    let mut natoms = None;
    let mut ntypes = None;
    let mut lo = DVec3::ZERO;
    let mut hi = DVec3::ONE;
    let mut out = DataFile {
        lo,
        hi,
        ntypes: 0,
        masses: vec![],
        atoms: vec![],
        velocities: vec![],
    };
    let num = |s: &str, ln: usize| -> std::result::Result<f64, String> {
        s.parse::<f64>()
            .map_err(|_| format!("line {}: expected a number, found '{s}'", ln + 1))
    };
    let mut section: Option<String> = None;
    for (ln, raw) in lines.by_ref() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let w: Vec<&str> = line.split_whitespace().collect();
        if section.is_none() {
            match w.as_slice() {
                [n, "atoms"] => natoms = Some(num(n, ln)? as usize),
                [n, "atom", "types"] => ntypes = Some(num(n, ln)? as u32),
                [a, b, lo_name, _] if lo_name.ends_with("lo") => {
                    let k = match &lo_name[..1] {
                        "x" => 0,
                        "y" => 1,
                        _ => 2,
                    };
                    lo[k] = num(a, ln)?;
                    hi[k] = num(b, ln)?;
                }
                [_, "bonds" | "angles" | "dihedrals" | "impropers"] | [_, _, "types"] => {}
                [name] if matches!(*name, "Masses" | "Atoms" | "Velocities") => {
                    section = Some(name.to_string())
                }
                [name, ..] if name.chars().next().is_some_and(|c| c.is_ascii_uppercase()) => {
                    return Err(format!(
                        "line {}: section '{name}' is not supported",
                        ln + 1
                    ))
                }
                _ => return Err(format!("line {}: cannot read header line '{line}'", ln + 1)),
            }
            continue;
        }
        if matches!(w.as_slice(), [name] if matches!(*name, "Masses" | "Atoms" | "Velocities")) {
            section = Some(w[0].to_string());
            continue;
        }
        match section.as_deref() {
            Some("Masses") => {
                if w.len() != 2 {
                    return Err(format!("line {}: Masses lines are 'type mass'", ln + 1));
                }
                out.masses.push((num(w[0], ln)? as u32, num(w[1], ln)?));
            }
            Some("Atoms") => {
                let base = if style.per_type_mass() { 8 } else { 9 };
                if w.len() != base && w.len() != base + 3 {
                    return Err(format!(
                        "line {}: atom_style {} takes {} or {} columns ({}), found {}",
                        ln + 1,
                        style.name(),
                        base,
                        base + 3,
                        if style.per_type_mass() {
                            "id type rho e cv x y z [ix iy iz]"
                        } else {
                            "id type rho mass e cv x y z [ix iy iz]"
                        },
                        w.len()
                    ));
                }
                let v: Vec<f64> = w
                    .iter()
                    .map(|t| num(t, ln))
                    .collect::<std::result::Result<_, _>>()?;
                let (rho, mass, e, cv, x0) = if style.per_type_mass() {
                    (v[2], 0.0, v[3], v[4], 5)
                } else {
                    (v[2], v[3], v[4], v[5], 6)
                };
                let mut p = ParticleInit::new(
                    DVec3::new(v[x0], v[x0 + 1], v[x0 + 2]),
                    v[1] as u32,
                    v[0] as u64,
                );
                p.rho = rho;
                p.mass = mass;
                p.e = e;
                p.cv = cv;
                let img = if w.len() == base + 3 {
                    [v[base] as i32, v[base + 1] as i32, v[base + 2] as i32]
                } else {
                    [0; 3]
                };
                out.atoms.push((p, img));
            }
            Some("Velocities") => {
                if w.len() != 4 {
                    return Err(format!(
                        "line {}: Velocities lines are 'id vx vy vz'",
                        ln + 1
                    ));
                }
                out.velocities.push((
                    num(w[0], ln)? as u64,
                    DVec3::new(num(w[1], ln)?, num(w[2], ln)?, num(w[3], ln)?),
                ));
            }
            _ => {}
        }
    }
    let n = natoms.ok_or("the header has no 'N atoms' line")?;
    out.ntypes = ntypes.ok_or("the header has no 'N atom types' line")?;
    if out.atoms.len() != n {
        return Err(format!(
            "the header says {n} atoms, the Atoms section has {}",
            out.atoms.len()
        ));
    }
    out.lo = lo;
    out.hi = hi;
    let _ = lines.peek();
    Ok(out)
}
