//! A mutation fuzzer for the meniscus binary (stable Rust, no cargo-fuzz): it mutates the
//! example scripts, runs each mutant with a time and memory limit, and classifies the run:
//! exit 0, a clean error (`FILE:LINE:COL: error:`), an error without a location, a panic,
//! a hang (time limit) or a signal. Every finding but the first two is saved with its
//! stderr for a regression test.
//!
//! ```text
//! cargo run -p meniscus --example fuzz -- --bin target/debug/meniscus --secs 600 \
//!     --out fuzz-out examples/*/*.lmp
//! ```
//! (bench/fuzz.sh does this.) One mutant runs at a time, on one thread.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// xorshift64*: reproducible mutants from `--seed`.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn pick<'a, T>(&mut self, v: &'a [T]) -> &'a T {
        &v[self.below(v.len())]
    }
}

/// Words that break parsers: limits of numbers, the language's special characters, empty
/// and unterminated things.
const NASTY: &[&str] = &[
    "0",
    "-0",
    "-1",
    "1e308",
    "-1e308",
    "1e-320",
    "nan",
    "inf",
    "-inf",
    "2147483648",
    "18446744073709551616",
    "99999999999",
    "1e10",
    "0.0000001",
    "\"\"",
    "\"",
    "'",
    "\"\"\"",
    "${",
    "${x",
    "$(",
    "$(1/0)",
    "$(v_undefined)",
    "$x",
    "&",
    "#",
    "%",
    "*",
    "**",
    "1*",
    "*2",
    "v_",
    "c_",
    "f_",
    "NULL",
    "INF",
    "EDGE",
    "\u{0}",
    "\u{ff}",
    "é",
    "x y",
    "1 2 3",
];

/// One mutant of `src`, with words and lines borrowed from `pool` (all the corpus).
fn mutate(rng: &mut Rng, src: &str, pool: &[String]) -> String {
    let mut lines: Vec<String> = src.lines().map(String::from).collect();
    if lines.is_empty() {
        lines.push(String::new());
    }
    for _ in 0..1 + rng.below(3) {
        let n = lines.len();
        let i = rng.below(n);
        match rng.below(10) {
            0 => {
                lines.remove(i);
                if lines.is_empty() {
                    lines.push(String::new());
                }
            }
            1 => {
                let l = lines[i].clone();
                lines.insert(rng.below(n + 1), l);
            }
            2 => lines.swap(i, rng.below(n)),
            3 => lines.insert(i, rng.pick(pool).clone()),
            4..=7 => {
                let mut w: Vec<String> = lines[i].split(' ').map(String::from).collect();
                let k = rng.below(w.len());
                match rng.below(5) {
                    0 => {
                        w.remove(k);
                    }
                    1 => w[k] = rng.pick(NASTY).to_string(),
                    2 => {
                        let other = rng.pick(pool).clone();
                        let ow: Vec<&str> = other.split_whitespace().collect();
                        if !ow.is_empty() {
                            w[k] = rng.pick(&ow).to_string();
                        }
                    }
                    3 => {
                        let pos = rng.below(w[k].len() + 1);
                        if w[k].is_char_boundary(pos) {
                            w[k].insert_str(pos, NASTY[rng.below(NASTY.len())]);
                        }
                    }
                    _ => w.insert(k, rng.pick(NASTY).to_string()),
                }
                lines[i] = w.join(" ");
            }
            8 => {
                // a number scaled far away: sizes, counts, steps
                let mut w: Vec<String> = lines[i].split(' ').map(String::from).collect();
                for t in w.iter_mut() {
                    if let Ok(x) = t.parse::<f64>() {
                        let f = *rng.pick(&[1e-6, 1e-3, 1e3, 1e6, -1.0, 0.0]);
                        *t = format!("{}", x * f);
                        break;
                    }
                }
                lines[i] = w.join(" ");
            }
            _ => {
                let cut = rng.below(lines[i].len() + 1);
                if lines[i].is_char_boundary(cut) {
                    lines[i].truncate(cut);
                }
                lines.truncate(i + 1);
            }
        }
    }
    lines.join("\n") + "\n"
}

/// What one run did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Class {
    Ok,
    CleanError,
    Unlocated,
    Panic,
    Hang,
    Signal,
}

/// Whether some stderr line starts `FILE:LINE:COL: error:`.
fn located(stderr: &str) -> bool {
    stderr.lines().any(|l| {
        let Some((head, _)) = l.split_once(": error:") else {
            return false;
        };
        let mut parts = head.rsplitn(3, ':');
        let col = parts.next().unwrap_or("");
        let line = parts.next().unwrap_or("");
        let file = parts.next().unwrap_or("");
        !file.is_empty()
            && !line.is_empty()
            && !col.is_empty()
            && line.bytes().all(|b| b.is_ascii_digit())
            && col.bytes().all(|b| b.is_ascii_digit())
    })
}

