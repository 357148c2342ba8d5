//! `fix phase_change` (reference-physics.md §4.5): its parameters, the choices where this
//! engine departs from the reference (each selectable), its saved state and its random
//! streams. The event loop itself runs inside the step (`simulation::phase_change`).
//!
//! Two models:
//! - **split** (the reference's): a vapour particle (`to_type`) at or above `Tc` next to
//!   liquid (`from_type`) splits with probability `prob` (or `(e − cv·Tc)/Hwv·dt·rate`): a new
//!   vapour particle of mass `m_new` appears beside it, the mass is taken from the liquid
//!   neighbours, momentum is conserved and the latent heat `Hwv·m_new` is charged to the
//!   parent's energy;
//! - **latent** (deterministic): a liquid particle next to vapour changes type in place when
//!   the energy it holds above saturation, `e − cv·Tc` per unit mass, reaches `Hwv`; it keeps
//!   its mass and momentum, `e −= Hwv` and it takes the heat capacity of its nearest vapour
//!   neighbour. No particle is created and no random number is drawn;
//! - **enthalpy** (deterministic, `model enthalpy`): `latent` with the latent heat absorbed
//!   at the saturation temperature. A liquid particle next to vapour whose enthalpy
//!   `H = e + held/m` lies in `[cv·Tc, cv·Tc + Hwv)` is held at `e = cv·Tc` and the heat
//!   above it, `m(H − cv·Tc)`, is kept by the fix ([`PhaseChangeState::held`]); it changes
//!   type when `H` reaches `cv·Tc + Hwv`, with `e = H − Hwv`. Conduction thus sees the
//!   interface at `Tc` (in `latent` it rises to `Tc + Hwv/cv` first, an overshoot as large
//!   as the superheat when the Jakob number is near 1).

/// How donors of mass are weighted (split model).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Weights {
    /// `W(r/cutoff)`: the quintic kernel of support `cutoff` (default).
    Kernel,
    /// `W(r·cutoff)` with unit support, as the reference writes it (`weights reference`):
    /// with `cutoff ≪ 1` nearly uniform, and donors beyond the cutoff still weigh.
    Reference,
}

/// Which random numbers decide the events and place the new particles (split model).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stream {
    /// One counter-based stream keyed by (seed, step, particle id, draw): the same numbers
    /// whatever the thread count, the particle order or the process layout (default).
    Counter,
    /// The reference's Park–Miller generator, drawn in particle order (`random park`); its
    /// position is [`PhaseChangeState::park`].
    Park,
}

/// How the latent heat is charged to the parent and the new particle (split model).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Split {
    /// Both get `e = (m_i e_i − Hwv m_new)/(m_i + m_new)`: energy conserved for any masses
    /// (default; the reference's value when `m_i = m_new`).
    Conserving,
    /// Both get `e = ½(e_i − Hwv)` as in the reference (`split half`).
    Half,
}

/// What happens when a vapour particle would split but no liquid neighbour weighs more
/// than `m_new/2` (the reference divides by zero there).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoDonor {
    /// The event is skipped (default).
    Skip,
    /// The run stops with an error naming the particle (`nodonor error`).
    Error,
}

/// When an event happens.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Chance {
    /// `prob P`: probability `P` per candidate and fix step, for `T > Tt`.
    Prob(f64),
    /// `ENERGY rate`: probability `(e − cv·Tc)/Hwv · dt · rate`.
    Energy(f64),
}

/// Which model runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Model {
    /// The reference's probabilistic splitting of vapour particles.
    Split,
    /// The deterministic in-place change of liquid particles (`model latent`).
    Latent,
    /// `Latent` with the interface held at `Tc` while it absorbs the latent heat (`model
    /// enthalpy`).
    Enthalpy,
}

/// The state of the fix that a restart must keep (plain fields, saved as they are).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PhaseChangeState {
    /// The next step on which the fix acts (`None` until it is added to a simulation: the
    /// step after the one it was defined at, as in the reference).
    pub next_step: Option<u64>,
    /// The Park–Miller seed (the position of the reference's stream; `random park` only).
    pub park: i64,
    /// Events so far (new particles for the split model, changed ones for latent).
    pub events: u64,
    /// Vapour mass created so far.
    pub mass_created: f64,
    /// Latent heat charged so far, `Σ Hwv·Δm` (the energy books: Σ m e + Σ ½ m v² + this
    /// is constant when no heat enters).
    pub latent: f64,
    /// `model enthalpy`: the heat held by interface particles above `cv·Tc` (energy, not per
    /// unit mass), by particle id; the energy books add [`Self::held_total`].
    pub held: std::collections::BTreeMap<u64, f64>,
}

impl PhaseChangeState {
    /// The heat the fix holds for its interface particles (`model enthalpy`; zero otherwise).
    pub fn held_total(&self) -> f64 {
        self.held.values().sum()
    }
}

