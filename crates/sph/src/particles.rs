//! The particle store: one array per field (structure of arrays).
//!
//! Owned particles occupy indices `0..n_local()`; ghost copies (periodic images now, halo
//! particles of other ranks later) follow them. Passes read owned and ghost values alike and
//! write only owned ones; the halo fills ghosts.

use glam::DVec3;
use rayon::prelude::*;

/// Initial state of one particle, as `create_atoms` or `read_data` gives it.
#[derive(Clone, Debug)]
pub struct ParticleInit {
    /// Position.
    pub x: DVec3,
    /// Type, 1-based as in LAMMPS.
    pub kind: u32,
    /// Unique id (LAMMPS "tag"), ≥ 1.
    pub id: u64,
    /// Mass (per atom; for `atom_style meso` it is taken from the type at setup).
    pub mass: f64,
    /// Density (default 0, as in the reference).
    pub rho: f64,
    /// Internal energy (default 0).
    pub e: f64,
    /// Heat capacity (default 1).
    pub cv: f64,
    /// Velocity.
    pub v: DVec3,
}

impl ParticleInit {
    /// A particle at `x` of type `kind` with the reference's defaults (ρ = 0, e = 0, cv = 1, v = 0).
    pub fn new(x: DVec3, kind: u32, id: u64) -> Self {
        Self {
            x,
            kind,
            id,
            mass: 0.0,
            rho: 0.0,
            e: 0.0,
            cv: 1.0,
            v: DVec3::ZERO,
        }
    }
}

/// Per-particle state of `atom_style meso` and `meso/multiphase`.
#[derive(Clone, Debug, Default)]
pub struct Particles {
    /// Position.
    pub x: Vec<DVec3>,
    /// Velocity.
    pub v: Vec<DVec3>,
    /// Extrapolated velocity ṽ = v(t) + dt·f(t)/m used by every velocity-dependent pair term.
    pub vest: Vec<DVec3>,
    /// Force.
    pub f: Vec<DVec3>,
    /// Colour gradient (`sph/colorgradient`).
    pub colour: Vec<DVec3>,
    /// Density.
    pub rho: Vec<f64>,
    /// dρ/dt.
    pub drho: Vec<f64>,
    /// Internal energy (per particle for `meso`, per unit mass for multiphase styles).
    pub e: Vec<f64>,
    /// de/dt.
    pub de: Vec<f64>,
    /// Heat capacity.
    pub cv: Vec<f64>,
    /// Mass.
    pub mass: Vec<f64>,
    /// Type, 1-based.
    pub kind: Vec<u32>,
    /// Unique id.
    pub id: Vec<u64>,
    /// Group membership bits; bit 0 is group `all`.
    pub mask: Vec<u32>,
    /// Periodic image counts (how many box lengths a particle was wrapped by).
    pub image: Vec<[i32; 3]>,
    /// Wall surface seen from a rigid-wall particle (normal, depth), set at each run's
    /// set-up ([`crate::wall_geometry`]); [`WallPoint::NONE`] for every other particle.
    pub wall: Vec<WallPoint>,
    n_local: usize,
}

/// Which per-particle fields a halo update carries to ghosts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    /// Position (ghost = owner + shift).
    Position,
    /// ρ.
    Density,
    /// Colour gradient.
    Colour,
    /// Energy e.
    Energy,
    /// ṽ.
    Vest,
    /// v.
    Velocity,
    /// mass and cv (change only through phase change or `set`).
    MassCv,
    /// The wall geometry (set once per run).
    Wall,
}

impl Particles {
    /// An empty store.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of owned particles.
    #[inline]
    pub fn n_local(&self) -> usize {
        self.n_local
    }

    /// Number of owned plus ghost particles.
    #[inline]
    pub fn n_total(&self) -> usize {
        self.x.len()
    }

    /// Number of ghosts.
    #[inline]
    pub fn n_ghost(&self) -> usize {
        self.x.len() - self.n_local
    }

    /// Appends an owned particle (ghosts must have been dropped first).
    pub fn push(&mut self, p: ParticleInit) {
        assert_eq!(self.n_ghost(), 0, "push with ghosts present");
        self.x.push(p.x);
        self.v.push(p.v);
        self.vest.push(DVec3::ZERO);
        self.f.push(DVec3::ZERO);
        self.colour.push(DVec3::ZERO);
        self.rho.push(p.rho);
        self.drho.push(0.0);
        self.e.push(p.e);
        self.de.push(0.0);
        self.cv.push(p.cv);
        self.mass.push(p.mass);
        self.kind.push(p.kind);
        self.id.push(p.id);
        self.mask.push(1);
        self.image.push([0; 3]);
        self.wall.push(WallPoint::NONE);
        self.n_local += 1;
    }

