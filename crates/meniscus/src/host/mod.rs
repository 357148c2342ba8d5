//! The [`lmp_script::Host`] of meniscus: every non-language command, one file per family.
//!
//! | file | commands |
//! |---|---|
//! | [`setup`] | units dimension boundary atom_style lattice region create_box create_atoms mass set group velocity displace_atoms timestep neighbor and the accepted no-ops |
//! | [`pair`] | pair_style pair_coeff |
//! | [`fixes`] | fix unfix (engine fixes and the output fixes print, ave/time, ave/spatial) |
//! | [`compute`] | compute uncompute and their values |
//! | [`thermo`] | thermo thermo_style thermo_modify and the thermo line |
//! | [`dump`] | dump dump_modify undump ([`dcd`] writes the binary DCD format) |
//! | [`run`] | run: the step loop, progress, summary, blow-up |
//! | [`data`] | read_data write_data |
//! | [`restart`] | restart write_restart read_restart |
//! | [`ctx`] | values for formulas: thermo keywords, computes, atom values, group functions |

pub mod compute;
pub mod ctx;
pub mod data;
pub mod dcd;
pub mod dump;
pub mod fixes;
pub mod guard;
pub mod names;
pub mod pair;
pub mod parallel;
pub mod restart;
pub mod run;
mod run_warnings;
pub mod setup;
pub mod thermo;
pub mod util;

use crate::commands::{self, Support};
use lmp_script::{Command, Interpreter, RefKind, Result, ScriptError, Style, Value};
use sph::region::Shape;
use sph::{Boundary, Simulation};
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

/// `units`: a label that fixes the lattice convention and the Boltzmann constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Units {
    /// Reduced units (the LAMMPS default): lattice scale is a number density.
    Lj,
    /// SI.
    Si,
    /// cgs.
    Cgs,
    /// metal.
    Metal,
    /// real.
    Real,
    /// electron, micro, nano (labels only).
    Other,
}

impl Units {
    /// Boltzmann constant in these units (for `temp`).
    pub fn boltz(self) -> f64 {
        match self {
            Units::Lj | Units::Other => 1.0,
            Units::Si => 1.380_650_4e-23,
            Units::Cgs => 1.380_650_4e-16,
            Units::Metal => 8.617_343e-5,
            Units::Real => 0.001_987_206_7,
        }
    }

    /// LAMMPS's default time step in these units.
    pub fn default_dt(self) -> f64 {
        match self {
            Units::Lj => 0.005,
            Units::Si | Units::Cgs => 1e-8,
            Units::Metal => 0.001,
            Units::Real => 1.0,
            Units::Other => 0.001,
        }
    }
}

/// `atom_style`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AtomStyle {
    /// `meso`: masses per type.
    Meso,
    /// `meso/multiphase`: masses per particle.
    Multiphase,
    /// `sph`, current LAMMPS's name of `meso`: masses per type.
    Sph,
}

impl AtomStyle {
    /// The LAMMPS name.
    pub fn name(self) -> &'static str {
        match self {
            AtomStyle::Meso => "meso",
            AtomStyle::Multiphase => "meso/multiphase",
            AtomStyle::Sph => "sph",
        }
    }

    /// Whether masses are per type (`mass`) rather than per particle.
    pub fn per_type_mass(self) -> bool {
        self != AtomStyle::Multiphase
    }
}

/// Everything of a session except the engine state.
pub struct State {
    /// `units`.
    pub units: Units,
    /// `dimension`.
    pub dim: usize,
    /// `boundary`.
    pub boundary: [Boundary; 3],
    /// `atom_style` (meso/multiphase when not given? no: an error at create_box).
    pub atom_style: Option<AtomStyle>,
    /// Current lattice; `None` is LAMMPS's `lattice none 1.0`.
    pub lattice: Option<setup::AnyLattice>,
    /// Scale of `lattice none` (spacing used by `units lattice`).
    pub lattice_none_scale: f64,
    /// Regions by id.
    pub regions: HashMap<String, Arc<Shape>>,
    /// Computes in definition order.
    pub computes: Vec<compute::Compute>,
    /// Output fixes (print, ave/time, ave/spatial).
    pub hfixes: Vec<fixes::HostFix>,
    /// Latest values of output fixes, for `f_ID` (kept apart so formulas can read them
    /// while the fixes themselves are being updated).
    pub fix_values: RefCell<HashMap<String, Vec<f64>>>,
    /// Variable names behind the engine's field ids (`FieldId(k)` is `fields[k]`).
    pub fields: Vec<String>,
    /// Dumps in definition order.
    pub dumps: Vec<dump::Dump>,
    /// Thermo settings.
    pub thermo: thermo::Thermo,
    /// `pair_style` bookkeeping.
    pub pair: Option<pair::PairState>,
    /// `timestep` before the box exists.
    pub dt: Option<f64>,
    /// `neighbor` skin.
    pub skin: Option<f64>,
    /// Step at which the current/last run started (thermo `elapsed`).
    pub run_start_step: u64,
    /// Wall clock at the start of the current run (thermo `cpu`).
    pub run_start: std::time::Instant,
    /// Draw a progress bar (stderr is a terminal).
    pub progress_bar: bool,
    /// Print plain progress lines.
    pub progress_lines: bool,
    /// Where a blow-up writes the last good state when no log file is open.
    pub fallback_dir: PathBuf,
    /// The `pair_style` line and the `pair_coeff` lines since, as words (restart files).
    pub pair_cmds: Vec<Vec<String>>,
    /// Every fix's id and the words of its definition, in definition order (restart files).
    pub fix_cmds: Vec<(String, Vec<String>)>,
    /// `restart N ...`.
    pub restart: restart::Settings,
    /// What the last `read_restart` restored.
    pub restored: restart::Restored,
    /// Nothing changed the particles, groups or interactions since the last step (a
    /// restart file written now continues the run).
    pub fresh: bool,
    /// `--safe`: output files only below the working directory.
    pub safe: bool,
    /// `--reference` / `arithmetic reference`: the reference's (LAMMPS's) arithmetic where
    /// meniscus differs on purpose (docs/physics.md, "Every difference from the reference").
    pub reference: bool,
    /// `neigh_modify every N delay D check yes|no` (used under `reference`).
    pub neigh: sph::Schedule,
    /// `processors`: the processes asked for along x, y, z (0 = `*`).
    pub processors: [usize; 3],
    /// `balance ... shift DIMS`: the axes whose cuts follow the particle count.
    pub balance: [bool; 3],
}

