//! The equilibrium shape of a 2-D sessile drop under gravity (Young–Laplace), to check a
//! simulated droplet of Bond number ~1 against.
//!
//! The interface is parametrised by arc length s from the apex, with its depth z below the
//! apex, half-width x and tangent angle φ from the horizontal (φ = 0 at the apex). The
//! pressure jump falls with height by Δρ g, so the curvature grows with depth (Laplace):
//!
//! `dφ/ds = b + z/ℓ²`,  `dx/ds = cos φ`,  `dz/ds = sin φ`,  ℓ = √(α/(Δρ g)),
//!
//! b the apex curvature. The interface meets the wall where φ = θ (through the drop). The
//! apex curvature is the one that gives the drop its area `A = ∫ 2x dz`. Without gravity
//! (ℓ = ∞) the shape is the circular cap of radius 1/b; for a wide puddle the height tends
//! to `2ℓ sin(θ/2)` (the 2-D puddle law).

/// Height, base width and apex curvature of a sessile drop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SessileDrop {
    /// Height of the apex above the wall.
    pub height: f64,
    /// Width of the wetted base.
    pub base_width: f64,
    /// Largest width (equal to the base width for θ ≤ 90°).
    pub max_width: f64,
    /// Curvature at the apex.
    pub apex_curvature: f64,
}

/// Integrates the profile from the apex with apex curvature `b` until φ = θ: returns
/// (depth, half-width at the wall, largest half-width, area). RK4 in arc length, steps of
/// at most θ/4000 in φ and ℓ/50 in s, the last one cut to land on θ. With `sink`, every
/// step's (half-width, depth) is pushed to it, the apex first.
fn profile(
    b: f64,
    inv_l2: f64,
    theta: f64,
    mut sink: Option<&mut Vec<[f64; 2]>>,
) -> (f64, f64, f64, f64) {
    // state: x, z, φ, area
    let n = 4000;
    let rhs = |s: [f64; 4]| -> [f64; 4] {
        let (x, z, phi) = (s[0], s[1], s[2]);
        [phi.cos(), phi.sin(), b + z * inv_l2, 2.0 * x * phi.sin()]
    };
    let mut y = [0.0f64; 4];
    let mut xmax = 0.0f64;
    if let Some(out) = sink.as_deref_mut() {
        out.push([0.0, 0.0]);
    }
    let dphi = theta / n as f64;
    let ds_max = if inv_l2 > 0.0 {
        0.02 / inv_l2.sqrt()
    } else {
        f64::INFINITY
    };
    for _ in 0..(100 * n) {
        if y[2] >= theta {
            break;
        }
        let kappa = b + y[1] * inv_l2;
        // φ advances by at most θ/n, and the depth-dependent curvature is resolved on ℓ/50
        let mut ds = (dphi / kappa).min(ds_max);
        // do not step past θ: the last step is shortened (φ is monotonic, κ > 0)
        if y[2] + kappa * ds > theta {
            ds = (theta - y[2]) / kappa;
        }
        let k1 = rhs(y);
        let step = |y: [f64; 4], k: [f64; 4], h: f64| {
            [
                y[0] + h * k[0],
                y[1] + h * k[1],
                y[2] + h * k[2],
                y[3] + h * k[3],
            ]
        };
        let k2 = rhs(step(y, k1, 0.5 * ds));
        let k3 = rhs(step(y, k2, 0.5 * ds));
        let k4 = rhs(step(y, k3, ds));
        for c in 0..4 {
            y[c] += ds / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
        }
        xmax = xmax.max(y[0]);
        if let Some(out) = sink.as_deref_mut() {
            out.push([y[0], y[1]]);
        }
        if (theta - y[2]).abs() < 1e-12 {
            break;
        }
    }
    (y[1], y[0], xmax, y[3])
}

