//! The few eigenpairs of the quadratic pencil P(λ) = λ²M + λD + K (D = C + jΩG, K = K0 + jΩK1 +
//! Ω²K2) nearest a shift σ, from the banded `Pencil`: shift-invert Krylov–Schur iteration, one
//! band solve per step, instead of diagonalising the dense 2n × 2n state matrix.
//!
//! Operator: with the first-order form A = [[0, I], [−M⁻¹K, −M⁻¹D]] of x = [q; q̇], the
//! shift-inverted y = (A − σI)⁻¹x is, without forming A or M⁻¹,
//!
//! ```text
//! y₁ = −P(σ)⁻¹ [M x₂ + (D + σM) x₁],   y₂ = x₁ + σ y₁
//! ```
//!
//! (substitute into (A − σI)y = x). Its eigenvalues μ = 1/(λ − σ) are largest for the λ nearest
//! σ, and the Krylov iteration finds those first. The model is scaled first, q = S q̃ with
//! S = diag(1/√M_ii), as the dense solver does: SI rotor matrices span ~20 decades between
//! translations and slopes, and both the pivoting of the band LU and the Arnoldi inner product
//! need commensurate coordinates.
//!
//! Iteration: Krylov–Schur (G. W. Stewart, "A Krylov–Schur algorithm for large eigenproblems",
//! *SIAM J. Matrix Anal. Appl.* 23 (2001) 601–614). An Arnoldi decomposition AV = VH + v bᵀ of
//! m vectors (classical Gram–Schmidt, twice: full reorthogonalisation) is restarted by keeping
//! the span of the wanted Ritz vectors: with H Y = Y Θ (Y the wanted eigenvectors of the small
//! H, orthonormalised Y = QR), V ← VQ, H ← QᴴHQ, bᵀ ← bᵀQ is again a Krylov decomposition — the
//! invariant subspace of H that Stewart's reordered Schur form spans, reached through the
//! eigenvectors instead. A Ritz pair (θ, Vy) has operator residual |bᵀy| and is converged when
//! that is below `RITZ_TOLERANCE`·|θ|. At most `MAX_RESTARTS` restarts, then
//! `PartialNoConvergence`.
//!
//! Check: every returned pair's backward error η = ‖P(λ)q‖ / ((Σ_X |a_X(λ)| ‖X‖) ‖q‖) (a_X the
//! factor of matrix X in P(λ), ∞-norms; F. Tisseur, "Backward error and condition of
//! polynomial eigenvalue problems", *Linear Algebra Appl.* 309 (2000)) is computed directly on
//! the band. Every dense pair, and a Krylov pair above `backward_tolerance(n)`, is polished by
//! residual inverse iteration on the band (`continuation`, which converges to rounding from so
//! close a start) and checked again; still above it, it is an `Inaccurate` error. Most converged Krylov pairs pass as they are (their Ritz residual is at rounding),
//! which spares a band factor and several solves per pair — and at 10⁴ elements the polish
//! would move λ by ~2e-7 relative without improving it: the lowest eigenvalues of so fine a
//! mesh are conditioned only to ~1e-6 (they move by 5e-7 between shifts σ = 0, −5 and 95j),
//! both answers within it.
//!
//! Small models (n ≤ `DENSE_LIMIT` DOFs) are solved densely (`eigen::eigenpairs`, all 2n pairs
//! of the same scaled shift-inverted problem); the choice is by size only and both give the same
//! pairs (checked the same way; tests/it/partial_eigen.rs compares both sides).
//!
//! Cost per Krylov step: one band solve, two complex band products (M and D = C + jΩG, each
//! formed once: `Pencil::combined`) and the Gram–Schmidt against the basis (one matrix; the
//! restarts are matrix products on it), which dominates at large n: O(2n·m) per step.
//!
//! Support: P(σ) is factored with a relative pivot threshold; a numerically singular K(Ω) (σ at
//! a rigid-body eigenvalue 0) is the error `Unsupported`, naming the free motion from the null
//! space: its dimension (the count of zero pivots) and, for one null vector, whether its slopes
//! vanish (a translation) or not (a tilt). The DOFs come in pairs — a displacement, then its
//! slope (`assembly::dofs`) — which is how slopes are told from displacements.

use faer::linalg::matmul::matmul;
use faer::{c64, Accum, Mat, MatMut, MatRef, Par};

use super::banded::BandLu;
use super::continuation::{eigenpair_near, Start};
use super::eigen::{self, normalised, EigenError, EigenPair, FreeMotion};
use super::pencil::{CombinedBand, Pencil, Term};
use crate::assembly::{Frame, FrameMatrices};

