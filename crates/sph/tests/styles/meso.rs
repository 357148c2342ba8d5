//! `sph/taitwater`, `sph/taitwater/morris` and `sph/lj`: the Lucy-kernel styles of the
//! original `meso` package (reference-physics.md §3.1, §3.2, §3.5).

use super::hand::*;
use super::want_virial::WantVirial;
use super::*;

/// Per-type EOS of the two-type Tait configurations: (ρ₀, c₀, mass).
const TAIT_TYPES: [(f64, f64, f64); 2] = [(1000.0, 10.0, 2.0e-3), (900.0, 14.0, 1.5e-3)];

/// Per-pair (α or μ, h) of the Tait configurations: (1,1), (1,2), (2,2).
const TAIT_PAIRS: [(f64, f64); 3] = [(0.8, 0.1), (1.3, 0.085), (0.6, 0.07)];

fn tait_pair(a: u32, b: u32) -> Option<(f64, f64)> {
    Some(TAIT_PAIRS[(a + b - 2) as usize])
}

const TAIT_MASSES: [f64; 2] = [TAIT_TYPES[0].2, TAIT_TYPES[1].2];

/// Four particles, types 1 1 2 2: a, b, c interact pairwise (a–b by the (1,1) cutoff, a–c
/// and b–c by (1,2)); d lies between h₁₂ and h₁₁ from a, so it would interact only under
/// the wrong cutoff, and beyond h₂₂ from c. a–b and b–c approach, a–c recedes (Monaghan's Π
/// on and off). Densities off ρ₀, so every pressure is nonzero.
fn tait_config(dim: usize) -> Vec<Part> {
    let mk = |x: [f64; 3], v: [f64; 3], kind: u32, rho: f64| Part {
        x: DVec3::splat(0.5) + planar(dim, DVec3::from_array(x)),
        v: planar(dim, DVec3::from_array(v)),
        kind,
        m: TAIT_TYPES[kind as usize - 1].2,
        rho,
        e: 0.0,
        cv: 1.0,
    };
    let parts = vec![
        mk([0.0, 0.0, 0.0], [0.3, 0.1, -0.05], 1, 1003.0),
        mk([0.06, 0.02, 0.01], [-0.2, 0.05, 0.1], 1, 995.0),
        mk([0.02, -0.05, 0.03], [0.5, -0.2, 0.05], 2, 905.0),
        mk([-0.09, 0.0, 0.0], [0.1, 0.0, 0.2], 2, 898.0),
    ];
    let dist = |i: usize, j: usize| (parts[i].x - parts[j].x).length();
    let (h11, h12, h22) = (TAIT_PAIRS[0].1, TAIT_PAIRS[1].1, TAIT_PAIRS[2].1);
    assert!(dist(0, 1) < h11 && dist(0, 2) < h12 && dist(1, 2) < h12);
    assert!(dist(0, 3) > h12 && dist(0, 3) < h11 && dist(2, 3) > h22 && dist(1, 3) > h12);
    assert!(approaching(&parts, 0, 1) && approaching(&parts, 1, 2));
    assert!(!approaching(&parts, 0, 2));
    parts
}

/// The Tait force field of `kind` over the pairs (1,1), (1,2), (2,2) with cutoffs × `hs`;
/// each line carries the ρ₀, c₀ of its type I.
fn tait_field(dim: usize, kind: StyleKind, hs: f64) -> ForceField {
    let mut ff = field(dim, 2, kind);
    for (i, j) in [(1, 1), (1, 2), (2, 2)] {
        let (rho0, c0, _) = TAIT_TYPES[i as usize - 1];
        let (a, h) = tait_pair(i, j).unwrap();
        let h = h * hs;
        let c = match kind {
            StyleKind::TaitWater => Coeff::TaitWater {
                rho0,
                c0,
                alpha: a,
                h,
            },
            _ => Coeff::TaitWaterMorris { rho0, c0, mu: a, h },
        };
        ff.set_coeff(kind, i, j, c).unwrap();
    }
    ff
}

