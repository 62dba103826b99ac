//! Records against schemas: unknown, missing and repeated fields, the type and dimension of each
//! value, its bounds, and defaults filled in. The result is SI values by field name.

use std::collections::BTreeMap;

use super::eval::{coerce, eval, Env};
use super::schema::{Bound, FieldDefault, FieldSpec, FieldType};
use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::model::{Coefficient, Range, SpeedTable};
use crate::number::sig;
use crate::source::Span;
use crate::suggest::did_you_mean;
use crate::syntax::ast::{Expr, ExprKind, Ident, NodeRef, Record, Value};
use crate::units::Quantity;

/// Most points a range may have.
pub const MAX_RANGE_POINTS: usize = 1_000_000;

/// A checked field value (SI).
#[derive(Clone, Debug)]
pub enum Checked {
    Scalar(f64),
    Count(u64),
    Choice(&'static str),
    Name(Ident),
    Place(NodeRef),
    Range(Range),
    List(Vec<f64>),
    Counts(Vec<u64>),
    Record(Fields),
    Path(Vec<Ident>),
    Coefficient(Coefficient),
}

/// The checked fields of one record: every field given or defaulted, with the span to point at.
#[derive(Clone, Debug)]
pub struct Fields {
    values: BTreeMap<&'static str, (Checked, Span)>,
    /// The record's braces, where a diagnostic about a defaulted field points.
    pub span: Span,
}

impl Fields {
    pub fn get(&self, name: &str) -> Option<&Checked> {
        self.values.get(name).map(|(c, _)| c)
    }

    /// The span of the field's value (the record's, if the field took its default).
    pub fn span(&self, name: &str) -> Span {
        self.values.get(name).map_or(self.span, |(_, s)| *s)
    }

    pub fn has(&self, name: &str) -> bool {
        self.values.contains_key(name)
    }

    pub fn scalar(&self, name: &str) -> Option<f64> {
        match self.get(name) {
            Some(Checked::Scalar(v)) => Some(*v),
            _ => None,
        }
    }

    pub fn count(&self, name: &str) -> Option<u64> {
        match self.get(name) {
            Some(Checked::Count(v)) => Some(*v),
            _ => None,
        }
    }

    pub fn choice(&self, name: &str) -> Option<&'static str> {
        match self.get(name) {
            Some(Checked::Choice(c)) => Some(c),
            _ => None,
        }
    }

    pub fn name(&self, name: &str) -> Option<&Ident> {
        match self.get(name) {
            Some(Checked::Name(i)) => Some(i),
            _ => None,
        }
    }

    pub fn list(&self, name: &str) -> Option<&[f64]> {
        match self.get(name) {
            Some(Checked::List(v)) => Some(v),
            _ => None,
        }
    }

    pub fn coefficient(&self, name: &str) -> Option<&Coefficient> {
        match self.get(name) {
            Some(Checked::Coefficient(c)) => Some(c),
            _ => None,
        }
    }

    pub fn iter(&self) -> impl Iterator<Item = (&'static str, &Checked)> {
        self.values.iter().map(|(k, (c, _))| (*k, c))
    }
}

/// Check `record` against `specs`. `None` when a required field is missing or a value is wrong
/// (each diagnosed); every field is checked either way.
pub fn check_record(
    record: &Record,
    specs: &'static [FieldSpec],
    kind: &str,
    env: &mut dyn Env,
    diags: &Diagnostics,
) -> Option<Fields> {
    let mut fields = Fields {
        values: BTreeMap::new(),
        span: record.span,
    };
    let mut ok = true;
    let mut seen: BTreeMap<&str, Span> = BTreeMap::new();
    // Fields a misspelt one was taken for: their "did you mean" says all, so no "missing" too.
    let mut suggested: Vec<&str> = Vec::new();
    for field in &record.fields {
        let Some(spec) = specs.iter().find(|s| s.name == field.name.name) else {
            let names = specs.iter().map(|s| s.name);
            let suggestion = did_you_mean(&field.name.name, names);
            suggested.extend(suggestion);
            diags.push(unknown_field(&field.name, suggestion, specs, kind));
            ok = false;
            continue;
        };
        if let Some(first) = seen.insert(spec.name, field.name.span) {
            diags.push(
                Diagnostic::error(Code::FieldDuplicate, format!("field `{}` is given twice", spec.name))
                    .at(field.name.span, "given again here")
                    .also(first, "first given here")
                    .help("keep one of them"),
            );
            ok = false;
            continue;
        }
        match check_value(&field.value, spec, kind, env, diags) {
            Some(c) => {
                fields.values.insert(spec.name, (c, field.value.span()));
            }
            None => ok = false,
        }
    }
    for spec in specs {
        if fields.values.contains_key(spec.name) || seen.contains_key(spec.name) {
            continue;
        }
        match default_value(spec) {
            Some(c) => {
                fields.values.insert(spec.name, (c, record.span));
            }
            None if matches!(spec.default, FieldDefault::Required) => {
                if !suggested.contains(&spec.name) {
                    diags.push(missing_field(record.span, spec, kind));
                }
                ok = false;
            }
            None => {}
        }
    }
    ok.then_some(fields)
}

