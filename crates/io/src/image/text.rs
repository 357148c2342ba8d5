//! Text in images: the bundled DejaVu Sans (`assets/`), rasterised by plotters through
//! ab_glyph, so that labels need no system fonts.

use super::canvas::RgbImage;
use super::color::Rgb;
use crate::error::{IoError, Result};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{register_font, FontFamily, FontStyle};
use std::sync::Once;

/// The font file, compiled in.
static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// Registers the bundled font as plotters' "sans-serif" (once per process).
pub(crate) fn ensure_font() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        // the bytes are fixed at compile time: a failure is a broken build, not bad input
        if register_font("sans-serif", FontStyle::Normal, DEJAVU_SANS).is_err() {
            panic!("the bundled DejaVuSans.ttf does not parse");
        }
    });
}

/// The bundled font at `size` pixels (plotters' size: ascent plus descent).
pub(crate) fn sans(size: f64) -> FontDesc<'static> {
    ensure_font();
    FontDesc::new(FontFamily::SansSerif, size, FontStyle::Normal)
}

/// The colour as plotters takes it.
pub(crate) fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// Draws `text` anti-aliased into `img` at (x, y), which is the point of the text's box
/// named by `h` and `v` (e.g. right end, vertical centre).
pub(crate) fn draw_text(
    img: &mut RgbImage,
    (x, y): (i32, i32),
    (h, v): (HPos, VPos),
    text: &str,
    size: f64,
    color: Rgb,
) -> Result<()> {
    let (w, ht) = (img.width as u32, img.height as u32);
    let color = rgb(color);
    let style = TextStyle::from(sans(size))
        .color(&color)
        .pos(Pos::new(h, v));
    let area = BitMapBackend::with_buffer(&mut img.data, (w, ht)).into_drawing_area();
    area.draw_text(text, &style, (x, y))
        .map_err(|e| IoError::invalid("text", e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_drawn_where_anchored() {
        let mut img = RgbImage::new(120, 40, [255, 255, 255]);
        draw_text(
            &mut img,
            (60, 20),
            (HPos::Center, VPos::Center),
            "Rg 0.5",
            20.0,
            [0, 0, 0],
        )
        .unwrap();
        let dark: Vec<(usize, usize)> = (0..40)
            .flat_map(|y| (0..120).map(move |x| (x, y)))
            .filter(|&(x, y)| img.pixel(x, y).unwrap()[0] < 128)
            .collect();
        assert!(dark.len() > 60, "{} dark pixels", dark.len());
        // centred: ink on both sides of the anchor, and none near the image's edges
        assert!(dark.iter().any(|p| p.0 < 45) && dark.iter().any(|p| p.0 > 75));
        assert!(dark
            .iter()
            .all(|p| p.0 > 10 && p.0 < 110 && p.1 > 2 && p.1 < 38));
        // anti-aliased: some grey between ink and paper
        assert!((0..40).any(|y| (0..120).any(|x| {
            let p = img.pixel(x, y).unwrap()[0];
            p > 40 && p < 215
        })));
    }
}
