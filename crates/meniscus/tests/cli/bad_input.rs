//! Bad input, table-driven: each script must end with exit status 1 and a first stderr
//! line `in.lmp:LINE:COL: error: ...` holding the expected fragment, never a panic. The
//! cases cover the resource guards, `--safe`, `dump_modify format` and what the mutation
//! fuzzer (examples/fuzz.rs) found.

use crate::common::Run;

/// A 2-D multiphase box of 100 particles with masses, density sum and `fix meso`.
const BOX: &str = "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1\ncreate_atoms 1 box\nset group all mass 0.01\nset group all meso_rho 1\npair_style sph/rhosum/multiphase 1\npair_coeff * * 0.3\nfix 1 all meso\n";

/// Everything before `create_box` (an si unit box).
const PRE: &str = "units si\ndimension 2\natom_style meso\nboundary p p p\nregion b block 0 1 0 1 -0.1 0.1 units box\n";

/// (name, whether `BOX` comes first, the rest of the script, fragment of the first line)
const CASES: &[(&str, bool, &str, &str)] = &[
    // resource guards
    ("lattice_1e10", false, "create_box 1 b\nlattice sq 0.00001\ncreate_atoms 1 box\n", "in.lmp:8:1: error: create_atoms: 10000000000 particles need about 9.0 TB, more than the"),
    ("lattice_1e14", false, "create_box 1 b\nlattice sq 0.0000001\ncreate_atoms 1 box\n", "particles need about 90 PB"),
    ("create_atoms_random_huge", false, "create_box 1 b\ncreate_atoms 1 random 100000000000 5 NULL\n", "create_atoms: 100000000000 particles need about 90 TB"),
    ("create_atoms_region_huge", false, "create_box 1 b\nlattice sq 0.00001\nregion r block 0 0.5 0 1 -0.1 0.1 units box\ncreate_atoms 1 region r\n", "create_atoms: 5000"),
    ("create_atoms_more", true, "lattice sq 0.00001\ncreate_atoms 1 box\n", "more particles (10000000100 in all)"),
    ("create_box_types", false, "create_box 200000 b\n", "create_box: the pair tables of 200000 atom types need about 16 TB"),
    ("read_data_atoms", false, "read_data big.data\n", "read_data: 20000000000 particles need about 18 TB"),
    ("read_data_types", false, "read_data types.data\n", "read_data: the pair tables of 900000 atom types need about"),
    ("image_size", true, "dump d all image 1 a.png type type size 1000000 1000000\n", "dump: the buffers of a 1000000x1000000 image need about 8.0 TB"),
    ("neighbour_range", true, "neighbor 1000 bin\nrun 1\n", "run: the neighbour lists (range 1000.3, about 400640156 ghosts"),
    // --safe (the flag is added for the names starting safe_)
    ("safe_shell", false, "shell echo hi\n", "in.lmp:6:7: error: shell: --safe: refused"),
    ("safe_shell_rm", false, "shell rm x\n", "shell: --safe: refused"),
    ("safe_shell_cd", false, "shell cd /\n", "shell: --safe: refused"),
    ("safe_mkdir_outside", false, "shell mkdir ../x\n", "in.lmp:6:13: error: shell: --safe: '../x' is outside the working directory"),
    ("safe_log_absolute", false, "log /tmp/meniscus-safe.log\n", "in.lmp:6:5: error: log: --safe: '/tmp/meniscus-safe.log' is outside"),
    ("safe_print_file", false, "print hi file ../p.txt\n", "in.lmp:6:15: error: print: --safe: '../p.txt' is outside"),
    ("safe_print_append", false, "print hi append a/../../p.txt\n", "print: --safe: 'a/../../p.txt' is outside"),
    ("safe_dump", true, "dump d all custom 1 ../d.txt id\n", "in.lmp:14:21: error: dump: --safe: '../d.txt' is outside"),
    ("safe_dump_image", true, "dump d all image 1 /tmp/i.*.png type type\n", "dump: --safe: '/tmp/i.*.png' is outside"),
    ("safe_write_data", true, "write_data ../x.data\n", "in.lmp:14:12: error: write_data: --safe: '../x.data' is outside"),
    ("safe_write_restart", true, "write_restart ../x.restart\n", "write_restart: --safe: '../x.restart' is outside"),
    ("safe_restart", true, "restart 10 a.restart /tmp/b.restart\n", "restart: --safe: '/tmp/b.restart' is outside"),
    ("safe_fix_print", true, "fix p all print 1 hi file ../p.txt\n", "fix: --safe: '../p.txt' is outside"),
    ("safe_fix_ave_time", true, "variable n equal step\nfix a all ave/time 1 1 1 v_n file /etc/x.txt\n", "fix: --safe: '/etc/x.txt' is outside"),
    ("safe_dot", true, "write_data .\n", "write_data: --safe: '.' is outside"),
    // dump_modify format
    ("format_no_conversion", true, "dump d all custom 1 d.txt id x\ndump_modify d format line \"%d x\"\n", "dump_modify format: 'x': format 'x' has no conversion"),
    ("format_line_short", true, "dump d all custom 1 d.txt id x y\ndump_modify d format line \"%d %g\"\n", "dump_modify format line: 2 formats for 3 columns"),
    ("format_line_long", true, "dump d all custom 1 d.txt id\ndump_modify d format line \"%d %g\"\n", "dump_modify format line: 2 formats for 1 columns"),
    ("format_column_zero", true, "dump d all custom 1 d.txt id x\ndump_modify d format 0 %g\n", "dump_modify format: column 0 is not in 1..2"),
    ("format_column_high", true, "dump d all custom 1 d.txt id x\ndump_modify d format 3 %g\n", "dump_modify format: column 3 is not in 1..2"),
    ("format_float_two", true, "dump d all custom 1 d.txt id x\ndump_modify d format float \"%g %g\"\n", "dump_modify format: '%g %g'"),
    ("format_int_missing", true, "dump d all custom 1 d.txt id x\ndump_modify d format int\n", "dump_modify: missing argument 4 (format string)"),
    ("format_xyz", true, "dump d all xyz 1 d.xyz\ndump_modify d format float %g\n", "dump_modify format: only custom dumps take formats"),
    ("format_bad_conversion", true, "dump d all custom 1 d.txt id x\ndump_modify d format float %q\n", "dump_modify format: '%q'"),
    // the fuzzer's findings
    ("fuzz_acolor_zero", true, "dump d all image 10 a.png type type\ndump_modify d acolor 0 red\n", "dump_modify acolor: types start at 1"),
    ("fuzz_pad_huge", true, "dump d all custom 1 a*.txt id\ndump_modify d pad 2000000000\n", "dump_modify pad: must be at most 20, found 2000000000"),
    ("fuzz_skin_beyond_box", true, "neighbor 5000 bin\nrun 1\n", "run: the neighbour lists (range 5000.3"),
    // more of the command set
    ("create_atoms_no_lattice", false, "create_box 1 b\ncreate_atoms 1 box\n", "create_atoms: no lattice is defined"),
    ("create_atoms_bad_style", true, "create_atoms 1 blob\n", "create_atoms: expected box, region, single or random, found 'blob'"),
    ("create_atoms_random_negative", true, "create_atoms 1 random -5 1 NULL\n", "create_atoms random: needs N ≥ 0 and a positive seed"),
    ("create_atoms_units", true, "create_atoms 1 single 0.5 0.5 0 units furlong\n", "create_atoms units: expected box or lattice, found 'furlong'"),
    ("create_box_zero_types", false, "create_box 0 b\n", "create_box: needs at least one atom type"),
    ("create_box_twice", true, "create_box 1 box\n", "create_box command after the simulation box is defined"),
    ("lattice_negative", false, "lattice sq -1\n", "lattice: scale must be positive"),
    ("lattice_wrong_dimension", false, "lattice fcc 0.1\n", "lattice style 'fcc' does not fit dimension 2"),
    ("lattice_origin", false, "lattice sq 0.1 origin 1.5 0 0\n", "lattice origin: must be in [0, 1)"),
    ("dump_every_zero", true, "dump d all custom 0 d.txt id\n", "dump: N must be positive"),
    ("dump_twice", true, "dump d all custom 1 d.txt id\ndump d all custom 1 e.txt id\n", "dump: ID 'd' is already in use"),
    ("dump_modify_every", true, "dump d all custom 1 d.txt id\ndump_modify d every 0\n", "dump_modify every: must be positive"),
    ("dump_modify_sort", true, "dump d all custom 1 d.txt id\ndump_modify d sort x\n", "dump_modify sort: only 'id' and 'off' are supported"),
    ("dump_modify_unknown", true, "dump d all custom 1 d.txt id\ndump_modify d bogus 1\n", "dump_modify: keyword 'bogus' is not supported"),
    ("dump_image_size_zero", true, "dump d all image 1 a.png type type size 0 10\n", "dump image size: must be at least 1x1"),
    ("undump_missing", true, "undump nope\n", "undump: dump 'nope' does not exist"),
    ("write_data_keyword", true, "write_data x.data pair ij\n", "write_data: keyword 'pair' is not supported"),
    ("read_data_after_box", true, "read_data big.data\n", "read_data command after the simulation box is defined"),
    ("read_restart_missing", false, "read_restart nothere.restart\n", "read_restart"),
    ("restart_negative", true, "restart -1 a.restart\n", "restart: N must not be negative"),
];

#[test]
fn bad_inputs_are_refused_with_located_errors() {
    assert!(CASES.len() >= 50, "{} cases", CASES.len());
    let mut failures = Vec::new();
    for (name, with_box, rest, want) in CASES {
        let script = if *with_box {
            format!("{BOX}{rest}")
        } else {
            format!("{PRE}{rest}")
        };
        let mut args: Vec<&str> = Vec::new();
        if name.starts_with("safe_") {
            args.push("--safe");
        }
        let r = Run::new(name)
            .file(
                "big.data",
                "meniscus data\n\n20000000000 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n-0.1 0.1 zlo zhi\n\nAtoms\n\n",
            )
            .file(
                "types.data",
                "meniscus data\n\n1 atoms\n900000 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n-0.1 0.1 zlo zhi\n\nAtoms\n\n",
            )
            .script(&script)
            .run(&args);
        let first = r.stderr.lines().next().unwrap_or("");
        let located = first.starts_with("in.lmp:") && first.contains(": error: ");
        if r.code != 1 || !located || !first.contains(want) || r.stderr.contains("panicked") {
            failures.push(format!(
                "{name}: exit {}\n  got  {first}\n  want …{want}…",
                r.code
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
