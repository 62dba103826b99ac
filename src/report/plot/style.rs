//! Styling: the palette and ink colours, stroke widths, marker radii and font sizes.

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

pub const INK: Rgb = Rgb(0x22, 0x22, 0x22);
pub const FRAME: Rgb = Rgb(0x44, 0x44, 0x44);
pub const GRID: Rgb = Rgb(0xDD, 0xDD, 0xDD);
pub const GRID_MINOR: Rgb = Rgb(0xEE, 0xEE, 0xEE);
pub const MUTED: Rgb = Rgb(0x88, 0x88, 0x88);
pub const WHITE: Rgb = Rgb(0xFF, 0xFF, 0xFF);
pub const LEGEND_EDGE: Rgb = Rgb(0xBB, 0xBB, 0xBB);

/// A colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    pub fn hex(self) -> String {
        format!("#{:02X}{:02X}{:02X}", self.0, self.1, self.2)
    }
}

/// A stroke's dash pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dash {
    Solid,
    Dashed,
    Dotted,
    DashDot,
}

impl Dash {
    /// The `stroke-dasharray` for a stroke `width` pixels wide (`None`: solid).
    pub fn pattern(self, width: f64) -> Option<String> {
        let w = width.max(1.0);
        let f = |v: f64| format!("{}", (v * w * 10.0).round() / 10.0);
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some(format!("{},{}", f(4.0), f(2.5))),
            Dash::Dotted => Some(format!("{},{}", f(1.0), f(1.6))),
            Dash::DashDot => Some(format!("{},{},{},{}", f(4.5), f(1.8), f(1.0), f(1.8))),
        }
    }
}

/// Stroke widths in pixels.
pub const LINE_WIDTH: f64 = 1.8;
pub const MARKER_WIDTH: f64 = 1.6;
pub const THIN: f64 = 1.0;

pub fn color(index: usize) -> Rgb {
    let (r, g, b) = PALETTE[index % PALETTE.len()];
    Rgb(r, g, b)
}

/// A journal's single column and its full page width [pt] (85 and 175 mm), the widest figure
/// [px] taken for a single column, and the smallest tick text printed at that width [pt].
const COLUMN_PT: f64 = 85.0 / 25.4 * 72.0;
const PAGE_PT: f64 = 175.0 / 25.4 * 72.0;
const SINGLE_COLUMN_PX: f64 = 640.0;
const PRINT_TICK_PT: f64 = 8.0;

/// Font sizes in pixels.
pub struct Fonts {
    pub title: f64,
    pub label: f64,
    pub tick: f64,
    pub legend: f64,
}

impl Fonts {
    /// The sizes for a document `width` pixels wide: tick labels of 8 pt when the document is
    /// printed a column (85 mm) wide, or, wider than [`SINGLE_COLUMN_PX`], the page (175 mm)
    /// wide; never below 11 px on screen; titles and axis labels a little larger. Rounded up to
    /// half pixels.
    pub fn new(width: f64) -> Fonts {
        let up = |x: f64| (x * 2.0).ceil() / 2.0;
        let printed = if width <= SINGLE_COLUMN_PX { COLUMN_PT } else { PAGE_PT };
        let tick = up((width * PRINT_TICK_PT / printed).max(11.0));
        Fonts {
            title: up(tick * 1.2),
            label: up(tick * 1.08),
            tick,
            legend: tick,
        }
    }
}

pub fn dot_radius(font: f64) -> f64 {
    (font * 0.22).max(2.0)
}

pub fn circle_radius(font: f64) -> f64 {
    (font * 0.42).max(3.0)
}
