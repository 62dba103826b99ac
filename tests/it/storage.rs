//! The sparse storage of the assembled matrices (src/assembly/sparse.rs) against the dense
//! scatter it replaced, the band order built from the pattern against the one built by scanning
//! dense matrices, and the banded unbalance chain on a 10,000-element rotor.

use faer::{c64, Mat};
use nalgebra::DMatrix;
use rotor::analysis::limits::{self, Method};
use rotor::analysis::unbalance::{unbalance, Unbalance};
use rotor::analysis::AnalysisError;
use rotor::assembly::{assemble, z_index, Frame, FrameMatrices, Matrix};
use rotor::elements::{bearing, coupling, disk, er_damper, flexible_disk, shaft, ElementMatrices};
use rotor::model::Rotor;
use rotor::numerics::{BandOrder, Pencil};

use crate::common::{assert_clean, compile, compile_repo};

use crate::ross;

/// The shipped models and the fixture with a flexible disk, every rotor of each.
const MODELS: [&str; 3] = [
    "models/test_rig.rotor",
    "models/damper_as_bearing.rotor",
    "tests/fixtures/ok/every_controller_and_study.rotor",
];

fn rotors(path: &str) -> Vec<Rotor> {
    let c = compile_repo(path);
    assert_clean(&c);
    c.model.expect("model").rotors
}

/// The dense scatter the sparse storage replaced (src/assembly/system.rs before it), as the
/// reference: M, C, G_f, K0, K_c as n × n matrices, each element added entry by entry in
/// element order (shaft, disks, flexible disks, bearings, couplings, ER dampers).
fn dense_scatter(rotor: &Rotor) -> [Mat<f64>; 5] {
    let plates: usize = rotor
        .flexible_disks
        .iter()
        .map(|d| 2 * flexible_disk::circle_radii(d).len())
        .sum();
    let n = 2 * rotor.nodes.len() + plates;
    let mut out: [Mat<f64>; 5] = std::array::from_fn(|_| Mat::zeros(n, n));
    let mut add = |at: &[usize], e: &ElementMatrices| {
        for (global, local) in out.iter_mut().zip([&e.m, &e.c, &e.g, &e.k0, &e.kc]) {
            for (i, &gi) in at.iter().enumerate() {
                for (j, &gj) in at.iter().enumerate() {
                    global[(gi, gj)] += local[(i, j)];
                }
            }
        }
    };
    let node = |n: u32| [z_index(n), z_index(n) + 1];
    for e in &rotor.shaft {
        add(&[node(e.nodes[0]), node(e.nodes[1])].concat(), &shaft::matrices(e));
    }
    for d in &rotor.disks {
        add(&node(d.node), &disk::matrices(d));
    }
    let mut next = 2 * rotor.nodes.len();
    for d in &rotor.flexible_disks {
        let count = 2 * flexible_disk::circle_radii(d).len();
        let at: Vec<usize> = node(d.node).into_iter().chain(next..next + count).collect();
        next += count;
        let radius = rotor
            .shaft
            .iter()
            .filter(|e| e.nodes.contains(&d.node))
            .map(|e| e.outer_diameter / 2.0)
            .fold(0.0, f64::max);
        let f = flexible_disk::matrices(d, radius);
        let e = ElementMatrices {
            m: f.m,
            c: DMatrix::zeros(at.len(), at.len()),
            g: f.g,
            k0: f.k0,
            kc: f.kc,
        };
        add(&at, &e);
    }
    for b in &rotor.bearings {
        add(&node(b.node), &bearing::matrices(b).expect("isotropic bearings"));
    }
    for c in &rotor.couplings {
        add(&node(c.node), &coupling::matrices(c));
    }
    for d in &rotor.er_dampers {
        add(&node(d.node), &er_damper::matrices(d));
    }
    out
}

