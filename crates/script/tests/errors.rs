//! Bad input: each error's exact message and line:col.

mod common;
use common::{fail, interp, Mock};

#[test]
fn bad_inputs() {
    let cases: &[(&str, &str)] = &[
        ("pair_stile sph", "1:1: unknown command 'pair_stile'"),
        ("units si\n  fix 1 all print x", "2:19: fix: expected an integer for N, found 'x'"),
        ("print \"${nope}\"", "1:8: substitution of undefined variable 'nope'"),
        ("lattice sq ${nope}", "1:12: substitution of undefined variable 'nope'"),
        ("lattice sq $", "1:12: '$' at the end of the line must be followed by a variable name"),
        ("lattice sq ${abc", "1:12: '${' without a closing '}'"),
        ("lattice sq $(1+(2)", "1:12: '$(' without a closing ')'"),
        ("lattice sq $(1/0)", "1:15: division by zero"),
        ("lattice sq $(5%0)", "1:15: modulo by zero"),
        ("lattice sq $(foo(2))", "1:14: unknown function 'foo()'"),
        ("lattice sq $(atan2(1))", "1:14: atan2() takes 2 arguments, got 1"),
        ("lattice sq $(sqrt(1,2))", "1:14: sqrt() takes 1 argument, got 2"),
        ("lattice sq $(sqrt(-1))", "1:14: sqrt() of a negative value"),
        ("lattice sq $(ln(0))", "1:14: ln() of zero or a negative value"),
        ("lattice sq $((1+2)", "1:12: '$(' without a closing ')'"),
        ("variable a equal (1+2\nlattice sq ${a}", "2:12: in variable 'a' = '(1+2' at character 1: unbalanced parentheses: '(' without ')'"),
        ("lattice sq $(v_q+1)", "1:14: undefined variable 'q'"),
        ("lattice sq $(1.2.3)", "1:14: invalid number '1.2.3'"),
        ("lattice sq $(2*)", "1:16: formula ends where a value was expected"),
        ("lattice sq $(2 3)", "1:16: unexpected '3' in formula"),
        ("lattice sq $(zork)", "1:14: unknown name 'zork' in formula (not a thermo keyword, constant or variable)"),
        ("lattice sq $(x)", "1:14: per-atom value 'x' in an equal-style formula (use x[ID] for one atom)"),
        ("lattice sq $(1:%s)", "1:16: unsupported conversion '%s' in format '%s' (use one of %e %f %g %d)"),
        ("print 'abc", "1:7: unbalanced quotes: this single quote is never closed"),
        ("print \"abc", "1:7: unbalanced quotes: this double quote is never closed"),
        ("print \"\"\"abc\nxyz", "1:7: unbalanced quotes: this triple quote is never closed"),
        ("print \"a\"b", "1:10: a closing quote must be followed by a blank or the end of the line"),
        ("variable a equal 1 + 2", "1:20: variable equal: expected 1 value, found 3 (put a formula with spaces in quotes)"),
        ("variable a", "1:1: variable: expected a name and a style (variable NAME STYLE ARGS...)"),
        ("variable a-b equal 1", "1:10: variable name 'a-b' must have only letters, digits or underscores"),
        ("variable a bogus 1", "1:12: unknown variable style 'bogus'"),
        ("variable a index 1\nvariable a equal 2", "2:10: cannot redefine index variable 'a' as equal style"),
        ("variable a file x.txt", "1:12: valid LAMMPS command we do not support: variable file"),
        ("variable a loop 0", "1:17: variable loop: empty loop 1..0"),
        ("variable a loop x", "1:17: variable loop: expected an integer, found 'x'"),
        ("variable a equal 1\nvariable f format a %q", "2:21: unsupported conversion '%q' in format '%q' (use one of %e %f %g %d)"),
        ("variable a equal v_b\nvariable b equal v_a+1\nprint ${a}", "3:7: in variable 'a' = 'v_b' at character 1: in variable 'b' = 'v_a+1' at character 1: variable 'a' refers to itself (a -> b -> a)"),
        ("variable a equal 1\nnext a", "2:6: next: variable 'a' is equal style (only index and loop variables can advance)"),
        ("next zz", "1:6: next: undefined variable 'zz'"),
        ("include /nonexistent/dir/file.lmp", "1:9: include: cannot open file '/nonexistent/dir/file.lmp': No such file or directory (os error 2)"),
        ("if \"1 > 0\" \"print x\"", "1:12: if: expected 'then' after the condition"),
        ("if", "1:1: if: expected a condition (if COND then CMD ...)"),
        ("if \"2d < 3\" then \"print x\"", "1:8: if: strings can only be compared with == or != (here '2d' and '3'); use $(...) for arithmetic"),
        ("if \"(1 > 0\" then \"print x\"", "1:5: if: unbalanced parentheses: '(' without ')'"),
        ("if \"1 > 0\" then \"bogus_cmd 1\"", "1:18: unknown command 'bogus_cmd'"),
        ("echo loud", "1:6: echo: expected none, screen, log or both, found 'loud'"),
        ("quit x", "1:6: quit: expected an integer for exit status, found 'x'"),
        ("quit 1 2", "1:8: quit: expected 0 to 1 arguments, found 2"),
        ("include", "1:1: include: expected 1 argument, found 0"),
        ("print x bogus 1", "1:9: print: unknown keyword 'bogus' (expected file, append, screen or universe)"),
        ("print x screen maybe", "1:16: print: expected yes or no after 'screen', found 'maybe'"),
        ("log a b", "1:7: log: expected 'append' or nothing after the file name"),
        ("timestep abc", "1:10: timestep: expected a number for timestep, found 'abc'"),
        ("variable s string abc\nvariable y equal v_s*2\nprint ${y}", "3:7: in variable 'y' = 'v_s*2' at character 1: variable 's' has the non-numeric value 'abc'"),
        ("lattice sq $(\"1\")", "1:14: unexpected '\"' where a value was expected"),
        ("lattice sq $(c_nope)", "1:14: compute 'nope' does not exist"),
        ("lattice sq $(count(all,a,b))", "1:14: count() takes 1 or 2 arguments, got 3"),
        ("lattice sq $(0^-1)", "1:15: zero raised to a negative power"),
        ("lattice sq $(sum(v_x))", "1:14: sum() takes one c_ID or f_ID argument (a global vector)"),
    ];
    let mut bad = Vec::new();
    for (src, want) in cases {
        let got = fail(src);
        if &got != want {
            bad.push(format!("script {src:?}\n  want {want}\n  got  {got}"));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
    assert!(cases.len() >= 25);
}

#[test]
fn unbalanced_closing_paren_in_formula() {
    let (mut i, _) = interp();
    let e = i.evaluate("1+2)", &mut Mock::new()).unwrap_err();
    assert_eq!(
        e.message,
        "in formula '1+2)' at character 4: unbalanced parentheses: ')' without '('"
    );
    let e = i.evaluate("", &mut Mock::new()).unwrap_err();
    assert_eq!(e.message, "in formula '' at character 1: empty formula");
    let e = i.evaluate("((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((1", &mut Mock::new()).unwrap_err();
    assert!(
        e.message.ends_with("formula nested too deeply"),
        "{}",
        e.message
    );
}

/// Random inputs never panic: neither the interpreter nor the formula evaluator.
#[test]
fn random_inputs_never_panic() {
    let alphabet: Vec<char> = "abcxyz_v_c_f_019.e+-*/^%()[]{}<>=!&|,:#$\"' \t\n&%gdé€"
        .chars()
        .collect();
    let pieces = [
        "${",
        "$(",
        "\"\"\"",
        "v_a",
        "c_rg[",
        "count(",
        "if ",
        " then ",
        "else",
        "jump SELF l",
        "label l",
        "next a",
        "variable a equal ",
        "variable a index 1 2",
        "print ",
        "&\n",
        "quit",
        "include ",
        "ternary(",
        "sqrt(",
        ":%",
        "x[",
        "1e",
        "y<",
        "min(",
        "sum(c_rg)",
        "loop 3",
    ];
    let mut state: u64 = 0x1234_5678_9abc_def0;
    let mut rnd = move |n: usize| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state % n as u64) as usize
    };
    for _ in 0..3000 {
        let mut s = String::new();
        for _ in 0..rnd(40) {
            if rnd(3) == 0 {
                s.push_str(pieces[rnd(pieces.len())]);
            } else {
                s.push(alphabet[rnd(alphabet.len())]);
            }
        }
        let (mut i, _) = interp();
        let mut m = Mock::new();
        // avoid endless `jump SELF` loops: the script may loop; cap by running a copy
        // without labels when it contains jump
        let script = if s.contains("jump") {
            s.replace("jump", "jmp")
        } else {
            s.clone()
        };
        let _ = i.run_str("fuzz", &script, &mut m);
        let _ = i.evaluate(&s, &mut m);
        let _ = i.compile(&s);
        let _ = i.substitute(&s, &mut m);
        let _ = lmp_script::format_f64(&s, 1.5);
        if let Ok(e) = i.compile(&s) {
            let _ = i.eval_expr_atom(&e, &mut m);
        }
    }
}
