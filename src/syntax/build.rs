//! Pest pairs → syntax tree, with spans in the file's byte offsets.

use std::iter::Peekable;
use std::sync::LazyLock;

use pest::iterators::{Pair, Pairs};
use pest::pratt_parser::{Assoc, Op, PrattParser};

use super::ast::*;
use super::Rule;
use crate::diagnostics::{Code, Diagnostic};
use crate::source::{SourceId, Span};

/// Operators one expression may hold, counting those inside its parentheses and units: bounds
/// the depth of the tree that the parser and later passes recurse on (brackets alone are bounded
/// by `limits::MAX_NESTING`).
pub const MAX_OPERATORS: usize = 256;

static PRATT: LazyLock<PrattParser<Rule>> = LazyLock::new(|| {
    PrattParser::new()
        .op(Op::infix(Rule::add, Assoc::Left) | Op::infix(Rule::sub, Assoc::Left))
        .op(Op::infix(Rule::mul, Assoc::Left) | Op::infix(Rule::div, Assoc::Left))
        .op(Op::prefix(Rule::neg))
        .op(Op::infix(Rule::pow, Assoc::Right))
});

pub struct Builder {
    source: SourceId,
    diagnostics: Vec<Diagnostic>,
    /// Inside an expression (a parenthesised one is counted with the one around it).
    in_expr: bool,
}

impl Builder {
    pub fn new(source: SourceId) -> Builder {
        Builder {
            source,
            diagnostics: Vec::new(),
            in_expr: false,
        }
    }

    pub fn into_diagnostics(self) -> Vec<Diagnostic> {
        self.diagnostics
    }

    /// The pair's span without the blanks and comments pest's implicit whitespace leaves at the
    /// end of a rule that ends in an optional or repeated part.
    fn span(&self, pair: &Pair<Rule>) -> Span {
        let s = pair.as_span();
        Span::new(self.source, s.start(), s.start() + significant_len(s.as_str()))
    }

    fn ident(&self, pair: Pair<Rule>) -> Ident {
        Ident {
            name: pair.as_str().to_string(),
            span: self.span(&pair),
        }
    }

    pub fn file(&mut self, pair: Pair<Rule>) -> File {
        let items = pair
            .into_inner()
            .filter(|p| p.as_rule() != Rule::EOI)
            .map(|p| self.item(p))
            .collect();
        File { items }
    }

    fn item(&mut self, pair: Pair<Rule>) -> Item {
        let span = self.span(&pair);
        let rule = pair.as_rule();
        let mut inner = pair.into_inner().peekable();
        let docs = self.docs(&mut inner);
        match rule {
            Rule::use_decl => Item::Use(self.use_decl(inner, span)),
            Rule::material_decl | Rule::fluid_decl => {
                inner.next(); // keyword
                let name = self.ident(inner.next().expect("name"));
                let record = self.record(inner.next().expect("record"));
                let decl = RecordDecl {
                    docs,
                    name,
                    record,
                    span,
                };
                if rule == Rule::material_decl {
                    Item::Material(decl)
                } else {
                    Item::Fluid(decl)
                }
            }
            Rule::rotor_decl => {
                inner.next();
                let name = self.ident(inner.next().expect("name"));
                let stmts = inner.map(|p| self.stmt(p)).collect();
                Item::Rotor(RotorDecl {
                    docs,
                    name,
                    stmts,
                    span,
                })
            }
            Rule::variant_decl => {
                inner.next();
                let name = self.ident(inner.next().expect("name"));
                let base = self.ident(inner.next().expect("base"));
                inner.next(); // `with`
                let mut removes = Vec::new();
                let mut stmts = Vec::new();
                for p in inner {
                    if p.as_rule() == Rule::remove_stmt {
                        removes.extend(p.into_inner().skip(1).map(|i| self.ident(i)));
                    } else {
                        stmts.push(self.stmt(p));
                    }
                }
                Item::Variant(VariantDecl {
                    docs,
                    name,
                    base,
                    removes,
                    stmts,
                    span,
                })
            }
            Rule::study_decl => {
                inner.next();
                let name = self.ident(inner.next().expect("name"));
                let kind = self.ident(inner.next().expect("kind"));
                inner.next(); // `of`
                let rotor = self.ident(inner.next().expect("rotor"));
                let record = self.record(inner.next().expect("record"));
                Item::Study(StudyDecl {
                    docs,
                    name,
                    kind,
                    rotor,
                    record,
                    span,
                })
            }
            other => unreachable!("item rule {other:?}"),
        }
    }

