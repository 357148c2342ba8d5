//! `lattice` and `create_atoms`.

use super::lattice_custom::{AnyLattice, CustomLattice};
use super::{g, say};
use crate::host::guard;
use crate::host::util::{type_range, Rng};
use crate::host::{engine_err, Meniscus, Units};
use lmp_script::{Command, Interpreter, Result, ScriptError};
use sph::lattice::{Lattice, LatticeStyle};
use sph::region::{Shape, ShapeKind};
use sph::{Boundary, DVec3, ParticleInit};
use std::sync::Arc;

pub(super) fn lattice(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    let name = cmd.words[1].text.as_str();
    let scale = cmd.f64_arg(1, "scale")?;
    if scale <= 0.0 {
        return Err(cmd.error_at(1, "lattice: scale must be positive"));
    }
    if name == "none" {
        m.st.lattice = None;
        m.st.lattice_none_scale = scale;
        return Ok(());
    }
    let custom = name == "custom";
    let style = if custom {
        None
    } else {
        Some(LatticeStyle::from_name(name).ok_or_else(|| {
            if matches!(name, "hcp" | "diamond" | "sc2") {
                cmd.error_at(
                    0,
                    format!(
                        "lattice style '{name}' is a valid LAMMPS style that meniscus does not support"
                    ),
                )
            } else {
                cmd.error_at(0, format!("unknown lattice style '{name}'"))
            }
        })?)
    };
    if let Some(style) = style {
        if style.is_2d() != (m.st.dim == 2) {
            return Err(cmd.error_at(
                0,
                format!("lattice style '{name}' does not fit dimension {}", m.st.dim),
            ));
        }
    }
    let mut origin = [0.0; 3];
    let mut edges = [DVec3::X, DVec3::Y, DVec3::Z];
    let mut basis: Vec<DVec3> = Vec::new();
    let mut k = 3;
    while k < cmd.words.len() {
        let key = cmd.words[k].text.as_str();
        match key {
            "origin" => {
                for (a, o) in origin.iter_mut().enumerate() {
                    let v = cmd.f64_arg(k + a, "origin")?;
                    if !(0.0..1.0).contains(&v) {
                        return Err(cmd.error_at(k + a, "lattice origin: must be in [0, 1)"));
                    }
                    *o = v;
                }
                k += 4;
            }
            "orient" => {
                let dim = cmd.arg(k, "orient axis")?.text.clone();
                let want: [i64; 3] = match dim.as_str() {
                    "x" => [1, 0, 0],
                    "y" => [0, 1, 0],
                    _ => [0, 0, 1],
                };
                for a in 0..3 {
                    if cmd.i64_arg(k + 1 + a, "orient")? != want[a] {
                        return Err(cmd.error_at(
                            k + 1 + a,
                            "lattice orient: only the default orientation is supported",
                        ));
                    }
                }
                k += 5;
            }
            "a1" | "a2" | "a3" | "basis" if !custom => {
                return Err(cmd.error_at(
                    k - 1,
                    format!("lattice: keyword '{key}' is only for lattice custom"),
                ))
            }
            "a1" | "a2" | "a3" => {
                let e = &mut edges[(key.as_bytes()[1] - b'1') as usize];
                for a in 0..3 {
                    e[a] = cmd.f64_arg(k + a, key)?;
                }
                k += 4;
            }
            "basis" => {
                let mut b = DVec3::ZERO;
                for a in 0..3 {
                    let v = cmd.f64_arg(k + a, "basis")?;
                    if !(0.0..1.0).contains(&v) {
                        return Err(cmd.error_at(k + a, "lattice basis: must be in [0, 1)"));
                    }
                    b[a] = v;
                }
                basis.push(b);
                k += 4;
            }
            "spacing" | "triclinic/general" => {
                return Err(cmd.error_at(k - 1, format!("lattice keyword '{key}' is not supported")))
            }
            o => return Err(cmd.error_at(k - 1, format!("lattice: unknown keyword '{o}'"))),
        }
    }
    let lj = m.st.units == Units::Lj;
    let l = match style {
        Some(style) => {
            let mut l = Lattice::new(style, scale, lj, m.st.dim);
            l.origin = origin;
            AnyLattice::Style(l)
        }
        None => {
            if basis.is_empty() {
                return Err(cmd.error_at(0, "lattice custom: no basis atoms (add basis x y z)"));
            }
            if m.st.dim == 2
                && (edges[0].z != 0.0
                    || edges[1].z != 0.0
                    || edges[2] != DVec3::Z
                    || origin[2] != 0.0
                    || basis.iter().any(|b| b.z != 0.0))
            {
                return Err(cmd.error_at(
                    0,
                    "lattice custom in 2-D: a1 and a2 in the xy plane, a3 = 0 0 1, basis and origin z = 0",
                ));
            }
            let vol = edges[0].dot(edges[1].cross(edges[2]));
            if !(vol > 0.0) {
                return Err(cmd.error_at(
                    0,
                    "lattice custom: a1, a2, a3 must be a right-handed set (a1·(a2×a3) > 0)",
                ));
            }
            let mut c = CustomLattice::new(scale, lj, m.st.dim, edges, basis);
            c.origin = origin;
            AnyLattice::Custom(c)
        }
    };
    let sp = l.spacing();
    say(
        interp,
        format!(
            "Lattice spacing in x,y,z = {} {} {}",
            g(sp.x),
            g(sp.y),
            g(sp.z)
        ),
    );
    m.st.lattice = Some(l);
    Ok(())
}

