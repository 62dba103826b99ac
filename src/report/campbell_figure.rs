//! The Campbell diagram (the paper's Figs. 8 and 14): each tracked branch's frequency against spin
//! speed (forward solid, backward dashed; one colour per mode pair, or by logarithmic decrement),
//! the h·Ω excitation lines, and every crossing of a branch with a line (forward and backward)
//! marked and labelled with its speed.
//!
//! Branches are numbered from 1 in the order of `CampbellResult::branches`, as in the table, the
//! CSV and the JSON (`"number"`; a critical speed's `"branch"`).
//!
//! The frequency axis is the study's `frequency_axis` if given; else it runs from 0 to the top
//! of the branches that cluster from the bottom (see [`auto_top`]) or of the crossings if
//! higher: one pair far above the rest does not squeeze the diagram into its bottom tenth.

use super::plot::{svg_with, Chart, Item, Mark, Overlay, Series};
use crate::analysis::campbell::{Branch, CampbellResult, CriticalSpeed};
use crate::analysis::Whirl;
use crate::model::Settings;
use crate::number::sig;

const RPM: f64 = 60.0 / std::f64::consts::TAU;

/// A branch joins the axis's cluster when its lowest frequency is at most this times the highest
/// frequency of the branches below it.
const CLUSTER_GAP: f64 = 1.5;

/// Log-decrement classes: upper bounds, palette colours and legend words. API 684 (§2.8) asks
/// for δ ≥ 0.1 of every mode in the operating range.
const LOG_DEC_CLASSES: [(f64, usize, &str); 4] = [
    (0.0, 3, "δ < 0 (unstable)"),
    (0.1, 1, "0 ≤ δ < 0.1"),
    (0.5, 2, "0.1 ≤ δ < 0.5"),
    (f64::INFINITY, 0, "δ ≥ 0.5"),
];

/// A branch's whirl letter: F forward, B backward, M mixed, S standing (planar).
fn tag(w: Whirl) -> &'static str {
    match w {
        Whirl::Backward => "B",
        Whirl::Mixed => "M",
        Whirl::Standing => "S",
        Whirl::Forward | Whirl::Real => "F",
    }
}

fn mark(w: Whirl) -> Mark {
    if w == Whirl::Backward {
        Mark::Dashed
    } else {
        Mark::Line
    }
}

/// The palette colour of the k-th mode: any but the excitation lines' grey (7).
fn palette(k: usize) -> usize {
    let c = k % 9;
    if c >= 7 {
        c + 1
    } else {
        c
    }
}

/// The palette colour of each branch: an isotropic rotor's forward and backward branches of a
/// mode share one (the k-th forward branch and the k-th backward branch); a general system's
/// branches one each.
fn colours(r: &CampbellResult) -> Vec<usize> {
    let general = r.branches.iter().any(|b| !b.whirls.is_empty());
    let (mut forward, mut backward) = (0usize, 0usize);
    r.branches
        .iter()
        .enumerate()
        .map(|(i, b)| {
            palette(match b.whirl {
                _ if general => i,
                Whirl::Backward => {
                    backward += 1;
                    backward - 1
                }
                _ => {
                    forward += 1;
                    forward - 1
                }
            })
        })
        .collect()
}

/// The top of the frequency axis [Hz] from the branches: sorted by their lowest frequency, each
/// joins while that is at most [`CLUSTER_GAP`] × the highest frequency of those joined before;
/// the axis ends 5 % above the highest frequency of the cluster, or of the crossings if higher.
pub fn auto_top(r: &CampbellResult) -> f64 {
    let span = |b: &Branch| {
        b.frequency_hz
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(lo, hi), f| (lo.min(*f), hi.max(*f)))
    };
    let mut spans: Vec<(f64, f64)> = r.branches.iter().map(span).collect();
    spans.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut top = 0.0f64;
    for (lo, hi) in spans {
        if top > 0.0 && lo > CLUSTER_GAP * top {
            break;
        }
        top = top.max(hi);
    }
    let crossings = r.critical_speeds.iter().map(|c| c.frequency_hz).fold(0.0, f64::max);
    let top = top.max(crossings) * 1.05;
    if top > 0.0 {
        top
    } else {
        1.0
    }
}