/// (P/ρ², c) of each particle from its own type's Tait EOS.
fn tait_states(parts: &[Part]) -> Vec<(f64, f64)> {
    parts
        .iter()
        .map(|p| {
            let (rho0, c0, _) = TAIT_TYPES[p.kind as usize - 1];
            (tait_pressure(p.rho, rho0, c0) / (p.rho * p.rho), c0)
        })
        .collect()
}

fn viscosity_of(kind: StyleKind) -> Viscosity {
    if kind == StyleKind::TaitWater {
        Viscosity::Monaghan
    } else {
        Viscosity::Morris
    }
}

/// `sph/taitwater` (§3.1) and `sph/taitwater/morris` (§3.2), 2-D and 3-D, on the four-particle
/// configuration. taitwater: f_i = −Σ m_i m_j (P_i/ρ_i² + P_j/ρ_j² + Π_ij)∇_iW_ij,
/// dρ_i/dt = Σ m_j ṽ_ij·∇_iW_ij, de_i/dt = ½Σ m_i m_j(…)ṽ_ij·∇_iW_ij, Monaghan's Π on
/// approaching pairs only; morris: Π replaced by the laminar force m_i m_j 2μ/(ρ_iρ_j) F ṽ_ij
/// and its heating −½ m_i m_j 2μ/(ρ_iρ_j) F |ṽ_ij|² in de of both particles. Lucy kernel,
/// per-type ρ₀, c₀ and mass, per-pair α/μ and h (strict r < h). Tolerance 1e−12 relative
/// (module note); d must get exactly zero.
#[test]
fn tait_styles_match_hand_sums() {
    for kind in [StyleKind::TaitWater, StyleKind::TaitWaterMorris] {
        for dim in [2, 3] {
            let parts = tait_config(dim);
            let states = tait_states(&parts);
            let visc = viscosity_of(kind);
            let want = meso_sums(dim, f64::INFINITY, &parts, &states, &tait_pair, visc);
            let ff = tait_field(dim, kind, 1.0);
            let mut sim = simulation(dim, 1.0, 2, &parts, ff, Some(&TAIT_MASSES));
            let got = rates_of(&mut sim);
            let what = format!("{} {dim}-D", kind.name());
            assert_rates(&what, &got, &want, true, &[0, 1, 2]);
            assert_eq!(got[3], Rates::default(), "{what}: d is beyond every cutoff");
        }
    }
}

/// The pair virial as LAMMPS sums it (Σ f·r over owned and ghost particles after the pair
/// styles, newton on, its default), `W = Σ_pairs r_ij ⊗ f_ij` (diagonal) of the whole pair
/// force (Morris's laminar viscosity included), against the hand sums on the four-particle
/// configuration, 2-D and 3-D, to 1e−12 relative per component (module note). Asked for or
/// not, the run's forces are the same bits.
#[test]
fn tait_styles_virial_matches_hand_sums() {
    for kind in [StyleKind::TaitWater, StyleKind::TaitWaterMorris] {
        for dim in [2, 3] {
            let parts = tait_config(dim);
            let states = tait_states(&parts);
            let want = meso_sums(
                dim,
                f64::INFINITY,
                &parts,
                &states,
                &tait_pair,
                viscosity_of(kind),
            );
            let mut sim = simulation(
                dim,
                1.0,
                2,
                &parts,
                tait_field(dim, kind, 1.0),
                Some(&TAIT_MASSES),
            );
            sim.run(0, &mut WantVirial).unwrap();
            let (step, got) = sim.virial().expect("asked for");
            assert_eq!(step, 0);
            for a in 0..dim {
                assert!(want.virial[a] != 0.0);
                assert!(
                    within(got[a], want.virial[a], want.virial[a].abs()),
                    "{} {dim}-D W[{a}]: {} against {}",
                    kind.name(),
                    got[a],
                    want.virial[a]
                );
            }
            let with = sim.particles.f.clone();
            let mut plain = simulation(
                dim,
                1.0,
                2,
                &parts,
                tait_field(dim, kind, 1.0),
                Some(&TAIT_MASSES),
            );
            plain.run(0, &mut NoHooks).unwrap();
            assert!(plain.virial().is_none());
            assert_eq!(plain.particles.f, with);
        }
    }
}

