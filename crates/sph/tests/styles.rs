//! The pair styles that no flow test runs (`sph/taitwater`, `sph/taitwater/morris`, `sph/lj`,
//! `sph/heatconduction/multiphase`, `sph/heatconduction/phasechange`) against pair sums
//! computed here by hand from the equations of reference-physics.md §3 and the kernels of §1,
//! plus one conservation law per style on a random cloud.
//!
//! The hand sums are written independently of the engine: their own kernels (Lucy in the
//! reference's `−12 C (h − r)²/h^(d+4)` form, the quintic from the reference's expanded
//! polynomials), their own equations of state, and the reference's half-list loop (each pair
//! once, added to both particles) where the engine gathers over full lists.
//!
//! Tolerance of the hand checks: 1e−12 relative. The engine and the hand sum evaluate the same
//! formulas in a different order (another factoring of the kernel, another association of the
//! sums), which leaves a few ulps (≈ 1e−15) per term; the configurations are chosen so that no
//! checked value is a near-cancellation of its terms (each is asserted to be nonzero), and the
//! quintic distances keep s = 3r/h ≤ 2.2, where its expanded polynomial loses at most
//! ~100 ulps. A wrong sign, a missing ½ or 2, a swapped m_i/m_j or a wrong kernel changes the
//! values at O(1).

use sph::*;
use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------
// The reference's formulas, written out for the test
// ---------------------------------------------------------------------------------------

/// Lucy `F = W'/r = −12 C_d (h − r)²/h^(d+4)` (reference-physics.md §1), 0 for r ≥ h.
fn lucy_f(dim: usize, r: f64, h: f64) -> f64 {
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
fn quintic_f(dim: usize, r: f64, h: f64) -> f64 {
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
fn tait_pressure(rho: f64, rho0: f64, c0: f64) -> f64 {
    let ratio = rho / rho0;
    let r7 = ratio * ratio * ratio * ratio * ratio * ratio * ratio;
    c0 * c0 * rho0 / 7.0 * (r7 - 1.0)
}

/// Ree (1980) Lennard-Jones EOS of §3.5 in reduced units: `(P, c)` at density ρ and T.
fn lj_state(rho: f64, t: f64) -> (f64, f64) {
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
fn lj_lrc(h: f64) -> f64 {
    -11.1701 * (1.0 / h.powi(9) - 1.5 / h.powi(3))
}

// ---------------------------------------------------------------------------------------
// Configurations and hand sums
// ---------------------------------------------------------------------------------------

/// One particle of a configuration.
#[derive(Clone, Copy, Debug)]
struct Part {
    x: DVec3,
    v: DVec3,
    kind: u32,
    m: f64,
    rho: f64,
    e: f64,
    cv: f64,
}

/// Force, dρ/dt and de/dt of one particle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Rates {
    f: DVec3,
    drho: f64,
    de: f64,
}

/// Which viscosity a Lucy-kernel (`meso`) style uses.
#[derive(Clone, Copy, PartialEq)]
enum Viscosity {
    /// Monaghan's artificial viscosity with coefficient α (§3.1).
    Monaghan,
    /// Morris's laminar viscosity with dynamic viscosity μ (§3.2).
    Morris,
}

/// The pair vector `x_i − x_j` by the minimum image in a periodic cube of side `l`
/// (`l = ∞` for an isolated configuration); every cutoff here is below l/2.
fn separation(a: DVec3, b: DVec3, dim: usize, l: f64) -> DVec3 {
    let mut d = a - b;
    if l.is_infinite() {
        return d;
    }
    for k in 0..dim {
        d[k] -= l * (d[k] / l).round();
    }
    d
}

/// The `meso` pair sums of §3.1/§3.2, the reference's way: each pair once, added to both.
/// `state[i] = (P_i/ρ_i², c_i)`; `pair(t_i, t_j) = Some((α or μ, h))`.
fn meso_sums(
    dim: usize,
    l: f64,
    parts: &[Part],
    state: &[(f64, f64)],
    pair: &dyn Fn(u32, u32) -> Option<(f64, f64)>,
    visc: Viscosity,
) -> Vec<Rates> {
    let mut out = vec![Rates::default(); parts.len()];
    for i in 0..parts.len() {
        for j in i + 1..parts.len() {
            let (a, b) = (&parts[i], &parts[j]);
            let Some((coef, h)) = pair(a.kind, b.kind) else {
                continue;
            };
            let rij = separation(a.x, b.x, dim, l);
            let r2 = rij.length_squared();
            if r2 >= h * h {
                continue;
            }
            let r = r2.sqrt();
            let grad = lucy_f(dim, r, h) * rij; // ∇_i W_ij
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
                    let k = mm * 2.0 * coef / (a.rho * b.rho) * lucy_f(dim, r, h);
                    let s = mm * (pi + pj);
                    (
                        -s * grad + k * vij,
                        0.5 * s * vij.dot(grad) - 0.5 * k * vij.length_squared(),
                    )
                }
            };
            out[i].f += f;
            out[j].f -= f;
            out[i].de += de;
            out[j].de += de;
            out[i].drho += b.m * vij.dot(grad);
            out[j].drho += a.m * vij.dot(grad);
        }
    }
    out
}

/// A conduction pair: conductivity k, cutoff h, and the clamp (clamped type, T_c).
type HeatPair = Option<(f64, f64, Option<(u32, f64)>)>;

