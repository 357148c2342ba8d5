//! Ghosts and migration over a brick grid of processes.
//!
//! Ghosts are made axis by axis (LAMMPS's staged exchange): along a decomposed axis each
//! process sends the particles within the ghost range of its lower face to the neighbour
//! below and those near its upper face to the one above (with a box length added or taken
//! off across a periodic boundary), choosing among its owned particles and the ghosts of the
//! earlier axes, so that edges and corners come along with two or three hops. An axis with
//! one process along it gets periodic images in the process, in the order and with the
//! arithmetic of [`sph::halo::PeriodicHalo`], so that one process gives that halo's bits.
//! The pair passes evaluate a pair with a ghost from the owned side only, so nothing
//! travels back.

use crate::decomp::Grid;
use crate::exchange::Exchange;
use crate::row::{self, ROW};
use glam::DVec3;
use sph::comm::Comm;
use sph::halo::Halo;
use sph::particles::Field;
use sph::{Domain, Particles, Result, SphError};
use std::sync::atomic::{AtomicU64, Ordering};

/// One stage of the ghost exchange, replayed by every forward.
#[derive(Clone, Debug)]
enum Swap {
    /// Ghosts `start..start + count` are images in this process (of `root` with `cum`).
    Local { start: usize, count: usize },
    /// Ghosts `start..start + count` came from `from`; `send` went to `to`, shifted.
    Remote {
        to: Option<usize>,
        from: Option<usize>,
        send: Vec<u32>,
        shift: DVec3,
        start: usize,
        count: usize,
    },
}

/// Bytes and messages this process sent, since its creation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Traffic {
    /// Ghost rows at rebuilds and field refreshes between them.
    pub halo_bytes: u64,
    /// Messages of the halo.
    pub halo_messages: u64,
    /// Particles that left for another process.
    pub migrated: u64,
}

/// A halo over a brick grid of processes, on the transport `E`.
pub struct BrickHalo<E: Exchange> {
    ex: E,
    /// The `processors` request (0 = `*`).
    request: [usize; 3],
    /// The axes whose cuts `balance shift` places by particle count (at the first
    /// migration, which sees every particle).
    balance: [bool; 3],
    grid: Option<Grid>,
    /// Every process still holds every particle (the script built them all): the first
    /// migration keeps the owned ones, sending nothing.
    replicated: bool,
    swaps: Vec<Swap>,
    /// Per ghost: the particle its values are copied from (itself for a received ghost)
    /// and the shift from it.
    root: Vec<u32>,
    cum: Vec<DVec3>,
    bytes: AtomicU64,
    messages: AtomicU64,
    migrated: u64,
}

