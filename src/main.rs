//! The `rotor` command: arguments → a CLI command → an exit code. The only place that touches the
//! terminal.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    match cli::Cli::try_parse() {
        Ok(args) => ExitCode::from(cli::run(args)),
        Err(e) => ExitCode::from(cli::usage(&e)),
    }
}
