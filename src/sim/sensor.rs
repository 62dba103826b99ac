//! A gap-sensor pair: the whirl radius r = √(Y² + Z²) = |Z| at a shaft node (the same in both
//! frames, since the frame rotation keeps |z| = |Z|), optionally averaged over a moving window of
//! the controller's samples.

use std::collections::VecDeque;

#[derive(Clone, Debug)]
pub struct Sensor {
    window: usize,
    samples: VecDeque<f64>,
    sum: f64,
}

impl Sensor {
    /// A sensor averaging over `average` [s] (0: none) when read every `period` [s].
    pub fn new(average: f64, period: f64) -> Sensor {
        let window = ((average / period).round() as usize).max(1);
        Sensor {
            window,
            samples: VecDeque::with_capacity(window),
            sum: 0.0,
        }
    }

    /// Take the radius `r` [m]; returns the (averaged) measurement.
    pub fn measure(&mut self, r: f64) -> f64 {
        if self.samples.len() == self.window {
            self.sum -= self.samples.pop_front().unwrap_or(0.0);
        }
        self.samples.push_back(r);
        self.sum += r;
        self.sum / self.samples.len() as f64
    }
}
