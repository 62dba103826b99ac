//! The two frames of the paper's Eq. (7): the matrices of M q̈ + (C + jΩG) q̇ + (K0 + jΩK1 + Ω²K2) q
//! in the rotating frame (7a) and in the fixed frame (7b), and the first-order state matrix at a
//! spin speed.

use faer::c64;
use faer::linalg::solvers::Solve;
use faer::{Mat, Side};

use super::system::{Matrix, System};

pub use crate::model::Frame;

/// M q̈ + (C + jΩG) q̇ + (K0 + jΩK1 + Ω²K2) q = … in one frame (real symmetric matrices).
#[derive(Clone, Debug)]
pub struct FrameMatrices {
    pub frame: Frame,
    pub m: Matrix,
    pub c: Matrix,
    pub g: Matrix,
    pub k0: Matrix,
    pub k1: Matrix,
    pub k2: Matrix,
}

impl System {
    /// The matrices in `frame`. Rotating (7a): G = 2M − G_f, K1 = C, K2 = K_c − M + G_f. Fixed
    /// (7b), written in the same template: G − 2M = −G_f, K1 − C = 0, K2 − M + G = K_c.
    pub fn in_frame(&self, frame: Frame) -> FrameMatrices {
        let (m, c, gf, k0, kc) = (&self.m, &self.c, &self.g, &self.k0, &self.kc);
        match frame {
            Frame::Rotating => FrameMatrices {
                frame,
                m: m.clone(),
                c: c.clone(),
                g: m.zip(gf, |m, gf| m * 2.0 - gf),
                k0: k0.clone(),
                k1: c.clone(),
                k2: kc.zip(m, |kc, m| kc - m).zip(gf, |a, gf| a + gf),
            },
            Frame::Fixed => FrameMatrices {
                frame,
                m: m.clone(),
                c: c.clone(),
                g: gf.negated(),
                k0: k0.clone(),
                k1: Matrix::zeros(self.len()),
                k2: kc.clone(),
            },
        }
    }
}

/// Why a state matrix could not be formed.
#[derive(Clone, Debug, PartialEq)]
pub enum StateError {
    /// M is not positive definite: some DOF carries no mass.
    MassNotPositiveDefinite,
}

impl FrameMatrices {
    pub fn len(&self) -> usize {
        self.m.nrows()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Damping D(Ω) = C + jΩG and stiffness K(Ω) = K0 + jΩK1 + Ω²K2, dense (for the dense
    /// eigensolvers and the state matrix).
    pub fn at_speed(&self, omega: f64) -> (Mat<c64>, Mat<c64>) {
        let n = self.len();
        let [c, g, k0, k1, k2] = [&self.c, &self.g, &self.k0, &self.k1, &self.k2].map(Matrix::to_dense);
        let d = Mat::from_fn(n, n, |i, j| c64::new(c[(i, j)], omega * g[(i, j)]));
        let k = Mat::from_fn(n, n, |i, j| {
            c64::new(k0[(i, j)] + omega * omega * k2[(i, j)], omega * k1[(i, j)])
        });
        (d, k)
    }

    /// The first-order state matrix A at spin speed Ω, ẋ = A x with x = [q; q̇]:
    /// A = [[0, I], [−M⁻¹K(Ω), −M⁻¹D(Ω)]], dense: (2n)² complex entries.
    pub fn state_matrix(&self, omega: f64) -> Result<Mat<c64>, StateError> {
        let n = self.len();
        let llt = self
            .m
            .to_dense()
            .llt(Side::Lower)
            .map_err(|_| StateError::MassNotPositiveDefinite)?;
        let (d, k) = self.at_speed(omega);
        let solve = |x: &Mat<c64>| -> Mat<c64> {
            let re = llt.solve(Mat::from_fn(n, n, |i, j| x[(i, j)].re));
            let im = llt.solve(Mat::from_fn(n, n, |i, j| x[(i, j)].im));
            Mat::from_fn(n, n, |i, j| c64::new(re[(i, j)], im[(i, j)]))
        };
        let (mk, md) = (solve(&k), solve(&d));
        Ok(Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
            (true, true) => c64::new(0.0, 0.0),
            (true, false) => c64::new(if j - n == i { 1.0 } else { 0.0 }, 0.0),
            (false, true) => -mk[(i - n, j)],
            (false, false) => -md[(i - n, j - n)],
        }))
    }
}
