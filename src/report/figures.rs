//! The figure of each result, as SVG: response curves (Bode and polar), time histories (their
//! envelope, the controller's windows and decisions marked), orbits, convergence. (The mode
//! shapes are drawn by `modes_figure`, the Campbell diagram by `campbell_figure`.)

use super::campbell_figure::View;
use super::plot::{envelope, svg, svg_grid, Chart, Mark, Note, Series, Span};
use crate::analysis::convergence::ConvergenceResult;
use crate::analysis::frf::FrfResult;
use crate::analysis::impulse::ImpulseResult;
use crate::analysis::simulate::SimulateResult;
use crate::analysis::study::StudyResult;
use crate::analysis::unbalance::UnbalanceResult;
use crate::model::{AmplitudeScale, ControlLaw, PlotTime, Rotor, Settings, Study};
use crate::number::sig;

const RPM: f64 = 60.0 / std::f64::consts::TAU;

/// A figure's width [px]: print-ready at a journal's column width (the plot module sizes its
/// text for 85 mm).
const WIDTH: u32 = 520;

/// Columns of envelope decimation across a time history: about two per pixel.
const COLUMNS: usize = 2 * WIDTH as usize;

/// What a figure takes from its study besides the result: the title and the plot fields.
#[derive(Clone, Debug)]
pub struct Look {
    pub title: String,
    pub amplitude_scale: AmplitudeScale,
    pub plot_time: PlotTime,
    pub campbell: View,
}

impl Look {
    /// The look of a study's figure: titled by its doc comment's first sentence, else by what it
    /// is (`Campbell diagram of test_rig (study fig8)`).
    pub fn of(study: &Study) -> Look {
        let (amplitude_scale, plot_time) = match &study.settings {
            Settings::Frf(s) => (s.amplitude_scale, PlotTime::default()),
            Settings::Unbalance(s) => (s.amplitude_scale, PlotTime::default()),
            Settings::Impulse(s) => (AmplitudeScale::Log, s.plot_time),
            Settings::Simulate(s) => (AmplitudeScale::Log, s.plot_time),
            _ => (AmplitudeScale::Log, PlotTime::default()),
        };
        Look {
            title: super::title::figure_title(study),
            amplitude_scale,
            plot_time,
            campbell: View::of(&study.settings),
        }
    }

    /// The same look under another title (an ad-hoc study's).
    pub fn titled(self, title: &str) -> Look {
        Look {
            title: title.to_string(),
            ..self
        }
    }
}

fn chart(title: &str, x: &str, y: &str, series: Vec<Series>) -> Chart {
    Chart::new(title, x, y, series)
}

fn line(label: String, points: Vec<(f64, f64)>, color: usize) -> Series {
    Series {
        label,
        points,
        mark: Mark::Line,
        color,
    }
}

fn markers(label: &str, points: Vec<(f64, f64)>, mark: Mark, color: usize) -> Series {
    Series {
        label: label.to_string(),
        points,
        mark,
        color,
    }
}

/// The figure of `result`, a study of `rotor`, drawn as `look` asks.
pub fn figure(look: &Look, result: &StudyResult, rotor: &Rotor) -> String {
    let title = look.title.as_str();
    match result {
        StudyResult::Modes(r) => super::modes_figure::figure(title, r, rotor),
        StudyResult::Frf(r) => frf(look, r, rotor),
        StudyResult::Unbalance(r) => unbalance(look, r, rotor),
        StudyResult::Convergence(r) => convergence(title, r),
        StudyResult::Campbell(r) => super::campbell_figure::figure(title, r, &look.campbell),
        StudyResult::Impulse(r) => impulse(look, r, rotor),
        StudyResult::Simulate(r) => simulate(look, r, rotor),
    }
}

/// A place read by a study, in words: `gap sensor (node 4)`, `node 5`, `plate (node 8)`.
pub fn place_name(rotor: &Rotor, label: &str, node: u32) -> String {
    if rotor.sensors.iter().any(|s| s.name == label) {
        format!("{label} sensor (node {node})")
    } else if label.starts_with("node(") || label.is_empty() {
        format!("node {node}")
    } else {
        format!("{label} (node {node})")
    }
}

