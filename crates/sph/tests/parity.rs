//! The fused passes agree with the general passes, term by term.
//!
//! The general passes (a gather per pass over full neighbour lists) are the oracle; the fused
//! passes evaluate each pair once, from half rows in bands, and call the same pair functions
//! and the same kernel. For every style mix the fused path accepts (multiphase pressure and
//! viscosity, colour gradient, both surface stresses with rigid walls and a contact angle,
//! conduction with and without a clamp), in 2-D and 3-D, with cutoffs that differ from type
//! pair to type pair, and with sums that run only every N > 1 steps, the two must give the
//! same density, colour gradient, force, dρ/dt and de/dt of every particle.
//!
//! Tolerance: the two paths add the same pair terms in different orders (a full row against
//! half rows and their mirror images), so they differ by round-off, about ε times the number
//! of neighbours (some 50) times the largest term; 1e-12 of the largest term of each
//! quantity leaves room for that and no more. A term missing from one path, a wrong sign or
//! factor, or a pair dropped at a cutoff differs at O(1).

#[path = "support/want_virial.rs"]
mod want_virial;

use sph::*;
use want_virial::WantVirial;

/// Deterministic numbers in [0, 1) (a 64-bit LCG; no dependency needed for a test).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// One configuration: the box is a jittered lattice of spacing `dx` with a disc/ball of type
/// 2 in type 1, and a wall of type 3 (held by `fix setforce 0 0 0`) along the bottom.
struct Case {
    dim: usize,
    /// Cutoff of the type pairs (1,1), (1,2), (2,2), (·,3) as multiples of dx.
    h: [f64; 4],
    reference: bool,
    contact_angle: bool,
    heat: Option<Option<Clamp>>,
    every: u64,
}

const DX: f64 = 0.05;

