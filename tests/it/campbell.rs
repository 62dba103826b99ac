//! Campbell diagram and critical speeds (`src/analysis/campbell.rs`, `src/analysis/critical.rs`)
//! against closed forms and against each other. Each test names its source, goal, sketch and
//! tolerance. Printed values: `cargo test --test it campbell -- --nocapture`.
//! Beams: steel-like E = 2.1e11 Pa, ν = 0.3, ρ = 7850 kg/m³, solid round section.

use std::f64::consts::{PI, TAU};
use std::sync::OnceLock;
use std::time::Instant;

use faer::c64;
use faer::Mat;
use rotor::analysis::campbell::{campbell, CampbellResult, CriticalSpeed, Whirl};
use rotor::analysis::critical::forward_synchronous;
use rotor::assembly::{assemble, Frame, FrameMatrices, Matrix, System};
use rotor::numerics::eigen::{self, EigenError, FreeMotion};

use crate::common::{assert_clean, compile, compile_repo};

const E: f64 = 2.1e11;
const NU: f64 = 0.3;
const RHO: f64 = 7850.0;
const RPM: f64 = TAU / 60.0;

fn system(text: &str) -> System {
    let c = compile(text);
    assert_clean(&c);
    assemble(&c.model.expect("model").rotors[0])
}

fn repo_system(path: &str, rotor: &str) -> System {
    let c = compile_repo(path);
    assert_clean(&c);
    assemble(c.model.expect("model").rotor(rotor).expect("rotor"))
}

fn restrict(m: &Matrix, keep: &[usize]) -> Matrix {
    Matrix::from_dense(&Mat::from_fn(keep.len(), keep.len(), |i, j| m[(keep[i], keep[j])]))
}

/// The system with only the DOFs in `keep` (the others held at zero: pinned supports).
fn restrict_system(s: &System, keep: &[usize]) -> System {
    System {
        dofs: keep.iter().map(|&i| s.dofs[i].clone()).collect(),
        m: restrict(&s.m, keep),
        c: restrict(&s.c, keep),
        g: restrict(&s.g, keep),
        k0: restrict(&s.k0, keep),
        kc: restrict(&s.kc, keep),
        coulomb: Vec::new(),
    }
}

fn section(d: f64) -> (f64, f64) {
    (PI * d * d / 4.0, PI * d.powi(4) / 64.0)
}

fn rel(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs()
}

fn assert_rel(got: f64, want: f64, tol: f64, what: &str) {
    let err = rel(got, want);
    assert!(
        err <= tol,
        "{what}: got {got}, want {want} (relative error {err:.2e} > {tol:.0e})"
    );
}

/// `n` speeds from `from` to `to` [rad/s].
fn speeds(from: f64, to: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| from + (to - from) * k as f64 / (n - 1) as f64).collect()
}

/// The crossings of `result` with harmonic `h` and whirl `w`, ascending [rad/s].
fn crossings(result: &CampbellResult, h: f64, w: Whirl) -> Vec<f64> {
    result
        .critical_speeds
        .iter()
        .filter(|c| c.harmonic == h && c.whirl == w)
        .map(|c| c.speed_rad_s)
        .collect()
}

// ── The Jeffcott rotor with a tilting disk ─────────────────────────────────────────────────────

/// Shaft L = 0.6 m, d = 20 mm, massless (ρ = 1e-9 kg/m³), Euler–Bernoulli, one element per half
/// (Hermite cubics are exact for point loads); a rigid body at mid-span, m = 10 kg, I_d = 2,
/// I_p = 1.5 kg·m² (I_d > I_p: the tilt has a forward synchronous critical); undamped bearings
/// k_b = 1e9 N/m at both ends (Z only: pinned).
const JEFFCOTT: &str = "
material light { E: 2.1e11 Pa, nu: 0.3, rho: 1e-9 kg/m^3 }
rotor jeffcott {
    node a at 0 m
    node m at 0.3 m
    node b at 0.6 m
    shaft a -> m { diameter: 20 mm, material: light, elements: 1, theory: euler_bernoulli }
    shaft m -> b { diameter: 20 mm, material: light, elements: 1, theory: euler_bernoulli }
    disk w at m { mass: 10 kg, id: 2 kg*m^2, ip: 1.5 kg*m^2 }
    bearing l at a { k: 1e9 N/m }
    bearing r at b { k: 1e9 N/m }
}";

