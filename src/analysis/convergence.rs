//! Mesh convergence (the paper's Tables 1 and 2): the lowest natural frequencies as a mesh field
//! varies. Each value re-meshes the rotor, assembles it and solves its modes (on its general
//! system when it has a general support: each mode once, Im λ > 0, as `modes` gives it).

use serde::Serialize;

use super::modes::{modes, modes_general};
use super::AnalysisError;
use crate::assembly::{assemble, assemble_general};
use crate::model::{Ref, Rotor};

#[derive(Clone, Debug, Serialize)]
pub struct ConvergenceResult {
    pub vary: String,
    pub values: Vec<u64>,
    pub speed_rad_s: f64,
    /// Per value, the lowest `count` natural frequencies [Hz].
    pub frequencies_hz: Vec<Vec<f64>>,
}

/// `vary` is `DISK.elements` of the rotor's flexible disk `vary.index` (the checker resolves it).
pub fn convergence(
    rotor: &Rotor,
    vary: &Ref,
    values: &[u64],
    count: usize,
    speed: f64,
) -> Result<ConvergenceResult, AnalysisError> {
    let mut frequencies_hz = Vec::with_capacity(values.len());
    for &v in values {
        let mut meshed = rotor.clone();
        meshed.flexible_disks[vary.index].elements = v as u32;
        let result = match meshed.general_support() {
            Some(_) => modes_general(&assemble_general(&meshed), speed, 0.0, count)?,
            None => modes(&assemble(&meshed), speed, 0.0, count)?,
        };
        frequencies_hz.push(result.modes.iter().map(|m| m.frequency_hz).collect());
    }
    Ok(ConvergenceResult {
        vary: vary.name.clone(),
        values: values.to_vec(),
        speed_rad_s: speed,
        frequencies_hz,
    })
}
