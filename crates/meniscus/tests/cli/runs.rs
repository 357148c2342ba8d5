//! Scripts that run: the lecture's contact-angle example at tiny resolution, dump and
//! thermo contents, `-var`, `run ... every` with quit, data files, standard input,
//! blow-ups.

use crate::common::Run;
use std::path::Path;

/// A small two-phase box: 10 × 10 particles, a square of type 2 inside.
const BOX: &str = "units si
dimension 2
atom_style meso/multiphase
boundary p p p
variable dx equal 0.1
variable h equal 3*${dx}
region box block 0 1 0 1 -0.01 0.01 units box
create_box 2 box
lattice sq ${dx} origin 0.5 0.5 0
create_atoms 1 box
region sq block 0.3 0.7 0.3 0.7 INF INF units box
set region sq type 2
set group all mass $(v_dx^2)
set group all meso_rho 1.0
pair_style hybrid/overlay sph/rhosum/multiphase 1 sph/colorgradient 1 sph/taitwater/multiphase sph/surfacetension
pair_coeff * * sph/rhosum/multiphase ${h}
pair_coeff 1 1 sph/colorgradient ${h} 0
pair_coeff 2 2 sph/colorgradient ${h} 0
pair_coeff 1 2 sph/colorgradient ${h} 1.0
pair_coeff * * sph/taitwater/multiphase 1 10 0.05 1 ${h} 0
pair_coeff * * sph/surfacetension ${h}
fix integrate all meso
compute rho all meso_rho/atom
compute cg all meso_colorgradient/atom
timestep 1e-3
";

/// The lecture's contact-angle scripts (examples/contact_angle) in a fresh run directory, each
/// passed through `edit(name, text)`.
fn lecture_scripts(name: &str, edit: impl Fn(&str, String) -> String) -> Run {
    let ex = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/contact_angle");
    let mut run = Run::new(name);
    for f in [
        "droplet.lmp",
        "case1.lmp",
        "case2.lmp",
        "common.lmp",
        "settimestep.lmp",
        "2d-image.lmp",
    ] {
        let text = std::fs::read_to_string(ex.join(f)).unwrap();
        run = run.file(f, &edit(f, text));
    }
    run
}

/// Runs the lecture's droplet.lmp, case 2, at `nx` without images, on the scripts as `edit`
/// changes them (file name, text), with `extra` arguments; checks that it succeeded and
/// returns the run (its folder holds the outputs under `out/`) and what it printed.
fn run_lecture_case2(
    name: &str,
    nx: u32,
    edit: impl Fn(&str, String) -> String,
    extra: &[&str],
) -> (Run, String) {
    let run = lecture_scripts(name, edit);
    let nx = nx.to_string();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_meniscus"))
        .current_dir(&run.dir)
        .args([
            "-in",
            "droplet.lmp",
            "-var",
            "icase",
            "2",
            "-var",
            "dname",
            "out",
        ])
        .args(["-var", "nx", &nx, "-var", "image", "none", "-log", "none"])
        .args(extra)
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{out}\n{err}");
    (run, out)
}

#[test]
fn lecture_contact_angle_at_tiny_resolution() {
    let run = lecture_scripts("contact_angle", |_, text| text);
    let r = run.run(&[]);
    let _ = r;
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_meniscus"));
    let o = cmd
        .current_dir(&run.dir)
        .args([
            "-in",
            "droplet.lmp",
            "-var",
            "icase",
            "1",
            "-var",
            "dname",
            "out",
            "-var",
            "nx",
            "12",
            "-log",
            "none",
            "--threads",
            "2",
        ])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let out = run.dir.join("out");
    // 18 x 18 lattice sites, 3 wall rows at the bottom and 3 at the top
    let first = std::fs::read_to_string(out.join("dump00000000.dat")).unwrap();
    assert!(first.contains("ITEM: NUMBER OF ATOMS\n324\n"), "{first}");
    assert!(first.contains("ITEM: ATOMS id type x y z vx vy vz c_rho c_colour\n"));
    let walls = first
        .lines()
        .skip(9)
        .filter(|l| l.split(' ').nth(1) == Some("3"))
        .count();
    assert_eq!(walls, 6 * 18);
    let rg = std::fs::read_to_string(out.join("rg.dat")).unwrap();
    let rows: Vec<Vec<f64>> = rg
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(!rows.is_empty());
    assert!(
        rows.iter()
            .all(|r| r.len() == 3 && r.iter().all(|x| x.is_finite())),
        "{rg}"
    );
    assert!(std::fs::read_to_string(out.join("log.lammps"))
        .unwrap()
        .contains("Loop time of"));
    assert!(out.join("droplet.dat").exists());
}

