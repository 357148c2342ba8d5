//! `thermo`, `thermo_style`, `thermo_modify` and the thermo lines, printed as the LAMMPS of
//! the reference prints them: a header of keyword names, then integers as `%8d` and floats
//! as `%12.8g`, each followed by a blank.

use super::ctx::Ctx;
use super::Meniscus;
use lmp_script::{format_f64, Command, Interpreter, Result};
use std::collections::HashMap;

/// Thermo settings.
#[derive(Clone, Debug)]
pub struct Thermo {
    /// `thermo N` (0 = first and last step only).
    pub every: u64,
    /// Keywords of thermo_style.
    pub keywords: Vec<String>,
    /// `thermo_modify norm` (None = the units' default: yes for lj).
    pub norm: Option<bool>,
    /// Per-column formats (`thermo_modify format N fmt`), 1-based.
    pub formats: HashMap<usize, String>,
    /// `format int`.
    pub int_format: Option<String>,
    /// `format float`.
    pub float_format: Option<String>,
    /// `format line`.
    pub line_format: Option<Vec<String>>,
}

impl Default for Thermo {
    fn default() -> Self {
        Thermo {
            every: 0,
            keywords: ONE.iter().map(|s| s.to_string()).collect(),
            norm: None,
            formats: HashMap::new(),
            int_format: None,
            float_format: None,
            line_format: None,
        }
    }
}

const ONE: &[&str] = &["step", "temp", "epair", "emol", "etotal", "press"];

const KEYWORDS: &[&str] = &[
    "step", "elapsed", "elaps", "dt", "time", "cpu", "atoms", "temp", "ke", "pe", "etotal",
    "enthalpy", "press", "evdwl", "ecoul", "epair", "emol", "elong", "etail", "ebond", "eangle",
    "edihed", "eimp", "vol", "lx", "ly", "lz", "xlo", "xhi", "ylo", "yhi", "zlo", "zhi", "density",
    "xlat", "ylat", "zlat",
];

fn header_name(kw: &str) -> String {
    match kw {
        "step" => "Step",
        "elapsed" => "Elapsed",
        "elaps" => "Elaps",
        "dt" => "Dt",
        "time" => "Time",
        "cpu" => "CPU",
        "atoms" => "Atoms",
        "temp" => "Temp",
        "ke" => "KinEng",
        "pe" => "PotEng",
        "etotal" => "TotEng",
        "enthalpy" => "Enthalpy",
        "press" => "Press",
        "evdwl" => "E_vdwl",
        "ecoul" => "E_coul",
        "epair" => "E_pair",
        "emol" => "E_mol",
        "elong" => "E_long",
        "etail" => "E_tail",
        "vol" => "Volume",
        "lx" => "Lx",
        "ly" => "Ly",
        "lz" => "Lz",
        "xlo" => "Xlo",
        "xhi" => "Xhi",
        "ylo" => "Ylo",
        "yhi" => "Yhi",
        "zlo" => "Zlo",
        "zhi" => "Zhi",
        "density" => "Density",
        other => other,
    }
    .to_string()
}

fn is_int(kw: &str) -> bool {
    matches!(kw, "step" | "elapsed" | "elaps" | "atoms")
}

/// Dispatches the thermo family.
pub fn execute(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    let t = &mut m.st.thermo;
    match cmd.name() {
        "thermo" => {
            cmd.expect_args(1, 1)?;
            let n = cmd.i64_arg(0, "N")?;
            if n < 0 {
                return Err(cmd.error_at(0, "thermo: N must not be negative"));
            }
            t.every = n as u64;
        }
        "thermo_style" => {
            cmd.expect_args(1, usize::MAX)?;
            match cmd.words[1].text.as_str() {
                "one" => {
                    cmd.expect_args(1, 1)?;
                    t.keywords = ONE.iter().map(|s| s.to_string()).collect();
                }
                "custom" => {
                    cmd.expect_args(2, usize::MAX)?;
                    let mut kws = Vec::new();
                    for (k, w) in cmd.words.iter().enumerate().skip(2) {
                        let kw = w.text.as_str();
                        let ok = KEYWORDS.contains(&kw)
                            || kw.starts_with("v_")
                            || kw.starts_with("c_")
                            || kw.starts_with("f_");
                        if !ok {
                            return Err(cmd
                                .error_at(k - 1, format!("thermo_style: unknown keyword '{kw}'")));
                        }
                        kws.push(kw.to_string());
                    }
                    t.keywords = kws;
                }
                "multi" | "yaml" => {
                    return Err(cmd.error_at(
                        0,
                        format!(
                            "thermo_style {} is not supported (use one or custom)",
                            cmd.words[1].text
                        ),
                    ))
                }
                o => return Err(cmd.error_at(0, format!("thermo_style: unknown style '{o}'"))),
            }
            t.formats.clear();
            t.line_format = None;
        }
        _ => {
            let mut k = 1;
            while k < cmd.words.len() {
                let kw = cmd.words[k].text.clone();
                match kw.as_str() {
                    "norm" => {
                        t.norm = Some(super::util::yes_no(cmd, k)?);
                        k += 2;
                    }
                    "flush" | "lost" | "lost/bond" | "temp" | "press" | "warn" | "every" => {
                        cmd.arg(k, "value")?;
                        k += 2;
                    }
                    "format" => {
                        let which = cmd.arg(k, "line, int, float or N")?.text.clone();
                        let f = cmd.arg(k + 1, "format")?.text.clone();
                        match which.as_str() {
                            "line" => {
                                t.line_format =
                                    Some(f.split_whitespace().map(String::from).collect())
                            }
                            "int" => t.int_format = Some(f),
                            "float" => t.float_format = Some(f),
                            "none" => {
                                t.formats.clear();
                                t.int_format = None;
                                t.float_format = None;
                                t.line_format = None;
                            }
                            n => {
                                let n: usize = n.parse().map_err(|_| {
                                    cmd.error_at(k, format!("thermo_modify format: expected line, int, float or a column number, found '{n}'"))
                                })?;
                                t.formats.insert(n, f);
                            }
                        }
                        k += 3;
                    }
                    o => {
                        return Err(
                            cmd.error_at(k - 1, format!("thermo_modify: unknown keyword '{o}'"))
                        )
                    }
                }
            }
        }
    }
    Ok(())
}

impl Thermo {
    /// The header line.
    pub fn header(&self) -> String {
        let mut s = String::new();
        for kw in &self.keywords {
            s.push_str(&header_name(kw));
            s.push(' ');
        }
        s
    }

    /// One thermo line for the current state.
    pub fn line(&self, ctx: &mut Ctx, interp: &mut Interpreter) -> Result<String> {
        let norm = self.norm.unwrap_or(ctx.st.units == super::Units::Lj);
        let natoms = ctx.d()?.n().max(1) as f64;
        let mut s = String::new();
        for (k, kw) in self.keywords.iter().enumerate() {
            let mut v = ctx.thermo_value(interp, kw)?;
            if norm && ctx.extensive(kw) {
                v /= natoms;
            }
            let fmt = self
                .formats
                .get(&(k + 1))
                .cloned()
                .or_else(|| self.line_format.as_ref().and_then(|l| l.get(k).cloned()))
                .unwrap_or_else(|| {
                    if is_int(kw) {
                        self.int_format.clone().unwrap_or("%8d".into())
                    } else {
                        self.float_format.clone().unwrap_or("%12.8g".into())
                    }
                });
            let text = format_f64(&fmt, v).unwrap_or_else(|_| meniscus_io::fmt_g(v));
            s.push_str(&text);
            s.push(' ');
        }
        Ok(s)
    }
}
