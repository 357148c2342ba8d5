//! Restart files: a run killed with SIGKILL at a random step and continued from its newest
//! restart file ends in the state of the uninterrupted run, bit for bit (law: the
//! continuation repeats the same floating-point operations; tolerance: none, the final data
//! files, which hold every bit of every particle's state, are compared byte for byte). The
//! case is the lecture's sessile droplet (examples/contact_angle, case 2) at nx = 20.

use super::common::Run;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const STEPS: u64 = 300;
const EVERY: u64 = 10;

fn example(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/contact_angle");
    std::fs::read_to_string(p.join(name)).unwrap()
}

/// The droplet's set-up (examples/contact_angle/droplet.lmp without output), with the pair
/// settings and fixes in forces.lmp, which a continuation defines again.
const SETUP: &str = "
variable      nx index 20
dimension     2
units         si
atom_style    meso/multiphase
boundary      p p p
include       case2.lmp
variable      Lxw equal ${Lx}+6*${dx}
variable      Lyw equal ${Ly}+6*${dx}
region        everything block 0.0 ${Lxw} 0.0 ${Lyw} -1.0e-3 1.0e-3 units box
create_box    3 everything
lattice       sq ${dx} origin 0.5 0.5 0.0
create_atoms  1 box
variable      yfloor equal 3*${dx}
variable      yceil equal ${Ly}+3*${dx}
region        fluid block INF INF ${yfloor} ${yceil} INF INF units box
group         fluid region fluid
group         walls subtract all fluid
set           group walls type 3
variable      xmid equal 0.5*${Lxw}
region        disc cylinder z ${xmid} ${yfloor} ${R} INF INF units box
region        cap intersect 2 disc fluid
set           region cap type 2
set           type 1 mass ${m_g}
set           type 2 mass ${m_d}
set           type 3 mass ${m_w}
set           type 1 meso_rho ${rho_g}
set           type 2 meso_rho ${rho_d}
set           type 3 meso_rho ${rho_w}
include       settimestep.lmp
timestep      ${dt}
include       forces.lmp
";

const FORCES: &str = "
pair_style    hybrid/overlay sph/rhosum/multiphase 1 sph/colorgradient 1 &
              sph/taitwater/multiphase sph/surfacetension
pair_coeff    * * sph/rhosum/multiphase ${h}
pair_coeff    1 1 sph/colorgradient ${h} 0
pair_coeff    2 2 sph/colorgradient ${h} 0
pair_coeff    3 3 sph/colorgradient ${h} 0
pair_coeff    1 2 sph/colorgradient ${h} ${alpha_gd}
pair_coeff    1 3 sph/colorgradient ${h} ${alpha_gw}
pair_coeff    2 3 sph/colorgradient ${h} ${alpha_dw}
pair_coeff    * * sph/taitwater/multiphase ${rho_g} ${c_g} ${eta_g} 1.0 ${h} 0.0
pair_coeff    * * sph/surfacetension ${h}
fix           hold walls setforce 0 0 0
fix           integrate all meso
variable      ke equal ke
fix           avg all ave/time 1 5 10 v_ke ave running
thermo        5
thermo_style  custom step ke press
";

fn droplet(name: &str) -> Run {
    Run::new(name)
        .file("case2.lmp", &example("case2.lmp"))
        .file("common.lmp", &example("common.lmp"))
        .file("settimestep.lmp", &example("settimestep.lmp"))
        .file("setup.lmp", SETUP)
        .file("forces.lmp", FORCES)
}

