//! Where a rigid wall's surface is, from its particles alone, whatever their arrangement
//! (docs/wetting-curved.md §6).
//!
//! The rigid-wall model ([`crate::physics::wetting`]) needs, at every fluid particle next to a
//! wall, the wall's outward normal `n_w` and the particle's distance `d` from the wall
//! surface. Taken from the nearest wall particles (the unit wall colour gradient, and the
//! nearest particle along it less half a spacing) they are right only where the particle rows
//! run parallel to the surface, `s` apart: on walls cut from a lattice at an angle the normal
//! follows the steps and the distance is 0.1–0.7 dx too small. A rigid wall does not move, so
//! its geometry is computed once per run, at set-up, for each of its particles
//! ([`surface_geometry`]):
//!
//! 1. **Surface.** The level ½ of the wall's volume fraction
//!    `φ(x) = Σ_k V_k W(|x − x_k|, H)` (quintic kernel, support `H = 1.5 h`, `h` the wall's
//!    colour cutoff; the particles of that wall type only). For a flat wall of any
//!    arrangement, φ on the surface is ½ of the kernel's integral: the kernel is symmetric,
//!    and at `H = 1.5 h` its lattice sums are within 10⁻³ of the integral. It is also where φ
//!    is best conditioned (the slope |∇φ| is largest there; the volume fraction at a fluid
//!    particle, `1 − φ` far out on the kernel's tail, is not). Every wall particle is taken onto
//!    this level by Newton steps along `∇φ`: its surface point `q_j` and normal
//!    `n_j = −∇φ/|∇φ|` there.
//! 2. **Surface particles.** Those closer to the level than one spacing `s = V^{1/d}` (the
//!    outermost layer). The others are deeper than every fluid particle's reach that matters,
//!    or face a back side of the wall (a hollow or a box face behind a thin wall), and carry no
//!    geometry.
//! 3. **Smoothing.** For each surface particle, the normals of the surface particles within
//!    `2h` (facing the same way) are averaged with the weights `W(r, 2h)`, and a quadric
//!    `z = a + b·t + ½ tᵀCt` is fitted (weighted least squares) to their surface points in
//!    the frame of that normal. The surface point moves by `a` along the normal, and by
//!    `−tr C · M₂/(2M₀)`: on a wall of curvature C the level ½ lies `tr C · M₂/(2M₀)` above the
//!    surface (convex: inside), `M_k = ∫ |t|^k W(|t|, H) dt` over the tangent plane (for a
//!    cylinder of radius 12 dx this is 0.05 dx).
//! 4. **Depth** `δ_j = n_j·(surface point − x_j)`, stored with `n_j` and the mean curvature
//!    `κ_j = tr C/(d − 1)` as the particle's [`WallPoint`].
//!
//! The geometry is carried by the particles (sorted and copied to ghosts with them) and is
//! invariant under translation, so it also holds for a rigid wall moving without rotating.
//!
//! At a fluid particle i ([`WallFrame`]), over the surface particles j of the wall within
//! the colour cutoff that face it (`n_j·r_ij > 0`, `r_ij = x_i − x_j`), with the weights
//! `ω_j = V_j (−∂W/∂r)/r`:
//!
//! `n_w = Σ ω_j n_j / |Σ ω_j n_j|`, `d = Σ ω_j (n_j·r_ij − δ_j − ½ κ_j |t_ij|²) / Σ ω_j`,
//!
//! `t_ij` the part of `r_ij` along the surface: the weighted height above the particles'
//! osculating surfaces, exact for a flat wall whatever the weights (tangent planes alone
//! would put a particle next to a cylinder of radius 10 dx 0.03 dx too close). Where no
//! surface particle is in reach (or the stress form asks for it), the nearest-particle rule
//! is kept.

use crate::domain::Domain;
use crate::kernel::{Kernel, KernelFn};
use crate::neighbors::CellGrid;
pub use crate::particles::WallPoint;
use glam::DVec3;
use rayon::prelude::*;

/// Support of the kernel whose volume fraction's level ½ is the surface, in units of the
/// wall's colour cutoff `h`.
pub const LEVEL_SUPPORT: f64 = 1.5;
/// Radius of the normal averaging and of the quadric fit, in units of `h`.
pub const FIT_SUPPORT: f64 = 2.0;

