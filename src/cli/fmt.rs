//! `rotor fmt [FILE…] [--check]`: rewrite files in the canonical layout (`rotor::format`), each
//! atomically; `--check` changes nothing, shows a unified diff per file that would change and
//! exits 1. No file (or `-`): standard input to standard output.

use std::io::Read;
use std::path::{Path, PathBuf};

use rotor::diagnostics::render::{render, Style};
use rotor::diagnostics::{Code, Diagnostic};
use rotor::resolve::{Loader, MAX_FILE_BYTES};
use rotor::source::{Origin, SourceMap, Span};

#[derive(clap::Args)]
pub struct Args {
    /// Files to format in place; none, or `-`, formats standard input to standard output.
    files: Vec<PathBuf>,
    /// Change nothing: print a diff for each file not in the canonical layout and exit 1.
    #[arg(long)]
    check: bool,
}

pub fn run(args: Args, style: Style) -> u8 {
    let stdin = [PathBuf::from("-")];
    let files = if args.files.is_empty() {
        &stdin[..]
    } else {
        &args.files[..]
    };
    files
        .iter()
        .map(|file| match file.as_os_str() == "-" {
            true => standard_input(args.check, style),
            false => one_file(file, args.check, style),
        })
        .max()
        .unwrap_or(0)
}

/// The exit code of one file: 0 formatted (or now rewritten), 1 it does not parse or (`--check`)
/// is not formatted, 2 it cannot be read or written.
fn one_file(path: &Path, check: bool, style: Style) -> u8 {
    let name = path.display().to_string();
    let text = match read(path) {
        Ok(text) => text,
        Err(d) => return fail(&d, &SourceMap::new(), style, 2),
    };
    let Some(formatted) = format(&name, &text, style) else {
        return 1;
    };
    if formatted == text {
        0
    } else if check {
        unformatted(&name, &text, &formatted, style)
    } else {
        match write(path, &formatted) {
            Ok(()) => 0,
            Err(e) => {
                let d = Diagnostic::error(Code::IoWrite, format!("cannot write `{name}`: {e}"))
                    .help("the file is unchanged; check its folder's permissions and free space");
                fail(&d, &SourceMap::new(), style, 2)
            }
        }
    }
}

/// How standard input is named in diagnostics and diffs.
const STDIN_NAME: &str = "<stdin>";

fn standard_input(check: bool, style: Style) -> u8 {
    let name = STDIN_NAME;
    let mut bytes = Vec::new();
    let read = std::io::stdin().lock().take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes);
    let text = match read.map(|_| String::from_utf8(bytes)) {
        Err(e) => return fail(&io_error(name, &e.to_string()), &SourceMap::new(), style, 2),
        Ok(Err(_)) => {
            let d = Diagnostic::error(Code::IoNotUtf8, "standard input is not UTF-8 text")
                .help("rotor reads UTF-8 text; is this the right file?");
            return fail(&d, &SourceMap::new(), style, 2);
        }
        Ok(Ok(text)) if text.len() as u64 > MAX_FILE_BYTES => {
            let why = format!("more than the {MAX_FILE_BYTES} bytes rotor reads");
            return fail(&io_error(name, &why), &SourceMap::new(), style, 2);
        }
        Ok(Ok(text)) => text,
    };
    let Some(formatted) = format(name, &text, style) else {
        return 1;
    };
    if check {
        if formatted == text {
            0
        } else {
            unformatted(name, &text, &formatted, style)
        }
    } else {
        super::emit(&formatted);
        0
    }
}

fn io_error(name: &str, why: &str) -> Diagnostic {
    Diagnostic::error(Code::IoRead, format!("cannot read `{name}`: {why}"))
        .help("check the path; rotor reads .rotor text files")
}

/// The file's text, read as `rotor check` reads a model (regular files, at most 8 MiB, UTF-8).
fn read(path: &Path) -> Result<String, Diagnostic> {
    let name = path.display();
    let bytes = super::Disk
        .read(path)
        .map_err(|e| io_error(&name.to_string(), &e.to_string()))?;
    String::from_utf8(bytes).map_err(|e| {
        Diagnostic::error(
            Code::IoNotUtf8,
            format!(
                "`{name}` is not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
        .help("rotor reads UTF-8 text; is this the right file?")
    })
}

/// The canonical text, or `None` after printing the syntax errors of a text that does not parse.
fn format(name: &str, text: &str, style: Style) -> Option<String> {
    rotor::format::format_source(text)
        .map_err(|diagnostics| {
            let mut sources = SourceMap::new();
            sources.add(name.to_string(), Origin::Path(PathBuf::from(name)), text.to_string());
            super::report(&diagnostics, &sources, style);
        })
        .ok()
}

/// `--check` on a text that would change: the diff on stdout, a diagnostic at the first line
/// that differs on stderr; exit code 1.
fn unformatted(name: &str, text: &str, formatted: &str, style: Style) -> u8 {
    let diff = similar::TextDiff::from_lines(text, formatted);
    super::emit(
        &diff
            .unified_diff()
            .context_radius(3)
            .header(name, &format!("{name} (formatted)"))
            .to_string(),
    );
    let mut sources = SourceMap::new();
    let id = sources.add(name.to_string(), Origin::Path(PathBuf::from(name)), text.to_string());
    let line_start = first_difference(text, formatted);
    let line_end = text[line_start..].find('\n').map_or(text.len(), |p| line_start + p);
    let d = Diagnostic::error(Code::FmtUnformatted, format!("`{name}` is not in the canonical layout"))
        .at(Span::new(id, line_start, line_end), "the first line that changes")
        .help(if name == STDIN_NAME {
            "`rotor fmt` without `--check` prints it formatted (the diff above shows how)".to_string()
        } else {
            format!("`rotor fmt {name}` rewrites it (the diff above shows how)")
        });
    fail(&d, &sources, style, 1)
}

/// Byte offset of the start of the first line where the two texts differ.
fn first_difference(a: &str, b: &str) -> usize {
    let same = a.bytes().zip(b.bytes()).take_while(|(x, y)| x == y).count();
    a[..same].rfind('\n').map_or(0, |p| p + 1)
}

fn fail(d: &Diagnostic, sources: &SourceMap, style: Style, code: u8) -> u8 {
    super::say(&render(d, sources, style));
    code
}

/// Replace the file atomically (a temporary file beside it, renamed over it), keeping its
/// permissions.
fn write(path: &Path, text: &str) -> std::io::Result<()> {
    let permissions = std::fs::metadata(path)?.permissions();
    super::output::write_atomic(path, text.as_bytes())?;
    std::fs::set_permissions(path, permissions)
}
