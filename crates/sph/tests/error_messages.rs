//! The typed set-up errors print the words users have always seen (the host adds
//! `FILE:LINE:COL: error:` and its tests check the text).

use sph::SphError;

#[test]
fn set_up_errors_keep_their_words() {
    let cases: Vec<(SphError, &str)> = vec![
        (SphError::NoTypes, "the box needs at least one atom type"),
        (
            SphError::EmptyBoxAxis {
                axis: 1,
                lo: 2.0,
                hi: 0.5,
            },
            "box axis 1 has lo 2 ≥ hi 0.5",
        ),
        (
            SphError::MissingTypeMass { kind: 3 },
            "no mass set for type 3 (atom_style meso takes masses per type: `mass 3 VALUE`)",
        ),
        (
            SphError::BadDensity {
                id: 7,
                kind: 2,
                rho: 0.0,
            },
            "particle 7 (type 2) has density 0: its pair styles divide by ρ (`set ... meso_rho VALUE`)",
        ),
        (
            SphError::TooManyGroups {
                name: "g".into(),
                max: 32,
            },
            "cannot create group 'g': 32 groups exist already",
        ),
        (SphError::DeleteGroupAll, "cannot delete group 'all'"),
        (
            SphError::UnknownGroup { name: "w".into() },
            "group 'w' does not exist",
        ),
        (
            SphError::ContactAngleTypes {
                phase: 1,
                wall: 2,
                against: 1,
            },
            "sph/contactangle needs three different types (phase 1, wall 2, against 1)",
        ),
        (
            SphError::DuplicateStyle {
                style: "sph/rhosum",
            },
            "pair style sph/rhosum is listed twice on the pair_style line",
        ),
        (
            SphError::ExclusiveStyles {
                first: "sph/surfacetension",
                second: "sph/surfacetension/reference",
            },
            "sph/surfacetension and sph/surfacetension/reference cannot be combined",
        ),
        (
            SphError::TooManyTypes {
                style: "sph/surfacetension",
                max: 7,
                ntypes: 9,
            },
            "sph/surfacetension supports at most 7 atom types (the box has 9)",
        ),
        (
            SphError::StyleNotListed {
                style: "sph/lj",
            },
            "pair_coeff names style sph/lj which is not on the pair_style line",
        ),
        (
            SphError::ClampLikePair {
                style: "sph/heatconduction/phasechange",
                i: 2,
                j: 2,
            },
            "sph/heatconduction/phasechange: a clamp needs two different types (got 2 2)",
        ),
        (
            SphError::ClampTypeNotInPair { kind: 3, i: 1, j: 2 },
            "clamped type 3 is neither 1 nor 2",
        ),
        (
            SphError::CoeffCount {
                style: "sph/idealgas",
                names: &["alpha", "h"],
                got: 3,
            },
            "pair_coeff for sph/idealgas takes 2 numbers (alpha h), got 3",
        ),
        (
            SphError::CoeffStyleMismatch {
                style: "sph/lj",
                coeffs: "HeatConduction { d: 1.0, h: 0.1 }".into(),
            },
            "coefficients HeatConduction { d: 1.0, h: 0.1 } do not belong to pair style sph/lj",
        ),
        (
            SphError::BadCoefficient {
                message: "pair_coeff sph/x: bad".into(),
            },
            "pair_coeff sph/x: bad",
        ),
        (
            SphError::PhaseChangeTypeMass { fix: "pc".into() },
            "fix pc: phase_change needs per-particle masses (atom_style meso/multiphase)",
        ),
        (
            SphError::PhaseChangeType {
                fix: "pc".into(),
                what: "to_type",
                kind: 4,
                ntypes: 3,
            },
            "fix pc: phase_change to_type 4 is outside the box's types 1..=3",
        ),
        (
            SphError::PhaseChangeCutoff {
                fix: "pc".into(),
                cutoff: 0.2,
                max: 0.1,
            },
            "fix pc: phase_change cutoff 0.2 exceeds the largest pair cutoff 0.1 (its neighbours come from the pair list)",
        ),
    ];
    for (e, text) in cases {
        assert_eq!(e.to_string(), text, "{e:?}");
    }
}
