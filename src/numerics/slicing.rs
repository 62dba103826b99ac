//! Every eigenpair of the quadratic pencil P(λ) = λ²M + λD + K in a disk |λ| ≤ R, for a large
//! banded model, by **spectrum slicing**: shift-invert Krylov–Schur runs (`partial_eigen`, one
//! band LU and a Krylov space of a few dozen vectors each) at shifts placed along the rays on
//! which a rotor's eigenvalues lie — the positive and negative imaginary axis (forward and
//! backward whirl) and the negative real axis (overdamped modes) — merged and de-duplicated,
//! with the number of eigenvalues inside a disk certified by the **argument principle**.
//!
//! Shifts: a run at σ returns the k eigenvalues nearest σ, so every eigenvalue in the disk
//! |λ − σ| < r (r the distance of the k-th) is among them; the next shift along the ray is put
//! at that disk's far edge, so consecutive disks overlap and the ray is covered without gaps, out
//! to R. Each run costs O(n·b²) for its factor and O(n·k²) for its Krylov space, and R/r runs
//! are needed, so the whole is O(n·N) for N eigenvalues in the disk — against the O(n³) of the
//! dense 2n × 2n eigenproblem and the O(n·N²) of one Krylov run at σ = 0 asked for all N (whose
//! high modes, μ = 1/λ crowded near 0, converge slowly). Spectrum slicing: T. Ericsson & A. Ruhe,
//! "The spectral transformation Lanczos method for the numerical solution of large sparse
//! generalized symmetric eigenvalue problems", *Math. Comp.* 35 (1980) 1251–1268; R. G. Grimes,
//! J. G. Lewis & H. D. Simon, "A shifted block Lanczos algorithm for solving sparse symmetric
//! generalized eigenproblems", *SIAM J. Matrix Anal. Appl.* 15 (1994) 228–272 — there for the
//! symmetric problem with Sylvester-inertia counts; here the pencil is complex, gyroscopic and
//! damped, so no inertia count applies to it, and the count is the argument principle instead.
//!
//! Count: det P(λ) is a polynomial of degree 2n whose zeros are the eigenvalues, so the number
//! of them inside the circle |λ| = ρ is the winding of arg det P(λ) round it, (1/2π)∮ d arg det P
//! (P. Henrici, *Applied and Computational Complex Analysis* 1, Wiley 1974, §4.10; the sampled
//! form: L. M. Delves & J. N. Lyness, "A numerical method for locating the zeros of an analytic
//! function", *Math. Comp.* 21 (1967) 543–560; P. Kravanja & M. Van Barel, *Computing the Zeros
//! of Analytic Functions*, Springer LNM 1727, 2000). arg det P comes with each band LU (Σ arg of
//! the pivots, π per row interchange); the circle is sampled until every step changes it by less
//! than `PHASE_STEP` (bisecting where it does not), so that the unwrapped sum is the winding: a
//! zero within a sample spacing of the circle makes a step of about ±π, which is split. Where
//! the slices have fewer eigenvalues inside than the count — a repeated eigenvalue (identical
//! decoupled parts), whose eigenspace holds one vector of any one Krylov sequence — the rays
//! are sliced again from other start vectors, each adding another vector of the eigenspace; the
//! slicing's eigenvalues must then match the count exactly: a mode still missed is an error,
//! never a silent gap.

use faer::c64;

use super::eigen::{EigenError, EigenPair};
use super::partial_eigen::{pairs_near, Polisher, SLICE_POLISH_MOVE, START};
use super::pencil::{Pencil, Term};

