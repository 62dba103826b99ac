//! Variants: `rotor B = A with { remove x; … }` becomes A's statements with `x` removed, each
//! redeclared name replaced in place, and the new declarations appended.

use std::collections::{BTreeMap, BTreeSet};

use super::load::Program;
use super::scope::{ItemKind, ItemRef};
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::source::Span;
use crate::suggest::did_you_mean;
use crate::syntax::ast::{Ident, Item, Stmt, VariantDecl};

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
    Expander::new(program).expand(r, diags)
}

/// The most statements the variants of one compile may expand to, all rotors together: each
/// expanded rotor is checked in full, so a chain of N variants that each add a statement costs
/// N²/2 (5,000 such variants would be 12.5·10⁶ statements, a minute and gigabytes). 2·10⁵ is
/// about half a second of checking, and two hundred variants of a 1,000-statement rotor.
pub const MAX_EXPANDED_STATEMENTS: usize = 200_000;

/// Expands variants, remembering each one's statements: a chain of N variants costs N edits,
/// however many of its variants are expanded (the file's every rotor is). The statements it
/// produces are counted against [`MAX_EXPANDED_STATEMENTS`], so the time and memory of expanding
/// and checking stay linear in a bounded total.
pub struct Expander<'p> {
    program: &'p Program,
    done: BTreeMap<ItemRef, Option<Vec<SourcedStmt<'p>>>>,
    /// Statements expanded so far: each variant's once, when remembered, and each plain rotor's
    /// when returned.
    expanded: usize,
    /// Set once the budget is passed: nothing more is expanded.
    over_budget: bool,
}

impl<'p> Expander<'p> {
    pub fn new(program: &'p Program) -> Expander<'p> {
        Expander {
            program,
            done: BTreeMap::new(),
            expanded: 0,
            over_budget: false,
        }
    }

    /// Expand the rotor or variant `r`. `None` (with a diagnostic) when its base cannot be found.
    pub fn expand(&mut self, r: ItemRef, diags: &Diagnostics) -> Option<RotorSource<'p>> {
        let program = self.program;
        let (name, span) = match program.item(r) {
            Item::Rotor(rotor) => (rotor.name.clone(), rotor.span),
            Item::Variant(v) => (v.name.clone(), v.span),
            _ => return None,
        };
        if self.over_budget {
            return None;
        }
        let stmts = self.stmts(r, diags)?;
        // A variant's statements were counted when it was remembered.
        let plain = matches!(program.item(r), Item::Rotor(_));
        if plain && !self.count(stmts.len(), span, diags) {
            return None;
        }
        Some(RotorSource { name, span, stmts })
    }

    /// Count `n` more expanded statements; past the budget, diagnose once (at `span`, the
    /// rotor being expanded) and return `false`.
    fn count(&mut self, n: usize, span: Span, diags: &Diagnostics) -> bool {
        self.expanded += n;
        if self.expanded <= MAX_EXPANDED_STATEMENTS {
            return true;
        }
        if !self.over_budget {
            self.over_budget = true;
            diags.push(
                Diagnostic::error(
                    Code::VariantsTooLarge,
                    format!(
                        "the rotors and variants expand to more than {MAX_EXPANDED_STATEMENTS} statements together"
                    ),
                )
                .at(span, "the budget is passed while expanding this one")
                .help(
                    "each variant is checked as a whole rotor, so a long chain of variants that each add statements \
                     grows as the square of its length; base the variants on one plain rotor, or split the file",
                ),
            );
        }
        false
    }