/// The geometry of every particle (owned, with the box's periodic images taken into account)
/// of the walls `label[i] > 0` (particles with the same label form one wall; `h[label]` is
/// that wall's colour cutoff, > 0), from the positions `x` and volumes `vol`
/// (module doc). Deterministic: every sum runs over the cells in a fixed order.
pub fn surface_geometry(
    domain: &Domain,
    x: &[DVec3],
    vol: &[f64],
    label: &[u32],
    h: &[f64],
) -> Vec<WallPoint> {
    let dim = domain.dim;
    let mut out = vec![WallPoint::NONE; x.len()];
    let walls: Vec<usize> = (0..x.len()).filter(|&i| label[i] > 0).collect();
    if walls.is_empty() {
        return out;
    }
    let h_max = walls
        .iter()
        .map(|&i| h[label[i] as usize])
        .fold(0.0, f64::max);
    let reach = FIT_SUPPORT.max(LEVEL_SUPPORT) * h_max;
    // the wall particles and their periodic images within `reach + h` of the box, as the
    // halo makes ghosts (axis by axis, images of images for edges and corners)
    let mut px: Vec<DVec3> = walls.iter().map(|&i| x[i]).collect();
    let mut src: Vec<u32> = walls.iter().map(|&i| i as u32).collect();
    let len = domain.length();
    let margin = reach + h_max;
    for a in 0..dim {
        if !domain.periodic(a) {
            continue;
        }
        let l = len[a];
        for k in 0..px.len() {
            for sign in [1.0, -1.0] {
                let mut m = 1.0;
                loop {
                    let mut y = px[k];
                    y[a] += sign * m * l;
                    if y[a] >= domain.hi[a] + margin || y[a] < domain.lo[a] - margin {
                        break;
                    }
                    px.push(y);
                    src.push(src[k]);
                    m += 1.0;
                }
            }
        }
    }
    // cells wide enough for the surface points too, which lie up to a spacing (< h) off
    // their particles
    let grid = CellGrid::of_points(domain, &px, reach + h_max);
    let kernel = Kernel::Quintic.in_dim(dim);
    let lab = |k: usize| label[src[k] as usize];
    let spacing = |i: usize| side_of(vol[i], dim);

    // 1. every wall particle onto the level ½ of its wall's volume fraction
    let level = |q: DVec3, t: u32, support: f64| {
        let (mut phi, mut grad) = (0.0, DVec3::ZERO);
        let r2max = support * support;
        grid.visit(q, dim, |k| {
            let k = k as usize;
            if lab(k) != t {
                return;
            }
            let e = q - px[k];
            let r2 = e.length_squared();
            if r2 < r2max {
                let r = r2.sqrt();
                let v = vol[src[k] as usize];
                phi += v * kernel.w(r, support);
                grad += (v * kernel.f(r, support)) * e;
            }
        });
        (phi, grad)
    };
    let first: Vec<Option<(DVec3, DVec3)>> = walls
        .par_iter()
        .map(|&i| {
            let t = label[i];
            let support = LEVEL_SUPPORT * h[t as usize];
            let s = spacing(i);
            let mut q = x[i];
            for _ in 0..16 {
                let (phi, g) = level(q, t, support);
                let gl = g.length();
                let step = (phi - 0.5) / gl;
                let usable = gl > 0.0 && step.abs() < support;
                if !usable || (q - x[i]).length() > 2.0 * s + support {
                    return None; // deep inside (φ flat near 1, no gradient) or lost
                }
                q -= (step / gl) * g;
                if step.abs() <= 1e-10 * support {
                    let (_, g) = level(q, t, support);
                    let n = -g.normalize_or_zero();
                    let depth = n.dot(q - x[i]);
                    return (n != DVec3::ZERO && depth.abs() < s).then_some((q, n));
                }
            }
            None
        })
        .collect();
    // per image point: its surface point and normal (images are shifted copies)
    let mut of_owned = vec![usize::MAX; x.len()];
    for (k, &i) in walls.iter().enumerate() {
        of_owned[i] = k;
    }
    let surf = |k: usize| {
        let i = src[k] as usize;
        first[of_owned[i]].map(|(q, n)| (q + (px[k] - x[i]), n))
    };

    // 2–4. smoothed normal and surface point, depth
    let curv = walls
        .iter()
        .map(|&i| label[i])
        .fold(vec![0.0; h.len()], |mut c, t| {
            let t = t as usize;
            if c[t] == 0.0 {
                c[t] = level_shift_per_curvature(&kernel, LEVEL_SUPPORT * h[t]);
            }
            c
        });
    let geo: Vec<WallPoint> = walls
        .par_iter()
        .enumerate()
        .map(|(kw, &i)| {
            let Some((q, n0)) = first[kw] else {
                return WallPoint::NONE;
            };
            let t = label[i];
            let radius = FIT_SUPPORT * h[t as usize];
            // the surface points of the same wall within `radius` of q whose normals agree
            // with n0, with their kernel weights (two passes: the fit's frame needs the
            // mean normal of the first)
            let near = |f: &mut dyn FnMut(DVec3, DVec3, f64)| {
                grid.visit(q, dim, |k| {
                    let k = k as usize;
                    if lab(k) != t {
                        return;
                    }
                    if let Some((qk, nk)) = surf(k) {
                        let r = (qk - q).length();
                        if r < radius && nk.dot(n0) > 0.5 {
                            f(qk, nk, kernel.w(r, radius));
                        }
                    }
                })
            };
            let mut nsum = DVec3::ZERO;
            near(&mut |_, nk, w| nsum += w * nk);
            let n = nsum.normalize_or_zero();
            if n == DVec3::ZERO {
                return WallPoint::NONE;
            }
            let mut fit = QuadricFit::new(n, dim, radius);
            near(&mut |qk, _, w| fit.add(qk - q, w));
            let (a, trace_c) = fit.solve();
            let depth = n.dot(q - x[i]) + a - trace_c * curv[t as usize];
            if depth.abs() < spacing(i) {
                WallPoint {
                    normal: n,
                    depth,
                    curvature: trace_c / (dim - 1) as f64,
                }
            } else {
                WallPoint::NONE
            }
        })
        .collect();
    for (k, &i) in walls.iter().enumerate() {
        out[i] = geo[k];
    }
    out
}

