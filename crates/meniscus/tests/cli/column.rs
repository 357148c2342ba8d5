//! The water column: fix values (`f_ID`) of gravity, setforce and addforce as LAMMPS
//! computes them, the reference's water_collapse, our dam break against the measured surge
//! fronts; and the set-up commands a user building walls meets: delete_atoms, lattice
//! custom, group variable.

use crate::common::Run;
use std::path::Path;

/// 16 particles of mass 0.5 on a unit square lattice in a 4 × 4 box (2-D), and a region
/// `upper` (y ≥ 2) holding the top 8.
const BOX: &str = "units lj\ndimension 2\natom_style meso\nboundary f f p\nregion box block 0 4 0 4 -0.5 0.5 units box\ncreate_box 1 box\nlattice sq 1.0 origin 0.5 0.5 0.0\ncreate_atoms 1 box\nmass 1 0.5\nregion upper block EDGE EDGE 2 EDGE EDGE EDGE units box\n";

/// The numbers of the thermo line after each `Step` header.
fn thermo_rows(stdout: &str) -> Vec<Vec<f64>> {
    let lines: Vec<&str> = stdout.lines().collect();
    (0..lines.len())
        .filter(|&k| lines[k].trim_start().starts_with("Step"))
        .map(|k| {
            lines[k + 1]
                .split_whitespace()
                .map(|w| w.parse().unwrap())
                .collect()
        })
        .collect()
}

/// LAMMPS: gravity's scalar is −Σ m g·x (g = magnitude × unit direction, positions
/// relative to the origin); setforce's vector the total force on its atoms before it sets
/// them; addforce's scalar −Σ F·x (unwrapped) and its vector the force before it adds. All
/// extensive (divided by N with `thermo_modify norm yes`). Fixes act in definition order.
#[test]
fn gravity_setforce_and_addforce_give_lammps_values() {
    let s = format!(
        "{BOX}group top region upper\nfix g all gravity 2.0 vector 0 -1 0\nfix sf top setforce NULL 0.0 NULL\nfix af all addforce 1.0 0.0 0.0\nfix m all meso\nthermo_style custom step f_g f_sf[1] f_sf[2] f_af f_af[1] f_af[2]\nthermo_modify norm no\nrun 0\nthermo_modify norm yes\nrun 0\n"
    );
    let out = Run::new("fix_values").script(&s).run(&[]);
    out.ok();
    let rows = thermo_rows(&out.stdout);
    // y = 0.5 … 3.5, four per row: Σ m g y = 0.5·2·32; top: 8 particles of m g = 1 downwards;
    // Σ x = 32; after setforce the bottom 8 keep −1 each
    let want = [0.0, 32.0, 0.0, -8.0, -32.0, 0.0, -8.0];
    for (a, w) in rows[0].iter().zip(want) {
        assert!((a - w).abs() < 1e-12, "{:?} against {want:?}", rows[0]);
    }
    for (a, w) in rows[1].iter().zip(want).skip(1) {
        assert!((a - w / 16.0).abs() < 1e-12, "norm yes: {:?}", rows[1]);
    }
}

