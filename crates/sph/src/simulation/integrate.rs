//! The velocity Verlet of `fix meso` (with the extrapolated velocity ṽ; with `transport`,
//! the drift with the transport velocity of [`crate::fixes::transport`]) and
//! `fix meso/stationary`, and `fix dt/reset` at the end of a step.

use super::{Simulation, INTEGRATE_CHUNK};
use crate::fixes::Fix;
use rayon::prelude::*;

impl Simulation {
    /// The index of the last integrating fix (`fix meso`, `fix meso/stationary`): its loops
    /// also run the whole-particle checks that follow the integration (list staleness after
    /// the first half, the blow-up scan after the second), which saves a parallel loop and a
    /// sweep over the positions each.
    pub(super) fn last_integrator(&self) -> Option<usize> {
        self.fixes.iter().rposition(|nf| {
            matches!(
                nf.fix,
                Fix::Meso | Fix::MesoTransport(_) | Fix::MesoStationary
            )
        })
    }

    /// First half of `fix meso` / `fix meso/stationary`. Returns, when an integrating fix ran
    /// and the list covers the current particles, whether the list is stale
    /// ([`NeighborList::stale`], computed in the last fix's loop after its update).
    pub(super) fn initial_integrate(&mut self) -> Option<bool> {
        let dt = self.dt;
        let dtf = 0.5 * dt;
        let n = self.particles.n_local();
        let last = self.last_integrator()?;
        let (xb, lim) = self.nlist.built();
        let check = xb.len() == n;
        let zero = self.zero_rates;
        let mut stale = false;
        for (k, nf) in self.fixes.iter().enumerate() {
            let g = nf.group;
            let p = &mut self.particles;
            let (meso, transport) = match nf.fix {
                Fix::Meso => (true, false),
                Fix::MesoTransport(_) => (true, true),
                Fix::MesoStationary => (false, false),
                _ => continue,
            };
            let check = check && k == last;
            let (f, de, drho, mass, mask) = (&p.f, &p.de, &p.drho, &p.mass, &p.mask);
            // ½Δt ã of the last force evaluation (the order of the particles is that of its
            // lists: a sort comes after this drift)
            let shift = &self.transport.accel;
            // blocks of particles, each a plain loop over its slices; one bool per block
            stale |= p.x[..n]
                .par_chunks_mut(INTEGRATE_CHUNK)
                .zip(p.v[..n].par_chunks_mut(INTEGRATE_CHUNK))
                .zip(p.vest[..n].par_chunks_mut(INTEGRATE_CHUNK))
                .zip(p.e[..n].par_chunks_mut(INTEGRATE_CHUNK))
                .zip(p.rho[..n].par_chunks_mut(INTEGRATE_CHUNK))
                .enumerate()
                .map(|(b, ((((x, v), vest), e), rho))| {
                    let s = b * INTEGRATE_CHUNK;
                    let m = x.len();
                    let (f, de, drho) = (&f[s..s + m], &de[s..s + m], &drho[s..s + m]);
                    let (mass, mask) = (&mass[s..s + m], &mask[s..s + m]);
                    for i in 0..m {
                        if mask[i] & g == 0 {
                            continue;
                        }
                        zero.advance(dtf, &mut rho[i], drho[i], &mut e[i], de[i]);
                        if meso {
                            let dtfm = dtf / mass[i];
                            vest[i] = v[i] + 2.0 * dtfm * f[i];
                            v[i] += dtfm * f[i];
                            if transport {
                                // none before the first force evaluation (a resumed run)
                                let a = shift.get(s + i).copied().unwrap_or_default();
                                x[i] += dt * (v[i] + dtf * a);
                            } else {
                                x[i] += dt * v[i];
                            }
                        }
                    }
                    let mut moved = false;
                    if check {
                        for (a, b) in x.iter().zip(&xb[s..s + m]) {
                            moved |= (*a - *b).length_squared() > lim;
                        }
                    }
                    moved
                })
                .reduce(|| false, |a, b| a | b);
        }
        check.then_some(stale)
    }

