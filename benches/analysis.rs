//! Analysis benchmarks (run on demand: `cargo bench --bench analysis`), on the rotor of ROSS's
//! published timings (`common/ross.rs`), N = 10 and 50 elements.
//! Cases: Campbell over 200 speeds 0–10,000 rpm (6 modes); unbalance over 200 speeds; FRF over
//! 500 frequencies 1–500 Hz at 3000 rpm. The reference Python library takes 6.2 s / 21 s,
//! 0.41 s / 6.2 s and 1.1 s / 16 s (N = 10 / 50); the target is ≥ 300× faster.
//! Partial eigensolver: the 10 modes of least |λ| at 5000 rpm from a banded pencil built once
//! (the dense `System` assembly, O(n²) memory until the sparse storage lands, is not timed),
//! N = 100 … 3000; and Campbell's 200 speeds against N = 10 … 1000 (no cliff in N). Divan's
//! allocation profiler reports the bytes each allocates.

use std::f64::consts::TAU;
use std::path::Path;

use rotor::analysis::campbell::campbell;
use rotor::analysis::frf::frf;
use rotor::analysis::unbalance::{unbalance, Unbalance};
use rotor::assembly::{assemble, Frame, System};
use rotor::numerics::partial_eigen::lowest_eigenpairs;
use rotor::numerics::Pencil;
use rotor::resolve::MemoryLoader;

#[global_allocator]
static ALLOC: divan::AllocProfiler = divan::AllocProfiler::system();

fn main() {
    divan::main();
}

#[path = "common/ross.rs"]
mod ross;

/// The benchmark rotor with `n` shaft elements (`common/ross.rs`).
fn system(n: u32) -> System {
    let loader = MemoryLoader::single("bench.rotor", ross::ross_rotor(n));
    let c = rotor::compile(Path::new("bench.rotor"), &loader);
    assert!(!c.has_errors());
    assemble(&c.model.expect("model").rotors[0])
}

/// The FE node of the first disk.
fn disk_node(n: u32) -> u32 {
    1 + ross::stations(n).0
}

fn speeds() -> Vec<f64> {
    (0..200).map(|i| i as f64 * 10000.0 / 199.0 * TAU / 60.0).collect()
}

#[divan::bench(args = [10, 30, 50, 100, 300, 1000, 3000], sample_count = 3)]
fn campbell_200_speeds(bencher: divan::Bencher, n: u32) {
    let fixed = system(n).in_frame(Frame::Fixed);
    let speeds = speeds();
    bencher.bench(|| campbell(&fixed, &speeds, 6, &[1.0]).expect("campbell"));
}

#[divan::bench(args = [10, 50], sample_count = 10)]
fn unbalance_200_speeds(bencher: divan::Bencher, n: u32) {
    let s = system(n);
    let u = Unbalance {
        node: disk_node(n),
        moment: 1e-4,
        output_node: disk_node(n),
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
    bencher.bench(|| frf(&s, omega, 0.0, disk_node(n), disk_node(n), &freqs).expect("frf"));
}

#[divan::bench(args = [100, 300, 1000, 3000], sample_count = 5)]
fn lowest_10_modes(bencher: divan::Bencher, n: u32) {
    let pencil = Pencil::new(&system(n).in_frame(Frame::Fixed));
    let omega = 5000.0 * TAU / 60.0;
    bencher.bench(|| lowest_eigenpairs(&pencil, omega, 10).expect("modes"));
}

/// The benchmark rotor with anisotropic bearings (k_yy = 1e6, k_zz = 1.5e6 N/m, the same
/// damping): the general (doubled) system of the same mesh, for the cost of anisotropy against
/// the isotropic cases above (issue 10's target: at most 3×).
fn general(n: u32) -> rotor::assembly::GeneralSystem {
    let text = ross::ross_rotor(n).replace(
        "{ k: 1e6 N/m, c: 2e3 N*s/m }",
        "{ kyy: 1e6 N/m, kzz: 1.5e6 N/m, c: 2e3 N*s/m }",
    );
    let loader = MemoryLoader::single("bench.rotor", text);
    let c = rotor::compile(Path::new("bench.rotor"), &loader);
    assert!(!c.has_errors());
    let r = &c.model.expect("model").rotors[0];
    assert!(r.general_support().is_some());
    rotor::assembly::assemble_general(r)
}

#[divan::bench(args = [10, 50, 300], sample_count = 5)]
fn modes_6_isotropic(bencher: divan::Bencher, n: u32) {
    let s = system(n);
    bencher.bench(|| rotor::analysis::modes::modes(&s, 3000.0 * TAU / 60.0, 0.0, 6).expect("modes"));
}

#[divan::bench(args = [10, 50, 300], sample_count = 5)]
fn modes_6_general(bencher: divan::Bencher, n: u32) {
    let g = general(n);
    bencher.bench(|| rotor::analysis::modes::modes_general(&g, 3000.0 * TAU / 60.0, 0.0, 6).expect("modes"));
}

#[divan::bench(args = [10, 50], sample_count = 3)]
fn campbell_200_speeds_general(bencher: divan::Bencher, n: u32) {
    let g = general(n);
    let speeds = speeds();
    bencher
        .bench(|| rotor::analysis::campbell::campbell_general(&g, &speeds, 6, &[1.0], &mut |_| {}).expect("campbell"));
}

#[divan::bench(args = [10, 50], sample_count = 10)]
fn unbalance_200_speeds_general(bencher: divan::Bencher, n: u32) {
    let g = general(n);
    let u = Unbalance {
        node: disk_node(n),
        moment: 1e-4,
        output_node: disk_node(n),
        output: "one".into(),
    };
    let speeds = speeds();
    bencher.bench(|| {
        rotor::analysis::unbalance::unbalance_general(&g, &u, &speeds, &[0.0], &mut |_| {}).expect("unbalance")
    });
}

#[divan::bench(args = [10, 50], sample_count = 10)]
fn frf_500_frequencies_general(bencher: divan::Bencher, n: u32) {
    let g = general(n);
    let freqs: Vec<f64> = (0..500).map(|i| (1.0 + i as f64 * 499.0 / 499.0) * TAU).collect();
    let omega = 3000.0 * TAU / 60.0;
    bencher.bench(|| {
        rotor::analysis::frf::frf_general(&g, omega, 0.0, (disk_node(n), disk_node(n)), &freqs, &mut |_| {})
            .expect("frf")
    });
}
