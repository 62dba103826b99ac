//! The syntax tree: what the file says, with byte spans, and nothing about units or physics.

use crate::source::Span;

#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct File {
    pub items: Vec<Item>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    Use(UseDecl),
    Material(RecordDecl),
    Fluid(RecordDecl),
    Rotor(RotorDecl),
    Variant(VariantDecl),
    Study(StudyDecl),
}

/// `use std::materials::steel as s` or `use "parts/b.rotor"::ball`.
#[derive(Clone, Debug, PartialEq)]
pub struct UseDecl {
    pub root: UseRoot,
    /// The path after the root: `[materials, steel]`, or `[ball]` for a file.
    pub path: Vec<Ident>,
    pub alias: Option<Ident>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum UseRoot {
    Std(Span),
    File { path: String, span: Span },
}

impl UseDecl {
    /// The name the import binds in the importing file.
    pub fn binding(&self) -> &Ident {
        self.alias
            .as_ref()
            .or(self.path.last())
            .expect("the grammar requires one path segment")
    }
}

/// `material steel { … }` and `fluid er { … }`.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordDecl {
    pub docs: Vec<String>,
    pub name: Ident,
    pub record: Record,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct RotorDecl {
    pub docs: Vec<String>,
    pub name: Ident,
    pub stmts: Vec<Stmt>,
    pub span: Span,
}

/// `rotor B = A with { remove …; … }`.
#[derive(Clone, Debug, PartialEq)]
pub struct VariantDecl {
    pub docs: Vec<String>,
    pub name: Ident,
    pub base: Ident,
    pub removes: Vec<Ident>,
    pub stmts: Vec<Stmt>,
    pub span: Span,
}

/// `study fig8: campbell of test_rig { … }`.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyDecl {
    pub docs: Vec<String>,
    pub name: Ident,
    pub kind: Ident,
    pub rotor: Ident,
    pub record: Record,
    pub span: Span,
}

/// A statement of a rotor body.
#[derive(Clone, Debug, PartialEq)]
pub struct Stmt {
    pub docs: Vec<String>,
    pub kind: StmtKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum StmtKind {
    Let {
        name: Ident,
        value: Expr,
    },
    Node {
        name: Ident,
        at: Expr,
    },
    Shaft {
        from: NodeRef,
        to: NodeRef,
        record: Record,
    },
    Element {
        kind: ElementKind,
        kind_span: Span,
        name: Ident,
        at: NodeRef,
        record: Record,
    },
    Amplifier {
        name: Ident,
        target: Ident,
        record: Record,
    },
    Sensor {
        name: Ident,
        at: NodeRef,
        record: Option<Record>,
    },
    Controller {
        name: Ident,
        kind: Ident,
        record: Record,
    },
}

impl Stmt {
    /// The name a statement declares in the rotor's scope; a shaft segment's is `A->B`.
    pub fn name(&self) -> Option<&Ident> {
        match &self.kind {
            StmtKind::Let { name, .. }
            | StmtKind::Node { name, .. }
            | StmtKind::Element { name, .. }
            | StmtKind::Amplifier { name, .. }
            | StmtKind::Sensor { name, .. }
            | StmtKind::Controller { name, .. } => Some(name),
            StmtKind::Shaft { .. } => None,
        }
    }
}

impl Stmt {
    /// What a variant's statement replaces: the declared name, or `A->B` for a shaft segment
    /// between named nodes (segments have no name of their own).
    pub fn key(&self) -> Option<String> {
        match &self.kind {
            StmtKind::Shaft {
                from: NodeRef::Named(a),
                to: NodeRef::Named(b),
                ..
            } => Some(format!("{}->{}", a.name, b.name)),
            _ => self.name().map(|n| n.name.clone()),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ElementKind {
    Disk,
    FlexibleDisk,
    Bearing,
    Coupling,
    ErDamper,
    Pedestal,
}

impl ElementKind {
    pub fn keyword(self) -> &'static str {
        match self {
            ElementKind::Disk => "disk",
            ElementKind::FlexibleDisk => "flexible_disk",
            ElementKind::Bearing => "bearing",
            ElementKind::Coupling => "coupling",
            ElementKind::ErDamper => "er_damper",
            ElementKind::Pedestal => "pedestal",
        }
    }
}

/// A named node or an FE node number `node(N)`.
#[derive(Clone, Debug, PartialEq)]
pub enum NodeRef {
    Named(Ident),
    Number { number: f64, span: Span },
}

impl NodeRef {
    pub fn span(&self) -> Span {
        match self {
            NodeRef::Named(i) => i.span,
            NodeRef::Number { span, .. } => *span,
        }
    }
}

/// `{ name: value, … }`.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub fields: Vec<Field>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    pub docs: Vec<String>,
    pub name: Ident,
    pub value: Value,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Expr(Expr),
    /// `start to stop step step`.
    Range {
        start: Expr,
        stop: Expr,
        step: Expr,
        span: Span,
    },
    List {
        items: Vec<Value>,
        span: Span,
    },
    Record(Record),
    /// `table { speed: […], value: […] }`: a coefficient over spin speed.
    Table {
        record: Record,
        span: Span,
    },
}

impl Value {
    pub fn span(&self) -> Span {
        match self {
            Value::Expr(e) => e.span,
            Value::Range { span, .. } | Value::List { span, .. } | Value::Table { span, .. } => *span,
            Value::Record(r) => r.span,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

impl BinOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Pow => "^",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// A number with an optional unit: `350 mm`, `0.3`.
    Quantity {
        number: f64,
        unit: Option<Unit>,
    },
    Pi,
    /// `d`, `steel.rho`: a name and the fields selected from it.
    Path(Vec<Ident>),
    /// `node(5)`.
    NodeNumber(f64),
    Neg(Box<Expr>),
    Binary {
        op: BinOp,
        lhs: Box<Expr>,
        rhs: Box<Expr>,
    },
}

impl Expr {
    /// The name if the expression is a bare identifier (`steel`, `timoshenko`).
    pub fn as_ident(&self) -> Option<&Ident> {
        match &self.kind {
            ExprKind::Path(p) if p.len() == 1 => p.first(),
            _ => None,
        }
    }
}

/// A unit expression: atoms joined by `*` and `/`, each optionally raised to a power.
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    pub kind: UnitKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum UnitKind {
    Name(String),
    Mul(Box<Unit>, Box<Unit>),
    Div(Box<Unit>, Box<Unit>),
    Pow {
        base: Box<Unit>,
        exponent: f64,
        exponent_span: Span,
    },
}

impl std::fmt::Display for Unit {
    /// The unit as written, normalised: `N*s/m`, `kg*m^2`, `(m/V)^2`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.kind {
            UnitKind::Name(n) => f.write_str(n),
            UnitKind::Mul(a, b) => write!(f, "{a}*{b}"),
            UnitKind::Div(a, b) => match b.kind {
                UnitKind::Mul(..) | UnitKind::Div(..) => write!(f, "{a}/({b})"),
                _ => write!(f, "{a}/{b}"),
            },
            UnitKind::Pow { base, exponent, .. } => match base.kind {
                UnitKind::Name(_) => write!(f, "{base}^{exponent}"),
                _ => write!(f, "({base})^{exponent}"),
            },
        }
    }
}
