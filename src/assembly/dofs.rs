//! The DOF map: Z and ψ of every FE node in node order, then the plate DOFs of each flexible disk
//! (A and A′ on each nodal circle beyond the clamp), with readable labels.

use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DofKind {
    /// Lateral displacement Z = Y + jZ [m].
    Z,
    /// Slope ψ = ∂Z/∂X [rad].
    Psi,
    /// Plate deflection amplitude A on a disk's nodal circle [m].
    PlateA,
    /// Its radial derivative A′ [rad].
    PlateSlope,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Dof {
    pub index: usize,
    /// The FE node, or `None` for a DOF of no shaft node (a plate circle).
    pub node: Option<u32>,
    pub kind: DofKind,
    /// The flexible disk a plate DOF belongs to.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub element: Option<String>,
    /// Radius of a plate DOF's circle [m].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    /// `n5.Z`, `n5.psi`, `plate.A@72.5mm`, `plate.dA@72.5mm`.
    pub label: String,
}

impl Dof {
    pub fn node(index: usize, node: u32, kind: DofKind) -> Dof {
        let suffix = if kind == DofKind::Z { "Z" } else { "psi" };
        Dof {
            index,
            node: Some(node),
            kind,
            element: None,
            radius_m: None,
            label: format!("n{node}.{suffix}"),
        }
    }

    pub fn plate(index: usize, disk: &str, radius: f64, kind: DofKind) -> Dof {
        let what = if kind == DofKind::PlateA { "A" } else { "dA" };
        let label = format!("{disk}.{what}@{}mm", crate::number::sig(radius * 1e3, 6));
        Dof {
            index,
            node: None,
            kind,
            element: Some(disk.to_string()),
            radius_m: Some(radius),
            label,
        }
    }
}

/// Index of Z of FE node `node` (numbered from 1); ψ follows it.
pub fn z_index(node: u32) -> usize {
    2 * (node as usize - 1)
}
