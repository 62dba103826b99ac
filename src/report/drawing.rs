//! A drawing of a rotor model (the paper's Figs. 1 and 7): the shaft's profile to scale (each
//! element's outer and inner diameter), the element boundaries and the FE node numbers as the
//! paper numbers them (1 from the left end), the bearings and pedestals under the shaft, disks and
//! flexible disks (their radius and thickness to scale), ER dampers, couplings and sensors, each
//! named above the drawing, and a scale bar.
//!
//! One scale in both directions, the largest at which the whole rotor fits the drawing area; a
//! disk given by mass and inertias is drawn with the radius of a thin disk of those, √(2 I_p / m).

use super::plot::{color, draw_glyph, render, text_width, Anchor, Canvas, Dash, Glyph, Rect, Rgb, FRAME, GRID, MUTED};
use crate::model::Rotor;
use crate::number::sig;

const WIDTH: f64 = 960.0;
const HEIGHT: f64 = 480.0;
const MARGIN: f64 = 40.0;
/// Left and right of the rotor (the row's `node` word fits).
const SIDE: f64 = 70.0;
/// Rows above the rotor for the component names, and below for the node numbers.
const TEXT: f64 = 13.0;
const SHAFT: Rgb = Rgb(0xC9, 0xD3, 0xDF);
const INK: Rgb = Rgb(0x22, 0x22, 0x22);
const WHITE: Rgb = Rgb(0xFF, 0xFF, 0xFF);

/// Where the model is drawn: pixels per metre, the left end's x, the centreline's y.
struct Scale {
    px: f64,
    x0: f64,
    y: f64,
    first: f64,
}

impl Scale {
    fn x(&self, x: f64) -> f64 {
        self.x0 + (x - self.first) * self.px
    }

    /// A length in pixels, at least `min`.
    fn len(&self, v: f64, min: f64) -> f64 {
        (v * self.px).max(min)
    }
}

/// The radius [m] a rigid disk is drawn with: a thin disk's √(2 I_p / m).
fn disk_radius(d: &crate::model::Disk) -> f64 {
    if d.mass > 0.0 {
        (2.0 * d.ip / d.mass).sqrt()
    } else {
        0.0
    }
}

/// The largest radius [m] of anything on the rotor.
fn largest_radius(r: &Rotor) -> f64 {
    let shaft = r.shaft.iter().map(|e| e.outer_diameter / 2.0);
    let disks = r.disks.iter().map(disk_radius);
    let plates = r.flexible_disks.iter().map(|d| d.outer_radius);
    let dampers = r.er_dampers.iter().map(|d| d.outer_radius);
    let couplings = r.couplings.iter().map(|c| c.radius);
    shaft
        .chain(disks)
        .chain(plates)
        .chain(dampers)
        .chain(couplings)
        .fold(0.0, f64::max)
}

/// The SVG drawing of `rotor`.
pub fn drawing(rotor: &Rotor) -> String {
    let first = rotor.nodes.first().map_or(0.0, |n| n.x);
    let length = (rotor.nodes.last().map_or(1.0, |n| n.x) - first).max(f64::MIN_POSITIVE);
    let radius = largest_radius(rotor).max(length * 1e-3);
    // Room for the names above, the supports and the node numbers below.
    let (top, bottom) = (MARGIN + 3.0 * TEXT * 1.4, MARGIN + 2.0 * TEXT * 1.4 + 30.0);
    let px = ((WIDTH - 2.0 * SIDE) / length).min((HEIGHT - top - bottom) / (2.0 * radius));
    let s = Scale {
        px,
        x0: (WIDTH - length * px) / 2.0,
        y: top + (HEIGHT - top - bottom) / 2.0,
        first,
    };
    render((WIDTH as u32, HEIGHT as u32), |c| {
        title(c, rotor);
        let shaft_r = shaft(c, rotor, &s);
        components(c, rotor, &s, shaft_r);
        node_numbers(c, rotor, &s, radius);
        scale_bar(c, &s, length);
    })
}