fn build(c: &Case, fused: bool) -> Simulation {
    let n = if c.dim == 2 { 16 } else { 8 };
    let l = n as f64 * DX;
    let hi = DVec3::new(l, l, if c.dim == 3 { l } else { 1e-3 });
    let lo = if c.dim == 3 {
        DVec3::ZERO
    } else {
        DVec3::new(0.0, 0.0, -1e-3)
    };
    let b = [Boundary::Periodic, Boundary::Fixed, Boundary::Periodic];
    let mut sim = Simulation::new(Domain::new(c.dim, lo, hi, b), 3, false).unwrap();
    let mut rng = Lcg(12345);
    let centre = DVec3::new(0.5 * l, 0.55 * l, if c.dim == 3 { 0.5 * l } else { 0.0 });
    let nz = if c.dim == 3 { n } else { 1 };
    for k in 0..nz {
        for j in 0..n {
            for i in 0..n {
                let mut x = DVec3::new(
                    (i as f64 + 0.5) * DX,
                    (j as f64 + 0.5) * DX,
                    if c.dim == 3 {
                        (k as f64 + 0.5) * DX
                    } else {
                        0.0
                    },
                );
                let kind = if j < 2 {
                    3
                } else if (x - centre).length() < 0.3 * l {
                    2
                } else {
                    1
                };
                if kind != 3 {
                    let mut jit = DVec3::new(rng.next(), rng.next(), rng.next()) - 0.5;
                    if c.dim == 2 {
                        jit.z = 0.0;
                    }
                    x += 0.2 * DX * jit;
                }
                let mut p = ParticleInit::new(x, kind, 0);
                let rho0 = [1.0, 1.0, 0.1, 1.0][kind as usize];
                p.mass = rho0 * DX.powi(c.dim as i32);
                p.rho = rho0 * (1.0 + 0.02 * (rng.next() - 0.5));
                p.e = 1.0 + rng.next();
                p.cv = 1.0 + 0.5 * rng.next();
                if kind != 3 {
                    p.v = 0.1 * (DVec3::new(rng.next(), rng.next(), rng.next()) - 0.5);
                    if c.dim == 2 {
                        p.v.z = 0.0;
                    }
                }
                sim.add_particle(p).unwrap();
            }
        }
    }
    let mut styles = vec![
        StyleEntry {
            kind: StyleKind::RhoSumMultiphase,
            every: c.every,
        },
        StyleEntry {
            kind: StyleKind::ColorGradient,
            every: c.every + 1,
        },
        StyleEntry {
            kind: StyleKind::TaitWaterMultiphase,
            every: 0,
        },
        StyleEntry {
            kind: if c.reference {
                StyleKind::SurfaceTensionReference
            } else {
                StyleKind::SurfaceTension
            },
            every: 0,
        },
    ];
    if c.contact_angle {
        styles.push(StyleEntry {
            kind: StyleKind::ContactAngle,
            every: 0,
        });
    }
    let heat_kind = match c.heat {
        Some(Some(_)) => Some(StyleKind::HeatConductionPhaseChange),
        Some(None) => Some(StyleKind::HeatConductionMultiphase),
        None => None,
    };
    if let Some(kind) = heat_kind {
        styles.push(StyleEntry { kind, every: 0 });
    }
    let mut ff = ForceField::new(c.dim, 3, &styles).unwrap();
    let h_of = |i: u32, j: u32| {
        DX * match (i, j) {
            (1, 1) => c.h[0],
            (1, 2) => c.h[1],
            (2, 2) => c.h[2],
            _ => c.h[3],
        }
    };
    let eos = [
        (1.0, 10.0, 7.0, 1.0),
        (0.1, 10.0, 1.4, 0.5),
        (1.0, 10.0, 7.0, 1.0),
    ];
    for i in 1..=3u32 {
        for j in i..=3u32 {
            let h = h_of(i, j);
            let set = |ff: &mut ForceField, kind, coeff| ff.set_coeff(kind, i, j, coeff).unwrap();
            set(
                &mut ff,
                StyleKind::RhoSumMultiphase,
                Coeff::RhoSumMultiphase { h },
            );
            let alpha = match (i, j) {
                (1, 2) => 1.0,
                (1, 1) | (2, 2) => 0.0,
                _ => 0.3 * i as f64,
            };
            // (sph/contactangle then replaces the α of the wall pairs (1,3) and (2,3))
            set(
                &mut ff,
                StyleKind::ColorGradient,
                Coeff::ColorGradient { h, alpha },
            );
            let (rho0, c0, gamma, pb) = eos[i as usize - 1];
            set(
                &mut ff,
                StyleKind::TaitWaterMultiphase,
                Coeff::TaitWaterMultiphase {
                    rho0,
                    c0,
                    eta: 0.01 * (i + j) as f64,
                    gamma,
                    h,
                    pb,
                },
            );
            let surface = if c.reference {
                StyleKind::SurfaceTensionReference
            } else {
                StyleKind::SurfaceTension
            };
            set(&mut ff, surface, Coeff::SurfaceTension { h });
            if let Some(kind) = heat_kind {
                let clamp = match c.heat {
                    Some(Some(cl)) if i != j && (cl.kind == i || cl.kind == j) => Some(cl),
                    _ => None,
                };
                set(
                    &mut ff,
                    kind,
                    Coeff::HeatConductionMultiphase {
                        k: 0.1 * (i + j) as f64,
                        h,
                        clamp,
                    },
                );
            }
        }
    }
    if c.contact_angle {
        ff.set_coeff(
            StyleKind::ContactAngle,
            1,
            3,
            Coeff::ContactAngle {
                theta: 60.0,
                against: 2,
            },
        )
        .unwrap();
    }
    sim.forcefield = Some(ff);
    let wall = sim.groups.find_or_create("wall").unwrap();
    let all = sim.groups.mask("all").unwrap();
    for i in 0..sim.particles.n_local() {
        if sim.particles.kind[i] == 3 {
            sim.particles.mask[i] |= wall;
        }
    }
    sim.add_fix(NamedFix {
        id: "walls".into(),
        group: wall,
        fix: Fix::SetForce {
            f: [Some(Value::Const(0.0)); 3],
            region: None,
        },
    });
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: all,
        fix: Fix::Meso,
    });
    sim.dt = 1e-4;
    sim.fused_enabled = fused;
    sim
}

/// Per particle, sorted by id: ρ, c, f, dρ/dt, de/dt.
type State = Vec<(u64, f64, DVec3, DVec3, f64, f64)>;

fn state(sim: &Simulation) -> State {
    let p = &sim.particles;
    let mut s: State = (0..p.n_local())
        .map(|i| (p.id[i], p.rho[i], p.colour[i], p.f[i], p.drho[i], p.de[i]))
        .collect();
    s.sort_by_key(|r| r.0);
    s
}

