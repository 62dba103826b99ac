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

use plotters::backend::{DrawingBackend, SVGBackend};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, FontDesc, FontFamily, FontStyle, FontTransform, RGBColor, ShapeStyle, TextStyle};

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
    render((w, h), |canvas| draw_panel(canvas, &panel, &layout))
}

/// Several charts stacked in a grid of `columns` columns (row-major), each panel `panel_width`×`panel_height`; an optional overall title.
///
/// `columns` is clamped to 1..=number of charts; no charts give one "no data" panel. The plots
/// of a row share their top and bottom edges, those of a column their left edge.
pub fn svg_grid(charts: &[Chart], columns: usize, panel_width: u32, panel_height: u32, title: &str) -> String {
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
                (f64::from(width) / 2.0, title_h / 2.0),
                size,
                INK,
                Anchor::Middle,
                true,
            );
        }
        for (p, layout) in panels.iter().zip(&layouts) {
            draw_panel(canvas, p, layout);
        }
    })
}

// ---------------------------------------------------------------------------------------------
// Styling

/// tab10, with the olive darkened for contrast on white.
const PALETTE: [(u8, u8, u8); 10] = [
    (0x1F, 0x77, 0xB4),
    (0xFF, 0x7F, 0x0E),
    (0x2C, 0xA0, 0x2C),
    (0xD6, 0x27, 0x28),
    (0x94, 0x67, 0xBD),
    (0x8C, 0x56, 0x4B),
    (0xE3, 0x77, 0xC2),
    (0x7F, 0x7F, 0x7F),
    (0xA0, 0xA0, 0x1C),
    (0x17, 0xBE, 0xCF),
];

const INK: RGBColor = RGBColor(0x22, 0x22, 0x22);
const FRAME: RGBColor = RGBColor(0x44, 0x44, 0x44);
const GRID: RGBColor = RGBColor(0xDD, 0xDD, 0xDD);
const GRID_MINOR: RGBColor = RGBColor(0xEE, 0xEE, 0xEE);
const MUTED: RGBColor = RGBColor(0x88, 0x88, 0x88);
const WHITE: RGBColor = RGBColor(0xFF, 0xFF, 0xFF);
const LEGEND_EDGE: RGBColor = RGBColor(0xBB, 0xBB, 0xBB);

/// The opacity that marks a dashed stroke; [`finish`] rewrites it. Exact in binary, so it
/// prints as written; nothing else uses it, and user text cannot contain it (quotes are escaped).
const DASH_ALPHA: f64 = 0.9990234375;
const DASH_ATTR: &str = "opacity=\"0.9990234375\"";
/// 7 px on, 4 off, in backend units.
const DASH_STYLE: &str = "opacity=\"1\" stroke-dasharray=\"70,40\"";

/// Stroke widths in pixels.
const LINE_WIDTH: f64 = 1.8;
const MARKER_WIDTH: f64 = 1.6;
const THIN: f64 = 1.0;
const MIN_SIZE: u32 = 16;
const MAX_SIZE: u32 = 16384;

fn color(index: usize) -> RGBColor {
    let (r, g, b) = PALETTE[index % PALETTE.len()];
    RGBColor(r, g, b)
}

fn dimension(v: u32) -> u32 {
    v.clamp(MIN_SIZE, MAX_SIZE)
}

fn total(count: usize, each: u32, extra: f64) -> u32 {
    let t = count as f64 * f64::from(each) + extra;
    t.min(f64::from(u32::MAX / 2)) as u32
}

/// Font sizes in pixels, scaled a little with the panel.
struct Fonts {
    title: f64,
    label: f64,
    tick: f64,
    legend: f64,
}

