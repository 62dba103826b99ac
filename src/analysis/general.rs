//! What the analyses of a general (conjugate-coupled) system share (docs/theory.md §4.6): its
//! pencil at a speed, and the orbit a Z part u and Z̄ part w describe.
//!
//! A response or mode x = [u; w] e^{λt} of the doubled system, with its conjugate partner
//! [w̄; ū] e^{λ̄t}, moves a station by Z(t) = u e^{jωt} + w̄ e^{−jωt} (λ = jω, or its envelope
//! e^{σt} for a mode): a forward circle of radius |u| plus a backward one of radius |w|, an
//! ellipse of semi-axes |u| + |w| and ||u| − |w||, its major axis at (arg u − arg w)/2 from Y,
//! traversed forward when |u| > |w|. Y(t) = Re((u + w) e^{jωt}), Z(t) = Re(−j(u − w) e^{jωt}).
//! (C.-W. Lee, *Vibration Analysis of Rotors*, Kluwer 1993, ch. 2: the forward and backward
//! whirl components of an elliptical orbit.)

use std::rc::Rc;

use faer::c64;
use serde::Serialize;

use super::Whirl;
use crate::assembly::GeneralSystem;
use crate::numerics::{BandOrder, Pencil};

/// |u| and |w| within this (relative) of each other: a planar (standing) orbit.
const PLANAR: f64 = 1e-6;
/// Stations moving less than this × the largest orbit do not vote on a mode's whirl.
const STILL: f64 = 1e-6;

/// The general system's pencil at each speed: built once when no coefficient is tabulated,
/// else at each new speed (O(nnz) assembly and O(n·b) banding, small beside the O(n·b²)
/// factorisations it serves), always in the one band order of the structural pattern.
pub struct Pencils<'a> {
    system: &'a GeneralSystem,
    order: BandOrder,
    last: std::cell::RefCell<Option<(f64, Rc<Pencil>)>>,
}

impl<'a> Pencils<'a> {
    pub fn new(system: &'a GeneralSystem) -> Pencils<'a> {
        Pencils {
            order: BandOrder::of(&[&system.pattern()]),
            system,
            last: std::cell::RefCell::new(None),
        }
    }

    pub fn system(&self) -> &GeneralSystem {
        self.system
    }

    /// The pencil at spin speed Ω.
    pub fn at(&self, omega: f64) -> Rc<Pencil> {
        let mut last = self.last.borrow_mut();
        if let Some((speed, p)) = last.as_ref() {
            if *speed == omega || !self.system.speed_dependent {
                return p.clone();
            }
        }
        let p = Rc::new(Pencil::general(&self.system.at(omega), self.order.clone()));
        *last = Some((omega, p.clone()));
        p
    }
}

/// An orbit at one station.
#[derive(Clone, Debug, Serialize)]
pub struct Orbit {
    /// `n5` or a pedestal's name.
    pub station: String,
    pub major: f64,
    pub minor: f64,
    /// The major axis's angle from +Y towards +Z [rad], in (−π/2, π/2].
    pub inclination_rad: f64,
    pub whirl: Whirl,
}

/// The orbit of forward part u and backward part w (module doc).
pub fn orbit(station: &str, u: c64, w: c64) -> Orbit {
    let (a, b) = (u.norm(), w.norm());
    let whirl = if (a - b).abs() <= PLANAR * (a + b) {
        Whirl::Standing
    } else if a > b {
        Whirl::Forward
    } else {
        Whirl::Backward
    };
    let mut angle = 0.5 * (u.arg() - w.arg());
    let half = std::f64::consts::FRAC_PI_2;
    while angle <= -half {
        angle += std::f64::consts::PI;
    }
    while angle > half {
        angle -= std::f64::consts::PI;
    }
    Orbit {
        station: station.to_string(),
        major: a + b,
        minor: (a - b).abs(),
        inclination_rad: if a * b == 0.0 { 0.0 } else { angle },
        whirl,
    }
}

/// A general system's shape (DOF order): the orbit at every station, the whirl of the whole
/// (forward or backward if every moving station agrees, standing if all are planar, mixed
/// otherwise) and the forward fraction Σ|u|² / Σ(|u|² + |w|²) over the translations.
pub fn shape_whirl(system: &GeneralSystem, shape: &[c64]) -> (Vec<Orbit>, Whirl, f64) {
    let orbits: Vec<Orbit> = system
        .translations
        .iter()
        .map(|(name, z, c)| orbit(name, shape[*z], shape[*c]))
        .collect();
    let (forward, total) = system.translations.iter().fold((0.0, 0.0), |(f, t), (_, z, c)| {
        let (a, b) = (shape[*z].norm_sqr(), shape[*c].norm_sqr());
        (f + a, t + a + b)
    });
    let largest = orbits.iter().map(|o| o.major).fold(0.0, f64::max);
    let moving: Vec<Whirl> = orbits
        .iter()
        .filter(|o| o.major > STILL * largest)
        .map(|o| o.whirl)
        .collect();
    let whirl = if moving.iter().all(|w| *w == Whirl::Standing) {
        Whirl::Standing
    } else if moving.iter().all(|w| matches!(w, Whirl::Forward | Whirl::Standing)) {
        Whirl::Forward
    } else if moving.iter().all(|w| matches!(w, Whirl::Backward | Whirl::Standing)) {
        Whirl::Backward
    } else {
        Whirl::Mixed
    };
    (orbits, whirl, if total > 0.0 { forward / total } else { 0.5 })
}

/// Eigenvalues of a general system come in conjugate pairs (λ, λ̄) of one physical mode: this
/// keeps each once, Im λ ≥ 0 (a real λ, its own partner, once).
pub fn upper_half(lambda: c64) -> bool {
    lambda.im >= -1e-9 * lambda.norm()
}
