//! Eigenvalue problems of an assembled rotor.
//!
//! - Undamped, at rest: K0 φ = ω² M φ, solved as the symmetric problem L⁻¹K0L⁻ᵀ y = ω² y with
//!   M = LLᵀ (Cholesky), so the frequencies are as accurate as the symmetric solver.
//! - Complex, at a spin speed: the first-order pencil of M q̈ + D q̇ + K q = 0. Shift-invert form
//!   (design note: QZ on the raw pencil loses the lowest eigenvalues of a rotor with stiff
//!   bearings to ~1e-5): eigenvalues μ of A⁻¹ = [[−K⁻¹D, −K⁻¹M], [I, 0]] give λ = 1/μ.

use faer::linalg::solvers::Solve;
use faer::{c64, Mat, Side};

use crate::assembly::{FrameMatrices, System};

#[derive(Clone, Debug, PartialEq)]
pub enum EigenError {
    /// M is not positive definite: some DOF carries no mass.
    MassNotPositiveDefinite,
    /// K(Ω) is singular: the rotor (at this speed) has a rigid-body mode.
    StiffnessSingular,
    /// K(Ω) is numerically singular at a speed: a rigid-body motion of the rotor meets no
    /// stiffness (no support, one support, or supports with k = 0).
    Unsupported { motion: FreeMotion, speed_rad_s: f64 },
    /// The dense eigensolver did not converge.
    NoConvergence,
    /// The Krylov eigensolver had not converged every wanted eigenpair after its restarts.
    PartialNoConvergence {
        wanted: usize,
        converged: usize,
        restarts: usize,
    },
    /// A computed eigenpair fails its direct residual check ‖P(λ)v‖ / (Σ|a_X|‖X‖ ‖v‖).
    Inaccurate { lambda: c64, backward_error: f64 },
    /// Spectrum slicing (`numerics::slicing`) found `found` eigenvalues inside |λ| < `radius`
    /// where the argument principle counts `counted`.
    Uncounted { found: usize, counted: usize, radius: f64 },
    /// More than `most` eigenvalues lie within |λ| ≤ `radius` (the caller's memory plan).
    TooMany { most: usize, radius: f64 },
    /// The Krylov basis of `bytes` could not be allocated (the machine, or a limit below the
    /// studies' budget, had not that much memory left).
    OutOfMemory { bytes: f64 },
}

/// The rigid-body motion that a singular stiffness leaves free.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FreeMotion {
    Translation,
    Tilt,
    TranslationAndTilt,
}

impl std::fmt::Display for FreeMotion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FreeMotion::Translation => "lateral translation",
            FreeMotion::Tilt => "tilt (a rotation about a support)",
            FreeMotion::TranslationAndTilt => "lateral translation and tilt",
        })
    }
}

