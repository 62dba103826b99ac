//! Fuzz the analyses: a small valid model (a Jeffcott rotor on two bearings, with a flexible disk
//! and studies of every frequency-domain kind) whose numbers come from the input, through
//! compile and `run` of each study. The property is that nothing panics: a value out of range is
//! a diagnostic, a numerical failure an `AnalysisError`, and a result serialises.
//!
//! Run on stable: `fuzz/stable.sh run_small -max_total_time=600`, or with cargo-fuzz (nightly,
//! or `RUSTC_BOOTSTRAP=1`) from `fuzz/`: `cargo fuzz run run_small -- -max_total_time=600`

#![no_main]

use libfuzzer_sys::fuzz_target;
use rotor::resolve::MemoryLoader;

/// `{N}` is the N-th number of the input.
const TEMPLATE: &str = "use std::materials::steel
material m { E: {0} Pa, nu: 0.3, rho: {1} kg/m^3 }
rotor r {
    node a at 0 mm
    node d at {2} mm
    node b at 700 mm
    shaft a -> d { diameter: {3} mm, material: m, elements: 3 }
    shaft d -> b { diameter: 20 mm, material: steel, elements: 3 }
    disk hub at d { mass: {4} kg, ip: {5} kg*m^2, id: 0.05 kg*m^2 }
    flexible_disk plate at b { inner_radius: 6 mm, outer_radius: {6} mm, thickness: 1 mm, material: steel, elements: 2 }
    bearing l at a { k: {7} N/m, c: {8} N*s/m }
    bearing r at b { k: 1e8 N/m, c: 500 N*s/m }
}
study m: modes of r { speed: {9} rpm, count: 4 }
study c: campbell of r { speed: 0 rpm to {10} rpm step {11} rpm, count: 3 }
study f: frf of r { input: d, output: b, frequency: 1 Hz to {12} Hz step {13} Hz }
study u: unbalance of r { at: hub, mass: 4 g, radius: 2 mm, output: d, speed: 0 rpm to 3000 rpm step {14} rpm }
";

const NUMBERS: usize = 15;

/// Number `i` of the input: three bytes, a sign, a decade from 1e-40 to 1e40 and a mantissa, so
/// that values reach past the scale rotor accepts (1e-30 to 1e30) on both sides, and the
/// analyses see moduli, sizes and stiffnesses many decades apart.
fn number(data: &[u8], i: usize) -> f64 {
    let byte = |k: usize| data.get(3 * i + k).copied().unwrap_or(128);
    let sign = if byte(0) & 0x80 != 0 { -1.0 } else { 1.0 };
    let decade = (byte(0) & 0x7f) as i32 % 81 - 40;
    let mantissa = 1.0 + 9.0 * byte(1) as f64 / 255.0 + byte(2) as f64 / 65_025.0;
    // Mostly positive: a sign flip is one refusal among many, not the common case.
    let sign = if byte(2) % 8 == 0 { sign } else { 1.0 };
    sign * mantissa * 10f64.powi(decade)
}

/// The model with the input's numbers; each range's step is its span over 8 (the unbalance
/// sweep's 375 rpm to 3000 rpm), so that no range has more than 9 points: the budgets allow a
/// minute of work, too long for a fuzz run.
fn model(data: &[u8]) -> String {
    let mut text = TEMPLATE.to_string();
    let steps = [(11, 10), (13, 12), (14, 14)];
    for i in 0..NUMBERS {
        let x = match steps.iter().find(|(step, _)| *step == i) {
            Some(&(_, end)) if end == i => 375.0 * (1.0 + number(data, i).abs().min(7.0)),
            Some(&(_, end)) => number(data, end).abs() / 8.0,
            None => number(data, i),
        };
        text = text.replace(&format!("{{{i}}}"), &format!("{x:e}"));
    }
    text
}

fuzz_target!(|data: &[u8]| {
    let text = model(data);
    let c = rotor::compile(std::path::Path::new("r.rotor"), &MemoryLoader::single("r.rotor", text));
    let _ = rotor::diagnostics::render::render_all(&c.diagnostics, &c.sources, rotor::diagnostics::render::Style::PLAIN);
    let Some(model) = &c.model else { return };
    for study in &model.studies {
        if let Ok(result) = rotor::analysis::study::run(model, study) {
            let _ = serde_json::to_string(&rotor::report::json::value(&result));
        }
    }
});
