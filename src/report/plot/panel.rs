//! One panel: a chart made ready to lay out (cleaned texts, axes, clipped data), and drawn.

use super::canvas::{Anchor, Canvas};
use super::layout::{gap, pad, Frame, Layout, TICK};
use super::legend::{Legend, Placement};
use super::ranges::{auto_linear, auto_log, min_max, settle, user_range, Axis};
use super::shape::{shape, to_axis, Shape};
use super::style::{
    circle_radius, color, dot_radius, Dash, Fonts, Rgb, FRAME, GRID, GRID_MINOR, INK, MUTED, THIN, WHITE,
};
use super::text::{clean, fit, text_width};
use super::{Chart, Mark};

/// A chart made ready to lay out: cleaned texts, axes, the data clipped to the plot.
pub struct Panel {
    pub frame: Frame,
    pub fonts: Fonts,
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_axis: Axis,
    pub y_axis: Axis,
    pub shapes: Vec<Shape>,
    pub legend: Legend,
    pub has_data: bool,
    pub equal_aspect: bool,
    /// Notes in view: normalised position and text.
    pub notes: Vec<((f64, f64), String)>,
    /// Spans in view: normalised x interval, label, colour.
    pub spans: Vec<((f64, f64), String, Rgb)>,
}

fn mentions_degrees(label: &str) -> bool {
    label.contains('°') || label.to_lowercase().contains("deg")
}

/// Every value is a whole number (and there is one).
fn integral(mut values: impl Iterator<Item = f64>) -> bool {
    let mut any = false;
    values.all(|v| {
        any = true;
        v.fract() == 0.0
    }) && any
}

pub fn prepare(chart: &Chart, frame: Frame, fonts: Fonts) -> Panel {
    let data: Vec<Vec<Option<(f64, f64)>>> = chart
        .series
        .iter()
        .map(|s| s.points.iter().map(|&p| to_axis(p, chart.y_log)).collect())
        .collect();
    let all = || data.iter().flatten().filter_map(|p| *p);
    let has_data = all().next().is_some();
    // Lines span the x range exactly (a sweep from 0 to 10 000 rpm fills the width); markers
    // alone get a margin so none sits on the frame.
    let lines = chart
        .series
        .iter()
        .zip(&data)
        .any(|(s, d)| s.mark.dash().is_some() && d.iter().flatten().count() >= 2);
    let fixed_x = user_range(chart.x_range, false);
    let (x_lo, x_hi) = fixed_x.unwrap_or_else(|| match min_max(all().map(|p| p.0)) {
        Some((a, b)) if lines => settle(a, b),
        Some((a, b)) => auto_linear(a, b),
        None => (0.0, 1.0),
    });
    let x_axis = Axis {
        lo: x_lo,
        hi: x_hi,
        log: false,
        degrees: mentions_degrees(&chart.x_label),
        integral: integral(all().map(|p| p.0)),
    };
    // The y range follows the points in view when the x range is fixed.
    let (y_lo, y_hi) = user_range(chart.y_range, chart.y_log).unwrap_or_else(|| {
        let in_view = |p: &(f64, f64)| fixed_x.is_none() || (p.0 >= x_lo && p.0 <= x_hi);
        let ys = min_max(all().filter(in_view).map(|p| p.1)).or_else(|| min_max(all().map(|p| p.1)));
        match (ys, chart.y_log) {
            (Some((a, b)), false) => auto_linear(a, b),
            (Some((a, b)), true) => auto_log(a, b),
            (None, _) => (0.0, 1.0),
        }
    });
    let y_axis = Axis {
        lo: y_lo,
        hi: y_hi,
        log: chart.y_log,
        degrees: mentions_degrees(&chart.y_label),
        integral: !chart.y_log && integral(all().map(|p| p.1)),
    };
    let shapes = chart
        .series
        .iter()
        .zip(&data)
        .map(|(s, d)| shape(s, d, &x_axis, &y_axis))
        .collect();
    let legend = Legend::new(chart, fonts.legend);
    let inside = |v: f64| (-1e-9..=1.0 + 1e-9).contains(&v);
    let notes = chart
        .notes
        .iter()
        .filter_map(|n| {
            let (x, y) = to_axis(n.at, chart.y_log)?;
            let (u, v) = (x_axis.norm(x), y_axis.norm(y));
            (inside(u) && inside(v) && !n.text.is_empty()).then(|| ((u, v), clean(&n.text)))
        })
        .collect();
    let spans = chart
        .spans
        .iter()
        .filter_map(|s| {
            let (a, b) = (x_axis.norm(s.from.min(s.to)), x_axis.norm(s.from.max(s.to)));
            (b >= 0.0 && a <= 1.0 && a.is_finite() && b.is_finite())
                .then(|| ((a.max(0.0), b.min(1.0)), clean(&s.label), color(s.color)))
        })
        .collect();
    Panel {
        equal_aspect: chart.equal_aspect,
        notes,
        spans,
        frame,
        title: clean(&chart.title),
        x_label: clean(&chart.x_label),
        y_label: clean(&chart.y_label),
        fonts,
        x_axis,
        y_axis,
        shapes,
        legend,
        has_data,
    }
}

