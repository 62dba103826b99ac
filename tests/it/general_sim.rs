//! The time-domain studies on the general (doubled, conjugate-coupled) system of docs/theory.md
//! §4.6 and §7.6: the friction step's guarantees with a conjugate compliance, the general path
//! on an isotropic rotor against the n-DOF path, the free decay of an anisotropic Jeffcott rotor
//! against its two damped oscillators, a simulated steady state against the `unbalance` study's
//! ellipse, and the step-size convergence of a closed-loop run with ER friction.

use faer::c64;
use rotor::analysis::impulse::impulse_general;
use rotor::analysis::study::{run, StudyResult};
use rotor::assembly::{assemble_general, z_index};
use rotor::elements::er_damper::{consistent_force, consistent_force_general, Contact};
use rotor::model::{Model, Settings};
use rotor::numerics::BandOrder;
use rotor::sim::simulation::{state_input_of, Conjugate, Plant};
use rotor::sim::{Simulation, Stepper};

use crate::common::{assert_clean, compile};

fn assert_close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got:e}, want {want:e} (±{tol:e})"
    );
}

/// Goal: the friction step of a general system keeps the isotropic one's guarantees. For
/// v = a + b f + c f̄ (Re b > |c|): stick gives v = 0 (to round-off of a) with |f| ≤ F; slip gives
/// |f| = F exactly, f antiparallel to v (so the friction's work Re(f̄ v) = −F|v| ≤ 0); and with
/// c = 0 the answer is the isotropic closed form `consistent_force`. Independent check: v is
/// recomputed from the returned f by the definition.
#[test]
fn conjugate_friction_step_sticks_exactly_and_slips_against_the_motion() {
    let b = c64::new(2.0e-9, 0.3e-9);
    let limit = 5.0;
    for c in [c64::new(0.0, 0.0), c64::new(0.7e-9, -0.9e-9), c64::new(-1.5e-9, 0.2e-9)] {
        for k in 0..48 {
            let angle = k as f64 * 0.37;
            let size = 1e-9 * (0.05 + 0.5 * k as f64);
            let a = c64::from_polar(size, angle);
            let (f, contact) = consistent_force_general(a, b, c, limit);
            let v = a + b * f + c * f.conj();
            match contact {
                Contact::Stick => {
                    assert!(f.norm() <= limit * (1.0 + 1e-12), "stick force {f}");
                    assert!(v.norm() <= 1e-14 * a.norm(), "stuck damper moved: {v} from {a}");
                }
                Contact::Slip => {
                    assert_close(f.norm(), limit, 1e-12 * limit, "slip force size");
                    let work = (f.conj() * v).re;
                    assert!(work <= 0.0, "friction work {work:e} > 0");
                    assert_close(work, -limit * v.norm(), 1e-10 * limit * v.norm(), "f antiparallel to v");
                }
            }
            if c.norm() == 0.0 {
                assert_eq!((f, contact), consistent_force(a, b, limit));
            }
        }
    }
}

fn model(text: &str) -> Model {
    let c = compile(text);
    assert_clean(&c);
    c.model.expect("model")
}

fn study<'a>(model: &'a Model, name: &str) -> &'a rotor::model::Study {
    model.studies.iter().find(|s| s.name == name).expect("study")
}

/// A small flexible rotor (three nodes, a disk at mid-span) on isotropic bearings, with the
/// test rig's ER damper at one end: 6 DOFs, 12 doubled, so both paths take the dense solver and
/// the same cut-off.
const ISOTROPIC_ER: &str = "use std::materials::steel
    use std::fluids::cornstarch_silicone as er_fluid
    rotor iso {
        node a at 0 mm
        node mid at 300 mm
        node b at 600 mm
        shaft a -> b { diameter: 12 mm, material: steel, elements: 2 }
        disk d at mid { mass: 1 kg, ip: 2e-3 kg*m^2, id: 1e-3 kg*m^2 }
        bearing l at a { k: 1e5 N/m, c: 5 N*s/m }
        bearing r at b { k: 1e5 N/m, c: 5 N*s/m }
        er_damper er at b { fluid: er_fluid, outer_radius: 45 mm, inner_radius: 10 mm, gap: 1 mm,
                            plates: 1, mass: 48.8 g, k: 3266.7 N/m }
    }
    study hit: impulse of iso { at: mid, impulse: 0.05 N*s, voltage: [0 kV, 0.5 kV, 1.5 kV], duration: 0.5 s,
                                time_step: 0.1 ms, output: b }";

