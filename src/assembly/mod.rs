//! Assembly: the checked rotor's elements scattered into the global matrices, in the fixed frame
//! (`System`), and the paper's two forms of the equations of motion derived from them:
//!
//! ```text
//! rotating frame, Eq. (7a):  M z̈ + (C + jΩG) ż + (K0 + jΩK1 + Ω²K2) z = Q
//! fixed frame,    Eq. (7b):  M Z̈ + {C + jΩ(G − 2M)} Ż + {K0 + jΩ(K1 − C) + Ω²(K2 − M + G)} Z = e^{jΩt} Q
//! ```
//!
//! With the elements' fixed-frame form M q̈ + (C − jΩG_f) q̇ + (K0 + Ω²K_c) q = F, substituting
//! Z = e^{jΩt} z gives G = 2M − G_f, K1 = C (all damping is non-rotating) and K2 = K_c − M + G_f.
//! Sign convention: spin Ω > 0 about +X; Z = Y + jZ ∝ e^{λt} in the fixed frame; forward whirl
//! ⇔ Im λ > 0; rotating-frame eigenvalues are λ_fixed − jΩ.

mod dofs;
mod frame;
mod general;
mod sparse;
mod system;

pub use dofs::{z_index, Dof, DofKind};
pub use frame::{Frame, FrameMatrices};
pub use general::{assemble_general, coefficients, GeneralMatrices, GeneralSystem};
pub use sparse::SparseMatrix;
pub use system::{assemble, Matrix, System};
