//! Evaluating a parsed formula over scalars or per-atom arrays; the outside world is asked
//! through [`Env`].

use super::functions::{b2f, binary, math1, reduce, timestep_fn};
use super::{err, ExprError, Node, RefKind, Style, Value};

/// Thermo keywords of LAMMPS: a bare word with one of these names is asked from the host.
const THERMO_KEYWORDS: &[&str] = &[
    "step",
    "elapsed",
    "elaplong",
    "dt",
    "time",
    "cpu",
    "tpcpu",
    "spcpu",
    "cpuremain",
    "part",
    "timeremain",
    "atoms",
    "temp",
    "press",
    "pe",
    "ke",
    "etotal",
    "enthalpy",
    "evdwl",
    "ecoul",
    "epair",
    "ebond",
    "eangle",
    "edihed",
    "eimp",
    "emol",
    "elong",
    "etail",
    "vol",
    "density",
    "lx",
    "ly",
    "lz",
    "xlo",
    "xhi",
    "ylo",
    "yhi",
    "zlo",
    "zhi",
    "xy",
    "xz",
    "yz",
    "xlat",
    "ylat",
    "zlat",
    "bonds",
    "angles",
    "dihedrals",
    "impropers",
    "pxx",
    "pyy",
    "pzz",
    "pxy",
    "pxz",
    "pyz",
    "fmax",
    "fnorm",
    "nbuild",
    "ndanger",
    "cella",
    "cellb",
    "cellc",
    "cellalpha",
    "cellbeta",
    "cellgamma",
];

/// Per-atom quantities usable as `x` (atom style) or `x[ID]` (both styles). The last five are
/// SPH extensions (`rho`, `e`, `cv`, `de`, `drho`).
const ATOM_VECTORS: &[&str] = &[
    "id", "mass", "type", "mol", "radius", "q", "x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz",
    "rho", "e", "cv", "de", "drho",
];

/// What the evaluator needs from the outside world. Errors are plain messages; the evaluator
/// adds the position.
pub(crate) trait Env {
    fn style(&self) -> Style;
    fn natoms(&mut self) -> usize;
    fn thermo(&mut self, name: &str) -> Result<f64, String>;
    fn var(&mut self, name: &str) -> Result<Value, String>;
    fn has_var(&self, name: &str) -> bool;
    fn reference(&mut self, kind: RefKind, id: &str, idx: &[usize]) -> Result<Value, String>;
    fn atom_value(&mut self, field: &str, id: i64) -> Result<f64, String>;
    fn atom_vector(&mut self, field: &str) -> Result<Vec<f64>, String>;
    fn group(&mut self, name: &str, args: &[&str]) -> Result<f64, String>;
    fn global_vector(&mut self, kind: RefKind, id: &str) -> Result<Vec<f64>, String>;
    fn random(&mut self, seed: f64, normal: bool) -> Result<f64, String>;
}

/// Evaluate a parsed formula.
pub(crate) fn eval(node: &Node, env: &mut dyn Env) -> Result<Value, ExprError> {
    let v = ev(node, env)?;
    Ok(v)
}

fn scalar(v: &Value) -> Option<f64> {
    match v {
        Value::Scalar(x) => Some(*x),
        Value::PerAtom(_) => None,
    }
}