/// The de/dt of §3.11/§3.12 (quintic, T = e/cv, e specific), the reference's way.
fn conduction_sums(
    dim: usize,
    l: f64,
    parts: &[Part],
    pair: &dyn Fn(u32, u32) -> HeatPair,
) -> Vec<f64> {
    let mut de = vec![0.0; parts.len()];
    for i in 0..parts.len() {
        for j in i + 1..parts.len() {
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
            de[i] += b.m * delta;
            de[j] -= a.m * delta;
        }
    }
    de
}

/// A periodic cube `[0, l]^d` (a thin slab in z for 2-D) holding `parts` (ids 1, 2, … in
/// order), with `fix meso` on all so that the set-up sets ṽ = v. `type_mass`: per-type masses
/// (`atom_style meso`), or per-particle masses when `None`.
fn simulation(
    dim: usize,
    l: f64,
    ntypes: u32,
    parts: &[Part],
    ff: ForceField,
    type_mass: Option<&[f64]>,
) -> Simulation {
    let hi = DVec3::new(l, l, if dim == 3 { l } else { 1e-3 });
    let lo = if dim == 3 {
        DVec3::ZERO
    } else {
        DVec3::new(0.0, 0.0, -1e-3)
    };
    let domain = Domain::new(dim, lo, hi, [Boundary::Periodic; 3]);
    let mut sim = Simulation::new(domain, ntypes, type_mass.is_some()).unwrap();
    if let Some(tm) = type_mass {
        for (k, &m) in tm.iter().enumerate() {
            sim.type_mass[k + 1] = Some(m);
        }
    }
    for (n, p) in parts.iter().enumerate() {
        let mut q = ParticleInit::new(p.x, p.kind, n as u64 + 1);
        q.v = p.v;
        q.mass = p.m;
        q.rho = p.rho;
        q.e = p.e;
        q.cv = p.cv;
        sim.add_particle(q).unwrap();
    }
    sim.forcefield = Some(ff);
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim
}

/// The set-up force evaluation (`run 0`); the rates of every particle, in id order (the
/// set-up may sort the particles by cell).
fn rates_of(sim: &mut Simulation) -> Vec<Rates> {
    sim.run(0, &mut NoHooks).unwrap();
    let p = &sim.particles;
    let mut out = vec![Rates::default(); p.n_local()];
    for i in 0..p.n_local() {
        out[p.id[i] as usize - 1] = Rates {
            f: p.f[i],
            drho: p.drho[i],
            de: p.de[i],
        };
    }
    out
}

/// |got − want| ≤ 1e−12 |want| (so a zero `want` must be exactly zero).
fn close(got: f64, want: f64) -> bool {
    (got - want).abs() <= 1e-12 * want.abs()
}

fn close3(got: DVec3, want: DVec3) -> bool {
    (got - want).length() <= 1e-12 * want.length()
}

/// Compares every particle's rates with the hand sums; `nonzero` lists the particles whose
/// force, dρ/dt and de/dt must all be nonzero for the check to mean something.
fn assert_rates(what: &str, got: &[Rates], want: &[Rates], nonzero: &[usize]) {
    for &i in nonzero {
        let w = want[i];
        assert!(
            w.f.length() > 0.0 && w.drho != 0.0 && w.de != 0.0,
            "{what}: particle {i} has a vanishing hand value {w:?}"
        );
    }
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(close3(g.f, w.f), "{what}: f of {i}: {:?} vs {:?}", g.f, w.f);
        assert!(
            close(g.drho, w.drho),
            "{what}: drho of {i}: {} vs {}",
            g.drho,
            w.drho
        );
        assert!(close(g.de, w.de), "{what}: de of {i}: {} vs {}", g.de, w.de);
    }
}

/// `v` with its z component dropped in 2-D.
fn planar(dim: usize, v: DVec3) -> DVec3 {
    if dim == 2 {
        DVec3::new(v.x, v.y, 0.0)
    } else {
        v
    }
}

/// Whether particles i, j approach (ṽ_ij·r_ij < 0), i.e. whether Monaghan's Π acts.
fn approaching(dim: usize, parts: &[Part], i: usize, j: usize) -> bool {
    let d = separation(parts[i].x, parts[j].x, dim, f64::INFINITY);
    (parts[i].v - parts[j].v).dot(d) < 0.0
}

/// A small linear congruential generator in [−½, ½) (fixed seed, no dependency).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }

    fn vec(&mut self, dim: usize) -> DVec3 {
        let v = DVec3::new(self.next(), self.next(), self.next());
        planar(dim, v)
    }
}

/// `n` particles at random in `[0, l]^d` with random velocities of scale `v`, types drawn
/// from 1..=`ntypes`, and the per-type mass, density ρ₀(1 ± `spread`), e and cv of `props`.
fn random_cloud(
    dim: usize,
    n: usize,
    l: f64,
    v: f64,
    seed: u64,
    props: &dyn Fn(u32, &mut Lcg) -> (f64, f64, f64, f64),
    ntypes: u32,
) -> Vec<Part> {
    let mut g = Lcg(seed);
    (0..n)
        .map(|_| {
            let x = (g.vec(dim) + planar(dim, DVec3::splat(0.5))) * l;
            let kind = 1 + ((g.next() + 0.5) * ntypes as f64) as u32;
            let vel = g.vec(dim) * v;
            let (m, rho, e, cv) = props(kind.min(ntypes), &mut g);
            Part {
                x,
                v: vel,
                kind: kind.min(ntypes),
                m,
                rho,
                e,
                cv,
            }
        })
        .collect()
}

