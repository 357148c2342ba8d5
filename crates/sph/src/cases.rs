//! Ready-made cases built through the public API, shared by tests, benchmarks and the
//! `meniscus bench` command: the same set-ups the reference examples build with scripts.

use crate::fixes::{Fix, NamedFix, Value};
use crate::lattice::{Lattice, LatticeStyle};
use crate::physics::StyleKind;
use crate::{timestep, Boundary, DVec3, Domain, ParticleInit, Simulation};
use crate::{Coeff, ForceField, StyleEntry};

pub mod cylinder;

/// Per-type parameters of the multiphase stack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Phase {
    /// Reference density ρ₀ (also the initial density).
    pub rho0: f64,
    /// Sound speed.
    pub c0: f64,
    /// Dynamic viscosity (unlike pairs take the harmonic mean).
    pub eta: f64,
    /// Tait exponent.
    pub gamma: f64,
    /// Background pressure (dimensionless).
    pub pb: f64,
}

/// Installs the reference's multiphase stack (rhosum/multiphase 1, colorgradient 1,
/// taitwater/multiphase, surfacetension) with cutoff `h` on all type pairs; `alpha[i][j]` is
/// the tension of the i–j interface (1-based; like pairs usually 0).
pub fn multiphase_stack(sim: &mut Simulation, h: f64, phases: &[Phase], alpha: &[Vec<f64>]) {
    multiphase_stack_with(sim, h, phases, alpha, StyleKind::SurfaceTension, false);
}

/// [`multiphase_stack`] with the given surface-tension style (`SurfaceTension` or
/// `SurfaceTensionReference`) and optionally `sph/contactangle` on the `pair_style` line.
pub fn multiphase_stack_with(
    sim: &mut Simulation,
    h: f64,
    phases: &[Phase],
    alpha: &[Vec<f64>],
    surface: StyleKind,
    contact_angle: bool,
) {
    let nt = sim.ntypes;
    let mut styles = vec![
        StyleEntry {
            kind: StyleKind::RhoSumMultiphase,
            every: 1,
        },
        StyleEntry {
            kind: StyleKind::ColorGradient,
            every: 1,
        },
        StyleEntry {
            kind: StyleKind::TaitWaterMultiphase,
            every: 0,
        },
        StyleEntry {
            kind: surface,
            every: 0,
        },
    ];
    if contact_angle {
        styles.push(StyleEntry {
            kind: StyleKind::ContactAngle,
            every: 0,
        });
    }
    let mut ff = ForceField::new(sim.domain.dim, nt as usize, &styles).expect("valid styles");
    for i in 1..=nt {
        for j in i..=nt {
            let (a, b) = (phases[i as usize - 1], phases[j as usize - 1]);
            let eta = if a.eta + b.eta > 0.0 {
                2.0 * a.eta * b.eta / (a.eta + b.eta)
            } else {
                0.0
            };
            let set =
                |ff: &mut ForceField, k, c| ff.set_coeff(k, i, j, c).expect("valid coefficients");
            set(
                &mut ff,
                StyleKind::RhoSumMultiphase,
                Coeff::RhoSumMultiphase { h },
            );
            set(
                &mut ff,
                StyleKind::ColorGradient,
                Coeff::ColorGradient {
                    h,
                    alpha: alpha[i as usize][j as usize],
                },
            );
            set(
                &mut ff,
                StyleKind::TaitWaterMultiphase,
                Coeff::TaitWaterMultiphase {
                    rho0: a.rho0,
                    c0: a.c0,
                    eta,
                    gamma: a.gamma,
                    h,
                    pb: a.pb,
                },
            );
            set(&mut ff, surface, Coeff::SurfaceTension { h });
        }
    }
    sim.forcefield = Some(ff);
}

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
    /// §6.1; [`stable_background_pressure`] gives the largest level the time step allows).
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

/// The largest background pressure that the time step `dt` keeps stable at spacing `dx` and
/// density `rho`: `p = ρ (0.4 dx/dt)²`. A uniform pressure p acts on the particle arrangement
/// like a sound speed √(p/ρ) on the particle scale (the force on a particle displaced from
/// even spacing grows with p/dx), so explicit integration needs √(p/ρ)·dt/dx below about
/// 2/π ≈ 0.64 (measured: at nx = 60 a level of 2500, √(p/ρ)dt/dx = 0.66, went unstable); 0.4
/// keeps a margin. With the capillary step `dt = ¼√(ρdx³/(6α))` this is `p = 15.4 α/dx`.
pub fn stable_background_pressure(dx: f64, dt: f64, rho: f64) -> f64 {
    rho * (0.4 * dx / dt).powi(2)
}

/// The circular cap of area π r²/2 (the half-disc of radius `r`) meeting a wall at `theta_deg`
/// (through the cap): returns its circle radius R and the height of its centre above the wall,
/// −R cos θ. The cap's area is R²(θ − sin θ cos θ).
pub fn cap_of_half_disc_area(r: f64, theta_deg: f64) -> (f64, f64) {
    assert!(
        theta_deg > 0.0 && theta_deg < 180.0,
        "cap angle {theta_deg}° outside (0°, 180°)"
    );
    let t = theta_deg.to_radians();
    let big_r = r * (0.5 * std::f64::consts::PI / (t - t.sin() * t.cos())).sqrt();
    (big_r, -big_r * t.cos())
}

