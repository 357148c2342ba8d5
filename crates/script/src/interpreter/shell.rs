//! The `shell` command: built-ins in-process, anything else through `sh -c`.

use super::{Command, Interpreter};
use crate::error::Result;
use crate::output::Output;

impl Interpreter {
    pub(super) fn cmd_shell(&mut self, cmd: &Command) -> Result<()> {
        cmd.expect_args(1, usize::MAX)?;
        let a: Vec<&str> = cmd.args().iter().map(|w| w.text.as_str()).collect();
        let rest = &a[1..];
        let warn = |out: &mut Output, what: String| out.warning(&what);
        if self.safe {
            if a[0] != "mkdir" {
                return Err(cmd.error_at(
                    0,
                    "shell: --safe: refused (only 'shell mkdir' below the working directory runs)",
                ));
            }
            for (k, d) in rest.iter().enumerate() {
                self.check_write(cmd, k + 1, d)?;
            }
        }
        match a[0] {
            "cd" => {
                if rest.len() != 1 {
                    return Err(cmd.error_at(0, "shell cd: expected one directory"));
                }
                if let Err(e) = std::env::set_current_dir(rest[0]) {
                    warn(&mut self.out, format!("shell cd {}: {e}", rest[0]));
                }
            }
            "mkdir" => {
                for d in rest {
                    if let Err(e) = std::fs::create_dir_all(d) {
                        warn(&mut self.out, format!("shell mkdir {d}: {e}"));
                    }
                }
            }
            "rm" => {
                for f in rest {
                    if let Err(e) = std::fs::remove_file(f) {
                        warn(&mut self.out, format!("shell rm {f}: {e}"));
                    }
                }
            }
            "rmdir" => {
                for d in rest {
                    if let Err(e) = std::fs::remove_dir_all(d) {
                        warn(&mut self.out, format!("shell rmdir {d}: {e}"));
                    }
                }
            }
            "mv" => {
                if rest.len() != 2 {
                    return Err(cmd.error_at(0, "shell mv: expected an old and a new name"));
                }
                if let Err(e) = std::fs::rename(rest[0], rest[1]) {
                    warn(
                        &mut self.out,
                        format!("shell mv {} {}: {e}", rest[0], rest[1]),
                    );
                }
            }
            "putenv" => {
                for (k, kv) in rest.iter().enumerate() {
                    match kv.split_once('=') {
                        Some((key, val)) if !key.is_empty() => std::env::set_var(key, val),
                        _ => {
                            return Err(cmd.error_at(
                                k + 1,
                                format!("shell putenv: expected NAME=VALUE, found '{kv}'"),
                            ))
                        }
                    }
                }
            }
            _ => {
                let line = a.join(" ");
                self.out.flush();
                match std::process::Command::new("sh")
                    .arg("-c")
                    .arg(&line)
                    .status()
                {
                    Ok(s) if s.success() => {}
                    Ok(s) => warn(
                        &mut self.out,
                        format!(
                            "shell command '{line}' returned with non-zero status {}",
                            s.code().unwrap_or(-1)
                        ),
                    ),
                    Err(e) => warn(
                        &mut self.out,
                        format!("shell command '{line}' could not run: {e}"),
                    ),
                }
            }
        }
        Ok(())
    }
}
