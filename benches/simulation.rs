//! Simulation benchmarks (run on demand: `cargo bench --bench simulation`): every time-domain
//! study of the shipped test rig, in-process, from the assembled matrices (each includes building
//! the simulation: the modal decomposition and its refinement). Target (issue #5): the closed-loop
//! AI run at 4.5 krev/min (`fig18`, 3 s simulated) ≥ 100× faster than real time, under 30 ms.
//! Real-time factor = simulated time / median. Also (issue #9): the AI run on the rig refined to
//! 100 shaft elements (`refined_rig_ai_100_elements`, ≥ 100× real time; its accuracy against a
//! 16× finer step is printed by `refined_rig_ai_100_elements_fine_step`) and a 1,000-element
//! rotor (`ross_total`, ROSS's rotor with an unbalance, set-up and 1 s simulated: ≥ 10× real
//! time). For before/after comparisons on a busy machine, count instructions instead:
//! `valgrind --tool=callgrind <bench binary> --bench --sample-count 1 --sample-size 1 <name>`.

use std::path::Path;

use rotor::analysis::study::{run_on, StudyResult};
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

#[path = "common/refined_rig.rs"]
mod refined_rig;

#[path = "common/ross.rs"]
mod ross;

/// The rig refined to 100 shaft elements with the shipped studies and `fine`, the AI run of
/// `fig18` at 1/16 of its step.
fn refined_rig_100() -> rotor::model::Model {
    let fine = "study fine: simulate of test_rig { speed: 4.5 krpm, controller: ai, duration: 3 s, start: 2 s,
                time_step: 8.75 us, unbalance: { at: plate, mass: 4 g, radius: 2 mm } }";
    let text = refined_rig::refined_rig_text(include_str!("../models/test_rig.rotor"), &[8, 8, 10, 32, 34, 8]);
    let loader = MemoryLoader::single("test_rig.rotor", format!("{text}\n{fine}\n"));
    let c = rotor::compile(Path::new("test_rig.rotor"), &loader);
    c.model.expect("the refined rig compiles")
}

fn whirl(model: &rotor::model::Model, name: &str) -> rotor::analysis::simulate::SimulateResult {
    let rotor = &model.rotors[0];
    let system = assemble(rotor);
    let study = model.studies.iter().find(|s| s.name == name).expect("study");
    match run_on(rotor, &system, study, &mut |_| {}).expect("runs") {
        StudyResult::Simulate(r) => *r,
        _ => unreachable!("a simulate study"),
    }
}

/// The closed-loop AI run (`fig18`, 3 s simulated) on the rig refined to 100 shaft elements,
/// set-up included. Target (issue #9): ≥ 100× real time (under 30 ms).
#[divan::bench(sample_count = 10)]
fn refined_rig_ai_100_elements(bencher: divan::Bencher) {
    let model = refined_rig_100();
    let rotor = &model.rotors[0];
    let system = assemble(rotor);
    let study = model.studies.iter().find(|s| s.name == "fig18").expect("study");
    bencher.bench(|| run_on(rotor, &system, study, &mut |_| {}).expect("runs"));
}

/// The 16× finer-step reference of `refined_rig_ai_100_elements` (the same run at 8.75 µs), and
/// the accuracy target of issue #9, within 1 % of it: printed once before the samples (the
/// largest difference of the whirl radius at the recorded instants, against the reference's
/// largest radius, and both final voltages); tested at 31, 60 and 120 elements
/// (tests/it/sim_basis.rs).
#[divan::bench(sample_count = 3)]
fn refined_rig_ai_100_elements_fine_step(bencher: divan::Bencher) {
    let model = refined_rig_100();
    let (coarse, fine) = (whirl(&model, "fig18"), whirl(&model, "fine"));
    let largest = fine.recording.whirl_radius_m.iter().fold(0.0_f64, |m, r| m.max(*r));
    let at = |t: f64| -> f64 {
        let h = &fine.recording;
        let i = h.time_s.partition_point(|x| *x <= t).clamp(1, h.time_s.len() - 1);
        let s = (t - h.time_s[i - 1]) / (h.time_s[i] - h.time_s[i - 1]);
        h.whirl_radius_m[i - 1] * (1.0 - s) + h.whirl_radius_m[i] * s
    };
    let worst = coarse
        .recording
        .time_s
        .iter()
        .zip(&coarse.recording.whirl_radius_m)
        .map(|(t, r)| (r - at(*t)).abs())
        .fold(0.0_f64, f64::max);
    eprintln!(
        "rig at 100 elements, fig18 against a 16× finer step: largest whirl difference {:.3} % of the largest \
         radius; final V_ER {:.1} V against {:.1} V",
        100.0 * worst / largest,
        coarse.summary.final_v_er_v,
        fine.summary.final_v_er_v
    );
    let rotor = &model.rotors[0];
    let system = assemble(rotor);
    let study = model.studies.iter().find(|s| s.name == "fine").expect("study");
    bencher.bench(|| run_on(rotor, &system, study, &mut |_| {}).expect("runs"));
}

