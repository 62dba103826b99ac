//! A panel's layout: its frame, the margins and plot rectangle, the ticks, and the legend's place.

use super::legend::{place_inside, Placement};
use super::panel::Panel;
use super::style::Fonts;
use super::text::text_width;
use super::ticks::{linear_ticks, log_ticks, Ticks};

#[derive(Clone, Copy)]
pub struct Frame {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

/// The plot area in pixels.
#[derive(Clone, Copy)]
pub struct Plot {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

impl Plot {
    pub fn at(&self, (u, v): (f64, f64)) -> (f64, f64) {
        (self.x + u * self.w, self.y + (1.0 - v) * self.h)
    }
}

/// Lower bounds on a panel's margins, so that the plots of a grid line up.
#[derive(Clone, Copy, Default)]
pub struct Margins {
    pub left: f64,
    pub top: f64,
    pub bottom: f64,
}

/// The plot rectangle, ticks and legend place of a panel.
pub struct Layout {
    pub plot: Plot,
    pub x_ticks: Ticks,
    pub y_ticks: Ticks,
    pub legend: Placement,
    /// The plot before an equal aspect narrowed it: what the grid aligns.
    natural: Plot,
}

impl Layout {
    pub fn margins(&self, frame: &Frame) -> Margins {
        let plot = &self.natural;
        Margins {
            left: plot.x - frame.x,
            top: plot.y - frame.y,
            bottom: frame.y + frame.h - plot.y - plot.h,
        }
    }
}

pub const TICK: f64 = 4.0;

pub fn pad(fonts: &Fonts) -> f64 {
    (fonts.tick * 0.7).round()
}

pub fn gap(fonts: &Fonts) -> f64 {
    (fonts.tick * 0.35).round()
}

/// The plot narrowed (centred) in one direction so that a unit of x is as long as one of y.
fn equal_aspect(p: &Panel, plot: Plot) -> Plot {
    let (sx, sy) = (
        (p.x_axis.hi - p.x_axis.lo) / plot.w,
        (p.y_axis.hi - p.y_axis.lo) / plot.h,
    );
    if !(sx > 0.0 && sy > 0.0 && sx.is_finite() && sy.is_finite()) || p.y_axis.log {
        return plot;
    }
    if sx < sy {
        let w = plot.w * sx / sy;
        Plot {
            x: plot.x + (plot.w - w) / 2.0,
            w,
            ..plot
        }
    } else {
        let h = plot.h * sy / sx;
        Plot {
            y: plot.y + (plot.h - h) / 2.0,
            h,
            ..plot
        }
    }
}

/// Margins and ticks, `extra_right` pixels kept free right of the plot; the plot before an
/// equal aspect narrowed it.
fn plot_area(p: &Panel, min: Margins, extra_right: f64) -> (Plot, Ticks, Ticks, Plot) {
    let (fonts, frame) = (&p.fonts, &p.frame);
    let (pad, gap) = (pad(fonts), gap(fonts));
    let top = pad
        + if p.title.is_empty() {
            fonts.tick * 0.6
        } else {
            (fonts.title * 1.3).round() + gap
        };
    let bottom = pad
        + TICK
        + gap
        + (fonts.tick * 1.2).round()
        + if p.x_label.is_empty() {
            0.0
        } else {
            gap + (fonts.label * 1.3).round()
        };
    let (top, bottom) = (top.max(min.top), bottom.max(min.bottom));
    let plot_h = (frame.h - top - bottom).max(8.0);
    let y_ticks = if p.y_axis.log {
        log_ticks(&p.y_axis, plot_h, fonts.tick * 2.6)
    } else {
        linear_ticks(&p.y_axis, plot_h, |_| fonts.tick * 3.0, fonts.tick)
    };
    let y_width = y_ticks
        .major
        .iter()
        .map(|(_, l)| text_width(l, fonts.tick))
        .fold(0.0, f64::max);
    let left =
        (pad + if p.y_label.is_empty() {
            0.0
        } else {
            (fonts.label * 1.3).round() + gap
        } + y_width.ceil()
            + gap
            + TICK)
            .max(min.left);
    let x_spacing = |w: f64| (w + fonts.tick * 1.5).max(fonts.tick * 4.5);
    let mut right = pad + extra_right;
    let mut plot_w = (frame.w - left - right).max(8.0);
    let mut x_ticks = linear_ticks(&p.x_axis, plot_w, x_spacing, fonts.tick);
    // A label is centred on its tick: keep the last one inside the panel.
    let overflow = x_ticks
        .major
        .iter()
        .map(|(u, l)| left + u * plot_w + text_width(l, fonts.tick) / 2.0 - (frame.w - extra_right - 2.0))
        .fold(0.0, f64::max);
    if overflow > 0.0 {
        right += overflow.ceil();
        plot_w = (frame.w - left - right).max(8.0);
        x_ticks = linear_ticks(&p.x_axis, plot_w, x_spacing, fonts.tick);
    }
    let natural = Plot {
        x: frame.x + left,
        y: frame.y + top,
        w: plot_w,
        h: plot_h,
    };
    if !p.equal_aspect {
        return (natural, x_ticks, y_ticks, natural);
    }
    let plot = equal_aspect(p, natural);
    let x_ticks = linear_ticks(&p.x_axis, plot.w, x_spacing, fonts.tick);
    let y_ticks = linear_ticks(&p.y_axis, plot.h, |_| fonts.tick * 3.0, fonts.tick);
    (plot, x_ticks, y_ticks, natural)
}

/// The layout, legend included: inside in a corner free of data; else outside to the right
/// if the plot keeps half the panel's width; else inside over the fewest data.
pub fn arrange(p: &Panel, min: Margins) -> Layout {
    let (plot, x_ticks, y_ticks, natural) = plot_area(p, min, 0.0);
    let mut layout = Layout {
        plot,
        x_ticks,
        y_ticks,
        legend: Placement::None,
        natural,
    };
    if !p.has_data || p.legend.entries.is_empty() {
        return layout;
    }
    let inside = place_inside(&p.legend, &p.shapes, &plot);
    if let Some((at, 0)) = inside {
        layout.legend = Placement::Inside(at);
        return layout;
    }
    let rows = p.legend.rows_fitting(plot.h);
    let (w, _) = p.legend.size(rows);
    let gap = (p.fonts.tick * 0.8).round();
    match inside {
        Some((at, _)) if plot.w - w - gap < 0.5 * p.frame.w => layout.legend = Placement::Inside(at),
        _ => {
            let (plot, x_ticks, y_ticks, natural) = plot_area(p, min, w + gap);
            layout = Layout {
                plot,
                x_ticks,
                y_ticks,
                legend: Placement::Outside { rows },
                natural,
            };
        }
    }
    layout
}
