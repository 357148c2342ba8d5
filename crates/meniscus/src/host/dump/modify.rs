//! `dump_modify ID keyword value ...`.

use super::Kind;
use crate::host::Meniscus;
use lmp_script::{Command, Result};
use meniscus_io::named_color;

pub(super) fn modify(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    let id = cmd.words[1].text.clone();
    let d =
        m.st.dumps
            .iter_mut()
            .find(|d| d.id == id)
            .ok_or_else(|| cmd.error_at(0, format!("dump_modify: dump '{id}' does not exist")))?;
    let mut k = 2;
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.clone();
        let v = cmd.arg(k, "value")?.text.clone();
        let mut used = 2;
        match kw.as_str() {
            "first" => d.first = crate::host::util::yes_no(cmd, k)?,
            "sort" => {
                d.sort = match v.as_str() {
                    "id" => true,
                    "off" => false,
                    _ => {
                        return Err(
                            cmd.error_at(k, "dump_modify sort: only 'id' and 'off' are supported")
                        )
                    }
                }
            }
            "pad" => {
                let p = cmd.i64_arg(k, "pad")?.max(0) as usize;
                // a step (u64) has at most 20 digits; more is only a huge file name
                if p > 20 {
                    return Err(
                        cmd.error_at(k, format!("dump_modify pad: must be at most 20, found {p}"))
                    );
                }
                match &mut d.kind {
                    Kind::Custom { opts, .. } => opts.pad = p,
                    Kind::Xyz { opts, .. } => opts.pad = p,
                    Kind::Image(i) => i.pad = p,
                    Kind::Vtu { pad, .. } => *pad = p,
                    Kind::Dcd(_) => {}
                }
            }
            "every" => {
                let n = cmd.i64_arg(k, "N")?;
                if n < 1 {
                    return Err(cmd.error_at(k, "dump_modify every: must be positive"));
                }
                d.every = n as u64;
            }
            "element" => {
                let names: Vec<String> =
                    cmd.words[k + 1..].iter().map(|w| w.text.clone()).collect();
                used = names.len() + 1;
                if let Kind::Xyz { opts, .. } = &mut d.kind {
                    opts.elements = names;
                }
            }
            "backcolor" => {
                let c = named_color(&v).ok_or_else(|| {
                    cmd.error_at(k, format!("dump_modify backcolor: unknown colour '{v}'"))
                })?;
                if let Kind::Image(i) = &mut d.kind {
                    i.opts.background = c;
                }
            }
            "acolor" => {
                let c = cmd.arg(k + 1, "colour")?.text.clone();
                let col = named_color(&c).ok_or_else(|| {
                    cmd.error_at(k + 1, format!("dump_modify acolor: unknown colour '{c}'"))
                })?;
                if let Kind::Image(i) = &mut d.kind {
                    if let Ok(t) = v.parse::<usize>() {
                        if t == 0 {
                            return Err(cmd.error_at(k, "dump_modify acolor: types start at 1"));
                        }
                        while i.opts.type_colors.len() < t {
                            let n = i.opts.type_colors.len() as i64 + 1;
                            i.opts.type_colors.push(meniscus_io::lammps_type_color(n));
                        }
                        i.opts.type_colors[t - 1] = col;
                    }
                }
                used = 3;
            }
            "adiam" => {
                let dd = cmd.f64_arg(k + 1, "diameter")?;
                if let Kind::Image(i) = &mut d.kind {
                    i.opts.diameter = dd;
                }
                used = 3;
            }
            "format" => used = format(cmd, k, &mut d.kind)?,
            "time" => {
                let y = crate::host::util::yes_no(cmd, k)?;
                if let Kind::Custom { opts, .. } = &mut d.kind {
                    opts.write_time = y;
                }
            }
            "unwrap" | "flush" | "scale" | "image" | "boxcolor" | "boxdiam" | "amap"
            | "precision" => {
                if kw == "amap" {
                    used = cmd.words.len() - k;
                }
            }
            o => {
                return Err(cmd.error_at(
                    k - 1,
                    format!("dump_modify: keyword '{o}' is not supported"),
                ))
            }
        }
        k += used;
    }
    let sort = d.sort;
    match &mut d.kind {
        Kind::Custom { opts, writer, .. } => {
            opts.sort_by_id = sort;
            writer.set_options(opts.clone());
        }
        Kind::Xyz { opts, writer } => {
            opts.sort_by_id = sort;
            writer.set_options(opts.clone());
        }
        _ => {}
    }
    Ok(())
}

/// `format line "F1 F2 ..."`, `format int F`, `format float F`, `format N F`, `format none`
/// and the 2014 form `format "F1 F2 ..."` at word `k`; the number of words used.
fn format(cmd: &Command, k: usize, kind: &mut Kind) -> Result<usize> {
    let Kind::Custom { cols, opts, .. } = kind else {
        return Err(cmd.error_at(k - 1, "dump_modify format: only custom dumps take formats"));
    };
    let what = cmd.words[k + 1].text.clone();
    let check = |i: usize, f: &str| -> Result<String> {
        lmp_script::format_f64(f, 1.0)
            .map(|_| f.to_string())
            .map_err(|e| cmd.error_at(i, format!("dump_modify format: '{f}': {e}")))
    };
    let fm = &mut opts.formats;
    fm.apply = Some(apply);
    let mut line = |i: usize, text: &str| -> Result<()> {
        let words: Vec<&str> = text.split_whitespace().collect();
        if words.len() != cols.len() {
            return Err(cmd.error_at(
                i,
                format!(
                    "dump_modify format line: {} formats for {} columns",
                    words.len(),
                    cols.len()
                ),
            ));
        }
        fm.line = words.iter().map(|w| check(i, w)).collect::<Result<_>>()?;
        Ok(())
    };
    match what.as_str() {
        "none" => {
            *fm = Default::default();
            Ok(2)
        }
        "line" => {
            let v = cmd.arg(k + 1, "format string")?.text.clone();
            line(k + 1, &v)?;
            Ok(3)
        }
        "int" | "float" => {
            let v = check(k + 1, &cmd.arg(k + 1, "format string")?.text)?;
            if what == "int" {
                fm.int = Some(v);
            } else {
                fm.float = Some(v);
            }
            Ok(3)
        }
        w if w.chars().all(|c| c.is_ascii_digit()) => {
            let n: usize = w.parse().unwrap_or(0);
            if n < 1 || n > cols.len() {
                return Err(cmd.error_at(
                    k,
                    format!("dump_modify format: column {w} is not in 1..{}", cols.len()),
                ));
            }
            let v = check(k + 1, &cmd.arg(k + 1, "format string")?.text)?;
            fm.column.push((n - 1, v));
            Ok(3)
        }
        _ => {
            line(k, &what)?;
            Ok(2)
        }
    }
}

/// The formatter the dump writer applies (the formats were checked when given).
fn apply(f: &str, x: f64) -> String {
    lmp_script::format_f64(f, x).unwrap_or_else(|_| lmp_script::g15(x))
}
