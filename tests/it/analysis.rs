//! Analyses against closed forms (a damped Jeffcott rotor) and against each other (FRF ↔ modes,
//! unbalance ↔ FRF, the ER friction's limits).

use std::f64::consts::{PI, TAU};

use faer::linalg::solvers::Solve;
use faer::{c64, Mat};
use rotor::analysis::frf::{frf, Receptance};
use rotor::analysis::modes::modes;
use rotor::analysis::unbalance::{friction_force, unbalance, Branch, Unbalance};
use rotor::assembly::{assemble, z_index, Frame, System};

use crate::common::{assert_clean, compile, compile_repo};

const E: f64 = 2.1e11;

/// A damped Jeffcott rotor: a 10 kg disk at the middle of a massless simply supported shaft
/// (L = 0.6 m, d = 20 mm, so k = 48EI/L³), a dashpot c = 200 N·s/m on the disk, rigid bearings.
/// The disk's tilt decouples by symmetry, so its translation is the SDOF m ẍ + c ẋ + k x = F.
fn jeffcott() -> (System, f64, f64, f64) {
    let c = compile(&format!(
        "material light {{ E: {E} Pa, nu: 0.3, rho: 1e-9 kg/m^3 }}
         rotor j {{
             node a at 0 m
             node m at 0.3 m
             node b at 0.6 m
             shaft a -> m {{ diameter: 20 mm, material: light, theory: euler_bernoulli }}
             shaft m -> b {{ diameter: 20 mm, material: light, theory: euler_bernoulli }}
             bearing l at a {{ k: 1e14 N/m }}
             bearing r at b {{ k: 1e14 N/m }}
             bearing dashpot at m {{ k: 0 N/m, c: 200 N*s/m }}
             disk d at m {{ mass: 10 kg, ip: 0.02 kg*m^2, id: 0.01 kg*m^2 }}
         }}"
    ));
    assert_clean(&c);
    let i = PI * 0.02f64.powi(4) / 64.0;
    let k = 48.0 * E * i / 0.6f64.powi(3);
    (assemble(&c.model.expect("model").rotors[0]), 10.0, k, 200.0)
}

fn assert_rel(got: f64, want: f64, tol: f64, what: &str) {
    let err = (got - want).abs() / want.abs().max(f64::MIN_POSITIVE);
    assert!(
        err <= tol,
        "{what}: got {got}, want {want} (relative error {err:.2e} > {tol:.0e})"
    );
}

/// Source: the damped SDOF (e.g. Inman, *Engineering Vibration*, §2.2): λ = −ζω_n ± jω_d with
/// ω_n = √(k/m), ζ = c/(2√(km)), log decrement δ = 2πζ/√(1 − ζ²), time constant 1/(ζω_n).
/// Goal: `modes`' frequency, damping ratio, log decrement and time constant; the bearings' 1e14 N/m
/// and the shaft's 1e-9 density leave a relative error ~1e-6.
#[test]
fn jeffcott_modes_match_the_damped_sdof() {
    let (s, m, k, c) = jeffcott();
    let wn = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let r = modes(&s, 0.0, 0.0, 1).expect("modes");
    let mode = &r.modes[0];
    assert_rel(mode.frequency_hz, wn / TAU, 1e-6, "natural frequency");
    assert_rel(mode.damping_ratio, zeta, 1e-5, "damping ratio");
    assert_rel(
        mode.log_dec.expect("oscillating"),
        TAU * zeta / (1.0 - zeta * zeta).sqrt(),
        1e-5,
        "log decrement",
    );
    assert_rel(
        mode.time_constant_s.expect("damped"),
        1.0 / (zeta * wn),
        1e-5,
        "time constant",
    );
}

