//! Loading a program: the root file and, depth first, every file it imports. Reading goes through
//! a [`Loader`], so the library itself does no I/O.

use std::collections::BTreeMap;
use std::path::{Component, Path, PathBuf};

use super::scope::Binding;
use super::STDLIB;
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::source::{Origin, SourceId, SourceMap};
use crate::suggest::did_you_mean;
use crate::syntax::{self, ast};

/// Reads files for the compiler: the CLI reads the disk, tests a map in memory.
pub trait Loader {
    fn read(&self, path: &Path) -> std::io::Result<Vec<u8>>;
}

/// Files held in memory by path: for embedding rotor, for tests and for benchmarks.
#[derive(Clone, Debug, Default)]
pub struct MemoryLoader(pub BTreeMap<PathBuf, Vec<u8>>);

impl MemoryLoader {
    /// A loader holding one file.
    pub fn single(path: impl Into<PathBuf>, text: impl Into<Vec<u8>>) -> MemoryLoader {
        MemoryLoader(BTreeMap::from([(path.into(), text.into())]))
    }
}

impl Loader for MemoryLoader {
    fn read(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        self.0
            .get(path)
            .cloned()
            .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"))
    }
}

/// One parsed file and its scope.
#[derive(Debug)]
pub struct Unit {
    pub id: SourceId,
    pub ast: ast::File,
    /// The folder relative imports are resolved from; `None` for stdlib files.
    pub dir: Option<PathBuf>,
    /// Top-level names: items declared here and names bound by `use`.
    pub names: BTreeMap<String, Binding>,
    /// For each `use` of the file (by item index): the file it imports from, once loaded.
    pub imports: BTreeMap<usize, usize>,
}

/// Every file of a compile; `units[i]` belongs to `SourceId(i)`.
#[derive(Debug, Default)]
pub struct Program {
    pub sources: SourceMap,
    pub units: Vec<Unit>,
}

impl Program {
    pub fn root(&self) -> &Unit {
        &self.units[0]
    }
}

/// Load `path` and its imports. `None` when the root itself cannot be read or decoded (the
/// diagnostics say why); otherwise the program, with diagnostics for any broken import or syntax.
pub fn load(path: &Path, loader: &dyn Loader, diags: &Diagnostics) -> Option<Program> {
    let bytes = match loader.read(path) {
        Ok(b) => b,
        Err(e) => {
            diags.push(
                Diagnostic::error(Code::IoRead, format!("cannot read `{}`: {e}", path.display()))
                    .help("check the path; rotor reads .rotor text files"),
            );
            return None;
        }
    };
    let text = match String::from_utf8(bytes) {
        Ok(t) => t,
        Err(e) => {
            diags.push(
                Diagnostic::error(
                    Code::IoNotUtf8,
                    format!(
                        "`{}` is not UTF-8 text (invalid byte at offset {})",
                        path.display(),
                        e.utf8_error().valid_up_to()
                    ),
                )
                .help("rotor reads UTF-8 text; is this the right file?"),
            );
            return None;
        }
    };
    let mut program = Program::default();
    let origin = Origin::Path(normalize(path));
    let dir = path.parent().map(Path::to_path_buf);
    let mut loading = Loading {
        program: &mut program,
        loader,
        diags,
        stack: Vec::new(),
    };
    loading.add(path.display().to_string(), origin, text, dir);
    Some(program)
}

struct Loading<'a> {
    program: &'a mut Program,
    loader: &'a dyn Loader,
    diags: &'a Diagnostics,
    /// Files being loaded, outermost first: an import of one of them is a cycle.
    stack: Vec<usize>,
}

