//! `velocity` and `displace_atoms`.

use super::set::values;
use crate::host::util::{yes_no, Rng};
use crate::host::{need_sim, Meniscus};
use lmp_script::{Command, Interpreter, Result};
use sph::DVec3;

pub(super) fn velocity(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    let sim = need_sim(&mut m.sim, cmd)?;
    let gname = cmd.words[1].text.clone();
    let g = sim
        .groups
        .mask(&gname)
        .ok_or_else(|| cmd.error_at(0, format!("velocity: group '{gname}' does not exist")))?;
    let style = cmd.words[2].text.clone();
    let nfixed = match style.as_str() {
        "set" => 6,
        "create" => 5,
        "zero" => 4,
        "scale" | "ramp" => {
            return Err(cmd.error_at(1, format!("velocity style '{style}' is not supported")))
        }
        o => {
            return Err(cmd.error_at(
                1,
                format!("velocity: expected set, create or zero, found '{o}'"),
            ))
        }
    };
    // keywords
    let mut units_box = false;
    let mut dist_gauss = false;
    let mut mom = true;
    let mut k = nfixed;
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.as_str();
        match kw {
            "units" => units_box = crate::host::util::box_units(cmd, k)?,
            "dist" => {
                dist_gauss = match cmd.arg(k, "uniform or gaussian")?.text.as_str() {
                    "gaussian" => true,
                    "uniform" => false,
                    o => {
                        return Err(cmd.error_at(
                            k,
                            format!("velocity dist: expected uniform or gaussian, found '{o}'"),
                        ))
                    }
                }
            }
            "mom" => mom = yes_no(cmd, k)?,
            "sum" | "rot" | "loop" | "temp" | "bias" => {
                let v = cmd.arg(k, "value")?.text.as_str();
                if (kw == "sum" || kw == "rot") && v == "yes" {
                    return Err(cmd.error_at(k, format!("velocity {kw} yes is not supported")));
                }
            }
            o => return Err(cmd.error_at(k - 1, format!("velocity: unknown keyword '{o}'"))),
        }
        k += 2;
    }
    let n = sim.particles.n_local();
    let sel: Vec<bool> = (0..n).map(|i| sim.particles.mask[i] & g != 0).collect();
    match style.as_str() {
        "set" => {
            let sp = if units_box {
                [1.0; 3]
            } else {
                m.st.lattice_spacing()
            };
            let mut comps: [Option<Vec<f64>>; 3] = [None, None, None];
            for a in 0..3 {
                let w = &cmd.arg(2 + a, "velocity component")?.text;
                if w == "NULL" {
                    continue;
                }
                let is_var = w.starts_with("v_");
                let mut v = values(m, interp, cmd, 2 + a, "velocity component")?;
                if !is_var {
                    v.iter_mut().for_each(|x| *x *= sp[a]);
                }
                comps[a] = Some(v);
            }
            let p = &mut m.sim.as_mut().expect("checked").particles;
            for (a, c) in comps.iter().enumerate() {
                if let Some(c) = c {
                    for i in 0..n {
                        if sel[i] {
                            p.v[i][a] = c[i];
                        }
                    }
                }
            }
        }
        "zero" => {
            let what = cmd.words[3].text.as_str();
            if what != "linear" {
                return Err(
                    cmd.error_at(2, format!("velocity zero {what}: only linear is supported"))
                );
            }
            let d = crate::host::ctx::Data::from_sim(sim);
            let (mut mt, mut pm) = (0.0, DVec3::ZERO);
            for i in 0..n {
                if sel[i] {
                    mt += d.mass(i);
                    pm += d.mass(i) * sim.particles.v[i];
                }
            }
            if mt > 0.0 {
                let vcm = pm / mt;
                for i in 0..n {
                    if sel[i] {
                        sim.particles.v[i] -= vcm;
                    }
                }
            }
        }
        _ => {
            let t = cmd.f64_arg(2, "temperature")?;
            let seed = cmd.i64_arg(3, "seed")?;
            if t < 0.0 || seed <= 0 {
                return Err(cmd.error_at(2, "velocity create: needs T ≥ 0 and a positive seed"));
            }
            let mut rng = Rng::new(seed as u64);
            let dim = sim.domain.dim;
            for i in 0..n {
                if sel[i] {
                    let mut v = DVec3::ZERO;
                    for a in 0..dim {
                        v[a] = if dist_gauss {
                            rng.normal()
                        } else {
                            rng.uniform() - 0.5
                        };
                    }
                    sim.particles.v[i] = v;
                }
            }
            let d = crate::host::ctx::Data::from_sim(sim);
            let masses: Vec<f64> = (0..n).map(|i| d.mass(i)).collect();
            if mom {
                let (mut mt, mut pm) = (0.0, DVec3::ZERO);
                for i in 0..n {
                    if sel[i] {
                        mt += masses[i];
                        pm += masses[i] * sim.particles.v[i];
                    }
                }
                if mt > 0.0 {
                    for i in 0..n {
                        if sel[i] {
                            sim.particles.v[i] -= pm / mt;
                        }
                    }
                }
            }
            let cur = {
                let m2 = crate::host::ctx::Ctx {
                    data: Some(crate::host::ctx::Data::from_sim(sim)),
                    st: &m.st,
                };
                m2.temperature(g)?
            };
            if cur > 0.0 {
                let f = (t / cur).sqrt();
                for i in 0..n {
                    if sel[i] {
                        sim.particles.v[i] *= f;
                    }
                }
            }
        }
    }
    Ok(())
}

pub(super) fn displace(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(5, usize::MAX)?;
    let sp = m.st.lattice_spacing();
    let sim = need_sim(&mut m.sim, cmd)?;
    let gname = cmd.words[1].text.clone();
    let g = sim.groups.mask(&gname).ok_or_else(|| {
        cmd.error_at(0, format!("displace_atoms: group '{gname}' does not exist"))
    })?;
    if cmd.words[2].text != "move" {
        return Err(cmd.error_at(
            1,
            format!(
                "displace_atoms style '{}' is not supported (only move)",
                cmd.words[2].text
            ),
        ));
    }
    let mut s = sp;
    let mut k = 6;
    while k < cmd.words.len() {
        if cmd.words[k].text != "units" {
            return Err(cmd.error_at(
                k - 1,
                format!("displace_atoms: unknown keyword '{}'", cmd.words[k].text),
            ));
        }
        s = if crate::host::util::box_units(cmd, k)? {
            [1.0; 3]
        } else {
            sp
        };
        k += 2;
    }
    let d = DVec3::new(
        cmd.f64_arg(2, "dx")? * s[0],
        cmd.f64_arg(3, "dy")? * s[1],
        cmd.f64_arg(4, "dz")? * s[2],
    );
    let n = sim.particles.n_local();
    for i in 0..n {
        if sim.particles.mask[i] & g != 0 {
            sim.particles.x[i] += d;
        }
    }
    sim.invalidate();
    Ok(())
}