/// Apply `f` element by element.
fn map2(
    a: Value,
    b: Value,
    off: usize,
    f: &dyn Fn(f64, f64) -> Result<f64, String>,
) -> Result<Value, ExprError> {
    let wrap = |r: Result<f64, String>| r.map_err(|m| ExprError { msg: m, off });
    match (a, b) {
        (Value::Scalar(x), Value::Scalar(y)) => Ok(Value::Scalar(wrap(f(x, y))?)),
        (Value::Scalar(x), Value::PerAtom(ys)) => ys
            .into_iter()
            .map(|y| wrap(f(x, y)))
            .collect::<Result<_, _>>()
            .map(Value::PerAtom),
        (Value::PerAtom(xs), Value::Scalar(y)) => xs
            .into_iter()
            .map(|x| wrap(f(x, y)))
            .collect::<Result<_, _>>()
            .map(Value::PerAtom),
        (Value::PerAtom(xs), Value::PerAtom(ys)) => {
            if xs.len() != ys.len() {
                return err(
                    off,
                    format!(
                        "per-atom arrays of different lengths ({} and {})",
                        xs.len(),
                        ys.len()
                    ),
                );
            }
            xs.into_iter()
                .zip(ys)
                .map(|(x, y)| wrap(f(x, y)))
                .collect::<Result<_, _>>()
                .map(Value::PerAtom)
        }
    }
}

fn map1(a: Value, off: usize, f: &dyn Fn(f64) -> Result<f64, String>) -> Result<Value, ExprError> {
    map2(a, Value::Scalar(0.0), off, &|x, _| f(x))
}

fn index_of(v: Value, off: usize, what: &str) -> Result<usize, ExprError> {
    match v {
        Value::Scalar(x) if x >= 1.0 && x.fract() == 0.0 && x < 1e15 => Ok(x as usize),
        Value::Scalar(x) => err(
            off,
            format!("{what} index must be a positive integer, got {x}"),
        ),
        Value::PerAtom(_) => err(off, format!("{what} index must be a single number")),
    }
}

