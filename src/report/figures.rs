//! The figure of each result, as SVG: mode shapes along the shaft, response curves, convergence.
//! (The Campbell diagram is drawn by `campbell_figure`.)

use super::plot::{svg, svg_grid, Chart, Mark, Series};
use crate::analysis::convergence::ConvergenceResult;
use crate::analysis::frf::FrfResult;
use crate::analysis::modes::ModalResult;
use crate::analysis::study::StudyResult;
use crate::analysis::unbalance::UnbalanceResult;
use crate::model::Rotor;
use crate::report::number::sig;
use crate::report::tables::whirl_word;

const RPM: f64 = 60.0 / std::f64::consts::TAU;

fn chart(title: &str, x: &str, y: &str, series: Vec<Series>) -> Chart {
    Chart {
        title: title.to_string(),
        x_label: x.to_string(),
        y_label: y.to_string(),
        series,
        y_log: false,
        x_range: None,
        y_range: None,
    }
}

fn line(label: String, points: Vec<(f64, f64)>, color: usize) -> Series {
    Series {
        label,
        points,
        mark: Mark::Line,
        color,
    }
}

pub fn figure(title: &str, result: &StudyResult, rotor: &Rotor) -> String {
    match result {
        StudyResult::Modes(r) => modes(title, r, rotor),
        StudyResult::Frf(r) => frf(title, r),
        StudyResult::Unbalance(r) => unbalance(title, r),
        StudyResult::Convergence(r) => convergence(title, r),
        StudyResult::Campbell(r) => super::campbell_figure::figure(title, r),
    }
}

/// One panel per mode: the shaft's lateral deflection Re Z along the axis, normalised to the
/// largest |Z|, and each flexible disk's rim deflection A(r_o) (axial, same scale) at its node.
fn modes(title: &str, r: &ModalResult, rotor: &Rotor) -> String {
    let charts: Vec<Chart> = r
        .modes
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let z = |n: usize| (m.shape_re[2 * n], m.shape_im[2 * n]);
            let scale = (0..rotor.nodes.len())
                .map(|n| z(n).0.hypot(z(n).1))
                .fold(0.0, f64::max)
                .max(f64::MIN_POSITIVE);
            let shaft: Vec<(f64, f64)> = rotor
                .nodes
                .iter()
                .enumerate()
                .map(|(n, node)| (node.x * 1e3, z(n).0 / scale))
                .collect();
            let mut series = vec![Series {
                label: "shaft".into(),
                points: shaft.clone(),
                mark: Mark::Line,
                color: 0,
            }];
            series.push(Series {
                label: String::new(),
                points: shaft,
                mark: Mark::Dots,
                color: 0,
            });
            for d in &rotor.flexible_disks {
                if let Some(rim) = r.dofs.iter().rposition(|l| l.starts_with(&format!("{}.A@", d.name))) {
                    let x = rotor.node_x(d.node) * 1e3;
                    series.push(Series {
                        label: format!("{} rim (axial)", d.name),
                        points: vec![(x, m.shape_re[rim] / scale)],
                        mark: Mark::Circles,
                        color: 3,
                    });
                }
            }
            let whirl = if m.is_rigid_body() {
                "rigid body"
            } else {
                whirl_word(m.whirl)
            };
            chart(
                &format!("mode {}: {} Hz, {whirl}", k + 1, sig(m.frequency_hz, 5)),
                "x [mm]",
                "deflection (normalised)",
                series,
            )
        })
        .collect();
    svg_grid(&charts, 1, 720, 220, title)
}

fn frf(title: &str, r: &FrfResult) -> String {
    let f = &r.frequencies_hz;
    let magnitude = chart(
        &format!(
            "force at node {}, response at node {}, {} rpm",
            r.input_node,
            r.output_node,
            sig(r.speed_rad_s * RPM, 5)
        ),
        "frequency [Hz]",
        "|H| [dB re 1 m/N]",
        vec![line(
            String::new(),
            f.iter().copied().zip(r.magnitude_db.iter().copied()).collect(),
            0,
        )],
    );
    let phase = chart(
        "phase",
        "frequency [Hz]",
        "phase [°]",
        vec![line(
            String::new(),
            f.iter()
                .copied()
                .zip(r.phase_rad.iter().map(|p| p.to_degrees()))
                .collect(),
            1,
        )],
    );
    svg_grid(&[magnitude, phase], 1, 800, 300, title)
}

fn unbalance(title: &str, r: &UnbalanceResult) -> String {
    let series = r
        .series
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let points = r
                .speeds_rad_s
                .iter()
                .zip(&s.amplitude_m)
                .map(|(w, a)| (w * RPM, a * 1e6))
                .collect();
            line(format!("V_ER = {} kV", sig(s.voltage_v / 1e3, 4)), points, i)
        })
        .collect();
    let output = r.series.first().map_or(String::new(), |s| s.output.clone());
    let mut c = chart(
        title,
        "spin speed [rpm]",
        &format!("whirl radius at {output} [µm]"),
        series,
    );
    c.y_log = true;
    svg(&c, 800, 500)
}

fn convergence(title: &str, r: &ConvergenceResult) -> String {
    let count = r.frequencies_hz.first().map_or(0, Vec::len);
    let charts: Vec<Chart> = (0..count)
        .map(|k| {
            let points: Vec<(f64, f64)> = r
                .values
                .iter()
                .zip(&r.frequencies_hz)
                .map(|(v, f)| (*v as f64, f[k]))
                .collect();
            let series = vec![
                line(String::new(), points.clone(), k),
                Series {
                    label: String::new(),
                    points,
                    mark: Mark::Dots,
                    color: k,
                },
            ];
            chart(&format!("mode {}", k + 1), &r.vary, "frequency [Hz]", series)
        })
        .collect();
    svg_grid(&charts, count.clamp(1, 3), 360, 280, title)
}