/// Per-type EOS parameters belong to type I of a `pair_coeff I J` line, and the last line
/// naming a type as I wins (reference-physics.md §3, common rules; `ForceField::set_coeff`):
/// lines (1,1) ρ₀ = 1000, c₀ = 10, (2,2) ρ₀ = 900, c₀ = 14, then (1,2) ρ₀ = 1050, c₀ = 20 →
/// type 1 uses 1050, 20 and type 2 keeps 900, 14. Two approaching particles (c enters through
/// Π), `sph/taitwater`, 2-D, to 1e−12 relative; the hand sums with type 1's first values
/// differ at O(1), so the check discriminates.
#[test]
fn tait_per_type_parameters_follow_the_last_line_naming_the_type_first() {
    let dim = 2;
    let mk = |x: [f64; 3], v: [f64; 3], kind: u32, rho: f64| Part {
        x: DVec3::from_array(x),
        v: DVec3::from_array(v),
        kind,
        m: 1.0e-3,
        rho,
        e: 0.0,
        cv: 1.0,
    };
    let parts = [
        mk([0.5, 0.5, 0.0], [0.4, 0.0, 0.0], 1, 1010.0),
        mk([0.56, 0.52, 0.0], [-0.3, 0.1, 0.0], 2, 905.0),
    ];
    assert!(approaching(&parts, 0, 1));
    let h = 0.1;
    let line = |rho0, c0| Coeff::TaitWater {
        rho0,
        c0,
        alpha: 1.0,
        h,
    };
    let mut ff = field(dim, 2, StyleKind::TaitWater);
    for (i, j, rho0, c0) in [
        (1, 1, 1000.0, 10.0),
        (2, 2, 900.0, 14.0),
        (1, 2, 1050.0, 20.0),
    ] {
        ff.set_coeff(StyleKind::TaitWater, i, j, line(rho0, c0))
            .unwrap();
    }
    let mut sim = simulation(dim, 1.0, 2, &parts, ff, Some(&[1.0e-3, 1.0e-3]));
    let got = rates_of(&mut sim);
    let hand = |type1: (f64, f64)| {
        let states: Vec<(f64, f64)> = parts
            .iter()
            .map(|p| {
                let (rho0, c0) = if p.kind == 1 { type1 } else { (900.0, 14.0) };
                (tait_pressure(p.rho, rho0, c0) / (p.rho * p.rho), c0)
            })
            .collect();
        let pair = |_: u32, _: u32| Some((1.0, h));
        meso_sums(
            dim,
            f64::INFINITY,
            &parts,
            &states,
            &pair,
            Viscosity::Monaghan,
        )
    };
    assert_rates("last line wins", &got, &hand((1050.0, 20.0)), true, &[0, 1]);
    let first = hand((1000.0, 10.0)).rates[0].f;
    assert!((got[0].f - first).length() > 0.1 * first.length());
}

