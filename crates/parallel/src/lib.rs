//! meniscus over several processes: a brick grid of processes ([`decomp`]), each owning the
//! particles in its brick, with ghosts from its neighbours and particles handed over at the
//! list rebuilds ([`brick::BrickHalo`], the engine's [`sph::halo::Halo`]). The transport is
//! MPI (feature `mpi`, [`mpi_transport`]); without it, [`sph::comm::Serial`] runs the same
//! halo in one process.

pub mod brick;
pub mod decomp;
pub mod exchange;
#[cfg(feature = "mpi")]
pub mod mpi_transport;
pub mod row;

pub use brick::{BrickHalo, Traffic};
pub use decomp::Grid;
pub use exchange::Exchange;
#[cfg(feature = "mpi")]
pub use mpi;
