//! The compiled system of Eq. (9) at one spin speed: everything that does not change during a run
//! (the state matrix, the input vectors, the modal decomposition), and the right-hand side
//! ẏ = f(t, y, V_o) as a closure over it.
//!
//! In the frame's coordinates q (z rotating, Z fixed), x = [q; q̇]:
//! ẋ = A x + [0; M⁻¹(Q(t) + f e_d)], A = [[0, I], [−M⁻¹K(Ω), −M⁻¹D(Ω)]] (frame.rs), with the
//! unbalance force Q(t) = Q (rotating frame) or Q e^{jΩt} (fixed frame) and the Coulomb force f
//! on the damper's Z. The friction opposes the damper's fixed-frame velocity, which in the
//! rotating frame is jΩz_d + ż_d (Eq. 5b).

use faer::linalg::solvers::Solve;
use faer::{c64, Mat, Side};

use super::amplifier::AmplifierLaw;
use super::modal::{modal, Modal};
use crate::assembly::{Frame, FrameMatrices};
use crate::elements::er_damper::CoulombForce;
use crate::numerics::eigen::EigenError;

/// The ER damper's friction: the DOF it acts on and its law.
#[derive(Clone, Debug)]
pub struct Friction {
    pub dof: usize,
    pub law: CoulombForce,
}

/// Why a simulation could not be set up; each says what to change.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    Eigen(EigenError),
    /// The modes are not B-orthogonal to working accuracy (a defective or nearly defective
    /// system, e.g. repeated undamped rigid-body modes, or repeated eigenvalues of identical
    /// decoupled parts).
    IllConditioned {
        residual: f64,
    },
    /// The integrator step is too long for the damper's own dynamics: a force held over it no
    /// longer moves the damper along itself, so the friction step is meaningless.
    StepTooLong {
        step: f64,
    },
    /// A stepper started with a non-positive step or a state of the wrong length.
    BadStart {
        step: f64,
        entries: usize,
        expected: usize,
    },
}

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimError::Eigen(e) => write!(f, "{e}"),
            SimError::IllConditioned { residual } => write!(
                f,
                "the rotor's modes do not form a usable basis (their B-orthogonality error reaches \
                 {residual:.1e}): the system is (nearly) defective or has repeated eigenvalues; give every \
                 mode some stiffness or damping, or make identical parts differ"
            ),
            SimError::StepTooLong { step } => write!(
                f,
                "the integrator step {:.3} ms is too long for the ER damper's own dynamics: shorten `time_step` \
                 (or the controller's `period`)",
                step * 1e3
            ),
            SimError::BadStart {
                step,
                entries,
                expected,
            } => write!(
                f,
                "a run needs a positive step and a state of {expected} entries; got step {step} s and {entries} entries"
            ),
        }
    }
}

impl From<EigenError> for SimError {
    fn from(e: EigenError) -> Self {
        SimError::Eigen(e)
    }
}

/// Eq. (9) at one spin speed. Built once; [`Simulation::rhs`] and [`super::Stepper`] read it.
#[derive(Clone, Debug)]
pub struct Simulation {
    pub frame: Frame,
    /// Ω [rad/s].
    pub speed: f64,
    /// Complex DOFs n (the state has 2n + 1 entries).
    pub dofs: usize,
    state: Mat<c64>,
    /// [0; M⁻¹Q]: the unbalance force's input (times e^{jΩt} in the fixed frame).
    pub(super) force_input: Vec<c64>,
    pub friction: Option<Friction>,
    /// [0; M⁻¹e_d]: a unit force on the damper's Z.
    pub(super) friction_input: Vec<c64>,
    pub amplifier: Option<AmplifierLaw>,
    pub(super) modal: Modal,
}

impl Simulation {
    /// Compile Eq. (9) for the frame matrices `fm` at spin speed `speed` [rad/s], the
    /// rotating-frame force amplitude `force` (n entries, e.g. m_u e Ω² on Z of the unbalance
    /// node), the damper's friction and the amplifier driving it (without one, V_ER is held at
    /// the value the state starts with).
    pub fn new(
        fm: &FrameMatrices,
        speed: f64,
        force: Vec<c64>,
        friction: Option<Friction>,
        amplifier: Option<AmplifierLaw>,
    ) -> Result<Simulation, SimError> {
        let n = fm.len();
        let state = fm
            .state_matrix(speed)
            .map_err(|_| SimError::Eigen(EigenError::MassNotPositiveDefinite))?;
        let input = |f: &dyn Fn(usize) -> c64| state_input(fm, &(0..n).map(f).collect::<Vec<_>>());
        let force_input = input(&|i| force[i])?;
        let friction_input = match &friction {
            Some(fr) => input(&|i| c64::new(if i == fr.dof { 1.0 } else { 0.0 }, 0.0))?,
            None => vec![c64::new(0.0, 0.0); 2 * n],
        };
        let modal = modal(fm, speed)?;
        Ok(Simulation {
            frame: fm.frame,
            speed,
            dofs: n,
            state,
            force_input,
            friction,
            friction_input,
            amplifier,
            modal,
        })
    }

