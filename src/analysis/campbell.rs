//! Campbell diagram: the damped natural frequencies f = |Im λ|/2π and logarithmic decrements
//! δ = −2π Re λ/|Im λ| of the lowest modes against the spin speed Ω, in the fixed frame (forward
//! whirl ⇔ Im λ > 0), and the critical speeds where a branch meets an excitation line h·Ω/2π.
//!
//! Tracking: a mode is followed from speed to speed by its shape, not by its index in a sorted
//! list, so lines that cross (or veer) stay themselves. Each branch is matched into the lowest
//! eigenpairs of the next speed by the score
//!
//! ```text
//! s(b, c) = MAC(φ_b, φ_c) − |λ_c − λ̂_b| / (|λ_c| + |λ̂_b|),   MAC = |φ_bᴴφ_c|² / (‖φ_b‖² ‖φ_c‖²)
//! ```
//!
//! (λ̂_b the branch's eigenvalue extrapolated linearly from its last two speeds), assigned greedily:
//! the best-scoring (branch, candidate) pair first, then the best among the rest, and so on. The
//! modal assurance criterion decides between different shapes; the relative distance (≤ 1) is the
//! tie-break where MAC cannot decide — a forward and a backward whirl of an isotropic rotor share
//! one shape at rest (MAC = 1) and differ only in the sign of Im λ. Greedy is not the optimal
//! assignment in general, but for the well-separated MACs of consecutive speeds it gives the same
//! answer.
//!
//! Critical speeds: a sign change of f_b(Ω) − hΩ/2π between two consecutive speeds brackets a
//! crossing; linear interpolation gives a first estimate, then up to `REFINE_STEPS` regula-falsi
//! (Illinois) secant steps evaluate the tracked eigenvalue at intermediate speeds (the candidate
//! matched, with the score above, against the bracket's shapes and the interpolated λ).
//!
//! Solver: either all 2n eigenpairs of the full problem at every speed (one dense
//! eigen-decomposition of 2n × 2n per speed), or — for larger models, where that costs ~30 ms a
//! speed at n = 100 — Rayleigh–Ritz on a fixed real orthonormal basis V built once: the lowest
//! undamped modes at rest, Φ, plus their static corrections K0⁻¹XΦ for each speed- and
//! damping-dependent matrix X (C, G, K1, K2). With V real and the matrices symmetric, P(λ) is
//! complex symmetric and the projection two-sided, so a Ritz value's error is second order in the
//! basis error; it is estimated for every tracked branch at every speed as
//! |rᵀK0⁻¹r / φᵀP′(λ)φ| (r = P(λ)Vy the full residual, φ = Vy), and the basis is enlarged (in the
//! end: the full problem) until every estimate is within `REDUCED_TOLERANCE`.
//!
//! Continuation: after the first speed the dense eigen-decomposition is the fallback, not the
//! rule. Each branch's eigenpair at the next speed is found from its prediction λ̂_b and last
//! shape by residual inverse iteration on the banded pencil P(λ) (`continuation`; one O(n·b²)
//! factorisation per branch, b the half-bandwidth — for the reduced problem b = r − 1); the step
//! is kept only where it is unambiguous — every continued pair scores at least
//! `CONTINUATION_SCORE` against its branch and more than any branch scores against another
//! branch's pair, so that the greedy assignment above, among these pairs, is the same, and no two
//! branches reached one eigenvalue. Otherwise (and for the crossing refinement when the
//! continued pair scores below `CONTINUATION_SCORE`) the speed is solved in full as before. The
//! continued eigenvalues are the same eigenvalues, converged to rounding (the dense solve of the
//! shift-inverted problem is accurate to ~1e-9 relative for the highest tracked modes; the
//! continued ones leave a residual at machine precision).
//!
//! References: M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, *Dynamics of Rotating
//! Machines*, Cambridge 2010, §3.6 (Campbell diagrams, forward and backward whirl, critical
//! speeds); R. J. Allemang, D. L. Brown, "A correlation coefficient for modal vector analysis",
//! *Proc. 1st IMAC*, 1982 (MAC); M. Dowell, P. Jarratt, "A modified regula falsi method for
//! computing the root of an equation", *BIT* 11 (1971) (the Illinois method); the reduction:
//! R. R. Craig, A. J. Kurdila, *Fundamentals of Structural Dynamics*, 2nd ed., Wiley 2006, ch. 17
//! (mode-acceleration / static correction), and for the two-sided Ritz error, F. Tisseur,
//! K. Meerbergen, "The quadratic eigenvalue problem", *SIAM Review* 43 (2001) §3 and §6. Theory in
//! docs/theory.md §5.

mod continuation;

use std::cell::RefCell;
use std::f64::consts::TAU;

use faer::{c64, Mat};
use serde::Serialize;

use super::critical::scaled_cholesky;
pub use super::Whirl;
use crate::assembly::{Frame, FrameMatrices, Matrix};
use crate::numerics::eigen::{self, EigenError, EigenPair};
use crate::numerics::{report_progress, BandLu, Pencil};
use continuation::Start;

/// One tracked mode across the speeds.
#[derive(Clone, Debug, Serialize)]
pub struct Branch {
    /// The whirl at the first speed, kept as tracked (a backward branch that passes through zero
    /// frequency stays `Backward`).
    pub whirl: Whirl,
    /// Damped natural frequency |Im λ|/2π at each speed [Hz].
    pub frequency_hz: Vec<f64>,
    /// Logarithmic decrement −2π Re λ/|Im λ| at each speed (infinite for a real λ).
    pub log_dec: Vec<f64>,
}