/// At or below this many DOFs the dense solver is used: a 2n × 2n eigen-decomposition of at
/// most 120 × 120 takes milliseconds, and the shipped models (n ≤ 36) keep the dense path their
/// outputs were checked on. Chosen, not measured as a crossover.
pub const DENSE_LIMIT: usize = 60;
/// A Ritz pair is converged when its operator residual is below this × |θ|.
const RITZ_TOLERANCE: f64 = 1e-13;
/// The largest accepted backward error of a returned (polished) eigenpair on a small model:
/// rounding is ~1e-17 (the unpolished dense pairs of the shipped models reach 2e-9, the Krylov
/// ones 3e-10).
pub const BACKWARD_TOLERANCE: f64 = 1e-12;

/// The accepted backward error for n DOFs: `BACKWARD_TOLERANCE`, or 10·n·ε where that is larger —
/// the backward error of the band LU the polish solves with grows as γ_n ≈ nε (N. J. Higham,
/// *Accuracy and Stability of Numerical Algorithms*, 2nd ed., SIAM 2002, Thm 9.3), and a
/// 10,000-element shaft (n = 20,002) leaves 1.1e-11.
pub fn backward_tolerance(n: usize) -> f64 {
    BACKWARD_TOLERANCE.max(10.0 * n as f64 * f64::EPSILON)
}
/// Restarts before giving up.
const MAX_RESTARTS: usize = 200;
/// Eigenpairs computed beyond the wanted ones, so that the wanted set's edge is not decided by
/// the least converged Ritz values.
const EXTRA: usize = 4;
/// A pivot of the mass-scaled P(σ) below this × its column's largest entry is zero: a rigid-body
/// eigenvalue at σ (exactly singular matrices leave pivots of 1e-16..1e-14 relative, the
/// softest support of a shipped or benchmark model ~1e-9: `tests/it/partial_eigen.rs`).
pub const SINGULAR_PIVOT: f64 = 1e-12;
/// A polishing step that moves λ by more than this (relative) has left the pair: not taken.
const POLISH_MOVE: f64 = 1e-6;
/// The larger move a `Polisher` (the slicing's) accepts where the shape stays the same.
pub const SLICE_POLISH_MOVE: f64 = 1e-4;
/// |φᴴφ′| of unit shapes at least this: the polish kept the pair's shape.
const SAME_SHAPE: f64 = 0.99;
/// |λ − σ| within this (relative) are equal when ordering: the tie is broken by Im λ, larger first.
const TIE: f64 = 1e-9;

/// The `count` eigenpairs of P(λ) at spin speed Ω of least |λ|, ascending (λ in the pencil's
/// frame; shapes in DOF order, unit norm, largest entry real positive).
pub fn lowest_eigenpairs(pencil: &Pencil, omega: f64, count: usize) -> Result<Vec<EigenPair>, EigenError> {
    eigenpairs_near(pencil, omega, c64::new(0.0, 0.0), count)
}

/// Every eigenpair with |λ| ≤ `bound` (ascending |λ|): the number asked for grows (doubling)
/// until one beyond the bound is found.
pub fn eigenpairs_within(pencil: &Pencil, omega: f64, bound: f64) -> Result<Vec<EigenPair>, EigenError> {
    let all = 2 * pencil.len();
    let mut count = 8.min(all);
    loop {
        let mut pairs = lowest_eigenpairs(pencil, omega, count)?;
        if count >= all || pairs.last().is_some_and(|p| p.lambda.norm() > bound) {
            pairs.retain(|p| p.lambda.norm() <= bound);
            return Ok(pairs);
        }
        count = (2 * count).min(all);
    }
}

/// The `count` eigenpairs of P(λ) at Ω of least |λ − σ|, ascending (ties: larger Im λ first).
/// Errors: `Unsupported` when P(σ) is numerically singular (for σ = 0: K(Ω), a rigid-body mode),
/// `MassNotPositiveDefinite` for a DOF without mass, `PartialNoConvergence`, `Inaccurate`.
pub fn eigenpairs_near(pencil: &Pencil, omega: f64, sigma: c64, count: usize) -> Result<Vec<EigenPair>, EigenError> {
    eigenpairs_near_by(pencil, omega, sigma, count, 0, Method::Auto)
}

/// Which solver `eigenpairs_near_by` uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Dense at or below `DENSE_LIMIT` DOFs (or where the Krylov space would be the whole
    /// space), Krylov–Schur above.
    Auto,
    /// Krylov–Schur wherever its space is smaller than the whole (for the tests of both sides).
    Krylov,
}

