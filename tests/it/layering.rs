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
    ("units", &["number", "suggest"]),
    ("resolve", &["diagnostics", "source", "suggest", "syntax"]),
    ("model", &["source"]),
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
    ("numerics", &["assembly"]),
    ("sim", &["assembly", "elements", "model", "numerics"]),
    ("analysis", &["assembly", "elements", "model", "numerics", "sim"]),
    (
        "report",
        &[
            "analysis", "assembly", "check", "model", "number", "numerics", "sim", "units",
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

/// The top-level modules a file names as `crate::X`, up to its first `#[cfg(test)]`.
fn imports(text: &str) -> BTreeSet<String> {
    let code = text.split("#[cfg(test)]").next().unwrap_or("");
    let mut out = BTreeSet::new();
    for (at, _) in code.match_indices("crate::") {
        if code[..at].ends_with(|c: char| c.is_alphanumeric() || c == '_') {
            continue; // e.g. `rotor_crate::`
        }
        let name: String = code[at + 7..]
            .chars()
            .take_while(|c| c.is_ascii_lowercase() || *c == '_')
            .collect();
        if !name.is_empty() {
            out.insert(name);
        }
    }
    out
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
            for import in imports(&text) {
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
        .filter_map(|l| l.strip_prefix("pub mod "))
        .map(|l| l.trim_end_matches(';'))
        .collect();
    let layered: BTreeSet<&str> = ALLOWED.iter().map(|(m, _)| *m).collect();
    assert_eq!(declared, layered);
}
