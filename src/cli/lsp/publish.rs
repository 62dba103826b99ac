//! A document's diagnostics, by the file they are in: the root's to its own URI; an imported
//! file's to that file's URI (unless the editor has it open: then its own analysis reports it),
//! and summarised at the root's `use` that leads there, so the open file shows that its import
//! is broken.

use std::collections::{BTreeMap, BTreeSet};

use lsp_types as lsp;
use rotor::diagnostics::{Diagnostic, Severity};
use rotor::resolve::Program;
use rotor::source::{Origin, SourceId, Span};
use rotor::syntax::ast::Item;

use super::convert::{diagnostic, range, uri_of};
use super::documents::Document;

/// The diagnostics to publish for `doc`, by URI (the root's always present, maybe empty).
pub fn by_uri(
    doc: &Document,
    uri: &lsp::Uri,
    open: &BTreeSet<std::path::PathBuf>,
) -> BTreeMap<String, (lsp::Uri, Vec<lsp::Diagnostic>)> {
    let mut out: BTreeMap<String, (lsp::Uri, Vec<lsp::Diagnostic>)> = BTreeMap::new();
    out.insert(uri.as_str().to_string(), (uri.clone(), Vec::new()));
    let start = lsp::Range::default();
    let Some(program) = doc.sources.as_deref() else {
        let list = doc.diagnostics.iter().map(|d| plain(d, start)).collect();
        out.insert(uri.as_str().to_string(), (uri.clone(), list));
        return out;
    };
    let sources = &program.sources;
    let uri_of_source = |span: Span| -> Option<lsp::Uri> {
        if span.source.0 == 0 {
            return Some(uri.clone());
        }
        match &sources.get(span.source).origin {
            Origin::Path(p) => uri_of(p),
            _ => None,
        }
    };
    let mut elsewhere: BTreeMap<usize, Vec<&Diagnostic>> = BTreeMap::new();
    for d in &doc.diagnostics {
        let Some(label) = &d.primary else {
            push(&mut out, uri, diagnostic(d, sources, start, &uri_of_source));
            continue;
        };
        let source = label.span.source;
        if source.0 == 0 {
            push(
                &mut out,
                uri,
                diagnostic(d, sources, range(sources, label.span), &uri_of_source),
            );
            continue;
        }
        if let Origin::Path(p) = &sources.get(source).origin {
            if let Some(file_uri) = uri_of(p).filter(|_| !open.contains(p)) {
                push(
                    &mut out,
                    &file_uri,
                    diagnostic(d, sources, range(sources, label.span), &uri_of_source),
                );
            }
        }
        elsewhere.entry(source.0 as usize).or_default().push(d);
    }
    for (unit, list) in elsewhere {
        if let Some((use_span, d)) = summary(program, unit, &list) {
            push(
                &mut out,
                uri,
                diagnostic(&d, sources, range(sources, use_span), &uri_of_source),
            );
        }
    }
    out
}

fn push(out: &mut BTreeMap<String, (lsp::Uri, Vec<lsp::Diagnostic>)>, uri: &lsp::Uri, d: lsp::Diagnostic) {
    out.entry(uri.as_str().to_string())
        .or_insert_with(|| (uri.clone(), Vec::new()))
        .1
        .push(d);
}

/// A diagnostic without a program to place it in (the root could not be read).
fn plain(d: &Diagnostic, at: lsp::Range) -> lsp::Diagnostic {
    let sources = rotor::source::SourceMap::new();
    diagnostic(d, &sources, at, &|_| None)
}

/// One diagnostic at the root's `use` leading to file `unit`: the first problem there, counted.
fn summary(program: &Program, unit: usize, list: &[&Diagnostic]) -> Option<(Span, Diagnostic)> {
    let first = list.first()?;
    let root = program.units.first()?;
    let item = root
        .imports
        .iter()
        .find(|(_, &target)| reaches(program, target, unit))
        .map(|(&item, _)| item)?;
    let Item::Use(u) = &root.ast.items[item] else {
        return None;
    };
    let name = &program.sources.get(SourceId(unit as u32)).name;
    let errors = list.iter().filter(|d| d.severity == Severity::Error).count();
    let mut d = Diagnostic::error(
        first.code,
        format!(
            "`{name}` has {} problem{} ({errors} error{}); the first: {}",
            list.len(),
            if list.len() == 1 { "" } else { "s" },
            if errors == 1 { "" } else { "s" },
            first.message
        ),
    )
    .help(first.help.clone().unwrap_or_default());
    if errors == 0 {
        d.severity = Severity::Warning;
    }
    Some((u.span, d))
}

/// Whether file `from` is `to` or imports it, directly or not.
fn reaches(program: &Program, from: usize, to: usize) -> bool {
    let mut seen = BTreeSet::new();
    let mut stack = vec![from];
    while let Some(u) = stack.pop() {
        if u == to {
            return true;
        }
        if seen.insert(u) {
            stack.extend(program.units[u].imports.values().copied());
        }
    }
    false
}
