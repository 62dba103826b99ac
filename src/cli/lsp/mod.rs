//! `rotor lsp`: a language server over stdio (JSON-RPC with Content-Length framing, by
//! `lsp-server`). It keeps the open documents, compiles each from the editor's text on open and
//! change, publishes the diagnostics of `rotor check`, and answers hover, completion, definition,
//! document symbols and formatting from `rotor::ide`. One thread, requests in order.

mod convert;
mod documents;
mod features;
mod publish;

use std::collections::BTreeSet;

use lsp_server::{Connection, Message, Notification, Request, Response};
use lsp_types as lsp;
use lsp_types::notification::Notification as _;

use documents::Documents;

#[derive(clap::Args)]
pub struct Args {
    /// Accepted for editors that pass it; stdio is the only transport.
    #[arg(long)]
    stdio: bool,
}

pub fn run(_args: Args) -> u8 {
    let (connection, io_threads) = Connection::stdio();
    let served = serve(&connection);
    drop(connection);
    let joined = io_threads.join();
    match (served, joined) {
        (Ok(()), Ok(())) => 0,
        (Err(e), _) => {
            super::say(&format!("rotor lsp: {e}"));
            2
        }
        (_, Err(e)) => {
            super::say(&format!("rotor lsp: {e}"));
            2
        }
    }
}

fn capabilities() -> lsp::ServerCapabilities {
    lsp::ServerCapabilities {
        text_document_sync: Some(lsp::TextDocumentSyncCapability::Kind(lsp::TextDocumentSyncKind::FULL)),
        hover_provider: Some(lsp::HoverProviderCapability::Simple(true)),
        completion_provider: Some(lsp::CompletionOptions {
            trigger_characters: Some(vec![":".to_string(), ".".to_string()]),
            ..lsp::CompletionOptions::default()
        }),
        definition_provider: Some(lsp::OneOf::Left(true)),
        document_symbol_provider: Some(lsp::OneOf::Left(true)),
        document_formatting_provider: Some(lsp::OneOf::Left(true)),
        ..lsp::ServerCapabilities::default()
    }
}

fn serve(connection: &Connection) -> Result<()> {
    let caps = serde_json::to_value(capabilities())?;
    let (id, _params) = connection.initialize_start()?;
    connection.initialize_finish(
        id,
        serde_json::json!({
            "capabilities": caps,
            "serverInfo": { "name": "rotor", "version": env!("CARGO_PKG_VERSION") },
        }),
    )?;
    let mut server = Server {
        docs: Documents::default(),
        connection,
    };
    for message in &connection.receiver {
        match message {
            Message::Request(req) => {
                if connection.handle_shutdown(&req)? {
                    return Ok(());
                }
                server.request(req)?;
            }
            Message::Notification(n) => server.notification(n)?,
            Message::Response(_) => {}
        }
    }
    Ok(())
}

type Result<T> = std::result::Result<T, Box<dyn std::error::Error + Send + Sync>>;

struct Server<'c> {
    docs: Documents,
    connection: &'c Connection,
}

impl Server<'_> {
    fn send(&self, message: Message) -> Result<()> {
        self.connection.sender.send(message).map_err(|e| e.to_string().into())
    }

    fn request(&mut self, req: Request) -> Result<()> {
        let id = req.id.clone();
        // A bug in a feature answers that request with an error; the server and the editor's
        // other features go on.
        let docs = &self.docs;
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            features::answer(docs, &req.method, req.params)
        }));
        let response = match result {
            Ok(Ok(value)) => Response::new_ok(id, value),
            Ok(Err((code, message))) => Response::new_err(id, code as i32, message),
            Err(_) => Response::new_err(
                id,
                lsp_server::ErrorCode::InternalError as i32,
                format!("rotor lsp failed on `{}`; please report it", req.method),
            ),
        };
        self.send(Message::Response(response))
    }

    fn notification(&mut self, n: Notification) -> Result<()> {
        use lsp::notification::{DidChangeTextDocument, DidCloseTextDocument, DidOpenTextDocument};
        match n.method.as_str() {
            DidOpenTextDocument::METHOD => {
                let p: lsp::DidOpenTextDocumentParams = serde_json::from_value(n.params)?;
                let doc = p.text_document;
                self.open(doc.uri, doc.text, doc.version)
            }
            DidChangeTextDocument::METHOD => {
                let p: lsp::DidChangeTextDocumentParams = serde_json::from_value(n.params)?;
                let uri = p.text_document.uri;
                let Some(path) = features::path(&uri) else {
                    return Ok(());
                };
                let mut text = self.docs.open.get(&path).map(|d| d.text.clone()).unwrap_or_default();
                for change in p.content_changes {
                    text = apply(&text, change);
                }
                self.open(uri, text, p.text_document.version)
            }
            DidCloseTextDocument::METHOD => {
                let p: lsp::DidCloseTextDocumentParams = serde_json::from_value(n.params)?;
                let Some(path) = features::path(&p.text_document.uri) else {
                    return Ok(());
                };
                let previous = self.docs.open.remove(&path).map(|d| d.published).unwrap_or_default();
                for uri in previous {
                    self.publish(uri, Vec::new(), None)?;
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// Analyse a document's new text and publish its diagnostics, clearing those of files that
    /// no longer have any.
    fn open(&mut self, uri: lsp::Uri, text: String, version: i32) -> Result<()> {
        let Some(path) = features::path(&uri) else {
            return Ok(());
        };
        let before = self
            .docs
            .open
            .get(&path)
            .map(|d| d.published.clone())
            .unwrap_or_default();
        self.docs.update(uri.clone(), path.clone(), text);
        let others: BTreeSet<_> = self.docs.open.keys().filter(|p| **p != path).cloned().collect();
        let doc = &self.docs.open[&path];
        let lists = publish::by_uri(doc, &uri, &others);
        let now: Vec<lsp::Uri> = lists.values().map(|(u, _)| u.clone()).collect();
        for (key, (u, list)) in lists {
            let v = (key == uri.as_str()).then_some(version);
            self.publish(u, list, v)?;
        }
        // A file that is open itself is reported by its own analysis: never cleared from here.
        let open_uris: Vec<String> = self.docs.open.values().map(|d| d.uri.as_str().to_string()).collect();
        let stale: Vec<lsp::Uri> = before
            .into_iter()
            .filter(|o| !now.iter().any(|n| n.as_str() == o.as_str()) && !open_uris.iter().any(|u| u == o.as_str()))
            .collect();
        for old in stale {
            self.publish(old, Vec::new(), None)?;
        }
        if let Some(doc) = self.docs.open.get_mut(&path) {
            doc.published = now;
        }
        Ok(())
    }

    fn publish(&self, uri: lsp::Uri, diagnostics: Vec<lsp::Diagnostic>, version: Option<i32>) -> Result<()> {
        let params = lsp::PublishDiagnosticsParams {
            uri,
            diagnostics,
            version,
        };
        self.send(Message::Notification(Notification::new(
            lsp::notification::PublishDiagnostics::METHOD.to_string(),
            params,
        )))
    }
}

/// Apply one change: a range replaced, or (no range) the whole text.
fn apply(text: &str, change: lsp::TextDocumentContentChangeEvent) -> String {
    let Some(range) = change.range else { return change.text };
    let lines = rotor::ide::position::LineIndex::new(text);
    let start = lines.offset(text, convert::from_position(range.start));
    let end = lines.offset(text, convert::from_position(range.end)).max(start);
    format!("{}{}{}", &text[..start], change.text, &text[end..])
}
