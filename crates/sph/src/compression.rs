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

/// The types that are not rigid walls and have a Tait equation of state, with it, in type
/// order. None without a force field.
fn fluid_types(sim: &Simulation) -> Vec<(u32, crate::TaitType)> {
    let Some(ff) = sim.forcefield.as_ref() else {
        return Vec::new();
    };
    let rigid = ff.rigid_types();
    (1..=ff.ntypes() as u32)
        .filter(|&k| !rigid.get(k as usize).copied().unwrap_or(false))
        .filter_map(|k| ff.tait_type(k).map(|eos| (k, eos)))
        .collect()
}

/// Per fluid type with a Tait equation of state (rigid walls left out), the mean and largest
/// relative density deviation from ρ₀, in type order. Empty without a force field.
pub fn phase_compression(sim: &Simulation) -> Vec<PhaseCompression> {
    let p = &sim.particles;
    let mut out = Vec::new();
    for (kind, eos) in fluid_types(sim) {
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

/// The largest surface stress on a fluid type's particles against the type's background
/// pressure ([`interface_tension`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InterfaceTension {
    /// The particle type.
    pub kind: u32,
    /// The largest |c| (colour gradient times its tension, the scale of the surface stress Π)
    /// among its owned particles.
    pub stress: f64,
    /// Its pressure at ρ₀, B(1 − p_b) with B = ρ₀c₀²/γ.
    pub background: f64,
    /// The type's sound speed c₀.
    pub c0: f64,
}

impl InterfaceTension {
    /// Stress over background pressure.
    pub fn ratio(&self) -> f64 {
        self.stress / self.background
    }

    /// The sound speed that brings the ratio to `target` (the background pressure ∝ c²).
    pub fn sound_speed_for(&self, target: f64) -> f64 {
        self.c0 * (self.ratio() / target).sqrt()
    }
}

/// Per fluid type whose equation of state has a positive pressure at ρ₀ (a background
/// pressure, as the lecture's `sph/taitwater/multiphase` with p_b = 0), the largest surface
/// stress scale |c| of its particles (from the last colour pass) against that pressure.
///
/// Why: a stress-based surface tension pulls each interface particle along the interface
/// with a stress of order |c| ≈ 0.5 α/dx (h = 3dx). Where that exceeds the background
/// pressure the interface layer is under net tension and its particles clump (the tensile
/// instability): the lecture's case at nx = 241 with c = 10 (largest |c| 128, ratio 1.28;
/// u_max 0.8, gas density at the contact line 0.90), where nx = 121 (ratio 0.64) is fine
/// (docs/wetting.md §5). Types without a background pressure (p_b = 1, `sph/taitwater`) are
/// left out: the check does not apply to them.
pub fn interface_tension(sim: &Simulation) -> Vec<InterfaceTension> {
    if !sim.forcefield.as_ref().is_some_and(|ff| ff.has_colour()) {
        return Vec::new();
    }
    let p = &sim.particles;
    let mut out = Vec::new();
    for (kind, eos) in fluid_types(sim) {
        let background = eos.rho0 * eos.c0 * eos.c0 / eos.gamma * (1.0 - eos.pb);
        if background.is_nan() || background <= 0.0 {
            continue;
        }
        let stress = (0..p.n_local())
            .filter(|&i| p.kind[i] == kind)
            .map(|i| p.colour[i].length())
            .fold(0.0, f64::max);
        if stress > 0.0 {
            out.push(InterfaceTension {
                kind,
                stress,
                background,
                c0: eos.c0,
            });
        }
    }
    out
}
