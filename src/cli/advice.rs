//! Warnings about a study's result, found by running it: fewer modes than `count` asked for
//! (the model has no more), and a shaft segment's default mesh too coarse for the highest mode
//! computed (`analysis::mesh`). Printed after the study's table; they do not change the exit code.

use rotor::analysis::mesh::{coarse_segments, ACCURACY, PER_HALF_WAVE};
use rotor::analysis::study::StudyResult;
use rotor::diagnostics::{Code, Diagnostic};
use rotor::model::{Rotor, Settings, Study};
use rotor::number::sig;
use rotor::source::Span;

/// The warnings for `result` of `study` on `rotor`; `span` is where the study is declared
/// (`None`: an ad-hoc study, named `title`).
pub fn warnings(
    study: &Study,
    title: &str,
    span: Option<Span>,
    result: &StudyResult,
    rotor: &Rotor,
) -> Vec<Diagnostic> {
    let Some((asked, found)) = counts(study, result) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    if found < asked {
        let d = Diagnostic::warning(
            Code::StudyCountCapped,
            format!(
                "{title} asks for {asked} modes; the mesh of rotor `{}` has {found}, all reported",
                rotor.name
            ),
        )
        .help(format!(
            "a model of n degrees of freedom has at most n modes (fewer at rest, where an isotropic \
             rotor's modes are the same in both planes and counted once, and where eigenvalues are \
             real): ask for `count: {found}`, or give the shaft segments more `elements` for more modes"
        ));
        out.push(at(d, span, "this study"));
    }
    if let Some(hz) = highest_hz(result) {
        for c in coarse_segments(rotor, hz) {
            let seg = &rotor.segments[c.segment];
            let d = Diagnostic::warning(
                Code::StudyCoarseMesh,
                format!(
                    "shaft {} -> {} has {} element (the default): too few for the modes {title} computes, up to {} Hz",
                    seg.from,
                    seg.to,
                    c.elements,
                    sig(hz, 4)
                ),
            )
            .help(format!(
                "at {} Hz the shaft's bending half-wave there is {} mm, and {PER_HALF_WAVE} elements per \
                 half-wave keep a beam's frequencies within {}%: write `elements: {}` (or `elements: {}` to keep \
                 this mesh)",
                sig(hz, 4),
                sig(c.half_wave * 1e3, 3),
                ACCURACY * 100.0,
                c.needed,
                c.elements
            ));
            out.push(d.at(seg.span, "meshed into the default 1 element"));
        }
    }
    out
}

fn at(d: Diagnostic, span: Option<Span>, text: &str) -> Diagnostic {
    match span {
        Some(span) => d.at(span, text),
        None => d,
    }
}

/// Modes asked for and modes found, for the studies that take a `count`.
fn counts(study: &Study, result: &StudyResult) -> Option<(usize, usize)> {
    match (&study.settings, result) {
        (Settings::Modes(s), StudyResult::Modes(r)) => Some((s.count, r.modes.len())),
        (Settings::Campbell(s), StudyResult::Campbell(r)) => {
            // Each mode is followed as a forward and a backward branch.
            Some((s.count, r.branches.len().div_ceil(2)))
        }
        _ => None,
    }
}

/// The highest natural frequency the study computed [Hz].
fn highest_hz(result: &StudyResult) -> Option<f64> {
    let max = |v: &mut dyn Iterator<Item = f64>| v.filter(|f| f.is_finite()).reduce(f64::max);
    match result {
        StudyResult::Modes(r) => max(&mut r.modes.iter().map(|m| m.frequency_hz)),
        StudyResult::Campbell(r) => max(&mut r.branches.iter().flat_map(|b| b.frequency_hz.iter().copied())),
        _ => None,
    }
}
