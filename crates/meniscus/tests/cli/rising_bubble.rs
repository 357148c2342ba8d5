//! The rising bubble of examples/rising_bubble (Hysing et al. 2009, test case 1) through the
//! real binary at a low resolution.

use crate::common::Run;
use meniscus_io::read_dump;
use std::path::Path;

/// nx = 20 (R/dx = 5), t = 1. Laws and bounds that hold at this resolution:
/// - the bubble stays one piece: its particles form one cluster (neighbours closer than
///   1.5 dx) at the end;
/// - it rises: y_c grows at every sample after the start-up (t > 0.1);
/// - its rise velocity never exceeds, after the start-up, the inviscid bound of a cylinder
///   accelerated from rest, v ≤ (ρ₁ − ρ₂) g t/(ρ₁ + ρ₂) (buoyancy against the bubble's mass and
///   the added mass ρ₁πR² of a cylinder in 2-D; drag only lowers it) — the start-up's
///   pressure jolt of about 0.02 is allowed for;
/// - the largest rise velocity up to t = 1 is within 10 % of the benchmark's 0.2417 (at
///   t = 0.9213; at nx = 40 the figure is within 3 %, see examples/rising_bubble/README.md).
#[test]
fn rising_bubble_rises_in_one_piece_at_the_benchmark_speed() {
    let ex = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/rising_bubble");
    let text = std::fs::read_to_string(ex.join("bubble.lmp")).unwrap();
    let run = Run::new("rising_bubble").file("in.lmp", &text);
    let out = run.run(&[
        "-var", "dname", "out", "-var", "nx", "20", "-var", "t_end", "1.0",
    ]);
    out.ok();
    let rows: Vec<Vec<f64>> = out
        .read("out/centroid.dat")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(|w| w.parse().unwrap()).collect())
        .collect();
    let (rho1, rho2, g) = (1000.0, 100.0, 0.98);
    let accel = (rho1 - rho2) * g / (rho1 + rho2);
    let mut vmax: f64 = 0.0;
    for w in rows.windows(2) {
        let (t, y, v) = (w[1][0], w[1][1], w[1][2]);
        vmax = vmax.max(v);
        if t > 0.1 {
            assert!(y > w[0][1], "y_c fell at t = {t}: {} -> {y}", w[0][1]);
        }
        assert!(
            v < accel * t + 0.02,
            "v_c = {v} at t = {t} above the inviscid bound"
        );
    }
    let end = rows.last().unwrap();
    // the last dump: one piece
    let mut frames = read_dump(
        out.dir.join("out").join(
            std::fs::read_dir(out.dir.join("out"))
                .unwrap()
                .filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.starts_with("dump"))
                .max()
                .unwrap(),
        ),
    )
    .unwrap();
    let f = frames.pop().unwrap();
    let (ty, x, y) = (
        f.column_f64("type").unwrap(),
        f.column_f64("x").unwrap(),
        f.column_f64("y").unwrap(),
    );
    let pts: Vec<(f64, f64)> = (0..ty.len())
        .filter(|&i| ty[i] == 2.0)
        .map(|i| (x[i], y[i]))
        .collect();
    let link = 1.5 / 20.0;
    let mut seen = vec![false; pts.len()];
    let mut stack = vec![0];
    seen[0] = true;
    while let Some(i) = stack.pop() {
        for j in 0..pts.len() {
            if !seen[j] && (pts[i].0 - pts[j].0).hypot(pts[i].1 - pts[j].1) < link {
                seen[j] = true;
                stack.push(j);
            }
        }
    }
    let reached = seen.iter().filter(|&&s| s).count();
    eprintln!(
        "rising bubble nx = 20: y_c {:.4} at t = {:.3}, largest v_c {vmax:.4} (benchmark 0.2417, {:+.1} %), {reached} of {} bubble particles in one piece",
        end[1],
        end[0],
        100.0 * (vmax - 0.2417) / 0.2417,
        pts.len()
    );
    assert_eq!(reached, pts.len(), "the bubble broke up");
    assert!(
        (vmax - 0.2417).abs() < 0.1 * 0.2417,
        "largest v_c {vmax} vs 0.2417"
    );
}