/// The 2-D sessile drop of area `area` meeting the wall at `theta_deg` (through the drop,
/// 0° < θ < 180°) with capillary length `capillary_length` = √(α/(Δρ g)) (`f64::INFINITY`
/// without gravity). The apex curvature is found by the Illinois method on the area (the area
/// falls monotonically as the apex curvature grows).
pub fn sessile_drop_2d(theta_deg: f64, area: f64, capillary_length: f64) -> SessileDrop {
    assert!(
        theta_deg > 0.0 && theta_deg < 180.0 && area > 0.0 && capillary_length > 0.0,
        "sessile drop: θ = {theta_deg}°, area {area}, ℓ = {capillary_length}"
    );
    let theta = theta_deg.to_radians();
    let inv_l2 = inverse_square(capillary_length);
    // bracket: a circle of the drop's area has curvature b0; gravity only flattens the apex
    let cap = theta - theta.sin() * theta.cos();
    let b0 = (cap / area).sqrt();
    let (mut lo, mut hi) = (b0 * 1e-6, b0 * (1.0 + 1e-9));
    // the area at the bracket's low end must exceed `area` (widen if not)
    while profile(lo, inv_l2, theta, None).3 < area {
        lo *= 1e-3;
        assert!(lo > 0.0, "sessile drop: no apex curvature found");
    }
    // Illinois (regula falsi with the stale end's value halved): the area is smooth in b,
    // so this converges superlinearly where plain bisection took ~47 integrations
    let f = |b: f64| profile(b, inv_l2, theta, None).3 - area;
    let (mut flo, mut fhi) = (f(lo), f(hi));
    let mut side = 0i8;
    let mut b = 0.5 * (lo + hi);
    for _ in 0..200 {
        b = (lo * fhi - hi * flo) / (fhi - flo);
        if !(b > lo && b < hi) {
            b = 0.5 * (lo + hi);
        }
        let fb = f(b);
        if fb == 0.0 || hi - lo < 1e-14 * hi || fb.abs() < 1e-15 * area {
            break;
        }
        if fb > 0.0 {
            // area too large: the root is at a larger curvature
            lo = b;
            flo = fb;
            if side == 1 {
                fhi *= 0.5;
            }
            side = 1;
        } else {
            hi = b;
            fhi = fb;
            if side == -1 {
                flo *= 0.5;
            }
            side = -1;
        }
    }
    let (h, xw, xmax, _) = profile(b, inv_l2, theta, None);
    SessileDrop {
        height: h,
        base_width: 2.0 * xw,
        max_width: 2.0 * xmax,
        apex_curvature: b,
    }
}

/// 1/ℓ², 0 without gravity (ℓ = ∞).
fn inverse_square(capillary_length: f64) -> f64 {
    if capillary_length.is_finite() {
        1.0 / (capillary_length * capillary_length)
    } else {
        0.0
    }
}

/// The outline of the drop of [`sessile_drop_2d`]: points `[x, y]` (half-width, height
/// above the wall) from the apex `[0, H]` to the contact point `[W/2, 0]`, one per
/// integration step (a few thousand).
pub fn sessile_outline_2d(theta_deg: f64, area: f64, capillary_length: f64) -> Vec<[f64; 2]> {
    let drop = sessile_drop_2d(theta_deg, area, capillary_length);
    let mut out = Vec::new();
    profile(
        drop.apex_curvature,
        inverse_square(capillary_length),
        theta_deg.to_radians(),
        Some(&mut out),
    );
    let h = out.last().map_or(0.0, |p| p[1]);
    out.iter().map(|&[x, z]| [x, h - z]).collect()
}

/// Squared distance from `p` to the polyline `line`.
fn distance2_to_polyline(p: [f64; 2], line: &[[f64; 2]]) -> f64 {
    let mut best = f64::INFINITY;
    for seg in line.windows(2) {
        let ([ax, ay], [bx, by]) = (seg[0], seg[1]);
        let (ex, ey) = (bx - ax, by - ay);
        let len2 = ex * ex + ey * ey;
        let t = if len2 > 0.0 {
            (((p[0] - ax) * ex + (p[1] - ay) * ey) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (dx, dy) = (p[0] - ax - t * ex, p[1] - ay - t * ey);
        best = best.min(dx * dx + dy * dy);
    }
    best
}

/// A Young–Laplace fit of a whole drop outline ([`fit_profile_angle`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfileFit {
    /// The contact angle of the best-fitting profile (degrees, through the drop).
    pub theta_deg: f64,
    /// The linear scale of the best fit relative to the profile of the given area
    /// (1 = that area; the area of the fit is `scale²` times it).
    pub scale: f64,
    /// RMS distance of the points from the fitted outline.
    pub residual_rms: f64,
    /// Points used.
    pub points: usize,
}

/// Golden-section search for the minimum of `f` on `[lo, hi]`, to a bracket of `tol`:
/// returns (argmin, min).
fn golden_min(mut lo: f64, mut hi: f64, tol: f64, mut f: impl FnMut(f64) -> f64) -> (f64, f64) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut fa, mut fb) = (f(a), f(b));
    while hi - lo > tol {
        if fa < fb {
            hi = b;
            (b, fb) = (a, fa);
            a = hi - g * (hi - lo);
            fa = f(a);
        } else {
            lo = a;
            (a, fa) = (b, fb);
            b = lo + g * (hi - lo);
            fb = f(b);
        }
    }
    let m = 0.5 * (lo + hi);
    (m, f(m))
}

