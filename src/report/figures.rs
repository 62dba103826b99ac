//! The figure of each result, as SVG: response curves, time histories, convergence. (The mode
//! shapes are drawn by `modes_figure`, the Campbell diagram by `campbell_figure`.)

use super::campbell_figure::View;
use super::plot::{svg, svg_grid, Chart, Mark, Series};
use crate::analysis::convergence::ConvergenceResult;
use crate::analysis::frf::FrfResult;
use crate::analysis::impulse::ImpulseResult;
use crate::analysis::simulate::SimulateResult;
use crate::analysis::study::StudyResult;
use crate::analysis::unbalance::UnbalanceResult;
use crate::model::{Rotor, Settings};
use crate::number::sig;

const RPM: f64 = 60.0 / std::f64::consts::TAU;

fn chart(title: &str, x: &str, y: &str, series: Vec<Series>) -> Chart {
    Chart {
        title: title.to_string(),
        x_label: x.to_string(),
        y_label: y.to_string(),
        series,
        y_log: false,
        x_range: None,
        y_range: None,
    }
}

fn line(label: String, points: Vec<(f64, f64)>, color: usize) -> Series {
    Series {
        label,
        points,
        mark: Mark::Line,
        color,
    }
}

/// The figure of `result`, a study of `rotor` with `settings` (what the figure is asked to show).
pub fn figure(title: &str, result: &StudyResult, rotor: &Rotor, settings: &Settings) -> String {
    match result {
        StudyResult::Modes(r) => super::modes_figure::figure(title, r, rotor),
        StudyResult::Frf(r) => frf(title, r),
        StudyResult::Unbalance(r) => unbalance(title, r),
        StudyResult::Convergence(r) => convergence(title, r),
        StudyResult::Campbell(r) => super::campbell_figure::figure(title, r, &View::of(settings)),
        StudyResult::Impulse(r) => impulse(title, r),
        StudyResult::Simulate(r) => simulate(title, r),
    }
}

fn frf(title: &str, r: &FrfResult) -> String {
    let f = &r.frequencies_hz;
    let magnitude = chart(
        &format!(
            "force at node {}, response at node {}, {} rpm",
            r.input_node,
            r.output_node,
            sig(r.speed_rad_s * RPM, 5)
        ),
        "frequency [Hz]",
        "|H| [dB re 1 m/N]",
        vec![line(
            String::new(),
            with_peaks(
                f.iter().copied().zip(r.magnitude_db.iter().copied()),
                r.peaks.iter().map(|p| (p.frequency_hz, 20.0 * p.amplitude.log10())),
            ),
            0,
        )],
    );
    let phase = chart(
        "phase",
        "frequency [Hz]",
        "phase [°]",
        vec![line(
            String::new(),
            with_peaks(
                f.iter().copied().zip(r.phase_rad.iter().map(|p| p.to_degrees())),
                r.peaks.iter().map(|p| (p.frequency_hz, p.phase_rad.to_degrees())),
            ),
            1,
        )],
    );
    svg_grid(&[magnitude, phase], 1, 800, 300, title)
}

/// A swept curve with its refined peaks (analysis::peaks) put in place, so the plotted maximum
/// is the true one and not the grid's.
fn with_peaks(grid: impl Iterator<Item = (f64, f64)>, peaks: impl Iterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    let mut points: Vec<(f64, f64)> = grid.chain(peaks).collect();
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    points
}

fn unbalance(title: &str, r: &UnbalanceResult) -> String {
    if let Some(e) = r.series.first().and_then(|s| s.ellipse.as_ref()) {
        return unbalance_ellipse(title, r, e);
    }
    let series = r
        .series
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let points = with_peaks(
                r.speeds_rad_s
                    .iter()
                    .zip(&s.amplitude_m)
                    .map(|(w, a)| (w * RPM, a * 1e6)),
                s.peaks.iter().map(|p| (p.speed_rpm, p.amplitude_m * 1e6)),
            );
            line(format!("V_ER = {} kV", sig(s.voltage_v / 1e3, 4)), points, i)
        })
        .collect();
    let output = r.series.first().map_or(String::new(), |s| s.output.clone());
    let mut c = chart(
        title,
        "spin speed [rpm]",
        &format!("whirl radius at {output} [µm]"),
        series,
    );
    c.y_log = true;
    svg(&c, 800, 500)
}

