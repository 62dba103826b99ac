//! CSV of each result. Its columns are named as the result's JSON keys (snake_case, the SI unit
//! as the name's last words: `frequency_hz`, `amplitude_m`, `re_m_per_n`); a study with several
//! series (Campbell branches, voltages, mesh values) is written long, one row per series and
//! point, with the series' key as a column (`voltage_v`), so a column name never carries a value.
//! Before the header, `# key: value` lines give what the file is (study, kind, rotor, version and
//! the result's top-level settings, as in its JSON) and `# units:` the unit of each column; a
//! reader skips them as comments (pandas: `read_csv(path, comment='#')`). Numbers are written as
//! in the JSON: the shortest text that reads back as the same double.

use std::fmt::Write;

use serde_json::Value;

use crate::analysis::study::StudyResult;
use crate::report::tables::whirl_word;

/// The CSV of `result`, whose JSON document (`report::json::document`) is `document`.
pub fn csv(result: &StudyResult, document: &Value) -> String {
    let mut out = String::new();
    metadata(&mut out, document);
    match result {
        StudyResult::Modes(r) => {
            header(
                &mut out,
                &[
                    Col::number("mode"),
                    Col::number("frequency_hz"),
                    Col::number("damped_frequency_hz"),
                    Col::number("damping_ratio"),
                    Col::number("log_dec"),
                    Col::number("time_constant_s"),
                    Col::word("whirl"),
                ],
            );
            for (i, m) in r.modes.iter().enumerate() {
                let o = |x: Option<f64>| x.map_or(String::new(), num);
                let _ = writeln!(
                    out,
                    "{},{},{},{},{},{},{}",
                    i + 1,
                    num(m.frequency_hz),
                    num(m.damped_frequency_hz),
                    num(m.damping_ratio),
                    o(m.log_dec),
                    o(m.time_constant_s),
                    whirl_word(m.whirl)
                );
            }
        }
        StudyResult::Campbell(r) => {
            header(
                &mut out,
                &[
                    Col::number("branch"),
                    Col::word("whirl"),
                    Col::number("speed_rad_s"),
                    Col::number("speed_rpm"),
                    Col::number("frequency_hz"),
                    Col::number("log_dec"),
                ],
            );
            for (i, b) in r.branches.iter().enumerate() {
                for (k, w) in r.speeds_rad_s.iter().enumerate() {
                    // A general system's branch has a whirl per speed; an isotropic one keeps its own.
                    let whirl = b.whirls.get(k).copied().unwrap_or(b.whirl);
                    let _ = writeln!(
                        out,
                        "{},{},{},{},{},{}",
                        i + 1,
                        whirl_word(whirl),
                        num(*w),
                        num(super::json::to_rpm(*w)),
                        num(b.frequency_hz[k]),
                        num(b.log_dec[k])
                    );
                }
            }
        }
        StudyResult::Frf(r) => columns(
            &mut out,
            &[
                ("frequency_hz", &r.frequencies_hz),
                ("re_m_per_n", &r.re),
                ("im_m_per_n", &r.im),
                ("magnitude_m_per_n", &r.magnitude_m_per_n),
                ("magnitude_db", &r.magnitude_db),
                ("phase_rad", &r.phase_rad),
            ],
        ),
        StudyResult::Unbalance(r) => {
            let damper = r.series.iter().any(|s| !s.damper_amplitude_m.is_empty());
            let mut cols = vec![
                Col::number("voltage_v"),
                Col::number("speed_rad_s"),
                Col::number("speed_rpm"),
                Col::number("amplitude_m"),
                Col::number("phase_rad"),
                Col::word("branch"),
            ];
            if damper {
                cols.push(Col::number("damper_amplitude_m"));
            }
            header(&mut out, &cols);
            for s in &r.series {
                for (i, w) in r.speeds_rad_s.iter().enumerate() {
                    let branch = serde_json::to_value(s.branch[i])
                        .ok()
                        .and_then(|v| v.as_str().map(str::to_string))
                        .unwrap_or_default();
                    let _ = write!(
                        out,
                        "{},{},{},{},{},{branch}",
                        num(s.voltage_v),
                        num(*w),
                        num(super::json::to_rpm(*w)),
                        num(s.amplitude_m[i]),
                        num(s.phase_rad[i])
                    );
                    if damper {
                        let _ = write!(
                            out,
                            ",{}",
                            s.damper_amplitude_m.get(i).map_or(String::new(), |x| num(*x))
                        );
                    }
                    out.push('\n');
                }
            }
        }
        StudyResult::Impulse(r) => {
            header(
                &mut out,
                &[Col::number("voltage_v"), Col::number("time_s"), Col::number("y_m")],
            );
            for run in &r.runs {
                for (t, y) in run.time_s.iter().zip(&run.y_m) {
                    let _ = writeln!(out, "{},{},{}", num(run.voltage_v), num(*t), num(*y));
                }
            }
        }
        StudyResult::Simulate(r) => {
            let h = &r.recording;
            columns(
                &mut out,
                &[
                    ("time_s", &h.time_s),
                    ("whirl_radius_m", &h.whirl_radius_m),
                    ("y_m", &h.y_m),
                    ("z_m", &h.z_m),
                    ("control_v", &h.control_v),
                    ("v_er_v", &h.v_er_v),
                ],
            );
        }
        StudyResult::Convergence(r) => {
            header(
                &mut out,
                &[Col::number("value"), Col::number("mode"), Col::number("frequency_hz")],
            );
            for (v, f) in r.values.iter().zip(&r.frequencies_hz) {
                for (k, x) in f.iter().enumerate() {
                    let _ = writeln!(out, "{v},{},{}", k + 1, num(*x));
                }
            }
        }
    }
    out
}

