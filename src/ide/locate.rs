//! What the parsed root file has at an offset: a field's name (with its schema entry and value),
//! a name that refers to a declaration, or a kind word. Hover and go-to-definition read this.

use crate::check::schema::{self, FieldSpec, FieldType, NameKind, Schema};
use crate::resolve::Program;
use crate::source::Span;
use crate::syntax::ast::{Expr, ExprKind, Ident, Item, NodeRef, Record, Stmt, StmtKind, UseDecl, Value};

#[derive(Clone, Debug)]
pub enum Found<'p> {
    /// A field's name in a record whose schema is known, with its value and the rotor in scope.
    Field {
        spec: &'static FieldSpec,
        kind: &'static str,
        name: &'p Ident,
        value: &'p Value,
        rotor: Option<String>,
    },
    /// A name of the root file's scope: a material, fluid, rotor or study.
    TopLevel(&'p Ident),
    /// A name declared by a statement of rotor `rotor`: a node, element, sensor, parameter, ….
    InRotor { ident: &'p Ident, rotor: String },
    /// The name a `use` binds.
    Import { decl: &'p UseDecl, ident: &'p Ident },
    /// A kind word: `bearing`, a study's `campbell`, a controller's `pid`.
    Kind { schema: &'static Schema, span: Span },
}

/// Whether `offset` is in `span` or just after it (where a cursor after a word stands).
fn on(span: Span, offset: u32) -> bool {
    span.start <= offset && offset <= span.end
}

/// What is at byte `offset` of the root file (`None`: blank, a number, a keyword).
pub fn find(program: &Program, offset: u32) -> Option<Found<'_>> {
    let root = program.units.first()?;
    root.ast.items.iter().find_map(|item| item_at(item, offset))
}

fn item_at(item: &Item, offset: u32) -> Option<Found<'_>> {
    match item {
        Item::Use(u) => {
            let ident = u.binding();
            (on(u.span, offset) && u.path.iter().chain(&u.alias).any(|i| on(i.span, offset)))
                .then_some(Found::Import { decl: u, ident })
        }
        Item::Material(d) | Item::Fluid(d) => {
            if !on(d.span, offset) {
                return None;
            }
            if on(d.name.span, offset) {
                return Some(Found::TopLevel(&d.name));
            }
            let s = if matches!(item, Item::Material(_)) {
                &schema::MATERIAL
            } else {
                &schema::FLUID
            };
            record_at(&d.record, s.fields, s.kind, None, offset)
        }
        Item::Rotor(r) => {
            if !on(r.span, offset) {
                return None;
            }
            if on(r.name.span, offset) {
                return Some(Found::TopLevel(&r.name));
            }
            r.stmts.iter().find_map(|s| stmt_at(s, &r.name.name, offset))
        }
        Item::Variant(v) => {
            if !on(v.span, offset) {
                return None;
            }
            if on(v.name.span, offset) {
                return Some(Found::TopLevel(&v.name));
            }
            if on(v.base.span, offset) {
                return Some(Found::TopLevel(&v.base));
            }
            if let Some(i) = v.removes.iter().find(|i| on(i.span, offset)) {
                return Some(Found::InRotor {
                    ident: i,
                    rotor: v.base.name.clone(),
                });
            }
            v.stmts.iter().find_map(|s| stmt_at(s, &v.name.name, offset))
        }
        Item::Study(s) => {
            if !on(s.span, offset) {
                return None;
            }
            let kind = schema::STUDIES.iter().find(|k| k.kind == s.kind.name);
            if on(s.kind.span, offset) {
                return kind.map(|schema| Found::Kind {
                    schema,
                    span: s.kind.span,
                });
            }
            if on(s.name.span, offset) {
                return Some(Found::TopLevel(&s.name));
            }
            if on(s.rotor.span, offset) {
                return Some(Found::TopLevel(&s.rotor));
            }
            let kind = kind?;
            record_at(&s.record, kind.fields, kind.kind, Some(&s.rotor.name), offset)
        }
    }
}

