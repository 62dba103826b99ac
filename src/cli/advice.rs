//! Warnings about a study's result, found by running it: fewer modes than `count` asked for
//! (the model has no more), and a shaft segment's default mesh too coarse for the highest mode
//! computed (`analysis::mesh`). Printed after the study's table; they do not change the exit code.

use rotor::analysis::mesh::{coarse_segments, ACCURACY, PER_HALF_WAVE};
use rotor::analysis::study::StudyResult;
use rotor::diagnostics::{Code, Diagnostic};
use rotor::model::{Rotor, Settings, Study};
use rotor::number::sig;
use rotor::report::json::to_rpm;
use rotor::report::tables::whirl_word;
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
    let mut out = Vec::new();
    if let Some(what) = unstable(result) {
        let d = Diagnostic::warning(Code::StudyUnstable, format!("{title}: the rotor is unstable: {what}")).help(
            "a negative log decrement is a self-excited mode (cross-coupled bearing or seal stiffness, \
                 internal damping): its free and forced time responses grow without bound at that speed, so \
                 a `simulate` or `impulse` there fails; API 684 asks for a log decrement of at least 0.1 — add \
                 damping or reduce the cross-coupling",
        );
        out.push(at(d, span, "this study"));
    }
    let Some((asked, found)) = counts(study, result) else {
        return out;
    };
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

/// Below this log decrement a mode is unstable: an undamped mode's is rounding, |Re λ| ≤ 1e-10·|λ|
/// (`analysis::modes::UNDAMPED`), 2π·1e-10 in log decrement, far above −1e-6.
const UNSTABLE_LOG_DEC: f64 = -1e-6;

/// The first mode (or Campbell branch) with a negative log decrement, described: which, at what
/// frequency and speed, and how negative.
fn unstable(result: &StudyResult) -> Option<String> {
    match result {
        StudyResult::Modes(r) => r.modes.iter().enumerate().find_map(|(k, m)| {
            let delta = m.log_dec.filter(|&d| d < UNSTABLE_LOG_DEC)?;
            Some(format!(
                "mode {} ({} Hz, {}) has log decrement {} (damping ratio {}) at {} rpm",
                k + 1,
                sig(m.frequency_hz, 4),
                whirl_word(m.whirl),
                sig(delta, 3),
                sig(m.damping_ratio, 3),
                sig(to_rpm(r.speed_rad_s), 5)
            ))
        }),
        StudyResult::Campbell(r) => r.branches.iter().enumerate().find_map(|(k, b)| {
            let first = b.log_dec.iter().position(|&d| d < UNSTABLE_LOG_DEC)?;
            let least = b.log_dec.iter().copied().fold(f64::INFINITY, f64::min);
            Some(format!(
                "branch {} ({}) has a negative log decrement from {} rpm ({} Hz there; least {})",
                k + 1,
                whirl_word(b.whirl),
                sig(to_rpm(r.speeds_rad_s[first]), 5),
                sig(b.frequency_hz[first], 4),
                sig(least, 3)
            ))
        }),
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
