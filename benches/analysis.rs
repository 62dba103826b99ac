//! Analysis benchmarks (run on demand: `cargo bench --bench analysis`), on the model issue #4
//! specifies: a 1.5 m solid steel shaft of 50 mm diameter in N equal Timoshenko elements
//! (N = 10 and 50), two rigid disks (outer diameter 0.28 m, width 0.07 m, bore 0.05 m) at 1/3 and
//! 2/3 of the length, bearings k = 1e6 N/m, c = 2e3 N·s/m at both ends.
//! Cases: Campbell over 200 speeds 0–10,000 rpm (6 modes); unbalance over 200 speeds; FRF over
//! 500 frequencies 1–500 Hz at 3000 rpm. The reference Python library takes 6.2 s / 21 s,
//! 0.41 s / 6.2 s and 1.1 s / 16 s (N = 10 / 50); the target is ≥ 300× faster.

use std::f64::consts::TAU;
use std::path::Path;

use rotor::analysis::campbell::campbell;
use rotor::analysis::frf::frf;
use rotor::analysis::unbalance::{unbalance, Unbalance};
use rotor::assembly::{assemble, Frame, System};
use rotor::resolve::MemoryLoader;

fn main() {
    divan::main();
}

/// The benchmark rotor with `n` shaft elements; the disks sit on the FE nodes nearest 1/3 and
/// 2/3 of the length (elements n/3, n − 2⌊n/3⌋, n/3).
fn system(n: u32) -> System {
    let (outer, inner) = (n / 3, n - 2 * (n / 3));
    let l = 1.5 / n as f64;
    let (x1, x2) = (outer as f64 * l, (outer + inner) as f64 * l);
    let text = format!(
        "use std::materials::steel
         rotor bench {{
             node a at 0 m
             node d1 at {x1} m
             node d2 at {x2} m
             node b at 1.5 m
             shaft a -> d1 {{ diameter: 50 mm, material: steel, elements: {outer} }}
             shaft d1 -> d2 {{ diameter: 50 mm, material: steel, elements: {inner} }}
             shaft d2 -> b {{ diameter: 50 mm, material: steel, elements: {outer} }}
             disk one at d1 {{ inner_radius: 25 mm, outer_radius: 140 mm, thickness: 70 mm, material: steel }}
             disk two at d2 {{ inner_radius: 25 mm, outer_radius: 140 mm, thickness: 70 mm, material: steel }}
             bearing l at a {{ k: 1e6 N/m, c: 2e3 N*s/m }}
             bearing r at b {{ k: 1e6 N/m, c: 2e3 N*s/m }}
         }}"
    );
    let loader = MemoryLoader::single("bench.rotor", text);
    let c = rotor::compile(Path::new("bench.rotor"), &loader);
    assert!(!c.has_errors());
    assemble(&c.model.expect("model").rotors[0])
}

fn speeds() -> Vec<f64> {
    (0..200).map(|i| i as f64 * 10000.0 / 199.0 * TAU / 60.0).collect()
}

#[divan::bench(args = [10, 50], sample_count = 10)]
fn campbell_200_speeds(bencher: divan::Bencher, n: u32) {
    let fixed = system(n).in_frame(Frame::Fixed);
    let speeds = speeds();
    bencher.bench(|| campbell(&fixed, &speeds, 6, &[1.0]).expect("campbell"));
}

#[divan::bench(args = [10, 50], sample_count = 10)]
fn unbalance_200_speeds(bencher: divan::Bencher, n: u32) {
    let s = system(n);
    let u = Unbalance {
        node: 1 + n / 3,
        moment: 1e-4,
        output_node: 1 + n / 3,
        output: "one".into(),
    };
    let speeds = speeds();
    bencher.bench(|| unbalance(&s, &u, &speeds, &[0.0]).expect("unbalance"));
}

#[divan::bench(args = [10, 50], sample_count = 10)]
fn frf_500_frequencies(bencher: divan::Bencher, n: u32) {
    let s = system(n);
    let freqs: Vec<f64> = (0..500).map(|i| (1.0 + i as f64 * 499.0 / 499.0) * TAU).collect();
    let omega = 3000.0 * TAU / 60.0;
    bencher.bench(|| frf(&s, omega, 0.0, 1 + n / 3, 1 + n / 3, &freqs).expect("frf"));
}
