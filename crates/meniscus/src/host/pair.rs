//! `pair_style` and `pair_coeff`.

use super::util::type_range;
use super::{engine_err, need_sim, Meniscus};
use lmp_script::{parse_number, Command, Result, ScriptError};
use sph::physics::{Arg, STYLES};
use sph::{ForceField, StyleEntry, StyleKind};

/// What the `pair_style` line said, for `pair_coeff` and the check before a run.
#[derive(Clone, Debug)]
pub struct PairState {
    /// `hybrid` or `hybrid/overlay`: pair_coeff names the sub-style.
    pub hybrid: bool,
    /// Type pairs given a pair_coeff line (or `none`), `(ntypes+1)²`, symmetric.
    pub assigned: Vec<bool>,
    /// Number of types.
    pub ntypes: usize,
}

/// LAMMPS pair styles that are not SPH (named in the error as valid but unsupported).
const OTHER_STYLES: &[&str] = &[
    "lj/cut",
    "lj/cut/coul/cut",
    "lj/cut/coul/long",
    "lj/charmm/coul/long",
    "eam",
    "eam/alloy",
    "morse",
    "soft",
    "table",
    "dpd",
    "dpd/tstat",
    "zero",
    "born",
    "buck",
    "coul/cut",
    "coul/long",
    "yukawa",
    "gauss",
    "lj96/cut",
    "lj/expand",
    "lj/smooth",
    "tersoff",
    "sw",
    "meam",
    "reax/c",
    "airebo",
    "gran/hooke",
    "colloid",
    "beck",
    "mie/cut",
    "sph/lj/gpu",
];

/// Dispatches pair_style and pair_coeff.
pub fn execute(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    if cmd.name() == "pair_style" {
        pair_style(m, cmd)
    } else {
        pair_coeff(m, cmd)
    }
}

fn style_error(cmd: &Command, i: usize, name: &str) -> ScriptError {
    if OTHER_STYLES.contains(&name) {
        cmd.error_at(
            i,
            format!("pair style '{name}' is a valid LAMMPS style that meniscus does not support"),
        )
    } else {
        let known: Vec<&str> = STYLES
            .iter()
            .map(|s| s.script.map_or(s.name, |(n, _)| n))
            .collect();
        let mut known = known;
        known.dedup();
        cmd.error_at(
            i,
            format!("unknown pair style '{name}' (known: {})", known.join(", ")),
        )
    }
}

fn pair_style(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(1, usize::MAX)?;
    let sim = need_sim(&mut m.sim, cmd)?;
    let first = cmd.words[1].text.as_str();
    if first == "none" {
        cmd.expect_args(1, 1)?;
        sim.forcefield = None;
        m.st.pair = None;
        return Ok(());
    }
    let hybrid = matches!(first, "hybrid" | "hybrid/overlay");
    let start = if hybrid { 2 } else { 1 };
    if hybrid && cmd.words.len() < 3 {
        return Err(cmd.error_at(
            0,
            format!("pair_style {first}: needs at least one sub-style"),
        ));
    }
    let mut styles = Vec::new();
    let mut k = start;
    while k < cmd.words.len() {
        let name = cmd.words[k].text.as_str();
        let mut kind = StyleKind::from_name(name).ok_or_else(|| style_error(cmd, k - 1, name))?;
        // a style written as NAME KEYWORD (`sph/surfacetension reference`)
        if let Some(st) = STYLES.iter().find(|st| {
            st.script.is_some_and(|(n, kw)| {
                n == name && cmd.words.get(k + 1).is_some_and(|w| w.text == kw)
            })
        }) {
            kind = st.kind;
            k += 1;
        } else if m.st.reference {
            // the reference's arithmetic: NAME means NAME reference where that exists
            if let Some(st) = STYLES
                .iter()
                .find(|st| st.script == Some((name, "reference")))
            {
                kind = st.kind;
            }
        }
        let mut every = 0;
        if kind.takes_every() {
            let w = cmd.words.get(k + 1).ok_or_else(|| {
                cmd.error_at(
                    k - 1,
                    format!(
                        "pair style {name}: needs the number of steps between sums (e.g. {name} 1)"
                    ),
                )
            })?;
            every = w.text.parse::<u64>().map_err(|_| {
                cmd.error_at(
                    k,
                    format!(
                        "pair style {name}: expected an integer step count, found '{}'",
                        w.text
                    ),
                )
            })?;
            k += 1;
        }
        k += 1;
        if !hybrid && k < cmd.words.len() {
            return Err(cmd.error_at(
                k - 1,
                format!(
                    "pair_style {name}: unexpected argument '{}'",
                    cmd.words[k].text
                ),
            ));
        }
        styles.push(StyleEntry { kind, every });
    }
    let nt = sim.ntypes as usize;
    let ff = ForceField::new(sim.domain.dim, nt, &styles).map_err(|e| engine_err(cmd, e))?;
    sim.forcefield = Some(ff);
    sim.invalidate();
    m.st.pair = Some(PairState {
        hybrid,
        assigned: vec![false; (nt + 1) * (nt + 1)],
        ntypes: nt,
    });
    Ok(())
}

