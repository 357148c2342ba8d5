//! Particles as filled discs, seen as LAMMPS `dump image` sees them.
//!
//! Camera (LAMMPS `Image::view_params`, orthographic case): the direction *to* the camera
//! is `d = (sin θ cos φ, sin θ sin φ, cos θ)` from `view θ φ`; `right = up × d`,
//! `screen_up = d × right` (both normalised; when `up ∥ d`, θ is nudged by 1e-6 as LAMMPS
//! does). The view is centred on the box centre (or `center` fractions), and the image
//! height spans `2 max(Lx, Ly, Lz) / zoom` world units. Discs are drawn far to near
//! (painter's order) with diameter `adiam` in world units.

use super::canvas::RgbImage;
use super::color::{contrast_color, lammps_type_color, ColorMap, Rgb};
use super::text::draw_text;
use crate::error::{IoError, Result};
use crate::format::fmt_g_prec;
use crate::frame::FrameMeta;
use plotters::style::text_anchor::{HPos, VPos};

/// The view of `dump image`: direction, up vector, zoom and centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Polar angle of the camera from +z, degrees, 0..=180 (LAMMPS default: 60).
    pub theta: f64,
    /// Azimuth of the camera from +x in the xy plane, degrees (LAMMPS default: 30).
    pub phi: f64,
    /// Up direction of the image (LAMMPS default: 0 0 1 in 3-D, 0 1 0 in 2-D).
    pub up: [f64; 3],
    /// Magnification, > 0 (default: 1).
    pub zoom: f64,
    /// Point looked at, as fractions of the box (LAMMPS `center s 0.5 0.5 0.5`).
    pub center: [f64; 3],
}

impl View {
    /// LAMMPS's defaults for a simulation of `dimension` 2 or 3. In 2-D the camera
    /// looks down the z axis with y up, whatever `view` says in LAMMPS scripts.
    pub fn lammps_default(dimension: u8) -> View {
        if dimension == 2 {
            View {
                theta: 0.0,
                phi: 0.0,
                up: [0.0, 1.0, 0.0],
                zoom: 1.0,
                center: [0.5; 3],
            }
        } else {
            View {
                theta: 60.0,
                phi: 30.0,
                up: [0.0, 0.0, 1.0],
                zoom: 1.0,
                center: [0.5; 3],
            }
        }
    }

    /// `view theta phi` of a LAMMPS script on top of the defaults for `dimension`.
    pub fn lammps(dimension: u8, theta: f64, phi: f64, zoom: f64) -> View {
        View {
            theta,
            phi,
            zoom,
            ..View::lammps_default(dimension)
        }
    }
}

/// How particles get their colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ColorBy<'a> {
    /// By atom type (1-based): [`ImageOptions::type_colors`], else LAMMPS's defaults.
    Type(&'a [i64]),
    /// One colour for all.
    Uniform(Rgb),
    /// By a per-particle value through a colour map, with a colour bar.
    Field {
        /// One value per particle.
        values: &'a [f64],
        /// Name shown above the colour bar.
        label: &'a str,
        /// Value range mapped to the ends of the map; `None` = min/max of the finite
        /// values (as LAMMPS's `amap min max`).
        range: Option<(f64, f64)>,
        /// The map.
        map: ColorMap,
    },
}

/// Everything about an image except the particles.
#[derive(Debug, Clone, PartialEq)]
pub struct ImageOptions {
    /// Pixels (default: 512, LAMMPS's default).
    pub width: usize,
    /// Pixels (default: 512).
    pub height: usize,
    /// Camera (default: [`View::lammps_default`] of 3-D).
    pub view: View,
    /// Disc diameter in world units (`adiam`) (default: 1).
    pub diameter: f64,
    /// Background (`dump_modify backcolor`) (default: black).
    pub background: Rgb,
    /// Colours of types 1, 2, ... overriding LAMMPS's defaults (`dump_modify acolor`)
    /// (default: empty).
    pub type_colors: Vec<Rgb>,
    /// Draw the colour bar with min/max labels when colouring by a field (default: true).
    pub colorbar: bool,
}

