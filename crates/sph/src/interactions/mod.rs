//! The interactions of a simulation: the per-type-pair table built from `pair_style` and
//! `pair_coeff` lines, with the per-type equations of state. The styles' own rules (their
//! coefficients, checks and pair functions) live in [`crate::physics`]; the passes that
//! evaluate the table in [`crate::passes`].

mod walls;

use crate::error::{Result, SphError};
use crate::kernel::Kernel;
use crate::physics::rhosum::DensitySum;
use crate::physics::wetting::StressForm;
pub use crate::physics::TaitType;
use crate::physics::{self, Coeff, ForceTerm, StyleKind};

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
}

/// A style listed on the `pair_style` line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StyleEntry {
    /// Which style.
    pub kind: StyleKind,
    /// The "every N steps" argument (density and colour sums; 0 = never).
    pub every: u64,
}

/// A style of the `pair_style` line with a force term ([`physics::ForceTerm`]).
#[derive(Clone, Debug)]
pub(crate) struct ForceStyle {
    pub(crate) kind: StyleKind,
    pub(crate) term: ForceTerm,
    pub(crate) kernel: Kernel,
    /// Per type: the coefficients of the last `pair_coeff` line naming it as I (the
    /// per-type parameters ρ₀, c₀, γ, p_b of the reference belong to type I).
    pub(crate) type_coeff: Vec<Option<Coeff>>,
    /// Per type: the equation of state those coefficients give (Tait styles).
    pub(crate) eos: Vec<Option<TaitType>>,
}

/// One force term of a type pair.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PairForce {
    /// Index into `ForceField::force_styles`.
    pub(crate) term: usize,
    /// Cutoff.
    pub(crate) h: f64,
    /// The pair's coefficients.
    pub(crate) coeff: Coeff,
}

