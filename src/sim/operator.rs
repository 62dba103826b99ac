//! The frame's operators in band storage, the one place the simulation reads the assembled
//! matrices: the pencil P(λ) = λ²M + λD(Ω) + K(Ω) (`numerics::Pencil`, O(n·b) products and
//! O(n·b²) factors) and a band LU of the mass matrix M, so that the right-hand side, the modal
//! projections and the residual flexibility never form a dense 2n × 2n state matrix.
//!
//! Vectors passed in and out are in DOF order; the band order stays inside.
//!
//! A general (conjugate-coupled) system's pencil is not symmetric: its operator also holds the
//! transposed pencil's (`left`), whose eigenvectors are the left eigenvectors of P.

use faer::c64;

use super::simulation::SimError;
use crate::assembly::{FrameMatrices, GeneralMatrices, Matrix};
use crate::numerics::eigen::EigenError;
use crate::numerics::{BandLu, BandOrder, Pencil};

const ZERO: c64 = c64 { re: 0.0, im: 0.0 };

/// P(λ) and M⁻¹ of one frame at one spin speed.
pub struct Operator {
    pub pencil: Pencil,
    /// Ω [rad/s].
    pub speed: f64,
    mass: BandLu,
    /// The operator of P(λ)ᵀ (same band order), for a pencil that is not symmetric; `None`
    /// when P = Pᵀ (a frame's matrices), whose left eigenvectors are its right ones.
    pub left: Option<Box<Operator>>,
}

/// M x, D(Ω) x and K(Ω) x of one vector (DOF order).
pub struct Products {
    pub m: Vec<c64>,
    pub d: Vec<c64>,
    pub k: Vec<c64>,
}

impl Operator {
    pub fn new(fm: &FrameMatrices, speed: f64) -> Result<Operator, SimError> {
        let pencil = Pencil::new(fm);
        let mass = mass_factor(&fm.m, &pencil)?;
        Ok(Operator {
            pencil,
            speed,
            mass,
            left: None,
        })
    }

    /// A general system's operator from its matrices at `speed` (`GeneralSystem::at`), in
    /// `order` (that of its structural pattern), with the transposed pencil's beside it.
    pub fn general(gm: &GeneralMatrices, order: &BandOrder, speed: f64) -> Result<Operator, SimError> {
        let one = |gm: &GeneralMatrices| -> Result<Operator, SimError> {
            let pencil = Pencil::general(gm, order.clone());
            let mass = mass_factor(&gm.m, &pencil)?;
            Ok(Operator {
                pencil,
                speed,
                mass,
                left: None,
            })
        };
        let mut op = one(gm)?;
        op.left = Some(Box::new(one(&gm.transposed())?));
        Ok(op)
    }

    pub fn len(&self) -> usize {
        self.pencil.len()
    }

    /// `x` (DOF order) in band order.
    pub fn to_band(&self, x: &[c64]) -> Vec<c64> {
        (0..x.len()).map(|p| x[self.pencil.dof(p)]).collect()
    }

    /// `x` (band order) in DOF order.
    pub fn to_dofs(&self, x: &[c64]) -> Vec<c64> {
        (0..x.len()).map(|i| x[self.pencil.position(i)]).collect()
    }

    /// M x, D x, K x in band order from x in band order (one pass over the band).
    pub fn products_band(&self, x: &[c64], scratch: &mut Vec<c64>) -> Products {
        self.pencil.products(x, scratch);
        let n = x.len();
        let terms = self.pencil.terms();
        let powers: Vec<[c64; 3]> = terms.iter().map(|t| t.powers(self.speed)).collect();
        let mut out = Products {
            m: vec![ZERO; n],
            d: vec![ZERO; n],
            k: vec![ZERO; n],
        };
        for i in 0..n {
            for (t, p) in powers.iter().enumerate() {
                let v = scratch[i * terms.len() + t];
                out.m[i] += p[0] * v;
                out.d[i] += p[1] * v;
                out.k[i] += p[2] * v;
            }
        }
        out
    }

    /// M x, D x, K x in DOF order.
    pub fn products(&self, x: &[c64]) -> Products {
        let mut scratch = Vec::new();
        let p = self.products_band(&self.to_band(x), &mut scratch);
        Products {
            m: self.to_dofs(&p.m),
            d: self.to_dofs(&p.d),
            k: self.to_dofs(&p.k),
        }
    }

    /// M⁻¹ b in place, band order.
    pub fn mass_solve_band(&self, b: &mut [c64]) {
        self.mass.solve_in_place(b);
    }

    /// M⁻¹ f in DOF order.
    pub fn mass_solve(&self, f: &[c64]) -> Vec<c64> {
        let mut b = self.to_band(f);
        self.mass.solve_in_place(&mut b);
        self.to_dofs(&b)
    }

    /// P(s)⁻¹ f in DOF order, or `None` where P(s) is singular.
    pub fn solve_at(&self, s: c64, f: &[c64]) -> Option<Vec<c64>> {
        let mut lu = self.pencil.workspace();
        self.pencil.factor(s, self.speed, &mut lu).ok()?;
        let mut b = self.to_band(f);
        lu.solve_in_place(&mut b);
        b.iter()
            .all(|x| x.re.is_finite() && x.im.is_finite())
            .then(|| self.to_dofs(&b))
    }
}

/// M in the pencil's band order, factored. M is symmetric positive definite, so the band LU
/// needs no pivoting in exact arithmetic; a zero or negative-definite M is refused as the dense
/// Cholesky refused it. Reads the assembled M (the only read outside `Pencil::new`).
fn mass_factor(m: &Matrix, pencil: &Pencil) -> Result<BandLu, SimError> {
    let n = m.nrows();
    let refused = SimError::Eigen(EigenError::MassNotPositiveDefinite);
    let mut width = 0;
    for (i, j, v) in m.entries() {
        if v != 0.0 {
            width = width.max(pencil.position(i).abs_diff(pencil.position(j)));
        }
    }
    if (0..n).any(|j| m.get(j, j).is_nan() || m.get(j, j) <= 0.0) {
        return Err(refused);
    }
    let mut lu = BandLu::new(n, width, width);
    for pj in 0..n {
        let column = lu.column_mut(pj);
        column.fill(ZERO);
        let (columns, values) = m.row(pencil.dof(pj)); // M is symmetric: row j is column j
        for (&i, &v) in columns.iter().zip(values) {
            let pi = pencil.position(i);
            if pi.abs_diff(pj) <= width {
                column[pi + width - pj] = c64::new(v, 0.0);
            }
        }
    }
    lu.factor().map_err(|_| refused.clone())?;
    Ok(lu)
}
