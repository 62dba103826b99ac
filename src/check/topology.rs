//! The shaft line: stations (`node … at`), segments (`shaft A -> B`), their order, overlaps and
//! gaps, and the mesh: FE nodes numbered from 1 by axial position, as the paper numbers them.

use std::collections::BTreeMap;

use super::eval::unknown_name;
use super::fields::{check_record, in_unit, Fields};
use super::rotor::{RotorEnv, Scope};
use super::schema::SHAFT;
use super::Ctx;
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::model::{BeamTheory, FeNode, Material, ShaftElement, ShaftSegment};
use crate::resolve::SourcedStmt;
use crate::source::Span;
use crate::syntax::ast::{Ident, NodeRef, StmtKind};

/// Most FE nodes a rotor may have.
pub const MAX_FE_NODES: usize = 1_000_000;
/// Most FE nodes the rotors of one file may have together: a checked node and its shaft element
/// take about 160 bytes, so 4·10⁶ are about 650 MB.
pub const MAX_MODEL_FE_NODES: usize = 4_000_000;
/// Two positions closer than this [m] are the same station.
const SAME_POSITION: f64 = 1e-9;

/// A named axial station.
#[derive(Clone, Debug)]
pub struct Station {
    pub name: Ident,
    pub x: f64,
}

/// A checked `shaft A -> B` statement.
#[derive(Clone, Debug)]
pub struct Segment {
    pub from: Ident,
    pub to: Ident,
    pub x0: f64,
    pub x1: f64,
    pub elements: u32,
    /// Whether `elements` was written, not defaulted.
    pub elements_given: bool,
    pub outer: f64,
    pub inner: f64,
    pub material: Material,
    pub theory: BeamTheory,
    pub span: Span,
}

impl Segment {
    pub fn model(&self) -> ShaftSegment {
        ShaftSegment {
            from: self.from.name.clone(),
            to: self.to.name.clone(),
            elements: self.elements,
            elements_given: self.elements_given,
            span: self.span,
        }
    }

    fn describe(&self) -> String {
        format!(
            "shaft {} -> {} ({} to {})",
            self.from.name,
            self.to.name,
            in_unit(self.x0, "mm"),
            in_unit(self.x1, "mm")
        )
    }
}

/// Two stations at one position.
pub fn check_positions(stations: &[Station], diags: &Diagnostics) {
    let mut sorted: Vec<&Station> = stations.iter().collect();
    sorted.sort_by(|a, b| a.x.total_cmp(&b.x));
    for pair in sorted.windows(2) {
        if (pair[1].x - pair[0].x).abs() < SAME_POSITION {
            let (first, second) = if pair[0].name.span < pair[1].name.span {
                (pair[0], pair[1])
            } else {
                (pair[1], pair[0])
            };
            diags.push(
                Diagnostic::error(
                    Code::TopologySamePosition,
                    format!(
                        "nodes `{}` and `{}` are both at {}",
                        first.name.name,
                        second.name.name,
                        in_unit(first.x, "mm")
                    ),
                )
                .at(second.name.span, "at the same position")
                .also(first.name.span, "as this node")
                .help("one station per position: remove one node and use the other's name"),
            );
        }
    }
}

