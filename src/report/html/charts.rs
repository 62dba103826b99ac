//! What the page's interactive charts draw, per study kind: a list of chart specifications for
//! `assets/chart.js`, `{ "title", "x": axis, "y": axis, "equal", "series": [ { "name", "style",
//! "x": [...], "y": [...], "color" (optional) } ] }`, `style` one of `line`, `dash`, `markers`,
//! `line+markers`, an axis being `{ "label", "unit", "log", "toggle", "range" (optional: the
//! first view, else the data's extent) }` (`toggle`: the reader may switch linear/log). Values are in the units the labels name (µm, degrees,
//! rpm), rounded to 6 significant figures: the page is for reading; the data files keep every
//! digit.

use serde_json::{json, Value};

use crate::analysis::campbell::CampbellResult;
use crate::analysis::study::StudyResult;
use crate::report::tables::whirl_word;

/// The charts of a result (none for `modes`: its figure and table say it all).
pub fn charts(result: &StudyResult) -> Vec<Value> {
    match result {
        StudyResult::Modes(_) => Vec::new(),
        StudyResult::Campbell(r) => vec![campbell(r)],
        StudyResult::Frf(r) => {
            let peaks_f: Vec<f64> = r.peaks.iter().map(|p| p.frequency_hz).collect();
            let peaks_a: Vec<f64> = r.peaks.iter().map(|p| p.amplitude).collect();
            let peaks_p: Vec<f64> = r.peaks.iter().map(|p| p.phase_rad.to_degrees()).collect();
            let phase: Vec<f64> = r.phase_rad.iter().map(|p| p.to_degrees()).collect();
            let (f, magnitude) = through(&r.frequencies_hz, &r.magnitude_m_per_n, &peaks_f, &peaks_a);
            let (_, phase) = through(&r.frequencies_hz, &phase, &peaks_f, &peaks_p);
            let frequency = axis("Frequency", "Hz", false);
            vec![
                chart(
                    "Receptance magnitude",
                    frequency.clone(),
                    toggled(axis("|H|", "m/N", true)),
                    vec![
                        series("|H|", "line", &f, &magnitude),
                        series("peaks", "markers", &peaks_f, &peaks_a),
                    ],
                ),
                chart(
                    "Receptance phase",
                    frequency,
                    axis("Phase", "deg", false),
                    vec![
                        series("phase", "line", &f, &phase),
                        series("peaks", "markers", &peaks_f, &peaks_p),
                    ],
                ),
            ]
        }
        StudyResult::Unbalance(r) => {
            let rpm: Vec<f64> = r.speeds_rad_s.iter().map(|w| rpm(*w)).collect();
            let output = r.series.first().map_or("", |s| s.output.as_str());
            let mut amplitude = Vec::new();
            let mut phase = Vec::new();
            for s in &r.series {
                let name = format!("{} V", crate::number::sig(s.voltage_v, 6));
                let px: Vec<f64> = s.peaks.iter().map(|p| p.speed_rpm).collect();
                let pa: Vec<f64> = s.peaks.iter().map(|p| p.amplitude_m).collect();
                let pp: Vec<f64> = s.peaks.iter().map(|p| p.phase_rad.to_degrees()).collect();
                let (x, a) = through(&rpm, &s.amplitude_m, &px, &pa);
                amplitude.push(series(&name, "line", &x, &micro(&a)));
                let deg: Vec<f64> = s.phase_rad.iter().map(|p| p.to_degrees()).collect();
                let (x, deg) = through(&rpm, &deg, &px, &pp);
                phase.push(series(&name, "line", &x, &deg));
            }
            let (px, py): (Vec<f64>, Vec<f64>) = r
                .series
                .iter()
                .flat_map(|s| s.peaks.iter().map(|p| (p.speed_rpm, p.amplitude_m * 1e6)))
                .unzip();
            if !px.is_empty() {
                amplitude.push(series("peaks", "markers", &px, &py));
            }
            let speed = axis("Speed", "rpm", false);
            vec![
                chart(
                    &format!("Unbalance response at {output}"),
                    speed.clone(),
                    toggled(axis("Amplitude", "µm", true)),
                    amplitude,
                ),
                chart(&format!("Phase at {output}"), speed, axis("Phase", "deg", false), phase),
            ]
        }
        StudyResult::Impulse(r) => {
            let runs = r
                .runs
                .iter()
                .map(|run| {
                    let name = format!("{} V", crate::number::sig(run.voltage_v, 6));
                    series(&name, "line", &run.time_s, &micro(&run.y_m))
                })
                .collect();
            vec![chart(
                &format!("Impulse response at {}", r.output),
                axis("Time", "s", false),
                axis("Displacement", "µm", false),
                runs,
            )]
        }
        StudyResult::Simulate(r) => {
            let h = &r.recording;
            let time = axis("Time", "s", false);
            let mut orbit = chart(
                &format!("Orbit at {} (last window)", r.output),
                axis("y", "µm", false),
                axis("z", "µm", false),
                vec![series("orbit", "line", &micro(&h.orbit_y_m), &micro(&h.orbit_z_m))],
            );
            orbit["equal"] = true.into();
            vec![
                chart(
                    &format!("Whirl radius at {}", r.output),
                    time.clone(),
                    axis("Whirl radius", "µm", false),
                    vec![series("whirl radius", "line", &h.time_s, &micro(&h.whirl_radius_m))],
                ),
                chart(
                    "Control and damper voltage",
                    time,
                    axis("Voltage", "V", false),
                    vec![
                        series("command", "line", &h.time_s, &h.control_v),
                        series("V_ER", "line", &h.time_s, &h.v_er_v),
                    ],
                ),
                orbit,
            ]
        }
        StudyResult::Convergence(r) => {
            let values: Vec<f64> = r.values.iter().map(|v| *v as f64).collect();
            let count = r.frequencies_hz.first().map_or(0, Vec::len);
            let modes = (0..count)
                .map(|k| {
                    let f: Vec<f64> = r.frequencies_hz.iter().map(|row| row[k]).collect();
                    series(&format!("mode {}", k + 1), "line+markers", &values, &f)
                })
                .collect();
            vec![chart(
                &format!("Natural frequencies against {}", r.vary),
                axis(&r.vary, "", false),
                axis("Frequency", "Hz", false),
                modes,
            )]
        }
    }
}

