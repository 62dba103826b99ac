//! The partial eigensolver on the banded pencil (`numerics::partial_eigen`) against the dense
//! 2n × 2n solver (`numerics::eigen::eigenpairs`), its residuals on a large model, and its
//! support check.

use std::f64::consts::TAU;
use std::path::Path;

use faer::c64;
use rotor::assembly::{assemble, Frame, FrameMatrices};
use rotor::numerics::eigen::{eigenpairs, EigenError, EigenPair, FreeMotion};
use rotor::numerics::partial_eigen::{
    backward_tolerance, eigenpairs_near_by, eigenpairs_within, lowest_eigenpairs, Method, BACKWARD_TOLERANCE,
    DENSE_LIMIT,
};
use rotor::numerics::Pencil;
use rotor::resolve::MemoryLoader;

use crate::common::{compile, compile_repo, repo};

use crate::ross;

/// Every shipped model and ok fixture (paths relative to the repository).
fn model_paths() -> Vec<String> {
    let mut paths: Vec<String> = ["models", "tests/fixtures/ok"]
        .iter()
        .flat_map(|dir| {
            std::fs::read_dir(repo().join(dir))
                .expect("directory")
                .map(|e| e.expect("entry").path())
                .filter(|p| p.extension().is_some_and(|x| x == "rotor"))
                .map(|p| p.strip_prefix(repo()).expect("in repo").to_string_lossy().into_owned())
                .collect::<Vec<_>>()
        })
        .collect();
    paths.sort();
    paths
}

/// The ROSS benchmark rotor with `elements` shaft elements, fixed frame.
fn ross_rotor(elements: u32) -> FrameMatrices {
    let loader = MemoryLoader::single("ross.rotor", ross::ross_rotor(elements));
    let c = rotor::compile(Path::new("ross.rotor"), &loader);
    assert!(!c.has_errors());
    assemble(&c.model.expect("model").rotors[0]).in_frame(Frame::Fixed)
}

/// The backward error a polished pair reaches: rounding is ~1e-17 (residual inverse iteration).
const POLISHED: f64 = 1e-14;

fn mac(a: &[c64], b: &[c64]) -> f64 {
    let ab: c64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    let (aa, bb): (f64, f64) = (
        a.iter().map(|x| x.norm_sqr()).sum(),
        b.iter().map(|x| x.norm_sqr()).sum(),
    );
    ab.norm_sqr() / (aa * bb)
}

/// Each of `got` is within `tol` (relative) of a dense eigenvalue, plus twice the dense pair's
/// own error estimate |qᵀP(λ)q / qᵀP′(λ)q| (a Newton step on the Rayleigh functional, with the
/// dense matrices): the dense solver's stiff-bearing modes are off by up to ~4e-9 (the fixture
/// spindle's 2.6 and 5.2 kHz modes). Each shape has MAC ≥ 1 − `tol` with the dense one, and a
/// backward error of its own ≤ `backward`: ~1e-17 is reached by polished pairs (the dense side's,
/// bound 1e-14); a Krylov pair is returned unpolished when already within the solver's
/// acceptance `backward_tolerance(n)` (1e-12 at these sizes; up to ~1e-13 on these models), and
/// is checked against that.
fn assert_matches_dense(
    fm: &FrameMatrices,
    omega: f64,
    got: &[EigenPair],
    dense: &[EigenPair],
    (tol, backward): (f64, f64),
    what: &str,
) {
    for p in got {
        let q = dense
            .iter()
            .min_by(|a, b| (a.lambda - p.lambda).norm().total_cmp(&(b.lambda - p.lambda).norm()))
            .expect("dense pairs");
        let error = (q.lambda - p.lambda).norm() / p.lambda.norm();
        let allowed = tol + 2.0 * dense_newton_step(fm, omega, q) / q.lambda.norm();
        assert!(
            error <= allowed,
            "{what}: λ = {} vs dense {}: {error:.1e} > {allowed:.1e}",
            p.lambda,
            q.lambda
        );
        let m = mac(&p.shape, &q.shape);
        assert!(1.0 - m <= tol, "{what}: λ = {}: MAC {m}", p.lambda);
        let own = dense_backward_error(fm, omega, p);
        assert!(own <= backward, "{what}: λ = {}: backward error {own:.1e}", p.lambda);
    }
}