/// Checks the two conservation laws of the `meso` styles on the engine's rates of `parts`:
/// Σ f = 0 (momentum) and Σ (de_i + ṽ_i·f_i) = 0 (total energy Σe + ½Σmv², at ṽ = v), each
/// to 1e−13 of the sum of the magnitudes of its terms.
fn assert_meso_conservation(what: &str, parts: &[Part], got: &[Rates]) {
    let sum_f: DVec3 = got.iter().map(|r| r.f).sum();
    let scale_f: f64 = got.iter().map(|r| r.f.length()).sum();
    let power: Vec<f64> = parts.iter().zip(got).map(|(p, r)| p.v.dot(r.f)).collect();
    let energy: f64 = got.iter().map(|r| r.de).sum::<f64>() + power.iter().sum::<f64>();
    let scale_e: f64 =
        got.iter().map(|r| r.de.abs()).sum::<f64>() + power.iter().map(|p| p.abs()).sum::<f64>();
    println!(
        "{what}: |Σf| = {:.2e} of {scale_f:.2e}, |Σ(de + v·f)| = {:.2e} of {scale_e:.2e}",
        sum_f.length(),
        energy.abs()
    );
    assert!(scale_f > 0.0 && scale_e > 0.0, "{what}: nothing happened");
    assert!(sum_f.length() < 1e-13 * scale_f, "{what}: Σf = {sum_f:?}");
    assert!(
        energy.abs() < 1e-13 * scale_e,
        "{what}: Σ(de + v·f) = {energy}"
    );
}

/// A force field of one style.
fn field(dim: usize, ntypes: usize, kind: StyleKind) -> ForceField {
    ForceField::new(dim, ntypes, &[StyleEntry { kind, every: 0 }]).unwrap()
}

// ---------------------------------------------------------------------------------------
// sph/taitwater and sph/taitwater/morris
// ---------------------------------------------------------------------------------------

/// Per-type EOS of the two-type Tait configurations: (ρ₀, c₀, mass).
const TAIT_TYPES: [(f64, f64, f64); 2] = [(1000.0, 10.0, 2.0e-3), (900.0, 14.0, 1.5e-3)];

/// Per-pair (viscosity, h) of the Tait configurations: (1,1), (1,2), (2,2).
const TAIT_PAIRS: [(f64, f64); 3] = [(0.8, 0.1), (1.3, 0.085), (0.6, 0.07)];

fn tait_pair(a: u32, b: u32) -> Option<(f64, f64)> {
    Some(TAIT_PAIRS[(a + b - 2) as usize])
}

/// Four particles, types 1 1 2 2: a, b, c interact pairwise (a–b by the (1,1) cutoff, a–c and
/// b–c by (1,2)); d lies between h₁₂ and h₁₁ from a, so it interacts only if the wrong
/// cutoff were used, and beyond h₂₂ from c. Pair a–b approaches, a–c recedes, b–c approaches
/// (Monaghan's Π on and off). Densities off ρ₀ so that every pressure is nonzero.
fn tait_config(dim: usize) -> Vec<Part> {
    let o = DVec3::splat(0.5);
    let mk = |x: [f64; 3], v: [f64; 3], kind: u32, rho: f64| Part {
        x: o + planar(dim, DVec3::from_array(x)),
        v: planar(dim, DVec3::from_array(v)),
        kind,
        m: TAIT_TYPES[kind as usize - 1].2,
        rho,
        e: 0.0,
        cv: 1.0,
    };
    let parts = vec![
        mk([0.0, 0.0, 0.0], [0.3, 0.1, -0.05], 1, 1003.0),
        mk([0.06, 0.02, 0.01], [-0.2, 0.05, 0.1], 1, 995.0),
        mk([0.02, -0.05, 0.03], [0.5, -0.2, 0.05], 2, 905.0),
        mk([-0.09, 0.0, 0.0], [0.1, 0.0, 0.2], 2, 898.0),
    ];
    let dist = |i: usize, j: usize| (parts[i].x - parts[j].x).length();
    let (h11, h12, h22) = (TAIT_PAIRS[0].1, TAIT_PAIRS[1].1, TAIT_PAIRS[2].1);
    assert!(dist(0, 1) < h11 && dist(0, 2) < h12 && dist(1, 2) < h12);
    assert!(dist(0, 3) > h12 && dist(0, 3) < h11 && dist(2, 3) > h22 && dist(1, 3) > h12);
    assert!(approaching(dim, &parts, 0, 1));
    assert!(!approaching(dim, &parts, 0, 2));
    assert!(approaching(dim, &parts, 1, 2));
    parts
}

/// The Tait force field of `kind` with the pair table above (per-type ρ₀, c₀ given on every
/// line a type is first on).
fn tait_field(dim: usize, kind: StyleKind) -> ForceField {
    let mut ff = field(dim, 2, kind);
    for (i, j) in [(1, 1), (1, 2), (2, 2)] {
        let (rho0, c0, _) = TAIT_TYPES[i as usize - 1];
        let (a, h) = tait_pair(i, j).unwrap();
        let c = match kind {
            StyleKind::TaitWater => Coeff::TaitWater {
                rho0,
                c0,
                alpha: a,
                h,
            },
            _ => Coeff::TaitWaterMorris { rho0, c0, mu: a, h },
        };
        ff.set_coeff(kind, i, j, c).unwrap();
    }
    ff
}

