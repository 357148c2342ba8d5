//! Behaviour of the interpreter on the idioms of the reference examples.

mod common;
use common::{eval, fail, interp, run, Mock};
use lmp_script::{Exit, Interpreter, Location, Style, VarStyle};

fn tmpdir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("lmp-script-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn immediate_in_definition_and_bare_names() {
    let (mut i, buf) = interp();
    let mut m = Mock::new();
    i.set_index_variable("nx", &["121"]).unwrap();
    i.run_str(
        "in.t",
        "variable Lx equal 1.0\nvariable dx equal $(Lx)/$(nx)\nvariable xlow equal 3*(dx)\nprint \"${dx} ${xlow}\"",
        &mut m,
    )
    .unwrap();
    assert_eq!(buf.contents(), "0.00826446280991736 0.0247933884297521\n");
}

#[test]
fn round_of_dt_and_run_immediate() {
    let (_, m, _) =
        run("variable dt equal 7.668e-5\nvariable ntime equal round(0.5/${dt})\nrun ${ntime}");
    assert_eq!(m.commands, ["run 6521"]);
    assert_eq!(m.ran_steps, 6521);
    let (_, m, _) = run("timestep 0.25\nrun $(round(1500/dt))");
    assert_eq!(m.commands[1], "run 6000");
}

#[test]
fn include_with_substituted_name() {
    let d = tmpdir("inc");
    std::fs::write(
        d.join("case2.lmp"),
        "variable alpha equal 2.0\nvariable g_type equal 1\n",
    )
    .unwrap();
    let (mut i, buf) = interp();
    let mut m = Mock::new();
    i.set_index_variable("icase", &["2"]).unwrap();
    i.set_index_variable("dir", &[d.to_str().unwrap()]).unwrap();
    i.run_str(
        "in.t",
        "include ${dir}/case${icase}.lmp\nprint \"${alpha} ${g_type}\"",
        &mut m,
    )
    .unwrap();
    assert_eq!(buf.contents(), "2 1\n");
    // missing include: error located at the file-name word
    let e = i
        .run_str("in.t", "\n  include ${dir}/case9.lmp", &mut m)
        .unwrap_err();
    let l = e.loc.unwrap();
    assert_eq!((l.line, l.col), (2, 11));
    assert!(
        e.message.starts_with("include: cannot open file '"),
        "{}",
        e.message
    );
}

#[test]
fn error_inside_included_file_has_its_location() {
    let d = tmpdir("incerr");
    let f = d.join("bad.lmp");
    std::fs::write(&f, "# comment\nvariable a equal 1\nfoo bar\n").unwrap();
    let e = fail(&format!("include {}", f.display()));
    assert_eq!(e, "3:1: unknown command 'foo'");
}

#[test]
fn if_then_else_with_several_commands() {
    let s = "variable ndim index 3\nif \"${ndim}==3\" then \"variable a equal 1\" \"variable b equal 2\" else \"variable a equal 0\"\nprint \"${a} ${b}\"";
    let (_, _, out) = run(s);
    assert_eq!(out, "1 2\n");
    let s = "variable ndim index 2\nvariable b equal 5\nif \"${ndim}==3\" then \"variable a equal 1\" \"variable b equal 2\" else \"variable a equal 0\"\nprint \"${a} ${b}\"";
    let (_, _, out) = run(s);
    assert_eq!(out, "0 5\n");
}

#[test]
fn if_bare_condition_with_continuations() {
    let s = "variable ndim equal 2\nvariable Lz equal 4\nif ${ndim}==3 then &\n\"variable zc equal 0.5*${Lz}\" &\nelse &\n\"variable zc equal 0.0\" &\n\nprint \"zc=${zc}\"";
    let (_, _, out) = run(s);
    assert_eq!(out, "zc=0\n");
}

#[test]
fn if_elif_and_strings() {
    let s = "variable s index 2d\nif \"${s} == 3d\" then \"print A\" elif \"${s} == 2d\" \"print B\" \"print C\" else \"print D\"";
    assert_eq!(run(s).2, "B\nC\n");
    assert_eq!(run("if \"1 < 2 && !(3 <= 2)\" then 'print yes'").2, "yes\n");
    assert_eq!(
        run("if \"(1>2) || 0\" then 'print yes' else 'print no'").2,
        "no\n"
    );
    assert_eq!(run("if 1.5e-3>1e-3 then 'print yes'").2, "yes\n");
}

