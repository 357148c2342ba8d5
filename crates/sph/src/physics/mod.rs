//! The SPH models, one file each: what a pair of particles contributes, as plain functions
//! (they take the per-pair scalars one by one, hence many arguments).
//! The passes that loop over neighbours live in [`crate::forcefield`].

#![allow(clippy::too_many_arguments)]

pub mod colour;
pub mod density;
pub mod eos;
pub mod heat;
pub mod multiphase;
pub mod surface;
pub mod tait;
pub mod wetting;

/// The pair styles of the reference (reference-physics.md §3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StyleKind {
    /// `sph/rhosum N`: density by kernel summation with neighbours' masses (quadric kernel).
    RhoSum,
    /// `sph/rhosum/multiphase N`: ρ_i = m_i Σ_j W_ij (quintic; Hu & Adams 2006).
    RhoSumMultiphase,
    /// `sph/colorgradient N`: α-weighted colour gradient (quintic).
    ColorGradient,
    /// `sph/surfacetension`: divergence of the surface stress (quintic; Hu & Adams 2006), with
    /// the corrected per-interface tangential stress of [`wetting`] (Young-consistent walls).
    SurfaceTension,
    /// `sph/surfacetension/reference` (script: `sph/surfacetension reference`): the
    /// reference's stress `|c|(I/d − nn)` of the summed colour gradient, exactly.
    SurfaceTensionReference,
    /// `sph/contactangle`: wall tensions from a prescribed contact angle (see [`wetting`]).
    ContactAngle,
    /// `sph/taitwater`: Tait EOS + Monaghan artificial viscosity (Lucy).
    TaitWater,
    /// `sph/taitwater/morris`: Tait EOS + Morris (1997) laminar viscosity (Lucy).
    TaitWaterMorris,
    /// `sph/taitwater/multiphase`: Tait EOS, Adami inter-particle pressure, Hu–Adams viscosity (quintic).
    TaitWaterMultiphase,
    /// `sph/idealgas`: ideal gas (γ = 1.4) + Monaghan artificial viscosity (Lucy).
    IdealGas,
    /// `sph/lj`: Lennard-Jones fluid EOS of Ree (1980) + Monaghan viscosity (Lucy).
    Lj,
    /// `sph/heatconduction`: Brookshaw/Cleary–Monaghan diffusion of e (Lucy).
    HeatConduction,
    /// `sph/heatconduction/multiphase`: conduction with T = e/cv (quintic).
    HeatConductionMultiphase,
    /// `sph/heatconduction/phasechange`: as multiphase, with an interface temperature clamp.
    HeatConductionPhaseChange,
}

impl StyleKind {
    /// Every style, for name look-up.
    pub const ALL: [StyleKind; 14] = [
        StyleKind::RhoSum,
        StyleKind::RhoSumMultiphase,
        StyleKind::ColorGradient,
        StyleKind::SurfaceTension,
        StyleKind::SurfaceTensionReference,
        StyleKind::ContactAngle,
        StyleKind::TaitWater,
        StyleKind::TaitWaterMorris,
        StyleKind::TaitWaterMultiphase,
        StyleKind::IdealGas,
        StyleKind::Lj,
        StyleKind::HeatConduction,
        StyleKind::HeatConductionMultiphase,
        StyleKind::HeatConductionPhaseChange,
    ];

    /// The LAMMPS style name.
    pub fn name(self) -> &'static str {
        match self {
            StyleKind::RhoSum => "sph/rhosum",
            StyleKind::RhoSumMultiphase => "sph/rhosum/multiphase",
            StyleKind::ColorGradient => "sph/colorgradient",
            StyleKind::SurfaceTension => "sph/surfacetension",
            StyleKind::SurfaceTensionReference => "sph/surfacetension/reference",
            StyleKind::ContactAngle => "sph/contactangle",
            StyleKind::TaitWater => "sph/taitwater",
            StyleKind::TaitWaterMorris => "sph/taitwater/morris",
            StyleKind::TaitWaterMultiphase => "sph/taitwater/multiphase",
            StyleKind::IdealGas => "sph/idealgas",
            StyleKind::Lj => "sph/lj",
            StyleKind::HeatConduction => "sph/heatconduction",
            StyleKind::HeatConductionMultiphase => "sph/heatconduction/multiphase",
            StyleKind::HeatConductionPhaseChange => "sph/heatconduction/phasechange",
        }
    }

    /// Style from its LAMMPS name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Whether `pair_style NAME N` takes the "every N steps" argument.
    pub fn takes_every(self) -> bool {
        matches!(
            self,
            StyleKind::RhoSum | StyleKind::RhoSumMultiphase | StyleKind::ColorGradient
        )
    }

    /// The number words of its `pair_coeff` line after the two types, and their names.
    pub fn coeff_names(self) -> &'static [&'static str] {
        match self {
            StyleKind::RhoSum
            | StyleKind::RhoSumMultiphase
            | StyleKind::SurfaceTension
            | StyleKind::SurfaceTensionReference => &["h"],
            StyleKind::ContactAngle => &["theta", "against"],
            StyleKind::ColorGradient => &["h", "alpha"],
            StyleKind::TaitWater => &["rho0", "c0", "alpha", "h"],
            StyleKind::TaitWaterMorris => &["rho0", "c0", "mu", "h"],
            StyleKind::TaitWaterMultiphase => &["rho0", "c0", "eta", "gamma", "h", "pb"],
            StyleKind::IdealGas | StyleKind::Lj => &["alpha", "h"],
            StyleKind::HeatConduction => &["D", "h"],
            StyleKind::HeatConductionMultiphase | StyleKind::HeatConductionPhaseChange => {
                &["k", "h"]
            }
        }
    }
}

/// The phase-change clamp of `sph/heatconduction/phasechange`: type `kind` is computed as if
/// it were at least `tc` when heat flows into it across this pair.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clamp {
    /// The clamped type.
    pub kind: u32,
    /// Saturation temperature.
    pub tc: f64,
}
