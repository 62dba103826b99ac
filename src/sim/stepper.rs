//! rotor's integrator for Eq. (9): the linear part discretised exactly, the friction implicitly.
//!
//! In modal coordinates x = Vη the linear equations decouple, η̇_k = λ_k η_k + β_k(t), and with
//! the forces held over a step of length h (zero-order hold) each mode advances exactly:
//! η_k ← e^{λ_k h} η_k + φ(λ_k, h) β_k, φ(λ, h) = (e^{λh} − 1)/λ. The fixed frame's rotating
//! unbalance force Q e^{jΩt} is integrated exactly too: ∫₀ʰ e^{λ(h−s)} e^{jΩs} ds = e^{jΩh} φ(λ − jΩ, h).
//! Stiff bearing modes therefore cost nothing in step size: h only has to resolve the friction
//! and the control.
//!
//! The Coulomb force f is held over each step and chosen so that it opposes the damper's
//! fixed-frame displacement over the step, ΔZ_d, which is affine in it, ΔZ_d = a + c f: the
//! closed form of [`consistent_force`] gives stick (ΔZ_d = 0 exactly, |f| ≤ F_ER: the damper is
//! held where it is, with no creep) or slip (f = −F_ER ΔZ_d/|ΔZ_d|). This is Moreau–Jean
//! time-stepping for friction with the step's mean velocity ΔZ_d/h (Jean, *Comput. Methods Appl.
//! Mech. Eng.* 177, 1999; Acary & Brogliato, *Numerical Methods for Nonsmooth Dynamical Systems*,
//! 2008): no event search, no regularisation, and in the fixed frame the friction's work over a
//! step is exactly −F_ER|ΔZ_d| ≤ 0. In the rotating frame the chord is taken in the coordinates
//! of the step's middle, where the held force's fixed-frame direction is on average. One step
//! costs O(m) for m retained modes (no matrix product).
//!
//! The modes above the basis's cut-off respond quasi-statically (mode acceleration, Craig &
//! Kurdila 2006, §17.2): every displacement read adds the residual flexibility's share of the
//! unbalance, r_Q e^{s_Q t}, and of the friction force held over the last step, r_d f, and the
//! damper's compliance c of ΔZ_d = a + c f includes r_d's entry, so stick stays exact and the
//! friction's work stays −F_ER|ΔZ_d|.
//!
//! A general system (fixed frame, doubled coordinates) adds the backward unbalance Q̄ e^{−jΩt},
//! integrated exactly the same way with −jΩ, and the friction's f̄ on the damper's Z̄_d: the
//! step's displacement is then ΔZ_d = a + c f + c_b f̄ (c_b the response of Z_d to f̄: the
//! conjugate coupling, zero for an isotropic machine), a real-linear map of f whose stick or slip
//! solution is [`consistent_force_general`] — the same guarantees: stick exact, slip with
//! f = −F_ER ΔZ_d/|ΔZ_d|, work −F_ER|ΔZ_d| ≤ 0.

use faer::c64;

use super::simulation::{SimError, Simulation};
use crate::assembly::Frame;
use crate::elements::er_damper::{consistent_force, consistent_force_general, Contact};

const ZERO: c64 = c64 { re: 0.0, im: 0.0 };

/// φ(λ, h) = (e^{λh} − 1)/λ, by its series where λh is small.
fn phi(lambda: c64, h: f64) -> c64 {
    let x = lambda * h;
    if x.norm() < 1e-3 {
        h * (c64::new(1.0, 0.0) + x * (0.5 + x * (1.0 / 6.0 + x / 24.0)))
    } else {
        (x.exp() - 1.0) / lambda
    }
}

/// Reads one entry of x = [q; q̇]: its row of the retained modes' u_k, and its residual parts
/// (per unit unbalance phase, per unit friction force held).
#[derive(Clone, Debug)]
pub struct Probe {
    index: usize,
    modal: Vec<c64>,
    unbalance: c64,
    friction: c64,
    /// A general system's: per unit backward phase e^{−jΩt}, per unit f̄ held.
    conjugate: Option<(c64, c64)>,
}

