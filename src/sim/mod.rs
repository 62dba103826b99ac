//! Time simulation: the paper's Eq. (9), ẏ = f(y, V_o) with y = [z; ż; V_ER], the rotor's linear
//! equations (Eq. 7a rotating frame, 7b fixed frame) plus the ER damper's Coulomb friction with
//! stiction (Eqs. 5b, 8), the amplifier (Eq. 6), sensors and sampled controllers (Eq. 10).
//!
//! - [`Simulation`] is built once per run from the assembled matrices at a spin speed. It exposes
//!   the right-hand side as a plain closure ([`Simulation::rhs`]) for any integrator, and
//! - [`Stepper`], rotor's own integrator: the linear part discretised exactly in a truncated
//!   modal basis plus the residual flexibility of the modes left out, the friction solved
//!   implicitly over each step (docs/theory.md §7).
//! - [`closed_loop::run`] drives a stepper with a sensor and a [`control::Controller`] sampled
//!   with a zero-order hold, and records the time histories.
//!
//! ```
//! use faer::{c64, Mat};
//! use rotor::assembly::{Frame, FrameMatrices, Matrix};
//! use rotor::sim::Simulation;
//!
//! // A 1-DOF oscillator m = 1 kg, k = 100 N/m, c = 0.1 N·s/m, no friction, no forcing.
//! let one = |v: f64| Matrix::from_dense(&Mat::from_fn(1, 1, |_, _| v));
//! let fm = FrameMatrices {
//!     frame: Frame::Fixed, m: one(1.0), c: one(0.1), g: one(0.0),
//!     k0: one(100.0), k1: one(0.0), k2: one(0.0),
//! };
//! let sim = Simulation::new(&fm, 0.0, vec![c64::new(0.0, 0.0)], None, None).unwrap();
//! let f = sim.rhs(1e-9);
//! // y = [z; ż; V_ER]: displaced 1 mm, at rest.
//! let y = [c64::new(1e-3, 0.0), c64::new(0.0, 0.0), c64::new(0.0, 0.0)];
//! let mut dy = [c64::new(0.0, 0.0); 3];
//! f(0.0, &y, 0.0, &mut dy);
//! assert!((dy[1].re + 0.1).abs() < 1e-12); // z̈ = −k z / m
//! ```

pub mod amplifier;
pub mod closed_loop;
pub mod control;
pub mod modal;
mod operator;
mod refine;
pub mod sensor;
pub mod simulation;
pub mod stepper;

pub use simulation::{cutoff, Friction, SimError, Simulation};
pub use stepper::Stepper;