fn default_value(spec: &FieldSpec) -> Option<Checked> {
    match spec.default {
        FieldDefault::Required | FieldDefault::Optional => None,
        FieldDefault::Scalar(v) => Some(Checked::Scalar(v)),
        FieldDefault::Count(n) => Some(Checked::Count(n)),
        FieldDefault::Choice(c) => Some(Checked::Choice(c)),
        FieldDefault::List(v) => Some(Checked::List(v.to_vec())),
    }
}

pub fn missing_field(span: Span, spec: &FieldSpec, kind: &str) -> Diagnostic {
    let unit = if spec.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", spec.unit)
    };
    Diagnostic::error(
        Code::FieldMissing,
        format!("{kind} is missing the field `{}`", spec.name),
    )
    .at(span, format!("`{}` required here", spec.name))
    .help(format!("add `{}: …{unit}` ({})", spec.name, spec.doc))
}

fn unknown_field(name: &Ident, suggestion: Option<&str>, specs: &[FieldSpec], kind: &str) -> Diagnostic {
    let help = match suggestion {
        Some(s) => format!("did you mean `{s}`?"),
        None => format!(
            "the fields of {kind} are: {}",
            specs.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
        ),
    };
    Diagnostic::error(Code::FieldUnknown, format!("{kind} has no field `{}`", name.name))
        .at(name.span, "unknown field")
        .help(help)
}