    /// Drops every ghost.
    pub fn clear_ghosts(&mut self) {
        let n = self.n_local;
        self.x.truncate(n);
        self.v.truncate(n);
        self.vest.truncate(n);
        self.f.truncate(n);
        self.colour.truncate(n);
        self.rho.truncate(n);
        self.drho.truncate(n);
        self.e.truncate(n);
        self.de.truncate(n);
        self.cv.truncate(n);
        self.mass.truncate(n);
        self.kind.truncate(n);
        self.id.truncate(n);
        self.mask.truncate(n);
        self.image.truncate(n);
        self.wall.truncate(n);
    }

    /// Appends a ghost copy of particle `src`, displaced by `shift`.
    pub fn push_ghost(&mut self, src: usize, shift: DVec3) {
        self.x.push(self.x[src] + shift);
        self.v.push(self.v[src]);
        self.vest.push(self.vest[src]);
        self.f.push(DVec3::ZERO);
        self.colour.push(self.colour[src]);
        self.rho.push(self.rho[src]);
        self.drho.push(0.0);
        self.e.push(self.e[src]);
        self.de.push(0.0);
        self.cv.push(self.cv[src]);
        self.mass.push(self.mass[src]);
        self.kind.push(self.kind[src]);
        self.id.push(self.id[src]);
        self.mask.push(self.mask[src]);
        self.image.push(self.image[src]);
        self.wall.push(self.wall[src]);
    }

    /// Reorders the owned particles: new index `k` holds old index `perm[k]`, with room for
    /// `room` ghosts after them in every array (so that the halo's next ghosts do not copy
    /// each array into a larger one). Ghosts must have been dropped.
    pub fn permute(&mut self, perm: &[usize], room: usize) {
        assert_eq!(self.n_ghost(), 0);
        assert_eq!(perm.len(), self.n_local);
        // one field at a time (one extra copy held at once), each gathered in parallel
        fn apply<T: Copy + Send + Sync>(v: &mut Vec<T>, perm: &[usize], room: usize) {
            let mut out = Vec::with_capacity(perm.len() + room);
            out.par_extend(perm.par_iter().map(|&k| v[k]));
            *v = out;
        }
        apply(&mut self.x, perm, room);
        apply(&mut self.v, perm, room);
        apply(&mut self.vest, perm, room);
        apply(&mut self.f, perm, room);
        apply(&mut self.colour, perm, room);
        apply(&mut self.rho, perm, room);
        apply(&mut self.drho, perm, room);
        apply(&mut self.e, perm, room);
        apply(&mut self.de, perm, room);
        apply(&mut self.cv, perm, room);
        apply(&mut self.mass, perm, room);
        apply(&mut self.kind, perm, room);
        apply(&mut self.id, perm, room);
        apply(&mut self.mask, perm, room);
        apply(&mut self.image, perm, room);
        apply(&mut self.wall, perm, room);
    }

    /// Removes the owned particles for which `remove(i)` is true (ghosts must have been dropped).
    pub fn retain(&mut self, mut keep: impl FnMut(usize) -> bool) {
        assert_eq!(self.n_ghost(), 0);
        let perm: Vec<usize> = (0..self.n_local).filter(|&i| keep(i)).collect();
        let n = perm.len();
        // permute onto a prefix, then truncate
        fn apply<T: Copy>(v: &mut Vec<T>, perm: &[usize]) {
            let out: Vec<T> = perm.iter().map(|&k| v[k]).collect();
            *v = out;
        }
        apply(&mut self.x, &perm);
        apply(&mut self.v, &perm);
        apply(&mut self.vest, &perm);
        apply(&mut self.f, &perm);
        apply(&mut self.colour, &perm);
        apply(&mut self.rho, &perm);
        apply(&mut self.drho, &perm);
        apply(&mut self.e, &perm);
        apply(&mut self.de, &perm);
        apply(&mut self.cv, &perm);
        apply(&mut self.mass, &perm);
        apply(&mut self.kind, &perm);
        apply(&mut self.id, &perm);
        apply(&mut self.mask, &perm);
        apply(&mut self.image, &perm);
        apply(&mut self.wall, &perm);
        self.n_local = n;
    }