impl std::fmt::Display for EigenError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EigenError::MassNotPositiveDefinite => {
                f.write_str("the mass matrix is not positive definite: give every DOF a mass")
            }
            EigenError::StiffnessSingular => {
                f.write_str("the stiffness matrix is singular: the rotor has a rigid-body mode (add a support)")
            }
            EigenError::Unsupported { motion, speed_rad_s } => {
                write!(
                    f,
                    "the rotor is not supported at {} rpm: its {motion} meets no stiffness (K(Ω) is singular); \
                     add a bearing, or give the bearings a stiffness k > 0 (two supports hold translation and tilt)",
                    crate::number::sig(speed_rad_s * 60.0 / std::f64::consts::TAU, 6)
                )?;
                if *speed_rad_s > 0.0 {
                    // K(Ω) = K0 + Ω² K_c: far above the working speeds the speed term, whose rigid-body
                    // parts cancel only to rounding, swamps the supports (the rig: between 10⁸ and
                    // 10¹² rpm).
                    f.write_str(
                        "; if the rotor is supported at lower speeds, this speed is beyond what rotor resolves: \
                         K(Ω) = K0 + Ω² K_c is singular to rounding once Ω² K_c (centrifugal stiffening, the \
                         flexible disks' spin softening) outweighs the supports' stiffness about 10¹² times, so \
                         use a lower speed",
                    )?;
                }
                Ok(())
            }
            EigenError::NoConvergence => f.write_str("the eigensolver did not converge"),
            EigenError::OutOfMemory { bytes } => write!(
                f,
                "the eigensolver could not allocate its Krylov basis ({} GiB): the memory left to rotor is \
                 less than its plan; mesh the rotor coarser or ask for fewer modes (`count`), or free memory",
                crate::number::sig(bytes / 1_073_741_824.0, 3)
            ),
            EigenError::PartialNoConvergence {
                wanted,
                converged,
                restarts,
            } => write!(
                f,
                "the Krylov eigensolver converged {converged} of the {wanted} eigenpairs wanted in {restarts} restarts: \
                 ask for fewer modes (`count`), or check the model for near-repeated eigenvalues"
            ),
            EigenError::TooMany { most, radius } => write!(
                f,
                "more than {most} eigenvalues lie within |λ| ≤ {radius:.4e} 1/s, more than the eigensolver was \
                 planned for: mesh coarser"
            ),
            EigenError::Uncounted { found, counted, radius } => write!(
                f,
                "the partial eigensolver found {found} of the {counted} eigenvalues with |λ| < {radius:.4e} 1/s \
                 (counted by the argument principle): the model has (nearly) repeated eigenvalues that its Krylov runs \
                 cannot separate, such as identical decoupled parts; couple or perturb the parts slightly, or mesh \
                 coarser so that the dense solver is used"
            ),
            EigenError::Inaccurate { lambda, backward_error } => write!(
                f,
                "an eigenpair (λ = {:.6e} {:+.6e}j 1/s) fails its residual check (backward error {:.2e}): the model is too \
                 ill-conditioned; look for stiffness or mass values many decades apart",
                lambda.re, lambda.im, backward_error
            ),
        }
    }
}

/// Undamped modes of K φ = ω² M φ: the eigenvalues ω² ascending and the M-orthonormal shapes φ
/// (columns), from the symmetric problem L⁻¹KL⁻ᵀ u = ω² u with M = LLᵀ and φ = L⁻ᵀu.
pub fn undamped_modes(m: &Mat<f64>, k: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>), EigenError> {
    let n = m.nrows();
    let llt = m.llt(Side::Lower).map_err(|_| EigenError::MassNotPositiveDefinite)?;
    let l = llt.L();
    // X = L⁻¹ K, then A = L⁻¹ Xᵀ = L⁻¹ K L⁻ᵀ (K symmetric).
    let mut x = k.clone();
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut a = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(a.as_mut());
    let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let evd = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| EigenError::NoConvergence)?;
    let mut shapes = evd.U().to_owned();
    l.transpose().solve_upper_triangular_in_place(shapes.as_mut());
    Ok(((0..n).map(|i| evd.S()[i]).collect(), shapes))
}

/// Undamped natural frequencies ω [rad/s] of K φ = ω² M φ, ascending (negative ω² kept as
/// negative ω, so an unstable or rigid mode is visible rather than hidden).
pub fn undamped(m: &Mat<f64>, k: &Mat<f64>) -> Result<Vec<f64>, EigenError> {
    let (w2, _) = undamped_modes(m, k)?;
    Ok(w2.into_iter().map(|v| v.signum() * v.abs().sqrt()).collect())
}

/// Undamped natural frequencies of the rotor at rest [rad/s].
pub fn at_rest(system: &System) -> Result<Vec<f64>, EigenError> {
    undamped(&system.m.to_dense(), &system.k0.to_dense())
}

/// An eigenvalue and its mode shape (the displacement part of the state vector, normalised to
/// unit Euclidean norm with its largest entry real and positive).
#[derive(Clone, Debug)]
pub struct EigenPair {
    pub lambda: c64,
    pub shape: Vec<c64>,
}

/// All 2n eigenvalues λ of the frame's equations at spin speed Ω, sorted by imaginary part.
pub fn eigenvalues(fm: &FrameMatrices, omega: f64) -> Result<Vec<c64>, EigenError> {
    let b = shift_inverted(fm, omega)?;
    let mu = b.matrix.eigenvalues().map_err(|_| EigenError::NoConvergence)?;
    let mut lambda = b.lambdas(&mu)?;
    lambda.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    Ok(lambda)
}

