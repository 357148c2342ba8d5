//! Reader for LAMMPS `dump custom` / `dump atom` text files (any number of frames, any
//! columns), for post-processing tools.

use crate::error::{IoError, Result};
use crate::frame::{Column, Frame, FrameMeta};
use std::fs::File;
use std::io::{BufRead, BufReader};
use std::path::Path;

/// A column read from a file: integers where every value of the column is an integer.
#[derive(Debug, Clone, PartialEq)]
pub enum OwnedColumn {
    /// All values parsed as integers.
    Int(Vec<i64>),
    /// At least one value was not an integer.
    Float(Vec<f64>),
}

impl OwnedColumn {
    /// Borrowed view, as the writers take it.
    pub fn as_column(&self) -> Column<'_> {
        match self {
            OwnedColumn::Int(v) => Column::Int(v),
            OwnedColumn::Float(v) => Column::Float(v),
        }
    }

    /// The values as f64.
    pub fn to_f64(&self) -> Vec<f64> {
        match self {
            OwnedColumn::Int(v) => v.iter().map(|&x| x as f64).collect(),
            OwnedColumn::Float(v) => v.clone(),
        }
    }

    /// Number of values.
    pub fn len(&self) -> usize {
        match self {
            OwnedColumn::Int(v) => v.len(),
            OwnedColumn::Float(v) => v.len(),
        }
    }

    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One frame of a dump file.
#[derive(Debug, Clone, PartialEq)]
pub struct DumpFrame {
    /// Step, time (from `ITEM: TIME` if present, else 0), box and boundary letters.
    /// `dimension` is 3: a dump does not record it.
    pub meta: FrameMeta,
    /// Tilt factors `xy xz yz` of a triclinic box, when the file has them.
    pub tilt: Option<[f64; 3]>,
    /// Column names of the `ITEM: ATOMS` line.
    pub names: Vec<String>,
    /// Values, in the order of `names`.
    pub columns: Vec<OwnedColumn>,
}

impl DumpFrame {
    /// Number of atoms.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, |c| c.len())
    }

    /// True when the frame has no atoms.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&OwnedColumn> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| &self.columns[i])
    }

    /// The column called `name` as f64 values.
    pub fn column_f64(&self, name: &str) -> Option<Vec<f64>> {
        self.column(name).map(OwnedColumn::to_f64)
    }

    /// A borrowed [`Frame`] of this data, e.g. to write it again in another format.
    pub fn as_frame(&self) -> Frame<'_> {
        let mut f = Frame::new(self.meta);
        for (name, col) in self.names.iter().zip(&self.columns) {
            f.push(name, col.as_column());
        }
        f
    }
}

/// Reads every frame of a dump file.
pub fn read_dump(path: impl AsRef<Path>) -> Result<Vec<DumpFrame>> {
    DumpReader::open(path)?.collect()
}

/// Parses every frame of dump text held in memory; `source` names it in errors.
pub fn parse_dump(text: &str, source: &str) -> Result<Vec<DumpFrame>> {
    DumpReader::new(text.as_bytes(), source).collect()
}

/// Reads a dump one frame at a time (an iterator of `Result<DumpFrame>`), so that long
/// runs need not fit in memory.
pub struct DumpReader<R: BufRead> {
    input: R,
    source: String,
    line_no: usize,
    line: String,
    /// A line read ahead (the `ITEM:` that starts the next frame).
    pending: bool,
    done: bool,
}

impl DumpReader<BufReader<File>> {
    /// Opens a dump file.
    pub fn open(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let f = File::open(path).map_err(|e| IoError::io(path, e))?;
        Ok(DumpReader::new(
            BufReader::new(f),
            &path.display().to_string(),
        ))
    }
}

impl<R: BufRead> DumpReader<R> {
    /// Reads from any buffered reader; `source` names it in errors.
    pub fn new(input: R, source: &str) -> Self {
        DumpReader {
            input,
            source: source.to_string(),
            line_no: 0,
            line: String::new(),
            pending: false,
            done: false,
        }
    }

    fn err(&self, message: impl Into<String>) -> IoError {
        IoError::Parse {
            path: self.source.clone(),
            line: self.line_no,
            message: message.into(),
        }
    }

    /// Next line into `self.line` (without the newline); false at end of file.
    fn next_line(&mut self) -> Result<bool> {
        if self.pending {
            self.pending = false;
            return Ok(true);
        }
        self.line.clear();
        let n = self
            .input
            .read_line(&mut self.line)
            .map_err(|e| IoError::Parse {
                path: self.source.clone(),
                line: self.line_no + 1,
                message: format!("read error: {e}"),
            })?;
        if n == 0 {
            return Ok(false);
        }
        self.line_no += 1;
        let trimmed = self.line.trim_end_matches(['\n', '\r']).len();
        self.line.truncate(trimmed);
        Ok(true)
    }

    fn expect_line(&mut self, what: &str) -> Result<()> {
        if self.next_line()? {
            Ok(())
        } else {
            Err(self.err(format!("file ends where {what} was expected")))
        }
    }

