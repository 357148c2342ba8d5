//! The subcommands: render, plot, analyze contact-angle, bench.

use crate::common::Run;
use std::process::Command;

fn meniscus(dir: &std::path::Path, args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_meniscus"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).to_string(),
        String::from_utf8_lossy(&o.stderr).to_string(),
    )
}

/// A synthetic sessile droplet of known angle θ on the lecture's lattice (dx = 1/121): a circular cap
/// of radius R whose centre sits at height −R cos θ below the wall surface, gas around it,
/// three wall rows below. Written as a dump frame.
fn droplet_dump(theta_deg: f64, step: u64) -> String {
    let dx = 1.0 / 121.0;
    let n = 127;
    let wall_y = 3.0 * dx;
    let th = theta_deg.to_radians();
    let r = 0.25 / th.sin().max(0.5);
    let (xc, yc) = (0.5 * n as f64 * dx, wall_y - r * th.cos());
    let mut rows = Vec::new();
    let mut id = 0;
    for j in 0..n {
        for i in 0..n {
            let (x, y) = ((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
            let t = if y < wall_y {
                3
            } else if (x - xc).powi(2) + (y - yc).powi(2) < r * r {
                2
            } else {
                1
            };
            id += 1;
            rows.push(format!("{id} {t} {x} {y} 0"));
        }
    }
    let l = n as f64 * dx;
    format!(
        "ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp pp\n0 {l}\n0 {l}\n-0.001 0.001\nITEM: ATOMS id type x y z\n{}\n",
        rows.len(),
        rows.join("\n")
    )
}

/// The analysis recovers a known angle from a dump file. The circle fit itself is tested
/// to 0.5° on synthetic droplets at this spacing in meniscus-analysis; here the whole path
/// (dump reading, spacing and wall detection) is checked to 1°.
#[test]
fn analyze_contact_angle_of_known_droplets() {
    let run = Run::new("analyze");
    let mut text = String::new();
    for (k, th) in [60.0, 60.0, 120.0, 120.0].iter().enumerate() {
        text.push_str(&droplet_dump(*th, 100 * k as u64));
    }
    std::fs::write(run.dir.join("d.dat"), text).unwrap();
    let (code, out, err) = meniscus(&run.dir, &["analyze", "contact-angle", "d.dat"]);
    assert_eq!(code, 0, "{out}{err}");
    let angles: Vec<f64> = out
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(angles.len(), 4, "{out}");
    for (a, want) in angles.iter().zip([60.0, 60.0, 120.0, 120.0]) {
        assert!((a - want).abs() < 1.0, "measured {a}, built {want}: {out}");
    }
    assert!(out.contains("# mean over the last 2 of 4 frames"), "{out}");
    // a file without the needed columns is a clear error
    std::fs::write(run.dir.join("bad.dat"), "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id x\n1 0.5\n").unwrap();
    let (code, out, err) = meniscus(&run.dir, &["analyze", "contact-angle", "bad.dat"]);
    assert_eq!(code, 1, "{out}");
    assert!(err.contains("no column 'y'"), "{err}");
}

/// A droplet still moving across the last half of the frames is named as such: synthetic
/// frames whose angle rises by 4° per frame (a trend of 8° over the last three) get the
/// "still moving" line, frames of one angle do not (their trend is 0 to the fit's digits).
#[test]
fn analyze_contact_angle_names_a_moving_droplet() {
    let run = Run::new("analyze-drift");
    let frames = |angles: &[f64]| {
        angles
            .iter()
            .enumerate()
            .map(|(k, th)| droplet_dump(*th, 100 * k as u64))
            .collect::<String>()
    };
    std::fs::write(
        run.dir.join("moving.dat"),
        frames(&[100.0, 104.0, 108.0, 112.0, 116.0, 120.0]),
    )
    .unwrap();
    std::fs::write(run.dir.join("still.dat"), frames(&[90.0; 6])).unwrap();
    let (code, out, err) = meniscus(&run.dir, &["analyze", "contact-angle", "moving.dat"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        out.contains("# still moving: the fit angle changed by +"),
        "{out}"
    );
    let drift: f64 = out
        .split(", drift ")
        .nth(1)
        .and_then(|s| s.split('°').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no drift in {out}"));
    assert!((drift - 8.0).abs() < 1.0, "drift {drift}: {out}");
    let (code, out, err) = meniscus(&run.dir, &["analyze", "contact-angle", "still.dat"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(!out.contains("still moving"), "{out}");
    assert!(
        out.contains(", drift +0.00° over them") || out.contains(", drift -0.00° over them"),
        "{out}"
    );
}

/// A synthetic 3-D sessile droplet of known angle θ on a cubic lattice (dx = 1/60): the
/// sites inside a spherical cap of the volume of a hemisphere of radius 0.2, whose centre sits
/// −R cos θ above the wall surface, gas around it, three wall layers below (z). A dump frame.
fn droplet_dump_3d(theta_deg: f64, step: u64) -> String {
    let dx = 1.0 / 60.0;
    let (n, nz) = (42, 26);
    let wall_z = 3.0 * dx;
    let c = theta_deg.to_radians().cos();
    let r = 0.2 * (2.0 / ((2.0 + c) * (1.0 - c).powi(2))).cbrt();
    let (xc, zc) = (0.5 * n as f64 * dx, wall_z - r * c);
    let mut rows = Vec::new();
    for k in 0..nz {
        for j in 0..n {
            for i in 0..n {
                let p = [i, j, k].map(|a| (a as f64 + 0.5) * dx);
                let d2 = (p[0] - xc).powi(2) + (p[1] - xc).powi(2) + (p[2] - zc).powi(2);
                let t = if p[2] < wall_z {
                    3
                } else if d2 < r * r {
                    2
                } else {
                    1
                };
                rows.push(format!("{} {t} {} {} {}", rows.len() + 1, p[0], p[1], p[2]));
            }
        }
    }
    let (l, h) = (n as f64 * dx, nz as f64 * dx);
    format!(
        "ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp pp\n0 {l}\n0 {l}\n0 {h}\nITEM: ATOMS id type x y z\n{}\n",
        rows.len(),
        rows.join("\n")
    )
}

/// A 3-D dump (its z column spreads) is measured with the sphere fit, the wall normal along
/// z. The fit itself is tested to 0.5° on lattice caps at this spacing in meniscus-analysis
/// (`contact_angle_3d`); here the whole path (dump reading, the dimension from the z column,
/// the spacing ∛(volume/N), the wall detection) is checked to 1°. The same frames forced to
/// 2-D (`--dim 2`) read the x–y plane, where there is no wall below the droplet: no angle.
#[test]
fn analyze_contact_angle_of_known_3d_droplets() {
    let run = Run::new("analyze3d");
    let text: String = [60.0, 120.0]
        .iter()
        .enumerate()
        .map(|(k, th)| droplet_dump_3d(*th, 100 * k as u64))
        .collect();
    std::fs::write(run.dir.join("d3.dat"), text).unwrap();
    let (code, out, err) = meniscus(&run.dir, &["analyze", "contact-angle", "d3.dat"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("sphere fit"), "{out}");
    let angles: Vec<f64> = out
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(angles.len(), 2, "{out}");
    for (a, want) in angles.iter().zip([60.0, 120.0]) {
        assert!((a - want).abs() < 1.0, "measured {a}, built {want}: {out}");
    }
    let (code, out, _) = meniscus(
        &run.dir,
        &["analyze", "contact-angle", "d3.dat", "--dim", "2"],
    );
    assert_ne!(code, 0, "{out}");
    let (code, _, err) = meniscus(
        &run.dir,
        &[
            "analyze",
            "contact-angle",
            "d3.dat",
            "--capillary-length",
            "0.2",
        ],
    );
    assert_eq!(code, 1);
    assert!(err.contains("this frame is 3-D"), "{err}");
}

/// A drop flattened by gravity (Bond number 1): the lattice sites (dx = 1/121) inside the 2-D
/// Young–Laplace outline of a 90° drop of area π·0.1875²/2 and capillary length 0.1875, gas
/// around it, three wall rows below. Law: `--capillary-length` fits that profile and gives
/// back 90° (to 1°: the fit's own tests hold 0.5° at 90° on such lattices, the rest is the
/// dump path), while the circle fit, which assumes no gravity, reads 74° (below 80°).
#[test]
fn analyze_contact_angle_with_gravity() {
    let dx = 1.0 / 121.0;
    let (wall_y, axis, l) = (3.0 * dx, 0.6, 0.1875);
    let area = 0.5 * std::f64::consts::PI * 0.1875f64.powi(2);
    let outline = meniscus_analysis::sessile::sessile_outline_2d(90.0, area, l);
    // for θ ≤ 90° the outline's half-width falls monotonically with height
    let half_width = |h: f64| {
        outline
            .windows(2)
            .find(|w| w[1][1] <= h && h <= w[0][1])
            .map(|w| w[0][0] + (h - w[0][1]) / (w[1][1] - w[0][1]) * (w[1][0] - w[0][0]))
    };
    let n = 145;
    let mut rows = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (x, y) = ((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
            let t = if y < wall_y {
                3
            } else if half_width(y - wall_y).is_some_and(|w| (x - axis).abs() < w) {
                2
            } else {
                1
            };
            rows.push(format!("{} {t} {x} {y} 0", rows.len() + 1));
        }
    }
    let side = n as f64 * dx;
    let run = Run::new("analyze_gravity");
    std::fs::write(
        run.dir.join("g.dat"),
        format!(
            "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp pp\n0 {side}\n0 {side}\n-0.001 0.001\nITEM: ATOMS id type x y z\n{}\n",
            rows.len(),
            rows.join("\n")
        ),
    )
    .unwrap();
    let (code, out, err) = meniscus(
        &run.dir,
        &[
            "analyze",
            "contact-angle",
            "g.dat",
            "--capillary-length",
            "0.1875",
        ],
    );
    assert_eq!(code, 0, "{out}{err}");
    let line = out.lines().find(|l| !l.starts_with('#')).unwrap();
    let cols: Vec<f64> = line
        .split_whitespace()
        .map(|w| w.parse().unwrap())
        .collect();
    assert!(out.contains("theta_profile_deg"), "{out}");
    assert!(
        (cols[7] - 90.0).abs() < 1.0,
        "profile fit {}: {out}",
        cols[7]
    );
    assert!(cols[1] < 80.0, "circle fit {}: {out}", cols[1]);
    assert!(out.contains("Young–Laplace profile"), "{out}");
    let (code, _, err) = meniscus(
        &run.dir,
        &[
            "analyze",
            "contact-angle",
            "g.dat",
            "--capillary-length",
            "0",
        ],
    );
    assert_eq!(code, 1);
    assert!(err.contains("--capillary-length must be positive"), "{err}");
}

#[test]
fn render_gif_picture_and_plot() {
    let run = Run::new("render");
    for k in 0..3 {
        std::fs::write(
            run.dir.join(format!("dump{k}.dat")),
            droplet_dump(90.0, 100 * k),
        )
        .unwrap();
    }
    let (code, out, err) = meniscus(
        &run.dir,
        &[
            "render",
            "dump0.dat",
            "dump1.dat",
            "dump2.dat",
            "-o",
            "run.gif",
        ],
    );
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("run.gif: 3 frames"), "{out}");
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts
        .read_info(std::fs::File::open(run.dir.join("run.gif")).unwrap())
        .unwrap();
    let mut frames = 0;
    while dec.read_next_frame().unwrap().is_some() {
        frames += 1;
    }
    assert_eq!(frames, 3);
    // the last frame as a picture, coloured by type: the wall rows (type 3, blue) at the bottom
    let (code, _, err) = meniscus(
        &run.dir,
        &["render", "dump2.dat", "-o", "last.png", "--size", "300"],
    );
    assert_eq!(code, 0, "{err}");
    let img = meniscus_io::read_png(run.dir.join("last.png")).unwrap();
    assert_eq!((img.width, img.height), (300, 300));
    let blue = (0..300).any(|x| img.pixel(x, 280) == Some([0, 0, 255]));
    assert!(blue, "no wall colour near the bottom of the picture");
    // a column file plotted
    std::fs::write(
        run.dir.join("ts.dat"),
        "# time rg ratio\n0 0.1 1\n0.1 0.12 1.1\n0.2 0.13 1.05\n",
    )
    .unwrap();
    let (code, out, err) = meniscus(
        &run.dir,
        &[
            "plot", "ts.dat", "--x", "time", "--y", "rg,3", "-o", "ts.png",
        ],
    );
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("2 of 3 rows"), "{out}");
    assert!(meniscus_io::read_png(run.dir.join("ts.png")).is_ok());
    let (code, _, err) = meniscus(&run.dir, &["plot", "ts.dat", "--y", "nope", "-o", "x.png"]);
    assert_eq!(code, 1);
    assert!(err.contains("no column 'nope'"), "{err}");
    let (code, _, err) = meniscus(&run.dir, &["render", "dump0.dat", "-o", "x.jpg"]);
    assert_eq!(code, 1);
    assert!(err.contains("must end in .gif, .png or .ppm"), "{err}");
}

#[test]
fn bench_prints_throughput_and_split() {
    let run = Run::new("bench");
    let (code, out, err) = meniscus(
        &run.dir,
        &[
            "bench",
            "contact-angle",
            "--nx",
            "20",
            "--steps",
            "5",
            "--threads",
            "1",
        ],
    );
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("particle-steps/s"), "{out}");
    assert!(out.contains("676 particles"), "{out}");
    assert!(out.contains("time split"), "{out}");
    let (code, _, err) = meniscus(&run.dir, &["bench", "nope"]);
    assert_eq!(code, 1);
    assert!(err.contains("unknown case 'nope'"), "{err}");
    let (code, _, err) = meniscus(&run.dir, &["bench", "--nx", "0"]);
    assert_eq!(code, 1);
    assert!(err.contains("--nx must be at least 1"), "{err}");
}

/// `bench --scaling`: the three arms of every round and the two medians, and a clear error
/// for a scaling run on one thread.
#[test]
fn bench_scaling_prints_ratio_and_ceiling() {
    let run = Run::new("bench-scaling");
    let args = [
        "bench",
        "--nx",
        "20",
        "--scaling",
        "--slice",
        "2",
        "--rounds",
        "3",
    ];
    let (code, out, err) = meniscus(
        &run.dir,
        &[&args[..], &["--threads", "2", "--per-round"]].concat(),
    );
    assert_eq!(code, 0, "{out}{err}");
    assert_eq!(out.matches("round: 1 thread").count(), 3, "{out}");
    assert!(out.contains("3 rounds of 2 steps per arm"), "{out}");
    assert!(out.contains("scaling 2 t / 1 t per round: median"), "{out}");
    assert!(out.contains("machine ceiling"), "{out}");
    assert!(
        out.contains("2 threads against the two copies together, per round: median"),
        "{out}"
    );
    let (code, _, err) = meniscus(&run.dir, &[&args[..], &["--threads", "1"]].concat());
    assert_eq!(code, 1);
    assert!(
        err.contains("--scaling needs --threads of 2 or more"),
        "{err}"
    );
}

/// `dump image` from a script: a known two-particle scene (type 1 red at the left, type 2
/// green at the right of a 2-D box, white background), PNG or PPM by the file name's ending;
/// the pixel colours are where the particles are.
#[test]
fn dump_image_two_particle_scene() {
    let script = "\
units si
dimension 2
atom_style meso/multiphase
boundary p p p
region box block 0 1 0 1 -0.01 0.01 units box
create_box 2 box
create_atoms 1 single 0.25 0.5 0 units box
create_atoms 2 single 0.75 0.5 0 units box
set group all mass 1.0
set group all meso_rho 1.0
pair_style sph/rhosum/multiphase 1
pair_coeff * * 0.1
fix integrate all meso
timestep 0
dump pic all image 1 pic.*.png type type adiam 0.2 view 0 0 zoom 1.8 box no 0.01 size 200 200
dump_modify pic backcolor white
dump ppm all image 1 pic.*.ppm type type adiam 0.2 view 0 0 zoom 1.8 box no 0.01 size 200 200
dump_modify ppm backcolor white
run 0
";
    let run = Run::new("dump_image").script(script);
    let out = run.run(&[]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    let img = meniscus_io::read_png(run.dir.join("pic.0.png")).unwrap();
    assert_eq!((img.width, img.height), (200, 200));
    // box width 1 fills 1.8/2 of... the centre of each disc: left half red, right half green
    let find = |c: [u8; 3]| {
        (0..200)
            .flat_map(|y| (0..200).map(move |x| (x, y)))
            .filter(|&(x, y)| img.pixel(x, y) == Some(c))
            .collect::<Vec<_>>()
    };
    let red = find([255, 0, 0]);
    let green = find([0, 128, 0]);
    assert!(!red.is_empty() && !green.is_empty(), "both discs drawn");
    let mean_x = |v: &[(usize, usize)]| v.iter().map(|p| p.0 as f64).sum::<f64>() / v.len() as f64;
    let mean_y = |v: &[(usize, usize)]| v.iter().map(|p| p.1 as f64).sum::<f64>() / v.len() as f64;
    assert!(
        mean_x(&red) < 90.0 && mean_x(&green) > 110.0,
        "red left, green right"
    );
    assert!(
        (mean_y(&red) - 100.0).abs() < 3.0 && (mean_y(&green) - 100.0).abs() < 3.0,
        "both at mid height"
    );
    assert_eq!(img.pixel(100, 5), Some([255, 255, 255]), "background");
    // the PPM is a binary P6 file of the same picture
    let ppm = std::fs::read(run.dir.join("pic.0.ppm")).unwrap();
    assert!(ppm.starts_with(b"P6\n200 200\n255\n"), "{:?}", &ppm[..16]);
    assert_eq!(ppm.len(), 15 + 200 * 200 * 3);
}

/// `dump vtu` from a script: one raw-appended .vtu per frame plus the .pvd series with the
/// times; read back with meshio (a real VTK reader) when python3 has it (CI installs it).
#[test]
fn dump_vtu_series_reads_in_meshio() {
    let script = "\
units si
dimension 2
atom_style meso/multiphase
boundary p p p
region box block 0 1 0 1 -0.01 0.01 units box
create_box 1 box
lattice sq 0.25 origin 0.5 0.5 0
create_atoms 1 box
set group all mass 0.0625
set group all meso_rho 1.0
pair_style sph/rhosum/multiphase 1
pair_coeff * * 0.75
compute rho all meso_rho/atom
fix integrate all meso
velocity all set 0.1 0 0 units box
timestep 0.01
dump v all vtu 5 flow.*.vtu id type x y z vx vy vz c_rho
run 10
";
    let run = Run::new("dump_vtu").script(script);
    let out = run.run(&[]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    let pvd = std::fs::read_to_string(run.dir.join("flow.pvd")).expect("a .pvd series");
    let times: Vec<f64> = pvd
        .split("timestep=\"")
        .skip(1)
        .map(|s| s.split('"').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(times.len(), 3, "{pvd}");
    for (t, want) in times.iter().zip([0.0, 0.05, 0.1]) {
        assert!((t - want).abs() < 1e-12, "{pvd}");
    }
    let vtus: Vec<_> = ["flow.0.vtu", "flow.5.vtu", "flow.10.vtu"]
        .iter()
        .map(|f| run.dir.join(f))
        .collect();
    for v in &vtus {
        let head = std::fs::read(v).unwrap();
        let text = String::from_utf8_lossy(&head[..head.len().min(2000)]).to_string();
        assert!(
            text.contains("encoding=\"raw\"") && text.contains("header_type=\"UInt64\""),
            "{text}"
        );
    }
    let have_meshio = std::process::Command::new("python3")
        .args(["-c", "import meshio"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    if !have_meshio {
        println!(
            "note: python3 with meshio not found; the meshio check is skipped (pip install meshio)"
        );
        return;
    }
    let check = "import sys, meshio, numpy as np\n\
m = meshio.read(sys.argv[1])\n\
assert m.points.shape == (16, 3), m.points.shape\n\
pd = m.point_data\n\
assert sorted(pd['id'].reshape(-1).tolist()) == list(range(1, 17))\n\
assert np.allclose(pd['v'][:, 0], 0.1)\n\
assert np.all(pd['c_rho'] > 0.5)\n\
print('OK', sorted(pd.keys()))\n";
    let o = std::process::Command::new("python3")
        .args(["-c", check])
        .arg(&vtus[2])
        .output()
        .unwrap();
    let so = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && so.contains("OK"),
        "meshio: {so}{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// `sph/surfacetension reference` selects the reference's surface stress; its pair_coeff
/// lines still name sph/surfacetension; the default is the corrected model (docs/wetting.md).
#[test]
fn surfacetension_reference_keyword() {
    let base = "\
units si
dimension 2
atom_style meso/multiphase
boundary p p p
region box block 0 1 0 1 -0.01 0.01 units box
create_box 2 box
lattice sq 0.1 origin 0.5 0.5 0
create_atoms 1 box
set group all mass 0.01
set group all meso_rho 1.0
STYLE
pair_coeff * * sph/rhosum/multiphase 0.3
pair_coeff * * sph/colorgradient 0.3 1.0
pair_coeff * * sph/taitwater/multiphase 1 10 0.05 1 0.3 0
pair_coeff * * sph/surfacetension 0.3
fix integrate all meso
timestep 1e-4
run 2
";
    for style in [
        "pair_style hybrid/overlay sph/rhosum/multiphase 1 sph/colorgradient 1 sph/taitwater/multiphase sph/surfacetension",
        "pair_style hybrid/overlay sph/rhosum/multiphase 1 sph/colorgradient 1 sph/taitwater/multiphase sph/surfacetension reference",
    ] {
        let run = Run::new("st_reference").script(&base.replace("STYLE", style));
        let out = run.run(&[]);
        assert_eq!(out.code, 0, "{style}\n{}{}", out.stdout, out.stderr);
    }
    let run = Run::new("st_bad").script(&base.replace(
        "STYLE",
        "pair_style hybrid/overlay sph/rhosum/multiphase 1 sph/surfacetension bogus",
    ));
    let out = run.run(&[]);
    assert_eq!(out.code, 1, "{}", out.stdout);
    assert!(out.stderr.contains("bogus"), "{}", out.stderr);
}