/// Runs `bin` on `script` in `dir` with the limits; the class and stderr.
fn run(bin: &Path, dir: &Path, script: &str, limit: Duration, mem: u64) -> (Class, String) {
    let path = dir.join("fuzz.lmp");
    if std::fs::write(&path, script).is_err() {
        return (Class::Ok, String::new());
    }
    let mut child = match Command::new("prlimit")
        .arg(format!("--as={mem}"))
        .arg("--")
        .arg(bin)
        .args(["-in", "fuzz.lmp", "-log", "none", "--threads", "1"])
        .args([
            "-var", "nx", "8", "-var", "ny", "6", "-var", "t_end", "0.002",
        ])
        .args([
            "-var", "ndim", "2", "-var", "image", "none", "-var", "dname", "out",
        ])
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
    {
        Ok(c) => c,
        Err(e) => panic!("cannot start {}: {e}", bin.display()),
    };
    // stderr on its own thread, so that a chatty child never blocks on a full pipe
    let mut err = child.stderr.take().expect("piped");
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = std::io::Read::read_to_end(&mut err, &mut s);
        String::from_utf8_lossy(&s).into_owned()
    });
    let start = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(s)) => break Some(s),
            Ok(None) if start.elapsed() > limit => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(_) => break None,
        }
    };
    let stderr = reader.join().unwrap_or_default();
    let class = match status {
        None => Class::Hang,
        Some(_) if stderr.contains("panicked") => Class::Panic,
        Some(s) if s.code().is_none() => Class::Signal,
        Some(s) if s.success() => Class::Ok,
        Some(_) if located(&stderr) => Class::CleanError,
        Some(_) => Class::Unlocated,
    };
    (class, stderr)
}

fn main() {
    let mut bin = PathBuf::from("target/debug/meniscus");
    let mut secs = 600u64;
    let mut out = PathBuf::from("fuzz-out");
    let mut seed = 0x6d65_6e69_7363_7573u64;
    let mut limit = 5.0f64;
    let mut mem = 2_000_000_000u64;
    let mut inputs: Vec<PathBuf> = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = || args.next().expect("a value after the flag");
        match a.as_str() {
            "--bin" => bin = PathBuf::from(val()),
            "--secs" => secs = val().parse().expect("--secs N"),
            "--out" => out = PathBuf::from(val()),
            "--seed" => seed = val().parse().expect("--seed N"),
            "--limit" => limit = val().parse().expect("--limit SECONDS"),
            "--mem" => mem = val().parse().expect("--mem BYTES"),
            _ => inputs.push(PathBuf::from(a)),
        }
    }
    let bin = bin.canonicalize().expect("the meniscus binary");
    let corpus: Vec<(PathBuf, String)> = inputs
        .iter()
        .filter_map(|p| Some((p.clone(), std::fs::read_to_string(p).ok()?)))
        .collect();
    assert!(!corpus.is_empty(), "no input scripts");
    let pool: Vec<String> = corpus
        .iter()
        .flat_map(|(_, s)| s.lines().map(String::from))
        .filter(|l| !l.trim().is_empty())
        .collect();
    // the scripts' own includes (common.lmp, case1.lmp, ...) beside every mutant
    let work = out.join("work");
    std::fs::create_dir_all(work.join("out")).expect("work directory");
    for (p, s) in &corpus {
        if let Some(name) = p.file_name() {
            let _ = std::fs::write(work.join(name), s);
        }
    }
    let mut rng = Rng(seed | 1);
    let mut counts: BTreeMap<Class, u64> = BTreeMap::new();
    let mut kept: BTreeMap<String, PathBuf> = BTreeMap::new();
    let start = Instant::now();
    let limit = Duration::from_secs_f64(limit);
    let mut execs = 0u64;
    while start.elapsed() < Duration::from_secs(secs) {
        let (_, src) = rng.pick(&corpus);
        let script = mutate(&mut rng, src, &pool);
        let (class, stderr) = run(&bin, &work, &script, limit, mem);
        execs += 1;
        *counts.entry(class).or_default() += 1;
        if class >= Class::Unlocated {
            // one finding per class and first stderr line (else the same bug fills the disk)
            let first = stderr
                .lines()
                .find(|l| l.contains("panicked") || l.contains("error"))
                .unwrap_or("")
                .chars()
                .filter(|c| !c.is_ascii_digit())
                .collect::<String>();
            let key = format!("{class:?} {first}");
            if !kept.contains_key(&key) {
                let f = out.join(format!("{class:?}-{}.lmp", kept.len()));
                let _ = std::fs::write(&f, &script);
                let _ = std::fs::write(f.with_extension("stderr"), &stderr);
                println!("finding {}: {key}", f.display());
                kept.insert(key, f);
            }
        }
    }
    println!(
        "fuzz: {execs} executions in {:.0} s (seed {seed}, limit {:.1} s each)",
        start.elapsed().as_secs_f64(),
        limit.as_secs_f64()
    );
    for (c, n) in &counts {
        println!("  {c:?}: {n}");
    }
    println!("  distinct findings: {}", kept.len());
}
