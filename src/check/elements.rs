//! Element statements (`disk`, `flexible_disk`, `bearing`, `coupling`, `er_damper`) → model
//! elements, with the checks that involve more than one field.

use std::collections::BTreeMap;
use std::f64::consts::PI;

use super::eval::unknown_name;
use super::fields::{check_record, in_unit, missing_field, Fields};
use super::rotor::{node_of, RotorEnv, Scope};
use super::schema::{self, DISK};
use super::supports;
use super::topology::Mesh;
use super::Ctx;
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::model::{Bearing, Coupling, Disk, ErDamper, FlexibleDisk, Pedestal, Ref, Rotor};
use crate::resolve::SourcedStmt;
use crate::source::Span;
use crate::syntax::ast::{ElementKind, Ident, StmtKind};

pub fn check_elements(ctx: &mut Ctx, scope: &mut Scope, mesh: Option<&Mesh>, rotor: &mut Rotor) {
    let diags = ctx.diags;
    let source = scope.rotor;
    let mut placed: BTreeMap<(ElementKind, u32), Span> = BTreeMap::new();
    // Bearings on pedestals, resolved once every pedestal is checked (they may come later).
    let mut carried: Vec<(usize, Ident)> = Vec::new();
    for s in &source.stmts {
        let StmtKind::Element {
            kind, name, at, record, ..
        } = &s.stmt.kind
        else {
            continue;
        };
        if scope.names.get(&name.name).is_none_or(|d| !std::ptr::eq(*d, s)) {
            continue; // a duplicate, already reported
        }
        let node = node_of(at, scope, mesh, diags);
        let what = format!("{} `{}`", kind.keyword(), name.name);
        let fields = check_record(
            record,
            schema::element(*kind).fields,
            &what,
            &mut RotorEnv::new(ctx, scope, s.unit),
            diags,
        );
        let (Some(node), Some(f)) = (node, fields) else {
            continue;
        };
        if !one_per_node(*kind, node, name.span, &mut placed, diags) {
            continue;
        }
        let (name, span) = (name.name.clone(), s.stmt.span);
        match kind {
            ElementKind::Disk => rotor.disks.extend(disk(ctx, s, &f, name, node, span)),
            ElementKind::FlexibleDisk => rotor.flexible_disks.extend(flexible_disk(ctx, s, &f, name, node, span)),
            ElementKind::Bearing => {
                let Some(support) = supports::support(&f, &what, diags) else {
                    continue;
                };
                if let Some(failure) = supports::not_passive(&support, false) {
                    diags.push(supports::passivity(&what, s.stmt.span, failure, false));
                }
                if let Some(pedestal) = f.name("on") {
                    carried.push((rotor.bearings.len(), pedestal.clone()));
                }
                rotor.bearings.push(Bearing {
                    name,
                    node,
                    support,
                    on: None,
                    span,
                });
            }
            ElementKind::Pedestal => rotor.pedestals.extend(pedestal(&f, &what, name, node, span, diags)),
            ElementKind::Coupling => rotor.couplings.push(Coupling {
                name,
                node,
                density: get(&f, "density"),
                radius: get(&f, "radius"),
                length: get(&f, "length"),
                k: get(&f, "k"),
                c: get(&f, "c"),
                span,
            }),
            ElementKind::ErDamper => rotor.er_dampers.extend(er_damper(ctx, s, &f, name, node, span)),
        }
    }
    for (bearing, pedestal) in carried {
        let index = rotor.pedestals.iter().position(|p| p.name == pedestal.name);
        match index {
            Some(index) => {
                rotor.bearings[bearing].on = Some(Ref {
                    index,
                    name: pedestal.name,
                })
            }
            None => match scope.stmt(&pedestal.name) {
                // A pedestal with errors of its own, reported there.
                Some(s) if is_pedestal(&s.stmt.kind) => {}
                Some(s) => diags.push(
                    Diagnostic::error(Code::NameWrongKind, format!("`{}` is not a pedestal", pedestal.name))
                        .at(pedestal.span, "expected a pedestal")
                        .also(s.stmt.name().map_or(s.stmt.span, |n| n.span), "declared here")
                        .help("`on:` names a `pedestal` of this rotor; leave it out for a bearing to ground"),
                ),
                None => diags.push(unknown_name(
                    &pedestal,
                    "pedestal",
                    rotor.pedestals.iter().map(|p| p.name.as_str()),
                    "declare it with `pedestal NAME at NODE { mass: …, k: … }` in the rotor",
                )),
            },
        }
    }
}

