//! Line plots of time series into an image (PNG or PPM through [`write_image`]): axes
//! with "nice" ticks (1, 2, 5 x 10^k), numeric tick labels, light grid, axis labels, a
//! title and a legend, drawn with the built-in bitmap font.

use crate::error::{IoError, Result};
use crate::format::fmt_g_prec;
use crate::image::font::{text_height, text_width};
use crate::image::{write_image, Rgb, RgbImage};
use std::path::Path;

/// One line of a plot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Series<'a> {
    /// Legend text (empty: not listed in the legend).
    pub label: &'a str,
    /// Abscissae.
    pub x: &'a [f64],
    /// Ordinates, as many as `x`.
    pub y: &'a [f64],
    /// Line colour (default: the next of a 10-colour cycle).
    pub color: Option<Rgb>,
}

/// Look of a plot.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotOptions {
    /// Title above the plot (default: empty).
    pub title: String,
    /// Label under the x axis (default: empty).
    pub xlabel: String,
    /// Label left of the y axis, reading upwards (default: empty).
    pub ylabel: String,
    /// Pixels (default: 800).
    pub width: usize,
    /// Pixels (default: 600).
    pub height: usize,
    /// Fixed x range (default: the data's range).
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range (default: the data's range, padded by 5 %).
    pub y_range: Option<(f64, f64)>,
    /// Line width in pixels (default: 2).
    pub line_width: f64,
}

impl Default for PlotOptions {
    fn default() -> Self {
        PlotOptions {
            title: String::new(),
            xlabel: String::new(),
            ylabel: String::new(),
            width: 800,
            height: 600,
            x_range: None,
            y_range: None,
            line_width: 2.0,
        }
    }
}

/// The colour cycle (the familiar "tab10" values).
const CYCLE: [Rgb; 10] = [
    [31, 119, 180],
    [255, 127, 14],
    [44, 160, 44],
    [214, 39, 40],
    [148, 103, 189],
    [140, 86, 75],
    [227, 119, 194],
    [127, 127, 127],
    [188, 189, 34],
    [23, 190, 207],
];

const BLACK: Rgb = [0, 0, 0];
const GRID: Rgb = [225, 225, 225];
const WHITE: Rgb = [255, 255, 255];

/// Tick positions covering `lo..=hi`, about `target` of them, at 1, 2 or 5 x 10^k.
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return vec![lo];
    }
    let raw = (hi - lo) / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            if v.abs() < step * 1e-9 {
                0.0
            } else {
                v
            }
        })
        .collect()
}

