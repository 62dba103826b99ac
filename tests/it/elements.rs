//! Element matrices against closed forms. Each test names its source, goal, sketch and tolerance.
//! Beams: steel-like E = 2.1e11 Pa, ν = 0.3, ρ = 7850 kg/m³, solid round section.

use std::f64::consts::PI;

use faer::linalg::solvers::Solve;
use faer::Mat;
use rotor::assembly::{assemble, Frame, FrameMatrices, Matrix, System};
use rotor::numerics::eigen;

use crate::common::{assert_clean, compile};

const E: f64 = 2.1e11;
const NU: f64 = 0.3;
const RHO: f64 = 7850.0;

/// A rotor of one straight shaft from 0 to `length` in `elements` elements of `material` (`s`, or
/// `light`: a massless shaft), with `extra` statements (disks) and the named nodes `a` (x = 0),
/// `b` (x = length) and, if `mid` is set, `m` at length/2.
fn beam(length: f64, diameter: f64, elements: u32, theory: &str, mid: bool, material: &str, extra: &str) -> System {
    let half = elements / 2;
    let shafts = if mid {
        format!(
            "node m at {} m
             shaft a -> m {{ diameter: {diameter} m, material: {material}, elements: {half}, theory: {theory} }}
             shaft m -> b {{ diameter: {diameter} m, material: {material}, elements: {half}, theory: {theory} }}",
            length / 2.0
        )
    } else {
        format!(
            "shaft a -> b {{ diameter: {diameter} m, material: {material}, elements: {elements}, theory: {theory} }}"
        )
    };
    let text = format!(
        "material s {{ E: {E} Pa, nu: {NU}, rho: {RHO} kg/m^3 }}
         material light {{ E: {E} Pa, nu: {NU}, rho: 1e-9 kg/m^3 }}
         rotor r {{
             node a at 0 m
             node b at {length} m
             {shafts}
             {extra}
         }}"
    );
    let c = compile(&text);
    assert_clean(&c);
    assemble(&c.model.expect("model").rotors[0])
}

/// The matrix with only the rows and columns in `keep`.
fn restrict(m: &Matrix, keep: &[usize]) -> Mat<f64> {
    Mat::from_fn(keep.len(), keep.len(), |i, j| m[(keep[i], keep[j])])
}

/// The frame's matrices with only the DOFs in `keep` (the others held at zero).
fn restrict_frame(f: &FrameMatrices, keep: &[usize]) -> FrameMatrices {
    let r = |m: &Matrix| Matrix::from_dense(&restrict(m, keep));
    FrameMatrices {
        frame: f.frame,
        m: r(&f.m),
        c: r(&f.c),
        g: r(&f.g),
        k0: r(&f.k0),
        k1: r(&f.k1),
        k2: r(&f.k2),
    }
}

/// All DOF indices except `fixed`.
fn free(n: usize, fixed: &[usize]) -> Vec<usize> {
    (0..n).filter(|i| !fixed.contains(i)).collect()
}

fn section(d: f64) -> (f64, f64) {
    (PI * d * d / 4.0, PI * d.powi(4) / 64.0)
}

/// Static deflection K q = F for a unit force on DOF `load` (an index into `keep`).
fn deflection(s: &System, keep: &[usize], load: usize) -> f64 {
    let k = restrict(&s.k0, keep);
    let f = Mat::from_fn(keep.len(), 1, |i, _| if i == load { 1.0 } else { 0.0 });
    let q = k.partial_piv_lu().solve(&f);
    q[(load, 0)]
}

fn assert_rel(got: f64, want: f64, tol: f64, what: &str) {
    let err = (got - want).abs() / want.abs();
    assert!(
        err <= tol,
        "{what}: got {got}, want {want} (relative error {err:.2e} > {tol:.0e})"
    );
}

/// Source: Timoshenko & Gere, *Mechanics of Materials*, cantilever with a tip load,
/// δ = PL³/(3EI) (Euler–Bernoulli) + PL/(κGA) (shear, Timoshenko beam theory).
/// Goal: the stiffness matrices reproduce the static deflection; cubic Hermite elements are exact
/// for end loads, so the tolerance is round-off.
/// ```text
///  ▐█══════════════════════▶ P      L = 1 m, d = 50 mm, 4 elements
/// ```
#[test]
fn cantilever_static_deflection() {
    let (l, d) = (1.0f64, 0.05);
    let (a, i) = section(d);
    for (theory, shear) in [("euler_bernoulli", false), ("timoshenko", true)] {
        let s = beam(l, d, 4, theory, false, "s", "");
        let keep = free(s.len(), &[0, 1]);
        let tip = keep.iter().position(|&k| k == 8).expect("tip Z");
        let kappa = 6.0 * (1.0 + NU) / (7.0 + 6.0 * NU);
        let g = E / (2.0 * (1.0 + NU));
        let want = l.powi(3) / (3.0 * E * i) + if shear { l / (kappa * g * a) } else { 0.0 };
        assert_rel(deflection(&s, &keep, tip), want, 1e-10, theory);
    }
}

