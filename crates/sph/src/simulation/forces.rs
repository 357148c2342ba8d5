//! The pair passes of a step: the fused passes when the force field allows them
//! ([`crate::passes::fused`]), else the general ones ([`crate::passes::general`]).

use super::parallel::summed;
use super::{Simulation, ZeroRates};
use crate::particles::Field;
use crate::passes::{fused, general, ghost_stress, surface_stress, transport};
use glam::DVec3;
use std::time::Instant;

impl Simulation {
    /// Whether the density sum leaves the ghosts' densities of the step's start, as the
    /// reference's `sph/rhosum/multiphase` does (which forwards nothing; `sph/rhosum` does).
    fn reference_ghosts_of_density(&self, ff: &crate::ForceField) -> bool {
        self.reference_ghosts && ff.has_style(crate::StyleKind::RhoSumMultiphase)
    }

    /// Pair passes into f, drho, de of owned particles.
    pub(super) fn compute_forces(&mut self) {
        let n = self.particles.n_local();
        let Some(ff) = self.forcefield.as_ref() else {
            self.zero_rates = ZeroRates::default();
            self.transport.accel.clear();
            let p = &mut self.particles;
            p.f[..n].iter_mut().for_each(|f| *f = DVec3::ZERO);
            p.drho[..n].iter_mut().for_each(|d| *d = 0.0);
            p.de[..n].iter_mut().for_each(|d| *d = 0.0);
            return;
        };
        if let Some(table) = self.fused.as_deref() {
            let nt1 = ff.ntypes() + 1;
            let t0 = Instant::now();
            fused::density_and_pairs(
                table,
                nt1,
                ff.density_due(self.step),
                &mut self.particles,
                &mut self.nlist,
                &mut self.fscratch,
            );
            surface_stress::hold_wall_density(
                ff,
                &mut self.particles,
                &mut self.wall,
                self.nlist.generation,
            ); // wetting
            if !self.reference_ghosts_of_density(ff) {
                self.halo.forward(&mut self.particles, Field::Density);
            }
            fused::prepare(ff.multiphase_types(), &self.particles, &mut self.fscratch);
            let t1 = Instant::now();
            let colour_due = ff.colour_due(self.step);
            // wetting: the corrected per-interface stress (physics::wetting) sums the colour
            // gradient per phase, and gives the colour vector on the way
            let per_interface = surface_stress::fused_replaces_colour_pass(ff);
            if colour_due && !per_interface {
                fused::colour(
                    table,
                    nt1,
                    &mut self.particles,
                    &mut self.nlist,
                    &mut self.fscratch,
                );
                if !self.reference_ghosts {
                    self.halo.forward(&mut self.particles, Field::Colour);
                }
            }
            let mut marked = false;
            if ff.has_surface() {
                if !per_interface {
                    fused::stresses(self.domain.dim, &self.particles, &mut self.fscratch);
                }
                marked = surface_stress::fused(
                    ff,
                    table,
                    &mut self.particles,
                    &self.nlist,
                    &mut self.fscratch,
                    &mut self.wall,
                    self.halo.local_sources().unwrap_or(&[]),
                    colour_due && per_interface,
                );
                if marked && self.halo.local_sources().is_none() {
                    ghost_stress::fused(&*self.halo, &mut self.fscratch);
                }
                if colour_due && per_interface {
                    self.halo.forward(&mut self.particles, Field::Colour);
                }
            }
            if !marked {
                fused::mark_stressed(&mut self.fscratch);
            }
            let t2 = Instant::now();
            fused::forces(
                table,
                nt1,
                &mut self.particles,
                &mut self.nlist,
                &mut self.fscratch,
            );
            surface_stress::wall_force(ff, &mut self.particles, &self.nlist, &self.wall);
            if self.virial_due {
                let w = fused::virial(table, nt1, &self.particles, &self.nlist, &self.fscratch);
                self.virial = summed(self.halo.comm(), Some((self.step, w)));
            }
            let t3 = Instant::now();
            self.timings.density += (t1 - t0).as_secs_f64();
            self.timings.colour += (t2 - t1).as_secs_f64();
            self.timings.force += (t3 - t2).as_secs_f64();
            self.zero_rates = ZeroRates {
                drho: true,
                de: !table.iter().any(|t| t.heat.is_some()),
            };
            return;
        }
        self.zero_rates = ZeroRates::default();
        let t0 = Instant::now();
        if ff.density_due(self.step) {
            general::density_pass(ff, &mut self.particles, &self.nlist);
            surface_stress::hold_wall_density(
                ff,
                &mut self.particles,
                &mut self.wall,
                self.nlist.generation,
            ); // wetting
            if !self.reference_ghosts_of_density(ff) {
                self.halo.forward(&mut self.particles, Field::Density);
            }
        }
        let t1 = Instant::now();
        if ff.colour_due(self.step) {
            general::colour_pass(ff, &mut self.particles, &self.nlist);
            if !self.reference_ghosts {
                self.halo.forward(&mut self.particles, Field::Colour);
            }
        }
        let t2 = Instant::now();
        general::prepare(ff, &self.particles, &mut self.scratch);
        // wetting: the corrected per-interface stress (physics::wetting)
        surface_stress::general(
            ff,
            &self.particles,
            &self.nlist,
            &mut self.scratch.stress,
            &mut self.wall,
            self.halo.local_sources().unwrap_or(&[]),
        );
        if ff.has_surface() && self.halo.local_sources().is_none() {
            ghost_stress::forward(&*self.halo, n, &mut self.scratch.stress);
        }
        let t3 = Instant::now();
        let virial = general::force_pass(
            ff,
            &mut self.particles,
            &self.nlist,
            &self.scratch,
            self.virial_due,
        );
        self.virial = virial.map(|w| (self.step, w));
        if self.virial_due {
            self.virial = summed(self.halo.comm(), self.virial);
        }
        surface_stress::wall_force(ff, &mut self.particles, &self.nlist, &self.wall);
        if crate::fixes::transport::uses_general_passes(&self.fixes) {
            let t = &mut self.transport;
            // refused over several processes (check_distributable)
            let sources = self.halo.local_sources().unwrap_or(&[]);
            transport::update(ff, &self.fixes, &self.particles, &self.nlist, sources, t);
            transport::add_stress(ff, &mut self.particles, &self.nlist, t, self.dt);
        }
        let t4 = Instant::now();
        self.timings.density += (t1 - t0).as_secs_f64();
        self.timings.colour += (t2 - t1).as_secs_f64();
        self.timings.prepare += (t3 - t2).as_secs_f64();
        self.timings.force += (t4 - t3).as_secs_f64();
    }
}
