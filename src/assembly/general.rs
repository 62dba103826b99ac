//! The general (conjugate-coupled) system of a rotor with an anisotropic, cross-coupled or
//! speed-dependent support or a pedestal (docs/theory.md §4.6): the fixed-frame equations of Z
//! and of its conjugate Z̄, interleaved by DOF pair, 2n complex DOFs plus two per pedestal.
//!
//! DOF pair r of the isotropic system (Z, ψ of a node, or A, A′ of a plate circle: DOFs 2r, 2r+1)
//! becomes doubled DOFs 4r, 4r+1 (the pair itself) and 4r+2, 4r+3 (its conjugate); each
//! pedestal adds its Z_p and Z̄_p after them. The isotropic parts are the frame's matrices twice:
//!
//! ```text
//! Z block:  M, C − jΩG_f, K0 + Ω²K_c        Z̄ block:  M, C + jΩG_f, K0 + Ω²K_c
//! ```
//!
//! (the conjugate of the Z equation), and a support between DOFs a and b (b a pedestal, or
//! ground) adds its F = −(k_f r + k_b r̄) − (c_f ṙ + c_b r̄̇), r = Z_a − Z_b, to both blocks and
//! to the coupling between them: rows (Z_a, Z̄_a) get [[k_f, k_b], [k̄_b, k̄_f]] on (r, r̄). A
//! pedestal's mass m_y, m_z is m_f = (m_y + m_z)/2 on its Z and Z̄ and m_b = (m_y − m_z)/2
//! between them. The system is stored as real matrices in the fixed-frame template plus the
//! imaginary parts of the supports' damping and stiffness (`GeneralMatrices::ci`, `ki`).
//!
//! Speed: the supports' coefficients (tables) are evaluated at each speed (`at`): the base
//! matrices are cloned and the supports' O(supports) entries added, O(nnz) per speed.

use faer::c64;

use super::dofs::{Dof, DofKind};
use super::sparse::SparseMatrix;
use super::system::{assemble, Matrix};
use crate::elements::er_damper::CoulombForce;
use crate::model::{Rotor, Support};

/// A support between doubled DOF `a` (its Z; Z̄ at `a + 2` for a shaft node, `a + 1` for a
/// pedestal) and `b` (a pedestal's Z) or ground.
#[derive(Clone, Debug)]
struct Link {
    a: (usize, usize),
    b: Option<(usize, usize)>,
    support: Support,
}

/// A rotor's general system (module doc).
#[derive(Clone, Debug)]
pub struct GeneralSystem {
    pub dofs: Vec<Dof>,
    /// The doubled DOF of each isotropic DOF (its Z part), and of its conjugate.
    pub z: Vec<usize>,
    pub conj: Vec<usize>,
    /// Every translation's (Z, Z̄) pair, for orbits: each FE node's, then each pedestal's, with
    /// its label (`n5`, `housing`).
    pub translations: Vec<(String, usize, usize)>,
    /// Whether any support coefficient is a table (the matrices change with speed).
    pub speed_dependent: bool,
    /// The ER dampers' Coulomb forces, at the doubled Z of their node.
    pub coulomb: Vec<(usize, CoulombForce)>,
    m: Matrix,
    c: Matrix,
    g: Matrix,
    k0: Matrix,
    kc: Matrix,
    links: Vec<Link>,
}

/// The general system's matrices at one speed: P(λ) = λ²M + λ(C + jC_i + jΩG) + K0 + jK_i +
/// Ω²K2, all real.
#[derive(Clone, Debug)]
pub struct GeneralMatrices {
    pub m: Matrix,
    pub c: Matrix,
    pub ci: Matrix,
    pub g: Matrix,
    pub k0: Matrix,
    pub ki: Matrix,
    /// Zero (the template's K1; every damper is non-rotating and this is the fixed frame).
    pub k1: Matrix,
    pub k2: Matrix,
}

