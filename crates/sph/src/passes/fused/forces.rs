//! Passes B (colour gradient) and C (forces) of the fused path, over the compact rows of
//! pass A. Every pair term is its style's function in [`crate::physics`].

use super::schedule::{run_bands, Shared};
use super::{pair_force, FusedPair, FusedScratch, Side};
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use crate::physics::surfacetension::Sym3;
use crate::physics::{colorgradient, heatconduction_multiphase};
use glam::DVec3;

/// Pass B: colour gradient `c_i = Σ_j −α σ_i/σ_j² F r_ij` (σ = 1/V) from the compact rows,
/// each pair evaluated once (in its forward row) for both particles.
pub fn colour(
    table: &[FusedPair],
    nt1: usize,
    p: &mut Particles,
    nl: &mut NeighborList,
    s: &mut FusedScratch,
) {
    let n = p.n_local();
    let (x, kind) = (&p.x, &p.kind);
    let FusedScratch {
        count,
        hoff,
        bands,
        f,
        vol,
        ..
    } = s;
    let offsets = &nl.offsets;
    let nb = bands.len() - 1;
    let (rows_s, f_s) = (Shared::new(&mut nl.neighbors), Shared::new(&mut f[..]));
    let col_s = Shared::new(&mut p.colour[..n]);
    run_bands(nb, &|b| {
        let parity = b % 2;
        let (lo, mid, hi) = (bands[b], bands[b + 1], bands[(b + 2).min(nb)]);
        // SAFETY: band b alone holds its rows and F slots, and while it runs no other
        // band holds its window [lo, hi) (`run_bands`)
        let (rows, frows, col) = unsafe {
            (
                rows_s.slice(offsets[lo] as usize, offsets[mid] as usize),
                f_s.slice(hoff[lo] as usize, hoff[mid] as usize),
                col_s.slice(lo, hi),
            )
        };
        if parity == 0 {
            col.fill(DVec3::ZERO);
        }
        let (row_base, f_base) = (offsets[lo] as usize, hoff[lo] as usize);
        for i in lo..mid {
            let ti = kind[i] as usize;
            let row = &table[ti * nt1..(ti + 1) * nt1];
            let r0 = offsets[i] as usize - row_base;
            let f0 = hoff[i] as usize - f_base;
            let vi = vol[i];
            let inv_vol_i = 1.0 / vi;
            let xi = x[i];
            let mut acc = DVec3::ZERO;
            for k in 0..count[i] as usize {
                let j = rows[r0 + k] as usize;
                let alpha = row[kind[j] as usize].alpha;
                if alpha == 0.0 {
                    continue;
                }
                // σ_i/σ_j² = V_j²/V_i, and for j: σ_j/σ_i² = V_i²/V_j with r_ji = −r_ij
                let (vj, fk, d) = (vol[j], frows[f0 + k], xi - x[j]);
                acc += colorgradient::pair_factor(alpha, vj, inv_vol_i, fk) * d;
                if j < n {
                    col[j - lo] -= colorgradient::pair_factor(alpha, vi, 1.0 / vj, fk) * d;
                }
            }
            col[i - lo] += acc;
        }
    });
}

/// What pass C reads of every particle (owned and ghost), each slice cut to the same
/// length, so that one bounds check on a neighbour index covers every load.
struct ForceInputs<'a> {
    x: &'a [DVec3],
    vest: &'a [DVec3],
    rho: &'a [f64],
    mass: &'a [f64],
    e: &'a [f64],
    cv: &'a [f64],
    kind: &'a [u32],
    vol: &'a [f64],
    press: &'a [f64],
    stress: &'a [Sym3],
    stressed: &'a [bool],
}

/// Pass C: forces (and de for conduction) of owned particles from the compact rows, each
/// pair evaluated once (in its forward row) and added to i and, with the opposite sign
/// (the pair forces are antisymmetric), to j. Needs [`mark_stressed`] after the last change
/// of the stresses.
pub fn forces(
    table: &[FusedPair],
    nt1: usize,
    p: &mut Particles,
    nl: &mut NeighborList,
    s: &mut FusedScratch,
) {
    let n = p.n_local();
    let m = p.x.len();
    let has_heat = table.iter().any(|t| t.heat.is_some());
    let FusedScratch {
        count,
        hoff,
        bands,
        f,
        vol,
        p: press,
        stress,
        stressed,
        ..
    } = s;
    // without surface terms no stress was computed: zero stresses, none marked
    if stress.len() < m {
        stress.resize(m, Sym3::default());
    }
    if stressed.len() < m {
        stressed.resize(m, false);
    }
    let inp = ForceInputs {
        x: &p.x[..m],
        vest: &p.vest[..m],
        rho: &p.rho[..m],
        mass: &p.mass[..m],
        e: &p.e[..m],
        cv: &p.cv[..m],
        kind: &p.kind[..m],
        vol: &vol[..m],
        press: &press[..m],
        stress: &stress[..m],
        stressed: &stressed[..m],
    };
    let inp = &inp;
    let (count, hoff, bands) = (&*count, &*hoff, &*bands);
    let offsets = &nl.offsets;
    let nb = bands.len() - 1;
    let (rows_s, f_s) = (Shared::new(&mut nl.neighbors), Shared::new(&mut f[..]));
    let (fw_s, de_s, drho_s) = (
        Shared::new(&mut p.f[..n]),
        Shared::new(&mut p.de[..n]),
        Shared::new(&mut p.drho[..n]),
    );
    run_bands(nb, &|b| {
        let parity = b % 2;
        let (lo, mid, hi) = (bands[b], bands[b + 1], bands[(b + 2).min(nb)]);
        // SAFETY: band b alone holds its rows and F slots, and while it runs no other
        // band holds its window [lo, hi) (`run_bands`)
        let (rows, frows, fw, dew, drho) = unsafe {
            (
                rows_s.slice(offsets[lo] as usize, offsets[mid] as usize),
                f_s.slice(hoff[lo] as usize, hoff[mid] as usize),
                fw_s.slice(lo, hi),
                de_s.slice(lo, hi),
                drho_s.slice(lo, hi),
            )
        };
        if parity == 0 {
            // the even bands' windows cover every particle: the sums start here
            fw.fill(DVec3::ZERO);
            dew.fill(0.0);
            drho.fill(0.0);
        }
        let band = BandRows {
            lo,
            mid,
            n,
            offsets,
            hoff,
            count,
            rows,
            frows,
        };
        // the loop without the conduction branches when no pair conducts (no other
        // difference: the same operations in the same order)
        if has_heat {
            force_band::<true>(table, nt1, inp, &band, fw, dew);
        } else {
            force_band_fast(table, nt1, inp, &band, fw, dew);
        }
    });
}

