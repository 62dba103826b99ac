//! `rotor matrices` output: the six matrices of one frame with their DOF labels.
//!
//! Text: a header per matrix (name, frame, size, SI units), then either the full matrix (small
//! systems) or its non-zero entries as `row col value` triplets, each value in scientific notation
//! to 6 significant figures, `-0` as `0`, entries below 1e-12 × the matrix's largest as `0`, so
//! the text is the same on every machine. JSON: the documented machine interface, full precision:
//! `{"frame", "dofs": [{"index", "node", "kind", …}], "M": {"re": [[…]], "im": [[…]]}, …}`, each
//! matrix dense up to `DENSE_JSON_UP_TO` DOFs and as `{"size", "entries": [[row, col, re, im], …]}`
//! beyond. Both forms read the sparse matrices' entries only and are written as they are read,
//! so a model of a million DOFs prints in O(nnz) time and in memory of its own size, never O(n²)
//! and never a copy of the text.

use std::io::{self, Write};

use serde::ser::{SerializeStruct, Serializer};
use serde::Serialize;

use crate::assembly::{Dof, Frame, FrameMatrices, GeneralMatrices, Matrix};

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

/// The DOF table the text forms open with.
fn dof_list(out: &mut dyn Write, dofs: &[Dof]) -> io::Result<()> {
    writeln!(out, "\nDOFs:")?;
    for d in dofs {
        writeln!(out, "  {:>3}  {}", d.index, d.label)?;
    }
    Ok(())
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

/// Write the text form of the matrices of one frame to `out`.
pub fn write_text(out: &mut dyn Write, rotor: &str, dofs: &[Dof], fm: &FrameMatrices) -> io::Result<()> {
    let n = dofs.len();
    writeln!(out, "rotor {rotor}, {} frame, {n} complex DOFs", frame_word(fm.frame))?;
    writeln!(
        out,
        "M q'' + (C + jW G) q' + (K0 + jW K1 + W^2 K2) q = F   (SI: m, rad, kg, s; W = spin speed)"
    )?;
    dof_list(out, dofs)?;
    for (name, m) in named(fm) {
        let max = m.norm_max();
        let tiny = 1e-12 * max;
        writeln!(out, "\n{name} ({n}x{n}, {} frame)", frame_word(fm.frame))?;
        if max == 0.0 {
            writeln!(out, "  all zero")?;
        } else if n <= FULL_UP_TO {
            for i in 0..n {
                let row: Vec<String> = (0..n).map(|j| format!("{:>12}", sci(m[(i, j)], tiny))).collect();
                writeln!(out, "  {:<14}{}", dofs[i].label, row.join(" "))?;
            }
        } else {
            for (i, j, x) in m.entries() {
                let v = sci(x, tiny);
                if v != "0" {
                    writeln!(out, "  {:<16} {:<16} {v}", dofs[i].label, dofs[j].label)?;
                }
            }
        }
    }
    Ok(())
}

/// A matrix in the JSON: dense rows for small systems, non-zero entries for large ones.
#[derive(Serialize)]
#[serde(untagged)]
enum ComplexMatrix<'a> {
    Dense { re: Vec<Vec<f64>>, im: Vec<Vec<f64>> },
    Sparse(Sparse<'a>),
}

/// `{"size", "entries": [[row, col, re, im], …]}` of the non-zero entries, by row then column,
/// serialised as they are read from the matrices (no list of them is built).
struct Sparse<'a> {
    re: &'a Matrix,
    im: Option<&'a Matrix>,
}

impl Serialize for Sparse<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let entries = Entries(self);
        let mut s = serializer.serialize_struct("Sparse", 2)?;
        s.serialize_field("size", &self.re.nrows())?;
        s.serialize_field("entries", &entries)?;
        s.end()
    }
}

struct Entries<'s, 'a>(&'s Sparse<'a>);

impl Serialize for Entries<'_, '_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let Sparse { re, im } = self.0;
        let imag = |i: usize, j: usize| im.map_or(0.0, |m| m[(i, j)]);
        serializer.collect_seq(
            re.entries()
                .map(|(i, j, v)| (i, j, v, imag(i, j)))
                .filter(|e| e.2 != 0.0 || e.3 != 0.0),
        )
    }
}

#[derive(Serialize)]
#[allow(non_snake_case)]
struct Json<'a> {
    rotor: &'a str,
    frame: Frame,
    dofs: &'a [Dof],
    M: ComplexMatrix<'a>,
    C: ComplexMatrix<'a>,
    G: ComplexMatrix<'a>,
    K0: ComplexMatrix<'a>,
    K1: ComplexMatrix<'a>,
    K2: ComplexMatrix<'a>,
}

/// Write the JSON form of the matrices of one frame to `out`, with a final newline.
pub fn write_json(out: &mut dyn Write, rotor: &str, dofs: &[Dof], fm: &FrameMatrices) -> io::Result<()> {
    let real = |m| complex_pair(m, None);
    let j = Json {
        rotor,
        frame: fm.frame,
        dofs,
        M: real(&fm.m),
        C: real(&fm.c),
        G: real(&fm.g),
        K0: real(&fm.k0),
        K1: real(&fm.k1),
        K2: real(&fm.k2),
    };
    finish_json(out, &j)
}

