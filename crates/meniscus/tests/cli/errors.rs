//! Bad input: every case checks the exact `FILE:LINE:COL: error: MESSAGE` line, the
//! source line and caret that follow it, and exit status 1.

use crate::common::Run;

/// (name, script, first line of the error)
const CASES: &[(&str, &str, &str)] = &[
    ("contact_angle_arguments", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\ncompute a all contact/angle 2\n", "in.lmp:9:15: error: compute contact/angle: takes DROPLET_TYPE WALL_TYPE [top]"),
    ("contact_angle_type_range", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\ncompute a all contact/angle 2 5\n", "in.lmp:9:31: error: compute contact/angle: wall type 5 is outside 1..=2"),
    ("unknown_command", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nfoo 1 2\n", "in.lmp:9:1: error: unknown command 'foo'"),
    ("unsupported_command", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nminimize 0 0 10 10\n", "in.lmp:9:1: error: 'minimize' is a valid LAMMPS command that meniscus does not support"),
    ("wrong_argument_count", "dimension 2 3\n", "in.lmp:1:13: error: dimension: expected 1 argument, found 2"),
    ("undefined_variable", "variable a equal ${nope}\n", "in.lmp:1:18: error: substitution of undefined variable 'nope'"),
    ("bad_number", "timestep abc\n", "in.lmp:1:10: error: timestep: expected a number for time step, found 'abc'"),
    ("division_by_zero", "variable x equal 1/0\ntimestep ${x}\n", "in.lmp:2:10: error: in variable 'x' = '1/0' at character 2: division by zero"),
    ("missing_include", "units si\ninclude nothere.lmp\n", "in.lmp:2:9: error: include: cannot open file 'nothere.lmp': No such file or directory (os error 2)"),
    ("unknown_pair_style", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style sph/foo\n", "in.lmp:9:12: error: unknown pair style 'sph/foo' (known: sph/rhosum, sph/rhosum/multiphase, sph/colorgradient, sph/surfacetension, sph/contactangle, sph/taitwater, sph/taitwater/morris, sph/taitwater/multiphase, sph/idealgas, sph/lj, sph/heatconduction, sph/heatconduction/multiphase, sph/heatconduction/phasechange)"),
    ("non_sph_pair_style", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style lj/cut 2.5\n", "in.lmp:9:12: error: pair style 'lj/cut' is a valid LAMMPS style that meniscus does not support"),
    ("pair_coeff_before_pair_style", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_coeff * * 0.3\n", "in.lmp:9:1: error: pair_coeff command before pair_style is defined"),
    ("pair_coeff_type_out_of_range", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style sph/rhosum/multiphase 1\npair_coeff 1 3 0.3\n", "in.lmp:10:14: error: pair_coeff: type 3 is out of range 1..2"),
    ("pair_coeff_i_above_j", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style sph/rhosum/multiphase 1\npair_coeff 2 1 0.3\n", "in.lmp:10:12: error: pair_coeff: no type pair with I ≤ J in '2 1' (write the smaller type first)"),
    ("pair_coeff_too_few", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style sph/taitwater/multiphase\npair_coeff * * 1 10 0.05 1 0.3\n", "in.lmp:10:28: error: pair_coeff sph/taitwater/multiphase: expected 6 coefficients (rho0 c0 eta gamma h pb), found 5"),
    ("pair_coeff_not_a_number", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style sph/taitwater/multiphase\npair_coeff * * 1 10 x 1 0.3 0\n", "in.lmp:10:21: error: pair_coeff sph/taitwater/multiphase: expected a number for eta, found 'x'"),
    ("pair_coeff_unlisted_substyle", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style hybrid/overlay sph/rhosum/multiphase 1\npair_coeff * * sph/surfacetension 0.3\n", "in.lmp:10:16: error: pair_coeff: style 'sph/surfacetension' is not on the pair_style line"),
    ("pair_style_missing_every", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style hybrid/overlay sph/rhosum/multiphase sph/taitwater/multiphase\n", "in.lmp:9:49: error: pair style sph/rhosum/multiphase: expected an integer step count, found 'sph/taitwater/multiphase'"),
    ("region_not_found", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\ngroup g region nope\n", "in.lmp:9:16: error: group: region 'nope' does not exist"),
    ("region_unknown_style", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nregion r blob 0 1\n", "in.lmp:9:10: error: unknown region style 'blob'"),
    ("region_unsupported_style", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nregion r prism 0 1 0 1 0 1 0 0 0\n", "in.lmp:9:10: error: region style 'prism' is a valid LAMMPS style that meniscus does not support"),
    ("create_atoms_before_create_box", "units si\ncreate_atoms 1 box\n", "in.lmp:2:1: error: create_atoms command before the simulation box is defined (use create_box first)"),
    ("create_box_without_atom_style", "units si\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n", "in.lmp:3:12: error: create_box: set atom_style meso or meso/multiphase first"),
    ("mass_zero_at_run", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style hybrid/overlay sph/rhosum/multiphase 1 sph/taitwater/multiphase\npair_coeff * * sph/rhosum/multiphase 0.3\npair_coeff * * sph/taitwater/multiphase 1 10 0.05 1 0.3 0\nfix 1 all meso\nrun 1\n", "in.lmp:13:1: error: run: particle 1 (type 1) has mass 0: every particle needs a positive mass (`mass` or `set ... mass`)"),
    ("timestep_negative", "timestep -0.1\n", "in.lmp:1:10: error: timestep: must not be negative, found -0.1"),
    ("unknown_fix_style", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nfix 1 all foo\n", "in.lmp:9:11: error: unknown fix style 'foo' (known styles: meso meso/stationary setforce addforce gravity enforce2d setmeso setmesode dt/reset phase_change print ave/time ave/spatial)"),
    ("fix_meso_transport_negative", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nfix 1 all meso transport -1\n", "in.lmp:9:26: error: fix meso: transport background pressure -1 must be positive"),
    ("fix_meso_unknown_keyword", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nfix 1 all meso stress no\n", "in.lmp:9:16: error: fix meso: unknown keyword 'stress' (expected transport)"),
    ("fix_meso_transport_stress_value", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nfix 1 all meso transport 5 stress maybe\n", "in.lmp:9:35: error: fix meso: stress must be yes or no"),
    ("fix_meso_transport_extra_keyword", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nfix 1 all meso transport 5 bogus 1\n", "in.lmp:9:28: error: fix meso: unknown keyword 'bogus'"),
    ("unsupported_fix_style", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nfix 1 all nve\n", "in.lmp:9:11: error: fix style 'nve' is a valid LAMMPS style that meniscus does not support"),
    ("fix_unknown_group", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nfix 1 nogroup meso\n", "in.lmp:9:7: error: fix: group 'nogroup' does not exist"),
    ("fix_addforce_undefined_variable", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nfix f all addforce v_nope 0 0\n", "in.lmp:9:20: error: fix addforce: variable 'nope' does not exist"),
    ("unfix_missing", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nunfix nothing\n", "in.lmp:9:7: error: unfix: fix 'nothing' does not exist"),
    ("compute_unknown_style", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\ncompute c all foo/atom\n", "in.lmp:9:15: error: unknown compute style 'foo/atom'"),
    ("compute_reduce_bad_input", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\ncompute c all reduce sum bogus\n", "in.lmp:9:26: error: compute reduce: 'bogus' is not a per-atom value (a field, c_ID of a per-atom compute, or v_name)"),
    ("dump_unknown_column", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\ndump d all custom 10 d.txt id type bogus\n", "in.lmp:9:36: error: dump custom: unknown column 'bogus'"),
    ("dump_unsupported_style", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\ndump d all atom 10 d.txt\n", "in.lmp:9:12: error: dump style 'atom' is a valid LAMMPS style that meniscus does not support"),
    ("dump_modify_missing_dump", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\ndump_modify nodump first yes\n", "in.lmp:9:13: error: dump_modify: dump 'nodump' does not exist"),
    ("thermo_style_unknown_keyword", "thermo_style custom step bogus\n", "in.lmp:1:26: error: thermo_style: unknown keyword 'bogus'"),
    ("thermo_negative", "thermo -1\n", "in.lmp:1:8: error: thermo: N must not be negative"),
    ("run_negative", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nrun -5\n", "in.lmp:9:5: error: run: the number of steps must not be negative"),
    ("run_every_zero", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nrun 10 every 0 \"print hi\"\n", "in.lmp:9:14: error: run every: M must be positive"),
    ("run_missing_pair_coeff", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style hybrid/overlay sph/rhosum/multiphase 1\npair_coeff 1 1 sph/rhosum/multiphase 0.3\nrun 1\n", "in.lmp:11:1: error: run: pair coefficients are missing for types 1 2: under hybrid every pair of types needs a pair_coeff line (or `pair_coeff 1 2 none`)"),
    ("run_every_clear", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style hybrid/overlay sph/rhosum/multiphase 1 sph/taitwater/multiphase\npair_coeff * * sph/rhosum/multiphase 0.3\npair_coeff * * sph/taitwater/multiphase 1 10 0.05 1 0.3 0\nset group all mass 0.01\nset group all meso_rho 1\nfix 1 all meso\nrun 4 every 2 \"clear\"\n", "in.lmp:15:1: error: run every: the commands between the chunks deleted the simulation box (clear)"),
    ("lattice_unknown_style", "lattice foo 1.0\n", "in.lmp:1:9: error: unknown lattice style 'foo'"),
    ("boundary_bad_letter", "boundary p x p\n", "in.lmp:1:12: error: boundary: expected p, f, s or m, found 'x'"),
    ("atom_style_after_box", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\natom_style meso\n", "in.lmp:9:1: error: atom_style command after the simulation box is defined"),
    ("dimension_out_of_range", "dimension 4\n", "in.lmp:1:11: error: dimension: must be 2 or 3, found 4"),
    ("units_unknown", "units furlongs\n", "in.lmp:1:7: error: unknown units style 'furlongs'"),
    ("set_unknown_keyword", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nset group all colour 1\n", "in.lmp:9:15: error: set: unknown keyword 'colour'"),
    ("set_type_out_of_range", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nset type 5 meso_rho 1\n", "in.lmp:9:10: error: set: type 5 is out of range 1..2"),
    ("velocity_unknown_group", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nvelocity nogroup set 0 0 0\n", "in.lmp:9:10: error: velocity: group 'nogroup' does not exist"),
    ("group_unknown_style", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\ngroup g blob 1\n", "in.lmp:9:9: error: group: unknown style 'blob'"),
    ("neighbor_negative_skin", "neighbor -1 bin\n", "in.lmp:1:10: error: neighbor: skin must not be negative"),
    ("read_data_missing_file", "atom_style meso\nread_data nothere.data\n", "in.lmp:2:11: error: read_data: cannot open 'nothere.data': No such file or directory (os error 2)"),
    ("thermo_unknown_compute_at_run", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\npair_style hybrid/overlay sph/rhosum/multiphase 1 sph/taitwater/multiphase\npair_coeff * * sph/rhosum/multiphase 0.3\npair_coeff * * sph/taitwater/multiphase 1 10 0.05 1 0.3 0\nset group all mass 0.01\nset group all meso_rho 1\nfix 1 all meso\nthermo_style custom step c_nope\nrun 1\n", "in.lmp:16:1: error: thermo output: compute 'nope' does not exist"),
    ("error_inside_include", "include inc.lmp\n", "inc.lmp:2:1: error: unknown command 'bogus_cmd'"),
    ("mass_with_multiphase", "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nmass 1 1.0\n", "in.lmp:9:6: error: mass: atom_style meso/multiphase has per-atom masses (use set ... mass)"),
];

#[test]
fn bad_inputs_give_located_errors() {
    assert!(CASES.len() >= 40, "{} cases", CASES.len());
    let mut failures = Vec::new();
    for (name, script, want) in CASES {
        let r = Run::new(name)
            .file("inc.lmp", "units si\nbogus_cmd 1\n")
            .script(script)
            .run(&[]);
        let first = r.stderr.lines().next().unwrap_or("");
        if r.code != 1 || first != *want {
            failures.push(format!(
                "{name}: exit {} first line\n  got  {first}\n  want {want}",
                r.code
            ));
            continue;
        }
        // the source line and a caret under the column follow
        let mut lines = r.stderr.lines();
        lines.next();
        let src = lines.next().unwrap_or("");
        let caret = lines.next().unwrap_or("");
        let col: usize = want
            .split(':')
            .nth(2)
            .and_then(|c| c.parse().ok())
            .unwrap_or(0);
        if caret.trim_start() != "^" || caret.len() != col || src.is_empty() {
            failures.push(format!(
                "{name}: caret line '{caret}' does not point at column {col} of '{src}'"
            ));
        }
        if r.stderr.contains("panicked") {
            failures.push(format!("{name}: panicked"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
