//! docs/language.md against the compiler: every ```rotor block is checked (a block tagged
//! ```rotor fails=CODE must give CODE), and the generated reference tables are up to date
//! (`UPDATE_DOCS=1 cargo test` rewrites them).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use rotor::resolve::Loader;

use crate::common::{codes, rendered, repo};

/// A block as if it were the file `docs/example.rotor`; other paths are read from the repository,
/// so a block can import the shipped models (`use "../models/test_rig.rotor"::test_rig`).
struct DocLoader(Vec<u8>);

impl Loader for DocLoader {
    fn read(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        if path == Path::new("docs/example.rotor") {
            Ok(self.0.clone())
        } else {
            std::fs::read(repo().join(path))
        }
    }

    /// The repository is the model's tree (as `ROTOR_PATH=.` makes it for the CLI).
    fn policy(&self) -> rotor::resolve::ImportPolicy {
        crate::common::repo_policy()
    }
}

/// The ```rotor blocks of a Markdown text: (line, info string, code).
pub fn rotor_blocks(markdown: &str) -> Vec<(usize, String, String)> {
    let mut out = Vec::new();
    let mut current: Option<(usize, String, String)> = None;
    for (i, line) in markdown.lines().enumerate() {
        match &mut current {
            None => {
                if let Some(info) = line.trim_start().strip_prefix("```rotor") {
                    current = Some((i + 1, info.trim().to_string(), String::new()));
                }
            }
            Some((_, _, code)) => {
                if line.trim_start().starts_with("```") {
                    out.extend(current.take());
                } else {
                    code.push_str(line);
                    code.push('\n');
                }
            }
        }
    }
    out
}

#[test]
fn language_reference_examples_check() {
    let doc = std::fs::read_to_string(repo().join("docs/language.md")).expect("docs/language.md");
    let blocks = rotor_blocks(&doc);
    assert!(blocks.len() >= 15, "only {} rotor blocks", blocks.len());
    for (line, info, code) in blocks {
        let c = rotor::compile(Path::new("docs/example.rotor"), &DocLoader(code.into_bytes()));
        match info.strip_prefix("fails=") {
            Some(expected) => assert!(
                codes(&c).contains(&expected),
                "docs/language.md:{line}: expected {expected}, got {:?}\n{}",
                codes(&c),
                rendered(&c)
            ),
            None => assert!(
                !c.has_errors(),
                "docs/language.md:{line}: the example does not check:\n{}",
                rendered(&c)
            ),
        }
    }
}

/// Replace the text between `<!-- begin NAME -->` and `<!-- end NAME -->`.
fn with_section(doc: &str, name: &str, body: &str) -> Option<String> {
    let begin = format!("<!-- begin {name} -->\n");
    let end = format!("<!-- end {name} -->");
    let a = doc.find(&begin)? + begin.len();
    let b = a + doc[a..].find(&end)?;
    Some(format!("{}{}{}", &doc[..a], body, &doc[b..]))
}

#[test]
fn generated_tables_are_current() {
    let path: PathBuf = repo().join("docs/language.md");
    let doc = std::fs::read_to_string(&path).expect("docs/language.md");
    let sections = BTreeMap::from([
        ("fields", rotor::report::reference::field_tables()),
        ("units", rotor::report::reference::unit_tables()),
    ]);
    let mut fresh = doc.clone();
    for (name, body) in &sections {
        fresh = with_section(&fresh, name, body)
            .unwrap_or_else(|| panic!("docs/language.md has no `<!-- begin {name} -->` section"));
    }
    if fresh != doc && std::env::var_os("UPDATE_DOCS").is_some() {
        std::fs::write(&path, &fresh).expect("write docs/language.md");
        return;
    }
    assert!(
        fresh == doc,
        "docs/language.md's generated tables are out of date: run `UPDATE_DOCS=1 cargo test generated_tables`"
    );
}
