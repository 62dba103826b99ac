//! `bang_bang`: a voltage per spin-speed band, chosen from critical speeds known beforehand (the
//! scheme of the paper's Refs. [3, 7]). At a constant spin speed it holds one voltage.

use super::Controller;
use crate::sim::amplifier::AmplifierLaw;

pub struct BangBang {
    u: f64,
}

impl BangBang {
    /// `voltages[i]` for speeds from `speeds[i-1]` up to `speeds[i]` (one more voltage than speeds).
    pub fn new(speeds: &[f64], voltages: &[f64], speed: f64, amplifier: AmplifierLaw) -> BangBang {
        let band = speeds.iter().filter(|s| speed >= **s).count();
        let voltage = voltages.get(band).copied().unwrap_or(0.0);
        BangBang {
            u: amplifier.command_for(voltage.min(amplifier.max_output)),
        }
    }
}

impl Controller for BangBang {
    fn command(&mut self, _t: f64, _r: f64) -> f64 {
        self.u
    }
}
