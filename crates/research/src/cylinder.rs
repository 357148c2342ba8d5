//! A droplet on a curved wall: the lecture's wetting set-up (docs/wetting.md) with the flat
//! walls replaced by a rigid disc (the cross-section of a cylinder) in a fully periodic box.
//!
//! Geometry (2-D): box `[0, L]²` periodic, `lattice sq dx origin 0.5 0.5` (dx = 1/nx,
//! h = 3dx); a wall disc of radius `R_c` (type 3) centred at `(L/2, 0.4 L)`; gas (type 1)
//! everywhere else; a droplet (type 2): the lattice points outside the disc inside a circle of
//! radius `R` whose centre lies on the vertical line through the disc centre, at the distance
//! `D` that makes it meet the disc at `start_angle` (law of cosines,
//! `D² = R_c² + R² − 2 R_c R cos θ₀`), `R` chosen so that the droplet's area (the part of that
//! circle outside the disc) is `drop_area`. Only the wall particles within `h + dx` of the
//! disc's surface are created (the kernel of a fluid particle reaches `h` into the wall; the
//! wall density is held at ρ₀ by the rigid-wall model, so deeper particles are never seen).
//!
//! Physics as [`crate::wetting()`]: ρ = 1, c = 10 (default), η = 0.05, γ = 1, p_b = 0 for all
//! types; the wall held by `fix setforce 0 0 0` (group "wall"), which makes it a rigid wall of
//! the corrected model; wall wetting by pair tensions or by the angle input
//! (`sph/contactangle`); dt from the viscous, capillary (largest α) and acoustic limits.
//! Without gravity the equilibrium is a circular arc meeting the cylinder at Young's angle.

use crate::WallModel;
use sph::{DVec3, ParticleInit, Simulation};
use std::f64::consts::PI;

/// The set-up of [`droplet_on_cylinder`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CylinderCase {
    /// Wall model (default: the angle input θ = 90°, α_gd = 1).
    pub wall: WallModel,
    /// Use `sph/surfacetension/reference` (the reference's exact stress) (default: false).
    pub reference: bool,
    /// Radius `R_c` of the cylinder (the wall surface) (default: 0.2).
    pub cylinder_radius: f64,
    /// Area of the droplet (default: π 0.1875²/2, the lecture's initial half-disc).
    pub drop_area: f64,
    /// Angle (degrees, through the droplet) at which the initial droplet circle meets the
    /// cylinder (default: 90°, as the lecture's half-disc on a flat wall).
    pub start_angle: f64,
    /// Sound speed of every phase (default: 10).
    pub c0: f64,
    /// Side `L` of the periodic box (default: 1).
    pub side: f64,
    /// How the wall particles are placed (default: [`WallLattice::Square`]).
    pub wall_lattice: WallLattice,
}

/// Where the wall particles of [`droplet_on_cylinder`] and [`droplet_on_tilted_wall`] sit
/// (the fluid is on the square lattice either way).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum WallLattice {
    /// The square lattice sites inside the wall (as a script's `region` + `create_atoms`
    /// builds it): a cylinder's surface is a staircase whose steps are irregular along the
    /// circle, a tilted wall's a regular staircase (default).
    #[default]
    Square,
    /// Rows that follow the wall's surface, about dx apart and as deep as the square wall,
    /// staggered by half a spacing from row to row, mass ρ₀ × the area per particle: a wall
    /// whose surface is smooth. On the cylinder, concentric rings at radii
    /// `R_c − (k + ½)dx`, `round(2π r_k/dx)` particles each; on the tilted wall, straight
    /// lines parallel to it that fill the slab between the fluid's two volume surfaces.
    Rows,
}

impl Default for CylinderCase {
    fn default() -> Self {
        CylinderCase {
            wall: WallModel::Angle {
                theta: 90.0,
                gd: 1.0,
            },
            reference: false,
            cylinder_radius: 0.2,
            drop_area: 0.5 * PI * 0.1875 * 0.1875,
            start_angle: 90.0,
            c0: 10.0,
            side: 1.0,
            wall_lattice: WallLattice::Square,
        }
    }
}

