//! The reference's equations written out for the tests, independently of the engine: its
//! kernels (§1), equations of state (§3) and pair sums in the reference's half-list loop
//! (each pair once, added to both particles; the engine gathers over full lists).

use sph::DVec3;
use std::f64::consts::PI;

/// Lucy `F = W'/r = −12 C_d (h − r)²/h^(d+4)` (reference-physics.md §1), 0 for r ≥ h.
pub fn lucy_f(dim: usize, r: f64, h: f64) -> f64 {
    if r >= h {
        return 0.0;
    }
    let c = if dim == 2 {
        5.0 / PI
    } else {
        105.0 / (16.0 * PI)
    };
    -12.0 * c * (h - r) * (h - r) / h.powi(dim as i32 + 4)
}

/// Quintic `F = W'/r`, `W' = 3 C_d/h^(d+1) g(s)`, s = 3r/h, with the reference's expanded
/// polynomials of g (§1), 0 for r ≥ h.
pub fn quintic_f(dim: usize, r: f64, h: f64) -> f64 {
    let c = if dim == 2 {
        63.0 / (478.0 * PI)
    } else {
        9.0 / (40.0 * PI)
    };
    let s = 3.0 * r / h;
    let g = if s < 1.0 {
        -50.0 * s.powi(4) + 120.0 * s.powi(3) - 120.0 * s
    } else if s < 2.0 {
        25.0 * s.powi(4) - 180.0 * s.powi(3) + 450.0 * s * s - 420.0 * s + 75.0
    } else if s < 3.0 {
        -5.0 * s.powi(4) + 60.0 * s.powi(3) - 270.0 * s * s + 540.0 * s - 405.0
    } else {
        0.0
    };
    3.0 * c / h.powi(dim as i32 + 1) * g / r
}

/// Tait EOS of §3.1: `P = B[(ρ/ρ₀)⁷ − 1]`, `B = c₀²ρ₀/7`.
pub fn tait_pressure(rho: f64, rho0: f64, c0: f64) -> f64 {
    let ratio = rho / rho0;
    let r7 = ratio * ratio * ratio * ratio * ratio * ratio * ratio;
    c0 * c0 * rho0 / 7.0 * (r7 - 1.0)
}

/// Ree (1980) Lennard-Jones EOS of §3.5 in reduced units: `(P, c)` at density ρ and T.
pub fn lj_state(rho: f64, t: f64) -> (f64, f64) {
    let beta = 1.0 / t;
    let x = rho * beta.powf(0.25);
    let a1 = 3.629 + 7.264 * x
        - beta
            * (3.492 - 18.698 * x + 35.505 * x.powi(2) - 31.816 * x.powi(3) + 11.195 * x.powi(4))
        - beta.sqrt()
            * (5.369 + 13.16 * x + 18.525 * x.powi(2) - 17.076 * x.powi(3) + 9.32 * x.powi(4))
        + 10.4925 * x.powi(2)
        + 11.46 * x.powi(3)
        + 2.176 * x.powi(9);
    let a2 =
        7.264 + 20.985 * x + beta * (18.698 - 71.01 * x + 95.448 * x.powi(2) - 44.78 * x.powi(3))
            - beta.sqrt() * (13.16 + 37.05 * x - 51.228 * x.powi(2) + 37.28 * x.powi(3))
            + 34.38 * x.powi(2)
            + 19.584 * x.powi(8);
    let p = rho * t * (1.0 + a1 * x);
    let c2 = t * (1.0 + 2.0 * a1 * x + a2 * x * x);
    (p, if c2 > 0.0 { c2.sqrt() } else { 0.0 })
}

/// The "long-range correction" of `sph/lj` (§3.5), reduced units.
pub fn lj_lrc(h: f64) -> f64 {
    -11.1701 * (1.0 / h.powi(9) - 1.5 / h.powi(3))
}

/// One particle of a configuration.
#[derive(Clone, Copy, Debug)]
pub struct Part {
    pub x: DVec3,
    pub v: DVec3,
    pub kind: u32,
    pub m: f64,
    pub rho: f64,
    pub e: f64,
    pub cv: f64,
}

/// Force, dρ/dt and de/dt of one particle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rates {
    pub f: DVec3,
    pub drho: f64,
    pub de: f64,
}

