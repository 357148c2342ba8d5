//! Set-up commands, one file per job: [`domain`] (units, dimension, boundary, atom_style,
//! create_box), [`lattice`] (lattice, create_atoms), [`region`], [`set`] (set, mass),
//! [`group`], [`delete`] (delete_atoms), [`velocity`] (velocity, displace_atoms). The run settings (timestep,
//! neighbor, reset_timestep, run_style) and the accepted no-ops are answered here.

mod arithmetic;
mod delete;
mod domain;
mod group;
mod lattice;
mod lattice_custom;
mod region;
mod set;
mod velocity;

pub use domain::make_sim;
pub use lattice_custom::AnyLattice;

use super::{need_sim, Meniscus};
use lmp_script::{Command, Interpreter, Result, ScriptError};

/// Dispatches the set-up family.
pub fn execute(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    match cmd.name() {
        "units" => domain::units(m, cmd),
        "dimension" => domain::dimension(m, cmd),
        "boundary" => domain::boundary(m, cmd),
        "atom_style" => domain::atom_style(m, cmd),
        "lattice" => lattice::lattice(m, interp, cmd),
        "region" => region::region(m, cmd),
        "create_box" => domain::create_box(m, interp, cmd),
        "create_atoms" => lattice::create_atoms(m, interp, cmd),
        "mass" => set::mass(m, cmd),
        "set" => set::set(m, interp, cmd),
        "group" => group::group(m, interp, cmd),
        "delete_atoms" => delete::delete_atoms(m, interp, cmd),
        "velocity" => velocity::velocity(m, interp, cmd),
        "displace_atoms" => velocity::displace(m, cmd),
        "neigh_modify" => arithmetic::neigh_modify(m, cmd),
        "processors" => super::parallel::processors(m, cmd),
        "arithmetic" => arithmetic::arithmetic(m, cmd),
        "timestep" => {
            cmd.expect_args(1, 1)?;
            let dt = cmd.f64_arg(0, "time step")?;
            if dt < 0.0 || !dt.is_finite() {
                return Err(cmd.error_at(
                    0,
                    format!(
                        "timestep: must not be negative, found {}",
                        cmd.words[1].text
                    ),
                ));
            }
            m.st.dt = Some(dt);
            if let Some(s) = m.sim.as_mut() {
                s.dt = dt;
            }
            Ok(())
        }
        "neighbor" => {
            cmd.expect_args(2, 2)?;
            let skin = cmd.f64_arg(0, "skin")?;
            if skin < 0.0 {
                return Err(cmd.error_at(0, "neighbor: skin must not be negative"));
            }
            match cmd.words[2].text.as_str() {
                "bin" | "nsq" | "multi" => {}
                o => {
                    return Err(cmd.error_at(
                        1,
                        format!("neighbor: expected bin, nsq or multi, found '{o}'"),
                    ))
                }
            }
            m.st.skin = (skin > 0.0).then_some(skin);
            if let Some(s) = m.sim.as_mut() {
                s.neighbor.skin = m.st.skin;
            }
            Ok(())
        }
        "reset_timestep" => {
            cmd.expect_args(1, 1)?;
            let n = cmd.i64_arg(0, "step")?;
            if n < 0 {
                return Err(cmd.error_at(0, "reset_timestep: step must not be negative"));
            }
            need_sim(&mut m.sim, cmd)?.step = n as u64;
            Ok(())
        }
        "run_style" => {
            cmd.expect_args(1, usize::MAX)?;
            if cmd.words[1].text != "verlet" {
                return Err(cmd.error_at(
                    0,
                    format!(
                        "run_style '{}' is not supported (only verlet)",
                        cmd.words[1].text
                    ),
                ));
            }
            Ok(())
        }
        // accepted, no effect (see commands.rs)
        _ => Ok(()),
    }
}

fn before_box(m: &Meniscus, cmd: &Command) -> Result<()> {
    if m.sim.is_some() {
        return Err(ScriptError::at(
            cmd.loc(),
            format!("{} command after the simulation box is defined", cmd.name()),
        ));
    }
    Ok(())
}

fn g(x: f64) -> String {
    meniscus_io::fmt_g(x)
}

/// A line to screen and log.
fn say(interp: &mut Interpreter, text: String) {
    interp.output().message(&text);
}