/// Source: Timoshenko & Gere, simply supported beam with a central load, δ = PL³/(48EI).
/// Goal: pinned supports (Z fixed, ψ free) and the bending stiffness. Exact for point loads.
/// ```text
///  △════════════▼════════════△      L = 2 m, d = 40 mm, 6 elements, load at mid-span
/// ```
#[test]
fn simply_supported_static_deflection() {
    let (l, d) = (2.0f64, 0.04);
    let (_, i) = section(d);
    let s = beam(l, d, 6, "euler_bernoulli", false, "s", "");
    let keep = free(s.len(), &[0, 12]);
    let mid = keep.iter().position(|&k| k == 6).expect("mid Z");
    assert_rel(deflection(&s, &keep, mid), l.powi(3) / (48.0 * E * i), 1e-10, "midspan");
}

/// Euler–Bernoulli beam frequencies ω = (βL)² √(EI/(ρAL⁴)) for the boundary conditions below
/// (Blevins, *Formulas for Natural Frequency and Mode Shape*, 1979, Table 8-1):
/// pinned–pinned βL = nπ; clamped–free 1.87510, 4.69409, 7.85476; free–free 4.73004, 7.85320,
/// 10.99561. Goal: consistent mass and bending stiffness converge; 40 elements, ≤ 0.1 %.
/// ```text
///  △══════════△    ▐█══════════    ══════════   L = 1 m, d = 20 mm (slender: EB applies)
/// ```
#[test]
fn beam_frequencies_converge_to_euler_bernoulli() {
    let (l, d, n) = (1.0f64, 0.02, 40usize);
    let (a, i) = section(d);
    let scale = (E * i / (RHO * a * l.powi(4))).sqrt();
    let s = beam(l, d, n as u32, "euler_bernoulli", false, "s", "");
    let last_z = 2 * n;
    let cases: [(&str, Vec<usize>, [f64; 3], usize); 3] = [
        ("pinned-pinned", vec![0, last_z], [PI, 2.0 * PI, 3.0 * PI], 0),
        ("clamped-free", vec![0, 1], [1.87510407, 4.69409113, 7.85475744], 0),
        ("free-free", vec![], [4.73004074, 7.85320462, 10.9956078], 2),
    ];
    for (name, fixed, beta_l, rigid_modes) in cases {
        let keep = free(s.len(), &fixed);
        let w = eigen::undamped(&restrict(&s.m, &keep), &restrict(&s.k0, &keep)).expect("eigen");
        for (k, bl) in beta_l.iter().enumerate() {
            assert_rel(
                w[k + rigid_modes],
                bl * bl * scale,
                1e-3,
                &format!("{name} mode {}", k + 1),
            );
        }
    }
}

