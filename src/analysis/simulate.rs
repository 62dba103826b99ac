//! The `simulate` study: a closed-loop run at a constant spin speed with the unbalance, the ER
//! damper's friction, the amplifier and a controller (the paper's Figs. 17–19 and 21).
//!
//! The run starts from the steady unbalance response at V_ER = 0 (`initial: steady`, so the
//! start-up transient of a lightly damped rotor does not mask the control) or from rest
//! (`initial: rest`, as the paper does); the controller is switched on at `start`. The summary
//! compares the mean whirl radius over the `window` before `start` (uncontrolled) with that over
//! the last `window` of the run (controlled).
//!
//! A rotor with a general support runs in the fixed frame on its doubled system
//! (`simulate_general`, the checker refuses the rotating frame there): the unbalance is
//! Q e^{jΩt} on Z and Q e^{−jΩt} on Z̄, the steady start the `unbalance` study's solve at ±jΩ, and
//! the whirl radius |Z| of an elliptical orbit varies over a revolution (its mean over a window
//! is what the summary compares).

use faer::c64;
use serde::Serialize;

use super::AnalysisError;
use crate::assembly::{z_index, Frame, GeneralMatrices, GeneralSystem, System};
use crate::model::{Initial, Rotor, Simulate};
use crate::numerics::{BandOrder, Pencil};
use crate::sim::amplifier::AmplifierLaw;
use crate::sim::closed_loop::{self, Recording, Sampled, Settings};
use crate::sim::sensor::Sensor as Averaging;
use crate::sim::simulation::Conjugate;
use crate::sim::{control, Friction, Simulation, Stepper};

/// Recorded points per run, about (the step is a whole number of integrator steps).
pub const RECORDED_POINTS: f64 = 4000.0;

/// Most orbit points kept (the last window's steps, or the last this many).
const ORBIT_POINTS: f64 = 20_000.0;

/// Runs needing more integrator steps are refused: at about a microsecond a step, that is
/// minutes of computing, almost always a mistaken `time_step` or `duration`.
const MAX_STEPS: f64 = 2e8;

/// The recording interval in steps for a run of `duration` at step `h`, after checking the run is
/// not absurdly long.
pub fn recording_interval(duration: f64, h: f64) -> Result<u64, AnalysisError> {
    let steps = duration / h;
    if steps > MAX_STEPS {
        return Err(AnalysisError::Unsupported(format!(
            "the run needs {steps:.1e} integrator steps (duration / time_step), more than {MAX_STEPS:.0e}: \
             lengthen `time_step` or shorten `duration`"
        )));
    }
    Ok(((steps / RECORDED_POINTS).round() as u64).max(1))
}

#[derive(Clone, Debug, Serialize)]
pub struct SimulateSummary {
    /// Mean whirl radius over the window before the controller starts [m] (null when the run
    /// starts less than a window before it).
    pub uncontrolled_mean_whirl_m: Option<f64>,
    /// Mean whirl radius over the last window of the run [m].
    pub controlled_mean_whirl_m: Option<f64>,
    /// V_ER at the end of the run [V].
    pub final_v_er_v: f64,
    /// Share of the last window's steps with the damper stuck.
    pub controlled_stick_fraction: Option<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct SimulateResult {
    pub speed_rad_s: f64,
    pub frame: Frame,
    pub controller: Option<String>,
    pub output: String,
    pub output_node: u32,
    pub start_s: f64,
    pub window_s: f64,
    pub time_step_s: f64,
    #[serde(flatten)]
    pub recording: Recording,
    pub summary: SimulateSummary,
}

/// The integrator step: the largest whole fraction of the sampling period not above `max`
/// (both positive: the checker's bounds).
pub fn step_within(period: f64, max: f64) -> (f64, u64) {
    let per = (period / max - 1e-9).ceil().max(1.0);
    (period / per, per as u64)
}

/// What the controller, its amplifier and sensor of a `simulate` study are, and the friction of
/// the damper the amplifier drives (at `coulomb`'s DOF).
struct Loop<'a> {
    spec: Option<&'a crate::model::Controller>,
    sensor: Option<&'a crate::model::Sensor>,
    law: Option<AmplifierLaw>,
    friction: Option<Friction>,
}

fn control_loop<'a>(
    rotor: &'a Rotor,
    study: &Simulate,
    coulomb: &[(usize, crate::elements::er_damper::CoulombForce)],
) -> Loop<'a> {
    let spec = study.controller.as_ref().map(|c| &rotor.controllers[c.index]);
    let amplifier = spec.map(|c| &rotor.amplifiers[c.amplifier.index]);
    // Only the damper the controller's amplifier drives sees a voltage; any other stays at 0 V,
    // where its Coulomb force is zero.
    let friction = match amplifier {
        Some(a) => coulomb.iter().find(|(_, f)| f.damper == a.damper),
        None => None,
    }
    .map(|(dof, law)| Friction {
        dof: *dof,
        law: law.clone(),
    });
    Loop {
        spec,
        sensor: study.sensor.as_ref().map(|s| &rotor.sensors[s.index]),
        law: amplifier.map(AmplifierLaw::new),
        friction,
    }
}