impl<E: Exchange + 'static> BrickHalo<E> {
    /// A halo on `ex` whose processes all hold the same particles now; `request` is the
    /// `processors` command (0 = `*`).
    pub fn new(ex: E, request: [usize; 3]) -> Self {
        Self {
            ex,
            request,
            balance: [false; 3],
            grid: None,
            replicated: true,
            swaps: Vec::new(),
            root: Vec::new(),
            cum: Vec::new(),
            bytes: AtomicU64::new(0),
            messages: AtomicU64::new(0),
            migrated: 0,
        }
    }

    /// With the cuts along `axes` placed so that each slice holds as many particles
    /// (`balance shift`), instead of equal slices.
    pub fn balanced(mut self, axes: [bool; 3]) -> Self {
        self.balance = axes;
        self
    }

    /// The transport.
    pub fn exchange(&self) -> &E {
        &self.ex
    }

    /// The grid, once the first rebuild chose it.
    pub fn grid(&self) -> Option<&Grid> {
        self.grid.as_ref()
    }

    /// What this process sent so far.
    pub fn traffic(&self) -> Traffic {
        Traffic {
            halo_bytes: self.bytes.load(Ordering::Relaxed),
            halo_messages: self.messages.load(Ordering::Relaxed),
            migrated: self.migrated,
        }
    }

    fn grid_for(&mut self, domain: &Domain, p: &Particles) -> Result<Grid> {
        if let Some(g) = &self.grid {
            return Ok(g.clone());
        }
        let mut g = Grid::choose(self.ex.size(), domain.dim, domain.length(), self.request)
            .map_err(SphError::Decomposition)?;
        // every process holds every particle still, so all place the same cuts
        g.balance(domain, &p.x[..p.n_local()], self.balance);
        self.grid = Some(g.clone());
        Ok(g)
    }

    fn send(&self, to: Option<usize>, data: &[f64], from: Option<usize>) -> Vec<f64> {
        if to.is_some() {
            self.bytes
                .fetch_add(8 * data.len() as u64, Ordering::Relaxed);
            self.messages.fetch_add(1, Ordering::Relaxed);
        }
        self.ex.shift(to, data, from)
    }

    /// Periodic images along `a` in this process, as [`sph::halo::PeriodicHalo`] makes them.
    fn local_images(&mut self, domain: &Domain, p: &mut Particles, a: usize, range: f64) {
        let (lo, hi, l) = (domain.lo[a], domain.hi[a], domain.length()[a]);
        let n = p.n_local();
        let n_before = p.n_total();
        let start = self.root.len();
        for i in 0..n_before {
            let xi = p.x[i][a];
            if !(xi + l < hi + range || xi - l >= lo - range) {
                continue;
            }
            let (root, base) = if i < n {
                (i as u32, DVec3::ZERO)
            } else {
                (self.root[i - n], self.cum[i - n])
            };
            for sign in [1.0, -1.0] {
                let mut k = 1.0;
                while (sign > 0.0 && xi + k * l < hi + range)
                    || (sign < 0.0 && xi - k * l >= lo - range)
                {
                    let mut s = DVec3::ZERO;
                    s[a] = sign * k * l;
                    p.push_ghost(i, s);
                    self.root.push(root);
                    self.cum.push(base + s);
                    k += 1.0;
                }
            }
        }
        let count = self.root.len() - start;
        self.swaps.push(Swap::Local { start, count });
    }

    /// The two exchanges along a decomposed axis `a`.
    fn remote_images(
        &mut self,
        domain: &Domain,
        p: &mut Particles,
        grid: &Grid,
        a: usize,
        range: f64,
    ) -> Result<()> {
        let g = grid.n[a];
        let l = domain.length()[a];
        let w = grid.thinnest(domain, a);
        if w < range {
            return Err(SphError::Decomposition(format!(
                "{g} processes along {} make sub-domains {w:.6e} wide, thinner than the ghost \
                 range {range:.6e} (cut-off + skin); use fewer along that axis (processors)",
                ["x", "y", "z"][a],
            )));
        }
        let me = grid.coords(self.ex.rank());
        let c = me[a];
        let periodic = domain.periodic(a);
        let at = |k: usize| {
            let mut q = me;
            q[a] = k;
            grid.rank(q)
        };
        let below = if c > 0 {
            Some((at(c - 1), 0.0))
        } else if periodic {
            Some((at(g - 1), l))
        } else {
            None
        };
        let above = if c + 1 < g {
            Some((at(c + 1), 0.0))
        } else if periodic {
            Some((at(0), -l))
        } else {
            None
        };
        let (lo_c, hi_c) = grid.faces(domain, a, c);
        let n = p.n_local();
        let nb = p.n_total();
        for down in [true, false] {
            let (to, from) = if down { (below, above) } else { (above, below) };
            let mut shift = DVec3::ZERO;
            let mut send = Vec::new();
            if let Some((_, s)) = to {
                shift[a] = s;
                send = (0..nb as u32)
                    .filter(|&i| {
                        let x = p.x[i as usize][a];
                        if down {
                            x < lo_c + range
                        } else {
                            x >= hi_c - range
                        }
                    })
                    .collect();
            }
            let mut buf = Vec::with_capacity(send.len() * ROW);
            for &i in &send {
                row::pack(p, i as usize, shift, &mut buf);
            }
            let got = self.send(to.map(|t| t.0), &buf, from.map(|f| f.0));
            let start = self.root.len();
            for r in got.chunks_exact(ROW) {
                self.root.push((n + self.root.len()) as u32);
                self.cum.push(DVec3::ZERO);
                row::push_ghost(p, r);
            }
            let count = self.root.len() - start;
            self.swaps.push(Swap::Remote {
                to: to.map(|t| t.0),
                from: from.map(|f| f.0),
                send,
                shift,
                start,
                count,
            });
        }
        Ok(())
    }

    /// Replays the exchanges: `get(i, out)` appends particle i's values (`width` of them),
    /// `put(ghost, values)` stores a ghost's, `local(ghost, root, cum)` copies an image's.
    fn replay(
        &self,
        width: usize,
        get: &dyn Fn(usize, DVec3, &mut Vec<f64>),
        put: &mut dyn FnMut(usize, &[f64]),
        local: &mut dyn FnMut(usize, usize, DVec3),
    ) {
        for s in &self.swaps {
            match s {
                Swap::Local { start, count } => {
                    for k in *start..start + count {
                        local(k, self.root[k] as usize, self.cum[k]);
                    }
                }
                Swap::Remote {
                    to,
                    from,
                    send,
                    shift,
                    start,
                    count,
                } => {
                    let mut buf = Vec::with_capacity(send.len() * width);
                    for &i in send {
                        get(i as usize, *shift, &mut buf);
                    }
                    let got = self.send(*to, &buf, *from);
                    debug_assert_eq!(got.len(), count * width);
                    for (k, v) in got.chunks_exact(width).enumerate().take(*count) {
                        put(start + k, v);
                    }
                }
            }
        }
    }
}

/// The values a forward of `field` carries per particle.
fn width(field: Field) -> usize {
    match field {
        Field::Density | Field::Energy => 1,
        Field::MassCv => 2,
        Field::Wall => 5,
        Field::Position | Field::Colour | Field::Vest | Field::Velocity => 3,
    }
}

