//! The simulation's truncated modal basis (docs/theory.md §7.2) on refined meshes and generic
//! rotors: mesh and basis-size convergence, a second integrator, the steady state against the
//! `unbalance` closed form, repeated eigenvalues, and every refusal.

use faer::{c64, Mat};
use rotor::analysis::simulate::steady_state;
use rotor::analysis::unbalance::{unbalance, Unbalance};
use rotor::assembly::{assemble, z_index, Frame, FrameMatrices, Matrix, System};
use rotor::elements::er_damper::Contact;
use rotor::numerics::Pencil;
use rotor::sim::closed_loop::{self, Settings};
use rotor::sim::{cutoff, Friction, SimError, Simulation, Stepper};

use super::{assert_close, friction, one_dof, rk4, rpm, simulate_result, ZERO};

use crate::ross;

/// Elements per shaft segment of the rig (free end → damper → left bearing → sensor → disk →
/// right bearing → coupling) for a total of 13 (the shipped mesh), 31, 60 and 120.
const MESHES: [[u32; 6]; 4] = [
    [1, 1, 1, 4, 5, 1],
    [2, 2, 3, 10, 11, 3],
    [5, 5, 6, 19, 20, 5],
    [10, 10, 12, 38, 40, 10],
];

use crate::refined;

/// The shipped rig cut into `mesh` elements, with `extra` declarations appended.
fn refined_rig(mesh: &[u32; 6], extra: &str) -> rotor::model::Model {
    let rig = std::fs::read_to_string(crate::common::repo().join("models/test_rig.rotor")).unwrap();
    crate::common::compile(&format!("{}\n{extra}\n", refined::refined_rig_text(&rig, mesh)))
        .model
        .expect("refined rig compiles")
}

fn rig_system(model: &rotor::model::Model) -> (rotor::model::Rotor, System) {
    let rotor = model.rotors.iter().find(|r| r.name == "test_rig").expect("rig").clone();
    let system = assemble(&rotor);
    (rotor, system)
}

/// Goal: mesh convergence. The AI-controlled run at 4.5 krev/min (Fig. 18, 3 s) on the rig cut
/// into 13, 31, 60 and 120 shaft elements gives the same whirl history: at every recorded
/// instant within 1 % of the largest radius of the finest mesh's, and the same final voltage.
/// Source: the finest mesh as the converged limit (Table 2 of the paper calls 13 converged).
#[test]
fn refined_rig_whirl_history_converges_with_the_mesh() {
    let runs: Vec<_> = MESHES
        .iter()
        .map(|mesh| simulate_result(&refined_rig(mesh, ""), "fig18"))
        .collect();
    let finest = runs.last().expect("runs");
    let largest = finest.recording.whirl_radius_m.iter().fold(0.0_f64, |m, r| m.max(*r));
    for (mesh, run) in MESHES.iter().zip(&runs) {
        let total: u32 = mesh.iter().sum();
        assert_eq!(run.recording.time_s, finest.recording.time_s);
        for (t, (a, b)) in run.recording.time_s.iter().zip(
            run.recording
                .whirl_radius_m
                .iter()
                .zip(&finest.recording.whirl_radius_m),
        ) {
            assert_close(*a, *b, 0.01 * largest, &format!("{total} elements: whirl at {t} s"));
        }
        assert_close(run.summary.final_v_er_v, finest.summary.final_v_er_v, 1.0, "final V_ER");
    }
}

