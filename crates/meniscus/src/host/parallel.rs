//! Several processes under `mpirun` (feature `mpi`).
//!
//! Every process reads the whole script and builds the whole system, as one process does.
//! At `run` the particles are handed out over a brick grid of processes (`processors`), and
//! at its end gathered again on every process (in the order of their ids), so that the
//! commands between runs act on the whole system everywhere and every process takes the same
//! branches. During a run, the steps whose output is due gather the particles, and
//! process 0 alone writes thermo, dumps and output fixes. Only process 0 writes to the
//! screen and the log.

use lmp_script::{Command, Result, ScriptError};
use sph::{Particles, Simulation};

/// `processors Px Py Pz`: the counts asked for along x, y, z (0 for `*`).
pub fn processors(m: &mut super::Meniscus, cmd: &Command) -> Result<()> {
    if cmd.words.len() < 4 {
        return Err(cmd.error_at(0, "processors: expected Px Py Pz (numbers or *)"));
    }
    let mut req = [0usize; 3];
    for (a, r) in req.iter_mut().enumerate() {
        let w = &cmd.words[1 + a].text;
        *r = match w.as_str() {
            "*" => 0,
            t => match t.parse::<usize>() {
                Ok(n) if n > 0 => n,
                _ => {
                    return Err(cmd.error_at(
                        1 + a,
                        format!("processors: '{t}' is not a positive count or *"),
                    ))
                }
            },
        };
    }
    if size() > 1 && cmd.words.len() > 4 {
        return Err(cmd.error_at(
            4,
            format!(
                "processors: keyword '{}' is not supported over several processes",
                cmd.words[4].text
            ),
        ));
    }
    m.st.processors = req;
    Ok(())
}

/// `balance THRESH shift DIMS NITER STOPTHRESH`: from the next run on, the cuts along DIMS
/// are placed so that each slice of processes holds as many particles (exactly, at the
/// start of each run, instead of LAMMPS's iterations; the other arguments are checked only).
/// On one process there is nothing to balance.
pub fn balance(m: &mut super::Meniscus, cmd: &Command) -> Result<()> {
    let w: Vec<&str> = cmd.words.iter().map(|w| w.text.as_str()).collect();
    if w.len() < 3 {
        return Err(cmd.error_at(0, "balance: expected THRESH shift DIMS NITER STOPTHRESH"));
    }
    if !w[1].parse::<f64>().is_ok_and(|t| t >= 1.0) {
        let msg = format!("balance: threshold '{}' must be a number >= 1", w[1]);
        return Err(cmd.error_at(1, msg));
    }
    if w[2] != "shift" {
        let msg = format!("balance: style '{}' is not supported (shift is)", w[2]);
        return Err(cmd.error_at(2, msg));
    }
    if w.len() != 6 {
        return Err(cmd.error_at(0, "balance: shift needs DIMS NITER STOPTHRESH"));
    }
    let mut axes = [false; 3];
    for ch in w[3].chars() {
        match "xyz".find(ch) {
            Some(a) if !axes[a] => axes[a] = true,
            _ => {
                let msg = format!("balance: '{}' is not a set of x, y, z", w[3]);
                return Err(cmd.error_at(3, msg));
            }
        }
    }
    for (k, what) in [(4, "NITER"), (5, "STOPTHRESH")] {
        if !w[k].parse::<f64>().is_ok_and(|v| v > 0.0) {
            let msg = format!("balance: {what} '{}' must be a positive number", w[k]);
            return Err(cmd.error_at(k, msg));
        }
    }
    m.st.balance = axes;
    Ok(())
}

#[cfg(feature = "mpi")]
mod world {
    use meniscus_mpi::mpi_transport::Mpi;
    use std::sync::OnceLock;

    pub static WORLD: OnceLock<Mpi> = OnceLock::new();
}

/// The MPI environment, kept for the whole program (dropping it finalises MPI).
#[cfg(feature = "mpi")]
pub type Universe = meniscus_mpi::mpi::environment::Universe;
/// Nothing to keep without MPI.
#[cfg(not(feature = "mpi"))]
pub type Universe = ();

/// Starts MPI (a program started without mpirun is one process).
#[cfg(feature = "mpi")]
pub fn init() -> Option<Universe> {
    let (u, world) = meniscus_mpi::mpi_transport::Mpi::init()?;
    let _ = world::WORLD.set(world);
    Some(u)
}

/// Without MPI: one process.
#[cfg(not(feature = "mpi"))]
pub fn init() -> Option<Universe> {
    None
}

/// This process's rank.
pub fn rank() -> usize {
    #[cfg(feature = "mpi")]
    if let Some(w) = world::WORLD.get() {
        return sph::comm::Comm::rank(w);
    }
    0
}