/// Closed forms of the Jeffcott rotor above. By symmetry the disk's translation and tilt
/// decouple. Translation: a central load P deflects the pinned shaft by PL³/(48EI) and the two
/// bearings by P/(2k_b) (rigid translation), so k = (L³/(48EI) + 1/(2k_b))⁻¹. Tilt: a central
/// couple turns the pinned shaft by ML/(12EI) (Timoshenko & Gere) and the bearings, loaded by
/// ±M/L, add 2M/(L²k_b), so k_r = (L/(12EI) + 2/(L²k_b))⁻¹; then I_d ψ̈ − jΩI_p ψ̇ + k_r ψ = 0.
struct Jeffcott {
    m: f64,
    id: f64,
    ip: f64,
    k: f64,
    kr: f64,
}

fn jeffcott() -> Jeffcott {
    let (l, kb) = (0.6f64, 1e9);
    let (_, i) = section(0.02);
    Jeffcott {
        m: 10.0,
        id: 2.0,
        ip: 1.5,
        k: 1.0 / (l.powi(3) / (48.0 * E * i) + 1.0 / (2.0 * kb)),
        kr: 1.0 / (l / (12.0 * E * i) + 2.0 / (l * l * kb)),
    }
}

impl Jeffcott {
    /// Translational whirl √(k/m), both senses, independent of Ω [rad/s].
    fn translation(&self) -> f64 {
        (self.k / self.m).sqrt()
    }

    /// Tilt whirl frequencies at Ω: I_d ω² − I_p Ω ω − k_r = 0 (forward ω > 0, backward ω < 0).
    fn tilt(&self, omega: f64) -> (f64, f64) {
        let root = (self.ip * self.ip * omega * omega + 4.0 * self.id * self.kr).sqrt();
        (
            (self.ip * omega + root) / (2.0 * self.id),
            (self.ip * omega - root) / (2.0 * self.id),
        )
    }
}

/// Source: the Jeffcott (Laval) rotor, ω = √(k/m) with k = 48EI/L³ for a simply supported shaft
/// (Friswell et al. 2010, §3.3; bearing compliance in series, exact for the massless shaft), and
/// the rigid-disk tilt with ω = Ω in I_d ω² − I_pΩω − k_r = 0: forward Ω = √(k_r/(I_d − I_p)),
/// backward (ω = −Ω) Ω = √(k_r/(I_d + I_p)) (Friswell et al. 2010, §3.6).
/// Goal: `forward_synchronous` and the Campbell 1× crossings give the closed forms; the massless
/// shaft (1e-9 of the disk's mass) and one Hermite element per half make the model exact, so the
/// tolerance is 1e-6 for both (the Campbell refinement stops at 1e-10; undamped, so no damping
/// shift).
/// ```text
///  △══════════════◼══════════════△     k_b = 1e9 N/m, L = 0.6 m, d = 20 mm, m = 10 kg
/// ```
#[test]
fn jeffcott_critical_speeds() {
    let s = system(JEFFCOTT);
    let j = jeffcott();
    let (translation, tilt_forward) = (j.translation(), (j.kr / (j.id - j.ip)).sqrt());
    let tilt_backward = (j.kr / (j.id + j.ip)).sqrt();
    let direct = forward_synchronous(&s, 4).expect("critical speeds");
    eprintln!(
        "Jeffcott forward synchronous {direct:?} rad/s; closed form {translation} (translation), {tilt_forward} (tilt)"
    );
    assert_rel(direct[0], translation, 1e-6, "forward_synchronous, translation");
    assert_rel(direct[1], tilt_forward, 1e-6, "forward_synchronous, tilt");
    // The remaining μ > 0 are the massless shaft's own slope modes, far above.
    assert!(direct.len() < 3 || direct[2] > 100.0 * tilt_forward, "{direct:?}");

    let result = campbell(&s.in_frame(Frame::Fixed), &speeds(0.0, 400.0, 101), 2, &[1.0]).expect("campbell");
    let forward = crossings(&result, 1.0, Whirl::Forward);
    let backward = crossings(&result, 1.0, Whirl::Backward);
    eprintln!("Jeffcott Campbell 1x crossings: forward {forward:?}, backward {backward:?} rad/s");
    assert_eq!(forward.len(), 2, "{forward:?}");
    assert_rel(forward[0], translation, 1e-6, "Campbell forward, translation");
    assert_rel(forward[1], tilt_forward, 1e-6, "Campbell forward, tilt");
    assert_eq!(backward.len(), 2, "{backward:?}");
    assert_rel(backward[0], tilt_backward, 1e-6, "Campbell backward, tilt");
    assert_rel(backward[1], translation, 1e-6, "Campbell backward, translation");
}

