//! How far each fluid is from incompressible: the weakly compressible check.
//!
//! Weakly compressible SPH replaces incompressibility by a stiff equation of state and is
//! only right while density variations stay near 1 % (Monaghan 1994; Morris, Fox & Zhu 1997:
//! c² ≥ p/(ρδ) for every pressure scale p of the flow, δ ≈ 0.01). A capillary pressure α/R,
//! a hydrostatic head or an impact can break that at a sound speed that looked stiff enough;
//! the droplet is then compressed and its contact angle biased (docs/wetting.md §5.1).

use crate::Simulation;

/// The density state of the owned particles of one fluid type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhaseCompression {
    /// The particle type.
    pub kind: u32,
    /// Owned particles of that type.
    pub count: usize,
    /// Mean of ρ/ρ₀ − 1 over them.
    pub mean: f64,
    /// Largest |ρ/ρ₀ − 1| among them.
    pub max_abs: f64,
    /// The type's reference density ρ₀.
    pub rho0: f64,
    /// The type's sound speed c₀.
    pub c0: f64,
}

impl PhaseCompression {
    /// The sound speed that would bring the mean compression to `delta` under the same
    /// pressures: for small δ the Tait law gives p ≈ ρ₀c²δ, so δ ∝ 1/c².
    pub fn sound_speed_for(&self, delta: f64) -> f64 {
        self.c0 * (self.mean.abs() / delta).sqrt()
    }
}

/// Per fluid type with a Tait equation of state (rigid walls left out), the mean and largest
/// relative density deviation from ρ₀, in type order. Empty without a force field.
pub fn phase_compression(sim: &Simulation) -> Vec<PhaseCompression> {
    let Some(ff) = sim.forcefield.as_ref() else {
        return Vec::new();
    };
    let p = &sim.particles;
    let rigid = ff.rigid_types();
    let mut out = Vec::new();
    for kind in 1..=ff.ntypes() as u32 {
        if rigid.get(kind as usize).copied().unwrap_or(false) {
            continue;
        }
        let Some(eos) = ff.tait_type(kind) else {
            continue;
        };
        let (mut sum, mut max_abs, mut count) = (0.0, 0.0f64, 0usize);
        for i in (0..p.n_local()).filter(|&i| p.kind[i] == kind) {
            let d = p.rho[i] / eos.rho0 - 1.0;
            sum += d;
            max_abs = max_abs.max(d.abs());
            count += 1;
        }
        if count > 0 {
            out.push(PhaseCompression {
                kind,
                count,
                mean: sum / count as f64,
                max_abs,
                rho0: eos.rho0,
                c0: eos.c0,
            });
        }
    }
    out
}
