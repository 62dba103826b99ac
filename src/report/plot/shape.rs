//! The data in normalised plot coordinates: points onto the axes, lines cut into visible runs, clipped to the plot.

use super::ranges::Axis;
use super::style::{color, Rgb};
use super::{Mark, Series};

/// A series in normalised plot coordinates (0..1 both ways, y up), clipped to the plot.
pub struct Shape {
    pub mark: Mark,
    pub color: Rgb,
    pub runs: Vec<Vec<(f64, f64)>>,
    pub points: Vec<(f64, f64)>,
}

pub fn to_axis((x, y): (f64, f64), log: bool) -> Option<(f64, f64)> {
    if !x.is_finite() || !y.is_finite() {
        return None;
    }
    if log {
        if y > 0.0 {
            let l = y.log10();
            l.is_finite().then_some((x, l))
        } else {
            None
        }
    } else {
        Some((x, y))
    }
}

/// Liang–Barsky: the part of the segment inside the unit square, as parameters `t0 ≤ t1`.
fn clip(p: (f64, f64), q: (f64, f64)) -> Option<(f64, f64)> {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (pk, qk) in [(-dx, p.0), (dx, 1.0 - p.0), (-dy, p.1), (dy, 1.0 - p.1)] {
        if pk == 0.0 {
            if qk < 0.0 {
                return None;
            }
        } else {
            let r = qk / pk;
            if pk < 0.0 {
                if r > t1 {
                    return None;
                }
                t0 = t0.max(r);
            } else {
                if r < t0 {
                    return None;
                }
                t1 = t1.min(r);
            }
        }
    }
    Some((t0, t1))
}

pub fn lerp(p: (f64, f64), q: (f64, f64), t: f64) -> (f64, f64) {
    if t <= 0.0 {
        p
    } else if t >= 1.0 {
        q
    } else {
        (p.0 + (q.0 - p.0) * t, p.1 + (q.1 - p.1) * t)
    }
}

/// The visible pieces of an unbroken run.
fn clip_run(run: &[(f64, f64)], out: &mut Vec<Vec<(f64, f64)>>) {
    let mut current: Vec<(f64, f64)> = Vec::new();
    for w in run.windows(2) {
        let (p, q) = (w[0], w[1]);
        match clip(p, q) {
            Some((t0, t1)) => {
                let (a, b) = (lerp(p, q, t0), lerp(p, q, t1));
                if current.is_empty() || t0 > 0.0 {
                    flush(&mut current, out);
                    current.push(a);
                }
                current.push(b);
                if t1 < 1.0 {
                    flush(&mut current, out);
                }
            }
            None => flush(&mut current, out),
        }
    }
    flush(&mut current, out);
}

fn flush(current: &mut Vec<(f64, f64)>, out: &mut Vec<Vec<(f64, f64)>>) {
    if current.len() >= 2 {
        out.push(std::mem::take(current));
    } else {
        current.clear();
    }
}

pub fn shape(series: &Series, points: &[Option<(f64, f64)>], x: &Axis, y: &Axis) -> Shape {
    let norm = |p: Option<(f64, f64)>| p.map(|(a, b)| (x.norm(a), y.norm(b)));
    let mut runs = Vec::new();
    let mut markers = Vec::new();
    match series.mark {
        Mark::Line | Mark::Dashed | Mark::Dotted | Mark::DashDot => {
            for run in points.split(Option::is_none) {
                let run: Vec<(f64, f64)> = run.iter().filter_map(|&p| norm(p)).collect();
                if run.len() >= 2 {
                    clip_run(&run, &mut runs);
                }
            }
        }
        Mark::Dots | Mark::Circles => {
            let inside = |v: f64| (-1e-9..=1.0 + 1e-9).contains(&v);
            markers = points
                .iter()
                .filter_map(|&p| norm(p))
                .filter(|&(u, v)| inside(u) && inside(v))
                .collect();
        }
    }
    Shape {
        mark: series.mark,
        color: color(series.color),
        runs,
        points: markers,
    }
}
