//! Hostile and huge input (issue 13): every input gets a coded diagnostic or a result, within a
//! time and memory budget, without a crash; nothing outside the model's folder is read or shown
//! without the user's flag. The big inputs are generated here, never committed. Each runs the
//! `rotor` binary as a child process under `ulimit -v` (address space) and `timeout` (wall
//! clock): the limits are guards against a hang or a blow-up, not measurements.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use crate::common::{codes, compile, rendered, repo};

/// Address space a child may use (debug build, 2 GiB).
const MEMORY_KB: u64 = 2 << 20;
/// Wall-clock seconds a child may take.
const SECONDS: u64 = 60;

/// A fresh folder for one test's files.
fn folder(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("hostile").join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

/// `rotor ARGS` in `dir`, limited in memory and time, with extra environment variables.
fn limited(dir: &Path, args: &[&str], env: &[(&str, &str)]) -> Output {
    let script = format!("ulimit -v {MEMORY_KB}; exec \"$0\" \"$@\"");
    let mut cmd = Command::new("timeout");
    cmd.args(["-s", "KILL", &SECONDS.to_string(), "sh", "-c", &script])
        .arg(env!("CARGO_BIN_EXE_rotor"))
        .args(args)
        .args(["--color", "never"])
        .current_dir(dir)
        .env_remove("ROTOR_PATH");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("timeout and sh run")
}

/// `rotor check` of `text`, written as `m.rotor` in a fresh folder, under the limits.
fn check_text(test: &str, text: &str) -> Output {
    let dir = folder(test);
    std::fs::write(dir.join("m.rotor"), text).expect("write");
    limited(&dir, &["check", "m.rotor"], &[])
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Exit `code`, `diagnostic` on stderr, no panic (a killed child has no exit code).
fn assert_exit(out: &Output, code: i32, diagnostic: &str) {
    let err = stderr(out);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(out.status.code(), Some(code), "{}", &err[..err.len().min(3000)]);
    assert!(
        err.contains(diagnostic),
        "expected {diagnostic}: {}",
        &err[..err.len().min(3000)]
    );
}

const RIG: &str = "use std::materials::steel
rotor rig {
    node left  at 0 mm
    node right at 400 mm
    shaft left -> right { diameter: 12 mm, material: steel, elements: 4 }
    bearing a at left  { k: 2e7 N/m }
    bearing b at right { k: 2e7 N/m }
}
";

// ── 1. Never crash ───────────────────────────────────────────────────────────────────────────

/// A diagnostic past byte column 65,535 (miette panicked there): the line is clipped around it.
#[test]
fn a_diagnostic_far_along_a_line_is_clipped() {
    let text = format!(
        "{RIG}/* {} */ study s: modes of rig {{ speed: 3 kg }}\n",
        "x".repeat(70_000)
    );
    let out = check_text("long_line", &text);
    assert_exit(&out, 1, "rotor::unit::mismatch");
    let shown = stderr(&out);
    assert!(shown.len() < 4000, "the excerpt is clipped: {} bytes", shown.len());
    assert!(shown.contains("3 kg") && shown.contains('…'), "{shown}");
    assert!(shown.contains("m.rotor:9:"), "line and column are the file's: {shown}");
    // The same in-process, for the exact diagnostics.
    assert_eq!(codes(&compile(&text)), vec!["rotor::unit::mismatch"]);
}

/// Control characters in the text are shown escaped, never sent raw to the terminal.
#[test]
fn control_characters_are_escaped() {
    let c = compile(&format!(
        "{RIG}study s: modes of rig {{ speed: 3 kg }} // \u{1b}[2J\u{202e}\n"
    ));
    let shown = rendered(&c);
    assert!(!shown.contains('\u{1b}') && !shown.contains('\u{202e}'), "{shown:?}");
    assert!(shown.contains("\\u{1b}[2J"), "{shown}");
}

/// 48 levels of parentheses each holding 255 `^` (a tree 12,000 deep, which overflowed pest's
/// Pratt parser): the operators are counted over the whole expression.
#[test]
fn a_deep_expression_tree_is_refused() {
    let dir = folder("deep_expression");
    let mut e = "2".to_string();
    for _ in 0..48 {
        e = format!("({}{e})", "2^".repeat(255));
    }
    std::fs::write(dir.join("m.rotor"), format!("rotor r {{ let x = {e} }}\n")).expect("write");
    assert_exit(&limited(&dir, &["check", "m.rotor"], &[]), 1, "rotor::syntax::too_deep");
}

/// 10,000 parameters and 10,000 materials, each defined by the next (the checker's recursion
/// overflowed the stack).
#[test]
fn long_reference_chains_are_refused() {
    let dir = folder("chains");
    let lets: String = (0..10_000)
        .map(|i| format!("    let p{i} = p{} + 1 mm\n", i + 1))
        .collect();
    std::fs::write(
        dir.join("lets.rotor"),
        format!("rotor r {{\n{lets}    let p10000 = 1 mm\n}}\n"),
    )
    .expect("write");
    assert_exit(
        &limited(&dir, &["check", "lets.rotor"], &[]),
        1,
        "rotor::name::too_deep",
    );
    let materials: String = (0..10_000)
        .map(|i| format!("material m{i} {{ E: m{}.E, nu: 0.3, rho: 7800 kg/m^3 }}\n", i + 1))
        .collect();
    let text = format!("{materials}material m10000 {{ E: 200 GPa, nu: 0.3, rho: 7800 kg/m^3 }}\n");
    std::fs::write(dir.join("materials.rotor"), text).expect("write");
    assert_exit(
        &limited(&dir, &["check", "materials.rotor"], &[]),
        1,
        "rotor::name::too_deep",
    );
}

/// A sensor averaging over 1e300 ms panicked with a capacity overflow; one averaging over
/// 1e6 s at a 1 ms period is a window of 10⁹ samples, beyond the budget.
#[test]
fn a_huge_sensor_window_is_refused() {
    let model = std::fs::read_to_string(repo().join("models/test_rig.rotor")).expect("the rig");
    let dir = folder("sensor");
    for (name, average, code) in [
        ("scale.rotor", "1e300 ms", "rotor::field::out_of_bounds"),
        ("budget.rotor", "1e6 s", "rotor::study::budget"),
    ] {
        let text = model.replace(
            "sensor gap at sensor",
            &format!("sensor gap at sensor {{ average: {average} }}"),
        );
        assert_ne!(text, model, "the rig's sensor declaration changed: update this test");
        std::fs::write(dir.join(name), text).expect("write");
        let out = limited(&dir, &["check", name], &[]);
        assert_exit(&out, 1, code);
    }
}

/// Output that cannot be written (a full disk) exits 2, without a panic; a full stderr too.
#[test]
fn write_failures_exit_2() {
    let full = || Stdio::from(std::fs::File::create("/dev/full").expect("/dev/full"));
    let out = Command::new(env!("CARGO_BIN_EXE_rotor"))
        .args(["check", "models/test_rig.rotor"])
        .current_dir(repo())
        .stdout(full())
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(!stderr(&out).contains("panicked"));
    let out = Command::new(env!("CARGO_BIN_EXE_rotor"))
        .args(["check", "tests/fixtures/broken/unit_mismatch_diameter_in_kg.rotor"])
        .current_dir(repo())
        .stderr(full())
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    // Help and version are printed by rotor, not by clap (which ignored the failed write).
    for args in [&["--help"][..], &["--version"], &["check", "--help"]] {
        let out = Command::new(env!("CARGO_BIN_EXE_rotor"))
            .args(args)
            .stdout(full())
            .output()
            .expect("runs");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
    }
}

/// `rotor matrices --speed` is a finite speed within the language's bounds: NaN, infinity and
/// 1e308 rpm printed "supports at NaN rpm" and `null` with exit 0.
#[test]
fn a_non_finite_matrices_speed_is_a_usage_error() {
    for speed in ["nan", "inf", "1e308"] {
        let out = Command::new(env!("CARGO_BIN_EXE_rotor"))
            .args([
                "matrices",
                "models/anisotropic_rig.rotor",
                "--frame",
                "fixed",
                "--speed",
                speed,
            ])
            .current_dir(repo())
            .output()
            .expect("runs");
        assert_exit(&out, 2, "not a finite speed");
        assert!(out.stdout.is_empty(), "{speed}");
    }
}

// ── 2. Imports confined ──────────────────────────────────────────────────────────────────────

/// `/etc/passwd`, `..` out of the tree and a symlink leading out are refused, and nothing of
/// the file is shown; `--allow-outside-imports` reads it but, as it does not parse and is no
/// `.rotor` file, still shows none of it.
#[test]
fn imports_stay_in_the_tree() {
    let dir = folder("confined");
    std::fs::create_dir_all(dir.join("model")).expect("mkdir");
    std::fs::write(
        dir.join("secret.rotor"),
        "material secret { E: 1 Pa }\n// the secret text\n",
    )
    .expect("write");
    for (name, target) in [
        ("absolute.rotor", "/etc/passwd"),
        ("dotdot.rotor", "../secret.rotor"),
        ("link.rotor", "link_to_secret.rotor"),
    ] {
        std::fs::write(dir.join("model").join(name), format!("use \"{target}\"::x\n{RIG}")).expect("write");
    }
    std::os::unix::fs::symlink(dir.join("secret.rotor"), dir.join("model/link_to_secret.rotor")).expect("symlink");
    let model = dir.join("model");
    for name in ["absolute.rotor", "dotdot.rotor", "link.rotor"] {
        let out = limited(&model, &["check", name], &[]);
        assert_exit(&out, 1, "rotor::import::refused");
        assert!(!stderr(&out).contains("root:") && !stderr(&out).contains("secret text"));
    }
    let out = limited(&model, &["check", "absolute.rotor", "--allow-outside-imports"], &[]);
    assert_exit(&out, 1, "is not a rotor model");
    assert!(!stderr(&out).contains("root:"), "{}", stderr(&out));
    // A folder of ROTOR_PATH is part of the tree.
    let out = limited(&model, &["check", "dotdot.rotor"], &[("ROTOR_PATH", "..")]);
    assert_exit(&out, 1, "has no `x`");
}

/// A FIFO (which blocked forever), `/dev/zero` (read 2 GB) and a 9 MB file are refused
/// before reading; a non-UTF-8 import is a model error (exit 1), as documented.
#[test]
fn only_regular_small_text_files_are_read() {
    let dir = folder("kinds");
    let fifo = dir.join("pipe.rotor");
    let made = Command::new("mkfifo").arg(&fifo).status().expect("mkfifo runs");
    assert!(made.success());
    std::fs::write(dir.join("big.rotor"), vec![b' '; 9 << 20]).expect("write");
    std::fs::write(dir.join("latin1.rotor"), b"material acier { E: 2e11 Pa } // \xe9\n").expect("write");
    for (name, target) in [("fifo.rotor", "pipe.rotor"), ("big_import.rotor", "big.rotor")] {
        std::fs::write(dir.join(name), format!("use \"{target}\"::x\n{RIG}")).expect("write");
        assert_exit(&limited(&dir, &["check", name], &[]), 1, "rotor::import::refused");
    }
    std::fs::write(dir.join("zero.rotor"), format!("use \"/dev/zero\"::x\n{RIG}")).expect("write");
    let out = limited(&dir, &["check", "zero.rotor", "--allow-outside-imports"], &[]);
    assert_exit(&out, 1, "not a regular file");
    std::fs::write(dir.join("utf8.rotor"), format!("use \"latin1.rotor\"::acier\n{RIG}")).expect("write");
    assert_exit(&limited(&dir, &["check", "utf8.rotor"], &[]), 1, "rotor::io::not_utf8");
    // As the root file: an I/O error.
    assert_exit(&limited(&dir, &["check", "pipe.rotor"], &[]), 2, "not a regular file");
    assert_exit(&limited(&dir, &["check", "big.rotor"], &[]), 2, "rotor::io::read");
}

// ── 3. Outputs safe ──────────────────────────────────────────────────────────────────────────

/// A symlink planted in the output folder is replaced, not followed; the manifest lists the
/// run's files.
#[test]
fn outputs_are_renamed_into_place_with_a_manifest() {
    let dir = folder("outputs");
    let out_dir = dir.join("out");
    std::fs::create_dir_all(&out_dir).expect("mkdir");
    std::fs::write(dir.join("victim"), "precious").expect("write");
    std::os::unix::fs::symlink(dir.join("victim"), out_dir.join("modes.json")).expect("symlink");
    let rig = repo().join("models/test_rig.rotor");
    let rig = rig.to_str().expect("utf-8 path");
    let out = limited(&dir, &["modes", rig, "--speed", "0 rpm", "--out", "out"], &[]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(std::fs::read_to_string(dir.join("victim")).expect("victim"), "precious");
    let meta = std::fs::symlink_metadata(out_dir.join("modes.json")).expect("written");
    assert!(meta.file_type().is_file());
    let manifest: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out_dir.join("rotor-run.json")).expect("manifest")).expect("JSON");
    assert_eq!(
        manifest["files"],
        serde_json::json!(["modes.json", "modes.csv", "modes.svg"])
    );
}

/// `--rotor` with a name the file lacks says so (exit 2), listing the rotors.
#[test]
fn an_unknown_rotor_flag_says_so() {
    let out = limited(
        &repo(),
        &["modes", "models/test_rig.rotor", "--rotor", "test_rig "],
        &[],
    );
    assert_exit(&out, 2, "no rotor \"test_rig \"");
    assert!(stderr(&out).contains("it has: test_rig"));
}

// ── 4. Budgets ───────────────────────────────────────────────────────────────────────────────

/// 20,000 errors: the first 100 shown and the rest counted; the excerpts are built from a line
/// index, so the time is linear in the diagnostics.
#[test]
fn many_diagnostics_are_counted_not_all_shown() {
    let dir = folder("many");
    let bearings: String = (0..20_000)
        .map(|i| format!("    bearing b{i} at left {{ k: 1 kg }}\n"))
        .collect();
    let text = format!(
        "use std::materials::steel\nrotor rig {{\n    node left at 0 mm\n    node right at 400 mm\n    \
         shaft left -> right {{ diameter: 12 mm, material: steel, elements: 4 }}\n{bearings}}}\n"
    );
    std::fs::write(dir.join("m.rotor"), text).expect("write");
    let out = limited(&dir, &["check", "m.rotor"], &[]);
    assert_exit(
        &out,
        1,
        "and 19900 more diagnostics not shown (19900 errors, 0 warnings)",
    );
    assert_eq!(stderr(&out).matches("rotor::unit::mismatch").count(), 100);
}

/// 5,000 variants, each based on the one before (31 s before expansion was made linear).
#[test]
fn a_long_chain_of_variants_checks() {
    let dir = folder("variants");
    let variants: String = (1..5_000)
        .map(|i| {
            format!(
                "rotor v{i} = v{} with {{ bearing a at left {{ k: {i} N/m }} }}\n",
                i - 1
            )
        })
        .collect();
    std::fs::write(
        dir.join("m.rotor"),
        format!("{}{variants}", RIG.replace("rotor rig", "rotor v0")),
    )
    .expect("write");
    let out = limited(&dir, &["check", "m.rotor"], &[]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
}

/// 2,000 variants, each based on the one before and adding a bearing, would expand to two
/// million statements (N²/2), each checked: refused at the budget of 200,000, early.
#[test]
fn a_chain_of_growing_variants_is_refused_at_the_budget() {
    let dir = folder("growing_variants");
    let variants: String = (1..2_000)
        .map(|i| {
            format!(
                "rotor v{i} = v{} with {{ bearing a{i} at left {{ k: {i} N/m }} }}\n",
                i - 1
            )
        })
        .collect();
    std::fs::write(
        dir.join("m.rotor"),
        format!("{}{variants}", RIG.replace("rotor rig", "rotor v0")),
    )
    .expect("write");
    let out = limited(&dir, &["check", "m.rotor"], &[]);
    assert_exit(&out, 1, "rotor::variant::too_large");
    assert_eq!(stderr(&out).matches("rotor::variant::too_large").count(), 1);
}

/// An empty list, and a variant declaring one name twice, are refused.
#[test]
fn empty_lists_and_twice_declared_variant_names_are_refused() {
    let empty = format!(
        "{RIG}study u: unbalance of rig {{ at: left, mass: 1 g, radius: 1 mm, output: left, \
         speed: 0 rpm to 100 rpm step 10 rpm, voltage: [] }}\n"
    );
    assert_exit(&check_text("empty_list", &empty), 1, "rotor::field::out_of_bounds");
    assert_eq!(codes(&compile(&empty)), vec!["rotor::field::out_of_bounds"]);
    let twice = format!(
        "{RIG}rotor v = rig with {{\n    bearing a at left {{ k: 1e7 N/m }}\n    bearing a at left {{ k: 2e7 N/m }}\n}}\n"
    );
    assert_exit(&check_text("twice", &twice), 1, "rotor::name::duplicate");
    assert_eq!(codes(&compile(&twice)), vec!["rotor::name::duplicate"]);
}

// ── 5. Ad-hoc flags are values ───────────────────────────────────────────────────────────────

/// A flag's text is one value of its field: it cannot close the study and inject a `use`.
#[test]
fn a_flag_cannot_inject_declarations() {
    let out = limited(
        &repo(),
        &[
            "modes",
            "models/test_rig.rotor",
            "--speed",
            "3000 rpm } use \"/etc/passwd\"::x //",
        ],
        &[],
    );
    assert_exit(&out, 1, "--speed: expected");
    assert!(stderr(&out).contains("rotor::syntax::unexpected"));
    assert!(!stderr(&out).contains("root:") && !stderr(&out).contains("passwd\"::x"));
    let out = limited(&repo(), &["modes", "models/test_rig.rotor", "--speed", "3000 mm"], &[]);
    assert_exit(&out, 1, "--speed: `speed` expects");
    assert!(!stderr(&out).contains("╭"), "no excerpt for a flag: {}", stderr(&out));
}

// ── 6. Finite or refused ─────────────────────────────────────────────────────────────────────

/// Inputs whose derived quantities would overflow (EI of E = 1e308 Pa, the mass of a 1e300 m
/// disk, a 1e300 N/m bearing, the field across a 1e-300 mm gap) are refused at check time,
/// naming the input.
#[test]
fn out_of_scale_inputs_are_refused_by_name() {
    let model = std::fs::read_to_string(repo().join("models/test_rig.rotor")).expect("the rig");
    let hard = format!("{model}\nmaterial hard {{ E: 1e308 Pa, nu: 0.3, rho: 7800 kg/m^3 }}\n");
    let cases = [
        (hard, "`E`"),
        (model.replacen("k: 3.0e7 N/m", "k: 1e300 N/m", 1), "`k`"),
        (
            model.replacen("outer_radius: 100 mm", "outer_radius: 1e300 m", 1),
            "`outer_radius`",
        ),
        (model.replacen("gap: 1 mm", "gap: 1e-300 mm", 1), "`gap`"),
    ];
    for (text, field) in cases {
        assert_ne!(text, model, "the rig changed: update this test");
        let out = check_text("out_of_scale", &text);
        assert_exit(&out, 1, "rotor::field::out_of_bounds");
        assert!(stderr(&out).contains(&format!("{field} is")), "{}", stderr(&out));
        assert_eq!(codes(&compile(&text)), vec!["rotor::field::out_of_bounds"], "{field}");
    }
}

/// A free-free rotor's FRF at 0 Hz: Z(0) = K is singular (rigid-body motion), and the LU gave a
/// finite but meaningless 1.7e8 m/N with exit 0. Now the study fails, naming the singularity.
#[test]
fn a_singular_frf_is_refused_not_a_number() {
    let dir = folder("free_free");
    let free = RIG
        .lines()
        .filter(|l| !l.contains("bearing"))
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(
        dir.join("m.rotor"),
        format!("{free}\nstudy f: frf of rig {{ input: left, output: right, frequency: 0 Hz to 10 Hz step 5 Hz }}\n"),
    )
    .expect("write");
    let out = limited(&dir, &["run", "m.rotor", "--out", "out"], &[]);
    assert_exit(&out, 1, "rotor::study::failed");
    // The message names the frequency (not a speed) and the rigid-body motion a 0 Hz
    // singularity means.
    let err = stderr(&out).replace(char::is_whitespace, " ");
    assert!(err.contains("singular at 0 Hz"), "{err}");
    assert!(err.contains("free rigid-body motion"), "{err}");
    assert!(
        !dir.join("out/f.json").exists(),
        "nothing is written for a failed study"
    );
}

/// The relative pivot threshold (1e-12 of a column's largest entry) must not call a fine but
/// supported mesh singular at 0 Hz, where Z(0) = K is worst conditioned: a 20,000-element shaft's
/// elements are 12EI/h³ ≈ 2e18 N/m stiff against bearings of 1e6 N/m. The force sits on bearing
/// `l` over a statically determinate shaft, so H(0) there is 1/k = 1e-6 m/N exactly (the shaft
/// carries no load). 1e-6 relative bounds the round-off, which grows with the mesh's condition
/// number (measured: 8e-9 here, 1.4e-7 at 100,000 elements).
#[test]
fn a_fine_supported_mesh_is_not_singular_at_0_hz() {
    let dir = folder("fine_static");
    let text = "material steel { E: 2.11e11 Pa, nu: 0.3, rho: 7810 kg/m^3 }
rotor ross {
    node l at 0 m
    node r at 1.5 m
    shaft l -> r { diameter: 50 mm, material: steel, elements: 20000 }
    bearing a at l { k: 1e6 N/m, c: 2e3 N*s/m }
    bearing b at r { k: 1e6 N/m, c: 2e3 N*s/m }
}
study f: frf of ross { input: l, output: l, frequency: 0 Hz to 1 Hz step 1 Hz }
";
    std::fs::write(dir.join("m.rotor"), text).expect("write");
    let out = limited(&dir, &["run", "m.rotor", "--out", "out"], &[]);
    assert_exit(&out, 0, "");
    let frf: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("out/f.json")).expect("f.json")).expect("JSON");
    let h0 = frf["re_m_per_n"][0].as_f64().expect("H(0)");
    assert!(
        (h0 - 1e-6).abs() < 1e-6 * 1e-6,
        "H(0) = {h0:e} m/N, expected 1/k = 1e-6"
    );
    assert_eq!(frf["im_m_per_n"][0].as_f64(), Some(0.0));
}

