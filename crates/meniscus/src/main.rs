//! `meniscus`: runs LAMMPS input scripts of the SPH examples of lammps-sph-multiphase.
//!
//! ```text
//! meniscus -in droplet.lmp -var icase 2 -var dname data -var nx 121
//! meniscus < in.file
//! ```
//!
//! Exit status: 0 on success, 1 on any script or engine error, the status of `quit N`
//! otherwise.

// `!(x > 0.0)` is meant: it also rejects NaN. Index loops over several parallel arrays
// read better than zipped iterators here.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)]

mod cli;
mod commands;
mod host;
mod tools;
mod warm;

use cli::Cli;
use lmp_script::{Exit, Interpreter, Output};
use std::io::{IsTerminal, Read, Write};

fn main() {
    std::panic::set_hook(Box::new(|info| {
        let _ = writeln!(
            std::io::stderr(),
            "error: internal error in meniscus (please report it): {info}"
        );
    }));
    let code = std::panic::catch_unwind(real_main).unwrap_or(1);
    std::process::exit(code);
}

fn real_main() -> i32 {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    if args
        .get(1)
        .and_then(|a| a.to_str())
        .is_some_and(|a| tools::NAMES.contains(&a))
    {
        return tools::main(args);
    }
    let cli = match Cli::parse_args(std::env::args_os()) {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 1 } else { 0 };
            let _ = e.print();
            return code;
        }
    };
    if cli.list_commands {
        print!("{}", commands::markdown());
        return 0;
    }
    // under mpirun: one process of several (kept until the end: dropping it ends MPI)
    let _mpi = host::parallel::init();
    let mut threads = rayon::ThreadPoolBuilder::new();
    if let Some(n) = cli.threads {
        if n == 0 {
            eprintln!("error: --threads must be at least 1");
            return 1;
        }
        threads = threads.num_threads(n);
    }
    let pool = match threads.build() {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: cannot start the threads: {e}");
            return 1;
        }
    };
    // The script runs on a worker of the pool, so that the engine's parallel loops start
    // there instead of waking the pool from outside at every loop (at nx = 60 on 1 thread,
    // 16 % of the run went to those thread switches).
    pool.install(move || run_script(cli))
}

/// Runs the input script of `cli` (on the thread pool's worker).
fn run_script(cli: Cli) -> i32 {
    let screen: Box<dyn Write> = match cli.screen.as_deref() {
        None => Box::new(std::io::stdout()),
        Some("none") => Box::new(std::io::sink()),
        Some(path) => match std::fs::File::create(path) {
            Ok(f) => Box::new(std::io::BufWriter::new(f)),
            Err(e) => {
                eprintln!("error: cannot open screen file '{path}': {e}");
                return 1;
            }
        },
    };
    let mut interp = Interpreter::new(Output::new(screen));
    let first = host::parallel::rank() == 0;
    if !first {
        // the first process alone writes the screen, the log and print files
        interp.output().mute();
    }
    let log = cli.log.clone().unwrap_or_else(|| "log.lammps".to_string());
    if log != "none" && first {
        if let Err(e) = interp.output().open_log(std::path::Path::new(&log), false) {
            eprintln!("error: cannot open log file '{log}': {e}");
            return 1;
        }
    }
    if let Some(echo) = cli.echo.as_deref() {
        let out = interp.output();
        out.echo_screen = matches!(echo, "screen" | "both");
        out.echo_log = matches!(echo, "log" | "both");
    }
    interp.output().message(&format!(
        "meniscus {} (multiphase SPH; LAMMPS input language of lammps-sph-multiphase)",
        env!("CARGO_PKG_VERSION")
    ));
    if let Some(s) = cli.suffix.as_deref() {
        interp.output().message(&format!(
            "note: -sf {s} ignored (meniscus has no accelerator styles)"
        ));
    }
    if cli.package.is_some() {
        interp
            .output()
            .message("note: -pk ignored (meniscus has no accelerator packages)");
    }
    for v in &cli.var {
        let vals: Vec<&str> = v[1..].iter().map(|s| s.as_str()).collect();
        if let Err(e) = interp.set_index_variable(&v[0], &vals) {
            eprintln!("{e}");
            return 1;
        }
    }
    let tty = std::io::stderr().is_terminal() && first;
    let mut host = host::Meniscus::new(tty, !tty && first);
    interp.set_safe(cli.safe);
    host.st.safe = cli.safe;
    host.st.reference = cli.reference;
    let start = std::time::Instant::now();
    let result = match cli.input.as_deref() {
        Some(path) => interp.run_file(path, &mut host),
        None => {
            let mut bytes = Vec::new();
            if let Err(e) = std::io::stdin().read_to_end(&mut bytes) {
                eprintln!("error: cannot read the input script from standard input: {e}");
                return 1;
            }
            interp.run_bytes("<stdin>", bytes, &mut host)
        }
    };
    let code = match result {
        Ok(Exit::EndOfInput) => 0,
        Ok(Exit::Quit(n)) => n,
        Err(e) => {
            // over several processes: printed once, with the failing process's cause
            if let Some(e) = host::parallel::settle_error(e) {
                interp.output().log(&e.to_string());
                interp.output().flush();
                eprintln!("{e}");
            }
            return 1;
        }
    };
    let s = start.elapsed().as_secs();
    interp.output().message(&format!(
        "Total wall time: {}:{:02}:{:02}",
        s / 3600,
        (s / 60) % 60,
        s % 60
    ));
    interp.output().flush();
    code
}
