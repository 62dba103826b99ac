//! SVG charts for the analyses' results: line and marker series on linear or logarithmic axes, in one panel or a grid of panels. Deterministic output (same input ⇒ byte-identical SVG).
//!
//! Our own small SVG writer (`canvas`): the layout (margins, ticks, legend, notes) is computed
//! here from `text_width`, a per-character table of DejaVu Sans advance widths (the widest
//! common `sans-serif`; Arial/Helvetica render about 10 % narrower, leaving a little slack).
//!
//! Print-ready: the text of a figure up to 640 px wide is at least 8 pt when it is printed a
//! journal's column wide (85 mm), of a wider one when printed the page wide (175 mm)
//! (`style::Fonts`).
//!
//! What ends up in the document:
//! - every data line (one per unbroken, visible run of a line series) is a `<polyline>`;
//!   nothing else is: grid, frame, ticks, spans' edges and legend glyphs are `<line>`, markers
//!   `<circle>`, the background, shaded spans and legend box `<rect>`;
//! - all words (title, axis labels, tick labels, legend labels, notes, "no data") are `<text>`.

mod canvas;
mod envelope;
mod layout;
mod legend;
mod overlay;
mod panel;
mod ranges;
mod shape;
mod style;
mod text;
mod ticks;

pub use envelope::envelope;
pub use text::text_width;

pub(crate) use canvas::{render, Anchor, Canvas};
use layout::{arrange, Frame, Layout, Margins};
use panel::{draw_panel, prepare, Panel};
pub use style::{Dash, Rgb};
use style::{Fonts, INK};
use text::{clean, fit};

pub(crate) use overlay::{draw_glyph, Rect};
pub use overlay::{Glyph, Item, Overlay};
pub(crate) use style::{color, FRAME, GRID, MUTED};

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mark {
    /// A solid line through the points; a non-finite point breaks it.
    Line,
    /// A dashed line (e.g. the 1× line of a Campbell diagram).
    Dashed,
    /// A dotted line.
    Dotted,
    /// A dash-dotted line.
    DashDot,
    /// Small filled dots.
    Dots,
    /// Hollow circles (e.g. critical speeds).
    Circles,
}

impl Mark {
    /// The dash pattern of a line mark (`None`: markers).
    pub fn dash(self) -> Option<Dash> {
        match self {
            Mark::Line => Some(Dash::Solid),
            Mark::Dashed => Some(Dash::Dashed),
            Mark::Dotted => Some(Dash::Dotted),
            Mark::DashDot => Some(Dash::DashDot),
            Mark::Dots | Mark::Circles => None,
        }
    }

    /// The line styles in turn, for series that may lie on one another (the first solid).
    pub fn nth_line(i: usize) -> Mark {
        [Mark::Line, Mark::Dashed, Mark::DashDot, Mark::Dotted][i % 4]
    }
}

/// One data series.
#[derive(Clone, Debug)]
pub struct Series {
    /// The legend entry; empty: none.
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub mark: Mark,
    /// Index into a fixed palette of 10 colours, wrapping around.
    pub color: usize,
}

/// A text at a data point (a peak's value): placed beside it, clear of the other notes and
/// the legend, inside the plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Note {
    pub at: (f64, f64),
    pub text: String,
}

/// An interval of x shaded across the plot (an averaging window), or, with `from == to`, a
/// vertical line (an event); its label is written at the top, inside the plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Span {
    pub from: f64,
    pub to: f64,
    pub label: String,
    /// Palette index, as for series.
    pub color: usize,
}

/// One panel: series on a linear x axis and a linear or logarithmic y axis.
#[derive(Clone, Debug, Default)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Logarithmic y axis: points with y ≤ 0 are skipped (they break lines).
    pub y_log: bool,
    /// Fixed ranges; `None` (or an unusable range: non-finite, or ≤ 0 on a log axis): from the data.
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    /// One unit of x as long as one of y (an orbit, a polar plot): the plot area narrows in one
    /// direction, so a circle is drawn round.
    pub equal_aspect: bool,
    pub notes: Vec<Note>,
    pub spans: Vec<Span>,
}

