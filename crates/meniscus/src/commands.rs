//! The one list of commands meniscus knows: what it runs, what it accepts and ignores, and
//! which valid LAMMPS commands it does not support. `meniscus --list-commands` prints it as
//! the Markdown table of docs/commands.md (a test keeps the two in step), and the host uses
//! it to tell an unsupported LAMMPS command from a misspelt one.

/// How far a command is supported.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Support {
    /// Implemented.
    Yes,
    /// Accepted; has no effect here (the note says why).
    Accepted,
    /// A valid LAMMPS command that meniscus does not run: an error names it.
    No,
}

/// One row of the table: name, support, what is covered.
pub struct Entry {
    /// Command name.
    pub name: &'static str,
    /// Support level.
    pub support: Support,
    /// Styles, keywords and limits.
    pub note: &'static str,
}

const fn e(name: &'static str, support: Support, note: &'static str) -> Entry {
    Entry {
        name,
        support,
        note,
    }
}

use Support::{Accepted, No, Yes};

/// Every command, in the order of the table.
pub const COMMANDS: &[Entry] = &[
    // language (run by lmp-script)
    e("variable", Yes, "index loop string getenv format equal atom internal delete (lmp-script)"),
    e("next", Yes, "(lmp-script)"),
    e("print", Yes, "(lmp-script)"),
    e("if", Yes, "then/elif/else, several commands per branch (lmp-script)"),
    e("include", Yes, "(lmp-script)"),
    e("label", Yes, "(lmp-script)"),
    e("jump", Yes, "SELF and files (lmp-script)"),
    e("shell", Yes, "cd mkdir rm rmdir mv putenv in-process, the rest through sh; under --safe only mkdir below the working directory (lmp-script)"),
    e("quit", Yes, "optional exit status; also inside `run ... every` (lmp-script)"),
    e("log", Yes, "FILE [append], none (lmp-script)"),
    e("echo", Yes, "none screen log both (lmp-script)"),
    e("clear", Yes, "resets the simulation, keeps variables"),
    // set-up
    e("units", Yes, "si lj cgs metal real electron micro nano: labels (lattice scale is a density in lj; Boltzmann constant for temp)"),
    e("dimension", Yes, "2 or 3"),
    e("boundary", Yes, "p f s m per axis (m is treated as s); mixed pairs such as fs are not supported"),
    e("atom_style", Yes, "meso (per-type mass), meso/multiphase (per-atom mass); sph, current LAMMPS's name of meso"),
    e("atom_modify", Accepted, "map/sort settings: atoms are always found by id"),
    e("lattice", Yes, "none sq sq2 hex sc bcc fcc custom (a1 a2 a3 basis); origin; orient only as the identity"),
    e("region", Yes, "block sphere cylinder intersect union; side in/out; units box/lattice; INF EDGE"),
    e("create_box", Yes, "N region (block)"),
    e("create_atoms", Yes, "T box | region R | random N seed R|NULL | single x y z; units box/lattice"),
    e("mass", Yes, "type ranges; atom_style meso only"),
    e("set", Yes, "atom type group region; type type/fraction mass meso_rho meso_e meso_cv (or sph/rho sph/e sph/cv) x y z vx vy vz; constants or v_ atom variables"),
    e("group", Yes, "region type id (lists, ranges a:b, <> <= ...) variable (atom-style, nonzero) subtract union intersect delete clear empty"),
    e("velocity", Yes, "set (NULL, v_ atom variables, units box/lattice), create T seed [dist] [mom], zero linear"),
    e("displace_atoms", Yes, "move dx dy dz [units box/lattice]"),
    e("read_data", Yes, "meniscus data format (docs/commands.md); LAMMPS meso files too"),
    e("write_data", Yes, "meniscus data format; what read_data reads"),
    e("restart", Yes, "N file, N file1 file2 (alternating), * is the step, 0 stops; binary, continues bit for bit (docs/restart.md)"),
    e("write_restart", Yes, "file (* is the step); crash-safe (docs/restart.md)"),
    e("read_restart", Yes, "file; with *, the file of the largest step; pair settings restored, fixes take back their state when defined again (docs/restart.md)"),
    e("newton", Accepted, "pair forces are gathered; no effect"),
    e("processors", Accepted, "the process grid under mpirun (feature mpi, docs/mpi.md); threads through --threads"),
    e("comm_modify", Accepted, "ghosts always carry velocities"),
    e("comm_style", Accepted, "no effect"),
    e("neighbor", Yes, "a positive skin is passed to the engine; lists are rebuilt automatically"),
    e("neigh_modify", Yes, "every delay check: the schedule under `arithmetic reference`; otherwise lists are rebuilt automatically when a particle moved half the skin; once cluster page one binsize accepted"),
    e("arithmetic", Yes, "meniscus: reference|meniscus, or the flag --reference: the reference's (LAMMPS's) arithmetic where meniscus differs on purpose (docs/physics.md)"),
    e("timestep", Yes, "must not be negative"),
    e("package", Accepted, "no accelerator packages"),
    e("suffix", Accepted, "no accelerator packages"),
    // interactions
    // the styles are listed from the engine's style table (`pair_style_note`)
    e("pair_style", Yes, ""),
    e("pair_coeff", Yes, "* n* *m m*n ranges, sub-style name under hybrid, none, phase-change clamp `k h TI TJ` with one NULL"),
    e("pair_modify", No, ""),
    // fixes and computes
    e("fix", Yes, crate::host::fixes::SUMMARY),
    e("unfix", Yes, ""),
    e("fix_modify", No, ""),
    e("compute", Yes, "meso_rho/atom meso_e/atom meso_t/atom meso_de/atom (or sph/rho/atom sph/e/atom sph/t/atom sph/de/atom) meso_colorgradient/atom ke/atom gyration reduce com ke temp, contact/angle DROPLET WALL [top] (meniscus: contact angle of a 2-D droplet)"),
    e("uncompute", Yes, ""),
    e("compute_modify", No, ""),
    // output
    e("thermo", Yes, "N"),
    e("thermo_style", Yes, "one, custom (step elapsed elaps dt time cpu atoms temp ke pe etotal press evdwl ecoul epair vol lx ly lz xlo xhi ylo yhi zlo zhi density v_ c_ c_[i] f_ f_[i])"),
    e("thermo_modify", Yes, "norm flush format (line int float N); lost and temp accepted"),
    e("dump", Yes, "custom xyz image (PPM/PNG) dcd vtu (meniscus extension, with a .pvd series); `*` in file names"),
    e("dump_modify", Yes, "first sort pad element every backcolor acolor adiam unwrap time flush format (line, int, float, N, none)"),
    e("undump", Yes, ""),
    e("write_dump", No, ""),
    e("run", Yes, "N [upto] [start N] [stop N] [pre yes/no] [post yes/no] [every M cmd...]"),
    e("minimize", No, ""),
    e("min_style", No, ""),
    e("reset_timestep", Yes, "N"),
    e("run_style", Accepted, "verlet only"),
    e("kspace_style", No, ""),
    e("bond_style", No, ""),
    e("angle_style", No, ""),
    e("special_bonds", No, ""),
    e("delete_atoms", Yes, "region R, group G, overlap CUT G1 G2 (of two overlapping atoms in both groups the lower ID goes); compress yes/no (renumbers in ID order); mol no"),
    e("replicate", No, ""),
    e("change_box", No, ""),
    e("create_bonds", No, ""),
    e("info", No, ""),
    e("partition", No, ""),
    e("rerun", No, ""),
    e("balance", Accepted, "shift, by particle count at each run's start, under mpirun (docs/mpi.md)"),
    e("molecule", No, ""),
    e("labelmap", No, ""),
    e("plugin", No, ""),
    e("python", No, ""),
    e("timer", Accepted, "timings are always kept"),
    e("write_coeff", No, ""),
    e("dielectric", No, ""),
];

