//! Values for formulas and output: thermo keywords, computes, fix values, per-atom fields,
//! single atoms and group functions. A [`Ctx`] reads a [`Data`] view of the engine state, so
//! it works both between commands and inside a step (where the engine only lends a view).

use super::compute::{Compute, Kind as CKind};
use super::State;
use lmp_script::{Command, Interpreter, RefKind, Result, ScriptError, Style, Value};
use sph::groups::Groups;
use sph::{Domain, Fix, NamedFix, Particles, Simulation};

/// A read-only view of what formulas may ask about.
#[derive(Clone, Copy)]
pub struct Data<'a> {
    /// Particles (owned first).
    pub p: &'a Particles,
    /// The box.
    pub domain: &'a Domain,
    /// Step.
    pub step: u64,
    /// Simulated time.
    pub time: f64,
    /// Time step.
    pub dt: f64,
    /// Groups.
    pub groups: &'a Groups,
    /// Engine fixes (for `f_ID` of dt/reset).
    pub fixes: &'a [NamedFix],
    /// Per-type masses.
    pub type_mass: &'a [Option<f64>],
    /// atom_style meso.
    pub per_type_mass: bool,
}

impl<'a> Data<'a> {
    /// The view of a whole simulation.
    pub fn from_sim(s: &'a Simulation) -> Self {
        Data {
            p: &s.particles,
            domain: &s.domain,
            step: s.step,
            time: s.time,
            dt: s.dt,
            groups: &s.groups,
            fixes: &s.fixes,
            type_mass: &s.type_mass,
            per_type_mass: s.per_type_mass,
        }
    }

    /// Owned particles.
    pub fn n(&self) -> usize {
        self.p.n_local()
    }

    /// Mass of particle `i` (per type for atom_style meso).
    pub fn mass(&self, i: usize) -> f64 {
        if self.per_type_mass {
            self.type_mass
                .get(self.p.kind[i] as usize)
                .copied()
                .flatten()
                .unwrap_or(0.0)
        } else {
            self.p.mass[i]
        }
    }

    /// Unwrapped position of particle `i`.
    pub fn unwrapped(&self, i: usize) -> [f64; 3] {
        let l = self.domain.length();
        let x = self.p.x[i];
        let im = self.p.image[i];
        [
            x.x + im[0] as f64 * l.x,
            x.y + im[1] as f64 * l.y,
            x.z + im[2] as f64 * l.z,
        ]
    }

    /// A per-atom field by name (the names atom-style formulas and dumps use).
    pub fn field(&self, name: &str) -> Option<Vec<f64>> {
        let n = self.n();
        let p = self.p;
        let lo = self.domain.lo;
        let len = self.domain.length();
        let v: Vec<f64> = match name {
            "id" => p.id[..n].iter().map(|&x| x as f64).collect(),
            "type" => p.kind[..n].iter().map(|&x| x as f64).collect(),
            "mass" => (0..n).map(|i| self.mass(i)).collect(),
            "x" | "y" | "z" => {
                let a = axis(name);
                p.x[..n].iter().map(|x| x[a]).collect()
            }
            "xs" | "ys" | "zs" => {
                let a = axis(&name[..1]);
                p.x[..n].iter().map(|x| (x[a] - lo[a]) / len[a]).collect()
            }
            "xu" | "yu" | "zu" => {
                let a = axis(&name[..1]);
                (0..n).map(|i| self.unwrapped(i)[a]).collect()
            }
            "ix" | "iy" | "iz" => {
                let a = axis(&name[1..]);
                p.image[..n].iter().map(|m| m[a] as f64).collect()
            }
            "vx" | "vy" | "vz" => {
                let a = axis(&name[1..]);
                p.v[..n].iter().map(|x| x[a]).collect()
            }
            "fx" | "fy" | "fz" => {
                let a = axis(&name[1..]);
                p.f[..n].iter().map(|x| x[a]).collect()
            }
            "rho" => p.rho[..n].to_vec(),
            "drho" => p.drho[..n].to_vec(),
            "e" => p.e[..n].to_vec(),
            "de" => p.de[..n].to_vec(),
            "cv" => p.cv[..n].to_vec(),
            "q" | "mol" | "radius" => vec![0.0; n],
            _ => return None,
        };
        Some(v)
    }

    /// Mask of group `name`.
    pub fn group_mask(&self, name: &str) -> std::result::Result<u32, String> {
        self.groups
            .mask(name)
            .ok_or_else(|| format!("group '{name}' does not exist"))
    }

