//! Limits that match the solver (issue #9 item 7): before a study allocates, the memory its
//! method needs is estimated from the assembled system, and a study above `MEMORY_BUDGET` is
//! refused with the estimate and what to change, instead of failing in the allocator.
//!
//! - Banded (`unbalance`, `frf`): the pencil's T ≤ 6 real bands, n(2b + 1)·8 bytes each, and one
//!   complex band LU with its fill, n(3b + 1)·16 bytes, for half-bandwidth b (`numerics::pencil`,
//!   `numerics::banded`): O(n·b).
//! - Krylov (`modes`, `campbell`: `numerics::partial_eigen`): the banded pencil and LU above, and
//!   the Arnoldi basis of m = 2k + 10 vectors of 2n complex entries with k = 4·count + 12 (the
//!   Campbell pool of 4·count + 8 pairs, and 4 more), plus four m × m complex matrices; where
//!   m ≥ 2n (a small model, or a `count` near its eigenvalue count) the dense problem below.
//! - Modal (`impulse`, `simulate` above `sim::modal::DENSE_DOFS`): the truncated modal basis from
//!   spectrum slicing (`numerics::slicing`): the banded pencil and LU above, the Krylov basis of
//!   one slice (m = 2·(16 + 4) + 10 = 50 vectors of 2n complex entries, four m × m complex
//!   matrices), and the retained modes' shapes, n complex entries each, twice (the slices' pairs
//!   and the basis), for at most `sim::modal::MAX_MODES` modes (a run that would need more is
//!   refused by the simulation with what to change): O(n·m).
//! - Dense (`impulse`, `simulate` of a small model): the complex eigenproblem of the 2n-state
//!   first-order system (`numerics::eigen`): about six (2n)² complex matrices (the
//!   shift-inverted matrix, its Schur form, the eigenvectors and the n × n complex
//!   intermediates), `DENSE_BYTES_PER_DOF2` × n² bytes.
//!
//! `convergence` re-meshes the rotor for each value and is not estimated here.

use super::AnalysisError;
use crate::assembly::System;
use crate::model::{Settings, StudyKind};
use crate::numerics::slicing::SLICE_PAIRS;
use crate::numerics::BandOrder;
use crate::sim::modal::{DENSE_DOFS, MAX_MODES};

/// One GiB, 2³⁰ bytes.
const GIB: f64 = 1_073_741_824.0;
/// The memory a study may plan to use: 8 GiB, a third of the 24 GiB machine rotor is built and
/// benchmarked on, leaving room for the rest of the process and the other programs.
pub const MEMORY_BUDGET: f64 = 8.0 * GIB;
/// Bytes per n² of the dense complex eigenproblem: six (2n)² complex matrices, 6 × 4 × 16.
const DENSE_BYTES_PER_DOF2: f64 = 384.0;

/// How a study solves, for its memory estimate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    Banded,
    Krylov,
    Modal,
    Dense,
}

impl Method {
    pub fn describe(self) -> &'static str {
        match self {
            Method::Banded => "band factorisation",
            Method::Krylov => "partial eigensolver (band factorisation and Krylov basis)",
            Method::Modal => "truncated modal basis (spectrum slicing on the band)",
            Method::Dense => "dense complex eigenproblem",
        }
    }

    /// The other way out of the budget, after "mesh coarser".
    pub fn alternative(self) -> &'static str {
        match self {
            Method::Banded => "",
            Method::Krylov => ", or ask for fewer modes (`count`)",
            Method::Modal => ", or lengthen `time_step` (the basis holds the modes the step resolves)",
            Method::Dense => ", or use `unbalance` or `frf`, which solve banded in memory proportional to the DOFs",
        }
    }
}

/// The method a study uses and the bytes it needs on `system`; `None` when not estimated.
pub fn estimate(settings: &Settings, system: &System) -> Option<(Method, f64)> {
    let n = system.len() as f64;
    let banded = || {
        let s = system;
        let b = BandOrder::of(&[&s.m, &s.c, &s.g, &s.k0, &s.kc]).bandwidth as f64;
        6.0 * n * (2.0 * b + 1.0) * 8.0 + n * (3.0 * b + 1.0) * 16.0
    };
    // A Krylov space as large as the whole (a `count` near or above the model's 2n eigenvalues)
    // is the dense solve instead (`partial_eigen::nearest`).
    let krylov = |count: usize| {
        let m = 2.0 * (4.0 * count as f64 + 12.0) + 10.0;
        if m >= 2.0 * n {
            return banded() + DENSE_BYTES_PER_DOF2 * n * n;
        }
        banded() + m * 2.0 * n * 16.0 + 4.0 * m * m * 16.0
    };
    match settings {
        Settings::Unbalance(_) | Settings::Frf(_) => Some((Method::Banded, banded())),
        Settings::Modes(s) => Some((Method::Krylov, krylov(s.count))),
        Settings::Campbell(s) => Some((Method::Krylov, krylov(s.count))),
        Settings::Impulse(_) | Settings::Simulate(_) if system.len() <= DENSE_DOFS => {
            Some((Method::Dense, DENSE_BYTES_PER_DOF2 * n * n))
        }
        Settings::Impulse(_) | Settings::Simulate(_) => {
            let m = 2.0 * SLICE_PAIRS as f64 + 10.0;
            let modes = (MAX_MODES as f64).min(2.0 * n);
            Some((
                Method::Modal,
                banded() + m * 2.0 * n * 16.0 + 4.0 * m * m * 16.0 + 2.0 * modes * n * 16.0,
            ))
        }
        Settings::Convergence(_) => None,
    }
}

/// `TooLarge` when the study's estimate exceeds `MEMORY_BUDGET`.
pub fn check(settings: &Settings, kind: StudyKind, system: &System) -> Result<(), AnalysisError> {
    match estimate(settings, system) {
        Some((method, bytes)) if bytes > MEMORY_BUDGET => Err(AnalysisError::TooLarge {
            study: kind.keyword(),
            method,
            dofs: system.len(),
            gib: bytes / GIB,
            budget_gib: MEMORY_BUDGET / GIB,
        }),
        _ => Ok(()),
    }
}

/// `check` for the general (doubled) system of a rotor whose isotropic part is `system`: twice
/// the DOFs and about twice the half-bandwidth, seven real band matrices instead of six (the
/// imaginary parts), and twice the Krylov vectors (conjugate pairs): bounded by 8× the
/// isotropic estimate.
pub fn check_general(settings: &Settings, kind: StudyKind, system: &System) -> Result<(), AnalysisError> {
    match estimate(settings, system) {
        Some((method, bytes)) if 8.0 * bytes > MEMORY_BUDGET => Err(AnalysisError::TooLarge {
            study: kind.keyword(),
            method,
            dofs: 2 * system.len(),
            gib: 8.0 * bytes / GIB,
            budget_gib: MEMORY_BUDGET / GIB,
        }),
        _ => Ok(()),
    }
}
