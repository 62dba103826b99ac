//! Fixture-driven tests. `tests/fixtures/ok/*.rotor` must check clean. Each file of
//! `tests/fixtures/broken/*.rotor` starts with `// expect: CODE` (optionally `at "TEXT"`, the
//! text the diagnostic must underline) and must give that diagnostic, without panicking; its
//! rendered diagnostics are snapshotted (no colour, fixed width, repository-relative path).

use std::path::Path;

use crate::common::{codes, compile_repo, primary_texts, rendered};

/// The `// expect: CODE at "TEXT"` header of a broken fixture.
fn expectation(bytes: &[u8]) -> (String, Option<String>) {
    let text = String::from_utf8_lossy(bytes);
    let line = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("// expect:"))
        .map(str::trim);
    let line = line.unwrap_or_else(|| panic!("a broken fixture starts with `// expect: CODE`"));
    match line.split_once(" at ") {
        Some((code, at)) => {
            // One pair of quotes around TEXT; TEXT itself may start or end with `"`.
            let at = at.trim();
            let text = at.strip_prefix('"').and_then(|t| t.strip_suffix('"')).unwrap_or(at);
            (code.trim().to_string(), Some(text.to_string()))
        }
        None => (line.to_string(), None),
    }
}

/// The fixture's path relative to the repository root, as the compiler is given it.
fn relative(path: &Path) -> String {
    let root = crate::common::repo();
    path.strip_prefix(&root).unwrap_or(path).display().to_string()
}

#[test]
fn ok_fixtures_check_clean() {
    insta::glob!("../fixtures/ok", "*.rotor", |path| {
        let c = compile_repo(&relative(path));
        crate::common::assert_clean(&c);
        assert!(c.model.is_some(), "{} gave no model", path.display());
    });
}

#[test]
fn broken_fixtures_give_their_diagnostic() {
    insta::glob!("../fixtures/broken", "*.rotor", |path| {
        let bytes = std::fs::read(path).expect("fixture readable");
        let (code, at) = expectation(&bytes);
        let c = compile_repo(&relative(path));
        let found = codes(&c);
        let i = found.iter().position(|f| *f == code);
        let i = i.unwrap_or_else(|| panic!("{}: expected {code}, got {found:?}\n{}", path.display(), rendered(&c)));
        if let Some(text) = at {
            let texts = primary_texts(&c);
            let hit = c
                .diagnostics
                .iter()
                .zip(&texts)
                .any(|(d, t)| d.code.as_str() == code && t.as_deref() == Some(text.as_str()));
            assert!(
                hit,
                "{}: {code} should underline {text:?}, underlines {:?}",
                path.display(),
                texts[i]
            );
        }
        let mut settings = insta::Settings::clone_current();
        settings.set_description(String::from_utf8_lossy(&bytes).into_owned());
        settings.set_omit_expression(true);
        settings.bind(|| insta::assert_snapshot!(rendered(&c)));
    });
}

#[test]
fn every_code_has_a_broken_fixture() {
    let dir = crate::common::repo().join("tests/fixtures/broken");
    let mut expected = Vec::new();
    for entry in std::fs::read_dir(dir).expect("fixtures folder") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "rotor") {
            expected.push(expectation(&std::fs::read(&path).expect("readable")).0);
        }
    }
    assert!(expected.len() >= 60, "only {} broken fixtures", expected.len());
    // A root file that cannot be read has no fixture file by definition: `unreadable_root_file`.
    // A study failure comes from running a study, not from checking a file (tests/it/cli.rs), as
    // do the warnings about a run (no study to run, a result's count, mesh and stability) and the matrices'
    // output budget (`rotor matrices`); `rotor fmt`'s codes come from the command
    // (tests/it/fmt.rs); the variant expansion budget needs hundreds of variants, generated in
    // tests/it/hostile.rs rather than committed.
    let covered_by_tests = [
        "rotor::io::read",
        "rotor::study::failed",
        "rotor::study::none",
        "rotor::study::count_capped",
        "rotor::study::coarse_mesh",
        "rotor::study::unstable",
        "rotor::output::too_large",
        "rotor::variant::too_large",
        "rotor::io::write",
        "rotor::fmt::unformatted",
    ];
    let missing: Vec<&str> = rotor::diagnostics::Code::ALL
        .iter()
        .map(|c| c.as_str())
        .filter(|c| !expected.iter().any(|e| e == c) && !covered_by_tests.contains(c))
        .collect();
    assert!(missing.is_empty(), "codes without a broken fixture: {missing:?}");
}

/// A root file that does not exist: `rotor::io::read`, no span (there is no source), and no model.
#[test]
fn unreadable_root_file() {
    let c = compile_repo("tests/fixtures/no_such_file.rotor");
    assert_eq!(codes(&c), vec!["rotor::io::read"]);
    assert!(c.diagnostics[0].primary.is_none() && c.model.is_none());
    insta::assert_snapshot!(rendered(&c));
}

/// An error in a shaft segment is reported alone: no mesh is built from the other segments, so
/// the correct bearing at the broken segment's end is not called off the shaft (issue #12).
#[test]
fn a_broken_first_segment_does_not_cascade() {
    for (fixture, code) in [
        ("field_unknown_first_segment_typo_no_cascade", "rotor::field::unknown"),
        ("name_unknown_first_segment_material_no_cascade", "rotor::name::unknown"),
        (
            "field_out_of_bounds_first_segment_negative_diameter_no_cascade",
            "rotor::field::out_of_bounds",
        ),
    ] {
        let c = compile_repo(&format!("tests/fixtures/broken/{fixture}.rotor"));
        assert_eq!(codes(&c), vec![code], "{fixture}:\n{}", rendered(&c));
    }
}

/// Units written side by side (`kg m^2`, `N s/m`) get the product written with `*` as help.
#[test]
fn a_unit_product_without_star_gets_the_star_in_its_help() {
    for (fixture, written) in [
        ("syntax_unit_product_written_with_a_space", "`0.01 kg*m^2`"),
        ("syntax_unit_product_damping_with_spaces", "`100 N*s/m`"),
    ] {
        let c = compile_repo(&format!("tests/fixtures/broken/{fixture}.rotor"));
        let help = c.diagnostics[0].help.as_deref().unwrap_or("");
        assert!(help.contains(written), "{fixture}: help {help:?}");
    }
}

/// A record left open is reported where the parser stops (the next line), with a second label
/// on the `{` still open and help naming its line.
#[test]
fn an_unclosed_record_points_at_its_brace() {
    let c = compile_repo("tests/fixtures/broken/syntax_record_missing_closing_brace.rotor");
    let d = &c.diagnostics[0];
    let brace = d.secondary.first().expect("a label on the open brace");
    let text = c.sources.get(brace.span.source).text.clone();
    let (start, end) = (brace.span.start as usize, brace.span.end as usize);
    assert_eq!(&text[start..end], "{");
    // The bearing `a`'s record on line 10 of the fixture.
    assert_eq!(text[..start].matches('\n').count() + 1, 10);
    assert!(d.help.as_deref().unwrap_or("").contains("line 10"), "{:?}", d.help);
}
