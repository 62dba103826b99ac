//! LU factorisation with partial pivoting of a complex band matrix (LAPACK's `zgbtf2`/`zgbtrs`
//! layout and algorithm), so that a rotor's dynamic stiffness — banded in node order, with a
//! half-bandwidth of three for shaft elements — is factored in O(n·kl·(kl + ku)) rather than
//! O(n³).
//!
//! Why pivoting: the dynamic stiffness K − ω²M + jωD is complex symmetric, not Hermitian, and is
//! indefinite above the first resonance, so an LDLᵀ without pivoting can be unstable. Row
//! interchanges widen the upper band from ku to kl + ku; the storage has room for that fill.
//!
//! Storage: column-major, `ldab = 2kl + ku + 1` rows per column; A(i, j) is at row
//! `kl + ku + i − j` of column j. The first kl rows of each column are the fill space.

use faer::c64;

/// A square complex band matrix, factored in place.
pub struct BandLu {
    n: usize,
    kl: usize,
    ku: usize,
    ab: Vec<c64>,
    pivots: Vec<usize>,
    /// 1/U(j, j): the solves multiply rather than divide.
    inverse_diagonal: Vec<c64>,
    /// Each column's zero-pivot floor (`factor_with_threshold`), kept so that a factorisation
    /// allocates nothing: the sweeps factor thousands of times.
    floors: Vec<f64>,
    /// The last column U's row j reaches (non-decreasing in j): j + ku, more after a row
    /// interchange (up to j + kl + ku). Nothing further right is ever written, so the back
    /// substitution skips those zeros.
    reach: Vec<usize>,
}

/// A zero pivot: the matrix is singular (to the last bit).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Singular;

impl BandLu {
    /// A zero n × n matrix with kl sub- and ku superdiagonals.
    pub fn new(n: usize, kl: usize, ku: usize) -> BandLu {
        BandLu {
            n,
            kl,
            ku,
            ab: vec![c64::new(0.0, 0.0); (2 * kl + ku + 1) * n],
            pivots: vec![0; n],
            inverse_diagonal: vec![c64::new(0.0, 0.0); n],
            floors: vec![0.0; n],
            reach: (0..n).map(|j| (j + kl + ku).min(n.saturating_sub(1))).collect(),
        }
    }

    pub fn len(&self) -> usize {
        self.n
    }

    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    fn ldab(&self) -> usize {
        2 * self.kl + self.ku + 1
    }

    /// Index of A(i, j) in `ab` (|i − j| within the band after fill).
    fn at(&self, i: usize, j: usize) -> usize {
        (self.kl + self.ku + i - j) + j * self.ldab()
    }

    /// Column j's band before factorisation, `kl + ku + 1` entries: A(i, j) at `ku + i − j`
    /// (entries outside the matrix are ignored). Write all of it before each `factor`.
    pub fn column_mut(&mut self, j: usize) -> &mut [c64] {
        let (start, len) = (self.kl + j * self.ldab(), self.kl + self.ku + 1);
        &mut self.ab[start..start + len]
    }

    /// Factor in place, P A = L U (`zgbtf2`): at column j the largest entry of the column on or
    /// below the diagonal is swapped up, the multipliers are stored below the diagonal and the
    /// trailing band updated. `Singular` at an exactly zero pivot.
    pub fn factor(&mut self) -> Result<(), Singular> {
        self.factor_with_threshold(0.0)
    }

    /// `factor`, `Singular` also where a pivot is numerically zero: |U(j, j)| ≤ `relative` ×
    /// the largest entry of column j before factoring (both measured as |Re| + |Im|). A matrix
    /// singular in exact arithmetic leaves, in floating point, a pivot of rounding size — about
    /// ε times the entries that cancelled into it — not an exact zero; `relative` a small
    /// multiple of ε (times the growth along the band) tells the two apart. 0: exact zeros only.
    pub fn factor_with_threshold(&mut self, relative: f64) -> Result<(), Singular> {
        self.factor_impl(relative, false).map(|_| ())
    }

    /// The number of numerically zero pivots (as `factor_with_threshold` judges them), each
    /// replaced by the threshold so that the elimination goes on: for a matrix of small nullity d
    /// the count is d, and a solve with the result amplifies the null space (one step of inverse
    /// iteration gives a null vector). `relative` > 0.
    pub fn factor_counting(&mut self, relative: f64) -> usize {
        self.factor_impl(relative, true).unwrap_or(0)
    }