/// `sparse` equals `dense` in every entry: the same bits, or (`signed_zero`) both zero of either
/// sign (−G_f of the dense fixed frame negated its zeros too).
fn assert_same(what: &str, sparse: &Matrix, dense: &Mat<f64>, signed_zero: bool) {
    assert_eq!(sparse.nrows(), dense.nrows(), "{what}: size");
    for i in 0..dense.nrows() {
        for j in 0..dense.ncols() {
            let (a, b) = (sparse.get(i, j), dense[(i, j)]);
            let same = a.to_bits() == b.to_bits() || (signed_zero && a == 0.0 && b == 0.0);
            assert!(same, "{what} ({i}, {j}): sparse {a:e}, dense {b:e}");
        }
    }
}

/// The frame's matrices by the dense formulas of src/assembly/frame.rs before the sparse
/// storage: rotating G = 2M − G_f, K1 = C, K2 = K_c − M + G_f; fixed G = −G_f, K1 = 0, K2 = K_c.
fn dense_frame(s: &[Mat<f64>; 5], frame: Frame) -> [Mat<f64>; 6] {
    let [m, c, gf, k0, kc] = s;
    let n = m.nrows();
    match frame {
        Frame::Rotating => [m.clone(), c.clone(), m * 2.0 - gf, k0.clone(), c.clone(), kc - m + gf],
        Frame::Fixed => [m.clone(), c.clone(), -gf, k0.clone(), Mat::zeros(n, n), kc.clone()],
    }
}

fn six(fm: &FrameMatrices) -> [&Matrix; 6] {
    [&fm.m, &fm.c, &fm.g, &fm.k0, &fm.k1, &fm.k2]
}

/// Goal: the sparse assembly is the dense scatter, bit for bit (so no assembled number and no
/// snapshot moves), in the fixed-frame System and in both frames' matrices. Source: the dense
/// scatter of the previous src/assembly/system.rs (`dense_scatter`). Tolerance: none (bitwise;
/// zeros of either sign count as equal only in the frame matrices, where the dense −G_f had −0).
#[test]
fn sparse_assembly_is_the_dense_scatter_bitwise() {
    for path in MODELS {
        for rotor in rotors(path) {
            let s = assemble(&rotor);
            let dense = dense_scatter(&rotor);
            let names = ["M", "C", "G_f", "K0", "K_c"];
            for ((name, sparse), d) in names.iter().zip([&s.m, &s.c, &s.g, &s.k0, &s.kc]).zip(&dense) {
                assert_same(&format!("{path} {} {name}", rotor.name), sparse, d, false);
            }
            for frame in [Frame::Rotating, Frame::Fixed] {
                let fm = s.in_frame(frame);
                let names = ["M", "C", "G", "K0", "K1", "K2"];
                for ((name, sparse), d) in names.iter().zip(six(&fm)).zip(&dense_frame(&dense, frame)) {
                    assert_same(&format!("{path} {} {frame:?} {name}", rotor.name), sparse, d, true);
                }
            }
        }
    }
}

/// Goal: the band order built from the sparse pattern (adjacency lists from the stored nonzeros)
/// is the one the dense scan built: every j ≠ i with a nonzero (i, j) or (j, i) in any of the
/// frame's six dense matrices, then the same Cuthill–McKee. Source: the previous
/// `BandOrder::of` (dense scan). Tolerance: exact (the same permutation and bandwidth).
#[test]
fn band_order_from_the_pattern_is_the_dense_scan() {
    for path in MODELS {
        for rotor in rotors(path) {
            let dense = dense_scatter(&rotor);
            for frame in [Frame::Rotating, Frame::Fixed] {
                let d = dense_frame(&dense, frame);
                let n = d[0].nrows();
                let couples = |i: usize, j: usize| d.iter().any(|m| m[(i, j)] != 0.0 || m[(j, i)] != 0.0);
                let neighbours: Vec<Vec<usize>> = (0..n)
                    .map(|i| (0..n).filter(|&j| j != i && couples(i, j)).collect())
                    .collect();
                let want = BandOrder::from_adjacency(&neighbours);
                let got = BandOrder::of(&six(&assemble(&rotor).in_frame(frame)));
                assert_eq!(got, want, "{path} {} {frame:?}", rotor.name);
            }
        }
    }
}

