//! Critical speeds straight from the Ω-dependent eigenproblem, without sweeping a speed range.
//!
//! Forward synchronous whirl Z = U e^{jΩt} in the fixed-frame equation
//! M Z̈ + (C − jΩG_f) Ż + (K0 + Ω²K_c) Z = 0 with C = 0 gives
//!
//! ```text
//! −Ω²M U + Ω²G_f U + (K0 + Ω²K_c) U = 0   ⇔   [K0 − Ω²(M − G_f − K_c)] U = 0,
//! ```
//!
//! a linear eigenproblem in μ = 1/Ω²: K0⁻¹(M − G_f − K_c) U = μ U. Every real μ > 0 is a forward
//! synchronous critical speed Ω = 1/√μ; a mode with μ ≤ 0 (a disk or plate whose gyroscopic
//! stiffening outruns the spin, I_p ≥ I_d) has none. Both K0 and A = M − G_f − K_c are real
//! symmetric and K0 is positive definite for a supported rotor, so the problem is solved as the
//! symmetric one L⁻¹AL⁻ᵀ y = μ y with K0 = LLᵀ (after the scaling q = S q̃, S = diag(1/√K0_ii),
//! which leaves μ unchanged): every μ is real, and none is lost to a spurious complex pair.
//!
//! Neglected: all damping — the bearings' and coupling's c, the ER damper's viscous c_ER and its
//! Coulomb force. Damping moves the damped frequencies (and so the Campbell crossings) by
//! O(ζ²) only, since for the undamped real mode the first-order eigenvalue change is real.
//! Friswell et al. 2010, §3.6; Lee 1993, ch. 4 (synchronous whirl). Theory in docs/theory.md §5.

use faer::{Mat, Side};

use crate::assembly::{Matrix, System};
use crate::numerics::eigen::EigenError;

/// A Cholesky pivot of the unit-diagonal K0 below this is a rigid-body mode (rounding level).
const SINGULAR_PIVOT: f64 = 1e-12;
/// μ below this × max|μ| are rounding noise (Ω above 10⁶ × the lowest critical speed).
const NOISE: f64 = 1e-12;

/// Forward synchronous critical speeds from the Ω-dependent eigenproblem (undamped): with
/// Z = U e^{jΩt} in the fixed frame, [K0 − Ω²(M − G_f − K_c)] U = 0, i.e. eigenvalues μ = 1/Ω² of
/// K0⁻¹(M − G_f − K_c) that are real and positive. Sorted ascending [rad/s]; at most `count`.
///
/// Errors: `StiffnessSingular` when K0 is singular (an unsupported rotor), `NoConvergence` when
/// the eigensolver fails.
pub fn forward_synchronous(system: &System, count: usize) -> Result<Vec<f64>, EigenError> {
    let n = system.len();
    if n == 0 || count == 0 {
        return Ok(Vec::new());
    }
    let (m, gf, kc) = (&system.m, &system.g, &system.kc);
    let (scale, l) = scaled_cholesky(&system.k0)?;
    let a = Mat::from_fn(n, n, |i, j| {
        let x = |i: usize, j: usize| m[(i, j)] - gf[(i, j)] - kc[(i, j)];
        0.5 * (x(i, j) + x(j, i)) * scale[i] * scale[j]
    });
    // X = L⁻¹A, then B = L⁻¹Xᵀ = L⁻¹AL⁻ᵀ (A symmetric).
    let mut x = a;
    l.as_ref().solve_lower_triangular_in_place(x.as_mut());
    let mut b = x.transpose().to_owned();
    l.as_ref().solve_lower_triangular_in_place(b.as_mut());
    let b = Mat::from_fn(n, n, |i, j| 0.5 * (b[(i, j)] + b[(j, i)]));
    let mu = b
        .self_adjoint_eigenvalues(Side::Lower)
        .map_err(|_| EigenError::NoConvergence)?;
    let largest = mu.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    let mut speeds: Vec<f64> = mu
        .into_iter()
        .filter(|&v| v > NOISE * largest)
        .map(|v| 1.0 / v.sqrt())
        .collect();
    speeds.sort_by(f64::total_cmp);
    speeds.truncate(count);
    Ok(speeds)
}

/// The scaling S = diag(1/√K0_ii) (1 where K0_ii ≤ 0) and the Cholesky factor L of S K0 S
/// (unit diagonal), or `StiffnessSingular` when K0 is not positive definite to rounding: a pivot
/// below `SINGULAR_PIVOT` is a rigid-body mode (a support softer than ~1e-12 of the shaft counts
/// as none). K0 is positive semi-definite by construction (tests/it/assembly.rs).
pub(crate) fn scaled_cholesky(k0: &Matrix) -> Result<(Vec<f64>, Mat<f64>), EigenError> {
    let n = k0.nrows();
    let scale: Vec<f64> = (0..n)
        .map(|i| if k0[(i, i)] > 0.0 { 1.0 / k0[(i, i)].sqrt() } else { 1.0 })
        .collect();
    let k = Mat::from_fn(n, n, |i, j| 0.5 * (k0[(i, j)] + k0[(j, i)]) * scale[i] * scale[j]);
    let llt = k.llt(Side::Lower).map_err(|_| EigenError::StiffnessSingular)?;
    let l = llt.L().to_owned();
    if (0..n).any(|i| l[(i, i)] * l[(i, i)] < SINGULAR_PIVOT) {
        return Err(EigenError::StiffnessSingular);
    }
    Ok((scale, l))
}
