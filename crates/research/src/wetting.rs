//! The lecture's contact-angle case and its variants: a droplet on flat walls, in 2-D or
//! 3-D, with pair tensions or an angle input, gravity, another start shape, a background
//! pressure or a wall out of step with the lattice.

use crate::sizing::cap_of_half_ball;
use crate::stack::{multiphase_stack_with, Phase};
use sph::fixes::{Fix, NamedFix, Value};
use sph::lattice::{Lattice, LatticeStyle};
use sph::physics::StyleKind;
use sph::Coeff;
use sph::{timestep, Boundary, DVec3, Domain, ParticleInit, Simulation};

/// The lecture's contact-angle case (reference example contact_angle): box (1 + 6dx)² with
/// `lattice sq dx origin 0.5 0.5`, three wall rows (type 3) at the bottom and top, gas
/// (type 1), a half-disc droplet R = 0.1875 (type 2) on the bottom wall; ρ = 1, c = 10,
/// η = 0.05 for all types, α_gd = α_gw = 1 and the given α_dw; walls held by setforce 0 0 0
/// (group bit 1); dt from the viscous, capillary (largest α) and acoustic limits.
/// Returns the simulation and the height of the wall surface.
pub fn contact_angle(nx: usize, alpha_dw: f64) -> (Simulation, f64) {
    wetting(
        nx,
        &WettingCase {
            wall: WallModel::Tensions {
                gd: 1.0,
                gw: 1.0,
                dw: alpha_dw,
            },
            ..WettingCase::default()
        },
    )
}

/// How the wall of [`wetting`] wets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WallModel {
    /// The three pair tensions α_gd, α_gw, α_dw (`sph/colorgradient` on the wall pairs).
    Tensions {
        /// Gas–droplet tension.
        gd: f64,
        /// Gas–wall tension.
        gw: f64,
        /// Droplet–wall tension.
        dw: f64,
    },
    /// The contact angle θ (degrees, through the droplet) as an input (`sph/contactangle`),
    /// with the gas–droplet tension α_gd.
    Angle {
        /// Contact angle, degrees.
        theta: f64,
        /// Gas–droplet tension.
        gd: f64,
    },
}

/// The set-up of [`wetting`] (default: the lecture's case 2 with the corrected stress).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WettingCase {
    /// Wall model (default: case 2, α = 1, 1, 0.5).
    pub wall: WallModel,
    /// Use `sph/surfacetension/reference` (the reference's exact stress) (default: false).
    pub reference: bool,
    /// Gravity on the fluids, pointing towards the bottom wall (default: 0). Gas and droplet
    /// have the same density, so on both its weight is balanced by buoyancy and the shape does
    /// not change (Bond number 0); with `weightless_gas` it acts on the droplet only.
    pub gravity: f64,
    /// Gravity acts on the droplet only, as for a gas of negligible density: the Bond number
    /// is ρ g R²/α (default: false).
    pub weightless_gas: bool,
    /// Droplet radius of the initial half-disc (3-D: hemisphere) (default: 0.1875); with
    /// `start_angle` the radius of the half-disc whose area (hemisphere whose volume) the
    /// initial cap keeps.
    pub radius: f64,
    /// Sound speed of every phase (default: 10, the reference's).
    pub c0: f64,
    /// Initial shape: `None` the half-disc of `radius` (the lecture's, default); `Some(θ)` a
    /// circular cap of the same area π·radius²/2 (3-D: a spherical cap of the hemisphere's
    /// volume 2π·radius³/3) meeting the wall at θ degrees (through the droplet,
    /// 0 < θ < 180), e.g. the target angle so the droplet need not spread or dewet from 90°
    /// first. Lattice particles inside the cap are droplet.
    pub start_angle: Option<f64>,
    /// The pressure of every phase at its reference density, p(ρ₀) = B(1 − p_b) of the Tait
    /// EOS (γ = 1, B = ρ₀c²): `None` the lecture's p_b = 0, i.e. p(ρ₀) = ρ₀c² (default);
    /// `Some(p)` sets p_b = 1 − p/B, the same sound speed and time step at another pressure
    /// level. A uniform pressure exerts no force on a continuum, but in SPH it acts on every
    /// particle whose neighbours are not evenly spaced, pushing it towards even spacing; a
    /// higher level damps the particle-scale vortex at the contact line (docs/wetting.md
    /// §6.1; [`crate::stable_background_pressure`] gives the largest level the time step allows).
    pub background_pressure: Option<f64>,
    /// Dimension, 2 or 3 (default: 2). In 3-D the box is periodic in x and y with lateral
    /// side 1 (`nx` lattice sites), the walls are three particle layers at the bottom and top
    /// in z, the droplet is a hemisphere of `radius` (or a spherical cap of its volume), and
    /// gravity points along −z: the wall normal is always the last axis.
    pub dim: usize,
    /// Distance between the two wall surfaces (default: 1, the lecture's); in 3-D a lower box
    /// (e.g. 0.6) saves particles.
    pub fluid_height: f64,
    /// Lateral side of the 3-D box (default: 1), rounded to a whole number of spacings so that
    /// the lattice is periodic; a smaller box saves particles where the droplet's base leaves
    /// room. Not used in 2-D, whose box is the lecture's 1 + 6dx.
    pub side: f64,
    /// Spacing of the wall's particles along the wall, in units of dx (default: 1, the wall
    /// on the lattice sites, as the lecture's script builds it). Another value puts each of the
    /// wall's rows (at the lattice's heights) on a grid of `round(side/(pitch·dx))` sites per
    /// lateral axis, with the mass of its area: a wall whose corrugation is not in step with
    /// the fluid's lattice.
    pub wall_pitch: f64,
}

