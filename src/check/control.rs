//! Control statements (`amplifier`, `sensor`, `controller`) → model, with their references
//! checked: an amplifier drives an ER damper, a controller reads a sensor and drives an amplifier.

use super::eval::unknown_name;
use super::fields::{check_record, in_unit, Fields};
use super::rotor::{node_of, RotorEnv, Scope};
use super::schema::{AMPLIFIER, CONTROLLERS, SENSOR};
use super::topology::Mesh;
use super::Ctx;
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::model::{Amplifier, ControlLaw, Controller, Ref, Rotor, Sensor};
use crate::resolve::a;
use crate::suggest::did_you_mean;
use crate::syntax::ast::{ElementKind, Ident, Record, StmtKind};

pub fn check_control(ctx: &mut Ctx, scope: &mut Scope, mesh: Option<&Mesh>, rotor: &mut Rotor) {
    let diags = ctx.diags;
    let source = scope.rotor;
    let empty = Record {
        fields: Vec::new(),
        span: source.span,
    };
    for s in &source.stmts {
        let Some(name) = s.stmt.name() else { continue };
        if scope.names.get(&name.name).is_none_or(|d| !std::ptr::eq(*d, s)) {
            continue;
        }
        let span = s.stmt.span;
        match &s.stmt.kind {
            StmtKind::Amplifier { name, target, record } => {
                let target_ok = check_target(target, scope, diags);
                let f = check_record(
                    record,
                    AMPLIFIER.fields,
                    &format!("amplifier `{}`", name.name),
                    &mut RotorEnv::new(ctx, scope, s.unit),
                    diags,
                );
                if let (true, Some(f)) = (target_ok, f) {
                    rotor.amplifiers.push(Amplifier {
                        name: name.name.clone(),
                        damper: target.name.clone(),
                        tau: f.scalar("tau").unwrap_or_default(),
                        gain: f.scalar("gain").unwrap_or_default(),
                        max_output: f.scalar("max_output").unwrap_or_default(),
                        span,
                    });
                }
            }
            StmtKind::Sensor { name, at, record } => {
                let node = node_of(at, scope, mesh, diags);
                let record = record.as_ref().unwrap_or(&empty);
                let f = check_record(
                    record,
                    SENSOR.fields,
                    &format!("sensor `{}`", name.name),
                    &mut RotorEnv::new(ctx, scope, s.unit),
                    diags,
                );
                if let (Some(node), Some(f)) = (node, f) {
                    rotor.sensors.push(Sensor {
                        name: name.name.clone(),
                        node,
                        average: f.scalar("average").unwrap_or_default(),
                        span,
                    });
                }
            }
            _ => {}
        }
    }
    // Controllers last: they refer to checked amplifiers (for the voltage limit).
    for s in &source.stmts {
        let StmtKind::Controller { name, kind, record } = &s.stmt.kind else {
            continue;
        };
        if scope.names.get(&name.name).is_none_or(|d| !std::ptr::eq(*d, s)) {
            continue;
        }
        let Some(schema) = CONTROLLERS.iter().find(|c| c.kind == kind.name) else {
            let kinds = CONTROLLERS.iter().map(|c| c.kind);
            let help = match did_you_mean(&kind.name, kinds.clone()) {
                Some(k) => format!("did you mean `{k}`?"),
                None => format!("the controller kinds are: {}", kinds.collect::<Vec<_>>().join(", ")),
            };
            diags.push(
                Diagnostic::error(
                    Code::NameUnknownKind,
                    format!("unknown controller kind `{}`", kind.name),
                )
                .at(kind.span, "not a controller kind")
                .help(help),
            );
            continue;
        };
        let what = format!("controller `{}`", name.name);
        let Some(f) = check_record(
            record,
            schema.fields,
            &what,
            &mut RotorEnv::new(ctx, scope, s.unit),
            diags,
        ) else {
            continue;
        };
        let refs_ok = refers(&f, "sensor", "sensor", scope, diags) & refers(&f, "amplifier", "amplifier", scope, diags);
        if !refs_ok {
            continue;
        }
        // A reference whose target had errors of its own was reported there.
        let Some(amplifier) = reference(&f, "amplifier", rotor.amplifiers.iter().map(|a| a.name.as_str())) else {
            continue;
        };
        let sensor = reference(&f, "sensor", rotor.sensors.iter().map(|x| x.name.as_str()));
        if f.name("sensor").is_some() && sensor.is_none() {
            continue;
        }
        if let Some(law) = law(schema.kind, &f, &rotor.amplifiers[amplifier.index], diags) {
            rotor.controllers.push(Controller {
                name: name.name.clone(),
                law,
                sensor,
                amplifier,
                period: f.scalar("period"),
                span: s.stmt.span,
            });
        }
    }
}

