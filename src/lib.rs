//! `rotor`: a declarative modelling language and compiler for rotor-bearing dynamics.
//!
//! The pipeline, one module per phase, data flowing one way:
//!
//! ```text
//! source text ─ syntax ─▶ AST (spans) ─ resolve ─▶ files, scopes, variants expanded
//!             ─ check (units, schemas, topology) ─▶ model (SI only) ─▶ elements, analyses (later)
//! ```
//!
//! [`compile`] runs the front end on a file; reading goes through a [`resolve::Loader`], so the
//! library itself does no I/O. Diagnostics are plain data ([`diagnostics::Diagnostic`]), rendered
//! by [`diagnostics::render`] at the edge.

pub mod analysis;
pub mod assembly;
pub mod check;
pub mod diagnostics;
pub mod elements;
pub mod format;
pub mod ide;
pub mod model;
pub mod number;
pub mod numerics;
pub mod report;
pub mod resolve;
pub mod sim;
pub mod source;
pub mod suggest;
pub mod syntax;
pub mod units;

use std::path::Path;

use diagnostics::{Diagnostic, Diagnostics};
use model::Model;

/// The result of compiling one file: every source read, the checked model when there were no
/// errors, and the diagnostics in source order.
#[derive(Debug)]
pub struct Compilation {
    pub sources: source::SourceMap,
    pub model: Option<Model>,
    pub diagnostics: Vec<Diagnostic>,
}

impl Compilation {
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// Parse, resolve and check the file at `path` and everything it imports.
pub fn compile(path: &Path, loader: &dyn resolve::Loader) -> Compilation {
    compile_with(path, loader, &mut |_, _| {})
}

/// [`compile`], with `extend` given the loaded program before it is checked: the CLI adds its
/// ad-hoc study there, built from the flags' values (never by editing the file's text).
pub fn compile_with(
    path: &Path,
    loader: &dyn resolve::Loader,
    extend: &mut dyn FnMut(&mut resolve::Program, &Diagnostics),
) -> Compilation {
    let (program, model, diagnostics) = front_end(path, loader, extend);
    Compilation {
        sources: program.map(|p| p.sources).unwrap_or_default(),
        model,
        diagnostics,
    }
}

/// What an editor needs of a compile: the loaded program (every file's tree and scope, to find
/// what is at a position) beside the diagnostics. `program` is `None` when the root could not be
/// read; its trees are empty where a file did not parse.
#[derive(Debug)]
pub struct Analysis {
    pub program: Option<resolve::Program>,
    pub diagnostics: Vec<Diagnostic>,
}

/// Parse, resolve and check as [`compile`] does, keeping the program instead of the model.
pub fn analyse(path: &Path, loader: &dyn resolve::Loader) -> Analysis {
    let (program, _, diagnostics) = front_end(path, loader, &mut |_, _| {});
    Analysis { program, diagnostics }
}

/// The front end shared by [`compile_with`] and [`analyse`]: load, extend, check.
fn front_end(
    path: &Path,
    loader: &dyn resolve::Loader,
    extend: &mut dyn FnMut(&mut resolve::Program, &Diagnostics),
) -> (Option<resolve::Program>, Option<Model>, Vec<Diagnostic>) {
    let diags = Diagnostics::default();
    let Some(mut program) = resolve::load(path, loader, &diags) else {
        return (None, None, diags.into_sorted());
    };
    extend(&mut program, &diags);
    // Names and types are only checked on a tree that parsed: a syntax error would otherwise
    // show up again as a cascade of unknown names.
    let model = if diags.any(|d| d.code.is_syntax()) {
        None
    } else {
        Some(check::check(&program, &diags))
    };
    let model = model.filter(|_| !diags.has_errors());
    (Some(program), model, diags.into_sorted())
}
