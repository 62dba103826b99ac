//! The `impulse` study: the free decay after an impact at rest, one run per ER voltage (held
//! constant), the paper's Fig. 10. An impulse J on Z of a node gives the initial velocity
//! q̇(0) = M⁻¹ J e_k from rest (the impact is short next to every period of interest); the
//! response is read in the impact's direction, Y = Re Z.
//!
//! The decay is summarised by the time after which the response stays below 1/e of its peak
//! (taken at every step): for a single viscous mode about its time constant 1/|Re λ| (give or
//! take the time to the peak and half a period), shorter as the Coulomb friction grows.
//!
//! A rotor with a general support runs on its doubled fixed-frame system (`impulse_general`):
//! the real impulse J acts on the node's Z and Z̄ alike, and the response Z = Y + jZ is read at
//! the output's Z, an elliptical (or planar) orbit as it comes.

use faer::c64;
use serde::Serialize;

use super::simulate::recording_interval;
use super::AnalysisError;
use crate::assembly::{z_index, Frame, GeneralSystem, System};
use crate::elements::er_damper::CoulombForce;
use crate::model::Impulse;
use crate::numerics::BandOrder;
use crate::sim::closed_loop::{self, Band, Recording, Settings};
use crate::sim::simulation::{state_input, state_input_of, Conjugate, Plant};
use crate::sim::{Friction, Simulation, Stepper};

#[derive(Clone, Debug, Serialize)]
pub struct ImpulseRun {
    pub voltage_v: f64,
    pub time_s: Vec<f64>,
    /// Displacement in the impact's direction at the output [m].
    pub y_m: Vec<f64>,
    pub peak_m: f64,
    /// Time after which |Y| stays below peak/e [s] (null if it never does within the run).
    pub decay_time_s: Option<f64>,
    /// |Y| at the end of the run [m].
    pub final_m: f64,
    /// Y's least and greatest value over the steps each recorded point stands for (figures).
    #[serde(skip)]
    pub y_band: Band,
}

#[derive(Clone, Debug, Serialize)]
pub struct ImpulseResult {
    pub input_node: u32,
    pub output: String,
    pub output_node: u32,
    pub impulse_n_s: f64,
    pub time_step_s: f64,
    pub runs: Vec<ImpulseRun>,
}

pub fn impulse(
    system: &System,
    study: &Impulse,
    on_progress: &mut dyn FnMut(f64),
) -> Result<ImpulseResult, AnalysisError> {
    let fm = system.in_frame(Frame::Fixed);
    let n = fm.len();
    let mut blow = vec![c64::new(0.0, 0.0); n];
    blow[z_index(study.at.node)] = c64::new(study.impulse, 0.0);
    let initial = state_input(&fm, &blow).map_err(AnalysisError::Sim)?;
    let friction = one_damper(&system.coulomb, &study.voltage)?;
    let basis = crate::sim::cutoff(study.time_step, 0.0);
    let sim = Simulation::with_cutoff(&fm, 0.0, vec![c64::new(0.0, 0.0); n], friction, None, basis)
        .map_err(AnalysisError::Sim)?;
    runs(&sim, &initial, study, z_index(study.output.node), on_progress)
}

/// `impulse` on a general system (module doc), at rest (its matrices at Ω = 0).
pub fn impulse_general(
    system: &GeneralSystem,
    study: &Impulse,
    on_progress: &mut dyn FnMut(f64),
) -> Result<ImpulseResult, AnalysisError> {
    let gm = system.at(0.0);
    let order = BandOrder::of(&[&system.pattern()]);
    let n = system.len();
    let i = z_index(study.at.node);
    let mut blow = vec![c64::new(0.0, 0.0); n];
    blow[system.z[i]] = c64::new(study.impulse, 0.0);
    blow[system.conj[i]] = c64::new(study.impulse, 0.0);
    let initial = state_input_of(Plant::General(&gm, &order), &blow).map_err(AnalysisError::Sim)?;
    let friction = one_damper(&system.coulomb, &study.voltage)?;
    let conjugate = Conjugate {
        backward: vec![c64::new(0.0, 0.0); n],
        friction_dof: friction.as_ref().map(|f| f.dof + 2),
    };
    let basis = crate::sim::cutoff(study.time_step, 0.0);
    let zero = vec![c64::new(0.0, 0.0); n];
    let sim =
        Simulation::general(&gm, &order, 0.0, zero, conjugate, friction, None, basis).map_err(AnalysisError::Sim)?;
    let output = system.z[z_index(study.output.node)];
    runs(&sim, &initial, study, output, on_progress)
}

/// The friction of the rotor's one ER damper (at its DOF `coulomb` names), refused when the
/// study sets a voltage and there are several.
fn one_damper(coulomb: &[(usize, CoulombForce)], voltages: &[f64]) -> Result<Option<Friction>, AnalysisError> {
    if coulomb.len() > 1 && voltages.iter().any(|v| *v > 0.0) {
        return Err(AnalysisError::Unsupported(
            "the impulse study with V_ER > 0 handles one ER damper; this rotor has several".to_string(),
        ));
    }
    Ok(coulomb.first().map(|(dof, law)| Friction {
        dof: *dof,
        law: law.clone(),
    }))
}

/// One free decay per voltage from the state `initial`, read at DOF `output`.
fn runs(
    sim: &Simulation,
    initial: &[c64],
    study: &Impulse,
    output: usize,
    on_progress: &mut dyn FnMut(f64),
) -> Result<ImpulseResult, AnalysisError> {
    let (input_node, output_node) = (study.at.node, study.output.node);
    let (j, duration) = (study.impulse, study.duration);
    let voltages = &study.voltage;
    let h = study.time_step;
    recording_interval(duration * voltages.len() as f64, h)?; // the length check, over all runs
    let record_every = recording_interval(duration, h)?;
    let mut runs = Vec::new();
    for (i, &v) in voltages.iter().enumerate() {
        let mut stepper = Stepper::new(sim, h, initial, v).map_err(AnalysisError::Sim)?;
        let settings = Settings {
            duration,
            start: duration,
            output_dof: output,
            record_every,
            windows: Vec::new(),
            orbit_from: f64::INFINITY,
            every_step: true,
        };
        let share = 1.0 / voltages.len() as f64;
        let mut progress = |f: f64| on_progress((i as f64 + f) * share);
        let rec = closed_loop::run(&mut stepper, None, &settings, &mut progress).map_err(AnalysisError::Sim)?;
        runs.push(summarise(v, rec, h));
    }
    Ok(ImpulseResult {
        input_node,
        output: study.output.label.clone(),
        output_node,
        impulse_n_s: j,
        time_step_s: h,
        runs,
    })
}

/// Peak and decay from the output at every step (the recorded points are too sparse for them).
fn summarise(voltage: f64, rec: Recording, h: f64) -> ImpulseRun {
    let y: Vec<f64> = rec.output_every_step.iter().map(|z| z.re.abs()).collect();
    let peak = y.iter().fold(0.0_f64, |m, v| m.max(*v));
    let last_above = y.iter().rposition(|v| *v > peak / std::f64::consts::E);
    let decay_time_s = match last_above {
        Some(k) if k + 1 < y.len() => Some((k + 1) as f64 * h),
        _ => None,
    };
    ImpulseRun {
        voltage_v: voltage,
        final_m: y.last().copied().unwrap_or(0.0),
        time_s: rec.time_s,
        y_m: rec.y_m,
        peak_m: peak,
        decay_time_s,
        y_band: rec.bands.y_m,
    }
}