pub fn draw_panel(canvas: &mut Canvas, p: &Panel, layout: &Layout) {
    let (fonts, frame, plot) = (&p.fonts, &p.frame, &layout.plot);
    let (left, top, right, bottom) = (plot.x, plot.y, plot.x + plot.w, plot.y + plot.h);

    // Shaded spans first, under everything.
    for ((a, b), _, c) in &p.spans {
        if b > a {
            let (x0, x1) = (plot.at((*a, 0.0)).0, plot.at((*b, 0.0)).0);
            canvas.fill_rect((x0, top), (x1, bottom), *c, 0.13);
        }
    }

    // Grid: minor lines, then major ones (not over the frame).
    for &v in &layout.y_ticks.minor {
        let y = plot.at((0.0, v)).1;
        canvas.line((left, y), (right, y), GRID_MINOR, THIN, Dash::Solid);
    }
    for &u in &layout.x_ticks.minor {
        let x = plot.at((u, 0.0)).0;
        canvas.line((x, top), (x, bottom), GRID_MINOR, THIN, Dash::Solid);
    }
    for (v, _) in &layout.y_ticks.major {
        if *v > 1e-3 && *v < 1.0 - 1e-3 {
            let y = plot.at((0.0, *v)).1;
            canvas.line((left, y), (right, y), GRID, THIN, Dash::Solid);
        }
    }
    for (u, _) in &layout.x_ticks.major {
        if *u > 1e-3 && *u < 1.0 - 1e-3 {
            let x = plot.at((*u, 0.0)).0;
            canvas.line((x, top), (x, bottom), GRID, THIN, Dash::Solid);
        }
    }

    // Events (spans of no width), then the data in series order (later on top).
    for ((a, b), _, c) in &p.spans {
        if b <= a {
            let x = plot.at((*a, 0.0)).0;
            canvas.line((x, top), (x, bottom), *c, THIN * 1.5, Dash::Dashed);
        }
    }
    for s in &p.shapes {
        for run in &s.runs {
            canvas.polyline(
                run.iter().map(|&q| plot.at(q)),
                s.color,
                s.mark.dash().unwrap_or(Dash::Solid),
            );
        }
        for &q in &s.points {
            match s.mark {
                Mark::Dots => canvas.circle(plot.at(q), dot_radius(fonts.tick), s.color, true),
                _ => canvas.circle(plot.at(q), circle_radius(fonts.tick), s.color, false),
            }
        }
    }

    let mut taken = legend_box(p, layout);
    draw_span_labels(canvas, p, layout, &mut taken);
    draw_notes(canvas, p, layout, &mut taken);

    // Frame, ticks, tick labels.
    let corners = [(left, top), (right, top), (right, bottom), (left, bottom), (left, top)];
    for c in corners.windows(2) {
        canvas.line(c[0], c[1], FRAME, THIN, Dash::Solid);
    }
    let gap = gap(fonts);
    for (v, label) in &layout.y_ticks.major {
        let y = plot.at((0.0, *v)).1;
        canvas.line((left - TICK, y), (left, y), FRAME, THIN, Dash::Solid);
        canvas.text(label, (left - TICK - gap, y), fonts.tick, INK, Anchor::Right, false);
    }
    for (u, label) in &layout.x_ticks.major {
        let x = plot.at((*u, 0.0)).0;
        canvas.line((x, bottom), (x, bottom + TICK), FRAME, THIN, Dash::Solid);
        canvas.text(label, (x, bottom + TICK + gap), fonts.tick, INK, Anchor::Top, false);
    }

    // Title and axis labels, centred on the plot, shrunk to fit the panel.
    let pad = pad(fonts);
    let centre = plot.x + plot.w / 2.0;
    let room = 2.0 * (centre - frame.x).min(frame.x + frame.w - centre) - 2.0 * pad;
    if !p.title.is_empty() {
        let size = fit(&p.title, fonts.title, room, 1.0);
        canvas.text(&p.title, (centre, frame.y + pad), size, INK, Anchor::Top, false);
    }
    if !p.x_label.is_empty() {
        let size = fit(&p.x_label, fonts.label, room, 1.0);
        canvas.text(
            &p.x_label,
            (centre, frame.y + frame.h - pad),
            size,
            INK,
            Anchor::Bottom,
            false,
        );
    }
    if !p.y_label.is_empty() {
        let size = fit(&p.y_label, fonts.label, plot.h, 1.0);
        canvas.text(
            &p.y_label,
            (frame.x + pad, plot.y + plot.h / 2.0),
            size,
            INK,
            Anchor::Up,
            false,
        );
    }

    if !p.has_data {
        canvas.text(
            "no data",
            (centre, plot.y + plot.h / 2.0),
            fonts.label,
            MUTED,
            Anchor::Middle,
            false,
        );
    }

    match layout.legend {
        Placement::None => {}
        Placement::Inside(at) => p.legend.draw(canvas, at, p.legend.entries.len()),
        Placement::Outside { rows } => {
            let gap = (fonts.tick * 0.8).round();
            p.legend.draw(canvas, (right + gap, top), rows);
        }
    }
}

