//! `pid`: u = k_p r + k_i ∫r dt + k_d dr/dt on the sampled whirl radius, limited to
//! 0 … V_ER,max / K_A. The integral is frozen while the output is limited (conditional
//! integration), so it does not wind up; the derivative is the backward difference over a period.

use super::Controller;
use crate::sim::amplifier::AmplifierLaw;

pub struct Pid {
    gains: [f64; 3],
    period: f64,
    max: f64,
    integral: f64,
    previous: Option<f64>,
}

impl Pid {
    /// Gains [k_p, k_i, k_d], sampling period [s].
    pub fn new(gains: [f64; 3], period: f64, amplifier: AmplifierLaw) -> Pid {
        Pid {
            gains,
            period,
            max: amplifier.max_command(),
            integral: 0.0,
            previous: None,
        }
    }
}

impl Controller for Pid {
    fn command(&mut self, _t: f64, r: f64) -> f64 {
        let [kp, ki, kd] = self.gains;
        let rate = self.previous.map_or(0.0, |p| (r - p) / self.period);
        self.previous = Some(r);
        let trial = kp * r + ki * (self.integral + r * self.period) + kd * rate;
        if (0.0..=self.max).contains(&trial) {
            self.integral += r * self.period;
        }
        (kp * r + ki * self.integral + kd * rate).clamp(0.0, self.max)
    }
}