/// Check one `shaft A -> B` statement.
pub fn segment(
    ctx: &mut Ctx,
    scope: &mut Scope,
    s: &SourcedStmt,
    stations: &BTreeMap<&str, &Station>,
    diags: &Diagnostics,
) -> Option<Segment> {
    let StmtKind::Shaft { from, to, record } = &s.stmt.kind else {
        return None;
    };
    let a = endpoint(from, stations, scope, diags);
    let b = endpoint(to, stations, scope, diags);
    let fields = check_record(
        record,
        SHAFT.fields,
        "shaft",
        &mut RotorEnv::new(ctx, scope, s.unit),
        diags,
    );
    let material = fields
        .as_ref()
        .and_then(|f| f.name("material"))
        .and_then(|m| ctx.material(s.unit, m));
    let (a, b, f, material) = (a?, b?, fields?, material?);
    let (outer, inner) = (f.scalar("diameter")?, f.scalar("inner_diameter")?);
    if inner >= outer {
        diags.push(
            Diagnostic::error(
                Code::FieldOutOfBounds,
                format!(
                    "`inner_diameter` ({}) must be less than `diameter` ({})",
                    in_unit(inner, "mm"),
                    in_unit(outer, "mm")
                ),
            )
            .at(f.span("inner_diameter"), "not less than the outer diameter")
            .also(f.span("diameter"), "outer diameter")
            .help("a hollow shaft's bore is smaller than its outside; use 0 mm (the default) for a solid shaft"),
        );
        return None;
    }
    let span = s.stmt.span;
    if (b.x - a.x).abs() < SAME_POSITION {
        diags.push(
            Diagnostic::error(
                Code::TopologyZeroLength,
                format!("shaft {} -> {} has zero length", a.name.name, b.name.name),
            )
            .at(span, format!("both ends at {}", in_unit(a.x, "mm")))
            .help("a segment joins two nodes at different positions"),
        );
        return None;
    }
    if b.x < a.x {
        diags.push(
            Diagnostic::error(
                Code::TopologyBackwards,
                format!("shaft {} -> {} runs backwards", a.name.name, b.name.name),
            )
            .at(
                from.span().to(to.span()),
                format!("from {} to {}", in_unit(a.x, "mm"), in_unit(b.x, "mm")),
            )
            .help(format!(
                "segments run towards larger positions: write `shaft {} -> {}`",
                b.name.name, a.name.name
            )),
        );
        return None;
    }
    Some(Segment {
        from: a.name.clone(),
        to: b.name.clone(),
        x0: a.x,
        x1: b.x,
        elements: f.count("elements")? as u32,
        // A defaulted field's span is its record's.
        elements_given: f.span("elements") != f.span,
        outer,
        inner,
        material,
        theory: theory(&f),
        span,
    })
}

fn theory(f: &Fields) -> BeamTheory {
    match f.choice("theory") {
        Some("rayleigh") => BeamTheory::Rayleigh,
        Some("euler_bernoulli") => BeamTheory::EulerBernoulli,
        _ => BeamTheory::Timoshenko,
    }
}

fn endpoint<'a>(
    r: &NodeRef,
    stations: &BTreeMap<&str, &'a Station>,
    scope: &Scope,
    diags: &Diagnostics,
) -> Option<&'a Station> {
    match r {
        NodeRef::Number { span, .. } => {
            diags.push(
                Diagnostic::error(Code::ValueWrongType, "a shaft segment runs between named nodes")
                    .at(*span, "FE node numbers exist only after meshing")
                    .help("declare the station with `node NAME at X` and use its name"),
            );
            None
        }
        NodeRef::Named(ident) => match stations.get(ident.name.as_str()) {
            Some(s) => Some(s),
            None => {
                station_not_found(ident, stations.keys().copied(), scope, diags);
                None
            }
        },
    }
}

fn station_not_found<'n>(ident: &Ident, names: impl IntoIterator<Item = &'n str>, scope: &Scope, diags: &Diagnostics) {
    if let Some(s) = scope.stmt(&ident.name) {
        if !matches!(s.stmt.kind, StmtKind::Node { .. }) {
            diags.push(
                Diagnostic::error(Code::NameWrongKind, format!("`{}` is not a node", ident.name))
                    .at(ident.span, "expected a node")
                    .also(s.stmt.name().map_or(s.stmt.span, |n| n.span), "declared here")
                    .help("name a station declared with `node NAME at X`"),
            );
        }
        // A node statement with no station had a bad position, already reported.
        return;
    }
    diags.push(unknown_name(ident, "node", names, "declare it with `node NAME at X`"));
}