/// Largest difference of each quantity relative to its largest magnitude (ρ, c, f, dρ/dt,
/// de/dt), and of the pair virial relative to its length.
fn compare(c: &Case, steps: u64) -> [f64; 6] {
    let mut general = build(c, false);
    let mut fused = build(c, true);
    general.run(steps, &mut WantVirial).unwrap();
    fused.run(steps, &mut WantVirial).unwrap();
    let (wg, wf) = (general.virial().unwrap(), fused.virial().unwrap());
    assert_eq!(wg.0, wf.0);
    assert!(wg.1.length() > 0.0, "the virial under test is there");
    let rel_virial = (wg.1 - wf.1).length() / wg.1.length();
    assert_eq!(general.path(), "general");
    assert_eq!(fused.path(), "fused", "the fused path must accept this mix");
    let (a, b) = (state(&general), state(&fused));
    let mut worst = [0.0f64; 5];
    let mut scale = [0.0f64; 5];
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.0, y.0);
        let d = [
            (x.1 - y.1).abs(),
            (x.2 - y.2).length(),
            (x.3 - y.3).length(),
            (x.4 - y.4).abs(),
            (x.5 - y.5).abs(),
        ];
        let m = [x.1.abs(), x.2.length(), x.3.length(), x.4.abs(), x.5.abs()];
        for k in 0..5 {
            worst[k] = worst[k].max(d[k]);
            scale[k] = scale[k].max(m[k]);
        }
    }
    let rel: [f64; 6] = std::array::from_fn(|k| {
        if k == 5 {
            rel_virial
        } else if scale[k] > 0.0 {
            worst[k] / scale[k]
        } else {
            worst[k]
        }
    });
    // the terms under test are there: forces and (with conduction) de are non-zero
    assert!(scale[2] > 0.0 && scale[1] > 0.0 && scale[0] > 0.0);
    if c.heat.is_some() {
        assert!(scale[4] > 0.0);
    }
    rel
}

fn check(name: &str, c: &Case, steps: u64) {
    let rel = compare(c, steps);
    println!(
        "{name}: relative differences ρ {:.1e} c {:.1e} f {:.1e} dρ/dt {:.1e} de/dt {:.1e} virial {:.1e}",
        rel[0], rel[1], rel[2], rel[3], rel[4], rel[5]
    );
    for (k, what) in ["rho", "colour", "force", "drho", "de", "virial"]
        .iter()
        .enumerate()
    {
        assert!(
            rel[k] <= 1e-12,
            "{name}: {what} differs by {:.3e} of its largest value",
            rel[k]
        );
    }
}

const BASE: Case = Case {
    dim: 2,
    h: [3.0, 3.0, 3.0, 3.0],
    reference: false,
    contact_angle: false,
    heat: None,
    every: 1,
};

#[test]
fn corrected_stress_with_rigid_walls_2d() {
    check("corrected 2-D", &BASE, 0);
    check("corrected 2-D, 3 steps", &BASE, 3);
}

#[test]
fn reference_stress_2d_and_3d() {
    check(
        "reference 2-D",
        &Case {
            reference: true,
            ..BASE
        },
        2,
    );
    check(
        "reference 3-D",
        &Case {
            reference: true,
            dim: 3,
            ..BASE
        },
        2,
    );
}

#[test]
fn corrected_stress_3d() {
    check("corrected 3-D", &Case { dim: 3, ..BASE }, 2);
}

#[test]
fn contact_angle_and_mixed_cutoffs() {
    let c = Case {
        contact_angle: true,
        h: [3.0, 3.4, 2.6, 3.2],
        ..BASE
    };
    check("contact angle, mixed cutoffs", &c, 2);
}

#[test]
fn conduction_with_and_without_clamp() {
    let plain = Case {
        heat: Some(None),
        ..BASE
    };
    check("conduction 2-D", &plain, 2);
    check("conduction 3-D", &Case { dim: 3, ..plain }, 1);
    let clamp = Clamp { kind: 2, tc: 1.5 };
    check(
        "phase-change clamp",
        &Case {
            heat: Some(Some(clamp)),
            ..BASE
        },
        2,
    );
}

/// Density every 2 steps and colour every 3: the passes that do not run reuse the last sums
/// in both paths alike.
#[test]
fn sums_every_n_steps() {
    let c = Case {
        every: 2,
        heat: Some(None),
        h: [3.0, 3.3, 2.8, 3.0],
        ..BASE
    };
    check("every 2 / 3", &c, 5);
}
