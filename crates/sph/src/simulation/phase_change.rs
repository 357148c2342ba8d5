//! `fix phase_change` inside the step (reference-physics.md §4.5): after the drift, with the
//! ghosts and lists brought up to date, every fix due on this step decides its events from the
//! state as it is (events of one step do not see each other), applies them in the order of
//! their particles' ids and, when anything changed, the lists are rebuilt before the forces.
//! The parameters and the choices against the reference are in [`crate::fixes::phase_change`].

use super::Simulation;
use crate::error::{Result, SphError};
use crate::fixes::phase_change::{
    Chance, Draws, Model, NoDonor, PhaseChange, Split, Stream, Weights,
};
use crate::fixes::Fix;
use crate::kernel::{Kernel, KernelFn};
use crate::particles::{Field, ParticleInit, Particles};
use glam::DVec3;
use rayon::prelude::*;

/// Below this length the reference leaves its first tangent unnormalised.
const CG_SMALL: f64 = 1e-20;

/// One split of a vapour particle, decided from the state before any event of the step.
struct Event {
    parent: usize,
    x: DVec3,
    /// (owned donor, mass it gives), in list order.
    donors: Vec<(usize, f64)>,
    v: DVec3,
    vest: DVec3,
    e: f64,
}

impl Simulation {
    /// Checks the phase-change fixes before a run and schedules new ones.
    pub(super) fn setup_phase_change(&mut self) -> Result<()> {
        let (step, ntypes, rc) = (self.step, self.ntypes, self.cutoff());
        for nf in &mut self.fixes {
            let Fix::PhaseChange(pc) = &mut nf.fix else {
                continue;
            };
            if self.per_type_mass {
                return Err(SphError::PhaseChangeTypeMass { fix: nf.id.clone() });
            }
            for (t, what) in [(pc.from_type, "from_type"), (pc.to_type, "to_type")] {
                if t == 0 || t > ntypes {
                    return Err(SphError::PhaseChangeType {
                        fix: nf.id.clone(),
                        what,
                        kind: t,
                        ntypes,
                    });
                }
            }
            if pc.cutoff > rc {
                return Err(SphError::PhaseChangeCutoff {
                    fix: nf.id.clone(),
                    cutoff: pc.cutoff,
                    max: rc,
                });
            }
            pc.state.next_step.get_or_insert(step + 1);
        }
        Ok(())
    }

    /// Runs the phase-change fixes due on this step (lists and ghosts valid on entry and on
    /// return).
    pub(super) fn phase_change(&mut self) -> Result<()> {
        let step = self.step;
        let due = |f: &Fix| matches!(f, Fix::PhaseChange(pc) if pc.state.next_step == Some(step));
        if !self.fixes.iter().any(|nf| due(&nf.fix)) {
            return Ok(());
        }
        // donors' velocities are not refreshed between rebuilds otherwise
        self.halo.forward(&mut self.particles, Field::Velocity);
        let mut fixes = std::mem::take(&mut self.fixes);
        let mut res = Ok(());
        for nf in fixes.iter_mut() {
            let group = nf.group;
            if let Fix::PhaseChange(pc) = &mut nf.fix {
                if pc.state.next_step != Some(step) {
                    continue;
                }
                pc.state.next_step = Some(step + pc.every);
                let r = match pc.model {
                    Model::Split => self.split_events(pc, &nf.id, group),
                    Model::Latent => Ok(self.latent_events(pc, group)),
                    Model::Enthalpy => Ok(self.enthalpy_events(pc, group)),
                };
                // the next fix sees the new particles in its lists
                res = r.and_then(|changed| {
                    if changed {
                        self.ready = false;
                        self.refresh_neighbors(None)?;
                        self.halo.forward(&mut self.particles, Field::Velocity);
                    }
                    Ok(())
                });
                if res.is_err() {
                    break;
                }
            }
        }
        self.fixes = fixes;
        res
    }

    /// The owner of particle `j` (itself, or a ghost's source).
    pub(super) fn owner(&self, j: usize) -> usize {
        let n = self.particles.n_local();
        if j < n {
            j
        } else {
            // refused over several processes (check_distributable)
            self.halo.local_sources().unwrap_or(&[])[j - n] as usize
        }
    }

    /// Whether a `kind` particle lies within `cutoff` of `i` (inclusive, as the reference).
    fn has_neighbour_of(&self, i: usize, kind: u32, cutoff: f64) -> bool {
        let p = &self.particles;
        self.nlist.of(i).iter().any(|&j| {
            let j = j as usize;
            p.kind[j] == kind && (p.x[i] - p.x[j]).length_squared() <= cutoff * cutoff
        })
    }

