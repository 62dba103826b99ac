//! The requests: each reads the document store and answers from `rotor::ide`.

use std::path::PathBuf;

use lsp_server::ErrorCode;
use lsp_types as lsp;
use lsp_types::request::Request as _;
use rotor::ide::{complete, definition, hover, symbols};
use serde_json::Value;

use super::convert::{self, from_position, path_of, range, uri_of};
use super::documents::{Document, Documents};

type Answer = Result<Value, (ErrorCode, String)>;

/// The path a document's URI stands for: a `file:` URI's path, or (an unsaved buffer) the URI
/// itself as a relative name, so that it still compiles (its relative imports then fail).
pub fn path(uri: &lsp::Uri) -> Option<PathBuf> {
    path_of(uri).or_else(|| {
        let safe: String = uri
            .as_str()
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() || c == '.' { c } else { '_' })
            .collect();
        Some(PathBuf::from(safe))
    })
}

pub fn answer(docs: &Documents, method: &str, params: Value) -> Answer {
    use lsp::request::{Completion, DocumentSymbolRequest, Formatting, GotoDefinition, HoverRequest};
    match method {
        HoverRequest::METHOD => {
            let p: lsp::HoverParams = parse(params)?;
            let at = p.text_document_position_params;
            with_doc(docs, &at.text_document.uri, |d| hover_at(d, at.position))
        }
        Completion::METHOD => {
            let p: lsp::CompletionParams = parse(params)?;
            let at = p.text_document_position;
            with_doc(docs, &at.text_document.uri, |d| completion_at(d, at.position))
        }
        GotoDefinition::METHOD => {
            let p: lsp::GotoDefinitionParams = parse(params)?;
            let at = p.text_document_position_params;
            with_doc(docs, &at.text_document.uri, |d| definition_at(d, at.position))
        }
        DocumentSymbolRequest::METHOD => {
            let p: lsp::DocumentSymbolParams = parse(params)?;
            with_doc(docs, &p.text_document.uri, document_symbols)
        }
        Formatting::METHOD => {
            let p: lsp::DocumentFormattingParams = parse(params)?;
            match path(&p.text_document.uri).and_then(|p| docs.open.get(&p)) {
                Some(doc) => formatting(doc),
                None => Ok(Value::Null),
            }
        }
        _ => Err((
            ErrorCode::MethodNotFound,
            format!("rotor lsp does not handle `{method}`"),
        )),
    }
}

fn parse<T: serde::de::DeserializeOwned>(params: Value) -> Result<T, (ErrorCode, String)> {
    serde_json::from_value(params).map_err(|e| (ErrorCode::InvalidParams, e.to_string()))
}

/// Answer from an open document; a document not open has nothing to say (`null`).
fn with_doc(docs: &Documents, uri: &lsp::Uri, f: impl FnOnce(&Document) -> Option<Value>) -> Answer {
    let doc = path(uri).and_then(|p| docs.open.get(&p));
    Ok(doc.and_then(f).unwrap_or(Value::Null))
}

fn hover_at(doc: &Document, pos: lsp::Position) -> Option<Value> {
    let program = doc.program.as_deref()?;
    let offset = doc.offset(from_position(pos)) as u32;
    let (text, span) = hover::hover(program, offset)?;
    serde_json::to_value(lsp::Hover {
        contents: lsp::HoverContents::Markup(lsp::MarkupContent {
            kind: lsp::MarkupKind::Markdown,
            value: text,
        }),
        range: Some(range(&program.sources, span)),
    })
    .ok()
}