/// Pretty JSON and a newline; a serialisation error (none is expected: every number was checked
/// finite) is reported as an I/O error.
fn finish_json(out: &mut dyn Write, value: &impl Serialize) -> io::Result<()> {
    serde_json::to_writer_pretty(&mut *out, value).map_err(io::Error::other)?;
    writeln!(out)
}

/// The general (conjugate-coupled) system's matrices at one speed in the template's names
/// (docs/theory.md §4.6): M, C + jC_i, G, K0 + jK_i, K1 = 0, K2, over the doubled DOFs (each
/// pair Z, ψ then its conjugate, then the pedestals' Z, Z̄). C and K0 are complex: the supports'
/// c_f, k_f on each Z and conjugated on Z̄, their c_b, k_b between a Z and its conjugate.
/// A general system's matrices by name: real part, and imaginary part where it has one.
pub fn general_named(gm: &GeneralMatrices) -> [(&'static str, &Matrix, Option<&Matrix>); 6] {
    let zero = None;
    [
        ("M", &gm.m, zero),
        ("C", &gm.c, Some(&gm.ci)),
        ("G", &gm.g, zero),
        ("K0", &gm.k0, Some(&gm.ki)),
        ("K1", &gm.k1, zero),
        ("K2", &gm.k2, zero),
    ]
}

/// `write_text` for a general system at spin speed `speed` [rad/s]: every matrix as the non-zero
/// entries `row col re im` (the doubled system has both parts).
pub fn write_text_general(
    out: &mut dyn Write,
    rotor: &str,
    dofs: &[Dof],
    gm: &GeneralMatrices,
    speed: f64,
) -> io::Result<()> {
    let n = dofs.len();
    writeln!(
        out,
        "rotor {rotor}, fixed frame, general system (Z and its conjugate), {n} complex DOFs, supports at {} rpm",
        crate::number::sig(speed * 60.0 / std::f64::consts::TAU, 6)
    )?;
    writeln!(
        out,
        "M q'' + (C + jW G) q' + (K0 + jW K1 + W^2 K2) q = F, q = [Z; conj(Z)] per DOF pair   (SI; C, K0 complex)"
    )?;
    dof_list(out, dofs)?;
    for (name, re, im) in general_named(gm) {
        let max = re.norm_max().max(im.map_or(0.0, Matrix::norm_max));
        let tiny = 1e-12 * max;
        writeln!(out, "\n{name} ({n}x{n}, fixed frame, general)")?;
        if max == 0.0 {
            writeln!(out, "  all zero")?;
            continue;
        }
        for (i, j, x) in re.entries() {
            let y = im.map_or(0.0, |m| m[(i, j)]);
            let (a, b) = (sci(x, tiny), sci(y, tiny));
            if a != "0" || b != "0" {
                writeln!(out, "  {:<18} {:<18} {a:>12} {b:>12}", dofs[i].label, dofs[j].label)?;
            }
        }
    }
    Ok(())
}

#[derive(Serialize)]
#[allow(non_snake_case)]
struct GeneralJson<'a> {
    rotor: &'a str,
    frame: Frame,
    /// `"general"`: the doubled system of docs/theory.md §4.6 (absent for an isotropic rotor).
    system: &'static str,
    speed_rad_s: f64,
    dofs: &'a [Dof],
    M: ComplexMatrix<'a>,
    C: ComplexMatrix<'a>,
    G: ComplexMatrix<'a>,
    K0: ComplexMatrix<'a>,
    K1: ComplexMatrix<'a>,
    K2: ComplexMatrix<'a>,
}

fn complex_pair<'a>(re: &'a Matrix, im: Option<&'a Matrix>) -> ComplexMatrix<'a> {
    let n = re.nrows();
    if n > DENSE_JSON_UP_TO {
        return ComplexMatrix::Sparse(Sparse { re, im });
    }
    let imag = |i: usize, j: usize| im.map_or(0.0, |m| m[(i, j)]);
    let dense = re.to_dense();
    ComplexMatrix::Dense {
        re: (0..n).map(|i| (0..n).map(|j| dense[(i, j)]).collect()).collect(),
        im: (0..n).map(|i| (0..n).map(|j| imag(i, j)).collect()).collect(),
    }
}

/// `write_json` for a general system at spin speed `speed`: the same keys, complex C and K0, and
/// `"system": "general"`.
pub fn write_json_general(
    out: &mut dyn Write,
    rotor: &str,
    dofs: &[Dof],
    gm: &GeneralMatrices,
    speed: f64,
) -> io::Result<()> {
    let [m, c, g, k0, k1, k2] = general_named(gm).map(|(_, re, im)| complex_pair(re, im));
    let j = GeneralJson {
        rotor,
        frame: Frame::Fixed,
        system: "general",
        speed_rad_s: speed,
        dofs,
        M: m,
        C: c,
        G: g,
        K0: k0,
        K1: k1,
        K2: k2,
    };
    finish_json(out, &j)
}
