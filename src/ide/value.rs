//! A field's value in SI, for hover: its expressions evaluated with the language's own rules
//! (units, `let` parameters of the rotor in scope, fields of materials and fluids), and shown in
//! base units. Evaluation problems are the checker's to report: here a value that cannot be had
//! is simply not shown.

use super::names::rotor_stmt;
use crate::check::schema::FieldType;
use crate::check::{eval, Env, MAX_REFERENCE_DEPTH};
use crate::diagnostics::Diagnostics;
use crate::number::sig;
use crate::resolve::Program;
use crate::syntax::ast::{Expr, Ident, Item, StmtKind, Value};
use crate::units::{coerce, Dimension, Quantity};

/// The expression environment of a hover: the rotor's parameters, then the root file's names.
struct HoverEnv<'p> {
    program: &'p Program,
    rotor: Option<String>,
    /// The file whose names a material reference is looked up in.
    unit: usize,
    depth: usize,
}

impl Env for HoverEnv<'_> {
    fn path(&mut self, path: &[Ident], diags: &Diagnostics) -> Option<Quantity> {
        if self.depth >= MAX_REFERENCE_DEPTH {
            return None;
        }
        let head = &path[0];
        let parameter = self
            .rotor
            .as_deref()
            .and_then(|r| rotor_stmt(self.program, 0, r, &head.name))
            .and_then(|s| match &s.stmt.kind {
                StmtKind::Let { value, .. } => Some((value, s.unit)),
                _ => None,
            });
        let (expr, unit, rotor) = match parameter {
            Some((value, unit)) if path.len() == 1 => (value, unit, self.rotor.clone()),
            _ => {
                let (expr, unit) = record_field(self.program, self.unit, path)?;
                (expr, unit, None)
            }
        };
        let mut inner = HoverEnv {
            program: self.program,
            rotor,
            unit,
            depth: self.depth + 1,
        };
        eval(expr, &mut inner, diags)
    }
}

/// `steel.rho`: the expression of field `rho` of the material or fluid `steel`, and its file.
fn record_field<'p>(program: &'p Program, unit: usize, path: &[Ident]) -> Option<(&'p Expr, usize)> {
    let [head, field] = path else { return None };
    let r = program.lookup(unit, &head.name)?;
    let (Item::Material(d) | Item::Fluid(d)) = program.item(r) else {
        return None;
    };
    let f = d.record.fields.iter().find(|f| f.name.name == field.name)?;
    match &f.value {
        Value::Expr(e) => Some((e, r.unit)),
        _ => None,
    }
}

/// The SI value of `value` as a field of type `ty`, in base units: `0.05 m`, `[0, 52.36] rad*s^-1`.
/// `None` when it is not a quantity or cannot be evaluated.
pub fn si_text(program: &Program, rotor: Option<&str>, ty: FieldType, value: &Value) -> Option<String> {
    let dim = match ty {
        FieldType::Quantity(d) | FieldType::Range(d) | FieldType::List(d) | FieldType::Coefficient(d) => d,
        _ => return None,
    };
    let mut env = HoverEnv {
        program,
        rotor: rotor.map(str::to_string),
        unit: 0,
        depth: 0,
    };
    let diags = Diagnostics::default();
    let mut one = |e: &Expr| -> Option<String> {
        let q = eval(e, &mut env, &diags)?;
        coerce(q, dim).ok().map(|v| sig(v, 6))
    };
    let numbers = match value {
        Value::Expr(e) => one(e)?,
        Value::Range { start, stop, step, .. } => {
            format!("{} to {} step {}", one(start)?, one(stop)?, one(step)?)
        }
        Value::List { items, .. } => {
            let items: Option<Vec<String>> = items
                .iter()
                .map(|v| match v {
                    Value::Expr(e) => one(e),
                    _ => None,
                })
                .collect();
            format!("[{}]", items?.join(", "))
        }
        Value::Record(_) | Value::Table { .. } => return None,
    };
    Some(with_unit(numbers, dim))
}

fn with_unit(numbers: String, dim: Dimension) -> String {
    if dim.is_none() {
        numbers
    } else {
        format!("{numbers} {}", dim.base_units())
    }
}