    fn use_decl(&mut self, mut inner: Peekable<Pairs<Rule>>, span: Span) -> UseDecl {
        inner.next(); // `use`
        let root_pair = inner.next().expect("use root").into_inner().next().expect("root");
        let root_span = self.span(&root_pair);
        let root = match root_pair.as_rule() {
            Rule::kw_std => UseRoot::Std(root_span),
            _ => {
                let quoted = root_pair.as_str();
                UseRoot::File {
                    path: quoted[1..quoted.len() - 1].to_string(),
                    span: root_span,
                }
            }
        };
        let mut path = Vec::new();
        let mut alias = None;
        while let Some(p) = inner.next() {
            match p.as_rule() {
                Rule::ident => path.push(self.ident(p)),
                Rule::kw_as => alias = inner.next().map(|a| self.ident(a)),
                _ => {}
            }
        }
        UseDecl {
            root,
            path,
            alias,
            span,
        }
    }

    /// The doc comments at the front of a declaration's pairs (`docs` is a silent rule, so an
    /// undocumented declaration costs no pair).
    fn docs(&self, inner: &mut Peekable<Pairs<Rule>>) -> Vec<String> {
        let mut docs = Vec::new();
        while let Some(d) = inner.next_if(|p| p.as_rule() == Rule::doc_comment) {
            docs.push(d.as_str().trim_start_matches("///").trim().to_string());
        }
        docs
    }

    fn stmt(&mut self, pair: Pair<Rule>) -> Stmt {
        let span = self.span(&pair);
        let rule = pair.as_rule();
        let mut inner = pair.into_inner().peekable();
        let docs = self.docs(&mut inner);
        let head = inner.next().expect("keyword or element kind");
        let kind = match rule {
            Rule::let_stmt => {
                let name = self.ident(inner.next().expect("name"));
                StmtKind::Let {
                    name,
                    value: self.expr(inner.next().expect("value")),
                }
            }
            Rule::node_stmt => {
                let name = self.ident(inner.next().expect("name"));
                inner.next(); // `at`
                StmtKind::Node {
                    name,
                    at: self.expr(inner.next().expect("position")),
                }
            }
            Rule::shaft_stmt => {
                let from = self.node_ref(inner.next().expect("from"));
                let to = self.node_ref(inner.next().expect("to"));
                StmtKind::Shaft {
                    from,
                    to,
                    record: self.record(inner.next().expect("record")),
                }
            }
            Rule::element_stmt => {
                let kind_span = self.span(&head);
                let kind = element_kind(head);
                let name = self.ident(inner.next().expect("name"));
                inner.next(); // `at`
                let at = self.node_ref(inner.next().expect("node"));
                let record = self.record(inner.next().expect("record"));
                StmtKind::Element {
                    kind,
                    kind_span,
                    name,
                    at,
                    record,
                }
            }
            Rule::amplifier_stmt => {
                let name = self.ident(inner.next().expect("name"));
                let target = self.ident(inner.next().expect("target"));
                StmtKind::Amplifier {
                    name,
                    target,
                    record: self.record(inner.next().expect("record")),
                }
            }
            Rule::sensor_stmt => {
                let name = self.ident(inner.next().expect("name"));
                inner.next(); // `at`
                let at = self.node_ref(inner.next().expect("node"));
                StmtKind::Sensor {
                    name,
                    at,
                    record: inner.next().map(|r| self.record(r)),
                }
            }
            Rule::controller_stmt => {
                let name = self.ident(inner.next().expect("name"));
                let kind = self.ident(inner.next().expect("kind"));
                StmtKind::Controller {
                    name,
                    kind,
                    record: self.record(inner.next().expect("record")),
                }
            }
            other => unreachable!("statement rule {other:?}"),
        };
        Stmt { docs, kind, span }
    }
}

fn element_kind(pair: Pair<Rule>) -> ElementKind {
    match pair.into_inner().next().map(|p| p.as_rule()) {
        Some(Rule::kw_disk) => ElementKind::Disk,
        Some(Rule::kw_flexible_disk) => ElementKind::FlexibleDisk,
        Some(Rule::kw_bearing) => ElementKind::Bearing,
        Some(Rule::kw_coupling) => ElementKind::Coupling,
        Some(Rule::kw_pedestal) => ElementKind::Pedestal,
        _ => ElementKind::ErDamper,
    }
}

