//! The mode shapes (the paper's Figs. 9 and 15): one panel per mode, all of one width, the
//! shaft's lateral deflection Re Y along the axis between the nodes as the shaft element
//! interpolates it (its shape functions over the nodal Z and ψ), markers at the bearings, disks,
//! dampers, couplings and sensors (a key under the title), each flexible disk's deformed face
//! (its one-nodal-diameter deflection A(r), drawn edge on), and each mode's whirl in its title.
//!
//! A mode is turned in phase so that its largest shaft deflection is real and positive, then
//! scaled by its largest displacement (shaft or disk). A general (anisotropic) system's mode is
//! drawn in the plane, Y or Z, of its larger deflection, said in its title.

use std::collections::BTreeMap;

use super::plot::{svg_grid_with, Chart, Extras, Glyph, Item, Mark, Overlay, Series};
use crate::analysis::modes::{ModalResult, Mode};
use crate::analysis::Whirl;
use crate::elements::flexible_disk::circle_radii;
use crate::elements::shaft::shape_functions;
use crate::model::{FlexibleDisk, Rotor};
use crate::number::sig;
use crate::report::tables::whirl_word;

/// Points drawn per shaft element.
const SAMPLES: usize = 16;
/// Panel size [px].
const PANEL: (u32, u32) = (720, 230);
/// The y axis: ±this (deflection normalised to 1, room for the disk's face and the glyphs).
const Y_SPAN: f64 = 1.6;
/// A flexible disk's face spans ±this on the y axis (its radius, drawn to no scale).
const DISK_HALF_HEIGHT: f64 = 0.45;

/// One mode's displacements as read from its shape vector: a DOF's Y part, turned in phase.
struct Shape<'a> {
    mode: &'a Mode,
    index: &'a BTreeMap<&'a str, usize>,
    /// e^{−jθ} that makes the largest shaft deflection real.
    turn: (f64, f64),
    /// A general system's mode drawn in Z (vertical) rather than Y.
    vertical: bool,
}

impl Shape<'_> {
    /// The DOF `label`'s part in the drawn plane as a complex number: the value itself, or on a
    /// general system (its Z part u, its conjugate part w, `analysis::general`) Y = u + w, or
    /// Z = −j(u − w) where that is the larger.
    fn raw(&self, label: &str) -> (f64, f64) {
        let at = |l: &str| {
            self.index
                .get(l)
                .map(|&i| (self.mode.shape_re[i], self.mode.shape_im[i]))
        };
        let (a, b) = at(label).unwrap_or((0.0, 0.0));
        match at(&format!("conj({label})")) {
            Some((c, d)) if self.vertical => (b - d, c - a),
            Some((c, d)) => (a + c, b + d),
            None => (a, b),
        }
    }

    /// The largest shaft deflection in the drawn plane.
    fn largest(&self, rotor: &Rotor) -> (f64, f64) {
        rotor
            .nodes
            .iter()
            .map(|n| self.raw(&z_label(n.number)))
            .max_by(|a, b| a.0.hypot(a.1).total_cmp(&b.0.hypot(b.1)))
            .unwrap_or((1.0, 0.0))
    }

    /// Re of the DOF `label`'s Y part after the turn.
    fn re(&self, label: &str) -> f64 {
        let (a, b) = self.raw(label);
        a * self.turn.0 - b * self.turn.1
    }
}

fn z_label(node: u32) -> String {
    format!("n{node}.Z")
}

fn psi_label(node: u32) -> String {
    format!("n{node}.psi")
}

/// The deflection along element `e` at ξ from its nodal values.
pub fn interpolate(e: &crate::model::ShaftElement, nodal: [f64; 4], xi: f64) -> f64 {
    let n = shape_functions(e, xi);
    (0..4).map(|k| n[k] * nodal[k]).sum()
}

