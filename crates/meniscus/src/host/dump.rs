//! `dump`, `dump_modify`, `undump`: custom, xyz, image, dcd and vtu (meniscus extension)
//! through meniscus-io (dcd through [`super::dcd`]).

use super::ctx::{split_index, Ctx};
use super::dcd::DcdWriter;
use super::Meniscus;
use lmp_script::{parse_number, Command, Interpreter, Location, Result, ScriptError};
use meniscus_io::{
    named_color, step_file_name, ColorBy, ColorMap, Column, DumpCustomOptions, DumpCustomWriter,
    Frame, FrameMeta, ImageOptions, PvdSeries, Renderer, View, XyzFrame, XyzOptions, XyzWriter,
};

/// One dump.
pub struct Dump {
    /// ID.
    pub id: String,
    /// Group mask.
    pub group: u32,
    /// Every N steps.
    pub every: u64,
    /// File name pattern.
    pub file: String,
    /// `dump_modify first yes`.
    pub first: bool,
    /// Step of the last frame written.
    pub last: Option<u64>,
    /// Sort by id.
    pub sort: bool,
    /// What and how.
    pub kind: Kind,
    /// Where it was defined.
    pub loc: Location,
}

/// Dump styles.
pub enum Kind {
    /// `custom`.
    Custom {
        /// Column names.
        cols: Vec<String>,
        /// Writer.
        writer: DumpCustomWriter,
        /// Options.
        opts: DumpCustomOptions,
    },
    /// `xyz`.
    Xyz {
        /// Writer.
        writer: XyzWriter,
        /// Options.
        opts: XyzOptions,
    },
    /// `image`.
    Image(Box<Image>),
    /// `dcd` (opened at the first frame).
    Dcd(Option<DcdWriter>),
    /// `vtu`: one .vtu per frame and a .pvd series.
    Vtu {
        /// Column names.
        cols: Vec<String>,
        /// Series file.
        pvd: PvdSeries,
        /// Zero padding of the step.
        pad: usize,
    },
}

/// Settings of `dump image`.
pub struct Image {
    /// Colour by `type` or a per-atom attribute.
    pub color: String,
    /// Options passed to the renderer.
    pub opts: ImageOptions,
    /// File name padding.
    pub pad: usize,
    /// Renderer buffers.
    pub renderer: Renderer,
}

const BASIC: &[&str] = &[
    "id", "type", "mass", "x", "y", "z", "xs", "ys", "zs", "xu", "yu", "zu", "ix", "iy", "iz",
    "vx", "vy", "vz", "fx", "fy", "fz", "rho", "e", "cv", "de", "drho", "q", "mol", "radius",
];

/// Dispatches dump, dump_modify, undump.
pub fn execute(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    match cmd.name() {
        "undump" => {
            cmd.expect_args(1, 1)?;
            let id = &cmd.words[1].text;
            let n = m.st.dumps.len();
            m.st.dumps.retain(|d| &d.id != id);
            if n == m.st.dumps.len() {
                return Err(cmd.error_at(0, format!("undump: dump '{id}' does not exist")));
            }
            Ok(())
        }
        "dump_modify" => modify(m, cmd),
        _ => dump(m, cmd),
    }
}

