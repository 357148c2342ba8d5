//! The pair virial of the fused path, `W = Σ_pairs r_ij ⊗ f_ij` (diagonal) of the whole pair
//! force, as LAMMPS sums it (Σ f·r over owned and ghost particles after the pair styles),
//! on the steps whose output needs it: each pair of the compact rows that pass A left, its
//! force evaluated again by the styles' functions (`sph/taitwater/multiphase`, the surface
//! stress) with the F that pass A stored. Read-only, so the run's state does not depend on
//! whether it ran.

use super::{FusedPair, FusedScratch};
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use crate::physics::surfacetension::{self, Sym3};
use crate::physics::taitwater_multiphase;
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
                let (st_i, on_i) = stress_of(i);
                for (&j, &fk) in jrow.iter().zip(frow) {
                    let j = j as usize;
                    let pe = &row[kind[j] as usize];
                    let d = x[i] - x[j];
                    let (vol_i2, vol_j2) = (vol[i] * vol[i], vol[j] * vol[j]);
                    let mut f = DVec3::ZERO;
                    if let Some(eta) = pe.eta {
                        let p_tilde = match pe.mirror {
                            0 => taitwater_multiphase::pair_pressure(
                                rho[i], rho[j], press[i], press[j],
                            ),
                            1 => press[i],
                            _ => press[j],
                        };
                        f = taitwater_multiphase::pair_force(
                            vol_i2 + vol_j2,
                            p_tilde,
                            eta,
                            fk,
                            d,
                            vest[i] - vest[j],
                        );
                    }
                    let (st_j, on_j) = stress_of(j);
                    if pe.surface && (on_i || on_j) {
                        f += surfacetension::pair_force(
                            vol_i2, st_i, on_i, vol_j2, st_j, on_j, fk, d,
                        );
                    }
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
