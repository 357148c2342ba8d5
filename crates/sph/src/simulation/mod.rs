//! The simulation: owns particles, box, interactions, fixes; `setup`, `step`, `run`.
//!
//! One step, in the order of the reference (reference-physics.md §6):
//! 1. initial integrate (`fix meso`: e, ρ half steps; ṽ = v + dt f/m; v half kick; drift);
//! 2. ghost refresh, or on a rebuild step wrap, shrink-wrap, sort by cell, new ghosts and lists;
//!    then `fix phase_change` on its steps (new particles: the lists are rebuilt);
//! 3. pair passes (density → colour gradient → forces);
//! 4. post-force fixes in definition order;
//! 5. final integrate (v, e, ρ second half steps);
//! 6. end of step: `fix dt/reset`, then the host's output.

mod blow_up;
mod constraints;
mod force_fixes;
mod forces;
mod integrate;
mod neighbours;
mod parallel;
mod phase_change;
mod phase_front;
mod restart;

pub use restart::{FullState, Resume};

use crate::domain::Domain;
use crate::error::{Result, SphError};
use crate::fixes::transport;
use crate::fixes::{Fix, FixOutput, NamedFix};
use crate::groups::Groups;
use crate::halo::{Halo, PeriodicHalo};
use crate::interactions::ForceField;
use crate::neighbors::NeighborList;
use crate::particles::{Field, ParticleInit, Particles};
use crate::passes::fused::{self, FusedPair, FusedScratch};
use crate::passes::transport::TransportScratch;
use crate::passes::{general::Scratch, surface_stress::WallScratch};
use glam::DVec3;
use std::time::Instant;

/// What the run loop asks of its caller (the script layer, a test, an application).
pub trait Hooks {
    /// Evaluates `field` for every owned particle into `out` (length `n_local`).
    fn eval(
        &mut self,
        field: crate::fixes::FieldId,
        view: &View,
        out: &mut [f64],
    ) -> std::result::Result<(), String>;
    /// Called once after the set-up force evaluation of each run (step 0 of the run).
    fn setup_done(&mut self, _sim: &Simulation) -> Result<Control> {
        Ok(Control::Continue)
    }
    /// Called after every completed step.
    fn end_of_step(&mut self, _sim: &Simulation) -> Result<Control> {
        Ok(Control::Continue)
    }
    /// Whether the force evaluation of `step` must also sum the pair virial
    /// ([`Simulation::virial`]), as LAMMPS does on the steps whose output needs it.
    fn virial_due(&mut self, _step: u64) -> bool {
        false
    }
}

/// Hooks that define no fields and observe nothing.
pub struct NoHooks;

impl Hooks for NoHooks {
    fn eval(
        &mut self,
        field: crate::fixes::FieldId,
        _: &View,
        _: &mut [f64],
    ) -> std::result::Result<(), String> {
        Err(format!("no host to evaluate field {}", field.0))
    }
}

/// Whether the run goes on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// Go on.
    Continue,
    /// Stop after this step (e.g. `quit` inside `run ... every`).
    Stop,
}

/// A read-only view of the state for host callbacks.
pub struct View<'a> {
    /// Particles (owned first).
    pub particles: &'a Particles,
    /// The box.
    pub domain: &'a Domain,
    /// Current step.
    pub step: u64,
    /// Elapsed simulated time.
    pub time: f64,
    /// Time step.
    pub dt: f64,
    /// Named groups (for group-aware script functions).
    pub groups: &'a Groups,
}

/// How neighbour lists are kept.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NeighborSettings {
    /// Skin added to the largest cutoff. The lists are rebuilt when a particle moved more
    /// than half of it, so the physics does not depend on it; `None` picks 10 % of the cutoff.
    pub skin: Option<f64>,
    /// Rebuilds between reorderings of the particles by cell.
    pub sort_every: u32,
    /// LAMMPS's schedule (`neigh_modify every N delay D check yes|no`) instead of a rebuild
    /// whenever one is needed: with it a list can miss pairs (LAMMPS's "dangerous builds"),
    /// and the shrink-wrapped faces, and so the volume, move on its steps only. For the
    /// LAMMPS arithmetic; `None` (the default) rebuilds when a particle moved more than half
    /// the skin, checked every step.
    pub schedule: Option<Schedule>,
}