impl State {
    /// A fresh state (LAMMPS defaults: lj units, 3-D, periodic).
    pub fn new(progress_bar: bool, progress_lines: bool) -> Self {
        State {
            units: Units::Lj,
            dim: 3,
            boundary: [Boundary::Periodic; 3],
            atom_style: None,
            lattice: None,
            lattice_none_scale: 1.0,
            regions: HashMap::new(),
            computes: Vec::new(),
            hfixes: Vec::new(),
            fix_values: RefCell::new(HashMap::new()),
            fields: Vec::new(),
            dumps: Vec::new(),
            thermo: thermo::Thermo::default(),
            pair: None,
            dt: None,
            skin: None,
            run_start_step: 0,
            run_start: std::time::Instant::now(),
            progress_bar,
            progress_lines,
            fallback_dir: PathBuf::from("."),
            pair_cmds: Vec::new(),
            fix_cmds: Vec::new(),
            restart: restart::Settings::default(),
            restored: restart::Restored::default(),
            fresh: false,
            safe: false,
            reference: false,
            // LAMMPS's defaults
            neigh: sph::Schedule {
                every: 1,
                delay: 0,
                check: true,
            },
            processors: [0; 3],
            balance: [false; 3],
        }
    }

    /// Lattice spacings for `units lattice`.
    pub fn lattice_spacing(&self) -> [f64; 3] {
        match &self.lattice {
            Some(l) => l.spacing().to_array(),
            None => [self.lattice_none_scale; 3],
        }
    }

    /// Region `id`, or an error at word `i` of `cmd`.
    pub fn region(&self, cmd: &Command, i: usize, id: &str) -> Result<Arc<Shape>> {
        self.regions
            .get(id)
            .cloned()
            .ok_or_else(|| cmd.error_at(i, format!("{}: region '{id}' does not exist", cmd.name())))
    }

    /// The field id of variable `name` (registering it).
    pub fn field(&mut self, name: &str) -> sph::FieldId {
        let k = match self.fields.iter().position(|f| f == name) {
            Some(k) => k,
            None => {
                self.fields.push(name.to_string());
                self.fields.len() - 1
            }
        };
        sph::FieldId(k as u32)
    }
}

/// The program's host: the engine simulation (once the box exists) and the session state.
pub struct Meniscus {
    /// The engine, after `create_box`/`read_data`.
    pub sim: Option<Simulation>,
    /// Everything else.
    pub st: State,
}

impl Meniscus {
    /// A new session.
    pub fn new(progress_bar: bool, progress_lines: bool) -> Self {
        Meniscus {
            sim: None,
            st: State::new(progress_bar, progress_lines),
        }
    }

    /// A formula context over the current state.
    fn ctx(&self) -> ctx::Ctx<'_> {
        ctx::Ctx {
            data: self.sim.as_ref().map(ctx::Data::from_sim),
            st: &self.st,
        }
    }
}

/// The simulation, or an error saying that `cmd` needs the box.
pub fn need_sim<'a>(sim: &'a mut Option<Simulation>, cmd: &Command) -> Result<&'a mut Simulation> {
    sim.as_mut().ok_or_else(|| {
        ScriptError::at(
            cmd.loc(),
            format!(
                "{} command before the simulation box is defined (use create_box or read_data first)",
                cmd.name()
            ),
        )
    })
}

/// An engine error inside `cmd`, at the command.
pub fn engine_err(cmd: &Command, e: sph::SphError) -> ScriptError {
    ScriptError::at(cmd.loc(), format!("{}: {e}", cmd.name()))
}