/// `eigenpairs_near` with the solver chosen, and up to `optional` more pairs after the `count`
/// required: those are returned only up to the first that fails its residual check (which is
/// then no error) — candidates for matching, where a far eigenvalue that the dense solver of a
/// small, stiff model cannot resolve (a massless DOF on a 1e14 N/m bearing) must not stop the
/// analysis.
pub fn eigenpairs_near_by(
    pencil: &Pencil,
    omega: f64,
    sigma: c64,
    count: usize,
    optional: usize,
    method: Method,
) -> Result<Vec<EigenPair>, EigenError> {
    let n = pencil.len();
    let total = (count + optional).min(2 * n);
    let count = count.min(2 * n);
    if total == 0 {
        return Ok(Vec::new());
    }
    let (scaled, lu) = factored(pencil, omega, sigma)?;
    let wanted = (total + EXTRA).min(2 * n);
    let small = method == Method::Auto && n <= DENSE_LIMIT;
    let (mut pairs, moves, krylov) = nearest(&scaled, &lu, omega, sigma, wanted, small, START)?;
    pairs.truncate(total);
    let mut polish_lu = scaled.pencil.workspace();
    let mut out = Vec::with_capacity(total);
    for (i, (p, allowed)) in pairs.into_iter().zip(moves).enumerate() {
        let (p, eta) = accurate(&scaled, &mut polish_lu, omega, p, krylov, allowed);
        if eta.is_nan() || eta > backward_tolerance(n) {
            if i >= count {
                break;
            }
            return Err(EigenError::Inaccurate {
                lambda: p.lambda,
                backward_error: eta,
            });
        }
        out.push(EigenPair {
            lambda: p.lambda,
            shape: scaled.unscaled_shape(pencil, &p.shape),
        });
    }
    Ok(out)
}

/// How far (relative) the polish may move each of `pairs`' eigenvalues: up to half the distance
/// to the nearest other eigenvalue found — closer to a neighbour than to its start, a polish
/// may have converged to that neighbour — and at least `POLISH_MOVE`. From Krylov–Schur, which
/// finds only the eigenvalues nearest σ (a neighbour beyond them is unknown), at most
/// `SLICE_POLISH_MOVE`; from the dense solver, which finds all 2n, no more bound is needed. The
/// dense pairs of a small model are off by more the larger |λ| (shift-inverted at σ, its
/// rounding is relative to 1/|λ_min|): on the shipped rig the backward error before polishing
/// grows to 1.3e-6 and the 51st of 72 pairs moves by over 1e-6 to reach rounding; on the rig
/// meshed four times finer, to 2.8e-4 with moves over 1e-4 — each far from any neighbour.
fn polish_moves(pairs: &[EigenPair], complete: bool) -> Vec<f64> {
    let most = if complete { f64::INFINITY } else { SLICE_POLISH_MOVE };
    pairs
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let gap = pairs
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, q)| (q.lambda - p.lambda).norm())
                .fold(f64::INFINITY, f64::min);
            (0.5 * gap / p.lambda.norm()).min(most).max(POLISH_MOVE)
        })
        .collect()
}

/// The mass-scaled pencil and its factor at σ; a numerically singular P(σ) is `Unsupported`,
/// naming the free motion.
fn factored(pencil: &Pencil, omega: f64, sigma: c64) -> Result<(Scaled, BandLu), EigenError> {
    let scaled = Scaled::new(pencil)?;
    let mut lu = scaled.pencil.workspace();
    if scaled
        .pencil
        .factor_with_threshold(sigma, omega, &mut lu, SINGULAR_PIVOT)
        .is_err()
    {
        return Err(EigenError::Unsupported {
            motion: free_motion(&scaled, omega, sigma),
            speed_rad_s: omega,
        });
    }
    Ok((scaled, lu))
}

/// The `wanted` eigenpairs of least |λ − σ| of the scaled pencil, ascending, unpolished: by
/// Krylov–Schur from start `seed`, or densely when `small` or when the Krylov space would be
/// the whole; how far a polish may move each (`polish_moves`, judged on every pair found); and
/// whether they came from Krylov–Schur.
fn nearest(
    scaled: &Scaled,
    lu: &BandLu,
    omega: f64,
    sigma: c64,
    wanted: usize,
    small: bool,
    seed: u64,
) -> Result<(Vec<EigenPair>, Vec<f64>, bool), EigenError> {
    let krylov = !small && krylov_size(wanted) < 2 * scaled.pencil.len();
    let pairs = if krylov {
        Operator::new(&scaled.pencil, lu, omega, sigma).eigenpairs(wanted, seed)?
    } else {
        dense(scaled, omega)?
    };
    let mut pairs = ordered(pairs, sigma);
    let mut moves = polish_moves(&pairs, !krylov);
    pairs.truncate(wanted);
    moves.truncate(wanted);
    Ok((pairs, moves, krylov))
}

