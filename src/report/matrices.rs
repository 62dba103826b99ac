//! `rotor matrices` output: the six matrices of one frame with their DOF labels.
//!
//! Text: a header per matrix (name, frame, size, SI units), then either the full matrix (small
//! systems) or its non-zero entries as `row col value` triplets, each value in scientific notation
//! to 6 significant figures, `-0` as `0`, entries below 1e-12 × the matrix's largest as `0`, so
//! the text is the same on every machine. JSON: the documented machine interface, full precision:
//! `{"frame", "dofs": [{"index", "node", "kind", …}], "M": {"re": [[…]], "im": [[…]]}, …}`, each
//! matrix dense up to `DENSE_JSON_UP_TO` DOFs and as `{"size", "entries": [[row, col, re, im], …]}`
//! beyond. Both forms read the sparse matrices' entries only, so a model of thousands of DOFs
//! prints in O(nnz), never O(n²).

use std::fmt::Write;

use serde::Serialize;

use crate::assembly::{Dof, Frame, FrameMatrices, Matrix};

/// Systems up to this many DOFs print as full matrices; larger ones as triplets.
const FULL_UP_TO: usize = 12;
/// Systems up to this many DOFs give dense JSON arrays (≤ 2 × 200² numbers a matrix, ~1 MB);
/// larger ones their non-zero entries.
const DENSE_JSON_UP_TO: usize = 200;

/// The six matrices in the order of Eq. (7) with their names.
pub fn named(fm: &FrameMatrices) -> [(&'static str, &Matrix); 6] {
    [
        ("M", &fm.m),
        ("C", &fm.c),
        ("G", &fm.g),
        ("K0", &fm.k0),
        ("K1", &fm.k1),
        ("K2", &fm.k2),
    ]
}

fn frame_word(frame: Frame) -> &'static str {
    match frame {
        Frame::Rotating => "rotating",
        Frame::Fixed => "fixed",
    }
}

/// `x` in scientific notation to 6 significant figures; `0` for zero and for |x| < `tiny`.
pub fn sci(x: f64, tiny: f64) -> String {
    if x == 0.0 || x.abs() < tiny {
        return "0".to_string();
    }
    format!("{x:.5e}")
}

pub fn text(rotor: &str, dofs: &[Dof], fm: &FrameMatrices) -> String {
    let mut out = String::new();
    let n = dofs.len();
    let _ = writeln!(out, "rotor {rotor}, {} frame, {n} complex DOFs", frame_word(fm.frame));
    let _ = writeln!(
        out,
        "M q'' + (C + jW G) q' + (K0 + jW K1 + W^2 K2) q = F   (SI: m, rad, kg, s; W = spin speed)"
    );
    let _ = writeln!(out, "\nDOFs:");
    for d in dofs {
        let _ = writeln!(out, "  {:>3}  {}", d.index, d.label);
    }
    for (name, m) in named(fm) {
        let max = m.norm_max();
        let tiny = 1e-12 * max;
        let _ = writeln!(out, "\n{name} ({n}x{n}, {} frame)", frame_word(fm.frame));
        if max == 0.0 {
            let _ = writeln!(out, "  all zero");
        } else if n <= FULL_UP_TO {
            for i in 0..n {
                let row: Vec<String> = (0..n).map(|j| format!("{:>12}", sci(m[(i, j)], tiny))).collect();
                let _ = writeln!(out, "  {:<14}{}", dofs[i].label, row.join(" "));
            }
        } else {
            for (i, j, x) in m.entries() {
                let v = sci(x, tiny);
                if v != "0" {
                    let _ = writeln!(out, "  {:<16} {:<16} {v}", dofs[i].label, dofs[j].label);
                }
            }
        }
    }
    out
}

/// A matrix in the JSON: dense rows for small systems, non-zero entries for large ones.
#[derive(Serialize)]
#[serde(untagged)]
enum ComplexMatrix {
    Dense {
        re: Vec<Vec<f64>>,
        im: Vec<Vec<f64>>,
    },
    /// `[row, col, re, im]` of the non-zero entries, by row then column.
    Sparse {
        size: usize,
        entries: Vec<(usize, usize, f64, f64)>,
    },
}

#[derive(Serialize)]
#[allow(non_snake_case)]
struct Json<'a> {
    rotor: &'a str,
    frame: Frame,
    dofs: &'a [Dof],
    M: ComplexMatrix,
    C: ComplexMatrix,
    G: ComplexMatrix,
    K0: ComplexMatrix,
    K1: ComplexMatrix,
    K2: ComplexMatrix,
}

fn complex(m: &Matrix) -> ComplexMatrix {
    let n = m.nrows();
    if n <= DENSE_JSON_UP_TO {
        let dense = m.to_dense();
        ComplexMatrix::Dense {
            re: (0..n).map(|i| (0..n).map(|j| dense[(i, j)]).collect()).collect(),
            im: vec![vec![0.0; n]; n],
        }
    } else {
        ComplexMatrix::Sparse {
            size: n,
            entries: m
                .entries()
                .filter(|e| e.2 != 0.0)
                .map(|(i, j, v)| (i, j, v, 0.0))
                .collect(),
        }
    }
}

pub fn json(rotor: &str, dofs: &[Dof], fm: &FrameMatrices) -> String {
    let j = Json {
        rotor,
        frame: fm.frame,
        dofs,
        M: complex(&fm.m),
        C: complex(&fm.c),
        G: complex(&fm.g),
        K0: complex(&fm.k0),
        K1: complex(&fm.k1),
        K2: complex(&fm.k2),
    };
    serde_json::to_string_pretty(&j).unwrap_or_default()
}
