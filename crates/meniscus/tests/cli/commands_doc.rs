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

#[test]
fn readme_table_is_current() {
    let readme = std::fs::read_to_string(repo().join("README.md")).expect("README.md");
    let (Some(a), Some(b)) = (
        readme.find("<!-- commands:start -->"),
        readme.find("<!-- commands:end -->"),
    ) else {
        panic!("README.md lacks the <!-- commands:start --> / <!-- commands:end --> markers around the command table");
    };
    let inside = readme[a + "<!-- commands:start -->".len()..b].trim();
    let want = generated();
    let table: String = want
        .lines()
        .filter(|l| l.starts_with('|'))
        .collect::<Vec<_>>()
        .join("\n");
    assert_eq!(
        inside,
        table.trim(),
        "README.md's command table is out of date (copy the table of `meniscus --list-commands`)"
    );
}
