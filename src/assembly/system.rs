//! Scatter: every element's fixed-frame matrices added into the global ones.

use faer::Mat;
use nalgebra::DMatrix;

use super::dofs::{z_index, Dof, DofKind};
use crate::elements::er_damper::CoulombForce;
use crate::elements::{bearing, coupling, disk, er_damper, flexible_disk, shaft, ElementMatrices};
use crate::model::Rotor;

/// Global matrices are dense for now; every use goes through this alias, so a banded or sparse
/// storage can replace it in one place.
pub type Matrix = Mat<f64>;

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

impl System {
    pub fn len(&self) -> usize {
        self.dofs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.dofs.is_empty()
    }

    fn zeros(dofs: Vec<Dof>) -> System {
        let n = dofs.len();
        let z = || Mat::zeros(n, n);
        System {
            dofs,
            m: z(),
            c: z(),
            g: z(),
            k0: z(),
            kc: z(),
            coulomb: Vec::new(),
        }
    }

    /// Add `e` at the global indices `at` (local DOF i ↦ global at[i]).
    fn add(&mut self, at: &[usize], e: &ElementMatrices) {
        let pairs: [(&mut Matrix, &DMatrix<f64>); 5] = [
            (&mut self.m, &e.m),
            (&mut self.c, &e.c),
            (&mut self.g, &e.g),
            (&mut self.k0, &e.k0),
            (&mut self.kc, &e.kc),
        ];
        for (global, local) in pairs {
            for (i, &gi) in at.iter().enumerate() {
                for (j, &gj) in at.iter().enumerate() {
                    global[(gi, gj)] += local[(i, j)];
                }
            }
        }
    }
}

/// Assemble the rotor's fixed-frame matrices (isotropic supports only: see
/// `Rotor::general_support`).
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
    let mut s = System::zeros(dofs);
    let node = |n: u32| [z_index(n), z_index(n) + 1];
    for e in &rotor.shaft {
        let [a, b] = e.nodes;
        s.add(&[node(a), node(b)].concat(), &shaft::matrices(e));
    }
    for d in &rotor.disks {
        s.add(&node(d.node), &disk::matrices(d));
    }
    for (d, plate) in rotor.flexible_disks.iter().zip(plate_dofs) {
        let at: Vec<usize> = node(d.node).into_iter().chain(plate).collect();
        let f = flexible_disk::matrices(d, shaft_radius(rotor, d.node));
        let e = ElementMatrices {
            m: f.m,
            c: DMatrix::zeros(at.len(), at.len()),
            g: f.g,
            k0: f.k0,
            kc: f.kc,
        };
        s.add(&at, &e);
    }
    // A rotor with general supports (`Rotor::general_support`) is refused by the analyses and
    // `rotor matrices` before it gets here; its general supports have no matrices in this form.
    for b in &rotor.bearings {
        if let Some(e) = bearing::matrices(b) {
            s.add(&node(b.node), &e);
        }
    }
    for c in &rotor.couplings {
        s.add(&node(c.node), &coupling::matrices(c));
    }
    for d in &rotor.er_dampers {
        s.add(&node(d.node), &er_damper::matrices(d));
        s.coulomb.push((z_index(d.node), CoulombForce::new(d)));
    }
    s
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