/// Goal: the friction step's guarantees survive truncation, at every mesh. After an impact at
/// node 5 (0.05 N·s) with the damper at 1.5 kV, at rest and at 4.5 krev/min, in the basis the
/// studies use (cut-off at 0.14 ms): (a) the fixed-frame energy never rises by more than round-off
/// (1e-9 of the initial energy) — the friction's work is −F_ER|ΔZ_d| per step and the residual
/// flexibility's energy only falls (docs/theory.md §7.2); (b) every stuck step holds the damper
/// exactly where it is (1e-15 m). Source: passivity and Eq. (8).
#[test]
fn energy_and_exact_stick_hold_at_every_mesh() {
    let h = 1.4e-4;
    for mesh in &MESHES {
        let (_, system) = rig_system(&refined_rig(mesh, ""));
        let fm = system.in_frame(Frame::Fixed);
        let n = fm.len();
        let mut blow = vec![ZERO; n];
        blow[z_index(5)] = c64::new(0.05, 0.0);
        let initial = rotor::sim::simulation::state_input(&fm, &blow).unwrap();
        let (dof, law) = system.coulomb[0].clone();
        for speed in [0.0, rpm(4500.0)] {
            let fr = Some(Friction { dof, law: law.clone() });
            let sim = Simulation::with_cutoff(&fm, speed, vec![ZERO; n], fr, None, cutoff(h, speed)).unwrap();
            let mut stepper = Stepper::new(&sim, h, &initial, 1500.0).unwrap();
            let energy = super::energy(&system, speed);
            let damper = stepper.probe(dof);
            let e0 = energy(&stepper.state());
            let (mut last, mut stuck) = (e0, 0);
            for step in 0..3000 {
                let before = stepper.read(&damper);
                let contact = stepper.step(0.0);
                if contact == Some(Contact::Stick) {
                    stuck += 1;
                    let moved = (stepper.read(&damper) - before).norm();
                    assert!(
                        moved <= 1e-15,
                        "{mesh:?} at {speed} rad/s, step {step}: stuck damper moved {moved:e} m"
                    );
                }
                if step % 10 == 0 {
                    let e = energy(&stepper.state());
                    assert!(
                        e <= last + 1e-9 * e0,
                        "{mesh:?} at {speed} rad/s, step {step}: energy rose {last} → {e}"
                    );
                    last = e;
                }
            }
            assert!(stuck > 100, "{mesh:?}: the damper sticks ({stuck} steps)");
            assert!(last < 0.5 * e0);
        }
    }
}

/// Goal: step convergence at every mesh. The shipped 0.14 ms step against 1/16 of it (whose
/// basis reaches 16× higher) on the AI run at 4.5 krev/min: within 1 % of the largest radius at
/// every recorded instant, and the same final voltage. Source: the finer step as the limit (the
/// shipped-mesh case is `shipped_step_matches_a_sixteen_times_finer_reference`).
#[test]
fn shipped_step_converges_at_every_refined_mesh() {
    let fine = "study fine: simulate of test_rig { speed: 4.5 krpm, controller: ai, duration: 3 s, start: 2 s,
                time_step: 8.75 us, unbalance: { at: plate, mass: 4 g, radius: 2 mm } }";
    for mesh in &MESHES[1..] {
        let model = refined_rig(mesh, fine);
        let (coarse, fine) = (simulate_result(&model, "fig18"), simulate_result(&model, "fine"));
        let largest = fine.recording.whirl_radius_m.iter().fold(0.0_f64, |m, r| m.max(*r));
        let at = |r: &rotor::analysis::simulate::SimulateResult, t: f64| -> f64 {
            let h = &r.recording;
            let i = h.time_s.partition_point(|x| *x <= t).clamp(1, h.time_s.len() - 1);
            let s = (t - h.time_s[i - 1]) / (h.time_s[i] - h.time_s[i - 1]);
            h.whirl_radius_m[i - 1] * (1.0 - s) + h.whirl_radius_m[i] * s
        };
        for t in &coarse.recording.time_s {
            assert_close(
                at(&coarse, *t),
                at(&fine, *t),
                0.01 * largest,
                &format!("{mesh:?}: whirl radius at {t} s"),
            );
        }
        assert_close(
            coarse.summary.final_v_er_v,
            fine.summary.final_v_er_v,
            1.0,
            "final V_ER",
        );
    }
}

