//! The per-type-pair table built from `pair_style` + `pair_coeff`, and the fused neighbour
//! passes that evaluate it.
//!
//! `hybrid/overlay` lists several styles over the same pairs; their data dependencies allow
//! three passes per step, each a gather over full neighbour lists (every particle sums over
//! its neighbours and writes only itself, so the result does not depend on the thread count):
//!
//! 1. density (`sph/rhosum`, `sph/rhosum/multiphase`) → ghosts get the new ρ;
//! 2. colour gradient (`sph/colorgradient`) → ghosts get the new c;
//! 3. forces: every momentum, continuity and energy term of every style, fused in one loop.
//!
//! The reference runs its multiphase density and colour sums with ghost values one step old
//! (reference-physics.md §7); here ghosts are refreshed after each pass.

use crate::error::{Result, SphError};
use crate::fused::FusedPair;
use crate::kernel::{Kernel, KernelFn};
use crate::neighbors::NeighborList;
use crate::particles::Particles;
use crate::physics::density::DensitySum;
use crate::physics::surface::{self, Sym3};
use crate::physics::wetting::StressForm;
use crate::physics::{colour, eos, heat, multiphase, tait, Clamp, StyleKind};
use glam::DVec3;
use rayon::prelude::*;

/// Coefficients of one `pair_coeff I J <style> ...` line, typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Coeff {
    /// `sph/rhosum`: cutoff.
    RhoSum {
        /// Cutoff (kernel support).
        h: f64,
    },
    /// `sph/rhosum/multiphase`: cutoff.
    RhoSumMultiphase {
        /// Cutoff.
        h: f64,
    },
    /// `sph/colorgradient`: cutoff, then the interface tension α of the pair.
    ColorGradient {
        /// Cutoff.
        h: f64,
        /// Surface-tension coefficient of the I–J interface.
        alpha: f64,
    },
    /// `sph/surfacetension`: cutoff.
    SurfaceTension {
        /// Cutoff.
        h: f64,
    },
    /// `sph/contactangle` for (I, J) = (phase d, wall w): d meets w at `theta` degrees
    /// (through d) against phase `against` (g); sets the colour-gradient α of the pairs (d, w)
    /// and (g, w) from α_gd (physics::wetting).
    ContactAngle {
        /// Contact angle through phase I, degrees, in (0, 180).
        theta: f64,
        /// The other fluid phase g.
        against: u32,
    },
    /// `sph/taitwater`: ρ₀ c₀ α h.
    TaitWater {
        /// Reference density (of type I).
        rho0: f64,
        /// Sound speed (of type I).
        c0: f64,
        /// Artificial viscosity.
        alpha: f64,
        /// Cutoff.
        h: f64,
    },
    /// `sph/taitwater/morris`: ρ₀ c₀ μ h.
    TaitWaterMorris {
        /// Reference density (of type I).
        rho0: f64,
        /// Sound speed (of type I).
        c0: f64,
        /// Dynamic viscosity of the pair.
        mu: f64,
        /// Cutoff.
        h: f64,
    },
    /// `sph/taitwater/multiphase`: ρ₀ c₀ η γ h p_b.
    TaitWaterMultiphase {
        /// Reference density (of type I).
        rho0: f64,
        /// Sound speed (of type I).
        c0: f64,
        /// Dynamic viscosity of the pair.
        eta: f64,
        /// Tait exponent (of type I).
        gamma: f64,
        /// Cutoff.
        h: f64,
        /// Dimensionless background pressure (of type I).
        pb: f64,
    },
    /// `sph/idealgas`: α h.
    IdealGas {
        /// Artificial viscosity.
        alpha: f64,
        /// Cutoff.
        h: f64,
    },
    /// `sph/lj`: α h.
    Lj {
        /// Artificial viscosity.
        alpha: f64,
        /// Cutoff.
        h: f64,
    },
    /// `sph/heatconduction`: D h.
    HeatConduction {
        /// Heat diffusion coefficient (length²/time).
        d: f64,
        /// Cutoff.
        h: f64,
    },
    /// `sph/heatconduction/multiphase` (and `phasechange` without clamp): k h.
    HeatConductionMultiphase {
        /// Conductivity of the pair.
        k: f64,
        /// Cutoff.
        h: f64,
        /// Interface clamp (`sph/heatconduction/phasechange` only).
        clamp: Option<Clamp>,
    },
}

impl Coeff {
    /// The style this coefficient belongs to (phase-change conduction reports as multiphase
    /// when it has no clamp; the caller passes the style explicitly to `set_coeff`).
    fn h(&self) -> f64 {
        match *self {
            Coeff::RhoSum { h }
            | Coeff::RhoSumMultiphase { h }
            | Coeff::ColorGradient { h, .. }
            | Coeff::SurfaceTension { h }
            | Coeff::TaitWater { h, .. }
            | Coeff::TaitWaterMorris { h, .. }
            | Coeff::TaitWaterMultiphase { h, .. }
            | Coeff::IdealGas { h, .. }
            | Coeff::Lj { h, .. }
            | Coeff::HeatConduction { h, .. }
            | Coeff::HeatConductionMultiphase { h, .. } => h,
            Coeff::ContactAngle { .. } => 0.0,
        }
    }

