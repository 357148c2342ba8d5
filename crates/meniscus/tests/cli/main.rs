//! Tests of the `meniscus` program: scripts run through the real binary in temporary
//! directories.

mod bad_input;
mod column;
mod commands_doc;
mod common;
mod current_names;
mod errors;
mod examples;
mod guards;
mod lammps_logs;
mod lammps_parity;
mod phase_change;
mod restart;
mod rising_bubble;
mod runs;
mod tools;
