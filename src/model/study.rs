//! A checked study: its rotor and its kind's typed settings in SI units (angular rates in rad/s).

use serde::Serialize;

use crate::source::Span;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StudyKind {
    Modes,
    Campbell,
    Frf,
    Unbalance,
    Impulse,
    Simulate,
    Convergence,
}

impl StudyKind {
    pub const ALL: [StudyKind; 7] = [
        StudyKind::Modes,
        StudyKind::Campbell,
        StudyKind::Frf,
        StudyKind::Unbalance,
        StudyKind::Impulse,
        StudyKind::Simulate,
        StudyKind::Convergence,
    ];

    pub fn keyword(self) -> &'static str {
        match self {
            StudyKind::Modes => "modes",
            StudyKind::Campbell => "campbell",
            StudyKind::Frf => "frf",
            StudyKind::Unbalance => "unbalance",
            StudyKind::Impulse => "impulse",
            StudyKind::Simulate => "simulate",
            StudyKind::Convergence => "convergence",
        }
    }
}

/// A checked study: its settings typed by kind, every place and reference resolved.
#[derive(Clone, Debug, Serialize)]
pub struct Study {
    pub name: String,
    pub rotor: String,
    /// Index of its rotor in `Model::rotors`.
    #[serde(skip)]
    pub rotor_index: usize,
    /// Its doc comment (`///` lines joined), empty if none: the figures' titles.
    #[serde(skip)]
    pub doc: String,
    #[serde(flatten)]
    pub settings: Settings,
    #[serde(skip)]
    pub span: Span,
}

impl Study {
    pub fn kind(&self) -> StudyKind {
        match self.settings {
            Settings::Modes(_) => StudyKind::Modes,
            Settings::Campbell(_) => StudyKind::Campbell,
            Settings::Frf(_) => StudyKind::Frf,
            Settings::Unbalance(_) => StudyKind::Unbalance,
            Settings::Impulse(_) => StudyKind::Impulse,
            Settings::Simulate(_) => StudyKind::Simulate,
            Settings::Convergence(_) => StudyKind::Convergence,
        }
    }
}

/// Each kind's settings, in SI, filled by the checker from the kind's schema (given or its
/// documented default); nothing is defaulted after checking.
#[derive(Clone, Debug, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Settings {
    Modes(Modes),
    Campbell(Campbell),
    Frf(Frf),
    Unbalance(Unbalance),
    Impulse(Impulse),
    Simulate(Simulate),
    Convergence(Convergence),
}

impl Settings {
    /// The lowest and highest spin speed the study runs at [rad/s] (an impulse is at rest).
    pub fn speed_span(&self) -> (f64, f64) {
        let range = |r: &Range| (r.start, r.start + (r.len() - 1) as f64 * r.step);
        match self {
            Settings::Modes(s) => (s.speed, s.speed),
            Settings::Campbell(s) => range(&s.speed),
            Settings::Frf(s) => (s.speed, s.speed),
            Settings::Unbalance(s) => range(&s.speed),
            Settings::Impulse(_) => (0.0, 0.0),
            Settings::Simulate(s) => (s.speed, s.speed),
            Settings::Convergence(s) => (s.speed, s.speed),
        }
    }
}

/// A place on the rotor: its FE node, and how the model names it (the element, sensor or
/// station it was given by, or `node(N)`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Place {
    pub node: u32,
    pub label: String,
}

/// An unbalance mass `{ at, mass, radius }`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct UnbalanceLoad {
    pub at: Place,
    pub mass: f64,
    pub radius: f64,
}

impl UnbalanceLoad {
    /// m_u e [kg·m]: the force is m_u e Ω².
    pub fn moment(&self) -> f64 {
        self.mass * self.radius
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Modes {
    /// Spin speed [rad/s].
    pub speed: f64,
    pub voltage: f64,
    pub count: usize,
}

#[derive(Clone, Debug, Serialize)]
pub struct Campbell {
    pub speed: Range,
    pub count: usize,
    pub voltage: f64,
    pub harmonics: Vec<f64>,
    /// The diagram's frequency axis (low, high) [rad/s]; `None`: chosen from the branches.
    pub frequency_axis: Option<(f64, f64)>,
    /// Colour the diagram's branches by their logarithmic decrement (else one colour per mode).
    pub color_by_log_dec: bool,
}

#[derive(Clone, Debug, Serialize)]
pub struct Frf {
    pub input: Place,
    pub output: Place,
    /// Excitation frequencies [rad/s].
    pub frequency: Range,
    pub speed: f64,
    pub voltage: f64,
    pub amplitude_scale: AmplitudeScale,
}

/// How a figure plots a response's amplitude.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AmplitudeScale {
    Log,
    Linear,
}

/// The time span a figure of a run shows [s] (`None`: the run's start, its end).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PlotTime {
    pub from: Option<f64>,
    pub to: Option<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Unbalance {
    pub unbalance: UnbalanceLoad,
    pub speed: Range,
    pub output: Place,
    pub voltage: Vec<f64>,
    pub amplitude_scale: AmplitudeScale,
}

#[derive(Clone, Debug, Serialize)]
pub struct Impulse {
    pub at: Place,
    /// [N·s].
    pub impulse: f64,
    pub voltage: Vec<f64>,
    pub duration: f64,
    /// The `output` given, else the rotor's first sensor.
    pub output: Place,
    pub time_step: f64,
    pub plot_time: PlotTime,
}

/// The frame a time simulation is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Frame {
    /// Frame {1}, turning with the shaft (the paper's Eq. 7a).
    Rotating,
    /// The inertial frame {0} (Eq. 7b).
    Fixed,
}

/// Where a closed-loop run starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Initial {
    /// The steady unbalance response at V_ER = 0.
    Steady,
    Rest,
}

#[derive(Clone, Debug, Serialize)]
pub struct Simulate {
    pub speed: f64,
    /// The controller in the loop (index into `Rotor::controllers`), if any.
    pub controller: Option<Ref>,
    /// The sensor the loop reads: the controller's, else the rotor's first (index into
    /// `Rotor::sensors`).
    pub sensor: Option<Ref>,
    pub duration: f64,
    pub unbalance: Option<UnbalanceLoad>,
    /// The `output` given, else the sensor's place.
    pub output: Place,
    pub frame: Frame,
    pub start: f64,
    pub window: f64,
    pub initial: Initial,
    pub time_step: f64,
    pub plot_time: PlotTime,
}

#[derive(Clone, Debug, Serialize)]
pub struct Convergence {
    /// The flexible disk whose `elements` is varied (index into `Rotor::flexible_disks`).
    pub vary: Ref,
    pub values: Vec<u64>,
    pub count: usize,
    pub speed: f64,
}

/// A reference to a declaration of the rotor, resolved by the checker: its index in the rotor's
/// list of that kind, and its name (for reports). Serialised as the name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Ref {
    pub index: usize,
    pub name: String,
}

impl Serialize for Ref {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.name)
    }
}

/// An evenly stepped range `start to stop step step`; `stop` is included when the steps land on it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Range {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
}

impl Range {
    /// Number of points: steps that stay within `stop` (a rounding tolerance of 1e-9 steps).
    pub fn len(&self) -> usize {
        ((self.stop - self.start) / self.step + 1e-9).floor() as usize + 1
    }

    pub fn is_empty(&self) -> bool {
        false
    }

    pub fn points(&self) -> impl Iterator<Item = f64> + '_ {
        (0..self.len()).map(|i| self.start + i as f64 * self.step)
    }
}