/// Source: the closed forms of `jeffcott_critical_speeds` at every speed: translation √(k/m) flat
/// in Ω, tilt forward (I_pΩ + √(I_p²Ω² + 4I_d k_r))/(2I_d) rising from 128 to 347 rad/s over
/// Ω = 0…400 rad/s, so it crosses the translational line (191 rad/s) at
/// Ω = (I_d ω² − k_r)/(I_p ω) ≈ 140 rad/s; in |Im λ| it meets the backward translation there too.
/// Goal: tracking by shape keeps each line itself through the crossing (the shapes are
/// orthogonal, the forward and backward translations have the same shape and are told apart by
/// the sign of Im λ), where tracking by sorted index swaps them. Tolerances: each branch equals
/// its closed form at every one of the 101 speeds to 1e-6; the largest step |Δf| of a branch is
/// at most 1.01 × that of its closed form (a swap would jump by the line spacing, printed).
/// ```text
///  f │ tilt F ╱            sorted index 0:  tilt F below 140 rad/s, translation F above
///    │──────╳────── transl. F and B
///    │ ╱   ╲___ tilt B
///    └────────────── Ω
/// ```
#[test]
fn tracking_follows_lines_through_a_crossing() {
    let s = system(JEFFCOTT);
    let j = jeffcott();
    let w = speeds(0.0, 400.0, 101);
    let result = campbell(&s.in_frame(Frame::Fixed), &w, 2, &[]).expect("campbell");
    let whirls: Vec<Whirl> = result.branches.iter().map(|b| b.whirl).collect();
    assert_eq!(
        whirls,
        [Whirl::Forward, Whirl::Backward, Whirl::Forward, Whirl::Backward]
    );
    // At rest: tilt (128 rad/s) below translation (191 rad/s).
    let closed: [Box<dyn Fn(f64) -> f64 + '_>; 4] = [
        Box::new(|o| j.tilt(o).0),
        Box::new(|o| -j.tilt(o).1),
        Box::new(|_| j.translation()),
        Box::new(|_| j.translation()),
    ];
    let names = [
        "tilt forward",
        "tilt backward",
        "translation forward",
        "translation backward",
    ];
    for (b, branch) in result.branches.iter().enumerate() {
        let mut step = 0.0f64;
        let mut step_closed = 0.0f64;
        for (k, &o) in w.iter().enumerate() {
            let want = closed[b](o) / TAU;
            assert_rel(
                branch.frequency_hz[k],
                want,
                1e-6,
                &format!("{} at {o} rad/s", names[b]),
            );
            if k > 0 {
                step = step.max((branch.frequency_hz[k] - branch.frequency_hz[k - 1]).abs());
                step_closed = step_closed.max(((closed[b](o) - closed[b](w[k - 1])) / TAU).abs());
            }
        }
        eprintln!(
            "{}: largest |Δf| {step:.4} Hz (closed form {step_closed:.4} Hz)",
            names[b]
        );
        assert!(step <= 1.01 * step_closed + 1e-9, "{} jumps by {step} Hz", names[b]);
    }
    let spacing = |k: usize| (result.branches[0].frequency_hz[k] - result.branches[2].frequency_hz[k]).abs();
    eprintln!(
        "spacing of the forward lines: {:.2} Hz at rest, {:.2} Hz at 400 rad/s",
        spacing(0),
        spacing(w.len() - 1)
    );
    // Sorted-index tracking would swap: the forward eigenvalues sorted by frequency put the tilt
    // first at rest and the translation first at 400 rad/s.
    let last = w.len() - 1;
    let (tilt, trans) = (&result.branches[0].frequency_hz, &result.branches[2].frequency_hz);
    assert!(tilt[0] < trans[0] && tilt[last] > trans[last], "the lines must cross");
}