/// Legend labels for the voltages of a sweep: only where they tell curves apart or the rotor
/// has an ER damper for them to act on (a rotor without one has a single, unlabelled curve).
fn voltage_labels(rotor: &Rotor, voltages: &[f64]) -> Vec<String> {
    voltages
        .iter()
        .map(|v| {
            if rotor.er_dampers.is_empty() && voltages.len() == 1 {
                String::new()
            } else {
                format!("V_ER = {} kV", sig(v / 1e3, 4))
            }
        })
        .collect()
}

/// Degrees with a break (NaN) where the phase wraps, so no vertical line joins −180° to 180°.
fn phase_curve(points: impl Iterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (x, rad) in points {
        let deg = rad.to_degrees();
        if let Some(&(_, last)) = out.last() {
            if (deg - last).abs() > 180.0 {
                out.push((x, f64::NAN));
            }
        }
        out.push((x, deg));
    }
    out
}

/// Degrees, unwrapped (a step of more than 180° taken the short way round), so a phase that
/// runs from 0° through −180° and on is one continuous curve.
fn unwrapped(points: impl Iterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut turns = 0.0;
    let mut last: Option<f64> = None;
    for (x, rad) in points {
        let deg = rad.to_degrees();
        if let Some(prev) = last {
            turns -= 360.0 * ((deg - prev) / 360.0).round();
        }
        last = Some(deg);
        out.push((x, deg + turns));
    }
    out
}

/// Polar points (Re, Im) of amplitude and phase; `peaks` put in place by `order` (frequency or
/// speed), so the resonance loop passes through its refined top.
fn polar(
    grid: impl Iterator<Item = (f64, f64, f64)>,
    peaks: impl Iterator<Item = (f64, f64, f64)>,
    scale: f64,
) -> Vec<(f64, f64)> {
    let mut all: Vec<(f64, f64, f64)> = grid.chain(peaks).collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    all.iter()
        .map(|&(_, a, p)| (a * scale * p.cos(), a * scale * p.sin()))
        .collect()
}

/// A swept curve with its refined peaks (analysis::peaks) put in place, so the plotted maximum
/// is the true one and not the grid's.
fn with_peaks(grid: impl Iterator<Item = (f64, f64)>, peaks: impl Iterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    let mut points: Vec<(f64, f64)> = grid.chain(peaks).collect();
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    points
}

/// The amplitude axis log or linear, as the study asks.
fn amplitude_axis(c: &mut Chart, scale: AmplitudeScale) {
    c.y_log = scale == AmplitudeScale::Log;
}

/// Frequency response: Bode (amplitude and phase against frequency) and polar (Nyquist: Im
/// against Re at equal scale), the refined peaks marked and annotated.
fn frf(look: &Look, r: &FrfResult, rotor: &Rotor) -> String {
    let f = &r.frequencies_hz;
    let um = 1e6;
    let output = place_name(rotor, &rotor_place_label(rotor, r.output_node), r.output_node);
    let heading = format!("node {} → {output}, {} rpm", r.input_node, sig(r.speed_rad_s * RPM, 5));
    let peak_points: Vec<(f64, f64)> = r.peaks.iter().map(|p| (p.frequency_hz, p.amplitude * um)).collect();
    let mut amplitude = chart(
        &heading,
        "frequency [Hz]",
        "|H| [µm/N]",
        vec![
            line(
                String::new(),
                with_peaks(
                    f.iter().copied().zip(r.magnitude_m_per_n.iter().map(|a| a * um)),
                    peak_points.iter().copied(),
                ),
                0,
            ),
            markers("", peak_points.clone(), Mark::Circles, 3),
        ],
    );
    amplitude_axis(&mut amplitude, look.amplitude_scale);
    amplitude.notes = r
        .peaks
        .iter()
        .map(|p| Note {
            at: (p.frequency_hz, p.amplitude * um),
            text: peak_text(&format!("{} Hz", sig(p.frequency_hz, 4)), p.q_factor),
        })
        .collect();
    let phase = Chart {
        y_range: Some((-180.0, 180.0)),
        ..chart(
            "",
            "frequency [Hz]",
            "phase [°]",
            vec![
                line(
                    String::new(),
                    phase_curve(
                        with_peaks(
                            f.iter().copied().zip(r.phase_rad.iter().copied()),
                            r.peaks.iter().map(|p| (p.frequency_hz, p.phase_rad)),
                        )
                        .into_iter(),
                    ),
                    0,
                ),
                markers(
                    "",
                    r.peaks
                        .iter()
                        .map(|p| (p.frequency_hz, p.phase_rad.to_degrees()))
                        .collect(),
                    Mark::Circles,
                    3,
                ),
            ],
        )
    };
    let nyquist = polar(
        f.iter()
            .zip(r.re.iter().zip(&r.im))
            .map(|(f, (a, b))| (*f, a.hypot(*b), b.atan2(*a))),
        r.peaks.iter().map(|p| (p.frequency_hz, p.amplitude, p.phase_rad)),
        um,
    );
    let polar = polar_chart(
        "polar (Nyquist)",
        "Re H [µm/N]",
        "Im H [µm/N]",
        vec![
            line(String::new(), nyquist, 0),
            markers(
                "",
                r.peaks
                    .iter()
                    .map(|p| {
                        (
                            p.amplitude * um * p.phase_rad.cos(),
                            p.amplitude * um * p.phase_rad.sin(),
                        )
                    })
                    .collect(),
                Mark::Circles,
                3,
            ),
        ],
    );
    svg_grid(&[amplitude, phase, polar], 1, WIDTH, 300, &look.title)
}

