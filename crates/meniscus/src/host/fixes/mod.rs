//! `fix` and `unfix`. Every style the program knows is one line of [`STYLES`]: its name, a
//! one-line doc (the `fix` row of the command table is made of them) and the function that
//! parses its words. A parser makes either an engine fix (integrators and constraints, run
//! by the engine) or an [`OutputFix`] the program runs itself at the end of a step.
//!
//! | file | styles |
//! |---|---|
//! | [`integrate`] | meso meso/stationary |
//! | [`force`] | setforce addforce gravity enforce2d |
//! | [`setmeso`] | setmeso setmesode |
//! | [`dt_reset`] | dt/reset |
//! | [`phase_change`](mod@phase_change) | phase_change |
//! | [`print`](mod@print) | print |
//! | [`ave`] | the words of ave/time and ave/spatial; [`ave_time`] and [`ave_spatial`] run them |
//! | [`args`] | what parsers share: numbers or `v_` variables, `region` keywords, files |
//!
//! A new style is a file here with its parser (and, for an output fix, a type implementing
//! [`OutputFix`]), its `mod` line and its line in [`STYLES`]; then regenerate
//! docs/commands.md (`meniscus --list-commands`) and the table in README.md.

mod args;
mod ave;
mod ave_spatial;
mod ave_time;
mod dt_reset;
mod force;
mod integrate;
mod phase_change;
mod print;
mod setmeso;

pub use args::Args;

use super::ctx::{Ctx, Data};
use super::{need_sim, Meniscus, State};
use lmp_script::{Command, Interpreter, Location, Result, ScriptError};
use sph::{Fix, NamedFix};

/// One fix style: what `fix ID group NAME ...` runs.
pub struct FixStyle {
    /// The style name.
    pub name: &'static str,
    /// Its arguments and what it does, one line (no `|`: it lands in a Markdown table).
    pub doc: &'static str,
    /// Parses the words of the command (the style's arguments start at argument 3).
    pub parse: fn(&mut Args) -> Result<Made>,
}

/// What a style's parser makes.
pub enum Made {
    /// A fix the engine runs inside its step.
    Engine(Fix),
    /// A fix the program runs at the end of steps.
    Output(Box<dyn OutputFix>),
}

/// A line of [`STYLES`].
const fn style(
    name: &'static str,
    doc: &'static str,
    parse: fn(&mut Args) -> Result<Made>,
) -> FixStyle {
    FixStyle { name, doc, parse }
}

/// Every fix style, in the order of the command table.
pub const STYLES: &[FixStyle] = &[
    style("meso", "[transport P_BG [stress yes/no]] (velocity Verlet of x, v, ρ and e, also as `sph`, current LAMMPS's name, transport: particles advected with the transport velocity of background pressure P_BG, general passes only)", integrate::meso),
    style("meso/stationary", "(ρ and e only, particles stay put, also as `sph/stationary`)", integrate::stationary),
    style("setforce", "Fx Fy Fz (number, v_ or NULL) [region R]", force::setforce),
    style("addforce", "Fx Fy Fz (number or v_) [region R]", force::addforce),
    style("gravity", "g vector x y z (g a number or v_)", force::gravity),
    style("enforce2d", "(zeroes z of v and f)", force::enforce2d),
    style("setmeso", "meso_rho/meso_e/meso_t V [region/noregion R]", setmeso::setmeso),
    style("setmesode", "V/NULL [region R]", setmeso::setmesode),
    style("dt/reset", "N dtmin/NULL dtmax/NULL xmax [units box/lattice]", dt_reset::dt_reset),
    style("phase_change", "Tc Tt Hwv dr m_new cutoff from_type to_type N seed P/ENERGY rate region R [attempt n] [units box] [model split/latent/enthalpy] [weights kernel/reference] [random counter/park] [split conserving/half] [nodonor skip/error] [reference]", phase_change::phase_change),
    style("print", "N text [file/append F] [screen yes/no] [title T]", print::print),
    style("ave/time", "Nevery Nrepeat Nfreq values... [file F] [ave one/running]", ave::time),
    style("ave/spatial", "Nevery Nrepeat Nfreq x/y/z origin delta values... [units box/lattice/reduced] [region R] [file F] [ave one/running] (one dimension of bins)", ave::spatial),
];

/// LAMMPS fix styles meniscus does not run (named in the error as valid but unsupported).
const OTHER_STYLES: &[&str] = &[
    "ave/chunk",
    "nve",
    "nvt",
    "npt",
    "langevin",
    "wall/reflect",
    "momentum",
    "viscous",
    "spring",
    "recenter",
    "deform",
    "move",
    "rigid",
    "heat",
    "temp/rescale",
    "ave/atom",
    "ave/correlate",
    "ave/histo",
    "store/state",
    "wall/region",
    "efield",
    "indent",
    "deposit",
    "evaporate",
    "nve/limit",
    "meso/move",
    "sph",
    "sph/stationary",
    "balance",
    "external",
    "lineforce",
    "planeforce",
    "shake",
    "press/berendsen",
    "temp/berendsen",
];

/// A fix the program runs at the end of steps (print, ave/time, ave/spatial).
pub trait OutputFix {
    /// Runs at the end of the step `ctx` shows; `id` and `group` are the fix's.
    fn end_of_step(
        &mut self,
        id: &str,
        group: u32,
        ctx: &mut Ctx,
        interp: &mut Interpreter,
    ) -> Result<()>;

    /// What the fix carries from step to step (running sums), for restart files.
    fn state(&self) -> Vec<f64> {
        Vec::new()
    }