fn ev(node: &Node, env: &mut dyn Env) -> Result<Value, ExprError> {
    let host = |off: usize| move |m: String| ExprError { msg: m, off };
    Ok(match node {
        Node::Num(x) => Value::Scalar(*x),
        Node::Neg(a) => map1(ev(a, env)?, 0, &|x| Ok(-x))?,
        Node::Not(a) => map1(ev(a, env)?, 0, &|x| Ok(b2f(x == 0.0)))?,
        Node::Bin(op, a, b, off) => {
            let x = ev(a, env)?;
            let y = ev(b, env)?;
            let op = *op;
            map2(x, y, *off, &|x, y| binary(op, x, y))?
        }
        Node::Call(f, args, off) => {
            let f = *f;
            match f {
                "ternary" => {
                    let c = ev(&args[0], env)?;
                    let a = ev(&args[1], env)?;
                    let b = ev(&args[2], env)?;
                    match (c, a, b) {
                        (Value::Scalar(c), a, b) => {
                            if c != 0.0 {
                                a
                            } else {
                                b
                            }
                        }
                        (Value::PerAtom(c), a, b) => {
                            let n = c.len();
                            let pick = |v: &Value, i: usize| match v {
                                Value::Scalar(x) => Some(*x),
                                Value::PerAtom(xs) => xs.get(i).copied(),
                            };
                            let mut out = Vec::with_capacity(n);
                            for (i, ci) in c.iter().enumerate() {
                                let v = if *ci != 0.0 { pick(&a, i) } else { pick(&b, i) };
                                match v {
                                    Some(v) => out.push(v),
                                    None => {
                                        return err(
                                            *off,
                                            "per-atom arrays of different lengths in ternary()",
                                        )
                                    }
                                }
                            }
                            Value::PerAtom(out)
                        }
                    }
                }
                "random" | "normal" => {
                    let lo = ev(&args[0], env)?;
                    let hi = ev(&args[1], env)?;
                    let seed = ev(&args[2], env)?;
                    let (Some(lo), Some(hi), Some(seed)) =
                        (scalar(&lo), scalar(&hi), scalar(&seed))
                    else {
                        return err(*off, format!("{f}() arguments must be single numbers"));
                    };
                    if seed <= 0.0 {
                        return err(*off, format!("{f}() seed must be a positive integer"));
                    }
                    let normal = f == "normal";
                    let n = if env.style() == Style::Atom {
                        Some(env.natoms())
                    } else {
                        None
                    };
                    let one = |env: &mut dyn Env| -> Result<f64, ExprError> {
                        let u = env.random(seed, normal).map_err(host(*off))?;
                        Ok(if normal {
                            lo + hi * u
                        } else {
                            lo + (hi - lo) * u
                        })
                    };
                    match n {
                        None => Value::Scalar(one(env)?),
                        Some(n) => {
                            Value::PerAtom((0..n).map(|_| one(env)).collect::<Result<_, _>>()?)
                        }
                    }
                }
                "stagger" | "logfreq" | "stride" => {
                    let mut a = [0.0; 3];
                    for (k, n) in args.iter().enumerate() {
                        a[k] = scalar(&ev(n, env)?).ok_or_else(|| ExprError {
                            msg: format!("{f}() arguments must be single numbers"),
                            off: *off,
                        })?;
                    }
                    let step = env.thermo("step").map_err(host(*off))?;
                    Value::Scalar(timestep_fn(f, step, a).map_err(host(*off))?)
                }
                _ if args.len() == 1 => {
                    let x = ev(&args[0], env)?;
                    map1(x, *off, &|x| math1(f, x))?
                }
                _ => {
                    let x = ev(&args[0], env)?;
                    let y = ev(&args[1], env)?;
                    map2(x, y, *off, &|x, y| {
                        Ok(match f {
                            "atan2" => x.atan2(y),
                            "min" => x.min(y),
                            _ => x.max(y),
                        })
                    })?
                }
            }
        }
        Node::Group(name, args, off) => {
            let a: Vec<&str> = args.iter().map(String::as_str).collect();
            Value::Scalar(env.group(name, &a).map_err(host(*off))?)
        }
        Node::Reduce(f, kind, id, off) => {
            let v = env.global_vector(*kind, id).map_err(host(*off))?;
            Value::Scalar(reduce(f, &v).map_err(host(*off))?)
        }
        Node::Name(name, off) => name_value(name, *off, env)?,
        Node::AtomValue(field, idx, off) => {
            if !ATOM_VECTORS.contains(&field.as_str()) {
                return err(*off, format!("unknown atom value '{field}[]'"));
            }
            let i = index_of(ev(idx, env)?, *off, "atom ID")?;
            Value::Scalar(env.atom_value(field, i as i64).map_err(host(*off))?)
        }
        Node::Var(name, off) => env.var(name).map_err(host(*off))?,
        Node::Ref(kind, id, idx, off) => {
            let mut ii = Vec::new();
            for n in idx {
                ii.push(index_of(ev(n, env)?, *off, "reference")?);
            }
            env.reference(*kind, id, &ii).map_err(host(*off))?
        }
    })
}

fn name_value(name: &str, off: usize, env: &mut dyn Env) -> Result<Value, ExprError> {
    let c = match name {
        "PI" => Some(std::f64::consts::PI),
        "version" => Some(20140101.0),
        "on" | "true" | "yes" => Some(1.0),
        "off" | "false" | "no" => Some(0.0),
        _ => None,
    };
    if let Some(c) = c {
        return Ok(Value::Scalar(c));
    }
    if THERMO_KEYWORDS.contains(&name) {
        return env
            .thermo(name)
            .map(Value::Scalar)
            .map_err(|m| ExprError { msg: m, off });
    }
    let is_atom_vec = ATOM_VECTORS.contains(&name);
    if is_atom_vec && env.style() == Style::Atom {
        return env
            .atom_vector(name)
            .map(Value::PerAtom)
            .map_err(|m| ExprError { msg: m, off });
    }
    if env.has_var(name) {
        return env.var(name).map_err(|m| ExprError { msg: m, off });
    }
    if is_atom_vec {
        return err(
            off,
            format!(
                "per-atom value '{name}' in an equal-style formula (use {name}[ID] for one atom)"
            ),
        );
    }
    err(
        off,
        format!("unknown name '{name}' in formula (not a thermo keyword, constant or variable)"),
    )
}
