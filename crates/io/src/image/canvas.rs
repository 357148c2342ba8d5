//! An RGB8 image buffer with the few drawing operations the particle renderer needs:
//! filled discs (scanline spans) and rectangles. Text goes through [`super::text`].

use super::color::Rgb;

/// An 8-bit RGB image, rows from top to bottom, 3 bytes per pixel.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RgbImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `width * height * 3` bytes, row-major, top row first.
    pub data: Vec<u8>,
}

impl RgbImage {
    /// A `width` x `height` image filled with `background`.
    pub fn new(width: usize, height: usize, background: Rgb) -> Self {
        let mut img = RgbImage {
            width,
            height,
            data: vec![0; width * height * 3],
        };
        img.clear(background);
        img
    }

    /// Fills the whole image with one colour.
    pub fn clear(&mut self, c: Rgb) {
        if c[0] == c[1] && c[1] == c[2] {
            self.data.fill(c[0]);
        } else {
            for px in self.data.chunks_exact_mut(3) {
                px.copy_from_slice(&c);
            }
        }
    }

    /// Resizes (contents undefined afterwards; call [`RgbImage::clear`]).
    pub fn resize(&mut self, width: usize, height: usize) {
        self.width = width;
        self.height = height;
        self.data.resize(width * height * 3, 0);
    }

    /// The colour at (x, y); `None` outside the image.
    pub fn pixel(&self, x: usize, y: usize) -> Option<Rgb> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = (y * self.width + x) * 3;
        Some([self.data[i], self.data[i + 1], self.data[i + 2]])
    }

    /// Sets (x, y) when it is inside the image.
    #[inline]
    pub fn put(&mut self, x: i64, y: i64, c: Rgb) {
        if x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height {
            let i = (y as usize * self.width + x as usize) * 3;
            self.data[i..i + 3].copy_from_slice(&c);
        }
    }

    /// Fills the horizontal span `x0..=x1` of row `y` (clipped) from `pat`, the colour
    /// repeated 16 times (see [`pattern`]).
    #[inline]
    fn span_pat(&mut self, y: i64, x0: i64, x1: i64, pat: &[u8; 48]) {
        if y < 0 || y as usize >= self.height {
            return;
        }
        let x0 = x0.max(0);
        let x1 = x1.min(self.width as i64 - 1);
        if x0 > x1 {
            return;
        }
        let row = y as usize * self.width;
        let s = &mut self.data[(row + x0 as usize) * 3..(row + x1 as usize + 1) * 3];
        let mut chunks = s.chunks_exact_mut(48);
        for ch in &mut chunks {
            ch.copy_from_slice(pat);
        }
        let rem = chunks.into_remainder();
        let k = rem.len();
        rem.copy_from_slice(&pat[..k]);
    }

    #[inline]
    fn span(&mut self, y: i64, x0: i64, x1: i64, c: Rgb) {
        self.span_pat(y, x0, x1, &pattern(c));
    }

    /// Fills a disc of radius `r` pixels centred at (`cx`, `cy`) (pixel units, y down;
    /// pixel (i, j) covers `i..i+1`, `j..j+1`). A pixel is inside when its centre is.
    /// Discs smaller than a pixel still set the pixel under their centre.
    pub fn fill_disc(&mut self, cx: f64, cy: f64, r: f64, c: Rgb) {
        if !(cx.is_finite() && cy.is_finite() && r.is_finite()) {
            return;
        }
        let (w, h) = (self.width as f64, self.height as f64);
        if cx + r < 0.0 || cy + r < 0.0 || cx - r > w || cy - r > h {
            return;
        }
        let r2 = r * r;
        let pat = pattern(c);
        // floor/ceil by hand: without SSE4.1 the std ones are library calls, and this
        // loop runs once per row of every disc
        let y0 = ceil_i(cy - r - 0.5).max(0);
        let y1 = floor_i(cy + r - 0.5).min(self.height as i64 - 1);
        let mut any = false;
        for y in y0..=y1 {
            let dy = y as f64 + 0.5 - cy;
            let rem = r2 - dy * dy;
            if rem < 0.0 {
                continue;
            }
            let half = rem.sqrt();
            let x0 = ceil_i(cx - half - 0.5);
            let x1 = floor_i(cx + half - 0.5);
            if x0 <= x1 {
                self.span_pat(y, x0, x1, &pat);
                any = true;
            }
        }
        if !any {
            self.put(floor_i(cx), floor_i(cy), c);
        }
    }

    /// Fills the rectangle with corners (x0, y0) and (x1, y1), both included (clipped).
    pub fn fill_rect(&mut self, x0: i64, y0: i64, x1: i64, y1: i64, c: Rgb) {
        for y in y0.min(y1)..=y0.max(y1) {
            self.span(y, x0.min(x1), x0.max(x1), c);
        }
    }

    /// One-pixel outline of a rectangle, corners included.
    pub fn stroke_rect(&mut self, x0: i64, y0: i64, x1: i64, y1: i64, c: Rgb) {
        self.fill_rect(x0, y0, x1, y0, c);
        self.fill_rect(x0, y1, x1, y1, c);
        self.fill_rect(x0, y0, x0, y1, c);
        self.fill_rect(x1, y0, x1, y1, c);
    }
}

