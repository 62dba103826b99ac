//! The compiled system of Eq. (9) at one spin speed: everything that does not change during a run
//! (the banded operators, the input vectors, the truncated modal basis and the residual
//! flexibility of the modes left out), and the right-hand side ẏ = f(t, y, V_o) as a closure over it.
//!
//! In the frame's coordinates q (z rotating, Z fixed), x = [q; q̇]:
//! M q̈ + D(Ω) q̇ + K(Ω) q = Q(t) + f e_d, with the unbalance force Q(t) = Q (rotating frame) or
//! Q e^{jΩt} (fixed frame) and the Coulomb force f on the damper's Z. The friction opposes the
//! damper's fixed-frame velocity, which in the rotating frame is jΩz_d + ż_d (Eq. 5b).
//!
//! A general (conjugate-coupled) system (docs/theory.md §4.6) runs in the fixed frame only, on
//! its doubled coordinates q = [… Z, Z̄ …]: the unbalance is Q e^{jΩt} on the Z rows and its
//! conjugate Q̄ e^{−jΩt} on the Z̄ rows (a second forcing frequency, `backward`), and the
//! Coulomb force f acts as f on the damper's Z and f̄ on its Z̄ (`Simulation::general`).

use faer::c64;

use super::amplifier::AmplifierLaw;
use super::modal::{modal, Modal};
use super::operator::Operator;
use crate::assembly::{Frame, FrameMatrices, GeneralMatrices};
use crate::elements::er_damper::CoulombForce;
use crate::numerics::eigen::EigenError;
use crate::numerics::BandOrder;

const ZERO: c64 = c64 { re: 0.0, im: 0.0 };

/// The ER damper's friction: the DOF it acts on and its law.
#[derive(Clone, Debug)]
pub struct Friction {
    pub dof: usize,
    pub law: CoulombForce,
}

/// The matrices a simulation is compiled from.
#[derive(Clone, Copy)]
pub enum Plant<'a> {
    /// A frame's (an isotropic rotor's: complex symmetric).
    Frame(&'a FrameMatrices),
    /// A general system's at the run's speed (`GeneralSystem::at`, fixed frame), in the band
    /// order of its structural pattern.
    General(&'a GeneralMatrices, &'a BandOrder),
}

impl Plant<'_> {
    pub fn len(&self) -> usize {
        match self {
            Plant::Frame(fm) => fm.len(),
            Plant::General(gm, _) => gm.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn frame(&self) -> Frame {
        match self {
            Plant::Frame(fm) => fm.frame,
            Plant::General(..) => Frame::Fixed,
        }
    }

    fn operator(&self, speed: f64) -> Result<Operator, SimError> {
        match self {
            Plant::Frame(fm) => Operator::new(fm, speed),
            Plant::General(gm, order) => Operator::general(gm, order, speed),
        }
    }
}

/// What a general system adds to a run: the backward unbalance force Q̄ e^{−jΩt} (on the Z̄
/// rows) and the damper's conjugate DOF Z̄_d, on which the friction acts as f̄.
#[derive(Clone, Debug, Default)]
pub struct Conjugate {
    pub backward: Vec<c64>,
    pub friction_dof: Option<usize>,
}

/// Why a simulation could not be set up or run; each says what to change.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    Eigen(EigenError),
    /// A mode is defective (a double eigenvalue with one mode shape, a Jordan block): a_k of the
    /// modal form vanishes (`measure` = |a_k| against its scale) or its shape cannot be made
    /// accurate (`measure` = its relative residual).
    Defective {
        lambda: c64,
        measure: f64,
    },
    /// More than `most` modes lie below the basis's cut-off (`floor` × `BASIS_FACTOR`, `floor` =
    /// π/h + Ω the forcing band).
    BasisTooLarge {
        most: usize,
        floor: f64,
    },
    /// P(jΩ) is singular: an undamped mode at exactly the unbalance's frequency.
    Resonant {
        speed: f64,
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
    /// An input (force, initial state) or the response is not finite: `time` is where it was
    /// found [s], `growing` the fastest-growing retained eigenvalue when the rotor is unstable.
    NotFinite {
        time: f64,
        what: &'static str,
        growing: Option<c64>,
    },
}

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimError::Eigen(e) => write!(f, "{e}"),
            SimError::Defective { lambda, measure } => write!(
                f,
                "the rotor's mode at λ = {:.4e} {:+.4e}j 1/s is defective or nearly so (a double eigenvalue with a \
                 single mode shape; defect measure {measure:.1e}), so its motion is not a sum of modes: a rigid-body mode \
                 without support or damping, or a mode damped exactly critically; add a support, or change that \
                 mode's damping or stiffness slightly",
                lambda.re, lambda.im
            ),
            SimError::BasisTooLarge { most, floor } => write!(
                f,
                "the modal basis would hold more than {most} modes: the step resolves frequencies up to {:.4e} \
                 rad/s, where this mesh has that many; lengthen `time_step`, or mesh coarser",
                floor
            ),
            SimError::Resonant { speed } => write!(
                f,
                "an undamped mode resonates exactly with the unbalance at {speed:.3} rad/s (P(jΩ) is singular), so \
                 there is no steady forced response: add damping or change the speed"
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
            SimError::NotFinite { time, what, growing } => match growing {
                Some(l) => write!(
                    f,
                    "the {what} overflowed at t = {time:.6} s: the rotor is unstable here (its mode at λ = {:.4e} \
                     {:+.4e}j 1/s grows by e every {:.3e} s); shorten `duration`, or add damping / change the speed \
                     so that every mode decays",
                    l.re,
                    l.im,
                    1.0 / l.re
                ),
                None => write!(
                    f,
                    "the {what} is not finite at t = {time:.6} s: check that the forces, the impulse and the initial \
                     state are finite and of physical size"
                ),
            },
        }
    }
}