    /// Second half of `fix meso` / `fix meso/stationary`. Returns, when an integrating fix
    /// ran, whether some owned particle fails the blow-up scan of
    /// [`Simulation::check_blow_up`] (computed in the last fix's loop after its update).
    pub(super) fn final_integrate(&mut self) -> Option<bool> {
        let dtf = 0.5 * self.dt;
        let n = self.particles.n_local();
        let last = self.last_integrator()?;
        let ok = self.blow_up_test();
        let zero = self.zero_rates;
        let mut bad = false;
        for (k, nf) in self.fixes.iter().enumerate() {
            let g = nf.group;
            let p = &mut self.particles;
            let meso = match nf.fix {
                Fix::Meso | Fix::MesoTransport(_) => true,
                Fix::MesoStationary => false,
                _ => continue,
            };
            let check = k == last;
            let (x, f, de, drho, mass, mask) = (&p.x, &p.f, &p.de, &p.drho, &p.mass, &p.mask);
            bad |= p.v[..n]
                .par_chunks_mut(INTEGRATE_CHUNK)
                .zip(p.e[..n].par_chunks_mut(INTEGRATE_CHUNK))
                .zip(p.rho[..n].par_chunks_mut(INTEGRATE_CHUNK))
                .enumerate()
                .map(|(b, ((v, e), rho))| {
                    let s = b * INTEGRATE_CHUNK;
                    let m = v.len();
                    let (f, de, drho) = (&f[s..s + m], &de[s..s + m], &drho[s..s + m]);
                    let (mass, mask) = (&mass[s..s + m], &mask[s..s + m]);
                    for i in 0..m {
                        if mask[i] & g == 0 {
                            continue;
                        }
                        if meso {
                            v[i] += (dtf / mass[i]) * f[i];
                        }
                        zero.advance(dtf, &mut rho[i], drho[i], &mut e[i], de[i]);
                    }
                    let mut all = true;
                    if check {
                        let x = &x[s..s + m];
                        for i in 0..m {
                            all &= ok(x[i], v[i], rho[i], e[i]);
                        }
                    }
                    !all
                })
                .reduce(|| false, |a, b| a | b);
        }
        Some(bad)
    }

    /// `fix dt/reset` at the end of a step.
    pub(super) fn end_of_step_fixes(&mut self) {
        let n = self.particles.n_local();
        let step = self.step;
        let mut new_dt = None;
        for nf in &mut self.fixes {
            if let Fix::DtReset {
                every,
                dtmin,
                dtmax,
                xmax,
                last_change,
            } = &mut nf.fix
            {
                if *every == 0 || !step.is_multiple_of(*every) {
                    continue;
                }
                let p = &self.particles;
                let g = nf.group;
                let mut dt = f64::INFINITY;
                for i in 0..n {
                    if p.mask[i] & g == 0 {
                        continue;
                    }
                    let v = p.v[i].length();
                    let a = p.f[i].length() / p.mass[i];
                    let mut dt_i = f64::INFINITY;
                    if v > 0.0 {
                        dt_i = dt_i.min(*xmax / v);
                    }
                    if a > 0.0 {
                        dt_i = dt_i.min((2.0 * *xmax / a).sqrt());
                    }
                    // as LAMMPS: the move v·dt + ½a·dt² itself stays within xmax
                    let moved = (p.v[i] * dt_i + p.f[i] * (0.5 * dt_i * dt_i / p.mass[i])).length();
                    if dt_i.is_finite() && moved > *xmax {
                        dt_i *= *xmax / moved;
                    }
                    dt = dt.min(dt_i);
                }
                // the smallest over all processes
                let mut dt = self.halo.comm().min1(dt);
                if let Some(lo) = *dtmin {
                    dt = dt.max(lo);
                }
                if let Some(hi) = *dtmax {
                    dt = dt.min(hi);
                }
                if dt.is_finite() && dt != self.dt {
                    *last_change = step;
                    new_dt = Some(dt);
                }
            }
        }
        if let Some(dt) = new_dt {
            self.dt = dt;
        }
    }
}
