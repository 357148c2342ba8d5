//! `dump ID group style N file columns...`: checks the columns and opens the writers.

use super::{Dump, Image, Kind};
use crate::host::ctx::split_index;
use crate::host::Meniscus;
use lmp_script::{parse_number, Command, Result};
use meniscus_io::{
    DumpCustomOptions, DumpCustomWriter, ImageOptions, PvdSeries, Renderer, View, XyzOptions,
    XyzWriter,
};

const BASIC: &[&str] = &[
    "id", "type", "mass", "x", "y", "z", "xs", "ys", "zs", "xu", "yu", "zu", "ix", "iy", "iz",
    "vx", "vy", "vz", "fx", "fy", "fz", "rho", "e", "cv", "de", "drho", "q", "mol", "radius",
];

pub(super) fn dump(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(5, usize::MAX)?;
    let sim = crate::host::need_sim(&mut m.sim, cmd)?;
    let id = cmd.words[1].text.clone();
    if m.st.dumps.iter().any(|d| d.id == id) {
        return Err(cmd.error_at(
            0,
            format!("dump: ID '{id}' is already in use (undump it first)"),
        ));
    }
    let gname = &cmd.words[2].text;
    let group = sim
        .groups
        .mask(gname)
        .ok_or_else(|| cmd.error_at(1, format!("dump: group '{gname}' does not exist")))?;
    let style = cmd.words[3].text.clone();
    let every = cmd.i64_arg(3, "N")?;
    if every < 1 {
        return Err(cmd.error_at(3, "dump: N must be positive"));
    }
    let file = cmd.words[5].text.clone();
    crate::host::util::check_write(m.st.safe, cmd, 4, &file)?;
    let rest = &cmd.words[6..];
    let kind = match style.as_str() {
        "custom" | "vtu" => {
            let mut cols = Vec::new();
            for (k, w) in rest.iter().enumerate() {
                let t = w.text.as_str();
                let ok = BASIC.contains(&crate::host::names::field(t))
                    || t.starts_with("v_")
                    || t.starts_with("c_");
                if !ok {
                    return Err(cmd.error_at(5 + k, format!("dump {style}: unknown column '{t}'")));
                }
                if let Some(c) = t.strip_prefix("c_") {
                    let (cid, _) = split_index(c)?;
                    match m.st.compute(cid) {
                        Some(c) if c.is_peratom() => {}
                        Some(_) => {
                            return Err(cmd.error_at(
                                5 + k,
                                format!("dump {style}: compute '{cid}' is not per-atom"),
                            ))
                        }
                        None => {
                            return Err(cmd.error_at(
                                5 + k,
                                format!("dump {style}: compute '{cid}' does not exist"),
                            ))
                        }
                    }
                }
                cols.push(t.to_string());
            }
            if style == "vtu" {
                if cols.is_empty() {
                    cols = ["id", "type", "x", "y", "z", "vx", "vy", "vz"]
                        .map(String::from)
                        .to_vec();
                }
                for need in ["x", "y"] {
                    if !cols.iter().any(|c| c == need) {
                        cols.push(need.to_string());
                    }
                }
                // flow.*.vtu → flow.pvd, flow*.vtu → flow.pvd, run.vtu → run.pvd
                let stem = file.trim_end_matches(".vtu").replace('*', "");
                let pvd = stem.trim_end_matches(['.', '_', '-']).to_string() + ".pvd";
                Kind::Vtu {
                    cols,
                    pvd: PvdSeries::new(pvd),
                    pad: 0,
                }
            } else {
                if cols.is_empty() {
                    return Err(cmd.error_at(4, "dump custom: needs at least one column"));
                }
                let opts = DumpCustomOptions::default();
                Kind::Custom {
                    cols,
                    writer: DumpCustomWriter::new(file.clone(), opts.clone()),
                    opts,
                }
            }
        }
        "xyz" => {
            if let Some(w) = rest.first() {
                return Err(cmd.error_at(6, format!("dump xyz: unexpected argument '{}'", w.text)));
            }
            let opts = XyzOptions::default();
            Kind::Xyz {
                writer: XyzWriter::new(file.clone(), opts.clone()),
                opts,
            }
        }
        "dcd" => {
            if let Some(w) = rest.first() {
                return Err(cmd.error_at(6, format!("dump dcd: unexpected argument '{}'", w.text)));
            }
            Kind::Dcd(None)
        }
        "image" => image(m, cmd, rest)?,
        "atom" | "cfg" | "local" | "movie" | "xtc" | "h5md" | "netcdf" | "vtk" | "molfile"
        | "atom/gz" | "custom/gz" | "yaml" => {
            return Err(cmd.error_at(
                2,
                format!(
                    "dump style '{style}' is a valid LAMMPS style that meniscus does not support"
                ),
            ))
        }
        o => return Err(cmd.error_at(2, format!("unknown dump style '{o}'"))),
    };
    m.st.dumps.push(Dump {
        id,
        group,
        every: every as u64,
        file,
        first: false,
        last: None,
        sort: style == "dcd",
        kind,
        loc: cmd.loc().clone(),
    });
    Ok(())
}