/// Source: the SDOF receptance H(ω) = 1 / (k − mω² + jcω). Goal: the FRF solve, at rest, at
/// five frequencies around resonance; 1e-6.
#[test]
fn jeffcott_frf_is_the_sdof_receptance() {
    let (s, m, k, c) = jeffcott();
    let node = 2;
    let wn = (k / m).sqrt();
    let freqs: Vec<f64> = [0.3, 0.9, 1.0, 1.1, 3.0].iter().map(|f| f * wn).collect();
    let r = frf(&s, 0.0, 0.0, node, node, &freqs).expect("frf");
    for (i, &w) in freqs.iter().enumerate() {
        let h = c64::new(1.0, 0.0) / c64::new(k - m * w * w, c * w);
        let got = c64::new(r.re[i], r.im[i]);
        assert!(
            (got - h).norm() <= 1e-6 * h.norm(),
            "H at {w} rad/s: got {got}, want {h}"
        );
        assert_rel(r.magnitude_db[i], 20.0 * h.norm().log10(), 1e-6, "dB");
    }
}

/// Source: the Jeffcott rotor's unbalance response (e.g. Friswell et al. 2010, §3.4):
/// |U| = m_u e Ω² / √((k − mΩ²)² + (cΩ)²), phase −atan2(cΩ, k − mΩ²) (lag behind the unbalance),
/// for speeds below, at and above the critical √(k/m). 1e-6.
#[test]
fn jeffcott_unbalance_amplitude_and_phase() {
    let (s, m, k, c) = jeffcott();
    let wn = (k / m).sqrt();
    let speeds: Vec<f64> = [0.5, 1.0, 2.0].iter().map(|f| f * wn).collect();
    let u = Unbalance {
        node: 2,
        moment: 1e-4,
        output_node: 2,
        output: "disk".into(),
    };
    let r = unbalance(&s, &u, &speeds, &[0.0]).expect("unbalance");
    for (i, &w) in speeds.iter().enumerate() {
        let amp = 1e-4 * w * w / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt();
        assert_rel(r.series[0].amplitude_m[i], amp, 1e-6, "amplitude");
        let phase = -(c * w).atan2(k - m * w * w);
        assert!(
            (r.series[0].phase_rad[i] - phase).abs() < 1e-6,
            "phase at {w}: {} vs {phase}",
            r.series[0].phase_rad[i]
        );
        assert_eq!(r.series[0].branch[i], Branch::Linear);
    }
}

/// Source: the damped SDOF (Inman, *Engineering Vibration*, §2.3): |H| = 1/|k − mω² + jcω| peaks
/// at ω_n√(1 − 2ζ²) with |H| = 1/(2kζ√(1 − ζ²)); the unbalance response m_u e Ω²/|k − mΩ² + jcΩ|
/// peaks at ω_n/√(1 − 2ζ²) with (m_u e/m)/(2ζ√(1 − ζ²)) (Friswell et al. 2010, §3.4). Goal: the
/// refined peaks of `frf` and `unbalance` on the Jeffcott rotor, on grids coarse and offset
/// against the peak (steps of 2 % and 11 % of ω_n); 1e-6, the fixture's own accuracy.
#[test]
fn jeffcott_peaks_are_exact_whatever_the_grid() {
    let (s, m, k, c) = jeffcott();
    let wn = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let root = (1.0 - 2.0 * zeta * zeta).sqrt();
    let amplification = 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt());
    for step in [0.02, 0.11] {
        let grid: Vec<f64> = (0..)
            .map(|i| wn * (0.517 + i as f64 * step))
            .take_while(|w| *w < 1.6 * wn)
            .collect();
        let r = frf(&s, 0.0, 0.0, 2, 2, &grid).expect("frf");
        assert_eq!(r.peaks.len(), 1, "step {step}");
        let p = r.peaks[0];
        assert_rel(p.frequency_hz * TAU, wn * root, 1e-6, "FRF peak frequency");
        assert_rel(p.amplitude, amplification / k, 1e-6, "FRF peak |H|");
        // Q: the half-power points of the SDOF are ω² = ω_n²(1 − 2ζ² ∓ 2ζ√(1 − ζ²)).
        let half = |sign: f64| wn * (1.0 - 2.0 * zeta * zeta + sign * 2.0 * zeta * (1.0 - zeta * zeta).sqrt()).sqrt();
        let q = p.q_factor.expect("both half-power points in the sweep");
        assert_rel(q, wn * root / (half(1.0) - half(-1.0)), 1e-6, "FRF Q");
        let u = Unbalance {
            node: 2,
            moment: 1e-4,
            output_node: 2,
            output: "disk".into(),
        };
        let r = unbalance(&s, &u, &grid, &[0.0]).expect("unbalance");
        let p = r.series[0].peaks.first().copied().expect("a peak");
        assert_rel(p.speed_rpm * TAU / 60.0, wn / root, 1e-6, "unbalance peak speed");
        assert_rel(
            p.amplitude_m,
            1e-4 / m * amplification,
            1e-6,
            "unbalance peak amplitude",
        );
    }
}

