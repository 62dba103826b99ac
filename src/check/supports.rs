//! Support statements (`bearing`, `pedestal`) → model supports: the isotropic form (`k`, `c`) or
//! the 2×2 matrices (`kyy` … `czz`), never both for one matrix; a pedestal's mass; passivity
//! where physics demands it (model/support.rs has the conventions).
//!
//! Passivity: a pedestal's springs and dashpots to ground are structure, so the symmetric parts
//! of its K and C must be positive semidefinite at every speed (checked at the table speeds and
//! between them; an error otherwise). A
//! bearing's fluid film may have any stiffness (its skew cross-coupling is the physics of oil
//! whip), but a film dissipates: a damping matrix whose symmetric part is indefinite gets a
//! warning.

use super::fields::{in_unit, missing_field, Fields};
use super::schema::BEARING;
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::model::{Coefficient, Coefficients, Support};
use crate::source::Span;

/// A support's stiffness and damping from its checked fields (`what`: "bearing `b`").
pub fn support(f: &Fields, what: &str, diags: &Diagnostics) -> Option<Support> {
    let k = form(f, "k", ["kyy", "kyz", "kzy", "kzz"], what, diags)?;
    let c = form(f, "c", ["cyy", "cyz", "czy", "czz"], what, diags)?;
    if let (Form::Isotropic(k), Form::Isotropic(c)) = (&k, &c) {
        return Some(Support::Isotropic { k: *k, c: *c });
    }
    let (kyy, kyz, kzy, kzz) = k.matrix();
    let (cyy, cyz, czy, czz) = c.matrix();
    let coefficients = Coefficients {
        kyy,
        kyz,
        kzy,
        kzz,
        cyy,
        cyz,
        czy,
        czz,
    };
    Some(Support::General(Box::new(coefficients)).simplified())
}

/// One matrix of a support, as written.
enum Form {
    Isotropic(f64),
    /// yy, yz, zy, zz.
    Matrix([Coefficient; 4]),
}

impl Form {
    fn matrix(self) -> (Coefficient, Coefficient, Coefficient, Coefficient) {
        match self {
            Form::Isotropic(v) => (
                Coefficient::Constant(v),
                Coefficient::Constant(0.0),
                Coefficient::Constant(0.0),
                Coefficient::Constant(v),
            ),
            Form::Matrix([a, b, c, d]) => (a, b, c, d),
        }
    }
}

/// The isotropic field `iso` or the matrix fields `entries` (yy, yz, zy, zz), not both; the
/// direct terms go together. Stiffness is required (`k`, or `kyy` and `kzz`); damping defaults
/// to none.
fn form(f: &Fields, iso: &str, entries: [&str; 4], what: &str, diags: &Diagnostics) -> Option<Form> {
    let given: Vec<&str> = entries.iter().copied().filter(|e| f.has(e)).collect();
    let required = iso == "k";
    match (f.scalar(iso), given.first()) {
        (Some(_), Some(first)) => {
            diags.push(
                Diagnostic::error(Code::FieldConflict, format!("{what} gives both `{iso}` and `{first}`"))
                    .at(f.span(first), format!("`{first}` of the matrix form"))
                    .also(f.span(iso), format!("the isotropic `{iso}`"))
                    .help(format!(
                        "write the isotropic `{iso}` alone, or the matrix `{}` without it",
                        entries.join("`, `")
                    )),
            );
            None
        }
        (Some(v), None) => Some(Form::Isotropic(v)),
        (None, None) if !required => Some(Form::Isotropic(0.0)),
        (None, _) => {
            let direct = [entries[0], entries[3]];
            if given.is_empty() {
                diags.push(
                    Diagnostic::error(Code::FieldMissing, format!("{what} is missing its stiffness"))
                        .at(
                            f.span,
                            format!("`{iso}` (or `{}` and `{}`) required here", direct[0], direct[1]),
                        )
                        .help(format!(
                            "add `{iso}: … N/m` (isotropic), or `{}` and `{}` for an anisotropic support",
                            direct[0], direct[1]
                        )),
                );
                return None;
            }
            if let Some(missing) = direct.iter().find(|d| !f.has(d)) {
                let spec = BEARING.field(missing).expect("a support field");
                diags.push(missing_field(f.span, spec, what));
                return None;
            }
            let entry = |name: &str| f.coefficient(name).cloned().unwrap_or(Coefficient::Constant(0.0));
            Some(Form::Matrix(entries.map(entry)))
        }
    }
}

/// Samples per interval between two table speeds in the passivity check.
const SAMPLES: usize = 16;

/// The symmetric parts of the support's stiffness (`stiffness: true`) and damping are positive
/// semidefinite at the table speeds and `SAMPLES` points in each interval between them: the first
/// failure as (matrix, speed [rad/s]).
pub fn not_passive(support: &Support, stiffness: bool) -> Option<(&'static str, f64)> {
    let Support::General(c) = support else {
        return None; // k, c ≥ 0 by their bounds
    };
    let mut speeds: Vec<f64> = c
        .named()
        .iter()
        .filter_map(|(_, x)| match x {
            Coefficient::Table(t) => Some(t.speeds.clone()),
            Coefficient::Constant(_) => None,
        })
        .flatten()
        .collect();
    speeds.push(0.0);
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    // PCHIP can dip between knots: sample each interval too.
    let samples: Vec<f64> = speeds
        .windows(2)
        .flat_map(|w| (0..SAMPLES).map(move |k| w[0] + (w[1] - w[0]) * k as f64 / SAMPLES as f64))
        .chain(speeds.last().copied())
        .collect();
    let matrices = [
        ("stiffness", [&c.kyy, &c.kyz, &c.kzy, &c.kzz]),
        ("damping", [&c.cyy, &c.cyz, &c.czy, &c.czz]),
    ];
    let checked = if stiffness { &matrices[..] } else { &matrices[1..] };
    checked.iter().find_map(|(name, [yy, yz, zy, zz])| {
        samples.iter().copied().find_map(|w| {
            let (a, b, d) = (yy.at(w), 0.5 * (yz.at(w) + zy.at(w)), zz.at(w));
            // With a, d ≥ 0 (the bounds) a symmetric 2×2 matrix is PSD iff |b| ≤ √a √d: written
            // so, it neither overflows nor underflows.
            (b.abs() > a.sqrt() * d.sqrt() * (1.0 + 1e-12)).then_some((*name, w))
        })
    })
}

/// The diagnostic for a support that fails `not_passive`.
pub fn passivity(what: &str, span: Span, (matrix, speed): (&'static str, f64), error: bool) -> Diagnostic {
    let message = format!(
        "the symmetric part of {what}'s {matrix} matrix is not positive semidefinite (at {})",
        in_unit(speed, "rpm")
    );
    let d = if error {
        Diagnostic::error(Code::SupportNotPassive, message)
    } else {
        Diagnostic::warning(Code::SupportNotPassive, message)
    };
    d.at(span, format!("{matrix} that feeds energy in"))
        .help(format!(
            "a passive {matrix} needs {m}yy·{m}zz ≥ (({m}yz + {m}zy)/2)²: check the signs and sizes of the cross-coupled terms",
            m = if matrix == "stiffness" { "k" } else { "c" }
        ))
}