/// `neigh_modify every N delay D check yes|no`: a rebuild is considered when the steps since
/// the last one are at least `delay` and a multiple of `every`; with `check` it happens only
/// when a particle moved more than half the skin.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Schedule {
    /// N.
    pub every: u64,
    /// D.
    pub delay: u64,
    /// check yes.
    pub check: bool,
}

impl Default for NeighborSettings {
    fn default() -> Self {
        Self {
            skin: None,
            sort_every: 1,
            schedule: None,
        }
    }
}

/// Wall-clock seconds spent in each phase.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timings {
    /// Wrap, sort, ghosts, lists.
    pub neighbor: f64,
    /// Ghost refresh between rebuilds.
    pub halo: f64,
    /// Density pass.
    pub density: f64,
    /// Colour-gradient pass.
    pub colour: f64,
    /// Per-particle EOS and stresses.
    pub prepare: f64,
    /// Force pass.
    pub force: f64,
    /// Integration and fixes.
    pub integrate: f64,
    /// Host callbacks (output).
    pub output: f64,
}

/// A copy of the owned state, kept so that a blow-up can leave the last good state on disk.
#[derive(Clone, Debug)]
pub struct Snapshot {
    /// Step of the copy.
    pub step: u64,
    /// Time of the copy.
    pub time: f64,
    /// The state of the owned particles ([`Particles::copy_state_into`]: the fields a data
    /// file holds; ṽ, f, colour, dρ/dt and de/dt are empty).
    pub particles: Particles,
    /// The box.
    pub domain: Domain,
}

/// The simulation state and its driver.
pub struct Simulation {
    /// The box.
    pub domain: Domain,
    /// Particles.
    pub particles: Particles,
    /// Number of particle types.
    pub ntypes: u32,
    /// `atom_style meso` takes masses per type (`mass` command); `meso/multiphase` per particle.
    pub per_type_mass: bool,
    /// Per-type masses, index 1..=ntypes.
    pub type_mass: Vec<Option<f64>>,
    /// Named groups.
    pub groups: Groups,
    /// Interactions (`pair_style` + `pair_coeff`).
    pub forcefield: Option<ForceField>,
    /// Fixes in definition order.
    pub fixes: Vec<NamedFix>,
    /// Time step.
    pub dt: f64,
    /// Current step.
    pub step: u64,
    /// Elapsed simulated time.
    pub time: f64,
    /// Neighbour-list policy.
    pub neighbor: NeighborSettings,
    /// Steps between snapshots of the last good state (0 = never).
    pub snapshot_every: u64,
    /// Use the fused multiphase passes when the force field allows (default: true; the
    /// general passes give the same results to round-off, tests/parity.rs).
    pub fused_enabled: bool,
    /// Time spent per phase since creation.
    pub timings: Timings,
    /// Neighbour-list rebuilds since creation.
    pub rebuilds: u64,
    halo: Box<dyn Halo>,
    nlist: NeighborList,
    scratch: Scratch,
    /// The rigid-wall state of the corrected surface stress.
    wall: WallScratch,
    /// Whether this step's force evaluation sums the pair virial.
    virial_due: bool,
    /// The reference's ghosts: `sph/rhosum/multiphase` and `sph/colorgradient` leave the
    /// ghosts' ρ and c as the step's start forwarded them (the reference forwards nothing
    /// after these passes), instead of refreshing them after each pass. For the reference's
    /// arithmetic; off by default.
    pub reference_ghosts: bool,
    /// Steps since the last list build (for [`Schedule`]).
    built_ago: u64,
    /// The pair virial of the last force evaluation that summed it, and its step.
    virial: Option<(u64, DVec3)>,
    fused: Option<Vec<FusedPair>>,
    fscratch: FusedScratch,
    transport: TransportScratch,
    buf: Vec<f64>,
    /// Per fix (by position): the owned particles of its group, for the list generation and
    /// particle count given (`fix setforce` with constant components; see `post_force`).
    fix_lists: Vec<FixList>,
    /// Per fix (by position): what it gives to output, from its last application.
    fix_out: Vec<FixOutput>,
    last_good: Option<Snapshot>,
    next_id: u64,
    ready: bool,
    /// A restored state's continuation, for the next set-up ([`restart`]).
    resume: Option<Box<Resume>>,
    /// Whether dρ/dt and de/dt of every owned particle are zero after the last force
    /// evaluation and post-force fixes (the fused passes sum density and leave dρ/dt at 0,
    /// and de/dt at 0 without conduction): the integration then skips ρ and e, whose updates
    /// `ρ += ½dt·0` would not change a bit.
    zero_rates: ZeroRates,
}

