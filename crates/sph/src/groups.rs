//! Named groups as bits of the per-particle mask (LAMMPS `group`).

use crate::error::{Result, SphError};

/// The masks are `u32`: one bit per group.
const MAX_GROUPS: usize = u32::BITS as usize;

/// Up to 32 named groups; group `all` is bit 0 and always exists.
#[derive(Clone, Debug)]
pub struct Groups {
    names: Vec<String>,
}

impl Default for Groups {
    fn default() -> Self {
        Self {
            names: vec!["all".to_string()],
        }
    }
}

impl Groups {
    /// The bit mask of group `name`, if it exists.
    pub fn mask(&self, name: &str) -> Option<u32> {
        self.names.iter().position(|n| n == name).map(|k| 1u32 << k)
    }

    /// The mask of `name`, creating the group if needed.
    pub fn find_or_create(&mut self, name: &str) -> Result<u32> {
        if let Some(m) = self.mask(name) {
            return Ok(m);
        }
        if let Some(k) = self.names.iter().position(|n| n.is_empty()) {
            self.names[k] = name.to_string();
            return Ok(1 << k);
        }
        if self.names.len() >= MAX_GROUPS {
            return Err(SphError::TooManyGroups {
                name: name.to_string(),
                max: MAX_GROUPS,
            });
        }
        self.names.push(name.to_string());
        Ok(1 << (self.names.len() - 1))
    }

    /// Deletes group `name` (not `all`); returns its former mask.
    pub fn delete(&mut self, name: &str) -> Result<u32> {
        if name == "all" {
            return Err(SphError::DeleteGroupAll);
        }
        let k =
            self.names
                .iter()
                .position(|n| n == name)
                .ok_or_else(|| SphError::UnknownGroup {
                    name: name.to_string(),
                })?;
        self.names[k].clear();
        Ok(1 << k)
    }

    /// Names of existing groups.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.names
            .iter()
            .filter(|n| !n.is_empty())
            .map(|s| s.as_str())
    }

    /// The group names in bit order, empty for a deleted group (for restart files).
    pub fn slots(&self) -> &[String] {
        &self.names
    }

    /// Groups from their slots in bit order, `all` first (from a restart file).
    pub fn from_slots(names: Vec<String>) -> Self {
        Groups { names }
    }
}