/// The integrator step, and the steps per sampling period: `constant` and `bang_bang` have no
/// sampling period and are read every `time_step`.
fn steps(spec: Option<&crate::model::Controller>, max_step: f64) -> (f64, f64, u64) {
    let period = spec.and_then(|c| c.period).unwrap_or(max_step);
    let (h, per) = step_within(period, max_step);
    (period, h, per)
}

pub fn simulate(
    rotor: &Rotor,
    system: &System,
    study: &Simulate,
    on_progress: &mut dyn FnMut(f64),
) -> Result<SimulateResult, AnalysisError> {
    let (speed, frame) = (study.speed, study.frame);
    let setup = control_loop(rotor, study, &system.coulomb);
    let fm = system.in_frame(frame);
    let mut force = vec![c64::new(0.0, 0.0); fm.len()];
    if let Some(u) = &study.unbalance {
        force[z_index(u.at.node)] = c64::new(u.moment() * speed * speed, 0.0);
    }
    let initial = match study.initial {
        Initial::Rest => vec![c64::new(0.0, 0.0); 2 * fm.len()],
        Initial::Steady => steady_state(system, speed, frame, &force)?,
    };
    let (period, h, steps_per_sample) = steps(setup.spec, study.time_step);
    let basis = crate::sim::cutoff(h, speed);
    let sim = Simulation::with_cutoff(&fm, speed, force, setup.friction.clone(), setup.law, basis)
        .map_err(AnalysisError::Sim)?;
    let dof = |node: u32| z_index(node);
    run(
        &sim,
        &initial,
        study,
        &setup,
        (period, h, steps_per_sample),
        frame,
        &dof,
        on_progress,
    )
}

/// `simulate` on a general system (module doc): fixed frame, doubled coordinates.
pub fn simulate_general(
    rotor: &Rotor,
    system: &GeneralSystem,
    study: &Simulate,
    on_progress: &mut dyn FnMut(f64),
) -> Result<SimulateResult, AnalysisError> {
    let speed = study.speed;
    let setup = control_loop(rotor, study, &system.coulomb);
    let gm = system.at(speed);
    let order = BandOrder::of(&[&system.pattern()]);
    let n = system.len();
    let (mut forward, mut backward) = (vec![c64::new(0.0, 0.0); n], vec![c64::new(0.0, 0.0); n]);
    if let Some(u) = &study.unbalance {
        let q = c64::new(u.moment() * speed * speed, 0.0);
        forward[system.z[z_index(u.at.node)]] = q;
        backward[system.conj[z_index(u.at.node)]] = q;
    }
    let initial = match study.initial {
        Initial::Rest => vec![c64::new(0.0, 0.0); 2 * n],
        Initial::Steady => steady_state_general(&gm, &order, speed, &forward, &backward)?,
    };
    let (period, h, steps_per_sample) = steps(setup.spec, study.time_step);
    let basis = crate::sim::cutoff(h, speed);
    let conjugate = Conjugate {
        backward,
        friction_dof: setup.friction.as_ref().map(|f| f.dof + 2),
    };
    let sim = Simulation::general(
        &gm,
        &order,
        speed,
        forward,
        conjugate,
        setup.friction.clone(),
        setup.law,
        basis,
    )
    .map_err(AnalysisError::Sim)?;
    let dof = |node: u32| system.z[z_index(node)];
    run(
        &sim,
        &initial,
        study,
        &setup,
        (period, h, steps_per_sample),
        Frame::Fixed,
        &dof,
        on_progress,
    )
}