/// Number of processes.
pub fn size() -> usize {
    #[cfg(feature = "mpi")]
    if let Some(w) = world::WORLD.get() {
        return sph::comm::Comm::size(w);
    }
    1
}

/// Hands the particles out over the processes for a run (nothing on one process).
pub fn distribute(sim: &mut Simulation, st: &super::State, cmd: &Command) -> Result<()> {
    let request = st.processors;
    if size() == 1 || sim.distributed() {
        return Ok(());
    }
    #[cfg(feature = "mpi")]
    if let Some(w) = world::WORLD.get() {
        // a grid that cannot be is reported at the command, before anything moves
        meniscus_mpi::Grid::choose(size(), sim.domain.dim, sim.domain.length(), request)
            .map_err(|e| ScriptError::at(cmd.loc(), format!("run: {e}")))?;
        let halo = meniscus_mpi::BrickHalo::new(w.duplicate(), request).balanced(st.balance);
        sim.set_halo(Box::new(halo));
    }
    #[cfg(not(feature = "mpi"))]
    let _ = (request, cmd);
    Ok(())
}

/// Every process's particles on every process, in the order of their ids.
fn whole(sim: &Simulation) -> Particles {
    #[cfg(feature = "mpi")]
    {
        use meniscus_mpi::row::{pack, push_owned, ROW};
        let p = &sim.particles;
        let mut mine = Vec::with_capacity(ROW * p.n_local());
        for i in 0..p.n_local() {
            pack(p, i, sph::DVec3::ZERO, &mut mine);
        }
        let all = sim.comm().all_gather(&mine);
        let mut rows: Vec<&[f64]> = all.chunks_exact(ROW).collect();
        // the id is the row's 23rd number
        rows.sort_by(|a, b| a[22].total_cmp(&b[22]));
        let mut out = Particles::new();
        for r in rows {
            push_owned(&mut out, r);
        }
        out
    }
    #[cfg(not(feature = "mpi"))]
    sim.particles.clone_owned()
}

/// At the end of a run: the whole system on every process again, with the one-process
/// halo, until the next run hands it out.
pub fn collect(sim: &mut Simulation) {
    if !sim.distributed() {
        return;
    }
    let all = whole(sim);
    sim.set_halo(Box::new(sph::halo::PeriodicHalo::new()));
    sim.particles = all;
}

/// Output: `f` on the whole system (gathered where `gather` and the run is spread over
/// processes) on process 0; nothing on the others.
pub fn on_whole(
    sim: &mut Simulation,
    gather: bool,
    f: impl FnOnce(&Simulation) -> Result<()>,
) -> Result<()> {
    let local = if gather { swap_in_whole(sim) } else { None };
    let r = if rank() == 0 { f(sim) } else { Ok(()) };
    restore(sim, local);
    r
}

/// Puts the whole system in place of this process's particles for output; `restore` puts
/// them back. `None` on one process.
pub fn swap_in_whole(sim: &mut Simulation) -> Option<Particles> {
    if !sim.distributed() {
        return None;
    }
    let all = whole(sim);
    Some(std::mem::replace(&mut sim.particles, all))
}

/// Undoes [`swap_in_whole`].
pub fn restore(sim: &mut Simulation, local: Option<Particles>) {
    if let Some(p) = local {
        sim.particles = p;
    }
}

/// Particles in all processes.
pub fn count(sim: &Simulation) -> usize {
    let mut n = [sim.particles.n_local() as u64];
    sim.comm().sum_u64(&mut n);
    n[0] as usize
}

/// An error of this process at the end of the script: whether it prints it, and the
/// message to print. Where every process failed at the same point (the engine makes its
/// failures collective) process 0 prints the first real cause (the others only know that
/// another process failed); a failure of one process alone stops all of them.
pub fn settle_error(e: ScriptError) -> Option<ScriptError> {
    #[cfg(feature = "mpi")]
    if let Some(w) = world::WORLD.get() {
        if sph::comm::Comm::size(w) > 1 {
            return settle(w, e);
        }
    }
    Some(e)
}

#[cfg(feature = "mpi")]
fn settle(w: &meniscus_mpi::mpi_transport::Mpi, mut e: ScriptError) -> Option<ScriptError> {
    use sph::comm::Comm;
    let ours = !e.message.contains(OTHER);
    // the others still running after a while: this failure is this process's alone
    let wait = std::time::Duration::from_secs(20);
    if !w.all_failed(wait, || eprintln!("{e}")) {
        eprintln!("{e}");
        w.abort(1);
    }
    let mut bytes: Vec<f64> = Vec::new();
    if ours {
        bytes = e.message.bytes().map(f64::from).collect();
    }
    let mut len = vec![0.0; w.size()];
    len[w.rank()] = bytes.len() as f64;
    w.sum(&mut len);
    let all = w.all_gather(&bytes);
    if w.rank() != 0 {
        return None;
    }
    if let Some(k) = len.iter().position(|&l| l > 0.0) {
        let start: f64 = len[..k].iter().sum();
        let msg: Vec<u8> = all[start as usize..(start + len[k]) as usize]
            .iter()
            .map(|&b| b as u8)
            .collect();
        e.message = String::from_utf8_lossy(&msg).into_owned();
    }
    Some(e)
}

