//! Line plots of time series into an image (PNG or PPM through [`write_image`]), drawn by
//! plotters: axes with "nice" ticks (1, 2, 5 x 10^k), numeric tick labels, light grid,
//! axis labels, a title and a legend, in the bundled TrueType font.

use crate::error::{IoError, Result};
use crate::format::fmt_g_prec;
use crate::image::text::{rgb, sans};
use crate::image::{write_image, Rgb, RgbImage};
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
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

const GRID: Rgb = [225, 225, 225];
const LEGEND_BORDER: Rgb = [160, 160, 160];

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

/// Text sizes, spacings and the room around the plot area, in pixels.
struct Layout {
    tick_font: f64,
    desc_font: f64,
    title_font: f64,
    tick: i32,
    pad: i32,
    top: i32,
    right: i32,
    x_area: i32,
    y_area: i32,
}

impl Layout {
    /// The layout of `opts` with these ticks; an error when the labels leave no room.
    fn new(opts: &PlotOptions, xticks: &[f64], yticks: &[f64]) -> Result<Layout> {
        // 16 px tick labels on the default 800 x 600, never below a readable 10 px
        let s = opts.width.min(opts.height) as f64 / 600.0;
        let tick_font = (16.0 * s).max(10.0);
        let (desc_font, title_font) = (1.2 * tick_font, 1.45 * tick_font);
        let tick = (5.0 * s).round().max(3.0) as i32;
        let pad = (8.0 * s).round().max(4.0) as i32;
        let size = |text: &str, font: f64| -> Result<(i32, i32)> {
            let (w, h) = sans(font).box_size(text).map_err(plot_error)?;
            Ok((w as i32, h as i32))
        };
        let widest = |ticks: &[f64]| -> Result<(i32, i32)> {
            ticks.iter().try_fold((0, 0), |acc, &t| {
                let (w, h) = size(&tick_label(t), tick_font)?;
                Ok((acc.0.max(w), acc.1.max(h)))
            })
        };
        let desc_h = |text: &str| -> Result<i32> {
            Ok(if text.is_empty() {
                0
            } else {
                size(text, desc_font)?.1 + pad
            })
        };
        let (ytick_w, ytick_h) = widest(yticks)?;
        let (_, xtick_h) = widest(xticks)?;
        let last_xtick_w = size(&tick_label(*xticks.last().unwrap_or(&0.0)), tick_font)?.0;
        // as plotters' caption: the text and up to 5 px above and below it
        let title_h = if opts.title.is_empty() {
            0
        } else {
            let h = size(&opts.title, title_font)?.1;
            h + 2 * (h / 2).min(5)
        };
        let l = Layout {
            tick_font,
            desc_font,
            title_font,
            tick,
            pad,
            // the top tick label reaches half its height above the frame
            top: pad + ytick_h / 2,
            right: pad + last_xtick_w / 2,
            // plotters puts tick labels 2 tick lengths from the axis and the axis label
            // at the area's outer edge
            x_area: desc_h(&opts.xlabel)? + xtick_h + 2 * tick + pad,
            y_area: desc_h(&opts.ylabel)? + ytick_w + 2 * tick + pad,
        };
        let plot_w = opts.width as i32 - l.pad - l.right - l.y_area;
        let plot_h = opts.height as i32 - l.pad - l.top - title_h - l.x_area;
        if plot_w < 20 || plot_h < 20 {
            return Err(IoError::invalid("plot size", "too small for its labels"));
        }
        Ok(l)
    }
}

/// A linear f64 axis whose ticks are ours ([`nice_ticks`]), labelled by [`tick_label`].
struct TickedAxis {
    linear: RangedCoordf64,
    ticks: Vec<f64>,
}

impl TickedAxis {
    fn new((lo, hi): (f64, f64)) -> TickedAxis {
        TickedAxis {
            linear: (lo..hi).into(),
            ticks: nice_ticks(lo, hi, 6),
        }
    }
}

impl Ranged for TickedAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        // the ticks carry the grid; no light lines between them
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.linear.range()
    }
}

fn plot_error(e: impl std::fmt::Display) -> IoError {
    IoError::invalid("plot", e.to_string())
}

