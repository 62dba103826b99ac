//! Text → syntax tree. Parsing never fails: it returns the tree (empty where the text does not
//! parse) and the diagnostics. This module knows nothing of units or physics.

pub mod ast;
mod build;
mod errors;
mod limits;

use pest::Parser as _;
use pest_derive::Parser;

use crate::diagnostics::Diagnostic;

/// The keywords that begin a top-level declaration (grammar/rotor.pest).
pub const DECLARATION_KEYWORDS: &[&str] = &["use", "material", "fluid", "rotor", "study"];
/// The keywords that begin a statement of a rotor's body; a variant's also takes `remove`.
pub const STATEMENT_KEYWORDS: &[&str] = &[
    "let",
    "node",
    "shaft",
    "disk",
    "flexible_disk",
    "bearing",
    "coupling",
    "er_damper",
    "pedestal",
    "amplifier",
    "sensor",
    "controller",
];
use crate::source::SourceId;

pub(crate) use build::significant_len;

#[derive(Parser)]
#[grammar = "../grammar/rotor.pest"]
pub(crate) struct RotorParser;

/// Parse one file's text.
pub fn parse(source: SourceId, text: &str) -> (ast::File, Vec<Diagnostic>) {
    if let Some(d) = limits::check_nesting(source, text) {
        return (ast::File { items: Vec::new() }, vec![d]);
    }
    match RotorParser::parse(Rule::file, text) {
        Ok(mut pairs) => {
            let file = pairs.next().expect("the file rule always yields one pair");
            let mut builder = build::Builder::new(source);
            let tree = builder.file(file);
            (tree, builder.into_diagnostics())
        }
        Err(_) => (
            ast::File { items: Vec::new() },
            vec![detailed_error(source, text, Rule::file)],
        ),
    }
}

/// The parse tree of a file that parses (the formatter works from its tokens).
pub(crate) fn parse_tree(text: &str) -> Option<pest::iterators::Pair<'_, Rule>> {
    RotorParser::parse(Rule::file, text).ok()?.next()
}

/// Pest's error detail (the literal tokens it tried, such as `{` or `:`) is a global switch and
/// slows every parse, so it is only on while a failed text is parsed again to explain the error.
/// The lock keeps one explanation from switching it off under another; a parse records the switch
/// when it starts, so parses running meanwhile are unaffected.
fn detailed_error(source: SourceId, text: &str, rule: Rule) -> Diagnostic {
    static DETAIL: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _guard = DETAIL.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    pest::set_error_detail(true);
    let result = RotorParser::parse(rule, text);
    pest::set_error_detail(false);
    match result {
        Err(e) => errors::from_pest(source, text, &e),
        Ok(_) => unreachable!("the same text failed to parse a moment ago"),
    }
}

/// Parse a lone expression (used by the CLI for values such as `--speed 3000rpm`).
pub fn parse_expr(source: SourceId, text: &str) -> Result<ast::Expr, Vec<Diagnostic>> {
    if let Some(d) = limits::check_nesting(source, text) {
        return Err(vec![d]);
    }
    match RotorParser::parse(Rule::expr_entry, text) {
        Ok(mut pairs) => {
            let entry = pairs.next().expect("the entry rule always yields one pair");
            let mut builder = build::Builder::new(source);
            let expr = entry.into_inner().next().map(|p| builder.expr(p));
            let diags = builder.into_diagnostics();
            match expr {
                Some(e) if diags.is_empty() => Ok(e),
                _ => Err(diags),
            }
        }
        Err(_) => Err(vec![detailed_error(source, text, Rule::expr_entry)]),
    }
}

/// Parse a lone field value (an ad-hoc study's flag, such as `--speed "0 rpm to 9000 rpm step 25 rpm"`):
/// exactly one value, so the text can never reach beyond its field.
pub fn parse_value(source: SourceId, text: &str) -> Result<ast::Value, Vec<Diagnostic>> {
    if let Some(d) = limits::check_nesting(source, text) {
        return Err(vec![d]);
    }
    match RotorParser::parse(Rule::value_entry, text) {
        Ok(mut pairs) => {
            let entry = pairs.next().expect("the entry rule always yields one pair");
            let mut builder = build::Builder::new(source);
            let value = entry.into_inner().next().map(|p| builder.value(p));
            let diags = builder.into_diagnostics();
            match value {
                Some(v) if diags.is_empty() => Ok(v),
                _ => Err(diags),
            }
        }
        Err(_) => Err(vec![detailed_error(source, text, Rule::value_entry)]),
    }
}
