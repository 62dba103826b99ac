//! The time simulation against closed forms (Coulomb oscillators, the amplifier, a whirling
//! oscillator with friction), against the steady unbalance analysis, against itself (frames,
//! step sizes, the right-hand-side closure) and against the paper's control findings.

use faer::{c64, Mat};
use rotor::analysis::simulate::steady_state;
use rotor::analysis::study::{run, StudyResult};
use rotor::analysis::unbalance::{unbalance, Branch, Unbalance};
use rotor::assembly::{assemble, z_index, Frame, FrameMatrices, Matrix, System};
use rotor::elements::er_damper::{Contact, CoulombForce};
use rotor::model::Rotor;
use rotor::sim::amplifier::AmplifierLaw;
use rotor::sim::{Friction, Simulation, Stepper};
use std::f64::consts::{PI, TAU};

use crate::common::compile_repo;

/// The linear part's energy ½ Re(q̇ᴴMq̇) + ½ Re(qᴴKq) of a state x = [q; q̇] in the fixed
/// frame, K = K0 + Ω²K_c (the conservative stiffness; damping and gyroscopics do no work on it).
fn energy(system: &System, speed: f64) -> impl Fn(&[c64]) -> f64 {
    let n = system.len();
    let k = Mat::from_fn(n, n, |i, j| system.k0.get(i, j) + speed * speed * system.kc.get(i, j));
    let m = system.m.to_dense();
    let quadratic = move |a: &Mat<f64>, x: &[c64]| -> f64 {
        (0..n)
            .map(|i| (0..n).map(|j| (x[i].conj() * x[j] * a[(i, j)]).re).sum::<f64>())
            .sum::<f64>()
            / 2.0
    };
    move |x| quadratic(&m, &x[n..]) + quadratic(&k, &x[..n])
}

#[path = "sim_basis.rs"]
mod basis;

const ZERO: c64 = c64 { re: 0.0, im: 0.0 };

/// One complex DOF: m q̈ + c q̇ + k q = f.
fn one_dof(m: f64, c: f64, k: f64) -> FrameMatrices {
    let one = |v: f64| Matrix::from_dense(&Mat::from_fn(1, 1, |_, _| v));
    FrameMatrices {
        frame: Frame::Fixed,
        m: one(m),
        c: one(c),
        g: one(0.0),
        k0: one(k),
        k1: one(0.0),
        k2: one(0.0),
    }
}

/// A friction law whose force at 1 V is `force` (area 1, α = force, β = 1, h = E_ref = 1).
fn friction(dof: usize, force: f64) -> Friction {
    Friction {
        dof,
        law: CoulombForce {
            damper: "d".into(),
            node: 1,
            area: 1.0,
            gap: 1.0,
            alpha: force,
            beta: 1.0,
            field_ref: 1.0,
        },
    }
}

/// The displacement at each turning point (velocity changing sign) of a planar 1-DOF run, until
/// it sticks for good, and where it stuck. A reversal inside a step can leave a zero chord over
/// that step, which the friction step holds for that one step: only a stick that lasts
/// `FOR_GOOD` steps ends the motion.
fn turning_points(stepper: &mut Stepper, steps: usize) -> (Vec<f64>, Option<f64>) {
    const FOR_GOOD: usize = 20;
    let (x, v) = (stepper.probe(0), stepper.probe(1));
    let mut points = Vec::new();
    let mut last_v = stepper.read(&v).re;
    let mut previous_x = stepper.read(&x).re;
    let mut stuck_for = 0;
    for _ in 0..steps {
        let contact = stepper.step(0.0);
        let (xi, vi) = (stepper.read(&x).re, stepper.read(&v).re);
        stuck_for = if contact == Some(Contact::Stick) {
            stuck_for + 1
        } else {
            0
        };
        if stuck_for == FOR_GOOD {
            return (points, Some(xi));
        }
        if stuck_for == 0 && vi.signum() != last_v.signum() && last_v != 0.0 {
            // The extreme of the sampled parabola through the last two points is within
            // (ωh)² of the true one; take the larger sample.
            points.push(if xi.abs() > previous_x.abs() { xi } else { previous_x });
        }
        if stuck_for == 0 {
            last_v = vi;
        }
        previous_x = xi;
    }
    (points, None)
}