fn title(c: &mut Canvas, rotor: &Rotor) {
    let text = format!(
        "rotor {}: {} FE nodes, {} shaft elements",
        rotor.name,
        rotor.nodes.len(),
        rotor.shaft.len()
    );
    c.text(&text, (WIDTH / 2.0, 20.0), 16.0, INK, Anchor::Middle, true);
}

/// The shaft's elements to scale (a bore drawn white), the boundaries between them; the largest
/// outer radius drawn [px]. Elements narrower than a pixel are drawn together as one rectangle
/// and boundaries closer than `TICK_GAP` px to the last drawn are left out: a mesh of 10⁶
/// elements draws in linear time, about one rectangle per pixel column.
fn shaft(c: &mut Canvas, rotor: &Rotor, s: &Scale) -> f64 {
    let mut largest = 0.0f64;
    for run in runs(rotor, s) {
        let ro = s.len(run.outer / 2.0, 1.5);
        largest = largest.max(ro);
        c.fill_rect((run.from, s.y - ro), (run.to, s.y + ro), SHAFT, 1.0);
        c.line((run.from, s.y - ro), (run.to, s.y - ro), FRAME, 1.0, Dash::Solid);
        c.line((run.from, s.y + ro), (run.to, s.y + ro), FRAME, 1.0, Dash::Solid);
        if run.inner > 0.0 {
            let ri = s.len(run.inner / 2.0, 0.5).min(ro - 0.5);
            c.fill_rect((run.from, s.y - ri), (run.to, s.y + ri), WHITE, 1.0);
        }
    }
    // Each node's radius: the larger of its elements' (one pass; nodes are numbered from 1).
    let mut radius = vec![0.0f64; rotor.nodes.len() + 1];
    for e in &rotor.shaft {
        for n in e.nodes {
            if let Some(r) = radius.get_mut(n as usize) {
                *r = r.max(s.len(e.outer_diameter / 2.0, 1.5));
            }
        }
    }
    let mut last = f64::NEG_INFINITY;
    for n in &rotor.nodes {
        let x = s.x(n.x);
        if x - last < TICK_GAP {
            continue;
        }
        let r = radius.get(n.number as usize).copied().unwrap_or(0.0);
        c.line((x, s.y - r - 3.0), (x, s.y + r + 3.0), FRAME, 1.0, Dash::Solid);
        last = x;
    }
    // The centreline, dash-dotted as drawn in engineering.
    let (a, b) = (
        s.x(s.first) - 12.0,
        s.x(rotor.nodes.last().map_or(s.first, |n| n.x)) + 12.0,
    );
    c.line((a, s.y), (b, s.y), MUTED, 1.0, Dash::Dashed);
    largest
}

/// A name above the drawing at `x`, in the first of three rows where it overlaps no other.
fn name(c: &mut Canvas, text: &str, x: f64, colour: Rgb, taken: &mut Vec<Rect>) {
    let w = text_width(text, TEXT) + 6.0;
    // Kept inside the drawing.
    let x = x.clamp(w / 2.0 + 4.0, (WIDTH - w / 2.0 - 4.0).max(w / 2.0 + 4.0));
    for row in 0..3 {
        let y = MARGIN + 4.0 + row as f64 * TEXT * 1.4;
        let rect = (x - w / 2.0, y - TEXT * 0.7, x + w / 2.0, y + TEXT * 0.7);
        let free = !taken
            .iter()
            .any(|t| rect.0 < t.2 && t.0 < rect.2 && rect.1 < t.3 && t.1 < rect.3);
        if free || row == 2 {
            c.text(text, (x, y), TEXT, colour, Anchor::Middle, false);
            taken.push(rect);
            return;
        }
    }
}

/// A thin leader from a name's row down to the component's top.
fn leader(c: &mut Canvas, x: f64, to: f64) {
    c.line(
        (x, MARGIN + 4.0 + 3.0 * TEXT * 1.4 - 8.0),
        (x, to),
        GRID,
        1.0,
        Dash::Solid,
    );
}

