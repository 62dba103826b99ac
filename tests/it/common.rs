//! Helpers shared by the tests: compiling from memory or from the repository, rendering.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use rotor::diagnostics::render::{render_all, Style};
use rotor::resolve::{Loader, MemoryLoader};
use rotor::Compilation;

/// The repository root.
pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Reads paths relative to the repository root, so diagnostics show the same short path on
/// every machine.
pub struct Repo;

impl Loader for Repo {
    fn read(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        std::fs::read(repo().join(path))
    }

    fn policy(&self) -> rotor::resolve::ImportPolicy {
        repo_policy()
    }
}

/// Imports may come from anywhere in the repository (its root as the search path, as
/// `ROTOR_PATH=.` does for the CLI): fixtures import `../../../models/test_rig.rotor`.
pub fn repo_policy() -> rotor::resolve::ImportPolicy {
    rotor::resolve::ImportPolicy {
        search_path: vec![PathBuf::new()],
        anywhere: false,
    }
}

/// Compile `text` as the file `model.rotor`, with other files `(path, text)` beside it.
pub fn compile_with(text: &str, others: &[(&str, &str)]) -> Compilation {
    let mut files = BTreeMap::new();
    files.insert(PathBuf::from("model.rotor"), text.as_bytes().to_vec());
    for (path, t) in others {
        files.insert(PathBuf::from(path), t.as_bytes().to_vec());
    }
    rotor::compile(Path::new("model.rotor"), &MemoryLoader(files))
}

pub fn compile(text: &str) -> Compilation {
    compile_with(text, &[])
}

/// A repository file, compiled by its path relative to the root.
pub fn compile_repo(path: &str) -> Compilation {
    rotor::compile(Path::new(path), &Repo)
}

/// Diagnostics as users see them, without colour.
pub fn rendered(c: &Compilation) -> String {
    render_all(&c.diagnostics, &c.sources, Style::PLAIN)
}

/// The codes of the diagnostics, in order.
pub fn codes(c: &Compilation) -> Vec<&'static str> {
    c.diagnostics.iter().map(|d| d.code.as_str()).collect()
}

/// The text under each diagnostic's primary label (`None` for a diagnostic without one), in the
/// order of `c.diagnostics`.
pub fn primary_texts(c: &Compilation) -> Vec<Option<String>> {
    c.diagnostics
        .iter()
        .map(|d| d.primary.as_ref().map(|l| c.sources.slice(l.span).to_string()))
        .collect()
}

/// Assert the compile is clean (no errors), showing the diagnostics otherwise.
pub fn assert_clean(c: &Compilation) {
    assert!(!c.has_errors(), "expected no errors, got:\n{}", rendered(c));
}
