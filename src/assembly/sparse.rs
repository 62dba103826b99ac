//! The storage of the global matrices: compressed sparse rows (CSR) of a real square matrix,
//! each row's column indices ascending. A rotor's matrices have a handful of entries per row
//! (a shaft DOF couples to the six DOFs of its two elements; a flexible disk's plate DOFs to
//! their plate and node), so CSR holds them in O(nnz) where the dense n × n would need 8n²
//! bytes: 3.2 GB per matrix at 10,000 shaft elements. Reference: Y. Saad, *Iterative Methods
//! for Sparse Linear Systems*, 2nd ed., SIAM 2003, §3.4 (the CSR format).
//!
//! The stored entries are a structural pattern: an entry may be stored and still be zero (a
//! flexible disk's C, a bearing-free node's K0 coupling), so readers that need the numerical
//! pattern (the band order) test the value. Lookups outside the pattern read 0.
//!
//! Bit-for-bit reproducibility: [`SparseMatrix::add_at`] adds the contributions to each entry
//! in the order given, starting from 0.0, exactly as the dense scatter `A[(i, j)] += a` did, and
//! [`SparseMatrix::zip`] applies its operation to the two matrices' entries (0.0 outside a
//! pattern) as the dense element-wise expression did; so every assembled number is the same.

use std::ops::{Add, Index, Mul};

use faer::Mat;

/// A square real matrix in CSR storage.
#[derive(Clone, Debug, PartialEq)]
pub struct SparseMatrix {
    n: usize,
    /// Row i's entries are `columns[starts[i]..starts[i + 1]]` (ascending) and the same range of
    /// `values`.
    starts: Vec<usize>,
    columns: Vec<usize>,
    values: Vec<f64>,
}

/// What a lookup outside the pattern reads.
static ZERO: f64 = 0.0;

impl SparseMatrix {
    /// The n × n zero matrix (no stored entries).
    pub fn zeros(n: usize) -> SparseMatrix {
        SparseMatrix {
            n,
            starts: vec![0; n + 1],
            columns: Vec::new(),
            values: Vec::new(),
        }
    }

    /// The n × n matrix of the given pattern (row lists of ascending, distinct column indices),
    /// with every stored entry 0.
    pub fn with_pattern(rows: &[Vec<usize>]) -> SparseMatrix {
        let n = rows.len();
        let mut starts = Vec::with_capacity(n + 1);
        starts.push(0);
        let mut columns = Vec::with_capacity(rows.iter().map(Vec::len).sum());
        for row in rows {
            debug_assert!(row.windows(2).all(|w| w[0] < w[1]) && row.iter().all(|&j| j < n));
            columns.extend_from_slice(row);
            starts.push(columns.len());
        }
        let values = vec![0.0; columns.len()];
        SparseMatrix {
            n,
            starts,
            columns,
            values,
        }
    }

    /// Add `a` to the entry stored at `slot` (from [`SparseMatrix::slot`]): the scatter of
    /// assembly, whose contributions to an entry are summed in call order, from 0.0.
    pub fn add_at(&mut self, slot: usize, a: f64) {
        self.values[slot] += a;
    }

    /// The dense matrix's entries that are not zero (for small dense results brought back, e.g.
    /// a reduced basis's projected matrices).
    pub fn from_dense(a: &Mat<f64>) -> SparseMatrix {
        let n = a.nrows();
        let mut out = SparseMatrix::zeros(n);
        for i in 0..n {
            for j in 0..a.ncols() {
                if a[(i, j)] != 0.0 {
                    out.columns.push(j);
                    out.values.push(a[(i, j)]);
                }
            }
            out.starts[i + 1] = out.columns.len();
        }
        out
    }

    pub fn nrows(&self) -> usize {
        self.n
    }

    pub fn ncols(&self) -> usize {
        self.n
    }

    /// The number of stored entries.
    pub fn stored(&self) -> usize {
        self.values.len()
    }

    /// Where entry (i, j) is stored, if it is.
    pub fn slot(&self, i: usize, j: usize) -> Option<usize> {
        let range = self.starts[i]..self.starts[i + 1];
        let offset = self.columns[range.clone()].binary_search(&j).ok()?;
        Some(range.start + offset)
    }