#[test]
fn fix_print_is_substituted_at_every_print() {
    let s = "variable time equal step*dt\nfix extra all print 2 \"${time} $(c_rg[1]) $(c_rg:%.2f) $(c_rg[1]/c_rg[2])\" file x screen no\nrun 4";
    let (_, m, _) = run(s);
    assert_eq!(
        m.commands[0],
        "fix extra all print 2 ${time} $(c_rg[1]) $(c_rg:%.2f) $(c_rg[1]/c_rg[2]) file x screen no"
    );
    assert_eq!(m.printed, ["0.01 0.5 2.50 2", "0.02 0.5 4.50 2"]);
}

#[test]
fn continuation_inside_quotes_and_blank_after_ampersand() {
    let s = "variable dx equal 0.5\nvariable ndim equal 2\nfix extra all print 10 &\n\"$(count(bubble)*v_dx^v_ndim) $(count(bubble)) &\n$(count(all))\" &\nfile rg.dat screen no";
    let (_, m, _) = run(s);
    assert_eq!(
        m.prints,
        [(
            10,
            "$(count(bubble)*v_dx^v_ndim) $(count(bubble)) $(count(all))".to_string()
        )]
    );
    let (mut i, _) = interp();
    let mut h = Mock::new();
    i.run_str("t", "variable dx equal 0.5\nvariable ndim equal 2", &mut h)
        .unwrap();
    assert_eq!(i.substitute(&m.prints[0].1, &mut h).unwrap(), "0.5 2 4");
    // `&` followed by blanks
    let (_, m, _) = run("fix extra all print 1 & \n\"x\" &   \nfile f");
    assert_eq!(m.commands, ["fix extra all print 1 x file f"]);
}

#[test]
fn index_from_command_line_wins() {
    let (mut i, buf) = interp();
    let mut m = Mock::new();
    i.set_index_variable("ndim", &["3d"]).unwrap();
    i.run_str(
        "t",
        "variable ndim index 2d\nprint ${ndim}-image.lmp",
        &mut m,
    )
    .unwrap();
    assert_eq!(buf.contents(), "3d-image.lmp\n");
    assert_eq!(run("variable ndim index 2d\nprint ${ndim}").2, "2d\n");
}

#[test]
fn freezing_and_reevaluation() {
    // `variable dt equal ${dt}` freezes the value; an equal variable follows `step`
    let s = "variable dt equal 0.1*step+1\nvariable dt equal ${dt}\nvariable t equal step*2\nprint \"${dt} ${t}\"\nrun 3\nprint \"${dt} ${t}\"";
    assert_eq!(run(s).2, "1 0\n1 6\n");
    let (mut i, mut m) = (
        Interpreter::new(lmp_script::Output::new(Box::new(std::io::sink()))),
        Mock::new(),
    );
    i.run_str("t", "variable t equal step*dt", &mut m).unwrap();
    m.step = 10.0;
    assert_eq!(i.equal_variable("t", &mut m).unwrap(), 0.05);
    m.step = 20.0;
    assert_eq!(i.equal_variable("t", &mut m).unwrap(), 0.1);
}

#[test]
fn equal_values_pass_through_15_digits() {
    // v_name goes through %.15g text as in LAMMPS; $() of a formula does not
    let s = "variable a equal 1/3\nvariable b equal v_a*3\nprint \"${b} $(v_a*3) $(1/3*3)\"";
    assert_eq!(run(s).2, "0.999999999999999 0.99999999999999888978 1\n");
}

