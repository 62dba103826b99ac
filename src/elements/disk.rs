//! Rigid spinning disk on one shaft node, DOFs (Z, ψ): mass m on Z, diametral inertia I_d on ψ,
//! and the fixed-frame gyroscopic term I_p on ψ (Friswell et al., *Dynamics of Rotating Machines*,
//! 2010, §5.2; the complex-coordinate moment equation I_d ψ̈ − jΩ I_p ψ̇ = M is derived in
//! docs/theory.md). No Ω² term in the fixed frame.

use super::ElementMatrices;
use crate::model::Disk;

pub fn matrices(d: &Disk) -> ElementMatrices {
    ElementMatrices::rigid_body(d.mass, d.id, d.ip)
}
