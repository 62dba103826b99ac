//! `ai_switching`, the paper's Eq. (10): at a constant spin speed, average the whirl radius over a
//! window (r₀), step the voltage by ΔV_ER, wait the settling time t_d, average again (r₁), then
//! hold u = 0 if Δr_ave/ΔV_ER = (r₁ − r₀)/ΔV_ER > 0 and u = V_ER,max / K_A otherwise. With the
//! window equal to t_d this is the paper's timing: the uncontrolled response over t_d, the trial
//! over 2t_d, then the choice (section 5.5). The choice is held while the speed stays constant,
//! which it does in a `simulate` study.

use super::Controller;
use crate::sim::amplifier::AmplifierLaw;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    /// Averaging r₀ at the starting voltage until `until`.
    Baseline { until: f64 },
    /// At the trial voltage: waiting until `from`, then averaging r₁ until `until`.
    Trial { base: f64, from: f64, until: f64 },
    /// The choice made.
    Hold,
}

pub struct AiSwitching {
    step: f64,
    settle: f64,
    window: f64,
    amplifier: AmplifierLaw,
    phase: Option<Phase>,
    sum: f64,
    samples: u64,
    u: f64,
}

impl AiSwitching {
    /// Trial step ΔV_ER [V], settling time t_d [s], averaging window [s].
    pub fn new(step: f64, settle: f64, window: f64, amplifier: AmplifierLaw) -> AiSwitching {
        AiSwitching {
            step,
            settle,
            window,
            amplifier,
            phase: None,
            sum: 0.0,
            samples: 0,
            u: 0.0,
        }
    }

    fn average(&mut self, r: f64) {
        self.sum += r;
        self.samples += 1;
    }

    /// The mean of the samples taken (at least one), and a fresh sum.
    fn take_mean(&mut self) -> f64 {
        let mean = self.sum / self.samples as f64;
        self.sum = 0.0;
        self.samples = 0;
        mean
    }
}

impl Controller for AiSwitching {
    fn command(&mut self, t: f64, r: f64) -> f64 {
        let phase = *self.phase.get_or_insert(Phase::Baseline { until: t + self.window });
        match phase {
            // A window shorter than the sampling period still takes one sample.
            Phase::Baseline { until } if t < until || self.samples == 0 => self.average(r),
            Phase::Baseline { .. } => {
                let base = self.take_mean();
                self.u = self.amplifier.command_for(self.step);
                let from = t + self.settle;
                self.phase = Some(Phase::Trial {
                    base,
                    from,
                    until: from + self.window,
                });
            }
            Phase::Trial { from, .. } if t < from => {}
            Phase::Trial { until, .. } if t < until || self.samples == 0 => self.average(r),
            Phase::Trial { base, .. } => {
                let slope = (self.take_mean() - base) / self.step;
                self.u = if slope > 0.0 { 0.0 } else { self.amplifier.max_command() };
                self.phase = Some(Phase::Hold);
            }
            Phase::Hold => {}
        }
        self.u
    }
}