    /// The forcing phase at time t: 1 in the rotating frame, e^{jΩt} in the fixed frame.
    pub fn force_phase(&self, t: f64) -> c64 {
        match self.frame {
            Frame::Rotating => c64::new(1.0, 0.0),
            Frame::Fixed => c64::new(0.0, self.speed * t).exp(),
        }
    }

    /// A displacement read in this frame at time t, in the fixed frame (Z = e^{jΩt} z).
    pub fn to_fixed(&self, t: f64, q: c64) -> c64 {
        match self.frame {
            Frame::Rotating => q * c64::new(0.0, self.speed * t).exp(),
            Frame::Fixed => q,
        }
    }

    /// The damper's fixed-frame velocity in this frame's coordinates: jΩq_d + q̇_d (rotating),
    /// q̇_d (fixed), from a state x = [q; q̇].
    pub fn damper_velocity(&self, dof: usize, x: &[c64]) -> c64 {
        let qdot = x[self.dofs + dof];
        match self.frame {
            Frame::Rotating => qdot + c64::new(0.0, self.speed) * x[dof],
            Frame::Fixed => qdot,
        }
    }

    /// The right-hand side of Eq. (9), f(t, y, V_o, ẏ), y = [z; ż; V_ER] (2n + 1 complex entries,
    /// V_ER in the real part of the last), for any integrator. The friction uses Karnopp's
    /// stick–slip model: while the damper's speed is within `stick_velocity` [m/s] it is held if
    /// the force that holds it (the one that makes its acceleration zero) is within F_ER (Eq. 8),
    /// and otherwise slides in the direction it is pushed. rotor's own [`super::Stepper`] needs
    /// no such window (it resolves stick exactly over each step).
    pub fn rhs(&self, stick_velocity: f64) -> impl Fn(f64, &[c64], f64, &mut [c64]) + '_ {
        move |t, y, v_o, dy| {
            let n2 = 2 * self.dofs;
            let phase = self.force_phase(t);
            for (i, d) in dy.iter_mut().enumerate().take(n2) {
                let mut s = self.force_input[i] * phase;
                for (j, yj) in y.iter().enumerate().take(n2) {
                    s += self.state[(i, j)] * yj;
                }
                *d = s;
            }
            let v_er = y[n2].re;
            if let Some(fr) = &self.friction {
                let f = self.karnopp(fr, y, dy, v_er, stick_velocity);
                for (d, b) in dy.iter_mut().zip(&self.friction_input) {
                    *d += b * f;
                }
            }
            let rate = self.amplifier.map_or(0.0, |a| a.rate(v_er, v_o));
            dy[n2] = c64::new(rate, 0.0);
        }
    }

    /// Karnopp's friction force given the friction-free derivative `dy`.
    fn karnopp(&self, fr: &Friction, y: &[c64], dy: &[c64], v_er: f64, window: f64) -> c64 {
        let limit = fr.law.magnitude(v_er);
        let v = self.damper_velocity(fr.dof, y);
        if v.norm() > window {
            return -v / v.norm() * limit;
        }
        // The damper velocity's rate without friction, and per unit friction force.
        let push = self.damper_velocity(fr.dof, dy);
        let per_force = self.friction_input[self.dofs + fr.dof];
        let hold = -push / per_force;
        if hold.norm() <= limit {
            hold
        } else {
            -push / push.norm() * limit
        }
    }
}

/// [0; M⁻¹f]: the state's rate under the force `f` (n entries), also the state right after an
/// impulse `f` [N·s] from rest.
pub fn state_input(fm: &FrameMatrices, f: &[c64]) -> Result<Vec<c64>, SimError> {
    let n = fm.len();
    let llt =
        fm.m.to_dense()
            .llt(Side::Lower)
            .map_err(|_| SimError::Eigen(EigenError::MassNotPositiveDefinite))?;
    let re = llt.solve(Mat::from_fn(n, 1, |i, _| f[i].re));
    let im = llt.solve(Mat::from_fn(n, 1, |i, _| f[i].im));
    Ok((0..2 * n)
        .map(|i| {
            if i < n {
                c64::new(0.0, 0.0)
            } else {
                c64::new(re[(i - n, 0)], im[(i - n, 0)])
            }
        })
        .collect())
}