/// See [`Simulation::zero_rates`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct ZeroRates {
    drho: bool,
    de: bool,
}

impl ZeroRates {
    /// Half a step of the density and energy, `ρ += ½dt·dρ/dt`, `e += ½dt·de/dt`, each left
    /// out where its rates are all zero. The tests are loop-invariant in the integration
    /// loops: they are unswitched, and the skipped arrays are not streamed at all.
    #[inline(always)]
    fn advance(self, dtf: f64, rho: &mut f64, drho: f64, e: &mut f64, de: f64) {
        if !self.de {
            *e += dtf * de;
        }
        if !self.drho {
            *rho += dtf * drho;
        }
    }
}

/// The particles a fix acts on, and the (list generation, particle count) they were taken at.
type FixList = (Option<(u64, usize)>, Vec<u32>);

/// Particles per block of the integration loops: a few blocks per thread, each a plain loop.
const INTEGRATE_CHUNK: usize = 2048;

impl Simulation {
    /// An empty simulation in `domain` with `ntypes` types.
    pub fn new(domain: Domain, ntypes: u32, per_type_mass: bool) -> Result<Self> {
        if !(2..=3).contains(&domain.dim) {
            return Err(SphError::InvalidParameter {
                name: "dimension",
                value: domain.dim as f64,
                why: "must be 2 or 3",
            });
        }
        if ntypes == 0 {
            return Err(SphError::NoTypes);
        }
        for a in 0..domain.dim {
            if domain.hi[a].partial_cmp(&domain.lo[a]) != Some(std::cmp::Ordering::Greater) {
                return Err(SphError::EmptyBoxAxis {
                    axis: a,
                    lo: domain.lo[a],
                    hi: domain.hi[a],
                });
            }
        }
        Ok(Self {
            domain,
            particles: Particles::new(),
            ntypes,
            per_type_mass,
            type_mass: vec![None; ntypes as usize + 1],
            groups: Groups::default(),
            forcefield: None,
            fixes: Vec::new(),
            dt: 0.005,
            step: 0,
            time: 0.0,
            neighbor: NeighborSettings::default(),
            snapshot_every: 100,
            fused_enabled: true,
            timings: Timings::default(),
            rebuilds: 0,
            halo: Box::new(PeriodicHalo::new()),
            nlist: NeighborList::default(),
            scratch: Scratch::default(),
            wall: WallScratch::default(),
            virial_due: false,
            reference_ghosts: false,
            built_ago: 0,
            virial: None,
            fused: None,
            fscratch: FusedScratch::default(),
            transport: TransportScratch::default(),
            buf: Vec::new(),
            fix_lists: Vec::new(),
            fix_out: Vec::new(),
            last_good: None,
            next_id: 1,
            ready: false,
            resume: None,
            zero_rates: ZeroRates::default(),
        })
    }

    /// Adds an owned particle; `id == 0` assigns the next free id.
    pub fn add_particle(&mut self, mut p: ParticleInit) -> Result<u64> {
        if p.kind == 0 || p.kind > self.ntypes {
            return Err(SphError::UnknownType {
                kind: p.kind,
                ntypes: self.ntypes,
            });
        }
        self.particles.clear_ghosts();
        if p.id == 0 {
            p.id = self.next_id;
        }
        self.next_id = self.next_id.max(p.id + 1);
        let id = p.id;
        self.particles.push(p);
        self.ready = false;
        Ok(id)
    }

    /// Removes owned particles for which `remove` is true.
    pub fn remove_particles(&mut self, remove: impl Fn(&Particles, usize) -> bool) {
        self.particles.clear_ghosts();
        let keep: Vec<bool> = (0..self.particles.n_local())
            .map(|i| !remove(&self.particles, i))
            .collect();
        self.particles.retain(|i| keep[i]);
        self.ready = false;
    }

