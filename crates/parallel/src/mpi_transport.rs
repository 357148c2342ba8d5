//! The MPI transport (rsmpi over the system's MPI library).

use crate::exchange::Exchange;
use mpi::collective::SystemOperation;
use mpi::datatype::{Partition, PartitionMut};
use mpi::environment::Universe;
use mpi::topology::SimpleCommunicator;
use mpi::traits::*;
use mpi::{Count, Threading};
use sph::comm::Comm;

/// `MPI_COMM_WORLD`. MPI is started with `MPI_THREAD_SERIALIZED`: one thread at a time
/// calls it, the one that runs the steps (the program runs its script on a worker of its
/// thread pool, not on the thread that started MPI; the passes' threads never call MPI),
/// which is what makes sharing the handle between threads sound.
pub struct Mpi {
    world: SimpleCommunicator,
    /// A communicator of its own for the end of a failed run ([`Mpi::all_failed`]), so
    /// that its barrier cannot meet a collective of the run.
    errors: Option<SimpleCommunicator>,
    rank: usize,
    size: usize,
}

// SAFETY: see the type's doc: one thread at a time, the one that drives the run, calls MPI.
unsafe impl Send for Mpi {}
// SAFETY: as above.
unsafe impl Sync for Mpi {}

impl Mpi {
    /// Starts MPI (once per program); `None` when it was started already. Keep the universe
    /// until the end: dropping it finalises MPI.
    pub fn init() -> Option<(Universe, Mpi)> {
        let (universe, _) = mpi::initialize_with_threading(Threading::Serialized)?;
        let world = universe.world();
        let (rank, size) = (world.rank() as usize, world.size() as usize);
        let errors = Some(world.duplicate());
        Some((
            universe,
            Mpi {
                world,
                errors,
                rank,
                size,
            },
        ))
    }

    /// Another handle on the same communicator.
    pub fn duplicate(&self) -> Mpi {
        Mpi {
            world: self.world.duplicate(),
            errors: None,
            rank: self.rank,
            size: self.size,
        }
    }

    /// Waits for every process.
    pub fn barrier(&self) {
        self.world.barrier();
    }

    /// Whether every process reaches this call within `wait` (they all failed at the same
    /// point). Where one does not, this process calls `alone` and stops every process.
    pub fn all_failed(&self, wait: std::time::Duration, alone: impl FnOnce()) -> bool {
        let Some(c) = &self.errors else {
            return false;
        };
        let t0 = std::time::Instant::now();
        let mut req = c.immediate_barrier();
        loop {
            match req.test() {
                Ok(_) => return true,
                Err(r) => req = r,
            }
            if t0.elapsed() > wait {
                alone();
                self.abort(1);
            }
            std::thread::sleep(std::time::Duration::from_millis(2));
        }
    }

    /// Stops every process (after an error that not all of them saw).
    pub fn abort(&self, code: i32) -> ! {
        self.world.abort(code)
    }

    fn reduce<T: Equivalence + Copy>(&self, v: &mut [T], op: SystemOperation) {
        if self.size > 1 && !v.is_empty() {
            let send = v.to_vec();
            self.world.all_reduce_into(&send[..], v, op);
        }
    }
}

fn displacements(counts: &[Count]) -> Vec<Count> {
    counts
        .iter()
        .scan(0, |acc, &c| {
            let d = *acc;
            *acc += c;
            Some(d)
        })
        .collect()
}

impl Comm for Mpi {
    fn rank(&self) -> usize {
        self.rank
    }
    fn size(&self) -> usize {
        self.size
    }
    fn sum(&self, v: &mut [f64]) {
        self.reduce(v, SystemOperation::sum());
    }
    fn min(&self, v: &mut [f64]) {
        self.reduce(v, SystemOperation::min());
    }
    fn max(&self, v: &mut [f64]) {
        self.reduce(v, SystemOperation::max());
    }
    fn sum_u64(&self, v: &mut [u64]) {
        self.reduce(v, SystemOperation::sum());
    }
    fn all_gather(&self, local: &[f64]) -> Vec<f64> {
        if self.size == 1 {
            return local.to_vec();
        }
        let mut counts = vec![0 as Count; self.size];
        self.world
            .all_gather_into(&(local.len() as Count), &mut counts[..]);
        let displs = displacements(&counts);
        let total: Count = counts.iter().sum();
        let mut buf = vec![0.0; total as usize];
        {
            let mut part = PartitionMut::new(&mut buf[..], &counts[..], &displs[..]);
            self.world.all_gather_varcount_into(local, &mut part);
        }
        buf
    }
}

impl Exchange for Mpi {
    fn shift(&self, to: Option<usize>, data: &[f64], from: Option<usize>) -> Vec<f64> {
        mpi::request::scope(|scope| {
            let req = to.map(|t| {
                self.world
                    .process_at_rank(t as i32)
                    .immediate_send(scope, data)
            });
            let got = from
                .map(|f| self.world.process_at_rank(f as i32).receive_vec::<f64>().0)
                .unwrap_or_default();
            if let Some(r) = req {
                r.wait();
            }
            got
        })
    }

    fn all_to_all(&self, out: &[Vec<f64>]) -> Vec<f64> {
        let send_counts: Vec<Count> = out.iter().map(|v| v.len() as Count).collect();
        let mut recv_counts = vec![0 as Count; self.size];
        self.world
            .all_to_all_into(&send_counts[..], &mut recv_counts[..]);
        let flat: Vec<f64> = out.concat();
        let (sd, rd) = (displacements(&send_counts), displacements(&recv_counts));
        let total: Count = recv_counts.iter().sum();
        let mut buf = vec![0.0; total as usize];
        {
            let send = Partition::new(&flat[..], &send_counts[..], &sd[..]);
            let mut recv = PartitionMut::new(&mut buf[..], &recv_counts[..], &rd[..]);
            self.world.all_to_all_varcount_into(&send, &mut recv);
        }
        buf
    }
}
