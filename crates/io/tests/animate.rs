//! GIF animations from dump files and PNG frames, decoded with the gif crate's reader.

use meniscus_io::*;
use std::path::PathBuf;

fn tmpdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("meniscus-io-animate-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write_dumps(dir: &std::path::Path, frames: usize) -> Vec<PathBuf> {
    let mut paths = Vec::new();
    for k in 0..frames {
        let ids: Vec<i64> = (1..=4).collect();
        let types = vec![1, 2, 2, 3];
        let x = vec![0.2, 0.4 + 0.05 * k as f64, 0.6, 0.8];
        let y = vec![0.5, 0.5, 0.3, 0.1];
        let z = vec![0.0; 4];
        let rho = vec![1.0, 1.0 + k as f64, 2.0, 0.5];
        let meta = FrameMeta::new(100 * k as u64, [0.0; 3], [1.0, 1.0, 0.01]);
        let frame = Frame::new(meta)
            .int("id", &ids)
            .int("type", &types)
            .float("x", &x)
            .float("y", &y)
            .float("z", &z)
            .float("c_rho", &rho);
        let mut w = DumpCustomWriter::new(
            dir.join("dump*.dat").display().to_string(),
            DumpCustomOptions::default(),
        );
        paths.push(w.write_frame(&frame).unwrap());
    }
    paths
}

fn gif_frames(path: &std::path::Path) -> (usize, u16, u16) {
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts.read_info(std::fs::File::open(path).unwrap()).unwrap();
    let (w, h) = (dec.width(), dec.height());
    let mut n = 0;
    while dec.read_next_frame().unwrap().is_some() {
        n += 1;
    }
    (n, w, h)
}

#[test]
fn dumps_become_one_gif_frame_each() {
    let dir = tmpdir("dumps");
    let paths = write_dumps(&dir, 5);
    let out = dir.join("run.gif");
    let n = animate_dumps(&paths, &out, &AnimateOptions::default()).unwrap();
    assert_eq!(n, 5);
    assert_eq!(gif_frames(&out), (5, 600, 600));
    // by a field, with one range for the whole run
    let opts = AnimateOptions {
        colouring: Colouring::Field {
            name: "c_rho".into(),
            map: ColorMap::Viridis,
        },
        ..AnimateOptions::default()
    };
    assert_eq!(
        animate_dumps(&paths, dir.join("rho.gif"), &opts).unwrap(),
        5
    );
    // a missing column is an error naming it
    let bad = AnimateOptions {
        colouring: Colouring::Field {
            name: "nope".into(),
            map: ColorMap::Viridis,
        },
        ..AnimateOptions::default()
    };
    let e = animate_dumps(&paths, dir.join("bad.gif"), &bad)
        .unwrap_err()
        .to_string();
    assert!(e.contains("nope"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn png_frames_become_a_gif() {
    let dir = tmpdir("pngs");
    let mut paths = Vec::new();
    for k in 0..3u8 {
        let mut img = RgbImage::new(40, 30, [255, 255, 255]);
        img.fill_disc(10.0 + 5.0 * k as f64, 15.0, 4.0, [200, 0, 0]);
        let p = dir.join(format!("frame{k}.png"));
        write_image(&p, &img).unwrap();
        let back = read_png(&p).unwrap();
        assert_eq!(back.pixel(10 + 5 * k as usize, 15), Some([200, 0, 0]));
        assert_eq!(back.pixel(0, 0), Some([255, 255, 255]));
        paths.push(p);
    }
    let out = dir.join("frames.gif");
    assert_eq!(animate_pngs(&paths, &out, 20).unwrap(), 3);
    assert_eq!(gif_frames(&out), (3, 40, 30));
    std::fs::remove_dir_all(&dir).ok();
}
