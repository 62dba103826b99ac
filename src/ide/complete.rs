//! Completion at an offset: keywords, the fields of the kind being written (from its schema, with
//! their units and docs), the names a field may take (materials and fluids in scope, a rotor's
//! nodes, elements, sensors, …), the choices of a choice field, and units of the field's dimension.

use super::context::{self, Place};
use super::names::{rotor_stmts, stmt_word, top_level};
use crate::check::fields_doc::{bounds_text, default_text, type_text};
use crate::check::schema::{self, FieldSpec, FieldType, NameKind};
use crate::resolve::{ItemKind, Program, STDLIB};
use crate::syntax;
use crate::syntax::ast::{ElementKind, Item, StmtKind};
use crate::units::{self, coerce, Dimension, Quantity};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompletionKind {
    Keyword,
    Field,
    /// A declared name: material, fluid, rotor, node, element, sensor, …
    Name,
    Unit,
    /// One word of a choice field (`timoshenko`), a study or controller kind, a stdlib module.
    Choice,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Completion {
    pub label: String,
    pub kind: CompletionKind,
    /// One line beside the label: a field's type, a name's kind, a unit's name.
    pub detail: String,
    /// Markdown shown on selection (a field's doc, default and bounds).
    pub doc: String,
}

/// The completions at byte `offset` of `text`, and where the word they replace starts.
/// `program` is the latest analysis that parsed (its names; the text may have changed since).
pub fn complete(text: &str, offset: usize, program: Option<&Program>) -> (usize, Vec<Completion>) {
    let cx = context::at(text, offset);
    let rotor = cx.frame.as_ref().and_then(|f| f.rotor.clone());
    let mut out = match &cx.place {
        Place::TopLevel => keywords(syntax::DECLARATION_KEYWORDS),
        Place::UsePath(words) => use_path(words),
        Place::Statement { variant } => {
            let mut k = keywords(syntax::STATEMENT_KEYWORDS);
            if *variant {
                k.extend(keywords(&["remove"]));
            }
            k
        }
        Place::NodeName => program.map_or_else(Vec::new, |p| {
            rotor_names(p, rotor.as_deref(), &|k| {
                matches!(k, StmtKind::Node { .. } | StmtKind::Element { .. })
            })
        }),
        Place::ControllerKind => kinds(schema::CONTROLLERS),
        Place::StudyKind => kinds(schema::STUDIES),
        Place::RotorName => program.map_or_else(Vec::new, |p| declared(p, ItemKind::Rotor)),
        Place::FieldName { fields, present, .. } => fields
            .iter()
            .filter(|f| !present.iter().any(|p| p == f.name))
            .map(field)
            .collect(),
        Place::FieldValue { field, after_number } => value(field, *after_number, program, rotor.as_deref()),
        Place::Member(name) => program.map_or_else(Vec::new, |p| members(p, name)),
        Place::Nothing => Vec::new(),
    };
    out.retain(|c| c.label.starts_with(&cx.prefix));
    (cx.word_start, out)
}

fn keywords(words: &[&str]) -> Vec<Completion> {
    words
        .iter()
        .map(|w| Completion {
            label: w.to_string(),
            kind: CompletionKind::Keyword,
            detail: "keyword".to_string(),
            doc: String::new(),
        })
        .collect()
}

fn kinds(schemas: &[schema::Schema]) -> Vec<Completion> {
    schemas
        .iter()
        .map(|s| Completion {
            label: s.kind.to_string(),
            kind: CompletionKind::Choice,
            detail: "kind".to_string(),
            doc: s.doc.to_string(),
        })
        .collect()
}

/// A field of a schema: its type in the detail, its doc, default and bounds in the doc.
pub fn field(f: &FieldSpec) -> Completion {
    Completion {
        label: f.name.to_string(),
        kind: CompletionKind::Field,
        detail: type_text(f).replace("\\|", "|"),
        doc: format!("{}\n\ndefault: {} · bounds: {}", f.doc, default_text(f), bounds_text(f)),
    }
}

/// `use std::` → modules; `use std::MODULE::` → what the module declares.
fn use_path(words: &[String]) -> Vec<Completion> {
    let choice = |label: &str, detail: &str| Completion {
        label: label.to_string(),
        kind: CompletionKind::Choice,
        detail: detail.to_string(),
        doc: String::new(),
    };
    match words {
        [] => vec![choice("std", "the standard library")],
        [std] if std == "std" => STDLIB.iter().map(|(m, _)| choice(m, "stdlib module")).collect(),
        [std, module] if std == "std" => {
            let Some((_, text)) = STDLIB.iter().find(|(m, _)| m == module) else {
                return Vec::new();
            };
            let (file, _) = crate::syntax::parse(crate::source::SourceId(0), text);
            file.items
                .iter()
                .filter_map(|item| match item {
                    Item::Material(d) => Some(choice(&d.name.name, "material")),
                    Item::Fluid(d) => Some(choice(&d.name.name, "fluid")),
                    _ => None,
                })
                .collect()
        }
        _ => Vec::new(),
    }
}

/// The root file's names of one kind (declared there or imported).
fn declared(program: &Program, kind: ItemKind) -> Vec<Completion> {
    top_level(program, 0, kind)
        .into_iter()
        .map(|(name, _)| Completion {
            label: name,
            kind: CompletionKind::Name,
            detail: kind.word().to_string(),
            doc: String::new(),
        })
        .collect()
}

/// The names rotor `rotor` declares with statements that `keep` accepts, first of each name.
fn rotor_names(program: &Program, rotor: Option<&str>, keep: &dyn Fn(&StmtKind) -> bool) -> Vec<Completion> {
    let Some(rotor) = rotor else { return Vec::new() };
    let mut out: Vec<Completion> = Vec::new();
    for s in rotor_stmts(program, 0, rotor) {
        let Some(name) = s.stmt.name() else { continue };
        if !keep(&s.stmt.kind) || out.iter().any(|c| c.label == name.name) {
            continue;
        }
        out.push(Completion {
            label: name.name.clone(),
            kind: CompletionKind::Name,
            detail: stmt_word(s.stmt).to_string(),
            doc: s.stmt.docs.join("\n"),
        });
    }
    out
}

/// What a field's value may be.
fn value(spec: &FieldSpec, after_number: bool, program: Option<&Program>, rotor: Option<&str>) -> Vec<Completion> {
    let names = |keep: &dyn Fn(&StmtKind) -> bool| program.map_or_else(Vec::new, |p| rotor_names(p, rotor, keep));
    match spec.ty {
        FieldType::Name(NameKind::Material) => program.map_or_else(Vec::new, |p| declared(p, ItemKind::Material)),
        FieldType::Name(NameKind::Fluid) => program.map_or_else(Vec::new, |p| declared(p, ItemKind::Fluid)),
        FieldType::Name(NameKind::Sensor) => names(&|k| matches!(k, StmtKind::Sensor { .. })),
        FieldType::Name(NameKind::Amplifier) => names(&|k| matches!(k, StmtKind::Amplifier { .. })),
        FieldType::Name(NameKind::Controller) => names(&|k| matches!(k, StmtKind::Controller { .. })),
        FieldType::Name(NameKind::Pedestal) => names(&|k| {
            matches!(
                k,
                StmtKind::Element {
                    kind: ElementKind::Pedestal,
                    ..
                }
            )
        }),
        FieldType::Place => names(&|k| {
            matches!(
                k,
                StmtKind::Node { .. } | StmtKind::Element { .. } | StmtKind::Sensor { .. }
            )
        }),
        FieldType::Path => names(&|k| matches!(k, StmtKind::Element { .. })),
        FieldType::Choice(options) => options
            .iter()
            .map(|o| Completion {
                label: o.to_string(),
                kind: CompletionKind::Choice,
                detail: spec.name.to_string(),
                doc: String::new(),
            })
            .collect(),
        FieldType::Quantity(dim) | FieldType::Range(dim) | FieldType::List(dim) | FieldType::Coefficient(dim) => {
            if after_number {
                units_of(dim, spec.unit)
            } else {
                let mut out = names(&|k| matches!(k, StmtKind::Let { .. }));
                if matches!(spec.ty, FieldType::Coefficient(_)) {
                    out.extend(keywords(&["table"]));
                }
                out
            }
        }
        FieldType::Count | FieldType::CountList | FieldType::Record(_) => Vec::new(),
    }
}

/// The prefixes offered with a prefixable unit (the registry accepts them all).
const COMMON_PREFIXES: &[&str] = &["µ", "m", "k", "M", "G"];

/// Units a quantity of `dim` may be written in: the field's display unit, then every unit of the
/// registry that the language accepts for it (the spin/frequency rule included), with the common
/// prefixes.
fn units_of(dim: Dimension, display: &str) -> Vec<Completion> {
    let mut out: Vec<Completion> = Vec::new();
    let mut push = |label: String, detail: String| {
        if !label.is_empty() && !out.iter().any(|c| c.label == label) {
            out.push(Completion {
                label,
                kind: CompletionKind::Unit,
                detail,
                doc: String::new(),
            });
        }
    };
    push(display.to_string(), format!("unit of {}", dim.describe()));
    for u in units::units() {
        if coerce(Quantity::new(1.0, u.dim), dim).is_err() {
            continue;
        }
        push(u.symbol.to_string(), u.name.to_string());
        if u.prefixable {
            for (p, name, _) in units::prefixes().iter().filter(|(p, _, _)| COMMON_PREFIXES.contains(p)) {
                push(format!("{p}{}", u.symbol), format!("{name}{}", u.name));
            }
        }
    }
    out
}

/// After `NAME.`: the fields of the material or fluid `NAME`.
fn members(program: &Program, name: &str) -> Vec<Completion> {
    let Some(r) = program.lookup(0, name) else {
        return Vec::new();
    };
    let fields = match program.kind(r) {
        ItemKind::Material => schema::MATERIAL.fields,
        ItemKind::Fluid => schema::FLUID.fields,
        _ => return Vec::new(),
    };
    fields.iter().map(field).collect()
}
