//! Reading: source text into logical lines (with `&` continuation and triple-quoted
//! multi-line strings), `#` comment removal, and splitting a line into words. Every byte of a
//! logical line remembers where it came from, so each word gets an exact file:line:col.

use std::sync::Arc;

use crate::error::{Location, ScriptError};

/// A source: a named list of physical lines.
#[derive(Debug)]
pub(crate) struct Source {
    pub name: Arc<str>,
    pub lines: Vec<Arc<str>>,
}

impl Source {
    pub fn new(name: &str, text: &str) -> Source {
        let mut lines: Vec<Arc<str>> = text
            .split('\n')
            .map(|l| Arc::from(l.strip_suffix('\r').unwrap_or(l)))
            .collect();
        if text.ends_with('\n') {
            lines.pop();
        }
        Source {
            name: Arc::from(name),
            lines,
        }
    }
}

/// Where the bytes of a logical line come from.
#[derive(Clone, Debug)]
pub(crate) enum Origin {
    /// A file or named string: `Pos` is (0-based line index, 0-based char column).
    Source(Arc<Source>),
    /// A string taken from a word (a command inside `if`, `run every`, ...): `Pos` is
    /// relative to the location of the string's first character.
    Derived(Location),
}

/// Position of one byte: (line, char column), 0-based, interpreted by `Origin`.
pub(crate) type Pos = (u32, u32);

/// One logical line: its text and the origin of each byte.
#[derive(Clone, Debug)]
pub(crate) struct Logical {
    pub text: String,
    pub pos: Vec<Pos>,
    pub origin: Origin,
}

impl Logical {
    /// A logical line made from a whole string (no continuation processing).
    pub fn from_str(text: &str, origin: Origin) -> Logical {
        let mut l = Logical {
            text: String::new(),
            pos: Vec::new(),
            origin,
        };
        let (mut line, mut col) = (0u32, 0u32);
        for c in text.chars() {
            l.push(c, (line, col));
            if c == '\n' {
                line += 1;
                col = 0;
            } else {
                col += 1;
            }
        }
        l
    }

    pub fn push(&mut self, c: char, p: Pos) {
        self.text.push(c);
        for _ in 0..c.len_utf8() {
            self.pos.push(p);
        }
    }

    /// Location of byte `i` (the end of the line when `i` is past it).
    pub fn loc(&self, i: usize) -> Location {
        let p = if self.pos.is_empty() {
            (0, 0)
        } else if i < self.pos.len() {
            self.pos[i]
        } else {
            let (l, c) = self.pos[self.pos.len() - 1];
            (l, c + 1)
        };
        pos_to_loc(&self.origin, p)
    }
}

/// Turn an origin-relative position into a `Location`.
pub(crate) fn pos_to_loc(origin: &Origin, (line, col): Pos) -> Location {
    match origin {
        Origin::Source(src) => {
            let idx = (line as usize).min(src.lines.len().saturating_sub(1));
            Location {
                file: src.name.clone(),
                line: line as usize + 1,
                col: col as usize + 1,
                line_text: src.lines.get(idx).cloned().unwrap_or_else(|| Arc::from("")),
            }
        }
        Origin::Derived(base) => {
            if line == 0 {
                base.shifted(col as usize)
            } else {
                Location {
                    file: base.file.clone(),
                    line: base.line + line as usize,
                    col: col as usize + 1,
                    line_text: Arc::from(""),
                }
            }
        }
    }
}