fn assert_close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got:e}, want {want:e} (±{tol:e})"
    );
}

/// Source: the Coulomb oscillator (Den Hartog, *Mechanical Vibrations*, 1956, §8.3): each half
/// cycle is a harmonic half-wave about ±F/k, so the amplitude drops by 2F/k per half cycle
/// (4F/k per cycle), and the motion stops at the first turning point within F/k of zero.
#[test]
fn coulomb_oscillator_loses_4f_over_k_per_cycle_and_sticks() {
    let (m, k) = (1.0, TAU * TAU); // 1 Hz
    let d = 1e-3; // F/k
    let sim = Simulation::new(&one_dof(m, 0.0, k), 0.0, vec![ZERO], Some(friction(0, k * d)), None).unwrap();
    let a0 = 10.3 * d;
    // Steps that put velocity reversals anywhere inside a step (the first sticks only where the
    // spring force is within F, not at a reversal).
    for h in [1e-4, 7.7e-5, 0.9e-4, 2.1e-4, 3.3e-4] {
        let mut stepper = Stepper::new(&sim, h, &[c64::new(a0, 0.0), ZERO], 1.0).unwrap();
        let (points, stuck) = turning_points(&mut stepper, (4.0 / h) as usize);
        // 10.3 d → −8.3 d → 6.3 d → −4.3 d → 2.3 d, then stuck at −0.3 d.
        let want = [-8.3, 6.3, -4.3, 2.3];
        assert_eq!(points.len(), want.len(), "h = {h}: turning points {points:?}");
        for (p, w) in points.iter().zip(want) {
            // A sampled extreme misses the true one by ≤ (ωh)²/2 of the amplitude.
            assert_close(
                *p,
                w * d,
                1e-3 * d + (TAU * h).powi(2) * a0,
                &format!("h = {h}: turning point"),
            );
        }
        assert_close(
            stuck.expect("it sticks"),
            -0.3 * d,
            1e-3 * d,
            &format!("h = {h}: rest position"),
        );
        // It stuck for good after five half periods (2.5 s).
        assert_close(
            stepper.time() - 20.0 * h,
            2.5,
            2.0 * h,
            &format!("h = {h}: time of sticking"),
        );
    }
    let mut stepper = Stepper::new(&sim, 1e-4, &[c64::new(a0, 0.0), ZERO], 1.0).unwrap();
    turning_points(&mut stepper, 40_000);
    // ... and stays where it stuck.
    let (x, v) = (stepper.probe(0), stepper.probe(1));
    let rest = stepper.read(&x);
    for _ in 0..10_000 {
        assert_eq!(stepper.step(0.0), Some(Contact::Stick));
        assert!((stepper.read(&x) - rest).norm() <= 1e-15 && stepper.read(&v).norm() <= 1e-12);
    }
}