/// The pair and its backward error, polished (moving λ by at most `allowed`, relative) unless
/// it is a Krylov pair within `backward_tolerance(n)` already: its Ritz residual is at rounding,
/// and a polish would cost a band factor and several solves.
fn accurate(
    scaled: &Scaled,
    polish_lu: &mut BandLu,
    omega: f64,
    p: EigenPair,
    krylov: bool,
    allowed: f64,
) -> (EigenPair, f64) {
    let eta = scaled.backward_error(omega, &p);
    if krylov && eta <= backward_tolerance(scaled.pencil.len()) {
        return (p, eta);
    }
    let q = polished_within(&scaled.pencil, polish_lu, omega, p, allowed);
    let eta = scaled.backward_error(omega, &q);
    if eta <= backward_tolerance(scaled.pencil.len()) {
        return (q, eta);
    }
    // A pair that started far off, next to a close neighbour (the stiff, nearly paired modes of
    // a symmetric shaft), ends the first polish where its steps stopped shrinking, not at
    // rounding: a second, refactored at the polished λ, starts close enough to converge.
    let r = polished_within(&scaled.pencil, polish_lu, omega, q.clone(), POLISH_MOVE);
    let eta_r = scaled.backward_error(omega, &r);
    if eta_r < eta {
        (r, eta_r)
    } else {
        (q, eta)
    }
}

/// The `wanted` eigenpairs of least |λ − σ| (ascending), from the Krylov–Schur iteration (dense
/// where its space would be the whole), each with its backward error, shapes in DOF order: for a
/// caller that keeps only some of them and judges their accuracy itself (the spectrum slicing of
/// `numerics::slicing`, whose slices overlap), polishing those it keeps with a [`Polisher`].
/// Krylov pairs are returned as they converged (most of a slice's are found again by the next
/// slice, or lie beyond the disk wanted: polishing them all was four fifths of the polishing);
/// dense ones polished, as `eigenpairs_near_by` does. Errors as `eigenpairs_near`, less
/// `Inaccurate`.
///
/// `seed` picks the Krylov start vector (`START` is the one every other caller uses): a
/// semisimple repeated eigenvalue has only one eigenvector in a Krylov space, the start's
/// component along its eigenspace, so another start finds another vector of it.
pub fn pairs_near(
    pencil: &Pencil,
    omega: f64,
    sigma: c64,
    wanted: usize,
    seed: u64,
) -> Result<Vec<(EigenPair, f64)>, EigenError> {
    let wanted = wanted.min(2 * pencil.len());
    let (scaled, lu) = factored(pencil, omega, sigma)?;
    let (pairs, _, krylov) = nearest(&scaled, &lu, omega, sigma, wanted, false, seed)?;
    let mut polish_lu = scaled.pencil.workspace();
    Ok(pairs
        .into_iter()
        .map(|p| {
            let (p, eta) = if krylov {
                let eta = scaled.backward_error(omega, &p);
                (p, eta)
            } else {
                accurate(&scaled, &mut polish_lu, omega, p, false, SLICE_POLISH_MOVE)
            };
            let shape = scaled.unscaled_shape(pencil, &p.shape);
            (
                EigenPair {
                    lambda: p.lambda,
                    shape,
                },
                eta,
            )
        })
        .collect())
}

/// Polishes pairs of one pencil as `eigenpairs_near_by` does, where their backward error is
/// above `backward_tolerance(n)` (the scaled pencil and a band workspace, made once).
pub struct Polisher {
    scaled: Scaled,
    lu: BandLu,
}

impl Polisher {
    pub fn new(pencil: &Pencil) -> Result<Polisher, EigenError> {
        let scaled = Scaled::new(pencil)?;
        let lu = scaled.pencil.workspace();
        Ok(Polisher { scaled, lu })
    }

    /// The pair (shape in DOF order, any norm) with backward error `eta`, polished unless `eta`
    /// is within the tolerance already (λ moving by at most `SLICE_POLISH_MOVE`, relative: a
    /// Ritz pair of a fine mesh's stiff mode can be off by a few 1e-6), and its backward error.
    pub fn polish(&mut self, pencil: &Pencil, omega: f64, pair: EigenPair, eta: f64) -> (EigenPair, f64) {
        if eta <= backward_tolerance(pencil.len()) {
            return (pair, eta);
        }
        let scaled = &self.scaled;
        let shape = (0..pencil.len())
            .map(|p| pair.shape[pencil.dof(p)] / scaled.scale[p])
            .collect();
        let p = EigenPair {
            lambda: pair.lambda,
            shape,
        };
        let p = polished_within(&scaled.pencil, &mut self.lu, omega, p, SLICE_POLISH_MOVE);
        let eta = scaled.backward_error(omega, &p);
        let shape = scaled.unscaled_shape(pencil, &p.shape);
        (
            EigenPair {
                lambda: p.lambda,
                shape,
            },
            eta,
        )
    }
}