/// Eigenpairs asked of one Krylov run: the size of a slice.
const SLICE: usize = 16;
/// Eigenpairs computed beyond a slice, so that its edge is not decided by the last converged.
const MARGIN: usize = 4;
/// The eigenpairs one Krylov run computes (its space holds 2·`SLICE_PAIRS` + 10 vectors).
pub const SLICE_PAIRS: usize = SLICE + MARGIN;
/// Most shifts along one ray before giving up (a slice holds `SLICE` eigenvalues, so this is far
/// beyond any disk a simulation asks for).
const MAX_SHIFTS: usize = 400;
/// Two eigenpairs are one when their eigenvalues agree to this (relative) and their shapes are
/// parallel to `PARALLEL`. A pair whose polish did not converge stays as its Krylov Ritz pair,
/// whose eigenvalue can be off by a few 1e-6 on a fine mesh (the lowest mode of ROSS's rotor at
/// 1,000 elements, backward error 6e-12, is 2e-6 from its polished copy: the low modes'
/// eigenvalues are ill-conditioned next to the stiff ones); two distinct eigenvalues this close
/// have (nearly) B-orthogonal, not parallel, shapes, so a repeated eigenvalue's vectors are told
/// apart by `PARALLEL`.
const SAME: f64 = 1e-4;
/// |φ_aᴴφ_b| of unit shapes above this: the same direction.
const PARALLEL: f64 = 0.99;
/// Passes over the rays at most, each from another Krylov start, while the count says that
/// eigenvalues are missing (a pass finds one vector of each repeated eigenvalue at least: this
/// resolves up to fourfold ones).
const PASSES: usize = 4;
/// Largest change of arg det P between neighbouring samples of the counting circle [rad].
const PHASE_STEP: f64 = std::f64::consts::FRAC_PI_2;
/// Bisections of one step of the counting circle at most (2⁻⁴⁰ of the first spacing).
const MAX_BISECTIONS: u32 = 40;
/// Candidate radii of the count's circle (`clear_radius`).
const CLEAR_CANDIDATES: usize = 20;
/// How far a slice's disk reaches back over the part of its ray already covered, in its radii r
/// (its shift goes `REACH`·r beyond it): neighbouring disks of one radius r are then 1.5 r apart
/// and overlap in a lens of half-width r·√(1 − 0.75²) = 0.66 r about the ray, which holds the
/// lightly damped modes about the imaginary axis; overdamped ones further off are the count's
/// and the real axis's (`eigenpairs_in_disk`). Shifts r apart (each at the last disk's edge, the
/// first version: half-width 0.87 r) found each eigenvalue about twice, so a third fewer slices.
const REACH: f64 = 0.5;
/// A shift nudged off an eigenvalue it hit exactly: this (relative) into the left half-plane.
const NUDGE: f64 = 1e-7;

/// An eigenpair of the disk (λ, unit shape in DOF order) and its backward error after polishing.
#[derive(Clone, Debug)]
pub struct Found {
    pub pair: EigenPair,
    pub backward_error: f64,
}

/// Every eigenpair of `pencil` at spin speed Ω with |λ| ≤ `radius`, ascending |λ|, each polished
/// where needed (`partial_eigen::Polisher`, once the slices are merged) and with its backward error (unchecked: the caller
/// judges), found by spectrum slicing; the number inside |λ| < ρ is checked against the
/// argument principle's count, for a ρ between `certified` (≤ `radius`) and 5 % more that keeps
/// the count's circle clear of the eigenvalues (`clear_radius`). Errors: those of the Krylov runs
/// (`Unsupported` for a singular K(Ω), …), `Uncounted` when the slices miss or repeat an
/// eigenvalue inside the certified disk, and `TooMany` as soon as more than `most` are found in
/// the disk.
pub fn eigenpairs_in_disk(
    pencil: &Pencil,
    omega: f64,
    radius: f64,
    certified: f64,
    most: usize,
) -> Result<Vec<Found>, EigenError> {
    let mut certified = certified;
    let inside = |found: &[Found], certified: f64| found.iter().filter(|f| f.pair.lambda.norm() < certified).count();
    let mut found: Vec<Found> = Vec::new();
    let mut counted = None;
    for pass in 0..PASSES {
        let rays = Rays {
            pencil,
            omega,
            radius,
            most,
            seed: START.wrapping_add(pass as u64),
        };
        let (first, reach) = slice(pencil, omega, c64::new(0.0, 0.0), rays.seed)?;
        merge(&mut found, first);
        for direction in [c64::new(0.0, 1.0), c64::new(0.0, -1.0)] {
            rays.walk(direction, reach, radius, &mut found)?;
        }
        let want = match counted {
            Some(c) => c,
            None => {
                certified = clear_radius(&found, certified, radius);
                *counted.insert(count_inside(pencil, omega, certified, inside(&found, certified))?)
            }
        };
        if inside(&found, certified) < want {
            // Overdamped modes off the imaginary axis: the negative real axis, out to the
            // certified radius only (above it such a mode is left to the caller's quasi-static
            // correction).
            rays.walk(c64::new(-1.0, 0.0), reach, certified, &mut found)?;
        }
        if inside(&found, certified) >= want {
            break;
        }
    }
    let counted = counted.unwrap_or(0);
    // Polished only now, once each: of the slices' overlapping pairs most are found twice or lie
    // beyond the disk (a polish moves λ by at most `SLICE_POLISH_MOVE`).
    found.retain(|f| f.pair.lambda.norm() <= radius * (1.0 + SLICE_POLISH_MOVE));
    polish(pencil, omega, &mut found)?;
    found.retain(|f| f.pair.lambda.norm() <= radius);
    found.sort_by(|a, b| a.pair.lambda.norm().total_cmp(&b.pair.lambda.norm()));
    if inside(&found, certified) != counted {
        return Err(EigenError::Uncounted {
            found: inside(&found, certified),
            counted,
            radius: certified,
        });
    }
    Ok(found)
}

