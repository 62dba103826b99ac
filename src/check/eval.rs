//! Expressions → quantities: numbers with units, `pi`, references, `+ - * / ^`, with the dimension
//! carried through and checked at each operator.

use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::source::Span;
use crate::suggest::did_you_mean;
use crate::syntax::ast::{BinOp, Expr, ExprKind, Ident, Unit, UnitKind};
use crate::units::{self, Dimension, Quantity, QuantityError};

/// Where references in an expression are looked up.
pub trait Env {
    /// The value of `d` or `steel.rho`; `None` after pushing a diagnostic.
    fn path(&mut self, path: &[Ident], diags: &Diagnostics) -> Option<Quantity>;
}

/// Evaluate `expr`; `None` when it has an error (already diagnosed).
pub fn eval(expr: &Expr, env: &mut dyn Env, diags: &Diagnostics) -> Option<Quantity> {
    match &expr.kind {
        ExprKind::Quantity { number, unit } => {
            let q = Quantity::number(*number);
            match unit {
                None => Some(q),
                Some(u) => {
                    let unit = eval_unit(u, u, *number, diags)?;
                    arith(apply_unit(*number, unit), expr.span, expr.span, expr.span, diags)
                }
            }
        }
        ExprKind::Pi => Some(Quantity::number(std::f64::consts::PI)),
        ExprKind::Path(path) => env.path(path, diags),
        ExprKind::NodeNumber(_) => {
            diags.push(
                Diagnostic::error(Code::ValueWrongType, "`node(N)` is a place on the rotor, not a number")
                    .at(expr.span, "not a value")
                    .help("use `node(N)` where a field takes a place, such as `at` or `input`"),
            );
            None
        }
        ExprKind::Neg(inner) => eval(inner, env, diags).map(Quantity::neg),
        ExprKind::Binary { op, lhs, rhs } => {
            let a = eval(lhs, env, diags);
            let b = eval(rhs, env, diags);
            let (a, b) = (a?, b?);
            let result = match op {
                BinOp::Add => a.add(b),
                BinOp::Sub => a.sub(b),
                BinOp::Mul => a.mul(b),
                BinOp::Div => a.div(b),
                BinOp::Pow => a.pow(b),
            };
            arith(result, expr.span, lhs.span, rhs.span, diags)
        }
    }
}

/// `number unit` in SI. A unit that is an exact fraction of the SI unit (`mm` = 1/1000 m) divides
/// by the whole denominator, so `175 mm` is the double nearest 0.175 m, as written.
fn apply_unit(number: f64, unit: Quantity) -> Result<Quantity, QuantityError> {
    let inverse = 1.0 / unit.value;
    let whole = inverse.round();
    if unit.value < 1.0 && whole >= 2.0 && (inverse - whole).abs() < 1e-9 * whole {
        Quantity::number(number).div(Quantity::new(whole, Dimension::NONE.div(unit.dim)))
    } else {
        Quantity::number(number).mul(unit)
    }
}

/// Turn an arithmetic error into a diagnostic over the operands.
fn arith(
    r: Result<Quantity, QuantityError>,
    whole: Span,
    lhs: Span,
    rhs: Span,
    diags: &Diagnostics,
) -> Option<Quantity> {
    let e = match r {
        Ok(q) => return Some(q),
        Err(e) => e,
    };
    let d = match e {
        QuantityError::Mismatch { op, left, right } => {
            Diagnostic::error(Code::UnitIncompatible, format!("cannot apply `{op}` to {left} and {right}"))
                .at(lhs, left.describe())
                .also(rhs, right.describe())
                .help("both sides of `+` and `-` must have the same dimension")
        }
        QuantityError::NonIntegerPowerOfDimensioned { base, exponent } => {
            Diagnostic::error(Code::UnitNonIntegerPower, format!("{base} raised to the non-integer power {exponent}"))
                .at(lhs, base.describe())
                .also(rhs, "non-integer exponent")
                .help("only a dimensionless base takes a non-integer power: divide by a reference first, e.g. `(E / 1 kV/mm)^1.5`")
        }
        QuantityError::DimensionedExponent { exponent } => {
            Diagnostic::error(Code::UnitDimensionedExponent, format!("an exponent must be dimensionless, found {exponent}"))
                .at(rhs, exponent.describe())
                .help("write the exponent as a plain number")
        }
        QuantityError::Overflow => Diagnostic::error(Code::ValueNotFinite, "the dimension's exponents overflow")
            .at(whole, "a dimension with an exponent beyond ±127")
            .help("no physical quantity has such a dimension; check the powers in this expression"),
        QuantityError::NotFinite => {
            Diagnostic::error(Code::ValueNotFinite, "the expression has no finite value")
                .at(whole, e.to_string())
                .help("check for a division by zero or a power that overflows")
        }
    };
    diags.push(d);
    None
}

