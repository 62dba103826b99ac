//! Spectrum slicing (`numerics::slicing`), the simulation's source of modes on large models,
//! against the dense 2n × 2n solver (`numerics::eigen::eigenvalues`): the same eigenvalues in the
//! disk, and the argument principle's count equal to the dense count.

use std::f64::consts::PI;
use std::path::Path;

use faer::c64;
use rotor::assembly::{assemble, Frame, FrameMatrices};
use rotor::numerics::eigen::eigenvalues;
use rotor::numerics::partial_eigen::{eigenpairs_near, BACKWARD_TOLERANCE};
use rotor::numerics::slicing::{count_inside, eigenpairs_in_disk};
use rotor::numerics::Pencil;
use rotor::resolve::MemoryLoader;

use crate::ross;

use crate::refined;

/// ROSS's rotor at `elements` elements (fixed frame) and the rig cut into 60 (rotating frame),
/// each with the spin speed and step of its simulation.
fn cases() -> Vec<(&'static str, FrameMatrices, f64, f64)> {
    let loader = MemoryLoader::single("ross.rotor", ross::ross_rotor(100));
    let c = rotor::compile(Path::new("ross.rotor"), &loader);
    let ross = assemble(&c.model.expect("ross").rotors[0]).in_frame(Frame::Fixed);
    let rig_text = std::fs::read_to_string(crate::common::repo().join("models/test_rig.rotor")).unwrap();
    let rig = crate::common::compile(&refined::refined_rig_text(&rig_text, &[5, 5, 6, 19, 20, 5]))
        .model
        .expect("rig");
    let rig = assemble(rig.rotors.iter().find(|r| r.name == "test_rig").expect("rig")).in_frame(Frame::Rotating);
    vec![
        ("ROSS rotor, 100 elements", ross, 100.0 * PI, 1e-4),
        ("rig, 60 elements", rig, 150.0 * PI, 1.4e-4),
    ]
}

/// Goal: the slicing finds exactly the eigenvalues of the disk, accurately. On ROSS's rotor at
/// 100 elements (3000 rpm, fixed frame) and the rig at 60 elements (4.5 krev/min, rotating
/// frame), the disk of the sliced basis, |λ| ≤ 4 (π/h + Ω) (`sim::modal::SLICED_FACTOR`):
/// every dense eigenvalue in it (away from its rim by 1e-5), made accurate by the partial
/// solver with it as the shift (`eigenpairs_near`, polished and residual-checked: the dense
/// solver's stiff eigenvalues are off by up to 2e-5 relative), is a sliced one to 1e-9
/// relative; every sliced pair has a backward error ‖P(λ)φ‖/(Σ|a_X|‖X‖‖φ‖) within the partial
/// solver's `BACKWARD_TOLERANCE` (an eigenpair to rounding, Tisseur 2000); and there are as many
/// of each. Source: the dense solver (QR on the shift-inverted 2n × 2n matrix), refined, and
/// the residual.
#[test]
fn sliced_eigenvalues_are_the_dense_ones() {
    for (what, fm, speed, h) in cases() {
        let floor = PI / h + speed;
        let radius = rotor::sim::modal::SLICED_FACTOR * floor;
        let pencil = Pencil::new(&fm);
        let found = eigenpairs_in_disk(&pencil, speed, radius, floor, 10_000).expect("sliced");
        let dense: Vec<c64> = eigenvalues(&fm, speed)
            .unwrap()
            .into_iter()
            .filter(|l| l.norm() <= radius)
            .collect();
        assert!(dense.len() > 30, "{what}: {} modes in the disk", dense.len());
        let near_rim = |l: &c64| (l.norm() - radius).abs() <= 1e-5 * radius;
        for l in dense.iter().filter(|l| !near_rim(l)) {
            // Shifted off λ by 1e-7: an accurate dense λ would make P(σ) singular to the pivot test.
            let refined = eigenpairs_near(&pencil, speed, l * (1.0 + 1e-7), 1).expect("refined")[0].lambda;
            assert!(
                (refined - l).norm() <= 1e-4 * l.norm(),
                "{what}: λ = {l} refined to {refined}"
            );
            let nearest = found
                .iter()
                .map(|f| (f.pair.lambda - refined).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest <= 1e-9 * l.norm(),
                "{what}: λ = {refined} missed (nearest {nearest:e})"
            );
        }
        for f in &found {
            assert!(
                f.backward_error <= BACKWARD_TOLERANCE,
                "{what}: λ = {} has backward error {:e}",
                f.pair.lambda,
                f.backward_error
            );
        }
        let rim = dense.iter().filter(|l| near_rim(l)).count();
        assert!(
            found.len().abs_diff(dense.len()) <= rim,
            "{what}: {} sliced, {} dense",
            found.len(),
            dense.len()
        );
    }
}

/// Goal: the argument principle counts the eigenvalues inside a circle. On the same two models,
/// at radii of 0.3, 1, 3 and 10 times the forcing band π/h + Ω: the winding of arg det P(λ) equals
/// the number of dense eigenvalues inside (none of them within 1e-6 of a circle here). Source: the
/// dense solver.
#[test]
fn argument_principle_counts_the_dense_eigenvalues() {
    for (what, fm, speed, h) in cases() {
        let pencil = Pencil::new(&fm);
        let dense = eigenvalues(&fm, speed).unwrap();
        for scale in [0.3, 1.0, 3.0, 10.0] {
            let radius = scale * (PI / h + speed);
            assert!(dense.iter().all(|l| (l.norm() - radius).abs() > 1e-6 * radius));
            let want = dense.iter().filter(|l| l.norm() < radius).count();
            let got = count_inside(&pencil, speed, radius, want / 2).expect("counted");
            assert_eq!(got, want, "{what}: inside {radius:e}");
        }
    }
}
