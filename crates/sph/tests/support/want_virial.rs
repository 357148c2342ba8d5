//! Hooks that ask for the pair virial at every force evaluation (shared by the test files
//! that check it).

use sph::{FieldId, Hooks, View};

/// Asks for the virial at every force evaluation; defines no fields.
pub struct WantVirial;

impl Hooks for WantVirial {
    fn eval(&mut self, _: FieldId, _: &View, _: &mut [f64]) -> std::result::Result<(), String> {
        Err("no fields".into())
    }
    fn virial_due(&mut self, _: u64) -> bool {
        true
    }
}