#[test]
fn atom_style_variables() {
    let (mut i, mut m) = (common::interp().0, Mock::new());
    i.run_str(
        "t",
        "variable Ly equal 1.0\nvariable gx equal 2\nvariable fx atom mass*v_gx*((y<v_Ly/2)-(y>${Ly}/2))\nvariable vol atom mass/c_rho\nvariable volume atom v_vol*2",
        &mut m,
    )
    .unwrap();
    assert_eq!(i.variable_style("fx"), Some(VarStyle::Atom));
    assert_eq!(
        i.atom_variable("fx", &mut m).unwrap(),
        [2.0, 4.0, -6.0, -8.0]
    );
    assert_eq!(
        i.atom_variable("vol", &mut m).unwrap(),
        [1.0, 2.0, 1.5, 2.0]
    );
    // compute reduce over an atom variable, from an equal formula
    assert_eq!(i.evaluate("c_vol", &mut m).unwrap(), 13.0);
    // compiled once, evaluated every step
    let e = i.compile("y*step + (id==2)").unwrap();
    m.step = 1.0;
    assert_eq!(i.eval_expr_atom(&e, &mut m).unwrap(), [0.1, 1.4, 0.6, 0.9]);
    m.step = 2.0;
    assert_eq!(i.eval_expr_atom(&e, &mut m).unwrap(), [0.2, 1.8, 1.2, 1.8]);
    // scalars broadcast; ternary per atom
    assert_eq!(
        i.eval_expr_atom(&i.compile("2").unwrap(), &mut m).unwrap(),
        [2.0; 4]
    );
    let t = i.compile("ternary(y>0.5, 1, -1)").unwrap();
    assert_eq!(
        i.eval_expr_atom(&t, &mut m).unwrap(),
        [-1.0, -1.0, 1.0, 1.0]
    );
    // atom variable refused where one number is needed
    let e = i.evaluate("v_fx+1", &mut m).unwrap_err();
    assert_eq!(e.message, "in formula 'v_fx+1' at character 1: atom-style variable 'fx' used where one number is needed");
    let e = i.run_str("t", "print ${fx}", &mut m).unwrap_err();
    assert_eq!(
        e.message,
        "cannot substitute atom-style variable 'fx' (use v_fx in a formula)"
    );
    let _ = Style::Atom;
}

#[test]
fn operators_and_precedence() {
    assert_eq!(eval("1+2*3"), 7.0);
    assert_eq!(eval("-2^2"), 4.0);
    assert_eq!(eval("2^3^2"), 64.0);
    assert_eq!(eval("2^-1"), 0.5);
    assert_eq!(eval("2*-3"), -6.0);
    assert_eq!(eval("7%3"), 1.0);
    assert_eq!(eval("-7%3"), -1.0);
    assert_eq!(eval("1<2==1"), 1.0);
    assert_eq!(eval("3>2>1"), 0.0);
    assert_eq!(eval("1 || 0 && 0"), 1.0);
    assert_eq!(eval("!0 + !5"), 1.0);
    assert_eq!(eval("1 |^ 1"), 0.0);
    assert_eq!(eval("2 != 3"), 1.0);
    assert_eq!(eval("1-2-3"), -4.0);
    assert_eq!(eval("8/2/2"), 2.0);
    assert_eq!(eval("0.025e-3*1e3"), 0.025);
    assert_eq!(eval(".5+5."), 5.5);
    assert_eq!(eval("1.5E+2"), 150.0);
    assert_eq!(eval("2^0"), 1.0);
    assert_eq!(eval("PI"), std::f64::consts::PI);
    assert_eq!(eval("yes+on+true-no"), 3.0);
}

#[test]
fn math_functions() {
    assert_eq!(eval("sqrt(16)+exp(0)+ln(1)+log(100)+abs(-2)"), 9.0);
    assert_eq!(
        eval("round(2.5)+round(-2.5)+round(-2.6)+round(0.49999999999999994)"),
        3.0 - 2.0 - 3.0
    );
    assert_eq!(eval("ceil(1.2)+floor(-1.2)"), 0.0);
    assert_eq!(eval("atan2(1,1)*4"), std::f64::consts::PI);
    assert_eq!(eval("min(3,4)+max(3,4)"), 7.0);
    assert_eq!(eval("ternary(1>2, 10, 20)"), 20.0);
    assert_eq!(eval("sin(0)+cos(0)+tan(0)+asin(0)+acos(1)+atan(0)"), 1.0);
    assert_eq!(eval("sign(-3)"), -1.0);
    let r = eval("random(1,2,123)");
    assert!((1.0..2.0).contains(&r));
    assert!(eval("normal(0,1,5)").is_finite());
    assert_eq!(eval("sum(c_rg)"), 0.875);
    assert_eq!(eval("max(c_rg)+min(c_rg)+ave(c_rg)*3"), 0.625 + 0.875);
    assert_eq!(eval("count(all)+bound(all,ymin)+xcm(all,y)"), 4.6);
    assert_eq!(eval("y[3]+mass[4]+c_rho[2]"), 24.6);
    assert_eq!(
        eval("stagger(100,10)+logfreq(10,3,10)+stride(0,100,20)"),
        10.0 + 10.0 + 20.0
    );
}

