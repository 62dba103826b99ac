//! Fuzz the whole front end: any bytes, as a `.rotor` file, through parse, resolve and check,
//! and the diagnostics rendered as a user sees them (plain and coloured, every excerpt). The
//! same bytes are also parsed as an ad-hoc study's flag value. The property is that it returns
//! (with or without diagnostics) and never panics. Imports of other files fail cleanly (the
//! loader has only this file); stdlib imports work.
//!
//! Run, with the language's tokens and inputs up to 1 MB, on stable (`fuzz/stable.sh`):
//! `fuzz/stable.sh parse_check -dict=rotor.dict -max_len=1048576 -max_total_time=600`, or with
//! cargo-fuzz (nightly, or `RUSTC_BOOTSTRAP=1`) from `fuzz/`:
//! `cargo fuzz run parse_check -- -dict=rotor.dict -max_len=1048576 -max_total_time=600`

#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;
use rotor::diagnostics::render::{render, Style};
use rotor::resolve::Loader;

struct One<'a>(&'a [u8]);

impl Loader for One<'_> {
    fn read(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        if path == Path::new("fuzz.rotor") {
            Ok(self.0.to_vec())
        } else {
            Err(std::io::Error::from(std::io::ErrorKind::NotFound))
        }
    }
}

const COLOUR: Style = Style { color: true, width: 80 };

fuzz_target!(|data: &[u8]| {
    let c = rotor::compile(Path::new("fuzz.rotor"), &One(data));
    // Rendering is part of what a user runs; it must not panic either, nor show a control byte.
    for d in &c.diagnostics {
        let plain = render(d, &c.sources, Style::PLAIN);
        assert!(!plain.contains('\u{1b}'), "a raw escape in a plain rendering");
        let _ = render(d, &c.sources, COLOUR);
    }
    if let Ok(text) = std::str::from_utf8(data) {
        let mut sources = rotor::source::SourceMap::new();
        let id = sources.add("--speed".into(), rotor::source::Origin::Flag("--speed".into()), text.into());
        if let Err(ds) = rotor::syntax::parse_value(id, text) {
            for d in &ds {
                let _ = render(d, &sources, Style::PLAIN);
            }
        }
    }
});