impl Chart {
    /// A chart of `series` with automatic linear axes.
    pub fn new(title: &str, x_label: &str, y_label: &str, series: Vec<Series>) -> Chart {
        Chart {
            title: title.to_string(),
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            series,
            ..Chart::default()
        }
    }
}

/// One chart as an SVG document of `width`×`height` pixels.
///
/// Sizes are clamped to 16..=16384 pixels.
pub fn svg(chart: &Chart, width: u32, height: u32) -> String {
    svg_with(chart, width, height, &Overlay::default())
}

/// [`svg`] with `overlay` drawn over the data (its labels clear of the legend and each other).
pub fn svg_with(chart: &Chart, width: u32, height: u32, overlay: &Overlay) -> String {
    let (w, h) = (dimension(width), dimension(height));
    let panel = prepare(
        chart,
        Frame {
            x: 0.0,
            y: 0.0,
            w: f64::from(w),
            h: f64::from(h),
        },
        Fonts::new(f64::from(w)),
    );
    let layout = arrange(&panel, Margins::default());
    render((w, h), |canvas| {
        draw_panel(canvas, &panel, &layout);
        draw_overlay(canvas, &panel, &layout, overlay);
    })
}

/// The text boxes a panel's legend covers, then `overlay` over the panel.
fn draw_overlay(canvas: &mut Canvas, panel: &Panel, layout: &Layout, overlay: &Overlay) {
    let mut taken: Vec<Rect> = Vec::new();
    if let legend::Placement::Inside((x, y)) = layout.legend {
        let (w, h) = panel.legend.size(panel.legend.entries.len());
        taken.push((x, y, x + w, y + h));
    }
    overlay::draw(
        canvas,
        overlay,
        &layout.plot,
        (&panel.x_axis, &panel.y_axis),
        &panel.fonts,
        &mut taken,
    );
}

/// What a grid of panels may add to its charts: an overlay per panel (by index; none past the
/// end) and a key of glyphs, drawn once under the title.
#[derive(Clone, Debug, Default)]
pub struct Extras {
    pub overlays: Vec<Overlay>,
    pub key: Vec<(String, Glyph, usize)>,
}

/// Several charts stacked in a grid of `columns` columns (row-major), each panel `panel_width`×`panel_height`; an optional overall title.
///
/// `columns` is clamped to 1..=number of charts; no charts give one "no data" panel. The plots
/// of a row share their top and bottom edges, those of a column their left edge.
pub fn svg_grid(charts: &[Chart], columns: usize, panel_width: u32, panel_height: u32, title: &str) -> String {
    svg_grid_with(charts, columns, panel_width, panel_height, title, &Extras::default())
}