/// `M₂/(2M₀)` of the kernel over a plane through its centre (a line in 2-D): the height of
/// the level ½ of a wall's volume fraction above a surface of curvature trace tr C is
/// `tr C · M₂/(2M₀)` (to first order in the curvature).
fn level_shift_per_curvature(kernel: &KernelFn, support: f64) -> f64 {
    // Simpson over r ∈ [0, H]; 2-D: M_k = 2∫ r^k W dr; 3-D: M₀ = 2π∫ r W dr, M₂ = π∫ r³ W dr
    let n = 2000;
    let dr = support / n as f64;
    let (mut m0, mut m2) = (0.0, 0.0);
    for k in 0..=n {
        let r = k as f64 * dr;
        let c = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let w = kernel.w(r, support);
        if kernel.dim == 2 {
            m0 += c * 2.0 * w;
            m2 += c * 2.0 * r * r * w;
        } else {
            m0 += c * 2.0 * std::f64::consts::PI * r * w;
            m2 += c * std::f64::consts::PI * r * r * r * w;
        }
    }
    m2 / (2.0 * m0)
}

/// Weighted least-squares fit of `z = a + b·t + ½ tᵀCt` to points given relative to a
/// surface point, in the frame of the normal `n` (t in the tangent plane, z along n).
struct QuadricFit {
    n: DVec3,
    t1: DVec3,
    t2: DVec3,
    /// Number of basis functions (3 in 2-D, 6 in 3-D).
    m: usize,
    /// Length scale of t (for conditioning).
    scale: f64,
    /// Normal equations: Σ w φφᵀ and Σ w φ z; Σ w and Σ w z for the plane fallback.
    ata: [[f64; 6]; 6],
    atz: [f64; 6],
    w: f64,
    wz: f64,
}

impl QuadricFit {
    fn new(n: DVec3, dim: usize, scale: f64) -> Self {
        let (t1, t2) = if dim == 2 {
            (DVec3::new(-n.y, n.x, 0.0), DVec3::ZERO)
        } else {
            n.any_orthonormal_pair()
        };
        QuadricFit {
            n,
            t1,
            t2,
            m: if dim == 2 { 3 } else { 6 },
            scale,
            ata: [[0.0; 6]; 6],
            atz: [0.0; 6],
            w: 0.0,
            wz: 0.0,
        }
    }

    fn basis(&self, e: DVec3) -> [f64; 6] {
        let u = self.t1.dot(e) / self.scale;
        let v = self.t2.dot(e) / self.scale;
        if self.m == 3 {
            [1.0, u, 0.5 * u * u, 0.0, 0.0, 0.0]
        } else {
            [1.0, u, v, 0.5 * u * u, u * v, 0.5 * v * v]
        }
    }

    fn add(&mut self, e: DVec3, w: f64) {
        let b = self.basis(e);
        let z = self.n.dot(e);
        for r in 0..self.m {
            for c in 0..self.m {
                self.ata[r][c] += w * b[r] * b[c];
            }
            self.atz[r] += w * b[r] * z;
        }
        self.w += w;
        self.wz += w * z;
    }

