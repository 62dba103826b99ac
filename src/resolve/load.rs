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

/// The largest file rotor reads (root or import): the test rig is 6 kB, and a parsed file
/// needs about 80 times its size in memory.
pub const MAX_FILE_BYTES: u64 = 8 << 20;

/// Where imports may come from. By default only from the root file's folder and below.
#[derive(Clone, Debug, Default)]
pub struct ImportPolicy {
    /// More folders imports may come from (the CLI's `ROTOR_PATH`): a relative path not found
    /// beside the importing file is looked for in each, in order.
    pub search_path: Vec<PathBuf>,
    /// Imports from anywhere, absolute paths and `..` out of the tree included (the CLI's
    /// `--allow-outside-imports`).
    pub anywhere: bool,
}

/// Why an import could not be read.
#[derive(Debug)]
pub enum ReadError {
    Io(std::io::Error),
    /// A FIFO, a device, a folder: reading it could block or never end.
    NotRegular,
    TooLarge(u64),
    /// The real path (symlinks resolved) lies outside the allowed folders.
    Outside(PathBuf),
}

/// Reads files for the compiler: the CLI reads the disk, tests a map in memory.
pub trait Loader {
    fn read(&self, path: &Path) -> std::io::Result<Vec<u8>>;

    /// Where imports may come from.
    fn policy(&self) -> ImportPolicy {
        ImportPolicy::default()
    }

