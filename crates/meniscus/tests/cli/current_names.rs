//! Current LAMMPS's SPH names (`atom_style sph`, `fix sph`, `fix sph/stationary`,
//! `compute sph/rho/atom`, `set ... sph/e`, ...) are synonyms of the reference's `meso`
//! names: a script spelled either way gives the same bits.

use crate::common::Run;

/// A 2-D conduction strip and a moving ideal gas in one script, with the names of one era.
fn script(names: &Names) -> String {
    format!(
        "dimension 2
units lj
atom_style {atom}
boundary s p p
lattice sq 1.0
region box block 0 40 0 6 -0.1 0.1 units box
create_box 2 box
create_atoms 1 box
mass 1 1.0
mass 2 1.0
region hot block 20 EDGE EDGE EDGE EDGE EDGE units box
set region hot type 2
set type 1 {e} 0.625
set type 2 {e} 2.5
set group all {rho} 1.0
set group all {cv} 1.0
pair_style hybrid/overlay sph/heatconduction sph/idealgas
pair_coeff * * sph/heatconduction 0.5 3.0
pair_coeff * * sph/idealgas 0.75 3.0
compute ie_atom all {ce}
compute rho_atom all {crho}
compute t_atom all {ct}
compute ie all reduce sum c_ie_atom
thermo 10
thermo_style custom step atoms ke c_ie
timestep 0.05
group hot type 2
group cold type 1
fix move hot {integrate}
fix still cold {stationary}
dump d all custom 20 out.dump id type x y vx c_ie_atom c_rho_atom c_t_atom
dump_modify d sort id
run 40
",
        atom = names.atom,
        e = names.e,
        rho = names.rho,
        cv = names.cv,
        ce = names.ce,
        crho = names.crho,
        ct = names.ct,
        integrate = names.integrate,
        stationary = names.stationary,
    )
}

struct Names {
    atom: &'static str,
    e: &'static str,
    rho: &'static str,
    cv: &'static str,
    ce: &'static str,
    crho: &'static str,
    ct: &'static str,
    integrate: &'static str,
    stationary: &'static str,
}

const MESO: Names = Names {
    atom: "meso",
    e: "meso_e",
    rho: "meso_rho",
    cv: "meso_cv",
    ce: "meso_e/atom",
    crho: "meso_rho/atom",
    ct: "meso_t/atom",
    integrate: "meso",
    stationary: "meso/stationary",
};

const SPH: Names = Names {
    atom: "sph",
    e: "sph/e",
    rho: "sph/rho",
    cv: "sph/cv",
    ce: "sph/e/atom",
    crho: "sph/rho/atom",
    ct: "sph/t/atom",
    integrate: "sph",
    stationary: "sph/stationary",
};

/// The thermo lines of a run (the lines of numbers only).
fn thermo(stdout: &str) -> Vec<String> {
    stdout
        .lines()
        .filter(|l| !l.trim().is_empty() && l.split_whitespace().all(|w| w.parse::<f64>().is_ok()))
        .map(str::to_string)
        .collect()
}

#[test]
fn current_lammps_names_give_the_same_bits_as_the_meso_names() {
    let a = Run::new("names-meso").script(&script(&MESO)).run(&[]);
    a.ok();
    let b = Run::new("names-sph").script(&script(&SPH)).run(&[]);
    b.ok();
    // the set reports name the keyword as the script wrote it, as LAMMPS does
    assert!(b.stdout.contains("settings made for sph/e"), "{}", b.stdout);
    let (ta, tb) = (thermo(&a.stdout), thermo(&b.stdout));
    assert_eq!(ta.len(), 5, "{}", a.stdout);
    assert_eq!(ta, tb);
    assert_eq!(a.read("out.dump"), b.read("out.dump"));
    // something happened: the gas moved and heat flowed
    let dump = a.read("out.dump");
    assert!(dump.lines().count() > 2 * 240, "{dump}");
    assert_ne!(ta.first(), ta.last());
}