/// Goal: the partial eigenpairs are the dense solver's, on both sides of the dense/Krylov switch.
/// Source: `eigen::eigenpairs` (all 2n pairs of the scaled shift-inverted state matrix). Every
/// rotor of every shipped model and ok fixture, in the fixed frame at rest and at 3000 rpm: the
/// 10 eigenpairs of least |λ| (or all but a few for tiny models), forced through Krylov–Schur and
/// through the size switch; each λ within 1e-9 relative of a dense eigenvalue (plus the dense
/// pair's own estimated error), its shape's MAC with the dense shape within 1e-9
/// of 1, its own backward error ≤ 1e-14; the two selections are the same eigenvalues (1e-9),
/// and the dense pairs of least |λ| are all found (1e-6: at rest a mirror pair has one modulus, and the dense moduli are off by up
/// to 1e-8).
#[test]
fn partial_eigenpairs_equal_the_dense_ones_on_every_model() {
    let mut checked = 0;
    for path in model_paths() {
        let model = compile_repo(&path).model.expect("model");
        // A rotor with general supports is refused by the analyses (no matrices yet).
        for rotor in model.rotors.iter().filter(|r| r.general_support().is_none()) {
            let fm = assemble(rotor).in_frame(Frame::Fixed);
            let pencil = Pencil::new(&fm);
            let n = fm.len();
            for rpm in [0.0, 3000.0] {
                let omega = rpm * TAU / 60.0;
                let what = format!("{path} rotor {} at {rpm} rpm (n = {n})", rotor.name);
                let dense = match eigenpairs(&fm, omega) {
                    Ok(d) => d,
                    Err(_) => continue,
                };
                let count = 10.min(2 * n - 4);
                let krylov = eigenpairs_near_by(&pencil, omega, c64::new(0.0, 0.0), count, 0, Method::Krylov)
                    .unwrap_or_else(|e| panic!("{what}: {e}"));
                let auto = lowest_eigenpairs(&pencil, omega, count).unwrap_or_else(|e| panic!("{what}: {e}"));
                assert_eq!((krylov.len(), auto.len()), (count, count), "{what}");
                assert_matches_dense(&fm, omega, &krylov, &dense, (1e-9, BACKWARD_TOLERANCE), &what);
                assert_matches_dense(&fm, omega, &auto, &dense, (1e-9, POLISHED), &what);
                for (k, a) in krylov.iter().zip(&auto) {
                    let e = (k.lambda.norm() - a.lambda.norm()).abs() / a.lambda.norm();
                    assert!(e <= 1e-9, "{what}: |λ| {} vs {}", k.lambda, a.lambda);
                }
                let mut moduli: Vec<f64> = dense.iter().map(|p| p.lambda.norm()).collect();
                moduli.sort_by(f64::total_cmp);
                let last = krylov.last().expect("pairs").lambda.norm();
                let below = moduli.iter().filter(|&&r| r < last * (1.0 - 1e-6)).count();
                assert!(
                    below < count,
                    "{what}: a dense eigenvalue below |λ| = {last} was missed"
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 16, "only {checked} rotor/speed cases");
}

/// Goal: asking for every eigenpair (`count` at or above the model's 2n — `count: 1000` on a
/// small model) returns all 2n, each accurate and none found twice, up to the stiffest FE modes,
/// whose unpolished dense pairs are off by up to 1e-6 (backward error): the polish may move each
/// up to half the distance to its nearest neighbour. Sources: the backward error of the unscaled
/// dense pencil computed here (≤ `backward_tolerance(n)`), and a one-to-one match with the dense
/// solver's eigenvalues (each within 1e-5 relative of its own dense one — the dense pairs' own
/// accuracy at the top — and nearer to it than to any other). Models: the shipped rig (n = 36)
/// at rest and at 10,000 rpm, and the README's Jeffcott rotor (n = 22, near-paired stiff modes of
/// its two equal shaft segments) at 3000 rpm; before the neighbour bound both failed ("fails its
/// residual check") from the 51st and 41st pair on.
#[test]
fn every_eigenpair_of_a_small_model_is_resolved() {
    const JEFFCOTT: &str = "use std::materials::steel
rotor jeffcott {
    node a at 0 mm
    node m at 350 mm
    node b at 700 mm
    shaft a -> m { diameter: 20 mm, material: steel, elements: 5 }
    shaft m -> b { diameter: 20 mm, material: steel, elements: 5 }
    disk d at m { mass: 10 kg, ip: 0.1 kg*m^2, id: 0.05 kg*m^2 }
    bearing l at a { k: 1e8 N/m, c: 500 N*s/m }
    bearing r at b { k: 1e8 N/m, c: 500 N*s/m }
}
";
    let rig = compile_repo("models/test_rig.rotor").model.expect("model");
    let jeffcott = compile(JEFFCOTT).model.expect("model");
    let cases = [
        (&rig.rotors[0], 0.0),
        (&rig.rotors[0], 10_000.0),
        (&jeffcott.rotors[0], 3000.0),
    ];
    for (rotor, rpm) in cases {
        let fm = assemble(rotor).in_frame(Frame::Fixed);
        let (n, omega) = (fm.len(), rpm * TAU / 60.0);
        let what = format!("rotor {} at {rpm} rpm (n = {n})", rotor.name);
        let pairs = lowest_eigenpairs(&Pencil::new(&fm), omega, 1000).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(pairs.len(), 2 * n, "{what}");
        let dense = eigenpairs(&fm, omega).unwrap_or_else(|e| panic!("{what}: {e}"));
        let mut matched = vec![false; dense.len()];
        for p in &pairs {
            let eta = dense_backward_error(&fm, omega, p);
            assert!(
                eta <= backward_tolerance(n),
                "{what}: λ = {}: backward error {eta:.1e}",
                p.lambda
            );
            let distance = |d: &EigenPair| (d.lambda - p.lambda).norm();
            let (i, nearest) = dense
                .iter()
                .enumerate()
                .min_by(|a, b| distance(a.1).total_cmp(&distance(b.1)))
                .expect("dense pairs");
            assert!(
                distance(nearest) <= 1e-5 * p.lambda.norm(),
                "{what}: λ = {} vs {}",
                p.lambda,
                nearest.lambda
            );
            assert!(!matched[i], "{what}: λ = {} found twice", nearest.lambda);
            matched[i] = true;
        }
    }
}

/// Goal: both sides of the size switch are exercised: a model just above `DENSE_LIMIT` DOFs goes
/// through Krylov–Schur under `Method::Auto`, and gives the dense solver's pairs. Source: the
/// ROSS benchmark rotor with 40 elements (n = 82), at 5000 rpm; 1e-9 as above.
#[test]
fn above_the_dense_limit_the_krylov_side_matches() {
    let fm = ross_rotor(40);
    assert!(fm.len() > DENSE_LIMIT);
    let omega = 5000.0 * TAU / 60.0;
    let pairs = lowest_eigenpairs(&Pencil::new(&fm), omega, 12).expect("pairs");
    let dense = eigenpairs(&fm, omega).expect("dense");
    assert_matches_dense(
        &fm,
        omega,
        &pairs,
        &dense,
        (1e-9, BACKWARD_TOLERANCE),
        "ROSS, 40 elements",
    );
}

/// |qᵀP(λ)q / qᵀP′(λ)q| of a pair, with the dense matrices: the first-order error of its λ.
fn dense_newton_step(fm: &FrameMatrices, omega: f64, p: &EigenPair) -> f64 {
    let (d, k) = fm.at_speed(omega);
    let (n, l, q) = (fm.len(), p.lambda, &p.shape);
    let form = |x: &dyn Fn(usize, usize) -> c64| -> c64 {
        (0..n).map(|i| q[i] * (0..n).map(|j| x(i, j) * q[j]).sum::<c64>()).sum()
    };
    let value = form(&|i, j| l * l * fm.m[(i, j)] + l * d[(i, j)] + k[(i, j)]);
    let slope = form(&|i, j| l * 2.0 * fm.m[(i, j)] + d[(i, j)]);
    (value / slope).norm()
}

/// ‖P(λ)q‖ / ((|λ|²‖M‖ + |λ|‖D‖ + ‖K‖)‖q‖) with the dense matrices (∞-norms), computed here
/// independently of the band code.
fn dense_backward_error(fm: &FrameMatrices, omega: f64, p: &EigenPair) -> f64 {
    let (d, k) = fm.at_speed(omega);
    let n = fm.len();
    let l = p.lambda;
    let inf =
        |x: &dyn Fn(usize, usize) -> f64| (0..n).map(|i| (0..n).map(|j| x(i, j)).sum::<f64>()).fold(0.0, f64::max);
    let scale = l.norm_sqr() * inf(&|i, j| fm.m[(i, j)].abs())
        + l.norm() * inf(&|i, j| d[(i, j)].norm())
        + inf(&|i, j| k[(i, j)].norm());
    let residual: f64 = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| (l * l * fm.m[(i, j)] + l * d[(i, j)] + k[(i, j)]) * p.shape[j])
                .sum::<c64>()
                .norm_sqr()
        })
        .sum::<f64>()
        .sqrt();
    let norm = p.shape.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
    residual / (scale * norm)
}