fn campbell(r: &CampbellResult) -> Value {
    let rpm: Vec<f64> = r.speeds_rad_s.iter().map(|w| rpm(*w)).collect();
    let mut lines: Vec<Value> = r
        .branches
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let name = format!("branch {} ({})", i + 1, whirl_word(b.whirl));
            let style = if b.whirl == crate::analysis::Whirl::Backward {
                "dash"
            } else {
                "line"
            };
            series(&name, style, &rpm, &b.frequency_hz)
        })
        .collect();
    let (lo, hi) = (rpm.first().copied().unwrap_or(0.0), rpm.last().copied().unwrap_or(0.0));
    for h in &r.harmonics {
        let name = format!("{}×", crate::number::sig(*h, 6));
        let mut line = series(&name, "dash", &[lo, hi], &[h * lo / 60.0, h * hi / 60.0]);
        line["color"] = "#444".into();
        lines.push(line);
    }
    let (cx, cy): (Vec<f64>, Vec<f64>) = r.critical_speeds.iter().map(|c| (c.speed_rpm, c.frequency_hz)).unzip();
    if !cx.is_empty() {
        let mut marks = series("critical speeds", "markers", &cx, &cy);
        marks["color"] = "#000".into();
        lines.push(marks);
    }
    // The first view: up to a quarter above the highest order line and crossing, where the
    // critical speeds are read (the whole range of the branches is a button away).
    let top = r
        .harmonics
        .iter()
        .map(|h| h * hi / 60.0)
        .chain(cy.iter().copied())
        .fold(0.0, f64::max);
    let mut frequency = axis("Frequency", "Hz", false);
    if top > 0.0 {
        frequency["range"] = json!([0.0, 1.25 * top]);
    }
    chart("Campbell diagram", axis("Speed", "rpm", false), frequency, lines)
}

/// A curve `(x, y)` (x ascending) with the refined peaks `(px, py)` put in their place, so the
/// line reaches each peak instead of the grid's nearest point.
fn through(x: &[f64], y: &[f64], px: &[f64], py: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let mut points: Vec<(f64, f64)> = x.iter().copied().zip(y.iter().copied()).collect();
    points.extend(px.iter().copied().zip(py.iter().copied()));
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    points.into_iter().unzip()
}

fn chart(title: &str, x: Value, y: Value, series: Vec<Value>) -> Value {
    json!({ "title": title, "x": x, "y": y, "equal": false, "series": series })
}

fn axis(label: &str, unit: &str, log: bool) -> Value {
    json!({ "label": label, "unit": unit, "log": log, "toggle": false })
}

/// An axis the reader may switch between linear and log.
fn toggled(mut axis: Value) -> Value {
    axis["toggle"] = true.into();
    axis
}

fn series(name: &str, style: &str, x: &[f64], y: &[f64]) -> Value {
    json!({ "name": name, "style": style, "x": rounded(x), "y": rounded(y) })
}

/// Each value to 6 significant figures (the page's numbers are read, not computed with).
fn rounded(values: &[f64]) -> Vec<f64> {
    values
        .iter()
        .map(|v| format!("{v:.5e}").parse().unwrap_or(*v))
        .collect()
}

fn micro(values: &[f64]) -> Vec<f64> {
    values.iter().map(|v| v * 1e6).collect()
}

fn rpm(w: f64) -> f64 {
    w * 60.0 / std::f64::consts::TAU
}
