//! `rotor fmt`: the shipped models and the docs' examples are in the canonical layout, and
//! formatting keeps the parse tree and every comment, and is idempotent (on those and on the
//! deliberately messy inputs of tests/fixtures/fmt); the command's exit codes and diff.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use rotor::format::format_source;
use rotor::source::SourceId;

use crate::common::repo;
use crate::docs::rotor_blocks;

/// Every shipped model text: (where, text).
fn shipped() -> Vec<(String, String)> {
    let mut out = Vec::new();
    for dir in ["models", "stdlib"] {
        let mut paths: Vec<PathBuf> = std::fs::read_dir(repo().join(dir))
            .expect("folder")
            .map(|e| e.expect("entry").path())
            .filter(|p| p.extension().is_some_and(|x| x == "rotor"))
            .collect();
        paths.sort();
        for p in paths {
            out.push((relative(&p), std::fs::read_to_string(&p).expect("readable")));
        }
    }
    let starter = "src/cli/starter.rotor";
    out.push((
        starter.into(),
        std::fs::read_to_string(repo().join(starter)).expect("starter"),
    ));
    let readme = std::fs::read_to_string(repo().join("README.md")).expect("README.md");
    let model = readme
        .split("## What a model looks like\n\n```text\n")
        .nth(1)
        .and_then(|rest| rest.split("```").next())
        .expect("README shows a model");
    out.push(("README.md § What a model looks like".into(), model.to_string()));
    for doc in [
        "README.md",
        "docs/language.md",
        "docs/diagnostics.md",
        "docs/theory.md",
        "docs/validation.md",
    ] {
        let text = std::fs::read_to_string(repo().join(doc)).expect("doc");
        for (line, _, code) in rotor_blocks(&text) {
            out.push((format!("{doc}:{line}"), code));
        }
    }
    out
}

/// The messy inputs: (where, text).
fn messy() -> Vec<(String, String)> {
    folder("tests/fixtures/fmt")
}

/// Every file of a folder of the repository: (where, text).
fn folder(dir: &str) -> Vec<(String, String)> {
    let dir = repo().join(dir);
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("folder")
        .map(|e| e.expect("entry").path())
        .collect();
    paths.sort();
    // Only text files (a broken fixture is binary garbage).
    paths
        .iter()
        .filter_map(|p| Some((relative(p), std::fs::read_to_string(p).ok()?)))
        .collect()
}

fn relative(path: &Path) -> String {
    path.strip_prefix(repo()).unwrap_or(path).display().to_string()
}

fn format(place: &str, text: &str) -> String {
    format_source(text).unwrap_or_else(|d| panic!("{place} does not parse: {d:?}"))
}

/// The syntax tree without its spans (byte offsets move when the layout changes).
fn tree(text: &str) -> String {
    let (file, diagnostics) = rotor::syntax::parse(SourceId(0), text);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let debug = format!("{file:?}");
    let mut out = String::new();
    let mut rest = debug.as_str();
    while let Some(i) = rest.find("Span {") {
        out.push_str(&rest[..i]);
        let close = rest[i..].find('}').expect("a span closes");
        rest = &rest[i + close + 1..];
    }
    out.push_str(rest);
    out
}

/// Every comment of a text in order, `///` doc comments included (the test inputs hold no `//`
/// or `/*` inside an import path).
fn comments(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("//").into_iter().chain(rest.find("/*")).min() {
        let (end, skip) = if rest[i..].starts_with("//") {
            let e = rest[i..].find('\n').map_or(rest.len(), |p| i + p);
            (e, e)
        } else {
            let e = rest[i..].find("*/").map_or(rest.len(), |p| i + p + 2);
            (e, e)
        };
        out.push(rest[i..end].trim_end().to_string());
        rest = &rest[skip..];
    }
    out
}

#[test]
fn shipped_models_and_examples_are_formatted() {
    let texts = shipped();
    assert!(texts.len() >= 25, "only {} texts", texts.len());
    for (place, text) in texts {
        let formatted = format(&place, &text);
        assert!(
            formatted == text,
            "{place} is not in the canonical layout (`rotor fmt` it):\n{}",
            similar::TextDiff::from_lines(&text, &formatted).unified_diff()
        );
    }
}

/// Formatting keeps the tree (spans aside) and the comments, in order, and a second pass
/// changes nothing: on the shipped texts, the messy inputs and the test fixtures that parse.
#[test]
fn formatting_keeps_meaning_and_is_idempotent() {
    let fixtures = ["tests/fixtures/ok", "tests/fixtures/broken"]
        .into_iter()
        .flat_map(folder);
    // The broken fixtures that parse (most break a rule of meaning, not of syntax).
    let fixtures = fixtures.filter(|(p, text)| p.ends_with(".rotor") && format_source(text).is_ok());
    let mut count = 0;
    for (place, text) in shipped().into_iter().chain(messy()).chain(fixtures) {
        count += 1;
        let once = format(&place, &text);
        assert_eq!(tree(&once), tree(&text), "{place}: the tree changed");
        assert_eq!(comments(&once), comments(&text), "{place}: the comments changed");
        assert_eq!(format(&place, &once), once, "{place}: a second pass changes the text");
    }
    assert!(count >= 100, "only {count} texts");
}