/// Consistency: the linear unbalance response is the forward receptance at ω = Ω times the
/// unbalance force m_u e Ω² (the rotating-frame static solve against the fixed-frame FRF solve),
/// on the shipped rig at five speeds; 1e-9.
#[test]
fn unbalance_equals_receptance_times_force() {
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let s = assemble(&model.rotors[0]);
    let speeds = [500.0, 2000.0, 4500.0, 7500.0, 9000.0].map(|rpm: f64| rpm * TAU / 60.0);
    let u = Unbalance {
        node: 8,
        moment: 8e-6,
        output_node: 4,
        output: "gap".into(),
    };
    let r = unbalance(&s, &u, &speeds, &[0.0]).expect("unbalance");
    for (i, &w) in speeds.iter().enumerate() {
        let h = Receptance::new(&s, w, 8, 4).at(w).expect("receptance");
        assert_rel(r.series[0].amplitude_m[i], h.norm() * 8e-6 * w * w, 1e-9, "amplitude");
    }
}

/// Consistency: the rig's FRF at rest peaks at its modal frequencies (within the 0.5 Hz grid).
#[test]
fn frf_peaks_at_the_modal_frequencies() {
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let s = assemble(&model.rotors[0]);
    let freqs: Vec<f64> = (2..=800).map(|i| i as f64 * 0.5 * TAU).collect();
    let r = frf(&s, 0.0, 0.0, 5, 4, &freqs).expect("frf");
    let m = modes(&s, 0.0, 0.0, 3).expect("modes");
    for mode in &m.modes {
        let f = mode.damped_frequency_hz;
        let (i, _) = r
            .frequencies_hz
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - f).abs().total_cmp(&(b.1 - f).abs()))
            .expect("grid");
        let local_max = r.magnitude_m_per_n[i - 1..=i + 1].iter().copied().fold(0.0, f64::max);
        assert!(
            local_max >= r.magnitude_m_per_n[i - 2] && local_max >= r.magnitude_m_per_n[i + 2],
            "no FRF peak at {f} Hz"
        );
    }
}

/// Second method: on the rig at rest, each refined FRF peak (0.5 Hz grid, as `fig11`) lies at a
/// mode's damped frequency and its Q equals 1/(2ζ) of that mode from `modes` (exact for an
/// isolated light mode; the rig's four are ζ ≤ 0.011 and apart). Frequencies to 0.1 %, Q to 1 %.
#[test]
fn frf_peak_q_is_the_modal_damping() {
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let s = assemble(&model.rotors[0]);
    let freqs: Vec<f64> = (2..=1000).map(|i| i as f64 * 0.5 * TAU).collect();
    let r = frf(&s, 0.0, 0.0, 5, 4, &freqs).expect("frf");
    let m = modes(&s, 0.0, 0.0, 8).expect("modes");
    assert_eq!(r.peaks.len(), 4, "{:?}", r.peaks);
    for p in &r.peaks {
        let mode = m
            .modes
            .iter()
            .min_by(|a, b| {
                (a.damped_frequency_hz - p.frequency_hz)
                    .abs()
                    .total_cmp(&(b.damped_frequency_hz - p.frequency_hz).abs())
            })
            .expect("modes");
        assert_rel(p.frequency_hz, mode.damped_frequency_hz, 1e-3, "peak frequency");
        let q = p.q_factor.expect("both half-power points in the sweep");
        assert_rel(q, 1.0 / (2.0 * mode.damping_ratio), 1e-2, "Q against 1/(2ζ)");
    }
}