fn dump(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    cmd.expect_args(5, usize::MAX)?;
    let sim = super::need_sim(&mut m.sim, cmd)?;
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
    let rest = &cmd.words[6..];
    let kind = match style.as_str() {
        "custom" | "vtu" => {
            let mut cols = Vec::new();
            for (k, w) in rest.iter().enumerate() {
                let t = w.text.as_str();
                let ok = BASIC.contains(&t) || t.starts_with("v_") || t.starts_with("c_");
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

fn modify(m: &mut Meniscus, cmd: &Command) -> Result<()> {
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
            "first" => d.first = super::util::yes_no(cmd, k)?,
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
            "time" => {
                let y = super::util::yes_no(cmd, k)?;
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

/// Values of one dump column for every owned particle.
pub enum Col {
    /// Integers.
    I(Vec<i64>),
    /// Floats.
    F(Vec<f64>),
}

fn column(ctx: &mut Ctx, interp: &mut Interpreter, name: &str) -> Result<Col> {
    let d = ctx.d()?;
    if matches!(name, "id" | "type" | "ix" | "iy" | "iz") {
        let v = d.field(name).expect("basic field");
        return Ok(Col::I(v.into_iter().map(|x| x as i64).collect()));
    }
    if let Some(v) = name.strip_prefix("v_") {
        return interp.atom_variable(v, ctx).map(Col::F);
    }
    if let Some(c) = name.strip_prefix("c_") {
        let (cid, _) = split_index(c)?;
        let st = ctx.st;
        let c = st
            .compute(cid)
            .ok_or_else(|| ScriptError::new(format!("compute '{cid}' does not exist")))?;
        return ctx.peratom(interp, c).map(Col::F);
    }
    d.field(name)
        .map(Col::F)
        .ok_or_else(|| ScriptError::new(format!("unknown dump column '{name}'")))
}

fn meta(ctx: &Ctx) -> Result<FrameMeta> {
    let d = ctx.d()?;
    let b = d.domain.boundary.map(|b| {
        let c = b.letter();
        [c, c]
    });
    Ok(FrameMeta {
        step: d.step,
        time: d.time,
        dimension: d.domain.dim as u8,
        lo: d.domain.lo.to_array(),
        hi: d.domain.hi.to_array(),
        boundary: b,
    })
}

/// Whether dump `d` writes at `step` (`setup`: the first output of a run).
pub fn due(d: &Dump, step: u64, setup: bool) -> bool {
    if d.last == Some(step) {
        return false;
    }
    step.is_multiple_of(d.every) || (setup && d.first)
}

/// Writes one frame of dump `d`.
pub fn write(d: &mut Dump, ctx: &mut Ctx, interp: &mut Interpreter) -> Result<()> {
    let loc = d.loc.clone();
    write_inner(d, ctx, interp).map_err(|e| {
        let msg = format!("dump {}: {}", d.id, e.message);
        ScriptError {
            message: msg,
            loc: e.loc.or(Some(loc)),
        }
    })?;
    d.last = Some(ctx.d()?.step);
    Ok(())
}

fn write_inner(d: &mut Dump, ctx: &mut Ctx, interp: &mut Interpreter) -> Result<()> {
    let data = ctx.d()?;
    let n = data.n();
    let rows: Vec<usize> = (0..n).filter(|&i| data.p.mask[i] & d.group != 0).collect();
    let fmeta = meta(ctx)?;
    let io = |e: meniscus_io::IoError| ScriptError::new(e.to_string());
    let pick_f = |v: &[f64]| -> Vec<f64> { rows.iter().map(|&i| v[i]).collect() };
    match &mut d.kind {
        Kind::Custom { cols, writer, .. } => {
            let vals = collect(cols, ctx, interp, &rows)?;
            let mut frame = Frame::new(fmeta);
            for (name, c) in cols.iter().zip(&vals) {
                frame.push(
                    name,
                    match c {
                        Col::I(v) => Column::Int(v),
                        Col::F(v) => Column::Float(v),
                    },
                );
            }
            writer.write_frame(&frame).map_err(io)?;
        }
        Kind::Vtu { cols, pvd, pad } => {
            let vals = collect(cols, ctx, interp, &rows)?;
            let fl: Vec<Vec<f64>> = vals
                .iter()
                .map(|c| match c {
                    Col::I(v) => v.iter().map(|&x| x as f64).collect(),
                    Col::F(v) => v.clone(),
                })
                .collect();
            let mut frame = Frame::new(fmeta);
            for (name, c) in cols.iter().zip(&fl) {
                frame.push(name, Column::Float(c));
            }
            let pattern = if d.file.contains('*') {
                d.file.clone()
            } else {
                d.file.trim_end_matches(".vtu").to_string() + ".*.vtu"
            };
            let path = step_file_name(&pattern, fmeta.step, *pad);
            meniscus_io::write_vtu_frame(&path, &frame).map_err(io)?;
            pvd.add(fmeta.time, &path).map_err(io)?;
        }
        Kind::Xyz { writer, .. } => {
            let ids: Vec<i64> = rows.iter().map(|&i| data.p.id[i] as i64).collect();
            let types: Vec<i64> = rows.iter().map(|&i| data.p.kind[i] as i64).collect();
            let x: Vec<f64> = rows.iter().map(|&i| data.p.x[i].x).collect();
            let y: Vec<f64> = rows.iter().map(|&i| data.p.x[i].y).collect();
            let z: Vec<f64> = rows.iter().map(|&i| data.p.x[i].z).collect();
            writer
                .write_frame(&XyzFrame {
                    step: fmeta.step,
                    ids: Some(&ids),
                    types: &types,
                    x: &x,
                    y: &y,
                    z: &z,
                })
                .map_err(io)?;
        }
        Kind::Dcd(w) => {
            let mut r = rows.clone();
            r.sort_by_key(|&i| data.p.id[i]);
            let x: Vec<f64> = r.iter().map(|&i| data.p.x[i].x).collect();
            let y: Vec<f64> = r.iter().map(|&i| data.p.x[i].y).collect();
            let z: Vec<f64> = r.iter().map(|&i| data.p.x[i].z).collect();
            if w.is_none() {
                *w =
                    Some(DcdWriter::create(&d.file, d.every).map_err(|e| {
                        ScriptError::new(format!("cannot create '{}': {e}", d.file))
                    })?);
            }
            let len = data.domain.length().to_array();
            w.as_mut()
                .expect("just made")
                .write_frame(fmeta.step, data.dt, len, &x, &y, &z)
                .map_err(|e| ScriptError::new(format!("cannot write '{}': {e}", d.file)))?;
        }
        Kind::Image(img) => {
            let x = pick_f(&data.p.x.iter().map(|v| v.x).collect::<Vec<_>>());
            let y = pick_f(&data.p.x.iter().map(|v| v.y).collect::<Vec<_>>());
            let z = pick_f(&data.p.x.iter().map(|v| v.z).collect::<Vec<_>>());
            let types: Vec<i64> = rows.iter().map(|&i| data.p.kind[i] as i64).collect();
            let field;
            let color = if img.color == "type" {
                ColorBy::Type(&types)
            } else {
                field = match column(ctx, interp, &img.color)? {
                    Col::F(v) => pick_f(&v),
                    Col::I(v) => rows.iter().map(|&i| v[i] as f64).collect(),
                };
                ColorBy::Field {
                    values: &field,
                    label: &img.color,
                    range: None,
                    map: ColorMap::BlueRed,
                }
            };
            let im = img
                .renderer
                .render(&fmeta, &x, &y, &z, &color, &img.opts)
                .map_err(io)?;
            let path = step_file_name(&d.file, fmeta.step, img.pad);
            meniscus_io::write_image(&path, im).map_err(io)?;
        }
    }
    Ok(())
}

fn collect(
    cols: &[String],
    ctx: &mut Ctx,
    interp: &mut Interpreter,
    rows: &[usize],
) -> Result<Vec<Col>> {
    let mut out = Vec::with_capacity(cols.len());
    for c in cols {
        out.push(match column(ctx, interp, c)? {
            Col::I(v) => Col::I(rows.iter().map(|&i| v[i]).collect()),
            Col::F(v) => Col::F(rows.iter().map(|&i| v[i]).collect()),
        });
    }
    Ok(out)
}