impl Default for ImageOptions {
    fn default() -> Self {
        ImageOptions {
            width: 512,
            height: 512,
            view: View::lammps_default(3),
            diameter: 1.0,
            background: [0, 0, 0],
            type_colors: Vec::new(),
            colorbar: true,
        }
    }
}

/// The orthographic camera derived from a [`View`] and a box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    right: [f64; 3],
    up: [f64; 3],
    dir: [f64; 3],
    center: [f64; 3],
    /// World units per pixel.
    pixel: f64,
    half_w: f64,
    half_h: f64,
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn normalized(a: [f64; 3]) -> Option<[f64; 3]> {
    let n = dot(a, a).sqrt();
    (n > 0.0 && n.is_finite()).then(|| [a[0] / n, a[1] / n, a[2] / n])
}

impl Camera {
    /// The camera for `view` of the box in `meta`, for a `width` x `height` image.
    pub fn new(view: &View, meta: &FrameMeta, width: usize, height: usize) -> Result<Camera> {
        if !(view.zoom > 0.0 && view.zoom.is_finite()) {
            return Err(IoError::invalid(
                "dump image zoom",
                format!("{} (must be > 0)", view.zoom),
            ));
        }
        if !(0.0..=180.0).contains(&view.theta) {
            return Err(IoError::invalid(
                "dump image view",
                format!("theta {} (must be 0..180 degrees)", view.theta),
            ));
        }
        if width == 0 || height == 0 {
            return Err(IoError::invalid(
                "image size",
                format!("{width} x {height}"),
            ));
        }
        let up = normalized(view.up)
            .ok_or_else(|| IoError::invalid("dump image up vector", "must not be zero"))?;
        let (theta, phi) = (view.theta.to_radians(), view.phi.to_radians());
        let from = |t: f64| [t.sin() * phi.cos(), t.sin() * phi.sin(), t.cos()];
        let mut dir = from(theta);
        const EPS: f64 = 1.0e-6;
        if dot(up, dir).abs() > 1.0 - EPS {
            dir = if theta == 0.0 {
                from(EPS)
            } else if theta == std::f64::consts::PI {
                from(theta - EPS)
            } else {
                from(theta + EPS)
            };
        }
        let right = normalized(cross(up, dir))
            .ok_or_else(|| IoError::invalid("dump image up vector", "parallel to the view"))?;
        let screen_up = normalized(cross(dir, right))
            .ok_or_else(|| IoError::invalid("dump image up vector", "parallel to the view"))?;
        let ext = meta.extent();
        let maxdel = 2.0 * ext[0].max(ext[1]).max(ext[2]);
        if !(maxdel > 0.0 && maxdel.is_finite()) {
            return Err(IoError::invalid("box", format!("extent {ext:?} is empty")));
        }
        let center = [
            meta.lo[0] + view.center[0] * ext[0],
            meta.lo[1] + view.center[1] * ext[1],
            meta.lo[2] + view.center[2] * ext[2],
        ];
        Ok(Camera {
            right,
            up: screen_up,
            dir,
            center,
            pixel: maxdel / (height as f64 * view.zoom),
            half_w: width as f64 / 2.0,
            half_h: height as f64 / 2.0,
        })
    }

    /// Pixel coordinates (x right, y down) and depth (larger = nearer the camera) of `p`.
    #[inline]
    pub fn project(&self, p: [f64; 3]) -> (f64, f64, f64) {
        let q = [
            p[0] - self.center[0],
            p[1] - self.center[1],
            p[2] - self.center[2],
        ];
        (
            self.half_w + dot(self.right, q) / self.pixel,
            self.half_h - dot(self.up, q) / self.pixel,
            dot(self.dir, q),
        )
    }