impl Probe {
    fn modal_part(&self, eta: &[c64]) -> c64 {
        self.modal.iter().zip(eta).map(|(a, b)| a * b).sum()
    }
}

/// The state of a run and the per-step constants at step h.
pub struct Stepper<'a> {
    sim: &'a Simulation,
    h: f64,
    /// e^{λh}.
    decay: Vec<c64>,
    /// Unbalance force over one step (modal), before its phase e^{jΩt}.
    force_step: Vec<c64>,
    /// A unit friction force held over one step (modal).
    friction_step: Vec<c64>,
    /// A general system's: the backward unbalance over one step (before its phase e^{−jΩt}) and
    /// a unit f̄ on Z̄_d held over one step (modal).
    conjugate_step: Option<(Vec<c64>, Vec<c64>)>,
    damper: Option<DamperProbes>,
    amplifier_decay: f64,
    eta: Vec<c64>,
    scratch: Vec<c64>,
    steps: u64,
    v_er: f64,
    /// The friction force held over the last step.
    force: c64,
    /// e^{jΩh} in the fixed frame, 1 in the rotating.
    turn: c64,
    /// The state the run started from, read as given at t = 0 (the basis reproduces it only
    /// to round-off and without the content of the modes left out).
    initial: Vec<c64>,
}

