//! The legend: its entries and size, where it goes (a corner free of data, or outside), and drawing it.

use super::canvas::{Anchor, Canvas};
use super::layout::Plot;
use super::shape::{lerp, Shape};
use super::style::{circle_radius, color, dot_radius, Dash, Rgb, INK, LEGEND_EDGE, LINE_WIDTH, THIN, WHITE};
use super::text::{clean, text_width};
use super::{Chart, Mark};

pub struct Legend {
    pub entries: Vec<(String, Mark, Rgb)>,
    font: f64,
    row: f64,
    pad: f64,
    glyph: f64,
    column: f64,
}

impl Legend {
    pub fn new(chart: &Chart, font: f64) -> Legend {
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

    pub fn rows_fitting(&self, height: f64) -> usize {
        (((height - 2.0 * self.pad) / self.row).floor().max(1.0) as usize).min(self.entries.len().max(1))
    }

    /// Width and height with `rows` rows per column.
    pub fn size(&self, rows: usize) -> (f64, f64) {
        let columns = self.entries.len().div_ceil(rows.max(1));
        (
            self.pad + columns as f64 * self.column,
            2.0 * self.pad + rows as f64 * self.row,
        )
    }

    pub fn draw(&self, canvas: &mut Canvas, (x, y): (f64, f64), rows: usize) {
        let rows = rows.max(1);
        let (w, h) = self.size(rows);
        canvas.fill_rect((x, y), (x + w, y + h), WHITE, 0.9);
        let edges = [(x, y), (x + w, y), (x + w, y + h), (x, y + h), (x, y)];
        for e in edges.windows(2) {
            canvas.line(e[0], e[1], LEGEND_EDGE, THIN, Dash::Solid);
        }
        for (i, (label, mark, c)) in self.entries.iter().enumerate() {
            let (col, row) = (i / rows, i % rows);
            let gx = x + self.pad + col as f64 * self.column;
            let gy = y + self.pad + (row as f64 + 0.5) * self.row;
            match mark.dash() {
                Some(dash) => canvas.line((gx, gy), (gx + self.glyph, gy), *c, LINE_WIDTH, dash),
                None if *mark == Mark::Dots => {
                    canvas.circle((gx + self.glyph / 2.0, gy), dot_radius(self.font), *c, true)
                }
                None => canvas.circle((gx + self.glyph / 2.0, gy), circle_radius(self.font), *c, false),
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

/// Where the legend goes.
#[derive(Clone, Copy)]
pub enum Placement {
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
pub fn place_inside(legend: &Legend, shapes: &[Shape], plot: &Plot) -> Option<((f64, f64), usize)> {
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
