//! Parity with the reference program (lammps-sph-multiphase, revision 1fa89e125), whose
//! single-phase numbers equal current LAMMPS's logs to every printed digit: short scripts of
//! our own, written after the reference's examples, whose thermo must equal the reference's
//! printed digits. The expected figures were produced by the reference built beside meniscus
//! (serial `Makefile.serial` with `-O3 -std=gnu++98 -fpermissive`, the USER-SPH package, the
//! STUBS MPI library) with `lmp_serial -in SCRIPT -log none`, SCRIPT the text of each test.
//! docs/notes/lammps-parity.md is the journal of the comparison and of each deviation.
//!
//! Tolerance: none. Each value is compared with the reference's printed text (8 significant
//! digits), so a test fails at the first digit that differs. Where a known difference keeps
//! the digits apart, the test is ignored with the reason; the lead switches it on when the
//! difference is removed or switched off.

use crate::common::{assert_thermo_digits, thermo_rows as thermo, Run};

/// Runs `script` and asserts that the thermo columns `cols` (0 is the step) of every row
/// equal the reference's printed `want` (rows of all columns, as the reference prints them).
/// Returns the run's standard output.
fn assert_thermo(name: &str, script: &str, cols: &[usize], want: &str) -> String {
    assert_thermo_digits(name, script, cols, want, "reference")
}

/// The particles each `create_atoms` reports.
fn created(stdout: &str) -> Vec<usize> {
    stdout
        .lines()
        .filter_map(|l| l.trim().strip_prefix("Created "))
        .filter_map(|l| l.strip_suffix(" atoms"))
        .filter_map(|n| n.parse().ok())
        .collect()
}

const HEAT: &str = "\
# conduction between a hot and a cold half of a 2-D strip (Brookshaw Laplacian)
dimension       2
units           si
atom_style      meso
boundary        f p p
lattice         sq 0.01
region          box block 0 40 0 6 -0.05 0.05
create_box      1 box
create_atoms    1 box
mass            1 1.0e-5
region          cold block EDGE 19.9 EDGE EDGE EDGE EDGE
set             group all meso_e 2.0
set             region cold meso_e 1.0
set             group all meso_rho 0.1
group           cold region cold
pair_style      sph/heatconduction
pair_coeff      1 1 1.0e-4 2.0e-2
compute         e all meso_e/atom
compute         ecold cold reduce sum c_e
compute         etot all reduce sum c_e
thermo          20
thermo_style    custom step c_ecold c_etot
neighbor        0.2e-2 bin
fix             hold all meso/stationary
timestep        0.025
run             100
";

/// The heat-conduction example's physics (fixed ends, a periodic width): the energy that
/// crosses into the cold half, step by step, to the reference's digits; 240 particles.
#[test]
fn heat_conduction_strip_gives_the_reference_digits() {
    assert_thermo(
        "parity_heat",
        HEAT,
        &[0, 1, 2],
        "
           0          120          360
          20    122.04927          360
          40    123.16841          360
          60    123.98279          360
          80    124.65341          360
         100    125.23769          360",
    );
}

const DAM: &str = "\
# a small water column collapsing under gravity between fixed walls, variable time step
dimension       2
units           lj
atom_style      meso
boundary        f f p
region          box block 0 1.0 0 0.8 -0.001 0.001 units box
create_box      2 box
lattice         sq 2500
region          water block 0.07 0.4 0.07 0.5 EDGE EDGE units box
create_atoms    1 region water
region          inner block 0.05 0.95 0.05 EDGE EDGE EDGE side out units box
create_atoms    2 region inner
mass            1 0.4
mass            2 0.4
set             group all meso_rho 1000.0
group           water type 1
group           walls type 2
pair_style      hybrid/overlay sph/rhosum 1 sph/taitwater
pair_coeff      * * sph/taitwater 1000.0 10.0 1.0 0.05
pair_coeff      1 1 sph/rhosum 0.05
fix             g water gravity -9.81 vector 0 1 0
fix             flat all enforce2d
compute         e all meso_e/atom
compute         esum all reduce sum c_e
fix             dt all dt/reset 1 NULL 0.0005 0.0002 units box
fix             move water meso
fix             hold walls meso/stationary
thermo          20
thermo_style    custom step ke c_esum press time dt
thermo_modify   norm no
neighbor        0.01 bin
neigh_modify    every 1 delay 0 check yes
run             100
";

