//! The general (conjugate-coupled) system of docs/theory.md §4.6: closed forms of a rigid
//! Jeffcott-type rotor on anisotropic and on skew cross-coupled supports, a second method (the
//! real 4-DOF-per-node assembly written here) on a multi-element pedestal model with tabulated
//! cross-coupled coefficients, the speed-dependent Campbell diagram against it, and the general
//! path on an isotropic rotor against the n-DOF path.

use std::f64::consts::TAU;

use faer::linalg::solvers::Solve;
use faer::{c64, Mat};
use rotor::analysis::campbell::campbell_general;
use rotor::analysis::frf::{frf, frf_general};
use rotor::analysis::modes::{modes, modes_general};
use rotor::analysis::unbalance::{unbalance_general, Unbalance};
use rotor::analysis::Whirl;
use rotor::assembly::{assemble, assemble_general, coefficients};
use rotor::model::{Rotor, Support};

use crate::common::{assert_clean, compile, compile_repo};

/// A short, stiff, Euler–Bernoulli shaft (no rotary inertia, no gyroscopic term of its own:
/// 200 mm long, 100 mm across, two elements) with a disk at its centre on two equal supports at
/// its ends. Its lowest modes are the rigid translation and tilt; the shaft's bending stiffness
/// 48EI/L³ ≈ 5.9e9 N/m is ~3e5 × the supports' 2e4 N/m, so the rigid-body closed forms hold to
/// about that ratio (frequencies to ~2e-6 relative, below the 1e-5 used).
fn rigid(support: &str) -> Rotor {
    let c = compile(&format!(
        "use std::materials::steel
        rotor j {{
            node a at 0 mm
            node mid at 100 mm
            node b at 200 mm
            shaft a -> b {{ diameter: 100 mm, material: steel, elements: 2, theory: euler_bernoulli }}
            disk d at mid {{ mass: 10 kg, ip: 0.2 kg*m^2, id: 0.1 kg*m^2 }}
            bearing l at a {{ {support} }}
            bearing r at b {{ {support} }}
        }}"
    ));
    assert_clean(&c);
    c.model.expect("model").rotors.remove(0)
}

/// Total mass and diametral inertia about the centre: the disk's plus the shaft's (m_s, m_s L²/12;
/// the consistent mass matrix reproduces a rigid motion's kinetic energy exactly).
fn rigid_inertia(r: &Rotor) -> (f64, f64) {
    let e = &r.shaft[0];
    let length = 0.2;
    let ms = e.material.rho * std::f64::consts::PI * (e.outer_diameter / 2.0).powi(2) * length;
    (10.0 + ms, 0.1 + ms * length * length / 12.0)
}

const KYY: f64 = 1e4;
const KZZ: f64 = 2.5e4;
const HALF_SPAN: f64 = 0.1;
const CLOSE: f64 = 1e-5;
/// For the forward tilt at speed and the unbalance orbit: the shaft-flexibility error grows with
/// the mode's dynamic stiffness (the forward tilt's I_d ω² is ~100× the supports' tilt stiffness)
/// and with the response's dynamic amplification; measured 2.5e-5 and 1.8e-5.
const FLEXIBLE: f64 = 1e-4;

fn anisotropic() -> Rotor {
    rigid(&format!("kyy: {KYY} N/m, kzz: {KZZ} N/m"))
}

/// The tilt's closed form with gyroscopics on anisotropic supports: (k₁ − I_d ω²)(k₂ − I_d ω²) =
/// (I_p Ω ω)², k₁ = 2k_yy a², k₂ = 2k_zz a² (the tilt ψ_y is restrained by the Y springs):
/// the two roots ω² of I_d²ω⁴ − (I_d(k₁ + k₂) + I_p²Ω²)ω² + k₁k₂ = 0, (lower, upper).
fn tilt(id: f64, ip: f64, omega: f64) -> (f64, f64) {
    let (k1, k2) = (2.0 * KYY * HALF_SPAN.powi(2), 2.0 * KZZ * HALF_SPAN.powi(2));
    let b = id * (k1 + k2) + (ip * omega).powi(2);
    let root = (b * b - 4.0 * id * id * k1 * k2).sqrt();
    (
        ((b - root) / (2.0 * id * id)).sqrt(),
        ((b + root) / (2.0 * id * id)).sqrt(),
    )
}