impl<'a> Stepper<'a> {
    /// A run from x = [q; q̇] (2n entries in the simulation's frame) with V_ER = `v_er`, at step
    /// `h`. Refused when the step is too long for the friction step (see [`SimError`]).
    pub fn new(sim: &'a Simulation, h: f64, x: &[c64], v_er: f64) -> Result<Stepper<'a>, SimError> {
        let m = &sim.modal;
        let expected = 2 * sim.dofs;
        if h.is_nan() || h <= 0.0 || x.len() != expected {
            return Err(SimError::BadStart {
                step: h,
                entries: x.len(),
                expected,
            });
        }
        if !x.iter().all(|v| v.re.is_finite() && v.im.is_finite()) || !v_er.is_finite() {
            return Err(SimError::NotFinite {
                time: 0.0,
                what: "initial state",
                growing: None,
            });
        }
        let beta_q = m.participation(sim.unbalance_force());
        let spin = c64::new(0.0, sim.speed);
        let force_step = (0..m.len())
            .map(|k| match sim.frame {
                Frame::Rotating => phi(m.lambda[k], h) * beta_q[k],
                Frame::Fixed => (spin * h).exp() * phi(m.lambda[k] - spin, h) * beta_q[k],
            })
            .collect();
        let friction_step: Vec<c64> = match &sim.friction {
            Some(fr) => (0..m.len())
                .map(|k| phi(m.lambda[k], h) * m.left(k)[fr.dof] / m.a[k])
                .collect(),
            None => vec![ZERO; m.len()],
        };
        let conjugate_step = sim.backward_force().map(|backward| {
            let beta = m.participation(backward);
            let back = (0..m.len())
                .map(|k| (-spin * h).exp() * phi(m.lambda[k] + spin, h) * beta[k])
                .collect();
            let conj = match sim.conjugate_friction_dof() {
                Some(dof) => (0..m.len())
                    .map(|k| phi(m.lambda[k], h) * m.left(k)[dof] / m.a[k])
                    .collect(),
                None => vec![ZERO; m.len()],
            };
            (back, conj)
        });
        let eta = m.project(&sim.operator, x);
        let turn = match sim.frame {
            Frame::Rotating => c64::new(1.0, 0.0),
            Frame::Fixed => (spin * h).exp(),
        };
        let mut stepper = Stepper {
            sim,
            h,
            decay: m.lambda.iter().map(|l| (l * h).exp()).collect(),
            force_step,
            friction_step,
            conjugate_step,
            damper: None,
            amplifier_decay: sim.amplifier.map_or(1.0, |a| a.decay(h)),
            eta,
            scratch: vec![ZERO; m.len()],
            steps: 0,
            v_er,
            force: ZERO,
            turn,
            initial: x.to_vec(),
        };
        if let Some(fr) = &sim.friction {
            stepper.damper = Some(DamperProbes::new(&stepper, fr.dof)?);
        }
        Ok(stepper)
    }

    /// Advance one step with the command `u` held; returns the damper's contact over the step
    /// (`None` without friction or at V_ER = 0).
    pub fn step(&mut self, u: f64) -> Option<Contact> {
        let phase = self.sim.force_phase(self.time());
        let free = self
            .scratch
            .iter_mut()
            .zip(&self.decay)
            .zip(&self.eta)
            .zip(&self.force_step);
        match self.sim.frame {
            // The rotating frame's unbalance force is constant: no phase to apply.
            Frame::Rotating => free.for_each(|(((p, e), eta), q)| *p = e * eta + q),
            Frame::Fixed => free.for_each(|(((p, e), eta), q)| *p = e * eta + q * phase),
        }
        if let Some((back, _)) = &self.conjugate_step {
            let turned = phase.conj();
            for (p, q) in self.scratch.iter_mut().zip(back) {
                *p += q * turned;
            }
        }
        let limit = self.sim.friction.as_ref().map_or(0.0, |fr| fr.law.magnitude(self.v_er));
        let contact = match self.damper.as_mut() {
            Some(damper) => {
                let (f, contact) = damper.force(&self.scratch, phase * self.turn, limit);
                if contact.is_some() {
                    for (p, g) in self.scratch.iter_mut().zip(&self.friction_step) {
                        *p += g * f;
                    }
                    if let Some((_, conj)) = &self.conjugate_step {
                        for (p, g) in self.scratch.iter_mut().zip(conj) {
                            *p += g * f.conj();
                        }
                    }
                }
                self.force = f;
                contact
            }
            None => None,
        };
        std::mem::swap(&mut self.eta, &mut self.scratch);
        if self.steps.is_multiple_of(FLUSH_EVERY) {
            flush_subnormal(&mut self.eta);
        }
        if let Some(a) = self.sim.amplifier {
            self.v_er = a.advance(self.v_er, u, self.amplifier_decay);
        }
        self.steps += 1;
        contact
    }

    pub fn time(&self) -> f64 {
        self.steps as f64 * self.h
    }

    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// A displacement of this run's frame at the current time, in the fixed frame.
    pub fn to_fixed(&self, q: c64) -> c64 {
        self.sim.to_fixed(self.time(), q)
    }

    pub fn voltage(&self) -> f64 {
        self.v_er
    }

    /// Reads entry `i` of x = [q; q̇].
    pub fn probe(&self, i: usize) -> Probe {
        let (m, r, n) = (&self.sim.modal, &self.sim.residual, self.sim.dofs);
        if i < n {
            Probe {
                index: i,
                modal: m.shape.iter().map(|s| s[i]).collect(),
                unbalance: r.unbalance[i],
                friction: r.friction[i],
                conjugate: r.conjugate.as_ref().map(|(back, conj)| (back[i], conj[i])),
            }
        } else {
            Probe {
                index: i,
                modal: m.shape.iter().zip(&m.lambda).map(|(s, l)| l * s[i - n]).collect(),
                unbalance: r.forcing * r.unbalance[i - n],
                friction: ZERO,
                conjugate: r.conjugate.as_ref().map(|(back, _)| (-r.forcing * back[i - n], ZERO)),
            }
        }
    }

    pub fn read(&self, probe: &Probe) -> c64 {
        if self.steps == 0 {
            return self.initial[probe.index];
        }
        let phase = self.sim.force_phase(self.time());
        let value = probe.modal_part(&self.eta) + probe.unbalance * phase + probe.friction * self.force;
        match probe.conjugate {
            Some((back, conj)) => value + back * phase.conj() + conj * self.force.conj(),
            None => value,
        }
    }

    /// Whether the modal state is finite (O(m): for checks at recorded points).
    pub fn is_finite(&self) -> bool {
        self.eta.iter().all(|x| x.re.is_finite() && x.im.is_finite()) && self.v_er.is_finite()
    }

    /// The error for a response found not finite now.
    pub fn overflow(&self) -> SimError {
        SimError::NotFinite {
            time: self.time(),
            what: "response",
            growing: self.sim.growing(),
        }
    }

    /// The full state x = [q; q̇] (O(n·m): for checks, not for every step).
    pub fn state(&self) -> Vec<c64> {
        (0..2 * self.sim.dofs).map(|i| self.read(&self.probe(i))).collect()
    }
}

/// What the friction step reads of the damper.
struct DamperProbes {
    displacement: Probe,
    /// Its displacement change per unit friction force held over a step, c of ΔZ_d = a + c f:
    /// the retained modes' and the residual flexibility's.
    compliance: c64,
    /// A general system's c_b of ΔZ_d = a + c f + c_b f̄.
    conjugate_compliance: Option<c64>,
    /// e^{jΩh/2} in the rotating frame (the chord seen from the step's middle), 1 in the fixed.
    half_turn: c64,
    /// Its displacement at the start of the step, this frame's coordinates.
    position: c64,
}

impl DamperProbes {
    fn new(stepper: &Stepper, dof: usize) -> Result<DamperProbes, SimError> {
        let (sim, h) = (stepper.sim, stepper.h);
        let displacement = stepper.probe(dof);
        let half_turn = match sim.frame {
            Frame::Rotating => c64::new(0.0, sim.speed * h / 2.0).exp(),
            Frame::Fixed => c64::new(1.0, 0.0),
        };
        let compliance = displacement.modal_part(&stepper.friction_step) + displacement.friction;
        let conjugate_compliance = match (&stepper.conjugate_step, displacement.conjugate) {
            (Some((_, conj)), Some((_, residual))) => Some(displacement.modal_part(conj) + residual),
            _ => None,
        };
        // A force held over a short step moves its point along itself (Re > 0; with the
        // conjugate coupling: the real 2×2 compliance's symmetric part positive definite,
        // Re c > |c_b|); a step long next to the damper's own dynamics no longer does, and the
        // friction step loses its meaning (and its uniqueness).
        let along = (half_turn * compliance).re - conjugate_compliance.map_or(0.0, |cb| cb.norm());
        if along <= 0.0 {
            return Err(SimError::StepTooLong { step: h });
        }
        Ok(DamperProbes {
            position: stepper.read(&displacement),
            displacement,
            compliance,
            conjugate_compliance,
            half_turn,
        })
    }