// ── The spinning Rayleigh shaft ────────────────────────────────────────────────────────────────

/// Source: the spinning simply supported Rayleigh beam (tests/it/elements.rs): w = sin(αx)e^{jωt},
/// α = nπ/L, (ρA + ρIα²)ω² − 2ρIα²Ωω − EIα⁴ = 0 (Genta 2005, §5.4). With ω = Ω (forward
/// synchronous): Ω² = EIα⁴/(ρA − ρIα²); with ω = −Ω (backward): Ω² = EIα⁴/(ρA + 3ρIα²).
/// Goal: the shaft's distributed gyroscopic and rotary-inertia terms in `forward_synchronous` and
/// in the Campbell crossings; 40 elements (FE errors ~1e-7 and ~1e-6, printed), modes 1 and 2,
/// ≤ 0.1 %.
/// ```text
///  △════════════════════════════△     L = 0.5 m, d = 50 mm, pinned (Z = 0) at both ends
/// ```
#[test]
fn spinning_rayleigh_shaft_critical_speeds() {
    let (l, d, n) = (0.5f64, 0.05, 40usize);
    let (a, i) = section(d);
    let s = system(&format!(
        "material s {{ E: {E} Pa, nu: {NU}, rho: {RHO} kg/m^3 }}
         rotor r {{
             node a at 0 m
             node b at {l} m
             shaft a -> b {{ diameter: {d} m, material: s, elements: {n}, theory: rayleigh }}
         }}"
    ));
    let keep: Vec<usize> = (0..s.len()).filter(|&k| k != 0 && k != 2 * n).collect();
    let pinned = restrict_system(&s, &keep);
    let closed = |mode: usize, backward: bool| {
        let alpha = mode as f64 * PI / l;
        let ri = RHO * i * alpha * alpha;
        let denominator = if backward { RHO * a + 3.0 * ri } else { RHO * a - ri };
        (E * i * alpha.powi(4) / denominator).sqrt()
    };
    let direct = forward_synchronous(&pinned, 2).expect("critical speeds");
    let result = campbell(&pinned.in_frame(Frame::Fixed), &speeds(0.0, 12_000.0, 61), 2, &[1.0]).expect("campbell");
    let forward = crossings(&result, 1.0, Whirl::Forward);
    let backward = crossings(&result, 1.0, Whirl::Backward);
    eprintln!(
        "Rayleigh shaft: forward_synchronous {direct:?}, Campbell forward {forward:?}, backward {backward:?} rad/s"
    );
    assert_eq!((direct.len(), forward.len(), backward.len()), (2, 2, 2));
    for mode in 1..=2 {
        let (f, b) = (closed(mode, false), closed(mode, true));
        eprintln!(
            "  mode {mode}: closed form forward {f:.3}, backward {b:.3} rad/s; relative errors {:.1e} (direct), {:.1e} (Campbell forward), {:.1e} (Campbell backward)",
            rel(direct[mode - 1], f),
            rel(forward[mode - 1], f),
            rel(backward[mode - 1], b)
        );
        assert_rel(direct[mode - 1], f, 1e-3, &format!("forward_synchronous mode {mode}"));
        assert_rel(forward[mode - 1], f, 1e-3, &format!("Campbell forward mode {mode}"));
        assert_rel(backward[mode - 1], b, 1e-3, &format!("Campbell backward mode {mode}"));
    }
}

