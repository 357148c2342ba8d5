//! Plots written as PNG and decoded; column files read back.

use crate::scratch;
use meniscus_io::*;

#[test]
fn plot_from_fix_print_file() {
    let dir = scratch("plot");
    let data = dir.join("rg.dat");
    let mut text = String::from("# Fix print output for fix rg\n# time Rg Rg0\n");
    for i in 0..200 {
        let t = i as f64 * 1e-4;
        text.push_str(&format!(
            "{t} {} {}\n",
            1e-3 * (1.0 + 0.1 * (t * 3e3).cos()),
            1e-3
        ));
    }
    std::fs::write(&data, text).unwrap();
    let table = read_columns(&data).unwrap();
    assert_eq!(table.names, ["time", "Rg", "Rg0"]);
    let t = table.column("time").unwrap();
    let png_path = dir.join("rg.png");
    save_plot(
        &png_path,
        &[
            Series {
                label: "Rg",
                x: t,
                y: table.column("Rg").unwrap(),
                color: None,
            },
            Series {
                label: "Rg0",
                x: t,
                y: table.column("Rg0").unwrap(),
                color: None,
            },
        ],
        &PlotOptions {
            title: "Radius of gyration".into(),
            xlabel: "time [s]".into(),
            ylabel: "Rg [m]".into(),
            ..Default::default()
        },
    )
    .unwrap();
    let (w, h, buf) = decode_png(&png_path);
    assert_eq!((w, h), (800, 600));
    assert!(buf.chunks(3).any(|p| p == [31, 119, 180]));
    // Rg0 is constant and the y range is padded evenly: a horizontal orange line across
    // most of the width, half-way down the plot area
    let orange = |y: usize| {
        buf[y * 800 * 3..(y + 1) * 800 * 3]
            .chunks(3)
            .filter(|p| *p == [255, 127, 14])
            .count()
    };
    let row = (0..600).max_by_key(|&y| orange(y)).unwrap();
    assert!(
        orange(row) > 500,
        "{} orange pixels in row {row}",
        orange(row)
    );
    assert!((250..330).contains(&row), "line at row {row}");
}

fn decode_png(path: &std::path::Path) -> (usize, usize, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    (info.width as usize, info.height as usize, buf)
}

/// Dark grey pixels (text, axes; not the coloured lines) inside the given columns and
/// rows of an RGB image.
fn dark(buf: &[u8], width: usize, xs: std::ops::Range<usize>, ys: std::ops::Range<usize>) -> usize {
    ys.flat_map(|y| xs.clone().map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let p = &buf[(y * width + x) * 3..][..3];
            p[0] < 100 && p[0].abs_diff(p[1]) < 20 && p[1].abs_diff(p[2]) < 20
        })
        .count()
}

#[test]
fn title_and_axis_labels_are_drawn_where_given() {
    let dir = scratch("plot_labels");
    let x: Vec<f64> = (0..50).map(|i| i as f64).collect();
    let y: Vec<f64> = x.iter().map(|v| v * v).collect();
    let series = [Series {
        label: "",
        x: &x,
        y: &y,
        color: None,
    }];
    let labelled = PlotOptions {
        title: "Energy of the drop".into(),
        xlabel: "step".into(),
        ylabel: "E [J]".into(),
        width: 640,
        height: 480,
        ..Default::default()
    };
    let bare = PlotOptions {
        width: 640,
        height: 480,
        ..Default::default()
    };
    let (a, b) = (dir.join("labelled.png"), dir.join("bare.png"));
    save_plot(&a, &series, &labelled).unwrap();
    save_plot(&b, &series, &bare).unwrap();
    let (w, h, with) = decode_png(&a);
    assert_eq!((w, h), (640, 480));
    let (_, _, without) = decode_png(&b);
    // title: a centred band at the top; x label: the bottom rows between two tick
    // labels; y label: the left columns between two tick labels. Both plots have the
    // frame and tick labels; only the labelled one has text there.
    let bands = [
        (150..490, 0..40, "title"),
        (310..375, 455..480, "x label"),
        (0..20, 195..250, "y label"),
    ];
    for (xs, ys, what) in bands {
        let (n, n0) = (
            dark(&with, w, xs.clone(), ys.clone()),
            dark(&without, w, xs, ys),
        );
        assert!(n > n0 + 30, "{what}: {n} dark pixels with it, {n0} without");
    }
}
