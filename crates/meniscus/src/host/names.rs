//! The names of current LAMMPS's SPH package, which renamed the `meso` names of the
//! reference (and of LAMMPS before 2023): each is a synonym of the reference's name, so that
//! scripts written for either run unchanged. Output (thermo headers, `set` reports) keeps the
//! name the script used.

/// `(current name, reference name)` of the fix styles.
const FIXES: &[(&str, &str)] = &[("sph", "meso"), ("sph/stationary", "meso/stationary")];

/// `(current name, reference name)` of the compute styles.
const COMPUTES: &[(&str, &str)] = &[
    ("sph/rho/atom", "meso_rho/atom"),
    ("sph/e/atom", "meso_e/atom"),
    ("sph/t/atom", "meso_t/atom"),
    ("sph/de/atom", "meso_de/atom"),
];

/// `(current name, reference name)` of the `set` keywords (and `fix setmeso` quantities).
const SET_KEYWORDS: &[(&str, &str)] = &[
    ("sph/rho", "meso_rho"),
    ("sph/e", "meso_e"),
    ("sph/cv", "meso_cv"),
    ("sph/t", "meso_t"),
];

/// `(current name, reference name)` of the per-atom fields (dump columns, `compute reduce`
/// inputs): current LAMMPS calls the internal energy and its rate `esph` and `desph`.
const FIELDS: &[(&str, &str)] = &[("esph", "e"), ("desph", "de")];

fn lookup<'a>(table: &[(&str, &'static str)], name: &'a str) -> &'a str {
    table
        .iter()
        .find(|(current, _)| *current == name)
        .map_or(name, |(_, reference)| reference)
}

/// The reference's name of a fix style.
pub fn fix_style(name: &str) -> &str {
    lookup(FIXES, name)
}

/// The reference's name of a compute style.
pub fn compute_style(name: &str) -> &str {
    lookup(COMPUTES, name)
}

/// The reference's name of a `set` keyword.
pub fn set_keyword(name: &str) -> &str {
    lookup(SET_KEYWORDS, name)
}

/// The reference's name of a per-atom field.
pub fn field(name: &str) -> &str {
    lookup(FIELDS, name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn current_names_map_to_the_reference_ones_and_others_pass_through() {
        assert_eq!(fix_style("sph"), "meso");
        assert_eq!(fix_style("sph/stationary"), "meso/stationary");
        assert_eq!(fix_style("setforce"), "setforce");
        assert_eq!(compute_style("sph/rho/atom"), "meso_rho/atom");
        assert_eq!(set_keyword("sph/e"), "meso_e");
        assert_eq!(set_keyword("meso_e"), "meso_e");
        assert_eq!(field("esph"), "e");
        assert_eq!(field("desph"), "de");
        assert_eq!(field("rho"), "rho");
    }
}
