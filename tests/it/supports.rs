//! General supports (docs/language.md § Supports, docs/theory.md §4.6): the coefficient tables'
//! PCHIP interpolation, the complex-coordinate form of a 2×2 support, the matrix form that is
//! isotropic after all, and the refusal of the analyses until the doubled formulation lands.

use rotor::analysis::study::run;
use rotor::model::{Coefficient, Coefficients, SpeedTable, Support};

use crate::common::{assert_clean, compile};

fn table(speeds: &[f64], values: &[f64]) -> SpeedTable {
    SpeedTable {
        speeds: speeds.to_vec(),
        values: values.to_vec(),
    }
}

/// Goal: PCHIP passes through every knot and holds the end values outside the table. Exact
/// (the Hermite basis at t = 0 and 1 is 1 and 0 in floating point).
#[test]
fn table_is_exact_at_the_knots_and_held_outside() {
    let t = table(&[0.0, 100.0, 250.0, 600.0], &[1e7, 1.4e7, 1.3e7, 2e7]);
    for (x, y) in t.speeds.iter().zip(&t.values) {
        assert_eq!(t.at(*x), *y);
    }
    assert_eq!((t.at(-5.0), t.at(1e4)), (1e7, 2e7));
}

/// Goal: PCHIP reproduces linear data (its slopes are then the common secant), on uneven knots,
/// to rounding (1e-12 relative).
#[test]
fn table_reproduces_linear_data() {
    let line = |x: f64| 3e6 + 2.5e4 * x;
    let xs = [0.0, 30.0, 45.0, 200.0, 201.0];
    let t = table(&xs, &xs.map(line));
    for i in 0..=400 {
        let x = i as f64 * 0.5;
        assert!((t.at(x) - line(x)).abs() <= 1e-12 * line(x), "at {x}");
    }
}

/// Goal: the interpolant keeps monotone data monotone and inside the data's range (PCHIP's
/// defining property, Fritsch & Carlson 1980), where a natural cubic spline would overshoot this
/// step-like data; to rounding (1e-15: the Hermite basis sums to 1 only to the last bit).
#[test]
fn table_never_overshoots_monotone_data() {
    let t = table(&[0.0, 1.0, 2.0, 3.0, 4.0], &[0.0, 0.0, 1.0, 1.0, 1.0]);
    let mut last = f64::NEG_INFINITY;
    for i in 0..=400 {
        let y = t.at(i as f64 * 0.01);
        assert!(
            (-1e-15..=1.0 + 1e-15).contains(&y) && y >= last - 1e-15,
            "at step {i}: {y}"
        );
        last = y;
    }
}

/// Goal: interior values are SciPy's. Source: `scipy.interpolate.PchipInterpolator([0, 1, 2],
/// [0, 1, 4])` at 0.5 and 1.5 gives 0.3125 and 2.1875 (SciPy 1.17.1; its knot slopes 0, 1.5, 4
/// are the three-point end formula and the weighted harmonic mean), to 1e-15.
#[test]
fn table_matches_scipy_pchip() {
    let t = table(&[0.0, 1.0, 2.0], &[0.0, 1.0, 4.0]);
    assert!((t.at(0.5) - 0.3125).abs() < 1e-15, "{}", t.at(0.5));
    assert!((t.at(1.5) - 2.1875).abs() < 1e-15, "{}", t.at(1.5));
    // Uneven knots, a local maximum (slope 0 there): SciPy gives 12733333.33333333 at 50 and
    // 14334693.87755102 at 400 (1e-12 relative: SciPy prints 16 digits).
    let uneven = table(&[0.0, 100.0, 250.0, 600.0], &[1e7, 1.4e7, 1.3e7, 2e7]);
    for (x, want) in [(50.0, 12733333.33333333), (400.0, 14334693.87755102)] {
        assert!((uneven.at(x) - want).abs() <= 1e-12 * want, "at {x}: {}", uneven.at(x));
    }
}

fn constant(v: f64) -> Coefficient {
    Coefficient::Constant(v)
}

/// Goal: the complex-coordinate form F = −(k_f Z + k_b Z̄) − (c_f Ż + c_b Ż̄) is the real force
/// −K·[Y, Z] − C·[Ẏ, Ż] (docs/theory.md §4.6). Second method: the 2×2 products, for a support
/// with every coefficient different, at two displacements; to 1e-9 relative.
#[test]
fn complex_form_is_the_real_two_by_two_force() {
    let c = Coefficients {
        kyy: constant(3e7),
        kyz: constant(4e6),
        kzy: constant(-7e6),
        kzz: constant(1e7),
        cyy: constant(2e3),
        cyz: constant(-300.0),
        czy: constant(500.0),
        czz: constant(900.0),
    };
    let [kf, kb, cf, cb] = c.complex_at(0.0);
    // Complex product (a.0 + j a.1)(x + j y).
    let mul = |a: (f64, f64), x: f64, y: f64| (a.0 * x - a.1 * y, a.0 * y + a.1 * x);
    for (y, z, vy, vz) in [(1e-5, -2e-5, 0.3, 0.1), (-4e-6, 7e-6, -0.02, 0.5)] {
        let real = (
            -(3e7 * y + 4e6 * z) - (2e3 * vy - 300.0 * vz),
            -(-7e6 * y + 1e7 * z) - (500.0 * vy + 900.0 * vz),
        );
        let terms = [mul(kf, y, z), mul(kb, y, -z), mul(cf, vy, vz), mul(cb, vy, -vz)];
        let complex = terms.iter().fold((0.0, 0.0), |s, t| (s.0 - t.0, s.1 - t.1));
        let scale = real.0.abs().max(real.1.abs());
        assert!((complex.0 - real.0).abs() <= 1e-9 * scale && (complex.1 - real.1).abs() <= 1e-9 * scale);
    }
}