    /// World units per pixel.
    pub fn pixel_size(&self) -> f64 {
        self.pixel
    }
}

/// Renders particle images, keeping its buffers between frames.
#[derive(Debug, Default)]
pub struct Renderer {
    image: Option<RgbImage>,
    order: Vec<(f64, u32)>,
    colors: Vec<Rgb>,
}

impl Renderer {
    /// A renderer with empty buffers.
    pub fn new() -> Self {
        Renderer::default()
    }

    /// Draws the particles at `x`, `y`, `z` of the box in `meta` and returns the image.
    /// In 2-D (`meta.dimension == 2`) `z` may be empty.
    pub fn render(
        &mut self,
        meta: &FrameMeta,
        x: &[f64],
        y: &[f64],
        z: &[f64],
        color: &ColorBy,
        opts: &ImageOptions,
    ) -> Result<&RgbImage> {
        let n = x.len();
        check_len("y", y.len(), n)?;
        let flat = meta.dimension == 2 && z.is_empty();
        if !flat {
            check_len("z", z.len(), n)?;
        }
        let cam = Camera::new(&opts.view, meta, opts.width, opts.height)?;
        if !(opts.diameter > 0.0 && opts.diameter.is_finite()) {
            return Err(IoError::invalid(
                "adiam",
                format!("{} (must be > 0)", opts.diameter),
            ));
        }
        let radius_px = 0.5 * opts.diameter / cam.pixel_size();

        // per-particle colours
        self.colors.clear();
        let mut bar = None;
        match *color {
            ColorBy::Uniform(c) => self.colors.resize(n, c),
            ColorBy::Type(types) => {
                check_len("type", types.len(), n)?;
                self.colors.extend(types.iter().map(|&t| {
                    usize::try_from(t)
                        .ok()
                        .and_then(|t| t.checked_sub(1))
                        .and_then(|k| opts.type_colors.get(k).copied())
                        .unwrap_or_else(|| lammps_type_color(t))
                }));
            }
            ColorBy::Field {
                values,
                label,
                range,
                map,
            } => {
                check_len(label, values.len(), n)?;
                let (lo, hi) = match range {
                    Some(r) => r,
                    None => finite_range(values),
                };
                let lut = map.table();
                let span = if hi > lo { hi - lo } else { 1.0 };
                self.colors.extend(values.iter().map(|&v| {
                    if v.is_nan() {
                        [128, 128, 128]
                    } else {
                        let t = ((v - lo) / span).clamp(0.0, 1.0);
                        lut[(t * 255.0 + 0.5) as usize]
                    }
                }));
                if opts.colorbar {
                    bar = Some((lo, hi, label, map));
                }
            }
        }

        // painter's order: far first
        self.order.clear();
        self.order.reserve(n);
        let img = self
            .image
            .get_or_insert_with(|| RgbImage::new(opts.width, opts.height, opts.background));
        img.resize(opts.width, opts.height);
        img.clear(opts.background);
        if flat || meta.dimension == 2 {
            for i in 0..n {
                let zi = if flat { 0.0 } else { z[i] };
                let (px, py, _) = cam.project([x[i], y[i], zi]);
                img.fill_disc(px, py, radius_px, self.colors[i]);
            }
        } else {
            for i in 0..n {
                let (_, _, d) = cam.project([x[i], y[i], z[i]]);
                self.order.push((d, i as u32));
            }
            self.order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
            for &(_, i) in &self.order {
                let i = i as usize;
                let (px, py, _) = cam.project([x[i], y[i], z[i]]);
                img.fill_disc(px, py, radius_px, self.colors[i]);
            }
        }
        if let Some((lo, hi, label, map)) = bar {
            draw_colorbar(img, lo, hi, label, map, opts.background)?;
        }
        Ok(img)
    }
}