/// The geometry that [`droplet_on_cylinder`] built (for the measurement).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CylinderGeometry {
    /// Centre of the cylinder.
    pub center: [f64; 2],
    /// Radius of the wall surface (the radius the disc of wall particles was cut with).
    pub radius: f64,
    /// Lattice spacing.
    pub dx: f64,
    /// Centre of the initial droplet circle.
    pub drop_center: [f64; 2],
    /// Radius of the initial droplet circle.
    pub drop_radius: f64,
    /// Number of droplet particles.
    pub drop_particles: usize,
}

/// Area of the intersection of two discs of radii `r1`, `r2` whose centres are `d` apart.
pub fn lens_area(r1: f64, r2: f64, d: f64) -> f64 {
    if d >= r1 + r2 {
        return 0.0;
    }
    if d <= (r1 - r2).abs() {
        return PI * r1.min(r2).powi(2);
    }
    let a1 = ((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1))
        .clamp(-1.0, 1.0)
        .acos();
    let a2 = ((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2))
        .clamp(-1.0, 1.0)
        .acos();
    let k = ((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2)).max(0.0);
    r1 * r1 * a1 + r2 * r2 * a2 - 0.5 * k.sqrt()
}

/// The droplet circle of area `area` outside a cylinder of radius `rc` that meets it at
/// `theta_deg` (through the droplet): returns its radius R and the distance D of its centre
/// from the cylinder's, `D² = R_c² + R² − 2 R_c R cos θ`. The area `πR² − lens(R, R_c, D)`
/// grows with R at fixed θ, so R is found by bisection.
pub fn drop_on_circle(rc: f64, theta_deg: f64, area: f64) -> (f64, f64) {
    assert!(
        theta_deg > 0.0 && theta_deg < 180.0 && rc > 0.0 && area > 0.0,
        "droplet on a cylinder: angle {theta_deg}° outside (0°, 180°) or non-positive size"
    );
    let c = theta_deg.to_radians().cos();
    let dist = |r: f64| (rc * rc + r * r - 2.0 * rc * r * c).max(0.0).sqrt();
    let outside = |r: f64| PI * r * r - lens_area(r, rc, dist(r));
    let (mut lo, mut hi) = (0.0, (area / PI).sqrt() + 2.0 * rc);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if outside(mid) < area {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let r = 0.5 * (lo + hi);
    (r, dist(r))
}

/// A droplet sitting on a rigid cylinder in a periodic box (module doc). Returns the
/// simulation and the geometry.
pub fn droplet_on_cylinder(nx: usize, case: &CylinderCase) -> (Simulation, CylinderGeometry) {
    let dx = case.side / nx as f64;
    let h = 3.0 * dx;
    let side = case.side;
    let (mut sim, domain, lat) = crate::wetting::wetting_box(2, side, side, dx);
    let rc = case.cylinder_radius;
    let center = [0.5 * side, 0.4 * side];
    let (rd, dist) = drop_on_circle(rc, case.start_angle, case.drop_area);
    let drop_center = [center[0], center[1] + dist];
    let wall_bit = sim.groups.find_or_create("wall").expect("group");
    let fluid_bit = sim.groups.find_or_create("fluid").expect("group");
    let mut drops = 0;
    for x in lat.points(domain.lo, domain.hi, 2, [false; 3]) {
        let r = (x.x - center[0]).hypot(x.y - center[1]);
        let kind = if r < rc {
            if r < rc - h - dx || case.wall_lattice == WallLattice::Rows {
                continue; // beyond the kernel's reach from the fluid, or a wall of rows
            }
            3
        } else if (x.x - drop_center[0]).hypot(x.y - drop_center[1]) < rd {
            drops += 1;
            2
        } else {
            1
        };
        let mut p = ParticleInit::new(x, kind, 0);
        p.rho = 1.0;
        p.mass = dx * dx;
        sim.add_particle(p).expect("valid particle");
    }
    if case.wall_lattice == WallLattice::Rows {
        let mut k = 0;
        while (k as f64 + 0.5) * dx < h + dx {
            let r = rc - (k as f64 + 0.5) * dx;
            let n = (2.0 * PI * r / dx).round().max(3.0) as usize;
            let stagger = 0.5 * (k % 2) as f64;
            for m in 0..n {
                let phi = 2.0 * PI * (m as f64 + stagger) / n as f64;
                let x = DVec3::new(center[0] + r * phi.cos(), center[1] + r * phi.sin(), 0.0);
                let mut p = ParticleInit::new(x, 3, 0);
                p.rho = 1.0;
                p.mass = 2.0 * PI * r * dx / n as f64;
                sim.add_particle(p).expect("valid particle");
            }
            k += 1;
        }
    }
    crate::wetting::group_wall_and_fluid(&mut sim, wall_bit, fluid_bit);
    crate::wetting::install_wetting_physics(
        &mut sim,
        case.wall,
        case.reference,
        case.c0,
        dx,
        wall_bit,
        (0.0, 0),
    );
    (
        sim,
        CylinderGeometry {
            center,
            radius: rc,
            dx,
            drop_center,
            drop_radius: rd,
            drop_particles: drops,
        },
    )
}

/// The set-up of [`droplet_on_tilted_wall`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TiltedCase {
    /// Wall model (default: the angle input θ = 90°, α_gd = 1).
    pub wall: WallModel,
    /// Box `[0, L_x] × [0, L_y]` (periodic); the wall runs along the box diagonal `(L_x, L_y)`,
    /// tilted by `atan(L_y/L_x)` (default: 2 × 1, 26.57°: a staircase of period √5 dx;
    /// 1 × 1 gives 45°, where the lattice is symmetric about the wall line).
    pub box_size: [f64; 2],
    /// Radius of the initial half-disc droplet centred on the wall surface (default: 0.1875).
    pub radius: f64,
    /// Sound speed of every phase (default: 10).
    pub c0: f64,
    /// Initial shape: `None` the half-disc (default); `Some(θ)` the circular cap of the same
    /// area meeting the wall at θ degrees ([`crate::cap_of_half_disc_area`]).
    pub start_angle: Option<f64>,
    /// How the wall particles are placed: the lattice sites of the slab (default, a
    /// staircase) or rows parallel to the wall ([`WallLattice::Rows`]).
    pub wall_lattice: WallLattice,
}