fn get(p: &Particles, field: Field, i: usize, shift: DVec3, out: &mut Vec<f64>) {
    let v3 = |v: DVec3, out: &mut Vec<f64>| out.extend_from_slice(&[v.x, v.y, v.z]);
    match field {
        Field::Position => v3(p.x[i] + shift, out),
        Field::Density => out.push(p.rho[i]),
        Field::Energy => out.push(p.e[i]),
        Field::Colour => v3(p.colour[i], out),
        Field::Vest => v3(p.vest[i], out),
        Field::Velocity => v3(p.v[i], out),
        Field::MassCv => out.extend_from_slice(&[p.mass[i], p.cv[i]]),
        Field::Wall => {
            let w = p.wall[i];
            out.extend_from_slice(&[w.normal.x, w.normal.y, w.normal.z, w.depth, w.curvature]);
        }
    }
}

fn put(p: &mut Particles, field: Field, j: usize, r: &[f64]) {
    let v3 = |r: &[f64]| DVec3::new(r[0], r[1], r[2]);
    match field {
        Field::Position => p.x[j] = v3(r),
        Field::Density => p.rho[j] = r[0],
        Field::Energy => p.e[j] = r[0],
        Field::Colour => p.colour[j] = v3(r),
        Field::Vest => p.vest[j] = v3(r),
        Field::Velocity => p.v[j] = v3(r),
        Field::MassCv => (p.mass[j], p.cv[j]) = (r[0], r[1]),
        Field::Wall => {
            p.wall[j].normal = v3(r);
            (p.wall[j].depth, p.wall[j].curvature) = (r[3], r[4]);
        }
    }
}

fn copy(p: &mut Particles, field: Field, j: usize, i: usize, cum: DVec3) {
    match field {
        Field::Position => p.x[j] = p.x[i] + cum,
        Field::Density => p.rho[j] = p.rho[i],
        Field::Energy => p.e[j] = p.e[i],
        Field::Colour => p.colour[j] = p.colour[i],
        Field::Vest => p.vest[j] = p.vest[i],
        Field::Velocity => p.v[j] = p.v[i],
        Field::MassCv => (p.mass[j], p.cv[j]) = (p.mass[i], p.cv[i]),
        Field::Wall => p.wall[j] = p.wall[i],
    }
}

impl<E: Exchange + 'static> Halo for BrickHalo<E> {
    fn rebuild(&mut self, domain: &Domain, p: &mut Particles, range: f64) -> Result<()> {
        p.clear_ghosts();
        self.swaps.clear();
        self.root.clear();
        self.cum.clear();
        let grid = self.grid_for(domain, p)?;
        for a in 0..domain.dim {
            if grid.n[a] > 1 {
                self.remote_images(domain, p, &grid, a, range)?;
            } else if domain.periodic(a) {
                self.local_images(domain, p, a, range);
            }
        }
        Ok(())
    }

    fn forward(&self, p: &mut Particles, field: Field) {
        let n = p.n_local();
        // the packing reads the particles while the unpacking writes them: through a cell
        let cell = std::cell::RefCell::new(p);
        self.replay(
            width(field),
            &|i, s, out| get(&cell.borrow(), field, i, s, out),
            &mut |k, r| put(&mut cell.borrow_mut(), field, n + k, r),
            &mut |k, i, c| copy(&mut cell.borrow_mut(), field, n + k, i, c),
        );
    }

    fn forward_values(&self, n_local: usize, width: usize, values: &mut [f64]) {
        let cell = std::cell::RefCell::new(values);
        self.replay(
            width,
            &|i, _, out| out.extend_from_slice(&cell.borrow()[i * width..(i + 1) * width]),
            &mut |k, r| {
                let g = (n_local + k) * width;
                cell.borrow_mut()[g..g + width].copy_from_slice(r)
            },
            &mut |k, i, _| {
                let g = (n_local + k) * width;
                cell.borrow_mut().copy_within(i * width..(i + 1) * width, g)
            },
        );
    }

    fn traffic(&self) -> (u64, u64) {
        let t = self.traffic();
        (t.halo_bytes, t.halo_messages)
    }

    fn local_sources(&self) -> Option<&[u32]> {
        let all_local = self.swaps.iter().all(|s| matches!(s, Swap::Local { .. }));
        all_local.then_some(&self.root[..])
    }

    fn n_ghosts(&self) -> usize {
        self.root.len()
    }

    fn comm(&self) -> &dyn Comm {
        &self.ex
    }

    fn migrate(&mut self, domain: &Domain, p: &mut Particles) -> Result<()> {
        let grid = self.grid_for(domain, p)?;
        let me = self.ex.rank();
        let n = p.n_local();
        let dest: Vec<usize> = (0..n).map(|i| grid.owner(domain, p.x[i])).collect();
        if self.replicated {
            self.replicated = false;
            p.retain(|i| dest[i] == me);
            return Ok(());
        }
        if self.ex.size() == 1 {
            return Ok(());
        }
        let mut out = vec![Vec::new(); self.ex.size()];
        for i in 0..n {
            if dest[i] != me {
                row::pack(p, i, DVec3::ZERO, &mut out[dest[i]]);
                self.migrated += 1;
            }
        }
        let got = self.ex.all_to_all(&out);
        p.retain(|i| dest[i] == me);
        for r in got.chunks_exact(ROW) {
            row::push_owned(p, r);
        }
        Ok(())
    }
}