/// (P/ρ², c) of each particle from its own type's Tait EOS.
fn tait_states(parts: &[Part]) -> Vec<(f64, f64)> {
    parts
        .iter()
        .map(|p| {
            let (rho0, c0, _) = TAIT_TYPES[p.kind as usize - 1];
            (tait_pressure(p.rho, rho0, c0) / (p.rho * p.rho), c0)
        })
        .collect()
}

fn tait_masses() -> [f64; 2] {
    [TAIT_TYPES[0].2, TAIT_TYPES[1].2]
}

/// `sph/taitwater` (§3.1), 2-D and 3-D: f_i = −Σ m_i m_j (P_i/ρ_i² + P_j/ρ_j² + Π_ij)∇_iW_ij,
/// dρ_i/dt = Σ m_j ṽ_ij·∇_iW_ij, de_i/dt = ½Σ m_i m_j(…)ṽ_ij·∇_iW_ij, Monaghan's Π only on
/// approaching pairs, Lucy kernel, per-type ρ₀/c₀ and mass, per-pair α and h (strict r < h),
/// against the hand sums to 1e−12 relative (module note). Particle d must get exactly zero.
#[test]
fn taitwater_matches_hand_sums() {
    for dim in [2, 3] {
        let parts = tait_config(dim);
        let want = meso_sums(
            dim,
            f64::INFINITY,
            &parts,
            &tait_states(&parts),
            &tait_pair,
            Viscosity::Monaghan,
        );
        let ff = tait_field(dim, StyleKind::TaitWater);
        let mut sim = simulation(dim, 1.0, 2, &parts, ff, Some(&tait_masses()));
        let got = rates_of(&mut sim);
        assert_rates(&format!("taitwater {dim}-D"), &got, &want, &[0, 1, 2]);
        assert_eq!(got[3], Rates::default(), "d is beyond every cutoff");
    }
}

/// Per-type EOS parameters belong to type I of a `pair_coeff I J` line, and the last line
/// naming a type as I wins (reference-physics.md §3, common rules; `ForceField::set_coeff`):
/// lines (1,1) ρ₀ = 1000, c₀ = 10, then (1,2) ρ₀ = 1050, c₀ = 20 → type 1 uses 1050, 20;
/// type 2 keeps its (2,2) values although the (1,2) line names it. Two particles of types 1
/// and 2, approaching (so c enters through Π), to 1e−12 relative; the hand sum with type 1's
/// first values differs at O(1), so the check discriminates.
#[test]
fn taitwater_per_type_parameters_follow_the_last_line_naming_the_type_first() {
    let dim = 2;
    let parts = vec![
        Part {
            x: DVec3::new(0.5, 0.5, 0.0),
            v: DVec3::new(0.4, 0.0, 0.0),
            kind: 1,
            m: 1.0e-3,
            rho: 1010.0,
            e: 0.0,
            cv: 1.0,
        },
        Part {
            x: DVec3::new(0.56, 0.52, 0.0),
            v: DVec3::new(-0.3, 0.1, 0.0),
            kind: 2,
            m: 1.0e-3,
            rho: 905.0,
            e: 0.0,
            cv: 1.0,
        },
    ];
    let h = 0.1;
    let mut ff = field(dim, 2, StyleKind::TaitWater);
    let line = |rho0, c0| Coeff::TaitWater {
        rho0,
        c0,
        alpha: 1.0,
        h,
    };
    ff.set_coeff(StyleKind::TaitWater, 1, 1, line(1000.0, 10.0))
        .unwrap();
    ff.set_coeff(StyleKind::TaitWater, 2, 2, line(900.0, 14.0))
        .unwrap();
    ff.set_coeff(StyleKind::TaitWater, 1, 2, line(1050.0, 20.0))
        .unwrap();
    let mut sim = simulation(dim, 1.0, 2, &parts, ff, Some(&[1.0e-3, 1.0e-3]));
    let got = rates_of(&mut sim);
    let hand = |type1: (f64, f64)| {
        let states: Vec<(f64, f64)> = parts
            .iter()
            .map(|p| {
                let (rho0, c0) = if p.kind == 1 { type1 } else { (900.0, 14.0) };
                (tait_pressure(p.rho, rho0, c0) / (p.rho * p.rho), c0)
            })
            .collect();
        let pair = |_: u32, _: u32| Some((1.0, h));
        meso_sums(
            dim,
            f64::INFINITY,
            &parts,
            &states,
            &pair,
            Viscosity::Monaghan,
        )
    };
    assert!(approaching(dim, &parts, 0, 1));
    assert_rates("last line wins", &got, &hand((1050.0, 20.0)), &[0, 1]);
    let first = hand((1000.0, 10.0));
    assert!(!close3(got[0].f, first[0].f), "the check must discriminate");
}

/// `sph/taitwater/morris` (§3.2), 2-D and 3-D: Π replaced by the laminar viscous force
/// m_i m_j 2μ_ij/(ρ_iρ_j) F_ij ṽ_ij and its heating −½ m_i m_j 2μ_ij/(ρ_iρ_j) F_ij |ṽ_ij|²
/// added to de of both particles; pressure, dρ/dt and kernel as `sph/taitwater`. Same
/// configuration and tolerance as `taitwater_matches_hand_sums`.
#[test]
fn taitwater_morris_matches_hand_sums() {
    for dim in [2, 3] {
        let parts = tait_config(dim);
        let want = meso_sums(
            dim,
            f64::INFINITY,
            &parts,
            &tait_states(&parts),
            &tait_pair,
            Viscosity::Morris,
        );
        let ff = tait_field(dim, StyleKind::TaitWaterMorris);
        let mut sim = simulation(dim, 1.0, 2, &parts, ff, Some(&tait_masses()));
        let got = rates_of(&mut sim);
        assert_rates(
            &format!("taitwater/morris {dim}-D"),
            &got,
            &want,
            &[0, 1, 2],
        );
        assert_eq!(got[3], Rates::default(), "d is beyond every cutoff");
    }
}

