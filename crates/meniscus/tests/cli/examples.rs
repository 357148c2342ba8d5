//! The examples of `examples/` (square_to_circle, poiseuille, shock_tube, heat_conduction,
//! boiling, flow_around_cylinder) run through the real binary at a small resolution, each
//! checked against its law with a tolerance that holds at that resolution (the figures at the
//! examples' default resolutions are in README.md, "Examples").

use crate::common::{Out, Run};
use meniscus_analysis::{heat, poiseuille::Poiseuille, riemann, shape};
use meniscus_io::{read_dump, DumpFrame};
use std::path::Path;

/// Copies `examples/DIR/SCRIPT` into a fresh directory as `in.lmp` and runs it with `-var`
/// pairs; the outputs go to `out/`.
fn run_example(dir: &str, script: &str, vars: &[(&str, &str)]) -> Out {
    let ex = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(dir);
    let text = std::fs::read_to_string(ex.join(script)).unwrap();
    let run = Run::new(dir).file("in.lmp", &text);
    let mut args = vec!["-var", "dname", "out"];
    for (k, v) in vars {
        args.extend(["-var", k, v]);
    }
    let out = run.run(&args);
    out.ok();
    out
}

/// The last frame of a dump file.
fn last_frame(out: &Out, name: &str) -> DumpFrame {
    let mut frames = read_dump(out.dir.join(name)).unwrap();
    frames.pop().expect("a frame")
}

fn col(f: &DumpFrame, name: &str) -> Vec<f64> {
    f.column_f64(name)
        .unwrap_or_else(|| panic!("dump has no column {name}: {:?}", f.names))
}

/// Rows of numbers of a column file, `#` lines and blank lines left out.
fn numbers(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .map(|w| w.parse::<f64>().unwrap())
                .collect()
        })
        .collect()
}

/// The number after `key` on the first stdout line that contains it.
fn printed(out: &Out, key: &str) -> f64 {
    let line = out
        .stdout
        .lines()
        .find(|l| l.contains(key))
        .unwrap_or_else(|| panic!("no '{key}' in stdout:\n{}", out.stdout));
    let rest = &line[line.find(key).unwrap() + key.len()..];
    rest.split(|c: char| c.is_whitespace() || c == ',' || c == ';' || c == ')')
        .find(|w| !w.is_empty())
        .and_then(|w| w.parse().ok())
        .unwrap_or_else(|| panic!("no number after '{key}' in: {line}"))
}

