//! Animations of a run: the frames of dump files (or already rendered PNG frames) into one
//! animated GIF, as `meniscus render FILES... -o run.gif` makes them.

use crate::dump_read::{DumpFrame, DumpReader};
use crate::error::{IoError, Result};
use crate::gif_anim::{GifOptions, GifWriter};
use crate::image::{ColorBy, ColorMap, ImageOptions, Renderer, RgbImage, View};
use std::path::Path;

/// What colours the particles.
#[derive(Debug, Clone, PartialEq)]
pub enum Colouring {
    /// By atom type (column `type`).
    Type,
    /// By a column of the dump through a colour map; the range is the same for every frame
    /// (min and max over the whole run) so that colours compare between frames.
    Field {
        /// Column name, e.g. `c_rho_peratom` or `vx`.
        name: String,
        /// The map.
        map: ColorMap,
    },
}

/// Options of [`animate_dumps`].
#[derive(Debug, Clone, PartialEq)]
pub struct AnimateOptions {
    /// Image size, background, colour bar (default: 600×600, white background). `view` and
    /// `diameter` are filled in from the data unless `keep_view` is set.
    pub image: ImageOptions,
    /// Colouring (default: by type).
    pub colouring: Colouring,
    /// Delay between frames in hundredths of a second (default: 10).
    pub delay_cs: u16,
    /// 2 or 3; `None` detects 2-D when every z of the first frame is equal (default: `None`).
    pub dimension: Option<u8>,
    /// Use `image.view` and `image.diameter` as given (default: false: a view of the whole
    /// box and discs as wide as the mean particle spacing).
    pub keep_view: bool,
}

impl Default for AnimateOptions {
    fn default() -> Self {
        AnimateOptions {
            image: ImageOptions {
                width: 600,
                height: 600,
                background: [255, 255, 255],
                ..ImageOptions::default()
            },
            colouring: Colouring::Type,
            delay_cs: 10,
            dimension: None,
            keep_view: false,
        }
    }
}

/// Positions of a frame: `x y z`, or the scaled `xs ys zs` converted with the box.
fn positions(f: &DumpFrame, source: &str) -> Result<[Vec<f64>; 3]> {
    let names = [["x", "xs", "xu"], ["y", "ys", "yu"], ["z", "zs", "zu"]];
    let mut out: [Vec<f64>; 3] = Default::default();
    for (a, alts) in names.iter().enumerate() {
        let found = alts.iter().find_map(|n| f.column_f64(n).map(|v| (n, v)));
        match found {
            Some((n, v)) if n.ends_with('s') => {
                let (lo, len) = (f.meta.lo[a], f.meta.hi[a] - f.meta.lo[a]);
                out[a] = v.into_iter().map(|s| lo + s * len).collect();
            }
            Some((_, v)) => out[a] = v,
            None if a == 2 => out[a] = vec![0.0; f.len()],
            None => {
                return Err(IoError::invalid(
                    "dump",
                    format!(
                        "{source}: frame at step {} has no {} column",
                        f.meta.step,
                        alts.join("/")
                    ),
                ))
            }
        }
    }
    Ok(out)
}

/// Dimension (given, or 2 when every z of `f` is equal) and the image options with a view of
/// the whole box and discs as wide as the mean spacing (unless `keep_view`).
fn frame_setup(f: &DumpFrame, opts: &AnimateOptions) -> (u8, ImageOptions) {
    let dim = opts.dimension.unwrap_or_else(|| {
        let z = f.column_f64("z").unwrap_or_default();
        if z.windows(2).all(|w| w[0] == w[1]) {
            2
        } else {
            3
        }
    });
    let mut image = opts.image.clone();
    if !opts.keep_view {
        image.view = View::lammps_default(dim);
        // LAMMPS's zoom 1 fits the box's bounding sphere; a flat box then fills half the
        // picture, so zoom in to about 90 % of its width
        image.view.zoom = if dim == 2 { 1.8 } else { 1.2 };
        let vol: f64 = (0..dim as usize)
            .map(|a| f.meta.hi[a] - f.meta.lo[a])
            .product();
        image.diameter = (vol / f.len().max(1) as f64).powf(1.0 / dim as f64);
    }
    (dim, image)
}

/// The colour range of `name` over `frames` (finite values only).
fn field_range<'a>(
    frames: impl Iterator<Item = (&'a DumpFrame, &'a str)>,
    name: &str,
) -> Result<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (f, src) in frames {
        let v = f.column_f64(name).ok_or_else(|| {
            IoError::invalid(
                "render",
                format!("{src}: no column '{name}' at step {}", f.meta.step),
            )
        })?;
        for x in v.into_iter().filter(|x| x.is_finite()) {
            lo = lo.min(x);
            hi = hi.max(x);
        }
    }
    Ok((lo, hi))
}

