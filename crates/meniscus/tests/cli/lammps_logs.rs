//! Parity with the logs current LAMMPS publishes beside the examples of its SPH package
//! (lammps/lammps, examples/PACKAGES/sph/*/log.26Oct2026.*.g++.1, one MPI task): short
//! scripts of our own, in current LAMMPS's spelling (`atom_style sph`, `fix sph`,
//! `fix sph/stationary`, `compute sph/e/atom`, `set ... sph/e`, `sph/rho`), with the set-up
//! facts the logged numbers depend on (box, lattice, regions, masses, coefficients, step),
//! whose thermo must equal the log's printed digits. Only the rows meniscus reproduces are
//! here; docs/notes/lammps-parity.md lists every example's difference and its reason.
//!
//! Tolerance: none. A value is compared with the log's printed text (8 significant digits)
//! after both are read as numbers, so a test fails at the first digit that differs.

use crate::common::{assert_thermo_digits, thermo_rows as thermo, Run};

/// Runs `script` and asserts that the columns `cols` (0 is the step) of the rows of the
/// first thermo table equal `log` (the log's rows as it prints them, every column), row by
/// row. Returns the run's standard output.
fn assert_log_rows(name: &str, script: &str, cols: &[usize], log: &str) -> String {
    assert_thermo_digits(name, script, cols, log, "LAMMPS's log")
}

/// The counts of the `Created N atoms` and `N settings made` lines, in order.
fn counts(stdout: &str, what: &str) -> Vec<usize> {
    stdout
        .lines()
        .filter_map(|l| match what {
            "created" => l.trim().strip_prefix("Created ")?.strip_suffix(" atoms"),
            _ => l
                .trim()
                .split(" settings made")
                .next()
                .filter(|_| l.contains("settings made")),
        })
        .filter_map(|n| n.parse().ok())
        .collect()
}

const HEAT_BAR: &str = "\
# A bar of 100 x 10 particles, cold (e = 1) on the left half, hot (e = 2) on the right;
# the particles stay put, only their internal energy evolves by conduction.
units           si
dimension       2
atom_style      sph
boundary        f p p
lattice         sq 0.01
region          bar block 0 1 0 0.1 -0.0005 0.0005 units box
create_box      1 bar
create_atoms    1 region bar
mass            * 1.0e-5
region          coldhalf block INF 0.499 INF INF INF INF units box
group           cold region coldhalf
group           hot subtract all cold
set             group cold sph/e 1.0
set             group hot sph/e 2.0
set             group all sph/rho 0.1
pair_style      sph/heatconduction
pair_coeff      * * 1.0e-4 0.02
neighbor        0.002 bin
fix             still all sph/stationary
compute         u all sph/e/atom
compute         utotal all reduce sum c_u
thermo_style    custom step temp c_utotal
thermo          10
timestep        0.025
run             160
";

/// The 2-D heat-conduction example: 1000 particles, 500 of each energy, and the summed
/// energy conserved at every logged row (conduction itself is checked against the reference
/// by the strip of the parity suite, the log prints only the sum).
#[test]
fn heat_conduction_bar_gives_the_log_digits() {
    // log.26Oct2026.sph_heat_conduction_2d.g++.1: step temp c_ie, every 10 steps to 160.
    let log: String = (0..=160)
        .step_by(10)
        .map(|s| format!("{s} 0 1500\n"))
        .collect();
    let out = assert_log_rows("logs_heat2d", HEAT_BAR, &[1, 2], &log);
    assert_eq!(counts(&out, "created"), [1000]);
    assert_eq!(counts(&out, "settings"), [500, 500, 1000]);
}

const HEAT_BLOCK: &str = "\
# A block of 100 x 10 x 10 particles, half at e = 1 and half at e = 2, conducting.
units           si
atom_style      sph
boundary        f p p
lattice         sc 0.01
region          block3 block 0 1 0 0.1 0 0.1 units box
create_box      1 block3
create_atoms    1 region block3
mass            1 1.0e-5
region          coldhalf block INF 0.499 INF INF INF INF units box
set             region coldhalf sph/e 1.0
group           cold region coldhalf
group           hot subtract all cold
set             group hot sph/e 2.0
set             type 1 sph/rho 10.0
pair_style      sph/heatconduction
pair_coeff      1 1 1.0e-4 0.02
neighbor        0.002 bin
neigh_modify    every 20 delay 0 check no
fix             still all sph/stationary
compute         u all sph/e/atom
compute         utotal all reduce sum c_u
thermo_style    custom step temp c_utotal
thermo_modify   norm no
thermo          10
timestep        0.025
run             20
";

