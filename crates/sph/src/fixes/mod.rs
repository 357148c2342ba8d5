//! Fixes: the integrator of `fix meso` and `fix meso/stationary`, the constraints applied
//! after the pair forces (setforce, addforce, gravity, enforce2d, setmeso, setmesode), and
//! `fix dt/reset`, and `fix phase_change` ([`phase_change`]). They run in definition order, as
//! in LAMMPS.

pub mod phase_change;
pub mod transport;

use crate::region::Shape;
use glam::DVec3;
use std::sync::Arc;

/// A handle to a script-defined quantity (an equal- or atom-style variable) that the host
/// evaluates on demand; see [`crate::simulation::Hooks::eval`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FieldId(pub u32);

/// A constant or a script-defined per-particle value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// The same number for every particle.
    Const(f64),
    /// Evaluated by the host every time it is applied.
    Field(FieldId),
}

/// A region restriction: inside (`region R`) or outside (`noregion R`).
#[derive(Clone, Debug)]
pub struct RegionSel {
    /// The region.
    pub shape: Arc<Shape>,
    /// `true` for `region`, `false` for `noregion`.
    pub inside: bool,
}

impl RegionSel {
    /// Whether `x` is selected.
    #[inline]
    pub fn selects(&self, x: DVec3) -> bool {
        self.shape.contains(x) == self.inside
    }
}

/// The quantity `fix setmeso` imposes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MesoQuantity {
    /// `meso_rho`: ρ := value.
    Rho,
    /// `meso_e`: e := value.
    E,
    /// `meso_t`: e := cv·value.
    T,
}

/// One fix.
#[derive(Clone, Debug)]
pub enum Fix {
    /// `fix meso`: velocity Verlet with the extrapolated velocity (reference-physics.md §4.1).
    Meso,
    /// `fix meso transport P_BG`: `fix meso` with the particles advected by the transport
    /// velocity of a background pressure ([`transport`]).
    MesoTransport(transport::Transport),
    /// `fix meso/stationary`: only ρ and e are integrated.
    MesoStationary,
    /// `fix setforce fx fy fz` (`None` = NULL, keep).
    SetForce {
        /// Components.
        f: [Option<Value>; 3],
        /// Optional `region`.
        region: Option<RegionSel>,
    },
    /// `fix addforce fx fy fz`.
    AddForce {
        /// Components.
        f: [Value; 3],
        /// Optional `region`.
        region: Option<RegionSel>,
    },
    /// `fix gravity magnitude vector x y z`: f += m·g·dir/|dir|.
    Gravity {
        /// g.
        magnitude: Value,
        /// Direction (normalised here).
        direction: DVec3,
    },
    /// `fix enforce2d`: zero z of v and f.
    Enforce2d,
    /// `fix setmeso meso_rho|meso_e|meso_t value [region|noregion R]`.
    SetMeso {
        /// What is set.
        quantity: MesoQuantity,
        /// The value.
        value: Value,
        /// Optional region selection.
        region: Option<RegionSel>,
    },
    /// `fix setmesode value|NULL [region R]`.
    SetMesoDe {
        /// The value; `None` leaves de unchanged.
        value: Option<Value>,
        /// Optional region.
        region: Option<RegionSel>,
    },
    /// `fix dt/reset N dtmin dtmax xmax`: dt so that no particle moves more than xmax.
    DtReset {
        /// Every N steps.
        every: u64,
        /// Lower bound (`None` = NULL).
        dtmin: Option<f64>,
        /// Upper bound (`None` = NULL).
        dtmax: Option<f64>,
        /// Largest displacement per step.
        xmax: f64,
        /// Step of the last change (the fix's scalar).
        last_change: u64,
    },
    /// `fix phase_change`: particles change phase (and new ones appear) on its steps, before
    /// the neighbour lists are brought up to date ([`phase_change::PhaseChange`]).
    PhaseChange(Box<phase_change::PhaseChange>),
}

/// What a fix gives to output (`f_ID`, `f_ID[i]`), as LAMMPS's fixes do: fix gravity's
/// potential energy; setforce's total force on its particles before it set them; addforce's
/// energy and the total force before it added. Set at each post-force application.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FixOutput {
    /// The global scalar.
    pub scalar: Option<f64>,
    /// The global 3-vector.
    pub vector: Option<[f64; 3]>,
}

/// A fix with its id and group.
#[derive(Clone, Debug)]
pub struct NamedFix {
    /// The id of `fix ID ...`.
    pub id: String,
    /// Group mask.
    pub group: u32,
    /// What it does.
    pub fix: Fix,
}

impl Fix {
    /// Whether the fix acts after the pair forces (post_force).
    pub fn is_post_force(&self) -> bool {
        matches!(
            self,
            Fix::SetForce { .. }
                | Fix::AddForce { .. }
                | Fix::Gravity { .. }
                | Fix::Enforce2d
                | Fix::SetMeso { .. }
                | Fix::SetMesoDe { .. }
        )
    }

    /// The fields a fix needs the host to evaluate.
    pub fn fields(&self) -> Vec<FieldId> {
        let mut v = Vec::new();
        let mut add = |x: &Value| {
            if let Value::Field(f) = x {
                v.push(*f)
            }
        };
        match self {
            Fix::SetForce { f, .. } => f.iter().flatten().for_each(&mut add),
            Fix::AddForce { f, .. } => f.iter().for_each(&mut add),
            Fix::Gravity { magnitude, .. } => add(magnitude),
            Fix::SetMeso { value, .. } => add(value),
            Fix::SetMesoDe { value: Some(x), .. } => add(x),
            _ => {}
        }
        v
    }
}