impl Fonts {
    /// 12 px tick labels on a 640×400 panel, scaled with the square root of the area.
    fn new(w: f64, h: f64) -> Fonts {
        let s = (w * h / (640.0 * 400.0)).sqrt().clamp(0.9, 1.4);
        let r = |x: f64| (x * s * 2.0).round() / 2.0;
        Fonts {
            title: r(15.0),
            label: r(13.0),
            tick: r(12.0),
            legend: r(12.0),
        }
    }
}

/// Approximate advance width of `text` at `size` pixels (DejaVu Sans metrics, in em).
fn text_width(text: &str, size: f64) -> f64 {
    text.chars().map(char_em).sum::<f64>() * size
}

fn char_em(c: char) -> f64 {
    match c {
        'i' | 'j' | 'l' | '\'' | '|' => 0.28,
        ' ' | '.' | ',' | ':' | ';' | '!' | '·' | 'I' | 'J' => 0.32,
        'f' | 't' | '/' | '\\' | '-' | '(' | ')' | '[' | ']' | '{' | '}' => 0.39,
        'r' => 0.41,
        '°' | '"' | '*' => 0.5,
        's' | 'z' | 'c' | 'k' => 0.56,
        'v' | 'x' | 'y' | 'L' | 'F' | 'T' | 'Y' => 0.6,
        'a' | 'b' | 'd' | 'e' | 'g' | 'h' | 'n' | 'o' | 'p' | 'q' | 'u' | 'µ' | 'E' | 'P' | 'S' => 0.63,
        '0'..='9' | '+' | '=' | '<' | '>' | '~' | '^' | '_' | '$' | '#' | '×' | '±' => 0.64,
        'K' | 'A' | 'B' | 'R' | 'V' | 'X' | 'Z' | 'C' => 0.69,
        'w' | 'D' | 'H' | 'N' | 'U' => 0.77,
        'G' | 'O' | 'Q' | '&' => 0.79,
        'm' | 'M' | '%' | '@' => 0.9,
        'W' => 0.99,
        c if c.is_ascii() => 0.64,
        c if (c as u32) >= 0x2E80 => 1.0,
        _ => 0.7,
    }
}

/// The size (≤ `size`) at which `text` fits in `room` pixels; `factor` widens the estimate
/// (bold).
fn fit(text: &str, size: f64, room: f64, factor: f64) -> f64 {
    let w = text_width(text, size) * factor;
    if w <= room || w <= 0.0 {
        return size;
    }
    ((size * room / w * 2.0).floor() / 2.0).clamp(size.min(6.0), size)
}

/// Text as drawn: control characters (line breaks included) become spaces.
fn clean(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect::<String>()
        .trim()
        .to_string()
}

// ---------------------------------------------------------------------------------------------
// The drawing surface: plotters' SVG backend, fed pixel coordinates.
//
// The backend takes integer coordinates; drawing at ten times the size and declaring the real
// size (with the larger viewBox) gives a tenth of a pixel, so lines do not staircase.

const SCALE: f64 = 10.0;

