//! `fix phase_change` through the program: the reference's two-particle script
//! (multiphase_two_atoms/phase_change.lmp, unchanged) against the values derived from
//! reference-physics.md §4.5, a boiling box whose thermo `atoms`, group count, dump and
//! computes follow the new particles, and located errors for bad arguments.

use crate::common::Run;

/// multiphase_two_atoms/phase_change.lmp of the reference, as shipped (comments shortened).
const TWO_ATOMS: &str = "echo               both
dimension          3
units              si
atom_modify        map array sort 0 0
atom_style         meso/multiphase
comm_modify    vel yes
variable          Lx equal 10
variable          h equal 1
variable          alpha equal 1.0
variable          nLx equal -${Lx}
region             box block 0 ${Lx} 0 ${Lx} ${nLx} ${Lx} units box
create_box         2 box
include           in.atoms
set               type 1         mass 10
set               type 2         mass 2
set               type 1         meso_rho 1
set               type 2         meso_rho 1
set               type 1  meso_e 10.0
set               type 2  meso_e 2.0
set               type 1  meso_cv 3.0
set               type 2  meso_cv 1.0
variable          Tc      equal 1
variable         Hwv      equal 1
variable          dr      equal 1
variable          to_mass equal 1
variable          pcutoff equal 1
variable          from_type equal 1
variable          to_type   equal 2
variable          insert_every equal 1
variable          prob     equal 1
pair_style        sph/colorgradient 1
pair_style         sph/colorgradient 1
pair_coeff         1 1     ${h} 0
pair_coeff         2 2     ${h} 0
pair_coeff         1 2     ${h} ${alpha}
fix                fdep all phase_change &
                   ${Tc} ${Tc} ${Hwv} ${dr} ${to_mass} &
                   ${pcutoff} ${from_type} ${to_type} ${insert_every} 123456 ${prob} &
\t\t   region box units box EXTRA
fix                integrate_fix_full all  meso
compute         e_atom all meso_e/atom
compute         de_atom all meso_de/atom
compute         t_atom all  meso_t/atom
neighbor           0 bin
timestep           0
dump              dump_txt all custom 1 dump.*.dat id type x y z vx vy vy mass c_e_atom c_de_atom
fix extra all print 1 &
\"$(c_de_atom[1]) $(c_de_atom[2]) $(c_t_atom[1]) $(c_t_atom[2])\" &
file output.dat screen no
run                1
";

/// What phase_change.mac writes to in.atoms.
const IN_ATOMS: &str =
    "create_atoms 1 single 5 5 5 units box\ncreate_atoms 2 single 5.6 5 5 units box\n";

/// Derived values (reference-physics.md, "phase_change: (5,5,5)"): one new type-2 particle
/// of mass 1 (id 3); the liquid keeps m·e = 100, so m = 9, e = 100/9 (T = 100/27); the
/// vapour and the new particle get e = ½(e − Hwv) = 0.5 with the reference's split (`split
/// half`), (m e − Hwv m_new)/(m + m_new) = 1 with the conserving default. The dump and the
/// printed T carry 6 and 20 significant digits; tolerance 1e-5 relative.
#[test]
fn two_atoms_phase_change_gives_the_derived_values() {
    for (extra, e_v) in [("", 1.0), ("split half", 0.5), ("reference", 0.5)] {
        let r = Run::new("two_atoms_phase_change")
            .file("in.atoms", IN_ATOMS)
            .script(&TWO_ATOMS.replace("EXTRA", extra))
            .run(&[]);
        r.ok();
        let dump = r.read("dump.1.dat");
        let rows: Vec<Vec<f64>> = dump
            .lines()
            .skip_while(|l| !l.starts_with("ITEM: ATOMS"))
            .skip(1)
            .map(|l| l.split_whitespace().map(|w| w.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), 3, "{extra}: {dump}");
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-5 * b.abs();
        // id type x y z vx vy vy mass e de
        let (l, v, new) = (&rows[0], &rows[1], &rows[2]);
        assert_eq!(
            (l[0], v[0], new[0], new[1]),
            (1.0, 2.0, 3.0, 2.0),
            "{extra}"
        );
        assert!(
            close(l[8], 9.0) && close(l[9], 100.0 / 9.0),
            "{extra}: liquid {l:?}"
        );
        assert!(
            close(v[8], 2.0) && close(new[8], 1.0),
            "{extra}: masses {v:?} {new:?}"
        );
        assert!(
            close(v[9], e_v) && close(new[9], e_v),
            "{extra}: energies {v:?} {new:?}"
        );
        let out = r.read("output.dat");
        let t: Vec<f64> = out
            .lines()
            .last()
            .unwrap()
            .split_whitespace()
            .map(|w| w.parse().unwrap())
            .collect();
        assert!(
            close(t[2], 100.0 / 27.0) && close(t[3], e_v),
            "{extra}: {out}"
        );
    }
}