impl From<EigenError> for SimError {
    fn from(e: EigenError) -> Self {
        SimError::Eigen(e)
    }
}

/// The cut-off |λ| [1/s] of the retained modes for a run at step `step` [s] and spin speed
/// `speed` [rad/s]: `BASIS_FACTOR` times the highest frequency the run's forces carry — the step's
/// Nyquist frequency π/h (a force held over steps of h, the friction's and the controller's,
/// carries its content up to there; the controller's own π/T is lower since h ≤ T) plus Ω (a
/// frame's frequencies are shifted by up to Ω). A mode above it answers quasi-statically to
/// within (ω/ω_k)² ≤ 1/BASIS_FACTOR² ≈ 6e-4 (Craig & Kurdila, *Fundamentals of Structural
/// Dynamics*, 2006, §17.2 mode acceleration), which the residual flexibility supplies.
pub fn cutoff(step: f64, speed: f64) -> f64 {
    BASIS_FACTOR * (std::f64::consts::PI / step + speed.abs())
}

/// Ratio of the cut-off to the highest forcing frequency (see [`cutoff`]; the basis-size test in
/// tests/it/sim.rs shows the response converged there).
pub const BASIS_FACTOR: f64 = 40.0;

/// The quasi-static response of the modes left out of the basis (mode acceleration): to the
/// unbalance, r_Q = P(s_Q)⁻¹Q − Σ_k φ_k β_k/(s_Q − λ_k) at the unbalance's own frequency s_Q (0
/// rotating, jΩ fixed; exact in the steady state), and to a unit force held on the damper,
/// r_d = K(Ω)⁻¹e_d + Σ_k φ_kβ_k/λ_k. Both vanish when every mode is retained.
#[derive(Clone, Debug)]
pub(super) struct Residual {
    pub unbalance: Vec<c64>,
    /// s_Q.
    pub forcing: c64,
    pub friction: Vec<c64>,
    /// A general system's: to the backward unbalance at −s_Q, and to a unit force on Z̄_d.
    pub conjugate: Option<(Vec<c64>, Vec<c64>)>,
}

