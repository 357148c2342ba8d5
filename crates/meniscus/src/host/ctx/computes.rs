//! The values of computes: per-atom vectors, global scalars and vectors, `c_ID[I]`.

use super::Ctx;
use crate::host::compute::{Compute, Kind as CKind};
use lmp_script::{Interpreter, Result, ScriptError, Style, Value};

impl<'a> Ctx<'a> {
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

    pub(super) fn compute_ref(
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
}