pub(super) fn create_atoms(
    m: &mut Meniscus,
    interp: &mut Interpreter,
    cmd: &Command,
) -> Result<()> {
    cmd.expect_args(2, usize::MAX)?;
    if m.sim.is_none() {
        return Err(ScriptError::at(
            cmd.loc(),
            "create_atoms command before the simulation box is defined (use create_box first)",
        ));
    }
    let ntypes = m.sim.as_ref().map_or(0, |s| s.ntypes);
    let (t, _) = type_range(cmd, 0, ntypes)?;
    let style = cmd.words[2].text.clone();
    let mut k;
    let mut region: Option<Arc<Shape>> = None;
    let mut points: Vec<DVec3> = Vec::new();
    let mut single: Option<[f64; 3]> = None;
    let mut random: Option<(u64, u64)> = None;
    match style.as_str() {
        "box" => k = 3,
        "region" => {
            let rid = cmd.arg(2, "region")?.text.clone();
            region = Some(m.st.region(cmd, 2, &rid)?);
            k = 4;
        }
        "single" => {
            single = Some([
                cmd.f64_arg(2, "x")?,
                cmd.f64_arg(3, "y")?,
                cmd.f64_arg(4, "z")?,
            ]);
            k = 6;
        }
        "random" => {
            let n = cmd.i64_arg(2, "number of atoms")?;
            let seed = cmd.i64_arg(3, "seed")?;
            if n < 0 || seed <= 0 {
                return Err(cmd.error_at(2, "create_atoms random: needs N ≥ 0 and a positive seed"));
            }
            let rid = cmd.arg(4, "region or NULL")?.text.clone();
            if rid != "NULL" {
                region = Some(m.st.region(cmd, 4, &rid)?);
            }
            random = Some((n as u64, seed as u64));
            k = 6;
        }
        o => {
            return Err(cmd.error_at(
                1,
                format!("create_atoms: expected box, region, single or random, found '{o}'"),
            ))
        }
    }
    let mut box_units = false;
    while k < cmd.words.len() {
        match cmd.words[k].text.as_str() {
            "units" => {
                box_units = crate::host::util::box_units(cmd, k)?;
                k += 2;
            }
            o => {
                return Err(cmd.error_at(
                    k - 1,
                    format!("create_atoms: keyword '{o}' is not supported"),
                ))
            }
        }
    }
    let sp = m.st.lattice_spacing();
    let sim = m.sim.as_mut().expect("checked");
    let dom = sim.domain.clone();
    if let Some((n, _)) = random {
        guard::check_particles(cmd, n as f64, sim.particles.n_local(), dom.dim)?;
    }
    if let Some(x) = single {
        let s = if box_units { [1.0; 3] } else { sp };
        let p = DVec3::new(x[0] * s[0], x[1] * s[1], x[2] * s[2]);
        points.push(p);
    } else if let Some((n, seed)) = random {
        let mut rng = Rng::new(seed);
        let len = dom.length();
        let mut made = 0;
        let mut tries = 0u64;
        while made < n {
            tries += 1;
            if tries > 1000 * (n + 10) {
                return Err(ScriptError::at(
                    cmd.loc(),
                    "create_atoms random: could not place the atoms inside the region",
                ));
            }
            let mut p = DVec3::ZERO;
            for a in 0..dom.dim {
                p[a] = dom.lo[a] + rng.uniform() * len[a];
            }
            if dom.dim == 2 {
                p.z = 0.0;
            }
            if region.as_ref().is_none_or(|r| r.contains(p)) {
                points.push(p);
                made += 1;
            }
        }
    } else {
        let lat = m.st.lattice.as_ref().ok_or_else(|| {
            ScriptError::at(
                cmd.loc(),
                "create_atoms: no lattice is defined (use the lattice command first)",
            )
        })?;
        // LAMMPS's bounds, lo ≤ x < hi per axis: a periodic axis shaves 2·10⁻⁶ of its
        // length off the upper face (and adds 10⁻⁶ below), so a point on the upper face
        // is its lower image's; a fixed axis is the box; a shrink-wrapped one reaches
        // 10⁻⁴ of its length beyond both faces (the margin of the faces at create_box), so
        // that points on its faces are created: the reference's heatconduction box 0..1
        // with spacing 0.01 (fixed) holds 100 columns, its shock tube -100..150 with
        // spacing 1 (shrink-wrapped) 251.
        let (mut lo, mut hi) = (dom.lo, dom.hi);
        for a in 0..dom.dim {
            let len = dom.hi[a] - dom.lo[a];
            match dom.boundary[a] {
                Boundary::Periodic => {
                    lo[a] -= 1e-6 * len;
                    hi[a] -= 2e-6 * len;
                }
                Boundary::Shrink => {
                    lo[a] -= dom.shrink_margin[a];
                    hi[a] += dom.shrink_margin[a];
                }
                Boundary::Fixed => {}
            }
        }
        // only the lattice points near the region are made: its bounding box grown by a
        // spacing (so points on its faces stay inside the half-open bounds), within the box;
        // the points and their order are those of the whole box that the region keeps
        if let Some((rl, rh)) = region.as_deref().and_then(bounds) {
            let pad = DVec3::from(sp);
            lo = lo.max(rl - pad);
            hi = hi.min(rh + pad);
        }
        let n_now = sim.particles.n_local();
        guard::check_particles(cmd, lattice_count(lat, lo, hi, dom.dim), n_now, dom.dim)?;
        points = lat.points(lo, hi, dom.dim, [false; 3]);
        if let Some(r) = &region {
            points.retain(|p| r.contains(*p));
        }
    }
    let n = points.len();
    for p in points {
        sim.add_particle(ParticleInit::new(p, t, 0))
            .map_err(|e| engine_err(cmd, e))?;
    }
    say(interp, format!("Created {n} atoms"));
    Ok(())
}

