//! rotor's integrator for Eq. (9): the linear part discretised exactly, the friction implicitly.
//!
//! In modal coordinates x = Vη the linear equations decouple, η̇_k = λ_k η_k + β_k(t), and with
//! the forces held over a step of length h (zero-order hold) each mode advances exactly:
//! η_k ← e^{λ_k h} η_k + φ(λ_k, h) β_k, φ(λ, h) = (e^{λh} − 1)/λ. The fixed frame's rotating
//! unbalance force Q e^{jΩt} is integrated exactly too: ∫₀ʰ e^{λ(h−s)} e^{jΩs} ds = e^{jΩh} φ(λ − jΩ, h).
//! Stiff bearing modes therefore cost nothing in step size: h only has to resolve the friction
//! and the control.
//!
//! The Coulomb force f is held over each step and chosen at the step's end, where the damper
//! velocity is affine in it, v = a + b f: the closed form of [`consistent_force`] gives stick
//! (v = 0 exactly, |f| ≤ F_ER) or slip (f opposite v). This is Moreau's time-stepping for
//! friction (Jean, *Comput. Methods Appl. Mech. Eng.* 177, 1999; Acary & Brogliato, *Numerical
//! Methods for Nonsmooth Dynamical Systems*, 2008): no event search, no regularisation, and the
//! friction can only remove energy. One step costs O(n) (no matrix product).

use faer::c64;

use super::simulation::Simulation;
use crate::elements::er_damper::{consistent_force, Contact};

/// φ(λ, h) = (e^{λh} − 1)/λ, by its series where λh is small.
fn phi(lambda: c64, h: f64) -> c64 {
    let x = lambda * h;
    if x.norm() < 1e-3 {
        h * (c64::new(1.0, 0.0) + x * (0.5 + x * (1.0 / 6.0 + x / 24.0)))
    } else {
        (x.exp() - 1.0) / lambda
    }
}

/// A row of V: reads one entry of x = Vη.
#[derive(Clone, Debug)]
pub struct Probe(Vec<c64>);

