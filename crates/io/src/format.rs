//! C `printf` number formats used by LAMMPS output: `%g` (with any precision) and `%e`.
//!
//! Rust's `{:e}` formatting is correctly rounded (ties to even on the exact binary value),
//! like glibc's `printf` in the default rounding mode, so the digits come from it and only
//! the layout rules of C are applied here.

use std::fmt::Write as _;

/// Appends `value` formatted like C's `%.{precision}g` to `out`.
///
/// Rules (C11 7.21.6.1): `P = precision` (0 counts as 1). Let `X` be the decimal exponent
/// of the value rounded to `P` significant digits. If `P > X >= -4` the fixed form with
/// `P - 1 - X` decimals is used, otherwise the exponent form with `P - 1` decimals. Trailing
/// zeros of the fraction, and then a trailing point, are removed. The exponent has a sign
/// and at least two digits. Non-finite values print as `inf`, `-inf`, `nan`, `-nan`.
pub fn write_g(out: &mut String, value: f64, precision: usize) {
    if !value.is_finite() {
        out.push_str(match (value.is_nan(), value.is_sign_negative()) {
            (true, false) => "nan",
            (true, true) => "-nan",
            (false, false) => "inf",
            (false, true) => "-inf",
        });
        return;
    }
    let p = precision.max(1);
    // Round to p significant digits once; the exponent of that result decides the form.
    let mut buf = String::with_capacity(32);
    let _ = write!(buf, "{:.*e}", p - 1, value);
    let (mantissa, exp) = buf
        .split_once('e')
        .expect("Rust {:e} always has an exponent");
    let x: i32 = exp.parse().expect("Rust {:e} exponent is an integer");
    if x < -4 || x >= p as i32 {
        out.push_str(strip_fraction_zeros(mantissa));
        out.push('e');
        out.push(if x < 0 { '-' } else { '+' });
        let _ = write!(out, "{:02}", x.unsigned_abs());
    } else {
        let decimals = (p as i32 - 1 - x) as usize;
        let start = out.len();
        let _ = write!(out, "{:.*}", decimals, value);
        let stripped_len = strip_fraction_zeros(&out[start..]).len();
        out.truncate(start + stripped_len);
    }
}

/// `value` formatted like C's `%g` (6 significant digits).
pub fn fmt_g(value: f64) -> String {
    fmt_g_prec(value, 6)
}

/// `value` formatted like C's `%.{precision}g`.
pub fn fmt_g_prec(value: f64, precision: usize) -> String {
    let mut s = String::new();
    write_g(&mut s, value, precision);
    s
}

/// Appends `value` formatted like C's `%.{precision}e` (e.g. `1.0000000000000000e+00`).
pub fn write_e(out: &mut String, value: f64, precision: usize) {
    if !value.is_finite() {
        write_g(out, value, 1);
        return;
    }
    let mut buf = String::with_capacity(32);
    let _ = write!(buf, "{:.*e}", precision, value);
    let (mantissa, exp) = buf
        .split_once('e')
        .expect("Rust {:e} always has an exponent");
    let x: i32 = exp.parse().expect("Rust {:e} exponent is an integer");
    out.push_str(mantissa);
    out.push('e');
    out.push(if x < 0 { '-' } else { '+' });
    let _ = write!(out, "{:02}", x.unsigned_abs());
}

/// Removes trailing zeros after a decimal point, then the point itself.
fn strip_fraction_zeros(s: &str) -> &str {
    if !s.contains('.') {
        return s;
    }
    let s = s.trim_end_matches('0');
    s.strip_suffix('.').unwrap_or(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Expected strings worked out by hand from the C rules (and agreeing with glibc).
    #[test]
    fn g_default_precision() {
        let cases: &[(f64, &str)] = &[
            (0.0, "0"),
            (-0.0, "-0"),
            (1.0, "1"),
            (-2.5, "-2.5"),
            (0.1, "0.1"),
            (1.0 / 3.0, "0.333333"),
            (2.0 / 3.0, "0.666667"),
            (100000.0, "100000"),
            (999999.0, "999999"),
            (999999.5, "1e+06"), // rounds up to 7 digits -> X = 6 -> exponent form
            (1000000.0, "1e+06"),
            (1234567.0, "1.23457e+06"),
            (123456.5, "123456"), // exact tie, round half to even
            (0.0001, "0.0001"),
            (0.00012345678, "0.000123457"),
            (0.00001, "1e-05"),
            (0.000099999996, "0.0001"), // rounds to 1.00000e-04 -> X = -4 -> fixed
            (1.5e-10, "1.5e-10"),
            (6.02214076e23, "6.02214e+23"),
            (1e100, "1e+100"),
            (-1.0e-300, "-1e-300"),
            (5e-324, "4.94066e-324"),
            (0.5, "0.5"),
            (12.0, "12"),
            (1.25e-3, "0.00125"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
            (f64::NAN, "nan"),
        ];
        for &(v, want) in cases {
            assert_eq!(fmt_g(v), want, "value {v:e}");
        }
    }

    #[test]
    fn g_other_precisions() {
        assert_eq!(fmt_g_prec(0.1, 17), "0.10000000000000001");
        assert_eq!(fmt_g_prec(1.0 / 3.0, 15), "0.333333333333333");
        assert_eq!(fmt_g_prec(123.456, 2), "1.2e+02");
        assert_eq!(fmt_g_prec(123.456, 3), "123");
        assert_eq!(fmt_g_prec(0.5, 0), "0.5"); // precision 0 counts as 1
        assert_eq!(fmt_g_prec(1.5, 0), "2"); // tie to even
        assert_eq!(fmt_g_prec(2.5, 1), "2");
        assert_eq!(fmt_g_prec(9.5, 1), "1e+01");
        assert_eq!(fmt_g_prec(3.0e-5, 10), "3e-05");
        assert_eq!(fmt_g_prec(1e15, 15), "1e+15");
        assert_eq!(fmt_g_prec(1e14, 15), "100000000000000");
    }

    #[test]
    fn e_format() {
        let mut s = String::new();
        write_e(&mut s, 1.0, 16);
        assert_eq!(s, "1.0000000000000000e+00");
        s.clear();
        write_e(&mut s, -0.00125, 3);
        assert_eq!(s, "-1.250e-03");
        s.clear();
        write_e(&mut s, 1e200, 1);
        assert_eq!(s, "1.0e+200");
    }
}
