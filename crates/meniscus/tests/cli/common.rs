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