/// How the diagram is drawn: the study's `frequency_axis` and `color_by`.
#[derive(Clone, Copy, Debug, Default)]
pub struct View {
    /// (low, high) [rad/s]; `None`: [`auto_top`].
    pub frequency_axis: Option<(f64, f64)>,
    pub color_by_log_dec: bool,
}

impl View {
    /// A Campbell study's view (the default for any other settings).
    pub fn of(settings: &Settings) -> View {
        match settings {
            Settings::Campbell(c) => View {
                frequency_axis: c.frequency_axis,
                color_by_log_dec: c.color_by_log_dec,
            },
            _ => View::default(),
        }
    }
}

/// The figure of `r`, drawn as `settings` ask (axis, colours).
pub fn figure(title: &str, r: &CampbellResult, settings: &View) -> String {
    let rpm: Vec<f64> = r.speeds_rad_s.iter().map(|w| w * RPM).collect();
    let last = r.speeds_rad_s.last().copied().unwrap_or(0.0);
    let (bottom, top) = match settings.frequency_axis {
        Some((lo, hi)) => (lo / std::f64::consts::TAU, hi / std::f64::consts::TAU),
        None => (0.0, auto_top(r)),
    };
    let mut series: Vec<Series> = Vec::new();
    let mut overlay = Overlay::default();
    if settings.color_by_log_dec {
        log_dec_series(r, &rpm, &mut series, &mut overlay, top);
    } else {
        let colour = colours(r);
        for (i, b) in r.branches.iter().enumerate() {
            let off = b.frequency_hz.iter().all(|f| *f > top || *f < bottom);
            let note = if off {
                format!(" (off scale, {} Hz)", sig(b.frequency_hz[0], 3))
            } else {
                String::new()
            };
            series.push(Series {
                label: format!("{} {}{note}", i + 1, tag(b.whirl)),
                points: rpm.iter().copied().zip(b.frequency_hz.iter().copied()).collect(),
                mark: mark(b.whirl),
                color: colour[i],
            });
        }
    }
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
    let point = |c: &CriticalSpeed| (c.speed_rpm, c.frequency_hz);
    let forward: Vec<&CriticalSpeed> = r.critical_speeds.iter().filter(|c| c.whirl == Whirl::Forward).collect();
    let other: Vec<&CriticalSpeed> = r.critical_speeds.iter().filter(|c| c.whirl != Whirl::Forward).collect();
    series.push(Series {
        label: "critical speed, forward".into(),
        points: forward.iter().map(|c| point(c)).collect(),
        mark: Mark::Circles,
        color: 3,
    });
    if !other.is_empty() {
        series.push(Series {
            label: if other.iter().any(|c| c.whirl != Whirl::Backward) {
                "critical speed, backward or mixed".into()
            } else {
                "critical speed, backward".into()
            },
            points: other.iter().map(|c| point(c)).collect(),
            mark: Mark::Circles,
            color: 9,
        });
    }
    overlay.items.extend(crossing_labels(r, (last * RPM, top - bottom)));
    let chart = Chart {
        title: title.to_string(),
        x_label: "spin speed [rpm]".into(),
        y_label: "frequency [Hz]".into(),
        series,
        y_log: false,
        x_range: Some((0.0, last * RPM)),
        y_range: Some((bottom, top)),
        ..Chart::default()
    };
    svg_with(&chart, 900, 560, &overlay)
}

