//! `study` declarations → checked [`Study`]s: the kind's schema, and every place, controller and
//! mesh field resolved against the checked rotor.

use std::cell::OnceCell;
use std::collections::{BTreeMap, HashMap};

use super::eval::unknown_name;
use super::fields::{check_bounds, check_record, in_unit, Checked, Fields};
use super::schema::{self, STUDIES};
use super::topology::fe_node;
use super::{Ctx, FileEnv};
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::model::{
    AmplitudeScale, Campbell, Coefficient, Convergence, Frame, Frf, Impulse, Initial, Modes, Place, PlotTime, Range,
    Ref, Rotor, Sensor, Settings, Simulate, Study, StudyKind, Support, Unbalance, UnbalanceLoad,
};
use crate::source::Span;
use crate::suggest::did_you_mean;
use crate::syntax::ast::{Ident, NodeRef, StudyDecl};

pub fn check_study(ctx: &mut Ctx, decl: &StudyDecl, rotors: &[Rotor], places: &Places) -> Option<Study> {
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
    if kind == StudyKind::Convergence && !values_in_bounds(&fields, diags) {
        return None;
    }
    let rotor_index = rotors.iter().position(|r| r.name == rotor.name)?;
    let resolved = resolve(&fields, "", rotor, &|| places.of(rotor_index), diags)?;
    let settings = Reader {
        fields: &fields,
        resolved,
        rotor,
        diags,
        study: &decl.name.name,
        span: decl.span,
    }
    .settings(kind)?;
    if !rotating_frame_possible(&settings, &fields, rotor, diags) {
        return None;
    }
    warn_outside_tables(&decl.name.name, settings.speed_span(), rotor, decl.span, diags);
    let study = Study {
        name: decl.name.name.clone(),
        rotor: rotor.name.clone(),
        rotor_index,
        doc: decl.docs.join(" "),
        settings,
        span: decl.span,
    };
    super::budget::check(&study, rotor, diags).then_some(study)
}

/// Every place, controller and mesh field of a study, resolved against its rotor, keyed by field
/// path (`output`, `unbalance.at`). All are resolved (and each failure diagnosed) before the
/// study is given up.
#[derive(Default)]
struct Resolved {
    places: BTreeMap<String, Place>,
    refs: BTreeMap<String, Ref>,
}

fn resolve<'r>(
    fields: &Fields,
    prefix: &str,
    rotor: &Rotor,
    named: &dyn Fn() -> &'r Named<'r>,
    diags: &Diagnostics,
) -> Option<Resolved> {
    let mut out = Resolved::default();
    let mut ok = true;
    for (name, value) in fields.iter() {
        let key = format!("{prefix}{name}");
        match value {
            Checked::Place(r) => match place(r, rotor, named, diags) {
                Some(p) => drop(out.places.insert(key, p)),
                None => ok = false,
            },
            Checked::Name(ident) => match controller(ident, rotor, diags) {
                Some(r) => drop(out.refs.insert(key, r)),
                None => ok = false,
            },
            Checked::Path(path) => match mesh_field(path, rotor, diags) {
                Some(r) => drop(out.refs.insert(key, r)),
                None => ok = false,
            },
            Checked::Record(inner) => match resolve(inner, &format!("{key}."), rotor, named, diags) {
                Some(r) => {
                    out.places.extend(r.places);
                    out.refs.extend(r.refs);
                }
                None => ok = false,
            },
            _ => {}
        }
    }
    ok.then_some(out)
}

/// Reads a study's checked fields into its kind's typed settings. A missing required field
/// (diagnosed by `check_record`) reads as `None`, and the study is dropped.
struct Reader<'a> {
    fields: &'a Fields,
    resolved: Resolved,
    rotor: &'a Rotor,
    diags: &'a Diagnostics,
    study: &'a str,
    span: Span,
}