    /// Takes back what [`OutputFix::state`] gave; false when it does not fit this fix's
    /// definition (the fix then starts afresh).
    fn set_state(&mut self, s: &[f64]) -> bool {
        s.is_empty()
    }
}

/// An output fix with its id, group and place of definition.
pub struct HostFix {
    /// ID.
    pub id: String,
    /// Group mask.
    pub group: u32,
    /// What it does.
    pub kind: Box<dyn OutputFix>,
    /// Where it was defined (for errors while it runs).
    pub loc: Location,
}

/// Dispatches fix and unfix.
pub fn execute(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    if cmd.name() == "unfix" {
        cmd.expect_args(1, 1)?;
        let id = cmd.words[1].text.clone();
        let n = m.st.hfixes.len();
        m.st.hfixes.retain(|f| f.id != id);
        m.st.fix_values.borrow_mut().remove(&id);
        let removed_engine = m.sim.as_mut().is_some_and(|s| s.remove_fix(&id));
        if !removed_engine && n == m.st.hfixes.len() {
            return Err(cmd.error_at(0, format!("unfix: fix '{id}' does not exist")));
        }
        return Ok(());
    }
    cmd.expect_args(3, usize::MAX)?;
    let sim = need_sim(&mut m.sim, cmd)?;
    let id = cmd.words[1].text.clone();
    let gname = cmd.words[2].text.clone();
    let group = sim
        .groups
        .mask(&gname)
        .ok_or_else(|| cmd.error_at(1, format!("fix: group '{gname}' does not exist")))?;
    let name = cmd.words[3].text.as_str();
    let entry = STYLES
        .iter()
        .find(|s| s.name == crate::host::names::fix_style(name))
        .ok_or_else(|| style_error(cmd, name))?;
    let st = &mut m.st;
    let made = (entry.parse)(&mut Args {
        st: &mut *st,
        interp: &*interp,
        cmd,
    })?;
    st.hfixes.retain(|f| f.id != id);
    match made {
        Made::Engine(fix) => sim.add_fix(NamedFix { id, group, fix }),
        Made::Output(kind) => {
            sim.remove_fix(&id);
            st.hfixes.push(HostFix {
                id,
                group,
                kind,
                loc: cmd.loc().clone(),
            });
        }
    }
    Ok(())
}

fn style_error(cmd: &Command, name: &str) -> ScriptError {
    if OTHER_STYLES.contains(&name) {
        return cmd.error_at(
            2,
            format!("fix style '{name}' is a valid LAMMPS style that meniscus does not support"),
        );
    }
    let known: Vec<&str> = STYLES.iter().map(|s| s.name).collect();
    cmd.error_at(
        2,
        format!(
            "unknown fix style '{name}' (known styles: {})",
            known.join(" ")
        ),
    )
}

/// Runs the output fixes for the end of the step `data` shows (called with the fixes taken
/// out of the state, so formulas can still read the state).
pub fn end_of_step(
    fixes: &mut [HostFix],
    st: &State,
    data: Data,
    interp: &mut Interpreter,
) -> Result<()> {
    for f in fixes.iter_mut() {
        let mut ctx = Ctx {
            data: Some(data),
            st,
        };
        f.kind
            .end_of_step(&f.id, f.group, &mut ctx, interp)
            .map_err(|e| e.or_at(&f.loc))?;
    }
    Ok(())
}

/// The `fix` row of the command table: each style's name and doc, `; ` between styles.
pub const SUMMARY: &str = match std::str::from_utf8(&SUMMARY_BYTES) {
    Ok(s) => s,
    Err(_) => panic!("a fix style's name or doc is not UTF-8"),
};

// Built at compile time so that the command table (a list of constants) can hold it.
const SEP: &[u8] = b"; ";

const fn summary_len() -> usize {
    let mut n = 0;
    let mut k = 0;
    while k < STYLES.len() {
        if k > 0 {
            n += SEP.len();
        }
        n += STYLES[k].name.len() + 1 + STYLES[k].doc.len();
        k += 1;
    }
    n
}

const SUMMARY_BYTES: [u8; summary_len()] = {
    const fn put(out: &mut [u8; summary_len()], at: usize, s: &[u8]) -> usize {
        let mut i = 0;
        while i < s.len() {
            out[at + i] = s[i];
            i += 1;
        }
        at + s.len()
    }
    let mut out = [0u8; summary_len()];
    let mut at = 0;
    let mut k = 0;
    while k < STYLES.len() {
        if k > 0 {
            at = put(&mut out, at, SEP);
        }
        at = put(&mut out, at, STYLES[k].name.as_bytes());
        at = put(&mut out, at, b" ");
        at = put(&mut out, at, STYLES[k].doc.as_bytes());
        k += 1;
    }
    out
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn styles_are_unique_and_docs_fit_a_table_cell() {
        for (k, s) in STYLES.iter().enumerate() {
            assert!(
                STYLES[..k].iter().all(|o| o.name != s.name),
                "fix style {} is listed twice",
                s.name
            );
            assert!(
                !OTHER_STYLES.contains(&s.name),
                "{} is also listed as unsupported",
                s.name
            );
            for bad in ['|', ';', '\n'] {
                assert!(!s.doc.contains(bad), "the doc of {} holds {bad:?}", s.name);
            }
        }
        let names: Vec<&str> = SUMMARY
            .split("; ")
            .map(|p| p.split(' ').next().unwrap())
            .collect();
        let want: Vec<&str> = STYLES.iter().map(|s| s.name).collect();
        assert_eq!(names, want);
    }
}
