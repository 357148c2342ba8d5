//! `restart`, `write_restart` and `read_restart`: the whole session in a binary file from
//! which a run continues bit for bit (docs/restart.md).
//!
//! | file | job |
//! |---|---|
//! | [`format`] | the container: header, named sections with lengths and CRC-32 |
//! | [`state`] | what the sections hold, written from and read into the session |
//! | here | the commands, the files of `restart N`, fixes taking back their state |
//!
//! A continuation repeats the uninterrupted run only if what the stored forces depend on is
//! unchanged: after `read_restart`, the pair settings and the engine fixes must be defined
//! again as they were (a script re-issues them, as LAMMPS's do), and no command that edits
//! particles or groups may come before the `run`. Otherwise the run sets up afresh, as
//! after any other change.

pub mod format;
pub mod state;

use super::fixes::HostFix;
use super::{need_sim, Meniscus, State};
use lmp_script::{Command, Interpreter, Result, ScriptError};
use sph::{Fix, Simulation};
use state::SavedFix;
use std::cell::Cell;
use std::path::{Path, PathBuf};

/// The `restart` command's settings.
#[derive(Debug, Default)]
pub struct Settings {
    /// Steps between files (0: none).
    pub every: u64,
    /// One file name (`*` is the step) or two that alternate.
    pub files: Vec<String>,
    /// Files written so far (which of two comes next).
    pub written: Cell<u64>,
}

/// What `read_restart` restored, for the continuation check and for fixes taking back
/// their state when they are defined again.
#[derive(Debug, Default)]
pub struct Restored {
    /// The pair settings of the file.
    pub pair: Vec<Vec<String>>,
    /// The fixes of the file, in order.
    pub fixes: Vec<SavedFix>,
}

/// Commands after which stored forces still hold: they change no particle, group, step or
/// interaction (pair settings and fixes are compared with the file's at `run`).
const KEEPS_FORCES: &[&str] = &[
    "fix",
    "unfix",
    "pair_style",
    "pair_coeff",
    "thermo",
    "thermo_style",
    "thermo_modify",
    "dump",
    "dump_modify",
    "undump",
    "compute",
    "uncompute",
    "timestep",
    "restart",
    "write_restart",
    "write_data",
    "region",
    "neigh_modify",
    "newton",
    "processors",
    "comm_modify",
    "comm_style",
    "package",
    "suffix",
    "timer",
    "run_style",
    "atom_modify",
    "run",
];

/// Called before every host command: one that edits what the forces depend on makes the
/// next run set up afresh, and a restart file written later not a continuation.
pub fn before_command(m: &mut Meniscus, name: &str) {
    if !KEEPS_FORCES.contains(&name) {
        m.st.fresh = false;
        if let Some(sim) = m.sim.as_mut() {
            sim.discard_resume();
        }
    }
}

/// Dispatches restart, write_restart and read_restart.
pub fn execute(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    match cmd.name() {
        "restart" => restart(m, cmd),
        "write_restart" => {
            cmd.expect_args(1, usize::MAX)?;
            if cmd.words.len() > 2 {
                return Err(cmd.error_at(
                    1,
                    format!(
                        "write_restart: keyword '{}' is not supported",
                        cmd.words[2].text
                    ),
                ));
            }
            let file = checked_name(cmd, 0, m.st.safe)?;
            let fresh = m.st.fresh;
            let sim = need_sim(&mut m.sim, cmd)?;
            write_file(&file, sim, &m.st, &m.st.hfixes, fresh)
                .map_err(|e| cmd.error_at(0, format!("write_restart: {e}")))
        }
        _ => read_restart(m, interp, cmd),
    }
}

fn checked_name(cmd: &Command, i: usize, safe: bool) -> Result<String> {
    let name = cmd.arg(i, "file name")?.text.clone();
    crate::host::util::check_write(safe, cmd, i, &name)?;
    if name.contains('%') {
        return Err(cmd.error_at(
            i,
            format!(
                "{}: '%' (one file per process) is not supported",
                cmd.name()
            ),
        ));
    }
    Ok(name)
}

