//! The drawing surface: plotters' SVG backend, fed pixel coordinates, and the touches it cannot
//! express (dashes, round joins), added to the finished document.
//!
//! The backend takes integer coordinates; drawing at ten times the size and declaring the real
//! size (with the larger viewBox) gives a tenth of a pixel, so lines do not staircase.

use plotters::backend::{DrawingBackend, SVGBackend};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, FontDesc, FontFamily, FontStyle, FontTransform, RGBColor, ShapeStyle, TextStyle};

use super::style::{LINE_WIDTH, MARKER_WIDTH, THIN, WHITE};

const SCALE: f64 = 10.0;

/// The opacity that marks a dashed stroke; [`finish`] rewrites it. Exact in binary, so it
/// prints as written; nothing else uses it, and user text cannot contain it (quotes are escaped).
const DASH_ALPHA: f64 = 0.9990234375;
const DASH_ATTR: &str = "opacity=\"0.9990234375\"";
/// 7 px on, 4 off, in backend units.
const DASH_STYLE: &str = "opacity=\"1\" stroke-dasharray=\"70,40\"";

#[derive(Clone, Copy)]
pub enum Anchor {
    /// Horizontally centred, vertically centred.
    Middle,
    /// Horizontally centred, top at the point.
    Top,
    /// Horizontally centred, bottom at the point.
    Bottom,
    /// Right end at the point, vertically centred.
    Right,
    /// Left end at the point, vertically centred.
    Left,
    /// Rotated 90° counter-clockwise (reading upwards), centred along, top towards +x.
    Up,
}

pub struct Canvas<'a> {
    backend: SVGBackend<'a>,
}

/// Pixels to backend units.
fn units(v: f64) -> i32 {
    let v = v * SCALE;
    if v.is_nan() {
        0
    } else {
        v.round().clamp(-2e9, 2e9) as i32
    }
}

fn pt((x, y): (f64, f64)) -> (i32, i32) {
    (units(x), units(y))
}

fn stroke(c: RGBColor, width: f64, dashed: bool, filled: bool) -> ShapeStyle {
    let alpha = if dashed { DASH_ALPHA } else { 1.0 };
    ShapeStyle {
        color: c.mix(alpha),
        filled,
        stroke_width: units(width).max(1) as u32,
    }
}

/// Plotters' SVG backend writes `font-size = size / 1.24`; the size that prints as `units`.
fn font_size(units: f64) -> f64 {
    let mut s = units * 1.24;
    for _ in 0..8 {
        let back = s / 1.24;
        if back == units {
            break;
        }
        s = if back < units { s.next_up() } else { s.next_down() };
    }
    s
}

impl Canvas<'_> {
    /// A straight line; a thin horizontal or vertical one is centred on a pixel, so it stays
    /// crisp (one pixel wide, not two half-grey ones).
    pub fn line(&mut self, mut a: (f64, f64), mut b: (f64, f64), c: RGBColor, width: f64, dashed: bool) {
        let centre = |v: f64| v.floor() + 0.5;
        if width <= THIN {
            if a.0 == b.0 {
                (a.0, b.0) = (centre(a.0), centre(b.0));
            } else if a.1 == b.1 {
                (a.1, b.1) = (centre(a.1), centre(b.1));
            }
        }
        let _ = self.backend.draw_line(pt(a), pt(b), &stroke(c, width, dashed, false));
    }

    /// A polyline through pixel positions, dropping points closer than 0.3 px to the last kept.
    pub fn polyline(&mut self, points: impl Iterator<Item = (f64, f64)>, c: RGBColor, dashed: bool) {
        let mut kept: Vec<(i32, i32)> = Vec::new();
        let mut last = None;
        for p in points {
            let q = pt(p);
            last = Some(q);
            if let Some(&k) = kept.last() {
                if (q.0 - k.0).abs() + (q.1 - k.1).abs() < 3 {
                    continue;
                }
            }
            kept.push(q);
        }
        match last {
            Some(q) if kept.len() == 1 || kept.last() != Some(&q) => kept.push(q),
            _ => {}
        }
        let _ = self.backend.draw_path(kept, &stroke(c, LINE_WIDTH, dashed, false));
    }

    pub fn circle(&mut self, at: (f64, f64), radius: f64, c: RGBColor, fill: bool) {
        let r = units(radius).max(1) as u32;
        let _ = self
            .backend
            .draw_circle(pt(at), r, &stroke(c, MARKER_WIDTH, false, fill), fill);
    }

    /// A closed polygon through pixel positions, filled (`<polygon>`) or outlined (thin).
    pub fn polygon(&mut self, points: &[(f64, f64)], c: RGBColor, fill: bool) {
        let pts: Vec<(i32, i32)> = points.iter().map(|&p| pt(p)).collect();
        if fill {
            let _ = self.backend.fill_polygon(pts, &c);
        } else {
            // Edges as `<line>`s: a `<polyline>` is a data line (module doc of `plot`).
            for (i, &a) in points.iter().enumerate() {
                let b = points[(i + 1) % points.len()];
                let _ = self.backend.draw_line(pt(a), pt(b), &stroke(c, THIN, false, false));
            }
        }
    }

    pub fn fill_rect(&mut self, a: (f64, f64), b: (f64, f64), c: RGBColor, alpha: f64) {
        let _ = self.backend.draw_rect(pt(a), pt(b), &c.mix(alpha), true);
    }

    pub fn text(&mut self, text: &str, at: (f64, f64), size: f64, c: RGBColor, anchor: Anchor, bold: bool) {
        if text.is_empty() {
            return;
        }
        let weight = if bold { FontStyle::Bold } else { FontStyle::Normal };
        let size = font_size((size * SCALE).round());
        let style = TextStyle::from(FontDesc::new(FontFamily::SansSerif, size, weight)).color(&c);
        let (h, v) = match anchor {
            Anchor::Middle => (HPos::Center, VPos::Center),
            Anchor::Top | Anchor::Up => (HPos::Center, VPos::Top),
            Anchor::Bottom => (HPos::Center, VPos::Bottom),
            Anchor::Right => (HPos::Right, VPos::Center),
            Anchor::Left => (HPos::Left, VPos::Center),
        };
        let mut style = style.pos(Pos::new(h, v));
        if let Anchor::Up = anchor {
            style = style.transform(FontTransform::Rotate270);
        }
        let _ = self.backend.draw_text(text, &style, pt(at));
    }
}

pub fn render((w, h): (u32, u32), draw: impl FnOnce(&mut Canvas)) -> String {
    let (bw, bh) = (w.saturating_mul(SCALE as u32), h.saturating_mul(SCALE as u32));
    let mut buf = String::new();
    {
        let mut canvas = Canvas {
            backend: SVGBackend::with_string(&mut buf, (bw, bh)),
        };
        canvas.fill_rect((0.0, 0.0), (f64::from(w), f64::from(h)), WHITE, 1.0);
        draw(&mut canvas);
        let _ = canvas.backend.present();
    }
    let header = format!("<svg width=\"{bw}\" height=\"{bh}\"");
    let real = format!("<svg width=\"{w}\" height=\"{h}\"");
    finish(buf.replacen(&header, &real, 1))
}

/// The touches plotters' SVG backend cannot express: dashes and round joins.
fn finish(svg: String) -> String {
    svg.replace(DASH_ATTR, DASH_STYLE).replace(
        "<polyline fill=\"none\"",
        "<polyline fill=\"none\" stroke-linejoin=\"round\"",
    )
}
