//! The truncated modal basis the stepper integrates in: the modes of least |λ|, up to a cut-off,
//! made accurate and B-orthogonal (docs/theory.md §7.2).
//!
//! All six matrices are complex symmetric, so the first-order pencil B ẋ + A x = [F; 0] with
//! B = [[D, M], [M, 0]], A = [[K, 0], [0, −M]] is symmetric: the left eigenvectors are the
//! transposes of the right ones u_k = [φ_k; λ_kφ_k], and a mode's amplitude is
//! η_k = u_kᵀB x / a_k with a_k = u_kᵀBu_k = φ_kᵀ(D + 2λ_kM)φ_k (Foss, *J. Appl. Mech.* 25, 1958;
//! Veletsos & Ventura, *Earthq. Eng. Struct. Dyn.* 14, 1986). Distinct accurate modes are
//! B-orthogonal by themselves; a cluster of (nearly) repeated eigenvalues — identical decoupled
//! parts — spans an eigenspace in which the solver's vectors are arbitrary, and is made
//! B-orthogonal by Gram–Schmidt in that bilinear form. a_k = 0 is the signature of a defective
//! eigenvalue (a Jordan block: no basis of modes exists), the only model refused.
//!
//! A general (conjugate-coupled) system's matrices are not symmetric (docs/theory.md §4.6), so
//! its left eigenvectors differ from its right ones: v_k = [ψ_k; λ_kψ_k] with P(λ_k)ᵀψ_k = 0,
//! found by inverse iteration on the transposed pencil at the right eigenvalue (`refine` on
//! `Operator::left`), and every uᵀ above becomes vᵀ — η_k = v_kᵀB x / a_k, a_k = ψ_kᵀ(D +
//! 2λ_kM)φ_k — the bi-orthogonal modal basis of a non-self-adjoint system (Meirovitch,
//! *Computational Methods in Structural Dynamics*, 1980, §9.3); a cluster is made bi-orthogonal
//! by the two-sided Gram–Schmidt. With ψ_k = φ_k it is the symmetric case, term for term.

use faer::c64;

use super::operator::Operator;
use super::refine::{refine, relative_residual};
use super::simulation::{Plant, SimError};
use crate::numerics::eigen::{eigenpairs, eigenpairs_dense, EigenError, EigenPair};
use crate::numerics::partial_eigen::backward_tolerance;
use crate::numerics::slicing::eigenpairs_in_disk;

/// The retained modes.
#[derive(Clone, Debug)]
pub struct Modal {
    pub lambda: Vec<c64>,
    /// φ_k (DOF order, unit norm), one per mode.
    pub shape: Vec<Vec<c64>>,
    /// a_k = ψ_kᵀ(D + 2λ_kM)φ_k.
    pub a: Vec<c64>,
    /// ψ_k, the left eigenvectors (DOF order, unit norm), of a general system; `None` for a
    /// symmetric pencil, whose ψ_k = φ_k.
    pub left: Option<Vec<Vec<c64>>>,
}

impl Modal {
    pub fn len(&self) -> usize {
        self.lambda.len()
    }

    pub fn is_empty(&self) -> bool {
        self.lambda.is_empty()
    }

    /// ψ_k (φ_k for a symmetric pencil).
    pub fn left(&self, k: usize) -> &[c64] {
        match &self.left {
            Some(left) => &left[k],
            None => &self.shape[k],
        }
    }

    /// β_k = ψ_kᵀF / a_k: the modal rate of the force F (n entries), η̇_k = λ_kη_k + β_k.
    pub fn participation(&self, force: &[c64]) -> Vec<c64> {
        (0..self.len()).map(|k| dot(self.left(k), force) / self.a[k]).collect()
    }

    /// η_k = v_kᵀB x / a_k = [ψ_kᵀ(D + λ_kM) q + ψ_kᵀM q̇] / a_k of a state x = [q; q̇].
    pub fn project(&self, op: &Operator, x: &[c64]) -> Vec<c64> {
        let n = op.len();
        let (pq, pv) = (op.products(&x[..n]), op.products(&x[n..]));
        (0..self.len())
            .map(|k| {
                let phi = self.left(k);
                (dot(phi, &pq.d) + self.lambda[k] * dot(phi, &pq.m) + dot(phi, &pv.m)) / self.a[k]
            })
            .collect()
    }
}

/// Σ a_i b_i (no conjugation: the pencil's bilinear form).
pub fn dot(a: &[c64], b: &[c64]) -> c64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Models of at most this many DOFs take the dense solver (all 2n modes, then filtered), as every
/// model did before the slicing: the shipped rig and the small fixtures keep the path their
/// results were validated on; it is also the partial eigensolver's own dense limit.
pub const DENSE_DOFS: usize = crate::numerics::partial_eigen::DENSE_LIMIT;

/// The sliced basis holds the modes up to this many times the forcing band `floor` (at most the
/// cut-off asked for), the residual flexibility the rest: a mode above it answers the forcing
/// quasi-statically to within (1/4)² of its own share (mode acceleration), and the modes
/// between 4 and 40 times the band, which the dense path keeps, would double to triple the basis
/// of a fine mesh (and the run's cost per step) for a change within 1e-3 (measured:
/// `basis_size_converges_at_the_cutoff_rule`, docs/theory.md §7.2).
pub const SLICED_FACTOR: f64 = 4.0;

