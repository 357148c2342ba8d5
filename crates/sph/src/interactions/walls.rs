//! Rigid walls and wetting in the interaction table: which types are rigid walls, how the
//! surface stress treats them ([`StressForm`]), and the wall tensions of `sph/contactangle`.
//!
//! A type is a rigid wall when every one of its particles is held by `fix setforce 0 0 0`
//! (constant zeros, no region), which is how the reference's scripts build walls:
//! [`ForceField::detect_rigid_walls`] decides it at each run's set-up, and it is the only
//! place that does.

use super::ForceField;
use crate::error::{Result, SphError};
use crate::fixes::{Fix, NamedFix, Value};
use crate::particles::Particles;
use crate::physics::wetting::StressForm;

impl ForceField {
    /// How `sph/surfacetension` builds the surface stress: [`StressForm::CORRECTED`] unless
    /// the `pair_style` line lists `sph/surfacetension/reference`.
    pub fn stress_form(&self) -> StressForm {
        self.stress_form
    }

    /// Overrides the stress form (for the diagnosis experiments of docs/wetting.md; scripts
    /// choose between the two named styles instead).
    pub fn set_stress_form(&mut self, form: StressForm) {
        self.stress_form = form;
        let rigid = self.rigid.clone();
        self.set_rigid_types(&rigid);
    }

    /// Per type (index 0 unused): whether it is a rigid wall.
    pub fn rigid_types(&self) -> &[bool] {
        &self.rigid
    }

    /// Marks the rigid wall types (`rigid[t]`, index 0 unused). Under a stress form with
    /// `rigid_walls`, pairs with a rigid type get no surface-stress force.
    pub fn set_rigid_types(&mut self, rigid: &[bool]) {
        let nt1 = self.ntypes + 1;
        for (t, r) in self.rigid.iter_mut().enumerate() {
            *r = rigid.get(t).copied().unwrap_or(false);
        }
        let drop_walls = self.stress_form.rigid_walls;
        for a in 0..nt1 {
            for b in 0..nt1 {
                let e = &mut self.table[a * nt1 + b];
                e.surface_h = if drop_walls && (self.rigid[a] || self.rigid[b]) {
                    0.0
                } else {
                    e.surface_coeff_h
                };
                let mirror = drop_walls && self.stress_form.mirror_wall_pressure;
                e.mirror = match (self.rigid[a], self.rigid[b]) {
                    (false, true) if mirror && a > 0 => 1,
                    (true, false) if mirror && b > 0 => 2,
                    _ => 0,
                };
            }
        }
    }

    /// `pair_coeff d w sph/contactangle θ g`.
    pub(super) fn set_contact_angle(
        &mut self,
        s: usize,
        d: u32,
        w: u32,
        theta: f64,
        g: u32,
    ) -> Result<()> {
        if g == 0 || g > self.ntypes as u32 {
            return Err(SphError::UnknownType {
                kind: g,
                ntypes: self.ntypes as u32,
            });
        }
        if g == d || g == w || d == w {
            return Err(SphError::ContactAngleTypes {
                phase: d,
                wall: w,
                against: g,
            });
        }
        self.contact_angles.retain(|c| !(c.0 == d && c.1 == w));
        self.contact_angles.push((d, w, theta, g));
        let nt1 = self.ntypes + 1;
        let (a, b) = (d as usize, w as usize);
        self.set[s][a * nt1 + b] = true;
        self.set[s][b * nt1 + a] = true;
        self.resolve_contact_angles();
        Ok(())
    }

    /// Sets the wall pairs' colour-gradient α of every `sph/contactangle` line whose fluid
    /// pair already has its α (order of the `pair_coeff` lines does not matter).
    pub(super) fn resolve_contact_angles(&mut self) {
        let nt1 = self.ntypes + 1;
        for &(d, w, theta, g) in &self.contact_angles {
            let Some((h, alpha_gd)) = self.table[d as usize * nt1 + g as usize].colour else {
                continue;
            };
            let (alpha_dw, alpha_gw) = crate::physics::wetting::wall_tensions(theta, alpha_gd);
            for (f, alpha) in [(d, alpha_dw), (g, alpha_gw)] {
                let (a, b) = (f as usize, w as usize);
                let mut e = self.table[a * nt1 + b];
                let hh = e.colour.map(|c| c.0).unwrap_or(h);
                e.colour = Some((hh, alpha));
                e.cut2 = e.cut2.max(hh * hh);
                self.table[a * nt1 + b] = e;
                self.table[b * nt1 + a] = e;
            }
        }
    }

    /// Marks as rigid walls the types all of whose particles are held by `fix setforce 0 0 0`
    /// with constant zeros and no region (see the module doc); called at each run's set-up.
    pub fn detect_rigid_walls(&mut self, fixes: &[NamedFix], p: &Particles) {
        let mut held = 0u32;
        for nf in fixes {
            if let Fix::SetForce { f, region: None } = &nf.fix {
                if f.iter()
                    .all(|c| matches!(c, Some(Value::Const(v)) if *v == 0.0))
                {
                    held |= nf.group;
                }
            }
        }
        let nt1 = self.ntypes + 1;
        let mut any = vec![false; nt1];
        let mut all = vec![true; nt1];
        for i in 0..p.n_local() {
            let t = p.kind[i] as usize;
            any[t] = true;
            all[t] &= p.mask[i] & held != 0;
        }
        let rigid: Vec<bool> = (0..nt1).map(|t| t > 0 && any[t] && all[t]).collect();
        self.set_rigid_types(&rigid);
    }
}
