//! Fuzz the whole front end: any bytes, as a `.rotor` file, through parse, resolve and check.
//! The property is that it returns (with or without diagnostics) and never panics. Imports of
//! other files fail cleanly (the loader has only this file); stdlib imports work.
//!
//! Run (nightly, or `RUSTC_BOOTSTRAP=1` on stable), from `fuzz/`:
//! `cargo fuzz run parse_check -- -max_total_time=600`

#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;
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

fuzz_target!(|data: &[u8]| {
    let c = rotor::compile(Path::new("fuzz.rotor"), &One(data));
    // Rendering is part of what a user runs; it must not panic either.
    let _ = rotor::diagnostics::render::render_all(&c.diagnostics, &c.sources, rotor::diagnostics::render::Style::PLAIN);
});
