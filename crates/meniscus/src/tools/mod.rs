//! Subcommands beside the LAMMPS-style run: `render`, `plot`, `analyze`, `bench`.
//!
//! `meniscus render|plot|analyze|bench ...` is chosen by the first argument; everything else
//! is a LAMMPS-style run (`meniscus -in FILE ...`).

mod analyze;
mod bench;
mod plot;
mod render;

use clap::{Parser, Subcommand};
use std::ffi::OsString;

/// The names that select a subcommand.
pub const NAMES: [&str; 4] = ["render", "plot", "analyze", "bench"];

#[derive(Debug, Parser)]
#[command(
    name = "meniscus",
    version,
    about = "meniscus tools: pictures, plots, analyses and benchmarks of runs"
)]
struct Tools {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Debug, Subcommand)]
enum Cmd {
    /// Animated GIF (or one PNG/PPM picture) from dump files or PNG frames.
    Render(render::Args),
    /// PNG plot of columns of a time-series file (`fix print`, `fix ave/time`).
    Plot(plot::Args),
    /// Measurements on dump files.
    Analyze(analyze::Args),
    /// Throughput of a named case: particle-steps/s, neighbours, threads, time split.
    Bench(bench::Args),
}

/// Runs a subcommand; returns the exit code.
pub fn main(args: Vec<OsString>) -> i32 {
    let t = match Tools::try_parse_from(args) {
        Ok(t) => t,
        Err(e) => {
            let code = if e.use_stderr() { 1 } else { 0 };
            let _ = e.print();
            return code;
        }
    };
    let r = match t.cmd {
        Cmd::Render(a) => render::run(a),
        Cmd::Plot(a) => plot::run(a),
        Cmd::Analyze(a) => analyze::run(a),
        Cmd::Bench(a) => bench::run(a),
    };
    match r {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}
