//! The program under `mpirun -np 2` and `-np 4` against one process, 100 steps of three
//! examples at small sizes: the lecture's contact-angle case (examples/contact_angle,
//! 2-D, nx = 20), a 3-D droplet (examples/square_to_circle with ndim 3, nx = 10) and the
//! periodic Poiseuille flow (examples/poiseuille). The thermo lines must be equal to the
//! printed digits, and every number of the final data file (full precision) within 1e-12
//! of its column's largest magnitude: over several processes the per-particle sums run in
//! another order (ghosts stand where owned neighbours stood), so the last bits differ.
//! Skipped, saying so, when built without the `mpi` feature or without mpirun.

use std::path::{Path, PathBuf};
use std::process::Command;

const BOUND: f64 = 1e-12;

struct Case {
    name: &'static str,
    dir: &'static str,
    script: &'static str,
    vars: &'static [(&'static str, &'static str)],
    /// The run line of the example, replaced by 100 steps and a data file.
    run: &'static str,
}

const CASES: [Case; 3] = [
    Case {
        name: "lecture",
        dir: "contact_angle",
        script: "droplet.lmp",
        vars: &[("nx", "20"), ("image", "none")],
        run: "run           ${nsteps}",
    },
    Case {
        name: "droplet3d",
        dir: "square_to_circle",
        script: "square.lmp",
        vars: &[("nx", "10"), ("ndim", "3")],
        run: "run           ${nsteps}",
    },
    Case {
        name: "poiseuille",
        dir: "poiseuille",
        script: "poiseuille.lmp",
        vars: &[],
        run: "run           ${nsteps}",
    },
];

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// A copy of the example's folder with the first run shortened to 100 steps and followed
/// by `write_data` (the rest of the script is dropped).
fn prepare(case: &Case, root: &Path) -> PathBuf {
    let dir = root.join(case.name);
    std::fs::create_dir_all(&dir).unwrap();
    for e in std::fs::read_dir(examples().join(case.dir)).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "lmp") {
            std::fs::copy(&p, dir.join(p.file_name().unwrap())).unwrap();
        }
    }
    let text = std::fs::read_to_string(dir.join(case.script)).unwrap();
    let at = text.find(case.run).expect("the example's run line");
    let short = format!(
        "{}run           100\nwrite_data    ${{dname}}/final.data\n",
        &text[..at]
    );
    std::fs::write(dir.join(case.script), short).unwrap();
    dir
}

fn run(dir: &Path, case: &Case, np: usize, dname: &str) -> String {
    let exe = env!("CARGO_BIN_EXE_meniscus");
    let mut cmd = if np == 1 {
        Command::new(exe)
    } else {
        let mut c = Command::new("mpirun");
        c.args([
            "--oversubscribe",
            "--allow-run-as-root",
            "-np",
            &np.to_string(),
            exe,
        ]);
        c
    };
    cmd.current_dir(dir)
        .args(["-in", case.script, "-log", "none", "-var", "dname", dname]);
    for (k, v) in case.vars {
        cmd.args(["-var", k, v]);
    }
    let out = cmd.output().expect("the program starts");
    assert!(
        out.status.success(),
        "{} on {np} processes failed:\n{}{}",
        case.name,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The thermo lines: from each header to the loop-time line.
fn thermo(out: &str) -> Vec<String> {
    let mut rows = Vec::new();
    let mut on = false;
    for l in out.lines() {
        if l.trim_start().starts_with("Step") {
            on = true;
        } else if l.starts_with("Loop time") {
            on = false;
        }
        if on {
            rows.push(l.to_string());
        }
    }
    rows
}

/// Two thermo lines equal to their printed digits, but for a last digit that the round-off
/// moved across a rounding boundary (the contact-angle fit amplifies 1e-16 to some 1e-10).
fn same_digits(a: &str, b: &str) -> bool {
    let (wa, wb): (Vec<&str>, Vec<&str>) = (
        a.split_whitespace().collect(),
        b.split_whitespace().collect(),
    );
    wa.len() == wb.len()
        && wa.iter().zip(&wb).all(|(x, y)| {
            if x == y {
                return true;
            }
            let (Ok(u), Ok(v)) = (x.parse::<f64>(), y.parse::<f64>()) else {
                return false;
            };
            // one unit of the last printed digit of an 8-digit %g
            (u - v).abs() <= 1.5e-7 * u.abs().max(v.abs())
        })
}

/// The largest difference of the data files' numbers over their column's largest size.
fn data_difference(a: &str, b: &str) -> f64 {
    let rows = |t: &str| -> Vec<Vec<f64>> {
        t.lines()
            .skip(1)
            .map(|l| {
                l.split_whitespace()
                    .filter_map(|w| w.parse().ok())
                    .collect()
            })
            .collect()
    };
    let (ra, rb) = (rows(a), rows(b));
    assert_eq!(ra.len(), rb.len(), "data files of different lengths");
    let width = rb.iter().map(|r| r.len()).max().unwrap_or(0);
    let mut scale = vec![0.0f64; width];
    for r in &rb {
        for (k, v) in r.iter().enumerate() {
            scale[k] = scale[k].max(v.abs());
        }
    }
    let mut worst = 0.0f64;
    for (p, q) in ra.iter().zip(&rb) {
        assert_eq!(p.len(), q.len(), "data lines of different shapes");
        for (k, (u, w)) in p.iter().zip(q).enumerate() {
            if scale[k] > 0.0 {
                worst = worst.max((u - w).abs() / scale[k]);
            }
        }
    }
    worst
}

#[test]
fn np2_and_np4_against_one_process() {
    if !cfg!(feature = "mpi") {
        println!("skipped: built without the mpi feature (cargo test -p meniscus --features mpi)");
        return;
    }
    if Command::new("mpirun").arg("--version").output().is_err() {
        println!("skipped: no mpirun on PATH (apt-get install openmpi-bin)");
        return;
    }
    let root = std::env::temp_dir().join(format!("meniscus-mpirun-{}", std::process::id()));
    for case in &CASES {
        let dir = prepare(case, &root);
        let serial = run(&dir, case, 1, "np1");
        let data1 = std::fs::read_to_string(dir.join("np1/final.data")).unwrap();
        for np in [2, 4] {
            let d = format!("np{np}");
            let out = run(&dir, case, np, &d);
            let (t1, tn) = (thermo(&serial), thermo(&out));
            assert_eq!(t1.len(), tn.len(), "{} np {np}: thermo lines", case.name);
            for (a, b) in t1.iter().zip(&tn) {
                assert!(same_digits(a, b), "{} np {np}: thermo\n{a}\n{b}", case.name);
            }
            let data = std::fs::read_to_string(dir.join(&d).join("final.data")).unwrap();
            let worst = data_difference(&data, &data1);
            println!(
                "{} np {np}: thermo equal to its digits; data file within {worst:.2e} of one process",
                case.name
            );
            assert!(
                worst <= BOUND,
                "{} np {np}: {worst:e} > {BOUND:e}",
                case.name
            );
        }
    }
    let _ = std::fs::remove_dir_all(&root);
}