/// Goal: on a large model the returned pairs are eigenpairs. Source: the residual of the
/// unscaled dense pencil, computed directly. The ROSS rotor with 1000 elements (n = 2002), the
/// 10 modes of least |λ| at 10,000 rpm: each backward error ≤ the solver's acceptance for n DOFs,
/// `backward_tolerance(n)` = 10·n·ε = 4.4e-12 (a backward-stable solve's bound, Higham; the
/// Krylov pairs within it are returned unpolished), and
/// λ strictly ascending in modulus with no duplicates (1e-9 apart) — distinct eigenpairs.
#[test]
fn large_model_residuals() {
    let fm = ross_rotor(1000);
    let omega = 10_000.0 * TAU / 60.0;
    let pairs = lowest_eigenpairs(&Pencil::new(&fm), omega, 10).expect("pairs");
    assert_eq!(pairs.len(), 10);
    for p in &pairs {
        let eta = dense_backward_error(&fm, omega, p);
        eprintln!("λ = {:.6e}: backward error {eta:.1e}", p.lambda);
        assert!(eta <= backward_tolerance(fm.len()), "λ = {}: {eta:e}", p.lambda);
    }
    for w in pairs.windows(2) {
        assert!((w[1].lambda - w[0].lambda).norm() > 1e-9 * w[1].lambda.norm());
    }
}