/// Phase-2 positions of a frame, their radius of gyration and largest distance from their
/// centre.
fn phase2_shape(f: &DumpFrame, ndim: usize) -> (usize, f64, f64) {
    let ty = col(f, "type");
    let pick = |name: &str| -> Vec<f64> {
        col(f, name)
            .into_iter()
            .zip(&ty)
            .filter(|(_, t)| **t == 2.0)
            .map(|(x, _)| x)
            .collect()
    };
    let (x, y, z) = (pick("x"), pick("y"), pick("z"));
    let zs = (ndim == 3).then_some(z.as_slice());
    let g = shape::gyration(&x, &y, zs, None).unwrap();
    let n = x.len() as f64;
    let c = [
        x.iter().sum::<f64>() / n,
        y.iter().sum::<f64>() / n,
        z.iter().sum::<f64>() / n,
    ];
    let rmax = (0..x.len())
        .map(|i| {
            let d = [
                x[i] - c[0],
                y[i] - c[1],
                if ndim == 3 { z[i] - c[2] } else { 0.0 },
            ];
            (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
        })
        .fold(0.0, f64::max);
    (x.len(), g.rg, rmax)
}

/// Square → circle (2-D, nx = 20, 64 particles of phase 2, t = 0.5): Rg ends within 2 % of
/// R/√2 of the circle of equal area (measured −1.3 %), it has moved from the lattice
/// square's value by more than half the gap, and the corners have gone: no phase-2 particle
/// is farther than R from the centre (the square's corners were at 1.10 R).
#[test]
fn square_relaxes_to_the_circle_of_equal_area() {
    let nx = 20.0;
    let out = run_example(
        "square_to_circle",
        "square.lmp",
        &[("nx", "20"), ("ndim", "2"), ("t_end", "0.5")],
    );
    let dx = 1.0 / nx;
    let first = read_dump(out.dir.join("out/dump00000000.dat")).unwrap();
    let (n, rg0, rmax0) = phase2_shape(&first[0], 2);
    let last = last_frame(&out, "out/dump00000400.dat");
    let (n_end, rg_dump, rmax) = phase2_shape(&last, 2);
    assert_eq!(n, n_end);
    let r = shape::equivalent_radius_2d(n, dx);
    let rg_circle = shape::rg_disc(r);
    let rows = numbers(&out.read("out/rg.dat"));
    let end = rows.last().unwrap();
    let (t, rg) = (end[0], end[1]);
    assert!((t - 0.5).abs() < 1e-9, "last print at t = {t}");
    assert!(
        (end[2] - rg_circle).abs() < 1e-12 * rg_circle,
        "script's expected Rg {}",
        end[2]
    );
    // the dump has 6 significant digits
    assert!(
        (rg - rg_dump).abs() < 1e-5 * rg,
        "fix print {rg} vs dump {rg_dump}"
    );
    let err = (rg - rg_circle) / rg_circle;
    eprintln!("square -> circle nx 20: Rg {rg0:.5} -> {rg:.5}, circle {rg_circle:.5} ({err:+.4}); r_max {rmax0:.4} -> {rmax:.4}, R {r:.4}");
    assert!(err.abs() < 0.02, "Rg {rg} vs {rg_circle}: {err:+.4}");
    assert!(
        rg0 - rg > 0.5 * (rg0 - rg_circle),
        "Rg {rg0} -> {rg}, circle {rg_circle}"
    );
    assert!(
        rmax0 > 1.05 * r && rmax < r,
        "largest radius {rmax0} -> {rmax}, R = {r}"
    );
    assert!((printed(&out, "relative difference") - err).abs() < 1e-9);
}

/// Cube → sphere (3-D, nx = 16, a 6³ cube, R/dx = 3.7, t = 0.5): Rg ends within 3 % of
/// √(3/5) R of the sphere of equal volume (measured −2.1 %, coarse) and has moved from the
/// cube's value by more than half the gap.
#[test]
fn cube_relaxes_to_the_sphere_of_equal_volume() {
    let out = run_example(
        "square_to_circle",
        "square.lmp",
        &[("nx", "16"), ("ndim", "3"), ("t_end", "0.5")],
    );
    let dx = 1.0 / 16.0;
    let first = read_dump(out.dir.join("out/dump00000000.dat")).unwrap();
    let (n, rg0, _) = phase2_shape(&first[0], 3);
    assert_eq!(n, 216);
    let rg_sphere = shape::rg_sphere(shape::equivalent_radius_3d(n, dx));
    let rows = numbers(&out.read("out/rg.dat"));
    let rg = rows.last().unwrap()[1];
    let err = (rg - rg_sphere) / rg_sphere;
    eprintln!("cube -> sphere nx 16: Rg {rg0:.5} -> {rg:.5}, sphere {rg_sphere:.5} ({err:+.4})");
    assert!(err.abs() < 0.03, "Rg {rg} vs {rg_sphere}: {err:+.4}");
    assert!(
        rg0 - rg > 0.5 * (rg0 - rg_sphere),
        "Rg {rg0} -> {rg}, sphere {rg_sphere}"
    );
}

/// Reverse Poiseuille (Morris 1997 parameters, ny = 22 rows, so dx = L/11): the profile of
/// `fix ave/spatial`, averaged over t = 0.5 ... 1 s, against the series solution averaged over
/// the same steps: the peak within 3 % (measured +1.0 %) and every row within 3 % of the
/// peak (measured 1.1 %).
#[test]
fn poiseuille_profile_follows_the_series_solution() {
    let ny = 22;
    let out = run_example("poiseuille", "poiseuille.lmp", &[("ny", "22")]);
    let (l, f, nu) = (1e-3, 1e-4, 1e-6);
    let exact = Poiseuille::new(l, f, nu).unwrap();
    let dx = 2.0 * l / ny as f64;
    // the script's time step and run length
    let dt = f64::min(0.25 * dx / 1.25e-4, 0.125 * dx * dx / nu);
    let nsteps = (0.5 * l * l / nu / dt).round() as u64;
    let text = out.read("out/vx.av");
    let rows: Vec<Vec<f64>> = numbers(&text)
        .into_iter()
        .filter(|r| r.len() == 4)
        .collect();
    assert_eq!(rows.len(), ny);
    let mut peak: f64 = 0.0;
    let mut worst: f64 = 0.0;
    for r in &rows {
        let y = r[1] * 2.0 * l;
        let v_exact = (nsteps + 1..=2 * nsteps)
            .map(|s| exact.reverse_velocity(y, s as f64 * dt))
            .sum::<f64>()
            / nsteps as f64;
        worst = worst.max((r[3] - v_exact).abs() / exact.peak());
        peak = peak.max(r[3]);
    }
    // rows sit at y = L/2 and 3L/2 when ny = 2 mod 4
    let peak_exact = (nsteps + 1..=2 * nsteps)
        .map(|s| exact.velocity(0.5 * l, s as f64 * dt))
        .sum::<f64>()
        / nsteps as f64;
    let err = (peak - peak_exact) / peak_exact;
    eprintln!("poiseuille ny 22: peak {peak:.5e} vs {peak_exact:.5e} ({err:+.4}); worst row {worst:.4} of the peak");
    assert!(err.abs() < 0.03, "peak {peak} vs {peak_exact}: {err:+.4}");
    assert!(worst < 0.03, "largest deviation {worst:.4} of the peak");
    assert!((printed(&out, "F L^2/(8 nu) =") - exact.peak()).abs() < 1e-12 * exact.peak());
}

/// Shock tube (ρ, e, m = 1, 2.5, 1 | 0.25, 0.625, 0.25; lattice 1, h = 4, t = 20), the tube
/// shortened to x ∈ [−60, 70] so its free ends stay out of the star region: the plateau means
/// within 5 % of the exact Riemann solution (measured: ρ*L +1.5 %, ρ*R −1.5 %, u* −1.3 %,
/// p* +2.0 % left and −1.3 % right of the contact), and the total energy conserved to 1e−5
/// (measured 1.4e−6).
#[test]
fn shock_tube_plateaus_match_the_riemann_solution() {
    let out = run_example(
        "shock_tube",
        "shock.lmp",
        &[("xlo", "-60"), ("xhi", "70"), ("t_end", "20")],
    );
    let left = riemann::State::new(1.0, 0.0, 0.4 * 1.0 * 2.5);
    let right = riemann::State::new(0.25, 0.0, 0.4 * 0.25 * 2.5);
    let sol = riemann::solve(left, right, 1.4).unwrap();
    let f = last_frame(&out, "out/final.dat");
    let (x, rho, vx, e, m) = (
        col(&f, "x"),
        col(&f, "c_rho"),
        col(&f, "vx"),
        col(&f, "c_e"),
        col(&f, "mass"),
    );
    let mean = |lo: f64, hi: f64, v: &dyn Fn(usize) -> f64| {
        let idx: Vec<usize> = (0..x.len()).filter(|&i| x[i] > lo && x[i] < hi).collect();
        assert!(idx.len() >= 20, "{} particles in ({lo}, {hi})", idx.len());
        idx.iter().map(|&i| v(i)).sum::<f64>() / idx.len() as f64
    };
    let p = |i: usize| 0.4 * rho[i] * e[i] / m[i];
    // star regions at t = 20: rarefaction tail −9.1, contact 12.2, shock 32.2
    let rho_l = mean(-2.0, 8.0, &|i| rho[i]);
    let rho_r = mean(16.0, 27.0, &|i| rho[i]);
    let u = mean(-2.0, 27.0, &|i| vx[i]);
    let p_l = mean(-2.0, 8.0, &p);
    let p_r = mean(16.0, 27.0, &p);
    for (name, got, want) in [
        ("rho*L", rho_l, sol.rho_star_left),
        ("rho*R", rho_r, sol.rho_star_right),
        ("u*", u, sol.u_star),
        ("p* left of the contact", p_l, sol.p_star),
        ("p* right of the contact", p_r, sol.p_star),
    ] {
        let err = (got - want) / want;
        eprintln!("shock tube: {name} {got:.4} vs {want:.4} ({err:+.4})");
        assert!(err.abs() < 0.05, "{name}: {got} vs {want} ({err:+.4})");
    }
    let e_end = printed(&out, "ke + sum e =");
    let e0 = printed(&out, "initially");
    eprintln!("shock tube: energy {e0} -> {e_end}");
    assert!(((e_end - e0) / e0).abs() < 1e-5, "energy {e0} -> {e_end}");
}

/// Heat conduction (D = 1e−4, h = 2 dx, nx = 100, t = 4): every particle's e within 2 % of
/// the jump ΔE = 1 of 1.5 + 0.5 erf((x − x0)/√(4Dt)) (measured 0.29 %), and Σe conserved to
/// round-off; the printed values at x0 ± √(4Dt) are 1.5 ± 0.5 erf(1).
#[test]
fn heat_conduction_follows_the_erf_profile() {
    let out = run_example(
        "heat_conduction",
        "heat.lmp",
        &[("nx", "100"), ("t_end", "4.0")],
    );
    let (d, t, x0): (f64, f64, f64) = (1e-4, 4.0, 0.495);
    let ell = (4.0 * d * t).sqrt();
    let f = last_frame(&out, "out/final.dat");
    let (x, e) = (col(&f, "x"), col(&f, "c_e"));
    assert_eq!(x.len(), 1000);
    let mut worst: f64 = 0.0;
    for (xi, ei) in x.iter().zip(&e) {
        let want = 1.5 + 0.5 * heat::erf((xi - x0) / ell);
        worst = worst.max((ei - want).abs());
    }
    eprintln!("heat conduction nx 100: largest deviation {worst:.4} of the jump");
    assert!(worst < 0.02, "largest deviation {worst} of the jump 1");
    let sum: f64 = e.iter().sum();
    assert!((sum - 1500.0).abs() < 1e-9, "sum of e {sum}");
    assert!((printed(&out, "E(x0 + ell) =") - (1.5 + 0.5 * heat::erf(1.0))).abs() < 1e-9);
    assert!((printed(&out, "E(x0 - ell) =") - (1.5 - 0.5 * heat::erf(1.0))).abs() < 1e-9);
}

/// The rows of `out/radius.dat` (t R ...) of a boiling example: the vapour never shrinks
/// (in-place evaporation, no condensation) and grows over the run; every particle of the last
/// frame lies between T_sat = 0 and the hottest temperature of the set-up, 1 (the maximum
/// principle of conduction, the interface held at T_sat).
fn boiling_rows(out: &Out) -> (Vec<Vec<f64>>, DumpFrame) {
    let rows = numbers(&std::fs::read_to_string(out.dir.join("out/radius.dat")).unwrap());
    assert!(rows.len() >= 10, "{rows:?}");
    for w in rows.windows(2) {
        assert!(w[1][1] >= w[0][1], "R fell: {:?} -> {:?}", w[0], w[1]);
    }
    assert!(
        rows[rows.len() - 1][1] > 1.2 * rows[0][1],
        "no growth: {rows:?}"
    );
    // the dumps are numbered by step, zero-padded: the greatest name is the last
    let last = std::fs::read_dir(out.dir.join("out"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.starts_with("dump"))
        .max()
        .expect("a dump");
    let f = last_frame(out, &format!("out/{last}"));
    for t in col(&f, "c_T") {
        assert!((-1e-9..=1.0 + 1e-9).contains(&t), "T = {t}");
    }
    (rows, f)
}

/// The bubble on a heated wall (nx = 20, t = 0.1): it grows, and the heater's particles stay
/// at T_w = 1 (setmeso with setmesode 0), to the dump's digits.
#[test]
fn boiling_wall_bubble_grows_over_the_heater() {
    let vars = [("nx", "20"), ("t_end", "0.1"), ("lambda", "0.4647859206")];
    let out = run_example("boiling", "wall.lmp", &vars);
    let (_, f) = boiling_rows(&out);
    let (ty, x, y, t) = (col(&f, "type"), col(&f, "x"), col(&f, "y"), col(&f, "c_T"));
    let heater: Vec<f64> = (0..ty.len())
        .filter(|&i| ty[i] == 3.0 && y[i] < 0.15 && (x[i] - 0.5).abs() < 0.15)
        .map(|i| t[i])
        .collect();
    assert_eq!(heater.len(), 18, "three rows of six heater particles");
    assert!(heater.iter().all(|&t| (t - 1.0).abs() < 1e-9), "{heater:?}");
}

/// The bubble in superheated liquid (R_end/dx = 10, Ja = 0.5, β = 0.78106, `model enthalpy
/// capillary 0.05dx front 0.17`): Scriven's R = 2β√(αt) at every sample within 5 %
/// (measured 3.2 %; the research study gives 3.2, 1.7, 1.0 % at R_end/dx = 10, 20, 40, the
/// error falling as dx), R counting the mass whose latent heat the interface holds
/// (`f_boil[4]`); the run ends where the law reaches R_end = 1 (to 1 %); without β the script
/// stops with exit status 1 and says why.
#[test]
fn boiling_superheated_bubble_follows_scrivens_law() {
    let vars = [("nx", "10"), ("beta", "0.7810619641")];
    let out = run_example("boiling", "superheated.lmp", &vars);
    let (rows, _) = boiling_rows(&out);
    let worst = rows
        .iter()
        .map(|r| (r[1] / r[2] - 1.0).abs())
        .fold(0.0, f64::max);
    eprintln!("superheated nx 10: largest |R − R_law|/R_law {worst:.4}");
    assert!(worst < 0.05, "{rows:?}");
    let law = printed(&out, ", law");
    assert!((law - 1.0).abs() < 0.01, "law at the end {law}");
    let ex = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/boiling");
    let text = std::fs::read_to_string(ex.join("superheated.lmp")).unwrap();
    let bad = Run::new("boiling_no_beta")
        .file("in.lmp", &text)
        .run(&["-var", "dname", "out"]);
    assert_eq!(bad.code, 1, "{}{}", bad.stdout, bad.stderr);
    assert!(bad.stdout.contains("give beta"), "{}", bad.stdout);
}

/// The last running average of an `ave/spatial` file: (y in units of L, vx) per bin.
fn last_profile(text: &str) -> Vec<(f64, f64)> {
    let mut bins = Vec::new();
    for r in numbers(text) {
        match r.len() {
            2 => bins.clear(),
            4 => bins.push((r[1], r[3])),
            _ => {}
        }
    }
    bins
}

/// Flow through a periodic array of cylinders (Morris, Fox & Zhu 1997, Fig. 6) at nx = 31,
/// averaged over 3000 s after 1500 s (3,460 steps). Laws: (1) the geometry is symmetric about
/// y = L/2, and so is the steady profile; (2) no slip: the cylinder's particles do not move;
/// (3) Morris's finite elements: the profile half-way between cylinders within 10 % rms of
/// their largest velocity (measured 7.25 %; at this resolution h = 0.29 R, and the no-slip surface sits within dx/2 of the
/// drawn circle, which moves the flow through the gap by several per cent: 3.42 % at nx = 51,
/// 2.86 % at 102, docs/validation.md).
#[test]
fn cylinder_array_profile_follows_the_finite_elements() {
    let out = run_example(
        "flow_around_cylinder",
        "cylinder.lmp",
        &[("nx", "31"), ("t_average", "3000")],
    );
    let ex = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/flow_around_cylinder");
    let fem = numbers(&std::fs::read_to_string(ex.join("morris1997_fig6_between.dat")).unwrap());
    let between = last_profile(&out.read("out/between.av"));
    let through = last_profile(&out.read("out/through.av"));
    let peak = between.iter().map(|b| b.1).fold(0.0, f64::max);
    let n = between.len();
    let asym = (0..n)
        .map(|k| (between[k].1 - between[n - 1 - k].1).abs())
        .fold(0.0, f64::max)
        / peak;
    let l = 0.1;
    // bins wrap round: extend by one period-shifted bin on either side
    let mut ext: Vec<(f64, f64)> = vec![(between[n - 1].0 * l - l, between[n - 1].1)];
    ext.extend(between.iter().map(|&(y, v)| (y * l, v)));
    ext.push((between[0].0 * l + l, between[0].1));
    let top = fem.iter().map(|r| r[1]).fold(0.0, f64::max);
    let mut sum = 0.0;
    for r in &fem {
        let k = ext
            .windows(2)
            .position(|w| w[0].0 <= r[0] && r[0] <= w[1].0)
            .unwrap();
        let ((ya, va), (yb, vb)) = (ext[k], ext[k + 1]);
        let s = va + (vb - va) * (r[0] - ya) / (yb - ya);
        sum += ((s - r[1]) / top).powi(2);
    }
    let rms = (sum / fem.len() as f64).sqrt();
    let inside = through
        .iter()
        .filter(|b| (b.0 * l - 0.05).abs() < 0.02 - 3.0 * l / 31.0)
        .map(|b| b.1.abs())
        .fold(0.0, f64::max);
    eprintln!("cylinder nx 31: between-line rms {rms:.4} of the FEM peak {top:.4e} (SPH peak {peak:.4e}); asymmetry {asym:.2e}; inside the cylinder {inside:.2e}");
    assert!(rms < 0.10, "rms {rms}");
    assert!(asym < 0.01, "asymmetry {asym}");
    assert!(inside < 1e-3 * peak, "cylinder moves: {inside}");
}
