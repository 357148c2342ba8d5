//! The two cases `meniscus bench` times, built through the engine's API: the lecture's
//! contact-angle case (2-D, case 2) and the reference's square_to_sphere. They are the same
//! set-ups, particle for particle and coefficient for coefficient, as the research crate's
//! validation cases of those names, so that the figures of both compare.

use sph::fixes::{Fix, NamedFix, Value};
use sph::lattice::{Lattice, LatticeStyle};
use sph::physics::StyleKind;
use sph::{timestep, Boundary, DVec3, Domain, ParticleInit, Simulation};
use sph::{Coeff, ForceField, StyleEntry};

/// The lecture's contact-angle case 2 at `nx` sites per unit length: box (1 + 6dx)², square
/// lattice offset by half a spacing, three wall rows (type 3) at the bottom and the top held
/// by `setforce 0 0 0`, gas (type 1) and a half-disc droplet R = 0.1875 (type 2) on the bottom
/// wall; ρ = 1, c = 10, η = 0.05, γ = 1 for all types, α_gd = α_gw = 1, α_dw = 0.5.
pub fn contact_angle(nx: usize) -> Simulation {
    let dx = 1.0 / nx as f64;
    let side = 1.0 + 6.0 * dx;
    let lo = DVec3::new(0.0, 0.0, -1e-3);
    let hi = DVec3::new(side, side, 1e-3);
    let mut sim = periodic_box(2, lo, hi, 3);
    let mut lat = Lattice::new(LatticeStyle::Sq, dx, false, 2);
    lat.origin = [0.5, 0.5, 0.0];
    let (ylo, yhi) = (3.0 * dx, 1.0 + 3.0 * dx);
    let (centre, radius) = (0.5 * side, 0.1875f64);
    let wall_bit = sim.groups.find_or_create("wall").expect("group");
    let fluid_bit = sim.groups.find_or_create("fluid").expect("group");
    for x in lat.points(sim.domain.lo, sim.domain.hi, 2, [false; 3]) {
        let kind = if x.y < ylo || x.y > yhi {
            3
        } else if (x.x - centre).powi(2) + (x.y - ylo).powi(2) <= radius.powi(2) {
            2
        } else {
            1
        };
        add(&mut sim, x, kind, dx * dx);
    }
    let p = &mut sim.particles;
    for i in 0..p.n_local() {
        p.mask[i] |= if p.kind[i] == 3 { wall_bit } else { fluid_bit };
    }
    let alpha = [
        [0.0; 4],
        [0.0, 0.0, 1.0, 1.0],
        [0.0, 1.0, 0.0, 0.5],
        [0.0, 1.0, 0.5, 0.0],
    ];
    multiphase_stack(&mut sim, 3.0 * dx, 1.0, &alpha);
    sim.add_fix(NamedFix {
        id: "wall".into(),
        group: wall_bit,
        fix: Fix::SetForce {
            f: [Some(Value::Const(0.0)); 3],
            region: None,
        },
    });
    integrate(&mut sim, dx, 1.0);
    sim
}

/// The reference's square_to_sphere case in `dim` dimensions: a square (cube) of side 0.4
/// (type 2) in a periodic unit box of type 1, ρ = 1, c = 10, η = 0.05, γ = 7, α = 0.2,
/// h = 3dx, `nx` sites per unit length on a lattice without origin shift.
pub fn square_to_sphere(nx: usize, dim: usize) -> Simulation {
    let dx = 1.0 / nx as f64;
    let hi = DVec3::new(1.0, 1.0, if dim == 3 { 1.0 } else { 1e-3 });
    let lo = if dim == 3 {
        DVec3::ZERO
    } else {
        DVec3::new(0.0, 0.0, -1e-3)
    };
    let mut sim = periodic_box(dim, lo, hi, 2);
    let style = if dim == 2 {
        LatticeStyle::Sq
    } else {
        LatticeStyle::Sc
    };
    let lat = Lattice::new(style, dx, false, dim);
    for x in lat.points(sim.domain.lo, sim.domain.hi, dim, [false; 3]) {
        let d = x - DVec3::new(0.5, 0.5, 0.5);
        let inside = d.x.abs() <= 0.2 && d.y.abs() <= 0.2 && (dim == 2 || d.z.abs() <= 0.2);
        add(&mut sim, x, if inside { 2 } else { 1 }, dx.powi(dim as i32));
    }
    let alpha = [
        [0.0; 4],
        [0.0, 0.0, 0.2, 0.0],
        [0.0, 0.2, 0.0, 0.0],
        [0.0; 4],
    ];
    multiphase_stack(&mut sim, 3.0 * dx, 7.0, &alpha);
    integrate(&mut sim, dx, 0.2);
    sim
}

fn periodic_box(dim: usize, lo: DVec3, hi: DVec3, ntypes: u32) -> Simulation {
    let domain = Domain::new(dim, lo, hi, [Boundary::Periodic; 3]);
    Simulation::new(domain, ntypes, false).expect("valid box")
}

fn add(sim: &mut Simulation, x: DVec3, kind: u32, mass: f64) {
    let mut p = ParticleInit::new(x, kind, 0);
    p.rho = 1.0;
    p.mass = mass;
    sim.add_particle(p).expect("valid particle");
}

/// The reference's multiphase stack (rhosum/multiphase 1, colorgradient 1,
/// taitwater/multiphase, surfacetension) with cutoff `h` on all type pairs: ρ₀ = 1, c = 10,
/// η = 0.05, Tait exponent `gamma`, p_b = 0 for every type; `alpha[i][j]` the tension of the
/// i–j interface (1-based types).
fn multiphase_stack(sim: &mut Simulation, h: f64, gamma: f64, alpha: &[[f64; 4]; 4]) {
    let nt = sim.ntypes;
    let kinds = [
        (StyleKind::RhoSumMultiphase, 1),
        (StyleKind::ColorGradient, 1),
        (StyleKind::TaitWaterMultiphase, 0),
        (StyleKind::SurfaceTension, 0),
    ];
    let styles = kinds.map(|(kind, every)| StyleEntry { kind, every });
    let mut ff = ForceField::new(sim.domain.dim, nt as usize, &styles).expect("valid styles");
    // the harmonic mean of two equal viscosities, as the research stack computes it
    let eta = 2.0 * 0.05 * 0.05 / (0.05 + 0.05);
    for i in 1..=nt {
        for j in i..=nt {
            let coeffs = [
                Coeff::RhoSumMultiphase { h },
                Coeff::ColorGradient {
                    h,
                    alpha: alpha[i as usize][j as usize],
                },
                Coeff::TaitWaterMultiphase {
                    rho0: 1.0,
                    c0: 10.0,
                    eta,
                    gamma,
                    h,
                    pb: 0.0,
                },
                Coeff::SurfaceTension { h },
            ];
            for ((kind, _), c) in kinds.into_iter().zip(coeffs) {
                ff.set_coeff(kind, i, j, c).expect("valid coefficients");
            }
        }
    }
    sim.forcefield = Some(ff);
}

/// `fix meso` on everything, and dt from the viscous, capillary (tension `alpha`) and
/// acoustic limits of ρ = 1, η = 0.05, c = 10.
fn integrate(sim: &mut Simulation, dx: f64, alpha: f64) {
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1.0, 0.05),
        timestep::capillary(dx, 1.0, alpha),
        timestep::acoustic(dx, 10.0),
    ]);
}