/// An amplifier's target must be an ER damper of this rotor.
fn check_target(target: &Ident, scope: &Scope, diags: &Diagnostics) -> bool {
    match scope.stmt(&target.name).map(|s| &s.stmt.kind) {
        Some(StmtKind::Element {
            kind: ElementKind::ErDamper,
            ..
        }) => true,
        Some(other) => {
            let what = match other {
                StmtKind::Element { kind, .. } => kind.keyword(),
                StmtKind::Node { .. } => "node",
                StmtKind::Amplifier { .. } => "amplifier",
                StmtKind::Sensor { .. } => "sensor",
                _ => "controller",
            };
            diags.push(
                Diagnostic::error(
                    Code::ControlNotErDamper,
                    format!(
                        "amplifier drives `{}`, which is {}, not an ER damper",
                        target.name,
                        a(what)
                    ),
                )
                .at(target.span, "not an ER damper")
                .help("an amplifier feeds the electrodes of an `er_damper`: write `amplifier NAME -> DAMPER { … }`"),
            );
            false
        }
        None => {
            let dampers = scope
                .names
                .iter()
                .filter(|(_, s)| {
                    matches!(
                        s.stmt.kind,
                        StmtKind::Element {
                            kind: ElementKind::ErDamper,
                            ..
                        }
                    )
                })
                .map(|(n, _)| n.as_str());
            diags.push(unknown_name(
                target,
                "ER damper",
                dampers,
                "declare it with `er_damper NAME at NODE { … }`",
            ));
            false
        }
    }
}

/// A controller's `field` must name a `kind` (sensor or amplifier) of this rotor, if it has one.
fn refers(f: &Fields, field: &str, kind: &str, scope: &Scope, diags: &Diagnostics) -> bool {
    let Some(ident) = f.name(field) else {
        return true;
    };
    let is_kind = |k: &StmtKind| match kind {
        "sensor" => matches!(k, StmtKind::Sensor { .. }),
        _ => matches!(k, StmtKind::Amplifier { .. }),
    };
    match scope.stmt(&ident.name) {
        Some(s) if is_kind(&s.stmt.kind) => true,
        Some(s) => {
            diags.push(
                Diagnostic::error(Code::NameWrongKind, format!("`{}` is not {}", ident.name, a(kind)))
                    .at(ident.span, format!("expected {}", a(kind)))
                    .also(s.stmt.name().map_or(s.stmt.span, |n| n.span), "declared here")
                    .help(format!("name {} declared in this rotor", a(kind))),
            );
            false
        }
        None => {
            let names = scope
                .names
                .iter()
                .filter(|(_, s)| is_kind(&s.stmt.kind))
                .map(|(n, _)| n.as_str());
            diags.push(unknown_name(
                ident,
                kind,
                names,
                &format!("declare it with `{kind} NAME …` in the rotor"),
            ));
            false
        }
    }
}

/// The checked declaration a controller's `field` names, by its index among `names`.
fn reference<'a>(f: &Fields, field: &str, mut names: impl Iterator<Item = &'a str>) -> Option<Ref> {
    let name = &f.name(field)?.name;
    let index = names.position(|n| n == name)?;
    Some(Ref {
        index,
        name: name.clone(),
    })
}

fn law(kind: &str, f: &Fields, amp: &Amplifier, diags: &Diagnostics) -> Option<ControlLaw> {
    let get = |field: &str| f.scalar(field).unwrap_or_default();
    Some(match kind {
        "ai_switching" => ControlLaw::AiSwitching {
            step: get("step"),
            settle: get("settle"),
            window: f.scalar("window").unwrap_or(get("settle")),
        },
        "proportional" => ControlLaw::Proportional { gain: get("gain") },
        "pid" => ControlLaw::Pid {
            kp: get("kp"),
            ki: get("ki"),
            kd: get("kd"),
        },
        "constant" => {
            let voltage = get("voltage");
            if voltage > amp.max_output {
                diags.push(
                    Diagnostic::error(
                        Code::FieldOutOfBounds,
                        format!(
                            "`voltage` ({}) is above the amplifier's `max_output` ({})",
                            in_unit(voltage, "kV"),
                            in_unit(amp.max_output, "kV")
                        ),
                    )
                    .at(f.span("voltage"), "beyond the amplifier's range")
                    .also(amp.span, "the amplifier")
                    .help("the amplifier cannot hold more than its `max_output`"),
                );
                return None;
            }
            ControlLaw::Constant { voltage }
        }
        _ => bang_bang(f, diags)?,
    })
}

fn bang_bang(f: &Fields, diags: &Diagnostics) -> Option<ControlLaw> {
    let speeds = f.list("speeds").unwrap_or_default().to_vec();
    let voltages = f.list("voltages").unwrap_or_default().to_vec();
    let problem = if speeds.windows(2).any(|w| w[1] <= w[0]) {
        Some(("speeds", "not increasing".to_string(), "voltages"))
    } else if voltages.len() != speeds.len() + 1 {
        Some((
            "voltages",
            format!("{} voltages for {} switching speeds", voltages.len(), speeds.len()),
            "speeds",
        ))
    } else {
        None
    };
    if let Some((field, label, other)) = problem {
        diags.push(
            Diagnostic::error(
                Code::FieldConflict,
                "`bang_bang` needs increasing `speeds` and one more voltage than speeds",
            )
            .at(f.span(field), label)
            .also(f.span(other), other)
            .help("e.g. `speeds: [3000 rpm], voltages: [1.5 kV, 0 kV]`: 1.5 kV below 3000 rpm, 0 kV above"),
        );
        return None;
    }
    Some(ControlLaw::BangBang { speeds, voltages })
}