impl Default for WettingCase {
    fn default() -> Self {
        WettingCase {
            wall: WallModel::Tensions {
                gd: 1.0,
                gw: 1.0,
                dw: 0.5,
            },
            reference: false,
            gravity: 0.0,
            weightless_gas: false,
            radius: 0.1875,
            c0: 10.0,
            start_angle: None,
            background_pressure: None,
            dim: 2,
            fluid_height: 1.0,
            side: 1.0,
            wall_pitch: 1.0,
        }
    }
}

/// The lecture's contact-angle geometry (see [`contact_angle`]) with any wall model, the
/// reference or the corrected stress, and optional gravity, in 2-D or (`case.dim = 3`) its
/// 3-D analogue: a hemisphere or spherical cap on the bottom of three wall layers (z), the box
/// periodic in x and y (`WettingCase::dim`). The time step includes every tension (the
/// reference's script leaves α_dw out). Returns the simulation and the height of the wall
/// surface (y in 2-D, z in 3-D).
pub fn wetting(nx: usize, case: &WettingCase) -> (Simulation, f64) {
    let dim = case.dim;
    assert!(dim == 2 || dim == 3, "wetting case in {dim} dimensions");
    let dx = 1.0 / nx as f64;
    // the lecture's 2-D box is (1 + 6dx)²; in 3-D the lateral side is a whole number of sites
    // (`nx` for the default side 1), so that the lattice is periodic
    let side = if dim == 2 {
        1.0 + 6.0 * dx
    } else {
        (case.side * nx as f64).round().max(1.0) * dx
    };
    let (mut sim, domain, lat) = wetting_box(dim, side, case.fluid_height + 6.0 * dx, dx);
    let up = dim - 1;
    let (ylo, yhi) = (3.0 * dx, case.fluid_height + 3.0 * dx);
    let centre = 0.5 * side;
    let wall_bit = sim.groups.find_or_create("wall").expect("group");
    let fluid_bit = sim.groups.find_or_create("fluid").expect("group");
    // the droplet: a circle (sphere) of radius `rc` centred `yc` above the wall surface, cut
    // by the wall
    let (rc, yc) = match case.start_angle {
        None => (case.radius, 0.0),
        Some(theta) => cap_of_half_ball(case.radius, theta, dim),
    };
    let on_lattice = case.wall_pitch == 1.0;
    let mut wall_heights = Vec::new();
    for x in lat.points(domain.lo, domain.hi, dim, [false; 3]) {
        let height = x[up];
        let lateral2: f64 = (0..up).map(|k| (x[k] - centre).powi(2)).sum();
        let kind = if height < ylo || height > yhi {
            if !on_lattice {
                // the wall's rows are placed below, at the lattice's heights
                if !wall_heights.contains(&height) {
                    wall_heights.push(height);
                }
                continue;
            }
            3
        } else if lateral2 + (height - ylo - yc).powi(2) <= rc.powi(2) {
            2
        } else {
            1
        };
        let mut p = ParticleInit::new(x, kind, 0);
        p.rho = 1.0;
        p.mass = dx.powi(dim as i32);
        sim.add_particle(p).expect("valid particle");
    }
    if !on_lattice {
        assert!(case.wall_pitch > 0.0, "wall pitch {}", case.wall_pitch);
        let m = (side / (case.wall_pitch * dx)).round().max(1.0) as usize;
        let step = side / m as f64;
        let sites = if dim == 3 { m * m } else { m };
        for &height in &wall_heights {
            for k in 0..sites {
                let mut x = DVec3::ZERO;
                x[0] = (k % m) as f64 * step + 0.5 * step;
                if dim == 3 {
                    x[1] = (k / m) as f64 * step + 0.5 * step;
                }
                x[up] = height;
                let mut p = ParticleInit::new(x, 3, 0);
                p.rho = 1.0;
                p.mass = dx * step.powi(dim as i32 - 1);
                sim.add_particle(p).expect("valid particle");
            }
        }
    }
    group_wall_and_fluid(&mut sim, wall_bit, fluid_bit);
    let weighed = if case.weightless_gas {
        let bit = sim.groups.find_or_create("droplet").expect("group");
        let p = &mut sim.particles;
        for i in 0..p.n_local() {
            if p.kind[i] == 2 {
                p.mask[i] |= bit;
            }
        }
        bit
    } else {
        fluid_bit
    };
    install_wetting_physics(
        &mut sim,
        case.wall,
        case.reference,
        case.c0,
        dx,
        wall_bit,
        (case.gravity, weighed),
    );
    if let Some(p) = case.background_pressure {
        set_background_pressure(&mut sim, p, case.c0, dx);
    }
    (sim, ylo)
}

