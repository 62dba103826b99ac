//! Numerics shared by the analyses and the simulation, below both: the complex band LU, the
//! bandwidth-reducing DOF order, a frame's pencil P(λ) in band storage, the dense eigensolvers and
//! the partial (Krylov–Schur) one on the band and the spectrum slicing built on it,
//! and the progress callback of long loops. It reads assembled matrices only (`assembly`), and
//! nothing above it (`analysis`, `sim`, `report`).

mod banded;
pub mod continuation;
pub mod eigen;
mod ordering;
pub mod partial_eigen;
mod pencil;
pub mod slicing;

pub use banded::{BandLu, Singular};
pub use ordering::BandOrder;
pub use pencil::{Pencil, Term};

/// Tell `on_progress` the fraction done of a loop over `len` items at item `i`, about a hundred
/// times in all (for a progress bar; cheap enough for every iteration).
pub fn report_progress(on_progress: &mut dyn FnMut(f64), i: usize, len: usize) {
    if i.is_multiple_of((len / 100).max(1)) {
        on_progress(i as f64 / len.max(1) as f64);
    }
}