    /// Builds the typed coefficient of `style` from the numbers of a `pair_coeff` line
    /// (in the order of [`StyleKind::coeff_names`]).
    pub fn from_numbers(style: StyleKind, v: &[f64], clamp: Option<Clamp>) -> Result<Coeff> {
        let names = style.coeff_names();
        if v.len() != names.len() {
            return Err(SphError::Setup(format!(
                "pair_coeff for {} takes {} numbers ({}), got {}",
                style.name(),
                names.len(),
                names.join(" "),
                v.len()
            )));
        }
        Ok(match style {
            StyleKind::RhoSum => Coeff::RhoSum { h: v[0] },
            StyleKind::RhoSumMultiphase => Coeff::RhoSumMultiphase { h: v[0] },
            StyleKind::ColorGradient => Coeff::ColorGradient {
                h: v[0],
                alpha: v[1],
            },
            StyleKind::SurfaceTension | StyleKind::SurfaceTensionReference => {
                Coeff::SurfaceTension { h: v[0] }
            }
            StyleKind::ContactAngle => {
                if v[1].fract() != 0.0 || v[1] < 1.0 {
                    return Err(SphError::InvalidParameter {
                        name: "against",
                        value: v[1],
                        why: "must be a type number",
                    });
                }
                Coeff::ContactAngle {
                    theta: v[0],
                    against: v[1] as u32,
                }
            }
            StyleKind::TaitWater => Coeff::TaitWater {
                rho0: v[0],
                c0: v[1],
                alpha: v[2],
                h: v[3],
            },
            StyleKind::TaitWaterMorris => Coeff::TaitWaterMorris {
                rho0: v[0],
                c0: v[1],
                mu: v[2],
                h: v[3],
            },
            StyleKind::TaitWaterMultiphase => Coeff::TaitWaterMultiphase {
                rho0: v[0],
                c0: v[1],
                eta: v[2],
                gamma: v[3],
                h: v[4],
                pb: v[5],
            },
            StyleKind::IdealGas => Coeff::IdealGas {
                alpha: v[0],
                h: v[1],
            },
            StyleKind::Lj => Coeff::Lj {
                alpha: v[0],
                h: v[1],
            },
            StyleKind::HeatConduction => Coeff::HeatConduction { d: v[0], h: v[1] },
            StyleKind::HeatConductionMultiphase | StyleKind::HeatConductionPhaseChange => {
                Coeff::HeatConductionMultiphase {
                    k: v[0],
                    h: v[1],
                    clamp,
                }
            }
        })
    }
}

/// Everything the passes need to know about one pair of types (symmetric in I, J).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairEntry {
    /// Square of the largest cutoff of any term; 0 when the pair does not interact.
    pub cut2: f64,
    /// Density-sum cutoff (0 = none).
    pub rho_h: f64,
    /// Colour gradient: cutoff and α.
    pub colour: Option<(f64, f64)>,
    /// Surface-tension cutoff (0 = none, or a pair with a rigid wall under the corrected stress).
    pub surface_h: f64,
    /// Surface-tension cutoff as given by `pair_coeff` (0 = none).
    pub surface_coeff_h: f64,
    /// Which side of the pair is a rigid wall that pushes with the fluid's own pressure
    /// in the `sph/taitwater/multiphase` term ([`StressForm::mirror_wall_pressure`]): 0 none,
    /// 1 the second type (J), 2 the first (I).
    pub mirror: u8,
    /// `sph/taitwater`: α, h.
    pub tait: Option<(f64, f64)>,
    /// `sph/taitwater/morris`: μ, h.
    pub morris: Option<(f64, f64)>,
    /// `sph/taitwater/multiphase`: η, h.
    pub multiphase: Option<(f64, f64)>,
    /// `sph/idealgas`: α, h.
    pub ideal: Option<(f64, f64)>,
    /// `sph/lj`: α, h.
    pub lj: Option<(f64, f64)>,
    /// `sph/heatconduction`: D, h.
    pub heat: Option<(f64, f64)>,
    /// `sph/heatconduction/multiphase|phasechange`: k, h, clamp.
    pub heat_mp: Option<(f64, f64, Option<Clamp>)>,
}

/// Per-type EOS parameters of a Tait style.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaitType {
    /// Reference density.
    pub rho0: f64,
    /// Sound speed.
    pub c0: f64,
    /// Exponent γ (7 for `sph/taitwater`).
    pub gamma: f64,
    /// Dimensionless background pressure.
    pub pb: f64,
}

/// A style listed on the `pair_style` line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StyleEntry {
    /// Which style.
    pub kind: StyleKind,
    /// The "every N steps" argument (density and colour sums; 0 = never).
    pub every: u64,
}