/// A branch crossing an excitation line h·Ω/2π.
#[derive(Clone, Debug, Serialize)]
pub struct CriticalSpeed {
    pub speed_rad_s: f64,
    pub speed_rpm: f64,
    /// The branch's frequency there, h·Ω/2π [Hz].
    pub frequency_hz: f64,
    pub whirl: Whirl,
    /// Index into `CampbellResult::branches`.
    pub branch: usize,
    /// The excitation order h.
    pub harmonic: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct CampbellResult {
    pub speeds_rad_s: Vec<f64>,
    pub harmonics: Vec<f64>,
    /// Ascending by frequency at the first speed, forward before backward where equal.
    pub branches: Vec<Branch>,
    /// Ascending by speed (then branch, then harmonic).
    pub critical_speeds: Vec<CriticalSpeed>,
}

/// How the eigenproblem at each speed is solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// `Reduced` where its basis has at most half the DOFs, `Full` otherwise.
    Auto,
    /// All 2n eigenpairs of the full problem at every speed.
    Full,
    /// Rayleigh–Ritz on the reduced basis, enlarged until every tracked eigenvalue is within
    /// `REDUCED_TOLERANCE` (the full problem once the basis would reach n).
    Reduced,
}

/// Accepted estimated relative error |δλ|/|λ| of a tracked eigenvalue on the reduced basis.
pub const REDUCED_TOLERANCE: f64 = 1e-6;
/// At most this many basis enlargements before the full problem is solved.
const REDUCED_LEVELS: usize = 4;
/// A tracked |λ| above this fraction of the first undamped frequency outside the basis voids the
/// error estimate (K0⁻¹ would no longer approximate P(λ)⁻¹ on the complement).
const COMPLEMENT_MARGIN: f64 = 0.7;
/// A basis vector whose norm falls below this fraction on orthogonalisation is dropped.
const DEFLATION: f64 = 1e-10;

/// A continued eigenpair is accepted only if it scores at least this (MAC − relative distance)
/// against its own branch; otherwise the speed is solved in full.
const CONTINUATION_SCORE: f64 = 0.9;
/// Continued eigenvalues of two branches this close (relative) are one: solved in full.
const CONTINUATION_DISTINCT: f64 = 1e-6;

/// At most this many eigen solves refine one crossing.
const REFINE_STEPS: usize = 4;
/// A refinement stops when the next estimate moves by less than this, relative.
const REFINE_TOLERANCE: f64 = 1e-10;
/// Below this MAC with both bracket shapes the refinement has lost the branch and keeps the
/// interpolated estimate.
const REFINE_MIN_MAC: f64 = 0.5;
/// |Im λ| ≤ this × |λ| is a real eigenvalue.
const REAL_TOLERANCE: f64 = 1e-9;
/// Frequencies this close (relative) count as equal when ordering the branches.
const TIE_TOLERANCE: f64 = 1e-8;

/// The Campbell diagram of `fixed`, the FIXED-frame matrices (`System::in_frame(Frame::Fixed)`;
/// rotating-frame matrices are accepted too, their eigenvalues shifted by +jΩ), at `speeds`
/// (ascending, rad/s). The `count` lowest modes by frequency at the first speed are followed,
/// each as a forward and a backward branch (an isotropic rotor has both at every speed; at rest
/// the pair has equal |ω|): the `count` forward and `count` backward eigenvalues of least
/// |Im λ|. At each next speed the branches are matched into the 2·count + 4 eigenvalues of
/// least |λ| of each sign of Im λ. `harmonics` are the excitation orders h of the lines h·Ω/2π
/// (1 = synchronous); every crossing of a branch with a line is a `CriticalSpeed`.
///
/// Solver: `Method::Auto` (see `campbell_with`): the reduced basis of r vectors where r ≤ n/2
/// (its eigenvalues within an estimated `REDUCED_TOLERANCE` of the full problem's), the full
/// problem otherwise. Cost: O(n³) once for the basis and one dense eigen-decomposition (2r × 2r,
/// or 2n × 2n) at the first speed; per further speed, per branch, about one band factorisation
/// (O(r³) reduced, O(n·b²) full) and two solves, the checks O(branches² × r) and the error
/// estimates O(branches × r²) — or, where the continuation is ambiguous, one dense
/// eigen-decomposition; at most `REFINE_STEPS` more solves per crossing.
///
/// Errors: `StiffnessSingular` when K0 is singular (an unsupported rotor: a rigid-body mode),
/// and whatever `eigen::eigenpairs` reports at a speed.
pub fn campbell(
    fixed: &FrameMatrices,
    speeds: &[f64],
    count: usize,
    harmonics: &[f64],
) -> Result<CampbellResult, EigenError> {
    campbell_with(fixed, speeds, count, harmonics, Method::Auto)
}

/// [`campbell`], telling `on_progress` the fraction of the speeds done (a reduced basis that
/// fails its error check starts the count again with a larger one).
pub fn campbell_with_progress(
    fixed: &FrameMatrices,
    speeds: &[f64],
    count: usize,
    harmonics: &[f64],
    on_progress: &mut dyn FnMut(f64),
) -> Result<CampbellResult, EigenError> {
    Ok(run(
        fixed,
        speeds,
        count,
        harmonics,
        Method::Auto,
        REDUCED_TOLERANCE,
        on_progress,
    )?
    .0)
}

/// `campbell` with the solver chosen: `Method::Full` for the dense problem at every speed,
/// `Method::Reduced` to force the reduced basis (as `Auto` does where it has at most half the
/// DOFs). The reduced basis starts with count + 4 modes at rest and the static corrections of the
/// lowest `count`, and grows by as many (at most `REDUCED_LEVELS` times, and never to n) until
/// every tracked eigenvalue at every speed and crossing passes the error estimate; otherwise the
/// full problem is solved.
pub fn campbell_with(
    fixed: &FrameMatrices,
    speeds: &[f64],
    count: usize,
    harmonics: &[f64],
    method: Method,
) -> Result<CampbellResult, EigenError> {
    Ok(run(fixed, speeds, count, harmonics, method, REDUCED_TOLERANCE, &mut |_| {})?.0)
}