/// Source: viscous + Coulomb damping, piecewise closed form (e.g. Inman, *Engineering
/// Vibration*, §2.7; Den Hartog 1956): from rest at A_n the half cycle is a damped half-wave
/// about F/k, so A_{n+1} = (A_n − F/k) e^{−πζ/√(1−ζ²)} − F/k.
#[test]
fn viscous_and_coulomb_decay_follows_the_piecewise_closed_form() {
    let (m, k, zeta) = (1.0, TAU * TAU, 0.02);
    let c = 2.0 * zeta * (k * m).sqrt();
    let d = 1e-3;
    let sim = Simulation::new(&one_dof(m, c, k), 0.0, vec![ZERO], Some(friction(0, k * d)), None).unwrap();
    let mut stepper = Stepper::new(&sim, 1e-4, &[c64::new(20.0 * d, 0.0), ZERO], 1.0).unwrap();
    let (points, stuck) = turning_points(&mut stepper, 100_000);
    let ratio = (-PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
    let mut a = 20.0 * d;
    for (n, p) in points.iter().enumerate() {
        a = (a - d) * ratio - d;
        assert_close(p.abs(), a, 2e-3 * d, &format!("turning point {n}"));
    }
    assert!(points.len() >= 6, "{points:?}");
    assert!(stuck.expect("it sticks").abs() <= d);
}

/// Source: Eq. (6) with a step input: V_ER(t) = K_A V_o (1 − e^{−t/τ_A}); the exact
/// discretisation must reproduce it at every step, and the closure's V̇ must be its derivative.
#[test]
fn amplifier_step_response_is_first_order() {
    let amp = AmplifierLaw {
        tau: 0.025,
        gain: 1000.0,
        max_output: 3500.0,
    };
    let sim = Simulation::new(&one_dof(1.0, 0.0, 1.0), 0.0, vec![ZERO], None, Some(amp)).unwrap();
    let mut stepper = Stepper::new(&sim, 1e-4, &[ZERO, ZERO], 0.0).unwrap();
    let rhs = sim.rhs(1e-9);
    for _ in 0..2000 {
        stepper.step(1.0);
        let t = stepper.time();
        let want = 1000.0 * (1.0 - (-t / 0.025).exp());
        assert_close(stepper.voltage(), want, 1e-9 * 1000.0, "V_ER");
        let mut dy = [ZERO; 3];
        rhs(t, &[ZERO, ZERO, c64::new(want, 0.0)], 1.0, &mut dy);
        assert_close(dy[2].re, 1000.0 / 0.025 * (-t / 0.025).exp(), 1e-6, "dV/dt");
    }
    // A command beyond V_ER,max / K_A approaches the limit and never passes it.
    let mut stepper = Stepper::new(&sim, 1e-4, &[ZERO, ZERO], 0.0).unwrap();
    for _ in 0..5000 {
        stepper.step(10.0);
        assert!(stepper.voltage() <= 3500.0);
    }
    assert_close(stepper.voltage(), 3500.0, 1e-3, "limited output");
}

/// Source: energy balance of a circular whirl r e^{jωt} of an isotropic oscillator (ω² = k/m):
/// the energy k r² falls by the friction's work 2πrF per revolution, so r falls by πF/k.
#[test]
fn circular_whirl_loses_pi_f_over_k_per_revolution() {
    let (m, k) = (1.0, (TAU * 10.0).powi(2)); // 10 Hz
    let w = (k / m).sqrt();
    let (r0, d) = (1e-3, 1e-6); // d = F/k
    let sim = Simulation::new(&one_dof(m, 0.0, k), 0.0, vec![ZERO], Some(friction(0, k * d)), None).unwrap();
    let mut stepper = Stepper::new(&sim, 1e-5, &[c64::new(r0, 0.0), c64::new(0.0, w * r0)], 1.0).unwrap();
    let z = stepper.probe(0);
    let per_revolution = (TAU / w / 1e-5).round() as usize;
    for _ in 0..20 * per_revolution {
        stepper.step(0.0);
    }
    let loss = (r0 - stepper.read(&z).norm()) / 20.0;
    assert_close(loss, PI * d, 0.01 * PI * d, "radius lost per revolution");
}

fn rig() -> (Rotor, System) {
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let rotor = model.rotors.into_iter().find(|r| r.name == "test_rig").expect("rig");
    let system = assemble(&rotor);
    (rotor, system)
}

/// The shipped rig's file with `extra` declarations appended, compiled.
fn rig_with(extra: &str) -> rotor::model::Model {
    let rig = std::fs::read_to_string(crate::common::repo().join("models/test_rig.rotor")).unwrap();
    crate::common::compile(&format!("{rig}\n{extra}\n"))
        .model
        .expect("model")
}

/// The paper's unbalance (4 g at 2 mm on the disk), read at the gap sensor.
fn rig_unbalance(rotor: &Rotor) -> Unbalance {
    Unbalance {
        node: rotor.flexible_disks[0].node,
        moment: 4e-3 * 2e-3,
        output_node: rotor.sensors[0].node,
        output: "gap".into(),
    }
}

fn rpm(v: f64) -> f64 {
    v * TAU / 60.0
}

/// The rig's unbalance (4 g at 2 mm on the disk), ER friction, at a speed, V_ER held.
struct RigRun {
    sim: Simulation,
    initial: Vec<c64>,
    sensor: usize,
}

fn rig_run(rotor: &Rotor, system: &System, speed: f64, frame: Frame) -> RigRun {
    let fm = system.in_frame(frame);
    let mut force = vec![ZERO; fm.len()];
    force[z_index(rotor.flexible_disks[0].node)] = c64::new(4e-3 * 2e-3 * speed * speed, 0.0);
    let initial = steady_state(system, speed, frame, &force).unwrap();
    let (dof, law) = system.coulomb[0].clone();
    let sim = Simulation::new(&fm, speed, force, Some(Friction { dof, law }), None).unwrap();
    RigRun {
        sim,
        initial,
        sensor: z_index(rotor.sensors[0].node),
    }
}

/// Consistency: with V_ER held, the simulation settles on the steady state the `unbalance`
/// study computes in closed form (a second method), on both branches. A stuck damper is held
/// wherever it stuck, not necessarily on the axis the closed form assumes; the offset adds a
/// static deflection, which turns backwards at −Ω in the rotating frame, so the comparison is of
/// the synchronous part: the rotating-frame displacement averaged over whole revolutions.
#[test]
fn simulated_steady_state_equals_the_unbalance_study() {
    let (rotor, system) = rig();
    let u = rig_unbalance(&rotor);
    // (speed, voltage, branch the closed form gives there)
    for (speed_rpm, voltage, branch) in [
        (4500.0, 500.0, Branch::Slip),
        (2000.0, 500.0, Branch::Stick),
        (4500.0, 1500.0, Branch::Stick),
    ] {
        let speed = rpm(speed_rpm);
        let want = unbalance(&system, &u, &[speed], &[voltage]).unwrap();
        assert_eq!(want.series[0].branch[0], branch, "{speed_rpm} rpm, {voltage} V");
        let r = rig_run(&rotor, &system, speed, Frame::Rotating);
        let per_revolution = 256;
        let h = TAU / speed / per_revolution as f64;
        let mut stepper = Stepper::new(&r.sim, h, &r.initial, voltage).unwrap();
        let z = stepper.probe(r.sensor);
        // 12 s, the mean over the last 6 s: the stuck rotor's lightest modes still ring after
        // 12 s, and averaging over hundreds of revolutions removes them too.
        let half = (6.0 / (TAU / speed)).ceil() as usize * per_revolution;
        let mut contact = None;
        for _ in 0..half {
            contact = stepper.step(0.0);
        }
        let mut sum = ZERO;
        for _ in 0..half {
            contact = stepper.step(0.0);
            sum += stepper.read(&z);
        }
        let expected = if branch == Branch::Stick {
            Contact::Stick
        } else {
            Contact::Slip
        };
        assert_eq!(contact, Some(expected), "{speed_rpm} rpm, {voltage} V");
        let got = (sum / half as f64).norm();
        let w = want.series[0].amplitude_m[0];
        assert_close(
            got,
            w,
            2e-3 * w,
            &format!("synchronous whirl at {speed_rpm} rpm, {voltage} V"),
        );
    }
}

/// The right-hand side f(t, y, V_o, ẏ).
type Rhs<'a> = dyn Fn(f64, &[c64], f64, &mut [c64]) + 'a;

/// Classic RK4 on the closure.
fn rk4(f: &Rhs, y: &mut [c64], t: f64, h: f64) {
    let n = y.len();
    let (mut k1, mut k2, mut k3, mut k4) = (vec![ZERO; n], vec![ZERO; n], vec![ZERO; n], vec![ZERO; n]);
    let mut tmp = vec![ZERO; n];
    f(t, y, 0.0, &mut k1);
    for i in 0..n {
        tmp[i] = y[i] + k1[i] * (h / 2.0);
    }
    f(t + h / 2.0, &tmp, 0.0, &mut k2);
    for i in 0..n {
        tmp[i] = y[i] + k2[i] * (h / 2.0);
    }
    f(t + h / 2.0, &tmp, 0.0, &mut k3);
    for i in 0..n {
        tmp[i] = y[i] + k3[i] * h;
    }
    f(t + h, &tmp, 0.0, &mut k4);
    for i in 0..n {
        y[i] += (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * (h / 6.0);
    }
}

/// Second method: the public right-hand-side closure integrated by RK4 at a step far below the
/// stiffest mode's period agrees with rotor's stepper, in both frames, with the damper sliding
/// (0.5 kV) — on the rig at 4500 rpm from the 0 V steady state, over 20 ms.
#[test]
fn rhs_closure_and_stepper_agree() {
    let (rotor, system) = rig();
    for frame in [Frame::Rotating, Frame::Fixed] {
        let r = rig_run(&rotor, &system, rpm(4500.0), frame);
        let mut stepper = Stepper::new(&r.sim, 1e-6, &r.initial, 500.0).unwrap();
        let z = stepper.probe(r.sensor);
        let f = r.sim.rhs(1e-9);
        let mut y: Vec<c64> = r.initial.iter().copied().chain([c64::new(500.0, 0.0)]).collect();
        let mut worst = 0.0_f64;
        for k in 0..20_000 {
            rk4(&f, &mut y, k as f64 * 1e-6, 1e-6);
            stepper.step(0.0);
            worst = worst.max((y[r.sensor] - stepper.read(&z)).norm());
        }
        let scale = stepper.read(&z).norm();
        assert!(
            worst <= 1e-3 * scale,
            "{frame:?}: worst difference {worst:e} against |z| {scale:e}"
        );
    }
}

/// Consistency: the rotating-frame (Eq. 7a) and fixed-frame (Eq. 7b) runs of the same motion
/// agree (|Z| = |z|), with the damper sliding and sticking (0.5 and 1.5 kV at 4500 rpm).
#[test]
fn rotating_and_fixed_frame_runs_agree() {
    let (rotor, system) = rig();
    let speed = rpm(4500.0);
    for voltage in [500.0, 1500.0] {
        let runs: Vec<RigRun> = [Frame::Rotating, Frame::Fixed]
            .into_iter()
            .map(|frame| rig_run(&rotor, &system, speed, frame))
            .collect();
        let h = 1e-5;
        let mut steppers: Vec<Stepper> = runs
            .iter()
            .map(|r| Stepper::new(&r.sim, h, &r.initial, voltage).unwrap())
            .collect();
        let probes: Vec<_> = steppers.iter().map(|s| s.probe(runs[0].sensor)).collect();
        let (mut worst, mut scale) = (0.0_f64, 0.0_f64);
        for _ in 0..(0.5 / h) as usize {
            let z: Vec<f64> = steppers
                .iter_mut()
                .zip(&probes)
                .map(|(s, p)| {
                    s.step(0.0);
                    s.read(p).norm()
                })
                .collect();
            worst = worst.max((z[0] - z[1]).abs());
            scale = scale.max(z[0]);
        }
        assert!(
            worst <= 0.01 * scale,
            "{voltage} V: worst difference {worst:e} against {scale:e}"
        );
    }
}

/// The fixed-frame energy ½q̇ᴴMq̇ + ½qᴴ(K0 + Ω²K_c)q of the unforced rotor (the gyroscopic
/// term does no work), at every step of 0.5 s after an impact (from the impact on).
fn energies(system: &System, speed: f64, voltage: f64) -> Vec<f64> {
    let fm = system.in_frame(Frame::Fixed);
    let n = fm.len();
    let mut blow = vec![ZERO; n];
    blow[z_index(5)] = c64::new(0.05, 0.0);
    let initial = rotor::sim::simulation::state_input(&fm, &blow).unwrap();
    let (dof, law) = system.coulomb[0].clone();
    let sim = Simulation::new(&fm, speed, vec![ZERO; n], Some(Friction { dof, law }), None).unwrap();
    let mut stepper = Stepper::new(&sim, 1.4e-4, &initial, voltage).unwrap();
    let energy = energy(system, speed);
    let mut e = vec![energy(&stepper.state())];
    for _ in 0..3571 {
        stepper.step(0.0);
        e.push(energy(&stepper.state()));
    }
    e
}

/// Passivity: the damper (viscous part and friction, sliding and stuck) and the bearings only
/// remove energy, at rest and spinning, at every step: the linear flow is exact and the friction's
/// work over a step is −F_ER|ΔZ_d| (stepper.rs); round-off allowance 1e-10 of the initial energy.
#[test]
fn unforced_energy_never_increases() {
    let (_, system) = rig();
    for (speed, voltage) in [(0.0, 500.0), (0.0, 1500.0), (rpm(4500.0), 1500.0)] {
        let e = energies(&system, speed, voltage);
        for w in e.windows(2) {
            assert!(
                w[1] <= w[0] + 1e-9 * e[0],
                "{speed} rad/s, {voltage} V: energy rose {} → {}",
                w[0],
                w[1]
            );
        }
        assert!(e[e.len() - 1] < 0.5 * e[0]);
    }
}

fn simulate_result(model: &rotor::model::Model, name: &str) -> rotor::analysis::simulate::SimulateResult {
    let study = model.studies.iter().find(|s| s.name == name).expect("study");
    match run(model, study) {
        Ok(StudyResult::Simulate(r)) => *r,
        other => panic!("{name}: {:?}", other.err()),
    }
}

/// The paper's Eq. (10) claim (Figs. 17–19): the AI controller ends on whichever of 0 V and
/// V_ER,max gives the smaller whirl, judged independently by the steady unbalance response at
/// those voltages (the closed form of the `unbalance` study).
#[test]
fn ai_controller_picks_the_voltage_with_the_smaller_whirl() {
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let (rotor, system) = rig();
    let u = rig_unbalance(&rotor);
    let v_max = rotor.amplifiers[0].max_output;
    for (study, speed_rpm) in [("fig17", 2400.0), ("fig18", 4500.0), ("fig19", 7500.0)] {
        let steady = unbalance(&system, &u, &[rpm(speed_rpm)], &[0.0, v_max]).unwrap();
        let (off, on) = (steady.series[0].amplitude_m[0], steady.series[1].amplitude_m[0]);
        let best = if on < off { v_max } else { 0.0 };
        let r = simulate_result(&model, study);
        assert_close(
            r.summary.final_v_er_v,
            best,
            1.0,
            &format!("{study}: final V_ER (0 V: {off:e} m, max: {on:e} m)"),
        );
    }
}

/// The paper's Fig. 21 finding: P control (k_P = 1e5 V/m) enlarges the whirl at 4.5 krev/min,
/// just above the first critical speed, where the AI controller does not.
#[test]
fn p_control_enlarges_the_whirl_at_4500_rpm() {
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let p = simulate_result(&model, "fig21");
    let ai = simulate_result(&model, "fig18");
    let (before, after) = (
        p.summary.uncontrolled_mean_whirl_m.unwrap(),
        p.summary.controlled_mean_whirl_m.unwrap(),
    );
    assert!(after > 1.2 * before, "P control: {before:e} → {after:e} m");
    assert!(ai.summary.controlled_mean_whirl_m.unwrap() < 1.05 * before);
}

/// Accuracy of the shipped step (0.14 ms, the controller period) against a reference run at
/// 1/16 of it: the AI run at 4.5 krev/min (Fig. 18) agrees to 1 % of the largest radius at
/// every recorded instant, and its summary to 1 %.
#[test]
fn shipped_step_matches_a_sixteen_times_finer_reference() {
    let fine = "study fine: simulate of test_rig { speed: 4.5 krpm, controller: ai, duration: 3 s, start: 2 s,
                time_step: 8.75 us, unbalance: { at: plate, mass: 4 g, radius: 2 mm } }";
    let model = rig_with(fine);
    let (coarse, fine) = (simulate_result(&model, "fig18"), simulate_result(&model, "fine"));
    assert_close(fine.time_step_s, 1.4e-4 / 16.0, 1e-15, "reference step");
    let at = |r: &rotor::analysis::simulate::SimulateResult, t: f64| -> f64 {
        let h = &r.recording;
        let i = h.time_s.partition_point(|x| *x <= t).clamp(1, h.time_s.len() - 1);
        let s = (t - h.time_s[i - 1]) / (h.time_s[i] - h.time_s[i - 1]);
        h.whirl_radius_m[i - 1] * (1.0 - s) + h.whirl_radius_m[i] * s
    };
    let largest = fine.recording.whirl_radius_m.iter().fold(0.0_f64, |m, r| m.max(*r));
    for t in coarse.recording.time_s.iter() {
        assert_close(
            at(&coarse, *t),
            at(&fine, *t),
            0.01 * largest,
            &format!("whirl radius at {t} s"),
        );
    }
    let (a, b) = (&coarse.summary, &fine.summary);
    assert_close(
        a.controlled_mean_whirl_m.unwrap(),
        b.controlled_mean_whirl_m.unwrap(),
        0.01 * b.controlled_mean_whirl_m.unwrap(),
        "controlled mean",
    );
    assert_close(a.final_v_er_v, b.final_v_er_v, 1.0, "final V_ER");
}

const AMP: AmplifierLaw = AmplifierLaw {
    tau: 0.025,
    gain: 1000.0,
    max_output: 3500.0,
};

/// Eq. (10)'s logic on a synthetic plant whose whirl settles to r₀ + s·u (s < 0: the voltage
/// helps; s > 0: it hurts) through a transient of the opposite sign, ten times larger, that
/// decays with a 20 ms time constant after every change of u. The controller must average over
/// the window at the start, step by ΔV/K_A, ignore the settling time t_d (including the
/// transient would flip the decision), average again, and then hold V_ER,max/K_A when the whirl
/// fell and 0 when it rose — decided at t₀ + 2·window + t_d.
#[test]
fn ai_switching_decides_on_the_sign_of_the_whirl_change() {
    use rotor::sim::control::{AiSwitching, Controller};
    let period = 1e-3;
    let decay = (-period / 0.02_f64).exp();
    for (slope, want) in [(-1e-6, AMP.max_command()), (1e-6, 0.0)] {
        let mut ai = AiSwitching::new(1000.0, 0.1, 0.05, AMP);
        let (mut u, mut transient) = (0.0, 0.0);
        let mut decided_at = None;
        for k in 0..400 {
            let t = 1.0 + k as f64 * period;
            let r = 1e-4 + slope * u + transient;
            let next = ai.command(t, r);
            transient = transient * decay - 10.0 * slope * (next - u);
            if next != u && next != AMP.command_for(1000.0) && decided_at.is_none() {
                decided_at = Some(t);
            }
            u = next;
        }
        assert_eq!(u, want, "slope {slope}");
        if want > 0.0 {
            // 0.05 s baseline + 0.1 s settle + 0.05 s trial average after the start at 1 s.
            assert_close(decided_at.expect("decided"), 1.2, 1.5 * period, "decision time");
        }
    }
}

/// `proportional` and `pid` against their formulas: u = k_P r within 0 … V_ER,max/K_A; the
/// integral term k_i Σ r T growing linearly until the limit, then held there; the derivative
/// term k_d Δr/T on a ramp.
#[test]
fn proportional_and_pid_follow_their_laws() {
    use rotor::sim::control::{Controller, Pid, Proportional};
    let mut p = Proportional::new(1e5, AMP);
    assert_close(p.command(0.0, 1e-5), 1.0, 1e-12, "k_P r");
    assert_eq!(p.command(0.0, 1.0), AMP.max_command());
    let period = 1e-3;
    let mut integral = Pid::new([0.0, 1e4, 0.0], period, AMP);
    for n in 1..=300 {
        let u = integral.command(n as f64 * period, 1e-3);
        let want = (1e4 * 1e-3 * period * n as f64).min(AMP.max_command());
        assert_close(u, want, 1e-12, "k_i ∫r dt");
    }
    let mut derivative = Pid::new([0.0, 0.0, 1.0], period, AMP);
    derivative.command(0.0, 0.0);
    for n in 1..10 {
        let u = derivative.command(n as f64 * period, 2e-3 * n as f64 * period);
        assert_close(u, 2e-3, 1e-12, "k_d dr/dt");
    }
}

/// `constant` and `bang_bang` hold V_ER through the amplifier: u = V/K_A, the band's voltage.
#[test]
fn constant_and_bang_bang_hold_their_voltage() {
    use rotor::sim::control::{BangBang, Constant, Controller};
    assert_close(Constant::new(1500.0, AMP).command(0.0, 1.0), 1.5, 1e-12, "constant");
    let bands = [rpm(3000.0), rpm(6000.0)];
    let volts = [0.0, 1500.0, 500.0];
    for (speed, want) in [(2000.0, 0.0), (4500.0, 1.5), (7000.0, 0.5)] {
        let u = BangBang::new(&bands, &volts, rpm(speed), AMP).command(0.0, 0.0);
        assert_close(u, want, 1e-12, &format!("bang-bang at {speed} rpm"));
    }
}

/// The sensor's moving average over `average / period` samples: the mean of the last three.
#[test]
fn sensor_averages_over_its_window() {
    let mut s = rotor::sim::sensor::Sensor::new(3e-3, 1e-3);
    let readings: Vec<f64> = [3.0, 6.0, 9.0, 12.0, 0.0].iter().map(|r| s.measure(*r)).collect();
    assert_eq!(readings, [3.0, 4.5, 6.0, 9.0, 7.0]);
    let mut raw = rotor::sim::sensor::Sensor::new(0.0, 1e-3);
    assert_eq!(raw.measure(5.0), 5.0);
    assert_eq!(raw.measure(1.0), 1.0);
}

/// `constant` and `bang_bang` controllers (no sampling period: read every `time_step`) in a
/// `simulate` study: V_ER settles on their voltage through the amplifier, e^{−t/τ_A}.
#[test]
fn period_free_controllers_run_in_simulate() {
    let extra = "rotor banded = test_rig with {
                     controller bb: bang_bang { amplifier: amp, speeds: [3000 rpm, 6000 rpm], voltages: [0 kV, 0.5 kV, 0 kV] }
                 }
                 study held: simulate of test_rig { speed: 4.5 krpm, controller: hold, duration: 0.5 s,
                     unbalance: { at: plate, mass: 4 g, radius: 2 mm } }
                 study bands: simulate of banded { speed: 4.5 krpm, controller: bb, duration: 0.5 s,
                     unbalance: { at: plate, mass: 4 g, radius: 2 mm } }";
    let model = rig_with(extra);
    for (study, volts) in [("held", 1500.0), ("bands", 500.0)] {
        let r = simulate_result(&model, study);
        let settled = volts * (1.0 - (-0.5_f64 / 0.025).exp());
        assert_close(
            r.summary.final_v_er_v,
            settled,
            1e-6 * volts,
            &format!("{study}: final V_ER"),
        );
        assert_close(r.time_step_s, 1.4e-4, 1e-12, &format!("{study}: step"));
    }
}

