//! The figures of the shipped rig's results: time histories drawn as their envelope (the plotted
//! peak is the table's), titles from the doc comments, the controller's windows marked.

use rotor::analysis::study::{run, StudyResult};
use rotor::report::figures::{figure, Look};
use rotor::report::plot::envelope;

fn rig() -> rotor::model::Model {
    crate::common::compile_repo("models/test_rig.rotor")
        .model
        .expect("model")
}

fn texts(doc: &str) -> Vec<String> {
    doc.split("<text")
        .skip(1)
        .filter_map(|t| Some(t[t.find('>')? + 1..t.find("</text>")?].to_string()))
        .collect()
}

/// Fig. 10: the figure's envelope reaches the table's peak |Y| (taken at every step) exactly,
/// where the recorded samples alone fall short (they are every k-th step: the 1964 Hz mode
/// aliases and its peaks are missed); the peak is written on the panel.
#[test]
fn impulse_figure_shows_the_tables_peak() {
    let model = rig();
    let study = model.studies.iter().find(|s| s.name == "fig10").expect("fig10");
    let rotor = model.rotor(&study.rotor).expect("rotor");
    let Ok(result @ StudyResult::Impulse(_)) = run(&model, study) else {
        panic!("fig10 failed")
    };
    let StudyResult::Impulse(r) = &result else { unreachable!() };
    let mut sampled_short = false;
    for run in &r.runs {
        let b = &run.y_band;
        let end = *run.time_s.last().unwrap();
        let points = envelope(&run.time_s, &b.lo, &b.hi, (0.0, end), 1040);
        let plotted = points.iter().fold(0.0_f64, |m, p| m.max(p.1.abs()));
        assert_eq!(plotted, run.peak_m, "{} V: plotted peak against the table's", run.voltage_v);
        let sampled = run.y_m.iter().fold(0.0_f64, |m, y| m.max(y.abs()));
        sampled_short |= sampled < 0.95 * run.peak_m;
    }
    assert!(sampled_short, "the recorded samples alone miss a peak (why the envelope is needed)");
    let doc = figure(&Look::of(study), &result, rotor);
    let words = texts(&doc);
    for run in &r.runs {
        let note = format!("peak |Y| = {} µm", rotor::number::sig(run.peak_m * 1e6, 4));
        assert!(words.contains(&note), "{note} missing from {words:?}");
    }
    // The title is the doc comment's first sentence (wrapped onto lines); the output is named
    // in words, not by its internal name alone.
    let all = words.join(" ");
    assert!(
        all.starts_with("Fig. 10: impulse responses at node 5 at rest, V_ER = 0, 0.5 and 1.5 kV "),
        "{all}"
    );
    assert!(words.iter().any(|w| w.starts_with("Y at gap sensor (node 4)")), "{words:?}");
}

/// Fig. 17: the AI controller's averaging windows and its choice are marked, with the
/// summary's mean whirl radii.
#[test]
fn control_figure_marks_windows_and_decisions() {
    let model = rig();
    let study = model.studies.iter().find(|s| s.name == "fig17").expect("fig17");
    let rotor = model.rotor(&study.rotor).expect("rotor");
    let result = run(&model, study).expect("fig17 runs");
    let StudyResult::Simulate(r) = &result else { panic!() };
    let doc = figure(&Look::of(study), &result, rotor);
    let words = texts(&doc);
    for w in ["control on", "r₀", "r₁"] {
        assert!(words.iter().any(|t| t == w), "{w} missing from {words:?}");
    }
    assert!(words.iter().any(|t| t.starts_with("choice: ")), "{words:?}");
    let mean = format!(
        "mean {} µm",
        rotor::number::sig(r.summary.controlled_mean_whirl_m.unwrap() * 1e6, 3)
    );
    assert!(words.contains(&mean), "{mean} missing from {words:?}");
}
