//! Images: an RGB buffer, a particle renderer in the manner of LAMMPS `dump image`, text
//! in a bundled TrueType font, colour maps, and PNG / binary PPM (P6) output.
//!
//! Speed: each disc is filled span by span inside its own bounding rows, so the cost is
//! the covered area plus one clear of the image per frame.

mod canvas;
mod color;
mod render;
pub(crate) mod text;

pub use canvas::RgbImage;
pub use color::{contrast_color, lammps_type_color, named_color, ColorMap, Rgb};
pub use render::{draw_colorbar, render_particles, Camera, ColorBy, ImageOptions, Renderer, View};

use crate::error::{IoError, Result};
use std::io::Write;
use std::path::Path;

/// Image file formats chosen by file name ending.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageFormat {
    /// `.png`
    Png,
    /// `.ppm`: binary P6, what LAMMPS writes by default.
    Ppm,
}

impl ImageFormat {
    /// The format for `path` by its ending (case-insensitive).
    pub fn from_path(path: &Path) -> Result<ImageFormat> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        match ext.as_str() {
            "png" => Ok(ImageFormat::Png),
            "ppm" => Ok(ImageFormat::Ppm),
            _ => Err(IoError::UnsupportedFormat {
                path: path.to_path_buf(),
                ext,
                supported: ".png, .ppm",
            }),
        }
    }
}

/// Writes `img` as PNG or PPM, chosen by the ending of `path`.
pub fn write_image(path: impl AsRef<Path>, img: &RgbImage) -> Result<()> {
    let path = path.as_ref();
    let format = ImageFormat::from_path(path)?;
    let bytes = match format {
        ImageFormat::Png => encode_png(img).map_err(|message| IoError::Encode {
            path: path.to_path_buf(),
            format: "PNG",
            message,
        })?,
        ImageFormat::Ppm => encode_ppm(img),
    };
    let mut f = crate::series::create(path)?;
    f.write_all(&bytes).map_err(|e| IoError::io(path, e))
}

/// The image as binary PPM (P6) bytes.
pub fn encode_ppm(img: &RgbImage) -> Vec<u8> {
    let header = format!("P6\n{} {}\n255\n", img.width, img.height);
    let mut out = Vec::with_capacity(header.len() + img.data.len());
    out.extend_from_slice(header.as_bytes());
    out.extend_from_slice(&img.data);
    out
}

/// The image as PNG bytes (8-bit RGB, fast deflate).
pub fn encode_png(img: &RgbImage) -> std::result::Result<Vec<u8>, String> {
    let (w, h) = (
        u32::try_from(img.width).map_err(|_| "image too wide".to_string())?,
        u32::try_from(img.height).map_err(|_| "image too high".to_string())?,
    );
    if w == 0 || h == 0 {
        return Err(format!("empty image {w} x {h}"));
    }
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Fast);
        let mut writer = enc.write_header().map_err(|e| e.to_string())?;
        writer
            .write_image_data(&img.data)
            .map_err(|e| e.to_string())?;
        writer.finish().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ppm_layout_and_format_choice() {
        let mut img = RgbImage::new(2, 1, [0, 0, 0]);
        img.put(1, 0, [1, 2, 3]);
        assert_eq!(
            encode_ppm(&img),
            b"P6\n2 1\n255\n\0\0\0\x01\x02\x03".to_vec()
        );
        assert_eq!(
            ImageFormat::from_path(Path::new("a.PNG")).unwrap(),
            ImageFormat::Png
        );
        let e = ImageFormat::from_path(Path::new("img.jpg")).unwrap_err();
        assert_eq!(
            e.to_string(),
            "img.jpg: unsupported file type 'jpg' (supported: .png, .ppm)"
        );
    }
}
