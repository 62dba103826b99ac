//! Overlays: what a chart's series cannot say, drawn over a panel's data — glyphs at data points
//! (a bearing's triangle, a damper's square) and text labels at data points, each label put at
//! the first of a few places around its point where it overlaps no label placed before it and
//! stays inside the plot. Also the key of glyphs a grid of panels shares (drawn once, under the
//! title).

use super::canvas::{Anchor, Canvas};
use super::layout::Plot;
use super::ranges::Axis;
use super::shape::to_axis;
use super::style::{color, Fonts, Rgb, INK, WHITE};
use super::text::{clean, text_width};

/// A marker's shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Glyph {
    /// A triangle pointing up, its apex at the point (a support under the shaft).
    Support,
    /// A square centred on the point.
    Square,
    /// A diamond centred on the point.
    Diamond,
    /// A tall thin bar centred on the point (a rigid disk seen edge on).
    Bar,
    /// A triangle pointing down, its apex just above the point (a probe looking at the shaft).
    Probe,
}

/// One thing drawn over a panel.
#[derive(Clone, Debug)]
pub enum Item {
    Glyph {
        at: (f64, f64),
        glyph: Glyph,
        /// Index into the palette.
        color: usize,
    },
    Label {
        at: (f64, f64),
        text: String,
        color: usize,
    },
}

/// What is drawn over one panel, in data coordinates.
#[derive(Clone, Debug, Default)]
pub struct Overlay {
    pub items: Vec<Item>,
}

/// A text box in pixels: left, top, right, bottom.
pub type Rect = (f64, f64, f64, f64);

fn overlaps(a: &Rect, b: &Rect) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// The glyphs' size in pixels for a panel's fonts.
pub fn glyph_size(fonts: &Fonts) -> f64 {
    (fonts.tick * 0.55).round().max(4.0)
}

/// Draws `glyph` of size `s` at pixel `p`.
pub fn draw_glyph(canvas: &mut Canvas, glyph: Glyph, (x, y): (f64, f64), s: f64, c: Rgb) {
    let points: Vec<(f64, f64)> = match glyph {
        Glyph::Support => vec![(x, y), (x - s, y + 1.6 * s), (x + s, y + 1.6 * s)],
        Glyph::Probe => vec![(x, y - 0.4 * s), (x - 0.8 * s, y - 1.8 * s), (x + 0.8 * s, y - 1.8 * s)],
        Glyph::Square => vec![(x - s, y - s), (x + s, y - s), (x + s, y + s), (x - s, y + s)],
        Glyph::Diamond => vec![(x, y - 1.2 * s), (x + 1.2 * s, y), (x, y + 1.2 * s), (x - 1.2 * s, y)],
        Glyph::Bar => vec![
            (x - 0.35 * s, y - 1.8 * s),
            (x + 0.35 * s, y - 1.8 * s),
            (x + 0.35 * s, y + 1.8 * s),
            (x - 0.35 * s, y + 1.8 * s),
        ],
    };
    canvas.polygon(&points, c, true);
    canvas.polygon(&points, INK, false);
}

/// Draws `overlay` over the panel whose plot is `plot`; `taken` holds the text boxes already on
/// it (the legend's), and gets each label's box.
pub fn draw(
    canvas: &mut Canvas,
    overlay: &Overlay,
    plot: &Plot,
    (x, y): (&Axis, &Axis),
    fonts: &Fonts,
    taken: &mut Vec<Rect>,
) {
    let to_px = |p: (f64, f64)| to_axis(p, y.log).map(|(a, b)| plot.at((x.norm(a), y.norm(b))));
    let inside = |(px, py): (f64, f64)| {
        px >= plot.x - 0.5 && px <= plot.x + plot.w + 0.5 && py >= plot.y - 0.5 && py <= plot.y + plot.h + 0.5
    };
    let s = glyph_size(fonts);
    for item in &overlay.items {
        if let Item::Glyph { at, glyph, color: c } = item {
            if let Some(p) = to_px(*at).filter(|p| inside(*p)) {
                draw_glyph(canvas, *glyph, p, s, color(*c));
            }
        }
    }
    let size = fonts.tick;
    let h = (size * 1.25).round();
    // A label covers no labelled point (a marker there).
    let r = 1.2 * s;
    for item in &overlay.items {
        if let Item::Label { at, .. } = item {
            if let Some((px, py)) = to_px(*at) {
                taken.push((px - r, py - r, px + r, py + r));
            }
        }
    }
    for item in &overlay.items {
        let Item::Label { at, text, color: c } = item else {
            continue;
        };
        let text = clean(text);
        let Some(p) = to_px(*at).filter(|p| inside(*p)) else {
            continue;
        };
        let w = text_width(&text, size).ceil() + 4.0;
        let Some(rect) = place(p, (w, h), plot, taken) else {
            continue;
        };
        canvas.fill_rect((rect.0, rect.1), (rect.2, rect.3), WHITE, 0.85);
        canvas.text(
            &text,
            (rect.0 + 2.0, (rect.1 + rect.3) / 2.0),
            size,
            color(*c),
            Anchor::Left,
            false,
        );
        taken.push(rect);
    }
}

/// The first box of size `(w, h)` around pixel `p` (above right, above left, below right, below
/// left, then farther up and down) that lies inside the plot and overlaps nothing in `taken`.
pub fn place(p: (f64, f64), (w, h): (f64, f64), plot: &Plot, taken: &[Rect]) -> Option<Rect> {
    let gap = 5.0;
    let mut candidates = Vec::new();
    for k in 0..6 {
        let lift = k as f64 * h;
        candidates.push((p.0 + gap, p.1 - gap - h - lift));
        candidates.push((p.0 - gap - w, p.1 - gap - h - lift));
        candidates.push((p.0 + gap, p.1 + gap + lift));
        candidates.push((p.0 - gap - w, p.1 + gap + lift));
    }
    candidates.into_iter().map(|(l, t)| (l, t, l + w, t + h)).find(|r| {
        r.0 >= plot.x + 1.0
            && r.2 <= plot.x + plot.w - 1.0
            && r.1 >= plot.y + 1.0
            && r.3 <= plot.y + plot.h - 1.0
            && !taken.iter().any(|t| overlaps(r, t))
    })
}

/// One row of glyphs and their names, centred on `centre_x` at height `y` (pixels).
pub fn draw_key(canvas: &mut Canvas, key: &[(String, Glyph, usize)], (centre_x, y): (f64, f64), fonts: &Fonts) {
    let s = glyph_size(fonts);
    let size = fonts.legend;
    let gap = (size * 1.2).round();
    let widths: Vec<f64> = key
        .iter()
        .map(|(label, _, _)| 3.0 * s + text_width(&clean(label), size))
        .collect();
    let total = widths.iter().sum::<f64>() + gap * (key.len().saturating_sub(1)) as f64;
    let mut x = centre_x - total / 2.0;
    for ((label, glyph, c), w) in key.iter().zip(&widths) {
        let at = match glyph {
            Glyph::Support => (x + s, y - 0.8 * s),
            Glyph::Probe => (x + s, y + 1.1 * s),
            _ => (x + s, y),
        };
        draw_glyph(canvas, *glyph, at, s, color(*c));
        canvas.text(&clean(label), (x + 2.6 * s, y), size, INK, Anchor::Left, false);
        x += w + gap;
    }
}