    /// Entry (i, j); 0 outside the pattern. O(log of the row's entries).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.slot(i, j).map_or(0.0, |k| self.values[k])
    }

    /// Row i: its column indices (ascending) and values.
    pub fn row(&self, i: usize) -> (&[usize], &[f64]) {
        let range = self.starts[i]..self.starts[i + 1];
        (&self.columns[range.clone()], &self.values[range])
    }

    /// The stored entries (i, j, value), row by row, columns ascending: a deterministic order.
    pub fn entries(&self) -> impl Iterator<Item = (usize, usize, f64)> + '_ {
        (0..self.n).flat_map(move |i| {
            let (columns, values) = self.row(i);
            columns.iter().zip(values).map(move |(&j, &v)| (i, j, v))
        })
    }

    /// max |a_ij| (0 for the zero matrix).
    pub fn norm_max(&self) -> f64 {
        self.values.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// The dense copy, for the small-model dense paths (eigensolvers, state matrices): 8n² bytes.
    pub fn to_dense(&self) -> Mat<f64> {
        let mut out = Mat::zeros(self.n, self.n);
        for (i, j, v) in self.entries() {
            out[(i, j)] = v;
        }
        out
    }

    /// y = A x, for real or complex x.
    pub fn mul_vec<T>(&self, x: &[T]) -> Vec<T>
    where
        T: Copy + Default + Add<Output = T> + Mul<f64, Output = T>,
    {
        (0..self.n)
            .map(|i| {
                let (columns, values) = self.row(i);
                columns
                    .iter()
                    .zip(values)
                    .fold(T::default(), |s, (&j, &v)| s + x[j] * v)
            })
            .collect()
    }

    /// The element-wise f(a_ij, b_ij) on the union of the two patterns (an entry outside a
    /// pattern reads 0.0), for the frame transforms' linear combinations such as 2M − G_f;
    /// f(0, 0) must be 0, as it is for the sums and differences it is used for.
    pub fn zip(&self, b: &SparseMatrix, f: impl Fn(f64, f64) -> f64) -> SparseMatrix {
        assert_eq!(self.n, b.n, "element-wise operation on matrices of different sizes");
        let mut out = SparseMatrix::zeros(self.n);
        out.columns.reserve(self.stored().max(b.stored()));
        out.values.reserve(self.stored().max(b.stored()));
        for i in 0..self.n {
            let ((ca, va), (cb, vb)) = (self.row(i), b.row(i));
            let (mut p, mut q) = (0, 0);
            while p < ca.len() || q < cb.len() {
                let ja = ca.get(p).copied().unwrap_or(usize::MAX);
                let jb = cb.get(q).copied().unwrap_or(usize::MAX);
                let j = ja.min(jb);
                let x = if ja == j { va[p] } else { 0.0 };
                let y = if jb == j { vb[q] } else { 0.0 };
                p += usize::from(ja == j);
                q += usize::from(jb == j);
                out.columns.push(j);
                out.values.push(f(x, y));
            }
            out.starts[i + 1] = out.columns.len();
        }
        out
    }

    /// Aᵀ (the pattern transposed).
    pub fn transposed(&self) -> SparseMatrix {
        let mut rows: Vec<Vec<usize>> = vec![Vec::new(); self.n];
        for (i, j, _) in self.entries() {
            rows[j].push(i);
        }
        let mut out = SparseMatrix::with_pattern(&rows);
        for (i, j, v) in self.entries() {
            let slot = out.slot(j, i).expect("the transposed pattern holds every entry");
            out.add_at(slot, v);
        }
        out
    }

    /// −A, entry by entry (the pattern kept).
    pub fn negated(&self) -> SparseMatrix {
        SparseMatrix {
            values: self.values.iter().map(|v| -v).collect(),
            ..self.clone()
        }
    }
}

impl Index<(usize, usize)> for SparseMatrix {
    type Output = f64;

    /// Entry (i, j) (`get`), by reference; 0 outside the pattern.
    fn index(&self, (i, j): (usize, usize)) -> &f64 {
        assert!(
            i < self.n && j < self.n,
            "index ({i}, {j}) outside a {0} × {0} matrix",
            self.n
        );
        self.slot(i, j).map_or(&ZERO, |k| &self.values[k])
    }
}