/// Goal: the basis is big enough where the cut-off rule puts it. The rig at 31 elements, from
/// the 0 V steady state at 4.5 krev/min with the damper sliding at 0.5 kV, 0.3 s at 0.14 ms, in
/// bases cut at 1/8, 1/4, 1/2, 1 and 2 times `cutoff(h, Ω)`, against the basis of all 2n modes
/// (the limit): the error falls as the basis grows and at the rule's cut-off is below 1e-3 of the
/// largest radius. Source: the all-mode basis (truncation error ∝ (ω/ω_c)², docs/theory.md §7.2).
#[test]
fn basis_size_converges_at_the_cutoff_rule() {
    let (rotor, system) = rig_system(&refined_rig(&MESHES[1], ""));
    let (speed, h) = (rpm(4500.0), 1.4e-4);
    let run = |basis: f64| -> Vec<c64> {
        let fm = system.in_frame(Frame::Rotating);
        let mut force = vec![ZERO; fm.len()];
        force[z_index(rotor.flexible_disks[0].node)] = c64::new(4e-3 * 2e-3 * speed * speed, 0.0);
        let initial = steady_state(&system, speed, Frame::Rotating, &force).unwrap();
        let (dof, law) = system.coulomb[0].clone();
        let sim = Simulation::with_cutoff(&fm, speed, force, Some(Friction { dof, law }), None, basis).unwrap();
        let mut stepper = Stepper::new(&sim, h, &initial, 500.0).unwrap();
        let z = stepper.probe(z_index(rotor.sensors[0].node));
        (0..2000)
            .map(|_| {
                stepper.step(0.0);
                stepper.read(&z)
            })
            .collect()
    };
    let reference = run(f64::INFINITY);
    let largest = reference.iter().fold(0.0_f64, |m, z| m.max(z.norm()));
    let errors: Vec<f64> = [0.125, 0.25, 0.5, 1.0, 2.0]
        .iter()
        .map(|s| {
            let got = run(s * cutoff(h, speed));
            got.iter()
                .zip(&reference)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0, f64::max)
                / largest
        })
        .collect();
    assert!(errors[0] > errors[3], "errors {errors:?}");
    assert!(errors[3] <= 1e-3, "at the rule's cut-off: errors {errors:?}");
    assert!(errors[4] <= 1e-3, "errors {errors:?}");
}

/// ROSS's benchmark rotor at `n` elements with an unbalance (1e-4 kg·m) at its first disk, at
/// 3000 rpm: its system, the force, the output DOF (the second disk's Z) and the closed form.
fn ross_case(n: u32) -> (System, Vec<c64>, usize, f64) {
    let model = crate::common::compile(&ross::ross_rotor(n)).model.expect("ross rotor");
    let rotor = &model.rotors[0];
    let system = assemble(rotor);
    let (s1, s2) = ross::stations(n);
    let speed = rpm(3000.0);
    let mut force = vec![ZERO; system.len()];
    force[z_index(1 + s1)] = c64::new(1e-4 * speed * speed, 0.0);
    let u = Unbalance {
        node: 1 + s1,
        moment: 1e-4,
        output_node: 1 + s2,
        output: "d2".into(),
    };
    let want = unbalance(&system, &u, &[speed], &[0.0]).unwrap().series[0].amplitude_m[0];
    (system, force, z_index(1 + s2), want)
}

/// Goal: the steady part is exactly the `unbalance` closed form in a truncated basis. ROSS's rotor
/// at 10, 50 and 200 elements, unbalance at 3000 rpm, started on the steady state, run 1 s at
/// 0.5 ms in both frames (a basis cut at 1e5 1/s): |Z| at the second disk stays at the `unbalance` study's amplitude to
/// 1e-6 (the residual flexibility is exact at the forcing frequency). Source: the closed form.
#[test]
fn ross_rotor_steady_state_is_the_unbalance_study() {
    let h = 5e-4;
    for n in [10, 50, 200] {
        let (system, force, out, want) = ross_case(n);
        let speed = rpm(3000.0);
        for frame in [Frame::Rotating, Frame::Fixed] {
            let fm = system.in_frame(frame);
            let sim = Simulation::with_cutoff(&fm, speed, force.clone(), None, None, cutoff(h, speed)).unwrap();
            assert!(sim.eigenvalues().len() < 2 * fm.len() || n < 50, "{n}: truncated");
            let initial = steady_state(&system, speed, frame, &force).unwrap();
            let mut stepper = Stepper::new(&sim, h, &initial, 0.0).unwrap();
            let z = stepper.probe(out);
            for k in 0..2000 {
                stepper.step(0.0);
                if k % 20 == 0 {
                    assert_close(
                        stepper.read(&z).norm(),
                        want,
                        1e-6 * want,
                        &format!("{n} elements {frame:?}: |Z|"),
                    );
                }
            }
        }
    }
}