/// The compiled interactions of a simulation.
#[derive(Clone, Debug)]
pub struct ForceField {
    dim: usize,
    ntypes: usize,
    styles: Vec<StyleEntry>,
    table: Vec<PairEntry>,
    /// Which (I, J) pairs each style got coefficients for: `set[s][I*(n+1)+J]`.
    set: Vec<Vec<bool>>,
    tait_types: Vec<Option<TaitType>>,
    morris_types: Vec<Option<TaitType>>,
    mp_types: Vec<Option<TaitType>>,
    lj_lrc: Vec<f64>,
    /// How the surface stress is built (physics::wetting).
    stress_form: StressForm,
    /// `sph/contactangle` lines: (phase d, wall w, θ in degrees, phase g).
    contact_angles: Vec<(u32, u32, f64, u32)>,
    /// Per type: a rigid wall (held by `fix setforce 0 0 0`; set at each run's set-up).
    rigid: Vec<bool>,
}

/// Per-particle quantities computed before the force pass (reused between steps).
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    tait: Vec<[f64; 2]>,
    morris: Vec<[f64; 2]>,
    mp: Vec<f64>,
    ideal: Vec<[f64; 2]>,
    lj: Vec<[f64; 2]>,
    pub(crate) stress: Vec<Sym3>,
    /// Wall-layer tension of the corrected stress (crate::surface_stress).
    pub(crate) wall: crate::surface_stress::WallScratch,
}

/// Particles per rayon work item in the passes.
const CHUNK: usize = 256;

impl ForceField {
    /// A force field of the listed styles (the `pair_style` line) for `ntypes` types.
    pub fn new(dim: usize, ntypes: usize, styles: &[StyleEntry]) -> Result<Self> {
        if !(2..=3).contains(&dim) {
            return Err(SphError::InvalidParameter {
                name: "dimension",
                value: dim as f64,
                why: "must be 2 or 3",
            });
        }
        for (k, s) in styles.iter().enumerate() {
            if styles[..k].iter().any(|t| t.kind == s.kind) {
                return Err(SphError::Setup(format!(
                    "pair style {} is listed twice on the pair_style line",
                    s.kind.name()
                )));
            }
        }
        let has = |k: StyleKind| styles.iter().any(|s| s.kind == k);
        if has(StyleKind::SurfaceTension) && has(StyleKind::SurfaceTensionReference) {
            return Err(SphError::Setup(
                "sph/surfacetension and sph/surfacetension/reference cannot be combined".into(),
            ));
        }
        if has(StyleKind::RhoSum) && has(StyleKind::RhoSumMultiphase) {
            return Err(SphError::Setup(
                "sph/rhosum and sph/rhosum/multiphase cannot be combined".into(),
            ));
        }
        let nt1 = ntypes + 1;
        Ok(Self {
            dim,
            ntypes,
            styles: styles.to_vec(),
            table: vec![PairEntry::default(); nt1 * nt1],
            set: vec![vec![false; nt1 * nt1]; styles.len()],
            tait_types: vec![None; nt1],
            morris_types: vec![None; nt1],
            mp_types: vec![None; nt1],
            lj_lrc: vec![0.0; nt1],
            stress_form: if has(StyleKind::SurfaceTensionReference) {
                StressForm::REFERENCE
            } else {
                StressForm::CORRECTED
            },
            contact_angles: Vec::new(),
            rigid: vec![false; nt1],
        })
    }

    /// The styles of the `pair_style` line.
    pub fn styles(&self) -> &[StyleEntry] {
        &self.styles
    }

    /// Number of types.
    pub fn ntypes(&self) -> usize {
        self.ntypes
    }

    /// The entry of the type pair (I, J).
    #[inline(always)]
    pub fn pair(&self, i: u32, j: u32) -> &PairEntry {
        &self.table[i as usize * (self.ntypes + 1) + j as usize]
    }

    /// Whether `style` got coefficients for (I, J).
    pub fn is_set(&self, style: StyleKind, i: u32, j: u32) -> bool {
        self.styles
            .iter()
            .position(|s| s.kind == style)
            .map(|s| self.set[s][i as usize * (self.ntypes + 1) + j as usize])
            .unwrap_or(false)
    }