fn image(m: &Meniscus, cmd: &Command, rest: &[lmp_script::Word]) -> Result<Kind> {
    let dim = m.st.dim as u8;
    let color = rest
        .first()
        .map(|w| w.text.clone())
        .ok_or_else(|| cmd.error_at(5, "dump image: needs a color and a diameter"))?;
    let diam = rest
        .get(1)
        .map(|w| w.text.clone())
        .ok_or_else(|| cmd.error_at(6, "dump image: needs a diameter"))?;
    let mut opts = ImageOptions {
        view: View::lammps_default(dim),
        ..Default::default()
    };
    if diam != "type" {
        opts.diameter = parse_number(&diam).ok_or_else(|| {
            cmd.error_at(
                7,
                format!("dump image: diameter must be 'type' or a number, found '{diam}'"),
            )
        })?;
    }
    let (mut theta, mut phi, mut zoom) = (opts.view.theta, opts.view.phi, 1.0);
    let mut k = 8; // word index of the first keyword
    let num = |k: usize| cmd.f64_arg(k - 1, "value");
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.as_str();
        let n = match kw {
            "atom" | "persp" | "shiny" => 1,
            "adiam" => {
                opts.diameter = num(k + 1)?;
                1
            }
            "zoom" => {
                zoom = num(k + 1)?;
                1
            }
            "view" => {
                theta = num(k + 1)?;
                phi = num(k + 2)?;
                2
            }
            "size" => {
                let (w, h) = (num(k + 1)?, num(k + 2)?);
                if !(w >= 1.0 && h >= 1.0) {
                    return Err(cmd.error_at(k, "dump image size: must be at least 1x1"));
                }
                // the renderer keeps about 8 bytes a pixel (colour and depth)
                crate::host::guard::check_bytes(
                    cmd,
                    &format!("the buffers of a {w}x{h} image"),
                    w * h * 8.0,
                )?;
                opts.width = w as usize;
                opts.height = h as usize;
                2
            }
            "box" | "bond" | "subbox" => 2,
            "up" | "axes" | "ssao" => 3,
            "center" => 4,
            "body" | "fix" | "line" | "tri" | "grid" | "region" => {
                return Err(
                    cmd.error_at(k - 1, format!("dump image keyword '{kw}' is not supported"))
                )
            }
            o => return Err(cmd.error_at(k - 1, format!("dump image: unknown keyword '{o}'"))),
        };
        for q in 1..=n {
            cmd.arg(k - 1 + q, "value")?;
        }
        k += n + 1;
    }
    opts.view = View::lammps(dim, theta, phi, zoom);
    if dim == 2 {
        opts.view.zoom = zoom;
    }
    Ok(Kind::Image(Box::new(Image {
        color,
        opts,
        pad: 0,
        renderer: Renderer::new(),
    })))
}