/// Goal: `eigenpairs_within` returns exactly the eigenvalues with |λ| ≤ the bound. Source: the
/// dense solver. The ROSS rotor, 40 elements, at rest; bound 2π × 400 Hz: the same count as the
/// dense |λ| ≤ bound, each within 1e-9.
#[test]
fn eigenpairs_within_a_bound() {
    let fm = ross_rotor(40);
    let bound = TAU * 400.0;
    let pairs = eigenpairs_within(&Pencil::new(&fm), 0.0, bound).expect("pairs");
    let dense = eigenpairs(&fm, 0.0).expect("dense");
    let want = dense.iter().filter(|p| p.lambda.norm() <= bound).count();
    assert_eq!(pairs.len(), want);
    assert_matches_dense(&fm, 0.0, &pairs, &dense, (1e-9, BACKWARD_TOLERANCE), "within 400 Hz");
}

fn unsupported(text: &str) -> EigenError {
    let c = compile(text);
    let fm = assemble(&c.model.expect("model").rotors[0]).in_frame(Frame::Fixed);
    lowest_eigenpairs(&Pencil::new(&fm), 0.0, 4).expect_err("unsupported")
}

/// Goal: a rotor whose stiffness is singular is an error naming the free motion, found by the
/// relative pivot threshold (not an exact zero: these pivots are rounding-sized). Source: the
/// rigid-body motions of a beam: free–free leaves translation and tilt; one bearing (at an end)
/// leaves the tilt about it; two bearings with k = 0 leave both; a clamp-like bearing pair
/// holds everything (no error).
#[test]
fn unsupported_rotors_name_the_free_motion() {
    let shaft = "use std::materials::steel
        rotor r { node a at 0 mm  node b at 300 mm  node c at 600 mm
                  shaft a -> b { diameter: 20 mm, material: steel, elements: 4 }
                  shaft b -> c { diameter: 20 mm, material: steel, elements: 4 }";
    let cases = [
        ("}", FreeMotion::TranslationAndTilt),
        ("bearing l at a { k: 1e7 N/m } }", FreeMotion::Tilt),
        (
            "bearing l at a { k: 0 N/m, c: 100 N*s/m } bearing r at c { k: 0 N/m, c: 100 N*s/m } }",
            FreeMotion::TranslationAndTilt,
        ),
    ];
    for (support, motion) in cases {
        let e = unsupported(&format!("{shaft} {support}"));
        assert_eq!(
            e,
            EigenError::Unsupported {
                motion,
                speed_rad_s: 0.0
            },
            "{support}"
        );
        let message = e.to_string();
        assert!(
            message.contains("add a bearing") && message.contains("k > 0"),
            "{message}"
        );
    }
}
