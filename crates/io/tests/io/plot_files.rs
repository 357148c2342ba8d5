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
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(&png_path).unwrap(),
    ));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (800, 600));
    assert!(buf.chunks(3).any(|p| p == [31, 119, 180]));
    assert!(buf.chunks(3).any(|p| p == [255, 127, 14]));
}
