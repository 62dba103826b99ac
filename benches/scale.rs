//! Scale benchmarks (run on demand: `cargo bench --bench scale`): the banded analyses on long
//! meshes of ROSS's timing rotor (`common/ross.rs`), issue #9's storage target. Cases: assembly
//! plus the rotating frame's pencil set-up (sparse scatter, frame matrices, band order, band fill)
//! at 10³, 10⁴ and 10⁵ elements; unbalance over 200 speeds and the FRF over 500 frequencies
//! (1–500 Hz at 3000 rpm) at 10⁴ elements (20,002 DOFs). Target: the unbalance sweep under 0.5 s.
//! The 10 modes of least |λ| at 5000 rpm from the fixed frame's pencil (built once, not timed)
//! at 10³, 10⁴ and 10⁵ elements. Targets: 10⁴ under 0.25 s, 10⁵ under 3 s, time ∝ n.

use std::f64::consts::TAU;
use std::path::Path;

use rotor::analysis::frf::frf;
use rotor::analysis::unbalance::{unbalance, Unbalance};
use rotor::assembly::{assemble, Frame, System};
use rotor::model::Rotor;
use rotor::numerics::partial_eigen::lowest_eigenpairs;
use rotor::numerics::Pencil;
use rotor::resolve::MemoryLoader;

fn main() {
    divan::main();
}

#[path = "common/ross.rs"]
mod ross;

/// The checked benchmark rotor with `n` shaft elements.
fn rotor(n: u32) -> Rotor {
    let loader = MemoryLoader::single("bench.rotor", ross::ross_rotor(n));
    let c = rotor::compile(Path::new("bench.rotor"), &loader);
    assert!(!c.has_errors());
    c.model.expect("model").rotors.remove(0)
}

fn system(n: u32) -> System {
    assemble(&rotor(n))
}

/// The FE node of the first disk.
fn disk_node(n: u32) -> u32 {
    1 + ross::stations(n).0
}

#[divan::bench(args = [1_000, 10_000, 100_000], sample_count = 3, sample_size = 1)]
fn assembly_and_pencil(bencher: divan::Bencher, n: u32) {
    let r = rotor(n);
    bencher.bench(|| Pencil::new(&assemble(&r).in_frame(Frame::Rotating)).len());
}

#[divan::bench(args = [10_000], sample_count = 3, sample_size = 1)]
fn unbalance_200_speeds(bencher: divan::Bencher, n: u32) {
    let s = system(n);
    let u = Unbalance {
        node: disk_node(n),
        moment: 1e-4,
        output_node: disk_node(n),
        output: "one".into(),
    };
    let speeds: Vec<f64> = (0..200).map(|i| i as f64 * 10000.0 / 199.0 * TAU / 60.0).collect();
    bencher.bench(|| unbalance(&s, &u, &speeds, &[0.0]).expect("unbalance"));
}

#[divan::bench(args = [10_000], sample_count = 3, sample_size = 1)]
fn frf_500_frequencies(bencher: divan::Bencher, n: u32) {
    let s = system(n);
    let freqs: Vec<f64> = (0..500).map(|i| (1.0 + i as f64) * TAU).collect();
    let omega = 3000.0 * TAU / 60.0;
    bencher.bench(|| frf(&s, omega, 0.0, disk_node(n), disk_node(n), &freqs).expect("frf"));
}

#[divan::bench(args = [1_000, 10_000, 100_000], sample_count = 3, sample_size = 1)]
fn lowest_10_modes(bencher: divan::Bencher, n: u32) {
    let pencil = Pencil::new(&system(n).in_frame(Frame::Fixed));
    let omega = 5000.0 * TAU / 60.0;
    bencher.bench(|| lowest_eigenpairs(&pencil, omega, 10).expect("modes"));
}
