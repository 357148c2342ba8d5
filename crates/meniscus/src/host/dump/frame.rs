//! One frame of a dump: the columns of the selected particles, handed to the writer.

use super::{Dump, Kind};
use crate::host::ctx::{split_index, Ctx};
use crate::host::dcd::DcdWriter;
use lmp_script::{Interpreter, Result, ScriptError};
use meniscus_io::{step_file_name, ColorBy, ColorMap, Column, Frame, FrameMeta, XyzFrame};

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

pub(super) fn write_inner(d: &mut Dump, ctx: &mut Ctx, interp: &mut Interpreter) -> Result<()> {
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
