//! Diagnostics as plain data: a stable [`Code`], a message, a primary label, secondary labels and a
//! help line. The library only builds them; [`render`] turns them into text with miette at the edge.

pub mod codes;
pub mod excerpt;
pub mod render;

pub use codes::Code;

use std::cell::RefCell;

use crate::source::Span;

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    Error,
    Warning,
}

/// A span with the text written under it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Label {
    pub span: Span,
    pub text: String,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    pub code: Code,
    pub severity: Severity,
    pub message: String,
    /// `None` only where nothing in a source can be pointed at (a file that cannot be read).
    pub primary: Option<Label>,
    pub secondary: Vec<Label>,
    pub help: Option<String>,
}

impl Diagnostic {
    pub fn error(code: Code, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            code,
            severity: Severity::Error,
            message: message.into(),
            primary: None,
            secondary: Vec::new(),
            help: None,
        }
    }

    pub fn warning(code: Code, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(code, message)
        }
    }

    /// Point the diagnostic at `span`, with `text` under it.
    pub fn at(mut self, span: Span, text: impl Into<String>) -> Diagnostic {
        self.primary = Some(Label {
            span,
            text: text.into(),
        });
        self
    }

    pub fn also(mut self, span: Span, text: impl Into<String>) -> Diagnostic {
        self.secondary.push(Label {
            span,
            text: text.into(),
        });
        self
    }

    pub fn help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// Diagnostics collected by the phases, which keep going after an error. A shared sink (pushing
/// takes `&self`), so a check can report while it also holds the context it evaluates in.
#[derive(Debug, Default)]
pub struct Diagnostics {
    list: RefCell<Vec<Diagnostic>>,
}

impl Diagnostics {
    pub fn push(&self, d: Diagnostic) {
        self.list.borrow_mut().push(d);
    }

    pub fn extend(&self, ds: impl IntoIterator<Item = Diagnostic>) {
        self.list.borrow_mut().extend(ds);
    }

    pub fn has_errors(&self) -> bool {
        self.list.borrow().iter().any(Diagnostic::is_error)
    }

    /// Whether any diagnostic so far satisfies `f`.
    pub fn any(&self, f: impl Fn(&Diagnostic) -> bool) -> bool {
        self.list.borrow().iter().any(f)
    }

    pub fn error_count(&self) -> usize {
        self.list.borrow().iter().filter(|d| d.is_error()).count()
    }

    /// How many diagnostics have been pushed (to tell whether a step added any).
    pub fn len(&self) -> usize {
        self.list.borrow().len()
    }

    pub fn is_empty(&self) -> bool {
        self.list.borrow().is_empty()
    }

    /// In source order, errors before warnings at the same place, each reported once (a variant
    /// re-checks its base rotor's statements, which would otherwise repeat their diagnostics).
    pub fn into_sorted(self) -> Vec<Diagnostic> {
        let mut list = self.list.into_inner();
        list.sort_by(|a, b| sort_key(a).cmp(&sort_key(b)));
        list.dedup_by(|a, b| sort_key(a) == sort_key(b));
        list
    }
}

fn sort_key(d: &Diagnostic) -> (Option<Span>, Severity, Code, &str) {
    (d.primary.as_ref().map(|l| l.span), d.severity, d.code, &d.message)
}