/// Each pair polished where its backward error is above the partial solver's tolerance
/// (`partial_eigen::Polisher`).
fn polish(pencil: &Pencil, omega: f64, found: &mut [Found]) -> Result<(), EigenError> {
    let mut polisher = Polisher::new(pencil)?;
    for f in found.iter_mut() {
        let (pair, backward_error) = polisher.polish(pencil, omega, f.pair.clone(), f.backward_error);
        *f = Found { pair, backward_error };
    }
    Ok(())
}

/// A radius in [ρ, min(1.05ρ, `most`)] as far as it gets from every |λ| found: the count's
/// circle then passes no known eigenvalue closely (a zero next to the circle turns arg det P by
/// ~π within a short arc, which the sampling must resolve), and every eigenvalue below ρ is
/// still certified.
fn clear_radius(found: &[Found], rho: f64, most: f64) -> f64 {
    let gap = |r: f64| {
        found
            .iter()
            .map(|f| (f.pair.lambda.norm() - r).abs())
            .fold(f64::INFINITY, f64::min)
    };
    (0..=CLEAR_CANDIDATES)
        .map(|i| (rho * (1.0 + 0.05 * i as f64 / CLEAR_CANDIDATES as f64)).min(most.max(rho)))
        .max_by(|a, b| gap(*a).total_cmp(&gap(*b)))
        .unwrap_or(rho)
}

/// What every slice of one `eigenpairs_in_disk` shares.
struct Rays<'a> {
    pencil: &'a Pencil,
    omega: f64,
    /// The disk's radius: the pairs beyond it are not kept, nor counted against `most`.
    radius: f64,
    most: usize,
    /// The Krylov start of this pass.
    seed: u64,
}

impl Rays<'_> {
    /// Slices along the ray `direction`·t until their disks cover it from t = `from` (the disk
    /// of the slice at 0) out to `to`. Each shift is put `REACH`·r′ beyond the part covered so
    /// far, r′ the last slice's radius, so that a disk of that radius reaches back over it by
    /// `REACH`·r′; a slice that turns out smaller (a denser stretch) leaves a gap, and the next
    /// shift is put nearer, by its own radius. The covered part grows through every disk that
    /// reaches back over it so (greedily, the earlier disks included).
    fn walk(&self, direction: c64, from: f64, to: f64, found: &mut Vec<Found>) -> Result<(), EigenError> {
        let mut covered = from;
        let mut guess = from;
        let mut disks: Vec<(f64, f64)> = Vec::new();
        for _ in 0..MAX_SHIFTS {
            if covered >= to {
                return Ok(());
            }
            let centre = covered + REACH * guess;
            let (pairs, r) = slice(self.pencil, self.omega, direction * centre, self.seed)?;
            merge(found, pairs);
            if found.iter().filter(|f| f.pair.lambda.norm() <= self.radius).count() > self.most {
                return Err(EigenError::TooMany {
                    most: self.most,
                    radius: self.radius,
                });
            }
            disks.push((centre, r));
            while let Some(further) = disks
                .iter()
                .filter(|(c, r)| c - REACH * r <= covered && c + r > covered)
                .map(|(c, r)| c + r)
                .reduce(f64::max)
            {
                covered = further;
            }
            guess = r;
        }
        Err(EigenError::PartialNoConvergence {
            wanted: MAX_SHIFTS * SLICE,
            converged: found.len(),
            restarts: MAX_SHIFTS,
        })
    }
}

