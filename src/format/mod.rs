//! Source text → canonical text (`rotor fmt`): a side branch of the pipeline that stops at the
//! syntax tree. Nothing but layout changes: the tokens are written as they are (numbers, units,
//! parentheses, names), every comment and doc comment is kept, and at most one empty line
//! separates two lines. docs/language.md § Formatting states the rules. No I/O.

mod comments;
mod layout;
mod printer;

use crate::diagnostics::Diagnostic;
use crate::source::SourceId;

/// The canonical layout of a file's text, or the syntax diagnostics of a text that does not
/// parse (the ones `rotor check` gives; their spans are in [`SourceId`] 0). Formatting a
/// formatted text gives it back unchanged.
pub fn format_source(text: &str) -> Result<String, Vec<Diagnostic>> {
    let (_, diagnostics) = crate::syntax::parse(SourceId(0), text);
    if !diagnostics.is_empty() {
        return Err(diagnostics);
    }
    let file = crate::syntax::parse_tree(text).expect("the text parsed a moment ago");
    let comments = comments::collect(text, &file);
    let mut layout = layout::Layout::new(text, comments);
    layout.file(file);
    let formatted = layout.finish();
    // A byte-order mark stays, as editors that write one expect it back.
    Ok(match text.starts_with('\u{FEFF}') {
        true => format!("\u{FEFF}{formatted}"),
        false => formatted,
    })
}
