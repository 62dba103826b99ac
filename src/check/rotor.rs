//! A rotor's statements → the checked [`Rotor`]: names and parameters, stations, shaft segments
//! and their mesh, elements, control; then the whole-rotor checks (support).

use std::collections::BTreeMap;

use super::eval::{coerce, eval, unknown_name, Env};
use super::topology::{self, Mesh, Segment, Station};
use super::{control, elements, Ctx};
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::model::Rotor;
use crate::resolve::{RotorSource, SourcedStmt};
use crate::syntax::ast::{ElementKind, Expr, Ident, NodeRef, StmtKind};
use crate::units::{Dimension, Quantity};

/// A `let` parameter, evaluated on first use.
enum Let {
    Pending { value: Expr, unit: usize },
    Evaluating,
    Done(Option<Quantity>),
}

/// What the statements of one rotor declare, for lookups while checking it.
pub struct Scope<'s> {
    pub rotor: &'s RotorSource<'s>,
    lets: BTreeMap<String, Let>,
    /// Declared names (nodes, elements, control), each to its statement.
    pub names: BTreeMap<String, &'s SourcedStmt<'s>>,
}

impl Scope<'_> {
    pub fn stmt(&self, name: &str) -> Option<&SourcedStmt<'_>> {
        self.names.get(name).copied()
    }
}

/// The expression environment of a rotor: its `let`s, then the names of the statement's file.
pub struct RotorEnv<'a, 'p, 's> {
    pub ctx: &'a mut Ctx<'p>,
    pub scope: &'a mut Scope<'s>,
    /// The file the statement being checked comes from.
    pub unit: usize,
}

impl<'a, 'p, 's> RotorEnv<'a, 'p, 's> {
    pub fn new(ctx: &'a mut Ctx<'p>, scope: &'a mut Scope<'s>, unit: usize) -> Self {
        RotorEnv { ctx, scope, unit }
    }
}

impl Env for RotorEnv<'_, '_, '_> {
    fn path(&mut self, path: &[Ident], diags: &Diagnostics) -> Option<Quantity> {
        let head = &path[0];
        if let Some(slot) = self.scope.lets.get_mut(&head.name) {
            if let Some(extra) = path.get(1) {
                diags.push(
                    Diagnostic::error(
                        Code::ValueWrongType,
                        format!("parameter `{}` is a number and has no fields", head.name),
                    )
                    .at(extra.span, "nothing to select")
                    .help("a `let` parameter is used by its name alone"),
                );
                return None;
            }
            return match std::mem::replace(slot, Let::Evaluating) {
                Let::Done(v) => {
                    *slot = Let::Done(v);
                    v
                }
                Let::Evaluating => {
                    diags.push(
                        Diagnostic::error(Code::NameCycle, format!("parameter `{}` depends on itself", head.name))
                            .at(head.span, "used while it is being computed")
                            .help("give one parameter of the cycle a value that does not refer back"),
                    );
                    None
                }
                Let::Pending { value, unit } => {
                    if self.ctx.depth >= super::MAX_REFERENCE_DEPTH {
                        *slot = Let::Pending { value, unit };
                        diags.push(super::too_deep(head));
                        return None;
                    }
                    let outer = std::mem::replace(&mut self.unit, unit);
                    self.ctx.depth += 1;
                    let v = eval(&value, self, diags);
                    self.ctx.depth -= 1;
                    self.unit = outer;
                    self.scope.lets.insert(head.name.clone(), Let::Done(v));
                    v
                }
            };
        }
        if let Some(v) = self.ctx.item_field(self.unit, path) {
            return v;
        }
        if self.scope.names.contains_key(&head.name) {
            diags.push(
                Diagnostic::error(
                    Code::NameWrongKind,
                    format!("`{}` is a declaration of the rotor, not a value", head.name),
                )
                .at(head.span, "not a value")
                .help("expressions may refer to `let` parameters and to fields of materials and fluids"),
            );
            return None;
        }
        let lets: Vec<&str> = self.scope.lets.keys().map(String::as_str).collect();
        diags.push(unknown_name(
            head,
            "parameter",
            lets,
            "declare it with `let` in the rotor, e.g. `let d = 6 mm`",
        ));
        None
    }
}

pub fn check_rotor(ctx: &mut Ctx, source: &RotorSource) -> Option<Rotor> {
    let diags = ctx.diags;
    let errors_before = diags.error_count();
    let mut scope = Scope {
        rotor: source,
        lets: BTreeMap::new(),
        names: BTreeMap::new(),
    };
    declare(&mut scope, source, diags);
    evaluate_lets(ctx, &mut scope, diags);

    let stations = stations(ctx, &mut scope, diags);
    let (segments, all_checked) = segments(ctx, &mut scope, &stations, diags);
    // Without a mesh nothing can be placed, but the elements' fields are still checked. A shaft
    // statement with an error (already reported) leaves the rest of the shaft short of it: a mesh
    // of the others would report its stations as gaps and as off the shaft, errors of things
    // that are right.
    let mesh = all_checked
        .then(|| topology::mesh(source, &stations, &segments, diags))
        .flatten()
        .filter(|m| ctx.room_for_mesh(m.len(), &source.name));
    let mut rotor = Rotor {
        name: source.name.name.clone(),
        nodes: mesh.as_ref().map(Mesh::fe_nodes).unwrap_or_default(),
        segments: segments.iter().map(Segment::model).collect(),
        shaft: mesh.as_ref().map(|m| m.shaft_elements(&segments)).unwrap_or_default(),
        disks: Vec::new(),
        flexible_disks: Vec::new(),
        bearings: Vec::new(),
        pedestals: Vec::new(),
        couplings: Vec::new(),
        er_dampers: Vec::new(),
        amplifiers: Vec::new(),
        sensors: Vec::new(),
        controllers: Vec::new(),
        span: source.span,
    };
    elements::check_elements(ctx, &mut scope, mesh.as_ref(), &mut rotor);
    control::check_control(ctx, &mut scope, mesh.as_ref(), &mut rotor);
    if mesh.is_some() {
        warn_unsupported(source, diags);
    }
    // A rotor without a mesh was either diagnosed or had a part (a material) that was.
    (mesh.is_some() && diags.error_count() == errors_before).then_some(rotor)
}