/// A little further through residual inverse iteration on the band (`continuation`; each step
/// squares the error), from the pair `p` (band order); `p` itself where that iteration does not
/// converge or lands on another eigenpair: λ moving by more than `allowed` (relative; the
/// callers pass `polish_moves`' bound, or the slicing's `SLICE_POLISH_MOVE` — a Ritz pair of a
/// fine mesh's stiff mode can be off by a few 1e-6), or the shape not staying parallel
/// (|φᴴφ′| ≥ `SAME_SHAPE` of the unit shapes).
fn polished_within(pencil: &Pencil, lu: &mut BandLu, omega: f64, p: EigenPair, allowed: f64) -> EigenPair {
    let mut by_dof = vec![c64::new(0.0, 0.0); p.shape.len()];
    for (i, &v) in p.shape.iter().enumerate() {
        by_dof[pencil.dof(i)] = v;
    }
    let parallel = |q: &EigenPair| {
        let shape: Vec<c64> = (0..pencil.len()).map(|i| q.shape[pencil.dof(i)]).collect();
        let dot: c64 = shape.iter().zip(&p.shape).map(|(a, b)| a.conj() * b).sum();
        dot.norm() >= SAME_SHAPE * norm(&shape) * norm(&p.shape)
    };
    let better = Start::new(pencil, &by_dof)
        .and_then(|start| eigenpair_near(pencil, lu, omega, p.lambda, &start))
        .filter(|(q, _)| {
            let moved = (q.lambda - p.lambda).norm();
            moved <= POLISH_MOVE * p.lambda.norm() || (moved <= allowed * p.lambda.norm() && parallel(q))
        });
    match better {
        Some((q, _)) => EigenPair {
            lambda: q.lambda,
            shape: (0..pencil.len()).map(|i| q.shape[pencil.dof(i)]).collect(),
        },
        None => p,
    }
}

/// The Krylov dimension m used for `wanted` eigenpairs.
fn krylov_size(wanted: usize) -> usize {
    (2 * wanted + 10).max(24)
}

/// A `rows` × `cols` zero matrix, or `OutOfMemory`: the Krylov basis is a run's largest
/// allocation, and under a memory limit it fails here as an error rather than in the allocator.
fn try_zeros(rows: usize, cols: usize) -> Result<Mat<c64>, EigenError> {
    let mut v = Mat::<c64>::new();
    v.try_reserve(rows, cols).map_err(|_| EigenError::OutOfMemory {
        bytes: rows as f64 * cols as f64 * 16.0,
    })?;
    v.resize_with(rows, cols, |_, _| c64::new(0.0, 0.0));
    Ok(v)
}

/// Sorted by |λ − σ|, ties (within `TIE`) by Im λ descending, then Re λ.
fn ordered(mut pairs: Vec<EigenPair>, sigma: c64) -> Vec<EigenPair> {
    pairs.sort_by(|a, b| (a.lambda - sigma).norm().total_cmp(&(b.lambda - sigma).norm()));
    let mut out: Vec<EigenPair> = Vec::with_capacity(pairs.len());
    let mut run: Vec<EigenPair> = Vec::new();
    let flush = |run: &mut Vec<EigenPair>, out: &mut Vec<EigenPair>| {
        run.sort_by(|a, b| {
            b.lambda
                .im
                .total_cmp(&a.lambda.im)
                .then(a.lambda.re.total_cmp(&b.lambda.re))
        });
        out.append(run);
    };
    for p in pairs {
        if let Some(first) = run.first() {
            let (r0, r1) = ((first.lambda - sigma).norm(), (p.lambda - sigma).norm());
            if r1 - r0 > TIE * r1 {
                flush(&mut run, &mut out);
            }
        }
        run.push(p);
    }
    flush(&mut run, &mut out);
    out
}

/// The mass-scaled pencil S P S (S = diag(1/√M_ii), band order) and its matrices' norms.
struct Scaled {
    pencil: Pencil,
    /// S in band order.
    scale: Vec<f64>,
    norms: Vec<f64>,
}

impl Scaled {
    fn new(pencil: &Pencil) -> Result<Scaled, EigenError> {
        let mass = pencil.diagonal(Term::M);
        if mass.iter().any(|&m| m.is_nan() || m <= 0.0) {
            return Err(EigenError::MassNotPositiveDefinite);
        }
        let by_dof: Vec<f64> = mass.iter().map(|m| 1.0 / m.sqrt()).collect();
        let pencil = pencil.scaled(&by_dof);
        let scale = (0..pencil.len()).map(|p| by_dof[pencil.dof(p)]).collect();
        let norms = pencil.norms();
        Ok(Scaled { pencil, scale, norms })
    }

    /// A band-order scaled shape back to DOF order, unscaled and normalised.
    fn unscaled_shape(&self, original: &Pencil, shape: &[c64]) -> Vec<c64> {
        let mut out = vec![c64::new(0.0, 0.0); shape.len()];
        for (p, &v) in shape.iter().enumerate() {
            out[original.dof(p)] = v * self.scale[p];
        }
        normalised(out)
    }

    /// Σ_X |a_X(λ)| ‖X‖.
    fn magnitude(&self, lambda: c64, omega: f64) -> f64 {
        let terms = self.pencil.terms();
        terms
            .iter()
            .zip(&self.norms)
            .map(|(t, norm)| t.coefficient(lambda, omega).norm() * norm)
            .sum()
    }

