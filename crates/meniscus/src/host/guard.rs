//! Resource guards: a request whose particles, type tables or image buffers would not fit
//! in memory is refused before anything is allocated, naming the count and the bytes.
//!
//! The figures per particle were measured (peak resident size of `run 2` at two sizes,
//! multiphase styles with h = 3 dx, the lecture's resolution): 2-D about 900 B at 36
//! neighbours, 3-D about 1900 B at 146 neighbours (the engine's per-particle arrays, their
//! growth slack, the ghosts and the neighbour rows). A type pair costs about 400 B per pair
//! style (`create_box 2000 ...` with one style: 1.6 GB).

use lmp_script::{Command, Result, ScriptError};

/// Bytes a run needs per particle in `dim` dimensions (measured, see the module notes).
pub fn bytes_per_particle(dim: usize) -> f64 {
    if dim == 2 {
        900.0
    } else {
        1900.0
    }
}

/// Bytes per pair of types (one pair style's table entry, measured).
pub const BYTES_PER_TYPE_PAIR: f64 = 400.0;

/// The neighbour lists index particles with 32-bit integers.
pub const MAX_PARTICLES: f64 = u32::MAX as f64;

/// Bytes this process may still allocate: the least of the machine's available memory,
/// the cgroup's remaining limit and the address-space limit left. `None` where none of
/// them can be read (no /proc): then only the engine's own limits are checked.
pub fn available_bytes() -> Option<f64> {
    if let Ok(v) = std::env::var("MENISCUS_MEM_AVAILABLE") {
        // lets the tests pin the figure the messages name
        if let Ok(b) = v.trim().parse::<f64>() {
            return Some(b);
        }
    }
    let read = |p: &str| std::fs::read_to_string(p).ok();
    let kb_field = |text: &str, key: &str| -> Option<f64> {
        let line = text.lines().find(|l| l.starts_with(key))?;
        let n: f64 = line[key.len()..].split_whitespace().next()?.parse().ok()?;
        Some(n * 1024.0)
    };
    let mut best: Option<f64> = None;
    let mut take = |b: f64| best = Some(best.map_or(b, |x: f64| x.min(b)));
    if let Some(b) = read("/proc/meminfo").and_then(|t| kb_field(&t, "MemAvailable:")) {
        take(b);
    }
    let num = |s: Option<String>| s.and_then(|t| t.trim().parse::<f64>().ok());
    if let (Some(max), Some(cur)) = (
        num(read("/sys/fs/cgroup/memory.max")),
        num(read("/sys/fs/cgroup/memory.current")),
    ) {
        take((max - cur).max(0.0));
    }
    if let Some(limits) = read("/proc/self/limits") {
        let soft = limits
            .lines()
            .find(|l| l.starts_with("Max address space"))
            .and_then(|l| l.split_whitespace().nth(3))
            .and_then(|w| w.parse::<f64>().ok());
        if let Some(lim) = soft {
            let used = read("/proc/self/status")
                .and_then(|t| kb_field(&t, "VmSize:"))
                .unwrap_or(0.0);
            take((lim - used).max(0.0));
        }
    }
    best
}

/// `bytes` in decimal units, two significant digits: "4.0 TB", "22 GB", "512 B".
pub fn human(bytes: f64) -> String {
    const UNITS: [&str; 6] = ["B", "kB", "MB", "GB", "TB", "PB"];
    let mut v = bytes.max(0.0);
    let mut u = 0;
    while v >= 1000.0 && u + 1 < UNITS.len() {
        v /= 1000.0;
        u += 1;
    }
    if u == 0 {
        format!("{v:.0} B")
    } else if v < 10.0 {
        format!("{v:.1} {}", UNITS[u])
    } else {
        format!("{v:.0} {}", UNITS[u])
    }
}

/// A count as an integer when it is one (up to 10^18), else in exponent form.
fn count(n: f64) -> String {
    if n.is_finite() && n < 1e18 {
        format!("{}", n.round() as u64)
    } else {
        format!("{n:e}")
    }
}