/// The water_collapse example's physics (Tait water summed density, stationary walls,
/// gravity, `fix dt/reset` from the first step): every column to the reference's digits.
#[test]
fn dam_break_with_a_variable_step_gives_the_reference_digits() {
    let stdout = assert_thermo(
        "parity_dam",
        DAM,
        &[0, 1, 2, 3, 4, 5],
        "
           0            0            0   -537.53738            0       0.0005
          20    7.5091355   -7.4661947   -224.09296 0.0033169505 0.00011554591
          40    5.7200214   -5.4860695   -129.24198 0.0056800296 0.00012755956
          60    3.8688881    -3.266507   -44.914746 0.0086637524 0.00018189195
          80    3.8387339     -2.38397    7.1493535  0.013340588 0.00030069123
         100    5.2309269   -1.9339384    27.897521  0.020192222 0.00036524221",
    );
    assert_eq!(created(&stdout), [374, 335]);
}

const SHOCK: &str = "\
# a 2-D ideal-gas Riemann problem: one type, uniform density, pressure 1 | 0.25
atom_style      meso
dimension       2
boundary        s p p
region          box block -40 60 -4 4 -0.1 0.1 units box
create_box      1 box
lattice         sq 1.0
create_atoms    1 box
mass            1 1
region          high block EDGE 0.0 EDGE EDGE EDGE EDGE units box
set             group all meso_e 0.625
set             region high meso_e 2.5
set             group all meso_rho 1.0
pair_style      hybrid/overlay sph/rhosum 1 sph/idealgas
pair_coeff      * * sph/rhosum 4.0
pair_coeff      * * sph/idealgas 0.75 4.0
compute         e all meso_e/atom
compute         esum all reduce sum c_e
compute         ke all ke
variable        etot equal c_ke+c_esum
neighbor        0.5 bin
neigh_modify    every 5 delay 0 check yes
thermo          10
thermo_style    custom step c_ke c_esum v_etot press
thermo_modify   norm no
fix             move all meso
fix             line all setforce NULL 0.0 0.0
timestep        0.05
run             40
";

/// The reference's thermo of [`SHOCK`].
const SHOCK_WANT: &str = "
           0            0         1120         1120   0.55743437
          10   0.83167314    1119.1682    1119.9999   0.55888499
          20     3.156938    1116.8427    1119.9996   0.55899146
          30     6.515884    1113.4834    1119.9993   0.55926708
          40    10.339168    1109.6598     1119.999   0.55832597";

/// The shock-tube example's set-up: the particles on the shrink-wrapped ends, the summed
/// density, the ideal-gas pressure and its pair virial at step 0.
#[test]
fn shock_tube_step_zero_gives_the_reference_digits() {
    let out = Run::new("parity_shock0").script(SHOCK).run(&[]);
    out.ok();
    assert_eq!(created(&out.stdout), [808]);
    let got = thermo(&out.stdout);
    assert_eq!(got[0], [0.0, 0.0, 1120.0, 1120.0, 0.55743437]);
}

/// With `sph/idealgas reference` (the reference's sound speed, the only change to the
/// script the reference ran) ke, Σe and their sum agree to every digit over the run; `press`
/// still differs by the neighbour schedule (below).
#[test]
fn shock_tube_with_the_reference_sound_speed_gives_the_reference_digits() {
    let plain = "pair_style      hybrid/overlay sph/rhosum 1 sph/idealgas\n";
    assert!(SHOCK.contains(plain));
    let script = SHOCK.replace(
        plain,
        "pair_style      hybrid/overlay sph/rhosum 1 sph/idealgas reference\n",
    );
    assert_thermo("parity_shock_c", &script, &[0, 1, 2, 3], SHOCK_WANT);
}