/// The eigenpairs nearest σ (a slice) and the radius of the disk about σ that they cover: the
/// distance of the `SLICE`-th.
fn slice(pencil: &Pencil, omega: f64, sigma: c64, seed: u64) -> Result<(Vec<Found>, f64), EigenError> {
    let pairs = match pairs_near(pencil, omega, sigma, SLICE_PAIRS, seed) {
        Err(EigenError::Unsupported { .. }) if sigma != c64::new(0.0, 0.0) => {
            // σ on an eigenvalue to the last bit: step just off it.
            let nudged = sigma + c64::new(-NUDGE * sigma.norm(), 0.0);
            pairs_near(pencil, omega, nudged, SLICE_PAIRS, seed)?
        }
        other => other?,
    };
    let reach = pairs
        .get(SLICE.min(pairs.len()).saturating_sub(1))
        .map_or(f64::INFINITY, |(p, _)| (p.lambda - sigma).norm());
    // Fewer pairs than a slice: the whole spectrum is in hand.
    let reach = if pairs.len() < SLICE_PAIRS {
        f64::INFINITY
    } else {
        reach
    };
    // The margin's pairs only decided the edge: the next slice gives them nearer its centre.
    let found = pairs
        .into_iter()
        .take(SLICE)
        .map(|(pair, backward_error)| Found { pair, backward_error })
        .collect();
    Ok((found, reach))
}

/// Adds the pairs not yet in `found`: a pair is already there when its shape lies in the span of
/// the shapes found at its eigenvalue (`SAME`) to within `PARALLEL` (a part outside that span of
/// less than √(1 − `PARALLEL`²)); of two copies of one simple pair the one with the smaller
/// backward error stays. A repeated eigenvalue's vectors from other Krylov starts span more of
/// its eigenspace and are added until they span it.
fn merge(found: &mut Vec<Found>, pairs: Vec<Found>) {
    for p in pairs {
        let near: Vec<usize> = (0..found.len())
            .filter(|&i| {
                let (a, b) = (found[i].pair.lambda, p.pair.lambda);
                (a - b).norm() <= SAME * a.norm().max(b.norm())
            })
            .collect();
        let shapes: Vec<&[c64]> = near.iter().map(|&i| found[i].pair.shape.as_slice()).collect();
        let outside = outside_span(&shapes, &p.pair.shape);
        if outside > (1.0 - PARALLEL * PARALLEL).sqrt() {
            found.push(p);
        } else if let [i] = near[..] {
            if found[i].backward_error > p.backward_error {
                found[i] = p;
            }
        }
    }
}

/// ‖x − Π x‖ / ‖x‖ for Π the orthogonal projector on the span of `shapes` (Gram–Schmidt in the
/// Hermitian inner product, twice; 1 for no shapes).
fn outside_span(shapes: &[&[c64]], x: &[c64]) -> f64 {
    let length = |v: &[c64]| v.iter().map(|a| a.norm_sqr()).sum::<f64>().sqrt();
    let mut basis: Vec<Vec<c64>> = Vec::with_capacity(shapes.len());
    let remove = |basis: &[Vec<c64>], v: &mut Vec<c64>| {
        for _ in 0..2 {
            for u in basis {
                let d: c64 = u.iter().zip(v.iter()).map(|(a, b)| a.conj() * b).sum();
                v.iter_mut().zip(u).for_each(|(y, a)| *y -= d * a);
            }
        }
    };
    for s in shapes {
        let mut v = s.to_vec();
        remove(&basis, &mut v);
        let l = length(&v);
        if l > 1e-8 * length(s) {
            v.iter_mut().for_each(|y| *y /= l);
            basis.push(v);
        }
    }
    let mut v = x.to_vec();
    remove(&basis, &mut v);
    length(&v) / length(x)
}

