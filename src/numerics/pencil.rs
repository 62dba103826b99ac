//! A frame's quadratic pencil P(λ) = λ²M + λ(C + jΩG) + K0 + jΩK1 + Ω²K2 in band storage, for
//! the analyses that factor it many times: the dynamic stiffness of the frequency response is
//! P(jω) in the fixed frame, the unbalance response's A(Ω) is P(0) in the rotating frame, and the
//! Campbell diagram's eigenvalues are the roots of det P(λ).
//!
//! The nonzero ones of the six real matrices are stored once, permuted to a `BandOrder` and cut
//! to its band (filled from their sparse entries, O(nnz + n·b)), so forming P at a point is O(n·b) and factoring it O(n·b²) (b the
//! half-bandwidth), instead of O(n²) and O(n³) dense. Vectors passed in and out are in the band
//! order: map DOFs with `position` / `dof`.

use faer::c64;

use super::banded::{BandLu, Singular};
use super::ordering::BandOrder;
use crate::assembly::{FrameMatrices, GeneralMatrices, Matrix};

/// One of the frame's six matrices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Term {
    M,
    C,
    G,
    K0,
    K1,
    K2,
    /// The imaginary part of a general system's damping (docs/theory.md §4.6: c_f, c_b of the
    /// supports), a factor jλ.
    Ci,
    /// The imaginary part of a general system's stiffness (k_f, k_b), a factor j.
    Ki,
}

impl Term {
    /// Its factor in P(λ) at Ω as a polynomial in λ: the coefficients of λ², λ and 1.
    pub fn powers(self, omega: f64) -> [c64; 3] {
        let (zero, one) = (c64::new(0.0, 0.0), c64::new(1.0, 0.0));
        let j_omega = c64::new(0.0, omega);
        match self {
            Term::M => [one, zero, zero],
            Term::C => [zero, one, zero],
            Term::G => [zero, j_omega, zero],
            Term::K0 => [zero, zero, one],
            Term::K1 => [zero, zero, j_omega],
            Term::K2 => [zero, zero, c64::new(omega * omega, 0.0)],
            Term::Ci => [zero, c64::new(0.0, 1.0), zero],
            Term::Ki => [zero, zero, c64::new(0.0, 1.0)],
        }
    }

    /// Its factor in P(λ) at Ω.
    pub fn coefficient(self, lambda: c64, omega: f64) -> c64 {
        let [a, b, c] = self.powers(omega);
        (a * lambda + b) * lambda + c
    }

    /// Its factor in P′(λ) = dP/dλ at Ω.
    pub fn derivative(self, lambda: c64, omega: f64) -> c64 {
        let [a, b, _] = self.powers(omega);
        a * lambda * 2.0 + b
    }
}

/// The most terms a pencil can have: one per `Term`.
const MAX_TERMS: usize = 8;

/// P(λ) of one frame, banded.
pub struct Pencil {
    order: BandOrder,
    /// The nonzero matrices, T of them.
    terms: Vec<Term>,
    /// Their entries interleaved: X_t(i, j) of the band order at ((2b + 1)j + b + i − j)T + t
    /// (zero outside the matrix), so that forming P and the products read one contiguous run
    /// per column.
    data: Vec<f64>,
    /// P(λ) = P(λ)ᵀ: true for a frame's real symmetric matrices; false for a general
    /// (conjugate-coupled) system, whose continuation then uses the one-sided Rayleigh
    /// functional xᴴP(ρ)x.
    symmetric: bool,
}

impl Pencil {
    pub fn new(fm: &FrameMatrices) -> Pencil {
        let all = [
            (Term::M, &fm.m),
            (Term::C, &fm.c),
            (Term::G, &fm.g),
            (Term::K0, &fm.k0),
            (Term::K1, &fm.k1),
            (Term::K2, &fm.k2),
        ];
        let order = BandOrder::of(&all.map(|(_, x)| x));
        Pencil::from_terms(&all, order, true)
    }