/// The whole short run under `arithmetic reference`, every column `press` included. By
/// default it differs by the artificial viscosity's sound speed (meniscus √(γ(γ−1)u), the
/// reference √((γ−1)u)): ke 2.5e-3 apart at step 40; and `press` (1.6e-3) by the neighbour
/// schedule, whose rebuilds move the shrink-wrapped faces and so the volume. The switch
/// takes both from the reference (`sph/idealgas` as `sph/idealgas reference`, the lists on
/// `neigh_modify every 5 delay 0 check yes`).
#[test]
fn shock_tube_run_under_the_reference_switch_gives_the_reference_digits() {
    let script = format!("arithmetic reference\n{SHOCK}");
    assert_thermo("parity_shock", &script, &[0, 1, 2, 3, 4], SHOCK_WANT);
}

const POISEUILLE: &str = "\
# body-force driven channel flow, the force reversed in the upper half (periodic box)
dimension       2
units           si
atom_style      meso/multiphase
boundary        p p p
region          box block 0 5e-4 0 2e-3 0 1e-4 units box
create_box      1 box
lattice         sq 1e-4 origin 0.5 0.5 0.0
create_atoms    1 region box
set             group all meso_rho 1000
set             group all mass 1e-5
fix             move all meso
neighbor        0 bin
neigh_modify    delay 0 every 1
pair_style      hybrid/overlay sph/rhosum/multiphase 1 sph/taitwater/multiphase
pair_coeff      * * sph/taitwater/multiphase 1000 1.25e-4 1e-3 1.0 3e-4 0.0
pair_coeff      * * sph/rhosum/multiphase 3e-4
timestep        1e-3
variable        fx atom mass*1e-4*((y<1e-3)-(y>1e-3))
fix             drive all addforce v_fx 0.0 0.0
fix             flat all enforce2d
thermo          50
thermo_style    custom step ke press
run             200
";

/// The reference's thermo of [`POISEUILLE`].
const POISEUILLE_WANT: &str = "
           0            0 1.5636537e-05
          50 6.4777864e-15 1.5642909e-05
         100 1.6744254e-14 1.565314e-05
         150 2.5433316e-14 1.5661767e-05
         200 3.1667484e-14 1.5667921e-05";

/// The Poiseuille example's flow (multiphase summed density and Tait pressure, Morris-type
/// viscosity, a body force): the kinetic energy to the reference's digits; 100 particles.
#[test]
fn poiseuille_kinetic_energy_gives_the_reference_digits() {
    let stdout = assert_thermo("parity_poiseuille", POISEUILLE, &[0, 1], POISEUILLE_WANT);
    assert_eq!(created(&stdout), [100]);
}

/// `press` under `arithmetic reference`: every column to the reference's digits. By
/// default `press` differs from the first step on (1.2e-5 of it): meniscus's ghosts carry the
/// density summed this step, the reference's `sph/rhosum/multiphase` forwards none (the
/// switch keeps the ghosts of the step's start). The virial is LAMMPS's Σ f·r of the whole
/// pair force, the viscous force included, by default too.
#[test]
fn poiseuille_pressure_under_the_reference_switch_gives_the_reference_digits() {
    let script = format!("arithmetic reference\n{POISEUILLE}");
    assert_thermo("parity_poiseuille_p", &script, &[0, 1, 2], POISEUILLE_WANT);
}

const CAVITY: &str = "\
# a lid-driven square cavity: fluid, still walls, a lid strip moved at constant speed
dimension       2
units           si
atom_style      meso
boundary        f f p
region          box block -0.1e-3 0.55e-3 -0.1e-3 0.6e-3 -1e-6 1e-6 units box
create_box      3 box
region          fluid block 0.0001e-3 0.4999e-3 0.0001e-3 0.4999e-3 EDGE EDGE side in units box
lattice         sq 0.025e-3
create_atoms    1 region fluid
region          walls block 0.0001e-3 0.4999e-3 0.0001e-3 EDGE EDGE EDGE side out units box
lattice         sq2 0.025e-3
create_atoms    2 region walls
region          lid block EDGE EDGE 0.4999e-3 EDGE EDGE EDGE side in units box
create_atoms    3 region lid
group           fluid type 1
group           walls type 2
group           lid type 3
group           moving union fluid lid
mass            * 2.0e-7
mass            1 4.0e-7
set             group all meso_rho 1000.0
pair_style      hybrid sph/taitwater/morris
pair_coeff      * * sph/taitwater/morris 1000 0.1 1.0e-3 6.5e-5
pair_coeff      2 3 none
compute         e all meso_e/atom
compute         esum all reduce sum c_e
compute         ke all ke
variable        etot equal c_ke+c_esum
compute         efluid fluid reduce sum c_e
compute         kfluid fluid ke
velocity        lid set 0.001 0.0 0.0 units box
fix             lidforce lid setforce 0.0 0.0 0.0
fix             move moving meso
fix             hold walls meso/stationary
thermo          50
thermo_style    custom step c_esum v_etot c_efluid c_kfluid
thermo_modify   norm no
neighbor        3.0e-6 bin
timestep        5.0e-5
run             200
";