    /// The fitted height `a` at `t = 0` and the trace of C; a weighted mean height and no
    /// curvature when the points do not determine a quadric.
    fn solve(&self) -> (f64, f64) {
        let m = self.m;
        let mut a = self.ata;
        let mut z = self.atz;
        let big = (0..m).map(|k| a[k][k]).fold(0.0, f64::max);
        let plane = || {
            if self.w > 0.0 {
                (self.wz / self.w, 0.0)
            } else {
                (0.0, 0.0)
            }
        };
        // Gaussian elimination with partial pivoting
        for col in 0..m {
            let p = (col..m)
                .max_by(|&r, &s| a[r][col].abs().total_cmp(&a[s][col].abs()))
                .unwrap_or(col);
            let pivot = a[p][col].abs();
            if pivot.is_nan() || pivot <= 1e-10 * big {
                return plane();
            }
            a.swap(col, p);
            z.swap(col, p);
            let top = a[col];
            for r in col + 1..m {
                let f = a[r][col] / top[col];
                for (x, &y) in a[r][col..m].iter_mut().zip(&top[col..m]) {
                    *x -= f * y;
                }
                z[r] -= f * z[col];
            }
        }
        let mut c = [0.0; 6];
        for r in (0..m).rev() {
            let mut s = z[r];
            for k in r + 1..m {
                s -= a[r][k] * c[k];
            }
            c[r] = s / a[r][r];
        }
        let s2 = self.scale * self.scale;
        let trace = if m == 3 { c[2] } else { c[3] + c[5] } / s2;
        (c[0], trace)
    }
}

/// The wall normal, the distance from the wall surface and the wall spacing at one fluid
/// particle, gathered over the wall's particles in reach (module doc).
#[derive(Clone, Copy, Debug)]
pub struct WallFrame {
    /// Use the wall particles' geometry where there is some (else only the nearest rule).
    geometric: bool,
    /// Normal of the nearest-particle rule (the unit wall colour gradient).
    colour_normal: DVec3,
    /// Σ ω n_j, Σ ω (n_j·r_ij − δ_j), Σ ω s_j, Σ ω over the facing surface particles.
    normal: DVec3,
    dist: f64,
    spacing: f64,
    weight: f64,
    /// Nearest-particle rule: smallest `n·r_ij − s_j/2` and its spacing.
    nearest: f64,
    nearest_spacing: f64,
}

impl WallFrame {
    /// An empty frame; `colour_normal` is the unit wall colour gradient at the particle, used
    /// by the nearest-particle rule (alone when `geometric` is false).
    #[inline]
    pub fn new(colour_normal: DVec3, geometric: bool) -> Self {
        WallFrame {
            geometric,
            colour_normal,
            normal: DVec3::ZERO,
            dist: 0.0,
            spacing: 0.0,
            weight: 0.0,
            nearest: f64::INFINITY,
            nearest_spacing: 0.0,
        }
    }

    /// Adds wall particle j: `r = x_i − x_j`, its volume, `f = (∂W/∂r)/r` (≤ 0) of the pair,
    /// its geometry, in dimension `dim`.
    #[inline]
    pub fn add(&mut self, r: DVec3, vol: f64, f: f64, geo: WallPoint, dim: usize) {
        let s = side_of(vol, dim);
        let dj = self.colour_normal.dot(r) - 0.5 * s;
        if dj < self.nearest {
            (self.nearest, self.nearest_spacing) = (dj, s);
        }
        if self.geometric && geo.is_surface() {
            let z = geo.normal.dot(r);
            if z > 0.0 {
                let w = -f * vol;
                // height above the particle's osculating surface: z − δ − ½κ|t|²
                let t2 = (r.length_squared() - z * z).max(0.0);
                self.normal += w * geo.normal;
                self.dist += w * (z - geo.depth - 0.5 * geo.curvature * t2);
                self.spacing += w * s;
                self.weight += w;
            }
        }
    }

    /// `(n_w, d, s)`: from the surface particles' geometry where some faced the particle with
    /// a positive weight, else from the nearest-particle rule.
    #[inline]
    pub fn finish(&self) -> (DVec3, f64, f64) {
        if self.weight > 0.0 {
            let n = self.normal.normalize_or_zero();
            if n != DVec3::ZERO {
                let inv = 1.0 / self.weight;
                return (n, self.dist * inv, self.spacing * inv);
            }
        }
        (self.colour_normal, self.nearest, self.nearest_spacing)
    }
}

/// The side of a particle's cell from its volume, `V^(1/dim)`: a square or cube root, not a
/// general power (this runs once per wall pair per step, and `powf` was 1 % of the step).
#[inline]
pub fn side_of(vol: f64, dim: usize) -> f64 {
    match dim {
        2 => vol.sqrt(),
        3 => vol.cbrt(),
        _ => vol,
    }
}

#[cfg(test)]
mod tests;
