//! The words of `fix ave/time` and `fix ave/spatial`, which share their sampling (Nevery
//! Nrepeat Nfreq), their list of values and their keywords; [`super::ave_time`] and
//! [`super::ave_spatial`] run them.

use super::ave_spatial::{Origin, Spatial};
use super::ave_time::AveTime;
use super::{Args, Made};
use lmp_script::Result;
use std::io::Write;

/// Parses `fix ave/time Nevery Nrepeat Nfreq values... [file F] [ave one|running]`.
pub fn time(a: &mut Args) -> Result<Made> {
    parse(a, "ave/time")
}

/// Parses `fix ave/spatial Nevery Nrepeat Nfreq dim origin delta values... [keywords]`.
pub fn spatial(a: &mut Args) -> Result<Made> {
    parse(a, "ave/spatial")
}

fn parse(a: &mut Args, style: &str) -> Result<Made> {
    let cmd = a.cmd;
    let id = &cmd.words[1].text;
    let every = a.every()?;
    let repeat = cmd.i64_arg(4, "Nrepeat")?;
    let freq = cmd.i64_arg(5, "Nfreq")?;
    if repeat < 1 || freq < 1 || freq % every as i64 != 0 || (repeat - 1) * every as i64 >= freq {
        return Err(cmd.error_at(
            4,
            format!("fix {style}: needs Nfreq a multiple of Nevery and (Nrepeat-1)*Nevery < Nfreq"),
        ));
    }
    let (repeat, freq) = (repeat as u64, freq as u64);
    let mut k = 7;
    let (mut axis, mut origin, mut delta) = (0, Origin::Lower, 0.0);
    if style == "ave/spatial" {
        axis = match cmd.arg(6, "dim")?.text.as_str() {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            o => {
                return Err(cmd.error_at(
                    6,
                    format!("fix ave/spatial: dim must be x, y or z, found '{o}'"),
                ))
            }
        };
        origin = match cmd.arg(7, "origin")?.text.as_str() {
            "lower" => Origin::Lower,
            "center" => Origin::Center,
            "upper" => Origin::Upper,
            _ => Origin::At(cmd.f64_arg(7, "origin")?),
        };
        delta = cmd.f64_arg(8, "delta")?;
        if !(delta > 0.0) {
            return Err(cmd.error_at(8, "fix ave/spatial: delta must be positive"));
        }
        if matches!(
            cmd.words.get(10).map(|w| w.text.as_str()),
            Some("x" | "y" | "z")
        ) {
            return Err(cmd.error_at(
                9,
                "fix ave/spatial: only one dimension of bins is supported",
            ));
        }
        k = 10;
    }
    let mut values = Vec::new();
    while k < cmd.words.len() {
        let t = &cmd.words[k].text;
        if matches!(
            t.as_str(),
            "file"
                | "ave"
                | "units"
                | "region"
                | "norm"
                | "start"
                | "off"
                | "title1"
                | "title2"
                | "title3"
                | "mode"
                | "overwrite"
                | "ave/time"
        ) {
            break;
        }
        values.push(t.clone());
        k += 1;
    }
    if values.is_empty() {
        return Err(cmd.error_at(
            k.min(cmd.words.len()) - 1,
            format!("fix {style}: needs at least one value"),
        ));
    }
    let mut file = None;
    let mut running = false;
    let mut reduced = false;
    let mut region = None;
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.clone();
        let v = cmd.arg(k, "value")?.text.clone();
        match kw.as_str() {
            "file" => file = Some(a.open(k, &v, false)?),
            "ave" => {
                running = match v.as_str() {
                    "one" => false,
                    "running" => true,
                    o => {
                        return Err(cmd.error_at(
                            k,
                            format!("fix {style}: ave must be one or running, found '{o}'"),
                        ))
                    }
                }
            }
            "units" if style == "ave/spatial" => {
                reduced = match v.as_str() {
                    "reduced" => true,
                    "box" => false,
                    "lattice" => {
                        delta *= a.st.lattice_spacing()[axis];
                        if let Origin::At(x) = origin {
                            origin = Origin::At(x * a.st.lattice_spacing()[axis]);
                        }
                        false
                    }
                    o => {
                        return Err(cmd.error_at(
                            k,
                            format!(
                            "fix ave/spatial: units must be box, lattice or reduced, found '{o}'"
                        ),
                        ))
                    }
                }
            }
            "region" if style == "ave/spatial" => region = Some(a.st.region(cmd, k, &v)?),
            "norm" => {}
            _ => {
                return Err(cmd.error_at(
                    k - 1,
                    format!("fix {style}: keyword '{kw}' is not supported"),
                ))
            }
        }
        k += 2;
    }
    if style == "ave/spatial" && !values.is_empty() {
        // LAMMPS's default units are lattice
        if !reduced && !cmd.words.iter().any(|w| w.text == "units") {
            delta *= a.st.lattice_spacing()[axis];
            if let Origin::At(x) = origin {
                origin = Origin::At(x * a.st.lattice_spacing()[axis]);
            }
        }
    }
    if let Some(f) = file.as_mut() {
        if style == "ave/time" {
            let _ = writeln!(
                f,
                "# Time-averaged data for fix {id}\n# TimeStep {}",
                values.join(" ")
            );
        } else {
            let _ = writeln!(
                f,
                "# Spatial-averaged data for fix {id} and group {}\n# Timestep Number-of-bins\n# Bin Coord Ncount {}",
                cmd.words[2].text,
                values.join(" ")
            );
        }
    }
    let nv = values.len();
    Ok(if style == "ave/time" {
        Made::Output(Box::new(AveTime {
            every,
            repeat,
            freq,
            values,
            sum: vec![0.0; nv],
            n: 0,
            running,
            total: vec![0.0; nv],
            windows: 0,
            file,
        }))
    } else {
        Made::Output(Box::new(Spatial {
            every,
            repeat,
            freq,
            axis,
            origin,
            delta,
            reduced,
            values,
            region,
            running,
            file,
            count: Vec::new(),
            sums: Vec::new(),
            samples: 0,
            tot_count: Vec::new(),
            tot_sums: Vec::new(),
            tot_samples: 0,
        }))
    })
}

/// Whether step `s` is one of the `repeat` samples ending at a multiple of `freq`.
pub(super) fn sample_step(s: u64, every: u64, repeat: u64, freq: u64) -> bool {
    if !s.is_multiple_of(every) {
        return false;
    }
    let next = s.div_ceil(freq) * freq;
    next - s < repeat * every
}