impl Builder {
    fn node_ref(&mut self, pair: Pair<Rule>) -> NodeRef {
        let inner = pair.into_inner().next().expect("node reference");
        match inner.as_rule() {
            Rule::ident => NodeRef::Named(self.ident(inner)),
            _ => {
                let span = self.span(&inner);
                let number = self.node_number(inner);
                NodeRef::Number { number, span }
            }
        }
    }

    /// The `N` of `node(N)`.
    fn node_number(&mut self, pair: Pair<Rule>) -> f64 {
        let number = pair.into_inner().nth(1).expect("number");
        self.number(&number)
    }

    fn number(&mut self, pair: &Pair<Rule>) -> f64 {
        let value: f64 = pair.as_str().parse().unwrap_or(f64::INFINITY);
        if !value.is_finite() {
            self.diagnostics.push(
                Diagnostic::error(Code::SyntaxBadNumber, "number too large")
                    .at(self.span(pair), "beyond the range of a 64-bit float")
                    .help("numbers must lie within ±1.8e308"),
            );
            return 0.0;
        }
        value
    }

    pub fn record(&mut self, pair: Pair<Rule>) -> Record {
        let span = self.span(&pair);
        let fields = pair
            .into_inner()
            .map(|f| {
                let mut inner = f.into_inner().peekable();
                let docs = self.docs(&mut inner);
                let name = self.ident(inner.next().expect("field name"));
                let value = self.value(inner.next().expect("field value"));
                Field { docs, name, value }
            })
            .collect();
        Record { fields, span }
    }

    pub fn value(&mut self, pair: Pair<Rule>) -> Value {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let first = inner.next().expect("value");
        match first.as_rule() {
            Rule::list => Value::List {
                items: first.into_inner().map(|v| self.value(v)).collect(),
                span,
            },
            Rule::record => Value::Record(self.record(first)),
            Rule::table => {
                let record = first
                    .into_inner()
                    .find(|p| p.as_rule() == Rule::record)
                    .expect("record");
                Value::Table {
                    record: self.record(record),
                    span,
                }
            }
            _ => {
                let start = self.expr(first);
                let Some(tail) = inner.next() else {
                    return Value::Expr(start);
                };
                let mut parts = tail.into_inner().filter(|p| p.as_rule() == Rule::expr);
                let (stop, step) = (parts.next().expect("stop"), parts.next().expect("step"));
                Value::Range {
                    start,
                    stop: self.expr(stop),
                    step: self.expr(step),
                    span,
                }
            }
        }
    }

    pub fn expr(&mut self, pair: Pair<Rule>) -> Expr {
        if self.in_expr {
            return self.expr_tree(pair);
        }
        let span = self.span(&pair);
        // Counted over the whole tree, nested parentheses and units included: 48 levels of 255
        // `^` each would otherwise build a tree 12,000 deep.
        let operators = pair
            .clone()
            .into_inner()
            .flatten()
            .filter(|p| {
                matches!(
                    p.as_rule(),
                    Rule::add
                        | Rule::sub
                        | Rule::mul
                        | Rule::div
                        | Rule::pow
                        | Rule::neg
                        | Rule::unit_op
                        | Rule::unit_power
                )
            })
            .count();
        if operators > MAX_OPERATORS {
            self.diagnostics.push(
                Diagnostic::error(Code::SyntaxTooDeep, "expression too long")
                    .at(span, format!("{operators} operators"))
                    .help(format!(
                        "one expression may hold at most {MAX_OPERATORS} operators; split it with `let`"
                    )),
            );
            return Expr {
                kind: ExprKind::Quantity {
                    number: 0.0,
                    unit: None,
                },
                span,
            };
        }
        self.in_expr = true;
        let tree = self.expr_tree(pair);
        self.in_expr = false;
        tree
    }