/// The spherical cap of the volume 2π r³/3 (the hemisphere of radius `r`) meeting a wall at
/// `theta_deg` (through the cap): returns its sphere radius R and the height of its centre
/// above the wall, −R cos θ. The cap's volume is (π R³/3)(2 + cos θ)(1 − cos θ)².
pub fn cap_of_hemisphere_volume(r: f64, theta_deg: f64) -> (f64, f64) {
    assert!(
        theta_deg > 0.0 && theta_deg < 180.0,
        "cap angle {theta_deg}° outside (0°, 180°)"
    );
    let c = theta_deg.to_radians().cos();
    let big_r = r * (2.0 / ((2.0 + c) * (1.0 - c).powi(2))).cbrt();
    (big_r, -big_r * c)
}

/// The cap of the case's initial droplet at `theta_deg` in dimension `dim`: the area of the
/// half-disc (2-D) or the volume of the hemisphere (3-D) of radius `r`.
pub fn cap_of_half_ball(r: f64, theta_deg: f64, dim: usize) -> (f64, f64) {
    if dim == 3 {
        cap_of_hemisphere_volume(r, theta_deg)
    } else {
        cap_of_half_disc_area(r, theta_deg)
    }
}

/// The sound speed that keeps the density of a droplet of radius `radius` within `delta` of ρ
/// under its Laplace pressure σκ, κ = (d − 1)/R: `c = √(σκ/(ρ δ))`. This is the weakly
/// compressible condition of Morris, Fox & Zhu (1997), `c² ≥ (pressure scale)/(ρ δ)`, with the
/// capillary pressure as the scale. The lecture's c = 10 with α = 1 gives δ = 5–7 % for its
/// droplet at 120°–150°, and the wetting error that follows from it (docs/wetting.md §5).
pub fn laplace_sound_speed(alpha: f64, radius: f64, rho: f64, delta: f64, dim: usize) -> f64 {
    (alpha * (dim as f64 - 1.0) / (radius * rho * delta)).sqrt()
}

/// The sound speed below which the interface layers of a stress-based surface tension go
/// under net tension at spacing `dx`. An interface particle carries a surface stress |c| of
/// about 0.5 α/dx (h = 3dx; largest |c| 64 at nx = 121, 128 at nx = 241 in the lecture's case)
/// against the background pressure ρc² of the lecture's EOS (γ = 1, p_b = 0): at nx = 241 with
/// c = 10 that is 128 against 100, and the interface particles clump (docs/wetting.md §5). This
/// returns the c that keeps α/(ρc²dx) at the lecture's own nx = 121, c = 10 value, 1.21 (stress
/// 0.64 of the background pressure), where the lecture's case is known to work:
/// `c = 10 √(α/(ρ · 121 dx))`, so c ∝ dx^(−1/2) (7.07, 10, 14.14 at nx = 60, 121, 241 for
/// α = 1). The program warns at set-up where the ratio passes 1 (sph::compression).
pub fn interface_sound_speed(alpha: f64, dx: f64, rho: f64) -> f64 {
    10.0 * (alpha / (rho * 121.0 * dx)).sqrt()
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

/// The physics of the wetting cases ([`wetting`], [`cylinder`]): three phases of ρ = 1, c0,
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

/// The reference's square_to_sphere case: a square (2-D) or cube (3-D) of side 0.4 (type 2)
/// in a periodic unit box of type 1, ρ = 1, c = 10, η = 0.05, γ = 7, α = 0.2, h = 3dx,
/// `nx` particles per unit length (lattice without origin shift, as the reference).
pub fn square_to_sphere(nx: usize, dim: usize) -> Simulation {
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    let hi = DVec3::new(1.0, 1.0, if dim == 3 { 1.0 } else { 1e-3 });
    let lo = if dim == 3 {
        DVec3::ZERO
    } else {
        DVec3::new(0.0, 0.0, -1e-3)
    };
    let domain = Domain::new(dim, lo, hi, [Boundary::Periodic; 3]);
    let mut sim = Simulation::new(domain.clone(), 2, false).expect("valid box");
    let style = if dim == 2 {
        LatticeStyle::Sq
    } else {
        LatticeStyle::Sc
    };
    let lat = Lattice::new(style, dx, false, dim);
    for x in lat.points(lo, hi, dim, [false; 3]) {
        let d = x - DVec3::new(0.5, 0.5, 0.5);
        let inside = d.x.abs() <= 0.2 && d.y.abs() <= 0.2 && (dim == 2 || d.z.abs() <= 0.2);
        let mut p = ParticleInit::new(x, if inside { 2 } else { 1 }, 0);
        p.rho = 1.0;
        p.mass = dx.powi(dim as i32);
        sim.add_particle(p).expect("valid particle");
    }
    let ph = Phase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.05,
        gamma: 7.0,
        pb: 0.0,
    };
    let a = vec![vec![0.0; 3], vec![0.0, 0.0, 0.2], vec![0.0, 0.2, 0.0]];
    multiphase_stack(&mut sim, h, &[ph, ph], &a);
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1.0, 0.05),
        timestep::capillary(dx, 1.0, 0.2),
        timestep::acoustic(dx, 10.0),
    ]);
    sim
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