/// (name, lines after BOX, first line of the error)
const ERRORS: &[(&str, &str, &str)] = &[
    ("before_a_run", "fix g all gravity 2.0 vector 0 -1 0\nvariable e equal f_g\nprint \"${e}\"\n", "in.lmp:13:8: error: in variable 'e' = 'f_g' at character 1: fix 'g' has not produced a value yet (its value is set during a run)"),
    ("scalar_indexed", "fix g all gravity 2.0 vector 0 -1 0\nfix m all meso\nthermo_style custom step f_g[1]\nrun 0\n", "in.lmp:14:1: error: thermo output: fix 'g' gives a scalar, not a vector: use f_g"),
    ("vector_unindexed", "fix sf all setforce 0 0 0\nfix m all meso\nthermo_style custom step f_sf\nrun 0\n", "in.lmp:14:1: error: thermo output: fix 'sf' gives a vector: use f_sf[I]"),
    ("vector_index", "fix sf all setforce 0 0 0\nfix m all meso\nthermo_style custom step f_sf[4]\nrun 0\n", "in.lmp:14:1: error: thermo output: f_sf: index out of range"),
    ("delete_region", "delete_atoms region nope\n", "in.lmp:11:21: error: delete_atoms: region 'nope' does not exist"),
    ("delete_group", "delete_atoms group nope\n", "in.lmp:11:20: error: delete_atoms: group 'nope' does not exist"),
    ("delete_cutoff", "delete_atoms overlap 0 all all\n", "in.lmp:11:22: error: delete_atoms overlap: the cutoff must be positive"),
    ("delete_mol", "delete_atoms region upper mol yes\n", "in.lmp:11:31: error: delete_atoms mol yes: atoms here carry no molecule IDs"),
    ("delete_compress", "delete_atoms region upper compress maybe\n", "in.lmp:11:36: error: delete_atoms compress: expected yes or no, found 'maybe'"),
    ("delete_style", "delete_atoms porosity upper 0.5 1\n", "in.lmp:11:14: error: delete_atoms style 'porosity' is not supported (region, group, overlap)"),
    ("group_variable_missing", "group g variable nope\n", "in.lmp:11:18: error: group variable: variable 'nope' does not exist"),
    ("group_variable_equal", "variable q equal 1\ngroup g variable q\n", "in.lmp:12:18: error: group variable: 'q' is not an atom-style variable"),
    ("custom_no_basis", "lattice custom 1.0 a1 1 0 0\n", "in.lmp:11:9: error: lattice custom: no basis atoms (add basis x y z)"),
    ("custom_basis_range", "lattice custom 1.0 basis 0 0 1.5\n", "in.lmp:11:30: error: lattice basis: must be in [0, 1)"),
    ("custom_2d", "lattice custom 1.0 a1 1 0 0 a2 0 1 0.5 basis 0 0 0\n", "in.lmp:11:9: error: lattice custom in 2-D: a1 and a2 in the xy plane, a3 = 0 0 1, basis and origin z = 0"),
    ("custom_left_handed", "lattice custom 1.0 a1 0 1 0 a2 1 0 0 basis 0 0 0\n", "in.lmp:11:9: error: lattice custom: a1, a2, a3 must be a right-handed set (a1·(a2×a3) > 0)"),
    ("basis_not_custom", "lattice sq 1.0 basis 0 0 0\n", "in.lmp:11:16: error: lattice: keyword 'basis' is only for lattice custom"),
];

#[test]
fn bad_input_is_located() {
    for (name, extra, want) in ERRORS {
        let out = Run::new(name).script(&format!("{BOX}{extra}")).run(&[]);
        assert_eq!(out.code, 1, "{name}: {}", out.stderr);
        let first = out.stderr.lines().next().unwrap_or("");
        assert_eq!(first, *want, "{name}");
    }
}

/// The ids and positions a `dump custom ... id x y` frame holds, by id.
fn atoms(text: &str) -> Vec<(u64, f64, f64)> {
    let mut v: Vec<(u64, f64, f64)> = text
        .lines()
        .skip_while(|l| !l.starts_with("ITEM: ATOMS"))
        .skip(1)
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            (
                w[0].parse().unwrap(),
                w[1].parse().unwrap(),
                w[2].parse().unwrap(),
            )
        })
        .collect();
    v.sort_by_key(|a| a.0);
    v
}

const DUMP: &str = "dump d all custom 1 out.txt id x y\ndump_modify d sort id\nrun 0\n";

#[test]
fn delete_atoms_region_group_and_compress() {
    // region, compressed: the 8 below y = 2 are left, renumbered 1..8 in ID order
    let s = format!("{BOX}delete_atoms region upper\nfix m all meso\n{DUMP}");
    let out = Run::new("delete_region").script(&s).run(&[]);
    out.ok();
    assert!(
        out.stdout.contains("Deleted 8 atoms, new total = 8"),
        "{}",
        out.stdout
    );
    let a = atoms(&out.read("out.txt"));
    assert_eq!(
        a.iter().map(|a| a.0).collect::<Vec<_>>(),
        (1..=8).collect::<Vec<_>>()
    );
    assert!(a.iter().all(|a| a.2 < 2.0));
    // group, not compressed: the ids of the kept atoms stay
    let s = format!(
        "{BOX}group top region upper\ndelete_atoms group top compress no\nfix m all meso\n{DUMP}"
    );
    let out = Run::new("delete_group").script(&s).run(&[]);
    out.ok();
    let a = atoms(&out.read("out.txt"));
    assert_eq!(
        a.iter().map(|a| a.0).collect::<Vec<_>>(),
        (1..=8).collect::<Vec<_>>()
    );
    // thermo atoms follows
    let s = format!(
        "{BOX}delete_atoms region upper\nfix m all meso\nthermo_style custom step atoms\nrun 0\n"
    );
    let out = Run::new("delete_atoms_count").script(&s).run(&[]);
    out.ok();
    assert_eq!(thermo_rows(&out.stdout)[0][1], 8.0);
}