/// A random two-type cloud for the Tait styles: 30 particles in a periodic unit cube with
/// the cutoffs scaled by `hs` (≈ 8 neighbours each), densities within ±4 % of ρ₀.
fn tait_cloud(dim: usize, kind: StyleKind, hs: f64) -> (Vec<Part>, ForceField) {
    let props = |k: u32, g: &mut Lcg| {
        let (rho0, _, m) = TAIT_TYPES[k as usize - 1];
        (m, rho0 * (1.0 + 0.08 * g.next()), 0.0, 1.0)
    };
    let parts = random_cloud(dim, 30, 1.0, 0.5, 11 + dim as u64, &props, 2);
    let mut ff = field(dim, 2, kind);
    for (i, j) in [(1, 1), (1, 2), (2, 2)] {
        let (rho0, c0, _) = TAIT_TYPES[i as usize - 1];
        let (a, h) = tait_pair(i, j).unwrap();
        let h = h * hs;
        let c = match kind {
            StyleKind::TaitWater => Coeff::TaitWater {
                rho0,
                c0,
                alpha: a,
                h,
            },
            _ => Coeff::TaitWaterMorris { rho0, c0, mu: a, h },
        };
        ff.set_coeff(kind, i, j, c).unwrap();
    }
    (parts, ff)
}

/// Conservation by `sph/taitwater` and `sph/taitwater/morris` on a random periodic cloud
/// (2-D and 3-D, two types, unequal masses): every pair term is antisymmetric, so Σ f = 0
/// (momentum), and the energy increments are built so that d/dt(Σe + ½Σmv²) =
/// Σ de_i + Σ ṽ_i·f_i = 0 at ṽ = v (viscous work turned into heat, pressure work into e).
/// Tolerance 1e−13 of the summed magnitudes: ~300 pair terms cancelling leave ~1e−15.
/// A missing ½ in de, a wrong sign of the viscous heating, or a non-symmetric Π breaks it.
#[test]
fn taitwater_styles_conserve_momentum_and_energy() {
    for kind in [StyleKind::TaitWater, StyleKind::TaitWaterMorris] {
        for dim in [2, 3] {
            let hs = if dim == 2 { 3.0 } else { 4.5 };
            let (parts, ff) = tait_cloud(dim, kind, hs);
            let mut sim = simulation(dim, 1.0, 2, &parts, ff, Some(&tait_masses()));
            let got = rates_of(&mut sim);
            // the engine's numbers are the hand sums over minimum images
            let visc = if kind == StyleKind::TaitWater {
                Viscosity::Monaghan
            } else {
                Viscosity::Morris
            };
            let pair = |a: u32, b: u32| tait_pair(a, b).map(|(v, h)| (v, h * hs));
            let want = meso_sums(dim, 1.0, &parts, &tait_states(&parts), &pair, visc);
            assert_rates(&format!("{} cloud {dim}-D", kind.name()), &got, &want, &[]);
            assert_meso_conservation(&format!("{} {dim}-D", kind.name()), &parts, &got);
        }
    }
}

// ---------------------------------------------------------------------------------------
// sph/lj
// ---------------------------------------------------------------------------------------

/// (P/ρ² + lrc, c) of each particle: the engine adds the long-range correction of its
/// type's cutoff once per particle (docs/physics.md; the reference adds it once per
/// neighbour processed, §3.5).
fn lj_states(parts: &[Part], h: f64) -> Vec<(f64, f64)> {
    parts
        .iter()
        .map(|p| {
            let (pr, c) = lj_state(p.rho, p.e / p.cv);
            (pr / (p.rho * p.rho) + lj_lrc(h), c)
        })
        .collect()
}

/// Three LJ particles (reduced units, one type, h = 1.5, α = 0.9): a–b approaching, a–c
/// receding, b–c approaching; T = e/cv between 1.4 and 2.6, ρ between 0.45 and 0.7.
fn lj_config(dim: usize) -> Vec<Part> {
    let o = DVec3::splat(2.0);
    let mk = |x: [f64; 3], v: [f64; 3], rho: f64, e: f64, cv: f64| Part {
        x: o + planar(dim, DVec3::from_array(x)),
        v: planar(dim, DVec3::from_array(v)),
        kind: 1,
        m: 1.0,
        rho,
        e,
        cv,
    };
    let parts = vec![
        mk([0.0, 0.0, 0.0], [0.3, 0.1, -0.05], 0.62, 3.0, 1.5),
        mk([0.9, 0.3, 0.15], [-0.2, 0.05, 0.1], 0.45, 2.8, 2.0),
        mk([0.3, -0.75, 0.45], [0.5, -0.2, 0.05], 0.7, 3.9, 1.5),
    ];
    assert!(approaching(dim, &parts, 0, 1));
    assert!(!approaching(dim, &parts, 0, 2));
    assert!(approaching(dim, &parts, 1, 2));
    parts
}

