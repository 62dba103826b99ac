//! The readable table each study prints on stdout (numbers to fixed significant figures).

use std::fmt::Write;

use crate::analysis::campbell::CampbellResult;
use crate::analysis::convergence::ConvergenceResult;
use crate::analysis::frf::FrfResult;
use crate::analysis::impulse::ImpulseResult;
use crate::analysis::modes::ModalResult;
use crate::analysis::simulate::SimulateResult;
use crate::analysis::study::StudyResult;
use crate::analysis::unbalance::{Branch, UnbalanceResult, UnbalanceSeries};
use crate::analysis::Whirl;
use crate::number::sig;

const RPM: f64 = 60.0 / std::f64::consts::TAU;

pub fn table(title: &str, result: &StudyResult) -> String {
    let mut out = format!("{title}\n");
    match result {
        StudyResult::Modes(r) => modes(&mut out, r),
        StudyResult::Campbell(r) => campbell(&mut out, r),
        StudyResult::Frf(r) => frf(&mut out, r),
        StudyResult::Unbalance(r) => unbalance(&mut out, r),
        StudyResult::Convergence(r) => convergence(&mut out, r),
        StudyResult::Impulse(r) => impulse(&mut out, r),
        StudyResult::Simulate(r) => simulate(&mut out, r),
    }
    out
}

pub fn whirl_word(w: Whirl) -> &'static str {
    match w {
        Whirl::Forward => "forward",
        Whirl::Backward => "backward",
        Whirl::Standing => "standing",
        Whirl::Real => "real",
        Whirl::Mixed => "mixed",
    }
}

fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or("—".to_string(), |v| sig(v, digits))
}

fn modes(out: &mut String, r: &ModalResult) {
    let _ = writeln!(
        out,
        "  speed {} rpm, V_ER {} V",
        sig(r.speed_rad_s * RPM, 6),
        sig(r.voltage_v, 6)
    );
    let _ = writeln!(
        out,
        "  {:>4}  {:>12}  {:>12}  {:>10}  {:>10}  {:>10}  whirl",
        "mode", "f_n [Hz]", "f_d [Hz]", "zeta", "log dec", "tau [s]"
    );
    for (i, m) in r.modes.iter().enumerate() {
        let whirl = if m.is_rigid_body() {
            "rigid body"
        } else {
            whirl_word(m.whirl)
        };
        let _ = writeln!(
            out,
            "  {:>4}  {:>12}  {:>12}  {:>10}  {:>10}  {:>10}  {}",
            i + 1,
            sig(m.frequency_hz, 6),
            sig(m.damped_frequency_hz, 6),
            sig(m.damping_ratio, 4),
            opt(m.log_dec, 4),
            opt(m.time_constant_s, 4),
            whirl
        );
        // A general system's mode: its forward fraction and largest orbit.
        if let Some(fraction) = m.forward_fraction {
            if let Some(o) = m.orbits.iter().max_by(|a, b| a.major.total_cmp(&b.major)) {
                let _ = writeln!(
                    out,
                    "        forward fraction {}, largest orbit at {}: semi-axes {} / {}, inclined {} deg",
                    sig(fraction, 4),
                    o.station,
                    sig(o.major, 4),
                    sig(o.minor, 4),
                    sig(o.inclination_rad.to_degrees(), 4)
                );
            }
        }
    }
}

fn frf(out: &mut String, r: &FrfResult) {
    let _ = writeln!(
        out,
        "  force at node {}, response at node {}, speed {} rpm, {} frequencies from {} to {} Hz",
        r.input_node,
        r.output_node,
        sig(r.speed_rad_s * RPM, 6),
        r.frequencies_hz.len(),
        sig(*r.frequencies_hz.first().unwrap_or(&0.0), 6),
        sig(*r.frequencies_hz.last().unwrap_or(&0.0), 6)
    );
    let _ = writeln!(
        out,
        "  {:>4}  {:>10}  {:>12}  {:>9}  {:>10}  {:>8}",
        "peak", "f [Hz]", "|H| [m/N]", "dB", "phase [°]", "Q"
    );
    for (k, p) in r.peaks.iter().enumerate() {
        let _ = writeln!(
            out,
            "  {:>4}  {:>10}  {:>12}  {:>9}  {:>10}  {:>8}",
            k + 1,
            sig(p.frequency_hz, 6),
            sig(p.amplitude, 4),
            sig(20.0 * p.amplitude.log10(), 4),
            sig(p.phase_rad.to_degrees(), 4),
            p.q_factor.map_or("—".to_string(), |q| sig(q, 3))
        );
    }
}