    /// Applies one `pair_coeff I J` of `style` (types 1-based). Per-type parameters (ρ₀, c₀,
    /// γ, p_b) belong to type I, as in the reference: the last line naming a type as I wins.
    pub fn set_coeff(&mut self, style: StyleKind, i: u32, j: u32, c: Coeff) -> Result<()> {
        let nt = self.ntypes as u32;
        for t in [i, j] {
            if t == 0 || t > nt {
                return Err(SphError::UnknownType {
                    kind: t,
                    ntypes: nt,
                });
            }
        }
        let s = self
            .styles
            .iter()
            .position(|e| e.kind == style)
            .ok_or_else(|| {
                SphError::Setup(format!(
                    "pair_coeff names style {} which is not on the pair_style line",
                    style.name()
                ))
            })?;
        if let Coeff::ContactAngle { theta, against } = c {
            return self.set_contact_angle(s, i, j, theta, against);
        }
        positive("h", c.h())?;
        let nt1 = self.ntypes + 1;
        let (a, b) = (i as usize, j as usize);
        let mut e = self.table[a * nt1 + b];
        let h = c.h();
        match c {
            Coeff::RhoSum { h } | Coeff::RhoSumMultiphase { h } => e.rho_h = h,
            Coeff::ColorGradient { h, alpha } => {
                non_negative("alpha", alpha)?;
                e.colour = Some((h, alpha));
            }
            Coeff::SurfaceTension { h } => {
                e.surface_h = h;
                e.surface_coeff_h = h;
            }
            Coeff::ContactAngle { .. } => unreachable!("handled above"),
            Coeff::TaitWater { rho0, c0, alpha, h } => {
                positive("rho0", rho0)?;
                non_negative("c0", c0)?;
                non_negative("alpha", alpha)?;
                e.tait = Some((alpha, h));
                self.tait_types[a] = Some(TaitType {
                    rho0,
                    c0,
                    gamma: 7.0,
                    pb: 1.0,
                });
            }
            Coeff::TaitWaterMorris { rho0, c0, mu, h } => {
                positive("rho0", rho0)?;
                non_negative("c0", c0)?;
                non_negative("mu", mu)?;
                e.morris = Some((mu, h));
                self.morris_types[a] = Some(TaitType {
                    rho0,
                    c0,
                    gamma: 7.0,
                    pb: 1.0,
                });
            }
            Coeff::TaitWaterMultiphase {
                rho0,
                c0,
                eta,
                gamma,
                h,
                pb,
            } => {
                positive("rho0", rho0)?;
                non_negative("c0", c0)?;
                non_negative("eta", eta)?;
                positive("gamma", gamma)?;
                e.multiphase = Some((eta, h));
                self.mp_types[a] = Some(TaitType {
                    rho0,
                    c0,
                    gamma,
                    pb,
                });
            }
            Coeff::IdealGas { alpha, h } => {
                non_negative("alpha", alpha)?;
                e.ideal = Some((alpha, h));
            }
            Coeff::Lj { alpha, h } => {
                non_negative("alpha", alpha)?;
                e.lj = Some((alpha, h));
                self.lj_lrc[a] = eos::lj_lrc(h);
            }
            Coeff::HeatConduction { d, h } => {
                non_negative("D", d)?;
                e.heat = Some((d, h));
            }
            Coeff::HeatConductionMultiphase { k, h, clamp } => {
                non_negative("k", k)?;
                if let Some(cl) = clamp {
                    if cl.kind != i && cl.kind != j {
                        return Err(SphError::Setup(format!(
                            "clamped type {} is neither {} nor {}",
                            cl.kind, i, j
                        )));
                    }
                }
                e.heat_mp = Some((k, h, clamp));
            }
        }
        e.cut2 = e.cut2.max(h * h);
        self.table[a * nt1 + b] = e;
        self.table[b * nt1 + a] = e;
        self.set[s][a * nt1 + b] = true;
        self.set[s][b * nt1 + a] = true;
        self.resolve_contact_angles();
        Ok(())
    }