/// Σ f = 0 (momentum) and Σ (de_i + ṽ_i·f_i) = 0 (total energy Σe + ½Σmv², at ṽ = v) of the
/// engine's rates, each to 1e−13 of the summed magnitudes of its terms.
fn assert_meso_conservation(what: &str, parts: &[Part], got: &[Rates]) {
    let sum_f: DVec3 = got.iter().map(|r| r.f).sum();
    let scale_f: f64 = got.iter().map(|r| r.f.length()).sum();
    let power: Vec<f64> = parts.iter().zip(got).map(|(p, r)| p.v.dot(r.f)).collect();
    let energy: f64 = got.iter().map(|r| r.de).sum::<f64>() + power.iter().sum::<f64>();
    let scale_e: f64 =
        got.iter().map(|r| r.de.abs()).sum::<f64>() + power.iter().map(|p| p.abs()).sum::<f64>();
    println!(
        "{what}: |Σf| = {:.2e} of {scale_f:.2e}, |Σ(de + v·f)| = {:.2e} of {scale_e:.2e}",
        sum_f.length(),
        energy.abs()
    );
    assert!(scale_f > 0.0 && scale_e > 0.0, "{what}: nothing happened");
    assert!(sum_f.length() < 1e-13 * scale_f, "{what}: Σf = {sum_f:?}");
    assert!(
        energy.abs() < 1e-13 * scale_e,
        "{what}: Σ(de + v·f) = {energy}"
    );
}

/// Conservation by `sph/taitwater` and `sph/taitwater/morris` on a random cloud of 30
/// particles in a periodic unit cube (2-D and 3-D, two types, unequal masses, ρ within ±4 %
/// of ρ₀, cutoffs ×3 in 2-D and ×4.5 in 3-D: ≈ 8–11 neighbours, all below half the box).
/// Every pair term is antisymmetric, so Σ f = 0; and the energy increments are built so that
/// d/dt(Σe + ½Σmv²) = Σ de_i + Σ ṽ_i·f_i = 0 at ṽ = v (pressure work and viscous
/// dissipation go into e). Tolerance 1e−13 of the summed magnitudes (~300 pair terms
/// cancelling leave ~1e−15). A missing ½ in de or a wrong sign of the viscous heating breaks
/// the second law; the rates also match the hand sums over minimum images (1e−12 of the
/// magnitudes).
#[test]
fn tait_styles_conserve_momentum_and_energy() {
    for kind in [StyleKind::TaitWater, StyleKind::TaitWaterMorris] {
        for dim in [2, 3] {
            let hs = if dim == 2 { 3.0 } else { 4.5 };
            let props = |k: u32, g: &mut Lcg| {
                let (rho0, _, m) = TAIT_TYPES[k as usize - 1];
                (m, rho0 * (1.0 + 0.08 * g.next()), 0.0, 1.0)
            };
            let parts = random_cloud(dim, 30, 1.0, 0.5, 11 + dim as u64, 2, &props);
            let ff = tait_field(dim, kind, hs);
            let mut sim = simulation(dim, 1.0, 2, &parts, ff, Some(&TAIT_MASSES));
            let got = rates_of(&mut sim);
            let pair = |a: u32, b: u32| tait_pair(a, b).map(|(v, h)| (v, h * hs));
            let states = tait_states(&parts);
            let want = meso_sums(dim, 1.0, &parts, &states, &pair, viscosity_of(kind));
            let what = format!("{} cloud {dim}-D", kind.name());
            assert_rates(&what, &got, &want, false, &[]);
            assert_meso_conservation(&what, &parts, &got);
        }
    }
}

/// (P/ρ² + lrc, c) of each particle: the engine adds the long-range correction once per
/// particle (docs/physics.md; the reference adds it once more per neighbour processed, §3.5).
fn lj_states(parts: &[Part], h: f64) -> Vec<(f64, f64)> {
    parts
        .iter()
        .map(|p| {
            let (pr, c) = lj_state(p.rho, p.e / p.cv);
            (pr / (p.rho * p.rho) + lj_lrc(h), c)
        })
        .collect()
}

