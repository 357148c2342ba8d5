//! The pair virial of the fused path, `W = Σ_pairs f_c r_ij ⊗ r_ij` (diagonal), summed on
//! the steps whose output needs it from the compact rows that pass A left: the central part
//! `f_c` of `sph/taitwater/multiphase` (its pressure term, as LAMMPS tallies it; the surface
//! stress tallies none). Read-only, so the run's state does not depend on whether it ran.

use super::{FusedPair, FusedScratch};
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use crate::physics::taitwater_multiphase;
use glam::DVec3;
use rayon::prelude::*;

/// Owned particles per work item; the per-chunk sums are added in chunk order, so that the
/// virial does not depend on the thread count.
const CHUNK: usize = 512;

/// The virial of the pairs of the last pass A (call after [`super::forces`]).
pub fn virial(
    table: &[FusedPair],
    nt1: usize,
    p: &Particles,
    nl: &NeighborList,
    s: &FusedScratch,
) -> DVec3 {
    let n = p.n_local();
    let (x, rho, kind) = (&p.x, &p.rho, &p.kind);
    let (vol, press) = (&s.vol, &s.p);
    let per_chunk: Vec<DVec3> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let mut w = DVec3::ZERO;
            for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
                let ti = kind[i] as usize;
                let row = &table[ti * nt1..(ti + 1) * nt1];
                let r0 = nl.offsets[i] as usize;
                let cnt = s.count[i] as usize;
                let f0 = s.hoff[i] as usize;
                let (jrow, frow) = (&nl.neighbors[r0..r0 + cnt], &s.f[f0..f0 + cnt]);
                for (&j, &fk) in jrow.iter().zip(frow) {
                    let j = j as usize;
                    let pe = &row[kind[j] as usize];
                    if pe.eta.is_none() {
                        continue;
                    }
                    let p_tilde = match pe.mirror {
                        0 => {
                            taitwater_multiphase::pair_pressure(rho[i], rho[j], press[i], press[j])
                        }
                        1 => press[i],
                        _ => press[j],
                    };
                    let vol2 = vol[i] * vol[i] + vol[j] * vol[j];
                    let d = x[i] - x[j];
                    // a pair with a ghost is also in the row of the ghost's owner
                    let weight = if j < n { 1.0 } else { 0.5 };
                    w += (weight * taitwater_multiphase::central(vol2, p_tilde, fk)) * (d * d);
                }
            }
            w
        })
        .collect();
    per_chunk.iter().fold(DVec3::ZERO, |a, &w| a + w)
}
