//! The open documents: each one's text as the editor has it, and its latest analysis. A document
//! is compiled from that text; its imports come from the disk through the same loader and import
//! policy as `rotor check` (an import that is itself open is read from the editor's text).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;

use rotor::diagnostics::Diagnostic;
use rotor::ide::position::{LineIndex, Position};
use rotor::resolve::{ImportPolicy, Loader, Program, ReadError};

use super::super::Disk;

pub struct Document {
    pub uri: lsp_types::Uri,
    pub text: String,
    pub lines: LineIndex,
    pub diagnostics: Vec<Diagnostic>,
    /// The current program, if the text parsed: hover and definitions need its spans to match.
    pub program: Option<Rc<Program>>,
    /// The latest program whose root file parsed: the names completion offers while the text
    /// being typed does not parse.
    pub parsed: Option<Rc<Program>>,
    /// Every file of the current analysis (spans of diagnostics point into them).
    pub sources: Option<Rc<Program>>,
    /// The URIs this document's diagnostics were last published to (to clear them later).
    pub published: Vec<lsp_types::Uri>,
}

impl Document {
    pub fn offset(&self, pos: Position) -> usize {
        self.lines.offset(&self.text, pos)
    }

    pub fn position(&self, offset: usize) -> Position {
        self.lines.position(&self.text, offset)
    }
}

/// Whether the root file of an analysis parsed (no syntax error in it).
fn root_parsed(a: &rotor::Analysis) -> bool {
    a.program.is_some()
        && !a
            .diagnostics
            .iter()
            .any(|d| d.code.is_syntax() && d.primary.as_ref().is_none_or(|l| l.span.source.0 == 0))
}

/// Open documents by path.
#[derive(Default)]
pub struct Documents {
    pub open: BTreeMap<PathBuf, Document>,
}

impl Documents {
    /// Set a document's text and analyse it again.
    pub fn update(&mut self, uri: lsp_types::Uri, path: PathBuf, text: String) {
        let texts: BTreeMap<PathBuf, String> = self
            .open
            .iter()
            .filter(|(p, _)| **p != path)
            .map(|(p, d)| (p.clone(), d.text.clone()))
            .collect();
        let loader = EditorLoader {
            root: &path,
            text: &text,
            open: &texts,
        };
        let analysis = rotor::analyse(&path, &loader);
        let parsed_now = root_parsed(&analysis);
        let sources = analysis.program.map(Rc::new);
        let program = sources.clone().filter(|_| parsed_now);
        let previous = self.open.remove(&path).and_then(|d| d.parsed);
        self.open.insert(
            path.clone(),
            Document {
                lines: LineIndex::new(&text),
                uri,
                text,
                diagnostics: analysis.diagnostics,
                parsed: program.clone().or(previous),
                program,
                sources,
                published: Vec::new(),
            },
        );
    }
}

/// Reads the root from the editor's text, imports from the disk (or the editor, if open) with
/// the disk loader's checks.
struct EditorLoader<'a> {
    root: &'a Path,
    text: &'a str,
    open: &'a BTreeMap<PathBuf, String>,
}

impl Loader for EditorLoader<'_> {
    fn read(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        if path == self.root {
            return Ok(self.text.as_bytes().to_vec());
        }
        Disk.read(path)
    }

    fn policy(&self) -> ImportPolicy {
        Disk.policy()
    }

    fn read_import(&self, path: &Path, roots: &[PathBuf]) -> Result<Vec<u8>, ReadError> {
        let disk = Disk.read_import(path, roots);
        match (self.open.get(path), disk) {
            // An open file not saved yet is not on the disk; the import's path has passed the
            // policy's checks that need no disk.
            (Some(text), Ok(_)) => Ok(text.as_bytes().to_vec()),
            (Some(text), Err(ReadError::Io(e))) if e.kind() == std::io::ErrorKind::NotFound => {
                Ok(text.as_bytes().to_vec())
            }
            (_, disk) => disk,
        }
    }
}
