//! `sph/heatconduction/multiphase` and `sph/heatconduction/phasechange` (quintic kernel,
//! T = e/cv with e specific; reference-physics.md §3.11, §3.12).

use super::hand::*;
use super::*;

/// Per-pair (k, h) of the conduction configurations: (1,1), (1,2), (2,2).
const HEAT_PAIRS: [(f64, f64); 3] = [(2.0, 1.0), (0.7, 0.9), (0.3, 0.8)];

fn heat_pair(a: u32, b: u32) -> (f64, f64) {
    HEAT_PAIRS[(a + b - 2) as usize]
}

/// Three particles, types 1 2 2 (a liquid and two vapour particles, say), unequal masses,
/// densities and cv, T = e/cv = 2, 0.6, 1.25; every pair within its cutoff at s = 3r/h in
/// (0.6, 2.2), so the first two branches of the quintic are used.
fn heat_config(dim: usize) -> Vec<Part> {
    let mk = |x: [f64; 3], kind: u32, m: f64, rho: f64, t: f64, cv: f64| Part {
        x: DVec3::splat(2.0) + planar(dim, DVec3::from_array(x)),
        v: DVec3::ZERO,
        kind,
        m,
        rho,
        e: t * cv,
        cv,
    };
    let parts = vec![
        mk([0.0, 0.0, 0.0], 1, 2.0, 3.0, 2.0, 4.0),
        mk([0.5, 0.2, 0.1], 2, 0.5, 0.8, 0.6, 1.0),
        mk([0.15, -0.2, 0.2], 2, 0.7, 1.1, 1.25, 1.2),
    ];
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        let h = heat_pair(parts[i].kind, parts[j].kind).1;
        let s = 3.0 * (parts[i].x - parts[j].x).length() / h;
        assert!(s > 0.6 && s < 2.2, "pair {i}-{j}: s = {s}");
    }
    parts
}

/// A clamp per pair line (`None`: the 4-number form).
type ClampOf<'a> = &'a dyn Fn(u32, u32) -> Option<Clamp>;

/// The conduction force field of `kind` over (1,1), (1,2), (2,2), cutoffs × `hs`.
fn heat_field(dim: usize, kind: StyleKind, hs: f64, clamp: ClampOf) -> ForceField {
    let mut ff = field(dim, 2, kind);
    for (i, j) in [(1, 1), (1, 2), (2, 2)] {
        let (k, h) = heat_pair(i, j);
        let c = Coeff::HeatConductionMultiphase {
            k,
            h: h * hs,
            clamp: clamp(i, j),
        };
        ff.set_coeff(kind, i, j, c).unwrap();
    }
    ff
}

/// The hand sums for the same pair table.
fn heat_hand(dim: usize, l: f64, parts: &[Part], hs: f64, clamp: ClampOf) -> Sums {
    let pair = |a: u32, b: u32| {
        let (k, h) = heat_pair(a, b);
        Some((k, h * hs, clamp(a, b).map(|c| (c.kind, c.tc))))
    };
    conduction_sums(dim, l, parts, &pair)
}

fn no_clamp(_: u32, _: u32) -> Option<Clamp> {
    None
}