    /// Read a file that a `use` names, once its path has passed the checks that need no disk.
    /// `roots`: the folders whose trees it must really lie in (empty: anywhere). A loader that
    /// can tell (the disk's) also refuses a symlink leading out, and anything not a regular file.
    fn read_import(&self, path: &Path, roots: &[PathBuf]) -> Result<Vec<u8>, ReadError> {
        let _ = roots;
        self.read(path).map_err(ReadError::Io)
    }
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
    if bytes.len() as u64 > MAX_FILE_BYTES {
        diags.push(
            Diagnostic::error(
                Code::IoRead,
                format!(
                    "cannot read `{}`: {} bytes, more than the {MAX_FILE_BYTES} rotor reads",
                    path.display(),
                    bytes.len()
                ),
            )
            .help("a model file is text of a few kilobytes; is this the right file?"),
        );
        return None;
    }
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
    let policy = loader.policy();
    let mut roots = vec![normalize(dir.as_deref().unwrap_or(Path::new("")))];
    roots.extend(policy.search_path.iter().map(|p| normalize(p)));
    let mut loading = Loading {
        program: &mut program,
        loader,
        diags,
        stack: Vec::new(),
        roots,
        policy,
        total: text.len() as u64,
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
    /// The folders imports may come from: the root file's, then the search path.
    roots: Vec<PathBuf>,
    policy: ImportPolicy,
    /// Bytes read so far, over all files.
    total: u64,
}

/// Files may import files this deep (each level is a frame of the loader).
const MAX_IMPORT_DEPTH: usize = 64;
/// All the files of one model together.
const MAX_TOTAL_BYTES: u64 = 4 * MAX_FILE_BYTES;

/// Whether normalized `path` lies in `root`'s tree, by the text of the two.
fn inside(path: &Path, root: &Path) -> bool {
    path.strip_prefix(root).is_ok_and(|rest| {
        !rest
            .components()
            .any(|c| matches!(c, Component::ParentDir | Component::RootDir | Component::Prefix(_)))
    })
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
        let (origin, name, text) = match &u.root {
            ast::UseRoot::Std(span) => {
                let (module, text) = self.stdlib_module(u, *span)?;
                (
                    Origin::Stdlib(module),
                    format!("<std>/{module}.rotor"),
                    text.to_string(),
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
                let dir = self.program.units[from].dir.clone();
                return self.import_file(u, path, dir.as_deref());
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
        Some(self.add(name, origin, text, None))
    }

    /// A `use "PATH"`: beside the importing file, else along the search path; only inside the
    /// allowed folders unless the policy allows anywhere.
    fn import_file(&mut self, u: &ast::UseDecl, path: &str, dir: Option<&Path>) -> Option<usize> {
        let ast::UseRoot::File { span, .. } = &u.root else {
            return None;
        };
        if self.stack.len() >= MAX_IMPORT_DEPTH {
            self.refuse(
                *span,
                path,
                format!("imports nest more than {MAX_IMPORT_DEPTH} files deep"),
            );
            return None;
        }
        let given = Path::new(path);
        let anywhere = self.policy.anywhere;
        if given.is_absolute() && !anywhere {
            self.refuse(
                *span,
                path,
                "an absolute path reaches outside the model's folder".to_string(),
            );
            return None;
        }
        let mut candidates = vec![normalize(&dir.unwrap_or(Path::new("")).join(given))];
        if given.is_relative() {
            candidates.extend(self.roots[1..].iter().map(|r| normalize(&r.join(given))));
        }
        if !anywhere && !candidates.iter().any(|c| self.allowed(c)) {
            self.refuse(*span, path, "the path leads out of the model's folder".to_string());
            return None;
        }
        let mut first_error = None;
        for full in candidates.into_iter().filter(|c| anywhere || self.allowed(c)) {
            let origin = Origin::Path(full.clone());
            if let Some(existing) = self.program.sources.find(&origin) {
                let existing = existing.0 as usize;
                if self.stack.contains(&existing) {
                    self.cycle(u, existing);
                    return None;
                }
                return Some(existing);
            }
            let name = full.display().to_string();
            let roots: &[PathBuf] = if anywhere { &[] } else { &self.roots };
            match self.loader.read_import(&full, roots) {
                Ok(bytes) => {
                    let text = self.decode(*span, &name, bytes)?;
                    let dir = full.parent().map(Path::to_path_buf);
                    let shown = self.shown(&full);
                    return Some(self.add_import(name, origin, text, dir, shown, *span));
                }
                Err(ReadError::Io(e)) if e.kind() == std::io::ErrorKind::NotFound => {
                    first_error.get_or_insert((name, e.to_string()));
                }
                Err(e) => {
                    self.read_failed(*span, &name, e);
                    return None;
                }
            }
        }
        let (name, problem) = first_error.unwrap_or_default();
        self.diags.push(
            Diagnostic::error(Code::ImportMissing, format!("cannot import `{name}`: {problem}"))
                .at(*span, "this file")
                .help(self.where_help()),
        );
        None
    }

    /// Whether a normalized path lies in one of the allowed folders' trees (by its text: the
    /// disk loader also checks where its symlinks lead).
    fn allowed(&self, path: &Path) -> bool {
        self.roots.iter().any(|root| inside(path, root))
    }

    /// A file's text is shown in diagnostics if it is a `.rotor` file inside the allowed folders.
    fn shown(&self, path: &Path) -> bool {
        path.extension().is_some_and(|e| e == "rotor") && self.allowed(path)
    }

    /// (A relative path not found there is also looked for along `ROTOR_PATH`: docs/language.md.)
    fn where_help(&self) -> String {
        "a relative path is read from the folder of the importing file; rotor reads UTF-8 text".to_string()
    }

    fn refuse(&mut self, span: crate::source::Span, path: &str, why: String) {
        self.diags.push(
            Diagnostic::error(Code::ImportRefused, format!("refused to import `{path}`: {why}"))
                .at(span, "outside the model's folder")
                .help(
                    "imports come from the root file's folder and below, or from a folder of ROTOR_PATH; \
                     `--allow-outside-imports` lifts this for a model you trust",
                ),
        );
    }

    fn read_failed(&mut self, span: crate::source::Span, name: &str, e: ReadError) {
        let (code, problem, help) = match e {
            ReadError::Io(e) => (Code::ImportMissing, e.to_string(), self.where_help()),
            ReadError::NotRegular => (
                Code::ImportRefused,
                "it is not a regular file (a FIFO, device or folder)".to_string(),
                "import a .rotor text file".to_string(),
            ),
            ReadError::TooLarge(n) => (
                Code::ImportRefused,
                format!("it has {n} bytes, more than the {MAX_FILE_BYTES} rotor reads"),
                "a model file is text of a few kilobytes; is this the right file?".to_string(),
            ),
            ReadError::Outside(real) => (
                Code::ImportRefused,
                format!("it is a link to `{}`, outside the model's folder", real.display()),
                "imports come from the root file's folder and below, or from a folder of ROTOR_PATH; \
                 `--allow-outside-imports` lifts this for a model you trust"
                    .to_string(),
            ),
        };
        self.diags.push(
            Diagnostic::error(code, format!("cannot import `{name}`: {problem}"))
                .at(span, "this file")
                .help(help),
        );
    }

    fn decode(&mut self, span: crate::source::Span, name: &str, bytes: Vec<u8>) -> Option<String> {
        if bytes.len() as u64 > MAX_FILE_BYTES {
            self.read_failed(span, name, ReadError::TooLarge(bytes.len() as u64));
            return None;
        }
        self.total += bytes.len() as u64;
        if self.total > MAX_TOTAL_BYTES {
            self.diags.push(
                Diagnostic::error(
                    Code::ImportRefused,
                    format!("cannot import `{name}`: the model's files pass {MAX_TOTAL_BYTES} bytes together"),
                )
                .at(span, "one file too many")
                .help("a model is a few files of a few kilobytes; is this the right tree?"),
            );
            return None;
        }
        match String::from_utf8(bytes) {
            Ok(text) => Some(text),
            Err(_) => {
                self.diags.push(
                    Diagnostic::error(Code::IoNotUtf8, format!("cannot import `{name}`: it is not UTF-8 text"))
                        .at(span, "this file")
                        .help(self.where_help()),
                );
                None
            }
        }
    }

    /// Add an imported file. One whose text may not be shown (not a `.rotor` file in the
    /// allowed folders) and that does not parse is reported at the `use`, without its text.
    fn add_import(
        &mut self,
        name: String,
        origin: Origin,
        text: String,
        dir: Option<PathBuf>,
        shown: bool,
        at: crate::source::Span,
    ) -> usize {
        if shown {
            return self.add(name, origin, text, dir);
        }
        let probe = self.program.sources.len() as u32;
        let (_, parse_diags) = syntax::parse(SourceId(probe), &text);
        if !parse_diags.iter().any(|d| d.code.is_syntax()) {
            return self.add(name, origin, text, dir);
        }
        self.diags.push(
            Diagnostic::error(Code::SyntaxUnexpected, format!("`{name}` is not a rotor model"))
                .at(at, "this file does not parse")
                .help("its text is not shown: it is not a .rotor file inside the model's folder"),
        );
        self.add(name, origin, String::new(), dir)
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
