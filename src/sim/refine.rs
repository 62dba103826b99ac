//! Refinement of one eigenpair of the quadratic eigenproblem P(λ)φ = 0 with banded solves:
//! inverse iteration at the solver's eigenvalue σ, φ ← P(σ)⁻¹P′(σ)φ (normalised), with the
//! eigenvalue from the two-sided Rayleigh functional, λ ← λ − φᵀP(λ)φ / φᵀP′(λ)φ — two-sided
//! with the transpose because P is complex symmetric, so its left eigenvectors are the right
//! ones (Ruhe, "Algorithms for the nonlinear eigenvalue problem", *SIAM J. Numer. Anal.* 10,
//! 1973; Schreiber, *Nonlinear eigenvalue problems: Newton-type methods and nonlinear Rayleigh
//! functionals*, 2008). The shift stays at σ, which the solver gives far more accurately than the
//! stiff modes' shapes: each step shrinks the error by |σ − λ_k|/|σ − λ_j| against the nearest
//! other eigenvalue λ_j, so the iterate cannot wander to a neighbour (as Rayleigh-quotient
//! iteration can, which then returns one mode twice), and one O(n·b²) band factor serves all the
//! steps — instead of a dense (n+1)³ LU of the bordered Newton system per step.

use faer::c64;

use super::modal::dot;
use super::operator::Operator;

/// ‖P(λ)φ‖ / Σ_t |c_t(λ)|‖X_tφ‖ (φ in band order): the backward error of the pair, relative to
/// the sizes of the terms that cancel in it.
pub fn relative_residual(op: &Operator, lambda: c64, phi: &[c64]) -> f64 {
    let (r, scale) = residual(op, lambda, phi);
    let size = r.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
    if size == 0.0 {
        0.0 // also where every term vanishes (λ = 0 of a free undamped mass)
    } else {
        size / scale
    }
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

/// λ and the unit-norm φ (DOF order) after inverse-iteration steps from (σ, φ) until the
/// relative residual is at round-off (none when it already is): stiff modes from the
/// shift-inverted dense solver are accurate only to ~1e-4, which the modal discretisation cannot
/// use.
pub fn refine(op: &Operator, sigma: c64, shape: Vec<c64>) -> (c64, Vec<c64>) {
    let mut phi = op.to_band(&shape);
    let mut lambda = sigma;
    let mut best = relative_residual(op, lambda, &phi);
    let mut lu = op.pencil.workspace();
    if best <= ACCURATE || op.pencil.factor(sigma, op.speed, &mut lu).is_err() {
        return (lambda, shape); // accurate already, or σ an eigenvalue to the last bit
    }
    for _ in 0..MAX_STEPS {
        let mut next = derivative(op, sigma, &phi);
        lu.solve_in_place(&mut next);
        let norm = next.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            break;
        }
        next.iter_mut().for_each(|x| *x /= norm);
        let mut next_lambda = sigma;
        for _ in 0..FUNCTIONAL_STEPS {
            let (r, _) = residual(op, next_lambda, &next);
            next_lambda -= dot(&next, &r) / dot(&next, &derivative(op, next_lambda, &next));
        }
        let got = relative_residual(op, next_lambda, &next);
        if got.is_nan() || got >= best {
            break;
        }
        (phi, lambda, best) = (next, next_lambda, got);
        if best <= ACCURATE {
            break;
        }
    }
    let norm = phi.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
    let phi: Vec<c64> = phi.into_iter().map(|x| x / norm).collect();
    (lambda, op.to_dofs(&phi))
}

/// Newton steps on the Rayleigh functional per iterate (quadratic: two reach round-off from the
/// solver's σ).
const FUNCTIONAL_STEPS: usize = 2;

/// Inverse-iteration steps at most.
const MAX_STEPS: usize = 4;

/// A relative residual at round-off: no refinement needed.
const ACCURATE: f64 = 1e-13;
