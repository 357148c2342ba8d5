//! Reading and checking a style's `pair_coeff` words, with errors that name the word.

use super::{Coeff, Style, StyleKind};
use crate::error::{Result, SphError};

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

/// Checks coefficients built in code (not parsed) for type pair (I, J) through their
/// style's parser, so that the rules live in one place; also that they are of the style's
/// own kind.
pub(crate) fn validate(kind: StyleKind, c: &Coeff, i: u32, j: u32) -> Result<()> {
    let st = kind.style();
    let v = c.words();
    if v.len() != st.coeffs.len() {
        return Err(foreign(st, c));
    }
    let parsed = (st.parse)(&number_args(&v), i, j).map_err(into_error)?;
    if std::mem::discriminant(&parsed) != std::mem::discriminant(c) {
        return Err(foreign(st, c));
    }
    Ok(())
}

fn foreign(st: &Style, c: &Coeff) -> SphError {
    SphError::CoeffStyleMismatch {
        style: st.name,
        coeffs: format!("{c:?}"),
    }
}

/// Builds the typed coefficient of `style` from the numbers of a `pair_coeff` line (in the
/// order of [`StyleKind::coeff_names`]), through the style's own parser; `clamp` is the
/// interface clamp of `sph/heatconduction/phasechange`.
pub(super) fn from_numbers(
    style: StyleKind,
    v: &[f64],
    clamp: Option<super::Clamp>,
) -> Result<Coeff> {
    let st = style.style();
    if v.len() != st.coeffs.len() {
        return Err(SphError::CoeffCount {
            style: st.name,
            names: st.coeffs,
            got: v.len(),
        });
    }
    let c = (st.parse)(&number_args(v), 0, 0).map_err(into_error)?;
    Ok(match c {
        Coeff::HeatConductionMultiphase { k, h, .. } => {
            Coeff::HeatConductionMultiphase { k, h, clamp }
        }
        c => c,
    })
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
        None => SphError::BadCoefficient { message: e.message },
    }
}