/// Goal: a model far above the dense path simulates, in the basis the spectrum slicing gives
/// (`numerics::slicing`, docs/theory.md §7.2). ROSS's rotor at 1,000 elements (n = 2,002 DOFs; the
/// dense eigenproblem of its 4,004 states took minutes), unbalance at 3000 rpm, fixed frame,
/// started on the steady state, 0.05 s at 0.1 ms: the basis is sliced and truncated (the modes to
/// 4 (π/h + Ω), every one below π/h + Ω counted), and |Z| at the second disk stays at the
/// `unbalance` study's amplitude to 1e-6 at every step — which a missing, doubled or inaccurate
/// retained mode would break (the residual flexibility is exact only for a B-orthogonal basis of
/// accurate modes). Source: the closed form (`unbalance`).
#[test]
fn ross_rotor_at_1000_elements_runs_on_the_sliced_basis() {
    let (system, force, out, want) = ross_case(1000);
    let (speed, h) = (rpm(3000.0), 1e-4);
    let fm = system.in_frame(Frame::Fixed);
    assert!(fm.len() > rotor::sim::modal::DENSE_DOFS);
    let sim = Simulation::with_cutoff(&fm, speed, force.clone(), None, None, cutoff(h, speed)).unwrap();
    let floor = std::f64::consts::PI / h + speed;
    let modes = sim.eigenvalues();
    assert!(
        modes.len() < 100 && modes.iter().all(|l| l.norm() <= 4.0 * floor),
        "{} modes",
        modes.len()
    );
    assert!(
        modes.iter().filter(|l| l.norm() < floor).count() >= 20,
        "the modes below the band"
    );
    let initial = steady_state(&system, speed, Frame::Fixed, &force).unwrap();
    let mut stepper = Stepper::new(&sim, h, &initial, 0.0).unwrap();
    let z = stepper.probe(out);
    for _ in 0..500 {
        stepper.step(0.0);
        assert_close(stepper.read(&z).norm(), want, 1e-6 * want, "1000 elements: |Z|");
    }
}

/// Goal: the transient agrees with a second integrator. ROSS's rotor at 10 elements from rest,
/// unbalance at 3000 rpm in the fixed frame: rotor's stepper (0.1 ms, truncated basis) against
/// the public right-hand-side closure under RK4 at 2 µs (below the stable limit 2.8/|λ|max of the
/// full model) over 0.1 s: within 1e-3 of the largest |Z| at the second disk at every 0.1 ms.
/// 10 elements keep the RK4 reference fast (its step is set by the stiffest mode). Source: RK4.
#[test]
fn ross_rotor_transient_agrees_with_rk4_on_the_closure() {
    let (system, force, out, _) = ross_case(10);
    let (speed, h, fine) = (rpm(3000.0), 1e-4, 50);
    let fm = system.in_frame(Frame::Fixed);
    let n = fm.len();
    let sim = Simulation::with_cutoff(&fm, speed, force, None, None, cutoff(h, speed)).unwrap();
    let full = Simulation::new(&fm, speed, vec![ZERO; n], None, None).unwrap();
    let stiffest = full.eigenvalues().iter().fold(0.0_f64, |m, l| m.max(l.norm()));
    assert!(stiffest * h / fine as f64 <= 2.8, "RK4 stable: |λ|max = {stiffest:e}");
    let mut stepper = Stepper::new(&sim, h, &vec![ZERO; 2 * n], 0.0).unwrap();
    let z = stepper.probe(out);
    let f = sim.rhs(1e-9);
    let mut y = vec![ZERO; 2 * n + 1];
    let (mut worst, mut largest) = (0.0_f64, 0.0_f64);
    for k in 0..1000 {
        for i in 0..fine {
            let hf = h / fine as f64;
            rk4(&f, &mut y, (k * fine + i) as f64 * hf, hf);
        }
        stepper.step(0.0);
        worst = worst.max((y[out] - stepper.read(&z)).norm());
        largest = largest.max(y[out].norm());
    }
    assert!(worst <= 1e-3 * largest, "worst {worst:e} against {largest:e}");
}

