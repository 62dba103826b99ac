//! `proportional`: u = k_P r, limited to 0 … V_ER,max / K_A (the paper's P control, Fig. 21).

use super::Controller;
use crate::sim::amplifier::AmplifierLaw;

pub struct Proportional {
    gain: f64,
    max: f64,
}

impl Proportional {
    pub fn new(gain: f64, amplifier: AmplifierLaw) -> Proportional {
        Proportional {
            gain,
            max: amplifier.max_command(),
        }
    }
}

impl Controller for Proportional {
    fn command(&mut self, _t: f64, r: f64) -> f64 {
        (self.gain * r).clamp(0.0, self.max)
    }
}