/// Hand sums: the rates of each particle, and the sums of the magnitudes of their pair terms
/// (|f|, |dρ/dt|, |de/dt|), the scale of their round-off.
pub struct Sums {
    pub rates: Vec<Rates>,
    pub size: Vec<[f64; 3]>,
    /// The pair virial as LAMMPS sums it (Σ f·r, newton on): `Σ_pairs r_ij ⊗ f_ij`
    /// (diagonal) of the whole pair force, the laminar viscosity included.
    pub virial: DVec3,
}

/// Which viscosity a Lucy-kernel (`meso`) style uses.
#[derive(Clone, Copy, PartialEq)]
pub enum Viscosity {
    /// Monaghan's artificial viscosity with coefficient α (§3.1).
    Monaghan,
    /// Morris's laminar viscosity with dynamic viscosity μ (§3.2).
    Morris,
}

/// The pair vector `x_i − x_j` by the minimum image in a periodic cube of side `l`
/// (`l = ∞`: an isolated configuration); every cutoff here is below l/2.
pub fn separation(a: DVec3, b: DVec3, dim: usize, l: f64) -> DVec3 {
    let mut d = a - b;
    if l.is_finite() {
        for k in 0..dim {
            d[k] -= l * (d[k] / l).round();
        }
    }
    d
}

/// The `meso` pair sums of §3.1/§3.2 (Lucy kernel):
/// `f_i += −m_i m_j (P_i/ρ_i² + P_j/ρ_j² + Π_ij)∇_iW_ij [+ m_i m_j 2μ/(ρ_iρ_j) F ṽ_ij]`, `f_j −=`;
/// `dρ_i += m_j ṽ_ij·∇_iW_ij`, `dρ_j += m_i ṽ_ij·∇_iW_ij`;
/// `de_i, de_j += ½ m_i m_j (…)ṽ_ij·∇_iW_ij [− ½ m_i m_j 2μ/(ρ_iρ_j) F |ṽ_ij|²]`.
/// `state[i] = (P_i/ρ_i², c_i)`; `pair(t_i, t_j) = Some((α or μ, h))`.
pub fn meso_sums(
    dim: usize,
    l: f64,
    parts: &[Part],
    state: &[(f64, f64)],
    pair: &dyn Fn(u32, u32) -> Option<(f64, f64)>,
    visc: Viscosity,
) -> Sums {
    let n = parts.len();
    let mut out = Sums {
        rates: vec![Rates::default(); n],
        size: vec![[0.0; 3]; n],
        virial: DVec3::ZERO,
    };
    for i in 0..n {
        for j in i + 1..n {
            let (a, b) = (&parts[i], &parts[j]);
            let Some((coef, h)) = pair(a.kind, b.kind) else {
                continue;
            };
            let rij = separation(a.x, b.x, dim, l);
            let r2 = rij.length_squared();
            if r2 >= h * h {
                continue;
            }
            let fk = lucy_f(dim, r2.sqrt(), h);
            let grad = fk * rij; // ∇_i W_ij
            let vij = a.v - b.v;
            let (pi, ci) = state[i];
            let (pj, cj) = state[j];
            let mm = a.m * b.m;
            let (f, de) = match visc {
                Viscosity::Monaghan => {
                    let vr = vij.dot(rij);
                    let big_pi = if vr < 0.0 {
                        let mu = h * vr / (r2 + 0.01 * h * h);
                        -coef * (ci + cj) * mu / (a.rho + b.rho)
                    } else {
                        0.0
                    };
                    let s = mm * (pi + pj + big_pi);
                    (-s * grad, 0.5 * s * vij.dot(grad))
                }
                Viscosity::Morris => {
                    let k = mm * 2.0 * coef / (a.rho * b.rho) * fk;
                    let s = mm * (pi + pj);
                    (
                        -s * grad + k * vij,
                        0.5 * s * vij.dot(grad) - 0.5 * k * vij.length_squared(),
                    )
                }
            };
            let (dri, drj) = (b.m * vij.dot(grad), a.m * vij.dot(grad));
            out.rates[i].f += f;
            out.rates[j].f -= f;
            out.virial += rij * f;
            out.rates[i].de += de;
            out.rates[j].de += de;
            out.rates[i].drho += dri;
            out.rates[j].drho += drj;
            for (k, dr) in [(i, dri), (j, drj)] {
                let s = &mut out.size[k];
                s[0] += f.length();
                s[1] += dr.abs();
                s[2] += de.abs();
            }
        }
    }
    out
}