// ── The test rig ───────────────────────────────────────────────────────────────────────────────

/// A Campbell diagram of a shipped rotor, 6 modes, the 1× line, with its wall time.
struct Study {
    system: System,
    result: CampbellResult,
    seconds: f64,
}

/// `n` speeds from 0 to `top_rpm`.
fn study(path: &str, rotor: &str, top_rpm: f64, n: usize) -> Study {
    let system = repo_system(path, rotor);
    let fixed = system.in_frame(Frame::Fixed);
    let start = Instant::now();
    let result = campbell(&fixed, &speeds(0.0, top_rpm * RPM, n), 6, &[1.0]).expect("campbell");
    let seconds = start.elapsed().as_secs_f64();
    Study {
        system,
        result,
        seconds,
    }
}

/// The rig, 0–10,000 rpm in steps of 100 rpm (the paper's Fig. 8, the study `fig8`); computed
/// once.
fn rig() -> &'static Study {
    static RIG: OnceLock<Study> = OnceLock::new();
    RIG.get_or_init(|| study("models/test_rig.rotor", "test_rig", 10_000.0, 101))
}

/// ζ from the logarithmic decrement, δ/√(4π² + δ²).
fn zeta(log_dec: f64) -> f64 {
    log_dec / (4.0 * PI * PI + log_dec * log_dec).sqrt()
}

/// `values` (one per speed) interpolated linearly at `speed`.
fn interpolate(speeds: &[f64], values: &[f64], speed: f64) -> f64 {
    let k = speeds.partition_point(|&w| w <= speed).clamp(1, speeds.len() - 1);
    let t = (speed - speeds[k - 1]) / (speeds[k] - speeds[k - 1]);
    values[k - 1] + t * (values[k] - values[k - 1])
}

/// The forward synchronous critical speeds within the study's range from `forward_synchronous`
/// and from the Campbell crossings, paired and printed. Asserts (see the test below): the same
/// number; agreement within ζ_max², ζ_max the largest damping ratio of any branch over the range;
/// and, with the damping removed (C = 0), agreement within 1e-8 on a short sweep ±5 % around each
/// one (3 speeds, refined). Returns the direct ones.
fn compare(name: &str, s: &Study) -> Vec<f64> {
    let speeds = &s.result.speeds_rad_s;
    let top = speeds[speeds.len() - 1];
    let all = forward_synchronous(&s.system, 20).expect("critical speeds");
    let direct: Vec<f64> = all.iter().copied().filter(|&w| w <= top).collect();
    let swept: Vec<&CriticalSpeed> = s
        .result
        .critical_speeds
        .iter()
        .filter(|c| c.harmonic == 1.0 && c.whirl == Whirl::Forward)
        .collect();
    let backward = crossings(&s.result, 1.0, Whirl::Backward);
    eprintln!(
        "{name}, 0–{:.0} rpm: forward synchronous critical speeds {:?} rpm (forward_synchronous), {:?} rpm (Campbell); \
         next above the range {:?} rpm; backward 1x crossings {:?} rpm",
        top / RPM,
        direct.iter().map(|w| format!("{:.1}", w / RPM)).collect::<Vec<_>>(),
        swept.iter().map(|c| format!("{:.1}", c.speed_rpm)).collect::<Vec<_>>(),
        all.iter().filter(|&&w| w > top).take(2).map(|w| format!("{:.0}", w / RPM)).collect::<Vec<_>>(),
        backward.iter().map(|w| format!("{:.1}", w / RPM)).collect::<Vec<_>>(),
    );
    assert_eq!(
        direct.len(),
        swept.len(),
        "{name}: forward_synchronous and Campbell disagree in number"
    );
    let zeta_max = s
        .result
        .branches
        .iter()
        .flat_map(|b| b.log_dec.iter().copied())
        .filter(|d| d.is_finite())
        .map(|d| zeta(d).abs())
        .fold(0.0f64, f64::max);
    let mut undamped = s.system.in_frame(Frame::Fixed);
    undamped.c = Matrix::zeros(s.system.len());
    for (w, c) in direct.iter().zip(&swept) {
        let z = zeta(interpolate(speeds, &s.result.branches[c.branch].log_dec, c.speed_rad_s));
        let diff = rel(c.speed_rad_s, *w);
        let window = campbell(&undamped, &[0.95 * w, *w, 1.05 * w], 6, &[1.0]).expect("campbell");
        let without = crossings(&window, 1.0, Whirl::Forward)
            .into_iter()
            .min_by(|a, b| (a - w).abs().total_cmp(&(b - w).abs()))
            .expect("an undamped crossing");
        eprintln!(
            "  {:.3} rpm (forward_synchronous) vs {:.3} rpm (Campbell, branch {}, ζ = {z:.5}): difference {diff:.2e} \
             (tolerance ζ_max² = {:.2e}, ζ_max = {zeta_max:.4}); with C = 0: {:.3} rpm, difference {:.1e}",
            w / RPM,
            c.speed_rpm,
            c.branch,
            zeta_max * zeta_max,
            without / RPM,
            rel(without, *w)
        );
        assert!(diff <= zeta_max * zeta_max, "{name}: difference {diff:.2e} > ζ_max²");
        assert_rel(without, *w, 1e-8, &format!("{name}: undamped Campbell crossing"));
    }
    direct
}

