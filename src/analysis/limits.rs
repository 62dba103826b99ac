//! Limits that match the solver (issue #9 item 7, issue #13): before a study assembles its
//! rotor, the memory its method needs is estimated from the rotor, and a study above the budget
//! is refused with the estimate and what to change, instead of failing in the allocator. After
//! assembly the estimate is made again with the system's own half-bandwidth.
//!
//! The estimates are measured, not derived: peak resident memory (`/usr/bin/time -v`, release
//! build) of each study kind on supported shafts of 3·10⁴ and 10⁵ elements (6·10⁴ and 2·10⁵
//! complex DOFs, half-bandwidth 3), the slope per DOF fitted between the two sizes, and, for the
//! eigen-studies, per mode asked between `count` 6 and 20 (modes) or 4 and 12 (Campbell). The
//! slopes hold the assembled system (five CSR matrices, the DOF map), its frame copies, the
//! banded pencil and its LU, the Krylov basis and the results. Measured (bytes per DOF):
//!
//! | study                 | measured                      | planned (`BYTES_PER_DOF`, …)     |
//! |-----------------------|-------------------------------|----------------------------------|
//! | `frf`                 | 1,770                         | 1,800                            |
//! | `unbalance`           | 2,160                         | 2,200                            |
//! | `modes`               | 2,460 + 141 × count           | 2,500 + 150 × count              |
//! | `campbell`            | 4,350 + 444 × count           | 4,800 + 480 × count              |
//!
//! each × [`MARGIN`]. A wider band adds its band storage, six real bands and the complex LU with
//! its fill, 144 bytes per DOF per unit of half-bandwidth above 3 (`numerics::pencil`,
//! `numerics::banded`); a flexible disk of `elements` e adds its dense element block of
//! (2e + 2)² entries, held in the five CSR matrices (80 bytes an entry) and, while it is
//! computed, in a dozen dense matrices (96 bytes an entry): 176 bytes an entry.
//!
//! - Modal (`impulse`, `simulate` above `sim::modal::DENSE_DOFS`): the banded study's cost, and
//!   the truncated modal basis from spectrum slicing (`numerics::slicing`): the Krylov basis of
//!   one slice (m = 2·(16 + 4) + 10 = 50 vectors of 2n complex entries, four m × m complex
//!   matrices), and the retained modes' shapes, n complex entries each, twice (the slices' pairs
//!   and the basis), for at most `sim::modal::MAX_MODES` modes (a run that would need more is
//!   refused by the simulation with what to change): an upper bound (measured: 6.5 kB a DOF at
//!   6·10⁴ DOFs, planned 66 kB).
//! - Dense (`impulse`, `simulate` of a small model): the complex eigenproblem of the 2n-state
//!   first-order system (`numerics::eigen`): about six (2n)² complex matrices (the
//!   shift-inverted matrix, its Schur form, the eigenvectors and the n × n complex
//!   intermediates), `DENSE_BYTES_PER_DOF2` × n² bytes, and the banded study's cost.
//!
//! The budget is [`MEMORY_BUDGET`], or less when the process may not map that much: three
//! quarters of its address-space limit (`ulimit -v`, set by the command line through
//! [`limit_budget`]), so that a study too large for the limit is refused by name rather than
//! failing in the allocator. Allocations the estimate covers may still fail when the machine
//! itself is short of memory; the largest one, the Krylov basis, is then an error too
//! (`EigenError::OutOfMemory`). `convergence` re-meshes the rotor for each value and is held by
//! the work budget (`check::budget`).

use std::sync::atomic::{AtomicU64, Ordering};

use super::AnalysisError;
use crate::assembly::System;
use crate::model::{Rotor, Settings, StudyKind};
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
/// The planned memory over the measured (see the table above): allocator slack, page rounding.
pub const MARGIN: f64 = 1.25;
/// The half-bandwidth of a shaft in node order, at which the per-DOF costs were measured.
const SHAFT_BAND: f64 = 3.0;
/// Bytes per DOF per unit of half-bandwidth: six real bands (2 × 6 × 8) and the complex LU with
/// its fill (3 × 16).
const BAND_BYTES: f64 = 144.0;
/// Bytes per entry of a flexible disk's dense element block (CSR and dense, above).
const PLATE_BLOCK_BYTES: f64 = 176.0;

/// The budget in force: [`MEMORY_BUDGET`] unless [`limit_budget`] lowered it (bytes, as f64 bits).
static BUDGET: AtomicU64 = AtomicU64::new(0);

/// The memory budget of this process's studies, in bytes.
pub fn budget() -> f64 {
    match BUDGET.load(Ordering::Relaxed) {
        0 => MEMORY_BUDGET,
        bits => f64::from_bits(bits),
    }
}

/// Hold the studies of this process to three quarters of `address_space` bytes (its
/// `ulimit -v`; the rest is the program, its stacks and the allocator's slack) when that is
/// below [`MEMORY_BUDGET`].
pub fn limit_budget(address_space: f64) {
    let limited = 0.75 * address_space;
    if limited < MEMORY_BUDGET {
        BUDGET.store(limited.max(0.0).to_bits().max(1), Ordering::Relaxed);
    }
}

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

/// Entries of the flexible disks' dense element blocks, (2e + 2)² each.
fn plate_entries(rotor: &Rotor) -> f64 {
    rotor
        .flexible_disks
        .iter()
        .map(|d| (2.0 * d.elements as f64 + 2.0).powi(2))
        .sum()
}