/// The rows of one band of pass C: owned particles `lo..mid`, their compact rows and F.
struct BandRows<'a> {
    lo: usize,
    mid: usize,
    n: usize,
    offsets: &'a [u32],
    hoff: &'a [u32],
    count: &'a [u32],
    rows: &'a [u32],
    frows: &'a [f64],
}

/// [`force_band`] without conduction, compiled for AVX2 where the CPU has it: the same
/// operations (none fused), in the three-operand instruction forms that need fewer register
/// copies.
#[inline(always)]
fn force_band_fast(
    table: &[FusedPair],
    nt1: usize,
    c: &ForceInputs,
    band: &BandRows,
    fw: &mut [DVec3],
    dew: &mut [f64],
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return unsafe { force_band_avx2(table, nt1, c, band, fw, dew) };
    }
    force_band::<false>(table, nt1, c, band, fw, dew)
}

/// [`force_band`] without conduction, compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn force_band_avx2(
    table: &[FusedPair],
    nt1: usize,
    c: &ForceInputs,
    band: &BandRows,
    fw: &mut [DVec3],
    dew: &mut [f64],
) {
    force_band::<false>(table, nt1, c, band, fw, dew)
}

/// Pass C over one band, writing the window `fw`, `dew` that starts at particle `lo`.
#[inline(always)]
fn force_band<const HEAT: bool>(
    table: &[FusedPair],
    nt1: usize,
    c: &ForceInputs,
    band: &BandRows,
    fw: &mut [DVec3],
    dew: &mut [f64],
) {
    let BandRows {
        lo,
        mid,
        n,
        offsets,
        hoff,
        count,
        rows,
        frows,
    } = *band;
    // every slice re-cut to one local length, so that the compiler sees that one test of a
    // neighbour index covers all its loads
    let m = c.x.len();
    let c = &ForceInputs {
        x: &c.x[..m],
        vest: &c.vest[..m],
        rho: &c.rho[..m],
        mass: &c.mass[..m],
        e: &c.e[..m],
        cv: &c.cv[..m],
        kind: &c.kind[..m],
        vol: &c.vol[..m],
        press: &c.press[..m],
        stress: &c.stress[..m],
        stressed: &c.stressed[..m],
    };
    let (row_base, f_base) = (offsets[lo] as usize, hoff[lo] as usize);
    for i in lo..mid {
        let ti = c.kind[i];
        let row = &table[ti as usize * nt1..(ti as usize + 1) * nt1];
        let r0 = offsets[i] as usize - row_base;
        let f0 = hoff[i] as usize - f_base;
        let cnt = count[i] as usize;
        let (jrow, frow) = (&rows[r0..r0 + cnt], &frows[f0..f0 + cnt]);
        let (xi, vi, rho_i, p_i) = (c.x[i], c.vest[i], c.rho[i], c.press[i]);
        let vol_i2 = c.vol[i] * c.vol[i];
        let st_i = c.stressed[i];
        let pi_i = if st_i { c.stress[i] } else { Sym3::default() };
        let t_i = if HEAT { c.e[i] / c.cv[i] } else { 0.0 };
        let side_i = Side {
            rho: rho_i,
            press: p_i,
            vol2: vol_i2,
            vest: vi,
            stress: &pi_i,
            stressed: st_i,
        };
        let mut fi = DVec3::ZERO;
        let mut dei = 0.0;
        for (&j, &fk) in jrow.iter().zip(frow) {
            let j = j as usize;
            let tj = c.kind[j];
            let pe = &row[tj as usize];
            let d = xi - c.x[j];
            let vol_j2 = c.vol[j] * c.vol[j];
            let owned = j < n;
            let side_j = Side {
                rho: c.rho[j],
                press: c.press[j],
                vol2: vol_j2,
                vest: c.vest[j],
                stress: &c.stress[j],
                stressed: c.stressed[j],
            };
            let f = pair_force(pe, &side_i, &side_j, fk, d);
            fi += f;
            if owned {
                fw[j - lo] -= f;
            }
            if HEAT {
                if let Some((kc, clamp)) = pe.heat {
                    // not antisymmetric (clamp, m_j): both sides evaluated
                    let t_j = c.e[j] / c.cv[j];
                    dei += heatconduction_multiphase::pair_de(
                        c.mass[j], rho_i, c.rho[j], kc, t_i, t_j, ti, tj, clamp, fk,
                    );
                    if owned {
                        dew[j - lo] += heatconduction_multiphase::pair_de(
                            c.mass[i], c.rho[j], rho_i, kc, t_j, t_i, tj, ti, clamp, fk,
                        );
                    }
                }
            }
        }
        fw[i - lo] += fi;
        dew[i - lo] += dei;
    }
}