fn is_pedestal(kind: &StmtKind) -> bool {
    matches!(
        kind,
        StmtKind::Element {
            kind: ElementKind::Pedestal,
            ..
        }
    )
}

/// A pedestal: `mass` or `mass_y` and `mass_z` (positive), and a passive support to ground.
fn pedestal(f: &Fields, what: &str, name: String, node: u32, span: Span, diags: &Diagnostics) -> Option<Pedestal> {
    let masses = match (f.scalar("mass"), f.scalar("mass_y"), f.scalar("mass_z")) {
        (Some(m), None, None) => Some((m, m)),
        (None, Some(y), Some(z)) => Some((y, z)),
        _ => None,
    };
    if masses.is_none() {
        let code = if f.has("mass") {
            Code::FieldConflict
        } else {
            Code::FieldMissing
        };
        diags.push(
            Diagnostic::error(code, format!("{what} needs `mass`, or `mass_y` and `mass_z`"))
                .at(f.span, "its mass")
                .help("a pedestal is a mass on springs: give `mass: 20 kg`, or `mass_y` and `mass_z` (not both forms)"),
        );
    }
    let support = supports::support(f, what, diags);
    let failure = support.as_ref().and_then(|s| supports::not_passive(s, true));
    if let Some(failure) = failure {
        diags.push(supports::passivity(what, span, failure, true));
    }
    let ((mass_y, mass_z), Some(support), None) = (masses?, support, failure) else {
        return None;
    };
    Some(Pedestal {
        name,
        node,
        mass_y,
        mass_z,
        support,
        span,
    })
}

/// One flexible disk, one ER damper and one coupling per FE node: each is the node's own body
/// (a plate clamped to it, a damper riding on it, the coupling fixed to it); two would overlap.
fn one_per_node(
    kind: ElementKind,
    node: u32,
    span: Span,
    placed: &mut BTreeMap<(ElementKind, u32), Span>,
    diags: &Diagnostics,
) -> bool {
    if !matches!(
        kind,
        ElementKind::FlexibleDisk | ElementKind::ErDamper | ElementKind::Coupling
    ) {
        return true;
    }
    match placed.get(&(kind, node)) {
        None => {
            placed.insert((kind, node), span);
            true
        }
        Some(first) => {
            diags.push(
                Diagnostic::error(
                    Code::TopologyShared,
                    format!("a second {} at FE node {node}", kind.keyword()),
                )
                .at(span, "another one at the same node")
                .also(*first, "the first one")
                .help(format!(
                    "a node carries at most one {}; move one to another node",
                    kind.keyword()
                )),
            );
            false
        }
    }
}

/// A field the schema guarantees (required or defaulted) once the record checked clean.
fn get(f: &Fields, name: &str) -> f64 {
    f.scalar(name).unwrap_or_default()
}

