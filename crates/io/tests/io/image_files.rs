//! Rendered images written to PNG / PPM and decoded again.

use crate::scratch;
use meniscus_io::*;

fn decode_png(path: &std::path::Path) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

fn at(data: &[u8], width: u32, x: u32, y: u32) -> [u8; 3] {
    let i = ((y * width + x) * 3) as usize;
    [data[i], data[i + 1], data[i + 2]]
}

/// A red disc (type 1) and a green one (type 2) on white, 2-D, `view 0 0 zoom 2`:
/// the 200 px image spans the unit box, 1 world unit = 200 px.
fn scene() -> RgbImage {
    let meta = FrameMeta {
        dimension: 2,
        lo: [0.0, 0.0, -0.5],
        hi: [1.0, 1.0, 0.5],
        ..Default::default()
    };
    let opts = ImageOptions {
        width: 200,
        height: 200,
        view: View::lammps(2, 0.0, 0.0, 2.0),
        diameter: 0.1,
        background: named_color("white").unwrap(),
        ..Default::default()
    };
    let mut r = Renderer::new();
    r.render(
        &meta,
        &[0.2, 0.7],
        &[0.8, 0.3],
        &[],
        &ColorBy::Type(&[1, 2]),
        &opts,
    )
    .unwrap()
    .clone()
}

#[test]
fn png_pixels_where_expected() {
    let dir = scratch("png");
    let path = dir.join("image.png");
    write_image(&path, &scene()).unwrap();
    let (w, h, data) = decode_png(&path);
    assert_eq!((w, h), (200, 200));
    // (0.2, 0.8) -> pixel (40, 40); radius 0.05 -> 10 px
    assert_eq!(at(&data, w, 40, 40), [255, 0, 0]);
    assert_eq!(at(&data, w, 48, 40), [255, 0, 0]);
    assert_eq!(at(&data, w, 51, 40), [255, 255, 255]);
    // (0.7, 0.3) -> pixel (140, 140), LAMMPS "green" = 0 128 0
    assert_eq!(at(&data, w, 140, 140), [0, 128, 0]);
    assert_eq!(at(&data, w, 100, 100), [255, 255, 255]);
    assert_eq!(at(&data, w, 0, 0), [255, 255, 255]);
}

#[test]
fn ppm_is_binary_p6() {
    let dir = scratch("ppm");
    let path = dir.join("image.0100.ppm");
    write_image(&path, &scene()).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let header = b"P6\n200 200\n255\n";
    assert_eq!(&bytes[..header.len()], header);
    let data = &bytes[header.len()..];
    assert_eq!(data.len(), 200 * 200 * 3);
    assert_eq!(at(data, 200, 40, 40), [255, 0, 0]);
    assert_eq!(at(data, 200, 140, 140), [0, 128, 0]);
}

#[test]
fn field_colouring_3d_to_png() {
    let dir = scratch("field3d");
    let meta = FrameMeta::new(0, [0.0; 3], [1.0; 3]);
    let n = 1000;
    let (mut x, mut y, mut z, mut v) = (vec![], vec![], vec![], vec![]);
    for i in 0..n {
        let (a, b, c) = ((i % 10) as f64, ((i / 10) % 10) as f64, (i / 100) as f64);
        x.push(0.05 + a * 0.1);
        y.push(0.05 + b * 0.1);
        z.push(0.05 + c * 0.1);
        v.push(c);
    }
    let opts = ImageOptions {
        width: 300,
        height: 240,
        diameter: 0.1,
        ..Default::default()
    };
    let img = meniscus_io::image::render_particles(
        &meta,
        &x,
        &y,
        &z,
        &ColorBy::Field {
            values: &v,
            label: "z",
            range: None,
            map: ColorMap::Viridis,
        },
        &opts,
    )
    .unwrap();
    let path = dir.join("field.png");
    write_image(&path, &img).unwrap();
    let (w, h, data) = decode_png(&path);
    assert_eq!((w, h), (300, 240));
    // the top layer (z = 0.95, max value) faces a camera above (theta 60): its colour is visible
    let top = ColorMap::Viridis.at(1.0);
    assert!(data.chunks(3).any(|p| p == top));
}

#[test]
fn unknown_ending_is_refused() {
    let e = write_image("a.jpg", &scene()).unwrap_err();
    assert!(e.to_string().contains("unsupported file type 'jpg'"));
}
