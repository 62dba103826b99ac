//! The import graph flows one way (ARCHITECTURE.md, "Invariants"): each phase of `src/` may name
//! only the phases below it. Goal: a back-edge (say `sim` reaching into `analysis`, or `check`
//! into `report`) fails here instead of growing silently. Test code (`#[cfg(test)]` modules) is
//! not scanned: a test may build its input with the whole pipeline.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

/// Every top-level module of the library and the modules it may import (besides itself).
const ALLOWED: &[(&str, &[&str])] = &[
    ("source", &[]),
    ("suggest", &[]),
    ("number", &[]),
    ("diagnostics", &["source"]),
    ("syntax", &["diagnostics", "source", "suggest"]),
    ("format", &["diagnostics", "source", "syntax"]),
    ("units", &["number", "suggest"]),
    ("resolve", &["diagnostics", "source", "suggest", "syntax"]),
    ("model", &["source"]),
    ("format", &["diagnostics", "source", "syntax"]),
    (
        "check",
        &[
            "diagnostics",
            "model",
            "number",
            "resolve",
            "source",
            "suggest",
            "syntax",
            "units",
        ],
    ),
    ("elements", &["model", "source"]),
    ("assembly", &["elements", "model", "number", "source"]),
    ("numerics", &["assembly", "number"]),
    ("sim", &["assembly", "elements", "model", "numerics"]),
    (
        "analysis",
        &["assembly", "elements", "model", "number", "numerics", "sim"],
    ),
    (
        "ide",
        &["check", "diagnostics", "number", "resolve", "source", "syntax", "units"],
    ),
    (
        "report",
        &[
            "analysis", "assembly", "check", "elements", "model", "number", "numerics", "sim", "units",
        ],
    ),
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).expect("src is readable") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The top-level modules a file names: `crate::X`, each `X` of a `crate::{X, Y::…}` group, and
/// `super::…::X` chains that climb out of the file's own top-level module (`module` is the file's
/// module path, e.g. `["sim", "modal"]`). The file's test module (`#[cfg(test)]` before `mod`) is
/// not scanned.
fn imports(text: &str, module: &[String]) -> BTreeSet<String> {
    let code = text.split("#[cfg(test)]\nmod ").next().unwrap_or("");
    let word = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    let mut out = BTreeSet::new();
    for (at, _) in code.match_indices("crate::") {
        if code[..at].ends_with(|c: char| c.is_alphanumeric() || c == '_') {
            continue; // e.g. `rotor_crate::`
        }
        let rest = &code[at + 7..];
        match rest.strip_prefix('{') {
            Some(group) => {
                for item in split_top_level(group) {
                    out.insert(word(item.trim()));
                }
            }
            None => drop(out.insert(word(rest))),
        }
    }
    for (at, _) in code.match_indices("super::") {
        if code[..at].ends_with("super::") {
            continue; // counted from the first `super` of the chain
        }
        let mut rest = &code[at..];
        let mut ups = 0;
        while let Some(r) = rest.strip_prefix("super::") {
            ups += 1;
            rest = r;
        }
        if ups >= module.len() {
            out.insert(word(rest));
        }
    }
    out.retain(|m| !m.is_empty() && m != "self");
    out
}

/// The items of a `{…}` group up to its closing brace, split at its top-level commas.
fn split_top_level(group: &str) -> Vec<&str> {
    let (mut items, mut depth, mut from) = (Vec::new(), 0, 0);
    for (i, c) in group.char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => {
                items.push(&group[from..i]);
                return items;
            }
            '}' => depth -= 1,
            ',' if depth == 0 => {
                items.push(&group[from..i]);
                from = i + 1;
            }
            _ => {}
        }
    }
    items
}

/// The module path of a file below `src/`: `sim/modal.rs` → [sim, modal], `sim/mod.rs` → [sim].
fn module_path(src: &Path, file: &Path) -> Vec<String> {
    let relative = file.strip_prefix(src).expect("below src");
    let mut parts: Vec<String> = relative
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts
}

#[test]
fn imports_flow_one_way() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut violations = Vec::new();
    for (module, allowed) in ALLOWED {
        let mut files = Vec::new();
        let dir = src.join(module);
        if dir.is_dir() {
            rust_files(&dir, &mut files);
        } else {
            files.push(src.join(format!("{module}.rs")));
        }
        assert!(!files.is_empty() && files[0].exists(), "module `{module}` not found");
        for file in files {
            let text = fs::read_to_string(&file).expect("readable");
            for import in imports(&text, &module_path(&src, &file)) {
                if import != *module && !allowed.contains(&import.as_str()) {
                    violations.push(format!("{} imports crate::{import}", file.display()));
                }
            }
        }
    }
    assert!(violations.is_empty(), "back-edges:\n{}", violations.join("\n"));
}

/// Goal: the table above names every module of the library, so a new one is placed on purpose.
#[test]
fn every_module_has_a_layer() {
    let lib = fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs")).expect("lib.rs");
    let declared: BTreeSet<&str> = lib
        .lines()
        .filter_map(|l| l.strip_prefix("pub mod ").or(l.strip_prefix("mod ")))
        .map(|l| l.trim_end_matches(';'))
        .collect();
    let layered: BTreeSet<&str> = ALLOWED.iter().map(|(m, _)| *m).collect();
    assert_eq!(declared, layered);
}