/// `campbell_with` at a given tolerance of the reduced basis, and the size of the basis used
/// (`None`: the full problem).
fn run(
    fixed: &FrameMatrices,
    speeds: &[f64],
    count: usize,
    harmonics: &[f64],
    method: Method,
    tolerance: f64,
    on_progress: &mut dyn FnMut(f64),
) -> Result<(CampbellResult, Option<usize>), EigenError> {
    if speeds.is_empty() || count == 0 {
        let empty = CampbellResult {
            speeds_rad_s: speeds.to_vec(),
            harmonics: harmonics.to_vec(),
            branches: Vec::new(),
            critical_speeds: Vec::new(),
        };
        return Ok((empty, None));
    }
    // A rigid-body mode (K0 singular) has λ = 0 at rest, where the shift-invert solver breaks
    // down; say so rather than return its rounding noise as frequencies.
    let stiffness = Stiffness::new(&fixed.k0)?;
    // The modes at rest need M positive definite; `Auto` then falls back to the full problem.
    let modes = match method {
        Method::Full => None,
        Method::Auto => RestModes::new(fixed).ok(),
        Method::Reduced => Some(RestModes::new(fixed)?),
    };
    for level in 1..=REDUCED_LEVELS {
        let Some(modes) = &modes else { break };
        let Some(basis) = Basis::new(fixed, &stiffness, modes, count, level) else {
            break;
        };
        let size = basis.len();
        if method == Method::Auto && 2 * size > fixed.len() {
            break;
        }
        let solver = Solver::reduced(fixed, basis, tolerance);
        if let Some(result) = sweep(&solver, speeds, count, harmonics, on_progress)? {
            return Ok((result, Some(size)));
        }
    }
    let solver = Solver::full(fixed);
    let result = sweep(&solver, speeds, count, harmonics, on_progress)?.expect("the full problem is always accepted");
    Ok((result, None))
}

/// The diagram with one solver; `None` when a reduced solution missed `REDUCED_TOLERANCE`.
fn sweep(
    solver: &Solver,
    speeds: &[f64],
    count: usize,
    harmonics: &[f64],
    on_progress: &mut dyn FnMut(f64),
) -> Result<Option<CampbellResult>, EigenError> {
    let mut result = CampbellResult {
        speeds_rad_s: speeds.to_vec(),
        harmonics: harmonics.to_vec(),
        branches: Vec::new(),
        critical_speeds: Vec::new(),
    };
    let first = speeds[0];
    let mut tracks = start(solver.pairs(first)?, first, count);
    if !tracks.iter().all(|t| solver.accurate(first, t.lambda, &t.shape)) {
        return Ok(None);
    }
    let pool_size = 2 * count + 4;
    let mut brackets = Vec::new();
    for (i, &omega) in speeds.iter().enumerate().skip(1) {
        report_progress(on_progress, i, speeds.len());
        let predicted: Vec<c64> = tracks.iter().map(|t| t.predict(omega)).collect();
        let (chosen, starts): (Vec<EigenPair>, Vec<Option<Start>>) = match continued(solver, omega, &tracks, &predicted)
        {
            Some(pairs) => pairs.into_iter().map(|(p, s)| (p, Some(s))).unzip(),
            None => {
                let pairs = matched(solver, omega, &tracks, &predicted, pool_size)?;
                let starts = pairs.iter().map(|_| None).collect();
                (pairs, starts)
            }
        };
        if !chosen.iter().all(|p| solver.accurate(omega, p.lambda, &p.shape)) {
            return Ok(None);
        }
        for (b, ((track, next), start)) in tracks.iter_mut().zip(&chosen).zip(starts).enumerate() {
            for &h in harmonics {
                let (ga, gb) = (offset(track.lambda, track.speed, h), offset(next.lambda, omega, h));
                if ga == 0.0 {
                    brackets.push(Crossing::Exact {
                        branch: b,
                        harmonic: h,
                        speed: track.speed,
                    });
                } else if ga * gb < 0.0 {
                    brackets.push(Crossing::Bracket(Bracket {
                        branch: b,
                        harmonic: h,
                        a: Point {
                            speed: track.speed,
                            lambda: track.lambda,
                            shape: track.shape.clone(),
                        },
                        b: Point {
                            speed: omega,
                            lambda: next.lambda,
                            shape: next.shape.clone(),
                        },
                    }));
                }
            }
            track.advance(omega, next, start);
        }
    }
    for (b, track) in tracks.iter().enumerate() {
        for &h in harmonics {
            if offset(track.lambda, track.speed, h) == 0.0 {
                brackets.push(Crossing::Exact {
                    branch: b,
                    harmonic: h,
                    speed: track.speed,
                });
            }
        }
    }
    for crossing in brackets {
        let (branch, harmonic, speed) = match crossing {
            Crossing::Exact {
                branch,
                harmonic,
                speed,
            } => (branch, harmonic, speed),
            Crossing::Bracket(br) => match refine(solver, &br)? {
                Some(speed) => (br.branch, br.harmonic, speed),
                None => return Ok(None),
            },
        };
        result.critical_speeds.push(CriticalSpeed {
            speed_rad_s: speed,
            speed_rpm: speed * 60.0 / TAU,
            frequency_hz: harmonic * speed / TAU,
            whirl: tracks[branch].whirl,
            branch,
            harmonic,
        });
    }
    result.critical_speeds.sort_by(|x, y| {
        x.speed_rad_s
            .total_cmp(&y.speed_rad_s)
            .then(x.branch.cmp(&y.branch))
            .then(x.harmonic.total_cmp(&y.harmonic))
    });
    result.branches = tracks
        .into_iter()
        .map(|t| Branch {
            whirl: t.whirl,
            frequency_hz: t.frequency_hz,
            log_dec: t.log_dec,
        })
        .collect();
    Ok(Some(result))
}

/// The branches' eigenpairs at Ω from the full solve: all eigenpairs, the pool, the greedy
/// assignment (module doc).
fn matched(
    solver: &Solver,
    omega: f64,
    tracks: &[Track],
    predicted: &[c64],
    pool_size: usize,
) -> Result<Vec<EigenPair>, EigenError> {
    let pairs = solver.pairs(omega)?;
    let pool = pool(&pairs, pool_size, tracks.len());
    let candidates: Vec<&EigenPair> = pool.iter().map(|&i| &pairs[i]).collect();
    let shapes: Vec<&[c64]> = tracks.iter().map(|t| t.shape.as_slice()).collect();
    let chosen = assign(&shapes, predicted, &candidates);
    Ok(chosen.into_iter().map(|c| candidates[c].clone()).collect())
}