/// `fix ID group phase_change Tc Tt Hwv dr m_new cutoff from_type to_type N seed
/// {prob P | ENERGY rate} region RID [attempt n] [units box] [model split|latent|enthalpy]
/// [weights kernel|reference] [random counter|park] [split conserving|half]
/// [nodonor skip|error] [capillary d0] [front φ]`.
#[derive(Clone, Debug, PartialEq)]
pub struct PhaseChange {
    /// Saturation temperature: candidates have `T ≥ Tc`.
    pub tc: f64,
    /// Threshold temperature of `prob` mode: events need `T > Tt`.
    pub tt: f64,
    /// Latent heat per unit mass.
    pub hwv: f64,
    /// First distance of a new particle from its parent.
    pub dr: f64,
    /// Mass of a new particle.
    pub m_new: f64,
    /// Radius within which a donor (or, for `latent`, a vapour neighbour) must lie.
    pub cutoff: f64,
    /// The phase that gives mass (liquid).
    pub from_type: u32,
    /// The phase that is created (vapour).
    pub to_type: u32,
    /// Acts every this many steps.
    pub every: u64,
    /// Seed (positive).
    pub seed: i64,
    /// When an event happens.
    pub chance: Chance,
    /// Placement tries along the interface (then as many random offsets).
    pub attempts: u32,
    /// The model.
    pub model: Model,
    /// Donor weights.
    pub weights: Weights,
    /// Random numbers.
    pub stream: Stream,
    /// Latent-heat split.
    pub split: Split,
    /// No heavy donor.
    pub nodonor: NoDonor,
    /// `model enthalpy`: the capillary length d0 of the interface temperature (0: `Tc`).
    pub capillary: f64,
    /// `model enthalpy`: the least vapour fraction of a new interface particle (0: any).
    pub front: f64,
    /// What the fix has done and where its stream stands.
    pub state: PhaseChangeState,
}

impl PhaseChange {
    /// The fix between types `from_type` → `to_type` with this engine's defaults: split
    /// model, kernel donor weights, counter stream, energy-conserving split, no-donor events
    /// skipped, 10 attempts, every step, seed 0, no capillary or front regularisation;
    /// `dr`, `m_new` and `cutoff` 0 (set them with struct update syntax).
    pub fn new(tc: f64, tt: f64, hwv: f64, from_type: u32, to_type: u32, chance: Chance) -> Self {
        PhaseChange {
            tc,
            tt,
            hwv,
            dr: 0.0,
            m_new: 0.0,
            cutoff: 0.0,
            from_type,
            to_type,
            every: 1,
            seed: 0,
            chance,
            attempts: 10,
            model: Model::Split,
            weights: Weights::Kernel,
            stream: Stream::Counter,
            split: Split::Conserving,
            nodonor: NoDonor::Skip,
            capillary: 0.0,
            front: 0.0,
            state: PhaseChangeState::default(),
        }
    }

    /// The fix with `seed`, its Park–Miller stream starting there as the reference's does.
    pub fn seeded(mut self, seed: i64) -> Self {
        self.seed = seed;
        self.state.park = seed;
        self
    }

    /// The fix with the reference's choices where this engine differs (for tests of the
    /// reference's numbers); every other field as given.
    pub fn reference(mut self) -> Self {
        self.weights = Weights::Reference;
        self.stream = Stream::Park;
        self.split = Split::Half;
        self.nodonor = NoDonor::Error;
        self
    }
}

/// The reference's minimal-standard Park–Miller generator (LAMMPS `RanPark::uniform`).
pub fn park_uniform(seed: &mut i64) -> f64 {
    const IA: i64 = 16807;
    const IM: i64 = 2147483647;
    const IQ: i64 = 127773;
    const IR: i64 = 2836;
    let k = *seed / IQ;
    *seed = IA * (*seed - k * IQ) - IR * k;
    if *seed < 0 {
        *seed += IM;
    }
    *seed as f64 * (1.0 / IM as f64)
}

/// A uniform number in [0, 1) from the counter (seed, step, id, draw): SplitMix64's
/// finaliser over the combined key, so that each key gives an independent-looking number.
pub fn counter_uniform(seed: i64, step: u64, id: u64, draw: u64) -> f64 {
    let mut z = (seed as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    for k in [step, id, draw] {
        z = mix(z ^ k.wrapping_mul(0xD1B5_4A32_D192_ED03));
    }
    (z >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The random numbers of one candidate: drawn in order from the fix's stream.
pub(crate) enum Draws<'a> {
    /// Counter-based: keyed by the candidate's id and step, numbered from 0.
    Counter {
        /// Seed.
        seed: i64,
        /// Step.
        step: u64,
        /// Candidate id.
        id: u64,
        /// Next draw.
        k: u64,
    },
    /// The reference's single sequence.
    Park(&'a mut i64),
}

impl Draws<'_> {
    /// The next number in [0, 1).
    pub(crate) fn next(&mut self) -> f64 {
        match self {
            Draws::Counter { seed, step, id, k } => {
                *k += 1;
                counter_uniform(*seed, *step, *id, *k - 1)
            }
            Draws::Park(s) => park_uniform(s),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Park–Miller with seed 1 gives 16807/(2³¹−1) first (the minimal standard's definition);
    /// the 10 000th seed from 1 is 1 043 618 065 (Park & Miller 1988).
    #[test]
    fn park_miller_is_the_minimal_standard() {
        let mut s = 1;
        let u = park_uniform(&mut s);
        assert_eq!(s, 16807);
        assert_eq!(u, 16807.0 / 2147483647.0);
        let mut s = 1;
        for _ in 0..10000 {
            park_uniform(&mut s);
        }
        assert_eq!(s, 1_043_618_065);
    }

    /// The counter stream is uniform to the sampling error: mean ½ ± 4/√(12n).
    #[test]
    fn counter_stream_is_uniform_and_keyed() {
        let n = 100_000;
        let mean: f64 = (0..n).map(|k| counter_uniform(7, 3, k, 0)).sum::<f64>() / n as f64;
        assert!(
            (mean - 0.5).abs() < 4.0 / (12.0 * n as f64).sqrt(),
            "mean {mean}"
        );
        assert_ne!(counter_uniform(7, 3, 1, 0), counter_uniform(7, 4, 1, 0));
        assert_ne!(counter_uniform(7, 3, 1, 0), counter_uniform(8, 3, 1, 0));
        assert_ne!(counter_uniform(7, 3, 1, 0), counter_uniform(7, 3, 1, 1));
        assert!((0..1000).all(|k| (0.0..1.0).contains(&counter_uniform(1, 1, k, 2))));
    }
}
