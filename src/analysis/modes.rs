//! Natural modes at one spin speed: complex eigenvalues of the fixed-frame equations (Eq. 7b),
//! with natural and damped frequency, damping ratio, logarithmic decrement, time constant, whirl
//! and normalised mode shape. Linear only: with V_ER > 0 the damper's Coulomb friction has no
//! eigenvalues, so `modes` refuses (the `impulse` and `unbalance` studies include it).
//!
//! For λ = σ + jω_d: natural frequency |λ|/2π, damped frequency |ω_d|/2π, ζ = −σ/|λ|,
//! δ = −2πσ/|ω_d| (log decrement per damped cycle), τ = 1/|σ| (the envelope's time constant; the
//! paper's "system time constant about 0.3 s", §5.2).

use faer::c64;
use serde::Serialize;

use super::{AnalysisError, Whirl};
use crate::assembly::{Frame, System};
use crate::numerics::eigen::{eigenpairs, EigenPair};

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

/// The `count` lowest modes at spin speed `speed` [rad/s].
pub fn modes(system: &System, speed: f64, voltage: f64, count: usize) -> Result<ModalResult, AnalysisError> {
    if voltage > 0.0 && !system.coulomb.is_empty() {
        return Err(AnalysisError::Nonlinear { study: "modes" });
    }
    let pairs = eigenpairs(&system.in_frame(Frame::Fixed), speed)?;
    let mut modes: Vec<Mode> = select(pairs, speed == 0.0).into_iter().map(mode).collect();
    modes.sort_by(|a, b| {
        a.frequency_hz
            .total_cmp(&b.frequency_hz)
            .then(b.whirl_rank().cmp(&a.whirl_rank()))
    });
    modes.truncate(count);
    Ok(ModalResult {
        speed_rad_s: speed,
        voltage_v: voltage,
        dofs: system.dofs.iter().map(|d| d.label.clone()).collect(),
        modes,
    })
}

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
    let (sigma, wd) = (p.lambda.re, p.lambda.im.abs());
    let wn = p.lambda.norm();
    let tau = std::f64::consts::TAU;
    Mode {
        frequency_hz: wn / tau,
        damped_frequency_hz: wd / tau,
        damping_ratio: if wn > 0.0 { -sigma / wn } else { 0.0 },
        log_dec: (wd > 0.0).then(|| -tau * sigma / wd),
        time_constant_s: (sigma != 0.0).then(|| 1.0 / sigma.abs()),
        whirl,
        shape_re: p.shape.iter().map(|x| x.re).collect(),
        shape_im: p.shape.iter().map(|x| x.im).collect(),
        lambda: p.lambda,
    }
}

impl Mode {
    /// Forward before backward at equal frequency (deterministic order).
    fn whirl_rank(&self) -> u8 {
        match self.whirl {
            Whirl::Forward | Whirl::Standing => 2,
            Whirl::Backward => 1,
            Whirl::Real => 0,
        }
    }

    /// A rigid-body mode of an unsupported rotor: an eigenvalue at (numerically) zero.
    pub fn is_rigid_body(&self) -> bool {
        self.lambda.norm() < RIGID_BODY
    }
}