/// Read the next logical line starting at physical line `*cursor`, or `None` at the end.
///
/// Rules (those of LAMMPS): if the last non-blank character is `&`, the `&` and the blanks
/// after it are removed and the next physical line is appended directly; while the text holds
/// an odd number of `"""`, the next line is appended after a newline. Trailing blanks are
/// removed.
pub(crate) fn next_logical(src: &Arc<Source>, cursor: &mut usize) -> Option<Logical> {
    if *cursor >= src.lines.len() {
        return None;
    }
    let mut l = Logical {
        text: String::new(),
        pos: Vec::new(),
        origin: Origin::Source(src.clone()),
    };
    while *cursor < src.lines.len() {
        let idx = *cursor;
        *cursor += 1;
        for (col, c) in src.lines[idx].chars().enumerate() {
            l.push(c, (idx as u32, col as u32));
        }
        let trimmed = l.text.trim_end().len();
        if l.text[..trimmed].ends_with('&') {
            l.text.truncate(trimmed - 1);
            l.pos.truncate(trimmed - 1);
            continue;
        }
        if l.text.matches("\"\"\"").count() % 2 == 1 && *cursor < src.lines.len() {
            let end_col = src.lines[idx].chars().count() as u32;
            l.push('\n', (idx as u32, end_col));
            continue;
        }
        break;
    }
    let trimmed = l.text.trim_end().len();
    l.text.truncate(trimmed);
    l.pos.truncate(trimmed);
    Some(l)
}

/// Tracks whether a scan is inside single, double or triple quotes (LAMMPS rules: a quote
/// opens only outside quotes and closes only its own kind).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) enum Quote {
    #[default]
    None,
    Single,
    Double,
    Triple,
}

impl Quote {
    /// Update the state for the text starting at byte `i`; returns how many bytes the quote
    /// token occupies (1 or 3), or 0 when `s[i..]` does not start a quote token.
    pub fn step(&mut self, s: &str, i: usize) -> usize {
        let rest = &s[i..];
        if rest.starts_with("\"\"\"") && matches!(self, Quote::None | Quote::Triple) {
            *self = if *self == Quote::None {
                Quote::Triple
            } else {
                Quote::None
            };
            return 3;
        }
        match (rest.as_bytes().first(), *self) {
            (Some(b'"'), Quote::None) => *self = Quote::Double,
            (Some(b'"'), Quote::Double) => *self = Quote::None,
            (Some(b'\''), Quote::None) => *self = Quote::Single,
            (Some(b'\''), Quote::Single) => *self = Quote::None,
            _ => return 0,
        }
        1
    }
}

/// Remove a `#` comment that is not inside quotes.
pub(crate) fn strip_comment(l: &mut Logical) {
    let mut q = Quote::None;
    let mut i = 0;
    let s = l.text.clone();
    while i < s.len() {
        if s.as_bytes()[i] == b'#' && q == Quote::None {
            l.text.truncate(i);
            l.pos.truncate(i);
            return;
        }
        let n = q.step(&s, i);
        i += if n > 0 { n } else { char_len(&s, i) };
    }
}

pub(crate) fn char_len(s: &str, i: usize) -> usize {
    s[i..].chars().next().map_or(1, char::len_utf8)
}

/// One word of a command, after substitution and with its quotes removed.
#[derive(Clone, Debug, PartialEq)]
pub struct Word {
    /// The text of the word (quotes removed).
    pub text: String,
    /// Where the word starts in the input (its opening quote if it was quoted).
    pub loc: Location,
    /// Whether the word was written in quotes (`'...'`, `"..."` or `"""..."""`).
    pub quoted: bool,
    /// Where the text inside the quotes starts (equals `loc` for an unquoted word).
    pub content_loc: Location,
}

fn is_blank(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\n' | 0x0b | 0x0c | b'\r')
}

