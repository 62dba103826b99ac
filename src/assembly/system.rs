//! Scatter: every element's fixed-frame matrices added into the global ones.

use nalgebra::DMatrix;

use super::dofs::{z_index, Dof, DofKind};
use super::sparse::SparseMatrix;
use crate::elements::er_damper::CoulombForce;
use crate::elements::{bearing, coupling, disk, er_damper, flexible_disk, shaft, ElementMatrices};
use crate::model::Rotor;

/// The global matrices' storage: sparse rows (`sparse.rs`); the dense paths call `to_dense`.
pub type Matrix = SparseMatrix;

/// A rotor's assembled system in the fixed frame: M q̈ + (C − jΩG_f) q̇ + (K0 + Ω²K_c) q = F.
#[derive(Clone, Debug)]
pub struct System {
    pub dofs: Vec<Dof>,
    pub m: Matrix,
    pub c: Matrix,
    /// Fixed-frame gyroscopic matrix G_f.
    pub g: Matrix,
    pub k0: Matrix,
    /// Ω² coefficient of the stiffness in the fixed frame, K_c.
    pub kc: Matrix,
    /// The ER dampers' Coulomb forces, each acting on the Z of its node.
    pub coulomb: Vec<(usize, CoulombForce)>,
}

/// An element's global DOFs (local DOF i ↦ global at[i]) and how to compute its matrices
/// (computed in the scatter pass only, so they are never all held at once).
type Placed<'a> = (Vec<usize>, Box<dyn Fn() -> ElementMatrices + 'a>);

impl System {
    pub fn len(&self) -> usize {
        self.dofs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.dofs.is_empty()
    }

    /// Zero matrices over the union of the elements' DOF blocks (one pattern for all five).
    fn with_pattern(dofs: Vec<Dof>, placed: &[Placed]) -> System {
        let mut rows: Vec<Vec<usize>> = vec![Vec::new(); dofs.len()];
        for (at, _) in placed {
            for &gi in at {
                rows[gi].extend_from_slice(at);
            }
        }
        for row in &mut rows {
            row.sort_unstable();
            row.dedup();
        }
        let z = SparseMatrix::with_pattern(&rows);
        System {
            dofs,
            m: z.clone(),
            c: z.clone(),
            g: z.clone(),
            k0: z.clone(),
            kc: z,
            coulomb: Vec::new(),
        }
    }

    /// Add `e` at the global indices `at` (local DOF i ↦ global at[i]), entry by entry in the
    /// order of the dense scatter (so each global entry sums its elements in element order).
    fn add(&mut self, at: &[usize], e: &ElementMatrices) {
        let slots: Vec<usize> = at
            .iter()
            .flat_map(|&gi| at.iter().map(move |&gj| (gi, gj)))
            .map(|(gi, gj)| self.m.slot(gi, gj).expect("the pattern holds every element block"))
            .collect();
        let pairs: [(&mut Matrix, &DMatrix<f64>); 5] = [
            (&mut self.m, &e.m),
            (&mut self.c, &e.c),
            (&mut self.g, &e.g),
            (&mut self.k0, &e.k0),
            (&mut self.kc, &e.kc),
        ];
        let len = at.len();
        for (global, local) in pairs {
            for i in 0..len {
                for j in 0..len {
                    global.add_at(slots[i * len + j], local[(i, j)]);
                }
            }
        }
    }
}

/// Assemble the rotor's fixed-frame matrices: the pattern from the elements' DOF blocks, then
/// each element's matrices scattered into it, in element order. O(elements + nnz). Isotropic
/// supports only: see `Rotor::general_support`.
pub fn assemble(rotor: &Rotor) -> System {
    let mut dofs: Vec<Dof> = Vec::new();
    for n in &rotor.nodes {
        dofs.push(Dof::node(dofs.len(), n.number, DofKind::Z));
        dofs.push(Dof::node(dofs.len(), n.number, DofKind::Psi));
    }
    let mut plate_dofs = Vec::new();
    for d in &rotor.flexible_disks {
        let start = dofs.len();
        for r in flexible_disk::circle_radii(d) {
            dofs.push(Dof::plate(dofs.len(), &d.name, r, DofKind::PlateA));
            dofs.push(Dof::plate(dofs.len(), &d.name, r, DofKind::PlateSlope));
        }
        plate_dofs.push(start..dofs.len());
    }
    let placed = placed_elements(rotor, plate_dofs);
    let mut s = System::with_pattern(dofs, &placed);
    for (at, matrices) in &placed {
        s.add(at, &matrices());
    }
    for d in &rotor.er_dampers {
        s.coulomb.push((z_index(d.node), CoulombForce::new(d)));
    }
    s
}

/// Every element with its global DOFs, in the scatter order: shaft, disks, flexible disks,
/// bearings, couplings, ER dampers (each in declaration order).
fn placed_elements(rotor: &Rotor, plate_dofs: Vec<std::ops::Range<usize>>) -> Vec<Placed<'_>> {
    let node = |n: u32| [z_index(n), z_index(n) + 1];
    let mut placed: Vec<Placed> = Vec::new();
    for e in &rotor.shaft {
        let [a, b] = e.nodes;
        placed.push(([node(a), node(b)].concat(), Box::new(move || shaft::matrices(e))));
    }
    for d in &rotor.disks {
        placed.push((node(d.node).to_vec(), Box::new(move || disk::matrices(d))));
    }
    for (d, plate) in rotor.flexible_disks.iter().zip(plate_dofs) {
        let at: Vec<usize> = node(d.node).into_iter().chain(plate).collect();
        let len = at.len();
        let matrices = move || {
            let f = flexible_disk::matrices(d, shaft_radius(rotor, d.node));
            ElementMatrices {
                m: f.m,
                c: DMatrix::zeros(len, len),
                g: f.g,
                k0: f.k0,
                kc: f.kc,
            }
        };
        placed.push((at, Box::new(matrices)));
    }
    // General supports (`Rotor::general_support`) have no matrices in this form; the analyses
    // and `rotor matrices` refuse a rotor with one, so what is assembled here without them is
    // never solved.
    for (b, e) in rotor.bearings.iter().filter_map(|b| Some((b, bearing::matrices(b)?))) {
        placed.push((node(b.node).to_vec(), Box::new(move || e.clone())));
    }
    for c in &rotor.couplings {
        placed.push((node(c.node).to_vec(), Box::new(move || coupling::matrices(c))));
    }
    for d in &rotor.er_dampers {
        placed.push((node(d.node).to_vec(), Box::new(move || er_damper::matrices(d))));
    }
    placed
}

/// The shaft's outer radius at an FE node: the larger of the elements meeting there.
fn shaft_radius(rotor: &Rotor, node: u32) -> f64 {
    rotor
        .shaft
        .iter()
        .filter(|e| e.nodes.contains(&node))
        .map(|e| e.outer_diameter / 2.0)
        .fold(0.0, f64::max)
}