/// The branches' eigenpairs at Ω by continuation (each from its prediction and last shape), or
/// `None` unless the result is what the full solve's assignment would pick among them: every
/// pair scores at least `CONTINUATION_SCORE` against its own branch, and more than any other
/// branch scores against any other pair — so the greedy assignment is branch b to pair b — and no
/// two branches reached one eigenvalue.
fn continued(solver: &Solver, omega: f64, tracks: &[Track], predicted: &[c64]) -> Option<Vec<(EigenPair, Start)>> {
    let mut results = Vec::with_capacity(tracks.len());
    for (t, &guess) in tracks.iter().zip(predicted) {
        let fresh;
        let start = match &t.start {
            Some(s) => s,
            None => {
                fresh = solver.start(&t.shape)?;
                &fresh
            }
        };
        results.push(solver.pair_near(omega, guess, start)?);
    }
    let pairs: Vec<&EigenPair> = results.iter().map(|(p, _)| p).collect();
    let score =
        |b: usize, c: usize| mac(&tracks[b].shape, &pairs[c].shape) - relative_distance(pairs[c].lambda, predicted[b]);
    let floor = (0..pairs.len()).map(|b| score(b, b)).fold(f64::INFINITY, f64::min);
    if floor < CONTINUATION_SCORE {
        return None;
    }
    // |a − b| / (|a| + |b|) from precomputed moduli: the bound below is evaluated for every pair.
    let (found, guessed): (Vec<f64>, Vec<f64>) = (0..pairs.len())
        .map(|i| (pairs[i].lambda.norm(), predicted[i].norm()))
        .unzip();
    let distance = |a: c64, b: c64, scale: f64| (a - b).norm_sqr().sqrt() / scale;
    for b in 0..tracks.len() {
        for c in (0..pairs.len()).filter(|&c| c != b) {
            // MAC ≤ 1 bounds the score: most pairs are decided by λ alone (the margin covers
            // the rounding of the shortcut).
            let bound = 1.0 - distance(pairs[c].lambda, predicted[b], found[c] + guessed[b]);
            if bound >= floor - 1e-12 && score(b, c) >= floor {
                return None;
            }
            if b < c && distance(pairs[b].lambda, pairs[c].lambda, found[b] + found[c]) <= CONTINUATION_DISTINCT {
                return None;
            }
        }
    }
    Some(results)
}

/// The modal assurance criterion |aᴴb|² / (‖a‖²‖b‖²), in [0, 1]; 0 for a zero vector.
pub fn mac(a: &[c64], b: &[c64]) -> f64 {
    let (mut ab, mut aa, mut bb) = (c64::new(0.0, 0.0), 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        ab += x.conj() * y;
        aa += x.norm_sqr();
        bb += y.norm_sqr();
    }
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab.norm_sqr() / (aa * bb)
    }
}

/// The whirl of an eigenvalue in the fixed frame.
pub fn whirl_of(lambda: c64) -> Whirl {
    if lambda.im.abs() <= REAL_TOLERANCE * lambda.norm() {
        Whirl::Real
    } else if lambda.im > 0.0 {
        Whirl::Forward
    } else {
        Whirl::Backward
    }
}

fn frequency_hz(lambda: c64) -> f64 {
    lambda.im.abs() / TAU
}

fn log_dec(lambda: c64) -> f64 {
    -TAU * lambda.re / lambda.im.abs()
}

/// f_branch − hΩ/2π [Hz].
fn offset(lambda: c64, speed: f64, harmonic: f64) -> f64 {
    frequency_hz(lambda) - harmonic * speed / TAU
}

/// All eigenpairs at Ω with fixed-frame eigenvalues.
fn fixed_pairs(fm: &FrameMatrices, omega: f64) -> Result<Vec<EigenPair>, EigenError> {
    let mut pairs = eigen::eigenpairs(fm, omega)?;
    if fm.frame == Frame::Rotating {
        for p in &mut pairs {
            p.lambda.im += omega;
        }
    }
    Ok(pairs)
}

/// The eigenpairs at a speed: of the full problem (shapes over the n DOFs), or of the reduced
/// one (shapes y over the basis; V orthonormal, so MAC(y, z) = MAC(Vy, Vz)); each with its
/// banded pencil for the continuation step.
enum Solver<'a> {
    Full {
        fm: &'a FrameMatrices,
        pencil: Pencil,
        workspace: RefCell<BandLu>,
    },
    Reduced {
        fm: &'a FrameMatrices,
        basis: Box<Basis>,
        pencil: Pencil,
        workspace: RefCell<BandLu>,
        /// The accepted estimated |δλ|/|λ|.
        tolerance: f64,
    },
}

