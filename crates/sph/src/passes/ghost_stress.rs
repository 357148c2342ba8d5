//! Surface stresses of ghosts whose owners live in other processes: the halo carries them
//! (in one process the passes copy them from the owners themselves).

use super::fused::FusedScratch;
use crate::halo::Halo;
use crate::physics::surfacetension::Sym3;

/// The fused path's ghost stresses and their non-zero marks, from the owners'.
pub fn fused(halo: &dyn Halo, s: &mut FusedScratch) {
    let n = s.stress.len() - halo.n_ghosts();
    forward(halo, n, &mut s.stress);
    s.stressed.resize(s.stress.len(), false);
    for k in n..s.stress.len() {
        s.stressed[k] = s.stress[k].is_nonzero();
    }
}

/// Copies the owned stresses (`n` of them, the ghosts' after) to the ghosts.
pub fn forward(halo: &dyn Halo, n: usize, stress: &mut [Sym3]) {
    let mut flat: Vec<f64> = stress.iter().flat_map(|t| t.0).collect();
    halo.forward_values(n, 6, &mut flat);
    for (t, c) in stress[n..].iter_mut().zip(flat[6 * n..].chunks_exact(6)) {
        t.0.copy_from_slice(c);
    }
}