/// A text box: left, top, right, bottom [px].
type Boxed = (f64, f64, f64, f64);

fn overlaps(a: &Boxed, b: &Boxed) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// The legend's box when it lies inside the plot.
fn legend_box(p: &Panel, layout: &Layout) -> Vec<Boxed> {
    match layout.legend {
        Placement::Inside((x, y)) => {
            let (w, h) = p.legend.size(p.legend.entries.len());
            vec![(x, y, x + w, y + h)]
        }
        _ => Vec::new(),
    }
}

/// The first of `candidates` (text boxes), each moved inside the plot where it pokes out,
/// that is clear of `taken`; else the first moved inside.
fn choose(candidates: &[Boxed], plot: &Boxed, taken: &[Boxed]) -> Boxed {
    let inside = |b: &Boxed| b.0 >= plot.0 && b.1 >= plot.1 && b.2 <= plot.2 && b.3 <= plot.3;
    let clear = |b: &Boxed| !taken.iter().any(|t| overlaps(b, t));
    let moved_in = |b: &Boxed| {
        let dx = (plot.0 - b.0).max(0.0) - (b.2 - plot.2).max(0.0);
        let dy = (plot.1 - b.1).max(0.0) - (b.3 - plot.3).max(0.0);
        (b.0 + dx, b.1 + dy, b.2 + dx, b.3 + dy)
    };
    candidates
        .iter()
        .map(|b| if inside(b) { *b } else { moved_in(b) })
        .find(clear)
        .unwrap_or_else(|| moved_in(&candidates[0]))
}

/// Each span's label at the top of the plot, just right of the span's start, moved down a row
/// while it would cover another label.
fn draw_span_labels(canvas: &mut Canvas, p: &Panel, layout: &Layout, taken: &mut Vec<Boxed>) {
    let plot = &layout.plot;
    let size = p.fonts.tick * 0.9;
    let bounds = (plot.x, plot.y, plot.x + plot.w, plot.y + plot.h);
    let row = (size * 1.25).round();
    for ((a, _), label, c) in &p.spans {
        if label.is_empty() {
            continue;
        }
        let w = text_width(label, size);
        let x = plot.at((*a, 0.0)).0 + 3.0;
        let candidates: Vec<Boxed> = (0..8)
            .flat_map(|k| {
                let y = plot.y + 3.0 + k as f64 * row;
                [(x, y, x + w, y + row), (x - 6.0 - w, y, x - 6.0, y + row)]
            })
            .collect();
        let b = choose(&candidates, &bounds, taken);
        taken.push(b);
        canvas.fill_rect((b.0 - 1.0, b.1), (b.2 + 1.0, b.3), WHITE, 0.75);
        let ink = Rgb(c.0 / 2, c.1 / 2, c.2 / 2);
        canvas.text(label, (b.0, (b.1 + b.3) / 2.0), size, ink, Anchor::Left, false);
    }
}

/// Each note beside its point: above, above right or left, right, left, below, then further
/// above, the first clear of the other texts.
fn draw_notes(canvas: &mut Canvas, p: &Panel, layout: &Layout, taken: &mut Vec<Boxed>) {
    let plot = &layout.plot;
    let size = p.fonts.tick * 0.9;
    let bounds = (plot.x, plot.y, plot.x + plot.w, plot.y + plot.h);
    let (h, r) = ((size * 1.25).round(), circle_radius(p.fonts.tick) + 2.0);
    for (at, text) in &p.notes {
        let (x, y) = plot.at(*at);
        let w = text_width(text, size);
        let mut candidates = vec![
            (x - w / 2.0, y - r - h, x + w / 2.0, y - r),
            (x + r, y - r - h, x + r + w, y - r),
            (x - r - w, y - r - h, x - r, y - r),
            (x + r + 2.0, y - h / 2.0, x + r + 2.0 + w, y + h / 2.0),
            (x - r - 2.0 - w, y - h / 2.0, x - r - 2.0, y + h / 2.0),
            (x - w / 2.0, y + r, x + w / 2.0, y + r + h),
        ];
        for k in 1..8 {
            let dy = k as f64 * h;
            for (x0, x1) in [(x + r, x + r + w), (x - r - w, x - r), (x - w / 2.0, x + w / 2.0)] {
                candidates.push((x0, y - r - h - dy, x1, y - r - dy));
                candidates.push((x0, y + r + dy, x1, y + r + h + dy));
            }
        }
        let b = choose(&candidates, &bounds, taken);
        taken.push(b);
        // A note moved away from its point is tied to it by a thin leader.
        let near = (x.clamp(b.0, b.2), y.clamp(b.1, b.3));
        if (near.0 - x).hypot(near.1 - y) > r + 4.0 {
            canvas.line((x, y), near, MUTED, THIN, Dash::Solid);
        }
        canvas.fill_rect((b.0 - 1.0, b.1), (b.2 + 1.0, b.3), WHITE, 0.75);
        canvas.text(text, (b.0, (b.1 + b.3) / 2.0), size, INK, Anchor::Left, false);
    }
}