const SHAFT: &str = "use std::materials::steel
    rotor r {
        node a at 0 mm
        node b at 400 mm
        shaft a -> b { diameter: 20 mm, material: steel, elements: 4 }";

/// Goal: a bearing written in matrix form that is isotropic after all (equal constant direct
/// terms, no cross-coupling) is the isotropic bearing, so it runs on the n-DOF path unchanged.
#[test]
fn isotropic_matrix_form_is_the_isotropic_bearing() {
    let c = compile(&format!(
        "{SHAFT}
        bearing l at a {{ kyy: 1e7 N/m, kzz: 1e7 N/m, c: 300 N*s/m }}
        bearing r at b {{ kyy: 1e7 N/m, kzz: 2e7 N/m }}
    }}"
    ));
    assert_clean(&c);
    let model = c.model.expect("model");
    let bearings = &model.rotors[0].bearings;
    assert_eq!(bearings[0].support, Support::Isotropic { k: 1e7, c: 300.0 });
    assert!(matches!(bearings[1].support, Support::General(_)));
    let general = model.rotors[0].general_support().expect("a general support");
    assert!(general.starts_with("bearing `r`"), "{general}");
}

/// Goal: the time-domain studies run on a rotor with a general support (a pedestal here), on
/// its doubled fixed-frame system (their closed forms and second methods: tests/it/general_sim.rs);
/// a free decay from an impact is finite, starts at zero and has a positive peak.
#[test]
fn time_domain_studies_run_on_general_supports() {
    let c = compile(&format!(
        "{SHAFT}
        pedestal ped at b {{ mass: 20 kg, k: 1e8 N/m, c: 1e3 N*s/m }}
        bearing l at a {{ k: 1e7 N/m, c: 1e3 N*s/m }}
        bearing r at b {{ k: 1e7 N/m, on: ped }}
    }}
    study m: modes of r {{ speed: 0 rpm, count: 4 }}
    study t: impulse of r {{ at: b, impulse: 0.1 N*s, duration: 0.05 s, output: b }}"
    ));
    assert_clean(&c);
    let model = c.model.expect("model");
    let rotor = &model.rotors[0];
    assert_eq!(rotor.bearings[1].on.as_ref().map(|p| p.index), Some(0));
    run(&model, &model.studies[0]).expect("modes run on the general system");
    let Ok(rotor::analysis::study::StudyResult::Impulse(r)) = run(&model, &model.studies[1]) else {
        panic!("impulse runs on the general system")
    };
    let decay = &r.runs[0];
    assert_eq!(decay.y_m[0], 0.0);
    assert!(decay.peak_m > 0.0 && decay.y_m.iter().all(|y| y.is_finite()));
}

/// Goal: passivity is judged between the table speeds too, and without overflow. Source: the
/// review's counter-example — kyy rising 0.38e7 → 0.71e7 N/m over 0…1000 rpm, kzz = 1e7 N/m and a
/// symmetric cross term −0.54e7, −0.71e7, 0.50e7 N/m at 0, 500, 1000 rpm is PSD at the three
/// knots but kyy·kzz < b² near 258 rpm (SciPy's PCHIP agrees); and kyy = kzz = 1e29 N/m with
/// b = 1e30 N/m, at the top of the scale values may have (1e30 in SI, docs/language.md): larger
/// ones, such as 1e200 N/m whose kyy·kzz − b² would be ∞ − ∞, are refused as out of scale.
#[test]
fn pedestal_passivity_is_checked_between_knots_and_at_any_scale() {
    let between = "kyy: table { speed: [0 rpm, 1000 rpm], value: [0.38e7 N/m, 0.71e7 N/m] }, kzz: 1e7 N/m,
        kyz: table { speed: [0 rpm, 500 rpm, 1000 rpm], value: [-0.54e7 N/m, -0.71e7 N/m, 0.50e7 N/m] },
        kzy: table { speed: [0 rpm, 500 rpm, 1000 rpm], value: [-0.54e7 N/m, -0.71e7 N/m, 0.50e7 N/m] }";
    let huge = "kyy: 1e29 N/m, kzz: 1e29 N/m, kyz: 1e30 N/m, kzy: 1e30 N/m";
    for support in [between, huge] {
        let c = compile(&format!(
            "{SHAFT}
            bearing l at a {{ k: 1e7 N/m }}
            pedestal ped at b {{ mass: 20 kg, {support} }}
            bearing r at b {{ k: 1e7 N/m, on: ped }}
        }}"
        ));
        assert_eq!(
            crate::common::codes(&c),
            vec!["rotor::support::not_passive"],
            "{support}"
        );
    }
}
