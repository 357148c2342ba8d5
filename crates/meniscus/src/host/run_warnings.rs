//! The warnings a run prints at its set-up and end when its physics is out of the range
//! weakly compressible SPH handles: an interface under net tension, a phase compressed by
//! more than a few per cent.

use lmp_script::Interpreter;
use sph::Simulation;

/// Surface stress over background pressure above which the run warns: the interface layer
/// is then under net tension. The lecture's case has 0.64 at nx = 121 (fine) and 1.28 at
/// nx = 241 with the same c = 10 (its interface particles clump; docs/wetting.md §5).
const TENSION_WARNING: f64 = 1.0;

/// The stress-to-background ratio of the lecture's working case (nx = 121, c = 10), which the
/// suggested sound speed restores.
const TENSION_TARGET: f64 = 0.64;

/// A warning at the set-up of a run for each fluid type whose interface particles carry a
/// surface stress larger than the type's background pressure (sph::compression).
pub(super) fn tension_warnings(sim: &Simulation, interp: &mut Interpreter) {
    for t in sph::compression::interface_tension(sim) {
        if t.ratio() > TENSION_WARNING {
            interp.output().message(&format!(
                "WARNING: the surface stress on interface particles of type {} (|c| up to {}) \
                 exceeds its background pressure {} ({:.2} times): the interface layer is \
                 under net tension and its particles will clump (tensile instability). The \
                 stress grows as 1/dx; c0 = {:.3} instead of {} keeps it at the ratio of the \
                 lecture's nx = 121 case ({TENSION_TARGET})",
                t.kind,
                meniscus_io::fmt_g(t.stress),
                meniscus_io::fmt_g(t.background),
                t.ratio(),
                t.sound_speed_for(TENSION_TARGET),
                meniscus_io::fmt_g(t.c0),
            ));
        }
    }
}

/// Mean density deviation of a fluid above which the run warns. Weakly compressible SPH
/// assumes about 1 %. With the lecture's c = 10 the case-2 droplet (60°) sits at 3.1–3.5 % and
/// no warning is printed; the case-1 droplet (120°) at 6.1–6.6 % still lands within 0.4° of
/// Young at nx = 121, but the 135°–160° droplets at about 7 % miss by 2–10° (docs/wetting.md
/// §5.1), so the warning starts below that.
const COMPRESSION_WARNING: f64 = 0.05;

/// A warning for each fluid type whose mean density is more than 5 % off its ρ₀, with the
/// sound speed that would bring it to 1 % (Morris, Fox & Zhu 1997: δ ∝ 1/c²).
pub(super) fn compression_warnings(sim: &Simulation, interp: &mut Interpreter) {
    for c in sph::compression::phase_compression(sim) {
        if c.mean.abs() > COMPRESSION_WARNING {
            interp.output().message(&format!(
                "WARNING: type {} is on average {:.1} % {} than its rho0 = {} (largest \
                 deviation {:.1} %): weakly compressible SPH assumes about 1 %, and at this \
                 level shapes and contact angles can be biased by degrees; its sound speed c0 = {} \
                 is too low for the pressures of this flow, c0 = {:.3} would give 1 % \
                 (Morris, Fox & Zhu 1997)",
                c.kind,
                100.0 * c.mean.abs(),
                if c.mean > 0.0 { "denser" } else { "lighter" },
                meniscus_io::fmt_g(c.rho0),
                100.0 * c.max_abs,
                meniscus_io::fmt_g(c.c0),
                c.sound_speed_for(0.01),
            ));
        }
    }
}