/// Goal: at rest the anisotropic supports split each isotropic pair into the two planar modes
/// of the closed form, ω_y = √(2k_yy/m) and ω_z = √(2k_zz/m) (translations) and the tilts
/// √(2k a²/I_d); each mode once, standing (planar). Tolerance `CLOSE` (the shaft's flexibility).
#[test]
fn anisotropic_rigid_rotor_at_rest_has_the_two_planar_frequencies() {
    let r = anisotropic();
    let (m, id) = rigid_inertia(&r);
    let g = assemble_general(&r);
    let result = modes_general(&g, 0.0, 0.0, 4).expect("modes");
    let (ty, tz) = (
        (2.0 * KYY * HALF_SPAN.powi(2) / id).sqrt(),
        (2.0 * KZZ * HALF_SPAN.powi(2) / id).sqrt(),
    );
    let mut want = [(2.0 * KYY / m).sqrt(), (2.0 * KZZ / m).sqrt(), ty, tz];
    want.sort_by(f64::total_cmp);
    for (mode, w) in result.modes.iter().zip(want) {
        let got = mode.frequency_hz * TAU;
        assert!((got - w).abs() <= CLOSE * w, "{got} against {w}");
        assert_eq!(mode.whirl, Whirl::Standing, "planar at rest");
        let fraction = mode.forward_fraction.expect("general");
        assert!((fraction - 0.5).abs() < 1e-6, "{fraction}");
    }
}

/// Goal: spinning, the tilt pair follows the closed form's backward (lower) and forward (upper)
/// roots, and their shapes whirl that way; the translations stay at ω_y, ω_z (no gyroscopic
/// term in translation). Each tilt mode's orbit at an end is the closed form's ellipse: with
/// ψ_y = A cos ωt (restrained by the Y springs, moving the ends in Y) and ψ_z = B sin ωt, the
/// first tilt equation (k₁ − I_d ω²)A + I_p Ω ω B = 0 gives the semi-axis ratio
/// |B/A| = |k₁ − I_d ω²| / (I_p Ω ω), the major axis along Y where it is below 1 (inclination
/// 0) and along Z above it (±π/2). At 3000 rpm, tolerance `FLEXIBLE` (shaft flexibility).
#[test]
fn anisotropic_rigid_rotor_spinning_has_forward_and_backward_tilt_branches() {
    let r = anisotropic();
    let (m, id) = rigid_inertia(&r);
    let omega = 3000.0 * TAU / 60.0;
    let g = assemble_general(&r);
    let result = modes_general(&g, omega, 0.0, 4).expect("modes");
    let (backward, forward) = tilt(id, 0.2, omega);
    let k1 = 2.0 * KYY * HALF_SPAN.powi(2);
    for (w, whirl) in [
        ((2.0 * KYY / m).sqrt(), None),
        ((2.0 * KZZ / m).sqrt(), None),
        (backward, Some(Whirl::Backward)),
        (forward, Some(Whirl::Forward)),
    ] {
        let found = result
            .modes
            .iter()
            .find(|x| (x.frequency_hz * TAU - w).abs() <= FLEXIBLE * w);
        let mode = found.unwrap_or_else(|| panic!("{w} rad/s not among {:?}", result.modes));
        let Some(whirl) = whirl else { continue };
        assert_eq!(mode.whirl, whirl, "{w}");
        let ratio = (k1 - id * w * w).abs() / (0.2 * omega * w);
        let end = mode.orbits.iter().find(|o| o.station == "n1").expect("node 1's orbit");
        let want = ratio.min(1.0 / ratio);
        assert!(
            (end.minor / end.major - want).abs() <= FLEXIBLE,
            "{w}: minor/major {} against {want}",
            end.minor / end.major
        );
        let along = if ratio < 1.0 { 0.0 } else { std::f64::consts::FRAC_PI_2 };
        assert!(
            (end.inclination_rad.abs() - along).abs() <= FLEXIBLE,
            "{w}: inclination {} against ±{along}",
            end.inclination_rad
        );
    }
}

