//! The pieces that the circle fit ([`crate::contact_angle::fit_circle`]) and the sphere fit
//! ([`crate::contact_angle_3d::fit_sphere`]) share: the normal equations of the algebraic
//! start, the linear solve, the Gauss–Newton refinement on the geometric residuals, and the
//! selection of the fit points by their radial foot on the fitted shape. `P` is the number of
//! parameters (the centre's coordinates, then the radius last).

use crate::contact_angle::MIN_FIT_POINTS;
use crate::{AnalysisError, Result};

/// Normal equations `(Σ rᵀr, Σ rᵀz)` of the linear least squares `r·q = z` over the given
/// rows `(r, z)`.
pub(crate) fn normal_equations<const P: usize>(
    rows: impl Iterator<Item = ([f64; P], f64)>,
) -> ([[f64; P]; P], [f64; P]) {
    let mut m = [[0.0; P]; P];
    let mut rhs = [0.0; P];
    for (row, z) in rows {
        for r in 0..P {
            for c in 0..P {
                m[r][c] += row[r] * row[c];
            }
            rhs[r] += row[r] * z;
        }
    }
    (m, rhs)
}

/// Gauss–Newton with step halving on the geometric residuals `d_i − p[P−1]` of `n` points,
/// from `start`: `dist(i, p)` is the distance `d_i` of point `i` from the centre in `p`,
/// `row(i, p, d_i)` its Jacobian row `(−(x_i − c)/d_i, −1)`. Stops after 200 steps, when no
/// halved step lowers the cost, or when a step is below 1e-13 of the radius. Returns the
/// parameters and the cost `Σ (d_i − R)²` (radius possibly negative: take its magnitude).
pub(crate) fn refine<const P: usize>(
    n: usize,
    start: [f64; P],
    dist: impl Fn(usize, &[f64; P]) -> f64,
    row: impl Fn(usize, &[f64; P], f64) -> [f64; P],
) -> ([f64; P], f64) {
    let cost = |p: &[f64; P]| -> f64 { (0..n).map(|i| (dist(i, p) - p[P - 1]).powi(2)).sum() };
    let mut p = start;
    let mut f = cost(&p);
    for _ in 0..200 {
        let mut jtj = [[0.0; P]; P];
        let mut jtr = [0.0; P];
        for i in 0..n {
            let d = dist(i, &p);
            if d == 0.0 {
                continue;
            }
            let jr = row(i, &p, d);
            let res = d - p[P - 1];
            for r in 0..P {
                for c in 0..P {
                    jtj[r][c] += jr[r] * jr[c];
                }
                jtr[r] -= jr[r] * res;
            }
        }
        let Some(step) = solve(jtj, jtr) else { break };
        let mut lambda = 1.0;
        let mut improved = false;
        while lambda > 1e-6 {
            let q: [f64; P] = std::array::from_fn(|k| p[k] + lambda * step[k]);
            let fq = cost(&q);
            if fq <= f {
                p = q;
                f = fq;
                improved = true;
                break;
            }
            lambda *= 0.5;
        }
        let size: f64 = step.iter().map(|v| v.abs()).sum();
        if !improved || lambda * size < 1e-13 * p[P - 1].abs() {
            break;
        }
    }
    (p, f)
}

/// Solves an N×N linear system by Gaussian elimination with partial pivoting; `None` when
/// singular.
pub(crate) fn solve<const N: usize>(mut m: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    let scale = m.iter().flatten().fold(0.0f64, |acc, v| acc.max(v.abs()));
    if scale == 0.0 {
        return None;
    }
    for col in 0..N {
        let piv = (col..N).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[piv][col].abs() <= 1e-14 * scale {
            return None;
        }
        m.swap(col, piv);
        b.swap(col, piv);
        for r in col + 1..N {
            let f = m[r][col] / m[col][col];
            let pivot_row = m[col];
            for (mc, pc) in m[r][col..].iter_mut().zip(&pivot_row[col..]) {
                *mc -= f * pc;
            }
            b[r] -= f * b[col];
        }
    }
    let mut out = [0.0; N];
    for r in (0..N).rev() {
        let mut acc = b[r];
        for c in r + 1..N {
            acc -= m[r][c] * out[c];
        }
        out[r] = acc / m[r][r];
    }
    Some(out)
}

/// A round shape (circle, sphere) fitted to points in `D` dimensions.
pub(crate) trait RoundFit<const D: usize>: Sized {
    /// The least-squares shape through `points`.
    fn fit(points: &[[f64; D]]) -> Result<Self>;
    /// The radial foot of `p` on the shape (`p` itself at the centre).
    fn foot(&self, p: &[f64; D]) -> [f64; D];
}

/// Fits a shape to the points that `first` keeps, then again to those that `again` keeps
/// given their radial foot on the fitted shape and themselves, until the selection is stable
/// (at most 10 rounds): a cut by the points' own position through the band of points around
/// a slanted interface would remove more of the band's outer side and bias the fit inwards.
/// `what` names the selection in the error when fewer than MIN_FIT_POINTS are left.
pub(crate) fn fit_selected<const D: usize, S: RoundFit<D>>(
    points: &[[f64; D]],
    first: impl Fn(&[f64; D]) -> bool,
    again: impl Fn(&[f64; D], &[f64; D]) -> bool,
    what: &'static str,
) -> Result<S> {
    let mut keep: Vec<bool> = points.iter().map(&first).collect();
    for round in 1.. {
        let sel: Vec<[f64; D]> = points
            .iter()
            .zip(&keep)
            .filter(|(_, &k)| k)
            .map(|(p, _)| *p)
            .collect();
        if sel.len() < MIN_FIT_POINTS {
            return Err(AnalysisError::TooFewPoints {
                what,
                found: sel.len(),
                needed: MIN_FIT_POINTS,
            });
        }
        let shape = S::fit(&sel)?;
        let next: Vec<bool> = points.iter().map(|p| again(&shape.foot(p), p)).collect();
        if next == keep || round >= 10 {
            return Ok(shape);
        }
        keep = next;
    }
    unreachable!("the loop returns")
}