    /// Copies `field` from each ghost's source particle (`src[k]` for ghost `n_local + k`).
    pub fn copy_to_ghosts(&mut self, field: Field, src: &[u32], shift: &[DVec3]) {
        let n = self.n_local;
        debug_assert_eq!(src.len(), self.n_ghost());
        match field {
            Field::Position => {
                for (k, (&s, &d)) in src.iter().zip(shift).enumerate() {
                    self.x[n + k] = self.x[s as usize] + d;
                }
            }
            Field::Density => copy(&mut self.rho, n, src),
            Field::Energy => copy(&mut self.e, n, src),
            Field::Colour => copy(&mut self.colour, n, src),
            Field::Vest => copy(&mut self.vest, n, src),
            Field::Velocity => copy(&mut self.v, n, src),
            Field::MassCv => {
                copy(&mut self.mass, n, src);
                copy(&mut self.cv, n, src);
            }
            Field::Wall => copy(&mut self.wall, n, src),
        }
    }

    /// A copy of the owned particles only (no ghosts).
    pub fn clone_owned(&self) -> Particles {
        let mut p = Particles::default();
        self.copy_owned_into(&mut p);
        p
    }

    /// Copies the owned particles into `dst`, reusing its storage (no ghosts).
    pub fn copy_owned_into(&self, dst: &mut Particles) {
        self.copy_state_into(dst);
        let n = self.n_local;
        put(&mut dst.vest, &self.vest[..n]);
        put(&mut dst.f, &self.f[..n]);
        put(&mut dst.colour, &self.colour[..n]);
        put(&mut dst.drho, &self.drho[..n]);
        put(&mut dst.de, &self.de[..n]);
        put(&mut dst.wall, &self.wall[..n]);
    }

    /// Copies the state of the owned particles into `dst`, reusing its storage: what a data
    /// file holds (x, v, ρ, e, cv, mass, type, id, groups, images). The fields the next force
    /// evaluation recomputes (ṽ, f, colour, dρ/dt, de/dt) are left empty, which saves 88 of
    /// the 196 bytes per particle of a full copy.
    pub fn copy_state_into(&self, dst: &mut Particles) {
        let n = self.n_local;
        put(&mut dst.x, &self.x[..n]);
        put(&mut dst.v, &self.v[..n]);
        put(&mut dst.rho, &self.rho[..n]);
        put(&mut dst.e, &self.e[..n]);
        put(&mut dst.cv, &self.cv[..n]);
        put(&mut dst.mass, &self.mass[..n]);
        put(&mut dst.kind, &self.kind[..n]);
        put(&mut dst.id, &self.id[..n]);
        put(&mut dst.mask, &self.mask[..n]);
        put(&mut dst.image, &self.image[..n]);
        for derived in [&mut dst.vest, &mut dst.f, &mut dst.colour] {
            derived.clear();
            derived.shrink_to_fit();
        }
        for derived in [&mut dst.drho, &mut dst.de] {
            derived.clear();
            derived.shrink_to_fit();
        }
        dst.wall.clear();
        dst.wall.shrink_to_fit();
        dst.n_local = n;
    }

    /// Index of the owned particle with id `id` (linear search; for set-up and tests).
    pub fn index_of_id(&self, id: u64) -> Option<usize> {
        self.id[..self.n_local].iter().position(|&t| t == id)
    }
}

/// Replaces the contents of `d` by `s`, keeping `d`'s storage.
fn put<T: Copy>(d: &mut Vec<T>, s: &[T]) {
    d.clear();
    d.extend_from_slice(s);
}

fn copy<T: Copy>(v: &mut [T], n: usize, src: &[u32]) {
    for (k, &s) in src.iter().enumerate() {
        v[n + k] = v[s as usize];
    }
}

/// The wall surface seen from one wall particle (computed by [`crate::wall_geometry`]; the
/// particles carry it, sorted and copied to ghosts with them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallPoint {
    /// Unit outward normal of the surface near the particle (zero when there is none).
    pub normal: DVec3,
    /// Distance from the particle to the surface along `normal` (the surface point is
    /// `x + depth · normal`); NaN for a particle that is not a surface particle, or not a wall.
    pub depth: f64,
    /// Mean curvature `κ = tr C/(d − 1)` of the surface there, written as the height
    /// `z = ½ κ |t|²` above its tangent plane at a lateral offset t (negative for a convex
    /// wall, such as a cylinder seen from outside: −1/R_c).
    pub curvature: f64,
}

impl WallPoint {
    /// No geometry: not a wall, or not in the wall's outermost layer.
    pub const NONE: WallPoint = WallPoint {
        normal: DVec3::ZERO,
        depth: f64::NAN,
        curvature: 0.0,
    };

    /// Whether the particle is a surface particle with a normal and a depth.
    #[inline]
    pub fn is_surface(&self) -> bool {
        !self.depth.is_nan()
    }
}

impl Default for WallPoint {
    fn default() -> Self {
        Self::NONE
    }
}
