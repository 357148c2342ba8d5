//! `meniscus analyze contact-angle DUMP...`: the contact angle of a sessile droplet, frame
//! by frame, with the mean over the last half of the frames; in 2-D (circle fit, wall normal
//! y) or 3-D (sphere fit, wall normal z), told apart by the spread of the z column.

use meniscus_analysis::contact_angle::{contact_angle, ContactAngleParams, WallSide, WallSurface};
use meniscus_analysis::contact_angle_3d::contact_angle_3d;
use meniscus_analysis::sessile::fit_droplet_profile;
use meniscus_analysis::stats::linear_fit;
use meniscus_io::DumpReader;
use std::path::PathBuf;

/// Arguments of `meniscus analyze`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    what: What,
}

#[derive(Debug, clap::Subcommand)]
enum What {
    /// Contact angle through the liquid: circle (3-D: sphere) fit to the interface above the
    /// wall, and 2·atan(2H/W) from cap height and base width as a cross-check.
    ContactAngle(ContactArgs),
}

#[derive(Debug, clap::Args)]
struct ContactArgs {
    /// Dump files with columns id type x y, and z for a 3-D droplet (one or many frames each).
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Dimension of the droplet: 2 (circle fit, wall normal along y) or 3 (sphere fit, wall
    /// normal along z). Default: 3 when the frame has a z column whose values spread, else 2.
    #[arg(long, value_parser = clap::value_parser!(u8).range(2..=3))]
    dim: Option<u8>,
    /// Type of the droplet particles.
    #[arg(long, default_value_t = 2)]
    droplet_type: i64,
    /// Type of the wall particles (its highest layer below the droplet is the wall surface).
    #[arg(long, default_value_t = 3)]
    wall_type: i64,
    /// Height of the wall surface instead of detecting it (its z in 3-D).
    #[arg(long)]
    wall_y: Option<f64>,
    /// Particle spacing (default: from the box and the particle count, √(area/N), in 3-D
    /// ∛(volume/N)).
    #[arg(long)]
    spacing: Option<f64>,
    /// The droplet hangs from a wall above it.
    #[arg(long)]
    top: bool,
    /// Capillary length √(α/(Δρ g)) of a drop under gravity: adds the angle of the 2-D
    /// Young–Laplace profile fitted to the whole interface (a drop flattened by gravity is
    /// not a circular cap, so the circle fit reads too low).
    #[arg(long)]
    capillary_length: Option<f64>,
}

pub fn run(a: Args) -> Result<(), String> {
    let What::ContactAngle(c) = a.what;
    if let Some(l) = c.capillary_length {
        if !(l > 0.0) {
            return Err(format!("--capillary-length must be positive, not {l}"));
        }
    }
    // per frame: step, then the angles (circle fit, cap, and the profile fit if asked)
    let mut rows: Vec<(u64, Vec<f64>)> = Vec::new();
    let mut any_3d = false;
    let profile_col = if c.capillary_length.is_some() {
        " theta_profile_deg"
    } else {
        ""
    };
    println!("# step theta_fit_deg theta_cap_deg radius base_width height points{profile_col}");
    for path in &c.files {
        let name = path.display().to_string();
        for f in DumpReader::open(path).map_err(|e| e.to_string())? {
            let f = f.map_err(|e| e.to_string())?;
            let col = |n: &str| {
                f.column_f64(n)
                    .ok_or_else(|| format!("{name}: step {}: no column '{n}'", f.meta.step))
            };
            let (x, y) = (col("x")?, col("y")?);
            let types: Vec<i64> = col("type")?.into_iter().map(|t| t as i64).collect();
            let z = f.column_f64("z");
            let three_d = match c.dim {
                Some(d) => d == 3,
                None => z.as_ref().is_some_and(|z| {
                    let (lo, hi) = z.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |m, &v| {
                        (m.0.min(v), m.1.max(v))
                    });
                    hi > lo
                }),
            };
            let (lo, hi) = (f.meta.lo, f.meta.hi);
            let dx = c.spacing.unwrap_or_else(|| {
                let n = f.len().max(1) as f64;
                if three_d {
                    ((hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]) / n).cbrt()
                } else {
                    ((hi[0] - lo[0]) * (hi[1] - lo[1]) / n).sqrt()
                }
            });
            let wall = match c.wall_y {
                Some(y) => WallSurface::Height(y),
                None => WallSurface::FromWallParticles,
            };
            let mut p = ContactAngleParams::new(c.droplet_type, dx, wall);
            p.wall_type = Some(c.wall_type);
            if c.top {
                p.side = WallSide::Top;
            }
            any_3d |= three_d;
            let r = if three_d {
                if c.capillary_length.is_some() {
                    return Err(format!(
                        "{name}: step {}: --capillary-length fits the 2-D Young–Laplace profile; this frame is 3-D",
                        f.meta.step
                    ));
                }
                let z = z.ok_or_else(|| format!("{name}: step {}: no column 'z'", f.meta.step))?;
                contact_angle_3d(&x, &y, &z, &types, &p).map(|r| {
                    (
                        r.theta_fit_deg,
                        r.theta_cap_deg,
                        r.radius,
                        r.base_diameter,
                        r.height,
                        r.points_used,
                    )
                })
            } else {
                contact_angle(&x, &y, &types, &p).map(|r| {
                    (
                        r.theta_fit_deg,
                        r.theta_cap_deg,
                        r.radius,
                        r.base_width,
                        r.height,
                        r.points_used,
                    )
                })
            };
            let (theta_fit, theta_cap, radius, base, height, points) = match r {
                Ok(r) => r,
                Err(e) => {
                    println!("# step {}: no angle: {e}", f.meta.step);
                    continue;
                }
            };
            let mut angles = vec![theta_fit, theta_cap];
            let mut line = format!(
                "{} {theta_fit:.3} {theta_cap:.3} {radius:.6} {base:.6} {height:.6} {points}",
                f.meta.step
            );
            if let Some(l) = c.capillary_length {
                match fit_droplet_profile(&x, &y, &types, &p, l) {
                    Ok(fit) => {
                        line.push_str(&format!(" {:.3}", fit.theta_deg));
                        angles.push(fit.theta_deg);
                    }
                    Err(e) => {
                        println!("# step {}: no profile fit: {e}", f.meta.step);
                        continue;
                    }
                }
            }
            println!("{line}");
            rows.push((f.meta.step, angles));
        }
    }
    if rows.is_empty() {
        return Err("no frame gave an angle".into());
    }
    let half = &rows[rows.len() / 2..];
    let n = half.len() as f64;
    let mean = |k: usize| half.iter().map(|r| r.1[k]).sum::<f64>() / n;
    let sd = |k: usize| {
        if n < 2.0 {
            return 0.0;
        }
        let m = mean(k);
        (half.iter().map(|r| (r.1[k] - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    };
    let mut summary = format!(
        "# mean over the last {} of {} frames: {} fit {:.2}° (sd {:.2}), 2atan(2H/W) {:.2}° (sd {:.2})",
        half.len(),
        rows.len(),
        if any_3d { "sphere" } else { "circle" },
        mean(0),
        sd(0),
        mean(1),
        sd(1)
    );
    if c.capillary_length.is_some() {
        summary.push_str(&format!(
            ", Young–Laplace profile {:.2}° (sd {:.2})",
            mean(2),
            sd(2)
        ));
    }
    let drift = window_drift(half);
    if let Some(d) = drift {
        summary.push_str(&format!(", drift {:+.2}° over them", d.change));
    }
    println!("{summary}");
    if let Some(d) = drift.filter(DriftFit::still_moving) {
        println!(
            "# still moving: the fit angle changed by {:+.2}° over the last half (scatter about its trend {:.2}°); run longer before taking the mean as the equilibrium",
            d.change, d.scatter
        );
    }
    Ok(())
}

/// The least-squares trend of the fit angle over the frames of the window.
#[derive(Clone, Copy)]
struct DriftFit {
    /// Change of the trend line from the first frame of the window to the last (°).
    change: f64,
    /// Standard deviation of the angles about the trend line (°).
    scatter: f64,
}

impl DriftFit {
    /// A trend of more than 1° across the window (the window mean then sits more than 0.5°
    /// from its end, a quarter of the 2° to which contact angles are judged) that stands
    /// above twice the scatter about it.
    fn still_moving(&self) -> bool {
        self.change.abs() > 1.0 && self.change.abs() > 2.0 * self.scatter
    }
}

/// The trend of the fit angle (column 0) against the step, over at least 3 frames.
fn window_drift(rows: &[(u64, Vec<f64>)]) -> Option<DriftFit> {
    if rows.len() < 3 {
        return None;
    }
    let steps: Vec<f64> = rows.iter().map(|r| r.0 as f64).collect();
    let angles: Vec<f64> = rows.iter().map(|r| r.1[0]).collect();
    let (slope, intercept) = linear_fit(&steps, &angles).ok()?;
    let resid: f64 = steps
        .iter()
        .zip(&angles)
        .map(|(s, a)| (a - intercept - slope * s).powi(2))
        .sum();
    Some(DriftFit {
        change: slope * (steps[steps.len() - 1] - steps[0]),
        scatter: (resid / (rows.len() as f64 - 2.0)).sqrt(),
    })
}
