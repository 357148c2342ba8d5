//! A mock host shared by the integration tests.
#![allow(dead_code)]

use lmp_script::{
    Command, Host, Interpreter, Output, RefKind, Result, ScriptError, SharedBuffer, Style, Value,
};

/// Records commands; knows a few thermo keywords, computes and atoms; implements a toy
/// `run N [every M "cmd" ...]` and `fix ID G print N "text"`.
#[derive(Default)]
pub struct Mock {
    pub commands: Vec<String>,
    pub step: f64,
    pub dt: f64,
    pub y: Vec<f64>,
    pub mass: Vec<f64>,
    pub prints: Vec<(i64, String)>,
    pub printed: Vec<String>,
    pub rg: [f64; 3],
    pub ran_steps: i64,
}

impl Mock {
    pub fn new() -> Self {
        Mock {
            dt: 0.005,
            y: vec![0.1, 0.4, 0.6, 0.9],
            mass: vec![1.0, 2.0, 3.0, 4.0],
            rg: [0.5, 0.25, 0.125],
            ..Default::default()
        }
    }
}

impl Host for Mock {
    fn execute(&mut self, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
        let line = cmd
            .words
            .iter()
            .map(|w| w.text.as_str())
            .collect::<Vec<_>>()
            .join(" ");
        self.commands.push(line);
        match cmd.name() {
            "timestep" => {
                self.dt = cmd.f64_arg(0, "timestep")?;
                Ok(())
            }
            "fix" if cmd.args().get(2).is_some_and(|w| w.text == "print") => {
                let n = cmd.i64_arg(3, "N")?;
                self.prints.push((n, cmd.arg(4, "text")?.text.clone()));
                Ok(())
            }
            "run" => {
                let n = cmd.i64_arg(0, "N")?;
                let mut every = 0;
                let mut strings = vec![];
                let mut i = 1;
                while i < cmd.args().len() {
                    match cmd.args()[i].text.as_str() {
                        "pre" | "post" => i += 2,
                        "every" => {
                            every = cmd.i64_arg(i + 1, "M")?;
                            strings = cmd.args()[i + 2..].to_vec();
                            break;
                        }
                        _ => return Err(cmd.error_at(i, "run: bad keyword")),
                    }
                }
                for _ in 0..n {
                    self.step += 1.0;
                    self.ran_steps += 1;
                    for (k, text) in self.prints.clone() {
                        if self.step as i64 % k == 0 {
                            let s = interp.substitute(&text, self)?;
                            self.printed.push(s);
                        }
                    }
                    if every > 0 && self.step as i64 % every == 0 {
                        for w in &strings {
                            interp.execute_str(&w.text, &w.content_loc, self)?;
                            if interp.quit_requested().is_some() {
                                return Ok(());
                            }
                        }
                    }
                }
                Ok(())
            }
            "pair_style" | "lattice" | "region" | "dimension" | "units" | "create_box" => Ok(()),
            "minimize" => Err(cmd.unsupported()),
            _ => Err(cmd.unknown()),
        }
    }

    fn thermo(&mut self, _: &mut Interpreter, k: &str) -> Result<f64> {
        match k {
            "step" => Ok(self.step),
            "dt" => Ok(self.dt),
            "time" => Ok(self.step * self.dt),
            "atoms" => Ok(self.y.len() as f64),
            _ => Err(ScriptError::new(format!(
                "thermo keyword '{k}' is not available"
            ))),
        }
    }

    fn compute(
        &mut self,
        interp: &mut Interpreter,
        id: &str,
        index: &[usize],
        style: Style,
    ) -> Result<Value> {
        match (id, index) {
            ("rg", []) => Ok(Value::Scalar(self.rg[0] + self.step)),
            ("rg", [i]) if *i <= 3 => Ok(Value::Scalar(self.rg[*i - 1])),
            ("rho", []) if style == Style::Atom => Ok(Value::PerAtom(vec![1.0, 1.0, 2.0, 2.0])),
            ("rho", [i]) if *i <= 4 => Ok(Value::Scalar(*i as f64 * 10.0)),
            ("vol", []) => {
                // compute reduce sum of an atom variable
                let v = interp.atom_variable("volume", self)?;
                Ok(Value::Scalar(v.iter().sum()))
            }
            _ => Err(ScriptError::new(format!("compute '{id}' does not exist"))),
        }
    }

    fn global_vector(&mut self, _: &mut Interpreter, kind: RefKind, id: &str) -> Result<Vec<f64>> {
        match (kind, id) {
            (RefKind::Compute, "rg") => Ok(self.rg.to_vec()),
            _ => Err(ScriptError::new(format!("no global vector {id}"))),
        }
    }

    fn atom_value(&mut self, _: &mut Interpreter, field: &str, id: i64) -> Result<f64> {
        let i = (id - 1) as usize;
        match field {
            "y" if i < self.y.len() => Ok(self.y[i]),
            "mass" if i < self.mass.len() => Ok(self.mass[i]),
            _ => Err(ScriptError::new(format!("no atom {id}"))),
        }
    }

    fn atom_vector(&mut self, _: &mut Interpreter, field: &str) -> Result<Vec<f64>> {
        match field {
            "y" => Ok(self.y.clone()),
            "mass" => Ok(self.mass.clone()),
            "id" => Ok((1..=self.y.len()).map(|i| i as f64).collect()),
            _ => Err(ScriptError::new(format!(
                "per-atom value '{field}' is not available"
            ))),
        }
    }

    fn group_function(&mut self, _: &mut Interpreter, name: &str, args: &[&str]) -> Result<f64> {
        match (name, args) {
            ("count", ["all"]) => Ok(self.y.len() as f64),
            ("count", ["bubble"]) => Ok(2.0),
            ("bound", ["all", "ymin"]) => Ok(0.1),
            ("xcm", ["all", "y"]) => Ok(0.5),
            _ => Err(ScriptError::new(format!(
                "group function {name}({}) failed",
                args.join(",")
            ))),
        }
    }

    fn natoms_local(&mut self) -> usize {
        self.y.len()
    }
}

/// Interpreter with captured screen.
pub fn interp() -> (Interpreter, SharedBuffer) {
    let buf = SharedBuffer::new();
    (Interpreter::new(Output::new(Box::new(buf.clone()))), buf)
}

/// Run a script on a fresh mock; panics on error.
pub fn run(text: &str) -> (Interpreter, Mock, String) {
    let (mut i, buf) = interp();
    let mut m = Mock::new();
    if let Err(e) = i.run_str("in.test", text, &mut m) {
        panic!("{e}");
    }
    (i, m, buf.contents())
}

/// Run a script expected to fail; returns "line:col: message".
pub fn fail(text: &str) -> String {
    let (mut i, _) = interp();
    let mut m = Mock::new();
    match i.run_str("in.test", text, &mut m) {
        Ok(_) => panic!("expected an error from {text:?}"),
        Err(e) => match &e.loc {
            Some(l) => format!("{}:{}: {}", l.line, l.col, e.message),
            None => format!("?: {}", e.message),
        },
    }
}

/// Evaluate one formula with the mock.
pub fn eval(f: &str) -> f64 {
    let (mut i, _) = interp();
    let mut m = Mock::new();
    i.evaluate(f, &mut m).unwrap_or_else(|e| panic!("{e}"))
}
