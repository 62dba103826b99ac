//! `study` declarations → checked [`Study`]s: the kind's schema, and every place, controller and
//! mesh field resolved against the checked rotor.

use std::collections::BTreeMap;

use super::eval::unknown_name;
use super::fields::{check_bounds, check_record, Checked, Fields};
use super::schema::{self, STUDIES};
use super::topology::fe_node;
use super::{Ctx, FileEnv};
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::model::{Param, Rotor, Study, StudyKind};
use crate::suggest::did_you_mean;
use crate::syntax::ast::{Ident, NodeRef, StudyDecl};

pub fn check_study(ctx: &mut Ctx, decl: &StudyDecl, rotors: &[Rotor]) -> Option<Study> {
    let diags = ctx.diags;
    let Some(kind) = StudyKind::ALL.iter().copied().find(|k| k.keyword() == decl.kind.name) else {
        let kinds = StudyKind::ALL.iter().map(|k| k.keyword());
        let help = match did_you_mean(&decl.kind.name, kinds.clone()) {
            Some(k) => format!("did you mean `{k}`?"),
            None => format!("the study kinds are: {}", kinds.collect::<Vec<_>>().join(", ")),
        };
        diags.push(
            Diagnostic::error(
                Code::NameUnknownKind,
                format!("unknown study kind `{}`", decl.kind.name),
            )
            .at(decl.kind.span, "not a study kind")
            .help(help),
        );
        return None;
    };
    let schema = STUDIES
        .iter()
        .find(|s| s.kind == kind.keyword())
        .expect("a schema per study kind");
    let rotor_ok = ctx
        .program
        .expect(0, &decl.rotor, crate::resolve::ItemKind::Rotor, diags)
        .is_some();
    let what = format!("study `{}`", decl.name.name);
    let fields = check_record(&decl.record, schema.fields, &what, &mut FileEnv { ctx, unit: 0 }, diags);
    // A rotor with errors was reported already; its study cannot be resolved against it.
    let rotor = rotors.iter().find(|r| r.name == decl.rotor.name);
    let (true, Some(fields), Some(rotor)) = (rotor_ok, fields, rotor) else {
        return None;
    };
    let params = params(&fields, rotor, diags)?;
    if kind == StudyKind::Convergence && !values_in_bounds(&fields, diags) {
        return None;
    }
    Some(Study {
        name: decl.name.name.clone(),
        kind,
        rotor: rotor.name.clone(),
        params,
        span: decl.span,
    })
}

fn params(fields: &Fields, rotor: &Rotor, diags: &Diagnostics) -> Option<BTreeMap<String, Param>> {
    let mut out = BTreeMap::new();
    let mut ok = true;
    for (name, value) in fields.iter() {
        match param(value, rotor, diags) {
            Some(p) => {
                out.insert(name.to_string(), p);
            }
            None => ok = false,
        }
    }
    ok.then_some(out)
}

fn param(value: &Checked, rotor: &Rotor, diags: &Diagnostics) -> Option<Param> {
    Some(match value {
        Checked::Scalar(v) => Param::Scalar(*v),
        Checked::Count(n) => Param::Count(*n),
        Checked::Choice(c) => Param::Name(c.to_string()),
        Checked::Name(ident) => Param::Name(controller(ident, rotor, diags)?),
        Checked::Place(r) => place(r, rotor, diags)?,
        Checked::Range(r) => Param::Range(*r),
        Checked::List(v) => Param::List(v.clone()),
        Checked::Counts(v) => Param::Counts(v.clone()),
        Checked::Record(f) => Param::Record(params(f, rotor, diags)?),
        Checked::Path(p) => Param::Name(mesh_field(p, rotor, diags)?),
    })
}

/// The only name a study field takes is a controller's.
fn controller(ident: &Ident, rotor: &Rotor, diags: &Diagnostics) -> Option<String> {
    if rotor.controllers.iter().any(|c| c.name == ident.name) {
        return Some(ident.name.clone());
    }
    let names = rotor.controllers.iter().map(|c| c.name.as_str());
    diags.push(unknown_name(
        ident,
        "controller",
        names,
        &format!("rotor `{}` declares no controller of this name", rotor.name),
    ));
    None
}

