//! The whole state between two steps, for restart files: what a continuation needs to
//! repeat the uninterrupted run bit for bit.
//!
//! A run's set-up normally rebuilds the lists (which may reorder the particles) and
//! evaluates the forces anew with ṽ = v, which changes the last bits of the state. A
//! continuation instead keeps the particle order, rebuilds the lists from the positions of
//! their last build (so the same pairs in the same order), and keeps the stored forces and
//! rates: the next step then does what the uninterrupted run's next step did.

use super::{Simulation, ZeroRates};
use crate::domain::Domain;
use crate::error::Result;
use crate::groups::Groups;
use crate::particles::{Field, Particles};
use crate::simulation::{Hooks, NeighborSettings};
use glam::DVec3;

/// Everything of a [`Simulation`] but its interactions and fixes (which the caller
/// records and re-creates from their definitions).
#[derive(Clone, Debug)]
pub struct FullState {
    /// The box (after its last shrink-wrap).
    pub domain: Domain,
    /// Number of types.
    pub ntypes: u32,
    /// Masses per type (`atom_style meso`).
    pub per_type_mass: bool,
    /// Per-type masses, index 1..=ntypes.
    pub type_mass: Vec<Option<f64>>,
    /// Group slots in bit order (a deleted group leaves an empty name).
    pub groups: Vec<String>,
    /// The owned particles with every field, in their current order.
    pub particles: Particles,
    /// Time step.
    pub dt: f64,
    /// Current step.
    pub step: u64,
    /// Elapsed simulated time.
    pub time: f64,
    /// The id the next added particle gets.
    pub next_id: u64,
    /// Neighbour-list rebuilds so far (the sort by cell is due every `sort_every` of them).
    pub rebuilds: u64,
    /// Steps since the last list build ([`super::Schedule`]).
    pub built_ago: u64,
    /// Neighbour-list policy.
    pub neighbor: NeighborSettings,
    /// Steps between snapshots of the last good state.
    pub snapshot_every: u64,
    /// Whether the fused passes may be used.
    pub fused_enabled: bool,
    /// What a continuation needs; `None` when the state was not taken between the steps of
    /// a run (the next run then sets up afresh).
    pub resume: Option<Resume>,
}

/// The lists' and forces' bookkeeping of a state taken between two steps.
#[derive(Clone, Debug, PartialEq)]
pub struct Resume {
    /// Owned positions at the last list build (the list's reference for staleness).
    pub x_built: Vec<DVec3>,
    /// The list's row starts ([`crate::neighbors::NeighborList::offsets`]).
    pub offsets: Vec<u32>,
    /// The list's rows as they are now: the fused passes reorder each row as the particles
    /// move (pairs within h first), which sets the order of the sums of the next step.
    pub rows: Vec<u32>,
    /// dρ/dt are all zero after the last force evaluation (the integration skips ρ).
    pub zero_drho: bool,
    /// de/dt are all zero after the last force evaluation (the integration skips e).
    pub zero_de: bool,
    /// The pair virial of the last force evaluation, when it summed it ([`Simulation::virial`]).
    pub virial: Option<DVec3>,
}

impl Simulation {
    /// The whole state. `resume` is given when the lists and forces are those of the last
    /// step (between the steps of a run, or after it with nothing changed since).
    pub fn full_state(&self) -> FullState {
        let n = self.particles.n_local();
        let (xb, _) = self.nlist.built();
        let resume = (self.ready && xb.len() == n).then(|| Resume {
            x_built: xb.to_vec(),
            offsets: self.nlist.offsets.clone(),
            rows: self.nlist.neighbors.clone(),
            zero_drho: self.zero_rates.drho,
            zero_de: self.zero_rates.de,
            virial: self.virial.filter(|v| v.0 == self.step).map(|v| v.1),
        });
        FullState {
            domain: self.domain.clone(),
            ntypes: self.ntypes,
            per_type_mass: self.per_type_mass,
            type_mass: self.type_mass.clone(),
            groups: self.groups.slots().to_vec(),
            particles: self.particles.clone_owned(),
            dt: self.dt,
            step: self.step,
            time: self.time,
            next_id: self.next_id,
            rebuilds: self.rebuilds,
            built_ago: self.built_ago,
            neighbor: self.neighbor,
            snapshot_every: self.snapshot_every,
            fused_enabled: self.fused_enabled,
            resume,
        }
    }

