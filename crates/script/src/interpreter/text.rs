//! Input that is not text: a script or an included file with NUL bytes or bytes that are
//! not UTF-8 (a binary file given by mistake) is refused at the first such byte, with its
//! line and column, like any other bad line.

use crate::error::{Location, Result, ScriptError};
use std::sync::Arc;

/// The text of `bytes` read from file `name`, or an error at the first byte that is not text.
pub fn script_text(name: &str, bytes: Vec<u8>) -> Result<String> {
    match String::from_utf8(bytes) {
        Ok(s) => {
            check_nul(name, &s)?;
            Ok(s)
        }
        Err(e) => {
            let at = e.utf8_error().valid_up_to();
            let b = e.as_bytes();
            let before = String::from_utf8_lossy(&b[..at]);
            check_nul(name, &before)?;
            Err(ScriptError::at(
                &location(name, &before),
                format!(
                    "byte 0x{:02x} is not UTF-8 text: '{name}' is not a text file (an input script must be UTF-8 text)",
                    b[at]
                ),
            ))
        }
    }
}

/// An error at the first NUL character of `text`, if any.
pub fn check_nul(name: &str, text: &str) -> Result<()> {
    match text.find('\0') {
        None => Ok(()),
        Some(k) => Err(ScriptError::at(
            &location(name, &text[..k]),
            format!("a NUL byte: '{name}' is not a text file (an input script must be UTF-8 text)"),
        )),
    }
}

/// The location just after `before`; the line text is the valid part of that line.
fn location(name: &str, before: &str) -> Location {
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |k| k + 1);
    let line_text: String = before[start..].chars().filter(|&c| c != '\0').collect();
    Location {
        file: Arc::from(name),
        line,
        col: before[start..].chars().count() + 1,
        line_text: Arc::from(line_text.as_str()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_line_and_column_of_the_first_bad_byte() {
        let e = script_text("in.lmp", b"units si\nab\xffcd\n".to_vec()).unwrap_err();
        let loc = e.loc.unwrap();
        assert_eq!((loc.line, loc.col), (2, 3));
        assert!(e.message.contains("0xff"), "{}", e.message);
        let e = script_text("in.lmp", b"units si\n\nx\0y".to_vec()).unwrap_err();
        let loc = e.loc.unwrap();
        assert_eq!((loc.line, loc.col), (3, 2));
        assert!(e.message.contains("NUL"), "{}", e.message);
        assert_eq!(script_text("a", b"ok\n".to_vec()).unwrap(), "ok\n");
    }
}
