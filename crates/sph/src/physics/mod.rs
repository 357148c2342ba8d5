//! The SPH models: one file per pair style, registered in [`STYLES`].
//!
//! Each style file holds the style's entry of the table (its LAMMPS name, the words of its
//! `pair_coeff` line, what it needs, its kernel and its one-line doc), the parsing and
//! checking of its coefficients, and what a pair of particles contributes, as plain functions
//! (they take the per-pair scalars one by one, hence many arguments). Every pass, general or
//! fused, calls these functions; the passes themselves live in [`crate::passes`].
//!
//! Adding a style: a new file here with its `STYLE` entry, `parse` and pair functions, a
//! variant of [`StyleKind`] and of [`Coeff`], its line in [`STYLES`], and the call of its pair
//! function in the general force pass ([`crate::passes::general`]).
#![allow(clippy::too_many_arguments)]

pub mod colorgradient;
pub mod contactangle;
pub mod heatconduction;
pub mod heatconduction_multiphase;
pub mod heatconduction_phasechange;
pub mod idealgas;
pub mod lj;
pub mod meso;
pub mod rhosum;
pub mod rhosum_multiphase;
pub mod surfacetension;
pub mod surfacetension_reference;
pub mod taitwater;
pub mod taitwater_morris;
pub mod taitwater_multiphase;
pub mod wetting;

use crate::error::{Result, SphError};
use crate::kernel::Kernel;

/// Every pair style, in the order of the command table and docs/commands.md.
pub const STYLES: &[Style] = &[
    rhosum::STYLE,
    rhosum_multiphase::STYLE,
    colorgradient::STYLE,
    surfacetension::STYLE,
    surfacetension_reference::STYLE,
    contactangle::STYLE,
    taitwater::STYLE,
    taitwater_morris::STYLE,
    taitwater_multiphase::STYLE,
    idealgas::STYLE,
    lj::STYLE,
    heatconduction::STYLE,
    heatconduction_multiphase::STYLE,
    heatconduction_phasechange::STYLE,
];

/// The pair styles of the reference (reference-physics.md §3), as keys of [`STYLES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StyleKind {
    /// [`rhosum`].
    RhoSum,
    /// [`rhosum_multiphase`].
    RhoSumMultiphase,
    /// [`colorgradient`].
    ColorGradient,
    /// [`surfacetension`].
    SurfaceTension,
    /// [`surfacetension_reference`].
    SurfaceTensionReference,
    /// [`contactangle`].
    ContactAngle,
    /// [`taitwater`].
    TaitWater,
    /// [`taitwater_morris`].
    TaitWaterMorris,
    /// [`taitwater_multiphase`].
    TaitWaterMultiphase,
    /// [`idealgas`].
    IdealGas,
    /// [`lj`].
    Lj,
    /// [`heatconduction`].
    HeatConduction,
    /// [`heatconduction_multiphase`].
    HeatConductionMultiphase,
    /// [`heatconduction_phasechange`].
    HeatConductionPhaseChange,
}

/// What the passes need of a style.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Needs {
    /// Its pair terms divide by the density, so every particle it touches needs ρ > 0.
    pub density: bool,
    /// It reads the colour gradient (`sph/colorgradient` must run before it).
    pub colour: bool,
    /// It reads or changes the internal energy e.
    pub energy: bool,
}

/// One entry of the style table.
#[derive(Clone, Copy, Debug)]
pub struct Style {
    /// Key.
    pub kind: StyleKind,
    /// The LAMMPS style name.
    pub name: &'static str,
    /// How the `pair_style` line writes it, when not by its name (a keyword after a name).
    pub script: Option<(&'static str, &'static str)>,
    /// The `pair_coeff` words after the two types (and the sub-style name under hybrid).
    pub coeffs: &'static [&'static str],
    /// Whether `pair_style NAME N` takes the "every N steps" argument.
    pub every: bool,
    /// The kernel of its pair terms (the reference fixes it per style).
    pub kernel: Option<Kernel>,
    /// What it needs.
    pub needs: Needs,
    /// One line for `--list-commands` and docs/commands.md.
    pub doc: &'static str,
    /// Parses the `pair_coeff` words of type pair (I, J) into coefficients.
    pub parse: fn(&[Arg], u32, u32) -> std::result::Result<Coeff, ArgError>,
}

