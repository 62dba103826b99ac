//! `constant`: V_ER held at a fixed voltage through the amplifier, u = V / K_A; for comparisons.

use super::Controller;
use crate::sim::amplifier::AmplifierLaw;

pub struct Constant {
    u: f64,
}

impl Constant {
    pub fn new(voltage: f64, amplifier: AmplifierLaw) -> Constant {
        Constant {
            u: amplifier.command_for(voltage.min(amplifier.max_output)),
        }
    }
}

impl Controller for Constant {
    fn command(&mut self, _t: f64, _r: f64) -> f64 {
        self.u
    }
}