    /// Renumbers the owned particles 1..=N in the order of their IDs (`delete_atoms`'s
    /// `compress yes`); the next added particle gets N + 1.
    pub fn compress_ids(&mut self) {
        let n = self.particles.n_local();
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&i| self.particles.id[i]);
        for (k, &i) in order.iter().enumerate() {
            self.particles.id[i] = k as u64 + 1;
        }
        self.next_id = n as u64 + 1;
        self.ready = false;
    }

    /// Marks the neighbour lists and ghosts stale (call after editing particles directly).
    pub fn invalidate(&mut self) {
        self.ready = false;
    }

    /// Which passes the last set-up chose: `"fused"` or `"general"` (for the run summary).
    pub fn path(&self) -> &'static str {
        if self.fused.is_some() {
            "fused"
        } else {
            "general"
        }
    }

    /// The pair virial `Σ_pairs r_ij ⊗ f_ij` of the whole pair force (diagonal: xx, yy, zz;
    /// LAMMPS's Σ f·r with newton on) of the last force
    /// evaluation that summed it ([`Hooks::virial_due`]), with its step; the pressure is
    /// `(2 KE + W_xx + W_yy [+ W_zz]) / (d V)`.
    pub fn virial(&self) -> Option<(u64, DVec3)> {
        self.virial
    }

    /// Neighbour list in use.
    pub fn neighbor_list(&self) -> &NeighborList {
        &self.nlist
    }

    /// The last good state, if one was kept.
    pub fn last_good(&self) -> Option<&Snapshot> {
        self.last_good.as_ref()
    }

    /// Adds a fix; an existing fix with the same id is replaced in place, as in LAMMPS.
    pub fn add_fix(&mut self, mut f: NamedFix) {
        if let Fix::PhaseChange(pc) = &mut f.fix {
            // the reference acts first on the step after the one it is defined at
            pc.state.next_step.get_or_insert(self.step + 1);
        }
        if let Some(k) = self.fixes.iter().position(|o| o.id == f.id) {
            self.fixes[k] = f;
            if let Some(o) = self.fix_out.get_mut(k) {
                *o = FixOutput::default();
            }
        } else {
            self.fixes.push(f);
        }
    }

    /// Removes fix `id`; false when there is none.
    pub fn remove_fix(&mut self, id: &str) -> bool {
        let Some(k) = self.fixes.iter().position(|f| f.id == id) else {
            return false;
        };
        self.fixes.remove(k);
        if k < self.fix_out.len() {
            self.fix_out.remove(k);
        }
        true
    }

    /// What each fix (by position in [`Simulation::fixes`]) gave to output at its last
    /// application; shorter than the fixes, or default, where a fix gave nothing yet.
    pub fn fix_outputs(&self) -> &[FixOutput] {
        &self.fix_out
    }

    /// A read-only view of the state, as the hooks get it.
    pub fn view(&self) -> View<'_> {
        View {
            particles: &self.particles,
            domain: &self.domain,
            step: self.step,
            time: self.time,
            dt: self.dt,
            groups: &self.groups,
        }
    }

    /// Checks masses, types and densities before a run.
    fn validate(&mut self) -> Result<()> {
        let n = self.particles.n_local();
        if self.per_type_mass {
            for i in 0..n {
                let k = self.particles.kind[i];
                match self.type_mass[k as usize] {
                    Some(m) => self.particles.mass[i] = m,
                    None => return Err(SphError::MissingTypeMass { kind: k }),
                }
            }
        }
        let ff = self.forcefield.as_ref();
        for i in 0..n {
            let p = &self.particles;
            if !(p.mass[i] > 0.0 && p.mass[i].is_finite()) {
                return Err(SphError::BadMass {
                    id: p.id[i],
                    kind: p.kind[i],
                    mass: p.mass[i],
                });
            }
            if let Some(ff) = ff {
                if ff.needs_density(p.kind[i]) && !(p.rho[i] > 0.0 && p.rho[i].is_finite()) {
                    return Err(SphError::BadDensity {
                        id: p.id[i],
                        kind: p.kind[i],
                        rho: p.rho[i],
                    });
                }
            }
        }
        // dt = 0 is allowed: `timestep 0` + `run 1` evaluates forces without moving anything
        // (the reference's formula checks do this)
        if !(self.dt >= 0.0 && self.dt.is_finite()) {
            return Err(SphError::InvalidParameter {
                name: "timestep",
                value: self.dt,
                why: "must be zero or positive",
            });
        }
        Ok(())
    }

    /// Prepares a run: checks the set-up, sets ṽ = v for `fix meso`, builds lists and ghosts,
    /// evaluates forces once and applies the post-force fixes (LAMMPS `setup`).
    pub fn setup(&mut self, hooks: &mut dyn Hooks) -> Result<()> {
        if let Some(r) = self.resume.take() {
            if r.x_built.len() == self.particles.n_local() {
                return self.resume_setup(*r, hooks);
            }
        }
        self.validate_everywhere()?;
        if let Some(ff) = self.forcefield.as_mut() {
            // wetting: the rigid wall types (interactions::walls)
            ff.detect_rigid_walls(&self.fixes, &self.particles);
        }
        // the transport velocity is summed by the general passes only
        self.fused = if self.fused_enabled && !transport::uses_general_passes(&self.fixes) {
            self.forcefield.as_ref().and_then(fused::table)
        } else {
            None
        };
        let n = self.particles.n_local();
        self.particles.clear_ghosts();
        for nf in &self.fixes {
            if matches!(nf.fix, Fix::Meso | Fix::MesoTransport(_)) {
                let p = &mut self.particles;
                for i in 0..n {
                    if p.mask[i] & nf.group != 0 {
                        p.vest[i] = p.v[i];
                    }
                }
            }
        }
        self.ready = false;
        self.fix_lists.clear(); // fixes and groups may have changed since the last run
        self.setup_phase_change()?;
        self.refresh_neighbors(None)?;
        self.halo.forward(&mut self.particles, Field::MassCv);
        if self.forcefield.is_some() {
            // wetting: the rigid walls' geometry, once per run (walls do not move)
            self.set_up_wall_geometry();
            self.halo.forward(&mut self.particles, Field::Wall);
        }
        self.virial_due = hooks.virial_due(self.step);
        self.compute_forces();
        self.post_force(hooks)?;
        self.end_of_step_fixes(); // LAMMPS's fix dt/reset also resets the step at set-up
        self.check_blow_up(None)?;
        if self.snapshot_every > 0 {
            self.snapshot();
        }
        Ok(())
    }

    /// Advances one step (after [`Simulation::setup`]).
    pub fn step(&mut self, hooks: &mut dyn Hooks) -> Result<()> {
        let t0 = Instant::now();
        self.step += 1;
        let stale = self.initial_integrate();
        self.timings.integrate += t0.elapsed().as_secs_f64();
        self.refresh_neighbors(stale)?;
        self.phase_change()?;
        self.virial_due = hooks.virial_due(self.step);
        self.compute_forces();
        let t1 = Instant::now();
        self.post_force(hooks)?;
        let scanned = self.final_integrate();
        self.time += self.dt;
        self.check_blow_up(scanned)?;
        self.end_of_step_fixes();
        if self.snapshot_every > 0 && self.step.is_multiple_of(self.snapshot_every) {
            self.snapshot();
        }
        self.timings.integrate += t1.elapsed().as_secs_f64();
        Ok(())
    }

    /// `run N`: set-up, then `n` steps, calling the hooks; stops early on [`Control::Stop`].
    /// Returns the number of steps taken. Work between the steps that is the caller's (such
    /// as keeping a thread pool's workers awake) goes in [`Hooks::setup_done`] and
    /// [`Hooks::end_of_step`], which run before the first step and before each next one.
    pub fn run(&mut self, n: u64, hooks: &mut dyn Hooks) -> Result<u64> {
        self.setup(hooks)?;
        let t = Instant::now();
        let c = hooks.setup_done(self)?;
        self.timings.output += t.elapsed().as_secs_f64();
        if c == Control::Stop {
            return Ok(0);
        }
        for k in 0..n {
            self.step(hooks)?;
            let t = Instant::now();
            let c = hooks.end_of_step(self)?;
            self.timings.output += t.elapsed().as_secs_f64();
            if c == Control::Stop {
                return Ok(k + 1);
            }
        }
        Ok(n)
    }
}