fn components(c: &mut Canvas, rotor: &Rotor, s: &Scale, shaft_r: f64) {
    let mut taken: Vec<Rect> = Vec::new();
    let green = color(2);
    for d in &rotor.flexible_disks {
        let x = s.x(rotor.node_x(d.node));
        let (ro, rc) = (s.len(d.outer_radius, 4.0), s.len(d.clamp_radius, 2.0));
        let (t, tc) = (s.len(d.thickness, 2.0) / 2.0, s.len(d.clamp_thickness, 3.0) / 2.0);
        c.fill_rect((x - t, s.y - ro), (x + t, s.y + ro), green, 0.9);
        c.fill_rect((x - tc, s.y - rc), (x + tc, s.y + rc), green, 0.6);
        leader(c, x, s.y - ro);
        name(c, &format!("{} (flexible disk)", d.name), x, green, &mut taken);
    }
    for d in &rotor.disks {
        let x = s.x(rotor.node_x(d.node));
        let r = s.len(disk_radius(d), shaft_r + 3.0);
        c.fill_rect((x - 2.5, s.y - r), (x + 2.5, s.y + r), green, 0.9);
        leader(c, x, s.y - r);
        name(c, &format!("{} (disk)", d.name), x, green, &mut taken);
    }
    for d in &rotor.er_dampers {
        let x = s.x(rotor.node_x(d.node));
        let (r, w) = (s.len(d.outer_radius, shaft_r + 4.0), s.len(d.gap * 2.0, 4.0).max(8.0));
        let orange = color(1);
        c.fill_rect((x - w / 2.0, s.y - r), (x + w / 2.0, s.y + r), orange, 0.35);
        for (a, b) in [
            ((x - w / 2.0, s.y - r), (x + w / 2.0, s.y - r)),
            ((x - w / 2.0, s.y + r), (x + w / 2.0, s.y + r)),
            ((x - w / 2.0, s.y - r), (x - w / 2.0, s.y + r)),
            ((x + w / 2.0, s.y - r), (x + w / 2.0, s.y + r)),
        ] {
            c.line(a, b, orange, 1.6, Dash::Solid);
        }
        leader(c, x, s.y - r);
        name(c, &format!("{} (ER damper)", d.name), x, orange, &mut taken);
    }
    for k in &rotor.couplings {
        let x = s.x(rotor.node_x(k.node));
        let (r, half) = (s.len(k.radius, shaft_r + 2.0), s.len(k.length, 4.0) / 2.0);
        let brown = color(5);
        c.fill_rect((x - half, s.y - r), (x + half, s.y + r), brown, 0.7);
        leader(c, x, s.y - r);
        name(c, &format!("{} (coupling)", k.name), x, brown, &mut taken);
    }
    for sensor in &rotor.sensors {
        let x = s.x(rotor.node_x(sensor.node));
        let purple = color(4);
        draw_glyph(c, Glyph::Probe, (x, s.y - shaft_r - 2.0), 6.0, purple);
        leader(c, x, s.y - shaft_r - 14.0);
        name(c, &format!("{} (sensor)", sensor.name), x, purple, &mut taken);
    }
    let grey = color(7);
    for b in &rotor.bearings {
        let x = s.x(rotor.node_x(b.node));
        let on = b.on.as_ref().map_or(String::new(), |p| format!(" on {}", p.name));
        support(c, (x, s.y + shaft_r), grey);
        leader(c, x, s.y - shaft_r);
        name(c, &format!("{} (bearing{on})", b.name), x, INK, &mut taken);
    }
    for p in &rotor.pedestals {
        let x = s.x(rotor.node_x(p.node));
        c.fill_rect(
            (x - 8.0, s.y + shaft_r + 20.0),
            (x + 8.0, s.y + shaft_r + 28.0),
            grey,
            0.8,
        );
        name(c, &format!("{} (pedestal)", p.name), x, INK, &mut taken);
    }
}

/// A bearing: a triangle from the shaft's underside to a hatched ground line.
fn support(c: &mut Canvas, (x, y): (f64, f64), colour: Rgb) {
    draw_glyph(c, Glyph::Support, (x, y), 7.0, colour);
    let ground = y + 1.6 * 7.0 + 1.0;
    c.line((x - 11.0, ground), (x + 11.0, ground), INK, 1.4, Dash::Solid);
    for k in 0..5 {
        let hx = x - 10.0 + 5.0 * k as f64;
        c.line((hx, ground), (hx - 4.0, ground + 5.0), INK, 1.0, Dash::Solid);
    }
}