#[derive(Clone, Copy)]
enum Anchor {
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

struct Canvas<'a> {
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
    fn line(&mut self, mut a: (f64, f64), mut b: (f64, f64), c: RGBColor, width: f64, dashed: bool) {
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
    fn polyline(&mut self, points: impl Iterator<Item = (f64, f64)>, c: RGBColor, dashed: bool) {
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

    fn circle(&mut self, at: (f64, f64), radius: f64, c: RGBColor, fill: bool) {
        let r = units(radius).max(1) as u32;
        let _ = self
            .backend
            .draw_circle(pt(at), r, &stroke(c, MARKER_WIDTH, false, fill), fill);
    }

    fn fill_rect(&mut self, a: (f64, f64), b: (f64, f64), c: RGBColor, alpha: f64) {
        let _ = self.backend.draw_rect(pt(a), pt(b), &c.mix(alpha), true);
    }

    fn text(&mut self, text: &str, at: (f64, f64), size: f64, c: RGBColor, anchor: Anchor, bold: bool) {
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

fn render((w, h): (u32, u32), draw: impl FnOnce(&mut Canvas)) -> String {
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

// ---------------------------------------------------------------------------------------------
// Axes and ticks

/// An axis in axis space (log10 of the values on a log axis), `lo < hi`, finite span.
#[derive(Clone, Copy, Debug)]
struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
    /// The label says degrees: ticks by 15, 30, 45, 90… where that suits the range.
    degrees: bool,
}

impl Axis {
    /// Position along the axis, 0 at `lo` and 1 at `hi`; far-away values are clamped to ±1e12.
    fn norm(&self, v: f64) -> f64 {
        let u = (v - self.lo) / (self.hi - self.lo);
        if u.is_nan() {
            0.5
        } else {
            u.clamp(-1e12, 1e12)
        }
    }
}

const LIMIT: f64 = f64::MAX / 4.0;

/// A range around a single value.
fn around(c: f64) -> (f64, f64) {
    if c == 0.0 {
        return (-1.0, 1.0);
    }
    let d = c.abs() * 0.1;
    let (lo, hi) = ((c - d).max(-LIMIT), (c + d).min(LIMIT));
    if hi > lo {
        (lo, hi)
    } else {
        (c - 1.0, c + 1.0)
    }
}

/// `lo < hi` with a finite span, whatever comes in (finite values).
fn settle(lo: f64, hi: f64) -> (f64, f64) {
    let (lo, hi) = (lo.clamp(-LIMIT, LIMIT), hi.clamp(-LIMIT, LIMIT));
    let mid = lo / 2.0 + hi / 2.0;
    if hi - lo <= mid.abs() * 1e-12 {
        around(mid)
    } else {
        (lo, hi)
    }
}

fn auto_linear(min: f64, max: f64) -> (f64, f64) {
    let (lo, hi) = settle(min, max);
    if (lo, hi) != (min, max) {
        return (lo, hi);
    }
    let pad = 0.04 * hi - 0.04 * lo;
    let mut a = lo - pad;
    let mut b = hi + pad;
    if lo >= 0.0 && a < 0.0 {
        a = 0.0;
    }
    if hi <= 0.0 && b > 0.0 {
        b = 0.0;
    }
    settle(a, b)
}

/// Whole decades around `[min, max]` (log10 values).
fn auto_log(min: f64, max: f64) -> (f64, f64) {
    let lo = (min + 1e-9).floor();
    let hi = (max - 1e-9).ceil();
    if hi - lo < 1.0 {
        // A single value on a decade: one decade either side.
        (lo.min(hi) - 1.0, lo.min(hi) + 1.0)
    } else {
        (lo, hi)
    }
}

fn user_range(range: Option<(f64, f64)>, log: bool) -> Option<(f64, f64)> {
    let (a, b) = range?;
    let (a, b) = if log {
        if !(a > 0.0 && b > 0.0) {
            return None;
        }
        (a.log10(), b.log10())
    } else {
        (a, b)
    };
    if !a.is_finite() || !b.is_finite() {
        return None;
    }
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    if log && hi - lo < 1e-9 {
        return Some((lo - 1.0, hi + 1.0));
    }
    Some(settle(lo, hi))
}

fn min_max(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((a, b)) => Some((a.min(v), b.max(v))),
    })
}

struct Ticks {
    /// Normalised position and label.
    major: Vec<(f64, String)>,
    /// Normalised positions of unlabelled grid lines.
    minor: Vec<f64>,
}

/// Linear ticks at multiples of a nice step (see [`step`]): the finest whose labels keep
/// `spacing(width of the widest label)` pixels apart on an axis of `len` pixels; if none does,
/// the coarsest that still has two ticks.
fn linear_ticks(axis: &Axis, len: f64, spacing: impl Fn(f64) -> f64, font: f64) -> Ticks {
    let mut raw = (axis.hi - axis.lo) / 15.0;
    let mut best = None;
    for _ in 0..64 {
        let Some((t, step)) = nice(axis, raw) else { break };
        if t.major.len() < 2 && best.is_some() {
            break;
        }
        let widest = t.major.iter().map(|(_, l)| text_width(l, font)).fold(0.0, f64::max);
        let gap = match (t.major.first(), t.major.get(1)) {
            (Some(a), Some(b)) => (b.0 - a.0) * len,
            _ => f64::INFINITY,
        };
        let fits = gap >= spacing(widest);
        best = Some(t);
        if fits {
            break;
        }
        raw = step * 1.0001;
    }
    best.unwrap_or_else(|| Ticks {
        major: vec![
            (0.0, crate::report::number::sig(axis.lo, 4)),
            (1.0, crate::report::number::sig(axis.hi, 4)),
        ],
        minor: Vec::new(),
    })
}

/// The tick step for about `raw` per tick, and the power of ten its labels must resolve:
/// 1, 2, 2.5 or 5 × 10^e; on an axis in degrees 10…360 by 15, 30, 45, 90, 180 or 360.
fn step(raw: f64, degrees: bool) -> (f64, i32) {
    if degrees && raw > 5.0 && raw <= 360.0 {
        for s in [10.0, 15.0, 30.0, 45.0, 90.0, 180.0, 360.0] {
            if s >= raw * (1.0 - 1e-9) {
                return (s, 0);
            }
        }
    }
    let e = raw.log10().floor() as i32;
    let f = raw / 10f64.powi(e);
    for (m, resolution) in [(1.0, e), (2.0, e), (2.5, e - 1), (5.0, e)] {
        if f <= m * (1.0 + 1e-9) {
            return (m * 10f64.powi(e), resolution);
        }
    }
    (10f64.powi(e + 1), e + 1)
}

/// Ticks at the nice step for about `raw` per tick, and that step.
fn nice(axis: &Axis, raw: f64) -> Option<(Ticks, f64)> {
    if !(raw > 0.0 && raw.is_finite()) {
        return None;
    }
    let (step, e) = step(raw, axis.degrees);
    if !(step > 0.0 && step.is_finite()) {
        return None;
    }
    let k0 = (axis.lo / step - 1e-9).ceil();
    let k1 = (axis.hi / step + 1e-9).floor();
    if !(k1 - k0 >= 0.0 && k1 - k0 <= 1000.0) {
        return None;
    }
    let values: Vec<f64> = (0..=(k1 - k0) as i64).map(|i| (k0 + i as f64) * step).collect();
    let largest = values.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let decimals = (-e).max(0) as usize;
    let fixed = largest < 1e5 && decimals <= 5 && (largest >= 1e-3 || largest == 0.0);
    let major = values
        .iter()
        .map(|&v| {
            let v = if v.abs() < step * 1e-6 { 0.0 } else { v };
            (axis.norm(v).clamp(0.0, 1.0), linear_label(v, e, decimals, fixed))
        })
        .collect();
    Some((
        Ticks {
            major,
            minor: Vec::new(),
        },
        step,
    ))
}

/// A tick label: fixed with the step's decimals, or scientific with just the digits the step
/// needs (`2.5e6`, `1e-5`).
fn linear_label(v: f64, step_exp: i32, decimals: usize, fixed: bool) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    if fixed {
        let s = format!("{v:.decimals$}");
        return if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
            "0".to_string()
        } else {
            s
        };
    }
    let exp: i32 = format!("{v:e}")
        .split_once('e')
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    let digits = (exp - step_exp).clamp(0, 16) as usize;
    let s = format!("{v:.digits$e}");
    match s.split_once('e') {
        Some((mantissa, exp)) if mantissa.contains('.') => {
            format!("{}e{exp}", mantissa.trim_end_matches('0').trim_end_matches('.'))
        }
        _ => s,
    }
}

