//! LAMMPS `dump custom` text files, in the layout LAMMPS itself writes, so that OVITO, VMD
//! and Pizza.py read them:
//!
//! ```text
//! ITEM: TIMESTEP
//! 100
//! ITEM: NUMBER OF ATOMS
//! 2
//! ITEM: BOX BOUNDS pp pp pp
//! 0 1
//! 0 1
//! -0.5 0.5
//! ITEM: ATOMS id type x y z
//! 1 1 0.25 0.5 0
//! 2 2 0.75 0.5 0
//! ```
//!
//! Integers are written as `%d`, floats as `%g` (or `%.Ng` with more digits); values are
//! separated by one space and lines have no trailing blank. `dump_modify format` gives
//! columns C formats of their own ([`ColumnFormats`]), applied by a formatter the caller
//! supplies (this crate has no `printf`).

use crate::error::{IoError, Result};
use crate::format::{write_e, write_g};
use crate::frame::{Column, Frame};
use crate::series::FileSeries;
use std::fmt::Write as _;
use std::path::PathBuf;

/// How the two numbers of each `BOX BOUNDS` line are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BoxFormat {
    /// `%g` with the float precision of the dump, as in LAMMPS of 2014 (the
    /// lammps-sph-multiphase fork) (default).
    #[default]
    G,
    /// `%-1.16e`, as in current LAMMPS: lossless.
    Exact,
}

/// Options of a `dump custom` writer (the `dump_modify` keywords that concern the file).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DumpCustomOptions {
    /// Significant digits of float columns (default: 6, i.e. `%g`).
    pub precision: usize,
    /// Sort the lines by the `id` column (`dump_modify sort id`) (default: false).
    pub sort_by_id: bool,
    /// Zero-pad the step in file names to this many digits (`dump_modify pad N`)
    /// (default: 0 = no padding).
    pub pad: usize,
    /// Layout of the box lines (default: [`BoxFormat::G`]).
    pub box_format: BoxFormat,
    /// Also write an `ITEM: TIME` section before the step (`dump_modify time yes`)
    /// (default: false).
    pub write_time: bool,
    /// User formats of the columns (`dump_modify format`) (default: none).
    pub formats: ColumnFormats,
}

/// Formats one value with one C conversion (`%d`, `%.17g`, `x=%e`, ...), already checked.
pub type FormatFn = fn(&str, f64) -> String;

/// `dump_modify format`: C formats by column (`format N`), by kind (`format int`,
/// `format float`) and for the whole line (`format line`, one word per column), in that
/// order of precedence, as LAMMPS applies them.
#[derive(Debug, Clone, Default)]
pub struct ColumnFormats {
    /// `format line`: one format per column, from the first.
    pub line: Vec<String>,
    /// `format int`.
    pub int: Option<String>,
    /// `format float`.
    pub float: Option<String>,
    /// `format N` (0-based column index).
    pub column: Vec<(usize, String)>,
    /// The formatter; without one, every column keeps its default.
    pub apply: Option<FormatFn>,
}

// by the formats and whether a formatter is set (function addresses are not comparable)
impl PartialEq for ColumnFormats {
    fn eq(&self, o: &Self) -> bool {
        (
            &self.line,
            &self.int,
            &self.float,
            &self.column,
            self.apply.is_some(),
        ) == (&o.line, &o.int, &o.float, &o.column, o.apply.is_some())
    }
}

impl Eq for ColumnFormats {}

impl ColumnFormats {
    /// The user format of column `k` (an integer column when `int`), if any.
    pub fn of(&self, k: usize, int: bool) -> Option<&str> {
        if let Some((_, f)) = self.column.iter().rev().find(|(c, _)| *c == k) {
            return Some(f);
        }
        let kind = if int { &self.int } else { &self.float };
        kind.as_deref().or(self.line.get(k).map(String::as_str))
    }
}

impl Default for DumpCustomOptions {
    fn default() -> Self {
        DumpCustomOptions {
            precision: 6,
            sort_by_id: false,
            pad: 0,
            box_format: BoxFormat::G,
            write_time: false,
            formats: ColumnFormats::default(),
        }
    }
}

/// Formats one frame as `dump custom` text and appends it to `out`.
pub fn format_dump_custom(out: &mut String, frame: &Frame, opts: &DumpCustomOptions) -> Result<()> {
    let n = frame.validate()?;
    let order = row_order(frame, opts.sort_by_id)?;
    let prec = opts.precision.max(1);
    let m = &frame.meta;
    if opts.write_time {
        out.push_str("ITEM: TIME\n");
        write_g(out, m.time, 16);
        out.push('\n');
    }
    let _ = write!(
        out,
        "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS {}\n",
        m.step,
        n,
        m.boundary_string()
    );
    for axis in 0..3 {
        for (k, v) in [m.lo[axis], m.hi[axis]].into_iter().enumerate() {
            if k == 1 {
                out.push(' ');
            }
            match opts.box_format {
                BoxFormat::G => write_g(out, v, prec),
                BoxFormat::Exact => write_e(out, v, 16),
            }
        }
        out.push('\n');
    }
    out.push_str("ITEM: ATOMS");
    for c in &frame.columns {
        out.push(' ');
        out.push_str(c.name);
    }
    out.push('\n');
    let user: Vec<Option<&str>> = frame
        .columns
        .iter()
        .enumerate()
        .map(|(k, c)| match opts.formats.apply {
            Some(_) => opts.formats.of(k, matches!(c.data, Column::Int(_))),
            None => None,
        })
        .collect();
    for i in order.iter().copied() {
        for (k, c) in frame.columns.iter().enumerate() {
            if k > 0 {
                out.push(' ');
            }
            if let (Some(f), Some(apply)) = (user[k], opts.formats.apply) {
                let v = match c.data {
                    Column::Int(v) => v[i] as f64,
                    Column::Float(v) => v[i],
                };
                out.push_str(&apply(f, v));
                continue;
            }
            match c.data {
                Column::Int(v) => {
                    let _ = write!(out, "{}", v[i]);
                }
                Column::Float(v) => write_g(out, v[i], prec),
            }
        }
        out.push('\n');
    }
    Ok(())
}

