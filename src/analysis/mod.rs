//! Analyses read assembled matrices only (never elements or the syntax tree). One study kind per
//! file, each returning a named result that the report layer prints, serialises and plots.

pub mod campbell;
pub mod convergence;
pub mod critical;
pub mod frf;
pub mod general;
pub mod impulse;
pub mod limits;
pub mod mesh;
pub mod modes;
pub mod peaks;
pub mod simulate;
pub mod study;
pub mod unbalance;

use serde::Serialize;

/// The sense of a mode's whirl in the fixed frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Whirl {
    /// Im λ > 0: whirling with the spin.
    Forward,
    /// Im λ < 0: against the spin.
    Backward,
    /// At rest the forward and backward whirls of a mode coincide (a standing, planar mode).
    Standing,
    /// Im λ = 0: a non-oscillating (overdamped or rigid-body) mode.
    Real,
    /// On a general (anisotropic) system: some stations whirl forward, others backward.
    Mixed,
}

/// Why an analysis could not run; each says what to change.
#[derive(Clone, Debug, PartialEq)]
pub enum AnalysisError {
    Eigen(crate::numerics::eigen::EigenError),
    /// The linear analyses cannot include the ER damper's Coulomb friction.
    Nonlinear {
        study: &'static str,
    },
    /// The time simulation could not be set up.
    Sim(crate::sim::SimError),
    /// The rotor lacks what the study needs (e.g. more than one ER damper).
    Unsupported(String),
    /// A nonlinear (ER friction) study on a general system, which has no closed form.
    GeneralFriction {
        study: &'static str,
    },
    /// The rotating frame asked of a general system, whose coefficients would be periodic there
    /// (`rotor matrices --frame rotating`, a `simulate` study's `frame: rotating`).
    RotatingGeneral {
        rotor: String,
        support: String,
    },
    /// The steady state could not be solved at a speed (singular dynamic stiffness).
    Singular {
        speed_rad_s: f64,
    },
    /// A receptance could not be solved at a frequency of the FRF (singular dynamic stiffness).
    SingularAtFrequency {
        speed_rad_s: f64,
        frequency_rad_s: f64,
    },
    /// The study's method would need more memory than `limits::MEMORY_BUDGET` (estimated before
    /// allocating).
    TooLarge {
        study: &'static str,
        method: limits::Method,
        dofs: usize,
        gib: f64,
        budget_gib: f64,
    },
}

impl From<crate::numerics::eigen::EigenError> for AnalysisError {
    fn from(e: crate::numerics::eigen::EigenError) -> Self {
        AnalysisError::Eigen(e)
    }
}

impl std::fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AnalysisError::Eigen(e) => write!(f, "{e}"),
            AnalysisError::Nonlinear { study } => write!(
                f,
                "`{study}` is linear, but V_ER > 0 makes the ER damper's Coulomb friction nonlinear: \
                 use `voltage: 0 V`, or the `unbalance` or `impulse` studies, which include the friction"
            ),
            AnalysisError::Sim(e) => write!(f, "{e}"),
            AnalysisError::Unsupported(why) => f.write_str(why),
            AnalysisError::GeneralFriction { study } => write!(
                f,
                "`{study}` with V_ER > 0 on a rotor with an anisotropic, cross-coupled or pedestal support: the ER \
                 damper's Coulomb friction then makes the steady orbit non-circular, and the closed form rotor \
                 uses for it (slip/stick of a circular whirl, docs/theory.md §6.3) does not apply; rotor has no \
                 harmonic-balance solver yet: use `voltage: 0 V` (the linear response, elliptical orbit \
                 included), or a `simulate` study (`frame: fixed`, a `constant` controller) run to the steady \
                 state"
            ),
            AnalysisError::RotatingGeneral { rotor, support } => write!(
                f,
                "rotor `{rotor}` has {support}: rotor writes such a rotor only in the fixed frame, as its doubled \
                 system of Z and Z̄ (docs/theory.md §4.6); in the rotating frame a stator that is not axisymmetric \
                 has coefficients periodic in 2Ωt, so no constant-coefficient matrices exist there. Use the fixed \
                 frame, which holds the general system exactly"
            ),
            AnalysisError::Singular { speed_rad_s } => write!(
                f,
                "the dynamic stiffness is singular at {:.1} rpm: the rotor has an undamped mode exactly there \
                 (add damping or move the speed grid)",
                speed_rad_s * 60.0 / std::f64::consts::TAU
            ),
            AnalysisError::SingularAtFrequency {
                speed_rad_s,
                frequency_rad_s,
            } => write!(
                f,
                "the dynamic stiffness is singular at {} Hz (rotor speed {} rpm): the rotor has an undamped mode \
                 at that frequency{} (add damping, move the frequency grid{})",
                crate::number::sig(frequency_rad_s / std::f64::consts::TAU, 6),
                crate::number::sig(speed_rad_s * 60.0 / std::f64::consts::TAU, 6),
                if *frequency_rad_s == 0.0 {
                    ", or a free rigid-body motion"
                } else {
                    ""
                },
                if *frequency_rad_s == 0.0 {
                    ", or support every rigid-body motion with a stiffness"
                } else {
                    ""
                },
            ),
            AnalysisError::TooLarge {
                study,
                method,
                dofs,
                gib,
                budget_gib,
            } => {
                write!(
                    f,
                    "`{study}` on this rotor ({dofs} DOFs) would need about {gib:.1} GiB for its {}, above the \
                     {} GiB memory budget{}: mesh the rotor coarser (fewer `elements` in its shafts and \
                     flexible disks){}",
                    method.describe(),
                    crate::number::sig(*budget_gib, 3),
                    if *budget_gib < limits::MEMORY_BUDGET / 1_073_741_824.0 {
                        " (three quarters of this process's address-space limit, `ulimit -v`)"
                    } else {
                        ""
                    },
                    method.alternative()
                )
            }
        }
    }
}