/// The 3-D heat-conduction example: 10,000 particles, the first logged rows.
#[test]
fn heat_conduction_block_gives_the_log_digits() {
    // log.26Oct2026.sph_heat_conduction_3d.g++.1: step temp c_ie, steps 0 to 20.
    let log = "0 0 15000\n10 0 15000\n20 0 15000\n";
    let out = assert_log_rows("logs_heat3d", HEAT_BLOCK, &[1, 2], log);
    assert_eq!(counts(&out, "created"), [10000]);
    assert_eq!(counts(&out, "settings"), [5000, 5000, 10000]);
}

const SHOCK_TUBE_2D: &str = "\
# Sod's tube on a square lattice of unit spacing: dense gas (rho 1, e 2.5) left of x = 1,
# thin gas (rho 0.25, e 0.625) from x = 1 on; the x ends are shrink-wrapped.
atom_style      sph
dimension       2
boundary        s p p
region          tube block -100 150 -4 4 -0.1 0.1 units box
create_box      2 tube
lattice         sq 1.0
create_atoms    1 region tube
region          thin block 1 INF INF INF INF INF units box
set             region thin type 2
mass            1 1.0
mass            2 0.25
set             type 1 sph/rho 1.0
set             type 1 sph/e 2.5
set             type 2 sph/rho 0.25
set             type 2 sph/e 0.625
pair_style      hybrid/overlay sph/rhosum 1 sph/idealgas
pair_coeff      * * sph/rhosum 4.0
pair_coeff      * * sph/idealgas 0.75 4.0
compute         u all sph/e/atom
compute         usum all reduce sum c_u
compute         kin all ke
variable        total equal c_kin+c_usum
neighbor        0.5 bin
neigh_modify    every 5 delay 0 check yes
fix             gas all sph
fix             flat all setforce NULL 0.0 0.0
thermo_style    custom step c_kin c_usum v_total press
thermo_modify   norm no
timestep        0.05
run             0
";

/// The 2-D shock tube at its first row: LAMMPS's 2008 particles (the lattice points on the
/// shrink-wrapped ends included) and its pressure of the summed densities. The later rows
/// differ by the deliberate ideal-gas sound speed and by LAMMPS's unsymmetrised mixed-type
/// viscosity (docs/notes/lammps-parity.md).
#[test]
fn shock_tube_2d_first_row_gives_the_log_digits() {
    // log.26Oct2026.shock2d.g++.1: step c_ke c_esph v_etot press.
    let log = "0 0 2770 2770 0.5535723\n";
    let out = assert_log_rows("logs_shock2d", SHOCK_TUBE_2D, &[1, 2, 3, 4], log);
    assert_eq!(counts(&out, "created"), [2008]);
    assert_eq!(counts(&out, "settings"), [1200, 808, 808, 1200, 1200]);
}

/// The 3-D shock tube at its first row: 16,064 particles.
#[test]
fn shock_tube_3d_first_row_gives_the_log_digits() {
    let script = SHOCK_TUBE_2D
        .replace("dimension       2\n", "")
        .replace("-4 4 -0.1 0.1 units box", "-4 4 -4 4 units box")
        .replace("lattice         sq 1.0", "lattice         sc 1.0");
    // log.26Oct2026.shock3d.g++.1: step c_ke c_esph v_etot press.
    let log = "0 0 22160 22160 0.55466124\n";
    let out = assert_log_rows("logs_shock3d", &script, &[1, 2, 3, 4], log);
    assert_eq!(counts(&out, "created"), [16064]);
    assert_eq!(counts(&out, "settings"), [9600, 6464, 6464, 9600, 9600]);
}

