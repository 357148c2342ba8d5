//! The engine over 2 and 4 MPI processes against one process, per particle after 100 steps:
//! the lecture's contact-angle case (2-D, nx = 24), a 3-D droplet (square_to_sphere,
//! nx = 10) and a periodic Poiseuille flow. The per-particle sums run in another order over
//! several processes (a ghost stands where an owned neighbour stood, and the passes sum a
//! row's neighbours in index order), so the results agree to round-off, not bit for bit;
//! the bound is 1e-12 relative to each field's scale (box length, largest speed, ρ₀).
//!
//! `cargo test` runs `mpirun -np N` on this same program with `--child CASE N`.

#[cfg(feature = "mpi")]
#[path = "mpirun/child.rs"]
mod child;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    #[cfg(feature = "mpi")]
    if let Some(k) = args.iter().position(|a| a == "--child") {
        std::process::exit(child::main(&args[k + 1], &args[k + 2]));
    }
    #[cfg(not(feature = "mpi"))]
    {
        let _ = args;
        println!("mpirun tests skipped: built without the mpi feature (cargo test -p meniscus-mpi --features mpi)");
    }
    #[cfg(feature = "mpi")]
    parent();
}

#[cfg(feature = "mpi")]
fn parent() {
    use std::process::Command;
    if Command::new("mpirun").arg("--version").output().is_err() {
        println!("mpirun tests skipped: no mpirun on PATH (apt-get install openmpi-bin)");
        return;
    }
    let exe = std::env::current_exe().expect("the test's own path");
    let mut failed = Vec::new();
    for case in ["lecture", "droplet3d", "poiseuille"] {
        for np in [2, 4] {
            let out = Command::new("mpirun")
                .args([
                    "--oversubscribe",
                    "--allow-run-as-root",
                    "-np",
                    &np.to_string(),
                ])
                .arg(&exe)
                .args(["--child", case, "100"])
                .env("OMPI_MCA_rmaps_base_oversubscribe", "1")
                .output()
                .expect("mpirun starts");
            let text = String::from_utf8_lossy(&out.stdout);
            print!("{text}");
            if !out.status.success() {
                eprint!("{}", String::from_utf8_lossy(&out.stderr));
                failed.push(format!("{case} np {np}"));
            }
        }
    }
    if !failed.is_empty() {
        eprintln!("failed: {}", failed.join(", "));
        std::process::exit(1);
    }
    println!("test result: ok. 6 mpirun comparisons passed");
}