/// The engine's message where another process failed ([`sph::SphError::OtherProcess`]).
#[cfg(feature = "mpi")]
const OTHER: &str = "another process failed";

/// A formula context over this process's particles only (the per-particle variables that
/// the engine's fixes evaluate during a run): what needs the whole system is refused there,
/// instead of being computed over a part of it.
pub struct LocalPart<'a>(pub super::ctx::Ctx<'a>);

fn not_here(what: String) -> ScriptError {
    ScriptError::new(format!(
        "{what} in a per-particle variable during a run is not distributed yet: run on one process"
    ))
}

impl lmp_script::Host for LocalPart<'_> {
    fn execute(&mut self, interp: &mut lmp_script::Interpreter, cmd: &Command) -> Result<()> {
        self.0.execute(interp, cmd)
    }

    fn thermo(&mut self, _: &mut lmp_script::Interpreter, keyword: &str) -> Result<f64> {
        Err(not_here(format!("thermo keyword '{keyword}'")))
    }

    fn compute(
        &mut self,
        interp: &mut lmp_script::Interpreter,
        id: &str,
        index: &[usize],
        style: lmp_script::Style,
    ) -> Result<lmp_script::Value> {
        match self.0.st.compute(id) {
            Some(c) if c.is_peratom() => self.0.compute(interp, id, index, style),
            Some(_) => Err(not_here(format!("global compute c_{id}"))),
            None => self.0.compute(interp, id, index, style),
        }
    }

    fn fix(
        &mut self,
        _: &mut lmp_script::Interpreter,
        id: &str,
        _: &[usize],
        _: lmp_script::Style,
    ) -> Result<lmp_script::Value> {
        Err(not_here(format!("f_{id}")))
    }

    fn global_vector(
        &mut self,
        interp: &mut lmp_script::Interpreter,
        kind: lmp_script::RefKind,
        id: &str,
    ) -> Result<Vec<f64>> {
        match (kind, self.0.st.compute(id)) {
            (lmp_script::RefKind::Compute, Some(c)) if c.is_peratom() => {
                self.0.global_vector(interp, kind, id)
            }
            _ => Err(not_here(format!("the vector of '{id}'"))),
        }
    }

    fn atom_value(&mut self, _: &mut lmp_script::Interpreter, field: &str, id: i64) -> Result<f64> {
        Err(not_here(format!("{field}[{id}]")))
    }

    fn atom_vector(
        &mut self,
        interp: &mut lmp_script::Interpreter,
        field: &str,
    ) -> Result<Vec<f64>> {
        self.0.atom_vector(interp, field)
    }

    fn group_function(
        &mut self,
        _: &mut lmp_script::Interpreter,
        name: &str,
        _: &[&str],
    ) -> Result<f64> {
        Err(not_here(format!("the group function {name}()")))
    }

    fn natoms_local(&mut self) -> usize {
        self.0.natoms_local()
    }
}

/// The run summary's lines on the decomposition, over several processes (collective: every
/// process calls it): particles per process and their imbalance (largest over mean), and
/// the ghost traffic of the run per step (`traffic0`: what the halo had sent before it).
pub fn summary(sim: &Simulation, steps: u64, traffic0: (u64, u64)) -> Vec<String> {
    if !sim.distributed() {
        return Vec::new();
    }
    let comm = sim.comm();
    let n = sim.particles.n_local() as f64;
    let (bytes, messages) = sim.halo_traffic();
    let mut v = [
        n,
        -n,
        (bytes - traffic0.0) as f64,
        (messages - traffic0.1) as f64,
    ];
    comm.min(&mut v[..2]);
    let (lo, hi) = (v[0], -v[1]);
    let mut sums = [n, v[2], v[3]];
    comm.sum(&mut sums);
    let np = comm.size() as f64;
    let mean = sums[0] / np;
    let per_step = |x: f64| x / steps.max(1) as f64 / np;
    vec![
        format!(
            "Balance: {lo:.0} to {hi:.0} particles per process (mean {mean:.1}); imbalance (max/mean) {:.3}",
            if mean > 0.0 { hi / mean } else { 1.0 }
        ),
        format!(
            "Halo: {:.0} bytes in {:.1} messages per step and process (mean over {} processes)",
            per_step(sums[1]),
            per_step(sums[2]),
            comm.size()
        ),
    ]
}