/// Split a logical line (comments already removed, substitution done) into words.
///
/// A quote matters only at the start of a word: the word then runs to the matching quote,
/// which must be followed by a blank or the end of the line.
pub(crate) fn split_words(l: &Logical) -> Result<Vec<Word>, ScriptError> {
    let s = l.text.as_str();
    let b = s.as_bytes();
    let mut words = Vec::new();
    let mut i = 0;
    loop {
        while i < b.len() && is_blank(b[i]) {
            i += 1;
        }
        if i >= b.len() {
            return Ok(words);
        }
        let start = i;
        let (open, qlen) = if s[i..].starts_with("\"\"\"") {
            ("\"\"\"", 3)
        } else if b[i] == b'"' {
            ("\"", 1)
        } else if b[i] == b'\'' {
            ("'", 1)
        } else {
            ("", 0)
        };
        if qlen == 0 {
            while i < b.len() && !is_blank(b[i]) {
                i += 1;
            }
            let loc = l.loc(start);
            words.push(Word {
                text: s[start..i].to_string(),
                content_loc: loc.clone(),
                loc,
                quoted: false,
            });
            continue;
        }
        let body = start + qlen;
        let Some(rel) = s[body..].find(open) else {
            let what = match qlen {
                3 => "triple quote",
                _ if open == "\"" => "double quote",
                _ => "single quote",
            };
            return Err(ScriptError::at(
                &l.loc(start),
                format!("unbalanced quotes: this {what} is never closed"),
            ));
        };
        let close = body + rel;
        let after = close + qlen;
        if after < b.len() && !is_blank(b[after]) {
            return Err(ScriptError::at(
                &l.loc(after),
                "a closing quote must be followed by a blank or the end of the line",
            ));
        }
        words.push(Word {
            text: s[body..close].to_string(),
            loc: l.loc(start),
            quoted: true,
            content_loc: l.loc(body),
        });
        i = after;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn src(t: &str) -> Arc<Source> {
        Arc::new(Source::new("in.test", t))
    }

    fn all(t: &str) -> Vec<String> {
        let s = src(t);
        let mut c = 0;
        let mut out = vec![];
        while let Some(mut l) = next_logical(&s, &mut c) {
            strip_comment(&mut l);
            out.push(l.text);
        }
        out
    }

    #[test]
    fn continuation_rules() {
        assert_eq!(all("a &\nb"), vec!["a b"]);
        assert_eq!(all("a&  \t\nb"), vec!["ab"]);
        assert_eq!(all("print \"x &\ny\""), vec!["print \"x y\""]);
        assert_eq!(all("a &\n\nb"), vec!["a", "b"]);
        assert_eq!(all("a # c &\nb"), vec!["a "]);
        assert_eq!(all("x\r\ny\r\n"), vec!["x", "y"]);
        assert_eq!(all("a &"), vec!["a"]);
        assert_eq!(
            all("p \"\"\"one\ntwo\"\"\" x"),
            vec!["p \"\"\"one\ntwo\"\"\" x"]
        );
    }

    #[test]
    fn comments_respect_quotes() {
        assert_eq!(all("a 'b # c' # d"), vec!["a 'b # c' "]);
        assert_eq!(all("a \"it's # x\" #y"), vec!["a \"it's # x\" "]);
        assert_eq!(
            all("a \"\"\" \" # \"\"\" # z"),
            vec!["a \"\"\" \" # \"\"\" "]
        );
        assert_eq!(all("# all"), vec![""]);
    }

    #[test]
    fn words_and_columns() {
        let s = src("fix  p all print 1 \"${a} b\" &\n   file 'x y'");
        let mut c = 0;
        let mut l = next_logical(&s, &mut c).unwrap();
        strip_comment(&mut l);
        let w = split_words(&l).unwrap();
        let t: Vec<_> = w.iter().map(|w| w.text.as_str()).collect();
        assert_eq!(
            t,
            ["fix", "p", "all", "print", "1", "${a} b", "file", "x y"]
        );
        assert_eq!((w[1].loc.line, w[1].loc.col), (1, 6));
        assert_eq!((w[5].loc.line, w[5].loc.col), (1, 20));
        assert_eq!((w[5].content_loc.col), 21);
        assert_eq!((w[6].loc.line, w[6].loc.col), (2, 4));
        assert_eq!((w[7].loc.line, w[7].loc.col), (2, 9));
        assert!(w[7].quoted && !w[6].quoted);
        assert_eq!(&*w[7].loc.line_text, "   file 'x y'");
    }

    #[test]
    fn quote_only_at_word_start() {
        let l = Logical::from_str("a\"b c\"", Origin::Source(src("")));
        let w = split_words(&l).unwrap();
        assert_eq!(w[0].text, "a\"b");
        assert_eq!(w[1].text, "c\"");
    }
}