/// [`svg_grid`] with `extras`: overlays on the panels, a key under the title.
pub fn svg_grid_with(
    charts: &[Chart],
    columns: usize,
    panel_width: u32,
    panel_height: u32,
    title: &str,
    extras: &Extras,
) -> String {
    let (pw, ph) = (dimension(panel_width), dimension(panel_height));
    let empty = [Chart::default()];
    let charts = if charts.is_empty() { &empty[..] } else { charts };
    let columns = columns.clamp(1, charts.len());
    let rows = charts.len().div_ceil(columns);
    let title = clean(title);
    let fonts = Fonts::new(f64::from(total(columns, pw, 0.0)));
    let title_size = fonts.title;
    let room = f64::from(total(columns, pw, 0.0)) - 2.0 * fonts.tick;
    let lines = wrap(&title, title_size * 1.08, room);
    let line_h = (title_size * 1.3).round();
    let title_h = if title.is_empty() {
        0.0
    } else {
        (title_size * 0.9 + lines.len() as f64 * line_h).round()
    };
    let key_h = if extras.key.is_empty() {
        0.0
    } else {
        (fonts.legend * 2.0).round()
    };
    let (title_h, key_y) = (title_h + key_h, title_h + key_h / 2.0);
    let (width, height) = (total(columns, pw, 0.0), total(rows, ph, title_h));

    let panels: Vec<Panel> = charts
        .iter()
        .enumerate()
        .map(|(i, chart)| {
            let (row, col) = (i / columns, i % columns);
            let frame = Frame {
                x: col as f64 * f64::from(pw),
                y: title_h + row as f64 * f64::from(ph),
                w: f64::from(pw),
                h: f64::from(ph),
            };
            prepare(chart, frame, Fonts::new(f64::from(width)))
        })
        .collect();
    // Align: rows first (their heights set the y ticks, hence the left margins), then columns.
    let mut tops = vec![0.0f64; rows];
    let mut bottoms = vec![0.0f64; rows];
    for (i, p) in panels.iter().enumerate() {
        let m = arrange(p, Margins::default()).margins(&p.frame);
        tops[i / columns] = tops[i / columns].max(m.top);
        bottoms[i / columns] = bottoms[i / columns].max(m.bottom);
    }
    let row_min = |i: usize| Margins {
        left: 0.0,
        top: tops[i / columns],
        bottom: bottoms[i / columns],
    };
    let mut lefts = vec![0.0f64; columns];
    for (i, p) in panels.iter().enumerate() {
        let m = arrange(p, row_min(i)).margins(&p.frame);
        lefts[i % columns] = lefts[i % columns].max(m.left);
    }
    let layouts: Vec<Layout> = panels
        .iter()
        .enumerate()
        .map(|(i, p)| {
            arrange(
                p,
                Margins {
                    left: lefts[i % columns],
                    ..row_min(i)
                },
            )
        })
        .collect();

    render((width, height), |canvas| {
        let top = (title_h - key_h - lines.len() as f64 * line_h) / 2.0;
        for (k, line) in lines.iter().enumerate() {
            let size = fit(line, title_size, room, 1.08);
            canvas.text(
                line,
                (f64::from(width) / 2.0, top + (k as f64 + 0.5) * line_h),
                size,
                INK,
                Anchor::Middle,
                true,
            );
        }
        overlay::draw_key(canvas, &extras.key, (f64::from(width) / 2.0, key_y), &fonts);
        for (i, (p, layout)) in panels.iter().zip(&layouts).enumerate() {
            draw_panel(canvas, p, layout);
            if let Some(overlay) = extras.overlays.get(i) {
                draw_overlay(canvas, p, layout, overlay);
            }
        }
    })
}

/// A title in lines that fit `room` pixels at `size` (words kept whole; at most three lines,
/// the last shrunk to fit if need be).
fn wrap(text: &str, size: f64, room: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        let full = lines.len() >= 3;
        match lines.last_mut() {
            Some(line) if full || text_width(&format!("{line} {word}"), size) <= room => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

const MIN_SIZE: u32 = 16;
const MAX_SIZE: u32 = 16384;

fn dimension(v: u32) -> u32 {
    v.clamp(MIN_SIZE, MAX_SIZE)
}

fn total(count: usize, each: u32, extra: f64) -> u32 {
    let t = count as f64 * f64::from(each) + extra;
    t.min(f64::from(u32::MAX / 2)) as u32
}

/// Documents made by [`svg`] or [`svg_grid`] one above the other, in one document (each kept
/// whole, as a nested `<svg>` at its offset); the width is the widest's.
pub fn stack(docs: &[&str]) -> String {
    let size = |doc: &str| -> (u32, u32) {
        let attr = |name: &str| {
            let key = format!("{name}=\"");
            doc.find(&key)
                .and_then(|k| doc[k + key.len()..].split('"').next())
                .and_then(|v| v.parse().ok())
                .unwrap_or(0)
        };
        (attr("width"), attr("height"))
    };
    let width = docs.iter().map(|d| size(d).0).max().unwrap_or(0);
    let mut body = String::new();
    let mut y = 0u32;
    for doc in docs {
        let (_, h) = size(doc);
        body.push_str(&doc.trim_end().replacen("<svg ", &format!("<svg x=\"0\" y=\"{y}\" "), 1));
        body.push('\n');
        y += h;
    }
    format!(
        "<svg width=\"{width}\" height=\"{y}\" viewBox=\"0 0 {width} {y}\" xmlns=\"http://www.w3.org/2000/svg\">\n{body}</svg>\n"
    )
}
