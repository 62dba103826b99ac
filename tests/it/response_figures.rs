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
    let StudyResult::Impulse(r) = &result else {
        unreachable!()
    };
    let mut sampled_short = false;
    for run in &r.runs {
        let b = &run.y_band;
        let end = *run.time_s.last().unwrap();
        let points = envelope(&run.time_s, &b.lo, &b.hi, (0.0, end), 1040);
        let plotted = points.iter().fold(0.0_f64, |m, p| m.max(p.1.abs()));
        assert_eq!(
            plotted, run.peak_m,
            "{} V: plotted peak against the table's",
            run.voltage_v
        );
        let sampled = run.y_m.iter().fold(0.0_f64, |m, y| m.max(y.abs()));
        sampled_short |= sampled < 0.95 * run.peak_m;
    }
    assert!(
        sampled_short,
        "the recorded samples alone miss a peak (why the envelope is needed)"
    );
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
    assert!(
        words.iter().any(|w| w.starts_with("Y at gap sensor (node 4)")),
        "{words:?}"
    );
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

/// `plot_from`/`plot_to` set the time axis of the figure only (the recorded numbers are the
/// same); a span that ends before it starts is an error at `plot_to`.
#[test]
fn plot_time_sets_the_axis_and_is_checked() {
    let rig = std::fs::read_to_string(crate::common::repo().join("models/test_rig.rotor")).unwrap();
    let extra = "study zoom: impulse of test_rig { at: node(5), impulse: 0.05 N*s, duration: 0.2 s, output: gap,
                  plot_from: 0.05 s, plot_to: 0.1 s }
                 study whole: impulse of test_rig { at: node(5), impulse: 0.05 N*s, duration: 0.2 s, output: gap }";
    let model = crate::common::compile(&format!("{rig}\n{extra}\n"))
        .model
        .expect("model");
    let result = |name: &str| {
        let study = model.studies.iter().find(|s| s.name == name).unwrap();
        (study, run(&model, study).expect("runs"))
    };
    let ((zoom, a), (_, b)) = (result("zoom"), result("whole"));
    let (StudyResult::Impulse(ra), StudyResult::Impulse(rb)) = (&a, &b) else {
        panic!()
    };
    assert_eq!(ra.runs[0].y_m, rb.runs[0].y_m, "the figure's span changes no number");
    let doc = figure(&Look::of(zoom), &a, model.rotor("test_rig").unwrap());
    let ticks: Vec<f64> = texts(&doc).iter().filter_map(|t| t.parse().ok()).collect();
    for t in [0.05, 0.1] {
        assert!(ticks.contains(&t), "{t} labels the axis: {ticks:?}");
    }

    let bad = "study bad: impulse of test_rig { at: node(5), impulse: 0.05 N*s, duration: 0.2 s, output: gap,
                plot_from: 0.1 s, plot_to: 0.05 s }";
    let c = crate::common::compile(&format!("{rig}\n{bad}\n"));
    assert_eq!(
        crate::common::codes(&c),
        vec!["rotor::field::conflict"],
        "{}",
        crate::common::rendered(&c)
    );
    assert!(crate::common::rendered(&c).contains("plot_to"));
}
