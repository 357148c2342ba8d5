//! Safe mode (`--safe`): for scripts one did not write. No command may run a program, and
//! every file written must lie below the working directory.

use std::path::{Component, Path, PathBuf};

/// Why `path` may not be written in safe mode, or `None` when it lies below the working
/// directory. The path is resolved lexically (`.` and `..`) against the working directory,
/// then its longest existing ancestor through the file system, so that neither `..` nor a
/// symbolic link leads outside.
pub fn outside_cwd(path: &str) -> Option<String> {
    let Ok(cwd) = std::env::current_dir().and_then(|d| d.canonicalize()) else {
        return Some("the working directory cannot be resolved".to_string());
    };
    if path.is_empty() {
        return Some("an empty file name".to_string());
    }
    let joined = cwd.join(path);
    let mut lexical = PathBuf::new();
    for c in joined.components() {
        match c {
            Component::ParentDir => {
                lexical.pop();
            }
            Component::CurDir => {}
            other => lexical.push(other),
        }
    }
    // the longest existing ancestor, resolved through links; the rest is appended as is
    let mut base = lexical.as_path();
    let mut rest: Vec<&std::ffi::OsStr> = Vec::new();
    let resolved = loop {
        match base.canonicalize() {
            Ok(b) => break b,
            Err(_) => match (base.parent(), base.file_name()) {
                (Some(p), Some(n)) => {
                    rest.push(n);
                    base = p;
                }
                _ => break base.to_path_buf(),
            },
        }
    };
    let full = rest.iter().rev().fold(resolved, |p, n| p.join(n));
    if full.starts_with(&cwd) && full != cwd {
        None
    } else {
        Some(format!("'{path}' is outside the working directory"))
    }
}

/// Whether `path` lies below the working directory (see [`outside_cwd`]).
pub fn below_cwd(path: &Path) -> bool {
    path.to_str().is_some_and(|p| outside_cwd(p).is_none())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inside_and_outside() {
        assert_eq!(outside_cwd("out/dump.*.txt"), None);
        assert_eq!(outside_cwd("./a/../b.txt"), None);
        assert!(outside_cwd("../x.txt").is_some());
        assert!(outside_cwd("a/../../x.txt").is_some());
        assert!(outside_cwd("/tmp/x.txt").is_some());
        assert!(outside_cwd(".").is_some());
        assert!(outside_cwd("").is_some());
        let cwd = std::env::current_dir().unwrap().canonicalize().unwrap();
        assert_eq!(outside_cwd(cwd.join("x.txt").to_str().unwrap()), None);
    }
}
