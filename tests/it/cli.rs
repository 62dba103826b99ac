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

/// `rotor simulate` ad hoc: the documented machine interface — equal-length `time_s`,
/// `whirl_radius_m`, `control_v`, `v_er_v`, and the `summary` — and the same numbers as the
/// shipped `fig18` study it repeats (a deterministic run).
#[test]
fn adhoc_simulate_json_interface() {
    let out = rotor(&[
        "simulate",
        "models/test_rig.rotor",
        "--speed",
        "4.5krpm",
        "--controller",
        "ai",
        "--duration",
        "3s",
        "--start",
        "2s",
        "--unbalance",
        "{ at: plate, mass: 4 g, radius: 2 mm }",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let v = json(&out);
    let len = |k: &str| v[k].as_array().unwrap_or_else(|| panic!("{k}")).len();
    assert!(len("time_s") > 1000);
    for k in ["whirl_radius_m", "control_v", "v_er_v"] {
        assert_eq!(len(k), len("time_s"), "{k}");
    }
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let study = model.studies.iter().find(|s| s.name == "fig18").expect("fig18");
    let Ok(rotor::analysis::study::StudyResult::Simulate(r)) = rotor::analysis::study::run(&model, study) else {
        panic!("fig18 runs");
    };
    // Same computation in two processes; faer's kernels may split sums differently with the
    // allocations' alignment, so the last bits can differ.
    let s = &v["summary"];
    let same = |key: &str, want: f64| {
        let got = s[key].as_f64().unwrap_or_else(|| panic!("{key}"));
        assert!((got - want).abs() <= 1e-9 * want.abs(), "{key}: {got} vs {want}");
    };
    same("final_v_er_v", r.summary.final_v_er_v);
    same(
        "uncontrolled_mean_whirl_m",
        r.summary.uncontrolled_mean_whirl_m.expect("uncontrolled"),
    );
    same(
        "controlled_mean_whirl_m",
        r.summary.controlled_mean_whirl_m.expect("controlled"),
    );
}

/// `rotor impulse` ad hoc: one run per voltage, each with its time history.
#[test]
fn adhoc_impulse_runs_per_voltage() {
    let out = rotor(&[
        "impulse",
        "models/test_rig.rotor",
        "--at",
        "node(5)",
        "--impulse",
        "0.05 N*s",
        "--voltage",
        "[0 kV, 1.5 kV]",
        "--duration",
        "0.2 s",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let v = json(&out);
    let runs = v["runs"].as_array().expect("runs");
    assert_eq!(runs.len(), 2);
    assert_eq!(runs[1]["voltage_v"].as_f64(), Some(1500.0));
    assert_eq!(
        runs[0]["time_s"].as_array().map(Vec::len),
        runs[0]["y_m"].as_array().map(Vec::len)
    );
}

/// A reader that closes the pipe early (`rotor … | head`) ends the output quietly: no panic.
#[test]
fn closed_stdout_is_not_a_crash() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rotor"))
        .args([
            "impulse",
            "models/test_rig.rotor",
            "--at",
            "node(5)",
            "--impulse",
            "0.05 N*s",
        ])
        .args(["--duration", "1 s", "--format", "json"])
        .current_dir(repo())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the rotor binary runs");
    drop(child.stdout.take());
    let out = child.wait_with_output().expect("it exits");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(out.status.code(), Some(0));
}

/// A run that would need more than 2e8 integrator steps is refused with what to change, before
/// any stepping (exit 1), rather than running for hours.
#[test]
fn absurdly_long_runs_are_refused() {
    let out = rotor(&[
        "simulate",
        "models/test_rig.rotor",
        "--speed",
        "4.5krpm",
        "--duration",
        "1000 s",
        "--time_step",
        "1 us",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("lengthen `time_step`"));
}

/// A study that checks but cannot run is a coded diagnostic at the study, with a help line, and
/// exit 1; the file's other studies still run. `unbalance` with V_ER > 0 on the anisotropic rig
/// (a general support and the ER damper's friction: no closed form, `GeneralFriction`) is
/// refused; its modes run.
#[test]
fn a_failing_study_is_a_coded_diagnostic() {
    let read = |p: &str| std::fs::read_to_string(repo().join(p)).expect("model");
    let rig = read("models/test_rig.rotor");
    let rig = &rig[..rig.find("\nstudy ").expect("the rig's studies")];
    let aniso = read("models/anisotropic_rig.rotor").replace("use \"test_rig.rotor\"::test_rig", rig);
    let aniso = &aniso[..aniso
        .find("\n/// The lowest modes at rest")
        .expect("the variant's studies")];
    let path = repo().join("target/cli-test-general.rotor");
    std::fs::write(
        &path,
        format!(
            "{aniso}\nstudy m: modes of anisotropic_rig {{ speed: 0 rpm, count: 2 }}\n\
             study tap: unbalance of anisotropic_rig {{ at: plate, mass: 4 g, radius: 2 mm, \
             speed: 1000 rpm to 1100 rpm step 100 rpm, output: gap, voltage: [1 kV] }}\n"
        ),
    )
    .expect("written");
    let out = rotor(&["run", "target/cli-test-general.rotor", "--out", "target/cli-test-out"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("rotor::study::failed"), "{stderr}");
    assert!(stderr.contains("study `tap` could not run"), "{stderr}");
    assert!(stderr.contains("help:"), "{stderr}");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("study m: modes"),
        "the other study still runs: {stdout}"
    );
    assert!(
        !stderr.contains("study `m` could not run"),
        "the general modes run: {stderr}"
    );
}

/// `rotor matrices` of a rotor with a general support: the rotating frame (the default) is a
/// coded diagnostic that says why and what to use; the fixed frame prints the doubled system,
/// whose JSON keeps the keys "M"…"K2" (complex C and K0) and says `"system": "general"`.
#[test]
fn general_matrices_are_fixed_frame_only() {
    let file = "tests/fixtures/ok/pedestal_supported.rotor";
    let out = rotor(&["matrices", file, "--rotor", "ped"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("rotor::frame::rotating_general"), "{stderr}");
    assert!(
        stderr.contains("periodic in 2Ωt") && stderr.contains("--frame fixed"),
        "{stderr}"
    );
    let out = rotor(&[
        "matrices", file, "--rotor", "ped", "--frame", "fixed", "--format", "json", "--speed", "3000",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let j = json(&out);
    assert_eq!(j["system"], "general");
    // 8 nodes × (Z, ψ, conj Z, conj ψ) + the pedestal's Z, conj Z.
    assert_eq!(j["dofs"].as_array().map(Vec::len), Some(34));
    for key in ["M", "C", "G", "K0", "K1", "K2"] {
        assert!(j[key]["re"].is_array(), "{key}");
    }
    // The oil film's k_b = (kyy − kzz)/2 + j(kzy + kyz)/2 between n1.Z and conj(n1.Z) at 3000 rpm:
    // (3e7 − 1.5e7)/2 = 7.5e6 N/m, imaginary part 0 (kyz = −kzy).
    let near = |x: &serde_json::Value, want: f64| (x.as_f64().expect("a number") - want).abs() <= 1e-9 * want.abs();
    assert!(near(&j["K0"]["re"][0][2], 7.5e6), "{}", j["K0"]["re"][0][2]);
    // k_f = (kyy + kzz)/2 + j(kzy − kyz)/2 = 2.25e7 − 4e6 j plus the shaft's own stiffness.
    assert!(near(&j["K0"]["im"][0][0], -4e6), "{}", j["K0"]["im"][0][0]);
}

/// Goal: `rotor new NAME` writes a starter model that runs as it is, is the Jeffcott rotor its
/// comment describes, and never replaces a file. Source: the Jeffcott closed form
/// f = (1/2π)√(k/m) with k = 48EI/L³ of the simply supported shaft (E = 2.06e11 Pa, d = 20 mm,
/// L = 0.7 m) in series with the two 1e8 N/m bearings, and m = 10 kg + 17/35 of the shaft's
/// mass (Rayleigh); the lowest computed mode at 3000 rpm within 0.5 % (the FE shaft's
/// distributed mass and shear: 0.1 % here).
#[test]
fn new_writes_a_starter_model_that_runs() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("rotor-new");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("starter.rotor");
    let name = dir.join("starter");
    let new = rotor(&["new", name.to_str().expect("utf-8 path")]);
    assert_eq!(new.status.code(), Some(0), "{}", String::from_utf8_lossy(&new.stderr));
    let again = rotor(&["new", file.to_str().expect("utf-8 path")]);
    assert_eq!(again.status.code(), Some(2), "an existing file is refused");
    assert!(String::from_utf8_lossy(&again.stderr).contains("already exists"));

    let out = rotor(&[
        "run",
        file.to_str().expect("utf-8 path"),
        "--format",
        "json",
        "--out",
        dir.join("out").to_str().expect("utf-8"),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(
        out.stderr.is_empty(),
        "no warnings: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v = json(&out);
    let f1 = v["first"]["modes"][0]["frequency_hz"].as_f64().expect("f_n of mode 1");
    let (e, d, l, rho) = (2.06e11, 0.02_f64, 0.7_f64, 7800.0);
    let shaft = 48.0 * e * std::f64::consts::PI * d.powi(4) / 64.0 / l.powi(3);
    let k = 1.0 / (1.0 / shaft + 1.0 / 2e8);
    let m = 10.0 + 17.0 / 35.0 * rho * std::f64::consts::PI * d * d / 4.0 * l;
    let jeffcott = (k / m).sqrt() / std::f64::consts::TAU;
    assert!(
        (f1 / jeffcott - 1.0).abs() < 5e-3,
        "f1 = {f1} Hz, Jeffcott {jeffcott} Hz"
    );
    assert!(v["speeds"]["critical_speeds"].as_array().is_some_and(|c| !c.is_empty()));
}

/// `run --format json`: the studies in the file's order (not by name), each naming its study,
/// kind, rotor and rotor's version, with its speeds also in rpm (the rig's `fig8` sweeps 0 to
/// 10,000 rpm in 100 rpm steps: the rpm values are the file's, exactly).
#[test]
fn run_json_is_in_file_order_and_self_describing() {
    let dir = std::env::temp_dir().join(format!("rotor-json-order-{}", std::process::id()));
    let out = rotor(&[
        "run",
        repo().join("models/test_rig.rotor").to_str().expect("UTF-8 path"),
        "fig11",
        "table1",
        "fig8",
        "--format",
        "json",
        "--out",
        dir.to_str().expect("UTF-8 path"),
    ]);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).expect("UTF-8");
    let at = |name: &str| text.find(&format!("\n  \"{name}\": {{")).expect("every study printed");
    assert!(at("table1") < at("fig8") && at("fig8") < at("fig11"), "{text:.200}");
    let v: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    let fig11 = &v["fig11"];
    assert_eq!(fig11["study"], "fig11");
    assert_eq!(fig11["kind"], "frf");
    assert_eq!(fig11["rotor"], "test_rig");
    assert_eq!(fig11["version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(fig11["speed_rpm"], 0.0);
    let rpm: Vec<f64> = v["fig8"]["speeds_rpm"]
        .as_array()
        .expect("speeds_rpm")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect();
    assert_eq!(rpm.len(), 101);
    assert!(
        rpm.iter().enumerate().all(|(i, &s)| s == 100.0 * i as f64),
        "{:?}",
        &rpm[..5]
    );
}

/// A file written to run from a temporary folder (the test's own, removed at the end).
fn scratch(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rotor-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temporary folder");
    std::fs::write(dir.join("model.rotor"), text).expect("model written");
    dir
}

/// The starter's Jeffcott rotor with one segment left at the default single element.
const COARSE: &str = "use std::materials::steel
rotor j {
    node a at 0 mm
    node m at 350 mm
    node b at 700 mm
    shaft a -> m { diameter: 20 mm, material: steel }
    shaft m -> b { diameter: 20 mm, material: steel, elements: 5 }
    disk d at m { mass: 10 kg, ip: 0.1 kg*m^2, id: 0.05 kg*m^2 }
    bearing l at a { k: 1e8 N/m, c: 100 N*s/m }
    bearing r at b { k: 1e8 N/m, c: 500 N*s/m }
}
";

/// `rotor modes --help` lists the fields of `modes` and no other kind's (issue #12).
#[test]
fn adhoc_help_lists_its_own_kind_only() {
    let help = String::from_utf8(rotor(&["modes", "--help"]).stdout).expect("UTF-8");
    for flag in ["--speed", "--voltage", "--count", "--rotor", "--out", "--format"] {
        assert!(help.contains(flag), "{flag} missing from:\n{help}");
    }
    for flag in ["--frequency", "--impulse", "--controller", "--time_step", "--harmonics"] {
        assert!(!help.contains(flag), "{flag} in `rotor modes --help`:\n{help}");
    }
    let help = String::from_utf8(rotor(&["simulate", "--help"]).stdout).expect("UTF-8");
    assert!(help.contains("--time_step") && help.contains("--controller") && !help.contains("--count"));
    // `--time-step` still answers.
    let out = rotor(&["simulate", "models/test_rig.rotor", "--time-step", "x"]);
    assert!(!String::from_utf8_lossy(&out.stderr).contains("unexpected argument"));
}

/// A required field given no flag is a usage error (exit 2) naming the flag, with no excerpt.
#[test]
fn adhoc_missing_flag_is_named_as_a_flag() {
    let out = rotor(&[
        "frf",
        "models/test_rig.rotor",
        "--input",
        "node(5)",
        "--output",
        "gap",
        "--color",
        "never",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("rotor::field::missing") && err.contains("`rotor frf` needs `--frequency`"),
        "{err}"
    );
    assert!(err.contains("give `--frequency VALUE`"), "{err}");
    assert!(!err.contains("_cli_study") && !err.contains("╭"), "{err}");
}

/// `--out DIR` is created for an ad-hoc command as for `run`; a warning is printed once; a
/// default mesh too coarse for the modes computed, and a `count` above the modes the mesh has,
/// are warned about (exit 0: warnings).
#[test]
fn adhoc_out_warnings_and_mesh_advice() {
    let dir = scratch("adhoc", COARSE);
    let model = dir.join("model.rotor");
    let out_dir = dir.join("new/folder");
    let out = rotor(&[
        "modes",
        model.to_str().expect("UTF-8 path"),
        "--count",
        "1000",
        "--out",
        out_dir.to_str().expect("UTF-8 path"),
        "--color",
        "never",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(out_dir.join("modes.json").is_file() && out_dir.join("rotor-run.json").is_file());
    assert_eq!(err.matches("rotor::study::count_capped").count(), 1, "{err}");
    assert!(err.contains("asks for 1000 modes"), "{err}");
    // Only the defaulted segment `a -> m` is flagged, once.
    assert_eq!(err.matches("rotor::study::coarse_mesh").count(), 1, "{err}");
    assert!(
        err.contains("shaft a -> m has 1 element (the default)") && err.contains("write `elements: "),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The rule's suggestion is enough: with the `elements` it names, the warning is gone and the
/// segment's modes move to within 1 % of a 40-element mesh.
#[test]
fn mesh_advice_suggestion_silences_it() {
    let dir = scratch("advice", COARSE);
    let model = dir.join("model.rotor");
    let run = |text: &str| {
        std::fs::write(&model, text).expect("written");
        rotor(&[
            "modes",
            model.to_str().expect("UTF-8 path"),
            "--count",
            "4",
            "--format",
            "json",
            "--color",
            "never",
        ])
    };
    let out = run(COARSE);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    let n: u32 = err
        .split("write `elements: ")
        .nth(1)
        .and_then(|r| r.split('`').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("a suggestion in:\n{err}"));
    let fixed = COARSE.replace(
        "shaft a -> m { diameter: 20 mm, material: steel }",
        &format!("shaft a -> m {{ diameter: 20 mm, material: steel, elements: {n} }}"),
    );
    let out = run(&fixed);
    assert!(!String::from_utf8_lossy(&out.stderr).contains("coarse_mesh"));
    let freqs = |o: &Output| -> Vec<f64> {
        json(o)["modes"]
            .as_array()
            .expect("modes")
            .iter()
            .map(|m| m["frequency_hz"].as_f64().expect("f"))
            .collect()
    };
    let got = freqs(&out);
    let fine = freqs(&run(&COARSE
        .replace("material: steel }", "material: steel, elements: 40 }")
        .replace("elements: 5", "elements: 40")));
    for (g, f) in got.iter().zip(&fine) {
        assert!((g / f - 1.0).abs() < 0.01, "{got:?} vs {fine:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `rotor run` on a file without studies says so (`rotor::study::none`, a warning, exit 0) and
/// writes nothing.
#[test]
fn run_without_studies_says_so() {
    let dir = scratch("nostudy", "use std::materials::steel\nrotor r {\n    node a at 0 mm\n    node b at 100 mm\n    shaft a -> b { diameter: 10 mm, material: steel }\n    bearing l at a { k: 1e7 N/m }\n    bearing r at b { k: 1e7 N/m }\n}\n");
    let out_dir = dir.join("out");
    let out = rotor(&[
        "run",
        dir.join("model.rotor").to_str().expect("UTF-8 path"),
        "--out",
        out_dir.to_str().expect("UTF-8 path"),
        "--color",
        "never",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        err.contains("rotor::study::none") && err.contains("declares no study"),
        "{err}"
    );
    assert!(err.contains("rotor modes"), "{err}");
    assert!(!out_dir.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// An ad-hoc command compiles the file twice (to find its rotors, then with the study added):
/// the file's own warnings are printed once.
#[test]
fn adhoc_prints_each_warning_once() {
    let out = rotor(&[
        "modes",
        "tests/fixtures/broken/study_outside_table_campbell_beyond_the_bearing_data.rotor",
        "--color",
        "never",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert_eq!(err.matches("rotor::study::outside_table").count(), 1, "{err}");
}

/// Goal: a study that finds a mode with a negative log decrement says so (a warning, exit 0),
/// naming the mode its JSON gives as unstable; a stable rotor's studies do not. Source: the
/// study's own JSON (`log_dec` of each mode), read independently of the warning's text.
#[test]
fn unstable_modes_are_warned_about() {
    let out = rotor(&[
        "run",
        "models/fluid_film_pedestals.rotor",
        "running",
        "--format",
        "json",
        "--color",
        "never",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let modes = json(&out)["running"]["modes"].as_array().expect("modes").clone();
    let first = modes
        .iter()
        .position(|m| m["log_dec"].as_f64().is_some_and(|d| d < 0.0))
        .expect("the oil-film rotor has a negative log decrement at 4000 rpm");
    assert_eq!(err.matches("rotor::study::unstable").count(), 1, "{err}");
    assert!(err.contains(&format!("mode {} (", first + 1)), "{err}");

    let stable = rotor(&["run", "models/test_rig.rotor", "table1", "fig8", "--color", "never"]);
    let err = String::from_utf8_lossy(&stable.stderr);
    assert_eq!(stable.status.code(), Some(0), "{err}");
    assert!(!err.contains("rotor::study::unstable"), "{err}");
}

/// Goal: issue #12's `count: 1000` on the shipped rig runs: every mode the mesh has is reported
/// with the `count_capped` warning (exit 0), not a failed residual check. Bounds: at rest a mesh
/// of n = 36 complex DOFs has at most 36 modes (each standing mode is an eigenvalue pair); more
/// than 28, the count from which the run used to fail; the warning names the JSON's count.
#[test]
fn count_1000_on_the_shipped_rig_reports_every_mode() {
    let out = rotor(&[
        "modes",
        "models/test_rig.rotor",
        "--count",
        "1000",
        "--format",
        "json",
        "--color",
        "never",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let v = json(&out);
    let found = v["modes"].as_array().expect("modes").len();
    assert!(found > 28 && found <= 36, "{found} modes");
    assert!(
        err.contains(&format!(
            "asks for 1000 modes; the mesh of rotor `test_rig` has {found}, all reported"
        )),
        "{err}"
    );
    assert!(!err.contains("residual check"), "{err}");
}