/// The engine's de/dt, by the fused multiphase passes and by the general passes (forces and
/// dρ/dt must be exactly 0).
fn heat_rates(
    dim: usize,
    l: f64,
    parts: &[Part],
    ff: &ForceField,
) -> [(Vec<f64>, &'static str); 2] {
    [(true, "fused"), (false, "general")].map(|(fused, path)| {
        let mut sim = simulation(dim, l, 2, parts, ff.clone(), None);
        sim.fused_enabled = fused;
        let got = rates_of(&mut sim);
        for r in &got {
            assert_eq!((r.f, r.drho), (DVec3::ZERO, 0.0), "{path}: conduction only");
        }
        (got.iter().map(|r| r.de).collect(), path)
    })
}

/// de/dt against the hand sums: to 1e−12 relative to each (nonzero) value with `relative`,
/// else to 1e−12 of the summed magnitudes of its terms.
fn assert_de(what: &str, got: &[f64], want: &Sums, relative: bool) {
    for (i, (g, w)) in got.iter().zip(&want.rates).enumerate() {
        let scale = if relative {
            assert!(
                w.de != 0.0,
                "{what}: particle {i} has a vanishing hand value"
            );
            w.de.abs()
        } else {
            want.size[i][2]
        };
        assert!(
            within(*g, w.de, scale),
            "{what}: de of {i}: {g} vs {}",
            w.de
        );
    }
}

/// `sph/heatconduction/multiphase` (§3.11), 2-D and 3-D, fused and general passes:
/// de_i/dt = Σ_j m_j 2k_ij (T_i − T_j) F_ij/(ρ_iρ_j) with T = e/cv, quintic kernel, per-pair
/// k and h; against the hand sums to 1e−12 relative (module note). `sph/heatconduction/
/// phasechange` without a clamp (the 4-number `pair_coeff`) gives the same numbers.
#[test]
fn heatconduction_multiphase_matches_hand_sums() {
    for dim in [2, 3] {
        let parts = heat_config(dim);
        let want = heat_hand(dim, f64::INFINITY, &parts, 1.0, &no_clamp);
        for kind in [
            StyleKind::HeatConductionMultiphase,
            StyleKind::HeatConductionPhaseChange,
        ] {
            let ff = heat_field(dim, kind, 1.0, &no_clamp);
            for (got, path) in heat_rates(dim, 4.0, &parts, &ff) {
                assert_de(
                    &format!("{} {dim}-D {path}", kind.name()),
                    &got,
                    &want,
                    true,
                );
            }
        }
    }
}

/// `sph/heatconduction/phasechange` with a clamp (§3.12). First type 2 (the vapour) clamped
/// at T_c = 1.5 on the (1,2) line (`pair_coeff 1 2 k h NULL 1.5`): both vapour particles
/// (T = 0.6, 1.25) are colder than the liquid (T = 2) and are computed at T_c; the
/// vapour–vapour pair has no clamp on its line and conducts on the true temperatures. Then
/// type 1 clamped at T_c = 0.9 (`1 2 k h 0.9 NULL`): the liquid is never colder than a
/// vapour here, so the sums equal the unclamped ones. 2-D and 3-D, fused and general passes,
/// 1e−12 relative; the clamped and unclamped hand sums of the liquid differ at O(1).
#[test]
fn heatconduction_phasechange_clamp_matches_hand_sums() {
    for dim in [2, 3] {
        let parts = heat_config(dim);
        let free = heat_hand(dim, f64::INFINITY, &parts, 1.0, &no_clamp);
        for (ck, tc) in [(2u32, 1.5), (1, 0.9)] {
            let clamp = move |a: u32, b: u32| (a != b).then_some(Clamp { kind: ck, tc });
            let want = heat_hand(dim, f64::INFINITY, &parts, 1.0, &clamp);
            let (w, f) = (want.rates[0].de, free.rates[0].de);
            if ck == 2 {
                assert!((w - f).abs() > 0.1 * f.abs(), "the clamp must matter");
            } else {
                assert_eq!(want.rates, free.rates, "a hotter liquid is never clamped");
            }
            let ff = heat_field(dim, StyleKind::HeatConductionPhaseChange, 1.0, &clamp);
            for (got, path) in heat_rates(dim, 4.0, &parts, &ff) {
                let what = format!("phasechange, type {ck} clamped, {dim}-D {path}");
                assert_de(&what, &got, &want, true);
            }
        }
    }
}

/// Σ m_i de_i and Σ |m_i de_i|.
fn energy_rate(parts: &[Part], de: &[f64]) -> (f64, f64) {
    let terms: Vec<f64> = parts.iter().zip(de).map(|(p, d)| p.m * d).collect();
    (terms.iter().sum(), terms.iter().map(|t| t.abs()).sum())
}

/// Conservation by conduction: e is specific, so the total energy is Σ m_i e_i, and each pair
/// adds m_j δ to de_i and −m_i δ to de_j: Σ m_i de_i = 0. This holds with the clamp too: it
/// replaces the pair's temperatures before δ is formed, the same for both particles, so the
/// flux stays antisymmetric — it conserves energy, not the direction of heat flow (next
/// test). Random cloud of 30 particles, two types (periodic box 4 in 2-D, 3 in 3-D, cutoffs
/// × 1.4, masses and ρ in [0.5, 1.5], cv in [1, 2], T in [0.5, 2.5]), without a clamp and with
/// type 2 clamped at T_c = 1.8 on the (1,2) line; fused and general passes. Tolerance 1e−13 of
/// Σ|m_i de_i| (round-off of ~300 terms). Σ de_i itself is not conserved (unequal masses) and
/// is asserted far from 0, so a swapped m_i/m_j (which would conserve Σ de) fails; the rates
/// match the hand sums to 1e−12 of the magnitudes.
#[test]
fn heat_conduction_conserves_mass_weighted_energy() {
    for dim in [2, 3] {
        let l = if dim == 2 { 4.0 } else { 3.0 };
        let props = |_: u32, g: &mut Lcg| {
            let cv = 1.5 + g.next();
            (
                1.0 + g.next(),
                1.0 + g.next(),
                cv * (1.5 + 2.0 * g.next()),
                cv,
            )
        };
        let parts = random_cloud(dim, 30, l, 0.0, 21 + dim as u64, 2, &props);
        for (kind, tc) in [
            (StyleKind::HeatConductionMultiphase, None),
            (StyleKind::HeatConductionPhaseChange, Some(1.8)),
        ] {
            let clamp = move |a: u32, b: u32| tc.filter(|_| a != b).map(|tc| Clamp { kind: 2, tc });
            let ff = heat_field(dim, kind, 1.4, &clamp);
            let want = heat_hand(dim, l, &parts, 1.4, &clamp);
            for (got, path) in heat_rates(dim, l, &parts, &ff) {
                let what = format!("{} cloud {dim}-D {path}", kind.name());
                assert_de(&what, &got, &want, false);
                let (sum, scale) = energy_rate(&parts, &got);
                let plain: f64 = got.iter().sum();
                let plain_scale: f64 = got.iter().map(|d| d.abs()).sum();
                println!("{what}: Σ m de = {sum:.2e} of {scale:.2e}; Σ de = {plain:.2e}");
                assert!(
                    scale > 0.0 && sum.abs() < 1e-13 * scale,
                    "{what}: Σ m de = {sum}"
                );
                assert!(plain.abs() > 1e-3 * plain_scale, "{what}: Σ de ≈ 0");
            }
        }
    }
}

/// What the clamp does not conserve: the direction of heat flow. A liquid particle at T = 1
/// next to a vapour particle at T = 0.5 clamped at T_c = 1.5 (above the liquid): the vapour
/// is computed as if at 1.5, so heat flows from the colder vapour into the hotter liquid
/// (de_vapour < 0 < de_liquid), against the second law — while Σ m de = 0 still holds. One
/// pair, 3-D, fused and general passes, to 1e−12 relative against δ = 2k(T_l − T_c)F/(ρ_lρ_v).
#[test]
fn phasechange_clamp_can_drive_heat_from_cold_to_hot() {
    let dim = 3;
    let (k, h, tc) = (1.0, 1.0, 1.5);
    let liquid = Part {
        x: DVec3::new(2.0, 2.0, 2.0),
        v: DVec3::ZERO,
        kind: 1,
        m: 2.0,
        rho: 1.5,
        e: 3.0,
        cv: 3.0,
    };
    let vapour = Part {
        x: DVec3::new(2.4, 2.1, 2.0),
        kind: 2,
        m: 0.5,
        rho: 0.4,
        e: 0.5,
        cv: 1.0,
        ..liquid
    };
    let parts = [liquid, vapour];
    let mut ff = field(dim, 2, StyleKind::HeatConductionPhaseChange);
    let clamp = Some(Clamp { kind: 2, tc });
    let c = Coeff::HeatConductionMultiphase { k, h, clamp };
    ff.set_coeff(StyleKind::HeatConductionPhaseChange, 1, 2, c)
        .unwrap();
    let r = (liquid.x - vapour.x).length();
    let delta = 2.0 * k * (1.0 - tc) * quintic_f(dim, r, h) / (liquid.rho * vapour.rho);
    let mut want = Sums {
        rates: vec![Rates::default(); 2],
        size: vec![[0.0; 3]; 2],
        virial: DVec3::ZERO,
    };
    want.rates[0].de = vapour.m * delta;
    want.rates[1].de = -liquid.m * delta;
    for (got, path) in heat_rates(dim, 4.0, &parts, &ff) {
        assert_de(&format!("cold to hot, {path}"), &got, &want, true);
        assert!(
            got[1] < 0.0 && got[0] > 0.0,
            "{path}: heat flows cold → hot"
        );
        let (sum, scale) = energy_rate(&parts, &got);
        assert!(sum.abs() < 1e-15 * scale, "{path}: Σ m de = {sum}");
    }
}

/// A clamp on a like pair (`pair_coeff 2 2 k h 1.5 NULL`): law Σ m de = 0 for two type-2
/// particles at T = 1 and 1.2 below T_c = 1.5, to 1e−15 of the magnitudes, or the line is
/// rejected (what the engine does). The pair is evaluated from both sides, `(i, j)` and
/// `(j, i)`, and the clamp tests i first, then j: from the
/// colder side both temperatures become T_c (δ = 0), from the hotter side only the colder one
/// does (δ ≠ 0), so one particle gains energy that the other does not lose. (The reference
/// evaluates the pair once, so it conserves, but its result depends on the neighbour order.)
#[test]
fn phasechange_clamp_on_a_like_pair_conserves_or_is_rejected() {
    let dim = 3;
    let mk = |x: f64, t: f64| Part {
        x: DVec3::new(x, 2.0, 2.0),
        v: DVec3::ZERO,
        kind: 2,
        m: 1.0,
        rho: 1.0,
        e: t,
        cv: 1.0,
    };
    let parts = [mk(2.0, 1.0), mk(2.4, 1.2)];
    let mut ff = field(dim, 2, StyleKind::HeatConductionPhaseChange);
    let clamp = Some(Clamp { kind: 2, tc: 1.5 });
    let c = Coeff::HeatConductionMultiphase {
        k: 1.0,
        h: 1.0,
        clamp,
    };
    if ff
        .set_coeff(StyleKind::HeatConductionPhaseChange, 2, 2, c)
        .is_err()
    {
        return;
    }
    for (got, path) in heat_rates(dim, 4.0, &parts, &ff) {
        let (sum, scale) = energy_rate(&parts, &got);
        assert!(scale > 0.0, "{path}: no flux at all");
        assert!(
            sum.abs() < 1e-15 * scale,
            "{path}: Σ m de = {sum}, rates {got:?}"
        );
    }
}
