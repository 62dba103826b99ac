//! Variants: `rotor B = A with { remove x; … }` becomes A's statements with `x` removed, each
//! redeclared name replaced in place, and the new declarations appended.

use super::load::Program;
use super::scope::{ItemKind, ItemRef};
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::source::Span;
use crate::suggest::did_you_mean;
use crate::syntax::ast::{Ident, Item, Stmt};

/// A statement and the file whose scope its names resolve in (a variant's base may be imported).
#[derive(Clone, Copy, Debug)]
pub struct SourcedStmt<'p> {
    pub stmt: &'p Stmt,
    pub unit: usize,
}

/// A rotor ready to check: a plain statement list, whatever variants it came through.
#[derive(Clone, Debug)]
pub struct RotorSource<'p> {
    pub name: Ident,
    pub span: Span,
    pub stmts: Vec<SourcedStmt<'p>>,
}

/// Expand the rotor or variant `r`. `None` (with a diagnostic) when its base cannot be found.
pub fn expand<'p>(program: &'p Program, r: ItemRef, diags: &Diagnostics) -> Option<RotorSource<'p>> {
    expand_within(program, r, &mut Vec::new(), diags)
}

fn expand_within<'p>(
    program: &'p Program,
    r: ItemRef,
    visiting: &mut Vec<ItemRef>,
    diags: &Diagnostics,
) -> Option<RotorSource<'p>> {
    match program.item(r) {
        Item::Rotor(rotor) => Some(RotorSource {
            name: rotor.name.clone(),
            span: rotor.span,
            stmts: rotor
                .stmts
                .iter()
                .map(|s| SourcedStmt { stmt: s, unit: r.unit })
                .collect(),
        }),
        Item::Variant(v) => {
            if visiting.contains(&r) {
                diags.push(
                    Diagnostic::error(Code::NameCycle, format!("variant `{}` is based on itself", v.name.name))
                        .at(v.base.span, "this base leads back to the variant")
                        .help("a variant must be based, directly or through other variants, on a plain rotor"),
                );
                return None;
            }
            visiting.push(r);
            let base = program
                .expect(r.unit, &v.base, ItemKind::Rotor, diags)
                .and_then(|b| expand_within(program, b, visiting, diags));
            visiting.pop();
            let mut stmts = base?.stmts;
            for name in &v.removes {
                remove(&mut stmts, name, &v.base, diags);
            }
            for s in &v.stmts {
                let new = SourcedStmt { stmt: s, unit: r.unit };
                let same = s
                    .key()
                    .and_then(|k| stmts.iter().position(|o| o.stmt.key().as_ref() == Some(&k)));
                match same {
                    Some(i) => stmts[i] = new,
                    None => stmts.push(new),
                }
            }
            Some(RotorSource {
                name: v.name.clone(),
                span: v.span,
                stmts,
            })
        }
        _ => None,
    }
}

fn remove(stmts: &mut Vec<SourcedStmt<'_>>, name: &Ident, base: &Ident, diags: &Diagnostics) {
    let before = stmts.len();
    stmts.retain(|s| s.stmt.name().is_none_or(|n| n.name != name.name));
    if stmts.len() < before {
        return;
    }
    let names = stmts.iter().filter_map(|s| s.stmt.name()).map(|n| n.name.as_str());
    let help = match did_you_mean(&name.name, names) {
        Some(s) => format!("did you mean `{s}`?"),
        None => format!("`remove` takes names declared in `{}`", base.name),
    };
    diags.push(
        Diagnostic::error(
            Code::NameRemoveUnknown,
            format!("`{}` has nothing named `{}` to remove", base.name, name.name),
        )
        .at(name.span, "not in the base rotor")
        .help(help),
    );
}