    /// The pencil Σ a_t(λ, Ω) X_t of the given real matrices in `order` (whose band must hold
    /// every nonzero of them); `symmetric`: every X_t is symmetric. Zero matrices are dropped.
    /// For a general system (`assembly::GeneralSystem`), whose supports may change with speed:
    /// its order is computed once from the structural pattern and reused at every speed.
    pub fn from_terms(all: &[(Term, &Matrix)], order: BandOrder, symmetric: bool) -> Pencil {
        let nonzero: Vec<(Term, &Matrix)> = all.iter().copied().filter(|(_, x)| x.norm_max() != 0.0).collect();
        let bands: Vec<Vec<f64>> = nonzero.iter().map(|(_, x)| band(x, &order)).collect();
        let data = (0..bands.first().map_or(0, Vec::len))
            .flat_map(|slot| bands.iter().map(move |b| b[slot]))
            .collect();
        Pencil {
            order,
            terms: nonzero.into_iter().map(|(t, _)| t).collect(),
            data,
            symmetric,
        }
    }

    /// A general system's pencil at one speed (`GeneralSystem::at`), in `order` (one order for
    /// every speed: `BandOrder::of(&[&system.pattern()])`). Not symmetric.
    pub fn general(gm: &GeneralMatrices, order: BandOrder) -> Pencil {
        let all = [
            (Term::M, &gm.m),
            (Term::C, &gm.c),
            (Term::Ci, &gm.ci),
            (Term::G, &gm.g),
            (Term::K0, &gm.k0),
            (Term::Ki, &gm.ki),
            (Term::K2, &gm.k2),
        ];
        Pencil::from_terms(&all, order, false)
    }

    /// P(0) alone: the terms without a factor λ (K0, K1, K2, Ki), in the same order and band,
    /// for an analysis that only ever factors P(0) (the unbalance response's A(Ω)): forming it
    /// then reads half the data, and gives the same matrix to the last bit.
    pub fn static_part(&self) -> Pencil {
        let keep: Vec<usize> = (0..self.terms.len())
            .filter(|&k| matches!(self.terms[k], Term::K0 | Term::K1 | Term::K2 | Term::Ki))
            .collect();
        let data = match self.terms.len() {
            0 => Vec::new(),
            t => self
                .data
                .chunks_exact(t)
                .flat_map(|values| keep.iter().map(move |&k| values[k]))
                .collect(),
        };
        Pencil {
            order: self.order.clone(),
            terms: keep.iter().map(|&k| self.terms[k]).collect(),
            data,
            symmetric: self.symmetric,
        }
    }

    /// Whether P(λ) = P(λ)ᵀ (see the field).
    pub fn is_symmetric(&self) -> bool {
        self.symmetric
    }

    /// Whether the pencil is a general system's (not symmetric, or with imaginary-part terms):
    /// the dense solver then reads it through `dense_at`.
    pub fn is_general(&self) -> bool {
        !self.symmetric || self.terms.iter().any(|t| matches!(t, Term::Ci | Term::Ki))
    }

    /// Dense M, D(Ω) and K(Ω) in DOF order (P(λ) = λ²M + λD + K), for the dense eigensolver on
    /// small general systems.
    pub fn dense_at(&self, omega: f64) -> (faer::Mat<f64>, faer::Mat<c64>, faer::Mat<c64>) {
        let n = self.len();
        let zero = c64::new(0.0, 0.0);
        let (mut d, mut k) = (
            faer::Mat::from_fn(n, n, |_, _| zero),
            faer::Mat::from_fn(n, n, |_, _| zero),
        );
        let mut m = faer::Mat::zeros(n, n);
        for &term in &self.terms {
            let x = self.dense(term).to_dense();
            let [a, b, c] = term.powers(omega);
            for j in 0..n {
                for i in 0..n {
                    let v = x[(i, j)];
                    if v != 0.0 {
                        m[(i, j)] += a.re * v;
                        d[(i, j)] += b * v;
                        k[(i, j)] += c * v;
                    }
                }
            }
        }
        (m, d, k)
    }