/// All 2n eigenpairs at spin speed Ω, sorted by imaginary part of λ.
pub fn eigenpairs(fm: &FrameMatrices, omega: f64) -> Result<Vec<EigenPair>, EigenError> {
    let n = fm.len();
    let (lambda, states) = state_eigen(fm, omega)?;
    let mut pairs: Vec<EigenPair> = lambda
        .into_iter()
        .enumerate()
        .map(|(k, lambda)| EigenPair {
            lambda,
            shape: normalised((0..n).map(|i| states[(i, k)]).collect()),
        })
        .collect();
    by_im_then_re(&mut pairs);
    Ok(pairs)
}

/// Ascending Im λ, then Re λ: the one deterministic order of the dense solvers' pairs.
fn by_im_then_re(pairs: &mut [EigenPair]) {
    pairs.sort_by(|a, b| {
        a.lambda
            .im
            .total_cmp(&b.lambda.im)
            .then(a.lambda.re.total_cmp(&b.lambda.re))
    });
}

/// Unit norm, largest entry real positive (so shapes compare and print the same everywhere).
pub(crate) fn normalised(mut v: Vec<c64>) -> Vec<c64> {
    let norm = v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
    let Some(big) = v.iter().copied().max_by(|a, b| a.norm().total_cmp(&b.norm())) else {
        return v;
    };
    if norm == 0.0 || big.norm() == 0.0 {
        return v;
    }
    let phase = big.conj() / (big.norm() * norm);
    for x in &mut v {
        *x *= phase;
    }
    v
}

/// A⁻¹ of the scaled problem, and the scaling S (q = S q̃).
struct ShiftInverted {
    matrix: Mat<c64>,
    scale: Vec<f64>,
    sigma: f64,
}

impl ShiftInverted {
    /// λ = σ + 1/μ.
    fn lambdas(&self, mu: &[c64]) -> Result<Vec<c64>, EigenError> {
        if mu.iter().any(|m| m.norm() == 0.0) {
            return Err(EigenError::StiffnessSingular);
        }
        Ok(mu
            .iter()
            .map(|m| c64::new(self.sigma, 0.0) + c64::new(1.0, 0.0) / m)
            .collect())
    }
}

/// Whether K(Ω) is numerically singular, judged unscaled (the scaling by 1/√M_ii would make a
/// light DOF look like a null one): its LU's smallest pivot against the largest, since a
/// rigid-body mode leaves a pivot of round-off size rather than exactly zero.
fn singular(k: &Mat<c64>) -> bool {
    let lu = k.partial_piv_lu();
    let u = lu.U();
    let pivots: Vec<f64> = (0..k.nrows()).map(|i| u[(i, i)].norm()).collect();
    let big = pivots.iter().copied().fold(0.0, f64::max);
    let small = pivots.iter().copied().fold(f64::INFINITY, f64::min);
    small.is_nan() || small <= 1e-13 * big
}

/// A⁻¹ at σ = 0; when K(Ω) is singular (a rotor without support has rigid-body modes at λ = 0),
/// (A − σI)⁻¹ at the small negative shift σ = −1 s⁻¹ instead, whose eigenvalues are 1/(λ − σ).
fn shift_inverted(fm: &FrameMatrices, omega: f64) -> Result<ShiftInverted, EigenError> {
    match shift_inverted_at(fm, omega, 0.0) {
        Err(EigenError::StiffnessSingular) => shift_inverted_at(fm, omega, RIGID_BODY_SHIFT),
        other => other,
    }
}

/// The shift used when the rotor has rigid-body modes [1/s]: far below any elastic mode of a
/// rotor, and on the stable side of the imaginary axis.
const RIGID_BODY_SHIFT: f64 = -1.0;

/// (A − σI)⁻¹ = [[−P⁻¹(D + σM), −P⁻¹M], [I − σP⁻¹(D + σM), −σP⁻¹M]] with P = K + σD + σ²M,
/// for the scaled problem (q = S q̃, S = diag(1/√M_ii)).
fn shift_inverted_at(fm: &FrameMatrices, omega: f64, sigma: f64) -> Result<ShiftInverted, EigenError> {
    let (d, k) = fm.at_speed(omega);
    shift_inverted_dense(&fm.m.to_dense(), &d, &k, sigma)
}