/// Source: the two computations are independent — `forward_synchronous` solves the undamped
/// synchronous problem [K0 − Ω²(M − G_f − K_c)]U = 0 directly; the Campbell diagram sweeps the
/// damped complex eigenvalues and intersects the tracked branches with the 1× line.
/// Goal: the same forward synchronous critical speeds of the rig over 0–10,000 rpm. They differ by
/// the damping (bearings 100 N·s/m, ER fluid c_ER = 3.9 N·s/m, coupling), which moves a damped
/// frequency by second order only: the first-order change of λ is real for an undamped real
/// mode. A single mode's damped frequency is ω√(1 − ζ²) (relative shift ζ²/2); non-proportional
/// damping adds coupling terms of order ζ_i ζ_k (Cauchy–Schwarz on C ⪰ 0). Tolerance: ζ_max²,
/// the largest damping ratio of any tracked branch over the range (printed: 0.011 → 1.2e-4; the
/// rig's first crossing differs by ~4e-6, ζ = 0.0018). With C = 0 the crossing must agree to 1e-8
/// (the refinement stops at 1e-10): that isolates damping as the only difference.
/// ```text
///  models/test_rig.rotor, 0–10,000 rpm step 100 rpm, 6 modes
/// ```
#[test]
fn rig_campbell_crossings_match_forward_synchronous() {
    let s = rig();
    eprintln!(
        "campbell on the rig: {} speeds, 6 modes, {} DOFs: {:.1} ms",
        s.result.speeds_rad_s.len(),
        s.system.len(),
        s.seconds * 1e3
    );
    let direct = compare("test_rig", s);
    assert!(
        !direct.is_empty(),
        "the rig has a forward critical speed below 10,000 rpm"
    );
}

