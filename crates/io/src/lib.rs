//! meniscus-io: writers and readers for simulation output, independent of the engine.
//!
//! Everything here takes plain slices. A [`Frame`] is a [`FrameMeta`] (step, time, box,
//! boundary letters) plus named [`Column`]s, as a `dump custom` line asks for them.
//!
//! | module | writes | reads |
//! |---|---|---|
//! | [`dump_custom`] | LAMMPS `dump custom` text (`%g`, `*` and `pad` file names) | [`dump_read`] |
//! | [`xyz`] | LAMMPS `dump xyz` | |
//! | [`image`] | particles as discs (2-D, or 3-D orthographic as LAMMPS `view`), PNG / PPM | |
//! | [`gif_anim`] | animated GIF from RGB frames | |
//! | [`animate`] | GIF of a run from its dump files or PNG frames | PNG frames |
//! | [`vtu`] | ParaView `.vtu` (raw appended binary) + `.pvd` series | |
//! | [`plot`] | PNG line plots of time series | [`columns`] (`fix print`, `fix ave/time` files) |
//! | [`format`](mod@format) | C `%g` / `%e` number formatting | |
//! | [`atomic`] | any file, crash-safe (temporary file, sync, rename, sync of the directory) | |
#![warn(missing_docs)]

pub mod animate;
pub mod atomic;
pub mod columns;
pub mod dump_custom;
pub mod dump_read;
mod error;
pub mod format;
mod frame;
pub mod gif_anim;
pub mod image;
pub mod plot;
pub mod series;
pub mod vtu;
pub mod xyz;

pub use animate::{
    animate_dumps, animate_pngs, read_png, render_dump_frame, AnimateOptions, Colouring,
};
pub use atomic::write_atomic;
pub use columns::{read_columns, ColumnTable};
pub use dump_custom::{
    format_dump_custom, BoxFormat, ColumnFormats, DumpCustomOptions, DumpCustomWriter, FormatFn,
};
pub use dump_read::{parse_dump, read_dump, DumpFrame, DumpReader, OwnedColumn};
pub use error::{IoError, Result};
pub use format::{fmt_g, fmt_g_prec, write_g};
pub use frame::{Column, Frame, FrameMeta, NamedColumn};
pub use gif_anim::{GifOptions, GifWriter};
pub use image::{
    lammps_type_color, named_color, write_image, ColorBy, ColorMap, ImageOptions, Renderer, Rgb,
    RgbImage, View,
};
pub use plot::{plot_lines, save_plot, PlotOptions, Series};
pub use series::step_file_name;
pub use vtu::{write_vtu, write_vtu_frame, PvdSeries, VtuField};
pub use xyz::{format_xyz, XyzFrame, XyzOptions, XyzWriter};
