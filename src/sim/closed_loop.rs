//! A run: a [`Stepper`] advanced to the end time, a controller sampled every `period` from
//! `start` on (u = 0 before), its command held in between, and the time histories recorded.

use faer::c64;

use super::control::Controller;
use super::sensor::Sensor;
use super::simulation::SimError;
use super::stepper::Stepper;
use crate::elements::er_damper::Contact;
use crate::numerics::report_progress;

/// A controller in the loop: what it reads and how often.
pub struct Sampled {
    pub controller: Box<dyn Controller>,
    pub sensor: Sensor,
    /// Index of the sensor's Z in x.
    pub sensor_dof: usize,
    /// Integrator steps per sampling period.
    pub steps_per_sample: u64,
}

pub struct Settings {
    pub duration: f64,
    /// The controller's first sample [s].
    pub start: f64,
    /// Index in x of the Z that is recorded.
    pub output_dof: usize,
    /// Record every this many steps.
    pub record_every: u64,
    /// Intervals [from, to) [s] over which the mean whirl radius is wanted.
    pub windows: Vec<(f64, f64)>,
    /// Record the orbit at every step from this time on [s].
    pub orbit_from: f64,
    /// Also keep the output at every step (`Recording::output_every_step`).
    pub every_step: bool,
}

/// Time histories at the recorded instants, and the means over the requested windows.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct Recording {
    pub time_s: Vec<f64>,
    /// |Z| at the output [m].
    pub whirl_radius_m: Vec<f64>,
    /// The fixed-frame displacement at the output, Y and Z [m] (Y is the direction of a real
    /// force).
    pub y_m: Vec<f64>,
    pub z_m: Vec<f64>,
    /// The orbit: Y and Z [m] at every step from `Settings::orbit_from` on.
    pub orbit_y_m: Vec<f64>,
    pub orbit_z_m: Vec<f64>,
    /// The command u [V].
    pub control_v: Vec<f64>,
    /// V_ER [V].
    pub v_er_v: Vec<f64>,
    /// Mean whirl radius over each requested window [m] (`None` for a window outside the run).
    pub means_m: Vec<Option<f64>>,
    /// Fraction of the steps in each window during which the damper stuck.
    pub stick_fraction: Vec<Option<f64>>,
    /// The output at every step, from t = 0 (when `Settings::every_step`).
    #[serde(skip)]
    pub output_every_step: Vec<c64>,
    /// Each recorded signal's least and greatest value over the steps a recorded point stands
    /// for (those since the previous one, itself included), so a figure draws the envelope of
    /// what was simulated and not only the recorded samples (a mode above half the recording
    /// rate would alias). Not written out.
    #[serde(skip)]
    pub bands: Bands,
}

/// The least and greatest value of a signal between recorded points (see [`Recording::bands`]).
#[derive(Clone, Debug, Default)]
pub struct Band {
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
}

/// The bands of the recorded signals.
#[derive(Clone, Debug, Default)]
pub struct Bands {
    pub whirl_radius_m: Band,
    pub y_m: Band,
    pub control_v: Band,
    pub v_er_v: Band,
}

/// Running least and greatest values of the signals since the last recorded point.
#[derive(Clone, Copy)]
struct Extremes([(f64, f64); 4]);

impl Extremes {
    const EMPTY: Extremes = Extremes([(f64::INFINITY, f64::NEG_INFINITY); 4]);

    fn take(&mut self, values: [f64; 4]) {
        for (e, v) in self.0.iter_mut().zip(values) {
            *e = (e.0.min(v), e.1.max(v));
        }
    }

    fn push_into(&self, bands: &mut Bands) {
        let all = [
            &mut bands.whirl_radius_m,
            &mut bands.y_m,
            &mut bands.control_v,
            &mut bands.v_er_v,
        ];
        for (band, (lo, hi)) in all.into_iter().zip(self.0) {
            band.lo.push(lo);
            band.hi.push(hi);
        }
    }
}