fn completion_at(doc: &Document, pos: lsp::Position) -> Option<Value> {
    let offset = doc.offset(from_position(pos));
    let (start, items) = complete::complete(&doc.text, offset, doc.parsed.as_deref());
    let replace = lsp::Range {
        start: convert::position(doc.position(start)),
        end: pos,
    };
    let items: Vec<lsp::CompletionItem> = items
        .into_iter()
        .map(|c| lsp::CompletionItem {
            kind: Some(match c.kind {
                complete::CompletionKind::Keyword => lsp::CompletionItemKind::KEYWORD,
                complete::CompletionKind::Field => lsp::CompletionItemKind::FIELD,
                complete::CompletionKind::Name => lsp::CompletionItemKind::REFERENCE,
                complete::CompletionKind::Unit => lsp::CompletionItemKind::UNIT,
                complete::CompletionKind::Choice => lsp::CompletionItemKind::ENUM_MEMBER,
            }),
            detail: Some(c.detail),
            documentation: (!c.doc.is_empty()).then_some(lsp::Documentation::MarkupContent(lsp::MarkupContent {
                kind: lsp::MarkupKind::Markdown,
                value: c.doc,
            })),
            text_edit: Some(lsp::CompletionTextEdit::Edit(lsp::TextEdit {
                range: replace,
                new_text: c.label.clone(),
            })),
            label: c.label,
            ..lsp::CompletionItem::default()
        })
        .collect();
    serde_json::to_value(lsp::CompletionResponse::Array(items)).ok()
}

fn definition_at(doc: &Document, pos: lsp::Position) -> Option<Value> {
    let program = doc.program.as_deref()?;
    let offset = doc.offset(from_position(pos)) as u32;
    let span = definition::definition(program, offset)?;
    let uri = if span.source.0 == 0 {
        doc.uri.clone()
    } else {
        match &program.sources.get(span.source).origin {
            rotor::source::Origin::Path(p) => uri_of(p)?,
            _ => return None,
        }
    };
    serde_json::to_value(lsp::GotoDefinitionResponse::Scalar(lsp::Location {
        uri,
        range: range(&program.sources, span),
    }))
    .ok()
}

/// The whole document replaced by its canonical layout (`rotor::format`), as one edit; none when
/// it is already formatted, or when it does not parse (its syntax error is in the diagnostics
/// already; a failed request would pop up on every format-on-save while typing).
fn formatting(doc: &Document) -> Answer {
    match rotor::format::format_source(&doc.text) {
        Ok(formatted) if formatted == doc.text => Ok(Value::Array(Vec::new())),
        Ok(formatted) => {
            let edit = lsp::TextEdit {
                range: lsp::Range {
                    start: lsp::Position::default(),
                    end: convert::position(doc.position(doc.text.len())),
                },
                new_text: formatted,
            };
            serde_json::to_value(vec![edit]).map_err(|e| (ErrorCode::InternalError, e.to_string()))
        }
        Err(_) => Ok(Value::Array(Vec::new())),
    }
}

fn document_symbols(doc: &Document) -> Option<Value> {
    let program = doc.program.as_deref()?;
    let list: Vec<lsp::DocumentSymbol> = symbols::symbols(program).iter().map(|s| symbol(program, s)).collect();
    serde_json::to_value(lsp::DocumentSymbolResponse::Nested(list)).ok()
}

#[allow(deprecated)] // `DocumentSymbol::deprecated` must be given, as `None`.
fn symbol(program: &rotor::resolve::Program, s: &symbols::Symbol) -> lsp::DocumentSymbol {
    use symbols::SymbolKind as K;
    lsp::DocumentSymbol {
        name: s.name.clone(),
        detail: Some(s.detail.clone()),
        kind: match s.kind {
            K::Material | K::Fluid => lsp::SymbolKind::STRUCT,
            K::Rotor => lsp::SymbolKind::CLASS,
            K::Study => lsp::SymbolKind::FUNCTION,
            K::Parameter => lsp::SymbolKind::CONSTANT,
            K::Node => lsp::SymbolKind::FIELD,
            K::Component => lsp::SymbolKind::OBJECT,
        },
        tags: None,
        deprecated: None,
        range: range(&program.sources, s.span),
        selection_range: range(&program.sources, s.name_span),
        children: (!s.children.is_empty()).then(|| s.children.iter().map(|c| symbol(program, c)).collect()),
    }
}
