//! The sums of the transport-velocity formulation ([`crate::fixes::transport`], where its
//! equations are): the background acceleration `ã` and the extra stress of
//! `A = ρ v ⊗ (ṽ − v)`, run after the general force pass.

use crate::fixes::{Fix, NamedFix};
use crate::interactions::ForceField;
use crate::kernel::KernelFn;
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use glam::DVec3;
use rayon::prelude::*;

/// Particles per rayon work item.
const CHUNK: usize = 256;

/// Per-particle state of the formulation (kept by the simulation between steps).
#[derive(Clone, Debug, Default)]
pub(crate) struct TransportScratch {
    /// `ã` of every owned and ghost particle (0 outside the fixes' groups).
    pub(crate) accel: Vec<DVec3>,
    /// Whether the extra stress is on, per owned and ghost particle.
    stress: Vec<bool>,
    /// `Σ_j (V_i² + V_j²) ∇W_ij / m_i` of the owned particles.
    unit: Vec<DVec3>,
}

/// The kernel and cutoff of the first force term of the pair (types `ti`, `tj`).
#[inline]
fn pair_kernel<'a>(
    ff: &ForceField,
    kernels: &'a [KernelFn],
    ti: usize,
    tj: usize,
) -> Option<(&'a KernelFn, f64)> {
    let t = ff.pair_forces[ti * (ff.ntypes + 1) + tj].first()?;
    Some((&kernels[t.term], t.h))
}

/// `ã` and the stress flags of every owned particle of the fixes' groups, then of the
/// ghosts (copied from their sources), from the current positions and densities.
pub(crate) fn update(
    ff: &ForceField,
    fixes: &[NamedFix],
    p: &Particles,
    nl: &NeighborList,
    sources: &[u32],
    s: &mut TransportScratch,
) {
    let n = p.n_local();
    let kernels: Vec<KernelFn> = ff
        .force_styles
        .iter()
        .map(|f| f.kernel.in_dim(ff.dim))
        .collect();
    let (x, mass, rho, kind) = (&p.x, &p.mass, &p.rho, &p.kind);
    s.unit.resize(n, DVec3::ZERO);
    s.unit
        .par_chunks_mut(CHUNK)
        .enumerate()
        .for_each(|(c, out)| {
            for (k, o) in out.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let ti = kind[i] as usize;
                let vol_i = mass[i] / rho[i];
                let mut acc = DVec3::ZERO;
                for &j in nl.of(i) {
                    let j = j as usize;
                    let Some((kern, h)) = pair_kernel(ff, &kernels, ti, kind[j] as usize) else {
                        continue;
                    };
                    let d = x[i] - x[j];
                    let r2 = d.length_squared();
                    if r2 >= h * h {
                        continue;
                    }
                    let vol_j = mass[j] / rho[j];
                    acc += ((vol_i * vol_i + vol_j * vol_j) * kern.f(r2.sqrt(), h)) * d;
                }
                *o = acc / mass[i];
            }
        });
    let total = p.n_total();
    s.accel.clear();
    s.accel.resize(total, DVec3::ZERO);
    s.stress.clear();
    s.stress.resize(total, false);
    for nf in fixes {
        let Fix::MesoTransport(t) = nf.fix else {
            continue;
        };
        for i in 0..n {
            if p.mask[i] & nf.group != 0 {
                s.accel[i] = -t.p_bg * s.unit[i];
                s.stress[i] = t.stress;
            }
        }
    }
    for (k, &src) in sources.iter().enumerate() {
        s.accel[n + k] = s.accel[src as usize];
        s.stress[n + k] = s.stress[src as usize];
    }
}

/// Adds the extra-stress term `Σ_j (V_i² + V_j²) ½(A_i + A_j)·∇W_ij` to the force of every
/// owned particle, with `A·e = ρ v (ṽ − v)·e` and `ṽ − v = ½Δt ã`. Does nothing when no
/// particle has the stress on.
pub(crate) fn add_stress(
    ff: &ForceField,
    p: &mut Particles,
    nl: &NeighborList,
    s: &TransportScratch,
    dt: f64,
) {
    if !s.stress.iter().any(|&b| b) {
        return;
    }
    let n = p.n_local();
    let kernels: Vec<KernelFn> = ff
        .force_styles
        .iter()
        .map(|f| f.kernel.in_dim(ff.dim))
        .collect();
    let dtf = 0.5 * dt;
    let (x, mass, rho, kind, vest) = (&p.x, &p.mass, &p.rho, &p.kind, &p.vest);
    // A_i·e = a_i (s_i·e): a = ρ v, s = ṽ − v (zero where the stress is off)
    let part = |i: usize| -> (DVec3, DVec3) {
        if s.stress[i] {
            (rho[i] * vest[i], dtf * s.accel[i])
        } else {
            (DVec3::ZERO, DVec3::ZERO)
        }
    };
    p.f[..n]
        .par_chunks_mut(CHUNK)
        .enumerate()
        .for_each(|(c, out)| {
            for (k, fi) in out.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let ti = kind[i] as usize;
                let vol_i = mass[i] / rho[i];
                let (a_i, s_i) = part(i);
                let mut acc = DVec3::ZERO;
                for &j in nl.of(i) {
                    let j = j as usize;
                    let Some((kern, h)) = pair_kernel(ff, &kernels, ti, kind[j] as usize) else {
                        continue;
                    };
                    let d = x[i] - x[j];
                    let r2 = d.length_squared();
                    if r2 >= h * h {
                        continue;
                    }
                    let (a_j, s_j) = part(j);
                    let vol_j = mass[j] / rho[j];
                    let g = (vol_i * vol_i + vol_j * vol_j) * kern.f(r2.sqrt(), h);
                    acc += (0.5 * g) * (a_i * s_i.dot(d) + a_j * s_j.dot(d));
                }
                *fi += acc;
            }
        });
}
