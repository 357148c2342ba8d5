//! The pair styles that no flow test runs (`sph/taitwater`, `sph/taitwater/morris`, `sph/lj`,
//! `sph/heatconduction/multiphase`, `sph/heatconduction/phasechange`) against pair sums
//! computed by hand from the equations of reference-physics.md §3 and the kernels of §1
//! (`styles/hand.rs`, written independently of the engine: its own kernels, equations of
//! state and the reference's half-list loop), plus conservation laws on random clouds
//! (`styles/meso.rs`, `styles/heat.rs`).
//!
//! Tolerance of the hand configurations: 1e−12 relative to each value. The engine and the
//! hand sums evaluate the same formulas in another order (another factoring of the kernels,
//! another association of the sums), a few ulps per term; the configurations are chosen so
//! that no checked value is a near-cancellation of its terms (each is asserted nonzero, the
//! largest observed difference is 2e−14), and the quintic distances keep s = 3r/h ≤ 2.2,
//! where its expanded polynomial loses at most ~100 ulps. On the random clouds, where some
//! sums do nearly cancel, the same 1e−12 is taken of the sum of the magnitudes of the terms.
//! A wrong sign, a missing ½ or 2, a swapped m_i/m_j, a wrong cutoff or kernel changes the
//! values at O(1).

#[path = "styles/hand.rs"]
mod hand;
#[path = "styles/heat.rs"]
mod heat;
#[path = "styles/meso.rs"]
mod meso;
#[path = "support/want_virial.rs"]
mod want_virial;

use hand::{Part, Rates, Sums};
use sph::*;

/// A periodic cube `[0, l]^d` (a thin slab in z for 2-D) holding `parts` (ids 1, 2, … in
/// order), with `fix meso` on all so that the set-up sets ṽ = v. `type_mass`: per-type masses
/// (`atom_style meso`), or per-particle masses when `None`.
fn simulation(
    dim: usize,
    l: f64,
    ntypes: u32,
    parts: &[Part],
    ff: ForceField,
    type_mass: Option<&[f64]>,
) -> Simulation {
    let hi = DVec3::new(l, l, if dim == 3 { l } else { 1e-3 });
    let lo = if dim == 3 {
        DVec3::ZERO
    } else {
        DVec3::new(0.0, 0.0, -1e-3)
    };
    let domain = Domain::new(dim, lo, hi, [Boundary::Periodic; 3]);
    let mut sim = Simulation::new(domain, ntypes, type_mass.is_some()).unwrap();
    for (k, &m) in type_mass.unwrap_or(&[]).iter().enumerate() {
        sim.type_mass[k + 1] = Some(m);
    }
    for (n, p) in parts.iter().enumerate() {
        let mut q = ParticleInit::new(p.x, p.kind, n as u64 + 1);
        q.v = p.v;
        q.mass = p.m;
        q.rho = p.rho;
        q.e = p.e;
        q.cv = p.cv;
        sim.add_particle(q).unwrap();
    }
    sim.forcefield = Some(ff);
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim
}

/// The set-up force evaluation (`run 0`): the rates of every particle, in id order (the
/// set-up may sort the particles by cell).
fn rates_of(sim: &mut Simulation) -> Vec<Rates> {
    sim.run(0, &mut NoHooks).unwrap();
    let p = &sim.particles;
    let mut out = vec![Rates::default(); p.n_local()];
    for i in 0..p.n_local() {
        out[p.id[i] as usize - 1] = Rates {
            f: p.f[i],
            drho: p.drho[i],
            de: p.de[i],
        };
    }
    out
}

/// A force field of one style.
fn field(dim: usize, ntypes: usize, kind: StyleKind) -> ForceField {
    ForceField::new(dim, ntypes, &[StyleEntry { kind, every: 0 }]).unwrap()
}

/// |got − want| ≤ 1e−12 · scale.
fn within(got: f64, want: f64, scale: f64) -> bool {
    (got - want).abs() <= 1e-12 * scale
}

/// The engine's rates against the hand sums, to 1e−12 relative to each value (`relative`:
/// a zero hand value must then be exactly zero) or else to 1e−12 of the summed magnitudes of
/// its terms. `nonzero` lists the particles whose force, dρ/dt and de/dt must all be nonzero
/// for the check to mean something.
fn assert_rates(what: &str, got: &[Rates], want: &Sums, relative: bool, nonzero: &[usize]) {
    for &i in nonzero {
        let w = want.rates[i];
        assert!(
            w.f.length() > 0.0 && w.drho != 0.0 && w.de != 0.0,
            "{what}: particle {i} has a vanishing hand value {w:?}"
        );
    }
    for (i, (g, w)) in got.iter().zip(&want.rates).enumerate() {
        let s = if relative {
            [w.f.length(), w.drho.abs(), w.de.abs()]
        } else {
            want.size[i]
        };
        let ok = (g.f - w.f).length() <= 1e-12 * s[0]
            && within(g.drho, w.drho, s[1])
            && within(g.de, w.de, s[2]);
        assert!(ok, "{what}: particle {i}: engine {g:?}, hand {w:?}");
    }
}
