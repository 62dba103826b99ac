//! Work and output budgets of a study, checked before anything runs: a study that would compute
//! for hours, or write gigabytes, is refused with the estimate and what to change
//! (`rotor::study::budget`). The memory of a study's method is estimated separately, by the
//! analysis (`analysis/limits.rs`). Each budget is listed in docs/language.md § Studies.

use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::model::{Rotor, Settings, Study};

/// Solves a study may do, counted as points × DOFs × voltages (× modes for the eigen-studies):
/// about a minute at the rate of a banded solve.
pub const MAX_WORK: f64 = 1e9;
/// Numbers a study's result may hold: what its JSON, CSV and SVG are written from (about
/// 25 bytes each in JSON, so about 50 MB).
pub const MAX_OUTPUT_NUMBERS: f64 = 2e6;
/// Numbers of a `modes` result, whose shapes have a value per DOF: the 10 modes of a
/// 10⁵-element shaft (4·10⁶) pass, as a 10⁶-node one's few modes do (about 500 MB of JSON).
pub const MAX_MODE_SHAPE_NUMBERS: f64 = 2e7;
/// Integrator steps of a time study, over all its runs (the simulation refuses the same).
pub const MAX_STEPS: f64 = 2e8;
/// Steps of one impulse run whose output is kept (the peak and decay are read from every step:
/// 24 bytes each, so about 500 MB).
pub const MAX_KEPT_STEPS: f64 = 2e7;
/// Samples in a sensor's moving-average window (`average` / the controller's period).
pub const MAX_WINDOW_SAMPLES: f64 = 1e7;

/// Complex DOFs of a rotor: Z and ψ at each FE node, A and A′ at each ring of each flexible
/// disk (the DOF map of assembly/dofs.rs); twice as many for a rotor with a general support,
/// whose doubled system holds each DOF and its conjugate (assembly/general.rs; its pedestals'
/// few DOFs are not counted).
pub fn dofs(rotor: &Rotor) -> f64 {
    let plate: f64 = rotor.flexible_disks.iter().map(|d| 2.0 * d.elements as f64).sum();
    let isotropic = 2.0 * rotor.nodes.len() as f64 + plate;
    if rotor.general_support().is_some() {
        2.0 * isotropic
    } else {
        isotropic
    }
}

/// Numbers `rotor matrices` would print for `rotor`, estimated before assembling: six matrices,
/// each row of the band coupling a DOF to the two of its own node and of each neighbour (6
/// entries), a value each (doubled DOFs for a general system, already counted by [`dofs`]).
/// Held to [`MAX_OUTPUT_NUMBERS`], as a study's result is.
pub fn matrix_numbers(rotor: &Rotor) -> f64 {
    6.0 * 6.0 * dofs(rotor)
}

/// Diagnose a study beyond a budget; `false` when it is.
pub fn check(study: &Study, rotor: &Rotor, diags: &Diagnostics) -> bool {
    let n = dofs(rotor);
    let over = |what: &str, value: f64, limit: f64, change: &str| {
        (value > limit).then(|| (what.to_string(), value, limit, change.to_string()))
    };
    let problem = match &study.settings {
        Settings::Modes(m) => over(
            "numbers of output (count × DOFs × 2 for the mode shapes)",
            m.count as f64 * n * 2.0,
            MAX_MODE_SHAPE_NUMBERS,
            "lower `count`",
        ),
        Settings::Campbell(c) => {
            let points = c.speed.len() as f64;
            over(
                "solves (speeds × DOFs × modes)",
                points * n * c.count as f64,
                MAX_WORK,
                "use fewer speeds (a larger `step`) or a lower `count`",
            )
            .or_else(|| {
                over(
                    "numbers of output (speeds × modes × 2)",
                    points * c.count as f64 * 2.0,
                    MAX_OUTPUT_NUMBERS,
                    "use fewer speeds (a larger `step`) or a lower `count`",
                )
            })
        }
        Settings::Frf(f) => {
            let points = f.frequency.len() as f64;
            over(
                "solves (frequencies × DOFs)",
                points * n,
                MAX_WORK,
                "use a larger frequency `step`",
            )
            .or_else(|| {
                over(
                    "numbers of output (frequencies × 5)",
                    points * 5.0,
                    MAX_OUTPUT_NUMBERS,
                    "use a larger frequency `step`",
                )
            })
        }
        Settings::Unbalance(u) => {
            let points = u.speed.len() as f64 * u.voltage.len() as f64;
            over(
                "solves (speeds × voltages × DOFs)",
                points * n,
                MAX_WORK,
                "use fewer speeds (a larger `step`) or fewer voltages",
            )
            .or_else(|| {
                over(
                    "numbers of output (speeds × voltages × 5)",
                    points * 5.0,
                    MAX_OUTPUT_NUMBERS,
                    "use fewer speeds (a larger `step`) or fewer voltages",
                )
            })
        }
        Settings::Impulse(i) => over(
            "integrator steps (voltages × duration / time_step)",
            i.voltage.len() as f64 * i.duration / i.time_step,
            MAX_STEPS,
            "lengthen `time_step`, shorten `duration` or give fewer voltages",
        )
        .or_else(|| {
            over(
                "steps kept of one run (duration / time_step, the output at every step)",
                i.duration / i.time_step,
                MAX_KEPT_STEPS,
                "lengthen `time_step` or shorten `duration`",
            )
        }),
        Settings::Simulate(s) => {
            let period = s
                .controller
                .as_ref()
                .and_then(|c| rotor.controllers[c.index].period)
                .unwrap_or(s.time_step);
            let average = s.sensor.as_ref().map_or(0.0, |r| rotor.sensors[r.index].average);
            over(
                "integrator steps (duration / time_step)",
                s.duration / s.time_step.min(period),
                MAX_STEPS,
                "lengthen `time_step` or shorten `duration`",
            )
            .or_else(|| {
                over(
                    "samples in the sensor's averaging window (average / the controller's period)",
                    average / period,
                    MAX_WINDOW_SAMPLES,
                    "shorten the sensor's `average` or lengthen the controller's `period`",
                )
            })
        }
        Settings::Convergence(c) => over(
            "solves (values × DOFs × modes)",
            c.values.len() as f64 * n * c.count as f64,
            MAX_WORK,
            "give fewer `values` or a lower `count`",
        ),
    };
    let Some((what, value, limit, change)) = problem else {
        return true;
    };
    diags.push(
        Diagnostic::error(
            Code::StudyBudget,
            format!(
                "study `{}` would need {} {what}, more than rotor's budget of {}",
                study.name,
                estimate(value),
                estimate(limit)
            ),
        )
        .at(study.span, "this study")
        .help(format!(
            "{change}; the budgets are listed in docs/language.md § Studies"
        )),
    );
    false
}

/// An estimate to two figures: `1.2e7`.
pub fn estimate(x: f64) -> String {
    format!("{x:.1e}")
}