fn pair_coeff(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    let sim = need_sim(&mut m.sim, cmd)?;
    let (Some(ff), Some(ps)) = (sim.forcefield.as_mut(), m.st.pair.as_mut()) else {
        return Err(ScriptError::at(
            cmd.loc(),
            "pair_coeff command before pair_style is defined",
        ));
    };
    let nt = ps.ntypes as u32;
    let (ilo, ihi) = type_range(cmd, 0, nt)?;
    let (jlo, jhi) = type_range(cmd, 1, nt)?;
    let pairs: Vec<(u32, u32)> = (ilo..=ihi)
        .flat_map(|i| (jlo.max(i)..=jhi).map(move |j| (i, j)))
        .collect();
    if pairs.is_empty() {
        return Err(cmd.error_at(
            0,
            format!(
                "pair_coeff: no type pair with I ≤ J in '{} {}' (write the smaller type first)",
                cmd.words[1].text, cmd.words[2].text
            ),
        ));
    }
    let mut k = 3;
    let kind = if ps.hybrid {
        let w = cmd.arg(2, "sub-style name")?;
        if w.text == "none" {
            cmd.expect_args(3, 3)?;
            for &(i, j) in &pairs {
                ff.clear_pair(i, j).map_err(|e| engine_err(cmd, e))?;
                mark(ps, i, j);
            }
            return Ok(());
        }
        k = 4;
        let mut kind = StyleKind::from_name(&w.text).ok_or_else(|| style_error(cmd, 2, &w.text))?;
        // a style written as NAME KEYWORD on the pair_style line: its pair_coeff lines still
        // name NAME
        if let Some(st) = STYLES.iter().find(|st| {
            st.script.is_some_and(|(n, _)| n == w.text)
                && ff.styles().iter().any(|s| s.kind == st.kind)
        }) {
            kind = st.kind;
        }
        if !ff.styles().iter().any(|s| s.kind == kind) {
            return Err(cmd.error_at(
                2,
                format!(
                    "pair_coeff: style '{}' is not on the pair_style line",
                    w.text
                ),
            ));
        }
        kind
    } else {
        if cmd.words.len() == 4 && cmd.words[3].text == "none" {
            for &(i, j) in &pairs {
                ff.clear_pair(i, j).map_err(|e| engine_err(cmd, e))?;
                mark(ps, i, j);
            }
            return Ok(());
        }
        ff.styles()[0].kind
    };
    // the style parses its own words (numbers read as the script language reads them)
    let style = kind.style();
    let args: Vec<Arg> = cmd.words[k..]
        .iter()
        .map(|w| Arg {
            text: &w.text,
            number: parse_number(&w.text),
        })
        .collect();
    for &(i, j) in &pairs {
        let c = (style.parse)(&args, i, j).map_err(|e| {
            // word k + arg; a missing word is reported at the last word there is
            let at = (k as isize + e.arg).max(1) as usize;
            cmd.error_at(at.min(cmd.words.len() - 1) - 1, e.message)
        })?;
        ff.set_coeff(kind, i, j, c)
            .map_err(|e| engine_err(cmd, e))?;
        mark(ps, i, j);
    }
    sim.invalidate();
    Ok(())
}

fn mark(ps: &mut PairState, i: u32, j: u32) {
    let n1 = ps.ntypes + 1;
    ps.assigned[i as usize * n1 + j as usize] = true;
    ps.assigned[j as usize * n1 + i as usize] = true;
}

/// Before a run: every type pair must have coefficients (LAMMPS "All pair coeffs are not set").
pub fn check(m: &Meniscus) -> std::result::Result<(), String> {
    let (Some(sim), Some(ps)) = (m.sim.as_ref(), m.st.pair.as_ref()) else {
        return Ok(());
    };
    let Some(ff) = sim.forcefield.as_ref() else {
        return Ok(());
    };
    if !ps.hybrid {
        let n1 = ps.ntypes + 1;
        for i in 1..=ps.ntypes {
            for j in i..=ps.ntypes {
                if !ps.assigned[i * n1 + j] {
                    return Err(format!(
                        "pair coefficients are missing for types {i} {j} (pair style {})",
                        ff.styles()[0].kind.name()
                    ));
                }
            }
        }
        return Ok(());
    }
    let n1 = ps.ntypes + 1;
    for i in 1..=ps.ntypes {
        for j in i..=ps.ntypes {
            if !ps.assigned[i * n1 + j] {
                return Err(format!(
                    "pair coefficients are missing for types {i} {j}: under hybrid every pair of types needs a pair_coeff line (or `pair_coeff {i} {j} none`)"
                ));
            }
        }
    }
    Ok(())
}
