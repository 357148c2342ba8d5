//! The neutral frame handed to every writer: box, step, time and named columns.

use crate::error::{IoError, Result};

/// Per-frame metadata: what LAMMPS writes in a dump header, plus the time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameMeta {
    /// Time step number (default: 0).
    pub step: u64,
    /// Simulation time (default: 0, units: time units of the run).
    pub time: f64,
    /// 2 or 3 (default: 3).
    pub dimension: u8,
    /// Lower box corner (default: 0 0 0).
    pub lo: [f64; 3],
    /// Upper box corner (default: 1 1 1).
    pub hi: [f64; 3],
    /// Boundary letters per axis and side, LAMMPS style: `p` periodic, `f` fixed,
    /// `s` shrink-wrapped, `m` shrink-wrapped with a minimum (default: `pp pp pp`).
    pub boundary: [[char; 2]; 3],
}

impl Default for FrameMeta {
    fn default() -> Self {
        FrameMeta {
            step: 0,
            time: 0.0,
            dimension: 3,
            lo: [0.0; 3],
            hi: [1.0; 3],
            boundary: [['p', 'p']; 3],
        }
    }
}

impl FrameMeta {
    /// A frame header for `step` and the box `lo`..`hi`, periodic, 3-D, time 0.
    pub fn new(step: u64, lo: [f64; 3], hi: [f64; 3]) -> Self {
        FrameMeta {
            step,
            lo,
            hi,
            ..Default::default()
        }
    }

    /// Sets one boundary style for each axis from LAMMPS `boundary` words
    /// (`"p"`, `"f"`, `"s"`, `"m"`, or two letters such as `"fs"`).
    pub fn with_boundary(mut self, words: [&str; 3]) -> Result<Self> {
        for (axis, w) in words.iter().enumerate() {
            let letters: Vec<char> = w.chars().collect();
            let pair = match letters.as_slice() {
                [a] => [*a, *a],
                [a, b] => [*a, *b],
                _ => {
                    return Err(IoError::invalid(
                        "boundary",
                        format!("'{w}' must be one or two of the letters p f s m"),
                    ))
                }
            };
            for c in pair {
                if !matches!(c, 'p' | 'f' | 's' | 'm') {
                    return Err(IoError::invalid(
                        "boundary",
                        format!("'{w}': letter '{c}' is not one of p f s m"),
                    ));
                }
            }
            if (pair[0] == 'p') != (pair[1] == 'p') {
                return Err(IoError::invalid(
                    "boundary",
                    format!("'{w}': periodic must apply to both sides of an axis"),
                ));
            }
            self.boundary[axis] = pair;
        }
        Ok(self)
    }

    /// The boundary letters as LAMMPS writes them in a dump header: `"pp pp pp"`.
    pub fn boundary_string(&self) -> String {
        let mut s = String::with_capacity(8);
        for (axis, pair) in self.boundary.iter().enumerate() {
            if axis > 0 {
                s.push(' ');
            }
            s.push(pair[0]);
            s.push(pair[1]);
        }
        s
    }

    /// Box length along each axis.
    pub fn extent(&self) -> [f64; 3] {
        [
            self.hi[0] - self.lo[0],
            self.hi[1] - self.lo[1],
            self.hi[2] - self.lo[2],
        ]
    }
}

/// One column of per-particle values, borrowed from the caller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Column<'a> {
    /// Integer values (`id`, `type`, image flags): written as `%d`.
    Int(&'a [i64]),
    /// Floating-point values: written as `%g`.
    Float(&'a [f64]),
}

impl Column<'_> {
    /// Number of values.
    pub fn len(&self) -> usize {
        match self {
            Column::Int(v) => v.len(),
            Column::Float(v) => v.len(),
        }
    }

    /// True when there are no values.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Value `i` as f64 (integers convert exactly up to 2^53).
    pub fn get_f64(&self, i: usize) -> f64 {
        match self {
            Column::Int(v) => v[i] as f64,
            Column::Float(v) => v[i],
        }
    }
}

/// A column with its name as it appears in the `ITEM: ATOMS` line (`id`, `x`, `c_rho`, ...).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NamedColumn<'a> {
    /// Column name.
    pub name: &'a str,
    /// Values, one per particle.
    pub data: Column<'a>,
}

/// One output frame: header plus columns, all of the same length.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame<'a> {
    /// Step, time, box.
    pub meta: FrameMeta,
    /// Columns in output order.
    pub columns: Vec<NamedColumn<'a>>,
}

impl<'a> Frame<'a> {
    /// An empty frame with this header.
    pub fn new(meta: FrameMeta) -> Self {
        Frame {
            meta,
            columns: Vec::new(),
        }
    }

    /// Adds an integer column (builder style).
    pub fn int(mut self, name: &'a str, values: &'a [i64]) -> Self {
        self.columns.push(NamedColumn {
            name,
            data: Column::Int(values),
        });
        self
    }

    /// Adds a float column (builder style).
    pub fn float(mut self, name: &'a str, values: &'a [f64]) -> Self {
        self.columns.push(NamedColumn {
            name,
            data: Column::Float(values),
        });
        self
    }

    /// Adds a column.
    pub fn push(&mut self, name: &'a str, data: Column<'a>) {
        self.columns.push(NamedColumn { name, data });
    }

    /// The column called `name`, if any.
    pub fn column(&self, name: &str) -> Option<Column<'a>> {
        self.columns.iter().find(|c| c.name == name).map(|c| c.data)
    }

    /// The float column called `name`, if it exists and holds floats.
    pub fn float_column(&self, name: &str) -> Option<&'a [f64]> {
        match self.column(name) {
            Some(Column::Float(v)) => Some(v),
            _ => None,
        }
    }

    /// Number of particles; checks that all columns have the same length.
    pub fn validate(&self) -> Result<usize> {
        let n = self.columns.first().map_or(0, |c| c.data.len());
        for c in &self.columns {
            if c.data.len() != n {
                return Err(IoError::ColumnLength {
                    name: c.name.to_string(),
                    expected: n,
                    found: c.data.len(),
                });
            }
        }
        Ok(n)
    }

    /// Number of particles (length of the first column, 0 without columns).
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, |c| c.data.len())
    }

    /// True when the frame has no particles.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_words() {
        let m = FrameMeta::default()
            .with_boundary(["f", "p", "fs"])
            .unwrap();
        assert_eq!(m.boundary_string(), "ff pp fs");
        assert!(FrameMeta::default()
            .with_boundary(["pf", "p", "p"])
            .is_err());
        assert!(FrameMeta::default().with_boundary(["x", "p", "p"]).is_err());
    }

    #[test]
    fn validate_lengths() {
        let ids = [1, 2, 3];
        let x = [0.0, 1.0];
        let f = Frame::new(FrameMeta::default())
            .int("id", &ids)
            .float("x", &x);
        let e = f.validate().unwrap_err();
        assert_eq!(
            e.to_string(),
            "column 'x' has 2 values, but the frame has 3 particles"
        );
    }
}