/// Goal: the general path on an isotropic rotor (its doubled system assembled anyway: every
/// eigenvalue twice, left eigenvectors from the transposed pencil, the friction acting on Z and
/// Z̄ through the conjugate friction step) reproduces the n-DOF path, friction included. Second
/// method: the same impulse study (at 0, 0.5 and 1.5 kV: free, slipping and sticking damper) by
/// the n-DOF stepper. Tolerance 1e-9 of the peak at every recorded point: the two bases come
/// from different dense eigenproblems (6 and 12 DOFs); measured 1.0e-14, 8.5e-14 and 4.2e-12 of
/// the peak at 0, 0.5 and 1.5 kV (the stuck damper's run the most sensitive).
#[test]
fn general_path_impulse_on_an_isotropic_rotor_reproduces_the_isotropic_run() {
    let m = model(ISOTROPIC_ER);
    let s = study(&m, "hit");
    let Settings::Impulse(settings) = &s.settings else {
        panic!("an impulse study")
    };
    let Ok(StudyResult::Impulse(iso)) = run(&m, s) else {
        panic!("isotropic run")
    };
    let rotor = &m.rotors[s.rotor_index];
    assert!(rotor.general_support().is_none());
    let gen = impulse_general(&assemble_general(rotor), settings, &mut |_| {}).expect("general run");
    assert_eq!(iso.runs.len(), gen.runs.len());
    for (a, b) in iso.runs.iter().zip(&gen.runs) {
        assert_eq!(a.time_s.len(), b.time_s.len());
        for (i, (x, y)) in a.y_m.iter().zip(&b.y_m).enumerate() {
            assert_close(
                *y,
                *x,
                1e-9 * a.peak_m,
                &format!("{} V, Y at {} s", a.voltage_v, a.time_s[i]),
            );
        }
        assert_close(b.peak_m, a.peak_m, 1e-9 * a.peak_m, "peak");
    }
}

/// A short, stiff Euler–Bernoulli shaft (200 mm, 100 mm across) with a 10 kg disk at its centre
/// on two equal anisotropic, damped supports: its translation is two uncoupled damped
/// oscillators, Y on 2k_yy, 2c and Z on 2k_zz, 2c, of the total mass (the disk's and the
/// shaft's). The shaft's 48EI/L³ ≈ 5.9e9 N/m is ~2e5 × the supports' stiffness: the rigid
/// closed form holds to a few 1e-6 in frequency (tests/it/general.rs).
const JEFFCOTT: &str = "use std::materials::steel
    rotor j {
        node a at 0 mm
        node mid at 100 mm
        node b at 200 mm
        shaft a -> b { diameter: 100 mm, material: steel, elements: 2, theory: euler_bernoulli }
        disk d at mid { mass: 10 kg, ip: 0.2 kg*m^2, id: 0.1 kg*m^2 }
        bearing l at a { kyy: 1e4 N/m, kzz: 2.5e4 N/m, cyy: 100 N*s/m, czz: 100 N*s/m }
        bearing r at b { kyy: 1e4 N/m, kzz: 2.5e4 N/m, cyy: 100 N*s/m, czz: 100 N*s/m }
    }";

const KYY: f64 = 1e4;
const KZZ: f64 = 2.5e4;
const C: f64 = 100.0;

fn jeffcott_mass(m: &Model) -> f64 {
    let e = &m.rotors[0].shaft[0];
    10.0 + e.material.rho * std::f64::consts::PI * (e.outer_diameter / 2.0).powi(2) * 0.2
}

/// The impulse response of a damped oscillator m, k, c from rest: x(t) = (J/m) e^{−σt}
/// sin(ω_d t)/ω_d, σ = c/2m, ω_d = √(k/m − σ²) (any vibration text, e.g. Inman, *Engineering
/// Vibration*, §3.2).
fn oscillator(j: f64, m: f64, k: f64, c: f64, t: f64) -> f64 {
    let sigma = c / (2.0 * m);
    let wd = (k / m - sigma * sigma).sqrt();
    j / m * (-sigma * t).exp() * (wd * t).sin() / wd
}

