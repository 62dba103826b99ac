//! Fuzz the analyses: a small valid model (a Jeffcott rotor on two bearings, with a flexible disk
//! and studies of every frequency-domain kind) whose numbers come from the input, through
//! compile and `run` of each study. The property is that nothing panics: a value out of range is
//! a diagnostic, a numerical failure an `AnalysisError`, and a result serialises.
//!
//! Run (nightly, or `RUSTC_BOOTSTRAP=1` on stable), from `fuzz/`:
//! `cargo fuzz run run_small -- -max_total_time=600`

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

fn model(data: &[u8]) -> String {
    let mut text = TEMPLATE.to_string();
    for i in 0..NUMBERS {
        let bytes: [u8; 8] = std::array::from_fn(|k| data.get(8 * i + k).copied().unwrap_or(0));
        let x = f64::from_le_bytes(bytes);
        let x = if x.is_finite() { x } else { 1.0 };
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
