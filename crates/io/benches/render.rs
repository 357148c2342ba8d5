//! Render time of a 1000 x 1000 frame of 16,000 particles (2-D and 3-D), and PNG encoding
//! of that frame. Positions come from a fixed-seed generator, so runs are comparable.

use criterion::{criterion_group, criterion_main, Criterion};
use meniscus_io::image::{encode_png, render_particles};
use meniscus_io::{ColorBy, ColorMap, FrameMeta, ImageOptions, Renderer, View};
use std::hint::black_box;

/// xorshift64*: deterministic, seed 0 -> a fixed nonzero state.
struct Rng(u64);
impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// x, y, z, type, value
type Particles = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<i64>, Vec<f64>);

fn particles(n: usize) -> Particles {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut x = Vec::with_capacity(n);
    let mut y = Vec::with_capacity(n);
    let mut z = Vec::with_capacity(n);
    let mut t = Vec::with_capacity(n);
    let mut v = Vec::with_capacity(n);
    for _ in 0..n {
        x.push(rng.next_f64());
        y.push(rng.next_f64());
        z.push(rng.next_f64());
        t.push(1 + (rng.next_f64() * 3.0) as i64);
        v.push(rng.next_f64() * 1000.0);
    }
    (x, y, z, t, v)
}

fn bench(c: &mut Criterion) {
    let n = 16_000;
    let (x, y, z, types, rho) = particles(n);
    // 2-D: 16,000 particles at spacing 1/126 of the box; adiam = spacing.
    let meta2 = FrameMeta {
        dimension: 2,
        lo: [0.0, 0.0, -0.005],
        hi: [1.0, 1.0, 0.005],
        ..Default::default()
    };
    let opts2 = ImageOptions {
        width: 1000,
        height: 1000,
        view: View::lammps(2, 0.0, 0.0, 2.0),
        diameter: 1.0 / 126.0,
        ..Default::default()
    };
    let meta3 = FrameMeta::new(0, [0.0; 3], [1.0; 3]);
    let opts3 = ImageOptions {
        width: 1000,
        height: 1000,
        view: View::lammps(3, 60.0, 30.0, 1.5),
        diameter: 1.0 / 25.0,
        ..Default::default()
    };
    let mut r = Renderer::new();
    c.bench_function("render 1000x1000, 16k particles, 2-D, by type", |b| {
        b.iter(|| {
            black_box(
                r.render(&meta2, &x, &y, &[], &ColorBy::Type(&types), &opts2)
                    .unwrap()
                    .data[0],
            )
        })
    });
    c.bench_function("render 1000x1000, no particles (clear only)", |b| {
        b.iter(|| {
            black_box(
                r.render(&meta2, &[], &[], &[], &ColorBy::Type(&[]), &opts2)
                    .unwrap()
                    .data[0],
            )
        })
    });
    let field = ColorBy::Field {
        values: &rho,
        label: "rho",
        range: None,
        map: ColorMap::Viridis,
    };
    c.bench_function(
        "render 1000x1000, 16k particles, 2-D, by field + bar",
        |b| b.iter(|| black_box(r.render(&meta2, &x, &y, &[], &field, &opts2).unwrap().data[0])),
    );
    c.bench_function("render 1000x1000, 16k particles, 3-D, depth-sorted", |b| {
        b.iter(|| {
            black_box(
                r.render(&meta3, &x, &y, &z, &ColorBy::Type(&types), &opts3)
                    .unwrap()
                    .data[0],
            )
        })
    });
    let img = render_particles(&meta2, &x, &y, &[], &ColorBy::Type(&types), &opts2).unwrap();
    c.bench_function("png encode 1000x1000", |b| {
        b.iter(|| black_box(encode_png(&img).unwrap().len()))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