    /// Checks that every pair of types has coefficients for every style (what a plain,
    /// non-hybrid `pair_style` requires), naming the first missing pair.
    pub fn check_complete(&self) -> Result<()> {
        for (s, st) in self.styles.iter().enumerate() {
            for i in 1..=self.ntypes {
                for j in i..=self.ntypes {
                    if !self.set[s][i * (self.ntypes + 1) + j] {
                        return Err(SphError::MissingPair {
                            style: st.kind.name(),
                            i: i as u32,
                            j: j as u32,
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// The largest cutoff of any pair (the neighbour-list range before the skin).
    pub fn max_cutoff(&self) -> f64 {
        self.table.iter().map(|e| e.cut2).fold(0.0, f64::max).sqrt()
    }

    /// Per-type Tait parameters of `sph/taitwater/multiphase`.
    pub fn multiphase_types(&self) -> &[Option<TaitType>] {
        &self.mp_types
    }

    /// The equation of state of type `kind`, whichever Tait style set it
    /// (`sph/taitwater/multiphase`, `sph/taitwater`, `sph/taitwater/morris`).
    pub fn tait_type(&self, kind: u32) -> Option<TaitType> {
        let k = kind as usize;
        [&self.mp_types, &self.tait_types, &self.morris_types]
            .iter()
            .find_map(|t| t.get(k).copied().flatten())
    }

    /// The table of the fused multiphase passes, when every style is a quintic multiphase
    /// style and every pair uses one cutoff for all its terms (see [`crate::fused`]).
    pub fn fused_table(&self) -> Option<Vec<FusedPair>> {
        let allowed = [
            StyleKind::RhoSumMultiphase,
            StyleKind::ColorGradient,
            StyleKind::TaitWaterMultiphase,
            StyleKind::SurfaceTension,
            StyleKind::SurfaceTensionReference,
            StyleKind::ContactAngle,
            StyleKind::HeatConductionMultiphase,
            StyleKind::HeatConductionPhaseChange,
        ];
        if self.styles.iter().any(|s| !allowed.contains(&s.kind)) {
            return None;
        }
        let kernel = Kernel::Quintic.in_dim(self.dim);
        let mut out = Vec::with_capacity(self.table.len());
        for e in &self.table {
            let mut hs: Vec<f64> = Vec::new();
            if e.rho_h > 0.0 {
                hs.push(e.rho_h);
            }
            if let Some((h, _)) = e.colour {
                hs.push(h);
            }
            if e.surface_h > 0.0 {
                hs.push(e.surface_h);
            }
            if let Some((_, h)) = e.multiphase {
                hs.push(h);
            }
            if let Some((_, h, _)) = e.heat_mp {
                hs.push(h);
            }
            if hs.is_empty() {
                out.push(FusedPair {
                    inv_h: 1e300,
                    ..FusedPair::default()
                });
                continue;
            }
            let h = hs[0];
            if hs.iter().any(|&x| x != h) {
                return None;
            }
            let hd = if self.dim == 2 { h * h } else { h * h * h };
            out.push(FusedPair {
                h2: h * h,
                inv_h: 1.0 / h,
                w_norm: if e.rho_h > 0.0 { kernel.norm / hd } else { 0.0 },
                f_norm: 9.0 * kernel.norm / (hd * h * h),
                rho: e.rho_h > 0.0,
                alpha: e.colour.map(|c| c.1).unwrap_or(0.0),
                eta: e.multiphase.map(|m| m.0),
                surface: e.surface_h > 0.0,
                heat: e.heat_mp.map(|(k, _, c)| (k, c)),
                mirror: e.mirror,
            });
        }
        Some(out)
    }

    /// Whether the force field has a colour-gradient style.
    pub fn has_colour(&self) -> bool {
        self.style(StyleKind::ColorGradient).is_some()
    }

    /// Whether the force field has a surface-tension style.
    pub fn has_surface(&self) -> bool {
        self.style(StyleKind::SurfaceTension).is_some()
            || self.style(StyleKind::SurfaceTensionReference).is_some()
    }

    // ---- wetting (physics::wetting, docs/wetting.md) ----

    /// Dimension (2 or 3).
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// How `sph/surfacetension` builds the surface stress: [`StressForm::CORRECTED`] unless
    /// the `pair_style` line lists `sph/surfacetension/reference`.
    pub fn stress_form(&self) -> StressForm {
        self.stress_form
    }

    /// Overrides the stress form (for the diagnosis experiments of docs/wetting.md; scripts
    /// choose between the two named styles instead).
    pub fn set_stress_form(&mut self, form: StressForm) {
        self.stress_form = form;
        let rigid = self.rigid.clone();
        self.set_rigid_types(&rigid);
    }

    /// Per type (index 0 unused): whether it is a rigid wall.
    pub fn rigid_types(&self) -> &[bool] {
        &self.rigid
    }

    /// Marks the rigid wall types (`rigid[t]`, index 0 unused). Under a stress form with
    /// `rigid_walls`, pairs with a rigid type get no surface-stress force.
    pub fn set_rigid_types(&mut self, rigid: &[bool]) {
        let nt1 = self.ntypes + 1;
        for (t, r) in self.rigid.iter_mut().enumerate() {
            *r = rigid.get(t).copied().unwrap_or(false);
        }
        let drop_walls = self.stress_form.rigid_walls;
        for a in 0..nt1 {
            for b in 0..nt1 {
                let e = &mut self.table[a * nt1 + b];
                e.surface_h = if drop_walls && (self.rigid[a] || self.rigid[b]) {
                    0.0
                } else {
                    e.surface_coeff_h
                };
                let mirror = drop_walls && self.stress_form.mirror_wall_pressure;
                e.mirror = match (self.rigid[a], self.rigid[b]) {
                    (false, true) if mirror && a > 0 => 1,
                    (true, false) if mirror && b > 0 => 2,
                    _ => 0,
                };
            }
        }
    }

    /// `pair_coeff d w sph/contactangle θ g`.
    fn set_contact_angle(&mut self, s: usize, d: u32, w: u32, theta: f64, g: u32) -> Result<()> {
        if !(theta > 0.0 && theta < 180.0) {
            return Err(SphError::InvalidParameter {
                name: "theta",
                value: theta,
                why: "must lie strictly between 0 and 180 degrees",
            });
        }
        if g == 0 || g > self.ntypes as u32 {
            return Err(SphError::UnknownType {
                kind: g,
                ntypes: self.ntypes as u32,
            });
        }
        if g == d || g == w || d == w {
            return Err(SphError::Setup(format!(
                "sph/contactangle needs three different types (phase {d}, wall {w}, against {g})"
            )));
        }
        self.contact_angles.retain(|c| !(c.0 == d && c.1 == w));
        self.contact_angles.push((d, w, theta, g));
        let nt1 = self.ntypes + 1;
        let (a, b) = (d as usize, w as usize);
        self.set[s][a * nt1 + b] = true;
        self.set[s][b * nt1 + a] = true;
        self.resolve_contact_angles();
        Ok(())
    }

    /// Sets the wall pairs' colour-gradient α of every `sph/contactangle` line whose fluid
    /// pair already has its α (order of the `pair_coeff` lines does not matter).
    fn resolve_contact_angles(&mut self) {
        let nt1 = self.ntypes + 1;
        for &(d, w, theta, g) in &self.contact_angles {
            let Some((h, alpha_gd)) = self.table[d as usize * nt1 + g as usize].colour else {
                continue;
            };
            let (alpha_dw, alpha_gw) = crate::physics::wetting::wall_tensions(theta, alpha_gd);
            for (f, alpha) in [(d, alpha_dw), (g, alpha_gw)] {
                let (a, b) = (f as usize, w as usize);
                let mut e = self.table[a * nt1 + b];
                let hh = e.colour.map(|c| c.0).unwrap_or(h);
                e.colour = Some((hh, alpha));
                e.cut2 = e.cut2.max(hh * hh);
                self.table[a * nt1 + b] = e;
                self.table[b * nt1 + a] = e;
            }
        }
    }

    fn style(&self, k: StyleKind) -> Option<StyleEntry> {
        self.styles.iter().copied().find(|s| s.kind == k)
    }

    fn density_sum(&self) -> Option<(DensitySum, u64)> {
        if let Some(s) = self.style(StyleKind::RhoSumMultiphase) {
            Some((DensitySum::NumberDensity, s.every))
        } else {
            self.style(StyleKind::RhoSum)
                .map(|s| (DensitySum::MassWeighted, s.every))
        }
    }

    /// Whether a density sum runs at `step`.
    pub fn density_due(&self, step: u64) -> bool {
        matches!(self.density_sum(), Some((_, n)) if n != 0 && step.is_multiple_of(n))
    }

    /// Whether the colour gradient is recomputed at `step`.
    pub fn colour_due(&self, step: u64) -> bool {
        matches!(self.style(StyleKind::ColorGradient), Some(s) if s.every != 0 && step.is_multiple_of(s.every))
    }

    /// Whether a type takes part in a style that divides by its density (all but `sph/heatconduction`).
    pub fn needs_density(&self, kind: u32) -> bool {
        let nt1 = self.ntypes + 1;
        (1..nt1).any(|j| {
            let e = &self.table[kind as usize * nt1 + j];
            e.colour.is_some()
                || e.surface_h > 0.0
                || e.tait.is_some()
                || e.morris.is_some()
                || e.multiphase.is_some()
                || e.ideal.is_some()
                || e.lj.is_some()
                || e.heat_mp.is_some()
                || e.heat.is_some()
        })
    }

    /// Pass 1: density summation for owned particles whose type has a self-pair coefficient.
    pub fn density_pass(&self, p: &mut Particles, nl: &NeighborList) {
        let Some((mode, _)) = self.density_sum() else {
            return;
        };
        let kernel = match mode {
            DensitySum::MassWeighted => Kernel::Quadric,
            DensitySum::NumberDensity => Kernel::Quintic,
        }
        .in_dim(self.dim);
        let n = p.n_local();
        let nt1 = self.ntypes + 1;
        let (x, mass, kind) = (&p.x, &p.mass, &p.kind);
        p.rho[..n]
            .par_chunks_mut(CHUNK)
            .enumerate()
            .for_each(|(c, rho)| {
                for (k, rho_i) in rho.iter_mut().enumerate() {
                    let i = c * CHUNK + k;
                    let ti = kind[i] as usize;
                    let h_ii = self.table[ti * nt1 + ti].rho_h;
                    if h_ii <= 0.0 {
                        continue;
                    }
                    let xi = x[i];
                    let mut sum = match mode {
                        DensitySum::MassWeighted => mass[i] * kernel.w0(h_ii),
                        DensitySum::NumberDensity => kernel.w0(h_ii),
                    };
                    for &j in nl.of(i) {
                        let j = j as usize;
                        let h = self.table[ti * nt1 + kind[j] as usize].rho_h;
                        if h <= 0.0 {
                            continue;
                        }
                        let r2 = (xi - x[j]).length_squared();
                        if r2 >= h * h {
                            continue;
                        }
                        let w = kernel.w(r2.sqrt(), h);
                        sum += match mode {
                            DensitySum::MassWeighted => mass[j] * w,
                            DensitySum::NumberDensity => w,
                        };
                    }
                    *rho_i = match mode {
                        DensitySum::MassWeighted => sum,
                        DensitySum::NumberDensity => mass[i] * sum,
                    };
                }
            });
    }

    /// Pass 2: colour gradient of owned particles (needs current ρ of neighbours).
    pub fn colour_pass(&self, p: &mut Particles, nl: &NeighborList) {
        if self.style(StyleKind::ColorGradient).is_none() {
            return;
        }
        let kernel = Kernel::Quintic.in_dim(self.dim);
        let n = p.n_local();
        let nt1 = self.ntypes + 1;
        let (x, mass, kind, rho) = (&p.x, &p.mass, &p.kind, &p.rho);
        p.colour[..n]
            .par_chunks_mut(CHUNK)
            .enumerate()
            .for_each(|(c, col)| {
                for (k, c_i) in col.iter_mut().enumerate() {
                    let i = c * CHUNK + k;
                    let ti = kind[i] as usize;
                    let xi = x[i];
                    let sigma_i = rho[i] / mass[i];
                    let mut acc = DVec3::ZERO;
                    for &j in nl.of(i) {
                        let j = j as usize;
                        let Some((h, alpha)) = self.table[ti * nt1 + kind[j] as usize].colour
                        else {
                            continue;
                        };
                        let d = xi - x[j];
                        let r2 = d.length_squared();
                        if r2 >= h * h || alpha == 0.0 {
                            continue;
                        }
                        let f = kernel.f(r2.sqrt(), h);
                        let sigma_j = rho[j] / mass[j];
                        acc += colour::pair_factor(alpha, sigma_i, sigma_j, f) * d;
                    }
                    *c_i = acc;
                }
            });
    }

    /// Per-particle pressures, sound speeds and surface stresses of owned and ghost
    /// particles, from their current ρ, e and c.
    pub fn prepare(&self, p: &Particles, s: &mut Scratch) {
        let n = p.n_total();
        let has = |k| self.style(k).is_some();
        let kinds = &p.kind;
        let fill2 = |out: &mut Vec<[f64; 2]>, f: &(dyn Fn(usize) -> [f64; 2] + Sync)| {
            out.resize(n, [0.0; 2]);
            out.par_iter_mut().enumerate().for_each(|(i, o)| *o = f(i));
        };
        if has(StyleKind::TaitWater) {
            fill2(&mut s.tait, &|i| {
                tait7_state(&self.tait_types, kinds[i], p.rho[i])
            });
        }
        if has(StyleKind::TaitWaterMorris) {
            fill2(&mut s.morris, &|i| {
                tait7_state(&self.morris_types, kinds[i], p.rho[i])
            });
        }
        if has(StyleKind::IdealGas) {
            fill2(&mut s.ideal, &|i| {
                let (pr, c) = eos::ideal_gas(p.rho[i], p.e[i], p.mass[i]);
                [pr, c]
            });
        }
        if has(StyleKind::Lj) {
            fill2(&mut s.lj, &|i| {
                let rho = p.rho[i];
                let (pr, c) = eos::lennard_jones(rho, p.e[i] / p.cv[i]);
                [pr / (rho * rho) + self.lj_lrc[kinds[i] as usize], c]
            });
        }
        if has(StyleKind::TaitWaterMultiphase) {
            s.mp.resize(n, 0.0);
            s.mp.par_iter_mut().enumerate().for_each(|(i, o)| {
                *o = match self.mp_types[kinds[i] as usize] {
                    Some(t) => eos::tait_multiphase(p.rho[i], t.rho0, t.c0, t.gamma, t.pb),
                    None => 0.0,
                }
            });
        }
        if self.has_surface() {
            s.stress.resize(n, Sym3::default());
            let dim = self.dim;
            s.stress
                .par_iter_mut()
                .enumerate()
                .for_each(|(i, o)| *o = surface::stress(p.colour[i], dim));
        }
    }

    /// Pass 3: forces, dρ/dt and de/dt of owned particles from every term (overwrites f,
    /// drho, de of owned particles; constraints come after).
    pub fn force_pass(&self, p: &mut Particles, nl: &NeighborList, s: &Scratch) {
        let n = p.n_local();
        let lucy = Kernel::Lucy.in_dim(self.dim);
        let quintic = Kernel::Quintic.in_dim(self.dim);
        let ctx = PassInputs {
            x: &p.x,
            vest: &p.vest,
            rho: &p.rho,
            mass: &p.mass,
            e: &p.e,
            cv: &p.cv,
            kind: &p.kind,
        };
        let (f, drho, de) = (&mut p.f[..n], &mut p.drho[..n], &mut p.de[..n]);
        f.par_chunks_mut(CHUNK)
            .zip(drho.par_chunks_mut(CHUNK))
            .zip(de.par_chunks_mut(CHUNK))
            .enumerate()
            .for_each(|(c, ((fc, drc), dec))| {
                for k in 0..fc.len() {
                    let i = c * CHUNK + k;
                    let (fi, dri, dei) = self.force_on(i, &ctx, nl, s, &lucy, &quintic);
                    fc[k] = fi;
                    drc[k] = dri;
                    dec[k] = dei;
                }
            });
    }

    /// The sum over neighbours of particle `i` (one row of pass 3).
    #[inline]
    fn force_on(
        &self,
        i: usize,
        p: &PassInputs,
        nl: &NeighborList,
        s: &Scratch,
        lucy: &KernelFn,
        quintic: &KernelFn,
    ) -> (DVec3, f64, f64) {
        let nt1 = self.ntypes + 1;
        let ti = p.kind[i];
        let row = &self.table[ti as usize * nt1..(ti as usize + 1) * nt1];
        let (xi, vi, rho_i, m_i) = (p.x[i], p.vest[i], p.rho[i], p.mass[i]);
        let vol_i = m_i / rho_i;
        let mut fi = DVec3::ZERO;
        let mut drho = 0.0;
        let mut de = 0.0;
        for &j in nl.of(i) {
            let j = j as usize;
            let tj = p.kind[j];
            let e = &row[tj as usize];
            let d = xi - p.x[j];
            let r2 = d.length_squared();
            if r2 >= e.cut2 {
                continue;
            }
            let r = r2.sqrt();
            let v = vi - p.vest[j];
            let (rho_j, m_j) = (p.rho[j], p.mass[j]);
            // quintic F shared by the multiphase terms when their cutoffs agree
            let mut qh = -1.0;
            let mut qf = 0.0;
            let mut quintic_f = |h: f64| {
                if h != qh {
                    qh = h;
                    qf = quintic.f(r, h);
                }
                qf
            };
            if let Some((eta, h)) = e.multiphase {
                if r < h {
                    let vol_j = m_j / rho_j;
                    // wetting: a mirroring wall pushes with the fluid particle's pressure
                    let (press_i, press_j) = match e.mirror {
                        1 => (s.mp[i], s.mp[i]),
                        2 => (s.mp[j], s.mp[j]),
                        _ => (s.mp[i], s.mp[j]),
                    };
                    let fk = quintic_f(h);
                    fi += multiphase::pair_force(
                        vol_i * vol_i + vol_j * vol_j,
                        rho_i,
                        rho_j,
                        press_i,
                        press_j,
                        eta,
                        fk,
                        d,
                        v,
                    );
                }
            }
            if e.surface_h > r {
                let vol_j = m_j / rho_j;
                let fk = quintic_f(e.surface_h);
                let t = Sym3::combine(vol_i * vol_i, &s.stress[i], vol_j * vol_j, &s.stress[j]);
                fi += fk * t.mul(d);
            }
            if let Some((k, h, clamp)) = e.heat_mp {
                if r < h {
                    let fk = quintic_f(h);
                    de += heat::conduction_multiphase(
                        m_j,
                        rho_i,
                        rho_j,
                        k,
                        p.e[i] / p.cv[i],
                        p.e[j] / p.cv[j],
                        ti,
                        tj,
                        clamp,
                        fk,
                    );
                }
            }
            // Lucy-kernel styles of the original package
            let mut meso = |alpha_h: Option<(f64, f64)>, st: &[[f64; 2]], viscous: bool| {
                let Some((a, h)) = alpha_h else { return };
                if r >= h {
                    return;
                }
                let fk = lucy.f(r, h);
                let vr = v.dot(d);
                let [pi, ci] = st[i];
                let [pj, cj] = st[j];
                let mm = m_i * m_j;
                let (pi_ij, visc_force, visc_heat) = if viscous {
                    // Morris laminar viscosity: `a` is μ
                    let k = mm * 2.0 * a / (rho_i * rho_j) * fk;
                    (0.0, k * v, -0.5 * k * v.length_squared())
                } else {
                    (
                        tait::artificial_viscosity(a, h, ci, cj, rho_i, rho_j, vr, r2),
                        DVec3::ZERO,
                        0.0,
                    )
                };
                let coef = mm * (pi + pj + pi_ij);
                fi += visc_force - coef * fk * d;
                drho += m_j * vr * fk;
                de += 0.5 * coef * vr * fk + visc_heat;
            };
            meso(e.tait, &s.tait, false);
            meso(e.morris, &s.morris, true);
            meso(e.ideal, &s.ideal, false);
            meso(e.lj, &s.lj, false);
            if let Some((dcoef, h)) = e.heat {
                if r < h {
                    let fk = lucy.f(r, h);
                    de += heat::diffusion_meso(m_i, m_j, rho_i, rho_j, dcoef, p.e[i], p.e[j], fk);
                }
            }
        }
        (fi, drho, de)
    }
}

/// Read-only per-particle arrays of pass 3.
struct PassInputs<'a> {
    x: &'a [DVec3],
    vest: &'a [DVec3],
    rho: &'a [f64],
    mass: &'a [f64],
    e: &'a [f64],
    cv: &'a [f64],
    kind: &'a [u32],
}

fn tait7_state(types: &[Option<TaitType>], kind: u32, rho: f64) -> [f64; 2] {
    match types[kind as usize] {
        Some(t) => [eos::tait7(rho, t.rho0, t.c0) / (rho * rho), t.c0],
        None => [0.0, 0.0],
    }
}

fn positive(name: &'static str, v: f64) -> Result<()> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(SphError::InvalidParameter {
            name,
            value: v,
            why: "must be positive",
        })
    }
}

fn non_negative(name: &'static str, v: f64) -> Result<()> {
    if v >= 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(SphError::InvalidParameter {
            name,
            value: v,
            why: "must be zero or positive",
        })
    }
}