/// Goal: the unbalance orbit at the disk is the closed form's ellipse. With no damping the
/// translation is Y = A_y cos Ωt, Z = A_z sin Ωt, A = m_u e Ω²/(2k − mΩ²) (k = k_yy, k_zz):
/// semi-axes |A_y|, |A_z|, forward where A_y A_z > 0 and backward between the two critical
/// speeds, where they have opposite signs. Tolerance `CLOSE` (shaft flexibility).
#[test]
fn anisotropic_unbalance_orbit_is_the_closed_form_ellipse_with_backward_whirl_between_criticals() {
    let r = anisotropic();
    let (m, _) = rigid_inertia(&r);
    let g = assemble_general(&r);
    let (wy, wz) = ((2.0 * KYY / m).sqrt(), (2.0 * KZZ / m).sqrt());
    let speeds = [0.5 * wy, 0.5 * (wy + wz), 1.5 * wz];
    let u = Unbalance {
        node: 2,
        moment: 1e-4,
        output_node: 2,
        output: "mid".into(),
    };
    let result = unbalance_general(&g, &u, &speeds, &[0.0], &mut |_| {}).expect("unbalance");
    let e = result.series[0].ellipse.as_ref().expect("ellipse");
    for (i, &w) in speeds.iter().enumerate() {
        let a = |k: f64| 1e-4 * w * w / (2.0 * k - m * w * w);
        let (ay, az) = (a(KYY), a(KZZ));
        let (major, minor) = (ay.abs().max(az.abs()), ay.abs().min(az.abs()));
        assert!(
            (e.major_m[i] - major).abs() <= FLEXIBLE * major,
            "{} vs {major}",
            e.major_m[i]
        );
        assert!(
            (e.minor_m[i] - minor).abs() <= FLEXIBLE * major,
            "{} vs {minor}",
            e.minor_m[i]
        );
        assert!((e.y_amplitude_m[i] - ay.abs()).abs() <= FLEXIBLE * major);
        assert!((e.z_amplitude_m[i] - az.abs()).abs() <= FLEXIBLE * major);
        let whirl = if ay * az > 0.0 { Whirl::Forward } else { Whirl::Backward };
        assert_eq!(e.whirl[i], whirl, "at {w} rad/s");
    }
    assert_eq!(e.whirl, vec![Whirl::Forward, Whirl::Backward, Whirl::Forward]);
}

/// Goal: the Campbell diagram finds the synchronous critical speeds of both translations
/// (Ω = ω_y and ω_z: their branches are flat) and of the backward tilt, whose crossing of Ω
/// solves (I_d² − I_p²)Ω⁴ − I_d(k₁ + k₂)Ω² + k₁k₂ = 0 (the tilt closed form at ω = Ω), and
/// reports that one as backward. Tolerance 1e-5 (shaft flexibility), 0…3000 rpm.
#[test]
fn anisotropic_campbell_has_forward_and_backward_critical_speeds() {
    let r = anisotropic();
    let (m, id) = rigid_inertia(&r);
    let g = assemble_general(&r);
    let speeds: Vec<f64> = (0..=30).map(|k| k as f64 * 100.0 * TAU / 60.0).collect();
    let result = campbell_general(&g, &speeds, 2, &[1.0], &mut |_| {}).expect("campbell");
    let (k1, k2) = (2.0 * KYY * HALF_SPAN.powi(2), 2.0 * KZZ * HALF_SPAN.powi(2));
    let (a, b, c) = (id * id - 0.04, -id * (k1 + k2), k1 * k2);
    let roots: Vec<f64> = [1.0, -1.0]
        .iter()
        .map(|s| (-b + s * (b * b - 4.0 * a * c).sqrt()) / (2.0 * a))
        .filter(|x| *x > 0.0)
        .map(f64::sqrt)
        .collect();
    assert_eq!(roots.len(), 1, "I_p > I_d: one tilt crossing, {roots:?}");
    let criticals: Vec<(f64, Whirl)> = result
        .critical_speeds
        .iter()
        .map(|c| (c.speed_rad_s, c.whirl))
        .collect();
    for (w, whirl) in [
        ((2.0 * KYY / m).sqrt(), None),
        ((2.0 * KZZ / m).sqrt(), None),
        (roots[0], Some(Whirl::Backward)),
    ] {
        let found = criticals.iter().find(|(s, _)| (s - w).abs() <= CLOSE * w);
        let (_, got) = found.unwrap_or_else(|| panic!("{w} rad/s not among {criticals:?}"));
        if let Some(whirl) = whirl {
            assert_eq!(*got, whirl);
        }
    }
}

