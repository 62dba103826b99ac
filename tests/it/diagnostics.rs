//! The diagnostic registry against its documentation.

/// Every code has an entry in docs/diagnostics.md (a `## rotor::…` heading).
#[test]
fn every_code_is_documented() {
    let doc = std::fs::read_to_string(crate::common::repo().join("docs/diagnostics.md")).expect("docs/diagnostics.md");
    let missing: Vec<&str> = rotor::diagnostics::Code::ALL
        .iter()
        .map(|c| c.as_str())
        .filter(|c| {
            !doc.lines()
                .any(|l| l.trim_start_matches('#').trim().trim_matches('`') == *c)
        })
        .collect();
    assert!(
        missing.is_empty(),
        "codes without an entry in docs/diagnostics.md: {missing:?}"
    );
}

/// Codes are unique and follow `rotor::phase::name`.
#[test]
fn codes_are_unique_and_well_formed() {
    let all: Vec<&str> = rotor::diagnostics::Code::ALL.iter().map(|c| c.as_str()).collect();
    let mut sorted = all.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), all.len());
    for c in all {
        let parts: Vec<&str> = c.split("::").collect();
        assert!(parts.len() == 3 && parts[0] == "rotor", "{c}");
    }
}
