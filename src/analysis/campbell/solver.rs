//! The eigenproblem at one speed, on the frame's banded pencil: the eigenpairs of least |λ| in
//! the fixed frame (`numerics::partial_eigen`, for the first speed and wherever the continuation
//! is ambiguous), and the continuation step from a branch's prediction (`numerics::continuation`).
//!
//! A general (conjugate-coupled) system (docs/theory.md §4.6) gives each mode twice, λ and λ̄:
//! twice the pairs are asked for and those with Im λ ≥ 0 kept; its pencil is rebuilt at each
//! speed when a support coefficient is tabulated (`analysis::general::Pencils`).

use std::cell::RefCell;
use std::rc::Rc;

use faer::c64;

use crate::analysis::general::{upper_half, Pencils};
use crate::assembly::{Frame, FrameMatrices, GeneralSystem};
use crate::numerics::continuation::{self, Start};
use crate::numerics::eigen::{EigenError, EigenPair};
use crate::numerics::partial_eigen::{eigenpairs_near_by, Method};
use crate::numerics::{BandLu, Pencil};

enum Source<'a> {
    Frame(Rc<Pencil>),
    General(Pencils<'a>),
}

/// The frame's pencil (or a general system's, per speed) and a factorisation workspace for the
/// continuation.
pub(super) struct Solver<'a> {
    frame: Frame,
    source: Source<'a>,
    workspace: RefCell<BandLu>,
}

impl<'a> Solver<'a> {
    pub(super) fn new(fm: &FrameMatrices) -> Solver<'a> {
        let pencil = Pencil::new(fm);
        Solver {
            frame: fm.frame,
            workspace: RefCell::new(pencil.workspace()),
            source: Source::Frame(Rc::new(pencil)),
        }
    }

    /// The solver of a general system (fixed frame).
    pub(super) fn general(system: &'a GeneralSystem, first: f64) -> Solver<'a> {
        let pencils = Pencils::new(system);
        let workspace = RefCell::new(pencils.at(first).workspace());
        Solver {
            frame: Frame::Fixed,
            source: Source::General(pencils),
            workspace,
        }
    }

    /// The general system, if this is one.
    pub(super) fn system(&self) -> Option<&GeneralSystem> {
        match &self.source {
            Source::Frame(_) => None,
            Source::General(p) => Some(p.system()),
        }
    }

    /// Whether the matrices change with speed (a continuation start, which holds products with
    /// them, is then valid at its own speed only).
    pub(super) fn speed_dependent(&self) -> bool {
        self.system().is_some_and(|s| s.speed_dependent)
    }

    fn pencil(&self, omega: f64) -> Rc<Pencil> {
        match &self.source {
            Source::Frame(p) => p.clone(),
            Source::General(p) => p.at(omega),
        }
    }

    /// λ_frame = λ_fixed − shift: rotating-frame eigenvalues are the fixed ones less jΩ.
    fn shift(&self, omega: f64) -> c64 {
        match self.frame {
            Frame::Fixed => c64::new(0.0, 0.0),
            Frame::Rotating => c64::new(0.0, omega),
        }
    }

    /// The `required` eigenpairs at Ω of least fixed-frame |λ| (fixed-frame eigenvalues:
    /// nearest σ = −jΩ in the rotating frame), and up to `optional` more as far as they pass
    /// their residual check (`partial_eigen::eigenpairs_near_by`). A general system's: those
    /// of Im λ ≥ 0 among twice as many.
    pub(super) fn pairs(&self, omega: f64, required: usize, optional: usize) -> Result<Vec<EigenPair>, EigenError> {
        let shift = self.shift(omega);
        let pencil = self.pencil(omega);
        if self.system().is_some() {
            let mut pairs = eigenpairs_near_by(&pencil, omega, -shift, 2 * required, 2 * optional, Method::Auto)?;
            pairs.retain(|p| upper_half(p.lambda));
            return Ok(pairs);
        }
        let mut pairs = eigenpairs_near_by(&pencil, omega, -shift, required, optional, Method::Auto)?;
        for p in &mut pairs {
            p.lambda += shift;
        }
        Ok(pairs)
    }

    /// A continuation start at a shape for speed Ω (`None` for a zero shape).
    pub(super) fn start(&self, omega: f64, shape: &[c64]) -> Option<Start> {
        Start::new(&self.pencil(omega), shape)
    }

    /// The eigenpair at Ω that continuation from λ (fixed frame) and `start` reaches, or `None`.
    pub(super) fn pair_near(&self, omega: f64, lambda: c64, start: &Start) -> Option<(EigenPair, Start)> {
        let shift = self.shift(omega);
        let pencil = self.pencil(omega);
        let lu = &mut self.workspace.borrow_mut();
        let (mut pair, end) = continuation::eigenpair_near(&pencil, lu, omega, lambda - shift, start)?;
        pair.lambda += shift;
        Some((pair, end))
    }
}