/// Goal: a 10,000-element rotor (20,002 DOFs) assembles and solves an unbalance speed on the
/// banded path, and the solution satisfies A(Ω) u = Q with A = K0 + jΩK1 + Ω²K2 of the rotating
/// frame computed independently of the band (products with the sparse matrices). Source: ROSS's
/// timing rotor (benches/common/ross.rs); the residual of a backward-stable band LU is a few
/// rounding errors of ‖A‖‖u‖ (Golub & Van Loan, *Matrix Computations*, §4.3). Tolerance:
/// ‖A u − Q‖∞ ≤ 1e-12 ‖A‖max ‖u‖∞; the study's amplitude at the output is |u| there to 1e-12.
#[test]
fn ten_thousand_elements_solve_an_unbalance_speed_banded() {
    let elements = 10_000;
    let c = compile(&ross::ross_rotor(elements));
    assert_clean(&c);
    let rotor = &c.model.expect("model").rotors[0];
    let s = assemble(rotor);
    assert_eq!(s.len(), 2 * (elements as usize + 1));
    let (d1, d2) = ross::stations(elements);
    let (input, output) = (1 + d1, 1 + d2);
    let (omega, moment) = (300.0, 1e-4);

    let fm = s.in_frame(Frame::Rotating);
    let pencil = Pencil::new(&fm);
    let mut lu = pencil.workspace();
    pencil.factor(c64::new(0.0, 0.0), omega, &mut lu).expect("nonsingular");
    let n = s.len();
    let force = |dof: usize| {
        c64::new(
            if dof == z_index(input) {
                moment * omega * omega
            } else {
                0.0
            },
            0.0,
        )
    };
    let mut x: Vec<c64> = (0..n).map(|p| force(pencil.dof(p))).collect();
    lu.solve_in_place(&mut x);
    let u: Vec<c64> = (0..n).map(|dof| x[pencil.position(dof)]).collect();

    let (k0u, k1u, k2u) = (fm.k0.mul_vec(&u), fm.k1.mul_vec(&u), fm.k2.mul_vec(&u));
    let j_omega = c64::new(0.0, omega);
    let residual = (0..n)
        .map(|i| (k0u[i] + j_omega * k1u[i] + k2u[i] * (omega * omega) - force(i)).norm())
        .fold(0.0, f64::max);
    let norm_a = fm.k0.norm_max() + omega * fm.k1.norm_max() + omega * omega * fm.k2.norm_max();
    let norm_u = u.iter().map(|v| v.norm()).fold(0.0, f64::max);
    assert!(
        residual <= 1e-12 * norm_a * norm_u,
        "‖Au − Q‖ = {residual:e}, ‖A‖‖u‖ = {:e}",
        norm_a * norm_u
    );

    let study = Unbalance {
        node: input,
        moment,
        output_node: output,
        output: "d2".to_string(),
    };
    let result = unbalance(&s, &study, &[omega], &[0.0]).expect("unbalance");
    let amplitude = result.series[0].amplitude_m[0];
    let want = u[z_index(output)].norm();
    assert!((amplitude - want).abs() <= 1e-12 * want, "{amplitude} vs {want}");
}

