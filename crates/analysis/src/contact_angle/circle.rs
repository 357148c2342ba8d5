//! Circle fits: the least-squares circle and the selection of the points it is fitted to.

use super::MIN_FIT_POINTS;
use crate::{same_len, AnalysisError, Result};

/// A fitted circle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre.
    pub center: [f64; 2],
    /// Radius.
    pub radius: f64,
    /// RMS geometric residual `√(mean (|p − c| − R)²)`.
    pub residual_rms: f64,
    /// Number of points fitted.
    pub points: usize,
}

/// Least-squares circle through points: Kasa's algebraic fit (minimises
/// `Σ (x² + y² + Dx + Ey + F)²`, a linear problem; Kasa 1976) as the start, then Gauss–Newton
/// with step halving on the geometric residuals `d_i − R`, `d_i = |p_i − c|`, Jacobian rows
/// `(−(x_i − a)/d_i, −(y_i − b)/d_i, −1)` (Chernov 2010 §4.2). Coordinates are centred on
/// the mean point first, for conditioning.
///
/// # Errors
/// Unequal lengths, fewer than 3 points, or collinear points.
pub fn fit_circle(x: &[f64], y: &[f64]) -> Result<Circle> {
    same_len("y", y.len(), x.len())?;
    let n = x.len();
    if n < 3 {
        return Err(AnalysisError::TooFewPoints {
            what: "points for a circle fit",
            found: n,
            needed: 3,
        });
    }
    let nf = n as f64;
    let mx = x.iter().sum::<f64>() / nf;
    let my = y.iter().sum::<f64>() / nf;
    let u: Vec<f64> = x.iter().map(|v| v - mx).collect();
    let v: Vec<f64> = y.iter().map(|w| w - my).collect();
    // Kasa: u^2 + v^2 = 2a u + 2b v + c, c = R^2 - a^2 - b^2
    let mut m = [[0.0; 3]; 3];
    let mut rhs = [0.0; 3];
    for i in 0..n {
        let row = [2.0 * u[i], 2.0 * v[i], 1.0];
        let z = u[i] * u[i] + v[i] * v[i];
        for r in 0..3 {
            for c in 0..3 {
                m[r][c] += row[r] * row[c];
            }
            rhs[r] += row[r] * z;
        }
    }
    let [a0, b0, c0] = solve3(m, rhs).ok_or(AnalysisError::Geometry("points are collinear"))?;
    let r0 = c0 + a0 * a0 + b0 * b0;
    if r0.is_nan() || r0 <= 0.0 {
        return Err(AnalysisError::Geometry("algebraic circle fit failed"));
    }
    let mut p = [a0, b0, r0.sqrt()];
    let cost = |p: &[f64; 3]| -> f64 {
        (0..n)
            .map(|i| ((u[i] - p[0]).hypot(v[i] - p[1]) - p[2]).powi(2))
            .sum()
    };
    let mut f = cost(&p);
    for _ in 0..200 {
        let mut jtj = [[0.0; 3]; 3];
        let mut jtr = [0.0; 3];
        for i in 0..n {
            let d = (u[i] - p[0]).hypot(v[i] - p[1]);
            if d == 0.0 {
                continue;
            }
            let jr = [-(u[i] - p[0]) / d, -(v[i] - p[1]) / d, -1.0];
            let res = d - p[2];
            for r in 0..3 {
                for c in 0..3 {
                    jtj[r][c] += jr[r] * jr[c];
                }
                jtr[r] -= jr[r] * res;
            }
        }
        let Some(step) = solve3(jtj, jtr) else { break };
        let mut lambda = 1.0;
        let mut improved = false;
        while lambda > 1e-6 {
            let q = [
                p[0] + lambda * step[0],
                p[1] + lambda * step[1],
                p[2] + lambda * step[2],
            ];
            let fq = cost(&q);
            if fq <= f {
                p = q;
                f = fq;
                improved = true;
                break;
            }
            lambda *= 0.5;
        }
        let size = step[0].abs() + step[1].abs() + step[2].abs();
        if !improved || lambda * size < 1e-13 * p[2].abs() {
            break;
        }
    }
    Ok(Circle {
        center: [p[0] + mx, p[1] + my],
        radius: p[2].abs(),
        residual_rms: (f / nf).sqrt(),
        points: n,
    })
}

/// Solves a 3×3 linear system by Gaussian elimination with partial pivoting; `None` when
/// singular.
fn solve3(mut m: [[f64; 3]; 3], mut b: [f64; 3]) -> Option<[f64; 3]> {
    let scale = m.iter().flatten().fold(0.0f64, |acc, v| acc.max(v.abs()));
    if scale == 0.0 {
        return None;
    }
    for col in 0..3 {
        let piv = (col..3).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[piv][col].abs() <= 1e-14 * scale {
            return None;
        }
        m.swap(col, piv);
        b.swap(col, piv);
        for r in col + 1..3 {
            let f = m[r][col] / m[col][col];
            let pivot_row = m[col];
            for (mc, pc) in m[r][col..].iter_mut().zip(&pivot_row[col..]) {
                *mc -= f * pc;
            }
            b[r] -= f * b[col];
        }
    }
    let mut out = [0.0; 3];
    for r in (0..3).rev() {
        let mut acc = b[r];
        for c in r + 1..3 {
            acc -= m[r][c] * out[c];
        }
        out[r] = acc / m[r][r];
    }
    Some(out)
}

/// Fits a circle to the points that `first` keeps, then again to those that `again` keeps
/// given their radial foot on the fitted circle and themselves, until the selection is stable
/// (at most 10 rounds): a cut by the points' own position through the band of
/// points around a slanted interface would remove more of the band's outer side and bias the
/// fit inwards. `what` names the selection in the error when fewer than MIN_FIT_POINTS are left.
pub(crate) fn fit_selected(
    fx: &[f64],
    fy: &[f64],
    first: impl Fn(f64, f64) -> bool,
    again: impl Fn([f64; 2], [f64; 2]) -> bool,
    what: &'static str,
) -> Result<Circle> {
    let mut keep: Vec<bool> = (0..fx.len()).map(|k| first(fx[k], fy[k])).collect();
    let mut rounds = 0;
    loop {
        let sx: Vec<f64> = (0..fx.len()).filter(|&k| keep[k]).map(|k| fx[k]).collect();
        let sy: Vec<f64> = (0..fy.len()).filter(|&k| keep[k]).map(|k| fy[k]).collect();
        if sx.len() < MIN_FIT_POINTS {
            return Err(AnalysisError::TooFewPoints {
                what,
                found: sx.len(),
                needed: MIN_FIT_POINTS,
            });
        }
        let mut circle = fit_circle(&sx, &sy)?;
        circle.points = sx.len();
        rounds += 1;
        let [a, b] = circle.center;
        let next: Vec<bool> = (0..fx.len())
            .map(|k| {
                let d = (fx[k] - a).hypot(fy[k] - b);
                let (px, py) = if d > 0.0 {
                    (
                        a + circle.radius * (fx[k] - a) / d,
                        b + circle.radius * (fy[k] - b) / d,
                    )
                } else {
                    (fx[k], fy[k])
                };
                again([px, py], [fx[k], fy[k]])
            })
            .collect();
        if next == keep || rounds >= 10 {
            return Ok(circle);
        }
        keep = next;
    }
}
