//! `neigh_modify` (its schedule, used under the reference's arithmetic) and `arithmetic
//! reference|meniscus`, the one switch that restores the reference's (and LAMMPS's)
//! arithmetic where meniscus differs on purpose (docs/physics.md).

use super::Meniscus;
use lmp_script::{Command, Result};

/// `neigh_modify every N delay D check yes|no [once ...] [page ...] ...`: the schedule is
/// kept; the other keywords are accepted (lists hold every pair in range whatever their
/// sizes).
pub(super) fn neigh_modify(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    let mut k = 1;
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.as_str();
        let positive = |what: &str| -> Result<u64> {
            let v = cmd.i64_arg(k, what)?;
            if v < 0 || (what == "every" && v == 0) {
                return Err(cmd.error_at(k, format!("neigh_modify {what}: must be positive")));
            }
            Ok(v as u64)
        };
        match kw {
            "every" => m.st.neigh.every = positive("every")?,
            "delay" => m.st.neigh.delay = positive("delay")?,
            "check" => m.st.neigh.check = super::super::util::yes_no(cmd, k)?,
            "once" | "cluster" => {
                super::super::util::yes_no(cmd, k)?;
            }
            "page" | "one" | "binsize" => {
                cmd.f64_arg(k, kw)?;
            }
            "include" | "exclude" | "collection/type" | "collection/interval" => {
                return Err(cmd.error_at(
                    k - 1,
                    format!(
                    "neigh_modify {kw}: is a valid LAMMPS keyword that meniscus does not support"
                ),
                ))
            }
            o => return Err(cmd.error_at(k - 1, format!("neigh_modify: unknown keyword '{o}'"))),
        }
        k += 2;
    }
    Ok(())
}

/// `arithmetic reference|meniscus`: from here on, `reference` makes `pair_style NAME` mean
/// `NAME reference` where that style exists (`sph/surfacetension`, `sph/idealgas`), adds
/// `reference` to `fix phase_change`, and rebuilds the neighbour lists on the schedule of
/// `neigh_modify` (LAMMPS's), so that its shrink-wrapped volume and its missed pairs are
/// LAMMPS's. The command-line flag `--reference` sets it before the first line.
pub(super) fn arithmetic(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(1, 1)?;
    m.st.reference = match cmd.words[1].text.as_str() {
        "reference" => true,
        "meniscus" => false,
        o => {
            return Err(cmd.error_at(
                0,
                format!("arithmetic: expected reference or meniscus, found '{o}'"),
            ))
        }
    };
    Ok(())
}
