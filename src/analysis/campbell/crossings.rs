//! Critical speeds: where a branch crosses an excitation line, refined by Illinois regula-falsi
//! steps on the tracked eigenvalue (module doc of `campbell`).

use faer::c64;

use super::solver::Solver;
use super::tracking::{mac, offset, relative_distance, CONTINUATION_SCORE};
use crate::numerics::eigen::{EigenError, EigenPair};

/// At most this many eigen solves refine one crossing.
const REFINE_STEPS: usize = 4;
/// A refinement stops when the next estimate moves by less than this, relative.
const REFINE_TOLERANCE: f64 = 1e-10;
/// Below this MAC with both bracket shapes the refinement has lost the branch: the crossing
/// keeps its last estimate, flagged `refined: false`.
const REFINE_MIN_MAC: f64 = 0.5;

/// A branch's state at one speed.
pub(super) struct Point {
    pub(super) speed: f64,
    pub(super) lambda: c64,
    pub(super) shape: Vec<c64>,
}

pub(super) struct Bracket {
    pub(super) branch: usize,
    pub(super) harmonic: f64,
    pub(super) a: Point,
    pub(super) b: Point,
}

pub(super) enum Crossing {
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
/// the interpolated λ). The bracket always contains the root. With it, whether the refinement
/// kept the branch to the end: `false` when an evaluation lost it (MAC below `REFINE_MIN_MAC`
/// with both bracket shapes), and the estimate is the last one before (at first, the linear
/// interpolation).
/// With the branch's shape at the last evaluation (the bracket's nearer end if none).
pub(super) fn refine_with_shape(
    solver: &Solver,
    br: &Bracket,
    pool_size: usize,
) -> Result<(f64, bool, Vec<c64>), EigenError> {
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
    let mut last = if x - a.speed < b.speed - x {
        a.shape.clone()
    } else {
        b.shape.clone()
    };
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
            .start(x, nearer)
            .and_then(|start| solver.pair_near(x, guess, &start))
            .map(|(p, _)| score(p))
            .filter(|(s, _, _)| *s >= CONTINUATION_SCORE);
        let best = match continued {
            Some(best) => Some(best),
            None => solver
                .pairs(x, 1, 2 * pool_size - 1)?
                .into_iter()
                .map(score)
                .max_by(|x, y| x.0.total_cmp(&y.0)),
        };
        let Some((_, m, p)) = best else {
            return Ok((x, false, last));
        };
        if m < REFINE_MIN_MAC {
            return Ok((x, false, last));
        }
        last.clone_from(&p.shape);
        let gx = offset(p.lambda, x, h);
        if gx == 0.0 {
            return Ok((x, true, last));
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
    Ok((x, true, last))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assembly::{Frame, FrameMatrices};

    /// Goal: a refinement that cannot find its branch says so (`refined: false`) and keeps the
    /// linear interpolation, instead of passing it off as refined. A chain of 8 DOFs, and a
    /// bracket whose shapes (a uniform vector with alternating phase, 1 and j) match no
    /// eigenvector of the chain to MAC 0.5; the speed must be the secant of the bracket exactly.
    #[test]
    fn a_lost_branch_is_flagged() {
        let n = 8;
        let tri = |diag: f64, off: f64| {
            crate::assembly::Matrix::from_dense(&faer::Mat::from_fn(n, n, |i, j| match i.abs_diff(j) {
                0 => diag,
                1 => off,
                _ => 0.0,
            }))
        };
        let fm = FrameMatrices {
            frame: Frame::Fixed,
            m: tri(2.0, 0.0),
            c: tri(0.4, -0.1),
            g: crate::assembly::Matrix::zeros(n),
            k0: tri(2e4, -9e3),
            k1: crate::assembly::Matrix::zeros(n),
            k2: crate::assembly::Matrix::zeros(n),
        };
        let solver = Solver::new(&fm);
        let shape: Vec<c64> = (0..n)
            .map(|i| {
                if i % 2 == 0 {
                    c64::new(1.0, 0.0)
                } else {
                    c64::new(0.0, 1.0)
                }
            })
            .collect();
        let point = |speed: f64, hz: f64| Point {
            speed,
            lambda: c64::new(0.0, std::f64::consts::TAU * hz),
            shape: shape.clone(),
        };
        let br = Bracket {
            branch: 0,
            harmonic: 1.0,
            a: point(10.0, 15.0),
            b: point(20.0, 1.0),
        };
        let (ga, gb) = (offset(br.a.lambda, 10.0, 1.0), offset(br.b.lambda, 20.0, 1.0));
        let secant = (10.0 * gb - 20.0 * ga) / (gb - ga);
        let (speed, refined, _) = refine_with_shape(&solver, &br, 8).expect("solved");
        assert!(!refined);
        assert_eq!(speed, secant);
    }
}