/// Refuses `bytes` for `what` (words such as "10000000000 particles") when they exceed the
/// memory available.
pub fn check_bytes(cmd: &Command, what: &str, bytes: f64) -> Result<()> {
    let Some(avail) = available_bytes() else {
        return Ok(());
    };
    if bytes.is_nan() || bytes > avail {
        return Err(ScriptError::at(
            cmd.loc(),
            format!(
                "{}: {what} need about {}, more than the {} available",
                cmd.name(),
                human(bytes),
                human(avail)
            ),
        ));
    }
    Ok(())
}

/// Refuses `new` more particles (beside `existing`) whose run would not fit in the memory
/// available or beyond the engine's index limit.
pub fn check_particles(cmd: &Command, new: f64, existing: usize, dim: usize) -> Result<()> {
    let total = new + existing as f64;
    let noun = |n: f64| if n == 1.0 { "particle" } else { "particles" };
    let what = if existing == 0 {
        format!("{} {}", count(new), noun(new))
    } else {
        format!(
            "{} more {} ({} in all)",
            count(new),
            noun(new),
            count(total)
        )
    };
    check_bytes(cmd, &what, total * bytes_per_particle(dim))?;
    if !(total <= MAX_PARTICLES) {
        return Err(ScriptError::at(
            cmd.loc(),
            format!(
                "{}: {what} are more than meniscus can index ({})",
                cmd.name(),
                count(MAX_PARTICLES)
            ),
        ));
    }
    Ok(())
}

/// Refuses `ntypes` atom types whose pair tables would not fit.
pub fn check_types(cmd: &Command, ntypes: f64) -> Result<()> {
    let pairs = (ntypes + 1.0) * (ntypes + 1.0);
    check_bytes(
        cmd,
        &format!("the pair tables of {} atom types", count(ntypes)),
        pairs * BYTES_PER_TYPE_PAIR,
    )
}

/// Bytes of a particle without its neighbour row, and of one neighbour entry (the two
/// measurements of the module notes solved for both).
const BYTES_BASE: f64 = 580.0;
const BYTES_PER_NEIGHBOUR: f64 = 9.0;

/// Refuses a run whose ghosts and neighbour rows would not fit: a list range (largest cutoff
/// plus skin) far beyond the particle spacing or the box makes every particle a neighbour
/// of every other and of many periodic images.
pub fn check_run(cmd: &Command, sim: &sph::Simulation, skin: Option<f64>) -> Result<()> {
    let rc = sim.forcefield.as_ref().map_or(0.0, |f| f.max_cutoff());
    let r = rc + skin.filter(|s| *s > 0.0).unwrap_or(0.1 * rc);
    let n = sim.particles.n_local() as f64;
    let d = &sim.domain;
    let len = d.length();
    let (mut vol, mut grown) = (1.0, 1.0);
    for a in 0..d.dim {
        vol *= len[a];
        grown *= if d.periodic(a) {
            len[a] + 2.0 * r
        } else {
            len[a]
        };
    }
    if !(n > 0.0 && vol > 0.0 && r.is_finite()) {
        return Ok(());
    }
    let density = n / vol;
    let ghosts = density * (grown - vol);
    let ball = if d.dim == 2 {
        std::f64::consts::PI * r * r
    } else {
        4.0 / 3.0 * std::f64::consts::PI * r * r * r
    };
    let neighbours = (density * ball).min(n + ghosts);
    let bytes = (n + ghosts) * BYTES_BASE + n * neighbours * BYTES_PER_NEIGHBOUR;
    check_bytes(
        cmd,
        &format!(
            "the neighbour lists (range {}, about {} ghosts and {} neighbours a particle)",
            lmp_script::g15(r),
            count(ghosts.round()),
            count(neighbours.round())
        ),
        bytes,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn human_units() {
        assert_eq!(human(4.0e12), "4.0 TB");
        assert_eq!(human(22.4e9), "22 GB");
        assert_eq!(human(512.0), "512 B");
        assert_eq!(human(1.0e18), "1000 PB");
    }

    #[test]
    fn counts() {
        assert_eq!(count(1e10), "10000000000");
        assert_eq!(count(1e30), "1e30");
    }
}
