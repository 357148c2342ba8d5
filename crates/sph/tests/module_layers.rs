//! The engine's modules form layers: a module names only modules below it, so that each one
//! can be read, tested and changed without the ones above. Law: the graph "module A names
//! module B" over the top-level modules of `crates/sph/src` (paths `crate::B…`, `super::…`
//! resolved to the top level, the groups of `use crate::{…}`, names re-exported by `lib.rs`)
//! has no cycle. Comments (doc links included) and string literals are not read.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// One token of Rust source: an identifier, or one punctuation character (`::` is two `:`).
#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Punct(char),
}

/// Tokens with their line numbers, comments, strings and character literals left out.
fn lex(src: &str) -> Vec<(Tok, usize)> {
    let c: Vec<char> = src.chars().collect();
    let (mut out, mut i, mut line) = (Vec::new(), 0, 1);
    let at = |i: usize| c.get(i).copied().unwrap_or('\0');
    while i < c.len() {
        let ch = c[i];
        if ch == '\n' {
            line += 1;
            i += 1;
        } else if ch.is_whitespace() {
            i += 1;
        } else if ch == '/' && at(i + 1) == '/' {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && at(i + 1) == '*' {
            let mut depth = 0;
            loop {
                if at(i) == '/' && at(i + 1) == '*' {
                    depth += 1;
                    i += 2;
                } else if at(i) == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    line += usize::from(at(i) == '\n');
                    i += 1;
                }
                assert!(i < c.len() + 2, "unterminated block comment");
            }
        } else if ch == 'r' && (at(i + 1) == '"' || (at(i + 1) == '#' && at(i + 2) != '[')) {
            // raw string r"…" or r#"…"#
            let mut j = i + 1;
            let mut hashes = 0;
            while at(j) == '#' {
                hashes += 1;
                j += 1;
            }
            if at(j) != '"' {
                out.push((Tok::Ident("r".into()), line));
                i += 1;
                continue;
            }
            j += 1;
            loop {
                if at(j) == '"' && (1..=hashes).all(|k| at(j + k) == '#') {
                    i = j + 1 + hashes;
                    break;
                }
                line += usize::from(at(j) == '\n');
                j += 1;
                assert!(j <= c.len(), "unterminated raw string");
            }
        } else if ch == '"' {
            i += 1;
            while at(i) != '"' {
                if at(i) == '\\' {
                    i += 1;
                }
                line += usize::from(at(i) == '\n');
                i += 1;
                assert!(i <= c.len(), "unterminated string");
            }
            i += 1;
        } else if ch == '\'' {
            // a character literal ('x', '\n', '\u{..}'), or a lifetime ('a)
            if at(i + 1) == '\\' {
                i += 2;
                while at(i) != '\'' {
                    i += 1;
                }
                i += 1;
            } else if at(i + 2) == '\'' {
                i += 3;
            } else {
                i += 1;
                while at(i).is_alphanumeric() || at(i) == '_' {
                    i += 1;
                }
            }
        } else if ch.is_alphabetic() || ch == '_' {
            let s = i;
            while at(i).is_alphanumeric() || at(i) == '_' {
                i += 1;
            }
            out.push((Tok::Ident(c[s..i].iter().collect()), line));
        } else if ch.is_ascii_digit() {
            while at(i).is_alphanumeric() || at(i) == '_' || at(i) == '.' {
                i += 1;
            }
        } else {
            out.push((Tok::Punct(ch), line));
            i += 1;
        }
    }
    out
}

fn ident(t: &[(Tok, usize)], i: usize) -> Option<&str> {
    match t.get(i) {
        Some((Tok::Ident(s), _)) => Some(s),
        _ => None,
    }
}

fn punct(t: &[(Tok, usize)], i: usize, p: char) -> bool {
    matches!(t.get(i), Some((Tok::Punct(q), _)) if *q == p)
}

fn path_sep(t: &[(Tok, usize)], i: usize) -> bool {
    punct(t, i, ':') && punct(t, i + 1, ':')
}

/// The first segments a path names from token `i` on: one identifier, or the first
/// identifier of each element of a `{…}` group.
fn first_segments(t: &[(Tok, usize)], i: usize) -> Vec<String> {
    if let Some(s) = ident(t, i) {
        return vec![s.to_string()];
    }
    let mut out = Vec::new();
    if !punct(t, i, '{') {
        return out;
    }
    let (mut depth, mut j, mut start) = (0, i, true);
    loop {
        match &t.get(j).expect("unterminated use group").0 {
            Tok::Punct('{') => {
                depth += 1;
                start = depth == 1;
            }
            Tok::Punct('}') => {
                depth -= 1;
                if depth == 0 {
                    return out;
                }
            }
            Tok::Punct(',') if depth == 1 => start = true,
            Tok::Ident(s) if start && depth == 1 => {
                out.push(s.clone());
                start = false;
            }
            _ => start = false,
        }
        j += 1;
    }
}

