//! The assembled system: structure (symmetry, definiteness), the fixed↔rotating transform, the ER
//! damper's coefficients against hand values, and snapshots of the assembled matrices.

use faer::Side;
use rotor::assembly::{assemble, Frame, Matrix, System};
use rotor::elements::er_damper::{viscous_coefficient, CoulombForce};
use rotor::numerics::eigen;
use rotor::report::matrices;

use crate::common::{assert_clean, compile, compile_repo};

/// The text form of `rotor matrices`, as the CLI streams it.
fn text(rotor: &str, dofs: &[rotor::assembly::Dof], fm: &rotor::assembly::FrameMatrices) -> String {
    let mut out = Vec::new();
    matrices::write_text(&mut out, rotor, dofs, fm).expect("writes to memory");
    String::from_utf8(out).expect("UTF-8")
}

/// A small rotor with every element kind but the flexible disk: a spinning disk, two bearings, a
/// coupling and an ER damper (the non-rotating mass the frames treat differently).
const ALL_KINDS: &str = "
use std::materials::steel
use std::fluids::cornstarch_silicone as er_fluid
rotor r {
    node a at 0 mm
    node d at 30 mm
    node m at 200 mm
    node b at 400 mm
    shaft a -> d { diameter: 12 mm, material: steel }
    shaft d -> m { diameter: 12 mm, material: steel, elements: 2 }
    shaft m -> b { diameter: 12 mm, material: steel, elements: 2 }
    disk w at m { outer_radius: 60 mm, thickness: 8 mm, material: steel }
    bearing l at a { k: 2e7 N/m, c: 100 N*s/m }
    coupling f at b { density: 592 kg/m^3, radius: 11 mm, length: 12.5 mm, k: 1.31e4 N/m, c: 0.2476 N*s/m }
    er_damper er at d { fluid: er_fluid, outer_radius: 45 mm, inner_radius: 10 mm, gap: 1 mm, mass: 48.8 g, k: 3266.7 N/m }
}";

fn system(text: &str) -> System {
    let c = compile(text);
    assert_clean(&c);
    assemble(&c.model.expect("model").rotors[0])
}

fn asymmetry(m: &Matrix) -> f64 {
    let n = m.nrows();
    let mut worst = 0.0f64;
    for i in 0..n {
        for j in 0..n {
            worst = worst.max((m[(i, j)] - m[(j, i)]).abs());
        }
    }
    worst / m.norm_max().max(f64::MIN_POSITIVE)
}

/// The paper: "All the involved coefficient matrices are symmetric"; M is positive definite (every
/// DOF has mass), K0 positive semi-definite (elastic energy is never negative).
#[test]
fn matrices_are_symmetric_and_definite() {
    let s = system(ALL_KINDS);
    for frame in [Frame::Rotating, Frame::Fixed] {
        let f = s.in_frame(frame);
        for (name, m) in [
            ("M", &f.m),
            ("C", &f.c),
            ("G", &f.g),
            ("K0", &f.k0),
            ("K1", &f.k1),
            ("K2", &f.k2),
        ] {
            assert!(asymmetry(m) < 1e-14, "{name} ({frame:?}) is not symmetric");
        }
    }
    assert!(s.m.to_dense().llt(Side::Lower).is_ok(), "M is not positive definite");
    let k0 =
        s.k0.to_dense()
            .self_adjoint_eigenvalues(Side::Lower)
            .expect("eigenvalues");
    let scale = s.k0.norm_max();
    assert!(k0.iter().all(|&v| v > -1e-10 * scale), "K0 has a negative eigenvalue");
}

/// Theory: with Z = e^{jΩt} z, the fixed-frame eigenvalues are the rotating-frame ones shifted by
/// jΩ: λ_fixed = λ_rot + jΩ (docs/reference/theory-notes.md). Goal: Eq. (7a) ↔ (7b) as assembled.
/// Compared on the ten fixed-frame eigenvalues of least modulus (the band analyses use; the
/// bearings put the others at ~1e5 rad/s where both solves are less exact), at four speeds up to
/// 10,000 rpm, to 1e-8 relative to |λ|.
#[test]
fn fixed_and_rotating_frames_have_shifted_eigenvalues() {
    let s = system(ALL_KINDS);
    let (rot, fix) = (s.in_frame(Frame::Rotating), s.in_frame(Frame::Fixed));
    for rpm in [0.0, 1000.0, 4500.0, 10000.0] {
        let omega = rpm * std::f64::consts::TAU / 60.0;
        let lr = eigen::eigenvalues(&rot, omega).expect("rotating");
        let mut lf = eigen::eigenvalues(&fix, omega).expect("fixed");
        assert_eq!(lr.len(), lf.len());
        lf.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
        for l in &lf[..10] {
            let back = faer::c64::new(l.re, l.im - omega);
            let nearest = lr.iter().map(|x| (x - back).norm()).fold(f64::INFINITY, f64::min);
            assert!(
                nearest <= 1e-8 * l.norm().max(1.0),
                "{rpm} rpm: λ_fixed − jΩ = {back} has no rotating-frame match ({nearest})"
            );
        }
    }
}

