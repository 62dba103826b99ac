//! `rotor check FILE… [--emit summary|model]`.

use std::path::PathBuf;

use clap::ValueEnum;
use rotor::diagnostics::render::Style;

use super::compile;

#[derive(clap::Args)]
pub struct Args {
    /// Model files to check.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// What to print for a clean model.
    #[arg(long, value_enum, default_value_t = Emit::Summary)]
    emit: Emit,
}

#[derive(Clone, Copy, ValueEnum)]
enum Emit {
    /// A one-screen summary: nodes, elements, DOFs, studies.
    Summary,
    /// The checked model (SI units) as JSON.
    Model,
}

pub fn run(args: Args, style: Style) -> u8 {
    let mut worst = 0;
    for file in &args.files {
        let (c, code) = compile(file, style);
        if let Some(model) = &c.model {
            match args.emit {
                Emit::Summary => {
                    let warnings = c.diagnostics.len();
                    super::emit(&rotor::report::summary::summary(
                        &file.display().to_string(),
                        model,
                        warnings,
                    ));
                }
                Emit::Model => match serde_json::to_string_pretty(model) {
                    Ok(json) => super::emit(&format!("{json}\n")),
                    Err(e) => {
                        super::say(&format!("error: cannot serialise the model: {e}"));
                        return 2;
                    }
                },
            }
        }
        worst = worst.max(code);
    }
    worst
}
