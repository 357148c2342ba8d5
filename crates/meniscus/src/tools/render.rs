//! `meniscus render FILES... -o OUT`: a GIF of a run, or one picture of its last frame.

use meniscus_io::{animate_dumps, animate_pngs, AnimateOptions, ColorMap, Colouring};
use std::path::PathBuf;

/// Arguments of `meniscus render`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Dump files (LAMMPS `dump custom`, one or many frames each) or PNG frames.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Output: `.gif` for an animation; `.png` or `.ppm` for a picture of the last frame.
    #[arg(short, long)]
    output: PathBuf,
    /// Colour by `type` or by a dump column (e.g. `c_rho`, `vx`).
    #[arg(long, default_value = "type")]
    color: String,
    /// Colour map for a column: viridis, bluered, bluewhitered, grey.
    #[arg(long, default_value = "viridis")]
    map: String,
    /// Image width and height in pixels.
    #[arg(long, default_value_t = 600)]
    size: usize,
    /// Delay between GIF frames, in hundredths of a second.
    #[arg(long, default_value_t = 10)]
    delay: u16,
}

pub fn run(a: Args) -> Result<(), String> {
    let ext = a
        .output
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let pngs = a.files.iter().all(|f| {
        f.extension()
            .and_then(|e| e.to_str())
            .map(|e| e.eq_ignore_ascii_case("png"))
            .unwrap_or(false)
    });
    let colouring = if a.color == "type" {
        Colouring::Type
    } else {
        let map = ColorMap::from_name(&a.map).ok_or_else(|| {
            format!(
                "unknown colour map '{}' (viridis, bluered, bluewhitered, grey)",
                a.map
            )
        })?;
        Colouring::Field {
            name: a.color.clone(),
            map,
        }
    };
    let mut opts = AnimateOptions {
        colouring,
        delay_cs: a.delay,
        ..AnimateOptions::default()
    };
    opts.image.width = a.size;
    opts.image.height = a.size;
    match ext.as_str() {
        "gif" => {
            let n = if pngs {
                animate_pngs(&a.files, &a.output, a.delay)
            } else {
                animate_dumps(&a.files, &a.output, &opts)
            }
            .map_err(|e| e.to_string())?;
            println!("{}: {n} frames", a.output.display());
        }
        "png" | "ppm" => {
            if pngs {
                return Err(
                    "a picture is rendered from dump files; PNG frames only make a .gif".into(),
                );
            }
            let last = a.files.last().expect("clap requires one file");
            let frames = meniscus_io::read_dump(last).map_err(|e| e.to_string())?;
            let frame = frames
                .last()
                .ok_or_else(|| format!("{}: no frames", last.display()))?;
            let img = meniscus_io::render_dump_frame(frame, &last.display().to_string(), &opts)
                .map_err(|e| e.to_string())?;
            meniscus_io::write_image(&a.output, &img).map_err(|e| e.to_string())?;
            println!(
                "{}: step {} of {}",
                a.output.display(),
                frame.meta.step,
                last.display()
            );
        }
        _ => {
            return Err(format!(
                "{}: the output must end in .gif, .png or .ppm",
                a.output.display()
            ))
        }
    }
    Ok(())
}