/// The order in which rows are written: as given, or sorted by `id`.
fn row_order(frame: &Frame, sort_by_id: bool) -> Result<Vec<usize>> {
    let n = frame.len();
    let mut order: Vec<usize> = (0..n).collect();
    if sort_by_id {
        match frame.column("id") {
            Some(Column::Int(ids)) => order.sort_by_key(|&i| ids[i]),
            Some(Column::Float(_)) => {
                return Err(IoError::BadColumn {
                    name: "id".into(),
                    message: "sort id needs integer ids".into(),
                })
            }
            None => {
                return Err(IoError::MissingColumn {
                    what: "dump_modify sort id",
                    name: "id".into(),
                })
            }
        }
    }
    Ok(order)
}

/// Writes frames of one `dump custom` to files named from a pattern: with `*` one file per
/// frame (the step in place of `*`), without `*` one file holding all frames in order.
#[derive(Debug)]
pub struct DumpCustomWriter {
    files: FileSeries,
    opts: DumpCustomOptions,
    text: String,
}

impl DumpCustomWriter {
    /// A writer for `pattern` (e.g. `"data/dump*.dat"`). Nothing is created before the
    /// first frame.
    pub fn new(pattern: impl Into<String>, opts: DumpCustomOptions) -> Self {
        DumpCustomWriter {
            files: FileSeries::new(pattern, opts.pad),
            opts,
            text: String::new(),
        }
    }

    /// The options in use.
    pub fn options(&self) -> &DumpCustomOptions {
        &self.opts
    }

    /// Changes options between frames (`dump_modify` after `dump`).
    pub fn set_options(&mut self, opts: DumpCustomOptions) {
        self.files.set_pad(opts.pad);
        self.opts = opts;
    }

    /// Writes one frame and returns the file it went to. The file is flushed, so an
    /// interrupted run leaves complete frames.
    pub fn write_frame(&mut self, frame: &Frame) -> Result<PathBuf> {
        self.text.clear();
        format_dump_custom(&mut self.text, frame, &self.opts)?;
        let text = &self.text;
        self.files
            .with_writer(frame.meta.step, |w| w.write_all(text.as_bytes()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::FrameMeta;

    #[test]
    fn hand_checked_text() {
        let meta = FrameMeta {
            step: 100,
            dimension: 2,
            lo: [0.0, 0.0, -0.5],
            hi: [1.0, 2.5e-3, 0.5],
            boundary: [['f', 'f'], ['p', 'p'], ['p', 'p']],
            ..Default::default()
        };
        let id = [2, 1];
        let ty = [1, 2];
        let x = [0.75, 1.0 / 3.0];
        let rho = [1000.0, 1.2345678e-7];
        let frame = Frame::new(meta)
            .int("id", &id)
            .int("type", &ty)
            .float("x", &x)
            .float("c_rho", &rho);
        let mut s = String::new();
        let opts = DumpCustomOptions {
            sort_by_id: true,
            ..Default::default()
        };
        format_dump_custom(&mut s, &frame, &opts).unwrap();
        let want = "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\n\
                    ITEM: BOX BOUNDS ff pp pp\n0 1\n0 0.0025\n-0.5 0.5\n\
                    ITEM: ATOMS id type x c_rho\n\
                    1 2 0.333333 1.23457e-07\n2 1 0.75 1000\n";
        assert_eq!(s, want);

        s.clear();
        let opts = DumpCustomOptions {
            box_format: BoxFormat::Exact,
            precision: 10,
            ..Default::default()
        };
        format_dump_custom(&mut s, &frame, &opts).unwrap();
        assert!(s.contains("\n0.0000000000000000e+00 1.0000000000000000e+00\n"));
        assert!(s.ends_with("2 1 0.75 1000\n1 2 0.3333333333 1.2345678e-07\n"));
    }

    #[test]
    fn sort_needs_int_id() {
        let x = [0.0];
        let frame = Frame::new(FrameMeta::default()).float("x", &x);
        let opts = DumpCustomOptions {
            sort_by_id: true,
            ..Default::default()
        };
        let err = format_dump_custom(&mut String::new(), &frame, &opts).unwrap_err();
        assert_eq!(
            err.to_string(),
            "dump_modify sort id needs a column named 'id'"
        );
    }
}
