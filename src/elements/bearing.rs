//! Isotropic bearing on one shaft node, DOFs (Z, ψ): stiffness k and viscous damping c to ground
//! on the translation Z. It does not rotate, so in the rotating frame its damping also appears as
//! jΩc in the stiffness (the paper's K1 = C, Eq. 7a).

use super::ElementMatrices;
use crate::model::Bearing;

pub fn matrices(b: &Bearing) -> ElementMatrices {
    let mut e = ElementMatrices::zeros(2);
    e.k0[(0, 0)] = b.k;
    e.c[(0, 0)] = b.c;
    e
}
