//! The command line as a user runs it: exit codes, the JSON machine interfaces, ad-hoc studies.

use std::process::{Command, Output};

use rotor::analysis::modes::modes;
use rotor::assembly::assemble;

use crate::common::{compile_repo, repo};

fn rotor(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rotor"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("the rotor binary runs")
}

fn json(out: &Output) -> serde_json::Value {
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

#[test]
fn check_exit_codes() {
    assert_eq!(
        rotor(&["check", "models/test_rig.rotor", "models/damper_as_bearing.rotor"])
            .status
            .code(),
        Some(0)
    );
    assert_eq!(
        rotor(&["check", "tests/fixtures/broken/unit_mismatch_diameter_in_kg.rotor"])
            .status
            .code(),
        Some(1)
    );
    assert_eq!(
        rotor(&["check", "tests/fixtures/no_such_file.rotor"]).status.code(),
        Some(2)
    );
    assert_eq!(rotor(&["check"]).status.code(), Some(2), "usage error");
}

/// `rotor matrices --format json`: the documented keys, one DOF object per row.
#[test]
fn matrices_json_interface() {
    let out = rotor(&[
        "matrices",
        "models/test_rig.rotor",
        "--frame",
        "fixed",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let v = json(&out);
    assert_eq!(v["frame"], "fixed");
    let n = v["dofs"].as_array().expect("dofs").len();
    assert_eq!(n, 32);
    assert_eq!(v["dofs"][7]["node"], 4);
    assert!(v["dofs"][28]["node"].is_null(), "a plate DOF belongs to no shaft node");
    for m in ["M", "C", "G", "K0", "K1", "K2"] {
        assert_eq!(v[m]["re"].as_array().expect("rows").len(), n, "{m}");
        assert_eq!(v[m]["im"][0].as_array().expect("row").len(), n, "{m}");
    }
}

/// An ad-hoc `rotor modes` gives the same frequencies as the library's `modes` at that speed, in
/// the documented JSON (`speed_rad_s`, `modes[].frequency_hz`, …).
#[test]
fn adhoc_modes_match_the_library() {
    let out = rotor(&[
        "modes",
        "models/test_rig.rotor",
        "--speed",
        "3000rpm",
        "--count",
        "4",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let v = json(&out);
    let omega = 3000.0 * std::f64::consts::TAU / 60.0;
    assert!((v["speed_rad_s"].as_f64().expect("speed") - omega).abs() < 1e-9);
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let expected = modes(&assemble(&model.rotors[0]), omega, 0.0, 4).expect("modes");
    for (m, e) in v["modes"].as_array().expect("modes").iter().zip(&expected.modes) {
        // Same computation; the speeds differ in the last bit (3000 × 2π/60 rounded two ways).
        let f = m["frequency_hz"].as_f64().expect("frequency");
        assert!(
            (f - e.frequency_hz).abs() <= 1e-12 * e.frequency_hz,
            "{f} vs {}",
            e.frequency_hz
        );
        assert!(m["whirl"] == "forward" || m["whirl"] == "backward");
    }
}

/// A flag's value is checked like a field of a study in the file: a length for a speed is a
/// `rotor::unit::mismatch`, exit 1.
#[test]
fn adhoc_values_are_checked() {
    let out = rotor(&[
        "modes",
        "models/test_rig.rotor",
        "--speed",
        "3000mm",
        "--color",
        "never",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("rotor::unit::mismatch"));
}