impl Probe {
    pub fn read(&self, eta: &[c64]) -> c64 {
        self.0.iter().zip(eta).map(|(a, b)| a * b).sum()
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
    damper: Option<DamperProbes>,
    amplifier_decay: f64,
    eta: Vec<c64>,
    scratch: Vec<c64>,
    steps: u64,
    v_er: f64,
}

impl<'a> Stepper<'a> {
    /// A run from x = [q; q̇] (2n entries in the simulation's frame) with V_ER = `v_er`.
    pub fn new(sim: &'a Simulation, h: f64, x: &[c64], v_er: f64) -> Stepper<'a> {
        let m = &sim.modal;
        let size = m.lambda.len();
        let modal_of = |x: &[c64]| -> Vec<c64> {
            (0..size)
                .map(|k| (0..size).map(|i| m.v_inv[(k, i)] * x[i]).sum())
                .collect()
        };
        let (beta_q, beta_f) = (modal_of(&sim.force_input), modal_of(&sim.friction_input));
        let spin = c64::new(0.0, sim.speed);
        let force_step = (0..size)
            .map(|k| match sim.frame {
                crate::assembly::Frame::Rotating => phi(m.lambda[k], h) * beta_q[k],
                crate::assembly::Frame::Fixed => (spin * h).exp() * phi(m.lambda[k] - spin, h) * beta_q[k],
            })
            .collect();
        let friction_step: Vec<c64> = (0..size).map(|k| phi(m.lambda[k], h) * beta_f[k]).collect();
        let damper = sim.friction.as_ref().map(|fr| {
            let n = sim.dofs;
            let velocity = Probe(
                (0..size)
                    .map(|k| sim.fixed_velocity(m.v[(fr.dof, k)], m.v[(n + fr.dof, k)]))
                    .collect(),
            );
            let displacement = Probe((0..size).map(|k| m.v[(fr.dof, k)]).collect());
            DamperProbes {
                mobility: velocity.read(&friction_step),
                compliance: displacement.read(&friction_step),
                velocity,
                displacement,
                anchor: None,
            }
        });
        Stepper {
            sim,
            h,
            decay: m.lambda.iter().map(|l| (l * h).exp()).collect(),
            force_step,
            friction_step,
            damper,
            amplifier_decay: sim.amplifier.map_or(1.0, |a| a.decay(h)),
            eta: modal_of(x),
            scratch: vec![c64::new(0.0, 0.0); size],
            steps: 0,
            v_er,
        }
    }

    /// Advance one step with the command `u` held; returns the damper's contact over the step
    /// (`None` without friction or at V_ER = 0).
    pub fn step(&mut self, u: f64) -> Option<Contact> {
        let phase = self.sim.force_phase(self.time());
        for (((p, e), eta), q) in self
            .scratch
            .iter_mut()
            .zip(&self.decay)
            .zip(&self.eta)
            .zip(&self.force_step)
        {
            *p = e * eta + q * phase;
        }
        let limit = self.sim.friction.as_ref().map_or(0.0, |fr| fr.law.magnitude(self.v_er));
        let end = self.time() + self.h;
        let contact = match self.damper.as_mut() {
            Some(damper) if limit > 0.0 => {
                let (f, contact) = damper.force(self.sim, &self.scratch, limit, end);
                for (p, g) in self.scratch.iter_mut().zip(&self.friction_step) {
                    *p += g * f;
                }
                if contact == Contact::Stick && damper.anchor.is_none() {
                    damper.anchor = Some(self.sim.to_fixed(end, damper.displacement.read(&self.scratch)));
                }
                Some(contact)
            }
            Some(damper) => {
                damper.anchor = None;
                None
            }
            None => None,
        };
        std::mem::swap(&mut self.eta, &mut self.scratch);
        if self.steps % FLUSH_EVERY == 0 {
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
        let v = &self.sim.modal.v;
        Probe((0..v.ncols()).map(|k| v[(i, k)]).collect())
    }

    pub fn read(&self, probe: &Probe) -> c64 {
        probe.read(&self.eta)
    }

    /// The full state x = [q; q̇] (O(n²): for checks, not for every step).
    pub fn state(&self) -> Vec<c64> {
        let v = &self.sim.modal.v;
        (0..v.nrows())
            .map(|i| (0..v.ncols()).map(|k| v[(i, k)] * self.eta[k]).sum())
            .collect()
    }
}

/// What the friction step reads of the damper, and where it is held while it sticks.
struct DamperProbes {
    /// Its velocity as the friction sees it (fixed-frame, in this frame's coordinates).
    velocity: Probe,
    /// Its velocity change per unit friction force held over a step: b of v = a + b f.
    mobility: c64,
    displacement: Probe,
    /// Its displacement change per unit friction force held over a step.
    compliance: c64,
    /// The fixed-frame position it is held at while it sticks.
    anchor: Option<c64>,
}

impl DamperProbes {
    /// The friction force over the step ending at `end`, given the friction-free modal state
    /// `free` at the step's end. While stuck, the force holds the damper at its anchor (a
    /// position-level constraint: holding only the velocity at zero would let the held point
    /// creep by O(h) per step); the damper breaks free when that force exceeds `limit`, and a
    /// sliding one sticks when the velocity-level closed form says so (see the module doc).
    fn force(&mut self, sim: &Simulation, free: &[c64], limit: f64, end: f64) -> (c64, Contact) {
        if let Some(anchor) = self.anchor {
            let target = sim.from_fixed(end, anchor);
            let hold = (target - self.displacement.read(free)) / self.compliance;
            if hold.norm() <= limit {
                return (hold, Contact::Stick);
            }
            self.anchor = None;
        }
        consistent_force(self.velocity.read(free), self.mobility, limit)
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