/// overlap CUT G1 G2: every G1 atom within CUT of a G2 atom still there goes, in ID order.
#[test]
fn delete_atoms_overlap() {
    // a second lattice shifted by 0.1 in x (type 2): each of its atoms is 0.1 from one of the
    // first; deleting the second's overlaps with the first removes all 16 of them
    let twin = "units lj\ndimension 2\natom_style meso\nboundary f f p\nregion box block 0 4 0 4 -0.5 0.5 units box\ncreate_box 2 box\nlattice sq 1.0 origin 0.5 0.5 0.0\ncreate_atoms 1 box\nlattice sq 1.0 origin 0.6 0.5 0.0\ncreate_atoms 2 box\nmass * 0.5\ngroup one type 1\ngroup two type 2\n";
    let s = format!("{twin}delete_atoms overlap 0.2 two one\nfix m all meso\n{DUMP}");
    let out = Run::new("overlap").script(&s).run(&[]);
    out.ok();
    assert!(
        out.stdout.contains("Deleted 16 atoms, new total = 16"),
        "{}",
        out.stdout
    );
    assert!(atoms(&out.read("out.txt"))
        .iter()
        .all(|a| (a.1 - a.1.floor() - 0.5).abs() < 1e-12));
    // both groups all: of each overlapping pair only one goes (the lower ID, the first lattice's)
    let s = format!("{twin}delete_atoms overlap 0.2 all all compress no\nfix m all meso\n{DUMP}");
    let out = Run::new("overlap_all").script(&s).run(&[]);
    out.ok();
    let a = atoms(&out.read("out.txt"));
    assert_eq!(a.len(), 16);
    assert!(a.iter().all(|a| a.0 > 16), "{a:?}");
    // a cutoff below every distance deletes nothing
    let s = format!("{twin}delete_atoms overlap 0.05 all all\n");
    let out = Run::new("overlap_none").script(&s).run(&[]);
    out.ok();
    assert!(out.stdout.contains("Deleted 0 atoms, new total = 32"));
}

/// `lattice custom` with sq2's cell gives sq2's atoms (and its spacing); a rectangular cell
/// with one basis atom in lj units has the constant (1/(ρ* a1 a2))^(1/2).
#[test]
fn lattice_custom_matches_the_named_styles() {
    let box_ = "units lj\ndimension 2\natom_style meso\nboundary f f p\nregion box block 0 4 0 4 -0.5 0.5 units box\ncreate_box 1 box\n";
    let run = |name: &str, lat: &str| {
        let s = format!("{box_}{lat}\ncreate_atoms 1 box\nmass 1 1\nvariable xl equal xlat\nprint \"xlat ${{xl}}\"\nfix m all meso\n{DUMP}");
        let out = Run::new(name).script(&s).run(&[]);
        out.ok();
        (atoms(&out.read("out.txt")), out.stdout)
    };
    let (named, so) = run("sq2", "lattice sq2 0.5");
    let (custom, sc) = run(
        "custom_sq2",
        "lattice custom 0.5 a1 1 0 0 a2 0 1 0 basis 0 0 0 basis 0.5 0.5 0",
    );
    assert_eq!(named.len(), 8);
    let key = |v: &[(u64, f64, f64)]| {
        let mut p: Vec<(i64, i64)> = v
            .iter()
            .map(|a| ((a.1 * 1e9).round() as i64, (a.2 * 1e9).round() as i64))
            .collect();
        p.sort();
        p
    };
    assert_eq!(key(&named), key(&custom));
    let xlat = |s: &str| {
        s.lines()
            .find(|l| l.starts_with("xlat"))
            .unwrap()
            .to_string()
    };
    assert_eq!(xlat(&so), xlat(&sc));
    // a1 = 2, a2 = 1, ρ* = 0.5: a = (1/(0.5·2))^(1/2) = 1, spacing 2 × 1
    let (rect, s) = run(
        "custom_rect",
        "lattice custom 0.5 a1 2 0 0 a2 0 1 0 basis 0 0 0",
    );
    assert!(s.contains("Lattice spacing in x,y,z = 2 1 1"), "{s}");
    assert_eq!(rect.len(), 8);
    // a sheared cell: a2 = (0.5, 1); rows alternate by half a spacing, still 16 atoms
    let (hexish, _) = run(
        "custom_shear",
        "lattice custom 1.0 a1 1 0 0 a2 0.5 1 0 basis 0 0 0",
    );
    assert_eq!(hexish.len(), 16);
    assert!(hexish
        .iter()
        .any(|a| (a.1 - 0.5).abs() < 1e-12 && (a.2 - 1.0).abs() < 1e-12));
}

/// `group ID variable v`: the atoms where the atom-style variable is nonzero.
#[test]
fn group_variable_takes_the_nonzero_atoms() {
    let s = format!("{BOX}variable left atom x<2.0\ngroup g variable left\nvariable n equal count(g)\nprint \"count ${{n}}\"\n");
    let out = Run::new("group_variable").script(&s).run(&[]);
    out.ok();
    assert!(out.stdout.contains("8 atoms in group g"), "{}", out.stdout);
    assert!(out.stdout.contains("count 8"));
}