fn data_range<'a>(values: impl Iterator<Item = &'a f64>) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for &v in values {
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

fn widen(r: (f64, f64)) -> (f64, f64) {
    if r.1 > r.0 {
        r
    } else {
        let d = if r.0 == 0.0 { 1.0 } else { r.0.abs() * 0.1 };
        (r.0 - d, r.1 + d)
    }
}

fn tick_label(v: f64) -> String {
    fmt_g_prec(v, 6)
}

/// Draws the plot and returns the image.
pub fn plot_lines(series: &[Series], opts: &PlotOptions) -> Result<RgbImage> {
    for s in series {
        if s.x.len() != s.y.len() {
            return Err(IoError::ColumnLength {
                name: format!("y of series '{}'", s.label),
                expected: s.x.len(),
                found: s.y.len(),
            });
        }
    }
    if opts.width < 100 || opts.height < 80 {
        return Err(IoError::invalid(
            "plot size",
            format!("{} x {} (at least 100 x 80)", opts.width, opts.height),
        ));
    }
    let (w, h) = (opts.width as i64, opts.height as i64);
    let mut img = RgbImage::new(opts.width, opts.height, WHITE);
    let scale = ((opts.height.min(opts.width)) / 300).max(1);
    let th = text_height(scale) as i64;
    let pad = 4 * scale as i64;

    let xr = widen(
        opts.x_range
            .or_else(|| data_range(series.iter().flat_map(|s| s.x.iter())))
            .unwrap_or((0.0, 1.0)),
    );
    let yr = match opts.y_range {
        Some(r) => widen(r),
        None => {
            let r = widen(data_range(series.iter().flat_map(|s| s.y.iter())).unwrap_or((0.0, 1.0)));
            let d = 0.05 * (r.1 - r.0);
            (r.0 - d, r.1 + d)
        }
    };
    let xticks = nice_ticks(xr.0, xr.1, 6);
    let yticks = nice_ticks(yr.0, yr.1, 6);
    let ylabels: Vec<String> = yticks.iter().map(|&v| tick_label(v)).collect();
    let ylab_w = ylabels
        .iter()
        .map(|s| text_width(s, scale))
        .max()
        .unwrap_or(0) as i64;

    // plot area
    let left = pad * 2
        + ylab_w
        + if opts.ylabel.is_empty() {
            0
        } else {
            th + pad * 2
        }
        + pad;
    let top = pad * 3
        + if opts.title.is_empty() {
            0
        } else {
            th + pad * 2
        };
    let bottom = h
        - (pad * 3
            + th
            + if opts.xlabel.is_empty() {
                0
            } else {
                th + pad * 2
            });
    let right =
        w - pad * 4 - text_width(&tick_label(*xticks.last().unwrap_or(&0.0)), scale) as i64 / 2;
    if right - left < 20 || bottom - top < 20 {
        return Err(IoError::invalid("plot size", "too small for its labels"));
    }
    let sx = |x: f64| left as f64 + (x - xr.0) / (xr.1 - xr.0) * (right - left) as f64;
    let sy = |y: f64| bottom as f64 - (y - yr.0) / (yr.1 - yr.0) * (bottom - top) as f64;

    // grid, ticks, tick labels
    let tick = 3 * scale as i64;
    for &t in &xticks {
        let px = sx(t).round() as i64;
        img.fill_rect(px, top + 1, px, bottom - 1, GRID);
        img.fill_rect(px, bottom, px, bottom + tick, BLACK);
        let s = tick_label(t);
        let tw = text_width(&s, scale) as i64;
        img.draw_text(px - tw / 2, bottom + tick + pad, &s, BLACK, scale);
    }
    for (&t, s) in yticks.iter().zip(&ylabels) {
        let py = sy(t).round() as i64;
        img.fill_rect(left + 1, py, right - 1, py, GRID);
        img.fill_rect(left - tick, py, left, py, BLACK);
        let tw = text_width(s, scale) as i64;
        img.draw_text(left - tick - pad - tw, py - th / 2, s, BLACK, scale);
    }

    // data, clipped to the plot area by skipping segments with an end outside it
    let inside = |px: f64, py: f64| {
        px >= left as f64 - 1.0
            && px <= right as f64 + 1.0
            && py >= top as f64 - 1.0
            && py <= bottom as f64 + 1.0
    };
    let mut legend: Vec<(&str, Rgb)> = Vec::new();
    for (k, s) in series.iter().enumerate() {
        let c = s.color.unwrap_or(CYCLE[k % CYCLE.len()]);
        if !s.label.is_empty() {
            legend.push((s.label, c));
        }
        let mut prev: Option<(f64, f64)> = None;
        for (&x, &y) in s.x.iter().zip(s.y) {
            if !(x.is_finite() && y.is_finite()) {
                prev = None;
                continue;
            }
            let p = (sx(x), sy(y));
            if !inside(p.0, p.1) {
                prev = None;
                continue;
            }
            match prev {
                Some(q) => img.draw_line(q.0, q.1, p.0, p.1, opts.line_width, c),
                None => img.draw_line(p.0, p.1, p.0, p.1, opts.line_width, c),
            }
            prev = Some(p);
        }
    }

    // frame over the data
    img.stroke_rect(left, top, right, bottom, BLACK);

    // labels and title
    if !opts.title.is_empty() {
        let tw = text_width(&opts.title, scale) as i64;
        img.draw_text(
            (left + right) / 2 - tw / 2,
            pad * 2,
            &opts.title,
            BLACK,
            scale,
        );
    }
    if !opts.xlabel.is_empty() {
        let tw = text_width(&opts.xlabel, scale) as i64;
        img.draw_text(
            (left + right) / 2 - tw / 2,
            h - pad * 2 - th,
            &opts.xlabel,
            BLACK,
            scale,
        );
    }
    if !opts.ylabel.is_empty() {
        let tw = text_width(&opts.ylabel, scale) as i64;
        img.draw_text_up(
            pad * 2,
            (top + bottom) / 2 - tw / 2,
            &opts.ylabel,
            BLACK,
            scale,
        );
    }

    // legend: top right inside the plot area
    if !legend.is_empty() {
        let sample = 20 * scale as i64;
        let row_h = th + pad * 2;
        let lw = legend
            .iter()
            .map(|(l, _)| text_width(l, scale))
            .max()
            .unwrap_or(0) as i64;
        let box_w = pad * 3 + sample + lw + pad * 2;
        let box_h = row_h * legend.len() as i64 + pad;
        let bx1 = right - pad * 2;
        let bx0 = bx1 - box_w;
        let by0 = top + pad * 2;
        img.fill_rect(bx0, by0, bx1, by0 + box_h, WHITE);
        img.stroke_rect(bx0, by0, bx1, by0 + box_h, [160, 160, 160]);
        for (i, (label, c)) in legend.iter().enumerate() {
            let y = by0 + pad + row_h * i as i64 + th / 2 + pad / 2;
            let x0 = (bx0 + pad * 2) as f64;
            img.draw_line(
                x0,
                y as f64,
                x0 + sample as f64,
                y as f64,
                opts.line_width.max(2.0),
                *c,
            );
            img.draw_text(
                bx0 + pad * 3 + sample + pad,
                y - th / 2,
                label,
                BLACK,
                scale,
            );
        }
    }
    Ok(img)
}

/// Draws the plot and writes it to `path` (`.png` or `.ppm`).
pub fn save_plot(path: impl AsRef<Path>, series: &[Series], opts: &PlotOptions) -> Result<()> {
    let img = plot_lines(series, opts)?;
    write_image(path, &img)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice() {
        assert_eq!(
            nice_ticks(0.0, 1.0, 5),
            vec![0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0]
        );
        assert_eq!(nice_ticks(-3.0, 7.0, 5), vec![-2.0, 0.0, 2.0, 4.0, 6.0]);
        assert_eq!(nice_ticks(0.0, 1e-3, 4), vec![0.0, 0.0005, 0.001]);
        assert_eq!(tick_label(0.6000000000000001), "0.6");
    }

    #[test]
    fn plot_draws_lines_and_legend() {
        let x: Vec<f64> = (0..100).map(|i| i as f64 * 0.01).collect();
        let y: Vec<f64> = x.iter().map(|t| (6.0 * t).sin()).collect();
        let y2: Vec<f64> = x.iter().map(|t| t * t).collect();
        let opts = PlotOptions {
            title: "Radius of gyration".into(),
            xlabel: "time".into(),
            ylabel: "Rg".into(),
            ..Default::default()
        };
        let img = plot_lines(
            &[
                Series {
                    label: "sin",
                    x: &x,
                    y: &y,
                    color: None,
                },
                Series {
                    label: "t^2",
                    x: &x,
                    y: &y2,
                    color: None,
                },
            ],
            &opts,
        )
        .unwrap();
        let has = |c: Rgb| img.data.chunks(3).any(|p| p == c);
        assert!(has(CYCLE[0]) && has(CYCLE[1]) && has(BLACK));
        let bad = plot_lines(
            &[Series {
                label: "a",
                x: &x,
                y: &y[..3],
                color: None,
            }],
            &opts,
        );
        assert!(bad.is_err());
    }
}