/// The most modes a sliced basis may hold (memory: n complex entries each, twice; the limits of
/// `analysis::limits` plan for it): 2,000 modes of a 10,000-element shaft are 1.3 GB.
pub const MAX_MODES: usize = 2000;

/// THE source of the eigenpairs: the modes with |λ| ≤ `cutoff` at the operator's spin speed, each
/// with a unit-norm shape, by ascending |λ|, and whether it is accurate already (`refine` needs
/// not touch it). Small models (`DENSE_DOFS`) and the all-mode basis (`cutoff` = ∞) from the
/// dense solver (whose stiff pairs are rough: all go through `refine`); larger ones by spectrum
/// slicing on the band (`numerics::slicing`, O(n) per mode), with the count of the modes below
/// `floor` certified, accurate where their backward error is within the partial solver's
/// tolerance (the slicing polished them: refining again cost as much as the polish).
fn retained_pairs(plant: Plant, op: &Operator, cutoff: f64, floor: f64) -> Result<Vec<(EigenPair, bool)>, SimError> {
    if plant.len() <= DENSE_DOFS || !cutoff.is_finite() {
        let mut pairs = match plant {
            Plant::Frame(fm) => eigenpairs(fm, op.speed)?,
            Plant::General(..) => {
                let (m, d, k) = op.pencil.dense_at(op.speed);
                eigenpairs_dense(&m, &d, &k)?
            }
        };
        pairs.retain(|p| p.lambda.norm() <= cutoff);
        pairs.sort_by(|a, b| a.lambda.norm().total_cmp(&b.lambda.norm()));
        return Ok(pairs.into_iter().map(|p| (p, false)).collect());
    }
    let radius = cutoff.min(SLICED_FACTOR * floor);
    let found =
        eigenpairs_in_disk(&op.pencil, op.speed, radius, floor.min(radius), MAX_MODES).map_err(|e| match e {
            EigenError::TooMany { most, .. } => SimError::BasisTooLarge { most, floor },
            e => SimError::Eigen(e),
        })?;
    let tolerance = backward_tolerance(plant.len());
    Ok(found
        .into_iter()
        .map(|f| (f.pair, f.backward_error <= tolerance))
        .collect())
}

/// The modes of least |λ| up to `cutoff` [1/s] (∞: all 2n), refined where the solver left them
/// short of working accuracy and B-orthogonalised within clusters of repeated eigenvalues. A mode
/// the refinement cannot make accurate (a stiff mode of a nearly repeated pair that the dense
/// solver gives too roughly) ends the basis there, with every mode above it left to the residual
/// flexibility, as long as it lies above `floor` [1/s] (the forcing frequencies, where the
/// quasi-static answer is good); below `floor` the model is refused, as is a defective mode
/// (see [`SimError::Defective`]).
pub fn modal(plant: Plant, op: &Operator, cutoff: f64, floor: f64) -> Result<Modal, SimError> {
    let (lambda, shape): (Vec<c64>, Vec<Vec<c64>>) = retained_pairs(plant, op, cutoff, floor)?
        .into_iter()
        .map(|(p, accurate)| {
            if accurate {
                (p.lambda, p.shape)
            } else {
                refine(op, p.lambda, p.shape)
            }
        })
        .unzip();
    // The left eigenvectors: inverse iteration on Pᵀ at each (refined) eigenvalue, from the
    // right eigenvector (a generic start, and the answer for a nearly symmetric pencil); the
    // members of a cluster start from independent vectors and so end in independent ones.
    let left = op.left.as_ref().map(|transposed| {
        lambda
            .iter()
            .zip(&shape)
            .map(|(l, phi)| refine(transposed, *l, phi.clone()).1)
            .collect()
    });
    let mut modal = Modal {
        a: vec![c64::new(0.0, 0.0); lambda.len()],
        lambda,
        shape,
        left,
    };
    for cluster in clusters(&modal.lambda) {
        orthogonalise(op, &mut modal, &cluster)?;
    }
    let residual = |k: usize| {
        let right = relative_residual(op, modal.lambda[k], &op.to_band(&modal.shape[k]));
        match (&op.left, &modal.left) {
            (Some(t), Some(left)) => right.max(relative_residual(t, modal.lambda[k], &t.to_band(&left[k]))),
            _ => right,
        }
    };
    let unresolved = (0..modal.len())
        .map(|k| (k, residual(k)))
        .find(|(_, residual)| residual.is_nan() || *residual > USABLE);
    if let Some((k, measure)) = unresolved {
        let lambda = modal.lambda[k];
        if lambda.norm() <= floor {
            return Err(SimError::Defective { lambda, measure });
        }
        let keep: Vec<bool> = modal.lambda.iter().map(|l| l.norm() < lambda.norm()).collect();
        let kept =
            |v: Vec<c64>| -> Vec<c64> { v.into_iter().zip(&keep).filter(|(_, k)| **k).map(|(x, _)| x).collect() };
        modal.shape = modal
            .shape
            .into_iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(x, _)| x)
            .collect();
        modal.left = modal.left.map(|left| {
            left.into_iter()
                .zip(&keep)
                .filter(|(_, k)| **k)
                .map(|(x, _)| x)
                .collect()
        });
        modal.lambda = kept(modal.lambda);
        modal.a = kept(modal.a);
    }
    Ok(modal)
}