impl Default for TiltedCase {
    fn default() -> Self {
        TiltedCase {
            wall: WallModel::Angle {
                theta: 90.0,
                gd: 1.0,
            },
            box_size: [2.0, 1.0],
            radius: 0.1875,
            c0: 10.0,
            start_angle: None,
            wall_lattice: WallLattice::Square,
        }
    }
}

/// The geometry that [`droplet_on_tilted_wall`] built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TiltedGeometry {
    /// A point on the line the lattice was cut along (the centre of the initial half-disc).
    pub origin: [f64; 2],
    /// A point on the wall's surface: `origin` moved along the normal to halfway between the
    /// wall's outermost lattice line parallel to the cut and the fluid's first. Each such line
    /// holds one line spacing of volume per unit length, so this is where the wall's volume
    /// ends; at a rational tilt it lies up to half a line spacing (26.57°: 0.22 dx, 45°:
    /// 0.35 dx) from the cut.
    pub surface: [f64; 2],
    /// Distance between the wall's two surfaces (its front, through `surface`, and its back,
    /// placed the same way), ≈ h + 2dx.
    pub thickness: f64,
    /// Unit vector along the wall.
    pub tangent: [f64; 2],
    /// Unit wall normal, into the fluid.
    pub normal: [f64; 2],
    /// Lattice spacing.
    pub dx: f64,
}