/// Every named place of the rotor and its FE node: elements, sensors, stations.
fn places(rotor: &Rotor) -> Vec<(&str, u32)> {
    let mut out: Vec<(&str, u32)> = Vec::new();
    out.extend(rotor.disks.iter().map(|e| (e.name.as_str(), e.node)));
    out.extend(rotor.flexible_disks.iter().map(|e| (e.name.as_str(), e.node)));
    out.extend(rotor.bearings.iter().map(|e| (e.name.as_str(), e.node)));
    out.extend(rotor.couplings.iter().map(|e| (e.name.as_str(), e.node)));
    out.extend(rotor.er_dampers.iter().map(|e| (e.name.as_str(), e.node)));
    out.extend(rotor.sensors.iter().map(|e| (e.name.as_str(), e.node)));
    out.extend(
        rotor
            .nodes
            .iter()
            .filter_map(|n| n.name.as_deref().map(|name| (name, n.number))),
    );
    out
}

fn place(r: &NodeRef, rotor: &Rotor, diags: &Diagnostics) -> Option<Param> {
    match r {
        NodeRef::Number { number, span } => match fe_node(*number, rotor.nodes.len(), *span) {
            Ok(node) => Some(Param::Node { node, name: None }),
            Err(d) => {
                diags.push(d);
                None
            }
        },
        NodeRef::Named(ident) => {
            let all = places(rotor);
            match all.iter().find(|(n, _)| *n == ident.name) {
                Some((_, node)) => Some(Param::Node {
                    node: *node,
                    name: Some(ident.name.clone()),
                }),
                None => {
                    let names = all.iter().map(|(n, _)| *n);
                    diags.push(unknown_name(
                        ident,
                        "place",
                        names,
                        &format!(
                            "name an element, sensor or node of rotor `{}`, or write `node(N)`",
                            rotor.name
                        ),
                    ));
                    None
                }
            }
        }
    }
}

/// `plate.elements`: an element of the rotor and a whole-number field of its kind.
fn mesh_field(path: &[Ident], rotor: &Rotor, diags: &Diagnostics) -> Option<String> {
    let kind = if rotor.flexible_disks.iter().any(|d| d.name == path[0].name) {
        Some(&schema::FLEXIBLE_DISK)
    } else {
        None
    };
    let Some(kind) = kind else {
        let names = rotor.flexible_disks.iter().map(|d| d.name.as_str());
        diags.push(unknown_name(
            &path[0],
            "flexible disk",
            names,
            "`vary` takes `DISK.elements`, for a flexible disk of the rotor",
        ));
        return None;
    };
    let field = path.get(1).map(|f| f.name.as_str());
    let is_count = field
        .and_then(|f| kind.field(f))
        .is_some_and(|s| matches!(s.ty, schema::FieldType::Count));
    if path.len() != 2 || !is_count {
        let at = path.get(1).map_or(path[0].span, |f| f.span);
        diags.push(
            Diagnostic::error(
                Code::FieldUnknown,
                format!("`vary` needs a whole-number field of `{}`", path[0].name),
            )
            .at(at, "not a mesh field")
            .help(format!("write `{}.elements`", path[0].name)),
        );
        return None;
    }
    Some(format!("{}.{}", path[0].name, path[1].name))
}

/// A convergence study's `values` must each be a valid value of the field it varies.
fn values_in_bounds(fields: &Fields, diags: &Diagnostics) -> bool {
    let (Some(Checked::Path(path)), Some(Checked::Counts(values))) = (fields.get("vary"), fields.get("values")) else {
        return true;
    };
    let Some(spec) = path.get(1).and_then(|f| schema::FLEXIBLE_DISK.field(&f.name)) else {
        return true;
    };
    let span = fields.span("values");
    values.iter().all(|&v| check_bounds(v as f64, spec, span, diags))
}
