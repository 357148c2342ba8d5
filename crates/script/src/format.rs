//! A C `printf`-compatible formatter for one double: `%e %E %f %F %g %G` (and `%d %i`, which
//! truncate toward zero like a C cast), with the flags `- + space 0 #`, a width and a
//! precision. The digits come from Rust's exact float-to-decimal conversion, which rounds the
//! exact binary value half-to-even like glibc; the layout rules are C's.

/// One parsed conversion specification.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Spec {
    minus: bool,
    plus: bool,
    space: bool,
    zero: bool,
    alt: bool,
    width: usize,
    prec: Option<usize>,
    conv: char,
}

/// `%.15g`: how LAMMPS turns an equal-style value into text for `${name}` and `v_name`.
pub fn g15(x: f64) -> String {
    conv(&spec_g(15), x)
}

/// `%.20g`: how LAMMPS turns an immediate `$(expr)` value into text.
pub fn g20(x: f64) -> String {
    conv(&spec_g(20), x)
}

fn spec_g(p: usize) -> Spec {
    Spec {
        prec: Some(p),
        conv: 'g',
        ..Spec::default()
    }
}

/// Format `x` with a C format string holding exactly one numeric conversion, such as
/// `%.3f`, `%10.4g`, `%-8.2e`, `%d` or `x = %g m`; `%%` stands for a percent sign.
///
/// Returns a message (no location) when the format is not of that form.
pub fn format_f64(fmt: &str, x: f64) -> Result<String, String> {
    let mut out = String::new();
    let mut found = false;
    let mut it = fmt.char_indices().peekable();
    while let Some((i, c)) = it.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        if let Some(&(_, '%')) = it.peek() {
            it.next();
            out.push('%');
            continue;
        }
        let mut s = Spec::default();
        // flags
        while let Some(&(_, f)) = it.peek() {
            match f {
                '-' => s.minus = true,
                '+' => s.plus = true,
                ' ' => s.space = true,
                '0' => s.zero = true,
                '#' => s.alt = true,
                _ => break,
            }
            it.next();
        }
        let mut width = String::new();
        while let Some(&(_, d)) = it.peek() {
            if !d.is_ascii_digit() {
                break;
            }
            width.push(d);
            it.next();
        }
        if !width.is_empty() {
            s.width = width
                .parse()
                .ok()
                .filter(|w| *w <= 1000)
                .ok_or_else(|| format!("width too large in format '{fmt}'"))?;
        }
        if let Some(&(_, '.')) = it.peek() {
            it.next();
            let mut p = String::new();
            while let Some(&(_, d)) = it.peek() {
                if !d.is_ascii_digit() {
                    break;
                }
                p.push(d);
                it.next();
            }
            let p: usize = if p.is_empty() {
                0
            } else {
                p.parse()
                    .ok()
                    .filter(|p| *p <= 1000)
                    .ok_or_else(|| format!("precision too large in format '{fmt}'"))?
            };
            s.prec = Some(p);
        }
        // length modifiers are accepted and ignored (everything is a double here)
        while let Some(&(_, m)) = it.peek() {
            if matches!(m, 'l' | 'h' | 'L' | 'j' | 'z' | 't') {
                it.next();
            } else {
                break;
            }
        }
        let Some((_, cv)) = it.next() else {
            return Err(format!(
                "incomplete conversion at the end of format '{fmt}'"
            ));
        };
        if !matches!(cv, 'e' | 'E' | 'f' | 'F' | 'g' | 'G' | 'd' | 'i') {
            return Err(format!(
                "unsupported conversion '%{cv}' in format '{fmt}' (use one of %e %f %g %d)"
            ));
        }
        if found {
            return Err(format!(
                "format '{fmt}' has more than one conversion (at character {})",
                i + 1
            ));
        }
        found = true;
        s.conv = cv;
        out.push_str(&conv(&s, x));
    }
    if !found {
        return Err(format!("format '{fmt}' has no conversion such as %g"));
    }
    Ok(out)
}