/// Draws one dump frame.
fn draw<'r>(
    renderer: &'r mut Renderer,
    f: &DumpFrame,
    source: &str,
    dim: u8,
    range: Option<(f64, f64)>,
    colouring: &Colouring,
    image: &ImageOptions,
) -> Result<&'r RgbImage> {
    let mut meta = f.meta;
    meta.dimension = dim;
    let [x, y, z] = positions(f, source)?;
    let types: Vec<i64>;
    let values: Vec<f64>;
    let color = match colouring {
        Colouring::Type => {
            types = match f.column("type") {
                Some(c) => c.to_f64().into_iter().map(|t| t as i64).collect(),
                None => vec![1; f.len()],
            };
            ColorBy::Type(&types)
        }
        Colouring::Field { name, map } => {
            values = f.column_f64(name).ok_or_else(|| {
                IoError::invalid(
                    "render",
                    format!("{source}: no column '{name}' at step {}", f.meta.step),
                )
            })?;
            ColorBy::Field {
                values: &values,
                label: name,
                range,
                map: *map,
            }
        }
    };
    renderer.render(
        &meta,
        &x,
        &y,
        if dim == 2 { &[] } else { &z },
        &color,
        image,
    )
}

/// Renders one dump frame as a picture (the colour range is that frame's own).
pub fn render_dump_frame(
    frame: &DumpFrame,
    source: &str,
    opts: &AnimateOptions,
) -> Result<RgbImage> {
    let range = match &opts.colouring {
        Colouring::Type => None,
        Colouring::Field { name, .. } => Some(field_range(std::iter::once((frame, source)), name)?),
    };
    let (dim, image) = frame_setup(frame, opts);
    let mut renderer = Renderer::new();
    Ok(draw(
        &mut renderer,
        frame,
        source,
        dim,
        range,
        &opts.colouring,
        &image,
    )?
    .clone())
}

/// Renders every frame of the dump files `paths` (in file order, then frame order) into the
/// animated GIF `out`, with one colour range for the whole run. Returns the number of frames.
pub fn animate_dumps(
    paths: &[impl AsRef<Path>],
    out: impl AsRef<Path>,
    opts: &AnimateOptions,
) -> Result<usize> {
    let mut frames: Vec<(DumpFrame, String)> = Vec::new();
    for p in paths {
        let name = p.as_ref().display().to_string();
        for f in DumpReader::open(p.as_ref())? {
            frames.push((f?, name.clone()));
        }
    }
    if frames.is_empty() {
        return Err(IoError::invalid("render", "no frames in the given files"));
    }
    let range = match &opts.colouring {
        Colouring::Type => None,
        Colouring::Field { name, .. } => Some(field_range(
            frames.iter().map(|(f, s)| (f, s.as_str())),
            name,
        )?),
    };
    let (dim, image) = frame_setup(&frames[0].0, opts);
    let mut gif = GifWriter::create(
        out.as_ref(),
        image.width,
        image.height,
        GifOptions {
            delay_cs: opts.delay_cs,
            repeat: true,
        },
    )?;
    let mut renderer = Renderer::new();
    for (f, src) in &frames {
        let img = draw(&mut renderer, f, src, dim, range, &opts.colouring, &image)?;
        gif.add_frame(img)?;
    }
    let n = gif.frame_count();
    gif.finish()?;
    Ok(n)
}

/// Decodes a PNG file into an RGB image (RGB, RGBA, grey and palette PNGs of 8 bits).
pub fn read_png(path: impl AsRef<Path>) -> Result<RgbImage> {
    let path = path.as_ref();
    let file = std::fs::File::open(path).map_err(|e| IoError::io(path, e))?;
    let mut dec = png::Decoder::new(std::io::BufReader::new(file));
    dec.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let bad = |m: String| IoError::invalid("png", format!("{}: {m}", path.display()));
    let mut reader = dec.read_info().map_err(|e| bad(e.to_string()))?;
    let mut buf = vec![
        0;
        reader
            .output_buffer_size()
            .ok_or_else(|| bad("image too large".into()))?
    ];
    let info = reader
        .next_frame(&mut buf)
        .map_err(|e| bad(e.to_string()))?;
    let (w, h) = (info.width as usize, info.height as usize);
    let ch = info.color_type.samples();
    let mut img = RgbImage::new(w, h, [0, 0, 0]);
    for yy in 0..h {
        for xx in 0..w {
            let k = (yy * w + xx) * ch;
            let px = match ch {
                1 | 2 => [buf[k]; 3],
                _ => [buf[k], buf[k + 1], buf[k + 2]],
            };
            img.put(xx as i64, yy as i64, px);
        }
    }
    Ok(img)
}

/// Assembles PNG frames (all of one size) into the animated GIF `out`. Returns the number of frames.
pub fn animate_pngs(
    paths: &[impl AsRef<Path>],
    out: impl AsRef<Path>,
    delay_cs: u16,
) -> Result<usize> {
    let Some(first) = paths.first() else {
        return Err(IoError::invalid("render", "no frames given"));
    };
    let img0 = read_png(first)?;
    let mut gif = GifWriter::create(
        out.as_ref(),
        img0.width,
        img0.height,
        GifOptions {
            delay_cs,
            repeat: true,
        },
    )?;
    gif.add_frame(&img0)?;
    for p in &paths[1..] {
        let img = read_png(p)?;
        if (img.width, img.height) != (img0.width, img0.height) {
            return Err(IoError::invalid(
                "render",
                format!(
                    "{} is {}×{}, the first frame is {}×{}",
                    p.as_ref().display(),
                    img.width,
                    img.height,
                    img0.width,
                    img0.height
                ),
            ));
        }
        gif.add_frame(&img)?;
    }
    let n = gif.frame_count();
    gif.finish()?;
    Ok(n)
}
