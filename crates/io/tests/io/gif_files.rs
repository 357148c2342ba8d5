//! Animated GIFs decoded by the gif crate's decoder.

use crate::scratch;
use meniscus_io::*;

#[test]
fn frames_and_delay_survive() {
    let dir = scratch("gif");
    let path = dir.join("anim.gif");
    let mut w = GifWriter::create(
        &path,
        64,
        48,
        GifOptions {
            delay_cs: 7,
            repeat: true,
        },
    )
    .unwrap();
    for k in 0..5 {
        let mut img = RgbImage::new(64, 48, [0, 0, 0]);
        img.fill_disc(10.0 + 8.0 * k as f64, 24.0, 6.0, [255, 0, 0]);
        w.add_frame(&img).unwrap();
    }
    // a frame with many colours takes the fixed palette
    let mut grad = RgbImage::new(64, 48, [0, 0, 0]);
    for y in 0..48 {
        for x in 0..64 {
            grad.put(x, y, [(x * 4) as u8, (y * 5) as u8, 128]);
        }
    }
    w.add_frame(&grad).unwrap();
    assert!(w.add_frame(&RgbImage::new(10, 10, [0, 0, 0])).is_err());
    assert_eq!(w.frame_count(), 6);
    w.finish().unwrap();

    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts.read_info(std::fs::File::open(&path).unwrap()).unwrap();
    assert_eq!((dec.width(), dec.height()), (64, 48));
    let mut frames = 0;
    while let Some(f) = dec.read_next_frame().unwrap() {
        assert_eq!(f.delay, 7);
        if frames == 0 {
            let px = |x: usize, y: usize| {
                let i = (y * 64 + x) * 4;
                [f.buffer[i], f.buffer[i + 1], f.buffer[i + 2]]
            };
            assert_eq!(px(10, 24), [255, 0, 0]);
            assert_eq!(px(40, 24), [0, 0, 0]);
        }
        frames += 1;
    }
    assert_eq!(frames, 6);
    // small: flat frames compress well
    assert!(std::fs::metadata(&path).unwrap().len() < 6000);
}