/// The closed-loop run of a compiled simulation from `initial`; `dof` maps a node to the index
/// of its Z in the state.
#[allow(clippy::too_many_arguments)]
fn run(
    sim: &Simulation,
    initial: &[c64],
    study: &Simulate,
    setup: &Loop,
    (period, h, steps_per_sample): (f64, f64, u64),
    frame: Frame,
    dof: &dyn Fn(u32) -> usize,
    on_progress: &mut dyn FnMut(f64),
) -> Result<SimulateResult, AnalysisError> {
    let (speed, duration) = (study.speed, study.duration);
    let (spec, sensor, law) = (setup.spec, setup.sensor, setup.law);
    let output_node = study.output.node;
    let mut stepper = Stepper::new(sim, h, initial, 0.0).map_err(AnalysisError::Sim)?;
    let (start, window) = (study.start, study.window);
    let sampled = match (spec, law) {
        (Some(c), Some(a)) => Some(Sampled {
            controller: control::build(c, a, speed, period),
            sensor: Averaging::new(sensor.map_or(0.0, |s| s.average), period),
            sensor_dof: dof(sensor.map_or(output_node, |s| s.node)),
            steps_per_sample,
        }),
        _ => None,
    };
    // The last window never reaches back before the controller starts (the window before it is
    // the uncontrolled one); both hold whole steps, the last ending at `duration`.
    let last_from = (duration - window).max(if spec.is_some() { start } else { 0.0 });
    let settings = Settings {
        duration,
        start,
        output_dof: dof(output_node),
        record_every: recording_interval(duration, h)?,
        windows: vec![(start - window, start), (last_from + h / 2.0, duration + h / 2.0)],
        orbit_from: (duration - window).max(duration - ORBIT_POINTS * h),
        every_step: false,
    };
    let recording = closed_loop::run(&mut stepper, sampled, &settings, on_progress).map_err(AnalysisError::Sim)?;
    let summary = SimulateSummary {
        uncontrolled_mean_whirl_m: if start >= window { recording.means_m[0] } else { None },
        controlled_mean_whirl_m: recording.means_m[1],
        final_v_er_v: stepper.voltage(),
        controlled_stick_fraction: recording.stick_fraction[1],
    };
    Ok(SimulateResult {
        speed_rad_s: speed,
        frame,
        controller: spec.map(|c| c.name.clone()),
        output: study.output.label.clone(),
        output_node,
        start_s: start,
        window_s: window,
        time_step_s: h,
        recording,
        summary,
    })
}

/// The steady synchronous response to the unbalance at V_ER = 0 as a state of `frame`: the
/// `unbalance` study's linear solve, A(Ω)u = Q with A = P(0) of the rotating-frame pencil (z = u,
/// ż = 0); in the fixed frame Z = u, Ż = jΩu at t = 0.
pub fn steady_state(system: &System, speed: f64, frame: Frame, force: &[c64]) -> Result<Vec<c64>, AnalysisError> {
    let singular = AnalysisError::Singular { speed_rad_s: speed };
    let pencil = Pencil::new(&system.in_frame(Frame::Rotating));
    let mut lu = pencil.workspace();
    pencil
        .factor(c64::new(0.0, 0.0), speed, &mut lu)
        .map_err(|_| singular.clone())?;
    let n = force.len();
    let mut u: Vec<c64> = (0..n).map(|p| force[pencil.dof(p)]).collect();
    lu.solve_in_place(&mut u);
    if !u.iter().all(|x| x.re.is_finite() && x.im.is_finite()) {
        return Err(singular);
    }
    let rate = match frame {
        Frame::Rotating => c64::new(0.0, 0.0),
        Frame::Fixed => c64::new(0.0, speed),
    };
    let q: Vec<c64> = (0..n).map(|i| u[pencil.position(i)]).collect();
    Ok(q.iter().copied().chain(q.iter().map(|x| rate * x)).collect())
}

/// The steady response to the unbalance at V_ER = 0 of a general system as a state x = [q; q̇]
/// at t = 0: X₊ e^{jΩt} + X₋ e^{−jΩt} with P(jΩ)X₊ = F₊ (the Z rows) and P(−jΩ)X₋ = F₋ (the Z̄
/// rows), the `unbalance` study's solve and its conjugate partner.
fn steady_state_general(
    gm: &GeneralMatrices,
    order: &BandOrder,
    speed: f64,
    forward: &[c64],
    backward: &[c64],
) -> Result<Vec<c64>, AnalysisError> {
    let singular = AnalysisError::Singular { speed_rad_s: speed };
    let pencil = Pencil::general(gm, order.clone());
    let mut lu = pencil.workspace();
    let mut solve = |s: c64, f: &[c64]| -> Result<Vec<c64>, AnalysisError> {
        pencil.factor(s, speed, &mut lu).map_err(|_| singular.clone())?;
        let mut x: Vec<c64> = (0..f.len()).map(|p| f[pencil.dof(p)]).collect();
        lu.solve_in_place(&mut x);
        if !x.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
            return Err(singular.clone());
        }
        Ok((0..f.len()).map(|i| x[pencil.position(i)]).collect())
    };
    let spin = c64::new(0.0, speed);
    let (plus, minus) = (solve(spin, forward)?, solve(-spin, backward)?);
    let q = plus.iter().zip(&minus).map(|(a, b)| a + b);
    let v = plus.iter().zip(&minus).map(|(a, b)| spin * (a - b));
    Ok(q.chain(v).collect())
}