/// A conduction pair: conductivity k, cutoff h, and the clamp (clamped type, T_c).
pub type HeatPair = Option<(f64, f64, Option<(u32, f64)>)>;

/// The de/dt of §3.11/§3.12 (quintic kernel, T = e/cv, e specific):
/// clamp (if i's type is the clamped one and T_i < T_j, T_i := T_c; then the same for j),
/// `δ = 2k(T_i − T_j)F/(ρ_iρ_j)`, `de_i += m_j δ`, `de_j −= m_i δ`. Sizes in `size[k][2]`.
pub fn conduction_sums(
    dim: usize,
    l: f64,
    parts: &[Part],
    pair: &dyn Fn(u32, u32) -> HeatPair,
) -> Sums {
    let n = parts.len();
    let mut out = Sums {
        rates: vec![Rates::default(); n],
        size: vec![[0.0; 3]; n],
        virial: DVec3::ZERO,
    };
    for i in 0..n {
        for j in i + 1..n {
            let (a, b) = (&parts[i], &parts[j]);
            let Some((k, h, clamp)) = pair(a.kind, b.kind) else {
                continue;
            };
            let r = separation(a.x, b.x, dim, l).length();
            if r >= h {
                continue;
            }
            let (mut ti, mut tj) = (a.e / a.cv, b.e / b.cv);
            if let Some((kind, tc)) = clamp {
                if a.kind == kind && ti < tj {
                    ti = tc;
                }
                if b.kind == kind && tj < ti {
                    tj = tc;
                }
            }
            let delta = 2.0 * k * (ti - tj) * quintic_f(dim, r, h) / (a.rho * b.rho);
            out.rates[i].de += b.m * delta;
            out.rates[j].de -= a.m * delta;
            out.size[i][2] += (b.m * delta).abs();
            out.size[j][2] += (a.m * delta).abs();
        }
    }
    out
}

/// A small linear congruential generator in [−½, ½) (fixed seed, no dependency).
pub struct Lcg(pub u64);

impl Lcg {
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }

    /// A vector in [−½, ½)^d (z = 0 in 2-D).
    pub fn vec(&mut self, dim: usize) -> DVec3 {
        planar(dim, DVec3::new(self.next(), self.next(), self.next()))
    }
}

/// `v` with its z component dropped in 2-D.
pub fn planar(dim: usize, v: DVec3) -> DVec3 {
    if dim == 2 {
        DVec3::new(v.x, v.y, 0.0)
    } else {
        v
    }
}

/// Draws (mass, ρ, e, cv) for a particle of a type.
pub type Props<'a> = &'a dyn Fn(u32, &mut Lcg) -> (f64, f64, f64, f64);

/// `n` particles at random in `[0, l)^d` with random velocities of scale `v`, types drawn
/// from 1..=`ntypes`, and the (mass, ρ, e, cv) that `props` draws for the type.
pub fn random_cloud(
    dim: usize,
    n: usize,
    l: f64,
    v: f64,
    seed: u64,
    ntypes: u32,
    props: Props,
) -> Vec<Part> {
    let mut g = Lcg(seed);
    (0..n)
        .map(|_| {
            let x = (g.vec(dim) + planar(dim, DVec3::splat(0.5))) * l;
            let kind = (1 + ((g.next() + 0.5) * ntypes as f64) as u32).min(ntypes);
            let v = g.vec(dim) * v;
            let (m, rho, e, cv) = props(kind, &mut g);
            Part {
                x,
                v,
                kind,
                m,
                rho,
                e,
                cv,
            }
        })
        .collect()
}

/// Whether particles i, j approach (ṽ_ij·r_ij < 0), i.e. whether Monaghan's Π acts.
pub fn approaching(parts: &[Part], i: usize, j: usize) -> bool {
    (parts[i].v - parts[j].v).dot(parts[i].x - parts[j].x) < 0.0
}
