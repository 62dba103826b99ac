//! Newton refinement of one eigenpair of the quadratic eigenproblem P(λ)φ = 0 with banded solves.
//!
//! The bordered Newton system with the normalisation cᵀφ = 1 (c = φ̄₀/|φ₀|², the starting
//! shape), [[P(λ), P′(λ)φ], [cᵀ, 0]] [δφ; δλ] = −[P(λ)φ; cᵀφ − 1] (P′ = 2λM + D), is solved by
//! block elimination through one band factor of P(λ): with x₁ = P⁻¹P′φ and x₂ = P⁻¹P(λ)φ,
//! δφ = −x₂ − x₁δλ and δλ = −(cᵀφ − 1 + cᵀx₂)/(cᵀx₁) (Ruhe, "Algorithms for the nonlinear
//! eigenvalue problem", *SIAM J. Numer. Anal.* 10, 1973; Golub & Van Loan, *Matrix Computations*,
//! §4.5 on bordered systems). Each step costs one O(n·b²) factor instead of a dense (n+1)³ LU.
//! P(λ) is nearly singular by design: the large parts of x₁ and x₂ lie along φ and cancel in δφ,
//! as in inverse iteration.

use faer::c64;

use super::modal::dot;
use super::operator::Operator;

/// ‖P(λ)φ‖ / Σ_t |c_t(λ)|‖X_tφ‖ (φ in band order): the backward error of the pair, relative to
/// the sizes of the terms that cancel in it.
pub fn relative_residual(op: &Operator, lambda: c64, phi: &[c64]) -> f64 {
    let (r, scale) = residual(op, lambda, phi);
    r.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt() / scale
}

/// P(λ)φ and the scale of [`relative_residual`].
fn residual(op: &Operator, lambda: c64, phi: &[c64]) -> (Vec<c64>, f64) {
    let mut products = Vec::new();
    op.pencil.products(phi, &mut products);
    let terms = op.pencil.terms();
    let t = terms.len();
    let coefficients: Vec<c64> = terms.iter().map(|x| x.coefficient(lambda, op.speed)).collect();
    let mut sizes = vec![0.0; t];
    let r: Vec<c64> = products
        .chunks_exact(t)
        .map(|row| {
            row.iter()
                .zip(&coefficients)
                .zip(sizes.iter_mut())
                .map(|((v, c), s)| {
                    *s += v.norm_sqr();
                    c * v
                })
                .sum()
        })
        .collect();
    let scale = sizes.iter().zip(&coefficients).map(|(s, c)| s.sqrt() * c.norm()).sum();
    (r, scale)
}

/// P′(λ)φ (band order).
fn derivative(op: &Operator, lambda: c64, phi: &[c64]) -> Vec<c64> {
    let mut products = Vec::new();
    op.pencil.products(phi, &mut products);
    let terms = op.pencil.terms();
    let d: Vec<c64> = terms.iter().map(|x| x.derivative(lambda, op.speed)).collect();
    products
        .chunks_exact(terms.len())
        .map(|row| row.iter().zip(&d).map(|(v, c)| c * v).sum())
        .collect()
}

/// λ and the unit-norm φ (DOF order) after Newton steps from (λ, φ) until the relative residual
/// is at round-off (none when it already is): stiff modes from the shift-inverted dense solver
/// are accurate only to ~1e-4, which the modal discretisation cannot use.
pub fn refine(op: &Operator, mut lambda: c64, shape: Vec<c64>) -> (c64, Vec<c64>) {
    let mut phi = op.to_band(&shape);
    let mut best = relative_residual(op, lambda, &phi);
    let norm2: f64 = phi.iter().map(|x| x.norm_sqr()).sum();
    let c: Vec<c64> = phi.iter().map(|x| x.conj() / norm2).collect();
    let mut lu = op.pencil.workspace();
    for _ in 0..MAX_STEPS {
        if best <= ACCURATE {
            break;
        }
        let (r, _) = residual(op, lambda, &phi);
        if op.pencil.factor(lambda, op.speed, &mut lu).is_err() {
            break; // λ is an eigenvalue to the last bit
        }
        let mut x1 = derivative(op, lambda, &phi);
        let mut x2 = r;
        lu.solve_in_place(&mut x1);
        lu.solve_in_place(&mut x2);
        let dl = -(dot(&c, &phi) - 1.0 + dot(&c, &x2)) / dot(&c, &x1);
        let next: Vec<c64> = phi.iter().zip(x1.iter().zip(&x2)).map(|(p, (a, b))| p - b - a * dl).collect();
        let next_lambda = lambda + dl;
        let got = relative_residual(op, next_lambda, &next);
        if !(got < best) {
            break;
        }
        (phi, lambda, best) = (next, next_lambda, got);
    }
    let norm = phi.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
    let phi: Vec<c64> = phi.into_iter().map(|x| x / norm).collect();
    (lambda, op.to_dofs(&phi))
}

/// Newton steps at most: each squares the error of the ~1e-4 starting shapes.
const MAX_STEPS: usize = 3;

/// A relative residual at round-off: no refinement needed.
const ACCURATE: f64 = 1e-13;