/// Newmark's average-acceleration rule (γ = 1/2, β = 1/4: the trapezoidal rule on the
/// second-order system, A-stable and second order; N. M. Newmark, "A method of computation for
/// structural dynamics", *J. Eng. Mech. Div. ASCE* 85 (1959) 67–94) on the banded pencil, from
/// rest under the fixed frame's unbalance Q e^{jΩt}: the displacement at DOF `out` after every
/// `every` steps of h, `steps` steps. Each step solves (4/h² M + 2/h D + K) q₊ = Q(t₊) +
/// M(4/h² q + 4/h q̇ + q̈) + D(2/h q + q̇), i.e. P(2/h) q₊ = …: one factor for the run. It
/// shares nothing with rotor's stepper but the assembled matrices.
fn newmark(fm: &FrameMatrices, speed: f64, force: &[c64], out: usize, h: f64, steps: usize, every: usize) -> Vec<c64> {
    let pencil = Pencil::new(fm);
    let n = pencil.len();
    let mut lu = pencil.workspace();
    pencil
        .factor(c64::new(2.0 / h, 0.0), speed, &mut lu)
        .expect("P(2/h) regular");
    let powers: Vec<[c64; 3]> = pencil.terms().iter().map(|t| t.powers(speed)).collect();
    let t = powers.len();
    let mut scratch = Vec::new();
    // M x (which = 0) or D x (which = 1), band order.
    let mut times = |x: &[c64], which: usize| -> Vec<c64> {
        pencil.products(x, &mut scratch);
        scratch
            .chunks_exact(t)
            .map(|row| row.iter().zip(&powers).map(|(v, p)| p[which] * v).sum())
            .collect()
    };
    let band = |x: &[c64]| -> Vec<c64> { (0..n).map(|p| x[pencil.dof(p)]).collect() };
    let q_force = band(force);
    let (mut q, mut v) = (vec![ZERO; n], vec![ZERO; n]);
    // q̈(0) = M⁻¹Q from rest.
    let mut a = band(&rotor::sim::simulation::state_input(fm, force).unwrap()[n..]);
    let at = pencil.position(out);
    let (c1, c2) = (4.0 / (h * h), 4.0 / h);
    let mut samples = Vec::with_capacity(steps / every);
    for k in 1..=steps {
        let phase = c64::new(0.0, speed * k as f64 * h).exp();
        let inertia: Vec<c64> = (0..n).map(|i| q[i] * c1 + v[i] * c2 + a[i]).collect();
        let damping: Vec<c64> = (0..n).map(|i| q[i] * (2.0 / h) + v[i]).collect();
        let (mi, dd) = (times(&inertia, 0), times(&damping, 1));
        let mut next: Vec<c64> = (0..n).map(|i| q_force[i] * phase + mi[i] + dd[i]).collect();
        lu.solve_in_place(&mut next);
        for i in 0..n {
            let dq = next[i] - q[i];
            let v_next = dq * (2.0 / h) - v[i];
            a[i] = dq * c1 - v[i] * c2 - a[i];
            v[i] = v_next;
            q[i] = next[i];
        }
        if k % every == 0 {
            samples.push(q[at]);
        }
    }
    samples
}

/// Goal: the transient agrees with a second integrator on meshes the dense path does not take.
/// ROSS's rotor at 50 and 200 elements (sliced bases) from rest, unbalance at 3000 rpm in the
/// fixed frame, 1 s: rotor's stepper (0.1 ms, the studies' basis) against Newmark's rule on the
/// banded pencil at 20 and 10 µs, Richardson-extrapolated ((4 x_{h/2} − x_h)/3: the trapezoidal
/// rule's error is even in h, so the extrapolation is fourth order; the two Newmark runs agree
/// to far below the tolerance after it): within 1e-3 of the largest |Z| at the second disk at
/// every 0.1 ms. Source: Newmark (1959), an integrator independent of the modal basis.
#[test]
fn ross_rotor_transient_agrees_with_newmark_on_fine_meshes() {
    let (speed, h, steps) = (rpm(3000.0), 1e-4, 10_000);
    for elements in [50, 200] {
        let (system, force, out, _) = ross_case(elements);
        let fm = system.in_frame(Frame::Fixed);
        let n = fm.len();
        assert!(n > rotor::sim::modal::DENSE_DOFS, "{elements}: the sliced path");
        let coarse = newmark(&fm, speed, &force, out, h / 5.0, 5 * steps, 5);
        let fine = newmark(&fm, speed, &force, out, h / 10.0, 10 * steps, 10);
        let reference: Vec<c64> = coarse.iter().zip(&fine).map(|(c, f)| (f * 4.0 - c) / 3.0).collect();
        let sim = Simulation::with_cutoff(&fm, speed, force, None, None, cutoff(h, speed)).unwrap();
        let mut stepper = Stepper::new(&sim, h, &vec![ZERO; 2 * n], 0.0).unwrap();
        let z = stepper.probe(out);
        let largest = reference.iter().fold(0.0_f64, |m, x| m.max(x.norm()));
        let (mut worst, mut spread) = (0.0_f64, 0.0_f64);
        for (k, want) in reference.iter().enumerate() {
            stepper.step(0.0);
            worst = worst.max((stepper.read(&z) - want).norm());
            spread = spread.max((fine[k] - coarse[k]).norm());
        }
        assert!(
            spread <= 1e-2 * largest,
            "{elements}: the Newmark runs differ by {spread:e}"
        );
        assert!(
            worst <= 1e-3 * largest,
            "{elements}: worst {worst:e} against {largest:e}"
        );
    }
}

