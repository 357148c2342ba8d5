//! Tests of the `meniscus` program: scripts run through the real binary in temporary
//! directories.

mod commands_doc;
mod common;
mod errors;
mod examples;
mod restart;
mod runs;
mod tools;
