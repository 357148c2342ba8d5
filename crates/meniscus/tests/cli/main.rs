//! Tests of the `meniscus` program: scripts run through the real binary in temporary
//! directories.

mod commands_doc;
mod common;
mod errors;
mod examples;
mod phase_change;
mod runs;
mod tools;
