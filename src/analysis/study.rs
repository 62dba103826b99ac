//! One checked study → its analysis → its result.

use super::campbell::{campbell_with_progress, CampbellResult};
use super::convergence::{convergence, ConvergenceResult};
use super::frf::{frf_with_progress, FrfResult};
use super::impulse::{impulse, ImpulseResult};
use super::modes::{modes, ModalResult};
use super::params::{count, counts, list, name, place, range, scalar};
use super::simulate::{simulate, SimulateResult};
use super::unbalance::{unbalance_with_progress, Unbalance, UnbalanceResult};
use super::AnalysisError;
use crate::assembly::{assemble, Frame, System};
use crate::model::{Model, Rotor, Study, StudyKind};

/// A study's result, by kind.
#[derive(Clone, Debug)]
pub enum StudyResult {
    Modes(ModalResult),
    Campbell(CampbellResult),
    Frf(FrfResult),
    Unbalance(UnbalanceResult),
    Convergence(ConvergenceResult),
    Impulse(ImpulseResult),
    /// Boxed: its recorded histories make it several times larger than the other results.
    Simulate(Box<SimulateResult>),
}

/// Run `study` on its rotor of `model`.
pub fn run(model: &Model, study: &Study) -> Result<StudyResult, AnalysisError> {
    let rotor = model
        .rotor(&study.rotor)
        .ok_or_else(|| AnalysisError::Unsupported(format!("no rotor `{}`", study.rotor)))?;
    let system = assemble(rotor);
    run_on(rotor, &system, study, &mut |_| {})
}

/// Run `study` on an already assembled rotor; `on_progress` is told the fraction done now and
/// then by the long-running kinds.
pub fn run_on(
    rotor: &Rotor,
    system: &System,
    study: &Study,
    on_progress: &mut dyn FnMut(f64),
) -> Result<StudyResult, AnalysisError> {
    let s = study;
    super::limits::check(s.kind, system)?;
    match s.kind {
        StudyKind::Modes => Ok(StudyResult::Modes(modes(
            system,
            scalar(s, "speed"),
            scalar(s, "voltage"),
            count(s, "count"),
        )?)),
        StudyKind::Frf => {
            let (input, _) = place(s, "input").unwrap_or((1, None));
            let (output, _) = place(s, "output").unwrap_or((1, None));
            Ok(StudyResult::Frf(frf_with_progress(
                system,
                scalar(s, "speed"),
                scalar(s, "voltage"),
                (input, output),
                &range(s, "frequency"),
                on_progress,
            )?))
        }
        StudyKind::Unbalance => {
            let (node, _) = place(s, "at").unwrap_or((1, None));
            let (output_node, output) = place(s, "output").unwrap_or((1, None));
            let u = Unbalance {
                node,
                moment: scalar(s, "mass") * scalar(s, "radius"),
                output_node,
                output: output.unwrap_or_else(|| format!("node({output_node})")),
            };
            Ok(StudyResult::Unbalance(unbalance_with_progress(
                system,
                &u,
                &range(s, "speed"),
                &list(s, "voltage"),
                on_progress,
            )?))
        }
        StudyKind::Convergence => {
            let vary = name(s, "vary").unwrap_or_default();
            Ok(StudyResult::Convergence(convergence(
                rotor,
                &vary,
                &counts(s, "values"),
                count(s, "count"),
                scalar(s, "speed"),
            )?))
        }
        StudyKind::Campbell => {
            if scalar(s, "voltage") > 0.0 && !system.coulomb.is_empty() {
                return Err(AnalysisError::Nonlinear { study: "campbell" });
            }
            let fixed = system.in_frame(Frame::Fixed);
            Ok(StudyResult::Campbell(campbell_with_progress(
                &fixed,
                &range(s, "speed"),
                count(s, "count"),
                &list(s, "harmonics"),
                on_progress,
            )?))
        }
        StudyKind::Impulse => Ok(StudyResult::Impulse(impulse(rotor, system, s, on_progress)?)),
        StudyKind::Simulate => Ok(StudyResult::Simulate(Box::new(simulate(
            rotor,
            system,
            s,
            on_progress,
        )?))),
    }
}
