//! The numbers behind operators and functions: arithmetic and comparisons, math functions,
//! reductions of global vectors and the timestep functions.

use super::Op;

pub(super) fn b2f(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// LAMMPS rounds half up: `x - floor(x) >= 0.5` goes to `ceil(x)`.
fn lmp_round(x: f64) -> f64 {
    if x - x.floor() >= 0.5 {
        x.ceil()
    } else {
        x.floor()
    }
}

pub(super) fn binary(op: Op, x: f64, y: f64) -> Result<f64, String> {
    Ok(match op {
        Op::Add => x + y,
        Op::Sub => x - y,
        Op::Mul => x * y,
        Op::Div => {
            if y == 0.0 {
                return Err("division by zero".into());
            }
            x / y
        }
        Op::Mod => {
            if y == 0.0 {
                return Err("modulo by zero".into());
            }
            x % y
        }
        Op::Pow => {
            if y == 0.0 {
                1.0
            } else if x == 0.0 && y < 0.0 {
                return Err("zero raised to a negative power".into());
            } else {
                x.powf(y)
            }
        }
        Op::Eq => b2f(x == y),
        Op::Ne => b2f(x != y),
        Op::Lt => b2f(x < y),
        Op::Le => b2f(x <= y),
        Op::Gt => b2f(x > y),
        Op::Ge => b2f(x >= y),
        Op::And => b2f(x != 0.0 && y != 0.0),
        Op::Or => b2f(x != 0.0 || y != 0.0),
        Op::Xor => b2f((x != 0.0) != (y != 0.0)),
    })
}

pub(super) fn math1(f: &str, x: f64) -> Result<f64, String> {
    Ok(match f {
        "sqrt" => {
            if x < 0.0 {
                return Err("sqrt() of a negative value".into());
            }
            x.sqrt()
        }
        "exp" => x.exp(),
        "ln" | "log" => {
            if x <= 0.0 {
                return Err(format!("{f}() of zero or a negative value"));
            }
            if f == "ln" {
                x.ln()
            } else {
                x.log10()
            }
        }
        "abs" => x.abs(),
        "sin" => x.sin(),
        "cos" => x.cos(),
        "tan" => x.tan(),
        "asin" | "acos" => {
            if !(-1.0..=1.0).contains(&x) {
                return Err(format!("{f}() of a value outside [-1, 1]"));
            }
            if f == "asin" {
                x.asin()
            } else {
                x.acos()
            }
        }
        "atan" => x.atan(),
        "ceil" => x.ceil(),
        "floor" => x.floor(),
        "round" => lmp_round(x),
        "sign" => {
            if x >= 0.0 {
                1.0
            } else {
                -1.0
            }
        }
        _ => return Err(format!("unknown function '{f}()'")),
    })
}

pub(super) fn reduce(f: &str, v: &[f64]) -> Result<f64, String> {
    if v.is_empty() && f != "sum" {
        return Err(format!("{f}() of an empty vector"));
    }
    Ok(match f {
        "sum" => v.iter().sum(),
        "min" => v.iter().copied().fold(f64::INFINITY, f64::min),
        "max" => v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        "ave" => v.iter().sum::<f64>() / v.len() as f64,
        "trap" => {
            let s: f64 = v.iter().sum();
            s - 0.5 * (v[0] + v[v.len() - 1])
        }
        _ => {
            // slope of a least-squares line through (i, v[i])
            let n = v.len() as f64;
            if v.len() < 2 {
                return Err("slope() needs at least 2 values".into());
            }
            let (mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0);
            for (i, y) in v.iter().enumerate() {
                let x = i as f64;
                sx += x;
                sy += y;
                sxx += x * x;
                sxy += x * y;
            }
            (n * sxy - sx * sy) / (n * sxx - sx * sx)
        }
    })
}

/// `stagger(x,y)`, `logfreq(x,y,z)`, `stride(x,y,z)`: next output timestep rules of LAMMPS.
pub(super) fn timestep_fn(f: &str, step: f64, a: [f64; 3]) -> Result<f64, String> {
    let s = step as i64;
    let (x, y, z) = (a[0] as i64, a[1] as i64, a[2] as i64);
    match f {
        "stagger" => {
            if x <= 0 || y <= 0 || y >= x {
                return Err("stagger(x,y) needs 0 < y < x".into());
            }
            let lower = s / x * x;
            Ok((if s - lower < y { lower + y } else { lower + x }) as f64)
        }
        "logfreq" => {
            if x <= 0 || y <= 0 || z <= 0 || y >= z {
                return Err("logfreq(x,y,z) needs x, y, z > 0 and y < z".into());
            }
            if s < x {
                return Ok(x as f64);
            }
            let mut lower = x;
            while s >= z.saturating_mul(lower) && lower < i64::MAX / z {
                lower *= z;
            }
            let m = s / lower;
            Ok((if m < y { (m + 1) * lower } else { lower * z }) as f64)
        }
        _ => {
            if x < 0 || y < 0 || z <= 0 || x > y {
                return Err("stride(x,y,z) needs 0 <= x <= y and z > 0".into());
            }
            if s < x {
                return Ok(x as f64);
            }
            if s < y {
                let v = x + (s - x) / z * z + z;
                return Ok(if v > y { 9.0e18 } else { v as f64 });
            }
            Ok(9.0e18)
        }
    }
}
