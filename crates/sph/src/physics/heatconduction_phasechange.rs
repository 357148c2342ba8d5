//! `sph/heatconduction/phasechange`: the conduction of
//! [`super::heatconduction_multiphase`], where a clamped type receiving heat is computed as if
//! it were at the saturation temperature (reference-physics.md §3.12):
//!
//! `pair_coeff I J sph/heatconduction/phasechange k h TI TJ`, exactly one of TI, TJ `NULL`:
//! the other type is clamped at that temperature. Without TI TJ it is the multiphase style.
//! The clamp breaks the pair's antisymmetry, so Σ e is not conserved across a clamped pair
//! (heat flowing into the clamped side is computed from T_c instead of T).

use super::{count_error, numbers, Arg, ArgError, Clamp, Coeff, Needs, Style, StyleKind, ForceTerm};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::HeatConductionPhaseChange,
    name: "sph/heatconduction/phasechange",
    script: None,
    coeffs: &["k", "h"],
    every: false,
    kernel: Some(Kernel::Quintic),
    needs: Needs {
        density: true,
        colour: false,
        energy: true,
    },
    doc: "heat conduction with an interface temperature clamp: `k h [TI TJ]`, one of them NULL (quintic)",
    parse,
    force: Some(ForceTerm {
        state: |_, _| [0.0, 0.0],
        pair: super::heatconduction_multiphase::pair,
    }),
    eos: None,
};

fn parse(args: &[Arg], i: u32, j: u32) -> Result<Coeff, ArgError> {
    let (nums, clamp) = match args.len() {
        4 => (&args[..2], clamp(&args[2..], i, j)?),
        _ => (args, None),
    };
    let v = numbers(&STYLE, nums).map_err(|e| match args.len() {
        2 | 4 => e,
        n => count_error(&STYLE, n),
    })?;
    super::heatconduction_multiphase::check(&STYLE, &v)?;
    Ok(Coeff::HeatConductionMultiphase {
        k: v[0],
        h: v[1],
        clamp,
    })
}

/// The clamp of the words TI TJ for the pair (i, j).
fn clamp(w: &[Arg], i: u32, j: u32) -> Result<Option<Clamp>, ArgError> {
    if i == j && i != 0 && (w[0].text != "NULL" || w[1].text != "NULL") {
        // each side of a like pair would clamp the other's colder particle, and the pair's
        // two halves would disagree: energy would not be conserved
        return Err(ArgError {
            arg: 2,
            message: format!(
                "pair_coeff sph/heatconduction/phasechange: a clamp needs two different types (got {i} {i})"
            ),
            invalid: None,
        });
    }
    let num = |q: usize| {
        w[q].number.ok_or_else(|| ArgError {
            arg: 2 + q as isize,
            message: format!(
                "pair_coeff: expected a number or NULL, found '{}'",
                w[q].text
            ),
            invalid: None,
        })
    };
    Ok(match (w[0].text, w[1].text) {
        ("NULL", "NULL") => None,
        (_, "NULL") => Some(Clamp {
            kind: i,
            tc: num(0)?,
        }),
        ("NULL", _) => Some(Clamp {
            kind: j,
            tc: num(1)?,
        }),
        _ => {
            return Err(ArgError {
                arg: 2,
                message:
                    "pair_coeff sph/heatconduction/phasechange: exactly one of TI TJ must be NULL"
                        .into(),
                invalid: None,
            })
        }
    })
}

/// The temperatures `(T_i, T_j)` of a pair under clamp `c`: the clamped type, when it is the
/// colder side (heat flows into it), is computed at `T_c`.
#[inline(always)]
pub fn clamped(c: Clamp, mut t_i: f64, mut t_j: f64, kind_i: u32, kind_j: u32) -> (f64, f64) {
    if kind_i == c.kind && t_i < t_j {
        t_i = c.tc;
    }
    if kind_j == c.kind && t_j < t_i {
        t_j = c.tc;
    }
    (t_i, t_j)
}