const CAVITY: &str = "\
# A lid-driven square cavity of side 1 mm: fluid on a square lattice, walls on a
# staggered lattice below and at the sides, a lid strip on top moving at 1 mm/s.
units           si
dimension       2
atom_style      sph
region          domain block -5.0e-5 1.044e-3 -5.0e-5 1.044e-3 -1.0e-6 1.0e-6 units box
create_box      3 domain
lattice         sq 2.5e-5
region          inside block 1.0e-7 9.99e-4 1.0e-7 9.99e-4 INF INF side in units box
create_atoms    1 region inside
lattice         sq2 2.5e-5
region          frame block 1.0e-7 9.99e-4 1.0e-7 INF INF INF side out units box
create_atoms    2 region frame
region          top block INF INF 9.99e-4 INF INF INF side in units box
create_atoms    3 region top
mass            1 4.0e-7
mass            2 2.0e-7
mass            3 2.0e-7
set             group all sph/rho 1000.0
group           liquid type 1
group           wall type 2
group           lid type 3
group           moving union liquid lid
pair_style      hybrid sph/taitwater/morris
pair_coeff      * * sph/taitwater/morris 1000.0 0.1 1.0e-3 6.5e-5
pair_coeff      2 3 none
velocity        lid set 1.0e-3 0 0 units box
fix             drive lid setforce 0 0 0
fix             flow moving sph
fix             fixed wall sph/stationary
compute         u all sph/e/atom
compute         usum all reduce sum c_u
compute         kin all ke
variable        total equal c_kin+c_usum
thermo_style    custom step c_usum v_total press
thermo          100
neighbor        3.0e-6 bin
timestep        5.0e-5
run             200
";

/// The cavity example: LAMMPS's 1521 + 593 + 176 particles, the first row whole and the
/// pressure of the next two (every logged pressure of its 4000 steps agrees). The summed energy
/// differs after the first step by a constant 3.85e-14 (docs/notes/lammps-parity.md).
#[test]
fn cavity_pressure_gives_the_log_digits() {
    // log.26Oct2026.cavity_flow.g++.1: step c_esph v_etot press.
    let log = "\
        0   0              1.76e-11       1.470544e-05
      100   2.3479313e-11  4.5328e-11     4.6140567e-05
      200   4.3378256e-11  6.697001e-11   0.00012100987";
    let out = Run::new("logs_cavity").script(CAVITY).run(&[]);
    out.ok();
    let got = thermo(&out.stdout);
    let want: Vec<Vec<f64>> = log
        .lines()
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(got.len(), want.len(), "{}", out.stdout);
    assert_eq!(got[0][1..], want[0][1..], "step 0\n{}", out.stdout);
    for (g, w) in got.iter().zip(&want) {
        assert_eq!(g[3], w[3], "step {} press\n{}", w[0], out.stdout);
    }
    assert_eq!(counts(&out.stdout, "created"), [1521, 593, 176]);
}

/// Current LAMMPS's per-atom names `esph` and `desph` are the internal energy and its rate:
/// a dump column spelt either way gives the same text, and a misspelt one is still refused
/// where it stands.
#[test]
fn current_per_atom_names_are_the_energy_and_its_rate() {
    let base = HEAT_BAR.replace("run             160", "run             2");
    let script = format!("{base}dump d all custom 2 out.dump id esph e desph de\nrun 2\n");
    let out = Run::new("logs_esph").script(&script).run(&[]);
    out.ok();
    let text = out.read("out.dump");
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip_while(|l| !l.starts_with("ITEM: ATOMS"))
        .skip(1)
        .take_while(|l| !l.starts_with("ITEM:"))
        .map(|l| l.split_whitespace().collect())
        .collect();
    assert_eq!(rows.len(), 1000, "{text}");
    assert!(rows.iter().all(|r| r[1] == r[2] && r[3] == r[4]), "{text}");
    assert!(
        rows.iter().any(|r| r[3] != "0"),
        "desph is the rate: {text}"
    );

    let bad = format!("{base}dump d all custom 2 out.dump id esp\n");
    let out = Run::new("logs_esp").script(&bad).run(&[]);
    assert_ne!(out.code, 0);
    let line = bad.lines().count();
    assert!(
        out.stderr.contains(&format!("in.lmp:{line}:"))
            && out
                .stderr
                .contains("error: dump custom: unknown column 'esp'"),
        "{}",
        out.stderr
    );
}
