//! A particle as a row of `f64`: what a ghost or a migrating particle carries.

use glam::DVec3;
use sph::particles::WallPoint;
use sph::{ParticleInit, Particles};

/// Numbers per row: x, v, ṽ, f, colour (3 each), ρ, dρ/dt, e, de/dt, cv, m, type, id, group
/// mask, images (3), wall normal (3), depth, curvature. Ids, types and masks are exact in
/// an f64 (below 2⁵³).
pub const ROW: usize = 32;

/// Appends particle `i` of `p` to `out`, displaced by `shift`.
pub fn pack(p: &Particles, i: usize, shift: DVec3, out: &mut Vec<f64>) {
    let x = p.x[i] + shift;
    let w = p.wall[i];
    let im = p.image[i];
    out.extend_from_slice(&[x.x, x.y, x.z]);
    for v in [p.v[i], p.vest[i], p.f[i], p.colour[i]] {
        out.extend_from_slice(&[v.x, v.y, v.z]);
    }
    out.extend_from_slice(&[p.rho[i], p.drho[i], p.e[i], p.de[i], p.cv[i], p.mass[i]]);
    out.extend_from_slice(&[p.kind[i] as f64, p.id[i] as f64, p.mask[i] as f64]);
    out.extend_from_slice(&[im[0] as f64, im[1] as f64, im[2] as f64]);
    out.extend_from_slice(&[w.normal.x, w.normal.y, w.normal.z, w.depth, w.curvature]);
}

fn v3(r: &[f64], k: usize) -> DVec3 {
    DVec3::new(r[k], r[k + 1], r[k + 2])
}

/// Appends a row as a ghost (after the owned particles and the earlier ghosts).
pub fn push_ghost(p: &mut Particles, r: &[f64]) {
    p.x.push(v3(r, 0));
    p.v.push(v3(r, 3));
    p.vest.push(v3(r, 6));
    p.f.push(v3(r, 9));
    p.colour.push(v3(r, 12));
    p.rho.push(r[15]);
    p.drho.push(r[16]);
    p.e.push(r[17]);
    p.de.push(r[18]);
    p.cv.push(r[19]);
    p.mass.push(r[20]);
    p.kind.push(r[21] as u32);
    p.id.push(r[22] as u64);
    p.mask.push(r[23] as u32);
    p.image.push([r[24] as i32, r[25] as i32, r[26] as i32]);
    p.wall.push(wall(r));
}

fn wall(r: &[f64]) -> WallPoint {
    WallPoint {
        normal: v3(r, 27),
        depth: r[30],
        curvature: r[31],
    }
}

/// Appends a row as an owned particle (ghosts must have been dropped).
pub fn push_owned(p: &mut Particles, r: &[f64]) {
    let mut q = ParticleInit::new(v3(r, 0), r[21] as u32, r[22] as u64);
    (q.v, q.rho, q.e, q.cv, q.mass) = (v3(r, 3), r[15], r[17], r[19], r[20]);
    p.push(q);
    let i = p.n_local() - 1;
    (p.vest[i], p.f[i], p.colour[i]) = (v3(r, 6), v3(r, 9), v3(r, 12));
    (p.drho[i], p.de[i], p.mask[i]) = (r[16], r[18], r[23] as u32);
    p.image[i] = [r[24] as i32, r[25] as i32, r[26] as i32];
    p.wall[i] = wall(r);
}
