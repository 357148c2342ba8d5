//! Where the interpreter's text goes: the screen and an optional log file, with the
//! LAMMPS `echo` setting. The host prints its own lines (thermo output, warnings) here too.

use std::fs::{File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// Screen and log output. Writes never fail loudly: output errors are ignored, as a lost
/// screen line must not stop a simulation.
pub struct Output {
    screen: Box<dyn Write>,
    log: Option<(PathBuf, BufWriter<File>)>,
    /// Echo each input line to the screen (`echo screen`/`echo both`).
    pub echo_screen: bool,
    /// Echo each input line to the log (`echo log`/`echo both`, the default).
    pub echo_log: bool,
    /// Writes nothing, log and `print ... file` included (the processes other than the
    /// first of a parallel run).
    muted: bool,
}

impl std::fmt::Debug for Output {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Output")
            .field("log", &self.log.as_ref().map(|l| &l.0))
            .field("echo_screen", &self.echo_screen)
            .field("echo_log", &self.echo_log)
            .finish()
    }
}

impl Default for Output {
    fn default() -> Self {
        Output::new(Box::new(io::stdout()))
    }
}

impl Output {
    /// Output to the given screen writer (use `io::sink()` for `-screen none`), no log.
    pub fn new(screen: Box<dyn Write>) -> Self {
        Output {
            screen,
            log: None,
            echo_screen: false,
            echo_log: true,
            muted: false,
        }
    }

    /// From now on nothing is written: no screen, no log, no `print` files.
    pub fn mute(&mut self) {
        self.close_log();
        self.screen = Box::new(io::sink());
        self.muted = true;
    }

    /// Whether [`Output::mute`] was called.
    pub fn is_muted(&self) -> bool {
        self.muted
    }

    /// A line to both screen and log (LAMMPS `logmesg`).
    pub fn message(&mut self, line: &str) {
        self.screen(line);
        self.log(line);
    }

    /// A line to the screen only.
    pub fn screen(&mut self, line: &str) {
        let _ = writeln!(self.screen, "{line}");
    }

    /// A line to the log file only (nothing when no log is open).
    pub fn log(&mut self, line: &str) {
        if let Some((_, w)) = &mut self.log {
            let _ = writeln!(w, "{line}");
        }
    }

    /// A `WARNING: ...` line to screen and log.
    pub fn warning(&mut self, text: &str) {
        self.message(&format!("WARNING: {text}"));
    }

    /// Echo an input line according to the echo setting.
    pub(crate) fn echo(&mut self, line: &str) {
        if self.echo_screen {
            self.screen(line);
        }
        if self.echo_log {
            self.log(line);
        }
    }

    /// Close the current log and open `path` (truncated, or appended to with `append`).
    pub fn open_log(&mut self, path: &Path, append: bool) -> io::Result<()> {
        self.close_log();
        if self.muted {
            return Ok(());
        }
        let f = OpenOptions::new()
            .create(true)
            .write(true)
            .append(append)
            .truncate(!append)
            .open(path)?;
        self.log = Some((path.to_path_buf(), BufWriter::new(f)));
        Ok(())
    }

    /// Close the log file (`log none`).
    pub fn close_log(&mut self) {
        if let Some((_, mut w)) = self.log.take() {
            let _ = w.flush();
        }
    }

    /// The path of the open log file, if any.
    pub fn log_path(&self) -> Option<&Path> {
        self.log.as_ref().map(|(p, _)| p.as_path())
    }

    /// Flush screen and log.
    pub fn flush(&mut self) {
        let _ = self.screen.flush();
        if let Some((_, w)) = &mut self.log {
            let _ = w.flush();
        }
    }
}

impl Drop for Output {
    fn drop(&mut self) {
        self.flush();
    }
}

/// A cloneable in-memory writer, handy as the screen in tests.
#[derive(Clone, Debug, Default)]
pub struct SharedBuffer(Arc<Mutex<Vec<u8>>>);

impl SharedBuffer {
    /// A new empty buffer.
    pub fn new() -> Self {
        Self::default()
    }

    /// Everything written so far, as text.
    pub fn contents(&self) -> String {
        let v = self.0.lock().map(|g| g.clone()).unwrap_or_default();
        String::from_utf8_lossy(&v).into_owned()
    }
}

impl Write for SharedBuffer {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        if let Ok(mut g) = self.0.lock() {
            g.extend_from_slice(buf);
        }
        Ok(buf.len())
    }
    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}