/// Decade ticks (`1e-6`), every k-th decade when they would crowd; minor grid lines at
/// 2…9 × 10^n when there is room. A range narrower than two decades also gets 2 and 5.
fn log_ticks(axis: &Axis, len: f64, min_gap: f64) -> Ticks {
    let (lo, hi) = (axis.lo, axis.hi);
    let per = len / (hi - lo);
    let d0 = (lo - 1e-9).ceil() as i64;
    let d1 = (hi + 1e-9).floor() as i64;
    let within = |v: f64| v >= lo - 1e-9 && v <= hi + 1e-9;
    let at = |v: f64| axis.norm(v).clamp(0.0, 1.0);
    let mut k = 1i64;
    for candidate in [1, 2, 3, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000] {
        k = candidate;
        if candidate as f64 * per >= min_gap {
            break;
        }
    }
    let mut major = Vec::new();
    let mut minor = Vec::new();
    if d1 >= d0 && d1 - d0 <= 2000 {
        for n in d0..=d1 {
            if n.rem_euclid(k) == 0 {
                major.push((at(n as f64), format!("1e{n}")));
            } else if per >= 3.0 {
                minor.push(at(n as f64));
            }
        }
    }
    if major.len() >= 2 {
        if k == 1 && per >= 4.0 * min_gap / 2.6 {
            for n in (d0 - 1)..=d1 {
                for m in 2..=9 {
                    let v = n as f64 + (m as f64).log10();
                    if within(v) {
                        minor.push(at(v));
                    }
                }
            }
        }
        return Ticks { major, minor };
    }
    // Less than two decades in view: label 1, 2, 5 (or every digit) × 10^n.
    let (f0, f1) = (lo.floor() as i64, hi.ceil() as i64);
    for digits in [&[1, 2, 5][..], &[1, 2, 3, 4, 5, 6, 7, 8, 9][..]] {
        major.clear();
        minor.clear();
        for n in f0..=f1 {
            for m in 1..=9 {
                let v = n as f64 + (m as f64).log10();
                if !within(v) {
                    continue;
                }
                if digits.contains(&m) {
                    major.push((at(v), format!("{m}e{n}")));
                } else {
                    minor.push(at(v));
                }
            }
        }
        if major.len() >= 2 {
            break;
        }
    }
    if major.len() < 2 {
        major = vec![(0.0, log_label(lo)), (1.0, log_label(hi))];
    }
    Ticks { major, minor }
}