/// Source: isotropy — at rest the fixed-frame problem (λ²M + λC + K0)φ = 0 is real, so its
/// eigenvalues come in conjugate pairs: a forward and a backward whirl of equal frequency. The
/// paper (§5, Fig. 8): "the first mode does not branch with the spin speed", while the higher
/// modes split into forward and backward whirl.
/// Goal: the pairs at rest to 1e-9 relative (rounding of the complex solver), and at 10,000 rpm
/// the first mode's forward/backward split, absolute and relative, below the second's (all six
/// printed). The pairs are adjacent branches (forward first) by the result's ordering.
#[test]
fn rig_isotropy_at_rest_and_splitting_with_speed() {
    let s = rig();
    let b = &s.result.branches;
    assert_eq!(b.len(), 12);
    let last = s.result.speeds_rad_s.len() - 1;
    let mut splits = Vec::new();
    for mode in 0..6 {
        let (f, bw) = (&b[2 * mode], &b[2 * mode + 1]);
        assert_eq!(
            (f.whirl, bw.whirl),
            (Whirl::Forward, Whirl::Backward),
            "mode {}",
            mode + 1
        );
        assert_rel(
            f.frequency_hz[0],
            bw.frequency_hz[0],
            1e-9,
            &format!("mode {} at rest", mode + 1),
        );
        let split = f.frequency_hz[last] - bw.frequency_hz[last];
        eprintln!(
            "rig mode {}: {:.3} Hz at rest; at 10,000 rpm forward {:.3} Hz, backward {:.3} Hz: split {:.3} Hz ({:.2} % of the rest frequency)",
            mode + 1,
            f.frequency_hz[0],
            f.frequency_hz[last],
            bw.frequency_hz[last],
            split,
            100.0 * split / f.frequency_hz[0]
        );
        splits.push((split, split / f.frequency_hz[0]));
    }
    assert!(
        splits[0].0 < splits[1].0,
        "mode 1 splits by {} Hz, mode 2 by {} Hz",
        splits[0].0,
        splits[1].0
    );
    assert!(
        splits[0].1 < splits[1].1,
        "relative split: mode 1 {}, mode 2 {}",
        splits[0].1,
        splits[1].1
    );
}

/// Source: the paper (§5.4, Fig. 14): with the ER damper as a third bearing the critical speeds
/// are 3960 and 30,000 rev/min. Goal: report the rig's (0–10,000 rpm) and the variant's
/// (0–35,000 rpm, steps of 100 rpm as in `fig14`) forward synchronous critical speeds from `forward_synchronous`
/// and from the Campbell crossings, with the next ones above each range — no tuning to the paper
/// (the layout is a reconstruction, docs/reference/test-rig.md). Asserted only that both methods
/// agree (ζ_max², and 1e-8 without damping, as above) and that the third bearing raises the first critical speed (the
/// point damper's stiffening, §5.4).
#[test]
fn rig_and_variant_critical_speeds_reported() {
    let rig = compare("test_rig", rig());
    let variant = study("models/damper_as_bearing.rotor", "damper_as_bearing", 35_000.0, 351);
    let variant = compare("damper_as_bearing", &variant);
    eprintln!("paper (Fig. 14, damper_as_bearing): 3960 and 30,000 rpm");
    assert!(!rig.is_empty() && !variant.is_empty());
    assert!(
        variant[0] > rig[0],
        "the third bearing must raise the first critical speed"
    );
}

// ── The reduced basis ──────────────────────────────────────────────────────────────────────────

/// The benchmark rotor of benches/analysis.rs with `n` elements: a 1.5 m, 50 mm steel shaft, two
/// steel disks (r = 25…140 mm, 70 mm) at 1/3 and 2/3, bearings k = 1e6 N/m, c = 2e3 N·s/m —
/// heavily damped (ζ up to 0.4).
fn two_disk_rotor(n: u32) -> System {
    let (outer, inner) = (n / 3, n - 2 * (n / 3));
    let l = 1.5 / n as f64;
    system(&format!(
        "use std::materials::steel
         rotor bench {{
             node a at 0 m
             node d1 at {} m
             node d2 at {} m
             node b at 1.5 m
             shaft a -> d1 {{ diameter: 50 mm, material: steel, elements: {outer} }}
             shaft d1 -> d2 {{ diameter: 50 mm, material: steel, elements: {inner} }}
             shaft d2 -> b {{ diameter: 50 mm, material: steel, elements: {outer} }}
             disk one at d1 {{ inner_radius: 25 mm, outer_radius: 140 mm, thickness: 70 mm, material: steel }}
             disk two at d2 {{ inner_radius: 25 mm, outer_radius: 140 mm, thickness: 70 mm, material: steel }}
             bearing l at a {{ k: 1e6 N/m, c: 2e3 N*s/m }}
             bearing r at b {{ k: 1e6 N/m, c: 2e3 N*s/m }}
         }}",
        outer as f64 * l,
        (outer + inner) as f64 * l
    ))
}