    /// The statements of `r`: walk down the chain of bases (iteratively: a chain may be
    /// thousands long) to a plain rotor or an expanded variant, then apply each variant's edits
    /// on the way back up.
    fn stmts(&mut self, r: ItemRef, diags: &Diagnostics) -> Option<Vec<SourcedStmt<'p>>> {
        let program = self.program;
        let mut chain: Vec<(ItemRef, &'p VariantDecl)> = Vec::new();
        let mut on_chain = BTreeSet::new();
        let mut at = r;
        let mut cycle = false;
        let mut stmts = loop {
            if let Some(done) = self.done.get(&at) {
                break done.clone();
            }
            match program.item(at) {
                Item::Rotor(rotor) => {
                    break Some(
                        rotor
                            .stmts
                            .iter()
                            .map(|s| SourcedStmt { stmt: s, unit: at.unit })
                            .collect(),
                    )
                }
                Item::Variant(v) => {
                    if !on_chain.insert(at) {
                        // Not remembered: each variant of the cycle reports it from its side.
                        cycle = true;
                        diags.push(
                            Diagnostic::error(Code::NameCycle, format!("variant `{}` is based on itself", v.name.name))
                                .at(v.base.span, "this base leads back to the variant")
                                .help("a variant must be based, directly or through other variants, on a plain rotor"),
                        );
                        break None;
                    }
                    chain.push((at, v));
                    match program.expect(at.unit, &v.base, ItemKind::Rotor, diags) {
                        Some(base) => at = base,
                        None => break None,
                    }
                }
                _ => break None,
            }
        };
        while let Some((at, v)) = chain.pop() {
            stmts = stmts.map(|base| edit(base, v, at.unit, diags));
            let remembered = stmts.as_ref().map_or(0, Vec::len);
            if !self.count(remembered, v.span, diags) {
                return None;
            }
            if !cycle {
                self.done.insert(at, stmts.clone());
            }
        }
        stmts
    }
}

/// A variant's edits on its base's statements: removes, then each declaration replacing the
/// one of its name in place or appended. Linear in the statements.
fn edit<'p>(
    mut stmts: Vec<SourcedStmt<'p>>,
    v: &'p VariantDecl,
    unit: usize,
    diags: &Diagnostics,
) -> Vec<SourcedStmt<'p>> {
    if !v.removes.is_empty() {
        let present: BTreeSet<&str> = stmts
            .iter()
            .filter_map(|s| s.stmt.name())
            .map(|n| n.name.as_str())
            .collect();
        let mut seen: BTreeMap<&str, &Ident> = BTreeMap::new();
        for name in &v.removes {
            if let Some(first) = seen.insert(name.name.as_str(), name) {
                removed_twice(v, name, first, diags);
            } else if !present.contains(name.name.as_str()) {
                unknown_remove(&stmts, name, &v.base, diags);
            }
        }
        let removed: BTreeSet<&str> = v.removes.iter().map(|n| n.name.as_str()).collect();
        stmts.retain(|s| s.stmt.name().is_none_or(|n| !removed.contains(n.name.as_str())));
    }
    let mut index: BTreeMap<String, usize> = BTreeMap::new();
    for (i, s) in stmts.iter().enumerate() {
        if let Some(k) = s.stmt.key() {
            index.entry(k).or_insert(i);
        }
    }
    let mut declared: BTreeMap<String, &Stmt> = BTreeMap::new();
    for s in &v.stmts {
        let new = SourcedStmt { stmt: s, unit };
        let Some(k) = s.key() else {
            stmts.push(new);
            continue;
        };
        if let Some(first) = declared.get(&k) {
            duplicate(v, s, first, &k, diags);
            continue;
        }
        declared.insert(k.clone(), s);
        match index.get(&k) {
            Some(&i) => stmts[i] = new,
            None => {
                index.insert(k, stmts.len());
                stmts.push(new);
            }
        }
    }
    stmts
}

/// A variant that declares one name twice: which would it mean?
fn duplicate(v: &VariantDecl, again: &Stmt, first: &Stmt, key: &str, diags: &Diagnostics) {
    let span = |s: &Stmt| s.name().map_or(s.span, |n| n.span);
    diags.push(
        Diagnostic::error(
            Code::NameDuplicate,
            format!("`{key}` is declared twice in variant `{}`", v.name.name),
        )
        .at(span(again), "declared again here")
        .also(span(first), "first declared here")
        .help("a variant replaces a name of its base once; keep one of the two declarations"),
    );
}

/// A variant that removes one name twice: the second says nothing, and may be a slip for
/// another name.
fn removed_twice(v: &VariantDecl, again: &Ident, first: &Ident, diags: &Diagnostics) {
    diags.push(
        Diagnostic::error(
            Code::NameDuplicate,
            format!("`{}` is removed twice in variant `{}`", again.name, v.name.name),
        )
        .at(again.span, "removed again here")
        .also(first.span, "first removed here")
        .help("remove each name of the base once; was another name meant?"),
    );
}

fn unknown_remove(stmts: &[SourcedStmt<'_>], name: &Ident, base: &Ident, diags: &Diagnostics) {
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