impl Reader<'_> {
    fn settings(&self, kind: StudyKind) -> Option<Settings> {
        Some(match kind {
            StudyKind::Modes => Settings::Modes(Modes {
                speed: self.scalar("speed")?,
                voltage: self.scalar("voltage")?,
                count: self.count("count")?,
            }),
            StudyKind::Campbell => Settings::Campbell(Campbell {
                speed: self.range("speed")?,
                count: self.count("count")?,
                voltage: self.scalar("voltage")?,
                harmonics: self.list("harmonics")?,
                frequency_axis: self.axis("frequency_axis")?,
                color_by_log_dec: self.fields.choice("color_by")? == "log_dec",
            }),
            StudyKind::Frf => Settings::Frf(Frf {
                input: self.place("input")?,
                output: self.place("output")?,
                frequency: self.range("frequency")?,
                speed: self.scalar("speed")?,
                voltage: self.scalar("voltage")?,
                amplitude_scale: self.amplitude_scale()?,
            }),
            StudyKind::Unbalance => Settings::Unbalance(Unbalance {
                unbalance: self.load(self.fields, "")?,
                speed: self.range("speed")?,
                output: self.place("output")?,
                voltage: self.list("voltage")?,
                amplitude_scale: self.amplitude_scale()?,
            }),
            StudyKind::Impulse => {
                let sensor = self.rotor.sensors.first().map(|s| self.sensor_place(s));
                Settings::Impulse(Impulse {
                    at: self.place("at")?,
                    impulse: self.scalar("impulse")?,
                    voltage: self.list("voltage")?,
                    duration: self.scalar("duration")?,
                    output: self.output_or(sensor, "the first sensor")?,
                    time_step: self.scalar("time_step")?,
                    plot_time: self.plot_time()?,
                })
            }
            StudyKind::Simulate => self.simulate()?,
            StudyKind::Convergence => Settings::Convergence(Convergence {
                vary: self.mesh_field()?,
                values: match self.fields.get("values") {
                    Some(Checked::Counts(v)) => v.clone(),
                    _ => return None,
                },
                count: self.count("count")?,
                speed: self.scalar("speed")?,
            }),
        })
    }

    fn simulate(&self) -> Option<Settings> {
        let controller = self.resolved.refs.get("controller").cloned();
        // The loop reads the controller's sensor; a controller that reads none (and a run
        // without a controller) is recorded at the rotor's first sensor.
        let sensor = match controller
            .as_ref()
            .and_then(|c| self.rotor.controllers[c.index].sensor.clone())
        {
            Some(s) => Some(s),
            None => self.rotor.sensors.first().map(|s| Ref {
                index: 0,
                name: s.name.clone(),
            }),
        };
        let sensor_place = sensor.as_ref().map(|s| self.sensor_place(&self.rotor.sensors[s.index]));
        let unbalance = match self.fields.get("unbalance") {
            Some(Checked::Record(f)) => Some(self.load(f, "unbalance.")?),
            _ => None,
        };
        // Both problems are diagnosed before the study is given up.
        let output = self.output_or(sensor_place, "the controller's sensor, or the first sensor");
        let (start, duration) = (self.scalar("start")?, self.scalar("duration")?);
        if controller.is_some() && start >= duration {
            self.diags.push(
                Diagnostic::error(
                    Code::FieldConflict,
                    format!(
                        "the controller starts at {}, not before the run ends ({})",
                        in_unit(start, "s"),
                        in_unit(duration, "s")
                    ),
                )
                .at(self.fields.span("start"), "`start`")
                .also(self.fields.span("duration"), "`duration`")
                .help("lower `start` or lengthen `duration`: the controller must have time to act"),
            );
            return None;
        }
        let output = output?;
        Some(Settings::Simulate(Simulate {
            speed: self.scalar("speed")?,
            controller,
            sensor,
            duration,
            unbalance,
            output,
            frame: match self.fields.choice("frame")? {
                "fixed" => Frame::Fixed,
                _ => Frame::Rotating,
            },
            start,
            window: self.scalar("window")?,
            initial: match self.fields.choice("initial")? {
                "rest" => Initial::Rest,
                _ => Initial::Steady,
            },
            time_step: self.scalar("time_step")?,
            plot_time: self.plot_time()?,
        }))
    }

    fn amplitude_scale(&self) -> Option<AmplitudeScale> {
        Some(match self.fields.choice("amplitude_scale")? {
            "linear" => AmplitudeScale::Linear,
            _ => AmplitudeScale::Log,
        })
    }

    /// The figure's time span; an error where it ends before it starts.
    fn plot_time(&self) -> Option<PlotTime> {
        let (from, to) = (self.fields.scalar("plot_from"), self.fields.scalar("plot_to"));
        if let (Some(a), Some(b)) = (from, to) {
            if b <= a {
                self.diags.push(
                    Diagnostic::error(
                        Code::FieldConflict,
                        format!(
                            "the figure's time span ends ({}) before it starts ({})",
                            in_unit(b, "s"),
                            in_unit(a, "s")
                        ),
                    )
                    .at(self.fields.span("plot_to"), "`plot_to`")
                    .also(self.fields.span("plot_from"), "`plot_from`")
                    .help("give `plot_to` a later time than `plot_from`"),
                );
                return None;
            }
        }
        Some(PlotTime { from, to })
    }

    fn scalar(&self, field: &str) -> Option<f64> {
        self.fields.scalar(field)
    }

    fn count(&self, field: &str) -> Option<usize> {
        self.fields.count(field).map(|n| n as usize)
    }

    fn list(&self, field: &str) -> Option<Vec<f64>> {
        match self.fields.get(field)? {
            Checked::List(v) => Some(v.clone()),
            Checked::Scalar(v) => Some(vec![*v]),
            _ => None,
        }
    }

    /// An optional plot axis `[low, high]`: `Some(None)` when not given, `None` (diagnosed) when
    /// it is not two increasing values.
    fn axis(&self, field: &str) -> Option<Option<(f64, f64)>> {
        if !self.fields.has(field) {
            return Some(None);
        }
        let values = self.list(field)?;
        match values[..] {
            [low, high] if low < high => Some(Some((low, high))),
            _ => {
                self.diags.push(
                    Diagnostic::error(
                        Code::FieldOutOfBounds,
                        format!("`{field}` needs two values, low then high"),
                    )
                    .at(self.fields.span(field), "not [low, high]")
                    .help(format!("write e.g. `{field}: [0 Hz, 400 Hz]`")),
                );
                None
            }
        }
    }

    fn range(&self, field: &str) -> Option<Range> {
        match self.fields.get(field)? {
            Checked::Range(r) => Some(*r),
            _ => None,
        }
    }

    fn place(&self, path: &str) -> Option<Place> {
        self.resolved.places.get(path).cloned()
    }

    /// An unbalance record `{ at, mass, radius }`, its fields under `prefix`.
    fn load(&self, fields: &Fields, prefix: &str) -> Option<UnbalanceLoad> {
        Some(UnbalanceLoad {
            at: self.place(&format!("{prefix}at"))?,
            mass: fields.scalar("mass")?,
            radius: fields.scalar("radius")?,
        })
    }

    fn sensor_place(&self, s: &Sensor) -> Place {
        Place {
            node: s.node,
            label: s.name.clone(),
        }
    }

    /// The `output` given, else `fallback` (what the kind reads by default, named in `what`);
    /// with neither, a diagnostic: the study has nowhere to read its response.
    fn output_or(&self, fallback: Option<Place>, what: &str) -> Option<Place> {
        if self.fields.has("output") {
            return self.place("output");
        }
        if fallback.is_none() {
            self.diags.push(
                Diagnostic::error(
                    Code::FieldMissing,
                    format!(
                        "study `{}` needs an `output`: rotor `{}` has no sensor",
                        self.study, self.rotor.name
                    ),
                )
                .at(self.span, "no `output`, and no sensor to default to")
                .help(format!(
                    "add `output: NODE` (a station, element or `node(N)`), or a `sensor` to the rotor: by default \
                     the study reads {what}"
                )),
            );
        }
        fallback
    }

    fn mesh_field(&self) -> Option<Ref> {
        self.resolved.refs.get("vary").cloned()
    }
}

