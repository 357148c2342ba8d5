//! Animated GIF from a sequence of RGB frames.
//!
//! Palette per frame: when a frame has at most 256 distinct colours (typical for particles
//! coloured by type, plus text) they are used exactly. Otherwise the frame is mapped to a
//! fixed 6x7x6 colour cube plus 4 greys (no dithering, so flat areas stay flat and the
//! LZW data stays small).

use crate::error::{IoError, Result};
use crate::image::RgbImage;
use std::borrow::Cow;
use std::collections::HashMap;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Options of an animated GIF.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GifOptions {
    /// Time each frame is shown, in hundredths of a second (default: 10).
    pub delay_cs: u16,
    /// Loop forever (default: true); false plays once.
    pub repeat: bool,
}

impl Default for GifOptions {
    fn default() -> Self {
        GifOptions {
            delay_cs: 10,
            repeat: true,
        }
    }
}

/// Writes frames of equal size into one animated GIF.
pub struct GifWriter<W: Write> {
    encoder: gif::Encoder<W>,
    name: PathBuf,
    width: u16,
    height: u16,
    opts: GifOptions,
    indices: Vec<u8>,
    frames: usize,
}

impl GifWriter<BufWriter<File>> {
    /// Creates the file `path` for a `width` x `height` animation.
    pub fn create(
        path: impl AsRef<Path>,
        width: usize,
        height: usize,
        opts: GifOptions,
    ) -> Result<Self> {
        let path = path.as_ref();
        let f = crate::series::create(path)?;
        GifWriter::new(BufWriter::new(f), path, width, height, opts)
    }
}

impl<W: Write> GifWriter<W> {
    /// A writer into any byte sink; `name` is used in error messages.
    pub fn new(
        w: W,
        name: impl Into<PathBuf>,
        width: usize,
        height: usize,
        opts: GifOptions,
    ) -> Result<Self> {
        let name = name.into();
        let dim = |v: usize, what: &str| {
            u16::try_from(v).ok().filter(|&v| v > 0).ok_or_else(|| {
                IoError::invalid("GIF size", format!("{what} {v} (must be 1..=65535)"))
            })
        };
        let (width, height) = (dim(width, "width")?, dim(height, "height")?);
        let mut encoder =
            gif::Encoder::new(w, width, height, &[]).map_err(|e| enc_err(&name, e))?;
        if opts.repeat {
            encoder
                .set_repeat(gif::Repeat::Infinite)
                .map_err(|e| enc_err(&name, e))?;
        }
        Ok(GifWriter {
            encoder,
            name,
            width,
            height,
            opts,
            indices: Vec::new(),
            frames: 0,
        })
    }

    /// Appends one frame; it must have the size given at creation.
    pub fn add_frame(&mut self, img: &RgbImage) -> Result<()> {
        if img.width != self.width as usize || img.height != self.height as usize {
            return Err(IoError::invalid(
                "GIF frame",
                format!(
                    "{} x {} differs from the animation size {} x {}",
                    img.width, img.height, self.width, self.height
                ),
            ));
        }
        let palette = quantize(img, &mut self.indices);
        let frame = gif::Frame {
            width: self.width,
            height: self.height,
            delay: self.opts.delay_cs,
            buffer: Cow::Borrowed(&self.indices),
            palette: Some(palette),
            ..gif::Frame::default()
        };
        self.encoder
            .write_frame(&frame)
            .map_err(|e| enc_err(&self.name, e))?;
        self.frames += 1;
        Ok(())
    }

    /// Frames written so far.
    pub fn frame_count(&self) -> usize {
        self.frames
    }

    /// Writes the trailer and returns the sink.
    pub fn finish(self) -> Result<W> {
        let name = self.name;
        let mut w = self.encoder.into_inner().map_err(|e| enc_err(&name, e))?;
        w.flush().map_err(|e| IoError::io(&name, e))?;
        Ok(w)
    }
}

fn enc_err(name: &Path, e: impl std::fmt::Display) -> IoError {
    IoError::Encode {
        path: name.to_path_buf(),
        format: "GIF",
        message: e.to_string(),
    }
}

/// Fills `indices` with one palette index per pixel and returns the palette (RGB bytes).
fn quantize(img: &RgbImage, indices: &mut Vec<u8>) -> Vec<u8> {
    indices.clear();
    indices.reserve(img.width * img.height);
    let mut map: HashMap<[u8; 3], u8> = HashMap::new();
    let mut palette = Vec::with_capacity(256 * 3);
    let mut last: Option<([u8; 3], u8)> = None;
    let mut exact = true;
    for px in img.data.chunks_exact(3) {
        let c = [px[0], px[1], px[2]];
        if let Some((lc, li)) = last {
            if lc == c {
                indices.push(li);
                continue;
            }
        }
        let idx = match map.get(&c) {
            Some(&i) => i,
            None => {
                if map.len() == 256 {
                    exact = false;
                    break;
                }
                let i = map.len() as u8;
                map.insert(c, i);
                palette.extend_from_slice(&c);
                i
            }
        };
        indices.push(idx);
        last = Some((c, idx));
    }
    if exact {
        return palette;
    }
    // fixed palette: 6 red x 7 green x 6 blue levels, then 4 greys
    indices.clear();
    let mut palette = Vec::with_capacity(256 * 3);
    for r in 0..6u32 {
        for g in 0..7u32 {
            for b in 0..6u32 {
                palette.extend_from_slice(&[
                    (r * 255 / 5) as u8,
                    (g * 255 / 6) as u8,
                    (b * 255 / 5) as u8,
                ]);
            }
        }
    }
    for v in [64u8, 96, 160, 192] {
        palette.extend_from_slice(&[v, v, v]);
    }
    for px in img.data.chunks_exact(3) {
        let (r, g, b) = (px[0] as u32, px[1] as u32, px[2] as u32);
        let (ri, gi, bi) = (
            (r * 5 + 127) / 255,
            (g * 6 + 127) / 255,
            (b * 5 + 127) / 255,
        );
        indices.push((ri * 42 + gi * 6 + bi) as u8);
    }
    palette
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_and_fixed_palettes() {
        let mut img = RgbImage::new(4, 4, [0, 0, 0]);
        img.put(1, 1, [255, 0, 0]);
        let mut idx = Vec::new();
        let pal = quantize(&img, &mut idx);
        assert_eq!(pal, vec![0, 0, 0, 255, 0, 0]);
        assert_eq!(idx[5], 1);
        // 300 distinct colours -> fixed cube
        let mut big = RgbImage::new(300, 1, [0, 0, 0]);
        for x in 0..300 {
            big.put(x, 0, [(x % 256) as u8, (x / 2) as u8, 7]);
        }
        let pal = quantize(&big, &mut idx);
        assert_eq!(pal.len(), 256 * 3);
        assert_eq!(idx.len(), 300);
        assert_eq!(
            &pal[idx[255] as usize * 3..idx[255] as usize * 3 + 3],
            &[255, 127, 0]
        );
    }
}
