//! Command-line interface: one file per command. Exit codes: 0 clean (warnings allowed),
//! 1 model errors, 2 usage or I/O errors.

mod adhoc;
mod advice;
mod check;
mod draw;
mod fmt;
mod lsp;
mod matrices;
mod new;
mod output;
mod progress;
mod run;

use std::io::{IsTerminal, Read, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

use clap::{Parser, Subcommand, ValueEnum};
use rotor::diagnostics::render::{render, Style};
use rotor::diagnostics::{Code, Diagnostic};
use rotor::resolve::{ImportPolicy, Loader, ReadError, MAX_FILE_BYTES};
use rotor::source::SourceMap;

#[derive(Parser)]
#[command(
    name = "rotor",
    version,
    about = "Rotor-bearing dynamics: check, assemble and analyse .rotor models"
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
    /// When to colour diagnostics.
    #[arg(long, global = true, value_enum, default_value_t = Color::Auto)]
    color: Color,
    /// Let `use` read files outside the model's folder and ROTOR_PATH (absolute paths, `..`
    /// out of the tree, links leading out): only for models you trust.
    #[arg(long, global = true)]
    allow_outside_imports: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Parse, resolve and check models; print a summary, or the checked model as JSON.
    Check(check::Args),
    /// Assemble a rotor and print its matrices M, C, G, K0, K1, K2 with the DOF labels.
    Matrices(matrices::Args),
    /// Run the file's studies: a table per study, and JSON, CSV and SVG files.
    Run(run::Args),
    /// Draw a rotor (shaft to scale, nodes, elements, supports, components) as SVG.
    Draw(draw::Args),
    /// An ad-hoc modes study: `rotor modes FILE --speed 3000rpm --count 6`.
    Modes(adhoc::Args<adhoc::Modes>),
    /// An ad-hoc Campbell diagram: `--speed "0 rpm to 10000 rpm step 100 rpm"`.
    Campbell(adhoc::Args<adhoc::Campbell>),
    /// An ad-hoc FRF: `--input "node(5)" --output gap --frequency "1 Hz to 500 Hz step 0.5 Hz"`.
    Frf(adhoc::Args<adhoc::Frf>),
    /// An ad-hoc unbalance response: `--at plate --mass 4g --radius 2mm --speed "…" --output gap`.
    Unbalance(adhoc::Args<adhoc::Unbalance>),
    /// An ad-hoc impulse response: `--at "node(5)" --impulse 0.05N*s --voltage "[0 kV, 1.5 kV]" --duration 1s`.
    Impulse(adhoc::Args<adhoc::Impulse>),
    /// An ad-hoc time simulation: `--speed 4.5krpm --controller ai --duration 3s --start 2s --unbalance "{…}"`.
    Simulate(adhoc::Args<adhoc::Simulate>),
    /// Rewrite files in the canonical layout; `--check` shows a diff and exits 1 instead.
    Fmt(fmt::Args),
    /// A language server over stdio, for editors: diagnostics, hover, completion, definitions,
    /// document symbols and formatting (editors/ has the VS Code extension and a TextMate grammar).
    Lsp(lsp::Args),
    /// Write a commented starter model (a Jeffcott rotor with two studies): `rotor new NAME`.
    New(new::Args),
}

#[derive(Clone, Copy, ValueEnum)]
enum Color {
    Auto,
    Always,
    Never,
}

pub fn run(cli: Cli) -> u8 {
    limit_memory_budget();
    let _ = POLICY.set(ImportPolicy {
        search_path: std::env::var_os("ROTOR_PATH")
            .map(|p| {
                std::env::split_paths(&p)
                    .filter(|p| !p.as_os_str().is_empty())
                    .collect()
            })
            .unwrap_or_default(),
        anywhere: cli.allow_outside_imports,
    });
    let code = run_command(cli);
    // Output that could not be written (a full disk) is an I/O error, whatever the command.
    if WRITE_FAILED.load(Ordering::Relaxed) {
        2
    } else {
        code
    }
}

fn run_command(cli: Cli) -> u8 {
    let style = Style {
        color: match cli.color {
            Color::Always => true,
            Color::Never => false,
            Color::Auto => std::io::stderr().is_terminal(),
        },
        width: 100,
    };
    match cli.command {
        Command::Check(args) => check::run(args, style),
        Command::Matrices(args) => matrices::run(args, style),
        Command::Run(args) => run::run(args, style),
        Command::Draw(args) => draw::run(args, style),
        Command::Modes(args) => adhoc::run(args, style),
        Command::Campbell(args) => adhoc::run(args, style),
        Command::Frf(args) => adhoc::run(args, style),
        Command::Unbalance(args) => adhoc::run(args, style),
        Command::Impulse(args) => adhoc::run(args, style),
        Command::Simulate(args) => adhoc::run(args, style),
        Command::Fmt(args) => fmt::run(args, style),
        Command::New(args) => new::run(args),
        Command::Lsp(args) => lsp::run(args),
    }
}

