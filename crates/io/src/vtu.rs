//! ParaView output: `.vtu` unstructured grids of `VTK_VERTEX` cells with all columns as
//! point data, in raw appended binary (`<AppendedData encoding="raw">`,
//! `header_type="UInt64"`, little-endian), and `.pvd` collections that list the frames
//! with their times.
//!
//! Appended block layout: for each array in document order, a UInt64 byte count followed
//! by the bytes; each `offset` attribute counts from the byte after the `_` marker.

use crate::error::{IoError, Result};
use crate::frame::{Column, Frame};
use std::fmt::Write as _;
use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// One point-data array of a `.vtu` file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum VtuField<'a> {
    /// One value per point; integers are written as Int64, floats as Float64.
    Scalar {
        /// Array name in ParaView.
        name: &'a str,
        /// Values.
        data: Column<'a>,
    },
    /// Three components per point, Float64. An empty component slice means zeros
    /// (e.g. `vz` of a 2-D run).
    Vector {
        /// Array name in ParaView.
        name: &'a str,
        /// x, y, z components.
        data: [&'a [f64]; 3],
    },
}

impl VtuField<'_> {
    fn name(&self) -> &str {
        match self {
            VtuField::Scalar { name, .. } | VtuField::Vector { name, .. } => name,
        }
    }
}

fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            _ => out.push(c),
        }
    }
    out
}

fn check(name: &str, len: usize, n: usize, zeros_ok: bool) -> Result<()> {
    if len == n || (zeros_ok && len == 0) {
        Ok(())
    } else {
        Err(IoError::ColumnLength {
            name: name.to_string(),
            expected: n,
            found: len,
        })
    }
}

/// Interleaves three components (empty = zeros) as little-endian f64 bytes.
fn push_vec3(buf: &mut Vec<u8>, c: [&[f64]; 3], n: usize) {
    buf.reserve(n * 24);
    for i in 0..n {
        for comp in c {
            let v = comp.get(i).copied().unwrap_or(0.0);
            buf.extend_from_slice(&v.to_le_bytes());
        }
    }
}

/// The bytes of a whole `.vtu` file.
pub fn encode_vtu(points: [&[f64]; 3], fields: &[VtuField], time: Option<f64>) -> Result<Vec<u8>> {
    let n = points[0].len();
    check("y", points[1].len(), n, false)?;
    check("z", points[2].len(), n, true)?;
    for f in fields {
        match f {
            VtuField::Scalar { name, data } => check(name, data.len(), n, false)?,
            VtuField::Vector { name, data } => {
                for comp in data {
                    check(name, comp.len(), n, true)?;
                }
            }
        }
    }
    // appended blocks, each: u64 byte count + payload
    let mut blocks: Vec<u8> = Vec::new();
    let mut offsets: Vec<usize> = Vec::new();
    let mut begin_block = |blocks: &mut Vec<u8>, nbytes: usize| {
        offsets.push(blocks.len());
        blocks.extend_from_slice(&(nbytes as u64).to_le_bytes());
    };
    let mut header = String::new();
    header.push_str("<?xml version=\"1.0\"?>\n");
    header.push_str(
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n",
    );
    header.push_str("  <UnstructuredGrid>\n");
    if let Some(t) = time {
        let _ = writeln!(
            header,
            "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{t:e}</DataArray>\n    </FieldData>"
        );
    }
    let _ = writeln!(
        header,
        "    <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">"
    );
    header.push_str("      <PointData>\n");
    let mut k = 0usize; // index into offsets, filled in later
    let mut pending: Vec<String> = Vec::new();
    for f in fields {
        let name = xml_escape(f.name());
        match f {
            VtuField::Scalar { data, .. } => {
                let ty = match data {
                    Column::Int(v) => {
                        begin_block(&mut blocks, v.len() * 8);
                        for x in v.iter() {
                            blocks.extend_from_slice(&x.to_le_bytes());
                        }
                        "Int64"
                    }
                    Column::Float(v) => {
                        begin_block(&mut blocks, v.len() * 8);
                        for x in v.iter() {
                            blocks.extend_from_slice(&x.to_le_bytes());
                        }
                        "Float64"
                    }
                };
                pending.push(format!(
                    "        <DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"1\" format=\"appended\" offset=\"{{{k}}}\"/>\n"
                ));
            }
            VtuField::Vector { data, .. } => {
                begin_block(&mut blocks, n * 24);
                push_vec3(&mut blocks, *data, n);
                pending.push(format!(
                    "        <DataArray type=\"Float64\" Name=\"{name}\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{{{k}}}\"/>\n"
                ));
            }
        }
        k += 1;
    }
    for p in pending.drain(..) {
        header.push_str(&p);
    }
    header.push_str("      </PointData>\n      <Points>\n");
    begin_block(&mut blocks, n * 24);
    push_vec3(&mut blocks, points, n);
    let _ = writeln!(
        header,
        "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{{{k}}}\"/>"
    );
    k += 1;
    header.push_str("      </Points>\n      <Cells>\n");
    begin_block(&mut blocks, n * 8);
    for i in 0..n as i64 {
        blocks.extend_from_slice(&i.to_le_bytes());
    }
    let _ = writeln!(
        header,
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"{{{k}}}\"/>"
    );
    k += 1;
    begin_block(&mut blocks, n * 8);
    for i in 1..=n as i64 {
        blocks.extend_from_slice(&i.to_le_bytes());
    }
    let _ = writeln!(
        header,
        "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{{{k}}}\"/>"
    );
    k += 1;
    begin_block(&mut blocks, n);
    blocks.resize(blocks.len() + n, 1u8); // VTK_VERTEX
    let _ = writeln!(
        header,
        "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"{{{k}}}\"/>"
    );
    header.push_str("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _");
    // fill in the offsets
    for (i, off) in offsets.iter().enumerate() {
        header = header.replacen(
            &format!("offset=\"{{{i}}}\""),
            &format!("offset=\"{off}\""),
            1,
        );
    }
    let mut out = header.into_bytes();
    out.extend_from_slice(&blocks);
    out.extend_from_slice(b"\n  </AppendedData>\n</VTKFile>\n");
    Ok(out)
}

