//! Eigenvalue problems of an assembled rotor.
//!
//! - Undamped, at rest: K0 φ = ω² M φ, solved as the symmetric problem L⁻¹K0L⁻ᵀ y = ω² y with
//!   M = LLᵀ (Cholesky), so the frequencies are as accurate as the symmetric solver.
//! - Complex, at a spin speed: the first-order pencil of M q̈ + D q̇ + K q = 0. Shift-invert form
//!   (design note: QZ on the raw pencil loses the lowest eigenvalues of a rotor with stiff
//!   bearings to ~1e-5): eigenvalues μ of A⁻¹ = [[−K⁻¹D, −K⁻¹M], [I, 0]] give λ = 1/μ.

use faer::linalg::solvers::Solve;
use faer::{c64, Mat, Side};

use crate::assembly::{FrameMatrices, Matrix, System};

#[derive(Clone, Debug, PartialEq)]
pub enum EigenError {
    /// M is not positive definite: some DOF carries no mass.
    MassNotPositiveDefinite,
    /// K(Ω) is singular: the rotor (at this speed) has a rigid-body mode.
    StiffnessSingular,
    /// The dense eigensolver did not converge.
    NoConvergence,
}

impl std::fmt::Display for EigenError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            EigenError::MassNotPositiveDefinite => "the mass matrix is not positive definite: give every DOF a mass",
            EigenError::StiffnessSingular => {
                "the stiffness matrix is singular: the rotor has a rigid-body mode (add a support)"
            }
            EigenError::NoConvergence => "the eigensolver did not converge",
        })
    }
}

/// Undamped natural frequencies ω [rad/s] of K φ = ω² M φ, ascending (negative ω² kept as
/// negative ω, so an unstable or rigid mode is visible rather than hidden).
pub fn undamped(m: &Matrix, k: &Matrix) -> Result<Vec<f64>, EigenError> {
    let n = m.nrows();
    let llt = m.llt(Side::Lower).map_err(|_| EigenError::MassNotPositiveDefinite)?;
    let l = llt.L();
    // X = L⁻¹ K, then A = L⁻¹ Xᵀ = L⁻¹ K L⁻ᵀ (K symmetric).
    let mut x = k.clone();
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut a = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(a.as_mut());
    let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let w2 = a
        .self_adjoint_eigenvalues(Side::Lower)
        .map_err(|_| EigenError::NoConvergence)?;
    Ok(w2.into_iter().map(|v| v.signum() * v.abs().sqrt()).collect())
}

/// Undamped natural frequencies of the rotor at rest [rad/s].
pub fn at_rest(system: &System) -> Result<Vec<f64>, EigenError> {
    undamped(&system.m, &system.k0)
}

/// All 2n eigenvalues λ of the frame's equations at spin speed Ω, sorted by imaginary part.
pub fn eigenvalues(fm: &FrameMatrices, omega: f64) -> Result<Vec<c64>, EigenError> {
    let n = fm.len();
    // Scale q = S q̃ with S = diag(1/√M_ii): the same eigenvalues, a unit mass diagonal, and far
    // better conditioning when translations (m) and slopes (rad) mix with stiff bearings.
    let scale: Vec<f64> = (0..n)
        .map(|i| 1.0 / fm.m[(i, i)].abs().sqrt().max(f64::MIN_POSITIVE))
        .collect();
    let scaled = |x: &Mat<c64>| Mat::from_fn(n, n, |i, j| x[(i, j)] * (scale[i] * scale[j]));
    let (d, k) = fm.at_speed(omega);
    let (d, k) = (scaled(&d), scaled(&k));
    let lu = k.partial_piv_lu();
    let kd = lu.solve(&d);
    let m = Mat::from_fn(n, n, |i, j| c64::new(fm.m[(i, j)] * scale[i] * scale[j], 0.0));
    let km = lu.solve(&m);
    if !(kd.norm_max().is_finite() && km.norm_max().is_finite()) {
        return Err(EigenError::StiffnessSingular);
    }
    let b = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => -kd[(i, j)],
        (true, false) => -km[(i, j - n)],
        (false, true) => c64::new(if i - n == j { 1.0 } else { 0.0 }, 0.0),
        (false, false) => c64::new(0.0, 0.0),
    });
    let mu = b.eigenvalues().map_err(|_| EigenError::NoConvergence)?;
    if mu.iter().any(|m| m.norm() == 0.0) {
        return Err(EigenError::StiffnessSingular);
    }
    let mut lambda: Vec<c64> = mu.into_iter().map(|m| c64::new(1.0, 0.0) / m).collect();
    lambda.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    Ok(lambda)
}