/// The rotating-frame dynamic stiffness A(Ω) = K0 + jΩK1 + Ω²K2 of the rig at `omega`.
fn dynamic_stiffness(s: &System, omega: f64) -> Mat<c64> {
    s.in_frame(Frame::Rotating).at_speed(omega).1
}

/// The ER friction's limits on the rig (theory-notes.md): as F_ER → 0 the response tends to the
/// linear one; as F_ER → ∞ to the response with the damper node held still (the damper as a
/// rigid support). Tolerances 1e-6 and 1e-9.
#[test]
fn er_unbalance_limits() {
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let s = assemble(&model.rotors[0]);
    let speeds = [1000.0, 2825.0, 4500.0, 7500.0].map(|rpm: f64| rpm * TAU / 60.0);
    let u = Unbalance {
        node: 8,
        moment: 8e-6,
        output_node: 4,
        output: "gap".into(),
    };
    // 1e-9 V gives F_ER ~ 1e-12 N; 1e9 V gives ~1e18 N.
    let r = unbalance(&s, &u, &speeds, &[0.0, 1e-9, 1e9]).expect("unbalance");
    for i in 0..speeds.len() {
        assert_rel(r.series[1].amplitude_m[i], r.series[0].amplitude_m[i], 1e-6, "F_ER → 0");
        assert_eq!(r.series[2].branch[i], Branch::Stick);
    }
    let d = z_index(2);
    for (i, &w) in speeds.iter().enumerate() {
        let a = dynamic_stiffness(&s, w);
        let keep: Vec<usize> = (0..a.nrows()).filter(|&k| k != d).collect();
        let reduced = Mat::from_fn(keep.len(), keep.len(), |p, q| a[(keep[p], keep[q])]);
        let q = Mat::from_fn(keep.len(), 1, |p, _| {
            c64::new(if keep[p] == z_index(8) { 8e-6 * w * w } else { 0.0 }, 0.0)
        });
        let held = reduced.partial_piv_lu().solve(&q);
        let out = keep.iter().position(|&k| k == z_index(4)).expect("sensor");
        assert_rel(r.series[2].amplitude_m[i], held[(out, 0)].norm(), 1e-9, "F_ER → ∞");
    }
}

/// The friction never adds energy: on the slip branch the force opposes the damper's velocity
/// jΩu_d, so its power Re(f · conj(jΩ u_d)) ≤ 0, and the slip solution is self-consistent,
/// u_d = u₀ + f h with f = −F j u_d/|u_d|; on the stick branch u_d = 0 and |f| ≤ F. Over a grid
/// of u₀ and h (h in all four quadrants) and forces, away from the stick–slip boundary itself
/// (where u_d → 0 and its direction is round-off).
#[test]
fn friction_is_passive_and_consistent() {
    for &(ur, ui) in &[(1e-4, 0.0), (-3e-5, 2e-5), (0.0, -5e-5)] {
        for k in 0..8 {
            let phase = k as f64 * TAU / 8.0 + 0.1;
            let h = c64::new(phase.cos(), phase.sin()) * 2.1e-6;
            for limit in [0.5, 5.0, 50.0, 500.0] {
                let u0 = c64::new(ur, ui);
                let (f, branch) = friction_force(u0, h, limit);
                let ud = u0 + f * h;
                match branch {
                    Branch::Stick => assert!(ud.norm() < 1e-15 && f.norm() <= limit * (1.0 + 1e-12)),
                    _ => {
                        let expected = -c64::new(0.0, limit) * ud / ud.norm();
                        assert!((f - expected).norm() < 1e-9 * limit, "slip force inconsistent");
                        let power = (f * (c64::new(0.0, 1.0) * ud).conj()).re;
                        assert!(power <= 1e-18, "friction adds energy: {power}");
                    }
                }
            }
        }
    }
}

