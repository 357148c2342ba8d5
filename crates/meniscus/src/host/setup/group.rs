//! `group`: region, type, id, variable, subtract, union, intersect, delete, clear, empty.

use super::say;
use crate::host::ctx::{Ctx, Data};
use crate::host::{engine_err, need_sim, Meniscus};
use lmp_script::{parse_number, Command, Interpreter, Result, VarStyle};

pub(super) fn group(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    let sim = need_sim(&mut m.sim, cmd)?;
    let name = cmd.words[1].text.clone();
    let style = cmd.words[2].text.clone();
    if name == "all" && style != "clear" {
        return Err(cmd.error_at(0, "group: cannot change group 'all'"));
    }
    if style == "delete" {
        let bit = sim.groups.delete(&name).map_err(|e| engine_err(cmd, e))?;
        let n = sim.particles.n_local();
        for i in 0..n {
            sim.particles.mask[i] &= !bit;
        }
        return Ok(());
    }
    let n = sim.particles.n_local();
    let add: Vec<bool> = match style.as_str() {
        "clear" | "empty" => vec![false; n],
        "region" => {
            cmd.expect_args(3, 3)?;
            let rid = cmd.words[3].text.clone();
            let r = m.st.region(cmd, 2, &rid)?;
            let sim = m.sim.as_ref().expect("checked");
            (0..n).map(|i| r.contains(sim.particles.x[i])).collect()
        }
        "type" | "id" => {
            cmd.expect_args(3, usize::MAX)?;
            let p = &sim.particles;
            let vals: Vec<f64> = if style == "type" {
                p.kind[..n].iter().map(|&t| t as f64).collect()
            } else {
                p.id[..n].iter().map(|&t| t as f64).collect()
            };
            let mut sel = vec![false; n];
            let a = &cmd.words[3..];
            let op = a[0].text.as_str();
            if matches!(op, "<" | ">" | "<=" | ">=" | "==" | "!=" | "<>") {
                let x = cmd.f64_arg(3, "value")?;
                let y = if op == "<>" {
                    cmd.f64_arg(4, "upper value")?
                } else {
                    0.0
                };
                for (i, &v) in vals.iter().enumerate() {
                    sel[i] = match op {
                        "<" => v < x,
                        ">" => v > x,
                        "<=" => v <= x,
                        ">=" => v >= x,
                        "==" => v == x,
                        "!=" => v != x,
                        _ => v >= x && v <= y,
                    };
                }
            } else {
                for (k, w) in a.iter().enumerate() {
                    let t = w.text.as_str();
                    let (lo, hi) = if let Some((l, h)) = t.split_once(':') {
                        (parse_number(l), parse_number(h))
                    } else {
                        (parse_number(t), parse_number(t))
                    };
                    let (Some(lo), Some(hi)) = (lo, hi) else {
                        return Err(cmd.error_at(
                            3 + k,
                            format!("group {style}: expected a number or a range a:b, found '{t}'"),
                        ));
                    };
                    if style == "type" && (lo < 1.0 || hi > sim.ntypes as f64) {
                        return Err(cmd.error_at(
                            3 + k,
                            format!("group type: type {t} is out of range 1..{}", sim.ntypes),
                        ));
                    }
                    for (i, &v) in vals.iter().enumerate() {
                        sel[i] |= v >= lo && v <= hi;
                    }
                }
            }
            sel
        }
        "subtract" | "union" | "intersect" => {
            cmd.expect_args(3, usize::MAX)?;
            let mut masks = Vec::new();
            for k in 3..cmd.words.len() {
                let g = &cmd.words[k].text;
                masks.push(sim.groups.mask(g).ok_or_else(|| {
                    cmd.error_at(k - 1, format!("group: group '{g}' does not exist"))
                })?);
            }
            let p = &sim.particles;
            (0..n)
                .map(|i| {
                    let has = |mk: u32| p.mask[i] & mk != 0;
                    match style.as_str() {
                        "subtract" => has(masks[0]) && !masks[1..].iter().any(|&mk| has(mk)),
                        "union" => masks.iter().any(|&mk| has(mk)),
                        _ => masks.iter().all(|&mk| has(mk)),
                    }
                })
                .collect()
        }
        "variable" => {
            cmd.expect_args(3, 3)?;
            let w = &cmd.words[3].text;
            let name = w.strip_prefix("v_").unwrap_or(w);
            match interp.variable_style(name) {
                Some(VarStyle::Atom) => {}
                Some(_) => {
                    return Err(cmd.error_at(
                        2,
                        format!("group variable: '{name}' is not an atom-style variable"),
                    ))
                }
                None => {
                    return Err(cmd.error_at(
                        2,
                        format!("group variable: variable '{name}' does not exist"),
                    ))
                }
            }
            let sim = m.sim.as_ref().expect("checked");
            let mut ctx = Ctx {
                data: Some(Data::from_sim(sim)),
                st: &m.st,
            };
            let v = interp
                .atom_variable(name, &mut ctx)
                .map_err(|e| e.or_at(cmd.loc()))?;
            v.iter().map(|&x| x != 0.0).collect()
        }
        "molecule" | "include" | "dynamic" | "static" => {
            return Err(cmd.error_at(1, format!("group style '{style}' is not supported")))
        }
        o => return Err(cmd.error_at(1, format!("group: unknown style '{o}'"))),
    };
    let sim = m.sim.as_mut().expect("checked");
    let bit = sim
        .groups
        .find_or_create(&name)
        .map_err(|e| engine_err(cmd, e))?;
    let p = &mut sim.particles;
    if matches!(style.as_str(), "clear" | "empty") {
        for i in 0..n {
            p.mask[i] &= !bit;
        }
    }
    for (i, &a) in add.iter().enumerate() {
        if a {
            p.mask[i] |= bit;
        }
    }
    let count = (0..n).filter(|&i| p.mask[i] & bit != 0).count();
    say(interp, format!("{count} atoms in group {name}"));
    Ok(())
}
