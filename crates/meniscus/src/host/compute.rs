//! `compute` and `uncompute`. Values are worked out on demand by [`super::ctx::Ctx`].

use super::{Meniscus, State};
use lmp_script::{Command, Result};

/// What a compute computes.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// `meso_rho/atom`.
    Rho,
    /// `meso_e/atom`.
    E,
    /// `meso_t/atom`: e/cv.
    T,
    /// `meso_de/atom`.
    De,
    /// `meso_colorgradient/atom`: |c| (x, y only in 2-D).
    ColourGradient,
    /// `ke/atom`.
    KeAtom,
    /// `gyration`: scalar Rg and the 6-vector of the 2014 reference (square roots).
    Gyration,
    /// `reduce MODE inputs...`.
    Reduce {
        /// sum min max ave.
        mode: String,
        /// `x`, `vx`, `c_ID`, `v_name`, ...
        inputs: Vec<String>,
    },
    /// `com`: 3-vector.
    Com,
    /// `ke`: scalar.
    Ke,
    /// `temp`: scalar.
    Temp,
    /// `contact/angle DROPLET_TYPE WALL_TYPE [top]` (meniscus): the contact angle of a 2-D
    /// sessile droplet (circle fit, degrees) as the scalar; the vector is θ_fit, θ_cap
    /// (2·atan(2H/W)), fitted radius, base width W, cap height H.
    ContactAngle {
        /// Droplet type.
        droplet: i64,
        /// Wall type.
        wall: i64,
        /// Droplet hanging from a wall above.
        top: bool,
    },
}

/// One compute.
#[derive(Clone, Debug)]
pub struct Compute {
    /// ID.
    pub id: String,
    /// Group mask.
    pub group: u32,
    /// What it computes.
    pub kind: Kind,
}

impl Compute {
    /// Per-atom compute.
    pub fn is_peratom(&self) -> bool {
        matches!(
            self.kind,
            Kind::Rho | Kind::E | Kind::T | Kind::De | Kind::ColourGradient | Kind::KeAtom
        )
    }

    /// Whether `c_ID` (no index) is a scalar.
    pub fn has_scalar(&self) -> bool {
        match &self.kind {
            Kind::Gyration | Kind::Ke | Kind::Temp | Kind::ContactAngle { .. } => true,
            Kind::Reduce { inputs, .. } => inputs.len() == 1,
            _ => false,
        }
    }

    /// Length of the global vector (0 if none).
    pub fn vector_len(&self) -> usize {
        match &self.kind {
            Kind::Gyration => 6,
            Kind::ContactAngle { .. } => 5,
            Kind::Com => 3,
            Kind::Reduce { inputs, .. } if inputs.len() > 1 => inputs.len(),
            _ => 0,
        }
    }

    /// Extensive (divided by the atom count under `thermo_modify norm yes`).
    pub fn extensive(&self) -> bool {
        match &self.kind {
            Kind::Ke => true,
            Kind::Reduce { mode, .. } => mode == "sum",
            _ => false,
        }
    }
}

impl State {
    /// Compute `id`.
    pub fn compute(&self, id: &str) -> Option<&Compute> {
        self.computes.iter().find(|c| c.id == id)
    }
}

const PERATOM_FIELDS: &[&str] = &[
    "x", "y", "z", "xu", "yu", "zu", "vx", "vy", "vz", "fx", "fy", "fz", "mass", "rho", "e", "de",
    "drho", "cv", "id", "type",
];