/// Re-sets `sph/taitwater/multiphase` of the three wetting types (ρ₀ = 1, γ = 1, η = 0.05,
/// h = 3dx) with the p_b that gives the pressure `p` at ρ₀: `p_b = 1 − p/(ρ₀c²)`.
fn set_background_pressure(sim: &mut Simulation, p: f64, c0: f64, dx: f64) {
    let ff = sim.forcefield.as_mut().expect("force field");
    for i in 1..=3 {
        for j in i..=3 {
            let c = Coeff::TaitWaterMultiphase {
                rho0: 1.0,
                c0,
                eta: 0.05,
                gamma: 1.0,
                h: 3.0 * dx,
                pb: 1.0 - p / (c0 * c0),
            };
            ff.set_coeff(StyleKind::TaitWaterMultiphase, i, j, c)
                .expect("valid coefficients");
        }
    }
}

/// The periodic box of the wetting cases with three types: `[0, side] × [0, height]` in 2-D,
/// `[0, side]² × [0, height]` in 3-D (the last axis is the wall normal), and the square (cubic)
/// lattice of spacing `dx` offset by half a spacing (`lattice sq dx origin 0.5 0.5`).
pub(crate) fn wetting_box(
    dim: usize,
    side: f64,
    height: f64,
    dx: f64,
) -> (Simulation, Domain, Lattice) {
    let (lo, hi, style, origin) = if dim == 3 {
        (
            DVec3::ZERO,
            DVec3::new(side, side, height),
            LatticeStyle::Sc,
            [0.5; 3],
        )
    } else {
        (
            DVec3::new(0.0, 0.0, -1e-3),
            DVec3::new(side, height, 1e-3),
            LatticeStyle::Sq,
            [0.5, 0.5, 0.0],
        )
    };
    let domain = Domain::new(dim, lo, hi, [Boundary::Periodic; 3]);
    let sim = Simulation::new(domain.clone(), 3, false).expect("valid box");
    let mut lat = Lattice::new(style, dx, false, dim);
    lat.origin = origin;
    (sim, domain, lat)
}

/// Puts the particles of type 3 (the wall) into group `wall_bit` and all others into
/// `fluid_bit`.
pub(crate) fn group_wall_and_fluid(sim: &mut Simulation, wall_bit: u32, fluid_bit: u32) {
    let p = &mut sim.particles;
    for i in 0..p.n_local() {
        p.mask[i] |= if p.kind[i] == 3 { wall_bit } else { fluid_bit };
    }
}