    /// Kinetic energy Σ ½ m v² of a group.
    pub fn kinetic(&self, mask: u32) -> f64 {
        (0..self.n())
            .filter(|&i| self.p.mask[i] & mask != 0)
            .map(|i| 0.5 * self.mass(i) * self.p.v[i].length_squared())
            .sum()
    }

    /// Number of particles in a group.
    pub fn count(&self, mask: u32) -> usize {
        (0..self.n())
            .filter(|&i| self.p.mask[i] & mask != 0)
            .count()
    }
}

fn axis(s: &str) -> usize {
    match s {
        "x" => 0,
        "y" => 1,
        _ => 2,
    }
}

/// Formula context: a view of the engine state plus the session state.
pub struct Ctx<'a> {
    /// The engine view; `None` before the box exists.
    pub data: Option<Data<'a>>,
    /// Session state (computes, fix values, units).
    pub st: &'a State,
}

fn no_box() -> ScriptError {
    ScriptError::new("variable evaluation before the simulation box is defined")
}

impl<'a> Ctx<'a> {
    /// The data view or an error.
    pub fn d(&self) -> Result<Data<'a>> {
        self.data.ok_or_else(no_box)
    }

    /// Temperature of a group: 2 KE / (dof k_B), dof = dim (N − 1).
    pub fn temperature(&self, mask: u32) -> Result<f64> {
        let d = self.d()?;
        let n = d.count(mask) as f64;
        let dim = d.domain.dim as f64;
        let dof = dim * n - dim;
        if dof <= 0.0 {
            return Ok(0.0);
        }
        Ok(2.0 * d.kinetic(mask) / (dof * self.st.units.boltz()))
    }

    /// Values of a per-atom compute (0 outside its group).
    pub fn peratom(&mut self, _interp: &mut Interpreter, c: &Compute) -> Result<Vec<f64>> {
        let d = self.d()?;
        let n = d.n();
        let p = d.p;
        let sel = |i: usize| p.mask[i] & c.group != 0;
        let v: Vec<f64> = match &c.kind {
            CKind::Rho => (0..n)
                .map(|i| if sel(i) { p.rho[i] } else { 0.0 })
                .collect(),
            CKind::E => (0..n).map(|i| if sel(i) { p.e[i] } else { 0.0 }).collect(),
            CKind::De => (0..n).map(|i| if sel(i) { p.de[i] } else { 0.0 }).collect(),
            CKind::T => (0..n)
                .map(|i| {
                    if sel(i) && p.cv[i] > 0.0 {
                        p.e[i] / p.cv[i]
                    } else {
                        0.0
                    }
                })
                .collect(),
            CKind::ColourGradient => (0..n)
                .map(|i| {
                    if !sel(i) {
                        return 0.0;
                    }
                    let g = p.colour[i];
                    if d.domain.dim == 2 {
                        (g.x * g.x + g.y * g.y).sqrt()
                    } else {
                        g.length()
                    }
                })
                .collect(),
            CKind::KeAtom => (0..n)
                .map(|i| {
                    if sel(i) {
                        0.5 * d.mass(i) * p.v[i].length_squared()
                    } else {
                        0.0
                    }
                })
                .collect(),
            _ => {
                return Err(ScriptError::new(format!(
                    "compute '{}' is not a per-atom compute",
                    c.id
                )))
            }
        };
        Ok(v)
    }

    /// Global values of a compute: its scalar (`None` index) or its vector.
    pub fn global(&mut self, interp: &mut Interpreter, c: &Compute) -> Result<Vec<f64>> {
        let d = self.d()?;
        let n = d.n();
        let sel: Vec<usize> = (0..n).filter(|&i| d.p.mask[i] & c.group != 0).collect();
        match &c.kind {
            CKind::Ke => Ok(vec![d.kinetic(c.group)]),
            CKind::Temp => Ok(vec![self.temperature(c.group)?]),
            CKind::Com => {
                let (mut m, mut s) = (0.0, [0.0; 3]);
                for &i in &sel {
                    let mi = d.mass(i);
                    let u = d.unwrapped(i);
                    m += mi;
                    for a in 0..3 {
                        s[a] += mi * u[a];
                    }
                }
                Ok(s.iter()
                    .map(|x| if m > 0.0 { x / m } else { 0.0 })
                    .collect())
            }
            CKind::Gyration => {
                let (mut m, mut s) = (0.0, [0.0; 3]);
                for &i in &sel {
                    let mi = d.mass(i);
                    let u = d.unwrapped(i);
                    m += mi;
                    for a in 0..3 {
                        s[a] += mi * u[a];
                    }
                }
                if m <= 0.0 {
                    return Ok(vec![0.0; 7]);
                }
                let c0 = [s[0] / m, s[1] / m, s[2] / m];
                let mut t = [0.0; 6];
                for &i in &sel {
                    let mi = d.mass(i);
                    let u = d.unwrapped(i);
                    let r = [u[0] - c0[0], u[1] - c0[1], u[2] - c0[2]];
                    t[0] += mi * r[0] * r[0];
                    t[1] += mi * r[1] * r[1];
                    t[2] += mi * r[2] * r[2];
                    t[3] += mi * r[0] * r[1];
                    t[4] += mi * r[0] * r[2];
                    t[5] += mi * r[1] * r[2];
                }
                let rg = ((t[0] + t[1] + t[2]) / m).sqrt();
                // the 2014 LAMMPS of the reference stores square roots of the mass-weighted
                // second moments in the vector (NaN where a moment is negative)
                let mut v = vec![rg];
                v.extend(t.iter().map(|x| (x / m).sqrt()));
                Ok(v)
            }
            CKind::ContactAngle { droplet, wall, top } => {
                use meniscus_analysis::contact_angle::{
                    contact_angle, ContactAngleParams, WallSide, WallSurface,
                };
                let x: Vec<f64> = sel.iter().map(|&i| d.p.x[i].x).collect();
                let y: Vec<f64> = sel.iter().map(|&i| d.p.x[i].y).collect();
                let types: Vec<i64> = sel.iter().map(|&i| d.p.kind[i] as i64).collect();
                let len = d.domain.length();
                // the mean particle spacing of the box (lattice runs: dx)
                let dx = (len.x * len.y / n.max(1) as f64).sqrt();
                let mut prm = ContactAngleParams::new(*droplet, dx, WallSurface::FromWallParticles);
                prm.wall_type = Some(*wall);
                if *top {
                    prm.side = WallSide::Top;
                }
                match contact_angle(&x, &y, &types, &prm) {
                    Ok(r) => Ok(vec![
                        r.theta_fit_deg,
                        r.theta_fit_deg,
                        r.theta_cap_deg,
                        r.radius,
                        r.base_width,
                        r.height,
                    ]),
                    // no droplet shape to measure (e.g. before it formed): NaN, as LAMMPS does for undefined values
                    Err(_) => Ok(vec![f64::NAN; 6]),
                }
            }
            CKind::Reduce { mode, inputs } => {
                let mut out = Vec::with_capacity(inputs.len());
                for inp in inputs {
                    let vals = self.reduce_input(interp, inp)?;
                    let it = sel.iter().map(|&i| vals.get(i).copied().unwrap_or(0.0));
                    let r = match mode.as_str() {
                        "sum" => it.sum(),
                        "min" => it.fold(f64::INFINITY, f64::min),
                        "max" => it.fold(f64::NEG_INFINITY, f64::max),
                        _ => {
                            let s: f64 = it.sum();
                            if sel.is_empty() {
                                0.0
                            } else {
                                s / sel.len() as f64
                            }
                        }
                    };
                    out.push(r);
                }
                Ok(out)
            }
            _ => Err(ScriptError::new(format!(
                "compute '{}' is per-atom: use c_{}[ID] for one atom",
                c.id, c.id
            ))),
        }
    }

    fn reduce_input(&mut self, interp: &mut Interpreter, inp: &str) -> Result<Vec<f64>> {
        if let Some(v) = inp.strip_prefix("v_") {
            return interp.atom_variable(v, self);
        }
        if let Some(id) = inp.strip_prefix("c_") {
            let st = self.st;
            let c = st
                .compute(id)
                .ok_or_else(|| ScriptError::new(format!("compute '{id}' does not exist")))?;
            return self.peratom(interp, c);
        }
        self.d()?
            .field(inp)
            .ok_or_else(|| ScriptError::new(format!("compute reduce: unknown input '{inp}'")))
    }

    /// A thermo keyword, or `v_`, `c_`, `f_` reference as thermo_style writes them.
    pub fn thermo_value(&mut self, interp: &mut Interpreter, kw: &str) -> Result<f64> {
        if let Some(v) = kw.strip_prefix("v_") {
            return interp.equal_variable(v, self);
        }
        for (prefix, kind) in [("c_", RefKind::Compute), ("f_", RefKind::Fix)] {
            if let Some(rest) = kw.strip_prefix(prefix) {
                let (id, idx) = split_index(rest)?;
                let v = match kind {
                    RefKind::Compute => self.compute_ref(interp, id, &idx, Style::Equal)?,
                    RefKind::Fix => self.fix_ref(interp, id, &idx)?,
                };
                return match v {
                    Value::Scalar(x) => Ok(x),
                    Value::PerAtom(_) => {
                        Err(ScriptError::new(format!("thermo keyword {kw} is per-atom")))
                    }
                };
            }
        }
        self.keyword(kw)
    }

    fn keyword(&self, kw: &str) -> Result<f64> {
        let d = self.d()?;
        let l = d.domain.length();
        let vol = d.domain.volume();
        let ke = d.kinetic(1);
        Ok(match kw {
            "step" => d.step as f64,
            "elapsed" | "elaps" => d.step.saturating_sub(self.st.run_start_step) as f64,
            "dt" => d.dt,
            "time" => d.time,
            "cpu" => self.st.run_start.elapsed().as_secs_f64(),
            "atoms" => d.n() as f64,
            "temp" => self.temperature(1)?,
            "ke" => ke,
            "pe" | "evdwl" | "ecoul" | "epair" | "emol" | "elong" | "etail" | "ebond"
            | "eangle" | "edihed" | "eimp" => 0.0,
            "etotal" | "enthalpy" => ke,
            "press" => {
                let dim = d.domain.dim as f64;
                // kinetic part only: the SPH pair styles tally no virial here
                2.0 * ke / (dim * vol)
            }
            "vol" => vol,
            "lx" => l.x,
            "ly" => l.y,
            "lz" => l.z,
            "xlo" => d.domain.lo.x,
            "xhi" => d.domain.hi.x,
            "ylo" => d.domain.lo.y,
            "yhi" => d.domain.hi.y,
            "zlo" => d.domain.lo.z,
            "zhi" => d.domain.hi.z,
            "density" => (0..d.n()).map(|i| d.mass(i)).sum::<f64>() / vol,
            "xlat" => self.st.lattice_spacing()[0],
            "ylat" => self.st.lattice_spacing()[1],
            "zlat" => self.st.lattice_spacing()[2],
            _ => return Err(ScriptError::new(format!("unknown thermo keyword '{kw}'"))),
        })
    }

    /// Whether a thermo keyword is extensive (divided by the atom count with `norm yes`).
    pub fn extensive(&self, kw: &str) -> bool {
        if let Some(rest) = kw.strip_prefix("c_") {
            let id = rest.split('[').next().unwrap_or(rest);
            return self.st.compute(id).is_some_and(|c| c.extensive());
        }
        matches!(
            kw,
            "ke" | "pe" | "etotal" | "enthalpy" | "evdwl" | "ecoul" | "epair" | "emol" | "elong"
        )
    }

    fn compute_ref(
        &mut self,
        interp: &mut Interpreter,
        id: &str,
        index: &[usize],
        style: Style,
    ) -> Result<Value> {
        let st = self.st;
        let c = st
            .compute(id)
            .ok_or_else(|| ScriptError::new(format!("compute '{id}' does not exist")))?;
        if c.is_peratom() {
            let v = self.peratom(interp, c)?;
            return match (index, style) {
                ([], Style::Atom) => Ok(Value::PerAtom(v)),
                ([], Style::Equal) => Err(ScriptError::new(format!(
                    "compute '{id}' is per-atom: use c_{id}[ID] for the atom with that ID"
                ))),
                ([k], _) => {
                    let d = self.d()?;
                    let i = d.p.index_of_id(*k as u64).ok_or_else(|| {
                        ScriptError::new(format!("c_{id}[{k}]: there is no atom with ID {k}"))
                    })?;
                    Ok(Value::Scalar(v[i]))
                }
                _ => Err(ScriptError::new(format!("c_{id}: too many indices"))),
            };
        }
        let v = self.global(interp, c)?;
        match index {
            [] => {
                if c.has_scalar() {
                    Ok(Value::Scalar(v[0]))
                } else {
                    Err(ScriptError::new(format!(
                        "compute '{id}' gives a vector: use c_{id}[I]"
                    )))
                }
            }
            [k] => {
                let off = if c.has_scalar() && c.vector_len() > 0 {
                    1
                } else {
                    0
                };
                let len = c.vector_len();
                if *k == 0 || *k > len {
                    return Err(ScriptError::new(format!(
                        "c_{id}[{k}]: index out of range 1..{len}"
                    )));
                }
                Ok(Value::Scalar(v[off + k - 1]))
            }
            _ => Err(ScriptError::new(format!("c_{id}: too many indices"))),
        }
    }

    fn fix_ref(&mut self, _interp: &mut Interpreter, id: &str, index: &[usize]) -> Result<Value> {
        if let Some(v) = self.st.fix_values.borrow().get(id) {
            return match index {
                [] if v.len() == 1 => Ok(Value::Scalar(v[0])),
                [] => Err(ScriptError::new(format!(
                    "fix '{id}' gives a vector: use f_{id}[I]"
                ))),
                [k] if *k >= 1 && *k <= v.len() => Ok(Value::Scalar(v[k - 1])),
                _ => Err(ScriptError::new(format!("f_{id}: index out of range"))),
            };
        }
        if self.st.hfixes.iter().any(|f| f.id == id) {
            return Err(ScriptError::new(format!(
                "fix '{id}' has not produced a value yet"
            )));
        }
        let d = self.d()?;
        match d.fixes.iter().find(|f| f.id == id) {
            Some(NamedFix {
                fix: Fix::DtReset { last_change, .. },
                ..
            }) if index.is_empty() => Ok(Value::Scalar(*last_change as f64)),
            Some(_) => Err(ScriptError::new(format!(
                "fix '{id}' has no value to use in a formula"
            ))),
            None => Err(ScriptError::new(format!("fix '{id}' does not exist"))),
        }
    }
}