const BOIL: &str = "units si
dimension 2
atom_style meso/multiphase
boundary p p p
region box block 0 1 0 1 -0.01 0.01 units box
create_box 2 box
lattice sq 0.1 origin 0.5 0.5 0
create_atoms 1 box
region disc sphere 0.5 0.5 0 0.2 units box
set region disc type 2
group bubble empty
set type 1 mass 0.01
set type 2 mass 0.001
set group all meso_rho 1.0
set type 1 meso_cv 1.0
set type 2 meso_cv 0.5
set type 1 meso_e 1.0
set type 2 meso_e 0.3
pair_style hybrid/overlay sph/rhosum/multiphase 1 sph/colorgradient 1 sph/heatconduction/multiphase
pair_coeff * * sph/rhosum/multiphase 0.3
pair_coeff 1 1 sph/colorgradient 0.3 0
pair_coeff 2 2 sph/colorgradient 0.3 0
pair_coeff 1 2 sph/colorgradient 0.3 1
pair_coeff * * sph/heatconduction/multiphase 0.01 0.3
fix integrate all meso
";

/// New particles join the fix's group and every output: thermo `atoms` and `count(bubble)`
/// (the group starts empty and holds only created particles) grow together, the fix's values
/// `f_boil[1..4]` count them, and the dump lists every particle with its temperature.
#[test]
fn created_particles_reach_thermo_groups_dumps_computes_and_fix_values() {
    let script = format!(
        "{BOIL}fix boil bubble phase_change 0 0.1 2 0.05 0.001 0.3 1 2 1 4321 0.05 region box
variable nb equal count(bubble)
thermo_style custom step atoms v_nb f_boil[1] f_boil[2] f_boil[3] f_boil[4]
thermo_modify norm no
thermo 10
timestep 0.01
compute t all meso_t/atom
dump d all custom 40 dump.*.dat id type mass c_t
run 40
"
    );
    let r = Run::new("phase_change_outputs").script(&script).run(&[]);
    r.ok();
    let rows: Vec<Vec<f64>> = r
        .stdout
        .lines()
        .skip_while(|l| !l.starts_with("Step"))
        .skip(1)
        .take(5)
        .map(|l| l.split_whitespace().map(|w| w.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 5, "{}", r.stdout);
    for row in &rows {
        assert_eq!(
            row[1] - 100.0,
            row[2],
            "atoms − 100 = count(bubble): {row:?}"
        );
        // f_boil: the events, the vapour mass made (m_new each), the latent heat charged
        // (Hwv = 2 per unit mass) and the held mass (none: the split model holds nothing)
        assert_eq!(row[3], row[2], "events: {row:?}");
        assert!((row[4] - 0.001 * row[3]).abs() < 1e-12, "mass: {row:?}");
        assert!((row[5] - 2.0 * row[4]).abs() < 1e-12, "latent: {row:?}");
        assert_eq!(row[6], 0.0, "held: {row:?}");
    }
    let last = rows[4][1] as usize;
    assert!(last > 100, "no particle created: {}", r.stdout);
    let dump = r.read("dump.40.dat");
    let n = dump
        .lines()
        .skip_while(|l| !l.starts_with("ITEM: ATOMS"))
        .skip(1)
        .count();
    assert_eq!(n, last, "{dump}");
    assert!(dump.contains(&format!("NUMBER OF ATOMS\n{last}\n")));
}

/// Bad arguments: `FILE:LINE:COL: error:` at the word, exit 1, no panic.
#[test]
fn bad_phase_change_arguments_give_located_errors() {
    let fix = "fix b all phase_change 0 0.1 2 0.05 0.001 0.3 1 2 1";
    let cases = [
        ("4321 0.05", "26:11: error: fix phase_change: a region is required (region RID), as in the reference"),
        ("4321 0.05 region box units lattice", "26:80: error: fix phase_change: units lattice is not implemented (nor in the reference)"),
        ("0 0.05 region box", "26:53: error: fix phase_change: seed must be a positive 32-bit integer"),
        ("5 ENERGY", "26:61: error: fix: missing argument 15 (rate)"),
        ("5 0.1 region box model foo", "26:76: error: fix phase_change: unknown value 'foo' for model"),
        ("5 0.1 region nope", "26:66: error: fix: region 'nope' does not exist"),
        ("5 0.1 region box frob 1", "26:70: error: fix phase_change: unknown keyword 'frob'"),
        ("5 -0.1 region box", "26:55: error: fix phase_change: the probability must be zero or positive"),
        ("5 0.1 region box capillary -1", "26:80: error: fix phase_change: capillary must be zero or positive"),
        ("5 0.1 region box model enthalpy front 1.5", "26:91: error: fix phase_change: front (a vapour fraction) must be below 1"),
        ("5 0.1 region box capillary 0.01", "26:11: error: fix phase_change: capillary and front need model enthalpy"),
    ];
    for (tail, want) in cases {
        let r = Run::new("phase_change_errors")
            .script(&format!("{BOIL}{fix} {tail}\n"))
            .run(&[]);
        let first = r.stderr.lines().next().unwrap_or("");
        assert_eq!(r.code, 1, "{tail}: {}", r.stderr);
        assert_eq!(first, format!("in.lmp:{want}"), "{tail}");
        assert!(!r.stderr.contains("panicked"), "{tail}");
    }
    let r = Run::new("phase_change_type")
        .script(&format!(
            "{BOIL}fix b all phase_change 0 0.1 2 0.05 0.001 0.3 1 7 1 5 0.1 region box\nrun 1\n"
        ))
        .run(&[]);
    assert_eq!(r.code, 1);
    assert_eq!(
        r.stderr.lines().next().unwrap_or(""),
        "in.lmp:27:1: error: run: fix b: phase_change to_type 7 is outside the box's types 1..=2"
    );
}

/// A boiling run continued from a restart file written halfway ends in the state of the
/// uninterrupted run, bit for bit, with the continuation on 1 and on 2 threads (law: the
/// continuation repeats the same operations, the fix's stream and counters restored;
/// tolerance: none, the data files hold every bit and are compared byte for byte).
#[test]
fn boiling_run_continues_bit_for_bit_from_a_restart() {
    let fix = "fix boil bubble phase_change 0 0.1 2 0.05 0.001 0.3 1 2 1 4321 0.05 region box\ntimestep 0.01\n";
    let r = Run::new("phase_change_restart")
        .file(
            "straight.lmp",
            &format!("{BOIL}{fix}run 40\nwrite_data straight.dat\n"),
        )
        .file(
            "first.lmp",
            &format!("{BOIL}{fix}run 20\nwrite_restart half.rst\n"),
        )
        .file(
            "second.lmp",
            &format!(
                // as in LAMMPS, regions and fixes are defined again after read_restart
                "read_restart half.rst\nregion box block 0 1 0 1 -0.01 0.01 units box\nfix integrate all meso\n{fix}run 20\nwrite_data resumed.dat\n"
            ),
        );
    let run = |threads: &str, script: &str| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_meniscus"))
            .current_dir(&r.dir)
            .args(["--threads", threads, "-in", script, "-log", "none"])
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{script}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    run("1", "straight.lmp");
    let straight = std::fs::read(r.dir.join("straight.dat")).unwrap();
    let n0 = 100; // the lattice's particles before any event
    let atoms: usize = String::from_utf8_lossy(&straight)
        .lines()
        .find_map(|l| l.strip_suffix(" atoms").and_then(|n| n.trim().parse().ok()))
        .unwrap();
    assert!(atoms > n0, "no particle was created: {atoms}");
    run("2", "first.lmp");
    for threads in ["1", "2"] {
        run(threads, "second.lmp");
        let resumed = std::fs::read(r.dir.join("resumed.dat")).unwrap();
        assert!(
            resumed == straight,
            "continued on {threads} threads: the final state differs"
        );
    }
}
