//! The Campbell diagram (the paper's Figs. 8 and 14): each tracked branch's frequency against spin
//! speed (forward solid, backward dashed, one colour per mode pair), the h·Ω excitation lines,
//! and hollow circles at the critical speeds (forward ones; a general system's backward and
//! mixed ones too, in a second colour).

use super::plot::{svg, Chart, Mark, Series};
use crate::analysis::campbell::CampbellResult;
use crate::analysis::Whirl;
use crate::number::sig;

const RPM: f64 = 60.0 / std::f64::consts::TAU;

pub fn figure(title: &str, r: &CampbellResult) -> String {
    let rpm: Vec<f64> = r.speeds_rad_s.iter().map(|w| w * RPM).collect();
    let mut series: Vec<Series> = Vec::new();
    // A general (anisotropic) system's branches carry their whirl per speed: they are numbered
    // in one sequence and tagged by their whirl at the first speed (F, B, M mixed, S standing).
    let general = r.branches.iter().any(|b| !b.whirls.is_empty());
    let (mut forward, mut backward) = (0usize, 0usize);
    for b in &r.branches {
        let (mark, index, tag) = match b.whirl {
            _ if general => {
                forward += 1;
                let (mark, tag) = match b.whirl {
                    Whirl::Backward => (Mark::Dashed, "B"),
                    Whirl::Mixed => (Mark::Line, "M"),
                    Whirl::Standing => (Mark::Line, "S"),
                    Whirl::Forward | Whirl::Real => (Mark::Line, "F"),
                };
                (mark, forward, tag)
            }
            Whirl::Backward => {
                backward += 1;
                (Mark::Dashed, backward, "B")
            }
            _ => {
                forward += 1;
                (Mark::Line, forward, "F")
            }
        };
        let points = rpm.iter().copied().zip(b.frequency_hz.iter().copied()).collect();
        series.push(Series {
            label: format!("{index}{tag}"),
            points,
            mark,
            color: index - 1,
        });
    }
    let top = r
        .branches
        .iter()
        .flat_map(|b| b.frequency_hz.iter().copied())
        .fold(0.0, f64::max);
    let last = r.speeds_rad_s.last().copied().unwrap_or(0.0);
    for h in &r.harmonics {
        // The h·Ω line, clipped to the diagram's frequency range.
        let end = (h * last / std::f64::consts::TAU).min(top * 1.05);
        let speed_at_end = end * std::f64::consts::TAU / h * RPM;
        series.push(Series {
            label: format!("{}×", sig(*h, 3)),
            points: vec![(0.0, 0.0), (speed_at_end, end)],
            mark: Mark::Dashed,
            color: 7,
        });
    }
    let critical: Vec<(f64, f64)> = r
        .critical_speeds
        .iter()
        .filter(|c| c.whirl == Whirl::Forward)
        .map(|c| (c.speed_rpm, c.frequency_hz))
        .collect();
    series.push(Series {
        label: "critical (forward)".into(),
        points: critical,
        mark: Mark::Circles,
        color: 3,
    });
    // On a general system unbalance excites backward (and mixed) whirl too.
    let other: Vec<(f64, f64)> = r
        .critical_speeds
        .iter()
        .filter(|c| c.whirl != Whirl::Forward)
        .map(|c| (c.speed_rpm, c.frequency_hz))
        .collect();
    if general && !other.is_empty() {
        series.push(Series {
            label: "critical (backward, mixed)".into(),
            points: other,
            mark: Mark::Circles,
            color: 0,
        });
    }
    let chart = Chart {
        title: title.to_string(),
        x_label: "spin speed [rpm]".into(),
        y_label: "frequency [Hz]".into(),
        series,
        y_log: false,
        x_range: Some((0.0, last * RPM)),
        y_range: Some((0.0, top * 1.05)),
        ..Chart::default()
    };
    svg(&chart, 900, 560)
}