/// Goal: repeated eigenvalues are not refused, on the dense path and on the sliced one. Two
/// identical, decoupled copies of the rig (every eigenvalue double) with an impact on the first
/// copy and its damper at 1.5 kV: the first copy moves exactly as the rig alone (1e-6 of the peak
/// at every step for 0.3 s) and the second stays at rest (1e-9 of the peak) — the shipped rig in
/// the basis of all modes (dense), and the rig at 31 elements in the studies' basis at 0.14 ms
/// (2 × 64 DOFs: spectrum slicing, where one Krylov sequence holds one vector of each double
/// eigenvalue and the argument principle's count sends the slicing back for the other,
/// `numerics::slicing`). Source: the single rig's run (decoupled parts do not interact).
#[test]
fn identical_decoupled_parts_are_simulated() {
    let h = 1.4e-4;
    let (_, shipped) = super::rig();
    let (_, refined) = rig_system(&refined_rig(&MESHES[1], ""));
    for (system, basis) in [(shipped, f64::INFINITY), (refined, cutoff(h, 0.0))] {
        let single = system.in_frame(Frame::Fixed);
        let n = single.len();
        let twice = |a: &Matrix| {
            Matrix::from_dense(&Mat::from_fn(2 * n, 2 * n, |i, j| {
                if i / n == j / n {
                    a.get(i % n, j % n)
                } else {
                    0.0
                }
            }))
        };
        let double = FrameMatrices {
            frame: Frame::Fixed,
            m: twice(&single.m),
            c: twice(&single.c),
            g: twice(&single.g),
            k0: twice(&single.k0),
            k1: twice(&single.k1),
            k2: twice(&single.k2),
        };
        assert!(basis.is_infinite() || n > rotor::sim::modal::DENSE_DOFS, "both sliced");
        let (dof, law) = system.coulomb[0].clone();
        let fr = Friction { dof, law };
        let run = |fm: &FrameMatrices, size: usize| -> (Vec<c64>, Vec<c64>) {
            let mut blow = vec![ZERO; size];
            blow[z_index(5)] = c64::new(0.05, 0.0);
            let initial = rotor::sim::simulation::state_input(fm, &blow).unwrap();
            let sim = Simulation::with_cutoff(fm, 0.0, vec![ZERO; size], Some(fr.clone()), None, basis).unwrap();
            let mut stepper = Stepper::new(&sim, h, &initial, 1500.0).unwrap();
            let (a, b) = (stepper.probe(z_index(4)), stepper.probe((z_index(4) + n) % size));
            (0..2000)
                .map(|_| {
                    stepper.step(0.0);
                    (stepper.read(&a), stepper.read(&b))
                })
                .unzip()
        };
        let (alone, _) = run(&single, n);
        let (first, second) = run(&double, 2 * n);
        let peak = alone.iter().fold(0.0_f64, |m, z| m.max(z.norm()));
        for (k, ((a, f), s)) in alone.iter().zip(&first).zip(&second).enumerate() {
            assert!((a - f).norm() <= 1e-6 * peak, "{n} DOFs, step {k}: {a} vs {f}");
            assert!(s.norm() <= 1e-9 * peak, "{n} DOFs, step {k}: the other copy moved {s}");
        }
    }
}

/// Goal: a defective system — the only model refused — is refused with a message that says what
/// to change: a critically damped oscillator (λ = −ω double, one shape) and an undamped free mass
/// (λ = 0 double). Source: their Jordan blocks (closed form).
#[test]
fn defective_systems_are_refused_with_advice() {
    for (c, k) in [(2.0, 1.0), (0.0, 0.0)] {
        let err = Simulation::new(&one_dof(1.0, c, k), 0.0, vec![ZERO], None, None)
            .err()
            .expect("refused");
        assert!(
            matches!(err, SimError::Defective { .. } | SimError::Eigen(_)),
            "{err:?}"
        );
        let text = err.to_string();
        assert!(
            text.contains("defective") && text.contains("add a support") || text.contains("rigid-body"),
            "c = {c}, k = {k}: {text}"
        );
    }
}