/// Goal: the free decay of an anisotropic rotor at rest is the closed form's two uncoupled
/// damped oscillators. An impact J at 45° between Y and Z on the rigid translation (J/√2 in
/// each direction: J(1 + j)/√2 on Z, its conjugate on Z̄) gives Y(t) and Z(t) at the disk each an oscillator's impulse
/// response, with ω_y = √(2k_yy/m) and ω_z = √(2k_zz/m). Tolerance 1e-4 of the peak over two
/// seconds (about 10 and 15 periods): the shaft's flexibility shifts the frequencies by a few
/// 1e-6, a phase error of ~1e-4 rad after 15 periods; the modal stepper is exact for a free
/// decay.
#[test]
fn anisotropic_jeffcott_impulse_is_two_uncoupled_damped_oscillators() {
    let m = model(JEFFCOTT);
    let rotor = &m.rotors[0];
    let mass = jeffcott_mass(&m);
    let system = assemble_general(rotor);
    let gm = system.at(0.0);
    let order = BandOrder::of(&[&system.pattern()]);
    let n = system.len();
    let mid = z_index(2);
    let j = 0.1;
    // The impact spread as the rigid translation's momentum, f = (J/m) M r (r: every node's Z
    // moved by e^{jπ/4}, Z̄ by its conjugate, no slopes), so that the initial velocity M⁻¹f is
    // the rigid one J r/m: a point impact would also ring the shaft's own bending modes.
    let direction = c64::new(1.0, 1.0) / 2f64.sqrt();
    let mut rigid = vec![c64::new(0.0, 0.0); n];
    for node in 1..=3 {
        rigid[system.z[z_index(node)]] = direction;
        rigid[system.conj[z_index(node)]] = direction.conj();
    }
    let blow: Vec<c64> = gm.m.mul_vec(&rigid).into_iter().map(|x| x * (j / mass)).collect();
    let initial = state_input_of(Plant::General(&gm, &order), &blow).unwrap();
    let h = 1e-3;
    let zero = vec![c64::new(0.0, 0.0); n];
    let conjugate = Conjugate {
        backward: zero.clone(),
        friction_dof: None,
    };
    let cutoff = rotor::sim::cutoff(h, 0.0);
    let sim = Simulation::general(&gm, &order, 0.0, zero, conjugate, None, None, cutoff).unwrap();
    let mut stepper = Stepper::new(&sim, h, &initial, 0.0).unwrap();
    let probe = stepper.probe(system.z[mid]);
    let y = |t: f64| oscillator(j / 2f64.sqrt(), mass, 2.0 * KYY, 2.0 * C, t);
    let peak = (1..=2000).map(|k| y(k as f64 * h).abs()).fold(0.0, f64::max);
    for k in 1..=2000 {
        stepper.step(0.0);
        let t = k as f64 * h;
        let z = stepper.read(&probe);
        let (y_want, z_want) = (y(t), oscillator(j / 2f64.sqrt(), mass, 2.0 * KZZ, 2.0 * C, t));
        assert_close(z.re, y_want, 1e-4 * peak, &format!("Y at {t} s"));
        assert_close(z.im, z_want, 1e-4 * peak, &format!("Z at {t} s"));
    }
}

/// Goal: a simulated steady state on an anisotropic linear rotor is the `unbalance` study's
/// ellipse. The Jeffcott rotor above at 363 rpm (38 rad/s, between ω_y ≈ 30 and ω_z ≈ 47 rad/s:
/// a backward whirl), 1 g at 100 mm on the disk, run from rest for 4 s (the transient decays as
/// e^{−σt}, σ = 2c/2m ≈ 4.5/s: to ~1e-8 of itself): over the last 0.2 s (more than a revolution)
/// the largest and smallest |Z| at the disk are the orbit's semi-axes. Second method: the
/// `unbalance` study's solve at ±jΩ (docs/theory.md §4.6). Tolerance 2e-5 relative: sampling an
/// ellipse at steps of Ωh = 0.0076 rad misses its extremes by at most (Ωh)²/8 ≈ 7e-6.
#[test]
fn simulated_anisotropic_steady_state_is_the_unbalance_ellipse() {
    let m = model(&format!(
        "{JEFFCOTT}
        study u: unbalance of j {{ at: mid, mass: 1 g, radius: 100 mm, speed: 363 rpm to 373 rpm step 10 rpm,
                                   output: mid }}
        study s: simulate of j {{ speed: 363 rpm, duration: 4 s, window: 0.2 s, start: 4 s, time_step: 0.2 ms,
                                  frame: fixed, initial: rest, output: mid,
                                  unbalance: {{ at: mid, mass: 1 g, radius: 100 mm }} }}"
    ));
    let Ok(StudyResult::Unbalance(u)) = run(&m, study(&m, "u")) else {
        panic!("unbalance")
    };
    let ellipse = u.series[0].ellipse.as_ref().expect("a general rotor's ellipse");
    let (major, minor) = (ellipse.major_m[0], ellipse.minor_m[0]);
    assert_eq!(
        ellipse.whirl[0],
        rotor::analysis::Whirl::Backward,
        "between the criticals"
    );
    let Ok(StudyResult::Simulate(s)) = run(&m, study(&m, "s")) else {
        panic!("simulate")
    };
    let r = &s.recording;
    assert!(r.orbit_y_m.len() >= 1000, "orbit points {}", r.orbit_y_m.len());
    let radii: Vec<f64> = r.orbit_y_m.iter().zip(&r.orbit_z_m).map(|(y, z)| y.hypot(*z)).collect();
    let largest = radii.iter().copied().fold(0.0, f64::max);
    let smallest = radii.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(minor < 0.9 * major, "an ellipse: {major:e} by {minor:e}");
    assert_close(largest, major, 2e-5 * major, "major semi-axis");
    assert_close(smallest, minor, 2e-5 * major, "minor semi-axis");
}