/// The angle input through the lecture's own script: `droplet.lmp` with `sph/contactangle`
/// added to its `pair_style` line and one `pair_coeff` line, at nx = 40, case 2 (whose pair
/// tensions alone give Young's 60°). Law: the droplet meets the wall at the input 45°.
/// Measured: 45.19° (mean of the circle-fit column of `angle-run.dat` over the second half of
/// the run, 6 frames, scatter 1.2° between them); the same script without the two lines sits
/// at 58.9° (README's first command). Tolerance 3.5°: three times that scatter, well short of
/// the 14° by which a script that ignored the contact-angle line would miss.
#[test]
fn angle_input_through_the_lecture_script() {
    let edit = |f: &str, mut text: String| {
        if f == "droplet.lmp" {
            let style = "sph/taitwater/multiphase sph/surfacetension\n";
            assert!(
                text.contains(style),
                "droplet.lmp's pair_style line changed"
            );
            text = text.replacen(
                style,
                "sph/taitwater/multiphase sph/surfacetension sph/contactangle\n",
                1,
            );
            let coeff = "pair_coeff    * * sph/surfacetension ${h}\n";
            assert!(
                text.contains(coeff),
                "droplet.lmp's surfacetension coefficient changed"
            );
            text = text.replacen(
                coeff,
                "pair_coeff    * * sph/surfacetension ${h}\npair_coeff    ${drop} ${wall} sph/contactangle 45 ${gas}\n",
                1,
            );
        }
        text
    };
    let (run, _) = run_lecture_case2("contact_angle_input", 40, edit, &["--threads", "2"]);
    let text = std::fs::read_to_string(run.dir.join("out/angle-run.dat")).unwrap();
    let fit: Vec<f64> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
        .collect();
    let late = &fit[fit.len() / 2..];
    let mean = late.iter().sum::<f64>() / late.len() as f64;
    assert!(
        (mean - 45.0).abs() < 3.5,
        "angle {mean:.2}° for the input 45°: {fit:?}"
    );
}

#[test]
fn dump_custom_columns_sorted_ids_and_counts() {
    let s = format!(
        "{BOX}variable speed atom 2*x
dump d all custom 5 dump.*.txt id type x y vx c_rho v_speed
dump_modify d first yes sort id pad 4
dump x all xyz 10 all.xyz
dump_modify x element Gas Drop
run 10
"
    );
    let r = Run::new("dumps").script(&s).run(&[]);
    r.ok();
    for step in ["0000", "0005", "0010"] {
        let t = r.read(&format!("dump.{step}.txt"));
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines[0], "ITEM: TIMESTEP");
        assert_eq!(
            lines[1].parse::<u64>().unwrap(),
            step.parse::<u64>().unwrap()
        );
        assert_eq!(lines[3], "100");
        assert_eq!(lines[4], "ITEM: BOX BOUNDS pp pp pp");
        assert_eq!(lines[8], "ITEM: ATOMS id type x y vx c_rho v_speed");
        let ids: Vec<u64> = lines[9..]
            .iter()
            .map(|l| l.split(' ').next().unwrap().parse().unwrap())
            .collect();
        assert_eq!(ids, (1..=100).collect::<Vec<_>>());
        for l in &lines[9..] {
            let f: Vec<f64> = l.split(' ').map(|x| x.parse().unwrap()).collect();
            assert_eq!(f.len(), 7);
            assert!((f[6] - 2.0 * f[2]).abs() < 1e-4 * (1.0 + f[6].abs()), "{l}");
        }
    }
    let xyz = r.read("all.xyz");
    let frames: Vec<&str> = xyz
        .lines()
        .filter(|l| l.starts_with("Atoms. Timestep:"))
        .collect();
    assert_eq!(frames, ["Atoms. Timestep: 0", "Atoms. Timestep: 10"]);
    assert!(xyz.lines().any(|l| l.starts_with("Drop ")));
}

