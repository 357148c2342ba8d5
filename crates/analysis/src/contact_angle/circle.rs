//! The least-squares circle.

use crate::fit::{normal_equations, refine, solve, RoundFit};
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
    let (m, rhs) = normal_equations(
        (0..n).map(|i| ([2.0 * u[i], 2.0 * v[i], 1.0], u[i] * u[i] + v[i] * v[i])),
    );
    let [a0, b0, c0] = solve(m, rhs).ok_or(AnalysisError::Geometry("points are collinear"))?;
    let r0 = c0 + a0 * a0 + b0 * b0;
    if r0.is_nan() || r0 <= 0.0 {
        return Err(AnalysisError::Geometry("algebraic circle fit failed"));
    }
    let (p, f) = refine(
        n,
        [a0, b0, r0.sqrt()],
        |i, p| (u[i] - p[0]).hypot(v[i] - p[1]),
        |i, p, d| [-(u[i] - p[0]) / d, -(v[i] - p[1]) / d, -1.0],
    );
    Ok(Circle {
        center: [p[0] + mx, p[1] + my],
        radius: p[2].abs(),
        residual_rms: (f / nf).sqrt(),
        points: n,
    })
}

impl RoundFit<2> for Circle {
    fn fit(points: &[[f64; 2]]) -> Result<Self> {
        let (x, y): (Vec<f64>, Vec<f64>) = points.iter().map(|p| (p[0], p[1])).unzip();
        fit_circle(&x, &y)
    }

    fn foot(&self, p: &[f64; 2]) -> [f64; 2] {
        let [a, b] = self.center;
        let d = (p[0] - a).hypot(p[1] - b);
        if d > 0.0 {
            [
                a + self.radius * (p[0] - a) / d,
                b + self.radius * (p[1] - b) / d,
            ]
        } else {
            *p
        }
    }
}
