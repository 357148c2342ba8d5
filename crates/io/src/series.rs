//! File names of dump series: `*` becomes the step (zero-padded with `pad N`), and where a
//! name has no `*` all frames go, one after the other, into one file.

use crate::error::{IoError, Result};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// The file name for `step`: the first `*` in `pattern` replaced by the step number,
/// zero-padded to `pad` digits (LAMMPS `dump_modify pad`; 0 = no padding).
/// A pattern without `*` is returned unchanged.
pub fn step_file_name(pattern: &str, step: u64, pad: usize) -> PathBuf {
    match pattern.find('*') {
        Some(i) => {
            let mut s = String::with_capacity(pattern.len() + pad.max(8));
            s.push_str(&pattern[..i]);
            s.push_str(&format!("{step:0pad$}"));
            s.push_str(&pattern[i + 1..]);
            PathBuf::from(s)
        }
        None => PathBuf::from(pattern),
    }
}

/// True when the pattern writes one file per frame.
pub fn is_multifile(pattern: &str) -> bool {
    pattern.contains('*')
}

/// Where the frames of one dump go: a new file per frame (`*` in the name) or one file
/// that is created on the first frame and appended to afterwards.
#[derive(Debug)]
pub(crate) struct FileSeries {
    pattern: String,
    pad: usize,
    single: Option<(PathBuf, BufWriter<File>)>,
}

impl FileSeries {
    pub(crate) fn new(pattern: impl Into<String>, pad: usize) -> Self {
        FileSeries {
            pattern: pattern.into(),
            pad,
            single: None,
        }
    }

    pub(crate) fn set_pad(&mut self, pad: usize) {
        self.pad = pad;
    }

    /// Runs `write` on the writer for `step`, then flushes, and returns the path written.
    pub(crate) fn with_writer(
        &mut self,
        step: u64,
        write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<PathBuf> {
        if is_multifile(&self.pattern) {
            let path = step_file_name(&self.pattern, step, self.pad);
            let file = create(&path)?;
            let mut w = BufWriter::new(file);
            write(&mut w)
                .and_then(|_| w.flush())
                .map_err(|e| IoError::io(&path, e))?;
            Ok(path)
        } else {
            if self.single.is_none() {
                let path = PathBuf::from(&self.pattern);
                let file = create(&path)?;
                self.single = Some((path, BufWriter::new(file)));
            }
            let (path, w) = self.single.as_mut().expect("opened above");
            write(w)
                .and_then(|_| w.flush())
                .map_err(|e| IoError::io(&*path, e))?;
            Ok(path.clone())
        }
    }
}

pub(crate) fn create(path: &Path) -> Result<File> {
    File::create(path).map_err(|e| IoError::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names() {
        assert_eq!(
            step_file_name("dump*.dat", 100, 0),
            PathBuf::from("dump100.dat")
        );
        assert_eq!(
            step_file_name("data/dump*.dat", 100, 8),
            PathBuf::from("data/dump00000100.dat")
        );
        assert_eq!(
            step_file_name("image.*.ppm", 5, 3),
            PathBuf::from("image.005.ppm")
        );
        assert_eq!(step_file_name("a.xyz", 5, 3), PathBuf::from("a.xyz"));
        // a step wider than pad is not truncated
        assert_eq!(step_file_name("d*", 123456, 3), PathBuf::from("d123456"));
    }
}