    fn expr_tree(&mut self, pair: Pair<Rule>) -> Expr {
        let source = self.source;
        PRATT
            .map_primary(|p| self.primary(p))
            .map_prefix(move |op, rhs| {
                let span = Span::new(source, op.as_span().start(), rhs.span.end as usize);
                Expr {
                    kind: ExprKind::Neg(Box::new(rhs)),
                    span,
                }
            })
            .map_infix(|lhs, op, rhs| {
                let op = match op.as_rule() {
                    Rule::add => BinOp::Add,
                    Rule::sub => BinOp::Sub,
                    Rule::mul => BinOp::Mul,
                    Rule::div => BinOp::Div,
                    _ => BinOp::Pow,
                };
                let span = lhs.span.to(rhs.span);
                Expr {
                    kind: ExprKind::Binary {
                        op,
                        lhs: Box::new(lhs),
                        rhs: Box::new(rhs),
                    },
                    span,
                }
            })
            .parse(pair.into_inner())
    }

    fn primary(&mut self, pair: Pair<Rule>) -> Expr {
        let span = self.span(&pair);
        let kind = match pair.as_rule() {
            Rule::quantity => {
                let mut inner = pair.into_inner();
                let number = self.number(&inner.next().expect("number"));
                ExprKind::Quantity {
                    number,
                    unit: inner.next().map(|u| self.unit(u)),
                }
            }
            Rule::kw_pi => ExprKind::Pi,
            Rule::path => ExprKind::Path(pair.into_inner().map(|i| self.ident(i)).collect()),
            Rule::node_ref_call => ExprKind::NodeNumber(self.node_number(pair)),
            Rule::paren => {
                let inner = self.expr(pair.into_inner().next().expect("expression"));
                return Expr { kind: inner.kind, span };
            }
            other => unreachable!("primary rule {other:?}"),
        };
        Expr { kind, span }
    }

    /// `unit = factor (op factor)*`, folded left to right.
    fn unit(&mut self, pair: Pair<Rule>) -> Unit {
        let mut inner = pair.into_inner();
        let mut acc = self.unit_factor(inner.next().expect("unit factor"));
        while let (Some(op), Some(rhs)) = (inner.next(), inner.next()) {
            let rhs = self.unit_factor(rhs);
            let span = acc.span.to(rhs.span);
            let kind = if op.as_str() == "*" {
                UnitKind::Mul(Box::new(acc), Box::new(rhs))
            } else {
                UnitKind::Div(Box::new(acc), Box::new(rhs))
            };
            acc = Unit { kind, span };
        }
        acc
    }

    fn unit_factor(&mut self, pair: Pair<Rule>) -> Unit {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let atom = inner.next().expect("unit atom").into_inner().next().expect("atom");
        let base = match atom.as_rule() {
            Rule::unit_name => Unit {
                kind: UnitKind::Name(atom.as_str().to_string()),
                span: self.span(&atom),
            },
            _ => self.unit(atom),
        };
        match inner.next() {
            None => base,
            Some(power) => {
                let exponent_span = self.span(&power);
                let exponent = self.number_text(&power);
                Unit {
                    kind: UnitKind::Pow {
                        base: Box::new(base),
                        exponent,
                        exponent_span,
                    },
                    span,
                }
            }
        }
    }

    /// A signed number written as one token (`-1` in `m^-1`).
    fn number_text(&mut self, pair: &Pair<Rule>) -> f64 {
        match pair.as_str().parse::<f64>() {
            Ok(v) if v.is_finite() => v,
            _ => self.number(pair),
        }
    }
}

/// Length of `text` up to the end of its last character that is not a blank or in a comment.
pub(crate) fn significant_len(text: &str) -> usize {
    let trimmed = text.trim_end_matches([' ', '\t', '\r', '\n']);
    let last_line = &trimmed[trimmed.rfind('\n').map_or(0, |i| i + 1)..];
    // A comment ending the text would show on its last line as `//` or `*/`.
    if !last_line.contains('/') {
        return trimmed.len();
    }
    scan_significant_len(text)
}

/// [`significant_len`] by a full scan, skipping comments and strings.
fn scan_significant_len(text: &str) -> usize {
    let bytes = text.as_bytes();
    let (mut i, mut end) = (0, 0);
    while i < bytes.len() {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') && bytes.get(i + 2) != Some(&b'/') => {
                i = text[i..].find('\n').map_or(bytes.len(), |p| i + p);
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                i = text[i + 2..].find("*/").map_or(bytes.len(), |p| i + 2 + p + 2);
            }
            b'"' => {
                let close = text[i + 1..].find('"').map_or(bytes.len(), |p| i + 1 + p + 1);
                end = close;
                i = close;
            }
            b' ' | b'\t' | b'\r' | b'\n' => i += 1,
            _ => {
                i += 1;
                end = i;
            }
        }
    }
    end
}