/// Apply one conversion to `x`.
fn conv(s: &Spec, x: f64) -> String {
    let upper = s.conv.is_ascii_uppercase();
    let neg = x.is_sign_negative();
    let body = if x.is_nan() {
        "nan".to_string()
    } else if x.is_infinite() {
        "inf".to_string()
    } else {
        let a = x.abs();
        match s.conv.to_ascii_lowercase() {
            'e' => exp_form(a, s.prec.unwrap_or(6), s.alt),
            'f' => fixed_form(a, s.prec.unwrap_or(6), s.alt),
            'g' => general_form(a, s.prec.unwrap_or(6), s.alt),
            _ => int_form(x, s.prec),
        }
    };
    let body = if upper { body.to_uppercase() } else { body };
    // integer conversions carry their own sign handling (x truncated may be -0 -> "0")
    let is_int = matches!(s.conv, 'd' | 'i');
    let sign = if is_int {
        if x.is_finite() && x.trunc() < 0.0 {
            "-"
        } else if s.plus {
            "+"
        } else if s.space {
            " "
        } else {
            ""
        }
    } else if neg {
        "-"
    } else if s.plus {
        "+"
    } else if s.space {
        " "
    } else {
        ""
    };
    let len = sign.len() + body.chars().count();
    if len >= s.width {
        return format!("{sign}{body}");
    }
    let pad = s.width - len;
    if s.minus {
        format!("{sign}{body}{}", " ".repeat(pad))
    } else if s.zero && x.is_finite() && !(is_int && s.prec.is_some()) {
        format!("{sign}{}{body}", "0".repeat(pad))
    } else {
        format!("{}{sign}{body}", " ".repeat(pad))
    }
}

/// Split Rust's `{:.*e}` output into mantissa text and exponent.
fn rust_exp(a: f64, p: usize) -> (String, i32) {
    let s = format!("{:.*e}", p, a);
    let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
    (m.to_string(), e.parse().unwrap_or(0))
}

/// `%e` of a non-negative finite value: `d.ddde+XX`.
fn exp_form(a: f64, p: usize, alt: bool) -> String {
    let (mut m, e) = rust_exp(a, p);
    if p == 0 && alt {
        m.push('.');
    }
    let sign = if e < 0 { '-' } else { '+' };
    format!("{m}e{sign}{:02}", e.unsigned_abs())
}

/// `%f` of a non-negative finite value.
fn fixed_form(a: f64, p: usize, alt: bool) -> String {
    let mut s = format!("{:.*}", p, a);
    if p == 0 && alt {
        s.push('.');
    }
    s
}

/// `%g` of a non-negative finite value (C99 7.19.6.1).
fn general_form(a: f64, p: usize, alt: bool) -> String {
    let p = if p == 0 { 1 } else { p };
    let x = if a == 0.0 { 0 } else { rust_exp(a, p - 1).1 };
    let mut s = if x < p as i32 && x >= -4 {
        fixed_form(a, (p as i32 - 1 - x) as usize, alt)
    } else {
        exp_form(a, p - 1, alt)
    };
    if !alt {
        let (mant, exp) = match s.find('e') {
            Some(i) => (s[..i].to_string(), s[i..].to_string()),
            None => (s.clone(), String::new()),
        };
        let mant = if mant.contains('.') {
            mant.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            mant
        };
        s = mant + &exp;
    }
    s
}