impl GeneralMatrices {
    /// The matrices of P(λ)ᵀ, whose right eigenvectors are P's left ones: a general system's
    /// matrices are not symmetric (the supports' coupling [[k_f, k_b], [k̄_b, k̄_f]] is complex
    /// symmetric only when k_b is real), so the time simulation's modal basis needs both sets
    /// (sim/modal.rs).
    pub fn transposed(&self) -> GeneralMatrices {
        GeneralMatrices {
            m: self.m.transposed(),
            c: self.c.transposed(),
            ci: self.ci.transposed(),
            g: self.g.transposed(),
            k0: self.k0.transposed(),
            ki: self.ki.transposed(),
            k1: self.k1.transposed(),
            k2: self.k2.transposed(),
        }
    }

    pub fn len(&self) -> usize {
        self.m.nrows()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl GeneralSystem {
    pub fn len(&self) -> usize {
        self.dofs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.dofs.is_empty()
    }

    /// Every stored entry set to 1: the structural pattern of every speed's matrices, from which
    /// one band order serves all speeds.
    pub fn pattern(&self) -> Matrix {
        let rows: Vec<Vec<usize>> = (0..self.len()).map(|i| self.m.row(i).0.to_vec()).collect();
        let mut p = SparseMatrix::with_pattern(&rows);
        for slot in 0..p.stored() {
            p.add_at(slot, 1.0);
        }
        p
    }

    /// The matrices at spin speed Ω [rad/s] (the supports' tables evaluated there).
    pub fn at(&self, omega: f64) -> GeneralMatrices {
        let mut out = GeneralMatrices {
            m: self.m.clone(),
            c: self.c.clone(),
            ci: self.zeros(),
            g: self.g.clone(),
            k0: self.k0.clone(),
            ki: self.zeros(),
            k1: Matrix::zeros(self.len()),
            k2: self.kc.clone(),
        };
        for link in &self.links {
            let [kf, kb, cf, cb] = coefficients(&link.support, omega);
            let ends: Vec<(f64, (usize, usize))> = std::iter::once((1.0, link.a))
                .chain(link.b.map(|b| (-1.0, b)))
                .collect();
            for &(si, (zi, bi)) in &ends {
                for &(sj, (zj, bj)) in &ends {
                    let s = si * sj;
                    for (row, col, value) in [(zi, zj, kf), (zi, bj, kb), (bi, zj, kb.conj()), (bi, bj, kf.conj())] {
                        add(&mut out.k0, row, col, s * value.re);
                        add(&mut out.ki, row, col, s * value.im);
                    }
                    for (row, col, value) in [(zi, zj, cf), (zi, bj, cb), (bi, zj, cb.conj()), (bi, bj, cf.conj())] {
                        add(&mut out.c, row, col, s * value.re);
                        add(&mut out.ci, row, col, s * value.im);
                    }
                }
            }
        }
        out
    }

    fn zeros(&self) -> Matrix {
        let rows: Vec<Vec<usize>> = (0..self.len()).map(|i| self.m.row(i).0.to_vec()).collect();
        SparseMatrix::with_pattern(&rows)
    }
}

fn add(x: &mut Matrix, i: usize, j: usize, v: f64) {
    if v != 0.0 {
        x.add_at(x.slot(i, j).expect("the pattern holds every support block"), v);
    }
}

/// (k_f, k_b, c_f, c_b) of a support at Ω (docs/theory.md §4.6).
pub fn coefficients(support: &Support, omega: f64) -> [c64; 4] {
    match support {
        Support::Isotropic { k, c } => [
            c64::new(*k, 0.0),
            c64::new(0.0, 0.0),
            c64::new(*c, 0.0),
            c64::new(0.0, 0.0),
        ],
        Support::General(x) => x.complex_at(omega).map(|(re, im)| c64::new(re, im)),
    }
}

/// The general system of `rotor`: its isotropic elements (`assemble`, which leaves the general
/// supports out) doubled, plus the pedestals and every support that `assemble` left out.
pub fn assemble_general(rotor: &Rotor) -> GeneralSystem {
    let s = assemble(rotor);
    let n = s.len();
    let doubled = |i: usize| (4 * (i / 2) + i % 2, 4 * (i / 2) + 2 + i % 2);
    let total = 2 * n + 2 * rotor.pedestals.len();
    let mut dofs = Vec::with_capacity(total);
    for pair in s.dofs.chunks(2) {
        for conjugate in [false, true] {
            for d in pair {
                let mut d = d.clone();
                d.index = dofs.len();
                if conjugate {
                    d.label = format!("conj({})", d.label);
                }
                dofs.push(d);
            }
        }
    }
    let mut translations: Vec<(String, usize, usize)> = rotor
        .nodes
        .iter()
        .map(|node| {
            let (z, c) = doubled(super::dofs::z_index(node.number));
            (format!("n{}", node.number), z, c)
        })
        .collect();
    let mut links = Vec::new();
    for (k, p) in rotor.pedestals.iter().enumerate() {
        let z = 2 * n + 2 * k;
        for (index, label) in [(z, format!("{}.Z", p.name)), (z + 1, format!("conj({}.Z)", p.name))] {
            dofs.push(Dof {
                index,
                node: None,
                kind: DofKind::Z,
                element: Some(p.name.clone()),
                radius_m: None,
                label,
            });
        }
        translations.push((p.name.clone(), z, z + 1));
        links.push(Link {
            a: (z, z + 1),
            b: None,
            support: p.support.clone(),
        });
    }
    for b in &rotor.bearings {
        if crate::elements::bearing::matrices(b).is_some() {
            continue; // isotropic to ground: in `assemble` already
        }
        let a = doubled(super::dofs::z_index(b.node));
        let on = b.on.as_ref().map(|p| (2 * n + 2 * p.index, 2 * n + 2 * p.index + 1));
        links.push(Link {
            a,
            b: on,
            support: b.support.clone(),
        });
    }
    // The pattern: both blocks of every isotropic entry, the pedestals' mass blocks and every
    // support's block over its DOFs and their conjugates.
    let mut rows: Vec<Vec<usize>> = vec![Vec::new(); total];
    for (i, j, _) in s.m.entries() {
        let ((zi, ci), (zj, cj)) = (doubled(i), doubled(j));
        rows[zi].push(zj);
        rows[ci].push(cj);
    }
    for link in &links {
        let set: Vec<usize> = [link.a.0, link.a.1]
            .into_iter()
            .chain(link.b.into_iter().flat_map(|(z, c)| [z, c]))
            .collect();
        for &i in &set {
            rows[i].extend_from_slice(&set);
        }
    }
    for k in 0..rotor.pedestals.len() {
        let z = 2 * n + 2 * k;
        rows[z].extend([z, z + 1]);
        rows[z + 1].extend([z, z + 1]);
    }
    for row in &mut rows {
        row.sort_unstable();
        row.dedup();
    }
    let zero = SparseMatrix::with_pattern(&rows);
    let double = |x: &Matrix, conjugate_sign: f64| {
        let mut out = zero.clone();
        for (i, j, v) in x.entries() {
            let ((zi, ci), (zj, cj)) = (doubled(i), doubled(j));
            add(&mut out, zi, zj, v);
            add(&mut out, ci, cj, conjugate_sign * v);
        }
        out
    };
    let mut m = double(&s.m, 1.0);
    for (k, p) in rotor.pedestals.iter().enumerate() {
        let z = 2 * n + 2 * k;
        let (mf, mb) = ((p.mass_y + p.mass_z) / 2.0, (p.mass_y - p.mass_z) / 2.0);
        add(&mut m, z, z, mf);
        add(&mut m, z + 1, z + 1, mf);
        add(&mut m, z, z + 1, mb);
        add(&mut m, z + 1, z, mb);
    }
    let speed_dependent = links.iter().any(|l| match &l.support {
        Support::General(c) => c.named().iter().any(|(_, x)| x.constant().is_none()),
        Support::Isotropic { .. } => false,
    });
    GeneralSystem {
        z: (0..n).map(|i| doubled(i).0).collect(),
        conj: (0..n).map(|i| doubled(i).1).collect(),
        translations,
        speed_dependent,
        coulomb: s.coulomb.iter().map(|(i, f)| (doubled(*i).0, f.clone())).collect(),
        m,
        c: double(&s.c, 1.0),
        // The fixed-frame template's G is −G_f in the Z block and +G_f in the Z̄ block.
        g: double(&s.g.negated(), -1.0),
        k0: double(&s.k0, 1.0),
        kc: double(&s.kc, 1.0),
        dofs,
        links,
    }
}