    /// The friction force over the step given the friction-free modal state `free` at its end
    /// and the unbalance phase there, and the contact (`None` at F_ER = 0, no friction).
    fn force(&mut self, free: &[c64], phase_end: c64, limit: f64) -> (c64, Option<Contact>) {
        let mut free_end = self.displacement.modal_part(free) + self.displacement.unbalance * phase_end;
        if let Some((back, _)) = self.displacement.conjugate {
            free_end += back * phase_end.conj();
        }
        if limit <= 0.0 {
            self.position = free_end;
            return (ZERO, None);
        }
        if let Some(cb) = self.conjugate_compliance {
            // Fixed frame only: the chord is ΔZ_d itself.
            let a = free_end - self.position;
            let (f, contact) = consistent_force_general(a, self.compliance, cb, limit);
            self.position = free_end + self.compliance * f + cb * f.conj();
            return (f, Some(contact));
        }
        // The fixed-frame chord e^{−jΩ(t+h/2)} ΔZ_d = e^{jΩh/2} z_end − e^{−jΩh/2} z_start.
        let a = self.half_turn * free_end - self.position / self.half_turn;
        let (f, contact) = consistent_force(a, self.half_turn * self.compliance, limit);
        self.position = free_end + self.compliance * f;
        (f, Some(contact))
    }
}

/// Every this many steps, modal amplitudes that have decayed below `TINY` are set to zero.
const FLUSH_EVERY: u64 = 64;

/// Far below anything physical (amplitudes are in metres and metres per second), far above the
/// subnormal range (below ~2e-308), where arithmetic is a hundred times slower: a free decay
/// otherwise drives its damped modes there and the run slows down.
const TINY: f64 = 1e-250;

fn flush_subnormal(eta: &mut [c64]) {
    for x in eta.iter_mut().filter(|x| x.re.abs() < TINY && x.im.abs() < TINY) {
        *x = c64::new(0.0, 0.0);
    }
}
