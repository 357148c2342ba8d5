//! `fix` and `unfix`: the engine's fixes (integrators and constraints) and the output fixes
//! the program runs itself at the end of a step (print, ave/time, ave/spatial).

use super::ctx::{Ctx, Data};
use super::util::{num_or_var, NumOrVar};
use super::{need_sim, Meniscus, State};
use lmp_script::{Command, Interpreter, Location, Result, ScriptError};
use sph::region::Shape;
use sph::{DVec3, Fix, MesoQuantity, NamedFix, RegionSel, Value};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::sync::Arc;

/// An output fix run by the program at the end of steps.
pub struct HostFix {
    /// ID.
    pub id: String,
    /// Group mask.
    pub group: u32,
    /// What it does.
    pub kind: HostKind,
    /// Where it was defined (for errors while it runs).
    pub loc: Location,
}

/// Output fix styles.
pub enum HostKind {
    /// `fix print N "text" [file F | append F] [screen yes/no] [title T]`.
    Print {
        /// Every N steps.
        every: u64,
        /// The text, substituted each time.
        text: String,
        /// Output file.
        file: Option<BufWriter<File>>,
        /// Also to the screen.
        screen: bool,
    },
    /// `fix ave/time Nevery Nrepeat Nfreq values... [file F] [ave one|running]`.
    AveTime {
        /// Sampling.
        every: u64,
        /// Samples per average.
        repeat: u64,
        /// Output interval.
        freq: u64,
        /// `v_`, `c_`, `c_[i]`, `f_` values.
        values: Vec<String>,
        /// Running sums of the current window.
        sum: Vec<f64>,
        /// Samples in the window.
        n: u64,
        /// `ave running`: average over all windows.
        running: bool,
        /// Totals of running averages.
        total: Vec<f64>,
        /// Windows so far.
        windows: u64,
        /// Output file.
        file: Option<BufWriter<File>>,
    },
    /// `fix ave/spatial Nevery Nrepeat Nfreq dim origin delta values... [keywords]` (one
    /// dimension of bins).
    AveSpatial(Box<Spatial>),
}

/// State of `fix ave/spatial`.
pub struct Spatial {
    every: u64,
    repeat: u64,
    freq: u64,
    axis: usize,
    origin: Origin,
    delta: f64,
    reduced: bool,
    values: Vec<String>,
    region: Option<Arc<Shape>>,
    running: bool,
    file: Option<BufWriter<File>>,
    // accumulators over the current window and over all windows
    count: Vec<f64>,
    sums: Vec<Vec<f64>>,
    samples: u64,
    tot_count: Vec<f64>,
    tot_sums: Vec<Vec<f64>>,
    tot_samples: u64,
}

#[derive(Clone, Copy)]
enum Origin {
    Lower,
    Center,
    Upper,
    At(f64),
}

