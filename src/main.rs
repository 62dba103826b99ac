//! The `rotor` command: arguments → a CLI command → an exit code. The only place that touches the
//! terminal.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    ExitCode::from(cli::run(cli::Cli::parse()))
}
