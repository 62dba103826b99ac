//! Controllers: sampled at their period, their command u (the amplifier's input V_o) held in
//! between (zero-order hold). Each kind is a small type behind [`Controller`], so a user can add
//! one and pass it to [`super::closed_loop::run`].

mod ai_switching;
mod bang_bang;
mod constant;
mod pid;
mod proportional;

pub use ai_switching::AiSwitching;
pub use bang_bang::BangBang;
pub use constant::Constant;
pub use pid::Pid;
pub use proportional::Proportional;

use super::amplifier::AmplifierLaw;
use crate::model::{ControlLaw, Controller as ControllerSpec};

pub trait Controller {
    /// The command u [V] at the sampling instant `t` [s], from the measured whirl radius `r` [m].
    fn command(&mut self, t: f64, r: f64) -> f64;
}

/// The controller a model declares, driving `amplifier`, at spin speed `speed` [rad/s], sampled
/// every `period` [s].
pub fn build(spec: &ControllerSpec, amplifier: AmplifierLaw, speed: f64, period: f64) -> Box<dyn Controller> {
    match &spec.law {
        ControlLaw::AiSwitching {
            step, settle, window, ..
        } => Box::new(AiSwitching::new(*step, *settle, *window, amplifier)),
        ControlLaw::Proportional { gain, .. } => Box::new(Proportional::new(*gain, amplifier)),
        ControlLaw::Pid { kp, ki, kd, .. } => Box::new(Pid::new([*kp, *ki, *kd], period, amplifier)),
        ControlLaw::Constant { voltage, .. } => Box::new(Constant::new(*voltage, amplifier)),
        ControlLaw::BangBang { speeds, voltages, .. } => Box::new(BangBang::new(speeds, voltages, speed, amplifier)),
    }
}