/// `floor(v)` as an integer, for |v| well inside the i64 range (callers clip first).
#[inline]
fn floor_i(v: f64) -> i64 {
    let t = v as i64;
    if (t as f64) > v {
        t - 1
    } else {
        t
    }
}

/// `ceil(v)` as an integer, for |v| well inside the i64 range.
#[inline]
fn ceil_i(v: f64) -> i64 {
    let t = v as i64;
    if (t as f64) < v {
        t + 1
    } else {
        t
    }
}

/// The colour repeated 16 times, for filling spans 16 pixels at a time.
#[inline]
fn pattern(c: Rgb) -> [u8; 48] {
    let mut p = [0u8; 48];
    for px in p.chunks_exact_mut(3) {
        px.copy_from_slice(&c);
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn disc_covers_centres_only() {
        let mut img = RgbImage::new(20, 20, [0, 0, 0]);
        img.fill_disc(10.0, 10.0, 3.0, [255, 0, 0]);
        assert_eq!(img.pixel(10, 10), Some([255, 0, 0]));
        assert_eq!(img.pixel(7, 10), Some([255, 0, 0])); // centre 7.5 is 2.5 away
        assert_eq!(img.pixel(6, 10), Some([0, 0, 0])); // centre 6.5 is 3.5 away
        assert_eq!(img.pixel(12, 12), Some([0, 0, 0])); // (2.5,2.5): 3.54 > 3 -> outside
        let count = img.data.chunks(3).filter(|p| p[0] == 255).count();
        // pixel centres at half-integers within radius 3 of (10,10): 32
        assert_eq!(count, 32);
        // tiny and off-image discs must not panic
        img.fill_disc(-100.0, 5.0, 2.0, [1, 1, 1]);
        img.fill_disc(19.9, 19.9, 0.1, [0, 255, 0]);
        assert_eq!(img.pixel(19, 19), Some([0, 255, 0]));
        img.fill_disc(f64::NAN, 1.0, 1.0, [1, 1, 1]);
    }

    #[test]
    fn rectangles_are_clipped() {
        let mut img = RgbImage::new(10, 6, [255, 255, 255]);
        img.fill_rect(-3, -2, 2, 1, [0, 0, 0]);
        img.stroke_rect(5, 2, 20, 20, [255, 0, 0]);
        assert_eq!(img.pixel(0, 0), Some([0, 0, 0]));
        assert_eq!(img.pixel(2, 1), Some([0, 0, 0]));
        assert_eq!(img.pixel(3, 1), Some([255, 255, 255]));
        assert_eq!(img.pixel(5, 4), Some([255, 0, 0])); // left edge
        assert_eq!(img.pixel(9, 2), Some([255, 0, 0])); // top edge
        assert_eq!(img.pixel(7, 4), Some([255, 255, 255])); // inside the outline
    }
}
