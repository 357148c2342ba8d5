//! `set` (per-atom values) and `mass` (per-type masses).

use super::say;
use crate::host::util::{id_range, type_range, NumOrVar, Rng};
use crate::host::{need_sim, Meniscus};
use lmp_script::{Command, Interpreter, Result};

pub(super) fn mass(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, 2)?;
    let sim = need_sim(&mut m.sim, cmd)?;
    if !sim.per_type_mass {
        return Err(cmd.error_at(
            0,
            "mass: atom_style meso/multiphase has per-atom masses (use set ... mass)",
        ));
    }
    let (lo, hi) = type_range(cmd, 0, sim.ntypes)?;
    let v = cmd.f64_arg(1, "mass")?;
    if !(v > 0.0) {
        return Err(cmd.error_at(
            1,
            format!("mass: must be positive, found {}", cmd.words[2].text),
        ));
    }
    for t in lo..=hi {
        sim.type_mass[t as usize] = Some(v);
    }
    Ok(())
}

/// Indices of owned particles selected by `set`/`velocity`-style selectors.
fn select(m: &Meniscus, cmd: &Command, style_at: usize) -> Result<Vec<bool>> {
    let sim = m.sim.as_ref().expect("caller checked");
    let p = &sim.particles;
    let n = p.n_local();
    let style = cmd.arg(style_at, "selector style")?.text.as_str();
    let id = cmd.arg(style_at + 1, "selector id")?.text.clone();
    Ok(match style {
        "atom" => {
            let maxid = p.id[..n].iter().copied().max().unwrap_or(0);
            let (lo, hi) = id_range(cmd, style_at + 1, maxid)?;
            (0..n).map(|i| p.id[i] >= lo && p.id[i] <= hi).collect()
        }
        "type" => {
            let (lo, hi) = type_range(cmd, style_at + 1, sim.ntypes)?;
            (0..n).map(|i| p.kind[i] >= lo && p.kind[i] <= hi).collect()
        }
        "group" => {
            let g = sim.groups.mask(&id).ok_or_else(|| {
                cmd.error_at(
                    style_at + 1,
                    format!("{}: group '{id}' does not exist", cmd.name()),
                )
            })?;
            (0..n).map(|i| p.mask[i] & g != 0).collect()
        }
        "region" => {
            let r = m.st.region(cmd, style_at + 1, &id)?;
            (0..n).map(|i| r.contains(p.x[i])).collect()
        }
        "mol" => return Err(cmd.error_at(style_at, "set mol: molecules are not supported")),
        o => {
            return Err(cmd.error_at(
                style_at,
                format!(
                    "{}: expected atom, type, group or region, found '{o}'",
                    cmd.name()
                ),
            ))
        }
    })
}

/// Values of a number or `v_` atom variable for every owned particle.
pub(super) fn values(
    m: &mut Meniscus,
    interp: &mut Interpreter,
    cmd: &Command,
    i: usize,
    what: &str,
) -> Result<Vec<f64>> {
    let n = m.sim.as_ref().map_or(0, |s| s.particles.n_local());
    match crate::host::util::num_or_var(cmd, i, what)? {
        NumOrVar::Num(x) => Ok(vec![x; n]),
        NumOrVar::Var(v) => {
            if interp.variable_style(&v).is_none() {
                return Err(
                    cmd.error_at(i, format!("{}: variable '{v}' does not exist", cmd.name()))
                );
            }
            interp
                .atom_variable(&v, &mut m.ctx())
                .map_err(|e| cmd.error_at(i, format!("{}: {}", cmd.name(), e.message)))
        }
    }
}

pub(super) fn set(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(4, usize::MAX)?;
    need_sim(&mut m.sim, cmd)?;
    let sel = select(m, cmd, 0)?;
    let mut k = 3;
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.clone();
        let mut count = 0usize;
        match crate::host::names::set_keyword(&kw) {
            "type/fraction" => {
                let ntypes = m.sim.as_ref().map_or(0, |s| s.ntypes);
                let (t, _) = type_range(cmd, k, ntypes)?;
                let frac = cmd.f64_arg(k + 1, "fraction")?;
                let seed = cmd.i64_arg(k + 2, "seed")?;
                if !(0.0..=1.0).contains(&frac) || seed <= 0 {
                    return Err(cmd.error_at(
                        k + 1,
                        "set type/fraction: needs a fraction in [0, 1] and a positive seed",
                    ));
                }
                let mut rng = Rng::new(seed as u64);
                let sim = m.sim.as_mut().expect("checked");
                let p = &mut sim.particles;
                for (i, &s) in sel.iter().enumerate() {
                    if s && rng.uniform() < frac {
                        p.kind[i] = t;
                        count += 1;
                    }
                }
                k += 4;
            }
            "type" | "mass" | "meso_rho" | "meso_e" | "meso_cv" | "x" | "y" | "z" | "vx" | "vy"
            | "vz" => {
                let v = values(m, interp, cmd, k, &kw)?;
                let sim = m.sim.as_mut().expect("checked");
                if kw == "mass" && sim.per_type_mass {
                    return Err(cmd.error_at(
                        k - 1,
                        "set mass: atom_style meso has per-type masses (use the mass command)",
                    ));
                }
                let ntypes = sim.ntypes;
                let p = &mut sim.particles;
                for (i, &s) in sel.iter().enumerate() {
                    if !s {
                        continue;
                    }
                    let x = v[i];
                    match crate::host::names::set_keyword(&kw) {
                        "type" => {
                            let t = x as i64;
                            if t < 1 || t > ntypes as i64 || x.fract() != 0.0 {
                                return Err(cmd.error_at(
                                    k,
                                    format!("set type: type {x} is out of range 1..{ntypes}"),
                                ));
                            }
                            p.kind[i] = t as u32;
                        }
                        "mass" => {
                            if !(x > 0.0) {
                                return Err(cmd.error_at(
                                    k,
                                    format!("set mass: must be positive, found {x}"),
                                ));
                            }
                            p.mass[i] = x
                        }
                        "meso_rho" => p.rho[i] = x,
                        "meso_e" => p.e[i] = x,
                        "meso_cv" => p.cv[i] = x,
                        "x" => p.x[i].x = x,
                        "y" => p.x[i].y = x,
                        "z" => p.x[i].z = x,
                        "vx" => p.v[i].x = x,
                        "vy" => p.v[i].y = x,
                        _ => p.v[i].z = x,
                    }
                    count += 1;
                }
                k += 2;
            }
            "charge" | "dipole" | "image" | "mol" | "diameter" | "density" | "quat" | "spin"
            | "omega" | "angmom" | "theta" | "bond" | "angle" | "volume" | "meso_t" => {
                return Err(cmd.error_at(k - 1, format!("set keyword '{kw}' is not supported")))
            }
            _ => return Err(cmd.error_at(k - 1, format!("set: unknown keyword '{kw}'"))),
        }
        say(interp, format!("  {count} settings made for {kw}"));
    }
    m.sim.as_mut().expect("checked").invalidate();
    Ok(())
}