/// Writes a `.vtu` file with points `x y z` (z may be empty in 2-D) and the given fields.
/// `time`, when given, is stored as the `TimeValue` field data that ParaView reads.
pub fn write_vtu(
    path: impl AsRef<Path>,
    points: [&[f64]; 3],
    fields: &[VtuField],
    time: Option<f64>,
) -> Result<()> {
    let path = path.as_ref();
    let bytes = encode_vtu(points, fields, time)?;
    let f = crate::series::create(path)?;
    let mut w = BufWriter::new(f);
    w.write_all(&bytes)
        .and_then(|_| w.flush())
        .map_err(|e| IoError::io(path, e))
}

/// Splits a frame's columns into points and fields: `x y z` become the points; triples
/// `px py pz` (e.g. `vx vy vz` -> `v`, `fx fy fz` -> `f`), `xs ys zs` -> `xs` and
/// `c_a[1] c_a[2] c_a[3]` -> `c_a` become vectors; everything else is a scalar.
/// In 2-D a pair without its z partner (`vx vy`) also becomes a vector, z = 0.
pub fn frame_fields<'a>(frame: &Frame<'a>) -> Result<([&'a [f64]; 3], Vec<VtuField<'a>>)> {
    frame.validate()?;
    let float = |name: &str| frame.float_column(name);
    let need = |name: &str| {
        float(name).ok_or(IoError::MissingColumn {
            what: "the VTU writer (float coordinates)",
            name: name.to_string(),
        })
    };
    let points = [need("x")?, need("y")?, float("z").unwrap_or(&[])];
    let two_d = frame.meta.dimension == 2;
    let mut used = vec![false; frame.columns.len()];
    let idx = |name: &str| frame.columns.iter().position(|c| c.name == name);
    for p in ["x", "y", "z"] {
        if let Some(i) = idx(p) {
            used[i] = true;
        }
    }
    let mut fields = Vec::new();
    for (i, c) in frame.columns.iter().enumerate() {
        if used[i] {
            continue;
        }
        let name = c.name;
        if let Some((vname, names)) = triple_of(name) {
            let a = float(&names[0]);
            let b = float(&names[1]);
            let cz = float(&names[2]);
            if let (Some(a), Some(b)) = (a, b) {
                if cz.is_some() || two_d {
                    for nm in &names {
                        if let Some(j) = idx(nm) {
                            used[j] = true;
                        }
                    }
                    let vname = frame
                        .columns
                        .iter()
                        .find(|c| c.name == names[0])
                        .map(|c| vname_in(c.name, &vname))
                        .unwrap_or(name);
                    fields.push(VtuField::Vector {
                        name: vname,
                        data: [a, b, cz.unwrap_or(&[])],
                    });
                    continue;
                }
            }
        }
        used[i] = true;
        fields.push(VtuField::Scalar { name, data: c.data });
    }
    Ok((points, fields))
}

/// The vector a column name belongs to, if its name fits a pattern: (vector name, the
/// three member names). `vx`/`vy`/`vz` -> `v`; `xs`/`ys`/`zs` -> `xs`; `c_a[1..3]` -> `c_a`.
fn triple_of(name: &str) -> Option<(String, [String; 3])> {
    for axis in ['x', 'y', 'z'] {
        if let Some(p) = name.strip_suffix(axis).filter(|p| !p.is_empty()) {
            return Some((
                p.to_string(),
                [format!("{p}x"), format!("{p}y"), format!("{p}z")],
            ));
        }
        if let Some(s) = name.strip_prefix(axis).filter(|s| !s.is_empty()) {
            return Some((
                format!("x{s}"),
                [format!("x{s}"), format!("y{s}"), format!("z{s}")],
            ));
        }
    }
    for n in ["[1]", "[2]", "[3]"] {
        if let Some(p) = name.strip_suffix(n) {
            return Some((
                p.to_string(),
                [format!("{p}[1]"), format!("{p}[2]"), format!("{p}[3]")],
            ));
        }
    }
    None
}

/// `vname` as a slice of the borrowed column name `first` (the x member), so that the
/// field can borrow it: `vx` -> `v`, `xs` -> `xs`, `c_a[1]` -> `c_a`.
fn vname_in<'a>(first: &'a str, vname: &str) -> &'a str {
    if first.starts_with(vname) {
        &first[..vname.len()]
    } else {
        first
    }
}