/// The runs of consecutive points of `s` that are finite and inside the ranges (within
/// `tol` of their ends); a point outside breaks the line.
fn visible_runs(
    s: &Series,
    xr: (f64, f64),
    yr: (f64, f64),
    tol: (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    let inside = |v: f64, r: (f64, f64), t: f64| v >= r.0 - t && v <= r.1 + t;
    let mut runs = Vec::new();
    let mut run = Vec::new();
    for (&x, &y) in s.x.iter().zip(s.y) {
        if x.is_finite() && y.is_finite() && inside(x, xr, tol.0) && inside(y, yr, tol.1) {
            run.push((x, y));
        } else if !run.is_empty() {
            runs.push(std::mem::take(&mut run));
        }
    }
    if !run.is_empty() {
        runs.push(run);
    }
    runs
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
    let (xaxis, yaxis) = (TickedAxis::new(xr), TickedAxis::new(yr));
    let (xticks, yticks) = (xaxis.ticks.clone(), yaxis.ticks.clone());
    let l = Layout::new(opts, &xticks, &yticks)?;
    let tick_style = TextStyle::from(sans(l.tick_font)).color(&BLACK);
    let desc_style = TextStyle::from(sans(l.desc_font)).color(&BLACK);
    let title_style = TextStyle::from(sans(l.title_font)).color(&BLACK);

    let (w, h) = (opts.width as u32, opts.height as u32);
    let mut img = RgbImage::new(opts.width, opts.height, [255, 255, 255]);
    {
        let root = BitMapBackend::with_buffer(&mut img.data, (w, h)).into_drawing_area();
        let mut builder = ChartBuilder::on(&root);
        builder
            .margin(l.pad)
            .margin_top(l.top)
            .margin_right(l.right)
            .x_label_area_size(l.x_area)
            .y_label_area_size(l.y_area);
        if !opts.title.is_empty() {
            builder.caption(&opts.title, title_style.clone());
        }
        let mut chart = builder
            .build_cartesian_2d(xaxis, yaxis)
            .map_err(plot_error)?;
        let fmt = |v: &f64| tick_label(*v);
        let mut mesh = chart.configure_mesh();
        mesh.bold_line_style(rgb(GRID))
            .axis_style(BLACK)
            .set_all_tick_mark_size(l.tick)
            .x_labels(xticks.len())
            .y_labels(yticks.len())
            .x_label_formatter(&fmt)
            .y_label_formatter(&fmt)
            .label_style(tick_style.clone())
            .axis_desc_style(desc_style.clone());
        if !opts.xlabel.is_empty() {
            mesh.x_desc(&opts.xlabel);
        }
        if !opts.ylabel.is_empty() {
            mesh.y_desc(&opts.ylabel);
        }
        mesh.draw().map_err(plot_error)?;

        let (pw, ph) = chart.plotting_area().dim_in_pixel();
        // one pixel of slack, as a point on the frame is still inside
        let tol = (
            (xr.1 - xr.0) / pw.max(1) as f64,
            (yr.1 - yr.0) / ph.max(1) as f64,
        );
        let stroke = opts.line_width.round().max(1.0) as u32;
        let mut labelled = false;
        for (k, s) in series.iter().enumerate() {
            let c = rgb(s.color.unwrap_or(CYCLE[k % CYCLE.len()]));
            let style = c.stroke_width(stroke);
            let mut first = true;
            for run in visible_runs(s, xr, yr, tol) {
                // a lone point has no segment to draw: show it as a dot of the line's width
                let anno = if run.len() == 1 {
                    let dot = Circle::new(run[0], (stroke / 2).max(1), c.filled());
                    chart.draw_series(std::iter::once(dot))
                } else {
                    chart.draw_series(LineSeries::new(run, style))
                }
                .map_err(plot_error)?;
                if first && !s.label.is_empty() {
                    anno.label(s.label).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(stroke.max(2)))
                    });
                    labelled = true;
                }
                first = false;
            }
        }
        // frame over the data
        chart
            .plotting_area()
            .draw(&Rectangle::new([(xr.0, yr.1), (xr.1, yr.0)], BLACK))
            .map_err(plot_error)?;
        if labelled {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .margin(l.pad)
                .legend_area_size(20 + l.pad)
                .background_style(WHITE)
                .border_style(rgb(LEGEND_BORDER))
                .label_font(tick_style.clone())
                .draw()
                .map_err(plot_error)?;
        }
        root.present().map_err(plot_error)?;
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
        assert!(has(CYCLE[0]) && has(CYCLE[1]) && has([0, 0, 0]));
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

    #[test]
    fn lone_points_gaps_and_small_sizes() {
        let red: Rgb = [200, 0, 0];
        let opts = PlotOptions {
            width: 200,
            height: 150,
            ..Default::default()
        };
        let s = |label, x: &'static [f64], y: &'static [f64]| Series {
            label,
            x,
            y,
            color: Some(red),
        };
        let red_in = |img: RgbImage| img.data.chunks(3).any(|p| p == red);
        // both points stand alone, a gap between them: each drawn as a dot
        let lone = s("", &[0.0, 1.0, 2.0], &[1.0, f64::NAN, 2.0]);
        assert!(red_in(plot_lines(&[lone], &opts).unwrap()));
        let gaps = s(
            "",
            &[0.0, 1.0, 2.0, 3.0],
            &[1.0, f64::NAN, 2.0, f64::INFINITY],
        );
        assert!(red_in(plot_lines(&[gaps], &opts).unwrap()));
        // no data at all still gives axes
        assert!(plot_lines(&[], &opts).is_ok());
        assert!(plot_lines(&[s("", &[], &[])], &opts).is_ok());
        // the smallest size works without labels, and long labels may not fit
        let tiny = PlotOptions {
            width: 100,
            height: 80,
            ..Default::default()
        };
        assert!(plot_lines(&[s("a", &[0.0, 1.0], &[0.0, 1.0])], &tiny).is_ok());
        let crowded = PlotOptions {
            title: "title".into(),
            xlabel: "x".into(),
            ylabel: "y".into(),
            ..tiny
        };
        let Err(e) = plot_lines(&[s("a", &[0.0, 1.0], &[0.0, 1.0])], &crowded) else {
            panic!("a plot area under 20 px accepted");
        };
        assert_eq!(e.to_string(), "invalid plot size: too small for its labels");
    }
}