    fn parse_num<T: std::str::FromStr>(&self, tok: &str, what: &str) -> Result<T> {
        tok.parse()
            .map_err(|_| self.err(format!("expected {what}, found '{tok}'")))
    }

    fn read_frame(&mut self) -> Result<Option<DumpFrame>> {
        // skip blank lines between frames
        loop {
            if !self.next_line()? {
                return Ok(None);
            }
            if !self.line.trim().is_empty() {
                break;
            }
        }
        let mut meta = FrameMeta::default();
        let mut tilt = None;
        let mut step_seen = false;
        let mut natoms: Option<usize> = None;
        let mut box_seen = false;
        loop {
            let line = self.line.trim().to_string();
            let Some(item) = line.strip_prefix("ITEM:") else {
                return Err(self.err(format!("expected an 'ITEM:' line, found '{line}'")));
            };
            let item = item.trim();
            if item == "TIMESTEP" {
                if step_seen {
                    return Err(self.err("second 'ITEM: TIMESTEP' before 'ITEM: ATOMS'"));
                }
                self.expect_line("the time step")?;
                meta.step = self.parse_num(self.line.trim(), "a time step (integer >= 0)")?;
                step_seen = true;
            } else if item == "TIME" {
                self.expect_line("the time")?;
                meta.time = self.parse_num(self.line.trim(), "a time (number)")?;
            } else if item == "NUMBER OF ATOMS" {
                self.expect_line("the number of atoms")?;
                natoms = Some(self.parse_num(self.line.trim(), "an atom count")?);
            } else if let Some(rest) = item.strip_prefix("BOX BOUNDS") {
                let words: Vec<&str> = rest.split_whitespace().collect();
                let triclinic = words.len() >= 3 && words[..3] == ["xy", "xz", "yz"];
                let letters = if triclinic { &words[3..] } else { &words[..] };
                if letters.len() == 3 {
                    for (axis, w) in letters.iter().enumerate() {
                        let c: Vec<char> = w.chars().collect();
                        if c.len() == 2 {
                            meta.boundary[axis] = [c[0], c[1]];
                        }
                    }
                }
                let mut t = [0.0; 3];
                #[allow(clippy::needless_range_loop)] // axis indexes lo, hi and t alike
                for axis in 0..3 {
                    self.expect_line("a box bounds line")?;
                    let toks: Vec<String> =
                        self.line.split_whitespace().map(str::to_string).collect();
                    let need = if triclinic { 3 } else { 2 };
                    if toks.len() < need {
                        return Err(self.err(format!(
                            "box bounds line needs {need} numbers, found {}",
                            toks.len()
                        )));
                    }
                    meta.lo[axis] = self.parse_num(&toks[0], "a box bound")?;
                    meta.hi[axis] = self.parse_num(&toks[1], "a box bound")?;
                    if triclinic {
                        t[axis] = self.parse_num(&toks[2], "a tilt factor")?;
                    }
                }
                if triclinic {
                    tilt = Some(t);
                }
                box_seen = true;
            } else if let Some(rest) = item.strip_prefix("ATOMS") {
                if !step_seen {
                    return Err(self.err("'ITEM: ATOMS' before 'ITEM: TIMESTEP'"));
                }
                let Some(n) = natoms else {
                    return Err(self.err("'ITEM: ATOMS' before 'ITEM: NUMBER OF ATOMS'"));
                };
                if !box_seen {
                    return Err(self.err("'ITEM: ATOMS' before 'ITEM: BOX BOUNDS'"));
                }
                let names: Vec<String> = rest.split_whitespace().map(str::to_string).collect();
                if names.is_empty() {
                    return Err(self.err("'ITEM: ATOMS' names no columns"));
                }
                let columns = self.read_atoms(n, &names)?;
                return Ok(Some(DumpFrame {
                    meta,
                    tilt,
                    names,
                    columns,
                }));
            } else {
                // Unknown sections (e.g. 'ITEM: UNITS'): skip their lines up to the next ITEM.
                loop {
                    if !self.next_line()? {
                        return Err(self.err(format!(
                            "file ends inside section 'ITEM: {item}' before 'ITEM: ATOMS'"
                        )));
                    }
                    if self.line.trim_start().starts_with("ITEM:") {
                        self.pending = true;
                        break;
                    }
                }
            }
            self.expect_line("an 'ITEM:' line")?;
        }
    }