/// The method a study uses and the bytes it needs on a rotor of `n` complex DOFs, half-bandwidth
/// `band` and `plate` flexible-disk block entries; `None` when not estimated.
fn estimate_for(settings: &Settings, n: f64, band: f64, plate: f64) -> Option<(Method, f64)> {
    let extra = BAND_BYTES * (band - SHAFT_BAND).max(0.0) * n + PLATE_BLOCK_BYTES * plate;
    let per_dof = |bytes: f64| MARGIN * (bytes * n + extra);
    let krylov_basis = |m: f64| m * 2.0 * n * 16.0 + 4.0 * m * m * 16.0;
    // The fitted per-mode slope holds the basis vectors; the four m × m matrices, independent of
    // n and negligible at the fitted counts, are added. A Krylov space as large as the whole (a
    // `count` near or above the model's 2n eigenvalues, e.g. `count: 1000` on a small model) is
    // the dense solve instead (`partial_eigen::nearest`).
    let eigen = |base: f64, per_mode: f64, count: usize| {
        let m = 2.0 * (4.0 * count as f64 + 12.0) + 10.0;
        if m >= 2.0 * n {
            per_dof(base) + DENSE_BYTES_PER_DOF2 * n * n
        } else {
            per_dof(base + per_mode * count as f64) + 4.0 * m * m * 16.0
        }
    };
    Some(match settings {
        Settings::Frf(_) => (Method::Banded, per_dof(1800.0)),
        Settings::Unbalance(_) => (Method::Banded, per_dof(2200.0)),
        Settings::Modes(s) => (Method::Krylov, eigen(2500.0, 150.0, s.count)),
        Settings::Campbell(s) => (Method::Krylov, eigen(4800.0, 480.0, s.count)),
        Settings::Impulse(_) | Settings::Simulate(_) if n <= DENSE_DOFS as f64 => {
            (Method::Dense, per_dof(2200.0) + DENSE_BYTES_PER_DOF2 * n * n)
        }
        Settings::Impulse(_) | Settings::Simulate(_) => {
            let m = 2.0 * SLICE_PAIRS as f64 + 10.0;
            let modes = (MAX_MODES as f64).min(2.0 * n);
            (
                Method::Modal,
                per_dof(2200.0) + krylov_basis(m) + 2.0 * modes * n * 16.0,
            )
        }
        Settings::Convergence(_) => return None,
    })
}

/// The method a study uses and the bytes it needs on `rotor`, before it is assembled: its DOFs
/// and a shaft's half-bandwidth (the band order keeps a flexible disk's plate beside its node;
/// the estimate after assembly uses the real one).
pub fn estimate_rotor(settings: &Settings, rotor: &Rotor) -> Option<(Method, f64)> {
    let n = 2.0 * rotor.nodes.len() as f64
        + rotor
            .flexible_disks
            .iter()
            .map(|d| 2.0 * d.elements as f64)
            .sum::<f64>();
    estimate_for(settings, n, SHAFT_BAND, plate_entries(rotor))
}

/// The method a study uses and the bytes it needs on `system`, the assembled `rotor`.
pub fn estimate(settings: &Settings, rotor: &Rotor, system: &System) -> Option<(Method, f64)> {
    let s = system;
    let band = BandOrder::of(&[&s.m, &s.c, &s.g, &s.k0, &s.kc]).bandwidth as f64;
    estimate_for(settings, system.len() as f64, band, plate_entries(rotor))
}

/// `TooLarge` when `estimate` (bytes, of a system of `dofs`; × `factor` for a general system)
/// exceeds the budget.
fn refuse(kind: StudyKind, estimate: Option<(Method, f64)>, dofs: usize, factor: f64) -> Result<(), AnalysisError> {
    match estimate {
        Some((method, bytes)) if factor * bytes > budget() => Err(AnalysisError::TooLarge {
            study: kind.keyword(),
            method,
            dofs,
            gib: factor * bytes / GIB,
            budget_gib: budget() / GIB,
        }),
        _ => Ok(()),
    }
}

/// `TooLarge` when the study's estimate on `rotor`, before assembly, exceeds the budget (a
/// general rotor's doubled system as in [`check_general`]).
pub fn check_rotor(settings: &Settings, kind: StudyKind, rotor: &Rotor) -> Result<(), AnalysisError> {
    let isotropic = rotor.nodes.len() * 2
        + rotor
            .flexible_disks
            .iter()
            .map(|d| 2 * d.elements as usize)
            .sum::<usize>();
    let (dofs, factor) = if rotor.general_support().is_some() {
        (2 * isotropic, 8.0)
    } else {
        (isotropic, 1.0)
    };
    refuse(kind, estimate_rotor(settings, rotor), dofs, factor)
}

/// `TooLarge` when the study's estimate on the assembled `system` exceeds the budget.
pub fn check(settings: &Settings, kind: StudyKind, rotor: &Rotor, system: &System) -> Result<(), AnalysisError> {
    refuse(kind, estimate(settings, rotor, system), system.len(), 1.0)
}

/// `check` for the general (doubled) system of a rotor whose isotropic part is `system`: twice
/// the DOFs and about twice the half-bandwidth, seven real band matrices instead of six (the
/// imaginary parts), and twice the Krylov vectors (conjugate pairs): bounded by 8× the
/// isotropic estimate.
pub fn check_general(
    settings: &Settings,
    kind: StudyKind,
    rotor: &Rotor,
    system: &System,
) -> Result<(), AnalysisError> {
    refuse(kind, estimate(settings, rotor, system), 2 * system.len(), 8.0)
}