/// `compute ID group style args` and `uncompute ID`.
pub fn execute(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    if cmd.name() == "uncompute" {
        cmd.expect_args(1, 1)?;
        let id = &cmd.words[1].text;
        let n = m.st.computes.len();
        m.st.computes.retain(|c| &c.id != id);
        if m.st.computes.len() == n {
            return Err(cmd.error_at(0, format!("uncompute: compute '{id}' does not exist")));
        }
        return Ok(());
    }
    cmd.expect_args(3, usize::MAX)?;
    let sim = super::need_sim(&mut m.sim, cmd)?;
    let id = cmd.words[1].text.clone();
    let gname = &cmd.words[2].text;
    let group = sim
        .groups
        .mask(gname)
        .ok_or_else(|| cmd.error_at(1, format!("compute: group '{gname}' does not exist")))?;
    let style = cmd.words[3].text.as_str();
    let a = &cmd.words[4..];
    let no_args = |k: Kind| -> Result<Kind> {
        if a.is_empty() {
            Ok(k)
        } else {
            Err(cmd.error_at(3, format!("compute {style}: takes no arguments")))
        }
    };
    let kind = match crate::host::names::compute_style(style) {
        "meso_rho/atom" => no_args(Kind::Rho)?,
        "meso_e/atom" => no_args(Kind::E)?,
        "meso_t/atom" => no_args(Kind::T)?,
        "meso_de/atom" => no_args(Kind::De)?,
        "meso_colorgradient/atom" => no_args(Kind::ColourGradient)?,
        "ke/atom" => no_args(Kind::KeAtom)?,
        "gyration" => no_args(Kind::Gyration)?,
        "com" => no_args(Kind::Com)?,
        "ke" => no_args(Kind::Ke)?,
        "temp" => no_args(Kind::Temp)?,
        "contact/angle" => {
            if m.st.dim != 2 {
                return Err(cmd.error_at(2, "compute contact/angle: measures 2-D droplets only"));
            }
            if !(2..=3).contains(&a.len()) || (a.len() == 3 && a[2].text != "top") {
                return Err(cmd.error_at(
                    2,
                    "compute contact/angle: takes DROPLET_TYPE WALL_TYPE [top]",
                ));
            }
            let t = |k: usize, what: &str| -> Result<i64> {
                let v = cmd.i64_arg(k, what)?;
                if v < 1 || v as u32 > sim.ntypes {
                    return Err(cmd.error_at(
                        k,
                        format!(
                            "compute contact/angle: {what} {v} is outside 1..={}",
                            sim.ntypes
                        ),
                    ));
                }
                Ok(v)
            };
            Kind::ContactAngle {
                droplet: t(3, "droplet type")?,
                wall: t(4, "wall type")?,
                top: a.len() == 3,
            }
        }
        "reduce" => {
            let mode = cmd.arg(3, "mode (sum min max ave)")?.text.clone();
            if !matches!(mode.as_str(), "sum" | "min" | "max" | "ave") {
                return Err(cmd.error_at(
                    3,
                    format!("compute reduce: mode must be sum, min, max or ave, found '{mode}'"),
                ));
            }
            let mut inputs = Vec::new();
            for (k, w) in cmd.words.iter().enumerate().skip(5) {
                let t = &w.text;
                if matches!(t.as_str(), "replace" | "inputs") {
                    return Err(cmd.error_at(
                        k - 1,
                        format!("compute reduce: keyword '{t}' is not supported"),
                    ));
                }
                let ok = t.starts_with("v_")
                    || PERATOM_FIELDS.contains(&crate::host::names::field(t))
                    || t.strip_prefix("c_")
                        .is_some_and(|c| m.st.compute(c).is_some_and(|c| c.is_peratom()));
                if !ok {
                    return Err(cmd.error_at(
                        k - 1,
                        format!("compute reduce: '{t}' is not a per-atom value (a field, c_ID of a per-atom compute, or v_name)"),
                    ));
                }
                inputs.push(t.clone());
            }
            if inputs.is_empty() {
                return Err(cmd.error_at(3, "compute reduce: needs at least one input"));
            }
            Kind::Reduce { mode, inputs }
        }
        other => {
            let known_lammps = [
                "pe",
                "pressure",
                "msd",
                "rdf",
                "stress/atom",
                "pe/atom",
                "property/atom",
                "chunk/atom",
                "centro/atom",
                "cluster/atom",
                "coord/atom",
                "erotate/sphere",
                "group/group",
                "heat/flux",
                "vacf",
                "displace/atom",
                "temp/com",
                "temp/partial",
                "meso/t/atom",
                "sph/rho/atom",
                "sph/e/atom",
                "sph/t/atom",
            ];
            return Err(if known_lammps.contains(&other) {
                cmd.error_at(2, format!("compute style '{other}' is a valid LAMMPS style that meniscus does not support"))
            } else {
                cmd.error_at(2, format!("unknown compute style '{other}'"))
            });
        }
    };
    let c = Compute { id, group, kind };
    match m.st.computes.iter_mut().find(|o| o.id == c.id) {
        Some(_) => return Err(cmd.error_at(0, format!("compute: ID '{}' is already in use", c.id))),
        None => m.st.computes.push(c),
    }
    Ok(())
}
