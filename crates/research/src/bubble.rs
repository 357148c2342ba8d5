//! The shape of a 2-D bubble from its particles: the benchmark quantities of Hysing et al.
//! (2009) — circularity, centroid, mean rise velocity.
//!
//! The bubble's outline is the ½ contour of a smoothed colour field: on a grid of spacing
//! dx/4 around the bubble, `C(x) = Σ_j V_j W(x − x_j) χ_j / Σ_j V_j W(x − x_j)` (χ = 1 on the
//! bubble's particles, Wendland C2 of support 4dx, Shepard-normalised so that C is ½ half-way
//! between the phases whatever the particle volumes), traced by marching squares. Its length is
//! the bubble's perimeter P_b and the area it encloses A; the circularity is the perimeter of
//! the circle of that area over P_b, `2√(πA)/P_b` (1 for a circle, smaller when deformed).

/// The particles of one frame.
pub struct Frame<'a> {
    /// Positions x.
    pub x: &'a [f64],
    /// Positions y.
    pub y: &'a [f64],
    /// Volumes m/ρ.
    pub vol: &'a [f64],
    /// Whether each particle belongs to the bubble.
    pub inside: &'a [bool],
}

/// The ½ contour of the colour field.
#[derive(Clone, Copy, Debug)]
pub struct Outline {
    /// Its length.
    pub perimeter: f64,
    /// The area it encloses.
    pub area: f64,
}

impl Outline {
    /// `2√(πA)/P`.
    pub fn circularity(&self) -> f64 {
        2.0 * (std::f64::consts::PI * self.area).sqrt() / self.perimeter
    }
}

/// Wendland C2 in 2-D up to a constant (the field is normalised): `(1 − q)⁴(1 + 4q)`, q = r/s.
fn wendland(r: f64, s: f64) -> f64 {
    let q = r / s;
    if q >= 1.0 {
        0.0
    } else {
        (1.0 - q).powi(4) * (1.0 + 4.0 * q)
    }
}

