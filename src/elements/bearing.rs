//! Isotropic bearing on one shaft node, DOFs (Z, ψ): stiffness k and viscous damping c to ground
//! on the translation Z. It does not rotate, so in the rotating frame its damping also appears as
//! jΩc in the stiffness (the paper's K1 = C, Eq. 7a).
//!
//! Anisotropic, cross-coupled and speed-dependent bearings and pedestals couple Z with its
//! conjugate (docs/theory.md §4.6); they have no matrices in this real symmetric form.

use super::ElementMatrices;
use crate::model::{Bearing, Support};

/// The bearing's matrices, `None` for a support the isotropic form cannot represent.
pub fn matrices(b: &Bearing) -> Option<ElementMatrices> {
    let (Support::Isotropic { k, c }, None) = (&b.support, &b.on) else {
        return None;
    };
    let mut e = ElementMatrices::zeros(2);
    e.k0[(0, 0)] = *k;
    e.c[(0, 0)] = *c;
    Some(e)
}