/// An unsupported rotor (a free–free shaft, which `rotor check` warns about) has rigid-body modes
/// (translation and tilt) at λ = 0, where the stiffness is singular: `modes` says so, naming both
/// motions, rather than printing round-off as frequencies and damping. The free–free physics is
/// reached through soft supports: with k = 1 N/m at both ends (1e-9 of a shaft element's
/// stiffness) the two lowest modes are the suspension's, translation √(2k/m) and tilt
/// √(2k(L/2)²/(mL²/12)) (rigid body on two springs; the section's rotary inertia and the elastic
/// coupling move them by < 1e-3), and the third is the first free–free elastic mode,
/// (βL)² √(EI/(ρAL⁴)), βL = 4.73004 (Blevins 1979), ≤ 0.1 %.
#[test]
fn unsupported_rotor_is_an_error_and_soft_supports_give_the_free_free_modes() {
    let shaft = "material s { E: 2.1e11 Pa, nu: 0.3, rho: 7850 kg/m^3 }
         rotor free { node a at 0 m node b at 1 m
                      shaft a -> b { diameter: 20 mm, material: s, elements: 40, theory: euler_bernoulli }";
    let c = compile(&format!("{shaft} }}"));
    assert!(c
        .diagnostics
        .iter()
        .any(|d| d.code.as_str() == "rotor::topology::unsupported"));
    let s = assemble(&c.model.expect("model").rotors[0]);
    let message = modes(&s, 0.0, 0.0, 3).expect_err("unsupported").to_string();
    assert!(
        message.contains("lateral translation and tilt") && message.contains("add a bearing"),
        "{message}"
    );
    let soft = compile(&format!(
        "{shaft} bearing l at a {{ k: 1 N/m }} bearing r at b {{ k: 1 N/m }} }}"
    ));
    let r = modes(&assemble(&soft.model.expect("model").rotors[0]), 0.0, 0.0, 3).expect("modes");
    let (a, i) = (PI * 0.02f64.powi(2) / 4.0, PI * 0.02f64.powi(4) / 64.0);
    let mass = 7850.0 * a;
    assert_rel(
        r.modes[0].frequency_hz,
        (2.0 / mass).sqrt() / TAU,
        1e-3,
        "translation on the supports",
    );
    assert_rel(
        r.modes[1].frequency_hz,
        (2.0 * 0.25 / (mass / 12.0)).sqrt() / TAU,
        1e-3,
        "tilt on the supports",
    );
    let want = 4.73004074f64.powi(2) * (2.1e11 * i / (7850.0 * a)).sqrt() / TAU;
    assert_rel(r.modes[2].frequency_hz, want, 1e-3, "first elastic mode");
}

/// Source: an undamped gyroscopic system M q̈ + jΩG q̇ + K q = 0 (M, K real symmetric positive
/// definite, G real symmetric — the complex coordinates make jΩG the skew part) has purely
/// imaginary eigenvalues (Friswell et al. 2010, §3.5: a conservative system neither grows nor
/// decays). Goal: `modes` reports such modes as undamped — ζ = 0, log. decrement 0, no time
/// constant (`null` in JSON) — within its stated tolerance `UNDAMPED` = 1e-10 of |λ|, not as
/// round-off (a ζ of ±1e-7 and a τ of 1e11 s). An overhung disk rotor
/// on two undamped bearings, 20 elements, 8 modes at rest and at 6000 rpm; the computed
/// |Re λ|/|λ| is printed.
#[test]
fn undamped_modes_have_no_damping_and_no_time_constant() {
    let c = compile(
        "use std::materials::steel
         rotor bare { node a at 0 mm  node b at 400 mm  node d at 550 mm
                      shaft a -> b { diameter: 30 mm, material: steel, elements: 16 }
                      shaft b -> d { diameter: 30 mm, material: steel, elements: 4 }
                      disk w at d { inner_radius: 15 mm, outer_radius: 120 mm, thickness: 30 mm, material: steel }
                      bearing l at a { k: 2e7 N/m }
                      bearing r at b { k: 5e7 N/m } }",
    );
    assert_clean(&c);
    let s = assemble(&c.model.expect("model").rotors[0]);
    for rpm in [0.0, 6000.0] {
        let r = modes(&s, rpm * TAU / 60.0, 0.0, 8).expect("modes");
        assert_eq!(r.modes.len(), 8);
        let worst = r
            .modes
            .iter()
            .map(|m| m.lambda.re.abs() / m.lambda.norm())
            .fold(0.0, f64::max);
        eprintln!("{rpm} rpm: largest |Re λ|/|λ| = {worst:.1e}");
        for m in &r.modes {
            assert_eq!(m.damping_ratio, 0.0, "{rpm} rpm, {} Hz", m.frequency_hz);
            assert_eq!(m.log_dec, Some(0.0), "{rpm} rpm, {} Hz", m.frequency_hz);
            assert_eq!(m.time_constant_s, None, "{rpm} rpm, {} Hz", m.frequency_hz);
        }
    }
}

/// The coarse-mesh rule (`analysis::mesh`, docs/theory.md "Mesh rule") against the closed form
/// of a pinned–pinned uniform beam, f_k = (kπ/L)² √(EI/ρA) / 2π (Euler–Bernoulli; e.g.
/// Timoshenko & Young, *Vibration Problems in Engineering*, §5.3): 2 elements per half-wave
/// (n = 2k) keep every mode within 1 % (measured 0.395 %), 1.25 per half-wave (n = 5, k = 4) do
/// not (2.30 %), and the rule asks exactly n = 2k for the exact k-th frequency. Timoshenko
/// elements (L/d = 50) stay within 1 % at 2 per half-wave while the half-wave is ≥ 6 diameters.
#[test]
fn mesh_rule_against_the_pinned_beam() {
    use rotor::analysis::mesh::{half_wave, needed, ACCURACY};
    let (e, rho, d, l): (f64, f64, f64, f64) = (2.06e11, 7800.0, 0.02, 1.0);
    let (i, a) = (PI * d.powi(4) / 64.0, PI * d * d / 4.0);
    let exact = |k: f64| (k * PI / l).powi(2) * (e * i / (rho * a)).sqrt() / TAU;
    // `count` at most the modes the mesh has (n elements, pinned: about n per plane).
    let beam = |n: usize, theory: &str, count: usize| {
        let c = compile(&format!(
            "use std::materials::steel
             rotor b {{
                 node a at 0 m
                 node z at 1 m
                 shaft a -> z {{ diameter: 20 mm, material: steel, elements: {n}, theory: {theory} }}
                 bearing l at a {{ k: 1e13 N/m }}
                 bearing r at z {{ k: 1e13 N/m }}
             }}"
        ));
        assert_clean(&c);
        let m = modes(&assemble(&c.model.expect("model").rotors[0]), 0.0, 0.0, count).expect("modes");
        m.modes.iter().map(|m| m.frequency_hz).collect::<Vec<f64>>()
    };
    for k in 1..=4usize {
        let f = beam(2 * k, "euler_bernoulli", k);
        let err = f[k - 1] / exact(k as f64) - 1.0;
        assert!(err > 0.0 && err < ACCURACY, "k = {k}, n = {}: error {err}", 2 * k);
        // The rule, given the exact frequency, asks for 2k elements.
        assert_eq!(
            needed(l, half_wave(TAU * exact(k as f64), d, 0.0, e, rho)),
            2 * k as u32
        );
    }
    let err = beam(5, "euler_bernoulli", 4)[3] / exact(4.0) - 1.0;
    assert!(err > 2.0 * ACCURACY, "1.25 elements per half-wave: error {err}");
    // Timoshenko: half-waves of 1000/k mm ≥ 6 diameters up to k = 8; its own converged limit
    // (240 elements) is the reference, as its closed form differs from Euler–Bernoulli's.
    let fine = beam(240, "timoshenko", 8);
    let f = beam(16, "timoshenko", 8);
    for k in 1..=8 {
        let err = f[k - 1] / fine[k - 1] - 1.0;
        assert!(err < ACCURACY, "Timoshenko k = {k}, 16 elements: error {err}");
    }
}