/// `shift_inverted_at` for dense M, D and K (the general, conjugate-coupled systems of
/// docs/theory.md §4.6 have complex D and K that no `FrameMatrices` holds).
fn shift_inverted_dense(m: &Mat<f64>, d: &Mat<c64>, k: &Mat<c64>, sigma: f64) -> Result<ShiftInverted, EigenError> {
    let n = m.nrows();
    // Scale q = S q̃ with S = diag(1/√M_ii): the same eigenvalues, a unit mass diagonal, and far
    // better conditioning when translations (m) and slopes (rad) mix with stiff bearings.
    let scale: Vec<f64> = (0..n)
        .map(|i| 1.0 / m[(i, i)].abs().sqrt().max(f64::MIN_POSITIVE))
        .collect();
    let scaled = |x: &Mat<c64>| Mat::from_fn(n, n, |i, j| x[(i, j)] * (scale[i] * scale[j]));
    let (ds, ks) = (scaled(d), scaled(k));
    let m = Mat::from_fn(n, n, |i, j| c64::new(m[(i, j)] * scale[i] * scale[j], 0.0));
    let s = c64::new(sigma, 0.0);
    let p = Mat::from_fn(n, n, |i, j| ks[(i, j)] + s * ds[(i, j)] + s * s * m[(i, j)]);
    let dm = Mat::from_fn(n, n, |i, j| ds[(i, j)] + s * m[(i, j)]);
    let lu = p.partial_piv_lu();
    let (pd, pm) = (lu.solve(&dm), lu.solve(&m));
    if !(pd.norm_max().is_finite() && pm.norm_max().is_finite()) || (sigma == 0.0 && singular(k)) {
        return Err(EigenError::StiffnessSingular);
    }
    let matrix = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => -pd[(i, j)],
        (true, false) => -pm[(i, j - n)],
        (false, true) => c64::new(if i - n == j { 1.0 } else { 0.0 }, 0.0) - s * pd[(i - n, j)],
        (false, false) => -s * pm[(i - n, j - n)],
    });
    Ok(ShiftInverted { matrix, scale, sigma })
}

/// All 2n eigenpairs of λ²M + λD + K for dense M, D, K (a general system's, at one speed),
/// from the same scaled shift-inverted problem as [`eigenpairs`], sorted by Im λ.
pub fn eigenpairs_dense(m: &Mat<f64>, d: &Mat<c64>, k: &Mat<c64>) -> Result<Vec<EigenPair>, EigenError> {
    let n = m.nrows();
    let b = match shift_inverted_dense(m, d, k, 0.0) {
        Err(EigenError::StiffnessSingular) => shift_inverted_dense(m, d, k, RIGID_BODY_SHIFT),
        other => other,
    }?;
    let evd = b.matrix.eigen().map_err(|_| EigenError::NoConvergence)?;
    let mu: Vec<c64> = (0..2 * n).map(|i| evd.S()[i]).collect();
    let lambda = b.lambdas(&mu)?;
    let u = evd.U();
    let mut pairs: Vec<EigenPair> = lambda
        .into_iter()
        .enumerate()
        .map(|(c, lambda)| EigenPair {
            lambda,
            shape: normalised((0..n).map(|i| u[(i, c)] * b.scale[i]).collect()),
        })
        .collect();
    by_im_then_re(&mut pairs);
    Ok(pairs)
}

/// The eigenvalues λ and the full state eigenvectors (columns of V, x = [q; q̇], unscaled) of
/// ẋ = A x at spin speed Ω, from the same shift-inverted scaled problem as [`eigenpairs`] (so
/// the lowest eigenvalues keep their accuracy next to stiff bearing modes). For the simulation's
/// modal discretisation, which needs V and V⁻¹.
pub fn state_eigen(fm: &FrameMatrices, omega: f64) -> Result<(Vec<c64>, Mat<c64>), EigenError> {
    let n = fm.len();
    let b = shift_inverted(fm, omega)?;
    let evd = b.matrix.eigen().map_err(|_| EigenError::NoConvergence)?;
    let mu: Vec<c64> = (0..2 * n).map(|i| evd.S()[i]).collect();
    let lambda = b.lambdas(&mu)?;
    let u = evd.U();
    Ok((lambda, Mat::from_fn(2 * n, 2 * n, |i, k| u[(i, k)] * b.scale[i % n])))
}
