//! The SPH models: one file per pair style, registered in [`STYLES`].
//!
//! Each style file holds the style's entry of the table (its LAMMPS name, the words of its
//! `pair_coeff` line, what it needs, its kernel, its one-line doc and, for a style of the
//! force pass, its [`ForceTerm`]), the parsing and checking of its coefficients, and what a
//! pair of particles contributes, as plain functions (they take the per-pair scalars one by
//! one, hence many arguments). Every pass, general or fused, calls these functions; the
//! passes themselves live in [`crate::passes`].
//!
//! **Adding a style** is a new file here and its line in the `styles!` table below: the line
//! names the module, the style's key in [`StyleKind`] and, when it has coefficients of its
//! own, their variant of [`Coeff`]. A style with a [`ForceTerm`] (an equation of state, a
//! viscosity, a conduction law) then runs in the general force pass with no other change;
//! the fused passes run only the styles they list ([`crate::passes::fused`]) and send any
//! other mix to the general passes. A style that needs a pass of its own (like the density
//! sum or the colour gradient) also needs that pass.
#![allow(clippy::too_many_arguments)]

mod args;
mod table;

pub(crate) use args::validate;
pub use args::{count_error, non_negative, numbers, positive, Arg, ArgError};
use table::Word;
pub use table::{Clamp, ForceTerm, Needs, PairState, PairTerm, ParticleState, Style, TaitType};

use crate::error::Result;

/// The registry: for each style, `module => Key` and, when it has coefficients of its own,
/// `, Variant { fields }` (the variant of [`Coeff`] that its parser returns). The order is
/// that of the command table and docs/commands.md.
macro_rules! styles {
    ($( $module:ident => $kind:ident $(, $variant:ident { $($field:ident : $ty:ty),* })? ; )*) => {
        $( pub mod $module; )*

        /// Every pair style, in the order of the command table and docs/commands.md.
        pub const STYLES: &[Style] = &[ $( $module::STYLE, )* ];

        /// The pair styles (reference-physics.md §3), as keys of [`STYLES`].
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum StyleKind {
            $( #[doc = concat!("[`", stringify!($module), "`].")] $kind, )*
        }

        impl StyleKind {
            /// Every style, for name look-up.
            pub const ALL: &'static [StyleKind] = &[ $( StyleKind::$kind, )* ];
        }

        /// Coefficients of one `pair_coeff I J <style> ...` line, typed; each variant belongs
        /// to the style file that parses and checks it (the fields are its `pair_coeff`
        /// words, in order, documented there).
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub enum Coeff {
            $( $(
                #[doc = concat!("[`", stringify!($module), "`].")]
                #[allow(missing_docs)]
                $variant { $($field: $ty),* },
            )? )*
        }

        impl Coeff {
            /// The `pair_coeff` words these coefficients stand for, with their names.
            fn named_words(&self) -> Vec<(&'static str, f64)> {
                match *self {
                    $( $(
                        Coeff::$variant { $($field),* } => {
                            let mut v = Vec::new();
                            $( if let Some(w) = Word::word(&$field) {
                                v.push((stringify!($field), w));
                            } )*
                            v
                        }
                    )? )*
                }
            }
        }
    };
}

styles! {
    rhosum => RhoSum, RhoSum { h: f64 };
    rhosum_multiphase => RhoSumMultiphase, RhoSumMultiphase { h: f64 };
    colorgradient => ColorGradient, ColorGradient { h: f64, alpha: f64 };
    surfacetension => SurfaceTension, SurfaceTension { h: f64 };
    surfacetension_reference => SurfaceTensionReference;
    contactangle => ContactAngle, ContactAngle { theta: f64, against: u32 };
    taitwater => TaitWater, TaitWater { rho0: f64, c0: f64, alpha: f64, h: f64 };
    taitwater_morris => TaitWaterMorris, TaitWaterMorris { rho0: f64, c0: f64, mu: f64, h: f64 };
    taitwater_multiphase => TaitWaterMultiphase, TaitWaterMultiphase { rho0: f64, c0: f64, eta: f64, gamma: f64, h: f64, pb: f64 };
    idealgas => IdealGas, IdealGas { alpha: f64, h: f64 };
    idealgas_reference => IdealGasReference;
    lj => Lj, Lj { alpha: f64, h: f64 };
    heatconduction => HeatConduction, HeatConduction { d: f64, h: f64 };
    heatconduction_multiphase => HeatConductionMultiphase, HeatConductionMultiphase { k: f64, h: f64, clamp: Option<Clamp> };
    heatconduction_phasechange => HeatConductionPhaseChange;
}

pub mod meso;
pub mod wetting;

impl StyleKind {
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

impl Coeff {
    /// The cutoff (0 for `sph/contactangle`, which takes its cutoff from the colour gradient).
    pub fn h(&self) -> f64 {
        self.named_words()
            .into_iter()
            .find(|&(name, _)| name == "h")
            .map_or(0.0, |(_, h)| h)
    }

    /// The `pair_coeff` numbers these coefficients stand for, in order.
    pub fn words(&self) -> Vec<f64> {
        self.named_words().into_iter().map(|(_, w)| w).collect()
    }

    /// Builds the typed coefficient of `style` from the numbers of a `pair_coeff` line (in
    /// the order of [`StyleKind::coeff_names`]), through the style's own parser; `clamp` is
    /// the interface clamp of `sph/heatconduction/phasechange`.
    pub fn from_numbers(style: StyleKind, v: &[f64], clamp: Option<Clamp>) -> Result<Coeff> {
        args::from_numbers(style, v, clamp)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table and the keys agree: every key has exactly one line, names are unique and the
    /// script spellings are unique too.
    #[test]
    fn every_style_has_one_line() {
        for &k in StyleKind::ALL {
            assert_eq!(STYLES.iter().filter(|s| s.kind == k).count(), 1, "{k:?}");
            assert_eq!(StyleKind::from_name(k.name()), Some(k));
            assert!(!k.style().doc.is_empty());
        }
        assert_eq!(STYLES.len(), StyleKind::ALL.len());
    }

    /// Each variant's fields are its style's `pair_coeff` words, in order: what `words`
    /// gives back is what `from_numbers` read.
    #[test]
    fn words_round_trip_through_every_parser() {
        for st in STYLES {
            let v: Vec<f64> = (0..st.coeffs.len()).map(|q| 1.0 + q as f64).collect();
            let v = if st.kind == StyleKind::ContactAngle {
                vec![90.0, 3.0]
            } else {
                v
            };
            let c = Coeff::from_numbers(st.kind, &v, None).unwrap();
            assert_eq!(c.words(), v, "{}", st.name);
            let h = st
                .coeffs
                .iter()
                .position(|&n| n == "h")
                .map_or(0.0, |q| v[q]);
            assert_eq!(c.h(), h, "{}", st.name);
            validate(st.kind, &c, 1, 2).unwrap();
        }
        let foreign = Coeff::IdealGas { alpha: 1.0, h: 1.0 };
        assert!(validate(StyleKind::HeatConduction, &foreign, 1, 1).is_err());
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
