//! Running the binary on a script in a fresh temporary directory.

use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};

static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// A scratch directory with input files.
pub struct Run {
    pub dir: PathBuf,
    script: Option<String>,
}

/// What a run gave.
pub struct Out {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
    pub dir: PathBuf,
}

impl Run {
    pub fn new(name: &str) -> Run {
        let k = COUNTER.fetch_add(1, Ordering::SeqCst);
        let dir =
            std::env::temp_dir().join(format!("meniscus-test-{}-{k}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Run { dir, script: None }
    }

    pub fn file(self, name: &str, text: &str) -> Run {
        std::fs::write(self.dir.join(name), text).unwrap();
        self
    }

    pub fn script(mut self, text: &str) -> Run {
        std::fs::write(self.dir.join("in.lmp"), text).unwrap();
        self.script = Some(text.to_string());
        self
    }

    /// Runs `meniscus -in in.lmp -log none ARGS` (or with the script on stdin when
    /// `args` starts with "<").
    pub fn run(&self, args: &[&str]) -> Out {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_meniscus"));
        cmd.current_dir(&self.dir).arg("--threads").arg("1");
        let stdin = args.first() == Some(&"<");
        if stdin {
            cmd.args(&args[1..]).stdin(Stdio::piped());
        } else {
            cmd.args(["-in", "in.lmp"]).args(args);
        }
        if !args.contains(&"-log") {
            cmd.args(["-log", "none"]);
        }
        cmd.stdout(Stdio::piped()).stderr(Stdio::piped());
        let mut child = cmd.spawn().expect("start meniscus");
        if stdin {
            use std::io::Write;
            let text = self.script.clone().unwrap_or_default();
            child
                .stdin
                .take()
                .unwrap()
                .write_all(text.as_bytes())
                .unwrap();
        }
        let o = child.wait_with_output().unwrap();
        Out {
            code: o.status.code().unwrap_or(-1),
            stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
            stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
            dir: self.dir.clone(),
        }
    }
}

impl Out {
    pub fn read(&self, name: &str) -> String {
        std::fs::read_to_string(self.dir.join(name)).unwrap_or_else(|e| {
            panic!(
                "{name}: {e}\nstdout:\n{}\nstderr:\n{}",
                self.stdout, self.stderr
            )
        })
    }

    pub fn ok(&self) -> &Self {
        assert_eq!(
            self.code, 0,
            "stdout:\n{}\nstderr:\n{}",
            self.stdout, self.stderr
        );
        self
    }
}

/// The rows of the first thermo table of a run's output (the line after `Step ...` up to the
/// first line that is not all numbers; progress lines `[...]` skipped).
pub fn thermo_rows(stdout: &str) -> Vec<Vec<f64>> {
    let mut rows = Vec::new();
    let mut inside = false;
    for line in stdout.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        if w.first() == Some(&"Step") {
            inside = true;
            continue;
        }
        if !inside || line.starts_with('[') {
            continue;
        }
        match w
            .iter()
            .map(|x| x.parse::<f64>())
            .collect::<Result<Vec<_>, _>>()
        {
            Ok(v) if !v.is_empty() => rows.push(v),
            _ => break,
        }
    }
    rows
}

/// Runs `script` and asserts that the columns `cols` (0 is the step) of every row of its
/// first thermo table equal `want` (rows of all columns as `whose` printed them; the run may
/// print fewer columns when `cols` skips them), compared as numbers read from the printed
/// text. Returns the run's standard output.
pub fn assert_thermo_digits(
    name: &str,
    script: &str,
    cols: &[usize],
    want: &str,
    whose: &str,
) -> String {
    let out = Run::new(name).script(script).run(&[]);
    out.ok();
    let got = thermo_rows(&out.stdout);
    let want: Vec<Vec<f64>> = want
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(got.len(), want.len(), "{name}: thermo rows\n{}", out.stdout);
    for (g, w) in got.iter().zip(&want) {
        for &c in cols {
            assert_eq!(
                g[c], w[c],
                "{name}: step {} column {c}: meniscus {} {whose} {}\n{}",
                w[0], g[c], w[c], out.stdout
            );
        }
    }
    out.stdout
}
