//! The pair virial of the fused path, `W = Σ_pairs r_ij ⊗ f_ij` (diagonal) of the whole pair
//! force, as LAMMPS sums it (Σ f·r over owned and ghost particles after the pair styles),
//! on the steps whose output needs it: each pair of the compact rows that pass A left, its
//! force evaluated again by [`super::pair_force`], as pass C evaluates it, with the F that
//! pass A stored. Read-only, so the run's state does not depend on
//! whether it ran.

use super::{pair_force, FusedPair, FusedScratch, Side};
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use crate::physics::surfacetension::Sym3;
use glam::DVec3;
use rayon::prelude::*;

/// Owned particles per work item; the per-chunk sums are added in chunk order, so that the
/// virial does not depend on the thread count.
const CHUNK: usize = 512;

/// The virial of the pairs of the last pass A (call after [`super::forces`], with the
/// stresses it read marked).
pub fn virial(
    table: &[FusedPair],
    nt1: usize,
    p: &Particles,
    nl: &NeighborList,
    s: &FusedScratch,
) -> DVec3 {
    let n = p.n_local();
    let (x, vest, rho, kind) = (&p.x, &p.vest, &p.rho, &p.kind);
    let (vol, press) = (&s.vol, &s.p);
    let zero = Sym3::default();
    let stress_of = |i: usize| match (s.stressed.get(i), s.stress.get(i)) {
        (Some(true), Some(t)) => (t, true),
        _ => (&zero, false),
    };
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
                let side = |k: usize| {
                    let (stress, stressed) = stress_of(k);
                    Side {
                        rho: rho[k],
                        press: press[k],
                        vol2: vol[k] * vol[k],
                        vest: vest[k],
                        stress,
                        stressed,
                    }
                };
                let side_i = side(i);
                for (&j, &fk) in jrow.iter().zip(frow) {
                    let j = j as usize;
                    let pe = &row[kind[j] as usize];
                    let d = x[i] - x[j];
                    let f = pair_force(pe, &side_i, &side(j), fk, d);
                    // a pair with a ghost is also in the row of the ghost's owner
                    let weight = if j < n { 1.0 } else { 0.5 };
                    w += weight * d * f;
                }
            }
            w
        })
        .collect();
    per_chunk.iter().fold(DVec3::ZERO, |a, &w| a + w)
}
