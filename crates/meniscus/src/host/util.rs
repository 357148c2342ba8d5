//! Small parsers shared by the command families.

use lmp_script::{parse_number, Command, Result};

/// A LAMMPS type range: `*`, `n*`, `*m`, `m*n` or `n`, within 1..=`max`.
pub fn type_range(cmd: &Command, i: usize, max: u32) -> Result<(u32, u32)> {
    let w = cmd.arg(i, "type or range")?;
    let t = w.text.as_str();
    let num = |s: &str, dflt: u32| -> Result<u32> {
        if s.is_empty() {
            return Ok(dflt);
        }
        s.parse::<u32>().map_err(|_| {
            cmd.error_at(
                i,
                format!(
                    "{}: expected a type or a range (*, n*, *m, m*n), found '{t}'",
                    cmd.name()
                ),
            )
        })
    };
    let (lo, hi) = match t.split_once('*') {
        Some((a, b)) => (num(a, 1)?, num(b, max)?),
        None => {
            let n = num(t, 0)?;
            (n, n)
        }
    };
    if lo < 1 || hi > max || lo > hi {
        return Err(cmd.error_at(
            i,
            format!("{}: type {t} is out of range 1..{max}", cmd.name()),
        ));
    }
    Ok((lo, hi))
}

/// An id range `n`, `m*n`, `*n`, `n*` (ids up to `max`).
pub fn id_range(cmd: &Command, i: usize, max: u64) -> Result<(u64, u64)> {
    let w = cmd.arg(i, "id or range")?;
    let t = w.text.as_str();
    let bad = || {
        cmd.error_at(
            i,
            format!("{}: expected an atom ID or range, found '{t}'", cmd.name()),
        )
    };
    let num = |s: &str, d: u64| -> Result<u64> {
        if s.is_empty() {
            Ok(d)
        } else {
            s.parse().map_err(|_| bad())
        }
    };
    Ok(match t.split_once('*') {
        Some((a, b)) => (num(a, 1)?, num(b, max)?),
        None => {
            let n = num(t, 0)?;
            (n, n)
        }
    })
}

/// `box`/`lattice` at argument `i` (the value of a `units` keyword): true for `box`. The
/// error names the command the keyword belongs to.
pub fn box_units(cmd: &Command, i: usize) -> Result<bool> {
    match cmd.arg(i, "box or lattice")?.text.as_str() {
        "box" => Ok(true),
        "lattice" => Ok(false),
        o => Err(cmd.error_at(
            i,
            format!("{} units: expected box or lattice, found '{o}'", cmd.name()),
        )),
    }
}

/// `yes`/`no` at argument `i`.
pub fn yes_no(cmd: &Command, i: usize) -> Result<bool> {
    match cmd.arg(i, "yes or no")?.text.as_str() {
        "yes" => Ok(true),
        "no" => Ok(false),
        other => Err(cmd.error_at(
            i,
            format!("{}: expected yes or no, found '{other}'", cmd.name()),
        )),
    }
}

/// A number or `v_name` at argument `i`.
pub enum NumOrVar {
    /// A constant.
    Num(f64),
    /// A variable reference (name without `v_`).
    Var(String),
}

/// Parses a number or `v_name`.
pub fn num_or_var(cmd: &Command, i: usize, what: &str) -> Result<NumOrVar> {
    let w = cmd.arg(i, what)?;
    if let Some(v) = w.text.strip_prefix("v_") {
        return Ok(NumOrVar::Var(v.to_string()));
    }
    parse_number(&w.text).map(NumOrVar::Num).ok_or_else(|| {
        cmd.error_at(
            i,
            format!(
                "{}: expected a number or v_name for {what}, found '{}'",
                cmd.name(),
                w.text
            ),
        )
    })
}

/// A simple deterministic generator (splitmix64) for `create_atoms random`,
/// `velocity create` and `set type/fraction`.
pub struct Rng(u64);

impl Rng {
    /// Seeded generator.
    pub fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x5851_F42D_4C95_7F2D)
    }

    /// Uniform in (0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Standard normal.
    pub fn normal(&mut self) -> f64 {
        let (a, b) = (self.uniform(), self.uniform());
        (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    }
}

/// In safe mode (`--safe`), an error at argument `i` of `cmd` when the output file `path`
/// is not below the working directory.
pub fn check_write(safe: bool, cmd: &Command, i: usize, path: &str) -> Result<()> {
    match safe.then(|| lmp_script::safe::outside_cwd(path)).flatten() {
        Some(why) => Err(cmd.error_at(i, format!("{}: --safe: {why}", cmd.name()))),
        None => Ok(()),
    }
}