/// The label a study gives the output at `node`: the sensor there, else the node.
fn rotor_place_label(rotor: &Rotor, node: u32) -> String {
    rotor
        .sensors
        .iter()
        .find(|s| s.node == node)
        .map_or(String::new(), |s| s.name.clone())
}

/// A peak's note: where it is, and its amplification factor Q where defined.
fn peak_text(at: &str, q: Option<f64>) -> String {
    match q {
        Some(q) => format!("{at}, Q = {}", sig(q, 3)),
        None => at.to_string(),
    }
}

/// A chart at equal scale on both axes, centred on its points.
fn polar_chart(title: &str, x: &str, y: &str, series: Vec<Series>) -> Chart {
    let all: Vec<(f64, f64)> = series.iter().flat_map(|s| s.points.iter().copied()).collect();
    let spans = equal_spans(&all);
    Chart {
        x_range: spans.map(|s| s[0]),
        y_range: spans.map(|s| s[1]),
        equal_aspect: true,
        ..chart(title, x, y, series)
    }
}

fn unbalance(look: &Look, r: &UnbalanceResult, rotor: &Rotor) -> String {
    if let Some(e) = r.series.first().and_then(|s| s.ellipse.as_ref()) {
        return unbalance_ellipse(look, r, e, rotor);
    }
    let voltages: Vec<f64> = r.series.iter().map(|s| s.voltage_v).collect();
    let labels = voltage_labels(rotor, &voltages);
    let rpm: Vec<f64> = r.speeds_rad_s.iter().map(|w| w * RPM).collect();
    let mut amplitude_series = Vec::new();
    let mut phase_series = Vec::new();
    let mut polar_series = Vec::new();
    let mut notes = Vec::new();
    let mut peaks = Vec::new();
    for (i, s) in r.series.iter().enumerate() {
        // Distinct dashes as well as colours: curves that coincide (low speed) stay visible.
        let mark = Mark::nth_line(i);
        let amplitude = with_peaks(
            rpm.iter().zip(&s.amplitude_m).map(|(n, a)| (*n, a * 1e6)),
            s.peaks.iter().map(|p| (p.speed_rpm, p.amplitude_m * 1e6)),
        );
        amplitude_series.push(Series {
            label: labels[i].clone(),
            points: amplitude,
            mark,
            color: i,
        });
        phase_series.push(Series {
            label: String::new(),
            points: unwrapped(
                with_peaks(
                    rpm.iter().copied().zip(s.phase_rad.iter().copied()),
                    s.peaks.iter().map(|p| (p.speed_rpm, p.phase_rad)),
                )
                .into_iter(),
            ),
            mark,
            color: i,
        });
        polar_series.push(Series {
            label: String::new(),
            points: polar(
                rpm.iter()
                    .zip(&s.amplitude_m)
                    .zip(&s.phase_rad)
                    .map(|((n, a), p)| (*n, *a, *p)),
                s.peaks.iter().map(|p| (p.speed_rpm, p.amplitude_m, p.phase_rad)),
                1e6,
            ),
            mark,
            color: i,
        });
        for p in &s.peaks {
            peaks.push((p.speed_rpm, p.amplitude_m * 1e6));
            notes.push(Note {
                at: (p.speed_rpm, p.amplitude_m * 1e6),
                text: peak_text(&format!("{} rpm", sig(p.speed_rpm, 4)), p.q_factor),
            });
        }
    }
    amplitude_series.push(markers("", peaks, Mark::Circles, 7));
    let output = r
        .series
        .first()
        .map_or(String::new(), |s| place_name(rotor, &s.output, s.output_node));
    let mut amplitude = chart(
        &format!("whirl radius at {output}"),
        "spin speed [rpm]",
        "whirl radius [µm]",
        amplitude_series,
    );
    amplitude_axis(&mut amplitude, look.amplitude_scale);
    amplitude.notes = notes;
    let phase = chart(
        "phase (to the unbalance)",
        "spin speed [rpm]",
        "phase [°]",
        phase_series,
    );
    let polar = polar_chart("polar (amplitude and phase)", "Re [µm]", "Im [µm]", polar_series);
    svg_grid(&[amplitude, phase, polar], 1, WIDTH, 320, &look.title)
}