/// The only name a study field takes is a controller's.
fn controller(ident: &Ident, rotor: &Rotor, diags: &Diagnostics) -> Option<Ref> {
    if let Some(index) = rotor.controllers.iter().position(|c| c.name == ident.name) {
        return Some(Ref {
            index,
            name: ident.name.clone(),
        });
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

/// The named places of each rotor of the file, gathered once for all the studies: a study
/// naming a place scanned the rotor's every node (16 ms a study on a 10⁶-node mesh).
pub struct Places<'r> {
    rotors: &'r [Rotor],
    named: Vec<OnceCell<Named<'r>>>,
}

/// Every named place of one rotor and its FE node (elements, sensors, stations), in the order
/// they are searched, and the first node of each name.
pub struct Named<'r> {
    list: Vec<(&'r str, u32)>,
    first: HashMap<&'r str, u32>,
}

impl<'r> Places<'r> {
    pub fn new(rotors: &'r [Rotor]) -> Places<'r> {
        Places {
            rotors,
            named: rotors.iter().map(|_| OnceCell::new()).collect(),
        }
    }

    /// The named places of rotor `index`, gathered on first use.
    fn of(&self, index: usize) -> &Named<'r> {
        self.named[index].get_or_init(|| {
            let list = places(&self.rotors[index]);
            let mut first = HashMap::with_capacity(list.len());
            for &(name, node) in &list {
                first.entry(name).or_insert(node);
            }
            Named { list, first }
        })
    }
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

fn place<'r>(r: &NodeRef, rotor: &Rotor, named: &dyn Fn() -> &'r Named<'r>, diags: &Diagnostics) -> Option<Place> {
    match r {
        NodeRef::Number { number, span } => match fe_node(*number, rotor.nodes.len(), *span) {
            Ok(node) => Some(Place {
                node,
                label: format!("node({node})"),
            }),
            Err(d) => {
                diags.push(d);
                None
            }
        },
        NodeRef::Named(ident) => {
            let all = named();
            match all.first.get(ident.name.as_str()) {
                Some(&node) => Some(Place {
                    node,
                    label: ident.name.clone(),
                }),
                None => {
                    let names = all.list.iter().map(|(n, _)| *n);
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
fn mesh_field(path: &[Ident], rotor: &Rotor, diags: &Diagnostics) -> Option<Ref> {
    let disk = rotor.flexible_disks.iter().position(|d| d.name == path[0].name);
    let kind = &schema::FLEXIBLE_DISK;
    let Some(disk) = disk else {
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
    Some(Ref {
        index: disk,
        name: format!("{}.{}", path[0].name, path[1].name),
    })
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

/// A warning for each support whose coefficient tables the study's speeds leave: there the end
/// values are held (model/support.rs).
/// A `simulate` study in the rotating frame (its default) of a rotor with a general support:
/// such a rotor exists only as its fixed-frame doubled system (docs/theory.md §4.6), since in
/// the rotating frame a stator that is not axisymmetric has coefficients periodic in 2Ωt. An
/// error at the `frame` field (or the study's record, where the default was taken); `false`
/// then.
fn rotating_frame_possible(settings: &Settings, fields: &Fields, rotor: &Rotor, diags: &Diagnostics) -> bool {
    let (Settings::Simulate(s), Some(support)) = (settings, rotor.general_support()) else {
        return true;
    };
    if s.frame != Frame::Rotating {
        return true;
    }
    // A defaulted field points at the record's braces.
    let at = fields.span("frame");
    let label = if at == fields.span {
        "in the rotating frame (the default `frame`)"
    } else {
        "the rotating frame"
    };
    diags.push(
        Diagnostic::error(
            Code::FrameRotatingGeneral,
            format!(
                "rotor `{}` has {support}: rotor writes such a rotor only in the fixed frame, as its doubled \
                 system of Z and Z̄ (docs/theory.md §4.6); in the rotating frame a stator that is not \
                 axisymmetric has coefficients periodic in 2Ωt",
                rotor.name
            ),
        )
        .at(at, label)
        .help(
            "write `frame: fixed`: the simulation runs such a rotor on its doubled fixed-frame system, orbits \
             elliptical as they come",
        ),
    );
    false
}

fn warn_outside_tables(study: &str, (low, high): (f64, f64), rotor: &Rotor, span: Span, diags: &Diagnostics) {
    let supports = rotor
        .bearings
        .iter()
        .map(|b| ("bearing", b.name.as_str(), &b.support))
        .chain(
            rotor
                .pedestals
                .iter()
                .map(|p| ("pedestal", p.name.as_str(), &p.support)),
        );
    for (kind, name, support) in supports {
        let Support::General(c) = support else { continue };
        let outside = c.named().into_iter().find_map(|(field, x)| match x {
            Coefficient::Table(t) if low < t.range().0 || high > t.range().1 => Some((field, t.range())),
            _ => None,
        });
        let Some((field, (from, to))) = outside else { continue };
        let rpm = |w: f64| in_unit(w, "rpm");
        diags.push(
            Diagnostic::warning(
                Code::StudyOutsideTable,
                format!(
                    "study `{study}` runs at {}, beyond the `{field}` table of {kind} `{name}` ({} to {})",
                    if low == high {
                        rpm(low)
                    } else {
                        format!("{} to {}", rpm(low), rpm(high))
                    },
                    rpm(from),
                    rpm(to)
                ),
            )
            .at(span, "runs outside the table")
            .help("outside its speeds a table holds its end value; extend the table to cover the study"),
        );
    }
}