#[test]
fn thermo_lines_as_lammps_prints_them() {
    let s = format!(
        "{BOX}variable time equal step*dt
compute ke all ke
compute red all reduce max c_rho
thermo_style custom step atoms v_time c_ke c_red
thermo 4
run 8
"
    );
    let r = Run::new("thermo").script(&s).run(&[]);
    r.ok();
    let lines: Vec<&str> = r.stdout.lines().collect();
    let h = lines
        .iter()
        .position(|l| *l == "Step Atoms v_time c_ke c_red ")
        .expect(&r.stdout);
    let rows = &lines[h + 1..h + 4];
    assert!(
        rows[0].starts_with("       0      100            0 "),
        "{:?}",
        rows
    );
    assert!(
        rows[1].starts_with("       4      100        0.004 "),
        "{:?}",
        rows
    );
    assert!(
        rows[2].starts_with("       8      100        0.008 "),
        "{:?}",
        rows
    );
    assert!(
        lines[h + 4].starts_with("Loop time of "),
        "{}",
        lines[h + 4]
    );
    assert!(r.stdout.contains("particle-steps/s"));
}

#[test]
fn var_flags_override_index_variables() {
    let s = "variable nx index 5
variable list index a b c
print \"nx=${nx} first=${list}\"
next list
print \"second=${list}\"
";
    let r = Run::new("vars")
        .script(s)
        .run(&["-var", "nx", "7", "-var", "list", "x", "y"]);
    r.ok();
    assert!(r.stdout.contains("nx=7 first=x"), "{}", r.stdout);
    assert!(r.stdout.contains("second=y"), "{}", r.stdout);
    // long forms work too
    let r = Run::new("vars_long").script(s).run(&["--var", "nx", "9"]);
    r.ok();
    assert!(r.stdout.contains("nx=9 first=a"), "{}", r.stdout);
}

#[test]
fn run_every_quit_stops_cleanly() {
    let s = format!(
        "{BOX}thermo 5
run 100 every 10 \"print 'at step $(step)'\" \"if $(step)>=30 then 'quit 3'\"
print \"never here\"
"
    );
    let r = Run::new("every").script(&s).run(&[]);
    assert_eq!(r.code, 3, "{}\n{}", r.stdout, r.stderr);
    assert!(r.stdout.contains("at step 10") && r.stdout.contains("at step 30"));
    assert!(!r.stdout.contains("at step 40"));
    assert!(!r.stdout.contains("never here"));
}

#[test]
fn write_data_reads_back_exactly() {
    let s = format!(
        "{BOX}velocity all set 0.5 NULL 0 units box
run 3
write_data a.data
clear
units si
dimension 2
atom_style meso/multiphase
boundary p p p
read_data a.data
write_data b.data
"
    );
    let r = Run::new("data").script(&s).run(&[]);
    r.ok();
    let a = r.read("a.data");
    let b = r.read("b.data");
    assert!(a.contains("Atoms # meso/multiphase"));
    // same but for the step in the first line
    assert_eq!(
        a.lines().skip(1).collect::<Vec<_>>(),
        b.lines().skip(1).collect::<Vec<_>>()
    );
}

#[test]
fn script_from_standard_input() {
    let r = Run::new("stdin")
        .script("variable a equal 2+3\nprint \"a=${a}\"\n")
        .run(&["<"]);
    r.ok();
    assert!(r.stdout.contains("a=5"));
}

#[test]
fn blow_up_writes_the_last_good_state() {
    // no walls and fixed faces: particles leave the box in the first step (the engine
    // stops at the first particle outside a fixed face)
    let s = format!(
        "{}timestep 0.1\nlog run.log\nrun 200\n",
        BOX.replace("boundary p p p", "boundary f f p")
    );
    let r = Run::new("blowup").script(&s).run(&[]);
    assert_eq!(r.code, 1, "{}\n{}", r.stdout, r.stderr);
    assert!(r.stderr.contains("blow-up at step"), "{}", r.stderr);
    assert!(r.stderr.contains("meniscus.last_good.data"), "{}", r.stderr);
    let t = r.read("meniscus.last_good.data");
    assert!(t.contains("100 atoms"));
}

#[test]
fn list_commands_help_and_version() {
    for flag in ["--help", "--version", "--list-commands"] {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_meniscus"))
            .arg(flag)
            .output()
            .unwrap();
        assert!(o.status.success(), "{flag}");
    }
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_meniscus"))
        .arg("--bogus")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
}

/// Case 2 at `nx` with common.lmp edited by `edit`: what the program printed.
fn lecture_case2(name: &str, nx: u32, edit: impl Fn(String) -> String) -> String {
    let edit = |f: &str, text: String| if f == "common.lmp" { edit(text) } else { text };
    run_lecture_case2(name, nx, edit, &[]).1
}