/// Dispatches fix and unfix.
pub fn execute(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    if cmd.name() == "unfix" {
        cmd.expect_args(1, 1)?;
        let id = cmd.words[1].text.clone();
        let n = m.st.hfixes.len();
        m.st.hfixes.retain(|f| f.id != id);
        m.st.fix_values.borrow_mut().remove(&id);
        let removed_engine = m.sim.as_mut().is_some_and(|s| s.remove_fix(&id));
        if !removed_engine && n == m.st.hfixes.len() {
            return Err(cmd.error_at(0, format!("unfix: fix '{id}' does not exist")));
        }
        return Ok(());
    }
    cmd.expect_args(3, usize::MAX)?;
    let sim = need_sim(&mut m.sim, cmd)?;
    let id = cmd.words[1].text.clone();
    let gname = cmd.words[2].text.clone();
    let group = sim
        .groups
        .mask(&gname)
        .ok_or_else(|| cmd.error_at(1, format!("fix: group '{gname}' does not exist")))?;
    let style = cmd.words[3].text.clone();
    let st = &mut m.st;
    let fix = match style.as_str() {
        "meso" | "meso/stationary" | "enforce2d" => {
            cmd.expect_args(3, 3)?;
            match style.as_str() {
                "meso" => Fix::Meso,
                "meso/stationary" => Fix::MesoStationary,
                _ => Fix::Enforce2d,
            }
        }
        "setforce" | "addforce" => {
            let mut comps = [None, None, None];
            for (a, c) in comps.iter_mut().enumerate() {
                let w = &cmd.arg(3 + a, "force component")?.text;
                if w == "NULL" && style == "setforce" {
                    continue;
                }
                *c = Some(value(st, interp, cmd, 3 + a, "force component")?);
            }
            let region = keywords_region(st, cmd, 7, &["region"])?;
            if style == "setforce" {
                Fix::SetForce { f: comps, region }
            } else {
                Fix::AddForce {
                    f: comps.map(|c| c.unwrap_or(Value::Const(0.0))),
                    region,
                }
            }
        }
        "gravity" => {
            let magnitude = value(st, interp, cmd, 3, "magnitude")?;
            let kind = cmd.arg(4, "vector")?.text.clone();
            if kind != "vector" {
                return Err(cmd.error_at(
                    4,
                    format!("fix gravity: only the 'vector' style is supported, found '{kind}'"),
                ));
            }
            cmd.expect_args(8, 8)?;
            let direction = DVec3::new(
                cmd.f64_arg(5, "x")?,
                cmd.f64_arg(6, "y")?,
                cmd.f64_arg(7, "z")?,
            );
            if direction.length() == 0.0 {
                return Err(cmd.error_at(5, "fix gravity: the direction must not be zero"));
            }
            Fix::Gravity {
                magnitude,
                direction,
            }
        }
        "setmeso" => {
            let quantity = match cmd.arg(3, "meso_rho, meso_e or meso_t")?.text.as_str() {
                "meso_rho" => MesoQuantity::Rho,
                "meso_e" => MesoQuantity::E,
                "meso_t" => MesoQuantity::T,
                o => {
                    return Err(cmd.error_at(
                        3,
                        format!("fix setmeso: expected meso_rho, meso_e or meso_t, found '{o}'"),
                    ))
                }
            };
            let value = value(st, interp, cmd, 4, "value")?;
            let region = keywords_region(st, cmd, 6, &["region", "noregion"])?;
            Fix::SetMeso {
                quantity,
                value,
                region,
            }
        }
        "setmesode" => {
            let w = &cmd.arg(3, "value")?.text;
            let value = if w == "NULL" {
                None
            } else {
                Some(value(st, interp, cmd, 3, "value")?)
            };
            let region = keywords_region(st, cmd, 5, &["region"])?;
            Fix::SetMesoDe { value, region }
        }
        "dt/reset" => {
            let every = cmd.i64_arg(3, "N")?;
            if every < 1 {
                return Err(cmd.error_at(3, "fix dt/reset: N must be positive"));
            }
            let opt = |i: usize| -> Result<Option<f64>> {
                if cmd.arg(i, "bound")?.text == "NULL" {
                    Ok(None)
                } else {
                    cmd.f64_arg(i, "bound").map(Some)
                }
            };
            let dtmin = opt(4)?;
            let dtmax = opt(5)?;
            let mut xmax = cmd.f64_arg(6, "xmax")?;
            let mut k = 8;
            let mut lattice = true;
            while k < cmd.words.len() {
                match (
                    cmd.words[k].text.as_str(),
                    cmd.words.get(k + 1).map(|w| w.text.as_str()),
                ) {
                    ("units", Some("box")) => lattice = false,
                    ("units", Some("lattice")) => lattice = true,
                    ("emax", Some(_)) => {}
                    _ => {
                        return Err(cmd.error_at(
                            k - 1,
                            format!("fix dt/reset: unknown keyword '{}'", cmd.words[k].text),
                        ))
                    }
                }
                k += 2;
            }
            if lattice {
                xmax *= st.lattice_spacing()[0];
            }
            if !(xmax > 0.0) {
                return Err(cmd.error_at(6, "fix dt/reset: xmax must be positive"));
            }
            Fix::DtReset {
                every: every as u64,
                dtmin,
                dtmax,
                xmax,
                last_change: 0,
            }
        }
        "print" | "ave/time" | "ave/spatial" => {
            let kind = host_fix(st, cmd, &style)?;
            st.hfixes.retain(|f| f.id != id);
            sim.remove_fix(&id);
            st.hfixes.push(HostFix {
                id,
                group,
                kind,
                loc: cmd.loc().clone(),
            });
            return Ok(());
        }
        "phase_change" | "ave/chunk" | "nve" | "nvt" | "npt" | "langevin" | "wall/reflect"
        | "momentum" | "viscous" | "spring" | "recenter" | "deform" | "move" | "rigid" | "heat"
        | "temp/rescale" | "ave/atom" | "ave/correlate" | "ave/histo" | "store/state"
        | "wall/region" | "efield" | "indent" | "deposit" | "evaporate" | "nve/limit"
        | "meso/move" | "sph" | "sph/stationary" | "balance" | "external" | "lineforce"
        | "planeforce" | "shake" | "press/berendsen" | "temp/berendsen" => {
            return Err(cmd.error_at(
                2,
                format!(
                    "fix style '{style}' is a valid LAMMPS style that meniscus does not support"
                ),
            ))
        }
        o => return Err(cmd.error_at(2, format!("unknown fix style '{o}'"))),
    };
    st.hfixes.retain(|f| f.id != id);
    sim.add_fix(NamedFix { id, group, fix });
    Ok(())
}