/// A reference from a file to a module path of the crate (absolute, from the crate root).
struct Reference {
    path: Vec<String>,
    line: usize,
}

/// The crate paths that a file of module `module` names.
fn references(src: &str, module: &[String]) -> Vec<Reference> {
    let t = lex(src);
    let mut out = Vec::new();
    // inline `mod name { … }`: (brace depth inside it, name)
    let mut inline: Vec<(usize, String)> = Vec::new();
    let mut depth = 0;
    let mut i = 0;
    while i < t.len() {
        let cur: Vec<String> = module
            .iter()
            .cloned()
            .chain(inline.iter().map(|(_, m)| m.clone()))
            .collect();
        match &t[i].0 {
            Tok::Punct('{') => depth += 1,
            Tok::Punct('}') => {
                if inline.last().is_some_and(|(d, _)| *d == depth) {
                    inline.pop();
                }
                depth -= 1;
            }
            Tok::Ident(k) if k == "mod" => {
                if let (Some(name), true) = (ident(&t, i + 1), punct(&t, i + 2, '{')) {
                    inline.push((depth + 1, name.to_string()));
                }
            }
            Tok::Ident(k) if k == "crate" && path_sep(&t, i + 1) => {
                for s in first_segments(&t, i + 3) {
                    out.push(Reference {
                        path: vec![s],
                        line: t[i].1,
                    });
                }
            }
            Tok::Ident(k) if k == "super" && path_sep(&t, i + 1) => {
                let mut ups = 0;
                let mut j = i;
                while ident(&t, j) == Some("super") && path_sep(&t, j + 1) {
                    ups += 1;
                    j += 3;
                }
                assert!(ups <= cur.len(), "super:: above the crate root");
                let base = &cur[..cur.len() - ups];
                for s in first_segments(&t, j) {
                    let mut path = base.to_vec();
                    if s != "self" {
                        path.push(s);
                    }
                    out.push(Reference { path, line: t[i].1 });
                }
                i = j;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// A directory module: its units (the modules declared in its root file) and, for each name
/// its root file imports or re-exports from a unit (`use unit::{…}`), that unit.
struct Parent {
    units: BTreeSet<String>,
    reexports: BTreeMap<String, String>,
}

fn parent(root_file: &Path) -> Parent {
    let src = std::fs::read_to_string(root_file).unwrap();
    let t = lex(&src);
    let mut units = BTreeSet::new();
    for i in 0..t.len() {
        if ident(&t, i) == Some("mod") && punct(&t, i + 2, ';') {
            units.insert(ident(&t, i + 1).unwrap().to_string());
        }
    }
    let mut reexports = BTreeMap::new();
    for i in 0..t.len() {
        if ident(&t, i) != Some("use") {
            continue;
        }
        let mut j = i + 1;
        if ident(&t, j) == Some("self") && path_sep(&t, j + 1) {
            j += 3;
        }
        let Some(unit) = ident(&t, j).filter(|u| units.contains(*u)) else {
            continue;
        };
        // the names this `use` brings in: the last identifier before each `,`, `}` or `;`
        // (after `as` where it renames), outside nested groups' inner paths
        let mut last: Option<String> = None;
        while !punct(&t, j, ';') {
            match &t[j].0 {
                Tok::Ident(s) => last = Some(s.clone()),
                Tok::Punct(',') | Tok::Punct('}') => {
                    if let Some(n) = last.take() {
                        reexports.insert(n, unit.to_string());
                    }
                }
                _ => {}
            }
            j += 1;
        }
        if let Some(n) = last {
            reexports.insert(n, unit.to_string());
        }
    }
    Parent { units, reexports }
}

/// Every `.rs` file under `dir` with its module path relative to the crate root.
fn files(src: &Path, dir: &Path, out: &mut Vec<(PathBuf, Vec<String>)>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            files(src, &p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            let rel = p.strip_prefix(src).unwrap().with_extension("");
            let mut module: Vec<String> = rel
                .iter()
                .map(|s| s.to_string_lossy().into_owned())
                .collect();
            if module.last().is_some_and(|m| m == "mod" || m == "lib") {
                module.pop();
            }
            out.push((p, module));
        }
    }
}

/// Edge `a → b` with the first place (file:line) that makes it.
type Graph = BTreeMap<String, BTreeMap<String, String>>;

/// The graph of the units of the directory module `under` (`[]`: the crate's top level).
/// With `strict`, every name that a path takes from the parent must be a unit or one of its
/// root file's imports (the crate root defines no items of its own).
fn graph(under: &[&str], strict: bool) -> Graph {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let dir = under.iter().fold(src.clone(), |d, m| d.join(m));
    let root = if under.is_empty() {
        dir.join("lib.rs")
    } else {
        dir.join("mod.rs")
    };
    let parent = parent(&root);
    assert!(!parent.units.is_empty(), "no modules in {}", root.display());
    let mut all = Vec::new();
    files(&src, &dir, &mut all);
    let mut g = Graph::new();
    for (file, module) in all {
        let Some(from) = module.get(under.len()) else {
            continue; // the parent's root file
        };
        let text = std::fs::read_to_string(&file).unwrap();
        for r in references(&text, &module) {
            if !r
                .path
                .starts_with(&under.iter().map(|s| s.to_string()).collect::<Vec<_>>())
            {
                continue;
            }
            let Some(name) = r.path.get(under.len()) else {
                continue;
            };
            let to = if parent.units.contains(name) {
                name.clone()
            } else if let Some(u) = parent.reexports.get(name) {
                u.clone()
            } else {
                assert!(
                    !strict || name == "*",
                    "{}:{}: `{name}` is neither a module nor a re-export of {}",
                    file.display(),
                    r.line,
                    root.display()
                );
                continue;
            };
            if &to != from {
                let place = format!("{}:{}", file.strip_prefix(&src).unwrap().display(), r.line);
                g.entry(from.clone())
                    .or_default()
                    .entry(to)
                    .or_insert(place);
            }
        }
    }
    g
}

/// A cycle of the graph, as `a → b (file:line) → … → a`, if it has one.
fn cycle(g: &Graph) -> Option<String> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    fn visit(
        g: &Graph,
        n: &str,
        mark: &mut BTreeMap<String, Mark>,
        stack: &mut Vec<String>,
    ) -> Option<String> {
        mark.insert(n.to_string(), Mark::Open);
        stack.push(n.to_string());
        for to in g.get(n).into_iter().flat_map(|e| e.keys()) {
            match mark.get(to).copied().unwrap_or(Mark::New) {
                Mark::Open => {
                    let at = stack.iter().position(|s| s == to).unwrap();
                    let mut ring: Vec<String> = stack[at..].to_vec();
                    ring.push(to.clone());
                    let text = ring
                        .windows(2)
                        .map(|w| format!("{} → ({}) ", w[0], g[&w[0]][&w[1]]))
                        .collect::<String>();
                    return Some(format!("{text}{to}"));
                }
                Mark::New => {
                    if let Some(c) = visit(g, to, mark, stack) {
                        return Some(c);
                    }
                }
                Mark::Done => {}
            }
        }
        stack.pop();
        mark.insert(n.to_string(), Mark::Done);
        None
    }
    let mut mark = BTreeMap::new();
    for n in g.keys() {
        if mark.get(n).copied().unwrap_or(Mark::New) == Mark::New {
            if let Some(c) = visit(g, n, &mut mark, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

#[test]
fn top_level_modules_form_layers() {
    let g = graph(&[], true);
    // the reading itself works: modules known to name others are seen doing so
    assert!(g["simulation"].contains_key("particles"), "{g:?}");
    assert!(g["halo"].contains_key("domain"), "{g:?}");
    if let Some(c) = cycle(&g) {
        panic!("the engine's top-level modules form a cycle: {c}");
    }
}

#[test]
fn pass_modules_form_layers() {
    let g = graph(&["passes"], false);
    assert!(g.contains_key("surface_stress"), "{g:?}");
    if let Some(c) = cycle(&g) {
        panic!("the modules of passes form a cycle: {c}");
    }
}

#[test]
fn a_cycle_is_found_and_named() {
    let mut g = Graph::new();
    let edge = |g: &mut Graph, a: &str, b: &str| {
        g.entry(a.into())
            .or_default()
            .insert(b.into(), format!("{a}.rs:1"));
    };
    edge(&mut g, "a", "b");
    edge(&mut g, "b", "c");
    assert_eq!(cycle(&g), None);
    edge(&mut g, "c", "a");
    assert_eq!(
        cycle(&g).as_deref(),
        Some("a → (a.rs:1) b → (b.rs:1) c → (c.rs:1) a")
    );
    let refs = references(
        "use crate::{a::X, b};\n// crate::c\nfn f() { super::super::d::y(); \"crate::e\"; }\nmod t { use super::g; }",
        &["m".into(), "n".into()],
    );
    let paths: Vec<String> = refs.iter().map(|r| r.path.join("::")).collect();
    assert_eq!(paths, ["a", "b", "d", "m::n::g"]);
}
