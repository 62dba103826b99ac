//! `rotor new NAME`: write a small commented starter model (`starter.rotor`, a Jeffcott rotor
//! with a modes and a Campbell study) to NAME.rotor, for a first run and as a template.

use std::io::Write;
use std::path::PathBuf;

/// The starter model's text; `tests/it/cli.rs` checks that it runs and gives the Jeffcott
/// frequency its comment quotes.
const STARTER: &str = include_str!("starter.rotor");

#[derive(clap::Args)]
pub struct Args {
    /// The file to write (`.rotor` is added when missing); an existing file is never replaced.
    name: PathBuf,
}

pub fn run(args: Args) -> u8 {
    let mut path = args.name;
    if path.extension().is_none_or(|x| x != "rotor") {
        path.as_mut_os_string().push(".rotor");
    }
    // `create_new` fails on any existing entry, a symlink included, so nothing is overwritten.
    let written = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&path)
        .and_then(|mut file| file.write_all(STARTER.as_bytes()));
    match written {
        Ok(()) => {
            super::emit(&format!(
                "wrote {0}: a Jeffcott rotor with a modes and a Campbell study\nnext: rotor run {0}\n",
                path.display()
            ));
            0
        }
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
            super::say(&format!(
                "error: `{}` already exists\n  help: choose another name, or move the file away first",
                path.display()
            ));
            2
        }
        Err(e) => {
            super::say(&format!("error: cannot write `{}`: {e}", path.display()));
            2
        }
    }
}