/// `sph/lj` (§3.5), 2-D and 3-D: the Ree (1980) Lennard-Jones EOS with T = e/cv, the
/// long-range correction −11.1701(h⁻⁹ − 1.5h⁻³) added to P/ρ² of each particle once (the
/// engine's documented behaviour; the reference adds it once more per neighbour, which for
/// particle a with two neighbours would change its term by one lrc ≈ 4.7 against P/ρ² ≈ 5),
/// Monaghan's Π with the EOS sound speeds, Lucy kernel. Hand sums to 1e−12 relative (module
/// note); every sound speed is asserted real (c² > 0) so that Π sees the EOS branch.
#[test]
fn lj_matches_hand_sums() {
    let (alpha, h) = (0.9, 1.5);
    for dim in [2, 3] {
        let parts = lj_config(dim);
        let states = lj_states(&parts, h);
        assert!(states.iter().all(|s| s.1 > 0.0), "c² > 0: {states:?}");
        let pair = |_: u32, _: u32| Some((alpha, h));
        let want = meso_sums(
            dim,
            f64::INFINITY,
            &parts,
            &states,
            &pair,
            Viscosity::Monaghan,
        );
        let mut ff = field(dim, 1, StyleKind::Lj);
        ff.set_coeff(StyleKind::Lj, 1, 1, Coeff::Lj { alpha, h })
            .unwrap();
        let mut sim = simulation(dim, 4.0, 1, &parts, ff, Some(&[1.0]));
        let got = rates_of(&mut sim);
        assert_rates(&format!("lj {dim}-D"), &got, &want, &[0, 1, 2]);
    }
}

/// Conservation by `sph/lj` on a random periodic cloud of 30 particles (2-D: box 4, 3-D:
/// box 3, h = 1.2, ρ ∈ [0.4, 0.8], T ∈ [1.2, 2.8], mass 1): Σ f = 0 and
/// Σ de_i + Σ ṽ_i·f_i = 0, to 1e−13 of the summed magnitudes (as for the Tait styles). The
/// long-range correction is part of each particle's P/ρ², so it keeps both laws.
#[test]
fn lj_conserves_momentum_and_energy() {
    let (alpha, h) = (0.9, 1.2);
    for dim in [2, 3] {
        let l = if dim == 2 { 4.0 } else { 3.0 };
        let props = |_: u32, g: &mut Lcg| {
            let cv = 1.5;
            (1.0, 0.6 + 0.4 * g.next(), cv * (2.0 + 1.6 * g.next()), cv)
        };
        let parts = random_cloud(dim, 30, l, 0.5, 5 + dim as u64, &props, 1);
        let mut ff = field(dim, 1, StyleKind::Lj);
        ff.set_coeff(StyleKind::Lj, 1, 1, Coeff::Lj { alpha, h })
            .unwrap();
        let mut sim = simulation(dim, l, 1, &parts, ff, Some(&[1.0]));
        let got = rates_of(&mut sim);
        let pair = |_: u32, _: u32| Some((alpha, h));
        let want = meso_sums(
            dim,
            l,
            &parts,
            &lj_states(&parts, h),
            &pair,
            Viscosity::Monaghan,
        );
        assert_rates(&format!("lj cloud {dim}-D"), &got, &want, &[]);
        assert_meso_conservation(&format!("sph/lj {dim}-D"), &parts, &got);
    }
}

// ---------------------------------------------------------------------------------------
// sph/heatconduction/multiphase and sph/heatconduction/phasechange
// ---------------------------------------------------------------------------------------

/// Per-pair (k, h) of the conduction configurations: (1,1), (1,2), (2,2).
const HEAT_PAIRS: [(f64, f64); 3] = [(2.0, 1.0), (0.7, 0.9), (0.3, 0.8)];

fn heat_pair(a: u32, b: u32) -> (f64, f64) {
    HEAT_PAIRS[(a + b - 2) as usize]
}

/// Three particles, types 1 2 2 (a liquid and two vapour particles, say), unequal masses,
/// densities, cv and temperatures T = e/cv = 2, 0.6, 1.25; every pair within its cutoff with
/// s = 3r/h in (0.6, 2.2), so each branch of the quintic's F but the last is used.
fn heat_config(dim: usize) -> Vec<Part> {
    let o = DVec3::splat(2.0);
    let mk = |x: [f64; 3], kind: u32, m: f64, rho: f64, t: f64, cv: f64| Part {
        x: o + planar(dim, DVec3::from_array(x)),
        v: DVec3::ZERO,
        kind,
        m,
        rho,
        e: t * cv,
        cv,
    };
    let parts = vec![
        mk([0.0, 0.0, 0.0], 1, 2.0, 3.0, 2.0, 4.0),
        mk([0.5, 0.2, 0.1], 2, 0.5, 0.8, 0.6, 1.0),
        mk([0.15, -0.2, 0.2], 2, 0.7, 1.1, 1.25, 1.2),
    ];
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        let h = heat_pair(parts[i].kind, parts[j].kind).1;
        let s = 3.0 * (parts[i].x - parts[j].x).length() / h;
        assert!(s > 0.6 && s < 2.2, "pair {i}-{j}: s = {s}");
    }
    parts
}

/// The conduction force field of `kind` with the pair table above and optional clamps per
/// pair line.
fn heat_field(
    dim: usize,
    kind: StyleKind,
    clamp: &dyn Fn(u32, u32) -> Option<Clamp>,
) -> ForceField {
    let mut ff = field(dim, 2, kind);
    for (i, j) in [(1, 1), (1, 2), (2, 2)] {
        let (k, h) = heat_pair(i, j);
        let c = Coeff::HeatConductionMultiphase {
            k,
            h,
            clamp: clamp(i, j),
        };
        ff.set_coeff(kind, i, j, c).unwrap();
    }
    ff
}