/// Goal: skew cross-coupled stiffness (k_yz = q = −k_zy) destabilises forward whirl at the
/// closed-form threshold. In Z = Y + jZ the supports give m Z̈ + 2c Ż + 2(k − jq)Z = 0; λ = jω
/// needs mω² = 2k and cω = q: q* = c√(2k/m). The translation mode's Re λ changes sign there:
/// at 0.999 q* it decays, at 1.001 q* it grows, and it whirls forward. (c = 20 N·s/m; the tilt's
/// own threshold is higher.)
#[test]
fn skew_cross_coupling_destabilises_forward_whirl_at_the_closed_form_threshold() {
    let (k, c) = (1e4, 20.0);
    let (m, _) = rigid_inertia(&rigid(&format!("k: {k} N/m")));
    let threshold = c * (2.0 * k / m).sqrt();
    for (factor, stable) in [(0.999, true), (1.001, false)] {
        let q = factor * threshold;
        let r = rigid(&format!(
            "kyy: {k} N/m, kzz: {k} N/m, kyz: {q} N/m, kzy: {} N/m, c: {c} N*s/m",
            -q
        ));
        let g = assemble_general(&r);
        let result = modes_general(&g, 0.0, 0.0, 4).expect("modes");
        let translation = result
            .modes
            .iter()
            .filter(|x| x.whirl == Whirl::Forward)
            .min_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz))
            .expect("a forward mode");
        assert!(((translation.lambda.im - (2.0 * k / m).sqrt()) / translation.lambda.im).abs() < 1e-4);
        assert_eq!(
            translation.lambda.re < 0.0,
            stable,
            "q = {factor} q*: λ = {}",
            translation.lambda
        );
    }
}

/// The real second method: each node's (Y, Z, ψ_y, ψ_z) and each pedestal's (Y, Z), assembled
/// here from the isotropic matrices (M, C, G_f, K0, K_c of `assemble`, real and imaginary parts
/// of M q̈ + (C − jΩG_f) q̇ + (K0 + Ω²K_c) q) and the supports' real 2×2 K and C, written out
/// from the model's coefficients: M_r ẍ + C_r ẋ + K_r x = f with x = [all Y parts; all Z parts].
struct Real {
    m: Mat<f64>,
    c: Mat<f64>,
    k: Mat<f64>,
    /// Index of node k's Y translation (its Z translation is at + `half`).
    half: usize,
}

fn real_system(r: &Rotor, omega: f64) -> Real {
    let s = assemble(r);
    let n = s.len();
    let p = r.pedestals.len();
    let half = n + p;
    let size = 2 * half;
    let (mut m, mut c, mut k) = (Mat::zeros(size, size), Mat::zeros(size, size), Mat::zeros(size, size));
    for (i, j, v) in s.m.entries() {
        m[(i, j)] += v;
        m[(half + i, half + j)] += v;
    }
    for (i, j, v) in s.c.entries() {
        c[(i, j)] += v;
        c[(half + i, half + j)] += v;
    }
    for (i, j, v) in s.k0.entries() {
        k[(i, j)] += v;
        k[(half + i, half + j)] += v;
    }
    for (i, j, v) in s.kc.entries() {
        k[(i, j)] += omega * omega * v;
        k[(half + i, half + j)] += omega * omega * v;
    }
    // −jΩG_f (ẏ + jż): Y rows get +ΩG_f ż, Z rows −ΩG_f ẏ.
    for (i, j, v) in s.g.entries() {
        c[(i, half + j)] += omega * v;
        c[(half + i, j)] -= omega * v;
    }
    let mut link = |a: usize, b: Option<usize>, support: &Support| {
        let (kk, cc) = matrices(support, omega);
        let ends: Vec<(f64, usize)> = std::iter::once((1.0, a)).chain(b.map(|b| (-1.0, b))).collect();
        for &(si, i) in &ends {
            for &(sj, j) in &ends {
                for (row, col) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
                    let (ri, cj) = (i + row * half, j + col * half);
                    k[(ri, cj)] += si * sj * kk[row][col];
                    c[(ri, cj)] += si * sj * cc[row][col];
                }
            }
        }
    };
    for (q, ped) in r.pedestals.iter().enumerate() {
        link(n + q, None, &ped.support);
    }
    for b in &r.bearings {
        if rotor::elements::bearing::matrices(b).is_none() {
            link(
                2 * (b.node as usize - 1),
                b.on.as_ref().map(|x| n + x.index),
                &b.support,
            );
        }
    }
    for (q, ped) in r.pedestals.iter().enumerate() {
        m[(n + q, n + q)] += ped.mass_y;
        m[(half + n + q, half + n + q)] += ped.mass_z;
    }
    Real { m, c, k, half }
}

