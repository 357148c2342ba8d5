//! Small statistics for time series: tail averages, straight-line fits, oscillation period.

use crate::{same_len, AnalysisError, Result};

/// Mean and spread of the last part of a series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TailStats {
    /// Arithmetic mean of the samples used.
    pub mean: f64,
    /// Sample standard deviation (divisor `n − 1`; 0 when `n = 1`).
    pub std: f64,
    /// Number of samples used.
    pub n: usize,
}

/// Mean and sample standard deviation of the last `fraction` of `samples`
/// (`ceil(fraction · len)` samples, at least one; `fraction` in `(0, 1]`). Two-pass formula.
///
/// # Errors
/// Empty series or `fraction` outside `(0, 1]`.
pub fn tail_stats(samples: &[f64], fraction: f64) -> Result<TailStats> {
    if !(fraction > 0.0 && fraction <= 1.0) {
        return Err(AnalysisError::BadParameter {
            name: "fraction",
            value: fraction,
            reason: "must lie in (0, 1]",
        });
    }
    if samples.is_empty() {
        return Err(AnalysisError::TooFewPoints {
            what: "samples",
            found: 0,
            needed: 1,
        });
    }
    let n = ((fraction * samples.len() as f64).ceil() as usize).clamp(1, samples.len());
    let tail = &samples[samples.len() - n..];
    let mean = tail.iter().sum::<f64>() / n as f64;
    let std = if n > 1 {
        (tail.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    Ok(TailStats { mean, std, n })
}

/// Least-squares straight line `y = slope · x + intercept`; returns `(slope, intercept)`.
///
/// # Errors
/// Unequal lengths, fewer than two points, or all `x` equal.
pub fn linear_fit(x: &[f64], y: &[f64]) -> Result<(f64, f64)> {
    same_len("y", y.len(), x.len())?;
    if x.len() < 2 {
        return Err(AnalysisError::TooFewPoints {
            what: "points for a line fit",
            found: x.len(),
            needed: 2,
        });
    }
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxx: f64 = x.iter().map(|v| (v - mx).powi(2)).sum();
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    if sxx <= 0.0 {
        return Err(AnalysisError::Geometry("all abscissae are equal"));
    }
    let slope = sxy / sxx;
    Ok((slope, my - slope * mx))
}

/// Period of an oscillating (possibly damped, possibly drifting) signal `y(t)` from the zero
/// crossings of the detrended signal.
///
/// The least-squares line through `(t, y)` is subtracted, the crossings of zero are located by
/// linear interpolation between samples, and a straight line `t_k = t_0 + k·T/2` is fitted to
/// the crossing times `t_k` (so every crossing counts, not only the first and last); the
/// period is twice its slope. Sample the signal at least ~10 times per period; a strongly
/// damped signal whose oscillation sinks below the drift is not measurable this way.
///
/// # Errors
/// Unequal lengths, or fewer than three zero crossings (less than one full period).
pub fn oscillation_period(t: &[f64], y: &[f64]) -> Result<f64> {
    let (slope, intercept) = linear_fit(t, y)?;
    let d: Vec<f64> = t
        .iter()
        .zip(y)
        .map(|(ti, yi)| yi - (slope * ti + intercept))
        .collect();
    let mut crossings = Vec::new();
    for i in 1..d.len() {
        let (a, b) = (d[i - 1], d[i]);
        if (a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0) {
            if b == 0.0 {
                // counted here; the next pair starts at 0 and is skipped by the strict test
                crossings.push(t[i]);
            } else {
                crossings.push(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
            }
        }
    }
    if crossings.len() < 3 {
        return Err(AnalysisError::TooFewPoints {
            what: "zero crossings of the detrended signal",
            found: crossings.len(),
            needed: 3,
        });
    }
    let k: Vec<f64> = (0..crossings.len()).map(|i| i as f64).collect();
    let (half, _) = linear_fit(&k, &crossings)?;
    Ok(2.0 * half)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn tail_statistics() {
        let s: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let r = tail_stats(&s, 0.4).unwrap();
        assert_eq!(r.n, 4);
        assert_eq!(r.mean, 7.5);
        // values 6,7,8,9: sum of squares of deviations 5, /3
        assert!((r.std - (5.0f64 / 3.0).sqrt()).abs() < 1e-15);
        let r = tail_stats(&s, 0.01).unwrap();
        assert_eq!((r.n, r.mean, r.std), (1, 9.0, 0.0));
        assert_eq!(tail_stats(&s, 1.0).unwrap().mean, 4.5);
        assert!(tail_stats(&s, 0.0).is_err());
        assert!(tail_stats(&s, 1.5).is_err());
        assert!(tail_stats(&[], 0.5).is_err());
    }

    #[test]
    fn line_fit_recovers_a_line() {
        let x = [0.0, 1.0, 2.0, 4.0];
        let y: Vec<f64> = x.iter().map(|v| 3.0 * v - 2.0).collect();
        let (a, b) = linear_fit(&x, &y).unwrap();
        assert!((a - 3.0).abs() < 1e-14 && (b + 2.0).abs() < 1e-14);
        assert!(linear_fit(&[1.0, 1.0], &[0.0, 1.0]).is_err());
        assert!(linear_fit(&[1.0], &[0.0]).is_err());
        assert!(linear_fit(&[1.0, 2.0], &[0.0]).is_err());
    }

    #[test]
    fn period_of_a_damped_drifting_sinusoid() {
        // y = 0.3 + 0.05 t + exp(-t/tau) sin(2 pi t/T + phi), 6 periods, 40 samples per period
        let (period, tau, phi) = (0.137, 0.5, 0.4);
        let t: Vec<f64> = (0..240).map(|i| i as f64 * period / 40.0).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| 0.3 + 0.05 * t + (-t / tau).exp() * (TAU * t / period + phi).sin())
            .collect();
        let p = oscillation_period(&t, &y).unwrap();
        assert!((p - period).abs() < 2e-3 * period, "{p}");
        // a pure sinusoid with an integer number of periods: sub-per-mille
        let y: Vec<f64> = t.iter().map(|&t| (TAU * t / period + phi).sin()).collect();
        let p = oscillation_period(&t, &y).unwrap();
        assert!((p - period).abs() < 5e-4 * period, "{p}");
        // less than a period is an error
        let t: Vec<f64> = (0..10).map(|i| i as f64 * 0.01).collect();
        let y: Vec<f64> = t.iter().map(|&t| (TAU * t).sin()).collect();
        assert!(matches!(
            oscillation_period(&t, &y),
            Err(AnalysisError::TooFewPoints { .. })
        ));
    }
}
