//! CSV of each result: one header line, then rows; full precision, SI units in the column names.

use std::fmt::Write;

use crate::analysis::study::StudyResult;
use crate::report::tables::whirl_word;

pub fn csv(result: &StudyResult) -> String {
    let mut out = String::new();
    match result {
        StudyResult::Modes(r) => {
            out.push_str("mode,frequency_hz,damped_frequency_hz,damping_ratio,log_dec,time_constant_s,whirl\n");
            for (i, m) in r.modes.iter().enumerate() {
                let o = |x: Option<f64>| x.map_or(String::new(), |v| v.to_string());
                let _ = writeln!(
                    out,
                    "{},{},{},{},{},{},{}",
                    i + 1,
                    m.frequency_hz,
                    m.damped_frequency_hz,
                    m.damping_ratio,
                    o(m.log_dec),
                    o(m.time_constant_s),
                    whirl_word(m.whirl)
                );
            }
        }
        StudyResult::Campbell(r) => {
            out.push_str("speed_rad_s");
            for (i, b) in r.branches.iter().enumerate() {
                let _ = write!(out, ",branch{}_{}_hz", i + 1, whirl_word(b.whirl));
            }
            out.push('\n');
            for (k, w) in r.speeds_rad_s.iter().enumerate() {
                let _ = write!(out, "{w}");
                for b in &r.branches {
                    let _ = write!(out, ",{}", b.frequency_hz[k]);
                }
                out.push('\n');
            }
        }
        StudyResult::Frf(r) => columns(
            &mut out,
            "frequency_hz,re_m_per_n,im_m_per_n,magnitude_m_per_n,magnitude_db,phase_rad",
            &[
                &r.frequencies_hz,
                &r.re,
                &r.im,
                &r.magnitude_m_per_n,
                &r.magnitude_db,
                &r.phase_rad,
            ],
        ),
        StudyResult::Unbalance(r) => {
            out.push_str("speed_rad_s");
            for s in &r.series {
                let v = s.voltage_v;
                let _ = write!(out, ",amplitude_m_{v}V,phase_rad_{v}V,branch_{v}V");
            }
            out.push('\n');
            for (i, w) in r.speeds_rad_s.iter().enumerate() {
                let _ = write!(out, "{w}");
                for s in &r.series {
                    let branch = serde_json::to_value(s.branch[i])
                        .ok()
                        .and_then(|v| v.as_str().map(str::to_string))
                        .unwrap_or_default();
                    let _ = write!(out, ",{},{},{}", s.amplitude_m[i], s.phase_rad[i], branch);
                }
                out.push('\n');
            }
        }
        StudyResult::Impulse(r) => {
            out.push_str("time_s");
            for run in &r.runs {
                let _ = write!(out, ",y_m_{}V", run.voltage_v);
            }
            out.push('\n');
            let times = r.runs.first().map_or(&[][..], |run| &run.time_s[..]);
            for (i, t) in times.iter().enumerate() {
                let _ = write!(out, "{t}");
                for run in &r.runs {
                    let _ = write!(out, ",{}", run.y_m[i]);
                }
                out.push('\n');
            }
        }
        StudyResult::Simulate(r) => {
            let h = &r.recording;
            columns(
                &mut out,
                "time_s,whirl_radius_m,y_m,z_m,control_v,v_er_v",
                &[&h.time_s, &h.whirl_radius_m, &h.y_m, &h.z_m, &h.control_v, &h.v_er_v],
            );
        }
        StudyResult::Convergence(r) => {
            let count = r.frequencies_hz.first().map_or(0, Vec::len);
            out.push_str("value");
            for k in 1..=count {
                let _ = write!(out, ",mode{k}_hz");
            }
            out.push('\n');
            for (v, f) in r.values.iter().zip(&r.frequencies_hz) {
                let _ = write!(out, "{v}");
                for x in f {
                    let _ = write!(out, ",{x}");
                }
                out.push('\n');
            }
        }
    }
    out
}

/// A header line, then one row per index of the equal-length `columns`.
fn columns(out: &mut String, header: &str, columns: &[&[f64]]) {
    let _ = writeln!(out, "{header}");
    for i in 0..columns.first().map_or(0, |c| c.len()) {
        let row: Vec<String> = columns.iter().map(|c| c[i].to_string()).collect();
        let _ = writeln!(out, "{}", row.join(","));
    }
}
