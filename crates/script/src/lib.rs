//! # lmp-script: the LAMMPS input language
//!
//! This crate reads LAMMPS input scripts (the dialect of the SPH examples of
//! `lammps-sph-multiphase`) and knows nothing about particles. It
//!
//! * splits a source into commands with exact `file:line:col` locations (`#` comments,
//!   `&` continuation, single/double/triple quotes);
//! * substitutes `${name}`, `$x`, `$(expr)` and `$(expr:%fmt)` outside quotes
//!   (equal-style values as `%.15g`, immediate values as `%.20g`, printed by a faithful C
//!   `printf` formatter, see [`format_f64`]);
//! * evaluates equal- and atom-style formulas (hand-written parser, every value a double);
//! * keeps variables (`index loop string getenv format equal atom internal`, plus
//!   `world`/`universe`/`uloop` as their single-partition equivalents);
//! * runs the language commands itself: `variable next print if include jump label shell
//!   quit log echo clear`;
//! * hands every other command to a [`Host`], which also supplies thermo keywords, computes,
//!   fixes, atom values and group functions to formulas.
//!
//! ```
//! use lmp_script::{Command, Host, Interpreter, Output, Result, SharedBuffer};
//! struct Echo(Vec<String>);
//! impl Host for Echo {
//!     fn execute(&mut self, _: &mut Interpreter, cmd: &Command) -> Result<()> {
//!         self.0.push(cmd.words.iter().map(|w| w.text.as_str()).collect::<Vec<_>>().join(" "));
//!         Ok(())
//!     }
//! }
//! let screen = SharedBuffer::new();
//! let mut lmp = Interpreter::new(Output::new(Box::new(screen.clone())));
//! let mut host = Echo(vec![]);
//! lmp.set_index_variable("nx", &["121"]).unwrap();
//! lmp.run_str("in.demo", "variable dx equal 1.0/${nx}\nlattice sq ${dx}\nprint \"n=$(v_nx:%d)\"", &mut host).unwrap();
//! assert_eq!(host.0, ["lattice sq 0.00826446280991736"]);
//! assert_eq!(screen.contents(), "n=121\n");
//! ```
//!
//! ## Extensions and differences
//! * `min(x,y)`/`max(x,y)` with two arguments, `ternary(c,a,b)`, `sign(x)` and unary `+`
//!   are accepted; so is a bare variable name in a formula (`3*dx` for `3*v_dx`) when the
//!   name is no constant, thermo keyword or (atom style) per-atom field.
//! * `$(expr:%fmt)` also accepts `%d`/`%i` (truncation toward zero) and text around the
//!   conversion.
//! * `random()`/`normal()` use our own generator: the numbers differ from LAMMPS.
//! * `if` conditions follow LAMMPS (numbers or strings compared, no arithmetic); a
//!   non-numeric operand such as `2d` is a string.
//! * Not implemented: `variable file/atomfile/python/timer/vector`, `v_name[i]`, the
//!   time-ramp functions (`ramp vdisplace swiggle cwiggle`), `gmask/rmask/grmask`,
//!   `partition`, multi-partition `world`/`universe` semantics.
//!
//! Scripts are trusted input: `shell` runs anything through `sh -c` (built-ins `cd mkdir rm
//! rmdir mv putenv` run in-process, as in LAMMPS). [`Interpreter::set_safe`] turns that
//! off for scripts one did not write: `shell` is refused (but for `shell mkdir` below the
//! working directory) and `log` and `print ... file` write only below the working
//! directory ([`safe::outside_cwd`], which a host applies to its own output files).
#![warn(missing_docs)]

mod error;
mod expr;
mod format;
mod interpreter;
mod lexer;
mod output;
pub mod safe;
mod substitute;
mod variables;

pub use error::{Location, Result, ScriptError};
pub use expr::{Expr, RefKind, Style, Value};
pub use format::{format_f64, g15, g20};
pub use interpreter::{parse_number, Command, Exit, Host, Interpreter};
pub use lexer::Word;
pub use output::{Output, SharedBuffer};
pub use variables::VarStyle;
