//! One checked study → its analysis → its result.

use super::campbell::{campbell_general, campbell_with_progress, CampbellResult};
use super::convergence::{convergence, ConvergenceResult};
use super::frf::{frf_general, frf_with_progress, FrfResult};
use super::impulse::{impulse, impulse_general, ImpulseResult};
use super::modes::{modes, modes_general, ModalResult};
use super::simulate::{simulate, simulate_general, SimulateResult};
use super::unbalance::{unbalance_general, unbalance_with_progress, Unbalance, UnbalanceResult};
use super::AnalysisError;
use crate::assembly::{assemble, assemble_general, Frame, System};
use crate::model::{Model, Rotor, Settings, Study, StudyKind};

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

impl StudyResult {
    /// The kind of study that gave this result.
    pub fn kind(&self) -> StudyKind {
        match self {
            StudyResult::Modes(_) => StudyKind::Modes,
            StudyResult::Campbell(_) => StudyKind::Campbell,
            StudyResult::Frf(_) => StudyKind::Frf,
            StudyResult::Unbalance(_) => StudyKind::Unbalance,
            StudyResult::Convergence(_) => StudyKind::Convergence,
            StudyResult::Impulse(_) => StudyKind::Impulse,
            StudyResult::Simulate(_) => StudyKind::Simulate,
        }
    }
}

/// Run `study` on its rotor of `model`.
pub fn run(model: &Model, study: &Study) -> Result<StudyResult, AnalysisError> {
    let rotor = &model.rotors[study.rotor_index];
    super::limits::check_rotor(&study.settings, study.kind(), rotor)?;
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
    if let Some(support) = rotor.general_support() {
        return run_general(rotor, support, system, study, on_progress);
    }
    super::limits::check(&study.settings, study.kind(), rotor, system)?;
    match &study.settings {
        Settings::Modes(s) => Ok(StudyResult::Modes(modes(system, s.speed, s.voltage, s.count)?)),
        Settings::Frf(s) => Ok(StudyResult::Frf(frf_with_progress(
            system,
            s.speed,
            s.voltage,
            (s.input.node, s.output.node),
            &s.frequency.points().collect::<Vec<_>>(),
            on_progress,
        )?)),
        Settings::Unbalance(s) => {
            let u = unbalance_load(s);
            Ok(StudyResult::Unbalance(unbalance_with_progress(
                system,
                &u,
                &s.speed.points().collect::<Vec<_>>(),
                &s.voltage,
                on_progress,
            )?))
        }
        Settings::Convergence(s) => Ok(StudyResult::Convergence(convergence(
            rotor, &s.vary, &s.values, s.count, s.speed,
        )?)),
        Settings::Campbell(s) => {
            if s.voltage > 0.0 && !system.coulomb.is_empty() {
                return Err(AnalysisError::Nonlinear { study: "campbell" });
            }
            let fixed = system.in_frame(Frame::Fixed);
            Ok(StudyResult::Campbell(campbell_with_progress(
                &fixed,
                &s.speed.points().collect::<Vec<_>>(),
                s.count,
                &s.harmonics,
                on_progress,
            )?))
        }
        Settings::Impulse(s) => Ok(StudyResult::Impulse(impulse(system, s, on_progress)?)),
        Settings::Simulate(s) => Ok(StudyResult::Simulate(Box::new(simulate(
            rotor,
            system,
            s,
            on_progress,
        )?))),
    }
}

/// A study of a rotor with a general support (docs/theory.md §4.6), on its doubled fixed-frame
/// system: every kind (`simulate` in the fixed frame only: the checker refuses the rotating
/// one, and so does this, `RotatingGeneral`).
fn run_general(
    rotor: &Rotor,
    support: String,
    system: &System,
    study: &Study,
    on_progress: &mut dyn FnMut(f64),
) -> Result<StudyResult, AnalysisError> {
    if let Settings::Simulate(s) = &study.settings {
        if s.frame != Frame::Fixed {
            return Err(AnalysisError::RotatingGeneral {
                rotor: rotor.name.clone(),
                support,
            });
        }
    }
    // The doubled system: twice the DOFs (plus the pedestals') and twice the band of the
    // isotropic one, for the memory estimate.
    super::limits::check_general(&study.settings, study.kind(), rotor, system)?;
    let general = assemble_general(rotor);
    match &study.settings {
        Settings::Modes(s) => Ok(StudyResult::Modes(modes_general(
            &general, s.speed, s.voltage, s.count,
        )?)),
        Settings::Frf(s) => Ok(StudyResult::Frf(frf_general(
            &general,
            s.speed,
            s.voltage,
            (s.input.node, s.output.node),
            &s.frequency.points().collect::<Vec<_>>(),
            on_progress,
        )?)),
        Settings::Unbalance(s) => {
            let u = unbalance_load(s);
            Ok(StudyResult::Unbalance(unbalance_general(
                &general,
                &u,
                &s.speed.points().collect::<Vec<_>>(),
                &s.voltage,
                on_progress,
            )?))
        }
        Settings::Campbell(s) => {
            if s.voltage > 0.0 && !general.coulomb.is_empty() {
                return Err(AnalysisError::Nonlinear { study: "campbell" });
            }
            Ok(StudyResult::Campbell(campbell_general(
                &general,
                &s.speed.points().collect::<Vec<_>>(),
                s.count,
                &s.harmonics,
                on_progress,
            )?))
        }
        Settings::Impulse(s) => Ok(StudyResult::Impulse(impulse_general(&general, s, on_progress)?)),
        Settings::Simulate(s) => Ok(StudyResult::Simulate(Box::new(simulate_general(
            rotor,
            &general,
            s,
            on_progress,
        )?))),
        // Re-meshed and assembled per value (`convergence`).
        Settings::Convergence(s) => Ok(StudyResult::Convergence(convergence(
            rotor, &s.vary, &s.values, s.count, s.speed,
        )?)),
    }
}

/// The analysis's unbalance load and output of an `unbalance` study.
fn unbalance_load(s: &crate::model::Unbalance) -> Unbalance {
    Unbalance {
        node: s.unbalance.at.node,
        moment: s.unbalance.moment(),
        output_node: s.output.node,
        output: s.output.label.clone(),
    }
}