/// ⟨v_j, u_k⟩ = v_jᵀBu_k = ψ_jᵀ(D + (λ_j + λ_k)M)φ_k and the size it is judged against,
/// ‖ψ_j‖(‖Dφ_k‖ + (|λ_j| + |λ_k|)‖Mφ_k‖).
fn norm(op: &Operator, modal: &Modal, j: usize, k: usize) -> (c64, f64) {
    let p = op.products(&modal.shape[k]);
    let phi = modal.left(j);
    let sum = modal.lambda[j] + modal.lambda[k];
    let mixed: Vec<c64> = p.d.iter().zip(&p.m).map(|(d, m)| d + sum * m).collect();
    let length = |v: &[c64]| v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
    let scale = length(phi) * (length(&p.d) + (modal.lambda[j].norm() + modal.lambda[k].norm()) * length(&p.m));
    (dot(phi, &mixed), scale)
}

/// a_k, refused when it vanishes against its scale (a defective eigenvalue).
fn checked(lambda: c64, a: c64, scale: f64) -> Result<c64, SimError> {
    let measure = a.norm() / scale;
    if measure.is_finite() && measure > DEFECTIVE {
        Ok(a)
    } else {
        Err(SimError::Defective { lambda, measure })
    }
}

/// Gram–Schmidt in the bilinear form v_jᵀBu_k over one cluster (modified: each new shape loses
/// its components along the shapes already kept; two-sided for a general system: each new left
/// vector loses its components along the kept right ones), then each mode's a_k (a singleton's
/// is just its a_k).
fn orthogonalise(op: &Operator, modal: &mut Modal, cluster: &[usize]) -> Result<(), SimError> {
    for (i, &k) in cluster.iter().enumerate() {
        for &j in &cluster[..i] {
            let (c, _) = norm(op, modal, j, k);
            let ratio = c / modal.a[j];
            let left_ratio = modal.left.is_some().then(|| norm(op, modal, k, j).0 / modal.a[j]);
            let (pj, pk) = (modal.shape[j].clone(), &mut modal.shape[k]);
            for (x, y) in pk.iter_mut().zip(&pj) {
                *x -= ratio * y;
            }
            if let (Some(r), Some(left)) = (left_ratio, modal.left.as_mut()) {
                let lj = left[j].clone();
                for (x, y) in left[k].iter_mut().zip(&lj) {
                    *x -= r * y;
                }
            }
        }
        let unit = |v: &mut Vec<c64>| {
            let length = v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
            let usable = !length.is_nan() && length > 0.0;
            if usable {
                v.iter_mut().for_each(|x| *x /= length);
            }
            usable
        };
        let usable = unit(&mut modal.shape[k]) && modal.left.as_mut().is_none_or(|left| unit(&mut left[k]));
        if !usable {
            return Err(SimError::Defective {
                lambda: modal.lambda[k],
                measure: 0.0,
            });
        }
        let (a, scale) = norm(op, modal, k, k);
        modal.a[k] = checked(modal.lambda[k], a, scale)?;
    }
    Ok(())
}

/// Groups of (nearly) repeated eigenvalues, |λ_j − λ_k| ≤ `CLUSTER`·|λ_k|, by index (singletons
/// included), in order.
fn clusters(lambda: &[c64]) -> Vec<Vec<usize>> {
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for (k, l) in lambda.iter().enumerate() {
        let near = |j: &usize| (lambda[*j] - l).norm() <= CLUSTER * l.norm().max(lambda[*j].norm());
        match groups.iter_mut().find(|g| g.iter().any(near)) {
            Some(g) => g.push(k),
            None => groups.push(vec![k]),
        }
    }
    groups
}

/// Relative gap below which two eigenvalues are one repeated eigenvalue, whose eigenspace the
/// solver's vectors span arbitrarily: far above the refined eigenvalues' round-off (~1e-14),
/// below the gaps at which refined vectors of distinct modes are B-orthogonal by themselves
/// (their B-products are ~ residual/gap ≤ 1e-13/1e-9; a Gram–Schmidt across distinct eigenvalues
/// would mix their shapes instead).
const CLUSTER: f64 = 1e-9;

/// Largest relative residual ‖P(λ)φ‖ / Σ|c_t|‖X_tφ‖ of a retained mode: beyond it the mode's
/// shape is wrong in the 6th digit and the basis would lose B-orthogonality.
const USABLE: f64 = 1e-6;

/// |a_k| against its scale below which a mode is taken as defective: its participation factors
/// 1/a_k would amplify round-off a millionfold.
const DEFECTIVE: f64 = 1e-6;