/// A general system's unbalance response (its series share one linear response): the orbit's
/// major and minor semi-axes at the output, dots where it whirls backward (between the
/// criticals of an anisotropic machine).
fn unbalance_ellipse(
    look: &Look,
    r: &UnbalanceResult,
    e: &crate::analysis::unbalance::Ellipse,
    rotor: &Rotor,
) -> String {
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
    let output = r
        .series
        .first()
        .map_or(String::new(), |s| place_name(rotor, &s.output, s.output_node));
    let mut c = chart(
        &format!("orbit at {output}"),
        "spin speed [rpm]",
        "orbit semi-axes [µm]",
        series,
    );
    amplitude_axis(&mut c, look.amplitude_scale);
    c.notes = peaks
        .iter()
        .map(|p| Note {
            at: (p.speed_rpm, p.amplitude_m * 1e6),
            text: peak_text(&format!("{} rpm", sig(p.speed_rpm, 4)), p.q_factor),
        })
        .collect();
    svg_grid(&[c], 1, WIDTH, 340, &look.title)
}

/// A mesh field in words: `plate.elements` → `elements in plate`.
fn field_name(path: &str) -> String {
    match path.split_once('.') {
        Some((element, "elements")) => format!("elements in {element}"),
        Some((element, field)) => format!("{field} of {element}"),
        None => path.to_string(),
    }
}

/// Each mode's change from its value on the finest mesh, in per cent, against the mesh field:
/// one panel for all modes (their frequencies differ by decades, their convergence does not).
fn convergence(title: &str, r: &ConvergenceResult) -> String {
    let count = r.frequencies_hz.first().map_or(0, Vec::len);
    let finest = (0..r.values.len())
        .max_by_key(|&i| r.values[i])
        .and_then(|i| r.frequencies_hz.get(i));
    let series: Vec<Series> = (0..count)
        .map(|k| {
            let reference = finest.map_or(f64::NAN, |f| f[k]);
            let points: Vec<(f64, f64)> = r
                .values
                .iter()
                .zip(&r.frequencies_hz)
                .map(|(v, f)| (*v as f64, 100.0 * (f[k] / reference - 1.0)))
                .collect();
            Series {
                label: format!("mode {} ({} Hz)", k + 1, sig(reference, 5)),
                points,
                mark: Mark::nth_line(k),
                color: k,
            }
        })
        .collect();
    let dots: Vec<Series> = series
        .iter()
        .map(|s| markers("", s.points.clone(), Mark::Dots, s.color))
        .collect();
    let c = chart(
        &format!("change from the finest mesh, {} rpm", sig(r.speed_rad_s * RPM, 5)),
        &format!("number of {}", field_name(&r.vary)),
        "Δf [%]",
        series.into_iter().chain(dots).collect(),
    );
    svg_grid(&[c], 1, WIDTH, 340, title)
}