/// The SI value of one of `unit` (e.g. `N*s/m` → 1 kg/s). `whole` (the unit being evaluated) and
/// `number` (the number before it) are only used in the help of an unknown unit.
fn eval_unit(unit: &Unit, whole: &Unit, number: f64, diags: &Diagnostics) -> Option<Quantity> {
    match &unit.kind {
        UnitKind::Name(symbol) => match units::lookup(symbol) {
            Ok(u) => Some(Quantity::new(u.factor, u.dim)),
            Err(e) => {
                diags.push(unknown_unit(whole, symbol, e.suggestion.as_deref(), number));
                None
            }
        },
        UnitKind::Mul(a, b) | UnitKind::Div(a, b) => {
            let x = eval_unit(a, whole, number, diags);
            let y = eval_unit(b, whole, number, diags);
            let (x, y) = (x?, y?);
            let r = if matches!(unit.kind, UnitKind::Mul(..)) {
                x.mul(y)
            } else {
                x.div(y)
            };
            arith(r, unit.span, a.span, b.span, diags)
        }
        UnitKind::Pow {
            base,
            exponent,
            exponent_span,
        } => {
            let b = eval_unit(base, whole, number, diags)?;
            if exponent.fract() != 0.0 {
                diags.push(
                    Diagnostic::error(
                        Code::UnitBadExponent,
                        format!("a unit exponent must be an integer, found {exponent}"),
                    )
                    .at(*exponent_span, "not an integer")
                    .help("for a non-integer power of a ratio, write it as an expression: `(x / 1 mm)^1.5`"),
                );
                return None;
            }
            arith(
                b.pow(Quantity::number(*exponent)),
                unit.span,
                base.span,
                *exponent_span,
                diags,
            )
        }
    }
}

fn unknown_unit(unit: &Unit, symbol: &str, suggestion: Option<&str>, number: f64) -> Diagnostic {
    let span = find_atom(unit, symbol).unwrap_or(unit.span);
    let hint = parameter_hint(unit, symbol, number);
    let help = match suggestion {
        Some(s) => format!("did you mean `{s}`? (if `{symbol}` is a parameter, write `{hint}`)"),
        None => format!("if `{symbol}` is a parameter, write `{hint}`; the units are listed in docs/language.md"),
    };
    Diagnostic::error(Code::UnitUnknown, format!("unknown unit `{symbol}`"))
        .at(span, "not a unit")
        .help(help)
}

fn find_atom(unit: &Unit, symbol: &str) -> Option<Span> {
    match &unit.kind {
        UnitKind::Name(s) if s == symbol => Some(unit.span),
        UnitKind::Name(_) => None,
        UnitKind::Mul(a, b) | UnitKind::Div(a, b) => find_atom(a, symbol).or_else(|| find_atom(b, symbol)),
        UnitKind::Pow { base, .. } => find_atom(base, symbol),
    }
}

/// How to write the quantity with `symbol` as a parameter outside it: a name after a number is
/// always read as a unit, so `2 mm*D_s` becomes `D_s * 2 mm` and `400 mm/n` becomes `400 mm / n`.
fn parameter_hint(unit: &Unit, symbol: &str, number: f64) -> String {
    let is_symbol = |u: &Unit| matches!(&u.kind, UnitKind::Name(s) if s == symbol);
    match &unit.kind {
        UnitKind::Mul(rest, last) if is_symbol(last) => format!("{symbol} * {number} {rest}"),
        UnitKind::Div(rest, last) if is_symbol(last) => format!("{number} {rest} / {symbol}"),
        _ if is_symbol(unit) => format!("{symbol} * {number}"),
        _ => format!("{symbol} * {number} …"),
    }
}

/// Look a name up among candidates, for "unknown name" diagnostics.
pub fn unknown_name<'a>(
    ident: &Ident,
    what: &str,
    candidates: impl IntoIterator<Item = &'a str>,
    fallback: &str,
) -> Diagnostic {
    let help = match did_you_mean(&ident.name, candidates) {
        Some(s) => format!("did you mean `{s}`?"),
        None => fallback.to_string(),
    };
    Diagnostic::error(Code::NameUnknown, format!("unknown {what} `{}`", ident.name))
        .at(ident.span, format!("no {what} of this name"))
        .help(help)
}

/// The SI value of `q` for a field of dimension `expected` (applying the spin/frequency rule), or
/// a mismatch diagnostic at `span`.
pub fn coerce(q: Quantity, expected: Dimension, unit_hint: &str, span: Span, field: &str) -> Result<f64, Diagnostic> {
    units::coerce(q, expected).map_err(|m| {
        let example = if unit_hint.is_empty() {
            "a plain number".to_string()
        } else {
            format!("a value in {unit_hint}")
        };
        Diagnostic::error(
            Code::UnitMismatch,
            format!("`{field}` expects {}, found {}", m.expected, m.found),
        )
        .at(span, m.found.describe())
        .help(format!("write {example}"))
    })
}