    /// η = ‖P(λ)q‖ / (Σ|a_X|‖X‖ ‖q‖), q a scaled band-order shape (2-norms of the vectors).
    fn backward_error(&self, omega: f64, pair: &EigenPair) -> f64 {
        let t = self.pencil.terms().len();
        let mut products = Vec::new();
        self.pencil.products(&pair.shape, &mut products);
        let coefficients: Vec<c64> = self
            .pencil
            .terms()
            .iter()
            .map(|x| x.coefficient(pair.lambda, omega))
            .collect();
        let residual: f64 = products
            .chunks_exact(t)
            .map(|row| {
                row.iter()
                    .zip(&coefficients)
                    .map(|(p, a)| a * p)
                    .sum::<c64>()
                    .norm_sqr()
            })
            .sum::<f64>()
            .sqrt();
        let norm = pair.shape.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        residual / (self.magnitude(pair.lambda, omega) * norm)
    }
}

/// All 2n eigenpairs from the dense solver (`eigen::eigenpairs` of the scaled matrices), shapes
/// in band order of the scaled pencil.
fn dense(scaled: &Scaled, omega: f64) -> Result<Vec<EigenPair>, EigenError> {
    let p = &scaled.pencil;
    if p.is_general() {
        let (m, d, k) = p.dense_at(omega);
        return Ok(eigen::eigenpairs_dense(&m, &d, &k)?
            .into_iter()
            .map(|q| EigenPair {
                lambda: q.lambda,
                shape: (0..p.len()).map(|i| q.shape[p.dof(i)]).collect(),
            })
            .collect());
    }
    let fm = FrameMatrices {
        frame: Frame::Fixed,
        m: p.dense(Term::M),
        c: p.dense(Term::C),
        g: p.dense(Term::G),
        k0: p.dense(Term::K0),
        k1: p.dense(Term::K1),
        k2: p.dense(Term::K2),
    };
    let pairs = eigen::eigenpairs(&fm, omega)?;
    Ok(pairs
        .into_iter()
        .map(|q| EigenPair {
            lambda: q.lambda,
            shape: (0..p.len()).map(|i| q.shape[p.dof(i)]).collect(),
        })
        .collect())
}

/// The free rigid-body motion of a singular P(σ): the count of zero pivots is the dimension of
/// the null space; one null vector (one step of inverse iteration through the pivot-replaced
/// factors) is a translation if its slopes vanish next to its displacements — unscaled, a tilt's
/// slope θ and displacements xθ differ by the distance x to its centre, under 10⁶ m for any
/// rotor, while a translation's slopes are rounding.
fn free_motion(scaled: &Scaled, omega: f64, sigma: c64) -> FreeMotion {
    let pencil = &scaled.pencil;
    let mut lu = pencil.workspace();
    let nullity = pencil.factor_counting(sigma, omega, &mut lu, SINGULAR_PIVOT);
    if nullity >= 2 {
        return FreeMotion::TranslationAndTilt;
    }
    let mut x = start_vector(pencil.len());
    lu.solve_in_place(&mut x);
    let (mut displacement, mut slope) = (0.0f64, 0.0f64);
    for (p, v) in x.iter().enumerate() {
        let size = v.norm() * scaled.scale[p];
        if pencil.dof(p).is_multiple_of(2) {
            displacement = displacement.max(size);
        } else {
            slope = slope.max(size);
        }
    }
    if slope <= 1e-6 * displacement {
        FreeMotion::Translation
    } else {
        FreeMotion::Tilt
    }
}

/// The seed of the Krylov start vector.
pub const START: u64 = 0x9E37_79B9_7F4A_7C15;

/// A deterministic pseudo-random unit-ish vector (a linear congruential generator), so that
/// results do not depend on the run.
fn start_vector(len: usize) -> Vec<c64> {
    seeded_vector(len, START)
}

/// `start_vector` from another seed.
fn seeded_vector(len: usize, seed: u64) -> Vec<c64> {
    let mut state: u64 = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    (0..len).map(|_| c64::new(next(), next())).collect()
}

/// y = (A − σI)⁻¹x on the scaled band (module doc), with P(σ) factored.
struct Operator<'a> {
    pencil: &'a Pencil,
    lu: &'a BandLu,
    sigma: c64,
    /// M and D = C + jΩG (the factors of λ² and λ in P(λ)), each as one band.
    mass: CombinedBand,
    damping: CombinedBand,
}