/// Eq. (9) at one spin speed. Built once; [`Simulation::rhs`] and [`super::Stepper`] read it.
pub struct Simulation {
    pub frame: Frame,
    /// Ω [rad/s].
    pub speed: f64,
    /// Complex DOFs n (the state has 2n + 1 entries).
    pub dofs: usize,
    pub(super) operator: Operator,
    /// Q: the unbalance force (times e^{jΩt} in the fixed frame), n entries.
    force: Vec<c64>,
    pub friction: Option<Friction>,
    /// M⁻¹e_d: the acceleration of a unit force on the damper's Z.
    friction_rate: Vec<c64>,
    pub amplifier: Option<AmplifierLaw>,
    pub(super) modal: Modal,
    pub(super) residual: Residual,
    /// A general system's backward force and conjugate damper DOF, and M⁻¹e_d̄.
    pub(super) conjugate: Option<(Conjugate, Vec<c64>)>,
}

impl Simulation {
    /// Compile Eq. (9) for the frame matrices `fm` at spin speed `speed` [rad/s], the
    /// rotating-frame force amplitude `force` (n entries, e.g. m_u e Ω² on Z of the unbalance
    /// node), the damper's friction and the amplifier driving it (without one, V_ER is held at
    /// the value the state starts with), in the basis of all 2n modes. For a long or large run,
    /// [`Simulation::with_cutoff`] with [`cutoff`] keeps only the modes the step can resolve.
    pub fn new(
        fm: &FrameMatrices,
        speed: f64,
        force: Vec<c64>,
        friction: Option<Friction>,
        amplifier: Option<AmplifierLaw>,
    ) -> Result<Simulation, SimError> {
        Simulation::with_cutoff(fm, speed, force, friction, amplifier, f64::INFINITY)
    }

    /// As [`Simulation::new`], retaining the modes with |λ| ≤ `cutoff` [1/s] and the residual
    /// flexibility of the others. A finite cut-off is taken as [`cutoff`]'s rule: a stiff mode
    /// above cutoff / `BASIS_FACTOR` that the eigensolver cannot resolve moves to the residual
    /// with all above it (`modal::modal`).
    pub fn with_cutoff(
        fm: &FrameMatrices,
        speed: f64,
        force: Vec<c64>,
        friction: Option<Friction>,
        amplifier: Option<AmplifierLaw>,
        cutoff: f64,
    ) -> Result<Simulation, SimError> {
        Simulation::build(Plant::Frame(fm), speed, force, None, friction, amplifier, cutoff)
    }

    /// As [`Simulation::with_cutoff`] for a general system's matrices at `speed` (fixed frame):
    /// `force` the forward unbalance force on the Z rows (times e^{jΩt}), `conjugate` the
    /// backward one on the Z̄ rows (times e^{−jΩt}) and the damper's Z̄ (`friction.dof` is its Z).
    #[allow(clippy::too_many_arguments)]
    pub fn general(
        gm: &GeneralMatrices,
        order: &BandOrder,
        speed: f64,
        force: Vec<c64>,
        conjugate: Conjugate,
        friction: Option<Friction>,
        amplifier: Option<AmplifierLaw>,
        cutoff: f64,
    ) -> Result<Simulation, SimError> {
        let plant = Plant::General(gm, order);
        Simulation::build(plant, speed, force, Some(conjugate), friction, amplifier, cutoff)
    }