/// Hand values from the paper's data (section 5): 2πn(R_o² − R_i²) = 2π(0.045² − 0.010²) m²
/// = 0.0120951 m²; c_ER = that × η / h = 0.0120951 × 0.3227 / 0.001 = 3.90310 N·s/m;
/// F_ER = that × 594.5 Pa × (V / 1 kV)^1.517 for 1 mm: 2.51246 N at 0.5 kV, 13.3013 N at 1.5 kV
/// (test-rig.md: "F_ER ≈ 2.5 N and 13.3 N").
#[test]
fn er_damper_coefficients_match_hand_values() {
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let er = &model.rotors[0].er_dampers[0];
    let area = 2.0 * std::f64::consts::PI * (0.045f64.powi(2) - 0.010f64.powi(2));
    assert!((viscous_coefficient(er) - area * 0.3227 / 0.001).abs() < 1e-12);
    assert!((viscous_coefficient(er) - 3.90310).abs() < 1e-5);
    let f = CoulombForce::new(er);
    assert!((f.magnitude(500.0) - area * 594.5 * 0.5f64.powf(1.517)).abs() < 1e-9);
    assert!((f.magnitude(500.0) - 2.51246).abs() < 1e-5);
    assert!((f.magnitude(1500.0) - 13.3013).abs() < 1e-4);
    assert_eq!(f.magnitude(0.0), 0.0);
    assert_eq!(f.node, 2);
}

/// The coupling's lumped body: m = ρπr²l = 592 × π × 0.011² × 0.0125 = 2.81298e-3 kg (test-rig.md:
/// "mass 2.81 g"), end-face springs 2k on Z and 2k(l/2)² on ψ.
#[test]
fn coupling_body_and_end_face_springs() {
    let s = system(ALL_KINDS);
    let model = compile(ALL_KINDS).model.expect("model");
    let coupling = rotor::elements::coupling::matrices(&model.rotors[0].couplings[0]);
    assert!((coupling.m[(0, 0)] - 592.0 * std::f64::consts::PI * 0.011f64.powi(2) * 0.0125).abs() < 1e-15);
    assert!((coupling.m[(0, 0)] - 2.81298e-3).abs() < 1e-8);
    assert!((coupling.k0[(0, 0)] - 2.0 * 1.31e4).abs() < 1e-9);
    assert!((coupling.k0[(1, 1)] - 2.0 * 1.31e4 * 0.00625f64.powi(2)).abs() < 1e-12);
    // The coupling sits on the last node: its stiffness is all of K0's support there.
    let last_z = s.len() - 2;
    assert!(s.c[(last_z, last_z)] >= 2.0 * 0.2476);
}

/// Snapshots of the assembled matrices of one small model per element kind
/// (`tests/fixtures/matrices/`), in the CLI's text format, both frames.
#[test]
fn element_kind_matrix_snapshots() {
    insta::glob!("../fixtures/matrices", "*.rotor", |path| {
        let relative = path
            .strip_prefix(crate::common::repo())
            .unwrap_or(path)
            .display()
            .to_string();
        let c = compile_repo(&relative);
        assert_clean(&c);
        let r = &c.model.expect("model").rotors[0];
        let s = assemble(r);
        let text: Vec<String> = [Frame::Rotating, Frame::Fixed]
            .iter()
            .map(|f| text(&r.name, &s.dofs, &s.in_frame(*f)))
            .collect();
        insta::assert_snapshot!(text.join("\n"));
    });
}

/// Snapshots of the shipped rig's matrices (triplets), both frames.
#[test]
fn test_rig_matrix_snapshots() {
    let c = compile_repo("models/test_rig.rotor");
    let r = &c.model.expect("model").rotors[0];
    let s = assemble(r);
    for frame in [Frame::Rotating, Frame::Fixed] {
        insta::assert_snapshot!(
            format!("test_rig_{frame:?}"),
            text(&r.name, &s.dofs, &s.in_frame(frame))
        );
    }
}