/// The outline of the bubble of `f`, whose particle spacing is `dx`; `None` without bubble
/// particles.
pub fn outline(f: &Frame, dx: f64) -> Option<Outline> {
    let s = 4.0 * dx;
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for i in (0..f.x.len()).filter(|&i| f.inside[i]) {
        x0 = x0.min(f.x[i]);
        x1 = x1.max(f.x[i]);
        y0 = y0.min(f.y[i]);
        y1 = y1.max(f.y[i]);
    }
    if x0 > x1 {
        return None;
    }
    let (x0, y0) = (x0 - 2.0 * s, y0 - 2.0 * s);
    let d = dx / 4.0;
    let nx = ((x1 + 2.0 * s - x0) / d).ceil() as usize + 1;
    let ny = ((y1 + 2.0 * s - y0) / d).ceil() as usize + 1;
    // particles binned by cells of the kernel's support
    let (cx, cy) = (
        (nx as f64 * d / s) as usize + 1,
        (ny as f64 * d / s) as usize + 1,
    );
    let mut bins = vec![Vec::new(); cx * cy];
    for i in 0..f.x.len() {
        let (bx, by) = ((f.x[i] - x0) / s, (f.y[i] - y0) / s);
        if bx >= 0.0 && by >= 0.0 && (bx as usize) < cx && (by as usize) < cy {
            bins[by as usize * cx + bx as usize].push(i);
        }
    }
    let mut c = vec![0.0; nx * ny];
    for gy in 0..ny {
        for gx in 0..nx {
            let (px, py) = (x0 + gx as f64 * d, y0 + gy as f64 * d);
            let (bx, by) = (((px - x0) / s) as isize, ((py - y0) / s) as isize);
            let (mut num, mut den) = (0.0, 0.0);
            for ky in (by - 1).max(0)..=(by + 1).min(cy as isize - 1) {
                for kx in (bx - 1).max(0)..=(bx + 1).min(cx as isize - 1) {
                    for &i in &bins[ky as usize * cx + kx as usize] {
                        let w = f.vol[i] * wendland((f.x[i] - px).hypot(f.y[i] - py), s);
                        den += w;
                        if f.inside[i] {
                            num += w;
                        }
                    }
                }
            }
            c[gy * nx + gx] = if den > 0.0 { num / den - 0.5 } else { -0.5 };
        }
    }
    let (mut perimeter, mut twice_area) = (0.0, 0.0);
    for gy in 0..ny - 1 {
        for gx in 0..nx - 1 {
            // corners counter-clockwise from the lower left, and edge k from corner k to k+1
            let corner = |k: usize| -> (f64, f64, f64) {
                let (ix, iy) = [(0, 0), (1, 0), (1, 1), (0, 1)][k];
                let v = c[(gy + iy) * nx + gx + ix];
                (x0 + (gx + ix) as f64 * d, y0 + (gy + iy) as f64 * d, v)
            };
            let cs: Vec<_> = (0..4).map(corner).collect();
            let crossing = |k: usize| -> Option<(f64, f64)> {
                let (a, b) = (cs[k], cs[(k + 1) % 4]);
                ((a.2 > 0.0) != (b.2 > 0.0)).then(|| {
                    let t = a.2 / (a.2 - b.2);
                    (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
                })
            };
            let edges: Vec<usize> = (0..4).filter(|&k| crossing(k).is_some()).collect();
            let pairs: Vec<(usize, usize)> = match edges.len() {
                2 => vec![(edges[0], edges[1])],
                4 => {
                    // a saddle: where the centre has corner 0's sign, corners 0 and 2 are joined and
                    // the contour cuts off corners 1 and 3
                    let centre: f64 = cs.iter().map(|q| q.2).sum::<f64>() / 4.0;
                    if (centre > 0.0) == (cs[0].2 > 0.0) {
                        vec![(0, 1), (2, 3)]
                    } else {
                        vec![(1, 2), (3, 0)]
                    }
                }
                _ => vec![],
            };
            for (e1, e2) in pairs {
                let (p, q) = (crossing(e1).unwrap(), crossing(e2).unwrap());
                // the corners on either side of the segment are of one class each (a straight
                // cut); the corner farthest from it decides (one on the line, where the field is
                // exactly ½, would not)
                let side =
                    |r: &(f64, f64, f64)| (q.0 - p.0) * (r.1 - p.1) - (q.1 - p.1) * (r.0 - p.0);
                let r = cs
                    .iter()
                    .max_by(|a, b| side(a).abs().total_cmp(&side(b).abs()))
                    .unwrap();
                // orient the segment with the bubble on its left
                let (p, q) = if (side(r) > 0.0) == (r.2 > 0.0) {
                    (p, q)
                } else {
                    (q, p)
                };
                perimeter += (q.0 - p.0).hypot(q.1 - p.1);
                twice_area += p.0 * q.1 - q.0 * p.1;
            }
        }
    }
    Some(Outline {
        perimeter,
        area: 0.5 * twice_area,
    })
}

/// The bubble's particle clusters: particles closer than `link` are in one cluster.
pub fn clusters(x: &[f64], y: &[f64], link: f64) -> usize {
    let n = x.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| x[a].total_cmp(&x[b]));
    for (k, &i) in order.iter().enumerate() {
        for &j in &order[k + 1..] {
            if x[j] - x[i] > link {
                break;
            }
            if (x[j] - x[i]).hypot(y[j] - y[i]) < link {
                let (a, b) = (root(&mut parent, i), root(&mut parent, j));
                parent[a] = b;
            }
        }
    }
    (0..n).filter(|&i| root(&mut parent, i) == i).count()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A lattice disc of radius 0.25 at dx = 1/40: the outline's circularity is 1 within the
    /// lattice's staircase smoothed by the kernel (0.5 %; 0.4 % measured), its area πR² within 1 %.
    #[test]
    fn lattice_disc_is_circular() {
        let dx = 1.0 / 40.0;
        let (mut x, mut y, mut inside) = (vec![], vec![], vec![]);
        for i in 0..40 {
            for j in 0..40 {
                let (px, py) = ((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
                x.push(px);
                y.push(py);
                inside.push((px - 0.5).hypot(py - 0.5) < 0.25);
            }
        }
        let vol = vec![dx * dx; x.len()];
        let f = Frame {
            x: &x,
            y: &y,
            vol: &vol,
            inside: &inside,
        };
        let o = outline(&f, dx).unwrap();
        let a = std::f64::consts::PI * 0.0625;
        println!("lattice disc: {o:?}, circularity {:.5}", o.circularity());
        assert!((o.circularity() - 1.0).abs() < 5e-3, "{o:?}");
        assert!((o.area - a).abs() < 0.01 * a, "{o:?}");
        let xs: Vec<f64> = (0..x.len()).filter(|&i| inside[i]).map(|i| x[i]).collect();
        let ys: Vec<f64> = (0..x.len()).filter(|&i| inside[i]).map(|i| y[i]).collect();
        assert_eq!(clusters(&xs, &ys, 1.5 * dx), 1);
    }
}
