//! The names an editor offers and follows: a file's top-level declarations by kind, and a rotor's
//! statements through its chain of variants (`rotor B = A with { … }` sees `A`'s too).

use crate::resolve::{ItemKind, ItemRef, Program};
use crate::syntax::ast::{Item, Stmt, StmtKind};

/// Variants may be chained this deep before the editor stops following (the checker reports
/// cycles; the editor only needs not to loop).
const MAX_VARIANT_HOPS: usize = 32;

/// The top-level names of file `unit` that are declarations of `kind`, with where they lead.
pub fn top_level(program: &Program, unit: usize, kind: ItemKind) -> Vec<(String, ItemRef)> {
    program.units[unit]
        .names
        .keys()
        .filter_map(|n| {
            let r = program.lookup(unit, n)?;
            (program.kind(r) == kind).then(|| (n.clone(), r))
        })
        .collect()
}

/// A statement and the file it is written in.
#[derive(Clone, Copy, Debug)]
pub struct RotorStmt<'p> {
    pub stmt: &'p Stmt,
    pub unit: usize,
}

/// The statements of rotor `name` (looked up from file `unit`): a variant's own first, then its
/// base's, so the first of a name is the one in force.
pub fn rotor_stmts<'p>(program: &'p Program, unit: usize, name: &str) -> Vec<RotorStmt<'p>> {
    let mut out = Vec::new();
    let mut next = program.lookup(unit, name);
    for _ in 0..MAX_VARIANT_HOPS {
        let Some(r) = next else { break };
        match program.item(r) {
            Item::Rotor(rotor) => {
                out.extend(rotor.stmts.iter().map(|stmt| RotorStmt { stmt, unit: r.unit }));
                break;
            }
            Item::Variant(v) => {
                out.extend(v.stmts.iter().map(|stmt| RotorStmt { stmt, unit: r.unit }));
                next = program.lookup(r.unit, &v.base.name);
            }
            _ => break,
        }
    }
    out
}

/// The statement of rotor `rotor` that declares `name`, if any.
pub fn rotor_stmt<'p>(program: &'p Program, unit: usize, rotor: &str, name: &str) -> Option<RotorStmt<'p>> {
    rotor_stmts(program, unit, rotor)
        .into_iter()
        .find(|s| s.stmt.name().is_some_and(|n| n.name == name))
}

/// What a rotor statement declares, as a word for completion details.
pub fn stmt_word(stmt: &Stmt) -> &'static str {
    match &stmt.kind {
        StmtKind::Let { .. } => "parameter",
        StmtKind::Node { .. } => "node",
        StmtKind::Shaft { .. } => "shaft",
        StmtKind::Element { kind, .. } => kind.keyword(),
        StmtKind::Amplifier { .. } => "amplifier",
        StmtKind::Sensor { .. } => "sensor",
        StmtKind::Controller { .. } => "controller",
    }
}