/// The FE node `node(number)` of a rotor with `count` FE nodes, or the diagnostic saying why not.
pub fn fe_node(number: f64, count: usize, span: Span) -> Result<u32, Diagnostic> {
    let (code, message, label) = if number.fract() != 0.0 {
        (
            Code::ValueNotInteger,
            format!("`node({number})` needs a whole number"),
            "not a whole number",
        )
    } else if number < 1.0 || number > count as f64 {
        (
            Code::TopologyNodeNumber,
            format!("there is no FE node {number}: the rotor has nodes 1 to {count}"),
            "no such FE node",
        )
    } else {
        return Ok(number as u32);
    };
    Err(Diagnostic::error(code, message)
        .at(span, label)
        .help("FE nodes are numbered from 1 by axial position; `rotor check --emit model` lists them"))
}

/// Where a station falls on the mesh.
#[derive(Clone, Copy, Debug)]
enum Place {
    Node(u32),
    Inside,
    Off,
}

/// The meshed shaft line.
#[derive(Debug)]
pub struct Mesh {
    xs: Vec<f64>,
    /// Segments in axial order, as indices into the statement order.
    order: Vec<usize>,
    stations: BTreeMap<String, (Place, f64)>,
    names: BTreeMap<u32, String>,
    span: (f64, f64),
}

/// Order the segments, check that they join end to end, and mesh them.
pub fn mesh(
    source: &crate::resolve::RotorSource,
    stations: &[Station],
    segments: &[Segment],
    diags: &Diagnostics,
) -> Option<Mesh> {
    if segments.is_empty() {
        if !source
            .stmts
            .iter()
            .any(|s| matches!(s.stmt.kind, StmtKind::Shaft { .. }))
        {
            diags.push(
                Diagnostic::error(
                    Code::TopologyNoShaft,
                    format!("rotor `{}` has no shaft", source.name.name),
                )
                .at(source.name.span, "no `shaft` segment")
                .help("add at least one segment: `shaft A -> B { diameter: …, material: … }`"),
            );
        }
        return None;
    }
    let mut order: Vec<usize> = (0..segments.len()).collect();
    order.sort_by(|&a, &b| segments[a].x0.total_cmp(&segments[b].x0));
    let mut joined = true;
    for pair in order.windows(2) {
        let (prev, next) = (&segments[pair[0]], &segments[pair[1]]);
        if next.x0 < prev.x1 - SAME_POSITION {
            diags.push(
                Diagnostic::error(
                    Code::TopologyOverlap,
                    format!("{} overlaps {}", next.describe(), prev.describe()),
                )
                .at(next.span, "overlaps the other segment")
                .also(prev.span, "this segment")
                .help("segments join end to end: each starts at the node where the previous one ends"),
            );
            joined = false;
        } else if next.x0 > prev.x1 + SAME_POSITION {
            diags.push(
                Diagnostic::error(
                    Code::TopologyGap,
                    format!(
                        "the shaft has a gap from {} to {}",
                        in_unit(prev.x1, "mm"),
                        in_unit(next.x0, "mm")
                    ),
                )
                .at(next.span, "starts after the previous segment ends")
                .also(prev.span, "the previous segment ends here")
                .help(format!(
                    "add `shaft {} -> {} {{ … }}` or start this segment at `{}`",
                    prev.to.name, next.from.name, prev.to.name
                )),
            );
            joined = false;
        }
    }
    let total: usize = segments.iter().map(|s| s.elements as usize).sum::<usize>() + 1;
    if total > MAX_FE_NODES {
        diags.push(
            Diagnostic::error(Code::TopologyTooLarge, format!("the mesh would have {total} FE nodes"))
                .at(source.name.span, "too large a mesh")
                .help(format!(
                    "rotor handles at most {MAX_FE_NODES} FE nodes; use fewer `elements`"
                )),
        );
        return None;
    }
    if !joined {
        return None;
    }
    let mut xs = Vec::with_capacity(total);
    for &i in &order {
        let s = &segments[i];
        let n = s.elements as usize;
        xs.extend((0..n).map(|k| s.x0 + (s.x1 - s.x0) * k as f64 / n as f64));
    }
    xs.push(segments[order[order.len() - 1]].x1);
    let span = (xs[0], xs[xs.len() - 1]);
    let mut mesh = Mesh {
        xs,
        order,
        stations: BTreeMap::new(),
        names: BTreeMap::new(),
        span,
    };
    for s in stations {
        let place = mesh.place(s.x);
        match place {
            Place::Node(n) => {
                mesh.names.entry(n).or_insert_with(|| s.name.name.clone());
            }
            Place::Inside => {
                let seg = mesh.segment_containing(s.x, segments);
                diags.push(
                    Diagnostic::error(
                        Code::TopologyInsideSegment,
                        format!(
                            "node `{}` at {} lies inside {} but not on its mesh",
                            s.name.name,
                            in_unit(s.x, "mm"),
                            seg.describe()
                        ),
                    )
                    .at(s.name.span, "not an FE node")
                    .also(seg.span, "this segment")
                    .help(format!(
                        "split the segment at this node: `shaft {} -> {}` and `shaft {} -> {}`",
                        seg.from.name, s.name.name, s.name.name, seg.to.name
                    )),
                );
            }
            Place::Off => {}
        }
        mesh.stations.insert(s.name.name.clone(), (place, s.x));
    }
    Some(mesh)
}