/// The physics of the wetting cases ([`wetting`], [`crate::cylinder`]): three phases of ρ = 1, c0,
/// η = 0.05, γ = 1, p_b = 0 (gas 1, droplet 2, wall 3), h = 3dx, the wall model's tensions
/// (with `sph/contactangle` for an angle input), the wall group held by `fix setforce 0 0 0`
/// as the reference's scripts hold theirs (so the rigid-wall model finds it), gravity `g`
/// towards −y on the group bit given with it (none for g = 0), `fix meso`, and dt from the
/// viscous, capillary (largest tension; the reference's script leaves α_dw out) and acoustic
/// limits.
pub(crate) fn install_wetting_physics(
    sim: &mut Simulation,
    wall: WallModel,
    reference: bool,
    c0: f64,
    dx: f64,
    wall_bit: u32,
    (gravity, fluid_bit): (f64, u32),
) {
    let h = 3.0 * dx;
    let ph = Phase {
        rho0: 1.0,
        c0,
        eta: 0.05,
        gamma: 1.0,
        pb: 0.0,
    };
    let (gd, gw, dw) = match wall {
        WallModel::Tensions { gd, gw, dw } => (gd, gw, dw),
        WallModel::Angle { gd, .. } => (gd, 0.0, 0.0),
    };
    let a = vec![
        vec![0.0; 4],
        vec![0.0, 0.0, gd, gw],
        vec![0.0, gd, 0.0, dw],
        vec![0.0, gw, dw, 0.0],
    ];
    let surface = if reference {
        StyleKind::SurfaceTensionReference
    } else {
        StyleKind::SurfaceTension
    };
    let angle = match wall {
        WallModel::Angle { theta, .. } => Some(theta),
        WallModel::Tensions { .. } => None,
    };
    multiphase_stack_with(sim, h, &[ph, ph, ph], &a, surface, angle.is_some());
    let mut tmax = gd.max(gw).max(dw);
    if let Some(theta) = angle {
        let ff = sim.forcefield.as_mut().expect("force field");
        ff.set_coeff(
            StyleKind::ContactAngle,
            2,
            3,
            Coeff::ContactAngle { theta, against: 1 },
        )
        .expect("valid contact angle");
        tmax = gd;
    }
    sim.add_fix(NamedFix {
        id: "wall".into(),
        group: wall_bit,
        fix: Fix::SetForce {
            f: [Some(Value::Const(0.0)); 3],
            region: None,
        },
    });
    if gravity != 0.0 {
        sim.add_fix(NamedFix {
            id: "gravity".into(),
            group: fluid_bit,
            fix: Fix::Gravity {
                magnitude: Value::Const(gravity),
                // towards the bottom wall: −y in 2-D, −z in 3-D
                direction: if sim.domain.dim == 3 {
                    DVec3::new(0.0, 0.0, -1.0)
                } else {
                    DVec3::new(0.0, -1.0, 0.0)
                },
            },
        });
    }
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1.0, 0.05),
        timestep::capillary(dx, 1.0, tmax),
        timestep::acoustic(dx, c0),
    ]);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A wall out of step with the lattice (`wall_pitch`): the same fluid sites and droplet,
    /// the wall's rows at the lattice's heights with `round(side/(pitch·dx))` particles each,
    /// spaced evenly along the periodic side, and the lattice wall's total mass.
    #[test]
    fn wall_pitch_moves_only_the_wall_particles() {
        let nx = 40;
        for dim in [2, 3] {
            let base = WettingCase {
                dim,
                fluid_height: if dim == 3 { 0.5 } else { 1.0 },
                ..WettingCase::default()
            };
            let (a, ya) = wetting(nx, &base);
            let pitched = WettingCase {
                wall_pitch: 0.93,
                ..base
            };
            let (b, yb) = wetting(nx, &pitched);
            assert_eq!(ya, yb);
            // the fluid (type, rounded position) sorted, the wall's mass, its distinct row
            // heights and its positions
            let split = |sim: &Simulation| {
                let p = &sim.particles;
                let mut fluid = Vec::new();
                let (mut mass, mut wall) = (0.0, Vec::new());
                for i in 0..p.n_local() {
                    if p.kind[i] == 3 {
                        mass += p.mass[i];
                        wall.push(p.x[i]);
                    } else {
                        fluid.push((p.kind[i], p.x[i].to_array().map(|c| (c * 1e9) as i64)));
                    }
                }
                fluid.sort();
                let mut heights: Vec<f64> = wall.iter().map(|x| x[dim - 1]).collect();
                heights.sort_by(f64::total_cmp);
                heights.dedup_by(|x, y| (*x - *y).abs() < 1e-12);
                (fluid, mass, heights, wall)
            };
            let (fa, ma, ha, _) = split(&a);
            let (fb, mb, hb, wb) = split(&b);
            assert_eq!(fa, fb, "{dim}-D: the fluid moved");
            assert!(
                (mb / ma - 1.0).abs() < 1e-12,
                "{dim}-D wall mass {mb} against {ma}"
            );
            assert_eq!(ha, hb, "{dim}-D: the rows' heights");
            let side = a.domain.hi.x - a.domain.lo.x;
            let m = (side / (0.93 / nx as f64)).round() as usize;
            assert_eq!(wb.len(), ha.len() * m.pow(dim as u32 - 1));
            let step = side / m as f64;
            for x in &wb {
                let k = x.x / step - 0.5;
                assert!(
                    (k - k.round()).abs() < 1e-9,
                    "{dim}-D: {x:?} off the wall's grid"
                );
            }
        }
    }
}
