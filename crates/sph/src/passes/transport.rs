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
    /// The force terms' kernels in this dimension (set by [`update`]).
    kernels: Vec<KernelFn>,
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

/// Calls `body(j, r_ij, g)` for every neighbour j of owned particle i within the pair's
/// cutoff, with `g = (V_i² + V_j²) F(r_ij)` (`∇_i W_ij = F r_ij`), the factor both sums share.
#[inline(always)]
fn each_pair(
    ff: &ForceField,
    kernels: &[KernelFn],
    p: &Particles,
    nl: &NeighborList,
    i: usize,
    mut body: impl FnMut(usize, DVec3, f64),
) {
    let (x, mass, rho, kind) = (&p.x, &p.mass, &p.rho, &p.kind);
    let ti = kind[i] as usize;
    let vol_i = mass[i] / rho[i];
    for &j in nl.of(i) {
        let j = j as usize;
        let Some((kern, h)) = pair_kernel(ff, kernels, ti, kind[j] as usize) else {
            continue;
        };
        let d = x[i] - x[j];
        let r2 = d.length_squared();
        if r2 >= h * h {
            continue;
        }
        let vol_j = mass[j] / rho[j];
        body(j, d, (vol_i * vol_i + vol_j * vol_j) * kern.f(r2.sqrt(), h));
    }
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
    // the force terms' kernels, kept for the stress sum of the same step (no allocation
    // once the scratch has grown)
    s.kernels.clear();
    s.kernels
        .extend(ff.force_styles.iter().map(|f| f.kernel.in_dim(ff.dim)));
    s.unit.resize(n, DVec3::ZERO);
    let kernels = &s.kernels;
    s.unit
        .par_chunks_mut(CHUNK)
        .enumerate()
        .for_each(|(c, out)| {
            for (k, o) in out.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let mut acc = DVec3::ZERO;
                each_pair(ff, kernels, p, nl, i, |_, d, g| acc += g * d);
                *o = acc / p.mass[i];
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
    let kernels = &s.kernels;
    let dtf = 0.5 * dt;
    // A_i·e = a_i (s_i·e): a = ρ v, s = ṽ − v (zero where the stress is off)
    let part = |p: &Particles, i: usize| -> (DVec3, DVec3) {
        if s.stress[i] {
            (p.rho[i] * p.vest[i], dtf * s.accel[i])
        } else {
            (DVec3::ZERO, DVec3::ZERO)
        }
    };
    let mut f = std::mem::take(&mut p.f);
    let q: &Particles = p;
    f[..n]
        .par_chunks_mut(CHUNK)
        .enumerate()
        .for_each(|(c, out)| {
            for (k, fi) in out.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let (a_i, s_i) = part(q, i);
                let mut acc = DVec3::ZERO;
                each_pair(ff, kernels, q, nl, i, |j, d, g| {
                    let (a_j, s_j) = part(q, j);
                    acc += (0.5 * g) * (a_i * s_i.dot(d) + a_j * s_j.dot(d));
                });
                *fi += acc;
            }
        });
    p.f = f;
}