/// The contact angle (degrees) of the 2-D sessile drop of capillary length
/// `capillary_length` whose outline passes closest to `points` (`[x − axis, height above the
/// wall]`, both sides of the axis; the caller leaves out the points too close to the wall):
/// the Young–Laplace fit of the whole outline, least squares of the geometric distance.
/// Unlike [`angle_from_height`] it uses every interface point, so it does not hang on the
/// particle row at the apex, whose height is ill-conditioned for acute drops.
///
/// The profile is that of area `area` (the drop's particle count times the cell area),
/// scaled about the contact point's foot by a factor fitted within ±3 %: the particle count
/// misses the true area by a fraction of the perimeter times dx (0.4 % at 120° on a
/// 1/121 lattice, which alone would move the angle by 0.6°), and a scale is cheap to fit
/// where a second area is not. For each angle the best scale is found by golden-section
/// search; the angle is scanned in 5° steps over 5°–175° at the given area, then refined by
/// golden-section search to 0.01°. `None` with fewer than 3 points.
pub fn fit_profile_angle(
    points: &[[f64; 2]],
    area: f64,
    capillary_length: f64,
) -> Option<ProfileFit> {
    if points.len() < 3 {
        return None;
    }
    // mean squared distance of the points to the outline of θ scaled by s
    let outline = |theta: f64| {
        let full = sessile_outline_2d(theta, area, capillary_length);
        // ≤ 256 vertices: the chord error (arc/256)² κ/8 is ~10⁻⁵ of the drop size
        let stride = full.len().div_ceil(256).max(1);
        let mut line: Vec<[f64; 2]> = full.iter().step_by(stride).copied().collect();
        if line.last() != full.last() {
            line.push(full[full.len() - 1]);
        }
        line
    };
    let cost = |line: &[[f64; 2]], s: f64| {
        let scaled: Vec<[f64; 2]> = line.iter().map(|&[x, y]| [s * x, s * y]).collect();
        points
            .iter()
            .map(|&[x, y]| distance2_to_polyline([x.abs(), y], &scaled))
            .sum::<f64>()
            / points.len() as f64
    };
    let best_scale = |theta: f64| {
        let line = outline(theta);
        golden_min(0.97, 1.03, 1e-4, |s| cost(&line, s))
    };
    // the coarse scan at the given area, the refinement with the scale free
    let best = (1..=35)
        .map(|k| 5.0 * k as f64)
        .map(|t| (t, cost(&outline(t), 1.0)))
        .fold(
            (f64::NAN, f64::INFINITY),
            |b, c| if c.1 < b.1 { c } else { b },
        );
    let (lo, hi) = ((best.0 - 5.0).max(0.5), (best.0 + 5.0).min(179.5));
    let (theta_deg, _) = golden_min(lo, hi, 0.01, |t| best_scale(t).1);
    let (scale, cost) = best_scale(theta_deg);
    Some(ProfileFit {
        theta_deg,
        scale,
        residual_rms: cost.sqrt(),
        points: points.len(),
    })
}

/// The Young–Laplace fit ([`fit_profile_angle`]) of a droplet given as particles: the
/// interface points of [`crate::contact_angle::interface_points`] farther than
/// `params.min_height` from the wall, about the axis through the droplet particles' mean x,
/// with the droplet's area taken as its particle count times dx².
///
/// # Errors
/// Those of `interface_points`; fewer than 3 fit points.
pub fn fit_droplet_profile<T: Copy + PartialEq>(
    x: &[f64],
    y: &[f64],
    types: &[T],
    params: &crate::contact_angle::ContactAngleParams<T>,
    capillary_length: f64,
) -> crate::Result<ProfileFit> {
    let found = crate::contact_angle::interface_points(x, y, types, params)?;
    let n_drop = found.droplet.len() as f64;
    let axis = found.droplet.iter().map(|&i| x[i]).sum::<f64>() / n_drop;
    let pts: Vec<[f64; 2]> = found
        .points
        .iter()
        .filter(|p| p[1] - found.wall > params.min_height)
        .map(|p| [p[0] - axis, p[1] - found.wall])
        .collect();
    let dx = params.spacing;
    fit_profile_angle(&pts, n_drop * dx * dx, capillary_length).ok_or(
        crate::AnalysisError::TooFewPoints {
            what: "interface points above the minimum height",
            found: pts.len(),
            needed: 3,
        },
    )
}