/// A flexible disk's plate deflection Re A(r) from the clamp circle r_c (A = r_c ψ, A′ = ψ) out to
/// the rim, cubic Hermite between its nodal circles, as (r, A) pairs; the collar inside r_c tilts
/// rigidly (A = r ψ).
fn plate_profile(d: &FlexibleDisk, s: &Shape, psi: f64) -> Vec<(f64, f64)> {
    let circles: Vec<(f64, f64, f64)> = circle_radii(d)
        .into_iter()
        .map(|r| {
            let mm = sig(r * 1e3, 6);
            (
                r,
                s.re(&format!("{}.A@{mm}mm", d.name)),
                s.re(&format!("{}.dA@{mm}mm", d.name)),
            )
        })
        .collect();
    let mut out = vec![(0.0, 0.0)];
    let mut last = (d.clamp_radius, d.clamp_radius * psi, psi);
    out.push((last.0, last.1));
    for &(r, a, da) in &circles {
        let h = r - last.0;
        for k in 1..=8 {
            let t = f64::from(k) / 8.0;
            let (t2, t3) = (t * t, t * t * t);
            let v = (2.0 * t3 - 3.0 * t2 + 1.0) * last.1
                + (t3 - 2.0 * t2 + t) * h * last.2
                + (-2.0 * t3 + 3.0 * t2) * a
                + (t3 - t2) * h * da;
            out.push((last.0 + t * h, v));
        }
        last = (r, a, da);
    }
    out
}

/// The figure: one panel per mode of `r`, on `rotor`.
pub fn figure(title: &str, r: &ModalResult, rotor: &Rotor) -> String {
    let index: BTreeMap<&str, usize> = r.dofs.iter().enumerate().map(|(i, l)| (l.as_str(), i)).collect();
    let length_mm = rotor.nodes.last().map_or(1.0, |n| n.x * 1e3) - rotor.nodes.first().map_or(0.0, |n| n.x * 1e3);
    let mut charts = Vec::new();
    let mut overlays = Vec::new();
    for (k, m) in r.modes.iter().enumerate() {
        let (chart, overlay) = panel(k, m, &index, rotor, length_mm);
        charts.push(chart);
        overlays.push(overlay);
    }
    let extras = Extras {
        overlays,
        key: key(rotor),
    };
    svg_grid_with(&charts, 1, PANEL.0, PANEL.1, title, &extras)
}

/// The glyphs' key: what the rotor has.
fn key(rotor: &Rotor) -> Vec<(String, Glyph, usize)> {
    let mut key = Vec::new();
    let mut add = |present: bool, words: &str, glyph: Glyph, colour: usize| {
        if present {
            key.push((words.to_string(), glyph, colour));
        }
    };
    add(!rotor.bearings.is_empty(), "bearing", Glyph::Support, 7);
    add(!rotor.disks.is_empty(), "disk", Glyph::Bar, 2);
    add(
        !rotor.flexible_disks.is_empty(),
        "flexible disk (face, edge on)",
        Glyph::Bar,
        2,
    );
    add(!rotor.er_dampers.is_empty(), "ER damper", Glyph::Square, 1);
    add(!rotor.couplings.is_empty(), "coupling", Glyph::Diamond, 5);
    add(!rotor.sensors.is_empty(), "sensor", Glyph::Probe, 4);
    key
}

