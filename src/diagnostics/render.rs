//! Rendering at the edge: diagnostics become text through miette's graphical handler. Nothing else
//! in the library depends on miette.

use std::fmt;

use miette::{
    GraphicalReportHandler, GraphicalTheme, LabeledSpan, MietteError, MietteSpanContents, SourceCode, SourceSpan,
    SpanContents,
};

use super::excerpt::{clip_words, sanitize, Excerpt};
use super::{Diagnostic, Label, Severity};
use crate::source::{Origin, SourceId, SourceMap};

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

/// A message, label or help as shown: long words clipped, unsafe characters escaped.
fn as_shown(text: &str) -> String {
    sanitize(&clip_words(text))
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
    source: Option<Shown>,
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
        // A value given as a command-line flag is named by its flag, with no excerpt.
        if let Some(Origin::Flag(flag)) = file.map(|id| &sources.get(id).origin) {
            return Report {
                message: as_shown(&format!("{flag}: {}", d.message)),
                code: d.code.as_str(),
                severity,
                help: d.help.as_deref().map(as_shown),
                source: None,
                labels: Vec::new(),
                related: Vec::new(),
            };
        }
        let here: Vec<&Label> = d
            .primary
            .iter()
            .chain(d.secondary.iter().filter(|l| Some(l.span.source) == file))
            .collect();
        let shown = file.map(|id| Shown::new(sources, id, &here));
        let mut labels = Vec::new();
        let mut related = Vec::new();
        if let (Some(primary), Some(shown)) = (&d.primary, &shown) {
            labels.push(LabeledSpan::new_primary_with_span(
                label_text(primary),
                shown.span(primary),
            ));
        }
        for l in &d.secondary {
            match &shown {
                Some(shown) if Some(l.span.source) == file => {
                    labels.push(LabeledSpan::new_with_span(label_text(l), shown.span(l)))
                }
                _ => related.push(Report::note(l, sources)),
            }
        }
        Report {
            message: as_shown(&d.message),
            code: d.code.as_str(),
            severity,
            help: d.help.as_deref().map(as_shown),
            source: shown,
            labels,
            related,
        }
    }

    fn note(l: &Label, sources: &SourceMap) -> Report {
        if let Origin::Flag(flag) = &sources.get(l.span.source).origin {
            return Report {
                message: as_shown(&format!("{flag}: {}", l.text)),
                code: "",
                severity: miette::Severity::Advice,
                help: None,
                source: None,
                labels: Vec::new(),
                related: Vec::new(),
            };
        }
        let shown = Shown::new(sources, l.span.source, &[l]);
        Report {
            message: as_shown(&l.text),
            code: "",
            severity: miette::Severity::Advice,
            help: None,
            labels: vec![LabeledSpan::new_primary_with_span(None, shown.span(l))],
            source: Some(shown),
            related: Vec::new(),
        }
    }
}

fn label_text(l: &Label) -> Option<String> {
    (!l.text.is_empty()).then(|| as_shown(&l.text))
}

/// The lines of one file a diagnostic shows, as miette's source: line numbers and columns are
/// the file's, the text is the excerpt's.
struct Shown {
    name: String,
    excerpt: Excerpt,
    /// For each block of the excerpt: its first line in the file minus its first line in the
    /// excerpt.
    shifts: Vec<usize>,
    /// The file's line starts, for the column of a label.
    line_start_of: Vec<(usize, usize)>,
}

impl Shown {
    fn new(sources: &SourceMap, id: SourceId, labels: &[&Label]) -> Shown {
        let f = sources.get(id);
        let spans: Vec<(usize, usize)> = labels
            .iter()
            .map(|l| (l.span.start as usize, l.span.end as usize))
            .collect();
        let excerpt = Excerpt::new(f, &spans);
        let shifts = excerpt
            .blocks
            .iter()
            .map(|b| b.first - excerpt.text[..b.start].matches('\n').count())
            .collect();
        // The file offset where each label's line starts, for the column miette prints.
        let line_start_of = spans
            .iter()
            .map(|&(s, _)| {
                let s = s.min(f.text.len());
                (s, f.line_start(f.line_of(s)))
            })
            .collect();
        Shown {
            name: sanitize(&f.name),
            excerpt,
            shifts,
            line_start_of,
        }
    }

    /// A label's span in the excerpt.
    fn span(&self, l: &Label) -> SourceSpan {
        let start = self.excerpt.to_excerpt(l.span.start as usize);
        let end = self.excerpt.to_excerpt(l.span.end as usize).max(start);
        // A span that was not empty stays visible, even where its text was replaced.
        let end = if end == start && !l.span.is_empty() {
            (start + 1).min(self.excerpt.text.len())
        } else {
            end
        };
        SourceSpan::new(start.into(), end - start)
    }

    /// The file column (in bytes, as miette counts) of an excerpt offset that starts a label.
    fn column(&self, at: usize) -> Option<usize> {
        let file = self.excerpt.to_file(at);
        self.line_start_of
            .iter()
            .find(|(s, _)| *s == file)
            .map(|(s, start)| s - start)
    }
}

impl SourceCode for Shown {
    fn read_span<'a>(
        &'a self,
        span: &SourceSpan,
        before: usize,
        after: usize,
    ) -> Result<Box<dyn SpanContents<'a> + 'a>, MietteError> {
        let inner = self.excerpt.text.as_str().read_span(span, before, after)?;
        let block = self.excerpt.block_at(span.offset());
        let index = self
            .excerpt
            .blocks
            .iter()
            .position(|b| b.start == block.start)
            .unwrap_or(0);
        let shift = self.shifts.get(index).copied().unwrap_or(0);
        let line = inner.line() + shift;
        // miette joins two excerpts when one's start line plus its end line count reaches the
        // next's start: never across blocks, whose lines are not adjacent in the excerpt.
        let mut line_count = inner.line_count() + shift;
        if let Some(next) = self.excerpt.next_block(block) {
            line_count = line_count.min(next.first.saturating_sub(line + 1));
        }
        let column = match before {
            0 => self.column(span.offset()).unwrap_or(inner.column()),
            _ => inner.column(),
        };
        Ok(Box::new(MietteSpanContents::new_named(
            self.name.clone(),
            inner.data(),
            *inner.span(),
            line,
            column,
            line_count,
        )))
    }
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