/// A support's real 2×2 K and C at Ω, from its coefficients directly.
fn matrices(support: &Support, omega: f64) -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
    match support {
        Support::Isotropic { k, c } => ([[*k, 0.0], [0.0, *k]], [[*c, 0.0], [0.0, *c]]),
        Support::General(x) => {
            let v = |c: &rotor::model::Coefficient| c.at(omega);
            (
                [[v(&x.kyy), v(&x.kyz)], [v(&x.kzy), v(&x.kzz)]],
                [[v(&x.cyy), v(&x.cyz)], [v(&x.czy), v(&x.czz)]],
            )
        }
    }
}

/// All eigenvalues of the real system by the scaled shift-inverted state matrix (as the
/// library's dense solver, but written here on the real form): μ of A⁻¹, λ = 1/μ.
fn real_eigenvalues(s: &Real) -> Vec<c64> {
    let n = s.m.nrows();
    let scale: Vec<f64> = (0..n).map(|i| 1.0 / s.m[(i, i)].sqrt()).collect();
    let sc = |x: &Mat<f64>| Mat::from_fn(n, n, |i, j| x[(i, j)] * scale[i] * scale[j]);
    let (m, c, k) = (sc(&s.m), sc(&s.c), sc(&s.k));
    let lu = k.partial_piv_lu();
    let (kc, km) = (lu.solve(&c), lu.solve(&m));
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => -kc[(i, j)],
        (true, false) => -km[(i, j - n)],
        (false, true) => f64::from(u8::from(i - n == j)),
        (false, false) => 0.0,
    });
    let mu = a.eigenvalues().expect("eigenvalues");
    mu.iter().map(|x| c64::new(1.0, 0.0) / x).collect()
}

fn pedestal_rotor() -> Rotor {
    let c = compile_repo("tests/fixtures/ok/pedestal_supported.rotor");
    c.model.expect("model").rotors.remove(0)
}

/// Goal: the general system's modes are the real 4-DOF-per-node system's eigenvalues. The
/// fixture's pedestal rotor (7 elements, a cross-coupled tabulated oil film, an anisotropic
/// pedestal) at 0 and 4500 rpm (between the table's knots): each of the 8 lowest modes within
/// 1e-9 relative of an eigenvalue of the real system.
#[test]
fn general_modes_are_the_real_systems_eigenvalues() {
    let r = pedestal_rotor();
    let g = assemble_general(&r);
    for rpm in [0.0, 4500.0] {
        let omega = rpm * TAU / 60.0;
        let real = real_eigenvalues(&real_system(&r, omega));
        let result = modes_general(&g, omega, 0.0, 8).expect("modes");
        assert_eq!(result.modes.len(), 8);
        for mode in &result.modes {
            let nearest = real
                .iter()
                .map(|l| (l - mode.lambda).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest <= 1e-9 * mode.lambda.norm(),
                "{rpm} rpm: λ = {} off by {nearest:e}",
                mode.lambda
            );
        }
    }
}

/// Goal: the general FRF is the real system's: at 4500 rpm, a unit force in Y, then in Z, at
/// the disk node 8 and the response at node 1 solved from (K_r − ω²M_r + jωC_r) x = f with the
/// real matrices: H_yy, H_zy, H_yz, H_zz agree to 1e-9 relative to the largest of them.
#[test]
fn general_frf_is_the_real_systems_receptance() {
    let r = pedestal_rotor();
    let g = assemble_general(&r);
    let omega = 4500.0 * TAU / 60.0;
    let freqs = [20.0, 150.0, 600.0, 2500.0];
    let result = frf_general(&g, omega, 0.0, (8, 1), &freqs, &mut |_| {}).expect("frf");
    let d = result.directions.as_ref().expect("directions");
    let real = real_system(&r, omega);
    let n = real.m.nrows();
    for (i, &w) in freqs.iter().enumerate() {
        let a = Mat::from_fn(n, n, |p, q| {
            c64::new(real.k[(p, q)] - w * w * real.m[(p, q)], w * real.c[(p, q)])
        });
        let lu = a.partial_piv_lu();
        let (input, output) = (2 * 7, 0);
        let solve = |at: usize| {
            let x = lu.solve(Mat::from_fn(n, 1, |p, _| c64::new(f64::from(u8::from(p == at)), 0.0)));
            (x[(output, 0)], x[(output + real.half, 0)])
        };
        let (hyy, hzy) = solve(input);
        let (hyz, hzz) = solve(input + real.half);
        let got = [
            c64::new(result.re[i], result.im[i]),
            c64::new(d.zy_re[i], d.zy_im[i]),
            c64::new(d.yz_re[i], d.yz_im[i]),
            c64::new(d.zz_re[i], d.zz_im[i]),
        ];
        let want = [hyy, hzy, hyz, hzz];
        let scale = want.iter().map(|h| h.norm()).fold(0.0, f64::max);
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).norm() <= 1e-9 * scale, "ω = {w}: {g} against {w}");
        }
    }
}