impl<'a> Operator<'a> {
    fn new(pencil: &'a Pencil, lu: &'a BandLu, omega: f64, sigma: c64) -> Operator<'a> {
        // The matrix of λ^power in P(λ) at Ω: Σ_t (coefficient of λ^power in a_t) X_t.
        let of_power = |power: usize| {
            let a: Vec<c64> = pencil.terms().iter().map(|t| t.powers(omega)[2 - power]).collect();
            pencil.combined(&a)
        };
        Operator {
            pencil,
            lu,
            sigma,
            mass: of_power(2),
            damping: of_power(1),
        }
    }

    fn dim(&self) -> usize {
        2 * self.pencil.len()
    }

    /// y ← (A − σI)⁻¹x.
    fn apply(&self, x: &[c64], y: &mut [c64]) {
        let n = self.pencil.len();
        let (x1, x2) = x.split_at(n);
        let (y1, y2) = y.split_at_mut(n);
        // r = M(x₂ + σx₁) + (C + jΩG)x₁
        for (w, (&a, &b)) in y2.iter_mut().zip(x2.iter().zip(x1)) {
            *w = a + self.sigma * b;
        }
        y1.iter_mut().for_each(|r| *r = c64::new(0.0, 0.0));
        self.mass.mul_add(y2, y1);
        self.damping.mul_add(x1, y1);
        self.lu.solve_in_place(y1);
        for ((b, a), &x) in y2.iter_mut().zip(y1.iter_mut()).zip(x1) {
            *a = -*a;
            *b = x + self.sigma * *a;
        }
    }

    /// The `wanted` eigenpairs of largest |μ| by Krylov–Schur, as (λ, scaled q in band order).
    fn eigenpairs(&self, wanted: usize, seed: u64) -> Result<Vec<EigenPair>, EigenError> {
        let dim = self.dim();
        let m = krylov_size(wanted).min(dim - 1);
        // The Krylov vectors as the columns of one matrix, so that the orthogonalisation and
        // the restarts are matrix products (SIMD kernels) rather than loops over vectors.
        let mut v = try_zeros(dim, m + 1)?;
        let mut w = seeded_vector(dim, seed);
        unit(&mut w);
        v.col_as_slice_mut(0).copy_from_slice(&w);
        let mut h = Mat::<c64>::zeros(m + 1, m);
        let mut kept = 0;
        let mut converged = 0;
        for restart in 0..=MAX_RESTARTS {
            for j in kept..m {
                self.apply(v.col_as_slice(j), &mut w);
                let beta = orthogonalise(v.subcols(0, j + 1), &mut w, |i, c| h[(i, j)] += c);
                h[(j + 1, j)] = c64::new(beta, 0.0);
                if beta == 0.0 {
                    // An invariant subspace: go on with a fresh direction (its coupling is 0).
                    w = start_vector(dim).into_iter().rev().collect();
                    orthogonalise(v.subcols(0, j + 1), &mut w, |_, _| {});
                }
                unit(&mut w);
                v.col_as_slice_mut(j + 1).copy_from_slice(&w);
            }
            let small = h.submatrix(0, 0, m, m).to_owned();
            let evd = small.eigen().map_err(|_| EigenError::NoConvergence)?;
            let mut ritz: Vec<(c64, Vec<c64>)> = (0..m)
                .map(|i| {
                    let mut y: Vec<c64> = evd.U().col(i).iter().copied().collect();
                    unit(&mut y);
                    (evd.S()[i], y)
                })
                .collect();
            ritz.sort_by(|a, b| b.0.norm().total_cmp(&a.0.norm()));
            let residual = |y: &[c64]| (0..m).map(|i| h[(m, i)] * y[i]).sum::<c64>().norm();
            converged = ritz
                .iter()
                .take(wanted)
                .take_while(|(theta, y)| residual(y) <= RITZ_TOLERANCE * theta.norm())
                .count();
            if converged == wanted {
                let columns: Vec<Vec<c64>> = ritz.iter().take(wanted).map(|(_, y)| y.clone()).collect();
                let shapes = combine(v.subcols(0, m), &columns);
                return Ok(ritz
                    .into_iter()
                    .take(wanted)
                    .enumerate()
                    .map(|(k, (theta, _))| EigenPair {
                        lambda: self.sigma + c64::new(1.0, 0.0) / theta,
                        shape: shapes.col_as_slice(k)[..self.pencil.len()].to_vec(),
                    })
                    .collect());
            }
            if restart == MAX_RESTARTS {
                break;
            }
            // Keep the wanted Ritz vectors and some more (ARPACK's rule: wanted + min(converged,
            // (m − wanted)/2)), orthonormalised.
            let keep = (wanted + converged.min((m - wanted) / 2)).min(m - 1);
            let y: Vec<Vec<c64>> = ritz.into_iter().take(keep).map(|(_, y)| y).collect();
            let q = orthonormal_columns(y);
            kept = q.len();
            h = restarted(h.as_ref(), &q);
            // V ← [V Q, v_m]
            let basis = combine(v.subcols(0, m), &q);
            let residual_vector = v.col_as_slice(m).to_vec();
            v.subcols_mut(0, kept).copy_from(&basis);
            v.col_as_slice_mut(kept).copy_from_slice(&residual_vector);
        }
        Err(EigenError::PartialNoConvergence {
            wanted,
            converged,
            restarts: MAX_RESTARTS,
        })
    }
}