/// Output format of the commands that compute.
#[derive(Clone, Copy, ValueEnum)]
pub enum Format {
    /// Readable text.
    Text,
    /// The documented machine interface: JSON, SI units, full precision.
    Json,
}

/// The rotor a command on one rotor works on: `--rotor NAME`, or the file's only rotor; `None`
/// (said on stderr, with the rotors there are) when there is no such rotor or a choice is needed.
pub fn chosen_rotor<'a>(
    model: &'a rotor::model::Model,
    name: Option<&str>,
    file: &Path,
) -> Option<&'a rotor::model::Rotor> {
    let chosen = match name {
        Some(name) => model.rotor(name),
        None if model.rotors.len() == 1 => model.rotors.first(),
        None => None,
    };
    if chosen.is_none() {
        let names: Vec<&str> = model.rotors.iter().map(|r| r.name.as_str()).collect();
        match name {
            Some(name) => say(&format!(
                "error: no rotor `{name}` in {}; it has: {}",
                file.display(),
                names.join(", ")
            )),
            None => say(&format!(
                "error: {} has {} rotors ({}); choose one with --rotor",
                file.display(),
                names.len(),
                names.join(", ")
            )),
        }
    }
    chosen
}

/// Compile `file` and print its diagnostics: the compilation and the exit code they imply.
pub fn compile(file: &Path, style: Style) -> (rotor::Compilation, u8) {
    let c = rotor::compile(file, &Disk);
    let code = report(&c.diagnostics, &c.sources, style);
    (c, code)
}

/// The import policy of this run: ROTOR_PATH and `--allow-outside-imports`.
static POLICY: OnceLock<ImportPolicy> = OnceLock::new();

/// Reads model files from the disk: regular files only, at most [`MAX_FILE_BYTES`], imports only
/// where the policy allows (symlinks resolved).
pub struct Disk;

impl Loader for Disk {
    fn read(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        read_file(path).map_err(|e| match e {
            ReadError::Io(e) => e,
            ReadError::NotRegular => std::io::Error::other("not a regular file (a FIFO, device or folder)"),
            ReadError::TooLarge(n) => {
                std::io::Error::other(format!("{n} bytes, more than the {MAX_FILE_BYTES} rotor reads"))
            }
            ReadError::Outside(p) => std::io::Error::other(format!("outside the model's folder: {}", p.display())),
        })
    }

    fn policy(&self) -> ImportPolicy {
        POLICY.get().cloned().unwrap_or_default()
    }

    fn read_import(&self, path: &Path, roots: &[PathBuf]) -> Result<Vec<u8>, ReadError> {
        let (file, meta) = open_regular(path)?;
        if !roots.is_empty() {
            inside(&meta, path, roots)?;
        }
        read_to_limit(file)
    }
}

/// Open `path` and check, on the open handle, that it is a regular file of at most
/// [`MAX_FILE_BYTES`]. Opened without blocking (opening a FIFO for reading would wait for a
/// writer), and checked on the handle rather than the path, so the file read is the file checked
/// even if the path is swapped meanwhile.
fn open_regular(path: &Path) -> Result<(std::fs::File, std::fs::Metadata), ReadError> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options.open(path).map_err(ReadError::Io)?;
    let meta = file.metadata().map_err(ReadError::Io)?;
    if !meta.is_file() {
        return Err(ReadError::NotRegular);
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(ReadError::TooLarge(meta.len()));
    }
    Ok((file, meta))
}

/// Check that the file open as `opened` really lies in one of the folders `roots`: `path` with its
/// symlinks resolved is inside one, and is the same file as the one open (device and inode), so
/// a link swapped in after the check cannot lead the read outside.
fn inside(opened: &std::fs::Metadata, path: &Path, roots: &[PathBuf]) -> Result<(), ReadError> {
    let real = std::fs::canonicalize(path).map_err(ReadError::Io)?;
    let folder = |r: &PathBuf| {
        let r = if r.as_os_str().is_empty() {
            Path::new(".")
        } else {
            r.as_path()
        };
        std::fs::canonicalize(r).ok()
    };
    if !roots.iter().filter_map(folder).any(|r| real.starts_with(r)) {
        return Err(ReadError::Outside(real));
    }
    let now = std::fs::metadata(&real).map_err(ReadError::Io)?;
    if !same_file(opened, &now) {
        return Err(ReadError::Outside(real));
    }
    Ok(())
}