impl Meniscus {
    fn dispatch(&mut self, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
        match cmd.name() {
            "units" | "dimension" | "boundary" | "atom_style" | "atom_modify" | "lattice"
            | "region" | "create_box" | "create_atoms" | "delete_atoms" | "mass" | "set"
            | "group" | "velocity" | "displace_atoms" | "newton" | "processors" | "comm_modify"
            | "comm_style" | "neighbor" | "neigh_modify" | "timestep" | "package" | "suffix"
            | "reset_timestep" | "run_style" | "timer" | "arithmetic" => {
                setup::execute(self, interp, cmd)
            }
            "pair_style" | "pair_coeff" => pair::execute(self, cmd),
            "fix" | "unfix" => fixes::execute(self, interp, cmd),
            "compute" | "uncompute" => compute::execute(self, cmd),
            "thermo" | "thermo_style" | "thermo_modify" => thermo::execute(self, cmd),
            "dump" | "dump_modify" | "undump" => dump::execute(self, cmd),
            "run" => run::execute(self, interp, cmd),
            "balance" => parallel::balance(self, cmd),
            "read_data" | "write_data" => data::execute(self, cmd),
            "restart" | "write_restart" | "read_restart" if parallel::size() > 1 => {
                Err(ScriptError::at(cmd.loc(), format!("{}: restart files are not written or read over several processes yet (run on one)", cmd.name())))
            }
            "restart" | "write_restart" | "read_restart" => restart::execute(self, interp, cmd),
            name => match commands::find(name) {
                Some(e) if e.support == Support::No => Err(ScriptError::at(
                    cmd.loc(),
                    format!("'{name}' is a valid LAMMPS command that meniscus does not support"),
                )),
                _ => Err(cmd.unknown()),
            },
        }
    }

    /// Keeps the records of pair settings and fix definitions that restart files hold.
    fn record(&mut self, interp: &mut Interpreter, cmd: &Command) {
        let words = || cmd.words.iter().map(|w| w.text.clone()).collect::<Vec<_>>();
        match cmd.name() {
            "pair_style" if self.st.pair.is_none() => self.st.pair_cmds.clear(),
            "pair_style" => self.st.pair_cmds = vec![words()],
            "pair_coeff" => self.st.pair_cmds.push(words()),
            "unfix" => self.st.fix_cmds.retain(|(id, _)| *id != cmd.words[1].text),
            "fix" => {
                let id = cmd.words[1].text.clone();
                match self.st.fix_cmds.iter_mut().find(|(i, _)| *i == id) {
                    Some(old) => old.1 = words(),
                    None => self.st.fix_cmds.push((id, words())),
                }
                restart::reattach(self, interp, cmd);
            }
            _ => {}
        }
    }
}

impl lmp_script::Host for Meniscus {
    fn execute(&mut self, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
        restart::before_command(self, cmd.name());
        let r = self.dispatch(interp, cmd);
        if r.is_ok() {
            self.record(interp, cmd);
        }
        r
    }

    fn clear(&mut self, _interp: &mut Interpreter) -> Result<()> {
        let (bar, lines) = (self.st.progress_bar, self.st.progress_lines);
        let (dir, safe) = (self.st.fallback_dir.clone(), self.st.safe);
        let reference = self.st.reference;
        self.sim = None;
        self.st = State::new(bar, lines);
        self.st.fallback_dir = dir;
        self.st.safe = safe;
        self.st.reference = reference;
        Ok(())
    }

    fn thermo(&mut self, interp: &mut Interpreter, keyword: &str) -> Result<f64> {
        self.ctx().thermo(interp, keyword)
    }

    fn compute(
        &mut self,
        interp: &mut Interpreter,
        id: &str,
        index: &[usize],
        style: Style,
    ) -> Result<Value> {
        self.ctx().compute(interp, id, index, style)
    }

    fn fix(
        &mut self,
        interp: &mut Interpreter,
        id: &str,
        index: &[usize],
        style: Style,
    ) -> Result<Value> {
        self.ctx().fix(interp, id, index, style)
    }

    fn global_vector(
        &mut self,
        interp: &mut Interpreter,
        kind: RefKind,
        id: &str,
    ) -> Result<Vec<f64>> {
        self.ctx().global_vector(interp, kind, id)
    }

    fn atom_value(&mut self, interp: &mut Interpreter, field: &str, atom_id: i64) -> Result<f64> {
        self.ctx().atom_value(interp, field, atom_id)
    }

    fn atom_vector(&mut self, interp: &mut Interpreter, field: &str) -> Result<Vec<f64>> {
        self.ctx().atom_vector(interp, field)
    }

    fn group_function(
        &mut self,
        interp: &mut Interpreter,
        name: &str,
        args: &[&str],
    ) -> Result<f64> {
        self.ctx().group_function(interp, name, args)
    }

    fn natoms_local(&mut self) -> usize {
        self.sim.as_ref().map_or(0, |s| s.particles.n_local())
    }
}
