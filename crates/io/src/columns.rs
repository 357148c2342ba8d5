//! Reader for the whitespace-separated column files of LAMMPS `fix print` and
//! `fix ave/time` (and gnuplot-style data in general).
//!
//! Lines starting with `#` are comments; the last comment line before the first data row
//! may name the columns (`# TimeStep c_rg v_t` -> `TimeStep`, `c_rg`, `v_t`), used when
//! its word count equals the column count. Otherwise columns are called `col1`, `col2`, ...
//! Blank lines are skipped; every data row must have the same number of values.

use crate::error::{IoError, Result};
use std::path::Path;

/// A table of numeric columns.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnTable {
    /// Column names.
    pub names: Vec<String>,
    /// Values per column.
    pub columns: Vec<Vec<f64>>,
}

impl ColumnTable {
    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }
}

/// Reads a column file.
pub fn read_columns(path: impl AsRef<Path>) -> Result<ColumnTable> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|e| IoError::io(path, e))?;
    parse_columns(&text, &path.display().to_string())
}

/// Parses column text held in memory; `source` names it in errors.
pub fn parse_columns(text: &str, source: &str) -> Result<ColumnTable> {
    let mut last_comment: Option<&str> = None;
    let mut header: Option<&str> = None;
    let mut columns: Vec<Vec<f64>> = Vec::new();
    let mut first_row = true;
    for (k, raw) in text.lines().enumerate() {
        let line_no = k + 1;
        let line = raw.trim();
        if line.is_empty() {
            continue;
        }
        if let Some(c) = line.strip_prefix('#') {
            if first_row {
                last_comment = Some(c);
            }
            continue;
        }
        // trailing comments after data
        let data = line.split('#').next().unwrap_or("");
        let values: Vec<&str> = data.split_whitespace().collect();
        if first_row {
            header = last_comment;
            columns = vec![Vec::new(); values.len()];
            first_row = false;
        }
        if values.len() != columns.len() {
            return Err(IoError::Parse {
                path: source.to_string(),
                line: line_no,
                message: format!(
                    "row has {} values, the first data row has {}",
                    values.len(),
                    columns.len()
                ),
            });
        }
        for (col, tok) in columns.iter_mut().zip(&values) {
            let v: f64 = tok.parse().map_err(|_| IoError::Parse {
                path: source.to_string(),
                line: line_no,
                message: format!("expected a number, found '{tok}'"),
            })?;
            col.push(v);
        }
    }
    let n = columns.len();
    let names = match header.map(|h| h.split_whitespace().collect::<Vec<_>>()) {
        Some(words) if words.len() == n && n > 0 => words.into_iter().map(String::from).collect(),
        _ => (1..=n).map(|i| format!("col{i}")).collect(),
    };
    Ok(ColumnTable { names, columns })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ave_time_file() {
        let text =
            "# Time-averaged data for fix rg\n# TimeStep c_rg v_t\n100 0.5 1e-3\n\n200 0.25 2e-3\n";
        let t = parse_columns(text, "rg.dat").unwrap();
        assert_eq!(t.names, ["TimeStep", "c_rg", "v_t"]);
        assert_eq!(t.column("c_rg").unwrap(), &[0.5, 0.25]);
        assert_eq!(t.rows(), 2);
    }

    #[test]
    fn fix_print_without_names() {
        let t = parse_columns("# Fix print output for fix com\n0 1 2\n1 2 3\n", "com.dat").unwrap();
        assert_eq!(t.names, ["col1", "col2", "col3"]);
        let e = parse_columns("1 2\n3\n", "x.dat").unwrap_err();
        assert_eq!(
            e.to_string(),
            "x.dat:2: row has 1 values, the first data row has 2"
        );
        let e = parse_columns("1 nope\n", "x.dat").unwrap_err();
        assert_eq!(e.to_string(), "x.dat:1: expected a number, found 'nope'");
    }
}