/// Running sums over one window.
#[derive(Clone, Copy, Default)]
struct Window {
    from: f64,
    to: f64,
    sum: f64,
    samples: u64,
    stuck: u64,
}

impl Window {
    fn take(&mut self, t: f64, r: f64, stuck: bool) {
        if t >= self.from && t < self.to {
            self.sum += r;
            self.samples += 1;
            self.stuck += stuck as u64;
        }
    }

    fn mean(&self) -> Option<f64> {
        (self.samples > 0).then(|| self.sum / self.samples as f64)
    }

    fn stick_fraction(&self) -> Option<f64> {
        (self.samples > 0).then(|| self.stuck as f64 / self.samples as f64)
    }
}

/// Run `stepper` to `settings.duration` with `control` in the loop (none: u = 0 throughout).
/// `on_progress` is told the fraction done now and then (for a progress bar). Stops with
/// [`SimError::NotFinite`] where the output (every step) or the state (every recorded point)
/// stops being finite, so no NaN or ∞ reaches a recording.
pub fn run(
    stepper: &mut Stepper,
    mut control: Option<Sampled>,
    settings: &Settings,
    on_progress: &mut dyn FnMut(f64),
) -> Result<Recording, SimError> {
    let h = stepper.step_size();
    // Never end early: the last step reaches or passes `duration` (by less than a step).
    let total = (settings.duration / h - 1e-9).ceil().max(0.0) as u64;
    let first_sample = (settings.start / h - 1e-9).ceil().max(0.0) as u64;
    let output = stepper.probe(settings.output_dof);
    // The sensor's own probe only where it reads another DOF than the output.
    let sensor = control
        .as_ref()
        .map(|c| (c.sensor_dof != settings.output_dof).then(|| stepper.probe(c.sensor_dof)));
    let mut windows: Vec<Window> = settings
        .windows
        .iter()
        .map(|&(from, to)| Window {
            from,
            to,
            ..Window::default()
        })
        .collect();
    let mut rec = Recording::default();
    let mut extremes = Extremes::EMPTY;
    let (mut u, mut stuck) = (0.0, false);
    for k in 0..=total {
        let t = stepper.time();
        let z = stepper.read(&output);
        let record = k.is_multiple_of(settings.record_every.max(1));
        if !(z.re.is_finite() && z.im.is_finite()) || (record && !stepper.is_finite()) {
            return Err(stepper.overflow());
        }
        for w in &mut windows {
            w.take(t, z.norm(), stuck);
        }
        // The fixed-frame displacement (a rotation in the rotating frame: cheap next to a step).
        let fixed = stepper.to_fixed(z);
        if t >= settings.orbit_from {
            rec.orbit_y_m.push(fixed.re);
            rec.orbit_z_m.push(fixed.im);
        }
        if settings.every_step {
            rec.output_every_step.push(fixed);
        }
        if let (Some(c), Some(probe)) = (control.as_mut(), sensor.as_ref()) {
            if k >= first_sample && (k - first_sample).is_multiple_of(c.steps_per_sample.max(1)) {
                let measured = probe.as_ref().map_or(z, |p| stepper.read(p));
                let r = c.sensor.measure(measured.norm());
                u = c.controller.command(t, r);
            }
        }
        extremes.take([z.norm(), fixed.re, u, stepper.voltage()]);
        if record {
            extremes.push_into(&mut rec.bands);
            extremes = Extremes::EMPTY;
            rec.time_s.push(t);
            rec.whirl_radius_m.push(z.norm());
            rec.y_m.push(fixed.re);
            rec.z_m.push(fixed.im);
            rec.control_v.push(u);
            rec.v_er_v.push(stepper.voltage());
        }
        if k == total {
            break;
        }
        stuck = stepper.step(u) == Some(Contact::Stick);
        report_progress(on_progress, k as usize, total as usize);
    }
    rec.means_m = windows.iter().map(Window::mean).collect();
    rec.stick_fraction = windows.iter().map(Window::stick_fraction).collect();
    Ok(rec)
}