/// The engine's rates for the conduction configuration, by the fused multiphase passes and
/// by the general passes (both must give the hand numbers; forces and dρ/dt exactly 0).
fn heat_rates(dim: usize, l: f64, parts: &[Part], ff: &ForceField) -> [Vec<f64>; 2] {
    [true, false].map(|fused| {
        let mut sim = simulation(dim, l, 2, parts, ff.clone(), None);
        sim.fused_enabled = fused;
        let got = rates_of(&mut sim);
        for r in &got {
            assert_eq!((r.f, r.drho), (DVec3::ZERO, 0.0), "conduction only");
        }
        got.iter().map(|r| r.de).collect()
    })
}

fn assert_de(what: &str, got: &[f64], want: &[f64]) {
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(*w != 0.0, "{what}: particle {i} has a vanishing hand value");
        assert!(close(*g, *w), "{what}: de of {i}: {g} vs {w}");
    }
}

/// `sph/heatconduction/multiphase` (§3.11), 2-D and 3-D, fused and general passes:
/// de_i/dt = Σ_j m_j 2k_ij (T_i − T_j) F_ij/(ρ_iρ_j) with T = e/cv (e specific), quintic
/// kernel, per-pair k and h; against the hand sums to 1e−12 relative (module note).
/// `sph/heatconduction/phasechange` without a clamp gives the same numbers.
#[test]
fn heatconduction_multiphase_matches_hand_sums() {
    for dim in [2, 3] {
        let parts = heat_config(dim);
        let pair = |a: u32, b: u32| {
            let (k, h) = heat_pair(a, b);
            Some((k, h, None))
        };
        let want = conduction_sums(dim, f64::INFINITY, &parts, &pair);
        for kind in [
            StyleKind::HeatConductionMultiphase,
            StyleKind::HeatConductionPhaseChange,
        ] {
            let ff = heat_field(dim, kind, &|_, _| None);
            for (got, path) in heat_rates(dim, 4.0, &parts, &ff)
                .iter()
                .zip(["fused", "general"])
            {
                assert_de(&format!("{} {dim}-D {path}", kind.name()), got, &want);
            }
        }
    }
}

/// `sph/heatconduction/phasechange` with a clamp (§3.12): on the (1,2) line type 2 (the
/// vapour) is clamped at T_c = 1.5. In the configuration, vapour b (T = 0.6) is colder than
/// liquid a (T = 2) and is computed at T_c; vapour c (T = 1.25) also; the vapour–vapour pair
/// b–c has no clamp on its line and conducts on the true temperatures. Then the clamp with
/// T_c = 0.9 on type 1 (`pair_coeff 1 2 k h 0.9 NULL`): the liquid is never colder than a
/// vapour here, so nothing changes from the unclamped sums. 2-D and 3-D, fused and general
/// passes, to 1e−12 relative; the clamped and unclamped hand sums differ at O(1).
#[test]
fn heatconduction_phasechange_clamp_matches_hand_sums() {
    for dim in [2, 3] {
        let parts = heat_config(dim);
        for (ck, tc) in [(2u32, 1.5), (1, 0.9)] {
            let clamp = move |a: u32, b: u32| (a != b).then_some(Clamp { kind: ck, tc });
            let pair = move |a: u32, b: u32| {
                let (k, h) = heat_pair(a, b);
                Some((k, h, clamp(a, b).map(|c| (c.kind, c.tc))))
            };
            let want = conduction_sums(dim, f64::INFINITY, &parts, &pair);
            let free = conduction_sums(dim, f64::INFINITY, &parts, &|a, b| {
                let (k, h) = heat_pair(a, b);
                Some((k, h, None))
            });
            if ck == 2 {
                assert!(
                    (want[0] - free[0]).abs() > 0.1 * free[0].abs(),
                    "the clamp must matter"
                );
            } else {
                assert_eq!(
                    want, free,
                    "a liquid hotter than its vapour is never clamped"
                );
            }
            let ff = heat_field(dim, StyleKind::HeatConductionPhaseChange, &clamp);
            for (got, path) in heat_rates(dim, 4.0, &parts, &ff)
                .iter()
                .zip(["fused", "general"])
            {
                assert_de(
                    &format!("phasechange clamp {ck} {dim}-D {path}"),
                    got,
                    &want,
                );
            }
        }
    }
}

/// A random two-type conduction cloud: 30 particles in a periodic box of side 4 (2-D) or 3
/// (3-D) with the pair cutoffs of [`HEAT_PAIRS`] scaled by 1.4 (≈ 5–12
/// neighbours), masses in [0.5, 1.5], ρ in [0.5, 1.5], cv in [1, 2], T in [0.5, 2.5].
fn heat_cloud(dim: usize) -> (Vec<Part>, f64, f64) {
    let props = |_: u32, g: &mut Lcg| {
        let cv = 1.5 + g.next();
        (
            1.0 + g.next(),
            1.0 + g.next(),
            cv * (1.5 + 2.0 * g.next()),
            cv,
        )
    };
    let l = if dim == 2 { 4.0 } else { 3.0 };
    let hs = 1.4;
    (
        random_cloud(dim, 30, l, 0.0, 21 + dim as u64, &props, 2),
        l,
        hs,
    )
}

