//! The geometry of the vapour front for `fix phase_change`'s `model enthalpy` options
//! (`capillary`, `front`; [`crate::fixes::phase_change`]): the kernel-weighted vapour fraction,
//! the front's normals and its curvature.

use super::Simulation;
use crate::fixes::phase_change::PhaseChange;
use crate::kernel::{Kernel, KernelFn};
use glam::DVec3;
use rayon::prelude::*;

impl Simulation {
    /// The unit normals of the vapour's boundary, pointing into the vapour, of the owned
    /// particles: ∇c/|∇c| of the vapour fraction c (1 for vapour, the held heat over the
    /// latent heat for liquid), by the kernel over the pair cutoff; `None` where |∇c| < 0.1
    /// per cutoff (too far from the interface for a direction).
    pub(super) fn interface_normals(&self, pc: &PhaseChange) -> Vec<Option<DVec3>> {
        let p = &self.particles;
        let h = self.cutoff();
        let kf: KernelFn = Kernel::Quintic.in_dim(self.domain.dim);
        // per particle (ghosts included), so that the held heat is looked up once
        let c: Vec<f64> = (0..p.x.len())
            .into_par_iter()
            .map(|j| {
                if p.kind[j] == pc.to_type {
                    1.0
                } else if p.kind[j] == pc.from_type {
                    let q = pc.state.held.get(&p.id[j]).copied().unwrap_or(0.0);
                    (q / (p.mass[j] * pc.hwv)).clamp(0.0, 1.0)
                } else {
                    f64::NAN
                }
            })
            .collect();
        (0..p.n_local())
            .into_par_iter()
            .map(|i| {
                let ci = c[i];
                if ci.is_nan() {
                    return None;
                }
                let mut g = DVec3::ZERO;
                for &j in self.nlist.of(i) {
                    let j = j as usize;
                    let cj = c[j];
                    // only a mixed neighbourhood has a gradient
                    if cj == ci || cj.is_nan() {
                        continue;
                    }
                    let d = p.x[i] - p.x[j];
                    let r = d.length();
                    if r < h {
                        g += p.mass[j] / p.rho[j] * (cj - ci) * kf.dw(r, h) / r * d;
                    }
                }
                (g.length() * h >= 0.1).then(|| g / g.length())
            })
            .collect()
    }

    /// The kernel-weighted vapour fraction round owned particle `i` (itself included) over
    /// the pair cutoff, counting the phase-change fix's two types only.
    pub(super) fn vapour_fraction(&self, pc: &PhaseChange, i: usize) -> f64 {
        let p = &self.particles;
        let h = self.cutoff();
        let kf: KernelFn = Kernel::Quintic.in_dim(self.domain.dim);
        let (mut num, mut den) = (0.0, p.mass[i] / p.rho[i] * kf.w0(h));
        for &j in self.nlist.of(i) {
            let j = j as usize;
            let k = p.kind[j];
            if k != pc.to_type && k != pc.from_type {
                continue;
            }
            let w = p.mass[j] / p.rho[j] * kf.w((p.x[i] - p.x[j]).length(), h);
            den += w;
            if k == pc.to_type {
                num += w;
            }
        }
        num / den
    }

    /// The curvature of the vapour's boundary at owned particle `i` (positive round a vapour
    /// bubble): −∇·n by the kernel over the neighbours with a normal, normalised by the same
    /// sum's divergence of the position (which is exact for any linear field); 0 without a
    /// normal at `i`.
    pub(super) fn curvature(&self, normals: &[Option<DVec3>], i: usize) -> f64 {
        let p = &self.particles;
        let h = self.cutoff();
        let kf: KernelFn = Kernel::Quintic.in_dim(self.domain.dim);
        let Some(ni) = normals[i] else {
            return 0.0;
        };
        let (mut num, mut den) = (0.0, 0.0);
        for &j in self.nlist.of(i) {
            let j = j as usize;
            let d = p.x[i] - p.x[j];
            let r = d.length();
            if r >= h || r == 0.0 {
                continue;
            }
            let Some(nj) = normals[self.owner(j)] else {
                continue;
            };
            let gw = p.mass[j] / p.rho[j] * kf.dw(r, h) / r * d;
            num += (nj - ni).dot(gw);
            den -= d.dot(gw);
        }
        if den > 0.0 {
            -(self.domain.dim as f64) * num / den
        } else {
            0.0
        }
    }
}