/// Snapshots of the assembled matrices in the CLI's text format, both frames.
#[test]
fn assembled_matrix_snapshots() {
    let c = compile(ALL_KINDS);
    let r = &c.model.expect("model").rotors[0];
    let s = assemble(r);
    for frame in [Frame::Rotating, Frame::Fixed] {
        insta::assert_snapshot!(
            format!("all_kinds_{frame:?}"),
            text(&r.name, &s.dofs, &s.in_frame(frame))
        );
    }
}

/// The shipped rig with its disk meshed into `disk` radial elements and its two half-spans into
/// `left` and `right` shaft elements (the paper's Tables 1 and 2: 13 = 1 + 1 + 1 + 4 + 5 + 1).
fn rig_frequencies_hz(disk: u32, left: u32, right: u32) -> Vec<f64> {
    let text = std::fs::read_to_string(crate::common::repo().join("models/test_rig.rotor")).expect("rig");
    let text = text
        .replace("elements: 2\n    }", &format!("elements: {disk}\n    }}"))
        .replace("material: steel, elements: 4 }", "material: steel, elements: LEFT }")
        .replace("material: steel, elements: 5 }", "material: steel, elements: RIGHT }")
        .replace("LEFT", &left.to_string())
        .replace("RIGHT", &right.to_string());
    let c = compile(&text);
    assert_clean(&c);
    let r = &c.model.expect("model").rotors[0];
    assert_eq!(
        (r.flexible_disks[0].elements, r.shaft.len() as u32),
        (disk, 4 + left + right)
    );
    let w = eigen::at_rest(&assemble(r)).expect("frequencies");
    w.iter().take(5).map(|w| w / std::f64::consts::TAU).collect()
}

/// Mesh convergence of the rig's lowest frequencies at rest (undamped, from K0 and M): conforming
/// elements converge from above, so each mesh's error against a fine mesh (8 disk elements,
/// 12 + 12 shaft elements) must shrink as the mesh is refined. The table (the paper's Tables 1–2
/// to compare with) is printed with `cargo test rig_mesh -- --nocapture`.
#[test]
fn rig_mesh_convergence() {
    let fine = rig_frequencies_hz(8, 12, 12);
    let error = |f: &[f64]| {
        f.iter()
            .zip(&fine)
            .map(|(a, b)| (a - b) / b)
            .fold(0.0f64, |m, e| m.max(e.abs()))
    };
    let mut previous = f64::INFINITY;
    eprintln!("disk  shaft   f1 … f5 [Hz]");
    for disk in [1, 2, 3] {
        let f = rig_frequencies_hz(disk, 4, 5);
        eprintln!(
            "{disk:>4}  {:>5}   {}",
            13,
            f.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join("  ")
        );
        assert!(error(&f) < previous, "disk mesh {disk} is not closer to the fine mesh");
        previous = error(&f);
    }
    let mut previous = f64::INFINITY;
    for (left, right) in [(3, 4), (4, 5), (5, 6)] {
        let f = rig_frequencies_hz(2, left, right);
        eprintln!(
            "{:>4}  {:>5}   {}",
            2,
            4 + left + right,
            f.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join("  ")
        );
        assert!(
            error(&f) < previous,
            "shaft mesh {} is not closer to the fine mesh",
            4 + left + right
        );
        previous = error(&f);
    }
    eprintln!(
        "fine  {:>5}   {}",
        28,
        fine.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join("  ")
    );
}

/// The paper's point-damper stiffening (§5.4): a third bearing at the damper raises the first
/// frequency (3960 rev/min = 66 Hz critical speed in the paper, against 47 Hz for the rig).
/// Printed with `cargo test third_bearing -- --nocapture`.
#[test]
fn third_bearing_stiffens_the_first_mode() {
    let at_rest = |path: &str| {
        let c = compile_repo(path);
        assert_clean(&c);
        let w = eigen::at_rest(&assemble(&c.model.expect("model").rotors[0])).expect("frequencies");
        w.iter()
            .take(3)
            .map(|w| w / std::f64::consts::TAU)
            .collect::<Vec<f64>>()
    };
    let (rig, variant) = (
        at_rest("models/test_rig.rotor"),
        at_rest("models/damper_as_bearing.rotor"),
    );
    eprintln!("test_rig          {:.3} {:.3} {:.3} Hz", rig[0], rig[1], rig[2]);
    eprintln!(
        "damper_as_bearing {:.3} {:.3} {:.3} Hz",
        variant[0], variant[1], variant[2]
    );
    assert!(
        variant[0] > 1.2 * rig[0],
        "the third bearing must stiffen the first mode"
    );
}