#[cfg(unix)]
fn same_file(a: &std::fs::Metadata, b: &std::fs::Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    (a.dev(), a.ino()) == (b.dev(), b.ino())
}

/// Without inode numbers, the size and modification time stand in for the file's identity.
#[cfg(not(unix))]
fn same_file(a: &std::fs::Metadata, b: &std::fs::Metadata) -> bool {
    a.len() == b.len() && a.modified().ok() == b.modified().ok()
}

/// Read a regular file of at most [`MAX_FILE_BYTES`] (the root file: any path the user names).
fn read_file(path: &Path) -> Result<Vec<u8>, ReadError> {
    let (file, _) = open_regular(path)?;
    read_to_limit(file)
}

/// Read an open file, refusing it if it has grown past [`MAX_FILE_BYTES`] since it was checked.
fn read_to_limit(file: std::fs::File) -> Result<Vec<u8>, ReadError> {
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(ReadError::Io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(ReadError::TooLarge(bytes.len() as u64));
    }
    Ok(bytes)
}

/// At most this many diagnostics are rendered; the rest are counted.
const MAX_SHOWN: usize = 100;

/// Print diagnostics to stderr (the first [`MAX_SHOWN`], then a count); return the exit code
/// they imply.
pub fn report(diagnostics: &[Diagnostic], sources: &SourceMap, style: Style) -> u8 {
    for d in diagnostics.iter().take(MAX_SHOWN) {
        say(&render(d, sources, style));
    }
    if diagnostics.len() > MAX_SHOWN {
        let rest = &diagnostics[MAX_SHOWN..];
        let errors = rest.iter().filter(|d| d.is_error()).count();
        say(&format!(
            "… and {} more diagnostics not shown ({errors} errors, {} warnings): fix the first ones and check again",
            rest.len(),
            rest.len() - errors
        ));
    }
    // The root file unreadable (no span: nothing to point at) is an I/O error; an import that
    // cannot be had is a model error.
    if diagnostics
        .iter()
        .any(|d| d.is_error() && d.primary.is_none() && matches!(d.code, Code::IoRead | Code::IoNotUtf8))
    {
        2
    } else if diagnostics.iter().any(Diagnostic::is_error) {
        1
    } else {
        0
    }
}

/// A study that checked but could not run, as a coded diagnostic at its declaration (`None`: an
/// ad-hoc study, which has no text of the user's to point at).
pub fn study_failure(name: &str, span: Option<rotor::source::Span>, e: &rotor::analysis::AnalysisError) -> Diagnostic {
    let d = Diagnostic::error(Code::StudyFailed, format!("study `{name}` could not run: {e}"));
    let d = match span {
        Some(span) => d.at(span, "this study"),
        None => d,
    };
    d.help("nothing was written for this study; change what the message names and run it again (`rotor check` does not run the analyses)")
}

/// Set when stdout or stderr could not be written (other than a reader gone away): exit 2.
static WRITE_FAILED: AtomicBool = AtomicBool::new(false);
/// Set when stdout was closed when rotor started (`rotor run … >&-`, see [`PROBE_STDOUT`]): a
/// result written to it is lost, so writing one fails as a full disk does.
static STDOUT_CLOSED: AtomicBool = AtomicBool::new(false);

/// Whether stdout is closed, probed before the standard library starts: its start-up opens a
/// closed standard stream on `/dev/null` (so that no file rotor opens takes its number), after
/// which `>&-` cannot be told from `>/dev/null`. Run from `.init_array`, as the C runtime runs
/// constructors before `main`; elsewhere than Linux a closed stdout reads as `/dev/null`.
#[cfg(target_os = "linux")]
#[used]
#[link_section = ".init_array"]
static PROBE_STDOUT: extern "C" fn() = probe_stdout;

#[cfg(target_os = "linux")]
extern "C" fn probe_stdout() {
    // SAFETY: fcntl on a descriptor number reads nothing of this process's memory.
    if unsafe { libc::fcntl(1, libc::F_GETFD) } == -1 {
        STDOUT_CLOSED.store(true, Ordering::Relaxed);
    }
}

/// Hold the studies' memory plans to this process's address-space limit (`ulimit -v`), so that
/// a study too large for it is refused by name instead of failing in the allocator.
#[cfg(unix)]
fn limit_memory_budget() {
    let mut limit = libc::rlimit {
        rlim_cur: 0,
        rlim_max: 0,
    };
    // SAFETY: getrlimit writes the struct it is given.
    if unsafe { libc::getrlimit(libc::RLIMIT_AS, &mut limit) } == 0 && limit.rlim_cur != libc::RLIM_INFINITY {
        rotor::analysis::limits::limit_budget(limit.rlim_cur as f64);
    }
}

