//! One panel: a chart made ready to lay out (cleaned texts, axes, clipped data), and drawn.

use super::canvas::{Anchor, Canvas};
use super::layout::{gap, pad, Frame, Layout, TICK};
use super::legend::{Legend, Placement};
use super::ranges::{auto_linear, auto_log, min_max, settle, user_range, Axis};
use super::shape::{shape, to_axis, Shape};
use super::style::{circle_radius, dot_radius, Fonts, FRAME, GRID, GRID_MINOR, INK, MUTED, THIN};
use super::text::{clean, fit};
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
}

fn mentions_degrees(label: &str) -> bool {
    label.contains('°') || label.to_lowercase().contains("deg")
}

pub fn prepare(chart: &Chart, frame: Frame) -> Panel {
    let fonts = Fonts::new(frame.w, frame.h);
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
        .any(|(s, d)| matches!(s.mark, Mark::Line | Mark::Dashed) && d.iter().flatten().count() >= 2);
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
    };
    let shapes = chart
        .series
        .iter()
        .zip(&data)
        .map(|(s, d)| shape(s, d, &x_axis, &y_axis))
        .collect();
    let legend = Legend::new(chart, fonts.legend);
    Panel {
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

    // Grid: minor lines, then major ones (not over the frame).
    for &v in &layout.y_ticks.minor {
        let y = plot.at((0.0, v)).1;
        canvas.line((left, y), (right, y), GRID_MINOR, THIN, false);
    }
    for &u in &layout.x_ticks.minor {
        let x = plot.at((u, 0.0)).0;
        canvas.line((x, top), (x, bottom), GRID_MINOR, THIN, false);
    }
    for (v, _) in &layout.y_ticks.major {
        if *v > 1e-3 && *v < 1.0 - 1e-3 {
            let y = plot.at((0.0, *v)).1;
            canvas.line((left, y), (right, y), GRID, THIN, false);
        }
    }
    for (u, _) in &layout.x_ticks.major {
        if *u > 1e-3 && *u < 1.0 - 1e-3 {
            let x = plot.at((*u, 0.0)).0;
            canvas.line((x, top), (x, bottom), GRID, THIN, false);
        }
    }

    // Data, in series order (later on top).
    for s in &p.shapes {
        for run in &s.runs {
            canvas.polyline(run.iter().map(|&q| plot.at(q)), s.color, s.mark == Mark::Dashed);
        }
        for &q in &s.points {
            match s.mark {
                Mark::Dots => canvas.circle(plot.at(q), dot_radius(fonts.tick), s.color, true),
                _ => canvas.circle(plot.at(q), circle_radius(fonts.tick), s.color, false),
            }
        }
    }

    // Frame, ticks, tick labels.
    let corners = [(left, top), (right, top), (right, bottom), (left, bottom), (left, top)];
    for c in corners.windows(2) {
        canvas.line(c[0], c[1], FRAME, THIN, false);
    }
    let gap = gap(fonts);
    for (v, label) in &layout.y_ticks.major {
        let y = plot.at((0.0, *v)).1;
        canvas.line((left - TICK, y), (left, y), FRAME, THIN, false);
        canvas.text(label, (left - TICK - gap, y), fonts.tick, INK, Anchor::Right, false);
    }
    for (u, label) in &layout.x_ticks.major {
        let x = plot.at((*u, 0.0)).0;
        canvas.line((x, bottom), (x, bottom + TICK), FRAME, THIN, false);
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