fn meniscus(dir: &Path, threads: u32, script: &str) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_meniscus"));
    c.current_dir(dir)
        .args([
            "--threads",
            &threads.to_string(),
            "-in",
            script,
            "-log",
            "none",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    c
}

fn run_ok(dir: &Path, threads: u32, script: &str) -> String {
    let o = meniscus(dir, threads, script)
        .stdout(Stdio::piped())
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{script} on {threads} threads failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The thermo line of `step` (`step ke press`).
fn thermo_at(stdout: &str, step: u64) -> String {
    stdout
        .lines()
        .find(|l| {
            l.split_whitespace().next() == Some(&step.to_string())
                && l.split_whitespace().count() == 3
        })
        .unwrap_or_else(|| panic!("no thermo line of step {step} in\n{stdout}"))
        .to_string()
}

/// A step to kill at, different from run to run (no random-number crate needed).
fn random_step() -> u64 {
    let t = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .subsec_nanos() as u64;
    let k = (t ^ (t >> 7)) % (STEPS / EVERY - 5) + 1;
    k * EVERY
}

#[test]
fn killed_run_continues_bit_for_bit_on_one_and_two_threads() {
    let r = droplet("restart-kill")
        .file(
            "straight.lmp",
            &format!("include setup.lmp\nrun {STEPS}\nwrite_data straight.dat\n"),
        )
        .file(
            "killed.lmp",
            &format!("include setup.lmp\nrestart {EVERY} rst.*\nrun {STEPS}\n"),
        )
        .file(
            "resume.lmp",
            &format!(
                "variable nx index 20\ninclude case2.lmp\nread_restart rst.*\ninclude forces.lmp\nrun {STEPS} upto\nwrite_data resumed.dat\n"
            ),
        );
    let dir = r.dir.clone();
    run_ok(&dir, 1, "straight.lmp");
    let straight = std::fs::read(dir.join("straight.dat")).unwrap();
    run_ok(&dir, 2, "straight.lmp");
    assert!(
        std::fs::read(dir.join("straight.dat")).unwrap() == straight,
        "the uninterrupted run differs between 1 and 2 threads"
    );
    // written on 2 threads, killed, continued on 1 and on 2 threads
    for resume_threads in [1, 2] {
        for f in std::fs::read_dir(&dir).unwrap().flatten() {
            if f.file_name().to_string_lossy().starts_with("rst.") {
                std::fs::remove_file(f.path()).unwrap();
            }
        }
        let kill_at = random_step();
        let mut child = meniscus(&dir, 2, "killed.lmp").spawn().unwrap();
        let t0 = Instant::now();
        while !dir.join(format!("rst.{kill_at}")).exists() {
            assert!(
                t0.elapsed() < Duration::from_secs(120),
                "no restart file {kill_at}"
            );
            if let Some(s) = child.try_wait().unwrap() {
                panic!("the run ended ({s}) before step {kill_at}");
            }
            std::thread::sleep(Duration::from_micros(200));
        }
        child.kill().unwrap(); // SIGKILL
        child.wait().unwrap();
        run_ok(&dir, resume_threads, "resume.lmp");
        let resumed = std::fs::read(dir.join("resumed.dat")).unwrap();
        assert!(
            resumed == straight,
            "killed near step {kill_at}, continued on {resume_threads} threads: the final state differs"
        );
    }
}

#[test]
fn two_alternating_files_and_write_restart_continue_the_run() {
    let r = droplet("restart-alt")
        .file(
            "straight.lmp",
            "include setup.lmp\nrun 40\nwrite_data straight.dat\n",
        )
        .file(
            "first.lmp",
            "include setup.lmp\nrestart 7 a.rst b.rst\nrun 25\nwrite_restart end.*.rst\n",
        )
        .file(
            "second.lmp",
            "variable nx index 20\ninclude case2.lmp\nread_restart end.25.rst\ninclude forces.lmp\nrun 15\nwrite_data resumed.dat\n",
        )
        .file(
            "third.lmp",
            "variable nx index 20\ninclude case2.lmp\nread_restart b.rst\ninclude forces.lmp\nrun 40 upto\nwrite_data from_b.dat\n",
        );
    let dir = r.dir.clone();
    let out = run_ok(&dir, 1, "straight.lmp");
    run_ok(&dir, 1, "first.lmp");
    let second = run_ok(&dir, 1, "second.lmp");
    run_ok(&dir, 1, "third.lmp");
    // the continuation's first thermo line, pressure (pair virial) included, is the
    // uninterrupted run's line of that step
    assert_eq!(thermo_at(&second, 25), thermo_at(&out, 25));
    let press: f64 = thermo_at(&out, 25)
        .split_whitespace()
        .nth(2)
        .unwrap()
        .parse()
        .unwrap();
    assert!(press != 0.0);
    let straight = std::fs::read(dir.join("straight.dat")).unwrap();
    assert!(std::fs::read(dir.join("resumed.dat")).unwrap() == straight);
    // a.rst holds steps 7 and 21, b.rst step 14
    assert!(std::fs::read(dir.join("from_b.dat")).unwrap() == straight);
    let left: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|f| f.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("tmp"))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
}

#[test]
fn truncated_and_corrupted_files_name_the_section() {
    let r = droplet("restart-bad").file(
        "write.lmp",
        "include setup.lmp\nrun 2\nwrite_restart good.rst\n",
    );
    let dir = r.dir.clone();
    run_ok(&dir, 1, "write.lmp");
    let good = std::fs::read(dir.join("good.rst")).unwrap();
    let cut = &good[..good.len() / 2];
    std::fs::write(dir.join("cut.rst"), cut).unwrap();
    let mut flipped = good.clone();
    flipped[200] ^= 1; // inside the header section's neighbourhood: the box or header
    std::fs::write(dir.join("flipped.rst"), &flipped).unwrap();
    std::fs::write(dir.join("text.rst"), "units si\n").unwrap();
    for (file, want) in [
        ("cut.rst", "truncated"),
        ("flipped.rst", "checksum mismatch"),
        ("text.rst", "header"),
        ("missing.rst", "cannot open"),
    ] {
        std::fs::write(dir.join("in.lmp"), format!("read_restart {file}\n")).unwrap();
        let o = meniscus(&dir, 1, "in.lmp").output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{file}: {err}");
        assert!(
            err.contains("in.lmp:1:14: error: read_restart") && err.contains(want),
            "{file}: {err}"
        );
        if want == "truncated" || want == "checksum mismatch" {
            assert!(err.contains("section "), "{file}: {err}");
        }
    }
}

#[test]
fn input_that_is_not_text_is_an_error_at_its_line_and_column() {
    let r = Run::new("not-text")
        .file("bin.lmp", "units si\nab\u{0}cd\n")
        .script("units si\ninclude bin.lmp\n");
    std::fs::write(r.dir.join("utf.lmp"), b"units si\ndim\xffension 2\n").unwrap();
    let o = r.run(&[]);
    assert_eq!(o.code, 1);
    assert!(
        o.stderr.contains("bin.lmp:2:3: error:") && o.stderr.contains("NUL"),
        "{}",
        o.stderr
    );
    let o = meniscus(&r.dir, 1, "utf.lmp").output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        err.contains("utf.lmp:2:4: error:") && err.contains("0xff"),
        "{err}"
    );
}