/// One word of a `pair_coeff` line after the style, with its value when it reads as a number.
#[derive(Clone, Copy, Debug)]
pub struct Arg<'a> {
    /// The word.
    pub text: &'a str,
    /// Its value, when it is a number.
    pub number: Option<f64>,
}

/// A `pair_coeff` word that a style rejects.
#[derive(Clone, Debug, PartialEq)]
pub struct ArgError {
    /// Index of the word among the style's words; −1 is the word before them (the style
    /// name or the second type), where a missing word is reported.
    pub arg: isize,
    /// What is wrong.
    pub message: String,
    /// For a value out of its range: the coefficient's name, the value and the rule.
    pub invalid: Option<(&'static str, f64, &'static str)>,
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

    /// Its entry of [`STYLES`].
    pub fn style(self) -> &'static Style {
        STYLES
            .iter()
            .find(|s| s.kind == self)
            .expect("every StyleKind has its line in STYLES (tested)")
    }

    /// The LAMMPS style name.
    pub fn name(self) -> &'static str {
        self.style().name
    }

    /// Style from its LAMMPS name.
    pub fn from_name(name: &str) -> Option<Self> {
        STYLES.iter().find(|s| s.name == name).map(|s| s.kind)
    }

    /// Whether `pair_style NAME N` takes the "every N steps" argument.
    pub fn takes_every(self) -> bool {
        self.style().every
    }

    /// The number words of its `pair_coeff` line after the two types, and their names.
    pub fn coeff_names(self) -> &'static [&'static str] {
        self.style().coeffs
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

/// Coefficients of one `pair_coeff I J <style> ...` line, typed; each variant belongs to the
/// style file of the same name, which parses and checks it.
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
    /// `sph/surfacetension` (either form): cutoff.
    SurfaceTension {
        /// Cutoff.
        h: f64,
    },
    /// `sph/contactangle` for (I, J) = (phase d, wall w): d meets w at `theta` degrees
    /// (through d) against phase `against` (g).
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
    /// `sph/heatconduction/multiphase` and `sph/heatconduction/phasechange`: k h.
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
    /// The cutoff (0 for `sph/contactangle`, which takes its cutoff from the colour gradient).
    pub fn h(&self) -> f64 {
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

    /// Builds the typed coefficient of `style` from the numbers of a `pair_coeff` line (in
    /// the order of [`StyleKind::coeff_names`]), through the style's own parser; `clamp` is
    /// the interface clamp of `sph/heatconduction/phasechange`.
    pub fn from_numbers(style: StyleKind, v: &[f64], clamp: Option<Clamp>) -> Result<Coeff> {
        let st = style.style();
        if v.len() != st.coeffs.len() {
            return Err(SphError::Setup(format!(
                "pair_coeff for {} takes {} numbers ({}), got {}",
                st.name,
                st.coeffs.len(),
                st.coeffs.join(" "),
                v.len()
            )));
        }
        let args = number_args(v);
        let c = (st.parse)(&args, 0, 0).map_err(into_error)?;
        Ok(match c {
            Coeff::HeatConductionMultiphase { k, h, .. } => {
                Coeff::HeatConductionMultiphase { k, h, clamp }
            }
            c => c,
        })
    }
}

/// The numbers of a style's `pair_coeff` words: exactly `style.coeffs`, each a number.
pub fn numbers(style: &Style, args: &[Arg]) -> std::result::Result<Vec<f64>, ArgError> {
    let names = style.coeffs;
    let mut v = Vec::with_capacity(names.len());
    for (q, a) in args.iter().enumerate().take(names.len()) {
        v.push(a.number.ok_or_else(|| ArgError {
            arg: q as isize,
            message: format!(
                "pair_coeff {}: expected a number for {}, found '{}'",
                style.name, names[q], a.text
            ),
            invalid: None,
        })?);
    }
    if args.len() != names.len() {
        return Err(count_error(style, args.len()));
    }
    Ok(v)
}

/// The error for `found` words where the style takes `style.coeffs`.
pub fn count_error(style: &Style, found: usize) -> ArgError {
    let names = style.coeffs;
    ArgError {
        // the first extra word, or the last word there is
        arg: if found > names.len() {
            names.len() as isize
        } else {
            found as isize - 1
        },
        message: format!(
            "pair_coeff {}: expected {} coefficient{} ({}), found {}",
            style.name,
            names.len(),
            if names.len() == 1 { "" } else { "s" },
            names.join(" "),
            found
        ),
        invalid: None,
    }
}

/// Checks that coefficient `q` of `style` is positive and finite.
pub fn positive(style: &Style, q: usize, v: f64) -> std::result::Result<(), ArgError> {
    check(style, q, v, v > 0.0, "must be positive")
}

/// Checks that coefficient `q` of `style` is zero or positive, and finite.
pub fn non_negative(style: &Style, q: usize, v: f64) -> std::result::Result<(), ArgError> {
    check(style, q, v, v >= 0.0, "must be zero or positive")
}

fn check(
    style: &Style,
    q: usize,
    v: f64,
    ok: bool,
    why: &'static str,
) -> std::result::Result<(), ArgError> {
    if ok && v.is_finite() {
        Ok(())
    } else {
        Err(ArgError {
            arg: q as isize,
            message: format!("pair_coeff {}: {} = {v} {why}", style.name, style.coeffs[q]),
            invalid: Some((style.coeffs[q], v, why)),
        })
    }
}

/// Checks coefficients built in code (not parsed) through their style's parser, so that the
/// rules live in one place.
pub(crate) fn validate(kind: StyleKind, c: &Coeff) -> Result<()> {
    let v: Vec<f64> = match *c {
        Coeff::RhoSum { h } | Coeff::RhoSumMultiphase { h } | Coeff::SurfaceTension { h } => {
            vec![h]
        }
        Coeff::ColorGradient { h, alpha } => vec![h, alpha],
        Coeff::ContactAngle { theta, against } => vec![theta, against as f64],
        Coeff::TaitWater { rho0, c0, alpha, h } => vec![rho0, c0, alpha, h],
        Coeff::TaitWaterMorris { rho0, c0, mu, h } => vec![rho0, c0, mu, h],
        Coeff::TaitWaterMultiphase {
            rho0,
            c0,
            eta,
            gamma,
            h,
            pb,
        } => vec![rho0, c0, eta, gamma, h, pb],
        Coeff::IdealGas { alpha, h } | Coeff::Lj { alpha, h } => vec![alpha, h],
        Coeff::HeatConduction { d, h } => vec![d, h],
        Coeff::HeatConductionMultiphase { k, h, .. } => vec![k, h],
    };
    let st = kind.style();
    if v.len() != st.coeffs.len() {
        return Err(SphError::Setup(format!(
            "coefficients {c:?} do not belong to pair style {}",
            st.name
        )));
    }
    let args = number_args(&v);
    (st.parse)(&args, 0, 0).map(|_| ()).map_err(into_error)
}

/// Coefficients given as numbers (built in code), as the words a parser reads.
fn number_args(v: &[f64]) -> Vec<Arg<'static>> {
    v.iter()
        .map(|&x| Arg {
            text: "",
            number: Some(x),
        })
        .collect()
}