fn panel(k: usize, m: &Mode, index: &BTreeMap<&str, usize>, rotor: &Rotor, length_mm: f64) -> (Chart, Overlay) {
    let mut s = Shape {
        mode: m,
        index,
        turn: (1.0, 0.0),
        vertical: false,
    };
    let horizontal = s.largest(rotor);
    s.vertical = true;
    let vertical = s.largest(rotor);
    s.vertical = vertical.0.hypot(vertical.1) > horizontal.0.hypot(horizontal.1);
    let general = index.contains_key("conj(n1.Z)");
    let largest = if s.vertical { vertical } else { horizontal };
    let size = largest.0.hypot(largest.1);
    if size > 0.0 {
        s.turn = (largest.0 / size, -largest.1 / size);
    }
    let node_z = |n: u32| s.re(&z_label(n));
    let node_psi = |n: u32| s.re(&psi_label(n));
    let profiles: Vec<(&FlexibleDisk, Vec<(f64, f64)>)> = rotor
        .flexible_disks
        .iter()
        .map(|d| (d, plate_profile(d, &s, node_psi(d.node))))
        .collect();
    let plate_max = profiles
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.1.abs()))
        .fold(0.0, f64::max);
    let scale = rotor
        .nodes
        .iter()
        .map(|n| node_z(n.number).abs())
        .fold(plate_max, f64::max)
        .max(f64::MIN_POSITIVE);

    let mut shaft = Vec::new();
    for e in &rotor.shaft {
        let (a, b) = (e.nodes[0], e.nodes[1]);
        let nodal = [node_z(a), node_psi(a), node_z(b), node_psi(b)];
        let x0 = rotor.node_x(a);
        let from = if shaft.is_empty() { 0 } else { 1 };
        for i in from..=SAMPLES {
            let xi = i as f64 / SAMPLES as f64;
            shaft.push(((x0 + xi * e.length) * 1e3, interpolate(e, nodal, xi) / scale));
        }
    }
    let nodes: Vec<(f64, f64)> = rotor
        .nodes
        .iter()
        .map(|n| (n.x * 1e3, node_z(n.number) / scale))
        .collect();
    let mut series = vec![
        Series {
            label: String::new(),
            points: shaft,
            mark: Mark::Line,
            color: 0,
        },
        Series {
            label: String::new(),
            points: nodes,
            mark: Mark::Dots,
            color: 0,
        },
    ];
    // The same exaggeration axially as laterally, for the panel's proportions (about 640 px of
    // plot for the shaft's length, 160 px for the y axis's 2 Y_SPAN).
    let axial = length_mm * (160.0 / (2.0 * Y_SPAN)) / 640.0;
    for (d, profile) in &profiles {
        let (x, y) = (rotor.node_x(d.node) * 1e3, node_z(d.node) / scale);
        let face: Vec<(f64, f64)> = profile
            .iter()
            .rev()
            .map(|&(r, a)| (x - axial * a / scale, y + DISK_HALF_HEIGHT * r / d.outer_radius))
            .chain(
                profile
                    .iter()
                    .map(|&(r, a)| (x + axial * a / scale, y - DISK_HALF_HEIGHT * r / d.outer_radius)),
            )
            .collect();
        series.push(Series {
            label: String::new(),
            points: face,
            mark: Mark::Line,
            color: 2,
        });
    }
    let at = |node: u32| (rotor.node_x(node) * 1e3, node_z(node) / scale);
    let mut overlay = Overlay::default();
    let mut glyph = |node: u32, glyph: Glyph, color: usize| {
        overlay.items.push(Item::Glyph {
            at: at(node),
            glyph,
            color,
        })
    };
    rotor.bearings.iter().for_each(|b| glyph(b.node, Glyph::Support, 7));
    rotor.disks.iter().for_each(|d| glyph(d.node, Glyph::Bar, 2));
    rotor.er_dampers.iter().for_each(|d| glyph(d.node, Glyph::Square, 1));
    rotor.couplings.iter().for_each(|c| glyph(c.node, Glyph::Diamond, 5));
    rotor.sensors.iter().for_each(|s| glyph(s.node, Glyph::Probe, 4));

    let whirl = if m.is_rigid_body() {
        "rigid body".to_string()
    } else if m.whirl == Whirl::Standing {
        "standing (no whirl direction at rest)".to_string()
    } else {
        format!("{} whirl", whirl_word(m.whirl))
    };
    let damping = m.log_dec.map_or(String::new(), |d| format!(", δ = {}", sig(d, 3)));
    let (plane, y_label) = match (general, s.vertical) {
        (false, _) => ("", "deflection (normalised)"),
        (true, false) => (" (horizontal, Y)", "Y deflection (normalised)"),
        (true, true) => (" (vertical, Z)", "Z deflection (normalised)"),
    };
    let chart = Chart {
        title: format!("mode {}: {} Hz{damping}, {whirl}{plane}", k + 1, sig(m.frequency_hz, 5)),
        x_label: "x [mm]".into(),
        y_label: y_label.into(),
        series,
        y_log: false,
        x_range: None,
        y_range: Some((-Y_SPAN, Y_SPAN)),
        ..Chart::default()
    };
    (chart, overlay)
}