fn log_label(v: f64) -> String {
    crate::report::number::sig(10f64.powf(v), 3)
}

// ---------------------------------------------------------------------------------------------
// Data

/// A series in normalised plot coordinates (0..1 both ways, y up), clipped to the plot.
struct Shape {
    mark: Mark,
    color: RGBColor,
    runs: Vec<Vec<(f64, f64)>>,
    points: Vec<(f64, f64)>,
}

fn to_axis((x, y): (f64, f64), log: bool) -> Option<(f64, f64)> {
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

fn lerp(p: (f64, f64), q: (f64, f64), t: f64) -> (f64, f64) {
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

fn shape(series: &Series, points: &[Option<(f64, f64)>], x: &Axis, y: &Axis) -> Shape {
    let norm = |p: Option<(f64, f64)>| p.map(|(a, b)| (x.norm(a), y.norm(b)));
    let mut runs = Vec::new();
    let mut markers = Vec::new();
    match series.mark {
        Mark::Line | Mark::Dashed => {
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

// ---------------------------------------------------------------------------------------------
// One panel

#[derive(Clone, Copy)]
struct Frame {
    x: f64,
    y: f64,
    w: f64,
    h: f64,
}

/// The plot area in pixels.
#[derive(Clone, Copy)]
struct Plot {
    x: f64,
    y: f64,
    w: f64,
    h: f64,
}

impl Plot {
    fn at(&self, (u, v): (f64, f64)) -> (f64, f64) {
        (self.x + u * self.w, self.y + (1.0 - v) * self.h)
    }
}

struct Legend {
    entries: Vec<(String, Mark, RGBColor)>,
    font: f64,
    row: f64,
    pad: f64,
    glyph: f64,
    column: f64,
}

impl Legend {
    fn new(chart: &Chart, font: f64) -> Legend {
        let entries: Vec<_> = chart
            .series
            .iter()
            .map(|s| (clean(&s.label), s.mark, color(s.color)))
            .filter(|(l, _, _)| !l.is_empty())
            .collect();
        let pad = (font * 0.6).round();
        let glyph = (font * 2.2).round();
        let widest = entries.iter().map(|(l, _, _)| text_width(l, font)).fold(0.0, f64::max);
        let column = (glyph + pad + widest + pad).ceil();
        Legend {
            entries,
            font,
            row: (font * 1.5).round(),
            pad,
            glyph,
            column,
        }
    }

    fn rows_fitting(&self, height: f64) -> usize {
        (((height - 2.0 * self.pad) / self.row).floor().max(1.0) as usize).min(self.entries.len().max(1))
    }

    /// Width and height with `rows` rows per column.
    fn size(&self, rows: usize) -> (f64, f64) {
        let columns = self.entries.len().div_ceil(rows.max(1));
        (
            self.pad + columns as f64 * self.column,
            2.0 * self.pad + rows as f64 * self.row,
        )
    }

    fn draw(&self, canvas: &mut Canvas, (x, y): (f64, f64), rows: usize) {
        let rows = rows.max(1);
        let (w, h) = self.size(rows);
        canvas.fill_rect((x, y), (x + w, y + h), WHITE, 0.9);
        let edges = [(x, y), (x + w, y), (x + w, y + h), (x, y + h), (x, y)];
        for e in edges.windows(2) {
            canvas.line(e[0], e[1], LEGEND_EDGE, THIN, false);
        }
        for (i, (label, mark, c)) in self.entries.iter().enumerate() {
            let (col, row) = (i / rows, i % rows);
            let gx = x + self.pad + col as f64 * self.column;
            let gy = y + self.pad + (row as f64 + 0.5) * self.row;
            match mark {
                Mark::Line | Mark::Dashed => {
                    canvas.line((gx, gy), (gx + self.glyph, gy), *c, LINE_WIDTH, *mark == Mark::Dashed)
                }
                Mark::Dots => canvas.circle((gx + self.glyph / 2.0, gy), dot_radius(self.font), *c, true),
                Mark::Circles => canvas.circle((gx + self.glyph / 2.0, gy), circle_radius(self.font), *c, false),
            }
            canvas.text(
                label,
                (gx + self.glyph + self.pad, gy),
                self.font,
                INK,
                Anchor::Left,
                false,
            );
        }
    }
}

fn dot_radius(font: f64) -> f64 {
    (font * 0.22).max(2.0)
}

fn circle_radius(font: f64) -> f64 {
    (font * 0.42).max(3.0)
}

/// Where the legend goes.
#[derive(Clone, Copy)]
enum Placement {
    None,
    Inside((f64, f64)),
    /// To the right of the plot, in columns of `rows`.
    Outside {
        rows: usize,
    },
}

/// Pixel positions along the data (every few pixels of each line, each marker).
fn samples(shapes: &[Shape], plot: &Plot) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for s in shapes {
        for run in &s.runs {
            for w in run.windows(2) {
                let (a, b) = (plot.at(w[0]), plot.at(w[1]));
                let n = ((b.0 - a.0).hypot(b.1 - a.1) / 3.0).ceil().clamp(1.0, 10_000.0) as usize;
                out.extend((0..n).map(|i| lerp(a, b, i as f64 / n as f64)));
            }
            if let Some(&last) = run.last() {
                out.push(plot.at(last));
            }
        }
        out.extend(s.points.iter().map(|&p| plot.at(p)));
    }
    out
}

/// The inside corner over the fewest data (upper right first on ties), and how many samples
/// it covers; `None` when the legend does not fit inside.
fn place_inside(legend: &Legend, shapes: &[Shape], plot: &Plot) -> Option<((f64, f64), usize)> {
    let (w, h) = legend.size(legend.entries.len());
    let inset = 6.0;
    if w > plot.w - 2.0 * inset || h > plot.h - 2.0 * inset {
        return None;
    }
    let samples = samples(shapes, plot);
    let margin = 6.0;
    let (left, right) = (plot.x + inset, plot.x + plot.w - inset - w);
    let (top, bottom) = (plot.y + inset, plot.y + plot.h - inset - h);
    [(right, top), (left, top), (right, bottom), (left, bottom)]
        .into_iter()
        .map(|(x, y)| {
            let hits = samples
                .iter()
                .filter(|p| p.0 >= x - margin && p.0 <= x + w + margin && p.1 >= y - margin && p.1 <= y + h + margin)
                .count();
            ((x, y), hits)
        })
        .fold(None, |best: Option<((f64, f64), usize)>, c| match best {
            Some(b) if b.1 <= c.1 => Some(b),
            _ => Some(c),
        })
}

/// A chart made ready to lay out: cleaned texts, axes, the data clipped to the plot.
struct Panel {
    frame: Frame,
    fonts: Fonts,
    title: String,
    x_label: String,
    y_label: String,
    x_axis: Axis,
    y_axis: Axis,
    shapes: Vec<Shape>,
    legend: Legend,
    has_data: bool,
}

fn mentions_degrees(label: &str) -> bool {
    label.contains('°') || label.to_lowercase().contains("deg")
}

fn prepare(chart: &Chart, frame: Frame) -> Panel {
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

/// Lower bounds on a panel's margins, so that the plots of a grid line up.
#[derive(Clone, Copy, Default)]
struct Margins {
    left: f64,
    top: f64,
    bottom: f64,
}

/// The plot rectangle, ticks and legend place of a panel.
struct Layout {
    plot: Plot,
    x_ticks: Ticks,
    y_ticks: Ticks,
    legend: Placement,
}

impl Layout {
    fn margins(&self, frame: &Frame) -> Margins {
        Margins {
            left: self.plot.x - frame.x,
            top: self.plot.y - frame.y,
            bottom: frame.y + frame.h - self.plot.y - self.plot.h,
        }
    }
}

const TICK: f64 = 4.0;

fn pad(fonts: &Fonts) -> f64 {
    (fonts.tick * 0.7).round()
}

fn gap(fonts: &Fonts) -> f64 {
    (fonts.tick * 0.35).round()
}

/// Margins and ticks, `extra_right` pixels kept free right of the plot.
fn plot_area(p: &Panel, min: Margins, extra_right: f64) -> (Plot, Ticks, Ticks) {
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
    let x_spacing = |w: f64| (w + fonts.tick * 1.5).max(fonts.tick * 6.0);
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
    (
        Plot {
            x: frame.x + left,
            y: frame.y + top,
            w: plot_w,
            h: plot_h,
        },
        x_ticks,
        y_ticks,
    )
}

/// The layout, legend included: inside in a corner free of data; else outside to the right
/// if the plot keeps half the panel's width; else inside over the fewest data.
fn arrange(p: &Panel, min: Margins) -> Layout {
    let (plot, x_ticks, y_ticks) = plot_area(p, min, 0.0);
    let mut layout = Layout {
        plot,
        x_ticks,
        y_ticks,
        legend: Placement::None,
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
            let (plot, x_ticks, y_ticks) = plot_area(p, min, w + gap);
            layout = Layout {
                plot,
                x_ticks,
                y_ticks,
                legend: Placement::Outside { rows },
            };
        }
    }
    layout
}

fn draw_panel(canvas: &mut Canvas, p: &Panel, layout: &Layout) {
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