/// The cavity example's set-up: the three lattices' particle counts (the walls' and the
/// lid's corner particles lie on one another, as in the reference).
#[test]
fn cavity_particle_counts_are_the_reference_counts() {
    let out = Run::new("parity_cavity_n").script(CAVITY).run(&[]);
    out.ok();
    assert_eq!(created(&out.stdout), [361, 539, 208]);
    let got = thermo(&out.stdout);
    assert_eq!(got[0], [0.0, 0.0, 2.08e-11, 0.0, 0.0]);
}

/// The cavity's fluid: `pair_coeff 2 3 none` under `pair_style hybrid` removes the walls–lid
/// pair (`ForceField::clear_pair`), and the fluid's columns agree with the reference's to
/// every digit over 200 steps. Before, the pair stayed, the coincident corner particles
/// heated each other at |Δv| = 0.001 m/s, and the fluid's Σe and kinetic energy were 1.8e-1
/// and 4.3e-1 apart (the whole Σe 30×: 8.06e-10 against 2.64e-11). The whole Σe (column 1)
/// still differs by the 5.56e-14 that the reference's walls and lid each gain at the set-up
/// step only, so it is not compared here.
#[test]
fn cavity_fluid_energy_gives_the_reference_digits() {
    assert_thermo(
        "parity_cavity",
        CAVITY,
        &[0, 3, 4],
        "
           0            0     2.08e-11            0            0
          50 7.0128991e-12 2.8914934e-11 3.8704156e-12 1.1020345e-12
         100 1.2977313e-11 3.5308793e-11 7.4936282e-12 1.5314792e-12
         150 1.9521263e-11 4.1949416e-11 1.1402629e-11 1.6281533e-12
         200 2.6446681e-11 4.9085688e-11 1.5493054e-11 1.8390072e-12",
    );
}

/// `fix setmeso ... noregion R` with a variable value: the reference sets the particles
/// inside R (it honours `noregion` only for a constant); meniscus sets those outside, and
/// under `arithmetic reference` those inside. 10 × 10 particles at e = 1, 30 of them in R,
/// the others set to e = 3: Σe = 240; the reference prints 160 (`lmp_serial -in SCRIPT
/// -log none`, SCRIPT the text below without its first line; with the constant 3.0 in place of
/// v_hot it prints 240).
#[test]
fn setmeso_noregion_with_a_variable_under_the_reference_switch_gives_the_reference_digits() {
    let script = |switch: &str| {
        format!(
            "{switch}
units          lj
dimension      2
atom_style     meso
boundary       p p p
lattice        sq 1.0
region         box block 0 10 0 10 -0.5 0.5
create_box     1 box
create_atoms   1 box
mass           1 1.0
set            group all meso_e 1.0
set            group all meso_rho 1.0
pair_style     sph/heatconduction
pair_coeff     * * 0.0 1.5
region         left block 0 2 EDGE EDGE EDGE EDGE
variable       hot equal 3.0
fix            hold all setmeso meso_e v_hot noregion left
fix            move all meso
compute        e all meso_e/atom
compute        esum all reduce sum c_e
thermo_style   custom step c_esum
thermo         1
thermo_modify  norm no
run            2
"
        )
    };
    assert_thermo(
        "setmeso_noregion_reference",
        &script("arithmetic reference"),
        &[0, 1],
        "0 160\n1 160\n2 160",
    );
    assert_thermo(
        "setmeso_noregion",
        &script("arithmetic meniscus"),
        &[0, 1],
        "0 240\n1 240\n2 240",
    );
}