fn check_value(
    value: &Value,
    spec: &'static FieldSpec,
    kind: &str,
    env: &mut dyn Env,
    diags: &Diagnostics,
) -> Option<Checked> {
    match (spec.ty, value) {
        (FieldType::Quantity(dim), Value::Expr(e)) => {
            let v = scalar(e, dim, spec, env, diags)?;
            Some(Checked::Scalar(v))
        }
        (FieldType::Count, Value::Expr(e)) => count(e, spec, env, diags).map(Checked::Count),
        (FieldType::Choice(options), Value::Expr(e)) => choice(e, options, spec, diags).map(Checked::Choice),
        (FieldType::Name(_), Value::Expr(e)) => match e.as_ident() {
            Some(i) => Some(Checked::Name(i.clone())),
            None => wrong_type(value, spec, "a name", diags),
        },
        (FieldType::Place, Value::Expr(e)) => match &e.kind {
            ExprKind::NodeNumber(n) => Some(Checked::Place(NodeRef::Number {
                number: *n,
                span: e.span,
            })),
            _ => match e.as_ident() {
                Some(i) => Some(Checked::Place(NodeRef::Named(i.clone()))),
                None => wrong_type(value, spec, "a node, element or sensor name, or `node(N)`", diags),
            },
        },
        (
            FieldType::Path,
            Value::Expr(Expr {
                kind: ExprKind::Path(p),
                ..
            }),
        ) => Some(Checked::Path(p.clone())),
        (
            FieldType::Range(dim),
            Value::Range {
                start,
                stop,
                step,
                span,
            },
        ) => range(start, stop, step, *span, dim, spec, env, diags),
        (FieldType::List(dim), Value::Expr(e)) => Some(Checked::List(vec![scalar(e, dim, spec, env, diags)?])),
        (FieldType::List(_) | FieldType::CountList, Value::List { items, span }) if items.is_empty() => {
            diags.push(
                Diagnostic::error(Code::FieldOutOfBounds, format!("`{}` is an empty list", spec.name))
                    .at(*span, "no values")
                    .help(format!("give at least one value: {}", describe(spec))),
            );
            None
        }
        (FieldType::List(dim), Value::List { items, .. }) => {
            let values: Vec<Option<f64>> = items
                .iter()
                .map(|item| match item {
                    Value::Expr(e) => scalar(e, dim, spec, env, diags),
                    other => wrong_type(other, spec, "a number", diags),
                })
                .collect();
            values.into_iter().collect::<Option<Vec<f64>>>().map(Checked::List)
        }
        (FieldType::CountList, Value::List { items, .. }) => {
            let values: Vec<Option<u64>> = items
                .iter()
                .map(|item| match item {
                    Value::Expr(e) => count(e, spec, env, diags),
                    other => wrong_type(other, spec, "a whole number", diags),
                })
                .collect();
            values.into_iter().collect::<Option<Vec<u64>>>().map(Checked::Counts)
        }
        (FieldType::Coefficient(dim), Value::Expr(e)) => {
            scalar(e, dim, spec, env, diags).map(|v| Checked::Coefficient(Coefficient::Constant(v)))
        }
        (FieldType::Coefficient(dim), Value::Table { record, .. }) => {
            table(record, dim, spec, kind, env, diags).map(|t| Checked::Coefficient(Coefficient::Table(t)))
        }
        (FieldType::Record(specs), Value::Record(r)) => {
            check_record(r, specs, &format!("`{}` of {kind}", spec.name), env, diags).map(Checked::Record)
        }
        (ty, v) => wrong_type(v, spec, expected_words(ty), diags),
    }
}

fn expected_words(ty: FieldType) -> &'static str {
    match ty {
        FieldType::Quantity(_) => "a number with a unit",
        FieldType::Count => "a whole number",
        FieldType::Choice(_) => "a word",
        FieldType::Name(_) => "a name",
        FieldType::Place => "a node, element or sensor name, or `node(N)`",
        FieldType::Range(_) => "a range `start to stop step step`",
        FieldType::List(_) => "a value or a list `[a, b, …]`",
        FieldType::CountList => "a list of whole numbers `[1, 2, 3]`",
        FieldType::Record(_) => "a record `{ … }`",
        FieldType::Path => "`element.field` or a parameter name",
        FieldType::Coefficient(_) => "a number with a unit, or `table { speed: […], value: […] }`",
    }
}

fn wrong_type<T>(value: &Value, spec: &FieldSpec, expected: &str, diags: &Diagnostics) -> Option<T> {
    let found = match value {
        Value::Expr(_) => "a value",
        Value::Range { .. } => "a range",
        Value::List { .. } => "a list",
        Value::Record(_) => "a record",
        Value::Table { .. } => "a table",
    };
    diags.push(
        Diagnostic::error(
            Code::ValueWrongType,
            format!("`{}` takes {expected}, found {found}", spec.name),
        )
        .at(value.span(), format!("{found} is not accepted here"))
        .help(describe(spec)),
    );
    None
}

fn scalar(
    e: &Expr,
    dim: crate::units::Dimension,
    spec: &FieldSpec,
    env: &mut dyn Env,
    diags: &Diagnostics,
) -> Option<f64> {
    let q: Quantity = eval(e, env, diags)?;
    let v = match coerce(q, dim, spec.unit, e.span, spec.name) {
        Ok(v) => v,
        Err(d) => {
            diags.push(d);
            return None;
        }
    };
    (in_scale(v, spec, e.span, diags) && check_bounds(v, spec, e.span, diags)).then_some(v)
}

/// Largest magnitude (SI) of any value: the element matrices raise sizes to the fourth power
/// and multiply by moduli, and the solvers square them again, so inputs beyond this overflow
/// to infinity downstream.
pub const MAX_MAGNITUDE: f64 = 1e30;
/// Smallest non-zero magnitude (SI): divided by, such a value overflows in the same way (an ER
/// gap of 1e-300 mm is a field of 1e303 V/m).
pub const MIN_MAGNITUDE: f64 = 1e-30;

