//! Command-line flags. LAMMPS takes single-dash long flags (`-in`, `-var`, `-log`), which clap
//! reads as bundles of short flags, so [`rewrite_args`] turns them into their `--` forms
//! before parsing.

use clap::Parser;
use std::ffi::OsString;

/// meniscus: multiphase SPH with the LAMMPS input language of lammps-sph-multiphase.
#[derive(Debug, Parser)]
#[command(name = "meniscus", version, about, long_about = None)]
pub struct Cli {
    /// Input script (`-in FILE`); standard input when absent, like `lmp < in.file`.
    #[arg(long = "in", value_name = "FILE")]
    pub input: Option<String>,
    /// Index variable `NAME` with one or more values (`-var NAME VALUE...`), repeatable.
    #[arg(long = "var", value_names = ["NAME", "VALUE"], num_args = 2.., action = clap::ArgAction::Append, allow_negative_numbers = true)]
    var_flat: Vec<String>,
    /// The `-var` groups, name first (filled from the arguments after parsing).
    #[arg(skip)]
    pub var: Vec<Vec<String>>,
    /// Log file, or `none` (default: log.lammps in the current directory).
    #[arg(long, value_name = "FILE|none")]
    pub log: Option<String>,
    /// Echo input lines to `none`, `screen`, `log` or `both` (default: log).
    #[arg(long, value_parser = ["none", "screen", "log", "both"])]
    pub echo: Option<String>,
    /// Screen output to a file, or `none` (default: standard output).
    #[arg(long, value_name = "FILE|none")]
    pub screen: Option<String>,
    /// Accepted for LAMMPS compatibility (meniscus writes no citation file).
    #[arg(long)]
    pub nocite: bool,
    /// Accepted and ignored (LAMMPS accelerator suffix).
    #[arg(long = "sf", alias = "suffix", value_name = "STYLE")]
    pub suffix: Option<String>,
    /// Accepted and ignored (LAMMPS accelerator package settings).
    #[arg(long = "pk", alias = "package", num_args = 1.., value_name = "ARGS", allow_negative_numbers = true)]
    pub package: Option<Vec<String>>,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// For scripts one did not write: refuse `shell` (but `shell mkdir` below the working
    /// directory) and every output file outside the working directory.
    #[arg(long)]
    pub safe: bool,
    /// The reference's (LAMMPS's) arithmetic where meniscus differs on purpose, as the script
    /// command `arithmetic reference` (docs/physics.md).
    #[arg(long)]
    pub reference: bool,
    /// Print the table of supported commands (Markdown) and exit.
    #[arg(long)]
    pub list_commands: bool,
}

/// LAMMPS single-dash flags and their long forms here.
const FLAGS: &[(&[&str], &str)] = &[
    (&["-in", "-i"], "--in"),
    (&["-var", "-v"], "--var"),
    (&["-log", "-l"], "--log"),
    (&["-echo", "-e"], "--echo"),
    (&["-screen", "-sc"], "--screen"),
    (&["-nocite", "-nc"], "--nocite"),
    (&["-sf", "-suffix"], "--sf"),
    (&["-pk", "-package"], "--pk"),
    (&["-safe"], "--safe"),
    (&["-reference"], "--reference"),
];

/// Rewrites LAMMPS-style flags (`-in`, `-var`, ...) to `--in`, `--var`, ...; everything else
/// is passed on unchanged.
pub fn rewrite_args(args: impl IntoIterator<Item = OsString>) -> Vec<OsString> {
    args.into_iter()
        .enumerate()
        .map(|(k, a)| {
            if k == 0 {
                return a;
            }
            match a.to_str() {
                Some(s) => FLAGS
                    .iter()
                    .find(|(short, _)| short.contains(&s))
                    .map_or(a.clone(), |(_, long)| OsString::from(long)),
                None => a,
            }
        })
        .collect()
}

/// The values after each `--var`, up to the next flag (a negative number is a value).
fn var_groups(args: &[OsString]) -> Vec<Vec<String>> {
    let mut out: Vec<Vec<String>> = Vec::new();
    let mut cur: Option<Vec<String>> = None;
    for a in args.iter().skip(1) {
        let s = a.to_string_lossy().to_string();
        let flag = s.starts_with('-') && s.parse::<f64>().is_err();
        if flag {
            if let Some(g) = cur.take() {
                out.push(g);
            }
            if s == "--var" {
                cur = Some(Vec::new());
            }
        } else if let Some(g) = cur.as_mut() {
            g.push(s);
        }
    }
    if let Some(g) = cur {
        out.push(g);
    }
    out
}

impl Cli {
    /// Parses the process arguments after the rewrite.
    pub fn parse_args(args: impl IntoIterator<Item = OsString>) -> Result<Cli, clap::Error> {
        let args = rewrite_args(args);
        let mut cli = Cli::try_parse_from(args.clone())?;
        cli.var = var_groups(&args);
        Ok(cli)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &[&str]) -> Cli {
        Cli::parse_args(s.iter().map(OsString::from)).unwrap()
    }

    #[test]
    fn lammps_flags() {
        let c = parse(&[
            "lmp", "-in", "a.lmp", "-var", "nx", "21", "-var", "list", "1", "-2", "-log", "none",
            "-echo", "both", "-sf", "omp", "-pk", "omp", "4", "-nocite",
        ]);
        assert_eq!(c.input.as_deref(), Some("a.lmp"));
        assert_eq!(c.var, vec![vec!["nx", "21"], vec!["list", "1", "-2"]]);
        assert_eq!(c.log.as_deref(), Some("none"));
        assert_eq!(c.echo.as_deref(), Some("both"));
        assert!(c.nocite);
        assert_eq!(c.suffix.as_deref(), Some("omp"));
    }

    #[test]
    fn long_forms_and_threads() {
        let c = parse(&["m", "--in", "b", "--var", "x", "1", "--threads", "2"]);
        assert_eq!(c.threads, Some(2));
        assert_eq!(c.var, vec![vec!["x", "1"]]);
    }

    #[test]
    fn var_needs_a_value() {
        assert!(Cli::parse_args(["m", "-var", "x"].iter().map(OsString::from)).is_err());
    }
}