fn restart(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(1, 3)?;
    let every = cmd.i64_arg(0, "N")?;
    if every < 0 {
        return Err(cmd.error_at(0, "restart: N must not be negative"));
    }
    if every == 0 {
        cmd.expect_args(1, 1)?;
        m.st.restart = Settings::default();
        return Ok(());
    }
    cmd.expect_args(2, 3)?;
    let files: Vec<String> = (1..cmd.words.len() - 1)
        .map(|i| checked_name(cmd, i, m.st.safe))
        .collect::<Result<_>>()?;
    if files.len() == 2 && files.iter().any(|f| f.contains('*')) {
        return Err(cmd.error_at(
            1,
            "restart: two alternating files take no '*' (one file name with '*' writes one file per step)",
        ));
    }
    m.st.restart = Settings {
        every: every as u64,
        files,
        written: Cell::new(0),
    };
    Ok(())
}

/// The name of the file for `step` (`*` replaced by it).
fn file_for(name: &str, step: u64) -> String {
    name.replace('*', &step.to_string())
}

/// Writes the session to `name` crash-safely.
pub fn write_file(
    name: &str,
    sim: &Simulation,
    st: &State,
    hfixes: &[HostFix],
    resumable: bool,
) -> std::io::Result<()> {
    let path = PathBuf::from(file_for(name, sim.step));
    meniscus_io::write_atomic(&path, |w| state::write(w, sim, st, hfixes, resumable)).map_err(|e| {
        std::io::Error::new(e.kind(), format!("cannot write '{}': {e}", path.display()))
    })
}

/// `restart N ...` after a step of a run (after the output fixes and dumps of the step).
pub fn after_step(st: &State, sim: &Simulation, hfixes: &[HostFix]) -> Result<()> {
    let r = &st.restart;
    if r.every == 0 || !sim.step.is_multiple_of(r.every) {
        return Ok(());
    }
    let k = r.written.get();
    let name = &r.files[(k % r.files.len() as u64) as usize];
    write_file(name, sim, st, hfixes, true)
        .map_err(|e| ScriptError::new(format!("restart: {e}")))?;
    r.written.set(k + 1);
    Ok(())
}

/// Before a run: the continuation of a restored state holds only with the file's pair
/// settings and engine fixes (the engine itself sets up afresh a run with `fix meso
/// transport`).
pub fn before_run(m: &mut Meniscus) {
    let Some(sim) = m.sim.as_mut() else { return };
    if !sim.will_resume() {
        return;
    }
    let r = &m.st.restored;
    let engine_now: Vec<&Vec<String>> =
        m.st.fix_cmds
            .iter()
            .filter(|(id, _)| sim.fixes.iter().any(|f| &f.id == id))
            .map(|(_, w)| w)
            .collect();
    let engine_then: Vec<&Vec<String>> = r
        .fixes
        .iter()
        .filter(|f| f.engine)
        .map(|f| &f.words)
        .collect();
    if m.st.pair_cmds != r.pair || engine_now != engine_then {
        sim.discard_resume();
    }
}

/// After `fix ID ...`: a fix of the file with the same ID and style takes back its state.
pub fn reattach(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) {
    let id = &cmd.words[1].text;
    let style = &cmd.words[3].text;
    let Some(k) =
        m.st.restored
            .fixes
            .iter()
            .position(|f| &f.id == id && &f.words[3] == style && !f.state.is_empty())
    else {
        return;
    };
    let saved = m.st.restored.fixes[k].state.clone();
    let mut ok = false;
    if let Some(nf) = m
        .sim
        .as_mut()
        .and_then(|s| s.fixes.iter_mut().find(|f| &f.id == id))
    {
        match (&mut nf.fix, saved.as_slice()) {
            (Fix::DtReset { last_change, .. }, [v]) => {
                *last_change = *v as u64;
                ok = true;
            }
            (Fix::PhaseChange(pc), v) => ok = state::set_phase_change_state(&mut pc.state, v),
            _ => {}
        }
    } else if let Some(hf) = m.st.hfixes.iter_mut().find(|f| &f.id == id) {
        ok = hf.kind.set_state(&saved);
    }
    // taken once, as LAMMPS does: a later redefinition starts afresh
    m.st.restored.fixes[k].state.clear();
    let msg = if ok {
        format!("Resetting global fix info from restart file: fix style: {style}, fix ID: {id}")
    } else {
        format!("warning: fix {id}: the state in the restart file does not fit its new definition; it starts afresh")
    };
    interp.output().message(&msg);
}