    fn factor_impl(&mut self, relative: f64, replace: bool) -> Result<usize, Singular> {
        let mut small = 0;
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        let ldab = self.ldab();
        let cabs1 = |z: &c64| z.re.abs() + z.im.abs();
        // One pass: clear the fill rows, and take each column's floor from the rest.
        for (column, floor) in self.ab.chunks_exact_mut(ldab).zip(&mut self.floors) {
            let (fill, band) = column.split_at_mut(kl);
            fill.fill(c64::new(0.0, 0.0));
            if relative > 0.0 {
                *floor = relative * band.iter().map(cabs1).fold(0.0, f64::max);
            }
        }
        // The last column the row interchanges so far have filled into.
        let mut filled = 0;
        for j in 0..n {
            let below = kl.min(n - 1 - j);
            let diag = self.at(j, j);
            let p = first_largest(&self.ab[diag..=diag + below]);
            self.pivots[j] = j + p;
            let pivot = self.ab[diag + p];
            if pivot == c64::new(0.0, 0.0) || (relative > 0.0 && cabs1(&pivot) <= self.floors[j]) {
                if !replace {
                    return Err(Singular);
                }
                small += 1;
                let floor = self.floors[j].max(f64::MIN_POSITIVE);
                self.ab[diag + p] = if pivot == c64::new(0.0, 0.0) {
                    c64::new(floor, 0.0)
                } else {
                    pivot * (floor / cabs1(&pivot))
                };
            }
            filled = filled.max((j + ku + p).min(n - 1));
            self.reach[j] = filled;
            if p != 0 {
                for c in j..=filled {
                    let (a, b) = (self.at(j, c), self.at(j + p, c));
                    self.ab.swap(a, b);
                }
            }
            let inverse = c64::new(1.0, 0.0) / self.ab[diag];
            self.inverse_diagonal[j] = inverse;
            for x in &mut self.ab[diag + 1..=diag + below] {
                *x *= inverse;
            }
            // Column j (the multipliers) lies before the columns it updates.
            let (head, tail) = self.ab.split_at_mut((j + 1) * ldab);
            let multipliers = &head[diag + 1..=diag + below];
            for c in j + 1..=filled {
                let top = (kl + ku + j + c * ldab) - c - (j + 1) * ldab;
                let u = tail[top];
                if u == c64::new(0.0, 0.0) {
                    continue;
                }
                for (x, &l) in tail[top + 1..=top + below].iter_mut().zip(multipliers) {
                    *x -= l * u;
                }
            }
        }
        Ok(small)
    }

    /// arg det A ∈ (−π, π] after `factor`: Σ_j arg U(j, j), plus π for each row interchange
    /// (det P = ±1). For counting the zeros of det P(λ) inside a contour by the argument
    /// principle (`numerics::slicing`).
    pub fn determinant_arg(&self) -> f64 {
        let swaps = (0..self.n).filter(|&j| self.pivots[j] != j).count();
        let angle =
            std::f64::consts::PI * (swaps % 2) as f64 - self.inverse_diagonal.iter().map(|d| d.arg()).sum::<f64>();
        c64::from_polar(1.0, angle).arg()
    }

    /// Solve A x = b in place after `factor` (`zgbtrs`): the interchanges and L column by column,
    /// then the upper band (at most kl + ku wide) backwards.
    pub fn solve_in_place(&self, b: &mut [c64]) {
        let (n, kl) = (self.n, self.kl);
        for j in 0..n {
            let p = self.pivots[j];
            if p != j {
                b.swap(j, p);
            }
            let diag = self.at(j, j);
            let below = kl.min(n - 1 - j);
            let (bj, rest) = b[j..].split_first_mut().expect("j < n");
            for (x, &l) in rest[..below].iter_mut().zip(&self.ab[diag + 1..=diag + below]) {
                *x -= l * *bj;
            }
        }
        // The first row whose U reaches column j: non-increasing as j decreases.
        let mut top = n;
        for j in (0..n).rev() {
            while top > 0 && self.reach[top - 1] >= j {
                top -= 1;
            }
            let diag = self.at(j, j);
            b[j] *= self.inverse_diagonal[j];
            let bj = b[j];
            for (x, &u) in b[top..j].iter_mut().zip(&self.ab[diag - (j - top)..diag]) {
                *x -= u * bj;
            }
        }
    }
}