/// The contact angle (degrees) of the 2-D sessile drop of area `area` and capillary length
/// `capillary_length` whose height is `height`: the one-parameter Young–Laplace fit of a drop
/// flattened by gravity, whose outline is no longer a circle. `None` when no angle in
/// (0.5°, 179.5°) gives that height. The height grows monotonically with θ at a fixed area,
/// so a bisection finds it.
pub fn angle_from_height(height: f64, area: f64, capillary_length: f64) -> Option<f64> {
    let h = |t: f64| sessile_drop_2d(t, area, capillary_length).height;
    let (mut lo, mut hi) = (0.5, 179.5);
    if !(h(lo) <= height && height <= h(hi)) {
        return None;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if h(mid) < height {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact_angle::{ContactAngleParams, WallSurface};

    /// Whether `p` lies inside the closed polygon `poly` (even–odd rule).
    fn inside(p: [f64; 2], poly: &[[f64; 2]]) -> bool {
        let mut odd = false;
        for k in 0..poly.len() {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if p[0] < x {
                    odd = !odd;
                }
            }
        }
        odd
    }

    /// A lattice (spacing 1/121, three wall rows) whose sites inside the Young–Laplace outline
    /// of (θ, area, ℓ) about the axis x = 0.9 + `offset`·dx are droplet (type 2), the others
    /// above the wall gas (1), and the fitted angle of its interface points more than 2dx
    /// above the wall.
    fn fit_synthetic(theta_deg: f64, area: f64, l: f64, offset: f64) -> (f64, ProfileFit) {
        let dx = 1.0 / 121.0;
        let wall = 3.0 * dx;
        let axis = 0.9 + offset * dx;
        let right = sessile_outline_2d(theta_deg, area, l);
        let mut poly: Vec<[f64; 2]> = right.iter().map(|&[x, y]| [axis + x, wall + y]).collect();
        poly.extend(right.iter().rev().map(|&[x, y]| [axis - x, wall + y]));
        let half = right.iter().map(|p| p[0]).fold(0.0, f64::max) + 6.0 * dx;
        let top = right[0][1] + wall + 6.0 * dx;
        let (mut x, mut y, mut t) = (vec![], vec![], vec![]);
        let i0 = ((axis - half) / dx).floor() as i64;
        for j in 0..(top / dx).ceil() as usize {
            for i in i0..i0 + (2.0 * half / dx).ceil() as i64 {
                let p = [(i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx];
                let kind = if j < 3 {
                    3u8
                } else if inside(p, &poly) {
                    2
                } else {
                    1
                };
                x.push(p[0]);
                y.push(p[1]);
                t.push(kind);
            }
        }
        let mut params = ContactAngleParams::new(2u8, dx, WallSurface::Height(wall));
        params.wall_type = Some(3);
        let lattice_area = t.iter().filter(|&&k| k == 2).count() as f64 * dx * dx;
        (
            lattice_area,
            fit_droplet_profile(&x, &y, &t, &params, l).unwrap(),
        )
    }

    /// The whole-outline fit on lattice drops of known angle at Bond number 1 (the drop of
    /// area π·0.1875²/2 with ℓ = 0.1875) and, for 120°, without gravity, each drawn about two
    /// axes that sit differently on the lattice (on a site and between two). Law: the fit returns the angle the outline
    /// was drawn with. Tolerance 0.5° up to 90° (the bar for the measuring analysis),
    /// 1° for obtuse drops: the lattice outline is a staircase of 1/121 whose aliasing moves
    /// the fit by up to 0.93° at 120°–150° (measured over axes at +0, 0.31, 0.5 and 0.77 dx; up
    /// to 0.4° at 60°–90°), the same scatter as the
    /// circle fit's on circular caps of the same lattice (119.95°–120.66°, 149.39°–150.20°;
    /// `contact_angle`'s tests), because both fit the same interface points. The circle fit
    /// itself gives 47°, 74°, 97° and 116° on the four Bond-number-1 drops.
    #[test]
    fn profile_fit_recovers_lattice_drops_of_known_angle() {
        let area = 0.5 * std::f64::consts::PI * 0.1875f64.powi(2);
        for (theta, l) in [
            (60.0, 0.1875),
            (90.0, 0.1875),
            (120.0, 0.1875),
            (150.0, 0.1875),
            (120.0, f64::INFINITY),
        ] {
            let tol = if theta > 90.0 { 1.0 } else { 0.5 };
            for offset in [0.0, 0.5] {
                let (lattice_area, fit) = fit_synthetic(theta, area, l, offset);
                println!(
                    "θ {theta}° ℓ {l} axis +{offset}dx: fit {:.3}° (scale {:.4}, rms {:.2e}, {} \
                     points, lattice area {lattice_area:.5} of {area:.5})",
                    fit.theta_deg, fit.scale, fit.residual_rms, fit.points
                );
                assert!((fit.theta_deg - theta).abs() < tol, "{fit:?} vs {theta}");
            }
        }
    }

    /// The fit needs points, and the outline starts at the apex and ends on the wall at W/2.
    #[test]
    fn outline_ends_and_too_few_points() {
        let (a, l) = (0.0552, 0.1875);
        let d = sessile_drop_2d(75.0, a, l);
        let o = sessile_outline_2d(75.0, a, l);
        assert_eq!(o[0], [0.0, d.height]);
        let end = o[o.len() - 1];
        assert!(end[1].abs() < 1e-12 && (end[0] - 0.5 * d.base_width).abs() < 1e-12);
        assert!(fit_profile_angle(&[[0.0, 0.1], [0.1, 0.05]], a, l).is_none());
    }

    /// Without gravity the drop is the circular cap of its area: H = R(1 − cos θ),
    /// W = 2R sin θ, R² = A/(θ − sin θ cos θ).
    #[test]
    fn no_gravity_is_the_circular_cap() {
        for theta_deg in [20.0f64, 60.0, 90.0, 120.0, 160.0] {
            let area = 0.0552;
            let s = sessile_drop_2d(theta_deg, area, f64::INFINITY);
            let t = theta_deg.to_radians();
            let r = (area / (t - t.sin() * t.cos())).sqrt();
            assert!((s.height - r * (1.0 - t.cos())).abs() < 1e-9 * r, "{s:?}");
            assert!((s.base_width - 2.0 * r * t.sin()).abs() < 1e-9 * r, "{s:?}");
            assert!((s.apex_curvature - 1.0 / r).abs() < 1e-9 / r);
        }
    }

    /// A puddle much wider than the capillary length has the 2-D puddle height
    /// H = 2ℓ sin(θ/2) (the pressure balance of one half: α(1 − cos θ) = Δρ g H²/2).
    #[test]
    fn wide_puddle_has_the_puddle_height() {
        for theta_deg in [60.0f64, 90.0, 150.0] {
            let l = 0.01;
            let want = 2.0 * l * (0.5 * theta_deg.to_radians()).sin();
            let s = sessile_drop_2d(theta_deg, 100.0 * l * want, l);
            assert!((s.height - want).abs() < 1e-6 * want, "{s:?} vs {want}");
        }
    }

    /// Gravity flattens: at Bond number 1 the height is lower and the base wider than the
    /// circle's, and the drop's area is kept.
    #[test]
    fn gravity_flattens_the_drop() {
        let (a, l) = (0.0552, 0.1875);
        let g0 = sessile_drop_2d(90.0, a, f64::INFINITY);
        let g1 = sessile_drop_2d(90.0, a, l);
        assert!(g1.height < 0.95 * g0.height && g1.base_width > g0.base_width);
        let b = g1.apex_curvature;
        let (_, _, _, area) = profile(b, 1.0 / (l * l), std::f64::consts::FRAC_PI_2, None);
        assert!((area - a).abs() < 1e-9);
        let back = angle_from_height(g1.height, a, l).unwrap();
        assert!((back - 90.0).abs() < 1e-6, "{back}");
    }
}
