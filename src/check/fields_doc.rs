//! How a field spec reads in the manual: its type, default and bounds in words and display units.

use super::fields::in_unit;
use super::schema::{Bound, FieldDefault, FieldSpec, FieldType, NameKind};

pub fn type_text(f: &FieldSpec) -> String {
    let unit = |u: &str| {
        if u.is_empty() {
            "number".to_string()
        } else {
            format!("quantity ({})", with_dimension(f, u))
        }
    };
    match f.ty {
        FieldType::Quantity(_) => unit(f.unit),
        FieldType::Count => "whole number".to_string(),
        FieldType::Choice(options) => options
            .iter()
            .map(|o| format!("`{o}`"))
            .collect::<Vec<_>>()
            .join(" \\| "),
        FieldType::Name(kind) => format!(
            "name of a {}",
            match kind {
                NameKind::Material => "material",
                NameKind::Fluid => "fluid",
                NameKind::Sensor => "sensor",
                NameKind::Amplifier => "amplifier",
                NameKind::Controller => "controller",
                NameKind::Pedestal => "pedestal",
            }
        ),
        FieldType::Place => "place (node, element or sensor name, or `node(N)`)".to_string(),
        FieldType::Range(_) => format!("range ({})", with_dimension(f, f.unit)),
        FieldType::List(_) if f.unit.is_empty() => "number or list of numbers".to_string(),
        FieldType::List(_) => format!("quantity or list ({})", with_dimension(f, f.unit)),
        FieldType::CountList => "list of whole numbers".to_string(),
        FieldType::Record(fields) => format!(
            "record {{ {} }}",
            fields
                .iter()
                .map(|s| format!("`{}`", s.name))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        FieldType::Path => "`element.field`".to_string(),
        FieldType::Coefficient(_) => format!("quantity or `table` over speed ({})", with_dimension(f, f.unit)),
    }
}

/// "N/m, stiffness": the display unit and the dimension's name.
fn with_dimension(f: &FieldSpec, unit: &str) -> String {
    let dim = match f.ty {
        FieldType::Quantity(d) | FieldType::Range(d) | FieldType::List(d) | FieldType::Coefficient(d) => d,
        _ => return unit.to_string(),
    };
    match dim.name() {
        Some(name) => format!("{unit}, {name}"),
        None => unit.to_string(),
    }
}

pub fn default_text(f: &FieldSpec) -> String {
    match f.default {
        FieldDefault::Required => "required".to_string(),
        FieldDefault::Optional => "optional".to_string(),
        FieldDefault::Scalar(v) => in_unit(v, f.unit),
        FieldDefault::Count(n) => n.to_string(),
        FieldDefault::Choice(c) => format!("`{c}`"),
        FieldDefault::List(v) => format!(
            "[{}]",
            v.iter().map(|x| in_unit(*x, f.unit)).collect::<Vec<_>>().join(", ")
        ),
    }
}

pub fn bounds_text(f: &FieldSpec) -> String {
    let show = |b: Bound, lower: bool| match b {
        Bound::None => None,
        Bound::Incl(v) => Some(format!("{} {}", if lower { "≥" } else { "≤" }, in_unit(v, f.unit))),
        Bound::Excl(v) => Some(format!("{} {}", if lower { ">" } else { "<" }, in_unit(v, f.unit))),
    };
    let parts: Vec<String> = [show(f.min, true), show(f.max, false)].into_iter().flatten().collect();
    if parts.is_empty() {
        "—".to_string()
    } else {
        parts.join(", ")
    }
}