/// Writes one frame as `.vtu` (see [`frame_fields`] for the column grouping), with its
/// time as `TimeValue`.
pub fn write_vtu_frame(path: impl AsRef<Path>, frame: &Frame) -> Result<()> {
    let (points, fields) = frame_fields(frame)?;
    write_vtu(path, points, &fields, Some(frame.meta.time))
}

/// A `.pvd` collection, rewritten (atomically, through a temporary file) after every
/// added frame, so an interrupted run leaves a valid series.
#[derive(Debug, Clone)]
pub struct PvdSeries {
    path: PathBuf,
    entries: Vec<(f64, String)>,
}

impl PvdSeries {
    /// A series written to `path` (nothing is written before the first frame).
    pub fn new(path: impl Into<PathBuf>) -> Self {
        PvdSeries {
            path: path.into(),
            entries: Vec::new(),
        }
    }

    /// Records `file` (written already) at `time` and rewrites the `.pvd`. The file name
    /// is stored relative to the `.pvd`'s folder when it lies inside it.
    pub fn add(&mut self, time: f64, file: impl AsRef<Path>) -> Result<()> {
        let file = file.as_ref();
        let dir = self.path.parent().unwrap_or(Path::new(""));
        let rel = if dir.as_os_str().is_empty() {
            file
        } else {
            file.strip_prefix(dir).unwrap_or(file)
        };
        self.entries
            .push((time, rel.to_string_lossy().into_owned()));
        self.write()
    }

    /// The entries so far: (time, file as written in the `.pvd`).
    pub fn entries(&self) -> &[(f64, String)] {
        &self.entries
    }

    /// The `.pvd` text.
    pub fn to_xml(&self) -> String {
        let mut s = String::from(
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n",
        );
        for (t, f) in &self.entries {
            let _ = writeln!(
                s,
                "    <DataSet timestep=\"{t:e}\" group=\"\" part=\"0\" file=\"{}\"/>",
                xml_escape(f)
            );
        }
        s.push_str("  </Collection>\n</VTKFile>\n");
        s
    }

    fn write(&self) -> Result<()> {
        let mut tmp = self.path.clone().into_os_string();
        tmp.push(".tmp");
        let tmp = PathBuf::from(tmp);
        fs::write(&tmp, self.to_xml()).map_err(|e| IoError::io(&tmp, e))?;
        fs::rename(&tmp, &self.path).map_err(|e| IoError::io(&self.path, e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::FrameMeta;

    #[test]
    fn grouping_of_columns() {
        let a = [1.0, 2.0];
        let ids = [1, 2];
        let meta = FrameMeta {
            dimension: 2,
            ..Default::default()
        };
        let f = Frame::new(meta)
            .int("id", &ids)
            .float("x", &a)
            .float("y", &a)
            .float("vy", &a)
            .float("vx", &a)
            .float("c_g[1]", &a)
            .float("c_g[2]", &a)
            .float("c_g[3]", &a)
            .float("c_rho", &a);
        let (p, fields) = frame_fields(&f).unwrap();
        assert!(p[2].is_empty());
        let names: Vec<&str> = fields.iter().map(|f| f.name()).collect();
        assert_eq!(names, ["id", "v", "c_g", "c_rho"]);
        assert!(matches!(fields[1], VtuField::Vector { data, .. } if data[2].is_empty()));
    }

    #[test]
    fn pvd_text() {
        let mut s = PvdSeries::new("out/run.pvd");
        s.entries.push((0.5, "run_1.vtu".into()));
        assert!(s
            .to_xml()
            .contains("<DataSet timestep=\"5e-1\" group=\"\" part=\"0\" file=\"run_1.vtu\"/>"));
    }
}