/// Fill the scope: `let`s and declared names, diagnosing duplicates.
fn declare<'s>(scope: &mut Scope<'s>, source: &'s RotorSource, diags: &Diagnostics) {
    let mut first: BTreeMap<&str, &Ident> = BTreeMap::new();
    for s in &source.stmts {
        let Some(name) = s.stmt.name() else { continue };
        if let Some(prev) = first.insert(name.name.as_str(), name) {
            diags.push(
                Diagnostic::error(
                    Code::NameDuplicate,
                    format!("`{}` is declared twice in rotor `{}`", name.name, source.name.name),
                )
                .at(name.span, "declared again here")
                .also(prev.span, "first declared here")
                .help("nodes, parameters, elements and controls of a rotor share one namespace; rename one"),
            );
            first.insert(name.name.as_str(), prev);
            continue;
        }
        match &s.stmt.kind {
            StmtKind::Let { value, .. } => {
                scope.lets.insert(
                    name.name.clone(),
                    Let::Pending {
                        value: value.clone(),
                        unit: s.unit,
                    },
                );
            }
            _ => {
                scope.names.insert(name.name.clone(), s);
            }
        }
    }
}

/// Evaluate every parameter, used or not, so a mistake in one is never silently ignored.
fn evaluate_lets(ctx: &mut Ctx, scope: &mut Scope, diags: &Diagnostics) {
    let rotor = scope.rotor;
    for s in &rotor.stmts {
        if let StmtKind::Let { name, .. } = &s.stmt.kind {
            RotorEnv::new(ctx, scope, s.unit).path(std::slice::from_ref(name), diags);
        }
    }
}

/// `node NAME at X` statements, with their positions checked as lengths.
fn stations(ctx: &mut Ctx, scope: &mut Scope, diags: &Diagnostics) -> Vec<Station> {
    let rotor = scope.rotor;
    let nodes: Vec<&SourcedStmt> = rotor
        .stmts
        .iter()
        .filter(|s| matches!(s.stmt.kind, StmtKind::Node { .. }))
        .collect();
    let mut out = Vec::new();
    for s in nodes {
        let StmtKind::Node { name, at } = &s.stmt.kind else {
            continue;
        };
        if scope.names.get(&name.name).is_none_or(|d| !std::ptr::eq(*d, s)) {
            continue; // a duplicate, already reported
        }
        let mut env = RotorEnv::new(ctx, scope, s.unit);
        let Some(q) = eval(at, &mut env, diags) else {
            continue;
        };
        match coerce(q, Dimension::LENGTH, "mm", at.span, "node position") {
            Ok(x) => out.push(Station { name: name.clone(), x }),
            Err(d) => diags.push(d),
        }
    }
    topology::check_positions(&out, diags);
    out
}

/// The checked `shaft` statements, and whether every one of them checked.
fn segments(ctx: &mut Ctx, scope: &mut Scope, stations: &[Station], diags: &Diagnostics) -> (Vec<Segment>, bool) {
    let rotor = scope.rotor;
    let shafts: Vec<&SourcedStmt> = rotor
        .stmts
        .iter()
        .filter(|s| matches!(s.stmt.kind, StmtKind::Shaft { .. }))
        .collect();
    let by_name: BTreeMap<&str, &Station> = stations.iter().map(|s| (s.name.name.as_str(), s)).collect();
    let checked: Vec<Segment> = shafts
        .iter()
        .filter_map(|s| topology::segment(ctx, scope, s, &by_name, diags))
        .collect();
    let all = checked.len() == shafts.len();
    (checked, all)
}

/// A named station's FE node, or the FE node `node(N)`; diagnosed when neither exists. Without
/// a mesh (the shaft had errors) there is nothing to place on.
pub fn node_of(r: &NodeRef, scope: &Scope, mesh: Option<&Mesh>, diags: &Diagnostics) -> Option<u32> {
    let mesh = mesh?;
    match r {
        NodeRef::Number { number, span } => mesh.by_number(*number, *span, diags),
        NodeRef::Named(ident) => mesh.by_name(ident, scope, diags),
    }
}

/// A rotor with nothing to ground. Judged on the statements, so a support whose fields have an
/// error still counts.
fn warn_unsupported(source: &RotorSource, diags: &Diagnostics) {
    let supported = source.stmts.iter().any(|s| {
        matches!(
            s.stmt.kind,
            StmtKind::Element {
                kind: ElementKind::Bearing | ElementKind::Coupling | ElementKind::ErDamper,
                ..
            }
        )
    });
    if !supported {
        let name = &source.name;
        diags.push(
            Diagnostic::warning(Code::TopologyUnsupported, format!("rotor `{}` has no support", name.name))
                .at(name.span, "nothing connects this rotor to ground")
                .help("without a bearing, coupling or damper the rotor has rigid-body modes at 0 Hz; add `bearing NAME at NODE { k: …, c: … }`"),
        );
    }
}