/// A general system's unbalance response (its series share one linear response): the orbit's
/// major and minor semi-axes at the output, dots where it whirls backward (between the
/// criticals of an anisotropic machine).
fn unbalance_ellipse(title: &str, r: &UnbalanceResult, e: &crate::analysis::unbalance::Ellipse) -> String {
    let rpm: Vec<f64> = r.speeds_rad_s.iter().map(|w| w * RPM).collect();
    // A zero semi-axis (a planar orbit) has no place on the log axis: it breaks the line.
    let micro = |x: f64| if x > 0.0 { x * 1e6 } else { f64::NAN };
    let curve = |values: &[f64]| -> Vec<(f64, f64)> { rpm.iter().zip(values).map(|(s, v)| (*s, micro(*v))).collect() };
    let backward: Vec<(f64, f64)> = rpm
        .iter()
        .zip(&e.major_m)
        .zip(&e.whirl)
        .filter(|(_, w)| **w == crate::analysis::Whirl::Backward)
        .map(|((s, a), _)| (*s, micro(*a)))
        .collect();
    let peaks = r.series.first().map_or(&[][..], |s| &s.peaks[..]);
    let major = with_peaks(
        curve(&e.major_m).into_iter(),
        peaks.iter().map(|p| (p.speed_rpm, micro(p.amplitude_m))),
    );
    let mut series = vec![
        line("major semi-axis".into(), major, 0),
        Series {
            label: "minor semi-axis".into(),
            points: curve(&e.minor_m),
            mark: Mark::Dashed,
            color: 0,
        },
    ];
    if !backward.is_empty() {
        series.push(Series {
            label: "backward whirl".into(),
            points: backward,
            mark: Mark::Dots,
            color: 3,
        });
    }
    let output = r.series.first().map_or(String::new(), |s| s.output.clone());
    let mut c = chart(
        title,
        "spin speed [rpm]",
        &format!("orbit semi-axes at {output} [µm]"),
        series,
    );
    c.y_log = true;
    svg(&c, 800, 500)
}

fn convergence(title: &str, r: &ConvergenceResult) -> String {
    let count = r.frequencies_hz.first().map_or(0, Vec::len);
    let charts: Vec<Chart> = (0..count)
        .map(|k| {
            let points: Vec<(f64, f64)> = r
                .values
                .iter()
                .zip(&r.frequencies_hz)
                .map(|(v, f)| (*v as f64, f[k]))
                .collect();
            let series = vec![
                line(String::new(), points.clone(), k),
                Series {
                    label: String::new(),
                    points,
                    mark: Mark::Dots,
                    color: k,
                },
            ];
            chart(&format!("mode {}", k + 1), &r.vary, "frequency [Hz]", series)
        })
        .collect();
    svg_grid(&charts, count.clamp(1, 3), 360, 280, title)
}

/// One panel per voltage, side by side like the paper's Fig. 10, on a common y range.
fn impulse(title: &str, r: &ImpulseResult) -> String {
    let peak = r.runs.iter().fold(0.0_f64, |m, run| m.max(run.peak_m)) * 1e6 * 1.05;
    let charts: Vec<Chart> = r
        .runs
        .iter()
        .enumerate()
        .map(|(i, run)| {
            let points = run.time_s.iter().zip(&run.y_m).map(|(t, y)| (*t, y * 1e6)).collect();
            let mut c = chart(
                &format!("V_ER = {} kV", sig(run.voltage_v / 1e3, 4)),
                "time [s]",
                &format!("Y at {} [µm]", r.output),
                vec![line(String::new(), points, i)],
            );
            c.y_range = Some((-peak, peak));
            c
        })
        .collect();
    svg_grid(&charts, charts.len().max(1), 420, 320, title)
}

/// Whirl radius, control input and damper voltage against time (the paper's Figs. 17–19, 21),
/// and the fixed-frame orbit over the last averaging window.
fn simulate(title: &str, r: &SimulateResult) -> String {
    let h = &r.recording;
    let against_time = |values: &[f64], scale: f64| -> Vec<(f64, f64)> {
        h.time_s.iter().zip(values).map(|(t, v)| (*t, v * scale)).collect()
    };
    let whirl = chart(
        &format!("whirl radius at {}", r.output),
        "time [s]",
        "r [µm]",
        vec![line(String::new(), against_time(&h.whirl_radius_m, 1e6), 0)],
    );
    let control = chart(
        "control input",
        "time [s]",
        "u [V]",
        vec![line(String::new(), against_time(&h.control_v, 1.0), 1)],
    );
    let voltage = chart(
        "damper voltage",
        "time [s]",
        "V_ER [kV]",
        vec![line(String::new(), against_time(&h.v_er_v, 1e-3), 2)],
    );
    let orbit_points: Vec<(f64, f64)> = h
        .orbit_y_m
        .iter()
        .zip(&h.orbit_z_m)
        .map(|(y, z)| (y * 1e6, z * 1e6))
        .collect();
    let spans = equal_spans(&orbit_points);
    let mut orbit = chart(
        &format!("orbit at {}, last {} s (fixed frame)", r.output, sig(r.window_s, 3)),
        "Y [µm]",
        "Z [µm]",
        vec![line(String::new(), orbit_points, 3)],
    );
    (orbit.x_range, orbit.y_range) = (spans.map(|s| s[0]), spans.map(|s| s[1]));
    svg_grid(&[whirl, control, voltage, orbit], 1, 800, 240, title)
}

/// Ranges of the same span on both axes, centred on the points, so the orbit's Y and Z
/// amplitudes compare directly (the panel's aspect still flattens it).
fn equal_spans(points: &[(f64, f64)]) -> Option<[(f64, f64); 2]> {
    let bounds = |f: fn(&(f64, f64)) -> f64| {
        points
            .iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)))
    };
    let ((x0, x1), (y0, y1)) = (bounds(|p| p.0), bounds(|p| p.1));
    let half = 0.5 * (x1 - x0).max(y1 - y0) * 1.05;
    if !(half.is_finite() && half > 0.0) {
        return None;
    }
    let (xc, yc) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    Some([(xc - half, xc + half), (yc - half, yc + half)])
}
