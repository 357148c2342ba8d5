//! `dump`, `dump_modify`, `undump`: custom, xyz, image, dcd and vtu (meniscus extension)
//! through meniscus-io (dcd through [`super::dcd`]). [`define`] parses `dump`, [`modify`]
//! `dump_modify`, and [`frame`] gathers and writes the frames.

mod define;
mod frame;
mod modify;

use super::ctx::Ctx;
use super::dcd::DcdWriter;
use super::Meniscus;
use lmp_script::{Command, Interpreter, Location, Result, ScriptError};
use meniscus_io::{
    DumpCustomOptions, DumpCustomWriter, ImageOptions, PvdSeries, Renderer, XyzOptions, XyzWriter,
};

/// One dump.
pub struct Dump {
    /// ID.
    pub id: String,
    /// Group mask.
    pub group: u32,
    /// Every N steps.
    pub every: u64,
    /// File name pattern.
    pub file: String,
    /// `dump_modify first yes`.
    pub first: bool,
    /// Step of the last frame written.
    pub last: Option<u64>,
    /// Sort by id.
    pub sort: bool,
    /// What and how.
    pub kind: Kind,
    /// Where it was defined.
    pub loc: Location,
}

/// Dump styles.
pub enum Kind {
    /// `custom`.
    Custom {
        /// Column names.
        cols: Vec<String>,
        /// Writer.
        writer: DumpCustomWriter,
        /// Options.
        opts: DumpCustomOptions,
    },
    /// `xyz`.
    Xyz {
        /// Writer.
        writer: XyzWriter,
        /// Options.
        opts: XyzOptions,
    },
    /// `image`.
    Image(Box<Image>),
    /// `dcd` (opened at the first frame).
    Dcd(Option<DcdWriter>),
    /// `vtu`: one .vtu per frame and a .pvd series.
    Vtu {
        /// Column names.
        cols: Vec<String>,
        /// Series file.
        pvd: PvdSeries,
        /// Zero padding of the step.
        pad: usize,
    },
}

/// Settings of `dump image`.
pub struct Image {
    /// Colour by `type` or a per-atom attribute.
    pub color: String,
    /// Options passed to the renderer.
    pub opts: ImageOptions,
    /// File name padding.
    pub pad: usize,
    /// Renderer buffers.
    pub renderer: Renderer,
}

/// Dispatches dump, dump_modify, undump.
pub fn execute(m: &mut Meniscus, cmd: &Command) -> Result<()> {
    match cmd.name() {
        "undump" => {
            cmd.expect_args(1, 1)?;
            let id = &cmd.words[1].text;
            let n = m.st.dumps.len();
            m.st.dumps.retain(|d| &d.id != id);
            if n == m.st.dumps.len() {
                return Err(cmd.error_at(0, format!("undump: dump '{id}' does not exist")));
            }
            Ok(())
        }
        "dump_modify" => modify::modify(m, cmd),
        _ => define::dump(m, cmd),
    }
}

/// Whether dump `d` writes at `step` (`setup`: the first output of a run).
pub fn due(d: &Dump, step: u64, setup: bool) -> bool {
    if d.last == Some(step) {
        return false;
    }
    step.is_multiple_of(d.every) || (setup && d.first)
}

/// Writes one frame of dump `d`.
pub fn write(d: &mut Dump, ctx: &mut Ctx, interp: &mut Interpreter) -> Result<()> {
    let loc = d.loc.clone();
    frame::write_inner(d, ctx, interp).map_err(|e| {
        let msg = format!("dump {}: {}", d.id, e.message);
        ScriptError {
            message: msg,
            loc: e.loc.or(Some(loc)),
        }
    })?;
    d.last = Some(ctx.d()?.step);
    Ok(())
}
