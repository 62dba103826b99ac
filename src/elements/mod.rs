//! Finite elements, one per file. Each turns a checked model element into real symmetric matrices
//! over its local degrees of freedom, in the **fixed frame**:
//!
//! ```text
//! M q̈ + (C − jΩ G_f) q̇ + (K0 + Ω² K_c) q = F
//! ```
//!
//! with complex coordinates per shaft node, Z = Y + jZ and ψ = ∂Z/∂X (the slope), spin Ω > 0 about
//! +X, so forward whirl is Z ∝ e^{jωt} with ω > 0. Assembly scatters these into the system and
//! derives the paper's rotating-frame matrices (Eq. 7a) from them; `docs/theory.md` derives each.
//! Elements read the model only, never the syntax tree.

pub mod bearing;
pub mod coupling;
pub mod disk;
pub mod er_damper;
pub mod flexible_disk;
pub mod shaft;

use nalgebra::DMatrix;

/// The fixed-frame matrices of one element over its local DOFs (all real symmetric).
#[derive(Clone, Debug, PartialEq)]
pub struct ElementMatrices {
    /// Mass M.
    pub m: DMatrix<f64>,
    /// Non-rotating viscous damping C.
    pub c: DMatrix<f64>,
    /// Fixed-frame gyroscopic matrix G_f (enters as −jΩ G_f q̇).
    pub g: DMatrix<f64>,
    /// Stiffness K0.
    pub k0: DMatrix<f64>,
    /// Spin-softening / stiffening coefficient K_c (enters as Ω² K_c q).
    pub kc: DMatrix<f64>,
}

impl ElementMatrices {
    pub fn zeros(n: usize) -> ElementMatrices {
        let z = DMatrix::zeros(n, n);
        ElementMatrices {
            m: z.clone(),
            c: z.clone(),
            g: z.clone(),
            k0: z.clone(),
            kc: z,
        }
    }

    /// A rigid body on (Z, ψ): mass `m` on Z, diametral inertia `id` on ψ, spinning polar inertia
    /// `ip` in G_f (0 for a body that does not spin).
    pub fn rigid_body(m: f64, id: f64, ip: f64) -> ElementMatrices {
        let mut e = ElementMatrices::zeros(2);
        e.m[(0, 0)] = m;
        e.m[(1, 1)] = id;
        e.g[(1, 1)] = ip;
        e
    }
}