/// Source: the exact simply supported Timoshenko beam (Timoshenko 1921; Han, Benaroya & Wei,
/// "Dynamics of transversely vibrating beams using four engineering theories", *J. Sound Vib.* 225
/// (1999) §5): with w = W sin(αx), θ = Θ cos(αx), α = nπ/L, the frequencies solve
/// (ρAω² − κGAα²)(ρIω² − EIα² − κGA) = (κGAα)².
/// Goal: shear deformation and rotary inertia of a thick beam (L/d = 4, where Euler–Bernoulli is
/// 7, 25, 48 % high on modes 1–3); 60 elements, ≤ 0.1 %. Cowper's κ in both.
#[test]
fn thick_timoshenko_beam_simply_supported() {
    let (l, d, n) = (0.4, 0.1, 60usize);
    let (a, i) = section(d);
    let (g, kappa) = (E / (2.0 * (1.0 + NU)), 6.0 * (1.0 + NU) / (7.0 + 6.0 * NU));
    let s = beam(l, d, n as u32, "timoshenko", false, "s", "");
    let keep = free(s.len(), &[0, 2 * n]);
    let w = eigen::undamped(&restrict(&s.m, &keep), &restrict(&s.k0, &keep)).expect("eigen");
    for mode in 1..=3 {
        let alpha = mode as f64 * PI / l;
        // Quadratic in x = ω²: (ρA x − κGAα²)(ρI x − EIα² − κGA) − (κGAα)² = 0, lower root.
        let (p, q) = (RHO * a, RHO * i);
        let (r, t) = (kappa * g * a * alpha * alpha, E * i * alpha * alpha + kappa * g * a);
        let (qa, qb, qc) = (p * q, -(p * t + q * r), r * t - (kappa * g * a * alpha).powi(2));
        let x = (-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        assert_rel(w[mode - 1], x.sqrt(), 1e-3, &format!("mode {mode}"));
    }
    // The case exercises shear: Euler–Bernoulli would be 25 % high on mode 2 (closed forms).
    let eb = (2.0 * PI / l).powi(2) * (E * i / (RHO * a)).sqrt();
    assert!(
        eb / w[1] > 1.2,
        "the thick beam must differ clearly from Euler–Bernoulli"
    );
}

/// Source: the spinning simply supported Rayleigh beam. With w = sin(αx) e^{jωt} in
/// ρA ẅ − ρI ẅ″ + 2jΩρI ẇ″ + EI w⁗ = 0 (rotary inertia ρI, gyroscopic 2ρI = polar):
/// (ρA + ρIα²)ω² − 2ρIα²Ω ω − EIα⁴ = 0 (e.g. Genta, *Dynamics of Rotating Systems*, 2005, §5.4).
/// Goal: the shaft's gyroscopic matrix, its sign (forward whirl rises with Ω, backward falls) and
/// size; 40 elements, ≤ 0.1 %, at three speeds.
#[test]
fn spinning_shaft_forward_and_backward_whirl() {
    let (l, d, n) = (0.5, 0.05, 40usize);
    let (a, i) = section(d);
    let s = beam(l, d, n as u32, "rayleigh", false, "s", "");
    let keep = free(s.len(), &[0, 2 * n]);
    let reduced = restrict_frame(&s.in_frame(Frame::Fixed), &keep);
    let alpha = PI / l;
    for omega in [0.0, 2000.0, 8000.0] {
        let lambda = eigen::eigenvalues(&reduced, omega).expect("eigenvalues");
        let (p, q) = (RHO * a + RHO * i * alpha * alpha, RHO * i * alpha * alpha * omega);
        let root = (q * q + p * E * i * alpha.powi(4)).sqrt();
        let (forward, backward) = ((q + root) / p, (q - root) / p);
        let nearest = |w: f64| {
            lambda
                .iter()
                .map(|l| l.im)
                .min_by(|x, y| (x - w).abs().total_cmp(&(y - w).abs()))
                .unwrap_or(0.0)
        };
        assert_rel(nearest(forward), forward, 1e-3, &format!("forward at {omega} rad/s"));
        assert_rel(nearest(backward), backward, 1e-3, &format!("backward at {omega} rad/s"));
    }
}

/// Source: a rigid disk at the middle of a massless simply supported shaft: by symmetry the tilt
/// decouples, I_d ψ̈ − jΩ I_p ψ̇ + k_r ψ = 0 with k_r = 12EI/L (a central couple on a simply
/// supported beam turns it by ML/(12EI)), so ω = (I_pΩ ± √(I_p²Ω² + 4I_d k_r)) / (2I_d)
/// (the single-disk gyroscopic splitting, e.g. Friswell et al. 2010, §3.6).
/// Goal: the disk's gyroscopic term and the assembly of disk and shaft. The shaft's density is
/// 1e-9 kg/m³ (massless to 1e-12), 2 elements (exact for point loads), ≤ 1e-6.
/// ```text
///  △══════════◼══════════△     L = 0.6 m, d = 20 mm; disk I_d = 0.05, I_p = 0.09 kg·m²
/// ```
#[test]
fn rigid_disk_gyroscopic_splitting() {
    let (l, d) = (0.6, 0.02);
    let (_, i) = section(d);
    let (id, ip) = (0.05, 0.09);
    let s = beam(
        l,
        d,
        2,
        "euler_bernoulli",
        true,
        "light",
        "disk w at m { mass: 10 kg, ip: 0.09 kg*m^2, id: 0.05 kg*m^2 }",
    );
    let keep = free(s.len(), &[0, 4]);
    let reduced = restrict_frame(&s.in_frame(Frame::Fixed), &keep);
    let kr = 12.0 * E * i / l;
    for omega in [0.0, 100.0, 1000.0] {
        let lambda = eigen::eigenvalues(&reduced, omega).expect("eigenvalues");
        let root = (ip * ip * omega * omega + 4.0 * id * kr).sqrt();
        for w in [(ip * omega + root) / (2.0 * id), (ip * omega - root) / (2.0 * id)] {
            let got = lambda
                .iter()
                .map(|l| l.im)
                .min_by(|x, y| (x - w).abs().total_cmp(&(y - w).abs()))
                .unwrap_or(0.0);
            assert_rel(got, w, 1e-6, &format!("tilt whirl at {omega} rad/s"));
        }
    }
}