#[test]
fn messy_inputs_snapshot() {
    for (place, text) in messy() {
        let name = Path::new(&place)
            .file_stem()
            .expect("name")
            .to_string_lossy()
            .to_string();
        insta::assert_snapshot!(format!("fmt_{name}"), format(&place, &text));
    }
}

#[test]
fn text_that_does_not_parse_gives_the_syntax_diagnostics() {
    let text = "rotor r { node a at }\n";
    let errors = format_source(text).expect_err("does not parse");
    let (_, expected) = rotor::syntax::parse(SourceId(0), text);
    assert_eq!(errors, expected);
    assert_eq!(errors[0].code.as_str(), "rotor::syntax::unexpected");
}

fn rotor(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rotor"))
        .args(args)
        .current_dir(repo())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the rotor binary runs");
    let input = child.stdin.take().expect("stdin");
    if let Some(text) = stdin {
        std::io::Write::write_all(&mut { input }, text.as_bytes()).expect("write stdin");
    } else {
        drop(input);
    }
    child.wait_with_output().expect("rotor ends")
}

/// The issue's done-when: `rotor fmt --check` passes on every shipped model.
#[test]
fn check_passes_on_the_shipped_models() {
    let out = rotor(
        &[
            "fmt",
            "--check",
            "models/test_rig.rotor",
            "models/damper_as_bearing.rotor",
            "models/anisotropic_rig.rotor",
            "models/fluid_film_pedestals.rotor",
            "stdlib/materials.rotor",
            "stdlib/fluids.rotor",
            "src/cli/starter.rotor",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.stdout.is_empty() && out.stderr.is_empty());
}

/// `--check` on a messy file: exit 1, a unified diff on stdout, the code on stderr, the file
/// untouched; `rotor fmt FILE` then rewrites it to `format_source`'s text, and `--check` passes.
#[test]
fn check_then_rewrite() {
    let messy = std::fs::read_to_string(repo().join("tests/fixtures/fmt/messy_rotor.rotor")).expect("fixture");
    let path = "target/fmt-test-rewrite.rotor";
    std::fs::write(repo().join(path), &messy).expect("scratch file");

    let out = rotor(&["fmt", "--check", path], None);
    assert_eq!(out.status.code(), Some(1));
    let diff = String::from_utf8_lossy(&out.stdout);
    assert!(
        diff.starts_with(&format!("--- {path}\n+++ {path} (formatted)\n@@ ")),
        "{diff}"
    );
    assert!(diff.contains("\n-rotor   messy{let d=6mm;let area = pi*d ^ 2/4   // trailing on a let\n"));
    assert!(diff.contains("\n+rotor messy {\n"));
    assert!(String::from_utf8_lossy(&out.stderr).contains("rotor::fmt::unformatted"));
    assert_eq!(
        std::fs::read_to_string(repo().join(path)).expect("file"),
        messy,
        "--check wrote"
    );

    let out = rotor(&["fmt", path], None);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(
        std::fs::read_to_string(repo().join(path)).expect("file"),
        format_source(&messy).expect("parses")
    );
    assert_eq!(rotor(&["fmt", "--check", path], None).status.code(), Some(0));
    std::fs::remove_file(repo().join(path)).expect("remove scratch file");
}

/// No file, or `-`: standard input to standard output.
#[test]
fn standard_input_to_standard_output() {
    let text = "rotor r {node a at 0 m node b at 1 m}\n";
    let expected = "rotor r {\n    node a at 0 m\n    node b at 1 m\n}\n";
    for args in [&["fmt"][..], &["fmt", "-"][..]] {
        let out = rotor(args, Some(text));
        assert_eq!(out.status.code(), Some(0));
        assert_eq!(String::from_utf8_lossy(&out.stdout), expected);
    }
    let out = rotor(&["fmt", "--check", "-"], Some(text));
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("+    node a at 0 m\n"));
}

/// A file that does not parse is never rewritten: its syntax error, exit 1; a missing file: 2.
#[test]
fn errors_leave_files_alone() {
    let path = "target/fmt-test-broken.rotor";
    let broken = "rotor r {  node a at }\n";
    std::fs::write(repo().join(path), broken).expect("scratch file");
    let out = rotor(&["fmt", path], None);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("rotor::syntax::unexpected"));
    assert_eq!(std::fs::read_to_string(repo().join(path)).expect("file"), broken);
    std::fs::remove_file(repo().join(path)).expect("remove scratch file");

    let out = rotor(&["fmt", "tests/fixtures/no_such_file.rotor"], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("rotor::io::read"));
}
