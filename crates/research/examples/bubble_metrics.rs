//! The benchmark quantities of the rising bubble (examples/rising_bubble) from its dump files:
//! per frame the time, circularity, centroid y_c, mean rise velocity v_c, the outline's
//! area, the particles' area and the number of particle clusters of the bubble
//! (research::bubble gives the definitions).
//!
//! `cargo run --release -p research --example bubble_metrics -- dir=DIR [nx=N] [type=2]`
//! reads DIR/dump*.dat (columns id type x y vx vy mass c_rho) and the time step from
//! DIR/log.lammps ("-> dt = "), prints the table, then the benchmark's three numbers: the
//! smallest circularity and its time, the largest v_c and its time (each refined by a parabola
//! through the neighbouring samples), and y_c at the end; the last two from DIR/centroid.dat
//! (the script's samples every 0.01, mass-weighted) where it exists.
use research::bubble::{clusters, outline, Frame};
use std::path::Path;

mod common;

struct Dump {
    step: u64,
    cols: Vec<String>,
    rows: Vec<Vec<f64>>,
}

fn read_dump(path: &Path) -> Dump {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let (mut step, mut cols, mut rows) = (0, vec![], vec![]);
    while let Some(l) = lines.next() {
        if l.starts_with("ITEM: TIMESTEP") {
            step = lines
                .next()
                .expect("a step")
                .trim()
                .parse()
                .expect("a step");
        } else if let Some(c) = l.strip_prefix("ITEM: ATOMS ") {
            cols = c.split_whitespace().map(String::from).collect();
            for l in lines.by_ref() {
                rows.push(
                    l.split_whitespace()
                        .map(|w| w.parse().expect("a number"))
                        .collect(),
                );
            }
            break;
        }
    }
    Dump { step, cols, rows }
}

/// The extremum of samples (t, v) at index k, refined by the parabola through k − 1, k, k + 1.
fn refine(t: &[f64], v: &[f64], k: usize) -> (f64, f64) {
    if k == 0 || k + 1 >= t.len() {
        return (t[k], v[k]);
    }
    let (h, a, b, c) = (t[k + 1] - t[k], v[k - 1], v[k], v[k + 1]);
    let den = a - 2.0 * b + c;
    if den == 0.0 {
        return (t[k], v[k]);
    }
    let s = 0.5 * (a - c) / den;
    (t[k] + s * h, b - 0.25 * (a - c) * s)
}

fn main() {
    let kv = common::Args::from_env();
    let dir = Path::new(kv.get("dir").expect("dir=DIR")).to_path_buf();
    let log = std::fs::read_to_string(dir.join("log.lammps")).expect("DIR/log.lammps");
    let dt: f64 = log
        .lines()
        .find_map(|l| l.split("-> dt = ").nth(1)?.trim().parse().ok())
        .expect("a '-> dt = NUMBER' line in the log");
    let bubble_type = kv.num("type", 2.0);
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("DIR")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n.starts_with("dump") && n.ends_with(".dat")
        })
        .collect();
    files.sort();
    let (mut ts, mut circ, mut vel, mut yc_last) = (vec![], vec![], vec![], 0.0);
    println!("# t circularity y_c v_c area_outline area_particles clusters");
    for f in &files {
        let d = read_dump(f);
        let col = |name: &str| {
            d.cols
                .iter()
                .position(|c| c == name)
                .unwrap_or_else(|| panic!("no column {name}"))
        };
        let (kt, kx, ky, kv_, km, kr) = (
            col("type"),
            col("x"),
            col("y"),
            col("vy"),
            col("mass"),
            col("c_rho"),
        );
        let x: Vec<f64> = d.rows.iter().map(|r| r[kx]).collect();
        let y: Vec<f64> = d.rows.iter().map(|r| r[ky]).collect();
        let vol: Vec<f64> = d.rows.iter().map(|r| r[km] / r[kr]).collect();
        let inside: Vec<bool> = d.rows.iter().map(|r| r[kt] == bubble_type).collect();
        let dx = kv.num("nx", 0.0);
        // the spacing from the liquid's particle volumes unless given
        let dx = if dx > 0.0 {
            1.0 / dx
        } else {
            let k = (0..vol.len())
                .find(|&i| !inside[i])
                .expect("liquid particles");
            vol[k].sqrt()
        };
        let (mut a, mut ay, mut av) = (0.0, 0.0, 0.0);
        let (mut bx, mut by) = (vec![], vec![]);
        for i in (0..x.len()).filter(|&i| inside[i]) {
            a += vol[i];
            ay += vol[i] * y[i];
            av += vol[i] * d.rows[i][kv_];
            bx.push(x[i]);
            by.push(y[i]);
        }
        let o = outline(
            &Frame {
                x: &x,
                y: &y,
                vol: &vol,
                inside: &inside,
            },
            dx,
        )
        .expect("bubble particles");
        let t = d.step as f64 * dt;
        let (yc, vc) = (ay / a, av / a);
        println!(
            "{t:.5} {:.5} {yc:.5} {vc:.5} {:.5} {a:.5} {}",
            o.circularity(),
            o.area,
            clusters(&bx, &by, 1.5 * dx)
        );
        ts.push(t);
        circ.push(o.circularity());
        vel.push(vc);
        yc_last = yc;
    }
    let argmin = (0..circ.len())
        .min_by(|&a, &b| circ[a].total_cmp(&circ[b]))
        .expect("frames");
    let argmax = (0..vel.len())
        .max_by(|&a, &b| vel[a].total_cmp(&vel[b]))
        .expect("frames");
    let (tc, cmin) = refine(&ts, &circ, argmin);
    let (mut tv, mut vmax) = refine(&ts, &vel, argmax);
    let mut t_end = *ts.last().unwrap();
    // the script's centroid.dat samples y_c and v_c every 0.01: finer than the dumps
    if let Ok(text) = std::fs::read_to_string(dir.join("centroid.dat")) {
        let rows: Vec<Vec<f64>> = text
            .lines()
            .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
            .map(|l| {
                l.split_whitespace()
                    .map(|w| w.parse().expect("a number"))
                    .collect()
            })
            .collect();
        let t: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let v: Vec<f64> = rows.iter().map(|r| r[2]).collect();
        let k = (0..v.len())
            .max_by(|&a, &b| v[a].total_cmp(&v[b]))
            .expect("samples");
        (tv, vmax) = refine(&t, &v, k);
        let last = rows.last().expect("samples");
        (t_end, yc_last) = (last[0], last[1]);
    }
    let err = |a: f64, b: f64| 100.0 * (a - b) / b;
    println!(
        "# minimum circularity {cmin:.4} at t = {tc:.3} (Hysing 2009: 0.9013 at 1.9000; {:+.2} %)",
        err(cmin, 0.9013)
    );
    println!("# largest rise velocity {vmax:.4} at t = {tv:.3} (Hysing 2009: 0.2417 at 0.9213; {:+.2} %)", err(vmax, 0.2417));
    println!(
        "# centroid y_c {yc_last:.4} at t = {t_end:.3} (Hysing 2009: 1.0813 at t = 3; {:+.2} %)",
        err(yc_last, 1.0813)
    );
}