/// A value within the scale rotor computes with, or a diagnostic naming it.
pub fn in_scale(v: f64, spec: &FieldSpec, span: Span, diags: &Diagnostics) -> bool {
    let a = v.abs();
    if a <= MAX_MAGNITUDE && (a == 0.0 || a >= MIN_MAGNITUDE) {
        return true;
    }
    diags.push(
        Diagnostic::error(
            Code::FieldOutOfBounds,
            format!(
                "`{}` is {}, beyond the scale rotor computes with",
                spec.name,
                in_unit(v, spec.unit)
            ),
        )
        .at(span, "out of scale")
        .help(format!(
            "every value must lie within {MIN_MAGNITUDE:e} to {MAX_MAGNITUDE:e} in SI units (or be 0): \
             beyond, the quantities derived from it overflow; check the value and its unit"
        )),
    );
    false
}

fn count(e: &Expr, spec: &FieldSpec, env: &mut dyn Env, diags: &Diagnostics) -> Option<u64> {
    let v = scalar(e, crate::units::Dimension::NONE, spec, env, diags)?;
    if v.fract() != 0.0 || v < 0.0 {
        diags.push(
            Diagnostic::error(
                Code::ValueNotInteger,
                format!("`{}` must be a whole number, found {}", spec.name, sig(v, 6)),
            )
            .at(e.span, "not a whole number")
            .help(describe(spec)),
        );
        return None;
    }
    Some(v as u64)
}

fn choice(e: &Expr, options: &'static [&'static str], spec: &FieldSpec, diags: &Diagnostics) -> Option<&'static str> {
    let word = e.as_ident().map(|i| i.name.as_str());
    if let Some(found) = word.and_then(|w| options.iter().find(|o| **o == w)) {
        return Some(found);
    }
    let help = match word.and_then(|w| did_you_mean(w, options.iter().copied())) {
        Some(s) => format!("did you mean `{s}`?"),
        None => format!("choose one of: {}", options.join(", ")),
    };
    diags.push(
        Diagnostic::error(
            Code::FieldOutOfBounds,
            format!("`{}` must be one of {}", spec.name, options.join(", ")),
        )
        .at(e.span, "not one of the choices")
        .help(help),
    );
    None
}

#[allow(clippy::too_many_arguments)]
fn range(
    start: &Expr,
    stop: &Expr,
    step: &Expr,
    span: Span,
    dim: crate::units::Dimension,
    spec: &FieldSpec,
    env: &mut dyn Env,
    diags: &Diagnostics,
) -> Option<Checked> {
    let a = scalar(start, dim, spec, env, diags);
    let b = scalar(stop, dim, spec, env, diags);
    let step_spec = FieldSpec {
        min: Bound::None,
        max: Bound::None,
        ..*spec
    };
    let s = scalar(step, dim, &step_spec, env, diags);
    let (start_v, stop_v, step_v) = (a?, b?, s?);
    let problem = if step_v <= 0.0 {
        Some((step.span, "the step must be positive".to_string()))
    } else if stop_v < start_v {
        Some((span, "the range runs backwards: `stop` is below `start`".to_string()))
    } else if (stop_v - start_v) / step_v >= MAX_RANGE_POINTS as f64 {
        Some((step.span, format!("the range has more than {MAX_RANGE_POINTS} points")))
    } else {
        None
    };
    if let Some((at, message)) = problem {
        diags.push(
            Diagnostic::error(Code::StudyRange, format!("bad range for `{}`: {message}", spec.name))
                .at(at, message.clone())
                .help("write `start to stop step step` with start ≤ stop and a positive step"),
        );
        return None;
    }
    Some(Checked::Range(Range {
        start: start_v,
        stop: stop_v,
        step: step_v,
    }))
}

/// Most points of a coefficient table.
pub const MAX_TABLE_POINTS: usize = 10_000;