    pub fn len(&self) -> usize {
        self.order.order.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The band position of DOF `dof`.
    pub fn position(&self, dof: usize) -> usize {
        self.order.position[dof]
    }

    /// The DOF at band position `p`.
    pub fn dof(&self, p: usize) -> usize {
        self.order.order[p]
    }

    /// The frame's nonzero matrices, in the order of `products`.
    pub fn terms(&self) -> &[Term] {
        &self.terms
    }

    /// A workspace for `factor`.
    pub fn workspace(&self) -> BandLu {
        let b = self.order.bandwidth;
        BandLu::new(self.len(), b, b)
    }

    /// P(λ) at spin speed Ω, factored into `lu` (from `workspace`).
    pub fn factor(&self, lambda: c64, omega: f64, lu: &mut BandLu) -> Result<(), Singular> {
        self.fill(lambda, omega, lu);
        lu.factor()
    }

    /// `factor`, `Singular` also at a numerically zero pivot (`BandLu::factor_with_threshold`).
    pub fn factor_with_threshold(
        &self,
        lambda: c64,
        omega: f64,
        lu: &mut BandLu,
        relative: f64,
    ) -> Result<(), Singular> {
        self.fill(lambda, omega, lu);
        lu.factor_with_threshold(relative)
    }

    /// P(λ) at Ω factored into `lu`, numerically zero pivots counted and replaced
    /// (`BandLu::factor_counting`).
    pub fn factor_counting(&self, lambda: c64, omega: f64, lu: &mut BandLu, relative: f64) -> usize {
        self.fill(lambda, omega, lu);
        lu.factor_counting(relative)
    }

    /// P(λ) at Ω written into `lu`'s band.
    fn fill(&self, lambda: c64, omega: f64, lu: &mut BandLu) {
        // The terms whose factor is not zero at (λ, Ω): at λ = 0 (the unbalance response's A(Ω))
        // M, C and G drop out, halving the work of forming P.
        let mut active = [(0, c64::new(0.0, 0.0)); MAX_TERMS];
        let mut count = 0;
        for (k, x) in self.terms.iter().enumerate() {
            let a = x.coefficient(lambda, omega);
            if a != c64::new(0.0, 0.0) {
                active[count] = (k, a);
                count += 1;
            }
        }
        // A fixed count per call, so that the sum over the terms is unrolled: forming P is a
        // quarter of a sweep's time.
        match count {
            0 => self.fill_with::<0>(&active, lu),
            1 => self.fill_with::<1>(&active, lu),
            2 => self.fill_with::<2>(&active, lu),
            3 => self.fill_with::<3>(&active, lu),
            4 => self.fill_with::<4>(&active, lu),
            5 => self.fill_with::<5>(&active, lu),
            6 => self.fill_with::<6>(&active, lu),
            7 => self.fill_with::<7>(&active, lu),
            _ => self.fill_with::<MAX_TERMS>(&active, lu),
        }
    }

    /// `fill` with the first `A` of `active` (term, coefficient): each entry the sum over them
    /// in term order, from zero.
    fn fill_with<const A: usize>(&self, active: &[(usize, c64); MAX_TERMS], lu: &mut BandLu) {
        let t = self.terms.len();
        let width = 2 * self.order.bandwidth + 1;
        let active: [(usize, c64); A] = std::array::from_fn(|k| active[k]);
        for j in 0..self.len() {
            let entries = self.data[j * width * t..(j + 1) * width * t].chunks_exact(t);
            for (slot, values) in lu.column_mut(j).iter_mut().zip(entries) {
                *slot = active
                    .iter()
                    .fold(c64::new(0.0, 0.0), |sum, &(k, a)| sum + a * values[k]);
            }
        }
    }

    /// The diagonal of `term`'s matrix, in DOF order (zeros if the frame has none).
    pub fn diagonal(&self, term: Term) -> Vec<f64> {
        let mut out = vec![0.0; self.len()];
        if let Some(t) = self.terms.iter().position(|&x| x == term) {
            let (width, count) = (2 * self.order.bandwidth + 1, self.terms.len());
            for p in 0..self.len() {
                out[self.dof(p)] = self.data[(p * width + self.order.bandwidth) * count + t];
            }
        }
        out
    }

    /// The pencil of the scaled coordinates q = S q̃, S = diag(`scale`) (DOF order): every
    /// matrix X becomes S X S. The same eigenvalues; the eigenvectors are S⁻¹ times the
    /// originals.
    pub fn scaled(&self, scale: &[f64]) -> Pencil {
        let (width, count, b) = (2 * self.order.bandwidth + 1, self.terms.len(), self.order.bandwidth);
        let n = self.len();
        let mut data = self.data.clone();
        for j in 0..n {
            for i in j.saturating_sub(b)..(j + b + 1).min(n) {
                let factor = scale[self.dof(i)] * scale[self.dof(j)];
                let slot = (j * width + b + i - j) * count;
                for v in &mut data[slot..slot + count] {
                    *v *= factor;
                }
            }
        }
        Pencil {
            order: self.order.clone(),
            terms: self.terms.clone(),
            data,
            symmetric: self.symmetric,
        }
    }

    /// The largest absolute row sum (∞-norm) of each matrix, in the order of `terms`.
    pub fn norms(&self) -> Vec<f64> {
        let (width, count) = (2 * self.order.bandwidth + 1, self.terms.len());
        let mut rows = vec![0.0f64; self.len() * count];
        for (slot, &v) in self.data.iter().enumerate() {
            let (entry, t) = (slot / count, slot % count);
            let (j, k) = (entry / width, entry % width);
            // k = b + i − j
            if let Some(i) = (j + k).checked_sub(self.order.bandwidth) {
                if i < self.len() {
                    rows[i * count + t] += v.abs();
                }
            }
        }
        (0..count)
            .map(|t| rows.iter().skip(t).step_by(count).fold(0.0, |a: f64, &b| a.max(b)))
            .collect()
    }

    /// The matrix of `term` in DOF order (zero if the frame has none), through a dense copy: for
    /// the dense eigensolver on small models.
    pub fn dense(&self, term: Term) -> Matrix {
        let n = self.len();
        let mut out = faer::Mat::zeros(n, n);
        if let Some(t) = self.terms.iter().position(|&x| x == term) {
            let (width, count, b) = (2 * self.order.bandwidth + 1, self.terms.len(), self.order.bandwidth);
            for j in 0..n {
                for i in j.saturating_sub(b)..(j + b + 1).min(n) {
                    out[(self.dof(i), self.dof(j))] = self.data[(j * width + b + i - j) * count + t];
                }
            }
        }
        Matrix::from_dense(&out)
    }

    /// X x for each of the frame's nonzero matrices X (`terms`), interleaved: (X_t x)_i at
    /// `out[i T + t]`; x and the results in band order. One pass over the band.
    pub fn products(&self, x: &[c64], out: &mut Vec<c64>) {
        let (n, t) = (self.len(), self.terms.len());
        let b = self.order.bandwidth;
        let width = 2 * b + 1;
        out.clear();
        out.resize(n * t, c64::new(0.0, 0.0));
        for (j, &xj) in x.iter().enumerate() {
            let (first, end) = (j.saturating_sub(b), (j + b + 1).min(n));
            let slots = (j * width + b + first - j) * t..(j * width + b + end - j) * t;
            for (y, &v) in out[first * t..end * t].iter_mut().zip(&self.data[slots]) {
                *y += xj * v;
            }
        }
    }

    /// Σ_t a_t X_t with one coefficient a_t per term of `terms`, as one complex band: for the
    /// many products a Krylov iteration takes with the same coefficients (e.g. C + jΩG).
    pub fn combined(&self, coefficients: &[c64]) -> CombinedBand {
        let t = self.terms.len();
        let values = self
            .data
            .chunks_exact(t)
            .map(|v| coefficients.iter().zip(v).map(|(a, &x)| a * x).sum())
            .collect();
        CombinedBand {
            bandwidth: self.order.bandwidth,
            values,
        }
    }
}

/// A complex band matrix in the pencil's layout and order (`Pencil::combined`).
pub struct CombinedBand {
    bandwidth: usize,
    /// Column j's band at (2b + 1)j + b + i − j.
    values: Vec<c64>,
}

impl CombinedBand {
    /// y += X x (band order).
    pub fn mul_add(&self, x: &[c64], y: &mut [c64]) {
        let (n, b) = (x.len(), self.bandwidth);
        let width = 2 * b + 1;
        for (j, &xj) in x.iter().enumerate() {
            let (first, end) = (j.saturating_sub(b), (j + b + 1).min(n));
            let column = &self.values[j * width + b + first - j..j * width + b + end - j];
            for (out, &v) in y[first..end].iter_mut().zip(column) {
                *out += v * xj;
            }
        }
    }
}

/// `x` permuted to `order` and cut to its band, column by column (module doc's layout), from
/// its stored entries: O(nnz + n·b). A stored entry outside the band is a stored zero (the band
/// covers every nonzero of the matrices it was ordered for).
fn band(x: &Matrix, order: &BandOrder) -> Vec<f64> {
    let n = x.nrows();
    let b = order.bandwidth;
    let width = 2 * b + 1;
    let mut out = vec![0.0; n * width];
    for (dof_i, dof_j, v) in x.entries() {
        let (i, j) = (order.position[dof_i], order.position[dof_j]);
        if i.abs_diff(j) <= b {
            out[j * width + b + i - j] = v;
        } else {
            debug_assert!(v == 0.0, "a nonzero outside the band");
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use faer::Mat;

    use super::*;
    use crate::assembly::Frame;

    /// Goal: P(λ) factored in band storage is the dense P(λ). A pencil whose matrices are
    /// tridiagonal except for two appended DOFs coupled to DOF 2 (so the band order is not the DOF
    /// order), all six matrices nonzero; solving P(λ) x = e_k at λ = −3 + 40j, Ω = 25 must
    /// give P(λ)x = e_k with the dense matrices to 1e-12 relative.
    #[test]
    fn banded_pencil_solves_the_dense_pencil() {
        let n = 9;
        let chain = |i: usize, j: usize| i < 7 && j < 7 && i.abs_diff(j) <= 1;
        let plate = |i: usize, j: usize| (i >= 7 || i == 2) && (j >= 7 || j == 2) && (i >= 7 || j >= 7);
        let pattern = |i: usize, j: usize| chain(i, j) || plate(i, j);
        let matrix = |scale: f64| {
            Mat::from_fn(n, n, |i, j| {
                if pattern(i, j) {
                    scale * (1.0 + ((i + j) % 4) as f64 + if i == j { 10.0 } else { 0.0 })
                } else {
                    0.0
                }
            })
        };
        let sparse = |scale: f64| Matrix::from_dense(&matrix(scale));
        let fm = FrameMatrices {
            frame: Frame::Fixed,
            m: sparse(1.0),
            c: sparse(0.3),
            g: sparse(0.01),
            k0: sparse(1e3),
            k1: sparse(0.2),
            k2: sparse(0.05),
        };
        let pencil = Pencil::new(&fm);
        assert!(pencil.order.bandwidth < n - 1, "reordered");
        let (lambda, omega) = (c64::new(-3.0, 40.0), 25.0);
        let dense = Mat::from_fn(n, n, |i, j| {
            let (d, k) = fm.at_speed(omega);
            lambda * lambda * fm.m[(i, j)] + lambda * d[(i, j)] + k[(i, j)]
        });
        let mut lu = pencil.workspace();
        pencil.factor(lambda, omega, &mut lu).expect("nonsingular");
        for k in 0..n {
            let mut x = vec![c64::new(0.0, 0.0); n];
            x[pencil.position(k)] = c64::new(1.0, 0.0);
            lu.solve_in_place(&mut x);
            let dofs: Vec<c64> = (0..n).map(|d| x[pencil.position(d)]).collect();
            for i in 0..n {
                let r: c64 = (0..n).map(|j| dense[(i, j)] * dofs[j]).sum();
                let want = if i == k { 1.0 } else { 0.0 };
                assert!((r - want).norm() <= 1e-12, "column {k}, row {i}: {r}");
            }
        }
        let x: Vec<c64> = (0..n).map(|p| c64::new(p as f64, 1.0)).collect();
        let mut products = Vec::new();
        pencil.products(&x, &mut products);
        let terms = pencil.terms().len();
        assert_eq!((terms, pencil.terms()[0]), (6, Term::M));
        for (p, got) in products.iter().step_by(terms).enumerate() {
            let want: f64 = (0..n).map(|q| fm.m[(pencil.dof(p), pencil.dof(q))] * q as f64).sum();
            assert!((got.re - want).abs() <= 1e-12 * want.abs().max(1.0));
        }
    }
}
