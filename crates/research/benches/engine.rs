//! Benchmarks of the engine: kernels, neighbour search and whole steps of the lecture's
//! contact-angle case (2-D) and square_to_sphere (3-D). Throughput is reported per particle
//! step (criterion's "elements"). `cargo bench -p research`
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use sph::kernel::Kernel;
use sph::neighbors::NeighborList;
use sph::NoHooks;
use std::hint::black_box;

fn kernels(c: &mut Criterion) {
    let mut g = c.benchmark_group("kernel");
    let r: Vec<f64> = (0..4096).map(|i| i as f64 / 4096.0).collect();
    g.throughput(Throughput::Elements(r.len() as u64));
    for k in [
        Kernel::Lucy,
        Kernel::Quadric,
        Kernel::Quintic,
        Kernel::WendlandC2,
    ] {
        let kf = k.in_dim(2);
        g.bench_function(BenchmarkId::new("w+f", format!("{k:?}")), |b| {
            b.iter(|| {
                let mut s = 0.0;
                for &x in &r {
                    s += kf.w(x, 1.0) + kf.f(x, 1.0);
                }
                black_box(s)
            })
        });
    }
    g.finish();
}

fn neighbour_search(c: &mut Criterion) {
    let mut g = c.benchmark_group("neighbours");
    for nx in [60usize, 121] {
        let (mut sim, _) = research::contact_angle(nx, 0.5);
        sim.setup(&mut NoHooks).unwrap();
        let n = sim.particles.n_local() as u64;
        let h = 3.0 / nx as f64;
        g.throughput(Throughput::Elements(n));
        g.bench_function(BenchmarkId::new("build", nx), |b| {
            b.iter(|| black_box(NeighborList::build(&sim.domain, &sim.particles, h, 0.1 * h)))
        });
    }
    g.finish();
}

fn steps(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    g.sample_size(10);
    for nx in [60usize, 121] {
        let (mut sim, _) = research::contact_angle(nx, 0.5);
        sim.setup(&mut NoHooks).unwrap();
        g.throughput(Throughput::Elements(sim.particles.n_local() as u64));
        g.bench_function(BenchmarkId::new("contact_angle_2d", nx), |b| {
            b.iter(|| sim.step(&mut NoHooks).unwrap())
        });
    }
    let mut sim = research::square_to_sphere(20, 3);
    sim.setup(&mut NoHooks).unwrap();
    g.throughput(Throughput::Elements(sim.particles.n_local() as u64));
    g.bench_function(BenchmarkId::new("square_to_sphere_3d", 20), |b| {
        b.iter(|| sim.step(&mut NoHooks).unwrap())
    });
    g.finish();
}

criterion_group!(benches, kernels, neighbour_search, steps);
criterion_main!(benches);