#[cfg(not(unix))]
fn limit_memory_budget() {}

/// Note a write to stdout: a failure (other than a reader gone away) is exit 2, said on stderr
/// once (as a `rotor::io::write` diagnostic).
fn note_stdout(result: std::io::Result<()>) {
    let Err(e) = result else { return };
    if e.kind() == std::io::ErrorKind::BrokenPipe || WRITE_FAILED.swap(true, Ordering::Relaxed) {
        return;
    }
    let d = Diagnostic::error(Code::IoWrite, format!("cannot write the output to standard output: {e}"))
        .help("the output is incomplete; check that stdout is open and where it leads (a full disk), or write the results with `--out DIR`");
    let text = render(
        &d,
        &SourceMap::new(),
        Style {
            color: false,
            width: 100,
        },
    );
    note_stderr(write_stderr(&text));
}

/// Note a write to stderr: a failure (a full disk) is exit 2; nothing more can be said.
fn note_stderr(result: std::io::Result<()>) {
    if let Err(e) = result {
        if e.kind() != std::io::ErrorKind::BrokenPipe {
            WRITE_FAILED.store(true, Ordering::Relaxed);
        }
    }
}

fn write_stderr(text: &str) -> std::io::Result<()> {
    let mut err = std::io::stderr().lock();
    writeln!(err, "{text}").and_then(|_| err.flush())
}

/// Stdout, or, when it was closed at start, a writer that refuses every byte (the standard
/// library writes to a closed stdout as if it succeeded).
fn stdout() -> Box<dyn Write> {
    struct Closed;
    impl Write for Closed {
        fn write(&mut self, _: &[u8]) -> std::io::Result<usize> {
            Err(std::io::Error::other("stdout is closed"))
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    if STDOUT_CLOSED.load(Ordering::Relaxed) {
        Box::new(Closed)
    } else {
        Box::new(std::io::stdout().lock())
    }
}

/// Print clap's help, version or usage error as clap would, but through [`emit`] and [`say`],
/// so that a failed write is exit 2 here too (clap's own printing ignores it): help and
/// version exit 0, a usage error 2.
pub fn usage(e: &clap::Error) -> u8 {
    let text = e.render().to_string();
    let code = if e.use_stderr() {
        say(text.trim_end());
        2
    } else {
        emit(&text);
        0
    };
    if WRITE_FAILED.load(Ordering::Relaxed) {
        2
    } else {
        code
    }
}

/// Write a result to stdout. A reader that has gone away (`rotor run … | head`) is not an
/// error worth reporting; any other failure (a full disk) makes the exit code 2. Never panics,
/// unlike `println!`.
pub fn emit(text: &str) {
    let mut out = stdout();
    note_stdout(out.write_all(text.as_bytes()).and_then(|_| out.flush()));
}

/// Write a large result to stdout as it is produced (buffered), as [`emit`] does a finished one.
pub fn stream(write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) {
    let mut out = std::io::BufWriter::new(stdout());
    note_stdout(write(&mut out).and_then(|_| out.flush()));
}

/// Write a line to stderr, as [`emit`] does to stdout (`eprintln!` panics on a full stderr).
pub fn say(text: &str) {
    note_stderr(write_stderr(text));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The race an import check must survive: the path is checked after the file is open, and
    /// if the path now names another file than the one open (a link swapped in between), the
    /// read is refused, though the path itself lies inside the tree.
    #[test]
    fn an_import_swapped_after_opening_is_refused() {
        let dir = std::env::temp_dir().join(format!("rotor-swap-{}", std::process::id()));
        let tree = dir.join("tree");
        std::fs::create_dir_all(&tree).expect("a temporary folder");
        std::fs::write(tree.join("part.rotor"), "// inside\n").expect("write");
        std::fs::write(dir.join("secret.rotor"), "// outside\n").expect("write");
        let (_, opened_outside) = open_regular(&dir.join("secret.rotor")).expect("open");
        let (_, opened_inside) = open_regular(&tree.join("part.rotor")).expect("open");
        let roots = [tree.clone()];
        let swapped = inside(&opened_outside, &tree.join("part.rotor"), &roots);
        let genuine = inside(&opened_inside, &tree.join("part.rotor"), &roots);
        let _ = std::fs::remove_dir_all(&dir);
        assert!(matches!(swapped, Err(ReadError::Outside(_))), "{swapped:?}");
        assert!(genuine.is_ok(), "{genuine:?}");
    }
}
