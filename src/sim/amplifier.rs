//! The high-voltage amplifier, the paper's Eq. (6): τ_A V̇_ER + V_ER = K_A V_o, its output held
//! within 0 … V_ER,max.

use crate::model::Amplifier;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AmplifierLaw {
    /// τ_A [s].
    pub tau: f64,
    /// K_A [-].
    pub gain: f64,
    /// V_ER,max [V].
    pub max_output: f64,
}

impl AmplifierLaw {
    pub fn new(a: &Amplifier) -> AmplifierLaw {
        AmplifierLaw {
            tau: a.tau,
            gain: a.gain,
            max_output: a.max_output,
        }
    }

    /// The voltage the output tends to under the command `u`: K_A u within the limits.
    pub fn target(&self, u: f64) -> f64 {
        (self.gain * u).clamp(0.0, self.max_output)
    }

    /// V̇_ER at voltage `v` under the command `u`.
    pub fn rate(&self, v: f64, u: f64) -> f64 {
        (self.target(u) - v) / self.tau
    }

    /// V_ER after a time `h` with `u` held (zero-order hold): the exact solution of Eq. (6),
    /// V(h) = V∞ + (V(0) − V∞) e^{−h/τ_A}; it stays within the limits when it starts there.
    pub fn advance(&self, v: f64, u: f64, decay: f64) -> f64 {
        let target = self.target(u);
        target + (v - target) * decay
    }

    /// e^{−h/τ_A}, the per-step factor of [`AmplifierLaw::advance`].
    pub fn decay(&self, h: f64) -> f64 {
        (-h / self.tau).exp()
    }

    /// The command that holds V_ER at `voltage` in steady state.
    pub fn command_for(&self, voltage: f64) -> f64 {
        voltage / self.gain
    }

    /// The largest useful command, V_ER,max / K_A.
    pub fn max_command(&self) -> f64 {
        self.max_output / self.gain
    }
}