/// The compiled interactions of a simulation.
#[derive(Clone, Debug)]
pub struct ForceField {
    pub(crate) dim: usize,
    pub(crate) ntypes: usize,
    styles: Vec<StyleEntry>,
    pub(crate) table: Vec<PairEntry>,
    /// Which (I, J) pairs each style got coefficients for: `set[s][I*(n+1)+J]`.
    set: Vec<Vec<bool>>,
    /// The styles of the `pair_style` line that have a force term, in its order.
    pub(crate) force_styles: Vec<ForceStyle>,
    /// Per type pair `I*(n+1)+J`: the force terms of the pair, in the order of
    /// `force_styles`.
    pub(crate) pair_forces: Vec<Vec<PairForce>>,
    /// Per type: no equation of state (what [`ForceField::eos_of`] gives for a style that
    /// is not on the line).
    no_eos: Vec<Option<TaitType>>,
    /// How the surface stress is built (physics::wetting).
    stress_form: StressForm,
    /// `sph/contactangle` lines: (phase d, wall w, θ in degrees, phase g).
    contact_angles: Vec<(u32, u32, f64, u32)>,
    /// Per type: a rigid wall (held by `fix setforce 0 0 0`; set at each run's set-up).
    rigid: Vec<bool>,
}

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
                return Err(SphError::DuplicateStyle {
                    style: s.kind.name(),
                });
            }
        }
        let has = |k: StyleKind| styles.iter().any(|s| s.kind == k);
        if has(StyleKind::SurfaceTension) && has(StyleKind::SurfaceTensionReference) {
            return Err(SphError::ExclusiveStyles {
                first: StyleKind::SurfaceTension.name(),
                second: StyleKind::SurfaceTensionReference.name(),
            });
        }
        if has(StyleKind::RhoSum) && has(StyleKind::RhoSumMultiphase) {
            return Err(SphError::ExclusiveStyles {
                first: StyleKind::RhoSum.name(),
                second: StyleKind::RhoSumMultiphase.name(),
            });
        }
        if has(StyleKind::SurfaceTension) && ntypes >= crate::physics::wetting::MAX_TYPES {
            return Err(SphError::TooManyTypes {
                style: StyleKind::SurfaceTension.name(),
                max: crate::physics::wetting::MAX_TYPES - 1,
                ntypes,
            });
        }
        let nt1 = ntypes + 1;
        Ok(Self {
            dim,
            ntypes,
            styles: styles.to_vec(),
            table: vec![PairEntry::default(); nt1 * nt1],
            set: vec![vec![false; nt1 * nt1]; styles.len()],
            force_styles: styles
                .iter()
                .filter_map(|s| {
                    let st = s.kind.style();
                    Some(ForceStyle {
                        kind: s.kind,
                        term: st.force?,
                        kernel: st.kernel?,
                        type_coeff: vec![None; nt1],
                        eos: vec![None; nt1],
                    })
                })
                .collect(),
            pair_forces: vec![Vec::new(); nt1 * nt1],
            no_eos: vec![None; nt1],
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
        let s =
            self.styles
                .iter()
                .position(|e| e.kind == style)
                .ok_or(SphError::StyleNotListed {
                    style: style.name(),
                })?;
        physics::validate(style, &c, i, j)?;
        if let Coeff::ContactAngle { theta, against } = c {
            return self.set_contact_angle(s, i, j, theta, against);
        }
        if let Coeff::HeatConductionMultiphase {
            clamp: Some(cl), ..
        } = c
        {
            if i == j {
                return Err(SphError::ClampLikePair {
                    style: StyleKind::HeatConductionPhaseChange.name(),
                    i,
                    j,
                });
            }
            if cl.kind != i && cl.kind != j {
                return Err(SphError::ClampTypeNotInPair {
                    kind: cl.kind,
                    i,
                    j,
                });
            }
        }
        let nt1 = self.ntypes + 1;
        let (a, b) = (i as usize, j as usize);
        let mut e = self.table[a * nt1 + b];
        let h = c.h();
        // the styles with a pass of their own
        match c {
            Coeff::RhoSum { h } | Coeff::RhoSumMultiphase { h } => e.rho_h = h,
            Coeff::ColorGradient { h, alpha } => e.colour = Some((h, alpha)),
            Coeff::SurfaceTension { h } => {
                e.surface_h = h;
                e.surface_coeff_h = h;
            }
            _ => {}
        }
        if let Some(t) = self.force_styles.iter().position(|f| f.kind == style) {
            let fs = &mut self.force_styles[t];
            fs.type_coeff[a] = Some(c);
            fs.eos[a] = style.style().eos.and_then(|eos| eos(&c));
            for k in [a * nt1 + b, b * nt1 + a] {
                let list = &mut self.pair_forces[k];
                list.retain(|p| p.term != t);
                list.push(PairForce {
                    term: t,
                    h,
                    coeff: c,
                });
                list.sort_by_key(|p| p.term);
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

    /// `pair_coeff I J none` (under `hybrid`): the pair interacts through no style. Its
    /// coefficients of every style are cleared and it counts as given; the per-type
    /// parameters its types got from other lines stay.
    pub fn clear_pair(&mut self, i: u32, j: u32) -> Result<()> {
        let nt = self.ntypes as u32;
        for t in [i, j] {
            if t == 0 || t > nt {
                return Err(SphError::UnknownType {
                    kind: t,
                    ntypes: nt,
                });
            }
        }
        let nt1 = self.ntypes + 1;
        for k in [i as usize * nt1 + j as usize, j as usize * nt1 + i as usize] {
            self.table[k] = PairEntry::default();
            self.pair_forces[k].clear();
            for set in &mut self.set {
                set[k] = true;
            }
        }
        self.contact_angles
            .retain(|c| !((c.0, c.1) == (i, j) || (c.0, c.1) == (j, i)));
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
        self.eos_of(StyleKind::TaitWaterMultiphase)
    }

    /// Per type: the equation of state `style` gives it (all `None` for a style that is not
    /// a Tait style or not on the line).
    pub fn eos_of(&self, style: StyleKind) -> &[Option<TaitType>] {
        self.force_styles
            .iter()
            .find(|f| f.kind == style)
            .map_or(&self.no_eos, |f| &f.eos)
    }

    /// The equation of state of type `kind`, from the first Tait style of the `pair_style`
    /// line that gives it one.
    pub fn tait_type(&self, kind: u32) -> Option<TaitType> {
        let k = kind as usize;
        self.force_styles
            .iter()
            .find_map(|f| f.eos.get(k).copied().flatten())
    }

    /// The coefficients of `style` for the type pair (I, J), when it has a force term.
    pub(crate) fn force_coeff(&self, style: StyleKind, i: u32, j: u32) -> Option<Coeff> {
        let t = self.force_styles.iter().position(|f| f.kind == style)?;
        self.pair_forces[i as usize * (self.ntypes + 1) + j as usize]
            .iter()
            .find(|p| p.term == t)
            .map(|p| p.coeff)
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

    /// Dimension (2 or 3).
    pub fn dim(&self) -> usize {
        self.dim
    }

    fn style(&self, k: StyleKind) -> Option<StyleEntry> {
        self.styles.iter().copied().find(|s| s.kind == k)
    }

    /// Whether the `pair_style` line lists `kind`.
    pub fn has_style(&self, kind: StyleKind) -> bool {
        self.style(kind).is_some()
    }

    pub(crate) fn density_sum(&self) -> Option<(DensitySum, u64)> {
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

    /// Whether a type takes part in a style that divides by its density ([`physics::Needs`]).
    pub fn needs_density(&self, kind: u32) -> bool {
        let nt1 = self.ntypes + 1;
        let row = kind as usize * nt1;
        self.styles.iter().zip(&self.set).any(|(st, set)| {
            st.kind.style().needs.density && set[row + 1..row + nt1].iter().any(|&b| b)
        })
    }
}