const REFERENCE: &str = "/work/.mirror/slitvinov+lammps-sph-multiphase/repo";

fn reference_file(path: &str) -> Option<String> {
    let o = std::process::Command::new("git")
        .args(["--git-dir", REFERENCE, "show", &format!("HEAD:{path}")])
        .output()
        .ok()?;
    o.status
        .success()
        .then(|| String::from_utf8_lossy(&o.stdout).into_owned())
}

/// The reference's water_collapse as it is but for the length of the run (its 50 000 steps
/// take minutes): read_data of its data file, f_gfix in a formula and in thermo. At step 0
/// f_gfix is Σ m g y over the water (the data file's positions, g = 9.81 along −y); the
/// total energy ke + Σe + f_gfix is then conserved to 1e−4 relative over 20 steps (the
/// artificial viscosity turns kinetic energy into e, it does not lose it).
#[test]
fn reference_water_collapse_runs() {
    let dir = "examples/USER/sph/water_collapse";
    let (Some(script), Some(data)) = (
        reference_file(&format!("{dir}/water_collapse.lmp")),
        reference_file(&format!("{dir}/data.initial")),
    ) else {
        eprintln!("skipped: the reference is not at {REFERENCE}");
        return;
    };
    assert!(script.contains("run                ${nrun}"));
    let script = script.replace("run                ${nrun}", "run 20");
    let out = Run::new("water_collapse")
        .file("data.initial", &data)
        .script(&script)
        .run(&[]);
    out.ok();
    let atoms = data
        .split("Atoms")
        .nth(1)
        .unwrap()
        .split("Velocities")
        .next()
        .unwrap();
    let want: f64 = atoms
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .filter(|w| w.len() >= 7 && w[1] == "1")
        .map(|w| 0.2 * 9.81 * w[6].parse::<f64>().unwrap())
        .sum();
    let lines: Vec<&str> = out.stdout.lines().collect();
    let k = lines
        .iter()
        .position(|l| l.trim_start().starts_with("Step"))
        .unwrap();
    let row = |l: &str| -> Vec<f64> { l.split_whitespace().map(|w| w.parse().unwrap()).collect() };
    let first = row(lines[k + 1]);
    assert!(
        (first[4] - want).abs() < 1e-6 * want,
        "f_gfix {} against {want}",
        first[4]
    );
    let etot: Vec<f64> = lines[k + 2..]
        .iter()
        .take_while(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit()))
        .map(|l| row(l)[3])
        .collect();
    assert_eq!(etot.len(), 2);
    assert!((etot[1] - etot[0]).abs() < 1e-4 * etot[0], "{etot:?}");
}

/// Our dam break at nx = 20 (a column L × 2L): the surge front Z(T) within 10 % of
/// Koshizuka & Oka (1996) and Martin & Moyce (1952) at each of their points up to T = 3
/// (largest measured: 5.8 % and 6.6 %; the two data sets differ by about 7 % near T = 2.3).
#[test]
fn dam_break_front_follows_the_measurements() {
    let ex = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/dam_break");
    let text = std::fs::read_to_string(ex.join("dam_break.lmp")).unwrap();
    let run = Run::new("dam_break").file("in.lmp", &text);
    let out = run.run(&["-var", "dname", "out", "-var", "nx", "20"]);
    out.ok();
    let parse = |s: &str| -> Vec<(f64, f64)> {
        s.lines()
            .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
            .map(|l| {
                let w: Vec<f64> = l.split_whitespace().map(|w| w.parse().unwrap()).collect();
                (w[0], w[1])
            })
            .collect()
    };
    let front = parse(&out.read("out/front.dat"));
    let at = |t: f64| {
        front
            .windows(2)
            .find(|w| w[0].0 <= t && t <= w[1].0)
            .map(|w| w[0].1 + (w[1].1 - w[0].1) * (t - w[0].0) / (w[1].0 - w[0].0))
    };
    for name in ["koshizuka_oka_1996.dat", "martin_moyce_1952.dat"] {
        let data = parse(&std::fs::read_to_string(ex.join(name)).unwrap());
        for (t, z) in data.into_iter().filter(|p| p.0 <= 3.0) {
            let s = at(t).unwrap_or_else(|| panic!("no front at T = {t}"));
            let e = (s - z) / z;
            eprintln!("{name} T = {t}: Z = {z}, SPH {s:.3} ({:+.1} %)", 100.0 * e);
            assert!(e.abs() < 0.10, "{name} T = {t}: Z = {z}, SPH {s}");
        }
    }
}
