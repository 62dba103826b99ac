//! `rotor draw FILE [--rotor R] [--out PATH]`: write a drawing of the rotor (its shaft to scale,
//! FE nodes and elements, supports and components) as SVG, by default `<rotor>_drawing.svg`.

use std::path::PathBuf;

use rotor::report;

use super::output::write_atomic;
use super::{chosen_rotor, compile, say};

#[derive(clap::Args)]
pub struct Args {
    /// The model file.
    file: PathBuf,
    /// The rotor (default: the file's only rotor).
    #[arg(long)]
    rotor: Option<String>,
    /// Where to write the SVG (default: `<rotor>_drawing.svg` in the current folder).
    #[arg(long)]
    out: Option<PathBuf>,
}

pub fn run(args: Args, style: rotor::diagnostics::render::Style) -> u8 {
    let (c, code) = compile(&args.file, style);
    let Some(model) = &c.model else { return code.max(1) };
    let Some(r) = chosen_rotor(model, args.rotor.as_deref(), &args.file) else {
        return 2;
    };
    let path = args.out.unwrap_or_else(|| PathBuf::from(drawing_name(&r.name)));
    if let Err(e) = write_atomic(&path, report::drawing::drawing(r).as_bytes()) {
        say(&format!("error: cannot write `{}`: {e}", path.display()));
        return 2;
    }
    say(&format!("wrote {}", path.display()));
    code
}

/// The drawing's file name: `<rotor>_drawing.svg` (also in `rotor run`'s output folder).
pub fn drawing_name(rotor: &str) -> String {
    format!("{rotor}_drawing.svg")
}