/// Σ m_i de_i and Σ |m_i de_i| of the engine's rates.
fn energy_rate(parts: &[Part], de: &[f64]) -> (f64, f64) {
    let terms: Vec<f64> = parts.iter().zip(de).map(|(p, d)| p.m * d).collect();
    (terms.iter().sum(), terms.iter().map(|t| t.abs()).sum())
}

/// Conservation by conduction: with e specific, the total energy is Σ m_i e_i, and each pair
/// adds m_j δ to de_i and −m_i δ to de_j, so Σ m_i de_i = 0 exactly in exact arithmetic —
/// without a clamp, and with one: the clamp replaces the temperatures of the pair before δ
/// is formed, once for both particles, so the pair flux stays antisymmetric. Random cloud,
/// 2-D and 3-D, fused and general passes, to 1e−13 of Σ|m_i de_i| (round-off of ~300 terms).
/// Σ de_i itself is not conserved (masses differ): it is asserted to be far from 0, so a
/// swapped m_i/m_j (conserving Σ de instead) would fail. The clamp (type 2 at T_c = 1.8,
/// above most vapour temperatures) also changes the rates, asserted against the hand sums.
#[test]
fn heat_conduction_conserves_mass_weighted_energy() {
    for dim in [2, 3] {
        let (parts, l, hs) = heat_cloud(dim);
        for clamped in [false, true] {
            let clamp =
                move |a: u32, b: u32| (clamped && a != b).then_some(Clamp { kind: 2, tc: 1.8 });
            let kind = if clamped {
                StyleKind::HeatConductionPhaseChange
            } else {
                StyleKind::HeatConductionMultiphase
            };
            let mut ff = field(dim, 2, kind);
            for (i, j) in [(1, 1), (1, 2), (2, 2)] {
                let (k, h) = heat_pair(i, j);
                let c = Coeff::HeatConductionMultiphase {
                    k,
                    h: h * hs,
                    clamp: clamp(i, j),
                };
                ff.set_coeff(kind, i, j, c).unwrap();
            }
            let pair = move |a: u32, b: u32| {
                let (k, h) = heat_pair(a, b);
                Some((k, h * hs, clamp(a, b).map(|c| (c.kind, c.tc))))
            };
            let want = conduction_sums(dim, l, &parts, &pair);
            for (got, path) in heat_rates(dim, l, &parts, &ff)
                .iter()
                .zip(["fused", "general"])
            {
                let what = format!("{} {dim}-D {path}", kind.name());
                for (i, (g, w)) in got.iter().zip(&want).enumerate() {
                    assert!(close(*g, *w), "{what}: de of {i}: {g} vs {w}");
                }
                let (sum, scale) = energy_rate(&parts, got);
                let plain: f64 = got.iter().sum();
                let plain_scale: f64 = got.iter().map(|d| d.abs()).sum();
                println!(
                    "{what}: Σ m de = {sum:.2e} of {scale:.2e}; Σ de = {plain:.2e} of {plain_scale:.2e}"
                );
                assert!(scale > 0.0);
                assert!(sum.abs() < 1e-13 * scale, "{what}: Σ m de = {sum}");
                assert!(plain.abs() > 1e-3 * plain_scale, "{what}: Σ de ≈ 0");
            }
        }
    }
}

/// What the clamp does not conserve: the direction of heat flow. A liquid particle at T = 1
/// next to a vapour particle at T = 0.5 clamped at T_c = 1.5 (above the liquid): the vapour
/// is computed as if at 1.5, so heat flows from the colder vapour into the hotter liquid
/// (de_vapour < 0 < de_liquid), against the second law — while Σ m de = 0 still holds. One
/// pair, 3-D, to 1e−12 relative against δ = 2k(T_c − T_l)F/(ρ_lρ_v).
#[test]
fn phasechange_clamp_can_drive_heat_from_cold_to_hot() {
    let dim = 3;
    let (k, h, tc) = (1.0, 1.0, 1.5);
    let liquid = Part {
        x: DVec3::new(2.0, 2.0, 2.0),
        v: DVec3::ZERO,
        kind: 1,
        m: 2.0,
        rho: 1.5,
        e: 3.0,
        cv: 3.0,
    };
    let vapour = Part {
        x: DVec3::new(2.4, 2.1, 2.0),
        kind: 2,
        m: 0.5,
        rho: 0.4,
        e: 0.5,
        cv: 1.0,
        ..liquid
    };
    let parts = [liquid, vapour];
    let mut ff = field(dim, 2, StyleKind::HeatConductionPhaseChange);
    ff.set_coeff(
        StyleKind::HeatConductionPhaseChange,
        1,
        2,
        Coeff::HeatConductionMultiphase {
            k,
            h,
            clamp: Some(Clamp { kind: 2, tc }),
        },
    )
    .unwrap();
    let r = (liquid.x - vapour.x).length();
    let delta = 2.0 * k * (1.0 - tc) * quintic_f(dim, r, h) / (liquid.rho * vapour.rho);
    let want = [vapour.m * delta, -liquid.m * delta];
    for (got, path) in heat_rates(dim, 4.0, &parts, &ff)
        .iter()
        .zip(["fused", "general"])
    {
        assert_de(&format!("uphill {path}"), got, &want);
        assert!(
            got[1] < 0.0 && got[0] > 0.0,
            "{path}: heat flows cold → hot"
        );
        let (sum, scale) = energy_rate(&parts, got);
        assert!(sum.abs() < 1e-15 * scale);
    }
}
