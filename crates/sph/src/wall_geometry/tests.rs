//! Tests of the wall geometry: flat, tilted and curved walls.
use super::*;
use crate::domain::Boundary;
use std::f64::consts::PI;

/// The exact lattice sums and the model's frame at the fluid sites of a lattice cut by a
/// wall, against the exact surface.
struct Cut {
    x: Vec<DVec3>,
    vol: Vec<f64>,
    label: Vec<u32>,
    /// fluid sites and their exact (normal, distance)
    fluid: Vec<(DVec3, DVec3, f64)>,
}

/// The model's `(n_w, d)` at `xi` from the wall particles of `c` with the geometry `geo`
/// (cutoff h = 3 dx), the nearest-particle rule along `colour_normal` where there is none.
fn frame_at(c: &Cut, geo: &[WallPoint], xi: DVec3, dx: f64, colour: DVec3) -> (DVec3, f64) {
    let h = 3.0 * dx;
    let kernel = Kernel::Quintic.in_dim(2);
    let mut frame = WallFrame::new(colour, true);
    for ((&xj, &vj), (&lj, &gj)) in c.x.iter().zip(&c.vol).zip(c.label.iter().zip(geo)) {
        let r = xi - xj;
        let rl = r.length();
        if lj > 0 && rl < h {
            frame.add(r, vj, kernel.f(rl, h), gj, 2);
        }
    }
    let (n, d, _) = frame.finish();
    (n, d)
}

fn frame_errors(c: &Cut, geo: &[WallPoint], dx: f64, band: f64) -> (f64, f64, f64, usize) {
    let (mut max_angle, mut max_dist, mut mean_dist, mut count) = (0.0f64, 0.0f64, 0.0, 0);
    for &(xi, n_true, d_true) in &c.fluid {
        if d_true >= band {
            continue;
        }
        let (n, d) = frame_at(c, geo, xi, dx, DVec3::Y);
        let angle = n.cross(n_true).z.atan2(n.dot(n_true)).to_degrees();
        max_angle = max_angle.max(angle.abs());
        max_dist = max_dist.max((d - d_true).abs() / dx);
        mean_dist += (d - d_true) / dx;
        count += 1;
    }
    (max_angle, max_dist, mean_dist / count as f64, count)
}

/// A flat wall cut from the square lattice along a line tilted by atan(q/p): the wall is
/// the sites within 5 dx below the line, the fluid the sites within 3 dx above it. The
/// exact surface of such a wall is the line halfway between its outermost lattice line
/// parallel to the cut and the fluid's first (each lattice line holds one line spacing of
/// volume per unit length), which for an irrational tilt is the cut itself.
fn tilted(p: i32, q: i32, dx: f64) -> (Cut, DVec3) {
    let l = ((p * p + q * q) as f64).sqrt();
    let t = DVec3::new(p as f64 / l, q as f64 / l, 0.0);
    let n = DVec3::new(-t.y, t.x, 0.0);
    let o = DVec3::new(0.23 * dx, 0.0, 0.0);
    let mut sites = Vec::new();
    for a in -60..60 {
        for b in -60..60 {
            let x = DVec3::new((a as f64 + 0.5) * dx, (b as f64 + 0.5) * dx, 0.0);
            let s = n.dot(x - o);
            if s > -5.0 * dx && s < 3.0 * dx && t.dot(x - o).abs() < 40.0 * dx {
                sites.push((x, s));
            }
        }
    }
    let top = sites
        .iter()
        .filter(|p| p.1 < 0.0)
        .map(|p| p.1)
        .fold(f64::MIN, f64::max);
    let bottom = sites
        .iter()
        .filter(|p| p.1 >= 0.0)
        .map(|p| p.1)
        .fold(f64::MAX, f64::min);
    let off = 0.5 * (top + bottom);
    let mut c = Cut {
        x: vec![],
        vol: vec![],
        label: vec![],
        fluid: vec![],
    };
    for (x, s) in sites {
        if s < 0.0 {
            c.x.push(x);
            c.vol.push(dx * dx);
            c.label.push(3);
        } else if t.dot(x - o).abs() < 20.0 * dx {
            c.fluid.push((x, n, s - off));
        }
    }
    (c, n)
}