    fn build(
        plant: Plant,
        speed: f64,
        force: Vec<c64>,
        conjugate: Option<Conjugate>,
        friction: Option<Friction>,
        amplifier: Option<AmplifierLaw>,
        cutoff: f64,
    ) -> Result<Simulation, SimError> {
        let n = plant.len();
        let backward_ok = conjugate
            .as_ref()
            .is_none_or(|c| c.backward.len() == n && finite(&c.backward));
        if force.len() != n || !finite(&force) || !speed.is_finite() || !backward_ok {
            return Err(SimError::NotFinite {
                time: 0.0,
                what: "unbalance force or spin speed",
                growing: None,
            });
        }
        let operator = plant.operator(speed)?;
        let unit = |dof: usize| {
            (0..n)
                .map(|i| c64::new(if i == dof { 1.0 } else { 0.0 }, 0.0))
                .collect::<Vec<_>>()
        };
        let friction_rate = match &friction {
            Some(fr) => operator.mass_solve(&unit(fr.dof)),
            None => vec![ZERO; n],
        };
        // The forcing band the cut-off rule was set from (all of it for the all-mode basis).
        let floor = if cutoff.is_finite() {
            cutoff / BASIS_FACTOR
        } else {
            f64::INFINITY
        };
        let modal = modal(plant, &operator, cutoff, floor)?;
        let forcing = match plant.frame() {
            Frame::Rotating => ZERO,
            Frame::Fixed => c64::new(0.0, speed),
        };
        let conjugate_residual = match &conjugate {
            Some(c) => Some((
                residual_response(&operator, &modal, -forcing, &c.backward)?,
                match c.friction_dof.filter(|_| friction.is_some()) {
                    Some(dof) => residual_response(&operator, &modal, ZERO, &unit(dof))?,
                    None => vec![ZERO; n],
                },
            )),
            None => None,
        };
        let residual = Residual {
            unbalance: residual_response(&operator, &modal, forcing, &force)?,
            forcing,
            friction: match &friction {
                Some(fr) => residual_response(&operator, &modal, ZERO, &unit(fr.dof))?,
                None => vec![ZERO; n],
            },
            conjugate: conjugate_residual,
        };
        let conjugate = conjugate.map(|c| {
            let rate = match (c.friction_dof, &friction) {
                (Some(dof), Some(_)) => operator.mass_solve(&unit(dof)),
                _ => vec![ZERO; n],
            };
            (c, rate)
        });
        Ok(Simulation {
            frame: plant.frame(),
            speed,
            dofs: n,
            operator,
            force,
            friction,
            friction_rate,
            amplifier,
            modal,
            residual,
            conjugate,
        })
    }

    /// Q, the unbalance force (n entries, this frame's amplitude).
    pub fn unbalance_force(&self) -> &[c64] {
        &self.force
    }

    /// A general system's backward unbalance force (times e^{−jΩt}).
    pub fn backward_force(&self) -> Option<&[c64]> {
        self.conjugate.as_ref().map(|(c, _)| c.backward.as_slice())
    }

    /// A general system's conjugate damper DOF Z̄_d (where the friction acts as f̄).
    pub fn conjugate_friction_dof(&self) -> Option<usize> {
        self.conjugate
            .as_ref()
            .and_then(|(c, _)| c.friction_dof)
            .filter(|_| self.friction.is_some())
    }

    /// The retained eigenvalues.
    pub fn eigenvalues(&self) -> &[c64] {
        &self.modal.lambda
    }

