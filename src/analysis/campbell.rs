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
//! References: M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, *Dynamics of Rotating
//! Machines*, Cambridge 2010, §3.6 (Campbell diagrams, forward and backward whirl, critical
//! speeds); R. J. Allemang, D. L. Brown, "A correlation coefficient for modal vector analysis",
//! *Proc. 1st IMAC*, 1982 (MAC); M. Dowell, P. Jarratt, "A modified regula falsi method for
//! computing the root of an equation", *BIT* 11 (1971) (the Illinois method). Theory in
//! docs/theory.md §5.

use std::f64::consts::TAU;

use faer::c64;
use serde::Serialize;

use super::eigen::{self, EigenError, EigenPair};
pub use super::Whirl;
use crate::assembly::{Frame, FrameMatrices};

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
/// Cost: one dense eigen-decomposition per speed, and `REFINE_STEPS` at most per crossing;
/// the tracking itself is O(branches × candidates × DOFs) per speed.
///
/// Errors: `StiffnessSingular` when K0 is singular (an unsupported rotor: a rigid-body mode),
/// and whatever `eigen::eigenpairs` reports at a speed.
pub fn campbell(
    fixed: &FrameMatrices,
    speeds: &[f64],
    count: usize,
    harmonics: &[f64],
) -> Result<CampbellResult, EigenError> {
    let mut result = CampbellResult {
        speeds_rad_s: speeds.to_vec(),
        harmonics: harmonics.to_vec(),
        branches: Vec::new(),
        critical_speeds: Vec::new(),
    };
    let Some(&first) = speeds.first() else {
        return Ok(result);
    };
    if count == 0 {
        return Ok(result);
    }
    // A rigid-body mode (K0 singular) has λ = 0 at rest, where the shift-invert solver breaks
    // down; say so rather than return its rounding noise as frequencies.
    super::critical::scaled_cholesky(&fixed.k0)?;
    let mut tracks = start(fixed_pairs(fixed, first)?, first, count);
    let pool_size = 2 * count + 4;
    let mut brackets = Vec::new();
    for &omega in &speeds[1..] {
        let pairs = fixed_pairs(fixed, omega)?;
        let pool = pool(&pairs, pool_size, tracks.len());
        let candidates: Vec<&EigenPair> = pool.iter().map(|&i| &pairs[i]).collect();
        let predicted: Vec<c64> = tracks.iter().map(|t| t.predict(omega)).collect();
        let shapes: Vec<&[c64]> = tracks.iter().map(|t| t.shape.as_slice()).collect();
        let chosen = assign(&shapes, &predicted, &candidates);
        for (b, (track, c)) in tracks.iter_mut().zip(chosen).enumerate() {
            let next = candidates[c];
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
            track.advance(omega, next);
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
            Crossing::Bracket(br) => (br.branch, br.harmonic, refine(fixed, &br)?),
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
    Ok(result)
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

/// A branch being followed.
struct Track {
    whirl: Whirl,
    speed: f64,
    lambda: c64,
    shape: Vec<c64>,
    /// Speed and λ one step back, for the linear prediction.
    previous: Option<(f64, c64)>,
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

    fn advance(&mut self, omega: f64, pair: &EigenPair) {
        self.previous = Some((self.speed, self.lambda));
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
/// the interpolated λ). The bracket always contains the root.
fn refine(fm: &FrameMatrices, br: &Bracket) -> Result<f64, EigenError> {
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
        let pairs = fixed_pairs(fm, x)?;
        let best = pairs
            .into_iter()
            .map(|p| {
                let m = mac(&a.shape, &p.shape).max(mac(&b.shape, &p.shape));
                (m - relative_distance(p.lambda, guess), m, p)
            })
            .max_by(|x, y| x.0.total_cmp(&y.0));
        let Some((_, m, p)) = best else { break };
        if m < REFINE_MIN_MAC {
            break;
        }
        let gx = offset(p.lambda, x, h);
        if gx == 0.0 {
            return Ok(x);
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
    Ok(x)
}
