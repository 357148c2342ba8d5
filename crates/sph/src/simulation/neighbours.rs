//! Keeping ghosts and neighbour lists valid: the rebuild (wrap, shrink-wrap, sort by cell,
//! ghosts, lists) and the ghost refresh between rebuilds.

use super::Simulation;
use crate::domain::Boundary;
use crate::error::{Result, SphError};
use crate::neighbors::CellGrid;
use crate::particles::Field;
use std::time::Instant;

impl Simulation {
    pub(super) fn cutoff(&self) -> f64 {
        self.forcefield
            .as_ref()
            .map(|f| f.max_cutoff())
            .unwrap_or(0.0)
    }

    pub(super) fn skin(&self) -> f64 {
        let rc = self.cutoff();
        self.neighbor.skin.filter(|s| *s > 0.0).unwrap_or(0.1 * rc)
    }

    /// Wrap, shrink-wrap, sort by cell, ghosts and neighbour lists.
    pub(super) fn rebuild(&mut self) -> Result<()> {
        let t0 = Instant::now();
        self.particles.clear_ghosts();
        // a runaway particle is reported before wrapping or binning it
        self.check_blow_up(None)?;
        self.domain.wrap(&mut self.particles);
        let rc = self.cutoff();
        let skin = self.skin();
        let range = (rc + skin).max(1e-300);
        if self.domain.boundary.contains(&Boundary::Shrink) {
            self.shrink_wrap();
        }
        let outside = self.domain.first_outside(&self.particles).map(|i| {
            let p = &self.particles;
            SphError::BlowUp {
                step: self.step,
                id: p.id[i],
                kind: p.kind[i],
                what: format!(
                    "left the box through a fixed boundary at ({:.6e}, {:.6e}, {:.6e})",
                    p.x[i].x, p.x[i].y, p.x[i].z
                ),
            }
        });
        self.agree(outside.map_or(Ok(()), Err))?;
        let moved = self.halo.migrate(&self.domain, &mut self.particles);
        self.agree(moved)?;
        let sort = rc > 0.0
            && self.neighbor.sort_every > 0
            && self
                .rebuilds
                .is_multiple_of(self.neighbor.sort_every as u64);
        if sort && rc > 0.0 {
            // The grid's counting sort lists the particles cell after cell, each cell's in
            // index order: the order of the keys (cell, index), which are distinct, so it is
            // the same whatever the thread count, without a separate sort of the keys.
            let grid = CellGrid::build(&self.domain, &self.particles, range);
            let items = grid.items();
            if items.iter().enumerate().any(|(k, &i)| k != i as usize) {
                let perm: Vec<usize> = items.iter().map(|&i| i as usize).collect();
                // room for the ghosts of the last build and an eighth more
                let g = self.halo.n_ghosts();
                self.particles.permute(&perm, g + g / 8 + 64);
            }
        }
        if rc > 0.0 {
            let built = self.halo.rebuild(&self.domain, &mut self.particles, range);
            self.agree(built)?;
            self.nlist.rebuild(&self.domain, &self.particles, rc, skin);
        } else {
            self.nlist.rebuild(&self.domain, &self.particles, 0.0, 0.0);
        }
        self.rebuilds += 1;
        self.timings.neighbor += t0.elapsed().as_secs_f64();
        Ok(())
    }

    /// Ghosts and lists are valid for the current positions. `stale`: the list's staleness
    /// when the integration already tested it ([`Simulation::initial_integrate`]).
    pub(super) fn refresh_neighbors(&mut self, stale: Option<bool>) -> Result<()> {
        // Shrink-wrapped faces are moved at rebuilds only, as in LAMMPS; between rebuilds the
        // cell grid still covers particles that moved past them.
        self.built_ago += 1;
        // stale on one process: every process rebuilds
        let stale =
            || self.stale_anywhere(stale.unwrap_or_else(|| self.nlist.stale(&self.particles)));
        let due = match self.neighbor.schedule {
            _ if !self.ready => true,
            None => stale(),
            Some(s) => {
                self.built_ago >= s.delay
                    && self.built_ago.is_multiple_of(s.every.max(1))
                    && (!s.check || stale())
            }
        };
        if due {
            self.rebuild()?;
            self.ready = true;
            self.built_ago = 0;
        } else {
            let t0 = Instant::now();
            for f in [Field::Position, Field::Vest, Field::Energy, Field::Density] {
                self.halo.forward(&mut self.particles, f);
            }
            if self.reference_ghosts {
                // the reference forwards the colour gradient with the step's other fields
                self.halo.forward(&mut self.particles, Field::Colour);
            }
            self.timings.halo += t0.elapsed().as_secs_f64();
        }
        Ok(())
    }
}