/// Renders one image (allocating; use a [`Renderer`] for series).
pub fn render_particles(
    meta: &FrameMeta,
    x: &[f64],
    y: &[f64],
    z: &[f64],
    color: &ColorBy,
    opts: &ImageOptions,
) -> Result<RgbImage> {
    let mut r = Renderer::new();
    r.render(meta, x, y, z, color, opts)?;
    Ok(r.image.take().expect("render sets the image"))
}

fn check_len(name: &str, found: usize, expected: usize) -> Result<()> {
    if found != expected {
        return Err(IoError::ColumnLength {
            name: name.to_string(),
            expected,
            found,
        });
    }
    Ok(())
}

/// Min and max of the finite values; (0, 1) when there are none.
fn finite_range(values: &[f64]) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for &v in values {
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if lo > hi {
        (0.0, 1.0)
    } else {
        (lo, hi)
    }
}

/// A vertical colour bar at the right edge, max at the top, with the field name above
/// and the max/min values beside its ends.
pub fn draw_colorbar(
    img: &mut RgbImage,
    lo: f64,
    hi: f64,
    label: &str,
    map: ColorMap,
    bg: Rgb,
) -> Result<()> {
    let (w, h) = (img.width as i64, img.height as i64);
    // 15 px text on LAMMPS's default 512 x 512, never below a readable 10 px
    let size = (h.min(w) as f64 * 15.0 / 512.0).max(10.0);
    let fg = contrast_color(bg);
    let bar_w = (w / 40).max(8);
    let bar_h = (h / 2).max(16);
    let margin = (w / 50).max(4);
    let x1 = w - margin - 1;
    let x0 = x1 - bar_w + 1;
    let y0 = (h - bar_h) / 2;
    let y1 = y0 + bar_h - 1;
    for y in y0..=y1 {
        let t = (y1 - y) as f64 / (bar_h - 1).max(1) as f64;
        img.fill_rect(x0, y, x1, y, map.at(t));
    }
    img.stroke_rect(x0 - 1, y0 - 1, x1 + 1, y1 + 1, fg);
    let gap = (0.3 * size).round() as i32;
    let (x0, x1, y0, y1) = (x0 as i32, x1 as i32, y0 as i32, y1 as i32);
    for (value, yc) in [(hi, y0), (lo, y1)] {
        let s = fmt_g_prec(value, 4);
        let at = (x0 - 1 - gap, yc);
        draw_text(img, at, (HPos::Right, VPos::Center), &s, size, fg)?;
    }
    let at = (x1 + 1, y0 - 1 - gap);
    draw_text(img, at, (HPos::Right, VPos::Bottom), label, size, fg)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn meta2d() -> FrameMeta {
        FrameMeta {
            dimension: 2,
            lo: [0.0, 0.0, -0.5],
            hi: [1.0, 1.0, 0.5],
            ..Default::default()
        }
    }

    #[test]
    fn two_particles_land_where_expected() {
        // 2-D box 1x1, zoom 2: the 100 px image spans 2*1/2 = 1 world unit, so the box
        // fills it exactly and 1 world unit = 100 px; (0.25, 0.75) -> pixel (25, 25).
        let opts = ImageOptions {
            width: 100,
            height: 100,
            view: View::lammps(2, 0.0, 0.0, 2.0),
            diameter: 0.1,
            ..Default::default()
        };
        let img = render_particles(
            &meta2d(),
            &[0.25, 0.75],
            &[0.75, 0.25],
            &[],
            &ColorBy::Type(&[1, 3]),
            &opts,
        )
        .unwrap();
        assert_eq!(img.pixel(25, 25), Some([255, 0, 0])); // type 1 red, upper left
        assert_eq!(img.pixel(29, 25), Some([255, 0, 0])); // inside radius 5 px
        assert_eq!(img.pixel(31, 25), Some([0, 0, 0])); // outside
        assert_eq!(img.pixel(75, 75), Some([0, 0, 255])); // type 3 blue, lower right
        assert_eq!(img.pixel(50, 50), Some([0, 0, 0]));
        assert_eq!(img.pixel(75, 25), Some([0, 0, 0]));
    }

    #[test]
    fn view_from_the_side_and_depth_order() {
        // 3-D, view 90 0: camera on +x looking along -x, up = z; screen right = +y.
        let meta = FrameMeta::new(0, [0.0; 3], [1.0; 3]);
        let opts = ImageOptions {
            width: 100,
            height: 100,
            view: View::lammps(3, 90.0, 0.0, 2.0),
            diameter: 0.2,
            background: [255, 255, 255],
            ..Default::default()
        };
        // same (y, z), different x: the one at larger x is nearer the camera and wins
        let img = render_particles(
            &meta,
            &[0.9, 0.1],
            &[0.5, 0.5],
            &[0.5, 0.5],
            &ColorBy::Type(&[2, 1]),
            &opts,
        )
        .unwrap();
        assert_eq!(img.pixel(50, 50), Some([0, 128, 0]));
        // y = 0.8 appears to the right, z = 0.8 above
        let img = render_particles(
            &meta,
            &[0.5, 0.5],
            &[0.8, 0.5],
            &[0.5, 0.8],
            &ColorBy::Type(&[1, 3]),
            &opts,
        )
        .unwrap();
        assert_eq!(img.pixel(80, 50), Some([255, 0, 0]));
        assert_eq!(img.pixel(50, 20), Some([0, 0, 255]));
    }

    #[test]
    fn field_colours_and_bar() {
        let opts = ImageOptions {
            width: 200,
            height: 200,
            view: View::lammps(2, 0.0, 0.0, 2.0),
            diameter: 0.1,
            ..Default::default()
        };
        let img = render_particles(
            &meta2d(),
            &[0.2, 0.5],
            &[0.5, 0.5],
            &[],
            &ColorBy::Field {
                values: &[1.0, 3.0],
                label: "rho",
                range: None,
                map: ColorMap::Viridis,
            },
            &opts,
        )
        .unwrap();
        assert_eq!(img.pixel(40, 100), Some(ColorMap::Viridis.at(0.0)));
        assert_eq!(img.pixel(100, 100), Some(ColorMap::Viridis.at(1.0)));
        // the bar's top is the max colour
        let bar_x = 200 - 4 - 3;
        assert_eq!(img.pixel(bar_x, 50), Some(ColorMap::Viridis.at(1.0)));
        // the labels are white-on-black text (grey where anti-aliased): the max "3" left of
        // the bar's top end, the min "1" left of its bottom end, "rho" above it; the bar's
        // outline (x = 187..196, y = 49..150) is left out of the count
        let text = |xs: std::ops::Range<usize>, ys: std::ops::Range<usize>| {
            ys.flat_map(|y| xs.clone().map(move |x| (x, y)))
                .filter(|&(x, y)| {
                    let [r, g, b] = img.pixel(x, y).unwrap();
                    r > 100 && r == g && g == b
                })
                .count()
        };
        assert!(text(160..186, 40..60) > 6, "max label");
        assert!(text(160..186, 140..160) > 6, "min label");
        assert!(text(150..198, 20..48) > 20, "field name");
        assert_eq!(
            text(150..186, 70..130),
            0,
            "nothing beside the middle of the bar"
        );
    }

    #[test]
    fn bad_input_is_an_error() {
        let opts = ImageOptions::default();
        let e = render_particles(
            &meta2d(),
            &[0.0],
            &[],
            &[],
            &ColorBy::Uniform([1, 2, 3]),
            &opts,
        )
        .unwrap_err();
        assert!(e.to_string().contains("'y'"), "{e}");
        let bad = ImageOptions {
            view: View {
                zoom: 0.0,
                ..View::lammps_default(3)
            },
            ..Default::default()
        };
        assert!(
            render_particles(&meta2d(), &[], &[], &[], &ColorBy::Uniform([0; 3]), &bad).is_err()
        );
    }
}