/// The FE node numbers in a row under the drawing, every k-th where they would crowd (the first
/// and last always).
/// Element boundaries closer than this [px] to the last one drawn are not drawn.
const TICK_GAP: f64 = 2.0;

/// A stretch of shaft drawn as one rectangle: from, to [px]; the diameters [m] (the largest
/// outer and the smallest inner of its elements).
struct Run {
    from: f64,
    to: f64,
    outer: f64,
    inner: f64,
}

/// The shaft's elements as runs: one per element, but an element joins the run before it while
/// that is under a pixel wide (at most about one run per pixel column, however fine the mesh).
fn runs(rotor: &Rotor, s: &Scale) -> Vec<Run> {
    let mut out: Vec<Run> = Vec::new();
    for e in &rotor.shaft {
        let (a, b) = (s.x(rotor.node_x(e.nodes[0])), s.x(rotor.node_x(e.nodes[1])));
        match out.last_mut() {
            Some(r) if r.to - r.from < 1.0 => {
                r.to = b;
                r.outer = r.outer.max(e.outer_diameter);
                r.inner = r.inner.min(e.inner_diameter);
            }
            _ => out.push(Run {
                from: a,
                to: b,
                outer: e.outer_diameter,
                inner: e.inner_diameter,
            }),
        }
    }
    out
}

fn node_numbers(c: &mut Canvas, rotor: &Rotor, s: &Scale, radius: f64) {
    let y = (s.y + radius * s.px).max(s.y + 30.0) + TEXT * 1.4;
    let widest = rotor
        .nodes
        .iter()
        .map(|n| text_width(&n.number.to_string(), TEXT))
        .fold(0.0, f64::max);
    let spacing = rotor
        .nodes
        .windows(2)
        .map(|w| (w[1].x - w[0].x) * s.px)
        .fold(f64::INFINITY, f64::min);
    let every = if spacing.is_finite() && spacing > 0.0 {
        ((widest + 4.0) / spacing).ceil().max(1.0) as usize
    } else {
        1
    };
    let last = rotor.nodes.len().saturating_sub(1);
    c.text("node", (s.x0 - 8.0, y), TEXT, MUTED, Anchor::Right, false);
    let mut right_edge = f64::NEG_INFINITY;
    for (i, n) in rotor.nodes.iter().enumerate() {
        let x = s.x(n.x);
        let w = text_width(&n.number.to_string(), TEXT);
        if (i % every == 0 || i == last) && x - w / 2.0 > right_edge + 3.0 {
            c.text(&n.number.to_string(), (x, y), TEXT, INK, Anchor::Middle, false);
            c.line((x, y - TEXT * 0.9), (x, y - TEXT * 0.6), MUTED, 1.0, Dash::Solid);
            right_edge = x + w / 2.0;
        }
    }
}

/// A bar of a round length (1, 2 or 5 × 10ⁿ mm, about a fifth of the rotor) at the bottom left.
fn scale_bar(c: &mut Canvas, s: &Scale, length: f64) {
    let raw = length / 5.0;
    let e = raw.log10().floor();
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * 10f64.powf(e))
        .rfind(|v| *v <= raw)
        .unwrap_or(raw);
    let (x, y) = (MARGIN, HEIGHT - MARGIN / 2.0);
    let w = step * s.px;
    c.line((x, y), (x + w, y), INK, 2.0, Dash::Solid);
    c.line((x, y - 4.0), (x, y + 4.0), INK, 1.0, Dash::Solid);
    c.line((x + w, y - 4.0), (x + w, y + 4.0), INK, 1.0, Dash::Solid);
    c.text(
        &format!("{} mm", sig(step * 1e3, 3)),
        (x + w + 6.0, y),
        TEXT,
        INK,
        Anchor::Left,
        false,
    );
}