fn open_box() -> Domain {
    Domain::new(
        2,
        DVec3::splat(-1.0),
        DVec3::splat(1.0),
        [Boundary::Fixed; 3],
    )
}

/// On walls cut from the square lattice at 0°, 45°, 26.57°, 18.43° and 15.95°, the frame
/// gives the exact plane at every fluid site of the contact-line band (d < 2 dx).
/// Measured, largest normal error / largest distance error: 0° and 45°: 0.000° /
/// 0.0001 dx; 26.57°: 0.06° / 0.0007 dx; 18.43°: 0.48° / 0.008 dx; 15.95° (a staircase
/// of period 7.3 dx, longer than the 2h = 6 dx of the smoothing): 2.2° / 0.11 dx. The
/// tolerances are these with a margin of 10–25 %, far below what the nearest-particle rule
/// gives on the same walls (10–21° and 0.6–1.3 dx, docs/wetting-curved.md §4; checked
/// here at 26.57°: its distance is more than 0.4 dx too small somewhere in the band).
#[test]
fn tilted_lattice_walls_give_the_exact_plane() {
    let dx = 1.0 / 60.0;
    for (p, q, tol_deg, tol_d) in [
        (1, 0, 0.01, 0.001),
        (1, 1, 0.01, 0.001),
        (2, 1, 0.08, 0.001),
        (3, 1, 0.6, 0.01),
        (7, 2, 2.5, 0.13),
    ] {
        let (c, _) = tilted(p, q, dx);
        let h = [0.0, 0.0, 0.0, 3.0 * dx];
        let geo = surface_geometry(&open_box(), &c.x, &c.vol, &c.label, &h);
        let (da, dd, mean, count) = frame_errors(&c, &geo, dx, 2.0 * dx);
        println!("tilt {p}:{q}: {count} band sites, normal max {da:.3}°, distance max {dd:.4} dx, mean {mean:+.4} dx");
        assert!(count > 50);
        assert!(da < tol_deg && dd < tol_d, "tilt {p}:{q}: {da}° {dd} dx");
        // the nearest-particle rule on the same wall, for the record of what is fixed
        if (p, q) == (2, 1) {
            let none = vec![WallPoint::NONE; c.x.len()];
            let kernel = Kernel::Quintic.in_dim(2);
            let h = 3.0 * dx;
            let mut worst = 0.0f64;
            for &(xi, _, d_true) in c.fluid.iter().filter(|f| f.2 < 2.0 * dx) {
                // the unit wall colour gradient (equal volumes: the Hu–Adams weights
                // are V_j²/V_i = V)
                let g = c.x.iter().fold(DVec3::ZERO, |g, &xj| {
                    let r = xi - xj;
                    g + (-kernel.f(r.length(), h) * dx * dx) * r
                });
                let (_, d) = frame_at(&c, &none, xi, dx, g.normalize());
                worst = worst.max((d_true - d) / dx);
            }
            assert!(worst > 0.4, "nearest rule {worst}");
        }
    }
}