    /// The split model: decides, places and applies this step's events. True when particles
    /// were added.
    fn split_events(&mut self, pc: &mut PhaseChange, fix_id: &str, group: u32) -> Result<bool> {
        let n = self.particles.n_local();
        let step = self.step;
        let events: Vec<Result<Option<Event>>> = match pc.stream {
            Stream::Counter => {
                let pc: &PhaseChange = pc;
                (0..n)
                    .into_par_iter()
                    .filter_map(|i| {
                        let mut d = Draws::Counter {
                            seed: pc.seed,
                            step,
                            id: self.particles.id[i],
                            k: 0,
                        };
                        self.split_one(pc, i, &mut d).transpose()
                    })
                    .map(|r| r.map(Some))
                    .collect()
            }
            Stream::Park => {
                let mut seed = pc.state.park;
                let mut out = Vec::new();
                for i in 0..n {
                    let r = self.split_one(pc, i, &mut Draws::Park(&mut seed));
                    if let Some(r) = r.transpose() {
                        out.push(r.map(Some));
                    }
                }
                pc.state.park = seed;
                out
            }
        };
        let mut list = Vec::with_capacity(events.len());
        for ev in events {
            match ev? {
                Some(ev) if ev.donors.is_empty() && pc.nodonor == NoDonor::Error => {
                    let p = &self.particles;
                    return Err(SphError::BlowUp {
                        step,
                        id: p.id[ev.parent],
                        kind: p.kind[ev.parent],
                        what: format!(
                            "would split (fix {fix_id} phase_change) but no type {} neighbour weighs more than m_new/2 = {} (the reference divides by zero here)",
                            pc.from_type,
                            0.5 * pc.m_new
                        ),
                    });
                }
                // skipped: nothing can give it mass
                Some(ev) if ev.donors.is_empty() => {}
                Some(ev) => list.push(ev),
                None => {}
            }
        }
        if list.is_empty() {
            return Ok(false);
        }
        // ids, and the sums of each donor's losses, in the order of the parents' ids
        list.sort_by_key(|ev| self.particles.id[ev.parent]);
        let mut dm = vec![0.0; n];
        for ev in &list {
            for &(j, m) in &ev.donors {
                dm[j] += m;
            }
        }
        self.particles.clear_ghosts();
        for ev in &list {
            let p = &mut self.particles;
            let i = ev.parent;
            p.e[i] = ev.e;
            let (rho, cv, image) = (p.rho[i], p.cv[i], p.image[i]);
            let id = self.next_id;
            self.next_id += 1;
            p.push(ParticleInit {
                x: ev.x,
                kind: pc.to_type,
                id,
                mass: pc.m_new,
                rho,
                e: ev.e,
                cv,
                v: ev.v,
            });
            let k = p.n_local() - 1;
            p.vest[k] = ev.vest;
            p.mask[k] = 1 | group;
            p.image[k] = image;
        }
        let p = &mut self.particles;
        for (i, &d) in dm.iter().enumerate() {
            if d == 0.0 {
                continue;
            }
            // donors keep their energy m·e: their specific e rises
            let m_old = p.mass[i];
            p.mass[i] -= d;
            if p.mass[i].partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return Err(SphError::BlowUp {
                    step,
                    id: p.id[i],
                    kind: p.kind[i],
                    what: format!(
                        "gave all its mass {m_old} to new vapour (fix {fix_id} phase_change takes {d} this step)"
                    ),
                });
            }
            p.e[i] *= m_old / p.mass[i];
        }
        let k = list.len();
        pc.state.events += k as u64;
        pc.state.mass_created += k as f64 * pc.m_new;
        pc.state.latent += k as f64 * pc.hwv * pc.m_new;
        self.ready = false;
        Ok(true)
    }

    /// Whether owned particle `i` splits, and how (the draws in the reference's order: the
    /// chance, then the placement tries). `Some` with no donors: it would split but nothing
    /// can give it mass.
    fn split_one(&self, pc: &PhaseChange, i: usize, d: &mut Draws) -> Result<Option<Event>> {
        let p = &self.particles;
        let t = p.e[i] / p.cv[i];
        if p.kind[i] != pc.to_type || t < pc.tc {
            return Ok(None);
        }
        let yes = match pc.chance {
            Chance::Prob(prob) => {
                d.next() < prob && t > pc.tt && self.has_neighbour_of(i, pc.from_type, pc.cutoff)
            }
            Chance::Energy(rate) => {
                let threshold = (p.e[i] - p.cv[i] * pc.tc) / pc.hwv * self.dt * rate;
                d.next() < threshold && self.has_neighbour_of(i, pc.from_type, pc.cutoff)
            }
        };
        if !yes {
            return Ok(None);
        }
        let Some(x) = self.place(pc, i, d) else {
            return Ok(None);
        };
        // donors: liquid neighbours heavier than m_new/2, weighted by the kernel
        let dim = self.domain.dim;
        let kf: KernelFn = Kernel::Quintic.in_dim(dim);
        let mut w = Vec::new();
        for &j in self.nlist.of(i) {
            let j = j as usize;
            if p.kind[j] != pc.from_type || p.mass[j] <= 0.5 * pc.m_new {
                continue;
            }
            let r = (p.x[i] - p.x[j]).length();
            let wj = match pc.weights {
                Weights::Kernel => kf.w(r, pc.cutoff),
                Weights::Reference => kf.w(r * pc.cutoff, 1.0),
            };
            if wj > 0.0 {
                w.push((j, wj));
            }
        }
        let total: f64 = w.iter().map(|(_, x)| x).sum();
        let (mut mom, mut momest) = (DVec3::ZERO, DVec3::ZERO);
        let mut donors = Vec::with_capacity(w.len());
        for (j, wj) in w {
            let dm = pc.m_new * wj / total;
            mom += dm * p.v[j];
            momest += dm * p.vest[j];
            donors.push((self.owner(j), dm));
        }
        let e = match pc.split {
            Split::Conserving => (p.mass[i] * p.e[i] - pc.hwv * pc.m_new) / (p.mass[i] + pc.m_new),
            Split::Half => 0.5 * (p.e[i] - pc.hwv),
        };
        Ok(Some(Event {
            parent: i,
            x,
            donors,
            v: mom / pc.m_new,
            vest: momest / pc.m_new,
            e,
        }))
    }

    /// A place for the new particle: tangent to the interface at `dr`, `0.75·dr`, ..., then
    /// random offsets; `None` when every try lands outside the box.
    fn place(&self, pc: &PhaseChange, i: usize, d: &mut Draws) -> Option<DVec3> {
        let p = &self.particles;
        let (xi, c) = (p.x[i], p.colour[i]);
        let dim = self.domain.dim;
        let mut delta = pc.dr;
        for _ in 0..pc.attempts.max(1) {
            let e = if dim == 3 {
                let mut b1 = DVec3::new(-c.y, c.x, 0.0);
                let b1abs = b1.length();
                let s = c.y * c.y + c.x * c.x;
                let mut b2 = DVec3::new(-c.x * c.y * c.z / s, -c.z * c.y * c.y / s, c.y);
                if b1abs > CG_SMALL {
                    b1 /= b1abs;
                    b2 /= b2.length();
                }
                let (a, b) = (d.next() - 0.5, d.next() - 0.5);
                a * b1 + b * b2
            } else {
                let s = if d.next() > 0.5 { 1.0 } else { -1.0 };
                DVec3::new(-s * c.y, s * c.x, 0.0)
            };
            // a zero colour gradient gives 0/0: the try fails, as in the reference
            let x = xi + e * (delta / e.length());
            if self.can_insert(x) {
                return Some(x);
            }
            delta *= 0.75;
        }
        let mut delta = pc.dr;
        for _ in 0..pc.attempts.max(1) {
            let mut o = DVec3::new(d.next() - 0.5, d.next() - 0.5, d.next() - 0.5);
            if dim == 2 {
                // the reference moves 2-D particles off their plane here
                o.z = 0.0;
            }
            let x = xi + o * delta;
            if self.can_insert(x) {
                return Some(x);
            }
            delta *= 0.75;
        }
        None
    }

    /// Inside the box, or beyond the top face of the last axis when it is periodic (the
    /// reference's rule for the highest sub-domain; the wrap brings it back).
    fn can_insert(&self, x: DVec3) -> bool {
        let (lo, hi, dim) = (self.domain.lo, self.domain.hi, self.domain.dim);
        let inside = |a: usize| x[a] >= lo[a] && x[a] < hi[a];
        let top = dim - 1;
        (0..top).all(inside)
            && (inside(top)
                || (x[top] >= hi[top] && self.domain.periodic(top) && x[top].is_finite()))
    }

    /// The latent model: liquid particles next to vapour whose energy above saturation
    /// reached the latent heat become vapour in place. True when some did.
    fn latent_events(&mut self, pc: &mut PhaseChange, group: u32) -> bool {
        let n = self.particles.n_local();
        let p = &self.particles;
        let r2 = pc.cutoff * pc.cutoff;
        // (particle, the heat capacity of its nearest vapour neighbour)
        let changes: Vec<(usize, f64)> = (0..n)
            .into_par_iter()
            .filter_map(|i| {
                if p.kind[i] != pc.from_type || p.e[i] - p.cv[i] * pc.tc < pc.hwv {
                    return None;
                }
                nearest_cv(p, self.nlist.of(i), i, pc.to_type, r2).map(|cv| (i, cv))
            })
            .collect();
        if changes.is_empty() {
            return false;
        }
        let p = &mut self.particles;
        for &(i, cv) in &changes {
            p.kind[i] = pc.to_type;
            p.e[i] -= pc.hwv;
            p.cv[i] = cv;
            p.mask[i] |= group;
            pc.state.events += 1;
            pc.state.mass_created += p.mass[i];
            pc.state.latent += pc.hwv * p.mass[i];
        }
        self.ready = false;
        true
    }

    /// The enthalpy model: interface liquid particles are held at `cv·Tc` while the fix keeps
    /// the heat above it; those whose enthalpy reached `cv·Tc + Hwv` become vapour in place.
    /// True when some did.
    fn enthalpy_events(&mut self, pc: &mut PhaseChange, group: u32) -> bool {
        let n = self.particles.n_local();
        let p = &self.particles;
        let r2 = pc.cutoff * pc.cutoff;
        let held = &pc.state.held;
        let normals = (pc.capillary > 0.0).then(|| self.interface_normals(pc));
        // (particle, its enthalpy H per unit mass, the cv of its nearest vapour neighbour,
        // its interface temperature)
        let moves: Vec<(usize, f64, f64, f64)> = (0..n)
            .into_par_iter()
            .filter_map(|i| {
                if p.kind[i] != pc.from_type {
                    return None;
                }
                let h = p.e[i] + held.get(&p.id[i]).map_or(0.0, |q| q / p.mass[i]);
                // nothing to hold or give back (the interface temperature is known below)
                let fresh = !held.contains_key(&p.id[i]);
                let flat = normals.as_ref().is_none_or(|nm| nm[i].is_none());
                if fresh && flat && h < p.cv[i] * pc.tc {
                    return None;
                }
                let cv = nearest_cv(p, self.nlist.of(i), i, pc.to_type, r2)?;
                // a liquid particle ahead of a lattice-scale vapour spike is not yet interface
                if fresh && pc.front > 0.0 && self.vapour_fraction(pc, i) < pc.front {
                    return None;
                }
                let t_i = match &normals {
                    Some(nm) => {
                        let kappa = self.curvature(nm, i);
                        pc.tc + pc.hwv / p.cv[i] * pc.capillary * kappa
                    }
                    None => pc.tc,
                };
                if fresh && h < p.cv[i] * t_i {
                    return None;
                }
                Some((i, h, cv, t_i))
            })
            .collect();
        let p = &mut self.particles;
        let mut changed = false;
        for &(i, h, cv, t_i) in &moves {
            let (id, m, sat) = (p.id[i], p.mass[i], p.cv[i] * t_i);
            pc.state.held.remove(&id);
            if h >= sat + pc.hwv {
                p.kind[i] = pc.to_type;
                p.e[i] = h - pc.hwv;
                p.cv[i] = cv;
                p.mask[i] |= group;
                pc.state.events += 1;
                pc.state.mass_created += m;
                pc.state.latent += pc.hwv * m;
                changed = true;
            } else if h >= sat {
                p.e[i] = sat;
                pc.state.held.insert(id, m * (h - sat));
            } else {
                p.e[i] = h;
            }
        }
        if changed {
            self.ready = false;
        } else if !moves.is_empty() {
            // held particles' energies changed: the ghosts' copies must follow (a change of
            // type rebuilds them instead)
            self.halo.forward(&mut self.particles, Field::Energy);
        }
        changed
    }
}

/// The heat capacity of the nearest particle of type `kind` within √r2 of particle `i`
/// among its list `row` (the first of equal distances).
fn nearest_cv(p: &Particles, row: &[u32], i: usize, kind: u32, r2: f64) -> Option<f64> {
    let mut best: Option<(f64, f64)> = None;
    for &j in row {
        let j = j as usize;
        let d2 = (p.x[i] - p.x[j]).length_squared();
        if p.kind[j] == kind && d2 <= r2 && best.is_none_or(|(b, _)| d2 < b) {
            best = Some((d2, p.cv[j]));
        }
    }
    best.map(|(_, cv)| cv)
}