/// A series' largest response: its highest refined peak, or the sweep's largest point when that
/// is higher (a response still rising at the end of the sweep); (amplitude [m], speed [rpm], Q).
fn largest_peak(r: &UnbalanceResult, s: &UnbalanceSeries) -> (f64, f64, Option<f64>) {
    let (i, grid) = s
        .amplitude_m
        .iter()
        .copied()
        .enumerate()
        .fold((0, 0.0), |best, (i, a)| if a > best.1 { (i, a) } else { best });
    let at_grid = (grid, r.speeds_rad_s.get(i).copied().unwrap_or(0.0) * RPM, None);
    s.peaks
        .iter()
        .filter(|p| p.amplitude_m >= grid)
        .max_by(|a, b| a.amplitude_m.total_cmp(&b.amplitude_m))
        .map_or(at_grid, |p| (p.amplitude_m, p.speed_rpm, p.q_factor))
}

fn unbalance(out: &mut String, r: &UnbalanceResult) {
    let _ = writeln!(
        out,
        "  unbalance {} g·mm at node {}, {} speeds",
        sig(r.unbalance_kg_m * 1e6, 6),
        r.unbalance_node,
        r.speeds_rad_s.len()
    );
    let _ = writeln!(
        out,
        "  {:>8}  {:>14}  {:>14}  {:>14}  {:>6}  stick ranges [rpm]",
        "V_ER [V]", "output", "peak [um]", "at [rpm]", "Q"
    );
    for s in &r.series {
        let (peak, at, q) = largest_peak(r, s);
        let _ = writeln!(
            out,
            "  {:>8}  {:>14}  {:>14}  {:>14}  {:>6}  {}",
            sig(s.voltage_v, 6),
            s.output,
            sig(peak * 1e6, 5),
            sig(at, 5),
            q.map_or("—".to_string(), |q| sig(q, 3)),
            stick_ranges(&r.speeds_rad_s, &s.branch)
        );
        // A general system's orbit: the speed ranges where the output whirls backward.
        if let Some(e) = &s.ellipse {
            let backward: Vec<String> = runs(&r.speeds_rad_s, &e.whirl, Whirl::Backward);
            let _ = writeln!(
                out,
                "  {:>8}  elliptical orbit (major semi-axis above); backward whirl [rpm]: {}",
                "",
                if backward.is_empty() {
                    "—".to_string()
                } else {
                    backward.join(", ")
                }
            );
        }
    }
}

/// The speed ranges [rpm] where `whirl` equals `which`, `a–b`.
fn runs(speeds: &[f64], whirl: &[Whirl], which: Whirl) -> Vec<String> {
    let mut out = Vec::new();
    let mut start: Option<usize> = None;
    for i in 0..=whirl.len() {
        let on = whirl.get(i) == Some(&which);
        match (on, start) {
            (true, None) => start = Some(i),
            (false, Some(a)) => {
                out.push(format!("{}–{}", sig(speeds[a] * RPM, 5), sig(speeds[i - 1] * RPM, 5)));
                start = None;
            }
            _ => {}
        }
    }
    out
}