/// An upper bound of the number of points of `lat` in `lo..hi` (what
/// [`Lattice::points`] visits), as a float so that no request overflows it.
fn lattice_count(lat: &AnyLattice, lo: DVec3, hi: DVec3, dim: usize) -> f64 {
    let sp = lat.spacing();
    let mut n = lat.points_per_cell(dim) as f64;
    for a in 0..dim {
        let cells = ((hi[a] - lo[a]) / sp[a]).max(0.0);
        n *= cells.floor() + 1.0;
    }
    if n.is_nan() {
        f64::INFINITY
    } else {
        n
    }
}

/// A box holding every point of region `r`, when it has one (`side out` and unbounded
/// shapes have none).
fn bounds(r: &Shape) -> Option<(DVec3, DVec3)> {
    if r.outside {
        return None;
    }
    match &r.kind {
        ShapeKind::Block { lo, hi } => Some((*lo, *hi)),
        ShapeKind::Sphere { c, r } => Some((*c - DVec3::splat(*r), *c + DVec3::splat(*r))),
        ShapeKind::Cylinder {
            axis,
            c1,
            c2,
            r,
            lo,
            hi,
        } => {
            let (mut l, mut h) = (DVec3::splat(0.0), DVec3::splat(0.0));
            let others: Vec<usize> = (0..3).filter(|a| a != axis).collect();
            for (a, c) in others.iter().zip([*c1, *c2]) {
                l[*a] = c - r;
                h[*a] = c + r;
            }
            l[*axis] = *lo;
            h[*axis] = *hi;
            Some((l, h))
        }
        ShapeKind::Intersect(parts) => parts
            .iter()
            .filter_map(|p| bounds(p))
            .reduce(|a, b| (a.0.max(b.0), a.1.min(b.1))),
        ShapeKind::Union(parts) => parts
            .iter()
            .map(|p| bounds(p))
            .collect::<Option<Vec<_>>>()?
            .into_iter()
            .reduce(|a, b| (a.0.min(b.0), a.1.max(b.1))),
    }
}
