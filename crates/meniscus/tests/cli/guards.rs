//! What the guards and the safe mode let through, and what they keep small: a refused
//! request stays within a 2 GB address space; `dump_modify format float %.17g` writes
//! every bit of x; `--safe` runs a script that writes only below its directory.

use crate::common::Run;
use std::process::Command;

const BOX: &str = "units si\ndimension 2\natom_style meso/multiphase\nboundary p p p\nregion box block 0 1 0 1 -0.01 0.01 units box\ncreate_box 2 box\nlattice sq 0.1 origin 0.3 0.7 0\ncreate_atoms 1 box\nset group all mass 0.01\nset group all meso_rho 1\nvelocity all create 1.0 4928 dist gaussian\npair_style sph/rhosum/multiphase 1\npair_coeff * * 0.3\nfix 1 all meso\n";

/// 10^10 particles asked for under a 2 GB address-space limit: refused at once, with the
/// count and the bytes, instead of an allocation failure.
#[test]
fn a_huge_lattice_is_refused_within_a_small_address_space() {
    let r = Run::new("guard-prlimit").script(
        "units si\ndimension 2\natom_style meso\nboundary p p p\nregion b block 0 1 0 1 -0.1 0.1 units box\ncreate_box 1 b\nlattice sq 0.00001\ncreate_atoms 1 box\n",
    );
    let Ok(o) = Command::new("prlimit")
        .arg("--as=2000000000")
        .arg("--")
        .arg(env!("CARGO_BIN_EXE_meniscus"))
        .args(["--threads", "1", "-in", "in.lmp", "-log", "none"])
        .current_dir(&r.dir)
        .output()
    else {
        eprintln!("prlimit is not available: skipped");
        return;
    };
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.starts_with("in.lmp:8:1: error: create_atoms: 10000000000 particles need about 9.0 TB, more than the "),
        "{err}"
    );
    // the limit itself is what is available: under 2 GB
    assert!(
        err.contains(" GB available") || err.contains(" MB available"),
        "{err}"
    );
}

/// `format float %.17g`: each x of the dump parses back to the bits that write_data
/// (shortest round-trip digits) holds; `format int`/`format N` change only their columns.
#[test]
fn format_float_17g_round_trips_every_bit() {
    let r = Run::new("format-17g")
        .script(&format!(
            "{BOX}run 3\ndump d all custom 1 d.txt id type x y vx\ndump_modify d sort id format float %.17g format int %5d format 5 %.3e\nrun 0\nwrite_data s.data\n"
        ))
        .run(&[]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let dump = std::fs::read_to_string(r.dir.join("d.txt")).unwrap();
    let data = std::fs::read_to_string(r.dir.join("s.data")).unwrap();
    let rows: Vec<&str> = dump
        .lines()
        .skip_while(|l| !l.starts_with("ITEM: ATOMS"))
        .skip(1)
        .collect();
    assert_eq!(rows.len(), 100);
    // Atoms # meso/multiphase: id type rho mass e cv x y z ix iy iz
    let atoms: Vec<Vec<&str>> = data
        .lines()
        .skip_while(|l| !l.starts_with("Atoms"))
        .skip(2)
        .take(100)
        .map(|l| l.split_whitespace().collect())
        .collect();
    for (row, atom) in rows.iter().zip(&atoms) {
        let w: Vec<&str> = row.split_whitespace().collect();
        assert_eq!(
            w[0].trim().parse::<u64>().unwrap(),
            atom[0].parse().unwrap()
        );
        assert_eq!(
            row.len() - row.trim_start().len(),
            5 - w[0].len(),
            "%5d pads: '{row}'"
        );
        let x: f64 = w[2].parse().unwrap();
        let want: f64 = atom[6].parse().unwrap();
        assert_eq!(x.to_bits(), want.to_bits(), "x of '{row}' vs '{}'", atom[6]);
        assert!(
            w[4].contains('e') && w[4].split('e').next().unwrap().len() <= 6,
            "{row}"
        );
    }
}

/// `--safe` runs a script whose files are all below its directory.
#[test]
fn safe_mode_runs_a_script_that_stays_below_its_directory() {
    let r = Run::new("safe-ok")
        .script(&format!(
            "shell mkdir out\nlog out/log.txt\n{BOX}dump d all custom 1 out/d.*.txt id x\nfix p all print 1 \"$(step)\" file out/p.txt\nprint hi file ./out/../out/hi.txt\nrestart 1 out/r.*\nrun 1\nwrite_data out/s.data\n"
        ))
        .run(&["--safe"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    for f in [
        "log.txt", "d.0.txt", "d.1.txt", "p.txt", "hi.txt", "r.1", "s.data",
    ] {
        assert!(r.dir.join("out").join(f).exists(), "out/{f}");
    }
}
