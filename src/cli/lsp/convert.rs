//! Between the protocol's types and the library's: file URIs ↔ paths, byte spans ↔ ranges
//! (UTF-16 columns), diagnostics.

use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use lsp_types as lsp;
use rotor::diagnostics::{Diagnostic, Severity};
use rotor::ide::position::{LineIndex, Position};
use rotor::source::{SourceMap, Span};

/// The path of a `file:` URI (percent-decoded); `None` for another scheme.
pub fn path_of(uri: &lsp::Uri) -> Option<PathBuf> {
    let rest = uri.as_str().strip_prefix("file://")?;
    let rest = rest.strip_prefix("localhost").unwrap_or(rest);
    let mut bytes = Vec::with_capacity(rest.len());
    let mut it = rest.bytes();
    while let Some(b) = it.next() {
        if b == b'%' {
            let hex = [it.next()?, it.next()?];
            bytes.push(u8::from_str_radix(std::str::from_utf8(&hex).ok()?, 16).ok()?);
        } else {
            bytes.push(b);
        }
    }
    String::from_utf8(bytes).ok().map(PathBuf::from)
}

/// The `file:` URI of an absolute path.
pub fn uri_of(path: &Path) -> Option<lsp::Uri> {
    let text = path.to_str()?;
    let mut out = String::from("file://");
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            out.push(b as char);
        } else {
            let _ = write!(out, "%{b:02X}");
        }
    }
    lsp::Uri::from_str(&out).ok()
}

pub fn position(p: Position) -> lsp::Position {
    lsp::Position {
        line: p.line,
        character: p.character,
    }
}

pub fn from_position(p: lsp::Position) -> Position {
    Position {
        line: p.line,
        character: p.character,
    }
}

/// The range of `span` in its file's text.
pub fn range(sources: &SourceMap, span: Span) -> lsp::Range {
    let text = &sources.get(span.source).text;
    let lines = LineIndex::new(text);
    lsp::Range {
        start: position(lines.position(text, span.start as usize)),
        end: position(lines.position(text, span.end as usize)),
    }
}

/// A diagnostic as the editor shows it: the code and message of `rotor check`, the primary
/// label's range (`at` when there is none) and the help line; secondary labels as related
/// information where their file has a URI.
pub fn diagnostic(
    d: &Diagnostic,
    sources: &SourceMap,
    at: lsp::Range,
    uri_of_source: &dyn Fn(Span) -> Option<lsp::Uri>,
) -> lsp::Diagnostic {
    let mut message = d.message.clone();
    if let Some(label) = d.primary.as_ref().filter(|l| !l.text.is_empty()) {
        let _ = write!(message, "\n{}", label.text);
    }
    if let Some(help) = &d.help {
        let _ = write!(message, "\nhelp: {help}");
    }
    let related: Vec<lsp::DiagnosticRelatedInformation> = d
        .secondary
        .iter()
        .filter_map(|l| {
            Some(lsp::DiagnosticRelatedInformation {
                location: lsp::Location {
                    uri: uri_of_source(l.span)?,
                    range: range(sources, l.span),
                },
                message: l.text.clone(),
            })
        })
        .collect();
    lsp::Diagnostic {
        range: at,
        severity: Some(match d.severity {
            Severity::Error => lsp::DiagnosticSeverity::ERROR,
            Severity::Warning => lsp::DiagnosticSeverity::WARNING,
        }),
        code: Some(lsp::NumberOrString::String(d.code.as_str().to_string())),
        source: Some("rotor".to_string()),
        message,
        related_information: (!related.is_empty()).then_some(related),
        ..lsp::Diagnostic::default()
    }
}
