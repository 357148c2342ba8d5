//! [`Data`]: the read-only view of the engine state that formulas and outputs read.

use sph::groups::Groups;
use sph::{Domain, FixOutput, NamedFix, Particles, Simulation};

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
    /// What the engine fixes gave to output (by position in `fixes`).
    pub outputs: &'a [FixOutput],
    /// Per-type masses.
    pub type_mass: &'a [Option<f64>],
    /// atom_style meso.
    pub per_type_mass: bool,
    /// The pair virial (diagonal) of this step's forces, when they summed it.
    pub virial: Option<sph::DVec3>,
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
            outputs: s.fix_outputs(),
            type_mass: &s.type_mass,
            per_type_mass: s.per_type_mass,
            virial: s.virial().filter(|v| v.0 == s.step).map(|v| v.1),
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
        let v: Vec<f64> = match crate::host::names::field(name) {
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
