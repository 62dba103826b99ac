//! Natural modes at one spin speed: complex eigenvalues of the fixed-frame equations (Eq. 7b),
//! with natural and damped frequency, damping ratio, logarithmic decrement, time constant, whirl
//! and normalised mode shape. Linear only: with V_ER > 0 the damper's Coulomb friction has no
//! eigenvalues, so `modes` refuses (the `impulse` and `unbalance` studies include it).
//!
//! For λ = σ + jω_d: natural frequency |λ|/2π, damped frequency |ω_d|/2π, ζ = −σ/|λ|,
//! δ = −2πσ/|ω_d| (log decrement per damped cycle), τ = 1/|σ| (the envelope's time constant; the
//! paper's "system time constant about 0.3 s", §5.2). An undamped mode (|Re λ| ≤ `UNDAMPED` |λ|,
//! the solver's accuracy) has ζ = 0, δ = 0 and no time constant.

use faer::c64;
use serde::Serialize;

use super::general::{shape_whirl, upper_half, Pencils};
use super::{AnalysisError, Whirl};
use crate::assembly::{Frame, GeneralSystem, System};
use crate::numerics::eigen::EigenPair;
use crate::numerics::partial_eigen::lowest_eigenpairs;
use crate::numerics::Pencil;

/// Two eigenvalues closer than this (relative) are one mode's forward and backward whirl at rest.
const SAME_MODE: f64 = 1e-7;

#[derive(Clone, Debug, Serialize)]
pub struct Mode {
    pub frequency_hz: f64,
    pub damped_frequency_hz: f64,
    pub damping_ratio: f64,
    /// `null` for a non-oscillating mode.
    pub log_dec: Option<f64>,
    /// `null` for an undamped mode.
    pub time_constant_s: Option<f64>,
    pub whirl: Whirl,
    /// Mode shape per DOF (normalised: unit norm, largest entry real positive).
    pub shape_re: Vec<f64>,
    pub shape_im: Vec<f64>,
    /// A general (anisotropic) system's mode only: Σ|u|²/Σ(|u|² + |w|²) over the translations
    /// (1 forward, 0 backward, ½ planar) and the orbit at each station (`analysis::general`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub forward_fraction: Option<f64>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub orbits: Vec<crate::analysis::general::Orbit>,
    #[serde(skip)]
    pub lambda: c64,
}

#[derive(Clone, Debug, Serialize)]
pub struct ModalResult {
    pub speed_rad_s: f64,
    pub voltage_v: f64,
    /// DOF labels of the shape vectors.
    pub dofs: Vec<String>,
    /// Sorted by natural frequency.
    pub modes: Vec<Mode>,
}

/// The `count` lowest modes at spin speed `speed` [rad/s], in the fixed frame: the eigenpairs of
/// least |λ| from the partial solver on the banded pencil (`numerics::partial_eigen`), as many
/// as the selection below needs (at rest each mode is found twice), asked for again with twice
/// as many until `count` modes are kept with one to spare, or all 2n are found.
///
/// Errors: `Unsupported` (naming the free rigid-body motion) when the stiffness K(Ω) is singular
/// at `speed`, and the solver's own.
pub fn modes(system: &System, speed: f64, voltage: f64, count: usize) -> Result<ModalResult, AnalysisError> {
    if voltage > 0.0 && !system.coulomb.is_empty() {
        return Err(AnalysisError::Nonlinear { study: "modes" });
    }
    let pencil = Pencil::new(&system.in_frame(Frame::Fixed));
    let all = 2 * system.len();
    let first = if speed == 0.0 { 2 * count } else { count } + 2;
    let modes = enough(count, first, all, |asked| {
        let pairs = lowest_eigenpairs(&pencil, speed, asked)?;
        let mut modes: Vec<Mode> = select(pairs, speed == 0.0).into_iter().map(mode).collect();
        modes.sort_by(|a, b| {
            a.frequency_hz
                .total_cmp(&b.frequency_hz)
                .then(b.whirl_rank().cmp(&a.whirl_rank()))
        });
        Ok(modes)
    })?;
    Ok(ModalResult {
        speed_rad_s: speed,
        voltage_v: voltage,
        dofs: system.dofs.iter().map(|d| d.label.clone()).collect(),
        modes,
    })
}

/// |Re λ| ≤ this × |λ| is an undamped mode: ζ = 0, log. decrement 0, no time constant. The
/// polished eigenvalues have backward errors ~1e-17 and relative errors below 1e-12 on every
/// shipped model and fixture (tests/it/partial_eigen.rs); a rotor damped as lightly as ζ = 1e-10
/// (a quality factor of 5·10⁹) is undamped to any measurement.
pub const UNDAMPED: f64 = 1e-10;

/// Below this |λ| [rad/s] an eigenvalue is a rigid-body mode's (no rotor has an elastic mode
/// below 0.002 Hz; numerically a rigid-body pair lands at ±√ε-sized values around 0).
const RIGID_BODY: f64 = 1e-2;

