//! The seam to other processes: every value the engine needs over the whole system.
//!
//! A step computes on the owned particles of one process; whatever must be the same on all
//! processes (the decision to rebuild the lists, the time-step minimum, shrink-wrapped faces,
//! blow-up checks, fix totals) goes through a [`Comm`]. [`Serial`], the default, returns its
//! input, so a single process computes exactly what it did without the seam.
//! The engine calls these collectively: every process makes the same calls in the same order.

/// Reductions over all processes.
pub trait Comm: Send + Sync {
    /// This process's index, 0-based.
    fn rank(&self) -> usize {
        0
    }
    /// Number of processes.
    fn size(&self) -> usize {
        1
    }
    /// Element-wise sums over all processes, in place.
    fn sum(&self, v: &mut [f64]);
    /// Element-wise minima over all processes, in place.
    fn min(&self, v: &mut [f64]);
    /// Element-wise maxima over all processes, in place.
    fn max(&self, v: &mut [f64]);
    /// Element-wise integer sums over all processes, in place.
    fn sum_u64(&self, v: &mut [u64]);
    /// Every process's `local`, concatenated in the order of the ranks (on every process).
    fn all_gather(&self, local: &[f64]) -> Vec<f64> {
        local.to_vec()
    }
    /// Whether `b` holds on some process.
    fn any(&self, b: bool) -> bool {
        let mut v = [b as u64];
        self.sum_u64(&mut v);
        v[0] > 0
    }
    /// The sum of one value.
    fn sum1(&self, x: f64) -> f64 {
        let mut v = [x];
        self.sum(&mut v);
        v[0]
    }
    /// The minimum of one value.
    fn min1(&self, x: f64) -> f64 {
        let mut v = [x];
        self.min(&mut v);
        v[0]
    }
}

/// One process: every reduction is the identity.
#[derive(Clone, Copy, Debug, Default)]
pub struct Serial;

impl Comm for Serial {
    fn sum(&self, _: &mut [f64]) {}
    fn min(&self, _: &mut [f64]) {}
    fn max(&self, _: &mut [f64]) {}
    fn sum_u64(&self, _: &mut [u64]) {}
    fn any(&self, b: bool) -> bool {
        b
    }
}