    /// The fastest-growing retained eigenvalue, where one grows.
    pub fn growing(&self) -> Option<c64> {
        self.modal
            .lambda
            .iter()
            .copied()
            .filter(|l| l.re > 0.0)
            .max_by(|a, b| a.re.total_cmp(&b.re))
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
    /// V_ER in the real part of the last), for any integrator: q̈ = M⁻¹(Q(t) + f e_d − D q̇ − K q)
    /// by banded products and a band factor of M, O(n·b) per call. The friction uses Karnopp's
    /// stick–slip model: while the damper's speed is within `stick_velocity` [m/s] it is held if
    /// the force that holds it (the one that makes its acceleration zero) is within F_ER (Eq. 8),
    /// and otherwise slides in the direction it is pushed. rotor's own [`super::Stepper`] needs
    /// no such window (it resolves stick exactly over each step).
    pub fn rhs(&self, stick_velocity: f64) -> impl Fn(f64, &[c64], f64, &mut [c64]) + '_ {
        move |t, y, v_o, dy| {
            let n = self.dofs;
            let op = &self.operator;
            let phase = self.force_phase(t);
            let mut scratch = Vec::new();
            let (pq, pv) = (
                op.products_band(&op.to_band(&y[..n]), &mut scratch),
                op.products_band(&op.to_band(&y[n..2 * n]), &mut scratch),
            );
            let mut rate: Vec<c64> = (0..n)
                .map(|p| self.force[op.pencil.dof(p)] * phase - pv.d[p] - pq.k[p])
                .collect();
            if let Some((c, _)) = &self.conjugate {
                for (p, r) in rate.iter_mut().enumerate() {
                    *r += c.backward[op.pencil.dof(p)] * phase.conj();
                }
            }
            op.mass_solve_band(&mut rate);
            dy[..n].copy_from_slice(&y[n..2 * n]);
            for (i, d) in dy[n..2 * n].iter_mut().enumerate() {
                *d = rate[op.pencil.position(i)];
            }
            let v_er = y[2 * n].re;
            if let Some(fr) = &self.friction {
                let f = self.karnopp(fr, y, dy, v_er, stick_velocity);
                for (d, b) in dy[n..2 * n].iter_mut().zip(&self.friction_rate) {
                    *d += b * f;
                }
                if let Some((_, rate)) = self
                    .conjugate
                    .as_ref()
                    .filter(|_| self.conjugate_friction_dof().is_some())
                {
                    for (d, b) in dy[n..2 * n].iter_mut().zip(rate) {
                        *d += b * f.conj();
                    }
                }
            }
            let rate = self.amplifier.map_or(0.0, |a| a.rate(v_er, v_o));
            dy[2 * n] = c64::new(rate, 0.0);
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
        let per_force = self.friction_rate[fr.dof];
        let hold = match (self.conjugate_friction_dof(), &self.conjugate) {
            // push + b f + c f̄ = 0 (c: the acceleration of Z_d per f̄ on Z̄_d).
            (Some(_), Some((_, rate))) => solve_conjugate_linear(-push, per_force, rate[fr.dof]),
            _ => -push / per_force,
        };
        if hold.norm() <= limit {
            hold
        } else {
            -push / push.norm() * limit
        }
    }
}

/// f with b f + c f̄ = r: (b̄r − c r̄)/(|b|² − |c|²) (the conjugate equation b̄f̄ + c̄f = r̄
/// eliminates f̄; |b| > |c| for a force that moves its point along itself).
pub fn solve_conjugate_linear(r: c64, b: c64, c: c64) -> c64 {
    (b.conj() * r - c * r.conj()) / (b.norm_sqr() - c.norm_sqr())
}

fn finite(x: &[c64]) -> bool {
    x.iter().all(|v| v.re.is_finite() && v.im.is_finite())
}

/// The retained modes' and the others' quasi-static response to a force F held at frequency s
/// ([`Residual`]): P(s)⁻¹F − Σ_k φ_k (φ_kᵀF/a_k)/(s − λ_k), one band solve and O(n·m).
fn residual_response(op: &Operator, modal: &Modal, s: c64, force: &[c64]) -> Result<Vec<c64>, SimError> {
    if force.iter().all(|f| *f == ZERO) {
        return Ok(vec![ZERO; force.len()]);
    }
    let mut r = op.solve_at(s, force).ok_or(if s == ZERO {
        SimError::Eigen(EigenError::StiffnessSingular)
    } else {
        SimError::Resonant { speed: s.im }
    })?;
    for ((phi, beta), lambda) in modal.shape.iter().zip(modal.participation(force)).zip(&modal.lambda) {
        let w = beta / (s - lambda);
        for (x, p) in r.iter_mut().zip(phi) {
            *x -= p * w;
        }
    }
    Ok(r)
}

/// [0; M⁻¹f]: the state's rate under the force `f` (n entries), also the state right after an
/// impulse `f` [N·s] from rest.
pub fn state_input(fm: &FrameMatrices, f: &[c64]) -> Result<Vec<c64>, SimError> {
    state_input_of(Plant::Frame(fm), f)
}

/// [`state_input`] of any plant (a general system's: `f` on its Z and Z̄ rows alike).
pub fn state_input_of(plant: Plant, f: &[c64]) -> Result<Vec<c64>, SimError> {
    if !finite(f) {
        return Err(SimError::NotFinite {
            time: 0.0,
            what: "impulse",
            growing: None,
        });
    }
    let op = plant.operator(0.0)?;
    Ok(vec![ZERO; plant.len()].into_iter().chain(op.mass_solve(f)).collect())
}