#[test]
fn variable_styles() {
    std::env::set_var("LMP_SCRIPT_TEST_ENV", "hello");
    let s = "variable s string abc\nvariable s string def\nvariable h getenv LMP_SCRIPT_TEST_ENV\nvariable x equal 2/3\nvariable f format x %.3f\nvariable n internal 2.5\nvariable l loop 8 10 pad\nprint \"${s} ${h} ${f} ${n} $l\"\nvariable s delete\nvariable s delete\nvariable s index q\nprint $s";
    assert_eq!(run(s).2, "def hello 0.667 2.5 08\nq\n");
}

#[test]
fn loops_with_next_and_jump() {
    let s = "variable i loop 3\nlabel top\nprint \"i=$i\"\nnext i\njump SELF top\nprint done";
    assert_eq!(run(s).2, "i=1\ni=2\ni=3\ndone\n");
    let s = "variable a index x y\nvariable b index 1 2 3\nlabel l\nprint \"$a$b\"\nnext a b\njump SELF l\nprint \"${b}\"";
    let e = fail(s);
    assert_eq!(e, "7:8: substitution of undefined variable 'b'");
    // jump inside an if, conditional loop
    let s = "variable k loop 5\nlabel again\nif \"$k < 3\" then \"print k$k\" \"next k\" \"jump SELF again\"\nprint end$k";
    assert_eq!(run(s).2, "k1\nk2\nend3\n");
    assert_eq!(
        fail("jump SELF nowhere\nprint x"),
        "1:11: jump: label 'nowhere' not found in 'in.test'"
    );
}

#[test]
fn quit_inside_if_inside_run_every() {
    let s = "variable vmi equal step\nrun 100 pre no post no every 10 &\n\"if ${vmi}>25 then quit\" &\n\"print s${vmi}\"\nprint never";
    let (mut i, buf) = interp();
    let mut m = Mock::new();
    assert_eq!(i.run_str("t", s, &mut m).unwrap(), Exit::Quit(0));
    assert_eq!(buf.contents(), "s10\ns20\n");
    assert_eq!(m.step, 30.0);
    let (mut i, _) = interp();
    assert_eq!(
        i.run_str("t", "quit 3\nprint x", &mut Mock::new()).unwrap(),
        Exit::Quit(3)
    );
    let (mut i, _) = interp();
    assert_eq!(
        i.run_str("t", "print x", &mut Mock::new()).unwrap(),
        Exit::EndOfInput
    );
}

#[test]
fn print_to_files_and_triple_quotes() {
    let d = tmpdir("print");
    let f = d.join("out.txt");
    let s = format!(
        "variable a equal 2\nprint \"a=${{a}}\" file {f} screen no\nprint 'b' append {f}\nprint \"\"\"one\n  two ${{a}}\"\"\"",
        f = f.display()
    );
    assert_eq!(run(&s).2, "b\none\n  two 2\n");
    assert_eq!(std::fs::read_to_string(&f).unwrap(), "a=2\nb\n");
}

#[test]
fn quotes_block_substitution_and_comments() {
    let (_, m, _) =
        run("variable a equal 1\nregion box block 0 ${a} 'x${a}' \"# not a comment\" # comment");
    assert_eq!(m.commands, ["region box block 0 1 x${a} # not a comment"]);
    let (_, m, _) = run(
        "pair_style sph/rhosum 1 &\n   sph/x # c\nlattice sq ${undefined_but_commented} # ${x}"
            .replace("${undefined_but_commented}", "2")
            .as_str(),
    );
    assert_eq!(
        m.commands,
        ["pair_style sph/rhosum 1 sph/x", "lattice sq 2"]
    );
}

