//! Simulation benchmarks (run on demand: `cargo bench --bench simulation`): every time-domain
//! study of the shipped test rig, in-process, from the assembled matrices (each includes building
//! the simulation: the modal decomposition and its refinement). Target (issue #5): the closed-loop
//! AI run at 4.5 krev/min (`fig18`, 3 s simulated) ≥ 100× faster than real time, under 30 ms.
//! Real-time factor = simulated time / median.

use std::path::Path;

use rotor::analysis::study::run_on;
use rotor::assembly::assemble;
use rotor::resolve::MemoryLoader;

fn main() {
    divan::main();
}

#[divan::bench(args = ["fig10", "fig17", "fig18", "fig19", "fig21"], sample_count = 20)]
fn rig_study(bencher: divan::Bencher, name: &str) {
    let loader = MemoryLoader::single("test_rig.rotor", include_str!("../models/test_rig.rotor").to_string());
    let c = rotor::compile(Path::new("test_rig.rotor"), &loader);
    let model = c.model.expect("the shipped rig compiles");
    let rotor = &model.rotors[0];
    let system = assemble(rotor);
    let study = model.studies.iter().find(|s| s.name == name).expect("study");
    bencher.bench(|| run_on(rotor, &system, study, &mut |_| {}).expect("runs"));
}

/// The one-off part of a run: building the simulation at 4.5 krev/min (state matrix, modal
/// decomposition and its Newton refinement).
#[divan::bench(sample_count = 20)]
fn build_simulation(bencher: divan::Bencher) {
    use faer::c64;
    let loader = MemoryLoader::single("test_rig.rotor", include_str!("../models/test_rig.rotor").to_string());
    let c = rotor::compile(Path::new("test_rig.rotor"), &loader);
    let model = c.model.expect("the shipped rig compiles");
    let system = assemble(&model.rotors[0]);
    let fm = system.in_frame(rotor::assembly::Frame::Rotating);
    let n = fm.len();
    bencher.bench(|| rotor::sim::Simulation::new(&fm, 471.0, vec![c64::new(0.0, 0.0); n], None, None).expect("sim"));
}