/// A coefficient table: `speed` and `value` lists of one length (2 to `MAX_TABLE_POINTS`),
/// speeds strictly increasing, every value within the coefficient's bounds.
fn table(
    record: &Record,
    dim: crate::units::Dimension,
    spec: &FieldSpec,
    kind: &str,
    env: &mut dyn Env,
    diags: &Diagnostics,
) -> Option<SpeedTable> {
    let what = format!("the `{}` table of {kind}", spec.name);
    let f = check_record(record, super::schema::table_fields(dim), &what, env, diags)?;
    let (speeds, values) = (f.list("speed")?.to_vec(), f.list("value")?.to_vec());
    let problem = if speeds.len() != values.len() {
        Some((
            f.span("value"),
            format!("{} values for {} speeds", values.len(), speeds.len()),
        ))
    } else if speeds.len() < 2 || speeds.len() > MAX_TABLE_POINTS {
        Some((f.span("speed"), format!("{} points", speeds.len())))
    } else if speeds.windows(2).any(|w| w[1] <= w[0]) {
        Some((f.span("speed"), "speeds not increasing".to_string()))
    } else {
        None
    };
    if let Some((at, label)) = problem {
        diags.push(
            Diagnostic::error(
                Code::ValueBadTable,
                format!("{what} needs 2 to {MAX_TABLE_POINTS} strictly increasing speeds, one value each"),
            )
            .at(at, label)
            .help(format!(
                "e.g. `{}: table {{ speed: [0 rpm, 3000 rpm, 6000 rpm], value: [1 {u}, 2 {u}, 3 {u}] }}`",
                spec.name,
                u = spec.unit
            )),
        );
        return None;
    }
    let in_bounds = values.iter().all(|&v| check_bounds(v, spec, f.span("value"), diags));
    in_bounds.then_some(SpeedTable { speeds, values })
}

/// Check `v` against the spec's bounds; diagnose and return false when outside.
pub fn check_bounds(v: f64, spec: &FieldSpec, span: Span, diags: &Diagnostics) -> bool {
    let below = match spec.min {
        Bound::Incl(m) if v < m => Some(format!("at least {}", in_unit(m, spec.unit))),
        Bound::Excl(m) if v <= m => Some(format!("greater than {}", in_unit(m, spec.unit))),
        _ => None,
    };
    let above = match spec.max {
        Bound::Incl(m) if v > m => Some(format!("at most {}", in_unit(m, spec.unit))),
        Bound::Excl(m) if v >= m => Some(format!("less than {}", in_unit(m, spec.unit))),
        _ => None,
    };
    let Some(limit) = below.or(above) else {
        return true;
    };
    diags.push(
        Diagnostic::error(
            Code::FieldOutOfBounds,
            format!("`{}` must be {limit}, found {}", spec.name, in_unit(v, spec.unit)),
        )
        .at(span, "out of bounds")
        .help(describe(spec)),
    );
    false
}

/// An SI value written in the spec's display unit: `0.003` with `mm` → `3 mm`.
pub fn in_unit(si: f64, unit: &str) -> String {
    match unit_factor(unit) {
        Some(factor) if !unit.is_empty() => format!("{} {unit}", sig(si / factor, 6)),
        _ => sig(si, 6),
    }
}

/// The SI value of one display unit, read with the language's own rules (so `Hz` where an angular
/// rate is meant is 2π rad/s).
fn unit_factor(unit: &str) -> Option<f64> {
    struct NoNames;
    impl Env for NoNames {
        fn path(&mut self, _: &[Ident], _: &Diagnostics) -> Option<Quantity> {
            None
        }
    }
    let expr = crate::syntax::parse_expr(crate::source::SourceId(u32::MAX), &format!("1 {unit}")).ok()?;
    let q = eval(&expr, &mut NoNames, &Diagnostics::default())?;
    let spin = crate::units::coerce(q, crate::units::Dimension::ANGULAR_RATE);
    Some(spin.unwrap_or(q.value))
}

/// "`mass`: mass, in kg" — what a field is, for help lines.
fn describe(spec: &FieldSpec) -> String {
    if spec.unit.is_empty() {
        format!("`{}`: {}", spec.name, spec.doc)
    } else {
        format!("`{}`: {}, in {}", spec.name, spec.doc, spec.unit)
    }
}