/// `sph/lj` (§3.5), 2-D and 3-D, three particles of one type (reduced units, mass 1,
/// h = 1.5, α = 0.9; a–b and b–c approach, a–c recedes; T = e/cv from 1.4 to 2.6, ρ from
/// 0.45 to 0.7): the Ree (1980) EOS with T = e/cv, the long-range correction
/// −11.1701(h⁻⁹ − 1.5h⁻³) added to P/ρ² of each particle once (the engine's documented
/// behaviour: the reference's extra lrc per neighbour, ≈ 4.7 against P/ρ² ≈ 5 here, would
/// fail), Monaghan's Π with the EOS sound speeds (asserted real), Lucy kernel. Tolerance 1e−12
/// relative (module note).
#[test]
fn lj_matches_hand_sums() {
    let (alpha, h) = (0.9, 1.5);
    for dim in [2, 3] {
        let mk = |x: [f64; 3], v: [f64; 3], rho: f64, e: f64, cv: f64| Part {
            x: DVec3::splat(2.0) + planar(dim, DVec3::from_array(x)),
            v: planar(dim, DVec3::from_array(v)),
            kind: 1,
            m: 1.0,
            rho,
            e,
            cv,
        };
        let parts = [
            mk([0.0, 0.0, 0.0], [0.3, 0.1, -0.05], 0.62, 3.0, 1.5),
            mk([0.9, 0.3, 0.15], [-0.2, 0.05, 0.1], 0.45, 2.8, 2.0),
            mk([0.3, -0.75, 0.45], [0.5, -0.2, 0.05], 0.7, 3.9, 1.5),
        ];
        assert!(approaching(&parts, 0, 1) && approaching(&parts, 1, 2));
        assert!(!approaching(&parts, 0, 2));
        let states = lj_states(&parts, h);
        assert!(states.iter().all(|s| s.1 > 0.0), "c² > 0: {states:?}");
        let pair = |_: u32, _: u32| Some((alpha, h));
        let want = meso_sums(
            dim,
            f64::INFINITY,
            &parts,
            &states,
            &pair,
            Viscosity::Monaghan,
        );
        let mut ff = field(dim, 1, StyleKind::Lj);
        ff.set_coeff(StyleKind::Lj, 1, 1, Coeff::Lj { alpha, h })
            .unwrap();
        let mut sim = simulation(dim, 4.0, 1, &parts, ff, Some(&[1.0]));
        let got = rates_of(&mut sim);
        assert_rates(&format!("sph/lj {dim}-D"), &got, &want, true, &[0, 1, 2]);
    }
}

/// Conservation by `sph/lj` on a random cloud of 30 particles (periodic box 4 in 2-D, 3 in
/// 3-D, h = 1.2, ρ in [0.4, 0.8], T in [1.2, 2.8], mass 1): Σ f = 0 and
/// Σ de_i + Σ ṽ_i·f_i = 0 to 1e−13 of the summed magnitudes, as for the Tait styles (the
/// long-range correction is part of each particle's P/ρ², so it keeps both laws); the rates
/// match the hand sums to 1e−12 of the magnitudes.
#[test]
fn lj_conserves_momentum_and_energy() {
    let (alpha, h) = (0.9, 1.2);
    for dim in [2, 3] {
        let l = if dim == 2 { 4.0 } else { 3.0 };
        let props = |_: u32, g: &mut Lcg| {
            let cv = 1.5;
            (1.0, 0.6 + 0.4 * g.next(), cv * (2.0 + 1.6 * g.next()), cv)
        };
        let parts = random_cloud(dim, 30, l, 0.5, 5 + dim as u64, 1, &props);
        let mut ff = field(dim, 1, StyleKind::Lj);
        ff.set_coeff(StyleKind::Lj, 1, 1, Coeff::Lj { alpha, h })
            .unwrap();
        let mut sim = simulation(dim, l, 1, &parts, ff, Some(&[1.0]));
        let got = rates_of(&mut sim);
        let pair = |_: u32, _: u32| Some((alpha, h));
        let states = lj_states(&parts, h);
        let want = meso_sums(dim, l, &parts, &states, &pair, Viscosity::Monaghan);
        let what = format!("sph/lj cloud {dim}-D");
        assert_rates(&what, &got, &want, false, &[]);
        assert_meso_conservation(&what, &parts, &got);
    }
}