/// The index of the first entry of largest |Re z| + |Im z| (LAPACK's `izamax`).
fn first_largest(column: &[c64]) -> usize {
    let cabs1 = |z: &c64| z.re.abs() + z.im.abs();
    let mut best = 0;
    for (i, z) in column.iter().enumerate().skip(1) {
        if cabs1(z) > cabs1(&column[best]) {
            best = i;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use faer::linalg::solvers::Solve;
    use faer::Mat;

    use super::*;

    /// A deterministic pseudo-random number in [−1, 1) (a linear congruential generator).
    fn next(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// A random n × n complex matrix with kl sub- and ku superdiagonals, dense, and its band LU.
    fn random(n: usize, kl: usize, ku: usize, seed: u64) -> (Mat<c64>, BandLu) {
        let mut state = seed;
        let a = Mat::from_fn(n, n, |i, j| {
            let (re, im) = (next(&mut state), next(&mut state));
            if i <= j + kl && j <= i + ku {
                c64::new(re, im)
            } else {
                c64::new(0.0, 0.0)
            }
        });
        let mut lu = BandLu::new(n, kl, ku);
        for j in 0..n {
            let column = lu.column_mut(j);
            for (slot, x) in column.iter_mut().enumerate() {
                let i = (j + slot).checked_sub(ku);
                *x = match i {
                    Some(i) if i < n => a[(i, j)],
                    _ => c64::new(0.0, 0.0),
                };
            }
        }
        (a, lu)
    }

    /// Goal: the band LU solves as the dense faer LU with partial pivoting does. Compared on
    /// random complex band matrices (tridiagonal, the shaft's kl = ku = 3, unequal bands, a full
    /// band, and 1 × 1), with a right-hand side of ones: the solutions agree to 1e-10 relative
    /// (both are backward stable; these random matrices are well enough conditioned that the
    /// forward errors are far below that).
    #[test]
    fn band_lu_matches_dense_lu() {
        for (n, kl, ku, seed) in [
            (12, 1, 1, 1),
            (40, 3, 3, 2),
            (31, 2, 5, 3),
            (17, 6, 1, 4),
            (9, 8, 8, 5),
            (1, 0, 0, 6),
        ] {
            let (a, mut lu) = random(n, kl, ku, seed);
            lu.factor().expect("nonsingular");
            let mut x = vec![c64::new(1.0, 0.0); n];
            lu.solve_in_place(&mut x);
            let dense = a.partial_piv_lu().solve(Mat::from_fn(n, 1, |_, _| c64::new(1.0, 0.0)));
            let norm = (0..n).map(|i| dense[(i, 0)].norm()).fold(0.0, f64::max);
            let error = (0..n).map(|i| (x[i] - dense[(i, 0)]).norm()).fold(0.0, f64::max);
            assert!(
                error <= 1e-10 * norm,
                "n = {n}, kl = {kl}, ku = {ku}: {error:e} of {norm:e}"
            );
        }
    }

    /// Goal: row interchanges happen and are right. With a zero diagonal the first column must
    /// pivot; A x reproduces b to 1e-12 relative.
    #[test]
    fn band_lu_pivots_past_a_zero_diagonal() {
        let n = 8;
        let (mut a, _) = random(n, 1, 1, 7);
        for i in 0..n {
            a[(i, i)] = c64::new(0.0, 0.0);
        }
        let mut lu = BandLu::new(n, 1, 1);
        for j in 0..n {
            let column = lu.column_mut(j);
            for (slot, x) in column.iter_mut().enumerate() {
                *x = match (j + slot).checked_sub(1) {
                    Some(i) if i < n => a[(i, j)],
                    _ => c64::new(0.0, 0.0),
                };
            }
        }
        lu.factor().expect("nonsingular");
        assert_eq!(lu.pivots[0], 1);
        let b: Vec<c64> = (0..n).map(|i| c64::new(i as f64 + 1.0, -(i as f64))).collect();
        let mut x = b.clone();
        lu.solve_in_place(&mut x);
        for (i, bi) in b.iter().enumerate() {
            let ax: c64 = (0..n).map(|j| a[(i, j)] * x[j]).sum();
            assert!((ax - bi).norm() <= 1e-12 * bi.norm().max(1.0), "row {i}");
        }
    }

    /// Goal: a singular matrix is reported, not returned as infinities.
    #[test]
    fn band_lu_reports_a_zero_pivot() {
        let mut lu = BandLu::new(3, 1, 1);
        for j in 0..3 {
            lu.column_mut(j).fill(c64::new(0.0, 0.0));
        }
        assert_eq!(lu.factor(), Err(Singular));
    }
}