/// The file `read_restart NAME` means: with `*`, the one of the largest step.
fn resolve(cmd: &Command, name: &str) -> Result<PathBuf> {
    let Some(star) = name.find('*') else {
        return Ok(PathBuf::from(name));
    };
    let path = Path::new(name);
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let pattern = path.file_name().and_then(|f| f.to_str()).unwrap_or(name);
    let (pre, post) = pattern.split_once('*').unwrap_or((&name[..star], ""));
    let entries = std::fs::read_dir(&dir).map_err(|e| {
        cmd.error_at(
            0,
            format!("read_restart: cannot list '{}': {e}", dir.display()),
        )
    })?;
    let best = entries
        .flatten()
        .filter_map(|e| {
            let f = e.file_name().into_string().ok()?;
            let mid = f.strip_prefix(pre)?.strip_suffix(post)?;
            let step: u64 = mid.parse().ok()?;
            mid.bytes().all(|b| b.is_ascii_digit()).then_some((step, f))
        })
        .max();
    match best {
        Some((_, f)) => Ok(dir.join(f)),
        None => Err(cmd.error_at(0, format!("read_restart: no file matches '{name}'"))),
    }
}

fn read_restart(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(1, 1)?;
    if m.sim.is_some() {
        return Err(ScriptError::at(
            cmd.loc(),
            "read_restart command after the simulation box is defined",
        ));
    }
    let name = checked_name(cmd, 0, false)?;
    let path = resolve(cmd, &name)?;
    let shown = path.display().to_string();
    let file = std::fs::File::open(&path)
        .map_err(|e| cmd.error_at(0, format!("read_restart: cannot open '{shown}': {e}")))?;
    let size = file.metadata().map(|md| md.len()).unwrap_or(0);
    let mut r = std::io::BufReader::with_capacity(1 << 20, file);
    let saved = state::read(&mut r, size)
        .map_err(|e| cmd.error_at(0, format!("read_restart '{shown}': {e}")))?;
    let n = saved.state.particles.n_local();
    let step = saved.state.step;
    m.st.units = saved.units;
    m.st.atom_style = Some(saved.atom_style);
    m.st.dim = saved.state.domain.dim;
    m.st.boundary = saved.state.domain.boundary;
    m.st.skin = saved.skin;
    let sim = Simulation::from_full_state(saved.state)
        .map_err(|e| cmd.error_at(0, format!("read_restart '{shown}': {e}")))?;
    let resumes = sim.will_resume();
    m.sim = Some(sim);
    // the pair settings of the file, replayed as the commands they were
    for words in &saved.pair {
        let c = replay(cmd, words);
        super::pair::execute(m, &c).map_err(|e| {
            cmd.error_at(
                0,
                format!(
                    "read_restart '{shown}': its '{}': {}",
                    words.join(" "),
                    e.message
                ),
            )
        })?;
    }
    m.st.pair_cmds = saved.pair.clone();
    let mut values = m.st.fix_values.borrow_mut();
    for (k, v) in saved.fix_values {
        values.insert(k, v);
    }
    drop(values);
    m.st.restored = Restored {
        pair: saved.pair,
        fixes: saved.fixes,
    };
    m.st.fresh = resumes;
    interp.output().message(&format!(
        "Read restart file '{shown}': {n} atoms at step {step}{}",
        if resumes { " (continues the run)" } else { "" }
    ));
    Ok(())
}

/// A command with the words of a file's record, located at `at` for its errors.
fn replay(at: &Command, words: &[String]) -> Command {
    let loc = at.loc().clone();
    Command {
        words: words
            .iter()
            .map(|t| lmp_script::Word {
                text: t.clone(),
                loc: loc.clone(),
                quoted: false,
                content_loc: loc.clone(),
            })
            .collect(),
        text: words.join(" "),
    }
}
