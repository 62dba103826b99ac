//! File scopes: the top-level names of each file, and lookups that follow `use` into other files.

use std::collections::BTreeMap;

use super::load::Program;
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::source::{SourceId, Span};
use crate::suggest::did_you_mean;
use crate::syntax::ast::{self, Item};

/// What a top-level name is bound to in its file: one of the file's items (by index), which for
/// a `use` means "look further in the imported file".
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Binding {
    pub item: usize,
    pub span: Span,
}

/// A declaration found by a lookup: file index and item index.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct ItemRef {
    pub unit: usize,
    pub item: usize,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ItemKind {
    Material,
    Fluid,
    Rotor,
    Study,
}

impl ItemKind {
    pub fn word(self) -> &'static str {
        match self {
            ItemKind::Material => "material",
            ItemKind::Fluid => "fluid",
            ItemKind::Rotor => "rotor",
            ItemKind::Study => "study",
        }
    }
}

/// The names a file declares; a second declaration of a name is diagnosed and ignored.
pub fn names(_id: SourceId, file: &ast::File, diags: &Diagnostics) -> BTreeMap<String, Binding> {
    let mut names: BTreeMap<String, Binding> = BTreeMap::new();
    for (index, item) in file.items.iter().enumerate() {
        let ident = item_name(item);
        if let Some(first) = names.get(&ident.name) {
            diags.push(
                Diagnostic::error(
                    Code::NameDuplicate,
                    format!("`{}` is declared twice in this file", ident.name),
                )
                .at(ident.span, "declared again here")
                .also(first.span, "first declared here")
                .help("rename one of them, or import under another name with `as`"),
            );
            continue;
        }
        names.insert(
            ident.name.clone(),
            Binding {
                item: index,
                span: ident.span,
            },
        );
    }
    names
}

fn item_name(item: &Item) -> &ast::Ident {
    match item {
        Item::Use(u) => u.binding(),
        Item::Material(d) | Item::Fluid(d) => &d.name,
        Item::Rotor(r) => &r.name,
        Item::Variant(v) => &v.name,
        Item::Study(s) => &s.name,
    }
}

/// Imports are followed at most this far (a chain of files re-importing one name).
/// "a material", "an amplifier".
pub fn a(word: &str) -> String {
    let article = if word.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    };
    format!("{article} {word}")
}

const MAX_IMPORT_HOPS: usize = 32;

impl Program {
    /// The declaration `name` refers to in file `unit`, following imports.
    pub fn lookup(&self, unit: usize, name: &str) -> Option<ItemRef> {
        let (mut unit, mut name) = (unit, name.to_string());
        for _ in 0..MAX_IMPORT_HOPS {
            let binding = self.units[unit].names.get(&name)?;
            match &self.units[unit].ast.items[binding.item] {
                Item::Use(u) => {
                    unit = *self.units[unit].imports.get(&binding.item)?;
                    name = u.path.last()?.name.clone();
                }
                _ => {
                    return Some(ItemRef {
                        unit,
                        item: binding.item,
                    })
                }
            }
        }
        None
    }

    pub fn item(&self, r: ItemRef) -> &Item {
        &self.units[r.unit].ast.items[r.item]
    }

    pub fn kind(&self, r: ItemRef) -> ItemKind {
        match self.item(r) {
            Item::Material(_) => ItemKind::Material,
            Item::Fluid(_) => ItemKind::Fluid,
            Item::Rotor(_) | Item::Variant(_) => ItemKind::Rotor,
            Item::Study(_) => ItemKind::Study,
            Item::Use(_) => unreachable!("lookup follows imports"),
        }
    }

    /// Look `ident` up as a `kind`; `None`, with a diagnostic, when it is unknown or of another
    /// kind. A name bound by a `use` that failed gets no second diagnostic: the import's says why.
    pub fn expect(&self, unit: usize, ident: &ast::Ident, kind: ItemKind, diags: &Diagnostics) -> Option<ItemRef> {
        match self.lookup(unit, &ident.name) {
            Some(r) if self.kind(r) == kind => return Some(r),
            Some(r) => diags.push(
                Diagnostic::error(
                    Code::NameWrongKind,
                    format!("`{}` is {}, not {}", ident.name, a(self.kind(r).word()), a(kind.word())),
                )
                .at(ident.span, format!("expected {}", a(kind.word())))
                .also(item_name(self.item(r)).span, "declared here")
                .help(format!("name {} here", a(kind.word()))),
            ),
            None if self.is_import(unit, &ident.name) => {}
            None => diags.push(self.unknown(unit, ident, kind)),
        }
        None
    }

    /// Whether `name` is bound by a `use` in file `unit` (which, if the lookup failed, failed).
    fn is_import(&self, unit: usize, name: &str) -> bool {
        let u = &self.units[unit];
        u.names
            .get(name)
            .is_some_and(|b| matches!(u.ast.items[b.item], Item::Use(_)))
    }

    fn unknown(&self, unit: usize, ident: &ast::Ident, kind: ItemKind) -> Diagnostic {
        let candidates = self.units[unit]
            .names
            .keys()
            .filter(|n| self.lookup(unit, n).is_some_and(|r| self.kind(r) == kind))
            .map(String::as_str);
        let help = match did_you_mean(&ident.name, candidates) {
            Some(s) => format!("did you mean `{s}`?"),
            None if kind == ItemKind::Material => {
                format!(
                    "declare `material {} {{ … }}` or import one, e.g. `use std::materials::steel`",
                    ident.name
                )
            }
            None if kind == ItemKind::Fluid => {
                format!(
                    "declare `fluid {} {{ … }}` or import one from `std::fluids`",
                    ident.name
                )
            }
            None => format!(
                "declare a {} named `{}` in this file or import it with `use`",
                kind.word(),
                ident.name
            ),
        };
        Diagnostic::error(Code::NameUnknown, format!("unknown {} `{}`", kind.word(), ident.name))
            .at(ident.span, format!("no {} of this name", kind.word()))
            .help(help)
    }

    /// Diagnose every `use` whose item the imported file does not declare.
    pub fn check_imports(&self, diags: &Diagnostics) {
        for unit in &self.units {
            for (&item, &target) in &unit.imports {
                let Item::Use(u) = &unit.ast.items[item] else {
                    continue;
                };
                let Some(last) = u.path.last() else { continue };
                if self.lookup(target, &last.name).is_some() {
                    continue;
                }
                let target_names = self.units[target].names.keys().map(String::as_str);
                let file = &self.sources.get(SourceId(target as u32)).name;
                let help = match did_you_mean(&last.name, target_names) {
                    Some(s) => format!("did you mean `{s}`?"),
                    None => format!(
                        "`{file}` declares: {}",
                        self.units[target].names.keys().cloned().collect::<Vec<_>>().join(", ")
                    ),
                };
                diags.push(
                    Diagnostic::error(Code::ImportUnknownItem, format!("`{file}` has no `{}`", last.name))
                        .at(last.span, "not declared there")
                        .help(help),
                );
            }
        }
    }
}