/// Goal: an unstable rotor's overflow stops the run with the time and the growing mode, never a
/// NaN in a recording: m = 1, c = −20, k = 1e4 (λ = 10 ± 99.5j grows as e^{10t}) overflows f64
/// (e^{709}) near t = 70.9 s. Source: the closed-form growth rate.
#[test]
fn an_overflowing_run_stops_with_its_cause() {
    let sim = Simulation::new(&one_dof(1.0, -20.0, 1e4), 0.0, vec![ZERO], None, None).unwrap();
    let mut stepper = Stepper::new(&sim, 1e-3, &[c64::new(1.0, 0.0), ZERO], 0.0).unwrap();
    let settings = Settings {
        duration: 100.0,
        start: 100.0,
        output_dof: 0,
        record_every: 100,
        windows: Vec::new(),
        orbit_from: f64::INFINITY,
        every_step: false,
    };
    let err = closed_loop::run(&mut stepper, None, &settings, &mut |_| {}).expect_err("overflow");
    match &err {
        SimError::NotFinite {
            time, growing: Some(l), ..
        } => {
            assert!((time - 70.9).abs() < 0.5, "at {time} s");
            assert_close(l.re, 10.0, 1e-6, "growth rate");
        }
        other => panic!("{other:?}"),
    }
    let text = err.to_string();
    assert!(text.contains("unstable") && text.contains("duration"), "{text}");
}

/// Goal: inputs that cannot give a finite response are refused up front, with what to change: a
/// NaN force, an infinite impulse, a wrong-length state, and exact resonance of an undamped mode
/// with the fixed frame's unbalance (P(jΩ) singular). Source: the inputs.
#[test]
fn unusable_inputs_are_refused_with_advice() {
    let fm = one_dof(1.0, 0.0, 100.0);
    let nan = Simulation::new(&fm, 0.0, vec![c64::new(f64::NAN, 0.0)], None, None)
        .err()
        .expect("NaN force");
    assert!(nan.to_string().contains("not finite"), "{nan}");
    let blow = rotor::sim::simulation::state_input(&fm, &[c64::new(f64::INFINITY, 0.0)]).expect_err("∞");
    assert!(blow.to_string().contains("impulse"), "{blow}");
    let sim = Simulation::new(&fm, 0.0, vec![ZERO], Some(friction(0, 1.0)), None).unwrap();
    let short = Stepper::new(&sim, 1e-3, &[ZERO], 0.0).err().expect("short state");
    assert!(short.to_string().contains("2 entries"), "{short}");
    let resonant = Simulation::new(&fm, 10.0, vec![c64::new(1.0, 0.0)], None, None)
        .err()
        .expect("resonance");
    assert!(matches!(resonant, SimError::Resonant { .. }), "{resonant:?}");
    assert!(resonant.to_string().contains("add damping"), "{resonant}");
}

/// Goal: the set-up refusals kept from before say what to change: a massless DOF, and a step
/// too long for the damper's own dynamics — an isotropic oscillator (ω = 20 rad/s) in the frame
/// turning at Ω = 10 rad/s, where over h = 0.5 s the held force's displacement turns against
/// itself (Re e^{jΩh/2}c ≤ 0), while h = 0.3 s is accepted. Source: the conditions themselves.
#[test]
fn massless_dofs_and_overlong_steps_are_refused_with_advice() {
    let massless = Simulation::new(&one_dof(0.0, 1.0, 1.0), 0.0, vec![ZERO], None, None)
        .err()
        .expect("massless");
    assert!(massless.to_string().contains("give every DOF a mass"), "{massless}");
    let one = |v: f64| Matrix::from_dense(&Mat::from_fn(1, 1, |_, _| v));
    let turning = FrameMatrices {
        frame: Frame::Rotating,
        m: one(1.0),
        c: one(0.0),
        g: one(2.0),
        k0: one(400.0),
        k1: one(0.0),
        k2: one(-1.0),
    };
    let sim = Simulation::new(&turning, 10.0, vec![ZERO], Some(friction(0, 1.0)), None).unwrap();
    assert!(Stepper::new(&sim, 0.3, &[ZERO, ZERO], 1.0).is_ok());
    let long = Stepper::new(&sim, 0.5, &[ZERO, ZERO], 1.0).err().expect("too long");
    assert!(matches!(long, SimError::StepTooLong { .. }), "{long:?}");
    assert!(long.to_string().contains("shorten `time_step`"), "{long}");
}