impl<'a> Solver<'a> {
    fn full(fm: &'a FrameMatrices) -> Solver<'a> {
        let pencil = Pencil::new(fm);
        Solver::Full {
            fm,
            workspace: RefCell::new(pencil.workspace()),
            pencil,
        }
    }

    fn reduced(fm: &'a FrameMatrices, basis: Basis, tolerance: f64) -> Solver<'a> {
        let pencil = Pencil::new(&basis.reduced);
        Solver::Reduced {
            fm,
            workspace: RefCell::new(pencil.workspace()),
            pencil,
            basis: Box::new(basis),
            tolerance,
        }
    }
}

impl Solver<'_> {
    fn pairs(&self, omega: f64) -> Result<Vec<EigenPair>, EigenError> {
        match self {
            Solver::Full { fm, .. } => fixed_pairs(fm, omega),
            Solver::Reduced { basis, .. } => fixed_pairs(&basis.reduced, omega),
        }
    }

    /// The banded pencil of the problem solved, and a factorisation workspace for it.
    fn pencil(&self) -> (&Pencil, &RefCell<BandLu>) {
        match self {
            Solver::Full { pencil, workspace, .. } | Solver::Reduced { pencil, workspace, .. } => (pencil, workspace),
        }
    }

    /// A continuation start at a shape of this solver's (`None` for a zero shape).
    fn start(&self, shape: &[c64]) -> Option<Start> {
        Start::new(self.pencil().0, shape)
    }

    /// The eigenpair at Ω that continuation from λ (fixed frame) and `start` reaches, or `None`.
    fn pair_near(&self, omega: f64, lambda: c64, start: &Start) -> Option<(EigenPair, Start)> {
        let frame = match self {
            Solver::Full { fm, .. } => fm.frame,
            Solver::Reduced { basis, .. } => basis.reduced.frame,
        };
        let shift = match frame {
            Frame::Fixed => c64::new(0.0, 0.0),
            Frame::Rotating => c64::new(0.0, omega),
        };
        let (pencil, workspace) = self.pencil();
        let lu = &mut workspace.borrow_mut();
        let (mut pair, end) = continuation::eigenpair_near(pencil, lu, omega, lambda - shift, start)?;
        pair.lambda += shift;
        Some((pair, end))
    }

    /// Whether the (fixed-frame) eigenpair at Ω is within the tolerance of the full problem's;
    /// always for the full problem.
    fn accurate(&self, omega: f64, lambda: c64, shape: &[c64]) -> bool {
        match self {
            Solver::Full { .. } => true,
            Solver::Reduced {
                fm, basis, tolerance, ..
            } => {
                let frame_lambda = match fm.frame {
                    Frame::Fixed => lambda,
                    Frame::Rotating => lambda - c64::new(0.0, omega),
                };
                basis.error(omega, frame_lambda, shape) <= *tolerance
            }
        }
    }
}

/// K0 = S⁻¹LLᵀS⁻¹ (the unit-diagonal Cholesky factor of `critical::scaled_cholesky`).
struct Stiffness {
    scale: Vec<f64>,
    l: Mat<f64>,
}

impl Stiffness {
    fn new(k0: &Matrix) -> Result<Stiffness, EigenError> {
        let (scale, l) = scaled_cholesky(k0)?;
        Ok(Stiffness { scale, l })
    }

    /// K0⁻¹X, column by column.
    fn solve(&self, x: &Mat<f64>) -> Mat<f64> {
        let mut y = Mat::from_fn(x.nrows(), x.ncols(), |i, j| x[(i, j)] * self.scale[i]);
        self.l.as_ref().solve_lower_triangular_in_place(y.as_mut());
        self.l.as_ref().transpose().solve_upper_triangular_in_place(y.as_mut());
        Mat::from_fn(x.nrows(), x.ncols(), |i, j| y[(i, j)] * self.scale[i])
    }
}

/// The undamped modes at rest, K0 φ = ω² M φ: all n, ascending, M-orthonormal.
struct RestModes {
    shapes: Mat<f64>,
    omega2: Vec<f64>,
}

impl RestModes {
    fn new(fm: &FrameMatrices) -> Result<RestModes, EigenError> {
        let (omega2, shapes) = eigen::undamped_modes(&fm.m.to_dense(), &fm.k0.to_dense())?;
        Ok(RestModes { shapes, omega2 })
    }
}

/// The reduced basis and the frame's matrices projected on it.
struct Basis {
    /// V, n × r, orthonormal columns.
    v: Mat<f64>,
    /// VᵀXV for the frame's six matrices.
    reduced: FrameMatrices,
    /// The residual's Gram matrices H_ab = (X_aV)ᵀK0⁻¹(X_bV), a ≤ b, for the nonzero ones of
    /// X = M, C, G, K0, K1, K2 (indices into `Basis::coefficients`).
    gram: Vec<(usize, usize, Mat<f64>)>,
    /// The first undamped frequency² at rest outside the basis's modes (∞ if none).
    complement_omega2: f64,
}

impl Basis {
    /// Level ℓ: the ℓ(count + 4) lowest modes at rest and the static corrections K0⁻¹XΦ of the
    /// ℓ·count lowest, for X = C, G, K1, K2 (zero ones skipped). `None` when the modes alone
    /// would reach the n DOFs (the full problem is then as cheap and exact).
    fn new(fm: &FrameMatrices, stiffness: &Stiffness, modes: &RestModes, count: usize, level: usize) -> Option<Basis> {
        let n = fm.len();
        let p = level * (count + 4);
        if p >= n {
            return None;
        }
        let q = (level * count).min(p);
        let phi = modes.shapes.subcols(0, p).to_owned();
        let mut columns: Vec<Vec<f64>> = (0..p).map(|j| phi.col(j).iter().copied().collect()).collect();
        for x in [&fm.c, &fm.g, &fm.k1, &fm.k2] {
            if x.norm_max() == 0.0 {
                continue;
            }
            let xphi = x.to_dense() * phi.subcols(0, q);
            let e = stiffness.solve(&xphi);
            columns.extend((0..q).map(|j| e.col(j).iter().copied().collect::<Vec<f64>>()));
        }
        let v = orthonormal(columns, n);
        if v.ncols() >= n {
            return None;
        }
        let all = [&fm.m, &fm.c, &fm.g, &fm.k0, &fm.k1, &fm.k2];
        let products: Vec<Option<Mat<f64>>> = all
            .iter()
            .map(|x| {
                if x.norm_max() == 0.0 {
                    None
                } else {
                    Some(x.to_dense() * &v)
                }
            })
            .collect();
        let reduced: Vec<Mat<f64>> = products
            .iter()
            .map(|xv| match xv {
                Some(xv) => {
                    let r = v.transpose() * xv;
                    Mat::from_fn(r.nrows(), r.ncols(), |i, j| 0.5 * (r[(i, j)] + r[(j, i)]))
                }
                None => Mat::zeros(v.ncols(), v.ncols()),
            })
            .collect();
        let solved: Vec<Option<Mat<f64>>> = products
            .iter()
            .map(|xv| xv.as_ref().map(|xv| stiffness.solve(xv)))
            .collect();
        let mut gram = Vec::new();
        for (a, xa) in products.iter().enumerate() {
            for (b, zb) in solved.iter().enumerate().skip(a) {
                if let (Some(xa), Some(zb)) = (xa, zb) {
                    gram.push((a, b, xa.transpose() * zb));
                }
            }
        }
        let [m, c, g, k0, k1, k2]: [Matrix; 6] = reduced
            .iter()
            .map(Matrix::from_dense)
            .collect::<Vec<_>>()
            .try_into()
            .ok()?;
        let reduced = FrameMatrices {
            frame: fm.frame,
            m,
            c,
            g,
            k0,
            k1,
            k2,
        };
        let complement_omega2 = modes.omega2.get(p).copied().unwrap_or(f64::INFINITY);
        Some(Basis {
            v,
            reduced,
            gram,
            complement_omega2,
        })
    }