/// The number of eigenvalues of P(λ) at Ω inside the circle |λ| = `radius`: the winding of
/// arg det P round it (module doc), sampled at spacings that `expected` eigenvalues inside would
/// turn by about `PHASE_STEP`/2 each. A circle through an eigenvalue to the last bit is
/// moved out by one part in 10⁹.
pub fn count_inside(pencil: &Pencil, omega: f64, radius: f64, expected: usize) -> Result<usize, EigenError> {
    let mut radius = radius;
    for _ in 0..4 {
        match winding(pencil, omega, radius, expected) {
            Some(w) => return Ok(w),
            None => radius *= 1.0 + 1e-9,
        }
    }
    Err(EigenError::NoConvergence)
}

/// The winding of arg det P(ρe^{jθ}), θ from 0 to 2π, or `None` where P is singular on the circle
/// or the phase cannot be resolved by bisection. The step along the circle halves where the phase
/// turns by more than `PHASE_STEP`, and after an accepted step is set from the rate just seen so
/// that the next turns by about `PHASE_STEP`/2 (at most doubling, up to 8 first spacings): a
/// smooth stretch then turns by ≤ π/4 a step, and a zero next to the circle adds at most about
/// π to it, so the sum stays below 3π/2 and cannot alias to an accepted |change| ≤ π/2 — it is
/// bisected instead. (Growing the step regardless of the rate, 50 zeros inside turned the
/// phase by ~10 rad a step, which wraps to anything.)
fn winding(pencil: &Pencil, omega: f64, radius: f64, expected: usize) -> Option<usize> {
    let scaled = mass_scaled(pencil)?;
    let mut lu = scaled.workspace();
    let mut phase = |theta: f64| -> Option<f64> {
        scaled
            .factor(c64::from_polar(radius, theta), omega, &mut lu)
            .ok()
            .map(|_| lu.determinant_arg())
    };
    let tau = std::f64::consts::TAU;
    // `expected` zeros inside turn the phase by 2π each: about PHASE_STEP / 2 a step on average.
    let spacing = tau / (32.max(2 * (expected + 4) * (tau / PHASE_STEP) as usize)) as f64;
    let widest = 8.0 * spacing;
    let (mut total, mut theta, mut at, mut step) = (0.0, 0.0, phase(0.0)?, spacing);
    let smallest = spacing * 0.5f64.powi(MAX_BISECTIONS as i32);
    while theta < tau {
        let to = (theta + step).min(tau);
        let next = phase(to)?;
        let change = wrapped(next - at);
        if change.abs() <= PHASE_STEP {
            let rate = change.abs() / (to - theta);
            total += change;
            (theta, at) = (to, next);
            let steady = if rate > 0.0 { 0.5 * PHASE_STEP / rate } else { widest };
            step = steady.min(2.0 * step).min(widest);
        } else if step > smallest {
            step /= 2.0;
        } else {
            return None;
        }
    }
    let turns = total / tau;
    (turns.round() >= 0.0 && (turns - turns.round()).abs() < 1e-6).then_some(turns.round() as usize)
}

/// An angle in (−π, π].
fn wrapped(a: f64) -> f64 {
    c64::from_polar(1.0, a).arg()
}

/// S P S with S = diag(1/√M_ii): the same eigenvalues and the same arg det (det S² > 0), with
/// the commensurate coordinates the band LU's pivoting needs (`partial_eigen`'s scaling).
fn mass_scaled(pencil: &Pencil) -> Option<Pencil> {
    let mass = pencil.diagonal(Term::M);
    if mass.iter().any(|&m| m.is_nan() || m <= 0.0) {
        return None;
    }
    let scale: Vec<f64> = mass.iter().map(|m| 1.0 / m.sqrt()).collect();
    Some(pencil.scaled(&scale))
}