    fn read_atoms(&mut self, n: usize, names: &[String]) -> Result<Vec<OwnedColumn>> {
        let ncol = names.len();
        let mut ints: Vec<Option<Vec<i64>>> = vec![Some(Vec::with_capacity(n)); ncol];
        let mut floats: Vec<Vec<f64>> = vec![Vec::with_capacity(n); ncol];
        for row in 0..n {
            if !self.next_line()? {
                return Err(self.err(format!("file ends after {row} of {n} atom lines")));
            }
            let mut count = 0;
            for (k, tok) in self.line.split_whitespace().enumerate() {
                if k >= ncol {
                    count = k + 1;
                    break;
                }
                let v: f64 = match tok.parse() {
                    Ok(v) => v,
                    Err(_) => {
                        return Err(self.err(format!(
                            "column '{}': expected a number, found '{tok}'",
                            names[k]
                        )))
                    }
                };
                floats[k].push(v);
                if let Some(iv) = ints[k].as_mut() {
                    match tok.parse::<i64>() {
                        Ok(i) => iv.push(i),
                        Err(_) => ints[k] = None,
                    }
                }
                count = k + 1;
            }
            if count != ncol {
                return Err(self.err(format!(
                    "atom line has {} values, but 'ITEM: ATOMS' names {ncol} columns",
                    self.line.split_whitespace().count()
                )));
            }
        }
        Ok(ints
            .into_iter()
            .zip(floats)
            .map(|(i, f)| match i {
                Some(i) => OwnedColumn::Int(i),
                None => OwnedColumn::Float(f),
            })
            .collect())
    }
}

impl<R: BufRead> Iterator for DumpReader<R> {
    type Item = Result<DumpFrame>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        match self.read_frame() {
            Ok(Some(f)) => Some(Ok(f)),
            Ok(None) => {
                self.done = true;
                None
            }
            Err(e) => {
                self.done = true;
                Some(Err(e))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dump_custom::{format_dump_custom, DumpCustomOptions};

    #[test]
    fn round_trip_two_frames() {
        let id = [1, 2, 3];
        let ty = [1, 1, 2];
        let x = [0.1, 0.2, 1.0 / 7.0];
        let v = [-1.5e-12, 0.0, 3.25];
        let mut text = String::new();
        for step in [0u64, 10] {
            let meta = FrameMeta::new(step, [-1.0, 0.0, 0.0], [1.0, 2.0, 0.01])
                .with_boundary(["f", "p", "s"])
                .unwrap();
            let f = Frame::new(meta)
                .int("id", &id)
                .int("type", &ty)
                .float("x", &x)
                .float("vx", &v);
            let opts = DumpCustomOptions {
                precision: 17,
                ..Default::default()
            };
            format_dump_custom(&mut text, &f, &opts).unwrap();
        }
        let frames = parse_dump(&text, "mem").unwrap();
        assert_eq!(frames.len(), 2);
        assert_eq!(frames[1].meta.step, 10);
        assert_eq!(frames[0].meta.boundary_string(), "ff pp ss");
        assert_eq!(frames[0].meta.lo, [-1.0, 0.0, 0.0]);
        assert_eq!(frames[0].names, ["id", "type", "x", "vx"]);
        assert_eq!(frames[0].column("id"), Some(&OwnedColumn::Int(id.to_vec())));
        // 17 digits round-trip f64 exactly
        assert_eq!(frames[0].column("x"), Some(&OwnedColumn::Float(x.to_vec())));
        assert_eq!(frames[0].column_f64("vx").unwrap(), v.to_vec());
    }

    #[test]
    fn errors_name_file_and_line() {
        let text = "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n\
                    0 1\n0 1\n0 1\nITEM: ATOMS id x\n1 0.5\n2 abc\n";
        let e = parse_dump(text, "d.dat").unwrap_err();
        assert_eq!(
            e.to_string(),
            "d.dat:11: column 'x': expected a number, found 'abc'"
        );
        let e = parse_dump(&text[..text.len() - 6], "d.dat").unwrap_err();
        assert_eq!(e.to_string(), "d.dat:10: file ends after 1 of 2 atom lines");
        let e = parse_dump("ITEM: TIMESTEP\nx\n", "d").unwrap_err();
        assert_eq!(
            e.to_string(),
            "d:2: expected a time step (integer >= 0), found 'x'"
        );
        let e = parse_dump("hello\n", "d").unwrap_err();
        assert_eq!(
            e.to_string(),
            "d:1: expected an 'ITEM:' line, found 'hello'"
        );
        let bad_count = text.replace("1 0.5\n", "1 0.5 7\n");
        let e = parse_dump(&bad_count, "d").unwrap_err();
        assert_eq!(
            e.to_string(),
            "d:10: atom line has 3 values, but 'ITEM: ATOMS' names 2 columns"
        );
    }

    #[test]
    fn triclinic_and_unknown_items() {
        let text =
            "ITEM: UNITS\nlj\nITEM: TIMESTEP\n7\nITEM: TIME\n0.35\nITEM: NUMBER OF ATOMS\n1\n\
                    ITEM: BOX BOUNDS xy xz yz pp pp pp\n0 1 0.1\n0 1 0\n0 1 0\nITEM: ATOMS id\n4\n";
        let f = &parse_dump(text, "t").unwrap()[0];
        assert_eq!(f.meta.step, 7);
        assert_eq!(f.meta.time, 0.35);
        assert_eq!(f.tilt, Some([0.1, 0.0, 0.0]));
        assert_eq!(f.len(), 1);
    }
}
