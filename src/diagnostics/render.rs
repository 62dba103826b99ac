//! Rendering at the edge: diagnostics become text through miette's graphical handler. Nothing else
//! in the library depends on miette.

use std::fmt;

use miette::{GraphicalReportHandler, GraphicalTheme, LabeledSpan, NamedSource, SourceSpan};

use super::{Diagnostic, Label, Severity};
use crate::source::{SourceId, SourceMap};

/// How to draw: colour for a terminal, plain Unicode for snapshots and pipes.
#[derive(Clone, Copy, Debug)]
pub struct Style {
    pub color: bool,
    pub width: usize,
}

impl Style {
    /// No colour, 100 columns: the form snapshots compare.
    pub const PLAIN: Style = Style {
        color: false,
        width: 100,
    };
}

/// Render one diagnostic with its source excerpts.
pub fn render(d: &Diagnostic, sources: &SourceMap, style: Style) -> String {
    let theme = if style.color {
        GraphicalTheme::unicode()
    } else {
        GraphicalTheme::unicode_nocolor()
    };
    let handler = GraphicalReportHandler::new_themed(theme)
        .with_width(style.width)
        .with_links(false)
        .without_syntax_highlighting();
    let report = Report::new(d, sources);
    let mut out = String::new();
    // Writing into a String cannot fail.
    let _ = handler.render_report(&mut out, &report);
    out
}

/// Render several, separated by blank lines.
pub fn render_all(ds: &[Diagnostic], sources: &SourceMap, style: Style) -> String {
    ds.iter()
        .map(|d| render(d, sources, style))
        .collect::<Vec<_>>()
        .join("\n")
}

/// A miette view of a [`Diagnostic`]: labels in the primary's file are drawn together; labels in
/// other files become related reports of their own, each with its file.
struct Report {
    message: String,
    code: &'static str,
    severity: miette::Severity,
    help: Option<String>,
    source: Option<NamedSource<String>>,
    labels: Vec<LabeledSpan>,
    related: Vec<Report>,
}

impl Report {
    fn new(d: &Diagnostic, sources: &SourceMap) -> Report {
        let severity = match d.severity {
            Severity::Error => miette::Severity::Error,
            Severity::Warning => miette::Severity::Warning,
        };
        let file = d.primary.as_ref().map(|l| l.span.source);
        let mut labels = Vec::new();
        let mut related = Vec::new();
        if let Some(primary) = &d.primary {
            labels.push(LabeledSpan::new_primary_with_span(
                label_text(primary),
                source_span(primary),
            ));
        }
        for l in &d.secondary {
            if Some(l.span.source) == file {
                labels.push(LabeledSpan::new_with_span(label_text(l), source_span(l)));
            } else {
                related.push(Report::note(l, sources));
            }
        }
        Report {
            message: d.message.clone(),
            code: d.code.as_str(),
            severity,
            help: d.help.clone(),
            source: file.map(|id| named(sources, id)),
            labels,
            related,
        }
    }

    fn note(l: &Label, sources: &SourceMap) -> Report {
        Report {
            message: l.text.clone(),
            code: "",
            severity: miette::Severity::Advice,
            help: None,
            source: Some(named(sources, l.span.source)),
            labels: vec![LabeledSpan::new_primary_with_span(None, source_span(l))],
            related: Vec::new(),
        }
    }
}

fn named(sources: &SourceMap, id: SourceId) -> NamedSource<String> {
    let f = sources.get(id);
    NamedSource::new(&f.name, f.text.clone())
}

fn label_text(l: &Label) -> Option<String> {
    (!l.text.is_empty()).then(|| l.text.clone())
}

fn source_span(l: &Label) -> SourceSpan {
    SourceSpan::new((l.span.start as usize).into(), l.span.len())
}

impl fmt::Debug for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Report {}

impl miette::Diagnostic for Report {
    fn code<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
        (!self.code.is_empty()).then(|| Box::new(self.code) as Box<dyn fmt::Display>)
    }

    fn severity(&self) -> Option<miette::Severity> {
        Some(self.severity)
    }

    fn help<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
        self.help.as_ref().map(|h| Box::new(h) as Box<dyn fmt::Display>)
    }

    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        self.source.as_ref().map(|s| s as &dyn miette::SourceCode)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        (!self.labels.is_empty()).then(|| Box::new(self.labels.iter().cloned()) as Box<dyn Iterator<Item = _>>)
    }

    fn related<'b>(&'b self) -> Option<Box<dyn Iterator<Item = &'b dyn miette::Diagnostic> + 'b>> {
        (!self.related.is_empty()).then(|| {
            Box::new(self.related.iter().map(|r| r as &dyn miette::Diagnostic))
                as Box<dyn Iterator<Item = &dyn miette::Diagnostic>>
        })
    }
}
