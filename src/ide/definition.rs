//! Go to definition: from a name to the span of its declaration, following imports.

use super::locate::{find, Found};
use super::names::rotor_stmt;
use crate::resolve::Program;
use crate::source::{Origin, SourceId, Span};
use crate::syntax::ast::Item;

/// Where the name at `offset` of the root file is declared. A name imported from the embedded
/// stdlib (which has no file to open) leads to its `use` in the root file instead.
pub fn definition(program: &Program, offset: u32) -> Option<Span> {
    match find(program, offset)? {
        Found::TopLevel(ident) => top_level(program, &ident.name),
        Found::InRotor { ident, rotor } => match rotor_stmt(program, 0, &rotor, &ident.name) {
            Some(s) => s.stmt.name().map(|n| n.span),
            None => top_level(program, &ident.name),
        },
        Found::Import { ident, .. } => top_level(program, &ident.name),
        Found::Field { .. } | Found::Kind { .. } => None,
    }
}

/// The declaration a root-file name leads to: in the file that declares it when that file is on
/// disk, else the root file's binding (a `use` of the stdlib).
fn top_level(program: &Program, name: &str) -> Option<Span> {
    let binding = program.units[0].names.get(name)?.span;
    let r = program.lookup(0, name)?;
    let on_disk = matches!(program.sources.get(SourceId(r.unit as u32)).origin, Origin::Path(_));
    if !on_disk {
        return Some(binding);
    }
    Some(item_name(program.item(r)))
}

/// The span of the name an item declares.
pub fn item_name(item: &Item) -> Span {
    match item {
        Item::Use(u) => u.binding().span,
        Item::Material(d) | Item::Fluid(d) => d.name.span,
        Item::Rotor(r) => r.name.span,
        Item::Variant(v) => v.name.span,
        Item::Study(s) => s.name.span,
    }
}
