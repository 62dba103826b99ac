//! Hover: a field's doc, type, expected dimension, default, bounds and its value here in SI (all
//! from the schema); a name's declaration as written; a kind's doc.

use super::definition::{definition, item_name};
use super::locate::{find, Found};
use super::value::si_text;
use crate::check::fields_doc::{bounds_text, default_text, type_text};
use crate::check::schema::{FieldSpec, FieldType};
use crate::resolve::Program;
use crate::source::Span;
use crate::syntax::ast::Item;

/// Hover text (Markdown) for the root file at `offset`, and the span it is about.
pub fn hover(program: &Program, offset: u32) -> Option<(String, Span)> {
    match find(program, offset)? {
        Found::Field {
            spec,
            kind,
            name,
            value,
            rotor,
        } => {
            let here = program.sources.slice(value.span());
            let si = si_text(program, rotor.as_deref(), spec.ty, value);
            Some((field_text(spec, kind, here, si.as_deref()), name.span))
        }
        Found::Kind { schema, span } => {
            let fields: Vec<String> = schema.fields.iter().map(|f| format!("`{}`", f.name)).collect();
            Some((
                format!("**{}** — {}\n\nfields: {}", schema.kind, schema.doc, fields.join(", ")),
                span,
            ))
        }
        // A top-level name is shown as declared, even in the stdlib (which definition cannot open).
        Found::TopLevel(ident) | Found::Import { ident, .. } => {
            let decl = match program.lookup(0, &ident.name) {
                Some(r) => item_name(program.item(r)),
                None => definition(program, offset)?,
            };
            Some((declaration_text(program, decl), ident.span))
        }
        Found::InRotor { ident, .. } => {
            let decl = definition(program, offset)?;
            Some((declaration_text(program, decl), ident.span))
        }
    }
}

/// A field as the manual describes it, and its value here.
pub fn field_text(spec: &FieldSpec, kind: &str, here: &str, si: Option<&str>) -> String {
    let mut lines = vec![
        format!("**{}** ({kind}) — {}", spec.name, spec.doc),
        String::new(),
        format!("- type: {}", type_text(spec).replace("\\|", "|")),
    ];
    if let FieldType::Quantity(d) | FieldType::Range(d) | FieldType::List(d) | FieldType::Coefficient(d) = spec.ty {
        lines.push(format!("- dimension: {}", d.describe()));
    }
    lines.push(format!("- default: {}", default_text(spec)));
    lines.push(format!("- bounds: {}", bounds_text(spec)));
    match si {
        Some(si) => lines.push(format!("- here: `{here}` = {si} (SI)")),
        None => lines.push(format!("- here: `{here}`")),
    }
    lines.join("\n")
}

/// Lines of a declaration shown at most: a rotor's whole body would not fit a hover.
const MAX_LINES: usize = 12;

/// The statement or item declared at `decl` (a name's span), as written, with its doc comments.
fn declaration_text(program: &Program, decl: Span) -> String {
    let unit = &program.units[decl.source.0 as usize];
    let whole = unit
        .ast
        .items
        .iter()
        .find_map(|item| declaration_span(item, decl))
        .unwrap_or(decl);
    let text = program.sources.slice(whole);
    let mut lines: Vec<&str> = text.lines().collect();
    let cut = lines.len() > MAX_LINES;
    lines.truncate(MAX_LINES);
    let file = &program.sources.get(decl.source).name;
    format!(
        "```rotor\n{}{}\n```\n\ndeclared in `{file}`",
        lines.join("\n"),
        if cut { "\n…" } else { "" }
    )
}

/// The span of the item or statement of `item` whose name is at `name`.
fn declaration_span(item: &Item, name: Span) -> Option<Span> {
    let (span, stmts) = match item {
        Item::Use(u) => (u.span, &[][..]),
        Item::Material(d) | Item::Fluid(d) => (d.span, &[][..]),
        Item::Rotor(r) => (r.span, &r.stmts[..]),
        Item::Variant(v) => (v.span, &v.stmts[..]),
        Item::Study(s) => (s.span, &[][..]),
    };
    if item_name(item) == name {
        return Some(span);
    }
    stmts
        .iter()
        .find(|s| s.name().is_some_and(|n| n.span == name))
        .map(|s| s.span)
}