/// Goal: with tabulated coefficients the Campbell branches are, at every speed, eigenvalues of
/// the real system at that speed (1e-8 relative), and continuous: tracked on a grid twice as
/// fine, every branch passes through the same eigenvalue at the shared speeds (a branch that
/// jumped to a neighbour on one grid would differ there by the eigenvalues' spacing, > 1e-3;
/// 1e-8 relative, each continuation's accuracy as above). 0…6000 rpm in steps of 250 and 125 rpm (knots at 0, 3000, 6000 rpm and speeds
/// between them), 3 modes × 2.
#[test]
fn speed_dependent_campbell_follows_the_dense_eigenvalues() {
    let r = pedestal_rotor();
    let g = assemble_general(&r);
    assert!(g.speed_dependent);
    let grid = |step: f64, n: usize| -> Vec<f64> { (0..=n).map(|k| k as f64 * step * TAU / 60.0).collect() };
    let speeds = grid(250.0, 24);
    let result = campbell_general(&g, &speeds, 3, &[1.0], &mut |_| {}).expect("campbell");
    let lambda = |b: &rotor::analysis::campbell::Branch, i: usize| {
        let f = b.frequency_hz[i];
        c64::new(-b.log_dec[i] * f, TAU * f)
    };
    for (i, &omega) in speeds.iter().enumerate() {
        let real = real_eigenvalues(&real_system(&r, omega));
        for branch in &result.branches {
            let l = lambda(branch, i);
            let nearest = real.iter().map(|x| (x - l).norm()).fold(f64::INFINITY, f64::min);
            // 1e-8: the dense reference's own error on the highest tracked modes (~1e-9 to 4e-9,
            // as in src/analysis/campbell.rs's test against the dense solver).
            assert!(nearest <= 1e-8 * l.norm(), "speed {i}: {l}, {nearest:e}");
        }
    }
    let fine = campbell_general(&g, &grid(125.0, 48), 3, &[1.0], &mut |_| {}).expect("campbell");
    assert_eq!(fine.branches.len(), result.branches.len());
    for (b, (coarse, fine)) in result.branches.iter().zip(&fine.branches).enumerate() {
        for i in 0..speeds.len() {
            let (x, y) = (lambda(coarse, i), lambda(fine, 2 * i));
            assert!(
                (x - y).norm() <= 1e-8 * x.norm(),
                "branch {b} at speed {i}: {x} against {y}"
            );
        }
    }
}