/// The entry of command `name`, if it is a LAMMPS command we know of.
pub fn find(name: &str) -> Option<&'static Entry> {
    COMMANDS.iter().find(|c| c.name == name)
}

/// The Markdown table (docs/commands.md holds exactly this text).
pub fn markdown() -> String {
    let mut s = String::from(
        "# Commands of meniscus\n\n\
         Generated by `meniscus --list-commands`; a test fails when this file is out of date.\n\n\
         | command | support | styles, keywords, limits |\n|---|---|---|\n",
    );
    for c in COMMANDS {
        let sup = match c.support {
            Yes => "yes",
            Accepted => "accepted, no effect",
            No => "not supported",
        };
        let note = match c.name {
            "pair_style" => pair_style_note(),
            _ => c.note.to_string(),
        };
        s.push_str(&format!("| `{}` | {} | {} |\n", c.name, sup, note));
    }
    s.push_str(&pair_styles_markdown());
    s.push_str(DATA_FORMAT);
    s
}

/// How a script writes a style on the `pair_style` line.
fn script_name(st: &sph::physics::Style) -> String {
    match st.script {
        Some((name, keyword)) => format!("{name} {keyword}"),
        None => st.name.to_string(),
    }
}

/// The `pair_style` row: every style of the engine's table, then the combinators.
fn pair_style_note() -> String {
    let names: Vec<String> = sph::physics::STYLES.iter().map(script_name).collect();
    format!("{}, hybrid, hybrid/overlay, none", names.join(" "))
}

/// One row per pair style: how it is written, its `pair_coeff` words and what it does.
fn pair_styles_markdown() -> String {
    let mut s = String::from(
        "\n## Pair styles\n\n| style | `pair_coeff I J` words | what it computes |\n|---|---|---|\n",
    );
    for st in sph::physics::STYLES {
        let every = if st.every { " N" } else { "" };
        s.push_str(&format!(
            "| `{}{every}` | `{}` | {} |\n",
            script_name(st),
            st.coeffs.join(" "),
            st.doc
        ));
    }
    s
}

/// The documentation of the data-file format, appended to the table.
pub const DATA_FORMAT: &str = "
## Data files (`write_data`, `read_data`)

meniscus writes what it reads. The reference's meso/multiphase reader and writer disagree
(the reader takes `id type rho rmass e cv x y z`, the writer leaves the mass out), so
meniscus uses one layout for each atom style:

```text
meniscus data file (atom_style meso/multiphase), step 0

16129 atoms
3 atom types

0 1.0495867768595 xlo xhi
0 1.0495867768595 ylo yhi
-0.001 0.001 zlo zhi

Atoms # meso/multiphase

1 1 1 6.83e-05 0 1 0.0041 0.0041 0 0 0 0
...

Velocities

1 0 0 0
...
```

* `Atoms # meso/multiphase`: `id type rho mass e cv x y z [ix iy iz]`;
* `Atoms # meso`: `id type rho e cv x y z [ix iy iz]` (as LAMMPS), with the per-type
  masses in a `Masses` section (`type mass`);
* `Velocities`: `id vx vy vz` (optional).

Numbers are written with 17 significant digits, so a written state reads back exactly.
";