fn stmt_at<'p>(stmt: &'p Stmt, rotor: &str, offset: u32) -> Option<Found<'p>> {
    if !on(stmt.span, offset) {
        return None;
    }
    let in_rotor = |ident: &'p Ident| Found::InRotor {
        ident,
        rotor: rotor.to_string(),
    };
    let node = |r: &'p NodeRef| match r {
        NodeRef::Named(i) if on(i.span, offset) => Some(in_rotor(i)),
        _ => None,
    };
    if let Some(name) = stmt.name().filter(|n| on(n.span, offset)) {
        return Some(in_rotor(name));
    }
    let rotor = Some(rotor);
    match &stmt.kind {
        StmtKind::Let { value, .. } | StmtKind::Node { at: value, .. } => expr_at(value, None, rotor, offset),
        StmtKind::Shaft { from, to, record } => node(from)
            .or_else(|| node(to))
            .or_else(|| record_at(record, schema::SHAFT.fields, schema::SHAFT.kind, rotor, offset)),
        StmtKind::Element {
            kind,
            kind_span,
            at,
            record,
            ..
        } => {
            let s = schema::element(*kind);
            if on(*kind_span, offset) {
                return Some(Found::Kind {
                    schema: s,
                    span: *kind_span,
                });
            }
            node(at).or_else(|| record_at(record, s.fields, s.kind, rotor, offset))
        }
        StmtKind::Amplifier { target, record, .. } => {
            if on(target.span, offset) {
                return Some(in_rotor(target));
            }
            record_at(record, schema::AMPLIFIER.fields, schema::AMPLIFIER.kind, rotor, offset)
        }
        StmtKind::Sensor { at, record, .. } => node(at).or_else(|| {
            let r = record.as_ref()?;
            record_at(r, schema::SENSOR.fields, schema::SENSOR.kind, rotor, offset)
        }),
        StmtKind::Controller { kind, record, .. } => {
            let s = schema::CONTROLLERS.iter().find(|s| s.kind == kind.name)?;
            if on(kind.span, offset) {
                return Some(Found::Kind {
                    schema: s,
                    span: kind.span,
                });
            }
            record_at(record, s.fields, s.kind, rotor, offset)
        }
    }
}

fn record_at<'p>(
    record: &'p Record,
    fields: &'static [FieldSpec],
    kind: &'static str,
    rotor: Option<&str>,
    offset: u32,
) -> Option<Found<'p>> {
    if !on(record.span, offset) {
        return None;
    }
    for field in &record.fields {
        let spec = fields.iter().find(|f| f.name == field.name.name);
        if on(field.name.span, offset) {
            return spec.map(|spec| Found::Field {
                spec,
                kind,
                name: &field.name,
                value: &field.value,
                rotor: rotor.map(str::to_string),
            });
        }
        if on(field.value.span(), offset) {
            return value_at(&field.value, spec?, rotor, offset);
        }
    }
    None
}

fn value_at<'p>(value: &'p Value, spec: &'static FieldSpec, rotor: Option<&str>, offset: u32) -> Option<Found<'p>> {
    match value {
        Value::Expr(e) => expr_at(e, Some(spec), rotor, offset),
        Value::Range { start, stop, step, .. } => [start, stop, step]
            .into_iter()
            .find_map(|e| expr_at(e, Some(spec), rotor, offset)),
        Value::List { items, .. } => items.iter().find_map(|v| value_at(v, spec, rotor, offset)),
        Value::Record(r) => match spec.ty {
            FieldType::Record(fields) => record_at(r, fields, spec.name, rotor, offset),
            _ => None,
        },
        Value::Table { record, .. } => match spec.ty {
            FieldType::Coefficient(dim) => record_at(record, schema::table_fields(dim), "table", rotor, offset),
            _ => None,
        },
    }
}

/// A name inside an expression: what it refers to depends on the field it is the value of.
fn expr_at<'p>(expr: &'p Expr, spec: Option<&FieldSpec>, rotor: Option<&str>, offset: u32) -> Option<Found<'p>> {
    if !on(expr.span, offset) {
        return None;
    }
    match &expr.kind {
        ExprKind::Path(path) => {
            let head = path.first().filter(|h| on(h.span, offset))?;
            let top_level = matches!(
                spec.map(|s| s.ty),
                Some(FieldType::Name(NameKind::Material | NameKind::Fluid))
            );
            match rotor {
                // A parameter, node, element or sensor of the rotor; `steel.rho` a material's field.
                Some(rotor) if !top_level && path.len() == 1 => Some(Found::InRotor {
                    ident: head,
                    rotor: rotor.to_string(),
                }),
                _ => Some(Found::TopLevel(head)),
            }
        }
        ExprKind::Neg(inner) => expr_at(inner, spec, rotor, offset),
        ExprKind::Binary { lhs, rhs, .. } => {
            expr_at(lhs, spec, rotor, offset).or_else(|| expr_at(rhs, spec, rotor, offset))
        }
        ExprKind::Quantity { .. } | ExprKind::Pi | ExprKind::NodeNumber(_) => None,
    }
}