/// common.lmp with the gas's and the droplet's sound speed set to `c`.
fn with_sound_speed(text: String, c: f64) -> String {
    for v in ["c_g", "c_d"] {
        let line = format!("variable      {v} equal 10.0\n");
        assert!(text.contains(&line), "common.lmp's {v} line changed");
    }
    text.replace("equal 10.0\n", &format!("equal {c}\n"))
}

/// Case 2 at nx = 40 with sound speed `c`, run to the end.
fn lecture_case2_with_sound_speed(c: f64) -> String {
    lecture_case2(&format!("compression_c{c}"), 40, |t| with_sound_speed(t, c))
}

/// The weakly compressible check after a run. Law: under a fixed pressure (here the
/// droplet's Laplace pressure α/R) the Tait EOS compresses a fluid by δ ≈ p/(ρ₀c²), so halving
/// the sound speed quadruples δ. Measured: case 2 at nx = 40 with the lecture's c = 10 has the
/// droplet 3.1 % dense (below the 5 % threshold: no warning); with c = 5 it is about four times
/// that, so the program must warn about type 2 (the droplet) and only it, and the sound speed it
/// suggests for 1 % must be close to the one the c = 10 run implies, 10·√3.1 ≈ 17.7. The band
/// 14–22 allows for the Tait law's nonlinearity at 12 % and the softer droplet's other shape.
#[test]
fn compressed_droplet_warns_with_the_sound_speed_that_fixes_it() {
    let stiff = lecture_case2_with_sound_speed(10.0);
    assert!(!stiff.contains("WARNING: type"), "{stiff}");
    let soft = lecture_case2_with_sound_speed(5.0);
    let warnings: Vec<&str> = soft
        .lines()
        .filter(|l| l.starts_with("WARNING: type"))
        .collect();
    assert_eq!(warnings.len(), 1, "{soft}");
    let w = warnings[0];
    assert!(w.starts_with("WARNING: type 2 is on average"), "{w}");
    let suggested: f64 = w
        .split("c0 = ")
        .nth(2)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no suggested sound speed in: {w}"));
    assert!((14.0..22.0).contains(&suggested), "{w}");
}

/// Case 2 at `nx` with sound speed `c` for zero steps (t_end = 0: the set-up, whose colour
/// pass the tension check reads).
fn lecture_setup_only(nx: u32, c: f64) -> String {
    lecture_case2(&format!("tension_nx{nx}_c{c}"), nx, |text| {
        let t_end = "variable      t_end equal 0.5\n";
        assert!(text.contains(t_end), "common.lmp's t_end line changed");
        with_sound_speed(text.replace(t_end, "variable      t_end equal 0\n"), c)
    })
}

/// The tensile check at set-up. Law: the surface stress of an interface particle scales as
/// α/dx (the colour gradient's jump over one kernel), the background pressure as ρc²; the
/// interface is under net tension where the first exceeds the second. The lecture's case at
/// nx = 121, c = 10 sits at 0.64 (no warning); at nx = 241 twice that, 1.28, so both fluids
/// (types 1 and 2) must be warned about, with the c that restores 0.64, 10·√2 ≈ 14.1 (band
/// 13–15.5 for the interface's particle-scale position on the lattice); with c = 15 at
/// nx = 241 the ratio is 0.57 and nothing is printed.
#[test]
fn interface_under_net_tension_warns_at_setup() {
    let ok = lecture_setup_only(121, 10.0);
    assert!(!ok.contains("WARNING: the surface stress"), "{ok}");
    let fine = lecture_setup_only(241, 10.0);
    let warnings: Vec<&str> = fine
        .lines()
        .filter(|l| l.starts_with("WARNING: the surface stress"))
        .collect();
    assert_eq!(warnings.len(), 2, "{fine}");
    for (w, kind) in warnings.iter().zip(["type 1 ", "type 2 "]) {
        assert!(w.contains(kind), "{w}");
        let c: f64 = w
            .split("c0 = ")
            .nth(1)
            .and_then(|s| s.split_whitespace().next())
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("no suggested sound speed in: {w}"));
        assert!((13.0..15.5).contains(&c), "{w}");
    }
    let stiff = lecture_setup_only(241, 15.0);
    assert!(!stiff.contains("WARNING: the surface stress"), "{stiff}");
}