/// `name[3]` → ("name", [3]).
pub fn split_index(s: &str) -> Result<(&str, Vec<usize>)> {
    match s.find('[') {
        None => Ok((s, vec![])),
        Some(k) => {
            let inner = s[k + 1..].strip_suffix(']').unwrap_or(&s[k + 1..]);
            let i: usize = inner
                .parse()
                .map_err(|_| ScriptError::new(format!("bad index in '{s}'")))?;
            Ok((&s[..k], vec![i]))
        }
    }
}

impl lmp_script::Host for Ctx<'_> {
    fn execute(&mut self, _interp: &mut Interpreter, cmd: &Command) -> Result<()> {
        Err(ScriptError::at(
            cmd.loc(),
            format!(
                "{}: commands cannot run inside a formula or an output string",
                cmd.name()
            ),
        ))
    }

    fn thermo(&mut self, _interp: &mut Interpreter, keyword: &str) -> Result<f64> {
        self.keyword(keyword)
    }

    fn compute(
        &mut self,
        interp: &mut Interpreter,
        id: &str,
        index: &[usize],
        style: Style,
    ) -> Result<Value> {
        self.compute_ref(interp, id, index, style)
    }

    fn fix(
        &mut self,
        interp: &mut Interpreter,
        id: &str,
        index: &[usize],
        _style: Style,
    ) -> Result<Value> {
        self.fix_ref(interp, id, index)
    }

    fn global_vector(
        &mut self,
        interp: &mut Interpreter,
        kind: RefKind,
        id: &str,
    ) -> Result<Vec<f64>> {
        match kind {
            RefKind::Compute => {
                let st = self.st;
                let c = st
                    .compute(id)
                    .ok_or_else(|| ScriptError::new(format!("compute '{id}' does not exist")))?;
                if c.is_peratom() {
                    return self.peratom(interp, c);
                }
                let v = self.global(interp, c)?;
                let off = if c.has_scalar() && c.vector_len() > 0 {
                    1
                } else {
                    0
                };
                Ok(v[off..].to_vec())
            }
            RefKind::Fix => self
                .st
                .fix_values
                .borrow()
                .get(id)
                .cloned()
                .ok_or_else(|| ScriptError::new(format!("fix '{id}' has no global vector"))),
        }
    }

    fn atom_value(&mut self, _interp: &mut Interpreter, field: &str, atom_id: i64) -> Result<f64> {
        let d = self.d()?;
        let v = d
            .field(field)
            .ok_or_else(|| ScriptError::new(format!("unknown atom value '{field}'")))?;
        let i = d.p.index_of_id(atom_id as u64).ok_or_else(|| {
            ScriptError::new(format!(
                "{field}[{atom_id}]: there is no atom with ID {atom_id}"
            ))
        })?;
        Ok(v[i])
    }

    fn atom_vector(&mut self, _interp: &mut Interpreter, field: &str) -> Result<Vec<f64>> {
        self.d()?
            .field(field)
            .ok_or_else(|| ScriptError::new(format!("unknown per-atom value '{field}'")))
    }

    fn group_function(
        &mut self,
        _interp: &mut Interpreter,
        name: &str,
        args: &[&str],
    ) -> Result<f64> {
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

    fn natoms_local(&mut self) -> usize {
        self.data.map_or(0, |d| d.n())
    }
}