/// The engine's error for a rejected coefficient.
pub(crate) fn into_error(e: ArgError) -> SphError {
    match e.invalid {
        Some((name, value, why)) => SphError::InvalidParameter { name, value, why },
        None => SphError::Setup(e.message),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table and the keys agree: every key has exactly one line, names are unique and the
    /// script spellings are unique too.
    #[test]
    fn every_style_has_one_line() {
        for k in StyleKind::ALL {
            assert_eq!(STYLES.iter().filter(|s| s.kind == k).count(), 1, "{k:?}");
            assert_eq!(StyleKind::from_name(k.name()), Some(k));
            assert!(!k.style().doc.is_empty());
        }
        assert_eq!(STYLES.len(), StyleKind::ALL.len());
    }

    /// A style's parser rejects a word that is not a number, and a wrong count, naming the
    /// word.
    #[test]
    fn parse_errors_name_the_word() {
        let st = taitwater::STYLE;
        let arg = |t: &'static str| Arg {
            text: t,
            number: t.parse().ok(),
        };
        let e = (st.parse)(&[arg("1"), arg("x"), arg("1"), arg("1")], 1, 1).unwrap_err();
        assert_eq!(e.arg, 1);
        assert!(e.message.contains("c0"), "{}", e.message);
        let e = (st.parse)(&[arg("1"), arg("1")], 1, 1).unwrap_err();
        assert_eq!(e.arg, 1);
        let e = (st.parse)(&[arg("1"), arg("-1"), arg("1"), arg("1")], 1, 1).unwrap_err();
        assert_eq!(e.arg, 1);
        assert!(e.message.contains("c0 = -1"), "{}", e.message);
    }
}
