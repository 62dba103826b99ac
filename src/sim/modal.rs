//! The modal decomposition the stepper integrates in: ẋ = A x with A = V Λ V⁻¹, x = [q; q̇].

use faer::linalg::solvers::Solve;
use faer::{c64, Mat};

use super::simulation::SimError;
use crate::assembly::FrameMatrices;
use crate::numerics::eigen::state_eigen;

/// The modal form ẋ = A x, A = V Λ V⁻¹.
#[derive(Clone, Debug)]
pub struct Modal {
    pub lambda: Vec<c64>,
    pub v: Mat<c64>,
    pub v_inv: Mat<c64>,
}

/// The modal decomposition of a symmetric system (all six matrices are complex symmetric, so
/// the first-order form B ẋ + A x = [F; 0] with B = [[D, M], [M, 0]], A = [[K, 0], [0, −M]] is a
/// symmetric pencil): the left eigenvectors are the transposes of the right ones u_k = [φ_k; λ_kφ_k],
/// so V⁻¹ has the rows u_kᵀB / a_k with a_k = u_kᵀBu_k = φ_kᵀ(D + 2λ_kM)φ_k (Foss, *J. Appl.
/// Mech.* 25, 1958; Veletsos & Ventura, *Earthq. Eng. Struct. Dyn.* 14, 1986). This avoids
/// inverting V, which is badly scaled (displacements beside velocities λφ of stiff modes); the
/// B-orthogonality of distinct modes, u_jᵀBu_k = 0, is checked instead.
pub fn modal(fm: &FrameMatrices, speed: f64) -> Result<Modal, SimError> {
    let n = fm.len();
    let (mut lambda, states) = state_eigen(fm, speed)?;
    let size = 2 * n;
    let (d, k) = fm.at_speed(speed);
    let m = Mat::from_fn(n, n, |i, j| c64::new(fm.m[(i, j)], 0.0));
    // Unit-norm shapes φ_k, refined, and their velocity halves λφ_k.
    let mut shape = Mat::from_fn(n, size, |i, k| states[(i, k)]);
    for (col, lam) in lambda.iter_mut().enumerate() {
        let phi: Vec<c64> = (0..n).map(|i| shape[(i, col)]).collect();
        let (l, phi) = refine(&m, &d, &k, *lam, phi);
        *lam = l;
        for (i, p) in phi.into_iter().enumerate() {
            shape[(i, col)] = p;
        }
    }
    let v = Mat::from_fn(size, size, |i, k| {
        if i < n {
            shape[(i, k)]
        } else {
            lambda[k] * shape[(i - n, k)]
        }
    });
    // u_kᵀB = [φᵀ(D + λM), φᵀM] (B symmetric).
    let dphi = &d * &shape;
    let mphi = &m * &shape;
    let left = Mat::from_fn(size, size, |k, i| {
        if i < n {
            dphi[(i, k)] + lambda[k] * mphi[(i, k)]
        } else {
            mphi[(i - n, k)]
        }
    });
    let gram = &left * &v;
    let a: Vec<c64> = (0..size).map(|k| gram[(k, k)]).collect();
    let mut residual = 0.0_f64;
    for j in 0..size {
        for k in 0..size {
            if j != k {
                residual = residual.max(gram[(j, k)].norm() / (a[j].norm() * a[k].norm()).sqrt());
            }
        }
    }
    if !residual.is_finite() || residual > 1e-6 || a.iter().any(|x| x.norm() == 0.0) {
        return Err(SimError::IllConditioned { residual });
    }
    let v_inv = Mat::from_fn(size, size, |k, i| left[(k, i)] / a[k]);
    Ok(Modal { lambda, v, v_inv })
}

/// Newton steps on the quadratic eigenproblem Q(λ)φ = (λ²M + λD + K)φ = 0 with the
/// normalisation cᵀφ = 1 (c = φ̄₀/|φ₀|², the starting shape): the bordered system
/// [[Q(λ), Q′(λ)φ], [cᵀ, 0]] [δφ; δλ] = −[Q(λ)φ; cᵀφ − 1], Q′ = 2λM + D. The shift-inverted
/// solver gives the low modes to full accuracy but the stiff (bearing) modes' shapes only to
/// ~1e-4, which the modal discretisation cannot use; two steps restore them. Returns λ and the
/// unit-norm shape.
fn refine(m: &Mat<c64>, d: &Mat<c64>, k: &Mat<c64>, mut lambda: c64, mut phi: Vec<c64>) -> (c64, Vec<c64>) {
    let n = phi.len();
    let norm2: f64 = phi.iter().map(|x| x.norm_sqr()).sum();
    let c: Vec<c64> = phi.iter().map(|x| x.conj() / norm2).collect();
    for _ in 0..REFINEMENT_STEPS {
        let q = Mat::from_fn(n, n, |i, j| {
            lambda * lambda * m[(i, j)] + lambda * d[(i, j)] + k[(i, j)]
        });
        let dq = Mat::from_fn(n, n, |i, j| lambda * 2.0 * m[(i, j)] + d[(i, j)]);
        let qphi: Vec<c64> = (0..n).map(|i| (0..n).map(|j| q[(i, j)] * phi[j]).sum()).collect();
        let dqphi: Vec<c64> = (0..n).map(|i| (0..n).map(|j| dq[(i, j)] * phi[j]).sum()).collect();
        let bordered = Mat::from_fn(n + 1, n + 1, |i, j| match (i < n, j < n) {
            (true, true) => q[(i, j)],
            (true, false) => dqphi[i],
            (false, true) => c[j],
            (false, false) => c64::new(0.0, 0.0),
        });
        let ctphi: c64 = c.iter().zip(&phi).map(|(a, b)| a * b).sum();
        let rhs = Mat::from_fn(
            n + 1,
            1,
            |i, _| if i < n { -qphi[i] } else { c64::new(1.0, 0.0) - ctphi },
        );
        let step = bordered.partial_piv_lu().solve(&rhs);
        if !step.norm_max().is_finite() {
            break;
        }
        for (i, p) in phi.iter_mut().enumerate() {
            *p += step[(i, 0)];
        }
        lambda += step[(n, 0)];
    }
    let norm = phi.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
    (lambda, phi.into_iter().map(|x| x / norm).collect())
}

/// Newton steps per eigenpair: each squares the error of the ~1e-4 starting shapes.
const REFINEMENT_STEPS: usize = 2;
