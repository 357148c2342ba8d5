//! `fix print`: a substituted line every N steps, to the screen and/or a file.

use super::{Args, Made, OutputFix};
use crate::host::ctx::Ctx;
use crate::host::util::yes_no;
use lmp_script::{Interpreter, Result};
use std::fs::File;
use std::io::{BufWriter, Write};

/// `fix ID group print N "text" [file F | append F] [screen yes/no] [title T]`.
pub struct Print {
    /// Every N steps.
    every: u64,
    /// The text, substituted each time.
    text: String,
    /// Output file.
    file: Option<BufWriter<File>>,
    /// Also to the screen.
    screen: bool,
}

/// Parses `fix print`.
pub fn print(a: &mut Args) -> Result<Made> {
    let cmd = a.cmd;
    let id = &cmd.words[1].text;
    let every = a.every()?;
    let text = cmd.arg(4, "text")?.text.clone();
    let mut file = None;
    let mut screen = true;
    let mut title = format!("# Fix print output for fix {id}");
    let mut k = 6;
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.as_str();
        let v = cmd.arg(k, "value")?.text.clone();
        match kw {
            "file" | "append" => file = Some(a.open(k, &v, kw == "append")?),
            "screen" => screen = yes_no(cmd, k)?,
            "title" => title = v,
            _ => return Err(cmd.error_at(k - 1, format!("fix print: unknown keyword '{kw}'"))),
        }
        k += 2;
    }
    if let Some(f) = file.as_mut() {
        let _ = writeln!(f, "{title}");
    }
    Ok(Made::Output(Box::new(Print {
        every,
        text,
        file,
        screen,
    })))
}

impl OutputFix for Print {
    fn end_of_step(
        &mut self,
        _id: &str,
        _group: u32,
        ctx: &mut Ctx,
        interp: &mut Interpreter,
    ) -> Result<()> {
        if !ctx.d()?.step.is_multiple_of(self.every) {
            return Ok(());
        }
        let line = interp.substitute(&self.text, ctx)?;
        if let Some(w) = &mut self.file {
            let _ = writeln!(w, "{line}");
            let _ = w.flush();
        }
        if self.screen {
            interp.output().message(&line);
        }
        Ok(())
    }
}