/// A number, or `v_name` (registered as an engine field, evaluated by the host each time).
fn value(
    st: &mut State,
    interp: &Interpreter,
    cmd: &Command,
    i: usize,
    what: &str,
) -> Result<Value> {
    Ok(match num_or_var(cmd, i, what)? {
        NumOrVar::Num(x) => Value::Const(x),
        NumOrVar::Var(v) => {
            if interp.variable_style(&v).is_none() {
                return Err(cmd.error_at(
                    i,
                    format!("fix {}: variable '{v}' does not exist", cmd.words[3].text),
                ));
            }
            Value::Field(st.field(&v))
        }
    })
}

/// Optional `region R` / `noregion R` from word `k` on (1-based word index).
fn keywords_region(
    st: &State,
    cmd: &Command,
    k: usize,
    allowed: &[&str],
) -> Result<Option<RegionSel>> {
    let mut out = None;
    let mut k = k;
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.as_str();
        if !allowed.contains(&kw) {
            return Err(cmd.error_at(
                k - 1,
                format!("fix {}: unknown keyword '{kw}'", cmd.words[3].text),
            ));
        }
        let rid = cmd.arg(k, "region")?.text.clone();
        let shape = st.region(cmd, k, &rid)?;
        out = Some(RegionSel {
            shape,
            inside: kw == "region",
        });
        k += 2;
    }
    Ok(out)
}

fn open(cmd: &Command, i: usize, path: &str, append: bool) -> Result<BufWriter<File>> {
    let f = std::fs::OpenOptions::new()
        .create(true)
        .write(true)
        .append(append)
        .truncate(!append)
        .open(path)
        .map_err(|e| {
            cmd.error_at(
                i,
                format!("fix {}: cannot open '{path}': {e}", cmd.words[3].text),
            )
        })?;
    Ok(BufWriter::new(f))
}

