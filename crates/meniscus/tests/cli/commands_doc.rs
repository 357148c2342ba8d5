//! docs/commands.md must be exactly what `meniscus --list-commands` prints (one list in
//! the code is the source of both), and README.md carries the same table between the
//! markers `<!-- commands:start -->` and `<!-- commands:end -->`.

use std::path::Path;
use std::process::Command;

fn generated() -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_meniscus"))
        .arg("--list-commands")
        .output()
        .unwrap();
    assert!(o.status.success());
    String::from_utf8(o.stdout).unwrap()
}

fn repo() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .parent()
        .unwrap()
}

#[test]
fn docs_commands_md_is_current() {
    let path = repo().join("docs/commands.md");
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    let want = generated();
    assert!(
        have == want,
        "{} is out of date: regenerate it with `meniscus --list-commands > docs/commands.md`",
        path.display()
    );
}

/// README.md points to the generated table instead of keeping a copy that could drift.
#[test]
fn readme_links_the_command_table() {
    let readme = std::fs::read_to_string(repo().join("README.md")).expect("README.md");
    assert!(
        readme.contains("(docs/commands.md)") && !readme.contains("| `pair_style` |"),
        "README.md should link docs/commands.md, not copy its table"
    );
}
