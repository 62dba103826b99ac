//! Command-line interface: one file per command. Exit codes: 0 clean (warnings allowed),
//! 1 model errors, 2 usage or I/O errors.

mod adhoc;
mod check;
mod matrices;
mod new;
mod progress;
mod run;

use std::io::IsTerminal;
use std::path::Path;

use clap::{Parser, Subcommand, ValueEnum};
use rotor::diagnostics::render::{render, Style};
use rotor::diagnostics::{Code, Diagnostic};
use rotor::resolve::Loader;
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
}

#[derive(Subcommand)]
enum Command {
    /// Parse, resolve and check models; print a summary, or the checked model as JSON.
    Check(check::Args),
    /// Assemble a rotor and print its matrices M, C, G, K0, K1, K2 with the DOF labels.
    Matrices(matrices::Args),
    /// Run the file's studies: a table per study, and JSON, CSV and SVG files.
    Run(run::Args),
    /// An ad-hoc modes study: `rotor modes FILE --speed 3000rpm --count 6`.
    Modes(adhoc::Args),
    /// An ad-hoc Campbell diagram: `--speed "0 rpm to 10000 rpm step 100 rpm"`.
    Campbell(adhoc::Args),
    /// An ad-hoc FRF: `--input "node(5)" --output gap --frequency "1 Hz to 500 Hz step 0.5 Hz"`.
    Frf(adhoc::Args),
    /// An ad-hoc unbalance response: `--at plate --mass 4g --radius 2mm --speed "…" --output gap`.
    Unbalance(adhoc::Args),
    /// An ad-hoc impulse response: `--at "node(5)" --impulse 0.05N*s --voltage "[0 kV, 1.5 kV]" --duration 1s`.
    Impulse(adhoc::Args),
    /// An ad-hoc time simulation: `--speed 4.5krpm --controller ai --duration 3s --start 2s --unbalance "{…}"`.
    Simulate(adhoc::Args),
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
        Command::Modes(args) => adhoc::run("modes", args, style),
        Command::Campbell(args) => adhoc::run("campbell", args, style),
        Command::Frf(args) => adhoc::run("frf", args, style),
        Command::Unbalance(args) => adhoc::run("unbalance", args, style),
        Command::Impulse(args) => adhoc::run("impulse", args, style),
        Command::Simulate(args) => adhoc::run("simulate", args, style),
        Command::New(args) => new::run(args),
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

/// Compile `file` and print its diagnostics: the compilation and the exit code they imply.
pub fn compile(file: &Path, style: Style) -> (rotor::Compilation, u8) {
    let c = rotor::compile(file, &Disk);
    let code = report(&c.diagnostics, &c.sources, style);
    (c, code)
}

/// Reads model files from the disk.
pub struct Disk;

impl Loader for Disk {
    fn read(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        std::fs::read(path)
    }
}

/// Print diagnostics to stderr; return the exit code they imply.
pub fn report(diagnostics: &[Diagnostic], sources: &SourceMap, style: Style) -> u8 {
    for d in diagnostics {
        eprintln!("{}", render(d, sources, style));
    }
    if diagnostics
        .iter()
        .any(|d| d.is_error() && matches!(d.code, Code::IoRead | Code::IoNotUtf8))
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

/// Write a result to stdout. A reader that has gone away (`rotor run … | head`) is not an
/// error worth reporting, so write errors are ignored rather than panicking like `println!`.
pub fn emit(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes()).and_then(|_| out.flush());
}
