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
//! Solver: the first speed's eigenpairs are the `4 count + 8` of least |λ| from the partial
//! solver on the banded pencil P(λ) (`numerics::partial_eigen`: shift-invert Krylov–Schur, one
//! band solve per step; dense below a few dozen DOFs), each checked by its residual.
//!
//! Continuation: after the first speed the partial solve is the fallback, not the rule. Each
//! branch's eigenpair at the next speed is found from its prediction λ̂_b and last shape by
//! residual inverse iteration on the banded pencil (`numerics::continuation`; one O(n·b²)
//! factorisation per branch, b the half-bandwidth); the step is kept only where it is
//! unambiguous — every continued pair scores at least `CONTINUATION_SCORE` against its branch
//! and more than any branch scores against another branch's pair, so that the greedy assignment
//! above, among these pairs, is the same, and no two branches reached one eigenvalue. Otherwise
//! (and for the crossing refinement when the continued pair scores below `CONTINUATION_SCORE`)
//! the speed is solved by the partial solver as at the first speed and matched in its pool. Both
//! converge to rounding (residual inverse iteration; the partial solver's pairs are polished by
//! the same iteration), so a sweep's cost is smooth in the model's size: no reduced basis and no
//! dense fallback whose cost jumps with n.
//!
//! A crossing whose refinement loses its branch (a regula-falsi evaluation matching neither
//! bracket shape) keeps its estimate so far and is flagged `refined: false`.
//!
//! References: M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, *Dynamics of Rotating
//! Machines*, Cambridge 2010, §3.6 (Campbell diagrams, forward and backward whirl, critical
//! speeds); R. J. Allemang, D. L. Brown, "A correlation coefficient for modal vector analysis",
//! *Proc. 1st IMAC*, 1982 (MAC); M. Dowell, P. Jarratt, "A modified regula falsi method for
//! computing the root of an equation", *BIT* 11 (1971) (the Illinois method). Theory in docs/theory.md §5.

mod crossings;
mod solver;
mod tracking;

use std::f64::consts::TAU;

use faer::c64;
use serde::Serialize;

use super::general;
pub use super::Whirl;
use crate::assembly::FrameMatrices;
use crate::assembly::GeneralSystem;
use crate::numerics::continuation::Start;
use crate::numerics::eigen::{EigenError, EigenPair};
use crate::numerics::report_progress;
use crossings::{refine_with_shape, Bracket, Crossing, Point};
use solver::Solver;
use tracking::{continued, matched, offset, start, start_general};
pub use tracking::{mac, whirl_of};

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
    /// A general system's branch only: its shape's whirl and forward fraction at each speed
    /// (`analysis::general::shape_whirl`); `whirl` above is then their summary over the sweep
    /// (`overall`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub whirls: Vec<Whirl>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub forward_fraction: Vec<f64>,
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
    /// Whether the regula-falsi refinement followed the branch to the end; `false`: it lost the
    /// branch, and the speed is the estimate before (less accurate).
    pub refined: bool,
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

/// The Campbell diagram of `fixed`, the FIXED-frame matrices (`System::in_frame(Frame::Fixed)`;
/// rotating-frame matrices are accepted too, their eigenvalues shifted by +jΩ), at `speeds`
/// (ascending, rad/s). The `count` lowest modes by frequency at the first speed are followed,
/// each as a forward and a backward branch (an isotropic rotor has both at every speed; at rest
/// the pair has equal |ω|): among the 4·count + 8 eigenvalues of least |λ|, the `count` forward
/// and `count` backward of least |Im λ|. At each next speed the branches are matched into the
/// 2·count + 4 eigenvalues of least |λ| of each sign of Im λ (among the 4·count + 8 of least
/// |λ|). `harmonics` are the excitation orders h of the lines h·Ω/2π (1 = synchronous); every
/// crossing of a branch with a line is a `CriticalSpeed`.
///
/// Cost: one partial eigensolve at the first speed (O(n·b) per Krylov step, b the
/// half-bandwidth); per further speed, per branch, about one band factorisation O(n·b²) and two
/// solves, the checks O(branches² × n) — or, where the continuation is ambiguous, one partial
/// eigensolve; at most a few more solves per crossing.
///
/// Errors: `Unsupported` when the stiffness is singular at the first speed (a rigid-body mode:
/// no or too few supports), and whatever the partial solver reports at a speed.
pub fn campbell(
    fixed: &FrameMatrices,
    speeds: &[f64],
    count: usize,
    harmonics: &[f64],
) -> Result<CampbellResult, EigenError> {
    campbell_with_progress(fixed, speeds, count, harmonics, &mut |_| {})
}

/// [`campbell`], telling `on_progress` the fraction of the speeds done.
pub fn campbell_with_progress(
    fixed: &FrameMatrices,
    speeds: &[f64],
    count: usize,
    harmonics: &[f64],
    on_progress: &mut dyn FnMut(f64),
) -> Result<CampbellResult, EigenError> {
    sweep(|| Solver::new(fixed), speeds, count, harmonics, on_progress)
}