fn host_fix(st: &State, cmd: &Command, style: &str) -> Result<HostKind> {
    let id = &cmd.words[1].text;
    let every = cmd.i64_arg(3, "N")?;
    if every < 1 {
        return Err(cmd.error_at(3, format!("fix {style}: N must be positive")));
    }
    let every = every as u64;
    if style == "print" {
        let text = cmd.arg(4, "text")?.text.clone();
        let mut file = None;
        let mut screen = true;
        let mut title = format!("# Fix print output for fix {id}");
        let mut k = 6;
        while k < cmd.words.len() {
            let kw = cmd.words[k].text.as_str();
            let v = cmd.arg(k, "value")?.text.clone();
            match kw {
                "file" | "append" => file = Some(open(cmd, k, &v, kw == "append")?),
                "screen" => screen = super::util::yes_no(cmd, k)?,
                "title" => title = v,
                _ => return Err(cmd.error_at(k - 1, format!("fix print: unknown keyword '{kw}'"))),
            }
            k += 2;
        }
        if let Some(f) = file.as_mut() {
            let _ = writeln!(f, "{title}");
        }
        return Ok(HostKind::Print {
            every,
            text,
            file,
            screen,
        });
    }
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
            "file" => file = Some(open(cmd, k, &v, false)?),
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
                        delta *= st.lattice_spacing()[axis];
                        if let Origin::At(x) = origin {
                            origin = Origin::At(x * st.lattice_spacing()[axis]);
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
            "region" if style == "ave/spatial" => region = Some(st.region(cmd, k, &v)?),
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
            delta *= st.lattice_spacing()[axis];
            if let Origin::At(x) = origin {
                origin = Origin::At(x * st.lattice_spacing()[axis]);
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
        HostKind::AveTime {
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
        }
    } else {
        HostKind::AveSpatial(Box::new(Spatial {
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
fn sample_step(s: u64, every: u64, repeat: u64, freq: u64) -> bool {
    if !s.is_multiple_of(every) {
        return false;
    }
    let next = s.div_ceil(freq) * freq;
    next - s < repeat * every
}

/// Runs the output fixes for the end of step `step` (called with the fixes taken out of
/// the state, so formulas can still read the state).
pub fn end_of_step(
    fixes: &mut [HostFix],
    st: &State,
    data: Data,
    interp: &mut Interpreter,
) -> Result<()> {
    let step = data.step;
    for f in fixes.iter_mut() {
        let loc = f.loc.clone();
        let at = |e: ScriptError| e.or_at(&loc);
        let mut ctx = Ctx {
            data: Some(data),
            st,
        };
        match &mut f.kind {
            HostKind::Print {
                every,
                text,
                file,
                screen,
            } => {
                if !step.is_multiple_of(*every) {
                    continue;
                }
                let line = interp.substitute(text, &mut ctx).map_err(at)?;
                if let Some(w) = file {
                    let _ = writeln!(w, "{line}");
                    let _ = w.flush();
                }
                if *screen {
                    interp.output().message(&line);
                }
            }
            HostKind::AveTime {
                every,
                repeat,
                freq,
                values,
                sum,
                n,
                running,
                total,
                windows,
                file,
            } => {
                if !sample_step(step, *every, *repeat, *freq) {
                    continue;
                }
                for (k, v) in values.iter().enumerate() {
                    sum[k] += ctx.thermo_value(interp, v).map_err(at)?;
                }
                *n += 1;
                if step.is_multiple_of(*freq) {
                    let avg: Vec<f64> = sum.iter().map(|s| s / *n as f64).collect();
                    *windows += 1;
                    for (t, a) in total.iter_mut().zip(&avg) {
                        *t += a;
                    }
                    let out: Vec<f64> = if *running {
                        total.iter().map(|t| t / *windows as f64).collect()
                    } else {
                        avg
                    };
                    if let Some(w) = file {
                        let s: Vec<String> = out.iter().map(|x| meniscus_io::fmt_g(*x)).collect();
                        let _ = writeln!(w, "{step} {}", s.join(" "));
                        let _ = w.flush();
                    }
                    st.fix_values.borrow_mut().insert(f.id.clone(), out);
                    sum.iter_mut().for_each(|s| *s = 0.0);
                    *n = 0;
                }
            }
            HostKind::AveSpatial(sp) => {
                if !sample_step(step, sp.every, sp.repeat, sp.freq) {
                    continue;
                }
                spatial_sample(sp, f.group, &mut ctx, interp).map_err(at)?;
                if step.is_multiple_of(sp.freq) {
                    spatial_output(sp, step, &data);
                }
            }
        }
    }
    Ok(())
}

/// Bin edges (lo, number of bins) along the axis, in the units of the coordinates binned.
fn bins(sp: &Spatial, data: &Data) -> (f64, usize) {
    let a = sp.axis;
    let (blo, bhi) = if sp.reduced {
        (0.0, 1.0)
    } else {
        (data.domain.lo[a], data.domain.hi[a])
    };
    let o = match sp.origin {
        Origin::Lower => blo,
        Origin::Upper => bhi,
        Origin::Center => 0.5 * (blo + bhi),
        Origin::At(x) => x,
    };
    let d = sp.delta;
    let lo = if o < blo {
        o + ((blo - o) / d).floor() * d
    } else {
        let mut lo = o - ((o - blo) / d).floor() * d;
        if lo > blo + 1e-10 {
            lo -= d;
        }
        lo
    };
    let hi = if o > bhi {
        o - ((o - bhi) / d).floor() * d
    } else {
        let mut hi = o + ((bhi - o) / d).floor() * d;
        if hi < bhi - 1e-10 {
            hi += d;
        }
        hi
    };
    (lo, (((hi - lo) / d) + 0.5) as usize)
}

fn spatial_sample(
    sp: &mut Spatial,
    group: u32,
    ctx: &mut Ctx,
    interp: &mut Interpreter,
) -> Result<()> {
    let data = ctx.d()?;
    let (lo, nb) = bins(sp, &data);
    if sp.count.len() != nb {
        sp.count = vec![0.0; nb];
        sp.sums = vec![vec![0.0; nb]; sp.values.len()];
        sp.tot_count = vec![0.0; nb];
        sp.tot_sums = vec![vec![0.0; nb]; sp.values.len()];
    }
    let n = data.n();
    let a = sp.axis;
    let mut cols = Vec::new();
    for v in &sp.values {
        let col = if let Some(name) = v.strip_prefix("v_") {
            interp.atom_variable(name, ctx)?
        } else if let Some(c) = v.strip_prefix("c_") {
            let st = ctx.st;
            let c = st.compute(c).ok_or_else(|| {
                ScriptError::new(format!("fix ave/spatial: compute '{c}' does not exist"))
            })?;
            ctx.peratom(interp, c)?
        } else if v == "density/number" || v == "density/mass" {
            if v == "density/number" {
                vec![1.0; n]
            } else {
                (0..n).map(|i| data.mass(i)).collect()
            }
        } else {
            data.field(v)
                .ok_or_else(|| ScriptError::new(format!("fix ave/spatial: unknown value '{v}'")))?
        };
        cols.push(col);
    }
    let len = data.domain.length()[a];
    for i in 0..n {
        if data.p.mask[i] & group == 0 {
            continue;
        }
        if let Some(r) = &sp.region {
            if !r.contains(data.p.x[i]) {
                continue;
            }
        }
        let mut x = data.p.x[i][a];
        if sp.reduced {
            x = (x - data.domain.lo[a]) / len;
        }
        let b = (((x - lo) / sp.delta).floor().max(0.0) as usize).min(nb - 1);
        sp.count[b] += 1.0;
        for (k, c) in cols.iter().enumerate() {
            sp.sums[k][b] += c[i];
        }
    }
    sp.samples += 1;
    Ok(())
}

fn spatial_output(sp: &mut Spatial, step: u64, data: &Data) {
    let (lo, nb) = bins(sp, data);
    let nv = sp.values.len();
    let (count, sums, samples) = if sp.running {
        for b in 0..nb {
            sp.tot_count[b] += sp.count[b];
            for k in 0..nv {
                sp.tot_sums[k][b] += sp.sums[k][b];
            }
        }
        sp.tot_samples += sp.samples;
        (sp.tot_count.clone(), sp.tot_sums.clone(), sp.tot_samples)
    } else {
        (sp.count.clone(), sp.sums.clone(), sp.samples)
    };
    let a = sp.axis;
    let binvol = if sp.reduced {
        sp.delta * data.domain.length()[a]
    } else {
        sp.delta
    } * data.domain.volume()
        / data.domain.length()[a];
    if let Some(w) = sp.file.as_mut() {
        let _ = writeln!(w, "{step} {nb}");
        for b in 0..nb {
            let coord = lo + (b as f64 + 0.5) * sp.delta;
            let c = count[b];
            let mut line = format!(
                "  {} {} {}",
                b + 1,
                meniscus_io::fmt_g(coord),
                meniscus_io::fmt_g(c / samples.max(1) as f64)
            );
            for (k, v) in sp.values.iter().enumerate() {
                let x = if v == "density/number" || v == "density/mass" {
                    sums[k][b] / samples.max(1) as f64 / binvol
                } else if c > 0.0 {
                    sums[k][b] / c
                } else {
                    0.0
                };
                line.push(' ');
                line.push_str(&meniscus_io::fmt_g(x));
            }
            let _ = writeln!(w, "{line}");
        }
        let _ = w.flush();
    }
    sp.count.iter_mut().for_each(|c| *c = 0.0);
    sp.sums
        .iter_mut()
        .for_each(|s| s.iter_mut().for_each(|x| *x = 0.0));
    sp.samples = 0;
}
