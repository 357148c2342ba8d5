//! `delete_atoms`: region, group, overlap.

use super::say;
use crate::host::{need_sim, Meniscus};
use lmp_script::{Command, Interpreter, Result};
use sph::{Boundary, DVec3, Simulation};
use std::collections::HashMap;

/// `delete_atoms region R | group G | overlap CUT G1 G2 [compress yes/no] [mol yes/no]`.
pub(super) fn delete_atoms(
    m: &mut Meniscus,
    interp: &mut Interpreter,
    cmd: &Command,
) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    need_sim(&mut m.sim, cmd)?;
    let style = cmd.words[1].text.clone();
    let sim = m.sim.as_ref().expect("checked");
    let n = sim.particles.n_local();
    let group_mask = |k: usize| {
        let g = &cmd.words[k].text;
        sim.groups
            .mask(g)
            .ok_or_else(|| cmd.error_at(k - 1, format!("delete_atoms: group '{g}' does not exist")))
    };
    let (doomed, mut k): (Vec<bool>, usize) = match style.as_str() {
        "region" => {
            let rid = cmd.arg(1, "region")?.text.clone();
            let r = m.st.region(cmd, 1, &rid)?;
            let p = &sim.particles;
            ((0..n).map(|i| r.contains(p.x[i])).collect(), 3)
        }
        "group" => {
            cmd.arg(1, "group")?;
            let g = group_mask(2)?;
            let p = &sim.particles;
            ((0..n).map(|i| p.mask[i] & g != 0).collect(), 3)
        }
        "overlap" => {
            let cut = cmd.f64_arg(1, "cutoff")?;
            if !(cut > 0.0) {
                return Err(cmd.error_at(1, "delete_atoms overlap: the cutoff must be positive"));
            }
            cmd.arg(3, "second group")?;
            let (g1, g2) = (group_mask(3)?, group_mask(4)?);
            (overlap(sim, cut, g1, g2), 5)
        }
        "porosity" | "variable" | "partial" => {
            return Err(cmd.error_at(
                0,
                format!("delete_atoms style '{style}' is not supported (region, group, overlap)"),
            ))
        }
        o => {
            return Err(cmd.error_at(
                0,
                format!("delete_atoms: unknown style '{o}' (region, group, overlap)"),
            ))
        }
    };
    let mut compress = true;
    while k < cmd.words.len() {
        let key = cmd.words[k].text.as_str();
        let yes = match cmd.arg(k, "yes or no")?.text.as_str() {
            "yes" => true,
            "no" => false,
            o => {
                return Err(cmd.error_at(
                    k,
                    format!("delete_atoms {key}: expected yes or no, found '{o}'"),
                ))
            }
        };
        match key {
            "compress" => compress = yes,
            "mol" if yes => {
                return Err(
                    cmd.error_at(k, "delete_atoms mol yes: atoms here carry no molecule IDs")
                )
            }
            "mol" => {}
            "bond" => {}
            o => return Err(cmd.error_at(k - 1, format!("delete_atoms: unknown keyword '{o}'"))),
        }
        k += 2;
    }
    let sim = m.sim.as_mut().expect("checked");
    let gone = doomed.iter().filter(|&&d| d).count();
    sim.remove_particles(|_, i| doomed[i]);
    if compress {
        sim.compress_ids();
    }
    m.st.fresh = false;
    say(
        interp,
        format!(
            "Deleted {gone} atoms, new total = {}",
            sim.particles.n_local()
        ),
    );
    Ok(())
}

/// Which particles `overlap CUT G1 G2` deletes: each particle of G1 within CUT of a
/// particle of G2 that is still there, taken in order of ID (so that of two overlapping
/// particles in both groups, the one with the lower ID goes). Distances are
/// minimum-image across periodic axes.
fn overlap(sim: &Simulation, cut: f64, g1: u32, g2: u32) -> Vec<bool> {
    let p = &sim.particles;
    let d = &sim.domain;
    let n = p.n_local();
    let len = d.length();
    let periodic: Vec<bool> = (0..3)
        .map(|a| d.boundary[a] == Boundary::Periodic)
        .collect();
    // cells of side ≥ cut over the box (periodic axes wrap the cell index)
    let cells = |a: usize| ((len[a] / cut).floor() as i64).max(1);
    let nc = [cells(0), cells(1), cells(2)];
    let cell_of = |x: DVec3| -> [i64; 3] {
        let mut c = [0; 3];
        for a in 0..3 {
            let s = ((x[a] - d.lo[a]) / len[a] * nc[a] as f64).floor() as i64;
            c[a] = s.clamp(0, nc[a] - 1);
        }
        c
    };
    let mut bins: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for i in 0..n {
        if p.mask[i] & g2 != 0 {
            bins.entry(cell_of(p.x[i])).or_default().push(i);
        }
    }
    let mut order: Vec<usize> = (0..n).filter(|&i| p.mask[i] & g1 != 0).collect();
    order.sort_by_key(|&i| p.id[i]);
    let mut doomed = vec![false; n];
    let near = |i: usize, j: usize| {
        let mut r = p.x[j] - p.x[i];
        for a in 0..3 {
            if periodic[a] {
                r[a] -= len[a] * (r[a] / len[a]).round();
            }
        }
        r.length_squared() < cut * cut
    };
    for &i in &order {
        let c = cell_of(p.x[i]);
        let mut hit = false;
        'search: for dz in -1..=1 {
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let mut q = [c[0] + dx, c[1] + dy, c[2] + dz];
                    let mut valid = true;
                    for a in 0..3 {
                        if q[a] < 0 || q[a] >= nc[a] {
                            if periodic[a] {
                                q[a] = q[a].rem_euclid(nc[a]);
                            } else {
                                valid = false;
                            }
                        }
                    }
                    if !valid {
                        continue;
                    }
                    for &j in bins.get(&q).map_or(&[][..], |v| v.as_slice()) {
                        if j != i && !doomed[j] && near(i, j) {
                            hit = true;
                            break 'search;
                        }
                    }
                }
            }
        }
        doomed[i] = hit;
    }
    doomed
}
