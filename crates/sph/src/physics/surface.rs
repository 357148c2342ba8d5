//! Surface stress of `sph/surfacetension` (Hu & Adams 2006, eqs. 25–27):
//!
//! `Π_i = (1/|c_i|) (|c_i|²/d · I − c_i ⊗ c_i)` for `|c_i| > 1e−12`, else 0, and the force
//! `f_i = Σ_j (V_i² Π_i + V_j² Π_j) · ∇_i W_ij`, `V = m/ρ` — pairwise antisymmetric, so it
//! conserves momentum. α enters only through c (Π ∝ |c| ∝ α).

use glam::DVec3;

/// A symmetric 3×3 tensor stored as xx, yy, zz, xy, xz, yz.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sym3(pub [f64; 6]);

impl Sym3 {
    /// `T · v`.
    #[inline(always)]
    pub fn mul(&self, v: DVec3) -> DVec3 {
        let t = &self.0;
        DVec3::new(
            t[0] * v.x + t[3] * v.y + t[4] * v.z,
            t[3] * v.x + t[1] * v.y + t[5] * v.z,
            t[4] * v.x + t[5] * v.y + t[2] * v.z,
        )
    }

    /// `a T + b U`.
    #[inline(always)]
    pub fn combine(a: f64, t: &Sym3, b: f64, u: &Sym3) -> Sym3 {
        Sym3(std::array::from_fn(|k| a * t.0[k] + b * u.0[k]))
    }
}

/// The surface stress Π of a particle with colour gradient `c` in dimension `dim`.
#[inline]
pub fn stress(c: DVec3, dim: usize) -> Sym3 {
    let n2 = c.length_squared();
    let n = n2.sqrt();
    if n <= 1e-12 {
        return Sym3::default();
    }
    let iso = n2 / dim as f64;
    let inv = 1.0 / n;
    let zz = if dim == 3 { iso - c.z * c.z } else { 0.0 };
    Sym3([
        inv * (iso - c.x * c.x),
        inv * (iso - c.y * c.y),
        inv * zz,
        -inv * c.x * c.y,
        -inv * c.x * c.z,
        -inv * c.y * c.z,
    ])
}