impl Mesh {
    /// The number of FE nodes.
    pub fn len(&self) -> usize {
        self.xs.len()
    }

    fn place(&self, x: f64) -> Place {
        let i = self.xs.partition_point(|&p| p < x - SAME_POSITION);
        if i < self.xs.len() && (self.xs[i] - x).abs() < SAME_POSITION {
            Place::Node(i as u32 + 1)
        } else if x > self.span.0 && x < self.span.1 {
            Place::Inside
        } else {
            Place::Off
        }
    }

    fn segment_containing<'s>(&self, x: f64, segments: &'s [Segment]) -> &'s Segment {
        let i = self
            .order
            .iter()
            .copied()
            .find(|&i| segments[i].x0 <= x && x <= segments[i].x1)
            .unwrap_or(self.order[0]);
        &segments[i]
    }

    pub fn fe_nodes(&self) -> Vec<FeNode> {
        self.xs
            .iter()
            .enumerate()
            .map(|(i, &x)| FeNode {
                number: i as u32 + 1,
                x,
                name: self.names.get(&(i as u32 + 1)).cloned(),
            })
            .collect()
    }

    pub fn shaft_elements(&self, segments: &[Segment]) -> Vec<ShaftElement> {
        let mut out = Vec::with_capacity(self.xs.len() - 1);
        let mut left = 1u32;
        for &i in &self.order {
            let s = &segments[i];
            let length = (s.x1 - s.x0) / s.elements as f64;
            for _ in 0..s.elements {
                out.push(ShaftElement {
                    nodes: [left, left + 1],
                    length,
                    outer_diameter: s.outer,
                    inner_diameter: s.inner,
                    material: s.material.clone(),
                    theory: s.theory,
                    segment: i,
                });
                left += 1;
            }
        }
        out
    }

    /// The FE node `node(N)`.
    pub fn by_number(&self, number: f64, span: Span, diags: &Diagnostics) -> Option<u32> {
        fe_node(number, self.xs.len(), span).map_err(|d| diags.push(d)).ok()
    }

    /// The FE node of the station `ident`, diagnosed when it is not a station on the shaft.
    pub fn by_name(&self, ident: &Ident, scope: &Scope, diags: &Diagnostics) -> Option<u32> {
        match self.stations.get(&ident.name) {
            Some((Place::Node(n), _)) => Some(*n),
            Some((Place::Inside, _)) => None,
            Some((Place::Off, x)) => {
                diags.push(
                    Diagnostic::error(
                        Code::TopologyOffShaft,
                        format!("node `{}` at {} is not on the shaft", ident.name, in_unit(*x, "mm")),
                    )
                    .at(ident.span, "attached here")
                    .also(
                        scope.stmt(&ident.name).map_or(ident.span, |s| s.stmt.span),
                        "declared here",
                    )
                    .help(format!(
                        "the shaft runs from {} to {}; move the node or extend the shaft",
                        in_unit(self.span.0, "mm"),
                        in_unit(self.span.1, "mm")
                    )),
                );
                None
            }
            None => {
                station_not_found(ident, self.stations.keys().map(String::as_str), scope, diags);
                None
            }
        }
    }
}