/// The time span shown: the study's `plot_from`/`plot_to`, else `default`.
fn time_span(plot: PlotTime, default: (f64, f64)) -> (f64, f64) {
    let (from, to) = (plot.from.unwrap_or(default.0), plot.to.unwrap_or(default.1));
    if to > from {
        (from, to)
    } else {
        default
    }
}

/// One panel per voltage, stacked, like the paper's Fig. 10 (there side by side), on a common
/// y range; each drawn as its envelope (every step's least and greatest value per column).
fn impulse(look: &Look, r: &ImpulseResult, rotor: &Rotor) -> String {
    let peak = r.runs.iter().fold(0.0_f64, |m, run| m.max(run.peak_m)) * 1e6 * 1.05;
    let end = r
        .runs
        .iter()
        .filter_map(|run| run.time_s.last())
        .fold(0.0_f64, |a, b| a.max(*b));
    let span = time_span(look.plot_time, (0.0, round_up(end)));
    let voltages: Vec<f64> = r.runs.iter().map(|run| run.voltage_v).collect();
    let labels = voltage_labels(rotor, &voltages);
    let output = place_name(rotor, &r.output, r.output_node);
    let last = r.runs.len().saturating_sub(1);
    let charts: Vec<Chart> = r
        .runs
        .iter()
        .enumerate()
        .map(|(i, run)| {
            let band = &run.y_band;
            let micro = |v: &Vec<f64>| v.iter().map(|y| y * 1e6).collect::<Vec<_>>();
            let points = envelope(&run.time_s, &micro(&band.lo), &micro(&band.hi), span, COLUMNS);
            let (at, value) = band_peak(&run.time_s, &band.lo, &band.hi);
            let heading = match (i, labels[i].is_empty()) {
                (0, true) => format!("Y at {output}"),
                (0, false) => format!("Y at {output}, {}", labels[i]),
                _ => labels[i].clone(),
            };
            Chart {
                y_range: Some((-peak, peak)),
                x_range: Some(span),
                notes: vec![Note {
                    at: (at, value * 1e6),
                    text: format!("peak |Y| = {} µm", sig(run.peak_m * 1e6, 4)),
                }],
                ..chart(
                    &heading,
                    if i == last { "time [s]" } else { "" },
                    "Y [µm]",
                    vec![line(String::new(), points, i)],
                )
            }
        })
        .collect();
    svg_grid(&charts, 1, WIDTH, 220, &look.title)
}

/// A run's end as the axis shows it: up to three significant figures (a recording ends up to a
/// recording interval short of the duration).
fn round_up(end: f64) -> f64 {
    if !(end > 0.0 && end.is_finite()) {
        return end;
    }
    let unit = 10f64.powf(end.log10().floor() - 2.0);
    (end / unit - 1e-9).ceil() * unit
}

/// Where a band reaches farthest from zero: the time and the signed value.
fn band_peak(t: &[f64], lo: &[f64], hi: &[f64]) -> (f64, f64) {
    let mut best = (0.0_f64, 0.0_f64);
    for ((&t, &a), &b) in t.iter().zip(lo).zip(hi) {
        for v in [a, b] {
            if v.abs() > best.1.abs() {
                best = (t, v);
            }
        }
    }
    best
}

/// The controller's windows and decisions, as spans: where the summary averages (before the
/// controller starts and at the end), the controller's start, and an AI switching controller's
/// own averaging windows (r₀ at the starting voltage, r₁ after the trial step and t_d) and its
/// choice, from its settings (they fall on its sampling instants, within a period).
fn control_spans(r: &SimulateResult, rotor: &Rotor, end: f64) -> Vec<Span> {
    let (start, window) = (r.start_s, r.window_s);
    let mean = |m: Option<f64>| m.map_or(String::new(), |m| format!("mean {} µm", sig(m * 1e6, 3)));
    let mut spans = Vec::new();
    if start >= window {
        spans.push(Span {
            from: start - window,
            to: start,
            label: mean(r.summary.uncontrolled_mean_whirl_m),
            color: 7,
        });
    }
    let controller = r
        .controller
        .as_ref()
        .and_then(|name| rotor.controllers.iter().find(|c| &c.name == name));
    if let Some(c) = controller {
        spans.push(Span {
            from: start,
            to: start,
            label: "control on".into(),
            color: 3,
        });
        if let ControlLaw::AiSwitching { settle, window: w, .. } = c.law {
            let trial = start + w + settle;
            let choice = if r.summary.final_v_er_v > 0.0 { "max" } else { "0 V" };
            spans.push(Span {
                from: start,
                to: start + w,
                label: "r₀".into(),
                color: 2,
            });
            spans.push(Span {
                from: trial,
                to: trial + w,
                label: "r₁".into(),
                color: 2,
            });
            spans.push(Span {
                from: trial + w,
                to: trial + w,
                label: format!("choice: {choice}"),
                color: 3,
            });
        }
    }
    spans.push(Span {
        from: end - window,
        to: end,
        label: mean(r.summary.controlled_mean_whirl_m),
        color: 7,
    });
    spans
}