/// Fig. 10's trend: the impulse response decays faster as the voltage rises (docs/validation.md),
/// and its summary does not depend on how long the run is recorded.
#[test]
fn impulse_decay_shortens_with_voltage() {
    let longer = "study longer: impulse of test_rig { at: node(5), impulse: 0.05 N*s, voltage: [0 kV, 0.5 kV, 1.5 kV],
                  duration: 4 s, output: gap }";
    let model = rig_with(longer);
    let runs = |name: &str| {
        let study = model.studies.iter().find(|s| s.name == name).expect("study");
        match run(&model, study) {
            Ok(StudyResult::Impulse(r)) => r.runs,
            other => panic!("{name}: {:?}", other.err()),
        }
    };
    let (short, long) = (runs("fig10"), runs("longer"));
    let decay: Vec<f64> = short
        .iter()
        .map(|r| r.decay_time_s.expect("decays within 1 s"))
        .collect();
    assert!(decay[0] > decay[1] && decay[1] > decay[2], "{decay:?}");
    for (a, b) in short.iter().zip(&long) {
        assert_eq!(a.peak_m, b.peak_m, "peak at {} V", a.voltage_v);
        assert_eq!(a.decay_time_s, b.decay_time_s, "decay at {} V", a.voltage_v);
    }
}