/// A rigid disk from `mass`, `ip`, `id`, or from `outer_radius`, `thickness`, `material`.
fn disk(ctx: &mut Ctx, s: &SourcedStmt, f: &Fields, name: String, node: u32, span: Span) -> Option<Disk> {
    const LUMPED: [&str; 3] = ["mass", "ip", "id"];
    const GEOMETRY: [&str; 4] = ["inner_radius", "outer_radius", "thickness", "material"];
    let diags = ctx.diags;
    let lumped = LUMPED.iter().any(|n| f.has(n));
    let geometric = GEOMETRY.iter().any(|n| f.has(n));
    if lumped && geometric {
        let a = LUMPED.iter().find(|n| f.has(n)).copied().unwrap_or("mass");
        let b = GEOMETRY.iter().find(|n| f.has(n)).copied().unwrap_or("material");
        diags.push(
            Diagnostic::error(
                Code::FieldConflict,
                format!("disk `{name}` mixes the lumped form (`{a}`) and the geometric form (`{b}`)"),
            )
            .at(f.span(b), "geometric field")
            .also(f.span(a), "lumped field")
            .help("give either `mass`, `ip`, `id`, or `outer_radius`, `thickness`, `material` (and `inner_radius`)"),
        );
        return None;
    }
    let required: &[&str] = if lumped { &LUMPED } else { &GEOMETRY[1..] };
    let missing: Vec<&str> = required.iter().copied().filter(|n| !f.has(n)).collect();
    for m in &missing {
        let spec = DISK.field(m).expect("disk fields");
        diags.push(missing_field(f.span, spec, &format!("disk `{name}`")));
    }
    if !missing.is_empty() {
        return None;
    }
    if lumped {
        return Some(Disk {
            name,
            node,
            mass: get(f, "mass"),
            ip: get(f, "ip"),
            id: get(f, "id"),
            span,
        });
    }
    let material = ctx.material(s.unit, f.name("material")?)?;
    let (ri, ro, h) = (get(f, "inner_radius"), get(f, "outer_radius"), get(f, "thickness"));
    radii_in_order(f, "inner_radius", ri, ro, &name, diags)?;
    // Solid annular cylinder: m = ρπ(r_o² − r_i²)h, I_p = m(r_o² + r_i²)/2, I_d = I_p/2 + m h²/12.
    let mass = material.rho * PI * (ro * ro - ri * ri) * h;
    let ip = mass * (ro * ro + ri * ri) / 2.0;
    let id = ip / 2.0 + mass * h * h / 12.0;
    Some(Disk {
        name,
        node,
        mass,
        ip,
        id,
        span,
    })
}

fn flexible_disk(
    ctx: &mut Ctx,
    s: &SourcedStmt,
    f: &Fields,
    name: String,
    node: u32,
    span: Span,
) -> Option<FlexibleDisk> {
    let diags = ctx.diags;
    let material = ctx.material(s.unit, f.name("material")?)?;
    let (ri, ro) = (get(f, "inner_radius"), get(f, "outer_radius"));
    radii_in_order(f, "inner_radius", ri, ro, &name, diags)?;
    let clamp = f.scalar("clamp_radius").unwrap_or(ri);
    if clamp < ri || clamp >= ro {
        diags.push(
            Diagnostic::error(
                Code::FieldOutOfBounds,
                format!(
                    "`clamp_radius` ({}) lies outside the disk ({} to {})",
                    in_unit(clamp, "mm"),
                    in_unit(ri, "mm"),
                    in_unit(ro, "mm")
                ),
            )
            .at(f.span("clamp_radius"), "outside the plate")
            .help("the clamp holds the plate from its bore outwards: inner_radius ≤ clamp_radius < outer_radius"),
        );
        return None;
    }
    Some(FlexibleDisk {
        name,
        node,
        inner_radius: ri,
        outer_radius: ro,
        thickness: get(f, "thickness"),
        material,
        clamp_radius: clamp,
        clamp_thickness: get(f, "clamp_thickness"),
        elements: f.count("elements")? as u32,
        span,
    })
}

fn er_damper(ctx: &mut Ctx, s: &SourcedStmt, f: &Fields, name: String, node: u32, span: Span) -> Option<ErDamper> {
    let diags = ctx.diags;
    let fluid = ctx.fluid(s.unit, f.name("fluid")?)?;
    let (ri, ro) = (get(f, "inner_radius"), get(f, "outer_radius"));
    radii_in_order(f, "inner_radius", ri, ro, &name, diags)?;
    Some(ErDamper {
        name,
        node,
        fluid,
        outer_radius: ro,
        inner_radius: ri,
        gap: get(f, "gap"),
        plates: f.count("plates")? as u32,
        mass: get(f, "mass"),
        k: get(f, "k"),
        span,
    })
}

/// `inner < outer`, or a diagnostic at the inner radius.
fn radii_in_order(
    f: &Fields,
    inner_field: &str,
    inner: f64,
    outer: f64,
    name: &str,
    diags: &Diagnostics,
) -> Option<()> {
    if inner < outer {
        return Some(());
    }
    diags.push(
        Diagnostic::error(
            Code::FieldOutOfBounds,
            format!(
                "`{name}`: `{inner_field}` ({}) must be less than `outer_radius` ({})",
                in_unit(inner, "mm"),
                in_unit(outer, "mm")
            ),
        )
        .at(f.span(inner_field), "not inside the outer radius")
        .also(f.span("outer_radius"), "outer radius")
        .help("the inner radius is the bore; it must be smaller than the outer radius"),
    );
    None
}