    fn len(&self) -> usize {
        self.v.ncols()
    }

    /// The estimated relative error |δλ|/|λ| of the Ritz pair (λ in the frame, y the reduced
    /// shape) at Ω: δλ ≈ −rᵀK0⁻¹r / yᵀP′_r(λ)y with r = P(λ)Vy (first order in r, whose size is
    /// that of the basis error, so δλ is second order). With P(λ) = Σ a_X X, rᵀK0⁻¹r =
    /// Σ_ab a_a a_b yᵀH_ab y from the precomputed Gram matrices: O(r²) per estimate. Its rounding
    /// (~1e-16 of the terms, ~|λ|²) is far below `REDUCED_TOLERANCE`. Infinite where the estimate
    /// does not hold.
    fn error(&self, omega: f64, lambda: c64, y: &[c64]) -> f64 {
        if lambda.norm_sqr() > COMPLEMENT_MARGIN * COMPLEMENT_MARGIN * self.complement_omega2 {
            return f64::INFINITY;
        }
        let j = c64::new(0.0, 1.0);
        // P(λ) = λ²M + λ(C + jΩG) + K0 + jΩK1 + Ω²K2, in the order of `gram`'s indices.
        let coefficients = [
            lambda * lambda,
            lambda,
            lambda * j * omega,
            c64::new(1.0, 0.0),
            j * omega,
            c64::new(omega * omega, 0.0),
        ];
        let form = |h: &Mat<f64>| -> c64 {
            let mut s = c64::new(0.0, 0.0);
            for (col, &yb) in y.iter().enumerate() {
                let mut t = c64::new(0.0, 0.0);
                for (&ya, &x) in y.iter().zip(h.col(col).iter()) {
                    t += ya * x;
                }
                s += t * yb;
            }
            s
        };
        let mut numerator = c64::new(0.0, 0.0);
        for (a, b, h) in &self.gram {
            let weight = if a == b { 1.0 } else { 2.0 };
            numerator += coefficients[*a] * coefficients[*b] * form(h) * weight;
        }
        // P′(λ) = 2λM + C + jΩG on the basis; yᵀ(·)y without conjugation (P is complex symmetric).
        let fm = &self.reduced;
        let denominator =
            lambda * 2.0 * form(&fm.m.to_dense()) + form(&fm.c.to_dense()) + j * omega * form(&fm.g.to_dense());
        let error = (numerator / denominator).norm() / lambda.norm();
        if error.is_finite() {
            error
        } else {
            f64::INFINITY
        }
    }
}

/// Orthonormal columns spanning `columns` (modified Gram–Schmidt, twice; a column that loses all
/// but `DEFLATION` of its norm is dependent and dropped).
fn orthonormal(columns: Vec<Vec<f64>>, n: usize) -> Mat<f64> {
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let mut out: Vec<Vec<f64>> = Vec::new();
    for mut c in columns {
        let before = dot(&c, &c).sqrt();
        if before == 0.0 || !before.is_finite() {
            continue;
        }
        for _ in 0..2 {
            for u in &out {
                let t = dot(u, &c);
                for (ci, ui) in c.iter_mut().zip(u) {
                    *ci -= t * ui;
                }
            }
        }
        let after = dot(&c, &c).sqrt();
        if after > DEFLATION * before {
            for ci in &mut c {
                *ci /= after;
            }
            out.push(c);
        }
    }
    Mat::from_fn(n, out.len(), |i, j| out[j][i])
}

/// A branch being followed.
struct Track {
    whirl: Whirl,
    speed: f64,
    lambda: c64,
    shape: Vec<c64>,
    /// Speed and λ one step back, for the linear prediction.
    previous: Option<(f64, c64)>,
    /// Where the continuation left off at this speed (`None` after a full solve).
    start: Option<Start>,
    frequency_hz: Vec<f64>,
    log_dec: Vec<f64>,
}

impl Track {
    fn new(whirl: Whirl, speed: f64, pair: EigenPair) -> Track {
        Track {
            whirl,
            speed,
            lambda: pair.lambda,
            frequency_hz: vec![frequency_hz(pair.lambda)],
            log_dec: vec![log_dec(pair.lambda)],
            shape: pair.shape,
            previous: None,
            start: None,
        }
    }

    /// λ extrapolated linearly to `omega` from the last two speeds.
    fn predict(&self, omega: f64) -> c64 {
        match self.previous {
            Some((s, l)) if s != self.speed => {
                self.lambda + (self.lambda - l) * ((omega - self.speed) / (self.speed - s))
            }
            _ => self.lambda,
        }
    }