impl Loading<'_> {
    fn add(&mut self, name: String, origin: Origin, text: String, dir: Option<PathBuf>) -> usize {
        let id = self.program.sources.add(name, origin, text);
        let (ast, parse_diags) = syntax::parse(id, &self.program.sources.get(id).text);
        self.diags.extend(parse_diags);
        let index = id.0 as usize;
        let names = super::scope::names(id, &ast, self.diags);
        self.program.units.push(Unit {
            id,
            ast,
            dir,
            names,
            imports: BTreeMap::new(),
        });
        self.stack.push(index);
        let uses: Vec<(usize, ast::UseDecl)> = self.program.units[index]
            .ast
            .items
            .iter()
            .enumerate()
            .filter_map(|(i, item)| match item {
                ast::Item::Use(u) => Some((i, u.clone())),
                _ => None,
            })
            .collect();
        for (item, u) in uses {
            if let Some(target) = self.import(index, &u) {
                self.program.units[index].imports.insert(item, target);
            }
        }
        self.stack.pop();
        index
    }

    /// Load the file a `use` names; `None` (with a diagnostic) when it cannot be had.
    fn import(&mut self, from: usize, u: &ast::UseDecl) -> Option<usize> {
        let (origin, name, dir, text) = match &u.root {
            ast::UseRoot::Std(span) => {
                let (module, text) = self.stdlib_module(u, *span)?;
                (
                    Origin::Stdlib(module),
                    format!("<std>/{module}.rotor"),
                    None,
                    Some(text.to_string()),
                )
            }
            ast::UseRoot::File { path, .. } => {
                if u.path.len() != 1 {
                    let extra = u.path[1].span.to(u.path[u.path.len() - 1].span);
                    self.diags.push(
                        Diagnostic::error(Code::ImportUnknownItem, "a file import names one item")
                            .at(extra, "nothing can be selected inside an item")
                            .help(format!("write `use \"{path}\"::{}`", u.path[0].name)),
                    );
                    return None;
                }
                let full = match &self.program.units[from].dir {
                    Some(dir) => dir.join(path),
                    None => PathBuf::from(path),
                };
                let full = normalize(&full);
                (
                    Origin::Path(full.clone()),
                    full.display().to_string(),
                    full.parent().map(Path::to_path_buf),
                    None,
                )
            }
        };
        if let Some(existing) = self.program.sources.find(&origin) {
            let existing = existing.0 as usize;
            if self.stack.contains(&existing) {
                self.cycle(u, existing);
                return None;
            }
            return Some(existing);
        }
        let text = match text {
            Some(t) => t,
            None => self.read_import(u, &name)?,
        };
        Some(self.add(name, origin, text, dir))
    }

    fn stdlib_module(&mut self, u: &ast::UseDecl, root: crate::source::Span) -> Option<(&'static str, &'static str)> {
        let modules = STDLIB.iter().map(|(m, _)| *m);
        if u.path.len() != 2 {
            let span = u.path.last().map_or(root, |last| root.to(last.span));
            self.diags.push(
                Diagnostic::error(Code::ImportMissing, "a stdlib import names a module and an item")
                    .at(span, "expected `std::MODULE::ITEM`")
                    .help(format!(
                        "for example `use std::materials::steel`; modules: {}",
                        modules.collect::<Vec<_>>().join(", ")
                    )),
            );
            return None;
        }
        let module = &u.path[0];
        match STDLIB.iter().find(|(m, _)| *m == module.name) {
            Some((m, text)) => Some((m, text)),
            None => {
                let help = match did_you_mean(&module.name, modules.clone()) {
                    Some(s) => format!("did you mean `std::{s}`?"),
                    None => format!("the stdlib modules are {}", modules.collect::<Vec<_>>().join(", ")),
                };
                self.diags.push(
                    Diagnostic::error(Code::ImportMissing, format!("no stdlib module `{}`", module.name))
                        .at(module.span, "not a stdlib module")
                        .help(help),
                );
                None
            }
        }
    }

    fn read_import(&mut self, u: &ast::UseDecl, name: &str) -> Option<String> {
        let ast::UseRoot::File { span, .. } = &u.root else {
            return None;
        };
        let (code, problem) = match self.loader.read(Path::new(name)) {
            Ok(bytes) => match String::from_utf8(bytes) {
                Ok(text) => return Some(text),
                Err(_) => (Code::IoNotUtf8, "it is not UTF-8 text".to_string()),
            },
            Err(e) => (Code::ImportMissing, e.to_string()),
        };
        self.diags.push(
            Diagnostic::error(code, format!("cannot import `{name}`: {problem}"))
                .at(*span, "this file")
                .help("a relative path is read from the folder of the importing file; rotor reads UTF-8 text"),
        );
        None
    }

    fn cycle(&mut self, u: &ast::UseDecl, back_to: usize) {
        let start = self.stack.iter().position(|&i| i == back_to).unwrap_or(0);
        let names: Vec<String> = self.stack[start..]
            .iter()
            .chain(std::iter::once(&back_to))
            .map(|&i| self.program.sources.get(SourceId(i as u32)).name.clone())
            .collect();
        let span = match &u.root {
            ast::UseRoot::File { span, .. } | ast::UseRoot::Std(span) => *span,
        };
        self.diags.push(
            Diagnostic::error(Code::ImportCycle, format!("import cycle: {}", names.join(" → ")))
                .at(span, "imports a file that is still being loaded")
                .help("move the shared declarations into a file that both import"),
        );
    }
}

/// `a/./b/../c` → `a/c`, without touching the disk.
fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir if out.file_name().is_some() => {
                out.pop();
            }
            other => out.push(other.as_os_str()),
        }
    }
    out
}
