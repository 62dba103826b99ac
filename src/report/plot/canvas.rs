//! The drawing surface: our own SVG writer. Coordinates in pixels, written with one decimal
//! (a tenth of a pixel, so lines do not staircase); every number formatted the same way, so the
//! same drawing gives the same bytes.

use std::fmt::Write;

use super::style::{Dash, Rgb, LINE_WIDTH, MARKER_WIDTH, THIN, WHITE};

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

pub struct Canvas {
    body: String,
}

/// A coordinate or length: one decimal, no `-0.0`, non-finite values as 0 (never in a document).
fn num(v: f64) -> String {
    let v = if v.is_finite() { v.clamp(-1e7, 1e7) } else { 0.0 };
    let r = (v * 10.0).round() / 10.0;
    let s = format!("{r:.1}");
    let s = s.strip_suffix(".0").unwrap_or(&s).to_string();
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}

/// Character data and attribute values, escaped.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// The stroke attributes of a line of `width` pixels in `dash`.
fn stroke(c: Rgb, width: f64, dash: Dash) -> String {
    let mut s = format!("stroke=\"{}\" stroke-width=\"{}\"", c.hex(), num(width));
    if let Some(pattern) = dash.pattern(width) {
        let _ = write!(s, " stroke-dasharray=\"{pattern}\"");
    }
    s
}

impl Canvas {
    /// A straight line; a thin horizontal or vertical one is centred on a pixel, so it stays
    /// crisp (one pixel wide, not two half-grey ones).
    pub fn line(&mut self, mut a: (f64, f64), mut b: (f64, f64), c: Rgb, width: f64, dash: Dash) {
        let centre = |v: f64| v.floor() + 0.5;
        if width <= THIN {
            if a.0 == b.0 {
                (a.0, b.0) = (centre(a.0), centre(b.0));
            } else if a.1 == b.1 {
                (a.1, b.1) = (centre(a.1), centre(b.1));
            }
        }
        let _ = writeln!(
            self.body,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {}/>",
            num(a.0),
            num(a.1),
            num(b.0),
            num(b.1),
            stroke(c, width, dash)
        );
    }

    /// A polyline through pixel positions, dropping points closer than 0.3 px to the last kept
    /// (the last point is always kept).
    pub fn polyline(&mut self, points: impl Iterator<Item = (f64, f64)>, c: Rgb, dash: Dash) {
        let mut kept: Vec<(String, String)> = Vec::new();
        let mut last_kept = (f64::NAN, f64::NAN);
        let mut last = None;
        for p in points {
            last = Some(p);
            if (p.0 - last_kept.0).abs() + (p.1 - last_kept.1).abs() < 0.3 {
                continue;
            }
            last_kept = p;
            kept.push((num(p.0), num(p.1)));
        }
        if let Some(p) = last {
            let q = (num(p.0), num(p.1));
            if kept.len() == 1 || kept.last() != Some(&q) {
                kept.push(q);
            }
        }
        let points: Vec<String> = kept.iter().map(|(x, y)| format!("{x},{y}")).collect();
        let _ = writeln!(
            self.body,
            "<polyline fill=\"none\" stroke-linejoin=\"round\" {} points=\"{}\"/>",
            stroke(c, LINE_WIDTH, dash),
            points.join(" ")
        );
    }

    pub fn circle(&mut self, at: (f64, f64), radius: f64, c: Rgb, fill: bool) {
        let fill = if fill { c.hex() } else { "none".to_string() };
        let _ = writeln!(
            self.body,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{fill}\" stroke=\"{}\" stroke-width=\"{}\"/>",
            num(at.0),
            num(at.1),
            num(radius.max(0.1)),
            c.hex(),
            num(MARKER_WIDTH)
        );
    }

    /// A closed polygon through pixel positions, filled or outlined (thin). Outlines are drawn
    /// as `<line>`s: a `<polyline>` is a data line (module doc of `plot`).
    pub fn polygon(&mut self, points: &[(f64, f64)], c: Rgb, fill: bool) {
        if fill {
            let pts: Vec<String> = points.iter().map(|p| format!("{},{}", num(p.0), num(p.1))).collect();
            let _ = writeln!(
                self.body,
                "<polygon points=\"{}\" fill=\"{}\"/>",
                pts.join(" "),
                c.hex()
            );
        } else {
            for (i, &a) in points.iter().enumerate() {
                let b = points[(i + 1) % points.len()];
                self.line(a, b, c, THIN, Dash::Solid);
            }
        }
    }

    pub fn fill_rect(&mut self, a: (f64, f64), b: (f64, f64), c: Rgb, alpha: f64) {
        let (x, y) = (a.0.min(b.0), a.1.min(b.1));
        let (w, h) = ((a.0 - b.0).abs(), (a.1 - b.1).abs());
        let opacity = if alpha < 1.0 {
            format!(" fill-opacity=\"{}\"", (alpha.clamp(0.0, 1.0) * 100.0).round() / 100.0)
        } else {
            String::new()
        };
        let _ = writeln!(
            self.body,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"{opacity}/>",
            num(x),
            num(y),
            num(w),
            num(h),
            c.hex()
        );
    }

    /// Text of `size` pixels placed by `anchor`. The vertical placement is done here from the
    /// font's metrics (ascender about 0.76 em, descender 0.24 em), not left to
    /// `dominant-baseline`, which renderers treat differently.
    pub fn text(&mut self, text: &str, at: (f64, f64), size: f64, c: Rgb, anchor: Anchor, bold: bool) {
        if text.is_empty() {
            return;
        }
        let (h, dy, rotate) = match anchor {
            Anchor::Middle => ("middle", 0.35, false),
            Anchor::Top => ("middle", 0.76, false),
            Anchor::Up => ("middle", 0.76, true),
            Anchor::Bottom => ("middle", -0.24, false),
            Anchor::Right => ("end", 0.35, false),
            Anchor::Left => ("start", 0.35, false),
        };
        // Rotated text reads upwards: its "down" is +x.
        let (x, y, transform) = if rotate {
            (
                at.0 + dy * size,
                at.1,
                format!(" transform=\"rotate(-90 {} {})\"", num(at.0 + dy * size), num(at.1)),
            )
        } else {
            (at.0, at.1 + dy * size, String::new())
        };
        let weight = if bold { " font-weight=\"bold\"" } else { "" };
        let _ = writeln!(
            self.body,
            "<text x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"{}\"{weight} fill=\"{}\" text-anchor=\"{h}\"{transform}>{}</text>",
            num(x),
            num(y),
            num(size),
            c.hex(),
            escape(text)
        );
    }
}

pub fn render((w, h): (u32, u32), draw: impl FnOnce(&mut Canvas)) -> String {
    let mut canvas = Canvas { body: String::new() };
    canvas.fill_rect((0.0, 0.0), (f64::from(w), f64::from(h)), WHITE, 1.0);
    draw(&mut canvas);
    format!(
        "<svg width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" xmlns=\"http://www.w3.org/2000/svg\">\n{}</svg>\n",
        canvas.body
    )
}