/// Whirl radius, control input and damper voltage against time (the paper's Figs. 17–19, 21),
/// each drawn as its envelope, the controller's windows and decisions marked; and the
/// fixed-frame orbit over the last averaging window, at equal scale.
fn simulate(look: &Look, r: &SimulateResult, rotor: &Rotor) -> String {
    let h = &r.recording;
    let b = &h.bands;
    let end = h.time_s.last().copied().unwrap_or(0.0);
    // By default from a little before the controller starts: a steady start is a flat line.
    let lead = (2.0 * r.window_s).max(0.25 * (end - r.start_s));
    let default_from = if r.start_s > 0.0 {
        (r.start_s - lead).max(0.0)
    } else {
        0.0
    };
    let span = time_span(look.plot_time, (default_from, round_up(end)));
    let scaled = |v: &[f64], k: f64| v.iter().map(|x| x * k).collect::<Vec<_>>();
    let curve = |band: &crate::sim::closed_loop::Band, k: f64| {
        envelope(&h.time_s, &scaled(&band.lo, k), &scaled(&band.hi, k), span, COLUMNS)
    };
    let spans = control_spans(r, rotor, end);
    let unlabelled: Vec<Span> = spans
        .iter()
        .map(|s| Span {
            label: String::new(),
            ..s.clone()
        })
        .collect();
    let output = place_name(rotor, &r.output, r.output_node);
    let panel = |title: &str, x: &str, y: &str, points, color, spans: &[Span]| Chart {
        x_range: Some(span),
        spans: spans.to_vec(),
        ..chart(title, x, y, vec![line(String::new(), points, color)])
    };
    let whirl = panel(
        &format!("whirl radius at {output}, {} rpm", sig(r.speed_rad_s * RPM, 4)),
        "",
        "r [µm]",
        curve(&b.whirl_radius_m, 1e6),
        0,
        &spans,
    );
    let control = panel("control input", "", "u [V]", curve(&b.control_v, 1.0), 1, &unlabelled);
    let voltage = panel(
        "damper voltage",
        "time [s]",
        "V_ER [kV]",
        curve(&b.v_er_v, 1e-3),
        2,
        &unlabelled,
    );
    let orbit_points: Vec<(f64, f64)> = h
        .orbit_y_m
        .iter()
        .zip(&h.orbit_z_m)
        .map(|(y, z)| (y * 1e6, z * 1e6))
        .collect();
    let orbit = polar_chart(
        &format!("orbit, last {} s (fixed frame)", sig(r.window_s, 3)),
        "Y [µm]",
        "Z [µm]",
        vec![line(String::new(), orbit_points, 3)],
    );
    let time = svg_grid(&[whirl, control, voltage], 1, WIDTH, 230, &look.title);
    let orbit = svg(&orbit, WIDTH, WIDTH);
    stack(&time, &orbit)
}

/// Two SVG documents one above the other, in one document.
fn stack(top: &str, bottom: &str) -> String {
    super::plot::stack(&[top, bottom])
}

/// Ranges of the same span on both axes, centred on the points (with equal aspect, a circle
/// is drawn round).
fn equal_spans(points: &[(f64, f64)]) -> Option<[(f64, f64); 2]> {
    let bounds = |f: fn(&(f64, f64)) -> f64| {
        points
            .iter()
            .map(f)
            .filter(|v| v.is_finite())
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
