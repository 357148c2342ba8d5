//! What the halo needs of a transport between processes, beyond the engine's reductions.

use sph::comm::{Comm, Serial};

/// Point-to-point and all-to-all exchanges of `f64` rows. Every process makes the same
/// calls in the same order (they are collective in effect).
pub trait Exchange: Comm {
    /// Sends `data` to `to` and returns what `from` sent here in its matching call
    /// (`None`: nothing to send, or nothing to receive).
    fn shift(&self, to: Option<usize>, data: &[f64], from: Option<usize>) -> Vec<f64>;
    /// Sends `out[r]` to every rank `r`; returns what every rank sent here, in rank order.
    fn all_to_all(&self, out: &[Vec<f64>]) -> Vec<f64>;
}

/// One process talking to itself: what it sends it receives. For a halo of one process
/// (tests, and `mpirun -np 1` without MPI); its reductions are the engine's [`Serial`] ones.
impl Exchange for Serial {
    fn shift(&self, to: Option<usize>, data: &[f64], from: Option<usize>) -> Vec<f64> {
        match (to, from) {
            (Some(_), Some(_)) => data.to_vec(),
            _ => Vec::new(),
        }
    }

    fn all_to_all(&self, out: &[Vec<f64>]) -> Vec<f64> {
        out.first().cloned().unwrap_or_default()
    }
}