/// The Campbell diagram of a general (conjugate-coupled) system (docs/theory.md §4.6): the same
/// tracking on its eigenvalues of Im λ ≥ 0 (each mode once), `2 count` branches of least
/// |Im λ| at the first speed, each branch's whirl from its shape at every speed (forward,
/// backward, standing — planar — or mixed; `Branch::whirls`, with the forward fraction) and
/// every critical speed's from its shape there: anisotropic supports split each isotropic
/// forward/backward pair into two elliptical branches, and both cross the synchronous line.
/// Tabulated coefficients are evaluated at every speed (the pencil rebuilt there, and the
/// continuation restarted from the shape: its products change with the matrices).
pub fn campbell_general(
    system: &GeneralSystem,
    speeds: &[f64],
    count: usize,
    harmonics: &[f64],
    on_progress: &mut dyn FnMut(f64),
) -> Result<CampbellResult, EigenError> {
    let first = speeds.first().copied().unwrap_or(0.0);
    sweep(|| Solver::general(system, first), speeds, count, harmonics, on_progress)
}

fn sweep<'a>(
    solver: impl FnOnce() -> Solver<'a>,
    speeds: &[f64],
    count: usize,
    harmonics: &[f64],
    on_progress: &mut dyn FnMut(f64),
) -> Result<CampbellResult, EigenError> {
    let mut result = CampbellResult {
        speeds_rad_s: speeds.to_vec(),
        harmonics: harmonics.to_vec(),
        branches: Vec::new(),
        critical_speeds: Vec::new(),
    };
    if speeds.is_empty() || count == 0 {
        return Ok(result);
    }
    let solver = solver();
    let pool_size = 2 * count + 4;
    let first = speeds[0];
    let initial = solver.pairs(first, 2 * count, 2 * pool_size - 2 * count)?;
    let mut tracks = match solver.system() {
        Some(system) => start_general(system, initial, first, count),
        None => start(initial, first, count),
    };
    // A general system's whirl and forward fraction along each branch.
    let shape_whirl = |shape: &[c64]| solver.system().map(|s| general::shape_whirl(s, shape));
    let mut whirls: Vec<(Vec<Whirl>, Vec<f64>)> = tracks
        .iter()
        .map(|t| match shape_whirl(&t.shape) {
            Some((_, w, f)) => (vec![w], vec![f]),
            None => (Vec::new(), Vec::new()),
        })
        .collect();
    let mut brackets = Vec::new();
    for (i, &omega) in speeds.iter().enumerate().skip(1) {
        report_progress(on_progress, i, speeds.len());
        let predicted: Vec<c64> = tracks.iter().map(|t| t.predict(omega)).collect();
        let (chosen, starts): (Vec<EigenPair>, Vec<Option<Start>>) =
            match continued(&solver, omega, &tracks, &predicted) {
                Some(pairs) => pairs.into_iter().map(|(p, s)| (p, Some(s))).unzip(),
                None => {
                    let pairs = matched(&solver, omega, &tracks, &predicted, pool_size)?;
                    let starts = pairs.iter().map(|_| None).collect();
                    (pairs, starts)
                }
            };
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
            if let Some((_, w, f)) = shape_whirl(&next.shape) {
                whirls[b].0.push(w);
                whirls[b].1.push(f);
            }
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
        let (branch, harmonic, speed, refined, whirl) = match crossing {
            Crossing::Exact {
                branch,
                harmonic,
                speed,
            } => (branch, harmonic, speed, true, tracks[branch].whirl),
            Crossing::Bracket(br) => {
                let (speed, refined, shape) = refine_with_shape(&solver, &br, pool_size)?;
                let whirl = shape_whirl(&shape).map_or(tracks[br.branch].whirl, |(_, w, _)| w);
                (br.branch, br.harmonic, speed, refined, whirl)
            }
        };
        result.critical_speeds.push(CriticalSpeed {
            speed_rad_s: speed,
            speed_rpm: speed * 60.0 / TAU,
            frequency_hz: harmonic * speed / TAU,
            whirl,
            branch,
            harmonic,
            refined,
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
        .zip(whirls)
        .map(|(t, (whirls, forward_fraction))| Branch {
            whirl: if whirls.is_empty() { t.whirl } else { overall(&whirls) },
            frequency_hz: t.frequency_hz,
            log_dec: t.log_dec,
            whirls,
            forward_fraction,
        })
        .collect();
    Ok(result)
}

/// A general system's branch whirl over the sweep: forward or backward where every speed at
/// which it is not planar (standing) or real agrees, mixed where they disagree or one is mixed,
/// standing where it is planar throughout (an anisotropic rotor at rest).
fn overall(whirls: &[Whirl]) -> Whirl {
    let mut seen = whirls.iter().filter(|w| !matches!(w, Whirl::Standing | Whirl::Real));
    match seen.next() {
        None => whirls.first().copied().unwrap_or(Whirl::Standing),
        Some(&first) if seen.all(|w| *w == first) => first,
        Some(_) => Whirl::Mixed,
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::assembly::{assemble, Frame};
    use crate::numerics::eigen;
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

    /// Goal: the continuation follows the dense solver's eigenvalues. Source: `eigen::eigenpairs`
    /// (the shift-inverted 2n × 2n problem) at every speed. Four modes of the two-disk rotor,
    /// 21 speeds to 30,000 rpm: each branch's λ (rebuilt from its frequency and
    /// log. decrement) is within 1e-8 relative of a dense eigenvalue (the dense solve's own
    /// error is ~1e-9 for the highest tracked modes).
    #[test]
    fn continued_branches_are_dense_eigenvalues() {
        let fm = two_disk();
        let speeds: Vec<f64> = (0..21).map(|k| k as f64 * 1500.0 * TAU / 60.0).collect();
        let result = campbell(&fm, &speeds, 4, &[1.0]).expect("campbell");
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
