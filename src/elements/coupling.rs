//! Flexible coupling, lumped as the paper does (section 3): a rigid cylinder fixed to the shaft-end
//! node, "a rigid disk supported by a bearing at each end face". DOFs (Z, ψ).
//!
//! Body of density ρ, radius r, length l: m = ρπr²l, I_d = m(3r² + l²)/12, I_p = m r²/2 (it spins
//! with the shaft). A spring k and dashpot c at each end face, a = ±l/2 from the node, act on the
//! face displacement Z ± aψ, so the energy ½k|Z + aψ|² + ½k|Z − aψ|² gives K0 = diag(2k, 2k a²)
//! (the cross terms cancel), and likewise C = diag(2c, 2c a²).

use std::f64::consts::PI;

use super::ElementMatrices;
use crate::model::Coupling;

pub fn matrices(c: &Coupling) -> ElementMatrices {
    let m = c.density * PI * c.radius * c.radius * c.length;
    let id = m * (3.0 * c.radius * c.radius + c.length * c.length) / 12.0;
    let ip = m * c.radius * c.radius / 2.0;
    let mut e = ElementMatrices::rigid_body(m, id, ip);
    let a2 = (c.length / 2.0).powi(2);
    e.k0[(0, 0)] = 2.0 * c.k;
    e.k0[(1, 1)] = 2.0 * c.k * a2;
    e.c[(0, 0)] = 2.0 * c.c;
    e.c[(1, 1)] = 2.0 * c.c * a2;
    e
}