/// The largest relative distance of the branches' eigenvalues (rebuilt from frequency and log.
/// decrement) from the nearest dense eigenvalue (`eigen::eigenvalues`, all 2n) at each speed.
fn distance_from_dense(fm: &FrameMatrices, result: &CampbellResult) -> f64 {
    let mut worst = 0.0f64;
    for (i, &omega) in result.speeds_rad_s.iter().enumerate() {
        let dense = eigen::eigenvalues(fm, omega).expect("dense");
        for branch in &result.branches {
            let (f, delta) = (branch.frequency_hz[i], branch.log_dec[i]);
            let im = if branch.whirl == Whirl::Backward {
                -TAU * f
            } else {
                TAU * f
            };
            let lambda = c64::new(-delta * f, im);
            let nearest = dense.iter().map(|l| (l - lambda).norm()).fold(f64::INFINITY, f64::min);
            worst = worst.max(nearest / lambda.norm());
        }
    }
    worst
}

/// Source: the dense solver (all 2n eigenpairs of the shift-inverted state matrix) at every
/// speed. Goal: the sweep — its first speed and fallbacks from the partial Krylov–Schur solver
/// on the banded pencil, the rest by continuation — follows true eigenvalues, on the rig (n = 32,
/// the dense side of the partial solver's size switch) and on the heavily damped two-disk rotor
/// of the benchmark (N = 50, n = 102: the Krylov side; ζ up to 0.4), 6 modes, 0–10,000 rpm in 41
/// speeds: every branch value within 1e-8 relative of a dense eigenvalue (the dense solver's own
/// error reaches ~1e-8 on stiff modes), and every crossing refined.
#[test]
fn sweep_follows_dense_eigenvalues() {
    let rig = rig().system.in_frame(Frame::Fixed);
    let bench = two_disk_rotor(50).in_frame(Frame::Fixed);
    let w = speeds(0.0, 10_000.0 * RPM, 41);
    for (name, fm) in [("rig", &rig), ("two-disk rotor", &bench)] {
        let result = campbell(fm, &w, 6, &[1.0]).expect("campbell");
        let worst = distance_from_dense(fm, &result);
        eprintln!(
            "{name} ({} DOFs): largest distance from a dense eigenvalue {worst:.1e}",
            fm.len()
        );
        assert!(worst <= 1e-8, "{name}: {worst:e}");
        assert!(
            result.critical_speeds.iter().all(|c| c.refined),
            "{name}: a crossing lost its branch"
        );
    }
}

/// Source: a rotor with no support has rigid-body modes: K0 (and K(Ω) at every speed) is
/// singular. Goal: both analyses say so instead of returning numbers — the critical speeds'
/// Cholesky (`StiffnessSingular`), the Campbell sweep's partial solver naming the free motions
/// (`Unsupported`: translation and tilt), with a message that says to add or stiffen a support.
#[test]
fn unsupported_rotor_is_an_error() {
    let c = compile(
        "use std::materials::steel
         rotor free { node a at 0 mm  node b at 300 mm
                      shaft a -> b { diameter: 10 mm, material: steel, elements: 3 } }",
    );
    let s = assemble(&c.model.expect("model").rotors[0]);
    assert_eq!(forward_synchronous(&s, 3).unwrap_err(), EigenError::StiffnessSingular);
    let fixed: FrameMatrices = s.in_frame(Frame::Fixed);
    let e = campbell(&fixed, &[0.0, 100.0], 2, &[1.0]).unwrap_err();
    assert_eq!(
        e,
        EigenError::Unsupported {
            motion: FreeMotion::TranslationAndTilt,
            speed_rad_s: 0.0
        }
    );
    assert!(e.to_string().contains("add a bearing"), "{e}");
}