impl TiltedGeometry {
    /// `x` in the wall's frame: (along the wall, along the normal) from `surface`, by the
    /// minimum image in the periodic box `[0, lx] × [0, ly]`.
    pub fn to_wall_frame(&self, x: DVec3, [lx, ly]: [f64; 2]) -> (f64, f64) {
        let (o, t, n) = (self.surface, self.tangent, self.normal);
        let mut e = [x.x - o[0], x.y - o[1]];
        for (k, l) in [lx, ly].into_iter().enumerate() {
            e[k] -= l * (e[k] / l).round();
        }
        (t[0] * e[0] + t[1] * e[1], n[0] * e[0] + n[1] * e[1])
    }
}

/// A half-disc droplet on a flat wall tilted by `atan(L_y/L_x)` against the lattice, in a
/// periodic box (the wall slab, one per box, runs along the box diagonal): the wall is the
/// lattice sites within `h + 2dx` below the surface line, i.e. the staircase a script's
/// `region prism`/`create_atoms` would give; the rest as [`droplet_on_cylinder`].
pub fn droplet_on_tilted_wall(nx: usize, case: &TiltedCase) -> (Simulation, TiltedGeometry) {
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    let [lx, ly] = case.box_size;
    let (mut sim, domain, lat) = crate::wetting::wetting_box(2, lx, ly, dx);
    let len = lx.hypot(ly);
    let tangent = [lx / len, ly / len];
    let normal = [-tangent[1], tangent[0]];
    // the surface line through the box centre (offset by a fraction of dx from the lattice)
    let origin = [0.5 * lx + 0.23 * dx, 0.5 * ly];
    // distance between the wall's periodic copies along the normal
    let period = lx * ly / len;
    let thick = h + 2.0 * dx;
    let wall_bit = sim.groups.find_or_create("wall").expect("group");
    let fluid_bit = sim.groups.find_or_create("fluid").expect("group");
    // the wall's outermost lattice line and the fluid's first, as heights above the cut
    let (mut wall_top, mut fluid_bottom) = (f64::NEG_INFINITY, f64::INFINITY);
    // and at the back of the slab, as heights above the cut of its next periodic copy
    let (mut wall_bottom, mut fluid_top) = (f64::INFINITY, f64::NEG_INFINITY);
    // the droplet: a circle of radius `rd` centred `yc` above the cut, on the normal through
    // `origin`
    let (rd, yc) = match case.start_angle {
        None => (case.radius, 0.0),
        Some(theta) => crate::cap_of_half_disc_area(case.radius, theta),
    };
    let rows = case.wall_lattice == WallLattice::Rows;
    for x in lat.points(domain.lo, domain.hi, 2, [false; 3]) {
        let (ex, ey) = (x.x - origin[0], x.y - origin[1]);
        let s = (normal[0] * ex + normal[1] * ey).rem_euclid(period);
        let (cx, cy) = (ex - yc * normal[0], ey - yc * normal[1]);
        let kind = if s > period - thick {
            wall_top = wall_top.max(s - period);
            wall_bottom = wall_bottom.min(s - period);
            if rows {
                continue; // the wall's rows are placed below
            }
            3
        } else {
            fluid_bottom = fluid_bottom.min(s);
            fluid_top = fluid_top.max(s - period);
            // above this copy of the wall (the cap's circle may reach below it)
            let above = normal[0] * ex + normal[1] * ey >= 0.0;
            if cx.hypot(cy) < rd && above && s < 0.5 * period {
                2
            } else {
                1
            }
        };
        let mut p = ParticleInit::new(x, kind, 0);
        p.rho = 1.0;
        p.mass = dx * dx;
        sim.add_particle(p).expect("valid particle");
    }
    // the slab's volume surfaces: halfway between its outermost lattice lines parallel to
    // the cut and the fluid's first (each such line holds one line spacing of volume)
    let lift = 0.5 * (wall_top + fluid_bottom);
    let back = 0.5 * (wall_bottom + fluid_top);
    if rows {
        // rows parallel to the wall that fill the slab [back, lift] (relative to the cut):
        // the direction (L_x, L_y) is a period of the box, so a row closes on itself after
        // its length `len`
        let depth = lift - back;
        let nrows = (depth / dx).round().max(1.0) as usize;
        let spacing = depth / nrows as f64;
        let per_row = (len / dx).round() as usize;
        let step = len / per_row as f64;
        for k in 0..nrows {
            let height = lift - (k as f64 + 0.5) * spacing;
            let stagger = 0.5 * (k % 2) as f64;
            for m in 0..per_row {
                let a = (m as f64 + stagger) * step;
                let x = DVec3::new(
                    (origin[0] + height * normal[0] + a * tangent[0]).rem_euclid(lx),
                    (origin[1] + height * normal[1] + a * tangent[1]).rem_euclid(ly),
                    0.0,
                );
                let mut p = ParticleInit::new(x, 3, 0);
                p.rho = 1.0;
                p.mass = spacing * step;
                sim.add_particle(p).expect("valid particle");
            }
        }
    }
    crate::wetting::group_wall_and_fluid(&mut sim, wall_bit, fluid_bit);
    crate::wetting::install_wetting_physics(
        &mut sim,
        case.wall,
        false,
        case.c0,
        dx,
        wall_bit,
        (0.0, 0),
    );
    let surface = [origin[0] + lift * normal[0], origin[1] + lift * normal[1]];
    (
        sim,
        TiltedGeometry {
            origin,
            surface,
            thickness: lift - back,
            tangent,
            normal,
            dx,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn droplet_circle_has_the_area_and_the_angle() {
        let rc = 0.2;
        let area = 0.5 * PI * 0.1875f64.powi(2);
        for theta in [20.0, 60.0, 90.0, 120.0, 160.0] {
            let (r, d) = drop_on_circle(rc, theta, area);
            let out = PI * r * r - lens_area(r, rc, d);
            assert!((out - area).abs() < 1e-12, "{theta}: {out}");
            let cos = (rc * rc + r * r - d * d) / (2.0 * rc * r);
            assert!((cos.acos().to_degrees() - theta).abs() < 1e-9);
        }
        // lens: half-overlap of two unit discs one radius apart is 2π/3 − √3/2
        let l = lens_area(1.0, 1.0, 1.0);
        assert!((l - (2.0 * PI / 3.0 - 0.75f64.sqrt())).abs() < 1e-12);
    }

    #[test]
    fn wall_is_a_held_ring_and_the_droplet_has_its_area() {
        let nx = 60;
        let (mut sim, g) = droplet_on_cylinder(nx, &CylinderCase::default());
        let p = &sim.particles;
        let dx = g.dx;
        for i in 0..p.n_local() {
            let r = (p.x[i].x - g.center[0]).hypot(p.x[i].y - g.center[1]);
            match p.kind[i] {
                3 => assert!(r < g.radius && r >= g.radius - 4.0 * dx),
                _ => assert!(r >= g.radius),
            }
        }
        let area = g.drop_particles as f64 * dx * dx;
        assert!((area / CylinderCase::default().drop_area - 1.0).abs() < 0.03);
        sim.run(0, &mut sph::NoHooks).unwrap();
        let ff = sim.forcefield.as_ref().unwrap();
        assert_eq!(ff.rigid_types(), &[false, false, false, true]);
        // the ring wall: particles on circles inside R_c, the same wall area per depth
        let case = CylinderCase {
            wall_lattice: WallLattice::Rows,
            ..CylinderCase::default()
        };
        let (sim, g) = droplet_on_cylinder(nx, &case);
        let p = &sim.particles;
        let mut wall_area = 0.0;
        for i in 0..p.n_local() {
            if p.kind[i] == 3 {
                let r = (p.x[i].x - g.center[0]).hypot(p.x[i].y - g.center[1]);
                let k = (g.radius - r) / dx - 0.5;
                assert!(
                    (k - k.round()).abs() < 1e-6 && (-1e-6..4.0).contains(&k),
                    "{k}"
                );
                wall_area += p.mass[i];
            }
        }
        let ring = PI * (g.radius.powi(2) - (g.radius - 4.0 * dx).powi(2));
        assert!((wall_area / ring - 1.0).abs() < 1e-12, "{wall_area} {ring}");
    }

    #[test]
    fn tilted_wall_is_a_periodic_slab_below_the_droplet() {
        let nx = 60;
        for box_size in [[2.0, 1.0], [1.0, 1.0]] {
            let case = TiltedCase {
                box_size,
                ..TiltedCase::default()
            };
            let (mut sim, g) = droplet_on_tilted_wall(nx, &case);
            let p = &sim.particles;
            let [lx, ly] = box_size;
            let period = lx * ly / lx.hypot(ly);
            let thick = 5.0 * g.dx;
            let mut drops = 0;
            for i in 0..p.n_local() {
                let (ex, ey) = (p.x[i].x - g.origin[0], p.x[i].y - g.origin[1]);
                let s = (g.normal[0] * ex + g.normal[1] * ey).rem_euclid(period);
                assert_eq!(p.kind[i] == 3, s > period - thick, "{:?}", p.x[i]);
                if p.kind[i] == 2 {
                    drops += 1;
                    assert!(ex.hypot(ey) < case.radius && s < 0.5 * period);
                }
            }
            let half_disc = 0.5 * PI * case.radius.powi(2);
            let area = drops as f64 * g.dx * g.dx;
            assert!((area / half_disc - 1.0).abs() < 0.05, "{area} {half_disc}");
            sim.run(0, &mut sph::NoHooks).unwrap();
            let ff = sim.forcefield.as_ref().unwrap();
            assert_eq!(ff.rigid_types(), &[false, false, false, true]);
        }
    }

    /// The tilted wall of rows: the same fluid sites as the lattice-cut slab; the wall's
    /// particles on lines parallel to the surface, the first half a row spacing below it, that
    /// fill the slab between the fluid's volume surfaces with the slab's area.
    #[test]
    fn tilted_wall_of_rows_fills_the_slab() {
        let nx = 60;
        let square = TiltedCase::default();
        let rows = TiltedCase {
            wall_lattice: WallLattice::Rows,
            ..square
        };
        let (a, ga) = droplet_on_tilted_wall(nx, &square);
        let (b, gb) = droplet_on_tilted_wall(nx, &rows);
        assert_eq!(ga, gb);
        let (pa, pb) = (&a.particles, &b.particles);
        let fluid = |p: &sph::Particles| -> Vec<(u32, [i64; 2])> {
            let mut v: Vec<_> = (0..p.n_local())
                .filter(|&i| p.kind[i] != 3)
                .map(|i| {
                    (
                        p.kind[i],
                        [(p.x[i].x * 1e9) as i64, (p.x[i].y * 1e9) as i64],
                    )
                })
                .collect();
            v.sort();
            v
        };
        assert_eq!(fluid(pa), fluid(pb));
        let [lx, ly] = square.box_size;
        let period = lx * ly / lx.hypot(ly);
        let (mut area, mut heights) = (0.0, Vec::new());
        for i in 0..pb.n_local() {
            if pb.kind[i] != 3 {
                continue;
            }
            area += pb.mass[i];
            let (_, y) = gb.to_wall_frame(pb.x[i], square.box_size);
            // height below the surface, within one period of the slab
            heights.push((-y).rem_euclid(period));
        }
        let depth = gb.thickness;
        let slab = depth * lx.hypot(ly);
        assert!((area / slab - 1.0).abs() < 1e-9, "{area} {slab}");
        heights.sort_by(f64::total_cmp);
        heights.dedup_by(|x, y| (*x - *y).abs() < 1e-9);
        let k = heights.len();
        assert_eq!(k, (depth / gb.dx).round() as usize);
        for (r, y) in heights.iter().enumerate() {
            let want = (r as f64 + 0.5) * depth / k as f64;
            assert!((y - want).abs() < 1e-9, "row {r}: {y} against {want}");
        }
    }
}