/// The speed ranges on the stick branch, `a–b, c–d`, or `—`.
fn stick_ranges(speeds: &[f64], branch: &[Branch]) -> String {
    let mut ranges = Vec::new();
    let mut start: Option<f64> = None;
    for (i, b) in branch.iter().enumerate() {
        match (b, start) {
            (Branch::Stick, None) => start = Some(speeds[i]),
            (Branch::Stick, Some(_)) => {}
            (_, Some(a)) => {
                ranges.push(format!("{}–{}", sig(a * RPM, 4), sig(speeds[i - 1] * RPM, 4)));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(a) = start {
        ranges.push(format!(
            "{}–{}",
            sig(a * RPM, 4),
            sig(speeds[speeds.len() - 1] * RPM, 4)
        ));
    }
    if ranges.is_empty() {
        "—".to_string()
    } else {
        ranges.join(", ")
    }
}

fn convergence(out: &mut String, r: &ConvergenceResult) {
    let count = r.frequencies_hz.first().map_or(0, Vec::len);
    let header: Vec<String> = (1..=count)
        .map(|k| format!("{:>12}", format!("mode {k} [Hz]")))
        .collect();
    let _ = writeln!(out, "  {:>8}  {}", r.vary, header.join("  "));
    for (v, f) in r.values.iter().zip(&r.frequencies_hz) {
        let row: Vec<String> = f.iter().map(|x| format!("{:>12}", sig(*x, 6))).collect();
        let _ = writeln!(out, "  {:>8}  {}", v, row.join("  "));
    }
}

fn campbell(out: &mut String, r: &CampbellResult) {
    let (first, last) = (
        r.speeds_rad_s.first().copied().unwrap_or(0.0),
        r.speeds_rad_s.last().copied().unwrap_or(0.0),
    );
    let _ = writeln!(
        out,
        "  {} speeds from {} to {} rpm, {} branches",
        r.speeds_rad_s.len(),
        sig(first * RPM, 6),
        sig(last * RPM, 6),
        r.branches.len()
    );
    let _ = writeln!(
        out,
        "  {:>6}  {:>9}  {:>12}  {:>12}  {:>9}",
        "branch", "whirl", "f(0) [Hz]", "f(end) [Hz]", "min δ"
    );
    for (i, b) in r.branches.iter().enumerate() {
        let min_log_dec = b.log_dec.iter().copied().fold(f64::INFINITY, f64::min);
        let _ = writeln!(
            out,
            "  {:>6}  {:>9}  {:>12}  {:>12}  {:>9}",
            i + 1,
            whirl_word(b.whirl),
            sig(b.frequency_hz.first().copied().unwrap_or(0.0), 6),
            sig(b.frequency_hz.last().copied().unwrap_or(0.0), 6),
            sig(min_log_dec, 3)
        );
    }
    let _ = writeln!(out, "  critical speeds:");
    let _ = writeln!(
        out,
        "  {:>10}  {:>10}  {:>9}  {:>6}  {:>8}",
        "speed [rpm]", "f [Hz]", "whirl", "branch", "harmonic"
    );
    for c in &r.critical_speeds {
        // A crossing whose refinement lost its branch is only interpolated: say so on its row.
        let flag = if c.refined {
            ""
        } else {
            "  (interpolated: the refinement lost the branch)"
        };
        let _ = writeln!(
            out,
            "  {:>11}  {:>10}  {:>9}  {:>6}  {:>8}{flag}",
            sig(c.speed_rpm, 6),
            sig(c.frequency_hz, 6),
            whirl_word(c.whirl),
            c.branch + 1,
            sig(c.harmonic, 3)
        );
    }
}

fn impulse(out: &mut String, r: &ImpulseResult) {
    let _ = writeln!(
        out,
        "  impact {} N*s at node {}, response Y at {} (node {}), step {} ms",
        sig(r.impulse_n_s, 4),
        r.input_node,
        r.output,
        r.output_node,
        sig(r.time_step_s * 1e3, 4)
    );
    let _ = writeln!(
        out,
        "  {:>9}  {:>10}  {:>14}  {:>10}",
        "V_ER [kV]", "peak [µm]", "1/e decay [s]", "final [µm]"
    );
    for run in &r.runs {
        let decay = run.decay_time_s.map_or(
            format!("> {}", sig(run.time_s.last().copied().unwrap_or(0.0), 3)),
            |t| sig(t, 4),
        );
        let _ = writeln!(
            out,
            "  {:>9}  {:>10}  {:>14}  {:>10}",
            sig(run.voltage_v / 1e3, 4),
            sig(run.peak_m * 1e6, 4),
            decay,
            sig(run.final_m * 1e6, 4)
        );
    }
}

fn simulate(out: &mut String, r: &SimulateResult) {
    let s = &r.summary;
    let end = r.recording.time_s.last().copied().unwrap_or(0.0);
    let frame = match r.frame {
        crate::assembly::Frame::Rotating => "rotating",
        crate::assembly::Frame::Fixed => "fixed",
    };
    let controller = match &r.controller {
        Some(c) => format!("controller {c} from {} s", sig(r.start_s, 4)),
        None => "no controller".to_string(),
    };
    let _ = writeln!(
        out,
        "  {} rpm, {controller}, output {} (node {}), {} frame, step {} ms",
        sig(r.speed_rad_s * RPM, 5),
        r.output,
        r.output_node,
        frame,
        sig(r.time_step_s * 1e3, 4)
    );
    let micro = |x: Option<f64>| x.map_or("—".to_string(), |v| format!("{} µm", sig(v * 1e6, 4)));
    if s.uncontrolled_mean_whirl_m.is_some() {
        let _ = writeln!(
            out,
            "  mean whirl radius before the controller ({}–{} s): {}",
            sig(r.start_s - r.window_s, 4),
            sig(r.start_s, 4),
            micro(s.uncontrolled_mean_whirl_m)
        );
    }
    let change = match (s.uncontrolled_mean_whirl_m, s.controlled_mean_whirl_m) {
        (Some(a), Some(b)) if a > 0.0 => format!(" ({:+.1} %)", (b / a - 1.0) * 100.0),
        _ => String::new(),
    };
    let _ = writeln!(
        out,
        "  mean whirl radius over the last window ({}–{} s): {}{change}",
        sig((end - r.window_s).max(0.0), 4),
        sig(end, 4),
        micro(s.controlled_mean_whirl_m)
    );
    let stuck = s.controlled_stick_fraction.map_or(String::new(), |f| {
        format!("; damper stuck {:.0} % of that window", f * 100.0)
    });
    let _ = writeln!(out, "  final V_ER: {:.0} V{stuck}", s.final_v_er_v);
}