/// w ← w − V(Vᴴw) (classical Gram–Schmidt), repeated once when the first pass cancelled more
/// than 1 − 1/√2 of ‖w‖ — the DGKS criterion (J. W. Daniel, W. B. Gragg, L. Kaufman,
/// G. W. Stewart, *Math. Comp.* 30 (1976) 772–795; ARPACK's `dgetv0`/`dnaitr` use it): one pass
/// then leaves w orthogonal to working precision, and the second, which would double the cost
/// of the dominant step at large n, is taken only when needed. Each coefficient is reported to
/// `coefficient`; returns ‖w‖ after, or 0 if w lay in span V.
fn orthogonalise(v: MatRef<'_, c64>, w: &mut [c64], mut coefficient: impl FnMut(usize, c64)) -> f64 {
    let (one, n) = (c64::new(1.0, 0.0), w.len());
    let before = norm(w);
    let mut after = before;
    let mut dots = Mat::<c64>::zeros(v.ncols(), 1);
    for pass in 0..2 {
        if pass == 1 && after > std::f64::consts::FRAC_1_SQRT_2 * before {
            break;
        }
        // Matrix–vector products, faer's SIMD kernels: several times fewer instructions than
        // loops over complex numbers in an optimised build.
        matmul(
            dots.as_mut(),
            Accum::Replace,
            v.adjoint(),
            MatRef::from_column_major_slice(w, n, 1),
            one,
            Par::Seq,
        );
        matmul(
            MatMut::from_column_major_slice_mut(w, n, 1),
            Accum::Add,
            v,
            dots.as_ref(),
            -one,
            Par::Seq,
        );
        for i in 0..v.ncols() {
            coefficient(i, dots[(i, 0)]);
        }
        after = norm(w);
    }
    if after <= 1e-14 * before {
        0.0
    } else {
        after
    }
}

/// The Hessenberg part of the restarted decomposition: [QᴴHQ; bᵀQ] for the m × m part H and the
/// last row bᵀ of `h` ((m + 1) × m) and the kept orthonormal columns Q, as two matrix products
/// (O(m²·k) for k kept, against O(m²·k²) entry by entry).
fn restarted(h: MatRef<'_, c64>, q: &[Vec<c64>]) -> Mat<c64> {
    let (m, kept) = (h.ncols(), q.len());
    let one = c64::new(1.0, 0.0);
    let qm = Mat::from_fn(m, kept, |i, a| q[a][i]);
    // [H; bᵀ] Q: the last row is bᵀQ.
    let mut hq = Mat::<c64>::zeros(m + 1, kept);
    matmul(hq.as_mut(), Accum::Replace, h, qm.as_ref(), one, Par::Seq);
    let mut next = Mat::<c64>::zeros(m + 1, m);
    matmul(
        next.submatrix_mut(0, 0, kept, kept),
        Accum::Replace,
        qm.adjoint(),
        hq.submatrix(0, 0, m, kept),
        one,
        Par::Seq,
    );
    for a in 0..kept {
        next[(kept, a)] = hq[(m, a)];
    }
    next
}

/// The columns Σ_i y_i v_i, one per coefficient vector y.
fn combine(v: MatRef<'_, c64>, ys: &[Vec<c64>]) -> Mat<c64> {
    let y = Mat::from_fn(v.ncols(), ys.len(), |i, k| ys[k][i]);
    let mut out = Mat::<c64>::zeros(v.nrows(), ys.len());
    matmul(
        out.as_mut(),
        Accum::Replace,
        v,
        y.as_ref(),
        c64::new(1.0, 0.0),
        Par::Seq,
    );
    out
}

/// Orthonormal columns spanning `columns` (modified Gram–Schmidt, twice; a column that keeps
/// less than 1e-10 of its norm is dependent and dropped).
fn orthonormal_columns(columns: Vec<Vec<c64>>) -> Vec<Vec<c64>> {
    let mut out: Vec<Vec<c64>> = Vec::with_capacity(columns.len());
    for mut c in columns {
        let before = norm(&c);
        for _ in 0..2 {
            for u in &out {
                let d: c64 = u.iter().zip(&c).map(|(a, b)| a.conj() * b).sum();
                for (x, &a) in c.iter_mut().zip(u) {
                    *x -= d * a;
                }
            }
        }
        if norm(&c) > 1e-10 * before {
            unit(&mut c);
            out.push(c);
        }
    }
    out
}

fn norm(v: &[c64]) -> f64 {
    v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt()
}

fn unit(v: &mut [c64]) {
    let n = norm(v);
    if n > 0.0 {
        for x in v {
            *x /= n;
        }
    }
}