/// ROSS's rotor at `n` elements, unbalance 1e-4 kg·m at its first disk, 3000 rpm, fixed frame:
/// the simulation in the basis of the 0.1 ms step and the steady start.
fn ross_simulation(n: u32) -> (rotor::sim::Simulation, Vec<faer::c64>, usize) {
    use faer::c64;
    use rotor::assembly::{z_index, Frame};
    let loader = MemoryLoader::single("ross.rotor", ross::ross_rotor(n));
    let c = rotor::compile(Path::new("ross.rotor"), &loader);
    let model = c.model.expect("the ROSS rotor compiles");
    let system = assemble(&model.rotors[0]);
    let (s1, s2) = ross::stations(n);
    let speed = 3000.0 * std::f64::consts::TAU / 60.0;
    let mut force = vec![c64::new(0.0, 0.0); system.len()];
    force[z_index(1 + s1)] = c64::new(1e-4 * speed * speed, 0.0);
    let initial = rotor::analysis::simulate::steady_state(&system, speed, Frame::Fixed, &force).expect("steady");
    let fm = system.in_frame(Frame::Fixed);
    let basis = rotor::sim::cutoff(1e-4, speed);
    let sim = rotor::sim::Simulation::with_cutoff(&fm, speed, force, None, None, basis).expect("sim");
    (sim, initial, z_index(1 + s2))
}

/// ROSS's rotor at 200 and 1,000 elements: 1 s simulated at 0.1 ms, the output read at every
/// step, set-up excluded (see `ross_setup`, `ross_total`).
#[divan::bench(args = [200, 1000], sample_count = 3)]
fn ross_run(bencher: divan::Bencher, elements: u32) {
    let (sim, initial, out) = ross_simulation(elements);
    bencher.bench(|| ross_steps(&sim, &initial, out));
}

/// 1 s at 0.1 ms from `initial`: the largest |Z| at `out`.
fn ross_steps(sim: &rotor::sim::Simulation, initial: &[faer::c64], out: usize) -> f64 {
    let mut stepper = rotor::sim::Stepper::new(sim, 1e-4, initial, 0.0).expect("stepper");
    let z = stepper.probe(out);
    let mut peak = 0.0_f64;
    for _ in 0..10_000 {
        stepper.step(0.0);
        peak = peak.max(stepper.read(&z).norm());
    }
    peak
}

/// The set-up of ROSS's rotor's simulation (compiling, assembling, the steady start, the
/// basis: spectrum slicing above `sim::modal::DENSE_DOFS`, O(n) per retained mode).
#[divan::bench(args = [200, 1000], sample_count = 3)]
fn ross_setup(bencher: divan::Bencher, elements: u32) {
    bencher.bench(|| ross_simulation(elements));
}

/// Set-up and 1 s simulated together. Target (issue #9) at 1,000 elements: ≥ 10× real time
/// (under 100 ms).
#[divan::bench(args = [200, 1000], sample_count = 3)]
fn ross_total(bencher: divan::Bencher, elements: u32) {
    bencher.bench(|| {
        let (sim, initial, out) = ross_simulation(elements);
        ross_steps(&sim, &initial, out)
    });
}
