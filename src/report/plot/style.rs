//! Styling: the palette and ink colours, stroke widths, marker radii and font sizes.

use plotters::style::RGBColor;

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

pub const INK: RGBColor = RGBColor(0x22, 0x22, 0x22);
pub const FRAME: RGBColor = RGBColor(0x44, 0x44, 0x44);
pub const GRID: RGBColor = RGBColor(0xDD, 0xDD, 0xDD);
pub const GRID_MINOR: RGBColor = RGBColor(0xEE, 0xEE, 0xEE);
pub const MUTED: RGBColor = RGBColor(0x88, 0x88, 0x88);
pub const WHITE: RGBColor = RGBColor(0xFF, 0xFF, 0xFF);
pub const LEGEND_EDGE: RGBColor = RGBColor(0xBB, 0xBB, 0xBB);

/// Stroke widths in pixels.
pub const LINE_WIDTH: f64 = 1.8;
pub const MARKER_WIDTH: f64 = 1.6;
pub const THIN: f64 = 1.0;

pub fn color(index: usize) -> RGBColor {
    let (r, g, b) = PALETTE[index % PALETTE.len()];
    RGBColor(r, g, b)
}

/// Font sizes in pixels, scaled a little with the panel.
pub struct Fonts {
    pub title: f64,
    pub label: f64,
    pub tick: f64,
    pub legend: f64,
}

impl Fonts {
    /// 12 px tick labels on a 640×400 panel, scaled with the square root of the area.
    pub fn new(w: f64, h: f64) -> Fonts {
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

pub fn dot_radius(font: f64) -> f64 {
    (font * 0.22).max(2.0)
}

pub fn circle_radius(font: f64) -> f64 {
    (font * 0.42).max(3.0)
}
