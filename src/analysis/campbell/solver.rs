//! The eigenproblem at one speed, on the frame's banded pencil: the eigenpairs of least |λ| in
//! the fixed frame (`numerics::partial_eigen`, for the first speed and wherever the continuation
//! is ambiguous), and the continuation step from a branch's prediction (`numerics::continuation`).

use std::cell::RefCell;

use faer::c64;

use crate::assembly::{Frame, FrameMatrices};
use crate::numerics::continuation::{self, Start};
use crate::numerics::eigen::{EigenError, EigenPair};
use crate::numerics::partial_eigen::{eigenpairs_near_by, Method};
use crate::numerics::{BandLu, Pencil};

/// The frame's pencil and a factorisation workspace for the continuation.
pub(super) struct Solver {
    frame: Frame,
    pencil: Pencil,
    workspace: RefCell<BandLu>,
}

impl Solver {
    pub(super) fn new(fm: &FrameMatrices) -> Solver {
        let pencil = Pencil::new(fm);
        Solver {
            frame: fm.frame,
            workspace: RefCell::new(pencil.workspace()),
            pencil,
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
    /// their residual check (`partial_eigen::eigenpairs_near_by`).
    pub(super) fn pairs(&self, omega: f64, required: usize, optional: usize) -> Result<Vec<EigenPair>, EigenError> {
        let shift = self.shift(omega);
        let mut pairs = eigenpairs_near_by(&self.pencil, omega, -shift, required, optional, Method::Auto)?;
        for p in &mut pairs {
            p.lambda += shift;
        }
        Ok(pairs)
    }

    /// A continuation start at a shape (`None` for a zero shape).
    pub(super) fn start(&self, shape: &[c64]) -> Option<Start> {
        Start::new(&self.pencil, shape)
    }

    /// The eigenpair at Ω that continuation from λ (fixed frame) and `start` reaches, or `None`.
    pub(super) fn pair_near(&self, omega: f64, lambda: c64, start: &Start) -> Option<(EigenPair, Start)> {
        let shift = self.shift(omega);
        let lu = &mut self.workspace.borrow_mut();
        let (mut pair, end) = continuation::eigenpair_near(&self.pencil, lu, omega, lambda - shift, start)?;
        pair.lambda += shift;
        Some((pair, end))
    }
}