/// A cylinder of lattice sites (the staircase of `research::cylinder`, R_c = 12 dx) and one
/// of particle rings: the normal against the radial direction and the distance against
/// the exact one over the band (d < 2 dx). The rings' surface is the circle R_c; the
/// lattice disc's is on average its equal-area circle (R_c − 0.058 dx here), but its
/// staircase puts the volume surface a few tenths of dx either side of it locally, so the
/// lattice tolerance is on the mean and on the rms, the ring one on every site. Measured at
/// nx = 60: rings 0.03° / 0.001 dx at most; lattice normal rms 1.55° (max 3.7°), distance
/// mean −0.010 dx, rms 0.10 dx (the nearest-particle rule: 10.3° rms, mean −0.27 dx
/// against the equal-area circle, rms 0.37 dx).
#[test]
fn cylinder_walls_give_the_circle() {
    let nx = 60;
    let dx = 1.0 / nx as f64;
    let rc = 0.2;
    let centre = DVec3::new(0.5, 0.4, 0.0);
    let h = 3.0 * dx;
    for rings in [false, true] {
        let mut c = Cut {
            x: vec![],
            vol: vec![],
            label: vec![],
            fluid: vec![],
        };
        // the surface: R_c for the rings (each holds its ring's area), the equal-area
        // radius of the lattice disc for the lattice sites
        let sites =
            |a: usize, b: usize| DVec3::new((a as f64 + 0.5) * dx, (b as f64 + 0.5) * dx, 0.0);
        let inside = (0..nx * nx)
            .filter(|k| (sites(k % nx, k / nx) - centre).length() < rc)
            .count();
        let r_surf = if rings {
            rc
        } else {
            (inside as f64 * dx * dx / PI).sqrt()
        };
        for a in 0..nx {
            for b in 0..nx {
                let x = sites(a, b);
                let e = x - centre;
                let r = e.length();
                if r >= rc && r < rc + 3.0 * dx {
                    c.fluid.push((x, e / r, r - r_surf));
                } else if !rings && r < rc && r >= rc - h - dx {
                    c.x.push(x);
                    c.vol.push(dx * dx);
                    c.label.push(3);
                }
            }
        }
        if rings {
            for k in 0..4 {
                let r = rc - (k as f64 + 0.5) * dx;
                let m = (2.0 * PI * r / dx).round() as usize;
                for i in 0..m {
                    let phi = 2.0 * PI * (i as f64 + 0.5 * (k % 2) as f64) / m as f64;
                    c.x.push(centre + r * DVec3::new(phi.cos(), phi.sin(), 0.0));
                    c.vol.push(2.0 * PI * r * dx / m as f64);
                    c.label.push(3);
                }
            }
        }
        let hs = [0.0, 0.0, 0.0, h];
        let d = Domain::new(2, DVec3::ZERO, DVec3::ONE, [Boundary::Periodic; 3]);
        let geo = surface_geometry(&d, &c.x, &c.vol, &c.label, &hs);
        let (mut a2, mut d1, mut d2, mut amax, mut dmax, mut count) =
            (0.0, 0.0, 0.0, 0.0f64, 0.0f64, 0);
        for &(xi, n_true, d_true) in c.fluid.iter().filter(|f| f.2 < 2.0 * dx) {
            let (n, dist) = frame_at(&c, &geo, xi, dx, DVec3::Y);
            let a = n.cross(n_true).z.atan2(n.dot(n_true)).to_degrees();
            let e = (dist - d_true) / dx;
            (a2, d1, d2) = (a2 + a * a, d1 + e, d2 + e * e);
            (amax, dmax) = (amax.max(a.abs()), dmax.max(e.abs()));
            count += 1;
        }
        let cnt = count as f64;
        let (a_rms, d_mean, d_rms) = ((a2 / cnt).sqrt(), d1 / cnt, (d2 / cnt).sqrt());
        println!(
            "cylinder rings={rings}: {count} sites, normal rms {a_rms:.2}° max {amax:.2}°, \
             distance mean {d_mean:+.3} rms {d_rms:.3} max {dmax:.3} dx"
        );
        if rings {
            assert!(amax < 0.1 && dmax < 0.005);
        } else {
            assert!(a_rms < 2.0 && d_mean.abs() < 0.03 && d_rms < 0.13);
        }
    }
}

/// The level-shift constant M₂/(2M₀) of the 2-D quintic against a direct midpoint sum.
#[test]
fn curvature_shift_is_the_kernel_moment() {
    let kernel = Kernel::Quintic.in_dim(2);
    let support = 1.0;
    let c = level_shift_per_curvature(&kernel, support);
    let n = 200_000;
    let (mut m0, mut m2) = (0.0, 0.0);
    for k in 0..n {
        let t = -support + (k as f64 + 0.5) * 2.0 * support / n as f64;
        let w = kernel.w(t.abs(), support);
        m0 += w;
        m2 += t * t * w;
    }
    assert!((c - m2 / (2.0 * m0)).abs() < 1e-9 * c, "{c}");
}
