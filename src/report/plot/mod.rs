//! SVG charts for the analyses' results: line and marker series on linear or logarithmic axes, in one panel or a grid of panels. Deterministic output (same input ⇒ byte-identical SVG).
//!
//! The layout (margins, ticks, legend) is computed here; plotters' SVG backend writes the
//! elements. Plotters is built without its `ttf` feature, so it cannot measure text: it would
//! fall back to a crude estimate (0.56 em per UTF-8 *byte*). Layout therefore uses
//! `text_width`, a per-character table of DejaVu Sans advance widths (the widest common
//! `sans-serif`; Arial/Helvetica render about 10 % narrower, leaving a little slack).
//!
//! What ends up in the document:
//! - every data line (one per unbroken, visible run of a [`Mark::Line`] or [`Mark::Dashed`]
//!   series) is a `<polyline>`; nothing else is: grid, frame, ticks and legend glyphs are
//!   `<line>`, markers `<circle>`, the background and legend box `<rect>`;
//! - all words (title, axis labels, tick labels, legend labels, "no data") are `<text>`.
//!
//! The SVG backend has no dash style, so dashed strokes are drawn with a sentinel opacity and
//! rewritten to `stroke-dasharray` at the end (`finish`); and it takes integer coordinates, so
//! everything is drawn at ten times the size inside a viewBox of that size (`SCALE`).

mod canvas;
mod layout;
mod legend;
mod overlay;
mod panel;
mod ranges;
mod shape;
mod style;
mod text;
mod ticks;

pub(crate) use canvas::{render, Anchor, Canvas};
use layout::{arrange, Frame, Layout, Margins};
use panel::{draw_panel, prepare, Panel};
use style::{Fonts, INK};
use text::{clean, fit};

pub(crate) use overlay::{draw_glyph, Rect};
pub use overlay::{Glyph, Item, Overlay};
pub(crate) use style::{color, FRAME, GRID, MUTED};
pub(crate) use text::text_width;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mark {
    /// A solid line through the points; a non-finite point breaks it.
    Line,
    /// A dashed line (e.g. the 1× line of a Campbell diagram).
    Dashed,
    /// Small filled dots.
    Dots,
    /// Hollow circles (e.g. critical speeds).
    Circles,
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

/// One panel: series on a linear x axis and a linear or logarithmic y axis.
#[derive(Clone, Debug)]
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
    let empty = [Chart {
        title: String::new(),
        x_label: String::new(),
        y_label: String::new(),
        series: Vec::new(),
        y_log: false,
        x_range: None,
        y_range: None,
    }];
    let charts = if charts.is_empty() { &empty[..] } else { charts };
    let columns = columns.clamp(1, charts.len());
    let rows = charts.len().div_ceil(columns);
    let title = clean(title);
    let fonts = Fonts::new(f64::from(pw), f64::from(ph));
    let title_size = (fonts.title * 1.15 * 2.0).round() / 2.0;
    let title_h = if title.is_empty() {
        0.0
    } else {
        (title_size * 2.2).round()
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
            prepare(chart, frame)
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
        if !title.is_empty() {
            let room = f64::from(width) - 2.0 * fonts.tick;
            let size = fit(&title, title_size, room, 1.08);
            canvas.text(
                &title,
                (f64::from(width) / 2.0, (title_h - key_h) / 2.0),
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

const MIN_SIZE: u32 = 16;
const MAX_SIZE: u32 = 16384;

fn dimension(v: u32) -> u32 {
    v.clamp(MIN_SIZE, MAX_SIZE)
}

fn total(count: usize, each: u32, extra: f64) -> u32 {
    let t = count as f64 * f64::from(each) + extra;
    t.min(f64::from(u32::MAX / 2)) as u32
}
