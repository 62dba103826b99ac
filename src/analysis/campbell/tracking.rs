//! Following the branches from speed to speed (module doc of `campbell`): the tracks, the
//! starting branches, the candidate pool and the greedy MAC assignment, and the continuation
//! step's acceptance test.

use std::f64::consts::TAU;

use faer::c64;

use super::solver::Solver;
use super::Whirl;
use crate::numerics::continuation::Start;
use crate::numerics::eigen::{EigenError, EigenPair};

/// A continued eigenpair is accepted only if it scores at least this (MAC − relative distance)
/// against its own branch; otherwise the speed is solved in full.
pub(super) const CONTINUATION_SCORE: f64 = 0.9;
/// Continued eigenvalues of two branches this close (relative) are one: solved in full.
const CONTINUATION_DISTINCT: f64 = 1e-6;
/// |Im λ| ≤ this × |λ| is a real eigenvalue.
const REAL_TOLERANCE: f64 = 1e-9;
/// Frequencies this close (relative) count as equal when ordering the branches.
const TIE_TOLERANCE: f64 = 1e-8;

/// The branches' eigenpairs at Ω from the partial solve: the `2 pool_size` eigenpairs of least
/// |λ|, the pool, the greedy assignment (module doc).
pub(super) fn matched(
    solver: &Solver,
    omega: f64,
    tracks: &[Track],
    predicted: &[c64],
    pool_size: usize,
) -> Result<Vec<EigenPair>, EigenError> {
    let pairs = solver.pairs(omega, tracks.len(), 2 * pool_size - tracks.len())?;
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
pub(super) fn continued(
    solver: &Solver,
    omega: f64,
    tracks: &[Track],
    predicted: &[c64],
) -> Option<Vec<(EigenPair, Start)>> {
    let mut results = Vec::with_capacity(tracks.len());
    for (t, &guess) in tracks.iter().zip(predicted) {
        let fresh;
        // A start's products belong to its speed's matrices: stale when they change with speed.
        let start = match &t.start {
            Some(s) if !solver.speed_dependent() => s,
            _ => {
                fresh = solver.start(omega, &t.shape)?;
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

/// A branch being followed.
pub(super) struct Track {
    pub(super) whirl: Whirl,
    pub(super) speed: f64,
    pub(super) lambda: c64,
    pub(super) shape: Vec<c64>,
    /// Speed and λ one step back, for the linear prediction.
    previous: Option<(f64, c64)>,
    /// Where the continuation left off at this speed (`None` after a full solve).
    start: Option<Start>,
    pub(super) frequency_hz: Vec<f64>,
    pub(super) log_dec: Vec<f64>,
}

impl Track {
    pub(super) fn new(whirl: Whirl, speed: f64, pair: EigenPair) -> Track {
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
    pub(super) fn predict(&self, omega: f64) -> c64 {
        match self.previous {
            Some((s, l)) if s != self.speed => {
                self.lambda + (self.lambda - l) * ((omega - self.speed) / (self.speed - s))
            }
            _ => self.lambda,
        }
    }

    pub(super) fn advance(&mut self, omega: f64, pair: &EigenPair, start: Option<Start>) {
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
pub(super) fn start(pairs: Vec<EigenPair>, speed: f64, count: usize) -> Vec<Track> {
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

pub(super) fn flush(run: &mut Vec<(Whirl, EigenPair)>, out: &mut Vec<(Whirl, EigenPair)>) {
    run.sort_by_key(|(w, _)| rank(*w)); // stable: frequency order kept within a whirl
    out.append(run);
}

pub(super) fn rank(w: Whirl) -> usize {
    match w {
        Whirl::Forward | Whirl::Standing => 0,
        Whirl::Backward => 1,
        Whirl::Real | Whirl::Mixed => 2,
    }
}

/// Indices of the candidates at a speed: the `per_sign` eigenvalues of least |λ| with Im λ ≥ 0
/// and those with Im λ < 0; all of them if that is fewer than the `branches` to match.
pub(super) fn pool(pairs: &[EigenPair], per_sign: usize, branches: usize) -> Vec<usize> {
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
pub(super) fn relative_distance(a: c64, b: c64) -> f64 {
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
pub(super) fn assign(shapes: &[&[c64]], predicted: &[c64], candidates: &[&EigenPair]) -> Vec<usize> {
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

pub(super) fn frequency_hz(lambda: c64) -> f64 {
    lambda.im.abs() / TAU
}

pub(super) fn log_dec(lambda: c64) -> f64 {
    -TAU * lambda.re / lambda.im.abs()
}

/// f_branch − hΩ/2π [Hz].
pub(super) fn offset(lambda: c64, speed: f64, harmonic: f64) -> f64 {
    frequency_hz(lambda) - harmonic * speed / TAU
}

/// The starting branches of a general system (`Solver::pairs` keeps Im λ ≥ 0): the `2 count`
/// oscillating eigenvalues of least |Im λ| (then least Re λ), real ones (overdamped, no
/// frequency) only where too few oscillate — as `start` ranks them last — ordered by
/// frequency, each with the whirl of its shape (`analysis::general::shape_whirl`).
pub(super) fn start_general(
    system: &crate::assembly::GeneralSystem,
    mut pairs: Vec<EigenPair>,
    speed: f64,
    count: usize,
) -> Vec<Track> {
    let real = |l: c64| l.im.abs() <= REAL_TOLERANCE * l.norm();
    pairs.sort_by(|a, b| {
        real(a.lambda)
            .cmp(&real(b.lambda))
            .then(a.lambda.im.abs().total_cmp(&b.lambda.im.abs()))
            .then(a.lambda.re.total_cmp(&b.lambda.re))
    });
    pairs.truncate(2 * count);
    pairs
        .into_iter()
        .map(|p| {
            let whirl = crate::analysis::general::shape_whirl(system, &p.shape).1;
            Track::new(whirl, speed, p)
        })
        .collect()
}