/// Goal: on an isotropic rotor the general path gives the n-DOF path's results — the
/// directional receptance ½[H(ω) + conj H(−ω)] of `frf` and the same natural frequencies
/// (each mode of the n-DOF path once; at speed, forward and backward ones) — to 1e-9. The
/// pedestal fixture's isotropic rotor `iso`, at 3000 rpm.
#[test]
fn general_path_on_an_isotropic_rotor_reproduces_the_isotropic_results() {
    let c = compile_repo("tests/fixtures/ok/pedestal_supported.rotor");
    let model = c.model.expect("model");
    let r = &model.rotors[1];
    assert!(r.general_support().is_none());
    let (s, g) = (assemble(r), assemble_general(r));
    let omega = 3000.0 * TAU / 60.0;
    let freqs = [30.0, 400.0, 3000.0];
    let a = frf(&s, omega, 0.0, 1, 6, &freqs).expect("frf");
    let b = frf_general(&g, omega, 0.0, (1, 6), &freqs, &mut |_| {}).expect("frf");
    for i in 0..freqs.len() {
        let (x, y) = (c64::new(a.re[i], a.im[i]), c64::new(b.re[i], b.im[i]));
        assert!((x - y).norm() <= 1e-9 * x.norm(), "{x} against {y}");
    }
    let iso = modes(&s, omega, 0.0, 6).expect("modes");
    let gen = modes_general(&g, omega, 0.0, 6).expect("modes");
    assert_eq!((iso.modes.len(), gen.modes.len()), (6, 6));
    for (x, y) in iso.modes.iter().zip(&gen.modes) {
        assert!((x.frequency_hz - y.frequency_hz).abs() <= 1e-9 * x.frequency_hz);
    }
    // The isotropic supports' complex form: k_f = k, nothing else.
    let k = coefficients(&Support::Isotropic { k: 5.0, c: 1.0 }, 0.0);
    assert_eq!(
        k,
        [
            c64::new(5.0, 0.0),
            c64::new(0.0, 0.0),
            c64::new(1.0, 0.0),
            c64::new(0.0, 0.0)
        ]
    );
}

/// Friswell, Penny, Garvey & Lees, *Dynamics of Rotating Machines* (2010), Example 5.9.2: the
/// two-disk rotor of Example 5.9.1 (1.5 m, 50 mm steel shaft in six Timoshenko elements, E =
/// 211 GPa, G = 81.2 GPa, ρ = 7810 kg/m³; disks 70 mm thick, 280 and 350 mm across, bored to
/// the shaft, at 0.5 and 1.0 m) on bearings of 1 MN/m in one lateral direction and 0.8 MN/m in
/// the other, undamped.
fn friswell_5_9_2() -> Rotor {
    let c = compile(
        "material fsteel { E: 211 GPa, nu: 0.29926, rho: 7810 kg/m^3 }
        rotor f {
            node a at 0 m
            node d1 at 0.5 m
            node d2 at 1.0 m
            node b at 1.5 m
            shaft a -> d1 { diameter: 50 mm, material: fsteel, elements: 2 }
            shaft d1 -> d2 { diameter: 50 mm, material: fsteel, elements: 2 }
            shaft d2 -> b { diameter: 50 mm, material: fsteel, elements: 2 }
            disk one at d1 { inner_radius: 25 mm, outer_radius: 140 mm, thickness: 70 mm, material: fsteel }
            disk two at d2 { inner_radius: 25 mm, outer_radius: 175 mm, thickness: 70 mm, material: fsteel }
            bearing l at a { kyy: 1e6 N/m, kzz: 0.8e6 N/m }
            bearing r at b { kyy: 1e6 N/m, kzz: 0.8e6 N/m }
        }",
    );
    assert_clean(&c);
    c.model.expect("model").rotors.remove(0)
}

/// Goal: the published anisotropic example. Friswell et al.'s Example 5.9.2 natural
/// frequencies at 0 and 4000 rev/min, as ROSS reproduces them (petrobras/ross,
/// docs/examples/example_05_09_02.rst, `rotor592c.wn` in rad/s: 13.16, 13.79, 40.51, 43.66,
/// 108.1 and 114.1 Hz at rest). Tolerance 1e-8 relative:
/// ROSS prints 10 significant figures and the two agree to about 5e-10 (the same Timoshenko
/// elements, disks and bearings), so any error in the doubled system's assembly would show.
#[test]
fn friswell_example_5_9_2_anisotropic_bearings() {
    let r = friswell_5_9_2();
    let g = assemble_general(&r);
    for (rpm, want) in [
        (
            0.0,
            [
                82.65303734,
                86.65811435,
                254.52047828,
                274.31285391,
                679.48903239,
                716.78631221,
            ],
        ),
        (
            4000.0,
            [
                82.32547398,
                86.86369902,
                239.64228361,
                287.24958074,
                583.48782916,
                806.8872843,
            ],
        ),
    ] {
        let result = modes_general(&g, rpm * TAU / 60.0, 0.0, 6).expect("modes");
        let got: Vec<f64> = result.modes.iter().map(|x| x.frequency_hz * TAU).collect();
        for (x, w) in got.iter().zip(want) {
            assert!((x - w).abs() <= 1e-8 * w, "{rpm} rpm: {x} rad/s against ROSS's {w}");
        }
    }
}