#[test]
fn single_character_names_and_words_inside() {
    let (_, m, _) =
        run("variable n index 5\nvariable dname index data\nlattice sq $n ${dname}/dump*.dat a$n");
    assert_eq!(m.commands, ["lattice sq 5 data/dump*.dat a5"]);
}

#[test]
fn shell_builtins_and_sh() {
    let d = tmpdir("shell");
    let p = d.display();
    let s = format!(
        "shell mkdir {p}/a/b/c\nshell echo variable dt equal 0.25 > {p}/in.dt\ninclude {p}/in.dt\nshell mv {p}/in.dt {p}/in.dt2\nshell rm {p}/in.dt2\nshell rmdir {p}/a\nshell putenv LMP_SCRIPT_X=7\nvariable e getenv LMP_SCRIPT_X\nprint \"${{dt}} ${{e}}\""
    );
    assert_eq!(run(&s).2, "0.25 7\n");
    assert!(!d.join("a").exists());
    assert!(!d.join("in.dt2").exists());
    // failures are warnings
    let out = run(&format!("shell rm {p}/nothing-here")).2;
    assert!(out.starts_with("WARNING: shell rm "), "{out}");
}

#[test]
fn echo_and_log() {
    let d = tmpdir("log");
    let f = d.join("log.lammps");
    let s = format!(
        "log {}\necho both\nvariable a equal 2\nlattice sq ${{a}} # c\nlog none\nprint after",
        f.display()
    );
    let out = run(&s).2;
    assert_eq!(
        out,
        "variable a equal 2\nlattice sq ${a} # c\nlattice sq 2 \nlog none\nprint after\nafter\n"
    );
    let log = std::fs::read_to_string(&f).unwrap();
    assert_eq!(
        log,
        "echo both\nvariable a equal 2\nlattice sq ${a} # c\nlattice sq 2 \nlog none\n"
    );
    let s = format!("log {} append\nprint more", f.display());
    run(&s);
    assert!(std::fs::read_to_string(&f)
        .unwrap()
        .ends_with("log none\nprint more\nmore\n"));
}

#[test]
fn clear_and_host_errors() {
    let (_, m, _) = run("clear\nunits si");
    assert_eq!(m.commands, ["units si"]);
    assert_eq!(
        fail("minimize 1 2 3 4"),
        "1:1: valid LAMMPS command we do not support: minimize"
    );
}

#[test]
fn execute_str_and_evaluate_at_for_hosts() {
    let (mut i, buf) = interp();
    let mut m = Mock::new();
    let at = Location {
        file: "x.lmp".into(),
        line: 4,
        col: 10,
        line_text: "run 1 every 1 \"print $(1/0)\"".into(),
    };
    let e = i.execute_str("print \"$(1/0)\"", &at, &mut m).unwrap_err();
    assert_eq!(e.message, "division by zero");
    assert_eq!(
        (e.loc.as_ref().unwrap().line, e.loc.as_ref().unwrap().col),
        (4, 20)
    );
    i.execute_str("print hi", &at, &mut m).unwrap();
    assert_eq!(buf.contents(), "hi\n");
    let e = i.evaluate_at("2*(3+4", &at, &mut m).unwrap_err();
    assert_eq!(
        (e.loc.as_ref().unwrap().col, e.message.as_str()),
        (12, "unbalanced parentheses: '(' without ')'")
    );
    let e = i.evaluate_at("2*(3+", &at, &mut m).unwrap_err();
    assert_eq!(
        (e.loc.as_ref().unwrap().col, e.message.as_str()),
        (15, "formula ends where a value was expected")
    );
    assert_eq!(i.variable_text("nope", &mut m).unwrap(), None);
}

#[test]
fn error_display_has_caret() {
    let (mut i, _) = interp();
    let e = i
        .run_str("in.x", "units si\n\tlattice sq $(1/0)", &mut Mock::new())
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "in.x:2:16: error: division by zero\n\tlattice sq $(1/0)\n\t              ^"
    );
    assert_eq!(lmp_script::ScriptError::new("x").to_string(), "error: x");
}
