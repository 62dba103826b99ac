//! Document symbols: the root file's materials, fluids, rotors (with their named statements) and
//! studies, in declaration order.

use super::names::stmt_word;
use crate::resolve::Program;
use crate::source::Span;
use crate::syntax::ast::{Item, Stmt};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SymbolKind {
    Material,
    Fluid,
    Rotor,
    Study,
    /// A rotor's `let`.
    Parameter,
    Node,
    /// Elements, sensors, amplifiers and controllers.
    Component,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Symbol {
    pub name: String,
    /// `campbell of test_rig`, `variant of test_rig`, `bearing`.
    pub detail: String,
    pub kind: SymbolKind,
    /// The whole declaration, and its name.
    pub span: Span,
    pub name_span: Span,
    pub children: Vec<Symbol>,
}

pub fn symbols(program: &Program) -> Vec<Symbol> {
    let Some(root) = program.units.first() else {
        return Vec::new();
    };
    root.ast
        .items
        .iter()
        .filter_map(|item| {
            let leaf = |kind, detail: String, name: &crate::syntax::ast::Ident, span| Symbol {
                name: name.name.clone(),
                detail,
                kind,
                span,
                name_span: name.span,
                children: Vec::new(),
            };
            Some(match item {
                Item::Use(_) => return None,
                Item::Material(d) => leaf(SymbolKind::Material, "material".into(), &d.name, d.span),
                Item::Fluid(d) => leaf(SymbolKind::Fluid, "fluid".into(), &d.name, d.span),
                Item::Rotor(r) => Symbol {
                    children: statements(&r.stmts),
                    ..leaf(SymbolKind::Rotor, "rotor".into(), &r.name, r.span)
                },
                Item::Variant(v) => Symbol {
                    children: statements(&v.stmts),
                    ..leaf(
                        SymbolKind::Rotor,
                        format!("variant of {}", v.base.name),
                        &v.name,
                        v.span,
                    )
                },
                Item::Study(s) => leaf(
                    SymbolKind::Study,
                    format!("{} of {}", s.kind.name, s.rotor.name),
                    &s.name,
                    s.span,
                ),
            })
        })
        .collect()
}

fn statements(stmts: &[Stmt]) -> Vec<Symbol> {
    stmts
        .iter()
        .filter_map(|s| {
            let name = s.name()?;
            let word = stmt_word(s);
            let kind = match word {
                "parameter" => SymbolKind::Parameter,
                "node" => SymbolKind::Node,
                _ => SymbolKind::Component,
            };
            Some(Symbol {
                name: name.name.clone(),
                detail: word.to_string(),
                kind,
                span: s.span,
                name_span: name.span,
                children: Vec::new(),
            })
        })
        .collect()
}