    /// A simulation in state `s`, without interactions or fixes. When `s` can resume, the
    /// next [`Simulation::setup`] continues it (see [`Simulation::will_resume`]).
    pub fn from_full_state(s: FullState) -> Result<Self> {
        let mut sim = Simulation::new(s.domain, s.ntypes, s.per_type_mass)?;
        sim.type_mass = s.type_mass;
        sim.groups = Groups::from_slots(s.groups);
        sim.particles = s.particles;
        sim.dt = s.dt;
        sim.step = s.step;
        sim.time = s.time;
        sim.next_id = s.next_id;
        sim.rebuilds = s.rebuilds;
        sim.built_ago = s.built_ago;
        sim.neighbor = s.neighbor;
        sim.snapshot_every = s.snapshot_every;
        sim.fused_enabled = s.fused_enabled;
        let n = sim.particles.n_local();
        sim.resume = s.resume.filter(|r| r.x_built.len() == n).map(Box::new);
        Ok(sim)
    }

    /// Whether the next set-up continues a restored state instead of setting up afresh.
    pub fn will_resume(&self) -> bool {
        self.resume.is_some()
    }

    /// The next set-up sets up afresh (the caller changed what the stored forces depend on).
    pub fn discard_resume(&mut self) {
        self.resume = None;
    }

    /// The set-up of a continuation: lists from the positions of their last build, in the
    /// stored particle order; stored forces and rates kept.
    /// A run with `fix meso transport` sets up afresh instead: the transport velocity's last
    /// acceleration is not stored, so forces and `ã` are evaluated again (as LAMMPS sets up
    /// every restart).
    pub(super) fn resume_setup(&mut self, r: Resume, hooks: &mut dyn Hooks) -> Result<()> {
        if crate::fixes::transport::uses_general_passes(&self.fixes) {
            return self.setup(hooks);
        }
        self.validate()?;
        if let Some(ff) = self.forcefield.as_mut() {
            ff.detect_rigid_walls(&self.fixes, &self.particles);
        }
        self.fused = if self.fused_enabled {
            self.forcefield.as_ref().and_then(super::fused::table)
        } else {
            None
        };
        self.particles.clear_ghosts();
        self.fix_lists.clear();
        let n = self.particles.n_local();
        let now = std::mem::replace(&mut self.particles.x, r.x_built);
        let rc = self.cutoff();
        let skin = self.skin();
        if rc > 0.0 {
            let range = (rc + skin).max(1e-300);
            self.halo
                .rebuild(&self.domain, &mut self.particles, range)?;
            self.nlist.rebuild(&self.domain, &self.particles, rc, skin);
        } else {
            self.nlist.rebuild(&self.domain, &self.particles, 0.0, 0.0);
        }
        // the same positions give the same rows, in the build's order; the stored rows are
        // those rows as the passes left them (checked: any mismatch keeps the built rows,
        // which are as valid, only not in the same order)
        let nt = self.particles.n_total() as u32;
        if self.nlist.offsets == r.offsets && r.rows.iter().all(|&j| j < nt) {
            self.nlist.neighbors = r.rows;
        }
        self.particles.x[..n].copy_from_slice(&now[..n]);
        for f in [Field::Position, Field::MassCv, Field::Wall] {
            self.halo.forward(&mut self.particles, f);
        }
        self.zero_rates = ZeroRates {
            drho: r.zero_drho,
            de: r.zero_de,
        };
        self.virial = r.virial.map(|v| (self.step, v));
        self.gravity_energies(hooks)?;
        self.ready = true;
        self.check_blow_up(None)?;
        if self.snapshot_every > 0 {
            self.snapshot();
        }
        Ok(())
    }
}