/// At rest the complex coordinates give every mode twice (λ and its mirror −jω): keep one, as a
/// standing mode. Spinning, forward and backward are different modes and both are kept. A
/// rigid-body mode is a double eigenvalue at 0 (q̈ = 0): one of each pair is kept.
fn select(pairs: Vec<EigenPair>, at_rest: bool) -> Vec<(EigenPair, Whirl)> {
    let (rigid, elastic): (Vec<EigenPair>, Vec<EigenPair>) =
        pairs.into_iter().partition(|p| p.lambda.norm() < RIGID_BODY);
    let rigid_modes = rigid.len().div_ceil(2);
    let mut out: Vec<(EigenPair, Whirl)> = rigid.into_iter().take(rigid_modes).map(|p| (p, Whirl::Real)).collect();
    for p in elastic {
        let whirl = if p.lambda.im.abs() <= SAME_MODE * p.lambda.norm() {
            Whirl::Real
        } else if at_rest {
            Whirl::Standing
        } else if p.lambda.im > 0.0 {
            Whirl::Forward
        } else {
            Whirl::Backward
        };
        if at_rest && p.lambda.im < 0.0 && whirl == Whirl::Standing {
            continue; // the mirror of a forward one
        }
        if at_rest
            && whirl == Whirl::Real
            && out
                .iter()
                .any(|(q, _)| (q.lambda - p.lambda).norm() <= SAME_MODE * p.lambda.norm())
        {
            continue;
        }
        out.push((p, whirl));
    }
    out
}

fn mode((p, whirl): (EigenPair, Whirl)) -> Mode {
    let wn = p.lambda.norm();
    let sigma = if p.lambda.re.abs() <= UNDAMPED * wn {
        0.0
    } else {
        p.lambda.re
    };
    let wd = p.lambda.im.abs();
    let tau = std::f64::consts::TAU;
    Mode {
        frequency_hz: wn / tau,
        damped_frequency_hz: wd / tau,
        // No −0 for an undamped mode.
        damping_ratio: if sigma != 0.0 { -sigma / wn } else { 0.0 },
        log_dec: (wd > 0.0).then(|| if sigma != 0.0 { -tau * sigma / wd } else { 0.0 }),
        time_constant_s: (sigma != 0.0).then(|| 1.0 / sigma.abs()),
        whirl,
        shape_re: p.shape.iter().map(|x| x.re).collect(),
        shape_im: p.shape.iter().map(|x| x.im).collect(),
        forward_fraction: None,
        orbits: Vec::new(),
        lambda: p.lambda,
    }
}

/// The `count` lowest modes of a general (conjugate-coupled) system at `speed` (docs/theory.md
/// §4.6): its eigenvalues come in conjugate pairs of one mode, so twice as many pairs are asked
/// for and those with Im λ ≥ 0 kept; the whirl is the shape's (forward, backward, standing —
/// planar — or mixed across the stations), with the forward fraction and each station's orbit.
/// Shapes are over the doubled DOFs (`dofs`: each Z, ψ then its conjugate).
pub fn modes_general(
    system: &GeneralSystem,
    speed: f64,
    voltage: f64,
    count: usize,
) -> Result<ModalResult, AnalysisError> {
    if voltage > 0.0 && !system.coulomb.is_empty() {
        return Err(AnalysisError::Nonlinear { study: "modes" });
    }
    let pencils = Pencils::new(system);
    let pencil = pencils.at(speed);
    let all = 2 * system.len();
    let modes = enough(count, 2 * count + 2, all, |asked| {
        let pairs = lowest_eigenpairs(&pencil, speed, asked)?;
        let mut modes: Vec<Mode> = pairs
            .into_iter()
            .filter(|p| upper_half(p.lambda))
            .map(|p| {
                let (orbits, whirl, fraction) = shape_whirl(system, &p.shape);
                let whirl = if p.lambda.im.abs() <= SAME_MODE * p.lambda.norm() {
                    Whirl::Real
                } else {
                    whirl
                };
                let mut m = mode((p, whirl));
                m.forward_fraction = Some(fraction);
                m.orbits = orbits;
                m
            })
            .collect();
        modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        Ok(modes)
    })?;
    Ok(ModalResult {
        speed_rad_s: speed,
        voltage_v: voltage,
        dofs: system.dofs.iter().map(|d| d.label.clone()).collect(),
        modes,
    })
}

/// The `count` lowest of the modes `compute(asked)` finds from the `asked` eigenpairs of least
/// |λ|, asking `first`, then twice as many each time, until one mode is to spare or all `all`
/// eigenpairs are asked for.
fn enough(
    count: usize,
    first: usize,
    all: usize,
    mut compute: impl FnMut(usize) -> Result<Vec<Mode>, AnalysisError>,
) -> Result<Vec<Mode>, AnalysisError> {
    let mut asked = first;
    loop {
        let mut modes = compute(asked.min(all))?;
        if modes.len() > count || asked >= all {
            modes.truncate(count);
            return Ok(modes);
        }
        asked *= 2;
    }
}

impl Mode {
    /// Forward before backward at equal frequency (deterministic order).
    fn whirl_rank(&self) -> u8 {
        match self.whirl {
            Whirl::Forward | Whirl::Standing => 2,
            Whirl::Backward => 1,
            Whirl::Real => 0,
            Whirl::Mixed => 2,
        }
    }

    /// A rigid-body mode of an unsupported rotor: an eigenvalue at (numerically) zero.
    pub fn is_rigid_body(&self) -> bool {
        self.lambda.norm() < RIGID_BODY
    }
}