/// Goal: the closed loop with the ER damper's friction on an anisotropic rotor converges in the
/// step (the stepper's friction step with the conjugate compliance). The shipped anisotropic
/// rig's AI run at 2.4 krev/min (Fig. 20's speed; step 0.14 ms, the controller period) against
/// a reference at 1/16 of it: the whirl radius agrees to 1.5 % of the largest at every recorded
/// instant and the controlled mean to 1 % — the isotropic rig's own test
/// (tests/it/sim.rs, `shipped_step_matches_a_sixteen_times_finer_reference`, 1 % at 4.5 krev/min
/// where the damper ends at 0 V). Here the damper sticks after the switch, and the isotropic
/// rig at this speed and step measures 0.95 % (1.24e-7 m of 13 µm, at 2.19 s: the stick onset),
/// the anisotropic one 1.04 %; between recorded points |Z| of an ellipse oscillates at 2Ω,
/// whose linear interpolation adds ~0.3 %.
#[test]
fn anisotropic_closed_loop_with_friction_converges_in_the_step() {
    let text = std::fs::read_to_string(crate::common::repo().join("models/anisotropic_rig.rotor")).unwrap();
    let rig = std::fs::read_to_string(crate::common::repo().join("models/test_rig.rotor")).unwrap();
    let text = text.replace("use \"test_rig.rotor\"::test_rig", &rig);
    let runs = "study coarse: simulate of anisotropic_rig { speed: 2.4 krpm, controller: ai, duration: 3 s, start: 2 s,
                frame: fixed, unbalance: { at: plate, mass: 4 g, radius: 2 mm } }
            study fine: simulate of anisotropic_rig { speed: 2.4 krpm, controller: ai, duration: 3 s, start: 2 s,
                frame: fixed, time_step: 8.75 us, unbalance: { at: plate, mass: 4 g, radius: 2 mm } }";
    let m = model(&format!("{text}\n{runs}\n"));
    let get = |name: &str| match run(&m, study(&m, name)) {
        Ok(StudyResult::Simulate(r)) => *r,
        other => panic!("{name}: {:?}", other.err()),
    };
    let (coarse, fine) = (get("coarse"), get("fine"));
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
            0.015 * largest,
            &format!("whirl radius at {t} s"),
        );
    }
    let (a, b) = (&coarse.summary, &fine.summary);
    let want = b.controlled_mean_whirl_m.unwrap();
    assert_close(a.controlled_mean_whirl_m.unwrap(), want, 0.01 * want, "controlled mean");
    // The orbit is elliptical as it comes (not forced circular): Fig. 20's 13.0 by 9.4 µm
    // before the controller acts (models/anisotropic_rig.rotor), so |Z| varies over a turn.
    let before: Vec<f64> = coarse
        .recording
        .time_s
        .iter()
        .zip(&coarse.recording.whirl_radius_m)
        .filter(|(t, _)| **t > 1.5 && **t < 2.0)
        .map(|(_, r)| *r)
        .collect();
    let (hi, lo) = before
        .iter()
        .fold((0.0_f64, f64::INFINITY), |(h, l), r| (h.max(*r), l.min(*r)));
    assert!(lo < 0.85 * hi, "elliptical whirl before control: {hi:e} … {lo:e}");
}