/// Goal: the memory limits match the solver: on the 10,000-element rotor (n = 20,002 DOFs, half-
/// bandwidth 3) the banded, partial-eigensolver and sliced-modal studies fit, with the plans'
/// closed forms (src/analysis/limits.rs, per DOF from peak resident memory measured with
/// `/usr/bin/time -v` on 6·10⁴ and 2·10⁵ DOFs, × 1.25): FRF 1,800 n, unbalance 2,200 n, modes
/// (2,500 + 150 count) n, Campbell (4,800 + 480 count) n; the simulation's sliced basis (above 60
/// DOFs): the banded 2,200 n, one slice's m = 50 Krylov vectors of 2n complex entries and 4m²
/// complex, and at most 2,000 modes of n complex entries twice (1.27 GiB, under the 8 GiB
/// budget; the dense eigenproblem it replaced would need 384 n² = 143.1 GiB). The estimate
/// before assembly (from the rotor, a shaft's half-bandwidth 3) equals the one after. Tolerance:
/// 1e-12 relative (sums of exact products).
#[test]
fn memory_limits_match_the_solvers_on_long_meshes() {
    let studies = "study u: unbalance of ross { at: one, mass: 1 g, radius: 10 mm, speed: 0 rpm to 100 rpm step 50 rpm, output: one }
        study f: frf of ross { input: one, output: one, frequency: 1 Hz to 2 Hz step 1 Hz }
        study m: modes of ross { speed: 0 rpm, count: 10 }
        study c: campbell of ross { speed: 0 rpm to 100 rpm step 50 rpm, count: 10 }
        study i: impulse of ross { at: one, impulse: 1 N*s, duration: 0.1 s, output: one }
        study s: simulate of ross { speed: 0 rpm, duration: 0.1 s, output: one }";
    let c = compile(&format!("{}\n{studies}", ross::ross_rotor(10_000)));
    assert_clean(&c);
    let model = c.model.expect("model");
    let s = assemble(&model.rotors[0]);
    let n = s.len() as f64;
    let rotor = &model.rotors[0];
    for study in &model.studies {
        let (method, bytes) = limits::estimate(&study.settings, rotor, &s).expect("estimated");
        let (_, before) = limits::estimate_rotor(&study.settings, rotor).expect("estimated");
        let check = limits::check(&study.settings, study.kind(), rotor, &s);
        let (want_method, want) = match study.name.as_str() {
            "u" => (Method::Banded, 1.25 * 2200.0 * n),
            "f" => (Method::Banded, 1.25 * 1800.0 * n),
            // The eigen-studies add the Krylov iteration's four m × m complex matrices,
            // m = 2·(4·count + 12) + 10 = 114 for `count: 10`.
            "m" => (
                Method::Krylov,
                1.25 * (2500.0 + 1500.0) * n + 4.0 * 114.0 * 114.0 * 16.0,
            ),
            "c" => (
                Method::Krylov,
                1.25 * (4800.0 + 4800.0) * n + 4.0 * 114.0 * 114.0 * 16.0,
            ),
            _ => (
                Method::Modal,
                1.25 * 2200.0 * n + 50.0 * 2.0 * n * 16.0 + 4.0 * 50.0 * 50.0 * 16.0 + 2.0 * 2000.0 * n * 16.0,
            ),
        };
        assert_eq!(method, want_method, "{}", study.name);
        assert!((bytes - want).abs() <= 1e-12 * want, "{}: {bytes}", study.name);
        assert!((before - want).abs() <= 1e-12 * want, "{}: {before}", study.name);
        assert_eq!(check, Ok(()), "{}", study.name);
    }
    // 70,000 elements (n = 140,002): the sliced basis's plan, 68,350 n + 160,000 bytes = 8.9 GiB,
    // is above the budget and refused before anything is allocated, saying what to change.
    let c = compile(&format!(
        "{}\nstudy s: simulate of ross {{ speed: 0 rpm, duration: 0.1 s, output: one }}",
        ross::ross_rotor(70_000)
    ));
    let model = c.model.expect("model");
    let s = assemble(&model.rotors[0]);
    let study = &model.studies[0];
    let e = limits::check(&study.settings, study.kind(), &model.rotors[0], &s).expect_err("refused");
    assert!(matches!(e, AnalysisError::TooLarge { dofs: 140_002, .. }), "{e:?}");
    assert_eq!(
        limits::check_rotor(&study.settings, study.kind(), &model.rotors[0]),
        Err(e.clone()),
        "the same refusal before assembly"
    );
    let message = e.to_string();
    assert!(
        message.contains("8.9 GiB") && message.contains("lengthen `time_step`"),
        "{message}"
    );
}