    fn advance(&mut self, omega: f64, pair: &EigenPair, start: Option<Start>) {
        self.previous = Some((self.speed, self.lambda));
        self.start = start;
        self.speed = omega;
        self.lambda = pair.lambda;
        self.shape.clone_from(&pair.shape);
        self.frequency_hz.push(frequency_hz(pair.lambda));
        self.log_dec.push(log_dec(pair.lambda));
    }
}

/// The starting branches: the `count` forward and `count` backward eigenvalues of least |Im λ|
/// (real ones filling in where a sense has fewer than `count`), ordered by frequency, forward
/// first among equal frequencies.
fn start(pairs: Vec<EigenPair>, speed: f64, count: usize) -> Vec<Track> {
    let mut by_whirl: [Vec<(Whirl, EigenPair)>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for p in pairs {
        let w = whirl_of(p.lambda);
        by_whirl[rank(w)].push((w, p));
    }
    for (k, list) in by_whirl.iter_mut().enumerate() {
        list.sort_by(|(_, a), (_, b)| {
            let key = |l: c64| if k == 2 { l.norm() } else { l.im.abs() };
            key(a.lambda)
                .total_cmp(&key(b.lambda))
                .then(a.lambda.re.total_cmp(&b.lambda.re))
        });
    }
    let [forward, backward, real] = by_whirl;
    let missing = count.saturating_sub(forward.len()) + count.saturating_sub(backward.len());
    let mut chosen: Vec<(Whirl, EigenPair)> = forward.into_iter().take(count).collect();
    chosen.extend(backward.into_iter().take(count));
    chosen.extend(real.into_iter().take(missing));
    // Ascending frequency; within a run of equal frequencies (an isotropic rotor's forward and
    // backward pair at rest), forward, backward, real.
    chosen.sort_by(|(_, a), (_, b)| frequency_hz(a.lambda).total_cmp(&frequency_hz(b.lambda)));
    let mut ordered = Vec::with_capacity(chosen.len());
    let mut run: Vec<(Whirl, EigenPair)> = Vec::new();
    for item in chosen {
        if let Some((_, last)) = run.last() {
            let (f0, f1) = (frequency_hz(last.lambda), frequency_hz(item.1.lambda));
            if f1 - f0 > TIE_TOLERANCE * f1.abs().max(f0.abs()) {
                flush(&mut run, &mut ordered);
            }
        }
        run.push(item);
    }
    flush(&mut run, &mut ordered);
    ordered.into_iter().map(|(w, p)| Track::new(w, speed, p)).collect()
}

fn flush(run: &mut Vec<(Whirl, EigenPair)>, out: &mut Vec<(Whirl, EigenPair)>) {
    run.sort_by_key(|(w, _)| rank(*w)); // stable: frequency order kept within a whirl
    out.append(run);
}

fn rank(w: Whirl) -> usize {
    match w {
        Whirl::Forward | Whirl::Standing => 0,
        Whirl::Backward => 1,
        Whirl::Real => 2,
    }
}

/// Indices of the candidates at a speed: the `per_sign` eigenvalues of least |λ| with Im λ ≥ 0
/// and those with Im λ < 0; all of them if that is fewer than the `branches` to match.
fn pool(pairs: &[EigenPair], per_sign: usize, branches: usize) -> Vec<usize> {
    let mut up: Vec<usize> = (0..pairs.len()).filter(|&i| pairs[i].lambda.im >= 0.0).collect();
    let mut down: Vec<usize> = (0..pairs.len()).filter(|&i| pairs[i].lambda.im < 0.0).collect();
    let by_modulus = |a: &usize, b: &usize| pairs[*a].lambda.norm().total_cmp(&pairs[*b].lambda.norm());
    up.sort_by(by_modulus);
    down.sort_by(by_modulus);
    up.truncate(per_sign);
    down.truncate(per_sign);
    up.extend(down);
    if up.len() < branches {
        return (0..pairs.len()).collect();
    }
    up
}

/// |a − b| / (|a| + |b|), in [0, 1].
fn relative_distance(a: c64, b: c64) -> f64 {
    let scale = a.norm() + b.norm();
    if scale == 0.0 {
        0.0
    } else {
        (a - b).norm() / scale
    }
}

/// Greedy assignment of branches (their shapes and predicted λ) to distinct candidates by the
/// score MAC − relative distance: the best pair first. Returns the candidate of each branch
/// (`candidates.len() ≥ shapes.len()`).
fn assign(shapes: &[&[c64]], predicted: &[c64], candidates: &[&EigenPair]) -> Vec<usize> {
    let mut scored = Vec::with_capacity(shapes.len() * candidates.len());
    for (b, (shape, &guess)) in shapes.iter().zip(predicted).enumerate() {
        for (c, cand) in candidates.iter().enumerate() {
            let s = mac(shape, &cand.shape) - relative_distance(cand.lambda, guess);
            scored.push((s, b, c));
        }
    }
    scored.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let mut chosen = vec![usize::MAX; shapes.len()];
    let mut taken = vec![false; candidates.len()];
    let mut left = shapes.len();
    for (_, b, c) in scored {
        if left == 0 {
            break;
        }
        if chosen[b] == usize::MAX && !taken[c] {
            chosen[b] = c;
            taken[c] = true;
            left -= 1;
        }
    }
    chosen
}

/// A branch's state at one speed.
struct Point {
    speed: f64,
    lambda: c64,
    shape: Vec<c64>,
}

struct Bracket {
    branch: usize,
    harmonic: f64,
    a: Point,
    b: Point,
}

enum Crossing {
    /// The branch lies exactly on the line at a computed speed.
    Exact {
        branch: usize,
        harmonic: f64,
        speed: f64,
    },
    Bracket(Bracket),
}

/// The crossing speed in a bracket: linear interpolation, then Illinois regula-falsi steps, each
/// evaluating the branch at the estimate (the eigenpair best matched to the bracket's shapes and
/// the interpolated λ). The bracket always contains the root. `None` when a reduced solution
/// there missed `REDUCED_TOLERANCE`.
fn refine(solver: &Solver, br: &Bracket) -> Result<Option<f64>, EigenError> {
    let h = br.harmonic;
    let (mut a, mut b) = (
        Point {
            speed: br.a.speed,
            lambda: br.a.lambda,
            shape: br.a.shape.clone(),
        },
        Point {
            speed: br.b.speed,
            lambda: br.b.lambda,
            shape: br.b.shape.clone(),
        },
    );
    let (mut ga, mut gb) = (offset(a.lambda, a.speed, h), offset(b.lambda, b.speed, h));
    let secant = |a: f64, ga: f64, b: f64, gb: f64| (a * gb - b * ga) / (gb - ga);
    let mut x = secant(a.speed, ga, b.speed, gb);
    let mut kept = 0i8; // which end the last two steps kept (Illinois: halve its g when repeated)
    for _ in 0..REFINE_STEPS {
        let t = (x - a.speed) / (b.speed - a.speed);
        let guess = a.lambda + (b.lambda - a.lambda) * t;
        let score = |p: EigenPair| {
            let m = mac(&a.shape, &p.shape).max(mac(&b.shape, &p.shape));
            (m - relative_distance(p.lambda, guess), m, p)
        };
        let nearer = if t < 0.5 { &a.shape } else { &b.shape };
        let continued = solver
            .start(nearer)
            .and_then(|start| solver.pair_near(x, guess, &start))
            .map(|(p, _)| score(p))
            .filter(|(s, _, _)| *s >= CONTINUATION_SCORE);
        let best = match continued {
            Some(best) => Some(best),
            None => solver
                .pairs(x)?
                .into_iter()
                .map(score)
                .max_by(|x, y| x.0.total_cmp(&y.0)),
        };
        let Some((_, m, p)) = best else { break };
        if m < REFINE_MIN_MAC {
            break;
        }
        if !solver.accurate(x, p.lambda, &p.shape) {
            return Ok(None);
        }
        let gx = offset(p.lambda, x, h);
        if gx == 0.0 {
            return Ok(Some(x));
        }
        let here = Point {
            speed: x,
            lambda: p.lambda,
            shape: p.shape,
        };
        if (gx < 0.0) == (ga < 0.0) {
            a = here;
            ga = gx;
            if kept == 1 {
                gb *= 0.5;
            }
            kept = 1;
        } else {
            b = here;
            gb = gx;
            if kept == -1 {
                ga *= 0.5;
            }
            kept = -1;
        }
        let next = secant(a.speed, ga, b.speed, gb);
        let done = (next - x).abs() <= REFINE_TOLERANCE * x.abs().max(f64::MIN_POSITIVE);
        x = next;
        if done {
            break;
        }
    }
    Ok(Some(x))
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::assembly::assemble;
    use crate::resolve::MemoryLoader;

    /// The heavily damped two-disk rotor of benches/analysis.rs with 12 shaft elements (n = 26).
    fn two_disk() -> FrameMatrices {
        let text = "use std::materials::steel
            rotor bench {
                node a at 0 m
                node d1 at 0.5 m
                node d2 at 1 m
                node b at 1.5 m
                shaft a -> d1 { diameter: 50 mm, material: steel, elements: 4 }
                shaft d1 -> d2 { diameter: 50 mm, material: steel, elements: 4 }
                shaft d2 -> b { diameter: 50 mm, material: steel, elements: 4 }
                disk one at d1 { inner_radius: 25 mm, outer_radius: 140 mm, thickness: 70 mm, material: steel }
                disk two at d2 { inner_radius: 25 mm, outer_radius: 140 mm, thickness: 70 mm, material: steel }
                bearing l at a { k: 1e6 N/m, c: 2e3 N*s/m }
                bearing r at b { k: 1e6 N/m, c: 2e3 N*s/m }
            }";
        let c = crate::compile(Path::new("bench.rotor"), &MemoryLoader::single("bench.rotor", text));
        assemble(&c.model.expect("model").rotors[0]).in_frame(Frame::Fixed)
    }

    fn worst(a: &CampbellResult, b: &CampbellResult) -> f64 {
        let mut w = 0.0f64;
        for (x, y) in a.branches.iter().zip(&b.branches) {
            for (p, q) in x.frequency_hz.iter().zip(&y.frequency_hz) {
                w = w.max((p - q).abs() / q);
            }
        }
        w
    }

    /// Goal: a basis that misses the tolerance is enlarged, and in the end replaced by the full
    /// problem. Two modes to 60,000 rpm (strong gyroscopic stiffening): the first basis (6 modes
    /// and 2 × 2 corrections, r = 10) passes 1e-6 (5.0e-8 from the full problem); asked for 3e-8 it
    /// is enlarged once (12 modes and 4 × 2 corrections, 18 independent; 1.6e-8);
    /// asked for 1e-14 (below rounding) it gives way to the full problem. Each result is within
    /// its tolerance (×2 for the estimate) of the full problem.
    #[test]
    fn the_basis_grows_until_the_estimate_passes() {
        let fm = two_disk();
        let speeds: Vec<f64> = (0..13).map(|k| k as f64 * 5000.0 * TAU / 60.0).collect();
        let (full, none) = run(&fm, &speeds, 2, &[1.0], Method::Full, REDUCED_TOLERANCE, &mut |_| {}).expect("full");
        assert_eq!(none, None);
        for (tolerance, size) in [(REDUCED_TOLERANCE, Some(10)), (3e-8, Some(18)), (1e-14, None)] {
            let (result, used) =
                run(&fm, &speeds, 2, &[1.0], Method::Reduced, tolerance, &mut |_| {}).expect("reduced");
            assert_eq!(used, size, "basis used at tolerance {tolerance:e}");
            let w = worst(&result, &full);
            assert!(
                w <= 2.0 * tolerance,
                "{w:e} from the full problem at tolerance {tolerance:e}"
            );
            assert_eq!(result.critical_speeds.len(), full.critical_speeds.len());
        }
    }

    /// Goal: the continuation follows the dense solver's eigenvalues. Source: `eigen::eigenpairs`
    /// (the shift-inverted 2n × 2n problem) at every speed. Four modes of the two-disk rotor
    /// (full problem), 21 speeds to 30,000 rpm: each branch's λ (rebuilt from its frequency and
    /// log. decrement) is within 1e-8 relative of a dense eigenvalue (the dense solve's own
    /// error is ~1e-9 for the highest tracked modes).
    #[test]
    fn continued_branches_are_dense_eigenvalues() {
        let fm = two_disk();
        let speeds: Vec<f64> = (0..21).map(|k| k as f64 * 1500.0 * TAU / 60.0).collect();
        let result = campbell_with(&fm, &speeds, 4, &[1.0], Method::Full).expect("campbell");
        for (i, &omega) in speeds.iter().enumerate() {
            let dense = eigen::eigenvalues(&fm, omega).expect("dense");
            for branch in &result.branches {
                let (f, delta) = (branch.frequency_hz[i], branch.log_dec[i]);
                let im = if branch.whirl == Whirl::Backward {
                    -TAU * f
                } else {
                    TAU * f
                };
                let lambda = c64::new(-delta * f, im);
                let nearest = dense.iter().map(|l| (l - lambda).norm()).fold(f64::INFINITY, f64::min);
                assert!(
                    nearest <= 1e-8 * lambda.norm(),
                    "speed {i}: λ = {lambda}, {nearest:e} from the dense solve"
                );
            }
        }
    }
}
