//! `shell cd` changes the process's working directory, so it lives alone in this test binary.

mod common;

#[test]
fn shell_cd_makes_include_relative_to_new_directory() {
    let d = std::env::temp_dir().join(format!("lmp-script-cd-{}", std::process::id()));
    std::fs::create_dir_all(d.join("sub")).unwrap();
    std::fs::write(d.join("sub/in.vars"), "variable z equal 42\n").unwrap();
    let s = format!(
        "shell cd {}\nshell cd sub\ninclude in.vars\nprint ${{z}}",
        d.display()
    );
    assert_eq!(common::run(&s).2, "42\n");
}

/// Deep nesting of variables and parentheses stays within a 2 MiB thread stack.
#[test]
fn deep_nesting_does_not_overflow_the_stack() {
    std::thread::Builder::new()
        .stack_size(2 << 20)
        .spawn(|| {
            let deep = format!("{}1{}", "(".repeat(45), ")".repeat(45));
            let mut s = format!("variable v0 equal {deep}\n");
            for k in 1..40 {
                s += &format!(
                    "variable v{k} equal \"{}v_v{}{}\"\n",
                    "(".repeat(40),
                    k - 1,
                    ")".repeat(40)
                );
            }
            s += "print ${v39}\n";
            let (mut i, _) = common::interp();
            let e = i.run_str("deep", &s, &mut common::Mock::new()).unwrap_err();
            assert!(
                e.message.ends_with("variables nested too deeply"),
                "{}",
                e.message
            );
            let e = i
                .evaluate(
                    &format!("{}1{}", "(".repeat(500), ")".repeat(500)),
                    &mut common::Mock::new(),
                )
                .unwrap_err();
            assert!(e.message.ends_with("formula nested too deeply"));
        })
        .unwrap()
        .join()
        .unwrap();
}