/// A label per crossing, `F 2827 rpm`; crossings closer than 1.5 % of both axes' spans share one
/// (`B 2823, F 2827 rpm`), in speed order.
fn crossing_labels(r: &CampbellResult, (speed_span, frequency_span): (f64, f64)) -> Vec<Item> {
    let mut groups: Vec<Vec<&CriticalSpeed>> = Vec::new();
    for c in &r.critical_speeds {
        let near = |g: &Vec<&CriticalSpeed>| {
            g.iter().any(|d| {
                (d.speed_rpm - c.speed_rpm).abs() < 0.015 * speed_span
                    && (d.frequency_hz - c.frequency_hz).abs() < 0.015 * frequency_span
            })
        };
        match groups.iter_mut().find(|g| near(g)) {
            Some(g) => g.push(c),
            None => groups.push(vec![c]),
        }
    }
    groups
        .into_iter()
        .map(|g| {
            let parts: Vec<String> = g
                .iter()
                .map(|c| format!("{} {}", tag(c.whirl), sig(c.speed_rpm, 4)))
                .collect();
            let at = g[0];
            let colour = if g.iter().all(|c| c.whirl == Whirl::Forward) {
                3
            } else {
                9
            };
            Item::Label {
                at: (at.speed_rpm, at.frequency_hz),
                text: format!("{} rpm", parts.join(", ")),
                color: if g.len() > 1 { 7 } else { colour },
            }
        })
        .collect()
}

/// The log-decrement class of `d`.
fn class(d: f64) -> usize {
    LOG_DEC_CLASSES
        .iter()
        .position(|(hi, _, _)| d < *hi)
        .unwrap_or(LOG_DEC_CLASSES.len() - 1)
}

/// Branches coloured by log-decrement class: each run of one class a series (a run ends where
/// the class changes, at the speed interpolated to the class bound), the classes and the line
/// styles in the legend, each branch's number at its end.
fn log_dec_series(r: &CampbellResult, rpm: &[f64], series: &mut Vec<Series>, overlay: &mut Overlay, top: f64) {
    for (i, b) in r.branches.iter().enumerate() {
        let points: Vec<(f64, f64)> = rpm.iter().copied().zip(b.frequency_hz.iter().copied()).collect();
        let classes: Vec<usize> = b.log_dec.iter().map(|d| class(*d)).collect();
        let mut run: Vec<(f64, f64)> = Vec::new();
        for k in 0..points.len() {
            run.push(points[k]);
            let next = classes.get(k + 1).copied();
            if next.is_some_and(|n| n != classes[k]) || k + 1 == points.len() {
                if let Some(n) = next {
                    // The class bound between the two speeds, linearly.
                    let bound = LOG_DEC_CLASSES[classes[k].min(n)].0;
                    let (d0, d1) = (b.log_dec[k], b.log_dec[k + 1]);
                    let t = if (d1 - d0).abs() > 0.0 {
                        ((bound - d0) / (d1 - d0)).clamp(0.0, 1.0)
                    } else {
                        0.5
                    };
                    let (p, q) = (points[k], points[k + 1]);
                    run.push((p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1)));
                }
                let start = *run.last().unwrap_or(&points[k]);
                series.push(Series {
                    label: String::new(),
                    points: std::mem::take(&mut run),
                    mark: mark(b.whirl),
                    color: LOG_DEC_CLASSES[classes[k]].1,
                });
                if next.is_some() {
                    run.push(start);
                }
            }
        }
        if let Some(&(x, f)) = points.iter().rev().find(|p| p.1 <= top) {
            overlay.items.push(Item::Label {
                at: (x, f),
                text: format!("{} {}", i + 1, tag(b.whirl)),
                color: 7,
            });
        }
    }
    for (_, colour, words) in LOG_DEC_CLASSES {
        series.push(Series {
            label: format!("log dec {words}"),
            points: Vec::new(),
            mark: Mark::Line,
            color: colour,
        });
    }
    for (words, m) in [("forward branch", Mark::Line), ("backward branch", Mark::Dashed)] {
        series.push(Series {
            label: words.into(),
            points: Vec::new(),
            mark: m,
            color: 7,
        });
    }
}