/// A number as the JSON writes it: the shortest decimal that parses back to the same double
/// (`0.1`, `1e-7`, `25.0`); empty for a non-finite one, which the run's guard never lets through.
pub fn num(x: f64) -> String {
    serde_json::Number::from_f64(x).map_or(String::new(), |n| n.to_string())
}

/// The document's identity first (`study`, `kind`, `rotor`, `version`), then its other top-level
/// numbers and words (settings such as `speed_rpm`, `input_node`), one `# key: value` line each.
fn metadata(out: &mut String, document: &Value) {
    const FIRST: [&str; 4] = ["study", "kind", "rotor", "version"];
    let Value::Object(map) = document else { return };
    let scalar = |v: &Value| match v {
        Value::String(s) => Some(s.clone()),
        Value::Number(n) => Some(n.to_string()),
        Value::Bool(b) => Some(b.to_string()),
        _ => None,
    };
    let first = FIRST.iter().filter_map(|k| map.get_key_value(*k));
    let rest = map.iter().filter(|(k, _)| !FIRST.contains(&k.as_str()));
    for (key, value) in first.chain(rest) {
        if let Some(text) = scalar(value) {
            // One line per key: a value never holds a line break (names are identifiers).
            let _ = writeln!(out, "# {key}: {}", text.replace(['\n', '\r'], " "));
        }
    }
}

/// A column: its name, and whether it holds numbers (unit from the name) or words.
struct Col {
    name: &'static str,
    words: bool,
}

impl Col {
    fn number(name: &'static str) -> Col {
        Col { name, words: false }
    }

    fn word(name: &'static str) -> Col {
        Col { name, words: true }
    }
}

/// `# units:` (each column's, in order), then the header line.
fn header(out: &mut String, cols: &[Col]) {
    let units: Vec<&str> = cols
        .iter()
        .map(|c| if c.words { "-" } else { unit_of(c.name) })
        .collect();
    let names: Vec<&str> = cols.iter().map(|c| c.name).collect();
    let _ = writeln!(out, "# units: {}", units.join(","));
    let _ = writeln!(out, "{}", names.join(","));
}

/// The unit a numeric column's name ends in (docs/language.md § Data files); `1` for a
/// dimensionless number or a count.
pub fn unit_of(name: &str) -> &'static str {
    const SUFFIXES: [(&str, &str); 11] = [
        ("_m_per_n", "m/N"),
        ("_rad_s", "rad/s"),
        ("_kg_m", "kg*m"),
        ("_n_s", "N*s"),
        ("_rpm", "rpm"),
        ("_hz", "Hz"),
        ("_db", "dB"),
        ("_rad", "rad"),
        ("_s", "s"),
        ("_m", "m"),
        ("_v", "V"),
    ];
    SUFFIXES
        .iter()
        .find(|(suffix, _)| name.ends_with(suffix))
        .map_or("1", |(_, unit)| unit)
}

/// `# units:` and a header line, then one row per index of the equal-length columns.
fn columns(out: &mut String, columns: &[(&'static str, &[f64])]) {
    let cols: Vec<Col> = columns.iter().map(|(name, _)| Col::number(name)).collect();
    header(out, &cols);
    for i in 0..columns.first().map_or(0, |c| c.1.len()) {
        let row: Vec<String> = columns.iter().map(|c| num(c.1[i])).collect();
        let _ = writeln!(out, "{}", row.join(","));
    }
}