/// `%d` of a double: truncation toward zero, saturating; the precision is a minimum digit count.
fn int_form(x: f64, prec: Option<usize>) -> String {
    if !x.is_finite() {
        return if x.is_nan() { "nan" } else { "inf" }.to_string();
    }
    let t = x.trunc();
    let mag = if t.abs() >= 9.2e18 {
        // beyond i64: print the integral value exactly
        format!("{:.0}", t.abs())
    } else {
        (t.abs() as i64).to_string()
    };
    match prec {
        Some(0) if t == 0.0 => String::new(),
        Some(p) if mag.len() < p => format!("{}{mag}", "0".repeat(p - mag.len())),
        _ => mag,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(fmt: &str, x: f64) -> String {
        format_f64(fmt, x).unwrap()
    }

    // Expected strings reasoned out from the C standard's rules for printf.
    #[test]
    fn g_basics() {
        assert_eq!(g15(0.1), "0.1");
        assert_eq!(g15(1.0 / 3.0), "0.333333333333333");
        assert_eq!(g15(100.0), "100");
        assert_eq!(g15(1e15), "1e+15");
        assert_eq!(g15(123456789012345.0), "123456789012345");
        assert_eq!(g15(1e-5), "1e-05");
        assert_eq!(g15(0.0001), "0.0001");
        assert_eq!(g15(-2.5), "-2.5");
        assert_eq!(g15(0.0), "0");
        assert_eq!(g15(-0.0), "-0");
        assert_eq!(g15(6521.0), "6521");
        assert_eq!(g15(1.0 / 121.0), "0.00826446280991736");
        assert_eq!(g20(0.1), "0.10000000000000000555");
        assert_eq!(g20(6521.0), "6521");
        assert_eq!(g20(1e21), "1e+21");
        assert_eq!(g20(1e20), "1e+20");
        assert_eq!(g20(1e19), "10000000000000000000");
        assert_eq!(g15(f64::INFINITY), "inf");
        assert_eq!(g15(f64::NEG_INFINITY), "-inf");
        assert_eq!(g15(f64::NAN), "nan");
        assert_eq!(g15(-f64::NAN), "-nan");
        assert_eq!(f("%g", 1e-300), "1e-300");
        assert_eq!(f("%g", 123456.0), "123456");
        assert_eq!(f("%g", 1234567.0), "1.23457e+06");
        assert_eq!(f("%g", 0.00001234), "1.234e-05");
        assert_eq!(f("%g", 999999.5), "1e+06");
        assert_eq!(f("%.0g", 2.5), "2");
        assert_eq!(f("%.1g", 0.05), "0.05");
        assert_eq!(f("%#g", 1.0), "1.00000");
        assert_eq!(f("%#.3g", 100.0), "100.");
        assert_eq!(f("%G", 1e-10), "1E-10");
    }

    #[test]
    fn e_and_f() {
        assert_eq!(f("%e", 0.0), "0.000000e+00");
        assert_eq!(f("%e", 12345.678), "1.234568e+04");
        assert_eq!(f("%.2e", 1.125), "1.12e+00"); // exact tie, rounds to even
        assert_eq!(f("%.3E", -0.00012345), "-1.234E-04");
        assert_eq!(f("%.0e", 5.0), "5e+00");
        assert_eq!(f("%#.0e", 5.0), "5.e+00");
        assert_eq!(f("%e", 1e100), "1.000000e+100");
        assert_eq!(f("%f", 3.0), "3.000000");
        assert_eq!(f("%.3f", 2.0 / 3.0), "0.667");
        assert_eq!(f("%.2f", 0.125), "0.12");
        assert_eq!(f("%.2f", 0.375), "0.38");
        assert_eq!(f("%.0f", 0.5), "0");
        assert_eq!(f("%.0f", 1.5), "2");
        assert_eq!(f("%#.0f", 3.0), "3.");
        assert_eq!(f("%.1f", -0.04), "-0.0");
        assert_eq!(f("%F", f64::INFINITY), "INF");
        assert_eq!(f("%f", 1e20), "100000000000000000000.000000");
    }

    #[test]
    fn width_and_flags() {
        assert_eq!(f("%10.4g", 1.23456789), "     1.235");
        assert_eq!(f("%-10.4g|", 1.23456789), "1.235     |");
        assert_eq!(f("%010.3f", -1.23456), "-00001.235");
        assert_eq!(f("%+.2f", 1.0), "+1.00");
        assert_eq!(f("% .2f", 1.0), " 1.00");
        assert_eq!(f("%+ .1f", 1.0), "+1.0");
        assert_eq!(f("%08.2e", 1.0), "1.00e+00");
        assert_eq!(f("%012.2e", -1.0), "-0001.00e+00");
        assert_eq!(f("%6g", f64::INFINITY), "   inf");
        assert_eq!(f("%06g", f64::INFINITY), "   inf");
        assert_eq!(f("x=%.3f m", 1.5), "x=1.500 m");
        assert_eq!(f("%.1f%%", 50.0), "50.0%");
        assert_eq!(f("%lf", 1.0), "1.000000");
    }

    #[test]
    fn integers() {
        assert_eq!(f("%d", 3.9), "3");
        assert_eq!(f("%d", -3.9), "-3");
        assert_eq!(f("%d", -0.5), "0");
        assert_eq!(f("%5d", 42.0), "   42");
        assert_eq!(f("%-5d|", 42.0), "42   |");
        assert_eq!(f("%05d", -42.0), "-0042");
        assert_eq!(f("%.3d", 7.0), "007");
        assert_eq!(f("%+d", 7.0), "+7");
        assert_eq!(f("%i", 1e6), "1000000");
    }

    #[test]
    fn bad_formats() {
        assert_eq!(
            format_f64("abc", 1.0).unwrap_err(),
            "format 'abc' has no conversion such as %g"
        );
        assert_eq!(
            format_f64("%g %g", 1.0).unwrap_err(),
            "format '%g %g' has more than one conversion (at character 4)"
        );
        assert_eq!(
            format_f64("%s", 1.0).unwrap_err(),
            "unsupported conversion '%s' in format '%s' (use one of %e %f %g %d)"
        );
        assert_eq!(
            format_f64("%.3", 1.0).unwrap_err(),
            "incomplete conversion at the end of format '%.3'"
        );
        assert!(format_f64("%99999999999999999999999f", 1.0).is_err());
    }
}
