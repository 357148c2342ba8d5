//! LAMMPS `dump xyz` files: per frame the atom count, the comment line
//! `Atoms. Timestep: S`, then `element x y z` per atom.

use crate::error::{IoError, Result};
use crate::format::write_g;
use crate::series::FileSeries;
use std::fmt::Write as _;
use std::path::PathBuf;

/// Options of an xyz writer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct XyzOptions {
    /// Element names per type, from `dump_modify element A B C` (type 1 = first name).
    /// Types without a name are written as their number (default: none).
    pub elements: Vec<String>,
    /// Zero-pad the step in file names (`dump_modify pad N`) (default: 0).
    pub pad: usize,
    /// Significant digits of coordinates (default: 6, i.e. `%g`).
    pub precision: usize,
    /// Sort lines by id when ids are given (`dump_modify sort id`) (default: false).
    pub sort_by_id: bool,
}

impl Default for XyzOptions {
    fn default() -> Self {
        XyzOptions {
            elements: Vec::new(),
            pad: 0,
            precision: 6,
            sort_by_id: false,
        }
    }
}

/// The particles of one xyz frame.
#[derive(Debug, Clone, Copy)]
pub struct XyzFrame<'a> {
    /// Time step, written in the comment line.
    pub step: u64,
    /// Atom ids; needed only for `sort_by_id`.
    pub ids: Option<&'a [i64]>,
    /// Atom types (1-based).
    pub types: &'a [i64],
    /// Coordinates.
    pub x: &'a [f64],
    /// Coordinates.
    pub y: &'a [f64],
    /// Coordinates.
    pub z: &'a [f64],
}

/// Formats one xyz frame and appends it to `out`.
pub fn format_xyz(out: &mut String, f: &XyzFrame, opts: &XyzOptions) -> Result<()> {
    let n = f.types.len();
    for (name, len) in [("x", f.x.len()), ("y", f.y.len()), ("z", f.z.len())]
        .into_iter()
        .chain(f.ids.map(|ids| ("id", ids.len())))
    {
        if len != n {
            return Err(IoError::ColumnLength {
                name: name.into(),
                expected: n,
                found: len,
            });
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    if opts.sort_by_id {
        let ids = f.ids.ok_or(IoError::MissingColumn {
            what: "dump_modify sort id",
            name: "id".into(),
        })?;
        order.sort_by_key(|&i| ids[i]);
    }
    let _ = write!(out, "{n}\nAtoms. Timestep: {}\n", f.step);
    let prec = opts.precision.max(1);
    for i in order {
        let t = f.types[i];
        match usize::try_from(t)
            .ok()
            .and_then(|t| t.checked_sub(1))
            .and_then(|k| opts.elements.get(k))
        {
            Some(name) => out.push_str(name),
            None => {
                let _ = write!(out, "{t}");
            }
        }
        for v in [f.x[i], f.y[i], f.z[i]] {
            out.push(' ');
            write_g(out, v, prec);
        }
        out.push('\n');
    }
    Ok(())
}

/// Writes xyz frames to one file (appending) or, with `*` in the name, one file per frame.
#[derive(Debug)]
pub struct XyzWriter {
    files: FileSeries,
    opts: XyzOptions,
    text: String,
}

impl XyzWriter {
    /// A writer for `pattern`; the file is created at the first frame.
    pub fn new(pattern: impl Into<String>, opts: XyzOptions) -> Self {
        XyzWriter {
            files: FileSeries::new(pattern, opts.pad),
            opts,
            text: String::new(),
        }
    }

    /// Changes options between frames (`dump_modify` after `dump`).
    pub fn set_options(&mut self, opts: XyzOptions) {
        self.files.set_pad(opts.pad);
        self.opts = opts;
    }

    /// Writes one frame (flushed) and returns the file it went to.
    pub fn write_frame(&mut self, frame: &XyzFrame) -> Result<PathBuf> {
        self.text.clear();
        format_xyz(&mut self.text, frame, &self.opts)?;
        let text = &self.text;
        self.files
            .with_writer(frame.step, |w| w.write_all(text.as_bytes()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_checked() {
        let f = XyzFrame {
            step: 42,
            ids: Some(&[3, 1, 2]),
            types: &[1, 2, 3],
            x: &[0.5, 1.0, 2.0],
            y: &[0.0, 1e-7, 2.0],
            z: &[0.0, 0.0, 1.0 / 3.0],
        };
        let opts = XyzOptions {
            elements: vec!["A".into(), "B".into()],
            sort_by_id: true,
            ..Default::default()
        };
        let mut s = String::new();
        format_xyz(&mut s, &f, &opts).unwrap();
        assert_eq!(
            s,
            "3\nAtoms. Timestep: 42\nB 1 1e-07 0\n3 2 2 0.333333\nA 0.5 0 0\n"
        );
    }
}