/// A file just under the 8 MiB limit, of 144,000 materials (a 53 MB one needed 4.1 GB): checked
/// within the memory and time budget.
#[test]
fn a_file_at_the_size_limit_checks_within_budget() {
    let dir = folder("at_limit");
    let line = |i: usize| format!("material m{i} {{ E: 200 GPa, nu: 0.3, rho: 7800 kg/m^3 }}\n");
    let mut text = String::new();
    let mut i = 0;
    while text.len() + line(i).len() <= rotor::resolve::MAX_FILE_BYTES as usize {
        text.push_str(&line(i));
        i += 1;
    }
    std::fs::write(dir.join("m.rotor"), text).expect("write");
    let out = limited(&dir, &["check", "m.rotor"], &[]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
}

/// Work and output beyond the budgets, refused before anything runs with the estimate: an FRF
/// of 10,000 frequencies on a shaft of 10⁵ elements (2·10⁹ solves, 5·10⁴ numbers of output), an
/// impulse run of 10⁸ steps each kept (2.4 GB), and an unbalance sweep at 10⁴ voltages × 1,000
/// speeds (5·10⁷ numbers; aborted at 4 GB before).
#[test]
fn studies_beyond_the_budgets_are_refused() {
    let long = RIG.replace("elements: 4", "elements: 100000");
    let c = compile(&format!(
        "{long}study f: frf of rig {{ input: left, output: right, frequency: 1 Hz to 10000 Hz step 1 Hz }}\n"
    ));
    assert_eq!(codes(&c), vec!["rotor::study::budget"], "{}", rendered(&c));
    let out = check_text(
        "budget_frf",
        &format!("{long}study f: frf of rig {{ input: left, output: right, frequency: 1 Hz to 10000 Hz step 1 Hz }}\n"),
    );
    assert_exit(&out, 1, "2.0e9 solves (frequencies × DOFs)");
    let model = std::fs::read_to_string(repo().join("models/test_rig.rotor")).expect("the rig");
    let voltages: Vec<String> = (0..10_000).map(|i| format!("{} V", i / 10)).collect();
    let cases = [
        (
            "study i: impulse of test_rig { at: node(5), impulse: 0.05 N*s, duration: 100 s, time_step: 1 us, output: gap }"
                .to_string(),
            "steps kept of one run",
        ),
        (
            format!(
                "study u: unbalance of test_rig {{ at: plate, mass: 4 g, radius: 2 mm, output: gap, \
                 speed: 1 rpm to 1000 rpm step 1 rpm, voltage: [{}] }}",
                voltages.join(", ")
            ),
            "numbers of output (speeds × voltages × 5)",
        ),
    ];
    for (study, what) in cases {
        let text = format!("{model}\n{study}\n");
        assert_exit(&check_text("budget", &text), 1, what);
        assert_eq!(codes(&compile(&text)), vec!["rotor::study::budget"], "{what}");
    }
}

/// `rotor matrices` of the largest mesh the checker accepts (10⁶ FE nodes) built its 1.8 GB of
/// text in memory and aborted when allocating; it is refused before assembly by the output
/// budget, and a 10⁴-element rotor (36 numbers per DOF: 7.2e5) still prints.
#[test]
fn matrices_of_a_huge_mesh_are_refused_before_assembly() {
    let dir = folder("huge_matrices");
    let nodes: String = (0..=10).map(|i| format!("    node x{i} at {} mm\n", 150 * i)).collect();
    let shafts: String = (0..10)
        .map(|i| {
            format!(
                "    shaft x{i} -> x{} {{ diameter: 50 mm, material: steel, elements: 99999 }}\n",
                i + 1
            )
        })
        .collect();
    let text = format!(
        "use std::materials::steel\nrotor big {{\n{nodes}{shafts}    bearing a at x0 {{ k: 1e6 N/m }}\n    \
         bearing b at x10 {{ k: 1e6 N/m }}\n}}\n"
    );
    std::fs::write(dir.join("big.rotor"), &text).expect("write");
    let out = limited(&dir, &["matrices", "big.rotor"], &[]);
    assert_exit(&out, 1, "rotor::output::too_large");
    assert!(stderr(&out).contains("7.2e7 numbers"), "{}", stderr(&out));
    std::fs::write(dir.join("fine.rotor"), RIG.replace("elements: 4", "elements: 10000")).expect("write");
    let out = limited(&dir, &["matrices", "fine.rotor", "--format", "json"], &[]);
    assert_exit(&out, 0, "");
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(json["M"]["size"], 20_002);
}

/// Fifty variants of a rotor of 10⁶ FE nodes: each variant is a whole rotor, checked and kept
/// (165 MB each), and 4 KB of text aborted at 4 GB. The file's rotors together are held to
/// 4·10⁶ FE nodes: one diagnostic, within the memory limit.
#[test]
fn many_variants_of_a_huge_mesh_are_refused() {
    let nodes: String = (0..=10).map(|i| format!("    node x{i} at {} mm\n", 150 * i)).collect();
    let shafts: String = (0..10)
        .map(|i| {
            format!(
                "    shaft x{i} -> x{} {{ diameter: 50 mm, material: steel, elements: 99999 }}\n",
                i + 1
            )
        })
        .collect();
    let variants: String = (1..=50)
        .map(|i| format!("rotor v{i} = big with {{ bearing a at x0 {{ k: {i} N/m }} }}\n"))
        .collect();
    let text = format!(
        "use std::materials::steel\nrotor big {{\n{nodes}{shafts}    bearing a at x0 {{ k: 1e6 N/m }}\n    \
         bearing b at x10 {{ k: 1e6 N/m }}\n}}\n{variants}"
    );
    let out = check_text("huge_variants", &text);
    assert_exit(&out, 1, "rotor::topology::too_large");
    assert_eq!(stderr(&out).matches("rotor::topology::too_large").count(), 1);
}

/// Names of 30,000 characters, one a slip of the other: the suggestion's edit distance held an
/// (n+1)² table (29 GB at 60,000) and aborted. Long words get no suggestion; the error stays.
#[test]
fn a_huge_unknown_name_is_no_blow_up() {
    let long = "a".repeat(30_000);
    let text = RIG.replace("material: steel", &format!("material: {long}y"))
        + &format!("material {long}x {{ E: 2e11 Pa, nu: 0.3, rho: 7800 kg/m^3 }}\n");
    assert_exit(&check_text("long_name", &text), 1, "rotor::name::unknown");
}

/// A rotor of 10⁶ FE nodes (2·10⁶ DOFs): `modes` passed the memory estimate (3.7 GiB, which left
/// out the assembled system) and, under a memory limit, panicked in the allocator (exit 101); `impulse` was refused only
/// after 11 s and 2 GB of assembly. The plans are now measured per DOF (src/analysis/limits.rs)
/// and checked before assembly, against three quarters of the process's `ulimit -v` when that is
/// below 8 GiB: both are refused by name, within the child's 2 GiB and in seconds.
#[test]
fn huge_meshes_are_refused_before_assembly_by_memory() {
    let dir = folder("huge_memory");
    let nodes: String = (0..=10).map(|i| format!("    node x{i} at {} mm\n", 150 * i)).collect();
    let shafts: String = (0..10)
        .map(|i| {
            format!(
                "    shaft x{i} -> x{} {{ diameter: 50 mm, material: steel, elements: 99999 }}\n",
                i + 1
            )
        })
        .collect();
    let text = format!(
        "use std::materials::steel\nrotor big {{\n{nodes}{shafts}    bearing a at x0 {{ k: 1e6 N/m }}\n    \
         bearing b at x10 {{ k: 1e6 N/m }}\n}}\n\
         study m: modes of big {{ speed: 0 rpm, count: 4 }}\n\
         study i: impulse of big {{ at: x5, impulse: 0.01 N*s, duration: 1 ms, time_step: 0.1 ms, output: x5 }}\n"
    );
    std::fs::write(dir.join("big.rotor"), &text).expect("write");
    let started = std::time::Instant::now();
    let out = limited(&dir, &["run", "big.rotor", "--out", "results"], &[]);
    assert_exit(&out, 1, "rotor::study::failed");
    let err = stderr(&out)
        .replace('│', " ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    // modes, 4 modes: 1.25 × (2,500 + 150 × 4) B × 1,999,982 DOFs = 7.2 GiB (measured at 10⁵
    // elements, 6 modes: 3.37 kB a DOF); the limit's budget is 0.75 × 2 GiB.
    assert!(err.contains("would need about 7.2 GiB"), "{err}");
    assert!(
        err.contains("1.5 GiB memory budget (three quarters of this process's address-space limit"),
        "{err}"
    );
    assert_eq!(err.matches("rotor::study::failed").count(), 2, "{err}");
    // Refused before assembly: the assembly alone took 11 s (release build).
    assert!(started.elapsed().as_secs() < SECONDS, "{:?}", started.elapsed());
}

/// A closed stdout (`>&-`): the standard library writes to it as if it succeeded, so a run
/// exited 0 with its output lost; it is a write failure (exit 2, said on stderr). A closed stderr
/// silences the diagnostics without changing the exit code (`2>&-` made a clean check exit 1).
#[test]
fn closed_standard_streams() {
    let sh = |redirect: &str, file: &str| {
        Command::new("sh")
            .arg("-c")
            .arg(format!("exec \"$0\" check {file} --color never {redirect}"))
            .arg(env!("CARGO_BIN_EXE_rotor"))
            .current_dir(repo())
            .env_remove("ROTOR_PATH")
            .output()
            .expect("sh runs")
    };
    let out = sh(">&-", "models/test_rig.rotor");
    assert_exit(&out, 2, "rotor::io::write");
    assert!(
        stderr(&out).contains("cannot write the output to standard output"),
        "{}",
        stderr(&out)
    );
    let out = sh("2>&-", "models/test_rig.rotor");
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("ok"));
    let out = sh("2>&-", "tests/fixtures/broken/unit_mismatch_diameter_in_kg.rotor");
    assert_eq!(out.status.code(), Some(1));
    // Both closed: the failed result is still exit 2, with nothing to say it on.
    assert_eq!(sh(">&- 2>&-", "models/test_rig.rotor").status.code(), Some(2));
}

/// A 70,000-character unknown name was repeated whole in the message and the help; words over
/// 64 characters are clipped in messages, labels and help (the excerpt clips its line already).
#[test]
fn long_names_are_clipped_in_messages() {
    let long = "q".repeat(70_000);
    let text = RIG.replace("material: steel", &format!("material: {long}"));
    let out = check_text("long_message", &text);
    assert_exit(&out, 1, "rotor::name::unknown");
    let err = stderr(&out);
    assert!(err.len() < 4_000, "{} bytes", err.len());
    assert!(
        err.contains(&format!("`{}…{}`", "q".repeat(39), "q".repeat(15))),
        "{err}"
    );
}

/// The line and paragraph separators (U+2028, U+2029), the soft hyphen and the tag characters
/// reached the excerpts raw: a terminal or editor may break the shown line there.
#[test]
fn line_separators_are_escaped_in_excerpts() {
    let c = compile(&format!(
        "{RIG}study s: modes of rig {{ speed: 3 kg }} // a\u{2028}b\u{2029}c\u{ad}d\u{e0041}\n"
    ));
    let shown = rendered(&c);
    for raw in ['\u{2028}', '\u{2029}', '\u{ad}', '\u{e0041}'] {
        assert!(!shown.contains(raw), "{raw:?} in {shown:?}");
    }
    assert!(shown.contains("a\\u{2028}b\\u{2029}c\\u{ad}d\\u{e0041}"), "{shown}");
}

/// `remove a` twice in one variant was accepted: the second is diagnosed, at it.
#[test]
fn a_name_removed_twice_is_diagnosed() {
    let c = compile(&format!("{RIG}rotor v = rig with {{\n    remove a\n    remove a\n}}\n"));
    assert_eq!(codes(&c), vec!["rotor::name::duplicate"], "{}", rendered(&c));
    let shown = rendered(&c);
    assert!(
        shown.contains("`a` is removed twice in variant `v`") && shown.contains("first removed here"),
        "{shown}"
    );
}

/// A material imported but named by no rotor was never checked, so a broken one passed; it is
/// checked where it is declared.
#[test]
fn an_imported_unused_material_is_checked() {
    let dir = folder("unused_import");
    std::fs::write(
        dir.join("parts.rotor"),
        "material soft { E: -5 GPa, nu: 0.3, rho: 7800 kg/m^3 }\n",
    )
    .expect("write");
    std::fs::write(dir.join("m.rotor"), format!("use \"parts.rotor\"::soft\n{RIG}")).expect("write");
    let out = limited(&dir, &["check", "m.rotor"], &[]);
    assert_exit(&out, 1, "rotor::field::out_of_bounds");
    assert!(stderr(&out).contains("parts.rotor"), "{}", stderr(&out));
}

/// 10¹² rpm on the rig (its flexible disk's Ω² K_c swamps the supports) said "not supported at
/// 1000000000000.0 rpm"; the speed has six figures and the message says which limit was met.
#[test]
fn an_unresolvably_high_speed_says_why() {
    let out = Command::new(env!("CARGO_BIN_EXE_rotor"))
        .args([
            "modes",
            "models/test_rig.rotor",
            "--rotor",
            "test_rig",
            "--speed",
            "1e12 rpm",
            "--color",
            "never",
        ])
        .current_dir(repo())
        .env_remove("ROTOR_PATH")
        .output()
        .expect("runs");
    assert_exit(&out, 1, "rotor::study::failed");
    let err = stderr(&out)
        .replace('│', " ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    assert!(err.contains("not supported at 1e12 rpm"), "{err}");
    assert!(
        err.contains("beyond what rotor resolves") && err.contains("10¹² times"),
        "{err}"
    );
}

/// Many studies naming places of a 10⁶-node mesh: each scanned every node for its places
/// (22 ms a study, release build: 5,000 studies about 110 s). The places are gathered once per
/// rotor, so the file checks within the child's time limit.
#[test]
fn many_studies_of_a_huge_mesh_check_quickly() {
    let nodes: String = (0..=10).map(|i| format!("    node x{i} at {} mm\n", 150 * i)).collect();
    let shafts: String = (0..10)
        .map(|i| {
            format!(
                "    shaft x{i} -> x{} {{ diameter: 50 mm, material: steel, elements: 99999 }}\n",
                i + 1
            )
        })
        .collect();
    let studies: String = (0..5_000)
        .map(|i| {
            format!(
                "study f{i}: frf of big {{ input: x5, output: x{}, frequency: 1 Hz to 2 Hz step 1 Hz }}\n",
                i % 11
            )
        })
        .collect();
    let text = format!(
        "use std::materials::steel\nrotor big {{\n{nodes}{shafts}    bearing a at x0 {{ k: 1e6 N/m }}\n    \
         bearing b at x10 {{ k: 1e6 N/m }}\n}}\n{studies}"
    );
    let out = check_text("many_studies", &text);
    assert_exit(&out, 0, "");
    assert!(
        String::from_utf8_lossy(&out.stdout).contains("5000 studies"),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
}
